//! Property tests over random specs from the whole fragment (`tests/gen.rs`): synthesis
//! either says there is no solution, with an explanation, or returns a tree that the
//! model checker verifies, non-vacuously, under the declared and derived assumptions.
//!
//! `cargo test` runs 500 seeded cases and 256 proptest cases (which shrink a failure to
//! a small spec); `BT_PROPTEST_CASES=20000 cargo test --release -p bt-tests --test
//! integration properties::` is the soak, with as many of each. The seeded test runs every case and
//! prints its totals (verified, no solution, vacuous, counterexamples, errors) before
//! it fails; `BT_PROPTEST_START=N` starts it at seed `N`, for seeds not run before.

use bt_synth::synthesize;
use bt_synth::verify::{verify_synthesis, Verdict};
use bt_synth::{ErrorKind, Source, Spec};
use bt_tests::gen::{case, case_from, Case};
use proptest::prelude::*;

/// The memoryless tree taking action `choice[s]` in state `s`.
fn memoryless(choice: &[u8]) -> bt_synth::Tree {
    bt_tests::memoryless_tree(
        choice
            .iter()
            .map(|&action| bt_synth::tree::Entry { action, guard: 0 })
            .collect(),
    )
}

/// What happened to one case. Everything but `Verified` and `NoSolution` is a failure.
#[derive(Debug, PartialEq, Eq)]
enum Outcome {
    Verified,
    NoSolution,
    /// The assumptions make the task vacuous; the report says how.
    Vacuous(String),
    Counterexample(String),
    /// The spec did not load, synthesis failed without an explanation, or the
    /// verifier gave up.
    Error(String),
}

impl Outcome {
    fn name(&self) -> &'static str {
        match self {
            Outcome::Verified => "verified",
            Outcome::NoSolution => "no solution",
            Outcome::Vacuous(_) => "vacuous",
            Outcome::Counterexample(_) => "counterexample",
            Outcome::Error(_) => "error",
        }
    }

    fn failure(&self) -> Option<&str> {
        match self {
            Outcome::Verified | Outcome::NoSolution => None,
            Outcome::Vacuous(e) | Outcome::Counterexample(e) | Outcome::Error(e) => Some(e),
        }
    }
}

/// Synthesize and verify one case; a failure's text holds the spec.
fn check(c: &Case) -> Outcome {
    let spec = match Spec::parse(Source::new("case.toml", c.text.clone())) {
        Ok(spec) => spec,
        Err(e) => return Outcome::Error(format!("the generated spec must load: {e}\n{}", c.text)),
    };
    let syn = match synthesize(&spec) {
        Ok(syn) => syn,
        Err(e) if e.kind == ErrorKind::Unsatisfiable && e.explanation.is_some() => {
            return Outcome::NoSolution
        }
        Err(e) => {
            return Outcome::Error(format!(
                "synthesis failed without an explanation: {e}\n{}",
                c.text
            ))
        }
    };
    let verdict = match verify_synthesis(&spec, &syn) {
        Ok(v) => v,
        Err(e) => return Outcome::Error(format!("verifier error: {e}\n{}", c.text)),
    };
    let report = || {
        format!(
            "not verified: {}\n--- spec\n{}\n--- tree\n{}\n--- derived: {}",
            serde_json::to_string(&verdict).unwrap_or_default(),
            c.text,
            syn.tree.to_text(&spec.symbols),
            syn.derived_formula()
        )
    };
    match verdict {
        Verdict::Verified { .. } => Outcome::Verified,
        Verdict::Vacuous { .. } => Outcome::Vacuous(report()),
        Verdict::Counterexample { .. } => Outcome::Counterexample(report()),
    }
}

/// `BT_PROPTEST_CASES`, else `default`.
fn cases_or(default: u64) -> u64 {
    std::env::var("BT_PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// Seeded cases to run.
fn cases() -> u64 {
    cases_or(500)
}

/// The first seed: `BT_PROPTEST_START`, else 0.
fn first_seed() -> u64 {
    std::env::var("BT_PROPTEST_START")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(0)
}

/// Tallies of a soak's outcomes.
#[derive(Debug, Default)]
struct Totals {
    verified: u64,
    no_solution: u64,
    vacuous: u64,
    counterexamples: u64,
    errors: u64,
}

impl Totals {
    fn add(&mut self, o: &Outcome) {
        match o {
            Outcome::Verified => self.verified += 1,
            Outcome::NoSolution => self.no_solution += 1,
            Outcome::Vacuous(_) => self.vacuous += 1,
            Outcome::Counterexample(_) => self.counterexamples += 1,
            Outcome::Error(_) => self.errors += 1,
        }
    }

    fn failures(&self) -> u64 {
        self.vacuous + self.counterexamples + self.errors
    }
}

/// Every seed runs, however many fail: the totals are printed before the test fails,
/// with the first few failing seeds in full.
#[test]
fn seeded_random_specs_are_solved_and_verified_or_explained() {
    let started = std::time::Instant::now();
    let mut totals = Totals::default();
    let mut shown = Vec::new();
    let first = first_seed();
    for seed in first..first.saturating_add(cases()) {
        let outcome = check(&case(seed));
        totals.add(&outcome);
        if let Some(e) = outcome.failure() {
            eprintln!("seed {seed}: {}", outcome.name());
            if shown.len() < 3 {
                shown.push(format!("seed {seed}: {e}"));
            }
        }
    }
    println!(
        "{} cases from seed {first}: {} verified, {} no solution, {} vacuous, {} counterexamples, {} errors, in {:.1} s",
        cases(),
        totals.verified,
        totals.no_solution,
        totals.vacuous,
        totals.counterexamples,
        totals.errors,
        started.elapsed().as_secs_f64()
    );
    assert!(
        totals.failures() == 0,
        "{} of {} cases failed ({totals:?}); the first:\n{}",
        totals.failures(),
        cases(),
        shown.join("\n\n")
    );
    assert!(
        totals.verified > 0 && totals.no_solution > 0,
        "the generator covers both outcomes"
    );
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: u32::try_from(cases_or(256)).unwrap_or(u32::MAX),
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn shrinkable_random_specs_are_solved_and_verified_or_explained(bytes in prop::collection::vec(any::<u8>(), 0..160)) {
        if let Some(e) = check(&case_from(&bytes)).failure() {
            return Err(TestCaseError::fail(e.to_string()));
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
