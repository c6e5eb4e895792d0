//! Explanations from the game: the smallest set of task conjuncts that still has no
//! solution (conjuncts dropped one at a time while it stays unsolvable), the state the
//! environment wins from, and what derive mode would add.

use super::exact::wins_with;
use super::{heuristic, mine};
use crate::error::{Error, ErrorKind, Explanation, Result};
use crate::ltl::{AssumptionPart, TaskPart};
use crate::spec::{Mode, Spec};

/// The `Unsatisfiable` error for `spec`, whose game under `declared` the agent loses.
/// `strict`: no assumption may be derived (the error then says which would help).
pub fn no_solution(spec: &Spec, declared: &[AssumptionPart], strict: bool) -> Result<Error> {
    let core = minimal_core(spec, declared)?;
    let names: Vec<String> = core
        .iter()
        .map(|&i| format!("`{}`", spec.task[i].text))
        .collect();
    let core_line = if core.is_empty() {
        "the declared assumptions cannot be kept from the start: no initial valuation satisfies them"
            .to_string()
    } else {
        format!(
            "the smallest set of task conjuncts that still has no solution: {}",
            names.join(", ")
        )
    };
    let planner = heuristic(spec);
    let mut err = match planner {
        // The planner's reasons say why in the world's terms; the game confirms them.
        Err(e) if e.kind == ErrorKind::Unsatisfiable && !strict => e,
        _ => own_error(spec, &core, strict),
    };
    let explanation = err.explanation.get_or_insert_with(|| {
        Box::new(Explanation {
            conjunct: "the task".to_string(),
            state: spec.world.state_name(spec.world.initial()),
            reason: String::new(),
            chain: Vec::new(),
        })
    });
    explanation.chain.push(core_line);
    if strict {
        let mut derive = spec.clone();
        derive.mode = Mode::Derive;
        if let Some(m) = mine::mine(&derive, declared)? {
            let add: Vec<&str> = m.derived.iter().map(|d| d.formula.as_str()).collect();
            let line = if add.is_empty() {
                "derive mode finds no assumption to add".to_string()
            } else {
                format!("derive mode would assume: {}", add.join(" & "))
            };
            explanation.chain.push(line.clone());
            err = err.with_help(format!(
                "declare the missing assumption, or use mode = \"derive\" ({line})"
            ));
        }
    }
    Ok(err)
}

/// The conjuncts of a smallest unsolvable subset, in task order: each dropped while the
/// rest still has no solution, liveness conjuncts tried before safety ones.
fn minimal_core(spec: &Spec, declared: &[AssumptionPart]) -> Result<Vec<usize>> {
    let mut keep: Vec<usize> = (0..spec.task.len()).collect();
    let mut order: Vec<usize> = keep.clone();
    order.sort_by_key(|&i| is_safety(&spec.task[i].kind));
    for i in order {
        let rest: Vec<usize> = keep.iter().copied().filter(|&j| j != i).collect();
        if !wins_with(spec, &rest, declared)? {
            keep = rest;
        }
    }
    Ok(keep)
}

fn is_safety(kind: &TaskPart) -> bool {
    matches!(
        kind,
        TaskPart::Safety { .. }
            | TaskPart::ConditionalSafety { .. }
            | TaskPart::NextResponse { .. }
            | TaskPart::Invariance { .. }
    )
}

fn own_error(spec: &Spec, core: &[usize], strict: bool) -> Error {
    let start = spec.world.state_name(spec.world.initial());
    // Name the goal the environment keeps the agent from, else the safety conjunct.
    let named = core
        .iter()
        .copied()
        .find(|&i| !is_safety(&spec.task[i].kind))
        .or(core.first().copied());
    let text = named.map_or_else(|| "the task".to_string(), |i| spec.task[i].text.clone());
    let under = if strict {
        "under the declared assumptions alone"
    } else {
        "even with the assumptions synthesis may derive"
    };
    let reason = if core.is_empty() {
        format!(
            "no environment valuation keeps the declared assumptions in the start state {start}"
        )
    } else if core.len() == 1 {
        format!("the environment can keep the agent from meeting `{text}` from the start {start}, {under}")
    } else {
        let others: Vec<&str> = core
            .iter()
            .filter(|&&i| Some(i) != named)
            .map(|&i| spec.task[i].text.as_str())
            .collect();
        format!(
            "the environment can keep the agent from meeting `{text}` together with `{}` from the start {start}, {under}",
            others.join("` and `")
        )
    };
    let mut err = Error::new(
        ErrorKind::Unsatisfiable,
        format!("no behavior tree satisfies `{text}`: {reason}"),
    );
    if let Some(i) = named {
        err = err.at(spec.source.location(spec.task[i].span.clone()));
    } else {
        err = err.at(spec.source.location(spec.task_span.clone()));
    }
    err.explanation = Some(Box::new(Explanation {
        conjunct: text,
        state: start,
        reason,
        chain: Vec::new(),
    }));
    err
}
