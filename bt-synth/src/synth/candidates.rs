//! The assumptions derive mode may add, in the fragment's forms, read off the task and
//! the world: for every conjunct the environment can break at once (a race `G(q -> p)`,
//! a `G(q -> X p)`, a `G(q -> G p)` with `q` naming the environment), that it does not
//! raise the trigger where the agent cannot answer it; and `GF b` for the waits the
//! agent may need. The game decides which of them are needed ([`super::mine`]).

use crate::ltl::{AssumptionPart, BoolExpr, Prop, TaskPart};
use crate::spec::Spec;

use super::Derived;

/// Why a `GF b` may be needed.
pub(super) const WAIT_REASON: &str =
    "the agent may have to wait for it before it can move on toward a goal";

/// The safety candidates: per conjunct the environment can break at once, and per class
/// of the world's labels (over the agent propositions of its trigger) where the agent
/// cannot meet it, that the environment does not raise the trigger there.
pub(super) fn safety(spec: &Spec) -> Vec<Derived> {
    let labels = world_labels(spec);
    let mut out = Vec::new();
    for (i, c) in spec.task.iter().enumerate() {
        match &c.kind {
            TaskPart::ConditionalSafety { q, p } | TaskPart::Invariance { q, p }
                if q.mentions_env() =>
            {
                let failing = labels.iter().copied().filter(|&l| !p.eval(l, 0));
                out.extend(race(spec, i, q, p, failing));
            }
            TaskPart::NextResponse { q, p } if q.mentions_env() => {
                // Where some state with the label has no move into `p`.
                let stuck: Vec<u64> = (0..spec.world.num_states() as u32)
                    .filter(|&s| spec.world.post(s).all(|t| !p.eval(spec.world.label(t), 0)))
                    .map(|s| spec.world.label(s))
                    .collect();
                out.extend(cornered(spec, i, q, stuck.into_iter()));
            }
            _ => {}
        }
    }
    dedup(out)
}

/// That the environment never raises a trigger at all (weakened by literals, where a
/// part of it is needed). Apart from [`safety`]: two of them may contradict each other.
pub(super) fn never(spec: &Spec) -> Vec<Derived> {
    let mut out = Vec::new();
    for c in &spec.task {
        if let Some(q) = trigger(&c.kind) {
            if q.mentions_env() {
                let kind = AssumptionPart::Always { b: q.clone().not() };
                out.push(Derived {
                    formula: formula(spec, &kind),
                    reason: format!(
                        "the agent cannot meet `{}` against every environment that raises `{}`",
                        c.text,
                        q.display(&spec.symbols)
                    ),
                    kind,
                });
            }
        }
    }
    dedup(out)
}

/// The condition of a conjunct that the environment may raise (`q`, not `true`).
fn trigger(kind: &TaskPart) -> Option<&BoolExpr> {
    match kind {
        TaskPart::Response { q, .. }
        | TaskPart::Recurrence { q, .. }
        | TaskPart::Persistence { q, .. }
        | TaskPart::Invariance { q, .. }
        | TaskPart::NextResponse { q, .. }
        | TaskPart::ConditionalSafety { q, .. } => (*q != BoolExpr::Const(true)).then_some(q),
        _ => None,
    }
}

/// The fairness candidates tried first: per class of labels where some race fails, that
/// every trigger racing there is low infinitely often, and the negation of every
/// environment-only trigger of a goal.
pub(super) fn waits(spec: &Spec) -> Vec<Derived> {
    let mut out = Vec::new();
    for label in world_labels(spec) {
        let mut clear = BoolExpr::Const(true);
        for c in &spec.task {
            if let TaskPart::ConditionalSafety { q, p } | TaskPart::Invariance { q, p } = &c.kind {
                if q.mentions_env() && !p.eval(label, 0) {
                    clear = clear.and(restrict(q, label, agent_props(q)).not());
                }
            }
        }
        if clear != BoolExpr::Const(true) && !clear.mentions_agent() {
            out.push(recurrent(spec, clear));
        }
    }
    for c in &spec.task {
        if let TaskPart::Response { q, .. } | TaskPart::Recurrence { q, .. } = &c.kind {
            if q.mentions_env() && !q.mentions_agent() {
                out.push(recurrent(spec, q.clone().not()));
            }
        }
    }
    dedup(out)
}

/// `GF e` and `GF !e` for every environment proposition the formulas mention.
pub(super) fn literal_waits(spec: &Spec, declared: &[AssumptionPart]) -> Vec<Derived> {
    let mut out = Vec::new();
    for i in crate::game::monitors::mentioned_env(&spec.task, declared) {
        for positive in [false, true] {
            let lit = BoolExpr::Prop(Prop::Env(i));
            out.push(recurrent(spec, if positive { lit } else { lit.not() }));
        }
    }
    out
}

/// `GF b` as a candidate.
fn recurrent(spec: &Spec, b: BoolExpr) -> Derived {
    let kind = AssumptionPart::Recurrent { b };
    Derived {
        formula: formula(spec, &kind),
        reason: WAIT_REASON.to_string(),
        kind,
    }
}

/// An assumption in the spec's ASCII syntax.
pub(super) fn formula(spec: &Spec, kind: &AssumptionPart) -> String {
    let sym = &spec.symbols;
    match kind {
        AssumptionPart::Always { b } => format!("G({})", b.display(sym)),
        AssumptionPart::Recurrent { b } => format!("GF {}", wrap(&b.display(sym))),
        AssumptionPart::Persistent { b } => format!("FG {}", wrap(&b.display(sym))),
        AssumptionPart::Transition { b, c } => {
            format!("G({} -> X({}))", b.display(sym), c.display(sym))
        }
        AssumptionPart::EventualTransition { b, c } => {
            format!("FG({} -> X({}))", b.display(sym), c.display(sym))
        }
    }
}

fn wrap(s: &str) -> String {
    if s.contains(' ') {
        format!("({s})")
    } else {
        s.to_string()
    }
}

/// The distinct labels of the world's states, in increasing order (from the world's
/// label classes, computed once per world: weakening asks for them at every try).
pub(super) fn world_labels(spec: &Spec) -> Vec<u64> {
    let mut labels = spec.world.label_classes().labels().to_vec();
    labels.sort_unstable();
    labels
}

/// The race assumptions of conjunct `i` (`G(q -> p)`, or `G(q -> G p)` whose trigger
/// outside `p` breaks it at once) over the labels `failing` where `p` fails: per class
/// `here` of them, `G(!q -> X(here -> !q))`, or `G(here -> !q)` where the start is in
/// the class (the agent may be there before any move).
fn race(
    spec: &Spec,
    i: usize,
    q: &BoolExpr,
    p: &BoolExpr,
    failing: impl Iterator<Item = u64>,
) -> Vec<Derived> {
    let mut out = Vec::new();
    let s0_label = spec.world.label(spec.world.initial());
    let agent_bits = agent_props(q);
    let mut classes: Vec<u64> = failing.map(|label| label & agent_bits).collect();
    classes.sort_unstable();
    classes.dedup();
    let sym = &spec.symbols;
    for class in classes {
        let q_here = restrict(q, class, agent_bits);
        let here = literals(class, agent_bits).and(p.clone().not());
        let c_part = BoolExpr::Implies(Box::new(here.clone()), Box::new(q_here.clone().not()));
        let starts_here = !p.eval(s0_label, 0) && s0_label & agent_bits == class;
        let kind = if starts_here {
            AssumptionPart::Always { b: c_part }
        } else {
            AssumptionPart::Transition {
                b: q_here.clone().not(),
                c: c_part,
            }
        };
        out.push(Derived {
            formula: formula(spec, &kind),
            reason: format!(
                "`{}` is a race the agent cannot win alone: it enters `{}` only while `{}` does not hold, and the environment must not raise `{}` before the agent can leave",
                spec.task[i].text,
                here.display(sym),
                q_here.display(sym),
                q_here.display(sym)
            ),
            kind,
        });
    }
    out
}

/// For `G(q -> X p)` (conjunct `i`): per class of the labels `stuck` (states with no
/// move into `p`), `G(here -> !q)`.
fn cornered(spec: &Spec, i: usize, q: &BoolExpr, stuck: impl Iterator<Item = u64>) -> Vec<Derived> {
    let bits = agent_props(q) | used_agent_props(spec);
    let mut classes: Vec<u64> = stuck.map(|l| l & bits).collect();
    classes.sort_unstable();
    classes.dedup();
    let sym = &spec.symbols;
    classes
        .into_iter()
        .map(|class| {
            let here = literals(class, bits);
            let q_here = restrict(q, class, agent_props(q));
            let b = BoolExpr::Implies(Box::new(here.clone()), Box::new(q_here.clone().not()));
            let kind = AssumptionPart::Always { b };
            Derived {
                formula: formula(spec, &kind),
                reason: format!(
                    "`{}`: from `{}` the agent has no move that meets it, so the environment must not raise `{}` there",
                    spec.task[i].text,
                    here.display(sym),
                    q_here.display(sym)
                ),
                kind,
            }
        })
        .collect()
}

/// The agent propositions any task conjunct names.
fn used_agent_props(spec: &Spec) -> u64 {
    spec.task
        .iter()
        .flat_map(|c| c.kind.formulas())
        .fold(0, |bits, f| bits | agent_props(f))
}

fn dedup(list: Vec<Derived>) -> Vec<Derived> {
    let mut out: Vec<Derived> = Vec::new();
    for d in list {
        if !out.iter().any(|o| o.kind == d.kind) {
            out.push(d);
        }
    }
    out
}

/// The agent propositions `e` names, as a bitset.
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

/// The conjunction of the agent literals of `class` over the propositions `bits`.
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
