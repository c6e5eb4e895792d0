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

// The pipeline, by phase; private: what users need is re-exported below.
mod bdd;
mod codegen;
mod error;
mod export;
mod fsio;
mod game;
mod ltl;
mod progress;
mod render;
mod simulate;
mod source;
mod spec;
mod synth;
mod tree;
mod verify;
mod world;

pub mod build;
pub mod limits;

// The spec: world, propositions, assumptions, task.
pub use ltl::{
    parse_assumptions, parse_task, AssumptionPart, BoolExpr, Conjunct, Prop, Symbols, TaskPart,
};
pub use source::Source;
pub use spec::{Mode, Spec};
pub use world::{draw_path, Layout, World, STAY};

// Synthesis, and what it says when there is no solution.
pub use error::{Error, ErrorKind, Explanation, Label, Location, PlayStep, Result};
pub use synth::{synthesize, Derived, Stats, Synthesis};

// The tree IR and its interpreter (`bt-synth-runtime`'s node semantics).
pub use bt_runtime::{Status, TreeError};
pub use tree::{
    Action, Condition, Entry, Flag, Machine, Memory, MoveTable, Node, NodeId, Region, TickOutcome,
    Tree,
};

// The verifier.
pub use verify::{
    assumption_text, assumptions_of, verify, verify_synthesis, Counterexample,
    Stats as VerifyStats, Step as TraceStep, Vacuity, VacuityKind, Verdict, ViolationKind,
};

// Code generation (the module `synthesize!` and the build script's `Builder` write).
pub use codegen::{
    format as format_module, generate, generate_module, Options as CodegenOptions, SpecInput,
};

// Exports to other tools, pictures, simulation.
#[cfg(feature = "json")]
pub use export::btcpp::btcpp as export_btcpp;
#[cfg(feature = "json")]
pub use export::btcpp::{
    tree_id as btcpp_tree_id, Btcpp, Options as BtcppOptions, Sidecar as BtcppSidecar,
};
pub use export::dot::dot as export_dot;
#[cfg(feature = "json")]
pub use export::json::{tree_from_json, tree_to_json, TreeJson, SCHEMA as JSON_SCHEMA};
pub use export::promela::{promela as export_promela, promela_tree as export_promela_tree};
pub use render::{tree as render_tree, world as render_world};
pub use render::{Overlay, PathKind};
pub use simulate::{simulate, Run, Step as SimStep, Strategy};

/// Unstable plumbing for this workspace's own crates (the `bt-synth` command, the
/// `synthesize!` macro, the tests): not part of the API, may change in any release.
///
/// It holds the command's file handling (display names, capped reads, atomic writes),
/// its progress line and self-check switch, its JSON envelope, the macro's spec-path
/// resolution and module naming, and the simulator's seeded generator, which the tests
/// use to draw random cases.
#[doc(hidden)]
pub mod internals {
    pub use crate::codegen::{resolve, snake_name};
    #[cfg(feature = "json")]
    pub use crate::export::json::document as json_document;
    #[cfg(feature = "json")]
    pub use crate::export::json::document_with_tree as json_document_with_tree;
    #[cfg(feature = "json")]
    pub use crate::export::json::TreeDocument;
    pub use crate::fsio::{display_name, read_capped, write_file};
    pub use crate::progress::{enable as enable_progress, Progress};
    pub use crate::simulate::Rng;
    pub use crate::verify::{self_check_requested, synthesize_verified, unverified_error};
}

// The command's module (`src/bin/bt-synth/cli.rs`) names the library `bt_synth::`; it is
// compiled here too for the unit tests of the export and render commands.
extern crate self as bt_synth;

// The property tests' random specs, for the unit tests that compare on them.
#[cfg(test)]
#[allow(dead_code)]
#[path = "bin/bt-synth/cli.rs"]
mod cli;
#[cfg(test)]
#[allow(dead_code)]
#[path = "../../tests/gen.rs"]
mod gen;
