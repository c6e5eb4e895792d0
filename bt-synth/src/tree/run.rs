//! Running the IR through `bt-runtime`'s interpreter, so the simulator and the verifier
//! use exactly the node semantics that deployed code uses.

use bt_runtime::{Leaves, Status};

use super::{Action, Condition, Node, Tree};
use crate::ltl::BoolExpr;
use crate::world::{World, STAY};

/// The tree's memory: `bt-runtime`'s per-node slots (used by memory nodes) and the
/// auxiliary flags.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Memory {
    /// One slot per node, as `bt_runtime::tick` expects.
    pub slots: Vec<u16>,
    /// One entry per [`Tree::flags`].
    pub flags: Vec<bool>,
}

/// What one tick did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TickOutcome {
    /// The root's status.
    pub status: Status,
    /// The world action chosen ([`STAY`] when no action ran).
    pub action: u8,
}

/// A tree lowered to `bt-runtime` nodes, ready to tick.
pub struct Machine<'t> {
    tree: &'t Tree,
    nodes: Vec<bt_runtime::Node<'t>>,
}

impl<'t> Machine<'t> {
    /// Lower `tree`. Leaf ids are node indices.
    #[must_use]
    pub fn new(tree: &'t Tree) -> Machine<'t> {
        let nodes = tree
            .nodes
            .iter()
            .enumerate()
            .map(|(i, n)| match n {
                Node::Sequence {
                    children, memory, ..
                } => bt_runtime::Node::Sequence {
                    children,
                    memory: *memory,
                },
                Node::Fallback {
                    children, memory, ..
                } => bt_runtime::Node::Fallback {
                    children,
                    memory: *memory,
                },
                Node::Condition(_) => bt_runtime::Node::Condition(i as u16),
                Node::Action(_) => bt_runtime::Node::Action(i as u16),
            })
            .collect();
        Machine { tree, nodes }
    }

    /// The initial memory: every slot 0, every flag false.
    #[must_use]
    pub fn initial_memory(&self) -> Memory {
        Memory {
            slots: vec![0; self.nodes.len()],
            flags: vec![false; self.tree.flags.len()],
        }
    }

    /// Whether the lowered tree is well formed (indices in range, no sharing, no cycle).
    pub fn check(&self) -> Result<(), bt_runtime::TreeError> {
        let mut scratch = vec![0u16; self.nodes.len()];
        bt_runtime::Tree::new(&self.nodes, self.tree.root).check(&mut scratch)
    }

    /// Tick once in state `state` of `world` with environment bitset `env`.
    pub fn tick(&self, world: &World, memory: &mut Memory, state: u32, env: u64) -> TickOutcome {
        self.tick_with(world, memory, state, env, None)
    }

    /// One step of the closed loop: [`Machine::tick`] in `state` with `env`, then the
    /// world's move by the chosen action ([`World::after`]). Returns the tick's outcome
    /// and the next state. The simulator, the verifier and the tests' reference runs all
    /// step through here, so they agree on the loop as well as on the node semantics.
    pub fn step(
        &self,
        world: &World,
        memory: &mut Memory,
        state: u32,
        env: u64,
    ) -> (TickOutcome, u32) {
        let out = self.tick(world, memory, state, env);
        (out, world.after(state, out.action))
    }

    /// [`Machine::tick`], also recording in `read` each formula a condition evaluated
    /// (its own, or its slot's guard) and its value: any valuation giving those
    /// formulas the same values ticks the same way from the same memory.
    pub(crate) fn tick_reading(
        &self,
        world: &World,
        memory: &mut Memory,
        state: u32,
        env: u64,
        read: &mut Vec<(&'t BoolExpr, bool)>,
    ) -> TickOutcome {
        self.tick_with(world, memory, state, env, Some(read))
    }

    fn tick_with(
        &self,
        world: &World,
        memory: &mut Memory,
        state: u32,
        env: u64,
        read: Option<&mut Vec<(&'t BoolExpr, bool)>>,
    ) -> TickOutcome {
        let rt = bt_runtime::Tree::new(&self.nodes, self.tree.root);
        let mut leaves = Leaf {
            tree: self.tree,
            label: world.label(state),
            state,
            env,
            flags: &mut memory.flags,
            chosen: None,
            read,
        };
        let status = bt_runtime::tick(&rt, &mut memory.slots, &mut leaves);
        TickOutcome {
            status,
            action: leaves.chosen.unwrap_or(STAY),
        }
    }
}

struct Leaf<'a, 't> {
    tree: &'t Tree,
    label: u64,
    state: u32,
    env: u64,
    flags: &'a mut [bool],
    chosen: Option<u8>,
    read: Option<&'a mut Vec<(&'t BoolExpr, bool)>>,
}

impl<'t> Leaf<'_, 't> {
    /// The value of `f`, recorded when asked to.
    fn eval(&mut self, f: &'t BoolExpr) -> bool {
        let v = f.eval(self.label, self.env);
        if let Some(read) = &mut self.read {
            read.push((f, v));
        }
        v
    }
}

impl Leaves for Leaf<'_, '_> {
    fn condition(&mut self, id: u16) -> bool {
        let tree = self.tree;
        match &tree.nodes[id as usize] {
            Node::Condition(Condition::Formula(f)) => self.eval(f),
            Node::Condition(Condition::Flag(i)) => {
                self.flags.get(*i as usize).copied().unwrap_or(false)
            }
            Node::Condition(Condition::InRegion(r)) => tree
                .regions
                .get(*r as usize)
                .is_some_and(|r| r.contains(self.state)),
            Node::Condition(Condition::Guard { mov, rank }) => tree
                .moves
                .get(*mov as usize)
                .and_then(|m| m.entry(self.state, *rank))
                .and_then(|e| tree.guards.get(e.guard as usize))
                .is_some_and(|g| self.eval(g)),
            _ => false,
        }
    }

    fn action(&mut self, id: u16) -> Status {
        match &self.tree.nodes[id as usize] {
            Node::Action(Action::SetFlag(i)) | Node::Action(Action::ClearFlag(i)) => {
                let set = matches!(
                    self.tree.nodes[id as usize],
                    Node::Action(Action::SetFlag(_))
                );
                match self.flags.get_mut(*i as usize) {
                    Some(f) => {
                        *f = set;
                        Status::Success
                    }
                    None => Status::Failure,
                }
            }
            Node::Action(Action::Step { mov, rank }) => {
                match self
                    .tree
                    .moves
                    .get(*mov as usize)
                    .and_then(|m| m.entry(self.state, *rank))
                {
                    Some(e) => {
                        self.chosen = Some(e.action);
                        Status::Running
                    }
                    None => Status::Failure,
                }
            }
            _ => Status::Failure,
        }
    }
}
