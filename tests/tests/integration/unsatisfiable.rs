//! "No solution" is a result: each class of unsatisfiable task names the conjunct, the
//! state it was checked from and why, and points at the conjunct in the spec.

use bt_synth::error::Explanation;
use bt_synth::{synthesize, Error, ErrorKind};
use bt_tests::inline;

/// A one-row grid spec; `legend` adds to `"#" = ["obstacle"]` and `"." = []`.
fn grid(task: &str, row: &str, legend: &str) -> String {
    let wall = "#".repeat(row.len());
    format!(
        "task = \"{task}\"\n[world]\nkind = \"grid\"\nstart = \"S\"\nmap = \"\"\"\n{wall}\n{row}\n{wall}\n\"\"\"\n\
         [world.legend]\n\"#\" = [\"obstacle\"]\n\".\" = []\n{legend}\n"
    )
}

/// `text` in strict mode, with the environment proposition `alarm`.
fn strict_with_alarm(text: String) -> String {
    text.replace(
        "[world]",
        "environment = [\"alarm\"]\nmode = \"strict\"\n[world]",
    )
}

/// The conjuncts the explanation's chain names as the smallest set with no solution.
fn smallest_set(explanation: &Explanation) -> Option<&str> {
    explanation.chain.iter().find_map(|l| {
        l.strip_prefix("the smallest set of task conjuncts that still has no solution: ")
    })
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
    // No environment: the world alone decides it, and the reason says so.
    assert!(
        e.reason
            .contains("no run of the world from the start (1,1) meets `FG p` together with"),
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

/// A corridor to `D` that needs `door` off to enter, under the declared `G door`.
fn door_kept_shut() -> String {
    grid(
        "G !obstacle & F D & G(door -> X !D)",
        "#S.D#",
        "\"D\" = [\"D\"]",
    )
    .replace(
        "[world]",
        "environment = [\"door\"]\nassumptions = \"G door\"\n[world]",
    )
}

#[test]
fn environment_that_can_block_forever_without_a_derivable_assumption() {
    // The only way into D needs `door` off, and the declared `G door` keeps it on: no
    // derived assumption can contradict a declared one, so there is no solution.
    let text = door_kept_shut();
    let (e, _, msg) = unsat(&text);
    assert_eq!(e.conjunct, "F D");
    assert!(
        e.reason
            .contains("the environment can keep the agent from meeting `F D`"),
        "{msg}"
    );
}

/// Synthesize, expecting no solution; the whole error.
fn unsat_error(text: &str) -> Error {
    let spec = inline("unsat.toml", text);
    let err = synthesize(&spec).expect_err("no solution");
    assert_eq!(err.kind, ErrorKind::Unsatisfiable, "{err}");
    err
}

/// The error's labels as `line:column message`, in order.
fn labels(err: &Error) -> Vec<String> {
    err.labels
        .iter()
        .map(|l| format!("{}:{} {}", l.location.line, l.location.column, l.message))
        .collect()
}

#[test]
fn a_contradiction_labels_the_conjunct_it_contradicts_and_says_what_to_drop() {
    let err = unsat_error(&grid(
        "G A & F !A",
        "#SA.#",
        "\"S\" = [\"A\"]\n\"A\" = [\"A\"]",
    ));
    assert_eq!(err.position().as_deref(), Some("unsat.toml:1:15"));
    assert_eq!(
        labels(&err),
        ["1:9 every state satisfying `!A` violates this"],
        "{err}"
    );
    assert_eq!(
        err.help.as_deref(),
        Some("without `F !A` the task has a solution")
    );
    // The rendering shows both, rustc's way.
    let shown = err.to_string();
    for line in [
        "  |         --- every state satisfying `!A` violates this",
        "  = help: without `F !A` the task has a solution",
    ] {
        assert!(shown.contains(line), "`{line}` missing from:\n{shown}");
    }
}

#[test]
fn an_unreachable_goal_labels_the_safety_conjuncts_that_bound_the_way() {
    let err = unsat_error(&grid("G !obstacle & F D", "#S.#D.#", "\"D\" = [\"D\"]"));
    assert_eq!(
        labels(&err),
        ["1:9 the agent moves only through states allowed by this"],
        "{err}"
    );
    assert_eq!(
        err.help.as_deref(),
        Some("without `F D` the task has a solution")
    );
}

#[test]
fn a_declared_assumption_that_blocks_a_derived_one_is_labelled_with_the_way_out() {
    // As `environment_that_can_block_forever_without_a_derivable_assumption`: derive
    // mode would assume `GF !door`, which the declared `G door` contradicts.
    let text = door_kept_shut();
    let err = unsat_error(&text);
    assert_eq!(
        labels(&err),
        [
            "1:29 in the smallest set of conjuncts with no solution",
            "3:16 what the task needs from the environment contradicts this",
        ],
        "{err}"
    );
    assert_eq!(
        err.help.as_deref(),
        Some("without the declared `G door` derive mode finds a solution (it would assume: GF !door)")
    );
    let chain = &err.explanation.as_ref().expect("an explanation").chain;
    assert_eq!(
        chain.last().map(String::as_str),
        Some("the smallest set of task conjuncts that still has no solution: `F D`, `G(door -> X !D)`")
    );
}

#[test]
fn strict_mode_labels_the_mode_and_the_conjuncts_and_helps_with_the_missing_assumption() {
    let text = strict_with_alarm(grid(
        "G !obstacle & F D & G(alarm -> !D)",
        "#S.D#",
        "\"D\" = [\"D\"]",
    ));
    let err = unsat_error(&text);
    assert_eq!(err.position().as_deref(), Some("unsat.toml:1:23"), "{err}");
    assert_eq!(
        labels(&err),
        [
            "1:29 in the smallest set of conjuncts with no solution",
            "3:8 strict mode derives no assumption",
        ],
        "{err}"
    );
    let help = err.help.as_deref().unwrap_or_default();
    assert!(
        help.starts_with(
            "declare the missing assumption, or use mode = \"derive\" (derive mode would assume: "
        ),
        "{err}"
    );
}

#[test]
fn the_play_fails_the_smallest_unsolvable_set_the_headline_names() {
    // Derive mode's tree passes the `B` race on its way to `C`; the smallest set with no
    // solution is `GF C` with its race, so the play must break that race, not `B`'s.
    let text = strict_with_alarm(grid(
        "G !obstacle & F B & GF C & G(alarm -> !B) & G(alarm -> !C)",
        "#S.B.C#",
        "\"B\" = [\"B\"]\n\"C\" = [\"C\"]",
    ));
    let (explanation, _, err) = unsat(&text);
    assert_eq!(
        smallest_set(&explanation),
        Some("`GF C`, `G(alarm -> !C)`"),
        "{err}"
    );
    let last = explanation.counter_play.last().expect("a play");
    assert!(last.violation, "{err}");
    assert_eq!(last.state, "(1,5)", "the violation is on entering C: {err}");
    assert_eq!(last.env, ["alarm"], "{err}");
}

#[test]
fn a_conjunct_written_twice_is_left_out_of_the_smallest_set_like_any_other() {
    // The smallest set is found on games of some of the conjuncts: which of those
    // repeat an earlier one must be read from those conjuncts, not from the whole task.
    let text = strict_with_alarm(grid(
        "G !obstacle & G !obstacle & F D & G(alarm -> !D)",
        "#S.D#",
        "\"D\" = [\"D\"]",
    ));
    let (explanation, _, err) = unsat(&text);
    assert_eq!(
        smallest_set(&explanation),
        Some("`F D`, `G(alarm -> !D)`"),
        "{err}"
    );
}

#[test]
fn declared_assumptions_no_start_valuation_keeps_are_labelled_and_only_those() {
    let text = grid("G !obstacle & F D", "#S.D#", "\"D\" = [\"D\"]").replace(
        "[world]",
        "environment = [\"door\", \"alarm\"]\nassumptions = [\"GF alarm\", \"G door\", \"G !door\"]\n[world]",
    );
    let err = unsat_error(&text);
    let why = "no valuation at the start keeps this and the other labelled assumptions";
    assert_eq!(
        labels(&err),
        [format!("3:29 {why}"), format!("3:39 {why}")],
        "{err}"
    );
}
