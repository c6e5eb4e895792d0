//! How long `Spec::parse` takes on a 1000 x 1000 gridworld (one million states): TOML
//! parsing, map reading, and building the transition system with its predecessor index.

use criterion::{criterion_group, criterion_main, BatchSize, Criterion};

use bt_synth::{Source, Spec};

mod common;

fn load(c: &mut Criterion) {
    let text = common::rooms_spec(1000, "G !obstacle & GF A", &[]);
    let spec = Spec::parse(Source::new("bench.toml", text.clone())).expect("the bench spec loads");
    assert_eq!(spec.world.num_states(), 1_000_000);
    let mut group = c.benchmark_group("load");
    group.sample_size(10);
    group.bench_function("parse 1000x1000 grid", |b| {
        b.iter_batched(
            || Source::new("bench.toml", text.clone()),
            |source| Spec::parse(source).expect("loads"),
            BatchSize::LargeInput,
        )
    });
    group.finish();
}

criterion_group!(benches, load);
criterion_main!(benches);
