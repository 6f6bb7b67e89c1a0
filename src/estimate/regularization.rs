//! Tikhonov regularisation of ill-posed parameter fields: a quadratic penalty added to the data
//! objective, in the optimiser's scale theta (log10 p for log parameters).
//!
//! Every penalty here has the form
//!
//!     P(theta) = w |L theta - b|^2
//!
//! with a weight w >= 0, an operator L (m x n) and an offset b:
//! - smoothness: each row of L is a first difference theta_{i+1} - theta_i of neighbouring
//!   members of a group (a contiguous run of the estimated parameters, e.g. the conductivities of
//!   one layer's cells), b = 0;
//! - ridge: L = I, b = theta_0 (the `initial` values), the squared distance to the start.
//!
//! The estimator needs the penalty in three shapes, all given here so that no optimiser has to
//! know how the penalty is built:
//! - least squares (Levenberg-Marquardt): m extra residual rows sqrt(w) (L theta - b) appended to
//!   the weighted data residuals, their Jacobian sqrt(w) L ([`Regularization::rows`],
//!   [`Regularization::row_jacobian`]), so that the sum of squares of the augmented residuals is
//!   chi^2 + P;
//! - value and gradient (quasi-Newton): [`Regularization::penalty`] and
//!   [`Regularization::add_gradient`] (grad P = 2 w L^T (L theta - b));
//! - curvature (uncertainty): [`Regularization::precision`] = w L^T L, half the Hessian of P, on
//!   the same footing as the Fisher information J^T J that is half the Hessian of chi^2. Read as a
//!   Gaussian prior with -2 ln prior = P, the posterior covariance of the linearised problem is
//!   (J^T J + w L^T L)^-1 (see `uncertainty`).
//!
//! Holding a parameter fixed (profiles) turns its column of L into part of the offset:
//! [`Regularization::hold`].
//!
//! Reference: A. N. Tikhonov and V. Y. Arsenin (1977), Solutions of ill-posed problems; P. C.
//! Hansen (2010), Discrete inverse problems: insight and algorithms, SIAM, ch. 4-5.

use std::ops::Range;

use nalgebra::{DMatrix, DVector};

/// What the penalty measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// Squared first differences of neighbouring parameters in each group.
    Smoothness,
    /// Squared distance to the initial values.
    Ridge,
}

impl Kind {
    pub fn name(self) -> &'static str {
        match self {
            Kind::Smoothness => "smoothness",
            Kind::Ridge => "ridge",
        }
    }
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RegularizationError {
    #[error("weight {0} must be finite and at least 0")]
    Weight(f64),
    #[error("group {index} ({start}..{end}) must hold at least 2 parameters in 0..{n}")]
    Group {
        index: usize,
        start: usize,
        end: usize,
        n: usize,
    },
    #[error("groups {0} and {1} overlap")]
    Overlap(usize, usize),
    #[error("a ridge penalty needs a finite initial value of every parameter")]
    Initial,
}

/// A quadratic penalty w |L theta - b|^2 over the estimated parameters (optimiser's scale).
#[derive(Debug, Clone)]
pub struct Regularization {
    kind: Kind,
    weight: f64,
    /// Parameter ranges of the smoothness groups (empty for ridge).
    groups: Vec<Range<usize>>,
    operator: DMatrix<f64>,
    offset: DVector<f64>,
}

impl Regularization {
    /// Smoothness over `groups` (ranges of parameter indices, each at least 2 long, disjoint) of
    /// `n` parameters.
    pub fn smoothness(n: usize, groups: Vec<Range<usize>>, weight: f64) -> Result<Self, RegularizationError> {
        check_weight(weight)?;
        for (index, g) in groups.iter().enumerate() {
            if g.end > n || g.end < g.start + 2 {
                return Err(RegularizationError::Group { index, start: g.start, end: g.end, n });
            }
            if let Some(other) = groups[..index].iter().position(|h| h.start < g.end && g.start < h.end) {
                return Err(RegularizationError::Overlap(other, index));
            }
        }
        let m: usize = groups.iter().map(|g| g.len() - 1).sum();
        let mut operator = DMatrix::zeros(m, n);
        let mut row = 0;
        for g in &groups {
            for i in g.start..g.end - 1 {
                operator[(row, i)] = -1.0;
                operator[(row, i + 1)] = 1.0;
                row += 1;
            }
        }
        Ok(Regularization { kind: Kind::Smoothness, weight, groups, operator, offset: DVector::zeros(m) })
    }

    /// Ridge towards `theta0` (optimiser's scale).
    pub fn ridge(theta0: &[f64], weight: f64) -> Result<Self, RegularizationError> {
        check_weight(weight)?;
        if !theta0.iter().all(|v| v.is_finite()) {
            return Err(RegularizationError::Initial);
        }
        let n = theta0.len();
        Ok(Regularization {
            kind: Kind::Ridge,
            weight,
            groups: vec![],
            operator: DMatrix::identity(n, n),
            offset: DVector::from_column_slice(theta0),
        })
    }

    /// The same penalty with another weight.
    pub fn with_weight(&self, weight: f64) -> Result<Self, RegularizationError> {
        check_weight(weight)?;
        Ok(Regularization { weight, ..self.clone() })
    }

    pub fn kind(&self) -> Kind {
        self.kind
    }

    pub fn weight(&self) -> f64 {
        self.weight
    }

    pub fn groups(&self) -> &[Range<usize>] {
        &self.groups
    }

    /// Number of parameters the penalty acts on.
    pub fn n_params(&self) -> usize {
        self.operator.ncols()
    }

    /// Number of penalty rows m.
    pub fn n_rows(&self) -> usize {
        self.operator.nrows()
    }

    /// Rank of L: its nonzero rows (first differences of disjoint groups and the rows of the
    /// identity are independent; holding a parameter can only zero a ridge row).
    pub fn rank(&self) -> usize {
        self.operator.row_iter().filter(|r| r.iter().any(|v| *v != 0.0)).count()
    }

    /// L (m x n) and b.
    pub fn operator(&self) -> (&DMatrix<f64>, &DVector<f64>) {
        (&self.operator, &self.offset)
    }

    /// L theta - b.
    fn misfit(&self, theta: &[f64]) -> DVector<f64> {
        &self.operator * DVector::from_column_slice(theta) - &self.offset
    }

    /// P(theta) = w |L theta - b|^2.
    pub fn penalty(&self, theta: &[f64]) -> f64 {
        self.weight * self.misfit(theta).norm_squared()
    }

    /// grad += 2 w L^T (L theta - b).
    pub fn add_gradient(&self, theta: &[f64], grad: &mut [f64]) {
        let g = self.operator.tr_mul(&self.misfit(theta)) * (2.0 * self.weight);
        for (a, b) in grad.iter_mut().zip(g.iter()) {
            *a += b;
        }
    }

    /// The residual rows sqrt(w) (L theta - b), whose sum of squares is P(theta).
    pub fn rows(&self, theta: &[f64]) -> DVector<f64> {
        self.misfit(theta) * self.weight.sqrt()
    }

    /// d rows / d theta = sqrt(w) L (constant).
    pub fn row_jacobian(&self) -> DMatrix<f64> {
        &self.operator * self.weight.sqrt()
    }

    /// w L^T L: half the Hessian of P, the prior precision added to the Fisher information J^T J.
    pub fn precision(&self) -> DMatrix<f64> {
        self.operator.tr_mul(&self.operator) * self.weight
    }

    /// The penalty over the other parameters with parameter `k` held at `theta_k`: column k of L
    /// moves into the offset. Groups are no longer meaningful and are dropped.
    pub fn hold(&self, k: usize, theta_k: f64) -> Self {
        let offset = &self.offset - self.operator.column(k) * theta_k;
        Regularization {
            kind: self.kind,
            weight: self.weight,
            groups: vec![],
            operator: self.operator.clone().remove_column(k),
            offset,
        }
    }
}

fn check_weight(weight: f64) -> Result<(), RegularizationError> {
    if weight.is_finite() && weight >= 0.0 {
        Ok(())
    } else {
        Err(RegularizationError::Weight(weight))
    }
}

#[cfg(test)]
// One-group vectors of ranges are the API's shape here, not a mistaken `(0..n).collect()`.
#[allow(clippy::single_range_in_vec_init)]
mod tests {
    use super::*;

    #[test]
    fn smoothness_penalty_and_gradient_by_hand() {
        // Groups {0, 1, 2} and {3, 4}; parameter 5 is free.
        let r = Regularization::smoothness(6, vec![0..3, 3..5], 0.5).unwrap();
        let theta = [1.0, 3.0, 2.0, -1.0, 1.0, 7.0];
        // Differences 2, -1 | 2: P = 0.5 (4 + 1 + 4) = 4.5.
        assert!((r.penalty(&theta) - 4.5).abs() < 1e-15);
        // grad = 2 w L^T d = L^T d: L^T [2, -1, 2] = [-2, 2 + 1, -1, -2, 2, 0].
        let mut g = vec![1.0; 6];
        r.add_gradient(&theta, &mut g);
        let expected = [-1.0, 4.0, 0.0, -1.0, 3.0, 1.0];
        for (a, b) in g.iter().zip(expected) {
            assert!((a - b).abs() < 1e-15, "{g:?}");
        }
        assert_eq!(r.n_rows(), 3);
        let rows = r.rows(&theta);
        assert!((rows.norm_squared() - 4.5).abs() < 1e-14);
        assert!((rows[1] + 0.5f64.sqrt()).abs() < 1e-15);
    }

    #[test]
    fn gradient_and_row_jacobian_match_central_differences() {
        let theta0 = [0.3, -0.2, 1.1, 0.7];
        let theta = [0.5, 0.1, 0.9, 1.4];
        for r in [
            Regularization::smoothness(4, vec![0..4], 2.5).unwrap(),
            Regularization::ridge(&theta0, 0.7).unwrap(),
            Regularization::smoothness(4, vec![1..3], 3.0).unwrap().hold(0, 0.25),
        ] {
            let n = r.n_params();
            let t = &theta[..n];
            let mut g = vec![0.0; n];
            r.add_gradient(t, &mut g);
            let h = 1e-6;
            let jac = r.row_jacobian();
            for k in 0..n {
                let (mut up, mut down) = (t.to_vec(), t.to_vec());
                up[k] += h;
                down[k] -= h;
                let fd = (r.penalty(&up) - r.penalty(&down)) / (2.0 * h);
                // P is quadratic: the central difference is exact up to rounding, ~eps P / h.
                assert!((fd - g[k]).abs() < 1e-8 * (1.0 + g[k].abs()), "{:?} k {k}: {fd} vs {}", r.kind(), g[k]);
                let drow = (r.rows(&up) - r.rows(&down)) / (2.0 * h);
                for i in 0..r.n_rows() {
                    assert!((drow[i] - jac[(i, k)]).abs() < 1e-8);
                }
            }
            // precision = half the Hessian: P(theta + d) - P(theta) - g.d = d' (w L'L) d.
            let d: Vec<f64> = (0..n).map(|k| 0.1 * (k as f64 + 1.0)).collect();
            let moved: Vec<f64> = t.iter().zip(&d).map(|(a, b)| a + b).collect();
            let dv = DVector::from_column_slice(&d);
            let quad = (dv.transpose() * r.precision() * &dv)[(0, 0)];
            let gd: f64 = g.iter().zip(&d).map(|(a, b)| a * b).sum();
            assert!((r.penalty(&moved) - r.penalty(t) - gd - quad).abs() < 1e-12);
        }
    }

    #[test]
    fn ridge_is_the_squared_distance_to_the_start() {
        let r = Regularization::ridge(&[1.0, 2.0], 3.0).unwrap();
        assert!((r.penalty(&[2.0, 0.0]) - 3.0 * (1.0 + 4.0)).abs() < 1e-15);
        assert_eq!((r.rank(), r.hold(0, 1.0).rank()), (2, 1));
        assert_eq!(Regularization::smoothness(5, vec![0..2, 2..5], 1.0).unwrap().rank(), 3);
        assert_eq!(r.penalty(&[1.0, 2.0]), 0.0);
        assert_eq!(r.precision(), DMatrix::identity(2, 2) * 3.0);
    }

    #[test]
    fn holding_a_parameter_keeps_the_penalty() {
        let r = Regularization::smoothness(4, vec![0..4], 1.5).unwrap();
        let theta = [0.2, 0.9, -0.4, 0.3];
        for k in 0..4 {
            let others: Vec<f64> = (0..4).filter(|&i| i != k).map(|i| theta[i]).collect();
            assert!((r.hold(k, theta[k]).penalty(&others) - r.penalty(&theta)).abs() < 1e-14);
        }
    }

    #[test]
    fn settings_are_validated() {
        assert_eq!(Regularization::smoothness(3, vec![0..3], -1.0).unwrap_err(), RegularizationError::Weight(-1.0));
        assert!(Regularization::smoothness(3, vec![0..3], f64::NAN).is_err());
        assert!(matches!(
            Regularization::smoothness(3, vec![1..2], 1.0),
            Err(RegularizationError::Group { index: 0, .. })
        ));
        assert!(Regularization::smoothness(3, vec![1..4], 1.0).is_err());
        assert_eq!(Regularization::smoothness(5, vec![0..3, 2..5], 1.0).unwrap_err(), RegularizationError::Overlap(0, 1));
        assert!(Regularization::ridge(&[1.0, f64::INFINITY], 1.0).is_err());
        let r = Regularization::ridge(&[1.0], 1.0).unwrap();
        assert!(r.with_weight(f64::INFINITY).is_err());
        assert_eq!(r.with_weight(4.0).unwrap().weight(), 4.0);
    }
}
