//! Where the environment has doomed itself: world positions `(s, e)` from which no run,
//! whatever the agent does, keeps the `G b`, `G(b -> X c)` and `GF b` assumptions for
//! ever. A run that reaches one breaks the assumptions by the environment's own choice,
//! so nothing it does there is the tree's fault. (`FG` forms are not considered: such a
//! position counts as not doomed.)

use super::env::{Assumptions, EnvSpace};
use crate::world::World;

/// The most steps (positions x moves x valuations) the search looks at.
pub const MAX_STEPS: usize = 1 << 26;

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
    // Successors of every position over every move of the agent.
    let mut succ_start = vec![0u32; n + 1];
    let mut succ: Vec<u32> = Vec::new();
    for s in 0..world.num_states() as u32 {
        let l = world.label(s);
        for (v, &e) in env.bits.iter().enumerate() {
            for t in world.post(s) {
                let l2 = world.label(t);
                for (v2, &e2) in env.bits.iter().enumerate() {
                    if assume.allows_step(l, e, l2, e2) {
                        succ.push(t * nv as u32 + v2 as u32);
                    }
                }
            }
            succ_start[s as usize * nv + v + 1] = succ.len() as u32;
        }
    }
    let mut pred_start = vec![0u32; n + 1];
    for &j in &succ {
        pred_start[j as usize + 1] += 1;
    }
    for i in 0..n {
        pred_start[i + 1] += pred_start[i];
    }
    let mut fill = pred_start.clone();
    let mut pred = vec![0u32; succ.len()];
    for i in 0..n {
        for &j in &succ[succ_start[i] as usize..succ_start[i + 1] as usize] {
            pred[fill[j as usize] as usize] = i as u32;
            fill[j as usize] += 1;
        }
    }
    let holds =
        |b: &crate::ltl::BoolExpr, i: usize| b.eval(world.label((i / nv) as u32), env.bits[i % nv]);
    // nu Z. AND_i (positions that can reach `b_i & Z` with a successor in Z, inside Z).
    let mut z = vec![true; n];
    loop {
        let has_succ_in = |z: &[bool], i: usize| {
            succ[succ_start[i] as usize..succ_start[i + 1] as usize]
                .iter()
                .any(|&j| z[j as usize])
        };
        let mut next: Vec<bool> = (0..n).map(|i| z[i] && has_succ_in(&z, i)).collect();
        for b in &assume.recurrent {
            let mut reach: Vec<bool> = (0..n).map(|i| next[i] && holds(b, i)).collect();
            let mut stack: Vec<usize> = (0..n).filter(|&i| reach[i]).collect();
            while let Some(j) = stack.pop() {
                for &i in &pred[pred_start[j] as usize..pred_start[j + 1] as usize] {
                    if next[i as usize] && !reach[i as usize] {
                        reach[i as usize] = true;
                        stack.push(i as usize);
                    }
                }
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
