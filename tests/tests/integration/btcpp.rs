//! The BehaviorTree.CPP export run in the real engine: every tree `build.rs` generated
//! (the paper's examples, the random specs that synthesize, and random tree IR with
//! shapes synthesis never makes) is exported with `export::btcpp`, loaded by
//! BehaviorTree.CPP v4 through the `behaviortreepy` bindings with the leaves of
//! `examples/btcpp/bt_synth_btcpp.py`, and run closed loop for 10,000 ticks of random
//! environment input; every tick's state, status and action must equal the
//! interpreter's.
//!
//! Needs a Python with `behaviortreepy`: `$BT_BTCPP_PYTHON`, else the venv `.ci/run`
//! makes in `target/btcpp-venv`. Without one (and `CI` unset) the test is listed as
//! ignored (`bt_tests::tools`).
#![deny(warnings)]

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use bt_synth::export::btcpp::{self, tree_id, Options};
use bt_synth::ltl::{BoolExpr, Prop};
use bt_synth::synthesize;
use bt_synth::tree::{Action, Condition, Entry, MoveTable, Node};
use bt_synth::Spec;
use bt_synth::Tree;
use bt_synth_runtime::Status;
use bt_tests::tools::Tool;
use bt_tests::{env_inputs, first_difference, generated::CASES, machine_trace, Step, Trace};

const TICKS: usize = 10_000;

/// Trees whose memory node a reactive parent skips for a tick while it runs (where
/// BT.CPP's own `Sequence` / `Fallback` would restart it and ours resume): a memory
/// sequence under a fallback, and a memory fallback under a sequence, over the IR
/// world's `alarm` and `door`.
fn interrupted_memory(spec: &Spec) -> Vec<(&'static str, Tree)> {
    let env = |name: &str| match spec.symbols.lookup(name) {
        Some(p @ Prop::Env(_)) => BoolExpr::Prop(p),
        _ => panic!("the IR world has no environment proposition `{name}`"),
    };
    let n = spec.world.num_states();
    let step = Entry {
        action: 1,
        guard: 0,
    };
    let tree = |root: Node, inner: Node, leaves: Vec<Node>| {
        let mut nodes = vec![root, inner];
        nodes.extend(leaves);
        Tree {
            nodes,
            root: 0,
            moves: vec![MoveTable {
                name: "Move".to_string(),
                ranks: 1,
                entries: vec![step; n],
                value: vec![u32::MAX; n],
            }],
            guards: vec![BoolExpr::Const(true)],
            ..Tree::default()
        }
    };
    let formula = |e: BoolExpr| Node::Condition(Condition::Formula(e));
    let step = Node::Action(Action::Step { mov: 0, rank: 0 });
    let label = String::new;
    vec![
        (
            "memory_sequence_skipped",
            tree(
                Node::Fallback {
                    children: vec![2, 1],
                    memory: false,
                    label: label(),
                },
                Node::Sequence {
                    children: vec![3, 4],
                    memory: true,
                    label: label(),
                },
                vec![formula(env("alarm")), formula(env("door")), step.clone()],
            ),
        ),
        (
            "memory_fallback_skipped",
            tree(
                Node::Sequence {
                    children: vec![2, 1],
                    memory: false,
                    label: label(),
                },
                Node::Fallback {
                    children: vec![3, 4],
                    memory: true,
                    label: label(),
                },
                vec![formula(env("alarm").not()), formula(env("door")), step],
            ),
        ),
    ]
}

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn status(text: &str) -> Status {
    match text {
        "success" => Status::Success,
        "failure" => Status::Failure,
        "running" => Status::Running,
        other => panic!("unknown status `{other}` from the engine"),
    }
}

#[test]
#[cfg_attr(
    bt_no_btcpp,
    ignore = "needs a Python with behaviortreepy: target/btcpp-venv (.ci/run makes it) or $BT_BTCPP_PYTHON"
)]
fn btcpp_engine_ticks_like_the_interpreter() {
    let python = Tool::Btcpp.require();
    let dir = std::env::temp_dir().join(format!("bt-synth-btcpp-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();

    let mut trees: Vec<(&str, Spec, Tree)> = Vec::new();
    for case in CASES {
        let spec = Spec::load(Path::new(case.spec)).unwrap_or_else(|e| panic!("{e}"));
        let tree: Tree = match case.tree {
            Some(json) => serde_json::from_str(&std::fs::read_to_string(json).unwrap()).unwrap(),
            None => synthesize(&spec).unwrap_or_else(|e| panic!("{e}")).tree,
        };
        trees.push((case.module, spec, tree));
    }
    let ir_world = CASES
        .iter()
        .find_map(|c| c.tree.and(Some(c.spec)))
        .expect("IR cases");
    let ir_world = Spec::load(Path::new(ir_world)).unwrap();
    for (name, tree) in interrupted_memory(&ir_world) {
        trees.push((name, ir_world.clone(), tree));
    }

    let mut manifest = Vec::new();
    let mut expected: Vec<(&str, Trace)> = Vec::new();
    for (k, (name, spec, tree)) in trees.iter().enumerate() {
        let options = Options {
            main_tree: tree_id(spec),
            ports: false,
        };
        let out =
            btcpp::export(spec, tree, &options).unwrap_or_else(|e| panic!("{name}: export: {e}"));
        let xml = dir.join(format!("{name}.xml"));
        let sidecar = dir.join(format!("{name}.json"));
        std::fs::write(&xml, &out.xml).unwrap();
        std::fs::write(&sidecar, serde_json::to_string(&out.sidecar).unwrap()).unwrap();
        let envs = env_inputs(0xB7C0 + k as u64, TICKS, spec.symbols.env.len());
        expected.push((name, machine_trace(spec, tree, &envs)));
        manifest.push(serde_json::json!({
            "name": name, "xml": xml, "sidecar": sidecar, "envs": envs,
        }));
    }
    let cases_file = dir.join("cases.json");
    let traces_file = dir.join("traces.json");
    std::fs::write(&cases_file, serde_json::to_string(&manifest).unwrap()).unwrap();
    let adapter = workspace().join("examples/btcpp/bt_synth_btcpp.py");
    let run = Command::new(&python)
        .arg(&adapter)
        .arg(&cases_file)
        .arg(&traces_file)
        .output()
        .expect("run the adapter");
    assert!(
        run.status.success(),
        "the adapter failed: {}",
        String::from_utf8_lossy(&run.stderr)
    );
    let traces: serde_json::Map<String, serde_json::Value> =
        serde_json::from_str(&std::fs::read_to_string(&traces_file).unwrap()).unwrap();
    let _ = std::fs::remove_dir_all(&dir);

    let mut ticks = 0;
    let mut differences = Vec::new();
    for (name, want) in &expected {
        let got: Trace = traces[*name]
            .as_array()
            .unwrap_or_else(|| panic!("{name}: no trace from the engine"))
            .iter()
            .map(|t| Step {
                state: t[0].as_u64().unwrap() as u32,
                status: status(t[1].as_str().unwrap()),
                action: t[2].as_u64().unwrap() as u8,
            })
            .collect();
        ticks += got.len().min(want.len());
        if let Some((tick, interpreter, engine)) = first_difference(want, &got) {
            differences.push(format!(
                "{name}: tick {tick}: interpreter {interpreter:?}, BehaviorTree.CPP {engine:?}"
            ));
        }
    }
    let _ = writeln!(
        std::io::stderr(),
        "BehaviorTree.CPP closed loop: {} trees ({} synthesized, {} random IR, 2 interrupted \
         memory nodes), {ticks} ticks compared, {} differing",
        expected.len(),
        CASES.iter().filter(|c| c.tree.is_none()).count(),
        CASES.iter().filter(|c| c.tree.is_some()).count(),
        differences.len()
    );
    assert!(differences.is_empty(), "{}", differences.join("\n"));
    assert_eq!(ticks, TICKS * expected.len());
}
