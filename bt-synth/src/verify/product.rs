//! The closed loop as an explicit graph: breadth-first exploration of every reachable
//! product state `(s, tree memory, cell of e, monitor bits)`.
//!
//! A product state is tick t before the tree is ticked: the agent in `s_t`, the tree's
//! memory from the earlier ticks, the class of the environment's `e_t` (a cell of the
//! valuations that `s_t`'s atoms tell apart, `classes`), and the task monitors over
//! `w_0 .. w_t`. Its successors: one [`Machine::step`] with the cell's representative
//! (tick the tree through `bt-runtime`'s interpreter: action `a_t`, new memory, every
//! valuation of the cell giving the same; then move to `s_{t+1} = tau(s_t, a_t)`, an
//! unavailable action leaving the agent in place), and let the environment choose any cell of `s_{t+1}`
//! that the `G b` and `G(b -> X c)` assumptions allow. Ids are given in discovery order,
//! so the queue is the id range and the first bad state met is one nearest to the start.

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

use super::classes::{Cells, Classes};
use super::env::Assumptions;
use super::fair::Graph;
use super::monitor::Monitors;
use crate::error::{Error, ErrorKind, Result};
use crate::limits::{MAX_PRODUCT_EDGES, MAX_PRODUCT_STATES};
use crate::tree::{Machine, Memory};
use crate::world::World;

/// No parent: an initial state.
pub(super) const ROOT: u32 = u32::MAX;

/// The first violation of a safety conjunct: a bad state, or a bad edge's two ends.
#[derive(Clone, Copy, Debug)]
pub(super) struct Bad {
    pub state: u32,
    pub next: Option<u32>,
}

/// The explored closed loop.
pub(super) struct Product {
    /// World state of each product state.
    pub state: Vec<u32>,
    /// Interned tree memory (index into `memories`).
    pub mem: Vec<u32>,
    /// The partition of the world state's valuations (see [`Classes`]).
    pub part: Vec<u32>,
    /// Class of the environment valuation: a cell of that partition.
    pub cell: Vec<u32>,
    /// Task monitor bits.
    pub mon: Vec<u64>,
    /// The world action the tree chooses in each state.
    pub action: Vec<u8>,
    /// Successors in CSR form (see [`Graph`]).
    pub start: Vec<u32>,
    pub succ: Vec<u32>,
    /// BFS tree: the state each was first reached from, [`ROOT`] for initial ones.
    pub parent: Vec<u32>,
    /// BFS depth (the tick at which it is first reached).
    pub depth: Vec<u32>,
    /// Number of initial states; they are ids `0..initial`.
    pub initial: usize,
    /// The distinct tree memories.
    pub memories: Vec<Memory>,
    /// The first state found where the assumptions leave the environment no move after
    /// the tree's action, though some other action would have left it one.
    pub dead_end: Option<u32>,
    /// Per state: whatever the agent did, the assumptions would leave the environment
    /// no move. The environment got there by its own choice: runs through such a state
    /// break the assumptions through no fault of the tree.
    pub doomed: Vec<bool>,
    /// Per task conjunct, its first violation if it is a safety part.
    pub bad: Vec<Option<Bad>>,
}

/// A fast hasher for the small integer keys of the product (SipHash dominates
/// exploration time otherwise; the keys are not attacker-chosen).
#[derive(Default)]
pub(super) struct Fx(u64);

impl Hasher for Fx {
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(u64::from(b));
        }
    }
    fn write_u8(&mut self, i: u8) {
        self.write_u64(u64::from(i));
    }
    fn write_u16(&mut self, i: u16) {
        self.write_u64(u64::from(i));
    }
    fn write_u32(&mut self, i: u32) {
        self.write_u64(u64::from(i));
    }
    fn write_u64(&mut self, i: u64) {
        self.0 = (self.0.rotate_left(5) ^ i).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }
    fn write_usize(&mut self, i: usize) {
        self.write_u64(i as u64);
    }
    fn finish(&self) -> u64 {
        self.0
    }
}

pub(super) type FxMap<K, V> = HashMap<K, V, BuildHasherDefault<Fx>>;

/// What exploration needs to know.
pub(super) struct Loop<'a> {
    pub world: &'a World,
    pub machine: &'a Machine<'a>,
    pub assume: &'a Assumptions<'a>,
    pub monitors: &'a Monitors,
}

impl Product {
    /// The successor graph.
    pub(super) fn graph(&self) -> Graph<'_> {
        Graph {
            start: &self.start,
            succ: &self.succ,
        }
    }

    /// Number of product states.
    pub(super) fn len(&self) -> usize {
        self.state.len()
    }

    /// The trace letter of product state `v`: its world label and the environment
    /// bits of its cell's representative.
    pub(super) fn letter(&self, world: &World, classes: &Classes<'_>, v: u32) -> (u64, u64) {
        let (cells, c) = self.class(classes, v);
        (world.label(self.state[v as usize]), cells.rep[c as usize])
    }

    /// The partition of product state `v`'s world state and its cell there.
    pub(super) fn class<'c>(&self, classes: &'c Classes<'_>, v: u32) -> (&'c Cells, u32) {
        let v = v as usize;
        (classes.part(self.part[v]), self.cell[v])
    }

    /// Explore every product state reachable from the initial ones.
    pub(super) fn explore(l: &Loop<'_>, classes: &mut Classes<'_>) -> Result<Product> {
        let n_task = l.monitors.watches.len();
        let mut p = Product {
            state: Vec::new(),
            mem: Vec::new(),
            part: Vec::new(),
            cell: Vec::new(),
            mon: Vec::new(),
            action: Vec::new(),
            start: vec![0],
            succ: Vec::new(),
            parent: Vec::new(),
            depth: Vec::new(),
            initial: 0,
            memories: Vec::new(),
            dead_end: None,
            doomed: Vec::new(),
            bad: vec![None; n_task],
        };
        let mut ids: FxMap<(u32, u32, u32, u64), u32> = FxMap::default();
        let mut mem_ids: FxMap<Memory, u32> = FxMap::default();
        let mut intern_mem = |m: Memory, memories: &mut Vec<Memory>| -> u32 {
            if let Some(&id) = mem_ids.get(&m) {
                return id;
            }
            let id = memories.len() as u32;
            mem_ids.insert(m.clone(), id);
            memories.push(m);
            id
        };
        // Adds the state if new; returns its id.
        let add = |p: &mut Product,
                   ids: &mut FxMap<(u32, u32, u32, u64), u32>,
                   key: (u32, u32, u32, u64),
                   part: u32,
                   parent: u32|
         -> Result<u32> {
            if let Some(&id) = ids.get(&key) {
                return Ok(id);
            }
            if p.state.len() >= MAX_PRODUCT_STATES {
                return Err(Error::new(
                    ErrorKind::NotImplemented,
                    format!(
                        "the closed loop has more than {MAX_PRODUCT_STATES} states; the verifier stops there"
                    ),
                ));
            }
            let id = p.state.len() as u32;
            ids.insert(key, id);
            p.state.push(key.0);
            p.mem.push(key.1);
            p.part.push(part);
            p.cell.push(key.2);
            p.mon.push(key.3);
            p.depth.push(if parent == ROOT {
                0
            } else {
                p.depth[parent as usize] + 1
            });
            p.parent.push(parent);
            Ok(id)
        };

        let env = classes.env();
        let doomed_at = super::doomed::doomed(l.world, env, l.assume);
        // Per partition, the cell of the doomed search's coarser partition (of the same
        // label) that holds each of its cells.
        let mut coarse: FxMap<u32, Vec<u32>> = FxMap::default();
        let s0 = l.world.initial();
        let m0 = intern_mem(l.machine.initial_memory(), &mut p.memories);
        let label0 = l.world.label(s0);
        let part0 = classes.build(s0)?;
        for (c, &e) in classes.part(part0).rep.iter().enumerate() {
            if l.assume.allows_state(label0, e) {
                let key = (s0, m0, c as u32, l.monitors.update(0, label0, e));
                add(&mut p, &mut ids, key, part0, ROOT)?;
            }
        }
        p.initial = p.state.len();

        let safety: Vec<usize> = (0..n_task).filter(|&k| l.monitors.is_safety(k)).collect();
        let mut i = 0usize;
        while i < p.state.len() {
            let (s, m, c, mon) = (p.state[i], p.mem[i], p.cell[i], p.mon[i]);
            let label = l.world.label(s);
            let reps = &classes.part(p.part[i]).rep;
            let e = reps[c as usize];
            let doomed = !doomed_at.is_empty() && {
                let map = coarse
                    .entry(p.part[i])
                    .or_insert_with(|| reps.iter().map(|&r| doomed_at.cell(label, r)).collect());
                doomed_at.at(s, map[c as usize])
            };
            // A violation where the environment is doomed is no counterexample: no run
            // that keeps the assumptions passes there.
            for &k in &safety {
                if p.bad[k].is_none() && !doomed && l.monitors.bad_state(k, mon, label, e) {
                    p.bad[k] = Some(Bad {
                        state: i as u32,
                        next: None,
                    });
                }
            }
            let mut memory = p.memories[m as usize].clone();
            let (out, s2) = l.machine.step(l.world, &mut memory, s, e);
            p.action.push(out.action);
            let m2 = intern_mem(memory, &mut p.memories);
            let label2 = l.world.label(s2);
            let before = p.succ.len();
            let part2 = classes.build(s2)?;
            for (c2, &e2) in classes.part(part2).rep.iter().enumerate() {
                if !l.assume.allows_step(label, e, label2, e2) {
                    continue;
                }
                let key = (s2, m2, c2 as u32, l.monitors.update(mon, label2, e2));
                let j = add(&mut p, &mut ids, key, part2, i as u32)?;
                p.succ.push(j);
                for &k in &safety {
                    if p.bad[k].is_none()
                        && !doomed
                        && l.monitors.bad_edge(k, (label, e), (label2, e2))
                    {
                        p.bad[k] = Some(Bad {
                            state: i as u32,
                            next: Some(j),
                        });
                    }
                }
            }
            if p.succ.len() > MAX_PRODUCT_EDGES {
                return Err(Error::new(
                    ErrorKind::NotImplemented,
                    format!(
                        "the closed loop has more than {MAX_PRODUCT_EDGES} edges; the verifier stops there"
                    ),
                ));
            }
            p.doomed.push(doomed);
            if p.succ.len() == before && p.dead_end.is_none() && !doomed {
                p.dead_end = Some(i as u32);
            }
            p.start.push(p.succ.len() as u32);
            i += 1;
        }
        Ok(p)
    }

    /// The predecessor graph (the successor graph reversed), in CSR form.
    pub(super) fn reversed(&self) -> (Vec<u32>, Vec<u32>) {
        let n = self.len();
        let mut start = vec![0u32; n + 1];
        for &w in &self.succ {
            start[w as usize + 1] += 1;
        }
        for i in 0..n {
            start[i + 1] += start[i];
        }
        let mut fill = start.clone();
        let mut pred = vec![0u32; self.succ.len()];
        for v in 0..n {
            for &w in &self.succ[self.start[v] as usize..self.start[v + 1] as usize] {
                pred[fill[w as usize] as usize] = v as u32;
                fill[w as usize] += 1;
            }
        }
        (start, pred)
    }
}
