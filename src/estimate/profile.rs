//! Profile likelihood: for each estimated parameter, -2 ln L minimised over the other parameters
//! with that one held at values stepped away from the estimate, and the likelihood-ratio 95%
//! interval where the profile rises 3.841 (the 0.95 quantile of chi-square with one degree of
//! freedom) above its minimum (Venzon & Moolgavkar 1988; Raue et al. 2009, "Structural and
//! practical identifiability analysis ... exploiting the profile likelihood", Bioinformatics 25).
//! Unlike the Wald interval it follows the curvature of a nonlinear model, and a side that stays
//! below the threshold up to the bound is reported as open: the parameter is then not
//! identifiable from the data (practically, if not structurally).
//!
//! Each profile point is a fit of the remaining parameters by the same estimator (bounds,
//! constraints with the held parameter moved to their right-hand side, losses, estimated noise
//! scales, the warm-up twin), started from the previous point's solution, so that the path is
//! followed continuously. Steps are in the optimiser's scale: a quarter of the parameter's
//! standard error, doubled while the profile is flat, up to `MAX_POINTS` a side. The two
//! sides (lower and upper of each parameter) are profiled in parallel, each the unit of work of a
//! sharded profile.

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use super::{estimate, scale, Estimate, EstimationConfig, EstimationError, Evaluation, EvaluationError, LinearInequality, ParameterSpace, ResidualModel};

/// chi-square(1) 0.95 quantile: the rise of -2 ln L that bounds the 95% interval.
pub const THRESHOLD_95: f64 = 3.841_458_820_694_124;
/// Points a side, at most.
const MAX_POINTS: usize = 30;
/// First step, in standard errors (optimiser's scale).
const FIRST_STEP_SE: f64 = 0.25;
/// A rise below this between two points doubles the step.
const FLAT_RISE: f64 = 0.1;

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ProfilePoint {
    /// The held parameter, natural units.
    pub value: f64,
    /// The objective as the fit reports it (chi-square for l2 with fixed sigma).
    pub objective: f64,
    pub minus_two_log_likelihood: f64,
}

#[derive(Debug, Clone)]
pub struct ParameterProfile {
    pub name: String,
    /// Natural units.
    pub estimate: f64,
    /// The likelihood-ratio 95% interval, natural units; None where the profile stays below the
    /// threshold up to the bound (or a point could not be fitted).
    pub ci95: [Option<f64>; 2],
    /// Whether both ends of the interval were found.
    pub identifiable: bool,
    /// Every point, the estimate included, in increasing value.
    pub points: Vec<ProfilePoint>,
    /// Why a side ended without crossing the threshold, when it did.
    pub notes: Vec<String>,
}

/// One side of one parameter's profile, the profile's unit of work: unit 2k is the lower side
/// of parameter k, 2k + 1 its upper side. A side's walk starts at the estimate and depends on
/// nothing but the fit, so that the sides can run in any order, process and number of threads.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ProfileSide {
    /// The points walked, outward from the estimate (excluded), each with the held parameter
    /// in the optimiser's scale.
    pub points: Vec<(f64, ProfilePoint)>,
    pub notes: Vec<String>,
    /// Whether a stop request ended the walk before the threshold or the bound.
    pub interrupted: bool,
}

/// What every side of a profile shares: the configuration of the point fits.
pub struct ProfilePlan<'a> {
    config: EstimationConfig,
    fit: &'a Estimate,
}

impl<'a> ProfilePlan<'a> {
    /// The profile of `fit`, an estimate with `config`.
    pub fn new(config: &EstimationConfig, fit: &'a Estimate) -> Result<ProfilePlan<'a>, EstimationError> {
        // The profiles of a regularised fit use the weight the fit used (chosen, when by a rule).
        let mut config = config.clone();
        if let (Some(r), Some(outcome)) = (&config.regularization, &fit.regularization) {
            config.regularization = Some(r.with_weight(outcome.weight).map_err(|e| EstimationError::Invalid(e.to_string()))?);
            config.weight_rule = None;
        }
        Ok(ProfilePlan { config, fit })
    }

    /// Two units (sides) per estimated parameter.
    pub fn units(&self) -> usize {
        2 * self.config.parameters.len()
    }

    /// The sides `indices` in parallel (`progress`: the number ended so far); those a stop
    /// request kept from beginning are absent.
    pub fn run_units(&self, model: &dyn ResidualModel, indices: &[usize], progress: &(dyn Fn(usize) + Sync)) -> Vec<(usize, ProfileSide)> {
        use rayon::prelude::*;
        use std::sync::atomic::{AtomicUsize, Ordering};
        let done = AtomicUsize::new(0);
        let sides: Vec<Option<(usize, ProfileSide)>> = indices
            .par_iter()
            .map(|&u| {
                if crate::interrupt::requested() {
                    return None;
                }
                let side = profile_side(model, &self.config, self.fit, u / 2, if u % 2 == 0 { -1.0 } else { 1.0 });
                progress(done.fetch_add(1, Ordering::SeqCst) + 1);
                Some((u, side))
            })
            .collect();
        sides.into_iter().flatten().collect()
    }

    /// Every parameter's profile from its sides (a side absent from `sides`, never run, ends at
    /// the estimate with a note saying so).
    pub fn assemble(&self, mut sides: std::collections::BTreeMap<usize, ProfileSide>) -> Vec<ParameterProfile> {
        (0..self.config.parameters.len())
            .map(|k| {
                let mut side = |u: usize| {
                    sides.remove(&u).unwrap_or_else(|| {
                        let which = if u % 2 == 0 { "lower" } else { "upper" };
                        let note = format!("the {which} side of {} was not run", self.config.parameters[k].name);
                        ProfileSide { points: Vec::new(), notes: vec![note], interrupted: true }
                    })
                };
                let (lower, upper) = (side(2 * k), side(2 * k + 1));
                assemble(&self.config, self.fit, k, lower, upper)
            })
            .collect()
    }
}

/// The profiles of every estimated parameter around `fit` (an estimate of `model` with
/// `config`); `progress` is called with the number of sides done (two a parameter), 0 first.
pub fn profile(
    model: &dyn ResidualModel,
    config: &EstimationConfig,
    fit: &Estimate,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Vec<ParameterProfile>, EstimationError> {
    let plan = ProfilePlan::new(config, fit)?;
    progress(0);
    let all: Vec<usize> = (0..plan.units()).collect();
    let sides = plan.run_units(model, &all, progress);
    Ok(plan.assemble(sides.into_iter().collect()))
}

/// The optimiser-scale bounds of parameter `k`, and its step away from the estimate.
fn bounds_and_first_step(config: &EstimationConfig, fit: &Estimate, k: usize) -> ([f64; 2], f64) {
    let q = &config.parameters[k];
    let bounds = scale::to_optimiser(&[q.scale, q.scale], &[q.lower, q.upper]);
    let se = fit.uncertainty.parameters[k].std_error_theta;
    let first_step = if se.is_finite() && se > 0.0 {
        (FIRST_STEP_SE * se).min(0.05 * (bounds[1] - bounds[0]))
    } else {
        0.05 * (bounds[1] - bounds[0])
    };
    ([bounds[0], bounds[1]], first_step)
}

/// The estimate as the centre point of parameter `k`'s profile.
fn centre(fit: &Estimate, k: usize) -> ProfilePoint {
    ProfilePoint {
        value: fit.best.p[k],
        objective: fit.best.objective,
        minus_two_log_likelihood: fit.goodness.minus_two_log_likelihood + fit.best.penalty,
    }
}

/// The walk of parameter `k` from the estimate in `direction` (-1 lower, +1 upper).
fn profile_side(model: &dyn ResidualModel, config: &EstimationConfig, fit: &Estimate, k: usize, direction: f64) -> ProfileSide {
    let q = &config.parameters[k];
    let scales: Vec<_> = config.parameters.iter().map(|q| q.scale).collect();
    let theta_hat = fit.best.theta[k];
    let (bounds, first_step) = bounds_and_first_step(config, fit, k);
    let centre = centre(fit, k);
    let mut out = ProfileSide { points: Vec::new(), notes: Vec::new(), interrupted: false };
    let side = if direction < 0.0 { "lower" } else { "upper" };
    let bound = if direction < 0.0 { bounds[0] } else { bounds[1] };
    if (bound - theta_hat) * direction <= 0.0 {
        out.notes.push(format!("{} is at its {side} bound", q.name));
        return out;
    }
    let mut others = fit.best.p.clone();
    let mut step = first_step;
    let mut theta = theta_hat;
    let mut last = centre.minus_two_log_likelihood;
    for _ in 0..MAX_POINTS {
        if crate::interrupt::requested() {
            out.notes.push(format!("the {side} side of {} was stopped by an interruption", q.name));
            out.interrupted = true;
            break;
        }
        let at_bound = (bound - theta) * direction <= step;
        theta = if at_bound { bound } else { theta + direction * step };
        let value = scale::to_natural(&scales[k..=k], &[theta])[0];
        let point = match point_fit(model, config, k, value, &others) {
            Ok((point, p)) => {
                others = p;
                point
            }
            Err(e) => {
                out.notes.push(format!("{} = {value}: the fit of the other parameters failed: {e}", q.name));
                break;
            }
        };
        let rise = point.minus_two_log_likelihood - last;
        last = point.minus_two_log_likelihood;
        let crossed = point.minus_two_log_likelihood - centre.minus_two_log_likelihood >= THRESHOLD_95;
        out.points.push((theta, point));
        if crossed {
            break;
        }
        if at_bound {
            out.notes.push(format!("{} reaches its {side} bound {value} below the threshold", q.name));
            break;
        }
        if rise.abs() < FLAT_RISE {
            step *= 2.0;
        }
    }
    out
}

/// Parameter `k`'s profile from its two sides: the points in increasing value, the interval
/// where the profile crosses the threshold on each side.
fn assemble(config: &EstimationConfig, fit: &Estimate, k: usize, lower: ProfileSide, upper: ProfileSide) -> ParameterProfile {
    let q = &config.parameters[k];
    let scales: Vec<_> = config.parameters.iter().map(|q| q.scale).collect();
    let theta_hat = fit.best.theta[k];
    let mut points = vec![(theta_hat, centre(fit, k))];
    points.extend(lower.points);
    points.extend(upper.points);
    let notes: Vec<String> = lower.notes.into_iter().chain(upper.notes).collect();
    points.sort_by(|a, b| a.0.total_cmp(&b.0));
    // The profile's minimum: the estimate, unless a point found lower (a start that stopped
    // short of the optimum).
    let minimum = points.iter().map(|(_, p)| p.minus_two_log_likelihood).fold(f64::INFINITY, f64::min);
    let crossing = |side: &[(f64, ProfilePoint)]| -> Option<f64> {
        // `side` runs outward from the estimate: the first pair that brackets the threshold,
        // interpolated linearly in the root of the rise, which is linear in theta wherever the
        // profile is quadratic (exactly so for a model linear in its parameters).
        let root = |p: &ProfilePoint| (p.minus_two_log_likelihood - minimum).max(0.0).sqrt();
        let target = THRESHOLD_95.sqrt();
        side.windows(2).find_map(|w| {
            let (t0, s0, t1, s1) = (w[0].0, root(&w[0].1), w[1].0, root(&w[1].1));
            (s0 < target && s1 >= target).then(|| t0 + (target - s0) / (s1 - s0) * (t1 - t0))
        })
    };
    let centre_index = points.iter().position(|(t, _)| *t == theta_hat).unwrap_or(0);
    let lower_side: Vec<_> = points[..=centre_index].iter().rev().cloned().collect();
    let upper_side: Vec<_> = points[centre_index..].to_vec();
    let to_natural = |t: f64| scale::to_natural(&scales[k..=k], &[t])[0];
    let ci95 = [crossing(&lower_side).map(to_natural), crossing(&upper_side).map(to_natural)];
    ParameterProfile {
        name: q.name.clone(),
        estimate: fit.best.p[k],
        identifiable: ci95.iter().all(Option::is_some),
        ci95,
        points: points.into_iter().map(|(_, p)| p).collect(),
        notes,
    }
}

/// The fit of the other parameters with parameter `k` held at `value` (natural units), from
/// `start` (natural units, all parameters): the point and the full parameter vector.
fn point_fit(
    model: &dyn ResidualModel,
    config: &EstimationConfig,
    k: usize,
    value: f64,
    start: &[f64],
) -> Result<(ProfilePoint, Vec<f64>), String> {
    let held = HeldParameter::new(model, k, value);
    // A regularised fit is profiled on -2 ln L + penalty (the -2 log posterior of the penalty
    // read as a prior), the held parameter's terms of the penalty moving into its offset.
    let theta_k = scale::to_optimiser(&[config.parameters[k].scale], &[value])[0];
    let regularization = config.regularization.as_ref().map(|r| r.hold(k, theta_k));
    if config.parameters.len() == 1 {
        let e = held.evaluate(&[], false).map_err(|e| e.message)?;
        let (objective, m2ll) = super::objective_of(config, e.residuals.as_slice())?;
        let penalty = regularization.as_ref().map_or(0.0, |r| r.penalty(&[]));
        return Ok((ProfilePoint { value, objective: objective + penalty, minus_two_log_likelihood: m2ll + penalty }, vec![value]));
    }
    let reduced = EstimationConfig {
        parameters: config
            .parameters
            .iter()
            .enumerate()
            .filter(|&(i, _)| i != k)
            .map(|(i, q)| ParameterSpace { initial: start[i].clamp(q.lower, q.upper), ..q.clone() })
            .collect(),
        constraints: config
            .constraints
            .iter()
            .map(|c| LinearInequality {
                coefficients: c.coefficients.iter().enumerate().filter(|&(i, _)| i != k).map(|(_, v)| *v).collect(),
                lower_bound: c.lower_bound - c.coefficients[k] * value,
                label: c.label.clone(),
            })
            .collect(),
        starts: 1,
        regularization,
        weight_rule: None,
        ..config.clone()
    };
    let e = estimate(&held, &reduced, &|_| {}).map_err(|e| e.to_string())?;
    let mut p = e.best.p.clone();
    p.insert(k, value);
    let m2ll = e.goodness.minus_two_log_likelihood + e.best.penalty;
    Ok((ProfilePoint { value, objective: e.best.objective, minus_two_log_likelihood: m2ll }, p))
}

/// `model` with parameter `k` held at `value`: the residuals of the others.
struct HeldParameter<'a> {
    model: &'a dyn ResidualModel,
    k: usize,
    value: f64,
    twin: Option<Box<HeldParameter<'a>>>,
}

impl<'a> HeldParameter<'a> {
    fn new(model: &'a dyn ResidualModel, k: usize, value: f64) -> Self {
        let twin = model.warm_up().map(|w| Box::new(HeldParameter::new(w, k, value)));
        HeldParameter { model, k, value, twin }
    }
}

impl ResidualModel for HeldParameter<'_> {
    fn n_params(&self) -> usize {
        self.model.n_params() - 1
    }

    fn n_residuals(&self) -> usize {
        self.model.n_residuals()
    }

    fn evaluate(&self, p: &[f64], jacobian: bool) -> Result<Evaluation, EvaluationError> {
        let mut full = p.to_vec();
        full.insert(self.k, self.value);
        let e = self.model.evaluate(&full, jacobian)?;
        let jacobian = e.jacobian.map(|j| {
            let keep: Vec<usize> = (0..j.ncols()).filter(|&c| c != self.k).collect();
            DMatrix::from_fn(j.nrows(), keep.len(), |r, c| j[(r, keep[c])])
        });
        Ok(Evaluation { residuals: DVector::from_column_slice(e.residuals.as_slice()), jacobian, profiled: Vec::new() })
    }

    fn jacobian_with_residuals(&self) -> bool {
        self.model.jacobian_with_residuals()
    }

    fn warm_up(&self) -> Option<&dyn ResidualModel> {
        self.twin.as_deref().map(|t| t as &dyn ResidualModel)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::estimate::Scale;

    type Residuals = dyn Fn(&[f64]) -> (Vec<f64>, DMatrix<f64>) + Sync;

    /// Residuals and their Jacobian from a closure.
    struct Closure {
        np: usize,
        nr: usize,
        f: Box<Residuals>,
    }

    impl ResidualModel for Closure {
        fn n_params(&self) -> usize {
            self.np
        }
        fn n_residuals(&self) -> usize {
            self.nr
        }
        fn evaluate(&self, p: &[f64], jacobian: bool) -> Result<Evaluation, EvaluationError> {
            let (r, j) = (self.f)(p);
            Ok(Evaluation { residuals: DVector::from_vec(r), jacobian: jacobian.then_some(j), profiled: Vec::new() })
        }
    }

    fn space(name: &str, initial: f64, lower: f64, upper: f64, scale: super::super::Scale) -> ParameterSpace {
        ParameterSpace { name: name.into(), initial, lower, upper, scale }
    }

    /// Data from a fixed pseudo-random sequence: the same on every run.
    fn noise(i: usize) -> f64 {
        let x = ((i as f64 + 1.0) * 12.9898).sin() * 43758.5453;
        (x - x.floor()) - 0.5
    }

    /// y = a + b t, 40 samples with sigma 0.1: the residual model and the sample times.
    /// The straight line's intercept a and slope b, free in [-10, 10], starting at 0.
    fn line_config(t: &[f64]) -> EstimationConfig {
        EstimationConfig::new(vec![space("a", 0.0, -10.0, 10.0, Scale::Lin), space("b", 0.0, -10.0, 10.0, Scale::Lin)], t.len())
    }

    fn line() -> (Closure, Vec<f64>) {
        let t: Vec<f64> = (0..40).map(|i| 0.25 * i as f64).collect();
        let y: Vec<f64> = t.iter().enumerate().map(|(i, t)| 1.5 - 0.7 * t + 0.3 * noise(i)).collect();
        let s = 0.1;
        let tt = t.clone();
        let model = Closure {
            np: 2,
            nr: t.len(),
            f: Box::new(move |p: &[f64]| {
                let r = tt.iter().zip(&y).map(|(t, y)| (p[0] + p[1] * t - y) / s).collect();
                let j = DMatrix::from_fn(tt.len(), 2, |i, c| if c == 0 { 1.0 / s } else { tt[i] / s });
                (r, j)
            }),
        };
        (model, t)
    }

    /// y = a + b t: -2 ln L is exactly quadratic in (a, b), so the profile of a is the quadratic
    /// of its marginal variance and the likelihood-ratio interval is the Wald interval,
    /// a +- sqrt(3.841) SE, to roundoff.
    #[test]
    fn linear_model_profile_interval_is_the_wald_interval() {
        let (model, t) = line();
        let config = line_config(&t);
        let fit = estimate(&model, &config, &|_| {}).unwrap();
        let profiles = profile(&model, &config, &fit, &|_| {}).unwrap();
        for (k, pr) in profiles.iter().enumerate() {
            let u = &fit.uncertainty.parameters[k];
            let half = THRESHOLD_95.sqrt() * u.std_error;
            let [lo, hi] = pr.ci95;
            let (lo, hi) = (lo.unwrap(), hi.unwrap());
            // LM stops within 1e-10 of the objective and the profile fits to the same: the
            // ends agree with the Wald ends far inside 1e-6 of a standard error.
            assert!((lo - (u.estimate - half)).abs() <= 1e-6 * u.std_error, "{}: {lo} vs {}", pr.name, u.estimate - half);
            assert!((hi - (u.estimate + half)).abs() <= 1e-6 * u.std_error, "{}: {hi} vs {}", pr.name, u.estimate + half);
            assert!(pr.identifiable && pr.notes.is_empty());
            assert!(pr.points.windows(2).all(|w| w[0].value < w[1].value));
            // Every point is a constrained minimum: never below the estimate's objective.
            assert!(pr.points.iter().all(|p| p.objective >= fit.best.objective - 1e-8));
        }
    }

    /// y = A exp(-k t), k in log10 scale: for a held k the best A is the closed form
    /// sum(y e) / sum(e e), so the profile of k is known without any fit; its 95% ends, found
    /// here by bisection on that closed form, are what the profile must report. The interval
    /// is asymmetric around k in natural units. And the numbers do not depend on the threads.
    #[test]
    fn exponential_decay_profile_matches_the_closed_form_profile() {
        let t: Vec<f64> = (0..30).map(|i| 0.2 * i as f64).collect();
        let s = 0.05;
        let y: Vec<f64> = t.iter().enumerate().map(|(i, t)| 2.0 * (-0.8 * t).exp() + 2.0 * s * noise(i)).collect();
        let (tt, yy) = (t.clone(), y.clone());
        let model = Closure {
            np: 2,
            nr: t.len(),
            f: Box::new(move |p: &[f64]| {
                let r = tt.iter().zip(&yy).map(|(t, y)| (p[0] * (-p[1] * t).exp() - y) / s).collect();
                let j = DMatrix::from_fn(tt.len(), 2, |i, c| {
                    let e = (-p[1] * tt[i]).exp();
                    if c == 0 { e / s } else { -p[0] * tt[i] * e / s }
                });
                (r, j)
            }),
        };
        let config = EstimationConfig::new(
            vec![space("A", 1.0, 0.01, 100.0, Scale::Lin), space("k", 1.0, 1e-3, 10.0, Scale::Log10)],
            t.len(),
        );
        let fit = estimate(&model, &config, &|_| {}).unwrap();
        let chi2 = |k: f64| {
            let e: Vec<f64> = t.iter().map(|t| (-k * t).exp()).collect();
            let a = e.iter().zip(&y).map(|(e, y)| e * y).sum::<f64>() / e.iter().map(|e| e * e).sum::<f64>();
            e.iter().zip(&y).map(|(e, y)| ((a * e - y) / s).powi(2)).sum::<f64>()
        };
        let k_hat = fit.best.p[1];
        let minimum = chi2(k_hat);
        let end = |mut inside: f64, mut outside: f64| {
            for _ in 0..200 {
                let mid = 0.5 * (inside + outside);
                if chi2(mid) - minimum < THRESHOLD_95 { inside = mid } else { outside = mid }
            }
            0.5 * (inside + outside)
        };
        let (lo, hi) = (end(k_hat, k_hat / 3.0), end(k_hat, k_hat * 3.0));
        let profiles = profile(&model, &config, &fit, &|_| {}).unwrap();
        // The sides are profiled in parallel: one thread gives the same numbers, bit for bit.
        let one = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
        let alone = one.install(|| profile(&model, &config, &fit, &|_| {}).unwrap());
        let bits = |ps: &[ParameterProfile]| -> Vec<u64> {
            ps.iter().flat_map(|p| p.points.iter().map(|q| q.objective.to_bits()).chain(p.ci95.iter().flatten().map(|v| v.to_bits()))).collect()
        };
        assert_eq!(bits(&profiles), bits(&alone));
        let pr = &profiles[1];
        let se = fit.uncertainty.parameters[1].std_error;
        let [plo, phi] = pr.ci95;
        // Linear interpolation of the root of the rise between points a quarter to half a
        // standard error apart: its error is of the order of the profile's departure from a
        // quadratic over one step, a few thousandths of a standard error here.
        assert!((plo.unwrap() - lo).abs() <= 1e-2 * se, "lower {} vs {lo} (SE {se})", plo.unwrap());
        assert!((phi.unwrap() - hi).abs() <= 1e-2 * se, "upper {} vs {hi} (SE {se})", phi.unwrap());
        assert!((hi - k_hat) > (k_hat - lo), "the interval of a log-scale rate is longer upwards");
        // And the profile points themselves are the closed-form profile.
        for p in &pr.points {
            assert!((p.objective - chi2(p.value)).abs() <= 1e-6 * chi2(p.value), "k = {}", p.value);
        }
    }

    /// The sides as a sharded profile runs them: two disjoint sets in separate calls, each side
    /// through JSON as a shard file keeps it, assembled into the profile of one call, bit for
    /// bit. A side missing (a partial merge) leaves that side open, with a note, and the other
    /// sides as they were.
    #[test]
    fn sides_run_apart_assemble_into_the_same_profile() {
        let (model, t) = line();
        let config = line_config(&t);
        let fit = estimate(&model, &config, &|_| {}).unwrap();
        let whole = profile(&model, &config, &fit, &|_| {}).unwrap();
        let plan = ProfilePlan::new(&config, &fit).unwrap();
        assert_eq!(plan.units(), 4);
        let through_json = |units: &[usize]| -> Vec<(usize, ProfileSide)> {
            plan.run_units(&model, units, &|_| {})
                .into_iter()
                .map(|(u, side)| (u, serde_json::from_str(&serde_json::to_string(&side).unwrap()).unwrap()))
                .collect()
        };
        let mut sides: std::collections::BTreeMap<usize, ProfileSide> = through_json(&[3, 1]).into_iter().collect();
        sides.extend(through_json(&[2, 0]));
        let bits = |p: &ParameterProfile| -> Vec<u64> {
            p.points.iter().flat_map(|q| [q.value.to_bits(), q.objective.to_bits(), q.minus_two_log_likelihood.to_bits()]).chain(p.ci95.iter().flatten().map(|v| v.to_bits())).collect()
        };
        let assembled = plan.assemble(sides.clone());
        for (a, b) in assembled.iter().zip(&whole) {
            assert_eq!(bits(a), bits(b), "{}", a.name);
            assert_eq!(a.notes, b.notes);
        }
        sides.remove(&1);
        let partial = plan.assemble(sides);
        assert!(partial[0].ci95[0].is_some() && partial[0].ci95[1].is_none(), "{:?}", partial[0].ci95);
        assert_eq!(partial[0].notes, ["the upper side of a was not run"]);
        assert_eq!(bits(&partial[1]), bits(&whole[1]));
    }

    /// The straight line again with a's upper bound below its unconstrained optimum: the fit
    /// ends on the bound, the upper side is open from the start, the lower side still crosses.
    #[test]
    fn an_estimate_on_its_bound_has_an_open_side() {
        let (model, t) = line();
        let config = EstimationConfig::new(
            vec![space("a", 0.0, -10.0, 1.0, Scale::Lin), space("b", 0.0, -10.0, 10.0, Scale::Lin)],
            t.len(),
        );
        let fit = estimate(&model, &config, &|_| {}).unwrap();
        assert!((fit.best.p[0] - 1.0).abs() < 1e-9, "a = {}", fit.best.p[0]);
        let pr = &profile(&model, &config, &fit, &|_| {}).unwrap()[0];
        assert!(pr.ci95[0].is_some_and(|lo| lo < 1.0) && pr.ci95[1].is_none(), "{:?}", pr.ci95);
        assert!(!pr.identifiable);
        assert_eq!(pr.notes, ["a is at its upper bound"]);
        assert!(pr.points.iter().all(|p| p.value <= 1.0) && pr.points.windows(2).all(|w| w[0].value < w[1].value));
    }

    /// r depends on a b only: the profile of a is flat (b makes up for any a) over the whole
    /// box, so neither end is found and the parameter is reported unidentifiable.
    #[test]
    fn a_flat_profile_reaches_both_bounds_and_is_not_identifiable() {
        let t: Vec<f64> = (1..=20).map(|i| 0.1 * i as f64).collect();
        let y: Vec<f64> = t.iter().enumerate().map(|(i, t)| t + 0.01 * noise(i)).collect();
        let (tt, yy) = (t.clone(), y.clone());
        let model = Closure {
            np: 2,
            nr: t.len(),
            f: Box::new(move |p: &[f64]| {
                let r = tt.iter().zip(&yy).map(|(t, y)| (p[0] * p[1] * t - y) / 0.01).collect();
                let j = DMatrix::from_fn(tt.len(), 2, |i, c| if c == 0 { p[1] * tt[i] / 0.01 } else { p[0] * tt[i] / 0.01 });
                (r, j)
            }),
        };
        let config = EstimationConfig::new(
            vec![space("a", 2.0, 0.5, 2.0, Scale::Log10), space("b", 0.5, 0.5, 2.0, Scale::Log10)],
            t.len(),
        );
        let fit = estimate(&model, &config, &|_| {}).unwrap();
        let pr = &profile(&model, &config, &fit, &|_| {}).unwrap()[0];
        assert_eq!(pr.ci95, [None, None], "{:?}", pr.points.iter().map(|p| (p.value, p.objective)).collect::<Vec<_>>());
        assert!(!pr.identifiable);
        assert_eq!(pr.notes.len(), 2, "{:?}", pr.notes);
        let (first, last) = (pr.points[0].value, pr.points[pr.points.len() - 1].value);
        assert!((first - 0.5).abs() < 1e-12 && (last - 2.0).abs() < 1e-12, "{first} .. {last}");
    }

    /// With a quadratic penalty, -2 ln L + penalty of the line is still exactly quadratic: the
    /// profile of each parameter (the penalty's held terms moved into its offset) gives the
    /// posterior Wald interval, estimate +- sqrt(3.841) SE with SE from (J'J + w L'L)^-1.
    #[test]
    #[allow(clippy::single_range_in_vec_init)]
    fn regularised_linear_profile_interval_is_the_posterior_wald_interval() {
        let (model, t) = line();
        for reg in [
            crate::estimate::Regularization::ridge(&[1.0, -1.0], 3000.0).unwrap(),
            crate::estimate::Regularization::smoothness(2, vec![0..2], 2000.0).unwrap(),
        ] {
            let mut config = line_config(&t);
            config.regularization = Some(reg.clone());
            let fit = estimate(&model, &config, &|_| {}).unwrap();
            let plain = estimate(&model, &EstimationConfig { regularization: None, ..config.clone() }, &|_| {}).unwrap();
            let profiles = profile(&model, &config, &fit, &|_| {}).unwrap();
            for (k, pr) in profiles.iter().enumerate() {
                let u = &fit.uncertainty.parameters[k];
                // The penalty must matter, or the test would not tell the two covariances apart.
                assert!(u.std_error < 0.9 * plain.uncertainty.parameters[k].std_error, "{:?}", reg.kind());
                let half = THRESHOLD_95.sqrt() * u.std_error;
                let (lo, hi) = (pr.ci95[0].unwrap(), pr.ci95[1].unwrap());
                assert!((lo - (u.estimate - half)).abs() <= 1e-6 * u.std_error, "{:?} {}: {lo}", reg.kind(), pr.name);
                assert!((hi - (u.estimate + half)).abs() <= 1e-6 * u.std_error, "{:?} {}: {hi}", reg.kind(), pr.name);
            }
        }
    }

}
