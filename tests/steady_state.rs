//! Steady states (`ident::ode::steady_state`) against closed forms: a linear cascade, Michaelis-
//! Menten production and degradation (also from a start where Newton fails and integration takes
//! over), and A <-> B, whose Jacobian is singular (A + B is conserved) and whose steady state
//! depends on the start. Sensitivities against the closed forms' derivatives and against finite
//! differences of the steady states themselves; the adjoint's gradient against both.

mod common;

use common::Scratch;
use ident::model::Model;
use ident::ode::steady_state::{steady_state, steady_state_gradient, Route, SteadyState, SteadyStateOptions};
use ident::ode::{FailureReason, SensitivitySeeds};
use ident::problem::Problem;

/// A model written as equations, inside a minimal problem (one sample, unused here).
fn model(scratch: &Scratch, states: &str, parameters: &str, equations: &str) -> Problem {
    let first = states.split('=').next().unwrap().trim().trim_start_matches('{').trim();
    scratch.write("x.csv", &format!("t,{first}\n1,0\n2,0\n"));
    scratch.problem(
        "p.toml",
        &format!(
            r#"name = "steady"
[model]
states = {states}
parameters = {parameters}
equations = {equations}

[[experiments]]
name = "run"
data = "x.csv"
  [[experiments.observables]]
  output = "{first}"
  sigma = 1.0
"#
        ),
    )
}

/// Every parameter's direction, then every state's.
fn all_directions(n: usize, np: usize) -> SensitivitySeeds {
    let mut seeds = SensitivitySeeds::default();
    for k in 0..np {
        let mut dp = vec![0.0; np];
        dp[k] = 1.0;
        seeds.s0.push(vec![0.0; n]);
        seeds.dp.push(dp);
    }
    for i in 0..n {
        let mut s0 = vec![0.0; n];
        s0[i] = 1.0;
        seeds.s0.push(s0);
        seeds.dp.push(vec![0.0; np]);
    }
    seeds
}

fn solve(model: &dyn Model, p: &[f64], start: &[f64], options: &SteadyStateOptions) -> SteadyState {
    let n = start.len();
    steady_state(model, p, start, Some(&all_directions(n, p.len())), options).unwrap_or_else(|e| panic!("{e}"))
}

/// `|a - b| <= tol (|b| + scale)`.
fn close(a: f64, b: f64, tol: f64, scale: f64, what: &str) {
    assert!((a - b).abs() <= tol * (b.abs() + scale), "{what}: {a} vs {b}");
}

/// Checks one problem: the state, every sensitivity (directions: parameters, then the start)
/// against `want_s[direction][state]`, the same by central differences of the steady states at
/// rtol 1e-12, and the adjoint gradient of `Phi = w . x_ss` against the sensitivities.
///
/// Tolerances. Newton's last step leaves an error of the square of one within the tolerance
/// (rtol 1e-10 here); the integration's state is within atol + rtol |x| of a zero of f, i.e.
/// about rtol |x| / (slowest rate) away from the steady state (rates of order one here), plus its
/// global error, a few rtol: 1e-7 relative holds either. The differences: steps of 1e-5
/// relative, truncation 1e-10, and the noise of solves at rtol 1e-12 divided by the step, 1e-7;
/// 1e-5 holds both. The adjoint and the sensitivities are exact derivatives of the same
/// computation where Newton gives the state; by integration, of two integrations at rtol 1e-10
/// with different steps (the forward one also controls the sensitivities): 1e-7.
fn check(model: &dyn Model, p: &[f64], start: &[f64], want_x: &[f64], want_s: &[Vec<f64>], route: fn(Route) -> bool) -> SteadyState {
    let (n, np) = (start.len(), p.len());
    let options = SteadyStateOptions { rtol: 1e-10, atol: 1e-14, ..SteadyStateOptions::default() };
    let state = solve(model, p, start, &options);
    eprintln!("route {:?}, x {:?}, {:?}", state.route, state.x, state.stats);
    assert!(route(state.route), "route {:?}", state.route);
    let size = want_x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    for i in 0..n {
        close(state.x[i], want_x[i], 1e-7, 0.0, &format!("x[{i}]"));
    }
    for (d, want) in want_s.iter().enumerate() {
        for i in 0..n {
            close(state.sensitivities[d][i], want[i], 1e-7, size * 1e-3, &format!("direction {d}, state {i}"));
        }
    }
    // Finite differences of the steady states themselves.
    let tight = SteadyStateOptions { rtol: 1e-12, atol: 1e-16, ..SteadyStateOptions::default() };
    for d in 0..np + n {
        let shifted = |sign: f64| {
            let (mut q, mut s) = (p.to_vec(), start.to_vec());
            let h = if d < np { 1e-5 * p[d].abs() } else { 1e-5 * start[d - np].abs().max(1.0) };
            if d < np { q[d] += sign * h } else { s[d - np] += sign * h }
            (steady_state(model, &q, &s, None, &tight).unwrap().x, h)
        };
        let ((up, h), (down, _)) = (shifted(1.0), shifted(-1.0));
        for i in 0..n {
            let fd = (up[i] - down[i]) / (2.0 * h);
            close(state.sensitivities[d][i], fd, 1e-5, size * 1e-3, &format!("fd, direction {d}, state {i}"));
        }
    }
    // The adjoint of w . x_ss.
    let w: Vec<f64> = (0..n).map(|i| 1.0 + 0.5 * i as f64).collect();
    let g = steady_state_gradient(model, p, start, &state, &w, &options).unwrap();
    for d in 0..np + n {
        let want: f64 = (0..n).map(|i| w[i] * state.sensitivities[d][i]).sum();
        let got = if d < np { g.p[d] } else { g.x0[d - np] };
        let scale: f64 = w.iter().sum::<f64>() * size * 1e-3;
        close(got, want, 1e-7, scale, &format!("adjoint, direction {d}"));
    }
    state
}

/// x1' = b - k1 x1, x2' = k1 x1 - k2 x2: x1 = b / k1, x2 = b / k2, from any start.
#[test]
fn a_linear_cascade_by_newton() {
    let scratch = Scratch::new("ss-linear");
    let problem = model(&scratch, "{ x1 = 0.5, x2 = 0.1 }", "{ b = 2.0, k1 = 0.8, k2 = 1.7 }", r#"{ x1 = "b - k1*x1", x2 = "k1*x1 - k2*x2" }"#);
    let model = problem.experiments[0].model.as_ref();
    let (b, k1, k2) = (2.0, 0.8, 1.7);
    let want_s = vec![vec![1.0 / k1, 1.0 / k2], vec![-b / (k1 * k1), 0.0], vec![0.0, -b / (k2 * k2)], vec![0.0; 2], vec![0.0; 2]];
    let state = check(model, &[b, k1, k2], &[0.5, 0.1], &[b / k1, b / k2], &want_s, |r| r == Route::Newton);
    // Linear: Newton lands in one step, and the next is below the tolerance.
    assert!(state.stats.newton_iterations <= 2 && state.stats.jac_evals >= 1, "{:?}", state.stats);
}

const MM: &str = r#"{ x = "v - vmax*x/(km + x)" }"#;

/// x' = v - vmax x / (km + x): x = v km / (vmax - v).
fn michaelis_menten(start: f64, route: fn(Route) -> bool) -> SteadyState {
    let scratch = Scratch::new("ss-mm");
    let problem = model(&scratch, "{ x = 0.5 }", "{ v = 1.0, vmax = 3.0, km = 0.5 }", MM);
    let model = problem.experiments[0].model.as_ref();
    let (v, vmax, km) = (1.0, 3.0, 0.5);
    let d = vmax - v;
    let want_s = vec![vec![km * vmax / (d * d)], vec![-v * km / (d * d)], vec![v / d], vec![0.0]];
    check(model, &[v, vmax, km], &[start], &[v * km / d], &want_s, route)
}

#[test]
fn michaelis_menten_production_and_degradation_by_newton() {
    let state = michaelis_menten(0.5, |r| r == Route::Newton);
    assert!(state.stats.newton_iterations >= 2, "{:?}", state.stats);
}

/// From x = 1e4 the degradation is saturated: J = -vmax km / (km + x)^2 is tiny and the Newton
/// step overshoots into x < -km, where the rate has a pole; no damping of it decreases f. The
/// integration reaches the steady state and Newton polishes it.
#[test]
fn michaelis_menten_from_far_away_by_integration_then_newton() {
    let state = michaelis_menten(1e4, |r| matches!(r, Route::IntegrationThenNewton { .. }));
    assert!(state.stats.steps > 0 && state.stats.newton_iterations > 0, "{:?}", state.stats);
}

/// x' = k (2 - x^3) with k = 1e8: J = -3k x^2 is 0 at the start x = 0 (Newton cannot begin) and
/// -4.8e8 at the steady state 2^(1/3), which no double hits exactly: rounding alone leaves
/// |f| >= k |2 - x^3| of about 1e-7 there, hundreds of times the weights atol + rtol x (1.3e-10),
/// so the rates at the horizons' ends never pass the rate test, while the Newton step from the
/// integration's end, |f / J| of about 1e-16, is far inside the tolerance. The search ends
/// there, at the closed form.
#[test]
fn a_fast_mode_ends_the_search_one_newton_step_from_the_steady_state() {
    let scratch = Scratch::new("ss-fast");
    let problem = model(&scratch, "{ x = 0.0 }", "{ k = 1e8 }", r#"{ x = "k*(2 - x^3)" }"#);
    let model = problem.experiments[0].model.as_ref();
    let options = SteadyStateOptions { rtol: 1e-10, atol: 1e-14, max_time: 1e4, ..SteadyStateOptions::default() };
    let state = steady_state(model, &[1e8], &[0.0], None, &options).unwrap_or_else(|e| panic!("{e}"));
    let want = 2f64.powf(1.0 / 3.0);
    assert!((state.x[0] - want).abs() <= 1e-10 * want, "{} against {want}", state.x[0]);
    assert!(matches!(state.route, Route::IntegrationThenNewton { .. }), "{:?}", state.route);
    assert!(state.stats.steps > 0, "{:?}", state.stats);
}

/// A <-> B (A' = -k1 A + k2 B, B' = -A'): J is singular, A + B = T is conserved, and
/// A = T k2 / (k1 + k2), B = T k1 / (k1 + k2) depends on the start through T. The conserved
/// combination is found from J and f_p, and the bordered Newton gives the steady state from the
/// start, without integration.
#[test]
fn a_conserved_total_by_the_bordered_newton() {
    let scratch = Scratch::new("ss-conserved");
    let problem = model(&scratch, "{ A = 1.0, B = 0.5 }", "{ k1 = 0.7, k2 = 1.9 }", r#"{ A = "-k1*A + k2*B", B = "k1*A - k2*B" }"#);
    let model = problem.experiments[0].model.as_ref();
    let (k1, k2, a0, b0) = (0.7, 1.9, 1.0, 0.5);
    let (total, sum) = (a0 + b0, k1 + k2);
    let want_x = [total * k2 / sum, total * k1 / sum];
    let want_s = vec![
        vec![-total * k2 / (sum * sum), total * k2 / (sum * sum)],
        vec![total * k1 / (sum * sum), -total * k1 / (sum * sum)],
        vec![k2 / sum, k1 / sum],
        vec![k2 / sum, k1 / sum],
    ];
    let state = check(model, &[k1, k2], &[a0, b0], &want_x, &want_s, |r| r == Route::ConservedTotals { horizon: 0.0, totals: 1 });
    assert_eq!(state.stats.steps, 0, "{:?}", state.stats);
    // W is A + B, normalised (either sign).
    let w = &state.conserved[0];
    assert!((w[0] - w[1]).abs() < 1e-14 && (w[0].abs() - 0.5f64.sqrt()).abs() < 1e-14, "{w:?}");
}

/// A cascade with two conserved totals and rates six decades apart, as in the receptor models of
/// the benchmark collection: R <-> R* (total R_T) and S <-> S* (total S_T), the activation of S
/// driven by R*: R' = -ka R + ki Rs, S' = -kf Rs S + kb Ss. Closed form: Rs = R_T ka / (ka + ki),
/// Ss = S_T q / (1 + q) with q = kf Rs / kb. The sensitivities against central differences of
/// the steady states (inside `check`), the closed form's state directly.
#[test]
fn two_conserved_totals_with_rates_decades_apart() {
    let scratch = Scratch::new("ss-two-totals");
    let problem = model(
        &scratch,
        "{ R = 1.0, Rs = 0.0, S = 2.0, Ss = 0.5 }",
        "{ ka = 3e3, ki = 0.02, kf = 5e-3, kb = 1e-3 }",
        r#"{ R = "-ka*R + ki*Rs", Rs = "ka*R - ki*Rs", S = "-kf*Rs*S + kb*Ss", Ss = "kf*Rs*S - kb*Ss" }"#,
    );
    let model = problem.experiments[0].model.as_ref();
    let (ka, ki, kf, kb) = (3e3, 0.02, 5e-3, 1e-3);
    let (rt, st) = (1.0, 2.5);
    let rs = rt * ka / (ka + ki);
    let q = kf * rs / kb;
    let ss = st * q / (1.0 + q);
    let want_x = [rt - rs, rs, st - ss, ss];
    // d/dR_T (directions of R and Rs at the start), d/dS_T (S and Ss); the parameters'
    // directions by the differences only.
    let (drs, dss_drs) = (ka / (ka + ki), st * (kf / kb) / ((1.0 + q) * (1.0 + q)));
    let d_rt = vec![1.0 - drs, drs, -dss_drs * drs, dss_drs * drs];
    let d_st = vec![0.0, 0.0, 1.0 / (1.0 + q), q / (1.0 + q)];
    let n = 4;
    let options = SteadyStateOptions { rtol: 1e-10, atol: 1e-14, ..SteadyStateOptions::default() };
    let state = solve(model, &[ka, ki, kf, kb], &[1.0, 0.0, 2.0, 0.5], &options);
    assert!(matches!(state.route, Route::ConservedTotals { totals: 2, .. }), "route {:?}", state.route);
    for i in 0..n {
        close(state.x[i], want_x[i], 1e-9, 1e-6, &format!("x[{i}]"));
        // Directions 4..8 are the start's states R, Rs, S, Ss.
        close(state.sensitivities[4][i], d_rt[i], 1e-7, 1e-6, &format!("dR, state {i}"));
        close(state.sensitivities[5][i], d_rt[i], 1e-7, 1e-6, &format!("dRs, state {i}"));
        close(state.sensitivities[6][i], d_st[i], 1e-7, 1e-6, &format!("dS, state {i}"));
        close(state.sensitivities[7][i], d_st[i], 1e-7, 1e-6, &format!("dSs, state {i}"));
    }
    check(model, &[ka, ki, kf, kb], &[1.0, 0.0, 2.0, 0.5], &want_x, &[], |r| matches!(r, Route::ConservedTotals { totals: 2, .. }));
}

/// x' = k (a - x), y' = -k (a - x) y / x conserves x y, a nonlinear quantity: J is singular at
/// the steady state (x = a, y = x0 y0 / a), its left null vector (y, a) there is not one at the
/// start, so no linear conservation is taken and the sensitivities come from the integration.
#[test]
fn a_nonlinear_conserved_quantity_goes_by_integration() {
    let scratch = Scratch::new("ss-nonlinear");
    let problem = model(&scratch, "{ x = 0.5, y = 2.0 }", "{ k = 1.5, a = 2.0 }", r#"{ x = "k*(a - x)", y = "-k*(a - x)*y/x" }"#);
    let model = problem.experiments[0].model.as_ref();
    let (a, x0, y0) = (2.0, 0.5, 2.0);
    let want_x = [a, x0 * y0 / a];
    let want_s = vec![vec![0.0, 0.0], vec![1.0, -x0 * y0 / (a * a)], vec![0.0, y0 / a], vec![0.0, x0 / a]];
    let state = check(model, &[1.5, a], &[x0, y0], &want_x, &want_s, |r| matches!(r, Route::Integration { .. }));
    assert!(state.stats.steps > 0 && state.conserved.is_empty(), "{:?}", state.stats);
}

/// x' = c (c = 1), which has no steady state, searched up to the horizon 1e4.
fn constant_growth(scratch: &Scratch) -> (Problem, SteadyStateOptions) {
    let problem = model(scratch, "{ x = 0.0 }", "{ c = 1.0 }", r#"{ x = "c" }"#);
    (problem, SteadyStateOptions { max_time: 1e4, ..SteadyStateOptions::default() })
}

/// The step limit holds for the search over the horizons as a whole, not for each horizon:
/// x' = 1 over horizons 1, 10, .. 1e4 is five integrations from the start, so a limit one short
/// of their total fails with too many steps where a limit per integration (each far below the
/// total) would have let every horizon run and ended without a steady state.
#[test]
fn the_step_limit_spans_all_horizons() {
    let scratch = Scratch::new("ss-budget");
    let (problem, options) = constant_growth(&scratch);
    let model = problem.experiments[0].model.as_ref();
    let free = steady_state(model, &[1.0], &[0.0], None, &options).unwrap_err();
    assert!(matches!(free.reason, FailureReason::NoSteadyState { .. }), "{free}");
    let total = free.stats.steps + free.stats.rejected_steps;
    assert!(total >= 5, "{:?}", free.stats);
    let limited = SteadyStateOptions { max_steps: total - 1, ..options };
    let e = steady_state(model, &[1.0], &[0.0], None, &limited).unwrap_err();
    assert!(matches!(e.reason, FailureReason::TooManySteps(_)), "{e}");
    assert!(e.stats.steps + e.stats.rejected_steps <= total - 1, "{:?}", e.stats);
}

/// A system without a steady state (x' = 1) is an error after the longest horizon, not a hang,
/// and so are bad inputs.
#[test]
fn no_steady_state_is_an_error() {
    let scratch = Scratch::new("ss-none");
    let (problem, options) = constant_growth(&scratch);
    let model = problem.experiments[0].model.as_ref();
    let e = steady_state(model, &[1.0], &[0.0], None, &options).unwrap_err();
    assert!(matches!(e.reason, FailureReason::NoSteadyState { .. }), "{e}");
    // Bad shapes and values are errors as values too.
    let e = steady_state(model, &[1.0], &[0.0, 1.0], None, &options).unwrap_err();
    assert!(matches!(e.reason, FailureReason::BadProblem(_)), "{e}");
    let e = steady_state(model, &[f64::NAN], &[0.0], None, &options).unwrap_err();
    assert!(matches!(e.reason, FailureReason::BadProblem(_)), "{e}");
    let e = steady_state(model, &[1.0], &[0.0], None, &SteadyStateOptions { rtol: 0.0, ..options }).unwrap_err();
    assert!(matches!(e.reason, FailureReason::BadProblem(_)), "{e}");
}
