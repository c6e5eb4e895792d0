//! Synthesis time as the formula grows: reach goals, environment
//! propositions (strict and derive mode) and a 40 x 40 warehouse, the instances of
//! `common/families.rs`.
//!
//! Before timing an instance the bench prints, once, the world's and the game's size and
//! the verifier's share, or why synthesis refused. An instance can cost about x4 the
//! previous size per goal and per proposition, so by default each instance's first run happens in a
//! child process: an instance whose first run takes over the budget (2 s,
//! `BT_FORMULA_BUDGET=SECONDS`) is reported and not timed, and a first run still going
//! after 15 budgets is stopped. `BT_FORMULA_SIZES=all` runs and times every instance
//! whatever it costs. `BT_FORMULA_ONLY=TEXT` keeps the instances whose name contains
//! TEXT. `BT_FORMULA_DUMP=DIR` writes every instance's spec to `DIR/NAME.toml` and
//! exits, for `bench/slugs.py`.

use std::path::Path;
use std::process::{Command, ExitCode, Stdio};
use std::time::{Duration, Instant};

use criterion::{Criterion, SamplingMode};

use bt_synth::{synthesize, ErrorKind, Source, Spec};

#[path = "common/families.rs"]
mod families;

use families::Instance;

/// Set in the child process that makes an instance's first run: the instance's name.
const PROBE: &str = "BT_FORMULA_PROBE";
const DEFAULT_BUDGET_SECS: f64 = 2.0;
/// A first run still going after this many budgets is stopped: at x4 per goal, the
/// instance after one that just missed the budget would otherwise run for minutes.
const STOP_AFTER_BUDGETS: f64 = 15.0;

/// How a first run ended, as the probe's exit code tells the bench.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Outcome {
    /// A tree, or a proven "no solution": both are the decision the bench times.
    Decided = 0,
    /// Decided, but over the budget: not timed.
    Slow = 1,
    /// Refused (a limit) or failed: nothing to time.
    Refused = 2,
}

impl Outcome {
    fn from_code(code: i32) -> Option<Outcome> {
        [Outcome::Decided, Outcome::Slow, Outcome::Refused]
            .into_iter()
            .find(|o| *o as i32 == code)
    }
}

fn budget() -> Duration {
    let secs = std::env::var("BT_FORMULA_BUDGET")
        .ok()
        .and_then(|s| s.parse::<f64>().ok())
        .filter(|s| s.is_finite() && *s > 0.0)
        .unwrap_or(DEFAULT_BUDGET_SECS);
    Duration::from_secs_f64(secs)
}

fn load(instance: &Instance) -> Spec {
    let file = format!("{}.toml", instance.name());
    Spec::parse(Source::new(file, instance.text.clone())).expect("a generated spec loads")
}

/// Synthesize once and print what the instance is: the sizes and the verifier's share,
/// or the refusal.
fn first_run(instance: &Instance, budget: Option<Duration>) -> Outcome {
    let name = instance.name();
    let spec = load(instance);
    let start = Instant::now();
    let result = synthesize(&spec);
    let took = start.elapsed();
    let ms = took.as_secs_f64() * 1000.0;
    let decided = match &result {
        Ok(done) => {
            let st = &done.stats;
            eprintln!(
                "{name}: world {} states, {} edges; game {} positions, {} edges; synthesis {ms:.1} ms, of which verification {:.1} ms ({:.0}%); {} derived assumptions",
                st.states,
                st.world_edges,
                st.positions,
                st.game_edges,
                st.verify_micros as f64 / 1000.0,
                100.0 * st.verify_micros as f64 / st.micros.max(1) as f64,
                done.derived.len()
            );
            true
        }
        Err(e) if e.kind == ErrorKind::Unsatisfiable => {
            eprintln!("{name}: no solution, decided in {ms:.1} ms: {}", e.message);
            true
        }
        Err(e) => {
            eprintln!(
                "{name}: synthesis refused ({:?}) after {ms:.1} ms: {}",
                e.kind, e.message
            );
            false
        }
    };
    match (decided, budget) {
        (false, _) => Outcome::Refused,
        (true, Some(b)) if took > b => {
            eprintln!(
                "{name}: not timed: the first run took {:.2} s, over the {:.1} s budget (BT_FORMULA_SIZES=all times it)",
                took.as_secs_f64(),
                b.as_secs_f64()
            );
            Outcome::Slow
        }
        (true, _) => Outcome::Decided,
    }
}

/// The first run in a child process (this bench binary again, with `PROBE` set), so that
/// one which would take minutes can be stopped.
fn probe(instance: &Instance, budget: Duration) -> Outcome {
    let name = instance.name();
    let exe = std::env::current_exe().expect("the bench binary's path");
    let mut child = Command::new(exe)
        .env(PROBE, &name)
        .env("BT_FORMULA_BUDGET", budget.as_secs_f64().to_string())
        .stdin(Stdio::null())
        .spawn()
        .expect("the bench starts its probe");
    let start = Instant::now();
    let stop = budget.mul_f64(STOP_AFTER_BUDGETS);
    loop {
        match child.try_wait().expect("the probe can be waited for") {
            Some(status) => {
                return match status.code().and_then(Outcome::from_code) {
                    Some(outcome) => outcome,
                    None => {
                        eprintln!("{name}: not timed: the first run ended with {status}");
                        Outcome::Refused
                    }
                }
            }
            None if start.elapsed() > stop => {
                // Only the probe this loop started; an error means it has just ended.
                let _ = child.kill();
                let _ = child.wait();
                eprintln!(
                    "{name}: not timed: the first run was still going after {:.1} s and was stopped (BT_FORMULA_SIZES=all times it)",
                    start.elapsed().as_secs_f64()
                );
                return Outcome::Slow;
            }
            None => std::thread::sleep(Duration::from_millis(20)),
        }
    }
}

fn dump(dir: &Path, instances: &[Instance]) {
    std::fs::create_dir_all(dir).expect("the dump directory can be made");
    for instance in instances {
        let path = dir.join(format!("{}.toml", instance.name()));
        std::fs::write(&path, &instance.text).expect("the dump directory is writable");
    }
    eprintln!(
        "wrote {} specs to {} (nothing timed)",
        instances.len(),
        dir.display()
    );
}

fn bench(c: &mut Criterion, instances: &[Instance]) {
    let all = std::env::var("BT_FORMULA_SIZES").is_ok_and(|v| v == "all");
    let budget = budget();
    let mut group = c.benchmark_group("formula");
    // Seconds-long instances: ten flat samples of a few runs each are plenty to compare
    // builds that differ by orders of magnitude.
    group.sample_size(10);
    group.sampling_mode(SamplingMode::Flat);
    group.warm_up_time(Duration::from_secs(1));
    group.measurement_time(Duration::from_secs(3));
    for instance in instances {
        let outcome = if all {
            first_run(instance, None)
        } else {
            probe(instance, budget)
        };
        if outcome != Outcome::Decided {
            continue;
        }
        let spec = load(instance);
        group.bench_function(instance.name(), |b| b.iter(|| synthesize(&spec).is_ok()));
    }
    group.finish();
}

fn main() -> ExitCode {
    let mut instances = families::all();
    if let Ok(name) = std::env::var(PROBE) {
        let Some(instance) = instances.iter().find(|i| i.name() == name) else {
            eprintln!("{PROBE}={name}: no such instance");
            return ExitCode::from(Outcome::Refused as u8);
        };
        return ExitCode::from(first_run(instance, Some(budget())) as u8);
    }
    if let Some(dir) = std::env::var_os("BT_FORMULA_DUMP") {
        dump(Path::new(&dir), &instances);
        return ExitCode::SUCCESS;
    }
    if let Ok(only) = std::env::var("BT_FORMULA_ONLY") {
        instances.retain(|i| i.name().contains(&only));
    }
    let mut c = Criterion::default().configure_from_args();
    bench(&mut c, &instances);
    c.final_summary();
    ExitCode::SUCCESS
}
