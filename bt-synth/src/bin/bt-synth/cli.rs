//! The `bt-synth` command's subcommands as functions returning their output (or a
//! `Failure` with its exit code), which `main` prints. The tests run the binary
//! (`bt-synth/tests/`, `tests/tests/integration/cli.rs`) or, to read the output as data,
//! these functions (`bt_tests::cli` compiles this file too).

use std::fmt::Write;
use std::path::{Path, PathBuf};

use serde_json::json;

use bt_synth::export::{btcpp, dot, json, promela};
use bt_synth::files::{display_name, read_capped};
use bt_synth::limits::{max_tree_bytes, MAX_SIM_STEPS};
use bt_synth::ltl::{parse_assumptions, AssumptionPart};
use bt_synth::simulate::{self, Run, Strategy};
use bt_synth::verify::{
    assumption_text, assumptions_of, self_check_requested, synthesize_verified, unverified_error,
    verify, Step, Verdict,
};
use bt_synth::world::Layout;
use bt_synth::{render, synthesize, Derived, Error, ErrorKind, Mode, Spec, Synthesis, Tree};

use crate::progress::Progress;

/// The formats `bt-synth export` writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExportFormat {
    /// A Promela model with an `ltl` claim, for SPIN.
    Promela,
    /// BehaviorTree.CPP v4 XML (and its sidecar JSON).
    Btcpp,
    /// Graphviz DOT of the tree.
    Dot,
}

/// A failed command: the error, the exit code, and anything for standard output.
pub struct Failure {
    /// The error (boxed: keeps `Result`s small).
    pub error: Box<Error>,
    /// 1 no solution, 2 bad input, 3 counterexample.
    pub code: u8,
    /// Output to print before the error (JSON mode prints the error there too).
    pub stdout: Option<String>,
}

impl Failure {
    fn from_error(error: Error, json: bool) -> Failure {
        let code = match error.kind {
            ErrorKind::Unsatisfiable => 1,
            ErrorKind::Unverified => 3,
            _ => 2,
        };
        let stdout = json.then(|| json_text(json!({ "ok": false, "error": error })));
        Failure {
            error: Box::new(error),
            code,
            stdout,
        }
    }
}

/// What a command returns: its standard output, or a [`Failure`].
pub type Outcome = Result<String, Failure>;

/// A JSON document as printed: schema 1 (see [`json::SCHEMA`]), pretty, one line feed.
fn json_text(fields: serde_json::Value) -> String {
    let doc = json::document(fields);
    json_line(serde_json::to_string_pretty(&doc))
}

/// A pretty-printed JSON document as printed: one line feed after it.
fn json_line(pretty: serde_json::Result<String>) -> String {
    format!("{}\n", pretty.unwrap_or_default())
}

fn load(path: &Path, json: bool) -> Result<Spec, Failure> {
    Spec::load(path).map_err(|e| Failure::from_error(e, json))
}

/// `bt-synth parse SPEC`.
pub fn parse(path: &Path, json: bool) -> Outcome {
    let spec = load(path, json)?;
    let world = &spec.world;
    let (kind, size) = match world.layout() {
        Layout::Grid { rows, cols, .. } => ("grid", format!("{rows} x {cols}")),
        Layout::Explicit { names } => ("explicit", format!("{} states", names.len())),
    };
    if json {
        let task: Vec<_> = spec
            .task
            .iter()
            .map(|c| json!({ "formula": c.text, "part": c.kind.part_name(), "shape": c.kind.shape() }))
            .collect();
        let assumptions: Vec<_> = spec
            .assumptions
            .iter()
            .map(|c| json!({ "formula": c.text, "part": c.kind.part_name(), "shape": c.kind.shape() }))
            .collect();
        let out = json!({
            "world": { "kind": kind, "size": size, "states": world.num_states(), "edges": world.num_edges(),
                       "actions": world.actions(), "start": world.state_name(world.initial()) },
            "agent_propositions": spec.symbols.agent,
            "environment_propositions": spec.symbols.env,
            "mode": spec.mode,
            "task": task,
            "assumptions": assumptions,
        });
        return Ok(json_text(out));
    }
    let mut s = String::new();
    let _ = writeln!(
        s,
        "world: {kind} {size}, {} states, {} edges, start {}",
        world.num_states(),
        world.num_edges(),
        world.state_name(world.initial())
    );
    let _ = writeln!(s, "actions: {}", world.actions().join(", "));
    let _ = writeln!(s, "agent propositions: {}", spec.symbols.agent.join(", "));
    let _ = writeln!(
        s,
        "environment propositions: {}",
        if spec.symbols.env.is_empty() {
            "(none)".to_string()
        } else {
            spec.symbols.env.join(", ")
        }
    );
    let _ = writeln!(s, "task ({} conjuncts):", spec.task.len());
    for c in &spec.task {
        let _ = writeln!(
            s,
            "  {:<20} {:<14} {}",
            c.kind.part_name(),
            c.kind.shape(),
            c.text
        );
    }
    let _ = writeln!(s, "assumptions ({} conjuncts):", spec.assumptions.len());
    for c in &spec.assumptions {
        let _ = writeln!(
            s,
            "  {:<20} {:<14} {}",
            c.kind.part_name(),
            c.kind.shape(),
            c.text
        );
    }
    let mut counts: Vec<(&str, usize)> = Vec::new();
    for c in &spec.task {
        match counts.iter_mut().find(|(n, _)| *n == c.kind.part_name()) {
            Some((_, k)) => *k += 1,
            None => counts.push((c.kind.part_name(), 1)),
        }
    }
    let summary: Vec<String> = counts.iter().map(|(n, k)| format!("{k} {n}")).collect();
    let _ = writeln!(s, "summary: {}", summary.join(", "));
    Ok(s)
}

fn synthesized(path: &Path, mode: Option<Mode>, json: bool) -> Result<(Spec, Synthesis), Failure> {
    let mut spec = load(path, json)?;
    if let Some(m) = mode {
        spec.mode = m;
    }
    let _progress = Progress::start(&format!("synthesizing {}", path.display()), !json);
    // Synthesis checks its own output when the spec or (debug builds) the environment
    // asks, so that a wrong tree never reaches the user silently.
    let syn = if self_check_requested(&spec) {
        synthesize_verified(&spec).map(|(syn, _)| syn)
    } else {
        synthesize(&spec)
    }
    .map_err(|e| Failure::from_error(e, json))?;
    Ok((spec, syn))
}

/// `bt-synth synth SPEC`.
pub fn synth(path: &Path, mode: Option<Mode>, json: bool) -> Outcome {
    let (spec, syn) = synthesized(path, mode, json)?;
    if json {
        let fields = json!({
            "ok": true,
            "derived_assumptions": syn.derived,
            "alternatives": syn.alternatives,
            "stats": syn.stats,
        });
        // The tree is written as it goes: a large world's tables built as one `Value`
        // first took gigabytes.
        let doc = json::document_with_tree(fields, &syn.tree);
        return Ok(json_line(serde_json::to_string_pretty(&doc)));
    }
    let mut s = String::new();
    s.push_str(&syn.tree.to_text(&spec.symbols));
    let _ = writeln!(s, "derived assumptions: {}", syn.derived_formula());
    for d in &syn.derived {
        let _ = writeln!(s, "  {}: {}", d.formula, d.reason);
    }
    for a in &syn.alternatives {
        let _ = writeln!(s, "  (would also do instead: {a})");
    }
    let _ = writeln!(
        s,
        "summary: {} states, {} nodes ({} control), {} move tables, synthesized in {:.3} ms",
        syn.stats.states,
        syn.stats.nodes,
        syn.stats.control_nodes,
        syn.tree.moves.len(),
        syn.stats.micros as f64 / 1000.0
    );
    Ok(s)
}

/// `bt-synth codegen SPEC`: the module `synthesize!` would generate, formatted, without
/// its `include_str!` of the spec (that tracks rebuilds inside a crate and would put
/// this machine's absolute path into the printed file). The path is read relative to
/// the current directory and named by [`display_name`].
pub fn codegen(path: &Path, module: Option<&str>) -> Outcome {
    use bt_synth::codegen::{self, Options, SpecInput};
    let written = display_name(path);
    let module = module.map_or_else(
        || codegen::module_name(&path.file_stem().unwrap_or_default().to_string_lossy()),
        str::to_string,
    );
    let input = SpecInput::File {
        path: path.to_path_buf(),
        display: written,
    };
    let mut opts = Options::new(module);
    opts.include_spec = false;
    codegen::generate_module(&input, &opts)
        .and_then(codegen::format)
        .map_err(|e| Failure::from_error(e, false))
}

/// Options of `bt-synth simulate`.
pub struct SimulateOptions {
    /// Number of ticks.
    pub steps: usize,
    /// The environment's behaviour.
    pub strategy: Strategy,
    /// The seed.
    pub seed: u64,
    /// Draw one map of the whole run at the end (grid worlds).
    pub map: bool,
    /// Redraw the map at every tick (grid worlds).
    pub map_every_tick: bool,
}

/// All assumptions a run must keep: the declared ones and the derived ones.
pub fn all_assumptions(spec: &Spec, syn: &Synthesis) -> Vec<AssumptionPart> {
    assumptions_of(spec, syn)
}

/// `bt-synth simulate SPEC`, its output collected (see [`simulate_to`]).
// The command itself streams; the tests crate (`bt_tests::cli`) calls this.
#[allow(dead_code)]
pub fn simulate(path: &Path, opts: SimulateOptions, json: bool) -> Outcome {
    let mut out = Vec::new();
    simulate_to(path, opts, json, &mut out)?;
    Ok(String::from_utf8_lossy(&out).into_owned())
}

/// `bt-synth simulate SPEC`, streamed to `out` one tick at a time: memory does not
/// grow with `--steps`, which is at most [`MAX_SIM_STEPS`].
pub fn simulate_to(
    path: &Path,
    opts: SimulateOptions,
    json: bool,
    out: &mut dyn std::io::Write,
) -> Result<(), Failure> {
    if opts.steps as u64 > MAX_SIM_STEPS {
        return Err(Failure::from_error(
            Error::new(
                ErrorKind::Limit,
                format!(
                    "--steps {}: at most {MAX_SIM_STEPS} ticks are simulated",
                    opts.steps
                ),
            ),
            json,
        ));
    }
    let (spec, syn) = synthesized(path, None, json)?;
    let assumptions = all_assumptions(&spec, &syn);
    let trace = Run::new(&spec, &syn.tree, &assumptions, opts.strategy, opts.seed).take(opts.steps);
    let written = if json {
        simulate_json(&syn, trace, out)
    } else {
        simulate_text(&spec, &syn, trace, &opts, out)
    };
    match written {
        // A closed pipe (`| head`) ends the run; it is not an error.
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(Failure::from_error(
            Error::new(ErrorKind::Io, format!("cannot write the run: {e}")),
            json,
        )),
        _ => Ok(()),
    }
}

/// The run as the JSON object `{"derived_assumptions", "ok", "trace"}`, pretty-printed
/// as `serde_json` would print it whole, one step at a time.
fn simulate_json(
    syn: &Synthesis,
    trace: impl Iterator<Item = simulate::Step>,
    out: &mut dyn std::io::Write,
) -> std::io::Result<()> {
    let head = serde_json::to_string_pretty(&json::document(
        json!({ "ok": true, "derived_assumptions": syn.derived }),
    ))
    .unwrap_or_default();
    // `head` ends with "\n}": reopen the object to add the trace after its last key.
    write!(
        out,
        "{},\n  \"trace\": [",
        head.trim_end_matches('}').trim_end()
    )?;
    let mut any = false;
    for step in trace {
        // Through a `Value`, so keys are sorted as in the whole object.
        let text = serde_json::to_value(&step)
            .and_then(|v| serde_json::to_string_pretty(&v))
            .unwrap_or_default();
        writeln!(out, "{}", if any { "," } else { "" })?;
        for (i, line) in text.lines().enumerate() {
            write!(out, "{}    {line}", if i > 0 { "\n" } else { "" })?;
        }
        any = true;
    }
    writeln!(out, "{}]\n}}", if any { "\n  " } else { "" })
}

/// The run as text, a line per tick (each after a map of that tick with
/// `map_every_tick`), then with `map` one map of the whole run: the cells visited and
/// the last one. Memory stays one flag per state whatever the number of ticks.
fn simulate_text(
    spec: &Spec,
    syn: &Synthesis,
    trace: impl Iterator<Item = simulate::Step>,
    opts: &SimulateOptions,
    out: &mut dyn std::io::Write,
) -> std::io::Result<()> {
    writeln!(out, "derived assumptions: {}", syn.derived_formula())?;
    let mut visited = vec![false; if opts.map { spec.world.num_states() } else { 0 }];
    let mut last = None;
    for step in trace {
        if opts.map_every_tick {
            out.write_all(draw(spec, step.state).as_bytes())?;
        }
        if let Some(v) = visited.get_mut(step.state as usize) {
            *v = true;
        }
        last = Some(step.state);
        let labels: Vec<&str> = (0..spec.symbols.agent.len())
            .filter(|&i| spec.world.label(step.state) >> i & 1 == 1)
            .map(|i| spec.symbols.agent[i].as_str())
            .collect();
        writeln!(
            out,
            "t={:<4} state {:<8} labels {{{}}} env {{{}}} action {:<6} {}",
            step.tick,
            step.state_name,
            labels.join(","),
            step.env_true.join(","),
            step.action,
            step.status
        )?;
    }
    if opts.map {
        let cells: Vec<u32> = (0..visited.len() as u32)
            .filter(|&s| visited[s as usize])
            .collect();
        let map = bt_synth::world::draw_path(&spec.world, &cells, &[], last);
        if !map.is_empty() {
            writeln!(out, "map of the run (* visited, X where it ended):")?;
            out.write_all(map.as_bytes())?;
        }
    }
    Ok(())
}

/// The grid with the agent drawn as `@` (empty for explicit worlds).
pub fn draw(spec: &Spec, at: u32) -> String {
    let Layout::Grid { rows, cols, cells } = spec.world.layout() else {
        return String::new();
    };
    let mut s = String::new();
    for r in 0..*rows {
        for c in 0..*cols {
            let i = r * cols + c;
            s.push(if i == at as usize { '@' } else { cells[i] });
        }
        s.push('\n');
    }
    s
}

/// Options of `bt-synth export` beyond the format and the output file.
#[derive(Clone, Debug, Default)]
pub struct ExportOptions {
    /// `btcpp`: where to write the sidecar JSON (default: beside `-o FILE` as
    /// `FILE`'s stem + `.sidecar.json`; not written when the XML goes to stdout).
    pub sidecar: Option<PathBuf>,
    /// `btcpp`: also write the leaves' parameters as ports.
    pub ports: bool,
    /// Replace existing output files.
    pub force: bool,
}

/// `bt-synth export SPEC --format FORMAT [-o FILE [--force]]`: synthesize, then write
/// the result in `format`, to `out` if given (the output is then empty), else to the
/// returned text. Files are written as [`bt_synth::files::write_file`] does: never the
/// spec, an existing file only if `opts.force`.
pub fn export(
    path: &Path,
    format: ExportFormat,
    out: Option<&Path>,
    opts: &ExportOptions,
) -> Outcome {
    let (spec, syn) = synthesized(path, None, false)?;
    let fail = |e: Error| Failure::from_error(e, false);
    let text = match format {
        ExportFormat::Promela => promela::export(&spec, &syn).map_err(fail)?,
        ExportFormat::Btcpp => {
            let options = btcpp::Options {
                main_tree: btcpp::tree_id(&spec),
                ports: opts.ports,
            };
            let b = btcpp::export(&spec, &syn.tree, &options).map_err(fail)?;
            let sidecar = opts
                .sidecar
                .clone()
                .or_else(|| out.map(|o| o.with_extension("sidecar.json")));
            if let Some(file) = sidecar {
                let json = serde_json::to_string_pretty(&b.sidecar).unwrap_or_default();
                write_file(&file, &json, opts.force, path)?;
            }
            b.xml
        }
        ExportFormat::Dot => {
            dot::export(&syn.tree, &spec.symbols, &btcpp::tree_id(&spec)).map_err(fail)?
        }
    };
    match out {
        Some(file) => {
            write_file(file, &text, opts.force, path)?;
            Ok(String::new())
        }
        None => Ok(text),
    }
}

fn write_file(file: &Path, text: &str, force: bool, spec: &Path) -> Result<(), Failure> {
    bt_synth::files::write_file(file, text.as_bytes(), force, &[spec])
        .map_err(|e| Failure::from_error(e, false))
}

/// Options of `bt-synth check`.
#[derive(Clone, Debug, Default)]
pub struct CheckOptions {
    /// Verify this tree instead of synthesizing one: the JSON that `bt-synth synth
    /// --format json` prints (its derived assumptions are used), or a bare tree.
    pub tree: Option<PathBuf>,
    /// Further assumptions to verify under, each a formula.
    pub assume: Vec<String>,
}

/// The tree `check` verifies (`--tree`, or synthesized), the assumptions it is verified
/// under (declared, derived or the file's, and `--assume`), the derived ones, and where
/// the tree came from.
type Checked = (Tree, Vec<AssumptionPart>, Vec<Derived>, String);

fn checked_tree(spec: &Spec, opts: &CheckOptions, json: bool) -> Result<Checked, Failure> {
    let fail = |e: Error| Failure::from_error(e, json);
    let (tree, mut assumptions, derived, origin) = match &opts.tree {
        Some(file) => {
            let (tree, derived) = read_tree(file, spec).map_err(fail)?;
            let mut all: Vec<AssumptionPart> =
                spec.assumptions.iter().map(|a| a.kind.clone()).collect();
            all.extend(derived.iter().cloned());
            (tree, all, Vec::new(), display_name(file))
        }
        None => {
            let syn = synthesize(spec).map_err(fail)?;
            let all = assumptions_of(spec, &syn);
            (syn.tree, all, syn.derived, "synthesized".to_string())
        }
    };
    for text in &opts.assume {
        assumptions.extend(parse_formula(text, spec).map_err(fail)?);
    }
    Ok((tree, assumptions, derived, origin))
}

/// What `bt-synth render` draws.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RenderWhat {
    /// The world alone.
    World,
    /// A simulated run over the world.
    Run,
    /// The counterexample `check` finds, over the world.
    Counterexample,
    /// The synthesized tree.
    Tree,
}

/// Options of `bt-synth render`.
pub struct RenderOptions {
    /// What to draw.
    pub what: RenderWhat,
    /// `run`: the simulation (its `map` is ignored).
    pub run: SimulateOptions,
    /// `counterexample`: the tree and assumptions to check.
    pub check: CheckOptions,
}

/// `bt-synth render SPEC`: an SVG picture, to `out` if given (the output is then
/// empty), else returned.
pub fn render(path: &Path, opts: &RenderOptions, out: Option<&Path>, force: bool) -> Outcome {
    let spec = load(path, false)?;
    let fail = |e: Error| Failure::from_error(e, false);
    let progress = Progress::start(&format!("drawing {}", path.display()), true);
    let svg = match opts.what {
        RenderWhat::World => render::world(&spec, None),
        RenderWhat::Tree => {
            let syn = synthesize(&spec).map_err(fail)?;
            render::tree(&syn.tree, &spec.symbols)
        }
        RenderWhat::Run => {
            let syn = synthesize(&spec).map_err(fail)?;
            let r = &opts.run;
            let steps = simulate::simulate(
                &spec,
                &syn.tree,
                &all_assumptions(&spec, &syn),
                r.strategy,
                r.steps,
                r.seed,
            );
            render::world(&spec, Some(&render::Overlay::run(&steps)))
        }
        RenderWhat::Counterexample => {
            let (tree, assumptions, _, origin) = checked_tree(&spec, &opts.check, false)?;
            let verdict = verify(&spec, &tree, &assumptions).map_err(fail)?;
            let Some(c) = verdict.counterexample() else {
                let why = if verdict.is_verified() {
                    "is verified"
                } else {
                    "holds vacuously"
                };
                return Err(fail(Error::new(
                    ErrorKind::Tree,
                    format!("the tree ({origin}) {why}: there is no counterexample to draw"),
                )));
            };
            render::world(&spec, Some(&render::Overlay::lasso(c)))
        }
    }
    .map_err(fail)?;
    drop(progress);
    match out {
        Some(file) => {
            write_file(file, &svg, force, path)?;
            Ok(String::new())
        }
        None => Ok(svg),
    }
}

/// `bt-synth check SPEC`: synthesize (or read `--tree`), verify under the declared,
/// derived and `--assume` assumptions, and print the verdict and the product size.
/// A counterexample or a vacuity is a [`Failure`] with code 3 whose `stdout` holds the
/// report.
pub fn check(path: &Path, opts: &CheckOptions, json: bool) -> Outcome {
    let spec = load(path, json)?;
    let fail = |e: Error| Failure::from_error(e, json);
    let progress = Progress::start(&format!("checking {}", path.display()), !json);
    let (tree, assumptions, derived, origin) = checked_tree(&spec, opts, json)?;
    let verdict = verify(&spec, &tree, &assumptions).map_err(fail)?;
    drop(progress);
    let texts: Vec<String> = assumptions
        .iter()
        .map(|a| assumption_text(a, &spec.symbols))
        .collect();
    let out = if json {
        let out = json!({
            "ok": verdict.is_verified(),
            "tree": origin,
            "assumptions": texts,
            "derived_assumptions": derived,
            "verdict": verdict,
        });
        json_text(out)
    } else {
        check_text(&spec, &verdict, &origin, &texts)
    };
    if verdict.is_verified() {
        return Ok(out);
    }
    let mut error = unverified_error(&verdict, &format!("the tree ({origin})"));
    // The report on standard output already shows the run.
    error.notes.clear();
    Err(Failure {
        error: Box::new(error),
        code: 3,
        stdout: Some(out),
    })
}

/// One assumption formula given on the command line or in a tree file.
fn parse_formula(text: &str, spec: &Spec) -> Result<Vec<AssumptionPart>, Error> {
    parse_assumptions(text, &spec.symbols)
        .map(|cs| cs.into_iter().map(|c| c.kind).collect())
        .map_err(|e| {
            let err = Error::new(e.kind, format!("in the assumption `{text}`: {}", e.message));
            match e.help {
                Some(h) => err.with_help(h),
                None => err,
            }
        })
}

/// The tree in `file` and the assumptions it carries: the output of `bt-synth synth
/// --format json` (an object with `tree` and `derived_assumptions`), or a bare tree.
/// Validated against the spec's world.
pub fn read_tree(file: &Path, spec: &Spec) -> Result<(Tree, Vec<AssumptionPart>), Error> {
    let name = display_name(file);
    let cap = max_tree_bytes(spec.world.num_states());
    let bytes = read_capped(file, &name, "tree", cap)?;
    let text = String::from_utf8(bytes).map_err(|e| {
        Error::new(
            ErrorKind::Tree,
            format!("`{name}` is not UTF-8 text: {}", e.utf8_error()),
        )
    })?;
    parse_tree(&text, &name, spec)
}

/// The tree in `text` (the contents of the file named `name`), as [`read_tree`] reads it.
pub fn parse_tree(
    text: &str,
    name: &str,
    spec: &Spec,
) -> Result<(Tree, Vec<AssumptionPart>), Error> {
    let bad = |e: serde_json::Error| {
        Error::new(
            ErrorKind::Tree,
            format!("`{name}` is not a tree in JSON: {e}"),
        )
        .with_help("give the output of `bt-synth synth --format json`, or its `tree` field")
    };
    // Read without a `Value` of the tree: a large world's tables are millions of entries.
    let doc = json::TreeDocument::parse(text).map_err(bad)?;
    match &doc.schema {
        None => {}
        Some(v) if v.as_u64() == Some(u64::from(json::SCHEMA)) => {}
        Some(v) => {
            return Err(Error::new(
                ErrorKind::Tree,
                format!(
                    "`{name}` has schema {v}; this bt-synth reads schema {}",
                    json::SCHEMA
                ),
            ))
        }
    }
    let mut derived = Vec::new();
    match doc.derived {
        None | Some(serde_json::Value::Null) => {}
        Some(serde_json::Value::Array(list)) => {
            for d in list {
                let Some(f) = d.get("formula").and_then(|f| f.as_str()) else {
                    return Err(Error::new(
                        ErrorKind::Tree,
                        format!("`{name}`: each derived assumption needs a \"formula\" string"),
                    ));
                };
                derived.extend(parse_formula(f, spec)?);
            }
        }
        Some(_) => {
            return Err(Error::new(
                ErrorKind::Tree,
                format!("`{name}`: \"derived_assumptions\" must be a list"),
            ))
        }
    }
    let Some(tree) = doc.tree else {
        return Err(Error::new(
            ErrorKind::Tree,
            format!("`{name}` holds no tree"),
        ));
    };
    tree.validate(&spec.world, &spec.symbols)
        .map_err(|e| Error::new(ErrorKind::Tree, format!("`{name}`: {}", e.message)))?;
    Ok((tree, derived))
}

/// The text report of `bt-synth check`.
fn check_text(spec: &Spec, verdict: &Verdict, origin: &str, assumptions: &[String]) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "tree: {origin}");
    let _ = writeln!(s, "task: {}", task_text(spec));
    let _ = writeln!(
        s,
        "assumptions: {}",
        if assumptions.is_empty() {
            "true".to_string()
        } else {
            assumptions.join(" & ")
        }
    );
    match verdict {
        Verdict::Verified { .. } => {
            let _ = writeln!(
                s,
                "verdict: verified: every run that keeps the assumptions satisfies the task"
            );
        }
        Verdict::Counterexample {
            counterexample: c, ..
        } => {
            let _ = writeln!(
                s,
                "verdict: counterexample: `{}` ({}, {}) is violated: {}",
                c.conjunct, c.part, c.shape, c.reason
            );
            if !c.also_violated.is_empty() {
                let also: Vec<String> = c.also_violated.iter().map(|t| format!("`{t}`")).collect();
                let _ = writeln!(s, "also violated: {}", also.join(", "));
            }
            if !c.complete {
                let _ = writeln!(
                    s,
                    "note: from the violation on, no run keeps the assumptions forever; the prefix alone breaks the task"
                );
            }
            let _ = writeln!(s, "trace:");
            write_steps(&mut s, &c.prefix, c.violation_step, 0);
            if !c.cycle.is_empty() {
                let _ = writeln!(s, "  -- cycle, repeated forever:");
                write_steps(&mut s, &c.cycle, c.violation_step, c.prefix.len());
            }
            let prefix: Vec<u32> = c.prefix.iter().map(|x| x.state_index).collect();
            let cycle: Vec<u32> = c.cycle.iter().map(|x| x.state_index).collect();
            let all: Vec<&Step> = c.prefix.iter().chain(&c.cycle).collect();
            let mark = c
                .violation_step
                .and_then(|i| all.get(i))
                .map(|x| x.state_index);
            let map = draw_path(spec, &prefix, &cycle, mark);
            if !map.is_empty() {
                let _ = writeln!(s, "map (* prefix, o cycle, X violation):");
                s.push_str(&map);
            }
        }
        Verdict::Vacuous { vacuity: v, .. } => {
            let _ = writeln!(s, "verdict: vacuous: {}", v.reason);
            if !v.path.is_empty() {
                let _ = writeln!(s, "path:");
                write_steps(&mut s, &v.path, Some(v.path.len() - 1), 0);
                let path: Vec<u32> = v.path.iter().map(|x| x.state_index).collect();
                let map = draw_path(spec, &path, &[], path.last().copied());
                if !map.is_empty() {
                    let _ = writeln!(s, "map (* path, X where it shows):");
                    s.push_str(&map);
                }
            }
        }
    }
    let st = verdict.stats();
    let _ = writeln!(
        s,
        "product: {} states, {} edges ({} initial, {} tree memories, {} environment valuations, {} monitor bits, {} fair components), checked in {:.3} ms",
        st.product_states,
        st.product_edges,
        st.initial_states,
        st.tree_memories,
        st.env_valuations,
        st.monitor_bits,
        st.fair_components,
        st.micros as f64 / 1000.0
    );
    s
}

fn task_text(spec: &Spec) -> String {
    spec.task
        .iter()
        .map(|c| c.text.as_str())
        .collect::<Vec<_>>()
        .join(" & ")
}

fn write_steps(s: &mut String, steps: &[Step], mark: Option<usize>, first: usize) {
    for (i, x) in steps.iter().enumerate() {
        let here = mark == Some(first + i);
        let _ = writeln!(
            s,
            "  {} t={:<4} {:<10} labels {{{}}} env {{{}}} flags {{{}}} -> {}",
            if here { "!" } else { " " },
            x.tick,
            x.state,
            x.labels.join(","),
            x.env.join(","),
            x.flags.join(","),
            x.action
        );
    }
}

/// The grid with a run drawn on it (see [`bt_synth::world::draw_path`]).
pub fn draw_path(spec: &Spec, prefix: &[u32], cycle: &[u32], mark: Option<u32>) -> String {
    bt_synth::world::draw_path(&spec.world, prefix, cycle, mark)
}
