//! Generates, with the build-script API, the modules the tests compare against the
//! interpreter: the paper's examples, and random small specs (fixed seed) that
//! synthesize. Writes `OUT_DIR/generated.rs`, which `lib.rs` includes.

// The property tests' generator: the differential test draws its random specs from the
// same source.
#[allow(dead_code)]
#[path = "gen.rs"]
mod gen;
mod random_trees;
// The external tools' probe, shared with the tests (`bt_tests::tools`).
#[allow(dead_code)]
#[path = "tools.rs"]
mod tools;

use std::fmt::Write;
use std::path::{Path, PathBuf};

use bt_synth::build::Builder;
use bt_synth::codegen::Options;
use bt_synth::synthesis::Stats;
use bt_synth::Synthesis;
use bt_synth::{Source, Spec};

/// The paper's examples, as module name and spec path (relative to this crate).
const PAPER: [(&str, &str); 5] = [
    ("paper_example_1", "../examples/specs/paper-example-1.toml"),
    ("paper_example_2", "../examples/specs/paper-example-2.toml"),
    ("paper_example_3", "../examples/specs/paper-example-3.toml"),
    (
        "paper_example_3_left",
        "../examples/specs/paper-example-3-left.toml",
    ),
    (
        "paper_example_3_right",
        "../examples/specs/paper-example-3-right.toml",
    ),
];

/// How many random specs to keep, and how many to try at most.
const RANDOM: usize = 24;
const TRIES: usize = 4000;

/// How many random trees (IR built directly, not by synthesis).
const TREES: usize = 24;

/// How many of them over the wide world (64 environment propositions, 64 flags).
const WIDE_TREES: usize = 4;

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed=gen.rs");
    println!("cargo:rerun-if-changed=random_trees.rs");
    println!("cargo:rerun-if-changed=tools.rs");
    probe_tools();
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("OUT_DIR"));
    let manifest = PathBuf::from(std::env::var_os("CARGO_MANIFEST_DIR").expect("dir"));
    // (module, spec file, tree JSON for IR not made by synthesis)
    let mut cases: Vec<(String, PathBuf, Option<PathBuf>)> = Vec::new();
    for (module, spec) in PAPER {
        if let Err(e) = Builder::new().spec(spec).module(module).compile() {
            panic!("{e}");
        }
        cases.push((module.to_string(), manifest.join(spec), None));
    }

    let dir = out.join("random");
    std::fs::create_dir_all(&dir).expect("create OUT_DIR/random");
    let mut kept = 0;
    for seed in 0..TRIES as u64 {
        if kept == RANDOM {
            break;
        }
        let text = gen::case(0x5EED_0B75 + seed).text;
        let Ok(spec) = Spec::parse(Source::new("random.toml", text.clone())) else {
            continue;
        };
        let Ok(syn) = bt_synth::synthesize(&spec) else {
            continue;
        };
        // A tree that never moves compares little: keep the ones with some action other
        // than `stay` (action 0) in a move table.
        let steps = syn.tree.moves.iter().any(|m| {
            m.entries
                .iter()
                .any(|e| e.action != 0 && e.action != bt_synth::tree::Entry::NONE)
        });
        if !steps {
            continue;
        }
        let module = format!("random_{kept}");
        let path = dir.join(format!("{module}.toml"));
        write_if_changed(&path, &text);
        let built = Builder::new()
            .spec(path.display().to_string())
            .module(&module)
            .emit_rerun_if_changed(false)
            .compile();
        if let Err(e) = built {
            panic!("{e}");
        }
        cases.push((module, path, None));
        kept += 1;
    }
    assert_eq!(kept, RANDOM, "too few random specs synthesize");

    // The narrow world's trees first: tests take the first IR case's world as the one
    // with `alarm` and `door`.
    let wide = random_trees::wide_world();
    let worlds = [
        ("ir_world.toml", random_trees::WORLD, TREES, 2, "ir"),
        (
            "ir_wide_world.toml",
            wide.as_str(),
            WIDE_TREES,
            64,
            "ir_wide",
        ),
    ];
    for (file, text, trees, flags, prefix) in worlds {
        ir_modules(&out, file, text, trees, flags, prefix, &mut cases);
    }

    let mut index = String::new();
    for (module, _, _) in &cases {
        let _ = writeln!(
            index,
            "include!(concat!(env!(\"OUT_DIR\"), \"/{module}.rs\"));"
        );
    }
    index.push_str("/// Every generated module: its name, its spec file and a runner.\n");
    index.push_str("pub const CASES: &[crate::Case] = &[\n");
    for (module, path, tree) in &cases {
        let tree = match tree {
            Some(t) => format!("Some({:?})", t.display().to_string()),
            None => "None".to_string(),
        };
        let _ = writeln!(
            index,
            "    crate::Case {{ module: {module:?}, spec: {:?}, tree: {tree}, run: crate::runner!({module}), traced: crate::traced_runner!({module}) }},",
            path.display().to_string()
        );
    }
    index.push_str("];\n");
    write_if_changed(&out.join("generated.rs"), &index);
}

/// `trees` random trees with `flags` flags over the world `text` (written to `file`),
/// each generated as module `{prefix}_{k}` and listed in `cases` with its tree's JSON.
fn ir_modules(
    out: &Path,
    file: &str,
    text: &str,
    trees: usize,
    flags: usize,
    prefix: &str,
    cases: &mut Vec<(String, PathBuf, Option<PathBuf>)>,
) {
    let world = out.join("random").join(file);
    write_if_changed(&world, text);
    let spec = Spec::parse(Source::new(file, text)).expect("IR world");
    let mut rng = bt_synth::simulate::Rng::new(0x7EE5);
    for k in 0..trees {
        let tree = random_trees::random_tree(&mut rng, &spec, flags);
        let module = format!("{prefix}_{k}");
        let json = out.join("random").join(format!("{module}.json"));
        write_if_changed(&json, &serde_json::to_string(&tree).expect("tree JSON"));
        let syn = Synthesis {
            stats: Stats {
                states: spec.world.num_states(),
                nodes: tree.nodes.len(),
                control_nodes: tree.control_nodes(),
                micros: 0,
                ..Stats::default()
            },
            tree,
            derived: Vec::new(),
            alternatives: Vec::new(),
        };
        let mut opts = Options::new(&module);
        opts.spec_name = file.to_string();
        let tokens =
            bt_synth::codegen::generate(&spec, &syn, &opts).unwrap_or_else(|e| panic!("{e}"));
        let source = bt_synth::codegen::format(tokens).unwrap_or_else(|e| panic!("{e}"));
        write_if_changed(&out.join(format!("{module}.rs")), &source);
        cases.push((module, world.clone(), Some(json)));
    }
}

/// Sets [`tools::Tool::cfg`] for each tool missing here, unless `CI` is set, and asks
/// cargo to probe again when something that could install it changes.
fn probe_tools() {
    for var in ["CI", "PATH", "BT_BTCPP_PYTHON", "BT_REFEREE_PYTHON"] {
        println!("cargo:rerun-if-env-changed={var}");
    }
    let ci = std::env::var_os("CI").is_some();
    let mut watch = std::collections::BTreeSet::new();
    for tool in tools::Tool::ALL {
        println!("cargo:rustc-check-cfg=cfg({})", tool.cfg());
        if ci || tool.find().is_ok() {
            continue;
        }
        println!("cargo:rustc-cfg={}", tool.cfg());
        match tool.python_var() {
            // A package manager installs into a directory on PATH.
            None => watch.extend(flat_path_dirs()),
            // A venv being filled; one not yet made is not seen (cargo would take a
            // missing path as changed on every build).
            Some(var) if std::env::var_os(var).is_none() => {
                watch.extend(tool.venv().filter(|v| v.is_dir()));
            }
            Some(_) => {}
        }
    }
    for path in watch {
        println!("cargo:rerun-if-changed={}", path.display());
    }
}

/// PATH's directories that hold no subdirectory: cargo scans a watched directory
/// recursively, cheap only for a plain `bin`.
fn flat_path_dirs() -> Vec<PathBuf> {
    let path = std::env::var_os("PATH").unwrap_or_default();
    std::env::split_paths(&path)
        .filter(|dir| dir.is_absolute())
        .filter(|dir| {
            let Ok(entries) = std::fs::read_dir(dir) else {
                return false;
            };
            let here = dir.canonicalize().ok();
            entries.flatten().all(|e| {
                let path = e.path();
                // A link back to the directory itself (Debian's `/usr/bin/X11`) is
                // harmless: cargo's scan skips the loop.
                !path.is_dir() || path.canonicalize().ok() == here
            })
        })
        .collect()
}

fn write_if_changed(path: &Path, text: &str) {
    if std::fs::read_to_string(path).ok().as_deref() != Some(text) {
        std::fs::write(path, text).expect("write to OUT_DIR");
    }
}
