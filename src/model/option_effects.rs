//! What each structural option of a built-in model adds, removes or changes, derived by building
//! the model with every value of the option and comparing its states, parameters, constants and
//! outputs with those of the defaults, so the description cannot drift from the equations.
//!
//! Integer options (node counts) are set to [`GENERIC_COUNT`] in every build except their own
//! default, and the numbered names that come in a run of that length (`k2_1`, `k2_2`, `k2_3`) are
//! shown as `k2_1..k2_n`. An output present in both builds "changes" when the states and
//! parameters it depends on differ beyond the names the option adds or removes: its dependence
//! is read off the output Jacobian by dual numbers at a state away from equilibrium.

use std::collections::BTreeSet;

use super::{build, Constants, Model, ModelError, ModelInfo, OptionKind, OptionValue, Options, Quantity};

/// The stand-in for n: long enough that a run of numbered names is not an accident.
pub const GENERIC_COUNT: i64 = 3;

/// One value of one option against the defaults.
#[derive(Debug, Clone, PartialEq)]
pub struct OptionEffect {
    /// As written in a problem file: `outer = "radiation"`, or `nodes = n` for an integer.
    pub setting: String,
    /// Per list ("states", "parameters", "constants", "outputs"): what the value adds and removes.
    pub lists: Vec<ListChange>,
    /// Outputs present either way whose dependence on states and parameters the value changes.
    pub changed_outputs: Vec<String>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct ListChange {
    pub list: &'static str,
    pub added: Vec<String>,
    pub removed: Vec<String>,
}

impl OptionEffect {
    /// One line: `adds parameters eps, Fv; changes outputs Ts`, or `no change ...`.
    pub fn describe(&self) -> String {
        let mut parts = Vec::new();
        for c in &self.lists {
            match (c.added.is_empty(), c.removed.is_empty()) {
                (false, true) => parts.push(format!("adds {} {}", c.list, c.added.join(", "))),
                (true, false) => parts.push(format!("removes {} {}", c.list, c.removed.join(", "))),
                (false, false) => parts.push(format!("replaces {} {} by {}", c.list, c.removed.join(", "), c.added.join(", "))),
                (true, true) => {}
            }
        }
        if !self.changed_outputs.is_empty() {
            parts.push(format!("changes outputs {}", self.changed_outputs.join(", ")));
        }
        if parts.is_empty() {
            "changes the equations only (same states, parameters, constants and outputs)".to_string()
        } else {
            parts.join("; ")
        }
    }
}

/// The effect of every non-default value of every option of `kind` (integers: any n).
pub fn option_effects(kind: &str) -> Result<Vec<OptionEffect>, ModelError> {
    let defaults = build(kind, &Options::new(), &Constants::new())?.info().clone();
    let generic = |except: &str| -> Options {
        defaults
            .options
            .iter()
            .filter(|o| o.name != except)
            .filter_map(|o| match o.kind {
                OptionKind::Integer { min } => Some((o.name.to_string(), OptionValue::Integer(GENERIC_COUNT.max(min)))),
                OptionKind::Choice(_) => None,
            })
            .collect()
    };
    let mut effects = Vec::new();
    for spec in &defaults.options {
        let base_options = generic(spec.name);
        let values: Vec<(OptionValue, String)> = match &spec.kind {
            OptionKind::Choice(choices) => choices
                .iter()
                .map(|c| OptionValue::Text(c.to_string()))
                .filter(|v| *v != spec.default)
                .map(|v| (v.clone(), format!("{} = {v}", spec.name)))
                .collect(),
            OptionKind::Integer { min } => vec![(OptionValue::Integer(GENERIC_COUNT.max(*min)), format!("{} = n", spec.name))],
        };
        let base = build(kind, &base_options, &Constants::new())?;
        for (value, setting) in values {
            let mut options = base_options.clone();
            options.insert(spec.name.to_string(), value);
            let variant = build(kind, &options, &Constants::new())?;
            effects.push(compare(base.as_ref(), variant.as_ref(), setting));
        }
    }
    Ok(effects)
}

fn compare(base: &dyn Model, variant: &dyn Model, setting: String) -> OptionEffect {
    let (a, b) = (base.info(), variant.info());
    let lists: Vec<ListChange> = [
        ("states", &a.states, &b.states),
        ("parameters", &a.parameters, &b.parameters),
        ("constants", &a.constants, &b.constants),
        ("outputs", &a.outputs, &b.outputs),
    ]
    .into_iter()
    .map(|(list, before, after)| {
        let (before, after) = (collapse(names(before)), collapse(names(after)));
        ListChange {
            list,
            added: after.iter().filter(|n| !before.contains(n)).cloned().collect(),
            removed: before.iter().filter(|n| !after.contains(n)).cloned().collect(),
        }
    })
    .collect();
    // A dependence on a node of a numbered run counts as one on the run (the last node of n is
    // the first of one), and a dependence on names the option adds or removes is no change of
    // the output: those are listed already.
    let runs: BTreeSet<String> = [&a.states, &a.parameters, &b.states, &b.parameters]
        .into_iter()
        .flat_map(|q| collapse(names(q)))
        .filter_map(|n| n.split_once("..").map(|(first, _)| first.trim_end_matches("_1").to_string()))
        .collect();
    let canonical = |name: &str| -> String {
        match name.rsplit_once('_') {
            Some((stem, k)) if runs.contains(stem) && k.parse::<i64>().is_ok() => format!("{stem}_*"),
            _ => name.to_string(),
        }
    };
    let set = |q: &[Quantity]| -> BTreeSet<String> { q.iter().map(|q| canonical(&q.name)).collect() };
    let moved: BTreeSet<String> = [(&a.states, &b.states), (&a.parameters, &b.parameters)]
        .into_iter()
        .flat_map(|(x, y)| set(x).symmetric_difference(&set(y)).cloned().collect::<Vec<_>>())
        .collect();
    let (da, db) = (dependencies(base), dependencies(variant));
    let changed_outputs = a
        .outputs
        .iter()
        .enumerate()
        .filter_map(|(i, q)| {
            let j = b.outputs.iter().position(|r| r.name == q.name)?;
            let keep = |s: &BTreeSet<String>| s.iter().map(|n| canonical(n)).filter(|n| !moved.contains(n)).collect::<BTreeSet<_>>();
            (keep(&da[i]) != keep(&db[j])).then(|| q.name.clone())
        })
        .collect();
    OptionEffect { setting, lists, changed_outputs }
}

fn names(q: &[Quantity]) -> Vec<String> {
    q.iter().map(|q| q.name.clone()).collect()
}

/// `x_1, x_2, x_3` (a run of [`GENERIC_COUNT`] numbered names from 1) as `x_1..x_n`.
fn collapse(names: Vec<String>) -> Vec<String> {
    let numbered = |name: &str| -> Option<(String, i64)> {
        let (stem, k) = name.rsplit_once('_')?;
        Some((stem.to_string(), k.parse().ok()?))
    };
    let mut out: Vec<String> = Vec::new();
    for name in &names {
        match numbered(name) {
            Some((stem, k)) if (1..=GENERIC_COUNT).all(|i| names.contains(&format!("{stem}_{i}"))) => {
                if k == 1 {
                    out.push(format!("{stem}_1..{stem}_n"));
                }
            }
            _ => out.push(name.clone()),
        }
    }
    out
}

/// For each output beyond the states, the states and parameters it depends on, by one
/// `outputs_jvp` per unit direction at the default parameters and a state spread away from the
/// defaults (at the defaults every temperature of a wall is equal and many flows vanish with
/// their derivatives).
fn dependencies(model: &dyn Model) -> Vec<BTreeSet<String>> {
    let info: &ModelInfo = model.info();
    let (n, np, no) = (info.n_states(), info.n_parameters(), info.n_outputs());
    let x: Vec<f64> = info.default_x0().iter().enumerate().map(|(i, v)| v * (1.0 + 0.1 * (i + 1) as f64) + 0.01 * (i + 1) as f64).collect();
    let p = info.default_parameters();
    let (mut y, mut dy) = (vec![0.0; no], vec![0.0; no]);
    let mut deps = vec![BTreeSet::new(); info.outputs.len()];
    for k in 0..n + np {
        let (mut vx, mut vp) = (vec![0.0; n], vec![0.0; np]);
        let name = if k < n {
            vx[k] = 1.0;
            &info.states[k].name
        } else {
            vp[k - n] = 1.0;
            &info.parameters[k - n].name
        };
        model.outputs_jvp(0.5, &x, &p, &vx, &vp, &mut y, &mut dy);
        for (j, d) in deps.iter_mut().enumerate() {
            if dy[n + j] != 0.0 {
                d.insert(name.clone());
            }
        }
    }
    deps
}

#[cfg(test)]
mod tests {
    use super::*;

    fn effect<'a>(effects: &'a [OptionEffect], setting: &str) -> &'a OptionEffect {
        effects.iter().find(|e| e.setting == setting).unwrap_or_else(|| panic!("no {setting} in {effects:?}"))
    }

    /// MODELS.md's nozzle: radiation adds the emissivity, the view factor and the Stefan-Boltzmann
    /// constant and makes Ts the root of the radiation balance (it depends on the wall then, on
    /// nothing but To before); per-cell conductivities replace k2 and k4; nodes multiply the
    /// capacitive states.
    #[test]
    fn nozzle_options_say_what_they_add_and_change() {
        let effects = option_effects("nozzle").expect("builds");
        let radiation = effect(&effects, "outer = \"radiation\"");
        assert_eq!(radiation.describe(), "adds parameters eps, Fv; adds constants sigma_SB; changes outputs Ts");
        let per_cell = effect(&effects, "conductivity = \"per_cell\"");
        assert_eq!(per_cell.describe(), "replaces parameters k2, k4 by k2_1..k2_n, k4_1..k4_n");
        let nodes = effect(&effects, "nodes = n");
        assert_eq!(nodes.describe(), "replaces states T2_1, T4_1 by T2_1..T2_n, T4_1..T4_n");
    }

    #[test]
    fn numbered_runs_collapse_only_when_complete() {
        let v = |s: &[&str]| s.iter().map(|x| x.to_string()).collect::<Vec<_>>();
        assert_eq!(collapse(v(&["a", "k_1", "k_2", "k_3", "b_1"])), v(&["a", "k_1..k_n", "b_1"]));
        assert_eq!(collapse(v(&["k_1", "k_3"])), v(&["k_1", "k_3"]));
    }

    #[test]
    fn every_model_describes_its_options() {
        for kind in super::super::KINDS {
            let effects = option_effects(kind).expect("builds");
            for e in effects {
                assert!(!e.describe().is_empty(), "{kind} {}", e.setting);
            }
        }
    }
}
