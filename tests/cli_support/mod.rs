//! Running the `ident` binary from tests: captured runs and the checks of the
//! command-line contract of SPEC.md (exit 0 success, 1 failure with one line on stderr, 2 wrong
//! usage, never a panic).

#![allow(dead_code)]

use std::ffi::OsStr;
use std::path::Path;
use std::process::Command;

use serde_json::Value;

/// One finished run of the binary.
pub struct Run {
    pub args: Vec<String>,
    /// None when the process was killed by a signal.
    pub code: Option<i32>,
    pub stdout: String,
    pub stderr: String,
}

impl std::fmt::Display for Run {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "ident {} -> exit {:?}\nstdout:\n{}\nstderr:\n{}", self.args.join(" "), self.code, self.stdout, self.stderr)
    }
}

/// Runs `ident args...` in folder `cwd`, with no terminal attached (so no progress bar).
pub fn ident(cwd: &Path, args: &[&str]) -> Run {
    ident_with_env(cwd, args, &[])
}

/// `ident` as above with `env` added to (or replacing in) the environment, e.g. a PATH that
/// holds only a stand-in for an outside program.
pub fn ident_with_env(cwd: &Path, args: &[&str], env: &[(&str, &OsStr)]) -> Run {
    let output = Command::new(env!("CARGO_BIN_EXE_ident"))
        .args(args)
        .current_dir(cwd)
        .env_remove("RUST_BACKTRACE")
        .env_remove("RUST_LIB_BACKTRACE")
        .envs(env.iter().copied())
        .output()
        .expect("the ident binary runs");
    let run = Run {
        args: args.iter().map(|s| s.to_string()).collect(),
        code: output.status.code(),
        stdout: String::from_utf8_lossy(&output.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&output.stderr).into_owned(),
    };
    assert_no_panic(&run);
    run
}

/// A panic reaches the user as Rust's "panicked at" (or, through the binary's panic hook, as an
/// "internal error") with exit status 101: never acceptable, whatever the input.
pub fn assert_no_panic(run: &Run) {
    for text in [&run.stdout, &run.stderr] {
        assert!(!text.contains("panicked"), "a panic:\n{run}");
        assert!(!text.contains("internal error"), "a panic caught by the hook:\n{run}");
        assert!(!text.contains("RUST_BACKTRACE"), "a backtrace hint:\n{run}");
    }
    assert_ne!(run.code, Some(101), "exit status of a panic:\n{run}");
}

pub fn assert_success(run: &Run) {
    assert_eq!(run.code, Some(0), "expected success:\n{run}");
}

/// Exit 1 with exactly one line on stderr, which names every one of `says` (the file at fault,
/// the key, the row). Returns that line.
pub fn assert_failure<'a>(run: &'a Run, says: &[&str]) -> &'a str {
    assert_eq!(run.code, Some(1), "expected exit status 1:\n{run}");
    let line = run.stderr.strip_suffix('\n').unwrap_or(&run.stderr);
    assert!(!line.is_empty(), "nothing on stderr:\n{run}");
    assert!(!line.contains('\n') && !line.contains('\r'), "more than one line on stderr:\n{run}");
    for s in says {
        assert!(line.contains(s), "stderr does not name {s:?}:\n{run}");
    }
    line
}

/// Exit 2 (wrong usage) with a message on stderr.
pub fn assert_usage_error(run: &Run) {
    assert_eq!(run.code, Some(2), "expected exit status 2 (wrong usage):\n{run}");
    assert!(!run.stderr.trim().is_empty(), "no message for a usage error:\n{run}");
}

/// A CSV written by `ident`: the header and the rows as numbers.
pub struct Table {
    pub header: Vec<String>,
    pub rows: Vec<Vec<f64>>,
}

impl Table {
    pub fn parse(text: &str) -> Table {
        let mut lines = text.lines();
        let header = lines.next().expect("a header row").split(',').map(str::to_string).collect::<Vec<_>>();
        let rows = lines
            .map(|l| l.split(',').map(|c| c.parse::<f64>().unwrap_or_else(|_| panic!("{c:?} in {l:?}"))).collect::<Vec<_>>())
            .collect::<Vec<_>>();
        for r in &rows {
            assert_eq!(r.len(), header.len(), "row length");
        }
        Table { header, rows }
    }

    pub fn column(&self, name: &str) -> Vec<f64> {
        let j = self.header.iter().position(|h| h == name).unwrap_or_else(|| panic!("no column {name} in {:?}", self.header));
        self.rows.iter().map(|r| r[j]).collect()
    }
}

/// A JSON file written by `ident`.
pub fn json(path: &Path) -> Value {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// `value` without its wall-clock times (`wall_s`, `fit_wall_s`, ...), the one thing two runs of
/// the same work may differ in.
pub fn without_wall_times(value: &Value) -> Value {
    match value {
        Value::Object(map) => Value::Object(
            map.iter().filter(|(k, _)| !k.starts_with("wall") && !k.ends_with("wall_s")).map(|(k, v)| (k.clone(), without_wall_times(v))).collect(),
        ),
        Value::Array(items) => Value::Array(items.iter().map(without_wall_times).collect()),
        other => other.clone(),
    }
}

/// Asserts that the JSON files `a` and `b` hold the same numbers bit for bit (serde_json writes
/// the shortest text that reads back to the same f64, so equal text is equal bits), wall times
/// aside.
pub fn assert_same_json(a: &Path, b: &Path) {
    assert_eq!(without_wall_times(&json(a)), without_wall_times(&json(b)), "{} and {} differ", a.display(), b.display());
}
