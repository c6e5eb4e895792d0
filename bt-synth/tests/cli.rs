//! The `export` and `render` commands, run through the `bt-synth` binary: what they
//! print, what they write with `-o`, and what they refuse. Each test is one command.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The spec `name` of `examples/specs`.
fn example(name: &str) -> PathBuf {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../examples/specs")).join(name)
}

/// A directory of this process for the test `name`'s files.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("bt-synth-cli-{}-{name}", std::process::id()));
    fs::create_dir_all(&dir).unwrap();
    dir
}

/// `bt-synth ARGS` on the spec `spec` (the first argument after the subcommand).
fn run(command: &str, spec: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_bt-synth"))
        .arg(command)
        .arg(spec)
        .args(args)
        .output()
        .unwrap()
}

/// The standard output of a run that succeeded.
fn stdout(out: &Output) -> String {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout.clone()).unwrap()
}

#[test]
fn the_export_command_prints_or_writes_the_model() {
    let spec = example("paper-example-2.toml");
    let printed = stdout(&run("export", &spec, &["--format", "promela"]));
    assert!(printed.starts_with("/* bt-synth: the closed loop of"));
    let file = scratch("promela").join("model.pml");
    let out = run(
        "export",
        &spec,
        &[
            "--format",
            "promela",
            "-o",
            file.to_str().unwrap(),
            "--force",
        ],
    );
    assert_eq!(stdout(&out), "");
    assert_eq!(fs::read_to_string(&file).unwrap(), printed);
}

#[test]
fn the_btcpp_export_writes_its_sidecar_beside_the_xml() {
    let spec = example("paper-example-2.toml");
    let dir = scratch("btcpp");
    let xml = dir.join("tree.xml");
    let out = run(
        "export",
        &spec,
        &["--format", "btcpp", "-o", xml.to_str().unwrap()],
    );
    assert_eq!(stdout(&out), "");
    let sidecar: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(dir.join("tree.sidecar.json")).unwrap()).unwrap();
    assert_eq!(sidecar["main_tree"], "paper-example-2");
    assert!(fs::read_to_string(&xml)
        .unwrap()
        .contains("<TreeNodesModel>"));
}

#[test]
fn the_render_command_writes_or_prints_and_refuses_what_it_cannot_draw() {
    let spec = example("paper-example-2.toml");
    let opts = ["--steps", "10", "--env", "cooperative", "--seed", "0"];
    let render = |what: &str, more: &[&str]| {
        let mut args = vec!["--what", what];
        args.extend(opts);
        args.extend(more);
        run("render", &spec, &args)
    };
    for what in ["world", "run", "tree"] {
        let svg = stdout(&render(what, &[]));
        assert!(roxmltree::Document::parse(&svg).is_ok(), "{what}");
    }
    let file = scratch("render").join("run.svg");
    assert_eq!(stdout(&render("run", &["-o", file.to_str().unwrap()])), "");
    assert!(fs::read_to_string(&file)
        .unwrap()
        .contains("class=\"tick\""));
    // The synthesized tree verifies: there is no counterexample to draw.
    let out = render("counterexample", &[]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("is verified"), "{err}");
    assert_eq!(out.status.code(), Some(2), "{err}");
}
