//! What the report of a PEtab problem describes, read from the shipped benchmark problems:
//! the SBML reactions as equations, the condition table's overrides per experiment, the
//! pre-equilibration, the observables' parameters apart from the conditions, and the
//! observables' transformations. The expected values are read off the problems' own files
//! (the SBML listOfReactions, the condition and observable tables).

use std::path::Path;

use ident::problem::Problem;
use ident::report::design::{describe, Design};

fn design(name: &str) -> Design {
    let yaml = Path::new(env!("CARGO_MANIFEST_DIR")).join("problems/petab").join(name).join(format!("{name}.yaml"));
    let problem = Problem::load(&yaml).unwrap_or_else(|e| panic!("{name}: {e}"));
    describe(&problem)
}

#[test]
fn boehm_reactions_read_as_in_the_sbml_file() {
    let d = design("Boehm_JProteomeRes2014");
    let network = d.network.expect("a reaction network");
    assert_eq!(network.species.len(), 8);
    assert_eq!(network.reactions.len(), 9);
    let equation = |rate: &str| network.reactions.iter().find(|r| r.name == rate).map(|r| r.equation.clone());
    // v1: 2 STAT5A -> pApA; v2: STAT5A + STAT5B -> pApB; v8: nucpApB -> STAT5A + STAT5B.
    assert_eq!(equation("v1_v_0").as_deref(), Some("2 STAT5A -> pApA"));
    assert_eq!(equation("v2_v_1").as_deref(), Some("STAT5A + STAT5B -> pApB"));
    assert_eq!(equation("v8_v_7").as_deref(), Some("nucpApB -> STAT5A + STAT5B"));
    assert!(network.reactions[0].rate.contains("k_phos"), "{:?}", network.reactions[0]);
    // BaF3_Epo is the model's one assignment rule.
    assert_eq!(network.assignments.iter().map(|(n, _)| n.as_str()).collect::<Vec<_>>(), ["BaF3_Epo"]);
    assert_eq!(network.species[0].1, "(207.6 * ratio)", "STAT5A's initial assignment");
    // The noise parameters are set per experiment but read by the observables only.
    assert_eq!(d.observation_parameters.len(), 3, "{:?}", d.observation_parameters);
    assert!(d.observables.iter().all(|o| o.transformation == "lin" && o.distribution == "normal"));
}

#[test]
fn brannmark_conditions_and_pre_equilibration_are_listed_per_experiment() {
    let d = design("Brannmark_JBC2010");
    // Every measurement row names Dose_0 as its pre-equilibration condition.
    assert!(d.conditions.iter().all(|c| c.preequilibration.is_some()), "{:?}", d.conditions);
    let dose = |experiment: &str| {
        let c = d.conditions.iter().find(|c| c.experiment == experiment).unwrap_or_else(|| panic!("no {experiment}: {:?}", d.conditions));
        c.overrides.iter().find(|(n, _)| n == "insulin_dose_1").map(|(_, v)| v.clone())
    };
    // The condition table: Dose_1 (named "1 nM") sets insulin_dose_1 to 0.3, TwoSteps to 1.2.
    assert_eq!(dose("Dose_0+Dose_1").as_deref(), Some("0.3"));
    assert_eq!(dose("Dose_0+TwoSteps").as_deref(), Some("1.2"));
    let pre = d.conditions[0].preequilibration.as_ref().unwrap();
    assert!(pre.iter().any(|(n, v)| n == "insulin_dose_1" && v == "0"), "{pre:?}");
    // The scalings and noise levels of the observables are observation parameters; the insulin
    // inputs are not.
    assert!(d.observation_parameters.iter().any(|n| n == "observableParameter1_IRS1_P_DosR"), "{:?}", d.observation_parameters);
    assert!(d.observation_parameters.iter().any(|n| n == "noiseParameter1_IR1_P"), "{:?}", d.observation_parameters);
    assert!(!d.observation_parameters.iter().any(|n| n.starts_with("insulin")), "{:?}", d.observation_parameters);
    let dosr = d.observables.iter().find(|o| o.output == "IRS1_P_DosR").expect("IRS1_P_DosR");
    assert_eq!(dosr.experiments, 7, "seven dose conditions");
    assert!(dosr.formula.contains("IRSiP") && dosr.formula.contains("observableParameter1_IRS1_P_DosR"), "{}", dosr.formula);
}

#[test]
fn elowitz_observable_is_log10_normal() {
    let d = design("Elowitz_Nature2000");
    let o = &d.observables[0];
    assert_eq!((o.output.as_str(), o.transformation.as_str(), o.distribution.as_str()), ("fluorescence", "log10", "normal"));
    assert!(o.formula.contains("GFP"), "{}", o.formula);
    assert_eq!(o.noise, "noiseParameter1_fluorescence");
    assert!(d.priors.is_empty(), "the problem has no objective priors");
}

/// Boehm's sigmas are noise formulas (`noiseParameter1_<observable>`, mapped per measurement row
/// onto the parameters `sd_<observable>`): the report's experiment table names the noise output
/// and its value at the fit, which must be the fitted `sd_` parameter's estimate.
#[test]
fn boehm_noise_formulas_are_named_with_their_value_at_the_fit() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let out = std::env::temp_dir().join(format!("ident-petab-report-sigma-{}", std::process::id()));
    let status = std::process::Command::new(env!("CARGO_BIN_EXE_ident"))
        .args(["fit", "problems/petab-boehm.toml", "--starts", "1", "--quiet", "--out"])
        .arg(&out)
        .current_dir(root)
        .status()
        .expect("ident runs");
    assert!(status.success());
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    let fit: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(out.join("fit.json")).unwrap()).unwrap();
    for observable in ["pSTAT5A_rel", "pSTAT5B_rel", "rSTAT5A_rel"] {
        let named = format!("(sigma output `sigma_{observable}`, ");
        let at = report.find(&named).unwrap_or_else(|| panic!("{observable}'s noise output is not named:\n{report}"));
        let shown: f64 = report[at + named.len()..].split(')').next().unwrap().parse().expect("one number: the sigma is constant over samples");
        let sd = fit["parameters"].as_array().unwrap().iter().find(|p| p["name"] == format!("sd_{observable}")).expect("the sd parameter");
        let estimate = sd["estimate"].as_f64().unwrap();
        // The report prints three significant digits: half a unit in the third digit.
        assert!((shown - estimate).abs() <= 0.005 * estimate, "{observable}: shown {shown}, estimate {estimate}");
    }
    let _ = std::fs::remove_dir_all(&out);
}
