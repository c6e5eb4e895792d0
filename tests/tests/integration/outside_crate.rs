//! The product as a user meets it: a crate outside this workspace, with path
//! dependencies on `bt-synth-runtime` (feature `macros`) and `bt-synth` (build dependency),
//! uses both `synthesize!` and the build-script API on the paper's Example 1, builds,
//! and runs; then each of its specs in turn is changed to one with no solution, and the
//! build fails with the library's message.
//!
//! Slow the first time (it compiles the dependencies); it builds into the target
//! directory trybuild uses, so the two share that work.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const BUILD_RS: &str = r#"fn main() -> Result<(), bt_synth::build::BuildError> {
    bt_synth::build::Builder::new()
        .spec("specs/built.toml")
        .module("built")
        .compile()?;
    Ok(())
}
"#;

const MAIN_RS: &str = r#"#![deny(warnings)]

bt_synth_runtime::synthesize!(mod expanded from "specs/expanded.toml");
include!(concat!(env!("OUT_DIR"), "/built.rs"));

fn main() {
    let (mut a, mut b) = (expanded::Tree::new(), built::Tree::new());
    let (mut sa, mut sb) = (expanded::State::INITIAL, built::State::INITIAL);
    let mut seed = 7u32;
    let (mut in_a, mut in_b) = (false, false);
    for _ in 0..2000 {
        in_a |= sa.has(expanded::Label::A);
        in_b |= sa.has(expanded::Label::B);
        seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        let bits = u8::from(seed >> 30 == 0);
        let (status_a, act_a) = a.tick(sa, &expanded::Env::from_bits(bits));
        let (status_b, act_b) = b.tick(sb, &built::Env::from_bits(bits));
        assert_eq!((status_a, act_a.index()), (status_b, act_b.index()));
        sa = expanded::tau(sa, act_a);
        sb = built::tau(sb, act_b);
    }
    assert!(in_a && in_b, "the run reaches A and B");
    println!("ok: both modules agree over 2000 ticks; derived {:?}", built::DERIVED_ASSUMPTIONS);
}
"#;

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn cargo(dir: &Path, args: &[&str]) -> Output {
    let target = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .parent()
        .expect("target dir")
        .join("tests")
        .join("trybuild");
    Command::new(env!("CARGO"))
        .args(args)
        .current_dir(dir)
        .env("CARGO_TARGET_DIR", target)
        .env("CARGO_TERM_COLOR", "never")
        .env_remove("BT_SYNTH_SPEC_DIR")
        .output()
        .expect("run cargo")
}

fn text(out: &Output) -> String {
    format!(
        "{}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    )
}

#[test]
fn outside_crate_builds_runs_and_fails_without_a_solution() {
    let root = workspace().canonicalize().unwrap();
    let dir = std::env::temp_dir().join(format!("bt-synth-outside-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("src")).unwrap();
    std::fs::create_dir_all(dir.join("specs")).unwrap();
    let example = root.join("examples/specs/paper-example-1.toml");
    for name in ["built", "expanded"] {
        std::fs::copy(&example, dir.join(format!("specs/{name}.toml"))).unwrap();
    }
    let manifest = format!(
        "[package]\nname = \"outside-agent\"\nversion = \"0.1.0\"\nedition = \"2021\"\npublish = false\n\n\
         # Its own workspace: it is not part of any other.\n[workspace]\n\n\
         [dependencies]\nbt-synth-runtime = {{ path = {:?}, features = [\"macros\"] }}\n\n\
         [build-dependencies]\nbt-synth = {{ path = {:?} }}\n",
        root.join("bt-runtime").display().to_string(),
        root.join("bt-synth").display().to_string(),
    );
    std::fs::write(dir.join("Cargo.toml"), manifest).unwrap();
    std::fs::write(dir.join("build.rs"), BUILD_RS).unwrap();
    std::fs::write(dir.join("src/main.rs"), MAIN_RS).unwrap();
    // The workspace's versions of every dependency, so their builds are shared.
    std::fs::copy(root.join("Cargo.lock"), dir.join("Cargo.lock")).unwrap();

    let run = cargo(&dir, &["run", "--quiet"]);
    assert!(run.status.success(), "build or run failed:\n{}", text(&run));
    assert!(
        String::from_utf8_lossy(&run.stdout).contains("ok: both modules agree"),
        "{}",
        text(&run)
    );

    // The macro's spec has no solution now: a compile error with the explanation.
    let unreachable = root.join("tests/specs/unreachable-target.toml");
    std::fs::copy(&unreachable, dir.join("specs/expanded.toml")).unwrap();
    let failed = cargo(&dir, &["build", "--quiet"]);
    let shown = text(&failed);
    assert!(!failed.status.success(), "{shown}");
    assert!(
        shown.contains(
            "error: no behavior tree satisfies `F A`: no state satisfying `A` is reachable"
        ),
        "{shown}"
    );
    assert!(shown.contains("--> specs/expanded.toml:2:23"), "{shown}");
    assert!(
        shown.contains("src/main.rs:3:"),
        "spanned on the macro's spec argument:\n{shown}"
    );

    // Restore it, and break the build script's spec instead: the same message from the
    // builder's error value.
    std::fs::copy(&example, dir.join("specs/expanded.toml")).unwrap();
    std::fs::copy(&unreachable, dir.join("specs/built.toml")).unwrap();
    let failed = cargo(&dir, &["build", "--quiet"]);
    let shown = text(&failed);
    assert!(!failed.status.success(), "{shown}");
    assert!(
        shown.contains(
            "Error: no behavior tree satisfies `F A`: no state satisfying `A` is reachable"
        ),
        "{shown}"
    );
    assert!(shown.contains("--> specs/built.toml:2:23"), "{shown}");

    let _ = std::fs::remove_dir_all(&dir);
}

/// A crate that only uses the macro depends on the runtime alone, and its dependency
/// tree has neither the command's dependency (clap) nor prettyplease nor serde_json:
/// `bt-synth-macros` takes `bt-synth` without default features (`format`, `json`).
#[test]
fn a_macro_user_builds_no_cli_dependencies() {
    let root = workspace().canonicalize().unwrap();
    let dir = std::env::temp_dir().join(format!("bt-synth-macro-only-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("src")).unwrap();
    let manifest = format!(
        "[package]\nname = \"macro-only\"\nversion = \"0.1.0\"\nedition = \"2021\"\npublish = false\n\n\
         [workspace]\n\n\
         [dependencies]\nbt-synth-runtime = {{ path = {:?}, features = [\"macros\"] }}\n",
        root.join("bt-runtime").display().to_string(),
    );
    std::fs::write(dir.join("Cargo.toml"), manifest).unwrap();
    std::fs::write(dir.join("src/main.rs"), "fn main() {}\n").unwrap();
    std::fs::copy(root.join("Cargo.lock"), dir.join("Cargo.lock")).unwrap();

    let tree = cargo(&dir, &["tree", "--prefix", "none", "--format", "{p}"]);
    assert!(tree.status.success(), "cargo tree failed:\n{}", text(&tree));
    let listed = String::from_utf8_lossy(&tree.stdout);
    let names: Vec<&str> = listed
        .lines()
        .filter_map(|l| l.split_whitespace().next())
        .collect();
    for wanted in ["bt-synth-runtime", "bt-synth-macros", "bt-synth", "syn"] {
        assert!(names.contains(&wanted), "{wanted} missing from\n{listed}");
    }
    for unwanted in ["clap", "clap_builder", "prettyplease", "serde_json"] {
        assert!(!names.contains(&unwanted), "{unwanted} in\n{listed}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
