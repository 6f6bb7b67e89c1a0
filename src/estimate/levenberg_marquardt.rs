//! # Levenberg-Marquardt with bounds and linear inequalities
//!
//! Minimises F(theta) = sum phi(r_i(theta)) for a loss phi (see `robust`) over the feasible set of
//! `bounded_step`. Each iteration takes the step d of the convex QP
//!
//!     min |J~ d + r~|^2 + lambda |D d|^2   subject to the bounds and the linearised constraints,
//!
//! where J~, r~ are the rows sqrt(w_i/2) J_i, sqrt(w_i/2) r_i with the IRLS weights w_i of the loss
//! (w = 2 for l2, so J~ = J, r~ = r), and D = diag of J's column norms at the current iterate
//! (Moré 1978, eq. 6.3, takes their running maximum instead: see below; a zero column keeps its
//! last value, 1 at the start), and a log parameter moves at most one decade a step
//! (`bounded_step`). The columns
//! of the loss-free J set D: the IRLS weights of l1 (up to 1e6) would otherwise inflate D and
//! freeze a parameter.
//!
//! Why not Moré's running maximum of the column norms: a column's norm can fall by orders of
//! magnitude during a run, and D then stays at its largest value and damps that parameter for
//! good. A noise level estimated with the model (a PEtab sigma) is the case: its column is
//! proportional to the residuals, which fall by 1e5 from a far start to the fit, and with the
//! running maximum the sigma then crawled by a thousandth of a decade an iteration. Measured on
//! Boehm_JProteomeRes2014 (20 starts, seed 1, one thread): with the running maximum and no step
//! limit 5 starts ended above 5e5 in -ln L (stalled with a sigma 1e-4 of its fit, or at the
//! damping limit after an insensitive rate crossed its box), 2218 iterations, 9.9 s of CPU;
//! with current norms and the one-decade limit none above 250, 905 iterations, 3.5 s. With
//! 40 starts: 3 reached the best, none stalled, 2051 iterations.
//!
//! The damping follows the gain ratio rho = (F(theta) - F(theta + d)) / (L(0) - L(d)), L the
//! quadratic model (Madsen, Nielsen & Tingleff 2004, sec. 3.2, after Nielsen 1999): rho > 0 accepts
//! and sets lambda *= max(1/3, 1 - (2 rho - 1)^3), nu = 2; otherwise lambda *= nu, nu *= 2. A trial
//! point whose residuals cannot be evaluated (the problem returns Err, e.g. a failed integration)
//! is a rejected step, not a failure.
//!
//! ## Profiled noise scales
//!
//! A problem may set some noise sigmas to their optimum at every evaluation (`hierarchical`):
//! the rows r_i = u_i / s of such a sigma's cells then have s = sqrt(sum u^2 / n) from the same
//! u, and with the error-model rows that group's share of F is n ln(sum u^2) + const. Its
//! gradient is J'r, but its Gauss-Newton Hessian is 2 (J_g'J_g - (2/n) v v'), v = J_g' r_g:
//! the rank-one term is the Schur complement of the sigma in the joint problem (curvature
//! 2n/s^2, coupling -2v/s, both exact), and J'J alone leaves it out. Left out, each group whose
//! own gradient v stays nonzero at the optimum (every group but the only one) costs a linear
//! rate there: Boehm_JProteomeRes2014's three sigmas took about 16 full-accuracy iterations a
//! start at an actual-to-predicted reduction of 0.4-0.7, and far from it, where ln is concave,
//! J'J's model predicted a half to an eighth of the reductions the steps made. The problem
//! names the groups ([`ProfiledScales`]) and the step's model takes the term (`bounded_step`'s
//! second-order S). Where the term makes the model indefinite (a misfit the model can mostly
//! remove: along such directions the profiled objective is concave), lambda is raised at once
//! to make the damped matrix positive definite (`definite_damping`).
//!
//! ## The residuals' own curvature: NL2SOL's augmented model
//!
//! Gauss-Newton's J'J leaves out sum r_i Hess(r_i), which is small only where the residuals
//! are; where they stay large at the optimum (a model that cannot fit every cell, the drawn
//! starts of a benchmark problem far from its best fit) it converges linearly, at the rate
//! |sum r_i Hess(r_i)| / J'J along the slow direction, and LM's accepted steps with gain ratios
//! near 1 each gain a small fraction of the last. Dennis, Gay & Welsch's NL2SOL (ACM TOMS 7,
//! 1981) keeps a secant approximation A of that sum, updated from the change of J along each
//! accepted step (`secant_update`, A s = (J_new - J_old)' r_new), and after each step uses for
//! the next whichever model, J'J or J'J + A, predicted that step's reduction better; here A is
//! also used only where J'J + S + A + lambda D^2 is positive definite at the current damping
//! (an indefinite A would otherwise force lambda up and the step to nothing: Elowitz_Nature2000's
//! nominal start stopped on the step test 0.036 short of its optimum). Measured on the PEtab
//! benchmark problems (20 starts, seed 1, one thread): Elowitz_Nature2000 1907 -> 1706
//! iterations, 40 -> 32 s of CPU, its best drawn start -25.99 -> -49.24 in -ln L;
//! Brannmark_JBC2010 2255 -> 1898 iterations, 136 -> 111 s; Boehm_JProteomeRes2014 547 -> 488
//! iterations, the same optima. l2 only: a robust loss's IRLS rows are not the residuals whose
//! curvature A measures.
//!
//! ## Continuing a run
//!
//! A run can begin from another's [`Memory`], its damping and secant where it ended: the
//! full-accuracy phase of a start continues the warm-up's run this way (`local_fit`). Begun
//! afresh at tau's damping (1e-3), the full phase of Boehm_JProteomeRes2014's starts spent
//! two or three rejected steps raising lambda back to the 0.02-0.06 the warm-up had ended
//! with, then Gauss-Newton's linear rate until A was rebuilt: 169 full-phase iterations over
//! 20 starts, 125 when continued.
//!
//! ## Requirements on the optimization problem
//!
//! The problem implements [`Operator`] (theta -> weighted residuals), [`Jacobian`]
//! (theta -> their Jacobian) over nalgebra's `DVector<f64>` / `DMatrix<f64>`, and
//! [`ProfiledScales`] (by default: none). The initial parameter vector must be feasible (see
//! `FeasibleSet::project`).
//!
//! ## Stopping
//!
//! Gradient: |g_k| <= tol_g |J_k| |psi(r)| for every component of g_proj, the gradient with
//! components pushing out of an active bound removed: the cosine between the residuals and
//! each column of J (MINPACK's gtol test), blind to the objective's scale. A test against
//! tol_g (1 + F) stopped starts on a plateau at once (columns of norm 1e-7 give a gradient as
//! small whatever the misfit). Step: |d| <= tol_x (|theta| + tol_x). Objective: an accepted step whose
//! actual and predicted reductions are both <= tol_f F and whose gain ratio is at most 2
//! (MINPACK's ftol test, all three conditions: a step on a plateau that gains a hundred times
//! its tiny prediction is no sign of convergence, and ended the warm-up of 9 of
//! Boehm_JProteomeRes2014's 20 starts at their first step), and which the log parameters'
//! one-decade limit did not cut short (a cut step's model wanted to go farther: a slope too
//! gentle to gain much per decade, not a minimum); optionally it must hold for several accepted
//! steps in a row (`with_objective_steps`): on a plateau that steepens, the first step gains a
//! tiny amount as its tiny prediction said and the next gains ten to a hundred times more than
//! predicted, where at a minimum the next step gains less still. Damping limit: lambda
//! above 1e16 (no reduction possible at machine precision). The reason is kept in [`Termination`].
//!
//! ## References
//!
//! Jorge J. Moré (1978). The Levenberg-Marquardt algorithm: implementation and theory. In
//! Numerical Analysis, Lecture Notes in Mathematics 630, Springer, 105-116.
//!
//! Kaj Madsen, Hans Bruun Nielsen and Ole Tingleff (2004). Methods for non-linear least squares
//! problems, 2nd ed. IMM, Technical University of Denmark.

use argmin::core::{
    Error, IterState, Jacobian, Operator, Problem, Solver, State, TerminationReason,
    TerminationStatus, KV,
};
use nalgebra::{DMatrix, DVector};

use super::bounded_step::FeasibleSet;
use super::robust::Loss;

/// The state LM keeps: theta, gradient of F, Jacobian, residuals, cost F.
pub type LmState = IterState<DVector<f64>, DVector<f64>, DMatrix<f64>, (), DVector<f64>, f64>;

/// Why a local run stopped (besides argmin's iteration limit).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Termination {
    GradientTolerance,
    StepTolerance,
    ObjectiveTolerance,
    DampingLimit,
}

impl Termination {
    pub fn text(self) -> &'static str {
        match self {
            Termination::GradientTolerance => "gradient below tolerance",
            Termination::StepTolerance => "step below tolerance",
            Termination::ObjectiveTolerance => "objective reduction below tolerance",
            Termination::DampingLimit => "damping limit reached (no further reduction possible)",
        }
    }
}

/// Groups of residual rows whose common noise scale the problem sets to its optimum at every
/// evaluation (see the module documentation).
pub trait ProfiledScales {
    /// The groups at theta, the point of the latest Jacobian; none by default.
    fn profiled_groups(&self, _theta: &DVector<f64>) -> Vec<Vec<usize>> {
        Vec::new()
    }
}

/// The second-order term of profiled groups in F's model (units of F / 2, as J'J):
/// -sum (2 / n) v v', v = J_g' r_g over each group's rows (see the module documentation).
fn profiled_term(groups: &[Vec<usize>], j: &DMatrix<f64>, r: &DVector<f64>) -> Option<DMatrix<f64>> {
    let groups: Vec<&Vec<usize>> = groups.iter().filter(|g| !g.is_empty()).collect();
    if groups.is_empty() {
        return None;
    }
    let m = j.ncols();
    let mut s = DMatrix::zeros(m, m);
    for g in groups {
        let mut v = DVector::zeros(m);
        for &i in g {
            v.axpy(r[i], &j.row(i).transpose(), 1.0);
        }
        s.ger(-2.0 / g.len() as f64, &v, &v, 1.0);
    }
    Some(s)
}

/// The damping that makes J'J + S + lambda D^2 positive definite with room: twice the most
/// negative eigenvalue of D^-1 (J'J + S) D^-1, 0 when there is none. Where the misfit is mostly
/// one the model can remove, a profiled group's term outweighs its J'J (the profiled objective is
/// concave there along those directions); raising lambda by rejected steps would double nu each
/// time and leave the damping far above what the next steps need.
fn definite_damping(j: &DMatrix<f64>, s: &DMatrix<f64>, d_scale: &DVector<f64>) -> f64 {
    let m = j.ncols();
    let h = j.tr_mul(j) + s;
    let scaled = DMatrix::from_fn(m, m, |a, b| h[(a, b)] / (d_scale[a] * d_scale[b]));
    (-2.0 * scaled.symmetric_eigenvalues().min()).max(0.0)
}

/// Damping above this (relative to diag(J'J)/D^2, which Moré's D keeps near 1) means steps too
/// short to change theta in double precision.
const LAMBDA_LIMIT: f64 = 1e16;

#[derive(Clone)]
pub struct LevenbergMarquardt {
    loss: Loss,
    feasible: FeasibleSet,
    /// lambda_0 = tau max_j (J'J)_jj / D_j^2 (Madsen et al. 2004, eq. 3.14).
    tau: f64,
    tol_gradient: f64,
    tol_step: f64,
    tol_objective: f64,
    lambda: f64,
    nu: f64,
    d_scale: DVector<f64>,
    /// The profiled groups' term at the current iterate, in the weighted rows' units.
    second_order: Option<DMatrix<f64>>,
    /// The structured secant approximation A of sum r_i Hess(r_i) (`secant_update`), l2 only.
    secant: Option<DMatrix<f64>>,
    /// Whether the next step's model takes A (NL2SOL's choice between the two models).
    augmented: bool,
    stop: Option<Termination>,
    /// Accepted steps in a row the objective test must hold for before it stops the run.
    objective_steps: u32,
    /// Accepted steps in a row it has held for.
    levelled: u32,
    accepted: usize,
    rejected: usize,
    /// An earlier phase's damping and secant, taken by `init` instead of tau's rule.
    carried: Option<Memory>,
}

/// What a run has learnt of the objective where it ended: its damping and NL2SOL's secant
/// approximation A with the choice of model. A run continued from that point on a closer model
/// of the same residuals (the full phase after the warm-up) starts from them: begun again at
/// tau's damping it spent its first iterations in rejected steps raising lambda back to where
/// the warm-up had left it, and rebuilt A from nothing.
#[derive(Debug, Clone)]
pub struct Memory {
    lambda: f64,
    secant: Option<DMatrix<f64>>,
    augmented: bool,
}

impl LevenbergMarquardt {
    /// LM for `loss` on `feasible`, with tau = 1e-3 and tolerances 1e-10 (gradient, step,
    /// objective).
    pub fn new(loss: Loss, feasible: FeasibleSet) -> Self {
        let n = feasible.dim();
        LevenbergMarquardt {
            loss,
            feasible,
            tau: 1e-3,
            tol_gradient: 1e-10,
            tol_step: 1e-10,
            tol_objective: 1e-10,
            lambda: 0.0,
            nu: 2.0,
            d_scale: DVector::from_element(n, 1.0),
            second_order: None,
            secant: None,
            augmented: false,
            stop: None,
            objective_steps: 1,
            levelled: 0,
            accepted: 0,
            rejected: 0,
            carried: None,
        }
    }

    /// Begins where an earlier run's `memory` left off (see [`Memory`]).
    pub fn with_memory(mut self, memory: Memory) -> Self {
        self.carried = Some(memory);
        self
    }

    /// The damping and secant at the end of the run.
    pub fn memory(&self) -> Memory {
        Memory { lambda: self.lambda, secant: self.secant.clone(), augmented: self.augmented }
    }

    /// Initial damping factor tau, in (0, 1e6] (Madsen et al.: 1e-6 near the solution, up to 1).
    pub fn with_tau(mut self, tau: f64) -> Result<Self, Error> {
        if !(tau > 0.0 && tau <= 1e6) {
            return Err(invalid("Levenberg-Marquardt: tau must be in (0, 1e6]."));
        }
        self.tau = tau;
        Ok(self)
    }

    /// Gradient tolerance, in [0, 1).
    pub fn with_tol_gradient(mut self, tol: f64) -> Result<Self, Error> {
        self.tol_gradient = check_tolerance(tol, "gradient")?;
        Ok(self)
    }

    /// Step tolerance, in [0, 1).
    pub fn with_tol_step(mut self, tol: f64) -> Result<Self, Error> {
        self.tol_step = check_tolerance(tol, "step")?;
        Ok(self)
    }

    /// Relative objective tolerance, in [0, 1).
    pub fn with_tol_objective(mut self, tol: f64) -> Result<Self, Error> {
        self.tol_objective = check_tolerance(tol, "objective")?;
        Ok(self)
    }

    /// The objective test stops the run once it has held for `steps` accepted steps in a row
    /// (1, MINPACK's rule, by default; see the module documentation).
    pub fn with_objective_steps(mut self, steps: u32) -> Self {
        self.objective_steps = steps.max(1);
        self
    }

    /// Why the run stopped, when it stopped on one of LM's own criteria.
    pub fn termination(&self) -> Option<Termination> {
        self.stop
    }

    pub fn lambda(&self) -> f64 {
        self.lambda
    }

    /// (accepted, rejected) steps.
    pub fn steps(&self) -> (usize, usize) {
        (self.accepted, self.rejected)
    }

    /// J~ and r~: rows scaled by sqrt(w_i / 2).
    fn weighted(&self, j: &DMatrix<f64>, r: &DVector<f64>) -> (DMatrix<f64>, DVector<f64>) {
        let s = DVector::from_fn(r.len(), |i, _| (0.5 * self.loss.irls_weight(r[i])).sqrt());
        let mut jw = j.clone();
        for (i, mut row) in jw.row_iter_mut().enumerate() {
            row *= s[i];
        }
        (jw, r.component_mul(&s))
    }

    /// Gradient of F = sum phi(r_i): J' psi(r).
    fn gradient(&self, j: &DMatrix<f64>, r: &DVector<f64>) -> DVector<f64> {
        j.tr_mul(&r.map(|v| self.loss.psi(v)))
    }

    /// Moré's D at the start: J's column norms, 1 for a zero column.
    fn initial_scaling(j: &DMatrix<f64>) -> DVector<f64> {
        DVector::from_iterator(
            j.ncols(),
            j.column_iter()
                .map(|c| if c.norm() > 0.0 { c.norm() } else { 1.0 }),
        )
    }

    /// J's column norms at the new iterate (Moré's D, not his running maximum: see the module
    /// documentation); a zero column keeps its last value.
    fn update_scaling(&mut self, j: &DMatrix<f64>) {
        for (k, col) in j.column_iter().enumerate() {
            if col.norm() > 0.0 {
                self.d_scale[k] = col.norm();
            }
        }
    }

    /// The gradient with components that push out of an active bound removed.
    fn projected_gradient(&self, theta: &DVector<f64>, g: &DVector<f64>) -> DVector<f64> {
        let f = &self.feasible;
        DVector::from_fn(g.len(), |k, _| {
            let at_lower = theta[k] <= f.lower[k] && g[k] > 0.0;
            let at_upper = theta[k] >= f.upper[k] && g[k] < 0.0;
            if at_lower || at_upper {
                0.0
            } else {
                g[k]
            }
        })
    }

    fn gradient_converged(&self, theta: &DVector<f64>, g: &DVector<f64>, j: &DMatrix<f64>, r: &DVector<f64>) -> bool {
        let psi = r.map(|v| self.loss.psi(v)).norm();
        let g = self.projected_gradient(theta, g);
        j.column_iter().zip(g.iter()).all(|(c, gk)| gk.abs() <= self.tol_gradient * c.norm() * psi)
    }

    /// A rejected step: raise the damping (Nielsen), stop when it overflows.
    fn reject(&mut self) {
        self.rejected += 1;
        self.lambda *= self.nu;
        self.nu *= 2.0;
        if self.lambda > LAMBDA_LIMIT || self.lambda.is_nan() {
            self.stop = Some(Termination::DampingLimit);
        }
    }
}

fn invalid(text: &'static str) -> Error {
    Error::msg(format!("Invalid parameter: \"{text}\""))
}

fn check_tolerance(tol: f64, what: &str) -> Result<f64, Error> {
    if !(0.0..1.0).contains(&tol) {
        return Err(Error::msg(format!(
            "Invalid parameter: \"Levenberg-Marquardt: {what} tolerance must be in [0, 1).\""
        )));
    }
    Ok(tol)
}

/// A trial point that was evaluated: its residuals, cost and the gain ratio.
struct Trial {
    theta: DVector<f64>,
    residuals: DVector<f64>,
    cost: f64,
    rho: f64,
    predicted: f64,
    /// The reduction the other model (with or without the secant term) predicted for the step.
    predicted_other: f64,
}

impl<O> Solver<O, LmState> for LevenbergMarquardt
where
    O: Operator<Param = DVector<f64>, Output = DVector<f64>>
        + Jacobian<Param = DVector<f64>, Jacobian = DMatrix<f64>>
        + ProfiledScales,
{
    fn name(&self) -> &str {
        "Levenberg-Marquardt (bounded, Moré scaling, Nielsen damping)"
    }

    fn init(
        &mut self,
        problem: &mut Problem<O>,
        mut state: LmState,
    ) -> Result<(LmState, Option<KV>), Error> {
        let theta = state.take_param().ok_or_else(|| {
            Error::msg("`LevenbergMarquardt` requires an initial parameter vector.")
        })?;
        if theta.len() != self.feasible.dim() {
            return Err(Error::msg(
                "`LevenbergMarquardt`: parameter dimension differs from the bounds.",
            ));
        }
        let r = problem.apply(&theta)?;
        let j = problem.jacobian(&theta)?;
        self.d_scale = Self::initial_scaling(&j);
        let (jw, rw) = self.weighted(&j, &r);
        self.second_order = self.profiled(problem, &theta, &jw, &rw)?;
        let diag_max = (0..theta.len())
            .map(|k| jw.column(k).norm_squared() / (self.d_scale[k] * self.d_scale[k]))
            .fold(0.0, f64::max);
        self.lambda = self.tau * diag_max.max(f64::MIN_POSITIVE);
        if let Some(m) = self.carried.take() {
            self.lambda = m.lambda;
            self.secant = m.secant.filter(|a| a.nrows() == theta.len());
            self.augmented = m.augmented && self.secant.is_some();
        }
        self.nu = 2.0;
        let cost = self.loss.objective(r.as_slice());
        let g = self.gradient(&j, &r);
        if self.gradient_converged(&theta, &g, &j, &r) {
            self.stop = Some(Termination::GradientTolerance);
        }
        Ok((
            state
                .param(theta)
                .residuals(r)
                .jacobian(j)
                .gradient(g)
                .cost(cost),
            None,
        ))
    }

    fn next_iter(
        &mut self,
        problem: &mut Problem<O>,
        state: LmState,
    ) -> Result<(LmState, Option<KV>), Error> {
        let theta = state
            .get_param()
            .ok_or_else(|| Error::msg("LM: `param` not set"))?
            .clone();
        let cost = state.get_cost();
        let Some(trial) = self.trial(problem, &state, &theta, cost)? else {
            return Ok((state, None));
        };
        if trial.rho <= 0.0 {
            self.reject();
            return Ok((state, None));
        }
        // The Jacobian at the accepted point; failing to get it rejects the step like a failed
        // residual evaluation.
        let Ok(j) = problem.jacobian(&trial.theta) else {
            self.reject();
            return Ok((state, None));
        };
        self.accepted += 1;
        self.update_scaling(&j);
        let (jw, rw) = self.weighted(&j, &trial.residuals);
        self.second_order = self.profiled(problem, &trial.theta, &jw, &rw)?;
        if self.loss == Loss::L2 {
            let actual = cost - trial.cost;
            // NL2SOL's choice: the next step takes the model whose prediction of this step's
            // reduction came closer.
            if self.secant.is_some() && (trial.predicted_other - actual).abs() < (trial.predicted - actual).abs() {
                self.augmented = !self.augmented;
            }
            let (j_old, r_old) = (
                state.get_jacobian().ok_or_else(|| Error::msg("LM: `jacobian` not set"))?,
                state.get_residuals().ok_or_else(|| Error::msg("LM: `residuals` not set"))?,
            );
            self.secant_update(&(&trial.theta - &theta), j_old, r_old, &j, &trial.residuals);
        }
        self.lambda *= (1.0 - (2.0 * trial.rho - 1.0).powi(3)).max(1.0 / 3.0);
        self.nu = 2.0;
        let reduction = cost - trial.cost;
        // MINPACK's third condition, rho <= 2: a step that gained far more than its model
        // predicted says the model is poor there, not that the objective has levelled off. Nor
        // does a step the log parameters' step limit cut short: its model wanted to go farther,
        // across a plateau (a start where the outputs saturate), not into a minimum.
        let levelled = reduction <= self.tol_objective * cost
            && trial.predicted <= self.tol_objective * cost
            && trial.rho <= 2.0
            && !self.feasible.at_step_limit(&theta, &trial.theta);
        self.levelled = if levelled { self.levelled + 1 } else { 0 };
        if self.levelled >= self.objective_steps {
            self.stop = Some(Termination::ObjectiveTolerance);
        }
        let g = self.gradient(&j, &trial.residuals);
        if self.gradient_converged(&trial.theta, &g, &j, &trial.residuals) {
            self.stop = Some(Termination::GradientTolerance);
        }
        let state = state
            .param(trial.theta)
            .residuals(trial.residuals)
            .jacobian(j)
            .gradient(g)
            .cost(trial.cost);
        Ok((state, None))
    }

    fn terminate(&mut self, _state: &LmState) -> TerminationStatus {
        // A stop request (SIGINT, SIGTERM) ends the run at the iterate it has, the best so far:
        // the caller marks the fit interrupted.
        if crate::interrupt::requested() {
            return TerminationStatus::Terminated(TerminationReason::Interrupt);
        }
        match self.stop {
            Some(t) => {
                TerminationStatus::Terminated(TerminationReason::SolverExit(t.text().into()))
            }
            None => TerminationStatus::NotTerminated,
        }
    }
}

impl LevenbergMarquardt {
    /// The second-order term of the next step's model: the profiled groups' term, plus A where
    /// the augmented model is in use.
    fn model_term(&self) -> Option<DMatrix<f64>> {
        match (&self.second_order, self.augmented.then_some(self.secant.as_ref()).flatten()) {
            (Some(s), Some(a)) => Some(s + a),
            (Some(s), None) => Some(s.clone()),
            (None, Some(a)) => Some(a.clone()),
            (None, None) => None,
        }
    }

    /// Dennis, Gay and Welsch's update of A (NL2SOL, "An adaptive nonlinear least-squares
    /// algorithm", ACM TOMS 7, 1981): with
    /// s the step, y = J_new' r_new - J_old' r_old the gradient's change and
    /// y# = (J_new - J_old)' r_new what the residuals' own curvature did along s,
    /// A+ = tA + ((y# - tA s) y' + y (y# - tA s)') / y's - ((y# - tA s)'s) y y' / (y's)^2,
    /// the sizing t = min(1, |s'y#| / |s'A s|) shrinking an A that overstates the curvature;
    /// skipped unless y's > 0.
    fn secant_update(&mut self, s: &DVector<f64>, j_old: &DMatrix<f64>, r_old: &DVector<f64>, j_new: &DMatrix<f64>, r_new: &DVector<f64>) {
        let y_sharp = (j_new - j_old).tr_mul(r_new);
        let y = j_new.tr_mul(r_new) - j_old.tr_mul(r_old);
        let ys = y.dot(s);
        if !(ys > 0.0) || !y_sharp.iter().all(|v| v.is_finite()) {
            return;
        }
        let m = s.len();
        let a = self.secant.take().unwrap_or_else(|| DMatrix::zeros(m, m));
        let a_s = &a * s;
        let s_a_s = s.dot(&a_s);
        let t = if s_a_s.abs() > 0.0 { (s.dot(&y_sharp).abs() / s_a_s.abs()).min(1.0) } else { 1.0 };
        let w = &y_sharp - &a_s * t;
        let mut next = a * t;
        next.ger(1.0 / ys, &w, &y, 1.0);
        next.ger(1.0 / ys, &y, &w, 1.0);
        next.ger(-w.dot(s) / (ys * ys), &y, &y, 1.0);
        self.secant = Some(next);
    }

    /// The profiled groups' term at theta for its weighted Jacobian and residuals; only for the
    /// l2 loss, whose rows are the u / s the term assumes.
    fn profiled<O: ProfiledScales>(
        &self,
        problem: &mut Problem<O>,
        theta: &DVector<f64>,
        jw: &DMatrix<f64>,
        rw: &DVector<f64>,
    ) -> Result<Option<DMatrix<f64>>, Error> {
        if self.loss != Loss::L2 {
            return Ok(None);
        }
        let groups = problem.problem("profiled_groups_count", |o| Ok(o.profiled_groups(theta)))?;
        Ok(profiled_term(&groups, jw, rw))
    }

    /// Computes the bounded step and evaluates the trial point. None: the step was rejected
    /// (failed QP or failed evaluation) or was below the step tolerance (then `stop` is set).
    fn trial<O>(
        &mut self,
        problem: &mut Problem<O>,
        state: &LmState,
        theta: &DVector<f64>,
        cost: f64,
    ) -> Result<Option<Trial>, Error>
    where
        O: Operator<Param = DVector<f64>, Output = DVector<f64>>,
    {
        let r = state
            .get_residuals()
            .ok_or_else(|| Error::msg("LM: `residuals` not set"))?;
        let j = state
            .get_jacobian()
            .ok_or_else(|| Error::msg("LM: `jacobian` not set"))?;
        let (jw, rw) = self.weighted(j, r);
        if let Some(s) = &self.second_order {
            self.lambda = self.lambda.max(definite_damping(&jw, s, &self.d_scale));
        }
        // The augmented model only where it is convex at the current damping: an A that needs
        // more would shorten the step to nothing (NL2SOL falls back to Gauss-Newton there too).
        let mut term = self.model_term();
        if self.augmented && term.as_ref().is_some_and(|t| definite_damping(&jw, t, &self.d_scale) > self.lambda) {
            self.augmented = false;
            term = self.model_term();
        }
        let Ok(next) = self
            .feasible
            .step(theta, &jw, &rw, term.as_ref(), &self.d_scale, self.lambda)
        else {
            self.reject();
            return Ok(None);
        };
        let d = &next - theta;
        if d.norm() <= self.tol_step * (theta.norm() + self.tol_step) {
            self.stop = Some(Termination::StepTolerance);
            return Ok(None);
        }
        // L(0) - L(d) = |r~|^2 - |J~ d + r~|^2 - d'S d (F is measured in the same units as L),
        // and what the model not in use predicts for the same step.
        let quadratic = |s: Option<&DMatrix<f64>>| s.map_or(0.0, |s| d.dot(&(s * &d)));
        let gauss_newton = rw.norm_squared() - (&jw * &d + &rw).norm_squared() - quadratic(self.second_order.as_ref());
        let with_secant = gauss_newton - quadratic(self.secant.as_ref());
        let (predicted, predicted_other) =
            if self.augmented { (with_secant, gauss_newton) } else { (gauss_newton, with_secant) };
        let residuals = match problem.apply(&next) {
            Ok(v) => v,
            Err(_) => {
                self.reject();
                return Ok(None);
            }
        };
        let new_cost = self.loss.objective(residuals.as_slice());
        let rho = if predicted > 0.0 && new_cost.is_finite() {
            (cost - new_cost) / predicted
        } else {
            -1.0
        };
        Ok(Some(Trial {
            theta: next,
            residuals,
            cost: new_cost,
            rho,
            predicted,
            predicted_other,
        }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use argmin::core::Executor;

    fn unit_box(lo: f64, hi: f64) -> FeasibleSet {
        FeasibleSet::new(
            DVector::from_element(1, lo),
            DVector::from_element(1, hi),
            vec![super::super::Scale::Lin],
            &[],
        )
    }

    /// r(x) = slope x - target, J = slope; the residual fails to evaluate above `fails_above`.
    struct Line {
        slope: f64,
        target: f64,
        fails_above: f64,
    }

    impl Line {
        /// r = x - 3.
        fn to_three(fails_above: f64) -> Self {
            Line { slope: 1.0, target: 3.0, fails_above }
        }

        /// r = slope x - 1: with a small slope, a gentle slope or a plateau.
        fn sloped(slope: f64) -> Self {
            Line { slope, target: 1.0, fails_above: f64::INFINITY }
        }
    }

    impl Operator for Line {
        type Param = DVector<f64>;
        type Output = DVector<f64>;
        fn apply(&self, x: &DVector<f64>) -> Result<DVector<f64>, Error> {
            if x[0] > self.fails_above {
                return Err(Error::msg("evaluation failed"));
            }
            Ok(DVector::from_element(1, self.slope * x[0] - self.target))
        }
    }

    impl Jacobian for Line {
        type Param = DVector<f64>;
        type Jacobian = DMatrix<f64>;
        fn jacobian(&self, _x: &DVector<f64>) -> Result<DMatrix<f64>, Error> {
            Ok(DMatrix::from_element(1, 1, self.slope))
        }
    }

    impl ProfiledScales for Line {}

    fn run(lm: LevenbergMarquardt, problem: Line, iters: u64) -> (f64, LevenbergMarquardt) {
        let res = Executor::new(problem, lm)
            .configure(|s| s.param(DVector::from_element(1, 0.0)).max_iters(iters))
            .run()
            .unwrap();
        (res.state.get_param().unwrap()[0], res.solver)
    }

    /// r = (theta - 10, 0.05 (e^theta - 0.01)): residuals that cannot both vanish, and at the
    /// minimiser theta* = 3.8999795566927 (the root of F'(theta), found by bracketing apart from
    /// this code) their curvature sum r_i r_i'' is 0.86 of J'J, so Gauss-Newton converges
    /// linearly at that rate: 193 iterations from 0 to |F'| < 1e-12. With the secant term the
    /// convergence is superlinear.
    struct LargeResidual;

    impl Operator for LargeResidual {
        type Param = DVector<f64>;
        type Output = DVector<f64>;
        fn apply(&self, x: &DVector<f64>) -> Result<DVector<f64>, Error> {
            Ok(DVector::from_vec(vec![x[0] - 10.0, 0.05 * (x[0].exp() - 0.01)]))
        }
    }

    impl Jacobian for LargeResidual {
        type Param = DVector<f64>;
        type Jacobian = DMatrix<f64>;
        fn jacobian(&self, x: &DVector<f64>) -> Result<DMatrix<f64>, Error> {
            Ok(DMatrix::from_vec(2, 1, vec![1.0, 0.05 * x[0].exp()]))
        }
    }

    impl ProfiledScales for LargeResidual {}

    #[test]
    fn the_secant_term_makes_a_large_residual_problem_converge_superlinearly() {
        let lm = LevenbergMarquardt::new(Loss::L2, unit_box(-10.0, 20.0));
        let res = Executor::new(LargeResidual, lm)
            .configure(|s| s.param(DVector::from_element(1, 0.0)).max_iters(40))
            .run()
            .unwrap();
        let theta = res.state.get_param().unwrap()[0];
        assert!((theta - 3.8999795566927).abs() < 1e-8, "theta {theta} after {} iterations", res.state.get_iter());
        assert!(res.solver.termination().is_some(), "stopped by the iteration limit");
    }

    /// Dennis, Gay and Welsch's update satisfies the secant condition A+ s = y# and keeps A
    /// symmetric, from a prior A and with its sizing.
    #[test]
    fn secant_update_satisfies_the_secant_condition() {
        let mut next = crate::test_support::sequence(5);
        let (n, m) = (7, 3);
        let mut random = |rows: usize, cols: usize| DMatrix::from_fn(rows, cols, |_, _| next());
        let (j_old, r_old, r_new) = (random(n, m), random(n, 1).column(0).into_owned(), random(n, 1).column(0).into_owned());
        let j_new = &j_old + random(n, m) * 0.1;
        let s = random(m, 1).column(0).into_owned();
        let b = random(m, m);
        let mut lm = LevenbergMarquardt::new(Loss::L2, FeasibleSet::new(DVector::from_element(m, -1.0), DVector::from_element(m, 1.0), vec![super::super::Scale::Lin; m], &[]));
        lm.secant = Some(&b + b.transpose());
        // The update needs y's > 0: the step's sign chosen so.
        let y = j_new.tr_mul(&r_new) - j_old.tr_mul(&r_old);
        let s = if y.dot(&s) > 0.0 { s } else { -s };
        lm.secant_update(&s, &j_old, &r_old, &j_new, &r_new);
        let a = lm.secant.expect("updated");
        let y_sharp = (&j_new - &j_old).tr_mul(&r_new);
        assert!((&a * &s - &y_sharp).norm() <= 1e-12 * y_sharp.norm().max(1.0));
        assert!((&a - a.transpose()).norm() <= 1e-14 * a.norm());
    }

    #[test]
    fn defaults_and_setters() {
        let lm = LevenbergMarquardt::new(Loss::L2, unit_box(-1.0, 1.0));
        assert_eq!(lm.tau, 1e-3);
        assert_eq!(
            (lm.tol_gradient, lm.tol_step, lm.tol_objective),
            (1e-10, 1e-10, 1e-10)
        );
        let lm = lm.with_tau(0.5).unwrap().with_tol_step(1e-6).unwrap();
        assert_eq!((lm.tau, lm.tol_step), (0.5, 1e-6));
        let lm = lm
            .with_tol_gradient(0.0)
            .unwrap()
            .with_tol_objective(1e-3)
            .unwrap();
        assert_eq!((lm.tol_gradient, lm.tol_objective), (0.0, 1e-3));
    }

    #[test]
    fn setters_reject_invalid_values() {
        let lm = || LevenbergMarquardt::new(Loss::L2, unit_box(-1.0, 1.0));
        for tau in [0.0, -1.0, 2e6, f64::NAN] {
            let e = lm().with_tau(tau).err().unwrap().to_string();
            assert_eq!(
                e,
                "Invalid parameter: \"Levenberg-Marquardt: tau must be in (0, 1e6].\""
            );
        }
        for tol in [-1e-3, 1.0, f64::NAN] {
            assert!(lm()
                .with_tol_gradient(tol)
                .err()
                .unwrap()
                .to_string()
                .contains("gradient tolerance"));
            assert!(lm()
                .with_tol_step(tol)
                .err()
                .unwrap()
                .to_string()
                .contains("step tolerance"));
            assert!(lm()
                .with_tol_objective(tol)
                .err()
                .unwrap()
                .to_string()
                .contains("objective tolerance"));
        }
    }

    /// r = x - 3 from x = 0 with tau = 1: D = 1, lambda_0 = 1.
    /// Step 1: d = -J'r / (J'J + lambda) = 3/2, x = 1.5; the model is exact, so rho = 1 and
    /// lambda = 1 * max(1/3, 1 - (2 - 1)^3) = 1/3. Step 2: d = 1.5 / (4/3) = 1.125, x = 2.625.
    #[test]
    fn two_iterations_by_hand() {
        let lm = || {
            LevenbergMarquardt::new(Loss::L2, unit_box(-10.0, 10.0))
                .with_tau(1.0)
                .unwrap()
        };
        let (x, s) = run(
            lm(),
            Line::to_three(f64::INFINITY),
            1,
        );
        assert!((x - 1.5).abs() < 1e-15);
        assert!((s.lambda() - 1.0 / 3.0).abs() < 1e-15);
        let (x, s) = run(
            lm(),
            Line::to_three(f64::INFINITY),
            2,
        );
        assert!((x - 2.625).abs() < 1e-15);
        assert!((s.lambda() - 1.0 / 9.0).abs() < 1e-15);
        assert_eq!(s.steps(), (2, 0));
    }

    /// The first trial x = 1.5 fails to evaluate (fails above 1.25): rejected, lambda = 1 * nu = 2,
    /// nu = 4, x stays 0. Step 2: d = 3 / (1 + 2) = 1, x = 1 evaluates; rho = 1, lambda = 2/3.
    #[test]
    fn failed_trial_is_a_rejected_step() {
        let lm = || {
            LevenbergMarquardt::new(Loss::L2, unit_box(-10.0, 10.0))
                .with_tau(1.0)
                .unwrap()
        };
        let (x, s) = run(lm(), Line::to_three(1.25), 1);
        assert_eq!(x, 0.0);
        assert_eq!((s.lambda(), s.nu, s.steps()), (2.0, 4.0, (0, 1)));
        let (x, s) = run(lm(), Line::to_three(1.25), 2);
        assert!((x - 1.0).abs() < 1e-15);
        assert!((s.lambda() - 2.0 / 3.0).abs() < 1e-15);
    }

    /// With x <= 1 the unconstrained step to 1.5 crosses the bound; the QP step ends exactly on it,
    /// where the projected gradient vanishes (its only component pushes out of the active bound).
    #[test]
    fn bounded_step_lands_on_the_bound() {
        let lm = LevenbergMarquardt::new(Loss::L2, unit_box(-10.0, 1.0))
            .with_tau(1.0)
            .unwrap();
        let (x, s) = run(
            lm.clone(),
            Line::to_three(f64::INFINITY),
            1,
        );
        assert_eq!(x, 1.0);
        let (x, s2) = run(
            lm,
            Line::to_three(f64::INFINITY),
            50,
        );
        assert_eq!(x, 1.0);
        assert_eq!(s.steps(), (1, 0));
        assert_eq!(s2.termination(), Some(Termination::GradientTolerance));
    }

    /// For u linear in theta (u = A theta - y) Gauss-Newton neglects nothing, so J'J + S of two
    /// profiled groups must equal the Hessian of the profiled objective
    /// Phi = sum_g (n_g / 2) ln(sum u_g^2) (F / 2 up to a constant), here by central differences
    /// (step 1e-4, error O(h^2) ~ 1e-8 of Phi's curvature, rounding 1e-16 Phi / h^2 ~ 1e-8).
    #[test]
    fn profiled_term_completes_the_profiled_hessian() {
        let a = DMatrix::from_row_slice(5, 2, &[1.0, 0.3, 0.5, -1.2, 2.0, 0.1, -0.7, 0.9, 0.2, 1.5]);
        let y = DVector::from_column_slice(&[0.4, -1.1, 2.3, 0.6, 1.9]);
        let groups = vec![vec![0, 1, 2], vec![3, 4]];
        let phi = |theta: &DVector<f64>| {
            let u = &a * theta - &y;
            groups.iter().map(|g| 0.5 * g.len() as f64 * g.iter().map(|&i| u[i] * u[i]).sum::<f64>().ln()).sum::<f64>()
        };
        let theta = DVector::from_column_slice(&[0.8, -0.3]);
        // The rows LM sees: r = u / s_g, J = A / s_g, s_g = sqrt(sum u_g^2 / n_g).
        let u = &a * &theta - &y;
        let mut r = u.clone();
        let mut j = a.clone();
        for g in &groups {
            let s = (g.iter().map(|&i| u[i] * u[i]).sum::<f64>() / g.len() as f64).sqrt();
            for &i in g {
                r[i] /= s;
                j.row_mut(i).scale_mut(1.0 / s);
            }
        }
        let model = j.tr_mul(&j) + profiled_term(&groups, &j, &r).unwrap();
        let h = 1e-4;
        for k in 0..2 {
            for l in 0..2 {
                let at = |dk: f64, dl: f64| {
                    let mut t = theta.clone();
                    t[k] += dk;
                    t[l] += dl;
                    phi(&t)
                };
                let fd = (at(h, h) - at(h, -h) - at(-h, h) + at(-h, -h)) / (4.0 * h * h);
                assert!((model[(k, l)] - fd).abs() <= 1e-6 * model.norm(), "({k}, {l}): {} vs {fd}", model[(k, l)]);
            }
        }
        // And J'J alone is off by the term (so the test can tell).
        assert!((j.tr_mul(&j) - &model).norm() > 1e-2 * model.norm());
    }

    /// r(x) = 1e-7 x - 1: a plateau, whose gradient at x = 0 (2e-7) is below tol (1 + F) for
    /// the warm-up's tol 1e-6, while the residual lies wholly along the column (cosine 1).
    /// The scale-free test lets LM go on to the minimum at 1e7.
    #[test]
    fn a_plateau_is_no_stationary_point() {
        let lm = LevenbergMarquardt::new(Loss::L2, unit_box(-1e8, 1e8)).with_tol_gradient(1e-6).unwrap();
        let res = Executor::new(Line::sloped(1e-7), lm).configure(|s| s.param(DVector::from_element(1, 0.0)).max_iters(50)).run().unwrap();
        assert!((res.state.get_param().unwrap()[0] - 1e7).abs() <= 1e-3, "{:?}", res.state.get_param());
    }

    /// A second run from where a loose first run ended on `LargeResidual` (the warm-up, then
    /// the full phase): begun from the first run's memory it has the secant's curvature from
    /// its first step, where a fresh run takes Gauss-Newton's linear rate until A is rebuilt,
    /// so it converges in fewer iterations (3 against 4 here).
    #[test]
    fn a_run_continued_from_an_earlier_runs_memory_keeps_its_damping_and_secant() {
        let first = LevenbergMarquardt::new(Loss::L2, unit_box(-10.0, 20.0)).with_tol_objective(1e-3).unwrap();
        let res = Executor::new(LargeResidual, first).configure(|s| s.param(DVector::from_element(1, 0.0)).max_iters(40)).run().unwrap();
        let (theta1, memory) = (res.state.get_param().unwrap().clone(), res.solver.memory());
        assert!(memory.secant.is_some() && memory.augmented, "{memory:?}");
        let second = |lm: LevenbergMarquardt| {
            let res = Executor::new(LargeResidual, lm).configure(|s| s.param(theta1.clone()).max_iters(40)).run().unwrap();
            (res.state.get_param().unwrap()[0], res.state.get_iter(), res.solver.steps())
        };
        let (fresh, fresh_iter, fresh_steps) = second(LevenbergMarquardt::new(Loss::L2, unit_box(-10.0, 20.0)));
        let (carried, carried_iter, carried_steps) = second(LevenbergMarquardt::new(Loss::L2, unit_box(-10.0, 20.0)).with_memory(memory));
        for theta in [fresh, carried] {
            assert!((theta - 3.8999795566927).abs() < 1e-8, "theta {theta}");
        }
        assert!(carried_iter < fresh_iter, "carried {carried_iter} iterations {carried_steps:?}, fresh {fresh_iter} {fresh_steps:?}");
    }

    /// With two steps asked, the objective test must hold on two accepted steps in a row: on
    /// `LargeResidual` from 0 with the loose tolerance 1e-3 the run goes one accepted step past
    /// where MINPACK's single-step rule stops, and ends nearer theta* (the step after a levelled
    /// one, on a converging run, levels too).
    #[test]
    fn the_objective_test_can_ask_for_levelled_steps_in_a_row() {
        let run = |steps| {
            let lm = LevenbergMarquardt::new(Loss::L2, unit_box(-10.0, 20.0)).with_tol_objective(1e-3).unwrap().with_objective_steps(steps);
            let res = Executor::new(LargeResidual, lm).configure(|s| s.param(DVector::from_element(1, 0.0)).max_iters(40)).run().unwrap();
            (res.state.get_param().unwrap()[0], res.solver.steps().0, res.solver.termination())
        };
        let (one, one_accepted, one_stop) = run(1);
        let (two, two_accepted, two_stop) = run(2);
        assert_eq!((one_stop, two_stop), (Some(Termination::ObjectiveTolerance), Some(Termination::ObjectiveTolerance)));
        assert_eq!(two_accepted, one_accepted + 1, "theta {one} against {two}");
        assert!((two - 3.8999795566927).abs() < (one - 3.8999795566927).abs(), "theta {one} against {two}");
    }

    /// r = 0.04 theta - 1 for a log10 parameter theta: a slope so gentle that a one-decade
    /// step from 0 gains 8 % of F, below a loose objective tolerance of 10 %, with a gain ratio
    /// of 1 (the residual is linear). The step was cut short by the decade limit, though: the
    /// minimum is 25 decades on, and LM goes there instead of stopping after the first step.
    #[test]
    fn a_step_cut_short_by_the_decade_limit_is_no_levelling_off() {
        let log_box = FeasibleSet::new(DVector::from_element(1, -5.0), DVector::from_element(1, 40.0), vec![super::super::Scale::Log10], &[]);
        let lm = LevenbergMarquardt::new(Loss::L2, log_box).with_tol_objective(0.1).unwrap();
        let res = Executor::new(Line::sloped(0.04), lm).configure(|s| s.param(DVector::from_element(1, 0.0)).max_iters(60)).run().unwrap();
        let theta = res.state.get_param().unwrap()[0];
        assert!((theta - 25.0).abs() < 1e-6, "theta {theta} after {} iterations, {:?}", res.state.get_iter(), res.solver.termination());
    }
}
