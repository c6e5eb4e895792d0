//! The verifier end to end: every example spec and every hand-written spec under
//! `tests/specs/` synthesizes to a tree that `bt-synth check` verifies (the product
//! sizes and times are printed: run with `--nocapture`, in `--release` for real
//! figures); `check`'s exit codes, JSON, `--tree` and `--assume`; bad trees are errors.

use std::path::{Path, PathBuf};

use bt_synth::tree::Entry;
use bt_synth::verify::{VacuityKind, Verdict};
use bt_synth::{ErrorKind, Spec};
use bt_tests::cli::{self, CheckOptions};

const EXAMPLES: [&str; 5] = [
    "paper-example-1.toml",
    "paper-example-2.toml",
    "paper-example-3.toml",
    "paper-example-3-left.toml",
    "paper-example-3-right.toml",
];

/// Hand-written specs that synthesize.
const TEST_SPECS: [&str; 4] = [
    "response.toml",
    "invariance.toml",
    "explicit.toml",
    "reach-then-invariance.toml",
];

fn example(name: &str) -> PathBuf {
    Path::new(bt_examples::SPEC_DIR).join(name)
}

fn test_spec(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("specs")
        .join(name)
}

fn scratch(name: &str) -> PathBuf {
    Path::new(env!("CARGO_TARGET_TMPDIR")).join(name)
}

fn check(path: &Path, opts: &CheckOptions) -> Result<String, (u8, String)> {
    cli::check(path, opts, false).map_err(|f| {
        (
            f.code,
            format!("{}\n{}", f.stdout.unwrap_or_default(), f.error),
        )
    })
}

/// Synthesize and verify `path`, print the figures, and return the verdict.
fn verify_and_report(path: &Path) -> Verdict {
    let spec = Spec::load(path).unwrap();
    let (syn, verdict) = bt_synth::verify::synthesize_verified(&spec)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let s = verdict.stats();
    println!(
        "{:<28} {:>4} world states, tree {:>3} nodes: product {:>6} states, {:>7} edges ({} tree memories, {} env valuations, {} monitor bits); synthesized in {:.3} ms, verified in {:.3} ms",
        path.file_name().unwrap().to_string_lossy(),
        spec.world.num_states(),
        syn.tree.nodes.len(),
        s.product_states,
        s.product_edges,
        s.tree_memories,
        s.env_valuations,
        s.monitor_bits,
        syn.stats.micros as f64 / 1000.0,
        s.micros as f64 / 1000.0
    );
    verdict
}

#[test]
fn the_examples_verify() {
    for name in EXAMPLES {
        let path = example(name);
        assert!(verify_and_report(&path).is_verified());
        let out = check(&path, &CheckOptions::default()).unwrap_or_else(|(_, e)| panic!("{e}"));
        assert!(out.contains("verdict: verified"), "{out}");
        assert!(out.contains("product: "), "{out}");
    }
}

#[test]
fn every_shipped_spec_that_has_a_solution_verifies() {
    // Everything in examples/specs (the README's spec among them) and tests/specs.
    let mut checked = 0;
    for dir in [
        Path::new(bt_examples::SPEC_DIR).to_path_buf(),
        test_spec(""),
    ] {
        let mut paths: Vec<PathBuf> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        paths.sort();
        for path in paths
            .into_iter()
            .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        {
            // Some test specs are malformed on purpose (the compile-fail suite uses them).
            let Ok(spec) = Spec::load(&path) else {
                continue;
            };
            if let Ok(syn) = bt_synth::synthesize(&spec) {
                let verdict = bt_synth::verify::verify_synthesis(&spec, &syn).unwrap();
                assert!(
                    verdict.is_verified(),
                    "{}: {}",
                    path.display(),
                    verdict.summary()
                );
                checked += 1;
            }
        }
    }
    assert!(checked >= 10, "{checked}");
}

#[test]
fn the_hand_written_specs_verify() {
    for name in TEST_SPECS {
        assert!(verify_and_report(&test_spec(name)).is_verified());
    }
}

#[test]
fn a_hand_built_solution_verifies_and_synthesis_finds_one_too() {
    // `reach-then-invariance.toml`: walk east to K, then shuttle between K and Q.
    let spec = Spec::load(&test_spec("reach-then-invariance.toml")).unwrap();
    let w = &spec.world;
    let cell = |r: usize, c: usize| (r * 9 + c) as u32;
    let act = |name: &str| w.actions().iter().position(|a| a == name).unwrap() as u8;
    let mut entries = vec![Entry::EMPTY; w.num_states()];
    for (s, a) in [
        (cell(1, 4), "east"),
        (cell(1, 5), "east"),
        (cell(1, 6), "east"),
        (cell(1, 7), "west"),
    ] {
        entries[s as usize] = Entry {
            action: act(a),
            guard: 0,
        };
    }
    let tree = bt_tests::memoryless_tree(entries);
    let v = bt_synth::verify::verify(&spec, &tree, &[]).unwrap();
    assert!(v.is_verified(), "{}", v.summary());
    // Synthesis must solve it too: `G(K -> G R)` is not `G R`.
    let syn = bt_synth::synthesize(&spec).expect("synthesis solves reach-then-invariance.toml");
    assert!(bt_synth::verify::verify_synthesis(&spec, &syn)
        .unwrap()
        .is_verified());
}

#[test]
fn exit_codes() {
    // 1: no solution.
    let unsat = scratch("unsat.toml");
    std::fs::write(
        &unsat,
        "task = \"G !obstacle & F A\"\n[world]\nkind = \"grid\"\nmap = \"\"\"\n#S#A#\n\"\"\"\n\
         [world.legend]\n\"#\" = [\"obstacle\"]\n\"A\" = [\"A\"]\n",
    )
    .unwrap();
    assert_eq!(check(&unsat, &CheckOptions::default()).unwrap_err().0, 1);
    // 2: bad input.
    let bad = scratch("bad.toml");
    std::fs::write(&bad, "task = \"F\"\n").unwrap();
    assert_eq!(check(&bad, &CheckOptions::default()).unwrap_err().0, 2);
    let missing = scratch("no-such-spec.toml");
    assert_eq!(check(&missing, &CheckOptions::default()).unwrap_err().0, 2);
    // 3: vacuous (an unsatisfiable extra assumption) and counterexample (below).
    let opts = CheckOptions {
        tree: None,
        assume: vec!["GF alarm & FG !alarm".into()],
    };
    let (code, out) = check(&example("paper-example-1.toml"), &opts).unwrap_err();
    assert_eq!(code, 3);
    assert!(out.contains("unsatisfiable in the closed loop"), "{out}");
    // 2: an extra assumption that does not parse.
    let opts = CheckOptions {
        tree: None,
        assume: vec!["G nosuch".into()],
    };
    assert_eq!(
        check(&example("paper-example-1.toml"), &opts)
            .unwrap_err()
            .0,
        2
    );
}

#[test]
fn check_reads_the_json_of_synth_and_bare_trees() {
    let spec_path = example("paper-example-1.toml");
    let json = cli::synth(&spec_path, None, true).unwrap_or_else(|f| panic!("{}", f.error));
    let full = scratch("example-1.json");
    std::fs::write(&full, &json).unwrap();
    let with_tree = |file: &Path, assume: Vec<String>| CheckOptions {
        tree: Some(file.to_path_buf()),
        assume,
    };
    let out = check(&spec_path, &with_tree(&full, vec![])).unwrap_or_else(|(_, e)| panic!("{e}"));
    assert!(out.contains("verdict: verified"), "{out}");

    // A bare tree carries no derived assumptions: without them the race is lost.
    let value: serde_json::Value = serde_json::from_str(&json).unwrap();
    let bare = scratch("example-1-tree.json");
    std::fs::write(&bare, serde_json::to_string(&value["tree"]).unwrap()).unwrap();
    let (code, out) = check(&spec_path, &with_tree(&bare, vec![])).unwrap_err();
    assert_eq!(code, 3);
    assert!(
        out.contains("verdict: counterexample: `G(alarm -> !B)`"),
        "{out}"
    );
    assert!(
        out.contains("map (* prefix, o cycle, X violation):"),
        "{out}"
    );
    assert!(out.contains('X'));
    // With them given by hand it verifies again.
    let derived: Vec<String> = value["derived_assumptions"]
        .as_array()
        .unwrap()
        .iter()
        .map(|d| d["formula"].as_str().unwrap().to_string())
        .collect();
    check(&spec_path, &with_tree(&bare, derived)).unwrap_or_else(|(_, e)| panic!("{e}"));

    // JSON output.
    let f = cli::check(&spec_path, &with_tree(&bare, vec![]), true).unwrap_err();
    let v: serde_json::Value = serde_json::from_str(&f.stdout.unwrap()).unwrap();
    assert_eq!(v["ok"], false);
    assert_eq!(v["verdict"]["verdict"], "counterexample");
    assert_eq!(v["verdict"]["counterexample"]["conjunct"], "G(alarm -> !B)");
    assert!(v["verdict"]["stats"]["product_states"].as_u64().unwrap() > 0);
    let ok = cli::check(&spec_path, &CheckOptions::default(), true)
        .unwrap_or_else(|f| panic!("{}", f.error));
    let v: serde_json::Value = serde_json::from_str(&ok).unwrap();
    assert_eq!(v["ok"], true);
    assert_eq!(v["verdict"]["verdict"], "verified");
}

#[test]
fn bad_trees_are_bad_input() {
    let spec_path = example("paper-example-1.toml");
    let json = cli::synth(&spec_path, None, true).unwrap_or_else(|f| panic!("{}", f.error));
    let good: serde_json::Value = serde_json::from_str(&json).unwrap();
    let cases: Vec<(&str, String)> = vec![
        ("not json", "{".to_string()),
        ("wrong shape", "[1, 2, 3]".to_string()),
        ("bad formula", {
            let mut v = good.clone();
            v["derived_assumptions"][0]["formula"] = "G(nosuch)".into();
            v.to_string()
        }),
        ("root out of range", {
            let mut v = good.clone();
            v["tree"]["root"] = 9999.into();
            v.to_string()
        }),
        ("move table too short", {
            let mut v = good.clone();
            v["tree"]["moves"][0]["entries"]
                .as_array_mut()
                .unwrap()
                .pop();
            v.to_string()
        }),
        ("region too short", {
            let mut v = good.clone();
            v["tree"]["regions"] = serde_json::json!([{ "name": "W", "doc": "", "bits": [] }]);
            v["tree"]["nodes"][0] = serde_json::json!({ "Condition": { "InRegion": 0 } });
            v.to_string()
        }),
        ("unknown flag", {
            let mut v = good.clone();
            v["tree"]["nodes"][0] = serde_json::json!({ "Action": { "SetFlag": 77 } });
            v.to_string()
        }),
        ("a cycle", {
            let mut v = good.clone();
            let root = v["tree"]["root"].clone();
            v["tree"]["nodes"][0] = serde_json::json!({ "Sequence": { "children": [root], "memory": false, "label": "" } });
            v.to_string()
        }),
        ("deep formula", {
            // Spliced in as text: building it as a `Value` would recurse as deep.
            let mut v = good.clone();
            v["tree"]["guards"][0] = "DEEP".into();
            let deep = format!(
                "{}{{\"Const\":true}}{}",
                "{\"Not\":".repeat(5000),
                "}".repeat(5000)
            );
            v.to_string().replace("\"DEEP\"", &deep)
        }),
    ];
    for (what, text) in cases {
        let file = scratch("bad-tree.json");
        std::fs::write(&file, text).unwrap();
        let opts = CheckOptions {
            tree: Some(file),
            assume: vec![],
        };
        let f = cli::check(&spec_path, &opts, false)
            .err()
            .unwrap_or_else(|| panic!("{what}: accepted"));
        assert_eq!(f.code, 2, "{what}: {}", f.error);
        assert!(
            matches!(
                f.error.kind,
                ErrorKind::Tree | ErrorKind::Formula | ErrorKind::UnknownProposition
            ),
            "{what}: {:?} {}",
            f.error.kind,
            f.error
        );
    }
}

#[test]
fn vacuity_is_reported() {
    let spec_path = example("paper-example-1.toml");
    let opts = CheckOptions {
        tree: None,
        assume: vec!["G !A".into()],
    };
    let f = cli::check(&spec_path, &opts, true).unwrap_err();
    assert_eq!(f.code, 3);
    assert_eq!(f.error.kind, ErrorKind::Unverified);
    let v: serde_json::Value = serde_json::from_str(&f.stdout.unwrap()).unwrap();
    assert_eq!(v["verdict"]["verdict"], "vacuous");
    assert_eq!(v["verdict"]["vacuity"]["kind"], "dead_end");
    let spec = Spec::load(&spec_path).unwrap();
    let syn = bt_synth::synthesize(&spec).unwrap();
    let mut all = bt_synth::verify::assumptions_of(&spec, &syn);
    all.extend(
        bt_synth::ltl::parse_assumptions("G alarm", &spec.symbols)
            .unwrap()
            .into_iter()
            .map(|c| c.kind),
    );
    let v = bt_synth::verify::verify(&spec, &syn.tree, &all).unwrap();
    assert_eq!(
        v.vacuity().unwrap().kind,
        VacuityKind::NoFairRun,
        "{}",
        v.summary()
    );
}

#[test]
fn synthesis_can_verify_itself() {
    let text = std::fs::read_to_string(test_spec("response.toml")).unwrap();
    let path = scratch("self-verify.toml");
    std::fs::write(&path, format!("verify = true\n{text}")).unwrap();
    let spec = Spec::load(&path).unwrap();
    assert!(spec.verify && bt_synth::verify::self_check_requested(&spec));
    cli::synth(&path, None, false).unwrap_or_else(|f| panic!("{}", f.error));
    cli::simulate(
        &path,
        cli::SimulateOptions {
            steps: 10,
            strategy: bt_synth::simulate::Strategy::Random,
            seed: 1,
            map: false,
            map_every_tick: false,
        },
        false,
    )
    .unwrap_or_else(|f| panic!("{}", f.error));
}
