//! `dc_motor_drive` (MODELS.md section 4, report Exercise 4): a DC motor (armature R, L and
//! constant Km: torque Km i, back-emf Km omega1) drives disk 1, joined to disk 2 by a shaft of
//! stiffness k with a linear damper b on the relative speed.
//!
//! ```text
//! v(t)       = v0 cos(omega t) exp(-beta t)
//! L i'       = v(t) - R i - Km omega1
//! J1 omega1' = Km i + k (theta2 - theta1) + b (omega2 - omega1)
//! J2 omega2' = -k (theta2 - theta1) - b (omega2 - omega1)
//! ```
//!
//! Stiff: the electrical pole near -R/L = -1e5 1/s sits beside mechanical poles of order 1 1/s.
//! The report's "5 Hz" for omega is a rate in 1/s, like beta. v(t) is smooth from t0 on, so the
//! model has no breakpoints.

use num_dual::DualNum;

use super::{BuiltIn, Constants, Equations, Model, ModelError, ModelInfo, Options, Quantity, Settings};

pub struct DcMotorDrive {
    info: ModelInfo,
    /// v0, omega, beta: amplitude, angular rate and decay rate of the supply voltage.
    v0: f64,
    omega: f64,
    beta: f64,
}

pub fn build(options: &Options, constants: &Constants) -> Result<Box<dyn Model>, ModelError> {
    let settings = Settings::new("dc_motor_drive", options, constants);
    settings.check_options(&[])?;
    let constant_specs = vec![
        Quantity::new("v0", 2.0, "V", "amplitude of the supply voltage v(t) = v0*cos(omega*t)*exp(-beta*t)"),
        Quantity::new("omega", 5.0, "rad/s", "angular rate of the supply voltage"),
        Quantity::new("beta", 0.2, "1/s", "decay rate of the supply voltage"),
    ];
    let c = settings.constants(&constant_specs)?;
    let info = ModelInfo {
        kind: "dc_motor_drive",
        title: "DC motor driving two disks joined by a flexible, damped shaft",
        states: vec![
            Quantity::new("i", 0.0, "A", "armature current"),
            Quantity::new("theta1", 0.0, "rad", "angle of disk 1 (on the motor)"),
            Quantity::new("omega1", 0.0, "rad/s", "angular speed of disk 1"),
            Quantity::new("theta2", 0.0, "rad", "angle of disk 2"),
            Quantity::new("omega2", 0.0, "rad/s", "angular speed of disk 2"),
        ],
        parameters: vec![
            Quantity::new("Km", 20.0, "N m/A", "motor constant (torque per current = back-emf per speed, V s/rad)"),
            Quantity::new("R", 200.0, "ohm", "armature resistance"),
            Quantity::new("L", 2e-3, "H", "armature inductance"),
            Quantity::new("J1", 0.5, "kg m^2", "moment of inertia of disk 1"),
            Quantity::new("J2", 0.3, "kg m^2", "moment of inertia of disk 2"),
            Quantity::new("b", 0.1, "N m s/rad", "shaft damping on the relative speed"),
            Quantity::new("k", 0.5, "N m/rad", "shaft stiffness"),
        ],
        constants: constant_specs,
        options: vec![],
        option_values: vec![],
        outputs: vec![Quantity::new("v", 0.0, "V", "supply voltage")],
    };
    Ok(BuiltIn::boxed(DcMotorDrive { info, v0: c[0], omega: c[1], beta: c[2] }))
}

impl DcMotorDrive {
    /// The supply voltage v(t) = v0 cos(omega t) exp(-beta t).
    fn supply(&self, t: f64) -> f64 {
        self.v0 * (self.omega * t).cos() * (-self.beta * t).exp()
    }
}

impl Equations for DcMotorDrive {
    fn info(&self) -> &ModelInfo {
        &self.info
    }

    fn rhs<D: DualNum<f64> + Copy>(&self, t: f64, x: &[D], p: &[D], dx: &mut [D]) {
        let (i, theta1, omega1, theta2, omega2) = (x[0], x[1], x[2], x[3], x[4]);
        let (km, r, l, j1, j2, b, k) = (p[0], p[1], p[2], p[3], p[4], p[5], p[6]);
        // Torque of the shaft on disk 1 (its reaction acts on disk 2).
        let shaft = k * (theta2 - theta1) + b * (omega2 - omega1);
        dx[0] = (-r * i - km * omega1 + self.supply(t)) / l;
        dx[1] = omega1;
        dx[2] = (km * i + shaft) / j1;
        dx[3] = omega2;
        dx[4] = -shaft / j2;
    }

    fn outputs<D: DualNum<f64> + Copy>(&self, t: f64, _x: &[D], _p: &[D], y: &mut [D]) {
        y[0] = D::from(self.supply(t));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::fd::max_rel_error;
    use nalgebra::{Complex, DMatrix};

    const DEFAULTS: [f64; 7] = [20.0, 200.0, 2e-3, 0.5, 0.3, 0.1, 0.5];

    fn model() -> Box<dyn Model> {
        build(&Options::new(), &Constants::new()).unwrap()
    }

    #[test]
    fn defaults_and_names_follow_models_md() {
        let m = model();
        let info = m.info();
        assert_eq!(info.output_names(), ["i", "theta1", "omega1", "theta2", "omega2", "v"]);
        let p: Vec<&str> = info.parameters.iter().map(|q| q.name.as_str()).collect();
        assert_eq!(p, ["Km", "R", "L", "J1", "J2", "b", "k"]);
        assert_eq!(info.default_parameters(), DEFAULTS);
        assert_eq!(info.default_x0(), [0.0; 5]);
        let c: Vec<(&str, f64)> = info.constants.iter().map(|q| (q.name.as_str(), q.default)).collect();
        assert_eq!(c, [("v0", 2.0), ("omega", 5.0), ("beta", 0.2)]);
    }

    #[test]
    fn derivatives_match_finite_differences() {
        let m = model();
        let states = [[0.0; 5], [0.01, -0.3, 1.2, 0.4, -0.8], [-0.02, 2.0, -0.5, 1.5, 0.3]];
        let params = [DEFAULTS, [16.70678, 227.9297, 2e-3, 0.5, 0.3, 0.1, 0.5], [1.0, 2.0, 0.1, 2.0, 0.7, 0.0, 3.0]];
        for x in &states {
            for p in &params {
                for t in [0.0, 1.3, 7.9] {
                    let e = max_rel_error(m.as_ref(), t, x, p);
                    assert!(e < 1e-6, "t = {t}, x = {x:?}, p = {p:?}: {e}");
                }
            }
        }
    }

    #[test]
    fn rhs_by_hand() {
        // At t = 0, v = v0 = 2. With i = 0.01, theta = (0.2, 0.5), omega = (0.1, -0.3):
        // i' = (2 - 200*0.01 - 20*0.1)/2e-3 = -1000;
        // shaft = 0.5*0.3 + 0.1*(-0.4) = 0.11; omega1' = (0.2 + 0.11)/0.5 = 0.62;
        // omega2' = -0.11/0.3.
        let m = model();
        let mut dx = [0.0; 5];
        m.rhs(0.0, &[0.01, 0.2, 0.1, 0.5, -0.3], &DEFAULTS, &mut dx);
        let expected = [-1000.0, 0.1, 0.62, -0.3, -0.11 / 0.3];
        for (a, e) in dx.iter().zip(expected) {
            assert!((a - e).abs() <= 1e-12 * e.abs().max(1.0), "{dx:?}");
        }
    }

    #[test]
    fn supply_voltage_by_hand() {
        // v(t) = 2 cos(5 t) exp(-0.2 t): 2 at t = 0; 0 at t = pi/10 (5t = pi/2); at t = 2 pi/5
        // (a full period) 2 exp(-0.08 pi).
        let m = model();
        let mut y = [0.0; 6];
        let x = [0.0; 5];
        m.outputs(0.0, &x, &DEFAULTS, &mut y);
        assert_eq!(y[5], 2.0);
        m.outputs(std::f64::consts::PI / 10.0, &x, &DEFAULTS, &mut y);
        assert!(y[5].abs() < 1e-15);
        m.outputs(2.0 * std::f64::consts::PI / 5.0, &x, &DEFAULTS, &mut y);
        assert!((y[5] - 2.0 * (-0.08 * std::f64::consts::PI).exp()).abs() < 1e-15);
    }

    #[test]
    fn eigenvalues_at_rest_match_models_md() {
        // MODELS.md section 7: -99996, -3.94804, -0.292731 +- 1.26609i, 0, quoted to 5-6 digits
        // (rounding <= 5e-6 relative), so a relative 1e-5. The zero (free rotation of the whole
        // drive) is checked to an absolute 1e-5: the eigensolver's error is eps |J| ~ 1e-11.
        let m = model();
        let mut j = DMatrix::zeros(5, 5);
        m.jacobian_x(0.0, &[0.0; 5], &DEFAULTS, &mut |r, c, v| j[(r, c)] = v);
        let computed: Vec<Complex<f64>> = j.complex_eigenvalues().iter().copied().collect();
        let expected = [
            Complex::new(-99996.0, 0.0),
            Complex::new(-3.94804, 0.0),
            Complex::new(-0.292731, 1.26609),
            Complex::new(-0.292731, -1.26609),
            Complex::new(0.0, 0.0),
        ];
        let mut used = [false; 5];
        for e in expected {
            let (best, dist) = computed
                .iter()
                .enumerate()
                .filter(|(i, _)| !used[*i])
                .map(|(i, c)| (i, (c - e).norm()))
                .fold((usize::MAX, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a });
            assert!(dist <= 1e-5 * e.norm().max(1.0), "{e} not in {computed:?}");
            used[best] = true;
        }
    }

    #[test]
    fn rejects_options_and_unknown_constants() {
        let mut o = Options::new();
        o.insert("damper".into(), crate::model::OptionValue::Text("linear".into()));
        assert!(matches!(build(&o, &Constants::new()), Err(ModelError::UnknownOption { name, .. }) if name == "damper"));
        let mut c = Constants::new();
        c.insert("Km".into(), 1.0);
        assert!(matches!(build(&Options::new(), &c), Err(ModelError::UnknownConstant { name, .. }) if name == "Km"));
        let mut c = Constants::new();
        c.insert("beta".into(), f64::NAN);
        assert!(matches!(build(&Options::new(), &c), Err(ModelError::BadConstant { name, .. }) if name == "beta"));
    }
}
