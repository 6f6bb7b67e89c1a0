//! Multistart on ex1 (reaction wheel, true k = 3.14097, b = 2.71672; datasets/README.md).
//!
//! - Wide bounds, six decades per parameter in log scale, 20 starts: a good share of the starts
//!   must reach the best objective, and the best must be the truth's minimum (within ex1's
//!   [expect] tolerance of four standard errors). The count of starts that reach the best is
//!   recounted here from the final objectives.
//! - b in linear scale over [-20, 30]: with b < 0 the quadratic damper on disk 2 feeds energy in,
//!   omega2' = (k (theta1 - theta2) + |b| omega2 |omega2|) / J2, whose solution blows up in finite
//!   time (about J2 / (|b| omega2), under a second here), so no integration over the 10 s of data
//!   can succeed. The starts drawn there must be recorded as failed, with the integrator's
//!   reason, and the fit must still succeed from the others.

mod common;

use common::{parameter, Scratch};
use ident::fit::FitRun;

const K: f64 = 3.14097;
const B: f64 = 2.71672;

/// ex1 with the given parameter tables, reading the shipped data.
fn ex1_variant(parameters: &str) -> String {
    let data = common::root().join("datasets").join("ex1_accelerometers.csv");
    format!(
        r#"name = "ex1-variant"
[model]
kind = "reaction_wheel"
options = {{ damper = "quadratic", damper_on = "disk2" }}
{parameters}
[[experiments]]
name = "accelerometers"
data = {data:?}
  [[experiments.observables]]
  output = "alpha1"
  sigma = 0.002
  [[experiments.observables]]
  output = "alpha2"
  sigma = 0.002
[solver]
rtol = 1e-8
atol = 1e-10
[fit]
seed = 1
"#
    )
}

/// The best estimate within ex1's [expect] tolerances (problems/ex1.toml: four standard errors).
fn assert_truth_found(run: &FitRun) {
    let (k, b) = (parameter(run, "k").estimate, parameter(run, "b").estimate);
    eprintln!("best: k {k:.6} (truth {K}), b {b:.6} (truth {B}), objective {:.4}", run.estimate.best.objective);
    assert!((k - K).abs() <= 5e-3 * K, "k = {k}");
    assert!((b - B).abs() <= 6e-3 * B, "b = {b}");
}

#[test]
fn wide_bounds_twenty_starts() {
    let scratch = Scratch::new("multistart-wide");
    let wide = r#"[[parameters]]
name = "k"
initial = 1.0
lower = 1e-3
upper = 1e3
scale = "log"
[[parameters]]
name = "b"
initial = 1.0
lower = 1e-3
upper = 1e3
scale = "log""#;
    let problem = scratch.problem("wide.toml", &ex1_variant(wide));
    let run = common::fit_with(&problem, 20);
    let summary = &run.estimate.multistart;
    assert_eq!(summary.starts, 20);
    assert_eq!(summary.final_values.len(), 20);
    let best = run.estimate.best.objective;
    for (s, v) in run.estimate.starts.iter().zip(&summary.final_values) {
        let outcome = match &s.outcome {
            Ok(f) => format!("objective {:.6e} at k {:.4e}, b {:.4e} ({}, {})", f.objective, f.p[0], f.p[1], f.termination, f.counters.iterations),
            Err(m) => format!("failed: {m}"),
        };
        eprintln!("start {:2} from k {:.4e}, b {:.4e}: {outcome}", s.index, s.start[0], s.start[1]);
        assert_eq!(*v, s.outcome.as_ref().ok().map(|f| f.objective), "start {}: final value", s.index);
    }
    // Recount: a start reaches the best when its objective is within 1e-6 max(1, |best|) of it
    // (SPEC.md's best_hits; distinct minima of a chi-square differ by O(1)).
    let hits = summary.final_values.iter().flatten().filter(|v| (*v - best).abs() <= 1e-6 * best.abs().max(1.0)).count();
    eprintln!(
        "{hits} of {} starts reach the best objective {best:.6} ({} converged, {} failed)",
        summary.starts, summary.converged, summary.failed
    );
    assert_eq!(hits, summary.best_hits, "best_hits");
    assert!(summary.final_values.iter().flatten().all(|v| *v >= best), "the best is the lowest final value");
    // Sensible: the minimum near the truth has a wide basin (starts three decades below the true
    // k and b reach it), but a start with a much stiffer shaft fits the 100 Hz accelerometer
    // oscillations with the wrong number of periods and stalls far up the chi-square surface.
    // Most starts must find the best, and the others must be visibly elsewhere, not nearly there.
    assert!(hits * 2 >= summary.starts, "only {hits} of {} starts reach the best", summary.starts);
    for v in summary.final_values.iter().flatten().filter(|v| (*v - best).abs() > 1e-6 * best.abs().max(1.0)) {
        assert!(*v > best + 1.0, "a start ended at {v}, next to the best {best} but not on it");
    }
    assert_truth_found(&run);
}

#[test]
fn a_start_that_cannot_be_integrated_fails_and_the_fit_goes_on() {
    let scratch = Scratch::new("multistart-failing");
    let signed = r#"[[parameters]]
name = "k"
initial = 1.0
lower = 0.1
upper = 30.0
scale = "log"
[[parameters]]
name = "b"
initial = 1.0
lower = -20.0
upper = 30.0"#;
    let problem = scratch.problem("signed.toml", &ex1_variant(signed));
    let run = common::fit_with(&problem, 8);
    let summary = &run.estimate.multistart;
    let mut failed = 0;
    for s in &run.estimate.starts {
        match &s.outcome {
            Ok(f) => eprintln!("start {} from k {:.4}, b {:+.4}: objective {:.4}", s.index, s.start[0], s.start[1], f.objective),
            Err(reason) => {
                failed += 1;
                eprintln!("start {} from k {:.4}, b {:+.4}: failed: {reason}", s.index, s.start[0], s.start[1]);
                assert!(s.start[1] < 0.0, "start {} failed from b = {} > 0: {reason}", s.index, s.start[1]);
                assert!(reason.contains("integration failed"), "start {}: the reason does not name the integration: {reason}", s.index);
            }
        }
        if s.start[1] < 0.0 {
            assert!(s.outcome.is_err(), "start {} from b = {} < 0 did not fail", s.index, s.start[1]);
        }
    }
    eprintln!("{failed} of {} starts failed; {} reach the best", summary.starts, summary.best_hits);
    assert!(failed >= 1, "no start was drawn where b < 0");
    assert_eq!(summary.failed, failed, "failed count");
    assert!(summary.final_values.iter().filter(|v| v.is_none()).count() == failed, "failed starts have no final value");
    assert_truth_found(&run);
}
