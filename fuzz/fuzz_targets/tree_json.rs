//! The tree JSON loader (`bt-synth check --tree`) on arbitrary text against a fixed
//! small spec: a validated tree, or an error; a validated tree then ticks and verifies
//! without panicking.
#![no_main]

use std::sync::OnceLock;

use bt_synth::tree::Machine;
use bt_synth::{Source, Spec};
use libfuzzer_sys::fuzz_target;

// The command's module (the binary's, not the library's): the loader `check --tree` uses.
#[allow(dead_code)]
#[path = "../../bt-synth/src/bin/bt-synth/cli.rs"]
mod cli;
#[allow(dead_code)]
#[path = "../../bt-synth/src/bin/bt-synth/progress.rs"]
mod progress;
use cli::parse_tree;

const SPEC: &str = r##"
task = "G !obstacle & F A & GF B & G(alarm -> !B)"
environment = ["alarm"]
assumptions = "GF !alarm"
[world]
kind = "grid"
map = """
#####
#S.A#
#..B#
#####
"""
[world.legend]
"#" = ["obstacle"]
"." = []
"A" = ["A"]
"B" = ["B"]
"##;

fn spec() -> &'static Spec {
    static SPEC_CELL: OnceLock<Spec> = OnceLock::new();
    SPEC_CELL
        .get_or_init(|| Spec::parse(Source::new("fuzz.toml", SPEC)).expect("the fixed spec loads"))
}

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let spec = spec();
    let Ok((tree, derived)) = parse_tree(text, "tree.json", spec) else {
        return;
    };
    let machine = Machine::new(&tree);
    let mut memory = machine.initial_memory();
    let mut state = spec.world.initial();
    for env in [0, 1, 1, 0, 0, 1, 0, 0] {
        state = machine.step(&spec.world, &mut memory, state, env).1;
    }
    let mut assumptions: Vec<_> = spec.assumptions.iter().map(|a| a.kind.clone()).collect();
    assumptions.extend(derived);
    let _ = bt_synth::verify::verify(spec, &tree, &assumptions);
});
