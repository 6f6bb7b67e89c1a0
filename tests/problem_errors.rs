//! Problem files and data files, malformed and valid, through `Problem::load`.
//!
//! Each malformed case must fail with one line that starts with the file at fault and names the
//! culprit (the key, the name, the row); each valid case must load with the values the SPEC
//! gives (defaults filled, paths resolved against the problem file, skipped cells counted,
//! per-experiment constants applied). The model is `rc_circuit` (MODELS.md section 6: state Vc,
//! parameters R = 1000, C = 1e-3, constant V0 = 1), whose right-hand side (V0 - Vc)/(R C) is
//! simple enough to check the built models by hand.

use std::path::PathBuf;

use ident::problem::{
    GradientKind, IntegratorChoice, Loss, Problem, ProblemError, Scale, Sense, Sigma, Target, DEFAULT_ATOL,
    DEFAULT_HUBER_DELTA, DEFAULT_MAX_ITER, DEFAULT_RTOL, DEFAULT_SEED, DEFAULT_STARTS,
};

mod common;

use common::{Scratch, CHARGE_CSV, RC_BASE as BASE};

/// Writes the problem (and the data files) and loads it.
fn load(problem: &str, files: &[(&str, &str)]) -> (Scratch, PathBuf, Result<Problem, ProblemError>) {
    let scratch = Scratch::new("problem-errors");
    for (name, text) in files {
        scratch.write(name, text);
    }
    let path = scratch.write("p.toml", problem);
    let result = Problem::load(&path);
    (scratch, path, result)
}

fn assert_one_line(message: &str) {
    assert!(!message.contains('\n') && !message.contains('\r'), "not one line: {message:?}");
}

/// The error of loading `problem` with `files`: one line, starting with the file named by
/// `culprit_file` ("p.toml" or a data file), containing every `says`.
fn fails(problem: &str, files: &[(&str, &str)], culprit_file: &str, says: &[&str]) -> String {
    let (scratch, _, result) = load(problem, files);
    let message = match result {
        Ok(_) => panic!("loaded, but should fail with {says:?}:\n{problem}"),
        Err(e) => e.to_string(),
    };
    assert_one_line(&message);
    let file = scratch.0.join(culprit_file);
    assert!(message.starts_with(&format!("{}: ", file.display())), "does not start with {}: {message}", file.display());
    for s in says {
        assert!(message.contains(s), "{message:?} does not contain {s:?}");
    }
    message
}

fn fails_toml(problem: &str, says: &[&str]) -> String {
    fails(problem, &[("charge.csv", CHARGE_CSV)], "p.toml", says)
}

fn fails_csv(csv: &str, says: &[&str]) -> String {
    fails(BASE, &[("charge.csv", csv)], "charge.csv", says)
}

// ---- syntax and schema (serde, with line and column) ----

#[test]
fn unknown_top_level_key() {
    let m = fails_toml(&format!("nmae = \"x\"\n{BASE}"), &["line 1, column 1:", "unknown field \"nmae\""]);
    assert!(m.contains("expected one of"), "{m}");
}

#[test]
fn unknown_key_in_a_parameter_gives_its_line() {
    let problem = BASE.replace("lower = 10.0", "lowr = 10.0");
    // "lowr" is on line 9 of BASE.
    fails_toml(&problem, &["line 9, column 1:", "unknown field \"lowr\""]);
}

#[test]
fn unknown_key_in_an_observable() {
    fails_toml(&BASE.replace("sigma = 0.01", "sigma = 0.01\n  weight = 2"), &["line 19", "unknown field \"weight\""]);
}

#[test]
fn wrong_type_of_value() {
    fails_toml(&BASE.replace("initial = 500.0", "initial = \"big\""), &["line 8", "invalid type: string \"big\", expected a number"]);
}

#[test]
fn broken_toml_syntax() {
    fails_toml(&BASE.replace("upper = 1e4", "upper = = 1e4"), &["line 10"]);
}

#[test]
fn missing_required_key() {
    fails_toml(&BASE.replace("kind = \"rc_circuit\"", ""), &["missing field \"kind\""]);
}

#[test]
fn unknown_scale_word() {
    fails_toml(&BASE.replace("scale = \"log\"", "scale = \"ln\""), &["line 11", "\"ln\"", "\"lin\"", "\"log\""]);
}

#[test]
fn unreadable_problem_file() {
    let scratch = Scratch::new("problem-errors");
    let path = scratch.0.join("absent.toml");
    let m = Problem::load(&path).unwrap_err().to_string();
    assert_one_line(&m);
    assert!(m.starts_with(&format!("{}: cannot read", path.display())), "{m}");
}

// ---- model ----

#[test]
fn unknown_model_kind() {
    fails_toml(&BASE.replace("\"rc_circuit\"", "\"rc\""), &["model.kind:", "unknown model kind 'rc'", "rc_circuit"]);
}

#[test]
fn option_the_model_lacks() {
    fails_toml(&BASE.replace("kind = \"rc_circuit\"", "kind = \"rc_circuit\"\noptions = { nodes = 2 }"), &["model.options:", "no option 'nodes'"]);
}

/// The nozzle's node count is bounded: the stiffness analysis forms a dense Jacobian of 2n states.
#[test]
fn too_many_nozzle_nodes() {
    let text = BASE.replace("kind = \"rc_circuit\"", "kind = \"nozzle\"\noptions = { nodes = 9223372036854775807 }");
    fails_toml(&text, &["model.options:", "option 'nodes'", "at most 1000, got 9223372036854775807"]);
}

#[test]
fn option_of_a_wrong_type() {
    fails_toml(&BASE.replace("kind = \"rc_circuit\"", "kind = \"rc_circuit\"\noptions = { nodes = 2.5 }"), &["model.options.\"nodes\"", "string or an integer"]);
}

#[test]
fn constant_the_model_lacks() {
    fails_toml(&BASE.replace("kind = \"rc_circuit\"", "kind = \"rc_circuit\"\nconstants = { V1 = 2.0 }"), &["model.constants:", "no constant 'V1'", "V0"]);
}

#[test]
fn non_finite_constant() {
    fails_toml(&BASE.replace("kind = \"rc_circuit\"", "kind = \"rc_circuit\"\nconstants = { V0 = inf }"), &["model.constants.\"V0\"", "not a finite number"]);
}

// ---- parameters ----

#[test]
fn parameter_the_model_lacks() {
    let m = fails_toml(&BASE.replace("name = \"R\"", "name = \"Kx\""), &["[[parameters]] \"Kx\":", "model rc_circuit has no parameter \"Kx\"", "R, C"]);
    assert!(m.contains("(parameters: R, C"), "{m}");
}

#[test]
fn initial_state_the_model_lacks() {
    fails_toml(&BASE.replace("name = \"R\"", "name = \"x0.Q\""), &["[[parameters]] \"x0.Q\":", "no state \"Q\"", "Vc"]);
}

#[test]
fn parameter_listed_twice() {
    let twice = BASE.replace("[[experiments]]", "[[parameters]]\nname = \"R\"\nestimate = false\n\n[[experiments]]");
    fails_toml(&twice, &["[[parameters]] \"R\":", "listed twice"]);
}

#[test]
fn estimated_parameter_without_upper_bound() {
    fails_toml(&BASE.replace("upper = 1e4", ""), &["[[parameters]] \"R\":", "upper missing"]);
}

#[test]
fn lower_not_below_upper() {
    fails_toml(&BASE.replace("upper = 1e4", "upper = 10.0"), &["[[parameters]] \"R\":", "lower = 10 must be below upper = 10"]);
}

#[test]
fn initial_outside_the_bounds() {
    fails_toml(&BASE.replace("initial = 500.0", "initial = 5.0"), &["[[parameters]] \"R\":", "initial = 5 is outside the bounds [10, 10000]"]);
}

#[test]
fn log_scale_needs_positive_lower_bound() {
    let problem = BASE.replace("lower = 10.0", "lower = 0.0");
    fails_toml(&problem, &["[[parameters]] \"R\":", "scale = \"log\" needs lower > 0"]);
}

#[test]
fn nan_initial_value() {
    fails_toml(&BASE.replace("initial = 500.0", "initial = nan"), &["[[parameters]] \"R\": initial", "not a finite number"]);
}

#[test]
fn infinite_bound() {
    fails_toml(&BASE.replace("upper = 1e4", "upper = +inf"), &["[[parameters]] \"R\": upper", "not a finite number"]);
}

// ---- constraints ----

#[test]
fn constraint_on_an_unlisted_parameter() {
    let problem = BASE.replace("[[experiments]]", "[[constraints]]\nexpr = \"R - 1000*C >= 0\"\n\n[[experiments]]");
    fails_toml(&problem, &["[[constraints]] \"R - 1000*C >= 0\":", "\"C\" is not a listed parameter"]);
}

#[test]
fn malformed_constraint() {
    let problem = BASE.replace("[[experiments]]", "[[constraints]]\nexpr = \"R > 20\"\n\n[[experiments]]");
    fails_toml(&problem, &["[[constraints]] \"R > 20\":", "\">=\""]);
}

// ---- experiments ----

#[test]
fn no_experiment() {
    let problem = &BASE[..BASE.find("[[experiments]]").expect("base")];
    fails_toml(problem, &["experiments:", "at least one"]);
}

#[test]
fn experiment_name_used_twice() {
    let again = &BASE[BASE.find("[[experiments]]").expect("base")..];
    fails_toml(&format!("{BASE}\n{again}"), &["[[experiments]] \"charge\":", "used twice"]);
}

#[test]
fn experiment_without_data_or_times() {
    fails_toml(&BASE.replace("data = \"charge.csv\"", ""), &["[[experiments]] \"charge\":", "needs `data`"]);
}

#[test]
fn experiment_with_data_and_times() {
    let problem = BASE.replace("data = \"charge.csv\"", "data = \"charge.csv\"\ntimes = { stop = 1.0, step = 0.1 }");
    fails_toml(&problem, &["[[experiments]] \"charge\":", "not both"]);
}

#[test]
fn times_grid_with_non_positive_step() {
    let problem = BASE.replace("data = \"charge.csv\"", "times = { stop = 1.0, step = 0.0 }");
    fails_toml(&problem, &["[[experiments]] \"charge\": times.step", "must be positive"]);
}

#[test]
fn times_grid_starting_before_t0() {
    let problem = BASE.replace("data = \"charge.csv\"", "t0 = 1.0\ntimes = { start = 0.5, stop = 2.0, step = 0.1 }");
    fails_toml(&problem, &["times.start", "0.5 is before t0 = 1"]);
}

#[test]
fn missing_data_file() {
    fails(BASE, &[], "p.toml", &["[[experiments]] \"charge\": data \"charge.csv\"", "cannot read"]);
}

#[test]
fn output_the_model_lacks() {
    fails_toml(&BASE.replace("output = \"Vc\"", "output = \"Vr\""), &["observable \"Vr\"", "no output \"Vr\" (outputs: Vc)"]);
}

#[test]
fn sigma_not_positive() {
    fails_toml(&BASE.replace("sigma = 0.01", "sigma = -0.01"), &["observable \"Vc\": sigma", "positive", "-0.01"]);
    fails_toml(&BASE.replace("sigma = 0.01", "sigma = 0"), &["observable \"Vc\": sigma", "got 0"]);
}

#[test]
fn sigma_word_other_than_estimate() {
    fails_toml(&BASE.replace("sigma = 0.01", "sigma = \"guess\""), &["observable \"Vc\": sigma", "\"estimate\"", "\"guess\""]);
}

#[test]
fn experiment_x0_of_an_unknown_state() {
    fails_toml(&BASE.replace("data = \"charge.csv\"", "data = \"charge.csv\"\nx0 = { Q = 1.0 }"), &["[[experiments]] \"charge\": x0.\"Q\"", "no state \"Q\""]);
}

#[test]
fn experiment_constant_the_model_lacks() {
    let problem = BASE.replace("data = \"charge.csv\"", "data = \"charge.csv\"\nconstants = { V2 = 1.0 }");
    fails_toml(&problem, &["[[experiments]] \"charge\": constants", "no constant 'V2'"]);
}

#[test]
fn experiment_without_observables() {
    let problem = &BASE[..BASE.find("  [[experiments.observables]]").expect("base")];
    fails_toml(problem, &["[[experiments]] \"charge\":", "no [[experiments.observables]]"]);
}

// ---- data files (row and column) ----

#[test]
fn time_that_does_not_increase() {
    let m = fails_csv("t,Vc\n0,0\n1,0.6\n0.5,0.4\n2,0.8\n", &["row 3 (line 4): time 0.5 does not increase (previous 1)"]);
    assert!(m.ends_with("charge.csv: row 3 (line 4): time 0.5 does not increase (previous 1)"), "{m}");
}

#[test]
fn repeated_time() {
    fails_csv("t,Vc\n0,0\n1,0.6\n1,0.6\n", &["row 3 (line 4): time 1 does not increase (previous 1)"]);
}

#[test]
fn non_numeric_cell() {
    fails_csv("t,Vc\n0,0\n0.5,abc\n1,0.6\n", &["row 2 (line 3), column \"Vc\": \"abc\" is not a number"]);
}

#[test]
fn non_numeric_time() {
    fails_csv("t,Vc\n0,0\n0,5,0.3\n1,0.6\n", &["row 2 (line 3)"]);
    fails_csv("t,Vc\n0,0\nhalf,0.3\n1,0.6\n", &["row 2 (line 3), column \"t\": \"half\" is not a number"]);
}

#[test]
fn infinite_observation() {
    fails_csv("t,Vc\n0,0\n0.5,inf\n1,0.6\n", &["row 2 (line 3), column \"Vc\": inf is not finite"]);
}

#[test]
fn missing_time_column() {
    fails_csv("time,Vc\n0,0\n1,0.6\n", &["no column \"t\" (columns: \"time\", \"Vc\")", "experiment \"charge\""]);
}

#[test]
fn missing_observable_column() {
    let problem = BASE.replace("output = \"Vc\"", "output = \"Vc\"\n  column = \"V_c\"");
    fails(&problem, &[("charge.csv", CHARGE_CSV)], "charge.csv", &["no column \"V_c\""]);
}

#[test]
fn a_single_data_row() {
    fails_csv("t,Vc\n0,0\n", &["1 data row(s): at least 2"]);
}

#[test]
fn sample_before_t0() {
    let problem = BASE.replace("data = \"charge.csv\"", "data = \"charge.csv\"\nt0 = 0.25");
    fails(&problem, &[("charge.csv", CHARGE_CSV)], "charge.csv", &["row 1 (line 2): time 0 is before t0 = 0.25"]);
}

#[test]
fn empty_data_file() {
    fails_csv("", &["not a readable CSV file"]);
}

#[test]
fn data_path_shown_without_parent_steps() {
    let problem = BASE.replace("data = \"charge.csv\"", "data = \"../datasets/charge.csv\"");
    let scratch = Scratch::new("problem-errors");
    scratch.write("datasets/charge.csv", "t,Vc\n0,0\n1,x\n");
    let path = scratch.write("problems/p.toml", &problem);
    let m = Problem::load(&path).unwrap_err().to_string();
    let shown = scratch.0.join("datasets/charge.csv");
    assert!(m.starts_with(&format!("{}: row 2 (line 3)", shown.display())), "{m}");
}

// ---- solver, fit, expect ----

#[test]
fn unknown_integrator() {
    fails_toml(&format!("{BASE}\n[solver]\nintegrator = \"rk4\"\n"), &["solver.integrator", "\"rk4\"", "auto, dopri5, esdirk5"]);
}

#[test]
fn tolerances_out_of_range() {
    fails_toml(&format!("{BASE}\n[solver]\nrtol = 1.0\n"), &["solver.rtol", "(0, 1)"]);
    fails_toml(&format!("{BASE}\n[solver]\natol = 0.0\n"), &["solver.atol", "positive"]);
    fails_toml(&format!("{BASE}\n[solver]\natol = nan\n"), &["solver.atol", "not a finite number"]);
}

#[test]
fn fit_settings_out_of_range() {
    fails_toml(&format!("{BASE}\n[fit]\nloss = \"l3\"\n"), &["line 21", "\"l3\"", "\"huber\""]);
    fails_toml(&format!("{BASE}\n[fit]\nstarts = 0\n"), &["fit.starts", "at least 1, got 0"]);
    // Every start point is drawn before any runs: an absurd count is refused, not allocated.
    fails_toml(&format!("{BASE}\n[fit]\nstarts = 9223372036854775807\n"), &["fit.starts", "at most 100000"]);
    fails_toml(&format!("{BASE}\n[fit]\nmax_iter = -3\n"), &["fit.max_iter", "got -3"]);
    fails_toml(&format!("{BASE}\n[fit]\nhuber_delta = -1.0\n"), &["fit.huber_delta", "positive"]);
    fails_toml(&format!("{BASE}\n[fit]\nseed = -1\n"), &["fit.seed"]);
    fails_toml(&format!("{BASE}\n[fit]\ngradient = \"backward\"\n"), &["line 21", "\"backward\"", "\"adjoint\""]);
    fails_toml(&format!("{BASE}\n[fit]\nwarm_up = \"yes\"\n"), &["line 21", "expected a boolean"]);
}

#[test]
fn expectation_of_a_quantity_not_estimated() {
    fails_toml(&format!("{BASE}\n[expect]\nC = {{ value = 1e-3, rtol = 1e-3 }}\n"), &["[expect] \"C\"", "not an estimated quantity (estimated: R)"]);
    fails_toml(&format!("{BASE}\n[expect]\n\"sigma.Vc\" = {{ value = 0.01, rtol = 0.1 }}\n"), &["[expect] \"sigma.Vc\""]);
}

#[test]
fn expectation_without_tolerance() {
    fails_toml(&format!("{BASE}\n[expect]\nR = {{ value = 1000.0 }}\n"), &["[expect] \"R\"", "rtol or atol"]);
    fails_toml(&format!("{BASE}\n[expect]\nR = {{ value = 1000.0, rtol = -1.0 }}\n"), &["[expect] \"R\": rtol", "positive"]);
}

#[test]
fn unsafe_problem_name() {
    fails_toml(&BASE.replace("name = \"rc\"", "name = \"../../etc\""), &["name:", "letters, digits"]);
}

// ---- require_data ----

#[test]
fn too_few_samples_to_fit() {
    // Two estimated parameters and an estimated sigma need more than 3 finite samples; the
    // file has 4 rows of which 1 is empty.
    let problem = BASE
        .replace("[[experiments]]", "[[parameters]]\nname = \"C\"\nlower = 1e-4\nupper = 1e-2\ninitial = 1e-3\n\n[[experiments]]")
        .replace("sigma = 0.01", "sigma = \"estimate\"");
    let (_scratch, path, result) = load(&problem, &[("charge.csv", "t,Vc\n0,0\n1,0.63\n2,\n3,0.95\n")]);
    let p = result.expect("loads: simulate works without enough data");
    assert_eq!(p.n_data(), 3);
    let m = p.require_data().unwrap_err().to_string();
    assert_one_line(&m);
    assert!(m.starts_with(&format!("{}: too few samples: 3 finite observations for 3 estimated", path.display())), "{m}");
}

#[test]
fn fitting_an_experiment_without_data() {
    let problem = BASE.replace("data = \"charge.csv\"", "times = { stop = 3.0, step = 0.5 }");
    let (_scratch, path, result) = load(&problem, &[]);
    let p = result.expect("loads for simulate");
    let m = p.require_data().unwrap_err().to_string();
    assert_one_line(&m);
    assert!(m.starts_with(&format!("{}: [[experiments]] \"charge\": has no data", path.display())), "{m}");
}

// ---- valid files ----

#[test]
fn defaults_are_filled_in() {
    let (_scratch, path, result) = load(BASE, &[("charge.csv", CHARGE_CSV)]);
    let p = result.expect("valid");
    assert_eq!(p.name, "rc");
    assert_eq!(p.title, "rc");
    assert_eq!(p.path, path);
    assert_eq!(p.model_kind, "rc_circuit");
    assert_eq!(p.solver.integrator, IntegratorChoice::Auto);
    assert_eq!((p.solver.rtol, p.solver.atol), (DEFAULT_RTOL, DEFAULT_ATOL));
    assert_eq!((DEFAULT_RTOL, DEFAULT_ATOL), (1e-8, 1e-10), "SPEC.md's defaults");
    assert_eq!(p.fit.loss, Loss::L2);
    assert_eq!(p.fit.gradient, None);
    assert_eq!((p.fit.huber_delta, p.fit.starts, p.fit.seed, p.fit.max_iter), (1.345, 10, 1, 200));
    assert!(p.fit.warm_up, "the warm-up phase is on unless switched off");
    assert_eq!(
        (DEFAULT_HUBER_DELTA, DEFAULT_STARTS, DEFAULT_SEED, DEFAULT_MAX_ITER),
        (p.fit.huber_delta, p.fit.starts, p.fit.seed, p.fit.max_iter)
    );
    let r = &p.parameters[0];
    assert_eq!((r.target, r.initial, r.lower, r.upper, r.scale, r.estimate), (Target::Parameter(0), 500.0, Some(10.0), Some(1e4), Scale::Log, true));
    assert_eq!(p.parameter_values(), vec![500.0, 1e-3]);
    assert_eq!(p.estimated().len(), 1);
    let e = &p.experiments[0];
    assert_eq!((e.t0, e.x0.clone(), e.x0_own.clone()), (0.0, vec![0.0], vec![false]));
    assert_eq!(e.times, vec![0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0]);
    let o = &e.observables[0];
    assert_eq!((o.output.as_str(), o.output_index, o.column.as_str(), o.sigma), ("Vc", 0, "Vc", Sigma::Fixed(0.01)));
    assert_eq!(o.values[2], 0.6321);
    assert_eq!((o.skipped, p.n_data()), (0, 7));
    assert!(p.constraints.is_empty() && p.expect.is_empty() && p.report_out.is_none());
    p.require_data().expect("7 samples for 1 parameter");
}

#[test]
fn a_fixed_parameter_defaults_to_the_model_value() {
    let problem = BASE.replace("[[experiments]]", "[[parameters]]\nname = \"C\"\nestimate = false\n\n[[parameters]]\nname = \"x0.Vc\"\nestimate = false\n\n[[experiments]]");
    let (_scratch, _, result) = load(&problem, &[("charge.csv", CHARGE_CSV)]);
    let p = result.expect("valid");
    let c = &p.parameters[1];
    assert_eq!((c.target, c.initial, c.lower, c.upper, c.scale, c.estimate), (Target::Parameter(1), 1e-3, None, None, Scale::Lin, false));
    assert_eq!((p.parameters[2].target, p.parameters[2].initial), (Target::InitialState(0), 0.0));
}

#[test]
fn paths_are_resolved_against_the_problem_file() {
    let problem = BASE.replace("data = \"charge.csv\"", "data = \"../datasets/charge.csv\"")
        + "\n[report]\nout = \"../reports/rc\"\n";
    let scratch = Scratch::new("problem-errors");
    scratch.write("datasets/charge.csv", CHARGE_CSV);
    let path = scratch.write("problems/p.toml", &problem);
    let p = Problem::load(&path).expect("valid");
    // Relative to the problem file's folder, with the `..` step taken: datasets/ is a sibling.
    assert_eq!(p.experiments[0].data_file.as_deref(), Some(scratch.0.join("datasets/charge.csv").as_path()));
    assert_eq!(p.report_out.as_deref(), Some(scratch.0.join("reports/rc").as_path()));
    assert_eq!(p.n_data(), 7);
}

#[test]
fn empty_and_nan_cells_are_skipped_and_counted() {
    let problem = BASE.replace("output = \"Vc\"", "output = \"Vc\"\n  column = \"v\"");
    let csv = "t,v,other\n0,0,x\n0.5,,x\n1,NaN,x\n1.5,0.7769,x\n2,nan,x\n";
    let (_scratch, _, result) = load(&problem, &[("charge.csv", csv)]);
    let p = result.expect("valid: empty and NaN cells are not errors");
    let o = &p.experiments[0].observables[0];
    assert_eq!(o.column, "v");
    assert_eq!(o.skipped, 3);
    assert_eq!(o.values.len(), 5);
    assert!(o.values[1].is_nan() && o.values[2].is_nan() && o.values[4].is_nan());
    assert_eq!((o.values[0], o.values[3]), (0.0, 0.7769));
    assert_eq!((p.n_data(), p.n_skipped()), (2, 3));
}

#[test]
fn integer_columns_become_floats() {
    let problem = BASE.replace("data = \"charge.csv\"", "data = \"charge.csv\"\ntime = \"time_ms\"");
    let (_scratch, _, result) = load(&problem, &[("charge.csv", "time_ms,Vc\n0,0\n500,1\n1000,2\n")]);
    let p = result.expect("valid");
    assert_eq!(p.experiments[0].times, vec![0.0, 500.0, 1000.0]);
    assert_eq!(p.experiments[0].observables[0].values, vec![0.0, 1.0, 2.0]);
}

/// rc_circuit's rhs at Vc = 0 with R = 1000 ohm, C = 1e-3 F (R C = 1 s) is V0 itself, so the
/// built models show which V0 each experiment got.
fn rate_at_rest(model: &dyn ident::model::Model) -> f64 {
    let mut dx = [0.0];
    model.rhs(0.0, &[0.0], &[1000.0, 1e-3], &mut dx);
    dx[0]
}

#[test]
fn experiment_constants_override_the_problem_constants() {
    let problem = BASE.replace("kind = \"rc_circuit\"", "kind = \"rc_circuit\"\nconstants = { V0 = 2.0 }")
        + r#"
[[experiments]]
name = "high"
data = "charge.csv"
constants = { V0 = 5.0 }
  [[experiments.observables]]
  output = "Vc"
  sigma = 1
"#;
    let (_scratch, _, result) = load(&problem, &[("charge.csv", CHARGE_CSV)]);
    let p = result.expect("valid");
    assert_eq!(p.constants.get("V0"), Some(&2.0));
    assert_eq!(rate_at_rest(p.experiments[0].model.as_ref()), 2.0);
    assert_eq!(rate_at_rest(p.experiments[1].model.as_ref()), 5.0);
    // An integer sigma is a number too.
    assert_eq!(p.experiments[1].observables[0].sigma, Sigma::Fixed(1.0));
}

#[test]
fn initial_states_model_default_then_parameter_then_experiment() {
    let problem = BASE.replace("[[experiments]]", "[[parameters]]\nname = \"x0.Vc\"\ninitial = 0.3\nlower = 0.0\nupper = 1.0\n\n[[experiments]]")
        .replace("data = \"charge.csv\"", "data = \"charge.csv\"\nx0 = { Vc = 0.7 }")
        + r#"
[[experiments]]
name = "grid"
t0 = 0.5
times = { stop = 1.5, step = 0.1 }
  [[experiments.observables]]
  output = "Vc"
  sigma = "estimate"
"#;
    let (_scratch, _, result) = load(&problem, &[("charge.csv", CHARGE_CSV)]);
    let mut p = result.expect("valid");
    let (own, grid) = (&p.experiments[0], &p.experiments[1]);
    assert_eq!((own.x0.clone(), own.x0_own.clone()), (vec![0.7], vec![true]));
    assert_eq!((grid.x0.clone(), grid.x0_own.clone()), (vec![0.3], vec![false]));
    // The grid starts at t0 and includes stop: 0.5, 0.6, ..., 1.5 (11 samples); each time is
    // start + i*step, within a few ulps of the decimal value.
    assert_eq!(grid.times.len(), 11);
    assert_eq!(grid.times[0], 0.5);
    assert!((grid.times[10] - 1.5).abs() < 1e-12);
    assert_eq!(grid.data_file, None);
    assert!(grid.observables[0].values.iter().all(|v| v.is_nan()) && grid.observables[0].values.len() == 11);
    assert_eq!(p.estimated_sigmas(), vec!["Vc"]);

    // --set moves x0.Vc where the experiment does not fix it.
    p.set_value("x0.Vc", 0.9).expect("a listed initial state");
    assert_eq!((p.experiments[0].x0[0], p.experiments[1].x0[0]), (0.7, 0.9));
}

#[test]
fn set_value_moves_listed_and_unlisted_parameters() {
    let (_scratch, _, result) = load(BASE, &[("charge.csv", CHARGE_CSV)]);
    let mut p = result.expect("valid");
    p.set_value("R", 1e6).expect("listed; bounds are not enforced for simulate");
    p.set_value("C", 2e-3).expect("unlisted model parameter");
    assert_eq!(p.parameter_values(), vec![1e6, 2e-3]);
    assert_eq!(p.estimated().len(), 1, "an unlisted parameter stays fixed");
    let e = p.set_value("L", 1.0).unwrap_err().to_string();
    assert!(e.starts_with("--set \"L\": model rc_circuit has no parameter \"L\""), "{e}");
    let e = p.set_value("R", f64::NAN).unwrap_err().to_string();
    assert!(e.contains("not finite"), "{e}");
    let e = p.set_value("x0.Q", 1.0).unwrap_err().to_string();
    assert!(e.contains("no state \"Q\""), "{e}");
}

#[test]
fn full_problem_with_every_table() {
    let problem = r#"
name = "rc-full"
title = "RC circuit: R and C"

[model]
kind = "rc_circuit"
options = { }
constants = { V0 = 1.0 }

[[parameters]]
name = "R"
initial = 800
lower = 100
upper = 1e4
scale = "log"

[[parameters]]
name = "C"
initial = 1e-3
lower = 1e-4
upper = 1e-2

[[constraints]]
expr = "R - 2e5*C >= -1e3"

[[constraints]]
expr = "-R <= 0"

[[experiments]]
name = "charge"
data = "charge.csv"
  [[experiments.observables]]
  output = "Vc"
  sigma = "estimate"

[solver]
integrator = "esdirk5"
rtol = 1e-6
atol = 1e-9

[fit]
loss = "huber"
huber_delta = 2.0
gradient = "adjoint"
starts = 4
seed = 7
max_iter = 50
warm_up = false

[expect]
R = { value = 1000.0, rtol = 1e-2 }
"sigma.Vc" = { value = 1e-4, atol = 1e-3 }
"#;
    let (_scratch, _, result) = load(problem, &[("charge.csv", CHARGE_CSV)]);
    let p = result.expect("valid");
    assert_eq!(p.title, "RC circuit: R and C");
    assert_eq!(p.constraints.len(), 2);
    let c = &p.constraints[0];
    assert_eq!((c.terms.clone(), c.sense, c.rhs), (vec![("R".to_string(), 1.0), ("C".to_string(), -2e5)], Sense::Ge, -1e3));
    assert_eq!((p.constraints[1].terms.clone(), p.constraints[1].sense), (vec![("R".to_string(), -1.0)], Sense::Le));
    assert_eq!(p.solver.integrator, IntegratorChoice::Method(ident::ode::Method::Esdirk5));
    assert_eq!((p.solver.rtol, p.solver.atol), (1e-6, 1e-9));
    assert_eq!((p.fit.loss, p.fit.huber_delta, p.fit.gradient), (Loss::Huber, 2.0, Some(GradientKind::Adjoint)));
    assert_eq!((p.fit.starts, p.fit.seed, p.fit.max_iter, p.fit.warm_up), (4, 7, 50, false));
    let names: Vec<&str> = p.expect.iter().map(|x| x.name.as_str()).collect();
    assert_eq!(names, vec!["R", "sigma.Vc"]);
    assert_eq!((p.expect[1].rtol, p.expect[1].atol), (None, Some(1e-3)));
    assert_eq!(p.parameters[0].initial, 800.0, "an integer initial is a number");
    // 7 samples, 2 parameters + 1 noise level.
    p.require_data().expect("enough data");
}

#[test]
fn model_options_reach_the_model() {
    let problem = r#"
name = "wheel"
[model]
kind = "reaction_wheel"
options = { damper = "linear" }
[[experiments]]
name = "spin"
times = { stop = 1.0, step = 0.5 }
  [[experiments.observables]]
  output = "alpha2"
  sigma = 0.1
"#;
    let (_scratch, _, result) = load(problem, &[]);
    let p = result.expect("valid");
    assert!(p.info.option_values.iter().any(|(n, v)| n == "damper" && v.to_string() == "\"linear\""), "{:?}", p.info.option_values);
    // alpha2 follows the four states among the outputs (MODELS.md section 1).
    assert_eq!(p.experiments[0].observables[0].output_index, 5);
    let bad = problem.replace("\"linear\"", "\"cubic\"");
    let (_scratch, _, result) = load(&bad, &[]);
    let m = result.unwrap_err().to_string();
    assert_one_line(&m);
    assert!(m.contains("model.options: option 'damper'") && m.contains("\"cubic\""), "{m}");
}
