//! Closed-loop simulation: the tree in its world against an environment that keeps the
//! declared and derived assumptions.
//!
//! The environment never enumerates valuations, so a spec may have all 64 environment
//! propositions: at each tick the valuations the assumptions allow are a decision diagram
//! over the declared propositions, the highest-numbered on top, so that its paths spell
//! valuations from the most significant bit and "the `i`-th valuation" and "the greatest"
//! are walks down it. Each strategy's choice is the one a scan of every valuation would
//! make (see [`Strategy`]); only the adversary's search for a valuation that makes the
//! agent wait is bounded, to 256 classes of valuations a tick.

use std::collections::HashMap;

use bt_runtime::Status;
use serde::Serialize;

use crate::bdd::{Bdd, Bdds, Var};
use crate::ltl::{AssumptionPart, BoolExpr, Prop};
use crate::spec::Spec;
use crate::tree::{Machine, Memory, Tree};
use crate::world::STAY;

/// How the simulated environment chooses its valuations.
///
/// The allowed valuations are those that keep every assumption, with each `GF b` granted
/// at the latest 8 ticks after it last held and the `FG` forms holding from tick 24;
/// where none does, the fairness deadlines are dropped, and where still none does, every
/// valuation is allowed. Ties go to the greater valuation as a number (bit `i` is
/// environment proposition `i`) for the adversary, to the lesser for the cooperative
/// environment. The adversary looks for a valuation that makes the agent wait among at
/// most 256 classes of valuations per tick (the valuations that agree on every formula a
/// tick of the tree reads, which all tick alike), which at up to 8 environment
/// propositions are all of them.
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

/// Classes of valuations the adversary tries per tick in search of one that makes the
/// agent wait. A class is the valuations that agree on every formula one tick of the tree
/// reads, which all tick the same way: it tries the greatest allowed valuation, sets its
/// class aside unless it waits, and goes on with the greatest left. So it tries at most
/// one class more than the non-waiting classes above the valuation it picks, and a tree
/// has few classes per state (one per path through a tick); where more than this many
/// stand between, it raises as many propositions as it can instead. `2^8`: the choice is
/// the exact one for any tree at up to 8 propositions, and a tick costs at most a few
/// milliseconds where every class holds one valuation (a tree that reads every
/// proposition at every tick, and never waits).
const MAX_CLASSES: usize = 1 << 8;

/// Nodes of the valuation diagrams past which a run starts a new manager, so that memory
/// stays bounded however long the run (the manager never frees nodes; the choices do not
/// depend on node ids).
const MAX_DIAGRAM_NODES: usize = 1 << 18;

/// A small deterministic generator (splitmix64), so runs repeat for a seed: the one the
/// simulator draws from, for callers (tests, benchmarks) that want cases that repeat
/// without a dependency.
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
    valuations: Valuations,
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
            valuations: Valuations::new(spec.symbols.env.len()),
            since: vec![0; assumptions.len()],
            state: spec.world.initial(),
            prev: None,
            tick: 0,
        }
    }

    /// The valuations allowed at this tick; with `strict`, fairness deadlines included.
    fn allowed(&mut self, strict: bool) -> Bdd {
        let world = &self.spec.world;
        let label = world.label(self.state);
        let (prev, tick, v) = (self.prev, self.tick, &mut self.valuations);
        // Whether `b` held at the previous tick (false at tick 0: no step to constrain).
        let was = |b: &BoolExpr| prev.is_some_and(|(ps, pe)| b.eval(world.label(ps), pe));
        let mut allowed = Bdd::TRUE;
        for (k, a) in self.assumptions.iter().enumerate() {
            let part = match a {
                AssumptionPart::Always { b } => v.formula(b, label),
                AssumptionPart::Transition { b, c } if was(b) => v.formula(c, label),
                AssumptionPart::EventualTransition { b, c } if tick >= PERSIST_FROM && was(b) => {
                    v.formula(c, label)
                }
                AssumptionPart::Persistent { b } if tick >= PERSIST_FROM => v.formula(b, label),
                AssumptionPart::Recurrent { b } if strict && self.since[k] >= FAIRNESS_PERIOD => {
                    v.formula(b, label)
                }
                _ => continue,
            };
            allowed = v.bdds.and(allowed, part);
            if allowed.is_false() {
                break;
            }
        }
        allowed
    }

    /// The adversary's valuation among `options`: the greatest that makes the agent wait,
    /// else the greatest (by propositions raised, then value).
    fn adversary(&mut self, options: Bdd) -> u64 {
        let world = &self.spec.world;
        let label = world.label(self.state);
        let v = &mut self.valuations;
        let greatest = v.extreme(options, true);
        let (mut pool, mut env) = (options, greatest);
        let mut read = Vec::new();
        for _ in 0..MAX_CLASSES {
            let mut m = self.memory.clone();
            read.clear();
            let out = self
                .machine
                .tick_reading(world, &mut m, self.state, env, &mut read);
            if out.action == STAY {
                // Every greater valuation of `options` is in a class set aside.
                return env;
            }
            let mut class = Bdd::TRUE;
            for &(f, holds) in &read {
                let b = v.formula(f, label);
                class = if holds {
                    v.bdds.and(class, b)
                } else {
                    v.bdds.and_not(class, b)
                };
            }
            pool = v.bdds.and_not(pool, class);
            if pool.is_false() {
                break;
            }
            env = v.extreme(pool, true);
        }
        greatest
    }
}

impl Iterator for Run<'_> {
    type Item = Step;

    fn next(&mut self) -> Option<Step> {
        self.valuations.bound();
        let mut options = self.allowed(true);
        if options.is_false() {
            options = self.allowed(false);
        }
        if options.is_false() {
            options = Bdd::TRUE;
        }
        let env = match self.strategy {
            Strategy::Random => {
                let count = self.valuations.count(options);
                // `count` is at most 2^64: the remainder is uniform for any count a
                // `u64` draw can reach, and the draw itself at 2^64.
                let r = u128::from(self.rng.next_u64()) % count;
                self.valuations.nth(options, r)
            }
            Strategy::Cooperative => self.valuations.extreme(options, false),
            Strategy::Adversarial => self.adversary(options),
        };
        let Run {
            spec,
            machine,
            memory,
            assumptions,
            since,
            state,
            prev,
            tick,
            ..
        } = self;
        let (world, state_now, tick_now) = (&spec.world, *state, *tick);
        let label = world.label(state_now);
        for (k, a) in assumptions.iter().enumerate() {
            if let AssumptionPart::Recurrent { b } = a {
                since[k] = if b.eval(label, env) { 0 } else { since[k] + 1 };
            }
        }
        let (out, next) = machine.step(world, memory, state_now, env);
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
        *state = next;
        *tick += 1;
        Some(step)
    }
}

/// Sets of valuations of the declared environment propositions, as decision diagrams:
/// proposition `p` of `n` is variable `n - 1 - p`, so the top variable is the most
/// significant bit.
struct Valuations {
    bdds: Bdds,
    /// The number of declared environment propositions (at most 64).
    n: u32,
}

impl Valuations {
    fn new(n: usize) -> Valuations {
        let n = n as u32;
        Valuations {
            bdds: Bdds::new(n),
            n,
        }
    }

    /// Start a new manager once this one holds many nodes.
    fn bound(&mut self) {
        if self.bdds.len() > MAX_DIAGRAM_NODES {
            self.bdds = Bdds::new(self.n);
        }
    }

    /// `f` at a state labelled `label`.
    fn formula(&mut self, f: &BoolExpr, label: u64) -> Bdd {
        let n = self.n;
        f.to_bdd(&mut self.bdds, label, &|p| {
            (u32::from(p) < n).then(|| n - 1 - u32::from(p))
        })
    }

    /// The variable at the top of `a` (`n` for a constant) and its two cofactors.
    fn split(&self, a: Bdd) -> (Var, Bdd, Bdd) {
        self.bdds.node(a).unwrap_or((self.n, a, a))
    }

    /// The cofactors of `a` for the variable `level`, which is at or above its top.
    fn children(&self, a: Bdd, level: Var) -> (Bdd, Bdd) {
        match self.split(a) {
            (v, lo, hi) if v == level => (lo, hi),
            _ => (a, a),
        }
    }

    /// The number of valuations in `a` (at most 2^64).
    fn count(&self, a: Bdd) -> u128 {
        self.count_from(a, 0, &mut HashMap::new())
    }

    /// The number of assignments in `a` of the variables `level..n`.
    fn count_from(&self, a: Bdd, level: Var, memo: &mut HashMap<Bdd, u128>) -> u128 {
        let (top, lo, hi) = self.split(a);
        let here = if a.is_const() {
            u128::from(a.is_true())
        } else if let Some(&c) = memo.get(&a) {
            c
        } else {
            let c = self.count_from(lo, top + 1, memo) + self.count_from(hi, top + 1, memo);
            memo.insert(a, c);
            c
        };
        // The variables between `level` and the top are free.
        here << (top - level)
    }

    /// The `r`-th valuation of `a` in ascending order (`r` below its count).
    fn nth(&self, a: Bdd, mut r: u128) -> u64 {
        let mut memo = HashMap::new();
        let (mut x, mut env) = (a, 0u64);
        for level in 0..self.n {
            let (lo, hi) = self.children(x, level);
            let below = self.count_from(lo, level + 1, &mut memo);
            if r < below {
                x = lo;
            } else {
                r -= below;
                x = hi;
                env |= 1 << (self.n - 1 - level);
            }
        }
        env
    }

    /// The valuation of `a` (not empty) with the most propositions raised and then the
    /// greatest value (`most`), or with the fewest and then the least.
    fn extreme(&self, a: Bdd, most: bool) -> u64 {
        let mut memo = HashMap::new();
        let (mut x, mut env) = (a, 0u64);
        for level in 0..self.n {
            let (lo, hi) = self.children(x, level);
            let best = self.raised(x, level, most, &mut memo);
            let one = self.raised(hi, level + 1, most, &mut memo).map(|k| k + 1);
            // A set bit is the greater value: taken by `most` on a tie, avoided otherwise.
            let take_one = if most {
                one == best
            } else {
                self.raised(lo, level + 1, most, &mut memo) != best
            };
            if take_one {
                x = hi;
                env |= 1 << (self.n - 1 - level);
            } else {
                x = lo;
            }
        }
        env
    }

    /// The most (`most`) or fewest propositions raised by an assignment in `a` of the
    /// variables `level..n`, `None` for the empty set.
    fn raised(
        &self,
        a: Bdd,
        level: Var,
        most: bool,
        memo: &mut HashMap<Bdd, Option<u32>>,
    ) -> Option<u32> {
        let (top, lo, hi) = self.split(a);
        let here = if a.is_const() {
            a.is_true().then_some(0)
        } else if let Some(&k) = memo.get(&a) {
            k
        } else {
            let low = self.raised(lo, top + 1, most, memo);
            let high = self.raised(hi, top + 1, most, memo).map(|k| k + 1);
            let k = match (low, high) {
                (Some(l), Some(h)) => Some(if most { l.max(h) } else { l.min(h) }),
                (l, h) => l.or(h),
            };
            memo.insert(a, k);
            k
        };
        // The free variables above the top: all raised, or none.
        here.map(|k| if most { k + (top - level) } else { k })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::synth::synthesize;
    use crate::tree::wide;

    /// The valuations the environment chose in a run.
    fn envs(spec: &Spec, tree: &Tree, a: &[AssumptionPart], s: Strategy, seed: u64) -> Vec<u64> {
        simulate(spec, tree, a, s, 300, seed)
            .iter()
            .map(|step| step.env)
            .collect()
    }

    /// The choices by a scan of every valuation (the simulator's algorithm before the
    /// diagrams), for the runs to be compared with.
    fn scanned(spec: &Spec, tree: &Tree, a: &[AssumptionPart], s: Strategy, seed: u64) -> Vec<u64> {
        let world = &spec.world;
        let machine = Machine::new(tree);
        let mut memory = machine.initial_memory();
        let mut rng = Rng::new(seed);
        let mut since = vec![0; a.len()];
        let (mut state, mut prev) = (world.initial(), None::<(u32, u64)>);
        let mut out = Vec::new();
        for tick in 0..300 {
            let label = world.label(state);
            let allowed = |env: u64, strict: bool| {
                a.iter().enumerate().all(|(k, part)| match part {
                    AssumptionPart::Always { b } => b.eval(label, env),
                    AssumptionPart::Transition { b, c } => prev
                        .is_none_or(|(ps, pe)| !b.eval(world.label(ps), pe) || c.eval(label, env)),
                    AssumptionPart::EventualTransition { b, c } => {
                        tick < PERSIST_FROM
                            || prev.is_none_or(|(ps, pe)| {
                                !b.eval(world.label(ps), pe) || c.eval(label, env)
                            })
                    }
                    AssumptionPart::Persistent { b } => tick < PERSIST_FROM || b.eval(label, env),
                    AssumptionPart::Recurrent { b } => {
                        !strict || since[k] < FAIRNESS_PERIOD || b.eval(label, env)
                    }
                })
            };
            let all: Vec<u64> = (0..1u64 << spec.symbols.env.len()).collect();
            let mut options: Vec<u64> = all.iter().copied().filter(|&e| allowed(e, true)).collect();
            if options.is_empty() {
                options = all.iter().copied().filter(|&e| allowed(e, false)).collect();
            }
            if options.is_empty() {
                options = all;
            }
            let key = |e: &&u64| (e.count_ones(), **e);
            let env = match s {
                Strategy::Random => options[rng.below(options.len())],
                Strategy::Cooperative => *options.iter().min_by_key(key).unwrap(),
                Strategy::Adversarial => {
                    let waits = |&&e: &&u64| {
                        let mut m = memory.clone();
                        machine.tick(world, &mut m, state, e).action == STAY
                    };
                    let waiting: Vec<u64> = options.iter().filter(waits).copied().collect();
                    let pool = if waiting.is_empty() {
                        &options
                    } else {
                        &waiting
                    };
                    *pool.iter().max_by_key(key).unwrap()
                }
            };
            for (k, part) in a.iter().enumerate() {
                if let AssumptionPart::Recurrent { b } = part {
                    since[k] = if b.eval(label, env) { 0 } else { since[k] + 1 };
                }
            }
            out.push(env);
            prev = Some((state, env));
            state = machine.step(world, &mut memory, state, env).1;
        }
        out
    }

    fn declared(spec: &Spec) -> Vec<AssumptionPart> {
        spec.assumptions.iter().map(|a| a.kind.clone()).collect()
    }

    const STRATEGIES: [Strategy; 3] = [
        Strategy::Random,
        Strategy::Adversarial,
        Strategy::Cooperative,
    ];

    #[test]
    fn every_choice_is_the_one_a_scan_of_every_valuation_makes() {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../examples/specs/");
        let mut cases = Vec::new();
        for file in ["paper-example-1.toml", "paper-example-3.toml"] {
            let spec = Spec::load(std::path::Path::new(&format!("{dir}{file}"))).unwrap();
            let syn = synthesize(&spec).unwrap();
            let mut assumptions = declared(&spec);
            assumptions.extend(syn.derived.iter().map(|d| d.kind.clone()));
            cases.push((spec, syn.tree, assumptions));
        }
        // Every form of assumption, over a tree that reads all six propositions.
        let spec = wide::spec(
            6,
            &[
                "G(e0 | e5)",
                "GF !e4",
                "G(e1 -> X !e2)",
                "FG !e3",
                "FG(e2 -> X e1)",
            ],
        );
        let tree = wide::tree(&spec);
        let assumptions = declared(&spec);
        cases.push((spec, tree, assumptions));
        for (spec, tree, a) in &cases {
            for s in STRATEGIES {
                for seed in 0..3 {
                    let name = &spec.source.name;
                    assert_eq!(
                        envs(spec, tree, a, s, seed),
                        scanned(spec, tree, a, s, seed),
                        "{name} {s:?} {seed}"
                    );
                }
            }
        }
    }

    #[test]
    fn all_64_environment_propositions_are_chosen() {
        let spec = wide::spec(64, &["G !e1", "G(e0 | e63)", "GF !e62"]);
        let tree = wide::tree(&spec);
        let a = declared(&spec);
        let keeps = |env: u64| env & 2 == 0 && env & (1 | 1 << 63) != 0;
        let random = simulate(&spec, &tree, &a, Strategy::Random, 200, 7);
        assert!(random.iter().all(|s| keeps(s.env)));
        // Every proposition both ways, the old ceiling of 16 far behind.
        for i in (0..64).filter(|&i| i != 1) {
            assert!(
                random.iter().any(|s| s.env >> i & 1 == 1),
                "e{i} never held"
            );
            assert!(
                random.iter().any(|s| s.env >> i & 1 == 0),
                "e{i} always held"
            );
        }
        assert_eq!(
            random[5].env_true.len(),
            random[5].env.count_ones() as usize
        );
        assert_eq!(
            simulate(&spec, &tree, &a, Strategy::Random, 200, 7),
            random,
            "a seed repeats its run"
        );

        // The fewest raised, then the least: `e0` alone.
        let cooperative = simulate(&spec, &tree, &a, Strategy::Cooperative, 50, 0);
        assert!(cooperative.iter().all(|s| s.env == 1));

        // All raised but `e1` would let the agent move on (`e0 & !e1`): the adversary
        // drops `e0` too, and the agent waits, ever; `e62` falls every eighth tick.
        let adversarial = simulate(&spec, &tree, &a, Strategy::Adversarial, 50, 0);
        assert!(adversarial
            .iter()
            .all(|s| keeps(s.env) && s.action == "stay"));
        assert_eq!(adversarial[0].env, !3);
        assert!(adversarial.iter().any(|s| s.env == !3 & !(1 << 62)));
    }
}
