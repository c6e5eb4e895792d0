//! How long code generation takes on large grids: synthesis is done once, the bench
//! times `generate` plus `format`, what `bt-synth codegen` and the build script run per
//! spec.

use criterion::{criterion_group, criterion_main, Criterion};

use bt_synth::codegen::{self, Options};
use bt_synth::synthesize;
use bt_synth::{Source, Spec};

mod common;

fn codegen(c: &mut Criterion) {
    let mut group = c.benchmark_group("codegen");
    group.sample_size(10);
    for size in [512, 1024] {
        let text = common::rooms_spec(
            size,
            "G !obstacle & F A & GF B & G(alarm -> !B)",
            &["alarm"],
        );
        let spec = Spec::parse(Source::new("bench.toml", text)).expect("the bench spec loads");
        let syn = synthesize(&spec).expect("the bench spec synthesizes");
        group.bench_function(format!("generate and format {size}x{size} grid"), |b| {
            b.iter(|| {
                let tokens =
                    codegen::generate(&spec, &syn, &Options::new("grid")).expect("generates");
                codegen::format(tokens).expect("formats")
            })
        });
    }
    group.finish();
}

criterion_group!(benches, codegen);
criterion_main!(benches);
