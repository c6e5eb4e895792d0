//! Explanations for tasks with no solution: which conjunct fails, from where, and why.

use super::attractor::reachable;
use super::constraints::Constraints;
use super::labels::{label, label_conjuncts};
use super::plan::{goal_formula, Stuck};
use crate::error::{Error, ErrorKind, Explanation};
use crate::ltl::{AssumptionPart, TaskPart};
use crate::spec::Spec;

/// The `Unsatisfiable` error for a plan that got `stuck`.
pub fn explain(spec: &Spec, c: &Constraints, stuck: &Stuck) -> Error {
    let world = &spec.world;
    let s0 = world.initial();
    let start = world.state_name(s0);
    let allowed: Vec<bool> = (0..world.num_states() as u32)
        .map(|s| c.allowed(s))
        .collect();
    let safety_ids: Vec<usize> = (0..spec.task.len())
        .filter(|&i| {
            matches!(
                spec.task[i].kind,
                TaskPart::Safety { .. }
                    | TaskPart::ConditionalSafety { .. }
                    | TaskPart::Invariance { .. }
            )
        })
        .collect();
    let safety: Vec<&str> = safety_ids
        .iter()
        .map(|&i| spec.task[i].text.as_str())
        .collect();
    // The conjuncts that bound where the agent may go, as labels.
    let bounded_by = |err: Error| {
        let why = "the agent moves only through states allowed by this";
        label_conjuncts(err, spec, &safety_ids, why)
    };
    let through = if safety.is_empty() {
        "through any states".to_string()
    } else {
        format!("through states allowed by `{}`", safety.join("` and `"))
    };
    let mut chain = Vec::new();

    if let Some(i) = c.info(s0).forbidden_by {
        let reason = if i == usize::MAX {
            format!("no environment valuation keeps the declared assumptions in the start state {start}")
        } else {
            format!("the start state {start} violates `{}`", spec.task[i].text)
        };
        chain.push(reason.clone());
        let at = if i == usize::MAX { None } else { Some(i) };
        return unsat(spec, at, &start, reason, chain);
    }
    if *stuck == Stuck::Start {
        let reason = format!(
            "from the start state {start} the environment can force every run into a violation of `{}`",
            safety.join("` or `")
        );
        chain.push("the largest region in which the agent can stay safe forever does not contain the start".into());
        let first =
            (0..spec.task.len()).find(|&i| spec.task[i].text == *safety.first().unwrap_or(&""));
        return unsat(spec, first, &start, reason, chain);
    }

    let from_start = reachable(world, &allowed, s0);
    let goals: Vec<usize> = (0..spec.task.len())
        .filter(|&i| {
            matches!(
                spec.task[i].kind,
                TaskPart::Reach { .. }
                    | TaskPart::Recurrence { .. }
                    | TaskPart::Response { .. }
                    | TaskPart::Persistence { .. }
            )
        })
        .collect();
    for &i in &goals {
        let p = goal_formula(spec, i);
        let text = &spec.task[i].text;
        let name = p.display(&spec.symbols);
        let states: Vec<u32> = (0..world.num_states() as u32)
            .filter(|&s| p.eval(world.label(s), 0))
            .collect();
        if states.is_empty() {
            let reason = format!("no state of the world satisfies `{name}`");
            chain.push(reason.clone());
            return unsat(spec, Some(i), &start, reason, chain).with_help(format!(
                "label a state of the world so that `{name}` holds there, or drop `{text}`"
            ));
        }
        if let Some(j) = states
            .iter()
            .map(|&s| c.info(s).forbidden_by)
            .find(|_| states.iter().all(|&s| !allowed[s as usize]))
        {
            let other = j.map_or("the declared assumptions".to_string(), |j| {
                if j == usize::MAX {
                    "the declared assumptions".to_string()
                } else {
                    format!("`{}`", spec.task[j].text)
                }
            });
            let reason = format!(
                "`{text}` contradicts {other}: every state satisfying `{name}` violates it"
            );
            chain.push(format!("{} states satisfy `{name}`", states.len()));
            chain.push(format!("each of them is forbidden by {other}"));
            let mut err = unsat(spec, Some(i), &start, reason, chain)
                .with_help(format!("drop or weaken `{text}` or {other}"));
            let why = format!("every state satisfying `{name}` violates this");
            match j {
                Some(j) if j != usize::MAX => {
                    err = label(err, spec, spec.task[j].span.clone(), &why);
                }
                // The declared assumptions rule the states out: label their `G b`s.
                _ => {
                    for a in &spec.assumptions {
                        if matches!(a.kind, AssumptionPart::Always { .. }) {
                            err = label(err, spec, a.span.clone(), &why);
                        }
                    }
                }
            }
            return err;
        }
        if !states.iter().any(|&s| from_start[s as usize]) {
            let reason = format!(
                "no state satisfying `{name}` is reachable from the start {start} {through}"
            );
            chain.push(format!("{} states satisfy `{name}`", states.len()));
            chain.push(format!(
                "{} states are reachable from the start {through}, none of them satisfying `{name}`",
                from_start.iter().filter(|&&b| b).count()
            ));
            let err = unsat(spec, Some(i), &start, reason, chain).with_help(format!(
                "open a way in the world from the start to a state satisfying `{name}`, or drop `{text}`"
            ));
            return bounded_by(err);
        }
    }

    // Recurrence and response goals must reach each other again and again.
    let cyclic: Vec<usize> = goals
        .iter()
        .copied()
        .filter(|&i| {
            matches!(
                spec.task[i].kind,
                TaskPart::Recurrence { .. } | TaskPart::Response { .. }
            )
        })
        .collect();
    for &i in &cyclic {
        for &j in &cyclic {
            if i == j {
                continue;
            }
            let (pi, pj) = (goal_formula(spec, i), goal_formula(spec, j));
            let mut from_i = vec![false; world.num_states()];
            for s in 0..world.num_states() as u32 {
                if from_start[s as usize] && pi.eval(world.label(s), 0) {
                    for (t, &r) in reachable(world, &allowed, s).iter().enumerate() {
                        from_i[t] |= r;
                    }
                }
                if from_i.iter().filter(|&&b| b).count() == world.num_states() {
                    break;
                }
            }
            if !(0..world.num_states() as u32)
                .any(|s| from_i[s as usize] && pj.eval(world.label(s), 0))
            {
                let (ni, nj) = (pi.display(&spec.symbols), pj.display(&spec.symbols));
                let reason = format!(
                    "`{}` and `{}` cannot both hold: no state satisfying `{nj}` is reachable from a state satisfying `{ni}` {through}",
                    spec.task[i].text, spec.task[j].text
                );
                chain.push(format!(
                    "after visiting `{ni}` the agent must visit `{nj}` again, and back, forever"
                ));
                let err = unsat(spec, Some(j), &start, reason, chain);
                let err = label(
                    err,
                    spec,
                    spec.task[i].span.clone(),
                    "this must be met again and again too",
                );
                return bounded_by(err);
            }
        }
    }

    if *stuck == Stuck::Steady {
        if let Some(&k) = goals
            .iter()
            .find(|&&i| matches!(spec.task[i].kind, TaskPart::Persistence { .. }))
        {
            let p = goal_formula(spec, k).display(&spec.symbols);
            let others: Vec<&str> = cyclic.iter().map(|&i| spec.task[i].text.as_str()).collect();
            let reason = if others.is_empty() {
                format!(
                    "no region of states satisfying `{p}` lets the agent stay in it safely forever"
                )
            } else {
                format!(
                    "no region of states satisfying `{p}` lets the agent visit `{}` forever without leaving it",
                    others.join("` and `")
                )
            };
            chain.push(format!(
                "`{}` requires staying among `{p}` states from some point on",
                spec.task[k].text
            ));
            let err = unsat(spec, Some(k), &start, reason, chain);
            let why = format!("this must be met forever among `{p}` states");
            return bounded_by(label_conjuncts(err, spec, &cyclic, &why));
        }
        let reason = "no region lets the agent meet every recurrence and response goal again and again while staying safe".to_string();
        return unsat(spec, cyclic.first().copied(), &start, reason, chain);
    }

    let at = match stuck {
        Stuck::Reach(i) => Some(*i),
        _ => cyclic.first().copied().or(goals.first().copied()),
    };
    let what = at.map_or("the task".to_string(), |i| {
        format!("`{}`", spec.task[i].text)
    });
    let reason = format!(
        "the environment can keep the agent from meeting {what} from the start {start}, within the assumptions, even with the assumptions synthesis may derive"
    );
    chain.push("every way toward the goal needs a move the environment can disable forever".into());
    unsat(spec, at, &start, reason, chain)
}

fn unsat(
    spec: &Spec,
    conjunct: Option<usize>,
    start: &str,
    reason: String,
    chain: Vec<String>,
) -> Error {
    let text = conjunct.map_or_else(|| "the task".to_string(), |i| spec.task[i].text.clone());
    let mut err = Error::new(
        ErrorKind::Unsatisfiable,
        format!("no behavior tree satisfies `{text}`: {reason}"),
    );
    if let Some(i) = conjunct {
        err = err.at(spec.source.location(spec.task[i].span.clone()));
    }
    err.explanation = Some(Box::new(Explanation {
        conjunct: text,
        state: start.to_string(),
        reason,
        chain,
        ..Default::default()
    }));
    err
}
