//! The spec loader on arbitrary bytes: a spec, or an error located inside the file.
#![no_main]

use bt_synth::Spec;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Err(e) = Spec::parse_bytes("fuzz.toml", data.to_vec()) {
        if let Some(loc) = &e.location {
            assert!(loc.line >= 1 && loc.column >= 1, "{e}");
        }
        // Display must not panic either.
        let _ = e.to_string();
    }
});
