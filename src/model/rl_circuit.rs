//! `rl_circuit` (MODELS.md section 6): the current through an inductor switched onto a constant
//! source through a resistor. Its closed-form solution makes it an integrators' accuracy test.
//!
//! ```text
//! i' = (V0 - R i) / L,   i(t) = V0/R + (i(0) - V0/R) exp(-R t / L)
//! ```

use num_dual::DualNum;

use super::{BuiltIn, Constants, Equations, Model, ModelError, ModelInfo, Options, Quantity, Settings};

pub struct RlCircuit {
    info: ModelInfo,
    /// V0, the source voltage.
    v0: f64,
}

pub fn build(options: &Options, constants: &Constants) -> Result<Box<dyn Model>, ModelError> {
    let settings = Settings::new("rl_circuit", options, constants);
    settings.check_options(&[])?;
    let constant_specs = vec![Quantity::new("V0", 1.0, "V", "source voltage")];
    let c = settings.constants(&constant_specs)?;
    let info = ModelInfo {
        kind: "rl_circuit",
        title: "RL circuit switched onto a constant source (closed-form check)",
        states: vec![Quantity::new("i", 0.0, "A", "inductor current")],
        parameters: vec![
            Quantity::new("R", 10.0, "ohm", "resistance"),
            Quantity::new("L", 1.0, "H", "inductance"),
        ],
        constants: constant_specs,
        options: vec![],
        option_values: vec![],
        outputs: vec![],
    };
    Ok(BuiltIn::boxed(RlCircuit { info, v0: c[0] }))
}

impl Equations for RlCircuit {
    fn info(&self) -> &ModelInfo {
        &self.info
    }

    fn rhs<D: DualNum<f64> + Copy>(&self, _t: f64, x: &[D], p: &[D], dx: &mut [D]) {
        let (i, r, l) = (x[0], p[0], p[1]);
        dx[0] = (-r * i + self.v0) / l;
    }

    fn outputs<D: DualNum<f64> + Copy>(&self, _t: f64, _x: &[D], _p: &[D], _y: &mut [D]) {}
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::fd::max_rel_error;

    #[test]
    fn defaults_and_names_follow_models_md() {
        let m = build(&Options::new(), &Constants::new()).unwrap();
        let info = m.info();
        assert_eq!(info.output_names(), ["i"]);
        assert_eq!(info.default_parameters(), [10.0, 1.0]);
        assert_eq!(info.default_x0(), [0.0]);
        assert_eq!((info.constants[0].name.as_str(), info.constants[0].default), ("V0", 1.0));
    }

    #[test]
    fn derivatives_match_finite_differences() {
        let m = build(&Options::new(), &Constants::new()).unwrap();
        for (x, p) in [([0.0], [10.0, 1.0]), ([0.07], [3.0, 0.2]), ([-2.0], [0.5, 4.0])] {
            let e = max_rel_error(m.as_ref(), 0.3, &x, &p);
            assert!(e < 1e-6, "x = {x:?}, p = {p:?}: {e}");
        }
    }

    #[test]
    fn rhs_is_the_derivative_of_the_exact_solution() {
        // i(t) = V0/R + (i0 - V0/R) exp(-R t/L) has i'(t) = -(R/L) (i0 - V0/R) exp(-R t/L); the rhs
        // at x = i(t) must equal it. Both sides are a few roundings of terms of size V0/L, so
        // 1e-13 relative to that scale.
        let mut c = Constants::new();
        c.insert("V0".into(), 2.5);
        let m = build(&Options::new(), &c).unwrap();
        let v0 = 2.5;
        for (i0, r, l) in [(0.0, 10.0, 1.0), (1.3, 4.0, 0.25), (-0.6, 0.8, 3.0)] {
            for t in [0.0, 0.05, 0.4, 2.0] {
                let decay = (-r * t / l).exp();
                let exact = v0 / r + (i0 - v0 / r) * decay;
                let slope = -(r / l) * (i0 - v0 / r) * decay;
                let mut dx = [0.0];
                m.rhs(t, &[exact], &[r, l], &mut dx);
                let scale = (v0 / l).abs() + (r * i0 / l).abs();
                assert!((dx[0] - slope).abs() < 1e-13 * scale, "i0 = {i0}, R = {r}, L = {l}, t = {t}");
            }
        }
    }

    #[test]
    fn rejects_options_and_unknown_constants() {
        let mut o = Options::new();
        o.insert("source".into(), crate::model::OptionValue::Text("none".into()));
        assert!(matches!(build(&o, &Constants::new()), Err(ModelError::UnknownOption { name, .. }) if name == "source"));
        let mut c = Constants::new();
        c.insert("V1".into(), 1.0);
        assert!(matches!(build(&Options::new(), &c), Err(ModelError::UnknownConstant { name, .. }) if name == "V1"));
    }
}
