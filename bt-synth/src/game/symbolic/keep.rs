//! Where the environment can keep its liveness assumptions against every strategy the
//! game allows the agent: the symbolic form of [`crate::game::keep::env_wins`] (its
//! module doc says why the agent must stay there).

use super::arena::SymArena;
use super::solve::Set;
use crate::bdd::Bdd;

/// The positions from which the environment can meet every `GF b` and `FG` assumption
/// whatever the agent does.
pub(crate) fn env_wins(g: &mut SymArena<'_>) -> Set {
    env_wins_against(g, false)
}

/// Whether the environment can keep the assumptions from some initial valuation against
/// every move of the world the agent makes (the symbolic form of
/// [`crate::game::keep::keepable`]).
pub(crate) fn keepable(g: &mut SymArena<'_>) -> bool {
    if g.initial.is_false() {
        return false;
    }
    if steady_valuation(g) {
        return true;
    }
    let win = env_wins_against(g, true);
    let s0 = g.world.initial() as usize;
    !g.bdd.and(g.initial, win[s0]).is_false()
}

/// Whether the environment keeps every assumption by holding one valuation for ever,
/// wherever the agent goes (no `FG` assumption): then [`keepable`]'s search is not needed.
fn steady_valuation(g: &mut SymArena<'_>) -> bool {
    if g.persist.is_some() {
        return false;
    }
    let nc = g.class_label.len();
    let mut every = Bdd::TRUE;
    for n in 0..g.nodes().len() {
        every = g.bdd.and(every, g.node(n).allowed);
    }
    for c in 0..nc {
        for i in 0..g.fair.len() {
            every = g.bdd.and(every, g.fair[i].1[c]);
        }
    }
    !every.is_false()
}

/// [`env_wins`] against the game's legal moves, or against every move of the world
/// that leaves the environment an answer (`any`).
fn env_wins_against(g: &mut SymArena<'_>, any: bool) -> Set {
    let ns = g.ns;
    // Against every move of the world, the environment cannot keep its assumptions
    // where some move leaves it no answer.
    let ok: Set = (0..ns as u32)
        .map(|s| {
            if !any {
                return Bdd::TRUE;
            }
            let mut dead = Bdd::FALSE;
            for split in g.splits(s).to_vec() {
                if split
                    .moves
                    .iter()
                    .any(|mv| g.node(mv.kind).allowed.is_false())
                {
                    dead = g.bdd.or(dead, split.fires);
                }
            }
            g.bdd.not(dead)
        })
        .collect();
    let stay = match g.persist.clone() {
        None if any => env_safe(g, &ok, any),
        None => ok.clone(),
        Some(pc) => {
            let inside: Set = (0..ns as u32)
                .map(|s| g.bdd.and(pc[g.class(s)], ok[s as usize]))
                .collect();
            env_safe(g, &inside, any)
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
                    let pre = env_pre(g, s, &z, any);
                    let x = g.bdd.and(z[s as usize], b);
                    g.bdd.and(x, pre)
                })
                .collect();
            let a = env_attr(g, &target, &z, any);
            for s in 0..ns {
                next[s] = g.bdd.and(next[s], a[s]);
            }
        }
        if next == z {
            break;
        }
        z = next;
    }
    env_attr(g, &z, &ok, any)
}

/// The positions at `s` where every legal move of the agent (every move that leaves the
/// environment an answer, when `any`) leads to a node at which the environment may
/// answer inside `x` (all of them where the agent has no move).
fn env_pre(g: &mut SymArena<'_>, s: u32, x: &Set, any: bool) -> Bdd {
    let splits = g.splits(s).to_vec();
    let mut out = Bdd::FALSE;
    for split in splits {
        let fires = split.fires;
        let mut every = Bdd::TRUE;
        for mv in split.moves {
            let movable = if any {
                !g.node(mv.kind).allowed.is_false()
            } else {
                mv.enterable
            };
            if !movable {
                continue;
            }
            let blocked = if any { Bdd::FALSE } else { mv.blocked };
            let some = g.node_some(x[mv.t as usize], mv.kind);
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
fn env_attr(g: &mut SymArena<'_>, target: &Set, within: &Set, any: bool) -> Set {
    grow(g, target.clone(), within, |g, s, y| env_pre(g, s, y, any))
}

/// `mu Y. set | (within & pre(Y))`, per state: `set` grown backward inside `within` by
/// the one-step predecessor `pre(g, s, Y)` (the valuations at `s` it holds for).
pub(super) fn grow(
    g: &mut SymArena<'_>,
    mut set: Set,
    within: &[Bdd],
    mut pre: impl FnMut(&mut SymArena<'_>, u32, &Set) -> Bdd,
) -> Set {
    loop {
        let mut grew = false;
        for s in 0..g.ns as u32 {
            let step = pre(g, s, &set);
            let add = g.bdd.and(within[s as usize], step);
            let new = g.bdd.or(set[s as usize], add);
            if new != set[s as usize] {
                set[s as usize] = new;
                grew = true;
            }
        }
        if !grew {
            return set;
        }
    }
}

/// `nu X. cand & pre(X)`: where the environment can stay inside `cand` for ever.
fn env_safe(g: &mut SymArena<'_>, cand: &Set, any: bool) -> Set {
    let ns = g.ns;
    let mut x = cand.clone();
    loop {
        let next: Set = (0..ns as u32)
            .map(|s| {
                let pre = env_pre(g, s, &x, any);
                g.bdd.and(x[s as usize], pre)
            })
            .collect();
        if next == x {
            return x;
        }
        x = next;
    }
}
