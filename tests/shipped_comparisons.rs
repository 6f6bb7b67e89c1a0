//! The shipped comparisons (reports/compare-*/): refitting their problems must rank them as the
//! committed compare.json does, so a change that would make a regenerated comparison prefer a
//! different model fails here instead of silently changing the report's conclusion.

mod common;

use ident::fit::{self, Overrides};
use ident::report;

/// (report folder, its problems in the order of the command in its README.md).
const COMPARISONS: &[(&str, &[&str])] = &[
    ("compare-damper", &["problems/ex1.toml", "problems/compare/ex1-linear.toml"]),
    (
        "compare-nozzle-nodes",
        &["problems/compare/ex3-1node.toml", "problems/ex3-2node.toml", "problems/compare/ex3-10node.toml"],
    ),
];

#[test]
fn regenerated_comparisons_prefer_the_shipped_models() {
    for (folder, problems) in COMPARISONS {
        let path = common::root().join("reports").join(folder).join("compare.json");
        let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let shipped: serde_json::Value = serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let fits: Vec<_> = problems
            .iter()
            .map(|p| {
                let problem = common::load(&common::root().join(p));
                let run = fit::fit(&problem, Overrides::default(), &common::quiet).unwrap_or_else(|e| panic!("{p}: {e}"));
                report::summary::summarise(&problem, &run, "")
            })
            .collect();
        let ranking = report::compare::rank(&fits);
        let preferred = &fits[ranking.preferred].problem;
        assert_eq!(Some(preferred.as_str()), shipped["preferred"].as_str(), "{folder}: the refit prefers {preferred}");
        // The preferred fit is also the only one with white residuals: a second, independent
        // reading of the same conclusion.
        for (i, f) in fits.iter().enumerate() {
            assert_eq!(ranking.white[i], i == ranking.preferred, "{folder}: {} white = {}", f.problem, ranking.white[i]);
        }
    }
}

/// The shipped profile of reports/profile-rlc-r2k/: regenerated, R2k's profile still stays open
/// below (not identifiable from Vc alone) while R1 and L keep closed intervals, as the committed
/// profile.json and its README say.
#[test]
fn the_rlc_profile_still_finds_r2k_not_identifiable() {
    let path = common::root().join("reports/profile-rlc-r2k/profile.json");
    let shipped: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    let problem = common::load(&common::root().join("problems/compare/ex2-r2k.toml"));
    let (_, profiles) = fit::profile(&problem, Overrides::default(), &common::quiet, &common::quiet).unwrap();
    for p in &profiles {
        let committed = shipped["parameters"].as_array().unwrap().iter().find(|q| q["name"] == p.name.as_str()).unwrap();
        assert_eq!(Some(p.identifiable), committed["identifiable"].as_bool(), "{}", p.name);
        assert_eq!(p.identifiable, p.name != "R2k", "{}", p.name);
    }
}
