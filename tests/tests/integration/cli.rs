//! The `bt-synth` binary where the process matters: a reader that goes away, an
//! output that cannot be written.

use std::io::{BufRead, BufReader, Read};
use std::path::PathBuf;
use std::process::{Command, Stdio};

fn example(name: &str) -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../examples/specs")).join(name)
}

fn bt_synth(args: &[&str]) -> Command {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_bt-synth-cli"));
    cmd.args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .env("RUST_BACKTRACE", "1");
    cmd
}

/// `bt-synth codegen SPEC | head -1`: the reader takes one line and closes the pipe;
/// the module is far longer than a pipe's buffer, so later writes fail with EPIPE. The
/// command exits 0, silently, without a panic.
#[test]
fn a_closed_pipe_is_a_clean_exit() {
    let spec = example("paper-example-1.toml");
    let mut child = bt_synth(&["codegen", spec.to_str().unwrap()])
        .spawn()
        .expect("run bt-synth");
    let mut stdout = BufReader::new(child.stdout.take().unwrap());
    let mut first = String::new();
    stdout.read_line(&mut first).unwrap();
    assert!(!first.is_empty(), "the module's first line");
    drop(stdout);
    let mut stderr = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut stderr)
        .unwrap();
    let status = child.wait().unwrap();
    assert_eq!(stderr, "", "nothing on stderr, no panic");
    assert_eq!(status.code(), Some(0), "{status}");

    // The same with the pipe closed before the first byte, and a failing command: its
    // exit code is kept (1: no solution), its message still goes to stderr.
    let unsolvable = PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/specs/unreachable-target.toml"
    ));
    for (args, code) in [
        (vec!["synth", spec.to_str().unwrap()], 0),
        (
            vec!["synth", unsolvable.to_str().unwrap(), "--format", "json"],
            1,
        ),
    ] {
        let mut child = bt_synth(&args).spawn().expect("run bt-synth");
        drop(child.stdout.take());
        let out = child.wait_with_output().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
        assert_eq!(out.status.code(), Some(code), "{args:?}: {stderr}");
        if code == 1 {
            assert!(
                stderr.starts_with("error: no behavior tree satisfies"),
                "{stderr}"
            );
        }
    }
}

/// Any other I/O error on standard output is a message and exit code 2, not a panic:
/// `/dev/full` fails every write with ENOSPC.
#[test]
#[cfg_attr(
    not(any(target_os = "linux", target_os = "freebsd")),
    ignore = "needs /dev/full"
)]
fn a_failing_stdout_is_an_error_message() {
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .expect("open /dev/full");
    let spec = example("paper-example-1.toml");
    let out = bt_synth(&["synth", spec.to_str().unwrap()])
        .stdout(full)
        .output()
        .expect("run bt-synth");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(
        stderr.starts_with("error: cannot write to standard output:"),
        "{stderr}"
    );
    assert_eq!(out.status.code(), Some(2), "{stderr}");
}

/// `bt-synth codegen` prints, in the repository's root, exactly the golden file; given
/// an absolute path (or run elsewhere), no path of this machine appears in the output.
#[test]
fn codegen_prints_the_golden_file_and_no_absolute_path() {
    let root = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
        .canonicalize()
        .unwrap();
    let run = |spec: &str, dir: &std::path::Path| {
        let out = bt_synth(&["codegen", spec])
            .current_dir(dir)
            .output()
            .expect("run bt-synth");
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8(out.stdout).unwrap()
    };
    let printed = run("examples/specs/paper-example-1.toml", &root);
    let golden = std::fs::read_to_string(root.join("tests/golden/paper_example_1.rs")).unwrap();
    assert!(
        printed == golden,
        "bt-synth codegen differs from tests/golden/paper_example_1.rs"
    );
    let absolute = root.join("examples/specs/paper-example-1.toml");
    // A directory of its own: the temporary directory itself may hold the checkout, and
    // a spec under the current directory is rightly named relative to it.
    let away = std::env::temp_dir().join(format!("bt-synth-elsewhere-{}", std::process::id()));
    std::fs::create_dir_all(&away).unwrap();
    let elsewhere = run(absolute.to_str().unwrap(), &away);
    let _ = std::fs::remove_dir(&away);
    assert!(!elsewhere.contains(root.to_str().unwrap()));
    assert!(!elsewhere.contains("include_str"));
    assert!(elsewhere.contains("from `paper-example-1.toml`"));
}

/// A spec with no solution, run from the tests' directory: stderr is the rustc-like
/// rendering (primary span, secondary labels, the chain as notes, the help), with the
/// spec named as given, never by an absolute path; `--format json` carries the labels.
#[test]
fn no_solution_is_rendered_with_labels_chain_and_help() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"));
    let out = bt_synth(&["synth", "specs/contradiction.toml"])
        .current_dir(dir)
        .output()
        .expect("run bt-synth");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    let expected = "\
error: no behavior tree satisfies `F hot`: `F hot` contradicts `G !hot`: every state satisfying `hot` violates it
 --> specs/contradiction.toml:2:32
  |
2 | task = \"G !obstacle & G !hot & F hot\"
  |                                ^^^^^
  |                       ------ every state satisfying `hot` violates this
  = note: the smallest set of task conjuncts that still has no solution: `G !hot`, `F hot`
  = help: without `F hot` the task has a solution
";
    assert_eq!(stderr, expected);
    assert!(!stderr.contains(dir), "{stderr}");

    let out = bt_synth(&["synth", "specs/contradiction.toml", "--format", "json"])
        .current_dir(dir)
        .output()
        .expect("run bt-synth");
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON on stdout");
    let labels = &doc["error"]["labels"];
    assert_eq!(labels.as_array().map(Vec::len), Some(1), "{doc}");
    assert_eq!(labels[0]["file"], "specs/contradiction.toml");
    assert_eq!(
        (&labels[0]["line"], &labels[0]["column"]),
        (&2.into(), &23.into())
    );
    assert_eq!(
        labels[0]["message"],
        "every state satisfying `hot` violates this"
    );
    assert_eq!(
        doc["error"]["help"],
        "without `F hot` the task has a solution"
    );
}
