//! What a task and its assumptions ask of a game, whichever game solves it: the
//! environment propositions their formulas mention and the monitor bits they need.

use std::collections::HashSet;

use super::arena::BitKind;
use crate::ltl::{AssumptionPart, BoolExpr, Conjunct, Prop, TaskPart};

/// Per conjunct: whether an earlier conjunct is the same obligation (one bit, one goal).
pub(crate) fn repeated(task: &[Conjunct<TaskPart>]) -> Vec<bool> {
    let mut seen: HashSet<(&str, Vec<&BoolExpr>)> = HashSet::new();
    task.iter()
        .map(|c| !seen.insert((c.kind.part_name(), c.kind.formulas())))
        .collect()
}

/// The monitor bits the task and the `FG(b -> X c)` assumptions need, in task order
/// then assumption order. `Offered` bits are not among them: whether a `GF b` needs one
/// depends on the environment's answers, which each game decides.
pub(crate) fn monitor_bits(
    task: &[Conjunct<TaskPart>],
    assumptions: &[AssumptionPart],
) -> Vec<BitKind> {
    let repeated = repeated(task);
    let mut bits = Vec::new();
    for (i, c) in task.iter().enumerate() {
        if repeated[i] {
            continue;
        }
        let kind = match &c.kind {
            TaskPart::Reach { .. } => Some(BitKind::Done(i)),
            TaskPart::Response { .. } => Some(BitKind::Pending(i)),
            TaskPart::Recurrence { q, .. } | TaskPart::Persistence { q, .. }
                if *q != BoolExpr::Const(true) =>
            {
                Some(BitKind::Triggered(i))
            }
            TaskPart::Invariance { .. } => Some(BitKind::Triggered(i)),
            _ => None,
        };
        bits.extend(kind);
    }
    for (j, a) in assumptions.iter().enumerate() {
        if matches!(a, AssumptionPart::EventualTransition { .. }) {
            bits.push(BitKind::Broke(j));
        }
    }
    bits
}

/// The environment propositions the formulas of `task` and `assumptions` mention,
/// ascending.
pub(crate) fn mentioned_env(
    task: &[Conjunct<TaskPart>],
    assumptions: &[AssumptionPart],
) -> Vec<u16> {
    let mut props = Vec::new();
    let mut note = |e: &BoolExpr| {
        e.any_prop(&mut |p| {
            if let Prop::Env(i) = p {
                props.push(i);
            }
            false
        });
    };
    for f in task.iter().flat_map(|c| c.kind.formulas()) {
        note(f);
    }
    for f in assumptions.iter().flat_map(|a| a.formulas()) {
        note(f);
    }
    props.sort_unstable();
    props.dedup();
    props
}
