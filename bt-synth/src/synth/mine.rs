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
    // `G !q` only where the races' forms and fairness do not serve: it is the strongest
    // demand, and kept, it would spare a weaker `GF b`. Candidates may contradict one
    // another (the triggers' `G !q` in particular), and the agent may not win by dooming
    // the environment: where those pools lose, or give no keepable set, pools are built
    // from each choice of the `G !q` (all, none, one), adding the others only while
    // the environment can still keep the pool.
    let mut pools: Vec<Vec<Derived>> = vec![races.iter().chain(&waits).cloned().collect()];
    if !never.is_empty() {
        pools.push(races.iter().chain(&never).chain(&waits).cloned().collect());
    }
    let mut bases: Vec<Vec<Derived>> = vec![never.clone(), Vec::new()];
    // One `G !q` at a time only for a few triggers: each base is a round of solves.
    if (2..=MAX_SINGLE_NEVER).contains(&never.len()) {
        bases.extend(never.iter().map(|n| vec![n.clone()]));
    }
    let mut consistent = bases.into_iter().map(|mut pool| {
        for c in races.iter().chain(&waits) {
            pool.push(c.clone());
            if !keepable(spec, declared, &pool)? {
                pool.pop();
            }
        }
        Ok(pool)
    });
    let mut tried: Vec<Vec<Derived>> = Vec::new();
    let mut next = 0;
    loop {
        let pool = if next < pools.len() {
            next += 1;
            pools[next - 1].clone()
        } else {
            match consistent.next() {
                Some(pool) => pool?,
                None => return Ok(None),
            }
        };
        if tried.contains(&pool) {
            continue;
        }
        tried.push(pool.clone());
        if let Some(m) = settle(spec, declared, pool, &never)? {
            return Ok(Some(m));
        }
    }
}

/// From `pool`, when the agent wins under it (with `GF l` added as needed): pruned,
/// alternatives chosen, weakened and keepable, or `None`.
fn settle(
    spec: &Spec,
    declared: &[AssumptionPart],
    pool: Vec<Derived>,
    never: &[Derived],
) -> Result<Option<Mined>> {
    let Some(pool) = winning_pool(spec, declared, pool)? else {
        return Ok(None);
    };
    let (mut derived, mut dropped) = prune(spec, declared, pool, never)?;
    // A `GF l` the pool never needed may still serve in a derived one's place.
    for d in candidates::literal_waits(spec, declared) {
        if !derived.iter().chain(&dropped).any(|o| o.kind == d.kind) {
            dropped.push(d);
        }
    }
    let alternatives = prefer_cheaper(spec, declared, &mut derived, &dropped)?;
    let Some((mut tree, mut solved)) = weaken_all(spec, declared, &mut derived)? else {
        return Ok(None);
    };
    // A weaker conjunct can leave another unneeded (the agent may not win by dooming
    // the environment, so winning is not monotone in the assumptions): drop tests again.
    if derived.len() > 1 {
        let (needed, _) = prune(spec, declared, derived.clone(), &[])?;
        if needed.len() < derived.len() {
            derived = needed;
            let again = solve_spec(spec, &with_derived(declared, &derived))?;
            let Some(t) = again.tree else {
                return Ok(None);
            };
            tree = t;
            solved.size = again.size;
            solved.verify_micros += again.verify_micros;
        }
    }
    if !keepable(spec, declared, &derived)? {
        return Ok(None);
    }
    let alternatives = alternatives
        .into_iter()
        .filter(|a| !derived.iter().any(|d| &d.formula == a))
        .collect();
    Ok(Some(Mined {
        derived,
        alternatives,
        tree,
        solved,
    }))
}

/// `pool`, with the fewest `GF l` over environment literals added that make the agent
/// win (one, then two, then all), or `None`. Not all at once first: `GF e` with `GF !e`
/// can leave the environment no way to keep them where the agent must stay, and the
/// agent may not win by dooming the environment.
fn winning_pool(
    spec: &Spec,
    declared: &[AssumptionPart],
    pool: Vec<Derived>,
) -> Result<Option<Vec<Derived>>> {
    let wins = |extra: &[&Derived]| -> Result<Option<Vec<Derived>>> {
        let mut all = pool.clone();
        all.extend(extra.iter().map(|&d| d.clone()));
        Ok(wins_under(spec, &with_derived(declared, &all))?.then_some(all))
    };
    if let Some(all) = wins(&[])? {
        return Ok(Some(all));
    }
    let lits: Vec<Derived> = candidates::literal_waits(spec, declared)
        .into_iter()
        .filter(|d| !pool.iter().any(|p| p.kind == d.kind))
        .collect();
    for l in &lits {
        if let Some(all) = wins(&[l])? {
            return Ok(Some(all));
        }
    }
    if lits.len() <= MAX_PAIRED_LITERALS {
        for (i, a) in lits.iter().enumerate() {
            for b in &lits[i + 1..] {
                if let Some(all) = wins(&[a, b])? {
                    return Ok(Some(all));
                }
            }
        }
    }
    let every: Vec<&Derived> = lits.iter().collect();
    wins(&every)
}

/// Drop each conjunct of `pool` while the rest still wins, the strongest demands first
/// (the `never` ones, then the other safety ones, then fairness): the kept conjuncts,
/// and the dropped `GF b` (candidates for alternatives).
fn prune(
    spec: &Spec,
    declared: &[AssumptionPart],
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
        if part_loses(spec, declared, &rest, &pool[i].kind)?
            || !wins_under(spec, &with_derived(declared, &rest))?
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

fn kept(pool: &[Derived], keep: &[bool]) -> Vec<Derived> {
    pool.iter()
        .zip(keep)
        .filter(|(_, &k)| k)
        .map(|(d, _)| d.clone())
        .collect()
}

/// For each derived `GF b`, the dropped ones that serve in its place: they are the
/// alternatives, and where one gives the agent a cheaper start (fewer guaranteed moves
/// to its goals), it replaces the derived one.
fn prefer_cheaper(
    spec: &Spec,
    declared: &[AssumptionPart],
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
            let Some(cost) = start_cost(spec, &with_derived(declared, &swapped))? else {
                continue;
            };
            let now = match current {
                Some(c) => c,
                None => start_cost(spec, &with_derived(declared, derived))?.unwrap_or(u64::MAX),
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

/// Replace each derived conjunct by a one-literal weakening while the agent still wins,
/// until none of its weakenings does; and the tree for the result, verified under it
/// (`None` where the game wins only vacuously). A weakening the current tree meets is
/// taken without a solve; only where it does not does the game decide.
fn weaken_all(
    spec: &Spec,
    declared: &[AssumptionPart],
    derived: &mut [Derived],
) -> Result<Option<(Tree, SolvedSize)>> {
    let env = crate::game::monitors::mentioned_env(&spec.task, declared);
    let mut verify_micros = 0;
    let first = |d: &Derived| {
        let atoms = super::weaken::atoms(&d.kind, &env);
        super::weaken::weakenings(spec, &d.kind, &atoms)
            .into_iter()
            .next()
    };
    // Each conjunct's first weakening (a race's entry form), all in one solve: most
    // often they all hold, and each solve is of the whole task.
    let mut current: Option<(Tree, GameSize)> = None;
    let together: Vec<Derived> = derived
        .iter()
        .map(|d| match first(d) {
            Some(w) => Derived {
                formula: candidates::formula(spec, &w),
                kind: w,
                ..d.clone()
            },
            None => d.clone(),
        })
        .collect();
    if together
        .iter()
        .zip(derived.iter())
        .filter(|(a, b)| a.kind != b.kind)
        .count()
        > 1
    {
        let solved = solve_spec(spec, &with_derived(declared, &together))?;
        verify_micros += solved.verify_micros;
        if let Some(tree) = solved.tree {
            derived.clone_from_slice(&together);
            current = Some((tree, solved.size));
        }
    }
    for k in 0..derived.len() {
        'again: loop {
            let atoms = super::weaken::atoms(&derived[k].kind, &env);
            for w in super::weaken::weakenings(spec, &derived[k].kind, &atoms) {
                let mut tried = derived.to_vec();
                tried[k].kind = w;
                let all = with_derived(declared, &tried);
                // The current tree, if it meets the weaker set, spares a solve.
                let met = match &current {
                    Some((tree, _)) => {
                        let started = std::time::Instant::now();
                        let v = crate::verify::verify(spec, tree, &all)?;
                        verify_micros += started.elapsed().as_micros();
                        matches!(v, Verdict::Verified { .. })
                    }
                    None => false,
                };
                if !met {
                    let solved = solve_spec(spec, &all)?;
                    verify_micros += solved.verify_micros;
                    let Some(tree) = solved.tree else { continue };
                    current = Some((tree, solved.size));
                }
                derived[k].formula = candidates::formula(spec, &tried[k].kind);
                derived[k].kind = tried[k].kind.clone();
                continue 'again;
            }
            break;
        }
    }
    let (tree, size) = match current {
        Some(c) => c,
        None => {
            let solved = solve_spec(spec, &with_derived(declared, derived))?;
            verify_micros += solved.verify_micros;
            let Some(tree) = solved.tree else {
                return Ok(None);
            };
            (tree, solved.size)
        }
    };
    Ok(Some((
        tree,
        SolvedSize {
            size,
            verify_micros,
        },
    )))
}

/// Whether the environment can keep `derived` with `declared`. Where the declared
/// liveness assumptions cannot be kept against every agent on their own, that is not
/// the derived set's doing: it is judged with the declared safety assumptions alone.
fn keepable(spec: &Spec, declared: &[AssumptionPart], derived: &[Derived]) -> Result<bool> {
    if keepable_under(spec, &with_derived(declared, derived))? {
        return Ok(true);
    }
    if keepable_under(spec, declared)? {
        return Ok(false);
    }
    let base: Vec<AssumptionPart> = declared.iter().filter(|a| a.is_safety()).cloned().collect();
    if base.len() == declared.len() {
        return Ok(false);
    }
    keepable_under(spec, &with_derived(&base, derived))
}

/// Whether the agent loses, under `declared` and `rest`, the part of the task that
/// `dropped` bears on: the safety conjuncts and the liveness conjuncts sharing a
/// proposition with it. A strategy for the task meets every part of it, so losing the
/// part decides a drop test on a game much smaller than the task's (fewer monitor
/// bits and goals). Asked only where the part leaves some liveness conjunct out and
/// keeps one.
fn part_loses(
    spec: &Spec,
    declared: &[AssumptionPart],
    rest: &[Derived],
    dropped: &AssumptionPart,
) -> Result<bool> {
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
    for (i, c) in spec.task.iter().enumerate() {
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
    Ok(!wins_with(spec, &keep, &with_derived(declared, rest))?)
}
