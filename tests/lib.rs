//! Shared helpers for the integration tests (loading examples, synthesizing, running
//! closed loops, random specs in [`gen`]), and the modules that `build.rs` generates
//! with the build-script API (the paper's examples and random specs), for the
//! differential test of generated code against the interpreter, and modules generated
//! from random tree IR (shapes synthesis never makes: fallbacks with memory, empty
//! nodes, cleared flags, regions).
#![forbid(unsafe_code)]
#![warn(missing_docs)]

use bt_synth::tree::Machine;
use bt_synth::Spec;
use bt_synth::Tree;
use bt_synth_runtime::Status;

/// One tick of a run: the state ticked in, the root's status, the action's index.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Step {
    /// The state's index.
    pub state: u32,
    /// What the tree returned.
    pub status: Status,
    /// The action's index.
    pub action: u8,
}

/// A run, one [`Step`] per tick.
pub type Trace = Vec<Step>;

/// A run through `Tree::tick_traced`: each tick's step and its node reports.
pub type TracedRun = Vec<(Step, Vec<TraceEvent>)>;

/// A generated module: its name, its spec file, and a function running its `Tree` over
/// a sequence of environment bit sets from the start state, moving by its `tau`.
pub struct Case {
    /// The module's name.
    pub module: &'static str,
    /// The spec it was generated from (absolute).
    pub spec: &'static str,
    /// For a tree built at random rather than synthesized, its IR as JSON (absolute).
    pub tree: Option<&'static str>,
    /// Runs the generated tree.
    pub run: fn(&[u64]) -> Trace,
    /// Runs it with `tick_traced`: each tick's step and node reports.
    pub traced: fn(&[u64]) -> TracedRun,
}

/// A runner for generated module `$m` (any module `synthesize!` or the builder made).
#[macro_export]
macro_rules! runner {
    ($m:ident) => {
        |envs: &[u64]| -> $crate::Trace {
            let mut tree = $m::Tree::new();
            let mut state = $m::State::INITIAL;
            let mut out = ::std::vec::Vec::with_capacity(envs.len());
            for &bits in envs {
                // Truncation is the point: `Env::from_bits` takes the smallest integer.
                let env = $m::Env::from_bits(bits as _);
                let (status, action) = tree.tick(state, &env);
                out.push($crate::Step {
                    state: state.index() as u32,
                    status,
                    action: action.index() as u8,
                });
                state = $m::tau(state, action);
            }
            out
        }
    };
}

/// A runner for generated module `$m` that ticks with `Tree::tick_traced` (the runtime's
/// `trace` feature) and keeps each tick's reports.
#[macro_export]
macro_rules! traced_runner {
    ($m:ident) => {
        |envs: &[u64]| -> $crate::TracedRun {
            let mut tree = $m::Tree::new();
            let mut state = $m::State::INITIAL;
            let mut out = ::std::vec::Vec::with_capacity(envs.len());
            for &bits in envs {
                let env = $m::Env::from_bits(bits as _);
                let mut events = ::std::vec::Vec::new();
                let (status, action) = tree.tick_traced(state, &env, &mut |node, status| {
                    events.push($crate::TraceEvent { node, status })
                });
                let step = $crate::Step {
                    state: state.index() as u32,
                    status,
                    action: action.index() as u8,
                };
                out.push((step, events));
                state = $m::tau(state, action);
            }
            out
        }
    };
}

/// Checks one tick's trace against `tree` and the runtime's node semantics: the reports
/// are the nodes a tick visits, in post-order, each control node's status what
/// `try_tick_children` makes of its children's reported statuses (with memory `slots`,
/// one per node, kept across ticks). A leaf's own status is taken from its report.
/// Returns the root's status.
pub fn replay_trace(
    tree: &Tree,
    slots: &mut [u16],
    events: &[TraceEvent],
) -> Result<Status, String> {
    use bt_synth::tree::Node;
    use bt_synth_runtime::{try_tick_children, Control};
    fn visit(
        tree: &Tree,
        id: u16,
        slots: &mut [u16],
        events: &[TraceEvent],
        next: &mut usize,
    ) -> Result<Status, String> {
        let (control, children, memory) = match &tree.nodes[id as usize] {
            Node::Sequence {
                children, memory, ..
            } => (Some(Control::Sequence), &children[..], *memory),
            Node::Fallback {
                children, memory, ..
            } => (Some(Control::Fallback), &children[..], *memory),
            _ => (None, &[][..], false),
        };
        let status = match control {
            Some(control) => {
                let mut slot = slots[id as usize];
                let status =
                    try_tick_children(control, memory.then_some(&mut slot), children.len(), |i| {
                        visit(tree, children[i], slots, events, next)
                    })?;
                slots[id as usize] = slot;
                status
            }
            None => events.get(*next).ok_or("the trace ends early")?.status,
        };
        match events.get(*next) {
            Some(e) if e.node == id && e.status == status => {
                *next += 1;
                Ok(status)
            }
            other => Err(format!(
                "report {next}: expected node {id} returning {status:?}, got {other:?}"
            )),
        }
    }
    let mut next = 0;
    let status = visit(tree, tree.root, slots, events, &mut next)?;
    if next != events.len() {
        return Err(format!("{} reports after the root's", events.len() - next));
    }
    Ok(status)
}

pub use bt_synth_runtime::TraceEvent;

/// The modules `build.rs` generated, and [`generated::CASES`] listing them.
pub mod generated {
    include!(concat!(env!("OUT_DIR"), "/generated.rs"));
}

/// `n` environment bit sets from a SplitMix64 stream seeded with `seed`, each with only
/// the low `props` bits possibly set.
pub fn env_inputs(seed: u64, n: usize, props: usize) -> Vec<u64> {
    let mut x = seed;
    let mask = if props >= 64 {
        u64::MAX
    } else {
        (1 << props) - 1
    };
    (0..n)
        .map(|_| {
            x = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = x;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            (z ^ (z >> 31)) & mask
        })
        .collect()
}

/// The same run through the interpreter ([`Machine`], which ticks `bt-synth-runtime`'s data
/// interpreter): the reference semantics.
pub fn machine_trace(spec: &Spec, tree: &Tree, envs: &[u64]) -> Trace {
    let machine = Machine::new(tree);
    let mut memory = machine.initial_memory();
    let world = &spec.world;
    let mut state = world.initial();
    envs.iter()
        .map(|&env| {
            let (out, next) = machine.step(world, &mut memory, state, env);
            let step = Step {
                state,
                status: out.status,
                action: out.action,
            };
            state = next;
            step
        })
        .collect()
}

/// The first tick where two runs differ, with both steps, if any.
pub fn first_difference(a: &Trace, b: &Trace) -> Option<(usize, Option<Step>, Option<Step>)> {
    (0..a.len().max(b.len()))
        .find(|&i| a.get(i) != b.get(i))
        .map(|i| (i, a.get(i).copied(), b.get(i).copied()))
}

// Helpers for the closed-loop tests: loading examples, synthesizing, simulating.

#[path = "gen.rs"]
pub mod gen;

pub mod tools;

/// The `bt-synth` command's subcommands as functions returning their output: the
/// binary's own module (`bt-synth/src/bin/bt-synth/cli.rs`), compiled here too so the
/// tests can run a subcommand without a process.
#[path = "../bt-synth/src/bin/bt-synth/cli.rs"]
pub mod cli;
// The command's progress line, which `cli` starts (never shown here: it is off unless
// the binary's `main` enables it).
#[allow(dead_code)]
#[path = "../bt-synth/src/bin/bt-synth/progress.rs"]
mod progress;

use std::path::Path as StdPath;

use bt_synth::simulate::{self, simulate, Strategy};
use bt_synth::Source;
use bt_synth::{synthesize, Synthesis};

/// Load `examples/specs/NAME.toml`.
pub fn example(name: &str) -> Spec {
    let path = StdPath::new(bt_examples::SPEC_DIR).join(format!("{name}.toml"));
    Spec::load(&path).unwrap_or_else(|e| panic!("{name} loads: {e}"))
}

/// Parse an inline spec.
pub fn inline(name: &str, text: &str) -> Spec {
    Spec::parse(Source::new(name, text)).unwrap_or_else(|e| panic!("{name} loads: {e}"))
}

/// Synthesize `spec`, panicking with the explanation when there is no solution.
pub fn solve(spec: &Spec) -> Synthesis {
    synthesize(spec).unwrap_or_else(|e| panic!("synthesis fails: {e}"))
}

/// Run the tree for `steps` ticks against `strategy` keeping all assumptions.
pub fn run(
    spec: &Spec,
    syn: &Synthesis,
    strategy: Strategy,
    steps: usize,
    seed: u64,
) -> Vec<simulate::Step> {
    let assumptions = bt_synth::verify::assumptions_of(spec, syn);
    simulate(spec, &syn.tree, &assumptions, strategy, steps, seed)
}

/// Whether state `s` of `spec` has agent proposition `prop`.
pub fn has(spec: &Spec, s: u32, prop: &str) -> bool {
    let i = spec
        .symbols
        .agent
        .iter()
        .position(|p| p == prop)
        .unwrap_or_else(|| panic!("no proposition {prop}"));
    spec.world.label(s) >> i & 1 == 1
}

/// The grid cell index of (row, col) in a grid spec.
pub fn cell(spec: &Spec, row: usize, col: usize) -> u32 {
    match spec.world.layout() {
        bt_synth::world::Layout::Grid { cols, .. } => (row * cols + col) as u32,
        _ => panic!("not a grid"),
    }
}

/// Every strategy, for tests that must hold against all of them.
pub const STRATEGIES: [Strategy; 3] = [
    Strategy::Random,
    Strategy::Adversarial,
    Strategy::Cooperative,
];

/// A memoryless tree: one move whose single slot, always enabled, takes `entries[s]` in
/// state `s` (an empty entry means the move fails there and the agent stays).
pub fn memoryless_tree(entries: Vec<bt_synth::tree::Entry>) -> Tree {
    use bt_synth::tree::{Action, Condition, MoveTable, Node};
    let states = entries.len();
    Tree {
        nodes: vec![
            Node::Condition(Condition::Guard { mov: 0, rank: 0 }),
            Node::Action(Action::Step { mov: 0, rank: 0 }),
            Node::Sequence {
                children: vec![0, 1],
                memory: false,
                label: "guarded action".into(),
            },
            Node::Fallback {
                children: vec![2],
                memory: false,
                label: "Move".into(),
            },
        ],
        root: 3,
        flags: Vec::new(),
        moves: vec![MoveTable {
            name: "Move".into(),
            ranks: 1,
            entries,
            value: vec![0; states],
        }],
        regions: Vec::new(),
        guards: vec![bt_synth::ltl::BoolExpr::Const(true)],
    }
}
