//! Steady states `f(x, p) = 0` with their sensitivities and the adjoint's counterpart: for
//! pre-equilibration (an experiment that starts from the steady state of another condition) and
//! for data at `time = inf`.
//!
//! Newton first: `J dx = -f` with the exact Jacobian `J = f_x`, damped (the step halved until the
//! weighted norm of f decreases), converged when the weighted RMS norm of the Newton step, with
//! the integrators' weights `atol + rtol |x|` (`error_norm`), is at most one: the step is then the
//! distance left to the steady state, within the tolerances, and taking it leaves an error of
//! its square. Where Newton fails (a start far from the steady state, where the linearisation
//! points the wrong way), the system is integrated from the start over horizons growing tenfold
//! until the weighted norm of f is at most one (CVODES's and AMICI's test of a steady state)
//! or a single Newton step from the horizon's end is within the tolerance (a fast mode keeps f
//! above the first test where the state already is within the tolerance of the steady state:
//! `one_newton_step_away`), and Newton starts again from there.
//!
//! Sensitivities. Where J is regular, the steady state is isolated and independent of the start:
//! the implicit-function theorem gives `dx/dp = -J^-1 f_p dp` per direction (zero for a
//! direction of the initial state), and the adjoint of `Phi(x_ss)` is `lambda = J^-T dPhi/dx`,
//! `dPhi/dp = -f_p^T lambda`, `dPhi/dx0 = 0`. The models of this field often conserve totals (A
//! <-> B keeps A + B): J is singular at every state, the steady state depends on the start
//! through the totals, and Newton's linear system has no unique solution. Where the conserved
//! quantities are linear, `W^T f(x, p) = 0` for every x and p (the moieties of a reaction
//! network), they are found without any help from the model: W spans J's left null space, and a
//! candidate is kept only if it annuls J and f_p term by term, to rounding, at two different
//! states (the start and the steady state). The steady state on the start's totals then solves
//! the bordered system `f(x) = 0, W^T x = W^T x_start`, whose matrix `B = [[J, W], [W^T, 0]]` is
//! regular where the steady state is isolated within its totals; its sensitivities are
//! `B [s; mu] = [-f_p dp; W^T s0]` (mu comes out zero: W^T f_p = 0), and the adjoint of
//! `Phi(x_ss)` is `B^T [lambda; nu] = [dPhi/dx; 0]`, `dPhi/dp = -f_p^T lambda`,
//! `dPhi/dx0 = W nu`: one LU and a solve per direction, exact derivatives of the computed state,
//! where integrating the sensitivities to steady state costs a long stiff integration in every
//! direction. Where no linear W explains the singularity (a nonlinear conservation law, a
//! steady state that is not isolated), the steady state, its sensitivities and its gradient all
//! come from integration to steady state: the forward sensitivities integrated along (converged
//! when their own rates are small too), and the discrete adjoint of that integration, exact for
//! whatever the flow conserves. J is taken as singular when the LU's smallest pivot is below
//! `SINGULAR` times the largest entry of J (rounding leaves about 1e-16 of it on an exactly
//! singular J; a regular J whose rates span ten decades still passes).
//!
//! Use. Pre-equilibration: `steady_state(model, p_pre, x_start, Some(&seeds), ..)` with the
//! seeds of the parameters (and of the start, if it is estimated); its `sensitivities` are the
//! `s0` of the same directions for the simulation that starts from `x`. Data at `time = inf`:
//! the outputs at `x`, differentiated through `sensitivities`. For an adjoint gradient, the
//! simulation's own adjoint gives `dPhi/dx0` of its start, which is `dphi_dx` for
//! [`steady_state_gradient`]; the parameters' gradients of the two add.
//!
//! Work is counted in [`Stats`]: the Newton iterations (the integrators' own stage iterations
//! included where the fallback ran), f and J evaluations, factorisations, and the fallback's
//! steps.

use super::adjoint::{self, AdjointGradient};
use super::error_norm;
use super::linear_solver::{dense_lu_factor, dense_lu_solve};
use super::{simulate, simulate_for_adjoint, FailureReason, IntegrationError, Method, OdeProblem, SensitivitySeeds, SolverOptions, Stats};
use crate::model::Model;

/// A pivot below this fraction of J's largest entry makes J singular (see the module
/// documentation).
const SINGULAR: f64 = 1e-10;
/// A conserved combination annuls f_x and f_p to rounding: each entry within this fraction of
/// the sum of its terms' magnitudes (rounding leaves about n 1e-16 of it)...
const CANCELLATION: f64 = 1e-10;
/// ...or within this fraction of the matrix's largest entry (the rounding an SVD leaves in a
/// null vector, about 1e-16 of it, times the entry).
const FLOOR: f64 = 1e-13;

/// How a steady state is sought.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteadyStateOptions {
    /// The weights `atol + rtol |x|` of the convergence tests, and the integration's tolerances.
    pub rtol: f64,
    pub atol: f64,
    /// The time at which f is evaluated and the integration starts (f should not depend on it).
    pub t0: f64,
    /// Newton iterations per attempt.
    pub max_newton_iterations: usize,
    /// The longest horizon the integration tries (from `t0`), each ten times the last from 1.
    pub max_time: f64,
    /// The integrator of the fallback (the approach to a steady state is usually stiff).
    pub method: Method,
    /// The most steps, accepted and rejected, one search over the horizons may take (the
    /// states', and where they are integrated the sensitivities', each): the horizons grow
    /// tenfold from the start each time, so a limit per integration would let a search that
    /// is not converging take up to thirteen times as many.
    pub max_steps: usize,
}

impl Default for SteadyStateOptions {
    fn default() -> Self {
        SteadyStateOptions {
            rtol: 1e-8,
            atol: 1e-10,
            t0: 0.0,
            max_newton_iterations: 50,
            max_time: 1e12,
            method: Method::Esdirk5,
            max_steps: SolverOptions::default().max_steps,
        }
    }
}

/// Which way the steady state was reached.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Route {
    /// Newton from the start; sensitivities by the implicit-function theorem.
    Newton,
    /// Integration to `t0 + horizon`, then Newton; sensitivities by the implicit-function
    /// theorem.
    IntegrationThenNewton { horizon: f64 },
    /// Newton on the bordered system of `totals` linear conserved quantities, from the start
    /// (`horizon` 0) or after integration to `t0 + horizon`; sensitivities by the
    /// implicit-function theorem on the bordered system.
    ConservedTotals { horizon: f64, totals: usize },
    /// Integration to `t0 + horizon` (J singular and no linear conservation explains it);
    /// sensitivities integrated.
    Integration { horizon: f64 },
}

#[derive(Debug, Clone, PartialEq)]
pub struct SteadyState {
    pub x: Vec<f64>,
    /// dx_ss along each direction of the seeds (n values each), empty when none were given.
    pub sensitivities: Vec<Vec<f64>>,
    pub route: Route,
    /// The conserved combinations W (one vector of n per quantity) of
    /// [`Route::ConservedTotals`], empty otherwise.
    pub conserved: Vec<Vec<f64>>,
    /// Work: Newton iterations, f and J evaluations, factorisations, and the integrations' steps.
    pub stats: Stats,
}

/// The gradient of `Phi(x_ss)` given `dPhi/dx_ss`.
#[derive(Debug, Clone, PartialEq)]
pub struct SteadyStateGradient {
    /// d/dx_start (zero where J is regular: the steady state does not depend on the start).
    pub x0: Vec<f64>,
    pub p: Vec<f64>,
    pub stats: Stats,
}

/// The steady state of `model` at `p` reached from `x_start`, with the sensitivities along
/// `seeds` (as for [`simulate`]: s0 the start's direction, dp the parameters'), or why none was
/// found as an [`IntegrationError`] (`NoSteadyState` when the longest horizon ends with f still
/// above the tolerance).
pub fn steady_state(
    model: &dyn Model,
    p: &[f64],
    x_start: &[f64],
    seeds: Option<&SensitivitySeeds>,
    options: &SteadyStateOptions,
) -> Result<SteadyState, IntegrationError> {
    let mut work = Work { model, p, options, stats: Stats::default() };
    validate(model, p, x_start, options).map_err(|m| work.fail(options.t0, FailureReason::BadProblem(m)))?;
    let done = |x: Vec<f64>, sensitivities, route, conserved: Option<Conservation>, stats| SteadyState {
        x,
        sensitivities,
        route,
        conserved: conserved.map_or_else(Vec::new, |c| c.w),
        stats,
    };
    let first = work.newton(x_start, None);
    if let Newton::Converged(x) = first {
        let sensitivities = work.implicit_sensitivities(&x, seeds, None)?;
        return Ok(done(x, sensitivities, Route::Newton, None, work.stats));
    }
    let singular = matches!(first, Newton::Singular);
    if singular {
        if let Some((x, conservation)) = work.conserved_newton(x_start, x_start)? {
            let sensitivities = work.implicit_sensitivities(&x, seeds, Some(&conservation))?;
            let route = Route::ConservedTotals { horizon: 0.0, totals: conservation.w.len() };
            return Ok(done(x, sensitivities, route, Some(conservation), work.stats));
        }
    }
    // Integration of the states alone: the sensitivities follow from the implicit-function
    // theorem wherever Newton can polish the end point.
    let (horizon, x, _) = work.integrate(x_start, None, 1.0)?;
    match work.newton(&x, None) {
        Newton::Converged(polished) => {
            let sensitivities = work.implicit_sensitivities(&polished, seeds, None)?;
            return Ok(done(polished, sensitivities, Route::IntegrationThenNewton { horizon }, None, work.stats));
        }
        Newton::Singular => {
            if let Some((polished, conservation)) = work.conserved_newton(&x, x_start)? {
                let sensitivities = work.implicit_sensitivities(&polished, seeds, Some(&conservation))?;
                let route = Route::ConservedTotals { horizon, totals: conservation.w.len() };
                return Ok(done(polished, sensitivities, route, Some(conservation), work.stats));
            }
        }
        Newton::Failed => {}
    }
    let Some(seeds) = seeds else {
        return Ok(done(x, Vec::new(), Route::Integration { horizon }, None, work.stats));
    };
    // The sensitivities integrated along, from the horizon the states needed on (their rates
    // may need longer).
    let (horizon, x, sensitivities) = work.integrate(x_start, Some(seeds), horizon)?;
    Ok(done(x, sensitivities, Route::Integration { horizon }, None, work.stats))
}

/// The gradient of `Phi(x_ss)` with respect to the parameters and the start, given
/// `dphi_dx = dPhi/dx_ss` and the steady state `state` that [`steady_state`] found from
/// `x_start` with the same options: `dPhi/dp = -f_p^T J^-T dPhi/dx` where it was reached by
/// Newton, else the discrete adjoint of the integration to its horizon (a plain integration,
/// whose steps differ from those of one that carried sensitivities: the two derivatives agree to
/// the integration's tolerance).
pub fn steady_state_gradient(
    model: &dyn Model,
    p: &[f64],
    x_start: &[f64],
    state: &SteadyState,
    dphi_dx: &[f64],
    options: &SteadyStateOptions,
) -> Result<SteadyStateGradient, IntegrationError> {
    let mut work = Work { model, p, options, stats: Stats::default() };
    validate(model, p, x_start, options).map_err(|m| work.fail(options.t0, FailureReason::BadProblem(m)))?;
    let n = x_start.len();
    if dphi_dx.len() != n || state.x.len() != n {
        let message = format!("dPhi/dx has {} values and the steady state {}, the model has {n} states", dphi_dx.len(), state.x.len());
        return Err(work.fail(options.t0, FailureReason::BadProblem(message)));
    }
    match state.route {
        Route::Newton | Route::IntegrationThenNewton { .. } | Route::ConservedTotals { .. } => {
            // B^T [lambda; nu] = [dPhi/dx; 0], B = J bordered by the conserved W (just J
            // without any).
            let w = &state.conserved;
            let mut bt = work.bordered_matrix(&state.x, w, true)?;
            let mut lambda = dphi_dx.to_vec();
            lambda.resize(n + w.len(), 0.0);
            work.solve(&mut bt, &mut lambda).map_err(|reason| work.fail(options.t0, reason))?;
            let mut gp = vec![0.0; p.len()];
            model.rhs_vjp(options.t0, &state.x, p, &lambda[..n], &mut [], &mut gp);
            work.stats.jvp_evals += 1;
            gp.iter_mut().for_each(|g| *g = -*g);
            let mut x0 = vec![0.0; n];
            for (wk, nu) in w.iter().zip(&lambda[n..]) {
                x0.iter_mut().zip(wk).for_each(|(g, wi)| *g += nu * wi);
            }
            Ok(SteadyStateGradient { x0, p: gp, stats: work.stats })
        }
        Route::Integration { horizon } => {
            let t_out = [options.t0 + horizon];
            let problem = OdeProblem { model, p, t0: options.t0, x0: x_start, t_out: &t_out, sensitivities: None };
            let (trajectory, tape) = simulate_for_adjoint(&problem, options.method, &work.solver_options(options.max_steps))?;
            work.stats += trajectory.stats;
            let mut mu = vec![0.0; model.info().n_outputs()];
            mu[..n].copy_from_slice(dphi_dx);
            let AdjointGradient { x0, p: gp, stats, .. } = adjoint::gradient(&tape, model, p, &t_out, &trajectory.states, &mu)?;
            work.stats += stats;
            Ok(SteadyStateGradient { x0, p: gp, stats: work.stats })
        }
    }
}

fn validate(model: &dyn Model, p: &[f64], x_start: &[f64], options: &SteadyStateOptions) -> Result<(), String> {
    let info = model.info();
    if x_start.len() != info.n_states() {
        return Err(format!("the start has {} values, the model has {} states", x_start.len(), info.n_states()));
    }
    if p.len() != info.n_parameters() {
        return Err(format!("p has {} values, the model has {} parameters", p.len(), info.n_parameters()));
    }
    if let Some(i) = x_start.iter().position(|v| !v.is_finite()) {
        return Err(format!("start[{i}] = {} is not finite", x_start[i]));
    }
    if let Some(i) = p.iter().position(|v| !v.is_finite()) {
        return Err(format!("p[{i}] = {} is not finite", p[i]));
    }
    if !(options.rtol > 0.0 && options.rtol.is_finite() && options.atol >= 0.0 && options.atol.is_finite()) {
        return Err(format!("rtol = {} must be positive and atol = {} non-negative, both finite", options.rtol, options.atol));
    }
    if !(options.max_time > 0.0) || !options.t0.is_finite() {
        return Err(format!("the horizon {} must be positive and t0 = {} finite", options.max_time, options.t0));
    }
    Ok(())
}

/// Linear conserved quantities: `w[k] . f(x, p) = 0` at every x and p, and `totals[k]` their
/// values `w[k] . x_start`.
struct Conservation {
    w: Vec<Vec<f64>>,
    totals: Vec<f64>,
}

enum Newton {
    Converged(Vec<f64>),
    /// J is singular (see `SINGULAR`) at an iterate.
    Singular,
    /// No convergence: too many iterations, no descent, or a non-finite value.
    Failed,
}

struct Work<'a> {
    model: &'a dyn Model,
    p: &'a [f64],
    options: &'a SteadyStateOptions,
    stats: Stats,
}

impl Work<'_> {
    fn fail(&self, t: f64, reason: FailureReason) -> IntegrationError {
        IntegrationError { t, reason, stats: self.stats }
    }

    /// The integrators' options, with at most `max_steps` steps.
    fn solver_options(&self, max_steps: usize) -> SolverOptions {
        SolverOptions { rtol: self.options.rtol, atol: self.options.atol, max_steps, ..SolverOptions::default() }
    }

    fn steps_taken(&self) -> usize {
        self.stats.steps + self.stats.rejected_steps
    }

    fn rhs(&mut self, x: &[f64]) -> Vec<f64> {
        let mut f = vec![0.0; x.len()];
        self.model.rhs(self.options.t0, x, self.p, &mut f);
        self.stats.rhs_evals += 1;
        f
    }

    /// The weighted RMS norm of `v` with the weights of `x`.
    fn norm(&self, v: &[f64], x: &[f64]) -> f64 {
        error_norm::rms(v, x, x, self.options.rtol, self.options.atol)
    }

    /// J = f_x at x, dense and row-major.
    fn jacobian(&mut self, x: &[f64]) -> Result<Vec<f64>, IntegrationError> {
        let n = x.len();
        let mut j = vec![0.0; n * n];
        self.model.jacobian_x(self.options.t0, x, self.p, &mut |r, c, v| j[r * n + c] = v);
        self.stats.jac_evals += 1;
        if j.iter().any(|v| !v.is_finite()) {
            return Err(self.fail(self.options.t0, FailureReason::NonFinite));
        }
        Ok(j)
    }

    /// Factors `a` (n x n) in place and solves `a z = b` into b; `SingularMatrix` when a pivot
    /// is below `SINGULAR` times the largest entry.
    fn solve(&mut self, a: &mut [f64], b: &mut [f64]) -> Result<(), FailureReason> {
        let n = b.len();
        let largest = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let mut pivots = vec![0; n];
        self.stats.factorizations += 1;
        dense_lu_factor(a, n, &mut pivots).map_err(|_| FailureReason::SingularMatrix)?;
        // U's diagonal is stored as reciprocals.
        if (0..n).any(|k| 1.0 / a[k * n + k].abs() <= SINGULAR * largest) {
            return Err(FailureReason::SingularMatrix);
        }
        dense_lu_solve(a, n, &pivots, b);
        Ok(())
    }

    /// J at x, bordered by the conserved combinations `w` when there are any:
    /// `[[J, W], [W^T, 0]]` (with `transposed`, J^T in place of J), dense and row-major, of size
    /// n + k.
    fn bordered_matrix(&mut self, x: &[f64], w: &[Vec<f64>], transposed: bool) -> Result<Vec<f64>, IntegrationError> {
        let n = x.len();
        let mut j = self.jacobian(x)?;
        if transposed {
            transpose(&mut j, n);
        }
        if w.is_empty() {
            return Ok(j);
        }
        let size = n + w.len();
        let mut b = vec![0.0; size * size];
        for r in 0..n {
            b[r * size..r * size + n].copy_from_slice(&j[r * n..(r + 1) * n]);
        }
        for (k, wk) in w.iter().enumerate() {
            for (i, &wi) in wk.iter().enumerate() {
                b[i * size + n + k] = wi;
                b[(n + k) * size + i] = wi;
            }
        }
        Ok(b)
    }

    /// Damped Newton from `start`, on f(x) = 0 alone, or bordered by the conserved totals
    /// `W^T x = W^T x_start` (which then stay exact along the iterates).
    fn newton(&mut self, start: &[f64], conservation: Option<&Conservation>) -> Newton {
        self.newton_iterations(start, conservation, self.options.max_newton_iterations)
    }

    /// `newton` with at most `iterations` iterations.
    fn newton_iterations(&mut self, start: &[f64], conservation: Option<&Conservation>, iterations: usize) -> Newton {
        let n = start.len();
        let w: &[Vec<f64>] = conservation.map_or(&[], |c| &c.w);
        let mut x = start.to_vec();
        let mut f = self.rhs(&x);
        if f.iter().any(|v| !v.is_finite()) {
            return Newton::Failed;
        }
        for _ in 0..iterations {
            self.stats.newton_iterations += 1;
            let Ok(mut b) = self.bordered_matrix(&x, w, false) else { return Newton::Failed };
            let mut step: Vec<f64> = f.iter().map(|v| -v).collect();
            if let Some(c) = conservation {
                step.extend(c.w.iter().zip(&c.totals).map(|(wk, total)| total - dot(wk, &x)));
            }
            match self.solve(&mut b, &mut step) {
                Ok(()) => {}
                Err(FailureReason::SingularMatrix) => return Newton::Singular,
                Err(_) => return Newton::Failed,
            }
            step.truncate(n);
            if step.iter().any(|v| !v.is_finite()) {
                return Newton::Failed;
            }
            if self.norm(&step, &x) <= 1.0 {
                let x_new: Vec<f64> = x.iter().zip(&step).map(|(a, d)| a + d).collect();
                if self.rhs(&x_new).iter().any(|v| !v.is_finite()) {
                    return Newton::Failed;
                }
                return Newton::Converged(x_new);
            }
            // Damping: halve the step until f's weighted norm decreases.
            let before = self.norm(&f, &x);
            let mut lambda = 1.0;
            loop {
                let trial: Vec<f64> = x.iter().zip(&step).map(|(a, d)| a + lambda * d).collect();
                let f_trial = self.rhs(&trial);
                let after = self.norm(&f_trial, &trial);
                if after.is_finite() && after < before {
                    x = trial;
                    f = f_trial;
                    break;
                }
                lambda *= 0.5;
                if lambda < 1.0 / 1024.0 {
                    return Newton::Failed;
                }
            }
        }
        Newton::Failed
    }

    /// The steady state on the totals of `x_start` by the bordered Newton from `from`, where J
    /// is singular there: the conserved combinations are read off J at `from` and checked at
    /// `from` and `x_start`, and again at the steady state reached. None when no linear
    /// conservation explains the singular J or the bordered Newton does not converge.
    fn conserved_newton(&mut self, from: &[f64], x_start: &[f64]) -> Result<Option<(Vec<f64>, Conservation)>, IntegrationError> {
        self.conserved_newton_iterations(from, x_start, self.options.max_newton_iterations)
    }

    /// `conserved_newton` with at most `iterations` iterations.
    fn conserved_newton_iterations(&mut self, from: &[f64], x_start: &[f64], iterations: usize) -> Result<Option<(Vec<f64>, Conservation)>, IntegrationError> {
        let Some(w) = self.conserved_combinations(from)? else { return Ok(None) };
        if from != x_start && !self.conserves(&w, x_start)? {
            return Ok(None);
        }
        let totals = w.iter().map(|wk| dot(wk, x_start)).collect();
        let conservation = Conservation { w, totals };
        match self.newton_iterations(from, Some(&conservation), iterations) {
            Newton::Converged(x) if self.conserves(&conservation.w, &x)? => Ok(Some((x, conservation))),
            _ => Ok(None),
        }
    }

    /// The left null vectors of `[f_x, f_p]` at x, each column scaled to unit length (which
    /// leaves the left null space as it is): its left singular vectors of singular values at
    /// most `SINGULAR` times the largest, if each annuls f_x and f_p there ([`Work::conserves`]).
    /// J alone would do in exact arithmetic, but a null vector from an SVD is accurate only to
    /// rounding times the ratio of the largest singular value to the smallest nonzero one, and
    /// the rates of a reaction network span many decades (J's of Brannmark_JBC2010: 7e5 to
    /// 1.4e-3): its null vectors then miss f_p's cancellation by 1e-10 of f_p's size, where
    /// the scaled columns of both leave them exact to rounding.
    fn conserved_combinations(&mut self, x: &[f64]) -> Result<Option<Vec<Vec<f64>>>, IntegrationError> {
        let (n, np) = (x.len(), self.p.len());
        let j = self.jacobian(x)?;
        let fp = self.parameter_jacobian(x);
        let mut columns: Vec<Vec<f64>> = (0..n).map(|c| (0..n).map(|r| j[r * n + c]).collect()).collect();
        columns.extend((0..np).map(|c| (0..n).map(|r| fp[r * np + c]).collect::<Vec<f64>>()));
        columns.retain_mut(|col| {
            let length = col.iter().map(|v| v * v).sum::<f64>().sqrt();
            col.iter_mut().for_each(|v| *v /= length);
            length > 0.0 && length.is_finite()
        });
        if columns.is_empty() {
            return Ok(None);
        }
        let a = nalgebra::DMatrix::from_fn(n, columns.len().max(n), |r, c| columns.get(c).map_or(0.0, |col| col[r]));
        let svd = a.svd(true, false);
        let Some(u) = svd.u else { return Ok(None) };
        let largest = svd.singular_values.max();
        let w: Vec<Vec<f64>> = (0..n)
            .filter(|&k| svd.singular_values[k] <= SINGULAR * largest)
            .map(|k| u.column(k).iter().copied().collect())
            .collect();
        if w.is_empty() || !self.conserves(&w, x)? {
            return Ok(None);
        }
        Ok(Some(w))
    }

    /// f_p at x, dense and row-major (n x np).
    fn parameter_jacobian(&mut self, x: &[f64]) -> Vec<f64> {
        let np = self.p.len();
        let mut fp = vec![0.0; x.len() * np];
        self.model.jacobian_p(self.options.t0, x, self.p, &mut |r, c, v| fp[r * np + c] = v);
        self.stats.jac_evals += 1;
        fp
    }

    /// Whether every `w` annuls f_x and f_p at x: each entry of `w^T f_x` and `w^T f_p` is
    /// within `CANCELLATION` of the sum of its terms' magnitudes, or of `FLOOR` times the
    /// matrix's largest entry (a null vector from an SVD carries rounding of that size). A
    /// linear conserved quantity meets this at every state; a combination that only happens to
    /// be a left null vector of J at one state fails it elsewhere.
    fn conserves(&mut self, w: &[Vec<f64>], x: &[f64]) -> Result<bool, IntegrationError> {
        let (n, np) = (x.len(), self.p.len());
        let j = self.jacobian(x)?;
        let fp = self.parameter_jacobian(x);
        let annuls = |m: &[f64], cols: usize, wk: &[f64]| {
            let largest = m.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            (0..cols).all(|c| {
                let (sum, size) = (0..n).fold((0.0, 0.0), |(s, a), r| (s + wk[r] * m[r * cols + c], a + (wk[r] * m[r * cols + c]).abs()));
                sum.abs() <= CANCELLATION * size + FLOOR * largest
            })
        };
        Ok(fp.iter().all(|v| v.is_finite()) && w.iter().all(|wk| annuls(&j, n, wk) && annuls(&fp, np, wk)))
    }

    /// `-J^-1 f_p dp_j` for every direction (zero for the start's directions), or with conserved
    /// totals the first n of `B^-1 [-f_p dp_j; W^T s0_j]`.
    fn implicit_sensitivities(
        &mut self,
        x: &[f64],
        seeds: Option<&SensitivitySeeds>,
        conservation: Option<&Conservation>,
    ) -> Result<Vec<Vec<f64>>, IntegrationError> {
        let Some(seeds) = seeds else { return Ok(Vec::new()) };
        let n = x.len();
        let w: &[Vec<f64>] = conservation.map_or(&[], |c| &c.w);
        let size = n + w.len();
        let mut lu = self.bordered_matrix(x, w, false)?;
        let mut pivots = vec![0; size];
        self.stats.factorizations += 1;
        dense_lu_factor(&mut lu, size, &mut pivots).map_err(|_| self.fail(self.options.t0, FailureReason::SingularMatrix))?;
        let (mut f, zero) = (vec![0.0; n], vec![0.0; n]);
        let mut out = Vec::with_capacity(seeds.len());
        for (s0, dp) in seeds.s0.iter().zip(&seeds.dp) {
            let mut s = vec![0.0; size];
            if dp.iter().any(|&v| v != 0.0) {
                self.model.rhs_jvp(self.options.t0, x, self.p, &zero, dp, &mut f, &mut s[..n]);
                self.stats.jvp_evals += 1;
                s[..n].iter_mut().for_each(|v| *v = -*v);
            }
            for (k, wk) in w.iter().enumerate() {
                s[n + k] = dot(wk, s0);
            }
            if s.iter().any(|&v| v != 0.0) {
                dense_lu_solve(&lu, size, &pivots, &mut s);
            }
            s.truncate(n);
            out.push(s);
        }
        Ok(out)
    }

    /// Integrates from `start` over horizons `first`, 10 `first`, .. until f (and the sensitivities'
    /// rates, with seeds) are within the tolerance: the horizon, the state and the sensitivities.
    fn integrate(&mut self, start: &[f64], seeds: Option<&SensitivitySeeds>, first: f64) -> Result<(f64, Vec<f64>, Vec<Vec<f64>>), IntegrationError> {
        let mut horizon = first.min(self.options.max_time);
        let limit = self.steps_taken().saturating_add(self.options.max_steps);
        loop {
            let (rate, x, s) = self.integrate_to(start, seeds, horizon, limit.saturating_sub(self.steps_taken()))?;
            if rate <= 1.0 {
                return Ok((horizon, x, s));
            }
            if seeds.is_none() {
                if let Some(steady) = self.one_newton_step_away(&x, start)? {
                    return Ok((horizon, steady, s));
                }
            }
            if horizon >= self.options.max_time {
                return Err(self.fail(self.options.t0 + horizon, FailureReason::NoSteadyState { rate }));
            }
            horizon = (horizon * 10.0).min(self.options.max_time);
        }
    }

    /// The steady state one Newton step from `x` (bordered by the conserved totals of `x_start`
    /// where J is singular), when that step is within the tolerance: x then lies within the
    /// tolerance of a steady state. The rate test alone cannot always see it: f = J (x - x_ss),
    /// so a fast mode turns the integration's own error (about rtol |x|) into rates |J| times
    /// the tolerance, and rounding alone leaves rates of |J| 1e-16 / rtol. Measured on
    /// Brannmark_JBC2010 at a start drawn in its box (rtol 1e-8): the rates at the ends of
    /// the horizons 1e3 .. 1e12 stayed between 1.1 and 13 times the tolerance, and the start
    /// failed with no steady state. One step only, so that the search never jumps to another
    /// steady state than the one the integration approaches.
    fn one_newton_step_away(&mut self, x: &[f64], x_start: &[f64]) -> Result<Option<Vec<f64>>, IntegrationError> {
        match self.newton_iterations(x, None, 1) {
            Newton::Converged(steady) => Ok(Some(steady)),
            Newton::Failed => Ok(None),
            Newton::Singular => Ok(self.conserved_newton_iterations(x, x_start, 1)?.map(|(steady, _)| steady)),
        }
    }

    /// One integration from `start` to `t0 + horizon`: the largest weighted norm of the rates
    /// (f, and each sensitivity's), the state and the sensitivities there.
    fn integrate_to(&mut self, start: &[f64], seeds: Option<&SensitivitySeeds>, horizon: f64, max_steps: usize) -> Result<(f64, Vec<f64>, Vec<Vec<f64>>), IntegrationError> {
        let n = start.len();
        let t_out = [self.options.t0 + horizon];
        if max_steps == 0 {
            return Err(self.fail(self.options.t0, FailureReason::TooManySteps(self.options.max_steps)));
        }
        let options = self.solver_options(max_steps);
        let problem = OdeProblem { model: self.model, p: self.p, t0: self.options.t0, x0: start, t_out: &t_out, sensitivities: seeds };
        let trajectory = simulate(&problem, self.options.method, &options).map_err(|mut e| {
            e.stats += self.stats;
            e
        })?;
        self.stats += trajectory.stats;
        let x = trajectory.state(0).to_vec();
        let f_end = self.rhs(&x);
        let mut rate = self.norm(&f_end, &x);
        let mut sensitivities = Vec::new();
        if let Some(seeds) = seeds {
            let mut f = vec![0.0; n];
            for (j, dp) in seeds.dp.iter().enumerate() {
                let s = trajectory.sensitivity(0, j).to_vec();
                let mut ds = vec![0.0; n];
                self.model.rhs_jvp(self.options.t0, &x, self.p, &s, dp, &mut f, &mut ds);
                self.stats.jvp_evals += 1;
                rate = rate.max(self.norm(&ds, &s));
                sensitivities.push(s);
            }
        }
        Ok((if rate.is_nan() { f64::INFINITY } else { rate }, x, sensitivities))
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn transpose(a: &mut [f64], n: usize) {
    for i in 0..n {
        for j in i + 1..n {
            a.swap(i * n + j, j * n + i);
        }
    }
}
