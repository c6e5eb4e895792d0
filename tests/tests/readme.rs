//! The README's spec example is shipped as `examples/specs/readme.toml`, word for word,
//! and it has a solution whose runs keep the task.

use bt_tests::{example, has, run, solve, STRATEGIES};

#[test]
fn readme_spec_block_is_the_shipped_file() {
    let readme = include_str!("../../README.md");
    let start = readme
        .find("```toml\n# The agent must reach the dock")
        .expect("the README has the example")
        + "```toml\n".len();
    let end = start + readme[start..].find("```").expect("the block ends");
    let shipped = include_str!("../../examples/specs/readme.toml");
    assert_eq!(&readme[start..end], shipped);
}

#[test]
fn readme_spec_is_solved_and_its_runs_keep_the_task() {
    let spec = example("readme");
    let syn = solve(&spec);
    assert_eq!(syn.derived_formula(), "G(!alarm -> X(lab -> !alarm))");
    for strategy in STRATEGIES {
        let trace = run(&spec, &syn, strategy, 200, 3);
        let dock = trace
            .iter()
            .position(|t| has(&spec, t.state, "dock"))
            .expect("reaches the dock");
        assert!(
            trace[dock..]
                .iter()
                .filter(|t| has(&spec, t.state, "lab"))
                .count()
                > 100
        );
        assert!(trace
            .iter()
            .all(|t| !(has(&spec, t.state, "lab") && t.env_true.iter().any(|e| e == "alarm"))));
    }
}
