//! Reading a grid map's text into cells, in one pass over the text.
//!
//! Works on the decoded map string; errors carry byte ranges in that string and the
//! caller maps them into the file (see [`super::strings`]). Nothing here allocates more
//! than the text's size, so a huge or malformed map fails fast instead of exhausting
//! memory.

use std::collections::HashMap;
use std::ops::Range;

use crate::error::ErrorKind;

use crate::limits::MAX_GRID_CELLS;
use crate::world::DirectionSet;

/// What a legend character means.
#[derive(Clone, Copy, Debug)]
pub(super) struct CellKind {
    pub labels: u64,
    pub enter: DirectionSet,
}

/// Map characters to their meaning; ASCII goes through a table, since maps are large.
pub(super) struct Legend {
    ascii: [Option<CellKind>; 128],
    other: HashMap<char, CellKind>,
}

impl Legend {
    pub(super) fn new() -> Self {
        Legend {
            ascii: [None; 128],
            other: HashMap::new(),
        }
    }

    pub(super) fn insert(&mut self, c: char, kind: CellKind) {
        match self.ascii.get_mut(c as usize) {
            Some(slot) => *slot = Some(kind),
            None => {
                self.other.insert(c, kind);
            }
        }
    }

    pub(super) fn get(&self, c: char) -> Option<CellKind> {
        match self.ascii.get(c as usize) {
            Some(k) => *k,
            None => self.other.get(&c).copied(),
        }
    }
}

/// A map read into row-major cells.
#[derive(Debug)]
pub(super) struct Map {
    pub rows: usize,
    pub cols: usize,
    pub cells: Vec<char>,
    pub labels: Vec<u64>,
    pub enter: Vec<DirectionSet>,
    /// The cell holding the start character, and its byte offset in the map text.
    pub start: Option<((usize, usize), usize)>,
}

/// A problem at a byte range of the map text, or with the map as a whole (`None`).
#[derive(Debug)]
pub(super) struct MapError {
    /// `World`, or `Limit` for a map over [`MAX_GRID_CELLS`].
    pub kind: ErrorKind,
    pub range: Option<Range<usize>>,
    pub message: String,
    pub help: Option<String>,
}

fn fail<T>(
    range: Option<Range<usize>>,
    message: String,
    help: Option<&str>,
) -> Result<T, MapError> {
    Err(MapError {
        kind: ErrorKind::World,
        range,
        message,
        help: help.map(str::to_string),
    })
}

/// Read `text` (one row per line; one trailing newline and each line's trailing `\r`
/// ignored). `start` is the start character, if the start is given as one: a cell holding
/// it is free with no labels unless the legend says otherwise, and it must occur once.
pub(super) fn read(text: &str, legend: &Legend, start: Option<char>) -> Result<Map, MapError> {
    let body = text.strip_suffix('\n').unwrap_or(text);
    let first = body.split('\n').next().unwrap_or("");
    let first = first.strip_suffix('\r').unwrap_or(first);
    if body.is_empty() || first.is_empty() {
        let what = if body.is_empty() {
            "the map is empty"
        } else {
            "row 0 of the map is empty"
        };
        return fail(
            None,
            what.to_string(),
            Some("draw one line of map characters per row"),
        );
    }
    let cols = first.chars().count();
    let rows = body.bytes().filter(|&b| b == b'\n').count() + 1;
    match rows.checked_mul(cols) {
        Some(n) if n <= MAX_GRID_CELLS => {}
        _ => {
            return Err(MapError {
                kind: ErrorKind::Limit,
                range: None,
                message: format!(
                    "the map has {rows} rows of {cols} cells; at most {MAX_GRID_CELLS} cells are supported"
                ),
                help: None,
            })
        }
    }
    let n = rows * cols;
    let mut map = Map {
        rows,
        cols,
        cells: Vec::with_capacity(n),
        labels: Vec::with_capacity(n),
        enter: Vec::with_capacity(n),
        start: None,
    };
    let free = CellKind {
        labels: 0,
        enter: DirectionSet::ALL,
    };
    let mut line_start = 0;
    for (r, raw_line) in body.split('\n').enumerate() {
        let line = raw_line.strip_suffix('\r').unwrap_or(raw_line);
        let mut col = 0;
        for (i, c) in line.char_indices() {
            let at = line_start + i;
            let here = at..at + c.len_utf8();
            if col == cols {
                let width = line.chars().count();
                return fail(
                    Some(here),
                    format!("row {r} of the map has {width} cells, expected width {cols} (the width of row 0)"),
                    Some("every row of the map must have the same number of characters"),
                );
            }
            let kind = match legend.get(c) {
                Some(k) => k,
                None if Some(c) == start => free,
                None => {
                    return fail(
                        Some(here),
                        format!("map character {c:?} at ({r}, {col}) is not in the legend"),
                        Some(&format!(
                            "add it to [world.legend], for example {:?} = []",
                            c.to_string()
                        )),
                    )
                }
            };
            if Some(c) == start {
                if let Some(((r0, c0), _)) = map.start {
                    return fail(
                        Some(here),
                        format!("a second start cell {c:?} at ({r}, {col}); the first is at ({r0}, {c0})"),
                        Some("exactly one cell may hold the start character"),
                    );
                }
                map.start = Some(((r, col), at));
            }
            map.cells.push(c);
            map.labels.push(kind.labels);
            map.enter.push(kind.enter);
            col += 1;
        }
        if col < cols {
            let at = line_start + line.len();
            return fail(
                Some(at..at),
                format!("row {r} of the map has {col} cells, expected width {cols} (the width of row 0)"),
                Some("every row of the map must have the same number of characters"),
            );
        }
        line_start += raw_line.len() + 1;
    }
    Ok(map)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn legend() -> Legend {
        let mut l = Legend::new();
        l.insert(
            '#',
            CellKind {
                labels: 1,
                enter: DirectionSet::ALL,
            },
        );
        l.insert(
            '.',
            CellKind {
                labels: 0,
                enter: DirectionSet::ALL,
            },
        );
        l.insert(
            'é',
            CellKind {
                labels: 2,
                enter: DirectionSet::NONE,
            },
        );
        l
    }

    #[test]
    fn reads_rows_and_finds_the_start() {
        let m = read("###\r\n#S.\r\n#é#\n", &legend(), Some('S')).unwrap();
        assert_eq!((m.rows, m.cols), (3, 3));
        assert_eq!(m.start, Some(((1, 1), 6)));
        assert_eq!(m.labels, [1, 1, 1, 1, 0, 0, 1, 2, 1]);
        assert_eq!(m.cells[7], 'é');
    }

    #[test]
    fn ragged_rows_point_at_the_first_cell_past_or_short_of_the_width() {
        let e = read("###\n####\n", &legend(), None).unwrap_err();
        assert_eq!(e.range, Some(7..8));
        assert!(e.message.contains("expected width 3"), "{}", e.message);
        let e = read("###\n##\n###", &legend(), None).unwrap_err();
        assert_eq!(e.range, Some(6..6));
    }

    #[test]
    fn unknown_characters_and_second_starts_are_located() {
        let e = read("#.x", &legend(), None).unwrap_err();
        assert_eq!(e.range, Some(2..3));
        let e = read("S.S", &legend(), Some('S')).unwrap_err();
        assert_eq!(e.range, Some(2..3));
    }

    #[test]
    fn empty_and_oversized_maps_are_errors() {
        assert!(read("", &legend(), None).is_err());
        assert!(read("\n", &legend(), None).is_err());
        assert!(read("\n###", &legend(), None).is_err());
        let huge = "#".repeat(MAX_GRID_CELLS + 1);
        assert!(read(&huge, &legend(), None)
            .unwrap_err()
            .message
            .contains("at most"));
    }
}
