//! Integrators: `simulate(problem, method, options) -> Trajectory` (states, and forward
//! sensitivities when asked, at the sample times, with counters), or an [`IntegrationError`]
//! as a value. The rest of `ident` sees only the types of this file.

use crate::model::Model;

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
}

impl Default for SolverOptions {
    fn default() -> Self {
        SolverOptions { rtol: 1e-8, atol: 1e-10, max_steps: 5_000_000, keep_dense: false }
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

/// Work counters of one integration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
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
}

/// A failed integration, as a value: where and why.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("integration failed at t = {t}: {reason}")]
pub struct IntegrationError {
    pub t: f64,
    pub reason: FailureReason,
    /// Work done before the failure.
    pub stats: Stats,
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
