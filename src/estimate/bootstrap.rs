//! Parametric bootstrap (Efron & Tibshirani 1993, "An Introduction to the Bootstrap", ch. 6 and
//! 13): datasets simulated at the estimate with the fitted noise model, each refitted; the spread
//! of the refits is the estimate's sampling distribution without the linearisation the Wald
//! intervals rest on.
//!
//! What it needs from the fit: the residual model, the estimator's configuration and the
//! estimate. A bootstrap dataset is data* = y(p_hat) + e*, so its weighted residuals are
//! r*(p) = (y(p) - data*)/sigma = r(p) + (data - data*)/sigma = r(p) - r(p_hat) - e*/sigma:
//! the original residual model shifted by a constant per residual ([`Resampled`]). The
//! Jacobian is unchanged, and nothing here needs to know the model is an ODE.
//!
//! Noise: Gaussian for l2 and huber (huber guards against outliers the bootstrap does not
//! simulate), Laplace for l1 (its sigma is the Laplace scale, SPEC.md); of scale 1 in weighted
//! units for a fixed sigma, and of the estimated scale for a group whose sigma is estimated
//! (those residuals are raw, sigma 1).
//!
//! Reproducibility: every run's noise is drawn before any refit, in run order, from one
//! generator seeded by `seed`, so run i's noise depends on the seed and i only; each refit
//! depends only on its noise. A refit is the bootstrap's unit of work ([`BootstrapPlan`]):
//! any subset of the runs, in any process and with any number of threads, gives the same
//! refits, and [`from_units`] the same summary from them.

use nalgebra::DVector;
use rand::rngs::StdRng;
use rand::SeedableRng;
use rand_distr::{Distribution, Exp1, StandardNormal};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::{
    estimate_at_weight, Estimate, EstimationConfig, EstimationError, Evaluation, EvaluationError, Loss, ResidualModel,
};

/// The two-sided 95% normal quantile, for the coverage band.
const Z95: f64 = 1.959_963_984_540_054;
/// The Wald intervals' nominal coverage.
pub const NOMINAL: f64 = 0.95;

/// How many datasets, from which seed, and how many starts per refit.
#[derive(Debug, Clone, Copy)]
pub struct Settings {
    pub runs: usize,
    pub seed: u64,
    /// Local runs per refit: the first from the estimate (the refit's minimum is next to it),
    /// the others from the multistart design.
    pub starts: usize,
}

impl Settings {
    /// `runs` datasets from `seed`, one start per refit.
    pub fn new(runs: usize, seed: u64) -> Result<Settings, EstimationError> {
        if runs < 2 {
            return Err(EstimationError::Invalid(format!("the bootstrap needs at least 2 runs, got {runs}")));
        }
        Ok(Settings { runs, seed, starts: 1 })
    }

    pub fn with_starts(self, starts: usize) -> Result<Settings, EstimationError> {
        if starts == 0 {
            return Err(EstimationError::Invalid("a refit needs at least one start".into()));
        }
        Ok(Settings { starts, ..self })
    }
}

/// The noise model datasets are drawn from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Noise {
    Gaussian,
    Laplace,
}

impl Noise {
    pub fn of(loss: Loss) -> Noise {
        if loss.is_laplace() {
            Noise::Laplace
        } else {
            Noise::Gaussian
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Noise::Gaussian => "Gaussian",
            Noise::Laplace => "Laplace",
        }
    }

    /// A draw of unit scale: standard normal, or Laplace of scale 1 as the difference of two
    /// unit exponentials.
    fn sample(self, rng: &mut StdRng) -> f64 {
        match self {
            Noise::Gaussian => StandardNormal.sample(rng),
            Noise::Laplace => {
                let a: f64 = Exp1.sample(rng);
                let b: f64 = Exp1.sample(rng);
                a - b
            }
        }
    }
}

/// One successful refit.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Refit {
    /// Natural units.
    pub p: Vec<f64>,
    /// Optimiser's scale.
    pub theta: Vec<f64>,
    /// The refit's own 95% Wald intervals, natural units (infinite where a standard error is).
    #[serde(with = "super::serde_floats::pairs")]
    pub ci95: Vec<[f64; 2]>,
    /// The refit's estimated noise levels (one per group whose sigma is estimated) and their
    /// Wald intervals.
    pub noise: Vec<f64>,
    #[serde(with = "super::serde_floats::pairs")]
    pub noise_ci95: Vec<[f64; 2]>,
    pub converged: bool,
}

/// The bootstrap figures of one estimated parameter.
#[derive(Debug, Clone)]
pub struct BootParameter {
    pub name: String,
    /// The fit's estimate (the value the datasets were generated at), its standard error and
    /// Wald interval, natural units.
    pub estimate: f64,
    pub std_error: f64,
    pub ci95: [f64; 2],
    pub mean: f64,
    /// mean - estimate.
    pub bias: f64,
    /// Sample standard deviation (n - 1) of the refits, natural units.
    pub sd: f64,
    /// The 2.5 and 97.5 percentiles of the refits.
    pub percentile95: [f64; 2],
    /// The fraction of refits whose Wald ci95 holds `estimate`.
    pub coverage: f64,
    /// An estimated noise level ("sigma.<output>"), listed after the model parameters and left
    /// out of the pooled coverage and the correlation.
    pub noise: bool,
}

/// The fraction of refits whose Wald interval holds the generating value, pooled over the
/// parameters, against the binomial band of the nominal 95%.
#[derive(Debug, Clone, Copy)]
pub struct Coverage {
    pub fraction: f64,
    /// Binomial standard error of `fraction`, sqrt(f (1 - f) / trials). The trials of one refit
    /// share its dataset, so for correlated parameters this understates the true spread.
    pub std_error: f64,
    /// refits x parameters.
    pub trials: usize,
    /// 0.95 +- 1.96 sqrt(0.95 0.05 / trials): where the fraction falls 95% of the time when the
    /// intervals have their nominal coverage.
    pub band: [f64; 2],
}

impl Coverage {
    pub fn inside_band(&self) -> bool {
        self.fraction >= self.band[0] && self.fraction <= self.band[1]
    }
}

#[derive(Debug, Clone)]
pub struct Bootstrap {
    pub settings: Settings,
    pub noise: Noise,
    /// Refits that ended (successful or failed).
    pub finished: usize,
    pub failed: usize,
    /// (run, reason) of each failed refit.
    pub failures: Vec<(usize, String)>,
    /// (run, refit) of each successful one, in run order.
    pub refits: Vec<(usize, Refit)>,
    /// The model parameters, then the estimated noise levels.
    pub parameters: Vec<BootParameter>,
    /// Correlation of the refits' model-parameter estimates in the optimiser's scale (as the Wald correlation).
    pub correlation: Vec<Vec<f64>>,
    pub coverage: Coverage,
    /// Whether an interruption stopped the runs before all had ended.
    pub interrupted: bool,
    /// The runs missing from a partial merge of shards, when it is one.
    pub incomplete: Option<Vec<usize>>,
}

/// The residual model of a bootstrap dataset: the fitted model's residuals plus a constant
/// shift per residual (see the module documentation), with a warm-up twin shifted alike.
pub struct Resampled<'a> {
    model: &'a dyn ResidualModel,
    shift: Vec<f64>,
    twin: Option<Box<Resampled<'a>>>,
}

impl<'a> Resampled<'a> {
    pub fn new(model: &'a dyn ResidualModel, shift: Vec<f64>) -> Resampled<'a> {
        let twin = model.warm_up().map(|t| Box::new(Resampled { model: t, shift: shift.clone(), twin: None }));
        Resampled { model, shift, twin }
    }
}

impl ResidualModel for Resampled<'_> {
    fn n_params(&self) -> usize {
        self.model.n_params()
    }

    fn n_residuals(&self) -> usize {
        self.model.n_residuals()
    }

    fn evaluate(&self, p: &[f64], jacobian: bool) -> Result<Evaluation, EvaluationError> {
        let mut e = self.model.evaluate(p, jacobian)?;
        e.residuals += DVector::from_column_slice(&self.shift);
        Ok(e)
    }

    fn jacobian_with_residuals(&self) -> bool {
        self.model.jacobian_with_residuals()
    }

    fn warm_up(&self) -> Option<&dyn ResidualModel> {
        self.twin.as_deref().map(|t| t as &dyn ResidualModel)
    }

    fn transposed_product(
        &self,
        p: &[f64],
        weights: &mut dyn FnMut(&[f64]) -> Vec<f64>,
    ) -> Option<Result<(DVector<f64>, DVector<f64>), EvaluationError>> {
        let shift = &self.shift;
        // J^T w is linear in w, and J is the fitted model's: only the weights must see the
        // shifted residuals.
        let mut shifted = |r: &[f64]| {
            let r: Vec<f64> = r.iter().zip(shift).map(|(a, b)| a + b).collect();
            weights(&r)
        };
        self.model
            .transposed_product(p, &mut shifted)
            .map(|result| result.map(|(r, g)| (r + DVector::from_column_slice(shift), g)))
    }
}

/// The noise scale of each residual in the model's units: 1 for a fixed sigma (the residuals
/// are weighted), the estimated scale of its group otherwise.
fn residual_scales(config: &EstimationConfig, fit: &Estimate, n: usize) -> Vec<f64> {
    match &config.noise {
        Some(g) => g.group_of.iter().map(|&k| if g.estimate[k] { fit.best.noise_scales[k] } else { 1.0 }).collect(),
        None => vec![1.0; n],
    }
}

/// The `runs` noise vectors, drawn in run order from one generator.
fn draws(noise: Noise, scales: &[f64], runs: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = StdRng::seed_from_u64(seed);
    (0..runs).map(|_| scales.iter().map(|s| s * noise.sample(&mut rng)).collect()).collect()
}

/// How one bootstrap run ended: the unit's result.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub enum RefitOutcome {
    Done(Refit),
    Failed(String),
}

/// What every refit of a bootstrap shares: the residuals at the estimate, every run's noise and
/// the refits' configuration.
pub struct BootstrapPlan {
    settings: Settings,
    r0: Vec<f64>,
    noises: Vec<Vec<f64>>,
    refit_config: EstimationConfig,
}

impl BootstrapPlan {
    /// The plan of the bootstrap of `fit` (an estimate of `model` with `config`).
    pub fn new(model: &dyn ResidualModel, config: &EstimationConfig, fit: &Estimate, settings: Settings) -> Result<BootstrapPlan, EstimationError> {
        let noise = Noise::of(config.loss);
        let at_estimate = model.evaluate(&fit.best.p, false).map_err(|e| EstimationError::Final(e.message))?;
        let r0 = at_estimate.residuals.as_slice().to_vec();
        let scales = residual_scales(config, fit, r0.len());
        let noises = draws(noise, &scales, settings.runs, settings.seed);
        let mut refit_config = config.clone();
        refit_config.starts = settings.starts;
        // The warm-up phase leads a start from afar into the neighbourhood of a minimum; a refit
        // starts there already, where the twin would only add integrator steps.
        refit_config.warm_up = false;
        for (q, &p) in refit_config.parameters.iter_mut().zip(&fit.best.p) {
            q.initial = p.clamp(q.lower, q.upper);
        }
        // The refits of a regularised fit use the weight the fit used (chosen, when by a rule).
        if let (Some(r), Some(outcome)) = (&config.regularization, &fit.regularization) {
            refit_config.regularization = Some(r.with_weight(outcome.weight).map_err(|e| EstimationError::Invalid(e.to_string()))?);
        }
        refit_config.weight_rule = None;
        Ok(BootstrapPlan { settings, r0, noises, refit_config })
    }

    /// Run `run`'s refit; None when a stop request stopped it.
    pub fn run_unit(&self, model: &dyn ResidualModel, run: usize) -> Option<RefitOutcome> {
        let shift: Vec<f64> = self.r0.iter().zip(&self.noises[run]).map(|(r, e)| -r - e).collect();
        let resampled = Resampled::new(model, shift);
        match estimate_at_weight(&resampled, &self.refit_config, &|_| {}) {
            Ok(est) if est.multistart.interrupted => None,
            Ok(est) => Some(RefitOutcome::Done(Refit {
                ci95: est.uncertainty.parameters.iter().map(|u| u.ci95).collect(),
                noise: est.noise.iter().map(|n| n.scale).collect(),
                noise_ci95: est.noise.iter().map(|n| noise_ci95(n.scale, n.std_error)).collect(),
                converged: est.best.converged,
                p: est.best.p,
                theta: est.best.theta,
            })),
            Err(_) if crate::interrupt::requested() => None,
            Err(e) => Some(RefitOutcome::Failed(e.to_string())),
        }
    }

    /// The runs `indices` in parallel (`progress`: the number ended so far); those a stop
    /// request kept from beginning or stopped are absent.
    pub fn run_units(&self, model: &dyn ResidualModel, indices: &[usize], progress: &(dyn Fn(usize) + Sync)) -> Vec<(usize, RefitOutcome)> {
        let done = std::sync::atomic::AtomicUsize::new(0);
        let outcomes: Vec<Option<(usize, RefitOutcome)>> = indices
            .par_iter()
            .map(|&run| {
                if crate::interrupt::requested() {
                    return None;
                }
                let outcome = self.run_unit(model, run)?;
                progress(done.fetch_add(1, std::sync::atomic::Ordering::SeqCst) + 1);
                Some((run, outcome))
            })
            .collect();
        outcomes.into_iter().flatten().collect()
    }

    pub fn settings(&self) -> Settings {
        self.settings
    }
}

/// The parametric bootstrap of `fit` (an estimate of `model` with `config`); `progress` is
/// called with the number of refits that ended.
pub fn bootstrap(
    model: &dyn ResidualModel,
    config: &EstimationConfig,
    fit: &Estimate,
    settings: Settings,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Bootstrap, EstimationError> {
    let plan = BootstrapPlan::new(model, config, fit, settings)?;
    let all: Vec<usize> = (0..settings.runs).collect();
    let outcomes = plan.run_units(model, &all, progress);
    Ok(from_units(config, fit, settings, outcomes))
}

/// The bootstrap's summary from its units' outcomes (any order; the runs missing from them,
/// stopped or not begun, make it interrupted).
pub fn from_units(config: &EstimationConfig, fit: &Estimate, settings: Settings, mut outcomes: Vec<(usize, RefitOutcome)>) -> Bootstrap {
    outcomes.sort_by_key(|o| o.0);
    let interrupted = outcomes.len() < settings.runs;
    let mut refits = Vec::new();
    let mut failures = Vec::new();
    for (run, o) in outcomes {
        match o {
            RefitOutcome::Done(r) => refits.push((run, r)),
            RefitOutcome::Failed(m) => failures.push((run, m)),
        }
    }
    let parameters = summarise(fit, &refits);
    let coverage = coverage(&parameters, refits.len());
    let thetas: Vec<&[f64]> = refits.iter().map(|(_, r)| r.theta.as_slice()).collect();
    Bootstrap {
        settings,
        noise: Noise::of(config.loss),
        finished: refits.len() + failures.len(),
        failed: failures.len(),
        failures,
        correlation: correlation(&thetas, fit.best.theta.len()),
        refits,
        parameters,
        coverage,
        interrupted,
        incomplete: None,
    }
}

/// The Wald interval of a noise level, as the fit report gives it (clipped at 0).
fn noise_ci95(scale: f64, std_error: f64) -> [f64; 2] {
    [(scale - Z95 * std_error).max(0.0), scale + Z95 * std_error]
}

fn summarise(fit: &Estimate, refits: &[(usize, Refit)]) -> Vec<BootParameter> {
    let parameters = fit.uncertainty.parameters.iter().map(|u| (u.name.clone(), u.estimate, u.std_error, u.ci95));
    let noise = fit.noise.iter().map(|n| (n.name.clone(), n.scale, n.std_error, noise_ci95(n.scale, n.std_error)));
    let n_params = fit.uncertainty.parameters.len();
    parameters
        .chain(noise)
        .enumerate()
        .map(|(k, (name, estimate, std_error, ci95))| {
            let is_noise = k >= n_params;
            let value = |r: &Refit| if is_noise { r.noise[k - n_params] } else { r.p[k] };
            let interval = |r: &Refit| if is_noise { r.noise_ci95[k - n_params] } else { r.ci95[k] };
            let mut values: Vec<f64> = refits.iter().map(|(_, r)| value(r)).collect();
            let (mean, sd) = mean_sd(&values);
            values.sort_by(f64::total_cmp);
            let held = refits.iter().filter(|(_, r)| holds(interval(r), estimate)).count();
            BootParameter {
                name,
                estimate,
                std_error,
                ci95,
                mean,
                bias: mean - estimate,
                sd,
                percentile95: [percentile(&values, 0.025), percentile(&values, 0.975)],
                coverage: if refits.is_empty() { f64::NAN } else { held as f64 / refits.len() as f64 },
                noise: is_noise,
            }
        })
        .collect()
}

/// Whether a Wald interval holds `value`; an interval that could not be computed (a refit whose
/// standard error is undetermined) holds nothing, which can only lower the coverage.
fn holds(ci: [f64; 2], value: f64) -> bool {
    ci[0] <= value && value <= ci[1]
}

fn coverage(all: &[BootParameter], refits: usize) -> Coverage {
    let parameters: Vec<&BootParameter> = all.iter().filter(|p| !p.noise).collect();
    let trials = refits * parameters.len();
    let m = trials as f64;
    let fraction = if trials == 0 { f64::NAN } else { parameters.iter().map(|p| p.coverage).sum::<f64>() / parameters.len() as f64 };
    let half = Z95 * (NOMINAL * (1.0 - NOMINAL) / m).sqrt();
    Coverage {
        fraction,
        std_error: (fraction * (1.0 - fraction) / m).sqrt(),
        trials,
        band: [NOMINAL - half, (NOMINAL + half).min(1.0)],
    }
}

/// Mean and sample standard deviation (n - 1); NaN below two values.
pub fn mean_sd(values: &[f64]) -> (f64, f64) {
    let n = values.len() as f64;
    if values.len() < 2 {
        return (values.first().copied().unwrap_or(f64::NAN), f64::NAN);
    }
    let mean = values.iter().sum::<f64>() / n;
    let var = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0);
    (mean, var.sqrt())
}

/// The q-quantile of sorted `values`, linear between order statistics (Hyndman & Fan 1996,
/// type 7, R's and numpy's default); NaN for no values.
pub fn percentile(sorted: &[f64], q: f64) -> f64 {
    match sorted.len() {
        0 => f64::NAN,
        1 => sorted[0],
        n => {
            let h = (n - 1) as f64 * q;
            let lo = h.floor() as usize;
            let hi = (lo + 1).min(n - 1);
            sorted[lo] + (h - lo as f64) * (sorted[hi] - sorted[lo])
        }
    }
}

/// The correlation matrix of the rows of `samples` (each of `k` values); NaN where a column
/// does not vary.
fn correlation(samples: &[&[f64]], k: usize) -> Vec<Vec<f64>> {
    let column = |j: usize| -> Vec<f64> { samples.iter().map(|s| s[j]).collect() };
    let stats: Vec<(f64, f64)> = (0..k).map(|j| mean_sd(&column(j))).collect();
    let n = samples.len() as f64;
    (0..k)
        .map(|a| {
            (0..k)
                .map(|b| {
                    if a == b && stats[a].1 > 0.0 {
                        return 1.0;
                    }
                    let cov = samples.iter().map(|s| (s[a] - stats[a].0) * (s[b] - stats[b].0)).sum::<f64>() / (n - 1.0);
                    cov / (stats[a].1 * stats[b].1)
                })
                .collect()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::estimate::{self, ParameterSpace, Scale};
    use nalgebra::DMatrix;

    /// y = a + b t on 40 points with sigma 1: linear in its parameters, so the estimates are
    /// exactly Gaussian with the Wald covariance and the Wald intervals cover exactly 95%.
    struct Line {
        data: Vec<f64>,
    }

    fn t(i: usize) -> f64 {
        i as f64 / 4.0
    }

    impl ResidualModel for Line {
        fn n_params(&self) -> usize {
            2
        }
        fn n_residuals(&self) -> usize {
            self.data.len()
        }
        fn evaluate(&self, p: &[f64], jacobian: bool) -> Result<Evaluation, EvaluationError> {
            let n = self.data.len();
            let r = DVector::from_fn(n, |i, _| p[0] + p[1] * t(i) - self.data[i]);
            let j = jacobian.then(|| DMatrix::from_fn(n, 2, |i, k| if k == 0 { 1.0 } else { t(i) }));
            Ok(Evaluation { residuals: r, jacobian: j, profiled: Vec::new() })
        }
    }

    fn line_fit() -> (Line, EstimationConfig, Estimate) {
        let mut next = crate::test_support::sequence(5);
        let line = Line { data: (0..40).map(|i| 1.0 + 0.5 * t(i) + next()).collect() };
        let space = |name: &str| ParameterSpace { name: name.into(), initial: 0.0, lower: -100.0, upper: 100.0, scale: Scale::Lin };
        let mut config = EstimationConfig::new(vec![space("a"), space("b")], 40);
        config.starts = 1;
        let fit = estimate::estimate(&line, &config, &|_| {}).expect("fits");
        (line, config, fit)
    }

    #[test]
    fn settings_are_validated() {
        assert!(Settings::new(1, 0).is_err());
        assert!(Settings::new(2, 0).and_then(|s| s.with_starts(0)).is_err());
        assert_eq!(Settings::new(10, 3).and_then(|s| s.with_starts(2)).map(|s| (s.runs, s.starts)).ok(), Some((10, 2)));
    }

    #[test]
    fn percentiles_interpolate_between_order_statistics() {
        let v = [1.0, 2.0, 3.0, 4.0, 5.0];
        // h = 4 q: 0.1 -> between 1 and 2; 0.975 -> 3.9, between 4 and 5.
        assert!((percentile(&v, 0.025) - 1.1).abs() < 1e-12);
        assert!((percentile(&v, 0.975) - 4.9).abs() < 1e-12);
        assert_eq!(percentile(&v, 0.5), 3.0);
        assert!(percentile(&[], 0.5).is_nan());
        let (m, s) = mean_sd(&v);
        assert_eq!(m, 3.0);
        assert!((s - 2.5f64.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn laplace_draws_have_the_laplace_moments() {
        // Laplace(0, 1): mean 0, variance 2, E|x| = 1. Over 20000 draws the sample figures are
        // within 4 standard errors: sd(|x|) = 1, sd(x^2) = sqrt(24 - 4) ~ 4.5.
        let d = draws(Noise::Laplace, &[1.0], 20000, 9);
        let x: Vec<f64> = d.iter().map(|v| v[0]).collect();
        let n = x.len() as f64;
        let abs = x.iter().map(|v| v.abs()).sum::<f64>() / n;
        let sq = x.iter().map(|v| v * v).sum::<f64>() / n;
        assert!((abs - 1.0).abs() < 4.0 / n.sqrt(), "E|x| = {abs}");
        assert!((sq - 2.0).abs() < 4.0 * 4.5 / n.sqrt(), "E x^2 = {sq}");
    }

    #[test]
    fn bootstrap_of_a_line_matches_its_closed_form_and_is_reproducible() {
        let (line, config, fit) = line_fit();
        let settings = Settings::new(400, 11).expect("valid");
        let b = bootstrap(&line, &config, &fit, settings, &|_| {}).expect("runs");
        assert_eq!((b.finished, b.failed, b.interrupted), (400, 0, false));
        for p in &b.parameters {
            // Linear least squares: the refits are N(estimate, Wald covariance) exactly. With 400
            // runs the sample SD is within 4 of its relative standard errors 1/sqrt(2 * 399) of
            // the Wald SE, and the mean within 4 SE/sqrt(400) of the estimate.
            assert!((p.sd / p.std_error - 1.0).abs() < 4.0 / (2.0f64 * 399.0).sqrt(), "{}: {} vs {}", p.name, p.sd, p.std_error);
            assert!(p.bias.abs() < 4.0 * p.std_error / 20.0, "{}: bias {}", p.name, p.bias);
        }
        // The refits' correlation is the Wald correlation, within a few 1/sqrt(n).
        let wald = fit.uncertainty.correlation[(0, 1)];
        assert!((b.correlation[0][1] - wald).abs() < 4.0 * (1.0 - wald * wald) / 20.0, "{} vs {wald}", b.correlation[0][1]);
        // Every refit's Wald interval has the same half-width (the Jacobian does not depend on
        // the data), so coverage is 95% within the binomial band.
        assert_eq!(b.coverage.trials, 800);
        assert!(b.coverage.inside_band(), "{:?}", b.coverage);
        let again = bootstrap(&line, &config, &fit, settings, &|_| {}).expect("runs");
        assert_eq!(
            b.refits.iter().map(|(_, r)| r.p.clone()).collect::<Vec<_>>(),
            again.refits.iter().map(|(_, r)| r.p.clone()).collect::<Vec<_>>()
        );
    }

    #[test]
    fn failing_refits_are_counted_not_fatal() {
        use std::sync::atomic::{AtomicBool, Ordering};
        /// Evaluates as the line until `broken` is set; then every Jacobian fails, as an
        /// integration of the sensitivities would in a region the refits wander into (the
        /// bootstrap's own evaluation at the estimate needs none).
        struct Fragile {
            line: Line,
            broken: AtomicBool,
        }
        impl ResidualModel for Fragile {
            fn n_params(&self) -> usize {
                2
            }
            fn n_residuals(&self) -> usize {
                self.line.n_residuals()
            }
            fn evaluate(&self, p: &[f64], jacobian: bool) -> Result<Evaluation, EvaluationError> {
                if jacobian && self.broken.load(Ordering::SeqCst) {
                    return Err(EvaluationError { message: "integration failed".into() });
                }
                self.line.evaluate(p, jacobian)
            }
        }
        let (line, config, _) = line_fit();
        let fragile = Fragile { line, broken: AtomicBool::new(false) };
        let fit = estimate::estimate(&fragile, &config, &|_| {}).expect("the original fits");
        fragile.broken.store(true, Ordering::SeqCst);
        let b = bootstrap(&fragile, &config, &fit, Settings::new(20, 2).expect("valid"), &|_| {}).expect("runs");
        assert_eq!((b.finished, b.failed, b.refits.len()), (20, 20, 0));
        assert!(b.failures.iter().all(|(_, m)| m.contains("integration failed")));
        assert!(b.parameters.iter().all(|p| p.sd.is_nan()) && b.coverage.fraction.is_nan());
    }
}
