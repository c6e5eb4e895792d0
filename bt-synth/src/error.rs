//! The library's one error type.
//!
//! Every error that comes from a spec carries a [`Location`]: the spec's display name
//! (see [`crate::files::display_name`]), a 1-based line and column, and the source line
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
#[non_exhaustive]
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
    /// Secondary places in the spec that take part, each with what it has to do with the
    /// error (for `Unsatisfiable`: the conjuncts and assumptions that block).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub labels: Vec<Label>,
    /// For `Unsatisfiable`: which conjunct fails, from where, and the reasoning.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub explanation: Option<Box<Explanation>>,
}

/// A secondary place an [`Error`] points at, and why.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Label {
    /// Where (its snippet's carets mark the span).
    #[serde(flatten)]
    pub location: Location,
    /// What this place has to do with the error, e.g. "every state satisfying `hot`
    /// violates this".
    pub message: String,
}

/// Why a task has no solution, as structured data (for compiler messages and JSON).
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize)]
#[non_exhaustive]
pub struct Explanation {
    /// The conjunct that cannot be met, as written in the spec.
    pub conjunct: String,
    /// The state it was checked from.
    pub state: String,
    /// Why, in one or two plain sentences.
    pub reason: String,
    /// The chain of reasoning, one step each.
    pub chain: Vec<String>,
    /// A play of derive mode's tree against the environment's counter-strategy for the
    /// smallest unsolvable set of conjuncts, from the start: a prefix and the cycle it
    /// then repeats, or a prefix ending in a violation (empty when none was drawn).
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
    #[must_use]
    pub fn new(kind: ErrorKind, message: impl Into<String>) -> Self {
        Error {
            kind,
            message: message.into(),
            location: None,
            help: None,
            notes: Vec::new(),
            labels: Vec::new(),
            explanation: None,
        }
    }

    /// Attach a location.
    #[must_use]
    pub fn at(mut self, location: Location) -> Self {
        self.location = Some(Box::new(location));
        self
    }

    /// Attach a hint.
    #[must_use]
    pub fn with_help(mut self, help: impl Into<String>) -> Self {
        self.help = Some(help.into());
        self
    }

    /// Attach a secondary label: `location` and what it has to do with the error.
    #[must_use]
    pub fn with_label(mut self, location: Location, message: impl Into<String>) -> Self {
        self.labels.push(Label {
            location,
            message: message.into(),
        });
        self
    }

    /// Attach a note (one step of structured reasoning).
    #[must_use]
    pub fn with_note(mut self, note: impl Into<String>) -> Self {
        self.notes.push(note.into());
        self
    }

    /// The location's `file:line:column`, when there is one.
    #[must_use]
    pub fn position(&self) -> Option<String> {
        self.location
            .as_ref()
            .map(|l| format!("{}:{}:{}", l.file, l.line, l.column))
    }
}

/// rustc's layout: the message, `--> file:line:col`, the source lines with `^` under the
/// primary span and `-` under each secondary label, then the explanation's chain and the
/// notes as `= note:` lines and the hint as `= help:`.
impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.message)?;
        let mut marks: Vec<Mark> = self
            .location
            .as_deref()
            .map(|l| Mark::new(l, '^', None))
            .into_iter()
            .chain(
                self.labels
                    .iter()
                    .map(|l| Mark::new(&l.location, '-', Some(&l.message))),
            )
            .collect();
        // One snippet per file, the primary's first; in it, each source line once, in
        // order, with its marks below it: the primary's, then by column.
        let first = marks.first().map(|m| m.file);
        marks.sort_by_key(|m| (Some(m.file) != first, m.file, m.line, !m.primary, m.column));
        let width = marks
            .iter()
            .map(|m| m.line.to_string().len())
            .max()
            .unwrap_or(1);
        for (i, m) in marks.iter().enumerate() {
            let prev = i.checked_sub(1).map(|p| &marks[p]);
            // A location without a snippet (a file too large to read) is its header alone.
            let bare = m.source.is_empty() && m.marker.is_empty();
            if prev.is_none_or(|p| p.file != m.file) {
                // The header names the primary span, or the file's first label.
                let at = marks
                    .iter()
                    .find(|o| o.file == m.file && o.primary)
                    .unwrap_or(m);
                let arrow = if i == 0 { "-->" } else { ":::" };
                write!(
                    f,
                    "\n{:width$}{arrow} {}:{}:{}",
                    "", at.file, at.line, at.column
                )?;
                if bare {
                    continue;
                }
                write!(f, "\n{:width$} |", "")?;
            } else if bare {
                continue;
            } else if prev.is_some_and(|p| (p.line, p.source) == (m.line, m.source)) {
                write!(f, "\n{:width$} | {}", "", m.marker)?;
                continue;
            } else if prev.is_some_and(|p| m.line > p.line + 1) {
                write!(f, "\n...")?;
            }
            write!(f, "\n{:>width$} | {}", m.line, m.source)?;
            write!(f, "\n{:width$} | {}", "", m.marker)?;
        }
        // A step the message already ends with is not said twice.
        let chain = self
            .explanation
            .iter()
            .flat_map(|e| &e.chain)
            .filter(|step| !self.message.ends_with(step.as_str()));
        for note in chain.chain(&self.notes) {
            write!(f, "\n{:width$} = note: {note}", "")?;
        }
        if let Some(help) = &self.help {
            write!(f, "\n{:width$} = help: {help}", "")?;
        }
        Ok(())
    }
}

/// One span to show under its source line: the line, and the marker line below it
/// (`^^^` for the primary span, `--- why` for a label).
struct Mark<'a> {
    primary: bool,
    file: &'a str,
    line: usize,
    column: usize,
    source: &'a str,
    marker: String,
}

impl<'a> Mark<'a> {
    fn new(l: &'a Location, under: char, message: Option<&str>) -> Mark<'a> {
        let mut lines = l.snippet.lines();
        let source = lines.next().unwrap_or("");
        let mut marker = lines.next().unwrap_or("").replace('^', &under.to_string());
        if let Some(message) = message {
            marker.push(' ');
            marker.push_str(message);
        }
        Mark {
            primary: message.is_none(),
            file: &l.file,
            line: l.line,
            column: l.column,
            source,
            marker,
        }
    }
}

impl std::error::Error for Error {}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::source::Source;

    /// rustc's layout: the primary's header, each source line once and in order, `^`
    /// under the primary span and `-` with a message under each label, a gap as `...`,
    /// another file under `:::`, the chain then the notes, the help last.
    #[test]
    fn labels_chain_and_help_render_as_rustc_does() {
        let spec = Source::new(
            "s.toml",
            "mode = \"strict\"\ntask = \"G a & F b\"\n\n\nx = 1\n",
        );
        let other = Source::new("t.toml", "y = 2\n");
        let mut e = spec
            .error(ErrorKind::Unsatisfiable, 30..33, "no tree")
            .with_label(spec.location(24..27), "blocks it")
            .with_label(other.location(0..1), "elsewhere")
            .with_label(spec.location(37..38), "later")
            .with_label(spec.location(7..15), "strict")
            .with_note("a note")
            .with_help("drop one");
        e.explanation = Some(Box::new(Explanation {
            chain: vec!["step 1".into(), "step 2".into()],
            ..Default::default()
        }));
        let expected = "no tree
 --> s.toml:2:15
  |
1 | mode = \"strict\"
  |        -------- strict
2 | task = \"G a & F b\"
  |               ^^^
  |         --- blocks it
...
5 | x = 1
  | - later
 ::: t.toml:1:1
  |
1 | y = 2
  | - elsewhere
  = note: step 1
  = note: step 2
  = note: a note
  = help: drop one";
        assert_eq!(e.to_string(), expected);
    }

    #[test]
    fn a_chain_step_the_message_ends_with_is_not_repeated() {
        let mut e = Error::new(ErrorKind::Unsatisfiable, "no tree: the start is bad");
        e.explanation = Some(Box::new(Explanation {
            chain: vec!["the start is bad".into(), "more".into()],
            ..Default::default()
        }));
        assert_eq!(e.to_string(), "no tree: the start is bad\n  = note: more");
    }

    /// A file too large to read has a location but no source line to show.
    #[test]
    fn a_location_without_a_snippet_is_its_header_alone() {
        let e = Error::new(ErrorKind::Limit, "too big").at(Location {
            file: "t.json".into(),
            line: 1,
            column: 1,
            snippet: String::new(),
        });
        assert_eq!(e.to_string(), "too big\n --> t.json:1:1");
    }
}
