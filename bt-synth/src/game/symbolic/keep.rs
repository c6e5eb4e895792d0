//! Where the environment can keep its liveness assumptions against every strategy the
//! game allows the agent: the symbolic form of [`crate::game::keep::env_wins`] (its
//! module doc says why the agent must stay there).

use super::arena::SymArena;
use super::solve::Set;
use crate::bdd::Bdd;

/// The positions from which the environment can meet every `GF b` and `FG` assumption
/// whatever the agent does.
pub fn env_wins(g: &mut SymArena<'_>) -> Set {
    let ns = g.ns;
    let all: Set = vec![Bdd::TRUE; ns];
    let stay = match g.persist.clone() {
        None => all.clone(),
        Some(pc) => {
            let inside: Set = (0..ns as u32).map(|s| pc[g.class(s)]).collect();
            env_safe(g, &inside)
        }
    };
    // Generalized Büchi inside `stay`: nu Z. AND_i attr_Z(b_i & stay & pre(Z)).
    let mut z = stay.clone();
    loop {
        let mut next = z.clone();
        for i in 0..g.fair.len() {
            let target: Set = (0..ns as u32)
                .map(|s| {
                    let b = g.fair[i].1[g.class(s)];
                    let pre = env_pre(g, s, &z);
                    let x = g.bdd.and(z[s as usize], b);
                    g.bdd.and(x, pre)
                })
                .collect();
            let a = env_attr(g, &target, &z);
            for s in 0..ns {
                next[s] = g.bdd.and(next[s], a[s]);
            }
        }
        if next == z {
            break;
        }
        z = next;
    }
    env_attr(g, &z, &all)
}

/// The positions at `s` where every legal move of the agent leads to a node at which
/// the environment may answer inside `x` (all of them where the agent has no move).
fn env_pre(g: &mut SymArena<'_>, s: u32, x: &Set) -> Bdd {
    let cs = g.class(s);
    let trig = g.trig[cs].clone();
    let moves: Vec<(u8, u32)> = g.world.moves(s).collect();
    let mut out = Bdd::FALSE;
    for (tr, fires) in trig {
        let mut every = Bdd::TRUE;
        for &(_, t) in &moves {
            if !g.enterable(t, tr) {
                continue;
            }
            let ct = g.class(t);
            let blocked = g.blocked(cs, ct);
            let some = g.node_some(x[t as usize], ct, tr);
            // Where the move is legal, some answer must lie in `x`.
            let ok = g.bdd.or(blocked, some);
            every = g.bdd.and(every, ok);
        }
        let here = g.bdd.and(fires, every);
        out = g.bdd.or(out, here);
    }
    out
}

/// The positions of `within` from which the environment can force a visit to `target`.
fn env_attr(g: &mut SymArena<'_>, target: &Set, within: &Set) -> Set {
    let ns = g.ns;
    let mut y = target.clone();
    loop {
        let mut grew = false;
        for s in 0..ns as u32 {
            let pre = env_pre(g, s, &y);
            let add = g.bdd.and(within[s as usize], pre);
            let new = g.bdd.or(y[s as usize], add);
            if new != y[s as usize] {
                y[s as usize] = new;
                grew = true;
            }
        }
        if !grew {
            return y;
        }
    }
}

/// `nu X. cand & pre(X)`: where the environment can stay inside `cand` for ever.
fn env_safe(g: &mut SymArena<'_>, cand: &Set) -> Set {
    let ns = g.ns;
    let mut x = cand.clone();
    loop {
        let next: Set = (0..ns as u32)
            .map(|s| {
                let pre = env_pre(g, s, &x);
                g.bdd.and(x[s as usize], pre)
            })
            .collect();
        if next == x {
            return x;
        }
        x = next;
    }
}
