//! Losses, their iteratively reweighted least-squares (IRLS) weights, the noise scales estimated
//! by maximum likelihood, and the log-likelihood with every constant (SPEC.md "Statistical
//! conventions").
//!
//! Each loss is a sum of phi(r_i) over weighted residuals r_i = (model - data)/sigma_i:
//! l2 phi = r^2, l1 phi = |r|, huber phi = rho(r) = r^2/2 for |r| <= delta, delta(|r| - delta/2)
//! beyond. Around the current residual, phi(r + e) is replaced by the quadratic
//! phi(r) + (w/2)((r + e)^2 - r^2) with the IRLS weight w = phi'(r)/r (Holland & Welsch 1977); for
//! huber and l1 that quadratic majorises phi (the half-quadratic bound of Huber 1981, sec. 7.8), so
//! the Levenberg-Marquardt step on rows sqrt(w/2) (r + J d) is a descent step of the true loss, and
//! the gain ratio is measured on the true loss. For l2 the weight is the constant 2 and the step is
//! the classic one.

/// The loss summed over the weighted residuals.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Loss {
    /// sum r^2 (Gaussian noise).
    L2,
    /// sum |r| (Laplace noise).
    L1,
    /// sum rho(r) with threshold `delta` in units of sigma (Huber 1964).
    Huber { delta: f64 },
}

/// Default Huber threshold: 95% efficiency at the Gaussian (Huber 1981).
pub const HUBER_DELTA: f64 = 1.345;

/// |r| below this (in units of sigma) counts as zero for the l1 weight 1/|r|: the weight stays
/// finite, and a residual of 1e-6 sigma is far below anything the data can resolve.
const L1_FLOOR: f64 = 1e-6;

impl Loss {
    pub fn name(self) -> &'static str {
        match self {
            Loss::L2 => "l2",
            Loss::L1 => "l1",
            Loss::Huber { .. } => "huber",
        }
    }

    /// phi(r).
    pub fn phi(self, r: f64) -> f64 {
        match self {
            Loss::L2 => r * r,
            Loss::L1 => r.abs(),
            Loss::Huber { delta } => {
                if r.abs() <= delta {
                    0.5 * r * r
                } else {
                    delta * (r.abs() - 0.5 * delta)
                }
            }
        }
    }

    /// psi(r) = phi'(r) (sign(0) taken as 0 for l1).
    pub fn psi(self, r: f64) -> f64 {
        match self {
            Loss::L2 => 2.0 * r,
            Loss::L1 => {
                if r == 0.0 {
                    0.0
                } else {
                    r.signum()
                }
            }
            Loss::Huber { delta } => r.clamp(-delta, delta),
        }
    }

    /// psi'(r) where it exists (the Huber sandwich needs it; 0 outside the quadratic zone).
    pub fn psi_derivative(self, r: f64) -> f64 {
        match self {
            Loss::L2 => 2.0,
            Loss::L1 => 0.0,
            Loss::Huber { delta } => {
                if r.abs() <= delta {
                    1.0
                } else {
                    0.0
                }
            }
        }
    }

    /// IRLS weight w = phi'(r)/r.
    pub fn irls_weight(self, r: f64) -> f64 {
        match self {
            Loss::L2 => 2.0,
            Loss::L1 => 1.0 / r.abs().max(L1_FLOOR),
            Loss::Huber { delta } => {
                if r.abs() <= delta {
                    1.0
                } else {
                    delta / r.abs()
                }
            }
        }
    }

    /// The objective sum phi(r_i).
    pub fn objective(self, r: &[f64]) -> f64 {
        r.iter().map(|&v| self.phi(v)).sum()
    }

    /// Which likelihood the loss stands for: Laplace for l1, Gaussian for l2 and huber.
    pub fn is_laplace(self) -> bool {
        matches!(self, Loss::L1)
    }
}

/// Maximum-likelihood noise scale of one group from its raw residuals e (model - data):
/// Gaussian sigma^2 = sum e^2 / n, Laplace b = sum |e| / n.
pub fn noise_scale(loss: Loss, raw: &[f64]) -> f64 {
    let n = raw.len().max(1) as f64;
    if loss.is_laplace() {
        raw.iter().map(|e| e.abs()).sum::<f64>() / n
    } else {
        (raw.iter().map(|e| e * e).sum::<f64>() / n).sqrt()
    }
}

/// Standard error of a noise scale estimated from n residuals: the inverse Fisher information of
/// the scale alone (the location/scale cross term vanishes for symmetric noise).
/// Gaussian: I(sigma) = 2n / sigma^2; Laplace: I(b) = n / b^2.
pub fn noise_scale_std_error(loss: Loss, scale: f64, n: usize) -> f64 {
    let n = n.max(1) as f64;
    if loss.is_laplace() {
        scale / n.sqrt()
    } else {
        scale / (2.0 * n).sqrt()
    }
}

/// -2 ln L with every constant, for weighted residuals r_i and each residual's sigma_i (fixed or
/// estimated): Gaussian sum r^2 + sum ln(2 pi sigma^2); Laplace 2 sum |r| + 2 sum ln(2 sigma).
pub fn minus_two_log_likelihood(loss: Loss, r: &[f64], sigma: &[f64]) -> f64 {
    if loss.is_laplace() {
        2.0 * r.iter().map(|v| v.abs()).sum::<f64>()
            + 2.0 * sigma.iter().map(|s| (2.0 * s).ln()).sum::<f64>()
    } else {
        r.iter().map(|v| v * v).sum::<f64>()
            + sigma
                .iter()
                .map(|s| (2.0 * std::f64::consts::PI * s * s).ln())
                .sum::<f64>()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The IRLS quadratic touches phi at r and majorises it for huber and l1 (outside the l1
    /// floor),
    /// checked on a grid; the weight is phi'(r)/r, so the slopes agree too.
    #[test]
    fn irls_quadratic_majorises_the_loss() {
        for loss in [Loss::L1, Loss::Huber { delta: HUBER_DELTA }] {
            for &r0 in &[-4.0, -1.0, -0.2, 0.3, 1.2, 5.0] {
                let w = loss.irls_weight(r0);
                assert!((w * r0 - loss.psi(r0)).abs() < 1e-15);
                for k in -100..=100 {
                    let r = 0.08 * k as f64;
                    let q = loss.phi(r0) + 0.5 * w * (r * r - r0 * r0);
                    assert!(q >= loss.phi(r) - 1e-12, "{loss:?} r0={r0} r={r}");
                }
            }
        }
    }

    #[test]
    fn huber_is_continuous_with_continuous_slope_at_delta() {
        let l = Loss::Huber { delta: 1.5 };
        let (a, b) = (l.phi(1.5 - 1e-9), l.phi(1.5 + 1e-9));
        assert!((a - b).abs() < 1e-8);
        assert_eq!(l.psi(10.0), 1.5);
        assert_eq!(l.psi(-10.0), -1.5);
    }

    #[test]
    fn noise_scales_and_likelihood_by_hand() {
        let e = [1.0, -2.0, 2.0];
        // Gaussian: sqrt((1 + 4 + 4) / 3) = sqrt(3); Laplace: 5/3.
        assert!((noise_scale(Loss::L2, &e) - 3f64.sqrt()).abs() < 1e-15);
        assert!((noise_scale(Loss::L1, &e) - 5.0 / 3.0).abs() < 1e-15);
        // One residual r = 1 with sigma = 1: Gaussian 1 + ln(2 pi); Laplace 2 + 2 ln 2.
        let g = minus_two_log_likelihood(Loss::L2, &[1.0], &[1.0]);
        assert!((g - (1.0 + (2.0 * std::f64::consts::PI).ln())).abs() < 1e-15);
        let l = minus_two_log_likelihood(Loss::L1, &[1.0], &[1.0]);
        assert!((l - (2.0 + 2.0 * 2f64.ln())).abs() < 1e-15);
    }
}
