//! SPEC.md "Runs spread over a cluster", on one machine: `--shard K/N` runs of fit, profile and
//! bootstrap merged by `ident merge` give the files of the unsharded command, bit for bit (wall
//! times aside); the merge refuses shards of another problem, version or setting, naming the
//! shard and what differs; a missing shard is named with exit 1, and `--partial` marks the
//! result incomplete with the missing units, in the JSON and at the top of the report.

mod cli_support;
mod common;

use std::path::{Path, PathBuf};
use serde_json::Value;

use cli_support::{assert_failure, assert_same_json, assert_success, ident, json};

fn problem(name: &str) -> String {
    common::root().join("problems").join(format!("{name}.toml")).to_string_lossy().into_owned()
}

/// `ident COMMAND P --out out OPTIONS` in `here`, and the same as `shards` shards then `ident
/// merge out` in `there`: both from a folder of their own, so that the reproduce lines agree.
fn sharded_and_unsharded(here: &Path, there: &Path, command: &str, problem: &str, shards: usize, options: &[&str]) {
    let mut args = vec![command, problem, "--out", "out", "--quiet"];
    args.extend_from_slice(options);
    assert_success(&ident(here, &args));
    // The shards in reverse order: nothing may depend on which ran first.
    for k in (0..shards).rev() {
        let spec = format!("{k}/{shards}");
        let mut line = args.clone();
        line.extend(["--shard", spec.as_str()]);
        assert_success(&ident(there, &line));
    }
    let merged = ident(there, &["merge", "out"]);
    assert_success(&merged);
    // The merge says what each shard contributed.
    assert!(merged.stdout.contains(&format!("merging {shards} shard(s) of `ident {command}`")), "{}", merged.stdout);
    assert!(merged.stdout.contains(&format!("0-of-{shards}.json: ")), "{}", merged.stdout);
}

/// The files of `name` in both output folders are the same bytes.
fn same_bytes(here: &Path, there: &Path, names: &[String]) {
    for name in names {
        let (a, b) = (here.join("out").join(name), there.join("out").join(name));
        let (a, b) = (std::fs::read(&a).unwrap_or_else(|e| panic!("{}: {e}", a.display())), std::fs::read(&b).unwrap_or_else(|e| panic!("{}: {e}", b.display())));
        assert!(a == b, "{name} differs between the unsharded run and the merge");
    }
}

/// The files an output folder holds besides shards/.
fn outputs(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir.join("out"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n != "shards")
        .collect();
    names.sort();
    names
}

fn same_json(here: &Path, there: &Path, file: &str) {
    assert_same_json(&here.join("out").join(file), &there.join("out").join(file));
}

#[test]
fn a_fit_over_three_shards_merges_to_the_unsharded_fit() {
    let (here, there) = (common::Scratch::new("shards-fit-here"), common::Scratch::new("shards-fit-there"));
    sharded_and_unsharded(&here.0, &there.0, "fit", &problem("ex4"), 3, &["--starts", "13"]);
    let names = outputs(&here.0);
    assert_eq!(names, outputs(&there.0));
    same_json(&here.0, &there.0, "fit.json");
    let plots: Vec<String> = names.iter().filter(|n| n.ends_with(".svg") || n.ends_with(".csv")).cloned().collect();
    assert!(!plots.is_empty());
    same_bytes(&here.0, &there.0, &plots);
}

#[test]
fn a_profile_over_three_shards_merges_to_the_unsharded_profile() {
    let (here, there) = (common::Scratch::new("shards-profile-here"), common::Scratch::new("shards-profile-there"));
    // ex4 has two parameters: four sides over three shards, one shard with two.
    sharded_and_unsharded(&here.0, &there.0, "profile", &problem("ex4"), 3, &[]);
    let names = outputs(&here.0);
    assert_eq!(names, outputs(&there.0));
    same_json(&here.0, &there.0, "profile.json");
    // profile.md and the plots have no wall time in them: the same bytes.
    same_bytes(&here.0, &there.0, &names);
    let profile = json(&there.0.join("out/profile.json"));
    assert!(profile["parameters"][0]["points"].as_array().is_some_and(|p| p.len() >= 3));
}

#[test]
fn a_bootstrap_over_four_shards_merges_to_the_unsharded_bootstrap() {
    let (here, there) = (common::Scratch::new("shards-bootstrap-here"), common::Scratch::new("shards-bootstrap-there"));
    sharded_and_unsharded(&here.0, &there.0, "bootstrap", &problem("ex4"), 4, &["--runs", "22", "--seed", "5"]);
    assert_eq!(outputs(&here.0), outputs(&there.0));
    same_json(&here.0, &there.0, "bootstrap.json");
    let b = json(&there.0.join("out/bootstrap.json"));
    assert_eq!(b["runs"], 22);
    assert_eq!(b["finished"], 22);
    assert!(b.get("incomplete").is_none());
}

/// A copy of ex4's problem and data in `scratch` (problems/, datasets/), for tests that edit them.
fn copied_ex4(scratch: &common::Scratch) -> PathBuf {
    let root = common::root();
    std::fs::create_dir_all(scratch.path("problems")).unwrap();
    std::fs::create_dir_all(scratch.path("datasets")).unwrap();
    std::fs::copy(root.join("problems/ex4.toml"), scratch.path("problems/ex4.toml")).unwrap();
    std::fs::copy(root.join("datasets/ex4_profile.csv"), scratch.path("datasets/ex4_profile.csv")).unwrap();
    scratch.path("problems/ex4.toml")
}

fn shard(dir: &Path, command: &str, spec: &str, options: &[&str]) {
    let mut args = vec![command, "problems/ex4.toml", "--out", "out", "--quiet", "--shard", spec];
    args.extend_from_slice(options);
    assert_success(&ident(dir, &args));
}

#[test]
fn the_merge_refuses_shards_of_another_setting_version_or_problem_naming_the_shard() {
    let scratch = common::Scratch::new("shards-refused");
    let toml = copied_ex4(&scratch);
    let dir = &scratch.0;
    // Another setting.
    shard(dir, "fit", "0/2", &["--starts", "6"]);
    shard(dir, "fit", "1/2", &["--starts", "7"]);
    assert_failure(&ident(dir, &["merge", "out"]), &["1-of-2.json", "setting starts is 7, not 6"]);
    assert!(!scratch.path("out/fit.json").exists());
    // A rerun of a shard into a folder that holds its file of another run is refused before it
    // does any work, rather than mixing the two.
    let rerun = ident(dir, &["fit", "problems/ex4.toml", "--out", "out", "--quiet", "--shard", "1/2", "--starts", "6"]);
    assert_failure(&rerun, &["1-of-2.json", "setting starts is 7, not 6", "remove it"]);
    let one = scratch.path("out/shards/1-of-2.json");
    std::fs::remove_file(&one).unwrap();
    shard(dir, "fit", "1/2", &["--starts", "6"]);
    assert_success(&ident(dir, &["merge", "out", "--quiet"]));
    // Another version of ident.
    let mut file = json(&one);
    let version = file["ident_version"].as_str().unwrap().to_string();
    file["ident_version"] = Value::from("0.0.1");
    std::fs::write(&one, serde_json::to_string(&file).unwrap()).unwrap();
    assert_failure(&ident(dir, &["merge", "out"]), &["1-of-2.json", &format!("made by ident 0.0.1, not {version}")]);
    // Another problem: the data file edited between the shards.
    std::fs::remove_file(&one).unwrap();
    let data = scratch.path("datasets/ex4_profile.csv");
    let mut text = std::fs::read_to_string(&data).unwrap();
    text.push('\n');
    std::fs::write(&data, &text).unwrap();
    shard(dir, "fit", "1/2", &["--starts", "6"]);
    assert_failure(&ident(dir, &["merge", "out"]), &["1-of-2.json", "digest differs"]);
    // The problem edited after both shards ran: the merge would not fit what they fitted.
    std::fs::remove_file(scratch.path("out/shards/0-of-2.json")).unwrap();
    shard(dir, "fit", "0/2", &["--starts", "6"]);
    assert_success(&ident(dir, &["merge", "out", "--quiet"]));
    let mut problem = std::fs::read_to_string(&toml).unwrap();
    problem.push_str("\n# edited\n");
    std::fs::write(&toml, problem).unwrap();
    assert_failure(&ident(dir, &["merge", "out"]), &["changed since the shards ran", "ex4.toml"]);
    // A shard of another command in the same folder.
    let other = common::Scratch::new("shards-refused-command");
    copied_ex4(&other);
    shard(&other.0, "fit", "0/2", &[]);
    shard(&other.0, "bootstrap", "1/2", &["--runs", "4"]);
    assert_failure(&ident(&other.0, &["merge", "out"]), &["1-of-2.json", "`ident bootstrap`, not `ident fit`"]);
}

/// The missing units listed in `value`, which must be marked incomplete.
fn missing_units(value: &Value) -> Vec<u64> {
    assert_eq!(value["incomplete"], Value::Bool(true), "{value}");
    value["missing_units"].as_array().expect("missing_units").iter().map(|u| u.as_u64().unwrap()).collect()
}

fn top_of(path: &Path, lines: usize) -> Vec<String> {
    std::fs::read_to_string(path).unwrap().lines().take(lines).map(str::to_string).collect()
}

#[test]
fn a_missing_shard_is_named_and_partial_marks_each_result_incomplete() {
    let scratch = common::Scratch::new("shards-missing");
    copied_ex4(&scratch);
    let dir = &scratch.0;
    for (command, options, report, units) in [
        ("fit", vec!["--starts", "9"], "report.md", 9u64),
        ("profile", vec![], "profile.md", 4),
        ("bootstrap", vec!["--runs", "9"], "bootstrap.md", 9),
    ] {
        let _ = std::fs::remove_dir_all(scratch.path("out"));
        shard(dir, command, "0/3", &options);
        shard(dir, command, "2/3", &options);
        let refusal = ident(dir, &["merge", "out"]);
        let line = assert_failure(&refusal, &["1-of-3.json", "--partial"]);
        assert!(!line.contains("0-of-3") && !line.contains("2-of-3"), "{line}");
        let merged = ident(dir, &["merge", "out", "--partial"]);
        assert_success(&merged);
        assert!(merged.stdout.contains("1-of-3.json: missing"), "{}", merged.stdout);
        let file = format!("out/{command}.json");
        let value = json(&scratch.path(&file));
        // Shard 1 of 3 does the units u with u mod 3 = 1.
        let expected: Vec<u64> = (0..units).filter(|u| u % 3 == 1).collect();
        assert_eq!(missing_units(&value), expected, "{command}");
        let top = top_of(&scratch.path(&format!("out/{report}")), 6);
        assert!(top.iter().any(|l| l.starts_with("**Incomplete:**")), "{command}: {top:?}");
        match command {
            "fit" => assert_eq!(value["multistart"]["starts"], 6),
            "bootstrap" => assert_eq!(value["finished"], 6),
            // Parameter 0's upper side (unit 1) is missing: its interval is open above.
            _ => assert!(value["parameters"][0]["ci95"][1].is_null() && !value["parameters"][0]["ci95"][0].is_null(), "{value}"),
        }
    }
}

/// A check merged with a shard missing judges the problems that are there and says which were
/// not checked; the status is a failure, since not every expectation was checked.
#[test]
fn a_partial_merge_of_a_check_names_the_problems_not_checked() {
    let scratch = common::Scratch::new("shards-check");
    let (ex1, ex2) = (problem("ex1"), problem("ex2"));
    for k in ["0/2", "1/2"] {
        assert_success(&ident(&scratch.0, &["check", &ex1, &ex2, "--out", "out", "--shard", k]));
    }
    let whole = ident(&scratch.0, &["merge", "out"]);
    assert_success(&whole);
    assert!(whole.stdout.lines().last().is_some_and(|l| l.ends_with(" passed, 0 failed")), "{}", whole.stdout);
    std::fs::remove_file(scratch.path("out/shards/1-of-2.json")).unwrap();
    let partial = ident(&scratch.0, &["merge", "out", "--partial"]);
    assert_eq!(partial.code, Some(1), "{}", partial.stdout);
    assert!(partial.stdout.contains(&format!("{ex2}: not checked: missing from the merged shards")), "{}", partial.stdout);
    assert!(partial.stdout.contains("ex1 "), "{}", partial.stdout);
}
