//! What the safety parts of the task allow: which states may be entered at all, and under
//! which environment valuations each move is safe (the paper's requirement function
//! `R_□`, `R_○` and, for races, the constraint function).

use std::collections::HashMap;
use std::sync::{Arc, OnceLock};

use super::envspace::{EnvMask, EnvSpace};
use crate::ltl::{AssumptionPart, BoolExpr, TaskPart};
use crate::spec::Spec;
use crate::world::{LabelClasses, World};

/// How a race conjunct `G(q -> p)` (with `q` environmental) is handled.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Race {
    /// Never enter a state where `p` fails and `q` could hold.
    Avoid,
    /// Enter such states only when `q` does not hold now, and assume the environment
    /// does not raise `q` while the agent is there.
    Assume,
}

/// How synthesis treats the conjuncts it has a choice about.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Handling {
    /// Race conjuncts (task index) and how each is handled.
    pub races: HashMap<usize, Race>,
    /// Conditional conjuncts (`G(q -> F p)`, `G(q -> GF p)`, `G(q -> FG p)`,
    /// `G(q -> G p)`) whose trigger the agent keeps false by never entering a state
    /// where it could hold, instead of serving them.
    pub avoided: Vec<usize>,
    /// Derived `GF b` promises that race states must leave the environment able to keep.
    pub promises: Vec<BoolExpr>,
}

/// Per distinct label: what the safety parts say about states with that label.
#[derive(Clone, Debug)]
pub struct LabelInfo {
    /// The label bitset.
    pub label: u64,
    /// The environment valuations possible while the agent is in such a state.
    pub possible: EnvMask,
    /// The task conjunct that forbids such states outright, if any.
    pub forbidden_by: Option<usize>,
    /// Valuations under which entering such a state is forbidden (races).
    pub enter_block: EnvMask,
    /// Race conjuncts (`G(q -> p)`) that such a state is a race state of.
    pub races: Vec<usize>,
    /// For each `G(q -> X p)` conjunct: the valuations where `q` holds here.
    next_q: Vec<EnvMask>,
    /// For each `G(q -> X p)` conjunct: whether `p` holds here.
    next_p: Vec<bool>,
    /// For each `G(q -> G p)` conjunct (bit `i` = the `i`-th one): whether `p` holds
    /// here. A move may not go from a state where it holds to one where it does not.
    invariant: u64,
}

/// The safety analysis of one spec under one choice of race handling.
pub struct Constraints {
    /// The relevant environment valuations.
    pub space: EnvSpace,
    /// Distinct labels.
    pub infos: Vec<LabelInfo>,
    /// Index into `infos` of each state's label.
    label_of: Arc<LabelClasses>,
    /// Built at the first question about a move: an attempt that the labels alone rule
    /// out (a race handling that forbids a goal) never asks one.
    moves: OnceLock<MoveGuards>,
}

/// Per move, the valuations under which the agent may take it.
pub struct MoveGuards {
    /// `masks[guard[s * actions + a]]`: the valuations under which action `a` in `s` is
    /// safe (0 where unavailable or where it enters a forbidden state). Indices into a
    /// few distinct masks keep this table small, which the backward searches feel.
    guard: Vec<u8>,
    masks: Vec<EnvMask>,
    actions: usize,
}

impl MoveGuards {
    fn new(world: &World, c: &Constraints) -> MoveGuards {
        let (space, infos, label_of) = (&c.space, &c.infos, &c.label_of);
        let na = world.num_actions();
        let mut guard = vec![0u8; world.num_states() * na];
        let mut masks: Vec<EnvMask> = vec![0];
        // A move's guard depends only on the label classes it joins: with few classes,
        // each pair's is computed once, at its first move (so masks are numbered in the
        // same order as move by move).
        let ncls = infos.len();
        let mut by_pair: Vec<Option<u8>> = if ncls <= 256 {
            vec![None; ncls * ncls]
        } else {
            Vec::new()
        };
        for s in 0..world.num_states() as u32 {
            let cs = label_of.of(s);
            for (a, t) in world.moves(s) {
                let ct = label_of.of(t);
                let id = match by_pair.get(cs * ncls + ct) {
                    Some(&Some(id)) => id,
                    known => {
                        let id = move_guard(space, &infos[cs], &infos[ct], &mut masks);
                        if known.is_some() {
                            by_pair[cs * ncls + ct] = Some(id);
                        }
                        id
                    }
                };
                guard[s as usize * na + a as usize] = id;
            }
        }
        MoveGuards {
            guard,
            masks,
            actions: na,
        }
    }

    /// Ask the cache for what [`MoveGuards::guard`] reads.
    #[inline]
    pub(crate) fn prefetch(&self, s: u32, a: u8) {
        crate::world::prefetch(self.guard.get(s as usize * self.actions + a as usize));
    }

    /// The guard of action `a` in state `s`.
    #[inline]
    pub fn guard(&self, s: u32, a: u8) -> EnvMask {
        self.masks[self.guard[s as usize * self.actions + a as usize] as usize]
    }
}

impl Constraints {
    /// Analyse `spec` with race conjuncts handled as `races` says (indexed by conjunct).
    pub fn new(spec: &Spec, space: EnvSpace, handling: &Handling) -> Constraints {
        let label_of = spec.world.label_classes().clone();
        let mut infos: Vec<LabelInfo> = label_of
            .labels()
            .iter()
            .map(|&label| label_info(spec, &space, label, handling))
            .collect();
        drop_dead_invariants(spec, &space, &mut infos);
        Constraints {
            space,
            infos,
            label_of,
            moves: OnceLock::new(),
        }
    }

    /// The moves' guards in `world` (the spec's, which these constraints analyse).
    pub fn moves(&self, world: &World) -> &MoveGuards {
        self.moves.get_or_init(|| MoveGuards::new(world, self))
    }

    /// The label information of state `s`.
    pub fn info(&self, s: u32) -> &LabelInfo {
        &self.infos[self.label_of.of(s)]
    }

    /// The valuations possible in `s`.
    pub fn possible(&self, s: u32) -> EnvMask {
        self.info(s).possible
    }

    /// Whether `s` may be occupied at all.
    pub fn allowed(&self, s: u32) -> bool {
        self.info(s).forbidden_by.is_none()
    }

    /// Ask the cache for what [`Constraints::possible`] reads.
    #[inline]
    pub(crate) fn prefetch(&self, s: u32) {
        self.label_of.prefetch(s);
    }
}

/// The guard of a move from a state labelled as `here` to one labelled as `there`: the
/// id in `masks` of the valuations under which the agent may take it (0, the empty
/// mask, where it may not).
fn move_guard(
    space: &EnvSpace,
    here: &LabelInfo,
    there: &LabelInfo,
    masks: &mut Vec<EnvMask>,
) -> u8 {
    // `G(q -> G p)`: once in a `p` state the trigger may have held, so never leave `p`
    // again (states without `p` are only those where `q` cannot hold).
    if there.forbidden_by.is_some() || here.invariant & !there.invariant != 0 {
        return 0;
    }
    let mut ok = space.full() & !there.enter_block;
    for (i, &p) in there.next_p.iter().enumerate() {
        if !p {
            ok &= !here.next_q[i];
        }
    }
    // At most 256 distinct masks; a move whose mask does not fit is refused (index 0,
    // the empty mask), which keeps every tree correct.
    let id = masks.iter().position(|&m| m == ok).or_else(|| {
        (masks.len() < 256).then(|| {
            masks.push(ok);
            masks.len() - 1
        })
    });
    id.unwrap_or(0) as u8
}

/// The trigger `q` of a conditional conjunct, which the agent may keep false by never
/// entering a state where it could hold.
pub fn trigger(part: &TaskPart) -> Option<&BoolExpr> {
    match part {
        TaskPart::Response { q, .. }
        | TaskPart::Recurrence { q, .. }
        | TaskPart::Persistence { q, .. }
        | TaskPart::Invariance { q, .. }
            if *q != BoolExpr::Const(true) =>
        {
            Some(q)
        }
        _ => None,
    }
}

/// Whether a task conjunct is a race: `G(q -> p)` with `q` mentioning the environment.
pub fn is_race(part: &TaskPart) -> bool {
    matches!(part, TaskPart::ConditionalSafety { q, .. } if q.mentions_env())
}

fn label_info(spec: &Spec, space: &EnvSpace, label: u64, handling: &Handling) -> LabelInfo {
    let mut possible = space.full();
    for a in &spec.assumptions {
        if let AssumptionPart::Always { b } = &a.kind {
            possible &= space.mask(b, label);
        }
    }
    let declared = possible;
    let mut info = LabelInfo {
        label,
        possible,
        forbidden_by: None,
        enter_block: 0,
        races: Vec::new(),
        next_q: Vec::new(),
        next_p: Vec::new(),
        invariant: 0,
    };
    if declared == 0 {
        // No environment valuation keeps the declared assumptions here: entering would
        // make the assumptions false, which is no way to win a task.
        info.forbidden_by = Some(usize::MAX);
    }
    let mut invariants = 0u32;
    for (i, c) in spec.task.iter().enumerate() {
        if let TaskPart::Invariance { p, .. } = &c.kind {
            // Past 64 of them there is no bit left: those are planned as `G p`.
            if invariants >= 64 && !p.eval(label, 0) {
                info.forbidden_by.get_or_insert(i);
            } else if invariants < 64 && p.eval(label, 0) {
                info.invariant |= 1 << invariants;
            }
            invariants += 1;
        }
        if handling.avoided.contains(&i) {
            if trigger(&c.kind).is_some_and(|q| space.mask(q, label) & declared != 0) {
                info.forbidden_by.get_or_insert(i);
            }
            continue;
        }
        match &c.kind {
            TaskPart::Safety { p } if !p.eval(label, 0) => {
                info.forbidden_by.get_or_insert(i);
            }
            TaskPart::Invariance { q, p }
                if !p.eval(label, 0) && space.mask(q, label) & declared != 0 =>
            {
                info.forbidden_by.get_or_insert(i);
            }
            TaskPart::ConditionalSafety { q, p } => {
                if p.eval(label, 0) {
                    continue;
                }
                let qm = space.mask(q, label) & declared;
                if qm == 0 {
                    continue;
                }
                if qm == declared || !q.mentions_env() {
                    info.forbidden_by.get_or_insert(i);
                    continue;
                }
                match handling.races.get(&i).copied().unwrap_or(Race::Avoid) {
                    Race::Avoid => {
                        info.forbidden_by.get_or_insert(i);
                    }
                    // Keeping `q` off here must leave the environment able to keep its
                    // declared promises, or an agent staying here would win only by
                    // making the assumptions impossible.
                    Race::Assume
                        if starves_a_promise(
                            spec,
                            space,
                            label,
                            info.possible & !qm,
                            &handling.promises,
                        ) =>
                    {
                        info.forbidden_by.get_or_insert(i);
                    }
                    Race::Assume => {
                        info.enter_block |= qm;
                        info.possible &= !qm;
                        info.races.push(i);
                    }
                }
            }
            TaskPart::NextResponse { q, p } => {
                info.next_q.push(space.mask(q, label) & declared);
                info.next_p.push(p.eval(label, 0));
            }
            _ => {}
        }
    }
    // Races assumed away together may leave the environment nothing to choose here.
    if info.possible == 0 {
        if let Some(&last) = info.races.last() {
            info.forbidden_by.get_or_insert(last);
        }
    }
    info
}

/// A `G(q -> G p)` whose `q` holds in no state under any possible valuation constrains
/// nothing: clear its bit so it does not keep the agent from leaving `p`.
fn drop_dead_invariants(spec: &Spec, space: &EnvSpace, infos: &mut [LabelInfo]) {
    let invariances = spec.task.iter().filter_map(|c| match &c.kind {
        TaskPart::Invariance { q, .. } => Some(q),
        _ => None,
    });
    for (k, q) in invariances.take(64).enumerate() {
        let live = infos.iter().any(|i| {
            let declared = spec
                .assumptions
                .iter()
                .fold(space.full(), |m, a| match &a.kind {
                    AssumptionPart::Always { b } => m & space.mask(b, i.label),
                    _ => m,
                });
            space.mask(q, i.label) & declared != 0
        });
        if !live {
            for i in infos.iter_mut() {
                i.invariant &= !(1 << k);
            }
        }
    }
}

/// Whether some declared promise cannot be kept in a state labelled `label`, where the
/// agent may stay, when the environment is limited to the valuations in `left`.
fn starves_a_promise(
    spec: &Spec,
    space: &EnvSpace,
    label: u64,
    left: EnvMask,
    promises: &[BoolExpr],
) -> bool {
    promises.iter().any(|b| space.mask(b, label) & left == 0)
        || spec.assumptions.iter().any(|a| match &a.kind {
            AssumptionPart::Recurrent { b } | AssumptionPart::Persistent { b } => {
                space.mask(b, label) & left == 0
            }
            // While the agent stays, `b` holding on every valuation left forces `c` next.
            AssumptionPart::Transition { b, c } | AssumptionPart::EventualTransition { b, c } => {
                left & !space.mask(b, label) == 0 && space.mask(c, label) & left == 0
            }
            AssumptionPart::Always { .. } => false,
        })
}

/// `true` where `f` can hold in some state of the world under some possible valuation.
pub fn satisfiable(f: &BoolExpr, c: &Constraints) -> bool {
    c.infos
        .iter()
        .any(|i| i.forbidden_by.is_none() && c.space.mask(f, i.label) & i.possible != 0)
}

impl Constraints {
    /// The states where `f` (over any propositions) can hold under a possible valuation.
    pub fn states_possibly(&self, f: &BoolExpr) -> Vec<bool> {
        let by_label: Vec<bool> = self
            .infos
            .iter()
            .map(|i| self.space.mask(f, i.label) & i.possible != 0)
            .collect();
        (0..self.label_of.num_states())
            .map(|s| by_label[self.label_of.of(s as u32)])
            .collect()
    }

    /// The states whose labels satisfy the agent formula `f` (evaluated once per label).
    pub fn states_where(&self, f: &BoolExpr) -> Vec<bool> {
        let by_label: Vec<bool> = self.infos.iter().map(|i| f.eval(i.label, 0)).collect();
        (0..self.label_of.num_states())
            .map(|s| by_label[self.label_of.of(s as u32)])
            .collect()
    }
}
