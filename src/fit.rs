//! The fit of a problem: pick each experiment's integrator, turn the problem into an estimation
//! configuration and a residual model, run the multistart estimator, and evaluate the model at
//! the estimate. What `ident fit` and `ident check` share.

use std::time::Instant;

use crate::estimate::profile::ParameterProfile;
use serde::{Deserialize, Serialize};

use crate::estimate::{
    self, Estimate, EstimationConfig, EstimationError, LinearInequality, Loss, NoiseGroups, ParameterSpace, Regularization,
    StartPlan, StartRecord, WeightChoice, WeightRule,
};
use crate::objective::{self, Differentiation, Layout, Prediction, ProblemResiduals};
use crate::ode::{Method, Stats};
use crate::problem::{self, GradientKind, IntegratorChoice, MethodChoice, Problem, ProblemError, Sense, Sigma};
use crate::stiffness::{StiffnessAnalysis, StiffnessError};

/// Command-line overrides of the problem's `[fit]` table.
#[derive(Debug, Clone, Copy, Default)]
pub struct Overrides {
    pub starts: Option<usize>,
    pub seed: Option<u64>,
    pub gradient: Option<GradientKind>,
}

#[derive(Debug, thiserror::Error)]
pub enum FitError {
    #[error(transparent)]
    Problem(#[from] ProblemError),
    #[error("experiment \"{experiment}\": stiffness analysis at the initial values: {source}")]
    Stiffness { experiment: String, source: StiffnessError },
    #[error("{0}")]
    Estimation(#[from] EstimationError),
    #[error("the problem has no estimated parameters: nothing to fit")]
    NothingToFit,
    #[error("gradient \"adjoint\" gives the objective's gradient, not the residuals' Jacobian that method \"lm\" needs; use method \"lbfgs\" or \"auto\"")]
    AdjointWithLm,
    #[error("at the estimate: {0}")]
    Final(String),
}

/// Everything a report needs about a finished fit.
pub struct FitRun {
    pub estimate: Estimate,
    /// Per experiment: the integrator used and the stiffness analysis at the initial values.
    pub methods: Vec<Method>,
    pub analyses: Vec<StiffnessAnalysis>,
    /// Per experiment: the observables at the estimate.
    pub predictions: Vec<Prediction>,
    /// Weighted residuals at the estimate, in the order of `objective::slots`.
    pub residuals: Vec<f64>,
    pub slots: Vec<objective::Slot>,
    /// Integrator work of the whole fit (every start, every evaluation, the warm-up's included).
    pub work: Stats,
    /// The warm-up phase's tolerance and integrator work, when the starts had one.
    pub warm_up: Option<WarmUp>,
    pub gradient: GradientKind,
    /// The local optimiser and why it was chosen.
    pub optimiser: OptimiserChoice,
    pub starts: usize,
    pub seed: u64,
    pub wall_s: f64,
}

/// Problems with at least this many estimated parameters get L-BFGS on the adjoint gradient
/// when method or gradient is "auto"; below it Levenberg-Marquardt on forward sensitivities.
/// Measured on the nozzle wall with per-cell conductivities (`benches/optimiser_crossover.py`,
/// benches/README.md section 7), one thread, CPU time: LM converges in 5 to 9 iterations, each
/// forming the Jacobian (one sensitivity direction per parameter); L-BFGS, seeded with the
/// Gauss-Newton matrix every 20 iterations (`local_fit`), in 19 to 21, each one adjoint gradient.
/// LM took 1.02 times L-BFGS's time at 20 parameters, 1.52 at 40, 2.86 at 100 and 3.25 at 300:
/// the two are even at 20, and the switch sits between that and 40, where L-BFGS is clearly
/// ahead. The number of residuals does not move it: both methods' time is integration.
pub const LBFGS_CROSSOVER: usize = 30;

/// The optimiser and gradient a fit runs with, and the reason in words for the report.
#[derive(Debug, Clone, PartialEq)]
pub struct OptimiserChoice {
    pub method: estimate::Method,
    pub gradient: GradientKind,
    pub reason: String,
}

/// Resolves `[fit] method` and `gradient` ("auto" or not given) for a problem with `n_params`
/// estimated parameters.
pub fn choose_optimiser(method: Option<MethodChoice>, gradient: Option<GradientKind>, n_params: usize) -> Result<OptimiserChoice, FitError> {
    use estimate::Method::{Lbfgs, Lm};
    let by_size = || {
        if n_params >= LBFGS_CROSSOVER {
            (Lbfgs, format!("{n_params} estimated parameters, at least the crossover of {LBFGS_CROSSOVER} measured for L-BFGS on the adjoint against LM on forward sensitivities"))
        } else {
            (Lm, format!("{n_params} estimated parameters, below the crossover of {LBFGS_CROSSOVER} measured for L-BFGS on the adjoint against LM on forward sensitivities"))
        }
    };
    let (method, reason) = match (method, gradient) {
        (Some(MethodChoice::Lm), Some(GradientKind::Adjoint)) => return Err(FitError::AdjointWithLm),
        (Some(MethodChoice::Lm), _) => (Lm, "method \"lm\" in the problem file".to_string()),
        (Some(MethodChoice::Lbfgs), _) => (Lbfgs, "method \"lbfgs\" in the problem file".to_string()),
        (None | Some(MethodChoice::Auto), Some(GradientKind::Adjoint)) => {
            (Lbfgs, "the adjoint gives the objective's gradient, not the Jacobian LM needs".to_string())
        }
        (None, Some(GradientKind::Auto)) | (Some(MethodChoice::Auto), _) => by_size(),
        (None, _) => (Lm, "the default".to_string()),
    };
    let gradient = match (method, gradient) {
        (Lm, None | Some(GradientKind::Auto)) => GradientKind::Forward,
        (Lbfgs, None | Some(GradientKind::Auto)) => GradientKind::Adjoint,
        (_, Some(g)) => g,
    };
    Ok(OptimiserChoice { method, gradient, reason })
}

/// The warm-up phase of the starts (see `estimate`): LM on residuals integrated at a looser
/// tolerance before the full-accuracy phase.
#[derive(Debug, Clone, Copy)]
pub struct WarmUp {
    pub rtol: f64,
    pub atol: f64,
    pub work: Stats,
}

/// Fits `problem`; `progress` is called with the number of finished starts.
pub fn fit(problem: &Problem, overrides: Overrides, progress: &(dyn Fn(usize) + Sync)) -> Result<FitRun, FitError> {
    fit_then(problem, overrides, progress, |_, _, _| Ok(())).map(|(run, ())| run)
}

/// The profile likelihood of every estimated parameter around the fit of `problem` (see
/// `estimate::profile`): the fit, then the profiles; `progress` is called with the number of
/// finished starts, then `profile_progress` with the number of sides profiled (two a parameter).
pub fn profile(
    problem: &Problem,
    overrides: Overrides,
    progress: &(dyn Fn(usize) + Sync),
    profile_progress: &(dyn Fn(usize) + Sync),
) -> Result<(FitRun, Vec<ParameterProfile>), FitError> {
    fit_then(problem, overrides, progress, |model, config, estimate| {
        Ok(estimate::profile::profile(model, config, estimate, profile_progress)?)
    })
}

/// The parametric bootstrap around the fit of `problem` (see `estimate::bootstrap`): the fit,
/// then `settings.runs` refits of datasets simulated at the estimate; `progress` is called with
/// the number of finished starts, then `bootstrap_progress` with the number of refits ended.
pub fn bootstrap(
    problem: &Problem,
    overrides: Overrides,
    settings: estimate::bootstrap::Settings,
    progress: &(dyn Fn(usize) + Sync),
    bootstrap_progress: &(dyn Fn(usize) + Sync),
) -> Result<(FitRun, estimate::bootstrap::Bootstrap, f64), FitError> {
    fit_then(problem, overrides, progress, |model, config, estimate| {
        let clock = Instant::now();
        let b = estimate::bootstrap::bootstrap(model, config, estimate, settings, bootstrap_progress)?;
        Ok((b, clock.elapsed().as_secs_f64()))
    })
    .map(|(run, (b, wall_s))| (run, b, wall_s))
}

/// The fit (every start, in this process), then `after` with the residual model, the
/// estimator's configuration and the estimate (the fit's wall time excludes `after`).
fn fit_then<T>(
    problem: &Problem,
    overrides: Overrides,
    progress: &(dyn Fn(usize) + Sync),
    after: impl FnOnce(&ProblemResiduals, &EstimationConfig, &Estimate) -> Result<T, FitError>,
) -> Result<(FitRun, T), FitError> {
    let prepared = prepare(problem, overrides, None)?;
    let units = prepared.run_units(&prepared.all_units(), progress);
    let run = prepared.finish(units)?;
    let then = after(&prepared.model, &prepared.config, &run.estimate)?;
    Ok((run, then))
}

/// One start of a fit: the unit of work that a shard runs and a merge collects. Its integrator
/// work is its own (each unit integrates on a residual model of its own), so that the sum over
/// the units of any set of shards is the work of the unsharded fit.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct FitUnit {
    pub record: StartRecord,
    pub work: Stats,
    pub warm_up_work: Stats,
}

/// What precedes the units of a fit and is the same in every process that runs some of them:
/// the penalty weight's choice (a search of single-start fits, when a rule chooses it) and its
/// integrator work. A merge takes it from the shards instead of searching again.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct PlanRecord {
    pub weight_choice: Option<WeightChoice>,
    pub work: Stats,
    pub warm_up_work: Stats,
}

/// The whole fit of one problem as units: the unit of work of `compare` and `check`.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ProblemFit {
    pub plan: PlanRecord,
    pub units: Vec<FitUnit>,
}

impl ProblemFit {
    /// Whether a stop request cut it short (a start stopped or never begun).
    pub fn interrupted(&self, starts: usize) -> bool {
        self.units.len() < starts || self.units.iter().any(|u| u.record.outcome.as_ref().is_ok_and(|f| f.interrupted))
    }
}

/// Every start of `problem`, as units.
pub fn fit_units(problem: &Problem, overrides: Overrides, progress: &(dyn Fn(usize) + Sync)) -> Result<ProblemFit, FitError> {
    let prepared = prepare(problem, overrides, None)?;
    let units = prepared.run_units(&prepared.all_units(), progress);
    Ok(ProblemFit { plan: prepared.plan_record.clone(), units })
}

/// The fit of `problem` from its units (`fit_units` here or in a shard).
pub fn finish_fit(problem: &Problem, overrides: Overrides, fit: &ProblemFit) -> Result<FitRun, FitError> {
    finish_prepared(problem, overrides, fit).map(|(_, run)| run)
}

/// The fit of `problem` from its units, with the problem as prepared for what follows the fit
/// (a profile, a bootstrap: its residual model and configuration).
pub fn finish_prepared<'p>(problem: &'p Problem, overrides: Overrides, fit: &ProblemFit) -> Result<(Prepared<'p>, FitRun), FitError> {
    let prepared = prepare(problem, overrides, Some(&fit.plan))?;
    let run = prepared.finish(fit.units.clone())?;
    Ok((prepared, run))
}

/// A problem made ready to fit: its integrators, its residual model, the optimiser and the
/// estimator's plan of the starts.
pub struct Prepared<'p> {
    problem: &'p Problem,
    /// The residual model of the plan and of the statistics at the end.
    pub model: ProblemResiduals<'p>,
    methods: Vec<Method>,
    analyses: Vec<StiffnessAnalysis>,
    interpolate_stiff: Vec<bool>,
    differentiation: Differentiation,
    choice: OptimiserChoice,
    /// The estimator's configuration before the plan (a weight rule still to apply).
    pub config: EstimationConfig,
    /// The plan the units run with.
    pub plan: StartPlan,
    /// The plan the statistics use: rebuilt from `plan_record`, as a merge does.
    finishing: StartPlan,
    pub plan_record: PlanRecord,
    starts: usize,
    seed: u64,
    clock: Instant,
}

/// The fit of `problem` made ready: the integrators chosen, the configuration built and the
/// plan made, or, given `plan` (from the shards of the same fit), taken from it.
pub fn prepare<'p>(problem: &'p Problem, overrides: Overrides, plan: Option<&PlanRecord>) -> Result<Prepared<'p>, FitError> {
    let clock = Instant::now();
    problem.require_data()?;
    let requested = overrides.gradient.or(problem.fit.gradient);
    let choice = choose_optimiser(problem.fit.method, requested, problem.estimated().len())?;
    let gradient = choice.gradient;
    // The Jacobian (for LM, and for the uncertainty at an L-BFGS estimate) by forward
    // sensitivities unless finite differences were asked for.
    let differentiation = match gradient {
        GradientKind::Fd => Differentiation::FiniteDifferences,
        _ => Differentiation::Forward,
    };
    let (methods, analyses, interpolate_stiff) = integrators(problem)?;
    let model = residual_model(problem, &methods, &interpolate_stiff, differentiation, gradient);
    let starts = overrides.starts.unwrap_or(problem.fit.starts);
    let seed = overrides.seed.unwrap_or(problem.fit.seed);
    let mut config = configuration(problem, &model, starts, seed)?;
    config.method = choice.method;
    let (plan, plan_record) = match plan {
        None => {
            let plan = estimate::plan(&model, &config)?;
            let record = PlanRecord {
                weight_choice: plan.weight_choice.clone(),
                work: model.work(),
                warm_up_work: model.warm_up_work(),
            };
            (plan, record)
        }
        Some(record) => (settled_plan(&config, record)?, record.clone()),
    };
    // The statistics use the plan as a merge rebuilds it from the record, in this process too:
    // one path to the estimate, whoever ran the units.
    let mut finishing = settled_plan(&config, &plan_record)?;
    finishing.fallback = plan.fallback.clone();
    Ok(Prepared { problem, model, methods, analyses, interpolate_stiff, differentiation, choice, config, plan, finishing, plan_record, starts, seed, clock })
}

/// The plan of `config` with the penalty's weight of `record` (when a rule chose one).
fn settled_plan(config: &EstimationConfig, record: &PlanRecord) -> Result<StartPlan, FitError> {
    let mut settled = EstimationConfig { weight_rule: None, ..config.clone() };
    if let (Some(r), Some(choice)) = (&config.regularization, &record.weight_choice) {
        settled.regularization = Some(r.with_weight(choice.weight).map_err(|e| EstimationError::Invalid(format!("fit.regularization: {e}")))?);
    }
    Ok(StartPlan::new(settled, record.weight_choice.clone())?)
}

impl Prepared<'_> {
    /// Every start's index.
    pub fn all_units(&self) -> Vec<usize> {
        self.plan.all_units()
    }

    /// The starts `indices`, in parallel, each on a residual model of its own; `progress` is
    /// called with the number finished. Starts a stop request kept from beginning are absent.
    pub fn run_units(&self, indices: &[usize], progress: &(dyn Fn(usize) + Sync)) -> Vec<FitUnit> {
        use rayon::prelude::*;
        let done = std::sync::atomic::AtomicUsize::new(0);
        let units: Vec<Option<FitUnit>> = indices
            .par_iter()
            .map(|&i| {
                if crate::interrupt::requested() {
                    return None;
                }
                let model = residual_model(self.problem, &self.methods, &self.interpolate_stiff, self.differentiation, self.choice.gradient);
                let record = self.plan.run_unit(&model, i);
                progress(done.fetch_add(1, std::sync::atomic::Ordering::SeqCst) + 1);
                Some(FitUnit { record, work: model.work(), warm_up_work: model.warm_up_work() })
            })
            .collect();
        units.into_iter().flatten().collect()
    }

    /// The fit from its units' results (all of them, or what an interruption or a partial
    /// merge left: the missing starts are reported unfinished): the statistics of the best
    /// start, the model at the estimate, the work of the plan, the units and this step.
    pub fn finish(&self, mut units: Vec<FitUnit>) -> Result<FitRun, FitError> {
        units.sort_by_key(|u| u.record.index);
        let before = self.model.work();
        let before_warm_up = self.model.warm_up_work();
        let records: Vec<StartRecord> = units.iter().map(|u| u.record.clone()).collect();
        let unfinished = estimate::multistart::unfinished(&self.all_units(), &records);
        let estimate = estimate::statistics::estimate_from_units(&self.model, &self.finishing, records, unfinished)?;
        let predictions = self.model.predictions(&estimate.best.p, false).map_err(FitError::Final)?;
        let residuals = self.model.residuals(&predictions);
        let wall_s = self.clock.elapsed().as_secs_f64();
        let mut work = self.plan_record.work;
        let mut warm_up_work = self.plan_record.warm_up_work;
        for u in &units {
            work += u.work;
            warm_up_work += u.warm_up_work;
        }
        work += self.model.work() - before;
        warm_up_work += self.model.warm_up_work() - before_warm_up;
        let config = &self.finishing.config;
        Ok(FitRun {
            estimate,
            methods: self.methods.clone(),
            analyses: self.analyses.clone(),
            predictions,
            residuals,
            slots: self.model.slots().to_vec(),
            work,
            warm_up: self
                .model
                .warm_up_options()
                .filter(|_| config.warm_up)
                .map(|o| WarmUp { rtol: o.rtol, atol: o.atol, work: warm_up_work }),
            gradient: self.choice.gradient,
            optimiser: self.choice.clone(),
            starts: self.starts,
            seed: self.seed,
            wall_s,
        })
    }
}

/// The residual model the estimator fits: `problem`'s residuals with its integrators, the
/// adjoint offered when that is the gradient, and the warm-up twin.
fn residual_model<'p>(
    problem: &'p Problem,
    methods: &[Method],
    interpolate_stiff: &[bool],
    differentiation: Differentiation,
    gradient: GradientKind,
) -> ProblemResiduals<'p> {
    ProblemResiduals::new(problem, methods.to_vec(), differentiation)
        .interpolating_stiff(interpolate_stiff.to_vec())
        .with_adjoint(gradient == GradientKind::Adjoint)
        .with_max_steps(fit_max_steps(problem.solver.rtol))
        .with_warm_up()
}

/// The most steps one integration of a start may take at rtol 1e-8 and looser (a steady state's
/// search counts as one; `fit_max_steps` for tighter tolerances).
/// An evaluation of the shipped problems takes at most a few thousand (Brannmark_JBC2010's eight
/// pre-equilibrated experiments about 600 each, Elowitz_Nature2000's oscillator 200 to 900); far
/// from the fit a start meets parameters where the model is so stiff or fast that one
/// integration would take millions, and each such trial point is a rejected step whatever it
/// costs. Over the limit the evaluation fails: a rejected step, or the start's failure when it
/// is its first. Measured on Brannmark_JBC2010's 20 starts (seed 1, one thread): with 50000 the
/// two starts that end at the damping limit took 1.16 and 0.69 million steps, 39 and 27 s of
/// the fit's 112 s, and the start that failed took 14 s before its first full-accuracy evaluation
/// failed; with 10000 (AMICI's default too) 12 and 17 s, the fit 83 s, the failed start a fit
/// (-ln L 254.8), one of the two at 182.5 instead of 250.5, the other sixteen at the same -ln L.
const FIT_MAX_STEPS: usize = 10_000;

/// The step limit at `rtol`: `FIT_MAX_STEPS`, raised for a tolerance tighter than 1e-8 as the
/// steps of a fifth-order method grow, by (1e-8 / rtol)^(1/5). ex5 (dopri5) takes 1936 steps at
/// its rtol 1e-8 and 12088 at 1e-12, 6.2 times as many where the rule allows 6.3.
fn fit_max_steps(rtol: f64) -> usize {
    let growth = (1e-8 / rtol).powf(0.2).max(1.0);
    (FIT_MAX_STEPS as f64 * growth).min(5e6) as usize
}

/// The problem's residuals as the estimator sees them, with each experiment's integrator: the
/// problem's choice, or for "auto" the stiffness analysis at the initial values (which also goes
/// into the report).
pub fn residuals(problem: &Problem, differentiation: Differentiation) -> Result<(ProblemResiduals<'_>, Vec<Method>, Vec<StiffnessAnalysis>), FitError> {
    let (methods, analyses, interpolate_stiff) = integrators(problem)?;
    let model = ProblemResiduals::new(problem, methods.clone(), differentiation).interpolating_stiff(interpolate_stiff);
    Ok((model, methods, analyses))
}

/// Each experiment's integrator and stiffness analysis at the initial values, and whether its
/// stiff states may be interpolated.
fn integrators(problem: &Problem) -> Result<(Vec<Method>, Vec<StiffnessAnalysis>, Vec<bool>), FitError> {
    let estimated = problem.estimated();
    if estimated.is_empty() {
        return Err(FitError::NothingToFit);
    }
    let layout = Layout::new(problem);
    let initial: Vec<f64> = estimated.iter().map(|p| p.initial).collect();
    let mut methods = Vec::new();
    let mut analyses = Vec::new();
    for exp in &problem.experiments {
        let (p, x0) = layout.apply(exp, &initial);
        let analysis = objective::analyse(problem, exp, &p, &x0)
            .map_err(|source| FitError::Stiffness { experiment: exp.name.clone(), source })?;
        methods.push(match problem.solver.integrator {
            IntegratorChoice::Auto => analysis.integrator,
            IntegratorChoice::Method(m) => m,
        });
        analyses.push(analysis);
    }

    let interpolate_stiff: Vec<bool> = problem
        .experiments
        .iter()
        .zip(&analyses)
        .map(|(exp, a)| {
            let (p, x0) = layout.apply(exp, &initial);
            objective::observes_only_slow_states(exp, &p, &x0, a.h_accuracy)
        })
        .collect();
    Ok((methods, analyses, interpolate_stiff))
}

/// The estimator's view of the problem: parameter spaces, constraints, loss, noise groups.
pub fn configuration(
    problem: &Problem,
    residuals: &ProblemResiduals,
    starts: usize,
    seed: u64,
) -> Result<EstimationConfig, EstimationError> {
    let estimated = problem.estimated();
    let parameters: Vec<ParameterSpace> = estimated
        .iter()
        .map(|p| ParameterSpace {
            name: p.name.clone(),
            initial: p.initial,
            // Estimated parameters always have bounds (checked when the problem was loaded).
            lower: p.lower.unwrap_or(f64::NEG_INFINITY),
            upper: p.upper.unwrap_or(f64::INFINITY),
            scale: match p.scale {
                problem::Scale::Lin => estimate::Scale::Lin,
                problem::Scale::Log => estimate::Scale::Log10,
            },
        })
        .collect();
    let mut config = EstimationConfig::new(parameters, estimate::ResidualModel::n_residuals(residuals));
    config.constraints = problem.constraints.iter().map(|c| inequality(problem, c)).collect();
    config.loss = match problem.fit.loss {
        problem::Loss::L2 => Loss::L2,
        problem::Loss::L1 => Loss::L1,
        problem::Loss::Huber => Loss::Huber { delta: problem.fit.huber_delta },
    };
    config.start_distributions = estimated.iter().map(|p| p.start_prior.map(start_distribution)).collect();
    config.noise = noise_groups(problem, residuals.slots());
    config.sigma = residuals.sigmas();
    config.starts = starts;
    config.seed = seed;
    config.max_iter = problem.fit.max_iter;
    config.warm_up = problem.fit.warm_up;
    if let Some(r) = &problem.fit.regularization {
        // "auto" starts its search from a weight of its own (weight 0 here asks for it).
        let weight = r.weight.unwrap_or(0.0);
        let n = config.parameters.len();
        let penalty = match r.kind {
            problem::RegularizationKind::Smoothness => Regularization::smoothness(n, r.groups.clone(), weight),
            problem::RegularizationKind::Ridge => {
                let scales: Vec<estimate::Scale> = config.parameters.iter().map(|q| q.scale).collect();
                let p0: Vec<f64> = config.parameters.iter().map(|q| q.initial).collect();
                Regularization::ridge(&estimate::scale::to_optimiser(&scales, &p0), weight)
            }
        };
        config.regularization = Some(
            penalty.map_err(|e| EstimationError::Invalid(format!("fit.regularization: {e}")))?,
        );
        config.weight_rule = r.weight.is_none().then_some(WeightRule::Evidence);
    }
    Ok(config)
}

/// A PEtab initialization prior as the distribution the multistart draws from.
fn start_distribution(prior: problem::petab::Prior) -> estimate::start_distribution::StartDistribution {
    use estimate::start_distribution::{Shape, StartDistribution, Variable};
    use problem::petab::{prior::PetabScale, PriorKind as K};
    let (a, b) = (prior.a, prior.b);
    let on_scale = match prior.scale {
        PetabScale::Lin => Variable::Natural,
        PetabScale::Ln => Variable::Ln,
        PetabScale::Log10 => Variable::Log10,
    };
    let (shape, of) = match prior.kind {
        K::Uniform => (Shape::Uniform { lower: a, upper: b }, Variable::Natural),
        K::Normal => (Shape::Normal { mean: a, sd: b }, Variable::Natural),
        K::Laplace => (Shape::Laplace { location: a, scale: b }, Variable::Natural),
        K::LogNormal => (Shape::Normal { mean: a, sd: b }, Variable::Ln),
        K::LogLaplace => (Shape::Laplace { location: a, scale: b }, Variable::Ln),
        K::ParameterScaleUniform => (Shape::Uniform { lower: a, upper: b }, on_scale),
        K::ParameterScaleNormal => (Shape::Normal { mean: a, sd: b }, on_scale),
        K::ParameterScaleLaplace => (Shape::Laplace { location: a, scale: b }, on_scale),
    };
    StartDistribution { shape, of }
}

/// `sum c_i p_i (>= | <=) b` as `a . theta >= b` over the estimated parameters; fixed listed
/// parameters move to the right-hand side.
fn inequality(problem: &Problem, c: &problem::Constraint) -> LinearInequality {
    let estimated = problem.estimated();
    let sign = match c.sense {
        Sense::Ge => 1.0,
        Sense::Le => -1.0,
    };
    let mut coefficients = vec![0.0; estimated.len()];
    let mut bound = c.rhs;
    for (name, coeff) in &c.terms {
        match estimated.iter().position(|p| &p.name == name) {
            Some(k) => coefficients[k] += coeff,
            None => {
                let value = problem.parameters.iter().find(|p| &p.name == name).map_or(0.0, |p| p.initial);
                bound -= coeff * value;
            }
        }
    }
    LinearInequality {
        coefficients: coefficients.into_iter().map(|a| sign * a).collect(),
        lower_bound: sign * bound,
        label: c.expr.clone(),
    }
}

/// One noise group per output whose sigma is estimated (shared by the experiments observing it),
/// and one for all fixed-sigma residuals.
fn noise_groups(problem: &Problem, slots: &[objective::Slot]) -> Option<NoiseGroups> {
    let mut names: Vec<String> = Vec::new();
    let mut group_of = Vec::with_capacity(slots.len());
    for s in slots {
        let obs = &problem.experiments[s.experiment].observables[s.observable];
        let name = match obs.sigma {
            Sigma::Estimate => format!("sigma.{}", obs.output),
            Sigma::Fixed(_) | Sigma::Output(_) => String::new(),
        };
        let g = match names.iter().position(|n| *n == name) {
            Some(g) => g,
            None => {
                names.push(name);
                names.len() - 1
            }
        };
        group_of.push(g);
    }
    let estimate: Vec<bool> = names.iter().map(|n| !n.is_empty()).collect();
    if !estimate.iter().any(|&e| e) {
        return None;
    }
    let names = names.into_iter().map(|n| if n.is_empty() { "fixed sigma".to_string() } else { n }).collect();
    Some(NoiseGroups { group_of, names, estimate })
}

#[cfg(test)]
mod tests {
    use super::*;
    use estimate::Method::{Lbfgs, Lm};

    /// 10000 down to rtol 1e-8; at 1e-12 (1e4 tighter) 10^(4/5) = 6.31 times that.
    #[test]
    fn the_step_limit_grows_with_a_tighter_tolerance() {
        assert_eq!(fit_max_steps(1e-6), 10_000);
        assert_eq!(fit_max_steps(1e-8), 10_000);
        let tight = fit_max_steps(1e-12);
        assert!((63_000..63_200).contains(&tight), "{tight}");
    }

    /// Every combination of `[fit] method` and `gradient` (given or not) resolves as the
    /// documentation of `choose_optimiser` and SPEC.md say; only lm with the adjoint is refused.
    #[test]
    fn optimiser_choice_follows_method_gradient_and_size() {
        use GradientKind::{Adjoint, Auto, Fd, Forward};
        let small = LBFGS_CROSSOVER - 1;
        let large = LBFGS_CROSSOVER;
        let cases = [
            (None, None, small, Lm, Forward),
            (None, None, large, Lm, Forward),
            (None, Some(Fd), large, Lm, Fd),
            (None, Some(Adjoint), small, Lbfgs, Adjoint),
            (None, Some(Auto), small, Lm, Forward),
            (None, Some(Auto), large, Lbfgs, Adjoint),
            (Some(MethodChoice::Lm), None, large, Lm, Forward),
            (Some(MethodChoice::Lm), Some(Auto), large, Lm, Forward),
            (Some(MethodChoice::Lbfgs), None, small, Lbfgs, Adjoint),
            (Some(MethodChoice::Lbfgs), Some(Forward), small, Lbfgs, Forward),
            (Some(MethodChoice::Auto), None, small, Lm, Forward),
            (Some(MethodChoice::Auto), None, large, Lbfgs, Adjoint),
            (Some(MethodChoice::Auto), Some(Adjoint), small, Lbfgs, Adjoint),
        ];
        for (method, gradient, n, want_method, want_gradient) in cases {
            let c = choose_optimiser(method, gradient, n).unwrap();
            assert_eq!((c.method, c.gradient), (want_method, want_gradient), "{method:?} {gradient:?} n = {n}");
            assert!(!c.reason.is_empty());
        }
        assert!(matches!(choose_optimiser(Some(MethodChoice::Lm), Some(Adjoint), 2), Err(FitError::AdjointWithLm)));
    }
}
