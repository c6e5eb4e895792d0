//! The tree laid out top-down: each subtree gets the width of its widest level, children
//! side by side under their parent, shapes and colours as in the DOT export.

use super::svg::{num, Svg};
use crate::error::Result;
use crate::export::dot::{checked, drawn_children, label, style};
use crate::ltl::Symbols;
use crate::tree::{NodeId, Tree};

const LEVEL: f64 = 70.0;
const GAP: f64 = 12.0;
const BOX_HEIGHT: f64 = 34.0;
const CHAR_WIDTH: f64 = 6.6;
const MARGIN: f64 = 10.0;

struct Layout<'a> {
    tree: &'a Tree,
    symbols: &'a Symbols,
    /// (node, depth, centre x, box width, label lines), in drawing order.
    placed: Vec<(NodeId, usize, f64, f64, Vec<String>)>,
    depth: usize,
    /// Each subtree's width, once computed.
    widths: Vec<Option<f64>>,
}

impl Layout<'_> {
    /// The paper's symbols (`→*`), as the text display; a `Move` as in the DOT export.
    fn lines(&self, id: NodeId) -> Vec<String> {
        let text = match self.tree.move_of(id) {
            Some(_) => label(self.tree, id, self.symbols),
            None => self.tree.describe(id, self.symbols),
        };
        text.lines().map(str::to_string).collect()
    }

    fn box_width(lines: &[String]) -> f64 {
        let chars = lines.iter().map(|l| l.chars().count()).max().unwrap_or(1);
        (chars as f64 * CHAR_WIDTH + 18.0).max(40.0)
    }

    /// The width subtree `id` needs.
    fn width(&mut self, id: NodeId) -> f64 {
        if let Some(w) = self.widths[usize::from(id)] {
            return w;
        }
        let own = Self::box_width(&self.lines(id));
        let children = drawn_children(self.tree, id);
        let below: f64 = children.iter().map(|&c| self.width(c)).sum::<f64>()
            + GAP * children.len().saturating_sub(1) as f64;
        let w = own.max(below);
        self.widths[usize::from(id)] = Some(w);
        w
    }

    /// Places subtree `id` in the band starting at `left`.
    fn place(&mut self, id: NodeId, depth: usize, left: f64) {
        let total = self.width(id);
        let lines = self.lines(id);
        let own = Self::box_width(&lines);
        self.depth = self.depth.max(depth);
        self.placed
            .push((id, depth, left + total / 2.0, own, lines));
        let children = drawn_children(self.tree, id).to_vec();
        let below: f64 = children.iter().map(|&c| self.width(c)).sum::<f64>()
            + GAP * children.len().saturating_sub(1) as f64;
        let mut x = left + (total - below) / 2.0;
        for c in children {
            let w = self.width(c);
            self.place(c, depth + 1, x);
            x += w + GAP;
        }
    }
}

/// The tree as an SVG picture: one `g class="node"` per drawn node (`data-node` its
/// index), edges from parent to child.
pub fn tree(tree: &Tree, symbols: &Symbols) -> Result<String> {
    checked(tree)?;
    let mut layout = Layout {
        tree,
        symbols,
        placed: Vec::new(),
        depth: 0,
        widths: vec![None; tree.nodes.len()],
    };
    let width = layout.width(tree.root);
    layout.place(tree.root, 0, MARGIN);
    let height = (layout.depth + 1) as f64 * LEVEL + 2.0 * MARGIN;
    let mut svg = Svg::new(width + 2.0 * MARGIN, height);
    let top = |depth: usize| MARGIN + depth as f64 * LEVEL;
    let position: std::collections::HashMap<NodeId, (usize, f64)> = layout
        .placed
        .iter()
        .map(|(id, d, x, _, _)| (*id, (*d, *x)))
        .collect();
    for (id, depth, x, _, _) in &layout.placed {
        for c in drawn_children(tree, *id) {
            if let Some(&(cd, cx)) = position.get(c) {
                svg.element(
                    "line",
                    &[
                        ("x1", num(*x)),
                        ("y1", num(top(*depth) + BOX_HEIGHT)),
                        ("x2", num(cx)),
                        ("y2", num(top(cd))),
                        ("stroke", "#555".into()),
                    ],
                    None,
                );
            }
        }
    }
    for (id, depth, x, w, lines) in &layout.placed {
        let (shape, fill) = style(tree, *id);
        let (x0, y0) = (x - w / 2.0, top(*depth));
        svg.group(&[("class", "node".into()), ("data-node", id.to_string())]);
        let outline = [("stroke", "#222".to_string())];
        match shape {
            "box" => svg.rect(x0, y0, *w, BOX_HEIGHT, fill, &outline),
            "octagon" => {
                let k = 8.0;
                let (x1, y1) = (x0 + w, y0 + BOX_HEIGHT);
                let pts = [
                    (x0 + k, y0),
                    (x1 - k, y0),
                    (x1, y0 + k),
                    (x1, y1 - k),
                    (x1 - k, y1),
                    (x0 + k, y1),
                    (x0, y1 - k),
                    (x0, y0 + k),
                ];
                let points: Vec<String> = pts
                    .iter()
                    .map(|(a, b)| format!("{},{}", num(*a), num(*b)))
                    .collect();
                svg.element(
                    "polygon",
                    &[
                        ("points", points.join(" ")),
                        ("fill", fill.into()),
                        ("stroke", "#222".into()),
                    ],
                    None,
                );
            }
            _ => svg.element(
                "ellipse",
                &[
                    ("cx", num(*x)),
                    ("cy", num(y0 + BOX_HEIGHT / 2.0)),
                    ("rx", num(w / 2.0)),
                    ("ry", num(BOX_HEIGHT / 2.0)),
                    ("fill", "#d3d3d3".into()),
                    ("stroke", "#222".into()),
                ],
                None,
            ),
        }
        let n = lines.len() as f64;
        for (k, line) in lines.iter().enumerate() {
            let y = y0 + BOX_HEIGHT / 2.0 + (k as f64 - (n - 1.0) / 2.0) * 12.0;
            svg.text(*x, y, 11.0, line, &[]);
        }
        svg.end_group();
    }
    Ok(svg.finish())
}
