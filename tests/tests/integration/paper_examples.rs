//! The paper's three scenarios reproduce its stated outcomes (shared/scenarios), checked
//! on closed-loop runs against random, adversarial and cooperative environments that
//! keep the declared and derived assumptions.

use bt_tests::{cell, example, has, run, solve, STRATEGIES};

const STEPS: usize = 3000;

#[test]
fn example_1_reaches_a_and_b_then_cycles_c_e_f_never_in_b_or_c_under_alarm() {
    let spec = example("paper-example-1");
    let syn = solve(&spec);
    let derived = syn.derived_formula();
    assert!(derived.contains("GF !alarm"), "{derived}");
    // Needed only at the tick the agent enters C: the entry-only form.
    assert!(
        derived.contains("G(!alarm & !C -> X(C -> !alarm))"),
        "{derived}"
    );
    assert!(
        !derived.contains("G !alarm"),
        "must not assume the alarm is never on: {derived}"
    );
    for strategy in STRATEGIES {
        for seed in 0..3 {
            let trace = run(&spec, &syn, strategy, STEPS, seed);
            let alarm_hits = trace
                .iter()
                .filter(|t| t.env_true.iter().any(|e| e == "alarm"))
                .count();
            if strategy != bt_synth::simulate::Strategy::Cooperative {
                assert!(
                    alarm_hits > 0,
                    "{strategy:?}: the environment never raised the alarm"
                );
            }
            for t in &trace {
                assert!(
                    !has(&spec, t.state, "obstacle"),
                    "{strategy:?} seed {seed}: in an obstacle at {t:?}"
                );
                let alarm = t.env_true.iter().any(|e| e == "alarm");
                assert!(
                    !(alarm && (has(&spec, t.state, "B") || has(&spec, t.state, "C"))),
                    "{strategy:?} seed {seed}: in B or C while alarm holds at {t:?}"
                );
            }
            let first = |p: &str| trace.iter().position(|t| has(&spec, t.state, p));
            let (a, b) = (
                first("A").expect("reaches A"),
                first("B").expect("reaches B"),
            );
            assert!(a < b, "A is pursued first");
            // After B, the rooms C, E, F come in turn, again and again.
            let mut visits: Vec<&str> = Vec::new();
            for t in &trace[b..] {
                if let Some(room) = ["C", "E", "F"].into_iter().find(|r| has(&spec, t.state, r)) {
                    if visits.last() != Some(&room) {
                        visits.push(room);
                    }
                }
            }
            assert!(
                visits.len() >= 30,
                "{strategy:?} seed {seed}: only {visits:?}"
            );
            for (i, room) in visits.iter().enumerate() {
                assert_eq!(
                    *room,
                    ["C", "E", "F"][i % 3],
                    "{strategy:?} seed {seed}: visits {visits:?}"
                );
            }
        }
    }
}

#[test]
fn example_2_takes_the_left_one_way_cell_and_never_enters_the_right_area() {
    let spec = example("paper-example-2");
    let syn = solve(&spec);
    assert_eq!(syn.derived_formula(), "true");
    let left_gate = cell(&spec, 9, 6);
    let right_gate = cell(&spec, 9, 19);
    for strategy in STRATEGIES {
        let trace = run(&spec, &syn, strategy, STEPS, 7);
        let p1 = trace
            .iter()
            .position(|t| has(&spec, t.state, "p1"))
            .expect("visits p1");
        let gate = trace
            .iter()
            .position(|t| t.state == left_gate)
            .expect("takes the left one-way cell");
        assert!(p1 < gate);
        assert!(
            trace.iter().all(|t| t.state != right_gate),
            "never takes the right one-way cell"
        );
        for t in &trace {
            let (row, col) = (t.state as usize / 26, t.state as usize % 26);
            assert!(
                !(row <= 8 && col >= 13),
                "entered the right-hand area at {t:?}"
            );
        }
        // From the gate on: always p2 after entering, and p3 and p4 in alternation.
        let inside = trace[gate..]
            .iter()
            .position(|t| has(&spec, t.state, "p2"))
            .expect("enters p2")
            + gate;
        assert!(
            trace[inside..].iter().all(|t| has(&spec, t.state, "p2")),
            "FG p2"
        );
        let mut visits: Vec<&str> = Vec::new();
        for t in &trace[inside..] {
            if let Some(room) = ["p3", "p4"].into_iter().find(|r| has(&spec, t.state, r)) {
                if visits.last() != Some(&room) {
                    visits.push(room);
                }
            }
        }
        assert!(visits.len() >= 20, "{visits:?}");
        assert!(visits.windows(2).all(|w| w[0] != w[1]));
    }
}

/// Check one Example 3 run: reaches p3 through the trap cell `(8, trap_col)` only, waits
/// at the cell below it while warned, and never stands in a trap that was announced.
fn example_3_run(name: &str, trap_col: usize, other_col: usize) {
    let spec = example(name);
    let syn = solve(&spec);
    let (warning, sb) = if trap_col == 2 {
        ("warning1", cell(&spec, 9, 2))
    } else {
        ("warning2", cell(&spec, 9, 23))
    };
    for strategy in STRATEGIES {
        for seed in 0..3 {
            let trace = run(&spec, &syn, strategy, 400, seed);
            let goal = trace
                .iter()
                .position(|t| has(&spec, t.state, "p3"))
                .unwrap_or_else(|| panic!("{name} {strategy:?}: never reaches p3"));
            assert!(
                trace[..goal]
                    .iter()
                    .any(|t| t.state == cell(&spec, 8, trap_col)),
                "{name}: takes the corridor of column {trap_col}"
            );
            assert!(
                trace.iter().all(|t| t.state != cell(&spec, 8, other_col)),
                "{name}: never takes the other corridor"
            );
            for w in trace.windows(2) {
                let warned = w[0].env_true.iter().any(|e| e == warning);
                if w[0].state == sb && warned {
                    assert_eq!(
                        w[0].action, "stay",
                        "{name}: waits below the trap while warned: {:?}",
                        w[0]
                    );
                }
                for (wn, trap) in [("warning1", "trap1"), ("warning2", "trap2")] {
                    let announced = w[0].env_true.iter().any(|e| e == wn);
                    assert!(
                        !(announced && has(&spec, w[1].state, trap)),
                        "{name}: in {trap} after {wn}: {w:?}"
                    );
                }
            }
            assert!(
                trace
                    .iter()
                    .any(|t| t.state == sb && t.env_true.iter().any(|e| e == warning))
                    || strategy != bt_synth::simulate::Strategy::Adversarial,
                "{name}: the adversary never made the agent wait"
            );
        }
    }
}

#[test]
fn example_3_with_no_declared_assumption_derives_one_corridor_and_names_the_other() {
    let syn = solve(&example("paper-example-3"));
    assert_eq!(syn.derived_formula(), "GF !warning1");
    assert_eq!(syn.alternatives, vec!["GF !warning2".to_string()]);
    example_3_run("paper-example-3", 2, 23);
}

#[test]
fn example_3_left_declared_derives_nothing_and_takes_the_left_corridor() {
    let syn = solve(&example("paper-example-3-left"));
    assert_eq!(syn.derived_formula(), "true");
    example_3_run("paper-example-3-left", 2, 23);
}

#[test]
fn example_3_right_declared_derives_nothing_and_takes_the_right_corridor() {
    let syn = solve(&example("paper-example-3-right"));
    assert_eq!(syn.derived_formula(), "true");
    example_3_run("paper-example-3-right", 23, 2);
}

#[test]
fn trees_are_small_control_nodes_grow_with_the_formula_not_the_world() {
    let syn = solve(&example("paper-example-1"));
    assert!(
        syn.tree.control_nodes() < 40,
        "{}",
        syn.tree.control_nodes()
    );
}
