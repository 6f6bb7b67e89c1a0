//! `[fit] regularization` end to end: bad tables rejected with one line naming the key, through
//! the binary; the shipped field problem (problems/ex3-field.toml, 40 per-cell conductivities
//! from six thermocouples) recovering its true profiles, through the library.

mod cli_support;
mod common;

use std::path::Path;

use cli_support::{assert_failure, ident};
use common::{root as repo, Scratch, CHARGE_CSV, RC_BASE};
use ident::fit::{fit, Overrides};
use ident::problem::Problem;

// ---- bad tables: exit 1, one line naming the key ----

/// RC_BASE with C estimated too (R and C enter only as R C: a natural case for a penalty) and
/// `fit` appended.
fn problem_with(fit: &str) -> String {
    let two = RC_BASE.replace(
        "[[experiments]]",
        "[[parameters]]\nname = \"C\"\ninitial = 1e-3\nlower = 1e-5\nupper = 1e-1\nscale = \"log\"\n\n[[experiments]]",
    );
    format!("{two}\n[fit]\n{fit}\n")
}

fn rejected(fit: &str, says: &[&str]) {
    let scratch = Scratch::new("regularization");
    scratch.write("charge.csv", CHARGE_CSV);
    scratch.write("p.toml", &problem_with(fit));
    let run = ident(&scratch.0, &["fit", "p.toml", "--out", "out", "--starts", "1", "--quiet"]);
    let line = assert_failure(&run, says);
    assert!(line.contains("p.toml"), "{line}");
}

#[test]
fn bad_regularization_tables_name_the_key() {
    let key = "fit.regularization";
    rejected(r#"regularization = { kind = "tv", weight = 1.0 }"#, &["fit.regularization.kind", "unknown kind \"tv\""]);
    rejected(
        r#"regularization = { kind = "smoothness", weight = 1.0, groups = [["R", "V0"]] }"#,
        &["fit.regularization.groups[0]", "\"V0\" is not an estimated parameter"],
    );
    rejected(
        r#"regularization = { kind = "smoothness", weight = 1.0, groups = [["R", "R"]] }"#,
        &["fit.regularization.groups[0]", "at least 2"],
    );
    rejected(
        r#"regularization = { kind = "smoothness", weight = 1.0, groups = [["C", "R"]] }"#,
        &["fit.regularization.groups[0]", "before its last"],
    );
    rejected(
        r#"regularization = { kind = "smoothness", weight = 1.0, groups = [["R", "C", "R"]] }"#,
        &["fit.regularization.groups[0]", "[first, last]"],
    );
    rejected(r#"regularization = { kind = "smoothness", weight = 1.0 }"#, &["fit.regularization.groups", "needs groups"]);
    rejected(
        r#"regularization = { kind = "ridge", weight = 1.0, groups = [["R", "C"]] }"#,
        &["fit.regularization.groups", "only kind = \"smoothness\""],
    );
    for bad in ["-1.0", "nan", "inf", "\"often\"", "-2"] {
        rejected(&format!("regularization = {{ kind = \"ridge\", weight = {bad} }}"), &["fit.regularization.weight", "\"auto\""]);
    }
    rejected("regularization = { kind = \"ridge\", weight = 1.0, lambda = 2.0 }", &["lambda"]);
    rejected("regularization = { weight = 1.0 }", &["kind"]);
    rejected("loss = \"l1\"\nregularization = { kind = \"ridge\", weight = 1.0 }", &[key, "l2"]);
    // "auto" needs the noise level: the discrepancy principle's target is the expected chi^2.
    let scratch = Scratch::new("regularization");
    scratch.write("charge.csv", CHARGE_CSV);
    let text = problem_with("regularization = { kind = \"ridge\", weight = \"auto\" }").replace("sigma = 0.01", "sigma = \"estimate\"");
    scratch.write("p.toml", &text);
    let run = ident(&scratch.0, &["fit", "p.toml", "--out", "out", "--starts", "1", "--quiet"]);
    assert_failure(&run, &["fit.regularization.weight", "known sigmas", "\"Vc\""]);
}

#[test]
fn a_ridge_fit_reports_misfit_and_penalty_in_fit_json() {
    let scratch = Scratch::new("regularization");
    scratch.write("charge.csv", CHARGE_CSV);
    scratch.write("p.toml", &problem_with("regularization = { kind = \"ridge\", weight = 0.5 }"));
    let run = ident(&scratch.0, &["fit", "p.toml", "--out", "out", "--starts", "2", "--quiet"]);
    cli_support::assert_success(&run);
    let json: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(scratch.path("out/fit.json")).unwrap()).unwrap();
    let r = &json["regularization"];
    assert_eq!(r["kind"], "ridge");
    assert_eq!(r["weight"], 0.5);
    assert_eq!(r["auto"], false);
    let (misfit, penalty) = (r["data_misfit"].as_f64().unwrap(), r["penalty"].as_f64().unwrap());
    // objective.value is the data misfit alone; the penalty 0.5 |theta - theta0|^2 (log10 scale)
    // is reported beside it, and AIC is -2 ln L of the data + 2k.
    assert_eq!(json["objective"]["value"].as_f64().unwrap(), misfit);
    let p: Vec<f64> = json["parameters"].as_array().unwrap().iter().map(|q| q["estimate"].as_f64().unwrap()).collect();
    let by_hand = 0.5 * ((p[0] / 500.0).log10().powi(2) + (p[1] / 1e-3).log10().powi(2));
    assert!((penalty - by_hand).abs() <= 1e-9 * by_hand.max(1e-12) + 1e-12, "{penalty} vs {by_hand}");
    let o = &json["objective"];
    let aic = o["minus2_log_likelihood"].as_f64().unwrap() + 2.0 * 2.0;
    assert!((o["aic"].as_f64().unwrap() - aic).abs() < 1e-9 * aic.abs());
    let report = std::fs::read_to_string(scratch.path("out/report.md")).unwrap();
    assert!(report.contains("## Regularisation") && report.contains("posterior covariance"));
}

// ---- the shipped field problem ----

/// The true value of each estimated parameter, from the problem's [expect] table (the values
/// the dataset was generated from).
fn truth(problem: &Problem) -> Vec<f64> {
    problem
        .estimated()
        .iter()
        .map(|q| problem.expect.iter().find(|e| e.name == q.name).expect("every conductivity has an [expect] value").value)
        .collect()
}

fn load_field() -> Problem {
    Problem::load(&repo().join(Path::new("problems/ex3-field.toml"))).expect("problems/ex3-field.toml loads")
}

#[test]
fn the_field_problem_recovers_its_profiles() {
    let problem = load_field();
    let truth = truth(&problem);
    let run = fit(&problem, Overrides::default(), &|_| {}).expect("fits");
    let est = &run.estimate;
    let reg = est.regularization.as_ref().expect("regularised");
    let choice = reg.choice.as_ref().expect("weight chosen by a rule");
    assert_eq!(choice.rule, ident::estimate::WeightRule::Evidence);
    assert!(choice.bracketed, "the evidence fixed point converged: {:?}", choice.trials);
    let n = est.goodness.n as f64;
    assert_eq!(n, 6.0 * 601.0);
    // The discrepancy band: with known sigmas chi^2 of a fit within the noise is n within
    // 1.96 sqrt(2n) (95%), the band the choice records.
    let chi2_per_n = reg.data_objective / n;
    assert!((choice.tolerance - 1.96 * (2.0 * n).sqrt()).abs() < 1e-9);
    assert!((reg.data_objective - n).abs() <= choice.tolerance, "chi2/n = {chi2_per_n}, trials {:?}", choice.trials);
    // The profiles: the estimate is much nearer the truth than the flat start is (the start is
    // off by 13-20% at the layers' faces).
    let log_error = |p: &[f64]| -> f64 {
        (p.iter().zip(&truth).map(|(a, t)| (a / t).log10().powi(2)).sum::<f64>() / truth.len() as f64).sqrt()
    };
    let start: Vec<f64> = problem.estimated().iter().map(|q| q.initial).collect();
    assert!(log_error(&est.best.p) < 0.1 * log_error(&start), "{} vs {}", log_error(&est.best.p), log_error(&start));
    // The weight of largest evidence is the data's estimate of the prior the bands assume; the
    // one the truth itself calls for (next test) is m / |L theta_true|^2. A single realisation
    // places it within a factor of ten of that.
    let theta: Vec<f64> = truth.iter().map(|v| v.log10()).collect();
    let groups = problem.fit.regularization.as_ref().unwrap().groups.clone();
    let roughness: f64 = groups.iter().flat_map(|g| (g.start..g.end - 1).map(|i| (theta[i + 1] - theta[i]).powi(2))).sum();
    let m = groups.iter().map(|g| g.len() - 1).sum::<usize>() as f64;
    let ratio = reg.weight / (m / roughness);
    assert!((0.1..10.0).contains(&ratio), "evidence weight {:.4e} is {ratio:.2} times the truth's", reg.weight);
    // Coverage: with the prior fitting the field the 95% bands hold about 38 of the 40 cells;
    // the cells are correlated, so the count varies more than a binomial's sd of 1.4: at least
    // 34 is asked, as at the truth's weight.
    let inside: Vec<bool> = est
        .uncertainty
        .parameters
        .iter()
        .zip(&truth)
        .map(|(u, t)| u.ci95[0] <= *t && *t <= u.ci95[1])
        .collect();
    let count = inside.iter().filter(|b| **b).count();
    assert!(count >= 34, "{count} of {} inside", truth.len());
    assert!(!est.uncertainty.warnings.iter().any(|w| w.contains("evidence")), "{:?}", est.uncertainty.warnings);
    eprintln!(
        "ex3-field: weight {:.4e} after {} trials, chi2/n {chi2_per_n:.5}, {count} of 40 true values inside the 95% band \
         (k2 {}, k4 {}), edf {:.2}, wall {:.1} s",
        reg.weight,
        choice.trials.len(),
        inside[..20].iter().filter(|b| **b).count(),
        inside[20..].iter().filter(|b| **b).count(),
        reg.effective_parameters,
        run.wall_s
    );
}

#[test]
fn at_the_weight_the_true_field_calls_for_the_bands_cover_it() {
    // If the field were drawn from the prior exp(-w |L theta|^2 / 2), w |L theta|^2 would be
    // about m, the number of differences (38): the weight the true profiles call for is
    // m / |L theta_true|^2, computed here from the truth alone. At that weight the posterior
    // bands should hold the truth at about 95% of the 40 cells, 38; cells are correlated, so the
    // count varies more than a binomial's sd of 1.4: at least 34 is asked.
    let mut problem = load_field();
    let truth = truth(&problem);
    let theta: Vec<f64> = truth.iter().map(|v| v.log10()).collect();
    let groups = problem.fit.regularization.as_ref().unwrap().groups.clone();
    let roughness: f64 = groups.iter().flat_map(|g| (g.start..g.end - 1).map(|i| (theta[i + 1] - theta[i]).powi(2))).sum();
    let m = groups.iter().map(|g| g.len() - 1).sum::<usize>() as f64;
    let weight = m / roughness;
    problem.fit.regularization.as_mut().unwrap().weight = Some(weight);
    let run = fit(&problem, Overrides { starts: Some(1), ..Overrides::default() }, &|_| {}).expect("fits");
    let u = &run.estimate.uncertainty;
    let count = u.parameters.iter().zip(&truth).filter(|(p, t)| p.ci95[0] <= **t && **t <= p.ci95[1]).count();
    assert!(count >= 34, "{count} of 40 inside at weight {weight:.4e}");
    // And the evidence does not call for a tenfold smaller weight there: no warning.
    assert!(!u.warnings.iter().any(|w| w.contains("evidence")), "{:?}", u.warnings);
    eprintln!("ex3-field at the truth's weight {weight:.4e}: {count} of 40 inside, chi2/n {:.4}", run.estimate.goodness.objective / run.estimate.goodness.n as f64);
}
