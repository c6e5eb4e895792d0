//! The symbolic game against the explicit one, position by position, on the random specs
//! of the property tests (`tests/gen.rs`): the same doomed positions, initial positions,
//! winning region, environment region and keepability.

use crate::gen;

use super::arena::SymArena;
use crate::game::arena::Arena;
use crate::game::keep::{env_wins, keepable};
use crate::game::solve::{solve, winning_region};
use crate::ltl::AssumptionPart;
use crate::source::Source;
use crate::spec::Spec;

/// The diagrams' assignment of valuation `e` and monitor value `m`.
fn assignment(g: &SymArena<'_>, e: usize, m: u32) -> u128 {
    u128::from(e as u64) | u128::from(m) << g.env.len()
}

#[test]
fn the_symbolic_game_agrees_with_the_explicit_one() {
    let mut compared = 0;
    let mut won = 0;
    for seed in 0..1000 {
        let case = gen::case(seed);
        let spec =
            Spec::parse(Source::new("case.toml", case.text.clone())).expect("the case loads");
        let declared: Vec<AssumptionPart> =
            spec.assumptions.iter().map(|a| a.kind.clone()).collect();
        let Ok(ex) = Arena::new(&spec, &declared) else {
            continue;
        };
        let mut sy =
            SymArena::for_task(&spec, &spec.task, &declared).expect("the symbolic game builds");
        let at = |what: &str| format!("{what} differs, seed {seed}:\n{}", case.text);
        assert_eq!(
            sy.env.len(),
            ex.nv.trailing_zeros() as usize,
            "{}",
            at("valuations")
        );
        assert_eq!(1usize << sy.bits.len(), ex.nm, "{}", at("monitor bits"));
        let (nv, nm, ns) = (ex.nv, ex.nm as u32, ex.ns as u32);
        for s in 0..ns {
            for e in 0..nv {
                let d = sy.bdd.eval(sy.doomed[s as usize], assignment(&sy, e, 0));
                assert_eq!(d, ex.doomed[s as usize * nv + e], "{}", at("doomed"));
            }
        }
        let s0 = spec.world.initial();
        for m in 0..nm {
            for e in 0..nv {
                let i = sy.bdd.eval(sy.initial, assignment(&sy, e, m));
                assert_eq!(
                    i,
                    ex.initial.contains(&ex.pos(m, s0, e)),
                    "{}",
                    at("initial")
                );
            }
        }
        let ew = winning_region(&ex);
        let es = solve(&ex);
        let ss = super::solve::solve(&mut sy);
        assert_eq!(ss.wins, es.wins, "{}", at("the verdict"));
        won += usize::from(ss.wins);
        assert_eq!(
            super::keep::keepable(&mut sy),
            keepable(&ex),
            "{}",
            at("keepability")
        );
        let ek = env_wins(&ex);
        let sk = super::keep::env_wins(&mut sy);
        for m in 0..nm {
            for s in 0..ns {
                for e in 0..nv {
                    let p = ex.pos(m, s, e);
                    let a = assignment(&sy, e, m);
                    assert_eq!(
                        sy.bdd.eval(ss.win[s as usize], a),
                        ew[p],
                        "{}",
                        at("the winning region")
                    );
                    assert_eq!(
                        sy.bdd.eval(sk[s as usize], a),
                        ek[p],
                        "{}",
                        at("the environment's region")
                    );
                }
            }
        }
        compared += 1;
    }
    assert!(
        compared > 800 && won > 150,
        "{compared} games compared, {won} won"
    );
}
