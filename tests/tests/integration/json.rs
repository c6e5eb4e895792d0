//! The JSON documents, schema 1: `synth --format json` round-trips through `check
//! --tree` (and verifies), no sentinel reaches the JSON, and every document validates
//! against `bt-synth/schema/bt-synth-1.schema.json` (with Python's `jsonschema`, from
//! the venv `.ci/run` makes, or `$BT_BTCPP_PYTHON`; listed as ignored without it, unless
//! `CI` is set: `bt_tests::tools`).
#![deny(warnings)]

use std::path::{Path, PathBuf};
use std::process::Command;

use bt_synth::simulate::Strategy;
use bt_tests::cli::{self, CheckOptions, SimulateOptions};
use bt_tests::tools::Tool;

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn spec(name: &str) -> PathBuf {
    workspace().join("examples/specs").join(name)
}

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("bt-synth-json-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn ok(outcome: cli::Outcome) -> String {
    outcome.unwrap_or_else(|f| panic!("{}", f.error))
}

#[test]
fn synth_json_round_trips_through_check() {
    for name in [
        "paper-example-1.toml",
        "paper-example-2.toml",
        "paper-example-3.toml",
        "readme.toml",
    ] {
        let path = spec(name);
        let text = ok(cli::synth(&path, None, true));
        let doc: serde_json::Value = serde_json::from_str(&text).unwrap();
        assert_eq!(doc["schema"], 1, "{name}");
        for m in doc["tree"]["moves"].as_array().unwrap() {
            let entries = m["entries"].as_array().unwrap();
            assert!(
                entries.iter().any(|e| e.is_null()),
                "{name}: empty slots are null"
            );
            assert!(
                entries
                    .iter()
                    .all(|e| e.is_null() || e["action"].as_u64() < Some(255)),
                "{name}: a sentinel action"
            );
            assert!(
                m["value"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .all(|v| v.is_null() || v.as_u64() < Some(u64::from(u32::MAX))),
                "{name}: a sentinel value"
            );
        }
        let file = temp(&format!("{name}.json"));
        std::fs::write(&file, &text).unwrap();
        let opts = CheckOptions {
            tree: Some(file.clone()),
            assume: Vec::new(),
        };
        let report = ok(cli::check(&path, &opts, true));
        let report: serde_json::Value = serde_json::from_str(&report).unwrap();
        assert_eq!(report["verdict"]["verdict"], "verified", "{name}");
        // The derived assumptions travel with the tree: without them it fails.
        let mut bare = doc.clone();
        bare["derived_assumptions"] = serde_json::json!([]);
        std::fs::write(&file, bare.to_string()).unwrap();
        if !doc["derived_assumptions"].as_array().unwrap().is_empty() {
            assert!(cli::check(&path, &opts, true).is_err(), "{name}");
        }
        // Another schema is refused, not misread.
        let mut future = doc.clone();
        future["schema"] = serde_json::json!(2);
        std::fs::write(&file, future.to_string()).unwrap();
        let e = cli::check(&path, &opts, false).expect_err("schema 2 refused");
        assert!(e.error.message.contains("schema 2"), "{}", e.error);
    }
}

/// Validates each file against the schema; returns the files that fail, with why.
fn invalid(python: &Path, files: &[PathBuf]) -> Vec<String> {
    let schema = workspace().join("bt-synth/schema/bt-synth-1.schema.json");
    let script = "import json, sys, jsonschema\n\
        schema = json.load(open(sys.argv[1]))\n\
        jsonschema.Draft202012Validator.check_schema(schema)\n\
        v = jsonschema.Draft202012Validator(schema)\n\
        for f in sys.argv[2:]:\n\
        \x20   errors = list(v.iter_errors(json.load(open(f))))\n\
        \x20   if errors: print(f, errors[0].message[:300])\n";
    let out = Command::new(python)
        .arg("-c")
        .arg(script)
        .arg(&schema)
        .args(files)
        .output()
        .expect("run python");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(str::to_string)
        .collect()
}

#[test]
#[cfg_attr(
    bt_no_jsonschema,
    ignore = "needs a Python with jsonschema: target/btcpp-venv (.ci/run makes it) or $BT_BTCPP_PYTHON"
)]
fn every_document_validates_against_the_schema() {
    let python = Tool::JsonSchema.require();
    let ex1 = spec("paper-example-1.toml");
    let synth = ok(cli::synth(&ex1, None, true));
    let mut docs = vec![
        ("parse", ok(cli::parse(&spec("paper-example-3.toml"), true))),
        ("synth", synth.clone()),
        (
            "check",
            ok(cli::check(&ex1, &CheckOptions::default(), true)),
        ),
        (
            "simulate",
            ok(cli::simulate(
                &ex1,
                SimulateOptions {
                    steps: 5,
                    strategy: Strategy::Adversarial,
                    seed: 1,
                    map: false,
                    map_every_tick: false,
                },
                true,
            )),
        ),
    ];
    // A counterexample: example 1's tree without its derived assumptions.
    let doc: serde_json::Value = serde_json::from_str(&synth).unwrap();
    let bare = temp("bare.json");
    std::fs::write(&bare, doc["tree"].to_string()).unwrap();
    let opts = CheckOptions {
        tree: Some(bare),
        assume: Vec::new(),
    };
    let failed = cli::check(&ex1, &opts, true).expect_err("a counterexample");
    docs.push(("counterexample", failed.stdout.expect("the JSON report")));
    let missing = cli::synth(&spec("no-such-spec.toml"), None, true)
        .err()
        .unwrap();
    docs.push(("error", missing.stdout.expect("the JSON error")));
    // The unversioned sentinel form must not validate: the schema says null.
    let mut old = doc.clone();
    let slot = &mut old["tree"]["moves"][0]["entries"][0];
    assert!(slot.is_null(), "the example's first slot is empty");
    *slot = serde_json::json!({ "action": 255, "guard": 0 });
    let sentinel = old.to_string();

    let mut files = Vec::new();
    for (name, text) in &docs {
        let file = temp(&format!("{name}.json"));
        std::fs::write(&file, text).unwrap();
        files.push(file);
    }
    let bad = temp("sentinel.json");
    std::fs::write(&bad, &sentinel).unwrap();
    files.push(bad.clone());
    let failures = invalid(&python, &files);
    let bad = bad.display().to_string();
    assert!(
        failures.iter().any(|f| f.starts_with(&bad)),
        "a sentinel must fail the schema: {failures:?}"
    );
    let unexpected: Vec<&String> = failures.iter().filter(|f| !f.starts_with(&bad)).collect();
    assert!(unexpected.is_empty(), "{unexpected:#?}");
}
