//! The symbolic game's strategy as the tree skeleton of [`crate::game::extract`] reads
//! it: a goal's `Move` is selected by the monitor bits its guards distinguish, and each
//! guard is printed as a short formula over the valuation variables, free where the
//! closed loop never is.

use std::collections::HashMap;

use super::arena::SymArena;
use super::solve::Solution;
use crate::bdd::{Bdd, Var, VarSet};
use crate::error::{ErrorKind, Result};
use crate::game::arena::{BitKind, Goal};
use crate::game::extract::{build, goal_uses, Guards, Keep, Solved};
use crate::ltl::{AssumptionPart, BoolExpr, Prop};
use crate::spec::Spec;
use crate::tree::{Entry, MoveTable, Tree};

/// The most monitor bits one goal's strategy may read (one `Move` per reached pattern
/// of them).
pub(crate) const MAX_READ_BITS: usize = 12;

struct Symbolic<'g, 'a> {
    g: &'g mut SymArena<'a>,
    sol: &'g Solution,
    /// Per state, the positions the closed loop reaches.
    reached: Vec<Bdd>,
    /// Per `(goal, keep)`: the monitor bits the strategy reads there.
    reads: HashMap<(usize, Keep), Vec<usize>>,
    guard_of: HashMap<(Bdd, Bdd), u16>,
    /// The trigger patterns the states' valuations split into, ascending.
    patterns: Vec<u32>,
    /// The first limit met while building (the skeleton asks infallibly).
    failed: Option<String>,
}

/// The tree implementing `sol` (which must win).
pub(crate) fn extract(
    spec: &Spec,
    g: &mut SymArena<'_>,
    sol: &Solution,
    assumptions: &[AssumptionPart],
) -> Result<Tree> {
    let reached = reachable(spec, g, sol);
    // Pattern 0 too: at the first tick no step has triggered anything, and the tree's
    // `Offered` monitors must have a branch for it even where every split fires one.
    let mut patterns: Vec<u32> = std::iter::once(0)
        .chain(
            (0..g.ns as u32)
                .flat_map(|s| g.splits(s).iter().map(|p| p.pattern).collect::<Vec<_>>()),
        )
        .collect();
    patterns.sort_unstable();
    patterns.dedup();
    let mut game = Symbolic {
        g,
        patterns,
        sol,
        reached,
        reads: HashMap::new(),
        guard_of: HashMap::new(),
        failed: None,
    };
    let tree = build(spec, &mut game, assumptions);
    match game.failed {
        Some(why) => Err(spec
            .source
            .error(ErrorKind::Limit, spec.task_span.clone(), why)),
        None => Ok(tree),
    }
}

/// Per state, the positions the closed loop can reach from the start, following at each
/// monitor value the goals the tree may pursue there.
fn reachable(spec: &Spec, g: &mut SymArena<'_>, sol: &Solution) -> Vec<Bdd> {
    let ns = g.ns;
    let goals: Vec<usize> = g.goals.iter().map(|(i, _)| *i).collect();
    let uses = goal_uses(spec, &g.bits, &goals);
    let when: Vec<Bdd> = (0..sol.strategy.goals())
        .map(|k| {
            if goals.is_empty() {
                return Bdd::TRUE;
            }
            let keeps = uses.of(spec, &goals, k);
            keeps.iter().fold(Bdd::FALSE, |acc, keep| {
                let c = g.bit_cube(keep.set, keep.clear);
                g.bdd.or(acc, c)
            })
        })
        .collect();
    let mut reached = vec![Bdd::FALSE; ns];
    let s0 = g.world.initial();
    reached[s0 as usize] = g.bdd.and(g.initial, sol.win[s0 as usize]);
    let mut queued = vec![false; ns];
    let mut stack = vec![s0];
    queued[s0 as usize] = true;
    while let Some(s) = stack.pop() {
        queued[s as usize] = false;
        let here = reached[s as usize];
        let splits = g.splits(s).to_vec();
        for (k, &use_k) in when.iter().enumerate() {
            let here = g.bdd.and(here, use_k);
            if here.is_false() {
                continue;
            }
            for entry in sol.strategy.at(k, s) {
                let from = g.bdd.and(here, entry.guard);
                if from.is_false() {
                    continue;
                }
                for split in &splits {
                    let Some(mv) = split.moves.iter().find(|m| m.action == entry.action) else {
                        continue;
                    };
                    let t = mv.t;
                    let part = g.bdd.and(from, split.fires);
                    if part.is_false() {
                        continue;
                    }
                    let bits = g.bdd.exists(part, g.env_vars);
                    let after = g.image(bits, mv.kind);
                    let after = g.bdd.and(after, sol.win[t as usize]);
                    let grown = g.bdd.or(reached[t as usize], after);
                    if grown != reached[t as usize] {
                        reached[t as usize] = grown;
                        if !queued[t as usize] {
                            queued[t as usize] = true;
                            stack.push(t);
                        }
                    }
                }
            }
        }
    }
    reached
}

impl Symbolic<'_, '_> {
    /// The monitor bits goal `k`'s guards distinguish among the values `keep` admits.
    fn reads(&mut self, k: usize, keep: Keep) -> Vec<usize> {
        if let Some(r) = self.reads.get(&(k, keep)) {
            return r.clone();
        }
        let g = &mut *self.g;
        let mut vars = VarSet::default();
        for s in 0..g.ns as u32 {
            if self.reached[s as usize].is_false() {
                continue;
            }
            for entry in self.sol.strategy.at(k, s) {
                let mut guard = entry.guard;
                for j in 0..g.bits.len() {
                    if (keep.set | keep.clear) >> j & 1 == 1 {
                        guard = g.bdd.restrict(guard, g.bit_var(j), keep.set >> j & 1 == 1);
                    }
                }
                vars = vars.union(g.bdd.support(guard));
            }
        }
        let read: Vec<usize> = (0..g.bits.len())
            .filter(|&j| vars.contains(g.bit_var(j)))
            .collect();
        self.reads.insert((k, keep), read.clone());
        read
    }

    /// The cube fixing the bits `keep` names and the read bits to pattern `m`.
    fn pattern_cube(&mut self, keep: Keep, read: &[usize], m: u64) -> Bdd {
        let read_mask = read.iter().fold(0u64, |acc, &j| acc | 1 << j);
        let set = keep.set | (m & read_mask);
        let clear = keep.clear | (!m & read_mask);
        self.g.bit_cube(set, clear)
    }

    /// A formula over the valuation variables for the cubes `cubes`.
    fn formula(&self, cubes: &[(u128, u128)]) -> BoolExpr {
        let g = &*self.g;
        let mut out = BoolExpr::Const(false);
        for &(care, values) in cubes {
            let mut term = BoolExpr::Const(true);
            for v in 0..g.env.len() as Var {
                if care >> v & 1 == 1 {
                    let lit = BoolExpr::Prop(Prop::Env(g.env[v as usize]));
                    term = term.and(if values >> v & 1 == 1 { lit } else { lit.not() });
                }
            }
            out = out.or(term);
        }
        out
    }
}

impl Solved for Symbolic<'_, '_> {
    fn bits(&self) -> &[BitKind] {
        &self.g.bits
    }

    fn goal_conjuncts(&self) -> Vec<usize> {
        self.g.goals.iter().map(|(i, _)| *i).collect()
    }

    fn offered_bit(&self, k: usize) -> Option<usize> {
        let j = self.g.goals[k].0.checked_sub(Goal::OBLIGE)?;
        self.g.bits.iter().position(|b| *b == BitKind::Offered(j))
    }

    fn obligation_states(&mut self, k: usize) -> Vec<bool> {
        let g = &*self.g;
        let cond = &g.goals[k].1;
        (0..g.ns)
            .map(|s| !cond[g.class(s as u32)].is_false())
            .collect()
    }

    fn patterns(&self) -> Vec<u32> {
        self.patterns.clone()
    }

    fn offers_after(&mut self, tr: usize, b: &BoolExpr) -> Vec<bool> {
        let pattern = self.patterns[tr];
        let g = &mut *self.g;
        let nc = g.class_label.len();
        let per_class: Vec<bool> = (0..nc)
            .map(|c| {
                // A kind that does not occur is never entered after this pattern.
                let Some(kind) = g.kind_of(c, pattern) else {
                    return false;
                };
                let bb = g.formula(b, g.class_label[c]);
                let x = g.bdd.and(g.node(kind).allowed, bb);
                !x.is_false()
            })
            .collect();
        (0..g.ns).map(|t| per_class[g.class(t as u32)]).collect()
    }

    fn acting(&mut self, k: usize, keep: Keep) -> Vec<u64> {
        let read = self.reads(k, keep);
        if read.len() > MAX_READ_BITS {
            self.failed.get_or_insert(format!(
                "a goal's strategy reads {} monitor bits; the tree selects among the patterns of at most {MAX_READ_BITS}",
                read.len()
            ));
            return Vec::new();
        }
        let keep_cube = self.pattern_cube(keep, &[], 0);
        let g = &mut *self.g;
        // The monitor values where the goal acts in the closed loop.
        let mut acting = Bdd::FALSE;
        for s in 0..g.ns as u32 {
            let here = g.bdd.and(self.reached[s as usize], keep_cube);
            if here.is_false() {
                continue;
            }
            let mut dom = Bdd::FALSE;
            for entry in self.sol.strategy.at(k, s) {
                dom = g.bdd.or(dom, entry.guard);
            }
            let x = g.bdd.and(here, dom);
            let x = g.bdd.exists(x, g.env_vars);
            acting = g.bdd.or(acting, x);
        }
        let unread = (0..g.bits.len())
            .filter(|j| !read.contains(j))
            .fold(VarSet::default(), |vs, j| vs.with(g.bit_var(j)));
        let acting = g.bdd.exists(acting, unread);
        let mut out = Vec::new();
        for (care, values) in g.bdd.cubes(acting) {
            // Expand the read bits a cube leaves free.
            let fixed: u64 = read
                .iter()
                .enumerate()
                .filter(|(_, &j)| values >> g.bit_var(j) & 1 == 1 && care >> g.bit_var(j) & 1 == 1)
                .fold(0, |acc, (_, &j)| acc | 1 << j);
            let free: Vec<usize> = read
                .iter()
                .copied()
                .filter(|&j| care >> g.bit_var(j) & 1 == 0)
                .collect();
            for sub in 0..1u64 << free.len() {
                let m = free
                    .iter()
                    .enumerate()
                    .filter(|(i, _)| sub >> i & 1 == 1)
                    .fold(fixed, |acc, (_, &j)| acc | 1 << j);
                out.push(m);
            }
        }
        out.sort_unstable();
        out.dedup();
        out
    }

    fn move_table(
        &mut self,
        k: usize,
        m: u64,
        keep: Keep,
        name: &str,
        guards: &mut Guards,
    ) -> MoveTable {
        let read = self.reads(k, keep);
        let cube = self.pattern_cube(keep, &read, m);
        let ns = self.g.ns;
        let mut rows: Vec<Vec<(u8, Bdd, u32)>> = Vec::with_capacity(ns);
        let mut care = vec![Bdd::FALSE; ns];
        let mut value = vec![u32::MAX; ns];
        for s in 0..ns as u32 {
            let g = &mut *self.g;
            let here = g.bdd.and(self.reached[s as usize], cube);
            let mut row: Vec<(u8, Bdd, u32)> = Vec::new();
            if !here.is_false() {
                for entry in self.sol.strategy.at(k, s) {
                    let x = g.bdd.and(here, entry.guard);
                    if x.is_false() {
                        continue;
                    }
                    let on = g.bdd.exists(x, g.bit_vars);
                    care[s as usize] = g.bdd.or(care[s as usize], on);
                    value[s as usize] = value[s as usize].min(entry.rank);
                    match row.iter_mut().find(|o| o.0 == entry.action) {
                        Some(o) => {
                            o.1 = g.bdd.or(o.1, on);
                            o.2 = o.2.min(entry.rank);
                        }
                        None => row.push((entry.action, on, entry.rank)),
                    }
                }
            }
            row.sort_by_key(|o| (o.2, o.0));
            rows.push(row);
        }
        let ranks = rows.iter().map(Vec::len).max().unwrap_or(0).max(1) as u8;
        let mut entries = vec![Entry::EMPTY; ns * ranks as usize];
        for (s, row) in rows.iter().enumerate() {
            let dont_care = self.g.bdd.not(care[s]);
            for (r, &(action, on, _)) in row.iter().enumerate() {
                let upper = self.g.bdd.or(on, dont_care);
                let guard = match self.guard_of.get(&(on, upper)) {
                    Some(&guard) => guard,
                    None => {
                        let cubes = self.g.bdd.isop(on, upper);
                        let guard = guards.intern(self.formula(&cubes));
                        self.guard_of.insert((on, upper), guard);
                        guard
                    }
                };
                entries[s * ranks as usize + r] = Entry { action, guard };
            }
        }
        MoveTable {
            name: name.to_string(),
            ranks,
            entries,
            value,
        }
    }
}
