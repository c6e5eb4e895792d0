//! Synthesis on the exact game: solve, extract the tree, and the questions derive mode
//! and explanations ask of the game (does it win under these assumptions?).

use crate::error::Result;
use crate::game::{arena::Arena, extract::extract, solve::solve};
use crate::ltl::{AssumptionPart, Conjunct, TaskPart};
use crate::spec::Spec;
use crate::tree::Tree;

/// The game's size, for [`super::Stats`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct GameSize {
    /// Positions (state x valuation x monitor bits).
    pub positions: usize,
    /// Agent moves between positions and environment nodes, and environment answers.
    pub edges: usize,
}

/// What one solve found.
pub struct Solved {
    /// The tree, when the agent wins.
    pub tree: Option<Tree>,
    /// The game's size.
    pub size: GameSize,
}

/// Solve `spec`'s game under `assumptions` and, when the agent wins, extract the tree.
pub fn solve_spec(spec: &Spec, assumptions: &[AssumptionPart]) -> Result<Solved> {
    let arena = Arena::new(spec, assumptions)?;
    let sol = solve(&arena);
    let size = size(&arena);
    let tree = sol.wins.then(|| extract(spec, &arena, &sol, assumptions));
    Ok(Solved { tree, size })
}

/// Whether the agent wins `spec` with only the task conjuncts `keep` (by index) under
/// `assumptions`.
pub fn wins_with(spec: &Spec, keep: &[usize], assumptions: &[AssumptionPart]) -> Result<bool> {
    let sub = restrict(spec, keep);
    let arena = Arena::new(&sub, assumptions)?;
    Ok(solve(&arena).wins)
}

/// Whether the agent wins `spec` under `assumptions`.
pub fn wins(spec: &Spec, assumptions: &[AssumptionPart]) -> Result<bool> {
    let arena = Arena::new(spec, assumptions)?;
    Ok(solve(&arena).wins)
}

/// `spec` with only the task conjuncts `keep`.
fn restrict(spec: &Spec, keep: &[usize]) -> Spec {
    let mut sub = spec.clone();
    sub.task = keep
        .iter()
        .map(|&i| spec.task[i].clone())
        .collect::<Vec<Conjunct<TaskPart>>>();
    sub
}

fn size(arena: &Arena<'_>) -> GameSize {
    let positions = arena.num_positions();
    let mut edges = 0usize;
    // Counting every edge is one pass over the game, cheap next to solving it.
    for p in 0..positions {
        arena.actions(p, |_, _| edges += 1);
    }
    for n in 0..arena.num_nodes() {
        edges += arena.num_answers(n) as usize;
    }
    GameSize { positions, edges }
}
