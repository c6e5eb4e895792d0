//! The game graph of a spec: positions, the agent's actions, the environment's answers,
//! the monitor bits and the winning conditions, all as flat tables indexed by a state's
//! label class (states with equal labels behave alike) so that no edge is stored.
//!
//! Position `p = (m * S + s) * V + e`; an environment node (the agent has moved to `t`
//! from a situation that triggered the transition assumptions in pattern `tr`) is
//! `n = (m * S + t) * T + tr`. The tables are built one per function in [`tables`]; the
//! index arithmetic lives in the methods here.

use std::collections::HashMap;

mod tables;

use crate::error::{Error, ErrorKind, Result};
use crate::game::envspace::{EnvSpace, MAX_ENV};
use crate::ltl::{AssumptionPart, Conjunct, TaskPart};
use crate::spec::Spec;
use crate::world::{prefetch, InMove, LabelClasses, World};

/// Most monitor bits a game may need (positions grow as `2^bits`).
pub(crate) const MAX_BITS: usize = 16;

/// Most positions a game may have.
pub(crate) const MAX_POSITIONS: usize = 1 << 27;

/// What a monitor bit records.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum BitKind {
    /// `F p` has been met (task conjunct index).
    Done(usize),
    /// `G(q -> F p)` has an unmet trigger.
    Pending(usize),
    /// The trigger of `G(q -> GF p)`, `G(q -> G p)` or `G(q -> FG p)` has held.
    Triggered(usize),
    /// The last step broke the declared `FG(b -> X c)` (index into the assumptions).
    Broke(usize),
    /// The agent's last move left the environment a valuation meeting the declared
    /// `GF b` (index into the assumptions).
    Offered(usize),
}

/// A condition on positions: holds where the state-and-valuation part holds, or where a
/// bit of `any` is set, or (when `none` is not 0) where no bit of `none` is set.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Cond {
    /// Per label class: the valuations at which the formula part holds.
    pub ce: Vec<u64>,
    /// Holds when one of these bits is set.
    pub any: u32,
    /// Holds when none of these bits is set (ignored when 0).
    pub none: u32,
}

impl Cond {
    /// Whether it holds at label class `c`, valuation `e`, bits `m`.
    #[inline]
    pub(crate) fn holds(&self, c: usize, e: usize, m: u32) -> bool {
        self.ce[c] >> e & 1 == 1 || m & self.any != 0 || (self.none != 0 && m & self.none == 0)
    }
}

/// A Büchi goal of the agent, with the task conjunct it comes from.
#[derive(Clone, Debug)]
pub(crate) struct Goal {
    /// The task conjunct, or for an obligation toward a declared `GF b`,
    /// [`Goal::OBLIGE`] plus the assumption's index.
    pub conjunct: usize,
    /// Where it is met.
    pub cond: Cond,
}

impl Goal {
    /// Where obligations toward assumptions start in [`Goal::conjunct`].
    pub(crate) const OBLIGE: usize = 1 << 30;
}

/// The game of one spec under a list of assumptions.
pub(crate) struct Arena<'a> {
    /// The world.
    pub world: &'a World,
    /// The relevant environment valuations.
    pub space: EnvSpace,
    /// Number of valuations `V`.
    pub nv: usize,
    /// Number of states `S`.
    pub ns: usize,
    /// The monitor bits.
    pub bits: Vec<BitKind>,
    /// `2^bits`.
    pub nm: usize,
    /// Label class of each state.
    class_of: &'a LabelClasses,
    /// Label of each class.
    pub class_label: &'a [u64],
    /// Number of trigger patterns `T` (pattern 0 triggers nothing).
    pub ntrig: usize,
    /// Each pattern: bit `k` set when the `k`-th transition assumption (`G(b -> X c)` or
    /// `FG(b -> X c)`, in order) is triggered.
    pub patterns: Vec<u32>,
    /// `[class * V + e]`: the trigger pattern index of a position.
    pub trig_of: Vec<u16>,
    /// `[class * T + tr]`: the valuations at which a position of that class triggers
    /// pattern `tr` (the inverse of `trig_of`, for the backward searches).
    with_trig: Vec<u64>,
    /// `[class(t) * T + tr]`: the valuations the environment may pick at `t`.
    pub allowed: Vec<u64>,
    /// `[class(t) * T + tr]`: whether the agent may move there: the environment has a
    /// legal answer, and one that keeps the declared `FG` assumptions (so a strategy
    /// never forces the environment to break them).
    pub open: Vec<bool>,
    /// `[(class(t) * T + tr) * V + e']`: the monitor update `m' = (m & keep) | set`.
    pub upd: Vec<(u32, u32)>,
    /// `[class * V + e]`: a safety conjunct fails at any such position.
    pub bad_ce: Vec<bool>,
    /// Per class: triggered `G(q -> G p)` bits whose `p` fails there.
    pub inv_fail: Vec<u32>,
    /// `[class(s) * V + e]`: the `G(q -> X p)` conjuncts triggered.
    pub nr_trig: Vec<u64>,
    /// Per class of the next state: the `G(q -> X p)` whose `p` fails there.
    pub nr_fail: Vec<u64>,
    /// Whether some `G(q -> X p)` can fail (else no move is refused for it).
    nr_any: bool,
    /// The agent's Büchi goals (empty: safety only).
    pub goals: Vec<Goal>,
    /// The co-Büchi set (`FG p`, `G(q -> FG p)`): eventually always inside.
    pub stay: Vec<Cond>,
    /// The environment's `GF b` (per class: valuations where `b` holds).
    pub fair: Vec<(usize, Vec<u64>)>,
    /// The environment's `FG b` (per class) and the `Broke` bits it must keep clear.
    pub persist: Option<(Vec<u64>, u32)>,
    /// Every move into `t`, self moves included: `inc[inc_start[t]..inc_start[t + 1]]`.
    inc_start: &'a [u32],
    inc: &'a [InMove],
    /// The initial positions (one per valuation the `G b` allow at the start).
    pub initial: Vec<usize>,
    /// `[s * V + e]`: whatever the agent does, the assumptions leave the environment no
    /// answer. Reaching one is the environment's own doing: the agent wins there.
    pub doomed: Vec<bool>,
    /// `[t * T + tr]`: the environment may answer at `t` with a valuation that is not
    /// doomed. The agent may only move where it is (it must leave the environment a way
    /// to keep its assumptions).
    invite: Vec<bool>,
    /// `log2 V` (`V` is a power of two).
    nv_shift: u32,
    by_ns: Divisor,
    by_ntrig: Divisor,
}

/// An environment node by its parts: the monitor value `m`, the state `t` the agent
/// moved to, the trigger pattern `tr`, `t`'s class `ct`, and `at = ct * T + tr`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct NodeParts {
    m: u32,
    t: u32,
    tr: usize,
    ct: usize,
    at: usize,
}

impl NodeParts {
    /// The monitor value.
    #[inline]
    pub(crate) fn m(self) -> u32 {
        self.m
    }
}

/// Division by a divisor fixed when the game is built, by a multiplication (Lemire,
/// Kaser and Kurz, "Faster remainder by direct computation", 2019): position and node
/// indices are decoded in every step of every fixpoint, and a hardware divide costs
/// more than the rest of the step.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Divisor {
    d: u64,
    /// `2^64 / d + 1`, exact for every dividend below `2^32` (0 when `d` is 1).
    magic: u64,
}

impl Divisor {
    pub(crate) fn new(d: usize) -> Divisor {
        let d = d.max(1) as u64;
        Divisor {
            d,
            magic: if d == 1 { 0 } else { u64::MAX / d + 1 },
        }
    }

    /// `(x / d, x % d)`.
    #[inline]
    pub(crate) fn divmod(self, x: usize) -> (usize, usize) {
        let q = if self.d == 1 {
            x as u64
        } else if (x as u64) < 1 << 32 {
            ((u128::from(self.magic) * x as u128) >> 64) as u64
        } else {
            x as u64 / self.d
        };
        (q as usize, x - (q * self.d) as usize)
    }
}

impl<'a> Arena<'a> {
    /// The game of `spec` under `assumptions` (declared and any extra ones).
    pub(crate) fn new(spec: &'a Spec, assumptions: &[AssumptionPart]) -> Result<Arena<'a>> {
        Arena::for_task(spec, &spec.task, assumptions)
    }

    /// The game of `spec` with `task` (some of its conjuncts) in place of its task: the
    /// part games of derive mode and of explanations, without a copy of the world.
    pub(crate) fn for_task(
        spec: &'a Spec,
        task: &[Conjunct<TaskPart>],
        assumptions: &[AssumptionPart],
    ) -> Result<Arena<'a>> {
        let world = &spec.world;
        let space = task_env_space(spec, task, assumptions)?;
        let nv = space.size();
        let ns = world.num_states();
        let class_of = world.label_classes();
        let class_label = class_of.labels();
        let cl = tables::Classes {
            space: &space,
            labels: class_label,
            nv,
        };

        // A conjunct written twice is one obligation: one bit, one goal.
        let repeated = super::monitors::repeated(task);
        let mut bits = super::monitors::monitor_bits(task, assumptions);
        let bit_of: HashMap<usize, usize> = bits
            .iter()
            .enumerate()
            .filter_map(|(b, k)| match k {
                BitKind::Done(i) | BitKind::Pending(i) | BitKind::Triggered(i) => Some((*i, b)),
                _ => None,
            })
            .collect();
        let transitions = tables::transitions(assumptions);
        if transitions.len() > 16 {
            return Err(Error::new(
                ErrorKind::NotImplemented,
                "more than 16 transition assumptions G(b -> X c) / FG(b -> X c)",
            ));
        }
        let (patterns, trig_of) = tables::trigger_patterns(&cl, &transitions);
        let ntrig = patterns.len();
        let allowed = tables::allowed(&cl, assumptions, &transitions, &patterns);
        let obligations = tables::obligations(&cl, assumptions, &allowed, ntrig, &mut bits);
        if bits.len() > MAX_BITS {
            return Err(spec.source.error(
                ErrorKind::Limit,
                spec.task_span.clone(),
                format!(
                    "the task and assumptions need {} monitor bits (one per distinct `F p`, response, triggered conjunct and some assumptions); the exact game supports at most {MAX_BITS}",
                    bits.len()
                ),
            ));
        }
        let nm = 1usize << bits.len();
        let positions = nm.saturating_mul(ns).saturating_mul(nv);
        if positions > MAX_POSITIONS {
            return Err(Error::new(
                ErrorKind::NotImplemented,
                format!(
                    "the game would have {positions} positions ({ns} states x {nv} valuations x {nm} monitor values); the limit is {MAX_POSITIONS}"
                ),
            ));
        }
        let upd = tables::updates(
            &cl,
            task,
            assumptions,
            &transitions,
            &patterns,
            &bits,
            &allowed,
        );
        let safety = tables::safety(&cl, task, &repeated, &bit_of)?;
        let win = tables::winning(
            &cl,
            task,
            &repeated,
            &bit_of,
            assumptions,
            &bits,
            obligations,
        );
        let open = tables::open(&cl, &allowed, ntrig, win.persist.as_ref(), &upd);
        let with_trig = tables::with_trig(&cl, &trig_of, ntrig);
        let (inc_start, inc) = world.all_incoming();
        let nr_any = safety.nr_fail.iter().any(|&f| f != 0);
        let mut arena = Arena {
            inc_start,
            inc,
            open,
            world,
            space,
            nv,
            ns,
            bits,
            nm,
            class_of,
            class_label,
            ntrig,
            patterns,
            trig_of,
            with_trig,
            allowed,
            upd,
            bad_ce: safety.bad_ce,
            inv_fail: safety.inv_fail,
            nr_trig: safety.nr_trig,
            nr_fail: safety.nr_fail,
            nr_any,
            goals: win.goals,
            stay: win.stay,
            fair: win.fair,
            persist: win.persist,
            initial: Vec::new(),
            doomed: Vec::new(),
            invite: Vec::new(),
            nv_shift: nv.trailing_zeros(),
            by_ns: Divisor::new(ns),
            by_ntrig: Divisor::new(ntrig),
        };
        arena.doomed = super::keep::doomed(&arena);
        let mut invite = Vec::with_capacity(ns * arena.ntrig);
        for t in 0..ns {
            let doomed = &arena.doomed[t * nv..(t + 1) * nv];
            invite.extend(
                arena
                    .allowed_row(arena.class(t as u32))
                    .iter()
                    .map(|&ok| (0..nv).any(|e| ok >> e & 1 == 1 && !doomed[e])),
            );
        }
        arena.invite = invite;
        // The start is entered as after a step that triggered nothing (pattern 0).
        let s0 = world.initial();
        let c0 = arena.class(s0);
        let a0 = arena.allowed_at(c0, 0);
        arena.initial = (0..nv)
            .filter(|&e| a0 >> e & 1 == 1)
            .map(|e| {
                // Every bit starts clear, so only the bits the start sets remain.
                let (_, set) = arena.updates_row(c0)[e];
                arena.pos(set, s0, e)
            })
            .collect();
        Ok(arena)
    }

    /// Ask the cache for what [`Arena::position_preds`] and [`Arena::node_preds`] will
    /// read for position `q`, whose incoming moves' index [`Arena::prefetch_index`]
    /// asked for earlier: a backward search is a chain of dependent loads at scattered
    /// states, and prefetching the entries a few queue places ahead halves its time on
    /// a game larger than the cache. `counters` is the caller's per-node table.
    #[inline]
    pub(crate) fn prefetch_preds<T>(&self, q: usize, counters: &[T]) {
        let (m, t, _) = self.decode(q);
        self.class_of.prefetch(t);
        let t = t as usize;
        prefetch(counters.get((m as usize * self.ns + t) * self.ntrig));
        prefetch(self.invite.get(t * self.ntrig));
        prefetch(self.inc.get(self.inc_start[t] as usize));
    }

    /// The first position (valuation 0), at `q`'s monitor value, of each state with a
    /// move into `q`'s state: where a backward search reads and writes once a node there
    /// is won, for it to prefetch (the moves themselves [`Arena::prefetch_preds`] asked
    /// the cache for earlier).
    #[inline]
    pub(crate) fn origins(&self, q: usize, mut f: impl FnMut(usize)) {
        let (m, t, _) = self.decode(q);
        let t = t as usize;
        let (lo, hi) = (self.inc_start[t] as usize, self.inc_start[t + 1] as usize);
        for mv in &self.inc[lo..hi] {
            f(self.pos(m, mv.from, 0));
        }
    }

    /// Ask the cache for the index of the moves into `q`'s state.
    #[inline]
    pub(crate) fn prefetch_index(&self, q: usize) {
        prefetch(self.inc_start.get(self.decode(q).1 as usize));
    }

    /// Number of positions.
    pub(crate) fn num_positions(&self) -> usize {
        self.nm * self.ns * self.nv
    }

    /// Number of environment nodes.
    pub(crate) fn num_nodes(&self) -> usize {
        self.nm * self.ns * self.ntrig
    }

    /// The position `(m, s, e)`.
    #[inline]
    pub(crate) fn pos(&self, m: u32, s: u32, e: usize) -> usize {
        (m as usize * self.ns + s as usize) * self.nv + e
    }

    /// `(m, s, e)` of position `p`.
    #[inline]
    pub(crate) fn decode(&self, p: usize) -> (u32, u32, usize) {
        let e = p & (self.nv - 1);
        let (m, s) = self.by_ns.divmod(p >> self.nv_shift);
        (m as u32, s as u32, e)
    }

    /// The divisor and shift that decode a position's monitor value, for tables that
    /// decode positions without the arena.
    pub(crate) fn monitor_decoder(&self) -> (Divisor, u32) {
        (self.by_ns, self.nv_shift)
    }

    /// The label class of position `p`'s state.
    #[inline]
    pub(crate) fn class(&self, s: u32) -> usize {
        self.class_of.of(s)
    }

    /// The valuations the environment may pick at a state of class `c` after a step
    /// that triggered pattern `tr`.
    #[inline]
    pub(crate) fn allowed_at(&self, c: usize, tr: usize) -> u64 {
        self.allowed[c * self.ntrig + tr]
    }

    /// [`Arena::allowed_at`] for every pattern, at class `c`.
    pub(crate) fn allowed_row(&self, c: usize) -> &[u64] {
        &self.allowed[c * self.ntrig..(c + 1) * self.ntrig]
    }

    /// The trigger pattern of a position at a state of class `c` with valuation `e`.
    #[inline]
    pub(crate) fn trig_at(&self, c: usize, e: usize) -> usize {
        self.trig_of[c * self.nv + e] as usize
    }

    /// Whether a safety conjunct fails at a state of class `c` with valuation `e`.
    pub(crate) fn bad_at(&self, c: usize, e: usize) -> bool {
        self.bad_ce[c * self.nv + e]
    }

    /// The monitor updates `(keep, set)` on entering a state of class `c`, per pattern
    /// and valuation.
    pub(crate) fn updates_row(&self, c: usize) -> &[(u32, u32)] {
        let per = self.ntrig * self.nv;
        &self.upd[c * per..(c + 1) * per]
    }

    /// Whether a safety conjunct fails at `p`.
    pub(crate) fn is_bad(&self, p: usize) -> bool {
        let (m, s, e) = self.decode(p);
        let c = self.class(s);
        self.bad_ce[c * self.nv + e] || m & self.inv_fail[c] != 0
    }

    /// The environment node reached from `(m, s, e)` by moving to `t`, if the move keeps
    /// the `G(q -> X p)` conjuncts and leaves the environment a legal answer.
    #[inline]
    pub(crate) fn node_after(&self, m: u32, s: u32, e: usize, t: u32) -> Option<usize> {
        let at = self.class(s) * self.nv + e;
        let n = self.enter(m, self.nr_trig[at], self.trig_of[at] as usize, t)?;
        Some(self.node_id(n))
    }

    /// The node a move to `t` leads to from a position of monitor value `m` that fires
    /// the `G(q -> X p)` conjuncts `fired` and triggers pattern `tr`, if the move is legal.
    #[inline(always)]
    fn enter(&self, m: u32, fired: u64, tr: usize, t: u32) -> Option<NodeParts> {
        let ct = self.class(t);
        let at = ct * self.ntrig + tr;
        if fired & self.nr_fail[ct] != 0
            || !self.open[at]
            || !self.invite[t as usize * self.ntrig + tr]
        {
            return None;
        }
        Some(NodeParts { m, t, tr, ct, at })
    }

    /// The agent's legal actions at `p` with the environment node each leads to.
    #[inline]
    pub(crate) fn actions(&self, p: usize, mut f: impl FnMut(u8, usize)) {
        self.legal_moves(p, |a, n| f(a, self.node_id(n)));
    }

    /// [`Arena::actions`] with each node as its parts, so that a caller reading its
    /// answers need not decode it: what [`Arena::node_after`] checks, once per position.
    #[inline]
    pub(crate) fn legal_moves(&self, p: usize, mut f: impl FnMut(u8, NodeParts)) {
        let (m, s, e) = self.decode(p);
        let cs = self.class(s);
        let fired = self.nr_trig[cs * self.nv + e];
        let tr = self.trig_of[cs * self.nv + e] as usize;
        for (a, t) in self.world.moves(s) {
            if let Some(n) = self.enter(m, fired, tr, t) {
                f(a, n);
            }
        }
    }

    /// The index of the node `n`.
    #[inline]
    pub(crate) fn node_id(&self, n: NodeParts) -> usize {
        self.node_of(n.m, n.t, n.tr)
    }

    /// The environment node of monitor value `m` at state `t` after pattern `tr`.
    #[inline]
    pub(crate) fn node_of(&self, m: u32, t: u32, tr: usize) -> usize {
        (m as usize * self.ns + t as usize) * self.ntrig + tr
    }

    /// The valuations the environment may answer with at `n`.
    #[inline]
    pub(crate) fn answer_mask(&self, n: NodeParts) -> u64 {
        self.allowed[n.at]
    }

    /// The position the environment's answer `e` at `n` leads to.
    #[inline]
    pub(crate) fn answer(&self, n: NodeParts, e: usize) -> usize {
        let (keep, set) = self.upd[n.at * self.nv + e];
        self.pos((n.m & keep) | set, n.t, e)
    }

    /// The positions the environment may answer with at node `n`.
    #[inline]
    pub(crate) fn answers(&self, n: usize, mut f: impl FnMut(usize)) {
        let (m, t, tr) = self.node_parts(n);
        let ct = self.class(t);
        let parts = NodeParts {
            m,
            t,
            tr,
            ct,
            at: ct * self.ntrig + tr,
        };
        self.all_answers(parts, |q| {
            f(q);
            true
        });
    }

    /// Whether `f` holds at every position the environment may answer with at node `n`,
    /// asked in order of valuation up to the first where it fails.
    #[inline]
    pub(crate) fn all_answers(&self, n: NodeParts, mut f: impl FnMut(usize) -> bool) -> bool {
        let mut ok = self.answer_mask(n);
        while ok != 0 {
            let e = ok.trailing_zeros() as usize;
            ok &= ok - 1;
            if !f(self.answer(n, e)) {
                return false;
            }
        }
        true
    }

    /// Number of answers at the nodes of state `t` and trigger pattern `tr`.
    #[inline]
    pub(crate) fn answers_at(&self, t: u32, tr: usize) -> u32 {
        self.allowed[self.class(t) * self.ntrig + tr].count_ones()
    }

    /// Every `(p, a)` whose action `a` at position `p` leads to node `n`.
    #[inline]
    pub(crate) fn node_preds(&self, n: usize, f: impl FnMut(usize, u8)) {
        self.preds_of(n, true, f);
    }

    /// The moves into node `n`: those [`Arena::actions`] offers when `legal`, those
    /// [`Arena::any_actions`] offers otherwise.
    #[inline]
    fn preds_of(&self, n: usize, legal: bool, f: impl FnMut(usize, u8)) {
        let (m, t, tr) = self.node_parts(n);
        let ct = self.class(t);
        self.preds_at(
            NodeParts {
                m,
                t,
                tr,
                ct,
                at: ct * self.ntrig + tr,
            },
            legal,
            f,
        );
    }

    /// [`Arena::node_preds`] of the node given by its parts (as
    /// [`Arena::position_preds_parts`] gives it): no index to decode.
    #[inline]
    pub(crate) fn node_preds_parts(&self, n: NodeParts, f: impl FnMut(usize, u8)) {
        self.preds_at(n, true, f);
    }

    #[inline]
    fn preds_at(&self, n: NodeParts, legal: bool, mut f: impl FnMut(usize, u8)) {
        let NodeParts { m, t, tr, ct, at } = n;
        let enterable = if legal {
            self.open[at] && self.invite[t as usize * self.ntrig + tr]
        } else {
            self.allowed[at] != 0
        };
        if !enterable {
            return;
        }
        let lo = self.inc_start[t as usize] as usize;
        let hi = self.inc_start[t as usize + 1] as usize;
        for &InMove {
            from: s,
            class,
            act: a,
        } in &self.inc[lo..hi]
        {
            let cs = if class == InMove::LOOK_UP {
                self.class(s)
            } else {
                class as usize
            };
            let base = self.pos(m, s, 0);
            let mut es = self.with_trig[cs * self.ntrig + tr];
            while es != 0 {
                let e = es.trailing_zeros() as usize;
                es &= es - 1;
                if !(legal && self.nr_any) || self.nr_trig[cs * self.nv + e] & self.nr_fail[ct] == 0
                {
                    f(base + e, a);
                }
            }
        }
    }

    /// `(m, t, tr)` of node `n`.
    #[inline]
    fn node_parts(&self, n: usize) -> (u32, u32, usize) {
        let (rest, tr) = self.by_ntrig.divmod(n);
        let (m, t) = self.by_ns.divmod(rest);
        (m as u32, t as u32, tr)
    }

    /// Like [`Arena::actions`] and [`Arena::node_preds`] together, for every move of the
    /// world whatever the task or the assumptions' spirit say (only moves that leave the
    /// environment no answer at all are left out): what "whatever the agent does" means.
    #[inline]
    pub(crate) fn any_actions(&self, p: usize, mut f: impl FnMut(u8, usize)) {
        let (m, s, e) = self.decode(p);
        let tr = self.trig_of[self.class(s) * self.nv + e] as usize;
        for (a, t) in self.world.moves(s) {
            if self.allowed[self.class(t) * self.ntrig + tr] != 0 {
                f(a, (m as usize * self.ns + t as usize) * self.ntrig + tr);
            }
        }
    }

    /// Every `(p, a)` whose action leads to node `n`, as [`Arena::any_actions`] counts them.
    #[inline]
    pub(crate) fn any_node_preds(&self, n: usize, f: impl FnMut(usize, u8)) {
        self.preds_of(n, false, f);
    }

    /// Whether a position of monitor value `m2`, at a state of class `ct` with valuation
    /// `e`, answers some node whose monitor value `active` marks: what
    /// [`Arena::position_preds_parts`] would find, asked per class.
    pub(crate) fn answers_into(&self, ct: usize, e: usize, m2: u32, active: &[bool]) -> bool {
        let all = (self.nm - 1) as u32;
        (0..self.ntrig).any(|tr| {
            let at = ct * self.ntrig + tr;
            let (keep, set) = self.upd[at * self.nv + e];
            if self.allowed[at] >> e & 1 == 0 || m2 & !keep & all != set {
                return false;
            }
            let (free, fixed) = (!keep & all, m2 & keep);
            let mut sub = free;
            loop {
                if active[(fixed | sub) as usize] {
                    return true;
                }
                if sub == 0 {
                    return false;
                }
                sub = (sub - 1) & free;
            }
        })
    }

    /// Every node at which the environment may answer with position `q`, with the node's
    /// monitor value (so that a pass over some monitor values need not decode it).
    #[inline]
    pub(crate) fn position_preds(&self, q: usize, mut f: impl FnMut(usize, u32)) {
        self.position_preds_parts(q, |n, parts| f(n, parts.m));
    }

    /// [`Arena::position_preds`] with each node's parts as well, for
    /// [`Arena::node_preds_parts`].
    #[inline]
    pub(crate) fn position_preds_parts(&self, q: usize, mut f: impl FnMut(usize, NodeParts)) {
        let (m2, t, e) = self.decode(q);
        let ct = self.class(t);
        let all = (self.nm - 1) as u32;
        for tr in 0..self.ntrig {
            if self.allowed[ct * self.ntrig + tr] >> e & 1 == 0 {
                continue;
            }
            let (keep, set) = self.upd[(ct * self.ntrig + tr) * self.nv + e];
            if m2 & !keep & all != set {
                continue;
            }
            // Bits outside `keep` were overwritten: any earlier value leads here.
            let free = !keep & all;
            let fixed = m2 & keep;
            let mut sub = free;
            let at = ct * self.ntrig + tr;
            loop {
                let m = fixed | sub;
                let n = (m as usize * self.ns + t as usize) * self.ntrig + tr;
                f(n, NodeParts { m, t, tr, ct, at });
                if sub == 0 {
                    break;
                }
                sub = (sub - 1) & free;
            }
        }
    }
}

/// The environment valuations that matter: those `task` and the assumptions mention.
fn task_env_space(
    spec: &Spec,
    task: &[Conjunct<TaskPart>],
    assumptions: &[AssumptionPart],
) -> Result<EnvSpace> {
    let props = super::monitors::mentioned_env(task, assumptions);
    if props.len() > MAX_ENV {
        return Err(spec.source.error(
            ErrorKind::NotImplemented,
            spec.task_span.clone(),
            format!(
                "the formulas mention {} environment propositions; synthesis supports at most {MAX_ENV}",
                props.len()
            ),
        ));
    }
    Ok(EnvSpace::new(props))
}

#[cfg(test)]
mod tests {
    use super::Divisor;

    /// The multiply-shift division agrees with the hardware's for every divisor kind
    /// (1, powers of two, odd, large) at the edges of the dividends it is exact for.
    #[test]
    fn divisor_agrees_with_division() {
        let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
        let mut next = || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x
        };
        let divisors = [
            1usize,
            2,
            3,
            7,
            64,
            1000,
            1023,
            4096,
            999_983,
            (1 << 23) - 1,
        ];
        for &d in &divisors {
            let div = Divisor::new(d);
            let edges = [
                0usize,
                1,
                d - 1,
                d,
                d + 1,
                (1 << 32) - 1,
                1 << 32,
                (1 << 40) + 3,
            ];
            let random = (0..10_000).map(|_| (next() >> 32) as usize);
            for n in edges.into_iter().chain(random) {
                assert_eq!(div.divmod(n), (n / d, n % d), "{n} / {d}");
            }
        }
    }
}
