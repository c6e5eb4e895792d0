//! How long `Spec::parse` takes on a 1000 x 1000 gridworld (one million states): TOML
//! parsing, map reading, and building the transition system with its predecessor index.

use criterion::{criterion_group, criterion_main, BatchSize, Criterion};

use bt_synth::{Source, Spec};

/// A `size` x `size` map of 9 x 9 rooms separated by walls, with a door in the middle
/// of each wall segment, rooms labelled `A` on the diagonal, and the start at (1, 1).
fn grid_spec(size: usize) -> String {
    let mut map = String::with_capacity(size * (size + 1));
    for r in 0..size {
        for c in 0..size {
            let wall_row = r % 10 == 0 || r == size - 1;
            let wall_col = c % 10 == 0 || c == size - 1;
            let door = (wall_row && c % 10 == 5 && r != 0 && r != size - 1)
                || (wall_col && r % 10 == 5 && c != 0 && c != size - 1);
            let ch = if (r, c) == (1, 1) {
                'S'
            } else if (wall_row || wall_col) && !door {
                '#'
            } else if r / 10 == c / 10 {
                'A'
            } else {
                '.'
            };
            map.push(ch);
        }
        map.push('\n');
    }
    format!(
        "task = \"G !obstacle & GF A\"\n[world]\nkind = \"grid\"\nstart = \"S\"\nmap = \"\"\"\n{map}\"\"\"\n\
         [world.legend]\n\"#\" = [\"obstacle\"]\n\".\" = []\n\"A\" = [\"A\"]\n"
    )
}

fn load(c: &mut Criterion) {
    let text = grid_spec(1000);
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
