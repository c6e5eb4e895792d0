//! One-literal weakenings of an assumption, on the world at hand: `G(b -> X c)` with
//! `b & l`, `G b` as `G(l -> b)`, `GF b` as `GF(b | l)`. Derive mode replaces a derived
//! conjunct by a weakening while the agent still wins, so that no conjunct it returns
//! can be weakened by one literal over its atoms ([`atoms`]).

use crate::ltl::{AssumptionPart, BoolExpr, Prop};
use crate::spec::Spec;

use super::candidates::world_labels;
use crate::game::envspace::valuation_of;

/// Environment valuations enumerated when comparing two guards; past this many of the
/// guard's environment propositions, a weakening is taken to be strict.
const MAX_COMPARED_ENV: usize = 12;

/// The atoms whose literals may weaken `kind`: the agent propositions its formulas
/// name (a guard may then say where the agent is) and the environment propositions of
/// `env` (for `GF b`, only these: the agent alone could meet a label).
pub(super) fn atoms(kind: &AssumptionPart, env: &[u16]) -> Vec<Prop> {
    let mut out: Vec<Prop> = Vec::new();
    if !matches!(kind, AssumptionPart::Recurrent { .. }) {
        for f in kind.formulas() {
            f.any_prop(&mut |p| {
                if matches!(p, Prop::Agent(_)) && !out.contains(&p) {
                    out.push(p);
                }
                false
            });
        }
    }
    out.extend(env.iter().map(|&i| Prop::Env(i)));
    out
}

/// The strictly weaker forms of `kind` by one literal over `atoms`, in the order to
/// try them: literals that exclude where the conclusion's own antecedent holds first
/// (a race assumption needed only on entry).
pub(super) fn weakenings(
    spec: &Spec,
    kind: &AssumptionPart,
    atoms: &[Prop],
) -> Vec<AssumptionPart> {
    let labels = world_labels(spec);
    let mut lits: Vec<BoolExpr> = Vec::new();
    for &a in atoms {
        let lit = BoolExpr::Prop(a);
        // Negative first: `!C` before `C` for a conclusion `C -> ...`.
        lits.push(lit.clone().not());
        lits.push(lit);
    }
    let mut out = Vec::new();
    for l in lits {
        let weaker = match kind {
            AssumptionPart::Transition { b, c } => {
                let guard = b.clone().and(l.clone());
                (somewhere(&labels, &guard) && somewhere(&labels, &b.clone().and(l.not()))).then(
                    || AssumptionPart::Transition {
                        b: guard,
                        c: c.clone(),
                    },
                )
            }
            AssumptionPart::Always { b } => {
                let b2 = BoolExpr::Implies(Box::new(l.clone()), Box::new(b.clone()));
                (somewhere(&labels, &b.clone().not().and(l.clone().not()))
                    && somewhere(&labels, &l.clone().and(b.clone().not())))
                .then_some(AssumptionPart::Always { b: b2 })
            }
            AssumptionPart::Recurrent { b } => {
                let b2 = b.clone().or(l.clone());
                (somewhere(&labels, &l.clone().and(b.clone().not()))
                    && somewhere(&labels, &b2.clone().not()))
                .then_some(AssumptionPart::Recurrent { b: b2 })
            }
            _ => None,
        };
        if let Some(w) = weaker {
            out.push(w);
        }
    }
    out
}

/// Whether `e` holds at some label of the world and some valuation of the environment
/// propositions it names (`true` when there are too many to enumerate).
fn somewhere(labels: &[u64], e: &BoolExpr) -> bool {
    let mut env: Vec<u16> = Vec::new();
    e.any_prop(&mut |p| {
        if let Prop::Env(i) = p {
            if !env.contains(&i) {
                env.push(i);
            }
        }
        false
    });
    if env.len() > MAX_COMPARED_ENV {
        return true;
    }
    labels
        .iter()
        .any(|&l| (0u64..1 << env.len()).any(|v| e.eval(l, valuation_of(&env, v))))
}
