//! The states with their forward sensitivities as one system, `y = [x; S_1; ..; S_m]`:
//!
//!     x'   = f(t, x, p)
//!     S_j' = f_x(t, x, p) S_j + f_p(t, x, p) dp_j        (j = 1..m)
//!
//! (Hairer, Norsett & Wanner, "Solving ODEs I", section I.14, the variational equation with
//! respect to parameters.) The products of all directions come exact from one
//! `Model::rhs_jvp_many` call at each point. Every model call goes through here, so the counters
//! in [`Stats`] are exact by construction; `jvp_evals` counts products, one per direction.

use super::switching::{self, Switch};
use super::{SensitivitySeeds, Stats};
use crate::model::Model;

pub struct AugmentedSystem<'a> {
    pub model: &'a dyn Model,
    pub p: &'a [f64],
    seeds: Option<&'a SensitivitySeeds>,
    /// Number of states.
    pub n: usize,
    /// Number of sensitivity directions.
    pub m: usize,
    pub stats: Stats,
    /// f written by `rhs_jvp_many` when only the products are wanted.
    spare_f: Vec<f64>,
    /// The parameter directions `dp_1 .. dp_m` one after another, as `rhs_jvp_many` takes them.
    dp: Vec<f64>,
    /// The same by parameter: for parameter k, `(j, dp_j[k])` of every direction j that moves
    /// it, so that a product with f_p skips the zeros (an estimated parameter's direction moves
    /// the few model parameters it sets).
    dp_by_parameter: Vec<Vec<(usize, f64)>>,
    /// The moving breakpoints, each with `dtau/dp . dp_j` for every direction j.
    switches: Vec<(f64, Vec<f64>)>,
}

/// Whether every value is finite.
pub fn all_finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

impl<'a> AugmentedSystem<'a> {
    pub fn new(model: &'a dyn Model, p: &'a [f64], seeds: Option<&'a SensitivitySeeds>, n: usize) -> Self {
        let m = seeds.map_or(0, |s| s.len());
        let dp = seeds.map_or_else(Vec::new, |s| s.dp.concat());
        let mut dp_by_parameter = vec![Vec::new(); p.len()];
        for (j, dpj) in seeds.map_or(&[][..], |s| &s.dp[..]).iter().enumerate() {
            for (k, &v) in dpj.iter().enumerate().filter(|(_, v)| **v != 0.0) {
                if let Some(directions) = dp_by_parameter.get_mut(k) {
                    directions.push((j, v));
                }
            }
        }
        AugmentedSystem { model, p, seeds, n, m, stats: Stats::default(), spare_f: vec![0.0; n], dp, dp_by_parameter, switches: Vec::new() }
    }

    /// The moving breakpoints of the integration (`switching::switches`): crossing one adds the
    /// sensitivities' jump.
    pub(super) fn set_switches(&mut self, switches: &[Switch]) {
        let Some(seeds) = self.seeds else { return };
        self.switches = switches
            .iter()
            .map(|s| (s.t, seeds.dp.iter().map(|dp| dp.iter().zip(&s.gradient).map(|(a, b)| a * b).sum()).collect()))
            .collect();
    }

    /// At a segment start t: where t is a moving breakpoint, `S_j += (f(t-) - f(t+)) dtau_j`
    /// (see [`switching`]). Returns false when a value is not finite.
    pub(super) fn cross(&mut self, t: f64, y: &mut [f64]) -> bool {
        let n = self.n;
        let Some((_, dtau)) = self.switches.iter().find(|(tau, _)| *tau == t) else { return true };
        let mut jump = vec![0.0; n];
        let finite = switching::jump_of_f(self.model, self.p, t, &y[..n], &mut jump, &mut self.spare_f);
        self.stats.rhs_evals += 2;
        if !finite {
            return false;
        }
        for (j, &d) in dtau.iter().enumerate() {
            for (s, v) in y[n * (1 + j)..n * (2 + j)].iter_mut().zip(&jump) {
                *s += v * d;
            }
        }
        all_finite(y)
    }

    /// Length of the augmented vector.
    pub fn len(&self) -> usize {
        self.n * (1 + self.m)
    }

    /// The initial augmented vector `[x0; s0_1; ..; s0_m]` into `y`.
    pub fn initial_value(&self, x0: &[f64], y: &mut [f64]) {
        y[..self.n].copy_from_slice(x0);
        if let Some(seeds) = self.seeds {
            for (j, s0) in seeds.s0.iter().enumerate() {
                y[self.n * (1 + j)..self.n * (2 + j)].copy_from_slice(s0);
            }
        }
    }

    /// `dy = F(t, y)` for the whole augmented system. With sensitivities, f comes with the
    /// products (which write it anyway), so it costs m products and no separate f.
    /// Returns false when a value is not finite.
    pub fn derivative(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> bool {
        let n = self.n;
        let (x, s) = y.split_at(n);
        let (dx, ds) = dy.split_at_mut(n);
        if self.m > 0 {
            self.model.rhs_jvp_many(t, x, self.p, &s[..self.m * n], &self.dp, dx, &mut ds[..self.m * n]);
            self.stats.jvp_evals += self.m;
        } else {
            self.model.rhs(t, x, self.p, dx);
            self.stats.rhs_evals += 1;
        }
        all_finite(dy)
    }

    /// `f = f(t, x)`; returns false when a value is not finite.
    pub fn rhs(&mut self, t: f64, x: &[f64], f: &mut [f64]) -> bool {
        self.model.rhs(t, x, self.p, f);
        self.stats.rhs_evals += 1;
        all_finite(f)
    }

    /// `ds_j = f_x(t, x) v_j + f_p(t, x) dp_j` for every direction (blocks of n in `v` and
    /// `ds`); returns false when a value is not finite.
    pub fn sensitivity_rhs(&mut self, t: f64, x: &[f64], v: &[f64], ds: &mut [f64]) -> bool {
        if self.m == 0 {
            return true;
        }
        self.model.rhs_jvp_many(t, x, self.p, v, &self.dp, &mut self.spare_f, ds);
        self.stats.jvp_evals += self.m;
        all_finite(ds)
    }

    /// `out_j = f_p dp_j` for every direction (m blocks of n) from the entries
    /// `(row, parameter, value)` of f_p, as `NewtonMatrix::load_jacobians` gives them: a small
    /// sparse product in place of the parameter half of m directional derivatives.
    pub fn parameter_products(&self, fp: &[(usize, usize, f64)], out: &mut [f64]) {
        let n = self.n;
        out.fill(0.0);
        for &(i, k, v) in fp {
            if i >= n {
                continue;
            }
            for &(j, d) in self.dp_by_parameter.get(k).map_or(&[][..], |d| &d[..]) {
                out[j * n + i] += v * d;
            }
        }
    }
}
