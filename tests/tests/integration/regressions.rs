//! Specs that property tests, soaks, fuzzing or the referee found answered wrongly, each
//! with what must hold for it.

use std::path::Path;

use bt_synth::synthesize;
use bt_synth::{ErrorKind, Spec};

fn load(name: &str) -> Spec {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("regressions")
        .join(name);
    Spec::load(&path).unwrap_or_else(|e| panic!("{name}: {e}"))
}

#[test]
fn a_race_at_the_start_is_not_assumed_away_against_a_declared_promise() {
    let err = synthesize(&load("race-at-start-with-fairness.toml")).expect_err("no solution");
    assert_eq!(err.kind, ErrorKind::Unsatisfiable, "{err}");
    assert_eq!(err.explanation.expect("explained").conjunct, "G(!e1 -> r3)");
}

#[test]
fn a_race_is_not_assumed_away_against_a_declared_eventual_transition() {
    // Meeting `G(!e0 -> false)` needs `e0` at every tick; with the declared
    // `FG(r3 -> X !e0)` no such assumption can be kept against an agent that keeps
    // visiting r3, so nothing keepable can be derived (derived assumptions must be
    // keepable whatever the agent does): `G e0` is not an answer.
    let err = synthesize(&load("race-against-eventual-transition.toml")).expect_err("no solution");
    assert_eq!(err.kind, ErrorKind::Unsatisfiable, "{err}");
}

#[test]
fn a_derived_promise_never_contradicts_a_declared_persistence() {
    let err =
        synthesize(&load("derived-against-declared-persistence.toml")).expect_err("no solution");
    assert_eq!(err.kind, ErrorKind::Unsatisfiable, "{err}");
    assert_eq!(err.explanation.expect("explained").conjunct, "F r3");
}

#[test]
fn races_assumed_away_together_never_leave_the_environment_nothing() {
    let err = synthesize(&load("two-races-at-start.toml")).expect_err("no solution");
    assert_eq!(err.kind, ErrorKind::Unsatisfiable, "{err}");
}

#[test]
fn a_response_the_steady_region_cannot_serve_is_served_on_the_way_in() {
    let spec = load("response-served-on-entry.toml");
    let syn = synthesize(&spec).expect("solvable: s0 -> s1 -> s3, then stay");
    let verdict = bt_synth::verify::verify_synthesis(&spec, &syn).expect("verifiable");
    assert!(verdict.is_verified(), "{verdict:?}");
    assert_eq!(syn.derived_formula(), "true");
}

/// Small specs where a reach, an invariance and a race guard interact, and what the
/// game answers.
#[test]
fn an_invariance_whose_trigger_is_never_met_does_not_block_a_reach() {
    let spec = load("invariance-never-triggered.toml");
    for mode in [bt_synth::Mode::Strict, bt_synth::Mode::Derive] {
        let mut spec = spec.clone();
        spec.mode = mode;
        let syn = synthesize(&spec).expect("solvable: step east and stay");
        assert_eq!(syn.derived_formula(), "true");
    }
}

#[test]
fn waiting_for_a_one_tick_event_then_stepping_in_and_out() {
    let mut spec = load("wait-step-in-step-out.toml");
    spec.mode = bt_synth::Mode::Strict;
    let syn = synthesize(&spec).expect("solvable under the declared assumptions");
    assert_eq!(syn.derived_formula(), "true");
}

#[test]
fn a_race_guard_is_evaluated_on_the_valuation_it_was_computed_for() {
    let spec = load("race-guard-on-the-target-valuation.toml");
    let syn = synthesize(&spec).expect("solvable with derived assumptions");
    let verdict = bt_synth::verify::verify_synthesis(&spec, &syn).expect("verifiable");
    assert!(verdict.is_verified(), "{verdict:?}");
    let mut strict = spec.clone();
    strict.mode = bt_synth::Mode::Strict;
    let err = synthesize(&strict).expect_err("the declared assumption is not enough");
    assert_eq!(err.kind, ErrorKind::Unsatisfiable);
    let help = err.help.expect("says what derive mode would add");
    assert!(help.contains("derive mode would assume"), "{help}");
}

#[test]
fn a_start_on_an_obstacle_is_fine_when_the_task_allows_it() {
    let syn = synthesize(&load("start-on-obstacle.toml")).expect("nothing forbids it");
    assert_eq!(syn.derived_formula(), "true");
}

#[test]
fn a_wait_the_environment_could_end_only_by_dooming_itself_is_no_wait() {
    // Parked in `ra` under `GF !ra`, the agent waited for the environment to move on;
    // its only way on was `e2`, after which `G(e2 -> X false)` leaves it no valuation.
    let mut spec = load("wait-ended-only-by-self-doom.toml");
    spec.mode = bt_synth::Mode::Strict;
    let err = synthesize(&spec).expect_err("no solution under the declared assumptions");
    assert_eq!(err.kind, ErrorKind::Unsatisfiable, "{err}");
    // Derive mode asks that `e0` rise only with `e2`, which dooms the environment.
    assert_eq!(
        derived("wait-ended-only-by-self-doom.toml"),
        "G(!e2 -> !e0)"
    );
}

#[test]
fn both_games_give_a_verified_tree_when_no_step_has_triggered_yet() {
    synthesizes_on_both_games("offered-before-any-step.toml");
}

/// `bt-synth synth` on `name` succeeds on the explicit game and on the symbolic one
/// (`synthesize` verifies its tree; an unverified one is an `Unverified` error).
fn synthesizes_on_both_games(name: &str) {
    for game in ["explicit", "symbolic"] {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_bt-synth-cli"))
            .args(["-q", "synth"])
            .arg(
                Path::new(env!("CARGO_MANIFEST_DIR"))
                    .join("regressions")
                    .join(name),
            )
            .env("BT_SYNTH_GAME", game)
            .output()
            .expect("run bt-synth");
        assert!(
            out.status.success(),
            "{name}, {game}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

/// Derive mode's answer for `name`: the derived formula, after checking the tree.
fn derived(name: &str) -> String {
    let spec = load(name);
    let syn = synthesize(&spec).unwrap_or_else(|e| panic!("{name}: {e}"));
    let verdict = bt_synth::verify::verify_synthesis(&spec, &syn).expect("verifiable");
    assert!(verdict.is_verified(), "{name}: {verdict:?}");
    syn.derived_formula()
}

#[test]
fn a_declared_fairness_leaves_room_for_a_race_qualified_by_where_the_agent_waits() {
    assert_eq!(
        derived("declared-fairness-needs-a-state-qualified-race.toml"),
        "G(!e1 & r1 -> X(!(r1 | r2) -> !e1)) & GF !e1"
    );
}

#[test]
fn a_declared_fairness_leaves_room_for_a_race_needed_on_entry() {
    assert_eq!(
        derived("declared-fairness-needs-an-entry-race.toml"),
        "G(!e1 & !r1 -> X(r1 -> !e1)) & GF !e1"
    );
}

#[test]
fn a_race_needed_only_on_entry_is_derived_in_its_entry_form() {
    assert_eq!(
        derived("race-needed-on-entry-only.toml"),
        "G(!alarm & !C -> X(C -> !alarm)) & GF !alarm"
    );
}

#[test]
fn an_environment_dooming_itself_by_its_start_does_not_make_a_set_unkeepable() {
    assert_eq!(
        derived("doomed-by-its-own-initial-valuation.toml"),
        "G(!r -> !e1)"
    );
}

#[test]
fn a_state_the_agent_cannot_leave_gets_an_always_assumption() {
    assert_eq!(
        derived("cornered-next-response.toml"),
        "G(rb -> e0) & GF e0"
    );
}

#[test]
fn the_agent_may_not_win_by_dooming_the_environment() {
    let err = synthesize(&load("agent-may-not-win-by-dooming.toml")).expect_err("no solution");
    assert_eq!(err.kind, ErrorKind::Unsatisfiable, "{err}");
}

#[test]
fn an_environment_dooming_itself_against_a_declared_persistence_excuses_the_agent() {
    // Raising `e` under `G(e -> X e)` breaks `FG !e` for good: on both games, strict
    // mode's tree verifies, with nothing derived.
    synthesizes_on_both_games("doomed-by-a-persistence-it-cannot-keep.toml");
    assert_eq!(
        derived("doomed-by-a-persistence-it-cannot-keep.toml"),
        "true"
    );
}
