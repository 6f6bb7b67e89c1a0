//! `ident`: system identification of grey-box ODE models.
//!
//! Data flows one way: `problem` (TOML + CSV, validated) -> `model` (built-in equations with
//! exact derivatives) -> `ode` (integrators, sensitivities) -> `objective` -> `estimate` ->
//! `report`; `cli` wires them together.

pub mod model;
pub mod objective;
pub mod cli;
pub mod estimate;
pub mod fit;
pub mod ode;
pub mod problem;
pub mod report;
pub mod stiffness;
