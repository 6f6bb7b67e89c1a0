//! Forward models: the right-hand side `x' = f(t, x, p)` and the outputs `y = h(t, x, p)` of
//! every built-in model, with exact derivatives.
//!
//! Two layers, so that the rest of `ident` never depends on how a model is written:
//! - [`Model`] is the object-safe interface that the integrators, the stiffness analysis and the
//!   objective use. A model written as equations in a problem or model file implements it
//!   directly ([`equations`]: the text compiled to register tapes, whose forward and reverse
//!   passes give the same exact derivatives).
//! - [`Equations`] is how the built-in models are written: the right-hand side and the outputs
//!   once, generic over num-dual's [`DualNum`], so that [`BuiltIn`] derives exact Jacobian-vector
//!   products and Jacobians from them by seeding dual numbers (forward-mode AD).

mod catalogue;
pub mod option_effects;
pub mod reverse;
pub mod dc_motor;
pub mod dc_motor_drive;
pub mod equations;
pub mod hydraulic_loop;
pub mod nonlinear_rlc;
pub mod nozzle;
pub mod rc_circuit;
pub mod reaction_wheel;
pub mod rl_circuit;
pub mod sbml;

pub use catalogue::{build, describe, KINDS};

use std::collections::BTreeMap;

use nalgebra::{Const, SVector, U1};
use num_dual::{Derivative, Dual64, DualNum, DualSVec64};

/// Errors in building a model from a kind, options and constants.
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
pub enum ModelError {
    #[error("unknown model kind '{0}' (known: {known})", known = KINDS.join(", "))]
    UnknownKind(String),
    #[error("model '{kind}' has no option '{name}' (options: {known})")]
    UnknownOption { kind: String, name: String, known: String },
    #[error("option '{name}' of model '{kind}': {message}")]
    BadOption { kind: String, name: String, message: String },
    #[error("model '{kind}' has no constant '{name}' (constants: {known})")]
    UnknownConstant { kind: String, name: String, known: String },
    #[error("constant '{name}' of model '{kind}' must be finite, got {value}")]
    BadConstant { kind: String, name: String, value: f64 },
}

/// A named scalar of a model (state, parameter, constant or output) with its default and unit.
#[derive(Debug, Clone, PartialEq)]
pub struct Quantity {
    pub name: String,
    /// Default value (initial value for a state; unused for an output).
    pub default: f64,
    pub unit: String,
    pub description: String,
}

impl Quantity {
    pub fn new(name: impl Into<String>, default: f64, unit: &str, description: &str) -> Self {
        Quantity { name: name.into(), default, unit: unit.to_string(), description: description.to_string() }
    }
}

/// A structural option: a choice among words, or an integer with a lower limit.
#[derive(Debug, Clone, PartialEq)]
pub enum OptionKind {
    Choice(Vec<&'static str>),
    Integer { min: i64 },
}

#[derive(Debug, Clone, PartialEq)]
pub struct OptionSpec {
    pub name: &'static str,
    pub kind: OptionKind,
    pub default: OptionValue,
    pub description: &'static str,
}

/// The value of an option as written in a problem file.
#[derive(Debug, Clone, PartialEq)]
pub enum OptionValue {
    Text(String),
    Integer(i64),
}

impl std::fmt::Display for OptionValue {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            OptionValue::Text(s) => write!(f, "\"{s}\""),
            OptionValue::Integer(i) => write!(f, "{i}"),
        }
    }
}

/// Options as given by a problem file (`[model] options`).
pub type Options = BTreeMap<String, OptionValue>;
/// Constant overrides as given by a problem file (`constants = { .. }`).
pub type Constants = BTreeMap<String, f64>;

/// Everything a user can know about a model instance: names, defaults, units. States are also
/// outputs under their own names; `outputs` lists only the outputs beyond the states.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelInfo {
    pub kind: &'static str,
    pub title: &'static str,
    pub states: Vec<Quantity>,
    pub parameters: Vec<Quantity>,
    pub constants: Vec<Quantity>,
    pub options: Vec<OptionSpec>,
    /// The option values this instance was built with (defaults filled in).
    pub option_values: Vec<(String, OptionValue)>,
    pub outputs: Vec<Quantity>,
}

impl ModelInfo {
    pub fn n_states(&self) -> usize {
        self.states.len()
    }
    pub fn n_parameters(&self) -> usize {
        self.parameters.len()
    }
    /// Number of outputs, the states included.
    pub fn n_outputs(&self) -> usize {
        self.states.len() + self.outputs.len()
    }
    pub fn state_index(&self, name: &str) -> Option<usize> {
        self.states.iter().position(|q| q.name == name)
    }
    pub fn parameter_index(&self, name: &str) -> Option<usize> {
        self.parameters.iter().position(|q| q.name == name)
    }
    /// Index among all outputs (states first, then the extra outputs).
    pub fn output_index(&self, name: &str) -> Option<usize> {
        self.state_index(name)
            .or_else(|| self.outputs.iter().position(|q| q.name == name).map(|i| i + self.states.len()))
    }
    pub fn output_names(&self) -> Vec<&str> {
        self.states.iter().chain(&self.outputs).map(|q| q.name.as_str()).collect()
    }
    pub fn default_parameters(&self) -> Vec<f64> {
        self.parameters.iter().map(|q| q.default).collect()
    }
    pub fn default_x0(&self) -> Vec<f64> {
        self.states.iter().map(|q| q.default).collect()
    }
}

/// Nonzero structure of the state Jacobian df/dx, which decides the linear solver.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Sparsity {
    Dense,
    /// `J[i][j] == 0` whenever `j + lower < i` or `i + upper < j`.
    Banded { lower: usize, upper: usize },
}

impl Sparsity {
    /// The structure of J^T.
    pub fn transposed(self) -> Sparsity {
        match self {
            Sparsity::Dense => Sparsity::Dense,
            Sparsity::Banded { lower, upper } => Sparsity::Banded { lower: upper, upper: lower },
        }
    }
}

/// What the Jacobians cost, in directional derivatives (forward sweeps) of f: f_x alone, f_p
/// alone, and both together. A model whose columns share no rows seeds them together
/// (Curtis-Powell-Reid), so these can be far below n_states and n_parameters; the integrators
/// weigh them against the m products of a sensitivity stage.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct JacobianCost {
    pub x: usize,
    pub p: usize,
    /// `[f_x f_p]` in one set of sweeps: at most `x + p`.
    pub joint: usize,
}

/// The interface every model offers to the rest of `ident`. Object-safe, so built-in models and
/// models defined at run time are used alike (`Box<dyn Model>`).
///
/// Slices: `x` has `n_states`, `p` has `n_parameters`, outputs have `n_outputs` (states first).
/// `rhs`, `rhs_jvp` and `jacobian_x` sit in the integrators' inner loops: keep them lean.
pub trait Model: Send + Sync {
    fn info(&self) -> &ModelInfo;

    /// x' = f(t, x, p).
    fn rhs(&self, t: f64, x: &[f64], p: &[f64], dx: &mut [f64]);

    /// The directional derivative `df = f_x vx + f_p vp` at (t, x, p), exact; also writes f.
    fn rhs_jvp(&self, t: f64, x: &[f64], p: &[f64], vx: &[f64], vp: &[f64], f: &mut [f64], df: &mut [f64]);

    /// The products `df_j = f_x vx_j + f_p vp_j` of several directions at (t, x, p), exact, and
    /// f: `vx` and `df` hold the directions' blocks of n_states one after another, `vp` their
    /// blocks of n_parameters. The integrators' sensitivity stages need every direction at the
    /// same point; the default makes one `rhs_jvp` per direction, built-in models share one
    /// evaluation between two directions.
    fn rhs_jvp_many(&self, t: f64, x: &[f64], p: &[f64], vx: &[f64], vp: &[f64], f: &mut [f64], df: &mut [f64]) {
        let (n, np) = (x.len(), p.len());
        if n == 0 {
            return;
        }
        for (j, (vxj, dfj)) in vx.chunks_exact(n).zip(df.chunks_exact_mut(n)).enumerate() {
            self.rhs_jvp(t, x, p, vxj, &vp[j * np..(j + 1) * np], f, dfj);
        }
    }

    /// The state Jacobian f_x: calls `set(row, col, value)` for entries inside
    /// [`Model::sparsity`], each at most once; entries not set are zero (a model that knows its
    /// pattern sets only the entries in it).
    fn jacobian_x(&self, t: f64, x: &[f64], p: &[f64], set: &mut dyn FnMut(usize, usize, f64));

    /// The parameter Jacobian f_p: calls `set(row, col, value)` (col = parameter) for entries,
    /// each at most once; entries not set are zero.
    fn jacobian_p(&self, t: f64, x: &[f64], p: &[f64], set: &mut dyn FnMut(usize, usize, f64));

    /// f, f_x and f_p at one point, as `rhs`, `jacobian_x` and `jacobian_p` give them: a model
    /// that colours the columns of `[f_x f_p]` together loads both in
    /// [`JacobianCost::joint`] sweeps.
    fn jacobians(
        &self,
        t: f64,
        x: &[f64],
        p: &[f64],
        f: &mut [f64],
        set_x: &mut dyn FnMut(usize, usize, f64),
        set_p: &mut dyn FnMut(usize, usize, f64),
    ) {
        self.rhs(t, x, p, f);
        self.jacobian_x(t, x, p, set_x);
        self.jacobian_p(t, x, p, set_p);
    }

    /// The sweeps each Jacobian costs. The default: the columns of [`Model::sparsity`]'s
    /// seeding (n dense, the band's width banded) and one per parameter.
    fn jacobian_cost(&self) -> JacobianCost {
        let (n, np) = (self.info().n_states(), self.info().n_parameters());
        let x = match self.sparsity() {
            Sparsity::Dense => n,
            Sparsity::Banded { lower, upper } => (lower + upper + 1).min(n),
        };
        JacobianCost { x, p: np, joint: x + np }
    }

    /// y = h(t, x, p) for every output (states first).
    fn outputs(&self, t: f64, x: &[f64], p: &[f64], y: &mut [f64]);

    /// `dy = h_x vx + h_p vp`, exact; also writes y.
    fn outputs_jvp(&self, t: f64, x: &[f64], p: &[f64], vx: &[f64], vp: &[f64], y: &mut [f64], dy: &mut [f64]);

    /// The transposed products of the adjoint at (t, x, p), exact, accumulated:
    /// `gx += f_x^T lambda` (n_states values) and `gp += f_p^T lambda` (n_parameters values).
    /// The adjoint gradient calls this at every stage of every step on its way back, so a model
    /// should make its cost independent of the number of parameters (reverse mode, or a colouring
    /// of f_p by the rows each parameter touches). The default builds both Jacobians, which
    /// costs one directional derivative per state and per parameter. An empty `gx` or `gp` asks
    /// for the other product alone.
    fn rhs_vjp(&self, t: f64, x: &[f64], p: &[f64], lambda: &[f64], gx: &mut [f64], gp: &mut [f64]) {
        if !gx.is_empty() {
            self.jacobian_x(t, x, p, &mut |i, j, v| gx[j] += v * lambda[i]);
        }
        if !gp.is_empty() {
            self.jacobian_p(t, x, p, &mut |i, k, v| gp[k] += v * lambda[i]);
        }
    }

    /// `gx += h_x^T mu` and `gp += h_p^T mu`, exact and accumulated, for `mu` over every output
    /// (states first). The default takes one `outputs_jvp` per state and per parameter, skipped
    /// when `mu` is zero beyond the states (observing states only costs nothing).
    fn outputs_vjp(&self, t: f64, x: &[f64], p: &[f64], mu: &[f64], gx: &mut [f64], gp: &mut [f64]) {
        let n = x.len();
        for (g, m) in gx.iter_mut().zip(&mu[..n]) {
            *g += m;
        }
        if mu[n..].iter().all(|&m| m == 0.0) {
            return;
        }
        let no = mu.len();
        let (mut y, mut dy) = (vec![0.0; no], vec![0.0; no]);
        let (mut vx, mut vp) = (vec![0.0; n], vec![0.0; p.len()]);
        for k in 0..n + p.len() {
            if k < n { vx[k] = 1.0 } else { vp[k - n] = 1.0 }
            self.outputs_jvp(t, x, p, &vx, &vp, &mut y, &mut dy);
            let product: f64 = dy[n..].iter().zip(&mu[n..]).map(|(d, m)| d * m).sum();
            if k < n { gx[k] += product; vx[k] = 0.0 } else { gp[k - n] += product; vp[k - n] = 0.0 }
        }
    }

    fn sparsity(&self) -> Sparsity {
        Sparsity::Dense
    }

    /// A number two models share only when their right-hand sides are the same function of
    /// (t, x, p) (the same compiled equations and inputs), so that what one computes holds for
    /// the other: experiments compiled one by one from the same model file then share a steady
    /// state. None where that is not known.
    fn rhs_fingerprint(&self) -> Option<u64> {
        None
    }

    /// Which parameters f or the breakpoints may read: a parameter marked false moves neither,
    /// so its forward sensitivities stay zero from a zero start (a noise parameter's). None
    /// where that is not known (every parameter may).
    fn rhs_parameters(&self) -> Option<&[bool]> {
        None
    }

    /// The initial state x0(t0, p): the states' defaults for a model whose initial values are
    /// numbers (every built-in one); a model written with initial-value expressions (an SBML
    /// initial assignment, `[model.initial]`) computes them from the parameters.
    fn initial_state(&self, _t0: f64, _p: &[f64], x0: &mut [f64]) {
        for (x, q) in x0.iter_mut().zip(&self.info().states) {
            *x = q.default;
        }
    }

    /// `dx0 = (dx0/dp) vp`, exact; also writes x0. The seed of the forward sensitivities.
    fn initial_state_jvp(&self, t0: f64, p: &[f64], _vp: &[f64], x0: &mut [f64], dx0: &mut [f64]) {
        self.initial_state(t0, p, x0);
        dx0.fill(0.0);
    }

    /// `gp += (dx0/dp)^T lambda`, exact and accumulated: the adjoint's term of the initial state.
    fn initial_state_vjp(&self, _t0: f64, _p: &[f64], _lambda: &[f64], _gp: &mut [f64]) {}

    /// Whether x0 depends on p at all (false: the two products above are zero).
    fn initial_state_depends_on_parameters(&self) -> bool {
        false
    }

    /// Times in the open interval after t0 where an input has a kink or jump: the integrators
    /// stop there and restart, so that no step straddles a discontinuity of a derivative.
    fn breakpoints(&self, _p: &[f64]) -> Vec<f64> {
        Vec::new()
    }

    /// Whether f may jump at a breakpoint (a held input), not only have a kink there. The
    /// integrators then evaluate the stages at the end of a step that ends on a breakpoint at
    /// the float just before it, so that the step sees the values before the jump and the next
    /// step, which starts there, those after it: u(t_k) = u_k (right-continuity) with no step
    /// straddling the jump. False keeps every stage time exact.
    fn breakpoints_are_jumps(&self) -> bool {
        false
    }

    /// The breakpoints that move with the parameters, each with its gradient: `(tau, dtau/dp)`
    /// (n_parameters values), for those of [`Model::breakpoints`] whose gradient is not zero.
    /// Where f jumps at such a time, the sensitivities jump too (`S(tau+) = S(tau-) + (f(tau-) -
    /// f(tau+)) dtau/dp`), and the integrators add that term from these gradients. The default,
    /// none, is right for breakpoints fixed in time (measured inputs' samples).
    fn breakpoint_gradients(&self, _p: &[f64]) -> Vec<(f64, Vec<f64>)> {
        Vec::new()
    }
}

/// A built-in model written once over dual numbers. `rhs` and `outputs` are called with
/// `D = f64` for values and `D = Dual64` for exact directional derivatives.
pub trait Equations: Send + Sync + 'static {
    fn info(&self) -> &ModelInfo;

    fn rhs<D: DualNum<f64> + Copy>(&self, t: f64, x: &[D], p: &[D], dx: &mut [D]);

    /// The outputs beyond the states, in the order of `info().outputs`.
    fn outputs<D: DualNum<f64> + Copy>(&self, t: f64, x: &[D], p: &[D], y: &mut [D]);

    fn sparsity(&self) -> Sparsity {
        Sparsity::Dense
    }

    fn breakpoints(&self, _p: &[f64]) -> Vec<f64> {
        Vec::new()
    }

    /// `gx += f_x^T lambda` and `gp += f_p^T lambda` (an empty slice: not wanted) by a reverse
    /// pass written out by hand, for a model whose transposed product is the adjoint's inner loop
    /// and whose taped sweep costs many evaluations of f. Returns false, the default, to leave it
    /// to the taped sweep, which is always right and is what a hand-written pass is tested
    /// against.
    fn rhs_vjp(&self, _t: f64, _x: &[f64], _p: &[f64], _lambda: &[f64], _gx: &mut [f64], _gp: &mut [f64]) -> bool {
        false
    }

    /// `gx += h_x^T mu` and `gp += h_p^T mu` for `mu` over the outputs beyond the states, by
    /// hand, for a model whose observed outputs are cheap in closed form while taping them
    /// records the whole output function at every sample the adjoint takes in. Returns false,
    /// the default (or for a `mu` the hand-written pass does not cover), to leave it to the
    /// tape, which it is tested against.
    fn outputs_vjp(&self, _t: f64, _x: &[f64], _p: &[f64], _mu: &[f64], _gx: &mut [f64], _gp: &mut [f64]) -> bool {
        false
    }
}

/// Adapter: any [`Equations`] is a [`Model`], with derivatives by forward-mode AD (dual
/// numbers) and the adjoint's transposed products by reverse mode ([`reverse`]).
pub struct BuiltIn<E: Equations>(pub E);

impl<E: Equations> BuiltIn<E> {
    pub fn boxed(e: E) -> Box<dyn Model> {
        Box::new(BuiltIn(e))
    }
}

/// `gx += f_x^T lambda`, `gp += f_p^T lambda` by one reverse sweep over the taped equations.
pub fn taped_rhs_vjp<E: Equations>(e: &E, t: f64, x: &[f64], p: &[f64], lambda: &[f64], gx: &mut [f64], gp: &mut [f64]) {
    reverse::gradient(x, p, lambda, |xr, pr, out| e.rhs(t, xr, pr, out), gx, gp);
}

thread_local! {
    /// Dual-number work space of `BuiltIn`, reused across calls: the Jacobian-vector products
    /// run in the integrators' inner loops, where an allocation per call would cost more than
    /// a small model's right-hand side.
    static SCRATCH: std::cell::RefCell<[Vec<Dual64>; 3]> = const { std::cell::RefCell::new([Vec::new(), Vec::new(), Vec::new()]) };
}

/// Runs `f` with x and p seeded as dual numbers (direction `vx`, `vp`; zero when None) and an
/// output buffer of `n_out` duals.
fn with_duals<R>(
    x: &[f64],
    vx: Option<&[f64]>,
    p: &[f64],
    vp: Option<&[f64]>,
    n_out: usize,
    f: impl FnOnce(&mut [Dual64], &mut [Dual64], &mut [Dual64]) -> R,
) -> R {
    fn fill(buf: &mut Vec<Dual64>, values: &[f64], directions: Option<&[f64]>) {
        buf.clear();
        match directions {
            Some(d) => buf.extend(values.iter().zip(d).map(|(&v, &e)| Dual64::new(v, e))),
            None => buf.extend(values.iter().map(|&v| Dual64::from_re(v))),
        }
    }
    // Small models (most of them) work on the stack: no thread-local look-up at all.
    const STACK: usize = 12;
    if x.len() <= STACK && p.len() <= STACK && n_out <= STACK {
        let zero = Dual64::from_re(0.0);
        let (mut xd, mut pd, mut out) = ([zero; STACK], [zero; STACK], [zero; STACK]);
        for (k, &v) in x.iter().enumerate() {
            xd[k] = Dual64::new(v, vx.map_or(0.0, |d| d[k]));
        }
        for (k, &v) in p.iter().enumerate() {
            pd[k] = Dual64::new(v, vp.map_or(0.0, |d| d[k]));
        }
        return f(&mut xd[..x.len()], &mut pd[..p.len()], &mut out[..n_out]);
    }
    SCRATCH.with(|cell| match cell.try_borrow_mut() {
        Ok(mut bufs) => {
            let [xd, pd, out] = &mut *bufs;
            fill(xd, x, vx);
            fill(pd, p, vp);
            out.clear();
            out.resize(n_out, Dual64::from_re(0.0));
            f(xd, pd, out)
        }
        // Re-entered (a model evaluating another model's derivatives): use fresh buffers.
        Err(_) => {
            let (mut xd, mut pd) = (Vec::new(), Vec::new());
            fill(&mut xd, x, vx);
            fill(&mut pd, p, vp);
            f(&mut xd, &mut pd, &mut vec![Dual64::from_re(0.0); n_out])
        }
    })
}

/// Dual numbers carrying two directions at once.
type Dual2 = DualSVec64<2>;

/// f and `df_j = f_x vx_j + f_p vp_j` for two directions (blocks of n in `vx`, `df`; of np in
/// `vp`) from one evaluation of `e.rhs` over [`Dual2`].
fn rhs_jvp_pair<E: Equations>(e: &E, t: f64, x: &[f64], p: &[f64], vx: &[f64], vp: &[f64], f: &mut [f64], df: &mut [f64]) {
    let (n, np) = (x.len(), p.len());
    let seed = |v: f64, a: f64, b: f64| Dual2::new(v, Derivative::some(SVector::from([a, b])));
    let mut run = |xd: &mut [Dual2], pd: &mut [Dual2], out: &mut [Dual2]| {
        for (k, d) in xd.iter_mut().enumerate() {
            *d = seed(x[k], vx[k], vx[n + k]);
        }
        for (k, d) in pd.iter_mut().enumerate() {
            *d = seed(p[k], vp[k], vp[np + k]);
        }
        e.rhs(t, xd, pd, out);
        for (i, o) in out.iter().enumerate() {
            f[i] = o.re;
            let eps = o.eps.unwrap_generic(Const::<2>, U1);
            df[i] = eps[0];
            df[n + i] = eps[1];
        }
    };
    // On the stack for small models, as in `with_duals`.
    const STACK: usize = 12;
    let zero = Dual2::from_re(0.0);
    if n <= STACK && np <= STACK {
        let (mut xd, mut pd, mut out) = ([zero; STACK], [zero; STACK], [zero; STACK]);
        run(&mut xd[..n], &mut pd[..np], &mut out[..n]);
    } else {
        run(&mut vec![zero; n], &mut vec![zero; np], &mut vec![zero; n]);
    }
}

impl<E: Equations> Model for BuiltIn<E> {
    fn info(&self) -> &ModelInfo {
        self.0.info()
    }

    fn rhs(&self, t: f64, x: &[f64], p: &[f64], dx: &mut [f64]) {
        self.0.rhs(t, x, p, dx)
    }

    fn rhs_jvp(&self, t: f64, x: &[f64], p: &[f64], vx: &[f64], vp: &[f64], f: &mut [f64], df: &mut [f64]) {
        with_duals(x, Some(vx), p, Some(vp), x.len(), |xd, pd, out| {
            self.0.rhs(t, xd, pd, out);
            for (i, o) in out.iter().enumerate() {
                f[i] = o.re;
                df[i] = o.eps;
            }
        })
    }

    fn rhs_jvp_many(&self, t: f64, x: &[f64], p: &[f64], vx: &[f64], vp: &[f64], f: &mut [f64], df: &mut [f64]) {
        let (n, np) = (x.len(), p.len());
        if n == 0 {
            return;
        }
        let m = vx.len() / n;
        for j in (0..m).step_by(2) {
            let (dx, dp, out) = (&vx[j * n..], &vp[j * np..], &mut df[j * n..]);
            if j + 1 < m {
                rhs_jvp_pair(&self.0, t, x, p, &dx[..2 * n], &dp[..2 * np], f, &mut out[..2 * n]);
            } else {
                self.rhs_jvp(t, x, p, &dx[..n], &dp[..np], f, &mut out[..n]);
            }
        }
    }

    fn jacobian_x(&self, t: f64, x: &[f64], p: &[f64], set: &mut dyn FnMut(usize, usize, f64)) {
        let n = x.len();
        // Columns that share no row can be seeded together (Curtis-Powell-Reid): for a band of
        // width lower + upper + 1, columns j and j + width never touch the same row, so a banded
        // Jacobian costs `width` evaluations whatever n is.
        let (colours, lower, upper) = match self.0.sparsity() {
            Sparsity::Dense => (n, n, n),
            Sparsity::Banded { lower, upper } => ((lower + upper + 1).min(n), lower, upper),
        };
        with_duals(x, None, p, None, n, |xd, pd, out| {
            for c in 0..colours {
                for (j, d) in xd.iter_mut().enumerate() {
                    d.eps = if j % colours == c { 1.0 } else { 0.0 };
                }
                self.0.rhs(t, xd, pd, out);
                for j in (c..n).step_by(colours) {
                    for i in j.saturating_sub(upper)..(j + lower + 1).min(n) {
                        set(i, j, out[i].eps);
                    }
                }
            }
        })
    }

    fn jacobian_p(&self, t: f64, x: &[f64], p: &[f64], set: &mut dyn FnMut(usize, usize, f64)) {
        with_duals(x, None, p, None, x.len(), |xd, pd, out| {
            for k in 0..pd.len() {
                for (j, d) in pd.iter_mut().enumerate() {
                    d.eps = if j == k { 1.0 } else { 0.0 };
                }
                self.0.rhs(t, xd, pd, out);
                for (i, o) in out.iter().enumerate() {
                    set(i, k, o.eps);
                }
            }
        })
    }

    fn outputs(&self, t: f64, x: &[f64], p: &[f64], y: &mut [f64]) {
        let n = x.len();
        y[..n].copy_from_slice(x);
        self.0.outputs(t, x, p, &mut y[n..]);
    }

    fn outputs_jvp(&self, t: f64, x: &[f64], p: &[f64], vx: &[f64], vp: &[f64], y: &mut [f64], dy: &mut [f64]) {
        let n = x.len();
        y[..n].copy_from_slice(x);
        dy[..n].copy_from_slice(vx);
        with_duals(x, Some(vx), p, Some(vp), y.len() - n, |xd, pd, out| {
            self.0.outputs(t, xd, pd, out);
            for (i, o) in out.iter().enumerate() {
                y[n + i] = o.re;
                dy[n + i] = o.eps;
            }
        })
    }

    fn rhs_vjp(&self, t: f64, x: &[f64], p: &[f64], lambda: &[f64], gx: &mut [f64], gp: &mut [f64]) {
        if self.0.rhs_vjp(t, x, p, lambda, gx, gp) {
            return;
        }
        taped_rhs_vjp(&self.0, t, x, p, lambda, gx, gp);
    }

    fn outputs_vjp(&self, t: f64, x: &[f64], p: &[f64], mu: &[f64], gx: &mut [f64], gp: &mut [f64]) {
        let n = x.len();
        for (g, m) in gx.iter_mut().zip(&mu[..n]) {
            *g += m;
        }
        if mu[n..].iter().all(|&m| m == 0.0) || self.0.outputs_vjp(t, x, p, &mu[n..], gx, gp) {
            return;
        }
        reverse::gradient(x, p, &mu[n..], |xr, pr, out| self.0.outputs(t, xr, pr, out), gx, gp);
    }

    fn sparsity(&self) -> Sparsity {
        self.0.sparsity()
    }

    fn breakpoints(&self, p: &[f64]) -> Vec<f64> {
        self.0.breakpoints(p)
    }
}

/// Reads a model's options and constants from what a problem file gave, rejecting unknown names
/// and bad values; every model's `build` goes through it so the messages are uniform.
pub struct Settings<'a> {
    kind: &'static str,
    options: &'a Options,
    constants: &'a Constants,
}

impl<'a> Settings<'a> {
    pub fn new(kind: &'static str, options: &'a Options, constants: &'a Constants) -> Self {
        Settings { kind, options, constants }
    }

    /// Checks that every given option is among `specs`.
    pub fn check_options(&self, specs: &[OptionSpec]) -> Result<(), ModelError> {
        for name in self.options.keys() {
            if !specs.iter().any(|s| s.name == name) {
                return Err(ModelError::UnknownOption {
                    kind: self.kind.to_string(),
                    name: name.clone(),
                    known: names_or_none(specs.iter().map(|s| s.name)),
                });
            }
        }
        Ok(())
    }

    /// The value of a choice option (its default when not given).
    pub fn choice(&self, spec: &OptionSpec) -> Result<&'static str, ModelError> {
        let OptionKind::Choice(choices) = &spec.kind else { unreachable!("{} is not a choice", spec.name) };
        let bad = |message: String| ModelError::BadOption { kind: self.kind.to_string(), name: spec.name.to_string(), message };
        match self.options.get(spec.name).unwrap_or(&spec.default) {
            OptionValue::Text(s) => choices
                .iter()
                .copied()
                .find(|c| c == s)
                .ok_or_else(|| bad(format!("\"{s}\" is not one of {}", quoted(choices)))),
            OptionValue::Integer(i) => Err(bad(format!("expected one of {}, got the number {i}", quoted(choices)))),
        }
    }

    /// The value of an integer option (its default when not given).
    pub fn integer(&self, spec: &OptionSpec) -> Result<i64, ModelError> {
        let OptionKind::Integer { min } = spec.kind else { unreachable!("{} is not an integer", spec.name) };
        let bad = |message: String| ModelError::BadOption { kind: self.kind.to_string(), name: spec.name.to_string(), message };
        match self.options.get(spec.name).unwrap_or(&spec.default) {
            OptionValue::Integer(i) if *i >= min => Ok(*i),
            OptionValue::Integer(i) => Err(bad(format!("must be an integer >= {min}, got {i}"))),
            OptionValue::Text(s) => Err(bad(format!("must be an integer >= {min}, got \"{s}\""))),
        }
    }

    /// The constants' values: defaults from `specs`, overridden by the problem's, in spec order.
    pub fn constants(&self, specs: &[Quantity]) -> Result<Vec<f64>, ModelError> {
        for (name, &value) in self.constants {
            if !specs.iter().any(|s| &s.name == name) {
                return Err(ModelError::UnknownConstant {
                    kind: self.kind.to_string(),
                    name: name.clone(),
                    known: names_or_none(specs.iter().map(|s| s.name.as_str())),
                });
            }
            if !value.is_finite() {
                return Err(ModelError::BadConstant { kind: self.kind.to_string(), name: name.clone(), value });
            }
        }
        Ok(specs.iter().map(|s| self.constants.get(&s.name).copied().unwrap_or(s.default)).collect())
    }
}

fn quoted(choices: &[&str]) -> String {
    choices.iter().map(|c| format!("\"{c}\"")).collect::<Vec<_>>().join(", ")
}

fn names_or_none<'s>(names: impl Iterator<Item = &'s str>) -> String {
    let v: Vec<&str> = names.collect();
    if v.is_empty() { "none".to_string() } else { v.join(", ") }
}

/// Test support shared by the model files: central finite differences of a [`Model`]'s rhs and
/// outputs against its AD derivatives.
#[cfg(test)]
pub(crate) mod fd {
    use super::Model;

    /// Largest relative difference between AD and central differences, over the state and the
    /// parameter Jacobians of the rhs and of the outputs, at (t, x, p). Entries are compared as
    /// |ad - fd| / (|ad| + scale), `scale` the size of the row, so tiny entries beside large ones
    /// are not judged on their own.
    pub fn max_rel_error(model: &dyn Model, t: f64, x: &[f64], p: &[f64]) -> f64 {
        let n = x.len();
        let np = p.len();
        let no = model.info().n_outputs();
        let mut jx = vec![vec![0.0; n]; n];
        model.jacobian_x(t, x, p, &mut |i, j, v| jx[i][j] = v);
        let mut jp = vec![vec![0.0; np]; n];
        model.jacobian_p(t, x, p, &mut |i, j, v| jp[i][j] = v);
        let mut worst: f64 = 0.0;
        let mut f = vec![0.0; n];
        let mut df = vec![0.0; n];
        let mut y = vec![0.0; no];
        let mut dy = vec![0.0; no];
        // Directions: each state, then each parameter.
        for k in 0..n + np {
            let mut vx = vec![0.0; n];
            let mut vp = vec![0.0; np];
            if k < n { vx[k] = 1.0 } else { vp[k - n] = 1.0 }
            let step = |v: f64| 1e-6 * v.abs().max(1e-3);
            let h = if k < n { step(x[k]) } else { step(p[k - n]) };
            let shifted = |s: f64| {
                let xs: Vec<f64> = x.iter().zip(&vx).map(|(a, d)| a + s * h * d).collect();
                let ps: Vec<f64> = p.iter().zip(&vp).map(|(a, d)| a + s * h * d).collect();
                let mut f = vec![0.0; n];
                let mut y = vec![0.0; no];
                model.rhs(t, &xs, &ps, &mut f);
                model.outputs(t, &xs, &ps, &mut y);
                (f, y)
            };
            let (fp, yp) = shifted(1.0);
            let (fm, ym) = shifted(-1.0);
            model.rhs_jvp(t, x, p, &vx, &vp, &mut f, &mut df);
            model.outputs_jvp(t, x, p, &vx, &vp, &mut y, &mut dy);
            for i in 0..n {
                let fd = (fp[i] - fm[i]) / (2.0 * h);
                let column = if k < n { jx[i][k] } else { jp[i][k - n] };
                let scale = f[i].abs().max(1e-12) / h.max(1e-12) * 1e-9;
                for ad in [df[i], column] {
                    worst = worst.max((ad - fd).abs() / (ad.abs() + fd.abs() + scale));
                }
            }
            for i in 0..no {
                let fd = (yp[i] - ym[i]) / (2.0 * h);
                let scale = y[i].abs().max(1e-12) / h.max(1e-12) * 1e-9;
                worst = worst.max((dy[i] - fd).abs() / (dy[i].abs() + fd.abs() + scale));
            }
        }
        worst
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::sequence;

    /// Every model with its default options, and the options that change the equations.
    fn variants() -> Vec<(&'static str, Options)> {
        let option = |name: &str, v: OptionValue| Options::from([(name.to_string(), v)]);
        let mut cases: Vec<(&str, Options)> = KINDS.iter().map(|&k| (k, Options::new())).collect();
        cases.push(("nozzle", option("outer", OptionValue::Text("radiation".into()))));
        cases.push(("nozzle", option("nodes", OptionValue::Integer(13))));
        cases.push(("nozzle", option("conductivity", OptionValue::Text("per_cell".into()))));
        cases.push(("nonlinear_rlc", option("source", OptionValue::Text("sin_atan".into()))));
        cases.push(("reaction_wheel", option("damper", OptionValue::Text("linear".into()))));
        cases.push(("hydraulic_loop", option("cooler", OptionValue::Text("off".into()))));
        cases
    }

    /// The model's default state and parameters, perturbed by up to 10% (and the state by 0.01
    /// more, so that zero defaults move too).
    fn perturbed(info: &ModelInfo, next: &mut impl FnMut() -> f64) -> (Vec<f64>, Vec<f64>) {
        let x = info.default_x0().iter().map(|v| v * (1.0 + 0.1 * next()) + 0.01 * next()).collect();
        let p = info.default_parameters().iter().map(|v| v * (1.0 + 0.1 * next())).collect();
        (x, p)
    }

    /// Only `rhs_jvp`: the trait's default `rhs_jvp_many`.
    struct OneAtATime(Box<dyn Model>);

    impl Model for OneAtATime {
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
    }

    /// `rhs_jvp_many` (two directions per dual evaluation in the built-in models, one `rhs_jvp`
    /// each in the trait's default) against one `rhs_jvp` per direction, for every model, with
    /// options that change the equations, at perturbed states and parameters, for 1 to 5
    /// directions (so that pairs and a lone last direction both occur). The same derivative
    /// rules in a different dual type: equal to a few ulps of the row's size.
    #[test]
    fn products_of_several_directions_match_one_at_a_time() {
        let mut next = sequence(3);
        for (kind, options) in &variants() {
            let built = build(kind, options, &Constants::new()).unwrap();
            let info = built.info().clone();
            let (x, p) = perturbed(&info, &mut next);
            let (n, np) = (x.len(), p.len());
            let default = OneAtATime(build(kind, options, &Constants::new()).unwrap());
            for m in 1..=5 {
                let vx: Vec<f64> = (0..m * n).map(|_| next()).collect();
                let vp: Vec<f64> = (0..m * np).map(|_| next() * 0.1).collect();
                let t = 1.7;
                let mut want = vec![0.0; m * n];
                let mut f_want = vec![0.0; n];
                for j in 0..m {
                    built.rhs_jvp(t, &x, &p, &vx[j * n..(j + 1) * n], &vp[j * np..(j + 1) * np], &mut f_want, &mut want[j * n..(j + 1) * n]);
                }
                for model in [built.as_ref(), &default as &dyn Model] {
                    let mut got = vec![0.0; m * n];
                    let mut f = vec![0.0; n];
                    model.rhs_jvp_many(t, &x, &p, &vx, &vp, &mut f, &mut got);
                    for i in 0..m * n {
                        let size = want[i].abs() + f_want[i % n].abs() + 1e-300;
                        assert!((got[i] - want[i]).abs() <= 1e-14 * size, "{kind} {options:?} m={m} entry {i}: {} vs {}", got[i], want[i]);
                    }
                    for i in 0..n {
                        assert!((f[i] - f_want[i]).abs() <= 1e-15 * f_want[i].abs(), "{kind}: f[{i}]");
                    }
                }
            }
        }
    }

    /// The reverse-mode products against the transposes of the dual-number Jacobians, for every
    /// model and the options that change its equations, at perturbed states and parameters:
    /// `lambda^T f_x`, `lambda^T f_p` from `rhs_vjp` and `mu^T h_x`, `mu^T h_p` from
    /// `outputs_vjp` against the same sums over `jacobian_x`, `jacobian_p` and `outputs_jvp`.
    /// The same derivative rules summed in another order: equal to roundoff of the sums.
    #[test]
    fn transposed_products_match_the_transposed_jacobians() {
        let mut next = sequence(11);
        for (kind, options) in &variants() {
            let model = build(kind, options, &Constants::new()).unwrap();
            let info = model.info().clone();
            let (x, p) = perturbed(&info, &mut next);
            let (n, np, no) = (x.len(), p.len(), info.n_outputs());
            let t = 0.7;
            let lambda: Vec<f64> = (0..n).map(|_| next()).collect();
            let (mut want_x, mut want_p) = (vec![0.0; n], vec![0.0; np]);
            model.jacobian_x(t, &x, &p, &mut |i, j, v| want_x[j] += v * lambda[i]);
            model.jacobian_p(t, &x, &p, &mut |i, k, v| want_p[k] += v * lambda[i]);
            let (mut gx, mut gp) = (vec![0.0; n], vec![0.0; np]);
            model.rhs_vjp(t, &x, &p, &lambda, &mut gx, &mut gp);
            let close = |got: &[f64], want: &[f64], what: &str| {
                let size = want.iter().fold(0.0f64, |m, v| m.max(v.abs())) + 1e-300;
                for (i, (g, w)) in got.iter().zip(want).enumerate() {
                    assert!((g - w).abs() <= 1e-12 * size, "{kind} {options:?} {what}[{i}]: {g} vs {w}");
                }
            };
            close(&gx, &want_x, "lambda^T f_x");
            close(&gp, &want_p, "lambda^T f_p");

            let mu: Vec<f64> = (0..no).map(|_| next()).collect();
            let (mut want_x, mut want_p) = (vec![0.0; n], vec![0.0; np]);
            let (mut y, mut dy) = (vec![0.0; no], vec![0.0; no]);
            for k in 0..n + np {
                let (mut vx, mut vp) = (vec![0.0; n], vec![0.0; np]);
                if k < n { vx[k] = 1.0 } else { vp[k - n] = 1.0 }
                model.outputs_jvp(t, &x, &p, &vx, &vp, &mut y, &mut dy);
                let product: f64 = dy.iter().zip(&mu).map(|(d, m)| d * m).sum();
                if k < n { want_x[k] = product } else { want_p[k - n] = product }
            }
            let (mut gx, mut gp) = (vec![0.0; n], vec![0.0; np]);
            model.outputs_vjp(t, &x, &p, &mu, &mut gx, &mut gp);
            close(&gx, &want_x, "mu^T h_x");
            close(&gp, &want_p, "mu^T h_p");
        }
    }
}
