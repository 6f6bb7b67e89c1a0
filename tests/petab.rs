//! PEtab problems end to end through the binary: the likelihood against the closed form of a
//! conversion reaction, condition and placeholder overrides, the `[petab]` wrapper, and bad
//! input (a missing table, unknown ids, unknown symbols, malformed numbers), each one line on
//! stderr naming the file and the row, exit 1.

mod common;

use common::Scratch;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// A <-> B in one compartment of size 1, A(0) = a0, B(0) = b0 (initial assignments), rates
/// k1 A and k2 B: A(t) = k2 T/(k1 + k2) + (a0 - k2 T/(k1 + k2)) exp(-(k1 + k2) t), T = a0 + b0.
const MODEL: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<sbml xmlns="http://www.sbml.org/sbml/level2/version4" level="2" version="4">
  <model id="conversion" name="conversion reaction">
    <listOfCompartments>
      <compartment id="compartment" size="1" constant="true"/>
    </listOfCompartments>
    <listOfSpecies>
      <species id="A" compartment="compartment" initialConcentration="2" boundaryCondition="false" constant="false"/>
      <species id="B" compartment="compartment" initialConcentration="2" boundaryCondition="false" constant="false"/>
    </listOfSpecies>
    <listOfParameters>
      <parameter id="a0" value="1" constant="true"/>
      <parameter id="b0" value="1" constant="true"/>
      <parameter id="k1" value="0" constant="true"/>
      <parameter id="k2" value="0" constant="true"/>
    </listOfParameters>
    <listOfInitialAssignments>
      <initialAssignment symbol="A"><math xmlns="http://www.w3.org/1998/Math/MathML"><ci> a0 </ci></math></initialAssignment>
      <initialAssignment symbol="B"><math xmlns="http://www.w3.org/1998/Math/MathML"><ci> b0 </ci></math></initialAssignment>
    </listOfInitialAssignments>
    <listOfReactions>
      <reaction id="fwd" reversible="false">
        <listOfReactants><speciesReference species="A" stoichiometry="1"/></listOfReactants>
        <listOfProducts><speciesReference species="B" stoichiometry="1"/></listOfProducts>
        <kineticLaw><math xmlns="http://www.w3.org/1998/Math/MathML">
          <apply><times/><ci> compartment </ci><ci> k1 </ci><ci> A </ci></apply>
        </math></kineticLaw>
      </reaction>
      <reaction id="rev" reversible="false">
        <listOfReactants><speciesReference species="B" stoichiometry="1"/></listOfReactants>
        <listOfProducts><speciesReference species="A" stoichiometry="1"/></listOfProducts>
        <kineticLaw><math xmlns="http://www.w3.org/1998/Math/MathML">
          <apply><times/><ci> compartment </ci><ci> k2 </ci><ci> B </ci></apply>
        </math></kineticLaw>
      </reaction>
    </listOfReactions>
  </model>
</sbml>
"#;

const YAML: &str = "format_version: 1
parameter_file: parameters.tsv
problems:
- condition_files: [conditions.tsv]
  measurement_files: [measurements.tsv]
  observable_files: [observables.tsv]
  sbml_files: [model.xml]
";

const PARAMETERS: &str = "parameterId\tparameterScale\tlowerBound\tupperBound\tnominalValue\testimate
a0\tlin\t0\t10\t1.0\t1
b0\tlin\t0\t10\t0.0\t0
k1\tlog10\t0.01\t10\t0.8\t1
k2\tlog\t0.01\t10\t0.6\t1
scale_b\tlin\t0.1\t10\t2.0\t1
noise_c1\tlog10\t0.01\t10\t0.3\t1
";

/// Condition c1 starts A at 1.5; c0 keeps a0 (NaN).
const CONDITIONS: &str = "conditionId\tA\nc0\tNaN\nc1\t1.5\n";

/// obs_a: A, normal, sigma 0.1 * noiseParameter1 (per row); obs_b: observableParameter1 * B
/// on the log10 scale, laplace noise with scale 0.2.
const OBSERVABLES: &str = "observableId\tobservableFormula\tobservableTransformation\tnoiseFormula\tnoiseDistribution
obs_a\tA\tlin\t0.1 * noiseParameter1_obs_a\tnormal
obs_b\tobservableParameter1_obs_b * B\tlog10\t0.2\tlaplace
";

const MEASUREMENTS: &str = "observableId\tsimulationConditionId\ttime\tmeasurement\tobservableParameters\tnoiseParameters
obs_a\tc0\t0\t0.95\t\t1
obs_a\tc0\t1\t0.7\t\t1
obs_a\tc0\t1\t0.75\t\t1
obs_b\tc0\t2\t0.9\tscale_b\t
obs_a\tc1\t0.5\t1.2\t\tnoise_c1
obs_b\tc1\t3\t1.4\t3\t
";

/// Writes the problem with `edit` applied to (file name, text) of each file, in a scratch folder
/// that goes when the first value does.
fn problem(name: &str, edit: &dyn Fn(&str, &str) -> String) -> (Scratch, PathBuf) {
    let scratch = Scratch::new(&format!("petab-{name}"));
    let dir = scratch.0.clone();
    for (file, text) in [
        ("model.xml", MODEL),
        ("problem.yaml", YAML),
        ("parameters.tsv", PARAMETERS),
        ("conditions.tsv", CONDITIONS),
        ("observables.tsv", OBSERVABLES),
        ("measurements.tsv", MEASUREMENTS),
    ] {
        std::fs::write(dir.join(file), edit(file, text)).unwrap();
    }
    (scratch, dir.join("problem.yaml"))
}

fn ident(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ident")).args(args).output().unwrap()
}

fn a_of(t: f64, a0: f64, b0: f64, k1: f64, k2: f64) -> f64 {
    let total = a0 + b0;
    let eq = k2 * total / (k1 + k2);
    eq + (a0 - eq) * (-(k1 + k2) * t).exp()
}

#[test]
fn the_likelihood_is_the_closed_form_with_every_constant() {
    let (_scratch, yaml) = problem("closed-form", &|_, t| t.to_string());
    let out = yaml.with_file_name("sim.tsv");
    let run = ident(&["simulate", yaml.to_str().unwrap(), "--json", "--out", out.to_str().unwrap()]);
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    let json: serde_json::Value = serde_json::from_slice(&run.stdout).unwrap();

    let (k1, k2) = (0.8, 0.6);
    let a = |t: f64, a0: f64| a_of(t, a0, 0.0, k1, k2);
    let b = |t: f64, a0: f64| a0 - a(t, a0);
    let normal = |y: f64, m: f64, s: f64| 0.5 * (2.0 * std::f64::consts::PI * s * s).ln() + 0.5 * ((y - m) / s).powi(2);
    // log10-laplace: density of log10(y) times d log10(y)/dy = 1/(y ln 10).
    let laplace10 = |y: f64, m: f64, s: f64| {
        (2.0 * s).ln() + (y.log10() - m.log10()).abs() / s + (y * std::f64::consts::LN_10).ln()
    };
    let cells = [
        normal(0.95, a(0.0, 1.0), 0.1),
        normal(0.7, a(1.0, 1.0), 0.1),
        normal(0.75, a(1.0, 1.0), 0.1),
        laplace10(0.9, 2.0 * b(2.0, 1.0), 0.2),
        normal(1.2, a(0.5, 1.5), 0.1 * 0.3),
        laplace10(1.4, 3.0 * b(3.0, 1.5), 0.2),
    ];
    let chi2: f64 = [
        ((0.95 - a(0.0, 1.0)) / 0.1).powi(2),
        ((0.7 - a(1.0, 1.0)) / 0.1).powi(2),
        ((0.75 - a(1.0, 1.0)) / 0.1).powi(2),
        ((0.9f64.log10() - (2.0 * b(2.0, 1.0)).log10()) / 0.2).powi(2),
        ((1.2 - a(0.5, 1.5)) / 0.03).powi(2),
        ((1.4f64.log10() - (3.0 * b(3.0, 1.5)).log10()) / 0.2).powi(2),
    ]
    .iter()
    .sum();
    let nllh: f64 = cells.iter().sum();
    // The integrator runs at rtol 1e-8: relative errors of the states about 1e-8, so the
    // figures (sums of terms of order 1-100 with residuals of order 0.1-1 sigma) agree to 1e-6.
    let close = |got: f64, want: f64| (got - want).abs() <= 1e-6 * want.abs().max(1.0);
    assert!(close(json["nllh"].as_f64().unwrap(), nllh), "{json} vs nllh {nllh}");
    assert!(close(json["llh"].as_f64().unwrap(), -nllh), "{json}");
    assert!(close(json["chi2"].as_f64().unwrap(), chi2), "{json} vs chi2 {chi2}");
    assert_eq!(json["log_prior"].as_f64(), Some(0.0));

    // The simulation table: the measurement table's rows with `simulation`.
    let table = std::fs::read_to_string(&out).unwrap();
    let mut lines = table.lines();
    assert_eq!(lines.next().unwrap(), "observableId\tsimulationConditionId\ttime\tsimulation\tobservableParameters\tnoiseParameters");
    let sims: Vec<f64> = lines.map(|l| l.split('\t').nth(3).unwrap().parse().unwrap()).collect();
    let want = [a(0.0, 1.0), a(1.0, 1.0), a(1.0, 1.0), 2.0 * b(2.0, 1.0), a(0.5, 1.5), 3.0 * b(3.0, 1.5)];
    for (got, want) in sims.iter().zip(want) {
        assert!((got - want).abs() <= 1e-7 * want.abs().max(1.0), "{got} vs {want}");
    }
}

#[test]
fn objective_priors_add_minus_their_log_density() {
    // A normal prior on k1 (natural value) and a parameterScaleNormal on k2's ln.
    let (_scratch, yaml) = problem("priors", &|file, t| {
        if file != "parameters.tsv" {
            return t.to_string();
        }
        let mut out = String::new();
        for (i, line) in t.lines().enumerate() {
            let extra = match (i, line.split('\t').next().unwrap()) {
                (0, _) => "\tobjectivePriorType\tobjectivePriorParameters",
                (_, "k1") => "\tnormal\t1.0;0.5",
                (_, "k2") => "\tparameterScaleNormal\t-0.5;0.2",
                _ => "\t\t",
            };
            out.push_str(line);
            out.push_str(extra);
            out.push('\n');
        }
        out
    });
    let run = ident(&["simulate", yaml.to_str().unwrap(), "--json"]);
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    let json: serde_json::Value = serde_json::from_slice(&run.stdout).unwrap();
    let gauss = |x: f64, mu: f64, s: f64| -0.5 * (2.0 * std::f64::consts::PI * s * s).ln() - 0.5 * ((x - mu) / s).powi(2);
    let want = gauss(0.8, 1.0, 0.5) + gauss(0.6f64.ln(), -0.5, 0.2);
    let got = json["log_prior"].as_f64().unwrap();
    assert!((got - want).abs() < 1e-12, "{got} vs {want}");
}

/// Runs `simulate` on a problem with one file edited; returns stderr after checking exit 1
/// and a single line.
fn fails(name: &str, file: &str, edit: &dyn Fn(&str) -> String) -> String {
    let (_scratch, yaml) = problem(name, &|f, t| if f == file { edit(t) } else { t.to_string() });
    let run = ident(&["simulate", yaml.to_str().unwrap(), "--json"]);
    let stderr = String::from_utf8_lossy(&run.stderr).to_string();
    assert_eq!(run.status.code(), Some(1), "{name}: {stderr}");
    assert_eq!(stderr.trim().lines().count(), 1, "{name}: {stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    stderr
}

#[test]
fn a_missing_table_is_named() {
    let e = fails("no-measurements", "problem.yaml", &|t| t.replace("  measurement_files: [measurements.tsv]\n", ""));
    assert!(e.contains("problem.yaml") && e.contains("measurement_files"), "{e}");
    let e = fails("missing-file", "problem.yaml", &|t| t.replace("observables.tsv", "nothere.tsv"));
    assert!(e.contains("nothere.tsv"), "{e}");
}

#[test]
fn an_unknown_observable_or_condition_names_the_row() {
    let e = fails("unknown-observable", "measurements.tsv", &|t| t.replace("obs_b\tc1", "obs_x\tc1"));
    assert!(e.contains("measurements.tsv") && e.contains("line 7") && e.contains("observableId") && e.contains("obs_x"), "{e}");
    let e = fails("unknown-condition", "measurements.tsv", &|t| t.replace("obs_a\tc1", "obs_a\tc9"));
    assert!(e.contains("measurements.tsv") && e.contains("line 6") && e.contains("simulationConditionId") && e.contains("c9"), "{e}");
}

#[test]
fn a_formula_naming_an_unknown_symbol_names_row_and_column() {
    let e = fails("unknown-symbol", "observables.tsv", &|t| t.replace("observableParameter1_obs_b * B", "observableParameter1_obs_b * Bx"));
    assert!(e.contains("observables.tsv") && e.contains("line 3") && e.contains("observableFormula"), "{e}");
    assert!(e.contains("column 30") && e.contains("'Bx'"), "{e}");
}

#[test]
fn a_malformed_number_names_row_and_column() {
    let e = fails("bad-measurement", "measurements.tsv", &|t| t.replace("0.75", "0.7.5"));
    assert!(e.contains("measurements.tsv") && e.contains("line 4") && e.contains("measurement") && e.contains("0.7.5"), "{e}");
    let e = fails("bad-nominal", "parameters.tsv", &|t| t.replace("0.8\t1", "x8\t1"));
    assert!(e.contains("parameters.tsv") && e.contains("line 4") && e.contains("nominalValue"), "{e}");
    let e = fails("bad-time", "measurements.tsv", &|t| t.replace("c1\t3\t", "c1\tthree\t"));
    assert!(e.contains("line 7") && e.contains("\"time\""), "{e}");
    let e = fails("bad-placeholders", "measurements.tsv", &|t| t.replace("scale_b\t", "scale_b;2\t"));
    assert!(e.contains("line 5") && e.contains("observableParameters"), "{e}");
}

#[test]
fn a_toml_problem_wraps_a_petab_one() {
    let (_scratch, yaml) = problem("wrapper", &|_, t| t.to_string());
    let toml = yaml.with_file_name("wrapper.toml");
    std::fs::write(&toml, "name = \"wrapped\"\n[petab]\nproblem = \"problem.yaml\"\n[solver]\nrtol = 1e-10\natol = 1e-12\n").unwrap();
    let direct = ident(&["simulate", yaml.to_str().unwrap(), "--json"]);
    let wrapped = ident(&["simulate", toml.to_str().unwrap(), "--json"]);
    assert!(wrapped.status.success(), "{}", String::from_utf8_lossy(&wrapped.stderr));
    let value = |o: &Output| serde_json::from_slice::<serde_json::Value>(&o.stdout).unwrap()["llh"].as_f64().unwrap();
    // Tighter tolerances move the value by about the integration error (1e-8 relative).
    assert!((value(&direct) - value(&wrapped)).abs() < 1e-6);
    std::fs::write(&toml, "name = \"wrapped\"\n[petab]\nproblem = \"problem.yaml\"\n[[parameters]]\nname = \"k1\"\n").unwrap();
    let run = ident(&["simulate", toml.to_str().unwrap()]);
    assert_eq!(run.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&run.stderr).contains("parameters"));
}

#[allow(dead_code)]
fn path(p: &Path) -> &str {
    p.to_str().unwrap()
}

// The squares form the estimators fit (half the sum of squares of the residuals, forward
// Jacobian and adjoint gradient) against the objective written out by hand for the conversion
// reaction: every observable transformation, both noise distributions, a noise formula with an
// estimated noise parameter and a state in it, and every objective prior type of PEtab 1.0 on
// each parameterScale.

use ident::estimate::ResidualModel;

/// One variant of the problem: the two observables' transformation and distribution and the
/// prior type put on a0 (lin), k1 (log10) and k2 (log).
struct Variant {
    a: (&'static str, &'static str),
    b: (&'static str, &'static str),
    prior: &'static str,
}

/// The prior's two numbers for each parameter (a0, k1, k2), chosen so that the points tested
/// lie inside the uniform ones and away from the laplace ones' kinks.
fn prior_numbers(kind: &str) -> [(f64, f64); 3] {
    match kind {
        "uniform" => [(0.0, 10.0), (0.01, 10.0), (0.01, 10.0)],
        "normal" | "laplace" => [(0.9, 0.5), (1.3, 0.4), (0.45, 0.3)],
        "logNormal" | "logLaplace" => [(-0.2, 0.5), (0.3, 0.6), (-1.0, 0.5)],
        "parameterScaleUniform" => [(0.0, 10.0), (-2.0, 1.0), (-4.6, 2.3)],
        _ => [(0.9, 0.5), (-0.3, 0.3), (-0.2, 0.4)],
    }
}

/// -ln of the prior density, written from PEtab 1.0's definitions: uniform, normal, laplace on
/// the natural value; logNormal/logLaplace the density of x whose ln is normal/laplace; the
/// parameterScale kinds the density of the value on the parameter's scale.
fn neg_log_prior(kind: &str, (a, b): (f64, f64), x: f64, scale: &str) -> f64 {
    let normal = |z: f64| 0.5 * (2.0 * std::f64::consts::PI * b * b).ln() + 0.5 * ((z - a) / b).powi(2);
    let laplace = |z: f64| (2.0 * b).ln() + (z - a).abs() / b;
    let on_scale = match scale {
        "lin" => x,
        "log" => x.ln(),
        _ => x.log10(),
    };
    match kind {
        "uniform" => (b - a).ln(),
        "normal" => normal(x),
        "laplace" => laplace(x),
        "logNormal" => normal(x.ln()) + x.ln(),
        "logLaplace" => laplace(x.ln()) + x.ln(),
        "parameterScaleUniform" => (b - a).ln(),
        "parameterScaleNormal" => normal(on_scale),
        _ => laplace(on_scale),
    }
}

/// -ln L - ln prior of the variant at (a0, k1, k2, scale_b, noise_c1), with the model's closed
/// form. obs_a's sigma is 0.1 * noiseParameter1 + 0.02 A (the noise parameter 1 on c0's rows,
/// noise_c1 on c1's); obs_b's is 0.2; on the observable's transformed scale.
fn hand_objective(v: &Variant, theta: &[f64]) -> f64 {
    let (a0, k1, k2, scale_b, noise_c1) = (theta[0], theta[1], theta[2], theta[3], theta[4]);
    let a = |t: f64, start: f64| a_of(t, start, 0.0, k1, k2);
    let b = |t: f64, start: f64| start - a(t, start);
    let h = |t: &str, x: f64| match t {
        "lin" => x,
        "log" => x.ln(),
        _ => x.log10(),
    };
    let jacobian = |t: &str, y: f64| match t {
        "lin" => 0.0,
        "log" => y.ln(),
        _ => (y * std::f64::consts::LN_10).ln(),
    };
    let cell = |(t, d): (&str, &str), y: f64, m: f64, s: f64| {
        let r = (h(t, y) - h(t, m)) / s;
        let density = if d == "normal" { 0.5 * (2.0 * std::f64::consts::PI * s * s).ln() + 0.5 * r * r } else { (2.0 * s).ln() + r.abs() };
        density + jacobian(t, y)
    };
    let sigma_a = |noise: f64, m: f64| 0.1 * noise + 0.02 * m;
    let mut total = 0.0;
    for (t, y) in [(0.0, 0.95), (1.0, 0.7), (1.0, 0.75)] {
        let m = a(t, a0);
        total += cell(v.a, y, m, sigma_a(1.0, m));
    }
    total += cell(v.b, 0.9, scale_b * b(2.0, a0), 0.2);
    let m = a(0.5, 1.5);
    total += cell(v.a, 1.2, m, sigma_a(noise_c1, m));
    total += cell(v.b, 1.4, 3.0 * b(3.0, 1.5), 0.2);
    let numbers = prior_numbers(v.prior);
    for (i, (x, scale)) in [(a0, "lin"), (k1, "log10"), (k2, "log")].into_iter().enumerate() {
        total += neg_log_prior(v.prior, numbers[i], x, scale);
    }
    total
}

fn variant_problem(v: &Variant, name: &str) -> (Scratch, PathBuf) {
    problem(name, &|file, t| match file {
        "observables.tsv" => t
            .replace("obs_a\tA\tlin\t0.1 * noiseParameter1_obs_a\tnormal", &format!("obs_a\tA\t{}\t0.1 * noiseParameter1_obs_a + 0.02 * A\t{}", v.a.0, v.a.1))
            .replace("log10\t0.2\tlaplace", &format!("{}\t0.2\t{}", v.b.0, v.b.1)),
        "parameters.tsv" => {
            let numbers = prior_numbers(v.prior);
            let mut out = String::new();
            for (i, line) in t.lines().enumerate() {
                let extra = match (i, line.split('\t').next().unwrap()) {
                    (0, _) => "\tobjectivePriorType\tobjectivePriorParameters".to_string(),
                    (_, "a0") => format!("\t{}\t{};{}", v.prior, numbers[0].0, numbers[0].1),
                    (_, "k1") => format!("\t{}\t{};{}", v.prior, numbers[1].0, numbers[1].1),
                    (_, "k2") => format!("\t{}\t{};{}", v.prior, numbers[2].0, numbers[2].1),
                    _ => "\t\t".to_string(),
                };
                out.push_str(line);
                out.push_str(&extra);
                out.push('\n');
            }
            out
        }
        _ => t.to_string(),
    })
}

const VARIANTS: [Variant; 8] = [
    Variant { a: ("lin", "normal"), b: ("log10", "laplace"), prior: "uniform" },
    Variant { a: ("log", "laplace"), b: ("lin", "normal"), prior: "normal" },
    Variant { a: ("log10", "normal"), b: ("log", "laplace"), prior: "laplace" },
    Variant { a: ("lin", "laplace"), b: ("log", "normal"), prior: "logNormal" },
    Variant { a: ("lin", "normal"), b: ("log10", "laplace"), prior: "logLaplace" },
    Variant { a: ("log", "laplace"), b: ("lin", "normal"), prior: "parameterScaleUniform" },
    Variant { a: ("log10", "normal"), b: ("log", "laplace"), prior: "parameterScaleNormal" },
    Variant { a: ("lin", "laplace"), b: ("log", "normal"), prior: "parameterScaleLaplace" },
];

/// Points (a0, k1, k2, scale_b, noise_c1) inside the bounds, every residual away from zero.
const POINTS: [[f64; 5]; 3] = [[1.0, 0.8, 0.6, 2.0, 0.3], [1.2, 0.5, 0.9, 1.5, 0.5], [0.8, 1.1, 0.4, 2.5, 0.2]];

/// The gradient of half the sum of squares, J^T r, by the forward sensitivities (from `e`, the
/// evaluation at `theta`) and by the adjoint, against central differences of `objective` (step
/// 1e-6 relative: truncation about 1e-12, rounding about 1e-10 of the objective's terms of
/// order 10-100). The integrator's rtol 1e-8 relative error of the states and sensitivities,
/// amplified by terms up to about 100 in each component, allows 1e-5 of the largest component.
fn gradients_match_differences(
    model: &ident::objective::ProblemResiduals<'_>,
    theta: [f64; 5],
    e: &ident::estimate::Evaluation,
    objective: impl Fn(&[f64]) -> f64,
    what: impl Fn(&str, usize) -> String,
) {
    let forward = e.jacobian.as_ref().unwrap().tr_mul(&e.residuals);
    let (_, adjoint) = model.residuals_and_adjoint(&theta, &mut |r| r.to_vec()).unwrap();
    let largest = (0..5).map(|k| forward[k].abs()).fold(1.0, f64::max);
    for k in 0..5 {
        let h = 1e-6 * theta[k];
        let (mut up, mut down) = (theta, theta);
        up[k] += h;
        down[k] -= h;
        let fd = (objective(&up) - objective(&down)) / (2.0 * h);
        for (how, g) in [("forward", forward[k]), ("adjoint", adjoint[k])] {
            assert!((g - fd).abs() <= 1e-5 * largest, "{} = {g} vs {fd}", what(how, k));
        }
    }
}

#[test]
fn the_squares_form_is_the_objective_written_out_and_so_are_its_gradients() {
    for (n, v) in VARIANTS.iter().enumerate() {
        let (_scratch, yaml) = variant_problem(v, &format!("squares-{n}"));
        let problem = ident::problem::Problem::load(&yaml).unwrap_or_else(|e| panic!("{}: {e}", v.prior));
        let (model, _, _) = ident::fit::residuals(&problem, ident::objective::Differentiation::Forward).unwrap();
        let names: Vec<&str> = problem.estimated().iter().map(|q| q.name.as_str()).collect();
        assert_eq!(names, ["a0", "k1", "k2", "scale_b", "noise_c1"]);
        // Half the sum of squares minus the objective: a constant (the error-model offsets, the
        // normal densities' 0.5 ln 2 pi, the transformations' ln y terms and the priors' lifts),
        // the same at every point.
        let mut offsets = Vec::new();
        for theta in POINTS {
            let e = model.evaluate(&theta, true).unwrap();
            let r = e.residuals.as_slice();
            let half = 0.5 * r.iter().map(|x| x * x).sum::<f64>();
            let want = hand_objective(v, &theta);
            offsets.push(half - want);

            gradients_match_differences(&model, theta, &e, |t| hand_objective(v, t), |how, k| {
                format!("{} ({:?}, {:?}) at {theta:?}: {how} d/d{}", v.prior, v.a, v.b, names[k])
            });
        }
        // Integration error of the residuals (rtol 1e-8) times residuals of order 1-10.
        for o in &offsets {
            assert!((o - offsets[0]).abs() <= 1e-6 * offsets[0].abs().max(1.0), "{} ({:?}, {:?}): offsets {offsets:?}", v.prior, v.a, v.b);
        }
        // Without the priors' lifts the constant is known: each cell has an error-model
        // residual (its sigma is a model output) adding C/2 for C = ERROR_MODEL_OFFSET, and
        // drops -0.5 ln 2 pi (normal) and the transformation's Jacobian term.
        // Each uniform prior's square root is lifted to exactly 1: half its square is 1/2, in
        // place of its -ln density ln(b - a).
        if v.prior == "uniform" || v.prior == "parameterScaleUniform" {
            let c = ident::objective::likelihood::ERROR_MODEL_OFFSET;
            let dropped = |(t, d): (&str, &str), y: f64| {
                let normal = if d == "normal" { 0.5 * (2.0 * std::f64::consts::PI).ln() } else { 0.0 };
                let jacobian = match t {
                    "lin" => 0.0,
                    "log" => y.ln(),
                    _ => (y * std::f64::consts::LN_10).ln(),
                };
                0.5 * c - normal - jacobian
            };
            let cells: f64 = [0.95, 0.7, 0.75, 1.2].iter().map(|&y| dropped(v.a, y)).sum::<f64>()
                + [0.9, 1.4].iter().map(|&y| dropped(v.b, y)).sum::<f64>();
            let priors: f64 = prior_numbers(v.prior).iter().map(|(a, b)| 0.5 - (b - a).ln()).sum();
            let want = cells + priors;
            assert!((offsets[0] - want).abs() <= 1e-6 * want.abs(), "{}: offset {} vs {want}", v.prior, offsets[0]);
        }
    }
}

/// -ln L of the base problem with two steady-state rows added (obs_a at time inf in c0 and c1),
/// at (a0, k1, k2, scale_b, noise_c1): A's steady state is k2 T / (k1 + k2) for the total T of
/// the start (a0 in c0, 1.5 in c1, where B starts at b0 = 0).
fn steady_nllh(theta: &[f64]) -> f64 {
    let (a0, k1, k2, scale_b, noise_c1) = (theta[0], theta[1], theta[2], theta[3], theta[4]);
    let a = |t: f64, start: f64| a_of(t, start, 0.0, k1, k2);
    let b = |t: f64, start: f64| start - a(t, start);
    let normal = |y: f64, m: f64, s: f64| 0.5 * (2.0 * std::f64::consts::PI * s * s).ln() + 0.5 * ((y - m) / s).powi(2);
    let laplace10 = |y: f64, m: f64, s: f64| (2.0 * s).ln() + (y.log10() - m.log10()).abs() / s + (y * std::f64::consts::LN_10).ln();
    let steady = |total: f64| k2 * total / (k1 + k2);
    normal(0.95, a(0.0, a0), 0.1)
        + normal(0.7, a(1.0, a0), 0.1)
        + normal(0.75, a(1.0, a0), 0.1)
        + laplace10(0.9, scale_b * b(2.0, a0), 0.2)
        + normal(1.2, a(0.5, 1.5), 0.1 * noise_c1)
        + laplace10(1.4, 3.0 * b(3.0, 1.5), 0.2)
        + normal(0.45, steady(a0), 0.1)
        + normal(0.7, steady(1.5), 0.1 * noise_c1)
}

#[test]
fn steady_state_data_sit_at_the_conditions_steady_states() {
    let (_scratch, yaml) = problem("steady", &|file, t| {
        if file == "measurements.tsv" { format!("{t}obs_a\tc0\tinf\t0.45\t\t1\nobs_a\tc1\tinf\t0.7\t\tnoise_c1\n") } else { t.to_string() }
    });
    let out = yaml.with_file_name("sim.tsv");
    let run = ident(&["simulate", yaml.to_str().unwrap(), "--json", "--out", out.to_str().unwrap()]);
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    let json: serde_json::Value = serde_json::from_slice(&run.stdout).unwrap();
    let nominal = [1.0, 0.8, 0.6, 2.0, 0.3];
    let want = steady_nllh(&nominal);
    // The steady state is found to the solver's tolerances (rtol 1e-8): as the sampled states.
    let got = json["nllh"].as_f64().unwrap();
    assert!((got - want).abs() <= 1e-6 * want.abs().max(1.0), "nllh {got} vs {want}");
    // The simulation table keeps the rows' time inf, with the steady states simulated.
    let table = std::fs::read_to_string(&out).unwrap();
    let steady: Vec<(String, f64)> = table
        .lines()
        .filter(|l| l.split('\t').nth(2) == Some("inf"))
        .map(|l| (l.split('\t').nth(1).unwrap().to_string(), l.split('\t').nth(3).unwrap().parse().unwrap()))
        .collect();
    let (k1, k2) = (0.8, 0.6);
    assert_eq!(steady.len(), 2, "{table}");
    for (condition, sim) in steady {
        let total = if condition == "c0" { 1.0 } else { 1.5 };
        let a = k2 * total / (k1 + k2);
        assert!((sim - a).abs() <= 1e-7, "{condition}: {sim} vs {a}");
    }

    // Gradients through the steady state's sensitivities (implicit-function theorem): forward
    // and adjoint against central differences of the closed form, as for the squares form.
    let problem = ident::problem::Problem::load(&yaml).unwrap();
    let (model, _, _) = ident::fit::residuals(&problem, ident::objective::Differentiation::Forward).unwrap();
    for theta in POINTS {
        let e = model.evaluate(&theta, true).unwrap();
        gradients_match_differences(&model, theta, &e, steady_nllh, |how, k| format!("at {theta:?}: {how} component {k}"));
    }
}

#[test]
fn bad_yaml_a_missing_column_and_bad_priors_are_named() {
    let e = fails("bad-yaml", "problem.yaml", &|t| t.replace("problems:\n", "problems: [\n"));
    assert!(e.contains("problem.yaml"), "{e}");
    let e = fails("unknown-key", "problem.yaml", &|t| t.replace("parameter_file:", "parameters_file:"));
    assert!(e.contains("problem.yaml") && e.contains("parameters_file"), "{e}");
    let e = fails("version-2", "problem.yaml", &|t| t.replace("format_version: 1", "format_version: 2"));
    assert!(e.contains("problem.yaml") && e.contains("format_version"), "{e}");
    let e = fails("no-time-column", "measurements.tsv", &|t| {
        t.lines().map(|l| l.split('\t').enumerate().filter(|(i, _)| *i != 2).map(|(_, c)| c).collect::<Vec<_>>().join("\t") + "\n").collect()
    });
    assert!(e.contains("measurements.tsv") && e.contains("time"), "{e}");
    let e = fails("no-estimate-column", "parameters.tsv", &|t| {
        t.lines().map(|l| l.rsplit_once('\t').unwrap().0.to_string() + "\n").collect()
    });
    assert!(e.contains("parameters.tsv") && e.contains("estimate"), "{e}");
    let with_prior = |kind: &'static str, values: &'static str| {
        move |t: &str| -> String {
            t.lines()
                .enumerate()
                .map(|(i, l)| match (i, l.split('\t').next().unwrap()) {
                    (0, _) => format!("{l}\tobjectivePriorType\tobjectivePriorParameters\n"),
                    (_, "k1") => format!("{l}\t{kind}\t{values}\n"),
                    _ => format!("{l}\t\t\n"),
                })
                .collect()
        }
    };
    let e = fails("unknown-prior", "parameters.tsv", &with_prior("gamma", "1;2"));
    assert!(e.contains("parameters.tsv") && e.contains("line 4") && e.contains("objectivePriorType") && e.contains("gamma"), "{e}");
    let e = fails("one-prior-number", "parameters.tsv", &with_prior("normal", "1"));
    assert!(e.contains("line 4") && e.contains("objectivePriorParameters"), "{e}");
    let e = fails("negative-prior-scale", "parameters.tsv", &with_prior("laplace", "1;-2"));
    assert!(e.contains("line 4") && e.contains("objectivePriorParameters"), "{e}");
    let e = fails("unknown-condition-column", "conditions.tsv", &|t| t.replace("conditionId\tA", "conditionId\tAx"));
    assert!(e.contains("conditions.tsv") && e.contains("\"Ax\""), "{e}");
    let e = fails("unknown-preequilibration", "measurements.tsv", &|t| {
        t.replacen("observableId\t", "preequilibrationConditionId\tobservableId\t", 1)
            .lines()
            .enumerate()
            .map(|(i, l)| if i == 0 { format!("{l}\n") } else if i == 2 { format!("c7\t{l}\n") } else { format!("\t{l}\n") })
            .collect()
    });
    assert!(e.contains("line 3") && e.contains("preequilibrationConditionId") && e.contains("c7"), "{e}");
    let e = fails("steady-after-preequilibration", "measurements.tsv", &|t| {
        t.replacen("observableId\t", "preequilibrationConditionId\tobservableId\t", 1)
            .lines()
            .enumerate()
            .map(|(i, l)| if i == 0 { format!("{l}\n") } else if i == 2 { format!("c1\t{}\n", l.replace("\t1\t0.7", "\tinf\t0.7")) } else { format!("\t{l}\n") })
            .collect()
    });
    assert!(e.contains("line 3") && e.contains("time") && e.contains("inf"), "{e}");
}

/// The multistart's starting points follow each parameter's initialization prior: a
/// parameterScaleNormal on k1's log10 and a logNormal on k2 (the design's stratified points
/// through the quantile functions), a uniform on part of a0's range; without one, uniform over
/// the bounds in the optimiser's scale.
#[test]
fn initialization_priors_draw_the_starting_points() {
    let (_scratch, yaml) = problem("initialization", &|file, t| {
        if file != "parameters.tsv" {
            return t.to_string();
        }
        t.lines()
            .enumerate()
            .map(|(i, l)| match (i, l.split('\t').next().unwrap()) {
                (0, _) => format!("{l}\tinitializationPriorType\tinitializationPriorParameters\n"),
                (_, "k1") => format!("{l}\tparameterScaleNormal\t-0.1;0.05\n"),
                (_, "k2") => format!("{l}\tlogNormal\t-0.5;0.1\n"),
                (_, "a0") => format!("{l}\tuniform\t2;3\n"),
                _ => format!("{l}\t\t\n"),
            })
            .collect()
    });
    let problem = ident::problem::Problem::load(&yaml).unwrap();
    let (model, _, _) = ident::fit::residuals(&problem, ident::objective::Differentiation::Forward).unwrap();
    let n = 201;
    let config = ident::fit::configuration(&problem, &model, n, 7).unwrap();
    let plan = ident::estimate::StartPlan::new(config, None).unwrap();
    let names: Vec<&str> = problem.estimated().iter().map(|q| q.name.as_str()).collect();
    assert_eq!(names, ["a0", "k1", "k2", "scale_b", "noise_c1"]);
    // Start 0 is the nominal point; the others are draws (optimiser scale: log10 for k1, k2
    // and noise_c1).
    let column = |k: usize| plan.points[1..].iter().map(|p| p[k]).collect::<Vec<f64>>();
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let sd = |v: &[f64]| (v.iter().map(|x| (x - mean(v)).powi(2)).sum::<f64>() / (v.len() - 1) as f64).sqrt();
    // 200 draws: the sample mean's standard error is sd / 14 (less for a stratified design),
    // the sample sd's about sd / 20; four standard errors allowed.
    let k1 = column(1);
    assert!((mean(&k1) - -0.1).abs() < 4.0 * 0.05 / 14.0 && (sd(&k1) - 0.05).abs() < 4.0 * 0.05 / 20.0, "k1: {} {}", mean(&k1), sd(&k1));
    // ln k2 ~ N(-0.5, 0.1): log10 k2 = ln k2 / ln 10.
    let ln_k2: Vec<f64> = column(2).iter().map(|x| x * std::f64::consts::LN_10).collect();
    assert!((mean(&ln_k2) - -0.5).abs() < 4.0 * 0.1 / 14.0 && (sd(&ln_k2) - 0.1).abs() < 4.0 * 0.1 / 20.0, "k2: {} {}", mean(&ln_k2), sd(&ln_k2));
    let a0 = column(0);
    assert!(a0.iter().all(|x| (2.0..=3.0).contains(x)) && (mean(&a0) - 2.5).abs() < 0.05, "a0: {a0:?}");
    // scale_b: no prior, uniform over [0.1, 10] (lin): mean 5.05, sd 9.9 / sqrt(12).
    let b = column(3);
    assert!((mean(&b) - 5.05).abs() < 4.0 * 2.86 / 14.0 && b.iter().all(|x| (0.1..=10.0).contains(x)), "scale_b: {}", mean(&b));
    assert_eq!(plan.points[0], vec![1.0, 0.8f64.log10(), 0.6f64.log10(), 2.0, 0.3f64.log10()]);
}

/// A noise formula may read the observable's own placeholders (noise proportional to a scaled
/// observable): obs_b's sigma 0.1 * observableParameter1_obs_b is 0.2 on the row whose scale is
/// scale_b = 2 and 0.3 on the row whose scale is 3.
#[test]
fn a_noise_formula_reads_the_observables_placeholders() {
    let (_scratch, yaml) = problem("noise-reads-observable-parameter", &|file, t| {
        if file == "observables.tsv" { t.replace("log10\t0.2\tlaplace", "log10\t0.1 * observableParameter1_obs_b\tlaplace") } else { t.to_string() }
    });
    let run = ident(&["simulate", yaml.to_str().unwrap(), "--json"]);
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    let json: serde_json::Value = serde_json::from_slice(&run.stdout).unwrap();
    let (k1, k2) = (0.8, 0.6);
    let a = |t: f64, a0: f64| a_of(t, a0, 0.0, k1, k2);
    let b = |t: f64, a0: f64| a0 - a(t, a0);
    let normal = |y: f64, m: f64, s: f64| 0.5 * (2.0 * std::f64::consts::PI * s * s).ln() + 0.5 * ((y - m) / s).powi(2);
    let laplace10 = |y: f64, m: f64, s: f64| (2.0 * s).ln() + (y.log10() - m.log10()).abs() / s + (y * std::f64::consts::LN_10).ln();
    let want = normal(0.95, a(0.0, 1.0), 0.1)
        + normal(0.7, a(1.0, 1.0), 0.1)
        + normal(0.75, a(1.0, 1.0), 0.1)
        + laplace10(0.9, 2.0 * b(2.0, 1.0), 0.2)
        + normal(1.2, a(0.5, 1.5), 0.1 * 0.3)
        + laplace10(1.4, 3.0 * b(3.0, 1.5), 0.3);
    let got = json["nllh"].as_f64().unwrap();
    // As in the closed-form test: rtol 1e-8 on terms of order 1-100.
    assert!((got - want).abs() <= 1e-6 * want.abs().max(1.0), "nllh {got} vs {want}");
}
