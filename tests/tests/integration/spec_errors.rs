//! Every class of spec error: its kind, and exactly where it points (1-based line and
//! column of the file), naming the file relative to the current directory when it is
//! under it and as given otherwise.
//! Inputs that once could crash a loader (huge maps, deep nesting, bad bytes) are here
//! too: they must come back as located errors, never as panics or hangs.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use bt_synth::{Error, ErrorKind, Source, Spec};

/// Parse `text` as `spec.toml`, expecting an error.
fn parse_err(text: &str) -> Error {
    match Spec::parse(Source::new("spec.toml", text)) {
        Ok(_) => panic!("expected an error for:\n{text}"),
        Err(e) => e,
    }
}

/// Assert that `e` is of `kind`, points at `line`:`column` of `file`, and, for a file
/// named relatively, shows no absolute path.
fn assert_at_in(e: &Error, file: &str, kind: ErrorKind, line: usize, column: usize) {
    assert_eq!(e.kind, kind, "wrong kind: {e}");
    let loc = e
        .location
        .as_ref()
        .unwrap_or_else(|| panic!("no location: {e}"));
    assert_eq!((loc.line, loc.column), (line, column), "wrong place: {e}");
    assert_eq!(loc.file, file, "{e}");
    if Path::new(file).is_relative() {
        assert_no_absolute_path(e);
    }
}

fn assert_at(e: &Error, kind: ErrorKind, line: usize, column: usize) {
    assert_at_in(e, "spec.toml", kind, line, column);
}

fn assert_no_absolute_path(e: &Error) {
    let shown = format!("{e}\n{:?}", e.location);
    for dir in [env!("CARGO_MANIFEST_DIR"), env!("CARGO_TARGET_TMPDIR")] {
        assert!(!shown.contains(dir), "absolute path in: {shown}");
    }
    if let Some(loc) = &e.location {
        assert!(!Path::new(&loc.file).is_absolute(), "{}", loc.file);
    }
}

/// A grid spec around `map` (which starts on line 5) and extra legend lines.
fn grid(map: &str, legend: &str) -> String {
    format!(
        "task = \"G !obstacle & F A\"\n[world]\nkind = \"grid\"\nmap = \"\"\"\n{map}\n\"\"\"\n\
         [world.legend]\n\"#\" = [\"obstacle\"]\n\".\" = []\n\"A\" = [\"A\"]\n{legend}"
    )
}

/// Write `bytes` to a fresh file under the target's temporary directory (an absolute
/// path outside the current directory, so it is named as given).
fn temp_file(name: &str, bytes: &[u8]) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("spec_errors");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, bytes).unwrap();
    path
}

// ---- TOML and file level -------------------------------------------------------------

#[test]
fn invalid_toml_is_a_syntax_error() {
    let e = parse_err("task = \"F A\"\n[world\nkind = \"grid\"\n");
    assert_at(&e, ErrorKind::Syntax, 2, 7);
    assert!(e.message.contains("invalid TOML"), "{e}");
}

#[test]
fn non_utf8_input_points_at_the_first_invalid_byte() {
    let path = temp_file(
        "latin1.toml",
        b"task = \"F A\"\n# caf\xE9 au lait\n[world]\n",
    );
    let e = Spec::load(&path).unwrap_err();
    assert_at_in(&e, &path.display().to_string(), ErrorKind::Syntax, 2, 6);
    assert!(e.message.contains("UTF-8"), "{e}");
    let e = Spec::parse_bytes("spec.toml", b"\xFFtask".to_vec()).unwrap_err();
    assert_at(&e, ErrorKind::Syntax, 1, 1);
}

#[test]
fn unreadable_files_are_io_errors_naming_the_path() {
    let path = Path::new(env!("CARGO_TARGET_TMPDIR")).join("spec_errors/does-not-exist.toml");
    let e = Spec::load(&path).unwrap_err();
    assert_eq!(e.kind, ErrorKind::Io);
    assert!(
        e.message
            .contains(&format!("cannot read spec `{}`", path.display())),
        "{e}"
    );
    // Under the current directory, however given: relative.
    let inside = std::env::current_dir()
        .unwrap()
        .join("no-dir/../missing.toml");
    let e = Spec::load(&inside).unwrap_err();
    assert!(e.message.contains("cannot read spec `missing.toml`"), "{e}");
    assert_no_absolute_path(&e);
}

#[test]
fn loaded_files_outside_the_current_dir_are_named_as_given() {
    let path = temp_file(
        "bad-mode.toml",
        grid("#S.A#", "")
            .replace("task", "mode = 1\ntask")
            .as_bytes(),
    );
    let e = Spec::load(&path).unwrap_err();
    assert_at_in(&e, &path.display().to_string(), ErrorKind::Spec, 1, 8);
    let e = Spec::load_named(&path, "specs/custom.toml").unwrap_err();
    assert_eq!(e.location.unwrap().file, "specs/custom.toml");
}

#[test]
fn unknown_fields_are_located_at_the_key() {
    let e = parse_err("task = \"F A\"\ncolour = 1\n");
    assert_at(&e, ErrorKind::Spec, 2, 1);
    assert!(e.message.contains("unknown field `colour`"), "{e}");
    let e = parse_err(&grid("#S.A#", "").replace("kind = \"grid\"", "kind = \"grid\"\nsize = 3"));
    assert_at(&e, ErrorKind::Spec, 4, 1);
    let e = parse_err(&grid(
        "#S^A#",
        "\"^\" = { labels = [], entr = [\"north\"] }\n",
    ));
    assert_at(&e, ErrorKind::Spec, 11, 22);
    assert!(e.message.contains("entr"), "{e}");
}

#[test]
fn missing_fields_point_at_the_table_that_lacks_them() {
    let e = parse_err("environment = []\n[world]\nkind = \"grid\"\nmap = \"S\"\n");
    assert_at(&e, ErrorKind::Spec, 1, 1);
    assert!(e.message.contains("missing field `task`"), "{e}");
}

#[test]
fn mistyped_values_are_located() {
    let e = parse_err(&grid("#S.A#", "").replace("task", "verify = \"yes\"\ntask"));
    assert_at(&e, ErrorKind::Spec, 1, 10);
    let e = parse_err(&grid("#S.A#", "").replace("task", "mode = \"lazy\"\ntask"));
    assert_at(&e, ErrorKind::Spec, 1, 9);
    assert!(e.message.contains("strict"), "{e}");
    let e = parse_err(&grid("#S.A#", "").replace("\"grid\"", "\"hex\""));
    assert_at(&e, ErrorKind::Spec, 3, 9);
    assert!(e.message.contains("explicit"), "{e}");
}

#[test]
fn fields_of_the_other_world_kind_are_errors() {
    let e = parse_err("task = \"F A\"\n[world]\nkind = \"explicit\"\nstates = [\"a\"]\ninitial = \"a\"\nmap = \"S\"\n");
    assert_at(&e, ErrorKind::Spec, 6, 7);
    assert!(e.message.contains("`map` belongs to grid worlds"), "{e}");
}

// ---- maps ----------------------------------------------------------------------------

#[test]
fn a_row_that_is_too_long_points_at_its_first_extra_cell() {
    let e = parse_err(&grid("#####\n#S.A##\n#####", ""));
    assert_at(&e, ErrorKind::World, 6, 6);
    assert!(e.message.contains("expected width 5"), "{e}");
}

#[test]
fn a_row_that_is_too_short_points_just_past_its_end() {
    let e = parse_err(&grid("#####\n#S.A\n#####", ""));
    assert_at(&e, ErrorKind::World, 6, 5);
    assert!(e.message.contains("expected width 5"), "{e}");
}

#[test]
fn ragged_rows_are_found_in_basic_strings_with_escapes_too() {
    let text =
        "task = \"F A\"\n[world]\nkind = \"grid\"\nmap = \"\\u0023S.\\nA.\"\n[world.legend]\n\
                \"#\" = []\n\".\" = []\n\"A\" = [\"A\"]\n";
    let e = parse_err(text);
    // `\u0023` is one cell, so the short second row ends at the closing quote.
    assert_at(&e, ErrorKind::World, 4, 20);
}

#[test]
fn an_empty_map_is_an_error() {
    let e = parse_err("task = \"F A\"\n[world]\nkind = \"grid\"\nmap = \"\"\n");
    assert_at(&e, ErrorKind::World, 4, 7);
    assert!(e.message.contains("empty"), "{e}");
    let e = parse_err("task = \"F A\"\n[world]\nkind = \"grid\"\nmap = \"\"\"\n\"\"\"\n");
    assert_at(&e, ErrorKind::World, 4, 7);
}

#[test]
fn an_unknown_map_character_is_pointed_at() {
    let e = parse_err(&grid("#####\n#S.x#\n#####", ""));
    assert_at(&e, ErrorKind::World, 6, 4);
    assert!(e.message.contains("'x'"), "{e}");
    // Columns count characters, not bytes.
    let e = parse_err(&grid("#####\n#éS?#\n#####", "\"é\" = []\n"));
    assert_at(&e, ErrorKind::World, 6, 4);
}

#[test]
fn a_legend_key_must_be_one_character() {
    let e = parse_err(&grid("#S.A#", "\"ab\" = []\n"));
    assert_at(&e, ErrorKind::World, 11, 2);
    let e = parse_err(&grid("#S.A#", "\"\" = []\n"));
    assert_at(&e, ErrorKind::World, 11, 2);
}

#[test]
fn one_way_cells_name_real_moves() {
    let e = parse_err(&grid(
        "#S^A#",
        "\"^\" = { labels = [], enter = [\"up\"] }\n",
    ));
    assert_at(&e, ErrorKind::World, 11, 32);
}

// ---- the start cell ------------------------------------------------------------------

#[test]
fn a_second_start_cell_is_pointed_at() {
    let e = parse_err(&grid("#####\n#S.S#\n#####", ""));
    assert_at(&e, ErrorKind::World, 6, 4);
    assert!(e.message.contains("(1, 1)"), "names the first: {e}");
}

#[test]
fn a_missing_start_cell_points_at_start_or_at_the_map() {
    let e =
        parse_err(&grid("#A..#", "").replace("kind = \"grid\"", "kind = \"grid\"\nstart = \"S\""));
    assert_at(&e, ErrorKind::World, 4, 10);
    let e = parse_err(&grid("#A..#", ""));
    assert_at(&e, ErrorKind::World, 4, 7);
    let e =
        parse_err(&grid("#S.A#", "").replace("kind = \"grid\"", "kind = \"grid\"\nstart = \"SS\""));
    assert_at(&e, ErrorKind::World, 4, 10);
}

#[test]
fn a_start_on_an_obstacle_breaks_g_not_obstacle_only_when_the_task_says_so() {
    // `obstacle` is an ordinary label: the spec loads, and `G !obstacle` fails at the start.
    let text = grid("#####\n#S.A#\n#####", "\"S\" = [\"obstacle\"]\n");
    let spec = Spec::parse(Source::new("spec.toml", text.clone())).expect("loads");
    let e = bt_synth::synthesize(&spec).expect_err("G !obstacle fails at the start");
    assert_eq!(e.kind, ErrorKind::Unsatisfiable, "{e}");
    let explanation = e.explanation.expect("explained");
    assert_eq!(explanation.conjunct, "G !obstacle");
    assert_eq!(explanation.state, "(1,1)");
    assert!(e.message.contains("the start state (1,1)"), "{}", e.message);
    let without = text.replace("G !obstacle & F A", "F A");
    let spec = Spec::parse(Source::new("spec.toml", without)).expect("loads");
    bt_synth::synthesize(&spec).expect("nothing forbids starting on an obstacle");
}

#[test]
fn start_coordinates_must_be_on_the_map() {
    let with_start = |s: &str| {
        grid("#####\n#..A#\n#####", "")
            .replace("kind = \"grid\"", &format!("kind = \"grid\"\nstart = {s}"))
    };
    for start in ["[3, 0]", "[0, 5]", "[-1, 0]", "[1]", "[1, 2, 3]"] {
        let e = parse_err(&with_start(start));
        assert_at(&e, ErrorKind::World, 4, 9);
    }
    let e = parse_err(&with_start("[1, \"x\"]"));
    assert_at(&e, ErrorKind::Spec, 4, 13);
}

// ---- names ---------------------------------------------------------------------------

#[test]
fn an_environment_proposition_declared_twice() {
    let e =
        parse_err(&grid("#S.A#", "").replace("task", "environment = [\"alarm\", \"alarm\"]\ntask"));
    assert_at(&e, ErrorKind::Spec, 1, 26);
}

#[test]
fn a_name_both_agent_and_environment() {
    let e = parse_err(&grid("#S.A#", "").replace("task", "environment = [\"A\"]\ntask"));
    assert_at(&e, ErrorKind::Spec, 1, 17);
    assert!(e.message.contains("both"), "{e}");
}

#[test]
fn a_label_listed_twice_in_one_legend_entry() {
    let e = parse_err(&grid("#S.AB#", "\"B\" = [\"B\", \"B\"]\n"));
    assert_at(&e, ErrorKind::Spec, 11, 14);
}

#[test]
fn proposition_names_must_be_identifiers() {
    let e = parse_err(&grid("#S.AB#", "\"B\" = [\"my room\"]\n"));
    assert_at(&e, ErrorKind::Spec, 11, 9);
    let e = parse_err(&grid("#S.A#", "").replace("task", "environment = [\"true\"]\ntask"));
    assert_at(&e, ErrorKind::Spec, 1, 17);
}

#[test]
fn at_most_64_agent_propositions() {
    let names: Vec<String> = (0..65).map(|i| format!("\"p{i}\"")).collect();
    let line = format!("propositions = [{}]", names.join(", "));
    let text = grid("#S.A#", "").replace("kind = \"grid\"", &format!("kind = \"grid\"\n{line}"));
    let e = parse_err(&text);
    // obstacle and A come first from the legend, so p62 is number 65.
    let column = line.find("\"p62\"").unwrap() + 2;
    assert_at(&e, ErrorKind::Limit, 4, column);
    assert!(e.message.contains("64"), "{e}");
}

#[test]
fn at_most_64_environment_propositions() {
    let names: Vec<String> = (0..65).map(|i| format!("\"e{i}\"")).collect();
    let line = format!("environment = [{}]", names.join(", "));
    let e = parse_err(&grid("#S.A#", "").replace("task", &format!("{line}\ntask")));
    let column = line.find("\"e64\"").unwrap() + 2;
    assert_at(&e, ErrorKind::Limit, 1, column);
}

// ---- explicit worlds -----------------------------------------------------------------

/// An explicit world with the given lines after `kind`.
fn explicit(lines: &str) -> String {
    format!("task = \"F goal\"\n[world]\nkind = \"explicit\"\n{lines}")
}

const TRANSITIONS: &str = "initial = \"home\"\ntransitions = [\n  { from = \"home\", action = \"forward\", to = \"hall\" },\n";

#[test]
fn duplicate_state_and_action_names() {
    let e = parse_err(&explicit(
        "states = [\"home\", \"hall\", \"home\"]\ninitial = \"home\"\n",
    ));
    assert_at(&e, ErrorKind::World, 4, 28);
    let e = parse_err(&explicit(
        "states = [\"home\"]\nactions = [\"go\", \"go\"]\ninitial = \"home\"\n",
    ));
    assert_at(&e, ErrorKind::World, 5, 19);
}

#[test]
fn stay_may_not_be_named() {
    let e = parse_err(&explicit(
        "states = [\"home\"]\nactions = [\"forward\", \"stay\"]\n",
    ));
    assert_at(&e, ErrorKind::World, 5, 24);
    assert!(e.message.contains("implicit"), "{e}");
}

#[test]
fn unknown_states_and_actions() {
    let head = "states = [\"home\", \"hall\"]\nactions = [\"forward\"]\n";
    let e = parse_err(&explicit(&format!("{head}initial = \"hom\"\n")));
    assert_at(&e, ErrorKind::World, 6, 12);
    assert!(e.help.as_deref().unwrap_or("").contains("home"), "{e}");
    let e = parse_err(&explicit(&format!(
        "{head}{TRANSITIONS}  {{ from = \"hall\", action = \"forward\", to = \"lab\" }},\n]\n"
    )));
    assert_at(&e, ErrorKind::World, 9, 46);
    let e = parse_err(&explicit(&format!(
        "{head}{TRANSITIONS}  {{ from = \"hall\", action = \"fly\", to = \"home\" }},\n]\n"
    )));
    assert_at(&e, ErrorKind::World, 9, 30);
    let e = parse_err(&explicit(&format!(
        "{head}initial = \"home\"\n[world.labels]\nlabx = [\"goal\"]\n"
    )));
    assert_at(&e, ErrorKind::World, 8, 1);
}

#[test]
fn duplicate_transitions_point_at_the_second() {
    let head = "states = [\"home\", \"hall\"]\nactions = [\"forward\"]\n";
    let e = parse_err(&explicit(&format!(
        "{head}{TRANSITIONS}  {{ from = \"home\", action = \"forward\", to = \"home\" }},\n]\n"
    )));
    assert_at(&e, ErrorKind::World, 9, 3);
    assert!(e.message.contains("`hall`"), "names the first target: {e}");
}

#[test]
fn an_explicit_world_needs_states() {
    let e = parse_err(&explicit("states = []\n"));
    assert_at(&e, ErrorKind::World, 3, 8);
}

#[test]
fn unknown_fields_of_transitions_are_located() {
    let e = parse_err(&explicit(
        "states = [\"a\"]\nactions = [\"go\"]\ninitial = \"a\"\ntransitions = [{ from = \"a\", action = \"go\", too = \"a\" }]\n",
    ));
    assert_at(&e, ErrorKind::Spec, 7, 45);
}

// ---- inputs that must not crash ------------------------------------------------------

#[test]
fn a_10_mb_map_fails_cleanly_and_fast() {
    let row = "#".repeat(4000);
    let map = vec![row.as_str(); 2500].join("\n");
    let text = grid(&map, "");
    assert!(text.len() > 10_000_000);
    let started = Instant::now();
    let e = parse_err(&text);
    assert_at(&e, ErrorKind::Limit, 4, 7);
    assert!(e.message.contains("at most"), "{}", e.message);
    assert!(
        started.elapsed() < Duration::from_secs(20),
        "took {:?}",
        started.elapsed()
    );
}

#[test]
fn a_10_mb_ragged_row_is_located_with_a_short_snippet() {
    let row = "#".repeat(1000);
    let mut map = vec![row.as_str(); 999].join("\n");
    map.push('\n');
    map.push_str(&"#".repeat(9_000_000));
    map.replace_range(1001..1002, "S");
    let e = parse_err(&grid(&map, ""));
    assert_at(&e, ErrorKind::World, 5 + 999, 1001);
    let snippet = &e.location.as_ref().unwrap().snippet;
    assert!(snippet.len() < 400, "snippet of {} bytes", snippet.len());
}

#[test]
fn a_formula_with_100000_nested_parentheses_does_not_overflow_the_stack() {
    let formula = format!("{}A{}", "(".repeat(100_000), ")".repeat(100_000));
    let text = grid("#S.A#", "").replacen("G !obstacle & F A", &format!("F {formula}"), 1);
    match Spec::parse(Source::new("spec.toml", text)) {
        Ok(_) => {}
        Err(e) => {
            assert!(
                matches!(e.kind, ErrorKind::Formula | ErrorKind::Fragment),
                "{e}"
            );
            assert_eq!(e.location.as_ref().map(|l| l.line), Some(1), "{e}");
        }
    }
}

#[test]
fn deeply_nested_toml_is_a_syntax_error() {
    let text = format!(
        "task = {}\"F A\"{}\n",
        "[".repeat(100_000),
        "]".repeat(100_000)
    );
    let e = parse_err(&text);
    assert_eq!(e.kind, ErrorKind::Syntax, "{e}");
    assert_eq!(e.location.as_ref().unwrap().line, 1);
}

// ---- formula errors (need the real LTL parser) ---------------------------------------

#[test]

fn an_unknown_proposition_points_at_its_name() {
    let e = parse_err(&grid("#S.A#", "").replace("G !obstacle & F A", "G !obstcle"));
    assert_at(&e, ErrorKind::UnknownProposition, 1, 12);
    assert!(e.message.contains("obstcle"), "{e}");
}

#[test]

fn unknown_propositions_are_located_in_literal_strings() {
    let e = parse_err(&grid("#S.A#", "").replace("\"G !obstacle & F A\"", "'G !obstcle'"));
    assert_at(&e, ErrorKind::UnknownProposition, 1, 12);
}

#[test]

fn unknown_propositions_are_located_past_escapes() {
    let e = parse_err(&grid("#S.A#", "").replace("G !obstacle & F A", "\\u0047 !obstcle & F A"));
    assert_at(&e, ErrorKind::UnknownProposition, 1, 17);
}

#[test]

fn unknown_propositions_are_located_in_multi_line_strings() {
    let text = grid("#S.A#", "").replace(
        "task = \"G !obstacle & F A\"",
        "task = \"\"\"\nG !obstacle & \\\n    F A & GF Bee\"\"\"",
    );
    let e = parse_err(&text);
    assert_at(&e, ErrorKind::UnknownProposition, 3, 14);
}

#[test]

fn unknown_propositions_are_located_in_the_assumption_list() {
    let text = grid("#S.A#", "").replace(
        "task",
        "environment = [\"alarm\"]\nassumptions = [\"GF !alarm\", \"GF !alrm\"]\ntask",
    );
    let e = parse_err(&text);
    assert_at(&e, ErrorKind::UnknownProposition, 2, 34);
}

#[test]

fn conjunct_spans_are_file_ranges() {
    let text = grid("#S.A#", "").replace(
        "task",
        "environment = [\"alarm\"]\nassumptions = \"GF !alarm\"\ntask",
    );
    let spec = Spec::parse(Source::new("spec.toml", text)).unwrap();
    assert_eq!(spec.task.len(), 2);
    for c in &spec.task {
        assert_eq!(&spec.source.text[c.span.clone()], c.text);
    }
    let a = &spec.assumptions[0];
    assert_eq!(&spec.source.text[a.span.clone()], "GF !alarm");
}
