//! Loading specs that are right: the paper's examples, explicit worlds, the optional
//! fields, and the plumbing between the formula parser and file locations.
//! (Errors are tested end to end in `tests/tests/integration/spec_errors.rs`.)

use std::path::PathBuf;

use super::*;
use crate::ltl::FormulaError;
use crate::world::{Direction, Layout, STAY};

fn examples() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../examples/specs"))
}

fn parse(text: &str) -> Result<Spec> {
    Spec::parse(Source::new("spec.toml", text))
}

fn cell(spec: &Spec, s: u32) -> (usize, usize) {
    match spec.world.layout() {
        Layout::Grid { cols, .. } => (s as usize / cols, s as usize % cols),
        Layout::Explicit { .. } => panic!("not a grid"),
    }
}

fn prop_bit(spec: &Spec, name: &str) -> u64 {
    1 << spec.symbols.agent.iter().position(|p| p == name).unwrap()
}

#[test]
fn paper_examples_load_with_their_start_cells() {
    let cases = [
        ("paper-example-1.toml", (7, 1), &["alarm"][..]),
        ("paper-example-2.toml", (13, 12), &[][..]),
        (
            "paper-example-3.toml",
            (13, 12),
            &["warning1", "warning2"][..],
        ),
        (
            "paper-example-3-left.toml",
            (13, 12),
            &["warning1", "warning2"][..],
        ),
        (
            "paper-example-3-right.toml",
            (13, 12),
            &["warning1", "warning2"][..],
        ),
    ];
    for (file, start, env) in cases {
        let spec = Spec::load(&examples().join(file)).unwrap_or_else(|e| panic!("{file}: {e}"));
        assert_eq!(spec.world.num_states(), 390, "{file}");
        assert!(
            matches!(
                spec.world.layout(),
                Layout::Grid {
                    rows: 15,
                    cols: 26,
                    ..
                }
            ),
            "{file}"
        );
        assert_eq!(cell(&spec, spec.world.initial()), start, "{file}");
        assert_eq!(spec.symbols.env, env, "{file}");
        // The examples lie outside the test's directory: named as given.
        assert_eq!(
            spec.source.name,
            examples().join(file).display().to_string(),
            "{file}: display name is the path as given"
        );
        assert_eq!(spec.mode, Mode::Derive);
    }
}

#[test]
fn paper_example_1_labels_rooms_and_walls() {
    let spec = Spec::load(&examples().join("paper-example-1.toml")).unwrap();
    assert_eq!(
        spec.symbols.agent,
        ["obstacle", "A", "B", "C", "D", "E", "F", "G", "H"]
    );
    let w = &spec.world;
    assert_eq!(w.label(0), prop_bit(&spec, "obstacle"));
    assert_eq!(w.label(26 + 1), prop_bit(&spec, "A"));
    assert_eq!(w.label(13 * 26 + 24), prop_bit(&spec, "H"));
    assert_eq!(w.label(w.initial()), 0);
}

#[test]
fn paper_example_2_one_way_cells_admit_only_north_moves() {
    let spec = Spec::load(&examples().join("paper-example-2.toml")).unwrap();
    let w = &spec.world;
    let one_way = 10 * 26 + 6;
    let below = 11 * 26 + 6;
    let above = 9 * 26 + 6;
    assert_eq!(w.tau(below, Direction::North.action()), Some(one_way));
    assert_eq!(w.tau(above, Direction::South.action()), Some(above));
    // The same cell, entered sideways, is blocked too (its neighbours are walls anyway).
    assert_eq!(
        w.tau(one_way + 1, Direction::West.action()),
        Some(one_way + 1)
    );
    let c = 26 + 1;
    assert_eq!(w.label(c), prop_bit(&spec, "p2") | prop_bit(&spec, "p3"));
    let d = 26 + 9;
    assert_eq!(w.label(d), prop_bit(&spec, "p2") | prop_bit(&spec, "p4"));
    assert_eq!(w.label(one_way), 0);
}

#[test]
fn paper_example_3_variants_declare_their_assumption() {
    for (file, text) in [
        ("paper-example-3-left.toml", "FG(sb1 -> X !warning1)"),
        ("paper-example-3-right.toml", "FG(sb2 -> X !warning2)"),
    ] {
        let spec = Spec::load(&examples().join(file)).unwrap();
        let assumptions = spec
            .source
            .text
            .lines()
            .find(|l| l.starts_with("assumptions"));
        assert_eq!(
            assumptions,
            Some(format!("assumptions = \"{text}\"").as_str())
        );
        assert_eq!(spec.world.label(8 * 26 + 2), prop_bit(&spec, "trap1"));
        assert_eq!(spec.world.label(9 * 26 + 23), prop_bit(&spec, "sb2"));
    }
}

#[test]
fn optional_fields_have_defaults() {
    let spec = parse(
        "task = 'F A'\nmode = 'strict'\nverify = true\n[world]\nkind = 'grid'\nmap = 'SA'\n\
         propositions = ['extra']\n[world.legend]\nA = ['A']\n",
    )
    .unwrap();
    assert_eq!(spec.mode, Mode::Strict);
    assert!(spec.verify);
    assert_eq!(spec.symbols.agent, ["A", "extra"]);
    assert_eq!(spec.world.initial(), 0);
    assert_eq!(spec.task_span, 7..12);
}

#[test]
fn start_may_be_coordinates_and_the_start_char_may_have_labels() {
    let spec = parse(
        "task = 'F A'\n[world]\nkind = 'grid'\nstart = [1, 2]\nmap = '''\n...\n..A\n'''\n\
         [world.legend]\n'.' = []\nA = ['A']\n",
    )
    .unwrap();
    assert_eq!(cell(&spec, spec.world.initial()), (1, 2));
    let spec = parse(
        "task = 'F A'\n[world]\nkind = 'grid'\nstart = 'A'\nmap = '.A'\n[world.legend]\n\
         '.' = []\nA = ['A']\n",
    )
    .unwrap();
    assert_eq!(spec.world.label(spec.world.initial()), 1);
}

#[test]
fn maps_may_be_basic_strings_with_escapes_and_crlf() {
    let spec = parse("task = 'F A'\r\n[world]\r\nkind = 'grid'\r\nmap = \"S.\\nA.\"\r\n[world.legend]\r\n'.' = []\r\nA = ['A']\r\n")
        .unwrap();
    assert_eq!(spec.world.num_states(), 4);
    let spec = parse("task = 'F A'\n[world]\nkind = 'grid'\nmap = \"\"\"\r\nS.\r\nA.\r\n\"\"\"\n[world.legend]\n'.' = []\nA = ['A']\n")
        .unwrap();
    assert_eq!(spec.world.num_states(), 4);
}

#[test]
fn explicit_worlds_load() {
    let spec = parse(
        r#"
task = "F goal"
assumptions = ["GF !busy", "G true"]
environment = ["busy"]
[world]
kind = "explicit"
states = ["home", "hall", "lab"]
actions = ["forward", "back"]
initial = "home"
transitions = [
  { from = "home", action = "forward", to = "hall" },
  { from = "hall", action = "forward", to = "lab" },
  { from = "lab", action = "back", to = "hall" },
]
[world.labels]
lab = ["goal"]
"#,
    )
    .unwrap();
    let w = &spec.world;
    assert_eq!(w.num_states(), 3);
    assert_eq!(w.actions(), ["stay", "forward", "back"]);
    assert_eq!(w.tau(0, 1), Some(1));
    assert_eq!(w.tau(0, 2), None);
    assert_eq!(w.tau(2, STAY), Some(2));
    assert_eq!(w.label(2), 1);
    assert_eq!(w.state_name(1), "hall");
    assert_eq!(spec.symbols.env, ["busy"]);
}

#[test]
fn arrays_of_tables_work_for_transitions() {
    let spec = parse(
        "task = 'F g'\n[world]\nkind = 'explicit'\nstates = ['a', 'b']\nactions = ['go']\n\
         initial = 'a'\n[[world.transitions]]\nfrom = 'a'\naction = 'go'\nto = 'b'\n\
         [world.labels]\nb = ['g']\n",
    )
    .unwrap();
    assert_eq!(spec.world.tau(0, 1), Some(1));
}

/// A stand-in parser: fails on `?` and otherwise returns one conjunct per `&`-separated
/// piece, so the span plumbing can be tested before the real parser lands.
fn fake_parse(text: &str) -> Result<Vec<Conjunct<()>>, FormulaError> {
    if let Some(i) = text.find('?') {
        return Err(FormulaError {
            kind: ErrorKind::Formula,
            span: i..i + 1,
            message: "unexpected `?`".into(),
            help: Some("remove it".into()),
        });
    }
    let mut out = Vec::new();
    let mut at = 0;
    for piece in text.split('&') {
        let lead = piece.len() - piece.trim_start().len();
        let t = piece.trim();
        out.push(Conjunct {
            kind: (),
            text: t.to_string(),
            span: at + lead..at + lead + t.len(),
        });
        at += piece.len() + 1;
    }
    Ok(out)
}

#[derive(serde::Deserialize)]
struct OneFormula {
    f: toml::Spanned<String>,
}

fn formula_in(text: &str) -> (Source, toml::Spanned<String>) {
    let f = toml::from_str::<OneFormula>(text).unwrap().f;
    (Source::new("f.toml", text), f)
}

#[test]
fn formula_errors_are_located_in_the_file() {
    for text in [
        "f = \"G a & ?\"",
        "f = 'G a & ?'",
        "f = \"\\u0047 a & ?\"",
        "f = \"\"\"\nG a \\\n    & ?\"\"\"",
        "f = '''\nG a\n& ?'''",
    ] {
        let (source, f) = formula_in(text);
        let err = formula::parse(&source, &f, fake_parse).unwrap_err();
        let at = text.rfind('?').unwrap();
        let expected = source.location(at..at + 1);
        assert_eq!(err.location.as_deref(), Some(&expected), "{text}");
        assert_eq!(err.kind, ErrorKind::Formula);
        assert_eq!(err.help.as_deref(), Some("remove it"));
    }
}

#[test]
fn conjunct_spans_are_rewritten_to_file_offsets() {
    let text = "f = \"\"\"\nG a \\\n    & F\\u0062\"\"\"";
    let (source, f) = formula_in(text);
    let conjuncts = formula::parse(&source, &f, fake_parse).unwrap();
    assert_eq!(conjuncts.len(), 2);
    assert_eq!(&text[conjuncts[0].span.clone()], "G a");
    assert_eq!(&text[conjuncts[1].span.clone()], "F\\u0062");
}

#[test]
fn odd_parser_spans_do_not_panic() {
    let (source, f) = formula_in("f = 'é'");
    let err = formula::parse(&source, &f, |_| -> Result<Vec<Conjunct<()>>, _> {
        Err(FormulaError {
            kind: ErrorKind::Formula,
            span: 1..99,
            message: "bad".into(),
            help: None,
        })
    })
    .unwrap_err();
    assert_eq!(err.location.unwrap().column, 6);
}

#[test]
fn the_module_doc_example_loads() {
    // Keep in step with the example in this module's documentation.
    let doc = include_str!("mod.rs");
    let start = doc.find("//! ```toml\n").unwrap() + "//! ```toml\n".len();
    let end = start + doc[start..].find("//! ```\n").unwrap();
    let text: String = doc[start..end]
        .lines()
        .map(|l| {
            l.strip_prefix("//! ")
                .unwrap_or(l.trim_start_matches("//!"))
                .replace("\\\"", "\"")
        })
        .map(|l| l + "\n")
        .collect();
    let spec = parse(&text).unwrap_or_else(|e| panic!("{e}\n{text}"));
    assert_eq!(spec.world.num_states(), 28);
    assert_eq!(spec.symbols.agent, ["obstacle", "A", "C"]);
}

#[test]
fn past_64_propositions_of_a_kind_is_a_located_limit_error() {
    use crate::limits::{MAX_AGENT_PROPS, MAX_ENV_PROPS};
    let names = |prefix: &str, n: usize| {
        (0..n)
            .map(|i| format!("\"{prefix}{i}\""))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let spec = |env: usize, agent: usize| {
        format!(
            "task = \"F A\"\nenvironment = [{}]\n[world]\nkind = \"grid\"\npropositions = [{}]\n\
             map = \"\"\"\nSA\n\"\"\"\n[world.legend]\n\"A\" = [\"A\"]\n",
            names("e", env),
            names("p", agent)
        )
    };
    // 64 environment propositions and 64 agent ones (`A` and 63 more) are fine.
    let most = parse(&spec(MAX_ENV_PROPS, MAX_AGENT_PROPS - 1)).unwrap();
    assert_eq!(spec_counts(&most), (MAX_ENV_PROPS, MAX_AGENT_PROPS));
    for (env, agent, name, kind) in [
        (MAX_ENV_PROPS + 1, 0, "e64", "environment"),
        (0, MAX_AGENT_PROPS, "p63", "agent"),
    ] {
        let text = spec(env, agent);
        let e = parse(&text).unwrap_err();
        assert_eq!(e.kind, ErrorKind::Limit, "{e}");
        assert!(
            e.message.contains(&format!(
                "`{name}` would be {kind} proposition number 65; at most 64 are supported"
            )),
            "{e}"
        );
        // At the name itself, where the list gives it.
        let at = text.find(&format!("\"{name}\"")).unwrap() + 1;
        let location = e.location.as_deref().unwrap();
        assert_eq!(
            (location.line, location.column),
            (
                text[..at].lines().count(),
                at - text[..at].rfind('\n').unwrap()
            ),
            "{e}"
        );
    }
}

fn spec_counts(spec: &Spec) -> (usize, usize) {
    (spec.symbols.env.len(), spec.symbols.agent.len())
}
