//! SPEC.md "Interruption": SIGINT stops `fit` and `bootstrap` after the work in flight, writes
//! what finished marked `"interrupted": true` with a line at the top of the report, and exits
//! 130; every output file is replaced atomically, so a run killed outright (SIGKILL, which no
//! handler sees) leaves the previous complete file or none.

mod common;

use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use serde_json::Value;

fn spawn(cwd: &Path, args: &[&str]) -> Child {
    Command::new(env!("CARGO_BIN_EXE_ident"))
        .args(args)
        .current_dir(cwd)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the ident binary starts")
}

fn signal(child: &Child, signal: libc::c_int) {
    // SAFETY: kill(2) on the pid of a child this test started and has not yet reaped.
    let rc = unsafe { libc::kill(child.id() as libc::pid_t, signal) };
    assert_eq!(rc, 0, "kill failed");
}

/// Sends SIGINT `after` the start and returns (exit status, stderr).
fn interrupt(cwd: &Path, args: &[&str], after: Duration) -> (Option<i32>, String) {
    let child = spawn(cwd, args);
    std::thread::sleep(after);
    signal(&child, libc::SIGINT);
    let out = child.wait_with_output().expect("waits");
    (out.status.code(), String::from_utf8_lossy(&out.stderr).into_owned())
}

fn json(path: &Path) -> Value {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: not valid JSON: {e}", path.display()))
}

#[test]
fn sigint_during_a_long_multistart_writes_the_finished_starts_and_exits_130() {
    let scratch = common::Scratch::new("sigint-fit");
    let problem = common::root().join("problems/ex4.toml");
    let problem = problem.to_str().expect("utf-8 path");
    // 2000 starts of ex4 take about half a minute: 1.5 s in, the multistart is running.
    let clock = Instant::now();
    let (code, stderr) = interrupt(&scratch.0, &["fit", problem, "--starts", "2000", "--out", "out", "--quiet"], Duration::from_millis(1500));
    assert_eq!(code, Some(130), "stderr: {stderr}");
    assert!(clock.elapsed() < Duration::from_secs(15), "it stopped after the starts in flight, not at the end");
    let fit = json(&scratch.path("out/fit.json"));
    assert_eq!(fit["interrupted"], Value::Bool(true));
    let starts = fit["multistart"]["starts"].as_u64().expect("starts");
    assert!((1..2000).contains(&starts), "{starts} starts");
    assert_eq!(fit["multistart"]["final_values"].as_array().map(Vec::len), Some(starts as usize));
    let report = scratch.read("out/report.md");
    let top: Vec<&str> = report.lines().take(3).collect();
    assert!(top.iter().any(|l| l.starts_with("**Interrupted:**")), "{top:?}");
}

#[test]
fn sigint_during_a_bootstrap_writes_the_finished_refits_and_exits_130() {
    let scratch = common::Scratch::new("sigint-bootstrap");
    let problem = common::root().join("problems/ex4.toml");
    let problem = problem.to_str().expect("utf-8 path");
    // The fit takes about 0.4 s and 20000 refits a few minutes: 2 s in, the refits are running.
    let (code, stderr) =
        interrupt(&scratch.0, &["bootstrap", problem, "--runs", "20000", "--out", "bs", "--quiet"], Duration::from_millis(2000));
    assert_eq!(code, Some(130), "stderr: {stderr}");
    let b = json(&scratch.path("bs/bootstrap.json"));
    assert_eq!(b["interrupted"], Value::Bool(true));
    assert_eq!(b["runs"], 20000);
    let finished = b["finished"].as_u64().expect("finished");
    assert!((2..20000).contains(&finished), "{finished} refits");
    assert!(b["parameters"][0]["boot_sd"].as_f64().is_some_and(|v| v > 0.0));
    assert!(scratch.read("bs/bootstrap.md").lines().take(5).any(|l| l.starts_with("**Interrupted:**")));
}

/// Checks that every file in `dir` is complete: the JSON parses, every SVG is closed, the CSV
/// and the report have the lines of the complete run (`reference`: file name -> line count).
fn all_complete(dir: &Path, reference: &[(String, usize)]) {
    for entry in std::fs::read_dir(dir).expect("reads the folder").flatten() {
        let name = entry.file_name().to_string_lossy().into_owned();
        if name.starts_with('.') {
            // A killed run's temporary file: never under a result's name, removed by the next run.
            assert!(name.contains(".ident-tmp."), "unexpected file {name}");
            continue;
        }
        let text = std::fs::read_to_string(entry.path()).unwrap_or_else(|e| panic!("{name}: {e}"));
        if name.ends_with(".json") {
            serde_json::from_str::<Value>(&text).unwrap_or_else(|e| panic!("{name} is truncated: {e}"));
        }
        if name.ends_with(".svg") {
            assert!(text.trim_end().ends_with("</svg>"), "{name} is truncated");
        }
        if let Some((_, lines)) = reference.iter().find(|(n, _)| *n == name) {
            assert_eq!(text.lines().count(), *lines, "{name} has a different length than the complete run's");
        } else {
            panic!("{name} was not written by the complete run");
        }
    }
}

#[test]
fn a_run_killed_while_writing_leaves_only_complete_files() {
    let scratch = common::Scratch::new("sigkill");
    let problem = common::root().join("problems/ex4.toml");
    let problem = problem.to_str().expect("utf-8 path");
    let args = ["fit", problem, "--out", "out", "--quiet"];
    let clock = Instant::now();
    let first = spawn(&scratch.0, &args).wait_with_output().expect("runs");
    assert!(first.status.success());
    let duration = clock.elapsed();
    let out = scratch.path("out");
    let reference: Vec<(String, usize)> = std::fs::read_dir(&out)
        .expect("reads")
        .flatten()
        .map(|e| (e.file_name().to_string_lossy().into_owned(), std::fs::read_to_string(e.path()).expect("reads").lines().count()))
        .collect();
    assert!(reference.len() >= 5, "{reference:?}");
    // Kill the rerun at moments spread over its whole length, the writing at the end included:
    // the same run writes the same lines, so every file must match the reference in length.
    let tries = 8;
    for i in 0..tries {
        let at = duration.mul_f64(0.6 + 0.6 * i as f64 / tries as f64);
        let child = spawn(&scratch.0, &args);
        std::thread::sleep(at);
        // A child that already ended is a zombie until waited for: the kill still succeeds.
        signal(&child, libc::SIGKILL);
        let _ = child.wait_with_output();
        all_complete(&out, &reference);
    }
}

#[test]
fn a_second_sigint_exits_at_once_without_writing() {
    let scratch = common::Scratch::new("sigint-twice");
    // ex3-field: each start takes seconds, so the first SIGINT leaves work in flight for far
    // longer than the pause before the second. The pause lets the first be handled: signals of
    // one kind sent back to back may merge into one.
    let problem = common::root().join("problems/ex3-field.toml");
    let problem = problem.to_str().expect("utf-8 path");
    let child = spawn(&scratch.0, &["fit", problem, "--out", "out", "--quiet"]);
    std::thread::sleep(Duration::from_millis(1000));
    signal(&child, libc::SIGINT);
    std::thread::sleep(Duration::from_millis(200));
    let clock = Instant::now();
    signal(&child, libc::SIGINT);
    let out = child.wait_with_output().expect("waits");
    assert_eq!(out.status.code(), Some(130));
    assert!(clock.elapsed() < Duration::from_millis(500), "it did not wait for the work in flight");
    assert!(!scratch.path("out/fit.json").exists(), "nothing is written");
}
