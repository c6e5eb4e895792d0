//! bt-synth: synthesis of correct-by-construction behavior trees from a finite
//! transition system, environment assumptions and a task in an LTL fragment
//! (Colledanchise, Murray, Ögren).
//!
//! The root holds the pipeline's main path: load a [`Spec`] (from a file, or a
//! [`Source`] string; its [`Mode`] says whether missing assumptions may be derived),
//! [`synthesize`] it into a [`Synthesis`] (the [`Tree`] and the [`Derived`] assumptions),
//! and read any failure as an [`Error`] with its [`ErrorKind`] ([`Result`] is its
//! alias). Everything else lives in a module, under a name that needs no renaming:
//!
//! - [`synthesis`]: the same [`synthesize`], [`Synthesis`], [`Derived`], and its
//!   [`Stats`](synthesis::Stats);
//! - [`verify`]: the exhaustive checker of a closed loop ([`verify::verify`],
//!   [`verify::verify_synthesis`]) and its [`Verdict`](verify::Verdict);
//! - [`simulate`]: closed-loop runs against a simulated environment;
//! - [`codegen`]: the typed Rust module `synthesize!` expands to; [`build`]: the same
//!   from a build script;
//! - [`export`]: one module per other tool's format ([`export::btcpp`],
//!   [`export::dot`], [`export::json`], [`export::promela`]), each with an `export`
//!   function; [`render`]: SVG pictures of the world, a run or the tree;
//! - [`tree`], [`ltl`], [`world`]: the IR and its interpreter, formulas and their parts,
//!   the transition system; [`error`]: the parts of an [`Error`] (locations, labels, the
//!   explanation of no solution);
//! - [`limits`]: every size limit; [`files`]: the capped reads and safe writes the
//!   library and the `bt-synth` command share.
//!
//! Features: `format` (default) pretty-prints generated modules with prettyplease;
//! `json` (default) has the JSON and BehaviorTree.CPP exports and their serde_json; `cli`
//! builds the `bt-synth` command. The `synthesize!` macro uses none of them.
//!
//! ```
//! use bt_synth::export::dot;
//! use bt_synth::verify::verify_synthesis;
//! use bt_synth::{codegen, synthesize, Source, Spec};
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
//! // elsewhere (`bt_synth::verify::verify`).
//! assert!(verify_synthesis(&spec, &synthesis)?.is_verified());
//!
//! // The typed module `synthesize!` expands to, and the tree for Graphviz.
//! let module = codegen::generate(&spec, &synthesis, &codegen::Options::new("corridor"))?;
//! assert!(module.to_string().contains("mod corridor"));
//! let graph = dot::export(&synthesis.tree, &spec.symbols, "corridor")?;
//! assert!(graph.starts_with("digraph"));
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

pub mod synthesis {
    //! Synthesis: [`synthesize`] a spec's tree, with the environment assumptions it
    //! needs beyond the declared ones ([`Derived`]) and what it cost ([`Stats`]). Every
    //! tree is verified before it is returned; [`crate::verify`] checks trees from
    //! elsewhere.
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
