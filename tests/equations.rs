//! Models written as equations, end to end through `Problem::load` and the integrators: the
//! ex4 drive as equations reaches the built-in's optimum; measured inputs give the closed-form
//! solutions of a linear system; no step straddles a held input's jump; every derivative of
//! every shipped equation model agrees with central differences and with the transposes; and
//! each kind of faulty model text is one line naming the file, the key and the column.

#[allow(dead_code)] // the checks this file does not use serve tests/cli.rs
mod cli_support;
mod common;

use std::path::Path;

use common::{fit_with, root, Scratch};
use ident::model::Model;
use ident::ode::{simulate, Method, OdeProblem, SolverOptions};
use ident::problem::{Problem, ProblemError};

// ---- the ex4 drive as equations ----

/// Both fits run the same integrator on the same data from the same starts; the equations
/// evaluate the built-in's arithmetic in the same order, so the two optima agree to the
/// optimiser's convergence, far inside the 1e-8 (objective) and 1e-6 (estimates) asked for.
#[test]
fn ex4_as_equations_reaches_the_built_in_optimum() {
    let built_in = common::load(&root().join("problems/ex4.toml"));
    let equations = common::load(&root().join("problems/ex4-equations.toml"));
    assert_eq!(equations.model_kind, "dc_motor_drive_equations");
    let (a, b) = (fit_with(&built_in, 20), fit_with(&equations, 20));
    let (fa, fb) = (a.estimate.best.objective, b.estimate.best.objective);
    assert!((fa - fb).abs() <= 1e-8 * fa, "objective {fb} against the built-in's {fa}");
    for (pa, pb) in a.estimate.best.p.iter().zip(&b.estimate.best.p) {
        assert!((pa - pb).abs() <= 1e-6 * pa.abs(), "estimate {pb} against {pa}");
    }
}

// ---- measured inputs against closed forms ----

/// x' = -a x + b u with a = 2, b = 3, x(0) = 0.5, u read from `u.csv` (samples at 0.3, 0.7,
/// 1.2, 2.0, 2.6, 3.1, with values that jump both ways).
const INPUT_TIMES: [f64; 6] = [0.3, 0.7, 1.2, 2.0, 2.6, 3.1];
const INPUT_VALUES: [f64; 6] = [1.0, -2.0, 0.5, 3.0, 3.0, -1.0];
const A: f64 = 2.0;
const B: f64 = 3.0;
const X0: f64 = 0.5;

fn linear_problem(scratch: &Scratch, interpolation: &str) -> Problem {
    let mut csv = String::from("t,u\n");
    for (t, u) in INPUT_TIMES.iter().zip(INPUT_VALUES) {
        csv.push_str(&format!("{t},{u}\n"));
    }
    scratch.write("u.csv", &csv);
    let mut data = String::from("t,x\n");
    for k in 0..=40 {
        data.push_str(&format!("{},0\n", k as f64 * 0.1));
    }
    scratch.write("x.csv", &data);
    scratch.problem(
        "p.toml",
        &format!(
            r#"name = "first_order"
[model]
states = {{ x = {X0} }}
parameters = {{ a = {A}, b = {B} }}
inputs = {{ u = "{interpolation}" }}
equations = {{ x = "-a*x + b*u" }}

[[experiments]]
name = "run"
data = "x.csv"
  [[experiments.inputs]]
  input = "u"
  data = "u.csv"
  [[experiments.observables]]
  output = "x"
  sigma = 0.01
"#
        ),
    )
}

/// x over one interval where u = u0 + s (t - t0), from x(t0) = x0:
/// x = xp(t) + (x0 - xp(t0)) e^{-a (t - t0)}, xp(t) = (b/a)(u0 + s (t - t0)) - b s / a^2.
fn ramp_response(x0: f64, u0: f64, s: f64, tau: f64) -> f64 {
    let xp = |tau: f64| B / A * (u0 + s * tau) - B * s / (A * A);
    xp(tau) + (x0 - xp(0.0)) * (-A * tau).exp()
}

/// The exact solution at t: interval by interval through the samples (u held at its ends).
fn exact(t: f64, hold: bool) -> f64 {
    let mut knots = vec![0.0];
    knots.extend(INPUT_TIMES);
    let u_at = |k: usize| INPUT_VALUES[k.saturating_sub(1).min(INPUT_VALUES.len() - 1)];
    let mut x = X0;
    for k in 0..knots.len() {
        let (t0, t1) = (knots[k], knots.get(k + 1).copied().unwrap_or(f64::INFINITY));
        // On [knots[k], knots[k+1]): before the first sample u = u_0 (k = 0); after a sample
        // u_(k-1) (held) or the line to the next sample.
        let (u0, s) = if k == 0 || k == knots.len() - 1 || hold {
            (u_at(k), 0.0)
        } else {
            let (ua, ub) = (INPUT_VALUES[k - 1], INPUT_VALUES[k]);
            (ua, (ub - ua) / (t1 - t0))
        };
        if t <= t1 {
            return ramp_response(x, u0, s, t - t0);
        }
        x = ramp_response(x, u0, s, t1 - t0);
    }
    x
}

fn run(problem: &Problem, method: Method, keep_dense: bool) -> ident::ode::Trajectory {
    let e = &problem.experiments[0];
    let p = problem.parameter_values();
    let options = SolverOptions { rtol: 1e-12, atol: 1e-14, keep_dense, ..SolverOptions::default() };
    let ode = OdeProblem { model: e.model.as_ref(), p: &p, t0: e.t0, x0: &e.x0, t_out: &e.times, sensitivities: None };
    simulate(&ode, method, &options).unwrap_or_else(|e| panic!("{e}"))
}

/// The linear system driven by an input interpolated as `interpolation` against its closed form
/// (`held`: the piecewise exponential of a hold, else the ramp response), with both methods. At
/// rtol 1e-12 the global error of either method stays below about 1e-11 over this short,
/// non-stiff run; 1e-9 leaves room for the accumulation over the 40 samples.
fn matches_closed_form(folder: &str, interpolation: &str, held: bool) {
    let scratch = Scratch::new(folder);
    let problem = linear_problem(&scratch, interpolation);
    for method in [Method::Dopri5, Method::Esdirk5] {
        let traj = run(&problem, method, false);
        for (k, &t) in traj.t.iter().enumerate() {
            let (got, want) = (traj.state(k)[0], exact(t, held));
            assert!((got - want).abs() <= 1e-9, "{method:?} t = {t}: {got} vs {want}");
        }
    }
}

#[test]
fn a_held_input_gives_the_piecewise_exponential_solution() {
    matches_closed_form("eq-hold", "previous", true);
}

#[test]
fn a_linear_input_gives_the_ramp_response() {
    matches_closed_form("eq-linear", "linear", false);
}

/// Every step of the dense output lies between two consecutive sample times of the held input:
/// none has a jump strictly inside it, and every sample time inside the run is a step end.
#[test]
fn no_step_straddles_a_held_input_jump() {
    let scratch = Scratch::new("eq-straddle");
    let problem = linear_problem(&scratch, "previous");
    let e = &problem.experiments[0];
    assert!(e.model.breakpoints_are_jumps());
    assert_eq!(e.model.breakpoints(&problem.parameter_values()), INPUT_TIMES.to_vec());
    for method in [Method::Dopri5, Method::Esdirk5] {
        let traj = run(&problem, method, true);
        let pieces = &traj.dense.as_ref().expect("dense output").pieces;
        let mut ends: Vec<f64> = pieces.iter().map(|p| p.t0 + p.h).collect();
        ends.sort_by(f64::total_cmp);
        for jump in INPUT_TIMES {
            let straddling = pieces.iter().filter(|p| p.t0 < jump && jump < p.t0 + p.h).count();
            assert_eq!(straddling, 0, "{method:?}: {straddling} steps straddle the jump at {jump}");
            assert!(pieces.iter().any(|p| p.t0 == jump), "{method:?}: no step starts at {jump}");
        }
    }
}

// ---- derivatives of the shipped equation models ----

/// The problems that bring their own model.
fn shipped_equation_problems() -> Vec<Problem> {
    let problems: Vec<Problem> =
        common::shipped_problems().iter().map(|p| common::load(p)).filter(|p| p.definition.is_some()).collect();
    assert!(problems.len() >= 3, "expected at least three shipped equation models");
    problems
}

/// Central differences with step h = 1e-6 max(|v|, 1e-3) have a truncation error ~h^2 f''' and
/// a rounding error ~eps |f| / h; entries are compared relative to the row's size plus that
/// rounding floor, so 1e-6 separates an exact derivative from a wrong one by orders of magnitude.
fn check_derivatives(name: &str, m: &dyn Model, t: f64, x: &[f64], p: &[f64]) {
    let (n, np, no) = (x.len(), p.len(), m.info().n_outputs());
    let mut jx = vec![vec![0.0; n]; n];
    m.jacobian_x(t, x, p, &mut |i, j, v| jx[i][j] = v);
    let mut jp = vec![vec![0.0; np]; n];
    m.jacobian_p(t, x, p, &mut |i, k, v| jp[i][k] = v);
    let close = |a: f64, b: f64, size: f64| (a - b).abs() <= 1e-6 * (a.abs() + b.abs()) + 1e-9 * size;
    let (mut f, mut df, mut y, mut dy) = (vec![0.0; n], vec![0.0; n], vec![0.0; no], vec![0.0; no]);
    let mut hx = vec![vec![0.0; n + np]; no];
    for k in 0..n + np {
        let (mut vx, mut vp) = (vec![0.0; n], vec![0.0; np]);
        let v = if k < n { x[k] } else { p[k - n] };
        let h = 1e-6 * v.abs().max(1e-3);
        if k < n { vx[k] = 1.0 } else { vp[k - n] = 1.0 }
        let eval = |s: f64| {
            let xs: Vec<f64> = x.iter().zip(&vx).map(|(a, d)| a + s * h * d).collect();
            let ps: Vec<f64> = p.iter().zip(&vp).map(|(a, d)| a + s * h * d).collect();
            let (mut f, mut y) = (vec![0.0; n], vec![0.0; no]);
            m.rhs(t, &xs, &ps, &mut f);
            m.outputs(t, &xs, &ps, &mut y);
            (f, y)
        };
        let ((fp, yp), (fm, ym)) = (eval(1.0), eval(-1.0));
        m.rhs_jvp(t, x, p, &vx, &vp, &mut f, &mut df);
        m.outputs_jvp(t, x, p, &vx, &vp, &mut y, &mut dy);
        for i in 0..n {
            let fd = (fp[i] - fm[i]) / (2.0 * h);
            let size = f[i].abs() / h;
            let column = if k < n { jx[i][k] } else { jp[i][k - n] };
            assert!(close(df[i], fd, size), "{name}: df{i}/d{k}: jvp {} vs fd {fd}", df[i]);
            assert!(close(column, fd, size), "{name}: df{i}/d{k}: jacobian {column} vs fd {fd}");
        }
        for i in 0..no {
            let fd = (yp[i] - ym[i]) / (2.0 * h);
            assert!(close(dy[i], fd, y[i].abs() / h), "{name}: dy{i}/d{k}: {} vs fd {fd}", dy[i]);
            hx[i][k] = dy[i];
        }
    }
    // The transposed products against the transposed Jacobians (the same rules in reverse
    // order: equal to rounding, 1e-12 of the sum of the magnitudes).
    let lambda: Vec<f64> = (0..n).map(|i| 0.3 + 0.7 * i as f64).collect();
    let (mut gx, mut gp) = (vec![0.0; n], vec![0.0; np]);
    m.rhs_vjp(t, x, p, &lambda, &mut gx, &mut gp);
    for j in 0..n + np {
        let terms: Vec<f64> = (0..n).map(|i| lambda[i] * if j < n { jx[i][j] } else { jp[i][j - n] }).collect();
        let want: f64 = terms.iter().sum();
        let got = if j < n { gx[j] } else { gp[j - n] };
        let size: f64 = terms.iter().map(|v| v.abs()).sum();
        assert!((got - want).abs() <= 1e-12 * size + 1e-300, "{name}: rhs_vjp[{j}] {got} vs {want}");
    }
    let mu: Vec<f64> = (0..no).map(|i| 1.0 - 0.2 * i as f64).collect();
    let (mut gx, mut gp) = (vec![0.0; n], vec![0.0; np]);
    m.outputs_vjp(t, x, p, &mu, &mut gx, &mut gp);
    for j in 0..n + np {
        let terms: Vec<f64> = (0..no).map(|i| mu[i] * hx[i][j]).collect();
        let want: f64 = terms.iter().sum();
        let got = if j < n { gx[j] } else { gp[j - n] };
        let size: f64 = terms.iter().map(|v| v.abs()).sum();
        assert!((got - want).abs() <= 1e-12 * size + 1e-300, "{name}: outputs_vjp[{j}] {got} vs {want}");
    }
}

#[test]
fn every_shipped_equation_model_has_exact_derivatives() {
    for problem in shipped_equation_problems() {
        let e = &problem.experiments[0];
        let p = problem.parameter_values();
        let last = *e.times.last().unwrap();
        for (k, scale) in [(0usize, 1.0), (1, 1.1), (2, 0.9)] {
            let t = e.t0 + (last - e.t0) * (0.13 + 0.31 * k as f64);
            let x: Vec<f64> = e.x0.iter().enumerate().map(|(i, v)| v * scale + 0.05 * (i as f64 + 1.0)).collect();
            let ps: Vec<f64> = p.iter().map(|v| v * scale).collect();
            check_derivatives(&problem.name, e.model.as_ref(), t, &x, &ps);
        }
    }
}

// ---- faulty model texts ----

const MODEL: &str = r#"name = "bad"
[model]
states = { x = 1.0, v = 0.0 }
parameters = { k = 2.0 }
constants = { g = 9.81 }
variables = { drag = "0.1*v*abs(v)" }
equations = { x = "v", v = "-k*x - drag + 0*g" }

[[experiments]]
name = "run"
data = "x.csv"
  [[experiments.observables]]
  output = "x"
  sigma = 0.01
"#;

fn load_text(text: &str, files: &[(&str, &str)]) -> (Scratch, Result<Problem, ProblemError>) {
    let scratch = Scratch::new("eq-faults");
    scratch.write("x.csv", "t,x,F\n0,1,0\n1,0.5,1\n2,0.2,\n");
    for (name, body) in files {
        scratch.write(name, body);
    }
    let path = scratch.write("p.toml", text);
    let result = Problem::load(&path);
    (scratch, result)
}

/// The message of a text that must fail: one line, starting with the file at fault.
fn fault(text: &str, files: &[(&str, &str)], culprit: &str) -> String {
    let (scratch, result) = load_text(text, files);
    let message = result.map(|_| ()).expect_err("should fail").to_string();
    assert!(!message.contains('\n'), "{message}");
    let file = scratch.0.join(culprit);
    assert!(message.starts_with(&format!("{}: ", file.display())), "{message}");
    message
}

#[test]
fn each_fault_of_a_model_text_names_the_file_key_and_column() {
    let cases: Vec<(String, &str)> = vec![
        (MODEL.replace("\"-k*x - drag + 0*g\"", "\"-kk*x\""), "[model.equations] v: column 2: unknown name 'kk'"),
        (MODEL.replace("\"-k*x - drag + 0*g\"", "\"-k*atan2(x)\""), "[model.equations] v: column 4: 'atan2' takes 2 arguments, got 1"),
        (MODEL.replace("\"-k*x - drag + 0*g\"", "\"-k*x +\""), "[model.equations] v: column 7: unexpected end of the expression"),
        (MODEL.replace("x = \"v\", ", ""), "[model.states] x: has no equation in [model.equations]"),
        (MODEL.replace("x = \"v\",", "x = \"v\", w = \"1\","), "[model.equations] w: there is no state 'w'"),
        (
            MODEL.replace("drag = \"0.1*v*abs(v)\"", "drag = \"0.1*v*rate\", rate = \"2*drag\""),
            "[model.variables] rate: column 3: cycle among variables: drag -> rate -> drag",
        ),
        (
            MODEL.replace("variables =", "inputs = { F = \"linear\" }\nvariables ="),
            "[[experiments]] \"run\": supplies no [[experiments.inputs]] entry for the model input \"F\"",
        ),
        (MODEL.replace("states =", "kind = \"rc_circuit\"\nstates ="), "model: give a built-in `kind` or a model written as equations"),
        (MODEL.replace("inputs", "x").replace("[model]", "[model]\ninputs = { F = \"cubic\" }"), "[model.inputs] F: \"cubic\" is not"),
    ];
    for (text, want) in cases {
        let got = fault(&text, &[], "p.toml");
        assert!(got.contains(want), "{got:?} does not contain {want:?}");
    }
}

#[test]
fn a_model_file_fault_names_the_model_file() {
    let model = "[states]\nx = 1.0\n[equations]\nx = \"-x + sin(\"\n";
    let text = MODEL.replace(
        "states = { x = 1.0, v = 0.0 }\nparameters = { k = 2.0 }\nconstants = { g = 9.81 }\nvariables = { drag = \"0.1*v*abs(v)\" }\nequations = { x = \"v\", v = \"-k*x - drag + 0*g\" }",
        "file = \"m.toml\"",
    );
    let got = fault(&text, &[("m.toml", model)], "m.toml");
    assert!(got.contains("[equations] x: column 10: unexpected end of the expression"), "{got}");
}

#[test]
fn an_empty_input_cell_is_an_error_with_its_row() {
    let text = MODEL
        .replace("variables =", "inputs = { F = \"previous\" }\nvariables =")
        .replace("  [[experiments.observables]]", "  [[experiments.inputs]]\n  input = \"F\"\n  [[experiments.observables]]");
    let got = fault(&text, &[], "x.csv");
    assert!(got.contains("row 3") && got.contains("column \"F\"") && got.contains("measured input"), "{got}");
}

#[test]
fn a_model_with_inputs_loads_and_names_its_inputs() {
    let text = MODEL
        .replace("variables =", "inputs = { F = \"previous\" }\nvariables =")
        .replace("- drag", "- drag + F")
        .replace("  [[experiments.observables]]", "  [[experiments.inputs]]\n  input = \"F\"\n  column = \"x\"\n  [[experiments.observables]]");
    let (_scratch, result) = load_text(&text, &[]);
    let problem = result.unwrap_or_else(|e| panic!("{e}"));
    let e = &problem.experiments[0];
    assert_eq!(e.inputs.len(), 1);
    assert_eq!(e.inputs[0].signal.values, vec![1.0, 0.5, 0.2]);
    assert_eq!(problem.info.output_names(), ["x", "v"]);
    assert!(Path::new(&e.inputs[0].data_file).ends_with("x.csv"));
}

// ---- through the binary ----

#[test]
fn the_binary_rejects_a_faulty_model_with_one_line_and_exit_1() {
    let scratch = Scratch::new("eq-cli");
    scratch.write("x.csv", "t,x\n0,1\n1,0.5\n2,0.2\n");
    scratch.write("p.toml", &MODEL.replace("\"-k*x - drag + 0*g\"", "\"-k*x - kk\""));
    for command in ["fit", "simulate"] {
        let run = cli_support::ident(&scratch.0, &[command, "p.toml"]);
        cli_support::assert_failure(&run, &["p.toml", "[model.equations] v", "column 8", "unknown name 'kk'"]);
    }
}

#[test]
fn ident_models_describes_a_model_file() {
    let run = cli_support::ident(&root(), &["models", "models/mass_spring.toml"]);
    cli_support::assert_success(&run);
    for line in ["mass_spring: cart on a spring", "  k            2 ", "F            linear", "dv/dt        = (F - k*x - drag) / m", "energy"] {
        assert!(run.stdout.contains(line), "{line:?} missing:\n{}", run.stdout);
    }
    let scratch = Scratch::new("eq-models");
    scratch.write("m.toml", "[states]\nx = 1\n[equations]\nx = \"-y\"\n");
    let run = cli_support::ident(&scratch.0, &["models", "m.toml"]);
    cli_support::assert_failure(&run, &["m.toml", "[equations] x", "column 2", "unknown name 'y'"]);
}

// ---- the generated 200-state model ----

/// models/nozzle200.toml (benches/nozzle_equations.py 100) is the built-in nozzle with 100 nodes
/// per layer: the graph finds its chain (tridiagonal), and both integrate to the same T2 and T4
/// at the ex3 samples. The equations group the same physics with different roundings, so the
/// trajectories agree to the integration tolerance (rtol 1e-8 on temperatures of 300-1300 K),
/// checked at 1e-6 relative.
#[test]
fn the_generated_nozzle_matches_the_built_in_one() {
    let built_in = common::load(&root().join("benches/nozzle200.toml"));
    let equations = common::load(&root().join("benches/nozzle200-equations.toml"));
    let (ea, eb) = (&built_in.experiments[0], &equations.experiments[0]);
    assert_eq!(eb.model.info().n_states(), 200);
    assert_eq!(eb.model.sparsity(), ident::model::Sparsity::Banded { lower: 1, upper: 1 });
    let options = SolverOptions { rtol: 1e-8, atol: 1e-8, ..SolverOptions::default() };
    let outputs = |problem: &Problem, e: &ident::problem::Experiment| {
        let p = problem.parameter_values();
        let ode = OdeProblem { model: e.model.as_ref(), p: &p, t0: e.t0, x0: &e.x0, t_out: &e.times, sensitivities: None };
        let traj = simulate(&ode, Method::Esdirk5, &options).unwrap_or_else(|e| panic!("{e}"));
        let info = e.model.info();
        let (t2, t4) = (info.output_index("T2").unwrap(), info.output_index("T4").unwrap());
        let mut y = vec![0.0; info.n_outputs()];
        (0..traj.t.len())
            .map(|k| {
                e.model.outputs(traj.t[k], traj.state(k), &p, &mut y);
                (y[t2], y[t4])
            })
            .collect::<Vec<_>>()
    };
    let (ya, yb) = (outputs(&built_in, ea), outputs(&equations, eb));
    for (k, (a, b)) in ya.iter().zip(&yb).enumerate() {
        assert!((a.0 - b.0).abs() <= 1e-6 * a.0 && (a.1 - b.1).abs() <= 1e-6 * a.1, "sample {k}: {a:?} vs {b:?}");
    }
    let p = equations.parameter_values();
    let x: Vec<f64> = (0..200).map(|i| 300.0 + 2.0 * i as f64).collect();
    check_derivatives("nozzle200", eb.model.as_ref(), 0.5, &x, &p);
}

/// x' = -1/(2x) from x = 1 is x = sqrt(1 - t), which reaches 0 at t = 1 with an infinite
/// slope: both integrators must fail there as a value, never panic.
#[test]
fn a_non_finite_right_hand_side_fails_the_integration() {
    let scratch = Scratch::new("eq-nonfinite");
    let mut data = String::from("t,x\n");
    for k in 0..=20 {
        data.push_str(&format!("{},0\n", k as f64 * 0.1));
    }
    scratch.write("x.csv", &data);
    let problem = scratch.problem(
        "p.toml",
        r#"name = "blowup"
[model]
states = { x = 1.0 }
equations = { x = "-1/(2*x) + 0*sqrt(x)" }
[[experiments]]
name = "run"
data = "x.csv"
  [[experiments.observables]]
  output = "x"
  sigma = 0.01
"#,
    );
    let e = &problem.experiments[0];
    for method in [Method::Dopri5, Method::Esdirk5] {
        let ode = OdeProblem { model: e.model.as_ref(), p: &[], t0: 0.0, x0: &e.x0, t_out: &e.times, sensitivities: None };
        let failure = simulate(&ode, method, &SolverOptions::default()).expect_err("the solution ends at t = 1");
        // The last accepted step may carry x a rounding past zero before sqrt(x) turns NaN.
        assert!(failure.t > 0.9 && failure.t < 1.0 + 1e-6, "{method:?} failed at t = {}", failure.t);
    }
}

/// The fit report of a model with measured inputs draws the residuals' cross-correlation with
/// each input; an input that is constant over the observations has none to draw, and the fit
/// and its report go on without it.
#[test]
fn reports_draw_the_cross_correlation_with_each_varying_input() {
    let scratch = Scratch::new("equations-ccf");
    let problem = linear_problem(&scratch, "linear");
    let text = std::fs::read_to_string(scratch.path("p.toml")).unwrap();
    let fitted = text.replace("[[experiments]]", "[[parameters]]\nname = \"a\"\ninitial = 1.5\nlower = 0.1\nupper = 10.0\n\n[[experiments]]");
    let path = scratch.write("fit.toml", &fitted);
    assert_eq!(problem.experiments[0].inputs.len(), 1);
    let out = scratch.path("report");
    let run = cli_support::ident(&scratch.0, &["fit", path.to_str().unwrap(), "--out", out.to_str().unwrap(), "--quiet", "--starts", "2"]);
    cli_support::assert_success(&run);
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(report.contains("### Residual cross-correlation with the measured inputs"), "{report}");
    assert!(out.join("ccf_run_x_u.svg").exists());

    // The same with the input held at one value: no cross-correlation section, the fit succeeds.
    scratch.write("u.csv", "t,u\n0,1\n5,1\n");
    let out = scratch.path("constant");
    let run = cli_support::ident(&scratch.0, &["fit", path.to_str().unwrap(), "--out", out.to_str().unwrap(), "--quiet", "--starts", "2"]);
    cli_support::assert_success(&run);
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(!report.contains("cross-correlation with the measured inputs") && !out.join("ccf_run_x_u.svg").exists());
}
