//! Robust losses against gross outliers: ex4's data (dc_motor_drive, omega2 at 10 Hz, sigma
//! 2e-4 rad/s, truth Km = 16.70678, R = 227.92970; datasets/README.md) with 5% of the rows
//! (15 of 301, chosen by a seeded generator) moved by +-30 sigma, random signs.
//!
//! l1 and huber must recover Km and R within 4 of their standard errors on clean data: the clean
//! l2 fit of ex4 has SE/Km = 1.3e-2, SE/R = 1.5e-2 (problems/ex4.toml); a robust estimator on the
//! 95% clean Gaussian rows loses efficiency (l1: 2/pi, SE x 1.25; huber at delta 1.345: 0.95, SE
//! x 1.03) and 5% of the rows (SE x 1.03), so 4 x 1.25 x 1.03 of the clean SE covers both. l2
//! takes the outliers at full weight: each is worth 900 rows' worth of chi-square, and the fit
//! must be pulled several times further than either robust fit.

mod common;

use common::{parameter, Scratch};
use ident::fit::FitRun;
use rand::rngs::StdRng;
use rand::seq::index;
use rand::{Rng, SeedableRng};

const KM: f64 = 16.70678;
const R: f64 = 227.92970;
const SIGMA: f64 = 2e-4;
/// Relative standard errors of the clean l2 fit (problems/ex4.toml).
const SE_KM: f64 = 1.3e-2;
const SE_R: f64 = 1.5e-2;
/// 4 standard errors, l1's efficiency loss (the worse of the two) and the 5% lost rows.
const ALLOWED: f64 = 4.0 * 1.25 * 1.03;

/// ex4's data with `count` rows moved by +-`size` sigma; returns the CSV text and the rows.
fn contaminate(count: usize, size: f64, seed: u64) -> (String, Vec<usize>) {
    let path = common::root().join("datasets").join("ex4_profile.csv");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    assert_eq!(lines[0], "t,omega2", "ex4's data header");
    let n = lines.len() - 1;
    let mut rng = StdRng::seed_from_u64(seed);
    let mut rows = index::sample(&mut rng, n, count).into_vec();
    rows.sort_unstable();
    for &row in &rows {
        let line = &mut lines[row + 1];
        let (t, y) = line.split_once(',').unwrap_or_else(|| panic!("row {row}: {line}"));
        let y: f64 = y.parse().unwrap_or_else(|e| panic!("row {row}: {e}"));
        let sign = if rng.random::<bool>() { 1.0 } else { -1.0 };
        *line = format!("{t},{}", y + sign * size * SIGMA);
    }
    (lines.join("\n") + "\n", rows)
}

fn problem_text(loss: &str) -> String {
    format!(
        r#"name = "ex4-{loss}"
[model]
kind = "dc_motor_drive"
[[parameters]]
name = "Km"
initial = 20.0
lower = 1.0
upper = 100.0
scale = "log"
[[parameters]]
name = "R"
initial = 200.0
lower = 10.0
upper = 2000.0
scale = "log"
[[experiments]]
name = "profile"
data = "outliers.csv"
  [[experiments.observables]]
  output = "omega2"
  sigma = {SIGMA:e}
[solver]
rtol = 1e-8
atol = 1e-10
[fit]
loss = "{loss}"
"#
    )
}

/// The larger of the two errors, in clean standard errors.
fn error_in_standard_errors(run: &FitRun) -> (f64, f64, f64) {
    let km = (parameter(run, "Km").estimate - KM) / KM / SE_KM;
    let r = (parameter(run, "R").estimate - R) / R / SE_R;
    (km, r, km.abs().max(r.abs()))
}

#[test]
fn l1_and_huber_resist_gross_outliers_that_pull_l2() {
    let scratch = Scratch::new("robust");
    let (csv, rows) = contaminate(15, 30.0, 45);
    scratch.write("outliers.csv", &csv);
    eprintln!("outlier rows: {rows:?}");
    let mut errors = Vec::new();
    for loss in ["l2", "l1", "huber"] {
        let problem = scratch.problem(&format!("{loss}.toml"), &problem_text(loss));
        let run = common::fit_with(&problem, 2);
        let (km, r, worst) = error_in_standard_errors(&run);
        eprintln!(
            "{loss:5}: Km {:.5} ({:+.2}%, {km:+.2} clean SE), R {:.4} ({:+.2}%, {r:+.2} clean SE); objective {:.2}, SEs Km {:.3e} R {:.3e} ({})",
            parameter(&run, "Km").estimate,
            100.0 * (parameter(&run, "Km").estimate / KM - 1.0),
            parameter(&run, "R").estimate,
            100.0 * (parameter(&run, "R").estimate / R - 1.0),
            run.estimate.best.objective,
            parameter(&run, "Km").std_error,
            parameter(&run, "R").std_error,
            run.estimate.uncertainty.covariance_kind,
        );
        errors.push((loss, worst));
    }
    let l2 = errors[0].1;
    for &(loss, worst) in &errors[1..] {
        assert!(worst <= ALLOWED, "{loss}: {worst:.2} clean standard errors from the truth (allowed {ALLOWED:.2})");
        assert!(l2 >= 3.0 * worst, "l2 ({l2:.2} SE) is not pulled several times further than {loss} ({worst:.2} SE)");
    }
}
