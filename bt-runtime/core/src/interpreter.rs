//! The interpreter for trees held as data.

use crate::{try_tick_children, Control, Leaves, Node, Status, Tree};

/// Ticks `tree` once from its root and returns the root's status.
///
/// `memory` holds the memory nodes' state between ticks: at least
/// [`Tree::memory_len`] slots, all 0 initially (as [`Tree::check`] leaves them). Keep
/// the same buffer across ticks; zero it to reset the tree.
///
/// On a tree that [`Tree::check`] accepts with this buffer, the node semantics of the
/// crate docs hold exactly and every node is visited at most once. On any other
/// input `tick` still never panics and visits at most `tree.nodes().len()` nodes:
/// it returns [`Status::Failure`] at once if `memory` is too short, and
/// [`Status::Failure`] for the whole tick when it meets an out-of-range index or
/// exceeds that visit budget (a cycle); leaves ticked before that are not undone.
pub fn tick<L: Leaves + ?Sized>(tree: &Tree<'_>, memory: &mut [u16], leaves: &mut L) -> Status {
    if memory.len() < tree.memory_len() {
        return Status::Failure;
    }
    let mut ticker = Ticker {
        nodes: tree.nodes(),
        memory,
        leaves,
        budget: tree.nodes().len(),
    };
    ticker.visit(tree.root()).unwrap_or(Status::Failure)
}

/// The tree was found invalid during a tick.
struct Invalid;

/// The state of one tick.
struct Ticker<'t, 'm, 'l, L: ?Sized> {
    nodes: &'t [Node<'t>],
    memory: &'m mut [u16],
    leaves: &'l mut L,
    /// Node visits left; a valid tree never needs more than one per node.
    budget: usize,
}

impl<L: Leaves + ?Sized> Ticker<'_, '_, '_, L> {
    fn visit(&mut self, index: u16) -> Result<Status, Invalid> {
        self.budget = self.budget.checked_sub(1).ok_or(Invalid)?;
        let node = *self.nodes.get(usize::from(index)).ok_or(Invalid)?;
        match node {
            Node::Condition(id) => Ok(Status::from_bool(self.leaves.condition(id))),
            Node::Action(id) => Ok(self.leaves.action(id)),
            Node::Sequence { children, memory } => {
                self.control(Control::Sequence, index, children, memory)
            }
            Node::Fallback { children, memory } => {
                self.control(Control::Fallback, index, children, memory)
            }
        }
    }

    fn control(
        &mut self,
        control: Control,
        index: u16,
        children: &[u16],
        memory: bool,
    ) -> Result<Status, Invalid> {
        let slot_index = usize::from(index);
        // Work on a copy of the slot so the children can borrow `self` meanwhile.
        let mut slot = *self.memory.get(slot_index).ok_or(Invalid)?;
        let status =
            try_tick_children(control, memory.then_some(&mut slot), children.len(), |i| {
                self.visit(*children.get(i).ok_or(Invalid)?)
            })?;
        if memory {
            *self.memory.get_mut(slot_index).ok_or(Invalid)? = slot;
        }
        Ok(status)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::{vec, vec::Vec};
    use Status::{Failure, Running, Success};

    /// A leaf ticked during a tick: condition or action, and its id.
    #[derive(Clone, Copy, Debug, PartialEq, Eq)]
    enum Call {
        C(u16),
        A(u16),
    }
    use Call::{A, C};

    /// Leaves whose results the test sets between ticks; records every call.
    struct Script {
        conditions: [bool; 4],
        actions: [Status; 4],
        calls: Vec<Call>,
    }

    impl Script {
        fn new() -> Self {
            Script {
                conditions: [false; 4],
                actions: [Failure; 4],
                calls: Vec::new(),
            }
        }
    }

    impl Leaves for Script {
        fn condition(&mut self, id: u16) -> bool {
            self.calls.push(C(id));
            self.conditions[usize::from(id)]
        }
        fn action(&mut self, id: u16) -> Status {
            self.calls.push(A(id));
            self.actions[usize::from(id)]
        }
    }

    /// A checked tree with its memory and leaves; `tick` returns status and calls.
    struct Harness<'a> {
        tree: Tree<'a>,
        memory: [u16; 8],
        leaves: Script,
    }

    impl<'a> Harness<'a> {
        fn new(nodes: &'a [Node<'a>]) -> Self {
            let tree = Tree::new(nodes, 0);
            let mut memory = [0; 8];
            tree.check(&mut memory).expect("test tree is valid");
            Harness {
                tree,
                memory,
                leaves: Script::new(),
            }
        }

        fn tick(&mut self) -> (Status, Vec<Call>) {
            self.leaves.calls.clear();
            let status = tick(&self.tree, &mut self.memory, &mut self.leaves);
            (status, core::mem::take(&mut self.leaves.calls))
        }
    }

    /// Root control node over three actions 0, 1, 2 (nodes 1, 2, 3).
    fn three_actions(sequence: bool, memory: bool) -> [Node<'static>; 4] {
        let children: &[u16] = &[1, 2, 3];
        let root = if sequence {
            Node::Sequence { children, memory }
        } else {
            Node::Fallback { children, memory }
        };
        [root, Node::Action(0), Node::Action(1), Node::Action(2)]
    }

    #[test]
    fn condition_statuses() {
        let nodes = [Node::Condition(2)];
        let mut h = Harness::new(&nodes);
        assert_eq!(h.tick(), (Failure, vec![C(2)]));
        h.leaves.conditions[2] = true;
        assert_eq!(h.tick(), (Success, vec![C(2)]));
    }

    #[test]
    fn action_statuses() {
        let nodes = [Node::Action(3)];
        let mut h = Harness::new(&nodes);
        for status in [Success, Failure, Running] {
            h.leaves.actions[3] = status;
            assert_eq!(h.tick(), (status, vec![A(3)]));
        }
    }

    #[test]
    fn reactive_sequence_restarts_at_first_child() {
        let nodes = three_actions(true, false);
        let mut h = Harness::new(&nodes);
        h.leaves.actions = [Success, Running, Success, Failure];
        assert_eq!(h.tick(), (Running, vec![A(0), A(1)]));
        // Child 0 is ticked again; if it now fails, the sequence fails without child 1.
        h.leaves.actions[0] = Failure;
        assert_eq!(h.tick(), (Failure, vec![A(0)]));
        h.leaves.actions = [Success, Success, Success, Failure];
        assert_eq!(h.tick(), (Success, vec![A(0), A(1), A(2)]));
        assert_eq!(h.memory, [0; 8], "reactive nodes do not use memory");
    }

    #[test]
    fn reactive_fallback_restarts_at_first_child() {
        let nodes = three_actions(false, false);
        let mut h = Harness::new(&nodes);
        h.leaves.actions = [Failure, Running, Success, Failure];
        assert_eq!(h.tick(), (Running, vec![A(0), A(1)]));
        h.leaves.actions[0] = Success;
        assert_eq!(h.tick(), (Success, vec![A(0)]));
        h.leaves.actions = [Failure; 4];
        assert_eq!(h.tick(), (Failure, vec![A(0), A(1), A(2)]));
        assert_eq!(h.memory, [0; 8]);
    }

    #[test]
    fn memory_sequence_skips_succeeded_children_and_resumes_at_running_child() {
        let nodes = three_actions(true, true);
        let mut h = Harness::new(&nodes);
        h.leaves.actions = [Success, Running, Success, Failure];
        assert_eq!(h.tick(), (Running, vec![A(0), A(1)]));
        assert_eq!(h.memory[0], 1);
        // Child 0 would fail now, but it already succeeded: it is skipped.
        h.leaves.actions[0] = Failure;
        assert_eq!(h.tick(), (Running, vec![A(1)]));
        h.leaves.actions[1] = Success;
        h.leaves.actions[2] = Running;
        assert_eq!(h.tick(), (Running, vec![A(1), A(2)]));
        assert_eq!(h.memory[0], 2);
        h.leaves.actions[2] = Success;
        assert_eq!(h.tick(), (Success, vec![A(2)]));
        // Completed: reset, the next tick starts at child 0 again.
        assert_eq!(h.memory[0], 0);
        assert_eq!(h.tick(), (Failure, vec![A(0)]));
    }

    #[test]
    fn memory_sequence_failure_resets_to_first_child() {
        let nodes = three_actions(true, true);
        let mut h = Harness::new(&nodes);
        h.leaves.actions = [Success, Running, Success, Failure];
        assert_eq!(h.tick(), (Running, vec![A(0), A(1)]));
        h.leaves.actions[1] = Failure;
        assert_eq!(h.tick(), (Failure, vec![A(1)]));
        assert_eq!(h.memory[0], 0);
        h.leaves.actions[1] = Running;
        assert_eq!(h.tick(), (Running, vec![A(0), A(1)]));
    }

    #[test]
    fn memory_fallback_skips_failed_children_and_resumes_at_running_child() {
        let nodes = three_actions(false, true);
        let mut h = Harness::new(&nodes);
        h.leaves.actions = [Failure, Running, Failure, Failure];
        assert_eq!(h.tick(), (Running, vec![A(0), A(1)]));
        assert_eq!(h.memory[0], 1);
        // Child 0 would succeed now, but it already failed: it is skipped.
        h.leaves.actions[0] = Success;
        assert_eq!(h.tick(), (Running, vec![A(1)]));
        h.leaves.actions[1] = Failure;
        h.leaves.actions[2] = Success;
        assert_eq!(h.tick(), (Success, vec![A(1), A(2)]));
        assert_eq!(h.memory[0], 0);
        assert_eq!(h.tick(), (Success, vec![A(0)]));
    }

    #[test]
    fn memory_fallback_all_failed_resets() {
        let nodes = three_actions(false, true);
        let mut h = Harness::new(&nodes);
        h.leaves.actions = [Failure, Failure, Running, Failure];
        assert_eq!(h.tick(), (Running, vec![A(0), A(1), A(2)]));
        h.leaves.actions[2] = Failure;
        assert_eq!(h.tick(), (Failure, vec![A(2)]));
        assert_eq!(h.memory[0], 0);
        assert_eq!(h.tick(), (Failure, vec![A(0), A(1), A(2)]));
    }

    #[test]
    fn memory_kept_while_not_ticked() {
        // Sequence(cond 0, Sequence*(action 0, action 1)): no halt when cond 0 fails.
        let nodes = [
            Node::Sequence {
                children: &[1, 2],
                memory: false,
            },
            Node::Condition(0),
            Node::Sequence {
                children: &[3, 4],
                memory: true,
            },
            Node::Action(0),
            Node::Action(1),
        ];
        let mut h = Harness::new(&nodes);
        h.leaves.conditions[0] = true;
        h.leaves.actions = [Success, Running, Failure, Failure];
        assert_eq!(h.tick(), (Running, vec![C(0), A(0), A(1)]));
        h.leaves.conditions[0] = false;
        assert_eq!(h.tick(), (Failure, vec![C(0)]));
        assert_eq!(h.memory[2], 1);
        h.leaves.conditions[0] = true;
        assert_eq!(h.tick(), (Running, vec![C(0), A(1)]));
    }

    #[test]
    fn nested_reactive_child_of_memory_node_is_reevaluated() {
        // Sequence*(Fallback(cond 0, action 0), action 1): the running fallback is
        // resumed as a whole, so its condition is checked again on each tick.
        let nodes = [
            Node::Sequence {
                children: &[1, 4],
                memory: true,
            },
            Node::Fallback {
                children: &[2, 3],
                memory: false,
            },
            Node::Condition(0),
            Node::Action(0),
            Node::Action(1),
        ];
        let mut h = Harness::new(&nodes);
        h.leaves.actions = [Running, Running, Failure, Failure];
        assert_eq!(h.tick(), (Running, vec![C(0), A(0)]));
        assert_eq!(h.memory[0], 0);
        h.leaves.conditions[0] = true;
        assert_eq!(h.tick(), (Running, vec![C(0), A(1)]));
        assert_eq!(h.memory[0], 1);
        assert_eq!(h.tick(), (Running, vec![A(1)]));
    }

    #[test]
    fn corrupt_memory_slot_restarts_node() {
        let nodes = three_actions(true, true);
        let mut h = Harness::new(&nodes);
        h.memory[0] = 9;
        h.leaves.actions = [Success, Running, Success, Failure];
        assert_eq!(h.tick(), (Running, vec![A(0), A(1)]));
        assert_eq!(h.memory[0], 1);
    }

    #[test]
    fn static_tree() {
        const NODES: [Node<'static>; 3] = [
            Node::Fallback {
                children: &[1, 2],
                memory: true,
            },
            Node::Condition(1),
            Node::Action(1),
        ];
        const TREE: Tree<'static> = Tree::new(&NODES, 0);
        let mut memory = [0u16; TREE.memory_len()];
        assert_eq!(TREE.check(&mut memory), Ok(()));
        let mut leaves = Script::new();
        leaves.actions[1] = Running;
        assert_eq!(tick(&TREE, &mut memory, &mut leaves), Running);
        let dynamic: &mut dyn Leaves = &mut leaves;
        assert_eq!(tick(&TREE, &mut memory, dynamic), Running);
        assert_eq!(leaves.calls, vec![C(1), A(1), A(1)]);
    }

    fn tick_unchecked(nodes: &[Node<'_>], root: u16, memory: &mut [u16]) -> (Status, Vec<Call>) {
        let mut leaves = Script::new();
        leaves.actions = [Success; 4];
        let status = tick(&Tree::new(nodes, root), memory, &mut leaves);
        (status, leaves.calls)
    }

    #[test]
    fn invalid_trees_fail_without_panicking() {
        let mut memory = [0; 8];
        assert_eq!(tick_unchecked(&[], 0, &mut memory), (Failure, vec![]));
        assert_eq!(
            tick_unchecked(&[Node::Action(0)], 3, &mut memory),
            (Failure, vec![])
        );
        // Out-of-range child: the whole tick fails, after the leaves already ticked.
        let bad_child = [
            Node::Sequence {
                children: &[1, 7],
                memory: true,
            },
            Node::Action(0),
        ];
        assert_eq!(
            tick_unchecked(&bad_child, 0, &mut memory),
            (Failure, vec![A(0)])
        );
        assert_eq!(memory[0], 0, "slot untouched by a failed tick");
        // Memory too short: nothing is ticked.
        assert_eq!(
            tick_unchecked(&[Node::Action(0)], 0, &mut []),
            (Failure, vec![])
        );
        // Cycles end when the visit budget runs out.
        let self_loop = [Node::Fallback {
            children: &[0],
            memory: false,
        }];
        assert_eq!(
            tick_unchecked(&self_loop, 0, &mut memory),
            (Failure, vec![])
        );
        let fork_loop = [
            Node::Sequence {
                children: &[1, 0, 0],
                memory: true,
            },
            Node::Action(0),
        ];
        let (status, calls) = tick_unchecked(&fork_loop, 0, &mut memory);
        assert_eq!(status, Failure);
        assert!(calls.len() <= fork_loop.len());
    }
}
