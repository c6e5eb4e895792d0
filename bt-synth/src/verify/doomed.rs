//! Where the environment has doomed itself: world positions `(s, e)` from which no run,
//! whatever the agent does, keeps the `G b`, `G(b -> X c)` and `GF b` assumptions for
//! ever. A run that reaches one breaks the assumptions by the environment's own choice,
//! so nothing it does there is the tree's fault. (`FG` forms are not considered: such a
//! position counts as not doomed.)

use std::collections::HashMap;

use super::env::{Assumptions, EnvSpace};
use crate::world::World;

/// The most steps (positions x moves x valuations) the search looks at.
pub const MAX_STEPS: usize = 1 << 26;

/// The steps of the world under the assumptions, without listing them: whether the
/// environment may answer a move from `(s, v)` to `t` with `v2` depends only on the two
/// states' labels, so it is one `V x V` table per pair of labels that a move joins.
struct Steps {
    nv: usize,
    /// `[table * V * V + v * V + v2]`.
    allowed: Vec<bool>,
    /// Every move `s -> t` (distinct targets, `stay` included) with its table:
    /// `out[out_start[s]..out_start[s + 1]]`.
    out_start: Vec<u32>,
    out: Vec<(u32, u32)>,
    /// The same moves by target: `(s, table)` in `inc[inc_start[t]..inc_start[t + 1]]`.
    inc_start: Vec<u32>,
    inc: Vec<(u32, u32)>,
}

impl Steps {
    fn new(world: &World, env: &EnvSpace, assume: &Assumptions<'_>) -> Steps {
        let nv = env.bits.len();
        let ns = world.num_states();
        let mut tables: HashMap<(u64, u64), u32> = HashMap::new();
        let mut allowed = Vec::new();
        let mut out_start = vec![0u32; ns + 1];
        let mut out = Vec::new();
        let mut last: Option<((u64, u64), u32)> = None;
        for s in 0..ns as u32 {
            let l = world.label(s);
            for t in world.post(s) {
                let key = (l, world.label(t));
                let table = match last {
                    Some((k, id)) if k == key => id,
                    _ => {
                        let id = *tables.entry(key).or_insert_with(|| {
                            for &e in &env.bits {
                                for &e2 in &env.bits {
                                    allowed.push(assume.allows_step(key.0, e, key.1, e2));
                                }
                            }
                            (allowed.len() / (nv * nv) - 1) as u32
                        });
                        last = Some((key, id));
                        id
                    }
                };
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
            nv,
            allowed,
            out_start,
            out,
            inc_start,
            inc,
        }
    }

    #[inline]
    fn allows(&self, table: u32, v: usize, v2: usize) -> bool {
        self.allowed[(table as usize * self.nv + v) * self.nv + v2]
    }

    /// Whether position `i` has a step into `z`.
    fn has_step_into(&self, z: &[bool], i: usize) -> bool {
        let (s, v) = (i / self.nv, i % self.nv);
        self.out[self.out_start[s] as usize..self.out_start[s + 1] as usize]
            .iter()
            .any(|&(t, table)| {
                (0..self.nv).any(|v2| self.allows(table, v, v2) && z[t as usize * self.nv + v2])
            })
    }

    /// Every position with a step into position `j`.
    fn preds(&self, j: usize, mut f: impl FnMut(usize)) {
        let (t, v2) = (j / self.nv, j % self.nv);
        for &(s, table) in &self.inc[self.inc_start[t] as usize..self.inc_start[t + 1] as usize] {
            for v in 0..self.nv {
                if self.allows(table, v, v2) {
                    f(s as usize * self.nv + v);
                }
            }
        }
    }
}

/// Per `s * V + v`: whether the environment is doomed there.
/// Empty (nothing doomed) when no assumption restricts or obliges the environment, or
/// when the world is too large to look (more than [`MAX_STEPS`] steps).
pub(super) fn doomed(world: &World, env: &EnvSpace, assume: &Assumptions<'_>) -> Vec<bool> {
    let nv = env.bits.len();
    let n = world.num_states() * nv;
    let restricted = !assume.always.is_empty() || !assume.step.is_empty();
    if (!restricted && assume.recurrent.is_empty())
        || n.saturating_mul(nv).saturating_mul(world.num_actions()) > MAX_STEPS
    {
        return Vec::new();
    }
    if steady(world, env, assume) {
        return Vec::new();
    }
    let steps = Steps::new(world, env, assume);
    // `b` per label, not per position: labels repeat.
    let holds: Vec<Vec<bool>> = assume
        .recurrent
        .iter()
        .map(|b| {
            let mut rows: HashMap<u64, Vec<bool>> = HashMap::new();
            let mut out = Vec::with_capacity(n);
            for s in 0..world.num_states() as u32 {
                let l = world.label(s);
                let row = rows
                    .entry(l)
                    .or_insert_with(|| env.bits.iter().map(|&e| b.eval(l, e)).collect());
                out.extend_from_slice(row);
            }
            out
        })
        .collect();
    // nu Z. AND_i (positions that can reach `b_i & Z` with a successor in Z, inside Z).
    let mut z = vec![true; n];
    loop {
        let mut next: Vec<bool> = (0..n).map(|i| z[i] && steps.has_step_into(&z, i)).collect();
        for b in &holds {
            let mut reach: Vec<bool> = (0..n).map(|i| next[i] && b[i]).collect();
            let mut stack: Vec<usize> = (0..n).filter(|&i| reach[i]).collect();
            while let Some(j) = stack.pop() {
                steps.preds(j, |i| {
                    if next[i] && !reach[i] {
                        reach[i] = true;
                        stack.push(i);
                    }
                });
            }
            for i in 0..n {
                next[i] &= reach[i];
            }
        }
        if next == z {
            return z.iter().map(|&k| !k).collect();
        }
        z = next;
    }
}

/// Whether one valuation, held for ever, keeps every assumption wherever the agent goes:
/// every `G b` and `GF b` holds with it at every label, and so does the `c` of every
/// `G(b -> X c)`. Then the environment can keep its assumptions from every position, and
/// nothing is doomed: the search below would find as much, at the cost of a pass over
/// every step of the world. (The verifier's own check: it shares nothing with
/// synthesis's.)
fn steady(world: &World, env: &EnvSpace, assume: &Assumptions<'_>) -> bool {
    let mut labels: Vec<u64> = Vec::new();
    let mut last = None;
    for s in 0..world.num_states() as u32 {
        let l = world.label(s);
        if last != Some(l) && !labels.contains(&l) {
            labels.push(l);
            // Worlds with many labels take the search (the list is scanned per state).
            if labels.len() > 64 {
                return false;
            }
        }
        last = Some(l);
    }
    env.bits.iter().any(|&e| {
        labels.iter().all(|&l| {
            assume.allows_state(l, e)
                && assume.recurrent.iter().all(|b| b.eval(l, e))
                && assume.step.iter().all(|(_, c)| c.eval(l, e))
        })
    })
}
