//! bt-synth: synthesis of correct-by-construction behavior trees from a finite
//! transition system, environment assumptions and a task in an LTL fragment
//! (Colledanchise, Murray, Ögren).
//!
//! The API is flat: load a [`Spec`], [`synthesize`] a [`Tree`], [`verify`] it, then turn
//! it into a typed Rust module ([`generate_module`], or [`build::Builder`] from a build
//! script), export it for other tools ([`export_btcpp`], [`export_dot`],
//! [`export_promela`], [`tree_to_json`]), draw it ([`render_world`], [`render_tree`]) or
//! [`simulate`] it. Every size limit is a constant in [`limits`]. Any failure is an
//! [`Error`]: its [`ErrorKind`], a message, where in the spec it points, secondary
//! [`Label`]s, notes, a help line and, when there is no solution, an [`Explanation`].
//!
//! Features: `format` (default) pretty-prints generated modules with prettyplease;
//! `json` (default) has the JSON and BehaviorTree.CPP exports and their serde_json; `cli`
//! builds the `bt-synth` command. The `synthesize!` macro uses none of them.
//!
//! ```
//! use bt_synth::{synthesize, verify_synthesis, Source, Spec};
//!
//! // A corridor: reach the dock once, then visit the lab for ever, never on an obstacle.
//! let text = r#"
//! task = "G !obstacle & F dock & GF lab"
//! [world]
//! kind = "grid"
//! start = "S"
//! map = """
//! XXXXXXX
//! XS..L.X
//! XDXXXXX
//! XXXXXXX
//! """
//! [world.legend]
//! "X" = ["obstacle"]
//! "." = []
//! "S" = []
//! "D" = ["dock"]
//! "L" = ["lab"]
//! "#;
//! let spec = Spec::parse(Source::new("corridor.toml", text))?;
//! let synthesis = synthesize(&spec)?;
//! assert!(synthesis.derived.is_empty(), "no environment to assume anything about");
//!
//! // Synthesis verifies its trees already; the verifier is also there for trees from
//! // elsewhere (`bt_synth::verify`).
//! assert!(verify_synthesis(&spec, &synthesis)?.is_verified());
//!
//! // The typed module `synthesize!` expands to, and the tree for Graphviz.
//! let module = bt_synth::generate(&spec, &synthesis, &bt_synth::CodegenOptions::new("corridor"))?;
//! assert!(module.to_string().contains("mod corridor"));
//! let dot = bt_synth::export_dot(&synthesis.tree, &spec.symbols, "corridor")?;
//! assert!(dot.starts_with("digraph"));
//!
//! // A task with no solution says why, and where.
//! let never_dock = text.replace("F dock & GF lab", "F dock & G !dock");
//! let err = synthesize(&Spec::parse(Source::new("corridor.toml", never_dock))?).unwrap_err();
//! assert_eq!(err.kind, bt_synth::ErrorKind::Unsatisfiable);
//! assert_eq!(err.position().as_deref(), Some("corridor.toml:2:23"));
//! # Ok::<(), bt_synth::Error>(())
//! ```
#![forbid(unsafe_code)]
#![warn(missing_docs)]
#![warn(unreachable_pub)]

// The pipeline's inner phases: what users need is in the public modules below.
mod bdd;
mod game;
mod source;
mod spec;
mod synth;

pub mod build;
pub mod codegen;
pub mod error;
pub mod export;
pub mod files;
pub mod limits;
pub mod ltl;
pub mod render;
pub mod simulate;
pub mod tree;
pub mod verify;
pub mod world;

/// Synthesis: [`synthesize`] a spec's tree, with the environment assumptions it needs
/// beyond the declared ones ([`Derived`]) and what it cost ([`Stats`]). Every tree is
/// verified before it is returned; [`verify`](crate::verify) checks trees from elsewhere.
pub mod synthesis {
    pub use crate::synth::{synthesize, Derived, Stats, Synthesis};
}

pub use error::{Error, ErrorKind, Result};
pub use source::Source;
pub use spec::{Mode, Spec};
pub use synthesis::{synthesize, Derived, Synthesis};
pub use tree::Tree;

// The property tests' random specs, for the unit tests that compare on them: the file
// names the library `bt_synth::`, as the tests crate that shares it does.
#[cfg(test)]
extern crate self as bt_synth;
#[cfg(test)]
#[allow(dead_code, unreachable_pub)]
#[path = "../../tests/gen.rs"]
mod gen;
