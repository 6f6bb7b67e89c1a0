//! The bounded, linearly constrained Levenberg-Marquardt step: a convex QP solved by clarabel.
//!
//! In the optimiser's scale theta the step d solves
//!
//!     min |J d + r|^2 + lambda |D d|^2   s.t.  lower <= theta + d <= upper,
//!                                              c_k(theta) + grad c_k(theta) . d >= 0,
//!
//! with c_k(theta) = a_k . p(theta) - b_k the linear inequalities a_k . p >= b_k of natural units,
//! exact in theta for lin parameters and linearised for log parameters; a log parameter's step is
//! also limited to one decade either way (`LOG_STEP_LIMIT`). In clarabel's form
//! (min x'Px/2 + q'x s.t. A x + s = b, s >= 0) P = J'J + lambda D^2 and q = J'r (half the
//! objective, same minimiser). Where the caller knows second-order terms Gauss-Newton leaves out
//! (S, symmetric), the model is |J d + r|^2 + d'S d and P = J'J + S + lambda D^2; the step is
//! refused when that is not positive definite, which a larger lambda mends.
//!
//! Iterates stay feasible: bounds exactly (clamped), constraints to 1e-9. An interior-point
//! solution sits a little inside the active constraints (DEPENDENCIES.md: about 6e-7 even with the
//! tolerances at 1e-12), so it is polished by solving the equality-constrained problem on the
//! active set clarabel identified, and a ratio test along d removes any remaining violation. For a
//! log parameter with a negative coefficient, a_j 10^theta_j is concave in theta and the
//! linearisation can overshoot; the true constraint is checked after the step, and the trial point
//! is projected back onto the feasible set (second-order correction) or, failing that, the step
//! shortened by bisection (positive coefficients give convex terms whose linearisation
//! underestimates, so those never overshoot).

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus,
};
use nalgebra::{DMatrix, DVector};

use super::scale::{self, Scale};
use super::LinearInequality;

/// Why a bounded step or a projection could not be computed.
#[derive(Debug, Clone, thiserror::Error)]
#[error("bounded step: {0}")]
pub struct BoundedStepError(pub String);

/// The feasible set in the optimiser's scale: a box on theta and linear inequalities on p(theta).
#[derive(Debug, Clone)]
pub struct FeasibleSet {
    pub lower: DVector<f64>,
    pub upper: DVector<f64>,
    pub scales: Vec<Scale>,
    /// Rows a_k of a_k . p >= b_k.
    coefficients: Vec<DVector<f64>>,
    bounds: Vec<f64>,
}

/// The most a log10 parameter moves in one step, in decades. The linearisation of 10^theta is
/// already off by a factor 3 one decade away (10 against 1 + ln 10), so a longer step is a
/// guess; and a parameter the residuals hardly see (a tiny Jacobian column, hence a tiny
/// scaling D) would otherwise cross its whole box (ten decades for a PEtab rate) in one step
/// into a region where the model saturates and its sensitivities vanish, from which the start
/// never returns (measured in `levenberg_marquardt`'s documentation).
const LOG_STEP_LIMIT: f64 = 1.0;

/// A constraint counts as violated when below -VIOLATION_TOLERANCE times its magnitude
/// (max(1, |b|, sum |a_j p_j|)): rounding of the sum is a few ulps of that magnitude, far inside
/// the 1e-9 the iterates must respect.
const VIOLATION_TOLERANCE: f64 = 1e-12;

impl FeasibleSet {
    pub fn new(
        lower: DVector<f64>,
        upper: DVector<f64>,
        scales: Vec<Scale>,
        constraints: &[LinearInequality],
    ) -> Self {
        FeasibleSet {
            lower,
            upper,
            scales,
            coefficients: constraints
                .iter()
                .map(|c| DVector::from_column_slice(&c.coefficients))
                .collect(),
            bounds: constraints.iter().map(|c| c.lower_bound).collect(),
        }
    }

    pub fn dim(&self) -> usize {
        self.lower.len()
    }

    pub fn n_constraints(&self) -> usize {
        self.bounds.len()
    }

    /// a_k . p(theta) for every constraint (the left-hand sides).
    pub fn constraint_lhs(&self, theta: &DVector<f64>) -> Vec<f64> {
        let p = DVector::from_vec(scale::to_natural(&self.scales, theta.as_slice()));
        self.coefficients.iter().map(|a| a.dot(&p)).collect()
    }

    /// c_k(theta) = a_k . p(theta) - b_k, and the magnitude each is rounded against.
    fn slack(&self, theta: &DVector<f64>) -> (Vec<f64>, Vec<f64>) {
        let p = scale::to_natural(&self.scales, theta.as_slice());
        self.coefficients
            .iter()
            .zip(&self.bounds)
            .map(|(a, &b)| {
                let lhs = a.dot(&DVector::from_column_slice(&p));
                let size = a.iter().zip(&p).map(|(x, y)| (x * y).abs()).sum::<f64>();
                (lhs - b, size.max(b.abs()).max(1.0))
            })
            .unzip()
    }

    /// c(theta) and its Jacobian G (rows grad c_k in theta): the linearisation c + G d >= 0.
    fn linearisation(&self, theta: &DVector<f64>) -> (DVector<f64>, DMatrix<f64>) {
        let (c, _) = self.slack(theta);
        let dp = scale::derivatives(&self.scales, theta.as_slice());
        let n = self.dim();
        let g = DMatrix::from_fn(self.n_constraints(), n, |k, j| {
            self.coefficients[k][j] * dp[j]
        });
        (DVector::from_vec(c), g)
    }

    /// True when theta is inside the box and every constraint holds (to rounding).
    pub fn contains(&self, theta: &DVector<f64>) -> bool {
        let in_box = theta
            .iter()
            .zip(self.lower.iter().zip(self.upper.iter()))
            .all(|(t, (l, u))| t >= l && t <= u);
        in_box && self.violation(theta) <= 0.0
    }

    /// Largest violation of a constraint beyond its rounding allowance (<= 0 when all hold).
    fn violation(&self, theta: &DVector<f64>) -> f64 {
        let (c, size) = self.slack(theta);
        c.iter()
            .zip(&size)
            .map(|(v, s)| -v - VIOLATION_TOLERANCE * s)
            .fold(f64::NEG_INFINITY, f64::max)
    }

    fn clamp(&self, theta: &DVector<f64>) -> DVector<f64> {
        DVector::from_fn(self.dim(), |j, _| {
            theta[j].clamp(self.lower[j], self.upper[j])
        })
    }

    /// The box of the step d from theta: the bounds, and for a log parameter at most
    /// `LOG_STEP_LIMIT` decades either way.
    fn step_box(&self, theta: &DVector<f64>) -> (DVector<f64>, DVector<f64>) {
        let limit = |k: usize| match self.scales[k] {
            Scale::Log10 => LOG_STEP_LIMIT,
            Scale::Lin => f64::INFINITY,
        };
        let lo = DVector::from_fn(self.dim(), |k, _| (self.lower[k] - theta[k]).max(-limit(k)));
        let hi = DVector::from_fn(self.dim(), |k, _| (self.upper[k] - theta[k]).min(limit(k)));
        (lo, hi)
    }

    /// True when the step from theta to next moved a log parameter the full `LOG_STEP_LIMIT`:
    /// the step was cut short there, so its model wanted to go farther.
    pub fn at_step_limit(&self, theta: &DVector<f64>, next: &DVector<f64>) -> bool {
        (0..self.dim()).any(|k| {
            self.scales[k] == Scale::Log10 && (next[k] - theta[k]).abs() >= LOG_STEP_LIMIT * (1.0 - 1e-9)
        })
    }

    /// The LM step from a feasible theta for the (already weighted) Jacobian `j`, residuals `r`,
    /// the second-order term `second_order` added to J'J (see the module documentation),
    /// scaling `d_scale` (Moré's D) and damping `lambda`; returns the new, feasible iterate.
    pub fn step(
        &self,
        theta: &DVector<f64>,
        j: &DMatrix<f64>,
        r: &DVector<f64>,
        second_order: Option<&DMatrix<f64>>,
        d_scale: &DVector<f64>,
        lambda: f64,
    ) -> Result<DVector<f64>, BoundedStepError> {
        let mut h = j.tr_mul(j);
        if let Some(s) = second_order {
            h += s;
        }
        for k in 0..self.dim() {
            h[(k, k)] += lambda * d_scale[k] * d_scale[k];
        }
        let g = j.tr_mul(r);
        let free = h
            .clone()
            .cholesky()
            .ok_or_else(|| {
                BoundedStepError("damped normal matrix is not positive definite".into())
            })?
            .solve(&(-&g));
        let (c, gc) = self.linearisation(theta);
        let (lo, hi) = self.step_box(theta);
        let inside = free
            .iter()
            .enumerate()
            .all(|(k, &v)| v >= lo[k] && v <= hi[k])
            && (&c + &gc * &free).iter().all(|&v| v >= 0.0);
        // The QP is convex: when its unconstrained minimiser is feasible it is the QP's solution,
        // and clarabel is not needed.
        let d = if inside {
            free
        } else {
            solve_qp(&h, &g, &lo, &hi, &gc, &c)?
        };
        Ok(self.keep_feasible(theta, &d, &c, &gc))
    }

    /// theta + t d for the largest t in [0, 1] that keeps the linearised constraints, the box and
    /// the true constraints (the last by bisection, for overshooting log linearisations).
    fn keep_feasible(
        &self,
        theta: &DVector<f64>,
        d: &DVector<f64>,
        c: &DVector<f64>,
        gc: &DMatrix<f64>,
    ) -> DVector<f64> {
        let gd = gc * d;
        let mut t: f64 = 1.0;
        for k in 0..c.len() {
            if gd[k] < 0.0 && c[k] + gd[k] < 0.0 {
                t = t.min(c[k].max(0.0) / -gd[k]);
            }
        }
        let candidate = self.clamp(&(theta + d * t));
        let allowed = self.violation(theta).max(0.0);
        if self.violation(&candidate) <= allowed {
            return candidate;
        }
        // The linearisation overshot (a log parameter with a negative coefficient). Along an
        // active constraint every tangent step overshoots at second order, so shortening alone
        // would stall on it: first restore feasibility by projecting the trial point back onto
        // the set (a second-order correction, Nocedal & Wright 2006, sec. 18.3), and shorten only
        // when that fails.
        if let Ok(restored) = self.project(&candidate) {
            if self.violation(&restored) <= allowed {
                return restored;
            }
        }
        let (mut good, mut bad) = (0.0, t);
        for _ in 0..60 {
            let mid = 0.5 * (good + bad);
            if self.violation(&self.clamp(&(theta + d * mid))) <= allowed {
                good = mid;
            } else {
                bad = mid;
            }
        }
        self.clamp(&(theta + d * good))
    }

    /// The point of the feasible set nearest to `start` in the optimiser's scale (a QP for lin
    /// parameters; for log parameters a short sequence of QPs on the re-linearised constraints).
    pub fn project(&self, start: &DVector<f64>) -> Result<DVector<f64>, BoundedStepError> {
        let target = self.clamp(start);
        if self.contains(&target) {
            return Ok(target);
        }
        let n = self.dim();
        let h = DMatrix::<f64>::identity(n, n);
        let mut theta = target.clone();
        for _ in 0..50 {
            let (c, gc) = self.linearisation(&theta);
            let g = &theta - &target;
            let d = solve_qp(
                &h,
                &g,
                &(&self.lower - &theta),
                &(&self.upper - &theta),
                &gc,
                &c,
            )?;
            theta = self.clamp(&(&theta + d));
            if self.violation(&theta) <= 0.0 {
                return Ok(theta);
            }
        }
        Err(BoundedStepError(
            "no point satisfies the bounds and the linear constraints together".into(),
        ))
    }
}

/// min d'Hd/2 + g'd  s.t.  lo <= d <= hi,  c + G d >= 0  (H positive definite), by clarabel,
/// then polished on the active set.
fn solve_qp(
    h: &DMatrix<f64>,
    g: &DVector<f64>,
    lo: &DVector<f64>,
    hi: &DVector<f64>,
    gc: &DMatrix<f64>,
    c: &DVector<f64>,
) -> Result<DVector<f64>, BoundedStepError> {
    let n = h.nrows();
    let m = gc.nrows();
    // Rows: d <= hi, -d <= -lo, -G d <= c.
    let mut a = DMatrix::<f64>::zeros(2 * n + m, n);
    let mut b = vec![0.0; 2 * n + m];
    for k in 0..n {
        a[(k, k)] = 1.0;
        b[k] = hi[k];
        a[(n + k, k)] = -1.0;
        b[n + k] = -lo[k];
    }
    for k in 0..m {
        for j in 0..n {
            a[(2 * n + k, j)] = -gc[(k, j)];
        }
        b[2 * n + k] = c[k];
    }
    let p = csc_upper(h);
    let a_csc = csc(&a);
    // DEPENDENCIES.md: the default gap and feasibility tolerances leave an active bound ~3e-5 off.
    let settings = DefaultSettingsBuilder::default()
        .verbose(false)
        .tol_gap_abs(1e-12)
        .tol_gap_rel(1e-12)
        .tol_feas(1e-12)
        .build()
        .map_err(|e| BoundedStepError(format!("clarabel settings: {e:?}")))?;
    let cones = [NonnegativeConeT(2 * n + m)];
    let mut solver = DefaultSolver::new(&p, g.as_slice(), &a_csc, &b, &cones, settings)
        .map_err(|e| BoundedStepError(format!("clarabel setup: {e:?}")))?;
    solver.solve();
    let sol = &solver.solution;
    if matches!(sol.status, SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible) {
        // The problem file's constraints are checked against the bounds when it is read, and
        // named there; met here, the linearised constraints of log parameters left no room.
        return Err(BoundedStepError(
            "no step satisfies the bounds and the (linearised) linear constraints together".into(),
        ));
    }
    if !matches!(
        sol.status,
        SolverStatus::Solved | SolverStatus::AlmostSolved
    ) {
        return Err(BoundedStepError(format!(
            "clarabel status {:?}",
            sol.status
        )));
    }
    let x = DVector::from_column_slice(&sol.x);
    // Complementarity s_i z_i ~ 0: a row is active where its multiplier exceeds its slack.
    let active: Vec<bool> = sol.z.iter().zip(&sol.s).map(|(z, s)| z > s).collect();
    Ok(polish(h, g, lo, hi, gc, c, &active).unwrap_or(x))
}

/// Solves the QP with the active rows as equalities (bounds fixed, constraints tight) by the KKT
/// system; kept only when it satisfies every row, so a wrong active set falls back to clarabel's x.
fn polish(
    h: &DMatrix<f64>,
    g: &DVector<f64>,
    lo: &DVector<f64>,
    hi: &DVector<f64>,
    gc: &DMatrix<f64>,
    c: &DVector<f64>,
    active: &[bool],
) -> Option<DVector<f64>> {
    let n = h.nrows();
    let mut fixed: Vec<Option<f64>> = vec![None; n];
    for k in 0..n {
        if active[k] {
            fixed[k] = Some(hi[k]);
        } else if active[n + k] {
            fixed[k] = Some(lo[k]);
        }
    }
    let free: Vec<usize> = (0..n).filter(|&k| fixed[k].is_none()).collect();
    let rows: Vec<usize> = (0..gc.nrows()).filter(|&k| active[2 * n + k]).collect();
    let mut d = DVector::from_fn(n, |k, _| fixed[k].unwrap_or(0.0));
    let (nf, na) = (free.len(), rows.len());
    if nf > 0 {
        let hd = h * &d;
        let gd = gc * &d;
        let mut kkt = DMatrix::<f64>::zeros(nf + na, nf + na);
        let mut rhs = DVector::<f64>::zeros(nf + na);
        for (a, &i) in free.iter().enumerate() {
            for (b, &j) in free.iter().enumerate() {
                kkt[(a, b)] = h[(i, j)];
            }
            rhs[a] = -g[i] - hd[i];
            for (b, &k) in rows.iter().enumerate() {
                kkt[(a, nf + b)] = -gc[(k, i)];
                kkt[(nf + b, a)] = gc[(k, i)];
            }
        }
        for (b, &k) in rows.iter().enumerate() {
            rhs[nf + b] = -c[k] - gd[k];
        }
        let sol = kkt.lu().solve(&rhs)?;
        for (a, &i) in free.iter().enumerate() {
            d[i] = sol[a];
        }
        let mu = DVector::from_fn(na, |b, _| sol[nf + b]);
        let size = 1.0 + g.amax() + mu.amax();
        // Multipliers of the tight constraints must be >= 0, else the active set was wrong.
        if mu.iter().any(|&v| v < -1e-9 * size) {
            return None;
        }
        // So must those of the fixed bounds: the reduced gradient points out of the box there.
        let mut reduced = h * &d + g;
        for (b, &k) in rows.iter().enumerate() {
            reduced -= gc.row(k).transpose() * mu[b];
        }
        for k in 0..n {
            let wrong_sign = match fixed[k] {
                Some(v) if v == hi[k] => reduced[k] > 1e-9 * size,
                Some(_) => reduced[k] < -1e-9 * size,
                None => false,
            };
            if wrong_sign {
                return None;
            }
        }
    }
    if !d.iter().all(|v| v.is_finite()) {
        return None;
    }
    let box_ok = (0..n).all(|k| {
        d[k] >= lo[k] - 1e-14 * (1.0 + lo[k].abs()) && d[k] <= hi[k] + 1e-14 * (1.0 + hi[k].abs())
    });
    let scale = 1.0 + c.amax();
    let rows_ok = (c + gc * &d).iter().all(|&v| v >= -1e-12 * scale);
    (box_ok && rows_ok).then_some(d)
}

/// Upper triangle of a dense symmetric matrix in CSC form (clarabel reads only that).
fn csc_upper(h: &DMatrix<f64>) -> CscMatrix<f64> {
    let n = h.ncols();
    let (mut colptr, mut rowval, mut nzval) = (vec![0], vec![], vec![]);
    for j in 0..n {
        for i in 0..=j {
            if h[(i, j)] != 0.0 {
                rowval.push(i);
                nzval.push(h[(i, j)]);
            }
        }
        colptr.push(rowval.len());
    }
    CscMatrix::new(n, n, colptr, rowval, nzval)
}

fn csc(a: &DMatrix<f64>) -> CscMatrix<f64> {
    let (m, n) = a.shape();
    let (mut colptr, mut rowval, mut nzval) = (vec![0], vec![], vec![]);
    for j in 0..n {
        for i in 0..m {
            if a[(i, j)] != 0.0 {
                rowval.push(i);
                nzval.push(a[(i, j)]);
            }
        }
        colptr.push(rowval.len());
    }
    CscMatrix::new(m, n, colptr, rowval, nzval)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// min |d - (2, 2)|^2 / 2 s.t. 1 - d1 - d2 >= 0: the projection onto the half-plane, (0.5, 0.5)
    /// by hand. Clarabel alone (tolerances 1e-12) lands 1.3e-13 inside here, more on badly
    /// scaled steps (DEPENDENCIES.md: 6e-7); the active-set polish makes it exact to rounding.
    #[test]
    fn qp_solution_is_polished_onto_the_active_constraint() {
        let h = DMatrix::<f64>::identity(2, 2);
        let g = DVector::from_vec(vec![-2.0, -2.0]);
        let lo = DVector::from_element(2, -10.0);
        let hi = DVector::from_element(2, 10.0);
        let gc = DMatrix::from_row_slice(1, 2, &[-1.0, -1.0]);
        let c = DVector::from_element(1, 1.0);
        let d = solve_qp(&h, &g, &lo, &hi, &gc, &c).unwrap();
        assert!(
            (d[0] - 0.5).abs() < 1e-14 && (d[1] - 0.5).abs() < 1e-14,
            "{d}"
        );
        // A bound instead: min (d - 3)^2 / 2 with d <= 1 gives d = 1.
        let d = solve_qp(
            &DMatrix::identity(1, 1),
            &DVector::from_element(1, -3.0),
            &DVector::from_element(1, -5.0),
            &DVector::from_element(1, 1.0),
            &DMatrix::zeros(0, 1),
            &DVector::zeros(0),
        )
        .unwrap();
        assert!((d[0] - 1.0).abs() < 1e-15);
    }

    fn half_plane(scale1: Scale) -> FeasibleSet {
        let c = LinearInequality {
            coefficients: vec![-1.0, 1.0],
            lower_bound: 0.0,
            label: "p2 >= p1".into(),
        };
        let (lo, hi) = match scale1 {
            Scale::Lin => (0.5, 5.0),
            Scale::Log10 => (0.5f64.log10(), 5f64.log10()),
        };
        FeasibleSet::new(
            DVector::from_vec(vec![lo, 0.0]),
            DVector::from_vec(vec![hi, 5.0]),
            vec![scale1, Scale::Lin],
            &[c],
        )
    }

    /// r = 100 theta_k - 400 for two parameters, one log10 and one lin, from theta = 0 in
    /// [-5, 5]: the Gauss-Newton step (lambda ~ 0) is +4 for both; the log parameter stops one
    /// decade on, the lin one goes all the way.
    #[test]
    fn a_log_parameter_moves_at_most_one_decade_a_step() {
        let f = FeasibleSet::new(
            DVector::from_element(2, -5.0),
            DVector::from_element(2, 5.0),
            vec![Scale::Log10, Scale::Lin],
            &[],
        );
        let theta = DVector::zeros(2);
        let j = DMatrix::from_diagonal_element(2, 2, 100.0);
        let r = DVector::from_element(2, -400.0);
        let next = f.step(&theta, &j, &r, None, &DVector::from_element(2, 100.0), 1e-12).unwrap();
        assert!((next[0] - 1.0).abs() < 1e-9 && (next[1] - 4.0).abs() < 1e-6, "{next}");
    }

    /// (3, 1) projected onto p2 >= p1 in lin: (2, 2). In log10 p1 the nearest point in the
    /// optimiser's scale differs, but it must lie on the constraint to 1e-9.
    #[test]
    fn projection_reaches_the_feasible_set() {
        let f = half_plane(Scale::Lin);
        let p = f.project(&DVector::from_vec(vec![3.0, 1.0])).unwrap();
        assert!(
            (p[0] - 2.0).abs() < 1e-12 && (p[1] - 2.0).abs() < 1e-12,
            "{p}"
        );
        let f = half_plane(Scale::Log10);
        let t = f
            .project(&DVector::from_vec(vec![3f64.log10(), 1.0]))
            .unwrap();
        let lhs = f.constraint_lhs(&t)[0];
        assert!(lhs.abs() <= 1e-9 && f.contains(&t), "lhs {lhs}");
    }

    /// From a point on p2 = p1 with log10 p1, a step along the linearised constraint overshoots at
    /// second order; the returned iterate is feasible anyway.
    #[test]
    fn log_step_along_an_active_constraint_stays_feasible() {
        let f = half_plane(Scale::Log10);
        let theta = DVector::from_vec(vec![3f64.log10(), 3.0]);
        // Residuals pulling towards (1, 1): both want to decrease along the constraint.
        let p1 = 3.0;
        let j = DMatrix::from_row_slice(2, 2, &[p1 * std::f64::consts::LN_10, 0.0, 0.0, 1.0]);
        let r = DVector::from_vec(vec![2.0, 2.0]);
        let next = f
            .step(&theta, &j, &r, None, &DVector::from_element(2, 1.0), 1e-3)
            .unwrap();
        let lhs = f.constraint_lhs(&next)[0];
        assert!(lhs >= -1e-9, "lhs {lhs}");
        assert!(
            (&next - &theta).norm() > 0.1,
            "the step must not stall: {next}"
        );
    }
}
