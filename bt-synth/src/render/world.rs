//! The world as a picture, and paths drawn over it.
//!
//! A grid is drawn cell by cell, coloured by its first label (obstacles dark), with the
//! map character of labelled cells, an arrow in each one-way cell for every direction it
//! may be entered by, and a ring on the start. An explicit world is a graph: states on a
//! circle, one arrow per transition, labelled with its actions. Every state has a
//! centre, where paths pass.

use std::collections::BTreeMap;

use super::svg::{num, Svg};
use super::{Overlay, PathKind};
use crate::error::{Error, ErrorKind, Result};
use crate::spec::Spec;
use crate::world::{Direction, Layout, World, STAY};

/// Label colours, in the order labels are declared (obstacles have their own).
const PALETTE: [&str; 10] = [
    "#8dd3c7", "#ffffb3", "#bebada", "#fb8072", "#80b1d3", "#fdb462", "#b3de69", "#fccde5",
    "#bc80bd", "#ccebc5",
];
const OBSTACLE: &str = "#4a4a4a";
const FREE: &str = "#f7f7f7";
/// Colours of environment propositions' markers.
const ENV_COLOURS: [&str; 6] = [
    "#e41a1c", "#ff7f00", "#984ea3", "#a65628", "#f781bf", "#999999",
];
/// The largest picture side, in pixels; big grids get smaller cells.
const MAX_SIDE: f64 = 1600.0;
/// Space on the right for the legend.
const LEGEND_WIDTH: f64 = 230.0;
const MARGIN: f64 = 10.0;

/// Where each state is drawn, and how big a cell or node is.
pub(super) struct Geometry {
    /// Centre of each state.
    pub centres: Vec<(f64, f64)>,
    /// The size path marks scale with: the cell on grids, less than a node on graphs.
    pub mark: f64,
    /// The start ring's radius.
    pub ring: f64,
}

/// How states are coloured: the obstacle label's bit, and each other label in use with
/// its colour (computed once per picture).
struct Palette {
    obstacle: Option<usize>,
    labels: Vec<(usize, &'static str)>,
}

impl Palette {
    fn new(spec: &Spec) -> Palette {
        Palette {
            obstacle: spec.symbols.agent.iter().position(|n| n == "obstacle"),
            labels: labels_in_use(spec),
        }
    }

    /// The colour of state `s`: obstacles dark, else its first label's, else `None`.
    fn colour(&self, spec: &Spec, s: u32) -> Option<&'static str> {
        let bits = spec.world.label(s);
        if self.obstacle.is_some_and(|i| bits >> i & 1 == 1) {
            return Some(OBSTACLE);
        }
        self.labels
            .iter()
            .find(|&&(i, _)| bits >> i & 1 == 1)
            .map(|&(_, c)| c)
    }
}

/// Each non-obstacle label that some state carries, with its colour.
fn labels_in_use(spec: &Spec) -> Vec<(usize, &'static str)> {
    let all: u64 = (0..spec.world.num_states() as u32)
        .map(|s| spec.world.label(s))
        .fold(0, |a, b| a | b);
    spec.symbols
        .agent
        .iter()
        .enumerate()
        .filter(|(i, n)| *n != "obstacle" && all >> i & 1 == 1)
        .enumerate()
        .map(|(k, (i, _))| (i, PALETTE[k % PALETTE.len()]))
        .collect()
}

/// The directions cell `t` of a grid may be entered by, when that is fewer than the
/// directions its neighbours could enter it from (a one-way cell).
fn one_way(world: &World, rows: usize, cols: usize, t: u32) -> Option<Vec<Direction>> {
    let (r, c) = ((t as usize / cols) as i64, (t as usize % cols) as i64);
    let mut possible = Vec::new();
    let mut allowed = Vec::new();
    for d in Direction::ALL {
        // The neighbour a move `d` into `t` starts from.
        let (dr, dc) = match d {
            Direction::North => (1, 0),
            Direction::South => (-1, 0),
            Direction::East => (0, -1),
            Direction::West => (0, 1),
        };
        let (nr, nc) = (r + dr, c + dc);
        if nr < 0 || nc < 0 || nr >= rows as i64 || nc >= cols as i64 {
            continue;
        }
        let s = (nr as usize * cols + nc as usize) as u32;
        possible.push(d);
        if world.tau(s, d.action()) == Some(t) {
            allowed.push(d);
        }
    }
    (allowed.len() < possible.len()).then_some(allowed)
}

/// Draws the world; returns the picture, where each state is, and where the legend
/// goes.
pub(super) fn draw(spec: &Spec) -> (Svg, Geometry, f64) {
    match spec.world.layout() {
        Layout::Grid { rows, cols, cells } => {
            let (rows, cols) = (*rows, *cols);
            let cell = (MAX_SIDE / rows.max(cols) as f64).clamp(1.0, 28.0);
            let width = cols as f64 * cell + 2.0 * MARGIN + LEGEND_WIDTH;
            let height = (rows as f64 * cell + 2.0 * MARGIN).max(legend_height(spec));
            let mut svg = Svg::new(width, height);
            let palette = Palette::new(spec);
            let fill = |s: u32| palette.colour(spec, s).unwrap_or(FREE);
            // The grid's geometry, so tools can map a point back to its cell.
            svg.group(&[
                ("class", "world".into()),
                ("data-rows", rows.to_string()),
                ("data-cols", cols.to_string()),
                ("data-cell", num(cell)),
                ("data-left", num(MARGIN)),
                ("data-top", num(MARGIN)),
            ]);
            let mut centres = Vec::with_capacity(rows * cols);
            for r in 0..rows {
                // One rectangle per run of equally coloured cells keeps big maps small.
                let mut c = 0;
                while c < cols {
                    let s = (r * cols + c) as u32;
                    let run = (c..cols)
                        .take_while(|&k| fill((r * cols + k) as u32) == fill(s))
                        .count();
                    let (x, y) = (MARGIN + c as f64 * cell, MARGIN + r as f64 * cell);
                    svg.rect(x, y, run as f64 * cell, cell, fill(s), &[]);
                    c += run;
                }
            }
            if cell >= 4.0 {
                let mut d = String::new();
                for r in 0..=rows {
                    let y = num(MARGIN + r as f64 * cell);
                    let right = num(MARGIN + cols as f64 * cell);
                    d.push_str(&format!("M {} {y} H {right} ", num(MARGIN)));
                }
                for c in 0..=cols {
                    let x = num(MARGIN + c as f64 * cell);
                    let bottom = num(MARGIN + rows as f64 * cell);
                    d.push_str(&format!("M {x} {} V {bottom} ", num(MARGIN)));
                }
                svg.element(
                    "path",
                    &[
                        ("d", d.trim_end().to_string()),
                        ("stroke", "#d0d0d0".into()),
                        ("stroke-width", num(cell / 28.0)),
                        ("fill", "none".into()),
                    ],
                    None,
                );
            }
            for s in 0..(rows * cols) as u32 {
                let (r, c) = (s as usize / cols, s as usize % cols);
                let (x, y) = (MARGIN + c as f64 * cell, MARGIN + r as f64 * cell);
                centres.push((x + cell / 2.0, y + cell / 2.0));
                let f = fill(s);
                let ch = cells.get(s as usize).copied().unwrap_or('.');
                if f != FREE && f != OBSTACLE && cell >= 10.0 && !ch.is_whitespace() {
                    svg.text(
                        x + cell / 2.0,
                        y + cell / 2.0,
                        cell * 0.5,
                        &ch.to_string(),
                        &[],
                    );
                }
                if let Some(dirs) = one_way(&spec.world, rows, cols, s) {
                    for d in dirs {
                        arrow(&mut svg, (x + cell / 2.0, y + cell / 2.0), cell, d);
                    }
                }
            }
            svg.element(
                "rect",
                &[
                    ("x", num(MARGIN)),
                    ("y", num(MARGIN)),
                    ("width", num(cols as f64 * cell)),
                    ("height", num(rows as f64 * cell)),
                    ("fill", "none".into()),
                    ("stroke", "#222".into()),
                ],
                None,
            );
            svg.end_group();
            let geometry = Geometry {
                centres,
                mark: cell,
                ring: cell * 0.42,
            };
            start_ring(&mut svg, spec, &geometry);
            (svg, geometry, width - LEGEND_WIDTH)
        }
        Layout::Explicit { names } => {
            let n = names.len().max(1);
            let cell = 44.0;
            let radius = (n as f64 * (cell + 30.0) / std::f64::consts::TAU).max(90.0);
            let side = 2.0 * (radius + cell + MARGIN);
            let (width, height) = (side + LEGEND_WIDTH, side.max(legend_height(spec)));
            let mut svg = Svg::new(width, height);
            let centre = side / 2.0;
            let centres: Vec<(f64, f64)> = (0..names.len())
                .map(|i| {
                    let a =
                        std::f64::consts::TAU * i as f64 / n as f64 - std::f64::consts::FRAC_PI_2;
                    (centre + radius * a.cos(), centre + radius * a.sin())
                })
                .collect();
            svg.group(&[("class", "world".into())]);
            // One arrow per ordered pair of states, listing the actions between them.
            let mut edges: BTreeMap<(u32, u32), Vec<&str>> = BTreeMap::new();
            for s in 0..names.len() as u32 {
                for (a, t) in spec.world.moves(s) {
                    if a != STAY && t != s {
                        let name = spec.world.actions()[usize::from(a)].as_str();
                        edges.entry((s, t)).or_default().push(name);
                    }
                }
            }
            for ((s, t), actions) in &edges {
                let (p, q) = (centres[*s as usize], centres[*t as usize]);
                // Opposite edges are drawn side by side.
                let (dx, dy) = (q.0 - p.0, q.1 - p.1);
                let len = (dx * dx + dy * dy).sqrt().max(1e-9);
                let (ux, uy) = (dx / len, dy / len);
                let (ox, oy) = (-uy * 5.0, ux * 5.0);
                let r = cell / 2.0;
                let (x1, y1) = (p.0 + ux * r + ox, p.1 + uy * r + oy);
                let (x2, y2) = (q.0 - ux * r + ox, q.1 - uy * r + oy);
                svg.element(
                    "line",
                    &[
                        ("x1", num(x1)),
                        ("y1", num(y1)),
                        ("x2", num(x2)),
                        ("y2", num(y2)),
                        ("stroke", "#333".into()),
                        ("marker-end", "url(#arrow)".into()),
                    ],
                    None,
                );
                svg.text(
                    (x1 + x2) / 2.0 + ox * 2.0,
                    (y1 + y2) / 2.0 + oy * 2.0,
                    10.0,
                    &actions.join(", "),
                    &[("fill", "#555".into())],
                );
            }
            let palette = Palette::new(spec);
            for (s, (x, y)) in centres.iter().enumerate() {
                let fill = palette.colour(spec, s as u32).unwrap_or(FREE);
                svg.element(
                    "circle",
                    &[
                        ("data-state", s.to_string()),
                        ("cx", num(*x)),
                        ("cy", num(*y)),
                        ("r", num(cell / 2.0)),
                        ("fill", fill.into()),
                        ("stroke", "#222".into()),
                    ],
                    None,
                );
                svg.text(*x, *y - cell / 2.0 - 8.0, 12.0, &names[s], &[]);
            }
            svg.end_group();
            let geometry = Geometry {
                centres,
                mark: cell * 0.45,
                ring: cell / 2.0 + 4.0,
            };
            start_ring(&mut svg, spec, &geometry);
            (svg, geometry, side)
        }
    }
}

/// A small triangle in a cell pointing the way it may be entered.
fn arrow(svg: &mut Svg, (x, y): (f64, f64), cell: f64, d: Direction) {
    let (dx, dy) = match d {
        Direction::North => (0.0, -1.0),
        Direction::South => (0.0, 1.0),
        Direction::East => (1.0, 0.0),
        Direction::West => (-1.0, 0.0),
    };
    let k = cell * 0.3;
    let tip = (x + dx * k, y + dy * k);
    let back = (x - dx * k * 0.6, y - dy * k * 0.6);
    let (px, py) = (-dy * k * 0.6, dx * k * 0.6);
    let d = format!(
        "M {} {} L {} {} L {} {} Z",
        num(tip.0),
        num(tip.1),
        num(back.0 + px),
        num(back.1 + py),
        num(back.0 - px),
        num(back.1 - py)
    );
    svg.element(
        "path",
        &[
            ("class", "one-way".into()),
            ("d", d),
            ("fill", "#333".into()),
        ],
        None,
    );
}

fn start_ring(svg: &mut Svg, spec: &Spec, g: &Geometry) {
    let (x, y) = g.centres[spec.world.initial() as usize];
    svg.element(
        "circle",
        &[
            ("class", "start".into()),
            ("cx", num(x)),
            ("cy", num(y)),
            ("r", num(g.ring)),
            ("fill", "none".into()),
            ("stroke", "#1a9641".into()),
            ("stroke-width", num((g.mark / 7.0).max(1.5))),
        ],
        None,
    );
}

fn legend_height(spec: &Spec) -> f64 {
    (labels_in_use(spec).len() + spec.symbols.env.len() + 8) as f64 * 20.0 + 2.0 * MARGIN
}

/// The legend on the right: label colours, obstacles, the start, one-way cells, and
/// what the overlay's marks mean.
pub(super) fn legend(svg: &mut Svg, spec: &Spec, left: f64, overlay: Option<&Overlay>) {
    let x = left + 12.0;
    let mut y = MARGIN + 10.0;
    let mut row = |svg: &mut Svg, swatch: &dyn Fn(&mut Svg, f64, f64), text: &str| {
        swatch(svg, x, y);
        svg.element(
            "text",
            &[
                ("x", num(x + 22.0)),
                ("y", num(y + 5.0)),
                ("font-size", "12".into()),
            ],
            Some(text),
        );
        y += 20.0;
    };
    svg.group(&[("class", "legend".into())]);
    for (i, c) in labels_in_use(spec) {
        let c = c.to_string();
        row(
            svg,
            &|s, x, y| s.rect(x, y - 6.0, 14.0, 14.0, &c, &[]),
            &spec.symbols.agent[i],
        );
    }
    if spec.symbols.agent.iter().any(|n| n == "obstacle") {
        row(
            svg,
            &|s, x, y| s.rect(x, y - 6.0, 14.0, 14.0, OBSTACLE, &[]),
            "obstacle",
        );
    }
    row(
        svg,
        &|s, x, y| {
            s.element(
                "circle",
                &[
                    ("cx", num(x + 7.0)),
                    ("cy", num(y + 1.0)),
                    ("r", "6".into()),
                    ("fill", "none".into()),
                    ("stroke", "#1a9641".into()),
                    ("stroke-width", "2.5".into()),
                ],
                None,
            )
        },
        "start",
    );
    if matches!(spec.world.layout(), Layout::Grid { .. }) {
        row(
            svg,
            &|s, x, y| arrow(s, (x + 7.0, y + 1.0), 20.0, Direction::East),
            "one-way cell: entry direction",
        );
    }
    if let Some(o) = overlay {
        match o.kind {
            PathKind::Run => {
                row(
                    svg,
                    &|s, x, y| gradient_swatch(s, x, y),
                    "path, tick 0 to last",
                );
            }
            PathKind::Lasso { .. } => {
                row(
                    svg,
                    &|s, x, y| line_swatch(s, x, y, STEM, true),
                    "stem (once)",
                );
                row(
                    svg,
                    &|s, x, y| line_swatch(s, x, y, CYCLE, false),
                    "cycle (forever)",
                );
            }
        }
        for (i, name) in spec.symbols.env.iter().enumerate() {
            let c = ENV_COLOURS[i % ENV_COLOURS.len()];
            row(
                svg,
                &|s, x, y| env_mark(s, x + 7.0, y + 1.0, 5.0, c, &[]),
                &format!("{name} held"),
            );
        }
    }
    svg.end_group();
}

/// The stem's and the cycle's colours.
const STEM: &str = "#2c7bb6";
const CYCLE: &str = "#d7191c";

fn gradient_swatch(svg: &mut Svg, x: f64, y: f64) {
    for k in 0..4 {
        let c = time_colour(k as f64 / 3.0);
        svg.rect(x + k as f64 * 4.0, y - 2.0, 4.0, 6.0, &c, &[]);
    }
}

fn line_swatch(svg: &mut Svg, x: f64, y: f64, colour: &str, dashed: bool) {
    let mut attrs = vec![
        ("x1", num(x)),
        ("y1", num(y + 1.0)),
        ("x2", num(x + 16.0)),
        ("y2", num(y + 1.0)),
        ("stroke", colour.to_string()),
        ("stroke-width", "3".into()),
    ];
    if dashed {
        attrs.push(("stroke-dasharray", "4 2".into()));
    }
    svg.element("line", &attrs, None);
}

/// Blue at the start of a run to red at its end.
fn time_colour(t: f64) -> String {
    let t = t.clamp(0.0, 1.0);
    let (r, g, b) = (
        44.0 + (215.0 - 44.0) * t,
        123.0 + (25.0 - 123.0) * t,
        182.0 + (28.0 - 182.0) * t,
    );
    format!("#{:02x}{:02x}{:02x}", r as u8, g as u8, b as u8)
}

fn env_mark(svg: &mut Svg, x: f64, y: f64, r: f64, colour: &str, extra: &[(&str, String)]) {
    let d = format!(
        "M {} {} L {} {} L {} {} L {} {} Z",
        num(x),
        num(y - r),
        num(x + r),
        num(y),
        num(x),
        num(y + r),
        num(x - r),
        num(y)
    );
    let mut attrs = vec![("d", d), ("fill", colour.to_string())];
    attrs.extend_from_slice(extra);
    svg.element("path", &attrs, None);
}

/// Draws `overlay` over the world: the path through the states' centres (one
/// `polyline` per part, `class` `path`, `stem` or `cycle`, with a `data-states` list),
/// a dot per tick (`class="tick"`, `data-tick`, `data-state`), tick numbers, and a
/// diamond where each environment proposition held.
pub(super) fn overlay(svg: &mut Svg, spec: &Spec, g: &Geometry, o: &Overlay) -> Result<()> {
    let n = o.states.len();
    if let Some(&bad) = o.states.iter().find(|&&s| s as usize >= g.centres.len()) {
        return Err(Error::new(
            ErrorKind::Tree,
            format!("the path visits state {bad}, which the world does not have"),
        ));
    }
    let centre = |i: usize| g.centres[o.states[i] as usize];
    let width = (g.mark / 7.0).max(1.2);
    svg.group(&[("class", "overlay".into())]);
    let parts: Vec<(&str, std::ops::Range<usize>)> = match o.kind {
        PathKind::Run => vec![("path", 0..n)],
        PathKind::Lasso { cycle_start } => {
            let c = cycle_start.min(n);
            vec![("stem", 0..(c + 1).min(n)), ("cycle", c..n)]
        }
    };
    for (class, range) in &parts {
        let mut ids: Vec<usize> = range.clone().collect();
        if *class == "cycle" && !ids.is_empty() {
            ids.push(ids[0]); // The cycle closes on its first state.
        }
        if ids.is_empty() {
            continue;
        }
        let points: Vec<String> = ids
            .iter()
            .map(|&i| format!("{},{}", num(centre(i).0), num(centre(i).1)))
            .collect();
        let states: Vec<String> = ids.iter().map(|&i| o.states[i].to_string()).collect();
        let (stroke, dash) = match *class {
            "stem" => (STEM, Some("6 3")),
            "cycle" => (CYCLE, None),
            _ => ("#999", None),
        };
        let mut attrs = vec![
            ("class", class.to_string()),
            ("points", points.join(" ")),
            ("data-states", states.join(" ")),
            ("fill", "none".into()),
            ("stroke", stroke.into()),
            ("stroke-width", num(width)),
            ("stroke-linejoin", "round".into()),
        ];
        if let Some(d) = dash {
            attrs.push(("stroke-dasharray", d.into()));
        }
        svg.element("polyline", &attrs, None);
        if *class == "path" {
            // Time order: each step coloured from blue (first) to red (last).
            for w in ids.windows(2) {
                let (p, q) = (centre(w[0]), centre(w[1]));
                svg.element(
                    "line",
                    &[
                        ("x1", num(p.0)),
                        ("y1", num(p.1)),
                        ("x2", num(q.0)),
                        ("y2", num(q.1)),
                        ("stroke", time_colour(w[0] as f64 / (n.max(2) - 1) as f64)),
                        ("stroke-width", num(width * 1.6)),
                        ("stroke-linecap", "round".into()),
                    ],
                    None,
                );
            }
        }
    }
    // Under the tick marks, so the environment's marks at that tick stay visible.
    if let Some(v) = o.violation {
        if v < n {
            let (x, y) = centre(v);
            let r = g.mark * 0.22;
            svg.element(
                "path",
                &[
                    ("class", "violation".into()),
                    (
                        "d",
                        format!(
                            "M {} {} L {} {} M {} {} L {} {}",
                            num(x - r),
                            num(y - r),
                            num(x + r),
                            num(y + r),
                            num(x - r),
                            num(y + r),
                            num(x + r),
                            num(y - r)
                        ),
                    ),
                    ("stroke", "#000".into()),
                    ("stroke-width", num(width * 0.8)),
                ],
                None,
            );
        }
    }
    // Tick numbers: at most about 30, more often where the path turns back.
    let every = n.div_ceil(30).max(1);
    for i in 0..n {
        let (x, y) = centre(i);
        svg.element(
            "circle",
            &[
                ("class", "tick".into()),
                ("data-tick", (o.first_tick + i).to_string()),
                ("data-state", o.states[i].to_string()),
                ("cx", num(x)),
                ("cy", num(y)),
                ("r", num(width * 0.9)),
                ("fill", "#222".into()),
            ],
            None,
        );
        if i % every == 0 || i + 1 == n {
            // On a white tag, so numbers read on any cell colour.
            let label = (o.first_tick + i).to_string();
            let size = (g.mark * 0.4).max(7.0);
            let (tx, ty) = (x + g.mark * 0.3, y - g.mark * 0.3);
            let w = label.len() as f64 * size * 0.62 + 2.0;
            svg.rect(
                tx - w / 2.0,
                ty - size * 0.6,
                w,
                size * 1.2,
                "white",
                &[("opacity", "0.85".into()), ("rx", "2".into())],
            );
            svg.text(tx, ty, size, &label, &[("fill", "#000".into())]);
        }
        for (k, name) in spec.symbols.env.iter().enumerate() {
            if o.env.get(i).is_some_and(|e| e.iter().any(|v| v == name)) {
                let c = ENV_COLOURS[k % ENV_COLOURS.len()];
                // A column of four down the cell's left side, then more columns to the
                // right, all inside the cell (a spec may have 64 propositions).
                let (row, col) = ((k % 4) as f64, (k / 4 % 4) as f64);
                env_mark(
                    svg,
                    x - g.mark * (0.3 - 0.2 * col),
                    y + g.mark * (0.3 - 0.2 * row),
                    (g.mark * 0.18).max(2.5),
                    c,
                    &[
                        ("class", "env".into()),
                        ("data-tick", (o.first_tick + i).to_string()),
                        ("data-env", name.clone()),
                    ],
                );
            }
        }
    }
    svg.end_group();
    Ok(())
}
