//! A grid with a run drawn on it, as text.

use super::{Layout, World};

/// The grid with a run drawn on it: `*` on the prefix's cells, `o` on the cycle's, `X`
/// on `mark` (empty for explicit worlds).
#[must_use]
pub fn draw_path(world: &World, prefix: &[u32], cycle: &[u32], mark: Option<u32>) -> String {
    let Layout::Grid { rows, cols, cells } = world.layout() else {
        return String::new();
    };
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
    for r in 0..*rows {
        s.extend(&grid[r * cols..(r + 1) * cols]);
        s.push('\n');
    }
    s
}
