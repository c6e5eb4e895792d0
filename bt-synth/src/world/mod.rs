//! The world as one finite transition system (paper Definition 1): dense state indices,
//! deterministic actions with the null action `stay` at index 0 in every state, labels
//! as bitsets, successors and predecessors.

mod classes;
mod draw;
mod explicit;
mod grid;

use std::sync::{Arc, OnceLock};

pub(crate) use classes::LabelClasses;

pub use draw::draw_path;

pub(crate) use explicit::{ExplicitSpec, Transition};
pub(crate) use grid::{Direction, DirectionSet, GridSpec, GRID_ACTIONS};

/// A hint that `x` will be read soon: the backward searches are chains of dependent
/// loads at scattered states, and asking for an entry a few queue places ahead hides
/// most of the wait on a world larger than the cache.
#[inline]
pub(crate) fn prefetch<T>(x: Option<&T>) {
    if let Some(x) = x {
        mem_prefetch::prefetch_read_data::<T, 3>(x);
    }
}

/// [`prefetch`] for data about to be written.
#[inline]
pub(crate) fn prefetch_write<T>(x: Option<&T>) {
    if let Some(x) = x {
        mem_prefetch::prefetch_write_data::<T, 3>(x);
    }
}

/// Marks an action that is not available in a state.
pub(crate) const NO_STATE: u32 = u32::MAX;

/// The index of the null action `stay` (paper Assumption 1) in every world.
pub const STAY: u8 = 0;

/// How the states are laid out, for names and drawings.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Layout {
    /// A gridworld: state `r * cols + c` is the cell in row `r`, column `c` (row 0 on top).
    Grid {
        /// Number of rows.
        rows: usize,
        /// Number of columns.
        cols: usize,
        /// The map character of each cell, row-major.
        cells: Vec<char>,
    },
    /// Named states.
    Explicit {
        /// The name of each state.
        names: Vec<String>,
    },
}

/// A move into a state, as the game's backward searches read it: the origin, the
/// action, and the origin's label class, so that a search step need not look the class
/// up in a table of its own (a dependent load at a scattered state).
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct InMove {
    /// The origin.
    pub from: u32,
    /// The origin's label class, or [`InMove::LOOK_UP`] where it does not fit.
    pub class: u16,
    /// The action.
    pub act: u8,
}

impl InMove {
    /// A class id too large for [`InMove::class`]: read it from the label classes.
    pub(crate) const LOOK_UP: u16 = u16::MAX;
}

/// A finite transition system `T = <S, A, tau, s0, AP, lambda>`.
#[derive(Clone, Debug)]
pub struct World {
    num_states: usize,
    /// Action names; index 0 is `stay`.
    actions: Vec<String>,
    /// `next[s * actions.len() + a]`: `tau(s, a)`, or [`NO_STATE`] where `a` is unavailable.
    next: Vec<u32>,
    initial: u32,
    /// Agent proposition names (bit `i` of a label is `props[i]`).
    props: Vec<String>,
    labels: Vec<u64>,
    /// Predecessors in CSR form: `pred[pred_start[s]..pred_start[s + 1]]`, distinct,
    /// excluding `s` itself.
    pred_start: Vec<u32>,
    pred: Vec<u32>,
    /// Incoming moves in CSR form: every `(s, a)` with `tau(s, a) = t != s` at
    /// `in_moves[in_start[t]..in_start[t + 1]]`; backward searches read them directly.
    in_start: Vec<u32>,
    in_moves: Vec<(u32, u8)>,
    /// [`World::all_incoming`]'s index, built by its first call (each game of a spec
    /// asks for the same one).
    all_in: OnceLock<(Vec<u32>, Vec<InMove>)>,
    /// [`World::label_classes`], built by its first call and shared (not copied) by
    /// the planner's analyses.
    classes: OnceLock<Arc<LabelClasses>>,
    layout: Layout,
}

impl World {
    /// Build a world from its parts. `next` has `num_states * actions.len()` entries and
    /// `stay` (index 0) maps every state to itself. Linear in the size of `next`.
    #[must_use]
    pub fn from_parts(
        actions: Vec<String>,
        next: Vec<u32>,
        initial: u32,
        props: Vec<String>,
        labels: Vec<u64>,
        layout: Layout,
    ) -> World {
        let num_states = labels.len();
        let na = actions.len();
        debug_assert_eq!(next.len(), num_states * na);
        let mut count = vec![0u32; num_states + 1];
        let mut edges = 0usize;
        for s in 0..num_states {
            for a in 0..na {
                let t = next[s * na + a];
                if t != NO_STATE
                    && t as usize != s
                    && !Self::seen_before(&next[s * na..s * na + a], t)
                {
                    count[t as usize + 1] += 1;
                    edges += 1;
                }
            }
        }
        for i in 0..num_states {
            count[i + 1] += count[i];
        }
        let pred_start = count.clone();
        let mut fill = count;
        let mut pred = vec![0u32; edges];
        for s in 0..num_states {
            for a in 0..na {
                let t = next[s * na + a];
                if t != NO_STATE
                    && t as usize != s
                    && !Self::seen_before(&next[s * na..s * na + a], t)
                {
                    pred[fill[t as usize] as usize] = s as u32;
                    fill[t as usize] += 1;
                }
            }
        }
        let (in_start, in_moves) = Self::incoming(num_states, na, &next, false, |s, a| (s, a));
        World {
            num_states,
            in_start,
            in_moves,
            all_in: OnceLock::new(),
            classes: OnceLock::new(),
            actions,
            next,
            initial,
            props,
            labels,
            pred_start,
            pred,
            layout,
        }
    }

    /// Every move `(s, a)` into each state in CSR form, as `entry(s, a)`, ordered by `s`
    /// then `a`; self moves only `with_self`.
    fn incoming<T: Copy + Default>(
        num_states: usize,
        na: usize,
        next: &[u32],
        with_self: bool,
        entry: impl Fn(u32, u8) -> T,
    ) -> (Vec<u32>, Vec<T>) {
        let counts = |i: usize, t: u32| t != NO_STATE && (with_self || t as usize != i / na);
        let mut start = vec![0u32; num_states + 1];
        for (i, &t) in next.iter().enumerate() {
            if counts(i, t) {
                start[t as usize + 1] += 1;
            }
        }
        for i in 0..num_states {
            start[i + 1] += start[i];
        }
        let mut fill = start.clone();
        let mut moves = vec![T::default(); start[num_states] as usize];
        for (i, &t) in next.iter().enumerate() {
            if counts(i, t) {
                moves[fill[t as usize] as usize] = entry((i / na) as u32, (i % na) as u8);
                fill[t as usize] += 1;
            }
        }
        (start, moves)
    }

    /// The states grouped by label.
    pub(crate) fn label_classes(&self) -> &Arc<LabelClasses> {
        self.classes
            .get_or_init(|| Arc::new(LabelClasses::new(&self.labels)))
    }

    /// Every move into each state, self moves included, in CSR form: the moves into `t`
    /// are `moves[start[t]..start[t + 1]]`, ordered by origin then action.
    pub(crate) fn all_incoming(&self) -> (&[u32], &[InMove]) {
        let (start, moves) = self.all_in.get_or_init(|| {
            let classes = self.label_classes();
            Self::incoming(
                self.num_states,
                self.actions.len(),
                &self.next,
                true,
                |from, act| InMove {
                    from,
                    class: u16::try_from(classes.of(from))
                        .ok()
                        .filter(|&c| c != InMove::LOOK_UP)
                        .unwrap_or(InMove::LOOK_UP),
                    act,
                },
            )
        });
        (start, moves)
    }

    /// Every move `(s, a)` into `t` from another state.
    #[must_use]
    pub fn moves_into(&self, t: u32) -> &[(u32, u8)] {
        &self.in_moves[self.in_start[t as usize] as usize..self.in_start[t as usize + 1] as usize]
    }

    fn seen_before(earlier: &[u32], t: u32) -> bool {
        earlier.contains(&t)
    }

    /// Number of states.
    #[must_use]
    pub fn num_states(&self) -> usize {
        self.num_states
    }

    /// Number of actions, `stay` included.
    #[must_use]
    pub fn num_actions(&self) -> usize {
        self.actions.len()
    }

    /// Action names; index 0 is `stay`.
    #[must_use]
    pub fn actions(&self) -> &[String] {
        &self.actions
    }

    /// The initial state.
    #[must_use]
    pub fn initial(&self) -> u32 {
        self.initial
    }

    /// Agent proposition names.
    #[must_use]
    pub fn props(&self) -> &[String] {
        &self.props
    }

    /// The label bitset of state `s`.
    #[must_use]
    pub fn label(&self, s: u32) -> u64 {
        self.labels[s as usize]
    }

    /// `tau(s, a)`, or `None` where `a` is unavailable in `s`.
    #[must_use]
    pub fn tau(&self, s: u32, a: u8) -> Option<u32> {
        let t = self.next[s as usize * self.actions.len() + a as usize];
        (t != NO_STATE).then_some(t)
    }

    /// Where the closed loop moves the agent from `s` by action `a`: `tau(s, a)`, or `s`
    /// where `a` is unavailable (a tree's action the world does not allow leaves the
    /// agent in place).
    #[must_use]
    pub fn after(&self, s: u32, a: u8) -> u32 {
        self.tau(s, a).unwrap_or(s)
    }

    /// The available actions of `s` with their targets, `stay` first.
    pub fn moves(&self, s: u32) -> impl Iterator<Item = (u8, u32)> + '_ {
        let na = self.actions.len();
        self.next[s as usize * na..(s as usize + 1) * na]
            .iter()
            .enumerate()
            .filter(|(_, &t)| t != NO_STATE)
            .map(|(a, &t)| (a as u8, t))
    }

    /// `Post(s)`: the distinct successors of `s` (itself included, through `stay`).
    pub fn post(&self, s: u32) -> impl Iterator<Item = u32> + '_ {
        let na = self.actions.len();
        let row = &self.next[s as usize * na..(s as usize + 1) * na];
        row.iter()
            .enumerate()
            .filter(move |(a, &t)| t != NO_STATE && !row[..*a].contains(&t))
            .map(|(_, &t)| t)
    }

    /// The distinct predecessors of `s`, other than `s` itself.
    #[must_use]
    pub fn preds(&self, s: u32) -> &[u32] {
        &self.pred[self.pred_start[s as usize] as usize..self.pred_start[s as usize + 1] as usize]
    }

    /// Number of distinct non-self edges.
    #[must_use]
    pub fn num_edges(&self) -> usize {
        self.pred.len()
    }

    /// The layout (grid or named states).
    #[must_use]
    pub fn layout(&self) -> &Layout {
        &self.layout
    }

    /// A readable name for state `s`: `(row,col)` on grids, the state's name otherwise.
    #[must_use]
    pub fn state_name(&self, s: u32) -> String {
        match &self.layout {
            Layout::Grid { cols, .. } => format!("({},{})", s as usize / cols, s as usize % cols),
            Layout::Explicit { names } => names[s as usize].clone(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{InMove, Layout, World};

    /// The incoming moves carry each origin's label class where it fits in 16 bits and
    /// say "look it up" past that, in the order of origin then action.
    #[test]
    fn incoming_moves_carry_the_origins_class() {
        // A ring of states with distinct labels (more classes than 16 bits hold), each
        // with `stay` and a step to the next state.
        let n = 70_000usize;
        let next: Vec<u32> = (0..n)
            .flat_map(|s| [s as u32, ((s + 1) % n) as u32])
            .collect();
        let props: Vec<String> = (0..17).map(|i| format!("p{i}")).collect();
        let labels: Vec<u64> = (0..n as u64).collect();
        let names = (0..n).map(|s| format!("s{s}")).collect();
        let world = World::from_parts(
            vec!["stay".into(), "step".into()],
            next,
            0,
            props,
            labels,
            Layout::Explicit { names },
        );
        let classes = world.label_classes().clone();
        let (start, moves) = world.all_incoming();
        for t in [0usize, 1, 65_534, 65_535, 65_536, n - 1] {
            let into = &moves[start[t] as usize..start[t + 1] as usize];
            let prev = (t + n - 1) % n;
            let mut want = vec![(t as u32, 0u8), (prev as u32, 1u8)];
            want.sort();
            let got: Vec<(u32, u8)> = into.iter().map(|m| (m.from, m.act)).collect();
            assert_eq!(got, want, "moves into {t}");
            for m in into {
                let class = classes.of(m.from);
                let want = if class < usize::from(InMove::LOOK_UP) {
                    class as u16
                } else {
                    InMove::LOOK_UP
                };
                assert_eq!(m.class, want, "origin {}", m.from);
            }
        }
    }
}
