//! Where the environment has doomed itself: from `(s, e)`, no run keeps the `G b`,
//! `G(b -> X c)`, `GF b` and `FG b` assumptions, whatever the agent does (the symbolic
//! form of [`crate::game::keep::doomed`]; monitor bits play no part).

use super::arena::SymArena;
use crate::bdd::Bdd;

/// Per state, the valuations from which the environment has doomed itself.
pub(crate) fn doomed(g: &mut SymArena<'_>) -> Vec<Bdd> {
    let ns = g.ns;
    let any_dead = g.nodes().iter().any(|n| n.allowed.is_false());
    let mut every_node_serves = true;
    for i in 0..g.fair.len() {
        for n in 0..g.nodes().len() {
            let node = g.node(n);
            let b = g.fair[i].1[node.class];
            let x = g.bdd.and(node.allowed, b);
            every_node_serves &= !x.is_false();
        }
    }
    if !any_dead && every_node_serves && g.persistent.is_none() {
        return vec![Bdd::FALSE; ns];
    }
    let z = fair_core(g, vec![Bdd::TRUE; ns]);
    let kept = match g.persistent.clone() {
        None => z,
        Some(pb) => {
            // Some run gets inside every `FG b` and stays there for ever, meeting every
            // `GF b`.
            let calm: Vec<Bdd> = (0..ns as u32)
                .map(|s| g.bdd.and(z[s as usize], pb[g.class(s)]))
                .collect();
            let core = fair_core(g, calm);
            grow(g, core, &z)
        }
    };
    kept.into_iter().map(|x| g.bdd.not(x)).collect()
}

/// `nu Z. start & (some step into Z) & AND_b (mu R. Z & (b | some step into R))`: per
/// state, the valuations from which some run stays in `start` for ever meeting every
/// `GF b`.
fn fair_core(g: &mut SymArena<'_>, start: Vec<Bdd>) -> Vec<Bdd> {
    let ns = g.ns;
    let mut z = start;
    loop {
        let mut next: Vec<Bdd> = (0..ns as u32)
            .map(|s| {
                let here = z[s as usize];
                let on = some_step(g, s, &z);
                g.bdd.and(here, on)
            })
            .collect();
        for i in 0..g.fair.len() {
            // mu R. next & (b | some step into R)
            let meets: Vec<Bdd> = (0..ns as u32)
                .map(|s| {
                    let b = g.fair[i].1[g.class(s)];
                    g.bdd.and(next[s as usize], b)
                })
                .collect();
            let r = grow(g, meets, &next);
            for s in 0..ns {
                next[s] = g.bdd.and(next[s], r[s]);
            }
        }
        if next == z {
            return z;
        }
        z = next;
    }
}

/// `mu R. set | (within & some step into R)`: `set` grown backward inside `within`.
fn grow(g: &mut SymArena<'_>, set: Vec<Bdd>, within: &[Bdd]) -> Vec<Bdd> {
    super::keep::grow(g, set, within, |g, s, r| some_step(g, s, r))
}

/// The valuations at `s` from which some move of the world and some answer the
/// assumptions allow lead into `w` (per state, over the valuation variables).
fn some_step(g: &mut SymArena<'_>, s: u32, w: &[Bdd]) -> Bdd {
    let splits = g.splits(s).to_vec();
    let mut out = Bdd::FALSE;
    for split in splits {
        let fires = split.fires;
        for mv in split.moves {
            let allowed = g.node(mv.kind).allowed;
            let some = g.bdd.and_exists(allowed, w[mv.t as usize], g.env_vars);
            // `w` is over the valuation alone: `some` is a constant.
            if !some.is_false() {
                out = g.bdd.or(out, fires);
                break;
            }
        }
    }
    out
}
