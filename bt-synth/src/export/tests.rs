//! The Promela export's shape: what is in the state vector, how the environment and
//! the `X` conjuncts are encoded, and its errors. (SPIN itself runs on the exports in
//! `tests/tests/integration/spin.rs`.)

use std::path::PathBuf;

use super::*;
use crate::synth::synthesize;
use crate::tree::{wide, Node};
use crate::{Source, Spec};

/// The spec `file` of `examples/specs`.
fn example_spec(file: &str) -> Spec {
    let path = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../examples/specs")).join(file);
    Spec::load(&path).unwrap()
}

/// The spec `file` of `examples/specs` and its Promela model.
fn example(file: &str) -> (Spec, String) {
    let spec = example_spec(file);
    let syn = synthesize(&spec).unwrap();
    let text = promela::export(&spec, &syn).unwrap();
    (spec, text)
}

fn claims(text: &str) -> Vec<&str> {
    text.lines().filter(|l| l.starts_with("ltl ")).collect()
}

/// The environment's choices of the loop, one `if :: nx_e = 0 :: nx_e = 1 fi` per
/// proposition.
fn env_choices(text: &str) -> usize {
    text.lines()
        .filter(|l| l.trim_start().starts_with("if :: nx_"))
        .count()
}

#[test]
fn every_paper_example_exports_with_one_claim_per_conjunct() {
    for (file, env) in [
        ("paper-example-1.toml", 1),
        ("paper-example-2.toml", 0),
        ("paper-example-3.toml", 2),
        ("paper-example-3-left.toml", 2),
        ("paper-example-3-right.toml", 2),
    ] {
        let (spec, text) = example(file);
        let claims = claims(&text);
        assert!(claims[0].starts_with("ltl spec { ("), "{file}");
        assert_eq!(claims.len(), 1 + spec.task.len(), "{file}");
        // Debian's SPIN has no `X`: no claim may use it.
        for c in &claims {
            assert!(!c.contains(" X "), "{file}: {c}");
        }
        assert_eq!(env_choices(&text), env, "{file}");
        assert!(text.contains("active proctype closed_loop()"), "{file}");
    }
}

#[test]
fn next_conjuncts_read_the_previous_ticks_trigger() {
    let (_, text) = example("paper-example-3.toml");
    assert!(text.contains("bit was_0;  /* `warning1` held at the previous tick */"));
    assert!(text.contains("bit was_1;  /* `warning2` held at the previous tick */"));
    // Recorded in the tick, before the move and the environment's next choice.
    let tick = &text[text.find("inline tick()").unwrap()..];
    let recorded = tick.find("was_0 = env_warning1;").unwrap();
    assert!(recorded < tick.find("s = nxt").unwrap());
    let spec_claim = claims(&text)[0];
    assert!(
        spec_claim.contains("([] (was_0 -> !ap_trap1))"),
        "{spec_claim}"
    );
    assert!(
        spec_claim.contains("([] (was_1 -> !ap_trap2))"),
        "{spec_claim}"
    );
}

/// The node number of the memory node `BT4: steady cycle`, as the export names it.
fn syn_bt4(text: &str) -> String {
    let at = text
        .find("(BT4: steady cycle) */")
        .expect("BT4's memory slot is declared");
    let line = text[..at].rsplit('\n').next().unwrap_or_default();
    let n = line
        .find("memory node ")
        .map(|i| &line[i + 12..])
        .unwrap_or_default();
    n.trim().to_string()
}

#[test]
fn the_state_vector_holds_memory_slots_and_flags_and_no_tables() {
    let (_, text) = example("paper-example-1.toml");
    let state = &text
        [text.find("/* The state vector. */").unwrap()..text.find("/* Constant tables").unwrap()];
    assert!(
        state.contains("short s = 183;  /* the world state, (7,1) */"),
        "{state}"
    );
    let bt4 = syn_bt4(&text);
    assert!(
        state.contains(&format!(
            "byte slot_n{bt4};  /* the running child of memory node {bt4} (BT4: steady cycle) */"
        )),
        "{state}"
    );
    assert!(state.contains("bit flag_0;  /* A*"), "{state}");
    assert!(!state.contains('['), "tables in the state vector:\n{state}");
    assert!(text.contains(&format!("slot_n{bt4} = (st == RUNNING -> k_n{bt4} : 0);")));
    for line in text
        .lines()
        .filter(|l| l.contains('[') && l.ends_with(';') && !l.starts_with(' '))
    {
        assert!(line.starts_with("hidden "), "{line}");
    }
}

#[test]
fn environment_propositions_nothing_reads_are_left_out() {
    let spec = Spec::parse(Source::new(
        "spec.toml",
        r##"
task = "G !obstacle & F A & G(a -> X !obstacle)"
environment = ["a", "b"]
[world]
kind = "grid"
map = """
#####
#S.A#
#####
"""
[world.legend]
"#" = ["obstacle"]
"." = []
"A" = ["A"]
"##,
    ))
    .unwrap();
    let syn = synthesize(&spec).unwrap();
    let text = promela::export(&spec, &syn).unwrap();
    assert!(text.contains("bit env_a;"));
    assert!(!text.contains("env_b"));
    assert_eq!(env_choices(&text), 1);
    // Propositions are prefixed: no clash with Promela keywords or LTL operators.
    assert!(text.contains("#define ap_A (lab_"));
}

/// The wide test tree's spec and tree, for `props` environment propositions.
fn wide(props: usize) -> (Spec, crate::tree::Tree) {
    let spec = wide::spec(props, &[]);
    let tree = wide::tree(&spec);
    (spec, tree)
}

#[test]
fn a_model_of_64_environment_propositions_chooses_each_one_alone() {
    for props in [40, 64] {
        let (spec, tree) = wide(props);
        let text = promela::export_tree(&spec, &tree, &[]).unwrap();
        assert_eq!(env_choices(&text), props, "{props}");
        let last = props - 1;
        assert!(text.contains(&format!("bit env_e{last};\n")), "{props}");
        assert!(text.contains(&format!("bit flag_{last};")), "{props}");
        let take = format!("env_e{last} = nx_e{last} }}");
        assert!(
            text.contains("  :: choose(); d_step { tick(); env_e0 = nx_e0; ")
                && text.contains(&take),
            "{props}"
        );
        // Linear in the propositions (the tree has six nodes for each), not 2^props.
        assert!(text.lines().count() < 100 * props, "{props}");
        assert_eq!(
            promela::export_tree(&spec, &tree, &[]).unwrap(),
            text,
            "{props}"
        );
    }
}

#[test]
fn btcpp_dot_and_json_take_64_environment_propositions_and_flags() {
    for props in [40, 64] {
        let (spec, tree) = wide(props);
        let last = props - 1;
        let options = btcpp::Options {
            main_tree: btcpp::tree_id(&spec),
            ports: true,
        };
        let out = btcpp::export(&spec, &tree, &options).unwrap();
        let sidecar = out.sidecar.to_value();
        assert_eq!(sidecar["environment"].as_array().unwrap().len(), props);
        assert_eq!(sidecar["flags"].as_array().unwrap().len(), props);
        assert!(
            out.xml.contains(&format!("code=\"flag_{last}:=true\"")),
            "{props}"
        );
        assert!(
            sidecar["guards"][0]
                .to_string()
                .contains(&format!("\"e{last}\"")),
            "{props}"
        );
        assert_eq!(btcpp::export(&spec, &tree, &options).unwrap().xml, out.xml);

        let text = dot::export(&tree, &spec.symbols, "wide").unwrap();
        assert!(text.contains(&format!("[label=\"(!e{last})\"")), "{props}");
        assert!(
            text.contains(&format!("[label=\"[set e{last}*]\"")),
            "{props}"
        );

        let json = json::export(&tree);
        assert_eq!(json::import(json).unwrap(), tree, "{props}");
    }
}

#[test]
fn a_malformed_tree_is_an_error() {
    let (spec, _) = example("paper-example-2.toml");
    let mut syn = synthesize(&spec).unwrap();
    let root = syn.tree.root;
    if let Node::Sequence { children, .. } = &mut syn.tree.nodes[root as usize] {
        children.push(root);
    }
    let e = promela::export(&spec, &syn).unwrap_err();
    assert!(e.message.contains("malformed tree"), "{e}");
}

/// An example's BT.CPP export: its world's number of states, the XML, and the sidecar
/// as a `Value`.
fn btcpp_example(file: &str, ports: bool) -> (usize, String, serde_json::Value) {
    let spec = example_spec(file);
    let syn = synthesize(&spec).unwrap();
    let options = btcpp::Options {
        main_tree: btcpp::tree_id(&spec),
        ports,
    };
    let out = btcpp::export(&spec, &syn.tree, &options).unwrap();
    (spec.world.num_states(), out.xml, out.sidecar.to_value())
}

/// The XML without the ports variant's port attributes and `<input_port>` lines.
fn strip_ports(xml: &str) -> String {
    let mut out = String::new();
    for line in xml
        .lines()
        .filter(|l| !l.trim_start().starts_with("<input_port"))
    {
        let mut line = line.to_string();
        for port in ["formula", "region", "move", "rank"] {
            while let Some(at) = line.find(&format!(" {port}=\"")) {
                let end = at + port.len() + 3 + line[at + port.len() + 3..].find('"').unwrap();
                line.replace_range(at..=end, "");
            }
        }
        out.push_str(&line);
        out.push('\n');
    }
    out
}

#[test]
fn btcpp_ports_variant_is_the_same_tree_with_ports() {
    for file in [
        "paper-example-1.toml",
        "paper-example-2.toml",
        "paper-example-3.toml",
    ] {
        let (_, plain, _) = btcpp_example(file, false);
        let (_, ported, _) = btcpp_example(file, true);
        assert!(!plain.contains("<input_port"), "{file}");
        assert!(ported.contains(r#"<input_port name="move""#), "{file}");
        assert!(ported.contains(r#" move=""#), "{file}");
        assert_eq!(strip_ports(&ported), plain, "{file}");
    }
}

#[test]
fn btcpp_models_every_custom_leaf_and_names_find_their_parameters() {
    let (states, xml, sidecar) = btcpp_example("paper-example-1.toml", false);
    assert!(xml.contains(r#"<root BTCPP_format="4" main_tree_to_execute="paper-example-1">"#));
    let leaves = sidecar["leaves"].as_object().unwrap();
    for (id, names) in leaves {
        assert!(xml.contains(&format!(r#"ID="{id}">"#)), "{id} in the model");
        for name in names.as_object().unwrap().keys() {
            assert!(
                xml.contains(&format!(r#"<{id} name="{name}""#)),
                "{id} {name}"
            );
        }
    }
    // Every leaf element in the tree is one the sidecar describes or BT.CPP's own.
    let builtin = [
        "Script",
        "ScriptCondition",
        "RunOnce",
        "AlwaysSuccess",
        "AlwaysFailure",
    ];
    for line in xml.lines().map(str::trim) {
        let Some(rest) = line.strip_prefix('<') else {
            continue;
        };
        if !line.ends_with("/>") || rest.starts_with("input_port") {
            continue;
        }
        let id = rest.split([' ', '/']).next().unwrap();
        assert!(
            builtin.contains(&id) || leaves.contains_key(id),
            "unknown leaf {id}"
        );
    }
    assert_eq!(sidecar["schema"], 1);
    assert_eq!(sidecar["world"]["states"].as_array().unwrap().len(), states);
    assert_eq!(sidecar["memory_keys"].as_array().unwrap().len(), 1);
}

#[test]
fn btcpp_sidecar_streams_the_text_its_value_prints() {
    // Example 1's tree has flags, a memory node and move tables; with a region added, it
    // has every part of the sidecar. A `Value` sorts its keys, so a key written out of
    // order differs.
    let spec = example_spec("paper-example-1.toml");
    let mut tree = synthesize(&spec).unwrap().tree;
    let mut bits = vec![0u64; spec.world.num_states().div_ceil(64)];
    bits[0] = 0b1001;
    tree.regions.push(crate::tree::Region {
        name: "corner".into(),
        doc: "states 0 and 3".into(),
        bits,
    });
    let options = btcpp::Options {
        main_tree: btcpp::tree_id(&spec),
        ports: false,
    };
    let out = btcpp::export(&spec, &tree, &options).unwrap();
    let value = out.sidecar.to_value();
    for part in ["flags", "moves", "regions", "memory_keys", "leaves"] {
        assert!(
            !value[part].as_array().map_or_else(
                || value[part].as_object().unwrap().is_empty(),
                Vec::is_empty
            ),
            "{part}"
        );
    }
    assert_eq!(
        serde_json::to_string_pretty(&out.sidecar).unwrap(),
        serde_json::to_string_pretty(&value).unwrap()
    );
    assert_eq!(value["regions"][0]["states"], serde_json::json!([0, 3]));
    assert_eq!(
        value["world"]["next"].as_array().unwrap().len(),
        spec.world.num_states()
    );
}

#[test]
fn btcpp_rejects_a_malformed_tree() {
    let spec = example_spec("paper-example-1.toml");
    let mut tree = synthesize(&spec).unwrap().tree;
    tree.root = tree.nodes.len() as u16;
    let options = btcpp::Options {
        main_tree: "T".into(),
        ports: false,
    };
    let e = btcpp::export(&spec, &tree, &options).unwrap_err();
    assert!(e.message.contains("malformed tree"), "{e}");
}

#[test]
fn dot_draws_the_tree_in_py_trees_conventions() {
    let path = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../examples/specs"))
        .join("paper-example-1.toml");
    let spec = Spec::load(&path).unwrap();
    let tree = synthesize(&spec).unwrap().tree;
    let text = dot::export(&tree, &spec.symbols, "ex1").unwrap();
    assert!(text.starts_with("digraph \"ex1\" {"));
    let nodes = text.lines().filter(|l| l.contains("[label=")).count();
    let edges = text.lines().filter(|l| l.contains(" -> ")).count();
    assert_eq!(
        edges + 1,
        nodes,
        "a tree: one edge into every node but the root"
    );
    assert!(text.contains("label=\"Ⓜ BT4: steady cycle\", shape=box, fillcolor=orange"));
    assert!(text.contains("label=\"Move to C\\n2 guarded actions by value\", shape=octagon"));
    assert!(text.contains("label=\"(C)\", shape=ellipse, fillcolor=gray"));
    // The move's slots are not drawn: no guard or step leaf appears.
    assert!(!text.contains("guard 0 of"));
    let mut bad = tree.clone();
    bad.root = 999;
    assert!(dot::export(&bad, &spec.symbols, "x").is_err());
}
