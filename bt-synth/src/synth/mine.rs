//! Derive mode: the environment assumptions to add when the declared ones do not let the
//! agent win, found on the exact game (after Chatterjee, Henzinger and Jobstmann,
//! CONCUR 2008: safety first, then fairness, each pruned to what is needed).
//!
//! Candidates come in the fragment's assumption forms: the race assumptions and `GF b`
//! the planner proposes, plus `GF l` for every literal of a relevant environment
//! proposition. The game decides: a set is kept only if the agent wins under it, every
//! conjunct is needed (dropping it loses), and the environment can keep the whole set
//! whatever the agent does ([`crate::game::keep`]).

use super::exact::{keepable_under, winning, wins_under, wins_with, Won};
use super::{every_race_assumption, heuristic, with_derived, Derived};
use crate::error::{ErrorKind, Result};
use crate::ltl::{AssumptionPart, BoolExpr, Prop, TaskPart};
use crate::spec::Spec;

/// What derive mode found: the assumptions to add and the alternatives.
pub struct Mined {
    /// Each needed, and keepable together with the declared ones.
    pub derived: Vec<Derived>,
    /// Other conjuncts that would have served instead.
    pub alternatives: Vec<String>,
    /// The game solved under the declared and the derived assumptions.
    pub solution: Won,
}

/// The assumptions to add to `declared` so that the agent wins, or `None`.
pub fn mine(spec: &Spec, declared: &[AssumptionPart]) -> Result<Option<Mined>> {
    let proposed = heuristic(spec);
    // Beyond what the planner's analysis takes, every race's assumption is a candidate.
    let beyond = matches!(&proposed, Err(e) if matches!(e.kind, ErrorKind::NotImplemented | ErrorKind::Limit));
    let proposed = proposed.ok();
    let mut pool: Vec<Derived> = match &proposed {
        Some(h) => h.derived.clone(),
        None if beyond => every_race_assumption(spec),
        None => Vec::new(),
    };
    let alternatives = proposed
        .as_ref()
        .map(|h| h.alternatives.clone())
        .unwrap_or_default();
    let mut solution = winning_under(spec, declared, &pool)?;
    if solution.is_none() {
        for d in literal_fairness(spec, declared)? {
            if !pool.iter().any(|p| p.kind == d.kind) {
                pool.push(d);
            }
        }
        solution = winning_under(spec, declared, &pool)?;
    }
    let Some(mut solution) = solution else {
        return Ok(None);
    };
    // Safety assumptions are the stronger demands: try dropping them first, then
    // fairness, each while the agent still wins. A drop test asks only who wins; the
    // strategy is solved for once, for the set that remains.
    let mut order: Vec<usize> = (0..pool.len()).collect();
    order.sort_by_key(|&i| !is_safety(&pool[i].kind));
    let mut keep = vec![true; pool.len()];
    let mut dropped = false;
    for i in order {
        keep[i] = false;
        let rest: Vec<Derived> = pool
            .iter()
            .zip(&keep)
            .filter(|(_, &k)| k)
            .map(|(d, _)| d.clone())
            .collect();
        if part_loses(spec, declared, &rest, &pool[i].kind)? {
            keep[i] = true;
            continue;
        }
        if wins_under(spec, &with_derived(declared, &rest))? {
            dropped = true;
        } else {
            keep[i] = true;
        }
    }
    let derived: Vec<Derived> = pool
        .into_iter()
        .zip(&keep)
        .filter(|(_, &k)| k)
        .map(|(d, _)| d)
        .collect();
    if dropped {
        // The set the last successful drop test won under.
        solution = winning_under(spec, declared, &derived)?.ok_or_else(|| {
            super::internal(
                spec,
                "the derived assumptions won the drop test but not the game",
            )
        })?;
    }
    let all = with_derived(declared, &derived);
    // The derived set must be keepable with the declared assumptions. Where the declared
    // liveness assumptions cannot be kept against every agent on their own, that is not
    // the derived set's doing: it is judged with the declared safety assumptions alone.
    if !keepable_under(spec, &all)? {
        let base: Vec<AssumptionPart> = if keepable_under(spec, declared)? {
            declared.to_vec()
        } else {
            declared.iter().filter(|a| is_safety(a)).cloned().collect()
        };
        if base.len() == declared.len() {
            return Ok(None);
        }
        let with = with_derived(&base, &derived);
        if !keepable_under(spec, &with)? {
            return Ok(None);
        }
    }
    let alternatives = if derived.is_empty() {
        Vec::new()
    } else {
        alternatives
            .into_iter()
            .filter(|a| !derived.iter().any(|d| &d.formula == a))
            .collect()
    };
    Ok(Some(Mined {
        derived,
        alternatives,
        solution,
    }))
}

fn is_safety(kind: &AssumptionPart) -> bool {
    matches!(
        kind,
        AssumptionPart::Always { .. } | AssumptionPart::Transition { .. }
    )
}

/// The solved game under `declared` and `extra`, when the agent wins it.
fn winning_under(
    spec: &Spec,
    declared: &[AssumptionPart],
    extra: &[Derived],
) -> Result<Option<Won>> {
    winning(spec, &with_derived(declared, extra))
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
        if super::core::is_safety(&c.kind) {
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

/// `GF e` and `GF !e` for every environment proposition the formulas mention.
fn literal_fairness(spec: &Spec, declared: &[AssumptionPart]) -> Result<Vec<Derived>> {
    let mut out = Vec::new();
    for i in crate::game::monitors::mentioned_env(&spec.task, declared) {
        for positive in [false, true] {
            let lit = BoolExpr::Prop(Prop::Env(i));
            let b = if positive { lit } else { lit.not() };
            out.push(Derived {
                formula: format!("GF {}", b.display(&spec.symbols)),
                reason: "the agent may have to wait for it before it can move on toward a goal"
                    .to_string(),
                kind: AssumptionPart::Recurrent { b },
            });
        }
    }
    Ok(out)
}
