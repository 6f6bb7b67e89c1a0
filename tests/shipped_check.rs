//! `ident check` on every shipped problem: the regression test of recovered parameters.

use std::process::Command;

#[test]
fn every_shipped_problem_recovers_its_expected_parameters() {
    let out = Command::new(env!("CARGO_BIN_EXE_ident"))
        .arg("check")
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("ident runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "ident check failed:\n{stdout}\n{stderr}");
    // Two estimated parameters in each of the six problems of built-in models and in
    // ex4-equations and mass-spring, three in heated-block, the 40 conductivities of ex3-field,
    // and of the PEtab benchmark problems five of petab-boehm, eight of petab-brannmark and
    // three of petab-elowitz, each with an [expect] entry.
    let last = stdout.lines().last().unwrap_or_default();
    assert_eq!(last, "75 passed, 0 failed", "{stdout}");
    assert_eq!(stdout.lines().filter(|l| l.ends_with(" ok")).count(), 75, "{stdout}");
}
