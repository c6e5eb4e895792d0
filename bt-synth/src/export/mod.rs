//! Exports of a synthesized closed loop or tree to other tools' formats, a module per
//! format. Each module's `export` function writes its format, so a call site reads as
//! the format and the verb once the module is imported (`use bt_synth::export::dot;`,
//! then `dot::export(..)`):
//!
//! - [`promela::export`] writes the world, the tree and a free environment as a Promela
//!   model with the task under the assumptions as an LTL claim, so SPIN can check the
//!   tree independently of this crate's own verifier ([`promela::export_tree`] for any
//!   tree under given assumptions);
//! - [`btcpp::export`] writes BehaviorTree.CPP v4 XML with a sidecar JSON of the tables
//!   its leaves read (feature `json`);
//! - [`dot::export`] writes Graphviz DOT of the tree in py_trees' conventions;
//! - [`json::export`] writes the tree as schema-1 JSON, [`json::import`] reads it back,
//!   and [`json::document`] wraps what the `bt-synth` command prints (feature `json`).

#[cfg(feature = "json")]
pub mod btcpp;
pub mod dot;
#[cfg(feature = "json")]
pub mod json;
pub mod promela;

#[cfg(all(test, feature = "json"))]
mod tests;
