//! Load, synthesize and verify on small worlds: never a panic, a tree that validates,
//! and (with `BT_FUZZ_VERIFY=1`) a verdict of verified for every tree synthesized and no
//! `Unverified` error (the library's own check of the tree it extracted failing).
//!
//! Synthesis solves a spec on the explicit game or, from 9 valuation and monitor
//! variables, on the symbolic one. Inputs whose first byte is odd are synthesized a
//! second time with the symbolic game forced (`BT_SYNTH_GAME=symbolic`), so that the
//! symbolic game also runs on the small specs that route to the explicit one, and both
//! runs must agree on whether there is a tree.
#![no_main]

use std::ffi::OsString;

use bt_synth::synthesize;
use bt_synth::verify::{verify_synthesis, Verdict};
use bt_synth::{ErrorKind, Spec};
use libfuzzer_sys::fuzz_target;

/// The variable the library reads, at every solve, to force one game.
const GAME_ENV_VAR: &str = "BT_SYNTH_GAME";

fuzz_target!(|data: &[u8]| {
    if data.len() > 4096 {
        return;
    }
    let Ok(spec) = Spec::parse_bytes("fuzz.toml", data.to_vec()) else {
        return;
    };
    if spec.world.num_states() > 64 {
        return;
    }
    let strict = std::env::var_os("BT_FUZZ_VERIFY").is_some();
    let routed = run(&spec, strict, "the routed");
    // A cheap deterministic rule that takes about half of the inputs: an odd first byte
    // (`#` of a leading comment, `[`, `e`, `a`, `m` are odd; `t`, `w` are even).
    if !data.first().is_some_and(|b| b & 1 == 1) {
        return;
    }
    let symbolic = with_symbolic(|| run(&spec, strict, "the symbolic"));
    let compared = |o: &Outcome| matches!(o, Outcome::Tree | Outcome::NoTree);
    if compared(&routed) && compared(&symbolic) {
        assert_eq!(
            routed, symbolic,
            "the routed game and the forced symbolic game disagree on whether there is a tree"
        );
    }
});

/// What one synthesis gave, as far as the two games must agree on it.
#[derive(Debug, PartialEq, Eq)]
enum Outcome {
    /// A tree (verified by the library before it returns it).
    Tree,
    /// No solution (`Unsatisfiable`).
    NoTree,
    /// Any other error: a limit of one game, a tree too large, ... Not compared.
    Other(ErrorKind),
}

/// Synthesize `spec`, check the tree, and say what came out.
fn run(spec: &Spec, strict: bool, game: &str) -> Outcome {
    let syn = match synthesize(spec) {
        Ok(syn) => syn,
        Err(e) if e.kind == ErrorKind::Unsatisfiable => return Outcome::NoTree,
        Err(e) => {
            // The library's own check of its tree failed: a wrong tree, caught inside.
            if strict && e.kind == ErrorKind::Unverified {
                panic!("{game} game: {}\n{}", e.message, e.notes.join("\n"));
            }
            return Outcome::Other(e.kind);
        }
    };
    syn.tree
        .validate(&spec.world, &spec.symbols)
        .expect("a synthesized tree fits its world");
    if let Ok(verdict) = verify_synthesis(spec, &syn) {
        // Synthesis is known to miss on some specs; the property test tracks them. The
        // fuzzer hunts crashes by default and wrong trees on request.
        if strict {
            assert!(
                matches!(verdict, Verdict::Verified { .. }),
                "{game} game: not verified: {}",
                serde_json::to_string(&verdict).unwrap_or_default()
            );
        }
    }
    Outcome::Tree
}

/// Run `f` with the symbolic game forced, then put `BT_SYNTH_GAME` back as it was.
///
/// `set_var` is sound here (and safe in edition 2021): libFuzzer calls the target on one
/// thread, and neither it nor the library has another thread reading the environment
/// meanwhile (the library's only thread is the CLI's progress line, never started here).
fn with_symbolic<T>(f: impl FnOnce() -> T) -> T {
    struct Restore(Option<OsString>);
    impl Drop for Restore {
        fn drop(&mut self) {
            match self.0.take() {
                Some(v) => std::env::set_var(GAME_ENV_VAR, v),
                None => std::env::remove_var(GAME_ENV_VAR),
            }
        }
    }
    let _restore = Restore(std::env::var_os(GAME_ENV_VAR));
    std::env::set_var(GAME_ENV_VAR, "symbolic");
    f()
}
