//! `ident slurm` against a real Slurm cluster (SPEC.md "Runs spread over a cluster"): runs
//! submitted as job arrays, waited for with squeue and judged by scontrol, must merge to exactly
//! the outputs of the same command run unsharded on this machine; a shard stopped by SIGTERM and
//! resubmitted with --resume must not change a number; a missing shard must stop the merge.
//!
//! The cluster is the one `.ci/slurm-cluster start` brings up (SLURM_CONF pointing at its
//! configuration). Without a reachable cluster the tests say so on stderr and pass, unless
//! IDENT_SLURM_TESTS=required (as `.ci/run` sets it), which makes a missing cluster a failure.

mod cli_support;
mod common;

use std::io::Write as _;
use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

use serde_json::Value;

use cli_support::{assert_failure, assert_same_json, assert_success, ident, ident_with_env, json, Run};

/// How long a whole submitted run may take before the test gives up. The runs here need a few
/// CPU-seconds each; the bound leaves room for the other tests' jobs queued on the same two
/// CPUs and for a machine loaded by compilations.
const RUN_BOUND: Duration = Duration::from_secs(600);

/// Whether the tests may use a cluster: true when `sinfo` answers; otherwise false with the
/// reason on stderr (written past the test harness' capture, so that a skip is seen), or a
/// failure when IDENT_SLURM_TESTS=required.
fn cluster() -> bool {
    let answer = Command::new("sinfo").args(["-h", "-o", "%t"]).output();
    let reason = match answer {
        Ok(out) if out.status.success() && !String::from_utf8_lossy(&out.stdout).trim().is_empty() => return true,
        // sinfo explains itself over several lines; the last says what it could not do.
        Ok(out) => format!("sinfo failed: {}", String::from_utf8_lossy(&out.stderr).trim().lines().last().unwrap_or("no message")),
        Err(e) => format!("sinfo cannot run: {e}"),
    };
    if std::env::var("IDENT_SLURM_TESTS").is_ok_and(|v| v == "required") {
        panic!("IDENT_SLURM_TESTS=required but no Slurm cluster answers ({reason}); start one with .ci/slurm-cluster start and export SLURM_CONF");
    }
    let _ = writeln!(
        std::io::stderr(),
        "skipped: no Slurm cluster ({reason}); run `.ci/slurm-cluster start` and export SLURM_CONF to run the Slurm tests"
    );
    false
}

/// Submitted jobs, cancelled when the test ends, so that a failing test leaves nothing queued
/// or running on the cluster (scancel of a finished job does nothing).
struct Submitted(Vec<String>);

impl Drop for Submitted {
    fn drop(&mut self) {
        if !self.0.is_empty() {
            let _ = Command::new("scancel").args(&self.0).output();
        }
    }
}

/// The job ids `ident slurm --submit` printed: the array's (none when every shard was
/// finished) and the merge's.
fn submitted(run: &Run) -> (Option<String>, String) {
    let id = |prefix: &str| {
        run.stdout.lines().find_map(|l| l.strip_prefix(prefix).and_then(|rest| rest.split(':').next()).map(str::to_string))
    };
    let merge = id("merge job ").unwrap_or_else(|| panic!("no merge job id in:\n{}", run.stdout));
    (id("array job "), merge)
}

/// As [`submitted`], the jobs also kept in `guard` for cancelling.
fn submitted_into(run: &Run, guard: &mut Submitted) -> (Option<String>, String) {
    let (array, merge) = submitted(run);
    guard.0.extend(array.iter().cloned());
    guard.0.push(merge.clone());
    (array, merge)
}

/// Waits until none of `jobs` is pending or running (bounded by RUN_BOUND).
fn wait_for(jobs: &[&str]) {
    let clock = Instant::now();
    loop {
        let out = Command::new("squeue").args(["-h", "-o", "%i %T", "-j", &jobs.join(",")]).output().expect("squeue runs");
        let listed = String::from_utf8_lossy(&out.stdout).trim().to_string();
        if listed.is_empty() {
            return;
        }
        assert!(clock.elapsed() < RUN_BOUND, "jobs {jobs:?} still queued after {RUN_BOUND:?}:\n{listed}");
        std::thread::sleep(Duration::from_millis(500));
    }
}

/// The states scontrol records for `job` (one per task of an array), e.g. ["COMPLETED"].
fn states(job: &str) -> Vec<String> {
    let out = Command::new("scontrol").args(["show", "job", "-o", job]).output().expect("scontrol runs");
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| l.split_whitespace().find_map(|w| w.strip_prefix("JobState=")).map(str::to_string))
        .collect()
}

fn same_json(sharded: &Path, unsharded: &Path, file: &str) {
    assert_same_json(&sharded.join(file), &unsharded.join(file));
}

fn problem(name: &str) -> String {
    common::root().join("problems").join(format!("{name}.toml")).to_string_lossy().into_owned()
}

/// Submits `ident slurm COMMAND P --shards N --out DIR --submit -- OPTIONS`, waits for the
/// array and the merge, and checks that every job completed.
fn run_on_the_cluster(dir: &Path, command: &str, problem: &str, shards: usize, options: &[&str]) {
    let out = dir.to_string_lossy();
    let shards = shards.to_string();
    let mut args = vec!["slurm", command, problem, "--shards", &shards, "--out", &out, "--submit", "--"];
    args.extend_from_slice(options);
    let run = ident(&common::root(), &args);
    assert_success(&run);
    let mut guard = Submitted(Vec::new());
    let (array, merge) = submitted_into(&run, &mut guard);
    let array = array.expect("an array job");
    wait_for(&[&array, &merge]);
    let merged = std::fs::read_to_string(dir.join("slurm/merge.log")).unwrap_or_default();
    assert!(states(&array).iter().all(|s| s == "COMPLETED"), "array {array}: {:?}", states(&array));
    assert_eq!(states(&merge), ["COMPLETED"], "merge job {merge}; its log:\n{merged}");
}

/// The same command unsharded, on this machine, from the same folder.
fn run_here(dir: &Path, command: &str, problem: &str, options: &[&str]) {
    let out = dir.to_string_lossy();
    let mut args = vec![command, problem, "--out", &out];
    args.extend_from_slice(options);
    assert_success(&ident(&common::root(), &args));
}

/// A fresh folder, removed when the returned value is dropped.
fn scratch(tag: &str) -> common::Scratch {
    common::Scratch::new(tag)
}

#[test]
fn a_fit_over_four_shards_equals_the_unsharded_fit_bit_for_bit() {
    if !cluster() {
        return;
    }
    let (kept, kept_here) = (scratch("slurm-fit"), scratch("slurm-fit-here"));
    let (sharded, unsharded) = (kept.0.clone(), kept_here.0.clone());
    run_on_the_cluster(&sharded, "fit", &problem("ex4"), 4, &["--starts", "40"]);
    run_here(&unsharded, "fit", &problem("ex4"), &["--starts", "40", "--quiet"]);
    same_json(&sharded, &unsharded, "fit.json");
    assert_eq!(std::fs::read(sharded.join("residuals.csv")).unwrap(), std::fs::read(unsharded.join("residuals.csv")).unwrap());
    let fit = json(&sharded.join("fit.json"));
    assert_eq!(fit["multistart"]["starts"], 40);
    // One log per shard at the promised place, each saying which shard it ran.
    for k in 0..4 {
        let log = std::fs::read_to_string(sharded.join(format!("slurm/shard-{k}-of-4.log"))).unwrap();
        assert!(log.starts_with(&format!("shard {k}/4 on ")), "{log}");
    }
    // Nothing but the command's outputs, its shards and the Slurm folder in DIR.
    for entry in std::fs::read_dir(&sharded).unwrap() {
        let name = entry.unwrap().file_name().to_string_lossy().into_owned();
        let expected = ["fit.json", "report.md", "residuals.csv", "shards", "slurm"].contains(&name.as_str()) || name.ends_with(".svg");
        assert!(expected, "unexpected {name} in the output folder");
    }
}

#[test]
fn a_profile_over_four_shards_equals_the_unsharded_profile() {
    if !cluster() {
        return;
    }
    let (kept, kept_here) = (scratch("slurm-profile"), scratch("slurm-profile-here"));
    let (sharded, unsharded) = (kept.0.clone(), kept_here.0.clone());
    run_on_the_cluster(&sharded, "profile", &problem("ex4"), 4, &[]);
    run_here(&unsharded, "profile", &problem("ex4"), &["--quiet"]);
    same_json(&sharded, &unsharded, "profile.json");
}

#[test]
fn a_bootstrap_over_four_shards_equals_the_unsharded_bootstrap() {
    if !cluster() {
        return;
    }
    let (kept, kept_here) = (scratch("slurm-bootstrap"), scratch("slurm-bootstrap-here"));
    let (sharded, unsharded) = (kept.0.clone(), kept_here.0.clone());
    run_on_the_cluster(&sharded, "bootstrap", &problem("ex4"), 4, &["--runs", "40", "--seed", "7"]);
    run_here(&unsharded, "bootstrap", &problem("ex4"), &["--runs", "40", "--seed", "7", "--quiet"]);
    same_json(&sharded, &unsharded, "bootstrap.json");
    assert_eq!(json(&sharded.join("bootstrap.json"))["runs"], 40);
}

#[test]
fn a_shard_stopped_by_sigterm_and_resubmitted_changes_nothing() {
    if !cluster() {
        return;
    }
    let (kept, kept_here) = (scratch("slurm-resume"), scratch("slurm-resume-here"));
    let (sharded, unsharded) = (kept.0.clone(), kept_here.0.clone());
    let out = sharded.to_string_lossy().into_owned();
    let ex4 = problem("ex4");
    // 2000 starts of ex4, 500 a shard: several seconds of one CPU each, so that a shard is
    // still fitting when the signal comes a second after it started.
    let slurm = |extra: &str| {
        let mut args = vec!["slurm", "fit", &ex4, "--shards", "4", "--out", &out, extra, "--", "--starts", "2000"];
        args.retain(|a| !a.is_empty());
        ident(&common::root(), &args)
    };
    let first = slurm("--submit");
    assert_success(&first);
    let mut guard = Submitted(Vec::new());
    let (array, merge) = submitted_into(&first, &mut guard);
    let array = array.expect("an array job");
    let task = format!("{array}_1");
    let log = sharded.join("slurm/shard-1-of-4.log");
    let clock = Instant::now();
    while !std::fs::read_to_string(&log).is_ok_and(|l| l.contains("shard 1/4 on")) {
        assert!(clock.elapsed() < RUN_BOUND, "shard 1 never started");
        std::thread::sleep(Duration::from_millis(100));
    }
    std::thread::sleep(Duration::from_secs(1));
    // --batch: the signal goes to the batch script, which `exec` made ident itself. scancel's
    // own status is not judged: Slurm 22.05 answers 229 ("already completing") when the job ends
    // on the signal before scancel returns. What the shard did is judged below.
    let _ = Command::new("scancel").args(["--batch", "--signal=TERM", &task]).output().expect("scancel runs");
    wait_for(&[&array, &merge]);
    let stopped = json(&sharded.join("shards/1-of-4.json"));
    assert_eq!(stopped["interrupted"], Value::Bool(true), "shard 1 finished before the signal: the test proves nothing");
    assert!(states(&task).iter().all(|s| s != "COMPLETED"), "{task}: {:?}", states(&task));
    // The merge can never run after a failed shard: cancelled, not left pending.
    assert_eq!(states(&merge), ["CANCELLED"], "merge job {merge}");
    assert!(!sharded.join("fit.json").exists(), "merged without shard 1");

    let again = slurm("--resume");
    assert_success(&again);
    assert!(again.stdout.contains(": 1 shard(s) of 4 (1)"), "only shard 1 is resubmitted:\n{}", again.stdout);
    let (array, merge) = submitted_into(&again, &mut guard);
    let array = array.expect("an array job");
    wait_for(&[&array, &merge]);
    assert_eq!(states(&merge), ["COMPLETED"], "merge after the resubmission");
    run_here(&unsharded, "fit", &ex4, &["--starts", "2000", "--quiet"]);
    same_json(&sharded, &unsharded, "fit.json");
    // A resubmission when every shard is finished submits the merge alone.
    let done = slurm("--resume");
    assert_success(&done);
    let (array, merge) = submitted_into(&done, &mut guard);
    assert_eq!(array, None, "{}", done.stdout);
    wait_for(&[&merge]);
    assert_eq!(states(&merge), ["COMPLETED"]);
}

#[test]
fn a_merge_with_a_missing_shard_names_it_and_partial_marks_the_result_incomplete() {
    if !cluster() {
        return;
    }
    let kept = scratch("slurm-missing");
    let sharded = kept.0.clone();
    run_on_the_cluster(&sharded, "fit", &problem("ex4"), 4, &["--starts", "40"]);
    std::fs::remove_file(sharded.join("shards/2-of-4.json")).unwrap();
    std::fs::remove_file(sharded.join("fit.json")).unwrap();
    let dir = sharded.to_string_lossy().into_owned();
    let refused = ident(&common::root(), &["merge", &dir]);
    assert_eq!(refused.code, Some(1), "{}", refused.stderr);
    let line = refused.stderr.trim_end();
    assert!(!line.contains('\n') && line.contains("2-of-4"), "{line}");
    assert!(!sharded.join("fit.json").exists(), "a refused merge wrote fit.json");
    let partial = ident(&common::root(), &["merge", &dir, "--partial"]);
    assert_success(&partial);
    let fit = json(&sharded.join("fit.json"));
    assert_eq!(fit["incomplete"], Value::Bool(true));
    // Shard 2 of 4 did the starts u with u mod 4 = 2.
    let missing: Vec<u64> = (0..40).filter(|u| u % 4 == 2).collect();
    let listed: Vec<u64> = fit["missing_units"].as_array().expect("missing_units").iter().map(|u| u.as_u64().unwrap()).collect();
    assert_eq!(listed, missing);
    assert_eq!(fit["multistart"]["starts"], 30);
}

// ---- without a cluster: the scripts, the submission protocol, the errors ----

/// Runs `ident args` from the repository with PATH holding only `path` (no Slurm there unless
/// the test put a stand-in in it).
fn ident_with_path(path: &Path, args: &[&str]) -> Run {
    ident_with_env(&common::root(), args, &[("PATH", path.as_os_str())])
}

/// A stand-in `sbatch` that records its arguments, one call a line, and answers `answer`
/// (`echo` arguments) with status `status`: on stdout when it succeeds, on stderr when it
/// fails, as sbatch does.
fn fake_sbatch(dir: &Path, answer: &str, status: i32) {
    let to = if status == 0 { "" } else { " >&2" };
    let script = format!("#!/bin/sh\necho \"$@\" >> {}/calls\necho {answer}{to}\nexit {status}\n", dir.display());
    let path = dir.join("sbatch");
    std::fs::write(&path, script).unwrap();
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o755)).unwrap();
}

#[test]
fn without_submit_the_scripts_are_written_into_dir_and_nothing_else() {
    let kept = scratch("slurm-write");
    let out = kept.0.join("run");
    let out_text = out.to_string_lossy().into_owned();
    let run = ident_with_path(&kept.0, &["slurm", "fit", &problem("ex4"), "--shards", "3", "--out", &out_text, "--cpus", "2", "--", "--starts", "9"]);
    assert_success(&run);
    let array = std::fs::read_to_string(out.join("slurm/array.sbatch")).unwrap();
    assert!(array.contains("#SBATCH --array=0-2\n") && array.contains("#SBATCH --cpus-per-task=2\n"), "{array}");
    assert!(array.contains(&format!("--starts 9 --out {out_text} --shard \"${{SLURM_ARRAY_TASK_ID}}/3\"")), "{array}");
    let merge = std::fs::read_to_string(out.join("slurm/merge.sbatch")).unwrap();
    assert!(merge.contains(&format!("merge {out_text}\n")), "{merge}");
    assert!(run.stdout.contains("sbatch --dependency=afterok:"), "{}", run.stdout);
    let mut written: Vec<String> = std::fs::read_dir(&kept.0).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    written.sort();
    assert_eq!(written, ["run"]);
    let mut scripts: Vec<String> = std::fs::read_dir(&out).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    scripts.sort();
    assert_eq!(scripts, ["slurm"]);
}

#[test]
fn submit_sends_the_array_then_the_merge_after_it() {
    let kept = scratch("slurm-fake");
    fake_sbatch(&kept.0, "4711\\;cluster", 0);
    let out = kept.0.join("run").to_string_lossy().into_owned();
    let run = ident_with_path(&kept.0, &["slurm", "fit", &problem("ex4"), "--shards", "2", "--out", &out, "--submit"]);
    assert_success(&run);
    let calls = std::fs::read_to_string(kept.0.join("calls")).unwrap();
    let calls: Vec<&str> = calls.lines().collect();
    assert_eq!(calls, [format!("--parsable {out}/slurm/array.sbatch"), format!("--parsable --dependency=afterok:4711 {out}/slurm/merge.sbatch")]);
    assert!(run.stdout.contains("array job 4711: 2 shard(s) of 2 (0-1)"), "{}", run.stdout);
    assert!(run.stdout.contains("merge job 4711: "), "{}", run.stdout);
}

#[test]
fn a_missing_or_failing_sbatch_is_one_line_and_exit_1() {
    let kept = scratch("slurm-errors");
    let out = kept.0.join("run").to_string_lossy().into_owned();
    let ex4 = problem("ex4");
    let run = ident_with_path(&kept.0, &["slurm", "fit", &ex4, "--shards", "2", "--out", &out, "--submit"]);
    assert_failure(&run, &["sbatch is not on PATH", "array.sbatch"]);
    fake_sbatch(&kept.0, "sbatch: error: Batch job submission failed: Invalid partition name specified", 1);
    let run = ident_with_path(&kept.0, &["slurm", "fit", &ex4, "--shards", "2", "--out", &out, "--submit", "--partition", "nosuch"]);
    assert_failure(&run, &["sbatch", "failed", "Invalid partition name"]);
    fake_sbatch(&kept.0, "", 0);
    let run = ident_with_path(&kept.0, &["slurm", "fit", &ex4, "--shards", "2", "--out", &out, "--submit"]);
    assert_failure(&run, &["printed no job id"]);
}

#[test]
fn bad_requests_are_refused_before_anything_is_submitted() {
    let kept = scratch("slurm-refused");
    fake_sbatch(&kept.0, "1", 0);
    let out = kept.0.join("run").to_string_lossy().into_owned();
    let (ex4, ex1) = (problem("ex4"), problem("ex1"));
    for (args, says) in [
        (vec!["--", "--strats", "4"], vec!["ident fit would refuse", "--strats"]),
        (vec!["--", "--out", "elsewhere"], vec!["--out after `--`"]),
        (vec!["--signal", "USR1@60"], vec!["--signal", "TERM or INT"]),
        (vec!["--time", "1h"], vec!["--time"]),
        (vec!["--mem", "4GB"], vec!["--mem"]),
        (vec!["--partition", "a b"], vec!["--partition"]),
    ] {
        let mut line = vec!["slurm", "fit", ex4.as_str(), "--shards", "2", "--out", out.as_str(), "--submit"];
        if args[0] == "--" {
            line.extend(args.iter().copied());
        } else {
            line.splice(3..3, args.iter().copied());
        }
        let run = ident_with_path(&kept.0, &line);
        assert_failure(&run, &says);
    }
    let run = ident_with_path(&kept.0, &["slurm", "compare", &ex4, "--shards", "2", "--out", &out]);
    assert_failure(&run, &["two or more"]);
    let run = ident_with_path(&kept.0, &["slurm", "fit", &ex4, &ex1, "--shards", "2", "--out", &out]);
    assert_failure(&run, &["one problem file"]);
    let spaced = kept.0.join("a run").to_string_lossy().into_owned();
    let run = ident_with_path(&kept.0, &["slurm", "fit", &ex4, "--shards", "2", "--out", &spaced]);
    assert_failure(&run, &["a run", "#SBATCH"]);
    assert!(!kept.0.join("calls").exists(), "sbatch was called");
    // A problem file at fault is named as every command names it.
    let bad = kept.0.join("bad.toml");
    std::fs::write(&bad, "name = \"x\"\n").unwrap();
    let run = ident_with_path(&kept.0, &["slurm", "fit", &bad.to_string_lossy(), "--shards", "2", "--out", &out]);
    assert_failure(&run, &["bad.toml"]);
    // Wrong usage is clap's: exit 2.
    let run = ident_with_path(&kept.0, &["slurm", "fit", &ex4, "--shards", "0"]);
    assert_eq!(run.code, Some(2), "{}", run.stderr);
}
