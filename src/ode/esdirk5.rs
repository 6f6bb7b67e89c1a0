//! ESDIRK5(4)7L[2]SA2 of Kennedy & Carpenter ("Diagonally implicit Runge-Kutta methods for
//! ordinary differential equations. A review", NASA/TM-2016-219173, section 6.4, coefficients
//! as in SUNDIALS ARKODE `ARKODE_ESDIRK547L2SA2_7_4_5`): 7 stages, an explicit first stage,
//! diagonal gamma = 23/125, stage order 2, order 5 with an embedded order-4 estimate, L-stable
//! and stiffly accurate (the last row of A is b, so the last stage is the new point).
//!
//! Implementation after Hairer & Wanner, "Solving ODEs II", 2nd ed., section IV.8 (SDIRK4) and
//! the RADAU5 code:
//! - each implicit stage `Z_i = base_i + h gamma f(t_i, Z_i)` is solved by simplified Newton
//!   with `M = I - h gamma J`, J = f_x exact from the model at the step start (dense or banded
//!   per `Model::sparsity`), one factorisation shared by all stages;
//! - convergence monitoring (IV.8, eqs. (8.10)-(8.13)): the rate theta_k = ||dZ_k|| / ||dZ_k-1||,
//!   stop when `eta ||dZ|| <= kappa` with eta = theta / (1 - theta) and kappa tied to rtol;
//!   divergence or a predicted failure rejects the step, first with a fresh J, then with h / 2;
//! - J is kept across steps while Newton contracts fast (theta <= 0.05), and the factorisation
//!   too while the proposed h changes by less than 20 % upward (RADAU5's quot1, quot2);
//! - stage predictors extrapolate the previous step's interpolant (RADAU5's choice);
//! - the error estimate `h sum (b_i - d_i) K_i` is filtered by `M^-1` (Shampine's device, IV.8
//!   eq. (8.19)), so that it does not blow up for stiff components;
//! - forward sensitivities by the staggered corrector of CVODES (Feehery, Tolsma & Barton 1997;
//!   Serban & Hindmarsh 2005): once a stage's Newton has converged, that stage's linear
//!   sensitivity equation `W = base_S + h gamma (f_x(Z_i) W + f_p dp)` is iterated with the same
//!   factorisation of M, every direction at once, with exact products from `Model::rhs_jvp_many`.
//!   Where J costs no more sweeps of f (`Model::jacobian_cost`: its colours) than twice the
//!   directions, the stage's own `M_i = I - h gamma f_x(t_i, Z_i)` is loaded and factored
//!   instead: the stage equation is linear in W, so one corrector iteration with M_i solves it
//!   exactly, where M of the step's start needed about 3.5 (Brannmark_JBC2010, 14 directions:
//!   3.5 x 14 products a stage, against one J of 9 columns and 14 products; the break-even is
//!   near 2.5 times the directions). That iteration's products `f_x W + f_p DP` repeat what
//!   J holds already: where f_x and f_p together cost no more sweeps than J and the m products
//!   (a model that colours their columns, `model::equations::colouring`: a reaction's rate
//!   reaches few species, a parameter one or two reactions), both are loaded in one set of
//!   sweeps and the products come from their entries, with no directional derivative at all
//!   (`sensitivity_route`). Brannmark: 12 sweeps for both (f_x in 4 colours of 9 columns, f_p
//!   in 8 of 21) against 9 + 14 sweeps. The iteration corrects the predictor rather than
//!   solving `W = M_i^-1 (base_S + h gamma f_p DP)` outright, the same in exact arithmetic:
//!   the outright solve carries cond(M_i) times the rounding of base_S into W, and the error
//!   test then rejected Lucarelli_CellSystems2018's steps (its forward gradient 11.3 s against
//!   5.7 s).
//!
//! Dense output, no step stopping at a sample:
//! - on a non-stiff step (h |J| <= 1), Hermite interpolation of the values and derivatives at the
//!   step ends and at the previous step's start (degree 5, error O(h^6) like the local error of
//!   the 5th-order step), cubic Hermite on the first step of a segment (error h^4/384 |x''''|;
//!   that step is short, from the starting-step guess);
//! - on a stiff step, the stage extension of [`stiff_dense_weights`] (order 4, bounded as
//!   h lambda -> -inf, free of the stage-order reduction at h^3). The Hermite's slopes f(y) would
//!   multiply a stiff component's admissible error by the stiffness: Van der Pol with mu = 1000
//!   at rtol 1e-6 has its stiff component to 1.3e-4 relative at the samples through the Hermite,
//!   to 3.9e-6 through the stage extension (4e-6 at the step ends).
//!
//! The stage predictors extrapolate the Hermite in both cases.

use super::augmented_system::{all_finite, AugmentedSystem};
use super::error_norm;
use super::linear_solver::NewtonMatrix;
use super::record::StepRecord;
use super::sample_output::{horner, stage_coefficients, SampleOutput};
use super::step_size::{initial_step, too_small};
use super::{FailureReason, SolverOptions};
use crate::model::{JacobianCost, Sparsity};

pub(super) const STAGES: usize = 7;

/// Butcher tableau with an embedded method.
pub struct Tableau {
    pub a: [[f64; STAGES]; STAGES],
    pub b: [f64; STAGES],
    /// Embedded (order 4) weights.
    pub d: [f64; STAGES],
    pub c: [f64; STAGES],
    pub gamma: f64,
}

/// ESDIRK5(4)7L[2]SA2. The rational coefficients are Kennedy & Carpenter's; as in their report
/// and in ARKODE, a_i1 follows from the row sums `sum_j a_ij = c_i` and b_1, d_1 from
/// `sum b = sum d = 1`. The tests check every order condition with these numbers.
pub fn tableau() -> Tableau {
    let gamma = 23.0 / 125.0;
    let c = [
        0.0,
        46.0 / 125.0,
        7121331996143.0 / 11335814405378.0,
        49.0 / 353.0,
        3706679970760.0 / 5295570149437.0,
        347.0 / 382.0,
        1.0,
    ];
    let mut b = [
        0.0,
        -188593204321.0 / 4778616380481.0,
        2809310203510.0 / 10304234040467.0,
        1021729336898.0 / 2364210264653.0,
        870612361811.0 / 2470410392208.0,
        -1307970675534.0 / 8059683598661.0,
        23.0 / 125.0,
    ];
    b[0] = 1.0 - b[1..].iter().sum::<f64>();
    let mut d = [
        0.0,
        -582099335757.0 / 7214068459310.0,
        615023338567.0 / 3362626566945.0,
        3192122436311.0 / 6174152374399.0,
        6156034052041.0 / 14430468657929.0,
        -1011318518279.0 / 9693750372484.0,
        1914490192573.0 / 13754262428401.0,
    ];
    d[0] = 1.0 - d[1..].iter().sum::<f64>();
    let mut a = [[0.0; STAGES]; STAGES];
    for (i, row) in a.iter_mut().enumerate().skip(1) {
        row[i] = gamma;
    }
    a[2][1] = 791020047304.0 / 3561426431547.0;
    a[3][1] = -158159076358.0 / 11257294102345.0;
    a[3][2] = -85517644447.0 / 5003708988389.0;
    a[4][1] = -1653327111580.0 / 4048416487981.0;
    a[4][2] = 1514767744496.0 / 9099671765375.0;
    a[4][3] = 14283835447591.0 / 12247432691556.0;
    a[5][1] = -4540011970825.0 / 8418487046959.0;
    a[5][2] = -1790937573418.0 / 7393406387169.0;
    a[5][3] = 10819093665085.0 / 7266595846747.0;
    a[5][4] = 4109463131231.0 / 7386972500302.0;
    a[6] = b;
    for i in 1..STAGES - 1 {
        a[i][0] = c[i] - a[i][1..].iter().sum::<f64>();
    }
    Tableau { a, b, d, c, gamma }
}

/// Newton iterations per stage before the iteration is declared too slow (RADAU5: 7; a little
/// more here since each iteration is one f and one back-solve of a single stage).
const MAX_NEWTON: usize = 10;
/// A contraction rate above this in an accepted step asks for a fresh J at the next step. Hairer
/// and Wanner use 0.001 for cheap Jacobians and suggest 0.1 for costly ones; J here costs
/// (band width) or n dual-number evaluations of f, between the two.
const THETA_REFRESH: f64 = 0.05;
/// RADAU5's quot1, quot2: a proposed step within [1, 1.2] times the current one keeps the
/// current h, so the factorisation of M is reused.
const KEEP_H_LOW: f64 = 1.0;
const KEEP_H_HIGH: f64 = 1.2;
const SAFETY: f64 = 0.9;
const MIN_RATIO: f64 = 0.2;
const MAX_RATIO: f64 = 5.0;
/// See `dopri5`: shrink after a non-finite stage, and how many in a row end the integration.
const NONFINITE_SHRINK: f64 = 0.25;
const MAX_NONFINITE: usize = 20;

/// Newton's stopping tolerance kappa, in units of the local error tolerance: RADAU5's
/// `fnewt = max(10 uround / rtol, min(0.03, rtol^0.5))`, with `rtol^0.5` held at 1e-3 or more.
/// Newton's error is then at most a thousandth of the admitted local error, where `rtol^0.5`
/// asked for 1e-4 of it at rtol 1e-8 and 1e-5 at 1e-10: the stage predictors (the previous
/// step's interpolant, extrapolated) start some 50 to 500 tolerances off, and each decade of
/// kappa cost about one iteration a stage. On Brannmark_JBC2010 at rtol 1e-8 to 1e-10, kappa
/// 1e-3 took 18% to 25% fewer evaluations of f than rtol^0.5 with the observables' error no
/// larger, and 1e-5 to 1e-8 none smaller (the error there is the discretisation's); 1e-2 and
/// 0.03 doubled and septupled the error at rtol 1e-8. The floor keeps the test above roundoff.
///
/// With sensitivities (`sensitivities`) RADAU5's rule stands: their stage equations are solved
/// at the Newton iterate, so a looser Newton leaves them further from the derivative of the
/// states computed, and a fit's Jacobian then disagrees with its objective. Boehm_JProteomeRes2014's
/// 20-start fit (every LM evaluation with sensitivities) took 599 LM iterations and 101251 steps
/// with the held kappa against 551 and 69319 with RADAU5's, 2.1-2.4 s of CPU against 1.5 s.
fn newton_tolerance(rtol: f64, sensitivities: bool) -> f64 {
    let kappa = if sensitivities { rtol.sqrt() } else { rtol.sqrt().max(1e-3) };
    (10.0 * f64::EPSILON / rtol).max(0.03f64.min(kappa))
}

/// How a stage's sensitivities are solved, once its Newton iteration has converged.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SensitivityRoute {
    /// Corrector iterations with the step's M, m directional derivatives each.
    StepMatrix,
    /// The stage's own M_i (f_x loaded at the stage): one corrector iteration of m derivatives.
    StageMatrix,
    /// M_i with f_x's and f_p's entries loaded in one set of sweeps: one corrector iteration,
    /// its products from those entries, no directional derivatives.
    StageSolve,
}

/// The cheapest route by sweeps of f a stage (module documentation): the step's M needs about
/// 3.5 corrector iterations of m derivatives (Brannmark_JBC2010), taken as 3m against the
/// alternatives' one factorisation more; the stage's M_i costs J's `x` sweeps and m derivatives;
/// the solve with f_p `joint` sweeps for both Jacobians, and a sparse product with the
/// directions that costs less than a sweep.
pub fn sensitivity_route(cost: JacobianCost, m: usize) -> SensitivityRoute {
    if m == 0 {
        return SensitivityRoute::StepMatrix;
    }
    let step_matrix = 3 * m;
    let stage_matrix = cost.x + m;
    if cost.joint <= stage_matrix && cost.joint <= step_matrix {
        SensitivityRoute::StageSolve
    } else if stage_matrix <= step_matrix {
        SensitivityRoute::StageMatrix
    } else {
        SensitivityRoute::StepMatrix
    }
}

/// How an attempted step ended before its error test.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Attempt {
    /// Every stage converged: `y_new` and the raw error `h sum (b - d) K` are set.
    Done,
    /// A Newton or sensitivity iteration diverged or was too slow.
    Diverged,
    /// f or a stage was not finite.
    NonFinite,
}

/// The work arrays and the Newton state of one integration.
pub struct Stepper {
    tab: Tableau,
    pub newton: NewtonMatrix,
    /// `I - h gamma f_x(t_i, Z_i)` of the current stage, for the sensitivities, where that pays
    /// (see the module documentation).
    stage_matrix: Option<NewtonMatrix>,
    /// Whether the stage's sensitivities are solved with M_i and f_p loaded beside it, not
    /// corrected with directional derivatives (see `sensitivity_route`).
    stage_solve: bool,
    /// The entries (row, column, value) of f_x(t_i, Z_i) and f_p(t_i, Z_i) for `stage_solve`.
    jx: Vec<(usize, usize, f64)>,
    fp: Vec<(usize, usize, f64)>,
    n: usize,
    m: usize,
    len: usize,
    rtol: f64,
    atol: f64,
    /// Newton's stopping tolerance in the scaled norm (RADAU5's `fnewt`).
    kappa: f64,
    /// Stage derivatives K_i, STAGES blocks of the augmented length; K_1 = F(t, y).
    pub k: Vec<f64>,
    base: Vec<f64>,
    pub y_new: Vec<f64>,
    pub err: Vec<f64>,
    pub coeffs: Vec<f64>,
    prev_coeffs: Vec<f64>,
    /// (t, h) of the previous accepted step of this segment, whose interpolant predicts stages.
    prev: Option<(f64, f64)>,
    /// The previous step's starting y and F(t, y).
    y_prev: Vec<f64>,
    f_prev: Vec<f64>,
    predictor: Vec<f64>,
    /// Weights 1 / (atol + rtol |y0|) of the Newton norm.
    scale: Vec<f64>,
    f: Vec<f64>,
    delta: Vec<f64>,
    /// g and the correction of the sensitivity iteration, m blocks of n.
    g: Vec<f64>,
    delta_sens: Vec<f64>,
    /// Rate estimate carried from stage to stage, grown once a step (Hairer's `faccon`).
    eta_old: f64,
    /// Largest contraction rate seen in the current step.
    pub theta_max: f64,
    /// The last quintic Hermite inverse and its step ratio r: while M is reused, h and hence r
    /// repeat from step to step.
    quintic: Option<([[f64; 4]; 4], f64)>,
    /// No stage is evaluated after this time: just below a segment's end when the model's f
    /// jumps there (Model::breakpoints_are_jumps), else infinite.
    pub stage_limit: f64,
}

/// Sum of `(v_i w_i)^2`.
fn scaled_sum_of_squares(v: &[f64], weight: &[f64]) -> f64 {
    v.iter().zip(weight).map(|(x, w)| (x * w) * (x * w)).sum::<f64>()
}

impl Stepper {
    pub fn new(n: usize, m: usize, sparsity: Sparsity, cost: JacobianCost, options: &SolverOptions) -> Stepper {
        let len = n * (1 + m);
        let rtol = options.rtol;
        let route = sensitivity_route(cost, m);
        Stepper {
            tab: tableau(),
            newton: NewtonMatrix::new(n, sparsity),
            stage_matrix: (route != SensitivityRoute::StepMatrix).then(|| NewtonMatrix::new(n, sparsity)),
            stage_solve: route == SensitivityRoute::StageSolve,
            jx: Vec::new(),
            fp: Vec::new(),
            n,
            m,
            len,
            rtol,
            atol: options.atol,
            kappa: newton_tolerance(rtol, m > 0),
            k: vec![0.0; STAGES * len],
            base: vec![0.0; len],
            y_new: vec![0.0; len],
            err: vec![0.0; len],
            coeffs: vec![0.0; 6 * len],
            prev_coeffs: vec![0.0; 6 * len],
            prev: None,
            y_prev: vec![0.0; len],
            f_prev: vec![0.0; len],
            predictor: vec![0.0; len],
            scale: vec![0.0; len],
            f: vec![0.0; n],
            delta: vec![0.0; n],
            g: vec![0.0; n * m],
            delta_sens: vec![0.0; n * m],
            eta_old: 1.0,
            stage_limit: f64::INFINITY,
            theta_max: 0.0,
            quintic: None,
        }
    }

    /// Sets the Newton scales from the step's starting point.
    pub fn set_scale(&mut self, y: &[f64]) {
        // Stored as weights 1 / sc_i: the Newton norms, several a stage, then multiply.
        for (s, yi) in self.scale.iter_mut().zip(y) {
            *s = 1.0 / (self.atol + self.rtol * yi.abs()).max(f64::MIN_POSITIVE);
        }
    }

    /// Forgets the previous step (at a segment start: no prediction across a breakpoint).
    pub fn restart(&mut self) {
        self.prev = None;
        self.eta_old = 1.0;
    }

    /// J = f_x at (t, x), counted; false when not finite.
    pub fn load_jacobian(&mut self, sys: &mut AugmentedSystem, t: f64, y: &[f64]) -> bool {
        sys.stats.jac_evals += 1;
        self.newton.load_jacobian(sys.model, t, &y[..self.n], sys.p)
    }

    /// One simplified-Newton (or sensitivity-corrector) solve of `u = base + hg g(u)`, where
    /// `eval(u, out)` writes g(u) and `u` holds the predictor on entry: the states (one block of
    /// n), or every sensitivity direction together (m blocks of n, each solved with M). The norm
    /// of a correction is its largest block RMS, as in the error test. Returns the final eta, or
    /// the failure.
    #[allow(clippy::too_many_arguments)]
    fn iterate(
        newton: &NewtonMatrix,
        kappa: f64,
        eta_start: f64,
        hg: f64,
        base: &[f64],
        scale: &[f64],
        u: &mut [f64],
        g: &mut [f64],
        delta: &mut [f64],
        theta_max: &mut f64,
        iterations: &mut usize,
        mut eval: impl FnMut(&[f64], &mut [f64]) -> bool,
    ) -> Result<f64, Attempt> {
        // The norms are kept squared, as sums of squares over the block: the usual exit (the
        // first iteration, eta carried) then compares eta^2 sum with kappa^2 len and needs
        // neither the square root nor the division of an RMS, whose latencies a step would
        // otherwise wait out some twenty times.
        let n = newton.dim();
        if n == 0 {
            return Ok(eta_start);
        }
        let mut eta = eta_start;
        let mut sum_old = 0.0;
        let kappa_sq_len = kappa * kappa * n as f64;
        for it in 0..MAX_NEWTON {
            if !eval(u, g) {
                return Err(Attempt::NonFinite);
            }
            for ((d, (&bi, &gi)), &ui) in delta.iter_mut().zip(base.iter().zip(g.iter())).zip(u.iter()) {
                *d = bi + hg * gi - ui;
            }
            let mut sum: f64 = 0.0;
            newton.solve_many(delta);
            for (block, weights) in delta.chunks_exact(n).zip(scale.chunks_exact(n)) {
                // NaN must not be lost to `max`.
                let s = scaled_sum_of_squares(block, weights);
                sum = if s.is_nan() { s } else { sum.max(s) };
            }
            *iterations += 1;
            if !sum.is_finite() {
                return Err(Attempt::NonFinite);
            }
            if it > 0 {
                let dyno = (sum / n as f64).sqrt();
                let theta = (sum / sum_old).sqrt();
                *theta_max = theta_max.max(theta);
                // Divergence, or a rate too slow to reach kappa within the iterations left
                // (HNW II, IV.8, eq. (8.13)).
                if theta >= 0.99 || theta.powi((MAX_NEWTON - 1 - it) as i32) / (1.0 - theta) * dyno > kappa {
                    return Err(Attempt::Diverged);
                }
                eta = theta / (1.0 - theta);
            }
            for (ui, di) in u.iter_mut().zip(delta.iter()) {
                *ui += di;
            }
            // eta ||dZ|| <= kappa, squared.
            if eta * eta * sum <= kappa_sq_len {
                return Ok(eta);
            }
            // The RMS floored at EPSILON, as a sum of squares.
            sum_old = sum.max(f64::EPSILON * f64::EPSILON * n as f64);
        }
        Err(Attempt::Diverged)
    }

    /// Attempts the step from (t, y) of size h (ending at `t_new`), K_1 = F(t, y) being in
    /// `self.k[..len]` and M factored for this h. On `Done`, `y_new` holds the new point and
    /// `err` the raw error estimate.
    pub fn attempt(&mut self, sys: &mut AugmentedSystem, t: f64, t_new: f64, h: f64, y: &[f64]) -> Attempt {
        let (n, len) = (self.n, self.len);
        let hg = h * self.tab.gamma;
        // K_i = (Z_i - base_i) / (h gamma), a product per component instead of a division.
        let inv_hg = 1.0 / hg;
        self.theta_max = 0.0;
        // Hairer's faccon: the carried rate estimate grows (x -> x^0.8) once a step, as in
        // RADAU5, not once a stage: grown at every one of the six stages, a converged estimate
        // of a nearly linear problem would force a verifying second iteration every few stages.
        self.eta_old = self.eta_old.max(f64::EPSILON).powf(0.8);
        for i in 1..STAGES {
            let ti = if i == STAGES - 1 { t_new } else { t + self.tab.c[i] * h };
            // A jump at the segment's end belongs to the next segment (Model::breakpoints_are_jumps).
            let ti = ti.min(self.stage_limit);
            // base_i = y + h sum_{j<i} a_ij K_j, for the states and every direction (the j = 0
            // term written with y, saving a copy).
            let a0 = h * self.tab.a[i][0];
            for ((bv, &yv), &kv) in self.base.iter_mut().zip(y).zip(&self.k[..len]) {
                *bv = yv + a0 * kv;
            }
            for j in 1..i {
                let a = h * self.tab.a[i][j];
                for (bv, kv) in self.base.iter_mut().zip(&self.k[j * len..(j + 1) * len]) {
                    *bv += a * kv;
                }
            }
            match self.prev {
                Some((tp, hp)) => horner(&self.prev_coeffs, len, (ti - tp) / hp, &mut self.predictor),
                None => self.predictor.copy_from_slice(y),
            }
            if !all_finite(&self.predictor) {
                self.predictor.copy_from_slice(y);
            }

            // The states, iterated in place from their predictor: Z_i = predictor[..n].
            let (z, sensitivities) = self.predictor.split_at_mut(n);
            let eta_start = self.eta_old.max(f64::EPSILON);
            let mut iterations = 0;
            let result = Self::iterate(
                &self.newton,
                self.kappa,
                eta_start,
                hg,
                &self.base[..n],
                &self.scale[..n],
                z,
                &mut self.f,
                &mut self.delta,
                &mut self.theta_max,
                &mut iterations,
                |u, g| sys.rhs(ti, u, g),
            );
            sys.stats.newton_iterations += iterations;
            let eta = match result {
                Ok(eta) => eta,
                Err(e) => return e,
            };
            self.eta_old = eta;
            let ki = &mut self.k[i * len..(i + 1) * len];
            // K_i from the stage equation, not from f(Z_i): a Newton error in a stiff component
            // would be amplified by f (HNW II, IV.8, remark after (8.16)).
            for ((kv, &zv), &bv) in ki[..n].iter_mut().zip(z.iter()).zip(&self.base[..n]) {
                *kv = (zv - bv) * inv_hg;
            }
            if i == STAGES - 1 {
                self.y_new[..n].copy_from_slice(z);
            }

            // The sensitivities of this stage, every direction together, with the same M
            // (staggered corrector).
            if self.m > 0 {
                let sens = n..len;
                let mut iterations = 0;
                let z = &*z;
                // With the stage's own M_i the first iteration is the solution (eta 0 ends
                // the iteration there); if J or M_i fails, the step's M iterates as usual.
                let exact = match self.stage_matrix.as_mut() {
                    Some(stage) => {
                        sys.stats.jac_evals += 1;
                        sys.stats.factorizations += 1;
                        // f comes with the Jacobians; the Newton iteration's scratch holds it.
                        let loaded = if self.stage_solve {
                            stage.load_jacobians(sys.model, ti, z, sys.p, &mut self.f, &mut self.jx, &mut self.fp)
                        } else {
                            stage.load_jacobian(sys.model, ti, z, sys.p)
                        };
                        loaded && stage.factor(hg).is_ok()
                    }
                    None => false,
                };
                match (&self.stage_matrix, exact) {
                    (Some(stage), true) if self.stage_solve => {
                        // The corrector's one iteration with M_i, `W += M_i^-1 (base_S + h gamma
                        // (f_x W + f_p DP) - W)`, its products from the Jacobians just loaded.
                        // The correction of the predictor, not a solve of the whole right-hand
                        // side: that one carries cond(M_i) times the rounding of base_S into W,
                        // and Lucarelli_CellSystems2018's error test then rejected 4615 steps
                        // where the correction rejects 86.
                        let g = &mut self.g;
                        sys.parameter_products(&self.fp, g);
                        for (gr, wr) in g.chunks_exact_mut(n).zip(sensitivities.chunks_exact(n)) {
                            for &(i, j, v) in &self.jx {
                                gr[i] += v * wr[j];
                            }
                        }
                        let base = &self.base[sens.clone()];
                        for ((d, (&b, &gv)), &w) in self.delta_sens.iter_mut().zip(base.iter().zip(g.iter())).zip(sensitivities.iter()) {
                            *d = b + hg * gv - w;
                        }
                        stage.solve_many(&mut self.delta_sens);
                        for (w, d) in sensitivities.iter_mut().zip(&self.delta_sens) {
                            *w += d;
                        }
                        if !all_finite(sensitivities) {
                            return Attempt::NonFinite;
                        }
                    }
                    (stage, exact) => {
                        let (matrix, eta_start) = match (stage, exact) {
                            (Some(stage), true) => (stage, 0.0),
                            _ => (&self.newton, eta.max(f64::EPSILON)),
                        };
                        let result = Self::iterate(
                            matrix,
                            self.kappa,
                            eta_start,
                            hg,
                            &self.base[sens.clone()],
                            &self.scale[sens.clone()],
                            sensitivities,
                            &mut self.g,
                            &mut self.delta_sens,
                            &mut self.theta_max,
                            &mut iterations,
                            |u, g| sys.sensitivity_rhs(ti, z, u, g),
                        );
                        if let Err(e) = result {
                            return e;
                        }
                    }
                }
                let w = &*sensitivities;
                let ki = &mut self.k[i * len + n..(i + 1) * len];
                for ((kv, &wv), &bv) in ki.iter_mut().zip(w).zip(&self.base[sens.clone()]) {
                    *kv = (wv - bv) * inv_hg;
                }
                if i == STAGES - 1 {
                    self.y_new[sens].copy_from_slice(w);
                }
            }
        }
        // Stiffly accurate: y_new = Z_7. Raw error estimate h sum (b_i - d_i) K_i.
        self.err.iter_mut().for_each(|e| *e = 0.0);
        for i in 0..STAGES {
            let e = h * (self.tab.b[i] - self.tab.d[i]);
            for (ev, kv) in self.err.iter_mut().zip(&self.k[i * len..(i + 1) * len]) {
                *ev += e * kv;
            }
        }
        Attempt::Done
    }

    /// The filtered error `M^-1 err` (block by block) in the augmented norm.
    pub fn error_norm(&mut self, y: &[f64]) -> f64 {
        if self.n == 0 {
            return 0.0;
        }
        self.newton.solve_many(&mut self.err);
        error_norm::augmented(&self.err, y, &self.y_new, self.n, self.rtol, self.atol)
    }

    /// Power-basis coefficients (in theta = (t - t0) / h, degree 5) of the step's interpolant
    /// into `coeffs`, from y0, f0 = K_1, y_new and f_new = F(t0 + h, y_new), and, when the
    /// previous step of the segment is comparable in length, its starting y and f as well.
    pub fn dense_coefficients(&mut self, h: f64, y: &[f64], f_new: &[f64]) {
        let len = self.len;
        let (c, rest) = self.coeffs.split_at_mut(len);
        c.copy_from_slice(y);
        let (c1, higher) = rest.split_at_mut(len);
        for (v, f0) in c1.iter_mut().zip(&self.k[..len]) {
            *v = h * f0;
        }
        // Quintic Hermite through (-r, 0, 1) with r = h_prev / h, when r is moderate; the 4x4
        // system for a2..a5 grows ill-conditioned (powers r^5) for a very unequal step.
        let quintic = match quintic_ratio(self.prev.map(|(_, hp)| hp), h) {
            Some(r) => match self.quintic {
                Some(cached) if cached.1 == r => Some(cached),
                _ => {
                    self.quintic = Some(hermite_quintic_inverse(r));
                    self.quintic
                }
            },
            None => None,
        };
        for i in 0..len {
            let (y0, hf0) = (y[i], h * self.k[i]);
            let (y1, hf1) = (self.y_new[i], h * f_new[i]);
            let r1 = y1 - y0 - hf0;
            let r2 = hf1 - hf0;
            let a = match (&quintic, self.prev) {
                (Some((g, r)), Some(_)) => {
                    let r3 = self.y_prev[i] - y0 + r * hf0;
                    let r4 = h * self.f_prev[i] - hf0;
                    let rhs = [r1, r2, r3, r4];
                    let mut a = [0.0; 4];
                    for (k, row) in g.iter().enumerate() {
                        a[k] = row.iter().zip(&rhs).map(|(gk, rk)| gk * rk).sum();
                    }
                    a
                }
                // Cubic Hermite: a2 = 3 dy - 2 h f0 - h f1, a3 = h f0 + h f1 - 2 dy.
                _ => [3.0 * r1 - r2, r2 - 2.0 * r1, 0.0, 0.0],
            };
            for (k, ak) in a.iter().enumerate() {
                higher[k * len + i] = *ak;
            }
        }
    }

    /// After an accepted step from (t, y) of size h: its interpolant predicts the next stages,
    /// and its start (y, f) becomes the extra Hermite node of the next step.
    pub fn remember_step(&mut self, t: f64, h: f64, y: &[f64]) {
        std::mem::swap(&mut self.coeffs, &mut self.prev_coeffs);
        self.y_prev.copy_from_slice(y);
        self.f_prev.copy_from_slice(&self.k[..self.len]);
        self.prev = Some((t, h));
    }
}

/// The step ratio r = h_prev / h when a step's interpolant is the quintic Hermite through the
/// previous step's start as well (a previous step in the segment, r moderate), else None (the
/// cubic). The adjoint replays this rule.
pub fn quintic_ratio(h_prev: Option<f64>, h: f64) -> Option<f64> {
    let r = h_prev? / h;
    (0.2..=5.0).contains(&r).then_some(r)
}

/// The inverse of the matrix mapping (a2, a3, a4, a5) of `P(theta) = sum a_k theta^k` to
/// (P(1), P'(1), P(-r), P'(-r)) once a0, a1 are fixed: rows `theta^k` and `k theta^(k-1)` at
/// theta = 1 and -r. Gauss-Jordan with partial pivoting on a 4x4; returns (inverse, r).
pub fn hermite_quintic_inverse(r: f64) -> ([[f64; 4]; 4], f64) {
    let mut m = [[0.0; 8]; 4];
    for k in 0..4 {
        let p = (k + 2) as i32;
        m[0][k] = 1.0;
        m[1][k] = p as f64;
        m[2][k] = (-r).powi(p);
        m[3][k] = p as f64 * (-r).powi(p - 1);
    }
    for (i, row) in m.iter_mut().enumerate() {
        row[4 + i] = 1.0;
    }
    for col in 0..4 {
        let pivot = (col..4).max_by(|&a, &b| m[a][col].abs().total_cmp(&m[b][col].abs())).unwrap_or(col);
        m.swap(col, pivot);
        let d = m[col][col];
        for v in m[col].iter_mut() {
            *v /= d;
        }
        for row in 0..4 {
            if row != col {
                let f = m[row][col];
                let pivot_row = m[col];
                for (v, pv) in m[row].iter_mut().zip(pivot_row) {
                    *v -= f * pv;
                }
            }
        }
    }
    let mut g = [[0.0; 4]; 4];
    for i in 0..4 {
        g[i].copy_from_slice(&m[i][4..]);
    }
    (g, r)
}

/// The continuous extension of stiff steps, `y(t + theta h) = y + h sum_k theta^k sum_i
/// W[k-1][i] K_i` (k = 1..4), derived from the tableau (HNW I, section II.6: continuous
/// Runge-Kutta methods; the stiff condition as for the stability function, HNW II, IV.3):
/// - order 4 at every theta: for every tree of order <= 4, b(theta) . Phi(tree) =
///   theta^order / gamma(tree). With stage order 2 (A c = c^2 / 2) the trees containing `A c`
///   follow from the others, leaving five functionals: 1, c, c^2, c^3 and A c^2;
/// - bounded in the stiff limit: for y' = lambda y the extension is R(theta, z) y0 with
///   z = h lambda, R = 1 + z b(theta)^T (I - z A)^-1 1. The explicit first stage makes that grow
///   like z unless b(theta) . g_inf = 0, g_inf the limit of (I - z A)^-1 1 as z -> -inf
///   (g_1 = 1, g_i = -sum_{j<i} a_ij g_j / gamma). Then a stiff component's error passes into
///   the samples bounded (|R(theta, -inf)| <= 0.46), not times h |lambda| as through the
///   Hermite's slopes;
/// - no order reduction at h^3 on a stiff component that follows a slow solution phi
///   (Prothero-Robinson, y' = lambda (y - phi) + phi', HNW II, IV.15): the stages miss phi by
///   their defects tau_i = h^3 phi''' q_i, q = c^3 / 6 - A c^2 / 2 (stage order 2), and as
///   z -> -inf these reach y(theta) as b(theta) . [0; A_22^-1 q_2..7] (A_22 the implicit
///   stages' block), which the extension is made to annul;
/// - continuous: sum_k W[k-1] = b, so theta = 1 gives the step's end (b meets every condition
///   above, so this follows).
///
/// Each power has seven weights and seven conditions: the extension is unique (the dependent
/// rows of the system, 35 of rank 28, are the continuity ones). Solved once, by SVD.
pub fn stiff_dense_weights() -> &'static [[f64; STAGES]; 4] {
    static WEIGHTS: std::sync::OnceLock<[[f64; STAGES]; 4]> = std::sync::OnceLock::new();
    WEIGHTS.get_or_init(|| {
        let tab = tableau();
        let mut g_inf = [0.0; STAGES];
        g_inf[0] = 1.0;
        for i in 1..STAGES {
            g_inf[i] = -(0..i).map(|j| tab.a[i][j] * g_inf[j]).sum::<f64>() / tab.gamma;
        }
        let c = tab.c;
        let ac2: Vec<f64> = (0..STAGES).map(|i| (0..STAGES).map(|j| tab.a[i][j] * c[j] * c[j]).sum()).collect();
        // [0; A_22^-1 q], by forward substitution (A_22 is lower triangular, gamma on its diagonal).
        let mut defect = [0.0; STAGES];
        for i in 1..STAGES {
            let q = c[i].powi(3) / 6.0 - ac2[i] / 2.0;
            defect[i] = (q - (1..i).map(|j| tab.a[i][j] * defect[j]).sum::<f64>()) / tab.gamma;
        }
        // (functional, order, 1 / gamma(tree)).
        let functionals: [(Vec<f64>, usize, f64); 5] = [
            (vec![1.0; STAGES], 1, 1.0),
            (c.to_vec(), 2, 1.0 / 2.0),
            (c.iter().map(|v| v * v).collect(), 3, 1.0 / 3.0),
            (c.iter().map(|v| v * v * v).collect(), 4, 1.0 / 4.0),
            (ac2, 4, 1.0 / 12.0),
        ];
        let powers = 4;
        let mut rows: Vec<(Vec<f64>, f64)> = Vec::new();
        for k in 1..=powers {
            let at = |w: &[f64]| {
                let mut row = vec![0.0; STAGES * powers];
                row[(k - 1) * STAGES..k * STAGES].copy_from_slice(w);
                row
            };
            for (phi, order, value) in &functionals {
                rows.push((at(phi), if *order == k { *value } else { 0.0 }));
            }
            rows.push((at(&g_inf), 0.0));
            rows.push((at(&defect), 0.0));
        }
        for i in 0..STAGES {
            let mut row = vec![0.0; STAGES * powers];
            for k in 0..powers {
                row[k * STAGES + i] = 1.0;
            }
            rows.push((row, tab.b[i]));
        }
        let m = nalgebra::DMatrix::from_fn(rows.len(), STAGES * powers, |r, col| rows[r].0[col]);
        let rhs = nalgebra::DVector::from_iterator(rows.len(), rows.iter().map(|r| r.1));
        // The conditions are consistent but dependent (rank 28 of 35 rows): singular values
        // below 1e-10 of the largest are those of the dependence, and are dropped.
        let svd = m.svd(true, true);
        let eps = 1e-10 * svd.singular_values.max();
        let x = svd.solve(&rhs, eps).expect("the SVD was computed with U and V");
        let mut w = [[0.0; STAGES]; 4];
        for (k, row) in w.iter_mut().enumerate() {
            for (i, v) in row.iter_mut().enumerate() {
                *v = x[k * STAGES + i];
            }
        }
        w
    })
}

/// Why the step size went down last: reported if it falls below the floor.
#[derive(Clone, Copy)]
enum Shrink {
    ErrorTest,
    Newton,
    Singular,
    NonFinite,
}

/// Integrates over the segments `bounds[0] -> bounds[1] -> ..` (restarting at each inner bound),
/// advancing `y` and writing the samples. Errors carry the time reached.
pub fn integrate(
    sys: &mut AugmentedSystem,
    options: &SolverOptions,
    bounds: &[f64],
    y: &mut [f64],
    out: &mut SampleOutput,
) -> Result<(), (f64, FailureReason)> {
    let len = sys.len();
    let mut st = Stepper::new(sys.n, sys.m, sys.model.sparsity(), sys.model.jacobian_cost(), options);
    let gamma = st.tab.gamma;
    let jumps = sys.model.breakpoints_are_jumps();
    let mut probe = vec![0.0; len];
    let mut f_new = vec![0.0; len];
    let mut scratch = vec![0.0; len];
    let mut sample_coeffs = vec![0.0; 6 * len];
    let stiff_weights = stiff_dense_weights();

    for seg in bounds.windows(2) {
        let (t_start, t_end) = (seg[0], seg[1]);
        let mut t = t_start;
        // A moving breakpoint jumps the sensitivities (`switching`).
        if t_start != bounds[0] && !sys.cross(t, y) {
            return Err((t, FailureReason::NonFinite));
        }
        st.restart();
        if !sys.derivative(t, y, &mut st.k[..len]) {
            return Err((t, FailureReason::NonFinite));
        }
        let mut h = initial_step(sys, t, y, &st.k[..len], 5, t_end - t, options.rtol, options.atol, &mut probe, &mut f_new);
        // A fresh J at every segment start: an input's kink may change f_x.
        if !st.load_jacobian(sys, t, y) {
            return Err((t, FailureReason::NonFinite));
        }
        let mut jac_fresh = true;
        let mut factored_for: Option<f64> = None;
        st.set_scale(y);
        let mut rejected_last = false;
        let mut nonfinite_run = 0;
        let mut shrink = Shrink::ErrorTest;
        let mut segment_start = true;

        while t < t_end {
            if sys.stats.steps + sys.stats.rejected_steps >= options.max_steps {
                return Err((t, FailureReason::TooManySteps(options.max_steps)));
            }
            if too_small(h, t) {
                let reason = match shrink {
                    Shrink::ErrorTest => FailureReason::StepSizeTooSmall { h },
                    Shrink::Newton => FailureReason::NewtonFailure,
                    Shrink::Singular => FailureReason::SingularMatrix,
                    Shrink::NonFinite => FailureReason::NonFinite,
                };
                return Err((t, reason));
            }
            let last = t + 1.01 * h >= t_end;
            if last {
                h = t_end - t;
            }
            // On a stiff step (h |J| > 1) the samples come from the stage extension
            // (`stiff_dense_weights`) rather than the quintic Hermite: the Hermite's end slopes
            // are F(y_new), and in a stiff component F multiplies y_new's admissible error by the
            // stiffness (1e5 1/s for a motor current), which h would carry to the samples far
            // above the tolerance. No step stops at a sample.
            let stiff = !options.interpolate_stiff && h * st.newton.jacobian_norm() > 1.0;
            let t_new = if last { t_end } else { t + h };

            if factored_for != Some(h) {
                sys.stats.factorizations += 1;
                if st.newton.factor(h * gamma).is_err() {
                    // M = I - h gamma J is singular only where 1 / (h gamma) is an eigenvalue
                    // of J; a smaller h moves away from it.
                    factored_for = None;
                    sys.stats.rejected_steps += 1;
                    h *= 0.5;
                    shrink = Shrink::Singular;
                    rejected_last = true;
                    continue;
                }
                factored_for = Some(h);
            }

            st.stage_limit = if last && jumps { t_end.next_down() } else { f64::INFINITY };
            let outcome = st.attempt(sys, t, t_new, h, y);
            let err_norm = match outcome {
                Attempt::Done => st.error_norm(y),
                Attempt::NonFinite => f64::NAN,
                Attempt::Diverged => {
                    sys.stats.rejected_steps += 1;
                    rejected_last = true;
                    if jac_fresh {
                        h *= 0.5;
                        shrink = Shrink::Newton;
                    } else {
                        // A stale J is the first suspect: refresh it and retry the same h.
                        if !st.load_jacobian(sys, t, y) {
                            return Err((t, FailureReason::NonFinite));
                        }
                        jac_fresh = true;
                        factored_for = None;
                    }
                    continue;
                }
            };
            // The last stage's K_7 = (Z_7 - base_7) / (h gamma) is F(t_new, y_new) up to the
            // Newton error (stiffly accurate: Z_7 = y_new): it serves the dense output and is
            // the next step's K_1 (first same as last), one evaluation a step saved.
            let finite = err_norm.is_finite() && all_finite(&st.y_new);
            if finite {
                f_new.copy_from_slice(&st.k[(STAGES - 1) * len..STAGES * len]);
            }
            if !finite {
                sys.stats.rejected_steps += 1;
                nonfinite_run += 1;
                if nonfinite_run > MAX_NONFINITE {
                    return Err((t, FailureReason::NonFinite));
                }
                h *= NONFINITE_SHRINK;
                shrink = Shrink::NonFinite;
                rejected_last = true;
                continue;
            }
            nonfinite_run = 0;
            // Elementary controller with the embedded order 4 (HNW II, IV.8, eq. (8.21)).
            let fac = SAFETY * err_norm.powf(-1.0 / 5.0);
            if err_norm <= 1.0 {
                sys.stats.steps += 1;
                st.dense_coefficients(h, y, &f_new);
                let step = StepRecord { t, t_end: t_new, h, stage_limit: st.stage_limit, segment_start, stage_extension: stiff };
                out.record_stages(step, y, &st.k);
                segment_start = false;
                if stiff {
                    stage_coefficients(stiff_weights, h, y, &st.k, &mut sample_coeffs);
                    out.record_step(t, t_new, h, &sample_coeffs, &st.y_new, &mut scratch);
                } else {
                    out.record_step(t, t_new, h, &st.coeffs, &st.y_new, &mut scratch);
                }
                st.remember_step(t, h, y);
                y.copy_from_slice(&st.y_new);
                st.k[..len].copy_from_slice(&f_new);
                st.set_scale(y);
                t = t_new;
                if last {
                    break;
                }
                let ratio = fac.clamp(MIN_RATIO, if rejected_last { 1.0 } else { MAX_RATIO });
                rejected_last = false;
                shrink = Shrink::ErrorTest;
                if st.theta_max > THETA_REFRESH {
                    if !st.load_jacobian(sys, t, y) {
                        return Err((t, FailureReason::NonFinite));
                    }
                    jac_fresh = true;
                    factored_for = None;
                    h *= ratio;
                } else {
                    jac_fresh = false;
                    if !(KEEP_H_LOW..=KEEP_H_HIGH).contains(&ratio) {
                        h *= ratio;
                    }
                }
            } else {
                sys.stats.rejected_steps += 1;
                h *= fac.max(MIN_RATIO);
                shrink = Shrink::ErrorTest;
                rejected_last = true;
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ode::rooted_trees::{check_continuous_weights, check_order_conditions};

    fn a_rows(tab: &Tableau) -> Vec<Vec<f64>> {
        tab.a.iter().map(|r| r.to_vec()).collect()
    }

    /// Order conditions by rooted trees (HNW I, II.2): all 17 trees of order <= 5 for b, all 8
    /// of order <= 4 for d. The rationals satisfy them exactly (checked once in rational
    /// arithmetic); in f64 the residuals are roundoff of sums of terms up to ~10 in size, so
    /// 1e-13.
    #[test]
    fn weights_satisfy_the_order_conditions() {
        let tab = tableau();
        let a = a_rows(&tab);
        assert!(check_order_conditions(&a, &tab.b, 5) < 1e-13);
        assert!(check_order_conditions(&a, &tab.d, 4) < 1e-13);
        // The embedded method is of order exactly 4, so the estimate does not vanish.
        assert!(check_order_conditions(&a, &tab.d, 5) > 1e-4);
    }

    #[test]
    fn structure_is_esdirk_stiffly_accurate_with_stage_order_two() {
        let tab = tableau();
        for i in 0..STAGES {
            assert!((tab.a[i].iter().sum::<f64>() - tab.c[i]).abs() < 1e-15, "row sum {i}");
            for j in i + 1..STAGES {
                assert_eq!(tab.a[i][j], 0.0);
            }
            if i > 0 {
                assert_eq!(tab.a[i][i], tab.gamma);
            }
            // Stage order 2: sum_j a_ij c_j = c_i^2 / 2.
            let ac: f64 = (0..STAGES).map(|j| tab.a[i][j] * tab.c[j]).sum();
            assert!((ac - tab.c[i] * tab.c[i] / 2.0).abs() < 1e-14, "stage order, row {i}");
        }
        assert_eq!(tab.a[0], [0.0; STAGES]);
        assert_eq!(tab.a[STAGES - 1], tab.b);
        assert_eq!(tab.c[STAGES - 1], 1.0);
    }

    /// R(z) = 1 + z b^T (I - z A)^-1 1, by forward substitution (A is lower triangular).
    fn stability_function(tab: &Tableau, z: nalgebra::Complex<f64>) -> nalgebra::Complex<f64> {
        use nalgebra::Complex;
        let one = Complex::new(1.0, 0.0);
        let mut g = [Complex::new(0.0, 0.0); STAGES];
        for i in 0..STAGES {
            let mut s = one;
            for j in 0..i {
                s += z * tab.a[i][j] * g[j];
            }
            g[i] = s / (one - z * tab.a[i][i]);
        }
        one + z * (0..STAGES).map(|i| g[i] * tab.b[i]).sum::<Complex<f64>>()
    }

    /// L-stability: |R(z)| <= 1 on the imaginary axis and in the left half-plane (A-stability,
    /// sampled), and R(z) -> 0 as z -> -inf. For a stiffly accurate method R(z) = O(1/z) at
    /// infinity, so |R(-1e8)| should be about 1e-8 times a constant of order one.
    #[test]
    fn method_is_l_stable() {
        use nalgebra::Complex;
        let tab = tableau();
        for k in 0..=400 {
            let y = 10f64.powf(-3.0 + 9.0 * k as f64 / 400.0);
            let r = stability_function(&tab, Complex::new(0.0, y)).norm();
            // 1e-12: roundoff of a product of terms of size one.
            assert!(r <= 1.0 + 1e-12, "|R(i {y})| = {r}");
            for x in [-1e-2, -1.0, -10.0, -1e3] {
                assert!(stability_function(&tab, Complex::new(x, y)).norm() <= 1.0 + 1e-12);
            }
        }
        for x in [-1e6, -1e8] {
            let r = stability_function(&tab, Complex::new(x, 0.0)).norm();
            assert!(r < 1e3 / x.abs(), "|R({x})| = {r}");
        }
    }

    /// R(theta, z) of the stage extension: y(theta) for y' = lambda y from y0 = 1, z = h lambda.
    fn extension_stability(tab: &Tableau, theta: f64, z: f64) -> f64 {
        let mut g = [0.0; STAGES];
        for i in 0..STAGES {
            let s: f64 = 1.0 + z * (0..i).map(|j| tab.a[i][j] * g[j]).sum::<f64>();
            g[i] = s / (1.0 - z * tab.a[i][i]);
        }
        let w = stiff_dense_weights();
        let b_theta: Vec<f64> = (0..STAGES).map(|i| (0..4).map(|k| theta.powi(k as i32 + 1) * w[k][i]).sum()).collect();
        1.0 + z * (0..STAGES).map(|i| b_theta[i] * g[i]).sum::<f64>()
    }

    /// The stage extension of stiff steps: order 4 at every theta by every rooted tree of order
    /// <= 4 (all eight, the ones its derivation left to stage order 2 included), the step's end
    /// at theta = 1, and bounded in the stiff limit (|R(theta, z)| <= 1 from z = -10 to -1e10,
    /// where the unconstrained extension grows like |z|). Residuals are rounding of an SVD
    /// solve with weights up to ~30: 1e-12.
    #[test]
    fn stiff_extension_has_order_four_and_stays_bounded_when_stiff() {
        let tab = tableau();
        let w = stiff_dense_weights();
        assert!(check_continuous_weights(&a_rows(&tab), w, 4) < 1e-12, "{}", check_continuous_weights(&a_rows(&tab), w, 4));
        // And not of order 5: its conditions fix it at order 4.
        assert!(check_continuous_weights(&a_rows(&tab), w, 5) > 1e-6);
        for i in 0..STAGES {
            let total: f64 = w.iter().map(|r| r[i]).sum();
            assert!((total - tab.b[i]).abs() < 1e-12, "stage {i}: {total} vs {}", tab.b[i]);
        }
        for theta in (1..=20).map(|k| k as f64 / 20.0) {
            for z in [-10.0, -1e2, -1e4, -1e6, -1e10] {
                let r = extension_stability(&tab, theta, z);
                assert!(r.abs() <= 1.0, "R({theta}, {z}) = {r}");
            }
        }
    }

    /// Its error against the closed form e^(theta z) of y' = lambda y, one step from the exact
    /// start: an extension of order 4 errs by O(z^5), so halving z divides the error by 32 (the
    /// observed exponent within 0.2 of 5 at z = -0.1 and -0.05, the O(z^6) term shifting it by
    /// about |z| / ln 2 times a ratio of its coefficients of order one).
    #[test]
    fn stiff_extension_error_has_order_five_locally() {
        let tab = tableau();
        for theta in [0.3, 0.5, 0.8] {
            let error = |z: f64| (extension_stability(&tab, theta, z) - (theta * z).exp()).abs();
            let (e1, e2) = (error(-0.1), error(-0.05));
            let order = (e1 / e2).log2();
            println!("theta {theta}: error {e1:.2e} at z = -0.1, {e2:.2e} at -0.05, exponent {order:.2}");
            assert!((order - 5.0).abs() < 0.2, "theta {theta}: exponent {order}");
        }
    }
}
