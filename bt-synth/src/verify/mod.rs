//! Verification: an explicit-state model checker of the closed loop, independent of the
//! synthesis code path.
//!
//! [`verify`] explores every reachable combination of world state, tree memory (the
//! runtime's slots and the flags), class of environment valuations (those that the
//! formulas read at the state cannot tell apart) and task monitor bits, ticking the tree
//! through `bt-runtime`'s interpreter ([`Machine::step`](crate::tree::Machine::step), the
//! closed loop's step the simulator takes too) with the timing of `DESIGN.md` (sense,
//! act, the world answers, the environment chooses `e_{t+1}`). It is independent of
//! synthesis, not of the node semantics, which it shares with the simulator and
//! generated code; the SPIN export (`export::promela`) is their independent second
//! writing.
//! Safety parts are checked by reachability of a bad state or step (the shortest
//! counterexample); `F`, `GF`, `FG` and responses by a search for a fair cycle that
//! violates them, with `GF b` assumptions as Büchi fairness and `FG` assumptions
//! restricting the cycle. It also checks that the assumptions are not vacuous in the
//! closed loop: the environment always has a move, some run keeps the assumptions
//! forever, and every reachable state can still continue into such a run.
//!
//! Files: `product` (exploration), `monitor` (the task as observers), `env`
//! (propositions and assumptions), `sets` (sets of valuations), `classes` (the classes
//! of valuations at each state), `doomed` (where the environment cannot keep its
//! assumptions), `fair` (fair components), `lasso` (counterexamples), `check` (choosing
//! the verdict).

mod check;
mod classes;
mod doomed;
pub(crate) mod env;
mod fair;
mod lasso;
pub(crate) mod monitor;
pub(crate) mod product;
mod sets;
#[cfg(test)]
mod tests;

use serde::Serialize;

use crate::error::{Error, ErrorKind, Result};
use crate::ltl::AssumptionPart;
use crate::spec::Spec;
use crate::synth::{synthesize, Synthesis};
use crate::tree::Tree;

pub use env::assumption_text;
pub use lasso::Step;

/// The environment variable that, in debug builds, makes synthesis verify its output
/// (`BT_SYNTH_VERIFY=1`), as `verify = true` in a spec does in every build.
pub(crate) const VERIFY_ENV_VAR: &str = "BT_SYNTH_VERIFY";

/// The size of the explored closed loop and the time it took.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Stats {
    /// Reachable product states `(world state, tree memory, class of environment
    /// valuations, monitors)`.
    pub product_states: usize,
    /// Product edges (steps the environment's assumptions allow).
    pub product_edges: usize,
    /// Initial product states (one per allowed class of initial environment valuations).
    pub initial_states: usize,
    /// Distinct tree memories (slots and flags) met.
    pub tree_memories: usize,
    /// Environment valuations the closed loop covers: `2^k` for the `k` propositions
    /// read (saturating at `usize::MAX`). They are explored by class (`env_classes`),
    /// not one by one.
    pub env_valuations: usize,
    /// Classes of environment valuations explored: the cells of the distinct
    /// partitions met, a partition being what the formulas read at a world state tell
    /// apart (states alike share one).
    pub env_classes: usize,
    /// Task monitor bits per product state.
    pub monitor_bits: usize,
    /// Strongly connected components in which a run can keep the assumptions forever.
    pub fair_components: usize,
    /// Wall-clock time in microseconds, tree validation and every check included.
    pub micros: u128,
}

/// What the verifier concludes.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
#[serde(tag = "verdict", rename_all = "snake_case")]
pub enum Verdict {
    /// Every run of the closed loop that keeps the assumptions satisfies the task, and
    /// the assumptions are not vacuous.
    Verified {
        /// Figures.
        stats: Stats,
    },
    /// A run that keeps the assumptions and breaks a task conjunct.
    Counterexample {
        /// The run.
        counterexample: Box<Counterexample>,
        /// Figures.
        stats: Stats,
    },
    /// The assumptions leave the environment no way to behave, so "verified" would be
    /// vacuous.
    Vacuous {
        /// Why.
        vacuity: Box<Vacuity>,
        /// Figures.
        stats: Stats,
    },
}

impl Verdict {
    /// Whether the tree is verified.
    #[must_use]
    pub fn is_verified(&self) -> bool {
        matches!(self, Verdict::Verified { .. })
    }

    /// The figures.
    #[must_use]
    pub fn stats(&self) -> &Stats {
        match self {
            Verdict::Verified { stats }
            | Verdict::Counterexample { stats, .. }
            | Verdict::Vacuous { stats, .. } => stats,
        }
    }

    /// The counterexample, if that is the verdict.
    #[must_use]
    pub fn counterexample(&self) -> Option<&Counterexample> {
        match self {
            Verdict::Counterexample { counterexample, .. } => Some(counterexample),
            _ => None,
        }
    }

    /// The vacuity, if that is the verdict.
    #[must_use]
    pub fn vacuity(&self) -> Option<&Vacuity> {
        match self {
            Verdict::Vacuous { vacuity, .. } => Some(vacuity),
            _ => None,
        }
    }

    /// One line: the verdict and the product size.
    #[must_use]
    pub fn summary(&self) -> String {
        let s = self.stats();
        let size = format!(
            "{} product states, {} edges, {:.3} ms",
            s.product_states,
            s.product_edges,
            s.micros as f64 / 1000.0
        );
        match self {
            Verdict::Verified { .. } => format!("verified ({size})"),
            Verdict::Counterexample { counterexample, .. } => format!(
                "counterexample: `{}` is violated: {} ({size})",
                counterexample.conjunct, counterexample.reason
            ),
            Verdict::Vacuous { vacuity, .. } => format!("vacuous: {} ({size})", vacuity.reason),
        }
    }
}

/// Whether a task part is checked by reachability or by a cycle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ViolationKind {
    /// A bad state or step is reachable (`G p`, `G(q -> p)`, `G(q -> X p)`, `G(q -> G p)`).
    Safety,
    /// A fair cycle never meets what the conjunct demands (`F`, `GF`, `FG`, responses).
    Liveness,
}

/// A run that breaks a task conjunct: `prefix`, then `cycle` repeated forever (the
/// state after the cycle's last step is its first).
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Counterexample {
    /// The violated conjunct, as written in the spec.
    pub conjunct: String,
    /// Its part name, e.g. `safety`.
    pub part: &'static str,
    /// Its shape, e.g. `G p`.
    pub shape: &'static str,
    /// Safety or liveness.
    pub kind: ViolationKind,
    /// What goes wrong, in words.
    pub reason: String,
    /// The steps before the cycle.
    pub prefix: Vec<Step>,
    /// The steps repeated forever; empty when the run cannot be continued forever
    /// under the assumptions (see `complete`).
    pub cycle: Vec<Step>,
    /// For safety parts: the index, in `prefix` followed by `cycle`, of the step where
    /// the violation shows.
    pub violation_step: Option<usize>,
    /// Whether prefix and cycle form an infinite run that keeps every assumption
    /// (always, for liveness; for safety, unless the violation leads only to states
    /// from which the environment cannot keep its assumptions forever).
    pub complete: bool,
    /// The other conjuncts the closed loop violates.
    pub also_violated: Vec<String>,
}

/// How the assumptions are vacuous.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum VacuityKind {
    /// No initial environment valuation satisfies the `G b` assumptions.
    NoInitialState,
    /// A reachable state where every environment move breaks an assumption.
    DeadEnd,
    /// No infinite run of the closed loop keeps the assumptions.
    NoFairRun,
    /// A reachable state from which no infinite run keeps the assumptions: the tree can
    /// drive the loop where only an environment breaking its assumptions follows.
    NoFairContinuation,
}

/// Why the assumptions are vacuous in the closed loop.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Vacuity {
    /// Which check fails.
    pub kind: VacuityKind,
    /// In words.
    pub reason: String,
    /// A shortest run to the state where it shows (empty when there is none).
    pub path: Vec<Step>,
}

/// Verify `tree` in `spec`'s world against `spec.task` under `assumptions` (declared and
/// derived). Errors: a tree that does not fit the world ([`ErrorKind::Tree`]), a
/// formula over undeclared propositions ([`ErrorKind::Spec`]), a closed loop beyond the
/// verifier's limits ([`ErrorKind::NotImplemented`]: more than
/// [`MAX_VERIFY_ENV_PROPS`](crate::limits::MAX_VERIFY_ENV_PROPS) environment propositions
/// read, [`MAX_VERIFY_MONITORS`](crate::limits::MAX_VERIFY_MONITORS) monitor bits, or
/// [`MAX_PRODUCT_STATES`](crate::limits::MAX_PRODUCT_STATES) states). Never panics.
pub fn verify(spec: &Spec, tree: &Tree, assumptions: &[AssumptionPart]) -> Result<Verdict> {
    check::run(spec, tree, assumptions)
}

/// The assumptions a synthesized tree is verified under: the spec's declared ones, then
/// the derived ones.
#[must_use]
pub fn assumptions_of(spec: &Spec, synthesis: &Synthesis) -> Vec<AssumptionPart> {
    spec.assumptions
        .iter()
        .map(|a| a.kind.clone())
        .chain(synthesis.derived.iter().map(|d| d.kind.clone()))
        .collect()
}

/// Verify a synthesis result under the declared and derived assumptions.
pub fn verify_synthesis(spec: &Spec, synthesis: &Synthesis) -> Result<Verdict> {
    verify(spec, &synthesis.tree, &assumptions_of(spec, synthesis))
}

/// Whether synthesis must verify its own output: `verify = true` in the spec, or, in
/// debug builds, `BT_SYNTH_VERIFY=1` in the environment.
#[must_use]
pub fn self_check_requested(spec: &Spec) -> bool {
    spec.verify
        || (cfg!(debug_assertions) && std::env::var_os(VERIFY_ENV_VAR).is_some_and(|v| v == "1"))
}

/// Synthesize a tree for `spec` and verify it; a tree that fails verification is an
/// [`ErrorKind::Unverified`] error (see [`unverified_error`]).
pub fn synthesize_verified(spec: &Spec) -> Result<(Synthesis, Verdict)> {
    let synthesis = synthesize(spec)?;
    let verdict = verify_synthesis(spec, &synthesis)?;
    if !verdict.is_verified() {
        return Err(unverified_error(&verdict, "the synthesized tree"));
    }
    Ok((synthesis, verdict))
}

/// The error for a verdict other than [`Verdict::Verified`]; `what` names the tree
/// (e.g. "the synthesized tree").
#[must_use]
pub fn unverified_error(verdict: &Verdict, what: &str) -> Error {
    let message = match verdict {
        Verdict::Verified { .. } => format!("{what} is verified"),
        Verdict::Counterexample { counterexample, .. } => format!(
            "{what} fails verification: `{}` is violated: {}",
            counterexample.conjunct, counterexample.reason
        ),
        Verdict::Vacuous { vacuity, .. } => {
            format!("{what} is verified only vacuously: {}", vacuity.reason)
        }
    };
    let mut e = Error::new(ErrorKind::Unverified, message);
    if let Some(c) = verdict.counterexample() {
        let show = |s: &Step| {
            format!(
                "t={} {} env {{{}}} -> {}",
                s.tick,
                s.state,
                s.env.join(","),
                s.action
            )
        };
        let prefix: Vec<String> = c.prefix.iter().map(show).collect();
        let cycle: Vec<String> = c.cycle.iter().map(show).collect();
        e = e.with_note(format!("prefix: {}", prefix.join("; ")));
        if !cycle.is_empty() {
            e = e.with_note(format!("cycle (repeats forever): {}", cycle.join("; ")));
        }
    }
    e
}
