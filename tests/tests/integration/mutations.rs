//! The verifier catches wrong trees: each test takes a synthesized tree that verifies,
//! breaks it in one way that makes it truly wrong (a move that always waits, a dropped
//! guard, a reactive BT4, a move into an obstacle, a missing flag set, a guard made
//! `true`), and asserts the verifier reports a counterexample naming the conjunct that
//! breaks. A checker that says "verified" to everything fails every test here.

use std::path::{Path, PathBuf};

use bt_synth::ltl::{BoolExpr, Prop};
use bt_synth::tree::{Action, Node, NodeId};
use bt_synth::verify::Verdict;
use bt_synth::Spec;
use bt_synth::Tree;
use bt_synth::{synthesize, Synthesis};

fn example(name: &str) -> PathBuf {
    Path::new(bt_examples::SPEC_DIR).join(name)
}

fn test_spec(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("specs")
        .join(name)
}

/// A spec, its synthesized tree, and a check that the tree verifies as synthesized.
fn synthesized(path: &Path) -> (Spec, Synthesis) {
    let spec = Spec::load(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let syn = synthesize(&spec).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let v = bt_synth::verify::verify_synthesis(&spec, &syn).unwrap();
    assert!(
        v.is_verified(),
        "the unmutated tree must verify: {}",
        v.summary()
    );
    (spec, syn)
}

/// Verify `tree` (a mutation of `syn.tree`) and assert it violates `conjunct` first.
fn assert_violates(spec: &Spec, syn: &Synthesis, tree: &Tree, conjunct: &str) {
    assert_ne!(tree, &syn.tree, "the mutation changed nothing");
    let v =
        bt_synth::verify::verify(spec, tree, &bt_synth::verify::assumptions_of(spec, syn)).unwrap();
    println!("{}: {}", spec.source.name, v.summary());
    match &v {
        Verdict::Counterexample { counterexample, .. } => {
            assert_eq!(counterexample.conjunct, conjunct, "{}", v.summary());
            assert!(counterexample.complete, "a full lasso: {}", v.summary());
        }
        other => panic!("expected a counterexample to `{conjunct}`, got {other:?}"),
    }
}

/// The control node labelled `label`.
fn labelled(tree: &Tree, label: &str) -> NodeId {
    let found = tree.nodes.iter().position(|n| match n {
        Node::Sequence { label: l, .. } | Node::Fallback { label: l, .. } => l == label,
        _ => false,
    });
    found.unwrap_or_else(|| panic!("no node labelled {label:?}")) as NodeId
}

fn children_mut(tree: &mut Tree, id: NodeId) -> &mut Vec<NodeId> {
    match &mut tree.nodes[id as usize] {
        Node::Sequence { children, .. } | Node::Fallback { children, .. } => children,
        _ => panic!("node {id} is a leaf"),
    }
}

/// The index of the move table called `name`, or of its table for runs with no flag set
/// (where the strategy also depends on flags, a move has one table per flag pattern).
fn move_named(tree: &Tree, name: &str) -> usize {
    let unflagged = format!("{name} (no flag)");
    tree.moves
        .iter()
        .position(|m| m.name == name || m.name == unflagged)
        .unwrap_or_else(|| panic!("no move table {name:?}"))
}

/// An action available at `s` that leads to a state labelled (or not) with `prop`.
fn action_to(spec: &Spec, s: u32, prop: &str, labelled: bool) -> u8 {
    let bit = spec.symbols.agent.iter().position(|p| p == prop).unwrap();
    let obstacle = spec.symbols.agent.iter().position(|p| p == "obstacle");
    spec.world
        .moves(s)
        .find(|&(_, t)| {
            let l = spec.world.label(t);
            let not_wall = obstacle.is_none_or(|o| l >> o & 1 == 0) || prop == "obstacle";
            t != s && (l >> bit & 1 == 1) == labelled && not_wall
        })
        .map(|(a, _)| a)
        .unwrap_or_else(|| panic!("no such action at {}", spec.world.state_name(s)))
}

// Paper example 1.

/// Every entry of the move table `name` made a wait: the move never gets anywhere.
fn always_wait(t: &mut Tree, name: &str) {
    let m = move_named(t, name);
    for e in &mut t.moves[m].entries {
        if e.action != bt_synth::tree::Entry::NONE {
            e.action = bt_synth::world::STAY;
        }
    }
}

#[test]
fn a_move_that_always_waits_never_reaches_c() {
    let (spec, syn) = synthesized(&example("paper-example-1.toml"));
    let mut t = syn.tree.clone();
    always_wait(&mut t, "Move to C");
    // Stuck in B after `F B`, the agent is there when the alarm rises (the derived race
    // assumption covers only the tick it enters B) before `GF C` is seen to fail.
    assert_violates(&spec, &syn, &t, "G(alarm -> !B)");
}

#[test]
fn a_reach_fallback_tried_move_first_keeps_returning() {
    // ?(Move to A, met, A*): after A the move runs before the flag is consulted.
    let (spec, syn) = synthesized(&example("paper-example-1.toml"));
    let mut t = syn.tree.clone();
    let id = labelled(&t, "BT2: F A");
    children_mut(&mut t, id).rotate_right(1);
    assert_violates(&spec, &syn, &t, "F B");
}

#[test]
fn a_reactive_bt4_starves_the_later_goals() {
    let (spec, syn) = synthesized(&example("paper-example-1.toml"));
    let mut t = syn.tree.clone();
    let id = labelled(&t, "BT4: steady cycle");
    if let Node::Sequence { memory, .. } = &mut t.nodes[id as usize] {
        assert!(*memory, "BT4 is a memory sequence as synthesized");
        *memory = false;
    }
    assert_violates(&spec, &syn, &t, "GF E");
}

#[test]
fn a_dropped_guard_enters_c_during_the_alarm() {
    // The first slot of `Move to C` enters C only while !alarm; without its guard the
    // agent walks in whatever the alarm.
    let (spec, syn) = synthesized(&example("paper-example-1.toml"));
    let mut t = syn.tree.clone();
    let mov = labelled(&t, "Move to C");
    let slot = children_mut(&mut t, mov)[0];
    children_mut(&mut t, slot).remove(0);
    assert_violates(&spec, &syn, &t, "G(alarm -> !C)");
}

#[test]
fn a_guard_made_true_enters_b_during_the_alarm() {
    let (spec, syn) = synthesized(&example("paper-example-1.toml"));
    let mut t = syn.tree.clone();
    let alarm = BoolExpr::Prop(Prop::Env(0)).not();
    let g = t
        .guards
        .iter()
        .position(|g| *g == alarm)
        .expect("a `!alarm` guard");
    t.guards[g] = BoolExpr::Const(true);
    // B comes before C on every run, so its race is the first violation.
    assert_violates(&spec, &syn, &t, "G(alarm -> !B)");
}

#[test]
fn a_move_redirected_into_a_wall_breaks_the_safety_part() {
    let (spec, syn) = synthesized(&example("paper-example-1.toml"));
    let mut t = syn.tree.clone();
    let s0 = spec.world.initial();
    let m = move_named(&t, "Move to A");
    let ranks = t.moves[m].ranks as usize;
    let wall = action_to(&spec, s0, "obstacle", true);
    let entry = &mut t.moves[m].entries[s0 as usize * ranks];
    assert_ne!(entry.action, wall);
    entry.action = wall;
    assert_violates(&spec, &syn, &t, "G !obstacle");
}

#[test]
fn a_missing_flag_set_returns_to_a_forever() {
    // →(A, set A*) without the set: once the agent leaves A, BT2 sends it back.
    let (spec, syn) = synthesized(&example("paper-example-1.toml"));
    let mut t = syn.tree.clone();
    let monitor = labelled(&t, "monitor F A");
    let met = t.children(monitor)[0];
    let set = children_mut(&mut t, met);
    assert_eq!(set.len(), 2);
    set.pop();
    assert_violates(&spec, &syn, &t, "F B");
}

// Paper example 2.

#[test]
fn example_2_without_the_p1_flag_never_settles_in_p2() {
    let (spec, syn) = synthesized(&example("paper-example-2.toml"));
    let mut t = syn.tree.clone();
    let monitor = labelled(&t, "monitor F p1");
    let met = t.children(monitor)[0];
    children_mut(&mut t, met).pop();
    assert_violates(&spec, &syn, &t, "FG p2");
}

#[test]
fn example_2_with_a_reactive_bt4_never_reaches_p4() {
    let (spec, syn) = synthesized(&example("paper-example-2.toml"));
    let mut t = syn.tree.clone();
    let id = labelled(&t, "BT4: steady cycle");
    if let Node::Sequence { memory, .. } = &mut t.nodes[id as usize] {
        *memory = false;
    }
    assert_violates(&spec, &syn, &t, "GF p4");
}

// Paper example 3.

#[test]
fn example_3_with_guards_made_true_steps_into_the_trap() {
    for name in ["paper-example-3-left.toml", "paper-example-3.toml"] {
        let (spec, syn) = synthesized(&example(name));
        let mut t = syn.tree.clone();
        for g in &mut t.guards {
            *g = BoolExpr::Const(true);
        }
        assert_violates(&spec, &syn, &t, "G(warning1 -> X !trap1)");
    }
}

#[test]
fn example_3_always_waiting_never_passes_the_trap() {
    let (spec, syn) = synthesized(&example("paper-example-3.toml"));
    let mut t = syn.tree.clone();
    always_wait(&mut t, "Move to p3");
    assert_violates(&spec, &syn, &t, "F p3");
}

// Hand-written specs.

#[test]
fn a_response_without_its_pending_flag_is_never_served() {
    let (spec, syn) = synthesized(&test_spec("response.toml"));
    let mut t = syn.tree.clone();
    let trig = labelled(&t, "triggered");
    let seq = children_mut(&mut t, trig);
    assert!(matches!(
        syn.tree.nodes[seq[1] as usize],
        Node::Action(Action::SetFlag(_))
    ));
    seq.pop();
    assert_violates(&spec, &syn, &t, "G(req -> F A)");
}

#[test]
fn a_response_with_a_reactive_bt4_starves_the_recurrence() {
    // With `req` held forever a reactive BT4 serves A on every tick it can.
    let (spec, syn) = synthesized(&test_spec("response.toml"));
    let mut t = syn.tree.clone();
    let id = labelled(&t, "BT4: steady cycle");
    if let Node::Sequence { memory, .. } = &mut t.nodes[id as usize] {
        *memory = false;
    }
    assert_violates(&spec, &syn, &t, "GF B");
}

#[test]
fn an_invariance_broken_by_a_shortcut() {
    // From the start, step onto the top row (not H) instead of the bottom one.
    let (spec, syn) = synthesized(&test_spec("invariance.toml"));
    let mut t = syn.tree.clone();
    let s0 = spec.world.initial();
    let m = move_named(&t, "Move to B");
    let ranks = t.moves[m].ranks as usize;
    let shortcut = action_to(&spec, s0, "H", false);
    t.moves[m].entries[s0 as usize * ranks].action = shortcut;
    assert_violates(&spec, &syn, &t, "G(stop -> G H)");
}

#[test]
fn an_explicit_world_tree_with_guards_made_true() {
    let (spec, syn) = synthesized(&test_spec("explicit.toml"));
    let mut t = syn.tree.clone();
    for g in &mut t.guards {
        *g = BoolExpr::Const(true);
    }
    assert_violates(&spec, &syn, &t, "G(busy -> X !goal)");
}
