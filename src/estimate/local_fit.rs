//! The local fit: one start's run from its start point to a minimum, by Levenberg-Marquardt or
//! projected L-BFGS, in one or two phases (the warm-up twin first, see the parent module), with
//! the closed-form noise-scale update alternating with the optimiser when a scale is estimated.
//!
//! A local fit is a pure function of the model, the configuration and its start point: it is the
//! unit of work of the multistart (and of a profile point and a bootstrap refit), and what a
//! shard of a multistart stores. It checks the stop request (`crate::interrupt`) at every
//! iteration of either optimiser and then ends where it stands, marked `interrupted`: its
//! iterate is the best point so far (both optimisers accept only steps that lower the
//! objective).

use argmin::core::{Executor, Jacobian, Operator, State, TerminationReason};
use nalgebra::{DMatrix, DVector};

use super::bounded_step::FeasibleSet;
use super::hierarchical;
use super::levenberg_marquardt::{LevenbergMarquardt, LmState, Memory, ProfiledScales, Termination};
use super::{lbfgs, robust, scale, Counters, EstimationConfig, Evaluation, EvaluationError, LocalFit, Loss, Method, Regularization, ResidualModel, Scale, WARM_UP_TOLERANCES};
/// Relative change of the noise scales between alternation rounds that ends the alternation.
const NOISE_TOLERANCE: f64 = 1e-9;
const NOISE_ROUNDS: usize = 100;

pub(super) fn solver(config: &EstimationConfig, feasible: FeasibleSet) -> Result<LevenbergMarquardt, String> {
    let t = config.tolerances;
    LevenbergMarquardt::new(config.loss, feasible)
        .with_tol_gradient(t.gradient)
        .and_then(|s| s.with_tol_step(t.step))
        .and_then(|s| s.with_tol_objective(t.objective))
        .map(|s| s.with_objective_steps(t.objective_steps))
        .map_err(|e| e.to_string())
}

/// The argmin problem: theta -> weighted residuals r_i / s_i (s_i the current estimate of the
/// residual's noise scale, 1 where sigma is fixed) and their Jacobian in theta.
struct WeightedResiduals<'a> {
    model: &'a dyn ResidualModel,
    scales: &'a [Scale],
    divisor: Vec<f64>,
    /// Its rows sqrt(w) (L theta - b) follow the data residuals.
    regularization: Option<&'a Regularization>,
    /// The Jacobian (natural units) computed with the latest residuals, and where.
    jacobian_cache: std::sync::Mutex<Option<(DVector<f64>, DMatrix<f64>)>>,
    /// The profiled row groups of the latest evaluation with a Jacobian, and where.
    profiled: std::sync::Mutex<Option<(DVector<f64>, Vec<Vec<usize>>)>>,
}

impl WeightedResiduals<'_> {
    fn evaluate(
        &self,
        theta: &DVector<f64>,
        jacobian: bool,
    ) -> Result<Evaluation, argmin::core::Error> {
        let p = scale::to_natural(self.scales, theta.as_slice());
        let e = self
            .model
            .evaluate(&p, jacobian)
            .map_err(|e| argmin::core::Error::msg(e.message))?;
        let n = self.model.n_residuals();
        if e.residuals.len() != n {
            return Err(argmin::core::Error::msg(format!(
                "the model returned {} residuals, expected {n}",
                e.residuals.len()
            )));
        }
        if let Some(i) = e.residuals.iter().position(|v| !v.is_finite()) {
            return Err(argmin::core::Error::msg(format!(
                "residual {i} is not finite at p = {p:?}"
            )));
        }
        if e.jacobian.is_some() {
            *self.profiled.lock().unwrap_or_else(|p| p.into_inner()) = Some((theta.clone(), e.profiled.clone()));
        }
        Ok(e)
    }
}

impl Operator for WeightedResiduals<'_> {
    type Param = DVector<f64>;
    type Output = DVector<f64>;

    fn apply(&self, theta: &DVector<f64>) -> Result<DVector<f64>, argmin::core::Error> {
        let joint = self.model.jacobian_with_residuals();
        let e = self.evaluate(theta, joint)?;
        if let Some(j) = &e.jacobian {
            *self.jacobian_cache.lock().unwrap_or_else(|p| p.into_inner()) = Some((theta.clone(), j.clone()));
        }
        let data = e.residuals.component_div(&DVector::from_column_slice(&self.divisor));
        Ok(match self.regularization {
            None => data,
            Some(reg) => {
                let rows = reg.rows(theta.as_slice());
                DVector::from_iterator(data.len() + rows.len(), data.iter().chain(rows.iter()).copied())
            }
        })
    }
}

impl Jacobian for WeightedResiduals<'_> {
    type Param = DVector<f64>;
    type Jacobian = DMatrix<f64>;

    fn jacobian(&self, theta: &DVector<f64>) -> Result<DMatrix<f64>, argmin::core::Error> {
        let cached = self.jacobian_cache.lock().unwrap_or_else(|p| p.into_inner()).take();
        let j = match cached {
            Some((at, j)) if at == *theta => j,
            _ => self
                .evaluate(theta, true)?
                .jacobian
                .ok_or_else(|| argmin::core::Error::msg("the model returned no Jacobian"))?,
        };
        let (n, m) = (self.model.n_residuals(), theta.len());
        if j.shape() != (n, m) {
            return Err(argmin::core::Error::msg(format!(
                "the model returned a {:?} Jacobian, expected ({n}, {m})",
                j.shape()
            )));
        }
        if !j.iter().all(|v| v.is_finite()) {
            return Err(argmin::core::Error::msg("the Jacobian is not finite"));
        }
        let dp = scale::derivatives(self.scales, theta.as_slice());
        let data = DMatrix::from_fn(n, m, |i, k| j[(i, k)] * dp[k] / self.divisor[i]);
        Ok(match self.regularization {
            None => data,
            Some(reg) => {
                let rows = reg.row_jacobian();
                let mut both = data.resize_vertically(n + rows.nrows(), 0.0);
                both.rows_mut(n, rows.nrows()).copy_from(&rows);
                both
            }
        })
    }
}

impl ProfiledScales for WeightedResiduals<'_> {
    /// The model's groups, while its rows reach LM as they are: a noise scale's divisor or a
    /// penalty's rows would change what the rows are.
    fn profiled_groups(&self, theta: &DVector<f64>) -> Vec<Vec<usize>> {
        if self.regularization.is_some() || self.divisor.iter().any(|&d| d != 1.0) {
            return Vec::new();
        }
        match &*self.profiled.lock().unwrap_or_else(|p| p.into_inner()) {
            Some((at, groups)) if at == theta => groups.clone(),
            _ => Vec::new(),
        }
    }
}

/// One start: the warm-up phase on the model's twin when there is one, then the full phase from
/// where the warm-up ended (see the module documentation).
pub(crate) fn run_start(
    model: &dyn ResidualModel,
    config: &EstimationConfig,
    feasible: &FeasibleSet,
    theta0: DVector<f64>,
) -> Result<LocalFit, String> {
    let Some(split) = hierarchical::Split::new(model, config) else {
        return run_phases(model, config, feasible, theta0);
    };
    let scales: Vec<Scale> = config.parameters.iter().map(|q| q.scale).collect();
    let start = scale::to_natural(&scales, theta0.as_slice());
    let outer_config = split.outer_config(config);
    let outer = split.outer_model(model, config, &start);
    let theta0 = DVector::from_vec(split.outer_part(theta0.as_slice()));
    let fit = run_phases(&outer, &outer_config, &super::multistart::feasible_set(&outer_config), theta0)?;
    outer.restate(config, fit)
}

/// The start's phases on `model` (see [`run_start`]).
fn run_phases(
    model: &dyn ResidualModel,
    config: &EstimationConfig,
    feasible: &FeasibleSet,
    theta0: DVector<f64>,
) -> Result<LocalFit, String> {
    let twin = model.warm_up().filter(|_| config.warm_up);
    let Some(twin) = twin else {
        return local_fit(model, config, feasible, theta0, None).map(|(fit, _)| fit);
    };
    let warm_config = EstimationConfig { tolerances: WARM_UP_TOLERANCES, ..config.clone() };
    // A failed warm-up (its first evaluation failed, say) is not the start's failure: the full
    // phase then begins at the start point. Its few evaluations are not in the LM counters (the
    // integrator's counters have them).
    let (start, spent, memory) = match local_fit(twin, &warm_config, feasible, theta0.clone(), None) {
        // Stopped during the warm-up: the start ends where the warm-up stood (its objective is
        // the twin's), and a rerun of the unit begins again from its start point.
        Ok((mut w, _)) if w.interrupted => {
            w.warm_up = w.counters;
            w.termination = format!("{} (in the warm-up phase)", w.termination);
            return Ok(w);
        }
        Ok((w, memory)) => (DVector::from_vec(w.theta), w.counters, memory),
        Err(_) => (theta0, Counters::default(), None),
    };
    // One budget for the start: the full phase gets what the warm-up left, and at least one
    // iteration, so that a start that spent it all still ends evaluated at full accuracy.
    let left = (config.max_iter as u64).saturating_sub(spent.iterations).max(1) as usize;
    // The full phase begins with the warm-up's damping and secant (`levenberg_marquardt::Memory`):
    // measured on the PEtab benchmark problems (20 starts, seed 1), 18 % fewer integration steps
    // for Boehm_JProteomeRes2014, 14 % for Elowitz_Nature2000, 19 % for Brannmark_JBC2010.
    let (mut fit, _) = local_fit(model, &EstimationConfig { max_iter: left, ..config.clone() }, feasible, start, memory)?;
    fit.counters += spent;
    fit.warm_up = spent;
    Ok(fit)
}

/// One phase of a start with the configured optimiser.
fn local_fit(
    model: &dyn ResidualModel,
    config: &EstimationConfig,
    feasible: &FeasibleSet,
    theta0: DVector<f64>,
    carried: Option<Memory>,
) -> Result<(LocalFit, Option<Memory>), String> {
    match config.method {
        Method::Lm => local_fit_lm(model, config, feasible, theta0, carried),
        Method::Lbfgs => local_fit_lbfgs(model, config, feasible, theta0).map(|fit| (fit, None)),
    }
}

/// The argmin problem of L-BFGS: theta -> (F, grad F) with F = sum phi(r_i / s_i), the
/// gradient by the model's transposed product (its adjoint) when it has one, else J^T psi.
struct GradientObjective<'a> {
    model: &'a dyn ResidualModel,
    scales: &'a [Scale],
    divisor: Vec<f64>,
    loss: Loss,
    regularization: Option<&'a Regularization>,
}

impl GradientObjective<'_> {
    fn weights(&self, r: &[f64]) -> Vec<f64> {
        r.iter().zip(&self.divisor).map(|(v, s)| self.loss.psi(v / s) / s).collect()
    }
}

impl Operator for GradientObjective<'_> {
    type Param = DVector<f64>;
    type Output = (f64, DVector<f64>);

    fn apply(&self, theta: &DVector<f64>) -> Result<(f64, DVector<f64>), argmin::core::Error> {
        let p = scale::to_natural(self.scales, theta.as_slice());
        let fail = |e: EvaluationError| argmin::core::Error::msg(e.message);
        let (r, g) = match self.model.transposed_product(&p, &mut |r| self.weights(r)) {
            Some(result) => result.map_err(fail)?,
            None => {
                let e = self.model.evaluate(&p, true).map_err(fail)?;
                let j = e.jacobian.ok_or_else(|| argmin::core::Error::msg("the model returned no Jacobian"))?;
                let w = DVector::from_vec(self.weights(e.residuals.as_slice()));
                let g = j.tr_mul(&w);
                (e.residuals, g)
            }
        };
        if r.len() != self.divisor.len() || g.len() != theta.len() {
            return Err(argmin::core::Error::msg("the model returned residuals or a gradient of the wrong length"));
        }
        let mut cost: f64 = r.iter().zip(&self.divisor).map(|(v, s)| self.loss.phi(v / s)).sum();
        let dp = scale::derivatives(self.scales, theta.as_slice());
        let mut gradient: Vec<f64> = (0..g.len()).map(|k| g[k] * dp[k]).collect();
        if let Some(reg) = self.regularization {
            cost += reg.penalty(theta.as_slice());
            reg.add_gradient(theta.as_slice(), &mut gradient);
        }
        Ok((cost, DVector::from_vec(gradient)))
    }
}

/// The seed of L-BFGS's quasi-Newton matrix at `theta` (`lbfgs`, "Curvature seed"): the data
/// term's Gauss-Newton matrix sum_i w_i g_i g_i^T, g_i the gradient of r_i / s_i in the
/// optimiser's scale and w_i the loss's IRLS weight phi'(u) / u (2 for l2: the Hessian of the
/// squares without the residuals' second derivatives; the curvature of the loss's quadratic
/// majoriser for l1 and huber), plus the penalty's exact Hessian 2 w L^T L. One Jacobian per phase:
/// on a regularised field the pairs alone need hundreds of iterations to learn what it holds.
/// Where the model gives no Jacobian at `theta`, the penalty's Hessian alone (or no seed), and
/// the fit goes on as without.
/// L-BFGS iterations between fresh curvature seeds. A seed is one Jacobian (forward
/// sensitivities), about one LM iteration; the Gauss-Newton matrix of a far start misleads the
/// method once it has moved away from there, and a seed kept for a whole run left three of four
/// random starts of ex3-field unconverged after 3000 iterations. Measured there (40 parameters,
/// fixed weight, 4 starts): refreshing every 10, 20 and 40 iterations took 259, 340 and 519
/// iterations in all, 12.4, 10.6 and 11.6 s of CPU; the scalar seed 2238 iterations, 25.7 s.
const SEED_REFRESH: u64 = 20;

fn curvature_seed(
    model: &dyn ResidualModel,
    config: &EstimationConfig,
    scales: &[Scale],
    divisor: &[f64],
    theta: &DVector<f64>,
    counters: &mut Counters,
) -> Option<DMatrix<f64>> {
    let penalty = config.regularization.as_ref().map(|reg| reg.precision() * 2.0);
    let p = scale::to_natural(scales, theta.as_slice());
    counters.residual_evaluations += 1;
    counters.jacobian_evaluations += 1;
    let gauss_newton = model.evaluate(&p, true).ok().and_then(|e| {
        let mut j = e.jacobian?;
        if j.shape() != (divisor.len(), theta.len()) {
            return None;
        }
        let dp = scale::derivatives(scales, theta.as_slice());
        for (i, s) in divisor.iter().enumerate() {
            let w = config.loss.irls_weight(e.residuals[i] / s).sqrt() / s;
            for (k, d) in dp.iter().enumerate() {
                j[(i, k)] *= w * d;
            }
        }
        let h = j.tr_mul(&j);
        h.iter().all(|v| v.is_finite()).then_some(h)
    });
    match (gauss_newton, penalty) {
        (Some(h), Some(c)) => Some(h + c),
        (h, c) => h.or(c),
    }
}

/// One phase of a start by L-BFGS, alternating with the noise-scale update as LM does. Its
/// iterations take the objective's gradient alone (by the adjoint where the model has one); the
/// Jacobian is formed only for the curvature seed, once every `SEED_REFRESH` iterations, and by
/// the estimator at the best start's end for the uncertainty analysis.
fn local_fit_lbfgs(
    model: &dyn ResidualModel,
    config: &EstimationConfig,
    feasible: &FeasibleSet,
    theta0: DVector<f64>,
) -> Result<LocalFit, String> {
    let scales: Vec<Scale> = config.parameters.iter().map(|q| q.scale).collect();
    let n = model.n_residuals();
    let estimated = estimated_groups(config, n);
    let n_groups = config.noise.as_ref().map_or(0, |g| g.names.len());
    let mut noise_scales = vec![1.0; n_groups];
    let mut divisor = vec![1.0; n];
    let mut counters = Counters::default();
    let raw_at = |theta: &DVector<f64>| -> Result<Vec<f64>, String> {
        let p = scale::to_natural(&scales, theta.as_slice());
        let e = model.evaluate(&p, false).map_err(|e| e.message)?;
        Ok(e.residuals.as_slice().to_vec())
    };
    if !estimated.is_empty() {
        let raw = raw_at(&theta0)?;
        counters.residual_evaluations += 1;
        update_noise(config.loss, &estimated, &raw, &mut noise_scales, &mut divisor)?;
    }
    let t = config.tolerances;
    let mut theta = theta0;
    let mut rounds_converged = estimated.is_empty();
    for _ in 0..NOISE_ROUNDS {
        // Runs of at most SEED_REFRESH iterations, each seeded with the curvature where it
        // starts, until the method stops by itself, the budget is spent or a stop is requested.
        let (stop, reason, gradient) = loop {
            let budget = (config.max_iter as u64).saturating_sub(counters.iterations).max(1);
            let mut solver = lbfgs::ProjectedLbfgs::new(feasible.clone())
                .with_tol_gradient(t.gradient)
                .and_then(|s| s.with_tol_objective(t.objective))
                .and_then(|s| s.with_tol_step(t.step))
                .map_err(|e| e.to_string())?;
            if let Some(seed) = curvature_seed(model, config, &scales, &divisor, &theta, &mut counters) {
                solver = solver.with_curvature_seed(seed).map_err(|e| e.to_string())?;
            }
            let problem = GradientObjective {
                model,
                scales: &scales,
                divisor: divisor.clone(),
                loss: config.loss,
                regularization: config.regularization.as_ref(),
            };
            let result = Executor::new(problem, solver)
                .configure(|s| s.param(theta.clone()).max_iters(budget.min(SEED_REFRESH)))
                .run()
                .map_err(|e| e.to_string())?;
            counters.iterations += result.state.get_iter();
            counters.residual_evaluations += result.solver.evaluations();
            counters.jacobian_evaluations += result.solver.evaluations();
            theta = result.state.get_param().cloned().ok_or("L-BFGS returned no parameters")?;
            let gradient = result.state.get_gradient().cloned().ok_or("L-BFGS returned no gradient")?;
            let stop = result.solver.termination();
            let reason = result.state.get_termination_reason().cloned();
            let interrupted = matches!(reason, Some(TerminationReason::Interrupt));
            if stop.is_some() || interrupted || counters.iterations >= config.max_iter as u64 {
                break (stop, reason, gradient);
            }
        };
        let interrupted = matches!(reason, Some(TerminationReason::Interrupt));
        let raw = raw_at(&theta)?;
        counters.residual_evaluations += 1;
        let out_of_budget = counters.iterations >= config.max_iter as u64;
        if !estimated.is_empty() && !rounds_converged && !interrupted {
            rounds_converged = noise_round(config.loss, &estimated, &raw, &mut noise_scales, &mut divisor)?;
        }
        if rounds_converged || out_of_budget || interrupted {
            let r = DVector::from_fn(n, |i, _| raw[i] / divisor[i]);
            let termination = match (stop, reason.as_ref()) {
                (Some(t), _) => t.text().to_string(),
                (None, Some(reason)) => reason.text().to_string(),
                (None, None) => "not terminated".to_string(),
            };
            let converged = rounds_converged && !out_of_budget && stop.is_some() && !interrupted;
            let j = DMatrix::zeros(n, 0);
            let penalty = config.regularization.as_ref().map_or(0.0, |reg| reg.penalty(theta.as_slice()));
            let mut fit = local_result(config, &scales, &divisor, theta, r, j, gradient, penalty, noise_scales, counters, termination, converged);
            fit.interrupted = interrupted;
            return Ok(fit);
        }
    }
    Err(format!("noise scales still changing after {NOISE_ROUNDS} alternation rounds"))
}

/// One phase of a start: LM on theta, alternating with the noise-scale update when any scale
/// is estimated; the first LM run begins from `carried` when an earlier phase left it, and
/// the last one's memory is returned with the fit.
fn local_fit_lm(
    model: &dyn ResidualModel,
    config: &EstimationConfig,
    feasible: &FeasibleSet,
    theta0: DVector<f64>,
    mut carried: Option<Memory>,
) -> Result<(LocalFit, Option<Memory>), String> {
    let scales: Vec<Scale> = config.parameters.iter().map(|q| q.scale).collect();
    let n = model.n_residuals();
    let estimated = estimated_groups(config, n);
    let n_groups = config.noise.as_ref().map_or(0, |g| g.names.len());
    let mut noise_scales = vec![1.0; n_groups];
    let mut problem = WeightedResiduals {
        model,
        scales: &scales,
        divisor: vec![1.0; n],
        regularization: config.regularization.as_ref(),
        jacobian_cache: std::sync::Mutex::new(None),
        profiled: std::sync::Mutex::new(None),
    };
    let mut counters = Counters::default();
    if !estimated.is_empty() {
        let raw = problem.apply(&theta0).map_err(|e| e.to_string())?;
        counters.residual_evaluations += 1;
        update_noise(
            config.loss,
            &estimated,
            &raw.as_slice()[..n],
            &mut noise_scales,
            &mut problem.divisor,
        )?;
    }
    let mut theta = theta0;
    let mut rounds_converged = estimated.is_empty();
    for _ in 0..NOISE_ROUNDS {
        let budget = (config.max_iter as u64)
            .saturating_sub(counters.iterations)
            .max(1);
        let mut lm = solver(config, feasible.clone())?;
        if let Some(m) = carried.take() {
            lm = lm.with_memory(m);
        }
        let result = Executor::new(problem, lm)
            .configure(|s| s.param(theta.clone()).max_iters(budget).counting(true))
            .run()
            .map_err(|e| e.to_string())?;
        let state: LmState = result.state;
        let stop = result.solver.termination();
        let memory = result.solver.memory();
        let interrupted = matches!(state.get_termination_reason(), Some(TerminationReason::Interrupt));
        problem = result
            .problem
            .get_problem()
            .ok_or_else(|| "the residual problem was lost by the executor".to_string())?;
        counters.iterations += state.get_iter();
        let counts = state.get_func_counts();
        counters.residual_evaluations += counts.get("operator_count").copied().unwrap_or(0);
        counters.jacobian_evaluations += counts.get("jacobian_count").copied().unwrap_or(0);
        theta = state
            .get_param()
            .cloned()
            .ok_or("LM returned no parameters")?;
        let mut r = state
            .get_residuals()
            .cloned()
            .ok_or("LM returned no residuals")?;
        let mut j = state
            .get_jacobian()
            .cloned()
            .ok_or("LM returned no Jacobian")?;
        let out_of_budget = counters.iterations >= config.max_iter as u64;
        if !estimated.is_empty() && !rounds_converged && !interrupted {
            let old = problem.divisor.clone();
            let raw: Vec<f64> = r.iter().zip(&old).map(|(v, s)| v * s).collect();
            rounds_converged = noise_round(config.loss, &estimated, &raw, &mut noise_scales, &mut problem.divisor)?;
            for i in 0..n {
                let ratio = old[i] / problem.divisor[i];
                r[i] *= ratio;
                j.row_mut(i).scale_mut(ratio);
            }
        }
        if rounds_converged || out_of_budget || interrupted {
            let mut fit = finish(
                config,
                &scales,
                &problem.divisor,
                theta,
                r,
                j,
                noise_scales,
                counters,
                stop,
                rounds_converged && !out_of_budget && !interrupted,
                &state,
            );
            fit.interrupted = interrupted;
            return Ok((fit, Some(memory)));
        }
    }
    Err(format!(
        "noise scales still changing after {NOISE_ROUNDS} alternation rounds"
    ))
}

/// The noise groups whose scale is estimated, each with the residuals it covers.
pub(super) fn estimated_groups(config: &EstimationConfig, n: usize) -> Vec<(usize, Vec<usize>)> {
    match &config.noise {
        Some(g) => (0..g.names.len())
            .filter(|&k| g.estimate[k])
            .map(|k| (k, (0..n).filter(|&i| g.group_of[i] == k).collect()))
            .collect(),
        None => vec![],
    }
}

/// The objective and -2 ln L of the model's residuals `raw` at fixed parameters, the estimated
/// noise scales at their closed-form optimum: a fit with nothing left to adjust (a profile
/// point of a one-parameter problem).
pub(crate) fn objective_of(config: &EstimationConfig, raw: &[f64]) -> Result<(f64, f64), String> {
    let n = raw.len();
    let n_groups = config.noise.as_ref().map_or(0, |g| g.names.len());
    let (mut scales, mut divisor) = (vec![1.0; n_groups], vec![1.0; n]);
    update_noise(config.loss, &estimated_groups(config, n), raw, &mut scales, &mut divisor)?;
    let r: Vec<f64> = raw.iter().zip(&divisor).map(|(v, s)| v / s).collect();
    let m2ll = robust::minus_two_log_likelihood(config.loss, &r, &residual_sigma(config, &divisor));
    let objective = if noise_estimated(config) { m2ll } else { config.loss.objective(&r) };
    Ok((objective, m2ll))
}

/// One alternation round's update of the noise scales (see [`update_noise`]): true when none of
/// the estimated ones moved by more than `NOISE_TOLERANCE` relative, i.e. the rounds converged.
fn noise_round(
    loss: Loss,
    estimated: &[(usize, Vec<usize>)],
    raw: &[f64],
    noise_scales: &mut [f64],
    divisor: &mut [f64],
) -> Result<bool, String> {
    let before = noise_scales.to_vec();
    update_noise(loss, estimated, raw, noise_scales, divisor)?;
    Ok(estimated.iter().all(|(k, _)| (noise_scales[*k] - before[*k]).abs() <= NOISE_TOLERANCE * before[*k]))
}

/// Noise scale of every estimated group from the raw residuals, and the per-residual divisors.
fn update_noise(
    loss: Loss,
    estimated: &[(usize, Vec<usize>)],
    raw: &[f64],
    noise_scales: &mut [f64],
    divisor: &mut [f64],
) -> Result<(), String> {
    for (k, members) in estimated {
        let e: Vec<f64> = members.iter().map(|&i| raw[i]).collect();
        let s = robust::noise_scale(loss, &e);
        if !(s.is_finite() && s > 0.0) {
            return Err(format!(
                "the noise scale of group {k} is estimated as {s} (a perfect fit or no data); \
                 fix its sigma"
            ));
        }
        noise_scales[*k] = s;
        for &i in members {
            divisor[i] = s;
        }
    }
    Ok(())
}

#[allow(clippy::too_many_arguments)]
fn finish(
    config: &EstimationConfig,
    scales: &[Scale],
    divisor: &[f64],
    theta: DVector<f64>,
    r: DVector<f64>,
    j: DMatrix<f64>,
    noise_scales: Vec<f64>,
    counters: Counters,
    stop: Option<Termination>,
    rounds_converged: bool,
    state: &LmState,
) -> LocalFit {
    let loss = config.loss;
    // Rows past the data are the penalty's (l2 only: their psi is 2 r, their loss r^2).
    let n = config.sigma.len();
    let gradient = j.tr_mul(&r.map(|v| loss.psi(v)));
    let penalty = r.rows(n, r.len() - n).norm_squared();
    let r = r.rows(0, n).into_owned();
    let j = j.rows(0, n).into_owned();
    let termination = match (stop, state.get_termination_reason()) {
        (Some(t), _) => t.text().to_string(),
        (None, Some(reason)) => reason.text().to_string(),
        (None, None) => "not terminated".to_string(),
    };
    // The damping limit is reached when no step, however short, lowers the loss in double
    // precision: a (possibly non-smooth, as for l1) local minimum, so it counts as converged.
    let converged = rounds_converged && stop.is_some();
    local_result(config, scales, divisor, theta, r, j, gradient, penalty, noise_scales, counters, termination, converged)
}

/// A local run's result from where it ended (`r`, `j` the data's rows only): the objective
/// compared across starts is the loss, or -2 ln L when a noise scale is estimated, plus the
/// regularisation penalty.
#[allow(clippy::too_many_arguments)]
fn local_result(
    config: &EstimationConfig,
    scales: &[Scale],
    divisor: &[f64],
    theta: DVector<f64>,
    r: DVector<f64>,
    j: DMatrix<f64>,
    gradient: DVector<f64>,
    penalty: f64,
    noise_scales: Vec<f64>,
    counters: Counters,
    termination: String,
    converged: bool,
) -> LocalFit {
    let loss_value = config.loss.objective(r.as_slice());
    let objective = if noise_estimated(config) {
        let sigma = residual_sigma(config, divisor);
        robust::minus_two_log_likelihood(config.loss, r.as_slice(), &sigma)
    } else {
        loss_value
    } + penalty;
    LocalFit {
        p: scale::to_natural(scales, theta.as_slice()),
        theta: theta.as_slice().to_vec(),
        objective,
        loss_value,
        penalty,
        residuals: r.as_slice().to_vec(),
        gradient: gradient.as_slice().to_vec(),
        jacobian: j,
        noise_scales,
        counters,
        warm_up: Counters::default(),
        termination,
        converged,
        interrupted: false,
    }
}

/// `fit` (a fit of the outer parameters, see `hierarchical`) stated in every parameter of
/// `config` at full point `p` (natural units) with the residuals `r` and Jacobian `j`
/// (natural units) there.
pub(super) fn restated(config: &EstimationConfig, p: &[f64], r: DVector<f64>, j: DMatrix<f64>, fit: LocalFit) -> LocalFit {
    let scales: Vec<Scale> = config.parameters.iter().map(|q| q.scale).collect();
    let theta = scale::to_optimiser(&scales, p);
    let j = hierarchical::in_optimiser_scale(config, &theta, j);
    let gradient = j.tr_mul(&r.map(|v| config.loss.psi(v)));
    let n = config.sigma.len();
    let mut full = local_result(
        config,
        &scales,
        &vec![1.0; n],
        DVector::from_vec(theta),
        r,
        j,
        gradient,
        0.0,
        fit.noise_scales,
        fit.counters,
        fit.termination,
        fit.converged,
    );
    full.warm_up = fit.warm_up;
    full.interrupted = fit.interrupted;
    full
}

pub(super) fn noise_estimated(config: &EstimationConfig) -> bool {
    config
        .noise
        .as_ref()
        .is_some_and(|g| g.estimate.iter().any(|&e| e))
}

/// sigma_i of every residual: the fixed one, or the group's estimate.
pub(super) fn residual_sigma(config: &EstimationConfig, divisor: &[f64]) -> Vec<f64> {
    let estimated = |i: usize| {
        config
            .noise
            .as_ref()
            .is_some_and(|g| g.estimate[g.group_of[i]])
    };
    (0..config.sigma.len())
        .map(|i| {
            if estimated(i) {
                divisor[i]
            } else {
                config.sigma[i]
            }
        })
        .collect()
}