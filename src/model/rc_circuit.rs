//! `rc_circuit` (MODELS.md section 6): a capacitor charged through a resistor from a constant
//! source. Its closed-form solution makes it the integrators' accuracy test.
//!
//! ```text
//! Vc' = (V0 - Vc) / (R C),   Vc(t) = V0 + (Vc(0) - V0) exp(-t / (R C))
//! ```

use num_dual::DualNum;

use super::{BuiltIn, Constants, Equations, Model, ModelError, ModelInfo, Options, Quantity, Settings};

pub struct RcCircuit {
    info: ModelInfo,
    /// V0, the source voltage.
    v0: f64,
}

pub fn build(options: &Options, constants: &Constants) -> Result<Box<dyn Model>, ModelError> {
    let settings = Settings::new("rc_circuit", options, constants);
    settings.check_options(&[])?;
    let constant_specs = vec![Quantity::new("V0", 1.0, "V", "source voltage")];
    let c = settings.constants(&constant_specs)?;
    let info = ModelInfo {
        kind: "rc_circuit",
        title: "RC circuit charged from a constant source (closed-form check)",
        states: vec![Quantity::new("Vc", 0.0, "V", "capacitor voltage")],
        parameters: vec![
            Quantity::new("R", 1000.0, "ohm", "resistance"),
            Quantity::new("C", 1e-3, "F", "capacitance"),
        ],
        constants: constant_specs,
        options: vec![],
        option_values: vec![],
        outputs: vec![],
    };
    Ok(BuiltIn::boxed(RcCircuit { info, v0: c[0] }))
}

impl Equations for RcCircuit {
    fn info(&self) -> &ModelInfo {
        &self.info
    }

    fn rhs<D: DualNum<f64> + Copy>(&self, _t: f64, x: &[D], p: &[D], dx: &mut [D]) {
        let (vc, r, c) = (x[0], p[0], p[1]);
        dx[0] = (-vc + self.v0) / (r * c);
    }

    fn outputs<D: DualNum<f64> + Copy>(&self, _t: f64, _x: &[D], _p: &[D], _y: &mut [D]) {}
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::fd::max_rel_error;

    #[test]
    fn derivatives_match_finite_differences() {
        let m = build(&Options::new(), &Constants::new()).unwrap();
        for (x, p) in [([0.0], [1000.0, 1e-3]), ([0.7], [50.0, 2e-2]), ([-3.0], [1.0, 1.0])] {
            assert!(max_rel_error(m.as_ref(), 0.3, &x, &p) < 1e-6);
        }
    }

    #[test]
    fn rejects_unknown_constant() {
        let mut c = Constants::new();
        c.insert("V1".into(), 1.0);
        assert!(matches!(build(&Options::new(), &c), Err(ModelError::UnknownConstant { .. })));
    }
}
