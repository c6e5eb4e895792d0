//! Checking that a tree fits a world before anything ticks it: a tree read from JSON
//! may be hand-edited, and ticking must never index out of range or recurse without
//! bound.

use super::{Action, Condition, Machine, Node, Tree};
use crate::error::{Error, ErrorKind, Result};
use crate::limits::MAX_TREE_DEPTH;
use crate::limits::MAX_TREE_NODES;
use crate::ltl::{BoolExpr, Prop, Symbols};
use crate::spec::Spec;
use crate::world::World;

impl Tree {
    /// Check that the tree is well formed and fits `world` and `symbols`: a tree (no
    /// cycle, no shared node, at most [`MAX_TREE_DEPTH`] deep, as `bt-runtime` checks
    /// it), every flag, move, slot, region and guard index in range, every move table
    /// and region sized for the world's states, every action one of the world's, and
    /// every formula over declared propositions. Then ticking it never panics.
    pub fn validate(&self, world: &World, symbols: &Symbols) -> Result<()> {
        let bad = |msg: String| Err(Error::new(ErrorKind::Tree, msg));
        let n = self.nodes.len();
        if n == 0 || n > bt_runtime::MAX_NODES {
            return bad(format!(
                "a tree needs between 1 and {} nodes; this one has {n}",
                bt_runtime::MAX_NODES
            ));
        }
        self.check_shape()?;
        if let Err(e) = Machine::new(self).check() {
            return bad(format!("the tree is malformed: {e}"));
        }
        let states = world.num_states();
        for (i, m) in self.moves.iter().enumerate() {
            let want = states * m.ranks as usize;
            if m.entries.len() != want {
                return bad(format!(
                    "move table {i} (`{}`) has {} entries; {} slots x {states} states need {want}",
                    m.name,
                    m.entries.len(),
                    m.ranks
                ));
            }
            if m.value.len() != states {
                return bad(format!(
                    "move table {i} (`{}`) has {} values; the world has {states} states",
                    m.name,
                    m.value.len()
                ));
            }
            for (k, e) in m.entries.iter().enumerate() {
                if e.action == super::Entry::NONE {
                    continue;
                }
                if e.action as usize >= world.num_actions() {
                    return bad(format!(
                        "move table {i} (`{}`), state {}, slot {}: action {} is not one of the world's {} actions",
                        m.name,
                        world.state_name((k / m.ranks as usize) as u32),
                        k % m.ranks as usize,
                        e.action,
                        world.num_actions()
                    ));
                }
                if e.guard as usize >= self.guards.len() {
                    return bad(format!(
                        "move table {i} (`{}`), state {}, slot {}: guard {} is out of range (the tree has {} guards)",
                        m.name,
                        world.state_name((k / m.ranks as usize) as u32),
                        k % m.ranks as usize,
                        e.guard,
                        self.guards.len()
                    ));
                }
            }
        }
        for (i, r) in self.regions.iter().enumerate() {
            if r.bits.len() != states.div_ceil(64) {
                return bad(format!(
                    "region {i} (`{}`) has {} words; {states} states need {}",
                    r.name,
                    r.bits.len(),
                    states.div_ceil(64)
                ));
            }
        }
        for (i, g) in self.guards.iter().enumerate() {
            check_formula(g, symbols).map_err(|p| {
                Error::new(
                    ErrorKind::Tree,
                    format!("guard {i} names proposition {p:?}, which is not declared"),
                )
            })?;
        }
        for (id, node) in self.nodes.iter().enumerate() {
            let problem = match node {
                Node::Sequence { .. } | Node::Fallback { .. } => None,
                Node::Condition(Condition::Formula(f)) => check_formula(f, symbols)
                    .err()
                    .map(|p| format!("names proposition {p:?}, which is not declared")),
                Node::Condition(Condition::Flag(f))
                | Node::Action(Action::SetFlag(f))
                | Node::Action(Action::ClearFlag(f)) => (*f as usize >= self.flags.len())
                    .then(|| format!("uses flag {f}; the tree has {}", self.flags.len())),
                Node::Condition(Condition::InRegion(r)) => (*r as usize >= self.regions.len())
                    .then(|| format!("uses region {r}; the tree has {}", self.regions.len())),
                Node::Condition(Condition::Guard { mov, rank })
                | Node::Action(Action::Step { mov, rank }) => match self.moves.get(*mov as usize) {
                    None => Some(format!(
                        "uses move table {mov}; the tree has {}",
                        self.moves.len()
                    )),
                    Some(m) if *rank >= m.ranks => Some(format!(
                        "uses slot {rank} of move table {mov}, which has {}",
                        m.ranks
                    )),
                    Some(_) => None,
                },
            };
            if let Some(p) = problem {
                return bad(format!("node {id} {p}"));
            }
        }
        Ok(())
    }

    /// Check that every id of the tree fits its `u16`: at most [`MAX_TREE_NODES`] nodes,
    /// and as many flags, move tables, regions and guards. Synthesis calls it last, so a
    /// task too large for the ids is an error with the figure (located at the spec's
    /// task) rather than a tree whose ids wrapped.
    pub fn check_size(&self, spec: &Spec) -> Result<()> {
        let counts = [
            ("nodes", self.nodes.len()),
            ("memory flags", self.flags.len()),
            ("move tables", self.moves.len()),
            ("regions", self.regions.len()),
            ("guards", self.guards.len()),
        ];
        match counts.iter().find(|(_, n)| *n > MAX_TREE_NODES) {
            None => Ok(()),
            Some((what, n)) => Err(spec
                .source
                .error(
                    ErrorKind::Limit,
                    spec.task_span.clone(),
                    format!(
                        "the task needs a tree with {n} {what}; at most {MAX_TREE_NODES} are supported (ids are 16-bit)"
                    ),
                )
                .with_help("split the task, or merge conjuncts that repeat the same goal")),
        }
    }

    /// The root's subtree is a tree no deeper than [`MAX_TREE_DEPTH`], walked without
    /// recursion (the runtime's own check recurses, so it must not see a deep chain).
    fn check_shape(&self) -> Result<()> {
        let n = self.nodes.len();
        let bad = |msg: String| Err(Error::new(ErrorKind::Tree, msg));
        if self.root as usize >= n {
            return bad(format!(
                "the root is node {}, but the tree has {n} nodes",
                self.root
            ));
        }
        let mut seen = vec![false; n];
        let mut stack = vec![(self.root, 1usize)];
        seen[self.root as usize] = true;
        while let Some((id, depth)) = stack.pop() {
            if depth > MAX_TREE_DEPTH {
                return bad(format!(
                    "the tree is deeper than {MAX_TREE_DEPTH} levels (at node {id})"
                ));
            }
            for &c in self.children(id) {
                if c as usize >= n {
                    return bad(format!(
                        "node {id} has child {c}, but the tree has {n} nodes"
                    ));
                }
                // Seen before: reached twice, or an ancestor (a cycle).
                if seen[c as usize] {
                    return bad(format!(
                        "node {c} is reached twice from the root (a shared node or a cycle)"
                    ));
                }
                seen[c as usize] = true;
                stack.push((c, depth + 1));
            }
        }
        Ok(())
    }
}

/// `Ok` when every proposition `f` names is declared in `symbols`; else the first that
/// is not.
pub(crate) fn check_formula(f: &BoolExpr, symbols: &Symbols) -> Result<(), Prop> {
    let mut bad = None;
    f.any_prop(&mut |p| {
        let ok = match p {
            Prop::Agent(i) => (i as usize) < symbols.agent.len(),
            Prop::Env(i) => (i as usize) < symbols.env.len(),
        };
        if !ok {
            bad = Some(p);
        }
        !ok
    });
    bad.map_or(Ok(()), Err)
}

#[cfg(test)]
mod size_tests {
    use crate::limits::MAX_TREE_NODES;
    use crate::tree::{Condition, Node, Tree};
    use crate::{ErrorKind, Source, Spec};

    #[test]
    fn a_tree_too_large_for_16_bit_ids_is_refused_with_the_figure() {
        let spec = Spec::parse(Source::new(
            "spec.toml",
            "task = \"F goal\"\n[world]\nkind = \"grid\"\nstart = [0, 0]\nmap = \"\"\"\n.g\n\"\"\"\n[world.legend]\n\".\" = []\n\"g\" = [\"goal\"]\n",
        ))
        .expect("loads");
        let leaf = Node::Condition(Condition::Formula(crate::ltl::BoolExpr::Const(true)));
        let mut tree = Tree {
            nodes: vec![leaf; MAX_TREE_NODES],
            ..Tree::default()
        };
        tree.check_size(&spec)
            .expect("exactly at the limit is fine");
        tree.nodes.push(tree.nodes[0].clone());
        let e = tree.check_size(&spec).expect_err("one more is refused");
        assert_eq!(e.kind, ErrorKind::Limit);
        assert!(
            e.message.contains(&format!("{} nodes", MAX_TREE_NODES + 1)),
            "{}",
            e.message
        );
        assert_eq!(e.position().as_deref(), Some("spec.toml:1:8"));
    }
}
