//! Test problems with known answers, written as [`Equations`] like the built-in models so that
//! their derivatives come from the same dual-number path.

use num_dual::DualNum;

use crate::model::{BuiltIn, Equations, Model, ModelInfo, Quantity, Sparsity};

fn info(kind: &'static str, states: &[&str], parameters: &[(&str, f64)]) -> ModelInfo {
    ModelInfo {
        kind,
        title: kind,
        states: states.iter().map(|s| Quantity::new(*s, 0.0, "", "")).collect(),
        parameters: parameters.iter().map(|(s, v)| Quantity::new(*s, *v, "", "")).collect(),
        constants: vec![],
        options: vec![],
        option_values: vec![],
        outputs: vec![],
    }
}

/// Van der Pol in Hairer's stiff scaling: `y1' = y2, y2' = mu ((1 - y1^2) y2 - y1)`
/// (HNW II, section IV.1). On the slow manifold the stiff eigenvalue is about
/// `-mu (y1^2 - 1)`, -3000 at y1 = 2 for mu = 1000; the period is about 1.6 (time scale 1).
pub struct VanDerPol {
    info: ModelInfo,
}

pub fn van_der_pol() -> Box<dyn Model> {
    BuiltIn::boxed(VanDerPol { info: info("van_der_pol", &["y1", "y2"], &[("mu", 1000.0)]) })
}

impl Equations for VanDerPol {
    fn info(&self) -> &ModelInfo {
        &self.info
    }
    fn rhs<D: DualNum<f64> + Copy>(&self, _t: f64, x: &[D], p: &[D], dx: &mut [D]) {
        dx[0] = x[1];
        dx[1] = p[0] * ((-(x[0] * x[0]) + 1.0) * x[1] - x[0]);
    }
    fn outputs<D: DualNum<f64> + Copy>(&self, _t: f64, _x: &[D], _p: &[D], _y: &mut [D]) {}
}

/// The heat equation `u_t = D u_xx` on (0, 1), u = 0 at both ends, by central differences on n
/// interior points (dx = 1 / (n + 1)): a tridiagonal Jacobian. The semi-discrete system has the
/// exact eigenmode `u_i(t) = exp(lambda t) sin(pi i dx)` with
/// `lambda = -4 D / dx^2 sin^2(pi dx / 2)`; its stiffest eigenvalue is about `-4 D / dx^2`.
pub struct Heat {
    info: ModelInfo,
    n: usize,
}

pub fn heat(n: usize) -> Box<dyn Model> {
    let names: Vec<String> = (0..n).map(|i| format!("u{i}")).collect();
    let refs: Vec<&str> = names.iter().map(String::as_str).collect();
    BuiltIn::boxed(Heat { info: info("heat", &refs, &[("D", 1.0)]), n })
}

impl Heat {
    pub fn eigenvalue(n: usize, d: f64) -> f64 {
        let dx = 1.0 / (n as f64 + 1.0);
        -4.0 * d / (dx * dx) * (std::f64::consts::PI * dx / 2.0).sin().powi(2)
    }
    pub fn mode(n: usize, i: usize) -> f64 {
        (std::f64::consts::PI * (i as f64 + 1.0) / (n as f64 + 1.0)).sin()
    }

    /// A gradient with a closed form, for the adjoints. Started on the slowest mode phi, the
    /// solution stays on it, x(t) = e^(lambda t) phi with lambda proportional to D. With
    /// mu_k = phi at every sample, Phi = sum_k e^(lambda t_k) |phi|^2, so
    /// dPhi/dD = sum_k t_k (lambda / D) e^(lambda t_k) |phi|^2 and (J symmetric, phi its
    /// eigenvector) dPhi/dx0 = sum_k e^(lambda t_k) phi.
    pub fn mode_gradient(n: usize, d: f64, t_out: &[f64]) -> ModeGradient {
        let phi: Vec<f64> = (0..n).map(|i| Heat::mode(n, i)).collect();
        let lambda = Heat::eigenvalue(n, d);
        let norm2: f64 = phi.iter().map(|v| v * v).sum();
        let d_d = t_out.iter().map(|&t| t * lambda / d * (lambda * t).exp() * norm2).sum();
        let decay: f64 = t_out.iter().map(|&t| (lambda * t).exp()).sum();
        ModeGradient {
            mu: t_out.iter().flat_map(|_| phi.iter().copied()).collect(),
            d_x0: phi.iter().map(|v| decay * v).collect(),
            x0: phi,
            d_d,
        }
    }
}

/// See [`Heat::mode_gradient`].
pub struct ModeGradient {
    /// The initial state, phi.
    pub x0: Vec<f64>,
    /// dPhi/dy at every sample, n per sample.
    pub mu: Vec<f64>,
    pub d_d: f64,
    pub d_x0: Vec<f64>,
}

impl Equations for Heat {
    fn info(&self) -> &ModelInfo {
        &self.info
    }
    fn rhs<D: DualNum<f64> + Copy>(&self, _t: f64, x: &[D], p: &[D], dx: &mut [D]) {
        let n = self.n;
        let h = 1.0 / (n as f64 + 1.0);
        let k = p[0] / (h * h);
        for i in 0..n {
            let left = if i > 0 { x[i - 1] } else { D::from(0.0) };
            let right = if i + 1 < n { x[i + 1] } else { D::from(0.0) };
            dx[i] = k * (left + right - x[i] * 2.0);
        }
    }
    fn outputs<D: DualNum<f64> + Copy>(&self, _t: f64, _x: &[D], _p: &[D], _y: &mut [D]) {}
    fn sparsity(&self) -> Sparsity {
        Sparsity::Banded { lower: 1, upper: 1 }
    }
}

/// `x' = -a x + u(t)` with the ramp input `u(t) = max(0, t - 1)`, whose derivative jumps at
/// t = 1 (declared as a breakpoint). For x(0) = x0:
/// `x = x0 e^-at` for t <= 1, and `x = (t - 1)/a - 1/a^2 + (x(1) + 1/a^2) e^-a(t-1)` after.
pub struct Ramp {
    info: ModelInfo,
}

pub fn ramp() -> Box<dyn Model> {
    BuiltIn::boxed(Ramp { info: info("ramp", &["x"], &[("a", 2.0)]) })
}

impl Ramp {
    pub fn exact(t: f64, x0: f64, a: f64) -> f64 {
        let x1 = x0 * (-a).exp();
        if t <= 1.0 {
            x0 * (-a * t).exp()
        } else {
            (t - 1.0) / a - 1.0 / (a * a) + (x1 + 1.0 / (a * a)) * (-a * (t - 1.0)).exp()
        }
    }
}

impl Equations for Ramp {
    fn info(&self) -> &ModelInfo {
        &self.info
    }
    fn rhs<D: DualNum<f64> + Copy>(&self, t: f64, x: &[D], p: &[D], dx: &mut [D]) {
        dx[0] = -p[0] * x[0] + (t - 1.0).max(0.0);
    }
    fn outputs<D: DualNum<f64> + Copy>(&self, _t: f64, _x: &[D], _p: &[D], _y: &mut [D]) {}
    fn breakpoints(&self, _p: &[f64]) -> Vec<f64> {
        vec![1.0]
    }
}

/// A system at rest struck by a pulse that begins with t: `y' = 1 - y + a (t / tau^2) e^(-t/tau)`,
/// at rest at y = 1 (f(0, 1) = 0), the pulse a kick of area a and width tau. With
/// b = 1/tau - 1: `y = 1 + (y0 - 1) e^-t + a e^-t (1 - e^(-b t) (1 + b t)) / (tau b)^2`.
pub struct Pulse {
    info: ModelInfo,
}

pub fn pulse() -> Box<dyn Model> {
    BuiltIn::boxed(Pulse { info: info("pulse", &["y"], &[("a", 1.0), ("tau", 0.02)]) })
}

impl Pulse {
    pub fn exact(t: f64, y0: f64, a: f64, tau: f64) -> f64 {
        let b = 1.0 / tau - 1.0;
        1.0 + (y0 - 1.0) * (-t).exp() + a * (-t).exp() * (1.0 - (-b * t).exp() * (1.0 + b * t)) / (tau * b).powi(2)
    }
}

impl Equations for Pulse {
    fn info(&self) -> &ModelInfo {
        &self.info
    }
    fn rhs<D: DualNum<f64> + Copy>(&self, t: f64, x: &[D], p: &[D], dx: &mut [D]) {
        let kick = p[0] * t / (p[1] * p[1]) * (-(p[1].recip() * t)).exp();
        dx[0] = -x[0] + 1.0 + kick;
    }
    fn outputs<D: DualNum<f64> + Copy>(&self, _t: f64, _x: &[D], _p: &[D], _y: &mut [D]) {}
}

/// Lotka-Volterra, `x' = a x - b x y`, `y' = c x y - d y`: nonlinear in states and parameters,
/// with a periodic orbit, for the sensitivity checks.
pub struct LotkaVolterra {
    info: ModelInfo,
}

pub fn lotka_volterra() -> Box<dyn Model> {
    let p = [("a", 1.5), ("b", 1.0), ("c", 1.0), ("d", 3.0)];
    BuiltIn::boxed(LotkaVolterra { info: info("lotka_volterra", &["x", "y"], &p) })
}

impl Equations for LotkaVolterra {
    fn info(&self) -> &ModelInfo {
        &self.info
    }
    fn rhs<D: DualNum<f64> + Copy>(&self, _t: f64, x: &[D], p: &[D], dx: &mut [D]) {
        dx[0] = p[0] * x[0] - p[1] * x[0] * x[1];
        dx[1] = p[2] * x[0] * x[1] - p[3] * x[1];
    }
    fn outputs<D: DualNum<f64> + Copy>(&self, _t: f64, _x: &[D], _p: &[D], _y: &mut [D]) {}
}

/// `x' = x^2`: from x(0) = 1 the solution 1 / (1 - t) blows up at t = 1.
pub struct BlowUp {
    info: ModelInfo,
}

pub fn blow_up() -> Box<dyn Model> {
    BuiltIn::boxed(BlowUp { info: info("blow_up", &["x"], &[]) })
}

impl Equations for BlowUp {
    fn info(&self) -> &ModelInfo {
        &self.info
    }
    fn rhs<D: DualNum<f64> + Copy>(&self, _t: f64, x: &[D], _p: &[D], dx: &mut [D]) {
        dx[0] = x[0] * x[0];
    }
    fn outputs<D: DualNum<f64> + Copy>(&self, _t: f64, _x: &[D], _p: &[D], _y: &mut [D]) {}
}

/// The logistic equation `x' = x (1 - x)`, `x = 1 / (1 + (1/x0 - 1) e^-t)`: smooth and
/// nonlinear, for the empirical order of convergence.
pub struct Logistic {
    info: ModelInfo,
}

pub fn logistic() -> Box<dyn Model> {
    BuiltIn::boxed(Logistic { info: info("logistic", &["x"], &[]) })
}

impl Equations for Logistic {
    fn info(&self) -> &ModelInfo {
        &self.info
    }
    fn rhs<D: DualNum<f64> + Copy>(&self, _t: f64, x: &[D], _p: &[D], dx: &mut [D]) {
        dx[0] = x[0] * (-x[0] + 1.0);
    }
    fn outputs<D: DualNum<f64> + Copy>(&self, _t: f64, _x: &[D], _p: &[D], _y: &mut [D]) {}
}

/// `x' = if(t < t_on, a, 0) - k x` with p = (a, t_on, k): a source switched off at a time the
/// parameters move, declared as a jump with its gradient (as the models written as equations
/// declare theirs). x = a/k + (x0 - a/k) e^{-k t} up to t_on, then x(t_on) e^{-k (t - t_on)}.
pub struct Switched {
    info: ModelInfo,
}

pub fn switched() -> Box<dyn Model> {
    Box::new(SwitchedModel(BuiltIn::boxed(Switched { info: info("switched", &["x"], &[("a", 1.5), ("t_on", 1.3), ("k", 0.7)]) })))
}

impl Switched {
    pub fn exact(t: f64, x0: f64, p: &[f64]) -> f64 {
        let (a, t_on, k) = (p[0], p[1], p[2]);
        let on = |t: f64| a / k + (x0 - a / k) * (-k * t).exp();
        if t <= t_on { on(t) } else { on(t_on) * (-k * (t - t_on)).exp() }
    }
}

impl Equations for Switched {
    fn info(&self) -> &ModelInfo {
        &self.info
    }
    fn rhs<D: DualNum<f64> + Copy>(&self, t: f64, x: &[D], p: &[D], dx: &mut [D]) {
        let source = if t < p[1].re() { p[0] } else { D::zero() };
        dx[0] = source - p[2] * x[0];
    }
    fn outputs<D: DualNum<f64> + Copy>(&self, _t: f64, _x: &[D], _p: &[D], _y: &mut [D]) {}
}

/// `Switched` with its breakpoint, declared a jump, and the breakpoint's gradient.
struct SwitchedModel(Box<dyn Model>);

impl Model for SwitchedModel {
    fn info(&self) -> &ModelInfo {
        self.0.info()
    }
    fn rhs(&self, t: f64, x: &[f64], p: &[f64], dx: &mut [f64]) {
        self.0.rhs(t, x, p, dx)
    }
    fn rhs_jvp(&self, t: f64, x: &[f64], p: &[f64], vx: &[f64], vp: &[f64], f: &mut [f64], df: &mut [f64]) {
        self.0.rhs_jvp(t, x, p, vx, vp, f, df)
    }
    fn jacobian_x(&self, t: f64, x: &[f64], p: &[f64], set: &mut dyn FnMut(usize, usize, f64)) {
        self.0.jacobian_x(t, x, p, set)
    }
    fn jacobian_p(&self, t: f64, x: &[f64], p: &[f64], set: &mut dyn FnMut(usize, usize, f64)) {
        self.0.jacobian_p(t, x, p, set)
    }
    fn outputs(&self, t: f64, x: &[f64], p: &[f64], y: &mut [f64]) {
        self.0.outputs(t, x, p, y)
    }
    fn outputs_jvp(&self, t: f64, x: &[f64], p: &[f64], vx: &[f64], vp: &[f64], y: &mut [f64], dy: &mut [f64]) {
        self.0.outputs_jvp(t, x, p, vx, vp, y, dy)
    }
    fn rhs_vjp(&self, t: f64, x: &[f64], p: &[f64], lambda: &[f64], gx: &mut [f64], gp: &mut [f64]) {
        self.0.rhs_vjp(t, x, p, lambda, gx, gp)
    }
    fn breakpoints(&self, p: &[f64]) -> Vec<f64> {
        vec![p[1]]
    }
    fn breakpoints_are_jumps(&self) -> bool {
        true
    }
    fn breakpoint_gradients(&self, p: &[f64]) -> Vec<(f64, Vec<f64>)> {
        vec![(p[1], vec![0.0, 1.0, 0.0])]
    }
}
