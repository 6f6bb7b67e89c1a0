//! The optimiser's scale of each parameter: `lin` works on p itself, `log10` on theta = log10 p.
//!
//! A log scale makes a multiplicative uncertainty additive (rate constants, resistances spanning
//! decades) and keeps p > 0 without a bound doing it. Every Jacobian passes through the chain rule
//! dp/dtheta = p ln 10, and standard errors come back by the delta method
//! (SE_p = |dp/dtheta| SE_theta).

use std::f64::consts::LN_10;

/// How the optimiser sees a parameter.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scale {
    /// theta = p.
    Lin,
    /// theta = log10(p); needs p > 0.
    Log10,
}

impl Scale {
    /// theta from natural units.
    pub fn to_optimiser(self, p: f64) -> f64 {
        match self {
            Scale::Lin => p,
            Scale::Log10 => p.log10(),
        }
    }

    /// p from the optimiser's scale.
    pub fn to_natural(self, theta: f64) -> f64 {
        match self {
            Scale::Lin => theta,
            Scale::Log10 => 10f64.powf(theta),
        }
    }

    /// dp/dtheta at theta.
    pub fn derivative(self, theta: f64) -> f64 {
        match self {
            Scale::Lin => 1.0,
            Scale::Log10 => LN_10 * 10f64.powf(theta),
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Scale::Lin => "lin",
            Scale::Log10 => "log",
        }
    }
}

/// p = map(theta) component-wise.
pub fn to_natural(scales: &[Scale], theta: &[f64]) -> Vec<f64> {
    scales
        .iter()
        .zip(theta)
        .map(|(s, &t)| s.to_natural(t))
        .collect()
}

/// theta = map^-1(p) component-wise.
pub fn to_optimiser(scales: &[Scale], p: &[f64]) -> Vec<f64> {
    scales
        .iter()
        .zip(p)
        .map(|(s, &v)| s.to_optimiser(v))
        .collect()
}

/// dp/dtheta component-wise (the diagonal of the chain-rule matrix).
pub fn derivatives(scales: &[Scale], theta: &[f64]) -> Vec<f64> {
    scales
        .iter()
        .zip(theta)
        .map(|(s, &t)| s.derivative(t))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn log_round_trip_and_derivative_match_finite_difference() {
        for p in [1e-6, 0.3, 7.0, 2.5e8] {
            let t = Scale::Log10.to_optimiser(p);
            // Round trip loses at most a few ulps of p through log10/powf.
            assert!((Scale::Log10.to_natural(t) - p).abs() <= 8.0 * f64::EPSILON * p);
            // Central difference, error O(h^2 p (ln 10)^3) ~ 1e-12 relative for h = 1e-6.
            let h = 1e-6;
            let fd = (Scale::Log10.to_natural(t + h) - Scale::Log10.to_natural(t - h)) / (2.0 * h);
            assert!((fd - Scale::Log10.derivative(t)).abs() <= 1e-8 * Scale::Log10.derivative(t));
        }
        assert_eq!(Scale::Lin.to_natural(-3.5), -3.5);
        assert_eq!(Scale::Lin.derivative(-3.5), 1.0);
    }
}
