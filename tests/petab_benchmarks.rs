//! The shipped problems of the benchmark collection (Hass et al., Bioinformatics 2019;
//! Benchmarking-Initiative/Benchmark-Models-PEtab, under `problems/petab/`): the
//! log-likelihood at the nominal parameters from `ident simulate problem.yaml --json` against
//! AMICI's reference values (AMICI-dev/AMICI, tests/benchmark_models/benchmark_models.yaml),
//! with the tolerances AMICI's own test applies to them (relative and absolute 1e-3).

use std::path::Path;
use std::process::Command;

/// (problem, AMICI's reference llh).
const REFERENCES: &[(&str, f64)] = &[
    // Lin-normal noise whose sigmas are estimated parameters.
    ("Boehm_JProteomeRes2014", -138.22199693517703),
    // Pre-equilibration to the steady state of a dose-0 condition.
    ("Brannmark_JBC2010", -141.889113770537),
    // Log10-normal noise.
    ("Elowitz_Nature2000", 63.20279991419332),
];

#[test]
fn nominal_log_likelihoods_match_amicis_references() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("problems/petab");
    for &(name, reference) in REFERENCES {
        let yaml = root.join(name).join(format!("{name}.yaml"));
        let run = Command::new(env!("CARGO_BIN_EXE_ident")).arg("simulate").arg(&yaml).arg("--json").output().unwrap();
        assert!(run.status.success(), "{name}: {}", String::from_utf8_lossy(&run.stderr));
        let json: serde_json::Value = serde_json::from_slice(&run.stdout).unwrap();
        let llh = json["llh"].as_f64().unwrap();
        assert!((llh - reference).abs() <= 1e-3 + 1e-3 * reference.abs(), "{name}: llh {llh} vs AMICI's {reference}");
    }
}

/// `ident gradcheck --json` on a problem file: (ok, components fd could judge, components).
fn gradcheck(path: &Path) -> (bool, usize, usize, serde_json::Value) {
    let run = Command::new(env!("CARGO_BIN_EXE_ident")).arg("gradcheck").arg(path).arg("--json").output().unwrap();
    let json: serde_json::Value = serde_json::from_slice(&run.stdout)
        .unwrap_or_else(|e| panic!("{}: {e}: {}", path.display(), String::from_utf8_lossy(&run.stderr)));
    assert_eq!(run.status.success(), json["ok"].as_bool().unwrap(), "{}", String::from_utf8_lossy(&run.stderr));
    let n = json["parameters"].as_array().unwrap().len();
    let judged = n - json["fd"]["inconclusive"].as_array().unwrap().len();
    (json["ok"].as_bool().unwrap(), judged, n, json)
}

/// Forward sensitivities, the adjoint and finite differences agree on each shipped problem, at
/// its own tolerances (rtol 1e-8) and at rtol 1e-12, where the finite differences' integration
/// noise is small enough for them to judge most components.
#[test]
fn gradcheck_agrees_on_the_benchmark_problems() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("problems/petab");
    let scratch = std::env::temp_dir().join(format!("ident-petab-gradcheck-{}", std::process::id()));
    std::fs::create_dir_all(&scratch).unwrap();
    for &(name, _) in REFERENCES {
        let yaml = root.join(name).join(format!("{name}.yaml"));
        let (ok, judged, n, json) = gradcheck(&yaml);
        assert!(ok, "{name} at rtol 1e-8: {json}");
        eprintln!("{name}, rtol 1e-8: agree; fd judged {judged} of {n} components");
        let tight = scratch.join(format!("{name}.toml"));
        let text = format!("name = \"{name}-tight\"\n[petab]\nproblem = {:?}\n[solver]\nrtol = 1e-12\natol = 1e-14\n", yaml.to_str().unwrap());
        std::fs::write(&tight, text).unwrap();
        let (ok, judged_tight, n, json) = gradcheck(&tight);
        assert!(ok, "{name} at rtol 1e-12: {json}");
        eprintln!("{name}, rtol 1e-12: agree; fd judged {judged_tight} of {n} components");
        // The finite differences referee at least as many components when their noise is
        // smaller, and not none.
        assert!(judged_tight >= judged && judged_tight > 0, "{name}: {json}");
        // Forward and adjoint, each exact for its own solve, agree to the integration error
        // relative to each component's terms.
        assert!(json["differences"]["forward_adjoint"].as_f64().unwrap() <= json["tolerance"]["exact"].as_f64().unwrap(), "{name}: {json}");
    }
}

/// Twelve more of the collection's problems, shipped under problems/petab/ as well, against
/// AMICI's reference llh (same table, AMICI-dev/AMICI at 3aebbe8). Fiedler_BMCSystBiol2016 starts
/// at rest (its steady state written as initial assignments) under an input pulse that begins
/// with t (k11 exp(-t/tau2) (1 - exp(-t/tau1)), tau2 = 0.02): both integrators stepped over it
/// (llh -52.13) until the starting step took HINIT's cautious branch at rest. Left out:
/// Beer_MolBioSystems2014 (4.3 MB of data; it matches, 58622.91, when read from a checkout of the
/// collection named by IDENT_BENCHMARK_MODELS); the models refused or not evaluated (events, the
/// comp package) and Chen_MSB2009 (500 states: read, but a dense-LU simulation of it runs for
/// minutes).
const COLLECTION: &[(&str, f64)] = &[
    ("Bachmann_MSB2011", 418.40573341425295),
    ("Borghans_BiophysChem1997", 83.3237191357272),
    ("Bruno_JExpBot2016", 46.688176988431806),
    ("Crauste_CellSystems2017", -190.96521897435176),
    ("Fiedler_BMCSystBiol2016", 58.58390161681),
    ("Fujita_SciSignal2010", 53.08377736998929),
    ("Isensee_JCB2018", -3949.375966548649),
    ("Lucarelli_CellSystems2018", -1681.6059879426584),
    ("Schwen_PONE2014", -943.9992988598723),
    ("Sneyd_PNAS2002", 319.79177818768756),
    ("Weber_BMC2015", -296.2017922646865),
    ("Zheng_PNAS2012", 278.33353271001477),
];

/// With IDENT_BENCHMARK_MODELS naming a checkout of the collection, its copies are read instead
/// of the shipped ones, and Beer_MolBioSystems2014 with them.
#[test]
fn more_of_the_collection_matches_amicis_references() {
    let (root, beer) = match std::env::var("IDENT_BENCHMARK_MODELS") {
        Ok(checkout) => (Path::new(&checkout).join("Benchmark-Models"), Some(("Beer_MolBioSystems2014", 58622.9145631413))),
        Err(_) => (Path::new(env!("CARGO_MANIFEST_DIR")).join("problems/petab"), None),
    };
    for &(name, reference) in COLLECTION.iter().chain(beer.iter()) {
        let yaml = root.join(name).join(format!("{name}.yaml"));
        let run = Command::new(env!("CARGO_BIN_EXE_ident")).arg("simulate").arg(&yaml).arg("--json").output().unwrap();
        assert!(run.status.success(), "{name}: {}", String::from_utf8_lossy(&run.stderr));
        let json: serde_json::Value = serde_json::from_slice(&run.stdout).unwrap();
        let llh = json["llh"].as_f64().unwrap();
        eprintln!("{name}: llh {llh} against AMICI's {reference}");
        assert!((llh - reference).abs() <= 1e-3 + 1e-3 * reference.abs(), "{name}: llh {llh} vs AMICI's {reference}");
    }
}

/// The 20-start fit of Boehm_JProteomeRes2014 (seed 1, one thread, its YAML's rtol 1e-8): every
/// start ends near a minimum, none stalls far off (the drawn starts begin up to 1e13 above the
/// optimum in -ln L; before the LM scaled by current column norms and limited a log parameter's
/// step to a decade, five ended between 5e5 and 8e10), and at least one drawn start besides the
/// nominal one (start 0) reaches the collection's best within 0.01. The worst local minimum the
/// starts find is 249.7 (k_phos so small that the outputs barely move and the sigmas absorb the
/// data); 1000 is far above it and far below a stalled start.
#[test]
fn boehms_multistart_fit_has_no_stalled_start() {
    let yaml = Path::new(env!("CARGO_MANIFEST_DIR")).join("problems/petab/Boehm_JProteomeRes2014/Boehm_JProteomeRes2014.yaml");
    let out = std::env::temp_dir().join(format!("ident-boehm-fit-{}", std::process::id()));
    let run = Command::new(env!("CARGO_BIN_EXE_ident"))
        .args(["fit", yaml.to_str().unwrap(), "--starts", "20", "--seed", "1", "--quiet", "--out", out.to_str().unwrap()])
        .env("RAYON_NUM_THREADS", "1")
        .output()
        .unwrap();
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    let json: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(out.join("fit.json")).unwrap()).unwrap();
    let finals: Vec<f64> = json["multistart"]["final_values"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
    let best = -REFERENCES[0].1;
    assert_eq!(finals.len(), 20);
    assert!(finals.iter().all(|&v| v < 1000.0), "{finals:?}");
    assert!((finals[0] - best).abs() <= 0.01, "{finals:?}");
    assert!(finals[1..].iter().any(|&v| v <= best + 0.01), "{finals:?}");
    std::fs::remove_dir_all(&out).ok();
}
