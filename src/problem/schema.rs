//! The problem file as written (SPEC.md, "Problem file (TOML)"): serde structs that mirror the
//! TOML one to one. Every table denies unknown keys, so a misspelt key is an error with its line
//! and column instead of a silently ignored setting. Values are checked afterwards, in
//! `problem::Problem::from_toml`, where the model is known.

use std::collections::BTreeMap;

use serde::Deserialize;

use super::{GradientKind, Loss, MethodChoice, Scale};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawProblem {
    pub name: String,
    pub title: Option<String>,
    pub model: RawModel,
    #[serde(default)]
    pub parameters: Vec<RawParameter>,
    #[serde(default)]
    pub constraints: Vec<RawConstraint>,
    #[serde(default)]
    pub experiments: Vec<RawExperiment>,
    #[serde(default)]
    pub solver: RawSolver,
    #[serde(default)]
    pub fit: RawFit,
    #[serde(default)]
    pub expect: BTreeMap<String, RawExpectation>,
    pub report: Option<RawReport>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawModel {
    pub kind: String,
    /// Strings or integers; anything else is rejected with the option's key.
    #[serde(default)]
    pub options: BTreeMap<String, toml::Value>,
    #[serde(default)]
    pub constants: BTreeMap<String, f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawParameter {
    pub name: String,
    pub initial: Option<f64>,
    pub lower: Option<f64>,
    pub upper: Option<f64>,
    pub scale: Option<Scale>,
    pub estimate: Option<bool>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawConstraint {
    pub expr: String,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawExperiment {
    pub name: String,
    pub data: Option<String>,
    pub times: Option<RawTimes>,
    pub time: Option<String>,
    pub t0: Option<f64>,
    #[serde(default)]
    pub x0: BTreeMap<String, f64>,
    #[serde(default)]
    pub constants: BTreeMap<String, f64>,
    #[serde(default)]
    pub observables: Vec<RawObservable>,
}

/// `times = { start, stop, step }`: a uniform grid for experiments without data.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawTimes {
    pub start: Option<f64>,
    pub stop: f64,
    pub step: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawObservable {
    pub output: String,
    pub column: Option<String>,
    /// A number or the word "estimate": read as a value so that the message for a bad one can
    /// say what is allowed, which an untagged enum cannot.
    pub sigma: toml::Value,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawSolver {
    pub integrator: Option<String>,
    pub rtol: Option<f64>,
    pub atol: Option<f64>,
}

/// Counts are read as TOML integers (i64) and checked for range afterwards, so that `starts = 0`
/// and `starts = -1` get the same message naming the key.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawFit {
    pub loss: Option<Loss>,
    pub huber_delta: Option<f64>,
    pub gradient: Option<GradientKind>,
    pub method: Option<MethodChoice>,
    pub starts: Option<i64>,
    pub seed: Option<i64>,
    pub max_iter: Option<i64>,
    pub warm_up: Option<bool>,
    pub regularization: Option<RawRegularization>,
}

/// `regularization = { kind, weight, groups }`: `weight` a number or "auto", read as a value so
/// that a bad one gets a message naming what is allowed; `groups` pairs [first, last] of names.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawRegularization {
    pub kind: String,
    pub weight: toml::Value,
    pub groups: Option<Vec<Vec<String>>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawExpectation {
    pub value: f64,
    pub rtol: Option<f64>,
    pub atol: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawReport {
    pub out: Option<String>,
}
