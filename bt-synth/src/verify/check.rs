//! Running every check on the explored closed loop and choosing the verdict.
//!
//! Order: an initial state must exist; then counterexamples (safety parts first, the
//! shortest, then liveness parts in task order), since a real violation is what a user
//! must see first; then vacuity (a dead end, no fair run at all, a state with no fair
//! continuation).

use std::collections::VecDeque;
use std::time::Instant;

use super::classes::Classes;
use super::env::{assumption_text, env_props, Assumptions, EnvSpace};
use super::fair::fair_sccs;
use super::lasso::{self, Namer};
use super::monitor::Monitors;
use super::product::{Loop, Product};
use super::{Counterexample, Stats, Vacuity, VacuityKind, Verdict, ViolationKind};
use crate::error::{Error, ErrorKind, Result};
use crate::ltl::{AssumptionPart, BoolExpr, TaskPart};
use crate::spec::Spec;
use crate::tree::{check_formula, Condition, Machine, Node, Tree};

/// A predicate over product states.
type Pred<'a> = Box<dyn Fn(u32) -> bool + 'a>;

pub(super) fn run(spec: &Spec, tree: &Tree, assumptions: &[AssumptionPart]) -> Result<Verdict> {
    run_with(spec, tree, assumptions, false)
}

/// [`run`]; with `singletons`, one class per valuation (the tests' reference).
pub(super) fn run_with(
    spec: &Spec,
    tree: &Tree,
    assumptions: &[AssumptionPart],
    singletons: bool,
) -> Result<Verdict> {
    let started = Instant::now();
    tree.validate(&spec.world, &spec.symbols)?;
    check_formulas(spec, assumptions)?;
    let mut env = EnvSpace::new(read_env_props(spec, tree, assumptions), &spec.symbols)?;
    env.singletons = singletons;
    let monitors = Monitors::new(&spec.task)?;
    let machine = Machine::new(tree);
    let assume = Assumptions::split(assumptions);
    let world = &spec.world;
    let mut classes = Classes::new(&env, world, tree, &monitors, &assume);
    let p = Product::explore(
        &Loop {
            world,
            machine: &machine,
            assume: &assume,
            monitors: &monitors,
        },
        &mut classes,
    )?;
    let classes = &classes;
    let namer = Namer {
        world,
        symbols: &spec.symbols,
        tree,
        classes,
    };
    // Every formula read below but `GF b` and `FG b` is an atom at the states it is
    // read at, so its value at the representative is its value on the whole cell.
    let letter = |v: u32| p.letter(world, classes, v);
    let eval = |e: &BoolExpr, v: u32| {
        let (l, x) = letter(v);
        e.eval(l, x)
    };
    // What the fairness assumptions see in each product state's cell, read once: the
    // searches below ask per edge.
    let n = p.len() as u32;
    let fair_at: Vec<bool> = (0..n)
        .map(|v| {
            let (cells, c) = p.class(classes, v);
            cells.fair(c)
        })
        .collect();
    let gf_at: Vec<Vec<bool>> = (0..assume.recurrent.len())
        .map(|i| {
            (0..n)
                .map(|v| {
                    let (cells, c) = p.class(classes, v);
                    cells.recurrent(c, i).is_some()
                })
                .collect()
        })
        .collect();
    let fair_state = |v: u32| fair_at[v as usize];
    let fair_step = |u: u32, w: u32| {
        assume.eventual.is_empty() || {
            let (l, e) = letter(u);
            let (l2, e2) = letter(w);
            assume.fair_step(l, e, l2, e2)
        }
    };
    let gf: Vec<Pred> = gf_at
        .iter()
        .map(|at| Box::new(move |v: u32| at[v as usize]) as Pred)
        .collect();
    let gf_refs: Vec<&dyn Fn(u32) -> bool> = gf.iter().map(|b| b.as_ref()).collect();

    let fair = if p.initial == 0 {
        Vec::new()
    } else {
        fair_sccs(p.graph(), fair_state, fair_step, &gf_refs)
    };
    let mut stats = Stats {
        product_states: p.len(),
        product_edges: p.succ.len(),
        initial_states: p.initial,
        tree_memories: p.memories.len(),
        env_valuations: env.valuations(),
        env_classes: classes.cells_met(),
        monitor_bits: monitors.bits(),
        fair_components: fair.len(),
        micros: 0,
    };
    let vacuous = |kind, reason: String, path: Vec<u32>, mut stats: Stats| {
        stats.micros = started.elapsed().as_micros();
        Ok(Verdict::Vacuous {
            vacuity: Box::new(Vacuity {
                kind,
                reason,
                path: namer.steps(&p, &path, 0),
            }),
            stats,
        })
    };
    if p.initial == 0 {
        let always: Vec<String> = assumptions
            .iter()
            .filter(|a| matches!(a, AssumptionPart::Always { .. }))
            .map(|a| format!("`{}`", assumption_text(a, &spec.symbols)))
            .collect();
        return vacuous(
            VacuityKind::NoInitialState,
            format!(
                "no environment valuation at the start {} satisfies {}: the assumptions are unsatisfiable",
                world.state_name(world.initial()),
                always.join(" & ")
            ),
            Vec::new(),
            stats,
        );
    }
    let mut comp = vec![u32::MAX; p.len()];
    for (c, members) in fair.iter().enumerate() {
        for &m in members {
            comp[m as usize] = c as u32;
        }
    }

    // Counterexamples.
    let mut safety: Vec<(usize, Counterexample)> = Vec::new();
    for (k, bad) in p.bad.iter().enumerate() {
        let Some(bad) = bad else { continue };
        let mut ids = lasso::prefix(&p, bad.state);
        ids.extend(bad.next);
        let at = ids.len() - 1;
        let reason = safety_reason(spec, k, &ids, &p, &namer, &eval);
        let last = ids[at];
        let mut cycle = Vec::new();
        let mut complete = false;
        if let Some(rest) = lasso::path(
            &p,
            last,
            |v| comp[v as usize] != u32::MAX,
            |_, _| true,
            false,
        ) {
            ids.extend(rest);
            let entry = ids.pop().unwrap_or(last);
            let members = &fair[comp[entry as usize] as usize];
            cycle = lasso::cycle(&p, members, entry, fair_step, &gf_refs)
                .ok_or_else(|| internal("a fair component is not strongly connected"))?;
            complete = true;
        }
        safety.push((
            at,
            counterexample(
                spec,
                k,
                ViolationKind::Safety,
                reason,
                &ids,
                &cycle,
                Some(at),
                complete,
                &p,
                &namer,
            ),
        ));
    }
    // The shortest first; ties in task order (the sort is stable).
    safety.sort_by_key(|(at, _)| *at);
    let mut found: Vec<Counterexample> = safety.into_iter().map(|(_, c)| c).collect();
    for k in 0..spec.task.len() {
        let Some(cyc) = monitors.cycle(k) else {
            continue;
        };
        let stay = |v: u32| {
            let (l, e) = letter(v);
            fair_state(v) && (cyc.stay)(p.mon[v as usize], l, e)
        };
        let mon = &p.mon;
        let visit = cyc.visit.as_ref().map(|f| {
            Box::new(move |v: u32| {
                let (l, e) = letter(v);
                f(mon[v as usize], l, e)
            }) as Pred
        });
        let mut required = gf_refs.clone();
        if let Some(f) = &visit {
            required.push(f.as_ref());
        }
        let witnesses = fair_sccs(p.graph(), stay, fair_step, &required);
        let nearest = |m: &Vec<u32>| m.iter().copied().min_by_key(|&v| (p.depth[v as usize], v));
        let Some((members, entry)) = witnesses
            .iter()
            .filter_map(|m| nearest(m).map(|e| (m, e)))
            .min_by_key(|(_, e)| (p.depth[*e as usize], *e))
        else {
            continue;
        };
        let mut ids = lasso::prefix(&p, entry);
        ids.pop();
        let cycle = lasso::cycle(&p, members, entry, fair_step, &required)
            .ok_or_else(|| internal("a violating component is not strongly connected"))?;
        let reason = liveness_reason(spec, k, &ids, &cycle, &p, &namer, &monitors);
        found.push(counterexample(
            spec,
            k,
            ViolationKind::Liveness,
            reason,
            &ids,
            &cycle,
            None,
            true,
            &p,
            &namer,
        ));
    }
    if !found.is_empty() {
        let mut primary = found.remove(0);
        primary.also_violated = found.into_iter().map(|c| c.conjunct).collect();
        stats.micros = started.elapsed().as_micros();
        return Ok(Verdict::Counterexample {
            counterexample: Box::new(primary),
            stats,
        });
    }

    // Vacuity.
    if let Some(v) = p.dead_end {
        let reason = dead_end_reason(spec, assumptions, &p, classes, v);
        return vacuous(VacuityKind::DeadEnd, reason, lasso::prefix(&p, v), stats);
    }
    let liveness: Vec<String> = assumptions
        .iter()
        .filter(|a| {
            !matches!(
                a,
                AssumptionPart::Always { .. } | AssumptionPart::Transition { .. }
            )
        })
        .map(|a| format!("`{}`", assumption_text(a, &spec.symbols)))
        .collect();
    // A run the environment dooms breaks the assumptions by its own choice; vacuity is
    // when every start is doomed, or a state it did not doom has no fair run.
    let all_doomed = (0..p.initial).all(|v| p.doomed[v]);
    if all_doomed || (fair.is_empty() && p.doomed.iter().any(|&d| !d)) {
        return vacuous(
            VacuityKind::NoFairRun,
            format!(
                "the assumptions are unsatisfiable in the closed loop: no infinite run keeps {}",
                if liveness.is_empty() {
                    "them".to_string()
                } else {
                    liveness.join(" & ")
                }
            ),
            Vec::new(),
            stats,
        );
    }
    if let Some(v) = no_fair_continuation(&p, &comp) {
        let s = namer.step(&p, v, p.depth[v as usize] as usize);
        return vacuous(
            VacuityKind::NoFairContinuation,
            format!(
                "from {} at tick {} no run keeps {} forever: the tree can take the loop where only an environment breaking its assumptions follows, so the task holds there only vacuously",
                s.state,
                s.tick,
                liveness.join(" & ")
            ),
            lasso::prefix(&p, v),
            stats,
        );
    }
    stats.micros = started.elapsed().as_micros();
    Ok(Verdict::Verified { stats })
}

fn internal(what: &str) -> Error {
    Error::new(
        ErrorKind::NotImplemented,
        format!("internal error in the verifier: {what}"),
    )
}

/// Every formula of the task and the assumptions names declared propositions (the
/// spec's own formulas do; assumptions may come from anywhere).
fn check_formulas(spec: &Spec, assumptions: &[AssumptionPart]) -> Result<()> {
    let mut formulas: Vec<&BoolExpr> = Vec::new();
    for c in &spec.task {
        formulas.extend(c.kind.formulas());
    }
    for a in assumptions {
        formulas.extend(a.formulas());
    }
    for f in formulas {
        if let Err(p) = check_formula(f, &spec.symbols) {
            return Err(Error::new(
                ErrorKind::Spec,
                format!("a formula names proposition {p:?}, which the spec does not declare"),
            ));
        }
    }
    if spec.world.initial() as usize >= spec.world.num_states() {
        return Err(Error::new(
            ErrorKind::World,
            "the world's initial state is out of range",
        ));
    }
    Ok(())
}

/// The environment propositions that the task, the assumptions or the tree read.
fn read_env_props(spec: &Spec, tree: &Tree, assumptions: &[AssumptionPart]) -> Vec<u16> {
    let mut out = Vec::new();
    for f in spec.task.iter().flat_map(|c| c.kind.formulas()) {
        env_props(f, &mut out);
    }
    for a in assumptions {
        for f in a.formulas() {
            env_props(f, &mut out);
        }
    }
    for g in &tree.guards {
        env_props(g, &mut out);
    }
    for n in &tree.nodes {
        if let Node::Condition(Condition::Formula(f)) = n {
            env_props(f, &mut out);
        }
    }
    out
}

#[allow(clippy::too_many_arguments)]
fn counterexample(
    spec: &Spec,
    k: usize,
    kind: ViolationKind,
    reason: String,
    prefix: &[u32],
    cycle: &[u32],
    violation_step: Option<usize>,
    complete: bool,
    p: &Product,
    namer: &Namer<'_>,
) -> Counterexample {
    let c = &spec.task[k];
    // `GF p` and `FG p` are the triggered parts with `q = true`; name them as written.
    let shape = match &c.kind {
        TaskPart::Recurrence { q, .. } if *q == BoolExpr::Const(true) => "GF p",
        TaskPart::Persistence { q, .. } if *q == BoolExpr::Const(true) => "FG p",
        other => other.shape(),
    };
    Counterexample {
        conjunct: c.text.clone(),
        part: c.kind.part_name(),
        shape,
        kind,
        reason,
        prefix: namer.steps(p, prefix, 0),
        cycle: namer.cycle_steps(p, cycle, prefix.len()),
        violation_step,
        complete,
        also_violated: Vec::new(),
    }
}

fn safety_reason(
    spec: &Spec,
    k: usize,
    ids: &[u32],
    prod: &Product,
    namer: &Namer<'_>,
    eval: &dyn Fn(&BoolExpr, u32) -> bool,
) -> String {
    let show = |e: &BoolExpr| e.display(&spec.symbols);
    let t = ids.len() - 1;
    let here = namer.step(prod, ids[t], t).state;
    match &spec.task[k].kind {
        TaskPart::Safety { p } => {
            format!(
                "at tick {t} the agent is in {here}, where `{}` is false",
                show(p)
            )
        }
        TaskPart::ConditionalSafety { q, p } => format!(
            "at tick {t} `{}` holds while the agent is in {here}, where `{}` is false",
            show(q),
            show(p)
        ),
        TaskPart::NextResponse { q, p } => format!(
            "`{}` holds at tick {}, and at tick {t} the agent is in {here}, where `{}` is false",
            show(q),
            t.saturating_sub(1),
            show(p)
        ),
        TaskPart::Invariance { q, p } => {
            let tq = ids.iter().position(|&v| eval(q, v)).unwrap_or(0);
            format!(
                "`{}` held at tick {tq}, and at tick {t} the agent is in {here}, where `{}` is false",
                show(q),
                show(p)
            )
        }
        _ => format!("at tick {t} in {here}"),
    }
}

fn liveness_reason(
    spec: &Spec,
    k: usize,
    prefix: &[u32],
    cycle: &[u32],
    prod: &Product,
    namer: &Namer<'_>,
    monitors: &Monitors,
) -> String {
    let show = |e: &BoolExpr| e.display(&spec.symbols);
    let from = prefix.len();
    let states: Vec<String> = {
        let mut names: Vec<String> = Vec::new();
        for s in namer.steps(prod, cycle, from) {
            if !names.contains(&s.state) {
                names.push(s.state);
            }
        }
        names
    };
    let cycle_text = if states.len() <= 6 {
        format!("through {}", states.join(", "))
    } else {
        format!("through {} states from {}", states.len(), states[0])
    };
    match &spec.task[k].kind {
        TaskPart::Reach { p } => format!(
            "the run never reaches a state where `{}` holds: from tick {from} it cycles forever {cycle_text}",
            show(p)
        ),
        TaskPart::Response { q, p } => {
            // The trigger: the tick after the last one with nothing pending.
            let bit = monitors.bit(k);
            let all: Vec<u32> = prefix.iter().chain(cycle).copied().collect();
            let tq = all
                .iter()
                .rposition(|&v| bit.is_some_and(|b| prod.mon[v as usize] >> b & 1 == 0))
                .map_or(0, |i| i + 1);
            format!(
                "`{}` holds at tick {tq} and `{}` never holds after it: from tick {from} the run cycles forever {cycle_text}",
                show(q),
                show(p)
            )
        }
        TaskPart::Recurrence { q, p } => format!(
            "{}the run cycles forever {cycle_text} from tick {from}, and `{}` holds in none of them",
            trigger(q, &show),
            show(p)
        ),
        TaskPart::Persistence { q, p } => format!(
            "{}the run cycles forever {cycle_text} from tick {from}, and `{}` fails in each round",
            trigger(q, &show),
            show(p)
        ),
        _ => format!("from tick {from} the run cycles forever {cycle_text}"),
    }
}

/// "after `q` has held, " for a triggered conjunct; nothing for `q = true`.
fn trigger(q: &BoolExpr, show: &dyn Fn(&BoolExpr) -> String) -> String {
    if *q == BoolExpr::Const(true) {
        String::new()
    } else {
        format!("`{}` has held, and ", show(q))
    }
}

/// Why state `v` is a dead end: the agent's next state, and which assumptions each
/// environment valuation breaks there.
fn dead_end_reason(
    spec: &Spec,
    assumptions: &[AssumptionPart],
    prod: &Product,
    classes: &Classes<'_>,
    v: u32,
) -> String {
    let world = &spec.world;
    let (l, e) = prod.letter(world, classes, v);
    let s = prod.state[v as usize];
    let a = prod.action[v as usize];
    let s2 = world.after(s, a);
    let l2 = world.label(s2);
    let mut broken: Vec<String> = Vec::new();
    // The cells of `s2` are its atoms' classes, the `G b` and the `c` of `G(b -> X c)`
    // among them: one valuation of each shows what every valuation breaks.
    for &e2 in &classes.cells(s2).rep {
        for x in assumptions {
            let breaks = match x {
                AssumptionPart::Always { b } => !b.eval(l2, e2),
                AssumptionPart::Transition { b, c } => b.eval(l, e) && !c.eval(l2, e2),
                _ => false,
            };
            let text = format!("`{}`", assumption_text(x, &spec.symbols));
            if breaks && !broken.contains(&text) {
                broken.push(text);
            }
        }
    }
    format!(
        "the assumptions leave the environment no move at {} (tick {}): the tree's action `{}` takes the agent to {}, where every environment valuation breaks {}",
        world.state_name(s),
        prod.depth[v as usize],
        world.actions().get(a as usize).map_or("?", |n| n.as_str()),
        world.state_name(s2),
        broken.join(" or ")
    )
}

/// The first state (in BFS order, so a nearest one) from which no fair component is
/// reachable, if any.
fn no_fair_continuation(prod: &Product, comp: &[u32]) -> Option<u32> {
    let (start, pred) = prod.reversed();
    let mut reach = vec![false; prod.len()];
    let mut queue: VecDeque<u32> = VecDeque::new();
    for (v, &c) in comp.iter().enumerate() {
        // A doomed state breaks the assumptions by the environment's own choice.
        if c != u32::MAX || prod.doomed[v] {
            reach[v] = true;
            queue.push_back(v as u32);
        }
    }
    while let Some(w) = queue.pop_front() {
        for &u in &pred[start[w as usize] as usize..start[w as usize + 1] as usize] {
            if !reach[u as usize] {
                reach[u as usize] = true;
                queue.push_back(u);
            }
        }
    }
    reach.iter().position(|&r| !r).map(|v| v as u32)
}
