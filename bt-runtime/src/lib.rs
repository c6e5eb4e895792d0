//! `no_std`, allocation-free behavior tree runtime for trees synthesized by bt-synth.
//!
//! Everything here is [`bt_synth_runtime_core`] re-exported: [`Status`], the node semantics
//! ([`Control`], [`start_index`], [`resume_index`], [`tick_children`]), and the
//! interpreter ([`tick`]) for trees held as data. See that crate's docs for the exact
//! node semantics, which generated code and the interpreter share.
//!
//! With the `macros` feature it also re-exports `synthesize!`, which turns a spec into a
//! typed module at compile time, so an agent crate needs this one dependency:
//!
//! ```toml
//! [dependencies]
//! bt-synth-runtime = { version = "0.1", features = ["macros"] }
//! ```
//!
//! ```ignore
//! bt_synth_runtime::synthesize!(pub mod mission from "specs/patrol.toml");
//!
//! let mut tree = mission::Tree::new();
//! let mut state = mission::State::INITIAL;
//! let (status, action) = tree.tick(state, &mission::Env::from_bits(0));
//! state = mission::tau(state, action);
//! ```
//!
//! By default the crate has no dependencies but `bt-synth-runtime-core` (itself dependency
//! free); `macros` adds host-side ones only (the macro runs in the compiler).
//!
//! With the `trace` feature, generated modules also have `Tree::tick_traced`, which
//! reports which node returned what to a `Trace` (a closure, or a fixed-capacity
//! `TraceBuffer`): tick traces on a target, without allocation.
#![no_std]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

#[doc(inline)]
pub use bt_synth_runtime_core::*;

/// Synthesizes a behavior tree from a spec at compile time; see `bt_synth_macros`.
#[cfg(feature = "macros")]
pub use bt_synth_macros::synthesize;
