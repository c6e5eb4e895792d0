//! The `bt-synth` command's subcommands as functions returning their output, so tests
//! can run them without a process.

use std::fmt::Write;
use std::path::Path;

use serde_json::json;

use crate::error::{Error, ErrorKind};
use crate::ltl::AssumptionPart;
use crate::simulate::{simulate as run, Strategy};
use crate::spec::{Mode, Spec};
use crate::synth::{synthesize, Synthesis};
use crate::world::Layout;

/// A failed command: the error, the exit code, and anything for standard output.
pub struct Failure {
    /// The error.
    pub error: Error,
    /// 1 no solution, 2 bad input, 3 counterexample.
    pub code: u8,
    /// Output to print before the error (JSON mode prints the error there too).
    pub stdout: Option<String>,
}

impl Failure {
    fn from_error(error: Error, json: bool) -> Failure {
        let code = match error.kind {
            ErrorKind::Unsatisfiable => 1,
            _ => 2,
        };
        let stdout = json.then(|| {
            format!(
                "{}\n",
                serde_json::to_string_pretty(&json!({ "ok": false, "error": error }))
                    .unwrap_or_default()
            )
        });
        Failure {
            error,
            code,
            stdout,
        }
    }
}

type Outcome = Result<String, Failure>;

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
        return Ok(format!(
            "{}\n",
            serde_json::to_string_pretty(&out).unwrap_or_default()
        ));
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
    let syn = synthesize(&spec).map_err(|e| Failure::from_error(e, json))?;
    Ok((spec, syn))
}

/// `bt-synth synth SPEC`.
pub fn synth(path: &Path, mode: Option<Mode>, json: bool) -> Outcome {
    let (spec, syn) = synthesized(path, mode, json)?;
    if json {
        let out = json!({
            "ok": true,
            "tree": syn.tree,
            "derived_assumptions": syn.derived,
            "alternatives": syn.alternatives,
            "stats": syn.stats,
        });
        return Ok(format!(
            "{}\n",
            serde_json::to_string_pretty(&out).unwrap_or_default()
        ));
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

/// `bt-synth codegen SPEC`: the module `synthesize!` would generate, formatted. The
/// path is relative to the current directory, and named as given.
pub fn codegen(path: &Path, module: Option<&str>) -> Outcome {
    use crate::codegen::{self, Options, SpecInput};
    let written = path.display().to_string();
    let module = module.map_or_else(
        || codegen::snake_name(&path.file_stem().unwrap_or_default().to_string_lossy()),
        str::to_string,
    );
    let input = SpecInput::File {
        path: path.to_path_buf(),
        display: written,
    };
    codegen::generate_module(&input, &Options::new(module))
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
    /// Redraw the map each tick.
    pub map: bool,
}

/// All assumptions a run must keep: the declared ones and the derived ones.
pub fn all_assumptions(spec: &Spec, syn: &Synthesis) -> Vec<AssumptionPart> {
    spec.assumptions
        .iter()
        .map(|a| a.kind.clone())
        .chain(syn.derived.iter().map(|d| d.kind.clone()))
        .collect()
}

/// `bt-synth simulate SPEC`.
pub fn simulate(path: &Path, opts: SimulateOptions, json: bool) -> Outcome {
    let (spec, syn) = synthesized(path, None, json)?;
    let trace = run(
        &spec,
        &syn.tree,
        &all_assumptions(&spec, &syn),
        opts.strategy,
        opts.steps,
        opts.seed,
    );
    if json {
        let out = json!({ "ok": true, "derived_assumptions": syn.derived, "trace": trace });
        return Ok(format!(
            "{}\n",
            serde_json::to_string_pretty(&out).unwrap_or_default()
        ));
    }
    let mut s = String::new();
    let _ = writeln!(s, "derived assumptions: {}", syn.derived_formula());
    for step in &trace {
        if opts.map {
            s.push_str(&draw(&spec, step.state));
        }
        let labels: Vec<&str> = (0..spec.symbols.agent.len())
            .filter(|&i| spec.world.label(step.state) >> i & 1 == 1)
            .map(|i| spec.symbols.agent[i].as_str())
            .collect();
        let _ = writeln!(
            s,
            "t={:<4} state {:<8} labels {{{}}} env {{{}}} action {:<6} {}",
            step.tick,
            step.state_name,
            labels.join(","),
            step.env_true.join(","),
            step.action,
            step.status
        );
    }
    Ok(s)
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
