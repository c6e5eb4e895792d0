//! Synthesis: from a spec to a behavior tree of the paper's form (eq. 13) and the
//! environment assumptions it needs beyond the declared ones.
//!
//! Synthesis solves the exact game of [`crate::game`] under the declared assumptions
//! ([`exact`]). In strict mode that is the verdict. In derive mode, when the declared
//! assumptions do not suffice, `mine` looks for the weakest assumptions in the
//! fragment's forms that do. Every tree is verified before it is returned.
//!
//! The earlier planner ([`constraints`], [`attractor`], [`plan`]) is kept as a
//! proposer: derive mode tries the assumptions it derives as candidates, and its
//! explanations give the reasons where the game finds no solution.

pub mod attractor;
pub mod constraints;
mod core;
pub mod envspace;
pub mod exact;
mod explain;
mod labels;
mod mine;
pub mod plan;

use std::collections::HashMap;
use std::time::Instant;

use serde::Serialize;

use attractor::{Candidate, Fairness};
use constraints::{is_race, trigger, Constraints, Handling, Race};
use envspace::EnvSpace;
use plan::Plan;

use crate::error::{Error, ErrorKind, Result};
use crate::ltl::{AssumptionPart, BoolExpr, Prop, TaskPart};
use crate::spec::{Mode, Spec};
use crate::tree::Tree;

/// An environment assumption synthesis needs beyond the declared ones.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[non_exhaustive]
pub struct Derived {
    /// The assumption in the spec's ASCII syntax.
    pub formula: String,
    /// Why it is needed, in words.
    pub reason: String,
    /// Its shape.
    #[serde(skip)]
    pub kind: AssumptionPart,
}

/// `declared` followed by the `derived` assumptions.
pub(crate) fn with_derived(
    declared: &[AssumptionPart],
    derived: &[Derived],
) -> Vec<AssumptionPart> {
    declared
        .iter()
        .cloned()
        .chain(derived.iter().map(|d| d.kind.clone()))
        .collect()
}

/// Figures about one synthesis run.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize)]
pub struct Stats {
    /// World states.
    pub states: usize,
    /// World edges (distinct moves between different states).
    pub world_edges: usize,
    /// Positions of the game solved last (state x valuation x monitor bits).
    pub positions: usize,
    /// Edges of that game (agent moves and environment answers).
    pub game_edges: usize,
    /// Time the verifier took, in microseconds.
    pub verify_micros: u128,
    /// Tree nodes.
    pub nodes: usize,
    /// Control (sequence and fallback) nodes.
    pub control_nodes: usize,
    /// Wall-clock time in microseconds.
    pub micros: u128,
}

/// What synthesis returns.
#[derive(Clone, Debug)]
pub struct Synthesis {
    /// The tree.
    pub tree: Tree,
    /// The derived environment assumptions (empty means `true`: nothing is needed).
    pub derived: Vec<Derived>,
    /// Other assumptions that would have served instead of a derived one.
    pub alternatives: Vec<String>,
    /// Figures.
    pub stats: Stats,
}

impl Synthesis {
    /// The derived assumptions as one formula (`true` when there are none).
    #[must_use]
    pub fn derived_formula(&self) -> String {
        if self.derived.is_empty() {
            "true".to_string()
        } else {
            self.derived
                .iter()
                .map(|d| d.formula.as_str())
                .collect::<Vec<_>>()
                .join(" & ")
        }
    }
}

/// Synthesize a tree for `spec`: solve the game under the declared assumptions; in
/// derive mode, if that loses, add the weakest assumptions that make it win. The tree
/// is verified before it is returned: a tree the verifier rejects is an internal error
/// ([`ErrorKind::Unverified`]) naming the spec, never a result.
pub fn synthesize(spec: &Spec) -> Result<Synthesis> {
    let started = Instant::now();
    let declared: Vec<AssumptionPart> = spec.assumptions.iter().map(|a| a.kind.clone()).collect();
    let solved = exact::solve_spec(spec, &declared)?;
    let mut size = solved.size;
    let mut verify_micros = solved.verify_micros;
    let (tree, derived, alternatives) = match (solved.tree, spec.mode) {
        (Some(tree), _) => (tree, Vec::new(), Vec::new()),
        (None, Mode::Strict) => return Err(core::no_solution(spec, &declared, true)?),
        (None, Mode::Derive) => {
            let Some(m) = mine::mine(spec, &declared)? else {
                return Err(core::no_solution(spec, &declared, false)?);
            };
            let all = with_derived(&declared, &m.derived);
            // The last winning check of the pruning was under exactly `all`.
            let again = exact::solve_spec_from(spec, &all, Some(m.solution))?;
            size = again.size;
            verify_micros += again.verify_micros;
            // The game wins under them, but only vacuously: no tree to give.
            let Some(tree) = again.tree else {
                return Err(core::no_solution(spec, &declared, false)?);
            };
            (tree, m.derived, m.alternatives)
        }
    };
    Ok(Synthesis {
        stats: Stats {
            states: spec.world.num_states(),
            world_edges: spec.world.num_edges(),
            positions: size.positions,
            game_edges: size.edges,
            nodes: tree.nodes.len(),
            control_nodes: tree.control_nodes(),
            micros: started.elapsed().as_micros(),
            verify_micros,
        },
        tree,
        derived,
        alternatives,
    })
}

/// An internal error: synthesis produced something it must not return. It carries the
/// spec so that the fault can be reproduced.
pub(crate) fn internal(spec: &Spec, what: &str) -> Error {
    Error::new(
        ErrorKind::Unverified,
        format!(
            "internal error in synthesis of `{}`: {what}; please report it with the spec",
            spec.source.name
        ),
    )
    .with_note(format!("spec:\n{}", spec.source.text))
}

/// What the earlier planner proposes: the assumptions its plan needs, and the
/// alternatives to them.
pub(crate) struct Proposals {
    /// Candidates for derive mode.
    pub derived: Vec<Derived>,
    /// Other assumptions that would have served instead.
    pub alternatives: Vec<String>,
}

/// The earlier planner: fast, but not complete. Derive mode uses the assumptions it
/// proposes as candidates for the exact game, and its explanations where the game finds
/// no solution. Its plan is never made into a tree: the tree comes from the game.
pub(crate) fn heuristic(spec: &Spec) -> Result<Proposals> {
    let space = env_space(spec)?;
    let declared = declared_fairness(spec);
    // A derived promise must not contradict what race states leave the environment:
    // where it does, plan again with the promise counted as declared (a few rounds).
    let mut promises: Vec<BoolExpr> = Vec::new();
    let mut solved = solve(spec, &space, &declared, &promises)?;
    let conflicts = |s: &Solved| {
        s.granted.iter().any(|b| {
            s.c.infos.iter().any(|i| {
                i.forbidden_by.is_none()
                    && !i.races.is_empty()
                    && s.c.space.mask(b, i.label) & i.possible == 0
            })
        })
    };
    for _ in 0..3 {
        if !conflicts(&solved) {
            break;
        }
        promises.extend(solved.granted.iter().cloned());
        solved = solve(spec, &space, &declared, &promises)?;
    }
    if conflicts(&solved) {
        let reason =
            "every plan found needs an environment promise that a race state it uses rules out, \
                      so the assumptions would be contradictory"
                .to_string();
        let mut err = Error::new(
            ErrorKind::Unsatisfiable,
            format!("no behavior tree satisfies the task: {reason}"),
        );
        err.explanation = Some(Box::new(crate::error::Explanation {
            conjunct: "the task".to_string(),
            state: spec.world.state_name(spec.world.initial()),
            reason,
            chain: solved
                .granted
                .iter()
                .map(|b| format!("needs GF {}", b.display(&spec.symbols)))
                .collect(),
            ..Default::default()
        }));
        return Err(err);
    }
    let Solved {
        c,
        granted,
        alternatives,
        races,
    } = solved;

    let mut derived = race_assumptions(spec, &c, &races);
    for b in &granted {
        derived.push(Derived {
            formula: format!("GF {}", wrap(&b.display(&spec.symbols))),
            reason: "the agent may have to wait for it before it can move on toward a goal"
                .to_string(),
            kind: AssumptionPart::Recurrent { b: b.clone() },
        });
    }
    Ok(Proposals {
        derived,
        alternatives,
    })
}

/// What one round of planning settled.
struct Solved {
    c: Constraints,
    granted: Vec<BoolExpr>,
    alternatives: Vec<String>,
    races: HashMap<usize, Race>,
}

/// Choose how races and conditional conjuncts are handled, plan, and derive the fairness
/// promises the plan needs; `promises` are derived promises to respect as if declared.
fn solve(
    spec: &Spec,
    space: &EnvSpace,
    declared: &[Fairness],
    promises: &[BoolExpr],
) -> Result<Solved> {
    let race_ids: Vec<usize> = (0..spec.task.len())
        .filter(|&i| is_race(&spec.task[i].kind))
        .collect();

    // Races: avoid their states where the task allows, otherwise assume the environment
    // does not raise the trigger while the agent is inside. Conditional conjuncts with a
    // trigger only the agent controls: serve them where the task allows, otherwise never
    // trigger them. Plans run in collect mode: a plan that collected no unjustified wait
    // is the plan under the declared assumptions alone.
    let attempt = |h: &Handling| {
        let c = Constraints::new(spec, space.clone(), h);
        let mut found = Vec::new();
        let result = if avoidance_blocks_a_goal(spec, &c) {
            Err(plan::Stuck::Steady)
        } else {
            plan::plan(spec, &c, declared, Some(&mut found))
        };
        (c, result, found)
    };
    let avoidable: Vec<usize> = (0..spec.task.len())
        .filter(|&i| trigger(&spec.task[i].kind).is_some())
        .collect();
    let mut h = Handling {
        races: race_ids.iter().map(|&i| (i, Race::Avoid)).collect(),
        avoided: Vec::new(),
        promises: promises.to_vec(),
    };
    let mut current = attempt(&h);
    if current.1.is_err() && !race_ids.is_empty() {
        h.races.values_mut().for_each(|r| *r = Race::Assume);
        current = attempt(&h);
    }
    if current.1.is_err() && !avoidable.is_empty() {
        // Avoid triggers one more at a time, keeping each that leaves the start usable.
        // If none of that helps, the failure to serve them all is what gets explained.
        for &i in &avoidable {
            h.avoided.push(i);
            let tried = attempt(&h);
            if tried.1.is_ok() {
                current = tried;
                break;
            }
            if !tried.0.allowed(spec.world.initial()) {
                h.avoided.pop();
            }
        }
    }
    // Prefer avoiding race states and serving conditional conjuncts, one at a time.
    for &i in &race_ids {
        if h.races[&i] == Race::Assume {
            h.races.insert(i, Race::Avoid);
            let tried = attempt(&h);
            if tried.1.is_ok() {
                current = tried;
            } else {
                h.races.insert(i, Race::Assume);
            }
        }
    }
    for &i in &avoidable {
        if let Some(k) = h.avoided.iter().position(|&a| a == i) {
            h.avoided.remove(k);
            let tried = attempt(&h);
            if tried.1.is_ok() {
                current = tried;
            } else {
                h.avoided.insert(k, i);
            }
        }
    }
    let races = h.races.clone();
    let (c, result, found) = current;
    if let Err(stuck) = result {
        return Err(explain::explain(spec, &c, &stuck));
    }

    // Fairness: where waits were unjustified, the fewest derived `GF b` that justify
    // them, preferring the plan with the cheapest start.
    let (granted, alternatives) = if found.is_empty() {
        (Vec::new(), Vec::new())
    } else {
        derive_fairness(spec, &c, declared, &found)
    };

    Ok(Solved {
        c,
        granted,
        alternatives,
        races,
    })
}

fn wrap(s: &str) -> String {
    if s.contains(' ') {
        format!("({s})")
    } else {
        s.to_string()
    }
}

/// The relevant valuations, as the game counts them.
fn env_space(spec: &Spec) -> Result<EnvSpace> {
    let declared: Vec<AssumptionPart> = spec.assumptions.iter().map(|a| a.kind.clone()).collect();
    crate::game::arena::env_space(spec, &declared)
}

fn declared_fairness(spec: &Spec) -> Vec<Fairness> {
    spec.assumptions
        .iter()
        .filter_map(|a| match &a.kind {
            AssumptionPart::Recurrent { b } => Some(Fairness::Eventually(b.clone())),
            AssumptionPart::Persistent { b } => Some(Fairness::Persistently(b.clone())),
            AssumptionPart::Transition { b, c } | AssumptionPart::EventualTransition { b, c } => {
                Some(Fairness::Step(b.clone(), c.clone()))
            }
            AssumptionPart::Always { .. } => None,
        })
        .collect()
}

/// The `GF b` that justify every wait the collect-mode plan made, then dropped one at a
/// time while the task stays feasible, always dropping the one whose absence costs
/// least; with the dropped ones as alternatives.
fn derive_fairness(
    spec: &Spec,
    c: &Constraints,
    declared: &[Fairness],
    found: &[Candidate],
) -> (Vec<BoolExpr>, Vec<String>) {
    let mut pool: Vec<BoolExpr> = Vec::new();
    for cand in found {
        let f = c
            .space
            .formula(cand.progress, c.space.full() & !cand.possible);
        if !pool.contains(&f) {
            pool.push(f);
        }
    }
    let with = |set: &[BoolExpr]| {
        let mut fair = declared.to_vec();
        fair.extend(set.iter().cloned().map(Fairness::Eventually));
        plan::plan(spec, c, &fair, None)
    };
    let mut alternatives = Vec::new();
    loop {
        let mut choice: Option<(usize, Plan)> = None;
        for i in 0..pool.len() {
            let rest: Vec<BoolExpr> = pool
                .iter()
                .enumerate()
                .filter(|&(j, _)| j != i)
                .map(|(_, f)| f.clone())
                .collect();
            if let Ok(p) = with(&rest) {
                if choice.as_ref().is_none_or(|(_, q)| p.cost < q.cost) {
                    choice = Some((i, p));
                }
            }
        }
        match choice {
            Some((i, _)) => {
                let dropped = pool.remove(i);
                alternatives.push(format!("GF {}", wrap(&dropped.display(&spec.symbols))));
            }
            None => break,
        }
    }
    if pool.is_empty() {
        // Nothing was needed after all: the dropped candidates replace nothing.
        alternatives.clear();
    }
    (pool, alternatives)
}

/// Whether some goal's states are all forbidden under `c` (so planning must fail): a
/// cheap test that spares a full plan when avoiding a race cannot work.
fn avoidance_blocks_a_goal(spec: &Spec, c: &Constraints) -> bool {
    spec.task.iter().any(|t| match &t.kind {
        TaskPart::Recurrence { q, .. } | TaskPart::Response { q, .. }
            if !constraints::satisfiable(q, c) =>
        {
            false
        }
        TaskPart::Reach { p } | TaskPart::Recurrence { p, .. } | TaskPart::Response { p, .. } => {
            let mut any = false;
            let mut allowed = false;
            for info in &c.infos {
                if p.eval(info.label, 0) {
                    any = true;
                    allowed |= info.forbidden_by.is_none();
                }
            }
            any && !allowed
        }
        _ => false,
    })
}

/// For each race conjunct `G(q -> p)` handled by assumption: the environment does not
/// raise `q` while the agent is in a state where `p` fails (it entered while `q` did
/// not hold). One conjunct per valuation of the agent propositions `q` mentions.
fn race_assumptions(spec: &Spec, c: &Constraints, races: &HashMap<usize, Race>) -> Vec<Derived> {
    let mut ids: Vec<usize> = races
        .iter()
        .filter(|(_, r)| **r == Race::Assume)
        .map(|(i, _)| *i)
        .collect();
    ids.sort_unstable();
    ids.into_iter()
        .flat_map(|i| {
            let labels = c
                .infos
                .iter()
                .filter(|info| info.races.contains(&i))
                .map(|info| info.label);
            race_conjuncts(spec, i, labels, |kind| implied_by_declared(spec, c, kind))
        })
        .collect()
}

/// The race assumptions of every `G(q -> p)` whose `q` names an environment
/// proposition, over every label of the world where `p` fails: the candidates for a spec
/// with more environment propositions than the planner's analysis takes.
pub(crate) fn every_race_assumption(spec: &Spec) -> Vec<Derived> {
    let mut labels: Vec<u64> = (0..spec.world.num_states() as u32)
        .map(|s| spec.world.label(s))
        .collect();
    labels.sort_unstable();
    labels.dedup();
    (0..spec.task.len())
        .filter(|&i| is_race(&spec.task[i].kind))
        .flat_map(|i| {
            let TaskPart::ConditionalSafety { p, .. } = &spec.task[i].kind else {
                return Vec::new();
            };
            let failing = labels.iter().copied().filter(|&l| !p.eval(l, 0));
            race_conjuncts(spec, i, failing, |_| false)
        })
        .collect()
}

/// The race assumptions of conjunct `i` (`G(q -> p)`) over the labels `labels` where
/// the race applies, less those `implied` says a declared assumption implies.
fn race_conjuncts(
    spec: &Spec,
    i: usize,
    labels: impl Iterator<Item = u64>,
    implied: impl Fn(&AssumptionPart) -> bool,
) -> Vec<Derived> {
    let mut out = Vec::new();
    let s0_label = spec.world.label(spec.world.initial());
    let TaskPart::ConditionalSafety { q, p } = &spec.task[i].kind else {
        return out;
    };
    let agent_bits = agent_props(q);
    let mut classes: Vec<u64> = labels.map(|label| label & agent_bits).collect();
    classes.sort_unstable();
    classes.dedup();
    for class in classes {
        let q_here = restrict(q, class, agent_bits);
        let here = literals(class, agent_bits).and(p.clone().not());
        let c_part = BoolExpr::Implies(Box::new(here.clone()), Box::new(q_here.clone().not()));
        let sym = &spec.symbols;
        let starts_here = !p.eval(s0_label, 0) && s0_label & agent_bits == class;
        let (formula, kind) = if starts_here {
            (
                format!("G({})", c_part.display(sym)),
                AssumptionPart::Always { b: c_part },
            )
        } else {
            let b = q_here.clone().not();
            (
                format!("G({} -> X({}))", b.display(sym), c_part.display(sym)),
                AssumptionPart::Transition { b, c: c_part },
            )
        };
        if implied(&kind) {
            continue;
        }
        out.push(Derived {
            formula,
            reason: format!(
                "`{}` is a race: the agent enters `{}` only while `{}` does not hold, and the environment must not raise it while the agent is there",
                spec.task[i].text,
                here.display(sym),
                q_here.display(sym)
            ),
            kind,
        });
    }
    out
}

/// Whether a declared assumption already implies `kind` (checked on every label of the
/// world and every relevant valuation, so no more is derived than needed).
fn implied_by_declared(spec: &Spec, c: &Constraints, kind: &AssumptionPart) -> bool {
    let space = &c.space;
    let holds_everywhere = |f: &dyn Fn(u64, u64) -> bool| {
        c.infos
            .iter()
            .all(|i| (0..space.size()).all(|v| f(i.label, space.valuation(v))))
    };
    spec.assumptions.iter().any(|a| match (&a.kind, kind) {
        (AssumptionPart::Always { b: d }, AssumptionPart::Always { b }) => {
            holds_everywhere(&|l, e| !d.eval(l, e) || b.eval(l, e))
        }
        (AssumptionPart::Always { b: d }, AssumptionPart::Transition { c: next, .. }) => {
            holds_everywhere(&|l, e| !d.eval(l, e) || next.eval(l, e))
        }
        (
            AssumptionPart::Transition { b: db, c: dc },
            AssumptionPart::Transition { b, c: next },
        ) => {
            holds_everywhere(&|l, e| !b.eval(l, e) || db.eval(l, e))
                && holds_everywhere(&|l, e| !dc.eval(l, e) || next.eval(l, e))
        }
        _ => false,
    })
}

fn agent_props(e: &BoolExpr) -> u64 {
    let mut bits = 0u64;
    e.any_prop(&mut |p| {
        if let Prop::Agent(i) = p {
            bits |= 1 << i;
        }
        false
    });
    bits
}

fn literals(class: u64, bits: u64) -> BoolExpr {
    (0..64u16)
        .filter(|i| bits >> i & 1 == 1)
        .map(|i| {
            let lit = BoolExpr::Prop(Prop::Agent(i));
            if class >> i & 1 == 1 {
                lit
            } else {
                lit.not()
            }
        })
        .fold(BoolExpr::Const(true), BoolExpr::and)
}

/// `e` with the agent propositions in `bits` fixed to their values in `label`.
fn restrict(e: &BoolExpr, label: u64, bits: u64) -> BoolExpr {
    match e {
        BoolExpr::Prop(Prop::Agent(i)) if bits >> i & 1 == 1 => {
            BoolExpr::Const(label >> i & 1 == 1)
        }
        BoolExpr::Const(_) | BoolExpr::Prop(_) => e.clone(),
        BoolExpr::Not(a) => restrict(a, label, bits).not(),
        BoolExpr::And(a, b) => restrict(a, label, bits).and(restrict(b, label, bits)),
        BoolExpr::Or(a, b) => restrict(a, label, bits).or(restrict(b, label, bits)),
        BoolExpr::Implies(a, b) => restrict(a, label, bits).not().or(restrict(b, label, bits)),
        BoolExpr::Iff(a, b) => {
            let (a, b) = (restrict(a, label, bits), restrict(b, label, bits));
            match (&a, &b) {
                (BoolExpr::Const(x), _) => {
                    if *x {
                        b
                    } else {
                        b.not()
                    }
                }
                (_, BoolExpr::Const(y)) => {
                    if *y {
                        a
                    } else {
                        a.not()
                    }
                }
                _ => BoolExpr::Iff(Box::new(a), Box::new(b)),
            }
        }
    }
}
