//! The environment's side of the closed loop: the valuations it can choose, and the
//! assumptions that restrict its choices (`G b`, `G(b -> X c)`) or its infinite behaviour
//! (`GF b`, `FG b`, `FG(b -> X c)`, as fairness).

use crate::error::{Error, ErrorKind, Result};
use crate::ltl::{AssumptionPart, BoolExpr, Prop, Symbols};

/// The most environment propositions the verifier enumerates (`2^12` valuations).
pub const MAX_ENV_PROPS: usize = 12;

/// The valuations of the environment propositions that anything reads.
pub(super) struct EnvSpace {
    /// The propositions enumerated, as indices into `Symbols::env`.
    pub props: Vec<u16>,
    /// `bits[v]`: valuation `v` as a bitset over `Symbols::env`.
    pub bits: Vec<u64>,
}

impl EnvSpace {
    /// All valuations of `props` (indices into `symbols.env`, distinct). Propositions
    /// that no formula and no tree node reads are left out: the closed loop cannot tell
    /// their values apart, so enumerating them would only copy the product.
    pub fn new(mut props: Vec<u16>, symbols: &Symbols) -> Result<EnvSpace> {
        props.sort_unstable();
        props.dedup();
        if props.len() > MAX_ENV_PROPS {
            let names: Vec<&str> = props.iter().map(|&i| symbols.name(Prop::Env(i))).collect();
            return Err(Error::new(
                ErrorKind::NotImplemented,
                format!(
                    "the closed loop reads {} environment propositions ({}); the verifier enumerates at most {MAX_ENV_PROPS}",
                    props.len(),
                    names.join(", ")
                ),
            ));
        }
        let bits = (0..1u64 << props.len())
            .map(|v| {
                props
                    .iter()
                    .enumerate()
                    .filter(|(j, _)| v >> j & 1 == 1)
                    .fold(0u64, |acc, (_, &p)| acc | 1 << p)
            })
            .collect();
        Ok(EnvSpace { props, bits })
    }

    /// Number of valuations.
    pub fn len(&self) -> usize {
        self.bits.len()
    }
}

/// Record the environment propositions `e` reads into `out`.
pub(super) fn env_props(e: &BoolExpr, out: &mut Vec<u16>) {
    e.any_prop(&mut |p| {
        if let Prop::Env(i) = p {
            out.push(i);
        }
        false
    });
}

/// The assumptions, by how they act.
#[derive(Default)]
pub(super) struct Assumptions<'a> {
    /// `G b`: every state.
    pub always: Vec<&'a BoolExpr>,
    /// `G(b -> X c)`: every step.
    pub step: Vec<(&'a BoolExpr, &'a BoolExpr)>,
    /// `GF b`: a fair cycle visits a `b` state.
    pub recurrent: Vec<&'a BoolExpr>,
    /// `FG b`: a fair cycle stays in `b` states.
    pub persistent: Vec<&'a BoolExpr>,
    /// `FG(b -> X c)`: every step of a fair cycle.
    pub eventual: Vec<(&'a BoolExpr, &'a BoolExpr)>,
}

impl<'a> Assumptions<'a> {
    /// Sort `parts` by how they act.
    pub fn split(parts: &'a [AssumptionPart]) -> Assumptions<'a> {
        let mut a = Assumptions::default();
        for p in parts {
            match p {
                AssumptionPart::Always { b } => a.always.push(b),
                AssumptionPart::Transition { b, c } => a.step.push((b, c)),
                AssumptionPart::Recurrent { b } => a.recurrent.push(b),
                AssumptionPart::Persistent { b } => a.persistent.push(b),
                AssumptionPart::EventualTransition { b, c } => a.eventual.push((b, c)),
            }
        }
        a
    }

    /// Whether the `G b` assumptions allow the state `(label, env)`.
    pub fn allows_state(&self, label: u64, env: u64) -> bool {
        self.always.iter().all(|b| b.eval(label, env))
    }

    /// Whether the assumptions allow the environment to answer the step from `(l, e)`
    /// to the agent's next state with valuation `e2` (`l2` is that state's label).
    pub fn allows_step(&self, l: u64, e: u64, l2: u64, e2: u64) -> bool {
        self.allows_state(l2, e2)
            && self
                .step
                .iter()
                .all(|(b, c)| !b.eval(l, e) || c.eval(l2, e2))
    }

    /// Whether a fair cycle may pass through `(label, env)` (the `FG b` assumptions).
    pub fn fair_state(&self, label: u64, env: u64) -> bool {
        self.persistent.iter().all(|b| b.eval(label, env))
    }

    /// Whether a fair cycle may take the step from `(l, e)` to `(l2, e2)` (the
    /// `FG(b -> X c)` assumptions).
    pub fn fair_step(&self, l: u64, e: u64, l2: u64, e2: u64) -> bool {
        self.eventual
            .iter()
            .all(|(b, c)| !b.eval(l, e) || c.eval(l2, e2))
    }
}

/// An assumption in the spec's ASCII syntax.
#[must_use]
pub fn assumption_text(a: &AssumptionPart, symbols: &Symbols) -> String {
    let show = |e: &BoolExpr| e.display(symbols);
    let wrap = |e: &BoolExpr| {
        let s = show(e);
        if s.contains(' ') {
            format!("({s})")
        } else {
            s
        }
    };
    // A condition that is itself an implication needs parentheses before `->`.
    let cond = |e: &BoolExpr| {
        let s = show(e);
        if s.contains("->") {
            format!("({s})")
        } else {
            s
        }
    };
    let next = |e: &BoolExpr| {
        let s = wrap(e);
        if s.starts_with('(') {
            format!("X{s}")
        } else {
            format!("X {s}")
        }
    };
    match a {
        AssumptionPart::Always { b } => format!("G {}", wrap(b)),
        AssumptionPart::Recurrent { b } => format!("GF {}", wrap(b)),
        AssumptionPart::Persistent { b } => format!("FG {}", wrap(b)),
        AssumptionPart::Transition { b, c } => format!("G({} -> {})", cond(b), next(c)),
        AssumptionPart::EventualTransition { b, c } => {
            format!("FG({} -> {})", cond(b), next(c))
        }
    }
}
