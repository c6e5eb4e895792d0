//! Property tests over random specs from the whole fragment (`tests/gen.rs`): synthesis
//! either says there is no solution, with an explanation, or returns a tree that the
//! model checker verifies, non-vacuously, under the declared and derived assumptions.
//!
//! `cargo test` runs 500 seeded cases and 256 proptest cases (which shrink a failure to
//! a small spec); `BT_PROPTEST_CASES=20000 cargo test --release -p bt-tests --test
//! properties` is the soak.

use bt_synth::synth::synthesize;
use bt_synth::verify::{verify_synthesis, Verdict};
use bt_synth::{ErrorKind, Source, Spec};
use bt_tests::gen::{case, case_from, Case};
use proptest::prelude::*;

/// The memoryless tree taking action `choice[s]` in state `s`.
fn memoryless(choice: &[u8]) -> bt_synth::tree::Tree {
    bt_tests::memoryless_tree(
        choice
            .iter()
            .map(|&action| bt_synth::tree::Entry { action, guard: 0 })
            .collect(),
    )
}

/// What happened to one case.
#[derive(Debug, PartialEq, Eq)]
enum Outcome {
    Verified,
    NoSolution,
}

/// Synthesize and verify one case; `Err` describes a failure with the spec.
fn check(c: &Case) -> Result<Outcome, String> {
    let spec = Spec::parse(Source::new("case.toml", c.text.clone()))
        .map_err(|e| format!("the generated spec must load: {e}\n{}", c.text))?;
    let syn = match synthesize(&spec) {
        Ok(syn) => syn,
        Err(e) if e.kind == ErrorKind::Unsatisfiable && e.explanation.is_some() => {
            return Ok(Outcome::NoSolution)
        }
        Err(e) => {
            return Err(format!(
                "synthesis failed without an explanation: {e}\n{}",
                c.text
            ))
        }
    };
    match verify_synthesis(&spec, &syn).map_err(|e| format!("verifier error: {e}\n{}", c.text))? {
        Verdict::Verified { .. } => Ok(Outcome::Verified),
        other => Err(format!(
            "not verified: {}\n--- spec\n{}\n--- tree\n{}\n--- derived: {}",
            serde_json::to_string(&other).unwrap_or_default(),
            c.text,
            syn.tree.to_text(&spec.symbols),
            syn.derived_formula()
        )),
    }
}

fn cases() -> u64 {
    std::env::var("BT_PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(500)
}

#[test]
fn seeded_random_specs_are_solved_and_verified_or_explained() {
    let started = std::time::Instant::now();
    let (mut verified, mut unsat) = (0, 0);
    for seed in 0..cases() {
        match check(&case(seed)) {
            Ok(Outcome::Verified) => verified += 1,
            Ok(Outcome::NoSolution) => unsat += 1,
            Err(e) => panic!("seed {seed}: {e}"),
        }
    }
    println!(
        "{} cases: {verified} verified, {unsat} without solution, in {:.1} s",
        verified + unsat,
        started.elapsed().as_secs_f64()
    );
    assert!(
        verified > 0 && unsat > 0,
        "the generator covers both outcomes"
    );
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn shrinkable_random_specs_are_solved_and_verified_or_explained(bytes in prop::collection::vec(any::<u8>(), 0..160)) {
        let c = case_from(&bytes);
        if let Err(e) = check(&c) {
            return Err(TestCaseError::fail(e));
        }
    }
}

/// Where synthesis says "no solution" on a small explicit world, no memoryless tree
/// verifies under the declared assumptions either. Synthesis is sound, not complete: in
/// the default seed range (what CI runs) there must be no miss; a longer soak prints
/// the misses it finds (each a place where synthesis could be more complete).
#[test]
fn no_memoryless_tree_wins_where_synthesis_finds_no_solution() {
    let (mut checked, mut strategies) = (0, 0);
    let mut misses = Vec::new();
    for seed in 0..cases() * 4 {
        let c = case(seed);
        let spec = Spec::parse(Source::new("case.toml", c.text.clone())).expect("loads");
        let world = &spec.world;
        if !matches!(world.layout(), bt_synth::world::Layout::Explicit { .. })
            || world.num_states() > 4
            || synthesize(&spec).is_ok()
        {
            continue;
        }
        checked += 1;
        let declared: Vec<_> = spec.assumptions.iter().map(|a| a.kind.clone()).collect();
        let options: Vec<Vec<u8>> = (0..world.num_states() as u32)
            .map(|s| world.moves(s).map(|(a, _)| a).collect())
            .collect();
        let mut pick = vec![0usize; options.len()];
        loop {
            let choice: Vec<u8> = pick.iter().zip(&options).map(|(&i, o)| o[i]).collect();
            strategies += 1;
            let verdict = bt_synth::verify::verify(&spec, &memoryless(&choice), &declared)
                .expect("verifiable");
            if verdict.is_verified() {
                misses.push(format!(
                    "seed {seed}: the memoryless strategy {choice:?} verifies\n{}",
                    c.text
                ));
                break;
            }
            // Next combination.
            let mut k = 0;
            while k < pick.len() {
                pick[k] += 1;
                if pick[k] < options[k].len() {
                    break;
                }
                pick[k] = 0;
                k += 1;
            }
            if k == pick.len() {
                break;
            }
        }
    }
    println!(
        "{checked} unsolved small cases, {strategies} memoryless trees tried, {} missed solutions",
        misses.len()
    );
    for m in &misses {
        println!("MISSED {m}");
    }
    assert!(checked > 0);
    if cases() <= 500 {
        assert!(
            misses.is_empty(),
            "synthesis missed solutions:\n{}",
            misses.join("\n")
        );
    }
}
