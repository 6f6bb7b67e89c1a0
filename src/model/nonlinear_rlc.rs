//! Scaffolding until the model is transcribed.
use super::{Constants, Model, ModelError, Options};
pub fn build(_options: &Options, _constants: &Constants) -> Result<Box<dyn Model>, ModelError> {
    Err(ModelError::UnknownKind("nonlinear_rlc".into()))
}
