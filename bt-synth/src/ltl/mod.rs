//! The LTL fragment: Boolean formulas over propositions, the lexer and parser for the
//! ASCII and Unicode syntax, and the classification of a formula's conjuncts into the
//! paper's parts (eq. 2 for tasks, eq. 3 for environment assumptions).

mod boolexpr;
mod fragment;
mod lexer;
mod parser;

use std::ops::Range;

pub use boolexpr::{BoolExpr, Prop, Symbols};
pub use fragment::{parse_assumptions, parse_task};

use crate::error::ErrorKind;

/// A problem in one formula string; `span` is a byte range *within that string* (the spec
/// layer maps it to the file).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FormulaError {
    /// `Formula`, `Fragment` or `UnknownProposition`.
    pub kind: ErrorKind,
    /// Byte range in the formula string.
    pub span: Range<usize>,
    /// What is wrong, naming the offending subformula.
    pub message: String,
    /// The accepted shapes, or the nearest declared name.
    pub help: Option<String>,
}

/// One conjunct of a task or of the assumptions, classified.
#[derive(Clone, Debug, PartialEq)]
pub struct Conjunct<K> {
    /// Which part of the fragment it belongs to, with its Boolean formulas.
    pub kind: K,
    /// The conjunct's text as written (trimmed).
    pub text: String,
    /// Its byte range: within the formula string as the parser returns it; the spec
    /// layer rewrites it to a range in the spec file.
    pub span: Range<usize>,
}

/// A task conjunct (paper eq. 2). `p` is over agent propositions, `q` over any.
#[derive(Clone, Debug, PartialEq)]
pub enum TaskPart {
    /// `G p`.
    Safety {
        /// Must hold in every state of the run.
        p: BoolExpr,
    },
    /// `F p`.
    Reach {
        /// Must hold at least once.
        p: BoolExpr,
    },
    /// `G(q -> F p)`.
    Response {
        /// The trigger.
        q: BoolExpr,
        /// Must hold at or after every trigger.
        p: BoolExpr,
    },
    /// `G(q -> GF p)`, and `GF p` with `q = true`.
    Recurrence {
        /// The trigger (`true` for plain `GF p`).
        q: BoolExpr,
        /// Must hold infinitely often once triggered.
        p: BoolExpr,
    },
    /// `G(q -> FG p)`, and `FG p` with `q = true`.
    Persistence {
        /// The trigger (`true` for plain `FG p`).
        q: BoolExpr,
        /// Must eventually hold forever once triggered.
        p: BoolExpr,
    },
    /// `G(q -> X p)`.
    NextResponse {
        /// The trigger, seen before the move.
        q: BoolExpr,
        /// Must hold in the next state.
        p: BoolExpr,
    },
    /// `G(q -> p)`.
    ConditionalSafety {
        /// The condition.
        q: BoolExpr,
        /// Must hold whenever `q` does.
        p: BoolExpr,
    },
    /// `G(q -> G p)`.
    Invariance {
        /// The trigger.
        q: BoolExpr,
        /// Must hold forever from the first trigger on.
        p: BoolExpr,
    },
}

impl TaskPart {
    /// Whether it is a safety conjunct (`G p`, `G(q -> p)`, `G(q -> X p)`,
    /// `G(q -> G p)`): one a finite run can break.
    #[must_use]
    pub fn is_safety(&self) -> bool {
        matches!(
            self,
            TaskPart::Safety { .. }
                | TaskPart::ConditionalSafety { .. }
                | TaskPart::NextResponse { .. }
                | TaskPart::Invariance { .. }
        )
    }

    /// Its Boolean formulas: `q` (where there is one), then `p`.
    #[must_use]
    pub fn formulas(&self) -> Vec<&BoolExpr> {
        match self {
            TaskPart::Safety { p } | TaskPart::Reach { p } => vec![p],
            TaskPart::Response { q, p }
            | TaskPart::Recurrence { q, p }
            | TaskPart::Persistence { q, p }
            | TaskPart::NextResponse { q, p }
            | TaskPart::ConditionalSafety { q, p }
            | TaskPart::Invariance { q, p } => vec![q, p],
        }
    }

    /// The paper's name of this part, as `bt-synth parse` prints it.
    #[must_use]
    pub fn part_name(&self) -> &'static str {
        match self {
            TaskPart::Safety { .. } => "safety",
            TaskPart::Reach { .. } => "reach",
            TaskPart::Response { .. } => "response",
            TaskPart::Recurrence { .. } => "recurrence",
            TaskPart::Persistence { .. } => "persistence",
            TaskPart::NextResponse { .. } => "next-response",
            TaskPart::ConditionalSafety { .. } => "conditional-safety",
            TaskPart::Invariance { .. } => "invariance",
        }
    }

    /// The shape, in ASCII syntax, e.g. `G(q -> F p)`.
    #[must_use]
    pub fn shape(&self) -> &'static str {
        match self {
            TaskPart::Safety { .. } => "G p",
            TaskPart::Reach { .. } => "F p",
            TaskPart::Response { .. } => "G(q -> F p)",
            TaskPart::Recurrence { .. } => "G(q -> GF p)",
            TaskPart::Persistence { .. } => "G(q -> FG p)",
            TaskPart::NextResponse { .. } => "G(q -> X p)",
            TaskPart::ConditionalSafety { .. } => "G(q -> p)",
            TaskPart::Invariance { .. } => "G(q -> G p)",
        }
    }
}

/// An environment assumption conjunct (paper eq. 3, plus the transition forms of the
/// paper's Example 3). `b` and `c` are over any propositions.
#[derive(Clone, Debug, PartialEq)]
pub enum AssumptionPart {
    /// `G b`.
    Always {
        /// Holds at every tick.
        b: BoolExpr,
    },
    /// `GF b`.
    Recurrent {
        /// Holds infinitely often.
        b: BoolExpr,
    },
    /// `FG b`.
    Persistent {
        /// Eventually holds forever.
        b: BoolExpr,
    },
    /// `G(b -> X c)`.
    Transition {
        /// Condition now.
        b: BoolExpr,
        /// Holds at the next tick whenever `b` holds now.
        c: BoolExpr,
    },
    /// `FG(b -> X c)`.
    EventualTransition {
        /// Condition now.
        b: BoolExpr,
        /// From some tick on, holds at the next tick whenever `b` holds now.
        c: BoolExpr,
    },
}

impl AssumptionPart {
    /// Whether it is a safety assumption (`G b`, `G(b -> X c)`): one a finite run can
    /// break.
    #[must_use]
    pub fn is_safety(&self) -> bool {
        matches!(
            self,
            AssumptionPart::Always { .. } | AssumptionPart::Transition { .. }
        )
    }

    /// Its Boolean formulas: `b`, then `c` where there is one.
    #[must_use]
    pub fn formulas(&self) -> Vec<&BoolExpr> {
        match self {
            AssumptionPart::Always { b }
            | AssumptionPart::Recurrent { b }
            | AssumptionPart::Persistent { b } => vec![b],
            AssumptionPart::Transition { b, c } | AssumptionPart::EventualTransition { b, c } => {
                vec![b, c]
            }
        }
    }

    /// The paper's name of this part.
    #[must_use]
    pub fn part_name(&self) -> &'static str {
        match self {
            AssumptionPart::Always { .. } => "invariant",
            AssumptionPart::Recurrent { .. } => "fairness",
            AssumptionPart::Persistent { .. } => "persistence",
            AssumptionPart::Transition { .. } => "transition",
            AssumptionPart::EventualTransition { .. } => "eventual-transition",
        }
    }

    /// The shape, in ASCII syntax.
    #[must_use]
    pub fn shape(&self) -> &'static str {
        match self {
            AssumptionPart::Always { .. } => "G b",
            AssumptionPart::Recurrent { .. } => "GF b",
            AssumptionPart::Persistent { .. } => "FG b",
            AssumptionPart::Transition { .. } => "G(b -> X c)",
            AssumptionPart::EventualTransition { .. } => "FG(b -> X c)",
        }
    }
}

/// The accepted task shapes, for error messages.
pub(crate) const TASK_SHAPES: &str =
    "G p, F p, GF p, FG p, G(q -> F p), G(q -> GF p), G(q -> FG p), \
G(q -> X p), G(q -> p), G(q -> G p), joined by & (p over agent propositions, q over any)";

/// The accepted assumption shapes, for error messages.
pub(crate) const ASSUMPTION_SHAPES: &str =
    "G b, GF b, FG b, G(b -> X c), FG(b -> X c), joined by & (b, c over any propositions)";
