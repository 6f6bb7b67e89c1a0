//! Multistart: the start design inside the bounds (optimiser's scale) and the driver that runs
//! its units, one local fit per start, in parallel.
//!
//! A fit is: the plan (the configuration with the penalty's weight settled, the feasible set,
//! the design) -> units (start u is a local fit from point u, a pure function of the model, the
//! plan and u) -> the merge of the units' records -> the statistics of the best
//! (`statistics`). Any subset of the units can run in a process (a shard, `crate::shards`), and
//! any collection of records, from one process or many, gives the same estimate.
//!
//! Start 0 is the caller's `initial`; the others come from a Sobol sequence (Joe & Kuo 2008
//! direction numbers) scrambled by a seeded random digital shift (each coordinate's 32-bit integer
//! XOR-ed with one random word per dimension, which keeps the net's stratification; Owen 2003), or
//! from a seeded Latin hypercube (McKay, Beckman & Conover 1979).
//!
//! Reproducibility: the design is drawn before any run, from one seeded generator; each run
//! depends only on its start; rayon's indexed `collect` keeps start order. So the outcome is
//! bit-for-bit the same for any number of threads.

use nalgebra::DVector;
use rand::rngs::StdRng;
use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rayon::prelude::*;
use sobol::params::JoeKuoD6;
use sobol::{Sobol, SobolParams};

use super::bounded_step::FeasibleSet;
use super::local_fit::run_start;
use super::start_distribution::StartDistribution;
use super::{scale, EstimationConfig, EstimationError, ResidualModel, Scale, StartRecord, WeightChoice};

/// How the starts after the first are spread over the box.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Design {
    /// Scrambled Sobol points (digital shift).
    Sobol,
    /// Latin hypercube: one point per stratum of every coordinate.
    LatinHypercube,
}

/// `count` points of the unit cube [0, 1)^dim.
pub fn unit_design(
    design: Design,
    count: usize,
    dim: usize,
    seed: u64,
) -> Result<Vec<Vec<f64>>, String> {
    let mut rng = StdRng::seed_from_u64(seed);
    match design {
        Design::Sobol => {
            let params = JoeKuoD6::standard();
            if dim > params.max_dims() {
                return Err(format!(
                    "the Sobol design supports at most {} parameters, got {dim}",
                    params.max_dims()
                ));
            }
            let shift: Vec<u32> = (0..dim).map(|_| rng.random()).collect();
            // 2^-32: maps a 32-bit word to [0, 1); +0.5 centres it in its cell.
            let unit = 1.0 / 4294967296.0;
            Ok(Sobol::<u32>::new(dim.max(1), &params)
                .take(count)
                .map(|x| {
                    (0..dim)
                        .map(|k| ((x[k] ^ shift[k]) as f64 + 0.5) * unit)
                        .collect()
                })
                .collect())
        }
        Design::LatinHypercube => {
            let mut points = vec![vec![0.0; dim]; count];
            for k in 0..dim {
                let mut strata: Vec<usize> = (0..count).collect();
                strata.shuffle(&mut rng);
                for (i, point) in points.iter_mut().enumerate() {
                    let u: f64 = rng.random();
                    point[k] = (strata[i] as f64 + u) / count as f64;
                }
            }
            Ok(points)
        }
    }
}

/// The starts in the optimiser's scale: `initial` first, then `starts - 1` design points mapped
/// into [lower, upper].
pub fn start_points(
    design: Design,
    starts: usize,
    initial: &[f64],
    lower: &[f64],
    upper: &[f64],
    seed: u64,
) -> Result<Vec<Vec<f64>>, String> {
    drawn_start_points(design, starts, initial, lower, upper, seed, &[], &[])
}

/// As [`start_points`], with the parameters that have a start distribution (`distributions[k]`,
/// natural value) at its quantile of their design coordinate, clipped to the bounds and taken
/// to the optimiser's scale (`scales`).
#[allow(clippy::too_many_arguments)]
pub fn drawn_start_points(
    design: Design,
    starts: usize,
    initial: &[f64],
    lower: &[f64],
    upper: &[f64],
    seed: u64,
    distributions: &[Option<StartDistribution>],
    scales: &[Scale],
) -> Result<Vec<Vec<f64>>, String> {
    let mut points = vec![initial.to_vec()];
    if starts > 1 {
        for u in unit_design(design, starts - 1, initial.len(), seed)? {
            points.push(
                u.iter()
                    .enumerate()
                    .map(|(k, &x)| match distributions.get(k).copied().flatten() {
                        Some(d) => {
                            let s = scales[k];
                            let v = d.quantile(x).clamp(s.to_natural(lower[k]), s.to_natural(upper[k]));
                            // Clipped again: the round trip through the natural value may leave
                            // the bounds by a rounding.
                            s.to_optimiser(v).clamp(lower[k], upper[k])
                        }
                        None => lower[k] + x * (upper[k] - lower[k]),
                    })
                    .collect(),
            );
        }
    }
    Ok(points)
}

/// What every start of a fit shares.
pub struct StartPlan {
    /// The configuration the starts run with: the penalty's weight settled (`weight_rule` None).
    pub config: EstimationConfig,
    pub feasible: FeasibleSet,
    /// Bounds in the optimiser's scale.
    pub lower: Vec<f64>,
    pub upper: Vec<f64>,
    /// Every start's point, optimiser's scale: the whole design is drawn from the seed and then
    /// indexed, so start u's point depends on the seed and u only, never on which starts run.
    pub points: Vec<Vec<f64>>,
    /// How the weight was chosen, when a rule chose it.
    pub weight_choice: Option<WeightChoice>,
    /// The weight search's last trial when an interruption stopped the search: the estimate
    /// falls back on it when no start has a point (not a unit; never in a shard file).
    pub fallback: Option<StartRecord>,
}

/// The bounds (in the optimiser's scale) and linear constraints of `config`.
pub(super) fn feasible_set(config: &EstimationConfig) -> FeasibleSet {
    let scales: Vec<Scale> = config.parameters.iter().map(|q| q.scale).collect();
    let bound = |f: fn(&super::ParameterSpace) -> f64| {
        DVector::from_vec(scale::to_optimiser(&scales, &config.parameters.iter().map(f).collect::<Vec<_>>()))
    };
    FeasibleSet::new(bound(|q| q.lower), bound(|q| q.upper), scales.clone(), &config.constraints)
}

impl StartPlan {
    /// The plan of `config` (its weight as given) with the design of `config.starts` points.
    pub fn new(config: EstimationConfig, weight_choice: Option<WeightChoice>) -> Result<StartPlan, EstimationError> {
        let scales: Vec<Scale> = config.parameters.iter().map(|q| q.scale).collect();
        let natural = |f: fn(&super::ParameterSpace) -> f64| config.parameters.iter().map(f).collect::<Vec<_>>();
        let lower = scale::to_optimiser(&scales, &natural(|q| q.lower));
        let upper = scale::to_optimiser(&scales, &natural(|q| q.upper));
        let initial = scale::to_optimiser(&scales, &natural(|q| q.initial));
        let feasible = feasible_set(&config);
        let points = drawn_start_points(
            config.design,
            config.starts,
            &initial,
            &lower,
            &upper,
            config.seed,
            &config.start_distributions,
            &config.parameters.iter().map(|q| q.scale).collect::<Vec<_>>(),
        )
        .map_err(EstimationError::Invalid)?;
        Ok(StartPlan { config, feasible, lower, upper, points, weight_choice, fallback: None })
    }

    /// Start `index`: its point projected onto the constraints, then the local fit from there.
    pub fn run_unit(&self, model: &dyn ResidualModel, index: usize) -> StartRecord {
        let scales: Vec<Scale> = self.config.parameters.iter().map(|q| q.scale).collect();
        let theta0 = &self.points[index];
        let projected = self.feasible.project(&DVector::from_column_slice(theta0));
        let start_theta = projected.as_ref().map(|t| t.as_slice().to_vec()).unwrap_or(theta0.to_vec());
        StartRecord {
            index,
            start: scale::to_natural(&scales, &start_theta),
            outcome: projected
                .map_err(|e| e.to_string())
                .and_then(|t| run_start(model, &self.config, &self.feasible, t)),
        }
    }

    /// The units `indices` in parallel (`progress`: the number finished so far). A unit not yet
    /// begun when a stop is requested is skipped (absent from the records); one in flight
    /// stops at its optimiser's next iteration and comes back marked interrupted.
    pub fn run_units(&self, model: &dyn ResidualModel, indices: &[usize], progress: &(dyn Fn(usize) + Sync)) -> Vec<StartRecord> {
        let finished = std::sync::atomic::AtomicUsize::new(0);
        let records: Vec<Option<StartRecord>> = indices
            .par_iter()
            .map(|&i| {
                if crate::interrupt::requested() {
                    return None;
                }
                let out = self.run_unit(model, i);
                progress(finished.fetch_add(1, std::sync::atomic::Ordering::SeqCst) + 1);
                Some(out)
            })
            .collect();
        records.into_iter().flatten().collect()
    }

    /// Every start of the plan.
    pub fn all_units(&self) -> Vec<usize> {
        (0..self.points.len()).collect()
    }
}

/// The indices of `records` that did not finish, among `expected`: stopped by an
/// interruption, or absent (never begun).
pub fn unfinished(expected: &[usize], records: &[StartRecord]) -> Vec<usize> {
    let done: std::collections::HashSet<usize> =
        records.iter().filter(|r| !r.outcome.as_ref().is_ok_and(|f| f.interrupted)).map(|r| r.index).collect();
    expected.iter().copied().filter(|i| !done.contains(i)).collect()
}

/// Index of the smallest finite value, the lowest index on ties.
pub fn best_index(values: &[Option<f64>]) -> Option<usize> {
    let mut best: Option<(usize, f64)> = None;
    for (i, v) in values.iter().enumerate() {
        if let Some(v) = *v {
            if v.is_finite() && best.is_none_or(|(_, b)| v < b) {
                best = Some((i, v));
            }
        }
    }
    best.map(|(i, _)| i)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sobol_design_is_stratified_seeded_and_inside_the_box() {
        // A digital shift keeps the (0, m, 1)-net property per coordinate: the first 16 points put
        // exactly one point in each interval [i/16, (i+1)/16).
        let a = unit_design(Design::Sobol, 16, 3, 7).unwrap();
        for k in 0..3 {
            let mut cells: Vec<usize> = a.iter().map(|p| (p[k] * 16.0) as usize).collect();
            cells.sort();
            assert_eq!(cells, (0..16).collect::<Vec<_>>());
        }
        assert_eq!(a, unit_design(Design::Sobol, 16, 3, 7).unwrap());
        assert_ne!(a, unit_design(Design::Sobol, 16, 3, 8).unwrap());
        let s = start_points(Design::Sobol, 9, &[0.5, 5.0], &[0.0, 1.0], &[1.0, 10.0], 1).unwrap();
        assert_eq!(s.len(), 9);
        assert_eq!(s[0], vec![0.5, 5.0]);
        assert!(s
            .iter()
            .all(|p| p[0] >= 0.0 && p[0] < 1.0 && p[1] >= 1.0 && p[1] < 10.0));
    }

    #[test]
    fn latin_hypercube_has_one_point_per_stratum() {
        let a = unit_design(Design::LatinHypercube, 10, 4, 3).unwrap();
        for k in 0..4 {
            let mut cells: Vec<usize> = a.iter().map(|p| (p[k] * 10.0) as usize).collect();
            cells.sort();
            assert_eq!(cells, (0..10).collect::<Vec<_>>());
        }
    }

    #[test]
    fn best_index_breaks_ties_by_index() {
        assert_eq!(
            best_index(&[Some(2.0), None, Some(1.0), Some(1.0)]),
            Some(2)
        );
        assert_eq!(best_index(&[None, Some(f64::NAN)]), None);
    }
}
