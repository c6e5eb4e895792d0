//! Unit tests of the generator's entry points; the generated code's behaviour is tested
//! against the interpreter in `bt-tests` (differential test).

use std::path::PathBuf;

use super::*;
use crate::tree::Node;

const SPEC: &str = r#"
task = "F goal"
[world]
kind = "explicit"
states = ["home", "lab"]
actions = ["go"]
initial = "home"
transitions = [{ from = "home", action = "go", to = "lab" }]
[world.labels]
lab = ["goal"]
"#;

fn inline() -> SpecInput {
    SpecInput::Inline {
        text: SPEC.to_string(),
        name: "<inline>".to_string(),
    }
}

#[test]
fn generates_a_formatted_module() {
    let tokens = generate_module(&inline(), &Options::new("errand")).unwrap();
    let text = format(tokens.clone()).unwrap();
    assert!(text.contains("pub mod errand {"), "{text}");
    assert!(text.contains("pub enum StateName"), "{text}");
    assert!(!text.contains("include_str"), "inline specs track no file");
    assert_eq!(text, format(tokens).unwrap());
}

#[test]
fn rejects_bad_module_names() {
    for name in ["", "type", "two words", "9lives"] {
        let e = generate_module(&inline(), &Options::new(name)).unwrap_err();
        assert_eq!(e.kind, ErrorKind::Codegen, "{name}: {e}");
    }
}

#[test]
fn rejects_malformed_trees() {
    let spec = Spec::parse(Source::new("s", SPEC)).unwrap();
    let mut syn = synthesize(&spec).unwrap();
    // Share a node between two parents: generated code and interpreter would differ.
    let leaf = (0..syn.tree.nodes.len())
        .find(|&i| {
            !matches!(
                syn.tree.nodes[i],
                Node::Sequence { .. } | Node::Fallback { .. }
            )
        })
        .unwrap() as u16;
    syn.tree.nodes.push(Node::Sequence {
        children: vec![syn.tree.root, leaf],
        memory: false,
        label: "bad".to_string(),
    });
    syn.tree.root = (syn.tree.nodes.len() - 1) as u16;
    let e = generate(&spec, &syn, &Options::new("m")).unwrap_err();
    assert_eq!(e.kind, ErrorKind::Codegen);
    assert!(e.message.contains("malformed"), "{e}");
}

#[test]
fn resolve_names_the_path_as_written() {
    let base = std::env::temp_dir();
    let e = resolve_spec_path("specs/none.toml", std::slice::from_ref(&base)).unwrap_err();
    assert_eq!(e.kind, ErrorKind::Io);
    assert!(e.message.contains("`specs/none.toml`"), "{e}");
    assert!(!e.to_string().contains(&*base.to_string_lossy()), "{e}");
    let abs = PathBuf::from("/x/y.toml");
    assert_eq!(resolve_spec_path("/x/y.toml", &[]).unwrap(), abs);
}

#[test]
fn env_holds_64_propositions_in_a_u64_and_the_tree_64_flags() {
    let spec = crate::tree::wide::spec(64, &[]);
    let syn = Synthesis {
        tree: crate::tree::wide::tree(&spec),
        derived: Vec::new(),
        alternatives: Vec::new(),
        stats: crate::synth::Stats::default(),
    };
    let text = format(generate(&spec, &syn, &Options::new("wide")).unwrap()).unwrap();
    for part in [
        "pub const BITS: u32 = 64;",
        "pub const fn from_bits(bits: u64) -> Env {",
        "pub const fn bits(self) -> u64 {",
        "e63: bits & 9223372036854775808 != 0,",
        "(self.e63 as u64) << 63",
    ] {
        assert!(text.contains(part), "no `{part}`");
    }
    assert!(text.contains("pub const NAMES: [&'static str; 64] = ["));
    assert!(text.contains("e63_star: bool,"));
    // `Env::COUNT`, `2^BITS` as a `usize`, exists only up to 16 propositions.
    let env = &text[text.find("impl Env {").unwrap()..];
    assert!(!env[..env.find("pub const fn from_bits").unwrap()].contains("COUNT"));
}
