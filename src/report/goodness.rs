//! Goodness-of-fit measures of SPEC.md "Statistical conventions": RMSE in data units and MATLAB's
//! normalised fit (the information criteria come with the estimate). Samples whose data or model
//! value is not finite (skipped cells) are left out of every measure.

/// Root mean square of model - data over the samples where both are finite; NaN when none is.
pub fn rmse(data: &[f64], model: &[f64]) -> f64 {
    let (sum, n) = used(data, model).fold((0.0, 0usize), |(s, n), (y, m)| (s + (m - y) * (m - y), n + 1));
    if n == 0 {
        f64::NAN
    } else {
        (sum / n as f64).sqrt()
    }
}

/// Normalised fit in percent, as MATLAB's `compare`: 100 (1 - |y - yhat| / |y - mean(y)|) with
/// Euclidean norms over the used samples. 100 is a perfect fit, 0 is no better than the data's
/// mean, and it is negative when worse. NaN when the data are constant (the measure is undefined).
pub fn fit_percent(data: &[f64], model: &[f64]) -> f64 {
    let (sum, n) = used(data, model).fold((0.0, 0usize), |(s, n), (y, _)| (s + y, n + 1));
    if n == 0 {
        return f64::NAN;
    }
    let mean = sum / n as f64;
    let (err2, dev2) =
        used(data, model).fold((0.0, 0.0), |(e, d), (y, m)| (e + (y - m) * (y - m), d + (y - mean) * (y - mean)));
    if dev2 == 0.0 {
        return f64::NAN;
    }
    100.0 * (1.0 - (err2 / dev2).sqrt())
}

fn used<'a>(data: &'a [f64], model: &'a [f64]) -> impl Iterator<Item = (f64, f64)> + 'a {
    data.iter().zip(model).map(|(&y, &m)| (y, m)).filter(|(y, m)| y.is_finite() && m.is_finite())
}

#[cfg(test)]
mod tests {
    use super::*;

    // The hand-computed values below are exact in decimal; 1e-12 leaves room for the few
    // roundings of a sum of squares and a square root of numbers of order one.
    const TOL: f64 = 1e-12;

    #[test]
    fn rmse_by_hand() {
        // Errors 0, 0, 2: sqrt(4/3).
        assert!((rmse(&[1.0, 2.0, 3.0], &[1.0, 2.0, 5.0]) - (4.0f64 / 3.0).sqrt()).abs() < TOL);
        // A skipped cell is left out, whatever the model says there.
        assert!((rmse(&[1.0, f64::NAN, 3.0], &[2.0, 100.0, 2.0]) - 1.0).abs() < TOL);
        assert!(rmse(&[f64::NAN], &[1.0]).is_nan());
    }

    #[test]
    fn fit_percent_by_hand() {
        // y = (0, 2, 4), mean 2, |y - mean| = sqrt(8); errors (1, 0, -1), |y - yhat| = sqrt(2):
        // 100 (1 - 1/2) = 50.
        assert!((fit_percent(&[0.0, 2.0, 4.0], &[1.0, 2.0, 3.0]) - 50.0).abs() < TOL);
        assert!((fit_percent(&[0.0, f64::NAN, 2.0, 4.0], &[1.0, 7.0, 2.0, 3.0]) - 50.0).abs() < TOL);
        assert!((fit_percent(&[0.0, 2.0, 4.0], &[0.0, 2.0, 4.0]) - 100.0).abs() < TOL);
        // The data's mean itself scores 0.
        assert!(fit_percent(&[0.0, 2.0, 4.0], &[2.0, 2.0, 2.0]).abs() < TOL);
        // y = (1, 2, 3) against (1, 2, 5): |y - yhat| = 2, |y - mean| = sqrt(2), a negative fit.
        let worse = 100.0 * (1.0 - 2.0 / 2f64.sqrt());
        assert!((fit_percent(&[1.0, 2.0, 3.0], &[1.0, 2.0, 5.0]) - worse).abs() < TOL);
        assert!(fit_percent(&[3.0, 3.0], &[3.0, 3.1]).is_nan());
    }
}
