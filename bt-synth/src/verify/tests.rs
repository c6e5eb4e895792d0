//! The verifier on hand-built trees in a three-room world, one behaviour per test: each
//! task part verified when met and caught when not, each assumption form, each kind of
//! vacuity, and bad input rejected without a panic.

use super::*;
use crate::ltl::{parse_assumptions, BoolExpr};
use crate::source::Source;
use crate::tree::{Action, Condition, Entry, Flag, MoveTable, Node, NodeId};

/// `home -forward-> hall -forward-> lab`, and `back` the other way; the environment's
/// `busy` and `door`.
fn spec(task: &str, assumptions: &[&str]) -> Spec {
    spec_with(task, assumptions, &[])
}

/// [`spec`], with more environment propositions `more` after `busy` and `door`.
fn spec_with(task: &str, assumptions: &[&str], more: &[&str]) -> Spec {
    let list: Vec<String> = assumptions.iter().map(|a| format!("{a:?}")).collect();
    let env: Vec<String> = ["busy", "door"]
        .iter()
        .chain(more)
        .map(|e| format!("{e:?}"))
        .collect();
    let text = format!(
        r#"
task = {task:?}
environment = [{}]
assumptions = [{}]
[world]
kind = "explicit"
states = ["home", "hall", "lab"]
actions = ["forward", "back"]
initial = "home"
transitions = [
  {{ from = "home", action = "forward", to = "hall" }},
  {{ from = "hall", action = "forward", to = "lab" }},
  {{ from = "hall", action = "back", to = "home" }},
  {{ from = "lab", action = "back", to = "hall" }},
]
[world.labels]
home = ["home"]
hall = ["hall"]
lab = ["goal"]
"#,
        env.join(", "),
        list.join(", ")
    );
    Spec::parse(Source::new("spec.toml", text)).unwrap()
}

fn declared(spec: &Spec) -> Vec<AssumptionPart> {
    spec.assumptions.iter().map(|a| a.kind.clone()).collect()
}

fn check(spec: &Spec, tree: &Tree) -> Verdict {
    verify(spec, tree, &declared(spec)).unwrap()
}

/// A Boolean formula over the spec's propositions.
fn formula(spec: &Spec, text: &str) -> BoolExpr {
    match parse_assumptions(&format!("G({text})"), &spec.symbols)
        .unwrap()
        .remove(0)
        .kind
    {
        AssumptionPart::Always { b } => b,
        other => panic!("{other:?}"),
    }
}

/// Builds trees node by node.
struct Build<'a> {
    spec: &'a Spec,
    tree: Tree,
}

impl<'a> Build<'a> {
    fn new(spec: &'a Spec) -> Self {
        Build {
            spec,
            tree: Tree::default(),
        }
    }

    fn add(&mut self, n: Node) -> NodeId {
        self.tree.nodes.push(n);
        (self.tree.nodes.len() - 1) as NodeId
    }

    fn cond(&mut self, text: &str) -> NodeId {
        let f = formula(self.spec, text);
        self.add(Node::Condition(Condition::Formula(f)))
    }

    fn seq(&mut self, children: Vec<NodeId>, memory: bool) -> NodeId {
        self.add(Node::Sequence {
            children,
            memory,
            label: String::new(),
        })
    }

    fn fallback(&mut self, children: Vec<NodeId>) -> NodeId {
        self.add(Node::Fallback {
            children,
            memory: false,
            label: String::new(),
        })
    }

    fn flag(&mut self) -> u16 {
        self.tree.flags.push(Flag {
            name: format!("f{}", self.tree.flags.len()),
            doc: String::new(),
        });
        (self.tree.flags.len() - 1) as u16
    }

    /// A `Move`: in each listed state, the first `(action, guard)` whose guard holds.
    fn policy(&mut self, rows: &[(&str, &[(&str, &str)])]) -> NodeId {
        let world = &self.spec.world;
        let ranks = rows.iter().map(|r| r.1.len()).max().unwrap_or(1).max(1) as u8;
        let mut entries = vec![Entry::EMPTY; world.num_states() * ranks as usize];
        for (state, row) in rows {
            let s = (0..world.num_states() as u32)
                .find(|&s| world.state_name(s) == *state)
                .unwrap();
            for (r, (action, guard)) in row.iter().enumerate() {
                let a = world.actions().iter().position(|n| n == action).unwrap() as u8;
                let g = formula(self.spec, guard);
                self.tree.guards.push(g);
                entries[s as usize * ranks as usize + r] = Entry {
                    action: a,
                    guard: (self.tree.guards.len() - 1) as u16,
                };
            }
        }
        let mov = self.tree.moves.len() as u16;
        self.tree.moves.push(MoveTable {
            name: format!("move {mov}"),
            ranks,
            entries,
            value: vec![0; world.num_states()],
        });
        let slots = (0..ranks)
            .map(|rank| {
                let g = self.add(Node::Condition(Condition::Guard { mov, rank }));
                let s = self.add(Node::Action(Action::Step { mov, rank }));
                self.seq(vec![g, s], false)
            })
            .collect();
        self.fallback(slots)
    }

    fn done(mut self, root: NodeId) -> Tree {
        self.tree.root = root;
        self.tree
    }
}

/// A tree that is just one policy.
fn policy(spec: &Spec, rows: &[(&str, &[(&str, &str)])]) -> Tree {
    let mut b = Build::new(spec);
    let root = b.policy(rows);
    b.done(root)
}

const TO_LAB: &[(&str, &[(&str, &str)])] = &[
    ("home", &[("forward", "true")]),
    ("hall", &[("forward", "true")]),
];

fn violated(v: &Verdict) -> &str {
    match v {
        Verdict::Counterexample { counterexample, .. } => &counterexample.conjunct,
        other => panic!("expected a counterexample, got {other:?}"),
    }
}

fn vacuity(v: &Verdict) -> VacuityKind {
    match v {
        Verdict::Vacuous { vacuity, .. } => vacuity.kind,
        other => panic!("expected vacuity, got {other:?}"),
    }
}

#[test]
fn reach_is_verified_or_caught_with_a_lasso() {
    let s = spec("F goal", &[]);
    let v = check(&s, &policy(&s, TO_LAB));
    assert!(v.is_verified(), "{v:?}");
    assert!(v.stats().product_states > 0 && v.stats().env_valuations == 1);

    let stuck = policy(&s, &[("home", &[("stay", "true")])]);
    let v = check(&s, &stuck);
    assert_eq!(violated(&v), "F goal");
    let c = v.counterexample().unwrap();
    assert_eq!(c.kind, ViolationKind::Liveness);
    assert!(c.complete);
    assert!(c.prefix.is_empty());
    assert_eq!(c.cycle.len(), 1);
    assert_eq!(c.cycle[0].state, "home");
    assert_eq!(c.cycle[0].action, "stay");
}

#[test]
fn unavailable_actions_leave_the_agent_in_place() {
    // `back` is not available at home: the agent stays and never reaches the lab.
    let s = spec("F goal", &[]);
    let t = policy(&s, &[("home", &[("back", "true")])]);
    let c = check(&s, &t);
    assert_eq!(violated(&c), "F goal");
    assert_eq!(c.counterexample().unwrap().cycle[0].action, "back");
}

#[test]
fn safety_gives_the_shortest_prefix() {
    let s = spec("G !goal", &[]);
    let v = check(&s, &policy(&s, TO_LAB));
    assert_eq!(violated(&v), "G !goal");
    let c = v.counterexample().unwrap();
    assert_eq!(c.kind, ViolationKind::Safety);
    let states: Vec<&str> = c.prefix.iter().map(|x| x.state.as_str()).collect();
    // home, hall, then the lab, where the cycle (stay) begins.
    assert_eq!(states, ["home", "hall"]);
    assert_eq!(c.cycle[0].state, "lab");
    assert_eq!(c.violation_step, Some(2));
    assert!(c.complete);
    let stay = policy(&s, &[("home", &[("stay", "true")])]);
    assert!(check(&s, &stay).is_verified());
}

#[test]
fn recurrence_and_persistence() {
    let s = spec("GF goal & GF home", &[]);
    let shuttle = &[
        ("home", &[("forward", "true")][..]),
        ("hall", &[("forward", "true")][..]),
        ("lab", &[("back", "true")][..]),
    ];
    // hall always goes forward: home, hall, lab, hall, lab, ... never home again.
    let v = check(&s, &policy(&s, shuttle));
    assert_eq!(violated(&v), "GF home");

    let mut b = Build::new(&s);
    // Memory sequence: go to the lab, then home, in turn.
    let at_lab = b.cond("goal");
    let to_lab = b.policy(TO_LAB);
    let lab = b.fallback(vec![at_lab, to_lab]);
    let at_home = b.cond("home");
    let to_home = b.policy(&[("lab", &[("back", "true")]), ("hall", &[("back", "true")])]);
    let home = b.fallback(vec![at_home, to_home]);
    let root = b.seq(vec![lab, home], true);
    let cycle = b.done(root);
    assert!(check(&s, &cycle).is_verified());

    let s = spec("FG goal", &[]);
    assert!(check(&s, &policy(&s, TO_LAB)).is_verified());
    let v = check(&s, &cycle);
    assert_eq!(violated(&v), "FG goal");
}

#[test]
fn a_reactive_sequence_is_not_a_memory_sequence() {
    let s = spec("GF goal & GF home", &[]);
    let mut b = Build::new(&s);
    let at_lab = b.cond("goal");
    let to_lab = b.policy(TO_LAB);
    let lab = b.fallback(vec![at_lab, to_lab]);
    let at_home = b.cond("home");
    let to_home = b.policy(&[("lab", &[("back", "true")]), ("hall", &[("back", "true")])]);
    let home = b.fallback(vec![at_home, to_home]);
    let root = b.seq(vec![lab, home], false);
    // Leaving the lab makes the first child run again: lab, hall, lab, ...
    assert_eq!(violated(&check(&s, &b.done(root))), "GF home");
}

#[test]
fn response_needs_memory_of_the_trigger() {
    let s = spec("G(busy -> F goal)", &[]);
    // Go to the lab only while busy holds: a one-tick request is forgotten.
    let forgetful = policy(
        &s,
        &[
            ("home", &[("forward", "busy")]),
            ("hall", &[("forward", "busy")]),
        ],
    );
    let v = check(&s, &forgetful);
    assert_eq!(violated(&v), "G(busy -> F goal)");
    assert!(v
        .counterexample()
        .unwrap()
        .reason
        .contains("never holds after"));

    // Monitor: ?(→(goal, clear f), →(busy, set f), true); then ?(→(f, to lab), back home).
    let mut b = Build::new(&s);
    let f = b.flag();
    let g = b.cond("goal");
    let clear = b.add(Node::Action(Action::ClearFlag(f)));
    let met = b.seq(vec![g, clear], false);
    let q = b.cond("busy");
    let set = b.add(Node::Action(Action::SetFlag(f)));
    let trig = b.seq(vec![q, set], false);
    let yes = b.cond("true");
    let monitor = b.fallback(vec![met, trig, yes]);
    let pending = b.add(Node::Condition(Condition::Flag(f)));
    let to_lab = b.policy(TO_LAB);
    let serve = b.seq(vec![pending, to_lab], false);
    let home = b.policy(&[("lab", &[("back", "true")]), ("hall", &[("back", "true")])]);
    let act = b.fallback(vec![serve, home]);
    let root = b.seq(vec![monitor, act], false);
    let tree = b.done(root);
    let v = check(&s, &tree);
    assert!(v.is_verified(), "{v:?}");
    assert_eq!(v.stats().monitor_bits, 1);
    assert!(
        v.stats().tree_memories >= 2,
        "the flag is part of the state"
    );

    // Without the flag set the request is never served.
    let mut broken = tree.clone();
    broken.nodes[trig as usize] = Node::Sequence {
        children: vec![q],
        memory: false,
        label: String::new(),
    };
    assert_eq!(violated(&check(&s, &broken)), "G(busy -> F goal)");
}

#[test]
fn a_trigger_met_at_once_is_not_pending() {
    // The agent sits in the lab; `busy` there is met the same tick.
    let s = spec("F goal & G(busy -> F goal)", &[]);
    assert!(check(&s, &policy(&s, TO_LAB)).is_verified());
}

#[test]
fn next_response_is_checked_on_steps() {
    let s = spec("F goal & G(busy -> X !goal)", &["GF !busy"]);
    let blind = policy(&s, TO_LAB);
    let v = check(&s, &blind);
    assert_eq!(violated(&v), "G(busy -> X !goal)");
    let c = v.counterexample().unwrap();
    let all: Vec<&Step> = c.prefix.iter().chain(&c.cycle).collect();
    let at = c.violation_step.unwrap();
    assert_eq!(all[at].state, "lab");
    assert_eq!(all[at - 1].env, ["busy"], "busy the tick before entering");

    // Forward only when !busy, and out of the lab when busy (staying would be a step
    // into the lab too).
    let careful = policy(
        &s,
        &[
            ("home", &[("forward", "true")]),
            ("hall", &[("forward", "!busy")]),
            ("lab", &[("back", "busy")]),
        ],
    );
    assert!(check(&s, &careful).is_verified());
    // Without the fairness the environment keeps busy forever.
    let unfair = spec("F goal & G(busy -> X !goal)", &[]);
    assert_eq!(violated(&check(&unfair, &careful)), "F goal");
}

#[test]
fn conditional_safety_is_a_race() {
    // The agent enters the lab while !busy; busy may rise while it is there.
    let s = spec("F goal & G(busy -> !goal)", &["GF !busy"]);
    let careful = policy(
        &s,
        &[
            ("home", &[("forward", "true")]),
            ("hall", &[("forward", "!busy")]),
        ],
    );
    let v = check(&s, &careful);
    assert_eq!(violated(&v), "G(busy -> !goal)");
    // Under the race assumption it holds.
    let s = spec(
        "F goal & G(busy -> !goal)",
        &["GF !busy", "G(!busy -> X(goal -> !busy))"],
    );
    assert!(check(&s, &careful).is_verified());
}

#[test]
fn invariance_holds_from_the_trigger_on() {
    let s = spec("G(hall -> G !home)", &[]);
    assert!(check(&s, &policy(&s, TO_LAB)).is_verified());
    let back = policy(
        &s,
        &[
            ("home", &[("forward", "true")]),
            ("hall", &[("back", "true")]),
        ],
    );
    let v = check(&s, &back);
    assert_eq!(violated(&v), "G(hall -> G !home)");
    assert_eq!(v.counterexample().unwrap().violation_step, Some(2));
}

#[test]
fn triggered_recurrence_and_persistence() {
    let s = spec("G(busy -> GF home)", &[]);
    let v = check(&s, &policy(&s, TO_LAB));
    assert_eq!(violated(&v), "G(busy -> GF home)");
    let s = spec("G(busy -> GF home)", &["G !busy"]);
    assert!(check(&s, &policy(&s, TO_LAB)).is_verified());
    let s = spec("G(busy -> FG goal)", &[]);
    assert!(check(&s, &policy(&s, TO_LAB)).is_verified());
    let home = policy(&s, &[]);
    assert_eq!(violated(&check(&s, &home)), "G(busy -> FG goal)");
}

#[test]
fn fairness_lets_the_agent_wait() {
    let wait = &[
        ("home", &[("forward", "true")][..]),
        ("hall", &[("forward", "!busy")][..]),
    ];
    let s = spec("F goal", &["GF !busy"]);
    assert!(check(&s, &policy(&s, wait)).is_verified());
    let s = spec("F goal", &[]);
    assert_eq!(violated(&check(&s, &policy(&s, wait))), "F goal");
    // FG !busy also lets it through; FG busy makes every waiting run fair again.
    let s = spec("F goal", &["FG !busy"]);
    assert!(check(&s, &policy(&s, wait)).is_verified());
    let s = spec("F goal", &["FG(hall -> X !busy)"]);
    assert!(check(&s, &policy(&s, wait)).is_verified());
    let s = spec("F goal", &["FG(home -> X !busy)"]);
    assert_eq!(violated(&check(&s, &policy(&s, wait))), "F goal");
}

#[test]
fn transition_assumptions_see_the_next_state() {
    // busy never holds in the lab, because the environment sees the agent arrive.
    let s = spec("G(busy -> !goal)", &["G(true -> X(goal -> !busy))"]);
    assert!(check(&s, &policy(&s, TO_LAB)).is_verified());
}

#[test]
fn vacuity_no_initial_state() {
    let s = spec("F goal", &["G busy", "G !busy"]);
    let v = check(&s, &policy(&s, TO_LAB));
    assert_eq!(vacuity(&v), VacuityKind::NoInitialState);
}

#[test]
fn vacuity_dead_end() {
    let s = spec("F goal", &["G !goal"]);
    let v = check(&s, &policy(&s, TO_LAB));
    assert_eq!(vacuity(&v), VacuityKind::DeadEnd);
    let why = v.vacuity().unwrap();
    assert!(why.reason.contains("no move at hall"), "{}", why.reason);
    assert_eq!(why.path.last().unwrap().state, "hall");
}

#[test]
fn vacuity_no_fair_run() {
    let s = spec("F goal", &["GF busy", "FG !busy"]);
    let v = check(&s, &policy(&s, TO_LAB));
    assert_eq!(vacuity(&v), VacuityKind::NoFairRun);
    assert!(v
        .vacuity()
        .unwrap()
        .reason
        .contains("the assumptions are unsatisfiable in the closed loop"));
    // A demand on the agent that this tree never meets.
    let s = spec("F goal", &["GF home"]);
    assert_eq!(
        vacuity(&check(&s, &policy(&s, TO_LAB))),
        VacuityKind::NoFairRun
    );
}

#[test]
fn vacuity_no_fair_continuation() {
    // With `door` the agent goes to the lab and stays, where `GF home` can no longer
    // hold; otherwise it stays home. The task is then met only vacuously in the lab.
    let s = spec("G !goal", &["GF home"]);
    let t = policy(
        &s,
        &[
            ("home", &[("forward", "door")]),
            ("hall", &[("forward", "true")]),
        ],
    );
    let v = check(&s, &t);
    // The lab is a real violation of `G !goal`, even though no fair run continues it.
    let c = v.counterexample().unwrap();
    assert!(!c.complete);
    assert!(c.cycle.is_empty());
    let s = spec("G true", &["GF home"]);
    let v = check(&s, &t);
    assert_eq!(vacuity(&v), VacuityKind::NoFairContinuation, "{v:?}");
}

#[test]
fn unread_environment_propositions_are_not_enumerated() {
    let s = spec("F goal", &[]);
    assert_eq!(check(&s, &policy(&s, TO_LAB)).stats().env_valuations, 1);
    let s = spec("F goal", &["GF door"]);
    assert_eq!(check(&s, &policy(&s, TO_LAB)).stats().env_valuations, 2);
}

#[test]
fn bad_trees_are_errors() {
    let s = spec("F goal", &[]);
    let good = policy(&s, TO_LAB);
    let err = |t: &Tree| verify(&s, t, &[]).unwrap_err();
    let mut t = good.clone();
    t.root = 99;
    assert_eq!(err(&t).kind, ErrorKind::Tree);
    let mut t = good.clone();
    t.moves[0].entries.pop();
    assert!(err(&t).message.contains("entries"), "{}", err(&t).message);
    let mut t = good.clone();
    t.moves[0].entries[0].action = 9;
    assert!(err(&t).message.contains("action 9"));
    let mut t = good.clone();
    t.moves[0].entries[0].guard = 9;
    assert!(err(&t).message.contains("guard 9"));
    let mut t = good.clone();
    t.nodes.push(Node::Condition(Condition::Flag(3)));
    assert!(err(&t).message.contains("flag 3"));
    let mut t = good.clone();
    t.nodes[0] = Node::Condition(Condition::Guard { mov: 0, rank: 7 });
    assert!(err(&t).message.contains("slot 7"));
    let mut t = good.clone();
    t.guards[0] = BoolExpr::Prop(crate::ltl::Prop::Env(40));
    assert!(err(&t).message.contains("not declared"));
    let mut t = good.clone();
    let root = t.root as usize;
    if let Node::Fallback { children, .. } = &mut t.nodes[root] {
        children.push(t.root);
    }
    assert!(err(&t).message.contains("twice"));
    // A chain deeper than the limit: rejected before anything recurses.
    let mut deep = Tree {
        nodes: Vec::new(),
        root: 0,
        flags: Vec::new(),
        moves: Vec::new(),
        regions: Vec::new(),
        guards: Vec::new(),
    };
    for i in 0..60_000u16 {
        deep.nodes.push(Node::Sequence {
            children: vec![i + 1],
            memory: false,
            label: String::new(),
        });
    }
    deep.nodes
        .push(Node::Condition(Condition::Formula(BoolExpr::Const(true))));
    assert!(err(&deep).message.contains("deeper"));
    let empty = Tree {
        nodes: Vec::new(),
        ..deep
    };
    assert_eq!(err(&empty).kind, ErrorKind::Tree);
}

#[test]
fn bad_assumptions_and_limits_are_errors() {
    let s = spec("F goal", &[]);
    let t = policy(&s, TO_LAB);
    let bad = AssumptionPart::Recurrent {
        b: BoolExpr::Prop(crate::ltl::Prop::Env(9)),
    };
    assert_eq!(verify(&s, &t, &[bad]).unwrap_err().kind, ErrorKind::Spec);

    // Every environment proposition a spec can declare is read, and the closed loop
    // is explored by class: one here, where the agent never enters `A`.
    let names: Vec<String> = (0..64).map(|i| format!("e{i}")).collect();
    let list: Vec<String> = names.iter().map(|n| format!("{n:?}")).collect();
    let text = format!(
        "task = \"G(({}) -> !A)\"\nenvironment = [{}]\n[world]\nkind = \"grid\"\nmap = \"\"\"\n#S.A#\n\"\"\"\n[world.legend]\n\"#\" = [\"obstacle\"]\n\".\" = []\n\"A\" = [\"A\"]\n",
        names.join(" | "),
        list.join(", ")
    );
    let s = Spec::parse(Source::new("spec.toml", text)).unwrap();
    let t = Tree {
        nodes: vec![Node::Condition(Condition::Formula(BoolExpr::Const(true)))],
        root: 0,
        flags: Vec::new(),
        moves: Vec::new(),
        regions: Vec::new(),
        guards: Vec::new(),
    };
    let v = verify(&s, &t, &[]).unwrap();
    assert!(v.is_verified(), "{v:?}");
    assert_eq!(v.stats().env_valuations, usize::MAX, "2^64, saturated");
    assert_eq!(v.stats().env_classes, 1);
    // Past the limit (no spec gets there: it declares at most 64), the same error as
    // before.
    let symbols = crate::ltl::Symbols {
        agent: Vec::new(),
        env: (0..65).map(|i| format!("e{i}")).collect(),
    };
    let e = super::env::EnvSpace::new((0..65).collect(), &symbols)
        .err()
        .unwrap();
    assert_eq!(e.kind, ErrorKind::NotImplemented);
    assert!(
        e.message.contains("65 environment propositions"),
        "{}",
        e.message
    );
}

#[cfg(feature = "json")]
#[test]
fn verdicts_serialize_with_a_tag() {
    let s = spec("F goal", &[]);
    let v = check(&s, &policy(&s, &[]));
    let json = serde_json::to_value(&v).unwrap();
    assert_eq!(json["verdict"], "counterexample");
    assert_eq!(json["counterexample"]["conjunct"], "F goal");
    assert_eq!(json["counterexample"]["kind"], "liveness");
    assert!(json["stats"]["product_states"].as_u64().unwrap() > 0);
    assert!(v.summary().starts_with("counterexample: `F goal`"));
}

/// The doomed search is skipped only where one valuation held for ever keeps every
/// assumption; where none does, it still finds the positions the environment has
/// doomed itself at.
#[test]
fn doomed_positions_are_searched_unless_one_valuation_keeps_everything() {
    use super::doomed::doomed;
    use super::env::{Assumptions, EnvSpace};
    // `!busy` held for ever keeps both: nothing doomed, without a search.
    let s = spec("F goal", &["G(busy -> X !busy)", "GF !busy"]);
    let parts = declared(&s);
    let env = EnvSpace::new(vec![0, 1], &s.symbols).unwrap();
    assert!(doomed(&s.world, &env, &Assumptions::split(&parts)).is_empty());
    // `G busy` and `GF !busy` cannot both be kept by any run: every position is doomed,
    // which the search (not the shortcut) finds.
    let s = spec("F goal", &["G busy", "GF !busy"]);
    let parts = declared(&s);
    let env = EnvSpace::new(vec![0, 1], &s.symbols).unwrap();
    let found = doomed(&s.world, &env, &Assumptions::split(&parts));
    assert!(!found.is_empty());
    assert!(found.iter().all(|&d| d), "{found:?}");
}

/// `m` one-cell rooms `Rj` below a corridor, walled from each other, and the task
/// `G !obstacle` and `F Rj & G(ej -> X !Rj)` for each, with `GF !ej` declared: the agent waits above a
/// room until `ej` is low. `m` environment propositions, each read only next to its room.
fn rooms(m: usize) -> Spec {
    let chars: Vec<char> = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRTUVWXYZ0123456789"
        .chars()
        .collect();
    let corridor = format!("#S{}#", ".".repeat(2 * m - 2));
    let below: String = (0..2 * m + 1)
        .map(|c| if c % 2 == 1 { chars[c / 2] } else { '#' })
        .collect();
    let task: Vec<String> = (0..m)
        .map(|j| format!("F R{j} & G(e{j} -> X !R{j})"))
        .collect();
    let env: Vec<String> = (0..m).map(|j| format!("\"e{j}\"")).collect();
    let fair: Vec<String> = (0..m).map(|j| format!("\"GF !e{j}\"")).collect();
    let legend: Vec<String> = (0..m)
        .map(|j| format!("\"{}\" = [\"R{j}\"]", chars[j]))
        .collect();
    let text = format!(
        "task = \"G !obstacle & {}\"\nenvironment = [{}]\nassumptions = [{}]\nmode = \"strict\"\n[world]\nkind = \"grid\"\nstart = \"S\"\nmap = \"\"\"\n{corridor}\n{below}\n\"\"\"\n[world.legend]\n\"#\" = [\"obstacle\"]\n\".\" = []\n{}\n",
        task.join(" & "),
        env.join(", "),
        fair.join(", "),
        legend.join("\n")
    );
    Spec::parse(Source::new("rooms.toml", text)).unwrap()
}

/// With 16 and 32 environment propositions the closed loop is explored by class: a
/// synthesized tree verifies, and one whose guards no longer look at `ej` enters a room
/// while `ej` holds.
#[test]
fn many_environment_propositions_are_explored_by_class() {
    for m in [16, 32] {
        let s = rooms(m);
        let syn = crate::synth::synthesize(&s).unwrap();
        let v = verify_synthesis(&s, &syn).unwrap();
        assert!(v.is_verified(), "{m} rooms: {}", v.summary());
        let st = v.stats();
        assert_eq!(st.env_valuations, 1usize << m);
        // A few classes per state where one room's `ej` matters, one elsewhere.
        assert!(
            st.env_classes <= 4 * s.world.num_states(),
            "{m} rooms: {st:?}"
        );
        let mut blind = syn.tree.clone();
        for g in &mut blind.guards {
            *g = BoolExpr::Const(true);
        }
        let v = verify(&s, &blind, &assumptions_of(&s, &syn)).unwrap();
        let c = v
            .counterexample()
            .unwrap_or_else(|| panic!("{m} rooms: {}", v.summary()));
        assert!(c.conjunct.starts_with("G(e"), "{m} rooms: {}", v.summary());
        // The run shows `ej` the tick before it enters `Rj`.
        let all: Vec<&Step> = c.prefix.iter().chain(&c.cycle).collect();
        let at = c.violation_step.unwrap();
        let j = c.conjunct[2..].split(' ').next().unwrap();
        assert!(all[at - 1].env.iter().any(|e| e == j), "{c:?}");
    }
}

/// The classes give the verdicts of enumerating every valuation: random trees in the
/// three-room world, against tasks and assumptions of every form, checked both ways.
#[test]
fn classes_give_the_verdicts_of_enumeration() {
    const TASKS: &[&str] = &[
        "F goal",
        "G !goal",
        "GF goal & GF home",
        "FG goal",
        "G(busy -> F goal)",
        "F goal & G(busy -> X !goal)",
        "F goal & G(busy -> !goal)",
        "G(hall -> G !home)",
        "G(busy -> GF home)",
        "G(door -> FG goal)",
        "GF goal & G(door -> X !hall) & G(busy -> F home)",
        "G(busy & door -> !hall) & F goal",
    ];
    const ASSUMPTIONS: &[&[&str]] = &[
        &[],
        &["GF !busy"],
        &["GF !busy", "G(!busy -> X(goal -> !busy))"],
        &["FG !busy"],
        &["FG(hall -> X !busy)"],
        &["G busy", "GF !busy"],
        &["GF home"],
        &["G(busy -> X !busy)", "GF !busy"],
        &["GF door", "GF !door", "FG !busy"],
        &["G !(busy & door)", "GF busy", "GF door"],
        &["FG door", "GF busy", "G(hall -> X !door)"],
        &["G(door -> X door)", "GF !door"],
    ];
    const GUARDS: &[&str] = &[
        "true",
        "true",
        "busy",
        "!busy",
        "door",
        "!door",
        "busy & !door",
        "busy | door",
    ];
    // Half the cases read 8 propositions, so that the sets are decision diagrams.
    const MORE: &[&str] = &["x0", "x1", "x2", "x3", "x4", "x5"];
    const MORE_GUARDS: &[&str] = &["x0", "!x1 & busy", "x2 | door", "x3 -> x4"];
    const MORE_ASSUMPTIONS: &[&str] = &["G(x0 -> X !x1)", "GF (x2 & x5)", "G !(x3 & x4)"];
    const STATES: &[&str] = &["home", "hall", "lab"];
    const ACTIONS: &[&str] = &["stay", "forward", "back"];
    let mut next = xorshift(0x2545_f491_4f6c_dd1d);
    let (mut verified, mut failed) = (0, 0);
    for case in 0..600 {
        let wide = next(2) == 1;
        let mut assumptions = ASSUMPTIONS[next(ASSUMPTIONS.len())].to_vec();
        let guards: Vec<&str> = if wide {
            assumptions.push(MORE_ASSUMPTIONS[next(MORE_ASSUMPTIONS.len())]);
            GUARDS.iter().chain(MORE_GUARDS).copied().collect()
        } else {
            GUARDS.to_vec()
        };
        let more = if wide { MORE } else { &[] };
        let s = spec_with(TASKS[next(TASKS.len())], &assumptions, more);
        let mut b = Build::new(&s);
        let policy = |b: &mut Build, next: &mut dyn FnMut(usize) -> usize| {
            let rows: Vec<(&str, Vec<(&str, &str)>)> = STATES
                .iter()
                .map(|&st| {
                    let n = 1 + next(2);
                    let row = (0..n)
                        .map(|_| (ACTIONS[next(3)], guards[next(guards.len())]))
                        .collect();
                    (st, row)
                })
                .collect();
            let rows: Vec<(&str, &[(&str, &str)])> =
                rows.iter().map(|(st, r)| (*st, r.as_slice())).collect();
            b.policy(&rows)
        };
        let root = match next(3) {
            0 => policy(&mut b, &mut next),
            1 => {
                let c1 = b.cond(guards[next(guards.len())]);
                let p1 = policy(&mut b, &mut next);
                let f1 = b.fallback(vec![c1, p1]);
                let c2 = b.cond(["goal", "home", "hall & door"][next(3)]);
                let p2 = policy(&mut b, &mut next);
                let f2 = b.fallback(vec![c2, p2]);
                b.seq(vec![f1, f2], next(2) == 1)
            }
            _ => {
                // A flag set on one formula and cleared on another picks the policy.
                let f = b.flag();
                let g = b.cond(["goal", "busy", "door & hall"][next(3)]);
                let clear = b.add(Node::Action(Action::ClearFlag(f)));
                let met = b.seq(vec![g, clear], false);
                let q = b.cond(guards[next(guards.len())]);
                let set = b.add(Node::Action(Action::SetFlag(f)));
                let trig = b.seq(vec![q, set], false);
                let yes = b.cond("true");
                let monitor = b.fallback(vec![met, trig, yes]);
                let pending = b.add(Node::Condition(Condition::Flag(f)));
                let p1 = policy(&mut b, &mut next);
                let serve = b.seq(vec![pending, p1], false);
                let p2 = policy(&mut b, &mut next);
                let act = b.fallback(vec![serve, p2]);
                b.seq(vec![monitor, act], false)
            }
        };
        let tree = b.done(root);
        let parts = declared(&s);
        let by_class = check::run_with(&s, &tree, &parts, false).unwrap();
        let by_valuation = check::run_with(&s, &tree, &parts, true).unwrap();
        assert_eq!(
            outcome(&by_class),
            outcome(&by_valuation),
            "case {case}: {}\n{tree:?}",
            s.task
                .iter()
                .map(|c| c.text.as_str())
                .collect::<Vec<_>>()
                .join(" & ")
        );
        assert!(by_class.stats().product_states <= by_valuation.stats().product_states);
        if by_class.is_verified() {
            verified += 1;
        } else {
            failed += 1;
        }
    }
    // Both verdicts are common, so the comparison means something.
    assert!(
        verified > 30 && failed > 30,
        "{verified} verified, {failed} not"
    );
}

/// What must not depend on exploring by class: the verdict, what is violated and
/// where, and what is vacuous.
fn outcome(v: &Verdict) -> String {
    match v {
        Verdict::Verified { .. } => "verified".into(),
        Verdict::Counterexample {
            counterexample: c, ..
        } => format!(
            "{} {:?} also {:?} at {:?} prefix {} complete {}",
            c.conjunct,
            c.kind,
            c.also_violated,
            c.violation_step,
            c.prefix.len(),
            c.complete
        ),
        Verdict::Vacuous { vacuity, .. } => format!("{:?} {}", vacuity.kind, vacuity.path.len()),
    }
}

/// A seeded pseudo-random choice among `n` (xorshift), for reproducible random cases.
pub(super) fn xorshift(mut seed: u64) -> impl FnMut(usize) -> usize {
    move |n: usize| {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed % n as u64) as usize
    }
}
