//! Property tests over random specs from the whole fragment: synthesis either says there
//! is no solution or returns a tree; the tree's runs keep the task's safety parts.
//! (The model checker, when present, proves the whole task: see `verify.rs`.)

use bt_synth::ltl::TaskPart;
use bt_synth::simulate::Strategy;
use bt_synth::synth::synthesize;
use bt_synth::{ErrorKind, Source, Spec};
use bt_tests::gen::case;
use bt_tests::run;

fn cases() -> u64 {
    std::env::var("BT_PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(500)
}

#[test]
fn random_specs_synthesize_or_are_explained_and_runs_stay_safe() {
    let (mut solved, mut unsat) = (0, 0);
    for seed in 0..cases() {
        let c = case(seed);
        let spec = Spec::parse(Source::new(format!("case-{seed}.toml"), c.text.clone()))
            .unwrap_or_else(|e| panic!("generated spec {seed} must load: {e}\n{}", c.text));
        match synthesize(&spec) {
            Err(e) => {
                assert_eq!(
                    e.kind,
                    ErrorKind::Unsatisfiable,
                    "seed {seed}: {e}\n{}",
                    c.text
                );
                assert!(e.explanation.is_some(), "seed {seed}: {e}");
                unsat += 1;
            }
            Ok(syn) => {
                solved += 1;
                for strategy in [Strategy::Random, Strategy::Adversarial] {
                    let trace = run(&spec, &syn, strategy, 60, seed);
                    for w in trace.windows(2) {
                        let (l0, l1) = (spec.world.label(w[0].state), spec.world.label(w[1].state));
                        for conj in &spec.task {
                            let ok = match &conj.kind {
                                TaskPart::Safety { p } => p.eval(l0, 0),
                                TaskPart::ConditionalSafety { q, p } => {
                                    !q.eval(l0, w[0].env) || p.eval(l0, 0)
                                }
                                TaskPart::NextResponse { q, p } => {
                                    !q.eval(l0, w[0].env) || p.eval(l1, 0)
                                }
                                _ => true,
                            };
                            assert!(
                                ok,
                                "seed {seed} {strategy:?}: `{}` broken at {:?}\n{}\n{}",
                                conj.text,
                                w,
                                c.text,
                                syn.tree.to_text(&spec.symbols)
                            );
                        }
                    }
                }
            }
        }
    }
    println!("{solved} solved, {unsat} without solution");
    assert!(
        solved > 0 && unsat > 0,
        "the generator covers both outcomes"
    );
}
