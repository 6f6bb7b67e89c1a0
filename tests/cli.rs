//! The command line of SPEC.md "Command line", through the real binary.
//!
//! Bad input (malformed problem and data files, bad `--set`, a missing file) must give exit 1
//! and one line on stderr naming the file and the key or row at fault, through `fit`,
//! `simulate` and `stiffness` alike; wrong usage exit 2; never a panic. The commands' outputs
//! are checked against things known independently of the code: the closed form of
//! `rc_circuit` (MODELS.md section 6), the reference eigenvalues of `dc_motor_drive` (MODELS.md
//! section 7), the statistics conventions and output keys of SPEC.md, the shipped datasets.

mod cli_support;
mod common;

use std::path::Path;

use cli_support::{assert_failure, assert_success, assert_usage_error, ident, Table};
use common::{root as repo, Scratch, CHARGE_CSV, RC_BASE as BASE};
use serde_json::Value;

// ---- bad input: exit 1, one line naming the culprit ----

/// The commands that read a problem file, as run on `p.toml` in the scratch folder.
fn commands() -> [Vec<&'static str>; 3] {
    [vec!["fit", "p.toml", "--out", "out", "--starts", "1", "--quiet"], vec!["simulate", "p.toml"], vec!["stiffness", "p.toml"]]
}

/// Writes `problem` as p.toml beside `files`, and checks that fit, simulate and stiffness all
/// fail with one line naming every one of `says`.
fn rejected(problem: &str, files: &[(&str, &str)], says: &[&str]) {
    let scratch = Scratch::new("bad");
    for (name, text) in files {
        scratch.write(name, text);
    }
    scratch.write("p.toml", problem);
    for args in commands() {
        let run = ident(&scratch.0, &args);
        assert_failure(&run, says);
    }
}

/// A problem edit, with the valid data file.
fn rejected_problem(problem: &str, says: &[&str]) {
    assert_ne!(problem, BASE, "the case must change the problem");
    rejected(problem, &[("charge.csv", CHARGE_CSV)], says);
}

/// The valid problem, with a malformed data file.
fn rejected_data(csv: &str, says: &[&str]) {
    rejected(BASE, &[("charge.csv", csv)], says);
}

/// `BASE` with one exact substring replaced (which must be there).
fn edit(from: &str, to: &str) -> String {
    assert!(BASE.contains(from), "{from:?} not in BASE");
    BASE.replacen(from, to, 1)
}

#[test]
fn malformed_toml() {
    // An unterminated string on line 1.
    rejected_problem(&edit("name = \"rc\"", "name = \"rc"), &["p.toml", "line 1"]);
}

#[test]
fn unknown_top_level_key() {
    rejected_problem(&edit("name = \"rc\"\n", "name = \"rc\"\nnmae = \"x\"\n"), &["p.toml", "line 2", "\"nmae\""]);
}

#[test]
fn unknown_key_inside_a_table() {
    // "lowr" is on line 9.
    rejected_problem(&edit("lower = 10.0", "lowr = 10.0"), &["p.toml", "line 9", "\"lowr\""]);
    rejected_problem(&format!("{BASE}\n[solver]\nrtoll = 1e-6\n"), &["p.toml", "\"rtoll\""]);
}

#[test]
fn unknown_model_kind() {
    rejected_problem(&edit("rc_circuit", "rc_circus"), &["p.toml", "model.kind", "rc_circus"]);
}

#[test]
fn unknown_parameter() {
    rejected_problem(&edit("name = \"R\"", "name = \"Q\""), &["p.toml", "[[parameters]]", "\"Q\""]);
}

#[test]
fn unknown_output() {
    rejected_problem(&edit("output = \"Vc\"", "output = \"Vd\""), &["p.toml", "\"charge\"", "\"Vd\""]);
}

#[test]
fn unknown_constant() {
    rejected_problem(&edit("kind = \"rc_circuit\"", "kind = \"rc_circuit\"\nconstants = { V1 = 2.0 }"), &["p.toml", "model.constants", "V1"]);
}

#[test]
fn unknown_option_and_option_value() {
    // rc_circuit has no options at all; reaction_wheel's damper is "quadratic" or "linear".
    rejected_problem(&edit("kind = \"rc_circuit\"", "kind = \"rc_circuit\"\noptions = { nodes = 2 }"), &["p.toml", "model.options", "nodes"]);
    let wheel = BASE
        .replace("kind = \"rc_circuit\"", "kind = \"reaction_wheel\"\noptions = { damper = \"cubic\" }")
        .replace("name = \"R\"", "name = \"k\"")
        .replace("output = \"Vc\"", "output = \"omega1\"");
    rejected_problem(&wheel, &["p.toml", "model.options", "damper", "cubic"]);
}

#[test]
fn lower_not_below_upper() {
    rejected_problem(&edit("lower = 10.0", "lower = 1e4"), &["p.toml", "\"R\"", "lower"]);
    rejected_problem(&edit("lower = 10.0", "lower = 2e4"), &["p.toml", "\"R\"", "lower"]);
}

#[test]
fn initial_outside_the_bounds() {
    rejected_problem(&edit("initial = 500.0", "initial = 5.0"), &["p.toml", "\"R\"", "initial"]);
    rejected_problem(&edit("initial = 500.0", "initial = 2e4"), &["p.toml", "\"R\"", "initial"]);
}

#[test]
fn log_scale_with_a_non_positive_lower_bound() {
    rejected_problem(&edit("lower = 10.0", "lower = 0.0"), &["p.toml", "\"R\"", "log", "lower"]);
    rejected_problem(&edit("lower = 10.0", "lower = -1.0"), &["p.toml", "\"R\"", "log", "lower"]);
}

#[test]
fn missing_data_file() {
    rejected(BASE, &[], &["p.toml", "\"charge\"", "charge.csv"]);
}

#[test]
fn missing_column() {
    rejected_problem(&edit("output = \"Vc\"", "output = \"Vc\"\n  column = \"V\""), &["charge.csv", "column \"V\""]);
    rejected_data("time,Vc\n0,0\n1,0.6\n", &["charge.csv", "column \"t\""]);
}

#[test]
fn non_increasing_time_names_the_row() {
    // Data row 4 (line 5 of the file) goes back from 1 to 0.9.
    rejected_data("t,Vc\n0,0\n0.5,0.39\n1,0.63\n0.9,0.6\n2,0.86\n", &["charge.csv", "row 4", "0.9"]);
    // A repeated time does not increase either.
    rejected_data("t,Vc\n0,0\n1,0.63\n1,0.63\n2,0.86\n", &["charge.csv", "row 3"]);
}

#[test]
fn non_finite_time() {
    rejected_data("t,Vc\n0,0\n0.5,0.39\nNaN,0.63\n1.5,0.77\n", &["charge.csv", "row 3", "\"t\""]);
    rejected_data("t,Vc\n0,0\n0.5,0.39\ninf,0.63\n1.5,0.77\n", &["charge.csv", "row 3", "\"t\""]);
}

#[test]
fn non_numeric_cell() {
    rejected_data("t,Vc\n0,0\n0.5,0.39\n1,zero\n1.5,0.77\n", &["charge.csv", "row 3", "\"Vc\"", "zero"]);
}

#[test]
fn too_few_samples_for_the_parameters() {
    // R, C and the initial state estimated from two samples: fewer observations than unknowns.
    // Only fitting needs that many; simulate and stiffness run on the same file.
    let problem = format!(
        "{BASE}\n[[parameters]]\nname = \"C\"\ninitial = 1e-3\nlower = 1e-5\nupper = 1e-1\n\n\
         [[parameters]]\nname = \"x0.Vc\"\ninitial = 0.0\nlower = -1.0\nupper = 1.0\n"
    );
    let scratch = Scratch::new("few");
    scratch.write("charge.csv", "t,Vc\n0,0\n1,0.63\n");
    scratch.write("p.toml", &problem);
    let run = ident(&scratch.0, &["fit", "p.toml", "--out", "out", "--quiet"]);
    let line = assert_failure(&run, &["p.toml", "too few", "2", "3"]);
    assert!(line.contains("sample") || line.contains("observation"), "{line}");
    assert_success(&ident(&scratch.0, &["simulate", "p.toml"]));
    assert_success(&ident(&scratch.0, &["stiffness", "p.toml"]));
}

#[test]
fn bad_constraint_expression() {
    rejected_problem(&format!("{BASE}\n[[constraints]]\nexpr = \"R >> 5\"\n"), &["p.toml", "[[constraints]]", "R >> 5"]);
    rejected_problem(&format!("{BASE}\n[[constraints]]\nexpr = \"2*R + Q >= 5\"\n"), &["p.toml", "[[constraints]]", "\"Q\""]);
    rejected_problem(&format!("{BASE}\n[[constraints]]\nexpr = \"R >= \"\n"), &["p.toml", "[[constraints]]"]);
}

#[test]
fn sigma_not_positive() {
    rejected_problem(&edit("sigma = 0.01", "sigma = 0.0"), &["p.toml", "\"Vc\"", "sigma"]);
    rejected_problem(&edit("sigma = 0.01", "sigma = -0.01"), &["p.toml", "\"Vc\"", "sigma"]);
}

#[test]
fn rtol_out_of_range() {
    rejected_problem(&format!("{BASE}\n[solver]\nrtol = 1.5\n"), &["p.toml", "solver.rtol"]);
    rejected_problem(&format!("{BASE}\n[solver]\nrtol = 0.0\n"), &["p.toml", "solver.rtol"]);
}

#[test]
fn unknown_integrator() {
    rejected_problem(&format!("{BASE}\n[solver]\nintegrator = \"rk4\"\n"), &["p.toml", "solver.integrator", "rk4"]);
}

#[test]
fn missing_problem_file() {
    let scratch = Scratch::new("missing");
    for args in commands() {
        let run = ident(&scratch.0, &args);
        assert_failure(&run, &["p.toml"]);
    }
    assert_failure(&ident(&scratch.0, &["check", "p.toml"]), &["p.toml"]);
}

#[test]
fn bad_set_on_simulate() {
    let scratch = Scratch::new("set");
    scratch.write("charge.csv", CHARGE_CSV);
    scratch.write("p.toml", BASE);
    assert_failure(&ident(&scratch.0, &["simulate", "p.toml", "--set", "Q=1"]), &["--set", "\"Q\""]);
    assert_failure(&ident(&scratch.0, &["simulate", "p.toml", "--set", "R=abc"]), &["--set", "abc"]);
    assert_failure(&ident(&scratch.0, &["simulate", "p.toml", "--set", "R"]), &["--set", "R"]);
    assert_failure(&ident(&scratch.0, &["simulate", "p.toml", "--set", "R=inf"]), &["--set", "R=inf"]);
}

#[test]
fn unknown_model_name_for_models() {
    assert_failure(&ident(&repo(), &["models", "nosuch"]), &["nosuch"]);
}

// ---- wrong usage: exit 2 ----

#[test]
fn usage_errors_exit_2() {
    let scratch = Scratch::new("usage");
    scratch.write("charge.csv", CHARGE_CSV);
    scratch.write("p.toml", BASE);
    let cases: &[&[&str]] = &[
        &[],
        &["frobnicate"],
        &["fit"],
        &["simulate"],
        &["stiffness"],
        &["fit", "p.toml", "--bogus"],
        &["stiffness", "p.toml", "--frob"],
        &["fit", "p.toml", "--starts", "0"],
        &["fit", "p.toml", "--starts", "two"],
        // Counts beyond 100000 would be allocated before any work: refused as usage.
        &["fit", "p.toml", "--starts", "1000000000000"],
        &["bootstrap", "p.toml", "--runs", "1000000000000000000"],
        &["bootstrap", "p.toml", "--refit-starts", "1000000"],
        &["gradcheck", "p.toml", "--repeat", "1000000"],
        &["fit", "p.toml", "--gradient", "backward"],
        &["simulate", "p.toml", "--noise-seed", "-3"],
        &["simulate", "p.toml", "--out"],
    ];
    for args in cases {
        assert_usage_error(&ident(&scratch.0, args));
    }
    // Nothing was written by the refused fit.
    assert!(!scratch.path("reports").exists());
}

// ---- models ----

/// The built-in models of MODELS.md: sections 1 to 5, `dc_motor` of section 4, and the two
/// closed-form checks of section 6.
const MODELS_MD: [&str; 8] =
    ["reaction_wheel", "nonlinear_rlc", "nozzle", "dc_motor_drive", "dc_motor", "hydraulic_loop", "rc_circuit", "rl_circuit"];

#[test]
fn models_lists_every_model_of_models_md() {
    let run = ident(&repo(), &["models"]);
    assert_success(&run);
    let listed: Vec<&str> = run.stdout.lines().filter_map(|l| l.split_whitespace().next()).collect();
    for kind in MODELS_MD {
        assert!(listed.contains(&kind), "{kind} not listed:\n{}", run.stdout);
    }
    assert_eq!(listed.len(), MODELS_MD.len(), "one line per model:\n{}", run.stdout);
}

/// The lines of the section whose heading starts with `heading`, up to the next blank line.
fn section<'a>(text: &'a str, heading: &str) -> Vec<&'a str> {
    let mut lines = text.lines().skip_while(|l| !l.starts_with(heading));
    assert!(lines.next().is_some(), "no section {heading:?} in:\n{text}");
    lines.take_while(|l| !l.trim().is_empty()).collect()
}

/// The line of `rows` whose first word is `name`.
fn row<'a>(rows: &[&'a str], name: &str) -> &'a str {
    rows.iter().find(|l| l.split_whitespace().next() == Some(name)).unwrap_or_else(|| panic!("no row {name} in {rows:#?}"))
}

#[test]
fn models_nozzle_shows_states_parameters_options_outputs_with_units() {
    let run = ident(&repo(), &["models", "nozzle"]);
    assert_success(&run);
    let text = &run.stdout;
    // Figures and units from MODELS.md section 3.
    let states = section(text, "states");
    for s in ["T2_1", "T4_1"] {
        let r = row(&states, s);
        assert!(r.contains("293.15") && r.contains("[K]"), "{r}");
    }
    let parameters = section(text, "parameters");
    for (name, default, unit) in [
        ("k1", "13", "[W/(m K)]"),
        ("k2", "57", "[W/(m K)]"),
        ("k4", "2", "[W/(m K)]"),
        ("k5", "11.4", "[W/(m K)]"),
        ("R3", "7.4074e-4", "[K/W]"),
        ("rho2", "8900", "[kg/m^3]"),
        ("c4", "460", "[J/(kg K)]"),
    ] {
        let r = row(&parameters, name);
        assert_eq!(r.split_whitespace().nth(1), Some(default), "{r}");
        assert!(r.contains(unit), "{r}");
    }
    let constants = section(text, "constants");
    for (name, unit) in [("l1", "[m]"), ("A", "[m^2]"), ("T_fire", "[K]"), ("t1", "[s]")] {
        assert!(row(&constants, name).contains(unit), "{name}");
    }
    let options = section(text, "options");
    let nodes = row(&options, "nodes");
    assert!(nodes.contains("integer >= 1"), "{nodes}");
    let outer = row(&options, "outer");
    assert!(outer.contains("\"fixed\"") && outer.contains("\"radiation\""), "{outer}");
    let conductivity = row(&options, "conductivity");
    assert!(conductivity.contains("\"per_layer\"") && conductivity.contains("\"per_cell\""), "{conductivity}");
    // What each option does, derived from the builds (MODELS.md section 3: radiation brings the
    // emissivity and view factor and an outer surface temperature found from the radiation
    // balance; per-cell conductivities replace the layer ones).
    let effects = section(text, "option effects");
    let effect = |setting: &str| effects.iter().find(|l| l.trim_start().starts_with(setting)).unwrap_or_else(|| panic!("no {setting} in {effects:#?}"));
    assert!(effect("outer = \"radiation\"").contains("adds parameters eps, Fv") && effect("outer").contains("changes outputs Ts"));
    assert!(effect("conductivity = \"per_cell\"").contains("replaces parameters k2, k4 by k2_1..k2_n, k4_1..k4_n"));
    assert!(effect("nodes = n").contains("T2_1..T2_n"));
    let outputs = section(text, "outputs");
    for (name, unit) in [("T1", "[K]"), ("T2", "[K]"), ("T3", "[K]"), ("T4", "[K]"), ("T5", "[K]"), ("q_in", "[W]"), ("q_out", "[W]"), ("Ts", "[K]")] {
        assert!(row(&outputs, name).contains(unit), "{name}");
    }
}

// ---- simulate ----

/// rc_circuit on a grid of 13 samples, t = 0, 0.25, ..., 3 s, in two experiments: "low" from the
/// model's defaults (Vc(0) = 0, V0 = 1 V) and "high" with V0 = 2 V and Vc(0) = 0.5 V.
const TWO_EXPERIMENTS: &str = r#"name = "rc-two"

[model]
kind = "rc_circuit"

[[parameters]]
name = "R"
initial = 500.0
lower = 10.0
upper = 1e4

[[experiments]]
name = "low"
times = { stop = 3.0, step = 0.25 }
  [[experiments.observables]]
  output = "Vc"
  sigma = 0.01

[[experiments]]
name = "high"
times = { stop = 3.0, step = 0.25 }
constants = { V0 = 2.0 }
x0 = { Vc = 0.5 }
  [[experiments.observables]]
  output = "Vc"
  sigma = 0.01

[solver]
integrator = "dopri5"
rtol = 1e-9
atol = 1e-12
"#;

/// Checks a simulated rc_circuit table against Vc(t) = V0 + (Vc0 - V0) exp(-t/(R C)), C = 1e-3.
fn assert_rc_closed_form(table: &Table, r: f64, v0: f64, vc0: f64) {
    assert_eq!(table.header, ["t", "Vc"]);
    let t = table.column("t");
    assert_eq!(t.len(), 13);
    for (k, &tk) in t.iter().enumerate() {
        assert!((tk - 0.25 * k as f64).abs() <= 1e-12, "sample times {t:?}");
    }
    // The file's rtol 1e-9 governs each step relative to |Vc| <= max(V0, Vc0); the global error
    // of this contracting problem stays a small multiple of that, 10x allows for it (see
    // tests/integrators_agree.rs), while a wrong R, C or V0 is off by far more.
    let scale = v0.abs().max(vc0.abs());
    for (&tk, &vc) in t.iter().zip(&table.column("Vc")) {
        let exact = v0 + (vc0 - v0) * (-tk / (r * 1e-3)).exp();
        assert!((vc - exact).abs() <= 10.0 * (1e-9 * scale + 1e-12), "t = {tk}: {vc} vs exact {exact}");
    }
}

#[test]
fn simulate_writes_one_csv_per_experiment_matching_the_closed_form() {
    let scratch = Scratch::new("sim");
    scratch.write("two.toml", TWO_EXPERIMENTS);
    let run = ident(&scratch.0, &["simulate", "two.toml", "--out", "sim.csv"]);
    assert_success(&run);
    assert!(!scratch.path("sim.csv").exists(), "with several experiments the name gets a suffix");
    assert_rc_closed_form(&Table::parse(&scratch.read("sim_low.csv")), 500.0, 1.0, 0.0);
    assert_rc_closed_form(&Table::parse(&scratch.read("sim_high.csv")), 500.0, 2.0, 0.5);

    // --set moves the parameter in every experiment.
    let run = ident(&scratch.0, &["simulate", "two.toml", "--set", "R=1000", "--out", "set.csv"]);
    assert_success(&run);
    assert_rc_closed_form(&Table::parse(&scratch.read("set_low.csv")), 1000.0, 1.0, 0.0);
    assert_rc_closed_form(&Table::parse(&scratch.read("set_high.csv")), 1000.0, 2.0, 0.5);
    assert_ne!(scratch.read("set_low.csv"), scratch.read("sim_low.csv"));

    // Without --out, the same tables go to standard output.
    let run = ident(&scratch.0, &["simulate", "two.toml"]);
    assert_success(&run);
    assert!(run.stdout.contains(&scratch.read("sim_low.csv")) && run.stdout.contains(&scratch.read("sim_high.csv")), "{}", run.stdout);
}

/// rc_circuit sampled 1000 times, t = 0, 0.1, ..., 99.9 s, observed with sigma = 0.05 V.
const NOISY: &str = r#"name = "rc-noise"

[model]
kind = "rc_circuit"

[[experiments]]
name = "long"
times = { stop = 99.9, step = 0.1 }
  [[experiments.observables]]
  output = "Vc"
  sigma = 0.05
"#;

#[test]
fn simulate_noise_is_seeded_and_has_the_observables_sigma() {
    let scratch = Scratch::new("noise");
    scratch.write("p.toml", NOISY);
    let sim = |name: &str, extra: &[&str]| {
        let mut args = vec!["simulate", "p.toml", "--out", name];
        args.extend_from_slice(extra);
        assert_success(&ident(&scratch.0, &args));
        std::fs::read(scratch.path(name)).expect("written")
    };
    let clean = sim("clean.csv", &[]);
    let a = sim("a.csv", &["--noise", "--noise-seed", "7"]);
    let b = sim("b.csv", &["--noise", "--noise-seed", "7"]);
    let c = sim("c.csv", &["--noise", "--noise-seed", "8"]);
    assert_eq!(a, b, "the same seed must give the same file, bit for bit");
    assert_ne!(a, c, "another seed must give other noise");
    assert_ne!(a, clean);

    let clean = Table::parse(&String::from_utf8(clean).expect("utf-8"));
    assert_eq!(clean.header, ["t", "Vc"]);
    for noisy in [&a, &c] {
        let noisy = Table::parse(std::str::from_utf8(noisy).expect("utf-8"));
        assert_eq!(noisy.column("t"), clean.column("t"), "noise goes on the observables, not the times");
        let e: Vec<f64> = noisy.column("Vc").iter().zip(clean.column("Vc")).map(|(n, c)| n - c).collect();
        let n = e.len() as f64;
        assert_eq!(e.len(), 1000);
        let mean = e.iter().sum::<f64>() / n;
        let sd = (e.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
        // Four standard errors of 1000 draws of N(0, 0.05): the mean's is 0.05/sqrt(1000), the
        // standard deviation's about 0.05/sqrt(2000) (relative 2.2%).
        assert!(mean.abs() <= 4.0 * 0.05 / n.sqrt(), "mean of the noise {mean}");
        assert!((sd / 0.05 - 1.0).abs() <= 4.0 / (2.0 * n).sqrt(), "sd of the noise {sd}");
    }
}

// ---- stiffness ----

/// The eigenvalues of `[[re, im], ...]`.
fn eigenvalues(v: &Value) -> Vec<(f64, f64)> {
    v.as_array()
        .expect("eigenvalue list")
        .iter()
        .map(|pair| {
            let p = pair.as_array().expect("[re, im]");
            assert_eq!(p.len(), 2, "{pair}");
            (p[0].as_f64().expect("re"), p[1].as_f64().expect("im"))
        })
        .collect()
}

#[test]
fn stiffness_writes_json_and_markdown() {
    let scratch = Scratch::new("stiff");
    let problem = repo().join("problems/ex4.toml");
    let problem = problem.to_str().expect("utf-8 path");
    let out = scratch.path("st");
    let run = ident(&scratch.0, &["stiffness", problem, "--out", out.to_str().expect("utf-8 path")]);
    assert_success(&run);
    let doc: Value = serde_json::from_str(&scratch.read("st/stiffness.json")).expect("stiffness.json is JSON");
    assert_eq!(doc["problem"], "ex4");
    let experiments = doc["experiments"].as_array().expect("experiments");
    assert_eq!(experiments.len(), 1);
    let e = &experiments[0];
    assert_eq!(e["name"], "profile");
    for key in ["eigenvalues_t0", "eigenvalues_along", "ratio", "stiff", "integrator", "reason"] {
        assert!(e.get(key).is_some(), "stiffness.json lacks {key}: {e}");
    }

    // ex4 starts dc_motor_drive at rest with its default Km = 20, R = 200: MODELS.md section 7
    // gives -99996, -3.94804, -0.292731 +- 1.26609i, 0, to six figures: half a unit of the last
    // figure is at most 5e-6 relative, the reference's own rounding. The zero eigenvalue (the
    // free angle) is judged on the spectrum's scale, 1e5: a backward-stable eigensolver leaves
    // about 1e-16 of it, 5e-7 absolute is far above that and far below the next eigenvalue.
    let mut got = eigenvalues(&e["eigenvalues_t0"]);
    got.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    let reference = [(-99996.0, 0.0), (-3.94804, 0.0), (-0.292731, -1.26609), (-0.292731, 1.26609), (0.0, 0.0)];
    assert_eq!(got.len(), reference.len(), "{got:?}");
    for (g, r) in got.iter().zip(&reference) {
        let close = |a: f64, b: f64| (a - b).abs() <= 5e-6 * b.abs().max(1e-6 * 99996.0);
        assert!(close(g.0, r.0) && close(g.1, r.1), "eigenvalue {g:?} vs MODELS.md {r:?}");
    }
    // Ratio of the largest to the smallest non-zero |Re|, from the reference figures (their
    // rounding adds up to under 7e-6 relative).
    let ratio = e["ratio"].as_f64().expect("ratio");
    assert!((ratio / (99996.0 / 0.292731) - 1.0).abs() <= 2e-5, "ratio {ratio}");
    assert_eq!(e["stiff"], true);
    assert_eq!(e["integrator"], "esdirk5");
    assert!(!e["reason"].as_str().expect("reason").is_empty());
    let along = e["eigenvalues_along"].as_array().expect("eigenvalues_along");
    assert!(!along.is_empty());
    let mut last_t = f64::NEG_INFINITY;
    for point in along {
        let t = point["t"].as_f64().expect("t");
        assert!(t > last_t && (0.0..=30.0).contains(&t), "times along the trajectory");
        last_t = t;
        assert_eq!(eigenvalues(&point["eigenvalues"]).len(), 5);
    }

    let markdown = scratch.read("st/stiffness.md");
    assert!(markdown.starts_with("# ") && markdown.contains("esdirk5") && markdown.contains("profile"), "{markdown}");

    // --json prints the same object; without either, a readable report.
    let run = ident(&scratch.0, &["stiffness", problem, "--json"]);
    assert_success(&run);
    let printed: Value = serde_json::from_str(&run.stdout).expect("--json prints JSON");
    assert_eq!(printed, doc);
    let run = ident(&scratch.0, &["stiffness", problem]);
    assert_success(&run);
    assert!(serde_json::from_str::<Value>(&run.stdout).is_err() && run.stdout.contains("esdirk5"), "{}", run.stdout);
}

// ---- fit ----

/// `residuals.csv` rows: (time, experiment, observable, data, model, residual, sigma).
fn residual_rows(text: &str) -> Vec<(f64, String, String, f64, f64, f64, f64)> {
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("time,experiment,observable,data,model,residual,sigma"));
    lines
        .map(|l| {
            let c: Vec<&str> = l.split(',').collect();
            assert_eq!(c.len(), 7, "{l}");
            let num = |s: &str| s.parse::<f64>().unwrap_or_else(|_| panic!("{s:?} in {l:?}"));
            (num(c[0]), c[1].to_string(), c[2].to_string(), num(c[3]), num(c[4]), num(c[5]), num(c[6]))
        })
        .collect()
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs())
}

#[test]
fn fit_writes_the_spec_outputs() {
    let scratch = Scratch::new("fit");
    let problem = repo().join("problems/ex4.toml");
    let out = scratch.path("fit");
    let run = ident(&scratch.0, &["fit", problem.to_str().expect("utf-8"), "--out", out.to_str().expect("utf-8"), "--starts", "2", "--quiet"]);
    assert_success(&run);
    assert!(run.stdout.is_empty(), "--quiet prints nothing:\n{}", run.stdout);

    let fit: Value = serde_json::from_str(&scratch.read("fit/fit.json")).expect("fit.json is JSON");
    for key in ["problem", "model", "ident_version", "parameters", "correlation", "objective", "multistart", "integrator", "stiffness", "gradient", "wall_s"] {
        assert!(fit.get(key).is_some(), "fit.json lacks {key}");
    }
    assert_eq!(fit["problem"], "ex4");
    assert_eq!(fit["model"], "dc_motor_drive");
    assert_eq!(fit["ident_version"], env!("CARGO_PKG_VERSION"));
    assert_eq!(fit["gradient"], "forward");
    assert!(fit["wall_s"].as_f64().expect("wall_s") >= 0.0);

    // Bounds and scales as problems/ex4.toml gives them; estimates within the [expect]
    // tolerances there (four standard errors around the values that made the data).
    let parameters = fit["parameters"].as_array().expect("parameters");
    let expected = [("Km", 1.0, 100.0, 16.70678, 5.2e-2), ("R", 10.0, 2000.0, 227.92970, 6e-2)];
    assert_eq!(parameters.len(), expected.len());
    for (p, (name, lower, upper, truth, tol)) in parameters.iter().zip(expected) {
        for key in ["name", "estimate", "std_error", "ci95", "lower", "upper", "scale", "at_bound"] {
            assert!(p.get(key).is_some(), "parameter lacks {key}: {p}");
        }
        assert_eq!(p["name"], name);
        assert_eq!(p["lower"].as_f64(), Some(lower));
        assert_eq!(p["upper"].as_f64(), Some(upper));
        assert_eq!(p["scale"], "log");
        assert_eq!(p["at_bound"], false);
        let estimate = p["estimate"].as_f64().expect("estimate");
        assert!(close(estimate, truth, tol), "{name} = {estimate}, truth {truth}");
        assert!(p["std_error"].as_f64().expect("std_error") > 0.0);
        let ci = p["ci95"].as_array().expect("ci95");
        let (lo, hi) = (ci[0].as_f64().expect("lo"), ci[1].as_f64().expect("hi"));
        assert!(lo < estimate && estimate < hi, "{name}: {estimate} outside [{lo}, {hi}]");
    }
    let corr = fit["correlation"].as_array().expect("correlation");
    assert_eq!(corr.len(), 2);
    let c = |i: usize, j: usize| corr[i][j].as_f64().expect("correlation entry");
    assert!(close(c(0, 0), 1.0, 1e-12) && close(c(1, 1), 1.0, 1e-12) && c(0, 1) == c(1, 0) && c(0, 1).abs() < 1.0);

    // SPEC's conventions: -2 ln L = chi^2 + sum ln(2 pi sigma^2), AIC = -2 ln L + 2k,
    // BIC = -2 ln L + k ln n, here with n = 301 samples of sigma = 2e-4 and k = 2.
    let objective = &fit["objective"];
    assert_eq!(objective["loss"], "l2");
    assert_eq!(objective["n_data"], 301);
    assert_eq!(objective["n_params"], 2);
    let chi2 = objective["value"].as_f64().expect("value");
    let (n, k, sigma) = (301.0f64, 2.0f64, 2e-4f64);
    let m2ll = chi2 + n * (2.0 * std::f64::consts::PI * sigma * sigma).ln();
    // Relative 1e-9: sums of ~300 terms of size ~15, far above rounding, far below any slip.
    assert!(close(objective["aic"].as_f64().expect("aic"), m2ll + 2.0 * k, 1e-9), "aic {objective}");
    assert!(close(objective["bic"].as_f64().expect("bic"), m2ll + k * n.ln(), 1e-9), "bic {objective}");
    // The data carry noise of sigma = 2e-4 (datasets/README.md) and the model is the one that
    // made them: the RMSE is sigma within four standard errors of a sample deviation over 301
    // points (4/sqrt(2 n) = 16%), the two fitted parameters taking away under 1% more.
    let rmse = objective["rmse"]["omega2"].as_f64().expect("rmse.omega2");
    assert!((rmse / sigma - 1.0).abs() <= 0.17, "rmse {rmse}");

    let multistart = &fit["multistart"];
    assert_eq!(multistart["starts"], 2);
    assert_eq!(multistart["final_values"].as_array().expect("final_values").len(), 2);
    let converged = multistart["converged"].as_u64().expect("converged");
    let best_hits = multistart["best_hits"].as_u64().expect("best_hits");
    assert!(converged <= 2 && (1..=2).contains(&best_hits), "{multistart}");

    let integrator = &fit["integrator"];
    for key in ["method", "rtol", "atol", "rhs_evals", "jac_evals", "steps"] {
        assert!(integrator.get(key).is_some(), "integrator lacks {key}");
    }
    assert_eq!(integrator["rtol"].as_f64(), Some(1e-8));
    assert_eq!(integrator["atol"].as_f64(), Some(1e-10));
    assert!(integrator["steps"].as_u64().expect("steps") > 0 && integrator["rhs_evals"].as_u64().expect("rhs_evals") > 0);
    for key in ["eigenvalues_t0", "ratio", "stiff"] {
        assert!(fit["stiffness"].get(key).is_some(), "stiffness lacks {key}");
    }

    // residuals.csv: one row per data point, r = (model - data)/sigma, data as in the file, and
    // the objective is the sum of the squared residuals.
    let rows = residual_rows(&scratch.read("fit/residuals.csv"));
    let data = Table::parse(&std::fs::read_to_string(repo().join("datasets/ex4_profile.csv")).expect("dataset"));
    assert_eq!(rows.len(), 301);
    let mut sum_r2 = 0.0;
    for (row, (t, y)) in rows.iter().zip(data.column("t").into_iter().zip(data.column("omega2"))) {
        let (time, experiment, observable, d, model, r, s) = row;
        assert_eq!((experiment.as_str(), observable.as_str()), ("profile", "omega2"));
        assert_eq!((*time, *d, *s), (t, y, sigma), "row {row:?}");
        assert!((r - (model - d) / s).abs() <= 1e-9 * r.abs().max(1.0), "row {row:?}");
        sum_r2 += r * r;
    }
    assert!(close(sum_r2, chi2, 1e-9), "sum r^2 {sum_r2} vs objective {chi2}");

    // report.md links its plots, and each is an SVG file beside it.
    let report = scratch.read("fit/report.md");
    let svgs: Vec<&str> = report.split('(').filter_map(|s| s.split(')').next()).filter(|s| s.ends_with(".svg")).collect();
    assert!(svgs.len() >= 3, "plots linked from report.md: {svgs:?}");
    for svg in svgs {
        let text = scratch.read(&format!("fit/{svg}"));
        assert!(text.contains("<svg") && text.trim_end().ends_with("</svg>"), "{svg} is not an SVG");
    }
    assert!(report.contains("Km") && report.contains("ident fit"), "report.md");
}

#[test]
fn fit_writes_to_the_problems_report_folder_by_default() {
    // `[report] out` is relative to the problem file, not to the current directory.
    let scratch = Scratch::new("default-out");
    scratch.write("charge.csv", CHARGE_CSV);
    scratch.write("p.toml", &format!("{BASE}\n[fit]\nstarts = 2\n\n[report]\nout = \"rep\"\n"));
    let elsewhere = scratch.path("elsewhere");
    std::fs::create_dir_all(&elsewhere).expect("folder");
    let run = ident(&elsewhere, &["fit", scratch.path("p.toml").to_str().expect("utf-8"), "--quiet"]);
    assert_success(&run);
    let fit: Value = serde_json::from_str(&scratch.read("rep/fit.json")).expect("fit.json");
    assert_eq!(fit["multistart"]["starts"], 2);
    assert_eq!(std::fs::read_dir(&elsewhere).expect("listed").count(), 0, "nothing written in the current folder");
}

// ---- check ----

/// The lines `ident check` prints, with the last one split into (passed, failed).
fn check_summary(stdout: &str) -> (Vec<&str>, (usize, usize)) {
    let lines: Vec<&str> = stdout.lines().collect();
    let last = lines.last().expect("a summary line");
    let words: Vec<&str> = last.split_whitespace().collect();
    assert!(words.len() == 4 && words[1] == "passed," && words[3] == "failed", "last line {last:?}");
    let n = |w: &str| w.parse::<usize>().unwrap_or_else(|_| panic!("{last:?}"));
    (lines[..lines.len() - 1].to_vec(), (n(words[0]), n(words[2])))
}

#[test]
fn check_passes_on_ex4() {
    let run = ident(&repo(), &["check", "problems/ex4.toml"]);
    assert_success(&run);
    let (lines, counts) = check_summary(&run.stdout);
    assert_eq!(counts, (2, 0), "{}", run.stdout);
    for name in ["Km", "R"] {
        assert!(lines.iter().any(|l| l.split_whitespace().nth(1) == Some(name) && l.ends_with("ok")), "no ok line for {name}:\n{}", run.stdout);
    }
}

#[test]
fn check_fails_on_a_wrong_expectation() {
    // problems/ex4.toml with its data path made absolute and Km expected at 30 instead of the
    // 16.70678 that made the data (a 44% miss against a 5.2% tolerance); R stays right.
    let scratch = Scratch::new("check");
    let original = std::fs::read_to_string(repo().join("problems/ex4.toml")).expect("ex4.toml");
    let data = repo().join("datasets/ex4_profile.csv");
    let edited = original
        .replace("data = \"../datasets/ex4_profile.csv\"", &format!("data = '{}'", data.display()))
        .replace("Km = { value = 16.70678,", "Km = { value = 30.0,")
        .replace("starts = 20", "starts = 4");
    for piece in ["data = '", "value = 30.0", "starts = 4"] {
        assert!(edited.contains(piece), "ex4.toml changed shape: {piece} not applied");
    }
    scratch.write("wrong.toml", &edited);
    let run = ident(&scratch.0, &["check", "wrong.toml"]);
    assert_eq!(run.code, Some(1), "{run}");
    let (lines, counts) = check_summary(&run.stdout);
    assert_eq!(counts, (1, 1), "{}", run.stdout);
    assert!(lines.iter().any(|l| l.contains("Km") && l.contains("FAIL")), "{}", run.stdout);
    assert!(lines.iter().any(|l| l.split_whitespace().nth(1) == Some("R") && l.ends_with("ok")), "{}", run.stdout);
}

// ---- datasets ----

#[test]
fn datasets_are_reproduced_bit_for_bit_by_their_recorded_commands() {
    // Every `ident simulate ... --out datasets/X.csv` command of datasets/README.md, run from the
    // root into a temp file, must give the shipped file byte for byte.
    let readme = std::fs::read_to_string(repo().join("datasets/README.md")).expect("datasets/README.md");
    let scratch = Scratch::new("datasets");
    let mut reproduced = Vec::new();
    for line in readme.lines().filter(|l| l.starts_with('|')) {
        let Some(command) = line.split('`').find(|s| s.starts_with("ident simulate ")) else { continue };
        let mut args: Vec<String> = command.split_whitespace().skip(1).map(str::to_string).collect();
        let at = args.iter().position(|a| a == "--out").unwrap_or_else(|| panic!("no --out in {command}"));
        let shipped = repo().join(&args[at + 1]);
        let name = Path::new(&args[at + 1]).file_name().expect("file name").to_string_lossy().into_owned();
        let target = scratch.path(&name);
        args[at + 1] = target.to_str().expect("utf-8").to_string();
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        assert_success(&ident(&repo(), &args));
        let (made, kept) = (std::fs::read(&target).expect("written"), std::fs::read(&shipped).expect("shipped"));
        assert!(made == kept, "{command} does not reproduce {}", shipped.display());
        reproduced.push(name);
    }
    assert!(reproduced.iter().any(|n| n == "ex4_profile.csv"), "ex4's command not found: {reproduced:?}");
    println!("reproduced: {}", reproduced.join(", "));
}

// ---- a closed standard output ----

#[test]
fn a_closed_stdout_is_not_a_panic() {
    // `ident models nozzle | head -1` closes the pipe while ident still writes: the reader is
    // dropped here before the child has started printing, so every write meets EPIPE.
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_ident"))
        .args(["models", "nozzle"])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("the ident binary runs");
    drop(child.stdout.take());
    let output = child.wait_with_output().expect("ident finishes");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(!stderr.contains("panicked") && !stderr.contains("internal error"), "{stderr}");
    assert_ne!(output.status.code(), Some(101), "{stderr}");
}

/// `ident profile` on ex2 (nonlinear_rlc, R1 and L): profile.json in the contract's shape, both
/// parameters identifiable with likelihood-ratio intervals that contain the estimate, sit within
/// a tenth of the Wald half-width of the Wald ends (301 samples of low noise: a nearly
/// quadratic profile), and every profile point at or above the best objective; profile.md and one plot a
/// parameter beside it. A missing problem file is one line and exit 1.
#[test]
fn profile_writes_intervals_plots_and_json() {
    let scratch = Scratch::new("profile");
    let problem = repo().join("problems/ex2.toml");
    let problem = problem.to_str().expect("utf-8 path");
    let out = scratch.path("pr");
    let run = ident(&scratch.0, &["profile", problem, "--out", out.to_str().expect("utf-8 path"), "--starts", "4", "--quiet"]);
    assert_success(&run);
    assert!(run.stdout.is_empty(), "--quiet printed: {}", run.stdout);
    let doc: Value = serde_json::from_str(&scratch.read("pr/profile.json")).expect("profile.json is JSON");
    assert_eq!(doc["problem"], "ex2");
    let parameters = doc["parameters"].as_array().expect("parameters");
    let names: Vec<&str> = parameters.iter().map(|p| p["name"].as_str().expect("name")).collect();
    assert_eq!(names, ["R1", "L"]);
    for p in parameters {
        for key in ["name", "estimate", "ci95", "identifiable", "points"] {
            assert!(p.get(key).is_some(), "profile.json lacks {key}: {p}");
        }
        let estimate = p["estimate"].as_f64().expect("estimate");
        let ci: Vec<f64> = p["ci95"].as_array().expect("ci95").iter().map(|v| v.as_f64().expect("a found end")).collect();
        let wald: Vec<f64> = p["wald_ci95"].as_array().expect("wald_ci95").iter().map(|v| v.as_f64().expect("number")).collect();
        assert_eq!(p["identifiable"], true);
        assert!(ci[0] < estimate && estimate < ci[1], "{p}");
        let half = 0.5 * (wald[1] - wald[0]);
        assert!((ci[0] - wald[0]).abs() < 0.1 * half && (ci[1] - wald[1]).abs() < 0.1 * half, "LR {ci:?} vs Wald {wald:?}");
        let points = p["points"].as_array().expect("points");
        assert!(points.len() >= 5, "{p}");
        let values: Vec<f64> = points.iter().map(|q| q[0].as_f64().expect("value")).collect();
        assert!(values.windows(2).all(|w| w[0] < w[1]), "points in increasing value");
        let best = points.iter().map(|q| q[1].as_f64().expect("objective")).fold(f64::INFINITY, f64::min);
        let at_estimate = points.iter().find(|q| q[0].as_f64() == Some(estimate)).expect("the estimate is a point")[1].as_f64().expect("objective");
        assert!(best >= at_estimate - 1e-6 * at_estimate, "a profile point below the fit's optimum: {best} < {at_estimate}");
        assert!(scratch.path(&format!("pr/profile_{}.svg", p["name"].as_str().expect("name"))).exists());
    }
    let md = scratch.read("pr/profile.md");
    assert!(md.contains("likelihood-ratio 95%") && md.contains("profile_R1.svg") && md.contains("ident profile"), "{md}");

    let missing = ident(&scratch.0, &["profile", "nowhere.toml"]);
    assert_failure(&missing, &["nowhere.toml"]);
}

/// `ident compare`: (1) the one-node nozzle against the two-node one on the two-node data: the
/// true model is preferred by a margin that overflows a double (log10 given instead), and only
/// the wrong model's residuals fail the whiteness test. (2) ex4 against ex4 with the shaft
/// damping b estimated as well, on ex4's data (made with b at its default): the numbers in
/// compare.json obey their definitions, AICc = AIC + 2k(k+1)/(n-k-1), delta and the Akaike
/// weights from the AICcs, the evidence ratio exp(delta/2) of the runner-up, and the extra
/// parameter, which the data do not need, lowers chi-square by less than the 2 AIC charges
/// for it (chi-square with one degree of freedom exceeds 2 with probability 0.16), so the
/// two-parameter model is preferred.
#[test]
fn compare_ranks_models_by_aicc_and_reports_the_evidence() {
    let scratch = Scratch::new("compare");
    let datasets = repo().join("datasets");
    let text = |name: &str, from: &str| {
        std::fs::read_to_string(repo().join("problems").join(from)).expect("problem")
            .replace("../datasets", &datasets.display().to_string())
            .replacen(&format!("name = \"{}\"", from.trim_end_matches(".toml")), &format!("name = \"{name}\""), 1)
    };
    let one = scratch.write("one.toml", &text("one-node", "ex3.toml").replace("ex3_firing.csv", "ex3-2node_firing.csv"));
    let two = scratch.write("two.toml", &text("two-node", "ex3-2node.toml"));
    let out = scratch.path("nozzle");
    let run = ident(&scratch.0, &["compare", one.to_str().unwrap(), two.to_str().unwrap(), "--out", out.to_str().unwrap(), "--starts", "4", "--quiet"]);
    assert_success(&run);
    let doc: Value = serde_json::from_str(&scratch.read("nozzle/compare.json")).expect("compare.json");
    assert_eq!(doc["preferred"], "two-node");
    assert!(doc["evidence_ratio"].is_null() && doc["log10_evidence_ratio"].as_f64().is_some_and(|l| l > 1e3), "{doc}");
    let white: Vec<bool> = doc["problems"].as_array().unwrap().iter().map(|p| p["white"].as_bool().unwrap()).collect();
    assert_eq!(white, [false, true]);
    assert!(scratch.read("nozzle/report.md").contains("compare_firing_T2_fit.svg"));

    let base = text("ex4", "ex4.toml");
    let with_b = base.replacen("name = \"ex4\"", "name = \"ex4-b\"", 1).replace(
        "[[experiments]]",
        "[[parameters]]\nname = \"b\"\ninitial = 0.2\nlower = 1e-3\nupper = 10.0\nscale = \"log\"\n\n[[experiments]]",
    );
    let a = scratch.write("ex4.toml", &base);
    let b = scratch.write("ex4b.toml", &with_b);
    let out = scratch.path("nested");
    let run = ident(&scratch.0, &["compare", a.to_str().unwrap(), b.to_str().unwrap(), "--out", out.to_str().unwrap(), "--starts", "4", "--quiet"]);
    assert_success(&run);
    let doc: Value = serde_json::from_str(&scratch.read("nested/compare.json")).expect("compare.json");
    let p = doc["problems"].as_array().unwrap();
    let get = |i: usize, key: &str| p[i][key].as_f64().unwrap_or_else(|| panic!("{key}: {}", p[i]));
    for i in 0..2 {
        let (n, k) = (get(i, "n_data"), get(i, "n_params"));
        assert!((get(i, "aicc") - (get(i, "aic") + 2.0 * k * (k + 1.0) / (n - k - 1.0))).abs() < 1e-9 * get(i, "aic").abs());
    }
    assert_eq!((get(0, "n_params"), get(1, "n_params")), (2.0, 3.0));
    let (chi_a, chi_b) = (get(0, "objective"), get(1, "objective"));
    assert!(chi_b <= chi_a + 1e-6 && chi_a - chi_b < 2.0, "chi-square {chi_a} -> {chi_b}");
    assert_eq!(doc["preferred"], "ex4");
    let delta = get(1, "aicc") - get(0, "aicc");
    assert!((get(1, "delta") - delta).abs() < 1e-9 && get(0, "delta") == 0.0);
    let ratio = doc["evidence_ratio"].as_f64().unwrap();
    assert!((ratio - (0.5 * delta).exp()).abs() < 1e-9 * ratio, "{ratio}");
    let (w0, w1) = (get(0, "akaike_weight"), get(1, "akaike_weight"));
    assert!((w0 + w1 - 1.0).abs() < 1e-12 && (w0 / w1 - ratio).abs() < 1e-9 * ratio);
}

// ---- ident bootstrap ----

/// bootstrap.json has SPEC.md's fields with the types it gives them, the refits' figures are
/// consistent with each other (the percentile interval inside the refits' range, the coverage a
/// fraction with its binomial SE), and a second run with the same seed writes the same numbers.
#[test]
fn bootstrap_json_has_the_contract_shape_and_is_reproducible() {
    let scratch = Scratch::new("bootstrap-cli");
    let problem = repo().join("problems/ex4.toml");
    let problem = problem.to_str().expect("utf-8 path");
    let run = ident(&scratch.0, &["bootstrap", problem, "--runs", "12", "--seed", "5", "--out", "bs", "--quiet"]);
    assert_success(&run);
    let text = scratch.read("bs/bootstrap.json");
    let b: Value = serde_json::from_str(&text).expect("valid JSON");
    assert_eq!(b["problem"], "ex4");
    assert_eq!(b["runs"], 12);
    assert_eq!(b["seed"], 5);
    assert_eq!(b["failed"], 0);
    assert_eq!(b["interrupted"], false);
    let params = b["parameters"].as_array().expect("parameters");
    let names: Vec<&str> = params.iter().filter_map(|p| p["name"].as_str()).collect();
    assert_eq!(names, ["Km", "R"]);
    for p in params {
        for key in ["estimate", "std_error", "boot_mean", "boot_sd"] {
            assert!(p[key].as_f64().is_some_and(f64::is_finite), "{key}: {p}");
        }
        for key in ["ci95", "boot_ci95"] {
            let ends: Vec<f64> = p[key].as_array().expect(key).iter().filter_map(Value::as_f64).collect();
            assert!(ends.len() == 2 && ends[0] < ends[1], "{key}: {p}");
        }
        let est = p["estimate"].as_f64().unwrap_or(f64::NAN);
        let ci = p["ci95"].as_array().expect("ci95");
        assert!(ci[0].as_f64().is_some_and(|lo| lo < est) && ci[1].as_f64().is_some_and(|hi| hi > est));
    }
    let corr = b["correlation"].as_array().expect("correlation");
    assert_eq!(corr.len(), 2);
    assert_eq!(corr[0][0], 1.0);
    assert_eq!(corr[0][1], corr[1][0]);
    let c = b["wald_coverage"].as_f64().expect("coverage");
    let se = b["wald_coverage_se"].as_f64().expect("its SE");
    assert!((0.0..=1.0).contains(&c));
    assert!((se - (c * (1.0 - c) / 24.0).sqrt()).abs() < 1e-12, "binomial SE over 12 refits x 2 parameters");
    let md = scratch.read("bs/bootstrap.md");
    assert!(md.contains("Coverage of the Wald intervals"));
    for link in ["bootstrap_scatter.svg", "bootstrap_Km.svg", "bootstrap_R.svg"] {
        assert!(md.contains(link) && scratch.path(&format!("bs/{link}")).exists(), "{link}");
    }
    let again = ident(&scratch.0, &["bootstrap", problem, "--runs", "12", "--seed", "5", "--out", "bs2", "--quiet"]);
    assert_success(&again);
    let strip = |v: &mut Value| {
        v["wall_s"] = Value::Null;
        v["fit_wall_s"] = Value::Null;
    };
    let (mut a, mut b2): (Value, Value) = (b.clone(), serde_json::from_str(&scratch.read("bs2/bootstrap.json")).expect("json"));
    strip(&mut a);
    strip(&mut b2);
    assert_eq!(a, b2, "the same seed gives the same bootstrap");
}

#[test]
fn bootstrap_rejects_too_few_runs_as_usage() {
    let scratch = Scratch::new("bootstrap-usage");
    let problem = repo().join("problems/ex4.toml");
    assert_usage_error(&ident(&scratch.0, &["bootstrap", problem.to_str().expect("utf-8"), "--runs", "1"]));
}

/// `simulate --work`: the observables, their sensitivities and the integrator's counters as
/// JSON. rc_circuit's closed form Vc = V0 (1 - exp(-t/(R C))) gives both the values and
/// dVc/dR = -V0 t/(R^2 C) exp(-t/(R C)); rtol 1e-9 relative to V0 = 1 with 10x for the global
/// error of this contracting problem (as `assert_rc_closed_form`), the same on the derivative
/// relative to its peak V0/(e R).
#[test]
fn simulate_work_reports_observables_sensitivities_and_counters() {
    let scratch = Scratch::new("work");
    scratch.write("charge.csv", CHARGE_CSV);
    let problem = format!("{BASE}\n[solver]\nintegrator = \"esdirk5\"\nrtol = 1e-9\natol = 1e-12\n");
    scratch.write("p.toml", &problem);
    let run = ident(&scratch.0, &["simulate", "p.toml", "--work", "--sensitivities", "--repeat", "3"]);
    assert_success(&run);
    let report: Value = serde_json::from_str(&run.stdout).expect("one JSON object");
    assert_eq!(report["parameters"], serde_json::json!(["R"]));
    assert_eq!(report["runs"], 3);
    let exp = &report["experiments"][0];
    assert_eq!(exp["method"], "esdirk5");
    let times: Vec<f64> = serde_json::from_value(exp["times"].clone()).unwrap();
    assert_eq!(times, [0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0], "the data's sample times");
    let obs = &exp["observables"][0];
    assert_eq!(obs["name"], "Vc");
    let values: Vec<f64> = serde_json::from_value(obs["values"].clone()).unwrap();
    let dr: Vec<Vec<f64>> = serde_json::from_value(obs["sensitivities"].clone()).unwrap();
    let (r, c) = (500.0, 1e-3);
    let peak = 1.0 / (std::f64::consts::E * r);
    for (k, &t) in times.iter().enumerate() {
        let decay = (-t / (r * c)).exp();
        assert!((values[k] - (1.0 - decay)).abs() <= 1e-8, "t = {t}: Vc {} vs {}", values[k], 1.0 - decay);
        let exact = -t / (r * r * c) * decay;
        assert!((dr[0][k] - exact).abs() <= 1e-8 * peak, "t = {t}: dVc/dR {} vs {exact}", dr[0][k]);
    }
    let stats = &report["stats"];
    assert!(stats["steps"].as_u64().unwrap() > 0 && stats["factorizations"].as_u64().unwrap() > 0, "{stats}");
    // The sensitivities come through Jacobian-vector products, one per direction and point.
    assert!(stats["jvp_evals"].as_u64().unwrap() > 0, "{stats}");
    assert!(report["wall_s"].as_f64().unwrap() > 0.0 && report["cpu_s"].as_f64().unwrap() >= 0.0, "{report}");

    // Without --sensitivities, no derivatives and no products.
    let run = ident(&scratch.0, &["simulate", "p.toml", "--work"]);
    assert_success(&run);
    let plain: Value = serde_json::from_str(&run.stdout).unwrap();
    assert!(plain["experiments"][0]["observables"][0].get("sensitivities").is_none());
    assert_eq!(plain["stats"]["jvp_evals"], 0);
    // Its error control sees the states alone, so its steps differ: both within the closed form's bound.
    let plain_values: Vec<f64> = serde_json::from_value(plain["experiments"][0]["observables"][0]["values"].clone()).unwrap();
    for (k, &t) in times.iter().enumerate() {
        assert!((plain_values[k] - (1.0 - (-t / (r * c)).exp())).abs() <= 1e-8, "t = {t}: Vc {}", plain_values[k]);
    }

    // The modifiers need --work; --work excludes the CSV outputs.
    assert_usage_error(&ident(&scratch.0, &["simulate", "p.toml", "--sensitivities"]));
    assert_usage_error(&ident(&scratch.0, &["simulate", "p.toml", "--repeat", "2"]));
    assert_usage_error(&ident(&scratch.0, &["simulate", "p.toml", "--work", "--noise"]));
    assert_usage_error(&ident(&scratch.0, &["simulate", "p.toml", "--work", "--repeat", "0"]));

    // Nothing estimated: one line naming the file and what is missing.
    let fixed = problem.replace("[[parameters]]\nname = \"R\"\ninitial = 500.0\nlower = 10.0\nupper = 1e4\nscale = \"log\"\n", "");
    assert_ne!(fixed, problem);
    scratch.write("fixed.toml", &fixed);
    assert_failure(&ident(&scratch.0, &["simulate", "fixed.toml", "--work"]), &["fixed.toml", "estimated parameter"]);
}
