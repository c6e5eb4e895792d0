//! Specs that property tests once found wrong, kept with what must hold for them now.

use std::path::Path;

use bt_synth::synth::synthesize;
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
    let spec = load("race-against-eventual-transition.toml");
    let syn = synthesize(&spec).expect("solvable: the agent idles in the r1 cell (2,0)");
    let verdict = bt_synth::verify::verify_synthesis(&spec, &syn).expect("verifiable");
    assert!(verdict.is_verified(), "{verdict:?}");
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
    assert!(syn
        .tree
        .to_text(&spec.symbols)
        .contains("serving G((r3 | r2) -> F (r2 | !r1)) before the steady region"));
}
