//! "No solution" is a result: each class of unsatisfiable task names the conjunct, the
//! state it was checked from and why, and points at the conjunct in the spec.

use bt_synth::synthesize;
use bt_synth::ErrorKind;
use bt_synth::Explanation;
use bt_tests::inline;

/// A one-row grid spec; `legend` adds to `"#" = ["obstacle"]` and `"." = []`.
fn grid(task: &str, row: &str, legend: &str) -> String {
    let wall = "#".repeat(row.len());
    format!(
        "task = \"{task}\"\n[world]\nkind = \"grid\"\nstart = \"S\"\nmap = \"\"\"\n{wall}\n{row}\n{wall}\n\"\"\"\n\
         [world.legend]\n\"#\" = [\"obstacle\"]\n\".\" = []\n{legend}\n"
    )
}

/// Synthesize, expecting no solution; returns the explanation and the error's position.
fn unsat(text: &str) -> (Explanation, String, String) {
    let spec = inline("unsat.toml", text);
    let err = match synthesize(&spec) {
        Ok(s) => panic!(
            "expected no solution, got:\n{}",
            s.tree.to_text(&spec.symbols)
        ),
        Err(e) => e,
    };
    assert_eq!(err.kind, ErrorKind::Unsatisfiable, "{err}");
    let explanation = *err.explanation.clone().expect("an explanation");
    assert!(!explanation.chain.is_empty(), "a chain of reasoning");
    (
        explanation,
        err.position().expect("a location"),
        err.to_string(),
    )
}

#[test]
fn start_state_violating_a_safety_conjunct() {
    let (e, at, msg) = unsat(&grid(
        "F A & G !hot",
        "#SA.#",
        "\"S\" = [\"hot\"]\n\"A\" = [\"A\"]",
    ));
    assert_eq!(e.conjunct, "G !hot");
    assert_eq!(e.state, "(1,1)");
    assert!(
        e.reason.contains("the start state (1,1) violates `G !hot`"),
        "{msg}"
    );
    // Line 1, column 15: the conjunct inside the task string.
    assert_eq!(at, "unsat.toml:1:15");
}

#[test]
fn reach_target_unreachable_through_allowed_states() {
    let (e, at, msg) = unsat(&grid("G !obstacle & F D", "#S.#D.#", "\"D\" = [\"D\"]"));
    assert_eq!(e.conjunct, "F D");
    assert!(
        e.reason.contains("no state satisfying `D` is reachable from the start (1,1) through states allowed by `G !obstacle`"),
        "{msg}"
    );
    assert_eq!(at, "unsat.toml:1:23");
}

#[test]
fn recurrence_target_unreachable() {
    let (e, _, msg) = unsat(&grid("G !obstacle & GF D", "#S.#D.#", "\"D\" = [\"D\"]"));
    assert_eq!(e.conjunct, "GF D");
    assert!(
        e.reason.contains("no state satisfying `D` is reachable"),
        "{msg}"
    );
}

#[test]
fn two_recurrence_targets_that_cannot_reach_each_other() {
    // The `>` cell can be entered only by an east move: E is a dead end.
    let (e, _, msg) = unsat(&grid(
        "G !obstacle & GF C & GF E",
        "#SC.>.E#",
        "\"C\" = [\"C\"]\n\"E\" = [\"E\"]\n\">\" = { labels = [], enter = [\"east\"] }",
    ));
    assert_eq!(e.conjunct, "GF C");
    assert!(
        e.reason.contains("`GF E` and `GF C` cannot both hold"),
        "{msg}"
    );
    assert!(
        e.reason
            .contains("no state satisfying `C` is reachable from a state satisfying `E`"),
        "{msg}"
    );
}

#[test]
fn persistence_with_no_region_where_the_recurrences_can_be_visited() {
    // A and B lie in two p regions joined only through an x cell (not p).
    let (e, _, msg) = unsat(&grid(
        "G !obstacle & FG p & GF A & GF B",
        "#Sa..x..b#",
        "\"S\" = [\"p\"]\n\"a\" = [\"A\", \"p\"]\n\"b\" = [\"B\", \"p\"]\n\"x\" = []\n\".\" = [\"p\"]",
    )
    .replace("\".\" = []\n", ""));
    assert_eq!(e.conjunct, "FG p");
    assert!(
        e.reason.contains(
            "no region of states satisfying `p` lets the agent visit `GF A` and `GF B` forever"
        ),
        "{msg}"
    );
}

#[test]
fn contradictory_conjuncts() {
    let (e, _, msg) = unsat(&grid(
        "G A & F !A",
        "#SA.#",
        "\"S\" = [\"A\"]\n\"A\" = [\"A\"]",
    ));
    assert_eq!(e.conjunct, "F !A");
    assert!(
        e.reason
            .contains("`F !A` contradicts `G A`: every state satisfying `!A` violates it"),
        "{msg}"
    );
}

#[test]
fn environment_that_can_block_forever_without_a_derivable_assumption() {
    // The only way into D needs `door` off, and the declared `G door` keeps it on: no
    // derived assumption can contradict a declared one, so there is no solution.
    let text = grid(
        "G !obstacle & F D & G(door -> X !D)",
        "#S.D#",
        "\"D\" = [\"D\"]",
    )
    .replace(
        "[world]",
        "environment = [\"door\"]\nassumptions = \"G door\"\n[world]",
    );
    let (e, _, msg) = unsat(&text);
    assert_eq!(e.conjunct, "F D");
    assert!(
        e.reason
            .contains("the environment can keep the agent from meeting `F D`"),
        "{msg}"
    );
}
