//! The environment's side of the closed loop: the propositions it drives, and the
//! assumptions that restrict its choices (`G b`, `G(b -> X c)`) or its infinite
//! behaviour (`GF b`, `FG b`, `FG(b -> X c)`, as fairness).

use crate::error::{Error, ErrorKind, Result};
use crate::limits::MAX_VERIFY_ENV_PROPS;
use crate::ltl::{AssumptionPart, BoolExpr, Prop, Symbols};

/// The environment propositions that anything reads. The closed loop is explored over
/// classes of their valuations (`classes`, on the sets of `sets`), never over the `2^k`
/// valuations themselves.
pub(super) struct EnvSpace {
    /// The propositions read, as indices into `Symbols::env`, ascending.
    pub props: Vec<u16>,
    /// The position among `props` of each environment proposition read, by index into
    /// `Symbols::env`.
    index: Vec<Option<usize>>,
    /// Every variable an atom everywhere, so that each class is one valuation: the
    /// enumeration the classes replace, kept as the tests' reference.
    pub singletons: bool,
}

impl EnvSpace {
    /// The space of `props` (indices into `symbols.env`). Propositions that no formula
    /// and no tree node reads are left out: the closed loop cannot tell their values
    /// apart.
    pub(super) fn new(mut props: Vec<u16>, symbols: &Symbols) -> Result<EnvSpace> {
        props.sort_unstable();
        props.dedup();
        if props.len() > MAX_VERIFY_ENV_PROPS || props.last().is_some_and(|&p| p >= 64) {
            let names: Vec<&str> = props.iter().map(|&i| symbols.name(Prop::Env(i))).collect();
            return Err(Error::new(
                ErrorKind::NotImplemented,
                format!(
                    "the closed loop reads {} environment propositions ({}); the verifier supports at most {MAX_VERIFY_ENV_PROPS}",
                    props.len(),
                    names.join(", ")
                ),
            ));
        }
        let mut index = vec![None; 64];
        for (j, &p) in props.iter().enumerate() {
            index[p as usize] = Some(j);
        }
        Ok(EnvSpace {
            props,
            index,
            singletons: false,
        })
    }

    /// Number of valuations the closed loop can tell apart, `2^k` (saturating).
    pub(super) fn valuations(&self) -> usize {
        1usize
            .checked_shl(self.props.len() as u32)
            .unwrap_or(usize::MAX)
    }

    /// The position of environment proposition `p` among those read.
    pub(super) fn index(&self, p: u16) -> Option<usize> {
        self.index.get(p as usize).copied().flatten()
    }

    /// The valuation (a bitset over `Symbols::env`) of a decision diagram variable
    /// assignment: variable `k - 1 - j` is the `j`-th proposition read, so that the
    /// numerically least assignment is the least valuation.
    pub(super) fn bits(&self, assignment: u128) -> u64 {
        let k = self.props.len();
        self.props
            .iter()
            .enumerate()
            .filter(|(j, _)| assignment >> (k - 1 - j) & 1 == 1)
            .fold(0u64, |acc, (_, &p)| acc | 1 << p)
    }

    /// The variable assignment of a valuation.
    pub(super) fn assignment(&self, bits: u64) -> u128 {
        let k = self.props.len();
        self.props
            .iter()
            .enumerate()
            .filter(|(_, &p)| bits >> p & 1 == 1)
            .fold(0u128, |acc, (j, _)| acc | 1 << (k - 1 - j))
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
    pub(super) fn split(parts: &'a [AssumptionPart]) -> Assumptions<'a> {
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
    pub(super) fn allows_state(&self, label: u64, env: u64) -> bool {
        self.always.iter().all(|b| b.eval(label, env))
    }

    /// Whether the assumptions allow the environment to answer the step from `(l, e)`
    /// to the agent's next state with valuation `e2` (`l2` is that state's label).
    pub(super) fn allows_step(&self, l: u64, e: u64, l2: u64, e2: u64) -> bool {
        self.allows_state(l2, e2)
            && self
                .step
                .iter()
                .all(|(b, c)| !b.eval(l, e) || c.eval(l2, e2))
    }

    /// Whether a fair cycle may take the step from `(l, e)` to `(l2, e2)` (the
    /// `FG(b -> X c)` assumptions).
    pub(super) fn fair_step(&self, l: u64, e: u64, l2: u64, e2: u64) -> bool {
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
