//! The library's one error type.
//!
//! Every error that comes from a spec carries a [`Location`]: the spec's display name
//! (see [`crate::fsio::display_name`]), a 1-based line and column, and the source line
//! with a caret under the offending bytes, so the message reads like a compiler's.

use std::fmt;

use serde::Serialize;

/// What class of problem an [`Error`] reports.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ErrorKind {
    /// The spec file could not be read.
    Io,
    /// The spec is not valid TOML, or not valid UTF-8.
    Syntax,
    /// A field of the spec is missing, has the wrong type, or is inconsistent.
    Spec,
    /// The world (map, legend, states, transitions) is malformed.
    World,
    /// A formula does not parse.
    Formula,
    /// A formula parses but lies outside the supported LTL fragment.
    Fragment,
    /// A formula names a proposition that nothing declares.
    UnknownProposition,
    /// The task has no solution in this world under these assumptions.
    Unsatisfiable,
    /// The requested feature is not implemented yet.
    NotImplemented,
    /// A tree (read from JSON) is malformed or does not fit the world.
    Tree,
    /// A tree fails verification: a counterexample, or assumptions that make it vacuous.
    Unverified,
    /// Code generation failed: a bad module name or option, or an output file that
    /// could not be written.
    Codegen,
    /// An input exceeds one of the limits of [`crate::limits`].
    Limit,
}

/// Where in a spec file an error points.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Location {
    /// The spec's display name: relative to the current directory when the file is
    /// under it, else as the user gave it (the macro: as written in the crate).
    pub file: String,
    /// 1-based line.
    pub line: usize,
    /// 1-based column, counted in characters.
    pub column: usize,
    /// The source line, and below it a caret line marking the span.
    pub snippet: String,
}

/// The library's error: a kind, a message, and where it points.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Error {
    /// The class of problem.
    pub kind: ErrorKind,
    /// One or two plain sentences saying what is wrong.
    pub message: String,
    /// Where in the spec, when the error comes from a spec (boxed: keeps `Result`s small).
    pub location: Option<Box<Location>>,
    /// A hint: the accepted shapes, the nearest declared name, ...
    pub help: Option<String>,
    /// Further detail, one line each.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub notes: Vec<String>,
    /// For `Unsatisfiable`: which conjunct fails, from where, and the reasoning.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub explanation: Option<Box<Explanation>>,
}

/// Why a task has no solution, as structured data (for compiler messages and JSON).
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize)]
pub struct Explanation {
    /// The conjunct that cannot be met, as written in the spec.
    pub conjunct: String,
    /// The state it was checked from.
    pub state: String,
    /// Why, in one or two plain sentences.
    pub reason: String,
    /// The chain of reasoning, one step each.
    pub chain: Vec<String>,
    /// A play against the environment's counter-strategy, from the start: a prefix and
    /// the cycle it then repeats (empty when none was drawn).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub counter_play: Vec<PlayStep>,
}

/// One tick of a play: where the agent is, what it sees, what it does.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize)]
pub struct PlayStep {
    /// The tick.
    pub tick: usize,
    /// The state's name.
    pub state: String,
    /// The state's index in the world.
    pub state_index: u32,
    /// The environment propositions that hold.
    pub env: Vec<String>,
    /// The action taken.
    pub action: String,
    /// Whether this step is on the repeated cycle.
    pub cycle: bool,
    /// Whether a safety conjunct fails here.
    pub violation: bool,
}

/// The library's `Result`.
pub type Result<T, E = Error> = std::result::Result<T, E>;

impl Error {
    /// An error of `kind` with `message` and no location.
    pub fn new(kind: ErrorKind, message: impl Into<String>) -> Self {
        Error {
            kind,
            message: message.into(),
            location: None,
            help: None,
            notes: Vec::new(),
            explanation: None,
        }
    }

    /// Attach a location.
    pub fn at(mut self, location: Location) -> Self {
        self.location = Some(Box::new(location));
        self
    }

    /// Attach a hint.
    pub fn with_help(mut self, help: impl Into<String>) -> Self {
        self.help = Some(help.into());
        self
    }

    /// Attach a note (one step of structured reasoning).
    pub fn with_note(mut self, note: impl Into<String>) -> Self {
        self.notes.push(note.into());
        self
    }

    /// The location's `file:line:column`, when there is one.
    pub fn position(&self) -> Option<String> {
        self.location
            .as_ref()
            .map(|l| format!("{}:{}:{}", l.file, l.line, l.column))
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.message)?;
        if let Some(loc) = &self.location {
            write!(f, "\n  --> {}:{}:{}", loc.file, loc.line, loc.column)?;
            let width = loc.line.to_string().len();
            let mut lines = loc.snippet.lines();
            if let Some(src) = lines.next() {
                write!(f, "\n{:width$} |", "")?;
                write!(f, "\n{} | {}", loc.line, src)?;
                for rest in lines {
                    write!(f, "\n{:width$} | {}", "", rest)?;
                }
            }
        }
        for note in &self.notes {
            write!(f, "\n  = note: {note}")?;
        }
        if let Some(help) = &self.help {
            write!(f, "\n  = help: {help}")?;
        }
        Ok(())
    }
}

impl std::error::Error for Error {}
