//! Exports of a synthesized closed loop or tree to other tools' formats.
//!
//! [`promela()`] writes the world, the tree and a free environment as a Promela model
//! with the task under the assumptions as an LTL claim, so SPIN can check the tree
//! independently of this crate's own verifier. [`btcpp()`] writes BehaviorTree.CPP v4
//! XML with a sidecar JSON of the tables its leaves read, [`dot()`] Graphviz DOT in
//! py_trees' conventions.

pub mod btcpp;
pub mod dot;
pub mod json;
pub mod promela;

pub use btcpp::btcpp;
pub use dot::dot;
pub use promela::{promela, promela_tree};

/// The formats `bt-synth export` writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// A Promela model with an `ltl` claim, for SPIN.
    Promela,
    /// BehaviorTree.CPP v4 XML (and its sidecar JSON).
    Btcpp,
    /// Graphviz DOT of the tree.
    Dot,
}

#[cfg(test)]
mod tests;
