//! Derive mode: the environment assumptions to add when the declared ones do not let the
//! agent win, decided on the exact game (after Chatterjee, Henzinger and Jobstmann,
//! CONCUR 2008: safety first, then fairness, each pruned to what is needed).
//!
//! The candidates are the fragment's forms read off the task and the world
//! ([`super::candidates`]). The game decides every step: the whole pool must win; each
//! conjunct is dropped while the rest still wins (safety ones first, as the stronger
//! demands); each one left is weakened by one literal at a time while the agent still
//! wins ([`super::weaken`]); and the environment must be able to keep the result
//! together with the declared assumptions ([`super::exact::keepable_under`]).

use std::collections::HashMap;

use super::candidates;
use super::exact::{keepable_under, solve_spec, start_cost, wins_under, wins_with, GameSize};
use super::{with_derived, Derived};
use crate::error::Result;
use crate::ltl::{AssumptionPart, Prop, TaskPart};
use crate::spec::Spec;
use crate::tree::Tree;
use crate::verify::Verdict;

/// Most swaps tried to find the alternatives to a derived `GF b`, and to prefer the one
/// with the cheaper start.
const MAX_SWAPS: usize = 8;

/// Most triggers whose `G !q` are each tried alone as the base of a pool.
const MAX_SINGLE_NEVER: usize = 3;

/// Most `GF l` candidates whose pairs are tried (28 pairs for eight).
const MAX_PAIRED_LITERALS: usize = 8;

/// What derive mode found: the assumptions to add and the alternatives.
pub(super) struct Mined {
    /// Each needed, no one weaker by a literal, keepable with the declared ones.
    pub derived: Vec<Derived>,
    /// `GF b` that would have served instead of a derived one.
    pub alternatives: Vec<String>,
    /// The tree, verified under the declared and the derived assumptions.
    pub tree: Tree,
    /// The size of the game it came from, and the verifier's time.
    pub solved: SolvedSize,
}

/// What [`Mined::tree`] cost.
pub(super) struct SolvedSize {
    /// The game's size.
    pub size: GameSize,
    /// Time the verifier took, in microseconds (every check of the tree).
    pub verify_micros: u128,
}

/// The assumptions to add to `declared` so that the agent wins, or `None`.
pub(super) fn mine(spec: &Spec, declared: &[AssumptionPart]) -> Result<Option<Mined>> {
    let (races, never, waits) = (
        candidates::safety(spec),
        candidates::never(spec),
        candidates::waits(spec),
    );
    let mut work = Work {
        spec,
        declared,
        known: None,
        checkable: false,
        verify_micros: 0,
        answers: HashMap::new(),
    };
    // `G !q` only where the races' forms and fairness do not serve: it is the strongest
    // demand, and kept, it would spare a weaker `GF b`. Candidates may contradict one
    // another (the triggers' `G !q` in particular), and the agent may not win by dooming
    // the environment: where those pools lose, or give no keepable set, pools are built
    // from each choice of the `G !q` (all, none, one), adding the others only while
    // the environment can still keep the pool.
    let mut pools: Vec<Vec<Derived>> = Vec::new();
    // The races' entry forms first: most often they serve, and the pool's solve is
    // then the last one (settling weakens the strong forms to them otherwise).
    let env = crate::game::monitors::mentioned_env(&spec.task, declared);
    let entry: Vec<Derived> = races
        .iter()
        .map(|d| first_weakening(spec, d, &env))
        .collect();
    let quick = entry != races;
    if quick {
        pools.push(entry.iter().chain(&waits).cloned().collect());
    }
    pools.push(races.iter().chain(&waits).cloned().collect());
    if !never.is_empty() {
        pools.push(races.iter().chain(&never).chain(&waits).cloned().collect());
    }
    let mut bases: Vec<Vec<Derived>> = vec![never.clone(), Vec::new()];
    // One `G !q` at a time only for a few triggers: each base is a round of solves.
    if (2..=MAX_SINGLE_NEVER).contains(&never.len()) {
        bases.extend(never.iter().map(|n| vec![n.clone()]));
    }
    let mut bases = bases.into_iter();
    let mut tried: Vec<Vec<Derived>> = Vec::new();
    let mut next = 0;
    loop {
        let pool = if next < pools.len() {
            next += 1;
            pools[next - 1].clone()
        } else {
            let Some(mut pool) = bases.next() else {
                return Ok(None);
            };
            for c in races.iter().chain(&waits) {
                pool.push(c.clone());
                if !work.keepable(&pool)? {
                    pool.pop();
                }
            }
            pool
        };
        if tried.contains(&pool) {
            continue;
        }
        tried.push(pool.clone());
        // The entry forms' pool is a short cut: taken only where it wins as it stands.
        let as_is = quick && next == 1;
        if let Some(m) = work.settle(pool, &never, as_is)? {
            return Ok(Some(m));
        }
    }
}

/// The last tree a solve gave or a check kept, and the assumptions it is verified under.
struct Known {
    tree: Tree,
    size: GameSize,
    under: Vec<AssumptionPart>,
    /// [`super::exact::Solved::cost`] under [`Known::under`], when a solve of exactly
    /// them gave the tree.
    cost: Option<u64>,
    /// Whether the tree is the game's for [`Known::under`] (not one kept by a check).
    solved: bool,
}

/// A question mining asks the game, for [`Work::answers`].
#[derive(PartialEq, Eq, Hash)]
enum Question {
    /// Does the agent win the task conjuncts (by index; all when `None`)?
    Wins(Option<Vec<usize>>),
    /// Does a solve give a tree (not only a vacuous win)?
    Tree,
    /// Can the environment keep the assumptions ([`Work::keepable`])?
    Keepable,
}

/// Mining's state: the spec, the declared assumptions, the tree at hand, and the game's
/// answers so far. A tree verified under one set spares the solve of another it also
/// meets (most weakenings): the verifier is much cheaper than the game. Pools share
/// most of their drop tests and swaps, so each answer is kept, keyed by the set of
/// assumptions (in any order).
struct Work<'a> {
    spec: &'a Spec,
    declared: &'a [AssumptionPart],
    known: Option<Known>,
    /// Whether the tree at hand is worth checking against another set: one the game
    /// gave for a weakened set, not the pool's (checking that one against each
    /// weakening mostly fails, and on a symbolic game the verifier costs about what a
    /// losing solve does).
    checkable: bool,
    verify_micros: u128,
    answers: HashMap<(Question, Vec<String>), bool>,
}

impl Work<'_> {
    /// From `pool`, when the agent wins under it (with `GF l` added as needed, unless
    /// `as_is`): pruned, alternatives chosen, weakened and keepable, or `None`.
    fn settle(
        &mut self,
        pool: Vec<Derived>,
        never: &[Derived],
        as_is: bool,
    ) -> Result<Option<Mined>> {
        let (spec, declared) = (self.spec, self.declared);
        self.known = None;
        self.checkable = false;
        let Some(pool) = self.winning_pool(pool, as_is)? else {
            return Ok(None);
        };
        let (mut derived, mut dropped) = self.prune(pool, never)?;
        // A `GF l` the pool never needed may still serve in a derived one's place.
        for d in candidates::literal_waits(spec, declared) {
            if !derived.iter().chain(&dropped).any(|o| o.kind == d.kind) {
                dropped.push(d);
            }
        }
        let alternatives = self.prefer_cheaper(&mut derived, &dropped)?;
        let before = derived.clone();
        if !self.weaken_all(&mut derived)? {
            return Ok(None);
        }
        // A weaker conjunct can leave another unneeded (the agent may not win by
        // dooming the environment, so winning is not monotone in the assumptions):
        // drop tests again.
        if derived.len() > 1 && derived != before {
            let (needed, _) = self.prune(derived.clone(), &[])?;
            if needed.len() < derived.len() {
                derived = needed;
                if !self.tree_for(&derived)? {
                    return Ok(None);
                }
            }
        }
        if !self.keepable(&derived)? {
            return Ok(None);
        }
        let alternatives = alternatives
            .into_iter()
            .filter(|a| !derived.iter().any(|d| &d.formula == a))
            .collect();
        // The tree is the final set's game's, as strict mode with the set declared
        // gives it: a tree a check kept may be a stronger set's, larger than needed.
        if self.known.as_ref().is_some_and(|k| !k.solved) {
            let kept = self.known.take();
            if !self.solve(with_derived(declared, &derived))? {
                self.known = kept;
            }
        }
        let Some(known) = self.known.take() else {
            return Ok(None);
        };
        Ok(Some(Mined {
            derived,
            alternatives,
            tree: known.tree,
            solved: SolvedSize {
                size: known.size,
                verify_micros: self.verify_micros,
            },
        }))
    }

    /// The game's answer to `q` under `all`, asked once per set.
    fn ask(
        &mut self,
        q: Question,
        all: &[AssumptionPart],
        answer: impl FnOnce() -> Result<bool>,
    ) -> Result<bool> {
        let mut key: Vec<String> = all.iter().map(|a| format!("{a:?}")).collect();
        key.sort_unstable();
        key.dedup();
        let key = (q, key);
        if let Some(&a) = self.answers.get(&key) {
            return Ok(a);
        }
        let a = answer()?;
        self.answers.insert(key, a);
        Ok(a)
    }

    /// Whether the agent wins the whole task under `all`.
    fn wins(&mut self, all: &[AssumptionPart]) -> Result<bool> {
        let spec = self.spec;
        self.ask(Question::Wins(None), all, || wins_under(spec, all))
    }

    /// Whether the agent wins the task conjuncts `keep` (by index) under `all`.
    fn wins_part(&mut self, keep: &[usize], all: &[AssumptionPart]) -> Result<bool> {
        let spec = self.spec;
        self.ask(Question::Wins(Some(keep.to_vec())), all, || {
            wins_with(spec, keep, all)
        })
    }

    /// Whether the agent wins with a tree under the declared and `derived` assumptions:
    /// the tree at hand if it is theirs or, when [`Work::checkable`], verifies under
    /// them; else the game's. The tree at hand is then one verified under them.
    fn tree_for(&mut self, derived: &[Derived]) -> Result<bool> {
        let all = with_derived(self.declared, derived);
        if let Some(k) = &mut self.known {
            if k.under == all {
                return Ok(true);
            }
        }
        if let Some(k) = self.known.as_mut().filter(|_| self.checkable) {
            let started = std::time::Instant::now();
            let v = crate::verify::verify(self.spec, &k.tree, &all)?;
            self.verify_micros += started.elapsed().as_micros();
            if matches!(v, Verdict::Verified { .. }) {
                k.under = all;
                k.cost = None;
                k.solved = false;
                return Ok(true);
            }
        }
        let won = self.solve(all)?;
        self.checkable |= won;
        Ok(won)
    }

    /// Solve under `all`; a tree becomes the one at hand. A set known to give none is
    /// not solved again.
    fn solve(&mut self, all: Vec<AssumptionPart>) -> Result<bool> {
        let mut got = None;
        let (spec, micros) = (self.spec, &mut self.verify_micros);
        let mut key: Vec<String> = all.iter().map(|a| format!("{a:?}")).collect();
        key.sort_unstable();
        key.dedup();
        let key = (Question::Tree, key);
        if self.answers.get(&key) == Some(&false) {
            return Ok(false);
        }
        let solved = solve_spec(spec, &all)?;
        *micros += solved.verify_micros;
        if let Some(tree) = solved.tree {
            got = Some(Known {
                tree,
                size: solved.size,
                under: all,
                cost: solved.cost,
                solved: true,
            });
        }
        let wins_key = (Question::Wins(None), key.1.clone());
        self.answers.insert(wins_key, solved.wins);
        self.answers.insert(key, got.is_some());
        match got {
            Some(k) => {
                self.known = Some(k);
                Ok(true)
            }
            None => Ok(false),
        }
    }

    /// `pool`, with the fewest `GF l` over environment literals added that make the
    /// agent win (one, then two, then all), or `None`. Not all at once first: `GF e`
    /// with `GF !e` can leave the environment no way to keep them where the agent must
    /// stay, and the agent may not win by dooming the environment. The pool as it
    /// stands is solved for its tree (it most often wins); the others only asked.
    fn winning_pool(&mut self, pool: Vec<Derived>, as_is: bool) -> Result<Option<Vec<Derived>>> {
        let (spec, declared) = (self.spec, self.declared);
        if self.solve(with_derived(declared, &pool))?
            || self.wins(&with_derived(declared, &pool))?
        {
            return Ok(Some(pool));
        }
        if as_is {
            return Ok(None);
        }
        let lits: Vec<Derived> = candidates::literal_waits(spec, declared)
            .into_iter()
            .filter(|d| !pool.iter().any(|p| p.kind == d.kind))
            .collect();
        let mut tries: Vec<Vec<&Derived>> = lits.iter().map(|l| vec![l]).collect();
        if lits.len() <= MAX_PAIRED_LITERALS {
            for (i, a) in lits.iter().enumerate() {
                tries.extend(lits[i + 1..].iter().map(|b| vec![a, b]));
            }
        }
        tries.push(lits.iter().collect());
        for extra in tries {
            let mut all = pool.clone();
            all.extend(extra.into_iter().cloned());
            if self.wins(&with_derived(declared, &all))? {
                return Ok(Some(all));
            }
        }
        Ok(None)
    }

    /// Drop each conjunct of `pool` while the rest still wins, the strongest demands
    /// first (the `never` ones, then the other safety ones, then fairness): the kept
    /// conjuncts, and the dropped `GF b` (candidates for alternatives).
    fn prune(
        &mut self,
        pool: Vec<Derived>,
        never: &[Derived],
    ) -> Result<(Vec<Derived>, Vec<Derived>)> {
        let mut order: Vec<usize> = (0..pool.len()).collect();
        order.sort_by_key(|&i| {
            let strongest = never.iter().any(|n| n.kind == pool[i].kind);
            (!strongest, !pool[i].kind.is_safety())
        });
        let mut keep = vec![true; pool.len()];
        for i in order {
            keep[i] = false;
            let rest = kept(&pool, &keep);
            if self.part_loses(&rest, &pool[i].kind)?
                || !self.wins(&with_derived(self.declared, &rest))?
            {
                keep[i] = true;
            }
        }
        let (mut derived, mut dropped) = (Vec::new(), Vec::new());
        for (d, k) in pool.into_iter().zip(keep) {
            if k {
                derived.push(d);
            } else if matches!(d.kind, AssumptionPart::Recurrent { .. }) {
                dropped.push(d);
            }
        }
        Ok((derived, dropped))
    }

    /// For each derived `GF b`, the dropped ones that serve in its place: they are the
    /// alternatives, and where one gives the agent a cheaper start (fewer guaranteed
    /// moves to its goals), it replaces the derived one.
    fn prefer_cheaper(
        &mut self,
        derived: &mut [Derived],
        dropped: &[Derived],
    ) -> Result<Vec<String>> {
        let mut alternatives = Vec::new();
        let mut tries = 0;
        for k in 0..derived.len() {
            if !matches!(derived[k].kind, AssumptionPart::Recurrent { .. }) {
                continue;
            }
            let mut current: Option<u64> = None;
            for d in dropped {
                if tries == MAX_SWAPS {
                    return Ok(alternatives);
                }
                tries += 1;
                let mut swapped = derived.to_vec();
                swapped[k] = d.clone();
                let others: Vec<Derived> = (0..derived.len())
                    .filter(|&j| j != k)
                    .map(|j| derived[j].clone())
                    .collect();
                let all = with_derived(self.declared, &swapped);
                if self.held_loses(&others, d)? || !self.wins(&all)? {
                    continue;
                }
                let Some(cost) = start_cost(self.spec, &all)? else {
                    continue;
                };
                let now = match current {
                    Some(c) => c,
                    None => self.cost_of(derived)?.unwrap_or(u64::MAX),
                };
                if cost < now {
                    alternatives.push(derived[k].formula.clone());
                    derived[k] = d.clone();
                    current = Some(cost);
                } else {
                    alternatives.push(d.formula.clone());
                    current = Some(now);
                }
            }
        }
        Ok(alternatives)
    }

    /// [`super::exact::start_cost`] under the declared and `derived` assumptions, from
    /// the tree at hand when a solve of them gave it.
    fn cost_of(&mut self, derived: &[Derived]) -> Result<Option<u64>> {
        let all = with_derived(self.declared, derived);
        if let Some(k) = &self.known {
            if k.under == all && k.cost.is_some() {
                return Ok(k.cost);
            }
        }
        start_cost(self.spec, &all)
    }

    /// Replace each derived conjunct by a one-literal weakening while the agent still
    /// wins, until none of its weakenings does; `false` where the game wins only
    /// vacuously. The tree at hand is then one verified under the result.
    fn weaken_all(&mut self, derived: &mut [Derived]) -> Result<bool> {
        let env = crate::game::monitors::mentioned_env(&self.spec.task, self.declared);
        let spec = self.spec;
        // Each conjunct's first weakening (a race's entry form), all at once: most
        // often they all hold, and each solve is of the whole task.
        let together: Vec<Derived> = derived
            .iter()
            .map(|d| first_weakening(spec, d, &env))
            .collect();
        let changed = together
            .iter()
            .zip(derived.iter())
            .filter(|(a, b)| a.kind != b.kind)
            .count();
        if changed > 1 && self.tree_for(&together)? {
            derived.clone_from_slice(&together);
        }
        // Until a whole round weakens nothing: a weaker conjunct can let another be
        // weakened that could not be before (winning is not monotone in the
        // assumptions: the agent may not win by dooming the environment).
        let mut weakened = true;
        while weakened {
            weakened = false;
            for k in 0..derived.len() {
                'again: loop {
                    let atoms = super::weaken::atoms(&derived[k].kind, &env);
                    for w in super::weaken::weakenings(spec, &derived[k].kind, &atoms) {
                        let mut tried = derived.to_vec();
                        tried[k].kind = w;
                        if !self.tree_for(&tried)? {
                            continue;
                        }
                        derived[k].formula = candidates::formula(spec, &tried[k].kind);
                        derived[k].kind = tried[k].kind.clone();
                        weakened = derived.len() > 1;
                        continue 'again;
                    }
                    break;
                }
            }
        }
        self.tree_for(derived)
    }

    /// Whether the environment can keep `derived` with `declared`. Where the declared
    /// liveness assumptions cannot be kept against every agent on their own, that is
    /// not the derived set's doing: it is judged with the declared safety assumptions
    /// alone.
    fn keepable(&mut self, derived: &[Derived]) -> Result<bool> {
        let (spec, declared) = (self.spec, self.declared);
        let mut keeps = |all: &[AssumptionPart]| {
            self.ask(Question::Keepable, all, || keepable_under(spec, all))
        };
        if keeps(&with_derived(declared, derived))? {
            return Ok(true);
        }
        if keeps(declared)? {
            return Ok(false);
        }
        let base: Vec<AssumptionPart> =
            declared.iter().filter(|a| a.is_safety()).cloned().collect();
        if base.len() == declared.len() {
            return Ok(false);
        }
        keeps(&with_derived(&base, derived))
    }

    /// Whether the agent loses, under `declared` and `rest`, the part of the task that
    /// `dropped` bears on: the safety conjuncts and the liveness conjuncts sharing a
    /// proposition with it. A strategy for the task meets every part of it, so losing
    /// the part decides a drop test on a game much smaller than the task's (fewer
    /// monitor bits and goals). Asked only where the part leaves some liveness conjunct
    /// out and keeps one.
    fn part_loses(&mut self, rest: &[Derived], dropped: &AssumptionPart) -> Result<bool> {
        let mut props: Vec<Prop> = Vec::new();
        for f in dropped.formulas() {
            f.any_prop(&mut |p| {
                props.push(p);
                false
            });
        }
        let touches = |kind: &TaskPart| {
            kind.formulas()
                .iter()
                .any(|f| f.any_prop(&mut |p| props.contains(&p)))
        };
        let mut keep = Vec::new();
        let (mut kept, mut left) = (0, 0);
        for (i, c) in self.spec.task.iter().enumerate() {
            if c.kind.is_safety() {
                keep.push(i);
            } else if touches(&c.kind) {
                keep.push(i);
                kept += 1;
            } else {
                left += 1;
            }
        }
        if kept == 0 || left == 0 {
            return Ok(false);
        }
        Ok(!self.wins_part(&keep, &with_derived(self.declared, rest))?)
    }

    /// Whether the agent loses under the declared assumptions, `others`, and the `GF b`
    /// of `fair` held for ever (`G b`): then it loses with `GF b` too, since an
    /// environment that beats it keeping `b` for ever keeps `GF b`. A game with `G b`
    /// has no waits to find, so a `GF b` that cannot serve is most often told here,
    /// cheaply.
    fn held_loses(&mut self, others: &[Derived], fair: &Derived) -> Result<bool> {
        let AssumptionPart::Recurrent { b } = &fair.kind else {
            return Ok(false);
        };
        let mut all = with_derived(self.declared, others);
        all.push(AssumptionPart::Always { b: b.clone() });
        Ok(!self.wins(&all)?)
    }
}

/// `d` by its first one-literal weakening (for a race, its entry form), or `d`.
fn first_weakening(spec: &Spec, d: &Derived, env: &[u16]) -> Derived {
    let atoms = super::weaken::atoms(&d.kind, env);
    match super::weaken::weakenings(spec, &d.kind, &atoms)
        .into_iter()
        .next()
    {
        Some(w) => Derived {
            formula: candidates::formula(spec, &w),
            kind: w,
            ..d.clone()
        },
        None => d.clone(),
    }
}

fn kept(pool: &[Derived], keep: &[bool]) -> Vec<Derived> {
    pool.iter()
        .zip(keep)
        .filter(|(_, &k)| k)
        .map(|(d, _)| d.clone())
        .collect()
}
