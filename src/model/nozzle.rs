//! `nozzle` (MODELS.md section 3): a flat-plate lumped model of a five-layer nozzle wall heated
//! from inside by a ramp Ti(t) and held at (or radiating to) To outside.
//!
//! Layers 2 (conductor) and 4 (insulator) are cut into n finite volumes of thickness l_j/n with a
//! node at each cell centre; layers 1 and 5 are pure conduction resistances and layer 3 is the
//! interface resistance R3. The nodes form one chain
//!
//!     Ti -- 2_1 -- ... -- 2_n -- 4_1 -- ... -- 4_n -- To (or the radiating surface Ts)
//!
//! and each node obeys C_j T' = q(from the inner neighbour) - q(to the outer neighbour), with
//! q = (T_hot - T_cold) / resistance. The states are ordered along the chain, so df/dx is
//! tridiagonal.
//!
//! With `outer = "radiation"` the outer surface temperature Ts is the root between To and T4_n of
//!
//!     (T4_n - Ts) / R_o = eps Fv sigma_SB A (Ts^4 - To^4),   R_o = r_4(cell n) + l5/(k5 A),
//!
//! the real-body radiation law of the report (Question 3) closing the wall.

use num_dual::DualNum;

use super::reverse::{self, Rev};
use super::{
    BuiltIn, Constants, Equations, Model, ModelError, ModelInfo, OptionKind, OptionSpec, OptionValue, Options, Quantity,
    Settings, Sparsity,
};

const KIND: &str = "nozzle";

/// Nodes per capacitive layer, at most.
const MAX_NODES: usize = 1000;

/// How the outer wall is closed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Outer {
    /// The outer wall is held at To.
    Fixed,
    /// The outer surface radiates to surroundings at To.
    Radiation,
}

/// Where each parameter sits in `p`, which depends on the options.
#[derive(Debug, Clone, Copy)]
struct Layout {
    /// Nodes per capacitive layer.
    n: usize,
    /// With per_cell conductivities, k2_m and k4_m are separate parameters.
    per_cell: bool,
    k1: usize,
    /// Index of k2 (per_layer) or k2_1 (per_cell).
    k2: usize,
    /// Index of k4 (per_layer) or k4_1 (per_cell).
    k4: usize,
    k5: usize,
    r3: usize,
    rho2: usize,
    c2: usize,
    rho4: usize,
    c4: usize,
    /// Index of eps (Fv follows it); only with radiation.
    eps: usize,
}

impl Layout {
    fn new(n: usize, per_cell: bool) -> Self {
        let cells = if per_cell { n } else { 1 };
        let k2 = 1;
        let k4 = k2 + cells;
        let k5 = k4 + cells;
        Layout { n, per_cell, k1: 0, k2, k4, k5, r3: k5 + 1, rho2: k5 + 2, c2: k5 + 3, rho4: k5 + 4, c4: k5 + 5, eps: k5 + 6 }
    }

    /// Conductivity of cell m (0-based) of layer 2.
    fn k2_of(&self, m: usize) -> usize {
        self.k2 + if self.per_cell { m } else { 0 }
    }

    /// Conductivity of cell m (0-based) of layer 4.
    fn k4_of(&self, m: usize) -> usize {
        self.k4 + if self.per_cell { m } else { 0 }
    }
}

pub struct Nozzle {
    info: ModelInfo,
    outer: Outer,
    at: Layout,
    l1: f64,
    l2: f64,
    l4: f64,
    l5: f64,
    area: f64,
    t_start: f64,
    t_fire: f64,
    t1: f64,
    t_out: f64,
    /// Stefan-Boltzmann constant (radiation only; unused with a fixed outer wall).
    sigma_sb: f64,
}

fn option_specs() -> Vec<OptionSpec> {
    vec![
        OptionSpec {
            name: "outer",
            kind: OptionKind::Choice(vec!["fixed", "radiation"]),
            default: OptionValue::Text("fixed".into()),
            description: "outer wall held at To (fixed) or radiating to surroundings at To (radiation)",
        },
        OptionSpec {
            name: "nodes",
            kind: OptionKind::Integer { min: 1 },
            default: OptionValue::Integer(1),
            description: "capacitive nodes per capacitive layer",
        },
        OptionSpec {
            name: "conductivity",
            kind: OptionKind::Choice(vec!["per_layer", "per_cell"]),
            default: OptionValue::Text("per_layer".into()),
            description: "one conductivity per layer, or one per cell of layers 2 and 4 (k2_1..k2_n, k4_1..k4_n)",
        },
    ]
}

pub fn build(options: &Options, constants: &Constants) -> Result<Box<dyn Model>, ModelError> {
    Ok(BuiltIn::boxed(Nozzle::new(options, constants)?))
}

impl Nozzle {
    fn new(options: &Options, constants: &Constants) -> Result<Self, ModelError> {
        let settings = Settings::new(KIND, options, constants);
        let specs = option_specs();
        settings.check_options(&specs)?;
        let outer = match settings.choice(&specs[0])? {
            "radiation" => Outer::Radiation,
            _ => Outer::Fixed,
        };
        let nodes = settings.integer(&specs[1])?;
        // The stiffness analysis forms the dense Jacobian of the 2n states: 1000 nodes is 32 MB.
        let n = usize::try_from(nodes).ok().filter(|&n| n <= MAX_NODES).ok_or_else(|| ModelError::BadOption {
            kind: KIND.to_string(),
            name: "nodes".to_string(),
            message: format!("at most {MAX_NODES}, got {nodes}"),
        })?;
        let per_cell = settings.choice(&specs[2])? == "per_cell";

        let mut constant_specs = vec![
            Quantity::new("l1", 3e-3, "m", "thickness of layer 1 (inner lining)"),
            Quantity::new("l2", 30e-3, "m", "thickness of layer 2 (conductor)"),
            Quantity::new("l4", 8e-3, "m", "thickness of layer 4 (insulator)"),
            Quantity::new("l5", 3e-3, "m", "thickness of layer 5 (outer coating)"),
            Quantity::new("A", 0.1, "m^2", "wall area"),
            Quantity::new("T_start", 293.15, "K", "initial temperature of the wall and start of the inner ramp"),
            Quantity::new("T_fire", 1273.15, "K", "inner wall temperature at the end of the ramp"),
            Quantity::new("t1", 1.0, "s", "end of the inner temperature ramp"),
            Quantity::new("To", 293.15, "K", "outer wall (fixed) or surroundings (radiation) temperature"),
        ];
        if outer == Outer::Radiation {
            constant_specs.push(Quantity::new("sigma_SB", 5.670374419e-8, "W/(m^2 K^4)", "Stefan-Boltzmann constant"));
        }
        let c = settings.constants(&constant_specs)?;
        let sigma_sb = if outer == Outer::Radiation { c[9] } else { 0.0 };

        let mut parameters = vec![Quantity::new("k1", 13.0, "W/(m K)", "conductivity of layer 1 (inner lining)")];
        if per_cell {
            for m in 1..=n {
                parameters.push(Quantity::new(format!("k2_{m}"), 57.0, "W/(m K)", "conductivity of cell m of layer 2"));
            }
            for m in 1..=n {
                parameters.push(Quantity::new(format!("k4_{m}"), 2.0, "W/(m K)", "conductivity of cell m of layer 4"));
            }
        } else {
            parameters.push(Quantity::new("k2", 57.0, "W/(m K)", "conductivity of layer 2 (conductor)"));
            parameters.push(Quantity::new("k4", 2.0, "W/(m K)", "conductivity of layer 4 (insulator)"));
        }
        parameters.extend([
            Quantity::new("k5", 11.4, "W/(m K)", "conductivity of layer 5 (outer coating)"),
            Quantity::new("R3", 7.4074e-4, "K/W", "interface resistance, l3/(k3 A) with l3 = 0.2 mm, k3 = 2.7"),
            Quantity::new("rho2", 8900.0, "kg/m^3", "density of layer 2"),
            Quantity::new("c2", 380.0, "J/(kg K)", "specific heat of layer 2"),
            Quantity::new("rho4", 5700.0, "kg/m^3", "density of layer 4"),
            Quantity::new("c4", 460.0, "J/(kg K)", "specific heat of layer 4"),
        ]);
        if outer == Outer::Radiation {
            parameters.push(Quantity::new("eps", 0.8, "1", "emissivity factor Fe of the outer surface"));
            parameters.push(Quantity::new("Fv", 1.0, "1", "view factor of the outer surface"));
        }

        let t_start = c[5];
        let mut states = Vec::with_capacity(2 * n);
        for m in 1..=n {
            states.push(Quantity::new(format!("T2_{m}"), t_start, "K", "temperature of node m of layer 2"));
        }
        for m in 1..=n {
            states.push(Quantity::new(format!("T4_{m}"), t_start, "K", "temperature of node m of layer 4"));
        }

        let outputs = vec![
            Quantity::new("T1", 0.0, "K", "temperature at the centre of layer 1"),
            Quantity::new("T2", 0.0, "K", "mean temperature of layer 2"),
            Quantity::new("T3", 0.0, "K", "temperature in the middle of the interface (layer 3)"),
            Quantity::new("T4", 0.0, "K", "mean temperature of layer 4"),
            Quantity::new("T5", 0.0, "K", "temperature at the centre of layer 5"),
            Quantity::new("q_in", 0.0, "W", "heat flow from the inner wall into node 2_1"),
            Quantity::new("q_out", 0.0, "W", "heat flow from node 4_n to the outer wall"),
            Quantity::new("Ts", 0.0, "K", "outer surface temperature (To with a fixed outer wall)"),
        ];

        let option_values = vec![
            ("outer".to_string(), OptionValue::Text(if outer == Outer::Radiation { "radiation" } else { "fixed" }.into())),
            ("nodes".to_string(), OptionValue::Integer(nodes)),
            ("conductivity".to_string(), OptionValue::Text(if per_cell { "per_cell" } else { "per_layer" }.into())),
        ];

        let info = ModelInfo {
            kind: KIND,
            title: "Five-layer nozzle wall heated by a ramp (finite volumes in layers 2 and 4)",
            states,
            parameters,
            constants: constant_specs,
            options: specs,
            option_values,
            outputs,
        };
        Ok(Nozzle {
            info,
            outer,
            at: Layout::new(n, per_cell),
            l1: c[0],
            l2: c[1],
            l4: c[2],
            l5: c[3],
            area: c[4],
            t_start,
            t_fire: c[6],
            t1: c[7],
            t_out: c[8],
            sigma_sb,
        })
    }

    /// Inner wall temperature Ti(t) = T_start + (T_fire - T_start) min(t/t1, 1). Written with a
    /// comparison so that t1 <= 0 means a step at t = 0 rather than a division by zero.
    fn inner_temperature(&self, t: f64) -> f64 {
        let ramp = if t >= self.t1 { 1.0 } else { t / self.t1 };
        self.t_start + (self.t_fire - self.t_start) * ramp
    }

    /// Half-cell resistance r_j = (l_j/(2n)) / (k A) of a cell of thickness l_j/n.
    fn half_cell<D: DualNum<f64> + Copy>(&self, thickness: f64, k: D) -> D {
        (k * self.area).recip() * (thickness / (2.0 * self.at.n as f64))
    }

    /// The 2n + 1 resistances between neighbours along the chain, in MODELS.md's order:
    /// Ti -> 2_1, 2_m -> 2_(m+1), 2_n -> 4_1, 4_m -> 4_(m+1), 4_n -> To (the last one is R_o).
    fn resistances<D: DualNum<f64> + Copy>(&self, p: &[D]) -> Vec<D> {
        let at = &self.at;
        let n = at.n;
        let r2 = |m: usize| self.half_cell(self.l2, p[at.k2_of(m)]);
        let r4 = |m: usize| self.half_cell(self.l4, p[at.k4_of(m)]);
        let mut r = Vec::with_capacity(2 * n + 1);
        r.push((p[at.k1] * self.area).recip() * self.l1 + r2(0));
        // Each half-cell resistance is needed by two links: carry it instead of recomputing.
        let mut previous = r2(0);
        for m in 1..n {
            let next = r2(m);
            r.push(previous + next);
            previous = next;
        }
        let first4 = r4(0);
        r.push(previous + p[at.r3] + first4);
        previous = first4;
        for m in 1..n {
            let next = r4(m);
            r.push(previous + next);
            previous = next;
        }
        r.push(previous + (p[at.k5] * self.area).recip() * self.l5);
        r
    }

    /// Outer surface temperature Ts and the outer flow q_out = (T4_n - Ts)/R_o.
    fn outer_surface<D: DualNum<f64> + Copy>(&self, t4n: D, r_o: D, p: &[D]) -> (D, D) {
        match self.outer {
            Outer::Fixed => {
                let ts = D::from(self.t_out);
                (ts, (t4n - ts) / r_o)
            }
            Outer::Radiation => {
                let a = p[self.at.eps] * p[self.at.eps + 1] * (self.sigma_sb * self.area);
                let g_o = r_o.recip();
                let ts = radiating_surface(t4n, g_o, a, self.t_out);
                // At the root both sides of the balance are q_out, as functions of (x, p), so
                // either gives the same value and derivatives. Take the side less sensitive to
                // the root's rounding: dq/dTs is -G on the conduction side and 4 a Ts^3 on the
                // radiation side (with a good coating G >> 4 a Ts^3, and T4_n - Ts would cancel).
                let ts_re = ts.re();
                let q_out = if 4.0 * a.re() * ts_re.powi(3) < g_o.re() {
                    a * (ts.powi(4) - self.t_out.powi(4))
                } else {
                    (t4n - ts) * g_o
                };
                (ts, q_out)
            }
        }
    }
}

impl Nozzle {
    /// The outer flow's part of the reverse pass: `q_bar` times the derivatives of q_out with
    /// respect to T4_n (into `gx`, unless empty), R_o (into `r_bar`) and, radiating, eps and Fv
    /// (into `gp`, unless empty).
    #[allow(clippy::too_many_arguments)]
    fn outer_surface_vjp(&self, t4n: f64, r_o: f64, p: &[f64], q_bar: f64, gx: &mut [f64], r_bar: &mut f64, gp: &mut [f64]) {
        let last = 2 * self.at.n - 1;
        match self.outer {
            Outer::Fixed => {
                // q_out = (T4_n - To) / R_o.
                let s = q_bar / r_o;
                if !gx.is_empty() {
                    gx[last] += s;
                }
                *r_bar = -s * (t4n - self.t_out) / r_o;
            }
            Outer::Radiation => {
                let eps = self.at.eps;
                let (mut g, mut g_eps) = ([0.0; 2], [0.0; 2]);
                reverse::gradient(
                    &[t4n, r_o],
                    &[p[eps], p[eps + 1]],
                    &[q_bar],
                    |v, e, out| {
                        let mut pr: Vec<Rev> = p.iter().map(|&value| Rev::constant(value)).collect();
                        pr[eps] = e[0];
                        pr[eps + 1] = e[1];
                        out[0] = self.outer_surface(v[0], v[1], &pr).1;
                    },
                    &mut g,
                    if gp.is_empty() { &mut [] } else { &mut g_eps },
                );
                if !gx.is_empty() {
                    gx[last] += g[0];
                }
                *r_bar = g[1];
                if !gp.is_empty() {
                    gp[eps] += g_eps[0];
                    gp[eps + 1] += g_eps[1];
                }
            }
        }
    }
}

/// Root Ts between To and T4 of g(Ts) = (T4 - Ts) G - a (Ts^4 - To^4), over dual numbers.
///
/// The root is found in f64 on the real parts; then ONE Newton step taken in dual arithmetic at
/// the converged root, Ts - g(Ts)/g'(Ts), leaves the value unchanged (g(Ts) = 0 to rounding) and
/// gives the derivative part -g_eps/g'(Ts), which is exactly the implicit function theorem's
/// dTs = -(dg/dtheta)/(dg/dTs) for every seeded direction theta (T4, G, a).
fn radiating_surface<D: DualNum<f64> + Copy>(t4: D, g: D, a: D, t_out: f64) -> D {
    let ts = radiating_surface_re(t4.re(), g.re(), a.re(), t_out);
    let ts4 = ts.powi(4);
    let residual = (t4 - ts) * g - a * (ts4 - t_out.powi(4));
    let slope = -g - a * (4.0 * ts * ts * ts);
    residual / slope * (-1.0) + ts
}

/// Safeguarded Newton/bisection for the real root of g(Ts) = (T4 - Ts) G - a (Ts^4 - To^4).
///
/// For G > 0, a >= 0 and positive temperatures, g is decreasing and concave on [min, max] of
/// (To, T4) and changes sign there, so the root is bracketed; starting from the upper end (where
/// g <= 0) keeps Newton on the side where it converges monotonically and away from the quartic's
/// negative root. The bracket catches anything else (a Newton iterate leaving it is replaced by
/// bisection). Without a sign change (unphysical a < 0 or G < 0) plain Newton from T4 is used,
/// and a non-finite result reaches the integrator as a failed step.
fn radiating_surface_re(t4: f64, g: f64, a: f64, t_out: f64) -> f64 {
    let t_out4 = t_out.powi(4);
    let residual = |ts: f64| (t4 - ts) * g - a * (ts.powi(4) - t_out4);
    let slope = |ts: f64| -g - 4.0 * a * ts.powi(3);
    let (mut lo, mut hi) = if t4 < t_out { (t4, t_out) } else { (t_out, t4) };
    if lo == hi {
        return lo;
    }
    let (g_lo, g_hi) = (residual(lo), residual(hi));
    if g_lo == 0.0 {
        return lo;
    }
    if g_hi == 0.0 {
        return hi;
    }
    let bracketed = (g_lo > 0.0) != (g_hi > 0.0);
    let lo_positive = g_lo > 0.0;
    let mut ts = if bracketed { hi } else { t4 };
    for _ in 0..200 {
        let r = residual(ts);
        if r == 0.0 {
            return ts;
        }
        if bracketed {
            if (r > 0.0) == lo_positive { lo = ts } else { hi = ts }
        }
        let mut next = ts - r / slope(ts);
        if bracketed && !(next > lo && next < hi) {
            next = 0.5 * (lo + hi);
        }
        // Converged when the update is at the level of rounding of the temperature.
        let done = (next - ts).abs() <= 4.0 * f64::EPSILON * ts.abs() || (bracketed && hi - lo <= 4.0 * f64::EPSILON * hi.abs());
        ts = next;
        if done || !ts.is_finite() {
            break;
        }
    }
    ts
}

impl Equations for Nozzle {
    fn info(&self) -> &ModelInfo {
        &self.info
    }

    fn rhs<D: DualNum<f64> + Copy>(&self, t: f64, x: &[D], p: &[D], dx: &mut [D]) {
        let at = &self.at;
        let n = at.n;
        let r = self.resistances(p);
        let cap2 = p[at.rho2] * p[at.c2] * (self.area * self.l2 / n as f64);
        let cap4 = p[at.rho4] * p[at.c4] * (self.area * self.l4 / n as f64);
        let (_, q_out) = self.outer_surface(x[2 * n - 1], r[2 * n], p);
        // Walk the chain once: q_in of node i is q_out of node i - 1.
        let mut q_in = (-x[0] + self.inner_temperature(t)) / r[0];
        for i in 0..2 * n {
            let q_next = if i + 1 < 2 * n { (x[i] - x[i + 1]) / r[i + 1] } else { q_out };
            let cap = if i < n { cap2 } else { cap4 };
            dx[i] = (q_in - q_next) / cap;
            q_in = q_next;
        }
    }

    fn outputs<D: DualNum<f64> + Copy>(&self, t: f64, x: &[D], p: &[D], y: &mut [D]) {
        let at = &self.at;
        let n = at.n;
        let r = self.resistances(p);
        let (ts, q_out) = self.outer_surface(x[2 * n - 1], r[2 * n], p);
        let q_in = (-x[0] + self.inner_temperature(t)) / r[0];
        let q_24 = (x[n - 1] - x[n]) / r[n];
        let mean = |nodes: &[D]| nodes.iter().fold(D::from(0.0), |s, &v| s + v) / n as f64;
        let r2_last = self.half_cell(self.l2, p[at.k2_of(n - 1)]);
        let layer5_half = (p[at.k5] * self.area).recip() * (self.l5 / 2.0);
        y[0] = -q_in * (p[at.k1] * self.area).recip() * (self.l1 / 2.0) + self.inner_temperature(t);
        y[1] = mean(&x[..n]);
        y[2] = x[n - 1] - q_24 * (r2_last + p[at.r3] * 0.5);
        y[3] = mean(&x[n..]);
        y[4] = ts + q_out * layer5_half;
        y[5] = q_in;
        y[6] = q_out;
        y[7] = ts;
    }

    /// The layer means T2 and T4 (outputs 1 and 3), the outputs a field problem observes at
    /// each of its hundreds of samples, by hand: each node's weight is 1/n and no parameter
    /// enters. Any other output observed goes to the tape.
    fn outputs_vjp(&self, _t: f64, x: &[f64], _p: &[f64], mu: &[f64], gx: &mut [f64], _gp: &mut [f64]) -> bool {
        if mu.iter().enumerate().any(|(k, &m)| m != 0.0 && k != 1 && k != 3) {
            return false;
        }
        let n = self.at.n;
        debug_assert_eq!(x.len(), 2 * n);
        if !gx.is_empty() {
            let (layer2, layer4) = gx.split_at_mut(n);
            layer2.iter_mut().for_each(|g| *g += mu[1] / n as f64);
            layer4.iter_mut().for_each(|g| *g += mu[3] / n as f64);
        }
        true
    }

    /// The chain's reverse pass by hand: the adjoint of a field problem calls this at every
    /// stage of every step, and the taped sweep records some ten operations per node for it
    /// (about twelve evaluations of f at 200 nodes; this pass costs about one). The radiating
    /// surface's root, the one nonlinear piece, is differentiated by the tape on its own.
    fn rhs_vjp(&self, t: f64, x: &[f64], p: &[f64], lambda: &[f64], gx: &mut [f64], gp: &mut [f64]) -> bool {
        let at = &self.at;
        let n = at.n;
        let m = 2 * n;
        let r = self.resistances(p);
        let cap_const = [self.area * self.l2 / n as f64, self.area * self.l4 / n as f64];
        let cap = [p[at.rho2] * p[at.c2] * cap_const[0], p[at.rho4] * p[at.c4] * cap_const[1]];
        let inv_cap = [1.0 / cap[0], 1.0 / cap[1]];
        let layer = |i: usize| usize::from(i >= n);
        let (_, q_out) = self.outer_surface(x[m - 1], r[m], p);
        // Link i carries q_i from node i - 1 to node i (node -1 the inner wall, node 2n the
        // outer one); dx_i = (q_i - q_(i+1)) / cap_i.
        let mut rbar = vec![0.0; m + 1];
        // sum over a layer's nodes of lambda_i (q_i - q_(i+1)), for d/dcap = -that / cap^2.
        let mut flow_sum = [0.0; 2];
        let mut upstream = self.inner_temperature(t);
        let mut inv_r = 1.0 / r[0];
        let mut q_i = (upstream - x[0]) * inv_r;
        let mut out_of = 0.0;
        for i in 0..m {
            // q_i enters dx_i with +1/cap_i and dx_(i-1) with -1/cap_(i-1).
            let into = lambda[i] * inv_cap[layer(i)];
            let s = (into - out_of) * inv_r;
            if !gx.is_empty() {
                if i > 0 {
                    gx[i - 1] += s;
                }
                gx[i] -= s;
            }
            rbar[i] = -s * q_i;
            upstream = x[i];
            let q_next = if i + 1 < m {
                inv_r = 1.0 / r[i + 1];
                (upstream - x[i + 1]) * inv_r
            } else {
                q_out
            };
            flow_sum[layer(i)] += lambda[i] * (q_i - q_next);
            out_of = into;
            q_i = q_next;
        }
        self.outer_surface_vjp(x[m - 1], r[m], p, -out_of, gx, &mut rbar[m], gp);
        let cap_bar = [-flow_sum[0] * inv_cap[0] * inv_cap[0], -flow_sum[1] * inv_cap[1] * inv_cap[1]];
        if gp.is_empty() {
            return true;
        }
        // The resistances: link 0 = l1/(k1 A) + h2_1, link i = h2_i + h2_(i+1), link n =
        // h2_n + R3 + h4_1, ..., link 2n = h4_n + l5/(k5 A); a half cell h = c/k has dh/dk = -h/k.
        let k1 = p[at.k1];
        gp[at.k1] -= rbar[0] * self.l1 / (k1 * k1 * self.area);
        let k5 = p[at.k5];
        gp[at.k5] -= rbar[m] * self.l5 / (k5 * k5 * self.area);
        gp[at.r3] += rbar[n];
        let (c2, c4) = (self.half_cell(self.l2, 1.0), self.half_cell(self.l4, 1.0));
        for j in 0..n {
            let inv_k2 = 1.0 / p[at.k2_of(j)];
            gp[at.k2_of(j)] -= (rbar[j] + rbar[j + 1]) * c2 * inv_k2 * inv_k2;
            let inv_k4 = 1.0 / p[at.k4_of(j)];
            gp[at.k4_of(j)] -= (rbar[n + j] + rbar[n + j + 1]) * c4 * inv_k4 * inv_k4;
        }
        gp[at.rho2] += cap_bar[0] * p[at.c2] * cap_const[0];
        gp[at.c2] += cap_bar[0] * p[at.rho2] * cap_const[0];
        gp[at.rho4] += cap_bar[1] * p[at.c4] * cap_const[1];
        gp[at.c4] += cap_bar[1] * p[at.rho4] * cap_const[1];
        true
    }

    fn sparsity(&self) -> Sparsity {
        // Each node exchanges heat with its two chain neighbours only; the radiating surface
        // depends on T4_n alone, so it stays on the diagonal.
        Sparsity::Banded { lower: 1, upper: 1 }
    }

    fn breakpoints(&self, _p: &[f64]) -> Vec<f64> {
        // The ramp of Ti ends at t1: a kink in the input.
        if self.t1 > 0.0 { vec![self.t1] } else { Vec::new() }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::fd::max_rel_error;
    use crate::model::taped_rhs_vjp;
    use nalgebra::DMatrix;

    fn options(outer: &str, nodes: i64, conductivity: &str) -> Options {
        let mut o = Options::new();
        o.insert("outer".into(), OptionValue::Text(outer.into()));
        o.insert("nodes".into(), OptionValue::Integer(nodes));
        o.insert("conductivity".into(), OptionValue::Text(conductivity.into()));
        o
    }

    fn model(outer: &str, nodes: i64, conductivity: &str) -> Box<dyn Model> {
        build(&options(outer, nodes, conductivity), &Constants::new()).expect("valid options")
    }

    fn output(m: &dyn Model, name: &str, t: f64, x: &[f64], p: &[f64]) -> f64 {
        let mut y = vec![0.0; m.info().n_outputs()];
        m.outputs(t, x, p, &mut y);
        y[m.info().output_index(name).expect("known output")]
    }

    fn dense_jacobian(m: &dyn Model, t: f64, x: &[f64], p: &[f64]) -> DMatrix<f64> {
        let n = x.len();
        let mut j = DMatrix::zeros(n, n);
        m.jacobian_x(t, x, p, &mut |r, c, v| j[(r, c)] = v);
        j
    }

    /// Steady state at t > t1 by Newton on rhs = 0 with the model's own Jacobian (one step for the
    /// linear "fixed" model; a few for radiation).
    fn steady_state(m: &dyn Model) -> Vec<f64> {
        let p = m.info().default_parameters();
        let mut x = m.info().default_x0();
        let n = x.len();
        let t = 10.0;
        for _ in 0..50 {
            let mut f = vec![0.0; n];
            m.rhs(t, &x, &p, &mut f);
            let j = dense_jacobian(m, t, &x, &p);
            let step = j.lu().solve(&nalgebra::DVector::from_vec(f)).expect("nonsingular Jacobian");
            let mut largest: f64 = 0.0;
            for i in 0..n {
                x[i] -= step[i];
                largest = largest.max(step[i].abs());
            }
            if largest < 1e-11 {
                break;
            }
        }
        x
    }

    /// max|Re l| / min|Re l| over the eigenvalues of df/dx at t0 and x0.
    fn stiffness_ratio(m: &dyn Model) -> f64 {
        let p = m.info().default_parameters();
        let x = m.info().default_x0();
        let re: Vec<f64> = dense_jacobian(m, 0.0, &x, &p).complex_eigenvalues().iter().map(|l| l.re.abs()).collect();
        re.iter().cloned().fold(0.0, f64::max) / re.iter().cloned().fold(f64::INFINITY, f64::min)
    }

    /// States that are not all equal, so every conduction term and the radiation root are active
    /// (T4_n above To, and in the last set T4_n 10 to 40 K below it, the surroundings heating the
    /// wall). The profiles are curved: on a straight profile the interior nodes' rhs cancel to
    /// rounding noise, which no difference quotient can resolve.
    fn test_states(n: usize) -> Vec<Vec<f64>> {
        let profile = |hot: f64, cold: f64| -> Vec<f64> {
            (0..2 * n).map(|i| hot + (cold - hot) * ((i as f64 + 0.5) / (2 * n) as f64).sqrt()).collect()
        };
        vec![profile(900.0, 400.0), profile(1200.0, 700.0), profile(500.0, 250.0)]
    }

    /// Parameters off their defaults (and, per cell, different from cell to cell).
    fn test_parameters(m: &dyn Model) -> Vec<f64> {
        m.info().default_parameters().iter().enumerate().map(|(i, v)| v * (1.0 + 0.03 * i as f64)).collect()
    }

    /// The hand-written reverse pass against the taped sweep of the same equations, over both
    /// outer walls, one to seven nodes, both conductivity layouts, during and after the ramp, and
    /// with either product skipped. The same derivatives summed in another order: equal to
    /// rounding of the sums.
    #[test]
    fn hand_written_transposed_product_matches_the_taped_one() {
        for outer in ["fixed", "radiation"] {
            for nodes in [1, 2, 7] {
                for conductivity in ["per_layer", "per_cell"] {
                    let nozzle = Nozzle::new(&options(outer, nodes, conductivity), &Constants::new()).unwrap();
                    let m = model(outer, nodes, conductivity);
                    let p = test_parameters(m.as_ref());
                    for x in test_states(nodes as usize) {
                        let lambda: Vec<f64> = (0..x.len()).map(|i| 1.0 - 0.37 * i as f64).collect();
                        for t in [0.3, 2.0] {
                            let (mut want_x, mut want_p) = (vec![0.0; x.len()], vec![0.0; p.len()]);
                            taped_rhs_vjp(&nozzle, t, &x, &p, &lambda, &mut want_x, &mut want_p);
                            let (mut gx, mut gp) = (vec![0.0; x.len()], vec![0.0; p.len()]);
                            assert!(Equations::rhs_vjp(&nozzle, t, &x, &p, &lambda, &mut gx, &mut gp));
                            let (mut gx_only, mut gp_only) = (vec![0.0; x.len()], vec![0.0; p.len()]);
                            Equations::rhs_vjp(&nozzle, t, &x, &p, &lambda, &mut gx_only, &mut []);
                            Equations::rhs_vjp(&nozzle, t, &x, &p, &lambda, &mut [], &mut gp_only);
                            // Compared as derivatives with respect to relative changes (times
                            // the value), so that R3 at 7e-4 and rho2 at 8900 count alike.
                            let close = |got: &[f64], want: &[f64], values: &[f64], what: &str| {
                                let size = want.iter().zip(values).fold(0.0f64, |a, (w, v)| a.max((w * v).abs()));
                                for (i, ((g, w), v)) in got.iter().zip(want).zip(values).enumerate() {
                                    assert!(((g - w) * v).abs() <= 1e-12 * size, "{outer} {nodes} {conductivity} t={t} {what}[{i}]: {g} vs {w}");
                                }
                            };
                            close(&gx, &want_x, &x, "f_x^T lambda");
                            close(&gp, &want_p, &p, "f_p^T lambda");
                            close(&gx_only, &want_x, &x, "f_x^T lambda alone");
                            close(&gp_only, &want_p, &p, "f_p^T lambda alone");
                        }
                    }
                }
            }
        }
    }

    /// The hand-written product of the layer means against the tape's, and any other output
    /// left to the tape.
    #[test]
    fn hand_written_output_product_matches_the_taped_one() {
        for conductivity in ["per_layer", "per_cell"] {
            for nodes in [1, 3, 7] {
                let nozzle = Nozzle::new(&options("radiation", nodes, conductivity), &Constants::new()).unwrap();
                let m = model("radiation", nodes, conductivity);
                let p = test_parameters(m.as_ref());
                let no = nozzle.info().outputs.len();
                for x in test_states(nodes as usize) {
                    let mut mu = vec![0.0; no];
                    (mu[1], mu[3]) = (0.7, -1.3);
                    let (mut want_x, mut want_p) = (vec![0.0; x.len()], vec![0.0; p.len()]);
                    crate::model::reverse::gradient(&x, &p, &mu, |xr, pr, out| nozzle.outputs(1.0, xr, pr, out), &mut want_x, &mut want_p);
                    let (mut gx, mut gp) = (vec![0.0; x.len()], vec![0.0; p.len()]);
                    assert!(Equations::outputs_vjp(&nozzle, 1.0, &x, &p, &mu, &mut gx, &mut gp));
                    for (g, w) in gx.iter().zip(&want_x).chain(gp.iter().zip(&want_p)) {
                        assert!((g - w).abs() <= 1e-15, "{conductivity} {nodes}: {g} vs {w}");
                    }
                    mu[0] = 1.0;
                    assert!(!Equations::outputs_vjp(&nozzle, 1.0, &x, &p, &mu, &mut gx, &mut gp), "T1 is the tape's");
                }
            }
        }
    }

    #[test]
    fn derivatives_match_finite_differences() {
        for outer in ["fixed", "radiation"] {
            for nodes in [1, 2, 7] {
                for conductivity in ["per_layer", "per_cell"] {
                    let m = model(outer, nodes, conductivity);
                    let p = test_parameters(m.as_ref());
                    // Inside the ramp, after it, and well after it.
                    for (t, x) in [0.4, 3.0, 40.0].into_iter().zip(test_states(nodes as usize)) {
                        let e = max_rel_error(m.as_ref(), t, &x, &p);
                        assert!(e < 1e-6, "{outer} nodes={nodes} {conductivity} t={t}: {e}");
                    }
                }
            }
        }
    }

    #[test]
    fn jacobian_is_tridiagonal() {
        // Dense df/dx column by column through rhs_jvp (which knows nothing of the band), then
        // every entry outside the band must be exactly zero.
        for outer in ["fixed", "radiation"] {
            for conductivity in ["per_layer", "per_cell"] {
                for nodes in [1usize, 2, 5] {
                    let m = model(outer, nodes as i64, conductivity);
                    assert_eq!(m.sparsity(), Sparsity::Banded { lower: 1, upper: 1 });
                    let p = test_parameters(m.as_ref());
                    let x = &test_states(nodes)[0];
                    let n = x.len();
                    let (mut f, mut df) = (vec![0.0; n], vec![0.0; n]);
                    for j in 0..n {
                        let mut vx = vec![0.0; n];
                        vx[j] = 1.0;
                        m.rhs_jvp(2.0, x, &p, &vx, &vec![0.0; p.len()], &mut f, &mut df);
                        for (i, d) in df.iter().enumerate() {
                            let inside = i + 1 >= j && i <= j + 1;
                            assert!(inside || *d == 0.0, "J[{i}][{j}] = {d} outside the band");
                            if i + 1 == j || i == j + 1 {
                                assert!(*d > 0.0, "neighbour coupling J[{i}][{j}] must be positive");
                            }
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn fixed_steady_state_matches_reference() {
        // MODELS.md section 7 quotes q to 1e-3 W and T1, T3, T5 to 1e-4 K; this linear steady
        // state is exact up to f64 rounding, so the test allows one unit in the last quoted digit.
        for nodes in [1, 2, 5, 20] {
            let m = model("fixed", nodes, "per_layer");
            let x = steady_state(m.as_ref());
            let p = m.info().default_parameters();
            let get = |name: &str| output(m.as_ref(), name, 10.0, &x, &p);
            assert!((get("q_in") - 19237.123).abs() < 1e-3, "q_in {}", get("q_in"));
            assert!((get("q_out") - 19237.123).abs() < 1e-3, "q_out {}", get("q_out"));
            assert!((get("T1") - 1250.9533).abs() < 1e-4, "T1 {}", get("T1"));
            assert!((get("T3") - 1120.3838).abs() < 1e-4, "T3 {}", get("T3"));
            assert!((get("T5") - 318.4620).abs() < 1e-4, "T5 {}", get("T5"));
            assert_eq!(get("Ts"), 293.15);
        }
    }

    #[test]
    fn per_cell_with_default_conductivities_equals_per_layer() {
        let (a, b) = (model("radiation", 4, "per_layer"), model("radiation", 4, "per_cell"));
        let (pa, pb) = (a.info().default_parameters(), b.info().default_parameters());
        let x = &test_states(4)[1];
        let (mut fa, mut fb) = (vec![0.0; 8], vec![0.0; 8]);
        a.rhs(0.5, x, &pa, &mut fa);
        b.rhs(0.5, x, &pb, &mut fb);
        for (u, v) in fa.iter().zip(&fb) {
            // Same arithmetic on the same numbers.
            assert_eq!(u, v);
        }
        assert_eq!(b.info().parameter_index("k2_4"), Some(4));
        assert_eq!(b.info().parameter_index("k4_1"), Some(5));
        assert_eq!(b.info().parameter_index("k2"), None);
    }

    #[test]
    fn radiation_steady_state_matches_reference() {
        // Reference figures quoted to 1e-5 K (Ts, T1..T5) and 1e-4 W (q): one unit of the last
        // digit, the Newton solve being converged to rounding.
        for nodes in [1, 3, 10] {
            let m = model("radiation", nodes, "per_layer");
            let x = steady_state(m.as_ref());
            let p = m.info().default_parameters();
            let get = |name: &str| output(m.as_ref(), name, 10.0, &x, &p);
            for (name, want, tol) in [
                ("Ts", 1022.37537, 1e-5),
                ("q_in", 4922.6350, 1e-4),
                ("q_out", 4922.6350, 1e-4),
                ("T1", 1267.47004, 1e-5),
                ("T3", 1234.05827, 1e-5),
                ("T5", 1028.85252, 1e-5),
            ] {
                assert!((get(name) - want).abs() < tol, "nodes={nodes} {name} = {} want {want}", get(name));
            }
            // T2 and T4 are node means: only with one node per layer are they the reference's
            // layer-centre temperatures of the steady linear profile (with n nodes the mean of
            // the cell centres is also the layer centre, since the steady profile is linear).
            assert!((get("T2") - 1248.83577).abs() < 1e-5, "nodes={nodes} T2 {}", get("T2"));
            assert!((get("T4") - 1133.78237).abs() < 1e-5, "nodes={nodes} T4 {}", get("T4"));
        }
    }

    #[test]
    fn no_emission_means_no_outer_flow() {
        let m = model("radiation", 3, "per_cell");
        let mut p = test_parameters(m.as_ref());
        let eps = m.info().parameter_index("eps").expect("radiation has eps");
        p[eps] = 0.0;
        for x in test_states(3) {
            assert_eq!(output(m.as_ref(), "q_out", 5.0, &x, &p), 0.0);
            assert_eq!(output(m.as_ref(), "Ts", 5.0, &x, &p), x[5]);
        }
    }

    #[test]
    fn radiating_surface_solves_the_balance() {
        // The residual at the returned root, relative to the size of its terms.
        for (t4, g, a) in [(900.0, 50.0, 4.5e-9), (300.0, 2.0, 1e-7), (280.0, 50.0, 4.5e-9), (5000.0, 1e-3, 1e-6)] {
            let ts = radiating_surface_re(t4, g, a, 293.15);
            assert!(ts > 293.15f64.min(t4) && ts < 293.15f64.max(t4));
            let r = (t4 - ts) * g - a * (ts.powi(4) - 293.15f64.powi(4));
            assert!(r.abs() <= 1e-12 * (t4 * g + a * ts.powi(4)), "residual {r}");
        }
    }

    #[test]
    fn radiating_surface_derivative_is_the_implicit_one() {
        // MODELS.md: dTs/dT4_n = G / (G + 4 a Ts^3). The dual Newton step must reproduce it to
        // rounding (both are exact expressions of the same number).
        use num_dual::Dual64;
        for (t4, g, a) in [(900.0, 50.0, 4.5e-9), (280.0, 50.0, 4.5e-9), (1500.0, 0.5, 1e-7)] {
            let ts = radiating_surface(Dual64::new(t4, 1.0), Dual64::from_re(g), Dual64::from_re(a), 293.15);
            let want = g / (g + 4.0 * a * ts.re.powi(3));
            assert!((ts.eps - want).abs() < 1e-13, "dTs/dT4 = {} want {want}", ts.eps);
            // The value moves only by the residual's rounding over the slope: a few ulps.
            let root = radiating_surface_re(t4, g, a, 293.15);
            assert!((ts.re - root).abs() <= 8.0 * f64::EPSILON * root, "{} vs {root}", ts.re);
        }
    }

    #[test]
    fn stiffness_ratio_at_t0_matches_reference() {
        // Quoted to three significant digits: allow half a unit of the last one.
        for (outer, nodes, want, tol) in [
            ("fixed", 1, 2.26, 0.005),
            ("fixed", 10, 309.0, 0.5),
            ("fixed", 100, 3.16e4, 50.0),
            ("radiation", 1, 2.459, 0.0005),
            ("radiation", 10, 501.0, 0.5),
        ] {
            let ratio = stiffness_ratio(model(outer, nodes, "per_layer").as_ref());
            assert!((ratio - want).abs() < tol, "{outer} nodes={nodes}: {ratio} want {want}");
        }
    }

    #[test]
    fn fixed_outer_has_no_radiation_names() {
        let m = model("fixed", 2, "per_layer");
        assert_eq!(m.info().parameter_index("eps"), None);
        assert_eq!(m.info().parameter_index("Fv"), None);
        let mut c = Constants::new();
        c.insert("sigma_SB".into(), 5.67e-8);
        assert!(matches!(build(&options("fixed", 2, "per_layer"), &c), Err(ModelError::UnknownConstant { .. })));
        assert!(build(&options("radiation", 2, "per_layer"), &c).is_ok());
    }

    #[test]
    fn rejects_bad_options() {
        for o in [options("open", 1, "per_layer"), options("fixed", 0, "per_layer"), options("fixed", 1, "per_node")] {
            assert!(matches!(build(&o, &Constants::new()), Err(ModelError::BadOption { .. })));
        }
        let mut o = Options::new();
        o.insert("cells".into(), OptionValue::Integer(2));
        assert!(matches!(build(&o, &Constants::new()), Err(ModelError::UnknownOption { .. })));
    }

    #[test]
    fn ramp_and_breakpoint() {
        let m = model("fixed", 1, "per_layer");
        assert_eq!(m.breakpoints(&m.info().default_parameters()), vec![1.0]);
        let nz = Nozzle::new(&Options::new(), &Constants::new()).expect("defaults are valid");
        assert_eq!(nz.inner_temperature(0.0), 293.15);
        assert!((nz.inner_temperature(0.5) - 783.15).abs() < 1e-12);
        assert_eq!(nz.inner_temperature(1.0), 1273.15);
        assert_eq!(nz.inner_temperature(30.0), 1273.15);
    }
}
