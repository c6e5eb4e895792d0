//! The TOML spec: world, environment propositions, declared assumptions, task, mode.

use std::ops::Range;

use crate::ltl::{AssumptionPart, Conjunct, Symbols, TaskPart};
use crate::source::Source;
use crate::world::World;

/// How synthesis may treat the environment.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Mode {
    /// Derive the environment assumptions the tree needs beyond the declared ones.
    #[default]
    Derive,
    /// No derived assumptions: win against every environment keeping the declared ones.
    Strict,
}

/// A loaded spec: everything synthesis needs, with spans back into the file.
#[derive(Clone, Debug)]
pub struct Spec {
    /// The file's text and display name.
    pub source: Source,
    /// The transition system.
    pub world: World,
    /// Agent propositions (the world's labels) and environment propositions.
    pub symbols: Symbols,
    /// The task's conjuncts; spans are byte ranges in `source`.
    pub task: Vec<Conjunct<TaskPart>>,
    /// The declared assumptions' conjuncts; spans are byte ranges in `source`.
    pub assumptions: Vec<Conjunct<AssumptionPart>>,
    /// The mode.
    pub mode: Mode,
    /// Whether synthesis must verify its own output.
    pub verify: bool,
    /// Where the task string is in `source`.
    pub task_span: Range<usize>,
}
