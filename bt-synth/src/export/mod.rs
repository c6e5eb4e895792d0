//! Exports of a synthesized closed loop or tree to other tools' formats.
//!
//! [`promela()`](promela::promela) writes the world, the tree and a free environment as a Promela model
//! with the task under the assumptions as an LTL claim, so SPIN can check the tree
//! independently of this crate's own verifier. [`btcpp()`](btcpp::btcpp) writes BehaviorTree.CPP v4
//! XML with a sidecar JSON of the tables its leaves read, [`dot()`](dot::dot) Graphviz DOT in
//! py_trees' conventions.

#[cfg(feature = "json")]
pub mod btcpp;
pub mod dot;
#[cfg(feature = "json")]
pub mod json;
pub mod promela;

#[cfg(all(test, feature = "json"))]
mod tests;
