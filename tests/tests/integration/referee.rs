//! The omega referee: `tests/referee/soak.py` generates random small specs with its own
//! generator, decides each with an exact GR(1) solver (omega, in
//! `tests/referee/referee.py`, which reads the spec and builds the world itself), and
//! compares with what the `bt-synth` command answers in strict mode (`--mode strict`)
//! and in derive mode. Independence is the point: our own soak shares its generator and
//! checker with the code under test.
//!
//! Needs a Python with `omega==0.4.0` and `dd==0.6.0`: `BT_REFEREE_PYTHON`, or the venv
//! `target/referee-venv` that `.ci/run` creates. Without one (and `CI` unset) the test
//! is listed as ignored (`bt_tests::tools`).
//!
//! Every category of disagreement is fatal. The specs come from the generator's default
//! profile, `wide` (3-8 environment propositions, up to 8 reach goals). A spec the binary
//! refuses at one of its documented size limits is neither an agreement nor a
//! disagreement: the soak counts it apart as `refused-limit` and this test prints the
//! count. To make such refusals fatal, set `REFUSALS = "disagree"` in
//! `tests/referee/soak.py`. A disagreement on one of the exact specs in that file's
//! `KNOWN` (a bt-synth bug, minimized and explained under `tests/referee/disagreements/`)
//! is printed and counted apart, not fatal.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use bt_tests::tools::Tool;

/// Seeds of the CI soak.
const SEEDS: &str = "300";
/// Worker processes (the CI machine has 2 cores).
const JOBS: &str = "2";

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("workspace root")
        .to_path_buf()
}

fn run(python: &Path, args: &[&str]) -> (bool, String) {
    let out = Command::new(python)
        .args(args)
        .current_dir(root())
        .output()
        .expect("run the referee");
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    (out.status.success(), text)
}

#[test]
#[cfg_attr(
    bt_no_referee,
    ignore = "needs a Python with omega and dd: target/referee-venv (.ci/run makes it) or $BT_REFEREE_PYTHON"
)]
fn referee_agrees_with_synthesis_on_random_specs() {
    let python = Tool::Referee.require();
    // The referee's own hand-made ground truth first: a referee that fails it
    // judges nothing.
    let (ok, text) = run(&python, &["tests/referee/referee.py", "selftest"]);
    assert!(ok, "the referee fails its own ground truth:\n{text}");
    // And its internal cross-checks: omega's own GR(1) solver where the readings
    // coincide, an explicit graph search for the positions the environment is doomed in
    // (on the first generator's specs, few enough propositions for that search).
    let (ok, text) = run(
        &python,
        &[
            "tests/referee/referee.py",
            "crosscheck",
            "--count",
            "100",
            "--profile",
            "classic",
        ],
    );
    assert!(ok, "the referee fails its cross-checks:\n{text}");

    let bin = env!("CARGO_BIN_EXE_bt-synth-cli");
    let out_dir = root().join("target/referee-soak");
    let args = [
        "tests/referee/soak.py",
        "--seeds",
        SEEDS,
        "--jobs",
        JOBS,
        "--bin",
        bin,
        "--out",
        out_dir.to_str().unwrap(),
        "--fatal",
        "all",
    ];
    let (ok, text) = run(&python, &args);
    let _ = writeln!(
        std::io::stderr(),
        "referee soak (strict and derive mode compared, every category fatal):\n{text}"
    );
    assert!(ok, "the referee disagrees with bt-synth:\n{text}");
    // The soak must have judged specs and compared verdicts, or it proved nothing.
    let closing = text
        .lines()
        .find_map(|l| l.strip_prefix("soak: "))
        .expect("the soak's closing line");
    // "soak: 709 agree, 0 disagree, 0 fatal, 4 refused-limit (not compared), 0 known (not fatal)"
    let count = |what: &str| -> usize {
        closing
            .split(", ")
            .find_map(|part| part.split_once(what)?.0.trim().parse().ok())
            .unwrap_or_else(|| panic!("no `{what}` count in the soak's closing line: {closing}"))
    };
    let agreed = count(" agree");
    let refused = count(" refused-limit");
    let _ = writeln!(
        std::io::stderr(),
        "referee soak: {agreed} agreements, {} disagreements, {refused} specs refused at a \
         size limit (not compared, not counted as disagreements), {} known disagreements \
         (bt-synth bugs in tests/referee/disagreements, not fatal)",
        count(" disagree"),
        count(" known")
    );
    assert!(agreed >= 300, "only {agreed} comparisons:\n{text}");
    assert!(
        text.contains("strict mode: ran on"),
        "strict verdicts were not compared:\n{text}"
    );
}
