//! Synthesis time of the paper's Example 1 task on generated square gridworlds, and on
//! the three 15 x 26 paper examples.

use criterion::{criterion_group, criterion_main, Criterion};

use bt_synth::synthesize;
use bt_synth::{Source, Spec};

mod common;

const EXAMPLE_1_TASK: &str =
    "G !obstacle & F A & F B & GF C & GF E & GF F & G(alarm -> !B) & G(alarm -> !C)";

fn grids(c: &mut Criterion) {
    let mut group = c.benchmark_group("synthesize example 1 task");
    group.sample_size(10);
    for size in [50, 200, 1000] {
        let text = common::rooms_spec(size, EXAMPLE_1_TASK, &["alarm"]);
        let spec = Spec::parse(Source::new("bench.toml", text)).expect("the bench spec loads");
        let once = synthesize(&spec).expect("the bench task has a solution");
        // The game's size next to the world's, and what verifying the tree costs.
        let st = &once.stats;
        eprintln!(
            "{size}x{size}: world {} states, {} edges; game {} positions, {} edges; synthesis {:.1} ms of which verification {:.1} ms",
            st.states,
            st.world_edges,
            st.positions,
            st.game_edges,
            st.micros as f64 / 1000.0,
            st.verify_micros as f64 / 1000.0
        );
        group.bench_function(format!("{size}x{size}"), |b| {
            b.iter(|| synthesize(&spec).expect("solves"))
        });
    }
    group.finish();
}

fn paper(c: &mut Criterion) {
    let mut group = c.benchmark_group("synthesize paper example");
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../examples/specs");
    for name in [
        "paper-example-1",
        "paper-example-2",
        "paper-example-3",
        "paper-example-3-left",
    ] {
        let spec = Spec::load(std::path::Path::new(&format!("{dir}/{name}.toml")))
            .expect("the example loads");
        group.bench_function(name, |b| b.iter(|| synthesize(&spec).expect("solves")));
    }
    group.finish();
}

criterion_group!(benches, paper, grids);
criterion_main!(benches);
