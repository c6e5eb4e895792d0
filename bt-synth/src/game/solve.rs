//! The winning region and a winning strategy, by nested fixpoints.
//!
//! The agent wins a play when the environment breaks one of its liveness assumptions,
//! or the task holds. With `GF a_i` and `FG C` assumed, and the task's Büchi goals
//! `g_k` and co-Büchi set `H` (`FG p`), the condition is
//! `GF !C | OR_i FG !a_i | (FG H & AND_k GF g_k)`, safety aside. It is solved from the
//! inside out:
//! - `reach(T)`: force a visit to `T`, or wait in `!a_i` for ever (GR(1)'s inner
//!   `mu Y. OR_i nu X. T | CPre(Y) | (!a_i & CPre(X))`);
//! - `gr1(R)`: reach `R`, or stay in `H` and visit every `g_k` in turn (GR(1)'s
//!   `nu Z. AND_k mu Y. OR_i nu X. R | H & ((g_k & CPre(Z)) | CPre(Y) | (!a_i & CPre(X)))`);
//! - `psi(T) = mu V. gr1(reach(V | T))`: leave `H` only finitely often;
//! - `nu Z. psi(!C & CPre(Z))`: or break `FG C` infinitely often.
//!
//! Each least fixpoint is a worklist attractor and each greatest one a worklist safety
//! game, both linear in the game's edges. The strategy is memoryless per goal: for goal
//! `k`, an action in every winning position; the tree's memory sequence keeps `k`.

use std::collections::VecDeque;

use super::arena::{Arena, Divisor};
use super::bits::{ones_of, Bits};
use crate::world::{prefetch, prefetch_write};

/// No action recorded.
pub(crate) const NO_ACTION: u8 = u8::MAX;

/// How many queue places ahead a backward search prefetches what it will read
/// ([`Arena::prefetch_preds`]); the index of incoming moves twice as far, the origins'
/// entries half as far.
const LOOKAHEAD: usize = 8;

/// The fewest positions for which the attractor prefetches: a smaller game stays in the
/// cache, and the prefetches would only add instructions.
const PREFETCH_FROM: usize = 1 << 20;

/// A node [`Solver::safety`] did not count (a node has at most 64 answers).
const UNCOUNTED: u8 = u8::MAX;

/// A winning strategy: per goal (at least one: safety-only games have a single `true`
/// goal), an action and a rank (the order in which the position was won: each action
/// leads to lower ranks, or waits for the environment) in every winning position.
///
/// Both tables are stored complemented, so that "nothing recorded" is 0 and a fresh
/// table is zeroed memory the system hands out lazily: most positions of a large game
/// are never written.
///
/// A layer solved for every goal at once (a reach toward the layers above it, the same
/// for each goal) keeps its entries in table 0 only: writing them to every table cost
/// a third of the pass.
///
/// A solve that asks only who wins ([`wins`]) keeps no tables: nothing is recorded and
/// every entry reads as missing.
#[derive(Clone, Debug, Default)]
pub(crate) struct Strategy {
    /// Whether entries are recorded.
    on: bool,
    act: Vec<Vec<u8>>,
    rank: Vec<Vec<u32>>,
    /// Per monitor value: its entries are table 0's for every goal.
    shared: Vec<bool>,
    by_ns: Divisor,
    nv_shift: u32,
}

impl Strategy {
    fn new(goals: usize, g: &Arena<'_>, on: bool) -> Strategy {
        let np = if on { g.num_positions() } else { 0 };
        let (by_ns, nv_shift) = g.monitor_decoder();
        // One fresh zeroed allocation per table (`vec![row; n]` would copy the first).
        Strategy {
            on,
            act: (0..goals).map(|_| vec![0; np]).collect(),
            rank: (0..goals).map(|_| vec![0; np]).collect(),
            shared: vec![false; g.nm],
            by_ns,
            nv_shift,
        }
    }

    /// Number of goal tables.
    pub(crate) fn goals(&self) -> usize {
        self.act.len()
    }

    /// Whether the entries at `p` are table 0's for every goal.
    #[inline]
    fn is_shared(&self, p: usize) -> bool {
        self.shared[self.by_ns.divmod(p >> self.nv_shift).0]
    }

    /// The table that holds goal `k`'s entry at `p`.
    #[inline]
    fn table(&self, k: usize, p: usize) -> usize {
        if k != 0 && self.is_shared(p) {
            0
        } else {
            k
        }
    }

    /// The action for goal `k` at position `p`, or [`NO_ACTION`].
    #[inline]
    pub(crate) fn act(&self, k: usize, p: usize) -> u8 {
        if !self.on {
            return NO_ACTION;
        }
        !self.act[self.table(k, p)][p]
    }

    /// When `p` was won for goal `k` (`u32::MAX`: never).
    #[inline]
    pub(crate) fn rank(&self, k: usize, p: usize) -> u32 {
        if !self.on {
            return u32::MAX;
        }
        !self.rank[self.table(k, p)][p]
    }

    /// The highest rank of goal `k` among the positions of `set` in the blocks of the
    /// monitor values `blocks` (`block` positions each; 0 if none).
    fn highest_rank(&self, k: usize, blocks: &[u32], block: usize, set: &Bits) -> u32 {
        if !self.on {
            return 0;
        }
        let mut top = 0;
        for &m in blocks {
            // One table per block: whether it is shared is the monitor value's.
            let table = if k != 0 && self.shared[m as usize] {
                0
            } else {
                k
            };
            let rank = &self.rank[table];
            let from = m as usize * block;
            for p in set.ones_in(from..from + block) {
                // Stored complemented: a missing entry (0) reads as `u32::MAX`, and a
                // rank `r` is stored as `!r`, so the highest rank is the lowest entry.
                let stored = rank[p];
                if stored != 0 {
                    top = top.max(!stored);
                }
            }
        }
        top
    }

    /// Ask the cache for table `k`'s entries at `p`, about to be written.
    #[inline]
    fn prefetch(&self, k: usize, p: usize) {
        if self.on {
            prefetch_write(self.act[k].get(p));
            prefetch_write(self.rank[k].get(p));
        }
    }

    #[inline]
    fn set(&mut self, k: usize, p: usize, a: u8, rank: u32) {
        if !self.on {
            return;
        }
        self.act[k][p] = !a;
        self.rank[k][p] = !rank;
    }

    /// [`Strategy::set`] for every goal.
    #[inline]
    fn set_all(&mut self, p: usize, a: u8, rank: u32) {
        if !self.on {
            return;
        }
        let tables = if self.is_shared(p) { 1 } else { self.goals() };
        for k in 0..tables {
            self.set(k, p, a, rank);
        }
    }
}

/// Per position, the action [`Solver::cooperative`] found, stored complemented so that
/// a fresh table is zeroed memory (most positions never get one).
struct Waits(Vec<u8>);

impl Waits {
    /// The action at `p`, or [`NO_ACTION`].
    #[inline]
    fn get(&self, p: usize) -> u8 {
        !self.0[p]
    }
}

/// The solved game.
#[derive(Clone, Debug)]
pub(crate) struct Solution {
    /// The winning region.
    pub win: Bits,
    /// Whether every initial position is winning (and there is one).
    pub wins: bool,
    /// A winning strategy on `win`.
    pub strategy: Strategy,
}

struct Solver<'a, 'b> {
    g: &'b Arena<'a>,
    /// Per node scratch counters of [`Solver::safety`]: answers outside its `x`, at the
    /// nodes its candidates' actions lead to ([`UNCOUNTED`] elsewhere).
    cnt: Vec<u8>,
    /// The nodes whose counter [`Solver::safety`] set, to reset on its next call.
    counted: Vec<usize>,
    /// Per node counters of [`Solver::attr`]: answers not yet won.
    left: Vec<u8>,
    /// The positions of the active blocks [`Solver::attr`] may still add: `within`
    /// outside `y`, read at every step.
    open: Bits,
    /// Whether [`Solver::open`] holds the current call's set (it is loaded lazily: most
    /// passes have nothing to add).
    open_ready: bool,
    /// Per node of one monitor value (the same for every value): its number of answers.
    answers: Vec<u8>,
    /// Per position scratch counters.
    good: Vec<u8>,
    strat: Strategy,
    clock: u32,
    h: Option<Bits>,
    /// The monitor values the current computation ranges over (all of them, or one
    /// layer's): every pass touches only their blocks of positions and nodes.
    blocks: Vec<u32>,
    /// `active[m]`: whether `m` is in [`Solver::blocks`].
    active: Vec<bool>,
    /// Per strategy table: the highest rank among won positions outside the blocks.
    base_rank: Vec<u32>,
    /// The states whose entry may change monitor bits: only at those can a position
    /// outside the blocks be an answer at a node inside them.
    rewriting: Vec<u32>,
    /// A reused buffer of nodes.
    scratch: Vec<usize>,
    /// [`Solver::attr`]'s queue, reused.
    queue: Vec<(usize, u32)>,
    /// Per declared `GF a_i`: the positions where `a_i` fails ([`pattern`]), built by
    /// the first wait for it.
    unfair: Vec<Option<Bits>>,
    /// Per Büchi goal: the positions where it is met ([`pattern`]), built by the first
    /// round that asks.
    met: Vec<Option<Bits>>,
    /// The positions where the environment has doomed itself.
    doomed: Bits,
}

/// Solve the game.
pub(crate) fn solve(g: &Arena<'_>) -> Solution {
    solve_within(g, None)
}

/// Whether every initial position is winning: [`solve`] without the strategy, for the
/// questions that need only the verdict (a part game, a drop test of derive mode).
pub(crate) fn wins(g: &Arena<'_>) -> bool {
    run(g, None, false).wins
}

/// The winning region, without the strategy.
pub(crate) fn winning_region(g: &Arena<'_>) -> Bits {
    run(g, None, false).win
}

/// Solve the game with the agent kept inside `allowed` (all positions when `None`).
///
/// [`super::keep::env_wins`] is the region to pass when a strategy found without it
/// wins only vacuously: inside it the environment can keep its assumptions whatever
/// the agent does.
pub(crate) fn solve_within(g: &Arena<'_>, allowed: Option<&Bits>) -> Solution {
    run(g, allowed, true)
}

/// [`solve_within`], with the strategy recorded when `record`.
fn run(g: &Arena<'_>, allowed: Option<&Bits>, record: bool) -> Solution {
    let env_ok = allowed;
    let np = g.num_positions();
    let goals = g.goals.len().max(1);
    let h = (!g.stay.is_empty()).then(|| {
        Bits::from_fn(np, |p| {
            let (m, s, e) = g.decode(p);
            let c = g.class(s);
            g.stay.iter().all(|cond| cond.holds(c, e, m))
        })
    });
    let mut solver = Solver {
        g,
        // Allocated by the first `safety` (a game without `GF` assumptions has none).
        cnt: Vec::new(),
        counted: Vec::new(),
        left: vec![0; g.num_nodes()],
        open: Bits::new(np),
        open_ready: false,
        // At most 64 valuations: a node's answers fit a byte.
        answers: {
            let mut out = Vec::with_capacity(g.ns * g.ntrig);
            for t in 0..g.ns as u32 {
                let row = g.allowed_row(g.class(t));
                out.extend(row.iter().map(|a| a.count_ones() as u8));
            }
            out
        },
        good: Vec::new(),
        strat: Strategy::new(goals, g, record),
        clock: 0,
        h,
        blocks: (0..g.nm as u32).collect(),
        active: vec![true; g.nm],
        base_rank: vec![0; goals],
        rewriting: {
            let all = (g.nm - 1) as u32;
            let rewrites: Vec<bool> = (0..g.class_label.len())
                .map(|c| {
                    g.updates_row(c)
                        .iter()
                        .any(|&(keep, set)| keep & all != all || set != 0)
                })
                .collect();
            (0..g.ns as u32).filter(|&s| rewrites[g.class(s)]).collect()
        },
        scratch: Vec::new(),
        queue: Vec::new(),
        unfair: vec![None; g.fair.len()],
        met: vec![None; g.goals.len()],
        doomed: Bits::new(0),
    };
    // Safe positions (or doomed ones) inside `allowed`, less the states where a
    // triggered `G(q -> G p)` fails.
    let nv = g.nv;
    let block = g.ns * nv;
    let mut universe = pattern(g, |c, e| !g.bad_at(c, e), |_| false);
    let doomed_here = Bits::from_bools(&g.doomed);
    let mut doomed = Bits::new(np);
    for m in 0..g.nm {
        let at = m * block;
        doomed.or_shifted(&doomed_here, at);
        if g.inv_fail.iter().any(|&f| m as u32 & f != 0) {
            for s in (0..g.ns as u32).filter(|&s| m as u32 & g.inv_fail[g.class(s)] != 0) {
                let p = at + s as usize * nv;
                (p..p + nv).for_each(|p| universe.remove(p));
            }
        }
    }
    if let Some(allowed) = env_ok {
        universe.assign_in(0..np, |w, u| u & allowed.words()[w]);
    }
    universe.assign_in(0..np, |w, u| u | doomed.words()[w]);
    // Doomed positions are won whatever the agent does there.
    for p in doomed.ones() {
        solver.record_all(p, crate::world::STAY);
    }
    solver.doomed = doomed.clone();
    let win = solver.top(&universe, &doomed);
    let wins = !g.initial.is_empty() && g.initial.iter().all(|&p| win[p]);
    Solution {
        win,
        wins,
        strategy: solver.strat,
    }
}

/// The positions, over every monitor value, whose state's label class `c` and valuation
/// `e` satisfy `holds(c, e)`, and every position of the monitor values where
/// `whole(m)`: one monitor value's pattern laid over every block with word copies, so
/// that a pass can combine it with its sets word by word instead of decoding each
/// position.
fn pattern(
    g: &Arena<'_>,
    holds: impl Fn(usize, usize) -> bool,
    whole: impl Fn(u32) -> bool,
) -> Bits {
    let nv = g.nv;
    let block = g.ns * nv;
    // A state's valuations are a group of bits (`nv` is a power of two): the condition
    // is asked once per class, not once per position.
    let per_class: Vec<u64> = (0..g.class_label.len())
        .map(|c| (0..nv).filter(|&e| holds(c, e)).fold(0, |m, e| m | 1 << e))
        .collect();
    let here = Bits::from_groups(block, nv, |s| per_class[g.class(s as u32)]);
    let mut all = Bits::new(g.num_positions());
    for m in 0..g.nm {
        let at = m * block;
        if whole(m as u32) {
            all.assign_in(at..at + block, |_, _| u64::MAX);
        } else {
            all.or_shifted(&here, at);
        }
    }
    all
}

/// The position ranges of the monitor values `blocks` (`block` positions each), in order.
fn block_ranges(
    blocks: &[u32],
    block: usize,
) -> impl Iterator<Item = std::ops::Range<usize>> + Clone + '_ {
    blocks
        .iter()
        .map(move |&m| m as usize * block..(m as usize + 1) * block)
}

impl Solver<'_, '_> {
    /// The position ranges of the active blocks, in order.
    fn ranges(&self) -> impl Iterator<Item = std::ops::Range<usize>> + Clone + '_ {
        block_ranges(&self.blocks, self.g.ns * self.g.nv)
    }

    /// The set whose `w`-th word is `word(w)` inside the active blocks, and empty outside.
    fn in_blocks(&self, word: impl Fn(usize) -> u64) -> Bits {
        let mut out = Bits::new(self.g.num_positions());
        for r in self.ranges() {
            out.assign_in(r, |w, _| word(w));
        }
        out
    }

    /// The positions of `a` outside `b` in the active blocks, in order.
    fn ones_minus<'s>(&'s self, a: &'s Bits, b: &'s Bits) -> impl Iterator<Item = usize> + 's {
        self.ranges()
            .flat_map(move |r| ones_of(r, move |w| a.words()[w] & !b.words()[w]))
    }

    /// The positions of `y` whose predecessors may lie in the active blocks: those
    /// inside them, and those outside that a move into their state can lead to.
    fn seeds(&self, y: &Bits) -> Vec<usize> {
        let mut out = Vec::new();
        let block = self.g.ns * self.g.nv;
        for m in 0..self.g.nm {
            let base = m * block;
            if self.active[m] {
                out.extend(y.ones_in(base..base + block));
            } else {
                self.seeds_at(y, m, &self.rewriting, |p| out.push(p));
            }
        }
        out
    }

    /// [`Solver::seeds`] at the states `at` only (ascending; `of` marks them), one at a
    /// time, in order.
    fn seeds_among(&self, y: &Bits, at: &[u32], of: &[bool], mut f: impl FnMut(usize)) {
        let rewriting: Vec<u32> = self
            .rewriting
            .iter()
            .copied()
            .filter(|&s| of[s as usize])
            .collect();
        for m in 0..self.g.nm {
            let states = if self.active[m] { at } else { &rewriting };
            self.seeds_at(y, m, states, &mut f);
        }
    }

    /// The positions of `y` with monitor value `m` at the states `states`, in order.
    fn seeds_at(&self, y: &Bits, m: usize, states: &[u32], mut f: impl FnMut(usize)) {
        let g = self.g;
        let nv = g.nv;
        let block = g.ns * nv;
        let base = m * block;
        if ones_of(base..base + block, |w| y.words()[w])
            .next()
            .is_none()
        {
            return;
        }
        // Outside the active blocks, a position seeds the search only where it answers a
        // node inside them: per class and valuation, whether its update can lead there.
        let feeds: Option<Vec<bool>> = (!self.active[m]).then(|| {
            (0..g.class_label.len() * nv)
                .map(|i| g.answers_into(i / nv, i % nv, m as u32, &self.active))
                .collect()
        });
        for &s in states {
            let p = base + s as usize * nv;
            for e in (0..nv).filter(|&e| y[p + e]) {
                if feeds
                    .as_ref()
                    .is_none_or(|feeds| feeds[g.class(s) * nv + e])
                {
                    f(p + e);
                }
            }
        }
    }

    /// The environment nodes of monitor value `m`.
    fn nodes_of(&self, m: u32) -> std::ops::Range<usize> {
        let per = self.g.ns * self.g.ntrig;
        m as usize * per..(m as usize + 1) * per
    }

    /// Restrict the passes to the monitor values `blocks`; `base_rank` is, per strategy
    /// table, the highest rank among the positions won outside them.
    fn focus(&mut self, blocks: Vec<u32>, base_rank: Vec<u32>) {
        self.active = vec![false; self.g.nm];
        for &m in &blocks {
            self.active[m as usize] = true;
        }
        self.blocks = blocks;
        self.base_rank = base_rank;
    }

    /// `F p` bits only ever get set: solve the layers of equal `F` bits from the one
    /// with all of them set down, each lower layer a reachability game toward the
    /// winning positions above it. Much smaller games than the whole product; used
    /// where no `FG` condition spans the layers.
    fn layered(&mut self, universe: &Bits, base: &Bits) -> Option<Bits> {
        let g = self.g;
        let done: Vec<usize> = (0..g.bits.len())
            .filter(|&b| matches!(g.bits[b], super::arena::BitKind::Done(_)))
            .collect();
        if done.is_empty() || g.persist.is_some() || self.h.is_some() {
            return None;
        }
        let done_mask: u32 = done.iter().fold(0, |m, &b| m | 1 << b);
        let mut codes: Vec<u32> = (0..1u32 << done.len()).collect();
        codes.sort_by_key(|c| std::cmp::Reverse(c.count_ones()));
        let mut win = base.clone();
        // The highest rank per table among the layers solved so far (the positions won
        // in layers not yet solved are doomed ones, of rank 0).
        let mut won_rank = vec![0; self.strat.goals()];
        let others: Vec<usize> = (0..g.goals.len())
            .filter(|&k| {
                !done
                    .iter()
                    .any(|&b| g.bits[b] == super::arena::BitKind::Done(g.goals[k].conjunct))
            })
            .collect();
        let others = if others.is_empty() { vec![0] } else { others };
        for code in codes {
            let layer = done
                .iter()
                .enumerate()
                .filter(|(i, _)| code >> i & 1 == 1)
                .fold(0u32, |m, (_, &b)| m | 1 << b);
            let blocks: Vec<u32> = (0..g.nm as u32)
                .filter(|m| m & done_mask == layer)
                .collect();
            self.focus(blocks.clone(), won_rank.clone());
            let ranges = || block_ranges(&blocks, g.ns * g.nv);
            let inside = self.in_blocks(|w| universe.words()[w]);
            let z = if layer == done_mask {
                let here = self.in_blocks(|w| base.words()[w] & inside.words()[w]);
                self.gr1_goals(&here, &inside, None, &others)
            } else {
                for &m in &self.blocks {
                    self.strat.shared[m as usize] = true;
                }
                self.reach(&win, &inside, None)
            };
            for r in ranges() {
                win.assign_in(r, |w, old| old | (z.words()[w] & inside.words()[w]));
            }
            // A layer solved for every goal at once keeps one table: every goal's
            // highest rank there is table 0's.
            let shared = blocks.iter().all(|&m| self.strat.shared[m as usize]);
            let mut first = None;
            for (k, top) in won_rank.iter_mut().enumerate() {
                let here = match first {
                    Some(r) if shared => r,
                    _ => self.strat.highest_rank(k, &blocks, g.ns * g.nv, &win),
                };
                first.get_or_insert(here);
                *top = (*top).max(here);
            }
        }
        let all: Vec<u32> = (0..g.nm as u32).collect();
        self.focus(all, vec![0; self.strat.goals()]);
        Some(win)
    }

    /// The winning region; `base` is won already (the doomed positions).
    fn top(&mut self, universe: &Bits, base: &Bits) -> Bits {
        if let Some(win) = self.layered(universe, base) {
            return win;
        }
        let g = self.g;
        let Some((ce, broke)) = g.persist.clone() else {
            return self.psi(base, universe);
        };
        let mut zc = universe.clone();
        loop {
            let mut t = base.clone();
            self.clock = 0;
            for p in zc.ones() {
                let (m, s, e) = g.decode(p);
                let c_holds = ce[g.class(s)] >> e & 1 == 1 && m & broke == 0;
                if !c_holds {
                    if let Some(a) = self.cpre_action(p, &zc) {
                        t.insert(p);
                        self.record_all(p, a);
                    }
                }
            }
            let w = self.psi(&t, &zc);
            if w == zc {
                return w;
            }
            zc = w;
        }
    }

    fn psi(&mut self, t: &Bits, universe: &Bits) -> Bits {
        let Some(mut hu) = self.h.clone() else {
            return self.gr1(t, universe, None);
        };
        hu.assign_in(0..universe.len(), |w, h| h & universe.words()[w]);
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

    /// Positions of `universe` that can force a visit to `target`, or a wait in `!a_i`
    /// for ever. `goal`: the strategy table to write, or all of them.
    fn reach(&mut self, target: &Bits, universe: &Bits, goal: Option<usize>) -> Bits {
        let g = self.g;
        let mut y = target.clone();
        // Later rounds only add what the waits won: the attractor's counters carry on.
        let mut fresh: Option<Vec<usize>> = None;
        loop {
            self.attr(&mut y, universe, goal, fresh.take());
            let mut new = Vec::new();
            let mut grew = false;
            for i in 0..g.fair.len() {
                let unfair = self.unfair[i].take().unwrap_or_else(|| {
                    let a_ce = &g.fair[i].1;
                    pattern(g, |c, e| a_ce[c] >> e & 1 == 0, |_| false)
                });
                let mut cand =
                    self.in_blocks(|w| universe.words()[w] & !y.words()[w] & unfair.words()[w]);
                self.unfair[i] = Some(unfair);
                let any = cand.words().iter().any(|&w| w != 0);
                if !any {
                    continue;
                }
                // A first wait has few positions to reach and many candidates: keep those
                // that can lead there at all, found backward from `y`, before counting.
                let count = |set: &Bits| {
                    self.ranges()
                        .map(|r| ones_of(r, |w| set.words()[w]).count())
                        .sum::<usize>()
                };
                if count(&y) < count(&cand) {
                    cand = self.toward(&y, &cand);
                }
                // Wait only where the environment can still lead the play on to `y`:
                // a wait it could never end would win only because `GF a_i` breaks.
                let (x, wait) = loop {
                    let x = self.safety(&y, &cand);
                    let wait = self.cooperative(&y, &x);
                    let mut dropped = false;
                    for p in self.ones_minus(&x, &y) {
                        if wait.get(p) == NO_ACTION {
                            cand.remove(p);
                            dropped = true;
                        }
                    }
                    if !dropped {
                        break (x, wait);
                    }
                };
                // A wait ranks above everything it waits to reach.
                let table = goal.unwrap_or(0);
                self.clock = self
                    .strat
                    .highest_rank(table, &self.blocks, g.ns * g.nv, &y)
                    .max(self.base_rank[table])
                    + 1;
                let joined: Vec<usize> = self.ones_minus(&x, &y).collect();
                for p in joined {
                    self.record(goal, p, wait.get(p));
                    new.push(p);
                    grew = true;
                    y.insert(p);
                }
            }
            if !grew {
                return y;
            }
            fresh = Some(new);
        }
    }

    /// `nu Z. AND_k ...`: reach `r`, or stay in `h` (all of `universe` when `None`)
    /// visiting every goal in turn.
    fn gr1(&mut self, r: &Bits, universe: &Bits, h: Option<&Bits>) -> Bits {
        let all: Vec<usize> = (0..self.g.goals.len().max(1)).collect();
        self.gr1_goals(r, universe, h, &all)
    }

    /// [`Solver::gr1`] over the goals `goals` (indices; a missing goal is `true`).
    fn gr1_goals(&mut self, r: &Bits, universe: &Bits, h: Option<&Bits>, goals: &[usize]) -> Bits {
        if let Some(x) = self.gr1_safety(r, universe, h, goals) {
            return x;
        }
        let mut z = universe.clone();
        // `z` is the fixpoint once every goal's reach has returned it unchanged: a goal
        // whose last reach was computed on the current `z` and kept it need not be
        // computed again (its strategy table would come out the same).
        let mut unchanged = 0;
        let mut i = 0;
        while unchanged < goals.len() {
            let k = goals[i % goals.len()];
            i += 1;
            let mut y = r.clone();
            let here = self
                .in_blocks(|w| z.words()[w] & !r.words()[w] & h.map_or(u64::MAX, |h| h.words()[w]));
            let every_met = self.met_everywhere(k, &here);
            // The positions of `here` where the goal is met, in order.
            let met: Vec<usize> = match self.met_at(k) {
                None => here.ones().collect(),
                Some(met) => ones_of(0..here.len(), |w| here.words()[w] & met.words()[w]).collect(),
            };
            for p in met {
                if let Some(a) = self.cpre_action(p, &z) {
                    y.insert(p);
                    self.strat.set(k, p, a, 0);
                }
            }
            // Where the goal holds at every position in play (the `true` goal of a task
            // without Büchi goals, or an `F p` in the layer where it is met), `y`
            // already holds every position with a move into `z`, and a position without
            // one can neither force its way into `y` nor wait inside `z`: the reach
            // would add nothing.
            let y = if !every_met {
                let mut u = z.clone();
                if let Some(h) = h {
                    u.assign_in(0..u.len(), |w, z| z & h.words()[w]);
                }
                self.reach(&y, &u, Some(k))
            } else {
                y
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

    /// Where goal `k` is met (`None`: everywhere, the `true` goal of a task without
    /// Büchi goals).
    fn met_at(&mut self, k: usize) -> Option<&Bits> {
        let g = self.g;
        let goal = g.goals.get(k)?;
        Some(self.met[k].get_or_insert_with(|| {
            let cond = &goal.cond;
            pattern(
                g,
                |c, e| cond.ce[c] >> e & 1 == 1,
                |m| m & cond.any != 0 || (cond.none != 0 && m & cond.none == 0),
            )
        }))
    }

    /// Whether goal `k` is met at every position of `set`.
    fn met_everywhere(&mut self, k: usize, set: &Bits) -> bool {
        self.met_at(k).is_none_or(|met| {
            set.words()
                .iter()
                .zip(met.words())
                .all(|(&s, &m)| s & !m == 0)
        })
    }

    /// [`Solver::gr1_goals`] where every goal holds at every position in play (a task
    /// without Büchi goals, or the layer where every `F p` is met): then the fixpoint
    /// is the safety game `nu X. r | (h & CPre(X))`, solved in one linear pass rather
    /// than a round of one-step checks over the whole block per goal until nothing
    /// changes. Each goal's strategy is what those rounds would end with: at every
    /// position the action [`Solver::cpre_action`] picks into the fixpoint. `None` where
    /// some goal fails somewhere.
    fn gr1_safety(
        &mut self,
        r: &Bits,
        universe: &Bits,
        h: Option<&Bits>,
        goals: &[usize],
    ) -> Option<Bits> {
        // Inside the active blocks only, as `safety` expects.
        let cand = self.in_blocks(|w| {
            universe.words()[w] & !r.words()[w] & h.map_or(u64::MAX, |h| h.words()[w])
        });
        let every_met = goals.iter().all(|&k| self.met_everywhere(k, &cand));
        if !every_met {
            return None;
        }
        let x = self.safety(r, &cand);
        if self.strat.on {
            let won: Vec<usize> = self.ones_minus(&x, r).collect();
            for p in won {
                if let Some(a) = self.cpre_action(p, &x) {
                    for &k in goals {
                        self.strat.set(k, p, a, 0);
                    }
                }
            }
        }
        Some(x)
    }

    /// The candidates from which the environment could lead the play into `y` through
    /// nodes whose answers all lie in `y | cand`, found backward from `y`. Every wait the
    /// loop of [`Solver::reach`] keeps is among them (its moves lead on to `y` inside
    /// such nodes), and that loop converges to the same waits from any candidates that
    /// hold them, so it may start from these.
    // Called once per wait; inlined into `reach`, it cost the attractor loop there 2%
    // more instructions (the loop's code layout changed).
    #[inline(never)]
    fn toward(&self, y: &Bits, cand: &Bits) -> Bits {
        let g = self.g;
        let inside = |q: usize| y[q] || cand[q];
        let mut found = Bits::new(cand.len());
        let mut queue = self.seeds(y);
        let mut head = 0;
        while let Some(&q) = queue.get(head) {
            head += 1;
            g.position_preds_parts(q, |_, n| {
                if !self.active[n.m() as usize] {
                    return;
                }
                if !g.all_answers(n, inside) {
                    return;
                }
                g.node_preds_parts(n, |p, _| {
                    if cand[p] && !found[p] {
                        found.insert(p);
                        queue.push(p);
                    }
                });
            });
        }
        found
    }

    fn record(&mut self, goal: Option<usize>, p: usize, a: u8) {
        match goal {
            Some(k) => self.strat.set(k, p, a, self.clock),
            None => self.record_all(p, a),
        }
    }

    fn record_all(&mut self, p: usize, a: u8) {
        self.strat.set_all(p, a, self.clock);
    }

    /// An action at `p` after which every answer is in `x`: of those, the one that
    /// leaves the environment the most answers, so that the strategy leans on the
    /// assumptions no more than it must (it does not park where they forbid most).
    fn cpre_action(&self, p: usize, x: &Bits) -> Option<u8> {
        let g = self.g;
        let mut best: Option<(u32, u8)> = None;
        g.legal_moves(p, |a, n| {
            let ok = g.answer_mask(n);
            let freedom = ok.count_ones();
            // Ties go to the earlier action: a later one must leave strictly more. Where
            // no strategy is recorded, any action will do.
            if best.is_some_and(|(f, _)| freedom <= f || !self.strat.on) {
                return;
            }
            if g.all_answers(n, |q| x[q]) {
                best = Some((freedom, a));
            }
        });
        best.map(|(_, a)| a)
    }

    /// Grow `y` by the positions of `within` that can force a visit to `y`.
    /// `fresh`: continue the previous call, whose `y` has since grown by these.
    fn attr(
        &mut self,
        y: &mut Bits,
        within: &Bits,
        goal: Option<usize>,
        fresh: Option<Vec<usize>>,
    ) {
        let g = self.g;
        let table = goal.unwrap_or(0);
        let seeds = match fresh {
            Some(new) => {
                if self.open_ready {
                    for &p in &new {
                        self.open.remove(p);
                    }
                }
                new
            }
            None => {
                for &m in &self.blocks {
                    let r = self.nodes_of(m);
                    self.left[r].copy_from_slice(&self.answers);
                }
                self.open_ready = false;
                self.seeds(y)
            }
        };
        if seeds.is_empty() {
            return;
        }
        if !self.open_ready {
            self.load_open(y, within);
            self.open_ready = true;
        }
        // Each entry carries its rank: reading it back from the table would be a cache
        // miss per step on a large game. The queue is a reused buffer read from `head`,
        // its consumed front dropped now and then.
        let mut queue = std::mem::take(&mut self.queue);
        queue.clear();
        queue.extend(seeds.into_iter().map(|q| (q, self.strat.rank(table, q))));
        let mut head = 0;
        let mut joined = false;
        let mut clock = self.clock;
        let far = g.num_positions() >= PREFETCH_FROM;
        let Solver {
            left,
            open,
            strat,
            active,
            ..
        } = self;
        while let Some(&(q, below)) = queue.get(head) {
            head += 1;
            if head >= 1 << 12 && 2 * head >= queue.len() {
                queue.drain(..head);
                head = 0;
            }
            if far {
                if let Some(&(ahead, _)) = queue.get(head + LOOKAHEAD / 2) {
                    g.origins(ahead, |p| {
                        prefetch(open.words().get(p >> 6));
                        strat.prefetch(table, p);
                    });
                }
                if let Some(&(ahead, _)) = queue.get(head + LOOKAHEAD) {
                    g.prefetch_preds(ahead, left);
                }
                if let Some(&(ahead, _)) = queue.get(head + 2 * LOOKAHEAD) {
                    g.prefetch_index(ahead);
                }
            }
            // The number of moves the agent can guarantee: one more than the answer
            // that completed the node (answers join in order of rank).
            clock = if below == u32::MAX { 0 } else { below } + 1;
            g.position_preds_parts(q, |n, parts| {
                if !active[parts.m() as usize] {
                    return;
                }
                left[n] -= 1;
                if left[n] != 0 {
                    return;
                }
                // Completing a node only adds to the queue: its predecessors join
                // before the next node of `q` is counted, as if after.
                g.node_preds_parts(parts, |p, a| {
                    if open.get(p) {
                        open.remove(p);
                        joined = true;
                        match goal {
                            Some(k) => strat.set(k, p, a, clock),
                            None => strat.set_all(p, a, clock),
                        }
                        queue.push((p, clock));
                    }
                });
            });
        }
        self.clock = clock;
        self.queue = queue;
        // `y` gains what left `open`: one pass in order, not a write per step.
        if joined {
            let open = self.open.words();
            for r in block_ranges(&self.blocks, self.g.ns * self.g.nv) {
                y.assign_in(r, |w, y| y | (within.words()[w] & !open[w]));
            }
        }
    }

    /// Set [`Solver::open`] to `within` outside `y`, over the active blocks (the only
    /// positions a pass adds).
    fn load_open(&mut self, y: &Bits, within: &Bits) {
        for r in block_ranges(&self.blocks, self.g.ns * self.g.nv) {
            self.open
                .assign_in(r, |w, _| within.words()[w] & !y.words()[w]);
        }
    }

    /// For each position of `x` outside `y`: an action that keeps the play in `x` and
    /// after which the environment can answer toward `y` (following such actions), or
    /// [`NO_ACTION`]. Relies on `self.cnt` as [`Solver::safety`] left it for `x`.
    fn cooperative(&mut self, y: &Bits, x: &Bits) -> Waits {
        let g = self.g;
        let mut wait = Waits(vec![0; x.len()]);
        // Only a position of `y` at a state that a waiting position's state moves into
        // can lead the search anywhere: leaving the others out changes only the time.
        let mut waits_at = vec![false; g.ns];
        for p in self.ones_minus(x, y) {
            waits_at[g.decode(p).1 as usize] = true;
        }
        let mut feeds = vec![false; g.ns];
        for s in (0..g.ns as u32).filter(|&s| waits_at[s as usize]) {
            for (_, t) in g.world.moves(s) {
                feeds[t as usize] = true;
            }
        }
        let fed: Vec<u32> = (0..g.ns as u32).filter(|&t| feeds[t as usize]).collect();
        // The environment leads the play on only where it keeps its assumptions: a
        // position it has doomed itself at is won, but answering with it is no way on.
        let mut live = y.clone();
        live.assign_in(0..live.len(), |w, v| v & !self.doomed.words()[w]);
        let mut queue: VecDeque<usize> = VecDeque::new();
        self.seeds_among(&live, &fed, &feeds, |q| queue.push_back(q));
        let mut nodes = std::mem::take(&mut self.scratch);
        while let Some(q) = queue.pop_front() {
            nodes.clear();
            g.position_preds(q, |n, m| {
                if self.active[m as usize] && self.cnt[n] == 0 {
                    nodes.push(n);
                }
            });
            for &n in &nodes {
                // A position of `x` is done once in `y` or given its action.
                g.node_preds(n, |p, a| {
                    if x[p] && !y[p] && wait.get(p) == NO_ACTION {
                        wait.0[p] = !a;
                        queue.push_back(p);
                    }
                });
            }
        }
        self.scratch = nodes;
        wait
    }

    /// `nu X. fixed | (cand & CPre(X))`.
    fn safety(&mut self, fixed: &Bits, cand: &Bits) -> Bits {
        let g = self.g;
        if self.cnt.is_empty() {
            self.cnt = vec![UNCOUNTED; g.num_nodes()];
            self.good = vec![0; fixed.len()];
        }
        // `cand` is empty outside the active blocks.
        let mut x = fixed.clone();
        x.assign_in(0..x.len(), |w, x| x | cand.words()[w]);
        // Only the nodes a candidate's action leads to are counted: a node without a
        // candidate among its predecessors decides nothing here or in `cooperative`.
        for n in self.counted.drain(..) {
            self.cnt[n] = UNCOUNTED;
        }
        let cands: Vec<usize> = self.ones_minus(cand, fixed).collect();
        // A node's count depends on `x` only, which this pass leaves as it is (the
        // candidates without a good action leave it afterwards): each candidate's good
        // actions are known as soon as its nodes are counted.
        let mut queue = Vec::new();
        for p in cands {
            let mut good = 0u8;
            g.actions(p, |_, n| {
                if self.cnt[n] == UNCOUNTED {
                    let mut c = 0;
                    g.answers(n, |q| c += u8::from(!x[q]));
                    self.cnt[n] = c;
                    self.counted.push(n);
                }
                good += u8::from(self.cnt[n] == 0);
            });
            self.good[p] = good;
            if good == 0 {
                queue.push(p);
            }
        }
        for &p in &queue {
            x.remove(p);
        }
        let mut lost = std::mem::take(&mut self.scratch);
        while let Some(q) = queue.pop() {
            lost.clear();
            g.position_preds(q, |n, m| {
                if self.active[m as usize] && self.cnt[n] != UNCOUNTED {
                    self.cnt[n] += 1;
                    if self.cnt[n] == 1 {
                        lost.push(n);
                    }
                }
            });
            for &n in &lost {
                g.node_preds(n, |p, _| {
                    if x[p] && cand[p] && !fixed[p] {
                        self.good[p] -= 1;
                        if self.good[p] == 0 {
                            x.remove(p);
                            queue.push(p);
                        }
                    }
                });
            }
        }
        self.scratch = lost;
        x
    }
}
