//! Trees held as data, and their validation.

use core::fmt;

/// The largest number of nodes a [`Tree`] can have: node indices are `u16`.
pub const MAX_NODES: usize = u16::MAX as usize + 1;

/// One node of a [`Tree`]; children are indices into the tree's node slice.
///
/// See the crate docs, "Node semantics", for what each node does on a tick.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Node<'a> {
    /// `→` (reactive) or `→*` (with memory, when `memory` is `true`).
    Sequence {
        /// Indices of the children, ticked in this order.
        children: &'a [u16],
        /// Whether the node remembers the running child (`→*`).
        memory: bool,
    },
    /// `?` (reactive) or `?*` (with memory, when `memory` is `true`).
    Fallback {
        /// Indices of the children, tried in this order.
        children: &'a [u16],
        /// Whether the node remembers the running child (`?*`).
        memory: bool,
    },
    /// Calls [`Leaves::condition`](crate::Leaves::condition) with this id.
    Condition(u16),
    /// Calls [`Leaves::action`](crate::Leaves::action) with this id.
    Action(u16),
}

impl<'a> Node<'a> {
    /// The node's children; empty for conditions and actions.
    pub const fn children(&self) -> &'a [u16] {
        match *self {
            Node::Sequence { children, .. } | Node::Fallback { children, .. } => children,
            Node::Condition(_) | Node::Action(_) => &[],
        }
    }
}

/// A behavior tree held as data: a slice of nodes and the index of the root.
///
/// Works with `&'static` data (`const NODES: [Node; N]`) and with slices the caller
/// builds at run time. Nodes not reachable from the root are allowed and ignored.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Tree<'a> {
    nodes: &'a [Node<'a>],
    root: u16,
}

impl<'a> Tree<'a> {
    /// A tree over `nodes` whose root is `nodes[root]`. Not validated: call
    /// [`Tree::check`] before ticking.
    pub const fn new(nodes: &'a [Node<'a>], root: u16) -> Self {
        Tree { nodes, root }
    }

    /// The node slice.
    pub const fn nodes(&self) -> &'a [Node<'a>] {
        self.nodes
    }

    /// The index of the root node.
    pub const fn root(&self) -> u16 {
        self.root
    }

    /// How many `u16` memory slots [`tick`](crate::tick) needs: one per node (slot `i`
    /// belongs to `nodes[i]`; only memory nodes use theirs). Usable as an array length
    /// for a `const` tree: `[0u16; TREE.memory_len()]`.
    pub const fn memory_len(&self) -> usize {
        self.nodes.len()
    }

    /// Validates the tree against a memory buffer and initialises the buffer.
    ///
    /// `Ok(())` means the tree has at most [`MAX_NODES`] nodes, the root and every
    /// child index of every node are in range, `memory` has at least
    /// [`Tree::memory_len`] slots, and the nodes reachable from the root form a tree:
    /// no cycle, and no node reachable twice (whether listed twice by one parent or
    /// by two parents). Then [`tick`](crate::tick) behaves as documented and never
    /// panics (unless a [`Leaves`](crate::Leaves) method does).
    ///
    /// The check uses `memory` as scratch space, so it always leaves every slot at 0,
    /// the initial state, whatever the result: call it once before the first tick,
    /// not between ticks. Takes time linear in the size of the tree; recursion depth
    /// is the depth of the tree.
    pub fn check(&self, memory: &mut [u16]) -> Result<(), TreeError> {
        let result = self.check_with_marks(memory);
        memory.fill(0);
        result
    }

    fn check_with_marks(&self, marks: &mut [u16]) -> Result<(), TreeError> {
        let len = self.nodes.len();
        if len > MAX_NODES {
            return Err(TreeError::TooManyNodes { len });
        }
        if usize::from(self.root) >= len {
            return Err(TreeError::RootOutOfRange {
                root: self.root,
                len,
            });
        }
        if marks.len() < len {
            return Err(TreeError::MemoryTooShort {
                needed: len,
                len: marks.len(),
            });
        }
        // Ranges first, over all nodes, so the traversal below can rely on them.
        for (parent, node) in (0..=u16::MAX).zip(self.nodes) {
            if let Some(&child) = node.children().iter().find(|&&c| usize::from(c) >= len) {
                return Err(TreeError::ChildOutOfRange { parent, child });
            }
        }
        marks.fill(UNSEEN);
        self.mark(marks, self.root)
    }

    /// Depth-first walk that marks nodes, to find cycles and nodes reached twice.
    fn mark(&self, marks: &mut [u16], index: u16) -> Result<(), TreeError> {
        let i = usize::from(index);
        let (Some(node), Some(&mark)) = (self.nodes.get(i), marks.get(i)) else {
            // Unreachable after the range checks; an error keeps it panic-free anyway.
            return Err(TreeError::MemoryTooShort {
                needed: self.nodes.len(),
                len: marks.len(),
            });
        };
        match mark {
            UNSEEN => {}
            ON_PATH => return Err(TreeError::Cycle { node: index }),
            _ => return Err(TreeError::SharedNode { node: index }),
        }
        marks[i] = ON_PATH;
        for &child in node.children() {
            self.mark(marks, child)?;
        }
        marks[i] = DONE;
        Ok(())
    }
}

// Marks used by `Tree::check` in the memory buffer.
const UNSEEN: u16 = 0;
const ON_PATH: u16 = 1;
const DONE: u16 = 2;

/// Why [`Tree::check`] rejected a tree.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum TreeError {
    /// More than [`MAX_NODES`] nodes.
    TooManyNodes {
        /// The number of nodes.
        len: usize,
    },
    /// The root index is not below the number of nodes (always the case for an empty
    /// node slice).
    RootOutOfRange {
        /// The root index.
        root: u16,
        /// The number of nodes.
        len: usize,
    },
    /// A node lists a child index that is not below the number of nodes.
    ChildOutOfRange {
        /// The index of the node listing the child.
        parent: u16,
        /// The out-of-range child index.
        child: u16,
    },
    /// The memory buffer has fewer slots than [`Tree::memory_len`].
    MemoryTooShort {
        /// Slots needed.
        needed: usize,
        /// Slots given.
        len: usize,
    },
    /// A node is its own descendant.
    Cycle {
        /// The first node found on the cycle.
        node: u16,
    },
    /// A node is reachable from the root along two paths (trees cannot share
    /// subtrees: each node owns its memory slot).
    SharedNode {
        /// The node reached a second time.
        node: u16,
    },
}

impl fmt::Display for TreeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            TreeError::TooManyNodes { len } => {
                write!(
                    f,
                    "tree has {len} nodes, more than the {MAX_NODES} that u16 indices can address"
                )
            }
            TreeError::RootOutOfRange { root, len } => {
                write!(f, "root index {root} out of range for {len} nodes")
            }
            TreeError::ChildOutOfRange { parent, child } => {
                write!(
                    f,
                    "node {parent} has child index {child}, which is out of range"
                )
            }
            TreeError::MemoryTooShort { needed, len } => {
                write!(f, "memory buffer has {len} slots, the tree needs {needed}")
            }
            TreeError::Cycle { node } => write!(f, "node {node} is its own descendant (cycle)"),
            TreeError::SharedNode { node } => {
                write!(f, "node {node} is reachable from the root more than once")
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::string::ToString;

    fn seq(children: &[u16]) -> Node<'_> {
        Node::Sequence {
            children,
            memory: false,
        }
    }

    fn check(nodes: &[Node<'_>], root: u16) -> Result<(), TreeError> {
        let mut memory = [0xffff; 8];
        let result = Tree::new(nodes, root).check(&mut memory);
        assert_eq!(memory, [0; 8], "check leaves memory zeroed");
        result
    }

    #[test]
    fn valid_trees() {
        assert_eq!(check(&[Node::Action(0)], 0), Ok(()));
        assert_eq!(
            check(
                &[seq(&[1, 2]), Node::Condition(0), seq(&[3]), Node::Action(0)],
                0
            ),
            Ok(())
        );
        // Root need not be node 0; unreachable nodes (here 0 and 3) are ignored.
        assert_eq!(
            check(&[seq(&[1]), Node::Condition(0), seq(&[1]), seq(&[3])], 2),
            Ok(())
        );
        // Empty control nodes are valid.
        assert_eq!(check(&[seq(&[])], 0), Ok(()));
    }

    #[test]
    fn range_errors() {
        assert_eq!(
            check(&[], 0),
            Err(TreeError::RootOutOfRange { root: 0, len: 0 })
        );
        assert_eq!(
            check(&[Node::Action(0)], 1),
            Err(TreeError::RootOutOfRange { root: 1, len: 1 })
        );
        assert_eq!(
            check(&[seq(&[1]), seq(&[0, 5])], 0),
            Err(TreeError::ChildOutOfRange {
                parent: 1,
                child: 5
            })
        );
        // Also in unreachable nodes.
        assert_eq!(
            check(&[Node::Action(0), seq(&[9])], 0),
            Err(TreeError::ChildOutOfRange {
                parent: 1,
                child: 9
            })
        );
    }

    #[test]
    fn memory_too_short() {
        let nodes = [seq(&[1]), Node::Action(0)];
        let mut memory = [3u16; 1];
        assert_eq!(
            Tree::new(&nodes, 0).check(&mut memory),
            Err(TreeError::MemoryTooShort { needed: 2, len: 1 })
        );
        assert_eq!(memory, [0]);
        assert_eq!(
            Tree::new(&nodes, 0).check(&mut []),
            Err(TreeError::MemoryTooShort { needed: 2, len: 0 })
        );
    }

    #[test]
    fn cycles() {
        assert_eq!(check(&[seq(&[0])], 0), Err(TreeError::Cycle { node: 0 }));
        assert_eq!(
            check(&[seq(&[1]), seq(&[2]), seq(&[1])], 0),
            Err(TreeError::Cycle { node: 1 })
        );
        // The root reached again.
        assert_eq!(
            check(&[seq(&[1, 2]), Node::Action(0), seq(&[0])], 2),
            Err(TreeError::Cycle { node: 2 })
        );
    }

    #[test]
    fn shared_nodes() {
        // Listed twice by one parent.
        assert_eq!(
            check(&[seq(&[1, 1]), Node::Action(0)], 0),
            Err(TreeError::SharedNode { node: 1 })
        );
        // Listed by two parents.
        assert_eq!(
            check(&[seq(&[1, 2]), seq(&[3]), seq(&[3]), Node::Action(0)], 0),
            Err(TreeError::SharedNode { node: 3 })
        );
    }

    #[test]
    fn too_many_nodes() {
        let nodes = std::vec![Node::Action(0); MAX_NODES + 1];
        let mut memory = std::vec![0; MAX_NODES + 1];
        assert_eq!(
            Tree::new(&nodes, 0).check(&mut memory),
            Err(TreeError::TooManyNodes { len: MAX_NODES + 1 })
        );
        assert_eq!(Tree::new(&nodes[1..], 0).check(&mut memory), Ok(()));
    }

    #[test]
    fn children_and_display() {
        assert_eq!(seq(&[1, 2]).children(), &[1, 2]);
        assert_eq!(Node::Condition(3).children(), &[] as &[u16]);
        assert_eq!(
            TreeError::Cycle { node: 4 }.to_string(),
            "node 4 is its own descendant (cycle)"
        );
    }
}
