//! The behavior tree IR that synthesis produces and that the interpreter, the verifier,
//! the code generator and the exports consume.
//!
//! Control nodes grow with the formula, not the world: a `Move` is a fallback of
//! `rank` slots, each a sequence of a guard condition and a step action, and what the
//! slot means in a given state lives in the move's per-state table.

mod display;
mod run;
mod validate;
#[cfg(test)]
pub(crate) mod wide;

use serde::{Deserialize, Serialize};

use crate::ltl::BoolExpr;

pub use bt_runtime::{Status, TreeError};
pub use run::{Machine, Memory, TickOutcome};
pub(crate) use validate::check_formula;

/// Index of a node in [`Tree::nodes`].
pub type NodeId = u16;

/// A behavior tree with its tables. `Tree::default()` is empty: no nodes yet (root 0).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Tree {
    /// All nodes; children refer to them by index.
    pub nodes: Vec<Node>,
    /// The root node.
    pub root: NodeId,
    /// The auxiliary memory flags (the paper's `p*`), all initially `false`.
    pub flags: Vec<Flag>,
    /// The per-state move tables.
    pub moves: Vec<MoveTable>,
    /// State sets that conditions test, one bit per state.
    pub regions: Vec<Region>,
    /// Environment guards that move-table entries refer to, by index.
    pub guards: Vec<BoolExpr>,
}

/// A node of the tree.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Node {
    /// Ticks children in order while they succeed (`→`, or `→*` with memory).
    Sequence {
        /// Children, in order.
        children: Vec<NodeId>,
        /// Whether it remembers the running child across ticks.
        memory: bool,
        /// What the subtree is for, e.g. `BT4: GF C & GF E`.
        label: String,
    },
    /// Ticks children in order while they fail (`?`, or `?*` with memory).
    Fallback {
        /// Children, in order.
        children: Vec<NodeId>,
        /// Whether it remembers the running child across ticks.
        memory: bool,
        /// What the subtree is for.
        label: String,
    },
    /// A leaf that succeeds or fails.
    Condition(Condition),
    /// A leaf that acts.
    Action(Action),
}

/// A condition leaf.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Condition {
    /// A Boolean formula over the current state's labels and the current environment.
    Formula(BoolExpr),
    /// An auxiliary flag is set.
    Flag(u16),
    /// The current state is in a region.
    InRegion(u16),
    /// Move `mov` has an entry at slot `rank` in the current state and its guard holds.
    Guard {
        /// The move table.
        mov: u16,
        /// The slot.
        rank: u8,
    },
}

/// An action leaf.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Action {
    /// Set a flag; succeeds.
    SetFlag(u16),
    /// Clear a flag; succeeds.
    ClearFlag(u16),
    /// Perform the world action of move `mov`'s entry at slot `rank`; running.
    Step {
        /// The move table.
        mov: u16,
        /// The slot.
        rank: u8,
    },
}

/// An auxiliary memory flag.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Flag {
    /// Its name, e.g. `A*`.
    pub name: String,
    /// What it records.
    pub doc: String,
}

/// A set of states, one bit per state.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Region {
    /// Its name.
    pub name: String,
    /// What the set is.
    pub doc: String,
    /// Bit `s % 64` of word `s / 64` is set when state `s` is in the region.
    pub bits: Vec<u64>,
}

impl Region {
    /// Whether state `s` is in the region.
    #[must_use]
    pub fn contains(&self, s: u32) -> bool {
        self.bits
            .get(s as usize / 64)
            .is_some_and(|w| w >> (s % 64) & 1 == 1)
    }
}

/// A `Move` node's table: for each state, its guarded actions in ascending order of the
/// value function (the last one may be a guarded wait).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct MoveTable {
    /// Its name, e.g. `Move to C`.
    pub name: String,
    /// Number of slots (the fallback's width).
    pub ranks: u8,
    /// `entries[s * ranks + r]`: the action and guard index of slot `r` in state `s`.
    pub entries: Vec<Entry>,
    /// The value function (moves to the goal the agent can guarantee), `u32::MAX` where
    /// the table does not apply.
    pub value: Vec<u32>,
}

/// One slot of a move table.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Entry {
    /// The world action, or [`Entry::NONE`].
    pub action: u8,
    /// Index into [`Tree::guards`].
    pub guard: u16,
}

impl Entry {
    /// Marks an empty slot.
    pub const NONE: u8 = u8::MAX;

    /// An empty slot.
    pub const EMPTY: Entry = Entry {
        action: Entry::NONE,
        guard: 0,
    };
}

impl MoveTable {
    /// Slot `rank` of state `s`, if filled.
    #[must_use]
    pub fn entry(&self, s: u32, rank: u8) -> Option<Entry> {
        self.entries
            .get(s as usize * self.ranks as usize + rank as usize)
            .copied()
            .filter(|e| e.action != Entry::NONE)
    }
}

impl Tree {
    /// Number of control (sequence and fallback) nodes.
    #[must_use]
    pub fn control_nodes(&self) -> usize {
        self.nodes
            .iter()
            .filter(|n| matches!(n, Node::Sequence { .. } | Node::Fallback { .. }))
            .count()
    }

    /// The children of node `id`.
    #[must_use]
    pub fn children(&self, id: NodeId) -> &[NodeId] {
        match &self.nodes[id as usize] {
            Node::Sequence { children, .. } | Node::Fallback { children, .. } => children,
            _ => &[],
        }
    }
}
