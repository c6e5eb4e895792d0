//! The external tools some tests need (SPIN with gcc, and Python venvs with
//! BehaviorTree.CPP's bindings, `jsonschema` and the omega referee), found one way both
//! by `build.rs` and by the tests at run time.
//!
//! libtest cannot skip a test once it runs, so `build.rs` decides beforehand: without
//! `CI` set, a tool it does not find sets the tool's [`Tool::cfg`], and the tests that
//! need it are compiled `#[ignore = "why"]`, so `cargo test` lists them as ignored,
//! with the reason. With `CI` set it sets none: every such test runs, and a missing
//! tool fails it. A test that runs calls [`Tool::require`] and fails if the tool is
//! missing then, so it never passes without having run.
//!
//! `build.rs` looks again when `CI`, `PATH`, `BT_BTCPP_PYTHON` or `BT_REFEREE_PYTHON`
//! changes, when a plain directory on `PATH` does (a package installed), or when an
//! existing venv does; a venv made where there was none is seen once `build.rs` runs
//! again (`touch tests/build.rs`).

use std::path::{Path, PathBuf};
use std::process::Command;

/// A tool some tests need.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tool {
    /// `spin`, and `gcc` to compile the verifiers it writes.
    Spin,
    /// A Python with `behaviortreepy` (BehaviorTree.CPP v4): `$BT_BTCPP_PYTHON`, else
    /// the venv `target/btcpp-venv`.
    Btcpp,
    /// A Python with `jsonschema`, from the same places as [`Tool::Btcpp`].
    JsonSchema,
    /// A Python with `omega` and `dd.cudd`: `$BT_REFEREE_PYTHON`, else the venv
    /// `target/referee-venv`.
    Referee,
}

impl Tool {
    /// Every tool.
    pub const ALL: [Tool; 4] = [Tool::Spin, Tool::Btcpp, Tool::JsonSchema, Tool::Referee];

    /// The `cfg` that `build.rs` sets when the tool is missing (and `CI` is not set).
    pub fn cfg(self) -> &'static str {
        match self {
            Tool::Spin => "bt_no_spin",
            Tool::Btcpp => "bt_no_btcpp",
            Tool::JsonSchema => "bt_no_jsonschema",
            Tool::Referee => "bt_no_referee",
        }
    }

    /// The environment variable naming the tool's Python, if it is one.
    pub fn python_var(self) -> Option<&'static str> {
        match self {
            Tool::Spin => None,
            Tool::Btcpp | Tool::JsonSchema => Some("BT_BTCPP_PYTHON"),
            Tool::Referee => Some("BT_REFEREE_PYTHON"),
        }
    }

    /// The venv `.ci/run` makes for the tool, under the workspace's `target/`.
    pub fn venv(self) -> Option<PathBuf> {
        let name = match self {
            Tool::Spin => return None,
            Tool::Btcpp | Tool::JsonSchema => "btcpp-venv",
            Tool::Referee => "referee-venv",
        };
        Some(workspace().join("target").join(name))
    }

    /// The program to run (`spin`, or the Python), or why there is none.
    pub fn find(self) -> Result<PathBuf, String> {
        let (python, imports) = match self {
            Tool::Spin => {
                for (program, flag) in [("spin", "-V"), ("gcc", "--version")] {
                    if !runs(Command::new(program).arg(flag)) {
                        return Err(format!("`{program}` is not installed"));
                    }
                }
                return Ok(PathBuf::from("spin"));
            }
            Tool::Btcpp => (self.python(), "behaviortreepy"),
            Tool::JsonSchema => (self.python(), "jsonschema"),
            Tool::Referee => (self.python(), "omega, dd.cudd"),
        };
        match Command::new(&python)
            .arg("-c")
            .arg(format!("import {imports}"))
            .output()
        {
            Ok(out) if out.status.success() => Ok(python),
            Ok(_) => Err(format!("{} cannot `import {imports}`", python.display())),
            Err(e) => Err(format!("cannot run {}: {e}", python.display())),
        }
    }

    /// Where to get the tool.
    pub fn hint(self) -> &'static str {
        match self {
            Tool::Spin => "apt-get install spin gcc, as .ci/run does",
            Tool::Btcpp | Tool::JsonSchema => {
                ".ci/run makes target/btcpp-venv; or set BT_BTCPP_PYTHON to a Python with it"
            }
            Tool::Referee => {
                ".ci/run makes target/referee-venv; or set BT_REFEREE_PYTHON to a Python with it"
            }
        }
    }

    /// [`Tool::find`], or a panic that says what is missing and where to get it.
    #[track_caller]
    pub fn require(self) -> PathBuf {
        match self.find() {
            Ok(program) => program,
            Err(why) => {
                let ci = if std::env::var_os("CI").is_some() {
                    ", and CI is set"
                } else {
                    ""
                };
                panic!("{why}{ci} ({})", self.hint())
            }
        }
    }

    /// The Python to try: `$VAR` if set, else the venv's.
    fn python(self) -> PathBuf {
        let var = self.python_var().expect("a Python tool");
        match std::env::var_os(var) {
            Some(p) => PathBuf::from(p),
            None => self.venv().expect("a venv").join("bin/python"),
        }
    }
}

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("workspace root")
        .to_path_buf()
}

/// Whether the command starts and exits 0 (its output discarded).
fn runs(command: &mut Command) -> bool {
    command.output().is_ok_and(|o| o.status.success())
}
