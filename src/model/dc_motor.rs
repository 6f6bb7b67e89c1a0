//! `dc_motor` (MODELS.md section 4, report Question 2 part 2, eq. 8): a DC motor alone, driving
//! one inertia against a viscous load and a load torque.
//!
//! ```text
//! L i'     = e1 - R i - K omega
//! J omega' = K i - b omega - TL
//! ```
//!
//! The report derives K = 2 N r B l (N turns of length l at radius r in a field B); the model
//! takes K itself. With TL = 0 the steady state is omega = K e1 / (R b + K^2), i = b omega / K.
//! e1 is applied from t0 and held, so there are no breakpoints. The defaults are the classic
//! textbook DC-motor speed example.

use num_dual::DualNum;

use super::{BuiltIn, Constants, Equations, Model, ModelError, ModelInfo, Options, Quantity, Settings};

pub struct DcMotor {
    info: ModelInfo,
    /// e1, the armature voltage applied from t = 0.
    e1: f64,
    /// TL, the load torque.
    tl: f64,
}

pub fn build(options: &Options, constants: &Constants) -> Result<Box<dyn Model>, ModelError> {
    let settings = Settings::new("dc_motor", options, constants);
    settings.check_options(&[])?;
    let constant_specs = vec![
        Quantity::new("e1", 1.0, "V", "armature voltage applied from t = 0"),
        Quantity::new("TL", 0.0, "N m", "load torque"),
    ];
    let c = settings.constants(&constant_specs)?;
    let info = ModelInfo {
        kind: "dc_motor",
        title: "DC motor driving one inertia against a viscous load",
        states: vec![
            Quantity::new("i", 0.0, "A", "armature current"),
            Quantity::new("omega", 0.0, "rad/s", "angular speed of the rotor"),
        ],
        parameters: vec![
            Quantity::new("R", 1.0, "ohm", "armature resistance"),
            Quantity::new("L", 0.5, "H", "armature inductance"),
            Quantity::new("K", 0.01, "N m/A", "motor constant (torque per current = back-emf per speed, V s/rad)"),
            Quantity::new("J", 0.01, "kg m^2", "moment of inertia of the rotor and load"),
            Quantity::new("b", 0.1, "N m s", "viscous friction coefficient"),
        ],
        constants: constant_specs,
        options: vec![],
        option_values: vec![],
        outputs: vec![
            Quantity::new("torque", 0.0, "N m", "motor torque K*i"),
            Quantity::new("emf", 0.0, "V", "back-emf K*omega"),
        ],
    };
    Ok(BuiltIn::boxed(DcMotor { info, e1: c[0], tl: c[1] }))
}

impl Equations for DcMotor {
    fn info(&self) -> &ModelInfo {
        &self.info
    }

    fn rhs<D: DualNum<f64> + Copy>(&self, _t: f64, x: &[D], p: &[D], dx: &mut [D]) {
        let (i, omega) = (x[0], x[1]);
        let (r, l, k, j, b) = (p[0], p[1], p[2], p[3], p[4]);
        dx[0] = (-r * i - k * omega + self.e1) / l;
        dx[1] = (k * i - b * omega - self.tl) / j;
    }

    fn outputs<D: DualNum<f64> + Copy>(&self, _t: f64, x: &[D], p: &[D], y: &mut [D]) {
        let k = p[2];
        y[0] = k * x[0];
        y[1] = k * x[1];
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::fd::max_rel_error;
    use nalgebra::{Complex, DMatrix};

    const DEFAULTS: [f64; 5] = [1.0, 0.5, 0.01, 0.01, 0.1];

    fn model() -> Box<dyn Model> {
        build(&Options::new(), &Constants::new()).unwrap()
    }

    #[test]
    fn defaults_and_names_follow_models_md() {
        let m = model();
        let info = m.info();
        assert_eq!(info.output_names(), ["i", "omega", "torque", "emf"]);
        let p: Vec<&str> = info.parameters.iter().map(|q| q.name.as_str()).collect();
        assert_eq!(p, ["R", "L", "K", "J", "b"]);
        assert_eq!(info.default_parameters(), DEFAULTS);
        assert_eq!(info.default_x0(), [0.0, 0.0]);
        let c: Vec<(&str, f64)> = info.constants.iter().map(|q| (q.name.as_str(), q.default)).collect();
        assert_eq!(c, [("e1", 1.0), ("TL", 0.0)]);
    }

    #[test]
    fn derivatives_match_finite_differences() {
        let mut loaded = Constants::new();
        loaded.insert("TL".into(), 0.003);
        for constants in [Constants::new(), loaded] {
            let m = build(&Options::new(), &constants).unwrap();
            for x in [[0.0, 0.0], [0.6, -0.05], [-1.2, 0.3]] {
                for p in [DEFAULTS, [2.0, 0.1, 0.05, 0.002, 0.01], [0.3, 1.5, 1.0, 0.5, 0.0]] {
                    let e = max_rel_error(m.as_ref(), 0.4, &x, &p);
                    assert!(e < 1e-6, "x = {x:?}, p = {p:?}: {e}");
                }
            }
        }
    }

    #[test]
    fn rhs_and_outputs_by_hand() {
        // i = 0.5, omega = 2: i' = (1 - 0.5 - 0.02)/0.5 = 0.96; omega' = (0.005 - 0.2)/0.01 = -19.5;
        // torque = 0.005, emf = 0.02.
        let m = model();
        let (x, mut dx, mut y) = ([0.5, 2.0], [0.0; 2], [0.0; 4]);
        m.rhs(0.0, &x, &DEFAULTS, &mut dx);
        m.outputs(0.0, &x, &DEFAULTS, &mut y);
        assert!((dx[0] - 0.96).abs() < 1e-14 && (dx[1] + 19.5).abs() < 1e-12, "{dx:?}");
        assert!((y[2] - 0.005).abs() < 1e-17 && (y[3] - 0.02).abs() < 1e-17, "{y:?}");
    }

    #[test]
    fn steady_state_matches_models_md() {
        // MODELS.md section 7 quotes omega = 0.0999000999 rad/s, i = 0.999000999 A (10 digits):
        // the closed form K e1 / (R b + K^2) = 0.01/0.1001 must agree to the quoted rounding, and
        // the rhs vanish there up to the rounding of the figures (5e-11 relative) times the size
        // of the terms (e1/L = 2 in i', K i / J = 1 in omega').
        let m = model();
        let (r, k, b, e1): (f64, f64, f64, f64) = (1.0, 0.01, 0.1, 1.0);
        let omega = k * e1 / (r * b + k * k);
        assert!((omega - 0.0999000999).abs() < 1e-10 * 0.1);
        assert!((b * omega / k - 0.999000999).abs() < 1e-9);
        let mut dx = [1.0; 2];
        m.rhs(0.0, &[0.999000999, 0.0999000999], &DEFAULTS, &mut dx);
        assert!(dx[0].abs() < 1e-9 && dx[1].abs() < 1e-9, "{dx:?}");
        // The exact steady state: zero to rounding.
        m.rhs(0.0, &[b * omega / k, omega], &DEFAULTS, &mut dx);
        assert!(dx[0].abs() < 1e-14 && dx[1].abs() < 1e-14, "{dx:?}");
    }

    #[test]
    fn load_torque_is_used() {
        let mut c = Constants::new();
        c.insert("TL".into(), 0.001);
        let m = build(&Options::new(), &c).unwrap();
        let mut dx = [0.0; 2];
        m.rhs(0.0, &[0.0, 0.0], &DEFAULTS, &mut dx);
        // omega' = -TL / J = -0.1; i' = e1 / L = 2.
        assert!((dx[1] + 0.1).abs() < 1e-15 && (dx[0] - 2.0).abs() < 1e-15, "{dx:?}");
    }

    #[test]
    fn eigenvalues_match_models_md() {
        // MODELS.md section 7: -2.002500782, -9.997499218 (10 digits; 1e-5 relative is loose
        // for a 2x2 but the uniform tolerance of the quoted figures' tests). The trace -R/L - b/J =
        // -12 and determinant (R b + K^2)/(L J) = 20.02 check the pair independently of rounding.
        let m = model();
        let mut j = DMatrix::zeros(2, 2);
        m.jacobian_x(0.0, &[0.3, 0.1], &DEFAULTS, &mut |r, c, v| j[(r, c)] = v);
        let eig: Vec<Complex<f64>> = j.complex_eigenvalues().iter().copied().collect();
        for e in [-2.002500782, -9.997499218] {
            assert!(eig.iter().any(|c| (c - Complex::new(e, 0.0)).norm() <= 1e-5 * e.abs()), "{e} not in {eig:?}");
        }
        assert!((j.trace() + 12.0).abs() < 1e-12);
        assert!((j.determinant() - 20.02).abs() < 1e-11);
    }

    #[test]
    fn rejects_options_and_unknown_constants() {
        let mut o = Options::new();
        o.insert("nodes".into(), crate::model::OptionValue::Integer(2));
        assert!(matches!(build(&o, &Constants::new()), Err(ModelError::UnknownOption { name, .. }) if name == "nodes"));
        let mut c = Constants::new();
        c.insert("e2".into(), 1.0);
        assert!(matches!(build(&Options::new(), &c), Err(ModelError::UnknownConstant { name, .. }) if name == "e2"));
    }
}
