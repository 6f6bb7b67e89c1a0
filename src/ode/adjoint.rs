//! The discrete adjoint: the exact gradient of a function of the sampled outputs, as computed
//! by the integrator, with respect to the parameters and the initial state, for the cost of one
//! backward sweep whatever the number of parameters.
//!
//! Why discrete rather than continuous. A continuous adjoint integrates `lambda' = -f_x^T
//! lambda` backwards with error control of its own; its gradient differs from the derivative of
//! the objective actually computed by the integration error, so an optimiser that checks its
//! line search against the computed objective may see a gradient that does not match it. The
//! discrete adjoint differentiates the computed objective itself (the step sizes held fixed, as
//! forward sensitivities hold them): it agrees with finite differences of the same integration
//! and needs no backward error control. It also costs less here: the backward sweep walks the
//! forward's accepted steps, so it takes as many steps as the forward solve (a one-step method
//! carries its step size through the sample times, where CVODES restarts its backward
//! integration at every jump of the adjoint), and the residual at a sample enters as a jump of
//! the adjoint state that costs nothing extra. Breakpoints (an input's kink, a zero-order
//! hold's jump) need no care on the way back: the forward restarted there, with a fresh
//! K_1 = f(t_b, y_b), and the sweep differentiates exactly that evaluation.
//!
//! The recursion (Hairer, Norsett & Wanner, "Solving ODEs I", section II.14 for internal
//! differentiation; Hager, "Runge-Kutta methods in optimal control and the transformed adjoint
//! system", Numer. Math. 87, 2000, for the transposed stage recursion). A step from y of size h
//! has stages `Z_i = y + h sum_j a_ij K_j`, `K_i = f(t_i, Z_i, p)` (a_ii = gamma for the
//! implicit stages of esdirk5, 0 for dopri5), `y_new = Z_7` (both methods: dopri5's 7th stage is
//! the new point, esdirk5 is stiffly accurate). Given the adjoints `Zbar_i` (only `Zbar_7`, from
//! the later steps and samples) and `Kbar_i` (from the samples' interpolants and from the next
//! step, whose K_1 is this step's K_7), the stages are undone from the last to the second:
//!
//!     W_i     = Zbar_i + f_x(Z_i)^T Kbar_i
//!     bbar_i  = (I - h a_ii f_x(Z_i)^T)^-1 W_i           (bbar_i = W_i for an explicit stage)
//!     pbar   += f_p(Z_i)^T (h a_ii bbar_i + Kbar_i)
//!     ybar   += bbar_i,   Kbar_j += h a_ij bbar_i  (j < i)
//!
//! The transposed stage matrix uses the exact Jacobian at the stage, so the solve is exact (the
//! forward's Newton converged to that stage equation; its frozen Jacobian only sped it up). A
//! sample inside a step is a fixed linear combination of the step's quantities (dopri5's
//! continuous extension of the stages, esdirk5's Hermite interpolant of y and f at the step ends
//! and the previous step's start), so its adjoint is spread over those quantities with the same
//! weights. The residuals' own derivative `mu_k = dPhi/dy(t_k)` enters through
//! `Model::outputs_vjp` as `h_x^T mu_k` into the sampled state and `h_p^T mu_k` into pbar.
//!
//! Checkpoints: every accepted step is one, holding its start y and its seven stage derivatives
//! (8 n numbers); the stages are rebuilt from them on the way back, so nothing is integrated
//! twice. Memory is 8 n (steps) numbers: linear in the number of states and in the number of
//! steps (which grows with the span and the tolerance), and independent of the number of
//! parameters. The nozzle with 200 states takes about 300 steps at rtol 1e-8: 3.8 MB.

use super::dopri5;
use super::esdirk5;
use super::linear_solver::NewtonMatrix;
use super::{FailureReason, IntegrationError, Method, Stats};
use crate::model::Model;

const STAGES: usize = 7;

/// Where a sample's value came from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SampleAt {
    /// The initial value (a sample at t0, or nothing was integrated).
    Initial,
    /// The end point of the step recorded last.
    End,
    /// The interpolant of the step recorded last at theta = (t_k - t) / h.
    Inside { theta: f64 },
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct StepRecord {
    t: f64,
    /// The step's end (t + h, or the segment end it was clipped to exactly).
    t_end: f64,
    h: f64,
    /// No stage was evaluated after this time (`Model::breakpoints_are_jumps`: the last step of
    /// a segment evaluates its end stages just below a jump).
    stage_limit: f64,
    /// The first step of a segment: its K_1 was evaluated afresh, not carried from the
    /// previous step's last stage, and its interpolant has no previous step.
    segment_start: bool,
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct SampleRecord {
    sample: usize,
    /// The step the sample was written in (None: the initial value).
    step: Option<usize>,
    at: SampleAt,
}

/// The forward solution as the adjoint sweep needs it: every accepted step's start and stages,
/// and where every sample came from. Filled by the integrators while they run.
#[derive(Debug, Clone, PartialEq)]
pub struct Tape {
    method: Method,
    n: usize,
    steps: Vec<StepRecord>,
    /// Per step, 8 blocks of n: y, then K_1 .. K_7.
    values: Vec<f64>,
    samples: Vec<SampleRecord>,
}

impl Tape {
    pub fn new(method: Method, n: usize) -> Tape {
        Tape { method, n, steps: Vec::new(), values: Vec::new(), samples: Vec::new() }
    }

    #[allow(clippy::too_many_arguments)]
    pub(super) fn push_step(&mut self, t: f64, t_end: f64, h: f64, stage_limit: f64, segment_start: bool, y: &[f64], k: &[f64]) {
        let n = self.n;
        self.steps.push(StepRecord { t, t_end, h, stage_limit, segment_start });
        self.values.extend_from_slice(&y[..n]);
        self.values.extend_from_slice(&k[..STAGES * n]);
    }

    pub(super) fn push_sample(&mut self, sample: usize, at: SampleAt) {
        let step = match at {
            SampleAt::Initial => None,
            _ => self.steps.len().checked_sub(1),
        };
        let at = if step.is_none() { SampleAt::Initial } else { at };
        self.samples.push(SampleRecord { sample, step, at });
    }

    /// Accepted steps recorded.
    pub fn steps(&self) -> usize {
        self.steps.len()
    }

    /// Numbers held, the memory of the checkpoints (8 bytes each).
    pub fn stored_values(&self) -> usize {
        self.values.len()
    }

    fn y(&self, s: usize) -> &[f64] {
        let n = self.n;
        &self.values[s * 8 * n..s * 8 * n + n]
    }

    fn k(&self, s: usize) -> &[f64] {
        let n = self.n;
        &self.values[s * 8 * n + n..(s + 1) * 8 * n]
    }
}

/// The gradient of `sum_k mu_k . y(t_k)` (outputs y) with respect to the initial state and the
/// model parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct AdjointGradient {
    /// d/dx0 (n_states values).
    pub x0: Vec<f64>,
    /// d/dp (n_parameters values).
    pub p: Vec<f64>,
    /// Work of the backward sweep: `steps` is the steps walked back, `jvp_evals` the transposed
    /// products, `jac_evals` and `factorizations` the stage Jacobians and their LU.
    pub stats: Stats,
}

/// The method's coefficients as the sweep needs them.
struct Coefficients {
    a: [[f64; STAGES]; STAGES],
    c: [f64; STAGES],
    implicit: bool,
}

impl Coefficients {
    fn of(method: Method) -> Coefficients {
        match method {
            Method::Dopri5 => Coefficients { a: dopri5::A, c: dopri5::C, implicit: false },
            Method::Esdirk5 => {
                let tab = esdirk5::tableau();
                Coefficients { a: tab.a, c: tab.c, implicit: true }
            }
        }
    }
}

/// The adjoint sweep over `tape` (recorded by a plain forward solve of `model` at `p`, no
/// sensitivities): `mu` holds, per sample time, the derivative of the objective with respect to
/// every output (n_outputs values, states first), `states` the sampled states of the same solve.
pub fn gradient(tape: &Tape, model: &dyn Model, p: &[f64], t_out: &[f64], states: &[f64], mu: &[f64]) -> Result<AdjointGradient, IntegrationError> {
    let n = tape.n;
    let np = p.len();
    let n_out = model.info().n_outputs();
    let coef = Coefficients::of(tape.method);
    let mut stats = Stats::default();
    let mut pbar = vec![0.0; np];
    let mut x0bar = vec![0.0; n];

    // The samples' adjoints in the states: h_x^T mu_k (and h_p^T mu_k into pbar).
    let mut sample_bar = vec![0.0; t_out.len() * n];
    for (k, &t) in t_out.iter().enumerate() {
        let m = &mu[k * n_out..(k + 1) * n_out];
        if m.iter().any(|&v| v != 0.0) {
            model.outputs_vjp(t, &states[k * n..(k + 1) * n], p, m, &mut sample_bar[k * n..(k + 1) * n], &mut pbar);
        }
    }

    let dopri_weights = dopri5::dense_weights();
    let mut ybar = vec![0.0; n]; // adjoint of the current step's end point
    let mut ystart = vec![0.0; n]; // adjoint of the current step's start point
    let mut kbar = vec![0.0; STAGES * n];
    // Contributions to the previous step's start and K_1 from the current step's quintic
    // interpolant, and to its K_7 from the current step's K_1 (first same as last).
    let mut pending_y = vec![0.0; n];
    let mut pending_k1 = vec![0.0; n];
    let mut carried_k7 = vec![0.0; n];
    let mut z = vec![0.0; n];
    let mut w = vec![0.0; n];
    let mut lam = vec![0.0; n];
    let mut transposed = coef.implicit.then(|| NewtonMatrix::new(n, model.sparsity().transposed()));
    // The (h gamma, J^T) of the factorisation held by `transposed`.
    let mut factored: Option<(f64, Vec<f64>)> = None;
    let mut next_sample = tape.samples.len();
    let fail = |t: f64, reason: FailureReason, stats: Stats| IntegrationError { t, reason, stats };

    for s in (0..tape.steps.len()).rev() {
        let step = tape.steps[s];
        let (y, k) = (tape.y(s), tape.k(s));
        let h = step.h;
        kbar.iter_mut().for_each(|v| *v = 0.0);
        kbar[..n].copy_from_slice(&pending_k1);
        for (a, b) in kbar[(STAGES - 1) * n..].iter_mut().zip(&carried_k7) {
            *a += b;
        }
        ystart.copy_from_slice(&pending_y);
        pending_y.iter_mut().for_each(|v| *v = 0.0);
        pending_k1.iter_mut().for_each(|v| *v = 0.0);

        // The samples written in this step, spread over the quantities their values combine.
        while next_sample > 0 && tape.samples[next_sample - 1].step == Some(s) {
            next_sample -= 1;
            let rec = tape.samples[next_sample];
            let g = &sample_bar[rec.sample * n..(rec.sample + 1) * n];
            match rec.at {
                SampleAt::Initial => {}
                SampleAt::End => add(&mut ybar, 1.0, g),
                SampleAt::Inside { theta } => match tape.method {
                    // y(theta) = y + h sum_k theta^k sum_i P[k-1][i] K_i.
                    Method::Dopri5 => {
                        add(&mut ystart, 1.0, g);
                        for i in 0..STAGES {
                            let mut weight = 0.0;
                            let mut power = 1.0;
                            for row in &dopri_weights {
                                power *= theta;
                                weight += power * row[i];
                            }
                            if weight != 0.0 {
                                add(&mut kbar[i * n..(i + 1) * n], h * weight, g);
                            }
                        }
                    }
                    Method::Esdirk5 => {
                        let h_prev = (!step.segment_start && s > 0).then(|| tape.steps[s - 1].h);
                        let wts = hermite_weights(theta, esdirk5::quintic_ratio(h_prev, h));
                        add(&mut ystart, wts.y0, g);
                        add(&mut kbar[..n], h * wts.f0, g);
                        add(&mut ybar, wts.y1, g);
                        add(&mut kbar[(STAGES - 1) * n..], h * wts.f1, g);
                        if wts.y_prev != 0.0 || wts.f_prev != 0.0 {
                            add(&mut pending_y, wts.y_prev, g);
                            add(&mut pending_k1, h * wts.f_prev, g);
                        }
                    }
                },
            }
        }

        // The stages, last to second.
        for i in (1..STAGES).rev() {
            // The stage times of the forward step, clamped as it clamped them.
            let ti = if i == STAGES - 1 { step.t_end } else { step.t + coef.c[i] * h };
            let ti = ti.min(step.stage_limit);
            z.copy_from_slice(y);
            for j in 0..=i {
                let a = h * coef.a[i][j];
                if a != 0.0 {
                    add(&mut z, a, &k[j * n..(j + 1) * n]);
                }
            }
            w.iter_mut().for_each(|v| *v = 0.0);
            if i == STAGES - 1 {
                w.copy_from_slice(&ybar);
            }
            let kb = &kbar[i * n..(i + 1) * n];
            let hg = h * coef.a[i][i];
            match transposed.as_mut() {
                Some(matrix) if hg != 0.0 => {
                    // W = Zbar + J^T Kbar, then (I - h gamma J^T) bbar = W; pbar from
                    // f_p^T (h gamma bbar + Kbar).
                    stats.jac_evals += 1;
                    if !matrix.load_transposed_jacobian(model, ti, &z, p) {
                        return Err(fail(ti, FailureReason::NonFinite, stats));
                    }
                    matrix.jacobian_product(kb, &mut lam);
                    add(&mut w, 1.0, &lam);
                    // A model linear in x has the same J at every stage: its factorisation for
                    // the same h gamma is the one already made.
                    if factored.as_ref().is_none_or(|(h0, j0)| *h0 != hg || j0.as_slice() != matrix.jacobian_entries()) {
                        stats.factorizations += 1;
                        if matrix.factor(hg).is_err() {
                            return Err(fail(ti, FailureReason::SingularMatrix, stats));
                        }
                        factored = Some((hg, matrix.jacobian_entries().to_vec()));
                    }
                    matrix.solve(&mut w);
                    for ((l, &wv), &kv) in lam.iter_mut().zip(&w).zip(kb) {
                        *l = hg * wv + kv;
                    }
                    model.rhs_vjp(ti, &z, p, &lam, &mut [], &mut pbar);
                }
                _ => {
                    model.rhs_vjp(ti, &z, p, kb, &mut w, &mut pbar);
                }
            }
            stats.jvp_evals += 1;
            if !w.iter().all(|v| v.is_finite()) {
                return Err(fail(ti, FailureReason::NonFinite, stats));
            }
            add(&mut ystart, 1.0, &w);
            for j in 0..i {
                let a = h * coef.a[i][j];
                if a != 0.0 {
                    add(&mut kbar[j * n..(j + 1) * n], a, &w);
                }
            }
        }

        // K_1: evaluated afresh at a segment start, else the previous step's K_7.
        if step.segment_start {
            model.rhs_vjp(step.t, y, p, &kbar[..n], &mut ystart, &mut pbar);
            stats.jvp_evals += 1;
            carried_k7.iter_mut().for_each(|v| *v = 0.0);
        } else {
            carried_k7.copy_from_slice(&kbar[..n]);
        }
        std::mem::swap(&mut ybar, &mut ystart);
        stats.steps += 1;
    }
    // Whatever reached the first point, and the samples at t0.
    add(&mut x0bar, 1.0, &ybar);
    for rec in tape.samples.iter().filter(|r| r.step.is_none()) {
        add(&mut x0bar, 1.0, &sample_bar[rec.sample * n..(rec.sample + 1) * n]);
    }
    if !x0bar.iter().chain(&pbar).all(|v| v.is_finite()) {
        return Err(fail(t_out.first().copied().unwrap_or(0.0), FailureReason::NonFinite, stats));
    }
    Ok(AdjointGradient { x0: x0bar, p: pbar, stats })
}

/// `a += c b`.
fn add(a: &mut [f64], c: f64, b: &[f64]) {
    for (x, y) in a.iter_mut().zip(b) {
        *x += c * y;
    }
}

/// esdirk5's interpolant at theta as weights on y0, h f0, y1, h f1, y_prev, h f_prev (see
/// `esdirk5::Stepper::dense_coefficients`): P = y0 + theta h f0 + sum_k a_k theta^k with
/// a = G (r1, r2, r3, r4), r1 = y1 - y0 - h f0, r2 = h f1 - h f0, r3 = y_prev - y0 + r h f0,
/// r4 = h f_prev - h f0; the cubic has a2 = 3 r1 - r2, a3 = r2 - 2 r1.
struct HermiteWeights {
    y0: f64,
    f0: f64,
    y1: f64,
    f1: f64,
    y_prev: f64,
    f_prev: f64,
}

fn hermite_weights(theta: f64, quintic: Option<f64>) -> HermiteWeights {
    // omega_j = dP/dr_j.
    let (omega, r) = match quintic {
        Some(r) => {
            let (g, _) = esdirk5::hermite_quintic_inverse(r);
            let mut omega = [0.0; 4];
            for (kk, row) in g.iter().enumerate() {
                let power = theta.powi(kk as i32 + 2);
                for (o, gv) in omega.iter_mut().zip(row) {
                    *o += gv * power;
                }
            }
            (omega, r)
        }
        None => {
            let (t2, t3) = (theta * theta, theta * theta * theta);
            ([3.0 * t2 - 2.0 * t3, t3 - t2, 0.0, 0.0], 0.0)
        }
    };
    HermiteWeights {
        y0: 1.0 - omega[0] - omega[2],
        f0: theta - omega[0] - omega[1] + r * omega[2] - omega[3],
        y1: omega[0],
        f1: omega[1],
        y_prev: omega[2],
        f_prev: omega[3],
    }
}
