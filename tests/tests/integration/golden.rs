//! Golden files: the modules `bt-synth codegen` prints for representative specs, checked
//! in under `tests/golden/` (as prost-build keeps its `_expected` files), so a change of
//! the generated code shows up in review as a diff of those files.
//!
//! `BT_BLESS=1 cargo test -p bt-tests --test integration golden::` rewrites them. Generated code
//! includes the synthesized tree, so a change of synthesis changes them too: bless, then
//! read the diff.

use std::path::Path;

use bt_synth::codegen::{self, generate_module, Options, SpecInput};

/// The specs (relative to the repository) and their golden files' names: the paper's
/// three examples (grids; derived assumptions; `FG` and transition assumptions), the
/// README's spec (declared assumption, a one-way cell) and an explicit world.
const GOLDEN: [(&str, &str); 5] = [
    ("examples/specs/paper-example-1.toml", "paper_example_1"),
    ("examples/specs/paper-example-2.toml", "paper_example_2"),
    ("examples/specs/paper-example-3.toml", "paper_example_3"),
    ("examples/specs/readme.toml", "readme"),
    ("tests/specs/explicit.toml", "explicit"),
];

fn repo() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
}

/// What `bt-synth codegen SPEC` prints when run in the repository's root.
fn codegen_output(spec: &str, module: &str) -> String {
    let input = SpecInput::File {
        path: repo().join(spec),
        display: spec.to_string(),
    };
    let mut opts = Options::new(module);
    // As the command: a printed file tracks no spec (no absolute path in it).
    opts.include_spec = false;
    generate_module(&input, &opts)
        .and_then(codegen::format)
        .unwrap_or_else(|e| panic!("{spec}: {e}"))
}

/// A readable difference of `want` and `got`: the lines between their common first and
/// last lines, with three lines of context, `-` for `want`'s and `+` for `got`'s.
fn diff(want: &str, got: &str) -> String {
    let (w, g): (Vec<&str>, Vec<&str>) = (want.lines().collect(), got.lines().collect());
    let prefix = w.iter().zip(&g).take_while(|(a, b)| a == b).count();
    let suffix = w[prefix..]
        .iter()
        .rev()
        .zip(g[prefix..].iter().rev())
        .take_while(|(a, b)| a == b)
        .count();
    let from = prefix.saturating_sub(3);
    let mut out = format!("@@ line {} @@\n", from + 1);
    let context = |lines: &[&str], out: &mut String| {
        for l in lines {
            out.push_str(&format!("  {l}\n"));
        }
    };
    context(&w[from..prefix], &mut out);
    let (w_end, g_end) = (w.len() - suffix, g.len() - suffix);
    const MAX: usize = 60;
    for (sign, lines) in [('-', &w[prefix..w_end]), ('+', &g[prefix..g_end])] {
        for l in lines.iter().take(MAX) {
            out.push_str(&format!("{sign} {l}\n"));
        }
        if lines.len() > MAX {
            out.push_str(&format!("{sign} ... {} more lines\n", lines.len() - MAX));
        }
    }
    context(&w[w_end..(w_end + 3).min(w.len())], &mut out);
    out
}

#[test]
fn generated_modules_match_their_golden_files() {
    let bless = std::env::var_os("BT_BLESS").is_some_and(|v| v == "1");
    let mut stale = Vec::new();
    for (spec, module) in GOLDEN {
        let got = codegen_output(spec, module);
        let file = repo().join("tests/golden").join(format!("{module}.rs"));
        if bless {
            std::fs::write(&file, &got).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
        }
        let want = std::fs::read_to_string(&file).unwrap_or_default();
        if want != got {
            stale.push(format!(
                "tests/golden/{module}.rs ({spec}):\n{}",
                diff(&want, &got)
            ));
        }
    }
    assert!(
        stale.is_empty(),
        "generated code differs from the golden files (after a deliberate change: \
         `BT_BLESS=1 cargo test -p bt-tests --test integration golden::`, then review the diff):\n\n{}",
        stale.join("\n")
    );
}

/// Checked-in output holds nothing of the machine that made it.
#[test]
fn golden_files_hold_no_path_of_this_machine() {
    let root = repo().canonicalize().unwrap();
    for (spec, module) in GOLDEN {
        let text = codegen_output(spec, module);
        assert!(!text.contains("include_str"), "{module}");
        assert!(!text.contains(&*root.to_string_lossy()), "{module}");
        assert!(
            text.contains(&format!("from `{spec}`")),
            "{module} names its spec"
        );
    }
}

#[test]
fn the_diff_shows_the_changed_lines_in_context() {
    let want = "a\nb\nc\nd\ne\nf\ng\n";
    let got = "a\nb\nc\nd\nE\nf\ng\n";
    assert_eq!(
        diff(want, got),
        "@@ line 2 @@\n  b\n  c\n  d\n- e\n+ E\n  f\n  g\n"
    );
}
