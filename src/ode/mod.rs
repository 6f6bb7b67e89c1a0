//! Integrators: `simulate(problem, method, options) -> Trajectory` (states, and forward
//! sensitivities when asked, at the sample times, with counters), or an [`IntegrationError`]
//! as a value. The rest of `ident` sees only the types of this file.
//!
//! The methods are written here rather than wrapped from a library so that the band LU, the
//! exact counters, the sensitivity stages that reuse the Newton factorisation and the discrete
//! adjoint all see the method's internals:
//! - [`dopri5`]: Dormand-Prince 5(4), explicit, for non-stiff models;
//! - [`esdirk5`]: Kennedy & Carpenter's ESDIRK5(4)7L[2]SA2, L-stable, for stiff models;
//! - [`linear_solver`]: dense and band LU of the Newton matrix;
//! - [`error_norm`], [`step_size`], [`sample_output`], [`augmented_system`]: what both share;
//! - [`record`]: what a forward solve keeps for the backward sweeps of [`adjoint`];
//! - [`switching`]: the sensitivities' jump at a breakpoint the parameters move, and its
//!   transpose in the adjoints;
//! - [`steady_state`]: f(x, p) = 0 by Newton (and integration where Newton fails), with
//!   sensitivities and the adjoint's gradient.

pub mod adjoint;
mod augmented_system;
mod continuous_adjoint;
pub mod dopri5;
pub mod error_norm;
pub mod esdirk5;
pub mod linear_solver;
mod record;
mod sample_output;
pub mod steady_state;
mod step_size;
mod switching;

#[cfg(test)]
mod rooted_trees;
#[cfg(test)]
mod test_problems;
#[cfg(test)]
mod tests;

use crate::model::Model;
pub use adjoint::AdjointGradient;
pub use record::Tape;
use augmented_system::AugmentedSystem;
use sample_output::SampleOutput;

/// An integration method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Method {
    /// Dormand-Prince 5(4) with its 4th-order dense output: for non-stiff models.
    Dopri5,
    /// An L-stable, stiffly accurate ESDIRK of order 5 (embedded 4) with the exact Jacobian and
    /// a dense or band LU: for stiff models.
    Esdirk5,
}

impl Method {
    pub const ALL: [Method; 2] = [Method::Dopri5, Method::Esdirk5];

    /// The name used in problem files, `fit.json` and reports.
    pub fn name(self) -> &'static str {
        match self {
            Method::Dopri5 => "dopri5",
            Method::Esdirk5 => "esdirk5",
        }
    }

    pub fn from_name(name: &str) -> Option<Method> {
        Method::ALL.into_iter().find(|m| m.name() == name)
    }

    pub fn is_implicit(self) -> bool {
        matches!(self, Method::Esdirk5)
    }
}

/// Error control and limits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverOptions {
    pub rtol: f64,
    pub atol: f64,
    /// Give up after this many steps (accepted and rejected).
    pub max_steps: usize,
    /// Keep the dense output of every step in the trajectory (for adjoints and plotting).
    pub keep_dense: bool,
    /// Let the implicit method sample its stiff steps by its quintic Hermite (values and
    /// slopes at the step ends) instead of its stage extension. The Hermite is of higher order
    /// on slow components, but a stiff component carries its admissible error times the
    /// stiffness times h into it; a caller that reads only slow components (an observed motor
    /// speed, not its current) may prefer it. Either way no step stops at a sample.
    pub interpolate_stiff: bool,
}

impl Default for SolverOptions {
    fn default() -> Self {
        SolverOptions { rtol: 1e-8, atol: 1e-10, max_steps: 5_000_000, keep_dense: false, interpolate_stiff: false }
    }
}

/// Forward sensitivity directions. Direction j integrates S_j' = f_x S_j + f_p dp_j from
/// S_j(t0) = s0_j: a model parameter is (s0 = 0, dp = e_k), an initial state is (s0 = e_i, dp = 0),
/// and any linear combination (a parameter in log scale, say) is a direction too.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SensitivitySeeds {
    /// Initial sensitivities, one vector of n_states per direction.
    pub s0: Vec<Vec<f64>>,
    /// Parameter directions, one vector of n_parameters per direction.
    pub dp: Vec<Vec<f64>>,
}

impl SensitivitySeeds {
    pub fn len(&self) -> usize {
        self.s0.len()
    }
    pub fn is_empty(&self) -> bool {
        self.s0.is_empty()
    }
}

/// An initial-value problem with output at given times.
#[derive(Clone, Copy)]
pub struct OdeProblem<'a> {
    pub model: &'a dyn Model,
    pub p: &'a [f64],
    pub t0: f64,
    pub x0: &'a [f64],
    /// Sample times, non-decreasing, each >= t0 (a sample at t0 gets x0).
    pub t_out: &'a [f64],
    pub sensitivities: Option<&'a SensitivitySeeds>,
}

/// Work counters of one integration (as a shard file stores them too).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub struct Stats {
    /// Accepted steps.
    pub steps: usize,
    pub rejected_steps: usize,
    /// Evaluations of f (values only).
    pub rhs_evals: usize,
    /// Evaluations of an exact Jacobian-vector product f_x v + f_p w.
    pub jvp_evals: usize,
    /// Evaluations of the full state Jacobian f_x.
    pub jac_evals: usize,
    /// LU factorisations of the Newton matrix.
    pub factorizations: usize,
    pub newton_iterations: usize,
}

impl std::ops::Sub for Stats {
    type Output = Stats;
    /// The work done between two readings of a running total (`later - earlier`).
    fn sub(self, o: Stats) -> Stats {
        Stats {
            steps: self.steps - o.steps,
            rejected_steps: self.rejected_steps - o.rejected_steps,
            rhs_evals: self.rhs_evals - o.rhs_evals,
            jvp_evals: self.jvp_evals - o.jvp_evals,
            jac_evals: self.jac_evals - o.jac_evals,
            factorizations: self.factorizations - o.factorizations,
            newton_iterations: self.newton_iterations - o.newton_iterations,
        }
    }
}

impl std::ops::Div<usize> for Stats {
    type Output = Stats;
    /// The work of one of `runs` equal runs.
    fn div(self, runs: usize) -> Stats {
        let runs = runs.max(1);
        Stats {
            steps: self.steps / runs,
            rejected_steps: self.rejected_steps / runs,
            rhs_evals: self.rhs_evals / runs,
            jvp_evals: self.jvp_evals / runs,
            jac_evals: self.jac_evals / runs,
            factorizations: self.factorizations / runs,
            newton_iterations: self.newton_iterations / runs,
        }
    }
}

impl std::ops::AddAssign for Stats {
    fn add_assign(&mut self, o: Stats) {
        self.steps += o.steps;
        self.rejected_steps += o.rejected_steps;
        self.rhs_evals += o.rhs_evals;
        self.jvp_evals += o.jvp_evals;
        self.jac_evals += o.jac_evals;
        self.factorizations += o.factorizations;
        self.newton_iterations += o.newton_iterations;
    }
}

/// Why an integration stopped early.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FailureReason {
    #[error("step size {h:e} fell below the limit of floating point")]
    StepSizeTooSmall { h: f64 },
    #[error("the solution or its derivative became non-finite")]
    NonFinite,
    #[error("more than {0} steps")]
    TooManySteps(usize),
    #[error("the Newton iteration failed to converge even with fresh Jacobians and small steps")]
    NewtonFailure,
    #[error("the Newton matrix is singular")]
    SingularMatrix,
    #[error("bad problem: {0}")]
    BadProblem(String),
    #[error("no steady state: at the longest horizon the rates are still {rate:.1e} times the tolerance")]
    NoSteadyState { rate: f64 },
}

/// A failed integration, as a value: where and why.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("integration failed at t = {}: {reason}", time_text(*.t))]
pub struct IntegrationError {
    pub t: f64,
    pub reason: FailureReason,
    /// Work done before the failure.
    pub stats: Stats,
}

/// A time for a message: as Rust prints it where that is short, in scientific notation where
/// plain decimals would run to hundreds of digits (1e-300, 5e200); both the shortest text that
/// reads back as the same number.
pub fn time_text(t: f64) -> String {
    if t == 0.0 || !t.is_finite() || (1e-4..1e15).contains(&t.abs()) {
        t.to_string()
    } else {
        format!("{t:e}")
    }
}

/// The solution at the sample times.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    pub method: Method,
    pub t: Vec<f64>,
    pub n_states: usize,
    /// Row k (n_states values) is x(t[k]).
    pub states: Vec<f64>,
    /// Number of sensitivity directions (0 when none were asked for).
    pub n_sens: usize,
    /// Block k, row j (n_states values) is S_j(t[k]).
    pub sensitivities: Vec<f64>,
    pub stats: Stats,
    /// Every accepted step's interpolant, when `SolverOptions::keep_dense` was set.
    pub dense: Option<DenseOutput>,
}

impl Trajectory {
    pub fn state(&self, k: usize) -> &[f64] {
        &self.states[k * self.n_states..(k + 1) * self.n_states]
    }

    pub fn sensitivity(&self, k: usize, j: usize) -> &[f64] {
        let start = (k * self.n_sens + j) * self.n_states;
        &self.sensitivities[start..start + self.n_states]
    }
}

/// Piecewise-polynomial dense output of the states over the integration interval.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DenseOutput {
    pub pieces: Vec<DensePiece>,
}

/// One step's interpolant: x(t0 + theta h) = sum_k coeffs[k] theta^k, theta in [0, 1].
#[derive(Debug, Clone, PartialEq)]
pub struct DensePiece {
    pub t0: f64,
    pub h: f64,
    /// Polynomial coefficients in theta, each of n_states values.
    pub coeffs: Vec<Vec<f64>>,
}

impl DenseOutput {
    /// x(t), for t inside the integrated interval (clamped to it).
    pub fn eval(&self, t: f64, out: &mut [f64]) {
        let Some(last) = self.pieces.last() else { return };
        let i = self.pieces.partition_point(|p| p.t0 + p.h < t).min(self.pieces.len() - 1);
        let piece = if t > last.t0 + last.h { last } else { &self.pieces[i] };
        let theta = ((t - piece.t0) / piece.h).clamp(0.0, 1.0);
        out.iter_mut().for_each(|o| *o = 0.0);
        for c in piece.coeffs.iter().rev() {
            for (o, ci) in out.iter_mut().zip(c) {
                *o = *o * theta + ci;
            }
        }
    }
}

/// Integrates `problem` with `method`, giving the states (and the sensitivities, when seeds are
/// given) at every sample time, or the failure as a value. Never panics on any input: lengths,
/// finiteness and the order of the sample times are checked first (`BadProblem`).
///
/// The integration runs from t0 to the last sample time, stopping and restarting exactly at
/// every `Model::breakpoints` time inside that interval, so that no step straddles a kink; where
/// such a time moves with the parameters (`Model::breakpoint_gradients`) and f jumps there, the
/// sensitivities jump with it (`switching`).
///
/// A direction that starts at zero and moves only parameters that neither f nor the breakpoints
/// read (`Model::rhs_parameters`: a noise parameter's) has S = 0 throughout: it is not
/// integrated, and its sensitivities are written as zeros.
pub fn simulate(problem: &OdeProblem, method: Method, options: &SolverOptions) -> Result<Trajectory, IntegrationError> {
    let (Some(seeds), Some(reads)) = (problem.sensitivities, problem.model.rhs_parameters()) else {
        return run(problem, method, options, false).map(|(trajectory, _)| trajectory);
    };
    let moving: Vec<bool> = seeds
        .s0
        .iter()
        .zip(&seeds.dp)
        .map(|(s0, dp)| s0.iter().any(|&v| v != 0.0) || dp.iter().zip(reads).any(|(&v, &read)| v != 0.0 && read) || dp.len() != reads.len())
        .collect();
    if moving.iter().all(|&m| m) {
        return run(problem, method, options, false).map(|(trajectory, _)| trajectory);
    }
    // The directions left out are checked as the others are.
    validate(problem, options).map_err(|message| IntegrationError { t: problem.t0, reason: FailureReason::BadProblem(message), stats: Stats::default() })?;
    let kept = |v: &Vec<Vec<f64>>| v.iter().zip(&moving).filter(|(_, &m)| m).map(|(d, _)| d.clone()).collect();
    let reduced = SensitivitySeeds { s0: kept(&seeds.s0), dp: kept(&seeds.dp) };
    let (mut trajectory, _) = run(&OdeProblem { sensitivities: Some(&reduced), ..*problem }, method, options, false)?;
    let n = trajectory.n_states;
    let (m_all, m_kept) = (seeds.len(), reduced.len());
    let mut sensitivities = vec![0.0; trajectory.t.len() * m_all * n];
    for k in 0..trajectory.t.len() {
        let mut j_kept = 0;
        for (j, _) in moving.iter().enumerate().filter(|(_, &m)| m) {
            let from = (k * m_kept + j_kept) * n;
            sensitivities[(k * m_all + j) * n..(k * m_all + j + 1) * n].copy_from_slice(&trajectory.sensitivities[from..from + n]);
            j_kept += 1;
        }
    }
    trajectory.sensitivities = sensitivities;
    trajectory.n_sens = m_all;
    Ok(trajectory)
}

/// As [`simulate`], keeping every accepted step for the adjoint sweep ([`adjoint::gradient`]).
/// Forward sensitivities are not integrated (the adjoint replaces them).
pub fn simulate_for_adjoint(problem: &OdeProblem, method: Method, options: &SolverOptions) -> Result<(Trajectory, Tape), IntegrationError> {
    let plain = OdeProblem { sensitivities: None, ..*problem };
    let (trajectory, tape) = run(&plain, method, options, true)?;
    Ok((trajectory, tape.unwrap_or_else(|| Tape::new(method, 0, *options))))
}

fn run(problem: &OdeProblem, method: Method, options: &SolverOptions, record: bool) -> Result<(Trajectory, Option<Tape>), IntegrationError> {
    let bad = |message: String| IntegrationError {
        t: problem.t0,
        reason: FailureReason::BadProblem(message),
        stats: Stats::default(),
    };
    validate(problem, options).map_err(bad)?;

    let info = problem.model.info();
    let n = info.n_states();
    let t_last = problem.t_out.last().copied().unwrap_or(problem.t0);
    let switches = switching::switches(problem.model, problem.p, problem.t0, t_last);
    let mut sys = AugmentedSystem::new(problem.model, problem.p, problem.sensitivities, n);
    sys.set_switches(&switches);
    let m = sys.m;
    let mut y = vec![0.0; sys.len()];
    sys.initial_value(problem.x0, &mut y);
    let mut out = SampleOutput::new(problem.t_out, n, m, options.keep_dense);
    if record {
        let mut tape = Tape::new(method, n, *options);
        tape.switches = switches;
        out.tape = Some(tape);
    }
    out.record_point(problem.t0, &y);

    let result = match problem.t_out.last() {
        Some(&t_last) if t_last > problem.t0 && n > 0 => {
            let bounds = segment_bounds(problem.t0, t_last, problem.model.breakpoints(problem.p));
            match method {
                Method::Dopri5 => dopri5::integrate(&mut sys, options, &bounds, &mut y, &mut out),
                Method::Esdirk5 => esdirk5::integrate(&mut sys, options, &bounds, &mut y, &mut out),
            }
        }
        // Nothing to integrate: every sample is at t0, or the model has no states (its
        // trajectory is empty at every time).
        _ => {
            if let Some(&t_last) = problem.t_out.last() {
                out.record_point(t_last, &y);
            }
            Ok(())
        }
    };
    let stats = sys.stats;
    result.map_err(|(t, reason)| IntegrationError { t, reason, stats })?;
    let trajectory = Trajectory {
        method,
        t: problem.t_out.to_vec(),
        n_states: n,
        states: out.states,
        n_sens: m,
        sensitivities: out.sensitivities,
        stats,
        dense: out.dense,
    };
    Ok((trajectory, out.tape))
}

/// The problem's shape and values, checked before any model call.
fn validate(problem: &OdeProblem, options: &SolverOptions) -> Result<(), String> {
    let info = problem.model.info();
    let (n, np) = (info.n_states(), info.n_parameters());
    if problem.x0.len() != n {
        return Err(format!("x0 has {} values, the model has {n} states", problem.x0.len()));
    }
    if problem.p.len() != np {
        return Err(format!("p has {} values, the model has {np} parameters", problem.p.len()));
    }
    if !problem.t0.is_finite() {
        return Err(format!("t0 = {} is not finite", problem.t0));
    }
    if let Some(i) = problem.x0.iter().position(|v| !v.is_finite()) {
        return Err(format!("x0[{i}] = {} is not finite", problem.x0[i]));
    }
    if let Some(i) = problem.p.iter().position(|v| !v.is_finite()) {
        return Err(format!("p[{i}] = {} is not finite", problem.p[i]));
    }
    let mut previous = problem.t0;
    for (k, &t) in problem.t_out.iter().enumerate() {
        if !t.is_finite() {
            return Err(format!("sample time {k} is {}", time_text(t)));
        }
        if t < problem.t0 {
            return Err(format!("sample time {k} = {} is before t0 = {}", time_text(t), time_text(problem.t0)));
        }
        if t < previous {
            return Err(format!("sample times decrease at {k}: {} after {}", time_text(t), time_text(previous)));
        }
        previous = t;
    }
    if !(options.rtol > 0.0 && options.rtol.is_finite()) {
        return Err(format!("rtol must be positive and finite, got {}", options.rtol));
    }
    if !(options.atol >= 0.0 && options.atol.is_finite()) {
        return Err(format!("atol must be non-negative and finite, got {}", options.atol));
    }
    if let Some(seeds) = problem.sensitivities {
        if seeds.s0.len() != seeds.dp.len() {
            return Err(format!("{} initial sensitivities but {} parameter directions", seeds.s0.len(), seeds.dp.len()));
        }
        for (j, (s0, dp)) in seeds.s0.iter().zip(&seeds.dp).enumerate() {
            if s0.len() != n {
                return Err(format!("sensitivity direction {j}: s0 has {} values, the model has {n} states", s0.len()));
            }
            if dp.len() != np {
                return Err(format!("sensitivity direction {j}: dp has {} values, the model has {np} parameters", dp.len()));
            }
            if s0.iter().chain(dp).any(|v| !v.is_finite()) {
                return Err(format!("sensitivity direction {j} has a non-finite value"));
            }
        }
    }
    Ok(())
}

/// `[t0, b_1, .., b_k, t_last]`: the breakpoints strictly inside (t0, t_last), sorted, repeated
/// ones once; non-finite ones are ignored.
fn segment_bounds(t0: f64, t_last: f64, mut breakpoints: Vec<f64>) -> Vec<f64> {
    breakpoints.retain(|b| b.is_finite() && *b > t0 && *b < t_last);
    breakpoints.sort_by(f64::total_cmp);
    breakpoints.dedup();
    let mut bounds = Vec::with_capacity(breakpoints.len() + 2);
    bounds.push(t0);
    bounds.extend(breakpoints);
    bounds.push(t_last);
    bounds
}
