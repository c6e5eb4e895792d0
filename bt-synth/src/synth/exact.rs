//! Synthesis on the exact game: solve, extract the tree, and the questions derive mode
//! and explanations ask of the game (does it win under these assumptions?).

use std::time::Instant;

use crate::error::Result;
use crate::game::bits::Bits;
use crate::game::keep::env_wins;
use crate::game::solve::{solve_within, wins};
use crate::game::{arena::Arena, extract::extract, solve::solve, Solution};
use crate::ltl::{AssumptionPart, Conjunct, TaskPart};
use crate::spec::Spec;
use crate::tree::Tree;
use crate::verify::Verdict;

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
    /// The tree, when the agent wins without the assumptions becoming vacuous; it
    /// has passed the verifier.
    pub tree: Option<Tree>,
    /// The game's size, when there is a tree (nothing reports it otherwise, and
    /// counting the edges takes a pass over the game).
    pub size: GameSize,
    /// Time the verifier took, in microseconds.
    pub verify_micros: u128,
}

/// Solve `spec`'s game under `assumptions` and, when the agent wins, extract the tree
/// and verify it. A strategy that wins only because no run keeps the assumptions is
/// replaced by one that keeps to where the environment can keep them whatever the
/// agent does. A tree that fails verification otherwise is an internal error.
pub fn solve_spec(spec: &Spec, assumptions: &[AssumptionPart]) -> Result<Solved> {
    solve_spec_from(spec, assumptions, None)
}

/// [`solve_spec`], starting from `known`, the game already solved under exactly these
/// assumptions (derive mode's last winning check), when there is one.
pub fn solve_spec_from(
    spec: &Spec,
    assumptions: &[AssumptionPart],
    known: Option<Solution>,
) -> Result<Solved> {
    let arena = Arena::new(spec, assumptions)?;
    let mut verify_micros = 0;
    let mut sol = match known {
        Some(sol) => sol,
        None => solve(&arena),
    };
    let mut strong = false;
    let none = |verify_micros| Solved {
        tree: None,
        size: GameSize::default(),
        verify_micros,
    };
    loop {
        if !sol.wins {
            return Ok(none(verify_micros));
        }
        let tree = extract(spec, &arena, &sol, assumptions);
        // Ids are 16-bit: a larger tree is refused with the figure, never wrapped.
        tree.check_size(spec)?;
        let started = Instant::now();
        let verdict = crate::verify::verify(spec, &tree, assumptions)?;
        verify_micros += started.elapsed().as_micros();
        match verdict {
            Verdict::Verified { .. } => {
                return Ok(Solved {
                    tree: Some(tree),
                    size: size(&arena),
                    verify_micros,
                })
            }
            Verdict::Vacuous { .. } if !strong => {
                strong = true;
                let allowed = Bits::from_bools(&env_wins(&arena));
                sol = solve_within(&arena, Some(&allowed));
            }
            Verdict::Vacuous { .. } => return Ok(none(verify_micros)),
            other => {
                let e = crate::verify::unverified_error(&other, "the tree extracted from the game");
                let mut err = super::internal(spec, &e.message);
                err.notes.extend(e.notes);
                return Err(err);
            }
        }
    }
}

/// Whether the agent wins `spec` with only the task conjuncts `keep` (by index) under
/// `assumptions`.
pub fn wins_with(spec: &Spec, keep: &[usize], assumptions: &[AssumptionPart]) -> Result<bool> {
    Ok(wins(&Arena::for_task(
        spec,
        &part(spec, keep),
        assumptions,
    )?))
}

/// The task conjuncts `keep` (by index) of `spec`, for [`Arena::for_task`].
pub fn part(spec: &Spec, keep: &[usize]) -> Vec<Conjunct<TaskPart>> {
    keep.iter().map(|&i| spec.task[i].clone()).collect()
}

/// Whether the agent wins `spec` under `assumptions`.
pub fn wins_under(spec: &Spec, assumptions: &[AssumptionPart]) -> Result<bool> {
    Ok(wins(&Arena::new(spec, assumptions)?))
}

/// The solved game of `spec` under `assumptions`, when the agent wins it.
pub fn winning(spec: &Spec, assumptions: &[AssumptionPart]) -> Result<Option<Solution>> {
    let arena = Arena::new(spec, assumptions)?;
    let sol = solve(&arena);
    Ok(sol.wins.then_some(sol))
}

fn size(arena: &Arena<'_>) -> GameSize {
    let positions = arena.num_positions();
    // Moves and answers do not depend on the monitor bits: count them for one monitor
    // value and multiply.
    let mut edges = 0usize;
    for p in 0..arena.ns * arena.nv {
        arena.actions(p, |_, _| edges += 1);
    }
    for t in 0..arena.ns as u32 {
        for tr in 0..arena.ntrig {
            edges += arena.answers_at(t, tr) as usize;
        }
    }
    GameSize {
        positions,
        edges: edges * arena.nm,
    }
}
