//! The core of `bt-synth-runtime`: everything but the `synthesize!` re-export. Depend on
//! `bt-synth-runtime`, which re-exports all of this; this crate exists so that `bt-synth`
//! (which the macro runs) can use the same types without a dependency cycle.
//!
//! `no_std`, allocation-free behavior tree runtime for trees synthesized by bt-synth.
//!
//! The crate provides [`Status`], the [`Leaves`] trait an agent implements (its
//! conditions and actions, identified by `u16` ids), an interpreter ([`tick`]) for
//! trees held as data ([`Tree`], [`Node`]), and the node semantics as small helpers
//! ([`Control`], [`start_index`], [`resume_index`], [`tick_children`]) for generated
//! code. It has no dependencies, never allocates and never panics on its own.
//!
//! It also holds what generated modules share: [`Conjunct`] (the spec's conjuncts as
//! data) and, with the `trace` feature, `Trace` and `TraceBuffer` for tick traces
//! (`Tree::tick_traced` in a generated module).
//!
//! # Node semantics
//!
//! One *tick* of a node returns a [`Status`].
//!
//! * **Condition**: [`Leaves::condition`]; `true` is [`Status::Success`], `false` is
//!   [`Status::Failure`]. A condition is never [`Status::Running`].
//! * **Action**: [`Leaves::action`], whose status is returned as is.
//! * **Sequence** (`→`): ticks its children in order from a start index. A child's
//!   `Success` moves on to the next child; the first `Failure` or `Running` stops the
//!   node, which returns it. When every child from the start index returned `Success`
//!   (or there are no children) the sequence returns `Success`.
//! * **Fallback** (`?`): the dual. A child's `Failure` moves on; the first `Success` or
//!   `Running` is returned; when every child returned `Failure` (or there are no
//!   children) the fallback returns `Failure`.
//!
//! A *reactive* node (`memory: false`) starts at its first child on every tick.
//!
//! A node *with memory* (`→*`, `?*`; `memory: true`) owns one memory slot `m`, the
//! index of the child to start at, initially 0:
//!
//! * it starts at child `m` (a value `m >= children.len()`, which a checked tree never
//!   produces, is read as 0), so the children before `m`, which returned `Success`
//!   (sequence) or `Failure` (fallback) on earlier ticks, are skipped and not re-ticked;
//! * when it returns `Running` from child `i`, it stores `m = i`, so the next tick
//!   resumes at that running child;
//! * when it returns `Success` or `Failure`, it stores `m = 0`, so the next tick starts
//!   over. In particular a memory sequence whose child fails returns `Failure` and
//!   restarts from its first child on the next tick (it does not retry the failed
//!   child); likewise a memory fallback whose child succeeds returns `Success` and resets.
//!
//! The slot is read and written only when the node itself is ticked. There is no
//! *halt*: when an ancestor stops ticking a memory node (for example a reactive
//! sequence whose earlier child now fails) the node keeps its slot and resumes there
//! when it is ticked again. Reactive nodes never touch their slot. A zeroed memory
//! buffer is the initial state; filling it with zeros resets the whole tree.
//!
//! # Example
//!
//! ```
//! use bt_synth_runtime::{tick, Leaves, Node, Status, Tree};
//!
//! /// A robot that walks east until it reaches the goal at x = 2.
//! struct Robot { x: u8 }
//!
//! const AT_GOAL: u16 = 0;
//! const MOVE_EAST: u16 = 0;
//!
//! impl Leaves for Robot {
//!     fn condition(&mut self, id: u16) -> bool {
//!         id == AT_GOAL && self.x == 2
//!     }
//!     fn action(&mut self, _id: u16) -> Status {
//!         self.x += 1;
//!         Status::Running
//!     }
//! }
//!
//! // Fallback(at_goal?, move_east!)
//! const NODES: [Node<'static>; 3] = [
//!     Node::Fallback { children: &[1, 2], memory: false },
//!     Node::Condition(AT_GOAL),
//!     Node::Action(MOVE_EAST),
//! ];
//! const TREE: Tree<'static> = Tree::new(&NODES, 0);
//!
//! let mut memory = [0u16; TREE.memory_len()];
//! TREE.check(&mut memory).expect("valid tree");
//! let mut robot = Robot { x: 0 };
//! assert_eq!(tick(&TREE, &mut memory, &mut robot), Status::Running);
//! assert_eq!(tick(&TREE, &mut memory, &mut robot), Status::Running);
//! assert_eq!(tick(&TREE, &mut memory, &mut robot), Status::Success);
//! ```
#![no_std]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

// Tests may use `std` (Vec for call logs); the library itself never does.
#[cfg(test)]
extern crate std;

mod control;
mod interpreter;
mod node;
mod spec;
#[cfg(feature = "trace")]
mod trace;

pub use control::{resume_index, start_index, tick_children, try_tick_children, Control};
pub use interpreter::tick;
pub use node::{Node, Tree, TreeError, MAX_NODES};
pub use spec::{fmt_cell, Conjunct, ConjunctKind, Origin};
#[cfg(feature = "trace")]
pub use trace::{Trace, TraceBuffer, TraceEvent};

/// Expands to its items with the `trace` feature, to nothing without it. Generated
/// modules wrap their tracing items in it: a `cfg` in generated code would test the
/// user's crate's features, and the switch belongs to this crate.
#[cfg(feature = "trace")]
#[doc(hidden)]
#[macro_export]
macro_rules! __if_trace {
    ($($item:item)*) => { $($item)* };
}

/// Expands to its items with the `trace` feature, to nothing without it (see the
/// other definition).
#[cfg(not(feature = "trace"))]
#[doc(hidden)]
#[macro_export]
macro_rules! __if_trace {
    ($($item:item)*) => {};
}

/// The result of ticking a node.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Status {
    /// The node achieved its goal (a condition holds, an action is done).
    Success,
    /// The node cannot achieve its goal (a condition is false, an action failed).
    Failure,
    /// The node is making progress and needs more ticks.
    Running,
}

impl Status {
    /// The status of a condition: `true` is [`Status::Success`], `false` is
    /// [`Status::Failure`].
    pub const fn from_bool(holds: bool) -> Self {
        if holds {
            Status::Success
        } else {
            Status::Failure
        }
    }

    /// `true` for [`Status::Success`].
    pub const fn is_success(self) -> bool {
        matches!(self, Status::Success)
    }

    /// `true` for [`Status::Failure`].
    pub const fn is_failure(self) -> bool {
        matches!(self, Status::Failure)
    }

    /// `true` for [`Status::Running`].
    pub const fn is_running(self) -> bool {
        matches!(self, Status::Running)
    }
}

impl From<bool> for Status {
    fn from(holds: bool) -> Self {
        Status::from_bool(holds)
    }
}

/// The leaves of a tree, implemented by the agent: its conditions and actions.
///
/// The tree refers to them by `u16` ids that the tree data carries
/// ([`Node::Condition`], [`Node::Action`]); conditions and actions have separate id
/// spaces. What an unknown id does is up to the implementation (returning `false` or
/// [`Status::Failure`] is the usual choice).
pub trait Leaves {
    /// Evaluates condition `id`. `true` means the condition node returns
    /// [`Status::Success`], `false` [`Status::Failure`]; conditions are never running.
    fn condition(&mut self, id: u16) -> bool;

    /// Runs action `id` for one tick and returns its status.
    fn action(&mut self, id: u16) -> Status;
}

impl<L: Leaves + ?Sized> Leaves for &mut L {
    fn condition(&mut self, id: u16) -> bool {
        (**self).condition(id)
    }

    fn action(&mut self, id: u16) -> Status {
        (**self).action(id)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn status_from_bool() {
        assert_eq!(Status::from_bool(true), Status::Success);
        assert_eq!(Status::from_bool(false), Status::Failure);
        assert_eq!(Status::from(true), Status::Success);
        assert!(Status::Success.is_success());
        assert!(Status::Failure.is_failure());
        assert!(Status::Running.is_running());
        assert!(!Status::Running.is_success());
    }

    struct Fixed;
    impl Leaves for Fixed {
        fn condition(&mut self, id: u16) -> bool {
            id == 1
        }
        fn action(&mut self, _id: u16) -> Status {
            Status::Running
        }
    }

    #[test]
    fn leaves_through_mut_ref_and_dyn() {
        // Exercises the blanket impl: a generic function taking `&mut Fixed` by value.
        fn holds<L: Leaves>(mut leaves: L, id: u16) -> bool {
            leaves.condition(id)
        }
        let mut fixed = Fixed;
        assert!(holds(&mut fixed, 1));
        let dynamic: &mut dyn Leaves = &mut fixed;
        assert!(!dynamic.condition(0));
        assert_eq!(dynamic.action(0), Status::Running);
    }
}
