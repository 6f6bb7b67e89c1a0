//! Uncertainty at the optimum: Fisher information, covariance, standard errors, correlations,
//! Wald intervals and the identifiability diagnosis (SPEC.md "Statistical conventions").
//!
//! Everything is first computed in the optimiser's scale theta, where the Wald approximation is
//! made, from the Jacobian J of the weighted residuals r = (model - data)/sigma (estimated noise
//! scales included, so J'J is the Fisher information of the Gaussian or Laplace likelihood):
//! - l2: cov = (J'J)^-1 (Gaussian Fisher information);
//! - l1: cov = (J'J)^-1, the Laplace Fisher information in units of the Laplace scale b; it equals
//!   the asymptotic least-absolute-deviation covariance (X'X)^-1 / (4 f(0)^2) with f(0) = 1/(2b)
//!   (Koenker 2005, sec. 4.2);
//! - huber: Huber's sandwich cov = A^-1 B A^-1 with A = J' diag(psi'(r)) J and
//!   B = J' diag(psi(r)^2) J (Huber 1981, sec. 7.6), which stays valid when the noise is not
//!   Gaussian.
//!
//! Regularised fits (l2 only): the penalty w |L theta - b|^2 is read as a Gaussian prior with
//! -2 ln prior = penalty, and the covariance is the posterior one of the linearised problem,
//! (J'J + w L'L)^-1 (Tarantola 2005, eq. 3.38; Hansen 2010, sec. 5.6). It is chosen over the
//! frequentist sandwich (J'J + wL'L)^-1 J'J (J'J + wL'L)^-1, which only measures the noise's
//! spread of the estimate around its biased mean: for an ill-posed field the bias from the
//! smoothing is of the same order as that spread, and only the posterior covariance covers it
//! (the band is wider where the data say little and the prior decides). The condition number
//! and the weakest direction are then those of the posterior precision J'J + w L'L.
//!
//! Natural units: SE_p = |dp/dtheta| SE_theta (delta method); the 95% interval is
//! theta +- 1.96 SE_theta mapped through p(theta), hence asymmetric for log parameters.

use nalgebra::{DMatrix, DVector, SymmetricEigen};

use super::robust::Loss;
use super::scale::Scale;

/// 97.5% quantile of the standard normal.
const Z95: f64 = 1.959963984540054;

/// A Fisher information with eigenvalue ratio above this gets a warning: its weakest combination
/// is then known at least 1e4 times less precisely than its best one (sqrt of the ratio), the
/// usual sign of practical non-identifiability (Raue et al. 2009).
const CONDITION_WARNING: f64 = 1e8;

/// Eigenvalues below this fraction of the largest are treated as zero: below it the inverse is
/// dominated by rounding of J'J (about n * eps relative).
const SINGULAR: f64 = 1e-14;

/// An estimate within this fraction of its range (upper - lower, optimiser's scale) from a bound
/// is flagged at_bound.
pub const AT_BOUND: f64 = 1e-6;

#[derive(Debug, Clone)]
pub struct ParameterUncertainty {
    pub name: String,
    /// Natural units.
    pub estimate: f64,
    /// Optimiser's scale.
    pub theta: f64,
    pub std_error_theta: f64,
    /// Natural units (delta method).
    pub std_error: f64,
    /// 95% Wald interval, natural units.
    pub ci95: [f64; 2],
    pub at_bound: bool,
}

#[derive(Debug, Clone)]
pub struct Uncertainty {
    pub parameters: Vec<ParameterUncertainty>,
    /// Fisher information J'J in the optimiser's scale (plus the prior precision w L'L when
    /// regularised).
    pub fisher: DMatrix<f64>,
    /// Covariance in the optimiser's scale.
    pub covariance: DMatrix<f64>,
    pub correlation: DMatrix<f64>,
    /// Largest over smallest eigenvalue of the Fisher information (infinite when singular).
    pub condition_number: f64,
    /// Unit eigenvector of the smallest eigenvalue (the least determined combination of theta).
    pub weakest_direction: Vec<f64>,
    /// Which covariance the standard errors use.
    pub covariance_kind: String,
    /// tr(cov J'J): the effective number of parameters the data determine; the number of
    /// parameters without a prior (NaN when the covariance is singular).
    pub effective_parameters: f64,
    pub warnings: Vec<String>,
}

/// What `analyse` needs about each parameter.
pub struct ParameterInfo<'a> {
    pub names: &'a [String],
    pub scales: &'a [Scale],
    pub lower: &'a [f64],
    pub upper: &'a [f64],
}

/// The uncertainty at theta from the Jacobian `j` of the weighted residuals `r`.
pub fn analyse(
    info: &ParameterInfo,
    theta: &DVector<f64>,
    j: &DMatrix<f64>,
    r: &DVector<f64>,
    loss: Loss,
    prior: Option<&DMatrix<f64>>,
) -> Uncertainty {
    let n = theta.len();
    let data_fisher = j.tr_mul(j);
    let fisher = match prior {
        Some(p) => &data_fisher + p,
        None => data_fisher.clone(),
    };
    let eigen = SymmetricEigen::new(fisher.clone());
    let (mut kmin, mut kmax) = (0, 0);
    for k in 0..n {
        if eigen.eigenvalues[k] < eigen.eigenvalues[kmin] {
            kmin = k;
        }
        if eigen.eigenvalues[k] > eigen.eigenvalues[kmax] {
            kmax = k;
        }
    }
    let (lmin, lmax) = (eigen.eigenvalues[kmin], eigen.eigenvalues[kmax]);
    // NaN eigenvalues (a non-finite J) count as singular too.
    let singular = n > 0 && (lmin <= SINGULAR * lmax || lmin.is_nan() || lmax.is_nan());
    let condition_number = if n == 0 {
        1.0
    } else if singular {
        f64::INFINITY
    } else {
        lmax / lmin
    };
    let weakest_direction: Vec<f64> = if n == 0 {
        vec![]
    } else {
        let v = eigen.eigenvectors.column(kmin);
        // Sign convention: largest component positive, so the text is stable.
        let sign = if v[v.iamax()] < 0.0 { -1.0 } else { 1.0 };
        v.iter().map(|x| sign * x).collect()
    };
    let mut warnings = vec![];
    let (mut covariance, covariance_kind) = match loss {
        Loss::L2 if prior.is_some() => (
            inverse(&eigen, singular),
            "posterior covariance (J'J + w L'L)^-1 of the Gaussian likelihood with the \
             regularisation read as a Gaussian prior"
                .to_string(),
        ),
        Loss::L2 => (
            inverse(&eigen, singular),
            "Fisher information (J'J)^-1 of the Gaussian likelihood".to_string(),
        ),
        Loss::L1 => (
            inverse(&eigen, singular),
            "Laplace Fisher information (J'J)^-1 (asymptotic least-absolute-deviation covariance)"
                .to_string(),
        ),
        Loss::Huber { .. } => match huber_sandwich(j, r, loss) {
            Some(c) => (
                c,
                "Huber sandwich A^-1 B A^-1, A = J' diag(psi') J, B = J' diag(psi^2) J".to_string(),
            ),
            None => {
                warnings.push(
                    "fewer residuals inside the Huber threshold than needed for the sandwich: \
                     standard errors from the Fisher information instead"
                        .to_string(),
                );
                (
                    inverse(&eigen, singular),
                    "Fisher information (J'J)^-1 (Huber sandwich singular)".to_string(),
                )
            }
        },
    };
    // V diag(1/l) V' and the sandwich are symmetric in exact arithmetic only: mirror the mean so
    // that correlations and reports are exactly symmetric.
    let mirrored = covariance.transpose();
    covariance = (&covariance + mirrored) * 0.5;
    let theta_name = |k: usize| match info.scales[k] {
        Scale::Lin => info.names[k].clone(),
        Scale::Log10 => format!("log10({})", info.names[k]),
    };
    if singular || condition_number > CONDITION_WARNING {
        let combination = weakest_direction
            .iter()
            .enumerate()
            .filter(|(_, v)| v.abs() >= 0.1)
            .map(|(k, v)| format!("{:+.3}*{}", v, theta_name(k)))
            .collect::<Vec<_>>()
            .join(" ");
        warnings.push(format!(
            "Fisher information condition number {condition_number:.3e}: the combination \
             {combination} is practically unidentifiable{}",
            if singular {
                " (singular: standard errors infinite)".to_string()
            } else {
                format!(" (standard error {:.3e} along it)", 1.0 / lmin.sqrt())
            }
        ));
    }
    let mut parameters = Vec::with_capacity(n);
    for k in 0..n {
        let s = info.scales[k];
        let se = covariance[(k, k)].max(0.0).sqrt();
        let se = if se.is_finite() { se } else { f64::INFINITY };
        let range = info.upper[k] - info.lower[k];
        let at_bound = theta[k] - info.lower[k] <= AT_BOUND * range
            || info.upper[k] - theta[k] <= AT_BOUND * range;
        if at_bound {
            warnings.push(format!(
                "{} is at a bound: its Wald interval ignores the bound and is unreliable",
                info.names[k]
            ));
        }
        parameters.push(ParameterUncertainty {
            name: info.names[k].clone(),
            estimate: s.to_natural(theta[k]),
            theta: theta[k],
            std_error_theta: se,
            std_error: s.derivative(theta[k]).abs() * se,
            ci95: [
                s.to_natural(theta[k] - Z95 * se),
                s.to_natural(theta[k] + Z95 * se),
            ],
            at_bound,
        });
    }
    let correlation = DMatrix::from_fn(n, n, |a, b| {
        if a == b {
            1.0
        } else {
            covariance[(a, b)] / (covariance[(a, a)] * covariance[(b, b)]).sqrt()
        }
    });
    let effective_parameters = if singular { f64::NAN } else { (&covariance * &data_fisher).trace() };
    Uncertainty {
        parameters,
        fisher,
        covariance,
        correlation,
        condition_number,
        weakest_direction,
        covariance_kind,
        effective_parameters,
        warnings,
    }
}

/// V diag(1/l) V' of a symmetric eigendecomposition; infinite variances when singular.
fn inverse(eigen: &SymmetricEigen<f64, nalgebra::Dyn>, singular: bool) -> DMatrix<f64> {
    let n = eigen.eigenvalues.len();
    if singular {
        return DMatrix::from_fn(n, n, |a, b| if a == b { f64::INFINITY } else { f64::NAN });
    }
    let v = &eigen.eigenvectors;
    let inv = DMatrix::from_diagonal(&eigen.eigenvalues.map(|l| 1.0 / l));
    v * inv * v.transpose()
}

/// Huber's sandwich A^-1 B A^-1; None when A is singular.
fn huber_sandwich(j: &DMatrix<f64>, r: &DVector<f64>, loss: Loss) -> Option<DMatrix<f64>> {
    let mut ja = j.clone();
    let mut jb = j.clone();
    for i in 0..r.len() {
        let (d, p) = (loss.psi_derivative(r[i]), loss.psi(r[i]));
        ja.row_mut(i).scale_mut(d.sqrt());
        jb.row_mut(i).scale_mut(p.abs());
    }
    let a = ja.tr_mul(&ja);
    let b = jb.tr_mul(&jb);
    let a_inv = a.cholesky()?.inverse();
    Some(&a_inv * b * &a_inv)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Straight line y = a + b x at x = 0, 1, 2 with sigma = 1: J = [1 x], J'J = [[3, 3], [3, 5]],
    /// its inverse [[5, -3], [-3, 3]] / 6 by hand.
    #[test]
    fn line_covariance_by_hand_and_log_interval_is_asymmetric() {
        let j = DMatrix::from_row_slice(3, 2, &[1.0, 0.0, 1.0, 1.0, 1.0, 2.0]);
        let r = DVector::from_vec(vec![0.1, -0.2, 0.1]);
        let names = vec!["a".to_string(), "b".to_string()];
        let info = ParameterInfo {
            names: &names,
            scales: &[Scale::Lin, Scale::Log10],
            lower: &[-10.0, -3.0],
            upper: &[10.0, 3.0],
        };
        let theta = DVector::from_vec(vec![1.0, 0.0]);
        let u = analyse(&info, &theta, &j, &r, Loss::L2, None);
        assert!((u.covariance[(0, 0)] - 5.0 / 6.0).abs() < 1e-14);
        assert!((u.covariance[(0, 1)] + 0.5).abs() < 1e-14);
        assert!((u.correlation[(0, 1)] + 0.5 / (5.0f64 / 6.0 * 0.5).sqrt()).abs() < 1e-14);
        let b = &u.parameters[1];
        // theta = 0 -> p = 1; SE_theta = sqrt(1/2); SE_p = ln 10 * SE_theta.
        assert!((b.std_error - std::f64::consts::LN_10 * 0.5f64.sqrt()).abs() < 1e-14);
        let se = 0.5f64.sqrt();
        assert!((b.ci95[0] - 10f64.powf(-Z95 * se)).abs() < 1e-14);
        assert!((b.ci95[1] - 10f64.powf(Z95 * se)).abs() < 1e-12);
        assert!(!b.at_bound && u.warnings.is_empty());
        // Eigenvalues of [[3,3],[3,5]]: 4 +- sqrt(10).
        let cond = (4.0 + 10f64.sqrt()) / (4.0 - 10f64.sqrt());
        assert!((u.condition_number - cond).abs() < 1e-12 * cond);
    }

    #[test]
    fn collinear_columns_name_the_unidentifiable_combination() {
        // Columns 1 and 2 equal: only k1 + k2 is determined; the weakest direction is
        // (1, -1)/sqrt(2) up to sign.
        let j = DMatrix::from_row_slice(3, 2, &[1.0, 1.0, 2.0, 2.0, 3.0, 3.0 + 1e-9]);
        let r = DVector::zeros(3);
        let names = vec!["k1".to_string(), "k2".to_string()];
        let info = ParameterInfo {
            names: &names,
            scales: &[Scale::Log10; 2],
            lower: &[-3.0; 2],
            upper: &[3.0; 2],
        };
        let u = analyse(&info, &DVector::zeros(2), &j, &r, Loss::L2, None);
        assert!(u.condition_number > CONDITION_WARNING);
        let w = &u.weakest_direction;
        assert!((w[0].abs() - 0.5f64.sqrt()).abs() < 1e-6 && (w[0] + w[1]).abs() < 1e-6);
        assert!(u
            .warnings
            .iter()
            .any(|m| m.contains("log10(k1)") && m.contains("log10(k2)")));
    }

    #[test]
    fn huber_sandwich_reduces_to_fisher_when_all_residuals_are_unit_inliers() {
        // psi' = 1 and psi^2 = r^2 = 1 everywhere: A = B = J'J, so A^-1 B A^-1 = (J'J)^-1.
        let j = DMatrix::from_row_slice(3, 2, &[1.0, 0.0, 1.0, 1.0, 1.0, 2.0]);
        let r = DVector::from_vec(vec![1.0, -1.0, 1.0]);
        let names = vec!["a".to_string(), "b".to_string()];
        let info = ParameterInfo {
            names: &names,
            scales: &[Scale::Lin; 2],
            lower: &[-9.0; 2],
            upper: &[9.0; 2],
        };
        let theta = DVector::zeros(2);
        let h = analyse(&info, &theta, &j, &r, Loss::Huber { delta: 1.345 }, None);
        let f = analyse(&info, &theta, &j, &r, Loss::L2, None);
        assert!((&h.covariance - &f.covariance).amax() < 1e-14);
        assert!(h.covariance_kind.contains("sandwich"));
    }
}
