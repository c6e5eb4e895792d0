//! Graphviz DOT of a tree, in py_trees' conventions (`py_trees.display.dot_tree`):
//! sequences are orange boxes, fallbacks (py_trees' selectors) cyan octagons, leaves
//! gray ellipses, a composite with memory is marked `Ⓜ`, children keep their order
//! (`ordering="out"`). A `Move` is one node, as in the text display: its slots are
//! per-state table entries, not structure.

use std::fmt::Write;

use crate::error::{Error, ErrorKind, Result};
use crate::ltl::Symbols;
use crate::tree::{Machine, Node, NodeId, Tree};

/// How py_trees draws a node: shape, fill colour, and whether it is a composite.
pub(crate) fn style(tree: &Tree, id: NodeId) -> (&'static str, &'static str) {
    match &tree.nodes[usize::from(id)] {
        Node::Sequence { .. } => ("box", "orange"),
        Node::Fallback { .. } => ("octagon", "cyan"),
        Node::Condition(_) | Node::Action(_) => ("ellipse", "gray"),
    }
}

/// The node's label: the text display's description, with py_trees' memory mark, or
/// the `Move` summary.
pub(crate) fn label(tree: &Tree, id: NodeId, symbols: &Symbols) -> String {
    if let Some(mov) = tree.move_of(id) {
        let m = &tree.moves[usize::from(mov)];
        return format!("{}\n{} guarded actions by value", m.name, m.ranks);
    }
    match &tree.nodes[usize::from(id)] {
        Node::Sequence { memory, label, .. } | Node::Fallback { memory, label, .. } => {
            if *memory {
                format!("Ⓜ {label}")
            } else {
                label.clone()
            }
        }
        _ => tree.describe(id, symbols),
    }
}

/// The children drawn below node `id` (none below a `Move`).
pub(crate) fn drawn_children(tree: &Tree, id: NodeId) -> &[NodeId] {
    if tree.move_of(id).is_some() {
        &[]
    } else {
        tree.children(id)
    }
}

/// The tree as a DOT digraph named `name`.
pub fn export(tree: &Tree, symbols: &Symbols, name: &str) -> Result<String> {
    checked(tree)?;
    let mut out = String::new();
    let _ = writeln!(out, "digraph {} {{", quote(name));
    let _ = writeln!(
        out,
        "  graph [fontname=\"times-roman\", ordering=\"out\", rankdir=TB];"
    );
    let _ = writeln!(out, "  node [fontname=\"times-roman\", style=filled];");
    let mut stack = vec![tree.root];
    let mut edges = String::new();
    while let Some(id) = stack.pop() {
        let (shape, fill) = style(tree, id);
        let _ = writeln!(
            out,
            "  n{id} [label={}, shape={shape}, fillcolor={fill}];",
            quote(&label(tree, id, symbols))
        );
        for &c in drawn_children(tree, id) {
            let _ = writeln!(edges, "  n{id} -> n{c};");
        }
        stack.extend(drawn_children(tree, id).iter().rev());
    }
    out.push_str(&edges);
    out.push_str("}\n");
    Ok(out)
}

/// `tree` if it is well formed (so walking it cannot index out of range).
pub(crate) fn checked(tree: &Tree) -> Result<&Tree> {
    Machine::new(tree).check().map_err(|e| {
        Error::new(
            ErrorKind::Tree,
            format!("cannot draw a malformed tree: {e}"),
        )
    })?;
    Ok(tree)
}

/// A DOT quoted string.
fn quote(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}
