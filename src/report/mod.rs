//! The fit report (SPEC.md "fit.json", "The report (report.md)", "Statistical conventions"):
//! `fit.json` for programs, `report.md` with SVG plots beside it for people (GitHub Markdown, in
//! the manner of MATLAB's `present` and `compare`), and `residuals.csv` with one row per
//! observation.
//!
//! This layer only reads results. [`FitSummary`] is plain data that the estimator's results are
//! copied into; nothing here integrates or fits. Non-finite numbers are allowed wherever a value
//! can be missing (the standard error of a parameter the data do not determine, the final
//! objective of a failed start, a skipped data cell): the report prints them as "n/a" and
//! `fit.json` as `null`, never as `NaN`.

pub mod bootstrap;
mod fit_json;
pub mod goodness;
mod markdown;
pub mod compare;
pub mod design;
pub mod numbers;
pub mod profile;
mod plots;
mod residuals_csv;
pub mod summary;
pub mod stiffness;
pub mod table;

use std::path::{Path, PathBuf};

use serde::Serialize;

pub use goodness::{fit_percent, ljung_box, rmse, Whiteness};

/// Errors in writing a report.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    #[error("cannot write '{path}': {source}")]
    Io { path: PathBuf, source: std::io::Error },
    #[error("cannot draw the plot '{file}': {message}")]
    Plot { file: String, message: String },
    #[error("cannot write the residual table '{path}': {message}")]
    Table { path: PathBuf, message: String },
    #[error("cannot encode fit.json: {0}")]
    Json(#[from] serde_json::Error),
    #[error("the fit summary is inconsistent: {0}")]
    Inconsistent(String),
    #[error("cannot format the report: {0}")]
    Format(#[from] std::fmt::Error),
}

/// Everything the report shows about one fit.
#[derive(Debug, Clone, Default, Serialize)]
pub struct FitSummary {
    /// The problem's `name` (file names, `fit.json`).
    pub problem: String,
    /// The problem's `title` (the report's heading).
    pub title: String,
    /// The built-in model kind.
    pub model: String,
    pub ident_version: String,
    /// The command line that reproduces the report.
    pub command: String,
    /// Unit of the time axis, for the plots' labels (e.g. "s").
    pub time_unit: String,
    /// State names, in the model's order.
    pub states: Vec<String>,
    /// The model's structural options as written (name, value).
    pub options: Vec<(String, String)>,
    pub estimated: Vec<ParameterRow>,
    pub fixed: Vec<FixedParameter>,
    /// Noise levels estimated by maximum likelihood, one per output with sigma = "estimate"; named
    /// "sigma.<output>" and listed in `fit.json` after the model parameters (SPEC.md).
    pub noise: Vec<ParameterRow>,
    /// Correlation matrix of the estimates: rows and columns in the order of `estimated`, then
    /// `noise` (it may stop after `estimated`). Empty when the covariance is not available.
    pub correlation: Vec<Vec<f64>>,
    /// Condition number of the Fisher information (or of J^T J) the covariance comes from.
    pub condition_number: f64,
    pub warnings: Vec<String>,
    /// Which covariance the standard errors use, and how it was computed (SPEC.md: required for
    /// l1 and huber).
    pub covariance_note: String,
    pub constraints: Vec<ConstraintRow>,
    pub experiments: Vec<ExperimentFit>,
    /// Stiffness at t0, one row per experiment, in the order of `experiments`.
    pub stiffness: Vec<StiffnessRow>,
    pub multistart: MultistartRow,
    pub goodness: Goodness,
    pub integrator: IntegratorRow,
    pub counters: Counters,
    /// "forward" | "adjoint" | "fd".
    pub gradient: String,
    /// The local optimiser, "lm" | "lbfgs", and why it was chosen.
    pub method: String,
    pub method_reason: String,
    /// The regularisation penalty of the fit, when the problem has one.
    pub regularization: Option<RegularizationRow>,
    /// True values of estimated parameters, from the problem's `[expect]` values (the truth a
    /// synthetic dataset was generated from): drawn in the field-profile plots.
    pub truth: Vec<(String, f64)>,
    /// The model's text and measured inputs, when it is written as equations.
    pub equations: Option<EquationsRow>,
    /// The reaction network, the experiments' conditions, the observables and the priors.
    pub design: design::Design,
    /// What an interruption (SIGINT) left unfinished, when one stopped the fit: the report says
    /// it first and `fit.json` has `"interrupted": true`.
    pub interrupted: Option<String>,
    /// The starts a stop request left unfinished (listed in `fit.json`).
    pub unfinished: Vec<usize>,
    /// The starts missing from a partial merge of shards (`ident merge --partial`): the report
    /// says so first and `fit.json` has `"incomplete": true` and `"missing_units"`.
    pub incomplete: Option<Vec<usize>>,
}

/// `[fit] regularization` at the estimate: the penalty beside the data misfit, and how the weight
/// was chosen.
#[derive(Debug, Clone, Default, Serialize)]
pub struct RegularizationRow {
    /// "smoothness" | "ridge".
    pub kind: String,
    pub weight: f64,
    /// Whether the weight was chosen by a rule (`weight = "auto"`).
    pub auto: bool,
    /// The rule, when auto.
    pub rule: String,
    /// Each smoothness group's members, in order (names of `estimated`).
    pub groups: Vec<Vec<String>>,
    pub penalty: f64,
    /// The data misfit alone (chi^2 for l2).
    pub data_misfit: f64,
    /// tr((J'J + w L'L)^-1 J'J).
    pub effective_parameters: f64,
    /// The rule's target for the data misfit and the accepted distance from it (auto only).
    pub target: f64,
    pub tolerance: f64,
    pub bracketed: bool,
    /// (weight, data misfit) of every trial of the search, in the order run.
    pub trials: Vec<(f64, f64)>,
    pub note: Option<String>,
}

/// A model written as equations (SPEC.md: "a fit report of such a model prints its equations").
#[derive(Debug, Clone, Default, Serialize)]
pub struct EquationsRow {
    /// The model file, or empty when the equations stand in the problem file.
    pub file: String,
    pub description: String,
    /// The model as a model file would hold it.
    pub text: String,
    pub inputs: Vec<InputRow>,
}

/// One measured input of one experiment, with its samples.
#[derive(Debug, Clone, Default, Serialize)]
pub struct InputRow {
    pub experiment: String,
    pub input: String,
    /// "linear" | "previous".
    pub interpolation: String,
    pub column: String,
    pub data_file: String,
    pub times: Vec<f64>,
    pub values: Vec<f64>,
}

impl InputRow {
    /// The input at time t as the model sees it: linear between samples, or each sample held
    /// until the next ("previous"); the end values held outside the samples.
    pub fn at(&self, t: f64) -> f64 {
        let (Some(&first), Some(&last)) = (self.times.first(), self.times.last()) else { return f64::NAN };
        if t <= first {
            return self.values[0];
        }
        if t >= last {
            return self.values[self.values.len() - 1];
        }
        // The last sample at or before t.
        let k = self.times.partition_point(|&s| s <= t) - 1;
        if self.interpolation == "previous" || self.times[k] == t {
            return self.values[k];
        }
        let w = (t - self.times[k]) / (self.times[k + 1] - self.times[k]);
        self.values[k] + w * (self.values[k + 1] - self.values[k])
    }
}

/// An estimated parameter (a model parameter, an initial state "x0.<state>" or a noise level
/// "sigma.<output>").
#[derive(Debug, Clone, Default, Serialize)]
pub struct ParameterRow {
    pub name: String,
    pub unit: String,
    /// Start of the first local run.
    pub initial: f64,
    pub estimate: f64,
    /// Standard error in natural units (for a log-scale parameter, the delta-method value
    /// ln(10) p se(log10 p)); NaN when the covariance is not available.
    pub std_error: f64,
    /// Wald interval mapped to natural units (asymmetric for a log-scale parameter).
    pub ci95: (f64, f64),
    /// Bounds in natural units; infinite when absent.
    pub lower: f64,
    pub upper: f64,
    /// The optimiser's scale.
    pub scale: Scale,
    /// Within 1e-6 (relative, in the optimiser's scale) of a bound.
    pub at_bound: bool,
}

/// The scale the optimiser works in for a parameter.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Scale {
    #[default]
    Lin,
    /// log10 of the natural value.
    Log,
}

impl Scale {
    /// The word used in problem files and `fit.json`.
    pub fn name(self) -> &'static str {
        match self {
            Scale::Lin => "lin",
            Scale::Log => "log",
        }
    }
}

#[derive(Debug, Clone, Default, Serialize)]
pub struct FixedParameter {
    pub name: String,
    pub value: f64,
    pub unit: String,
}

/// A linear inequality of the problem at the estimate.
#[derive(Debug, Clone, Default, Serialize)]
pub struct ConstraintRow {
    /// As written in the problem file, e.g. "k2 - 10*k4 >= 0".
    pub expr: String,
    /// The left-hand side at the estimate.
    pub value: f64,
    /// Holds with equality (within the optimiser's tolerance).
    pub active: bool,
}

/// One experiment's data and the fitted model at its sample times.
#[derive(Debug, Clone, Default, Serialize)]
pub struct ExperimentFit {
    pub name: String,
    /// The data file as written in the problem file.
    pub data_file: String,
    /// Rows of the data file.
    pub samples: usize,
    /// Empty or NaN cells of the observed columns, skipped by the fit.
    pub skipped: usize,
    pub t0: f64,
    pub observables: Vec<ObservableFit>,
}

/// One observed output of one experiment. `times`, `data`, `model` and `residuals` have one entry
/// per sample time.
/// A noise level that is a model output, so varies from sample to sample.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SampleSigma {
    pub output: String,
    pub min: f64,
    pub max: f64,
}

#[derive(Debug, Clone, Default, Serialize)]
pub struct ObservableFit {
    /// The model output.
    pub output: String,
    /// The data column it is compared with.
    pub column: String,
    pub unit: String,
    /// The noise standard deviation used (given, or the estimate).
    pub sigma: f64,
    /// sigma = "estimate" in the problem file.
    pub sigma_estimated: bool,
    /// Where sigma is a model output evaluated at each sample (a noise formula): that output's
    /// name and the smallest and largest value it took at the fit (`sigma` is then NaN).
    pub sigma_output: Option<SampleSigma>,
    pub times: Vec<f64>,
    /// Measured values; NaN where the cell was skipped.
    pub data: Vec<f64>,
    /// The fitted model's output.
    pub model: Vec<f64>,
    /// Weighted residuals (model - data) / sigma; NaN where the cell was skipped.
    pub residuals: Vec<f64>,
    /// Root mean square of model - data over the used samples, in data units ([`rmse`]).
    pub rmse: f64,
    /// Normalised fit in percent, as MATLAB's `compare` ([`fit_percent`]).
    pub fit_percent: f64,
    /// The Ljung-Box test of the residuals for autocorrelation ([`ljung_box`]); None for a
    /// series too short to test.
    pub whiteness: Option<Whiteness>,
}

/// Local stiffness of one experiment at t0.
#[derive(Debug, Clone, Default, Serialize)]
pub struct StiffnessRow {
    pub experiment: String,
    /// Eigenvalues (re, im) of the state Jacobian at t0.
    pub eigenvalues_t0: Vec<(f64, f64)>,
    /// max |Re| / min |Re| over the eigenvalues with Re < 0.
    pub ratio: f64,
    pub stiff: bool,
    /// The integrator used.
    pub integrator: String,
    /// Why it was chosen.
    pub reason: String,
}

#[derive(Debug, Clone, Default, Serialize)]
pub struct MultistartRow {
    pub starts: usize,
    pub converged: usize,
    /// Starts whose final objective is within `tolerance` of the best.
    pub best_hits: usize,
    /// Final objective of every start, in start order; NaN for a failed start.
    pub final_values: Vec<f64>,
    /// (start index, reason) of each failed start.
    pub failures: Vec<(usize, String)>,
    /// Relative tolerance on the objective that counts a start as reaching the best.
    pub tolerance: f64,
}

#[derive(Debug, Clone, Default, Serialize)]
pub struct Goodness {
    /// "l2" | "l1" | "huber".
    pub loss: String,
    /// The objective value (SPEC.md "Statistical conventions").
    pub objective: f64,
    pub minus2_log_likelihood: f64,
    /// Data points used.
    pub n_data: usize,
    /// Estimated parameters, noise levels included.
    pub n_params: usize,
    pub aic: f64,
    pub aicc: f64,
    pub bic: f64,
    /// RMSE per output over every experiment that observes it, in data units.
    pub rmse: Vec<(String, f64)>,
    /// A PEtab problem's likelihood figures at the estimate (`objective` is then -ln L - ln prior).
    #[serde(skip)]
    pub petab: Option<crate::objective::likelihood::Likelihood>,
}

/// The integrator and its work, summed over every integration of the fit.
#[derive(Debug, Clone, Default, Serialize)]
pub struct IntegratorRow {
    pub method: String,
    pub rtol: f64,
    pub atol: f64,
    pub rhs_evals: usize,
    pub jac_evals: usize,
    pub steps: usize,
    pub rejected_steps: usize,
    pub factorizations: usize,
}

/// The estimator's work.
#[derive(Debug, Clone, Default, Serialize)]
pub struct Counters {
    pub lm_iterations: usize,
    pub residual_evals: usize,
    pub jacobian_evals: usize,
    /// Wall time of the whole fit, seconds.
    pub wall_s: f64,
    /// The part spent in the warm-up phase, when there was one.
    pub warm_up: Option<WarmUpCounters>,
}

/// The warm-up phase's tolerance and work (part of the totals in [`Counters`] and
/// [`IntegratorRow`]).
#[derive(Debug, Clone, Default, Serialize)]
pub struct WarmUpCounters {
    pub rtol: f64,
    pub atol: f64,
    pub lm_iterations: usize,
    pub residual_evals: usize,
    pub jacobian_evals: usize,
    pub steps: usize,
}

impl FitSummary {
    /// Noise levels and model parameters in the order of the correlation matrix.
    pub(crate) fn all_parameters(&self) -> impl Iterator<Item = &ParameterRow> {
        self.estimated.iter().chain(&self.noise)
    }

    /// Rejects shapes the report cannot show, so that no later step indexes out of range.
    fn check(&self) -> Result<(), ReportError> {
        let inconsistent = |m: String| Err(ReportError::Inconsistent(m));
        for e in &self.experiments {
            for o in &e.observables {
                let n = o.times.len();
                if o.data.len() != n || o.model.len() != n || o.residuals.len() != n {
                    return inconsistent(format!(
                        "experiment '{}', output '{}': {} times, {} data, {} model values, {} residuals",
                        e.name,
                        o.output,
                        n,
                        o.data.len(),
                        o.model.len(),
                        o.residuals.len()
                    ));
                }
            }
        }
        let k = self.correlation.len();
        let named = self.estimated.len() + self.noise.len();
        if k != 0 && k != self.estimated.len() && k != named {
            return inconsistent(format!(
                "the correlation matrix has {k} rows for {} parameters and {} noise levels",
                self.estimated.len(),
                self.noise.len()
            ));
        }
        if let Some(row) = self.correlation.iter().find(|row| row.len() != k) {
            return inconsistent(format!("a correlation row has {} entries, not {k}", row.len()));
        }
        Ok(())
    }
}

/// Writes `fit.json`, `report.md`, its SVG plots and `residuals.csv` into `dir` (created when
/// missing) and returns the files written.
pub fn write_fit(summary: &FitSummary, dir: &Path) -> Result<Vec<PathBuf>, ReportError> {
    summary.check()?;
    create_dir(dir)?;
    let mut written = Vec::new();

    let plots = plots::plan(summary);
    for plot in plots.all() {
        let svg = plots::render(summary, plot)?;
        written.push(write_text(dir, &plot.file, &svg)?);
    }
    written.push(write_text(dir, "report.md", &markdown::render(summary, &plots)?)?);
    written.push(write_text(dir, "fit.json", &fit_json::render(summary)?)?);
    let csv = dir.join("residuals.csv");
    residuals_csv::write(summary, &csv)?;
    written.push(csv);
    Ok(written)
}

/// Creates the output folder `dir` (and its parents), and removes what a killed run left of its
/// temporary files there (see [`write_atomically`]).
fn create_dir(dir: &Path) -> Result<(), ReportError> {
    if dir.exists() && !dir.is_dir() {
        let source = std::io::Error::new(std::io::ErrorKind::NotADirectory, "exists and is not a folder (--out names the output folder)");
        return Err(ReportError::Io { path: dir.to_path_buf(), source });
    }
    std::fs::create_dir_all(dir).map_err(|source| ReportError::Io { path: dir.to_path_buf(), source })?;
    if let Ok(entries) = std::fs::read_dir(dir) {
        for entry in entries.flatten() {
            let name = entry.file_name();
            let name = name.to_string_lossy();
            if name.starts_with('.') && name.contains(TEMPORARY_MARK) {
                let _ = std::fs::remove_file(entry.path());
            }
        }
    }
    Ok(())
}

/// The part of a temporary file's name that says it is one: `.fit.json.ident-tmp.<pid>`.
const TEMPORARY_MARK: &str = ".ident-tmp.";

/// Writes `contents` as `path`, atomically: into a temporary file in the same folder, then
/// renamed over `path`. A rename within one file system replaces the name in one step, so a
/// reader (or a run killed mid-write) sees the previous complete file or the new one, never a
/// truncated one (SPEC.md "Interruption"). No fsync: the guarantee is against a killed process,
/// not a power cut, and syncing every plot would cost more than the fit of a small problem.
///
/// Only a regular file is replaced. A name that is something else (a device such as /dev/null
/// or /dev/full, a named pipe, a terminal) is written in place, as a shell's `>` would: renaming
/// over it would put a file where the device was (as root, /dev/full itself), and a device has
/// no previous version to keep whole. A symbolic link keeps pointing where it did: the file it
/// names is the one replaced.
pub fn write_atomically(path: &Path, contents: &[u8]) -> std::io::Result<()> {
    use std::io::Write as _;
    let target = match std::fs::symlink_metadata(path) {
        Ok(link) if link.file_type().is_symlink() => match std::fs::metadata(path) {
            Ok(_) => std::fs::canonicalize(path)?,
            // A link to nothing yet: the file is created where it points.
            Err(_) => path.to_path_buf(),
        },
        _ => path.to_path_buf(),
    };
    match std::fs::metadata(&target) {
        Ok(meta) if meta.is_dir() => {
            return Err(std::io::Error::new(std::io::ErrorKind::IsADirectory, "is a folder, not a file"));
        }
        Ok(meta) if !meta.is_file() => {
            return std::fs::OpenOptions::new().write(true).open(&target)?.write_all(contents);
        }
        _ => {}
    }
    let path = target.as_path();
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let temporary = path.with_file_name(format!(".{name}{TEMPORARY_MARK}{}", std::process::id()));
    let written = std::fs::write(&temporary, contents).and_then(|()| std::fs::rename(&temporary, path));
    if written.is_err() {
        let _ = std::fs::remove_file(&temporary);
    }
    written
}

fn write_text(dir: &Path, name: &str, text: &str) -> Result<PathBuf, ReportError> {
    let path = dir.join(name);
    write_atomically(&path, text.as_bytes()).map_err(|source| ReportError::Io { path: path.clone(), source })?;
    Ok(path)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// A fit by hand: two experiments that observe two outputs, one skipped data cell, a log-scale
    /// parameter, an estimated noise level, a parameter without a standard error, a constraint
    /// and a failed start.
    pub(crate) fn example() -> FitSummary {
        let times = vec![0.0, 0.5, 1.0, 1.5, 2.0];
        let observable = |output: &str, unit: &str, sigma: f64, data: Vec<f64>, model: Vec<f64>| {
            let residuals: Vec<f64> = model.iter().zip(&data).map(|(m, d)| (m - d) / sigma).collect();
            ObservableFit {
                output: output.into(),
                column: format!("{output}_meas"),
                unit: unit.into(),
                sigma,
                sigma_estimated: output == "i",
                sigma_output: None,
                times: times.clone(),
                rmse: rmse(&data, &model),
                fit_percent: fit_percent(&data, &model),
                whiteness: ljung_box(&residuals),
                data,
                model,
                residuals,
            }
        };
        let step = ExperimentFit {
            name: "step".into(),
            data_file: "../datasets/step.csv".into(),
            samples: 5,
            skipped: 0,
            t0: 0.0,
            observables: vec![
                observable("v", "V", 0.01, vec![0.0, 0.41, 0.62, 0.79, 0.85], vec![0.0, 0.39, 0.63, 0.78, 0.86]),
                observable("i", "A", 0.02, vec![1.0, 0.58, 0.39, 0.2, 0.15], vec![1.0, 0.61, 0.37, 0.22, 0.14]),
            ],
        };
        let ramp = ExperimentFit {
            name: "ramp 2".into(),
            data_file: "../datasets/ramp.csv".into(),
            samples: 5,
            skipped: 1,
            t0: 0.0,
            observables: vec![
                observable("v", "V", 0.01, vec![0.0, 0.1, 0.35, 0.6, 0.9], vec![0.02, 0.12, 0.33, 0.61, 0.88]),
                observable("i", "A", 0.02, vec![0.5, f64::NAN, 0.41, 0.33, 0.3], vec![0.49, 0.45, 0.4, 0.35, 0.29]),
            ],
        };
        let r = ParameterRow {
            name: "R".into(),
            unit: "ohm".into(),
            initial: 800.0,
            estimate: 1003.2,
            std_error: 4.1,
            ci95: (1003.2 - 1.96 * 4.1, 1003.2 + 1.96 * 4.1),
            lower: 10.0,
            upper: 1e4,
            scale: Scale::Lin,
            at_bound: false,
        };
        // Log scale: se(log10 C) = 0.01 gives the interval 10^(log10 C +- 0.0196).
        let c = 1.02e-3;
        let cse = std::f64::consts::LN_10 * c * 0.01;
        let cap = ParameterRow {
            name: "C".into(),
            unit: "F".into(),
            initial: 1e-3,
            estimate: c,
            std_error: cse,
            ci95: (c * 10f64.powf(-0.0196), c * 10f64.powf(0.0196)),
            lower: 1e-6,
            upper: 1.0,
            scale: Scale::Log,
            at_bound: false,
        };
        let x0 = ParameterRow {
            name: "x0.Vc".into(),
            unit: "V".into(),
            initial: 0.1,
            estimate: 0.0,
            std_error: f64::NAN,
            ci95: (f64::NAN, f64::NAN),
            lower: 0.0,
            upper: 5.0,
            scale: Scale::Lin,
            at_bound: true,
        };
        let sigma_i = ParameterRow {
            name: "sigma.i".into(),
            unit: "A".into(),
            initial: 0.05,
            estimate: 0.02,
            std_error: 0.003,
            ci95: (0.0155, 0.0258),
            lower: 0.0,
            upper: f64::INFINITY,
            scale: Scale::Log,
            at_bound: false,
        };
        let n_data = 19;
        let m2ll = -40.5;
        // AIC = -2 ln L + 2k, AICc = AIC + 2k(k+1)/(n-k-1), BIC = -2 ln L + k ln n with k = 4.
        let (aic, bic) = (m2ll + 8.0, m2ll + 4.0 * (n_data as f64).ln());
        let aicc = aic + 40.0 / (n_data as f64 - 5.0);
        FitSummary {
            problem: "rc_two".into(),
            title: "RC circuit: R and C from a step and a ramp".into(),
            model: "rc_circuit".into(),
            ident_version: "0.1.0".into(),
            command: "ident fit problems/rc_two.toml --out reports/rc_two".into(),
            time_unit: "s".into(),
            states: vec!["Vc".into()],
            options: vec![("source".into(), "ideal".into())],
            estimated: vec![r, cap, x0],
            fixed: vec![FixedParameter { name: "V0".into(), value: 1.0, unit: "V".into() }],
            noise: vec![sigma_i],
            correlation: vec![
                vec![1.0, -0.97, f64::NAN, 0.1],
                vec![-0.97, 1.0, f64::NAN, 0.05],
                vec![f64::NAN, f64::NAN, f64::NAN, f64::NAN],
                vec![0.1, 0.05, f64::NAN, 1.0],
            ],
            condition_number: 3.2e7,
            warnings: vec!["x0.Vc is at its lower bound 0".into()],
            covariance_note: "inverse Fisher information at the estimate (Gauss-Newton, l2)".into(),
            constraints: vec![ConstraintRow { expr: "R - 1000*C >= 0".into(), value: 1002.18, active: false }],
            experiments: vec![step, ramp],
            stiffness: vec![
                StiffnessRow {
                    experiment: "step".into(),
                    eigenvalues_t0: vec![(-0.98, 0.0)],
                    ratio: 1.0,
                    stiff: false,
                    integrator: "dopri5".into(),
                    reason: "one eigenvalue: not stiff".into(),
                },
                StiffnessRow {
                    experiment: "ramp 2".into(),
                    eigenvalues_t0: vec![(-0.98, 0.0)],
                    ratio: 1.0,
                    stiff: false,
                    integrator: "dopri5".into(),
                    reason: "one eigenvalue: not stiff".into(),
                },
            ],
            multistart: MultistartRow {
                starts: 5,
                converged: 4,
                best_hits: 2,
                final_values: vec![-40.5, 12.0, f64::NAN, -40.5 + 1e-9, 3.5e3],
                failures: vec![(2, "integration failed at t = 0.7: more than 5000000 steps".into())],
                tolerance: 1e-6,
            },
            goodness: Goodness {
                loss: "l2".into(),
                objective: m2ll,
                minus2_log_likelihood: m2ll,
                n_data,
                n_params: 4,
                aic,
                aicc,
                bic,
                rmse: vec![("v".into(), 0.0151), ("i".into(), 0.0195)],
                petab: None,
            },
            integrator: IntegratorRow {
                method: "dopri5".into(),
                rtol: 1e-8,
                atol: 1e-10,
                rhs_evals: 12_345,
                jac_evals: 0,
                steps: 2_001,
                rejected_steps: 12,
                factorizations: 0,
            },
            counters: Counters {
                lm_iterations: 23,
                residual_evals: 60,
                jacobian_evals: 24,
                wall_s: 0.42,
                warm_up: Some(WarmUpCounters { rtol: 1e-5, atol: 1e-7, lm_iterations: 15, residual_evals: 40, jacobian_evals: 16, steps: 900 }),
            },
            gradient: "forward".into(),
            method: "lm".into(),
            method_reason: "the default".into(),
            regularization: None,
            truth: vec![],
            equations: None,
            design: Default::default(),
            interrupted: None,
            unfinished: vec![],
            incomplete: None,
        }
    }

    /// A small well-formedness check of XML: every tag closes in order, one root element, quoted
    /// attributes, entities that are named or numeric. Enough to catch a broken SVG.
    pub(crate) fn check_xml(text: &str) -> Result<String, String> {
        let mut stack: Vec<String> = Vec::new();
        let mut root: Option<String> = None;
        let mut rest = text.trim_start();
        if rest.starts_with("<?xml") {
            let end = rest.find("?>").ok_or("unterminated XML declaration")?;
            rest = &rest[end + 2..];
        }
        while let Some(open) = rest.find('<') {
            check_entities(&rest[..open])?;
            if !rest[..open].trim().is_empty() && stack.is_empty() {
                return Err(format!("text outside the root: {:?}", &rest[..open]));
            }
            rest = &rest[open..];
            if let Some(body) = rest.strip_prefix("<!--") {
                let end = body.find("-->").ok_or("unterminated comment")?;
                rest = &body[end + 3..];
                continue;
            }
            // The tag ends at the first '>' outside quotes.
            let mut quote = None;
            let mut end = None;
            for (i, ch) in rest.char_indices().skip(1) {
                match (quote, ch) {
                    (None, '"' | '\'') => quote = Some(ch),
                    (Some(q), c) if c == q => quote = None,
                    (None, '>') => {
                        end = Some(i);
                        break;
                    }
                    (None, '<') => return Err("'<' inside a tag".into()),
                    _ => {}
                }
            }
            let end = end.ok_or("unterminated tag")?;
            let tag = &rest[1..end];
            rest = &rest[end + 1..];
            if let Some(name) = tag.strip_prefix('/') {
                let name = name.trim();
                match stack.pop() {
                    Some(open) if open == name => {}
                    other => return Err(format!("</{name}> closes {other:?}")),
                }
            } else {
                let self_closing = tag.ends_with('/');
                let name: String = tag.chars().take_while(|c| !c.is_whitespace() && *c != '/').collect();
                if name.is_empty() {
                    return Err(format!("a tag without a name: <{tag}>"));
                }
                check_entities(tag)?;
                if stack.is_empty() {
                    if root.is_some() {
                        return Err(format!("a second root element <{name}>"));
                    }
                    root = Some(name.clone());
                }
                if !self_closing {
                    stack.push(name);
                }
            }
        }
        if !stack.is_empty() {
            return Err(format!("unclosed elements {stack:?}"));
        }
        if !rest.trim().is_empty() {
            return Err("text after the root element".into());
        }
        root.ok_or_else(|| "no root element".into())
    }

    fn check_entities(text: &str) -> Result<(), String> {
        for (i, _) in text.match_indices('&') {
            let tail = &text[i + 1..];
            let end = tail.find(';').ok_or("an '&' without ';'")?;
            let name = &tail[..end];
            let numeric = name.strip_prefix('#').is_some_and(|n| !n.is_empty());
            let named = ["lt", "gt", "amp", "quot", "apos"].contains(&name);
            if !numeric && !named {
                return Err(format!("unknown entity &{name};"));
            }
        }
        Ok(())
    }

    #[test]
    fn xml_check_catches_broken_documents() {
        assert_eq!(
            check_xml("<?xml version=\"1.0\"?>\n<svg a=\"x>y\"><g><text>a &amp; b</text></g><rect/></svg>"),
            Ok("svg".into())
        );
        assert!(check_xml("<svg><g></svg>").is_err());
        assert!(check_xml("<svg><text>a & b</text></svg>").is_err());
        assert!(check_xml("<svg></svg><svg></svg>").is_err());
        assert!(check_xml("<svg>").is_err());
    }

    fn tempdir(tag: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("ident-report-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        dir
    }

    #[test]
    fn writes_every_file_of_the_contract() {
        let dir = tempdir("all");
        let files = write_fit(&example(), &dir).expect("the example writes");
        let names: Vec<String> =
            files.iter().map(|p| p.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default()).collect();
        for name in ["fit.json", "report.md", "residuals.csv", "waterfall.svg", "histogram_v.svg", "histogram_i.svg"] {
            assert!(names.iter().any(|n| n == name), "{name} missing from {names:?}");
        }
        // 2 experiments x 2 observables x (fit + residuals + autocorrelation) + 2 histograms +
        // the waterfall.
        assert_eq!(names.iter().filter(|n| n.ends_with(".svg")).count(), 15);
        for f in &files {
            assert!(f.is_file(), "{} was not written", f.display());
        }

        // report.md links only SVGs that exist, and every one of them parses.
        let md = std::fs::read_to_string(dir.join("report.md")).expect("report.md");
        let links = markdown::tests::image_links(&md);
        assert_eq!(links.len(), 15, "{links:?}");
        for link in &links {
            let svg = std::fs::read_to_string(dir.join(link)).unwrap_or_else(|e| panic!("{link}: {e}"));
            assert_eq!(check_xml(&svg).as_deref(), Ok("svg"), "{link}");
        }

        // The autocorrelation of step's 5 residuals of v: stems at lags 0..4 and the 99% band
        // 2.576/sqrt(5) = 1.152.
        let acf = std::fs::read_to_string(dir.join("acf_step_v.svg")).expect("acf plot");
        assert!(acf.contains("±1.15"), "the band's label");
        assert_eq!(acf.matches("<circle").count(), 5 + 1);

        // The skipped cell is no point of the fit plot: 4 data points plus the legend's marker.
        let svg = std::fs::read_to_string(dir.join("fit_ramp_2_i.svg")).expect("fit plot of ramp 2, i");
        assert_eq!(svg.matches("<circle").count(), 4 + 1);
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_summary_without_experiments_or_finished_starts_still_writes() {
        let mut s = FitSummary::default();
        s.multistart.final_values = vec![f64::NAN, f64::NAN];
        let dir = tempdir("empty");
        let files = write_fit(&s, &dir).expect("writes");
        // No plot to draw: report.md, fit.json and residuals.csv.
        assert_eq!(files.len(), 3);
        let md = std::fs::read_to_string(dir.join("report.md")).expect("report.md");
        assert!(md.contains("No start finished"));
        let json = std::fs::read_to_string(dir.join("fit.json")).expect("fit.json");
        let v: serde_json::Value = serde_json::from_str(&json).expect("parses");
        assert!(v["multistart"]["final_values"][0].is_null());
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn inconsistent_lengths_are_an_error_not_a_panic() {
        let mut s = example();
        s.experiments[1].observables[0].model.pop();
        let dir = tempdir("bad");
        assert!(matches!(write_fit(&s, &dir), Err(ReportError::Inconsistent(_))));
        let mut s = example();
        s.correlation[0].pop();
        assert!(matches!(write_fit(&s, &dir), Err(ReportError::Inconsistent(_))));
        let _ = std::fs::remove_dir_all(&dir);
    }

    /// A measured input as the model sees it between and beyond its samples.
    #[test]
    fn input_row_interpolates_as_its_kind_says() {
        let row = |kind: &str| InputRow {
            interpolation: kind.into(),
            times: vec![0.0, 1.0, 3.0],
            values: vec![2.0, 4.0, 0.0],
            ..InputRow::default()
        };
        let (linear, held) = (row("linear"), row("previous"));
        assert_eq!([linear.at(-1.0), linear.at(0.5), linear.at(1.0), linear.at(2.0), linear.at(5.0)], [2.0, 3.0, 4.0, 2.0, 0.0]);
        assert_eq!([held.at(-1.0), held.at(0.5), held.at(1.0), held.at(2.999), held.at(3.0)], [2.0, 2.0, 4.0, 4.0, 0.0]);
        assert!(InputRow::default().at(1.0).is_nan());
    }
}
