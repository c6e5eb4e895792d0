//! Shared helpers for the integration tests: loading the example specs, running a
//! synthesized tree in closed loop, and reading runs.
#![forbid(unsafe_code)]
#![warn(missing_docs)]

#[path = "gen.rs"]
pub mod gen;

use std::path::Path;

use bt_synth::simulate::{simulate, Step, Strategy};
use bt_synth::synth::{synthesize, Synthesis};
use bt_synth::{Source, Spec};

/// Load `examples/specs/NAME.toml`.
pub fn example(name: &str) -> Spec {
    let path = Path::new(bt_examples::SPEC_DIR).join(format!("{name}.toml"));
    Spec::load(&path).unwrap_or_else(|e| panic!("{name} loads: {e}"))
}

/// Parse an inline spec.
pub fn inline(name: &str, text: &str) -> Spec {
    Spec::parse(Source::new(name, text)).unwrap_or_else(|e| panic!("{name} loads: {e}"))
}

/// Synthesize `spec`, panicking with the explanation when there is no solution.
pub fn solve(spec: &Spec) -> Synthesis {
    synthesize(spec).unwrap_or_else(|e| panic!("synthesis fails: {e}"))
}

/// Run the tree for `steps` ticks against `strategy` keeping all assumptions.
pub fn run(spec: &Spec, syn: &Synthesis, strategy: Strategy, steps: usize, seed: u64) -> Vec<Step> {
    let assumptions = bt_synth::cli::all_assumptions(spec, syn);
    simulate(spec, &syn.tree, &assumptions, strategy, steps, seed)
}

/// Whether state `s` of `spec` has agent proposition `prop`.
pub fn has(spec: &Spec, s: u32, prop: &str) -> bool {
    let i = spec
        .symbols
        .agent
        .iter()
        .position(|p| p == prop)
        .unwrap_or_else(|| panic!("no proposition {prop}"));
    spec.world.label(s) >> i & 1 == 1
}

/// The grid cell index of (row, col) in a grid spec.
pub fn cell(spec: &Spec, row: usize, col: usize) -> u32 {
    match spec.world.layout() {
        bt_synth::world::Layout::Grid { cols, .. } => (row * cols + col) as u32,
        _ => panic!("not a grid"),
    }
}

/// Every strategy, for tests that must hold against all of them.
pub const STRATEGIES: [Strategy; 3] = [
    Strategy::Random,
    Strategy::Adversarial,
    Strategy::Cooperative,
];
