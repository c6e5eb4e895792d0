//! `kind = "grid"`: the legend, the start cell and the map, checked with located errors,
//! then handed to [`GridSpec::build`].

use toml::Spanned;

use crate::error::{ErrorKind, Result};
use crate::source::Source;
use crate::spec::map::{self, CellKind, Legend};
use crate::spec::names::{error_at, AgentProps};
use crate::spec::raw::{RawStart, RawWorld};
use crate::spec::strings;
use crate::world::{Direction, DirectionSet, GridSpec, World};

/// The start character when `start` is not given.
const DEFAULT_START: char = 'S';

/// How the spec gives the start cell.
enum Start {
    /// A map character; `span` is where the spec says so (`None` when defaulted).
    Char(char, Option<Spanned<String>>),
    /// Explicit coordinates, with the span of `[row, col]`.
    Cell(usize, usize, std::ops::Range<usize>),
}

/// Build the gridworld of `world`, whose `kind` is `grid`.
pub(super) fn build(source: &Source, world: &RawWorld) -> Result<World> {
    let Some(map_text) = &world.map else {
        return Err(source
            .error(
                ErrorKind::Spec,
                world.kind.span(),
                "a grid world needs a `map`",
            )
            .with_help("add map = \"\"\"...\"\"\" to [world], one line of characters per row"));
    };
    let mut props = AgentProps::default();
    let legend = legend(source, world, &mut props)?;
    if let Some(list) = &world.propositions {
        props.declare(source, list)?;
    }
    let start = start(source, world.start.as_ref())?;
    let start_char = match &start {
        Start::Char(c, _) => Some(*c),
        Start::Cell(..) => None,
    };
    let map = map::read(map_text.get_ref(), &legend, start_char).map_err(|e| {
        let range = match e.range {
            Some(r) => strings::file_range(&source.text, map_text.span(), r),
            None => map_text.span(),
        };
        let err = source.error(e.kind, range, e.message);
        match e.help {
            Some(h) => err.with_help(h),
            None => err,
        }
    })?;
    let cell = match start {
        Start::Char(c, given) => match map.start {
            Some((cell, _)) => cell,
            None => {
                let message = format!("no cell of the map holds the start character {c:?}");
                let err = match given {
                    Some(s) => error_at(source, ErrorKind::World, &s, message),
                    None => source.error(ErrorKind::World, map_text.span(), message),
                };
                return Err(err.with_help(format!(
                    "mark the start cell with {:?}, or give start = [row, col] in [world]",
                    c.to_string()
                )));
            }
        },
        Start::Cell(r, c, span) => {
            if r >= map.rows || c >= map.cols {
                return Err(source.error(
                    ErrorKind::World,
                    span,
                    format!(
                        "start cell ({r}, {c}) is outside the map, which has {} rows and {} columns",
                        map.rows, map.cols
                    ),
                ));
            }
            (r, c)
        }
    };
    GridSpec {
        rows: map.rows,
        cols: map.cols,
        cells: map.cells,
        labels: map.labels,
        enter: map.enter,
        start: cell,
        props: props.into_names(),
    }
    .build()
}

/// Read `[world.legend]`, declaring its labels in order.
fn legend(source: &Source, world: &RawWorld, props: &mut AgentProps) -> Result<Legend> {
    let mut legend = Legend::new();
    let Some(entries) = &world.legend else {
        return Ok(legend);
    };
    for (key, entry) in &entries.0 {
        let mut chars = key.get_ref().chars();
        let c = match (chars.next(), chars.next()) {
            (Some(c), None) => c,
            _ => {
                return Err(error_at(
                    source,
                    ErrorKind::World,
                    key,
                    format!(
                        "legend key {:?} must be exactly one map character",
                        key.get_ref()
                    ),
                ))
            }
        };
        let entry = entry.get_ref();
        let labels = props.bits(source, &entry.labels, &format!("legend entry {c:?}"))?;
        let enter = match &entry.enter {
            None => DirectionSet::ALL,
            Some(moves) => {
                let mut set = DirectionSet::NONE;
                for m in moves {
                    let Some(d) = Direction::from_name(m.get_ref()) else {
                        return Err(error_at(
                            source,
                            ErrorKind::World,
                            m,
                            format!("{:?} is not a grid move", m.get_ref()),
                        )
                        .with_help("a cell may be entered by north, south, east or west moves"));
                    };
                    set.insert(d);
                }
                set
            }
        };
        legend.insert(c, CellKind { labels, enter });
    }
    Ok(legend)
}

/// Read `start`: one map character, or `[row, col]`.
fn start(source: &Source, raw: Option<&Spanned<RawStart>>) -> Result<Start> {
    let Some(raw) = raw else {
        return Ok(Start::Char(DEFAULT_START, None));
    };
    match raw.get_ref() {
        RawStart::Char(s) => {
            let named = Spanned::new(raw.span(), s.clone());
            let mut chars = s.chars();
            match (chars.next(), chars.next()) {
                (Some(c), None) => Ok(Start::Char(c, Some(named))),
                _ => Err(error_at(
                    source,
                    ErrorKind::World,
                    &named,
                    format!("start {s:?} must be exactly one map character, or [row, col]"),
                )),
            }
        }
        RawStart::Cell(v) => match v[..] {
            [r, c] => match (usize::try_from(r), usize::try_from(c)) {
                (Ok(r), Ok(c)) => Ok(Start::Cell(r, c, raw.span())),
                _ => Err(source.error(
                    ErrorKind::World,
                    raw.span(),
                    format!(
                        "start cell ({r}, {c}) is outside the map: rows and columns count from 0"
                    ),
                )),
            },
            _ => Err(source.error(
                ErrorKind::World,
                raw.span(),
                format!("start = [row, col] needs two numbers, not {}", v.len()),
            )),
        },
    }
}
