//! The weighted norms of step-size control.
//!
//! Hairer, Norsett & Wanner, "Solving ODEs I", section II.4, eq. (4.11): a local error `e` is
//! measured as `sqrt(1/n sum (e_i / sc_i)^2)` with `sc_i = atol + rtol * max(|y_i|, |ynew_i|)`,
//! so that a step is accepted when the norm is at most 1.
//!
//! With forward sensitivities the vector is `y = [x; S_1; ..; S_m]`. Following CVODES (Serban &
//! Hindmarsh, "CVODES: the sensitivity-enabled ODE solver in SUNDIALS", 2005, the "full error
//! control" option), the norm is the largest of the per-block norms: the states and every
//! direction are each held to the tolerance, and asking for more directions does not dilute the
//! weight of the states in an average.

/// `sc_i = atol + rtol * max(|a_i|, |b_i|)`, never zero: with `atol = 0` and a component that is
/// exactly zero at both ends, an exactly zero error must count as zero, not as 0/0.
#[inline]
fn scale(atol: f64, rtol: f64, a: f64, b: f64) -> f64 {
    (atol + rtol * a.abs().max(b.abs())).max(f64::MIN_POSITIVE)
}

/// RMS of `e_i / sc_i` over one block, with `sc_i` from `y` and `y_new`. Zero for an empty block.
pub fn rms(e: &[f64], y: &[f64], y_new: &[f64], rtol: f64, atol: f64) -> f64 {
    if e.is_empty() {
        return 0.0;
    }
    let sum: f64 = e
        .iter()
        .zip(y.iter().zip(y_new))
        .map(|(&ei, (&a, &b))| {
            let r = ei / scale(atol, rtol, a, b);
            r * r
        })
        .sum();
    (sum / e.len() as f64).sqrt()
}

/// The norm of an augmented vector `[x; S_1; ..; S_m]` (blocks of `n`): the largest block RMS.
/// NaN propagates (`f64::max` would drop it), so that a non-finite error is never taken as small.
pub fn augmented(e: &[f64], y: &[f64], y_new: &[f64], n: usize, rtol: f64, atol: f64) -> f64 {
    if n == 0 {
        return 0.0;
    }
    let mut worst: f64 = 0.0;
    for ((eb, yb), zb) in e.chunks(n).zip(y.chunks(n)).zip(y_new.chunks(n)) {
        let r = rms(eb, yb, zb, rtol, atol);
        if r.is_nan() {
            return f64::NAN;
        }
        worst = worst.max(r);
    }
    worst
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rms_weights_each_component_by_its_own_scale() {
        // Components 1e-6 and 2e-3 against scales 1e-6 + 1e-3*|y|: by hand
        // sc = [1e-6 + 1e-3*1, 1e-6 + 1e-3*2] = [1.001e-3, 2.001e-3].
        let e = [1e-6, 2e-3];
        let y = [1.0, -2.0];
        let z = [0.5, 1.0];
        let got = rms(&e, &y, &z, 1e-3, 1e-6);
        let want = (((1e-6 / 1.001e-3f64).powi(2) + (2e-3 / 2.001e-3f64).powi(2)) / 2.0).sqrt();
        assert!((got - want).abs() < 1e-15);
    }

    #[test]
    fn zero_error_on_a_zero_component_with_zero_atol_is_zero() {
        assert_eq!(rms(&[0.0], &[0.0], &[0.0], 1e-6, 0.0), 0.0);
    }

    #[test]
    fn augmented_norm_is_the_worst_block_and_keeps_nan() {
        let y = [1.0; 4];
        let e = [0.0, 0.0, 3e-6, 4e-6];
        // Second block: sc = 2e-6 each, RMS of [1.5, 2] = sqrt((2.25 + 4) / 2).
        let got = augmented(&e, &y, &y, 2, 1e-6, 1e-6);
        assert!((got - (6.25f64 / 2.0).sqrt()).abs() < 1e-12);
        let bad = [0.0, f64::NAN, 0.0, 0.0];
        assert!(augmented(&bad, &y, &y, 2, 1e-6, 1e-6).is_nan());
    }
}
