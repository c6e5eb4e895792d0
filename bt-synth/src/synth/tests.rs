//! Derive mode's promises, on the random specs of the property tests (`tests/gen.rs`),
//! checked by code of their own rather than derive mode's: no derived conjunct can be
//! weakened by one literal over its own agent propositions and the environment's; declaring an assumption the
//! environment can keep together with a derived set never loses the solution; and a
//! bounded search over one- and two-conjunct sets finds no keepable set under which the
//! agent wins where derive mode says there is no solution.
//!
//! `BT_MINING_CASES` sets the number of seeds (default 300; the search takes the first
//! tenth of them that have no solution).

use crate::game::tests::{cornered, pair};
use crate::gen;

use super::exact::{keepable_under, wins_under};
use super::{synthesize, with_derived, Synthesis};
use crate::error::ErrorKind;
use crate::ltl::{AssumptionPart, BoolExpr, Prop};
use crate::source::Source;
use crate::spec::{Mode, Spec};

fn seeds() -> u64 {
    std::env::var("BT_MINING_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(300)
}

fn load(seed: u64) -> Spec {
    Spec::parse(Source::new("case.toml", gen::case(seed).text)).expect("the case loads")
}

fn declared(spec: &Spec) -> Vec<AssumptionPart> {
    spec.assumptions.iter().map(|a| a.kind.clone()).collect()
}

/// The agent and environment propositions the task and the declared assumptions name.
fn atoms(spec: &Spec) -> Vec<Prop> {
    let mut out: Vec<Prop> = Vec::new();
    let formulas = spec
        .task
        .iter()
        .flat_map(|c| c.kind.formulas())
        .chain(spec.assumptions.iter().flat_map(|a| a.kind.formulas()));
    for f in formulas {
        f.any_prop(&mut |p| {
            if !out.contains(&p) {
                out.push(p);
            }
            false
        });
    }
    out.sort_by_key(|p| match p {
        Prop::Agent(i) => (0, *i),
        Prop::Env(i) => (1, *i),
    });
    out
}

fn literals(atoms: &[Prop]) -> Vec<BoolExpr> {
    atoms
        .iter()
        .flat_map(|&a| [BoolExpr::Prop(a), BoolExpr::Prop(a).not()])
        .collect()
}

/// Whether `f` and `g` differ at some label of the world and valuation of `env`.
fn differ(spec: &Spec, env: &[u16], f: &BoolExpr, g: &BoolExpr) -> bool {
    (0..spec.world.num_states() as u32).any(|s| {
        let l = spec.world.label(s);
        (0u64..1 << env.len()).any(|v| {
            let e = env
                .iter()
                .enumerate()
                .filter(|&(k, _)| v >> k & 1 == 1)
                .fold(0u64, |acc, (_, &i)| acc | 1 << i);
            f.eval(l, e) != g.eval(l, e)
        })
    })
}

fn env_of(atoms: &[Prop]) -> Vec<u16> {
    atoms
        .iter()
        .filter_map(|p| match p {
            Prop::Env(i) => Some(*i),
            Prop::Agent(_) => None,
        })
        .collect()
}

/// The strictly weaker forms of `kind` by one literal of `lits` (a stronger guard for
/// `G(b -> X c)`, `G(l -> b)` for `G b`, `GF(b | l)` over environment literals).
fn weaker(
    spec: &Spec,
    env: &[u16],
    kind: &AssumptionPart,
    lits: &[BoolExpr],
) -> Vec<AssumptionPart> {
    let f = BoolExpr::Const(false);
    lits.iter()
        .filter_map(|l| match kind {
            AssumptionPart::Transition { b, c } => {
                let g = b.clone().and(l.clone());
                (differ(spec, env, &g, b) && differ(spec, env, &g, &f))
                    .then(|| AssumptionPart::Transition { b: g, c: c.clone() })
            }
            AssumptionPart::Always { b } => {
                let g = BoolExpr::Implies(Box::new(l.clone()), Box::new(b.clone()));
                (differ(spec, env, &g, b) && differ(spec, env, &g, &BoolExpr::Const(true)))
                    .then_some(AssumptionPart::Always { b: g })
            }
            AssumptionPart::Recurrent { b } if !l.mentions_agent() => {
                let g = b.clone().or(l.clone());
                (differ(spec, env, &g, b) && differ(spec, env, &g, &BoolExpr::Const(true)))
                    .then_some(AssumptionPart::Recurrent { b: g })
            }
            _ => None,
        })
        .collect()
}

#[test]
fn no_derived_conjunct_can_be_weakened_by_a_literal() {
    let mut checked = 0;
    let mut failures = Vec::new();
    for seed in 0..seeds() {
        let spec = load(seed);
        let Ok(syn) = synthesize(&spec) else { continue };
        let declared = declared(&spec);
        let env = env_of(&atoms(&spec));
        for (k, d) in syn.derived.iter().enumerate() {
            // Over its own agent propositions and the environment's.
            let mut own: Vec<Prop> = Vec::new();
            for f in d.kind.formulas() {
                f.any_prop(&mut |p| {
                    if matches!(p, Prop::Agent(_)) && !own.contains(&p) {
                        own.push(p);
                    }
                    false
                });
            }
            own.extend(env.iter().map(|&i| Prop::Env(i)));
            for w in weaker(&spec, &env, &d.kind, &literals(&own)) {
                let mut set = syn.derived.clone();
                set[k].kind = w.clone();
                checked += 1;
                if wins_under(&spec, &with_derived(&declared, &set)).expect("solves") {
                    failures.push(format!("seed {seed}: `{}` weakens to {w:?}", d.formula));
                }
            }
        }
    }
    eprintln!("{checked} weakenings checked");
    assert!(checked >= 20, "only {checked} weakenings were checked");
    assert!(
        failures.is_empty(),
        "{} of {checked}:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// The spec with `extra` declared after its own assumptions.
fn declaring(spec: &Spec, extra: &[AssumptionPart]) -> Spec {
    let mut text = spec.source.text.clone();
    let mut all: Vec<String> = spec.assumptions.iter().map(|a| a.text.clone()).collect();
    all.extend(extra.iter().map(|a| super::candidates::formula(spec, a)));
    let line = format!(
        "assumptions = [{}]\n",
        all.iter()
            .map(|a| format!("\"{a}\""))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let kept: Vec<&str> = text
        .lines()
        .filter(|l| !l.starts_with("assumptions"))
        .collect();
    text = format!("{line}{}\n", kept.join("\n"));
    Spec::parse(Source::new("case.toml", text)).expect("the declaring spec loads")
}

/// Assumptions to declare: each derived conjunct, and `GF l` for each environment literal.
fn to_declare(spec: &Spec, syn: &Synthesis) -> Vec<AssumptionPart> {
    let env = env_of(&atoms(spec));
    let mut out: Vec<AssumptionPart> = syn.derived.iter().map(|d| d.kind.clone()).collect();
    for i in env {
        for b in [
            BoolExpr::Prop(Prop::Env(i)),
            BoolExpr::Prop(Prop::Env(i)).not(),
        ] {
            out.push(AssumptionPart::Recurrent { b });
        }
    }
    out
}

#[test]
fn declaring_an_assumption_never_makes_a_solvable_spec_unsolvable() {
    let mut checked = 0;
    let mut failures = Vec::new();
    for seed in 0..seeds() {
        let spec = load(seed);
        let Ok(syn) = synthesize(&spec) else { continue };
        let declared = declared(&spec);
        for a in to_declare(&spec, &syn) {
            let mut all = with_derived(&declared, &syn.derived);
            all.push(a.clone());
            // Only where the derived set still serves and the environment can keep it.
            if !wins_under(&spec, &all).expect("solves")
                || !keepable_under(&spec, &all).expect("solves")
            {
                continue;
            }
            checked += 1;
            let spec2 = declaring(&spec, std::slice::from_ref(&a));
            if let Err(e) = synthesize(&spec2) {
                failures.push(format!(
                    "seed {seed}: declaring {a:?} loses the solution: {e}\n{}",
                    spec2.source.text
                ));
            }
        }
    }
    eprintln!("{checked} declarations checked");
    assert!(checked > 50, "only {checked} declarations were checked");
    assert!(
        failures.is_empty(),
        "{} of {checked}:\n{}",
        failures.len(),
        failures.join("\n\n")
    );
}

/// The one-conjunct assumption sets of the bounded search over `atoms`: `G(a -> e)`,
/// `G(b -> X(a -> e))` and `GF e`, with `a`, `b` a literal or `true` and `e` an
/// environment literal.
fn one_conjunct_sets(atoms: &[Prop]) -> (Vec<AssumptionPart>, Vec<AssumptionPart>) {
    let all = literals(atoms);
    let agent: Vec<BoolExpr> = all.iter().filter(|l| !l.mentions_env()).cloned().collect();
    let env: Vec<BoolExpr> = all.iter().filter(|l| l.mentions_env()).cloned().collect();
    let guards: Vec<BoolExpr> = std::iter::once(BoolExpr::Const(true))
        .chain(all.clone())
        .collect();
    let heres: Vec<BoolExpr> = std::iter::once(BoolExpr::Const(true))
        .chain(agent)
        .collect();
    let imp = |a: &BoolExpr, e: &BoolExpr| match a {
        BoolExpr::Const(true) => e.clone(),
        _ => BoolExpr::Implies(Box::new(a.clone()), Box::new(e.clone())),
    };
    let mut safety = Vec::new();
    for e in &env {
        for a in &guards {
            safety.push(AssumptionPart::Always { b: imp(a, e) });
        }
        for b in &guards {
            for a in &heres {
                safety.push(AssumptionPart::Transition {
                    b: b.clone(),
                    c: imp(a, e),
                });
            }
        }
    }
    let fair = env
        .iter()
        .map(|e| AssumptionPart::Recurrent { b: e.clone() })
        .collect();
    (safety, fair)
}

#[test]
fn no_small_keepable_assumption_set_wins_where_derive_mode_finds_none() {
    let mut searched = 0;
    let mut failures = Vec::new();
    for seed in 0..seeds() {
        if searched * 10 >= seeds() {
            break;
        }
        let spec = load(seed);
        let atoms = atoms(&spec);
        if env_of(&atoms).is_empty() {
            continue;
        }
        match synthesize(&spec) {
            Err(e) if e.kind == ErrorKind::Unsatisfiable => {}
            _ => continue,
        }
        searched += 1;
        let declared = declared(&spec);
        let (safety, fair) = one_conjunct_sets(&atoms);
        let mut sets: Vec<Vec<AssumptionPart>> = safety
            .iter()
            .chain(&fair)
            .map(|a| vec![a.clone()])
            .collect();
        for s in &safety {
            for f in &fair {
                sets.push(vec![s.clone(), f.clone()]);
            }
        }
        for set in sets {
            let mut all = declared.clone();
            all.extend(set.iter().cloned());
            if !wins_under(&spec, &all).expect("solves")
                || !keepable_under(&spec, &all).expect("solves")
            {
                continue;
            }
            let mut strict = declaring(&spec, &set);
            strict.mode = Mode::Strict;
            if synthesize(&strict).is_ok() {
                failures.push(format!(
                    "seed {seed}: {set:?} serves\n{}",
                    strict.source.text
                ));
                break;
            }
        }
    }
    eprintln!("{searched} no-solution specs searched");
    assert!(searched >= 3, "only {searched} specs were searched");
    assert!(
        failures.is_empty(),
        "{} of {searched}:\n{}",
        failures.len(),
        failures.join("\n\n")
    );
}

/// `spec` with its task replaced by the conjuncts `keep` (by text), in strict mode.
fn with_task(spec: &Spec, keep: &[&str]) -> Spec {
    let task = format!("task = \"{}\"", keep.join(" & "));
    let text: Vec<String> = spec
        .source
        .text
        .lines()
        .map(|l| {
            if l.starts_with("task") {
                task.clone()
            } else {
                l.to_string()
            }
        })
        .collect();
    let mut s = Spec::parse(Source::new("case.toml", text.join("\n") + "\n")).expect("loads");
    s.mode = Mode::Strict;
    s
}

/// Whether strict mode gives a tree for `spec` that the verifier accepts.
fn solvable(spec: &Spec) -> bool {
    synthesize(spec)
        .is_ok_and(|syn| crate::verify::verify_synthesis(spec, &syn).is_ok_and(|v| v.is_verified()))
}

/// The backticked names in `s`, in order.
fn quoted(s: &str) -> Vec<&str> {
    s.split('`').skip(1).step_by(2).collect()
}

/// Every fact a no-solution message states, checked on the spec: the smallest set is
/// unsolvable and each of its conjuncts needed, a start that violates, a goal that
/// contradicts a `G p`, a goal state unreachable through the allowed states (by a
/// search of its own), "no run" only without environment propositions and "the
/// environment can keep" only with them, and the help's drop really solves the task.
#[test]
fn every_fact_a_no_solution_message_states_is_true() {
    let mut explained = 0;
    let mut failures: Vec<String> = Vec::new();
    for seed in 0..seeds() {
        let spec = load(seed);
        let Err(err) = synthesize(&spec) else {
            continue;
        };
        if err.kind != ErrorKind::Unsatisfiable {
            continue;
        }
        explained += 1;
        let mut fail = |what: String| {
            failures.push(format!("seed {seed}: {what}\n{err}\n{}", spec.source.text))
        };
        let ex = err.explanation.as_deref().expect("explained");
        let texts: Vec<&str> = spec.task.iter().map(|c| c.text.as_str()).collect();
        let world = &spec.world;
        let s0 = world.initial();
        let env_say =
            !crate::game::monitors::mentioned_env(&spec.task, &declared(&spec)).is_empty();
        // The smallest set, and each of its conjuncts needed.
        if let Some(line) = ex
            .chain
            .iter()
            .find(|l| l.starts_with("the smallest set of task conjuncts"))
        {
            let core: Vec<&str> = quoted(line);
            if solvable(&with_task(&spec, &core)) {
                fail(format!("the set {core:?} has a solution"));
            }
            for i in 0..core.len() {
                let rest: Vec<&str> = core
                    .iter()
                    .enumerate()
                    .filter(|&(j, _)| j != i)
                    .map(|(_, c)| *c)
                    .collect();
                if !rest.is_empty() && !solvable(&with_task(&spec, &rest)) {
                    fail(format!("`{}` is not needed in {core:?}", core[i]));
                }
            }
        }
        let reason = ex.reason.as_str();
        let conjunct = |text: &str| spec.task.iter().find(|c| c.text == text).map(|c| &c.kind);
        if reason.starts_with("the start state") {
            let named = quoted(reason);
            match named.first().and_then(|t| conjunct(t)) {
                Some(crate::ltl::TaskPart::Safety { p }) if !p.eval(world.label(s0), 0) => {}
                _ => fail(format!("the start does not violate {named:?}")),
            }
        } else if reason.contains("contradicts") {
            let named = quoted(reason);
            let (Some(goal), Some(crate::ltl::TaskPart::Safety { p: q })) = (
                named.first().and_then(|t| conjunct(t)),
                named.get(1).and_then(|t| conjunct(t)),
            ) else {
                fail(format!("no goal and `G p` in {named:?}"));
                continue;
            };
            let p = goal
                .formulas()
                .last()
                .copied()
                .cloned()
                .expect("a goal condition");
            let meets: Vec<u32> = (0..world.num_states() as u32)
                .filter(|&s| p.eval(world.label(s), 0))
                .collect();
            if meets.is_empty() || meets.iter().any(|&s| q.eval(world.label(s), 0)) {
                fail("the goal does not contradict the `G p`".into());
            }
        } else if reason.starts_with("no state satisfying") {
            let named = quoted(reason);
            let p = conjunct(&ex.conjunct)
                .and_then(|k| k.formulas().last().copied().cloned())
                .expect("a goal");
            let fences: Vec<BoolExpr> = named[1..]
                .iter()
                .filter_map(|t| match conjunct(t) {
                    Some(crate::ltl::TaskPart::Safety { p }) => Some(p.clone()),
                    _ => None,
                })
                .collect();
            if fences.len() + 1 != named.len() {
                fail(format!("not every name of {named:?} is a `G p`"));
            }
            let ok = |s: u32| fences.iter().all(|f| f.eval(world.label(s), 0));
            let mut seen = vec![false; world.num_states()];
            let mut stack = vec![s0];
            seen[s0 as usize] = true;
            while let Some(s) = stack.pop() {
                if p.eval(world.label(s), 0) {
                    fail(format!(
                        "state {} satisfies the goal and is reachable",
                        world.state_name(s)
                    ));
                    break;
                }
                for t in 0..world.num_states() as u32 {
                    let edge = (0..world.actions().len() as u8).any(|a| world.tau(s, a) == Some(t));
                    if edge && ok(t) && !seen[t as usize] {
                        seen[t as usize] = true;
                        stack.push(t);
                    }
                }
            }
        } else if reason.contains("cannot both hold") {
            // `GF a` and `GF b`: from the reachable `a` states no `b` state is reachable.
            let named = quoted(reason);
            let goal = |t: &str| conjunct(t).and_then(|k| k.formulas().last().copied().cloned());
            let (Some(a), Some(b)) = (goal(named[0]), goal(named[1])) else {
                fail(format!("no goals in {named:?}"));
                continue;
            };
            let fences: Vec<BoolExpr> = named[4..]
                .iter()
                .filter_map(|t| match conjunct(t) {
                    Some(crate::ltl::TaskPart::Safety { p }) => Some(p.clone()),
                    _ => None,
                })
                .collect();
            let ok = |s: u32| fences.iter().all(|f| f.eval(world.label(s), 0));
            let succ = |s: u32| -> Vec<u32> {
                (0..world.actions().len() as u8)
                    .filter_map(|a| world.tau(s, a))
                    .filter(|&t| ok(t))
                    .collect()
            };
            let closure = |from: Vec<u32>| {
                let mut seen = vec![false; world.num_states()];
                let mut stack = from;
                for &s in &stack {
                    seen[s as usize] = true;
                }
                while let Some(s) = stack.pop() {
                    for t in succ(s) {
                        if !seen[t as usize] {
                            seen[t as usize] = true;
                            stack.push(t);
                        }
                    }
                }
                seen
            };
            let start = closure(vec![s0]);
            let at_a: Vec<u32> = (0..world.num_states() as u32)
                .filter(|&s| start[s as usize] && a.eval(world.label(s), 0))
                .collect();
            let after = closure(at_a);
            if (0..world.num_states() as u32)
                .any(|s| after[s as usize] && b.eval(world.label(s), 0))
            {
                fail("a `b` state is reachable from an `a` state".into());
            }
        } else if reason.starts_with("no run of the world") {
            if env_say {
                fail("\"no run\" where the environment has propositions".into());
            }
        } else if reason.starts_with("the environment can keep") {
            if !env_say {
                fail("\"the environment can keep\" with no environment propositions".into());
            }
        } else if !reason.starts_with("under the declared assumptions the agent cannot win") {
            fail(format!("a reason this test does not know: {reason}"));
        }
        if let Some(help) = &err.help {
            if let Some(rest) = help.strip_prefix("without `") {
                let dropped = rest.split('`').next().unwrap_or_default();
                let keep: Vec<&str> = texts.iter().copied().filter(|t| *t != dropped).collect();
                if !keep.is_empty() && !solvable(&with_task(&spec, &keep)) {
                    fail(format!("without `{dropped}` the task has no solution"));
                }
            }
        }
    }
    eprintln!("{explained} no-solution messages checked");
    assert!(
        explained >= seeds() / 10,
        "only {explained} no-solution verdicts"
    );
    assert!(
        failures.is_empty(),
        "{} of {explained}:\n{}",
        failures.len(),
        failures.join("\n\n")
    );
}

/// Derive mode (the default) on a spec small enough to mine by hand: `task` over the
/// one environment proposition `env` on the explicit `world`, nothing declared.
fn derive(task: &str, env: &str, world: &str) -> Synthesis {
    let text = format!("task = {task:?}\nenvironment = [{env:?}]\n{world}");
    let spec = Spec::parse(Source::new("case.toml", text)).expect("the case loads");
    assert_eq!(spec.mode, Mode::Derive);
    synthesize(&spec).expect("derive mode finds a solution")
}

#[test]
fn a_wait_alone_derives_a_recurrence() {
    // `s0 <-> s1 (g)`.
    let syn = derive("GF g & G(e -> X !g)", "e", &pair("g"));
    // g may be entered only from e low, and e high for ever keeps the agent out: it must
    // fall again and again, and nothing else is needed (the agent waits in s0 and leaves
    // g when e rises). Every state can step into `!g`, so no `G` candidate arises, and
    // `GF e` (the other literal wait) loses to e held high: no alternative.
    assert_eq!(syn.derived_formula(), "GF !e");
    assert!(syn.alternatives.is_empty(), "{:?}", syn.alternatives);
}

#[test]
fn a_cornered_start_derives_an_always() {
    // s2, the start, has no move into p; s1 has one, and shares s2's label (`!p`).
    let syn = derive("G(q -> X p)", "q", &cornered());
    // q at the start in s2 loses at once, and only a `G b` binds the start's valuation:
    // b must rule out q at s2's label, which s1 shares, and a `G(l -> b)` over p or q is
    // either the same or trivial.
    assert_eq!(syn.derived_formula(), "G(!p -> !q)");
}
