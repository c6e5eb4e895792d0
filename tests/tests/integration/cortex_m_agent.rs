//! The embedded agent's run, replayed on the host: `examples/cortex-m-agent` prints its
//! first 200 ticks under QEMU (CI diffs that against `expected-output.txt`); here the
//! interpreter runs the same tree, world and environment and must print the same file.

use std::fmt::Write;
use std::path::Path;

use bt_synth::synthesize;
use bt_synth::tree::Machine;
use bt_synth::world::Layout;
use bt_synth::Spec;

/// The agent's environment (see its `main.rs`): an LCG raising the alarm about one tick
/// in eight, but never while the agent is in B or C with the alarm off.
fn alarm(seed: &mut u32, alarm: bool, in_b_or_c: bool) -> bool {
    *seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
    let wants = *seed >> 29 == 0;
    // It may stay on, but not rise while the agent is in B or C.
    wants && (alarm || !in_b_or_c)
}

#[test]
fn host_replay_matches_the_expected_output() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples");
    let spec = Spec::load(&dir.join("specs/paper-example-1.toml")).unwrap();
    let syn = synthesize(&spec).unwrap();
    let world = &spec.world;
    let Layout::Grid { cols, .. } = world.layout() else {
        panic!("example 1 is a grid");
    };
    let bit = |name: &str| 1u64 << spec.symbols.agent.iter().position(|p| p == name).unwrap();
    let machine = Machine::new(&syn.tree);
    let mut memory = machine.initial_memory();
    let mut state = world.initial();
    let (mut seed, mut on) = (1u32, false);
    let mut out = String::new();
    for t in 0..200 {
        let label = world.label(state);
        on = alarm(&mut seed, on, label & (bit("B") | bit("C")) != 0);
        let (tick, next) = machine.step(world, &mut memory, state, u64::from(on));
        let _ = writeln!(
            out,
            // The agent prints `State`'s `Display`: `(row, col)`.
            "t={t} cell=({}, {}) alarm={} status={:?} action={}",
            state as usize / cols,
            state as usize % cols,
            u8::from(on),
            tick.status,
            world.actions()[tick.action as usize]
        );
        state = next;
    }
    let file = dir.join("cortex-m-agent/expected-output.txt");
    // `BT_BLESS=1` rewrites the expected output after a deliberate change of the tree.
    if std::env::var_os("BT_BLESS").is_some_and(|v| v == "1") {
        std::fs::write(&file, &out).unwrap();
    }
    let expected = std::fs::read_to_string(&file).unwrap();
    assert_eq!(out, expected);
    // The run is not trivial: it reaches A and B and sees the alarm.
    assert!(out.contains("alarm=1"));
}
