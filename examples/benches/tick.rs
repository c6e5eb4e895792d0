//! Ticks per second on the paper's Example 1: the code `synthesize!` generates against
//! `bt-synth-runtime`'s interpreter running the same tree (through `bt_synth::tree::Machine`),
//! in one run. Each iteration is one tick plus the world's step, in a closed loop over a
//! fixed stream of environment inputs, so both walk the same states.

use std::hint::black_box;
use std::path::Path;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};

use bt_synth::tree::Machine;
use bt_synth::{synthesize, Spec};

bt_synth_runtime::synthesize!(mod example_1 from "specs/paper-example-1.toml");

/// 4096 environment inputs: the alarm on about one tick in eight.
fn inputs() -> Vec<u64> {
    let mut seed = 1u32;
    (0..4096)
        .map(|_| {
            seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            u64::from(seed >> 29 == 0)
        })
        .collect()
}

fn ticks(c: &mut Criterion) {
    let spec = Spec::load(&Path::new(bt_examples::SPEC_DIR).join("paper-example-1.toml"))
        .expect("example 1 loads");
    let syn = synthesize(&spec).expect("example 1 synthesizes");
    let envs = inputs();
    let mut group = c.benchmark_group("tick/example-1");
    group.throughput(Throughput::Elements(1));

    group.bench_function("generated", |b| {
        let envs: Vec<example_1::Env> = envs
            .iter()
            .map(|&e| example_1::Env::from_bits(e as u8))
            .collect();
        let mut tree = example_1::Tree::new();
        let mut state = example_1::State::INITIAL;
        let mut i = 0;
        b.iter(|| {
            let (status, action) = tree.tick(black_box(state), &envs[i % envs.len()]);
            state = example_1::tau(state, action);
            i += 1;
            black_box(status)
        })
    });

    group.bench_function("interpreter", |b| {
        let machine = Machine::new(&syn.tree);
        let mut memory = machine.initial_memory();
        let world = &spec.world;
        let mut state = world.initial();
        let mut i = 0;
        b.iter(|| {
            let (out, next) =
                machine.step(world, &mut memory, black_box(state), envs[i % envs.len()]);
            state = next;
            i += 1;
            black_box(out.status)
        })
    });
    group.finish();
}

criterion_group!(benches, ticks);
criterion_main!(benches);
