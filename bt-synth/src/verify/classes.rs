//! Classes of environment valuations. At a world state only a few Boolean formulas
//! decide what the closed loop does next, its atoms: the tree's conditions and the guards
//! of the state's move-table entries, the monitors' formulas, the `G b` assumptions and
//! the `b` and `c` of `G(b -> X c)` and `FG(b -> X c)`. Valuations that give every atom
//! the same value (a cell of the partition they induce) tick the tree alike, update the
//! monitors alike, meet the same safety verdicts and are allowed the same next cells, so
//! the product has one state per cell, not per valuation, and ticks the tree with the
//! cell's least valuation (its representative).
//!
//! `GF b` and `FG b` are not atoms: a cell meets them when it meets `b` (for `FG`, every
//! persistent `b` at once), since an environment going round a cycle can pick, on each
//! visit, a valuation of the cell in whichever set it needs.

use super::env::{Assumptions, EnvSpace};
use super::monitor::Monitors;
use super::product::FxMap;
use super::sets::{Set, Sets};
use crate::error::{Error, ErrorKind, Result};
use crate::limits::MAX_PRODUCT_STATES;
use crate::ltl::BoolExpr;
use crate::tree::Tree;
use crate::world::World;

/// The partition of all valuations by `atoms`: each cell with its least valuation, in
/// ascending order of those (the order in which enumerating valuations would first meet
/// the cells). `None` once it would have more than `limit` cells.
pub(super) fn partition(
    sets: &mut Sets<'_>,
    atoms: &[Set],
    limit: usize,
) -> Option<Vec<(Set, u64)>> {
    let mut cells = vec![sets.all()];
    let mut seen: FxMap<Set, ()> = FxMap::default();
    let every = sets.singletons();
    for &a in atoms.iter().chain(&every) {
        if sets.is_const(a) || seen.contains_key(&a) {
            continue;
        }
        let not_a = sets.not(a);
        seen.insert(a, ());
        seen.insert(not_a, ());
        let mut next = Vec::with_capacity(cells.len());
        for &c in &cells {
            let inside = sets.and(c, a);
            if sets.is_empty(inside) || inside == c {
                next.push(c);
            } else {
                next.push(inside);
                next.push(sets.and(c, not_a));
            }
        }
        if next.len() > limit {
            return None;
        }
        cells = next;
    }
    let mut out: Vec<(Set, u64)> = cells
        .into_iter()
        .map(|c| (c, sets.least(c).unwrap_or(0)))
        .collect();
    out.sort_unstable_by_key(|&(_, rep)| rep);
    Some(out)
}

/// The cells of one partition and what the fairness assumptions see in them.
pub(super) struct Cells {
    /// Each cell's least valuation: the tree is ticked, and the monitors and the
    /// assumptions' steps evaluated, with it.
    pub rep: Vec<u64>,
    /// Whether the cell meets every `FG b` at once.
    fair: Vec<bool>,
    /// A valuation of the cell that keeps every `FG b` (the representative if none).
    fair_rep: Vec<u64>,
    /// `[cell * recurrent + i]`: a valuation of the cell with `GF b_i` and every `FG b`,
    /// if there is one.
    gf: Vec<Option<u64>>,
    recurrent: usize,
}

impl Cells {
    /// Number of cells.
    pub(super) fn len(&self) -> usize {
        self.rep.len()
    }

    /// Whether a fair cycle may pass through cell `c` (it meets every `FG b` at once).
    pub(super) fn fair(&self, c: u32) -> bool {
        self.fair[c as usize]
    }

    /// A valuation of cell `c` for a fair cycle: inside every `FG b` where it can be.
    pub(super) fn fair_rep(&self, c: u32) -> u64 {
        self.fair_rep[c as usize]
    }

    /// A valuation of cell `c` that meets the `i`-th `GF b` and every `FG b`, if any.
    pub(super) fn recurrent(&self, c: u32, i: usize) -> Option<u64> {
        self.gf[c as usize * self.recurrent + i]
    }
}

/// What every state with one label shares.
struct Label {
    /// The atoms that do not depend on the state's neighbours or move tables.
    atoms: Vec<Set>,
    /// The conjunction of the `FG b`.
    persistent: Set,
    /// Each `GF b`.
    recurrent: Vec<Set>,
    /// The `q` of each `G(q -> X p)`.
    edge_q: Vec<Set>,
    /// Bitset over the `G(q -> X p)` whose `p` can be false here.
    open: Vec<u64>,
}

/// The partitions of the states the product meets, built on demand and shared by
/// states with the same atoms.
pub(super) struct Classes<'a> {
    env: &'a EnvSpace,
    world: &'a World,
    tree: &'a Tree,
    sets: Sets<'a>,
    /// Atoms at every state.
    label_formulas: Vec<&'a BoolExpr>,
    edges: Vec<(&'a BoolExpr, &'a BoolExpr)>,
    persistent: Vec<&'a BoolExpr>,
    /// The `GF b` assumptions, in order.
    pub recurrent: Vec<&'a BoolExpr>,
    guard_reads_env: Vec<bool>,
    guards: FxMap<(u16, u64), Set>,
    labels: Vec<Label>,
    label_ids: FxMap<u64, u32>,
    parts: Vec<Cells>,
    part_ids: FxMap<(u64, Vec<Set>), u32>,
    /// The partition of each world state met (a map: the closed loop may meet few of a
    /// large world's states, and a table per state would cost a pass over all).
    of_state: FxMap<u32, u32>,
}

impl<'a> Classes<'a> {
    /// The classes of the closed loop of `tree` in `world` with `monitors` under
    /// `assume`; nothing is built yet.
    pub(super) fn new(
        env: &'a EnvSpace,
        world: &'a World,
        tree: &'a Tree,
        monitors: &'a Monitors,
        assume: &Assumptions<'a>,
    ) -> Classes<'a> {
        let mut label_formulas: Vec<&'a BoolExpr> = tree
            .nodes
            .iter()
            .filter_map(|n| match n {
                crate::tree::Node::Condition(crate::tree::Condition::Formula(f)) => Some(f),
                _ => None,
            })
            .collect();
        label_formulas.extend(monitors.atoms());
        label_formulas.extend(&assume.always);
        for &(b, c) in assume.step.iter().chain(&assume.eventual) {
            label_formulas.extend([b, c]);
        }
        label_formulas.retain(|f| f.mentions_env());
        Classes {
            env,
            world,
            tree,
            sets: Sets::new(env),
            label_formulas,
            edges: monitors.edges(),
            persistent: assume.persistent.clone(),
            recurrent: assume.recurrent.clone(),
            guard_reads_env: tree.guards.iter().map(BoolExpr::mentions_env).collect(),
            guards: FxMap::default(),
            labels: Vec::new(),
            label_ids: FxMap::default(),
            parts: Vec::new(),
            part_ids: FxMap::default(),
            of_state: FxMap::default(),
        }
    }

    /// The environment's propositions.
    pub(super) fn env(&self) -> &'a EnvSpace {
        self.env
    }

    /// Partition `id`, as [`Self::build`] returned it.
    pub(super) fn part(&self, id: u32) -> &Cells {
        &self.parts[id as usize]
    }

    /// The partition of world state `s`, which [`Self::build`] must have made.
    pub(super) fn cells(&self, s: u32) -> &Cells {
        self.part(self.of_state[&s])
    }

    /// Cells summed over the distinct partitions made.
    pub(super) fn cells_met(&self) -> usize {
        self.parts.iter().map(Cells::len).sum()
    }

    /// Make the partition of world state `s` (once) and return its id; an error past
    /// [`MAX_PRODUCT_STATES`] cells.
    pub(super) fn build(&mut self, s: u32) -> Result<u32> {
        if let Some(&id) = self.of_state.get(&s) {
            return Ok(id);
        }
        let id = self.make(s)?;
        self.of_state.insert(s, id);
        Ok(id)
    }

    fn make(&mut self, s: u32) -> Result<u32> {
        let label = self.world.label(s);
        let here = self.label(label);
        // The `q` of `G(q -> X p)` matters only where a successor (the agent's own
        // state included: an unavailable action leaves it there) can violate `p`.
        let mut extra: Vec<Set> = Vec::new();
        if !self.edges.is_empty() {
            let mut open = vec![0u64; self.labels[here].open.len()];
            for t in self.world.post(s).chain(std::iter::once(s)) {
                let there = self.label(self.world.label(t));
                for (o, w) in open.iter_mut().zip(&self.labels[there].open) {
                    *o |= w;
                }
            }
            let q = &self.labels[here].edge_q;
            for (k, &b) in q.iter().enumerate() {
                if open[k / 64] >> (k % 64) & 1 == 1 {
                    extra.push(b);
                }
            }
        }
        for m in &self.tree.moves {
            for r in 0..m.ranks {
                let Some(e) = m.entry(s, r) else { continue };
                if !self
                    .guard_reads_env
                    .get(e.guard as usize)
                    .copied()
                    .unwrap_or(false)
                {
                    continue;
                }
                let b = match self.guards.get(&(e.guard, label)) {
                    Some(&b) => b,
                    None => {
                        let g = &self.tree.guards[e.guard as usize];
                        let b = self.sets.formula(g, label);
                        self.guards.insert((e.guard, label), b);
                        b
                    }
                };
                extra.push(b);
            }
        }
        extra.retain(|&b| !self.sets.is_const(b));
        extra.sort_unstable();
        extra.dedup();
        let key = (label, extra.clone());
        if let Some(&id) = self.part_ids.get(&key) {
            return Ok(id);
        }
        let l = &self.labels[here];
        let mut atoms = l.atoms.clone();
        atoms.extend(extra);
        let (persistent, recurrent) = (l.persistent, l.recurrent.clone());
        let cells = partition(&mut self.sets, &atoms, MAX_PRODUCT_STATES).ok_or_else(|| {
            Error::new(
                ErrorKind::NotImplemented,
                format!(
                    "at {} the closed loop tells more than {MAX_PRODUCT_STATES} classes of environment valuations apart; the verifier stops there",
                    self.world.state_name(s)
                ),
            )
        })?;
        let mut part = Cells {
            rep: Vec::with_capacity(cells.len()),
            fair: Vec::with_capacity(cells.len()),
            fair_rep: Vec::with_capacity(cells.len()),
            gf: Vec::with_capacity(cells.len() * recurrent.len()),
            recurrent: recurrent.len(),
        };
        for (c, rep) in cells {
            let fair = self.sets.and(c, persistent);
            part.rep.push(rep);
            part.fair.push(!self.sets.is_empty(fair));
            part.fair_rep.push(self.sets.least(fair).unwrap_or(rep));
            for &b in &recurrent {
                let visit = self.sets.and(fair, b);
                part.gf.push(self.sets.least(visit));
            }
        }
        let id = self.parts.len() as u32;
        self.parts.push(part);
        self.part_ids.insert(key, id);
        Ok(id)
    }

    /// The index of the shared data of `label`, made once.
    fn label(&mut self, label: u64) -> usize {
        if let Some(&i) = self.label_ids.get(&label) {
            return i as usize;
        }
        let sets = &mut self.sets;
        let mut atoms: Vec<Set> = Vec::with_capacity(self.label_formulas.len());
        for f in &self.label_formulas {
            let a = sets.formula(f, label);
            if !sets.is_const(a) {
                atoms.push(a);
            }
        }
        atoms.sort_unstable();
        atoms.dedup();
        let mut persistent = sets.all();
        for b in &self.persistent {
            let x = sets.formula(b, label);
            persistent = sets.and(persistent, x);
        }
        let recurrent = self
            .recurrent
            .iter()
            .map(|b| sets.formula(b, label))
            .collect();
        let mut open = vec![0u64; self.edges.len().div_ceil(64)];
        let mut edge_q = Vec::with_capacity(self.edges.len());
        for (k, (q, p)) in self.edges.iter().enumerate() {
            edge_q.push(sets.formula(q, label));
            if sets.formula(p, label) != sets.all() {
                open[k / 64] |= 1 << (k % 64);
            }
        }
        let i = self.labels.len();
        self.labels.push(Label {
            atoms,
            persistent,
            recurrent,
            edge_q,
            open,
        });
        self.label_ids.insert(label, i as u32);
        i
    }
}
