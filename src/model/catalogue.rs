//! The built-in models by name.

use super::{Constants, Model, ModelError, ModelInfo, Options};

/// Every built-in model kind, in the order `ident models` lists them.
pub const KINDS: &[&str] = &[
    "reaction_wheel",
    "nonlinear_rlc",
    "nozzle",
    "dc_motor_drive",
    "dc_motor",
    "hydraulic_loop",
    "rc_circuit",
    "rl_circuit",
];

/// Builds the model `kind` with the given options and constant overrides.
pub fn build(kind: &str, options: &Options, constants: &Constants) -> Result<Box<dyn Model>, ModelError> {
    match kind {
        "reaction_wheel" => super::reaction_wheel::build(options, constants),
        "nonlinear_rlc" => super::nonlinear_rlc::build(options, constants),
        "nozzle" => super::nozzle::build(options, constants),
        "dc_motor_drive" => super::dc_motor_drive::build(options, constants),
        "dc_motor" => super::dc_motor::build(options, constants),
        "hydraulic_loop" => super::hydraulic_loop::build(options, constants),
        "rc_circuit" => super::rc_circuit::build(options, constants),
        "rl_circuit" => super::rl_circuit::build(options, constants),
        _ => Err(ModelError::UnknownKind(kind.to_string())),
    }
}

/// The model `kind` with default options and constants, for listings.
pub fn describe(kind: &str) -> Result<ModelInfo, ModelError> {
    Ok(build(kind, &Options::new(), &Constants::new())?.info().clone())
}
