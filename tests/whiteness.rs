//! The residual whiteness test of the fit report (Ljung-Box, src/report/goodness.rs) end to end:
//! ex4's shipped data were made by the model itself plus white noise, so its residuals at the
//! estimate pass; the same data fitted with the shaft stiffness k fixed 40% off its true value
//! leave the oscillation's mismatch in the residuals, which the test must flag (the fit still
//! ends, with parameters pulled to make up for k). Also in fit.json.

mod common;

use common::{fit_with, root, shipped, Scratch};
use ident::problem::Problem;
use ident::report::summary::summarise;

fn whiteness(problem: &Problem) -> ident::report::Whiteness {
    let run = fit_with(problem, 4);
    let summary = summarise(problem, &run, "test");
    summary.experiments[0].observables[0].whiteness.expect("301 residuals are enough to test")
}

#[test]
fn a_misspecified_model_leaves_correlated_residuals_and_the_report_says_so() {
    let truth = whiteness(&shipped("ex4"));
    assert!(truth.white && truth.p_value > 0.05, "{truth:?}");

    let text = std::fs::read_to_string(root().join("problems/ex4.toml")).expect("ex4.toml")
        .replace("../datasets/ex4_profile.csv", &root().join("datasets/ex4_profile.csv").display().to_string())
        .replace("[[experiments]]", "[[parameters]]\nname = \"k\"\ninitial = 0.3\nestimate = false\n\n[[experiments]]");
    let scratch = Scratch::new("whiteness");
    let wrong = scratch.problem("ex4_wrong_k.toml", &text);
    let w = whiteness(&wrong);
    // 40% off a stiffness that sets the mechanical resonance: far beyond the noise.
    assert!(!w.white && w.p_value < 1e-6, "{w:?}");

    let out = scratch.path("report");
    let run = fit_with(&wrong, 4);
    ident::report::write_fit(&summarise(&wrong, &run, "test"), &out).expect("report");
    let json: serde_json::Value = serde_json::from_str(&scratch.read("report/fit.json")).expect("fit.json");
    let o = &json["experiments"][0]["observables"][0]["whiteness"];
    assert_eq!(o["white"], false, "{o}");
    assert!(o["p_value"].as_f64().is_some_and(|p| p < 1e-6) && o["lags"] == 20, "{o}");
    assert!(scratch.read("report/report.md").contains("Ljung-Box"));
}
