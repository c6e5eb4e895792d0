//! Explanations from the game: the smallest set of task conjuncts that still has no
//! solution (conjuncts dropped one at a time while it stays unsolvable), why in the
//! world's terms where the world alone decides it, the environment's counter-play, and
//! what derive mode would add. Every fact a message states is computed here, on the
//! game or the world.

use super::exact::wins_with;
use super::{labels, mine};
use std::collections::HashMap;

use crate::error::{Error, ErrorKind, Explanation, PlayStep, Result};
use crate::game::{arena::Arena, solve::winning_region};
use crate::ltl::Prop;
use crate::ltl::{AssumptionPart, BoolExpr, TaskPart};
use crate::spec::{Mode, Spec};
use crate::tree::{Machine, Memory, Tree};

/// The `Unsatisfiable` error for `spec`, whose game under `declared` the agent loses.
/// `strict`: no assumption may be derived (the error then says which would help).
pub(super) fn no_solution(spec: &Spec, declared: &[AssumptionPart], strict: bool) -> Result<Error> {
    let core = minimal_core(spec, declared)?;
    let names: Vec<String> = core
        .iter()
        .map(|&i| format!("`{}`", spec.task[i].text))
        .collect();
    let core_line = if core.is_empty() {
        "the declared assumptions alone leave the agent without a winning strategy, whatever the task"
            .to_string()
    } else {
        format!(
            "the smallest set of task conjuncts that still has no solution: {}",
            names.join(", ")
        )
    };
    let mut err = own_error(spec, declared, &core, strict);
    let explanation = err.explanation.get_or_insert_with(|| {
        Box::new(Explanation {
            conjunct: "the task".to_string(),
            state: spec.world.state_name(spec.world.initial()),
            reason: String::new(),
            chain: Vec::new(),
            ..Default::default()
        })
    });
    explanation.chain.push(core_line);
    // In strict mode, what derive mode would add, and its tree: the play below shows
    // that tree facing an environment that does not keep the added assumptions.
    let mut guide: Option<Tree> = None;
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
            guide = Some(m.tree);
        }
    }
    // The play shows derive mode's tree facing an environment that does not keep the
    // assumptions it needs; without such a tree a play would only show the agent stuck.
    let play = match &guide {
        Some(tree) => counter_play(spec, declared, tree, &core)?,
        None => None,
    };
    if let Some(play) = play {
        let lines: Vec<String> = play
            .iter()
            .map(|p| {
                format!(
                    "{}t={} {} env {{{}}} -> {}",
                    if p.cycle { "(cycle) " } else { "" },
                    p.tick,
                    p.state,
                    p.env.join(","),
                    p.action
                )
            })
            .collect();
        let prefix: Vec<u32> = play
            .iter()
            .filter(|p| !p.cycle)
            .map(|p| p.state_index)
            .collect();
        let cycle: Vec<u32> = play
            .iter()
            .filter(|p| p.cycle)
            .map(|p| p.state_index)
            .collect();
        let mark = play.iter().find(|p| p.violation).map(|p| p.state_index);
        err.notes.push(format!(
            "a play of derive mode's tree against the environment's counter-strategy for the smallest set above (it answers so that the agent never meets it): {}",
            lines.join("; ")
        ));
        let map = crate::world::draw_path(&spec.world, &prefix, &cycle, mark);
        if !map.is_empty() {
            err.notes.push(format!(
                "map (* prefix, o cycle, X violation):\n{}",
                map.trim_end()
            ));
        }
        if let Some(e) = err.explanation.as_mut() {
            e.counter_play = play;
        }
    }
    labels::blockers(err, spec, declared, &core, strict)
}

/// The conjuncts of a smallest unsolvable subset, in task order: each dropped while the
/// rest still has no solution, liveness conjuncts tried before safety ones.
fn minimal_core(spec: &Spec, declared: &[AssumptionPart]) -> Result<Vec<usize>> {
    let mut keep: Vec<usize> = (0..spec.task.len()).collect();
    let mut order: Vec<usize> = keep.clone();
    order.sort_by_key(|&i| spec.task[i].kind.is_safety());
    for i in order {
        let rest: Vec<usize> = keep.iter().copied().filter(|&j| j != i).collect();
        if !wins_with(spec, &rest, declared)? {
            keep = rest;
        }
    }
    Ok(keep)
}

/// The error for the smallest unsolvable set `core`: the goal it names, and why, in the
/// world's terms where they decide it (no goal state reachable through the states the
/// safety conjuncts allow; no run of the world at all, where the environment has no
/// say), else the game's (the environment can keep the agent from it).
fn own_error(spec: &Spec, declared: &[AssumptionPart], core: &[usize], strict: bool) -> Error {
    let world = &spec.world;
    let start = world.state_name(world.initial());
    // Name the goal the environment keeps the agent from, else the safety conjunct.
    let named = core
        .iter()
        .copied()
        .find(|&i| !spec.task[i].kind.is_safety())
        .or(core.first().copied());
    let text = named.map_or_else(|| "the task".to_string(), |i| spec.task[i].text.clone());
    let with_others = {
        let others: Vec<&str> = core
            .iter()
            .filter(|&&i| Some(i) != named)
            .map(|&i| spec.task[i].text.as_str())
            .collect();
        if others.is_empty() {
            format!("`{text}`")
        } else {
            format!("`{text}` together with `{}`", others.join("` and `"))
        }
    };
    let env_has_say = !crate::game::monitors::mentioned_env(&spec.task, declared).is_empty();
    let under = if declared.is_empty() {
        ""
    } else if strict {
        ", under the declared assumptions alone"
    } else {
        ", even with the assumptions derive mode may add"
    };
    let mut chain = Vec::new();
    let mut fence = None;
    let mut bounds: Vec<usize> = Vec::new();
    let fenced = Fenced::new(spec, core);
    let s0_label = world.label(world.initial());
    let violated_at_start = core
        .iter()
        .copied()
        .find(|&i| matches!(&spec.task[i].kind, TaskPart::Safety { p } if !p.eval(s0_label, 0)));
    let reason = if let Some(i) = violated_at_start {
        format!("the start state {start} violates `{}`", spec.task[i].text)
    } else if core.is_empty() && no_start_valuation(spec, declared) {
        format!("no environment valuation satisfies the declared assumptions in the start state {start}")
    } else if core.is_empty() {
        format!("under the declared assumptions the agent cannot win from the start {start} even with no task conjunct")
    } else if let Some((j, why)) = named.and_then(|i| contradicted_goal(spec, core, i)) {
        chain.push(why.clone());
        fence = Some(j);
        why
    } else if let Some(why) = named.and_then(|i| unreachable_goal(spec, &fenced, i)) {
        chain.push(why.clone());
        bounds = fenced.ids();
        why
    } else if let Some(why) = apart_goals(spec, core, &fenced) {
        chain.push(why.clone());
        why
    } else if !env_has_say {
        format!("no run of the world from the start {start} meets {with_others}")
    } else {
        format!("the environment can keep the agent from meeting {with_others} from the start {start}{under}")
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
    for &j in &bounds {
        let what = "the agent moves only through states allowed by this";
        err = labels::label(err, spec, spec.task[j].span.clone(), what);
    }
    if let Some(j) = fence {
        let what = format!(
            "every state satisfying `{}` violates this",
            goal_text(spec, named)
        );
        err = labels::label(err, spec, spec.task[j].span.clone(), &what);
    }
    err.explanation = Some(Box::new(Explanation {
        conjunct: text,
        state: start,
        reason,
        chain,
        ..Default::default()
    }));
    err
}

/// Whether no valuation of the environment propositions the assumptions name satisfies
/// every declared `G b` at the start (`false` when there are too many to enumerate).
pub(super) fn no_start_valuation(spec: &Spec, declared: &[AssumptionPart]) -> bool {
    let env = crate::game::monitors::mentioned_env(&[], declared);
    if env.len() > 16 {
        return false;
    }
    let label = spec.world.label(spec.world.initial());
    !(0u64..1 << env.len()).any(|v| {
        let e = crate::game::envspace::valuation_of(&env, v);
        declared.iter().all(|a| match a {
            AssumptionPart::Always { b } => b.eval(label, e),
            _ => true,
        })
    })
}

/// The condition goal conjunct `i` asks for (`p` of `F p`, `GF p`, `FG p`).
fn goal_condition(spec: &Spec, i: usize) -> Option<&BoolExpr> {
    match &spec.task[i].kind {
        TaskPart::Reach { p }
        | TaskPart::Recurrence { p, .. }
        | TaskPart::Persistence { p, .. } => Some(p),
        _ => None,
    }
}

fn goal_text(spec: &Spec, i: Option<usize>) -> String {
    i.and_then(|i| goal_condition(spec, i))
        .map_or_else(String::new, |p| p.display(&spec.symbols))
}

/// Where some `G q` of `core` fails at every state of the world that meets goal
/// conjunct `goal`'s condition (and there is one): that conjunct and the fact in words.
fn contradicted_goal(spec: &Spec, core: &[usize], goal: usize) -> Option<(usize, String)> {
    let p = goal_condition(spec, goal)?;
    let world = &spec.world;
    let meets: Vec<u32> = (0..world.num_states() as u32)
        .filter(|&s| p.eval(world.label(s), 0))
        .collect();
    if meets.is_empty() {
        return None;
    }
    core.iter().copied().find_map(|j| {
        let TaskPart::Safety { p: q } = &spec.task[j].kind else {
            return None;
        };
        meets.iter().all(|&s| !q.eval(world.label(s), 0)).then(|| {
            (
                j,
                format!(
                    "`{}` contradicts `{}`: every state satisfying `{}` violates it",
                    spec.task[goal].text,
                    spec.task[j].text,
                    p.display(&spec.symbols)
                ),
            )
        })
    })
}

/// The states reachable from `from` through states `allowed` admits (`from` included).
fn reach_within(spec: &Spec, from: &[u32], allowed: &dyn Fn(u32) -> bool) -> Vec<bool> {
    let world = &spec.world;
    let mut seen = vec![false; world.num_states()];
    let mut stack: Vec<u32> = from.to_vec();
    for &s in from {
        seen[s as usize] = true;
    }
    while let Some(s) = stack.pop() {
        for t in world.post(s) {
            if allowed(t) && !seen[t as usize] {
                seen[t as usize] = true;
                stack.push(t);
            }
        }
    }
    seen
}

/// The `G p` conjuncts of a smallest unsolvable set, and what the agent can reach
/// through the states they allow: what the world-level reasons read.
struct Fenced<'s> {
    /// The `G p` conjuncts (indices into the task) and their `p`.
    fences: Vec<(usize, &'s BoolExpr)>,
    /// Per state, whether a path from the start reaches it through allowed states
    /// (`None` where the start itself is not allowed).
    from_start: Option<Vec<bool>>,
}

impl<'s> Fenced<'s> {
    fn new(spec: &'s Spec, core: &[usize]) -> Fenced<'s> {
        let fences: Vec<(usize, &BoolExpr)> = core
            .iter()
            .filter_map(|&i| match &spec.task[i].kind {
                TaskPart::Safety { p } => Some((i, p)),
                _ => None,
            })
            .collect();
        let mut fenced = Fenced {
            fences,
            from_start: None,
        };
        let s0 = spec.world.initial();
        if fenced.allowed(spec, s0) {
            fenced.from_start = Some(reach_within(spec, &[s0], &|s| fenced.allowed(spec, s)));
        }
        fenced
    }

    /// Whether state `s` meets every `G p` of the set.
    fn allowed(&self, spec: &Spec, s: u32) -> bool {
        self.fences
            .iter()
            .all(|(_, p)| p.eval(spec.world.label(s), 0))
    }

    /// The `G p` conjuncts' indices.
    fn ids(&self) -> Vec<usize> {
        self.fences.iter().map(|&(i, _)| i).collect()
    }
}

fn through(spec: &Spec, ids: &[usize]) -> String {
    if ids.is_empty() {
        String::new()
    } else {
        let names: Vec<&str> = ids.iter().map(|&i| spec.task[i].text.as_str()).collect();
        format!(" through states allowed by `{}`", names.join("` and `"))
    }
}

/// Where two `GF` goals of `core` are apart: from every state meeting the first that the
/// agent can reach, no state meeting the second is reachable through the allowed states.
fn apart_goals(spec: &Spec, core: &[usize], fenced: &Fenced<'_>) -> Option<String> {
    let world = &spec.world;
    let from_start = fenced.from_start.as_ref()?;
    let goals: Vec<(usize, &BoolExpr)> = core
        .iter()
        .filter_map(|&i| match &spec.task[i].kind {
            TaskPart::Recurrence { q, p } if *q == BoolExpr::Const(true) => Some((i, p)),
            _ => None,
        })
        .collect();
    for &(i, a) in &goals {
        for &(j, b) in &goals {
            if i == j {
                continue;
            }
            let at_a: Vec<u32> = (0..world.num_states() as u32)
                .filter(|&s| from_start[s as usize] && a.eval(world.label(s), 0))
                .collect();
            if at_a.is_empty() {
                continue;
            }
            let after = reach_within(spec, &at_a, &|s| fenced.allowed(spec, s));
            let meets_b = (0..world.num_states() as u32)
                .any(|s| after[s as usize] && b.eval(world.label(s), 0));
            if !meets_b {
                let sym = &spec.symbols;
                return Some(format!(
                    "`{}` and `{}` cannot both hold: no state satisfying `{}` is reachable from a state satisfying `{}`{}",
                    spec.task[i].text,
                    spec.task[j].text,
                    b.display(sym),
                    a.display(sym),
                    through(spec, &fenced.ids())
                ));
            }
        }
    }
    None
}

/// Where goal conjunct `goal` of `core` asks for states that no path from the start
/// reaches through the states its `G p` conjuncts allow: that fact, in words.
fn unreachable_goal(spec: &Spec, fenced: &Fenced<'_>, goal: usize) -> Option<String> {
    let p = goal_condition(spec, goal)?;
    let world = &spec.world;
    let seen = fenced.from_start.as_ref()?;
    if (0..world.num_states() as u32).any(|s| seen[s as usize] && p.eval(world.label(s), 0)) {
        return None;
    }
    Some(format!(
        "no state satisfying `{}` is reachable from the start {}{}",
        p.display(&spec.symbols),
        world.state_name(world.initial()),
        through(spec, &fenced.ids())
    ))
}

/// One play from a losing start: the agent runs `tree` (derive mode's), the environment
/// answers outside the agent's winning region in the game of the conjuncts `core` (the
/// smallest unsolvable set the explanation names, so that the play fails where the
/// headline says), with a violation where it can. Ends when a situation repeats (the
/// cycle), at a violation, or where the agent has no move.
fn counter_play(
    spec: &Spec,
    declared: &[AssumptionPart],
    tree: &Tree,
    core: &[usize],
) -> Result<Option<Vec<PlayStep>>> {
    let task = if core.is_empty() {
        spec.task.clone()
    } else {
        super::exact::part(spec, core)
    };
    // The play is drawn on the explicit game; past its limits there is no play to show.
    let Ok(g) = Arena::for_task(spec, &task, declared) else {
        return Ok(None);
    };
    let machine = Machine::new(tree);
    let mut memory = machine.initial_memory();
    let win = winning_region(&g);
    let Some(&start) = g.initial.iter().find(|&&p| !win[p]) else {
        return Ok(None);
    };
    let world = &spec.world;
    let mut seen: HashMap<(usize, Memory), usize> = HashMap::new();
    let mut steps: Vec<PlayStep> = Vec::new();
    let mut p = start;
    loop {
        if let Some(&at) = seen.get(&(p, memory.clone())) {
            for s in &mut steps[at..] {
                s.cycle = true;
            }
            break;
        }
        seen.insert((p, memory.clone()), steps.len());
        let (_, s, e) = g.decode(p);
        let env: Vec<String> = (0..spec.symbols.env.len() as u16)
            .filter(|&i| g.space.valuation(e) >> i & 1 == 1)
            .map(|i| spec.symbols.name(Prop::Env(i)).to_string())
            .collect();
        let violation = g.is_bad(p);
        let choice = (!violation).then(|| {
            machine
                .tick(world, &mut memory, s, g.space.valuation(e))
                .action
        });
        steps.push(PlayStep {
            tick: steps.len(),
            state: world.state_name(s),
            state_index: s,
            env,
            action: choice.map_or("-".to_string(), |a| world.actions()[a as usize].clone()),
            cycle: false,
            violation,
        });
        let Some(a) = choice else { break };
        let Some(t) = world.tau(s, a) else { break };
        let (m, _, _) = g.decode(p);
        let Some(n) = g.node_after(m, s, e, t) else {
            break;
        };
        let mut next: Option<usize> = None;
        g.answers(n, |q| {
            if !win[q] && (next.is_none() || g.is_bad(q)) {
                next = Some(q);
            }
        });
        match next {
            Some(q) => p = q,
            None => break,
        }
    }
    Ok(Some(steps))
}
