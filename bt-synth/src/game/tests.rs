//! The solver on games small enough to solve by hand: each expected winning region,
//! rank, doomed set and keepability below was worked out on paper from the game's
//! rules (`game/mod.rs`, docs/design.md "The game" and "Exactness"), not read off the
//! solver. Positions are written `m<bits> <state> <valuation>`, the monitor part only
//! where the game has monitor bits and the valuation only where it has valuations.

use crate::game::arena::Arena;
use crate::game::keep::{env_wins, keepable};
use crate::game::solve::{solve, winning_region};
use crate::ltl::AssumptionPart;
use crate::source::Source;
use crate::spec::Spec;

/// Valuation numbers of a game over one environment proposition.
const LOW: usize = 0;
const HIGH: usize = 1;

/// A spec with the given task, environment, assumptions and `[world]` table (strict
/// mode: these tests ask the game, not derive mode).
fn load(task: &str, env: &[&str], assumptions: &[&str], world: &str) -> Spec {
    let text = format!(
        "task = {task:?}\nenvironment = {env:?}\nassumptions = {assumptions:?}\nmode = \"strict\"\n{world}"
    );
    Spec::parse(Source::new("case.toml", text)).expect("the case loads")
}

fn declared(spec: &Spec) -> Vec<AssumptionPart> {
    spec.assumptions.iter().map(|a| a.kind.clone()).collect()
}

fn game(spec: &Spec) -> Arena<'_> {
    Arena::new(spec, &declared(spec)).expect("the game builds")
}

/// An explicit `[world]` table: `moves` are `(from, action, to)` (the actions in order
/// of first use; `stay` is implicit), `labels` are `(state, proposition)`. Derive
/// mode's hand-mined tests (`synth/tests.rs`) use it too.
fn explicit(
    states: &[&str],
    initial: &str,
    moves: &[(&str, &str, &str)],
    labels: &[(&str, &str)],
) -> String {
    let mut actions: Vec<&str> = Vec::new();
    for &(_, a, _) in moves {
        if !actions.contains(&a) {
            actions.push(a);
        }
    }
    let moves: Vec<String> = moves
        .iter()
        .map(|(f, a, t)| format!("{{ from = {f:?}, action = {a:?}, to = {t:?} }}"))
        .collect();
    let labels: String = labels
        .iter()
        .map(|(s, p)| format!("{s} = [{p:?}]\n"))
        .collect();
    format!(
        "[world]\nkind = \"explicit\"\nstates = {states:?}\nactions = {actions:?}\ninitial = {initial:?}\ntransitions = [{}]\n[world.labels]\n{labels}",
        moves.join(", ")
    )
}

/// The index of the state called `name`.
fn state(spec: &Spec, name: &str) -> u32 {
    (0..spec.world.num_states() as u32)
        .find(|&s| spec.world.state_name(s) == name)
        .expect("a state of the world")
}

/// Position `p` as `m<bits> <state> <literals>`.
fn show(g: &Arena<'_>, spec: &Spec, p: usize) -> String {
    let (m, s, e) = g.decode(p);
    let mut out = if g.nm > 1 {
        format!("m{m} ")
    } else {
        String::new()
    };
    out += &spec.world.state_name(s);
    let mentioned = g.space.valuation(g.nv - 1);
    let value = g.space.valuation(e);
    for (i, name) in spec.symbols.env.iter().enumerate() {
        if mentioned >> i & 1 == 1 {
            out += if value >> i & 1 == 1 { " " } else { " !" };
            out += name;
        }
    }
    out
}

/// The positions where `holds`, in position order.
fn region(g: &Arena<'_>, spec: &Spec, holds: impl Fn(usize) -> bool) -> Vec<String> {
    (0..g.num_positions())
        .filter(|&p| holds(p))
        .map(|p| show(g, spec, p))
        .collect()
}

/// A chain `s0 -go-> s1 -go-> s2 (p)`, and `s0 -trap-> s3`, a state with no way to `p`.
fn chain(initial: &str) -> String {
    explicit(
        &["s0", "s1", "s2", "s3"],
        initial,
        &[("s0", "go", "s1"), ("s1", "go", "s2"), ("s0", "trap", "s3")],
        &[("s2", "p")],
    )
}

/// `s0 (p)`, `s1 -go-> s0` and `s2 -go-> s1`, starting in s2: s0 can stay in p, s1 can
/// move into it, s2 only into s1 (not p).
pub(crate) fn cornered() -> String {
    explicit(
        &["s0", "s1", "s2"],
        "s2",
        &[("s1", "go", "s0"), ("s2", "go", "s1")],
        &[("s0", "p")],
    )
}

/// `s0 <-go/back-> s1`, with `s1` labelled `label`: one step each way.
pub(crate) fn pair(label: &str) -> String {
    explicit(
        &["s0", "s1"],
        "s0",
        &[("s0", "go", "s1"), ("s1", "back", "s0")],
        &[("s1", label)],
    )
}

/// `s0 <-go/back-> s1` and `s0 -trap-> s2`, a dead end, with the given labels.
fn detour(labels: &[(&str, &str)]) -> String {
    explicit(
        &["s0", "s1", "s2"],
        "s0",
        &[
            ("s0", "go", "s1"),
            ("s1", "back", "s0"),
            ("s0", "trap", "s2"),
        ],
        labels,
    )
}

#[test]
fn reach_ranks_count_the_moves_to_the_goal() {
    let spec = load("F p", &[], &[], &chain("s0"));
    let g = game(&spec);
    // One monitor bit (`F p` met), no valuations: 2 x 4 positions.
    assert_eq!((g.nm, g.ns, g.nv), (2, 4, 1));
    let sol = solve(&g);
    assert_eq!(
        region(&g, &spec, |p| sol.win[p]),
        // Bit clear: s0 and s1 lie on the chain to s2, s2 sets the bit after a stay, s3
        // has no way out; bit set: the task is met whatever comes.
        ["m0 s0", "m0 s1", "m0 s2", "m1 s0", "m1 s1", "m1 s2", "m1 s3"]
    );
    let (s0, s1, s2) = (state(&spec, "s0"), state(&spec, "s1"), state(&spec, "s2"));
    let rank = |m, s| sol.strategy.rank(0, g.pos(m, s, 0));
    // s1 is one move from p, s0 two.
    assert_eq!((rank(0, s1), rank(0, s0)), (1, 2));
    // The bit is set on arrival, so at s2 with it clear one step (a stay) still remains.
    assert_eq!(rank(0, s2), 1);
    // Once met, there is nothing left to do.
    assert_eq!(rank(1, s0), 0);
    // The moves along the chain are `go` (action 1; 0 is `stay`), never `trap`.
    assert_eq!(sol.strategy.act(0, g.pos(0, s0, 0)), 1);
    assert_eq!(sol.strategy.act(0, g.pos(0, s1, 0)), 1);
    // The start is s0 with the bit clear (s0 is not p), and it is won.
    assert_eq!(g.initial, [g.pos(0, s0, 0)]);
    assert!(sol.wins);

    // Started in s3, p is out of reach.
    let spec = load("F p", &[], &[], &chain("s3"));
    assert!(!solve(&game(&spec)).wins);
}

#[test]
fn safety_avoids_the_bad_states() {
    let world = explicit(
        &["s0", "s1", "s2"],
        "s0",
        &[("s0", "go", "s1"), ("s0", "side", "s2"), ("s1", "go", "s0")],
        &[("s1", "bad")],
    );
    let spec = load("G !bad", &[], &[], &world);
    let g = game(&spec);
    let sol = solve(&g);
    // `stay` keeps s0 and s2 safe for ever; s1 is lost as it stands, though it could leave.
    assert_eq!(region(&g, &spec, |p| sol.win[p]), ["s0", "s2"]);
    assert!(sol.wins);
}

#[test]
fn next_response_with_an_environmental_trigger() {
    let spec = load("G(q -> X p)", &["q"], &[], &cornered());
    let g = game(&spec);
    assert_eq!((g.nm, g.nv), (1, 2));
    let sol = solve(&g);
    assert_eq!(
        region(&g, &spec, |p| sol.win[p]),
        // s0 stays in p and s1 steps into it whenever q asks; s2 with q has no move into
        // p, and s2 without q wins by stepping to s1 before q can rise there.
        ["s0 !q", "s0 q", "s1 !q", "s1 q", "s2 !q"]
    );
    let s2 = state(&spec, "s2");
    // At s2 without q, a stay would let q rise at s2: only `go` wins.
    assert_eq!(sol.strategy.act(0, g.pos(0, s2, LOW)), 1);
    // The start is s2 with either valuation: the environment may start with q.
    assert!(!sol.wins);
}

#[test]
fn race_against_an_environmental_trigger() {
    // s1 (r) can step back to s0; s2 (r) is a dead end.
    let world = detour(&[("s1", "r"), ("s2", "r")]);
    let spec = load("G(q -> !r)", &["q"], &[], &world);
    let g = game(&spec);
    let sol = solve(&g);
    assert_eq!(
        region(&g, &spec, |p| sol.win[p]),
        // r with q is the violation itself; s1 without q leaves before q can rise, s2
        // without q cannot leave, and q may rise at the next tick.
        ["s0 !q", "s0 q", "s1 !q"]
    );
    let s1 = state(&spec, "s1");
    // In r without q the only safe move is out of r: `back` (action 2), not a stay.
    assert_eq!(sol.strategy.act(0, g.pos(0, s1, LOW)), 2);
}

#[test]
fn gr1_visits_both_goals_around_a_cycle() {
    let world = explicit(
        &["sa", "sb", "sc", "sd"],
        "sa",
        &[
            ("sa", "go", "sb"),
            ("sb", "go", "sc"),
            ("sc", "go", "sa"),
            ("sa", "trap", "sd"),
        ],
        &[("sa", "a"), ("sb", "b")],
    );
    let spec = load("GF a & GF b", &[], &[], &world);
    let g = game(&spec);
    assert_eq!((g.nm, g.nv, g.goals.len()), (1, 1, 2));
    let sol = solve(&g);
    // The cycle visits both; sd, entered by `trap`, visits neither again.
    assert_eq!(region(&g, &spec, |p| sol.win[p]), ["sa", "sb", "sc"]);
    assert!(sol.wins);
    let at = |s| g.pos(0, state(&spec, s), 0);
    let ranks = |k| {
        ["sa", "sb", "sc"]
            .map(|s| sol.strategy.rank(k, at(s)))
            .to_vec()
    };
    // Toward a: sa is there, sc one step before it, sb two.
    assert_eq!(ranks(0), [0, 2, 1]);
    // Toward b: sb is there, sa one step before it, sc two.
    assert_eq!(ranks(1), [1, 0, 2]);
    // On the way to b, sa takes `go`, not `trap`.
    assert_eq!(sol.strategy.act(1, at("sa")), 1);
    // sd is never won.
    assert_eq!(sol.strategy.rank(0, at("sd")), u32::MAX);
}

#[test]
fn gr1_waits_on_a_declared_recurrence() {
    // g may be entered only while e is low; the environment can hold e high for ever.
    let task = "GF g & G(e -> X !g)";
    let spec = load(task, &["e"], &[], &pair("g"));
    let sol = solve(&game(&spec));
    // With e high for ever s0 can never move and s1 must leave: nothing is won.
    assert_eq!(sol.win.ones().count(), 0);
    assert!(!sol.wins);

    let spec = load(task, &["e"], &["GF !e"], &pair("g"));
    let g = game(&spec);
    // Every valuation serves `GF !e` after every move: no obligation goal, only `GF g`.
    assert_eq!(g.goals.len(), 1);
    let sol = solve(&g);
    // The agent waits in s0 for e to fall, steps into g, and steps out when e rises.
    assert_eq!(
        region(&g, &spec, |p| sol.win[p]),
        ["s0 !e", "s0 e", "s1 !e", "s1 e"]
    );
    assert!(sol.wins);
    let (s0, s1) = (state(&spec, "s0"), state(&spec, "s1"));
    let rank = |s, e| sol.strategy.rank(0, g.pos(0, s, e));
    // At g already; one step from s0 with e low; and the wait above that step.
    assert_eq!(
        [rank(s1, LOW), rank(s1, HIGH), rank(s0, LOW), rank(s0, HIGH)],
        [0, 0, 1, 2]
    );
    // The wait is a stay (moving into g under e is not a legal move); e low: `go`.
    assert_eq!(sol.strategy.act(0, g.pos(0, s0, HIGH)), 0);
    assert_eq!(sol.strategy.act(0, g.pos(0, s0, LOW)), 1);
}

#[test]
fn cobuchi_stays_in_p_for_good() {
    let world = detour(&[("s1", "p")]);
    let spec = load("FG p", &[], &[], &world);
    let g = game(&spec);
    let sol = solve(&g);
    // s0 steps into p and stays; s2 has no way into p.
    assert_eq!(region(&g, &spec, |p| sol.win[p]), ["s0", "s1"]);
    assert_eq!(sol.strategy.act(0, g.pos(0, state(&spec, "s0"), 0)), 1);
}

#[test]
fn cobuchi_needs_a_persistence_not_a_recurrence() {
    // e pushes the agent out of p at the next tick.
    let task = "FG g & G(e -> X !g)";
    for assumptions in [&[][..], &["GF !e"]] {
        let spec = load(task, &["e"], assumptions, &pair("g"));
        let sol = solve(&game(&spec));
        // Raising e at every visit to g (and, under `GF !e`, lowering it in s0) drives the
        // agent out of g infinitely often while keeping the assumptions.
        assert_eq!(sol.win.ones().count(), 0, "{assumptions:?}");
    }
}

#[test]
fn fg_escape_wins_where_the_environment_can_only_keep_it_by_losing() {
    // Under `FG !e` the environment either lets e rise infinitely often (the escape:
    // the agent wins) or eventually keeps it low, and then the agent stays in g.
    let spec = load("FG g & G(e -> X !g)", &["e"], &["FG !e"], &pair("g"));
    let g = game(&spec);
    // `!e` is always a legal answer: nothing is doomed.
    assert!(g.doomed.iter().all(|&d| !d));
    let sol = solve(&g);
    assert_eq!(
        region(&g, &spec, |p| sol.win[p]),
        ["s0 !e", "s0 e", "s1 !e", "s1 e"]
    );
    assert!(sol.wins);
    // The environment keeps `FG !e` by holding e low whatever the agent does.
    assert!(keepable(&g));
}

/// `tests/regressions/doomed-by-a-persistence-it-cannot-keep.toml`'s world with the given
/// assumptions.
fn persistence_world(assumptions: &[&str]) -> Spec {
    let world = explicit(
        &["s0", "s1"],
        "s0",
        &[("s0", "go", "s1"), ("s1", "go", "s1")],
        &[("s1", "r1")],
    );
    load("F r1", &["e"], assumptions, &world)
}

#[test]
fn a_persistence_it_cannot_keep_dooms_the_environment() {
    let spec = persistence_world(&["FG !e", "G(e -> X e)"]);
    let g = game(&spec);
    // Once e is high, `G(e -> X e)` keeps it high for ever and `FG !e` fails whatever
    // happens: exactly the positions with e high are doomed, in both states.
    assert_eq!(
        region(&g, &spec, |p| g.doomed[p % (g.ns * g.nv)]),
        ["m0 s0 e", "m0 s1 e", "m1 s0 e", "m1 s1 e"]
    );
    let sol = solve(&g);
    // Doomed positions are won; with e low, `go` reaches r1 or e rises and dooms the
    // environment; with `F r1` met nothing is left: every position is won.
    assert_eq!(sol.win.ones().count(), g.num_positions());
    // Both starts (the environment picks e at the start) are won, the one with e high
    // only because the environment doomed itself there.
    let s0 = state(&spec, "s0");
    assert_eq!(g.initial, [g.pos(0, s0, LOW), g.pos(0, s0, HIGH)]);
    assert!(sol.wins);
    // Starting with e low and holding it keeps both assumptions.
    assert!(keepable(&g));

    // Either assumption alone can be kept from anywhere: e may stay high under
    // `G(e -> X e)`, and may fall at any time under `FG !e`.
    for one in ["G(e -> X e)", "FG !e"] {
        let spec = persistence_world(&[one]);
        assert!(game(&spec).doomed.iter().all(|&d| !d), "{one}");
    }
}

#[test]
fn keepable_when_one_valuation_serves_for_ever() {
    let spec = load("F g", &["e"], &["GF e"], &pair("g"));
    let g = game(&spec);
    // Holding e high for ever keeps `GF e` wherever the agent goes.
    assert!(keepable(&g));
    assert!(env_wins(&g).iter().all(|&w| w));
    assert!(g.doomed.iter().all(|&d| !d));
}

#[test]
fn contradictory_transitions_doom_a_raised_proposition() {
    let both = ["G(e -> X e)", "G(e -> X !e)"];
    let spec = load("F g", &["e"], &both, &pair("g"));
    let g = game(&spec);
    // After e nothing is allowed; with e low, e can stay low for ever.
    assert_eq!(
        region(&g, &spec, |p| g.doomed[p % (g.ns * g.nv)]),
        ["m0 s0 e", "m0 s1 e", "m1 s0 e", "m1 s1 e"]
    );
    // So the environment keeps them by starting low and staying low.
    assert!(keepable(&g));

    let spec = load("F g", &["e"], &[both[0], both[1], "GF e"], &pair("g"));
    let g = game(&spec);
    // `GF e` must raise e some time, after which no valuation is allowed: doomed
    // everywhere, and no start lets the environment keep its assumptions.
    assert!(g.doomed.iter().all(|&d| d));
    assert!(!keepable(&g));
    // The game alone excuses the agent at every doomed start; keepability is what tells
    // such a set apart.
    assert!(solve(&g).wins);
}

#[test]
fn keepable_asks_every_move_of_the_world_env_wins_only_the_legal_ones() {
    // `G(e -> X !r)` constrains the agent's next state: after e, the environment has no
    // answer if the agent moves into r (s1).
    let world = pair("r");
    let spec = load("GF r", &["e"], &["GF e", "G(e -> X !r)"], &world);
    let g = game(&spec);
    // Against every move of the world: e, needed again and again, lets the agent step
    // into r (from s0 by `go`, from s1 by staying) and leave the environment no answer.
    assert!(!keepable(&g));
    // Against the game's agent, which may not take such a move: e is always safe to
    // raise, and every position is the environment's.
    assert!(env_wins(&g).iter().all(|&w| w));
    // For the same reason the agent can never enter r under e, so `GF r` is lost:
    // e high for ever keeps it out (and keeps the assumptions).
    assert_eq!(winning_region(&g).ones().count(), 0);

    // Started in a state with no move into r, the environment raises e at every tick.
    let world = explicit(
        &["s0", "s1", "s2"],
        "s2",
        &[("s0", "go", "s1"), ("s1", "back", "s0")],
        &[("s1", "r")],
    );
    let spec = load("GF r", &["e"], &["GF e", "G(e -> X !r)"], &world);
    assert!(keepable(&game(&spec)));
}

#[test]
fn the_agent_may_not_win_by_dooming_the_environment() {
    let text = include_str!("../../../tests/regressions/agent-may-not-win-by-dooming.toml");
    let spec = Spec::parse(Source::new("agent-may-not-win-by-dooming.toml", text)).unwrap();
    let g = game(&spec);
    // The grid row `Sa#b`: states (0,0) S, (0,1) a (ra), (0,2) # (obstacle), (0,3) b
    // (rb); `e` is not mentioned, and `F rb` has a bit.
    assert_eq!((g.nm, g.ns, g.nv), (2, 4, 1));
    // Parking in `a` is always possible, so no valuation of the environment can keep
    // `GF !ra` for it: the agent owes it visits to a state outside `ra`.
    assert_eq!(g.goals.len(), 2);
    assert!(g.doomed.iter().all(|&d| !d));
    let sol = solve(&g);
    assert_eq!(
        region(&g, &spec, |p| sol.win[p]),
        // rb lies beyond the obstacle: only the position at b itself (the bit set by a
        // stay) is won with the bit clear. Parked in `a` the agent would break `GF !ra`,
        // which a plain GR(1) solver counts as its win; here it is not one. With `F rb`
        // met, every safe state can reach S or b and stay there.
        ["m0 (0,3)", "m1 (0,0)", "m1 (0,1)", "m1 (0,3)"]
    );
    assert!(!sol.wins);
    // The environment can keep `GF !ra` nowhere: an agent parked in `a` breaks it.
    assert!(env_wins(&g).iter().all(|&w| !w));
    assert!(!keepable(&g));
}
