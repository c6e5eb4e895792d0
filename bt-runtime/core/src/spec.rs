//! What a generated module says about the spec it came from: each conjunct of the task
//! and of the environment assumptions, with its form in the fragment and where the spec
//! wrote it. The types are here, not in each module, so that every generated module
//! shares them.

/// One conjunct of the task, or one environment assumption the guarantee rests on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Conjunct {
    /// The conjunct's text as the spec writes it (derived ones in the spec's ASCII
    /// syntax), e.g. `GF C` or `G(!alarm -> X(C -> !alarm))`.
    pub text: &'static str,
    /// Its form in the fragment.
    pub kind: ConjunctKind,
    /// Whether it is part of the task, a declared assumption or a derived one.
    pub origin: Origin,
    /// The line of the spec file it is written on (1-based); `None` for a derived
    /// assumption, which no file holds.
    pub line: Option<u32>,
}

/// Where a [`Conjunct`] comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Origin {
    /// A conjunct of the task: what the tree guarantees.
    Task,
    /// An environment assumption the spec declares.
    Declared,
    /// An environment assumption synthesis derived: needed beyond the declared ones.
    Derived,
}

/// The form of a [`Conjunct`] in the fragment: `p` is a Boolean formula over the
/// agent's propositions (the world's labels), `q`, `b` and `c` over any propositions.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ConjunctKind {
    /// Task `G p`: `p` holds at every step.
    Safety,
    /// Task `F p`: `p` holds at some step.
    Reach,
    /// Task `G(q -> F p)`: whenever `q` holds, `p` holds then or later.
    Response,
    /// Task `GF p`, or `G(q -> GF p)`: (once `q` has held) `p` holds infinitely often.
    Recurrence,
    /// Task `FG p`, or `G(q -> FG p)`: (once `q` has held) from some step on `p` holds
    /// forever.
    Persistence,
    /// Task `G(q -> X p)`: whenever `q` holds, `p` holds at the next step.
    NextResponse,
    /// Task `G(q -> p)`: at every step where `q` holds, `p` holds.
    ConditionalSafety,
    /// Task `G(q -> G p)`: once `q` has held, `p` holds at every step from then on.
    Invariance,
    /// Assumption `G b`: `b` holds at every step.
    Always,
    /// Assumption `GF b`: `b` holds infinitely often.
    Recurrent,
    /// Assumption `FG b`: from some step on, `b` holds forever.
    Persistent,
    /// Assumption `G(b -> X c)`: whenever `b` holds, `c` holds at the next step.
    Transition,
    /// Assumption `FG(b -> X c)`: from some step on, whenever `b` holds, `c` holds at the
    /// next step.
    EventualTransition,
}

impl ConjunctKind {
    /// Whether the form is one of the environment assumptions' (`G b`, `GF b`, `FG b`,
    /// `G(b -> X c)`, `FG(b -> X c)`) rather than the task's.
    pub const fn is_assumption(self) -> bool {
        matches!(
            self,
            ConjunctKind::Always
                | ConjunctKind::Recurrent
                | ConjunctKind::Persistent
                | ConjunctKind::Transition
                | ConjunctKind::EventualTransition
        )
    }
}

/// Writes a grid cell's name, `(row, col)`: how generated modules display a grid state.
///
/// Width, fill and alignment are not applied (neither to explicit worlds' names):
/// padding would link core's padding code, about 1.8 KB of flash on a Cortex-M3, into
/// every agent that prints a state.
///
/// ```
/// struct Cell(usize, usize);
/// impl core::fmt::Display for Cell {
///     fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
///         bt_synth_runtime::fmt_cell(self.0, self.1, f)
///     }
/// }
/// assert_eq!(Cell(7, 1).to_string(), "(7, 1)");
/// ```
pub fn fmt_cell(row: usize, col: usize, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
    f.write_fmt(format_args!("({row}, {col})"))
}
