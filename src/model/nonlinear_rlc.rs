//! `nonlinear_rlc` (MODELS.md section 2): a resistor R1, a current-dependent resistor
//! R2 = R2k |i2| in series with the capacitor C, an inductor L and an optional source v(t) where
//! the switch was. Kirchhoff (report eq. 23): i1 = i2 + iL, V_R1 + V_L = 0,
//! V_L - V_R2 + v(t) - Vc = 0, with V_R1 = R1 i1 and V_R2 = R2k i2 |i2|.
//!
//! The capacitor current i2 is the unique root of R2k i2 |i2| + R1 i2 + s = 0 with
//! s = R1 iL + Vc - v(t) (for R1 > 0, R2k >= 0), written without cancellation:
//!
//! ```text
//! i2  = -2 s / (R1 + sqrt(R1^2 + 4 R2k |s|))       (= -s/R1 when R2k = 0)
//! Vc' = i2 / C
//! iL' = -R1 (i2 + iL) / L
//! ```
//!
//! This (Vc, iL) form replaces the report's second-order ODE, whose denominator can vanish and
//! which drops v(t). The source sin(2 pi f t) atan(t) is smooth, so there are no breakpoints (the
//! switch closes at t0 itself).

use std::f64::consts::PI;

use num_dual::DualNum;

use super::{
    BuiltIn, Constants, Equations, Model, ModelError, ModelInfo, OptionKind, OptionSpec, OptionValue, Options,
    Quantity, Settings,
};

/// The voltage source where the switch was.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Source {
    /// No source: the switch closes at t = 0 and the charged capacitor discharges.
    None,
    /// v(t) = sin(2 pi f t) atan(t).
    SinAtan,
}

pub struct NonlinearRlc {
    info: ModelInfo,
    source: Source,
    /// f, the source frequency.
    f: f64,
}

fn option_specs() -> Vec<OptionSpec> {
    vec![OptionSpec {
        name: "source",
        kind: OptionKind::Choice(vec!["none", "sin_atan"]),
        default: OptionValue::Text("none".into()),
        description: "voltage source where the switch was: none, or sin(2 pi f t)*atan(t)",
    }]
}

pub fn build(options: &Options, constants: &Constants) -> Result<Box<dyn Model>, ModelError> {
    let settings = Settings::new("nonlinear_rlc", options, constants);
    let option_specs = option_specs();
    settings.check_options(&option_specs)?;
    let source_word = settings.choice(&option_specs[0])?;
    let source = if source_word == "sin_atan" { Source::SinAtan } else { Source::None };
    let constant_specs = vec![Quantity::new("f", 5.0, "Hz", "frequency of the sin_atan source")];
    let c = settings.constants(&constant_specs)?;
    let info = ModelInfo {
        kind: "nonlinear_rlc",
        title: "RLC circuit with a current-dependent resistor in series with the capacitor",
        states: vec![
            Quantity::new("Vc", 1.0, "V", "capacitor voltage (charged to 1 V while the switch was open)"),
            Quantity::new("iL", 0.0, "A", "inductor current"),
        ],
        parameters: vec![
            Quantity::new("R1", 100.0, "ohm", "resistance R1"),
            Quantity::new("R2k", 10.0, "ohm/A", "slope of the current-dependent resistance R2 = R2k*|i2|"),
            Quantity::new("L", 10.0, "H", "inductance"),
            Quantity::new("C", 1e-3, "F", "capacitance"),
        ],
        constants: constant_specs,
        options: option_specs,
        option_values: vec![("source".into(), OptionValue::Text(source_word.into()))],
        outputs: vec![
            Quantity::new("i2", 0.0, "A", "capacitor current"),
            Quantity::new("VL", 0.0, "V", "inductor voltage -R1*(i2 + iL)"),
            Quantity::new("v", 0.0, "V", "source voltage"),
        ],
    };
    Ok(BuiltIn::boxed(NonlinearRlc { info, source, f: c[0] }))
}

impl NonlinearRlc {
    /// The source voltage v(t).
    fn source_voltage(&self, t: f64) -> f64 {
        match self.source {
            Source::None => 0.0,
            Source::SinAtan => (2.0 * PI * self.f * t).sin() * t.atan(),
        }
    }

    /// The capacitor current i2, the root of R2k i2 |i2| + R1 i2 + s = 0. The textbook form
    /// -sign(s) (sqrt(R1^2 + 4 R2k |s|) - R1) / (2 R2k) loses every digit as s -> 0 and divides
    /// by zero at R2k = 0; multiplying through by the conjugate gives this form, exact for both.
    fn capacitor_current<D: DualNum<f64> + Copy>(&self, t: f64, x: &[D], p: &[D]) -> D {
        let (vc, il) = (x[0], x[1]);
        let (r1, r2k) = (p[0], p[1]);
        let s = r1 * il + vc - self.source_voltage(t);
        -(s * 2.0) / (r1 + (r1 * r1 + r2k * s.abs() * 4.0).sqrt())
    }
}

impl Equations for NonlinearRlc {
    fn info(&self) -> &ModelInfo {
        &self.info
    }

    fn rhs<D: DualNum<f64> + Copy>(&self, t: f64, x: &[D], p: &[D], dx: &mut [D]) {
        let il = x[1];
        let (r1, l, c) = (p[0], p[2], p[3]);
        let i2 = self.capacitor_current(t, x, p);
        dx[0] = i2 / c;
        dx[1] = -r1 * (i2 + il) / l;
    }

    fn outputs<D: DualNum<f64> + Copy>(&self, t: f64, x: &[D], p: &[D], y: &mut [D]) {
        let il = x[1];
        let r1 = p[0];
        let i2 = self.capacitor_current(t, x, p);
        y[0] = i2;
        y[1] = -r1 * (i2 + il);
        y[2] = D::from(self.source_voltage(t));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::fd::max_rel_error;
    use nalgebra::{Complex, DMatrix};

    const SOURCES: [&str; 2] = ["none", "sin_atan"];

    fn with_source(source: &str) -> Box<dyn Model> {
        let mut o = Options::new();
        o.insert("source".into(), OptionValue::Text(source.into()));
        build(&o, &Constants::new()).unwrap()
    }

    const DEFAULTS: [f64; 4] = [100.0, 10.0, 10.0, 1e-3];

    fn eigenvalues(m: &dyn Model, t: f64, x: &[f64], p: &[f64]) -> Vec<Complex<f64>> {
        let mut j = DMatrix::zeros(2, 2);
        m.jacobian_x(t, x, p, &mut |r, c, v| j[(r, c)] = v);
        j.complex_eigenvalues().iter().copied().collect()
    }

    /// Checks a conjugate pair against `re +- im i` within `tol * |re + im i|`.
    fn assert_pair(computed: &[Complex<f64>], re: f64, im: f64, tol: f64) {
        let e = Complex::new(re, im);
        for target in [e, e.conj()] {
            assert!(
                computed.iter().any(|c| (c - target).norm() <= tol * e.norm()),
                "{target} not in {computed:?}"
            );
        }
    }

    #[test]
    fn defaults_and_names_follow_models_md() {
        let m = build(&Options::new(), &Constants::new()).unwrap();
        let info = m.info();
        assert_eq!(info.output_names(), ["Vc", "iL", "i2", "VL", "v"]);
        assert_eq!(info.default_parameters(), DEFAULTS);
        assert_eq!(info.default_x0(), [1.0, 0.0]);
        assert_eq!(info.constants[0].name, "f");
        assert_eq!(info.constants[0].default, 5.0);
        assert_eq!(info.option_values, [("source".to_string(), OptionValue::Text("none".into()))]);
    }

    #[test]
    fn derivatives_match_finite_differences() {
        // Both signs of s (and so of i2). R2k = 0 is checked by hand below: there the harness's
        // step for R2k (1e-9) makes the differences' rounding, not the derivatives, dominate.
        let states = [[1.0, 0.0], [-0.4, 0.003], [0.2, -0.05], [2.5, 0.01]];
        let params = [DEFAULTS, [50.0, 0.5, 2.0, 5e-3], [20.0, 40.0, 0.5, 1e-2]];
        for source in SOURCES {
            let m = with_source(source);
            for x in &states {
                for p in &params {
                    for t in [0.0, 0.37, 12.3] {
                        let e = max_rel_error(m.as_ref(), t, x, p);
                        assert!(e < 1e-6, "{source} at t = {t}, x = {x:?}, p = {p:?}: {e}");
                    }
                }
            }
        }
    }

    #[test]
    fn derivatives_at_r2k_zero_by_hand() {
        // At R2k = 0, i2 = -iL - (Vc - v)/R1, so di2/dVc = -1/R1, di2/diL = -1,
        // di2/dR1 = (Vc - v)/R1^2, and implicitly (R2k i2 |i2| + R1 i2 + s = 0)
        // di2/dR2k = -i2 |i2| / R1 = s |s| / R1^3. The AD values are exact up to a few
        // roundings, hence 1e-12 relative to each row's largest entry.
        let m = with_source("sin_atan");
        for (t, x) in [(0.0, [1.0, 0.0]), (0.37, [-0.4, 0.003]), (12.3, [0.2, -0.05])] {
            let (r1, l, c) = (50.0, 2.0, 5e-3);
            let p = [r1, 0.0, l, c];
            let v = (2.0 * PI * 5.0 * t).sin() * t.atan();
            let s = r1 * x[1] + x[0] - v;
            let di2 = [-1.0 / r1, -1.0, (x[0] - v) / (r1 * r1), s * s.abs() / r1.powi(3)];
            // Vc' = i2/C: row = di2/C (+ 0 for L, - i2/C^2 for C);
            // iL' = -R1 (i2 + iL)/L: row = -R1/L (di2 + diL/d.), plus the explicit R1, L terms.
            let i2 = -x[1] - (x[0] - v) / r1;
            let row_vc = [di2[0] / c, di2[1] / c, di2[2] / c, di2[3] / c, 0.0, -i2 / (c * c)];
            let row_il = [
                -r1 / l * di2[0],
                -r1 / l * (di2[1] + 1.0),
                -(i2 + x[1]) / l - r1 / l * di2[2],
                -r1 / l * di2[3],
                r1 * (i2 + x[1]) / (l * l),
                0.0,
            ];
            let mut got = [[0.0; 6]; 2];
            m.jacobian_x(t, &x, &p, &mut |r, col, val| got[r][col] = val);
            m.jacobian_p(t, &x, &p, &mut |r, col, val| got[r][2 + col] = val);
            for (row, expected) in got.iter().zip([row_vc, row_il]) {
                let size = expected.iter().fold(0.0f64, |a, e| a.max(e.abs()));
                for (g, e) in row.iter().zip(expected) {
                    assert!((g - e).abs() <= 1e-12 * size, "t = {t}, x = {x:?}: {row:?} vs {expected:?}");
                }
            }
        }
    }

    #[test]
    fn capacitor_current_solves_kirchhoff() {
        // The root must satisfy R2k i2 |i2| + R1 i2 + s = 0, which is checked here directly
        // (independent of the closed form), relative to the size of its terms.
        let m = with_source("sin_atan");
        for (t, x, p) in [
            (0.0, [1.0, 0.0], DEFAULTS),
            (0.73, [-3.0, 0.02], DEFAULTS),
            (2.1, [0.4, -0.1], [10.0, 300.0, 1.0, 1e-3]),
            (5.0, [1e-9, 0.0], DEFAULTS),
        ] {
            let mut y = [0.0; 5];
            m.outputs(t, &x, &p, &mut y);
            let (r1, r2k) = (p[0], p[1]);
            let v = (2.0 * PI * 5.0 * t).sin() * t.atan();
            let s = r1 * x[1] + x[0] - v;
            let i2 = y[2];
            let terms = [r2k * i2 * i2.abs(), r1 * i2, s];
            let size: f64 = terms.iter().map(|a| a.abs()).sum();
            assert!(terms.iter().sum::<f64>().abs() <= 1e-14 * size.max(1e-300), "t = {t}: {terms:?}");
            // VL = -R1 (i2 + iL) and, from the second Kirchhoff law, V_R1 + V_L = 0.
            assert_eq!(y[3], -r1 * (i2 + x[1]));
            assert_eq!(y[4], v);
        }
    }

    #[test]
    fn small_s_keeps_its_digits_and_r2k_zero_is_ohmic() {
        // For |s| << R1^2 / R2k the root is -s/R1 (1 + O(R2k |s| / R1^2)): at s = 1e-12 the
        // correction is ~1e-15, so i2 must equal -s/R1 to 1e-12 (relative). The textbook form
        // subtracts R1 from sqrt(R1^2 + 4e-11), which is R1 + 2e-13 known to one ulp (1.4e-14):
        // it would keep about one digit.
        let m = with_source("none");
        let mut y = [0.0; 5];
        m.outputs(0.0, &[1e-12, 0.0], &DEFAULTS, &mut y);
        assert!((y[2] + 1e-14).abs() < 1e-14 * 1e-12, "{}", y[2]);
        m.outputs(0.0, &[3.0, 0.01], &[50.0, 0.0, 1.0, 1.0], &mut y);
        // s = 50*0.01 + 3 = 3.5, i2 = -3.5/50.
        assert!((y[2] + 0.07).abs() < 1e-15, "{}", y[2]);
    }

    #[test]
    fn rhs_by_hand_at_t0() {
        // s = 1, i2 = -2 / (100 + sqrt(10040)) = -(sqrt(10040) - 100)/20 = -0.0099900199...
        let m = with_source("none");
        let mut dx = [0.0; 2];
        m.rhs(0.0, &[1.0, 0.0], &DEFAULTS, &mut dx);
        let i2 = -((10040.0f64).sqrt() - 100.0) / 20.0;
        assert!((dx[0] - i2 / 1e-3).abs() < 1e-9 * i2.abs() / 1e-3, "{dx:?}");
        assert!((dx[1] + 10.0 * i2).abs() < 1e-9 * 10.0 * i2.abs(), "{dx:?}");
    }

    #[test]
    fn eigenvalues_match_models_md() {
        // MODELS.md sections 2 and 7: -5 +- 8.6487i at t0 (Vc = 1, iL = 0), -5 +- 8.66025i at
        // rest. The figures are quoted to 5-6 digits (rounding <= 6e-6 relative), so a relative
        // 1e-5 is the finest fair tolerance.
        for source in SOURCES {
            let m = with_source(source);
            assert_pair(&eigenvalues(m.as_ref(), 0.0, &[1.0, 0.0], &DEFAULTS), -5.0, 8.6487, 1e-5);
            assert_pair(&eigenvalues(m.as_ref(), 0.0, &[0.0, 0.0], &DEFAULTS), -5.0, 8.66025, 1e-5);
        }
    }

    #[test]
    fn sin_atan_source_by_hand() {
        let m = with_source("sin_atan");
        let mut y = [0.0; 5];
        let x = [0.0, 0.0];
        // At t = (2j + 1)/20 the sine is +-1 (2 pi 5 t = (2j + 1) pi / 2), so v = +-atan(t), and
        // atan(t) = t - t^3/3 + t^5/5 - t^7/7 + ... (|t| < 1, truncation < t^9/9 ~ 4e-9 at 0.15).
        let atan_series = |t: f64| t - t.powi(3) / 3.0 + t.powi(5) / 5.0 - t.powi(7) / 7.0;
        for (t, sign) in [(0.05, 1.0), (0.15, -1.0), (0.25, 1.0)] {
            m.outputs(t, &x, &DEFAULTS, &mut y);
            assert!((y[4] - sign * atan_series(t)).abs() < t.powi(9) / 9.0 + 1e-15, "t = {t}: {}", y[4]);
        }
        // At whole seconds the sine vanishes; at t = 1.05 it is +1 and atan(1.05) = pi/4 +
        // atan(0.05/2.05) (tangent subtraction from atan(1) = pi/4).
        m.outputs(1.0, &x, &DEFAULTS, &mut y);
        assert!(y[4].abs() < 1e-14, "{}", y[4]);
        m.outputs(1.05, &x, &DEFAULTS, &mut y);
        let expected = PI / 4.0 + atan_series(0.05 / 2.05);
        assert!((y[4] - expected).abs() < 1e-12, "{} vs {expected}", y[4]);
        // Without a source v is 0 at every t.
        let none = with_source("none");
        none.outputs(0.05, &x, &DEFAULTS, &mut y);
        assert_eq!(y[4], 0.0);
    }

    #[test]
    fn source_shifts_the_equilibrium() {
        // With Vc = v(t) and iL = 0, s = 0: no current flows and the state is momentarily at rest.
        let m = with_source("sin_atan");
        let t = 0.05;
        let v = (2.0 * PI * 5.0 * t).sin() * t.atan();
        let mut dx = [1.0; 2];
        m.rhs(t, &[v, 0.0], &DEFAULTS, &mut dx);
        assert_eq!(dx, [0.0, 0.0]);
    }

    #[test]
    fn frequency_constant_is_used() {
        let mut c = Constants::new();
        c.insert("f".into(), 2.5);
        let mut o = Options::new();
        o.insert("source".into(), OptionValue::Text("sin_atan".into()));
        let m = build(&o, &c).unwrap();
        // 2 pi 2.5 t = pi/2 at t = 0.1.
        let mut y = [0.0; 5];
        m.outputs(0.1, &[0.0, 0.0], &DEFAULTS, &mut y);
        assert!((y[4] - (0.1f64).atan()).abs() < 1e-15);
    }

    #[test]
    fn rejects_bad_options_and_constants() {
        let mut o = Options::new();
        o.insert("source".into(), OptionValue::Text("square".into()));
        assert!(matches!(build(&o, &Constants::new()), Err(ModelError::BadOption { name, .. }) if name == "source"));
        let mut o = Options::new();
        o.insert("switch".into(), OptionValue::Text("open".into()));
        assert!(matches!(build(&o, &Constants::new()), Err(ModelError::UnknownOption { name, .. }) if name == "switch"));
        let mut c = Constants::new();
        c.insert("omega".into(), 1.0);
        assert!(matches!(build(&Options::new(), &c), Err(ModelError::UnknownConstant { name, .. }) if name == "omega"));
        let mut c = Constants::new();
        c.insert("f".into(), f64::INFINITY);
        assert!(matches!(build(&Options::new(), &c), Err(ModelError::BadConstant { name, .. }) if name == "f"));
    }
}
