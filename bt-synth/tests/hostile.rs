//! Large and adversarial input, run through the `bt-synth` command as a user would:
//! every case is a clear error (exit 2, located) or a correct result, never a panic,
//! a hang, a wrapped id or a lost file. Each test is one such case.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use bt_synth::limits::{MAX_CONJUNCTS, MAX_SIM_STEPS, MAX_SPEC_BYTES};

/// The README's corridor world, with the task left to the caller.
const WORLD: &str = r##"environment = ["alarm"]
assumptions = "GF !alarm"

[world]
kind = "grid"
start = "S"
map = """
#######
#S..^L#
#D.####
#######
"""

[world.legend]
"#" = ["obstacle"]
"." = []
"D" = ["dock"]
"L" = ["lab"]
"^" = { labels = [], enter = ["east"] }
"##;

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir()
        .join(format!("bt-hostile-{}", std::process::id()))
        .join(name);
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    dir
}

/// A spec file in `dir` whose task is `task`.
fn spec(dir: &Path, task: &str) -> PathBuf {
    let path = dir.join("spec.toml");
    fs::write(&path, format!("task = \"{task}\"\n{WORLD}")).unwrap();
    path
}

fn run(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_bt-synth"))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap()
}

/// Exit code 2 and standard error, which must name `at` (`file:line:col`) if given.
fn bad_input(out: &Output, at: Option<&str>) -> String {
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    if let Some(at) = at {
        assert!(err.contains(&format!("--> {at}")), "{err}");
    }
    err
}

fn repeat(item: &str, n: usize, sep: &str) -> String {
    vec![item; n].join(sep)
}

#[test]
fn a_goal_repeated_thousands_of_times_is_one_goal_not_wrapped_node_ids() {
    // 5,462 copies of `F dock`, one goal each, would push the tree past 65,536 nodes and
    // wrap the 16-bit ids. A conjunct written twice is one obligation: the tree has one goal for it
    // (a tree too large for its ids is refused by `Tree::check_size`, tested there).
    let dir = scratch("nodes");
    spec(&dir, &repeat("F dock", 5462, " & "));
    let out = run(&dir, &["synth", "spec.toml"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(text.matches("BT2: F dock").count(), 1, "{text}");
    let out = run(&dir, &["simulate", "spec.toml", "--steps", "10"]);
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stdout).contains("labels {dock}"));
}

#[test]
fn conjunct_counts_are_capped_and_loading_many_is_fast_enough_to_finish() {
    let dir = scratch("conjuncts");
    spec(&dir, &repeat("G !obstacle", MAX_CONJUNCTS, " & "));
    let out = run(&dir, &["parse", "spec.toml"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    spec(&dir, &repeat("G !obstacle", 30_000, " & "));
    let err = bad_input(&run(&dir, &["parse", "spec.toml"]), None);
    assert!(
        err.contains(&format!("30000 conjuncts; at most {MAX_CONJUNCTS}")),
        "{err}"
    );
    // The caret is under conjunct number MAX_CONJUNCTS + 1.
    let column = 1 + "task = \"".len() + MAX_CONJUNCTS * "G !obstacle & ".len();
    assert!(err.contains(&format!("spec.toml:1:{column}")), "{err}");
}

#[test]
fn formulas_longer_than_the_limit_are_refused_where_they_pass_it() {
    let dir = scratch("length");
    spec(&dir, &repeat("G !obstacle", 100_000, " & "));
    let err = bad_input(
        &run(&dir, &["synth", "spec.toml"]),
        Some("spec.toml:1:1048585"),
    );
    assert!(err.contains("at most 1048576 are supported"), "{err}");
}

#[test]
fn long_unknown_names_get_no_slow_suggestion() {
    let dir = scratch("unknown");
    let long = "y".repeat(20_000);
    let task: Vec<String> = (0..40).map(|i| format!("F x{i}{long}")).collect();
    let text = format!("task = \"{}\"\n{}", task.join(" & "), WORLD).replace(
        r#""L" = ["lab"]"#,
        &format!("\"L\" = [\"lab\"]\n\"l\" = [\"{long}\"]"),
    );
    fs::write(dir.join("spec.toml"), text).unwrap();
    let err = bad_input(&run(&dir, &["parse", "spec.toml"]), Some("spec.toml:1:11"));
    assert!(err.contains("unknown proposition"), "{err}");
    assert!(!err.contains("did you mean"), "{err}");
}

#[test]
fn simulation_steps_beyond_the_limit_are_refused_not_allocated() {
    let dir = scratch("steps");
    spec(&dir, "G !obstacle & F dock");
    for steps in ["18446744073709551615", "1000000000"] {
        let err = bad_input(
            &run(&dir, &["simulate", "spec.toml", "--steps", steps]),
            None,
        );
        assert!(
            err.contains(&format!("--steps {steps}: at most {MAX_SIM_STEPS} ticks")),
            "{err}"
        );
    }
    let json = run(
        &dir,
        &[
            "simulate",
            "spec.toml",
            "--steps",
            "18446744073709551615",
            "--format",
            "json",
        ],
    );
    assert_eq!(json.status.code(), Some(2));
    let v: serde_json::Value = serde_json::from_slice(&json.stdout).unwrap();
    assert_eq!(v["error"]["kind"], "limit");
}

#[test]
fn the_streamed_simulation_is_the_collected_run() {
    let dir = scratch("stream");
    let path = spec(&dir, "G !obstacle & F dock & GF lab & G(alarm -> !lab)");
    let out = run(
        &dir,
        &[
            "simulate",
            "spec.toml",
            "--steps",
            "40",
            "--format",
            "json",
            "--seed",
            "3",
        ],
    );
    assert!(out.status.success());
    let streamed: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let spec = bt_synth::Spec::load(&path).unwrap();
    let syn = bt_synth::synthesize(&spec).unwrap();
    let assumptions = bt_synth::verify::assumptions_of(&spec, &syn);
    let trace = bt_synth::simulate::simulate(
        &spec,
        &syn.tree,
        &assumptions,
        bt_synth::simulate::Strategy::Random,
        40,
        3,
    );
    let whole = bt_synth::export::json::document(
        serde_json::json!({ "ok": true, "derived_assumptions": syn.derived, "trace": trace }),
    );
    assert_eq!(streamed, whole);
    // Byte for byte what serde_json prints for the whole object.
    assert_eq!(
        String::from_utf8_lossy(&out.stdout),
        format!("{}\n", serde_json::to_string_pretty(&whole).unwrap())
    );
    let none = run(
        &dir,
        &["simulate", "spec.toml", "--steps", "0", "--format", "json"],
    );
    let v: serde_json::Value = serde_json::from_slice(&none.stdout).unwrap();
    assert_eq!(v["trace"], serde_json::json!([]));
}

#[test]
fn export_never_overwrites_the_spec_nor_an_existing_file_unasked() {
    let dir = scratch("export");
    let path = spec(&dir, "G !obstacle & F dock");
    let original = fs::read(&path).unwrap();
    let export = |out: &str, force: bool| {
        let mut args = vec!["export", "spec.toml", "--format", "promela", "-o", out];
        if force {
            args.push("--force");
        }
        run(&dir, &args)
    };
    for force in [false, true] {
        let err = bad_input(&export("spec.toml", force), None);
        assert!(err.contains("it is the input `spec.toml`"), "{err}");
        assert!(err.contains("refusing to write `spec.toml`"), "{err}");
    }
    assert!(export("out.pml", false).status.success());
    let err = bad_input(&export("out.pml", false), None);
    assert!(
        err.contains("the file exists") && err.contains("--force"),
        "{err}"
    );
    assert!(export("out.pml", true).status.success());
    assert!(fs::read_to_string(dir.join("out.pml"))
        .unwrap()
        .contains("ltl"));
    #[cfg(unix)]
    {
        std::os::unix::fs::symlink("spec.toml", dir.join("link.pml")).unwrap();
        let err = bad_input(&export("link.pml", true), None);
        assert!(err.contains("it is the input"), "{err}");
        fs::write(dir.join("other"), "keep").unwrap();
        std::os::unix::fs::symlink("other", dir.join("link2.pml")).unwrap();
        let err = bad_input(&export("link2.pml", false), None);
        assert!(err.contains("symbolic link"), "{err}");
        assert!(export("link2.pml", true).status.success());
        assert_eq!(fs::read_to_string(dir.join("other")).unwrap(), "keep");
    }
    // A write that fails leaves nothing behind and no temporary file.
    let err = bad_input(&export("missing/out.pml", true), None);
    assert!(err.contains("cannot write `missing/out.pml`"), "{err}");
    assert_eq!(fs::read(&path).unwrap(), original);
    let temps: Vec<_> = fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().ends_with(".tmp"))
        .collect();
    assert!(temps.is_empty(), "{temps:?}");
}

#[test]
fn special_and_oversized_files_are_refused_before_reading() {
    let dir = scratch("special");
    spec(&dir, "G !obstacle & F dock");
    #[cfg(unix)]
    {
        let err = bad_input(&run(&dir, &["parse", "/dev/zero"]), None);
        assert!(
            err.contains("cannot read spec `/dev/zero`: it is a device"),
            "{err}"
        );
        let err = bad_input(
            &run(&dir, &["check", "spec.toml", "--tree", "/dev/zero"]),
            None,
        );
        assert!(
            err.contains("cannot read tree `/dev/zero`: it is a device"),
            "{err}"
        );
        let made = Command::new("mkfifo").arg(dir.join("fifo")).status();
        if made.is_ok_and(|s| s.success()) {
            // Opening a FIFO with no writer would block for ever.
            let err = bad_input(&run(&dir, &["parse", "fifo"]), None);
            assert!(
                err.contains("cannot read spec `fifo`: it is a FIFO"),
                "{err}"
            );
        }
    }
    let big = dir.join("big.toml");
    let file = fs::File::create(&big).unwrap();
    file.set_len(MAX_SPEC_BYTES + 1).unwrap();
    let err = bad_input(&run(&dir, &["parse", "big.toml"]), Some("big.toml:1:1"));
    assert!(
        err.contains(&format!(
            "is {} bytes; at most {MAX_SPEC_BYTES}",
            MAX_SPEC_BYTES + 1
        )),
        "{err}"
    );
}

#[test]
fn paths_are_relative_under_the_cwd_and_as_given_elsewhere() {
    let dir = scratch("paths");
    spec(&dir, "G !obstacle & F nothing_here");
    fs::create_dir_all(dir.join("sub")).unwrap();
    let abs = dir.join("spec.toml").display().to_string();
    // Inside the current directory: relative, however it was given.
    let err = bad_input(&run(&dir, &["parse", &abs]), Some("spec.toml:1:"));
    assert!(!err.contains(&abs), "{err}");
    let err = bad_input(&run(&dir, &["codegen", &abs]), Some("spec.toml:1:"));
    assert!(!err.contains(&abs), "{err}");
    // Elsewhere: as given, by every command.
    for cmd in ["parse", "synth", "codegen"] {
        let err = bad_input(&run(&dir.join("sub"), &[cmd, &abs]), None);
        assert!(err.contains(&format!("--> {abs}:1:")), "{cmd}: {err}");
    }
    // A generated file never holds the absolute path, even when given one.
    spec(&dir, "G !obstacle & F dock");
    let out = run(&dir.join("sub"), &["codegen", &abs]);
    assert!(out.status.success());
    let code = String::from_utf8(out.stdout).unwrap();
    assert!(code.contains("from `spec.toml`"), "{}", &code[..200]);
    assert!(!code.contains(&abs));
    spec(&dir, "G !obstacle & F nothing_here");
    let err = bad_input(
        &run(
            &dir.join("sub"),
            &["check", "../spec.toml", "--tree", "../none.json"],
        ),
        None,
    );
    assert!(err.contains("--> ../spec.toml:1:"), "{err}");
    spec(&dir, "G !obstacle & F dock");
    let tree = dir.join("none.json").display().to_string();
    let err = bad_input(&run(&dir, &["check", "spec.toml", "--tree", &tree]), None);
    assert!(err.contains("cannot read tree `none.json`"), "{err}");
}

#[test]
fn printed_modules_hold_no_absolute_path_and_wide_formulas_stay_shallow() {
    let dir = scratch("codegen");
    spec(
        &dir,
        &format!("G !obstacle & F ({})", repeat("dock", 30_000, " | ")),
    );
    let out = run(&dir, &["codegen", "spec.toml"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let code = String::from_utf8(out.stdout).unwrap();
    assert!(!code.contains("include_str!"));
    assert!(!code.contains(&dir.display().to_string()));
    let file = syn::parse_file(&code).expect("the module parses");
    assert_eq!(file.items.len(), 1);
    // Grouped 16 to a level: no line of the formula runs on without a parenthesis.
    let longest = code
        .split(['(', ')'])
        .map(|s| s.matches("is_dock()").count())
        .max()
        .unwrap();
    assert!(longest <= 16, "{longest} operands in one group");
}

/// Per-state tables are byte strings: a few bytes of source per cell (integer arrays took
/// about 80, and gigabytes of tokens to format).
#[test]
fn generated_modules_take_a_few_bytes_per_cell() {
    let n = 200;
    let mut map = String::new();
    for r in 0..n {
        for c in 0..n {
            map.push(match (r, c) {
                (1, 1) => 'S',
                (r, c) if r == n - 2 && c == n - 2 => 'D',
                (1, c) if c == n - 2 => 'L',
                (r, c) if r == 0 || c == 0 || r == n - 1 || c == n - 1 => '#',
                (r, c) if r % 4 == 2 && c % 7 != 0 => '#',
                _ => '.',
            });
        }
        map.push('\n');
    }
    let text = WORLD.replace("#######\n#S..^L#\n#D.####\n#######\n", &map);
    let text = format!("task = \"G !obstacle & F dock & GF lab & G(alarm -> !lab)\"\n{text}");
    let spec = bt_synth::Spec::parse(bt_synth::Source::new("big.toml", text)).unwrap();
    assert_eq!(spec.world.num_states(), n * n);
    let syn = bt_synth::synthesize(&spec).unwrap();
    let opts = bt_synth::codegen::Options::new("big");
    let code = bt_synth::codegen::format(bt_synth::codegen::generate(&spec, &syn, &opts).unwrap())
        .unwrap();
    let per_cell = code.len() / (n * n);
    assert!(per_cell < 32, "{per_cell} bytes per cell");
}

#[test]
fn simulate_draws_one_summary_map_and_per_tick_maps_only_when_asked() {
    let dir = scratch("summary-map");
    spec(&dir, "G !obstacle & F dock & GF lab & G(alarm -> !lab)");
    let text = |args: &[&str]| {
        let out = run(&dir, args);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8_lossy(&out.stdout).into_owned()
    };
    let summary = text(&["simulate", "spec.toml", "--steps", "30", "--map"]);
    assert_eq!(summary.matches("map of the run").count(), 1, "{summary}");
    assert!(!summary.contains('@'), "no per-tick map: {summary}");
    // The map ends the output and marks where the run ended.
    let map = &summary[summary.find("map of the run").unwrap()..];
    let grid = &map[map.find('\n').unwrap()..];
    assert_eq!(grid.matches('X').count(), 1, "{map}");
    assert!(map.contains('*'), "{map}");
    let every = text(&["simulate", "spec.toml", "--steps", "30", "--map-every-tick"]);
    assert_eq!(every.matches('@').count(), 30, "one map per tick");
    assert!(!every.contains("map of the run"));
}
