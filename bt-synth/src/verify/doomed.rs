//! Where the environment has doomed itself: world positions from which no run, whatever
//! the agent does, keeps the `G b`, `G(b -> X c)`, `GF b` and `FG b` assumptions for
//! ever. A run that reaches one breaks the assumptions by the environment's own choice,
//! so nothing it does there is the tree's fault. (`FG(b -> X c)` is not considered: a
//! position doomed only by it counts as not doomed.)
//!
//! A position is a world state and a cell of the valuations that its label's `G b`, the
//! `b` and `c` of `G(b -> X c)` and the `b` of `FG b` tell apart
//! (`classes::partition`): every valuation of a cell is allowed the same next cells, so
//! a cell is doomed as a whole. `GF b` can be met at a position whose cell meets `b`;
//! `FG b` kept at one whose cell lies inside `b`.

use std::fmt;

use super::classes::partition;
use super::env::{Assumptions, EnvSpace};
use super::product::FxMap;
use super::sets::{Set, Sets};
use crate::world::World;

/// The most steps (positions x moves x next cells) the search looks at.
pub(super) const MAX_STEPS: usize = 1 << 26;

/// The doomed positions; empty when nothing is doomed.
pub(super) struct Doomed<'a> {
    /// Per position.
    flags: Vec<bool>,
    /// The positions of state `s` are `offset[s]..offset[s + 1]`, one per cell of its
    /// label's partition.
    offset: Vec<u32>,
    sets: Option<Sets<'a>>,
    /// The cells of each label's partition, in position order.
    cells: FxMap<u64, Vec<Set>>,
}

impl fmt::Debug for Doomed<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.flags.fmt(f)
    }
}

impl Doomed<'_> {
    fn none<'a>() -> Doomed<'a> {
        Doomed {
            flags: Vec::new(),
            offset: Vec::new(),
            sets: None,
            cells: FxMap::default(),
        }
    }

    /// Whether nothing is doomed (the search was not needed, or not made).
    pub(super) fn is_empty(&self) -> bool {
        self.flags.is_empty()
    }

    /// Per position, whether it is doomed.
    #[cfg(test)]
    pub(crate) fn iter(&self) -> std::slice::Iter<'_, bool> {
        self.flags.iter()
    }

    /// The cell of `label`'s partition that holds valuation `bits` (0 when nothing
    /// is doomed).
    pub(super) fn cell(&self, label: u64, bits: u64) -> u32 {
        let (Some(sets), Some(cells)) = (&self.sets, self.cells.get(&label)) else {
            return 0;
        };
        cells
            .iter()
            .position(|&c| sets.contains(c, bits))
            .map_or(0, |i| i as u32)
    }

    /// Whether cell `cell` of state `s` is doomed.
    pub(super) fn at(&self, s: u32, cell: u32) -> bool {
        self.offset
            .get(s as usize)
            .and_then(|&o| self.flags.get(o as usize + cell as usize))
            .copied()
            .unwrap_or(false)
    }
}

/// One label's partition.
struct Part {
    label: u64,
    cells: Vec<Set>,
    rep: Vec<u64>,
    /// `[cell * recurrent + i]`: the cell meets the `i`-th `GF b`.
    meets: Vec<bool>,
    /// Per cell: it lies inside every `FG b`.
    calm: Vec<bool>,
}

/// The steps of the world under the assumptions, without listing them: whether the
/// environment may answer a move from `(s, c)` to `t` with `c2` depends only on the two
/// states' labels, so it is one table per pair of labels that a move joins.
struct Steps {
    offset: Vec<u32>,
    /// Position to world state.
    state: Vec<u32>,
    /// Per state, its label's partition.
    part: Vec<u32>,
    /// Per partition, its number of cells.
    width: Vec<u32>,
    /// `allowed[table_start[table] + c * width(t) + c2]`.
    allowed: Vec<bool>,
    table_start: Vec<usize>,
    /// Every move `s -> t` (distinct targets, `stay` included) with its table:
    /// `out[out_start[s]..out_start[s + 1]]`.
    out_start: Vec<u32>,
    out: Vec<(u32, u32)>,
    /// The same moves by target: `(s, table)` in `inc[inc_start[t]..inc_start[t + 1]]`.
    inc_start: Vec<u32>,
    inc: Vec<(u32, u32)>,
}

impl Steps {
    fn new(world: &World, assume: &Assumptions<'_>, parts: &[Part], part: Vec<u32>) -> Steps {
        let ns = world.num_states();
        let width: Vec<u32> = parts.iter().map(|p| p.rep.len() as u32).collect();
        let mut offset = vec![0u32; ns + 1];
        let mut state = Vec::new();
        for s in 0..ns {
            let w = width[part[s] as usize];
            offset[s + 1] = offset[s] + w;
            state.extend(std::iter::repeat_n(s as u32, w as usize));
        }
        let mut tables: FxMap<(u32, u32), u32> = FxMap::default();
        let mut allowed = Vec::new();
        let mut table_start = Vec::new();
        let mut out_start = vec![0u32; ns + 1];
        let mut out = Vec::new();
        for s in 0..ns as u32 {
            let a = part[s as usize];
            for t in world.post(s) {
                let b = part[t as usize];
                let table = *tables.entry((a, b)).or_insert_with(|| {
                    table_start.push(allowed.len());
                    let (from, to) = (&parts[a as usize], &parts[b as usize]);
                    for &e in &from.rep {
                        for &e2 in &to.rep {
                            allowed.push(assume.allows_step(from.label, e, to.label, e2));
                        }
                    }
                    (table_start.len() - 1) as u32
                });
                out.push((t, table));
            }
            out_start[s as usize + 1] = out.len() as u32;
        }
        let mut inc_start = vec![0u32; ns + 1];
        for &(t, _) in &out {
            inc_start[t as usize + 1] += 1;
        }
        for t in 0..ns {
            inc_start[t + 1] += inc_start[t];
        }
        let mut fill = inc_start.clone();
        let mut inc = vec![(0u32, 0u32); out.len()];
        for s in 0..ns {
            for &(t, table) in &out[out_start[s] as usize..out_start[s + 1] as usize] {
                inc[fill[t as usize] as usize] = (s as u32, table);
                fill[t as usize] += 1;
            }
        }
        Steps {
            offset,
            state,
            part,
            width,
            allowed,
            table_start,
            out_start,
            out,
            inc_start,
            inc,
        }
    }

    fn width_of(&self, s: u32) -> usize {
        self.width[self.part[s as usize] as usize] as usize
    }

    #[inline]
    fn allows(&self, table: u32, t: u32, c: usize, c2: usize) -> bool {
        self.allowed[self.table_start[table as usize] + c * self.width_of(t) + c2]
    }

    /// Whether position `i` has a step into `z`.
    fn has_step_into(&self, z: &[bool], i: usize) -> bool {
        let s = self.state[i];
        let c = i - self.offset[s as usize] as usize;
        self.out[self.out_start[s as usize] as usize..self.out_start[s as usize + 1] as usize]
            .iter()
            .any(|&(t, table)| {
                let o = self.offset[t as usize] as usize;
                (0..self.width_of(t)).any(|c2| self.allows(table, t, c, c2) && z[o + c2])
            })
    }

    /// Every position with a step into position `j`.
    fn preds(&self, j: usize, mut f: impl FnMut(usize)) {
        let t = self.state[j];
        let c2 = j - self.offset[t as usize] as usize;
        for &(s, table) in
            &self.inc[self.inc_start[t as usize] as usize..self.inc_start[t as usize + 1] as usize]
        {
            let o = self.offset[s as usize] as usize;
            for c in 0..self.width_of(s) {
                if self.allows(table, t, c, c2) {
                    f(o + c);
                }
            }
        }
    }
}

/// The positions where the environment is doomed. Nothing is doomed when no assumption
/// restricts or obliges the environment, or when the world is too large to look (more
/// than [`MAX_STEPS`] steps).
pub(super) fn doomed<'a>(world: &World, env: &'a EnvSpace, assume: &Assumptions<'_>) -> Doomed<'a> {
    let restricted = !assume.always.is_empty() || !assume.step.is_empty();
    if !restricted && assume.recurrent.is_empty() && assume.persistent.is_empty() {
        return Doomed::none();
    }
    let ns = world.num_states();
    let mut sets = Sets::new(env);
    let mut parts: Vec<Part> = Vec::new();
    let mut ids: FxMap<u64, u32> = FxMap::default();
    // Whether one valuation, held for ever, keeps every assumption wherever the agent
    // goes: every `G b` and `GF b` holds with it at every label, and so does the `c` of
    // every `G(b -> X c)`. Then nothing is doomed, and the search below would find as
    // much at the cost of a pass over every step of the world.
    let mut steady = sets.all();
    // The last two labels met: in a grid, rows alternate between a room and its walls.
    let (mut last, mut prev): (Option<u64>, Option<u64>) = (None, None);
    for s in 0..ns as u32 {
        let l = world.label(s);
        if last == Some(l) {
            continue;
        }
        let seen = prev == Some(l) || ids.contains_key(&l);
        (prev, last) = (last, Some(l));
        if seen {
            continue;
        }
        let mut atoms = Vec::new();
        let mut keep = sets.all();
        for &b in &assume.always {
            let x = sets.formula(b, l);
            atoms.push(x);
            keep = sets.and(keep, x);
        }
        for &(b, c) in &assume.step {
            atoms.push(sets.formula(b, l));
            let x = sets.formula(c, l);
            atoms.push(x);
            keep = sets.and(keep, x);
        }
        let recurrent: Vec<Set> = assume
            .recurrent
            .iter()
            .map(|b| sets.formula(b, l))
            .collect();
        for &x in &recurrent {
            keep = sets.and(keep, x);
        }
        let mut persistent = sets.all();
        for &b in &assume.persistent {
            let x = sets.formula(b, l);
            atoms.push(x);
            persistent = sets.and(persistent, x);
        }
        keep = sets.and(keep, persistent);
        steady = sets.and(steady, keep);
        let Some(cells) = partition(&mut sets, &atoms, MAX_STEPS) else {
            return Doomed::none();
        };
        let mut meets = Vec::with_capacity(cells.len() * recurrent.len());
        for &(c, _) in &cells {
            for &b in &recurrent {
                let x = sets.and(c, b);
                meets.push(!sets.is_empty(x));
            }
        }
        let calm = cells
            .iter()
            .map(|&(c, _)| sets.and(c, persistent) == c)
            .collect();
        ids.insert(l, parts.len() as u32);
        parts.push(Part {
            label: l,
            cells: cells.iter().map(|&(c, _)| c).collect(),
            rep: cells.iter().map(|&(_, r)| r).collect(),
            meets,
            calm,
        });
    }
    if !sets.is_empty(steady) {
        return Doomed::none();
    }
    let part: Vec<u32> = (0..ns as u32)
        .map(|s| ids.get(&world.label(s)).copied().unwrap_or(0))
        .collect();
    // Steps looked at: each position's moves times the cells of their targets.
    let mut work = 0usize;
    for s in 0..ns as u32 {
        let here = parts[part[s as usize] as usize].rep.len();
        let next: usize = world
            .post(s)
            .map(|t| parts[part[t as usize] as usize].rep.len())
            .sum();
        work = work.saturating_add(here.saturating_mul(next));
        if work > MAX_STEPS {
            return Doomed::none();
        }
    }
    let steps = Steps::new(world, assume, &parts, part);
    let n = steps.state.len();
    let nr = assume.recurrent.len();
    let holds: Vec<Vec<bool>> = (0..nr)
        .map(|i| {
            (0..n)
                .map(|x| {
                    let s = steps.state[x];
                    let p = &parts[steps.part[s as usize] as usize];
                    let c = x - steps.offset[s as usize] as usize;
                    p.meets[c * nr + i]
                })
                .collect()
        })
        .collect();
    // `set` grown backward by the steps from `within`.
    let grow = |mut set: Vec<bool>, within: &[bool]| -> Vec<bool> {
        let mut stack: Vec<usize> = (0..n).filter(|&i| set[i]).collect();
        while let Some(j) = stack.pop() {
            steps.preds(j, |i| {
                if within[i] && !set[i] {
                    set[i] = true;
                    stack.push(i);
                }
            });
        }
        set
    };
    // nu Z. start & AND_i (positions that can reach `b_i & Z` with a successor in Z,
    // inside Z): where some run stays in `start` for ever meeting every `GF b`.
    let fair_core = |start: Vec<bool>| -> Vec<bool> {
        let mut z = start;
        loop {
            let mut next: Vec<bool> = (0..n).map(|i| z[i] && steps.has_step_into(&z, i)).collect();
            for b in &holds {
                let meets: Vec<bool> = (0..n).map(|i| next[i] && b[i]).collect();
                let reach = grow(meets, &next);
                for i in 0..n {
                    next[i] &= reach[i];
                }
            }
            if next == z {
                return z;
            }
            z = next;
        }
    };
    let z = fair_core(vec![true; n]);
    let kept = if assume.persistent.is_empty() {
        z
    } else {
        // Some run gets inside every `FG b` and stays there for ever, meeting every `GF b`.
        let calm: Vec<bool> = (0..n)
            .map(|x| {
                let s = steps.state[x];
                let c = x - steps.offset[s as usize] as usize;
                z[x] && parts[steps.part[s as usize] as usize].calm[c]
            })
            .collect();
        grow(fair_core(calm), &z)
    };
    let flags = kept.iter().map(|&k| !k).collect();
    Doomed {
        flags,
        offset: steps.offset,
        sets: Some(sets),
        cells: parts.into_iter().map(|p| (p.label, p.cells)).collect(),
    }
}
