//! Output sensitivities d(observable)/d(estimated parameter) from the forward sensitivity
//! equations, against central finite differences of simulated outputs, for every shipped problem
//! and both integrators, plus two problems that estimate an initial state (`x0.<state>`).
//!
//! Error budget. The sensitivities are integrated at rtol 1e-8 (the problems' own atol), so
//! their error is some 1e-8 to 1e-7 of the output's scale. The reference differences
//! (y(theta + h) - y(theta - h)) / 2h use h = 1e-4 |theta| and outputs integrated at rtol 1e-12
//! (atol 1e-4 times the problem's): the truncation error is h^2 y'''/6, about 1e-8 relative, and
//! the integration error of the two runs, about 1e-12 of the output's scale, divided by the
//! relative step gives about 1e-8 too (1e-7 where the reference's global error is ten times its
//! rtol). Both budgets together stay well below the 1e-5 allowed, which is itself far below what
//! a wrong sensitivity (a missing term of f_p, h_x S forgotten, a wrong seed) produces: an O(1)
//! relative error.
//!
//! The measure: max over samples of |theta| |S - FD| divided by max over samples of |y|, that is
//! the error of the output change per relative parameter change, relative to the output's scale.
//! A second, stricter figure divides by the sensitivity's own scale (max |theta S|); it is
//! printed, and bounded by 1e-3 (the integration noise above, divided by a sensitivity that may
//! be a thousand times smaller than the output, as for R3 in ex3); an output that does not depend
//! on a parameter (S and FD both zero) is held by the first figure alone.

mod common;

use common::Scratch;
use ident::objective::{self, Layout};
use ident::ode::{Method, SolverOptions};
use ident::problem::Problem;

/// Relative finite-difference step: balances h^2 truncation against 1e-12 / h integration noise
/// (the optimum is near cbrt(1e-12) = 1e-4).
const STEP: f64 = 1e-4;
/// Output-scale tolerance (see the error budget above).
const TOLERANCE: f64 = 1e-5;
/// Sensitivity-scale tolerance.
const TOLERANCE_OWN_SCALE: f64 = 1e-3;

/// The worst errors over every experiment, observable and estimated parameter of `problem` at
/// estimated values `theta`: (output-scale error, sensitivity-scale error).
fn worst_errors(problem: &Problem, theta: &[f64], method: Method, reference: Method) -> (f64, f64) {
    let layout = Layout::new(problem);
    let sens_options = SolverOptions { rtol: 1e-8, atol: problem.solver.atol, ..SolverOptions::default() };
    let fd_options = SolverOptions { rtol: 1e-12, atol: 1e-4 * problem.solver.atol, ..SolverOptions::default() };
    let (mut worst, mut worst_own) = (0.0_f64, 0.0_f64);
    for exp in &problem.experiments {
        let (p, x0) = layout.apply(exp, theta);
        let seeds = layout.seeds(exp);
        let predicted = objective::predict(exp, &p, &x0, method, &sens_options, Some(&seeds))
            .unwrap_or_else(|e| panic!("{} {}: {e}", problem.name, method.name()));
        for (k, name) in layout.names.iter().enumerate() {
            assert!(theta[k] != 0.0, "{name}: a relative step needs a nonzero value");
            let h = STEP * theta[k].abs();
            let shifted = |sign: f64| {
                let mut t = theta.to_vec();
                t[k] += sign * h;
                let (p, x0) = layout.apply(exp, &t);
                objective::predict(exp, &p, &x0, reference, &fd_options, None)
                    .unwrap_or_else(|e| panic!("{} {name} {sign}: {e}", problem.name))
            };
            let (plus, minus) = (shifted(1.0), shifted(-1.0));
            for (o, obs) in exp.observables.iter().enumerate() {
                let y = &predicted.values[o];
                let s = &predicted.sensitivities[o][k];
                let fd: Vec<f64> = plus.values[o].iter().zip(&minus.values[o]).map(|(a, b)| (a - b) / (2.0 * h)).collect();
                let max_abs = |v: &mut dyn Iterator<Item = f64>| v.fold(0.0_f64, |m, x| m.max(x.abs()));
                let output_scale = max_abs(&mut y.iter().copied());
                let sens_scale = theta[k].abs() * max_abs(&mut s.iter().copied());
                let diff = theta[k].abs() * max_abs(&mut s.iter().zip(&fd).map(|(a, b)| a - b));
                // An output that does not depend on the parameter at all (ex5's fluid temperature
                // on the filter's loss coefficient) has no scale of its own; the output-scale
                // check still requires the differences to vanish with it.
                let (err, own) = (diff / output_scale, if sens_scale > 0.0 { diff / sens_scale } else { 0.0 });
                eprintln!(
                    "{:10} {:8} {:8} {:7} d{:6}: |theta dS| {diff:9.2e}, / output scale {err:9.2e}, / sensitivity scale {own:9.2e}",
                    problem.name,
                    method.name(),
                    obs.output,
                    exp.name,
                    name,
                );
                assert!(output_scale > 0.0, "{} {}: the output is zero at every sample", problem.name, obs.output);
                worst = worst.max(err);
                worst_own = worst_own.max(own);
            }
        }
    }
    (worst, worst_own)
}

/// The [expect] values of a shipped problem, in estimated-parameter order.
fn expected_values(problem: &Problem) -> Vec<f64> {
    problem
        .estimated()
        .iter()
        .map(|q| {
            problem
                .expect
                .iter()
                .find(|e| e.name == q.name)
                .map(|e| e.value)
                .unwrap_or_else(|| panic!("{}: no [expect] for {}", problem.name, q.name))
        })
        .collect()
}

/// The estimated parameters' initial values.
fn initial_values(problem: &Problem) -> Vec<f64> {
    problem.estimated().iter().map(|q| q.initial).collect()
}

fn check(problem: &Problem, theta: &[f64]) {
    for method in Method::ALL {
        // dopri5 at rtol 1e-12 on ex4 (dc_motor_drive, electrical pole near -1e5 1/s) is held to
        // steps of about 3e-5 s by stability, not accuracy: a million steps per run. esdirk5 is
        // L-stable and reaches rtol 1e-12 with accuracy-limited steps, so it gives that
        // problem's reference; every other problem uses the method under test for both.
        let stiff = problem.info.kind == "dc_motor_drive";
        let reference = if stiff { Method::Esdirk5 } else { method };
        let (worst, worst_own) = worst_errors(problem, theta, method, reference);
        assert!(worst <= TOLERANCE, "{} {}: sensitivity error {worst:e} of the output scale", problem.name, method.name());
        assert!(
            worst_own <= TOLERANCE_OWN_SCALE,
            "{} {}: sensitivity error {worst_own:e} of the sensitivity scale",
            problem.name,
            method.name()
        );
    }
}

#[test]
fn shipped_problems_at_their_true_values() {
    for path in common::shipped_problems() {
        let problem = common::load(&path);
        check(&problem, &expected_values(&problem));
    }
}

/// rc_circuit (MODELS.md section 6) with its initial voltage estimated along with R and C: the
/// x0 direction is seeded through S(t0) = e_i rather than through f_p.
#[test]
fn rc_circuit_with_an_estimated_initial_voltage() {
    let scratch = Scratch::new("sens-rc");
    let problem = scratch.problem(
        "rc-x0.toml",
        r#"name = "rc-x0"
[model]
kind = "rc_circuit"
[[parameters]]
name = "R"
initial = 800.0
lower = 10.0
upper = 1e4
scale = "log"
[[parameters]]
name = "C"
initial = 1.5e-3
lower = 1e-5
upper = 1e-1
scale = "log"
[[parameters]]
name = "x0.Vc"
initial = 0.25
lower = -2.0
upper = 2.0
[[experiments]]
name = "charge"
times = { stop = 5.0, step = 0.05 }
  [[experiments.observables]]
  output = "Vc"
  sigma = 0.01
[solver]
rtol = 1e-8
atol = 1e-10
"#,
    );
    check(&problem, &initial_values(&problem));
}

/// The two-node nozzle wall with the first conductor node's initial temperature estimated:
/// the x0 direction of a four-state model whose outputs (layer means) mix the states.
#[test]
fn nozzle_with_an_estimated_initial_node_temperature() {
    let scratch = Scratch::new("sens-nozzle");
    let problem = scratch.problem(
        "nozzle-x0.toml",
        r#"name = "nozzle-x0"
[model]
kind = "nozzle"
options = { nodes = 2 }
[[parameters]]
name = "k4"
initial = 2.0
lower = 0.1
upper = 50.0
scale = "log"
[[parameters]]
name = "x0.T2_1"
initial = 350.0
lower = 250.0
upper = 500.0
[[experiments]]
name = "firing"
times = { stop = 60.0, step = 0.5 }
  [[experiments.observables]]
  output = "T2"
  sigma = 0.5
  [[experiments.observables]]
  output = "T4"
  sigma = 0.5
[solver]
rtol = 1e-8
atol = 1e-8
"#,
    );
    check(&problem, &initial_values(&problem));
}

/// Boehm_JProteomeRes2014's noise parameters (sd_*) appear in its noise formulas only: the states
/// do not move with them (a simulation at a shifted sd_* gives the same states to the bit), so
/// their directions are not integrated and come back as exact zeros, while every other
/// direction comes out as when integrated alone, with the work of those directions only.
#[test]
fn directions_that_f_never_reads_are_zero_and_cost_nothing() {
    use ident::ode::{simulate, OdeProblem, SensitivitySeeds};
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("problems/petab/Boehm_JProteomeRes2014/Boehm_JProteomeRes2014.yaml");
    let problem = Problem::load(&path).unwrap();
    let layout = Layout::new(&problem);
    let exp = &problem.experiments[0];
    let theta: Vec<f64> = problem.estimated().iter().map(|q| q.initial).collect();
    let (p, x0) = layout.apply(exp, &theta);
    let seeds = layout.seeds_at(exp, &theta);
    let model = exp.model.as_ref();
    let options = SolverOptions::default();
    let run = |p: &[f64], seeds: Option<&SensitivitySeeds>| {
        simulate(&OdeProblem { model, p, t0: exp.t0, x0: &x0, t_out: &exp.times, sensitivities: seeds }, Method::Esdirk5, &options).unwrap()
    };
    let noise: Vec<usize> = (0..seeds.len()).filter(|&j| layout.names[j].starts_with("sd_")).collect();
    assert_eq!(noise.len(), 3, "{:?}", layout.names);
    let plain = run(&p, None);
    for &j in &noise {
        let shifted: Vec<f64> = p.iter().zip(&seeds.dp[j]).map(|(v, d)| v + 0.5 * v.abs().max(1.0) * d).collect();
        assert_eq!(run(&shifted, None).states, plain.states, "direction {}", layout.names[j]);
    }
    let all = run(&p, Some(&seeds));
    let moving: Vec<usize> = (0..seeds.len()).filter(|j| !noise.contains(j)).collect();
    let alone = SensitivitySeeds { s0: moving.iter().map(|&j| seeds.s0[j].clone()).collect(), dp: moving.iter().map(|&j| seeds.dp[j].clone()).collect() };
    let reduced = run(&p, Some(&alone));
    assert_eq!(all.states, reduced.states);
    assert_eq!(all.stats, reduced.stats);
    for k in 0..exp.times.len() {
        for &j in &noise {
            assert!(all.sensitivity(k, j).iter().all(|&v| v == 0.0), "sample {k}, direction {j}");
        }
        for (i, &j) in moving.iter().enumerate() {
            assert_eq!(all.sensitivity(k, j), reduced.sensitivity(k, i), "sample {k}, direction {j}");
        }
    }
}
