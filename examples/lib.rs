//! The paper's scenarios as spec files, and a printer the example programs share: each
//! synthesizes a tree for one scenario and prints a closed-loop run against an
//! adversarial environment that keeps the declared and derived assumptions.
#![forbid(unsafe_code)]
#![warn(missing_docs)]

use std::path::Path;

use bt_synth::simulate::{simulate, Strategy};
use bt_synth::verify::assumptions_of;
use bt_synth::{synthesize, Spec};

/// The directory holding the example spec files.
pub const SPEC_DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/specs");

/// Synthesize `specs/NAME.toml` and print the tree, the derived assumptions and a run of
/// `steps` ticks, one line per tick on which the agent's labels or the environment
/// change (the rest is walking).
pub fn show_run(name: &str, steps: usize) -> Result<(), bt_synth::Error> {
    let spec = Spec::load_named(
        &Path::new(SPEC_DIR).join(format!("{name}.toml")),
        &format!("examples/specs/{name}.toml"),
    )?;
    let syn = synthesize(&spec)?;
    println!("{}", syn.tree.to_text(&spec.symbols));
    println!("derived assumptions: {}\n", syn.derived_formula());
    let assumptions = assumptions_of(&spec, &syn);
    let trace = simulate(
        &spec,
        &syn.tree,
        &assumptions,
        Strategy::Adversarial,
        steps,
        0,
    );
    let mut last: Option<(u64, u64)> = None;
    for step in &trace {
        let label = spec.world.label(step.state);
        if last != Some((label, step.env)) {
            let labels: Vec<&str> = (0..spec.symbols.agent.len())
                .filter(|&i| label >> i & 1 == 1)
                .map(|i| spec.symbols.agent[i].as_str())
                .collect();
            println!(
                "t={:<4} at {:<8} in {{{}}} env {{{}}} -> {}",
                step.tick,
                step.state_name,
                labels.join(","),
                step.env_true.join(","),
                step.action
            );
            last = Some((label, step.env));
        }
    }
    Ok(())
}

/// The README's Rust blocks, compiled (and run, unless marked `no_run`) as doctests of
/// this crate, whose `specs/` holds the spec files they name.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
