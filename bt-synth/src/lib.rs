//! bt-synth: synthesis of correct-by-construction behavior trees from a finite
//! transition system, environment assumptions and a task in an LTL fragment
//! (Colledanchise, Murray, Ögren).
//!
//! The library is laid out by pipeline phase: [`spec`] reads a TOML spec, [`world`]
//! builds the transition system, [`ltl`] parses and classifies formulas, [`synth`]
//! builds the tree ([`tree`]), [`verify`] model-checks the closed loop of a tree,
//! independently of how the tree was made, [`export`] writes the closed loop for other
//! tools, [`render`] draws SVG pictures of worlds, runs and trees, and [`codegen`] turns
//! a tree into a typed Rust module for the `synthesize!`
//! macro and for build scripts ([`build`]).
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod build;
pub mod codegen;
pub mod error;
pub mod export;
pub mod game;

pub mod fsio;
pub mod limits;
pub mod ltl;
pub mod progress;
pub mod render;
pub mod simulate;
pub mod source;
pub mod spec;
pub mod synth;
pub mod tree;
pub mod verify;
pub mod world;

// The command's module (`src/bin/bt-synth/cli.rs`) names the library `bt_synth::`; it is
// compiled here too for the unit tests of the export and render commands.
extern crate self as bt_synth;
#[cfg(test)]
#[allow(dead_code)]
#[path = "bin/bt-synth/cli.rs"]
mod cli;

pub use error::{Error, ErrorKind, Result};
pub use source::Source;
pub use spec::{Mode, Spec};
pub use world::World;
