//! Properties of synthesis itself: values the agent can guarantee, the weakest derived
//! assumptions, nothing derived when the declared ones suffice.

use bt_tests::{cell, example, has, inline, run, solve, STRATEGIES};

/// Two ways from S to G: a short one through the cell `B`, which the agent may not be
/// in right after `alarm`, and a long one around the wall.
const TWO_WAYS: &str = r##"
task = "G !obstacle & F goal & G(alarm -> X !B)"
environment = ["alarm"]
[world]
kind = "grid"
start = "S"
map = """
#######
#S.B.G#
#.###.#
#.....#
#######
"""
[world.legend]
"#" = ["obstacle"]
"." = []
"B" = ["B"]
"G" = ["goal"]
"##;

/// The tree's move table toward `goal`.
fn move_to_goal(syn: &bt_synth::Synthesis) -> &bt_synth::tree::MoveTable {
    syn.tree
        .moves
        .iter()
        .find(|m| m.name == "Move to goal")
        .expect("a move to the goal")
}

#[test]
fn values_are_what_the_agent_can_guarantee_not_hopeful() {
    let spec = inline("two-ways.toml", TWO_WAYS);
    let syn = solve(&spec);
    // The environment may raise `alarm` whenever the agent is next to B, so the short way
    // (4 moves) is not guaranteed; the long way (8 moves) is, and needs no assumption.
    assert_eq!(syn.derived_formula(), "true");
    let reach = move_to_goal(&syn);
    assert_eq!(reach.value[spec.world.initial() as usize], 8);
    for strategy in STRATEGIES {
        let trace = run(&spec, &syn, strategy, 40, 1);
        assert!(
            trace.iter().all(|t| t.state != cell(&spec, 1, 3)),
            "{strategy:?}: never through B"
        );
        assert!(
            trace.iter().any(|t| t.state == cell(&spec, 1, 5)),
            "{strategy:?}: reaches the goal"
        );
    }
}

#[test]
fn a_declared_assumption_is_not_leaned_on_when_a_guaranteed_way_exists() {
    let spec = inline(
        "two-ways.toml",
        &TWO_WAYS.replace(
            "environment = [\"alarm\"]",
            "environment = [\"alarm\"]\nassumptions = \"GF !alarm\"",
        ),
    );
    let syn = solve(&spec);
    assert_eq!(syn.derived_formula(), "true");
    let reach = move_to_goal(&syn);
    // The long way is guaranteed in 8 moves; the short one would wait on `GF !alarm`
    // for as long as the environment likes, so the strategy keeps the long way.
    assert_eq!(reach.value[spec.world.initial() as usize], 8);
}

#[test]
fn declared_assumptions_that_discharge_the_race_and_the_fairness_derive_nothing() {
    let mut spec = example("paper-example-1");
    let text = spec.source.text.replace(
        "environment = [\"alarm\"]",
        "environment = [\"alarm\"]\nassumptions = \"GF !alarm & G(!alarm -> X((B | C) -> !alarm))\"",
    );
    spec = inline("example-1-declared.toml", &text);
    let syn = solve(&spec);
    assert_eq!(syn.derived_formula(), "true");
}

#[test]
fn example_2_derives_true() {
    assert_eq!(solve(&example("paper-example-2")).derived_formula(), "true");
}

#[test]
fn a_race_assumption_is_not_leaned_on_by_parking_in_c() {
    // With `G(!alarm -> X(C -> !alarm))` derived, a tree that parks in C forever
    // turns it into "the alarm never rises again". The tree steps out and back instead.
    let text = example("paper-example-1").source.text.replace(
        "task = \"G !obstacle & F A & F B & GF C & GF E & GF F & G(alarm -> !B) & G(alarm -> !C)\"",
        "task = \"G !obstacle & GF C & G(alarm -> !C)\"",
    );
    let spec = inline("lean.toml", &text);
    assert_eq!(spec.task.len(), 3, "the task is the replaced one");
    let syn = solve(&spec);
    assert!(
        syn.derived_formula().contains("X(C -> !alarm)"),
        "{}",
        syn.derived_formula()
    );
    for strategy in STRATEGIES {
        let trace = run(&spec, &syn, strategy, 120, 2);
        let in_c: Vec<bool> = trace.iter().map(|t| has(&spec, t.state, "C")).collect();
        let first = in_c.iter().position(|&c| c).expect("reaches C");
        assert!(
            in_c[first..].iter().any(|&c| !c),
            "{strategy:?}: parks in C from tick {first}"
        );
    }
}
