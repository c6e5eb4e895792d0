//! Guaranteed reachability (value functions, paper eq. 4) and safe regions.
//!
//! The value of a state is the rank at which it joins the attractor of the goal: the
//! number of moves the agent can *guarantee*, whatever the environment does within the
//! assumptions. A state joins when every possible valuation enables a move to a lower
//! rank (strong), or when the agent can wait in place safely and an assumption promises
//! that a valuation enabling such a move comes (weak, paper Assumption 4).

use super::constraints::Constraints;
use super::envspace::EnvMask;
use crate::ltl::BoolExpr;
use crate::world::{prefetch, World, STAY};

/// A liveness promise of the environment, usable to justify waiting.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Fairness {
    /// `GF b`: while the agent waits, `b` eventually holds.
    Eventually(BoolExpr),
    /// `FG b`: while the agent waits, `b` eventually holds for ever (so a derived
    /// promise must be compatible with it).
    Persistently(BoolExpr),
    /// `G(b -> X c)` or `FG(b -> X c)`: while the agent waits in a state where `b`
    /// holds, `c` holds at the next tick (eventually always).
    Step(BoolExpr, BoolExpr),
}

/// A waiting state that no granted promise justified (collected in derive mode).
#[derive(Clone, Debug)]
pub struct Candidate {
    /// The valuations that let the agent move on.
    pub progress: EnvMask,
    /// The valuations possible there.
    pub possible: EnvMask,
}

/// Unreached.
pub const INF: u32 = u32::MAX;

/// How many queue places ahead [`attract`] asks the cache for what a state's origins
/// hold (their moves twice as far, the moves' index four times).
const LOOKAHEAD: usize = 4;

/// The attractor of `target` within `arena`: each state's rank, [`INF`] outside.
/// With `collect`, unjustified waits are allowed and recorded instead of refused.
pub fn attract(
    world: &World,
    c: &Constraints,
    arena: &[bool],
    target: &[bool],
    fair: &[Fairness],
    mut collect: Option<&mut Vec<Candidate>>,
) -> Vec<u32> {
    let n = world.num_states();
    let moves = c.moves(world);
    // `OUT` marks states outside the arena, so one load answers both questions; `need`
    // holds the possible valuations not yet covered by a move to a lower rank.
    const OUT: u32 = INF - 1;
    let mut level: Vec<u32> = arena.iter().map(|&a| if a { INF } else { OUT }).collect();
    let mut need: Vec<EnvMask> = (0..n as u32).map(|s| c.possible(s)).collect();
    let mut queue: Vec<u32> = (0..n as u32)
        .filter(|&s| arena[s as usize] && target[s as usize])
        .collect();
    for &s in &queue {
        level[s as usize] = 0;
    }
    let mut head = 0;
    while head < queue.len() {
        let t = queue[head];
        head += 1;
        // Ask the cache ahead for what the coming entries read: their moves' index, the
        // moves, then what each move's origin holds.
        if let Some(&ahead) = queue.get(head + 4 * LOOKAHEAD) {
            world.prefetch_index(ahead);
        }
        if let Some(&ahead) = queue.get(head + 2 * LOOKAHEAD) {
            world.prefetch_moves_into(ahead);
        }
        if let Some(&ahead) = queue.get(head + LOOKAHEAD) {
            for &(s, a) in world.moves_into(ahead) {
                prefetch(level.get(s as usize));
                prefetch(need.get(s as usize));
                c.prefetch(s);
                moves.prefetch(s, a);
            }
        }
        let next = level[t as usize] + 1;
        for &(s, a) in world.moves_into(t) {
            let su = s as usize;
            if level[su] != INF {
                continue;
            }
            let before = need[su];
            let left = before & !moves.guard(s, a);
            if left == before {
                continue;
            }
            need[su] = left;
            let joins = left == 0 || {
                let possible = c.possible(s);
                let cov = possible & !left;
                left & !moves.guard(s, STAY) == 0
                    && (justified(c, s, cov, possible, fair)
                        || collect.as_mut().is_some_and(|v| {
                            // A derived `GF b` must leave room for the declared `FG`s.
                            let progress = compatible(c, s, cov, fair);
                            if progress != 0 {
                                v.push(Candidate { progress, possible });
                            }
                            progress != 0
                        }))
            };
            if joins {
                level[su] = next;
                queue.push(s);
            }
        }
    }
    for l in &mut level {
        if *l == OUT {
            *l = INF;
        }
    }
    level
}

fn justified(c: &Constraints, s: u32, cov: EnvMask, possible: EnvMask, fair: &[Fairness]) -> bool {
    let label = c.info(s).label;
    fair.iter().any(|f| match f {
        Fairness::Eventually(b) | Fairness::Persistently(b) => {
            let bm = c.space.mask(b, label) & possible;
            bm != 0 && bm & !cov == 0
        }
        Fairness::Step(b, next) => {
            let bm = c.space.mask(b, label);
            let cm = c.space.mask(next, label) & possible;
            possible & !cov & !bm == 0 && cm != 0 && cm & !cov == 0
        }
    })
}

/// The part of `cov` that every declared `FG b`, and every transition assumption that
/// binds the next tick while the agent waits in `s`, allows there.
fn compatible(c: &Constraints, s: u32, cov: EnvMask, fair: &[Fairness]) -> EnvMask {
    let label = c.info(s).label;
    let possible = c.possible(s);
    fair.iter().fold(cov, |m, f| match f {
        Fairness::Persistently(b) => m & c.space.mask(b, label),
        Fairness::Step(b, next) if possible & !c.space.mask(b, label) == 0 => {
            m & c.space.mask(next, label)
        }
        _ => m,
    })
}

/// Whether a promise (`GF b`, `FG b`) could not be kept if the agent stayed around `s`:
/// `b` cannot hold in `s`, or the transition assumptions that `s` triggers whatever the
/// environment does rule `b` out in every successor.
pub fn starving(world: &World, c: &Constraints, s: u32, fair: &[Fairness]) -> bool {
    let label = c.info(s).label;
    let possible = c.possible(s);
    let forced: Vec<&BoolExpr> = fair
        .iter()
        .filter_map(|f| match f {
            Fairness::Step(b, next) if possible & !c.space.mask(b, label) == 0 => Some(next),
            _ => None,
        })
        .collect();
    fair.iter().any(|f| {
        let (Fairness::Eventually(b) | Fairness::Persistently(b)) = f else {
            return false;
        };
        if c.space.mask(b, label) & possible == 0 {
            return true;
        }
        !forced.is_empty()
            && world.post(s).all(|t| {
                let lt = c.info(t).label;
                let allowed = forced
                    .iter()
                    .fold(c.space.mask(b, lt), |m, n| m & c.space.mask(n, lt));
                allowed & c.possible(t) == 0
            })
    })
}

/// Shrink `region` to its largest subset from which the agent can stay inside forever:
/// every possible valuation enables some move into the subset.
pub fn safe_fixpoint(world: &World, c: &Constraints, region: &mut [bool]) {
    let moves = c.moves(world);
    let stays = |region: &[bool], s: u32| {
        // Stop at the first move that completes the cover: most states stay.
        let possible = c.possible(s);
        let mut cov = 0;
        world.moves(s).any(|(a, t)| {
            if region[t as usize] {
                cov |= moves.guard(s, a);
            }
            possible & !cov == 0
        })
    };
    let mut queue: Vec<u32> = Vec::new();
    for s in 0..world.num_states() as u32 {
        if region[s as usize] && !stays(region, s) {
            region[s as usize] = false;
            queue.push(s);
        }
    }
    while let Some(t) = queue.pop() {
        for &s in world.preds(t) {
            if region[s as usize] && !stays(region, s) {
                region[s as usize] = false;
                queue.push(s);
            }
        }
    }
}

/// States reachable from `from` through `arena` by any moves (an optimistic bound, for
/// explanations).
pub fn reachable(world: &World, arena: &[bool], from: u32) -> Vec<bool> {
    let mut seen = vec![false; world.num_states()];
    if !arena[from as usize] {
        return seen;
    }
    seen[from as usize] = true;
    let mut stack = vec![from];
    while let Some(s) = stack.pop() {
        for t in world.post(s) {
            if arena[t as usize] && !seen[t as usize] {
                seen[t as usize] = true;
                stack.push(t);
            }
        }
    }
    seen
}
