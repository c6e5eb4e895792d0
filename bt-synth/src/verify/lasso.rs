//! Counterexamples as lassos: a finite prefix from an initial state and a cycle that
//! repeats forever, both as readable steps of the closed loop.

use std::collections::{HashMap, VecDeque};

use serde::Serialize;

use super::classes::Classes;
use super::product::{Product, ROOT};
use crate::ltl::{Prop, Symbols};
use crate::tree::Tree;
use crate::world::World;

/// One tick of a run: where the agent is, what it and the environment see, and what the
/// tree does.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Step {
    /// The tick.
    pub tick: usize,
    /// The world state's name, e.g. `(7,1)`.
    pub state: String,
    /// The world state's index.
    pub state_index: u32,
    /// The agent propositions that hold there.
    pub labels: Vec<String>,
    /// The environment propositions that hold (those the closed loop reads): one
    /// valuation of the class of valuations the run is in, all of which the closed loop
    /// answers alike (the least; in a cycle, one that keeps the `FG b` assumptions and,
    /// where it can, shows a `GF b` not shown yet).
    pub env: Vec<String>,
    /// The tree's memory flags that are set before the tick.
    pub flags: Vec<String>,
    /// The action the tree chooses.
    pub action: String,
}

/// The states from an initial state to `v`, both included, along the BFS tree (a
/// shortest path).
pub(super) fn prefix(p: &Product, v: u32) -> Vec<u32> {
    let mut path = vec![v];
    let mut at = v;
    while p.parent[at as usize] != ROOT {
        at = p.parent[at as usize];
        path.push(at);
    }
    path.reverse();
    path
}

/// A shortest path from `from` along edges with `step_ok` to a state with `goal`: the
/// states after `from`, the goal included. With `at_least_one` the path takes a step
/// even if `from` is a goal (to close a cycle); without, it is empty then.
pub(super) fn path(
    p: &Product,
    from: u32,
    goal: impl Fn(u32) -> bool,
    step_ok: impl Fn(u32, u32) -> bool,
    at_least_one: bool,
) -> Option<Vec<u32>> {
    if !at_least_one && goal(from) {
        return Some(Vec::new());
    }
    let graph = p.graph();
    let mut parent: HashMap<u32, u32> = HashMap::new();
    parent.insert(from, ROOT);
    let mut queue = VecDeque::from([from]);
    while let Some(u) = queue.pop_front() {
        for &w in graph.succ(u) {
            if !step_ok(u, w) {
                continue;
            }
            if goal(w) {
                let mut out = vec![w];
                let mut at = u;
                while at != from {
                    out.push(at);
                    at = parent[&at];
                }
                out.reverse();
                return Some(out);
            }
            if let std::collections::hash_map::Entry::Vacant(slot) = parent.entry(w) {
                slot.insert(u);
                queue.push_back(w);
            }
        }
    }
    None
}

/// A cycle through `entry` inside the component `members`, along edges with `step_ok`,
/// that visits a state of each `required` set. Starts with `entry`; the state after the
/// last one is `entry` again. `None` only if `members` is not strongly connected.
pub(super) fn cycle(
    p: &Product,
    members: &[u32],
    entry: u32,
    step_ok: impl Fn(u32, u32) -> bool,
    required: &[&dyn Fn(u32) -> bool],
) -> Option<Vec<u32>> {
    let mut inside = vec![false; p.len()];
    for &m in members {
        inside[m as usize] = true;
    }
    let ok = |u: u32, w: u32| inside[w as usize] && step_ok(u, w);
    let mut out = vec![entry];
    for r in required {
        if out.iter().any(|&v| r(v)) {
            continue;
        }
        let at = *out.last()?;
        out.extend(path(p, at, |v| inside[v as usize] && r(v), ok, false)?);
    }
    let at = *out.last()?;
    let back = path(p, at, |v| v == entry, ok, true)?;
    out.extend(&back[..back.len() - 1]);
    Some(out)
}

/// Names and values for turning product states into [`Step`]s.
pub(super) struct Namer<'a> {
    pub world: &'a World,
    pub symbols: &'a Symbols,
    pub tree: &'a Tree,
    pub classes: &'a Classes<'a>,
}

impl Namer<'_> {
    /// The steps of `ids`, numbered from tick `first`, each with its cell's
    /// representative valuation.
    pub(super) fn steps(&self, p: &Product, ids: &[u32], first: usize) -> Vec<Step> {
        ids.iter()
            .enumerate()
            .map(|(k, &v)| self.step(p, v, first + k))
            .collect()
    }

    /// The steps of a fair cycle `ids`: each with a valuation of its cell that keeps the
    /// `FG b` assumptions, and, at the first state where a `GF b` not yet shown can
    /// hold, one where it does (any valuation of a cell has the same successors, so the
    /// run stays one the closed loop can take).
    pub(super) fn cycle_steps(&self, p: &Product, ids: &[u32], first: usize) -> Vec<Step> {
        let recurrent = &self.classes.recurrent;
        let mut shown = vec![false; recurrent.len()];
        ids.iter()
            .enumerate()
            .map(|(k, &v)| {
                let (cells, c) = p.class(self.classes, v);
                let env = (0..recurrent.len())
                    .filter(|&i| !shown[i])
                    .find_map(|i| cells.recurrent(c, i))
                    .unwrap_or_else(|| cells.fair_rep(c));
                let label = self.world.label(p.state[v as usize]);
                for (seen, b) in shown.iter_mut().zip(recurrent) {
                    *seen |= b.eval(label, env);
                }
                self.step_with(p, v, first + k, env)
            })
            .collect()
    }

    /// Product state `v` as the step at `tick`.
    pub(super) fn step(&self, p: &Product, v: u32, tick: usize) -> Step {
        let (cells, c) = p.class(self.classes, v);
        self.step_with(p, v, tick, cells.rep[c as usize])
    }

    /// Product state `v` as the step at `tick`, the environment showing `env` (a
    /// valuation of its cell).
    fn step_with(&self, p: &Product, v: u32, tick: usize, env: u64) -> Step {
        let v = v as usize;
        let s = p.state[v];
        let label = self.world.label(s);
        let memory = &p.memories[p.mem[v] as usize];
        Step {
            tick,
            state: self.world.state_name(s),
            state_index: s,
            labels: (0..self.symbols.agent.len())
                .filter(|&i| label >> i & 1 == 1)
                .map(|i| self.symbols.agent[i].clone())
                .collect(),
            env: self
                .classes
                .env()
                .props
                .iter()
                .filter(|&&i| env >> i & 1 == 1)
                .map(|&i| self.symbols.name(Prop::Env(i)).to_string())
                .collect(),
            flags: memory
                .flags
                .iter()
                .zip(&self.tree.flags)
                .filter(|(on, _)| **on)
                .map(|(_, f)| f.name.clone())
                .collect(),
            action: self
                .world
                .actions()
                .get(p.action[v] as usize)
                .cloned()
                .unwrap_or_default(),
        }
    }
}
