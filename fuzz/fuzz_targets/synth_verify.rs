//! Load, synthesize and verify on small worlds: never a panic, a tree that validates,
//! and (with `BT_FUZZ_VERIFY=1`) a verdict of verified for every tree synthesized.
#![no_main]

use bt_synth::synthesize;
use bt_synth::{verify_synthesis, Verdict};
use bt_synth::Spec;
use libfuzzer_sys::fuzz_target;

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
    let Ok(syn) = synthesize(&spec) else {
        return;
    };
    syn.tree
        .validate(&spec.world, &spec.symbols)
        .expect("a synthesized tree fits its world");
    if let Ok(verdict) = verify_synthesis(&spec, &syn) {
        // Synthesis is known to miss on some specs; the property test tracks them. The
        // fuzzer hunts crashes by default and wrong trees on request.
        if std::env::var_os("BT_FUZZ_VERIFY").is_some() {
            assert!(
                matches!(verdict, Verdict::Verified { .. }),
                "not verified: {}",
                serde_json::to_string(&verdict).unwrap_or_default()
            );
        }
    }
});
