//! Closed-loop simulation: the tree in its world against an environment that keeps the
//! declared and derived assumptions.

use bt_runtime::Status;
use serde::Serialize;

use crate::ltl::{AssumptionPart, Prop};
use crate::spec::Spec;
use crate::tree::{Machine, Memory, Tree};

/// How the simulated environment chooses its valuations.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Strategy {
    /// Uniformly among the valuations the assumptions allow.
    Random,
    /// Among the allowed valuations, one that makes the agent wait, else one that raises
    /// as many propositions as it can; fairness is granted as late as allowed.
    Adversarial,
    /// Among the allowed valuations, one that raises as few propositions as it can.
    Cooperative,
}

/// One tick of a run.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Step {
    /// Tick number.
    pub tick: usize,
    /// State index.
    pub state: u32,
    /// State name, e.g. `(7,1)`.
    pub state_name: String,
    /// Environment bitset.
    pub env: u64,
    /// The environment propositions that hold.
    pub env_true: Vec<String>,
    /// The action chosen.
    pub action: String,
    /// The action's index.
    #[serde(skip)]
    pub action_index: u8,
    /// The root's status.
    pub status: String,
}

/// Ticks within which a `GF b` assumption is granted at the latest.
const FAIRNESS_PERIOD: usize = 8;
/// The tick from which `FG` assumptions hold.
const PERSIST_FROM: usize = 24;

/// A small deterministic generator (splitmix64), so runs repeat for a seed.
pub struct Rng(u64);

impl Rng {
    /// A generator seeded with `seed`.
    #[must_use]
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }

    /// The next number.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A number below `n` (`n > 0`).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }
}

/// Run `tree` for `steps` ticks under `assumptions` (declared plus derived).
#[must_use]
pub fn simulate(
    spec: &Spec,
    tree: &Tree,
    assumptions: &[AssumptionPart],
    strategy: Strategy,
    steps: usize,
    seed: u64,
) -> Vec<Step> {
    Run::new(spec, tree, assumptions, strategy, seed)
        .take(steps)
        .collect()
}

/// A run of `tree` under `assumptions`, one [`Step`] per tick for ever: memory is per
/// tick, so a caller can stream a run of any length.
pub struct Run<'a> {
    spec: &'a Spec,
    machine: Machine<'a>,
    memory: Memory,
    assumptions: &'a [AssumptionPart],
    strategy: Strategy,
    rng: Rng,
    n_env: usize,
    /// Per assumption, ticks since a `GF b` was last granted.
    since: Vec<usize>,
    state: u32,
    prev: Option<(u32, u64)>,
    tick: usize,
}

impl<'a> Run<'a> {
    /// The run from the world's initial state.
    #[must_use]
    pub fn new(
        spec: &'a Spec,
        tree: &'a Tree,
        assumptions: &'a [AssumptionPart],
        strategy: Strategy,
        seed: u64,
    ) -> Run<'a> {
        let machine = Machine::new(tree);
        let memory = machine.initial_memory();
        Run {
            spec,
            machine,
            memory,
            assumptions,
            strategy,
            rng: Rng::new(seed),
            n_env: spec.symbols.env.len().min(16),
            since: vec![0; assumptions.len()],
            state: spec.world.initial(),
            prev: None,
            tick: 0,
        }
    }
}

impl Iterator for Run<'_> {
    type Item = Step;

    fn next(&mut self) -> Option<Step> {
        let Run {
            spec,
            machine,
            memory,
            assumptions,
            strategy,
            rng,
            n_env,
            since,
            state,
            prev,
            tick,
        } = self;
        let (world, state_now, prev_now, tick_now) = (&spec.world, *state, *prev, *tick);
        let label = world.label(state_now);
        let allowed = |env: u64, strict_fair: bool| {
            assumptions.iter().enumerate().all(|(k, a)| match a {
                AssumptionPart::Always { b } => b.eval(label, env),
                AssumptionPart::Transition { b, c } => prev_now
                    .is_none_or(|(ps, pe)| !b.eval(world.label(ps), pe) || c.eval(label, env)),
                AssumptionPart::EventualTransition { b, c } => {
                    tick_now < PERSIST_FROM
                        || prev_now.is_none_or(|(ps, pe)| {
                            !b.eval(world.label(ps), pe) || c.eval(label, env)
                        })
                }
                AssumptionPart::Persistent { b } => tick_now < PERSIST_FROM || b.eval(label, env),
                AssumptionPart::Recurrent { b } => {
                    !strict_fair || since[k] < FAIRNESS_PERIOD || b.eval(label, env)
                }
            })
        };
        let all: Vec<u64> = (0..1u64 << *n_env).collect();
        let mut options: Vec<u64> = all.iter().copied().filter(|&e| allowed(e, true)).collect();
        if options.is_empty() {
            options = all.iter().copied().filter(|&e| allowed(e, false)).collect();
        }
        if options.is_empty() {
            options = all.clone();
        }
        let env = choose(&options, *strategy, rng, |e| {
            let mut m = memory.clone();
            machine.tick(world, &mut m, state_now, e).action == crate::world::STAY
        });
        for (k, a) in assumptions.iter().enumerate() {
            if let AssumptionPart::Recurrent { b } = a {
                since[k] = if b.eval(label, env) { 0 } else { since[k] + 1 };
            }
        }
        let out = machine.tick(world, memory, state_now, env);
        let step = Step {
            tick: tick_now,
            state: state_now,
            state_name: world.state_name(state_now),
            env,
            env_true: (0..spec.symbols.env.len())
                .filter(|&i| env >> i & 1 == 1)
                .map(|i| spec.symbols.name(Prop::Env(i as u16)).to_string())
                .collect(),
            action: world.actions()[out.action as usize].clone(),
            action_index: out.action,
            status: match out.status {
                Status::Success => "success",
                Status::Failure => "failure",
                Status::Running => "running",
            }
            .to_string(),
        };
        *prev = Some((state_now, env));
        *state = world.tau(state_now, out.action).unwrap_or(state_now);
        *tick += 1;
        Some(step)
    }
}

fn choose(
    options: &[u64],
    strategy: Strategy,
    rng: &mut Rng,
    makes_wait: impl Fn(u64) -> bool,
) -> u64 {
    match strategy {
        Strategy::Random => options[rng.below(options.len())],
        Strategy::Cooperative => *options
            .iter()
            .min_by_key(|e| (e.count_ones(), **e))
            .unwrap_or(&0),
        Strategy::Adversarial => {
            let waiting: Vec<u64> = options.iter().copied().filter(|&e| makes_wait(e)).collect();
            let pool = if waiting.is_empty() {
                options
            } else {
                &waiting
            };
            *pool
                .iter()
                .max_by_key(|e| (e.count_ones(), **e))
                .unwrap_or(&0)
        }
    }
}
