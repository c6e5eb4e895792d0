//! Gridworlds: a rectangle of cells, the four compass moves plus `stay`, and one-way
//! cells that may only be entered by some moves.
//!
//! This module knows nothing about TOML: the spec layer reads the map and legend,
//! reports located errors, and hands a consistent [`GridSpec`] to [`GridSpec::build`].

// `crate::Error` is large (message, location with snippet, help, notes) and fixed by the
// crate's interface; errors are cold and returned once per load, so boxing buys nothing.

use crate::error::{Error, ErrorKind, Result};
use crate::limits::MAX_GRID_CELLS;
use crate::world::{Layout, World};

/// The action names of every gridworld, in action-index order (`stay` is
/// [`STAY`](crate::world::STAY), then the directions in [`Direction::ALL`] order).
pub(crate) const GRID_ACTIONS: [&str; 5] = ["stay", "north", "south", "east", "west"];

/// A compass move on a grid. Row 0 is the top row, so `North` decreases the row.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) enum Direction {
    /// One row up.
    North,
    /// One row down.
    South,
    /// One column right.
    East,
    /// One column left.
    West,
}

impl Direction {
    /// All four, in action-index order.
    pub(crate) const ALL: [Direction; 4] = [
        Direction::North,
        Direction::South,
        Direction::East,
        Direction::West,
    ];

    /// The move's name as specs and action lists spell it (`"north"`, ...).
    pub(crate) fn name(self) -> &'static str {
        GRID_ACTIONS[self.action() as usize]
    }

    /// The direction called `name`, if any.
    pub(crate) fn from_name(name: &str) -> Option<Direction> {
        Direction::ALL.into_iter().find(|d| d.name() == name)
    }

    /// The move's action index in a gridworld (1 to 4; 0 is `stay`).
    pub(crate) fn action(self) -> u8 {
        match self {
            Direction::North => 1,
            Direction::South => 2,
            Direction::East => 3,
            Direction::West => 4,
        }
    }

    /// The target of the move from `(row, col)` on a `rows` x `cols` grid, or `None`
    /// when it would leave the map.
    pub(crate) fn step(
        self,
        row: usize,
        col: usize,
        rows: usize,
        cols: usize,
    ) -> Option<(usize, usize)> {
        match self {
            Direction::North => row.checked_sub(1).map(|r| (r, col)),
            Direction::South => (row + 1 < rows).then_some((row + 1, col)),
            Direction::East => (col + 1 < cols).then_some((row, col + 1)),
            Direction::West => col.checked_sub(1).map(|c| (row, c)),
        }
    }

    fn bit(self) -> u8 {
        1 << (self.action() - 1)
    }
}

/// A set of [`Direction`]s: the moves by which a cell may be entered.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) struct DirectionSet(u8);

impl DirectionSet {
    /// Every direction: an ordinary cell.
    pub(crate) const ALL: DirectionSet = DirectionSet(0b1111);
    /// No direction: a cell nothing can move into.
    pub(crate) const NONE: DirectionSet = DirectionSet(0);

    /// Whether `d` is in the set.
    pub(crate) fn contains(self, d: Direction) -> bool {
        self.0 & d.bit() != 0
    }

    /// Add `d`.
    pub(crate) fn insert(&mut self, d: Direction) {
        self.0 |= d.bit();
    }
}

impl FromIterator<Direction> for DirectionSet {
    fn from_iter<I: IntoIterator<Item = Direction>>(iter: I) -> Self {
        let mut set = DirectionSet::NONE;
        for d in iter {
            set.insert(d);
        }
        set
    }
}

/// A gridworld ready to be built: every vector is row-major with `rows * cols` entries.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct GridSpec {
    /// Number of rows.
    pub rows: usize,
    /// Number of columns.
    pub cols: usize,
    /// The map character of each cell (kept for drawings).
    pub cells: Vec<char>,
    /// The label bitset of each cell (bit `i` is `props[i]`).
    pub labels: Vec<u64>,
    /// The moves by which each cell may be entered.
    pub enter: Vec<DirectionSet>,
    /// The start cell, `(row, col)`.
    pub start: (usize, usize),
    /// Agent proposition names, at most 64.
    pub props: Vec<String>,
}

impl GridSpec {
    /// Build the transition system: cell `(r, c)` is state `r * cols + c`; a move off the
    /// map or into a cell that may not be entered that way leaves the agent in place.
    /// Linear in the number of cells. Fails (without a location) only if the parts are
    /// inconsistent, which the spec loader rules out with located errors first.
    pub(crate) fn build(self) -> Result<World> {
        let GridSpec {
            rows,
            cols,
            cells,
            labels,
            enter,
            start,
            props,
        } = self;
        let n = rows
            .checked_mul(cols)
            .filter(|&n| n > 0 && n <= MAX_GRID_CELLS);
        let Some(n) = n else {
            return Err(Error::new(
                ErrorKind::World,
                format!("a {rows} x {cols} grid has no cells or too many"),
            ));
        };
        if cells.len() != n || labels.len() != n || enter.len() != n {
            return Err(Error::new(
                ErrorKind::World,
                "grid cells, labels and entry sets must each have rows * cols entries",
            ));
        }
        if start.0 >= rows || start.1 >= cols {
            return Err(Error::new(
                ErrorKind::World,
                format!("start cell {start:?} is outside the {rows} x {cols} grid"),
            ));
        }
        if props.len() > 64 {
            return Err(Error::new(
                ErrorKind::World,
                "at most 64 agent propositions",
            ));
        }
        let mut next = Vec::with_capacity(n * GRID_ACTIONS.len());
        for r in 0..rows {
            for c in 0..cols {
                let here = (r * cols + c) as u32;
                next.push(here);
                for d in Direction::ALL {
                    let target = d
                        .step(r, c, rows, cols)
                        .map(|(tr, tc)| tr * cols + tc)
                        .filter(|&t| enter[t].contains(d));
                    next.push(target.map_or(here, |t| t as u32));
                }
            }
        }
        let initial = (start.0 * cols + start.1) as u32;
        let actions = GRID_ACTIONS.iter().map(|a| a.to_string()).collect();
        let layout = Layout::Grid { rows, cols, cells };
        Ok(World::from_parts(
            actions, next, initial, props, labels, layout,
        ))
    }
}

/// An open grid of `rows` x `cols` unlabelled cells, starting top left (for tests).
#[cfg(test)]
pub(crate) fn open_grid(rows: usize, cols: usize) -> GridSpec {
    GridSpec {
        rows,
        cols,
        cells: vec!['.'; rows * cols],
        labels: vec![0; rows * cols],
        enter: vec![DirectionSet::ALL; rows * cols],
        start: (0, 0),
        props: Vec::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(rows: usize, cols: usize) -> GridSpec {
        open_grid(rows, cols)
    }

    #[test]
    fn moves_off_the_map_stay_in_place() {
        let w = spec(2, 3).build().unwrap();
        assert_eq!(w.num_states(), 6);
        assert_eq!(w.actions(), GRID_ACTIONS);
        assert_eq!(w.tau(0, Direction::North.action()), Some(0));
        assert_eq!(w.tau(0, Direction::West.action()), Some(0));
        assert_eq!(w.tau(0, Direction::East.action()), Some(1));
        assert_eq!(w.tau(0, Direction::South.action()), Some(3));
        assert_eq!(w.tau(5, Direction::South.action()), Some(5));
        assert_eq!(w.tau(4, crate::world::STAY), Some(4));
    }

    #[test]
    fn one_way_cells_are_entered_only_by_their_moves() {
        let mut g = spec(3, 1);
        g.enter[1] = [Direction::North].into_iter().collect();
        let w = g.build().unwrap();
        // From below, moving north enters the one-way cell; from above, moving south is blocked.
        assert_eq!(w.tau(2, Direction::North.action()), Some(1));
        assert_eq!(w.tau(0, Direction::South.action()), Some(0));
        // Leaving it is unrestricted.
        assert_eq!(w.tau(1, Direction::North.action()), Some(0));
    }

    #[test]
    fn inconsistent_parts_are_errors_not_panics() {
        let mut g = spec(2, 2);
        g.labels.pop();
        assert!(g.build().is_err());
        let mut g = spec(2, 2);
        g.start = (2, 0);
        assert!(g.build().is_err());
        assert!(spec(0, 5).build().is_err());
    }

    #[test]
    fn direction_names_round_trip() {
        for d in Direction::ALL {
            assert_eq!(Direction::from_name(d.name()), Some(d));
        }
        assert_eq!(Direction::from_name("stay"), None);
    }
}
