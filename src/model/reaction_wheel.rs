//! `reaction_wheel` (MODELS.md section 1): two disks joined by a flexible shaft; a motor drives
//! disk 1 with a constant torque T0 from t = 0 and a damper acts on one disk.
//!
//! ```text
//! D(w)    = b w |w|  (quadratic)   or   b w  (linear)
//! theta1' = omega1
//! omega1' = ( T0 - k (theta1 - theta2) - [damper_on = disk1] D(omega1) ) / J1
//! theta2' = omega2
//! omega2' = (      k (theta1 - theta2) - [damper_on = disk2] D(omega2) ) / J2
//! ```
//!
//! The outputs `alpha1`, `alpha2` are omega1', omega2' (what the two accelerometers measure).
//! The torque acts on disk 1 (the report's eq. 19 adds it to disk 2 undivided; MODELS.md fixes
//! that). The torque is constant from t0, so the model has no breakpoints.

use num_dual::DualNum;

use super::{
    BuiltIn, Constants, Equations, Model, ModelError, ModelInfo, OptionKind, OptionSpec, OptionValue, Options,
    Quantity, Settings,
};

/// The damper's law.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Damper {
    /// D(w) = b w |w|: drag that grows with the square of the speed (the report's final choice).
    Quadratic,
    /// D(w) = b w: viscous drag (the report's first attempt).
    Linear,
}

/// The disk the damper acts on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum DamperOn {
    Disk1,
    Disk2,
}

pub struct ReactionWheel {
    info: ModelInfo,
    damper: Damper,
    damper_on: DamperOn,
    /// J1, J2: the disks' moments of inertia.
    j1: f64,
    j2: f64,
    /// T0: the motor torque on disk 1.
    t0: f64,
}

fn option_specs() -> Vec<OptionSpec> {
    vec![
        OptionSpec {
            name: "damper",
            kind: OptionKind::Choice(vec!["quadratic", "linear"]),
            default: OptionValue::Text("quadratic".into()),
            description: "damper law: b*w*|w| (quadratic) or b*w (linear)",
        },
        OptionSpec {
            name: "damper_on",
            kind: OptionKind::Choice(vec!["disk2", "disk1"]),
            default: OptionValue::Text("disk2".into()),
            description: "the disk the damper acts on",
        },
    ]
}

pub fn build(options: &Options, constants: &Constants) -> Result<Box<dyn Model>, ModelError> {
    let settings = Settings::new("reaction_wheel", options, constants);
    let option_specs = option_specs();
    settings.check_options(&option_specs)?;
    let damper_word = settings.choice(&option_specs[0])?;
    let damper_on_word = settings.choice(&option_specs[1])?;
    let damper = if damper_word == "linear" { Damper::Linear } else { Damper::Quadratic };
    let damper_on = if damper_on_word == "disk1" { DamperOn::Disk1 } else { DamperOn::Disk2 };
    let constant_specs = vec![
        Quantity::new("J1", 0.2, "kg m^2", "moment of inertia of disk 1 (driven by the motor)"),
        Quantity::new("J2", 0.1, "kg m^2", "moment of inertia of disk 2"),
        Quantity::new("T0", 0.1, "N m", "constant motor torque on disk 1 from t = 0"),
    ];
    let c = settings.constants(&constant_specs)?;
    // The damper coefficient's unit follows its law: torque per speed, or per speed squared.
    let b_unit = match damper {
        Damper::Quadratic => "N m s^2/rad^2",
        Damper::Linear => "N m s/rad",
    };
    let info = ModelInfo {
        kind: "reaction_wheel",
        title: "Two disks on a flexible shaft, motor torque on disk 1, damper on one disk",
        states: vec![
            Quantity::new("theta1", 0.0, "rad", "angle of disk 1"),
            Quantity::new("omega1", 0.0, "rad/s", "angular speed of disk 1"),
            Quantity::new("theta2", 0.0, "rad", "angle of disk 2"),
            Quantity::new("omega2", 0.0, "rad/s", "angular speed of disk 2"),
        ],
        parameters: vec![
            Quantity::new("k", 1.0, "N m/rad", "shaft stiffness"),
            Quantity::new("b", 1.0, b_unit, "damper coefficient"),
        ],
        constants: constant_specs,
        options: option_specs,
        option_values: vec![
            ("damper".into(), OptionValue::Text(damper_word.into())),
            ("damper_on".into(), OptionValue::Text(damper_on_word.into())),
        ],
        outputs: vec![
            Quantity::new("alpha1", 0.0, "rad/s^2", "angular acceleration of disk 1 (omega1')"),
            Quantity::new("alpha2", 0.0, "rad/s^2", "angular acceleration of disk 2 (omega2')"),
        ],
    };
    Ok(BuiltIn::boxed(ReactionWheel { info, damper, damper_on, j1: c[0], j2: c[1], t0: c[2] }))
}

impl ReactionWheel {
    /// The damper torque D(w) opposing the speed w.
    fn damping<D: DualNum<f64> + Copy>(&self, b: D, w: D) -> D {
        match self.damper {
            Damper::Quadratic => b * w * w.abs(),
            Damper::Linear => b * w,
        }
    }

    /// (omega1', omega2'), shared by the rhs and the accelerometer outputs.
    fn accelerations<D: DualNum<f64> + Copy>(&self, x: &[D], p: &[D]) -> (D, D) {
        let (theta1, omega1, theta2, omega2) = (x[0], x[1], x[2], x[3]);
        let (k, b) = (p[0], p[1]);
        let shaft = k * (theta1 - theta2);
        let zero = D::from(0.0);
        let (d1, d2) = match self.damper_on {
            DamperOn::Disk1 => (self.damping(b, omega1), zero),
            DamperOn::Disk2 => (zero, self.damping(b, omega2)),
        };
        let alpha1 = (-shaft - d1 + self.t0) / self.j1;
        let alpha2 = (shaft - d2) / self.j2;
        (alpha1, alpha2)
    }
}

impl Equations for ReactionWheel {
    fn info(&self) -> &ModelInfo {
        &self.info
    }

    fn rhs<D: DualNum<f64> + Copy>(&self, _t: f64, x: &[D], p: &[D], dx: &mut [D]) {
        let (alpha1, alpha2) = self.accelerations(x, p);
        dx[0] = x[1];
        dx[1] = alpha1;
        dx[2] = x[3];
        dx[3] = alpha2;
    }

    fn outputs<D: DualNum<f64> + Copy>(&self, _t: f64, x: &[D], p: &[D], y: &mut [D]) {
        let (alpha1, alpha2) = self.accelerations(x, p);
        y[0] = alpha1;
        y[1] = alpha2;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::fd::max_rel_error;
    use nalgebra::{Complex, DMatrix};

    const DAMPERS: [&str; 2] = ["quadratic", "linear"];
    const DISKS: [&str; 2] = ["disk2", "disk1"];

    fn options(damper: &str, damper_on: &str) -> Options {
        let mut o = Options::new();
        o.insert("damper".into(), OptionValue::Text(damper.into()));
        o.insert("damper_on".into(), OptionValue::Text(damper_on.into()));
        o
    }

    fn jacobian(m: &dyn Model, x: &[f64], p: &[f64]) -> DMatrix<f64> {
        let n = x.len();
        let mut j = DMatrix::zeros(n, n);
        m.jacobian_x(0.0, x, p, &mut |r, c, v| j[(r, c)] = v);
        j
    }

    /// Pairs each expected eigenvalue with the nearest unused computed one and checks it within
    /// `tol * max(|expected|, 1)`.
    fn assert_eigenvalues(j: &DMatrix<f64>, expected: &[Complex<f64>], tol: f64) {
        let computed: Vec<Complex<f64>> = j.complex_eigenvalues().iter().copied().collect();
        assert_eq!(computed.len(), expected.len());
        let mut used = vec![false; computed.len()];
        for e in expected {
            let (best, dist) = computed
                .iter()
                .enumerate()
                .filter(|(i, _)| !used[*i])
                .map(|(i, c)| (i, (c - e).norm()))
                .fold((usize::MAX, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a });
            assert!(dist <= tol * e.norm().max(1.0), "eigenvalue {e} not found in {computed:?}");
            used[best] = true;
        }
    }

    #[test]
    fn defaults_and_names_follow_models_md() {
        let m = build(&Options::new(), &Constants::new()).unwrap();
        let info = m.info();
        assert_eq!(info.output_names(), ["theta1", "omega1", "theta2", "omega2", "alpha1", "alpha2"]);
        assert_eq!(info.default_parameters(), [1.0, 1.0]);
        assert_eq!(info.default_x0(), [0.0; 4]);
        let c: Vec<(&str, f64)> = info.constants.iter().map(|q| (q.name.as_str(), q.default)).collect();
        assert_eq!(c, [("J1", 0.2), ("J2", 0.1), ("T0", 0.1)]);
        assert_eq!(
            info.option_values,
            [
                ("damper".to_string(), OptionValue::Text("quadratic".into())),
                ("damper_on".to_string(), OptionValue::Text("disk2".into()))
            ]
        );
    }

    #[test]
    fn derivatives_match_finite_differences() {
        // Negative speeds exercise the |w| branch of the quadratic damper.
        let states = [[0.3, -0.8, -0.2, 1.5], [-1.0, 2.0, 0.5, -0.7], [0.05, 0.4, 0.1, 0.25]];
        let params = [[1.0, 1.0], [3.14097, 2.71672], [0.2, 5.0]];
        for damper in DAMPERS {
            for disk in DISKS {
                let m = build(&options(damper, disk), &Constants::new()).unwrap();
                for x in &states {
                    for p in &params {
                        let e = max_rel_error(m.as_ref(), 0.7, x, p);
                        assert!(e < 1e-6, "{damper} on {disk} at x = {x:?}, p = {p:?}: {e}");
                    }
                }
            }
        }
    }

    #[test]
    fn accelerations_are_the_speed_derivatives() {
        let m = build(&options("quadratic", "disk1"), &Constants::new()).unwrap();
        let (x, p) = ([0.4, -0.6, 0.1, 0.3], [2.0, 1.5]);
        let mut dx = [0.0; 4];
        let mut y = [0.0; 6];
        m.rhs(0.0, &x, &p, &mut dx);
        m.outputs(0.0, &x, &p, &mut y);
        // By hand: omega1' = (0.1 - 2*0.3 - 1.5*(-0.6)*0.6)/0.2 = (0.1 - 0.6 + 0.54)/0.2 = 0.2,
        // omega2' = 2*0.3/0.1 = 6.
        assert!((dx[1] - 0.2).abs() < 1e-12 && (dx[3] - 6.0).abs() < 1e-12, "{dx:?}");
        assert_eq!((y[4], y[5]), (dx[1], dx[3]));
        assert_eq!((dx[0], dx[2]), (x[1], x[3]));
    }

    #[test]
    fn eigenvalues_at_rest_match_report() {
        // MODELS.md: at rest with k = 1 the eigenvalues are 0, 0, +-3.872983i (= sqrt(k/J1 + k/J2)
        // = sqrt(15)). The quadratic damper has zero slope at rest, wherever it acts. The figure
        // is quoted to 7 digits, so a relative 1e-5 covers its rounding; the double zero is a
        // Jordan block (the free rotation), whose computed eigenvalues are off by about
        // sqrt(eps * |J|) ~ 1e-7, also inside the tolerance.
        let w = 3.872983;
        let expected = [Complex::new(0.0, 0.0), Complex::new(0.0, 0.0), Complex::new(0.0, w), Complex::new(0.0, -w)];
        for disk in DISKS {
            let m = build(&options("quadratic", disk), &Constants::new()).unwrap();
            assert_eigenvalues(&jacobian(m.as_ref(), &[0.0; 4], &[1.0, 1.0]), &expected, 1e-5);
        }
        // A linear damper still damps at rest, so the figure holds for it only without damping.
        for disk in DISKS {
            let m = build(&options("linear", disk), &Constants::new()).unwrap();
            assert_eigenvalues(&jacobian(m.as_ref(), &[0.0; 4], &[1.0, 0.0]), &expected, 1e-5);
        }
    }

    #[test]
    fn linear_damper_eigenvalues_solve_the_characteristic_polynomial() {
        // With D = b w on disk 2, det(l I - J) = l (J1 J2 l^3 + J1 b l^2 + k (J1 + J2) l + k b)
        // (from (J1 l^2 + k)(J2 l^2 + b l + k) - k^2); on disk 1 the b term carries J2. So one
        // eigenvalue is 0 (the free rotation) and three solve the cubic, whose backward error
        // |q(l)| / sum |terms| is ~eps for roots computed to eps |J|: 1e-10 leaves a wide margin
        // while a wrong coefficient (an error of order 1) fails.
        let (j1, j2, k, b) = (0.2, 0.1, 1.0, 1.0);
        for (disk, jo) in [("disk2", j1), ("disk1", j2)] {
            let m = build(&options("linear", disk), &Constants::new()).unwrap();
            let eig = jacobian(m.as_ref(), &[0.0; 4], &[k, b]).complex_eigenvalues();
            let (zeros, roots): (Vec<Complex<f64>>, Vec<Complex<f64>>) = eig.iter().partition(|l| l.norm() < 1e-10);
            assert_eq!(zeros.len(), 1, "{disk}: {eig:?}");
            for l in roots {
                let terms = [l.powi(3) * j1 * j2, l * l * jo * b, l * k * (j1 + j2), Complex::new(k * b, 0.0)];
                let size: f64 = terms.iter().map(|t| t.norm()).sum();
                let residual: Complex<f64> = terms.iter().sum();
                assert!(residual.norm() / size < 1e-10, "{disk}: {l} gives {residual}");
            }
        }
    }

    #[test]
    fn terminal_speed_has_no_acceleration() {
        // At terminal speed the damper takes the whole torque: D(w) = T0, so w = sqrt(T0/b)
        // (quadratic) or T0/b (linear), and the shaft carries T0 to disk 2 only if the damper is
        // there: k (theta1 - theta2) = T0 (disk2) or 0 (disk1). MODELS.md section 7 quotes the
        // speeds at the defaults to 6 digits: 0.316228 and 0.1 rad/s (relative 1e-5).
        for (damper, quoted) in [("quadratic", 0.316228), ("linear", 0.1)] {
            for disk in DISKS {
                let m = build(&options(damper, disk), &Constants::new()).unwrap();
                let (k, b) = (m.info().default_parameters()[0], m.info().default_parameters()[1]);
                let t0 = m.info().constants[2].default;
                let w: f64 = if damper == "quadratic" { (t0 / b).sqrt() } else { t0 / b };
                assert!((w - quoted).abs() < 1e-5 * quoted, "{damper}: {w}");
                let twist = if disk == "disk2" { t0 / k } else { 0.0 };
                let mut dx = [0.0; 4];
                m.rhs(0.0, &[0.3 + twist, w, 0.3, w], &[k, b], &mut dx);
                // Terms of size T0/J2 = 1 cancel: the remainder is rounding, ~1e-16.
                assert!(dx[1].abs() < 1e-12 && dx[3].abs() < 1e-12, "{damper} on {disk}: {dx:?}");
                assert_eq!((dx[0], dx[2]), (w, w));
            }
        }
        // A reversed torque spins the wheel backwards: with T0 = -0.2 and b = 0.5, D(w) = T0
        // gives w = -sqrt(0.4) (quadratic: b w |w| keeps the sign of w) or w = -0.4 (linear).
        let mut c = Constants::new();
        c.insert("T0".into(), -0.2);
        for (damper, w) in [("quadratic", -(0.4f64).sqrt()), ("linear", -0.4)] {
            for disk in DISKS {
                let m = build(&options(damper, disk), &c).unwrap();
                let twist = if disk == "disk2" { -0.2 / 2.0 } else { 0.0 };
                let mut dx = [0.0; 4];
                m.rhs(0.0, &[twist, w, 0.0, w], &[2.0, 0.5], &mut dx);
                assert!(dx[1].abs() < 1e-12 && dx[3].abs() < 1e-12, "{damper} on {disk}: {dx:?}");
            }
        }
    }

    #[test]
    fn b_unit_follows_the_damper_law() {
        let m = build(&options("linear", "disk2"), &Constants::new()).unwrap();
        assert_eq!(m.info().parameters[1].unit, "N m s/rad");
        let m = build(&options("quadratic", "disk2"), &Constants::new()).unwrap();
        assert_eq!(m.info().parameters[1].unit, "N m s^2/rad^2");
    }

    #[test]
    fn constants_override_defaults() {
        let mut c = Constants::new();
        c.insert("T0".into(), 0.5);
        let m = build(&Options::new(), &c).unwrap();
        let mut dx = [0.0; 4];
        m.rhs(0.0, &[0.0; 4], &[1.0, 1.0], &mut dx);
        // omega1' = T0 / J1 = 0.5 / 0.2.
        assert!((dx[1] - 2.5).abs() < 1e-12);
    }

    #[test]
    fn rejects_bad_options_and_constants() {
        let bad = |o: Options| build(&o, &Constants::new()).err();
        let mut o = Options::new();
        o.insert("damper".into(), OptionValue::Text("cubic".into()));
        assert!(matches!(bad(o), Some(ModelError::BadOption { name, .. }) if name == "damper"));
        let mut o = Options::new();
        o.insert("damper_on".into(), OptionValue::Integer(2));
        assert!(matches!(bad(o), Some(ModelError::BadOption { name, .. }) if name == "damper_on"));
        let mut o = Options::new();
        o.insert("dampers".into(), OptionValue::Text("linear".into()));
        assert!(matches!(bad(o), Some(ModelError::UnknownOption { name, .. }) if name == "dampers"));
        let mut c = Constants::new();
        c.insert("J3".into(), 1.0);
        assert!(matches!(build(&Options::new(), &c), Err(ModelError::UnknownConstant { name, .. }) if name == "J3"));
        let mut c = Constants::new();
        c.insert("J1".into(), f64::NAN);
        assert!(matches!(build(&Options::new(), &c), Err(ModelError::BadConstant { name, .. }) if name == "J1"));
    }
}
