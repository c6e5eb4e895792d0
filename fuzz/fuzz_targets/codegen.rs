//! Code generation on small specs: whenever synthesis succeeds, the generated module
//! formats and its text parses with syn.
#![no_main]

use bt_synth::codegen::{self, Options};
use bt_synth::synthesize;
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
    let Ok(synthesis) = synthesize(&spec) else {
        return;
    };
    let tokens = codegen::generate(&spec, &synthesis, &Options::new("fuzzed"))
        .expect("a synthesized tree generates");
    let text = codegen::format(tokens).expect("the generated module parses");
    syn::parse_file(&text).expect("the formatted module parses again");
});
