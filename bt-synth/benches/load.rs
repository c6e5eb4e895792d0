//! How long `Spec::parse` takes on a 1000 x 1000 gridworld (one million states): TOML
//! parsing, map reading, and building the transition system with its predecessor index;
//! and on a task of the most conjuncts allowed, and one of long unknown names.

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

/// Conjunct locations and "did you mean" must stay linear in the number of conjuncts
/// and names (a quadratic pass takes seconds at these sizes).
fn many_conjuncts(c: &mut Criterion) {
    let mut group = c.benchmark_group("load");
    group.sample_size(10);
    let task = vec!["G !obstacle"; bt_synth::limits::MAX_CONJUNCTS].join(" & ");
    let text = common::rooms_spec(20, &task, &[]);
    group.bench_function("parse 10000 conjuncts", |b| {
        b.iter(|| Spec::parse(Source::new("bench.toml", text.clone())).expect("loads"))
    });
    let long = "y".repeat(20_000);
    let unknown: Vec<String> = (0..40).map(|i| format!("F x{i}{long}")).collect();
    let text = common::rooms_spec(20, &unknown.join(" & "), &[]);
    group.bench_function("reject 40 unknown names of 20000 characters", |b| {
        b.iter(|| Spec::parse(Source::new("bench.toml", text.clone())).expect_err("unknown"))
    });
    group.finish();
}

criterion_group!(benches, load, many_conjuncts);
criterion_main!(benches);
