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
