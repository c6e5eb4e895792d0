//! The README's spec example is shipped as `examples/specs/readme.toml`, word for word,
//! and it has a solution whose runs keep the task.

use bt_tests::{example, has, run, solve, STRATEGIES};

#[test]
fn readme_spec_block_is_the_shipped_file() {
    let readme = include_str!("../../../README.md");
    let start = readme
        .find("```toml\n# The agent must reach the dock")
        .expect("the README has the example")
        + "```toml\n".len();
    let end = start + readme[start..].find("```").expect("the block ends");
    let shipped = include_str!("../../../examples/specs/readme.toml");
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

/// The dependency lines in the README's TOML blocks are the ones a user outside this
/// repository writes: registry versions (no `path`), package names that exist here and
/// are publishable, at the workspace's version, with features that exist.
#[test]
fn readme_dependency_lines_name_publishable_packages() {
    let readme = include_str!("../../../README.md");
    let metadata = std::process::Command::new(env!("CARGO"))
        .args([
            "metadata",
            "--format-version",
            "1",
            "--no-deps",
            "--offline",
        ])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo metadata");
    assert!(metadata.status.success());
    let metadata: serde_json::Value = serde_json::from_slice(&metadata.stdout).unwrap();
    let packages = metadata["packages"].as_array().unwrap();
    let mut checked = 0;
    for block in readme.split("```toml\n").skip(1) {
        let block = &block[..block.find("```").expect("the block ends")];
        if !block.contains("dependencies]") {
            continue;
        }
        for line in block
            .lines()
            .filter(|l| l.contains(" = ") && !l.starts_with('['))
        {
            let (name, spec) = line.split_once(" = ").unwrap();
            assert!(!spec.contains("path"), "a user has no path: {line}");
            let package = packages
                .iter()
                .find(|p| p["name"] == name)
                .unwrap_or_else(|| panic!("no package `{name}` in the workspace: {line}"));
            assert!(
                package["publish"].is_null(),
                "`{name}` is not publishable: {line}"
            );
            let version = package["version"].as_str().unwrap();
            assert!(
                spec.contains("\"0.1\"") && version.starts_with("0.1."),
                "{line} against {version}"
            );
            for feature in spec
                .split("features = [")
                .nth(1)
                .map(|f| f.split(']').next().unwrap())
                .unwrap_or("")
                .split(',')
                .map(|f| f.trim().trim_matches('"'))
                .filter(|f| !f.is_empty())
            {
                assert!(
                    package["features"].get(feature).is_some(),
                    "`{name}` has no feature `{feature}`: {line}"
                );
            }
            checked += 1;
        }
    }
    assert_eq!(
        checked, 4,
        "the macro's, the build script's and the tick trace's dependency lines"
    );
}
