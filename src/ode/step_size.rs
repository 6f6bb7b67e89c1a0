//! Step-size selection shared by the methods: Hairer's starting step and the floor below which
//! a step no longer moves t.

use super::augmented_system::AugmentedSystem;
use super::error_norm;

/// The smallest step worth taking at time t: below about 16 ulps of |t|, `t + h` no longer
/// differs from t by a representable amount in a meaningful way (Hairer's DOPRI5 stops at
/// `|h| <= |t| * uround`; the factor 16 leaves room for the stage times `t + c_i h`).
pub fn too_small(h: f64, t: f64) -> bool {
    !(h > 16.0 * f64::EPSILON * t.abs().max(f64::MIN_POSITIVE))
}

/// Hairer's starting step (Hairer, Norsett & Wanner, "Solving ODEs I", section II.4, "Starting
/// step size", and `HINIT` of DOPRI5): from `d0 = ||y0||`, `d1 = ||f0||` an explicit Euler probe
/// of length `h0 = 0.01 d0/d1` estimates the second derivative `d2`, and
/// `h = min(100 h0, (0.01 / max(d1, d2))^(1/order), hmax)`. One evaluation of F, counted.
/// `probe` and `f1` are work arrays of the augmented length.
#[allow(clippy::too_many_arguments)]
pub fn initial_step(
    sys: &mut AugmentedSystem,
    t: f64,
    y: &[f64],
    f0: &[f64],
    order: i32,
    hmax: f64,
    rtol: f64,
    atol: f64,
    probe: &mut [f64],
    f1: &mut [f64],
) -> f64 {
    let n = sys.n;
    // Hairer's norm here scales by y0 alone.
    let d0 = error_norm::augmented(y, y, y, n, rtol, atol);
    let d1 = error_norm::augmented(f0, y, y, n, rtol, atol);
    // HINIT tests the sums of squares against 1e-10, so the norms against 1e-5 (HNW's
    // "d0 < 1e-5 or d1 < 1e-5"). A start at rest, f0 at rounding level (a steady state written
    // as initial assignments), must take the cautious h0: 0.01 d0 / d1 is then far beyond the
    // span, and a probe that far lands past a pulse that begins with t, so the first step
    // steps over it unseen (Fiedler_BMCSystBiol2016's input, 0.02 h wide, at its nominal
    // values).
    let mut h0 = if d0 < 1e-5 || d1 < 1e-5 { 1e-6 } else { 0.01 * d0 / d1 };
    h0 = h0.min(hmax);
    for ((p, &yi), &fi) in probe.iter_mut().zip(y).zip(f0) {
        *p = yi + h0 * fi;
    }
    if !sys.derivative(t + h0, probe, f1) {
        // The probe left the domain of f: start with the cautious guess and let the error
        // control grow the step.
        return h0;
    }
    for (d, &fi) in f1.iter_mut().zip(f0) {
        *d -= fi;
    }
    let d2 = error_norm::augmented(f1, y, y, n, rtol, atol) / h0;
    let der12 = d1.max(d2);
    let h1 = if der12 <= 1e-15 { (h0 * 1e-3).max(1e-6) } else { (0.01 / der12).powf(1.0 / order as f64) };
    let h = (100.0 * h0).min(h1).min(hmax);
    if h.is_finite() && h > 0.0 { h } else { h0 }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn too_small_is_relative_to_t() {
        assert!(!too_small(1e-10, 1.0));
        assert!(too_small(1e-15, 1.0));
        assert!(too_small(0.0, 0.0));
        assert!(too_small(f64::NAN, 1.0));
        assert!(!too_small(1e-200, 0.0));
    }
}
