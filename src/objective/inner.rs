//! Noise parameters with a closed-form optimum: an estimated parameter that is, in every cell
//! it reaches, that cell's whole sigma (a PEtab `noiseFormula` of `noiseParameter1_<id>` bound
//! to it, the form of most benchmark problems) and that nothing else reads. Given the other
//! parameters, the likelihood's minimum in such a sigma is known: over its cells,
//!
//!     F(s) = sum_normal u^2 / (2 s^2) + sum_laplace |u| / s + n ln s + const,
//!
//! u = h(model) - h(data) on the observable's transformed scale, is least at the positive root
//! of n s^2 - A s - B = 0 with A = sum_laplace |u|, B = sum_normal u^2 (sqrt(B / n) for normal
//! cells alone, A / n for laplace ones), and, being unimodal, at that root clamped to the
//! parameter's bounds when it falls outside them. The estimator uses this to take such
//! sigmas out of its iteration (hierarchical optimisation, Loos et al., Bioinformatics 2018):
//! Gauss-Newton gives a sigma half its curvature (the error-model residual carries 1/s^2 of
//! the exact 2/s^2 per cell at the optimum), so LM left to itself alternates on the sigmas for
//! about half of each start's iterations.
//!
//! Which parameters qualify is read off the model by dual numbers at the problem's initial
//! values, so structural zeros are exact: the parameter moves no state (f, its breakpoints,
//! the initial state and the pre-equilibration never read it), no observable, and every sigma
//! it moves is itself with slope one and no other dependence, at two values of it. A parameter
//! with an objective prior does not qualify (the prior moves the optimum).

use crate::problem::{Distribution, Problem, Sigma, Target};

use super::likelihood::transform;
use super::{Layout, Prediction, Slot};

/// An estimated parameter (index among the estimated ones) that is the whole sigma of
/// `slots` (residual slot indices) and read nowhere else.
#[derive(Debug, Clone, PartialEq)]
pub struct InnerSigma {
    pub param: usize,
    pub slots: Vec<usize>,
}

/// The estimated parameters of `problem` whose optimum given the others is closed-form (see
/// the module documentation), in parameter order.
pub fn find(problem: &Problem, layout: &Layout, slots: &[Slot]) -> Vec<InnerSigma> {
    let estimated = problem.estimated();
    let theta: Vec<f64> = estimated.iter().map(|q| q.initial).collect();
    (0..estimated.len())
        .filter(|&q| estimated[q].prior.is_none() && matches!(estimated[q].target, Target::Parameter(_)))
        .filter(|&q| theta[q] > 0.0 && theta[q].is_finite())
        .filter_map(|q| {
            let mut at_two_values = theta.clone();
            at_two_values[q] *= 1.7;
            let first = sigma_cells(problem, layout, slots, &theta, q)?;
            let second = sigma_cells(problem, layout, slots, &at_two_values, q)?;
            (!first.is_empty() && first == second).then_some(InnerSigma { param: q, slots: first })
        })
        .collect()
}

/// The slots whose sigma is estimated parameter `q` at `theta`, or None when `q` reaches
/// anything else: a state, an observable, or a sigma it is not the whole of.
fn sigma_cells(problem: &Problem, layout: &Layout, slots: &[Slot], theta: &[f64], q: usize) -> Option<Vec<usize>> {
    let mut pure = Vec::new();
    for (e, exp) in problem.experiments.iter().enumerate() {
        let model = exp.model.as_ref();
        let reads = model.rhs_parameters()?;
        let mut mappings = vec![exp.mapping.as_slice()];
        mappings.extend(exp.preequilibration.as_deref());
        for mapping in mappings {
            let seeds = layout.seeds_at_for(exp, mapping, theta);
            let moved = seeds.dp[q].iter().enumerate().any(|(i, &v)| v != 0.0 && reads[i]);
            if moved || seeds.s0[q].iter().any(|&v| v != 0.0) {
                return None;
            }
        }
        let seeds = layout.seeds_at(exp, theta);
        let (p, x0) = layout.apply(exp, theta);
        let n_out = model.info().n_outputs();
        let (mut y, mut dy) = (vec![0.0; n_out], vec![0.0; n_out]);
        let no_state = vec![0.0; x0.len()];
        let no_parameter = vec![0.0; p.len()];
        // Weights no sum of a few partial derivatives cancels by chance.
        let every_state: Vec<f64> = (0..x0.len()).map(|i| 1.0 + (i as f64 * 0.618_033_988_75).fract()).collect();
        for (k, &t) in exp.times.iter().enumerate() {
            model.outputs_jvp(t, &x0, &p, &no_state, &seeds.dp[q], &mut y, &mut dy);
            let along_q = dy.clone();
            if exp.observables.iter().any(|o| along_q[o.output_index] != 0.0) {
                return None;
            }
            for (o, obs) in exp.observables.iter().enumerate() {
                let Sigma::Output(i) = obs.sigma else { continue };
                if along_q[i] == 0.0 {
                    continue;
                }
                if along_q[i] != 1.0 || y[i] != theta[q] {
                    return None;
                }
                model.outputs_jvp(t, &x0, &p, &every_state, &no_parameter, &mut y, &mut dy);
                if dy[i] != 0.0 {
                    return None;
                }
                for (j, dp) in seeds.dp.iter().enumerate().filter(|&(j, _)| j != q) {
                    model.outputs_jvp(t, &x0, &p, &seeds.s0[j], dp, &mut y, &mut dy);
                    if dy[i] != 0.0 {
                        return None;
                    }
                }
                if obs.values[k].is_finite() {
                    let slot = slots.iter().position(|s| s.experiment == e && s.observable == o && s.sample == k)?;
                    pure.push(slot);
                }
            }
        }
    }
    pure.sort_unstable();
    Some(pure)
}

/// The sigma minimising the likelihood of `inner`'s cells in `predictions`, clamped to
/// `[lower, upper]` (see the module documentation). NaN where a log-transformed model value is
/// not positive (the likelihood is zero there whatever the sigma).
pub fn optimum(problem: &Problem, slots: &[Slot], predictions: &[Prediction], inner: &InnerSigma, lower: f64, upper: f64) -> f64 {
    let (mut a, mut b, mut n) = (0.0, 0.0, 0.0);
    for &i in &inner.slots {
        let s = &slots[i];
        let obs = &problem.experiments[s.experiment].observables[s.observable];
        let model = predictions[s.experiment].values[s.observable][s.sample];
        let u = transform(obs.transformation, model) - transform(obs.transformation, obs.values[s.sample]);
        match obs.distribution {
            Distribution::Normal => b += u * u,
            Distribution::Laplace => a += u.abs(),
        }
        n += 1.0;
    }
    let s = root(a, b, n);
    if s.is_nan() {
        return s;
    }
    // max/min rather than clamp: an unbounded side is +-inf, and no bound pair can panic here.
    s.max(lower).min(upper)
}

/// Whether every cell of `inner` is normal (its optimum then sqrt(sum u^2 / n)).
pub fn all_normal(problem: &Problem, slots: &[Slot], inner: &InnerSigma) -> bool {
    inner.slots.iter().all(|&i| {
        let s = &slots[i];
        problem.experiments[s.experiment].observables[s.observable].distribution == Distribution::Normal
    })
}

/// The positive root of n s^2 - a s - b = 0: where dF/ds = 0 (see the module documentation).
fn root(a: f64, b: f64, n: f64) -> f64 {
    (a + (a * a + 4.0 * n * b).sqrt()) / (2.0 * n)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The root against a direct minimisation of F on a fine grid, for normal, laplace and
    /// mixed cells.
    #[test]
    fn closed_form_is_the_minimum_of_the_cells_likelihood() {
        let f = |s: f64, normal: &[f64], laplace: &[f64]| {
            normal.iter().map(|u| u * u / (2.0 * s * s)).sum::<f64>()
                + laplace.iter().map(|u| u.abs() / s).sum::<f64>()
                + (normal.len() + laplace.len()) as f64 * s.ln()
        };
        let cases: [(&[f64], &[f64]); 3] = [(&[0.3, -1.2, 0.7], &[]), (&[], &[0.5, -0.1, 2.0, 0.4]), (&[1.0, -0.2], &[0.6, 0.3])];
        for (normal, laplace) in cases {
            let a: f64 = laplace.iter().map(|u| u.abs()).sum();
            let b: f64 = normal.iter().map(|u| u * u).sum();
            let root = root(a, b, (normal.len() + laplace.len()) as f64);
            let grid = (1..200_000).map(|i| i as f64 * 1e-5).min_by(|x, y| f(*x, normal, laplace).total_cmp(&f(*y, normal, laplace))).unwrap();
            assert!((root - grid).abs() <= 1e-5, "{root} vs {grid}");
        }
    }
}
