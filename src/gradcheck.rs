//! The objective's gradient three ways, side by side: forward sensitivities (`J^T psi(r)`), the
//! discrete adjoint (one backward sweep) and central finite differences of whole solves. What
//! `ident gradcheck` runs; a disagreement means a wrong derivative somewhere (a model's
//! transposed products, a sensitivity seed, a sample's interpolation weights).
//!
//! The objective is the fit's: `Phi = sum_i phi(r_i / s_i)` with the problem's loss phi, where
//! `s_i` is 1 for fixed sigmas and, for estimated ones, the group's maximum-likelihood scale at
//! the initial values, held fixed (so Phi is -2 ln L up to constants for l2, and half of it for
//! l1). The gradient is in the optimiser's scale (log10 for log parameters), at `initial`.
//!
//! Finite differences: Richardson's extrapolation of central differences at h and h/2,
//! `(4 D(h/2) - D(h)) / 3`, whose truncation error is O(h^4). Each objective carries an
//! integration error of about rtol relative, which the quotient divides by h: the fifth root
//! balances the two at about rtol^(4/5) relative. The step moves p by that fraction:
//! `h_k = rtol^(1/5) max(|theta_k|, 1e-3 (upper_k - lower_k))` for a linear parameter, and
//! `h_k = rtol^(1/5) / ln 10` in log10 units for a log one (a relative change of rtol^(1/5)).
//! Four solves per parameter.
//!
//! Tolerance: forward and adjoint are each the exact derivative of a solve at rtol, with
//! different step sequences (the forward one also controls the sensitivities' error), so they
//! differ by about the integration error. A solve of N steps commits N local errors of at most
//! rtol each, of random sign, so its global error grows like sqrt(N) rtol; the comparison allows
//! `TOL_EXACT_FACTOR * sqrt(N) * rtol` (N the plain solve's accepted steps, all experiments),
//! room for a stability amplification of ten. That error is relative to the terms each
//! component sums, `sum_i |w_i J_ik|` (`magnitudes`), not to the sum: near an optimum, or where
//! an estimated sigma's terms (1 - r_i^2) nearly cancel, a component is far smaller than its
//! terms and carries their error. (Where the continuous adjoint replaces the
//! discrete one, for an explicit method on a stiff problem, it is the gradient of the exact
//! solution's objective to within the same integration error, and held to the same tolerance.)
//! Against finite differences `TOL_FD_FACTOR * rtol^(4/5)` is added. Components are compared
//! relative to the largest of the pair, their magnitude, and a thousandth of the largest
//! component (`FLOOR`), so that a component that cancels to near zero beside large ones is not
//! judged on its own rounding.
//!
//! The verdict. Forward and adjoint share the model's derivatives and the integrator's handling
//! of breakpoints, so a term both miss (a moving jump's, before the sensitivities had it) makes
//! them agree with each other and not with the truth: a vote among the three would blame the
//! finite differences, the one method that differentiates nothing. So the finite differences are
//! the referee, held to their own error: the Richardson pair gives it per component, `|D(h) -
//! D(h/2)|` (D(h/2)'s truncation error is a third of that, the extrapolation's O(h^4) far less;
//! where the objective has a kink or a jump within h of the parameter the two disagree widely and
//! the estimate says the differences cannot judge that component). The integration error adds
//! noise that need not be smooth in the parameter (the step sequence changes with it); where it
//! dominates, one sample of |D(h) - D(h/2)| may understate it, so the estimate adds a bound
//! from the objective at the five points theta - h, theta - h/2, ..., theta + h: their fourth
//! difference is noise (plus a smooth objective's h^4/16 of its fourth derivative), whose size
//! gives each value's noise (the difference's weights have norm sqrt 70) and so the
//! extrapolation's (its weights' norm is 1.9 / h), taken three times. A method is flagged when a
//! component differs from fd by more than that estimate plus the tolerance above; when neither is
//! but forward and adjoint differ from each other beyond `tol_exact`, fd's error was too large to
//! tell which, and both are named. One case no estimate can catch: a kink exactly at the
//! initial value (a sample exactly at a switching time), where both differences are the mean of
//! the two one-sided slopes and agree, while the exact methods give one side (`ode::switching`);
//! gradcheck then names them, rightly saying that the objective has no gradient there.

use std::time::Instant;

use crate::estimate::{robust, EstimationConfig, ResidualModel};
use crate::fit::{self, FitError};
use crate::objective::Differentiation;
use crate::problem::Problem;

/// The allowed difference of forward and adjoint in units of sqrt(N) rtol (see the module
/// documentation).
pub const TOL_EXACT_FACTOR: f64 = 10.0;
/// The finite differences' rtol^(4/5) error, with room for a large fifth derivative.
pub const TOL_FD_FACTOR: f64 = 30.0;

/// One way of computing the gradient.
#[derive(Debug, Clone, PartialEq)]
pub struct Gradient {
    pub values: Vec<f64>,
    /// Median wall time of one gradient.
    pub wall_s: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct GradientCheck {
    pub parameters: Vec<String>,
    pub objective: f64,
    pub forward: Gradient,
    pub adjoint: Gradient,
    pub fd: Gradient,
    /// The finite-difference step of each parameter (optimiser scale).
    pub fd_steps: Vec<f64>,
    /// The finite differences' own error estimate per component, `|D(h) - D(h/2)|` plus the
    /// integration noise the values' fourth difference shows.
    pub fd_error: Vec<f64>,
    /// `sum_i |w_i J_ik|` in the optimiser's scale: the size of the terms of each component.
    pub magnitudes: Vec<f64>,
    /// Median wall time of one plain solve of every experiment.
    pub solve_wall_s: f64,
    /// Largest scaled difference of each pair: forward-adjoint, forward-fd, adjoint-fd.
    pub forward_adjoint: f64,
    pub forward_fd: f64,
    pub adjoint_fd: f64,
    pub tol_exact: f64,
    pub tol_fd: f64,
    /// Work of one plain solve of every experiment.
    pub solve_work: crate::ode::Stats,
    /// Work of one adjoint gradient: its forward solve and the backward sweep.
    pub adjoint_work: crate::ode::Stats,
    /// Whether the adjoint was the continuous one (an explicit method on a stiff problem, whose
    /// discrete adjoint is unstable).
    pub adjoint_continuous: bool,
}

impl GradientCheck {
    pub fn max_rel_diff(&self) -> f64 {
        self.forward_adjoint.max(self.forward_fd).max(self.adjoint_fd)
    }

    /// The exact methods that disagree with the finite differences beyond fd's estimated error
    /// and the tolerance (see the module documentation), or both when they disagree with each
    /// other and fd cannot tell which is right.
    pub fn disagreeing(&self) -> Vec<&'static str> {
        let fd = &self.fd.values;
        let largest = self.forward.values.iter().chain(&self.adjoint.values).chain(fd).fold(0.0f64, |m, v| m.max(v.abs()));
        let floor = (FLOOR * largest).max(f64::MIN_POSITIVE);
        let magnitude = |k: usize| self.magnitudes.get(k).copied().unwrap_or(0.0);
        let wrong = |values: &[f64]| {
            values
                .iter()
                .zip(fd)
                .zip(&self.fd_error)
                .enumerate()
                .any(|(k, ((&v, &d), &e))| (v - d).abs() > e + self.tol_fd * v.abs().max(d.abs()).max(floor).max(magnitude(k)))
        };
        let mut out = Vec::new();
        if wrong(&self.forward.values) {
            out.push("forward");
        }
        if wrong(&self.adjoint.values) {
            out.push("adjoint");
        }
        if out.is_empty() && self.forward_adjoint > self.tol_exact {
            out = vec!["forward", "adjoint"];
        }
        out
    }

    /// The parameters whose finite difference cannot judge (its estimated error above a tenth of
    /// the component): a kink or jump of the objective within a step of the initial value.
    pub fn fd_inconclusive(&self) -> Vec<&str> {
        let fd = &self.fd.values;
        let largest = fd.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let floor = (FLOOR * largest).max(f64::MIN_POSITIVE);
        self.parameters
            .iter()
            .zip(fd.iter().zip(&self.fd_error))
            .filter(|(_, (d, e))| **e > 0.1 * d.abs().max(floor))
            .map(|(name, _)| name.as_str())
            .collect()
    }

    pub fn ok(&self) -> bool {
        self.disagreeing().is_empty()
    }
}

/// The largest `|a_k - b_k| / max(|a_k|, |b_k|, magnitude_k, floor)` with `floor = FLOOR *
/// max_k |a_k|` (`magnitudes` may be empty: none).
pub fn scaled_difference(a: &[f64], b: &[f64], magnitudes: &[f64]) -> f64 {
    let largest = a.iter().chain(b).fold(0.0f64, |m, v| m.max(v.abs()));
    let floor = (FLOOR * largest).max(f64::MIN_POSITIVE);
    let magnitude = |k: usize| magnitudes.get(k).copied().unwrap_or(0.0);
    a.iter().zip(b).enumerate().map(|(k, (x, y))| (x - y).abs() / x.abs().max(y.abs()).max(floor).max(magnitude(k))).fold(0.0, f64::max)
}

/// Components below this fraction of the largest are compared against it instead of against
/// themselves: each gradient's error is the integration error of the sums that make a component,
/// which for a component cancelling to near zero is set by those sums, not by what is left (a
/// component of 1e-10 beside 0.2 differing by 3e-14 is agreement, not a fault).
const FLOOR: f64 = 1e-3;

/// The objective as a function of the residuals: its value and dPhi/dr_i.
struct Objective {
    loss: robust::Loss,
    /// `s_i` of every residual.
    scale: Vec<f64>,
}

impl Objective {
    fn new(config: &EstimationConfig, r0: &[f64]) -> Objective {
        let mut scale = vec![1.0; r0.len()];
        if let Some(noise) = &config.noise {
            for (g, _) in noise.estimate.iter().enumerate().filter(|(_, &e)| e) {
                let raw: Vec<f64> = r0.iter().zip(&noise.group_of).filter(|(_, &gi)| gi == g).map(|(r, _)| *r).collect();
                let s = robust::noise_scale(config.loss, &raw);
                let s = if s > 0.0 && s.is_finite() { s } else { 1.0 };
                for (si, _) in scale.iter_mut().zip(&noise.group_of).filter(|(_, &gi)| gi == g) {
                    *si = s;
                }
            }
        }
        Objective { loss: config.loss, scale }
    }

    fn value(&self, r: &[f64]) -> f64 {
        r.iter().zip(&self.scale).map(|(ri, s)| self.loss.phi(ri / s)).sum()
    }

    fn weights(&self, r: &[f64]) -> Vec<f64> {
        r.iter().zip(&self.scale).map(|(ri, s)| self.loss.psi(ri / s) / s).collect()
    }
}

/// The median of `v` (the upper one of an even count; NaN when empty).
pub(crate) fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    if v.is_empty() { f64::NAN } else { v[v.len() / 2] }
}

/// Times `f` `repeat` times (at least once) and returns its last value and the median time.
fn timed<T>(repeat: usize, mut f: impl FnMut() -> Result<T, String>) -> Result<(T, f64), String> {
    let clock = Instant::now();
    let mut last = f()?;
    let mut times = vec![clock.elapsed().as_secs_f64()];
    for _ in 1..repeat {
        let clock = Instant::now();
        last = f()?;
        times.push(clock.elapsed().as_secs_f64());
    }
    Ok((last, median(times)))
}

#[derive(Debug, thiserror::Error)]
pub enum GradcheckError {
    #[error(transparent)]
    Fit(#[from] FitError),
    #[error("at the initial values: {0}")]
    Evaluation(String),
}

/// The three gradients of `problem`'s objective at its initial values, each timed as the
/// median of `repeat` runs.
pub fn check(problem: &Problem, repeat: usize) -> Result<GradientCheck, GradcheckError> {
    problem.require_data().map_err(FitError::from)?;
    let (model, _, _) = fit::residuals(problem, Differentiation::Forward)?;
    let config = fit::configuration(problem, &model, 1, 1).map_err(FitError::from)?;
    let scales: Vec<_> = config.parameters.iter().map(|q| q.scale).collect();
    let p0: Vec<f64> = config.parameters.iter().map(|q| q.initial).collect();
    let theta0 = crate::estimate::scale::to_optimiser(&scales, &p0);
    let chain = crate::estimate::scale::derivatives(&scales, &theta0);
    let rtol = problem.solver.rtol;
    let fail = |e: crate::estimate::EvaluationError| e.message;

    let plain = |p: &[f64]| model.evaluate(p, false).map(|e| e.residuals.as_slice().to_vec()).map_err(fail);
    let before = model.work();
    let (r0, solve_wall_s) = timed(repeat, || plain(&p0)).map_err(GradcheckError::Evaluation)?;
    let solve_work = (model.work() - before) / repeat.max(1);
    let objective = Objective::new(&config, &r0);
    let to_optimiser = |g: Vec<f64>| g.iter().zip(&chain).map(|(gi, c)| gi * c).collect::<Vec<f64>>();

    let ((forward, magnitudes), forward_s) = timed(repeat, || {
        let e = model.evaluate(&p0, true).map_err(fail)?;
        let r = e.residuals.as_slice();
        let j = e.jacobian.ok_or("no Jacobian")?;
        let w = nalgebra::DVector::from_vec(objective.weights(r));
        let gradient = to_optimiser(j.tr_mul(&w).as_slice().to_vec());
        // The chain factors (d natural / d optimiser) are positive.
        let magnitudes = to_optimiser(j.abs().tr_mul(&w.abs()).as_slice().to_vec());
        Ok((gradient, magnitudes))
    })
    .map_err(GradcheckError::Evaluation)?;

    let before = model.work();
    let continuous_before = model.continuous_adjoints();
    let (adjoint, adjoint_s) = timed(repeat, || {
        let (_, g) = model.residuals_and_adjoint(&p0, &mut |r| objective.weights(r))?;
        Ok(to_optimiser(g))
    })
    .map_err(GradcheckError::Evaluation)?;
    let adjoint_work = (model.work() - before) / repeat.max(1);
    let adjoint_continuous = model.continuous_adjoints() > continuous_before;

    let fifth_root = rtol.powf(0.2);
    let fd_steps: Vec<f64> = config
        .parameters
        .iter()
        .zip(&theta0)
        .map(|(q, &t)| match q.scale {
            crate::estimate::Scale::Log10 => fifth_root / std::f64::consts::LN_10,
            crate::estimate::Scale::Lin => {
                let width = q.upper - q.lower;
                let typical = if width.is_finite() { 1e-3 * width } else { 1.0 };
                fifth_root * t.abs().max(typical)
            }
        })
        .collect();
    let phi0 = objective.value(&r0);
    let ((fd, fd_error), fd_s) = timed(repeat, || {
        let mut g = vec![0.0; theta0.len()];
        let mut error = vec![0.0; theta0.len()];
        for (k, &h) in fd_steps.iter().enumerate() {
            let at = |step: f64| -> Result<f64, String> {
                let mut theta = theta0.clone();
                theta[k] += step;
                Ok(objective.value(&plain(&crate::estimate::scale::to_natural(&scales, &theta))?))
            };
            let (minus, minus_half, plus_half, plus) = (at(-h)?, at(-0.5 * h)?, at(0.5 * h)?, at(h)?);
            let (coarse, fine) = ((plus - minus) / (2.0 * h), (plus_half - minus_half) / h);
            g[k] = (4.0 * fine - coarse) / 3.0;
            // The integration noise (see the module documentation): the five values' fourth
            // difference over sqrt(70) is the noise of one value, 1.9 / h times that the
            // extrapolation's, and three of that bound it.
            let fourth = minus - 4.0 * minus_half + 6.0 * phi0 - 4.0 * plus_half + plus;
            let noise = 3.0 * 1.9 * fourth.abs() / 70f64.sqrt() / h;
            error[k] = (coarse - fine).abs() + noise;
        }
        Ok((g, error))
    })
    .map_err(GradcheckError::Evaluation)?;

    let forward_steps = solve_work.steps.max(1) as f64;
    let tol_exact = TOL_EXACT_FACTOR * forward_steps.sqrt() * rtol;
    let tol_fd = tol_exact + TOL_FD_FACTOR * rtol.powf(0.8);
    Ok(GradientCheck {
        parameters: config.parameters.iter().map(|q| q.name.clone()).collect(),
        objective: phi0,
        forward_adjoint: scaled_difference(&forward, &adjoint, &magnitudes),
        forward_fd: scaled_difference(&forward, &fd, &magnitudes),
        adjoint_fd: scaled_difference(&adjoint, &fd, &magnitudes),
        forward: Gradient { values: forward, wall_s: forward_s },
        adjoint: Gradient { values: adjoint, wall_s: adjoint_s },
        fd: Gradient { values: fd, wall_s: fd_s },
        fd_steps,
        fd_error,
        magnitudes,
        solve_wall_s,
        tol_exact,
        tol_fd,
        solve_work,
        adjoint_work,
        adjoint_continuous,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Relative to each component, down to a thousandth of the largest: a 1% error in a
    /// component a hundredth of the largest counts as 1%, rounding in one that cancelled to
    /// 1e-10 beside 0.2 counts as nothing.
    #[test]
    fn differences_are_relative_down_to_the_floor() {
        assert!((scaled_difference(&[1.0, 0.01], &[1.0, 0.0101], &[]) - 1e-4 / 0.0101).abs() < 1e-12);
        assert!(scaled_difference(&[0.198705, -6.68384e-10], &[0.198705, -6.68417e-10], &[]) < 1e-9);
        assert_eq!(scaled_difference(&[0.0, 0.0], &[0.0, 0.0], &[]), 0.0);
        // A component that is the small sum of large terms is judged against its terms.
        assert!((scaled_difference(&[1.0, 0.01], &[1.0, 0.0101], &[1.0, 10.0]) - 1e-5).abs() < 1e-12);
    }

    fn verdict(forward: [f64; 2], adjoint: [f64; 2], fd: [f64; 2], fd_error: [f64; 2]) -> (Vec<&'static str>, Vec<String>) {
        let g = |v: [f64; 2]| Gradient { values: v.to_vec(), wall_s: 0.0 };
        let c = GradientCheck {
            parameters: vec!["a".into(), "b".into()],
            objective: 1.0,
            forward: g(forward),
            adjoint: g(adjoint),
            fd: g(fd),
            fd_steps: vec![1e-2; 2],
            fd_error: fd_error.to_vec(),
            magnitudes: vec![],
            solve_wall_s: 0.0,
            forward_adjoint: scaled_difference(&forward, &adjoint, &[]),
            forward_fd: scaled_difference(&forward, &fd, &[]),
            adjoint_fd: scaled_difference(&adjoint, &fd, &[]),
            tol_exact: 1e-7,
            tol_fd: 1e-5,
            solve_work: Default::default(),
            adjoint_work: Default::default(),
            adjoint_continuous: false,
        };
        (c.disagreeing(), c.fd_inconclusive().into_iter().map(String::from).collect())
    }

    /// The verdict against fd's own error: the pair that agrees is named when fd, within its
    /// small error, says otherwise; a lone wrong method alone; a difference inside fd's large
    /// error is no fault of the exact methods, but their disagreement with each other still is.
    #[test]
    fn the_verdict_rests_on_the_finite_differences_error() {
        let none: Vec<&str> = vec![];
        // Forward and adjoint agree, fd (error 1e-9) says the second component is -3.
        assert_eq!(verdict([1.0, 0.0], [1.0, 0.0], [1.0, -3.0], [1e-9, 1e-9]).0, ["forward", "adjoint"]);
        assert_eq!(verdict([1.0, 2.0], [1.0, 2.5], [1.0, 2.0], [1e-9, 1e-9]).0, ["adjoint"]);
        assert_eq!(verdict([1.0, 2.0], [1.0, 2.0], [1.0, 2.0 + 1e-6], [1e-9, 1e-9]).0, none);
        // fd straddling a kink: error 0.5 on the second component, which it cannot judge.
        let (bad, inconclusive) = verdict([1.0, 2.0], [1.0, 2.0], [1.0, 2.3], [1e-9, 0.5]);
        assert_eq!((bad, inconclusive), (none.clone(), vec!["b".to_string()]));
        // ... but forward and adjoint differing from each other are still named.
        assert_eq!(verdict([1.0, 2.0], [1.0, 2.2], [1.0, 2.3], [1e-9, 0.5]).0, ["forward", "adjoint"]);
    }
}
