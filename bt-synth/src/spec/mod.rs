//! The TOML spec: world, environment propositions, declared assumptions, task, mode.
//!
//! [`Spec::load`] reads a file, [`Spec::parse`] a [`Source`]. Loading checks everything
//! that does not need synthesis and reports the first problem as an [`Error`] located in
//! the file (display name, line, column, snippet), never panicking on any input.
//!
//! ```toml
//! task = "G !obstacle & F A & GF C & G(alarm -> !C)"
//! environment = ["alarm"]       # environment propositions (default [])
//! assumptions = "GF !alarm"     # optional: a formula, or a list of formulas
//! mode = "derive"               # "derive" (default) or "strict"
//! verify = false                # optional
//!
//! [world]
//! kind = "grid"
//! start = "S"                   # a map character (default "S"), or [row, col]
//! propositions = []             # optional: labels no cell carries
//! map = """
//! #######
//! #S.^.A#
//! #..C..#
//! #######
//! """
//! [world.legend]                # every map character but the start's must be listed
//! "#" = ["obstacle"]
//! "." = []
//! "A" = ["A"]
//! "C" = ["C"]
//! "^" = { labels = [], enter = ["north"] }   # one-way: entered only by north moves
//! ```
//!
//! Grid actions are `stay, north, south, east, west`; cell `(r, c)` is state
//! `r * cols + c`. An explicit world instead lists `states`, `actions` (`stay` is
//! implicit), `initial`, `transitions = [{ from, action, to }, ...]` and
//! `[world.labels]` (state name = list of labels). Agent propositions are the labels in
//! order of first appearance, then `propositions`; at most
//! [`MAX_AGENT_PROPS`](crate::limits::MAX_AGENT_PROPS) of them, and at most
//! [`MAX_ENV_PROPS`](crate::limits::MAX_ENV_PROPS) environment propositions.
//! The paper's scenarios are in `examples/specs/`.

// `crate::Error` is large (message, location with snippet, help, notes) and fixed by the
// crate's interface; errors are cold and returned once per load, so boxing buys nothing.

mod explicit;
mod formula;
mod grid;
mod map;
mod names;
mod raw;
pub(crate) mod strings;

use std::ops::Range;
use std::path::Path;

use serde::Deserialize;

use crate::error::{Error, ErrorKind, Result};
use crate::files::display_name;
use crate::limits::{MAX_CONJUNCTS, MAX_SPEC_BYTES};
use crate::ltl::{self, AssumptionPart, Conjunct, Symbols, TaskPart};
use crate::source::Source;
use crate::world::World;

use names::error_at;
use raw::{RawSpec, RawWorld};

/// How synthesis may treat the environment.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Mode {
    /// Derive the environment assumptions the tree needs beyond the declared ones.
    #[default]
    Derive,
    /// No derived assumptions: win against every environment keeping the declared ones.
    Strict,
}

/// A loaded spec: everything synthesis needs, with spans back into the file.
#[derive(Clone, Debug)]
pub struct Spec {
    /// The file's text and display name.
    pub source: Source,
    /// The transition system.
    pub world: World,
    /// Agent propositions (the world's labels) and environment propositions.
    pub symbols: Symbols,
    /// The task's conjuncts; spans are byte ranges in `source`.
    pub task: Vec<Conjunct<TaskPart>>,
    /// The declared assumptions' conjuncts; spans are byte ranges in `source`.
    pub assumptions: Vec<Conjunct<AssumptionPart>>,
    /// The mode.
    pub mode: Mode,
    /// Whether synthesis must verify its own output.
    pub verify: bool,
    /// Where the task string is in `source`.
    pub task_span: Range<usize>,
    /// Where the `mode` value is in `source`, when the spec sets one.
    pub mode_span: Option<Range<usize>>,
}

impl Spec {
    /// Read and check the spec file at `path`. Errors name the file by
    /// [`display_name`]`(path)`. FIFOs, devices and files over
    /// [`MAX_SPEC_BYTES`] are refused before reading.
    pub fn load(path: &Path) -> Result<Spec> {
        Spec::load_named(path, &display_name(path))
    }

    /// Read and check the spec file at `path`, naming it `display_name` in errors (the
    /// macro passes the path as the user wrote it, relative to their crate).
    pub fn load_named(path: &Path, display_name: &str) -> Result<Spec> {
        let bytes = crate::files::read_capped(path, display_name, "spec", MAX_SPEC_BYTES)?;
        Spec::parse_bytes(display_name, bytes)
    }

    /// Check the spec held in `bytes`, which need not be valid UTF-8: if it is not, the
    /// error is a [`ErrorKind::Syntax`] pointing at the first invalid byte.
    pub fn parse_bytes(name: impl Into<String>, bytes: Vec<u8>) -> Result<Spec> {
        let name = name.into();
        match String::from_utf8(bytes) {
            Ok(text) => Spec::parse(Source::new(name, text)),
            Err(e) => {
                let at = e.utf8_error().valid_up_to();
                let byte = e.as_bytes()[at];
                // The text up to `at` is intact in the lossy copy, so the location is exact.
                let source = Source::new(name, String::from_utf8_lossy(e.as_bytes()).into_owned());
                Err(source
                    .error(
                        ErrorKind::Syntax,
                        at..at + 1,
                        format!("the spec is not valid UTF-8: byte 0x{byte:02X} cannot start or continue a character here"),
                    )
                    .with_help("save the file as UTF-8"))
            }
        }
    }

    /// Check the spec held in `source`.
    pub fn parse(source: Source) -> Result<Spec> {
        if source.text.len() as u64 > MAX_SPEC_BYTES {
            return Err(source.error(
                ErrorKind::Limit,
                MAX_SPEC_BYTES as usize..MAX_SPEC_BYTES as usize + 1,
                format!(
                    "the spec is {} bytes; at most {MAX_SPEC_BYTES} are supported",
                    source.text.len()
                ),
            ));
        }
        let raw = {
            let doc = toml_edit::ImDocument::parse(source.text.as_str())
                .map_err(|e| syntax_error(&source, &e))?;
            RawSpec::deserialize(toml_edit::de::Deserializer::from(doc))
                .map_err(|e| shape_error(&source, &e))?
        };
        let world = build_world(&source, &raw.world)?;
        let env = names::environment(&source, &raw.environment, world.props())?;
        let symbols = Symbols {
            agent: world.props().to_vec(),
            env,
        };
        let task = formula::parse(&source, &raw.task, |t| ltl::parse_task(t, &symbols))?;
        too_many(&source, &task, "the task has")?;
        let mut assumptions = Vec::new();
        if let Some(list) = raw.assumptions {
            let span = list.span();
            for f in list.into_inner().into_list(span) {
                let parsed = formula::parse(&source, &f, |t| ltl::parse_assumptions(t, &symbols))?;
                assumptions.extend(parsed);
                too_many(&source, &assumptions, "the declared assumptions have")?;
            }
        }
        let mode = match raw.mode.as_ref().map(|m| (m, m.get_ref().as_str())) {
            None | Some((_, "derive")) => Mode::Derive,
            Some((_, "strict")) => Mode::Strict,
            Some((m, other)) => {
                return Err(error_at(
                    &source,
                    ErrorKind::Spec,
                    m,
                    format!("unknown mode {other:?}; expected \"derive\" or \"strict\""),
                )
                .with_help("derive (the default) lets synthesis derive environment assumptions; strict does not"))
            }
        };
        Ok(Spec {
            world,
            symbols,
            task,
            assumptions,
            mode,
            verify: raw.verify,
            task_span: raw.task.span(),
            mode_span: raw.mode.as_ref().map(|m| m.span()),
            source,
        })
    }
}

/// An error at the first conjunct past [`MAX_CONJUNCTS`], if there is one (`what`
/// is the sentence's subject and verb).
fn too_many<K>(source: &Source, conjuncts: &[ltl::Conjunct<K>], what: &str) -> Result<()> {
    match conjuncts.get(MAX_CONJUNCTS) {
        None => Ok(()),
        Some(c) => Err(source.error(
            ErrorKind::Limit,
            c.span.clone(),
            format!(
                "{what} {} conjuncts; at most {MAX_CONJUNCTS} are supported",
                conjuncts.len()
            ),
        )),
    }
}

/// Invalid TOML.
fn syntax_error(source: &Source, e: &toml_edit::TomlError) -> Error {
    let span = e.span().unwrap_or(0..0);
    // toml_edit puts what it expected on later lines; keep the message to one sentence.
    let mut lines = e.message().trim().lines();
    let first = lines.next().unwrap_or("invalid TOML");
    let err = source.error(ErrorKind::Syntax, span, format!("invalid TOML: {first}"));
    let rest: Vec<&str> = lines.map(str::trim).filter(|l| !l.is_empty()).collect();
    if rest.is_empty() {
        err
    } else {
        err.with_help(rest.join("; "))
    }
}

/// Valid TOML of the wrong shape: a missing, unknown or mistyped field.
fn shape_error(source: &Source, e: &toml_edit::de::Error) -> Error {
    let span = e.span().unwrap_or(0..0);
    source.error(ErrorKind::Spec, span, e.message().trim().to_string())
}

/// The field names of each world kind, for "belongs to the other kind" errors.
const GRID_FIELDS: &str = "kind, map, legend, start, propositions";
const EXPLICIT_FIELDS: &str = "kind, states, actions, initial, transitions, labels, propositions";

/// The two kinds of world.
#[derive(Clone, Copy)]
enum WorldKind {
    Grid,
    Explicit,
}

fn build_world(source: &Source, world: &RawWorld) -> Result<World> {
    let kind = match world.kind.get_ref().as_str() {
        "grid" => WorldKind::Grid,
        "explicit" => WorldKind::Explicit,
        other => {
            return Err(error_at(
                source,
                ErrorKind::Spec,
                &world.kind,
                format!("unknown world kind {other:?}; expected \"grid\" or \"explicit\""),
            ))
        }
    };
    let first = |list: &Option<Vec<toml::Spanned<String>>>| {
        list.as_ref().map(|l| l.first().map(|s| s.span()))
    };
    // Each field that only the other kind uses, and where it is (its first entry for
    // containers, which have no span of their own; `None` for an empty one).
    let misplaced: Vec<(&str, Option<Option<Range<usize>>>)> = match kind {
        WorldKind::Grid => vec![
            ("states", first(&world.states)),
            ("actions", first(&world.actions)),
            ("initial", world.initial.as_ref().map(|s| Some(s.span()))),
            (
                "transitions",
                world
                    .transitions
                    .as_ref()
                    .map(|t| t.first().map(|t| t.span())),
            ),
            (
                "labels",
                world
                    .labels
                    .as_ref()
                    .map(|l| l.0.first().map(|(k, _)| k.span())),
            ),
        ],
        WorldKind::Explicit => vec![
            ("map", world.map.as_ref().map(|m| Some(m.span()))),
            ("start", world.start.as_ref().map(|s| Some(s.span()))),
            (
                "legend",
                world
                    .legend
                    .as_ref()
                    .map(|l| l.0.first().map(|(k, _)| k.span())),
            ),
        ],
    };
    if let Some((field, at)) = misplaced.into_iter().find(|(_, at)| at.is_some()) {
        let (this, other, fields) = match kind {
            WorldKind::Grid => ("grid", "explicit", GRID_FIELDS),
            WorldKind::Explicit => ("explicit", "grid", EXPLICIT_FIELDS),
        };
        let span = at.flatten().unwrap_or_else(|| world.kind.span());
        return Err(source
            .error(
                ErrorKind::Spec,
                span,
                format!("`{field}` belongs to {other} worlds, but this world is {this}"),
            )
            .with_help(format!("{this} worlds take: {fields}")));
    }
    match kind {
        WorldKind::Grid => grid::build(source, world),
        WorldKind::Explicit => explicit::build(source, world),
    }
}

#[cfg(test)]
mod tests;
