//! The tree as indented text with the paper's symbols: `→` sequence, `?` fallback,
//! `→*` / `?*` with memory.

use std::fmt::Write;

use super::{Action, Condition, Node, NodeId, Tree};
use crate::ltl::Symbols;

impl Tree {
    /// The tree as indented text. Each `Move` is one line (its slots are per-state table
    /// entries, not structure a reader needs).
    #[must_use]
    pub fn to_text(&self, symbols: &Symbols) -> String {
        let mut out = String::new();
        self.write_node(self.root, symbols, "", "", &mut out);
        out
    }

    /// A one-line description of leaf or control node `id`.
    #[must_use]
    pub fn describe(&self, id: NodeId, symbols: &Symbols) -> String {
        match &self.nodes[id as usize] {
            Node::Sequence { memory, label, .. } => {
                format!("{} {label}", if *memory { "→*" } else { "→" })
            }
            Node::Fallback { memory, label, .. } => {
                format!("{} {label}", if *memory { "?*" } else { "?" })
            }
            Node::Condition(c) => match c {
                Condition::Formula(f) => format!("({})", f.display(symbols)),
                Condition::Flag(i) => format!("({})", self.flags[*i as usize].name),
                Condition::InRegion(r) => format!("(in {})", self.regions[*r as usize].name),
                Condition::Guard { mov, rank } => {
                    format!("(guard {} of {})", rank, self.moves[*mov as usize].name)
                }
            },
            Node::Action(a) => match a {
                Action::SetFlag(i) => format!("[set {}]", self.flags[*i as usize].name),
                Action::ClearFlag(i) => format!("[clear {}]", self.flags[*i as usize].name),
                Action::Step { mov, rank } => {
                    format!("[step {} of {}]", rank, self.moves[*mov as usize].name)
                }
            },
        }
    }

    fn write_node(
        &self,
        id: NodeId,
        symbols: &Symbols,
        lead: &str,
        child_lead: &str,
        out: &mut String,
    ) {
        if let Node::Fallback { label, .. } = &self.nodes[id as usize] {
            if let Some(mov) = self.move_of(id) {
                let m = &self.moves[mov as usize];
                let _ = writeln!(out, "{lead}[{label}: {} guarded actions by value]", m.ranks);
                return;
            }
        }
        let _ = writeln!(out, "{lead}{}", self.describe(id, symbols));
        let children = self.children(id);
        for (i, &c) in children.iter().enumerate() {
            let last = i + 1 == children.len();
            let (l, cl) = if last {
                ("└─ ", "   ")
            } else {
                ("├─ ", "│  ")
            };
            self.write_node(
                c,
                symbols,
                &format!("{child_lead}{l}"),
                &format!("{child_lead}{cl}"),
                out,
            );
        }
    }

    /// If node `id` is a `Move` fallback (every child a guard-then-step sequence of one
    /// table), that table's index.
    #[must_use]
    pub fn move_of(&self, id: NodeId) -> Option<u16> {
        let Node::Fallback { children, .. } = &self.nodes[id as usize] else {
            return None;
        };
        let mut found = None;
        for &c in children {
            let [g, s] = self.children(c) else {
                return None;
            };
            match (&self.nodes[*g as usize], &self.nodes[*s as usize]) {
                (
                    Node::Condition(Condition::Guard { mov, .. }),
                    Node::Action(Action::Step { mov: m2, .. }),
                ) if mov == m2 && found.is_none_or(|f| f == *mov) => found = Some(*mov),
                _ => return None,
            }
        }
        found
    }
}
