//! A spec and a hand-built tree over many environment propositions and flags, for the
//! tests of every part that passes valuations and flags on (simulator, code generator,
//! exports): synthesis and the verifier have their own limits on the propositions a
//! spec's formulas mention, and this tree reads every declared one.

use super::{Action, Condition, Entry, Flag, MoveTable, Node, NodeId, Tree};
use crate::ltl::{BoolExpr, Prop};
use crate::{Source, Spec};

/// A corridor `S...A` with `props` environment propositions `e0`, `e1`, ..., the task
/// `G !obstacle & F A` and the declared `assumptions`.
pub(crate) fn spec(props: usize, assumptions: &[&str]) -> Spec {
    let names: Vec<String> = (0..props).map(|i| format!("\"e{i}\"")).collect();
    let assumptions: Vec<String> = assumptions.iter().map(|a| format!("\"{a}\"")).collect();
    let text = format!(
        "task = \"G !obstacle & F A\"\nenvironment = [{}]\nassumptions = [{}]\n\
         [world]\nkind = \"grid\"\n\
         map = \"\"\"\n#######\n#S...A#\n#######\n\"\"\"\n[world.legend]\n\
         \"#\" = [\"obstacle\"]\n\".\" = []\n\"A\" = [\"A\"]\n",
        names.join(", "),
        assumptions.join(", ")
    );
    Spec::parse(Source::new("wide.toml", text)).expect("the wide spec parses")
}

/// A tree over `spec`'s environment propositions with one flag per proposition: a
/// memory sequence that, for each proposition `e_i`, toggles flag `i` where `e_i` holds
/// (a fallback of `!e_i`, "flag `i` is set, clear it" and "set it"), then moves east where
/// some `e_2j` holds and `e_2j+1` does not (one guard that reads every proposition).
pub(crate) fn tree(spec: &Spec) -> Tree {
    let n = spec.symbols.env.len();
    let env = |i: usize| BoolExpr::Prop(Prop::Env(i as u16));
    let mut nodes = Vec::new();
    let mut push = |node: Node| {
        nodes.push(node);
        (nodes.len() - 1) as NodeId
    };
    let mut children = Vec::new();
    for i in 0..n {
        let flag = i as u16;
        let quiet = push(Node::Condition(Condition::Formula(env(i).not())));
        let set = push(Node::Condition(Condition::Flag(flag)));
        let clear = push(Node::Action(Action::ClearFlag(flag)));
        let toggle_off = push(Node::Sequence {
            children: vec![set, clear],
            memory: false,
            label: format!("clear flag {i}"),
        });
        let toggle_on = push(Node::Action(Action::SetFlag(flag)));
        children.push(push(Node::Fallback {
            children: vec![quiet, toggle_off, toggle_on],
            memory: false,
            label: format!("toggle on e{i}"),
        }));
    }
    let guard = push(Node::Condition(Condition::Guard { mov: 0, rank: 0 }));
    let step = push(Node::Action(Action::Step { mov: 0, rank: 0 }));
    let slot = push(Node::Sequence {
        children: vec![guard, step],
        memory: false,
        label: "slot 0".to_string(),
    });
    children.push(push(Node::Fallback {
        children: vec![slot],
        memory: false,
        label: "Move east".to_string(),
    }));
    let root = push(Node::Sequence {
        children,
        memory: true,
        label: "toggle, then move".to_string(),
    });
    // `(e0 & !e1) | (e2 & !e3) | ...`: its value can turn on any one proposition.
    let pairs = (0..n)
        .step_by(2)
        .map(|i| match i + 1 < n {
            true => env(i).and(env(i + 1).not()),
            false => env(i),
        })
        .fold(BoolExpr::Const(false), BoolExpr::or);
    let states = spec.world.num_states();
    let east = spec
        .world
        .actions()
        .iter()
        .position(|a| a == "east")
        .expect("a grid has east") as u8;
    Tree {
        nodes,
        root,
        flags: (0..n)
            .map(|i| Flag {
                name: format!("e{i}*"),
                doc: format!("e{i} held an odd number of times"),
            })
            .collect(),
        moves: vec![MoveTable {
            name: "Move east".to_string(),
            ranks: 1,
            entries: vec![
                Entry {
                    action: east,
                    guard: 0,
                };
                states
            ],
            value: vec![u32::MAX; states],
        }],
        regions: Vec::new(),
        guards: vec![pairs],
    }
}
