//! bt-synth: synthesis of correct-by-construction behavior trees from a finite
//! transition system, environment assumptions and a task in an LTL fragment
//! (Colledanchise, Murray, Ögren).
//!
//! The library is laid out by pipeline phase: [`spec`] reads a TOML spec, [`world`]
//! builds the transition system, [`ltl`] parses and classifies formulas, [`synth`]
//! synthesizes a [`tree`], [`codegen`] turns it into a typed Rust module for the
//! `synthesize!` macro and for build scripts ([`build`]).
#![forbid(unsafe_code)]
#![warn(missing_docs)]
// Errors carry a location and snippet for compiler-like messages; they are built only on
// the failure path, so their size costs nothing that matters.
#![allow(clippy::result_large_err)]

pub mod build;
pub mod cli;
pub mod codegen;
pub mod error;
pub mod ltl;
pub mod simulate;
pub mod source;
pub mod spec;
pub mod synth;
pub mod tree;
pub mod world;

pub use error::{Error, ErrorKind, Result};
pub use source::Source;
pub use spec::{Mode, Spec};
pub use world::World;
