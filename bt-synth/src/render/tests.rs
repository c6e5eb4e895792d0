//! The pictures parse as XML, and what they draw is what they were given: the path's
//! points are the run's states' centres in order, a lasso's stem and cycle are the
//! prefix and the cycle, every tree node is drawn once.

use std::path::PathBuf;

use super::*;
use crate::simulate::{simulate, Strategy};
use crate::synth::synthesize;
use crate::verify::{assumptions_of, verify};
use crate::{Source, Spec};

fn example(file: &str) -> Spec {
    let path = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../examples/specs")).join(file);
    Spec::load(&path).unwrap()
}

/// The centre of each state as the world picture says: from the grid's geometry, or
/// each graph node's circle.
fn centres(doc: &roxmltree::Document, spec: &Spec) -> Vec<(f64, f64)> {
    let world = doc
        .descendants()
        .find(|n| n.attribute("class") == Some("world"))
        .expect("a world group");
    let f = |n: roxmltree::Node, a: &str| n.attribute(a).unwrap().parse::<f64>().unwrap();
    let cells: Vec<(f64, f64)> = if world.attribute("data-rows").is_some() {
        let (rows, cols) = (
            f(world, "data-rows") as usize,
            f(world, "data-cols") as usize,
        );
        let (cell, left, top) = (
            f(world, "data-cell"),
            f(world, "data-left"),
            f(world, "data-top"),
        );
        (0..rows * cols)
            .map(|s| {
                let (r, c) = ((s / cols) as f64, (s % cols) as f64);
                (left + (c + 0.5) * cell, top + (r + 0.5) * cell)
            })
            .collect()
    } else {
        let mut nodes: Vec<(usize, (f64, f64))> = world
            .children()
            .filter(|n| n.has_attribute("data-state"))
            .map(|n| (f(n, "data-state") as usize, (f(n, "cx"), f(n, "cy"))))
            .collect();
        nodes.sort_by_key(|n| n.0);
        nodes.into_iter().map(|n| n.1).collect()
    };
    assert_eq!(cells.len(), spec.world.num_states());
    cells
}

/// The states a polyline of class `class` passes through, from its points.
fn drawn_states(doc: &roxmltree::Document, spec: &Spec, class: &str) -> Vec<u32> {
    let centres = centres(doc, spec);
    let line = doc
        .descendants()
        .find(|n| n.attribute("class") == Some(class))
        .unwrap_or_else(|| panic!("a {class} polyline"));
    line.attribute("points")
        .unwrap()
        .split(' ')
        .map(|p| {
            let (x, y) = p.split_once(',').unwrap();
            let (x, y): (f64, f64) = (x.parse().unwrap(), y.parse().unwrap());
            let at = centres
                .iter()
                .position(|c| (c.0 - x).abs() < 0.01 && (c.1 - y).abs() < 0.01);
            at.expect("every point is a state's centre") as u32
        })
        .collect()
}

fn run_of(spec: &Spec, steps: usize, seed: u64) -> Vec<crate::simulate::Step> {
    let syn = synthesize(spec).unwrap();
    let assumptions = assumptions_of(spec, &syn);
    simulate(spec, &syn.tree, &assumptions, Strategy::Random, steps, seed)
}

#[test]
fn the_drawn_path_is_the_run() {
    for file in [
        "paper-example-1.toml",
        "paper-example-2.toml",
        "paper-example-3.toml",
    ] {
        let spec = example(file);
        let run = run_of(&spec, 80, 3);
        let svg = world(&spec, Some(&Overlay::run(&run))).unwrap();
        let doc = roxmltree::Document::parse(&svg).expect("well-formed SVG");
        let want: Vec<u32> = run.iter().map(|s| s.state).collect();
        assert_eq!(drawn_states(&doc, &spec, "path"), want, "{file}");
        let ticks: Vec<(usize, u32)> = doc
            .descendants()
            .filter(|n| n.attribute("class") == Some("tick"))
            .map(|n| {
                let t = n.attribute("data-tick").unwrap().parse().unwrap();
                (t, n.attribute("data-state").unwrap().parse().unwrap())
            })
            .collect();
        let expected: Vec<(usize, u32)> = run.iter().map(|s| (s.tick, s.state)).collect();
        assert_eq!(ticks, expected, "{file}");
        // A diamond for each tick and environment proposition that held, and no other.
        let marks = doc
            .descendants()
            .filter(|n| n.attribute("class") == Some("env"))
            .count();
        let held: usize = run.iter().map(|s| s.env_true.len()).sum();
        assert_eq!(marks, held, "{file}");
    }
}

#[test]
fn the_world_shows_labels_walls_one_way_cells_and_the_start() {
    let spec = example("paper-example-2.toml");
    let svg = world(&spec, None).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let legend: Vec<&str> = doc
        .descendants()
        .filter(|n| {
            n.has_tag_name("text")
                && n.ancestors()
                    .any(|a| a.attribute("class") == Some("legend"))
        })
        .filter_map(|n| n.text())
        .collect();
    for label in ["p1", "p2", "p3", "p4", "obstacle", "start"] {
        assert!(legend.contains(&label), "legend has {label}: {legend:?}");
    }
    let starts: Vec<_> = doc
        .descendants()
        .filter(|n| n.attribute("class") == Some("start"))
        .collect();
    assert_eq!(starts.len(), 1);
    let at = |a: &str| starts[0].attribute(a).unwrap().parse::<f64>().unwrap();
    assert_eq!(
        (at("cx"), at("cy")),
        centres(&doc, &spec)[spec.world.initial() as usize]
    );
    // Cells are drawn where the grid's geometry says: every obstacle cell's centre lies
    // in a dark rectangle.
    let dark: Vec<(f64, f64, f64, f64)> = doc
        .descendants()
        .filter(|n| n.has_tag_name("rect") && n.attribute("fill") == Some("#4a4a4a"))
        .filter(|n| {
            !n.ancestors()
                .any(|a| a.attribute("class") == Some("legend"))
        })
        .map(|n| {
            let f = |a: &str| n.attribute(a).unwrap().parse::<f64>().unwrap();
            (f("x"), f("y"), f("width"), f("height"))
        })
        .collect();
    let obstacle = spec
        .symbols
        .agent
        .iter()
        .position(|n| n == "obstacle")
        .unwrap();
    for (s, (x, y)) in centres(&doc, &spec).into_iter().enumerate() {
        let inside = dark
            .iter()
            .any(|r| r.0 < x && x < r.0 + r.2 && r.1 < y && y < r.1 + r.3);
        let is_obstacle = spec.world.label(s as u32) >> obstacle & 1 == 1;
        assert_eq!(inside, is_obstacle, "state {s}");
    }
    let one_way = doc
        .descendants()
        .filter(|n| n.attribute("class") == Some("one-way"))
        .filter(|n| {
            !n.ancestors()
                .any(|a| a.attribute("class") == Some("legend"))
        })
        .count();
    assert!(one_way >= 1, "example 2 has a one-way cell");
    assert!(!svg.contains("class=\"path\""), "no overlay asked for");
}

#[test]
fn a_counterexample_draws_its_stem_and_cycle_apart() {
    // Example 1 without its derived assumptions: the alarm may rise in C.
    let spec = example("paper-example-1.toml");
    let syn = synthesize(&spec).unwrap();
    let declared: Vec<_> = spec.assumptions.iter().map(|a| a.kind.clone()).collect();
    let verdict = verify(&spec, &syn.tree, &declared).unwrap();
    let c = verdict.counterexample().expect("a counterexample");
    let svg = world(&spec, Some(&Overlay::lasso(c))).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let prefix: Vec<u32> = c.prefix.iter().map(|s| s.state_index).collect();
    let cycle: Vec<u32> = c.cycle.iter().map(|s| s.state_index).collect();
    let stem = drawn_states(&doc, &spec, "stem");
    // The stem runs into the cycle's first state; the cycle closes on it.
    let mut want_stem = prefix.clone();
    want_stem.extend(cycle.first());
    assert_eq!(stem, want_stem);
    if !cycle.is_empty() {
        let mut want_cycle = cycle.clone();
        want_cycle.push(cycle[0]);
        assert_eq!(drawn_states(&doc, &spec, "cycle"), want_cycle);
    }
    assert_eq!(
        doc.descendants()
            .filter(|n| n.attribute("class") == Some("violation"))
            .count(),
        usize::from(
            c.violation_step
                .is_some_and(|v| v < prefix.len() + cycle.len())
        )
    );
}

#[test]
fn explicit_worlds_are_graphs() {
    let text = r#"task = "F goal"
[world]
kind = "explicit"
states = ["home", "hall", "lab"]
actions = ["forward", "back"]
initial = "home"
transitions = [
  { from = "home", action = "forward", to = "hall" },
  { from = "hall", action = "forward", to = "lab" },
  { from = "lab",  action = "back",    to = "hall" },
]
[world.labels]
lab = ["goal"]
"#;
    let spec = Spec::parse(Source::new("e.toml", text)).unwrap();
    let run = run_of(&spec, 5, 0);
    let svg = world(&spec, Some(&Overlay::run(&run))).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let arrows = doc
        .descendants()
        .filter(|n| n.attribute("marker-end") == Some("url(#arrow)"))
        .count();
    assert_eq!(arrows, 3, "one arrow per transition");
    let names: Vec<&str> = doc.descendants().filter_map(|n| n.text()).collect();
    assert!(names.contains(&"home") && names.contains(&"lab"));
    let want: Vec<u32> = run.iter().map(|s| s.state).collect();
    assert_eq!(drawn_states(&doc, &spec, "path"), want);
    assert_eq!(want[..3], [0, 1, 2], "home, hall, lab");
}

#[test]
fn the_tree_draws_every_node_once_top_down() {
    let spec = example("paper-example-1.toml");
    let tree_ir = synthesize(&spec).unwrap().tree;
    let svg = tree(&tree_ir, &spec.symbols).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let drawn: Vec<(u16, f64)> = doc
        .descendants()
        .filter(|n| n.attribute("class") == Some("node"))
        .map(|n| {
            let id = n.attribute("data-node").unwrap().parse().unwrap();
            let shape = n.first_element_child().unwrap();
            let y = ["y", "cy"]
                .iter()
                .find_map(|a| shape.attribute(*a))
                .or_else(|| {
                    shape
                        .attribute("points")
                        .map(|p| p.split([',', ' ']).nth(1).unwrap())
                })
                .unwrap()
                .parse()
                .unwrap();
            (id, y)
        })
        .collect();
    let mut ids: Vec<u16> = drawn.iter().map(|d| d.0).collect();
    ids.sort_unstable();
    ids.dedup();
    assert_eq!(ids.len(), drawn.len(), "no node drawn twice");
    // Every node outside the moves' slots, i.e. what the DOT export draws.
    let dot = crate::export::dot::export(&tree_ir, &spec.symbols, "t").unwrap();
    assert_eq!(
        drawn.len(),
        dot.lines().filter(|l| l.contains("[label=")).count()
    );
    let y = |id: u16| drawn.iter().find(|d| d.0 == id).unwrap().1;
    for &(id, _) in &drawn {
        for &c in crate::export::dot::drawn_children(&tree_ir, id) {
            assert!(y(c) > y(id), "child {c} below parent {id}");
        }
    }
    assert!(svg.contains("→* BT4: steady cycle"));
}

#[test]
fn a_path_outside_the_world_is_an_error() {
    let spec = example("paper-example-1.toml");
    let o = Overlay {
        kind: PathKind::Run,
        states: vec![0, 1_000_000],
        env: vec![],
        first_tick: 0,
        violation: None,
    };
    assert!(world(&spec, Some(&o)).is_err());
}

#[test]
fn xml_escapes_markup_and_quotes() {
    assert_eq!(
        xml_escape("a & \"b\" <c> 'd'\n"),
        "a &amp; &quot;b&quot; &lt;c&gt; &apos;d&apos;&#10;"
    );
}

#[test]
fn sixty_four_environment_propositions_mark_inside_their_cells() {
    let spec = crate::tree::wide::spec(64, &[]);
    let tree = crate::tree::wide::tree(&spec);
    let run = simulate(&spec, &tree, &[], Strategy::Random, 6, 1);
    let svg = world(&spec, Some(&Overlay::run(&run))).unwrap();
    let doc = roxmltree::Document::parse(&svg).expect("well-formed SVG");
    let centres = centres(&doc, &spec);
    let cell = doc
        .descendants()
        .find_map(|n| n.attribute("data-cell"))
        .unwrap()
        .parse::<f64>()
        .unwrap();
    let mut marks = 0;
    for n in doc
        .descendants()
        .filter(|n| n.attribute("class") == Some("env"))
    {
        let tick: usize = n.attribute("data-tick").unwrap().parse().unwrap();
        // `M x y-r L x+r y ...`: the diamond's top corner, then its right one.
        let d: Vec<f64> = n
            .attribute("d")
            .unwrap()
            .split(' ')
            .filter_map(|t| t.parse().ok())
            .collect();
        let (x, y) = (d[0], d[3]);
        let (cx, cy) = centres[run[tick].state as usize];
        assert!(
            (x - cx).abs() < cell / 2.0 && (y - cy).abs() < cell / 2.0,
            "tick {tick}: a mark at ({x}, {y}) outside the cell at ({cx}, {cy})"
        );
        marks += 1;
    }
    assert_eq!(marks, run.iter().map(|s| s.env_true.len()).sum::<usize>());
}
