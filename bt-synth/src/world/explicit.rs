//! Explicit worlds (stub).
/// Raw explicit spec (stub).
#[derive(Clone, Debug)]
pub struct ExplicitSpec;
