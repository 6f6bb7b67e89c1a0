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

/// The Ljung-Box portmanteau test of a residual series for autocorrelation (Ljung & Box 1978,
/// "On a measure of lack of fit in time series models", Biometrika 65): with rho_k the sample
/// autocorrelation at lag k of the finite residuals in time order, n of them,
/// Q = n (n + 2) sum_{k=1..h} rho_k^2 / (n - k), chi-square with h degrees of freedom for white
/// residuals. Correlated residuals mean structure the model does not explain, and standard errors
/// from J'J that are too small. h = min(20, n / 5), as is usual for a few hundred samples.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Whiteness {
    pub lags: usize,
    pub q: f64,
    pub p_value: f64,
    /// p >= 0.05: no autocorrelation detected at the 5% level.
    pub white: bool,
}

/// The test of `residuals` (non-finite values, skipped cells, are left out); None for fewer than
/// 10 residuals or a constant series.
pub fn ljung_box(residuals: &[f64]) -> Option<Whiteness> {
    let n = residuals.iter().filter(|v| v.is_finite()).count();
    if n < 10 {
        return None;
    }
    let lags = (n / 5).min(20);
    let (rho, _) = autocorrelation(residuals, lags)?;
    let q = (1..=lags).map(|k| rho[k] * rho[k] / (n - k) as f64).sum::<f64>() * (n * (n + 2)) as f64;
    let p_value = chi_square_sf(q, lags as f64);
    Some(Whiteness { lags, q, p_value, white: p_value >= 0.05 })
}

/// Lags of the residual autocorrelation plot, as MATLAB's `resid` shows by default.
pub const ACF_LAGS: usize = 25;
/// The two-sided 99% normal quantile: the band +-2.576/sqrt(n) that the sample autocorrelation of
/// n white residuals stays inside at each lag 99% of the time (Bartlett 1946; MATLAB's `resid`).
pub const ACF_Z99: f64 = 2.575_829_303_548_901;

/// The sample autocorrelation rho_0 = 1, rho_1, ..., rho_max_lag of the finite residuals in
/// time order (biased estimator: each lag's sum over n, so the sequence is positive definite, as
/// in Ljung-Box above), with their count n. None for fewer than two residuals or a constant series;
/// lags beyond n - 1 are left out.
pub fn autocorrelation(residuals: &[f64], max_lag: usize) -> Option<(Vec<f64>, usize)> {
    let r: Vec<f64> = residuals.iter().copied().filter(|v| v.is_finite()).collect();
    let n = r.len();
    if n < 2 {
        return None;
    }
    let mean = r.iter().sum::<f64>() / n as f64;
    let centred: Vec<f64> = r.iter().map(|v| v - mean).collect();
    let c0: f64 = centred.iter().map(|v| v * v).sum();
    if !(c0 > 0.0) {
        return None;
    }
    let rho = (0..=max_lag.min(n - 1))
        .map(|k| centred[k..].iter().zip(&centred).map(|(a, b)| a * b).sum::<f64>() / c0)
        .collect();
    Some((rho, n))
}

/// The sample cross-correlation r_eu(k) = sum_t e_(t+k) u_t / sqrt(sum e^2 sum u^2) of residuals
/// e and an input u sampled at the same times (both centred; pairs with a non-finite member left
/// out), for k = -max_lag .. max_lag: a positive k is the input leading the residuals, as in
/// MATLAB's `resid`. Residuals independent of the input stay inside +-2.576/sqrt(n) at each lag
/// 99% of the time; outside it, the model misses part of the input's effect (at positive lags)
/// or the input is fed back from the output (at negative ones). None with fewer than two pairs
/// or a constant series.
pub fn cross_correlation(residuals: &[f64], input: &[f64], max_lag: usize) -> Option<(Vec<(i64, f64)>, usize)> {
    let pairs: Vec<(f64, f64)> = residuals.iter().zip(input).filter(|(e, u)| e.is_finite() && u.is_finite()).map(|(e, u)| (*e, *u)).collect();
    let n = pairs.len();
    if n < 2 {
        return None;
    }
    let (me, mu) = pairs.iter().fold((0.0, 0.0), |(a, b), (e, u)| (a + e, b + u));
    let (me, mu) = (me / n as f64, mu / n as f64);
    let e: Vec<f64> = pairs.iter().map(|p| p.0 - me).collect();
    let u: Vec<f64> = pairs.iter().map(|p| p.1 - mu).collect();
    let norm = (e.iter().map(|v| v * v).sum::<f64>() * u.iter().map(|v| v * v).sum::<f64>()).sqrt();
    if !(norm > 0.0) {
        return None;
    }
    let lag = max_lag.min(n - 1) as i64;
    let r = (-lag..=lag)
        .map(|k| {
            let s: f64 = if k >= 0 {
                e[k as usize..].iter().zip(&u).map(|(a, b)| a * b).sum()
            } else {
                u[(-k) as usize..].iter().zip(&e).map(|(a, b)| a * b).sum()
            };
            (k, s / norm)
        })
        .collect();
    Some((r, n))
}

/// P(X > x) for X chi-square with k degrees of freedom: the regularised upper incomplete gamma
/// function Q(k/2, x/2), by its series below a + 1 and its continued fraction above (Press et
/// al., "Numerical Recipes", 3rd ed., section 6.2), to about 1e-14.
pub fn chi_square_sf(x: f64, k: f64) -> f64 {
    let (a, x) = (0.5 * k, 0.5 * x);
    if x <= 0.0 {
        return 1.0;
    }
    let log_prefactor = a * x.ln() - x - ln_gamma(a);
    if x < a + 1.0 {
        // P(a, x) = e^-x x^a / Gamma(a + 1) sum x^n / ((a + 1) .. (a + n)).
        let (mut term, mut sum, mut ap) = (1.0 / a, 1.0 / a, a);
        for _ in 0..1000 {
            ap += 1.0;
            term *= x / ap;
            sum += term;
            if term.abs() < sum.abs() * 1e-16 {
                break;
            }
        }
        1.0 - sum * log_prefactor.exp()
    } else {
        // Q(a, x) by the modified Lentz evaluation of its continued fraction.
        let tiny = 1e-300;
        let mut b = x + 1.0 - a;
        let mut c = 1.0 / tiny;
        let mut d = 1.0 / b;
        let mut h = d;
        for i in 1..1000 {
            let an = -(i as f64) * (i as f64 - a);
            b += 2.0;
            d = an * d + b;
            if d.abs() < tiny {
                d = tiny;
            }
            c = b + an / c;
            if c.abs() < tiny {
                c = tiny;
            }
            d = 1.0 / d;
            let delta = d * c;
            h *= delta;
            if (delta - 1.0).abs() < 1e-16 {
                break;
            }
        }
        log_prefactor.exp() * h
    }
}

/// ln Gamma(x) for x > 0, Lanczos' approximation with g = 7 and nine terms (about 1e-15).
fn ln_gamma(x: f64) -> f64 {
    const G: f64 = 7.0;
    const C: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    if x < 0.5 {
        // Reflection: Gamma(x) Gamma(1 - x) = pi / sin(pi x).
        return (std::f64::consts::PI / (std::f64::consts::PI * x).sin()).ln() - ln_gamma(1.0 - x);
    }
    let x = x - 1.0;
    let t = x + G + 0.5;
    let series = C[1..].iter().enumerate().fold(C[0], |s, (i, c)| s + c / (x + i as f64 + 1.0));
    0.5 * (2.0 * std::f64::consts::PI).ln() + (x + 0.5) * t.ln() - t + series.ln()
}

fn used<'a>(data: &'a [f64], model: &'a [f64]) -> impl Iterator<Item = (f64, f64)> + 'a {
    data.iter().zip(model).map(|(&y, &m)| (y, m)).filter(|(y, m)| y.is_finite() && m.is_finite())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cross_correlation_finds_the_lag_of_a_delayed_input() {
        // e_t = u_(t-3) for a white-ish u: r_eu peaks at lag +3 with value close to 1 (the
        // overlap is n - 3 of n terms), and is small elsewhere.
        let mut next = crate::test_support::sequence(5);
        let u: Vec<f64> = (0..400).map(|_| next()).collect();
        let e: Vec<f64> = (0..400).map(|t| if t >= 3 { u[t - 3] } else { 0.0 }).collect();
        let (r, n) = cross_correlation(&e, &u, 25).expect("defined");
        assert_eq!((n, r.len()), (400, 51));
        let (k, peak) = r.iter().copied().fold((0, f64::MIN), |a, b| if b.1 > a.1 { b } else { a });
        assert_eq!(k, 3);
        assert!(peak > 0.98, "{peak}");
        let band = ACF_Z99 / 20.0;
        assert!(r.iter().filter(|(k, _)| *k != 3).all(|(_, v)| v.abs() < 2.0 * band), "{r:?}");
        // Input leading (k > 0) against the output fed back (k < 0): the mirror image.
        let (m, _) = cross_correlation(&u, &e, 25).expect("defined");
        assert_eq!(m.iter().copied().fold((0, f64::MIN), |a, b| if b.1 > a.1 { b } else { a }).0, -3);
        assert!(cross_correlation(&[1.0, 1.0], &[0.0, 1.0], 5).is_none());
    }

    #[test]
    fn autocorrelation_of_known_series() {
        // Alternating +-1: rho_k = (-1)^k (n - k) / n exactly (mean 0, each lag's n - k products
        // are all (-1)^k).
        let alt: Vec<f64> = (0..10).map(|i| if i % 2 == 0 { 1.0 } else { -1.0 }).collect();
        let (rho, n) = autocorrelation(&alt, 25).expect("defined");
        assert_eq!((n, rho.len()), (10, 10));
        for (k, r) in rho.iter().enumerate() {
            let expected = if k % 2 == 0 { 1.0 } else { -1.0 } * (10 - k) as f64 / 10.0;
            assert!((r - expected).abs() < 1e-12, "lag {k}: {r}");
        }
        // Skipped cells are left out; a constant series has no autocorrelation.
        let with_gap = [1.0, f64::NAN, -1.0, 1.0, -1.0, 1.0, -1.0, 1.0, -1.0, 1.0, -1.0];
        assert_eq!(autocorrelation(&with_gap, 3).map(|r| r.0), autocorrelation(&alt, 3).map(|r| r.0));
        assert!(autocorrelation(&[2.0; 8], 5).is_none());
    }
    use rand::rngs::StdRng;
    use rand::SeedableRng;
    use rand_distr::{Distribution, Normal};

    /// Known values: chi-square(k) 0.95 quantiles (scipy.stats.chi2.ppf(0.95, k), the tables'
    /// 3.841, 5.991, 18.31, 31.41), k = 2 where the tail is exactly exp(-x/2), and ln Gamma at
    /// integers and at 1/2 (ln sqrt(pi)).
    #[test]
    fn chi_square_tail_matches_tables_and_closed_forms() {
        for (x, k) in [(3.841_458_820_694_124, 1.0), (5.991_464_547_107_979, 2.0), (18.307_038_053_275_146, 10.0), (31.410_432_844_230_918, 20.0)] {
            assert!((chi_square_sf(x, k) - 0.05).abs() < 1e-12, "k = {k}: {}", chi_square_sf(x, k));
        }
        for x in [0.1f64, 1.0, 2.9, 3.1, 10.0, 60.0] {
            let exact = (-0.5 * x).exp();
            assert!((chi_square_sf(x, 2.0) - exact).abs() <= 1e-13 * exact.max(1e-300) + 1e-16, "x = {x}");
        }
        assert_eq!(chi_square_sf(0.0, 3.0), 1.0);
        for (n, f) in [(1.0, 1.0), (2.0, 1.0), (5.0, 24.0), (11.0, 3628800.0)] {
            assert!((ln_gamma(n) - f64::ln(f)).abs() < 1e-13, "ln Gamma({n})");
        }
        assert!((ln_gamma(0.5) - std::f64::consts::PI.sqrt().ln()).abs() < 1e-14);
    }

    /// White Gaussian residuals: over 400 series of 300 the mean of Q is the chi-square mean h
    /// = 20 (within 4 standard errors, sqrt(2h / 400) each) and the test rejects at about its
    /// 5% level (within 4 binomial standard errors); an AR(1) series with coefficient 0.6 is
    /// rejected far beyond any doubt.
    #[test]
    fn ljung_box_has_its_level_on_white_noise_and_rejects_correlated_residuals() {
        let normal = Normal::new(0.0, 1.0).unwrap();
        let (m, n) = (400usize, 300usize);
        let (mut sum_q, mut rejected) = (0.0, 0usize);
        for seed in 0..m as u64 {
            let mut rng = StdRng::seed_from_u64(seed);
            let r: Vec<f64> = (0..n).map(|_| normal.sample(&mut rng)).collect();
            let w = ljung_box(&r).unwrap();
            assert_eq!(w.lags, 20);
            sum_q += w.q;
            rejected += usize::from(!w.white);
        }
        let mean_q = sum_q / m as f64;
        assert!((mean_q - 20.0).abs() <= 4.0 * (40.0 / m as f64).sqrt(), "mean Q {mean_q}");
        let rate = rejected as f64 / m as f64;
        assert!((rate - 0.05).abs() <= 4.0 * (0.05 * 0.95 / m as f64).sqrt(), "rejection rate {rate}");

        let mut rng = StdRng::seed_from_u64(99);
        let mut x = 0.0;
        let ar: Vec<f64> = (0..n)
            .map(|_| {
                x = 0.6 * x + normal.sample(&mut rng);
                x
            })
            .collect();
        let w = ljung_box(&ar).unwrap();
        assert!(!w.white && w.p_value < 1e-10, "{w:?}");
        // Skipped cells are left out; too short or constant series have no test.
        let mut gappy = ar.clone();
        gappy[5] = f64::NAN;
        assert_eq!(ljung_box(&gappy).unwrap().lags, 20);
        assert!(ljung_box(&[1.0; 50]).is_none() && ljung_box(&ar[..9]).is_none());
    }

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
