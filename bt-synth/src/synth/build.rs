//! Lowering a [`Plan`] to the tree of paper eq. 13.
//!
//! Root `→(M, BT2, BT5, BT4, BT6)`, each present only when needed:
//! - `M`, flag monitors ticked first on every tick, because a response's trigger may be
//!   a one-tick event that must be recorded whatever subtree is running;
//! - `BT2`, `→` of `?(p, p*, Move p)` for each `F p`, with `p*` set when `p` is met;
//! - `BT5`, `?(in W, Move W)`: reach the steady region (and, for `FG p`, stay in it);
//! - `BT4`, `→*` of one child per `GF p` and per `G(q -> F p)`: the memory sequence
//!   serves them in turn, so a response cannot starve a recurrence;
//! - `BT6`, a move that holds the agent safe where staying put is not always safe.
//!
//! Safety parts are not subtrees: they are the guards of every move's actions.

use std::collections::HashMap;

use super::attractor::INF;
use super::constraints::Constraints;
use super::envspace::EnvMask;
use super::plan::{goal_formula, Plan};
use crate::ltl::{BoolExpr, TaskPart};
use crate::spec::Spec;
use crate::tree::{Action, Condition, Entry, Flag, MoveTable, Node, NodeId, Region, Tree};
use crate::world::STAY;

struct Builder<'a> {
    spec: &'a Spec,
    c: &'a Constraints,
    tree: Tree,
    guards: HashMap<BoolExpr, u16>,
    /// Guard index by (valuations, possible valuations): most entries share a few.
    by_mask: HashMap<(EnvMask, EnvMask), u16>,
}

/// Build the tree for `plan`.
pub fn build(spec: &Spec, c: &Constraints, plan: &Plan) -> Tree {
    let mut b = Builder {
        spec,
        c,
        tree: Tree::default(),
        guards: HashMap::new(),
        by_mask: HashMap::new(),
    };
    let mut root = Vec::new();
    let mut monitors = Vec::new();
    let mut steady = Vec::new();
    let yes = || BoolExpr::Const(true);

    for goal in &plan.steady {
        let i = goal.conjunct;
        let text = &spec.task[i].text;
        let p = goal_formula(spec, i).clone();
        let mov = b.move_from_levels(&format!("Move to {}", show(spec, &p)), &goal.level);
        let child = match &spec.task[i].kind {
            TaskPart::Response { q, .. } => {
                let flag = b.flag(
                    &format!("pending[{}]", show(spec, &p)),
                    &format!("`{text}`: triggered, not yet met"),
                );
                let cp = b.cond(Condition::Formula(p.clone()));
                let clear = b.add(Node::Action(Action::ClearFlag(flag)));
                let met = b.seq(vec![cp, clear], false, "met");
                let cq = b.cond(Condition::Formula(q.clone()));
                let set = b.add(Node::Action(Action::SetFlag(flag)));
                let trig = b.seq(vec![cq, set], false, "triggered");
                let t = b.cond(Condition::Formula(yes()));
                monitors.push(b.fallback(vec![met, trig, t], false, &format!("monitor {text}")));
                let pending = b.cond(Condition::Flag(flag));
                let serve = b.seq(vec![pending, mov], false, "serve");
                let t = b.cond(Condition::Formula(yes()));
                b.fallback(vec![serve, t], false, &format!("BT3: {text}"))
            }
            TaskPart::Recurrence { q, .. } if *q != yes() => {
                let flag = b.flag(
                    &format!("triggered[{}]", show(spec, q)),
                    &format!("`{text}`: its trigger has held"),
                );
                let cq = b.cond(Condition::Formula(q.clone()));
                let set = b.add(Node::Action(Action::SetFlag(flag)));
                let trig = b.seq(vec![cq, set], false, "triggered");
                let t = b.cond(Condition::Formula(yes()));
                monitors.push(b.fallback(vec![trig, t], false, &format!("monitor {text}")));
                let cp = b.cond(Condition::Formula(p));
                let on = b.cond(Condition::Flag(flag));
                let go = b.seq(vec![on, mov], false, "go");
                let t = b.cond(Condition::Formula(yes()));
                b.fallback(vec![cp, go, t], false, &format!("BT4: {text}"))
            }
            _ => {
                let cp = b.cond(Condition::Formula(p));
                b.fallback(vec![cp, mov], false, &format!("BT4: {text}"))
            }
        };
        steady.push(child);
    }
    if !monitors.is_empty() {
        root.push(b.seq(monitors, false, "monitors"));
    }

    if !plan.reach.is_empty() {
        let mut bt2 = Vec::new();
        for (i, level) in &plan.reach {
            let p = goal_formula(spec, *i).clone();
            let name = show(spec, &p);
            let flag = b.flag(
                &format!("{name}*"),
                &format!("`{}` has been met", spec.task[*i].text),
            );
            let cp = b.cond(Condition::Formula(p));
            let set = b.add(Node::Action(Action::SetFlag(flag)));
            let met = b.seq(vec![cp, set], false, "met");
            let was = b.cond(Condition::Flag(flag));
            let mov = b.move_from_levels(&format!("Move to {name}"), level);
            // A response served on the way into the steady region (which its trigger
            // never reaches) is met once after every earlier trigger.
            let label = match spec.task[*i].kind {
                TaskPart::Response { .. } => format!(
                    "BT2: F {name}, serving {} before the steady region",
                    spec.task[*i].text
                ),
                _ => format!("BT2: {}", spec.task[*i].text),
            };
            bt2.push(b.fallback(vec![met, was, mov], false, &label));
        }
        root.push(b.seq(bt2, false, "BT2: reach"));
    }

    let region = b.region("W", "the steady region", &plan.region);
    if let Some(level) = &plan.enter {
        let inside = b.cond(Condition::InRegion(region));
        let mov = b.move_from_levels("Move into W", level);
        let label = if plan.persistence.is_empty() {
            "BT5: enter the steady region".to_string()
        } else {
            let texts: Vec<&str> = plan
                .persistence
                .iter()
                .map(|&i| spec.task[i].text.as_str())
                .collect();
            format!("BT5: {}", texts.join(" & "))
        };
        root.push(b.fallback(vec![inside, mov], false, &label));
    }
    if !steady.is_empty() {
        root.push(b.seq(steady, true, "BT4: steady cycle"));
    }
    if let Some(idle) = b.hold_safe(&plan.region) {
        root.push(idle);
    }
    let id = b.seq(root, false, "root");
    b.tree.root = id;
    b.tree
}

fn show(spec: &Spec, f: &BoolExpr) -> String {
    f.display(&spec.symbols)
}

impl Builder<'_> {
    fn add(&mut self, node: Node) -> NodeId {
        self.tree.nodes.push(node);
        (self.tree.nodes.len() - 1) as NodeId
    }

    fn cond(&mut self, c: Condition) -> NodeId {
        self.add(Node::Condition(c))
    }

    fn seq(&mut self, children: Vec<NodeId>, memory: bool, label: &str) -> NodeId {
        self.add(Node::Sequence {
            children,
            memory,
            label: label.to_string(),
        })
    }

    fn fallback(&mut self, children: Vec<NodeId>, memory: bool, label: &str) -> NodeId {
        self.add(Node::Fallback {
            children,
            memory,
            label: label.to_string(),
        })
    }

    fn flag(&mut self, name: &str, doc: &str) -> u16 {
        self.tree.flags.push(Flag {
            name: name.to_string(),
            doc: doc.to_string(),
        });
        (self.tree.flags.len() - 1) as u16
    }

    fn region(&mut self, name: &str, doc: &str, set: &[bool]) -> u16 {
        let mut bits = vec![0u64; set.len().div_ceil(64)];
        for (s, _) in set.iter().enumerate().filter(|(_, &b)| b) {
            bits[s / 64] |= 1 << (s % 64);
        }
        self.tree.regions.push(Region {
            name: name.to_string(),
            doc: doc.to_string(),
            bits,
        });
        (self.tree.regions.len() - 1) as u16
    }

    fn guard(&mut self, mask: EnvMask, possible: EnvMask) -> u16 {
        if let Some(&g) = self.by_mask.get(&(mask, possible)) {
            return g;
        }
        let space = &self.c.space;
        let f = space.formula(mask & possible, space.full() & !possible);
        let next = self.tree.guards.len() as u16;
        let g = *self.guards.entry(f.clone()).or_insert_with(|| {
            self.tree.guards.push(f);
            next
        });
        self.by_mask.insert((mask, possible), g);
        g
    }

    /// A `Move`: per state, the moves to strictly lower values in ascending order of
    /// value, then a guarded wait where the agent may have to wait.
    fn move_from_levels(&mut self, name: &str, level: &[u32]) -> NodeId {
        let world = &self.spec.world;
        let mut rows: Vec<Vec<(u8, EnvMask)>> = vec![Vec::new(); world.num_states()];
        for s in 0..world.num_states() as u32 {
            let here = level[s as usize];
            if here == 0 || here == INF {
                continue;
            }
            let possible = self.c.possible(s);
            let mut options: Vec<(u32, u8, EnvMask)> = Vec::new();
            for (a, t) in world.moves(s) {
                let g = self.c.guard(s, a) & possible;
                if level[t as usize] < here
                    && g != 0
                    && !options.iter().any(|o| world.tau(s, o.1) == Some(t))
                {
                    options.push((level[t as usize], a, g));
                }
            }
            options.sort_by_key(|&(l, a, _)| (l, a));
            let covered = options.iter().fold(0, |m, o| m | o.2);
            let mut row: Vec<(u8, EnvMask)> = options.into_iter().map(|(_, a, g)| (a, g)).collect();
            if possible & !covered != 0 {
                row.push((STAY, self.c.guard(s, STAY) & possible));
            }
            rows[s as usize] = row;
        }
        self.move_table(name, rows, level.to_vec())
    }

    /// `BT6`, when staying put is not always safe in the steady region: per state, stay
    /// where it is safe, else any safe move that stays in the region.
    fn hold_safe(&mut self, region: &[bool]) -> Option<NodeId> {
        let world = &self.spec.world;
        let needed = (0..world.num_states() as u32)
            .any(|s| region[s as usize] && self.c.possible(s) & !self.c.guard(s, STAY) != 0);
        if !needed {
            return None;
        }
        let mut rows: Vec<Vec<(u8, EnvMask)>> = vec![Vec::new(); world.num_states()];
        for s in 0..world.num_states() as u32 {
            if !region[s as usize] {
                continue;
            }
            let possible = self.c.possible(s);
            let mut row: Vec<(u8, EnvMask)> = Vec::new();
            for (a, t) in world.moves(s) {
                let g = self.c.guard(s, a) & possible;
                if region[t as usize] && g != 0 && !row.iter().any(|o| world.tau(s, o.0) == Some(t))
                {
                    row.push((a, g));
                }
            }
            rows[s as usize] = row;
        }
        let value = region.iter().map(|&b| if b { 0 } else { INF }).collect();
        let mov = self.move_table("Hold safe", rows, value);
        let Node::Fallback { label, .. } = &mut self.tree.nodes[mov as usize] else {
            return Some(mov);
        };
        *label = "BT6: Hold safe".to_string();
        Some(mov)
    }

    fn move_table(&mut self, name: &str, rows: Vec<Vec<(u8, EnvMask)>>, value: Vec<u32>) -> NodeId {
        let ranks = rows.iter().map(Vec::len).max().unwrap_or(0).max(1) as u8;
        let mut entries = vec![Entry::EMPTY; rows.len() * ranks as usize];
        for (s, row) in rows.iter().enumerate() {
            let possible = self.c.possible(s as u32);
            for (r, &(action, mask)) in row.iter().enumerate() {
                let guard = self.guard(mask, possible);
                entries[s * ranks as usize + r] = Entry { action, guard };
            }
        }
        let mov = self.tree.moves.len() as u16;
        self.tree.moves.push(MoveTable {
            name: name.to_string(),
            ranks,
            entries,
            value,
        });
        let slots: Vec<NodeId> = (0..ranks)
            .map(|rank| {
                let g = self.cond(Condition::Guard { mov, rank });
                let s = self.add(Node::Action(Action::Step { mov, rank }));
                self.seq(vec![g, s], false, "guarded action")
            })
            .collect();
        self.fallback(slots, false, name)
    }
}
