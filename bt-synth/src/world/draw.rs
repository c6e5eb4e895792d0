//! A grid with a run drawn on it, as text.

use super::{Layout, World};

/// Widest drawing, in cells: a larger grid is cropped to the part the run covers.
const MAX_DRAW_COLS: usize = 120;

/// Tallest drawing, in cells.
const MAX_DRAW_ROWS: usize = 60;

/// Cells of the map shown around the run when the drawing is cropped.
const MARGIN: usize = 3;

/// The grid with a run drawn on it: `*` on the prefix's cells, `o` on the cycle's, `X`
/// on `mark` (empty for explicit worlds).
///
/// A grid wider than 120 cells or taller than 60 is cropped to the run's
/// cells and a margin around them, and the drawing starts with a line naming the rows and
/// columns shown. Where the whole run does not fit, the crop keeps the cycle and the mark
/// (where the run ends up), centred, at most that size.
#[must_use]
pub fn draw_path(world: &World, prefix: &[u32], cycle: &[u32], mark: Option<u32>) -> String {
    let Layout::Grid { rows, cols, cells } = world.layout() else {
        return String::new();
    };
    let (rows, cols) = (*rows, *cols);
    let mut grid: Vec<char> = cells.clone();
    for (&s, c) in prefix
        .iter()
        .map(|s| (s, '*'))
        .chain(cycle.iter().map(|s| (s, 'o')))
        .chain(mark.iter().map(|s| (s, 'X')))
    {
        if let Some(cell) = grid.get_mut(s as usize) {
            *cell = c;
        }
    }
    let mut s = String::new();
    let (r0, r1, c0, c1) = if rows <= MAX_DRAW_ROWS && cols <= MAX_DRAW_COLS {
        (0, rows, 0, cols)
    } else {
        let all: Vec<u32> = prefix.iter().chain(cycle).chain(&mark).copied().collect();
        let end: Vec<u32> = cycle.iter().chain(&mark).copied().collect();
        let (r0, r1, c0, c1) = match bounds(&all, rows, cols) {
            Some(b) if b.1 - b.0 <= MAX_DRAW_ROWS && b.3 - b.2 <= MAX_DRAW_COLS => b,
            whole => bounds(&end, rows, cols)
                .or(whole)
                .map_or(fit((0, rows, 0, cols), rows, cols), |b| fit(b, rows, cols)),
        };
        s.push_str(&format!(
            "rows {}..{}, columns {}..{} of the {rows} x {cols} grid\n",
            r0,
            r1 - 1,
            c0,
            c1 - 1
        ));
        (r0, r1, c0, c1)
    };
    for r in r0..r1 {
        s.extend(&grid[r * cols + c0..r * cols + c1]);
        s.push('\n');
    }
    s
}

/// The rows `r0..r1` and columns `c0..c1` holding `states`, with the margin, inside
/// the grid.
fn bounds(states: &[u32], rows: usize, cols: usize) -> Option<(usize, usize, usize, usize)> {
    let cells = states
        .iter()
        .map(|&s| (s as usize / cols, s as usize % cols))
        .filter(|&(r, _)| r < rows);
    let mut out: Option<(usize, usize, usize, usize)> = None;
    for (r, c) in cells {
        let b = out.get_or_insert((r, r, c, c));
        *b = (b.0.min(r), b.1.max(r), b.2.min(c), b.3.max(c));
    }
    out.map(|(r0, r1, c0, c1)| {
        (
            r0.saturating_sub(MARGIN),
            (r1 + MARGIN + 1).min(rows),
            c0.saturating_sub(MARGIN),
            (c1 + MARGIN + 1).min(cols),
        )
    })
}

/// `b` shrunk about its centre to at most the drawing's size.
fn fit(b: (usize, usize, usize, usize), rows: usize, cols: usize) -> (usize, usize, usize, usize) {
    let span = |lo: usize, hi: usize, max: usize, len: usize| {
        if hi - lo <= max {
            return (lo, hi);
        }
        let lo = ((lo + hi) / 2).saturating_sub(max / 2).min(len - max);
        (lo, lo + max)
    };
    let (r0, r1) = span(b.0, b.1, MAX_DRAW_ROWS, rows);
    let (c0, c1) = span(b.2, b.3, MAX_DRAW_COLS, cols);
    (r0, r1, c0, c1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::world::grid::open_grid;

    fn world(rows: usize, cols: usize) -> World {
        open_grid(rows, cols).build().unwrap()
    }

    #[test]
    fn a_small_grid_is_drawn_whole() {
        let w = world(3, 4);
        let drawn = draw_path(&w, &[0, 1], &[5], Some(6));
        assert_eq!(drawn, "**..\n.oX.\n....\n");
    }

    #[test]
    fn a_large_grid_is_cropped_to_the_run_with_a_margin() {
        let cols = 1000;
        let w = world(1000, cols);
        let at = |r: u32, c: u32| r * cols as u32 + c;
        let drawn = draw_path(&w, &[at(500, 500), at(500, 501)], &[at(501, 501)], None);
        let lines: Vec<&str> = drawn.lines().collect();
        assert_eq!(
            lines[0],
            "rows 497..504, columns 497..504 of the 1000 x 1000 grid"
        );
        assert_eq!(lines.len(), 1 + 8);
        assert!(lines[1..].iter().all(|l| l.chars().count() == 8));
        assert_eq!(lines[4], "...**...");
        assert_eq!(lines[5], "....o...");
    }

    #[test]
    fn a_run_too_large_to_draw_keeps_where_it_ends() {
        let cols = 1000;
        let w = world(1000, cols);
        let at = |r: u32, c: u32| r * cols as u32 + c;
        let prefix: Vec<u32> = (0..900).map(|c| at(10, c)).collect();
        let drawn = draw_path(&w, &prefix, &[at(10, 900)], Some(at(10, 901)));
        let lines: Vec<&str> = drawn.lines().collect();
        assert_eq!(
            lines[0],
            "rows 7..13, columns 897..904 of the 1000 x 1000 grid"
        );
        assert_eq!(lines[4], "***oX...");
        assert!(lines.len() <= 1 + MAX_DRAW_ROWS);
    }
}
