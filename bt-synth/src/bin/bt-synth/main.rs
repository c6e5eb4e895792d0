//! The `bt-synth` command: parse, synthesize, verify, simulate and export behavior trees
//! from specs.
#![forbid(unsafe_code)]
#![warn(missing_docs)]

use std::io::{self, IsTerminal, Write};
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};

mod cli;
mod progress;

/// Synthesize correct-by-construction behavior trees from LTL specs.
#[derive(Parser)]
#[command(name = "bt-synth", version, about)]
struct Cli {
    /// No progress line on standard error (one shows on a terminal for work that takes
    /// over a second).
    #[arg(long, short, global = true)]
    quiet: bool,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Load a spec and print the world's size, the propositions and each conjunct's part.
    Parse {
        /// The spec file (TOML).
        spec: PathBuf,
        /// Output format.
        #[arg(long, value_enum, default_value_t = Format::Text)]
        format: Format,
    },
    /// Synthesize the tree and the derived environment assumptions.
    Synth {
        /// The spec file (TOML).
        spec: PathBuf,
        /// Override the spec's mode.
        #[arg(long, value_enum)]
        mode: Option<Mode>,
        /// Output format.
        #[arg(long, value_enum, default_value_t = Format::Text)]
        format: Format,
    },
    /// Synthesize (or read a tree), then verify the closed loop exhaustively: exit 0
    /// verified, 3 counterexample or vacuous, 1 no solution, 2 bad input.
    Check {
        /// The spec file (TOML).
        spec: PathBuf,
        /// Verify this tree instead of synthesizing one: the JSON of `synth --format
        /// json` (its derived assumptions are used), or a bare tree.
        #[arg(long)]
        tree: Option<PathBuf>,
        /// A further assumption to verify under (repeatable).
        #[arg(long)]
        assume: Vec<String>,
        /// Output format.
        #[arg(long, value_enum, default_value_t = Format::Text)]
        format: Format,
    },
    /// Synthesize, then run the tree in its world against a simulated environment that
    /// keeps the declared and derived assumptions.
    Simulate {
        /// The spec file (TOML).
        spec: PathBuf,
        /// Number of ticks.
        #[arg(long, default_value_t = 100)]
        steps: usize,
        /// How the environment behaves.
        #[arg(long, value_enum, default_value_t = Env::Random)]
        env: Env,
        /// Seed of the environment's choices.
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// Draw one map of the whole run at the end: the cells visited and the last one
        /// (grid worlds).
        #[arg(long)]
        map: bool,
        /// Redraw the map at every tick (grid worlds), before that tick's line.
        #[arg(long)]
        map_every_tick: bool,
        /// Output format.
        #[arg(long, value_enum, default_value_t = Format::Text)]
        format: Format,
    },
    /// Synthesize, then write the result for another tool.
    Export {
        /// The spec file (TOML).
        spec: PathBuf,
        /// What to write: `promela`, the closed loop with its LTL claim, for SPIN;
        /// `btcpp`, BehaviorTree.CPP v4 XML (Groot2 opens it) and its sidecar JSON;
        /// `dot`, the tree for Graphviz (py_trees' conventions).
        #[arg(long, value_enum)]
        format: ExportFormat,
        /// Write to this file instead of standard output (never the spec; an existing
        /// file only with `--force`).
        #[arg(short, long)]
        output: Option<PathBuf>,
        /// `btcpp`: write the sidecar JSON here (default: beside `-o FILE`, as
        /// `FILE`'s stem + `.sidecar.json`).
        #[arg(long)]
        sidecar: Option<PathBuf>,
        /// `btcpp`: also write each leaf's parameters as input ports (for C++ leaves
        /// that declare them).
        #[arg(long)]
        ports: bool,
        /// Replace existing output files (or symbolic links, not their targets).
        #[arg(long)]
        force: bool,
    },
    /// Draw an SVG picture: the world, a simulated run over it (time order, environment
    /// ticks marked), the counterexample `check` finds, or the tree.
    Render {
        /// The spec file (TOML).
        spec: PathBuf,
        /// What to draw.
        #[arg(long, value_enum, default_value_t = RenderWhat::Run)]
        what: RenderWhat,
        /// `run`: number of ticks.
        #[arg(long, default_value_t = 60)]
        steps: usize,
        /// `run`: how the environment behaves.
        #[arg(long, value_enum, default_value_t = Env::Random)]
        env: Env,
        /// `run`: seed of the environment's choices.
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// `counterexample`: check this tree (JSON, as for `check --tree`).
        #[arg(long)]
        tree: Option<PathBuf>,
        /// `counterexample`: a further assumption (repeatable).
        #[arg(long)]
        assume: Vec<String>,
        /// Write to this file instead of standard output (never the spec; an existing
        /// file only with `--force`).
        #[arg(short, long)]
        output: Option<PathBuf>,
        /// Replace an existing output file (or a symbolic link, not its target).
        #[arg(long)]
        force: bool,
    },
    /// Synthesize and print the generated Rust module (what `synthesize!` expands to).
    Codegen {
        /// The spec file (TOML).
        spec: PathBuf,
        /// The module's name (default: the spec file's stem).
        #[arg(long)]
        module: Option<String>,
    },
}

#[derive(Clone, Copy, ValueEnum)]
enum Format {
    Text,
    Json,
}

#[derive(Clone, Copy, ValueEnum)]
enum ExportFormat {
    Promela,
    Btcpp,
    Dot,
}

#[derive(Clone, Copy, ValueEnum)]
enum RenderWhat {
    World,
    Run,
    Counterexample,
    Tree,
}

#[derive(Clone, Copy, ValueEnum)]
enum Mode {
    Derive,
    Strict,
}

#[derive(Clone, Copy, ValueEnum)]
enum Env {
    Random,
    Adversarial,
    Cooperative,
}

fn strategy(env: Env) -> bt_synth::simulate::Strategy {
    match env {
        Env::Random => bt_synth::simulate::Strategy::Random,
        Env::Adversarial => bt_synth::simulate::Strategy::Adversarial,
        Env::Cooperative => bt_synth::simulate::Strategy::Cooperative,
    }
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            // `--help` and `--version` are "errors" printed to stdout; a closed pipe there
            // is not worth a panic either.
            let _ = e.print();
            return ExitCode::from(if e.use_stderr() { 2 } else { 0 });
        }
    };
    progress::enable(!cli.quiet && std::io::stderr().is_terminal());
    let outcome = match cli.command {
        Command::Parse { spec, format } => cli::parse(&spec, matches!(format, Format::Json)),
        Command::Synth { spec, mode, format } => cli::synth(
            &spec,
            mode.map(|m| match m {
                Mode::Derive => bt_synth::Mode::Derive,
                Mode::Strict => bt_synth::Mode::Strict,
            }),
            matches!(format, Format::Json),
        ),
        Command::Check {
            spec,
            tree,
            assume,
            format,
        } => cli::check(
            &spec,
            &cli::CheckOptions { tree, assume },
            matches!(format, Format::Json),
        ),
        Command::Simulate {
            spec,
            steps,
            env,
            seed,
            map,
            map_every_tick,
            format,
        } => cli::simulate_to(
            &spec,
            cli::SimulateOptions {
                steps,
                strategy: strategy(env),
                seed,
                map,
                map_every_tick,
            },
            matches!(format, Format::Json),
            &mut std::io::BufWriter::new(std::io::stdout().lock()),
        )
        .map(|()| String::new()),
        Command::Export {
            spec,
            format,
            output,
            sidecar,
            ports,
            force,
        } => cli::export(
            &spec,
            match format {
                ExportFormat::Promela => cli::ExportFormat::Promela,
                ExportFormat::Btcpp => cli::ExportFormat::Btcpp,
                ExportFormat::Dot => cli::ExportFormat::Dot,
            },
            output.as_deref(),
            &cli::ExportOptions {
                sidecar,
                ports,
                force,
            },
        ),
        Command::Render {
            spec,
            what,
            steps,
            env,
            seed,
            tree,
            assume,
            output,
            force,
        } => cli::render(
            &spec,
            &cli::RenderOptions {
                what: match what {
                    RenderWhat::World => cli::RenderWhat::World,
                    RenderWhat::Run => cli::RenderWhat::Run,
                    RenderWhat::Counterexample => cli::RenderWhat::Counterexample,
                    RenderWhat::Tree => cli::RenderWhat::Tree,
                },
                run: cli::SimulateOptions {
                    steps,
                    strategy: strategy(env),
                    seed,
                    map: false,
                    map_every_tick: false,
                },
                check: cli::CheckOptions { tree, assume },
            },
            output.as_deref(),
            force,
        ),
        Command::Codegen { spec, module } => cli::codegen(&spec, module.as_deref()),
    };
    let (stdout, stderr, code) = match outcome {
        Ok(text) => (text, None, 0),
        Err(failure) => (
            failure.stdout.unwrap_or_default(),
            Some(format!("error: {}\n", failure.error)),
            failure.code,
        ),
    };
    let code = match emit(&mut io::stdout().lock(), &stdout) {
        Ok(()) => code,
        // The reader went away (`bt-synth synth x.toml | head -1`): nothing more to say to
        // it, and nothing went wrong on our side.
        Err(e) if e.kind() == io::ErrorKind::BrokenPipe => code,
        Err(e) => {
            let _ = writeln!(io::stderr(), "error: cannot write to standard output: {e}");
            if code == 0 {
                2
            } else {
                code
            }
        }
    };
    if let Some(message) = stderr {
        // Best effort: with standard error closed too there is no one left to tell.
        let _ = io::stderr().lock().write_all(message.as_bytes());
    }
    ExitCode::from(code)
}

/// Write all of `text` and flush, returning the first I/O error instead of panicking
/// as `print!` does.
fn emit(out: &mut impl Write, text: &str) -> io::Result<()> {
    out.write_all(text.as_bytes())?;
    out.flush()
}
