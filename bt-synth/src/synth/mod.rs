//! Synthesis: from a spec to a behavior tree of the paper's form (eq. 13) and the
//! environment assumptions it needs beyond the declared ones.
//!
//! Synthesis solves the exact game of [`crate::game`] under the declared assumptions
//! ([`exact`]). In strict mode that is the verdict. In derive mode, when the declared
//! assumptions do not suffice, `mine` looks for the weakest assumptions in the
//! fragment's forms that do, asking the game. Where there is no solution, `core`
//! explains it from the game and the world. Every tree is verified before it is
//! returned.

mod candidates;
mod core;
pub(crate) mod exact;
mod labels;
mod mine;
#[cfg(test)]
mod tests;
mod weaken;

use std::time::Instant;

use serde::Serialize;

use crate::error::{Error, ErrorKind, Result};
use crate::ltl::AssumptionPart;
use crate::spec::{Mode, Spec};
use crate::tree::Tree;

/// An environment assumption synthesis needs beyond the declared ones.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[non_exhaustive]
pub struct Derived {
    /// The assumption in the spec's ASCII syntax.
    pub formula: String,
    /// Why it is needed, in words.
    pub reason: String,
    /// Its shape.
    #[serde(skip)]
    pub kind: AssumptionPart,
}

/// `declared` followed by the `derived` assumptions.
pub(crate) fn with_derived(
    declared: &[AssumptionPart],
    derived: &[Derived],
) -> Vec<AssumptionPart> {
    declared
        .iter()
        .cloned()
        .chain(derived.iter().map(|d| d.kind.clone()))
        .collect()
}

/// Figures about one synthesis run.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize)]
pub struct Stats {
    /// World states.
    pub states: usize,
    /// World edges (distinct moves between different states).
    pub world_edges: usize,
    /// Positions of the game solved last (state x valuation x monitor bits).
    pub positions: usize,
    /// Edges of that game (agent moves and environment answers).
    pub game_edges: usize,
    /// Time the verifier took, in microseconds.
    pub verify_micros: u128,
    /// Tree nodes.
    pub nodes: usize,
    /// Control (sequence and fallback) nodes.
    pub control_nodes: usize,
    /// Wall-clock time in microseconds.
    pub micros: u128,
}

/// What synthesis returns.
#[derive(Clone, Debug)]
pub struct Synthesis {
    /// The tree.
    pub tree: Tree,
    /// The derived environment assumptions (empty means `true`: nothing is needed).
    pub derived: Vec<Derived>,
    /// Other assumptions that would have served instead of a derived one.
    pub alternatives: Vec<String>,
    /// Figures.
    pub stats: Stats,
}

impl Synthesis {
    /// The derived assumptions as one formula (`true` when there are none).
    #[must_use]
    pub fn derived_formula(&self) -> String {
        if self.derived.is_empty() {
            "true".to_string()
        } else {
            self.derived
                .iter()
                .map(|d| d.formula.as_str())
                .collect::<Vec<_>>()
                .join(" & ")
        }
    }
}

/// Synthesize a tree for `spec`: solve the game under the declared assumptions; in
/// derive mode, if that loses, add the weakest assumptions that make it win. The tree
/// is verified before it is returned: a tree the verifier rejects is an internal error
/// ([`ErrorKind::Unverified`]) naming the spec, never a result.
pub fn synthesize(spec: &Spec) -> Result<Synthesis> {
    let started = Instant::now();
    let declared: Vec<AssumptionPart> = spec.assumptions.iter().map(|a| a.kind.clone()).collect();
    let solved = exact::solve_spec(spec, &declared)?;
    let mut size = solved.size;
    let mut verify_micros = solved.verify_micros;
    let (tree, derived, alternatives) = match (solved.tree, spec.mode) {
        (Some(tree), _) => (tree, Vec::new(), Vec::new()),
        (None, Mode::Strict) => return Err(core::no_solution(spec, &declared, true)?),
        (None, Mode::Derive) => {
            let Some(m) = mine::mine(spec, &declared)? else {
                return Err(core::no_solution(spec, &declared, false)?);
            };
            // Mining verified its tree under exactly the declared and derived assumptions.
            size = m.solved.size;
            verify_micros += m.solved.verify_micros;
            (m.tree, m.derived, m.alternatives)
        }
    };
    Ok(Synthesis {
        stats: Stats {
            states: spec.world.num_states(),
            world_edges: spec.world.num_edges(),
            positions: size.positions,
            game_edges: size.edges,
            nodes: tree.nodes.len(),
            control_nodes: tree.control_nodes(),
            micros: started.elapsed().as_micros(),
            verify_micros,
        },
        tree,
        derived,
        alternatives,
    })
}

/// An internal error: synthesis produced something it must not return. It carries the
/// spec so that the fault can be reproduced.
pub(crate) fn internal(spec: &Spec, what: &str) -> Error {
    Error::new(
        ErrorKind::Unverified,
        format!(
            "internal error in synthesis of `{}`: {what}; please report it with the spec",
            spec.source.name
        ),
    )
    .with_note(format!("spec:\n{}", spec.source.text))
}
