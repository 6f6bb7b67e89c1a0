//! Estimation: fits any residual model by bounded, linearly constrained multistart
//! Levenberg-Marquardt, then says how well the parameters are determined.
//!
//! This layer knows nothing of ODEs: a [`ResidualModel`] gives weighted residuals
//! r_i = (model_i - data_i)/sigma_i and their Jacobian at natural-unit parameters p. The pieces:
//! - `scale`: the optimiser's scale (lin, or theta = log10 p);
//! - `robust`: the losses l2 / l1 / huber, their IRLS weights, the noise scales and -2 ln L;
//! - `bounded_step`: the step QP (clarabel) keeping iterates inside bounds and constraints;
//! - `levenberg_marquardt`: LM as an argmin `Solver`;
//! - `multistart`: the start design and the parallel runs;
//! - `uncertainty`: Fisher information, covariance, Wald intervals, identifiability;
//! - `regularization`: an optional Tikhonov penalty w |L theta - b|^2 (smoothness of parameter
//!   fields, or ridge), appended to the residuals as sqrt(w) (L theta - b) so that LM minimises
//!   chi^2 + penalty; its curvature w L^T L enters the covariance as a Gaussian prior would;
//! - `discrepancy`: the choice of the penalty's weight by Morozov's discrepancy principle.
//!
//! Noise scales marked "estimate" are maximum-likelihood parameters, one per residual group: the
//! caller passes raw residuals e (sigma 1) for such groups; LM on theta with the scales fixed
//! alternates with the closed-form scale update (Gaussian sigma^2 = sum e^2/n_g, Laplace
//! b = sum |e|/n_g) until the scales stop moving, which is the joint optimum of -2 ln L (block
//! coordinate descent; each block step is an exact minimisation, so -2 ln L never increases).
//!
//! Warm-up: a model may offer a cheaper, less accurate twin of itself
//! ([`ResidualModel::warm_up`]; for ODE residuals, integration at a looser tolerance). Each start
//! then runs in two phases: LM on the twin to its own minimum ([`WARM_UP_TOLERANCES`])
//! takes the iterate from the start into the neighbourhood of a minimum, where the accuracy of
//! the full model is first needed; LM on the full model continues from there (with the warm-up's
//! damping and secant, `levenberg_marquardt::Memory`) with the normal tolerances, so everything reported (the minimum, its residuals, Jacobian and uncertainty) is
//! at full accuracy. Far from a minimum a step's reduction of the objective dwarfs the twin's
//! error, so the twin leads where the full model would, at a fraction of the cost (inexact
//! Gauss-Newton, the adaptive accuracy of Bock's parameter-estimation codes). A start whose warm-up fails begins the full
//! phase at its own start point.

pub mod bootstrap;
pub mod bounded_step;
pub mod lbfgs;
pub mod discrepancy;
mod hierarchical;
pub mod levenberg_marquardt;
pub mod local_fit;
pub mod multistart;
pub mod start_distribution;
pub mod profile;
pub mod regularization;
pub mod robust;
pub mod scale;
pub mod serde_floats;
pub mod statistics;
pub mod uncertainty;

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use bounded_step::FeasibleSet;
use local_fit::{noise_estimated, solver};
pub use discrepancy::{WeightChoice, WeightRule};
pub use multistart::{Design, StartPlan};
pub(crate) use local_fit::objective_of;
pub use regularization::Regularization;
pub use robust::{Loss, HUBER_DELTA};
pub use scale::Scale;
pub use uncertainty::{ParameterUncertainty, Uncertainty};

/// A model of weighted residuals: what the estimator fits.
pub trait ResidualModel: Sync {
    fn n_params(&self) -> usize;
    fn n_residuals(&self) -> usize;
    /// Residuals at natural-unit parameters p, and dr/dp (n_residuals x n_params) when asked.
    fn evaluate(&self, p: &[f64], jacobian: bool) -> Result<Evaluation, EvaluationError>;

    /// Whether the Jacobian costs little beyond the residuals when computed with them (forward
    /// sensitivities: about twice a plain evaluation, against a second full evaluation). Then
    /// every residual evaluation brings its Jacobian along, and an accepted step needs none.
    fn jacobian_with_residuals(&self) -> bool {
        false
    }

    /// The same residuals evaluated more cheaply and less accurately, for the first iterations
    /// of each start (see the module documentation); None when the model has no such twin.
    fn warm_up(&self) -> Option<&dyn ResidualModel> {
        None
    }

    /// The parameters (indices) whose best value given all the others the model finds in
    /// closed form: noise sigmas that are parameters of their own (see `hierarchical`).
    fn inner_parameters(&self) -> Vec<usize> {
        Vec::new()
    }

    /// As [`ResidualModel::evaluate`] at p with each inner parameter replaced by its best value
    /// given the others, within `bounds` (natural units, one pair per inner parameter): the
    /// point used and the evaluation there, whose Jacobian is the partial one at that point.
    fn evaluate_inner_optimal(
        &self,
        p: &[f64],
        _bounds: &[(f64, f64)],
        jacobian: bool,
    ) -> Result<(Vec<f64>, Evaluation), EvaluationError> {
        Ok((p.to_vec(), self.evaluate(p, jacobian)?))
    }

    /// The residuals at p and the product J^T w (natural units) with weights `w = weights(r)`
    /// computed from those residuals, when the model has a cheaper way than forming J (an
    /// adjoint sweep); None to let the estimator form it from [`ResidualModel::evaluate`].
    #[allow(clippy::type_complexity)]
    fn transposed_product(
        &self,
        _p: &[f64],
        _weights: &mut dyn FnMut(&[f64]) -> Vec<f64>,
    ) -> Option<Result<(DVector<f64>, DVector<f64>), EvaluationError>> {
        None
    }
}

/// The local optimiser of every start.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// Levenberg-Marquardt on the residuals and their Jacobian: few iterations, each needing J.
    Lm,
    /// Projected L-BFGS on the objective and its gradient alone (`lbfgs`): more iterations,
    /// each one gradient, which the adjoint gives whatever the number of parameters.
    Lbfgs,
}

impl Method {
    pub fn name(self) -> &'static str {
        match self {
            Method::Lm => "lm",
            Method::Lbfgs => "lbfgs",
        }
    }
}

#[derive(Debug, Clone)]
pub struct Evaluation {
    pub residuals: DVector<f64>,
    pub jacobian: Option<DMatrix<f64>>,
    /// Groups of residual rows whose noise scale this evaluation set to its optimum from their
    /// own values ([`ResidualModel::evaluate_inner_optimal`]; `levenberg_marquardt`'s profiled
    /// scales); empty otherwise.
    pub profiled: Vec<Vec<usize>>,
}

/// A failed evaluation (e.g. an integration failure), reported as a value.
#[derive(Debug, Clone, thiserror::Error)]
#[error("{message}")]
pub struct EvaluationError {
    pub message: String,
}

/// One estimated parameter: start, bounds (natural units) and the optimiser's scale.
#[derive(Debug, Clone)]
pub struct ParameterSpace {
    pub name: String,
    pub initial: f64,
    pub lower: f64,
    pub upper: f64,
    pub scale: Scale,
}

/// coefficients . p >= lower_bound, in natural units.
#[derive(Debug, Clone)]
pub struct LinearInequality {
    pub coefficients: Vec<f64>,
    pub lower_bound: f64,
    pub label: String,
}

/// Residual groups sharing one noise scale; `estimate[g]` marks the scales to estimate.
#[derive(Debug, Clone)]
pub struct NoiseGroups {
    pub group_of: Vec<usize>,
    pub names: Vec<String>,
    pub estimate: Vec<bool>,
}

/// Stopping tolerances of the warm-up phase: it ends once two accepted steps in a row lower the
/// objective by less than 1e-9 of itself (or the step or gradient are as small), i.e. once the
/// iterate is at the twin's minimum, which lies within the twin's accuracy of the full model's;
/// the full phase then converges in one to three iterations. A warm-up iteration costs a fifth to
/// a quarter of a full one, so what the warm-up can do it should: on the PEtab benchmark
/// problems' 20 starts (seed 1) 1e-9 with two steps takes 23 % fewer integration steps than 1e-6
/// with one on Boehm_JProteomeRes2014, 20 % on Elowitz_Nature2000, 22 % on Brannmark_JBC2010
/// (benches/README.md, section 11). The two steps are for a plateau that steepens: its first
/// step gains a tiny amount, as its model predicted, and the next ten times more than predicted
/// (three of Boehm's starts ended their warm-up after one step and spent 25 and 11 iterations of
/// the full phase leaving the plateau). 1e-4 with one step ended the warm-up on the first slow
/// step of a start on a plateau, leaving the whole descent to the full phase.
pub const WARM_UP_TOLERANCES: Tolerances = Tolerances { gradient: 1e-6, step: 1e-4, objective: 1e-9, objective_steps: 2 };

/// Stopping tolerances of each local run (see `levenberg_marquardt`).
#[derive(Debug, Clone, Copy)]
pub struct Tolerances {
    pub gradient: f64,
    pub step: f64,
    pub objective: f64,
    /// Accepted steps in a row the objective test must hold for.
    pub objective_steps: u32,
}

impl Default for Tolerances {
    fn default() -> Self {
        Tolerances {
            gradient: 1e-10,
            step: 1e-10,
            objective: 1e-10,
            objective_steps: 1,
        }
    }
}

#[derive(Debug, Clone)]
pub struct EstimationConfig {
    pub parameters: Vec<ParameterSpace>,
    pub constraints: Vec<LinearInequality>,
    pub loss: Loss,
    pub noise: Option<NoiseGroups>,
    /// Fixed sigma_i of each residual (1.0 where the group's scale is estimated): enters -2 ln L.
    pub sigma: Vec<f64>,
    pub starts: usize,
    pub seed: u64,
    pub design: Design,
    /// Iteration budget of each start (both phases, all alternation rounds together; the
    /// full-accuracy phase gets at least one iteration).
    pub max_iter: usize,
    pub tolerances: Tolerances,
    /// Whether starts begin on the model's warm-up twin, when it has one.
    pub warm_up: bool,
    pub method: Method,
    /// A penalty added to the data objective (l2 loss only); its weight is used as given, or is
    /// the first trial of `weight_rule`.
    pub regularization: Option<Regularization>,
    /// When set, the penalty's weight is chosen by this rule (see `discrepancy`).
    pub weight_rule: Option<WeightRule>,
    /// Per parameter, the distribution its starting values are drawn from in place of the
    /// uniform design over its bounds (empty: none has one).
    pub start_distributions: Vec<Option<start_distribution::StartDistribution>>,
}

impl EstimationConfig {
    /// l2, no constraints, sigma_i = 1, one start, seed 1, Sobol design, 200 iterations.
    pub fn new(parameters: Vec<ParameterSpace>, n_residuals: usize) -> Self {
        EstimationConfig {
            parameters,
            constraints: vec![],
            loss: Loss::L2,
            noise: None,
            sigma: vec![1.0; n_residuals],
            starts: 1,
            seed: 1,
            design: Design::Sobol,
            max_iter: 200,
            tolerances: Tolerances::default(),
            warm_up: true,
            method: Method::Lm,
            regularization: None,
            weight_rule: None,
            start_distributions: Vec::new(),
        }
    }
}

#[derive(Debug, Clone, thiserror::Error)]
pub enum EstimationError {
    #[error(
        "parameter {name}: lower bound {lower} must be finite and below the upper bound {upper}"
    )]
    Bounds {
        name: String,
        lower: f64,
        upper: f64,
    },
    #[error("parameter {name}: initial value {initial} is outside [{lower}, {upper}]")]
    InitialOutsideBounds {
        name: String,
        initial: f64,
        lower: f64,
        upper: f64,
    },
    #[error("parameter {name}: scale log needs a positive lower bound, got {lower}")]
    LogScaleNonPositive { name: String, lower: f64 },
    #[error("{what}: expected {expected}, got {found}")]
    Dimension {
        what: String,
        expected: usize,
        found: usize,
    },
    #[error("invalid estimation settings: {0}")]
    Invalid(String),
    #[error("every start failed; start 0: {first}")]
    AllStartsFailed { first: String },
    #[error("{0}")]
    Final(String),
    #[error("interrupted before any start finished")]
    Interrupted,
}

/// The result of one local run. What a unit of a multistart stores leaves out the residuals and
/// the Jacobian (`statistics` forms them again at the best start's end point): serialised,
/// those two fields are skipped and read back empty.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct LocalFit {
    /// Natural units.
    pub p: Vec<f64>,
    /// Optimiser's scale.
    pub theta: Vec<f64>,
    /// The value compared across starts: the loss, or -2 ln L when a noise scale is estimated.
    pub objective: f64,
    /// sum phi(r_i) of the loss at the end.
    pub loss_value: f64,
    /// The regularisation penalty at the end (0 without one); included in `objective`, not in
    /// `loss_value`.
    pub penalty: f64,
    /// Weighted data residuals (with the estimated noise scales; no penalty rows).
    #[serde(skip)]
    pub residuals: Vec<f64>,
    /// Gradient of the minimised objective (loss plus penalty) in the optimiser's scale.
    pub gradient: Vec<f64>,
    /// Jacobian of the weighted data residuals in the optimiser's scale (no penalty rows).
    #[serde(skip, default = "no_jacobian")]
    pub jacobian: DMatrix<f64>,
    /// Estimated noise scale of each group (1.0 for groups with fixed sigma).
    pub noise_scales: Vec<f64>,
    /// Both phases together; `warm_up` is the part on the warm-up twin.
    pub counters: Counters,
    pub warm_up: Counters,
    pub termination: String,
    pub converged: bool,
    /// Stopped by a stop request before it ended: its point is the best it had reached.
    pub interrupted: bool,
}

fn no_jacobian() -> DMatrix<f64> {
    DMatrix::zeros(0, 0)
}

/// One start: where it began (natural units, after projection onto the constraints) and how it
/// ended.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct StartRecord {
    pub index: usize,
    pub start: Vec<f64>,
    pub outcome: Result<LocalFit, String>,
}

#[derive(Debug, Clone)]
pub struct MultistartSummary {
    pub starts: usize,
    pub converged: usize,
    pub failed: usize,
    /// Starts whose objective is within `best_tolerance` of the best.
    pub best_hits: usize,
    pub best_tolerance: f64,
    pub best_index: usize,
    /// Final objective of every start in start order (None: failed), the waterfall's data.
    pub final_values: Vec<Option<f64>>,
    /// Whether an interruption skipped starts (`starts` then counts those that ran).
    pub interrupted: bool,
    /// The starts that did not finish (stopped or never begun), in index order.
    pub unfinished: Vec<usize>,
}

#[derive(Debug, Clone)]
pub struct NoiseEstimate {
    pub name: String,
    pub scale: f64,
    pub std_error: f64,
    pub n: usize,
}

#[derive(Debug, Clone)]
pub struct ConstraintValue {
    pub label: String,
    /// coefficients . p at the estimate.
    pub value: f64,
    pub lower_bound: f64,
    pub active: bool,
}

/// The penalty of a regularised fit at its estimate, beside the data misfit.
#[derive(Debug, Clone)]
pub struct RegularizationOutcome {
    pub kind: regularization::Kind,
    pub weight: f64,
    /// Parameter index ranges of the smoothness groups.
    pub groups: Vec<std::ops::Range<usize>>,
    pub penalty: f64,
    /// The data objective alone (chi^2 for l2 with fixed sigma).
    pub data_objective: f64,
    /// tr((J^T J + w L^T L)^-1 J^T J): how many parameters the data determine (Hansen 2010,
    /// sec. 5.4); the number of estimated parameters without a penalty.
    pub effective_parameters: f64,
    /// How the weight was chosen, when it was.
    pub choice: Option<WeightChoice>,
}

#[derive(Debug, Clone)]
pub struct Goodness {
    pub loss: &'static str,
    /// The data objective: without the regularisation penalty (which `LocalFit::objective`
    /// includes), so that AIC and BIC are those of the data misfit.
    pub objective: f64,
    pub minus_two_log_likelihood: f64,
    pub n: usize,
    /// Estimated parameters plus estimated noise scales.
    pub k: usize,
    pub aic: f64,
    /// None when n - k - 1 <= 0.
    pub aicc: Option<f64>,
    pub bic: f64,
}

#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Counters {
    pub iterations: u64,
    pub residual_evaluations: u64,
    pub jacobian_evaluations: u64,
}

impl std::ops::AddAssign for Counters {
    fn add_assign(&mut self, o: Counters) {
        self.iterations += o.iterations;
        self.residual_evaluations += o.residual_evaluations;
        self.jacobian_evaluations += o.jacobian_evaluations;
    }
}

#[derive(Debug, Clone)]
pub struct Estimate {
    pub best: LocalFit,
    pub starts: Vec<StartRecord>,
    pub multistart: MultistartSummary,
    pub uncertainty: Uncertainty,
    pub noise: Vec<NoiseEstimate>,
    pub constraints: Vec<ConstraintValue>,
    pub goodness: Goodness,
    /// Every start, both phases.
    pub counters: Counters,
    /// The part of `counters` spent on the warm-up twin.
    pub warm_up_counters: Counters,
    pub regularization: Option<RegularizationOutcome>,
}

/// Starts within this relative distance (max(1, |best|)) of the best objective count as reaching
/// it: local runs stop at a relative objective change of 1e-10, so runs into the same minimum agree
/// far closer, while distinct minima of a chi-square differ by O(1).
pub const BEST_TOLERANCE: f64 = 1e-6;

/// Fits `model` with `config`; `progress` is called with the number of finished starts. The
/// plan, every unit, then the statistics: the path a merge of shards takes too.
pub fn estimate(
    model: &dyn ResidualModel,
    config: &EstimationConfig,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Estimate, EstimationError> {
    let plan = plan(model, config)?;
    let all = plan.all_units();
    let records = plan.run_units(model, &all, progress);
    let unfinished = multistart::unfinished(&all, &records);
    statistics::estimate_from_units(model, &plan, records, unfinished)
}

/// The plan of a fit: the configuration checked, the penalty's weight chosen when a rule
/// chooses it (a search of single-start fits, the same in every shard), the start design.
pub fn plan(model: &dyn ResidualModel, config: &EstimationConfig) -> Result<StartPlan, EstimationError> {
    validate(model, config)?;
    match config.weight_rule {
        Some(rule) => discrepancy::choose(model, config, rule),
        None => StartPlan::new(config.clone(), None),
    }
}

/// The multistart fit with the penalty's weight as configured (`weight_rule` ignored).
pub(crate) fn estimate_at_weight(
    model: &dyn ResidualModel,
    config: &EstimationConfig,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Estimate, EstimationError> {
    let plan = StartPlan::new(EstimationConfig { weight_rule: None, ..config.clone() }, None)?;
    let all = plan.all_units();
    let records = plan.run_units(model, &all, progress);
    let unfinished = multistart::unfinished(&all, &records);
    statistics::estimate_from_units(model, &plan, records, unfinished)
}

fn validate(model: &dyn ResidualModel, config: &EstimationConfig) -> Result<(), EstimationError> {
    let (np, nr) = (model.n_params(), model.n_residuals());
    let dimension = |what: &str, expected: usize, found: usize| {
        if expected == found {
            Ok(())
        } else {
            Err(EstimationError::Dimension {
                what: what.to_string(),
                expected,
                found,
            })
        }
    };
    dimension(
        "parameters (the model's n_params)",
        np,
        config.parameters.len(),
    )?;
    dimension("sigma (one per residual)", nr, config.sigma.len())?;
    for q in &config.parameters {
        if !(q.lower.is_finite() && q.upper.is_finite() && q.lower < q.upper) {
            return Err(EstimationError::Bounds {
                name: q.name.clone(),
                lower: q.lower,
                upper: q.upper,
            });
        }
        if !(q.initial >= q.lower && q.initial <= q.upper) {
            return Err(EstimationError::InitialOutsideBounds {
                name: q.name.clone(),
                initial: q.initial,
                lower: q.lower,
                upper: q.upper,
            });
        }
        if q.scale == Scale::Log10 && q.lower <= 0.0 {
            return Err(EstimationError::LogScaleNonPositive {
                name: q.name.clone(),
                lower: q.lower,
            });
        }
    }
    for c in &config.constraints {
        dimension(
            &format!("coefficients of constraint '{}'", c.label),
            np,
            c.coefficients.len(),
        )?;
        if !(c.coefficients.iter().all(|v| v.is_finite()) && c.lower_bound.is_finite()) {
            return Err(EstimationError::Invalid(format!(
                "constraint '{}' has a non-finite number",
                c.label
            )));
        }
    }
    if let Some((i, s)) = config
        .sigma
        .iter()
        .enumerate()
        .find(|(_, s)| !(s.is_finite() && **s > 0.0))
    {
        return Err(EstimationError::Invalid(format!(
            "sigma of residual {i} is {s}; it must be positive"
        )));
    }
    if let Some(g) = &config.noise {
        dimension("noise group of each residual", nr, g.group_of.len())?;
        dimension(
            "noise groups' estimate flags",
            g.names.len(),
            g.estimate.len(),
        )?;
        if let Some(i) = g.group_of.iter().position(|&k| k >= g.names.len()) {
            return Err(EstimationError::Invalid(format!(
                "residual {i} names noise group {} of {}",
                g.group_of[i],
                g.names.len()
            )));
        }
    }
    if let Loss::Huber { delta } = config.loss {
        if !(delta.is_finite() && delta > 0.0) {
            return Err(EstimationError::Invalid(format!(
                "huber delta {delta} must be positive"
            )));
        }
    }
    if let Some(r) = &config.regularization {
        dimension("parameters of the regularisation", np, r.n_params())?;
        if config.loss != Loss::L2 {
            return Err(EstimationError::Invalid(format!(
                "regularisation needs the l2 loss (the penalty rows are squares), not {}",
                config.loss.name()
            )));
        }
    }
    if config.weight_rule.is_some() {
        if config.regularization.is_none() {
            return Err(EstimationError::Invalid("a weight rule needs a regularisation".into()));
        }
        if noise_estimated(config) {
            return Err(EstimationError::Invalid(
                "an automatic regularisation weight (discrepancy principle) needs known noise sigmas, \
                 and a sigma is estimated: give every sigma or a numeric weight"
                    .into(),
            ));
        }
    }
    if config.starts == 0 || config.max_iter == 0 {
        return Err(EstimationError::Invalid(
            "starts and max_iter must be at least 1".into(),
        ));
    }
    solver(
        config,
        FeasibleSet::new(DVector::zeros(0), DVector::zeros(0), vec![], &[]),
    )
    .map_err(EstimationError::Invalid)?;
    Ok(())
}


#[cfg(test)]
mod tests {
    use super::*;
    use rand::rngs::StdRng;
    use rand::SeedableRng;
    use rand_distr::{Distribution, Exp, Normal};
    use std::sync::Mutex;

    type Residuals = dyn Fn(&[f64]) -> Result<(Vec<f64>, DMatrix<f64>), String> + Sync;

    /// A residual model from a closure returning residuals and dr/dp; it records every p it is
    /// evaluated at.
    struct Analytic {
        np: usize,
        nr: usize,
        f: Box<Residuals>,
        visited: Mutex<Vec<Vec<f64>>>,
    }

    impl Analytic {
        fn new(np: usize, nr: usize, f: Box<Residuals>) -> Self {
            Analytic {
                np,
                nr,
                f,
                visited: Mutex::new(vec![]),
            }
        }
    }

    impl ResidualModel for Analytic {
        fn n_params(&self) -> usize {
            self.np
        }
        fn n_residuals(&self) -> usize {
            self.nr
        }
        fn evaluate(&self, p: &[f64], jacobian: bool) -> Result<Evaluation, EvaluationError> {
            if let Ok(mut v) = self.visited.lock() {
                v.push(p.to_vec());
            }
            let (r, j) = (self.f)(p).map_err(|message| EvaluationError { message })?;
            Ok(Evaluation {
                residuals: DVector::from_vec(r),
                jacobian: jacobian.then_some(j),
                profiled: Vec::new(),
            })
        }
    }

    fn param(name: &str, initial: f64, lower: f64, upper: f64, scale: Scale) -> ParameterSpace {
        ParameterSpace {
            name: name.into(),
            initial,
            lower,
            upper,
            scale,
        }
    }

    fn quiet(_: usize) {}

    /// y = A exp(-k t) at t = 0, 0.2, ..., 10 with Gaussian noise of `sigma`.
    fn decay_data(a: f64, k: f64, sigma: f64, seed: u64) -> (Vec<f64>, Vec<f64>) {
        let mut rng = StdRng::seed_from_u64(seed);
        let noise = Normal::new(0.0, sigma).unwrap();
        let t: Vec<f64> = (0..51).map(|i| 0.2 * i as f64).collect();
        let y = t
            .iter()
            .map(|&t| a * (-k * t).exp() + noise.sample(&mut rng))
            .collect();
        (t, y)
    }

    /// Residuals (A e^{-kt} - y)/s and their Jacobian; failing for k above `k_fail`.
    fn decay_model(t: Vec<f64>, y: Vec<f64>, s: f64, k_fail: f64) -> Analytic {
        let n = t.len();
        Analytic::new(
            2,
            n,
            Box::new(move |p: &[f64]| {
                let (a, k) = (p[0], p[1]);
                if k > k_fail {
                    return Err(format!("integration failed at k = {k}"));
                }
                let r = (0..n).map(|i| (a * (-k * t[i]).exp() - y[i]) / s).collect();
                let j = DMatrix::from_fn(n, 2, |i, c| {
                    let e = (-k * t[i]).exp();
                    if c == 0 {
                        e / s
                    } else {
                        -a * t[i] * e / s
                    }
                });
                Ok((r, j))
            }),
        )
    }

    fn decay_config(n: usize) -> EstimationConfig {
        EstimationConfig::new(
            vec![
                param("A", 1.0, 0.1, 10.0, Scale::Lin),
                param("k", 1.0, 0.01, 10.0, Scale::Log10),
            ],
            n,
        )
    }

    /// Analytic linearised covariance (X'X)^-1 of (A, k) in natural units,
    /// X_i = [e^{-kt}, -A t e^{-kt}] / sigma.
    fn decay_covariance(t: &[f64], a: f64, k: f64, s: f64) -> DMatrix<f64> {
        let x = DMatrix::from_fn(t.len(), 2, |i, c| {
            let e = (-k * t[i]).exp();
            if c == 0 {
                e / s
            } else {
                -a * t[i] * e / s
            }
        });
        x.tr_mul(&x).try_inverse().unwrap()
    }

    #[test]
    fn exponential_decay_recovers_truth_with_the_analytic_standard_errors() {
        let (t, y) = decay_data(2.0, 0.5, 0.02, 11);
        let model = decay_model(t.clone(), y, 0.02, f64::INFINITY);
        let fit = estimate(&model, &decay_config(t.len()), &quiet).unwrap();
        let u = &fit.uncertainty;
        let (a, k) = (fit.best.p[0], fit.best.p[1]);
        // Truth within 3 SE: a 99.7% event for each parameter under the model's own noise.
        assert!(
            (a - 2.0).abs() <= 3.0 * u.parameters[0].std_error,
            "A = {a}"
        );
        assert!(
            (k - 0.5).abs() <= 3.0 * u.parameters[1].std_error,
            "k = {k}"
        );
        // k is fitted in log10: the delta method maps the theta covariance back exactly to first
        // order, cov_p = D cov_theta D with J_theta = J_p D, so the natural SE equals the analytic
        // one up to rounding in a 2x2 inverse of condition ~1e2 (1e-10 is generous).
        let cov = decay_covariance(&t, a, k, 0.02);
        for i in 0..2 {
            let analytic = cov[(i, i)].sqrt();
            assert!((u.parameters[i].std_error - analytic).abs() <= 1e-10 * analytic);
        }
        let rho = cov[(0, 1)] / (cov[(0, 0)] * cov[(1, 1)]).sqrt();
        assert!((u.correlation[(0, 1)] - rho).abs() < 1e-10);
        // Chi-square at the optimum: n - p = 49 degrees of freedom, sd sqrt(2*49) ~ 9.9.
        assert!((fit.best.objective - 49.0).abs() <= 3.0 * 98f64.sqrt());
        // Log interval: theta +- 1.96 SE mapped, so k's interval is asymmetric around k.
        let ci = u.parameters[1].ci95;
        assert!(ci[0] < k && k < ci[1] && (ci[1] - k) > (k - ci[0]));
        assert!(fit.best.converged && fit.multistart.converged == 1);
        assert_eq!(fit.goodness.k, 2);
        assert!(
            (fit.goodness.bic - fit.goodness.minus_two_log_likelihood - 2.0 * 51f64.ln()).abs()
                < 1e-9
        );
    }

    /// A residual model with a warm-up twin.
    struct WithTwin {
        full: Analytic,
        twin: Analytic,
    }

    impl ResidualModel for WithTwin {
        fn n_params(&self) -> usize {
            self.full.np
        }
        fn n_residuals(&self) -> usize {
            self.full.nr
        }
        fn evaluate(&self, p: &[f64], jacobian: bool) -> Result<Evaluation, EvaluationError> {
            self.full.evaluate(p, jacobian)
        }
        fn warm_up(&self) -> Option<&dyn ResidualModel> {
            Some(&self.twin)
        }
    }

    /// The decay model's twin computes the curve with k off by a relative `bias`, as an
    /// integration at a loose tolerance would be off: a smooth error that moves its minimum.
    fn biased_decay(t: Vec<f64>, y: Vec<f64>, s: f64, bias: f64) -> Analytic {
        let inner = decay_model(t, y, s, f64::INFINITY);
        Analytic::new(2, inner.nr, Box::new(move |p: &[f64]| {
            let (r, mut j) = (inner.f)(&[p[0], p[1] * (1.0 + bias)])?;
            j.column_mut(1).scale_mut(1.0 + bias);
            Ok((r, j))
        }))
    }

    #[test]
    fn warm_up_phase_ends_at_the_full_models_minimum_with_fewer_full_iterations() {
        let (t, y) = decay_data(2.0, 0.5, 0.02, 11);
        let n = t.len();
        let config = decay_config(n);
        let plain = estimate(&decay_model(t.clone(), y.clone(), 0.02, f64::INFINITY), &config, &quiet).unwrap();
        assert_eq!(plain.warm_up_counters.iterations, 0);

        // The twin's k is 1e-2 off: its own minimum lies about 1e-2 of k away, more than a
        // standard error of k (0.8% here), a visible shift were it reported.
        let bias = 1e-2;
        let twin_alone = estimate(&biased_decay(t.clone(), y.clone(), 0.02, bias), &config, &quiet).unwrap();
        let model = WithTwin {
            full: decay_model(t.clone(), y.clone(), 0.02, f64::INFINITY),
            twin: biased_decay(t.clone(), y.clone(), 0.02, bias),
        };
        let warm = estimate(&model, &config, &quiet).unwrap();
        let se_k = warm.uncertainty.parameters[1].std_error;
        // Both runs stop at a relative objective change of 1e-10 of the same minimum: they agree
        // to far below a standard error, while the twin's minimum is a bias-sized distance off.
        for i in 0..2 {
            let se = warm.uncertainty.parameters[i].std_error;
            assert!((warm.best.p[i] - plain.best.p[i]).abs() <= 1e-4 * se, "p{i}: {} vs {}", warm.best.p[i], plain.best.p[i]);
        }
        let twin_shift = (twin_alone.best.p[1] - plain.best.p[1]).abs();
        assert!(
            twin_shift > se_k && twin_shift > 1e3 * (warm.best.p[1] - plain.best.p[1]).abs(),
            "twin shift {twin_shift}, SE {se_k}, warm - plain {}",
            warm.best.p[1] - plain.best.p[1]
        );
        // The reported objective is the full model's at the estimate: the same 11 squares,
        // summed in another order, so equal to rounding (a few ulps).
        let full_objective = model.full.evaluate(&warm.best.p, false).unwrap().residuals.norm_squared();
        assert!((warm.best.objective - full_objective).abs() <= 1e-14 * full_objective, "{} vs {full_objective}", warm.best.objective);

        // The warm-up did the travelling; the full model took fewer iterations than alone.
        let w = warm.warm_up_counters;
        assert!(w.iterations >= 3, "{w:?}");
        let full_iterations = warm.counters.iterations - w.iterations;
        assert!(full_iterations < plain.counters.iterations, "{full_iterations} vs {}", plain.counters.iterations);
        // The twin saw the start point first; the full model first saw where the warm-up ended.
        let start = model.twin.visited.lock().unwrap()[0].clone();
        assert_eq!(start, vec![1.0, 1.0]);
        assert_ne!(model.full.visited.lock().unwrap()[0], start);

        // One iteration budget for both phases: with 4, the warm-up stops at 4 and the full
        // phase still gets one iteration, so the start ends evaluated on the full model.
        let short = estimate(&model, &EstimationConfig { max_iter: 4, ..config.clone() }, &quiet).unwrap();
        let (total, warm_part) = (short.counters.iterations, short.warm_up_counters.iterations);
        assert!(warm_part <= 4 && total > warm_part && total <= 5, "{total} iterations, {warm_part} warm-up");

        // Switched off in the configuration, the twin is never asked.
        let off = WithTwin {
            full: decay_model(t.clone(), y.clone(), 0.02, f64::INFINITY),
            twin: biased_decay(t.clone(), y.clone(), 0.02, bias),
        };
        let no_warm = estimate(&off, &EstimationConfig { warm_up: false, ..config.clone() }, &quiet).unwrap();
        assert!(off.twin.visited.lock().unwrap().is_empty());
        assert_eq!(no_warm.best.p, plain.best.p);
    }

    #[test]
    fn a_failing_warm_up_twin_does_not_fail_the_start() {
        let (t, y) = decay_data(2.0, 0.5, 0.02, 11);
        let config = decay_config(t.len());
        let plain = estimate(&decay_model(t.clone(), y.clone(), 0.02, f64::INFINITY), &config, &quiet).unwrap();
        // k_fail below every k: each twin evaluation fails, from the first one on.
        let model = WithTwin {
            full: decay_model(t.clone(), y.clone(), 0.02, f64::INFINITY),
            twin: decay_model(t.clone(), y, 0.02, 0.0),
        };
        let fit = estimate(&model, &config, &quiet).unwrap();
        assert!(!model.twin.visited.lock().unwrap().is_empty());
        assert_eq!(fit.best.p, plain.best.p);
        assert_eq!(fit.warm_up_counters.iterations, 0);
        assert!(fit.best.converged);
    }

    #[test]
    fn rosenbrock_least_squares_reaches_one_one() {
        let model = Analytic::new(
            2,
            2,
            Box::new(|p: &[f64]| {
                let (x, y) = (p[0], p[1]);
                let r = vec![10.0 * (y - x * x), 1.0 - x];
                Ok((
                    r,
                    DMatrix::from_row_slice(2, 2, &[-20.0 * x, 10.0, -1.0, 0.0]),
                ))
            }),
        );
        let mut config = EstimationConfig::new(
            vec![
                param("x", -1.2, -5.0, 5.0, Scale::Lin),
                param("y", 1.0, -5.0, 5.0, Scale::Lin),
            ],
            2,
        );
        config.max_iter = 500;
        let fit = estimate(&model, &config, &quiet).unwrap();
        // Stop at |g| <= 1e-10 (1 + F); the smallest eigenvalue of J'J at (1, 1) is ~0.2, so the
        // distance to the minimum is below ~5e-10.
        assert!(
            (fit.best.p[0] - 1.0).abs() < 1e-8 && (fit.best.p[1] - 1.0).abs() < 1e-8,
            "{:?}",
            fit.best.p
        );
        assert!(fit.best.converged);
    }

    /// y = 3 + t exactly, with a <= 2: the optimum is on the bound and b solves the 1-D least
    /// squares problem sum (b t - t - 1)^2, b = 1 + sum t / sum t^2.
    #[test]
    fn optimum_outside_a_bound_ends_on_it_with_the_kkt_gradient_sign() {
        let t: Vec<f64> = (0..21).map(|i| i as f64 / 20.0).collect();
        let tt = t.clone();
        let model = Analytic::new(
            2,
            21,
            Box::new(move |p: &[f64]| {
                let r = tt
                    .iter()
                    .map(|&t| (p[0] + p[1] * t - 3.0 - t) / 0.1)
                    .collect();
                Ok((
                    r,
                    DMatrix::from_fn(21, 2, |i, c| if c == 0 { 10.0 } else { 10.0 * tt[i] }),
                ))
            }),
        );
        let config = EstimationConfig::new(
            vec![
                param("a", 1.0, 0.0, 2.0, Scale::Lin),
                param("b", 0.5, 0.1, 10.0, Scale::Log10),
            ],
            21,
        );
        let fit = estimate(&model, &config, &quiet).unwrap();
        let b = 1.0 + t.iter().sum::<f64>() / t.iter().map(|x| x * x).sum::<f64>();
        assert_eq!(fit.best.p[0], 2.0);
        assert!((fit.best.p[1] - b).abs() < 1e-8 * b);
        assert!(fit.uncertainty.parameters[0].at_bound && !fit.uncertainty.parameters[1].at_bound);
        // KKT at an upper bound: dF/da < 0 (raising a would lower F), dF/db = 0. A run stopped by
        // the objective test (reduction <= 1e-10 F, F ~ 800 here) can leave |dF/db| up to
        // sqrt(2 H_bb 1e-10 F) ~ 0.07 with H_bb ~ 3e4 in log10 b, i.e. 6e-5 of |dF/da| ~ 1100.
        let g = &fit.best.gradient;
        assert!(g[0] < 0.0);
        assert!(g[1].abs() <= 1e-4 * g[0].abs(), "{g:?}");
        assert!(fit
            .uncertainty
            .warnings
            .iter()
            .any(|w| w.contains("a is at a bound")));
    }

    /// min (p1 - 3)^2 + (p2 - 1)^2 subject to p2 - p1 >= 0: the projection of (3, 1) onto the line
    /// p1 = p2 is (2, 2).
    fn constrained_fit(scale1: Scale, initial: [f64; 2]) -> (Estimate, Vec<Vec<f64>>) {
        constrained_fit_with(scale1, initial, Method::Lm)
    }

    fn constrained_fit_with(scale1: Scale, initial: [f64; 2], method: Method) -> (Estimate, Vec<Vec<f64>>) {
        let model = Analytic::new(
            2,
            2,
            Box::new(|p: &[f64]| {
                let r = vec![(p[0] - 3.0) / 0.1, (p[1] - 1.0) / 0.1];
                Ok((r, DMatrix::from_row_slice(2, 2, &[10.0, 0.0, 0.0, 10.0])))
            }),
        );
        let mut config = EstimationConfig::new(
            vec![
                param("p1", initial[0], 0.5, 5.0, scale1),
                param("p2", initial[1], 0.0, 5.0, Scale::Lin),
            ],
            2,
        );
        config.constraints = vec![LinearInequality {
            coefficients: vec![-1.0, 1.0],
            lower_bound: 0.0,
            label: "p2 - p1 >= 0".into(),
        }];
        config.starts = 4;
        config.method = method;
        let fit = estimate(&model, &config, &quiet).unwrap();
        let visited = model.visited.lock().unwrap().clone();
        (fit, visited)
    }

    #[test]
    fn active_linear_constraint_holds_at_every_iterate() {
        // Log p1 with coefficient -1: -10^theta is concave, the linearisation overshoots and the
        // step has to be shortened. The start (3, 1) breaks the constraint and is projected first.
        for (scale1, initial) in [
            (Scale::Lin, [1.0, 4.0]),
            (Scale::Log10, [1.0, 4.0]),
            (Scale::Log10, [3.0, 1.0]),
            (Scale::Lin, [3.0, 1.0]),
        ] {
            let (fit, visited) = constrained_fit(scale1, initial);
            let p = &fit.best.p;
            assert!((p[1] - p[0]).abs() <= 1e-9, "{scale1:?}: {p:?}");
            // On an active constraint the gradient never vanishes, so the objective test stops
            // the run: a reduction <= 1e-10 F (F = 200) along the line, where F rises by 100 s^2
            // (s the distance along it), leaves s <= sqrt(2e-8 / 100) ~ 1.4e-5.
            assert!(
                (p[0] - 2.0).abs() < 1.5e-5 && (p[1] - 2.0).abs() < 1.5e-5,
                "{scale1:?}: {p:?}"
            );
            assert!(fit.constraints[0].active && fit.constraints[0].value >= -1e-9);
            // Every evaluated point (trial steps included) respects the bounds and the constraint.
            for q in &visited {
                assert!(q[1] - q[0] >= -1e-9, "{scale1:?} visited {q:?}");
                assert!(q[0] >= 0.5 && q[0] <= 5.0 && q[1] >= 0.0 && q[1] <= 5.0);
            }
            assert!(fit.starts.iter().all(|s| s.start[1] - s.start[0] >= -1e-9));
            assert_eq!(fit.multistart.best_hits, 4, "{scale1:?}");
        }
    }

    /// y = sin(w t) at t = 0, 0.1, ..., 10 with noise 0.1 and w = 2; w in [0.5, 5].
    fn sinusoid() -> (Analytic, EstimationConfig, Vec<f64>, Vec<f64>) {
        let mut rng = StdRng::seed_from_u64(5);
        let noise = Normal::new(0.0, 0.1).unwrap();
        let t: Vec<f64> = (0..101).map(|i| 0.1 * i as f64).collect();
        let y: Vec<f64> = t
            .iter()
            .map(|&t| (2.0 * t).sin() + noise.sample(&mut rng))
            .collect();
        let (tt, yy) = (t.clone(), y.clone());
        let model = Analytic::new(
            1,
            101,
            Box::new(move |p: &[f64]| {
                let r = (0..101)
                    .map(|i| ((p[0] * tt[i]).sin() - yy[i]) / 0.1)
                    .collect();
                let j = DMatrix::from_fn(101, 1, |i, _| tt[i] * (p[0] * tt[i]).cos() / 0.1);
                Ok((r, j))
            }),
        );
        let mut config = EstimationConfig::new(vec![param("w", 4.0, 0.5, 5.0, Scale::Lin)], 101);
        config.starts = 20;
        config.seed = 3;
        (model, config, t, y)
    }

    #[test]
    fn multistart_finds_the_sinusoid_frequency() {
        let (model, config, t, y) = sinusoid();
        let calls = std::sync::atomic::AtomicUsize::new(0);
        let fit = estimate(&model, &config, &|_| {
            calls.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
        })
        .unwrap();
        assert_eq!(calls.into_inner(), 20);
        let w = fit.best.p[0];
        assert!(
            (w - 2.0).abs() <= 3.0 * fit.uncertainty.parameters[0].std_error,
            "w = {w}"
        );
        // Start 0 (w = 4) lies in another basin: the objective is multimodal.
        let f0 = fit.multistart.final_values[0].unwrap();
        assert!(f0 > fit.best.objective + 100.0);
        // The basin of the global minimum, from a grid scan of the objective independent of LM:
        // the interval between the local maxima on either side of w_best.
        let f = |w: f64| {
            (0..101)
                .map(|i| (((w * t[i]).sin() - y[i]) / 0.1).powi(2))
                .sum::<f64>()
        };
        let h = 1e-4;
        let mut lo = w;
        while lo - h > 0.5 && f(lo - h) > f(lo) {
            lo -= h;
        }
        let mut hi = w;
        while hi + h < 5.0 && f(hi + h) > f(hi) {
            hi += h;
        }
        let inside = fit
            .starts
            .iter()
            .skip(1)
            .filter(|s| s.start[0] > lo && s.start[0] < hi)
            .count();
        // A scrambled Sobol design in 1-D has one point per stratum of width 4.5/16 among the
        // first 16 points, so the basin gets about 19 (hi - lo)/4.5 starts; each of them reaches
        // the best (LM may also carry starts in from outside).
        let expected = (19.0 * (hi - lo) / 4.5).floor() as usize;
        assert!(
            inside + 1 >= expected,
            "inside {inside}, expected ~{expected}, basin [{lo}, {hi}]"
        );
        assert!(
            fit.multistart.best_hits >= inside && inside >= 1,
            "hits {}",
            fit.multistart.best_hits
        );
        eprintln!(
            "sinusoid: basin [{lo:.4}, {hi:.4}], starts inside {inside}, best hits {} of 20, \
             converged {}",
            fit.multistart.best_hits, fit.multistart.converged
        );
    }

    #[test]
    fn results_are_identical_for_one_and_two_threads() {
        let (model, config, _, _) = sinusoid();
        let run = |threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            pool.install(|| estimate(&model, &config, &quiet).unwrap())
        };
        let (a, b) = (run(1), run(2));
        let bits = |e: &Estimate| -> Vec<u64> {
            e.starts
                .iter()
                .flat_map(|s| {
                    let f = s.outcome.as_ref().unwrap();
                    let mut v: Vec<u64> = f.p.iter().map(|x| x.to_bits()).collect();
                    v.push(f.objective.to_bits());
                    v.push(f.counters.iterations);
                    v.push(f.counters.residual_evaluations);
                    v.extend(s.start.iter().map(|x| x.to_bits()));
                    v
                })
                .collect()
        };
        assert_eq!(bits(&a), bits(&b));
        assert_eq!(a.multistart.best_index, b.multistart.best_index);
        assert_eq!(
            a.uncertainty.parameters[0].std_error.to_bits(),
            b.uncertainty.parameters[0].std_error.to_bits()
        );
    }

    #[test]
    fn failing_region_is_recorded_and_the_fit_goes_on() {
        let (t, y) = decay_data(2.0, 0.5, 0.02, 11);
        // Evaluation fails for k > 2: log10 k in (0.30, 1] is 23% of [-2, 1].
        let model = decay_model(t.clone(), y, 0.02, 2.0);
        let mut config = decay_config(t.len());
        config.starts = 12;
        let fit = estimate(&model, &config, &quiet).unwrap();
        let failed: Vec<&StartRecord> = fit.starts.iter().filter(|s| s.outcome.is_err()).collect();
        assert!(!failed.is_empty());
        assert_eq!(fit.multistart.failed, failed.len());
        for s in &failed {
            assert!(s.start[1] > 2.0, "failed start {:?}", s.start);
            assert!(s
                .outcome
                .as_ref()
                .err()
                .unwrap()
                .contains("integration failed"));
        }
        assert_eq!(
            fit.multistart
                .final_values
                .iter()
                .filter(|v| v.is_none())
                .count(),
            failed.len()
        );
        let u = &fit.uncertainty;
        assert!((fit.best.p[1] - 0.5).abs() <= 3.0 * u.parameters[1].std_error);
        eprintln!(
            "failing region: {} of 12 starts failed, best hits {}",
            failed.len(),
            fit.multistart.best_hits
        );
    }

    /// y = 1 + 2 t, t = i/99, noise 0.1, and +5 (50 sigma) on every 20th point (5%).
    fn regression_with_outliers(loss: Loss) -> (Estimate, Vec<f64>, Vec<f64>) {
        let mut rng = StdRng::seed_from_u64(21);
        let noise = Normal::new(0.0, 0.1).unwrap();
        let t: Vec<f64> = (0..100).map(|i| i as f64 / 99.0).collect();
        let y: Vec<f64> = (0..100)
            .map(|i| {
                1.0 + 2.0 * t[i] + noise.sample(&mut rng) + if i % 20 == 7 { 5.0 } else { 0.0 }
            })
            .collect();
        let (tt, yy) = (t.clone(), y.clone());
        let model = Analytic::new(
            2,
            100,
            Box::new(move |p: &[f64]| {
                let r = (0..100)
                    .map(|i| (p[0] + p[1] * tt[i] - yy[i]) / 0.1)
                    .collect();
                Ok((
                    r,
                    DMatrix::from_fn(100, 2, |i, c| if c == 0 { 10.0 } else { 10.0 * tt[i] }),
                ))
            }),
        );
        let mut config = EstimationConfig::new(
            vec![
                param("a", 0.0, -10.0, 10.0, Scale::Lin),
                param("b", 0.0, -10.0, 10.0, Scale::Lin),
            ],
            100,
        );
        config.loss = loss;
        (estimate(&model, &config, &quiet).unwrap(), t, y)
    }

    #[test]
    fn robust_losses_resist_gross_outliers_where_l2_does_not() {
        let (l2, t, y) = regression_with_outliers(Loss::L2);
        // l2 is ordinary least squares: compare with the closed-form normal equations.
        let x = DMatrix::from_fn(100, 2, |i, c| if c == 0 { 1.0 } else { t[i] });
        let ols = (x.tr_mul(&x)).try_inverse().unwrap() * x.tr_mul(&DVector::from_column_slice(&y));
        assert!((l2.best.p[0] - ols[0]).abs() < 1e-8 && (l2.best.p[1] - ols[1]).abs() < 1e-8);
        // Five +5 outliers shift the intercept by about 5 * 5 / 100 = 0.25, over 10 of its SEs
        // (0.02).
        assert!((l2.best.p[0] - 1.0).abs() > 0.15, "l2 a = {}", l2.best.p[0]);
        for loss in [Loss::L1, Loss::Huber { delta: HUBER_DELTA }] {
            let (fit, _, _) = regression_with_outliers(loss);
            let u = &fit.uncertainty;
            for (k, truth) in [(0, 1.0), (1, 2.0)] {
                let est = fit.best.p[k];
                assert!(
                    (est - truth).abs() <= 3.0 * u.parameters[k].std_error,
                    "{loss:?} p{k} = {est}"
                );
                // The outliers move a robust estimate by O(SE), far less than the 0.25 of l2.
                assert!((est - truth).abs() < 0.08, "{loss:?} p{k} = {est}");
            }
            assert!(!u.covariance_kind.is_empty());
            eprintln!(
                "{}: a = {:.4} +- {:.4}, b = {:.4} +- {:.4} ({}); l2: a = {:.4}, b = {:.4}",
                loss.name(),
                fit.best.p[0],
                u.parameters[0].std_error,
                fit.best.p[1],
                u.parameters[1].std_error,
                fit.best.termination,
                l2.best.p[0],
                l2.best.p[1]
            );
        }
        // l1 reaches the minimum of sum |r|: no small move of the estimate lowers it.
        let (l1, t, y) = regression_with_outliers(Loss::L1);
        let f = |a: f64, b: f64| {
            (0..100)
                .map(|i| ((a + b * t[i] - y[i]) / 0.1).abs())
                .sum::<f64>()
        };
        let (a, b) = (l1.best.p[0], l1.best.p[1]);
        for (da, db) in [
            (1e-4, 0.0),
            (-1e-4, 0.0),
            (0.0, 1e-4),
            (0.0, -1e-4),
            (1e-4, -1e-4),
            (-1e-4, 1e-4),
        ] {
            assert!(f(a + da, b + db) >= f(a, b) - 1e-9);
        }
    }

    #[test]
    fn estimated_gaussian_sigma_recovers_the_noise_level() {
        let (t, y) = decay_data(2.0, 0.5, 0.05, 17);
        let n = t.len();
        // Raw residuals (sigma 1) for the estimated group.
        let model = decay_model(t.clone(), y.clone(), 1.0, f64::INFINITY);
        let mut config = decay_config(n);
        config.noise = Some(NoiseGroups {
            group_of: vec![0; n],
            names: vec!["y".into()],
            estimate: vec![true],
        });
        let fit = estimate(&model, &config, &quiet).unwrap();
        let s = &fit.noise[0];
        assert!(
            (s.scale - 0.05).abs() <= 3.0 * s.std_error,
            "sigma = {} +- {}",
            s.scale,
            s.std_error
        );
        assert!((s.std_error - s.scale / (2.0 * n as f64).sqrt()).abs() < 1e-15);
        // At the joint optimum sum r^2 = n, so -2 ln L = n + n ln(2 pi sigma^2).
        let m2ll = n as f64 * (1.0 + (2.0 * std::f64::consts::PI * s.scale * s.scale).ln());
        assert!((fit.best.objective - m2ll).abs() <= 1e-9 * m2ll.abs());
        assert_eq!(fit.goodness.k, 3);
        // One group: the noise scale does not move the optimum, which is that of the fixed-sigma
        // fit.
        let fixed = estimate(
            &decay_model(t, y, 0.05, f64::INFINITY),
            &decay_config(n),
            &quiet,
        )
        .unwrap();
        for k in 0..2 {
            assert!((fit.best.p[k] - fixed.best.p[k]).abs() <= 1e-7 * fixed.best.p[k].abs());
        }
        // The SEs scale with the estimated sigma: SE_est / SE_fixed = sigma_hat / 0.05.
        let ratio =
            fit.uncertainty.parameters[0].std_error / fixed.uncertainty.parameters[0].std_error;
        assert!((ratio - s.scale / 0.05).abs() < 1e-6);
        eprintln!(
            "gaussian sigma: {:.5} +- {:.5} (truth 0.05)",
            s.scale, s.std_error
        );
    }

    #[test]
    fn estimated_laplace_scale_and_mixed_groups() {
        // Laplace noise b = 0.04 as the difference of two Exp(1/b) draws, on a line y = 1 + 2t.
        let mut rng = StdRng::seed_from_u64(8);
        let exp = Exp::new(1.0 / 0.04).unwrap();
        let normal = Normal::new(0.0, 0.05).unwrap();
        let t: Vec<f64> = (0..200).map(|i| i as f64 / 199.0).collect();
        // Residuals 0..100: group "fixed" (sigma 0.05 given); 100..200: group "free" (estimated).
        let y: Vec<f64> = (0..200)
            .map(|i| {
                let e = if i < 100 {
                    normal.sample(&mut rng)
                } else {
                    exp.sample(&mut rng) - exp.sample(&mut rng)
                };
                1.0 + 2.0 * t[i] + e
            })
            .collect();
        let (tt, yy) = (t.clone(), y.clone());
        let model = Analytic::new(
            2,
            200,
            Box::new(move |p: &[f64]| {
                let s = |i: usize| if i < 100 { 0.05 } else { 1.0 };
                let r = (0..200)
                    .map(|i| (p[0] + p[1] * tt[i] - yy[i]) / s(i))
                    .collect();
                Ok((
                    r,
                    DMatrix::from_fn(
                        200,
                        2,
                        |i, c| if c == 0 { 1.0 / s(i) } else { tt[i] / s(i) },
                    ),
                ))
            }),
        );
        let mut config = EstimationConfig::new(
            vec![
                param("a", 0.0, -10.0, 10.0, Scale::Lin),
                param("b", 0.0, -10.0, 10.0, Scale::Lin),
            ],
            200,
        );
        config.loss = Loss::L1;
        config.sigma = (0..200).map(|i| if i < 100 { 0.05 } else { 1.0 }).collect();
        config.noise = Some(NoiseGroups {
            group_of: (0..200).map(|i| usize::from(i >= 100)).collect(),
            names: vec!["fixed".into(), "free".into()],
            estimate: vec![false, true],
        });
        let fit = estimate(&model, &config, &quiet).unwrap();
        assert_eq!(fit.noise.len(), 1);
        let b = &fit.noise[0];
        assert!(
            (b.scale - 0.04).abs() <= 3.0 * b.std_error,
            "b = {} +- {}",
            b.scale,
            b.std_error
        );
        // Joint optimum: b = mean |e| of its group; and -2 ln L with every constant, by hand.
        let e: Vec<f64> = (100..200)
            .map(|i| fit.best.p[0] + fit.best.p[1] * t[i] - y[i])
            .collect();
        let mean_abs = e.iter().map(|v| v.abs()).sum::<f64>() / 100.0;
        assert!((b.scale - mean_abs).abs() <= 1e-8 * mean_abs);
        let fixed_part: f64 = (0..100)
            .map(|i| {
                2.0 * ((fit.best.p[0] + fit.best.p[1] * t[i] - y[i]) / 0.05).abs()
                    + 2.0 * (0.1f64).ln()
            })
            .sum();
        let m2ll = fixed_part + 2.0 * 100.0 + 200.0 * (2.0 * b.scale).ln();
        assert!(
            (fit.best.objective - m2ll).abs() <= 1e-7 * m2ll.abs(),
            "{} vs {m2ll}",
            fit.best.objective
        );
        assert_eq!(fit.goodness.k, 3);
        eprintln!(
            "laplace scale: {:.5} +- {:.5} (truth 0.04)",
            b.scale, b.std_error
        );
    }

    #[test]
    fn invalid_configurations_name_the_parameter() {
        let (t, y) = decay_data(2.0, 0.5, 0.02, 11);
        let model = decay_model(t.clone(), y, 0.02, f64::INFINITY);
        let base = decay_config(t.len());
        let with = |f: &dyn Fn(&mut EstimationConfig)| {
            let mut c = base.clone();
            f(&mut c);
            estimate(&model, &c, &quiet).err().unwrap()
        };
        let e = with(&|c| c.parameters[0].upper = 0.05);
        assert!(
            matches!(&e, EstimationError::Bounds { name, .. } if name == "A"),
            "{e}"
        );
        let e = with(&|c| c.parameters[1].initial = 20.0);
        assert!(
            matches!(&e, EstimationError::InitialOutsideBounds { name, .. } if name == "k"),
            "{e}"
        );
        let e = with(&|c| c.parameters[1].lower = 0.0);
        assert!(
            matches!(&e, EstimationError::LogScaleNonPositive { name, .. } if name == "k"),
            "{e}"
        );
        assert!(e.to_string().contains("parameter k"));
        let e = with(&|c| c.sigma.pop().map(|_| ()).unwrap_or(()));
        assert!(matches!(
            e,
            EstimationError::Dimension {
                expected: 51,
                found: 50,
                ..
            }
        ));
        let e = with(&|c| c.tolerances.step = 2.0);
        assert!(e.to_string().contains("step tolerance"));
        let e = with(&|c| c.loss = Loss::Huber { delta: -1.0 });
        assert!(e.to_string().contains("huber delta"));
    }

    /// L-BFGS (on J^T psi, the Analytic model has no adjoint) ends at LM's minimum of the decay:
    /// it stops at a relative reduction of 1e-10, which leaves theta about 1e-4 standard errors
    /// from the minimum (F = 49 rises by dtheta^2 / (2 SE^2)); the uncertainty comes from the
    /// Jacobian formed at its end, so it matches LM's to the same order.
    #[test]
    fn lbfgs_reaches_the_lm_minimum_with_the_same_uncertainty() {
        let (t, y) = decay_data(2.0, 0.5, 0.02, 11);
        let model = decay_model(t.clone(), y, 0.02, f64::INFINITY);
        let lm = estimate(&model, &decay_config(t.len()), &quiet).unwrap();
        let mut config = decay_config(t.len());
        config.method = Method::Lbfgs;
        let fit = estimate(&model, &config, &quiet).unwrap();
        assert!(fit.best.converged, "{}", fit.best.termination);
        for (k, q) in lm.uncertainty.parameters.iter().enumerate() {
            assert!((fit.best.p[k] - lm.best.p[k]).abs() <= 1e-3 * q.std_error, "{}: {} vs {}", q.name, fit.best.p[k], lm.best.p[k]);
            let se = fit.uncertainty.parameters[k].std_error;
            assert!((se - q.std_error).abs() <= 1e-3 * q.std_error, "{}: SE {se} vs {}", q.name, q.std_error);
        }
        assert!((fit.best.objective - lm.best.objective).abs() <= 1e-8 * lm.best.objective);
    }

    #[test]
    fn lbfgs_records_a_failing_region_and_goes_on() {
        let (t, y) = decay_data(2.0, 0.5, 0.02, 11);
        let model = decay_model(t.clone(), y, 0.02, 2.0);
        let mut config = decay_config(t.len());
        config.starts = 12;
        config.method = Method::Lbfgs;
        let fit = estimate(&model, &config, &quiet).unwrap();
        let failed = fit.starts.iter().filter(|s| s.outcome.is_err()).count();
        assert!(failed > 0 && failed == fit.multistart.failed);
        assert!(fit.starts.iter().filter(|s| s.outcome.is_err()).all(|s| s.start[1] > 2.0));
        assert!((fit.best.p[1] - 0.5).abs() <= 3.0 * fit.uncertainty.parameters[1].std_error);
    }

    /// The active linear constraint of `active_linear_constraint_holds_at_every_iterate` under
    /// L-BFGS: every evaluated point keeps it to 1e-9, and the minimum on it is reached. The
    /// objective test stops at a step reducing F (= 200) by <= 2e-8; a quasi-Newton step removes
    /// a fraction of the gap left, not all of it as LM's near the minimum: with the gap up to ten
    /// such reductions, F rising 100 s^2 along the line leaves s <= sqrt(2e-7 / 100) ~ 4.5e-5.
    #[test]
    fn lbfgs_keeps_an_active_constraint_at_every_iterate() {
        for (scale1, initial) in [(Scale::Lin, [1.0, 4.0]), (Scale::Log10, [3.0, 1.0])] {
            let (fit, visited) = constrained_fit_with(scale1, initial, Method::Lbfgs);
            let p = &fit.best.p;
            assert!((p[1] - p[0]).abs() <= 1e-9 && (p[0] - 2.0).abs() < 4.5e-5, "{scale1:?}: {p:?}: {}", fit.best.termination);
            for q in &visited {
                assert!(q[1] - q[0] >= -1e-9, "{scale1:?} visited {q:?}");
                // The bounds hold in the optimiser's scale; 10^log10(5) may round one ulp above 5.
                assert!(q[0] >= 0.5 * (1.0 - 1e-15) && q[0] <= 5.0 * (1.0 + 1e-15) && q[1] >= 0.0 && q[1] <= 5.0, "{q:?}");
            }
        }
    }
    /// A blurred field: y_j = sum_i K_ji theta_i + noise, K a Gaussian blur of width 3 cells
    /// over `np` cells, `nr` samples, noise sigma; linear in theta (Scale::Lin), so the
    /// regularised least-squares problem has a closed form.
    fn blurred_field(np: usize, nr: usize, sigma: f64, seed: u64) -> (Analytic, DMatrix<f64>, DVector<f64>, Vec<f64>) {
        let mut rng = StdRng::seed_from_u64(seed);
        let noise = Normal::new(0.0, sigma).unwrap();
        let truth: Vec<f64> = (0..np).map(|i| (i as f64 / 5.0).sin()).collect();
        let k = DMatrix::from_fn(nr, np, |j, i| {
            let x = j as f64 * (np as f64 - 1.0) / (nr as f64 - 1.0);
            (-(x - i as f64).powi(2) / (2.0 * 9.0)).exp() / 7.5
        });
        let y = &k * DVector::from_column_slice(&truth) + DVector::from_fn(nr, |_, _| noise.sample(&mut rng));
        let (kk, yy) = (k.clone(), y.clone());
        let model = Analytic::new(
            np,
            nr,
            Box::new(move |p: &[f64]| {
                let r = (&kk * DVector::from_column_slice(p) - &yy) / sigma;
                Ok((r.as_slice().to_vec(), &kk / sigma))
            }),
        );
        (model, k / sigma, y / sigma, truth)
    }

    fn field_config(np: usize, nr: usize, initial: f64) -> EstimationConfig {
        let parameters = (0..np).map(|i| param(&format!("t{i}"), initial, -10.0, 10.0, Scale::Lin)).collect();
        let mut config = EstimationConfig::new(parameters, nr);
        config.tolerances = Tolerances { gradient: 1e-14, step: 1e-14, objective: 1e-15, objective_steps: 1 };
        config
    }

    #[test]
    fn regularised_lm_is_the_closed_form_tikhonov_solution() {
        let (np, nr) = (12, 30);
        let (model, j, y, _) = blurred_field(np, nr, 0.05, 4);
        let theta0 = DVector::from_element(np, 0.3);
        for (reg, offset) in [
            (Regularization::smoothness(np, vec![0..6, 6..12], 0.8).unwrap(), DVector::zeros(np)),
            (Regularization::ridge(theta0.as_slice(), 2.5).unwrap(), theta0.clone()),
        ] {
            let mut config = field_config(np, nr, 0.3);
            config.regularization = Some(reg.clone());
            let fit = estimate(&model, &config, &quiet).unwrap();
            // (J'J + w L'L)^-1 (J'y + w L'L theta0): for smoothness b = 0, for ridge L = I and
            // b = theta0, so that w L'b is the second term of the formula either way.
            let (l, b) = reg.operator();
            let precision = j.tr_mul(&j) + l.tr_mul(l) * reg.weight();
            let rhs = j.tr_mul(&y) + l.tr_mul(b) * reg.weight();
            let closed = precision.clone().try_inverse().unwrap() * &rhs;
            assert_eq!(b, &(l * &offset));
            for i in 0..np {
                assert!((fit.best.theta[i] - closed[i]).abs() < 1e-8, "{:?} {i}: {} vs {}", reg.kind(), fit.best.theta[i], closed[i]);
            }
            let cov = precision.try_inverse().unwrap();
            for a in 0..np {
                for c in 0..np {
                    let d = (fit.uncertainty.covariance[(a, c)] - cov[(a, c)]).abs();
                    assert!(d < 1e-9 * cov[(a, a)].max(cov[(c, c)]), "cov {a} {c}");
                }
            }
            // The data misfit and the penalty, separately, at the closed-form solution.
            let chi2 = (&j * &closed - &y).norm_squared();
            let penalty = reg.penalty(closed.as_slice());
            let out = fit.regularization.as_ref().unwrap();
            assert!((out.data_objective - chi2).abs() < 1e-8 * chi2);
            assert!((out.penalty - penalty).abs() < 1e-8 * penalty.max(1e-12));
            assert!((fit.goodness.objective - chi2).abs() < 1e-8 * chi2);
            assert!((fit.best.objective - chi2 - penalty).abs() < 1e-8 * chi2);
            // AIC is that of the data misfit (-2 ln L of the data, k = np).
            assert!((fit.goodness.aic - fit.goodness.minus_two_log_likelihood - 2.0 * np as f64).abs() < 1e-9);
            // edf = tr(cov J'J) lies strictly between 0 and np.
            assert!(out.effective_parameters > 0.0 && out.effective_parameters < np as f64);
        }
    }

    #[test]
    fn discrepancy_rule_lands_chi_square_on_n_data() {
        let (np, nr) = (30, 60);
        let (model, _, _, truth) = blurred_field(np, nr, 0.01, 9);
        let mut config = field_config(np, nr, 0.0);
        config.regularization = Some(Regularization::smoothness(np, vec![0..np], 0.0).unwrap());
        config.weight_rule = Some(WeightRule::Discrepancy);
        let fit = estimate(&model, &config, &quiet).unwrap();
        let out = fit.regularization.as_ref().unwrap();
        let choice = out.choice.as_ref().unwrap();
        assert!(choice.bracketed, "{:?}", choice.trials);
        assert_eq!(choice.target, nr as f64);
        assert!((choice.tolerance - discrepancy::TOLERANCE_SD * (2.0 * nr as f64).sqrt()).abs() < 1e-12);
        // The reported fit is at the chosen weight, and its chi^2 on the target within the
        // search's tolerance (or the bracket collapsed to 0.5% of w, whose chi^2 change is far
        // smaller than that tolerance for this problem).
        assert_eq!(out.weight, choice.weight);
        assert!((out.data_objective - nr as f64).abs() <= choice.tolerance, "chi2 {} trials {:?}", out.data_objective, choice.trials);
        // The trials' chi^2 grows with the weight (the rule's premise), checked on the sorted trials.
        let mut t = choice.trials.clone();
        t.sort_by(|a, b| a.weight.total_cmp(&b.weight));
        assert!(t.windows(2).all(|w| w[1].chi2 >= w[0].chi2 - 1e-6), "{t:?}");
        // The smoothed field is near the truth: within 3 posterior SEs at most cells.
        let inside = (0..np)
            .filter(|&i| (fit.best.theta[i] - truth[i]).abs() <= 3.0 * fit.uncertainty.parameters[i].std_error_theta)
            .count();
        assert!(inside >= np * 9 / 10, "{inside} of {np}");
        eprintln!("discrepancy: weight {:.4e}, chi2 {:.3}, {} trials, inside {inside}/{np}", out.weight, out.data_objective, choice.trials.len());
    }

    #[test]
    fn regularisation_needs_l2_and_known_sigma_for_auto() {
        let (model, _, _, _) = blurred_field(4, 10, 0.1, 1);
        let mut config = field_config(4, 10, 0.0);
        config.regularization = Some(Regularization::ridge(&[0.0; 4], 1.0).unwrap());
        config.loss = Loss::L1;
        let e = estimate(&model, &config, &quiet).unwrap_err();
        assert!(e.to_string().contains("l2"), "{e}");
        config.loss = Loss::L2;
        config.weight_rule = Some(WeightRule::Discrepancy);
        config.noise = Some(NoiseGroups { group_of: vec![0; 10], names: vec!["y".into()], estimate: vec![true] });
        let e = estimate(&model, &config, &quiet).unwrap_err();
        assert!(e.to_string().contains("known noise sigmas"), "{e}");
        config.regularization = Some(Regularization::ridge(&[0.0; 3], 1.0).unwrap());
        config.weight_rule = None;
        config.noise = None;
        assert!(matches!(estimate(&model, &config, &quiet).unwrap_err(), EstimationError::Dimension { .. }));
    }

}
