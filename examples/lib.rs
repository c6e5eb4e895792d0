//! The paper's scenarios as spec files, for the examples and the tests.
#![forbid(unsafe_code)]
#![warn(missing_docs)]

/// The directory holding the example spec files.
pub const SPEC_DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/specs");
