//! The winning region and a winning strategy of the symbolic game, by the same nested
//! fixpoints as [`crate::game::solve`] (its module doc states the condition), over sets
//! of positions held per world state as diagrams over the valuation and monitor
//! variables.
//!
//! A least fixpoint is computed in rounds: a round asks, at the states with a move
//! into a state that changed in the round before, which of their positions can force
//! the play into the set as it stood; round `r` is rank `r`. A greatest fixpoint
//! shrinks from its candidates with a worklist of states. Both touch a state again only
//! when a successor's set changed, and a node's answers are asked once per distinct set
//! at its state (the diagrams are canonical: equal sets are equal handles).

use std::collections::VecDeque;

use super::arena::SymArena;
use crate::bdd::{Bdd, FxMap};
use crate::world::STAY;

/// A set of positions: per world state, a diagram over `(e, m)`.
pub(crate) type Set = Vec<Bdd>;

/// One entry of a strategy at a state: the action taken at the positions `guard`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Entry {
    /// When the positions were won (each action leads to lower ranks, or waits).
    pub rank: u32,
    /// The world action.
    pub action: u8,
    /// The positions at that state where it is taken (disjoint from the state's other
    /// entries of the same goal).
    pub guard: Bdd,
}

/// A winning strategy: per goal (at least one), per state, its entries.
#[derive(Clone, Debug, Default)]
pub(crate) struct Strategy {
    on: bool,
    tables: Vec<Vec<Vec<Entry>>>,
}

impl Strategy {
    /// Number of goal tables.
    pub(crate) fn goals(&self) -> usize {
        self.tables.len()
    }

    /// Goal `k`'s entries at state `s`.
    pub(crate) fn at(&self, k: usize, s: u32) -> &[Entry] {
        self.tables
            .get(k)
            .and_then(|t| t.get(s as usize))
            .map_or(&[], |v| v.as_slice())
    }
}

/// The solved game.
#[derive(Clone, Debug)]
pub(crate) struct Solution {
    /// The winning region.
    pub win: Set,
    /// Whether every initial position is winning (and there is one).
    pub wins: bool,
    /// A winning strategy on `win`.
    pub strategy: Strategy,
}

struct Solver<'g, 'a> {
    g: &'g mut SymArena<'a>,
    strat: Strategy,
    clock: u32,
    /// The co-Büchi set, per state.
    h: Option<Set>,
    /// `(set at the node's state, node kind)` to [`SymArena::node_all`].
    all_cache: FxMap<(Bdd, usize), Bdd>,
    some_cache: FxMap<(Bdd, usize), Bdd>,
    /// Per state, its legal moves in order of preference (built on first use).
    options: Vec<Option<Vec<MoveOption>>>,
}

/// A legal move at a state after a trigger pattern: where it may be taken, and where it
/// leads.
#[derive(Clone, Copy)]
struct MoveOption {
    /// Which part of the state's valuations it is taken from.
    part: usize,
    action: u8,
    t: u32,
    kind: usize,
    /// The positions that fire `tr` and from which no `G(q -> X p)` forbids the move.
    legal: Bdd,
}

/// Solve the game.
pub(crate) fn solve(g: &mut SymArena<'_>) -> Solution {
    run(g, None, true)
}

/// Whether every initial position is winning, without recording a strategy.
pub(crate) fn wins(g: &mut SymArena<'_>) -> bool {
    run(g, None, false).wins
}

/// Solve the game with the agent kept inside `allowed` (everywhere when `None`):
/// [`super::keep::env_wins`] is the region to pass when a strategy found without it wins
/// only vacuously.
pub(crate) fn solve_within(g: &mut SymArena<'_>, allowed: Option<&Set>) -> Solution {
    run(g, allowed, true)
}

fn run(g: &mut SymArena<'_>, allowed: Option<&Set>, record: bool) -> Solution {
    let ns = g.ns;
    let goals = g.goals.len().max(1);
    let h = g.stay.clone().map(|per_class| {
        (0..ns as u32)
            .map(|s| per_class[g.class(s)])
            .collect::<Set>()
    });
    let mut universe: Set = Vec::with_capacity(ns);
    let mut doomed: Set = Vec::with_capacity(ns);
    for s in 0..ns as u32 {
        let bad = g.bad[g.class(s)];
        let mut u = g.bdd.not(bad);
        if let Some(a) = allowed {
            u = g.bdd.and(u, a[s as usize]);
        }
        let d = g.doomed[s as usize];
        universe.push(g.bdd.or(u, d));
        doomed.push(d);
    }
    let mut solver = Solver {
        g,
        strat: Strategy {
            on: record,
            tables: vec![vec![Vec::new(); if record { ns } else { 0 }]; goals],
        },
        clock: 0,
        h,
        all_cache: FxMap::default(),
        some_cache: FxMap::default(),
        options: vec![None; ns],
    };
    // Doomed positions are won whatever the agent does there.
    for s in 0..ns as u32 {
        let d = doomed[s as usize];
        if !d.is_false() {
            solver.record(None, s, STAY, d);
        }
    }
    let win = solver.top(&universe, &doomed);
    let g = solver.g;
    let s0 = g.world.initial() as usize;
    let outside = g.bdd.and_not(g.initial, win[s0]);
    let wins = !g.initial.is_false() && outside.is_false();
    Solution {
        win,
        wins,
        strategy: solver.strat,
    }
}

/// One legal move's reach at a state: the positions from which the action leads to a
/// node the caller's condition accepts, with the environment's freedom there.
struct Piece {
    action: u8,
    at: Bdd,
}

/// Which node condition a search asks of the nodes a move leads to.
#[derive(Clone, Copy)]
enum Into<'s> {
    /// Every answer in the set.
    All(&'s Set),
    /// Every answer in the first set and some answer in the second.
    AllAndSome(&'s Set, &'s Set),
}

impl Solver<'_, '_> {
    fn node_all(&mut self, x: Bdd, kind: usize) -> Bdd {
        if x.is_false() {
            return Bdd::FALSE;
        }
        if let Some(&r) = self.all_cache.get(&(x, kind)) {
            return r;
        }
        let r = self.g.node_all(x, kind);
        self.all_cache.insert((x, kind), r);
        r
    }

    fn node_some(&mut self, x: Bdd, kind: usize) -> Bdd {
        if x.is_false() {
            return Bdd::FALSE;
        }
        if let Some(&r) = self.some_cache.get(&(x, kind)) {
            return r;
        }
        let r = self.g.node_some(x, kind);
        self.some_cache.insert((x, kind), r);
        r
    }

    /// The legal moves at `s`, per pattern: more answers left to the environment first,
    /// then the earlier action (so the strategy leans on the assumptions no more than it
    /// must).
    fn options(&mut self, s: u32) -> Vec<MoveOption> {
        if let Some(o) = &self.options[s as usize] {
            return o.clone();
        }
        let g = &mut *self.g;
        let splits = g.splits(s).to_vec();
        let mut out: Vec<(f64, MoveOption)> = Vec::new();
        for (part, split) in splits.into_iter().enumerate() {
            for mv in split.moves {
                if !mv.enterable {
                    continue;
                }
                let legal = g.bdd.and_not(split.fires, mv.blocked);
                if legal.is_false() {
                    continue;
                }
                let freedom = g.node(mv.kind).freedom;
                out.push((
                    freedom,
                    MoveOption {
                        part,
                        action: mv.action,
                        t: mv.t,
                        kind: mv.kind,
                        legal,
                    },
                ));
            }
        }
        out.sort_by(|(fx, x), (fy, y)| {
            x.part
                .cmp(&y.part)
                .then(fy.partial_cmp(fx).unwrap_or(std::cmp::Ordering::Equal))
                .then(x.action.cmp(&y.action))
        });
        let out: Vec<MoveOption> = out.into_iter().map(|(_, o)| o).collect();
        self.options[s as usize] = Some(out.clone());
        out
    }

    /// The legal moves at `s` into nodes that `into` accepts, as pieces in order of
    /// preference ([`Solver::options`]).
    fn pieces(&mut self, s: u32, into: Into<'_>) -> Vec<Piece> {
        let mut out = Vec::new();
        for o in self.options(s) {
            let node = match into {
                Into::All(x) => self.node_all(x[o.t as usize], o.kind),
                Into::AllAndSome(x, w) => {
                    let all = self.node_all(x[o.t as usize], o.kind);
                    if all.is_false() {
                        continue;
                    }
                    let some = self.node_some(w[o.t as usize], o.kind);
                    self.g.bdd.and(all, some)
                }
            };
            if node.is_false() {
                continue;
            }
            let at = self.g.bdd.and(o.legal, node);
            if !at.is_false() {
                out.push(Piece {
                    action: o.action,
                    at,
                });
            }
        }
        out
    }

    /// The positions of `domain` at `s` that some legal move leads into nodes `into`
    /// accepts, each given the first such move in order of preference.
    fn choose(&mut self, s: u32, domain: Bdd, into: Into<'_>) -> Vec<(u8, Bdd)> {
        if domain.is_false() {
            return Vec::new();
        }
        let mut left = domain;
        let mut out: Vec<(u8, Bdd)> = Vec::new();
        for p in self.pieces(s, into) {
            let take = self.g.bdd.and(p.at, left);
            if take.is_false() {
                continue;
            }
            left = self.g.bdd.and_not(left, take);
            match out.iter_mut().find(|(a, _)| *a == p.action) {
                Some((_, g)) => *g = self.g.bdd.or(*g, take),
                None => out.push((p.action, take)),
            }
            if left.is_false() {
                break;
            }
        }
        out
    }

    /// `CPre` at `s`: the positions with a legal move into nodes `into` accepts.
    fn cpre(&mut self, s: u32, into: Into<'_>) -> Bdd {
        let mut out = Bdd::FALSE;
        for p in self.pieces(s, into) {
            out = self.g.bdd.or(out, p.at);
        }
        out
    }

    /// Record action `a` at the positions `guard` of `s` for goal `k` (all goals when
    /// `None`), replacing what was recorded there before.
    fn record(&mut self, goal: Option<usize>, s: u32, a: u8, guard: Bdd) {
        self.record_at(goal, s, a, guard, self.clock);
    }

    /// [`Solver::record`] at rank `rank`.
    fn record_at(&mut self, goal: Option<usize>, s: u32, a: u8, guard: Bdd, rank: u32) {
        if !self.strat.on || guard.is_false() {
            return;
        }
        let goals = match goal {
            Some(k) => k..k + 1,
            None => 0..self.strat.tables.len(),
        };
        for k in goals {
            let mut row = std::mem::take(&mut self.strat.tables[k][s as usize]);
            for e in &mut row {
                e.guard = self.g.bdd.and_not(e.guard, guard);
            }
            row.retain(|e| !e.guard.is_false());
            row.push(Entry {
                rank,
                action: a,
                guard,
            });
            self.strat.tables[k][s as usize] = row;
        }
    }

    /// The states with a move into `t` (itself included, by `stay`).
    fn movers(&self, changed: &[u32], mark: &mut [bool]) -> Vec<u32> {
        let mut out = Vec::new();
        for &t in changed {
            for &s in std::iter::once(&t).chain(self.g.world.preds(t)) {
                if !mark[s as usize] {
                    mark[s as usize] = true;
                    out.push(s);
                }
            }
        }
        for &s in &out {
            mark[s as usize] = false;
        }
        out.sort_unstable();
        out
    }

    /// The winning region; `base` is won already (the doomed positions).
    fn top(&mut self, universe: &Set, base: &Set) -> Set {
        let Some(persist) = self.g.persist.clone() else {
            return self.psi(base, universe);
        };
        let ns = self.g.ns;
        let mut zc = universe.clone();
        loop {
            let mut t = base.clone();
            self.clock = 0;
            for s in 0..ns as u32 {
                let c_holds = persist[self.g.class(s)];
                let cand = self.g.bdd.and_not(zc[s as usize], c_holds);
                for (a, at) in self.choose(s, cand, Into::All(&zc)) {
                    t[s as usize] = self.g.bdd.or(t[s as usize], at);
                    self.record(None, s, a, at);
                }
            }
            let w = self.psi(&t, &zc);
            if w == zc {
                return w;
            }
            zc = w;
        }
    }

    fn psi(&mut self, t: &Set, universe: &Set) -> Set {
        let Some(h) = self.h.clone() else {
            return self.gr1(t, universe, None);
        };
        let hu: Set = h
            .iter()
            .zip(universe)
            .map(|(&h, &u)| self.g.bdd.and(h, u))
            .collect();
        let mut v = t.clone();
        loop {
            let r = self.reach(&v, universe, None);
            let z = self.gr1(&r, universe, Some(&hu));
            if z == v {
                return z;
            }
            v = z;
        }
    }

    fn gr1(&mut self, r: &Set, universe: &Set, h: Option<&Set>) -> Set {
        let all: Vec<usize> = (0..self.g.goals.len().max(1)).collect();
        self.gr1_goals(r, universe, h, &all)
    }

    /// Where goal `k` is met at `s` (`true` for the goal of a task without Büchi goals).
    fn met(&self, k: usize, s: u32) -> Bdd {
        match self.g.goals.get(k) {
            None => Bdd::TRUE,
            Some((_, cond)) => cond[self.g.class(s)],
        }
    }

    fn gr1_goals(&mut self, r: &Set, universe: &Set, h: Option<&Set>, goals: &[usize]) -> Set {
        let ns = self.g.ns;
        let cand: Set = (0..ns)
            .map(|s| {
                let x = self.g.bdd.and_not(universe[s], r[s]);
                h.map_or(x, |h| self.g.bdd.and(x, h[s]))
            })
            .collect();
        let every_met = |this: &mut Self, set: &Set, k: usize| {
            (0..ns as u32).all(|s| {
                let m = this.met(k, s);
                this.g.bdd.and_not(set[s as usize], m).is_false()
            })
        };
        if goals.iter().all(|&k| every_met(self, &cand, k)) {
            // Every goal holds wherever the play can be: the safety game alone.
            let x = self.safety(r, &cand);
            if self.strat.on {
                for s in 0..ns as u32 {
                    let won = self.g.bdd.and_not(x[s as usize], r[s as usize]);
                    for (a, at) in self.choose(s, won, Into::All(&x)) {
                        for &k in goals {
                            self.record_at(Some(k), s, a, at, 0);
                        }
                    }
                }
            }
            return x;
        }
        let mut z = universe.clone();
        let mut unchanged = 0;
        let mut i = 0;
        while unchanged < goals.len() {
            let k = goals[i % goals.len()];
            i += 1;
            let mut y = r.clone();
            let here: Set = (0..ns)
                .map(|s| {
                    let x = self.g.bdd.and_not(z[s], r[s]);
                    h.map_or(x, |h| self.g.bdd.and(x, h[s]))
                })
                .collect();
            let all_met = every_met(self, &here, k);
            for s in 0..ns as u32 {
                let m = self.met(k, s);
                let met = self.g.bdd.and(here[s as usize], m);
                for (a, at) in self.choose(s, met, Into::All(&z)) {
                    y[s as usize] = self.g.bdd.or(y[s as usize], at);
                    self.record_at(Some(k), s, a, at, 0);
                }
            }
            let y = if all_met {
                y
            } else {
                let u: Set = match h {
                    None => z.clone(),
                    Some(h) => (0..ns).map(|s| self.g.bdd.and(z[s], h[s])).collect(),
                };
                self.reach(&y, &u, Some(k))
            };
            if y == z {
                unchanged += 1;
            } else {
                unchanged = 0;
                z = y;
            }
        }
        z
    }

    /// Positions of `universe` that can force a visit to `target`, or a wait in `!a_i`
    /// for ever where the environment can still lead the play on.
    fn reach(&mut self, target: &Set, universe: &Set, goal: Option<usize>) -> Set {
        let ns = self.g.ns;
        let mut y = target.clone();
        loop {
            self.attr(&mut y, universe, goal);
            let mut grew = false;
            for i in 0..self.g.fair.len() {
                let mut cand: Set = (0..ns as u32)
                    .map(|s| {
                        let a = self.g.fair[i].1[self.g.class(s)];
                        let x = self.g.bdd.and_not(universe[s as usize], y[s as usize]);
                        self.g.bdd.and_not(x, a)
                    })
                    .collect();
                if cand.iter().all(|c| c.is_false()) {
                    continue;
                }
                let (x, waits) = loop {
                    let x = self.safety(&y, &cand);
                    let waits = self.cooperative(&y, &x);
                    let mut dropped = false;
                    for s in 0..ns {
                        let waiting = waits[s]
                            .iter()
                            .fold(Bdd::FALSE, |acc, &(_, g)| self.g.bdd.or(acc, g));
                        let idle = self.g.bdd.and_not(x[s], y[s]);
                        let idle = self.g.bdd.and_not(idle, waiting);
                        if !idle.is_false() {
                            cand[s] = self.g.bdd.and_not(cand[s], idle);
                            dropped = true;
                        }
                    }
                    if !dropped {
                        break (x, waits);
                    }
                };
                // A wait ranks above everything it waits to reach.
                self.clock += 1;
                for s in 0..ns as u32 {
                    let joined = self.g.bdd.and_not(x[s as usize], y[s as usize]);
                    if joined.is_false() {
                        continue;
                    }
                    for &(a, at) in &waits[s as usize] {
                        let at = self.g.bdd.and(at, joined);
                        self.record(goal, s, a, at);
                    }
                    y[s as usize] = self.g.bdd.or(y[s as usize], joined);
                    grew = true;
                }
            }
            if !grew {
                return y;
            }
        }
    }

    /// Grow `y` by the positions of `within` that can force a visit to `y`.
    fn attr(&mut self, y: &mut Set, within: &Set, goal: Option<usize>) {
        let ns = self.g.ns;
        let mut mark = vec![false; ns];
        let mut changed: Vec<u32> = (0..ns as u32)
            .filter(|&s| !y[s as usize].is_false())
            .collect();
        while !changed.is_empty() {
            let movers = self.movers(&changed, &mut mark);
            self.clock += 1;
            let before = y.clone();
            let mut next = Vec::new();
            for s in movers {
                let open = self.g.bdd.and_not(within[s as usize], before[s as usize]);
                if open.is_false() {
                    continue;
                }
                let mut won = Bdd::FALSE;
                for (a, at) in self.choose(s, open, Into::All(&before)) {
                    won = self.g.bdd.or(won, at);
                    self.record(goal, s, a, at);
                }
                if !won.is_false() {
                    y[s as usize] = self.g.bdd.or(y[s as usize], won);
                    next.push(s);
                }
            }
            changed = next;
        }
    }

    /// `nu X. fixed | (cand & CPre(X))`.
    fn safety(&mut self, fixed: &Set, cand: &Set) -> Set {
        let ns = self.g.ns;
        let mut x: Set = (0..ns).map(|s| self.g.bdd.or(fixed[s], cand[s])).collect();
        let mut queued = vec![false; ns];
        let mut queue: VecDeque<u32> = VecDeque::new();
        for s in 0..ns as u32 {
            if !self
                .g
                .bdd
                .and_not(cand[s as usize], fixed[s as usize])
                .is_false()
            {
                queued[s as usize] = true;
                queue.push_back(s);
            }
        }
        while let Some(s) = queue.pop_front() {
            queued[s as usize] = false;
            let c = self.g.bdd.and_not(cand[s as usize], fixed[s as usize]);
            if c.is_false() {
                continue;
            }
            let pre = self.cpre(s, Into::All(&x));
            let kept = self.g.bdd.and(c, pre);
            let new = self.g.bdd.or(fixed[s as usize], kept);
            if new != x[s as usize] {
                x[s as usize] = new;
                for &p in std::iter::once(&s).chain(self.g.world.preds(s)) {
                    if !queued[p as usize] {
                        queued[p as usize] = true;
                        queue.push_back(p);
                    }
                }
            }
        }
        x
    }

    /// For the positions of `x` outside `y`: an action that keeps the play in `x` and
    /// after which the environment can answer toward `y` (following such actions),
    /// found backward from `y`, nearest first.
    fn cooperative(&mut self, y: &Set, x: &Set) -> Vec<Vec<(u8, Bdd)>> {
        let ns = self.g.ns;
        let mut waits: Vec<Vec<(u8, Bdd)>> = vec![Vec::new(); ns];
        // The environment leads the play on only where it keeps its assumptions: a
        // position it has doomed itself at is won, but answering with it is no way on.
        let mut w: Set = (0..ns)
            .map(|s| self.g.bdd.and_not(y[s], self.g.doomed[s]))
            .collect();
        let mut mark = vec![false; ns];
        let mut changed: Vec<u32> = (0..ns as u32)
            .filter(|&s| !w[s as usize].is_false())
            .collect();
        while !changed.is_empty() {
            let movers = self.movers(&changed, &mut mark);
            let before = w.clone();
            let mut next = Vec::new();
            for s in movers {
                let outside = self.g.bdd.and_not(x[s as usize], y[s as usize]);
                let open = self.g.bdd.and_not(outside, before[s as usize]);
                if open.is_false() {
                    continue;
                }
                let mut won = Bdd::FALSE;
                for (a, at) in self.choose(s, open, Into::AllAndSome(x, &before)) {
                    won = self.g.bdd.or(won, at);
                    waits[s as usize].push((a, at));
                }
                if !won.is_false() {
                    w[s as usize] = self.g.bdd.or(w[s as usize], won);
                    next.push(s);
                }
            }
            changed = next;
        }
        waits
    }
}
