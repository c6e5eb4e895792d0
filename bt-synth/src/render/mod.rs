//! SVG pictures: the world, a simulated run over it (the paper's Fig. 4), a
//! counterexample lasso from the verifier, and the tree.
//!
//! Pure Rust, no system tools. Pictures carry their data for tools and tests: every
//! tick of a drawn path is a `circle class="tick"` with `data-tick` and `data-state`,
//! each path part a `polyline` (`path`, `stem`, `cycle`) with its `data-states`.

mod svg;
mod tree;
mod world;

pub use tree::tree;

use crate::error::Result;
use crate::simulate;
use crate::spec::Spec;
use crate::verify::Counterexample;

/// A path to draw over the world.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Overlay {
    /// A run, or a lasso.
    pub kind: PathKind,
    /// The state of each tick, in order.
    pub states: Vec<u32>,
    /// The environment propositions that held at each tick.
    pub env: Vec<Vec<String>>,
    /// The number of the first tick.
    pub first_tick: usize,
    /// The tick (index into `states`) to mark as where a safety violation shows.
    pub violation: Option<usize>,
}

/// What a path is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PathKind {
    /// A run, drawn with its time order.
    Run,
    /// A lasso: `states[..cycle_start]` once, then `states[cycle_start..]` forever.
    Lasso {
        /// Where the cycle starts.
        cycle_start: usize,
    },
}

impl Overlay {
    /// The path of a simulated run.
    #[must_use]
    pub fn run(steps: &[simulate::Step]) -> Overlay {
        Overlay {
            kind: PathKind::Run,
            states: steps.iter().map(|s| s.state).collect(),
            env: steps.iter().map(|s| s.env_true.clone()).collect(),
            first_tick: steps.first().map_or(0, |s| s.tick),
            violation: None,
        }
    }

    /// The lasso of a counterexample.
    #[must_use]
    pub fn lasso(c: &Counterexample) -> Overlay {
        let steps: Vec<_> = c.prefix.iter().chain(&c.cycle).collect();
        Overlay {
            kind: PathKind::Lasso {
                cycle_start: c.prefix.len(),
            },
            states: steps.iter().map(|s| s.state_index).collect(),
            env: steps.iter().map(|s| s.env.clone()).collect(),
            first_tick: steps.first().map_or(0, |s| s.tick),
            violation: c.violation_step,
        }
    }
}

/// The world of `spec`, with `overlay` drawn over it if given.
pub fn world(spec: &Spec, overlay: Option<&Overlay>) -> Result<String> {
    let (mut svg, geometry, legend_left) = world::draw(spec);
    if let Some(o) = overlay {
        world::overlay(&mut svg, spec, &geometry, o)?;
    }
    world::legend(&mut svg, spec, legend_left, overlay);
    Ok(svg.finish())
}

/// `s` escaped for XML text and attribute values (the SVG pictures and the
/// BehaviorTree.CPP export).
pub(crate) fn xml_escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\n' => out.push_str("&#10;"),
            c => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests;
