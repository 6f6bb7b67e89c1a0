//! Bounds and linear constraints at the optimum, on ex2's data (nonlinear_rlc discharge, true
//! R1 = 100 ohm, L = 10 H; datasets/README.md).
//!
//! - An upper bound on L below its truth (9 H): the fit must end on the bound, inside the box,
//!   flagged at_bound, with the optimality conditions of a bound-constrained minimum (the loss
//!   still falls towards larger L, R1 stationary), and with the R1 a fit with L fixed at 9 finds.
//! - The constraint R1 - 12 L >= 0, which the truth (100 - 120 = -20) breaks: the fit must end on
//!   it, with the natural-unit left-hand side at 0 to 1e-9 (SPEC.md) and the loss gradient a
//!   non-negative multiple of the constraint's normal (Karush-Kuhn-Tucker).

mod common;

use common::{parameter, Scratch};
use ident::fit::FitRun;

/// ex2 with the given parameter tables, reading the shipped data.
fn ex2_variant(parameters: &str, extra: &str) -> String {
    let data = common::root().join("datasets").join("ex2_discharge.csv");
    format!(
        r#"name = "ex2-variant"
[model]
kind = "nonlinear_rlc"
options = {{ source = "none" }}
{parameters}
{extra}
[[experiments]]
name = "discharge"
data = {data:?}
  [[experiments.observables]]
  output = "Vc"
  sigma = 0.005
[solver]
rtol = 1e-8
atol = 1e-10
"#
    )
}

const R1_FREE: &str = r#"[[parameters]]
name = "R1"
initial = 50.0
lower = 10.0
upper = 1000.0
scale = "log""#;

/// The loss gradient with respect to the natural-unit parameters: LocalFit's gradient is in the
/// optimiser's scale, d/dlog10(p) = p ln(10) d/dp for log parameters.
fn natural_gradient(run: &FitRun) -> Vec<f64> {
    let best = &run.estimate.best;
    best.gradient.iter().zip(&best.p).map(|(g, p)| g / (p * std::f64::consts::LN_10)).collect()
}

#[test]
fn an_upper_bound_below_the_truth_is_where_the_fit_ends() {
    let scratch = Scratch::new("bounds");
    let bound = 9.0;
    let l_bounded = format!(
        r#"[[parameters]]
name = "L"
initial = 5.0
lower = 1.0
upper = {bound}
scale = "log""#
    );
    let problem = scratch.problem("bounded.toml", &ex2_variant(&format!("{R1_FREE}\n{l_bounded}"), ""));
    let run = common::fit_with(&problem, 3);
    let (r1, l) = (parameter(&run, "R1"), parameter(&run, "L"));
    let g = natural_gradient(&run);
    eprintln!(
        "bounded: R1 {:.9e} (at_bound {}), L {:.15e} (at_bound {}), upper {bound}; gradient dloss/dR1 {:.3e}, dloss/dL {:.3e}",
        r1.estimate, r1.at_bound, l.estimate, l.at_bound, g[0], g[1]
    );
    // Feasible: the step QP keeps every iterate inside the box; the estimate is 10^theta, so
    // allow the rounding of that one power (a few ulps).
    assert!(l.estimate <= bound * (1.0 + 1e-14), "L = {} is above its upper bound {bound}", l.estimate);
    // On the bound as SPEC.md's at_bound defines it: within 1e-6 of the range, log10 scale.
    let range = bound.log10() - 1.0_f64.log10();
    assert!((bound.log10() - l.estimate.log10()) <= 1e-6 * range, "L = {} is not on its bound {bound}", l.estimate);
    assert!(l.at_bound, "L is not flagged at_bound");
    assert!(!r1.at_bound, "R1 is flagged at_bound");
    // A bound-constrained minimum: the loss would still fall past the upper bound (its gradient
    // in L is negative), while it is stationary in the free R1. The scale of "stationary": the
    // gradient in L is O(sqrt(chi^2)) per unit, the one in R1 must be far below it.
    assert!(g[1] < 0.0, "the loss does not fall towards larger L: dloss/dL = {}", g[1]);
    let stationarity = (g[0] * r1.estimate).abs() / (g[1] * l.estimate).abs();
    eprintln!("bounded: |R1 dloss/dR1| / |L dloss/dL| = {stationarity:.2e}");
    assert!(stationarity < 1e-4, "R1 is not stationary: {stationarity:e}");

    // The same minimum by another road: L fixed at the bound, R1 alone estimated. The two
    // minimisers of one function of R1 differ by the stopping tolerances only (relative objective
    // change 1e-10 of chi^2 = 350, i.e. sqrt(3.5e-8) = 2e-4 standard errors); 1e-2 SE allows that.
    let l_fixed = format!("[[parameters]]\nname = \"L\"\ninitial = {bound}\nestimate = false");
    let fixed = scratch.problem("fixed.toml", &ex2_variant(&format!("{R1_FREE}\n{l_fixed}"), ""));
    let reference = common::fit_with(&fixed, 1);
    let r1_fixed = parameter(&reference, "R1");
    let z = (r1.estimate - r1_fixed.estimate) / r1_fixed.std_error;
    eprintln!("bounded: R1 with L fixed at {bound}: {:.9e}, difference {z:+.2e} SE", r1_fixed.estimate);
    assert!(z.abs() < 1e-2, "R1 {} against {} with L fixed: {z:e} SE", r1.estimate, r1_fixed.estimate);
}

#[test]
fn an_active_linear_constraint_holds_to_1e_9() {
    let scratch = Scratch::new("constraints");
    let l_free = r#"[[parameters]]
name = "L"
initial = 5.0
lower = 1.0
upper = 100.0
scale = "log""#;
    // The initial values (50, 5) break it too (50 - 60 = -10): the start is projected first.
    let constraint = "[[constraints]]\nexpr = \"R1 - 12*L >= 0\"";
    let problem = scratch.problem("constrained.toml", &ex2_variant(&format!("{R1_FREE}\n{l_free}"), constraint));
    let run = common::fit_with(&problem, 3);
    let p = &run.estimate.best.p;
    let lhs = p[0] - 12.0 * p[1];
    let reported = &run.estimate.constraints;
    assert_eq!(reported.len(), 1, "one constraint reported");
    eprintln!(
        "constrained: R1 {:.12e}, L {:.12e}, R1 - 12 L = {lhs:.3e} (reported {:.3e}, active {})",
        p[0], p[1], reported[0].value, reported[0].active
    );
    assert!(lhs >= -1e-9, "R1 - 12 L = {lhs:e} breaks the constraint");
    // Active: the unconstrained optimum (100, 10) lies 20 ohm on the wrong side, so the fit must
    // end on the constraint, not merely near it.
    assert!(lhs <= 1e-9 * p[0].max(1.0), "R1 - 12 L = {lhs:e}: the fit stopped off the constraint");
    assert!(reported[0].active, "the constraint is not flagged active");
    assert!((reported[0].value - lhs).abs() <= 1e-9, "reported lhs {} against {lhs}", reported[0].value);
    // Karush-Kuhn-Tucker for a minimum subject to a.p >= b: grad loss = lambda a with lambda >= 0,
    // a = (1, -12) (lowering R1 - 12 L, towards the unconstrained optimum, lowers the loss). The gradient's component across the normal is
    // what the local run leaves of the stationarity in the constraint's tangent.
    let g = natural_gradient(&run);
    let normal = [1.0_f64, -12.0];
    let norm = (normal[0] * normal[0] + normal[1] * normal[1]).sqrt();
    let along = (g[0] * normal[0] + g[1] * normal[1]) / norm;
    let across = (g[0] * normal[1] - g[1] * normal[0]) / norm;
    eprintln!("constrained: gradient along the normal {along:.4e}, across it {across:.3e}");
    assert!(along > 0.0, "the loss gradient points away from the constraint's normal: {along}");
    assert!(across.abs() <= 1e-4 * along.abs(), "not stationary along the constraint: {across:e} against {along:e}");
}
