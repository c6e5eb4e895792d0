//! The secondary labels and the help of a no-solution error: the conjuncts and
//! assumptions that block, and, where a game solve can tell, what would make the task
//! solvable.

use std::ops::Range;

use super::exact::wins_with;
use super::mine;
use crate::error::{Error, Result};
use crate::ltl::AssumptionPart;
use crate::spec::Spec;

/// Above this many conjuncts in the smallest unsolvable set, the help does not try
/// dropping each (one game solve per conjunct, on the failure path only).
const MAX_HELP_SOLVES: usize = 8;

/// Above this many declared assumptions, the help does not try derive mode without each
/// (a whole mining run per assumption, on the failure path only).
const MAX_HELP_MINES: usize = 3;

/// `err` with a label at `span` of `spec`, unless the error already points there.
pub(super) fn label(mut err: Error, spec: &Spec, span: Range<usize>, message: &str) -> Error {
    let at = spec.source.location(span);
    let taken = err.location.as_deref() == Some(&at) || err.labels.iter().any(|l| l.location == at);
    if !taken {
        err = err.with_label(at, message);
    }
    err
}

/// `err` with a label at each of the task conjuncts `ids`.
pub(super) fn label_conjuncts(mut err: Error, spec: &Spec, ids: &[usize], message: &str) -> Error {
    for &i in ids {
        err = label(err, spec, spec.task[i].span.clone(), message);
    }
    err
}

/// `err` with the labels of `core` (the smallest unsolvable set of task conjuncts), of
/// the declared assumptions that cannot be kept when `core` is empty, of `mode` in
/// strict mode, and a help line naming a conjunct without which the task is solvable.
pub(super) fn blockers(
    mut err: Error,
    spec: &Spec,
    declared: &[AssumptionPart],
    core: &[usize],
    strict: bool,
) -> Result<Error> {
    err = label_conjuncts(
        err,
        spec,
        core,
        "in the smallest set of conjuncts with no solution",
    );
    // `declared` is the spec's own list, in its order, for the labels to point into.
    if core.is_empty() && declared.len() == spec.assumptions.len() {
        let blocking = unkeepable(spec, declared)?;
        let parts: Vec<AssumptionPart> = blocking.iter().map(|&j| declared[j].clone()).collect();
        let message = match (super::core::no_start_valuation(spec, &parts), blocking.len()) {
            (true, 1) => "no valuation at the start keeps this",
            (true, _) => "no valuation at the start keeps this and the other labelled assumptions",
            (false, 1) => "under this the agent cannot win even with no task conjunct",
            (false, _) => {
                "under this and the other labelled assumptions the agent cannot win even with no task conjunct"
            }
        };
        for j in blocking {
            err = label(err, spec, spec.assumptions[j].span.clone(), message);
        }
    }
    if !strict && !core.is_empty() {
        err = against_declared(err, spec, declared)?;
    }
    if strict {
        if let Some(span) = spec.mode_span.clone() {
            err = label(err, spec, span, "strict mode derives no assumption");
        }
    }
    if err.help.is_none() && !core.is_empty() && core.len() <= MAX_HELP_SOLVES {
        // The conjunct the error names first, then goals before safety conjuncts: a
        // `G !obstacle` is rarely the one to give up.
        let named = err.location.as_deref();
        let mut order = core.to_vec();
        order.sort_by_key(|&i| {
            let at = spec.source.location(spec.task[i].span.clone());
            (named != Some(&at), spec.task[i].kind.is_safety())
        });
        for i in order {
            let rest: Vec<usize> = (0..spec.task.len()).filter(|&j| j != i).collect();
            if wins_with(spec, &rest, declared)? {
                err = err.with_help(format!(
                    "without `{}` the task has a solution",
                    spec.task[i].text
                ));
                break;
            }
        }
    }
    Ok(err)
}

/// `err` with a label at the first declared assumption without which derive mode finds
/// a solution (a derived assumption may not contradict a declared one), and a help line
/// with what it would then assume. Removing an assumption only helps derive mode, so
/// strict mode never asks.
fn against_declared(mut err: Error, spec: &Spec, declared: &[AssumptionPart]) -> Result<Error> {
    if declared.len() != spec.assumptions.len() || declared.len() > MAX_HELP_MINES {
        return Ok(err);
    }
    for j in 0..declared.len() {
        let mut without = spec.clone();
        let dropped = without.assumptions.remove(j);
        let rest: Vec<AssumptionPart> =
            without.assumptions.iter().map(|a| a.kind.clone()).collect();
        let Some(m) = mine::mine(&without, &rest)? else {
            continue;
        };
        let message = "what the task needs from the environment contradicts this";
        err = label(err, spec, dropped.span.clone(), message);
        if err.help.is_none() {
            let add: Vec<&str> = m.derived.iter().map(|d| d.formula.as_str()).collect();
            let then = if add.is_empty() {
                String::new()
            } else {
                format!(" (it would assume: {})", add.join(" & "))
            };
            err = err.with_help(format!(
                "without the declared `{}` derive mode finds a solution{then}",
                dropped.text
            ));
        }
        break;
    }
    Ok(err)
}

/// A smallest set of the declared assumptions under which the agent cannot win even
/// with no task conjunct (each dropped while the rest still lose), as indices into
/// `declared`.
fn unkeepable(spec: &Spec, declared: &[AssumptionPart]) -> Result<Vec<usize>> {
    let mut keep: Vec<usize> = (0..declared.len()).collect();
    for i in 0..declared.len() {
        let rest: Vec<usize> = keep.iter().copied().filter(|&j| j != i).collect();
        let parts: Vec<AssumptionPart> = rest.iter().map(|&j| declared[j].clone()).collect();
        if !wins_with(spec, &[], &parts)? {
            keep = rest;
        }
    }
    Ok(keep)
}
