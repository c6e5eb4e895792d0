//! Synthesis on the exact game: solve, extract the tree, and the questions derive mode
//! and explanations ask of the game (does it win under these assumptions?).

use std::time::Instant;

use crate::error::Result;
use crate::game::bits::Bits;
use crate::game::keep::{env_wins, keepable};
use crate::game::solve::{solve_within, wins};
use crate::game::symbolic;
use crate::game::symbolic::arena::SymArena;
use crate::game::{arena::Arena, extract::extract, solve::solve};
use crate::ltl::{AssumptionPart, Conjunct, TaskPart};
use crate::spec::Spec;
use crate::tree::Tree;
use crate::verify::Verdict;

/// The environment variable that picks the game for every solve (`explicit` or
/// `symbolic`), to compare the two on the same spec; unset, [`Engine::for_task`] picks.
pub(crate) const GAME_ENV_VAR: &str = "BT_SYNTH_GAME";

/// Valuation and monitor variables from which the symbolic game solves a spec: the
/// explicit game has `2^vars` positions per world state.
pub(crate) const SYMBOLIC_FROM_VARS: usize = 9;

/// Which game solves a spec.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Engine {
    /// Positions enumerated ([`crate::game::arena`]).
    Explicit,
    /// Valuations and monitor bits as decision diagrams ([`crate::game::symbolic`]).
    Symbolic,
}

impl Engine {
    /// The game for `task` under `assumptions`: the explicit one while its positions per
    /// state stay few and within its limits, else the symbolic one.
    pub(crate) fn for_task(
        spec: &Spec,
        task: &[Conjunct<TaskPart>],
        assumptions: &[AssumptionPart],
    ) -> Engine {
        match std::env::var(GAME_ENV_VAR).as_deref() {
            Ok("explicit") => return Engine::Explicit,
            Ok("symbolic") => return Engine::Symbolic,
            _ => {}
        }
        let ne = crate::game::monitors::mentioned_env(task, assumptions).len();
        let nb = crate::game::monitors::monitor_bits(task, assumptions).len();
        let vars = ne + nb;
        if ne > crate::game::envspace::MAX_ENV
            || nb > crate::game::arena::MAX_BITS
            || positions(spec.world.num_states(), vars as u32) > crate::game::arena::MAX_POSITIONS
            || vars >= SYMBOLIC_FROM_VARS
        {
            Engine::Symbolic
        } else {
            Engine::Explicit
        }
    }
}

/// The game's size, for [`super::Stats`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct GameSize {
    /// Positions (state x valuation x monitor bits).
    pub positions: usize,
    /// Agent moves between positions and environment nodes, and environment answers
    /// (0 for the symbolic game, whose edges are not enumerated).
    pub edges: usize,
}

/// What one solve found.
pub(crate) struct Solved {
    /// Whether the agent wins the game (perhaps only where the environment cannot keep
    /// the assumptions: then there is no [`Solved::tree`]).
    pub wins: bool,
    /// The tree, when the agent wins without the assumptions becoming vacuous; it
    /// has passed the verifier.
    pub tree: Option<Tree>,
    /// The moves the agent can guarantee to its goals from the start, summed over its
    /// goal tables ([`start_cost`]), when it wins.
    pub cost: Option<u64>,
    /// The game's size, when there is a tree (nothing reports it otherwise, and
    /// counting the edges takes a pass over the game).
    pub size: GameSize,
    /// Time the verifier took, in microseconds.
    pub verify_micros: u128,
}

impl Solved {
    fn without_tree(wins: bool, cost: Option<u64>, verify_micros: u128) -> Solved {
        Solved {
            wins,
            tree: None,
            cost,
            size: GameSize::default(),
            verify_micros,
        }
    }
}

/// Solve `spec`'s game under `assumptions` and, when the agent wins, extract the tree
/// and verify it. A strategy that wins only because no run keeps the assumptions is
/// replaced by one that keeps to where the environment can keep them whatever the
/// agent does. A tree that fails verification otherwise is an internal error.
pub(crate) fn solve_spec(spec: &Spec, assumptions: &[AssumptionPart]) -> Result<Solved> {
    if Engine::for_task(spec, &spec.task, assumptions) == Engine::Symbolic {
        return solve_symbolic(spec, assumptions);
    }
    let arena = Arena::new(spec, assumptions)?;
    let mut verify_micros = 0;
    let mut sol = solve(&arena);
    let (wins, cost) = (sol.wins, sol.wins.then(|| explicit_cost(&arena, &sol)));
    let mut strong = false;
    let none = |verify_micros| Solved::without_tree(wins, cost, verify_micros);
    loop {
        if !sol.wins {
            return Ok(none(verify_micros));
        }
        let tree = extract(spec, &arena, &sol, assumptions);
        // Ids are 16-bit: a larger tree is refused with the figure, never wrapped.
        tree.check_size(spec)?;
        if verified(spec, &tree, assumptions, &mut verify_micros, "game")? {
            return Ok(Solved {
                wins,
                tree: Some(tree),
                cost,
                size: size(&arena),
                verify_micros,
            });
        }
        if strong {
            return Ok(none(verify_micros));
        }
        strong = true;
        let allowed = Bits::from_bools(&env_wins(&arena));
        sol = solve_within(&arena, Some(&allowed));
    }
}

/// [`solve_spec`] on the symbolic game.
fn solve_symbolic(spec: &Spec, assumptions: &[AssumptionPart]) -> Result<Solved> {
    let mut arena = SymArena::for_task(spec, &spec.task, assumptions)?;
    let mut sol = symbolic::solve::solve(&mut arena);
    let (wins, cost) = (
        sol.wins,
        sol.wins.then(|| symbolic_cost(spec, &mut arena, &sol)),
    );
    let mut verify_micros = 0;
    let mut strong = false;
    let none = |verify_micros| Solved::without_tree(wins, cost, verify_micros);
    loop {
        if !sol.wins {
            return Ok(none(verify_micros));
        }
        let tree = symbolic::extract::extract(spec, &mut arena, &sol, assumptions)?;
        tree.check_size(spec)?;
        if verified(
            spec,
            &tree,
            assumptions,
            &mut verify_micros,
            "symbolic game",
        )? {
            return Ok(Solved {
                wins,
                tree: Some(tree),
                cost,
                size: symbolic_size(&arena),
                verify_micros,
            });
        }
        if strong {
            return Ok(none(verify_micros));
        }
        strong = true;
        let allowed = symbolic::keep::env_wins(&mut arena);
        sol = symbolic::solve::solve_within(&mut arena, Some(&allowed));
    }
}

/// Verify a tree extracted from the `game`: `true` when verified, `false` when it wins
/// only vacuously; any other verdict is an internal error. Adds the time to `micros`.
fn verified(
    spec: &Spec,
    tree: &Tree,
    assumptions: &[AssumptionPart],
    micros: &mut u128,
    game: &str,
) -> Result<bool> {
    let started = Instant::now();
    let verdict = crate::verify::verify(spec, tree, assumptions)?;
    *micros += started.elapsed().as_micros();
    match verdict {
        Verdict::Verified { .. } => Ok(true),
        Verdict::Vacuous { .. } => Ok(false),
        other => {
            let what = format!("the tree extracted from the {game}");
            let e = crate::verify::unverified_error(&other, &what);
            let mut err = super::internal(spec, &e.message);
            err.notes.extend(e.notes);
            Err(err)
        }
    }
}

/// The symbolic game's size: its positions counted (not enumerated), and no edges.
fn symbolic_size(arena: &SymArena<'_>) -> GameSize {
    let vars = (arena.env.len() + arena.bits.len()) as u32;
    GameSize {
        positions: positions(arena.ns, vars),
        edges: 0,
    }
}

/// `states x 2^vars`, saturating.
fn positions(states: usize, vars: u32) -> usize {
    if vars >= 64 {
        return usize::MAX;
    }
    (states as u128)
        .saturating_mul(1u128 << vars)
        .try_into()
        .unwrap_or(usize::MAX)
}

/// Whether the agent wins `task` under `assumptions`, on the game [`Engine::for_task`]
/// picks.
fn wins_task(
    spec: &Spec,
    task: &[Conjunct<TaskPart>],
    assumptions: &[AssumptionPart],
) -> Result<bool> {
    match Engine::for_task(spec, task, assumptions) {
        Engine::Explicit => Ok(wins(&Arena::for_task(spec, task, assumptions)?)),
        Engine::Symbolic => {
            let mut arena = SymArena::for_task(spec, task, assumptions)?;
            Ok(symbolic::solve::wins(&mut arena))
        }
    }
}

/// Whether the agent wins `spec` with only the task conjuncts `keep` (by index) under
/// `assumptions`.
pub(crate) fn wins_with(
    spec: &Spec,
    keep: &[usize],
    assumptions: &[AssumptionPart],
) -> Result<bool> {
    wins_task(spec, &part(spec, keep), assumptions)
}

/// The task conjuncts `keep` (by index) of `spec`, for [`Arena::for_task`].
pub(crate) fn part(spec: &Spec, keep: &[usize]) -> Vec<Conjunct<TaskPart>> {
    keep.iter().map(|&i| spec.task[i].clone()).collect()
}

/// Whether the agent wins `spec` under `assumptions`.
pub(crate) fn wins_under(spec: &Spec, assumptions: &[AssumptionPart]) -> Result<bool> {
    wins_task(spec, &spec.task, assumptions)
}

/// Whether the environment can keep `assumptions` from every position the agent can
/// lead the play to, whatever it does.
pub(crate) fn keepable_under(spec: &Spec, assumptions: &[AssumptionPart]) -> Result<bool> {
    match Engine::for_task(spec, &spec.task, assumptions) {
        Engine::Explicit => Ok(keepable(&Arena::new(spec, assumptions)?)),
        Engine::Symbolic => {
            let mut arena = SymArena::for_task(spec, &spec.task, assumptions)?;
            Ok(symbolic::keep::keepable(&mut arena))
        }
    }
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

/// The moves the agent can guarantee to its goals from the start, summed over its goal
/// tables, when it wins `spec` under `assumptions`: derive mode's measure for
/// preferring one assumption over another that serves as well.
pub(crate) fn start_cost(spec: &Spec, assumptions: &[AssumptionPart]) -> Result<Option<u64>> {
    match Engine::for_task(spec, &spec.task, assumptions) {
        Engine::Explicit => {
            let arena = Arena::new(spec, assumptions)?;
            let sol = solve(&arena);
            Ok(sol.wins.then(|| explicit_cost(&arena, &sol)))
        }
        Engine::Symbolic => {
            let mut arena = SymArena::for_task(spec, &spec.task, assumptions)?;
            let sol = symbolic::solve::solve(&mut arena);
            Ok(sol.wins.then(|| symbolic_cost(spec, &mut arena, &sol)))
        }
    }
}

/// [`start_cost`] of a won explicit game: per goal table, the highest rank among the
/// initial positions.
fn explicit_cost(arena: &Arena<'_>, sol: &crate::game::solve::Solution) -> u64 {
    let st = &sol.strategy;
    (0..st.goals())
        .map(|k| {
            arena
                .initial
                .iter()
                .map(|&p| st.rank(k, p))
                .filter(|&r| r != u32::MAX)
                .max()
                .map_or(0, u64::from)
        })
        .sum()
}

/// [`start_cost`] of a won symbolic game.
fn symbolic_cost(spec: &Spec, arena: &mut SymArena<'_>, sol: &symbolic::solve::Solution) -> u64 {
    let s0 = spec.world.initial();
    let mut total = 0u64;
    for k in 0..sol.strategy.goals() {
        let mut top = 0u64;
        for e in sol.strategy.at(k, s0) {
            if !arena.bdd.and(e.guard, arena.initial).is_false() {
                top = top.max(u64::from(e.rank));
            }
        }
        total += top;
    }
    total
}
