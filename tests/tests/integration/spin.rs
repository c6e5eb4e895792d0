//! The SPIN cross-check: each paper example's closed loop, exported
//! as Promela, is model-checked by SPIN (`spin -a`, `gcc`, `./pan -a`), and SPIN's
//! verdict must be the one expected: no error on the synthesized trees, a violation of
//! the named conjuncts on deliberately broken trees and on trees checked without an
//! assumption they need. Each expectation says why it holds, independently of SPIN and
//! of the verifier.
//!
//! Needs `spin` and `gcc`: without them (and `CI` unset) the tests are listed as
//! ignored (`bt_tests::tools`). Run with `--nocapture` to see each pan run's figures.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::Instant;

use bt_synth::export::promela;
use bt_synth::ltl::{AssumptionPart, BoolExpr};
use bt_synth::synthesize;
use bt_synth::tree::{Action, Entry, Machine, MoveTable, Node};
use bt_synth::Tree;
use bt_synth::{Source, Spec};
use bt_tests::tools::Tool;

/// Depth limit of pan's search: far beyond the examples' depths (under 300), and
/// checked: pan's "max search depth too small" fails the test.
const PAN_DEPTH: &str = "-m200000";
/// Hash table of 2^20 slots: the examples store under 10,000 states.
const PAN_HASH: &str = "-w20";
/// Statements of a random simulation (`spin -u`): the simulator counts every
/// statement inside a `d_step`, so this is some hundreds of ticks.
const SIM_STEPS: &str = "-u200000";
/// Cases checked at once (the CI machine has 2 cores).
const WORKERS: usize = 2;

/// What SPIN must say about a case.
enum Expect {
    /// `spec` holds: `errors: 0`.
    Holds,
    /// `spec` fails, and so does the claim of each of these task conjuncts (by text).
    Violates(&'static [&'static str]),
}

struct Case {
    name: &'static str,
    spec: Spec,
    tree: Tree,
    assumptions: Vec<AssumptionPart>,
    expect: Expect,
}

/// What one pan run reported.
#[derive(Debug)]
struct Pan {
    errors: u64,
    stored: u64,
    transitions: u64,
    depth: u64,
    secs: f64,
}

#[test]
#[cfg_attr(
    bt_no_spin,
    ignore = "needs spin and gcc (apt-get install spin gcc; .ci/run does)"
)]
fn spin_agrees_on_the_paper_examples() {
    Tool::Spin.require();
    let cases = cases();
    let next = AtomicUsize::new(0);
    let results = Mutex::new(Vec::new());
    let started = Instant::now();
    std::thread::scope(|scope| {
        for _ in 0..WORKERS {
            scope.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                let Some(case) = cases.get(i) else { break };
                let outcome = std::panic::catch_unwind(|| check(case)).map_err(|e| panic_text(&*e));
                results.lock().unwrap().push((i, outcome));
            });
        }
    });
    let mut results = results.into_inner().unwrap();
    results.sort_by_key(|(i, _)| *i);
    let mut failures = Vec::new();
    for (i, outcome) in results {
        match outcome {
            Ok(report) => println!("{report}"),
            Err(e) => failures.push(format!("{}: {e}", cases[i].name)),
        }
    }
    println!(
        "SPIN cross-check: {} cases in {:.1} s",
        cases.len(),
        started.elapsed().as_secs_f64()
    );
    assert!(failures.is_empty(), "\n{}", failures.join("\n\n"));
}

/// The synthesized trees of the three paper examples (3 also in its two variants
/// with a declared assumption), and broken ones.
fn cases() -> Vec<Case> {
    let mut cases = Vec::new();
    for (name, file) in [
        ("example-1", "paper-example-1.toml"),
        ("example-2", "paper-example-2.toml"),
        ("example-3", "paper-example-3.toml"),
        ("example-3-left", "paper-example-3-left.toml"),
        ("example-3-right", "paper-example-3-right.toml"),
    ] {
        let (spec, tree, assumptions) = synthesized(file);
        cases.push(Case {
            name,
            spec,
            tree,
            assumptions,
            expect: Expect::Holds,
        });
    }

    // BT4 without memory restarts at `GF C` every tick: once in C it steps toward E,
    // which leaves C, so the next tick walks back into C. The agent oscillates at C's
    // door and never reaches E (nor F), whatever the environment does.
    let (spec, mut tree, assumptions) = synthesized("paper-example-1.toml");
    let bt4 = tree
        .nodes
        .iter_mut()
        .find_map(|n| match n {
            Node::Sequence { memory, label, .. } if label.starts_with("BT4") => Some(memory),
            _ => None,
        })
        .expect("example 1 has a BT4 sequence");
    assert!(*bt4, "example 1's BT4 has memory");
    *bt4 = false;
    cases.push(Case {
        name: "example-1 BT4 reactive",
        spec,
        tree,
        assumptions,
        expect: Expect::Violates(&["GF E", "GF F"]),
    });

    // The alarm is free to rise while the agent stands in B or C once the race
    // assumptions (the derived `G(!alarm & !B -> X(B -> !alarm))` and its C twin) are gone:
    // the agent must enter B (F B) and C (GF C) and takes at least one tick to leave.
    let (spec, tree, mut assumptions) = synthesized("paper-example-1.toml");
    let before = assumptions.len();
    assumptions.retain(|a| !matches!(a, AssumptionPart::Transition { .. }));
    assert_eq!(
        before - assumptions.len(),
        2,
        "example 1 derives two race assumptions"
    );
    cases.push(Case {
        name: "example-1 without the race assumptions",
        spec,
        tree,
        assumptions,
        expect: Expect::Violates(&["G(alarm -> !B)", "G(alarm -> !C)"]),
    });

    // Without `GF !alarm` the alarm may hold forever from tick 0; the tree then never
    // enters B (it enters only while the alarm is off, as `G(alarm -> !B)` needs).
    let (spec, tree, mut assumptions) = synthesized("paper-example-1.toml");
    assumptions.retain(|a| !matches!(a, AssumptionPart::Recurrent { .. }));
    cases.push(Case {
        name: "example-1 without GF !alarm",
        spec,
        tree,
        assumptions,
        expect: Expect::Violates(&["F B"]),
    });

    // `Move to p1`'s first slot replaced, in every state, by a move into an obstacle
    // where there is one: from the start (13, 12) south is the wall (14, 12), and
    // the first tick moves there.
    let (spec, mut tree, assumptions) = synthesized("paper-example-2.toml");
    into_obstacles(&spec, &mut tree, "Move to p1");
    cases.push(Case {
        name: "example-2 Move to p1 into obstacles",
        spec,
        tree,
        assumptions,
        expect: Expect::Violates(&["G !obstacle"]),
    });

    // Every move's guard dropped: the tree steps from sb1 (9, 2) into trap1 whether
    // or not warning1 holds, and the environment may raise warning1 right then (the
    // derived GF !warning1 still lets it fall later).
    let (spec, mut tree, assumptions) = synthesized("paper-example-3.toml");
    let always = true_guard(&mut tree);
    let mut dropped = 0;
    for m in &mut tree.moves {
        for e in &mut m.entries {
            if e.action != Entry::NONE && e.guard != always {
                e.guard = always;
                dropped += 1;
            }
        }
    }
    assert!(dropped > 0, "example 3's moves have guards");
    cases.push(Case {
        name: "example-3 guards dropped",
        spec,
        tree,
        assumptions,
        expect: Expect::Violates(&["G(warning1 -> X !trap1)"]),
    });

    // The 3-left tree waits at sb1 while warning1 holds and leans on the declared
    // `FG(sb1 -> X !warning1)`; without it warning1 may hold forever.
    let (spec, tree, _) = synthesized("paper-example-3-left.toml");
    cases.push(Case {
        name: "example-3-left without its assumption",
        spec,
        tree,
        assumptions: Vec::new(),
        expect: Expect::Violates(&["F p3"]),
    });

    cases.extend(timing_cases());
    cases.extend(many_propositions_cases());
    cases
}

/// The design's timing on a world where it is easy to see: two states, `p`
/// (labelled P) and `q`, swapped by the only move `go`, under a tree that always goes.
fn timing_cases() -> Vec<Case> {
    let case = |name, initial: &str, task: &str, assumptions: &str, expect| {
        always_go(
            name,
            swap_world(name, initial, &["e"], task, assumptions),
            expect,
        )
    };
    vec![
        // P, !P, P, ...: the next tick's state is the other one.
        case(
            "timing: X sees the next state",
            "p",
            "G(P -> X !P)",
            "",
            Expect::Holds,
        ),
        case(
            "timing: X is not now",
            "p",
            "G(P -> X P)",
            "",
            Expect::Violates(&["G(P -> X P)"]),
        ),
        // `e` seen in P: the agent's move takes it to !P at the next tick.
        case(
            "timing: X after an environment trigger",
            "p",
            "G(e -> X !P)",
            "\"G(e -> P)\"",
            Expect::Holds,
        ),
        // The transition assumption forbids `e` at the tick after a !P state, that is,
        // in P, from tick 1 on; `e_0` is free, so starting in P the task fails at tick
        // 0, and starting in !P it holds.
        case(
            "timing: e_0 is free",
            "p",
            "G(e -> !P)",
            "\"G(!P -> X !e)\"",
            Expect::Violates(&["G(e -> !P)"]),
        ),
        case(
            "timing: G(b -> X c) binds the next tick",
            "q",
            "G(e -> !P)",
            "\"G(!P -> X !e)\"",
            Expect::Holds,
        ),
    ]
}

/// The explicit world of the timing cases (`p`, labelled P, and `q`, swapped by `go`)
/// starting in `initial`, with the environment propositions `env`, the task `task` and
/// the declared `assumptions`.
fn swap_world(name: &str, initial: &str, env: &[&str], task: &str, assumptions: &str) -> Spec {
    let names: Vec<String> = env.iter().map(|e| format!("\"{e}\"")).collect();
    let text = format!(
        "task = \"{task}\"\nenvironment = [{}]\nassumptions = [{assumptions}]\n\
         [world]\nkind = \"explicit\"\nstates = [\"p\", \"q\"]\nactions = [\"go\"]\n\
         initial = \"{initial}\"\ntransitions = [\n\
         {{ from = \"p\", action = \"go\", to = \"q\" }},\n\
         {{ from = \"q\", action = \"go\", to = \"p\" }},\n]\n\
         [world.labels]\np = [\"P\"]\n",
        names.join(", ")
    );
    Spec::parse(Source::new(name, text)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// The names `e0`, `e1`, ... of `n` environment propositions.
fn numbered(n: usize) -> Vec<String> {
    (0..n).map(|i| format!("e{i}")).collect()
}

/// The case of a tree that always goes in `spec`'s swap world, under its declared
/// assumptions.
fn always_go(name: &'static str, spec: Spec, expect: Expect) -> Case {
    let assumptions = spec.assumptions.iter().map(|a| a.kind.clone()).collect();
    Case {
        name,
        spec,
        tree: go_when(BoolExpr::Const(true)),
        assumptions,
        expect,
    }
}

/// A tree that goes in every state where `guard` holds (and waits elsewhere).
fn go_when(guard: BoolExpr) -> Tree {
    Tree {
        nodes: vec![Node::Action(Action::Step { mov: 0, rank: 0 })],
        root: 0,
        flags: Vec::new(),
        moves: vec![MoveTable {
            name: "go".to_string(),
            ranks: 1,
            entries: vec![
                Entry {
                    action: 1,
                    guard: 0
                };
                2
            ],
            value: vec![0; 2],
        }],
        regions: Vec::new(),
        guards: vec![guard],
    }
}

/// Eight environment propositions (the export makes one choice per proposition): the tree
/// always goes, so from `q` the next state is P, and `e0 & ... & e7` raised in `q` breaks
/// [`EIGHT`], unless the environment raises them only in P.
fn many_propositions_cases() -> Vec<Case> {
    let names = numbered(8);
    let names: Vec<&str> = names.iter().map(String::as_str).collect();
    let case = |name, assumptions: &str, expect| {
        always_go(
            name,
            swap_world(name, "p", &names, EIGHT, assumptions),
            expect,
        )
    };
    vec![
        case(
            "eight propositions: raised in q",
            "",
            Expect::Violates(&[EIGHT]),
        ),
        case(
            "eight propositions: raised only in P",
            "\"G(e0 & e1 & e2 & e3 & e4 & e5 & e6 & e7 -> P)\"",
            Expect::Holds,
        ),
    ]
}

/// The task of [`many_propositions_cases`].
const EIGHT: &str = "G(e0 & e1 & e2 & e3 & e4 & e5 & e6 & e7 -> X !P)";

/// A model of 64 environment propositions, every one read by the tree's guard, is one
/// SPIN takes: it compiles, and its random simulations are runs of the tree. (Its state
/// space, 2^64 valuations per tick, is for simulation, not for `pan`.)
#[test]
#[cfg_attr(
    bt_no_spin,
    ignore = "needs spin and gcc (apt-get install spin gcc; .ci/run does)"
)]
fn spin_simulates_a_model_of_64_environment_propositions() {
    Tool::Spin.require();
    let names = numbered(64);
    let names: Vec<&str> = names.iter().map(String::as_str).collect();
    let spec = swap_world("sixty-four", "p", &names, "GF P", "");
    let env = |i: u16| BoolExpr::Prop(bt_synth::ltl::Prop::Env(i));
    // `(e0 & !e1) | (e2 & !e3) | ...`: reads every proposition.
    let guard = (0..32)
        .map(|j| env(2 * j).and(env(2 * j + 1).not()))
        .fold(BoolExpr::Const(false), BoolExpr::or);
    let case = Case {
        name: "sixty-four propositions",
        spec,
        tree: go_when(guard),
        assumptions: Vec::new(),
        expect: Expect::Holds,
    };
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("spin")
        .join("sixty-four");
    std::fs::create_dir_all(&dir).unwrap();
    let model = promela::export_tree(&case.spec, &case.tree, &case.assumptions).unwrap();
    std::fs::write(dir.join("model.pml"), &model).unwrap();
    run(&dir, "spin", &["-a", "model.pml"]);
    run(&dir, "gcc", &["-DNOREDUCE", "-O2", "-o", "pan", "pan.c"]);
    let mut ticks = 0;
    for seed in [1, 2] {
        let out = run(
            &dir,
            "spin",
            &[&format!("-n{seed}"), "-u20000", "model.pml"],
        );
        ticks += replay(&case, &out).unwrap_or_else(|e| {
            panic!("SPIN's simulation (seed {seed}) is not a run of the tree: {e}")
        });
    }
    // 64 choices and one tick per tick: some hundred ticks in 20,000 steps.
    assert!(ticks >= 100, "{ticks} ticks");
}

/// The spec, its synthesized tree, and its declared plus derived assumptions.
fn synthesized(file: &str) -> (Spec, Tree, Vec<AssumptionPart>) {
    let path = Path::new(bt_examples::SPEC_DIR).join(file);
    let spec = Spec::load(&path).unwrap_or_else(|e| panic!("{file}: {e}"));
    let syn = synthesize(&spec).unwrap_or_else(|e| panic!("{file}: {e}"));
    let assumptions = bt_synth::verify::assumptions_of(&spec, &syn);
    (spec, syn.tree, assumptions)
}

/// The index of a `true` guard, added if the tree has none.
fn true_guard(tree: &mut Tree) -> u16 {
    match tree.guards.iter().position(|g| *g == BoolExpr::Const(true)) {
        Some(i) => i as u16,
        None => {
            tree.guards.push(BoolExpr::Const(true));
            (tree.guards.len() - 1) as u16
        }
    }
}

/// Slot 0 of move `name`, in every state where it is filled and some action leads
/// into an obstacle, becomes that action, unguarded.
fn into_obstacles(spec: &Spec, tree: &mut Tree, name: &str) {
    let always = true_guard(tree);
    let world = &spec.world;
    let obstacle = spec
        .symbols
        .agent
        .iter()
        .position(|p| p == "obstacle")
        .expect("an obstacle label");
    let table = tree
        .moves
        .iter_mut()
        .find(|m| m.name == name)
        .unwrap_or_else(|| panic!("no move table {name}"));
    let ranks = table.ranks as usize;
    let mut changed = 0;
    for s in 0..world.num_states() as u32 {
        let slot = &mut table.entries[s as usize * ranks];
        if slot.action == Entry::NONE {
            continue;
        }
        if let Some((a, _)) = world
            .moves(s)
            .find(|&(_, t)| world.label(t) >> obstacle & 1 == 1)
        {
            *slot = Entry {
                action: a,
                guard: always,
            };
            changed += 1;
        }
    }
    assert!(changed > 0, "{name} has states next to an obstacle");
}

/// Export, compile and check one case; the report line, or a panic saying what
/// disagrees (with SPIN's trail for an unexpected violation).
fn check(case: &Case) -> String {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("spin")
        .join(case.name.replace(' ', "-"));
    std::fs::create_dir_all(&dir).unwrap();
    let model = promela::export_tree(&case.spec, &case.tree, &case.assumptions)
        .unwrap_or_else(|e| panic!("export failed: {e}"));
    std::fs::write(dir.join("model.pml"), model).unwrap();
    for old in ["model.pml.trail", "pan"] {
        let _ = std::fs::remove_file(dir.join(old));
    }

    let t = Instant::now();
    run(&dir, "spin", &["-a", "model.pml"]);
    let spin_secs = t.elapsed().as_secs_f64();
    let t = Instant::now();
    run(&dir, "gcc", &["-DNOREDUCE", "-O2", "-o", "pan", "pan.c"]);
    let gcc_secs = t.elapsed().as_secs_f64();
    let whole = pan(&dir, "spec");
    // SPIN's runs must be runs of the tree as `bt-synth-runtime` ticks it: the trail of a
    // violation, and random simulations of a verified loop.
    let replayed = if whole.errors > 0 {
        replay(case, &run(&dir, "spin", &["-t", "model.pml"]))
            .unwrap_or_else(|e| panic!("SPIN's trail is not a run of the tree: {e}"))
    } else {
        [1, 2]
            .iter()
            .map(|seed| {
                let out = run(
                    &dir,
                    "spin",
                    &[&format!("-n{seed}"), SIM_STEPS, "model.pml"],
                );
                replay(case, &out).unwrap_or_else(|e| {
                    panic!("SPIN's simulation (seed {seed}) is not a run of the tree: {e}")
                })
            })
            .sum()
    };

    // Our verifier on the same closed loop must agree with SPIN, and a conjunct it
    // reports broken must be one SPIN refutes too.
    let ours = bt_synth::verify::verify(&case.spec, &case.tree, &case.assumptions)
        .unwrap_or_else(|e| panic!("{}: our verifier fails: {e}", case.name));
    match &ours {
        bt_synth::verify::Verdict::Verified { .. } => {
            assert_eq!(
                whole.errors, 0,
                "{}: our verifier says verified, SPIN finds a violation",
                case.name
            )
        }
        bt_synth::verify::Verdict::Counterexample { counterexample, .. } => {
            assert!(
                whole.errors >= 1,
                "{}: our verifier breaks `{}`, SPIN finds nothing",
                case.name,
                counterexample.conjunct
            );
            let i = case
                .spec
                .task
                .iter()
                .position(|c| c.text == counterexample.conjunct)
                .expect("a task conjunct");
            assert!(
                pan(&dir, &format!("task_{i}")).errors >= 1,
                "{}: our verifier breaks `{}`, SPIN does not refute it",
                case.name,
                counterexample.conjunct
            );
        }
        bt_synth::verify::Verdict::Vacuous { vacuity, .. } => {
            panic!(
                "{}: our verifier finds the assumptions vacuous: {}",
                case.name, vacuity.reason
            )
        }
    }

    let mut report = format!(
        "{:<42} spin -a {spin_secs:5.2} s, gcc {gcc_secs:5.2} s, pan -a {:5.2} s: {} states stored, {} transitions, depth {}, errors {}",
        case.name, whole.secs, whole.stored, whole.transitions, whole.depth, whole.errors
    );
    report.push_str(&format!(", {replayed} ticks replayed"));
    match case.expect {
        Expect::Holds => {
            if whole.errors != 0 {
                panic!(
                    "SPIN reports a violation of a synthesized tree's spec.\n{report}\n{}",
                    trail(&dir)
                );
            }
        }
        Expect::Violates(conjuncts) => {
            assert!(
                whole.errors >= 1,
                "SPIN finds no violation in a broken case.\n{report}"
            );
            for text in conjuncts {
                let i = case
                    .spec
                    .task
                    .iter()
                    .position(|c| c.text == *text)
                    .unwrap_or_else(|| panic!("no task conjunct `{text}`"));
                let one = pan(&dir, &format!("task_{i}"));
                assert!(
                    one.errors >= 1,
                    "SPIN does not refute `{text}` (claim task_{i}).\n{report}"
                );
                report.push_str(&format!(
                    "\n{:<42} `{text}` refuted: {} states stored, {:.2} s",
                    "", one.stored, one.secs
                ));
            }
        }
    }
    report
}

/// `./pan -a` with claim `claim`, parsed.
fn pan(dir: &Path, claim: &str) -> Pan {
    let t = Instant::now();
    let out = run(
        dir,
        "./pan",
        &["-a", "-n", PAN_DEPTH, PAN_HASH, "-N", claim],
    );
    let secs = t.elapsed().as_secs_f64();
    for bad in ["max search depth too small", "out of memory", "pan: error"] {
        assert!(!out.contains(bad), "pan -N {claim}: {bad}:\n{out}");
    }
    Pan {
        errors: figure(&out, "errors: ", ""),
        stored: figure(&out, "", " states, stored"),
        transitions: figure(&out, "", " transitions"),
        depth: figure(&out, "depth reached ", ","),
        secs,
    }
}

/// The number between `before` and `after` on the first line having both.
fn figure(out: &str, before: &str, after: &str) -> u64 {
    out.lines()
        .find_map(|l| {
            let from = l.find(before)? + before.len();
            let rest = &l[from..];
            let to = if after.is_empty() {
                rest.len()
            } else {
                rest.find(after)?
            };
            rest[..to].trim().parse().ok()
        })
        .unwrap_or_else(|| panic!("no `{before}N{after}` in pan's output:\n{out}"))
}

/// SPIN's counterexample as ticks, and where its cycle starts.
fn trail(dir: &Path) -> String {
    let out = run(dir, "spin", &["-t", "model.pml"]);
    let ticks: Vec<&str> = out
        .lines()
        .map(str::trim)
        .filter(|l| l.starts_with("tick ") || l.contains("START OF CYCLE"))
        .collect();
    format!(
        "SPIN's trail (`spin -t model.pml` in {}):\n{}",
        dir.display(),
        ticks.join("\n")
    )
}

/// Check that the `tick s=.. act=.. <env>=..` lines the model prints are a run of
/// `case.tree` under `bt-synth-runtime`'s semantics from the initial state: same state,
/// same action at every tick. The number of ticks checked, or the first difference.
fn replay(case: &Case, out: &str) -> Result<usize, String> {
    let world = &case.spec.world;
    let machine = Machine::new(&case.tree);
    let mut memory = machine.initial_memory();
    let mut state = world.initial();
    let mut ticks = 0;
    for line in out.lines().map(str::trim) {
        let Some(fields) = line.strip_prefix("tick ") else {
            continue;
        };
        let (mut s, mut act, mut env) = (None, None, 0u64);
        for field in fields.split_whitespace() {
            let (key, value) = field
                .split_once('=')
                .ok_or_else(|| format!("bad field `{field}` in `{line}`"))?;
            let value: u64 = value
                .parse()
                .map_err(|_| format!("bad value in `{line}`"))?;
            match key {
                "s" => s = Some(value as u32),
                "act" => act = Some(value as u8),
                name => {
                    let i = case
                        .spec
                        .symbols
                        .env
                        .iter()
                        .position(|n| n == name)
                        .ok_or_else(|| format!("unknown proposition in `{line}`"))?;
                    env |= value << i;
                }
            }
        }
        let (Some(s), Some(act)) = (s, act) else {
            return Err(format!("`{line}` lacks s or act"));
        };
        if s != state {
            return Err(format!(
                "tick {ticks}: SPIN is in {}, bt-synth-runtime in {}",
                world.state_name(s),
                world.state_name(state)
            ));
        }
        let (ours, next) = machine.step(world, &mut memory, state, env);
        if ours.action != act {
            return Err(format!(
                "tick {ticks} in {}: SPIN's tree chose {}, bt-synth-runtime's {}",
                world.state_name(s),
                world.actions()[act as usize],
                world.actions()[ours.action as usize]
            ));
        }
        state = next;
        ticks += 1;
    }
    if ticks == 0 {
        return Err("no ticks in SPIN's output".to_string());
    }
    Ok(ticks)
}

/// Run `program` in `dir`; its standard output, or a panic with both outputs.
fn run(dir: &Path, program: &str, args: &[&str]) -> String {
    let out = Command::new(program)
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap_or_else(|e| panic!("cannot run {program}: {e}"));
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(
        out.status.success(),
        "{program} {} failed ({}) in {}:\n{stdout}\n{}",
        args.join(" "),
        out.status,
        dir.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    stdout
}

fn panic_text(e: &(dyn std::any::Any + Send)) -> String {
    e.downcast_ref::<String>()
        .cloned()
        .or_else(|| e.downcast_ref::<&str>().map(|s| s.to_string()))
        .unwrap_or_else(|| "panicked".to_string())
}
