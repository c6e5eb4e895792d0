//! The requirement function (paper Definition 14, Algorithm 1) as a chain of regions:
//! the safe region, the steady-state region `W` in which every recurrence and response
//! goal stays reachable (and every persistence formula holds), and, backwards from `W`,
//! the region from which each reach goal and then the rest of the task can be met.

use super::attractor::{attract, safe_fixpoint, starving, Candidate, Fairness, INF};
use super::constraints::{satisfiable, Constraints};
use crate::ltl::TaskPart;
use crate::spec::Spec;

/// A plan the task can be met by. Only its cost is kept: the tree comes from the exact
/// game, the planner only proposes assumptions.
#[derive(Clone, Debug)]
pub struct Plan {
    /// The start state's value in the first phase (for choosing between plans).
    pub cost: u32,
}

/// Where planning got stuck, for explanations.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Stuck {
    /// The start state cannot stay safe.
    Start,
    /// No steady region exists.
    Steady,
    /// The start cannot reach the steady region.
    Enter,
    /// Reach conjunct (task index) cannot be met in the chain.
    Reach(usize),
}

/// Plan the task under `c` and the `fair` promises. With `collect`, unjustified waits are
/// allowed and recorded (derive mode's first pass).
///
/// Responses `G(q -> F p)` are served inside the steady region where possible; otherwise
/// the region is kept free of their triggers, and each is served once, after the reach
/// goals, on the way in (every earlier trigger is then followed by `p`).
pub fn plan(
    spec: &Spec,
    c: &Constraints,
    fair: &[Fairness],
    mut collect: Option<&mut Vec<Candidate>>,
) -> Result<Plan, Stuck> {
    match plan_with(spec, c, fair, collect.as_deref_mut(), false) {
        Err(e) if has_pending_responses(spec, c) => {
            plan_with(spec, c, fair, collect, true).map_err(|_| e)
        }
        result => result,
    }
}

/// Whether some response can be pending (its trigger can hold without its goal).
fn has_pending_responses(spec: &Spec, c: &Constraints) -> bool {
    spec.task.iter().any(|t| matches!(&t.kind, TaskPart::Response { q, p } if satisfiable(&q.clone().and(p.clone().not()), c)))
}

fn plan_with(
    spec: &Spec,
    c: &Constraints,
    fair: &[Fairness],
    mut collect: Option<&mut Vec<Candidate>>,
    quiet: bool,
) -> Result<Plan, Stuck> {
    let world = &spec.world;
    let n = world.num_states();
    let s0 = world.initial() as usize;
    let mut safe: Vec<bool> = (0..n as u32).map(|s| c.allowed(s)).collect();
    safe_fixpoint(world, c, &mut safe);
    if !safe[s0] {
        return Err(Stuck::Start);
    }

    let mut steady_goals = Vec::new();
    let mut persistence = Vec::new();
    let mut reach = Vec::new();
    // Quiet responses, with the states where they may become pending.
    let mut served_on_entry: Vec<(usize, Vec<bool>)> = Vec::new();
    for (i, conj) in spec.task.iter().enumerate() {
        match &conj.kind {
            TaskPart::Reach { .. } => reach.push(i),
            TaskPart::Recurrence { q, .. } if satisfiable(q, c) => steady_goals.push(i),
            // A response can only be pending where its trigger holds without its goal.
            TaskPart::Response { q, p } if satisfiable(&q.clone().and(p.clone().not()), c) => {
                if quiet {
                    served_on_entry.push((i, c.states_possibly(&q.clone().and(p.clone().not()))));
                } else {
                    steady_goals.push(i)
                }
            }
            TaskPart::Persistence { q, .. } if satisfiable(q, c) => persistence.push(i),
            _ => {}
        }
    }

    let goal_sets: std::collections::HashMap<usize, Vec<bool>> = steady_goals
        .iter()
        .chain(&reach)
        .chain(served_on_entry.iter().map(|(i, _)| i))
        .map(|&i| (i, c.states_where(goal_formula(spec, i))))
        .collect();

    // W: the greatest region inside the persistence formulas from which the agent can
    // stay safe and reach every steady goal again and again without leaving it.
    // The agent stays in W for ever: the environment must be able to keep every promise
    // there, or the task would hold only because the assumptions fail.
    // Past the last serving phase the agent never enters a quiet response's trigger.
    let calm: Vec<bool> = (0..n)
        .map(|s| safe[s] && !served_on_entry.iter().any(|(_, trig)| trig[s]))
        .collect();
    let mut region: Vec<bool> = (0..n as u32)
        .map(|s| calm[s as usize] && !starving(world, c, s, fair))
        .collect();
    for &i in &persistence {
        for (r, p) in region.iter_mut().zip(c.states_where(goal_formula(spec, i))) {
            *r &= p;
        }
    }
    safe_fixpoint(world, c, &mut region);
    loop {
        let mut next = region.clone();
        for &i in &steady_goals {
            // Without collecting, a goal's search keeps to what the earlier goals left: a
            // smaller search with the same greatest fixpoint. Collecting searches the whole
            // region, so that the waits it records do not depend on the goals' order.
            let arena = if collect.is_some() { &region } else { &next };
            let lv = attract(
                world,
                c,
                arena,
                &goal_sets[&i],
                fair,
                collect.as_deref_mut(),
            );
            for s in 0..n {
                next[s] &= lv[s] != INF;
            }
        }
        safe_fixpoint(world, c, &mut next);
        let empty = !next.iter().any(|&b| b);
        if next == region || empty {
            region = next;
            break;
        }
        region = next;
    }
    if !region.iter().any(|&b| b) {
        return Err(Stuck::Steady);
    }

    // Backwards from W through the reach goals (then the responses served on the way
    // in, each phase after one keeping clear of its trigger). First try finishing inside
    // W (no BT5); only where that fails, finish anywhere W can be entered from (BT5).
    let mut bases: std::collections::HashMap<usize, Vec<bool>> = std::collections::HashMap::new();
    let mut base = safe.clone();
    for (i, trig) in &served_on_entry {
        bases.insert(*i, base.clone());
        for (b, t) in base.iter_mut().zip(trig) {
            *b &= !t;
        }
    }
    let mut enter_lv: Option<Vec<u32>> = None;
    let mut last_err = Stuck::Enter;
    for mut order in orders(&reach) {
        order.extend(served_on_entry.iter().map(|(i, _)| *i));
        if let Ok(cost) = chain(
            spec,
            c,
            fair,
            &safe,
            &bases,
            &region,
            &goal_sets,
            &order,
            collect.as_deref_mut(),
        ) {
            return Ok(Plan { cost });
        }
        let lv = enter_lv
            .get_or_insert_with(|| attract(world, c, &calm, &region, fair, collect.as_deref_mut()));
        let entered: Vec<bool> = lv.iter().map(|&l| l != INF).collect();
        match chain(
            spec,
            c,
            fair,
            &safe,
            &bases,
            &entered,
            &goal_sets,
            &order,
            collect.as_deref_mut(),
        ) {
            Ok(cost) => {
                let cost = if order.is_empty() { lv[s0] } else { cost };
                return Ok(Plan { cost });
            }
            Err(e) => last_err = e,
        }
    }
    Err(last_err)
}

#[allow(clippy::too_many_arguments)]
fn chain(
    spec: &Spec,
    c: &Constraints,
    fair: &[Fairness],
    safe: &[bool],
    bases: &std::collections::HashMap<usize, Vec<bool>>,
    after: &[bool],
    goal_sets: &std::collections::HashMap<usize, Vec<bool>>,
    order: &[usize],
    mut collect: Option<&mut Vec<Candidate>>,
) -> Result<u32, Stuck> {
    let world = &spec.world;
    let s0 = world.initial() as usize;
    let mut need = after.to_vec();
    let mut cost = 0;
    for &i in order.iter().rev() {
        let goal = &goal_sets[&i];
        let base = bases.get(&i).map_or(safe, Vec::as_slice);
        // A goal state outside `need` would end the phase where the rest fails: avoid it.
        let arena: Vec<bool> = (0..world.num_states())
            .map(|s| base[s] && (!goal[s] || need[s]))
            .collect();
        let lv = attract(world, c, &arena, goal, fair, collect.as_deref_mut());
        if lv.iter().all(|&l| l == INF) {
            return Err(Stuck::Reach(i));
        }
        need = lv.iter().map(|&l| l != INF).collect();
        // The phases run backwards: the last one computed is the first pursued.
        cost = lv[s0];
    }
    if !need[s0] {
        return Err(order.first().map_or(Stuck::Enter, |&i| Stuck::Reach(i)));
    }
    Ok(cost)
}

/// The goal formula `p` of a reach, recurrence, response or persistence conjunct.
pub fn goal_formula(spec: &Spec, i: usize) -> &crate::ltl::BoolExpr {
    match &spec.task[i].kind {
        TaskPart::Reach { p }
        | TaskPart::Recurrence { p, .. }
        | TaskPart::Response { p, .. }
        | TaskPart::Persistence { p, .. }
        | TaskPart::Safety { p }
        | TaskPart::NextResponse { p, .. }
        | TaskPart::ConditionalSafety { p, .. }
        | TaskPart::Invariance { p, .. } => p,
    }
}

/// The spec's order first, then the other permutations while there are few goals.
fn orders(reach: &[usize]) -> Vec<Vec<usize>> {
    let mut all = vec![reach.to_vec()];
    if reach.len() <= 5 {
        let mut perm = reach.to_vec();
        perm.sort_unstable();
        loop {
            if perm != reach {
                all.push(perm.clone());
            }
            if !next_permutation(&mut perm) {
                break;
            }
        }
    }
    all
}

fn next_permutation(v: &mut [usize]) -> bool {
    if v.len() < 2 {
        return false;
    }
    let mut i = v.len() - 1;
    while i > 0 && v[i - 1] >= v[i] {
        i -= 1;
    }
    if i == 0 {
        return false;
    }
    let mut j = v.len() - 1;
    while v[j] <= v[i - 1] {
        j -= 1;
    }
    v.swap(i - 1, j);
    v[i..].reverse();
    true
}
