//! Parameter recovery: fits reach the values the data were made from.
//!
//! - Every shipped problem: its [expect] values (the truth of datasets/README.md) lie inside the
//!   reported 95% Wald interval and within the [expect] tolerance (four standard errors, see the
//!   problem files). A regularised problem (ex3-field) is held to its tolerance only: its
//!   intervals are posterior ones, which cover the truth only as far as the penalty, read as a
//!   prior, fits it; tests/regularization.rs counts its coverage.
//! - Three problems no shipped data set was made for, with their own true values and noise seeds,
//!   simulated here: each estimate within 3 reported standard errors of its truth (a Gaussian
//!   estimate lands there with probability 99.7%; a biased or wrongly scaled one does not), and
//!   an estimated noise level within 3 of its standard errors of the true one.
//!
//! The shipped problems use 3 starts, the others 2: the point here is recovery, not multistart.

mod common;

use common::{parameter, Scratch, SOURCE};
use ident::fit::FitRun;
use ident::problem::Problem;

/// Asserts that `truth` lies within `k` reported standard errors of the estimate of `name`, and
/// returns the distance in standard errors.
fn within_standard_errors(run: &FitRun, name: &str, truth: f64, k: f64) -> f64 {
    let q = parameter(run, name);
    let z = (q.estimate - truth) / q.std_error;
    eprintln!("  {name:8} estimate {:.6e} (truth {truth:.6e}), SE {:.3e}, {z:+.2} SE", q.estimate, q.std_error);
    assert!(q.std_error > 0.0 && q.std_error.is_finite(), "{name}: standard error {}", q.std_error);
    assert!(z.abs() <= k, "{name}: estimate {} is {z:.2} standard errors from the truth {truth}", q.estimate);
    z
}

#[test]
fn shipped_problems_recover_their_expect_values() {
    for path in common::shipped_problems() {
        let problem = common::load(&path);
        assert!(!problem.expect.is_empty(), "{}: no [expect]", problem.name);
        let run = common::fit_with(&problem, 3);
        eprintln!("{} (objective {:.4}):", problem.name, run.estimate.best.objective);
        for e in &problem.expect {
            let q = parameter(&run, &e.name);
            let error = (q.estimate - e.value).abs();
            let allowed = e.rtol.map_or(0.0, |r| r * e.value.abs()).max(e.atol.unwrap_or(0.0));
            eprintln!(
                "  {:4} estimate {:.6e} (expect {:.6e}, |error|/truth {:.2e}, allowed {:.2e}), 95% [{:.6e}, {:.6e}]",
                e.name,
                q.estimate,
                e.value,
                error / e.value.abs(),
                allowed / e.value.abs(),
                q.ci95[0],
                q.ci95[1]
            );
            assert!(error <= allowed, "{} {}: estimate {} is {error:e} from {}", problem.name, e.name, q.estimate, e.value);
            if problem.fit.regularization.is_some() {
                continue;
            }
            assert!(
                q.ci95[0] <= e.value && e.value <= q.ci95[1],
                "{} {}: truth {} outside the 95% interval {:?}",
                problem.name,
                e.name,
                e.value,
                q.ci95
            );
        }
    }
}

fn fit_synthetic(problem: &Problem) -> FitRun {
    let run = common::fit_with(problem, 2);
    eprintln!("{} (objective {:.4}, {} data):", problem.name, run.estimate.best.objective, problem.n_data());
    run
}

/// MODELS.md section 4, `dc_motor`: armature resistance R, motor constant K and the initial rotor
/// speed from the armature current and the speed, at R = 2, K = 0.05 (defaults 1 and 0.01) and a
/// spinning start omega(0) = 0.05 rad/s. Poles near -4 and -10 1/s: 3 s of samples cover the
/// transient and the steady state omega = K e1/(R b + K^2) = 0.247 rad/s.
#[test]
fn dc_motor_resistance_constant_and_initial_speed() {
    let scratch = Scratch::new("recovery-dcmotor");
    let template = format!(
        r#"name = "dcmotor-rk"
[model]
kind = "dc_motor"
[[parameters]]
name = "R"
initial = 1.0
lower = 0.1
upper = 10.0
scale = "log"
[[parameters]]
name = "K"
initial = 0.01
lower = 1e-3
upper = 1.0
scale = "log"
[[parameters]]
name = "x0.omega"
initial = 0.0
lower = -1.0
upper = 1.0
[[experiments]]
name = "step"
{SOURCE}
  [[experiments.observables]]
  output = "i"
  sigma = 0.005
  [[experiments.observables]]
  output = "omega"
  sigma = 0.001
[solver]
rtol = 1e-8
atol = 1e-10
"#
    );
    let truth = [("R", 2.0), ("K", 0.05), ("x0.omega", 0.05)];
    let problem = common::synthesize(
        &scratch,
        "dcmotor-rk",
        &template,
        "times = { stop = 3.0, step = 0.01 }",
        &truth,
        &[],
        21,
    );
    let run = fit_synthetic(&problem);
    for (name, value) in truth {
        within_standard_errors(&run, name, value, 3.0);
    }
}

/// MODELS.md section 2, `nonlinear_rlc` driven by v(t) = sin(2 pi f t) atan(t): the slope R2k of
/// the current-dependent resistor and the capacitance C from the capacitor voltage, at
/// R2k = 25 ohm/A and C = 2e-3 F (defaults 10 and 1e-3). R1 is fixed at 20 ohm so that the
/// nonlinear term 4 R2k |s| is comparable with R1^2 (at R1 = 100 it would be 1% of it and R2k
/// barely determined).
#[test]
fn nonlinear_rlc_with_the_source_resistor_slope_and_capacitance() {
    let scratch = Scratch::new("recovery-rlc");
    let template = format!(
        r#"name = "rlc-sin"
[model]
kind = "nonlinear_rlc"
options = {{ source = "sin_atan" }}
[[parameters]]
name = "R1"
initial = 20.0
estimate = false
[[parameters]]
name = "R2k"
initial = 10.0
lower = 0.1
upper = 1000.0
scale = "log"
[[parameters]]
name = "C"
initial = 1e-3
lower = 1e-5
upper = 1e-1
scale = "log"
[[experiments]]
name = "driven"
{SOURCE}
  [[experiments.observables]]
  output = "Vc"
  sigma = 0.005
[solver]
rtol = 1e-8
atol = 1e-10
"#
    );
    let truth = [("R2k", 25.0), ("C", 2e-3)];
    let problem = common::synthesize(&scratch, "rlc-sin", &template, "times = { stop = 4.0, step = 0.01 }", &truth, &[], 22);
    let run = fit_synthetic(&problem);
    for (name, value) in truth {
        within_standard_errors(&run, name, value, 3.0);
    }
}

/// MODELS.md section 3, `nozzle` with a radiating outer surface: the emissivity factor eps and
/// the insulator conductivity k4 from the two capacitive layers' temperatures, at eps = 0.6 and
/// k4 = 2.5 (defaults 0.8 and 2), with the insulator thermocouple's noise level estimated
/// (true 0.4 K) beside the conductor's known 0.5 K.
///
/// The noise level's standard error is the one the report gives; for a Gaussian sample of n
/// residuals it is near sigma / sqrt(2 n) (0.016 K for n = 301), checked here as well within a
/// factor of 1.5 (the fitted parameters take a few degrees of freedom, a negligible change).
#[test]
fn radiating_nozzle_emissivity_conductivity_and_noise_level() {
    let scratch = Scratch::new("recovery-nozzle");
    let template = format!(
        r#"name = "nozzle-rad"
[model]
kind = "nozzle"
options = {{ nodes = 1, outer = "radiation" }}
[[parameters]]
name = "eps"
initial = 0.3
lower = 0.01
upper = 1.0
[[parameters]]
name = "k4"
initial = 2.0
lower = 0.1
upper = 50.0
scale = "log"
[[experiments]]
name = "firing"
{SOURCE}
  [[experiments.observables]]
  output = "T2"
  sigma = 0.5
  [[experiments.observables]]
  output = "T4"
  sigma = "estimate"
[solver]
rtol = 1e-8
atol = 1e-8
"#
    );
    let truth = [("eps", 0.6), ("k4", 2.5)];
    let true_sigma = 0.4;
    let problem = common::synthesize(
        &scratch,
        "nozzle-rad",
        &template,
        "times = { stop = 60.0, step = 0.2 }",
        &truth,
        &[("T4", true_sigma)],
        23,
    );
    let run = fit_synthetic(&problem);
    for (name, value) in truth {
        within_standard_errors(&run, name, value, 3.0);
    }
    let noise = run.estimate.noise.iter().find(|n| n.name == "sigma.T4").unwrap_or_else(|| {
        panic!("no sigma.T4 among {:?}", run.estimate.noise.iter().map(|n| &n.name).collect::<Vec<_>>())
    });
    let z = (noise.scale - true_sigma) / noise.std_error;
    let asymptotic = true_sigma / (2.0 * noise.n as f64).sqrt();
    eprintln!(
        "  sigma.T4 estimate {:.5} (truth {true_sigma}), SE {:.3e} (sigma/sqrt(2n) = {asymptotic:.3e}, n = {}), {z:+.2} SE",
        noise.scale, noise.std_error, noise.n
    );
    assert!(z.abs() <= 3.0, "sigma.T4 = {} is {z:.2} standard errors from {true_sigma}", noise.scale);
    assert!(
        noise.std_error > asymptotic / 1.5 && noise.std_error < asymptotic * 1.5,
        "sigma.T4 standard error {} against sigma/sqrt(2n) = {asymptotic}",
        noise.std_error
    );
}

/// `gradient = "fd"` (central differences of whole simulations) must reach the same minimiser as
/// forward sensitivities: both stop at a stationary point of the same objective, so the
/// estimates agree to far below a standard error (the stopping tolerance leaves about 1e-5 SE,
/// 1e-3 SE is asserted), and the standard errors, computed from Jacobians that differ by the
/// finite-difference error (step cbrt(rtol), relative error about rtol^(2/3) = 5e-6), to 1e-3.
#[test]
fn finite_difference_gradients_reach_the_forward_sensitivity_optimum() {
    use ident::fit::{fit, Overrides};
    use ident::problem::GradientKind;
    let problem = common::shipped("ex2");
    let run = |gradient| {
        fit(&problem, Overrides { starts: Some(3), seed: None, gradient: Some(gradient) }, &common::quiet)
            .unwrap_or_else(|e| panic!("{e}"))
    };
    let forward = run(GradientKind::Forward);
    let fd = run(GradientKind::Fd);
    for (a, b) in forward.estimate.uncertainty.parameters.iter().zip(&fd.estimate.uncertainty.parameters) {
        eprintln!("{}: forward {} +- {}, fd {} +- {}", a.name, a.estimate, a.std_error, b.estimate, b.std_error);
        assert!((a.estimate - b.estimate).abs() < 1e-3 * a.std_error, "{}", a.name);
        assert!((a.std_error - b.std_error).abs() < 1e-3 * a.std_error, "{}", a.name);
    }
}
