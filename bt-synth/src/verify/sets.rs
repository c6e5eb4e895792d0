//! Sets of environment valuations, and formulas as such sets. Up to 6 propositions a set
//! is a truth table in one word (bit `v` for valuation `v`); beyond, a decision diagram
//! (`crate::bdd`). Small closed loops are the common case and the verifier runs on each
//! synthesized tree: a word costs no manager to allocate and no node to build.

use super::env::EnvSpace;
use crate::bdd::{Bdd, Bdds};
use crate::ltl::{BoolExpr, Prop};

/// The most propositions whose valuations are a word's truth table.
const MAX_TABLE_VARS: u32 = 6;

/// A set of valuations, meaningful only in the [`Sets`] that made it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub(super) enum Set {
    /// Bit `v`: valuation number `v` (bit `j` of `v` is the `j`-th proposition read).
    Table(u64),
    /// A diagram over the propositions' variables.
    Node(Bdd),
}

/// The manager of the sets over one [`EnvSpace`].
pub(super) struct Sets<'a> {
    env: &'a EnvSpace,
    /// `None`: truth tables.
    bdds: Option<Bdds>,
    /// The table of every valuation.
    full: u64,
}

impl<'a> Sets<'a> {
    /// Sets over the valuations of `env`.
    pub(super) fn new(env: &'a EnvSpace) -> Sets<'a> {
        let k = env.props.len() as u32;
        if k <= MAX_TABLE_VARS {
            Sets {
                env,
                bdds: None,
                full: u64::MAX >> (64 - (1u32 << k)),
            }
        } else {
            Sets {
                env,
                bdds: Some(Bdds::new(k)),
                full: 0,
            }
        }
    }

    /// Every valuation.
    pub(super) fn all(&self) -> Set {
        self.constant(true)
    }

    /// Every valuation, or none.
    pub(super) fn constant(&self, v: bool) -> Set {
        match (&self.bdds, v) {
            (None, true) => Set::Table(self.full),
            (None, false) => Set::Table(0),
            (Some(_), true) => Set::Node(Bdd::TRUE),
            (Some(_), false) => Set::Node(Bdd::FALSE),
        }
    }

    /// Whether `a` is empty.
    pub(super) fn is_empty(&self, a: Set) -> bool {
        match a {
            Set::Table(t) => t == 0,
            Set::Node(b) => b.is_false(),
        }
    }

    /// Whether `a` is empty or every valuation.
    pub(super) fn is_const(&self, a: Set) -> bool {
        match a {
            Set::Table(t) => t == 0 || t == self.full,
            Set::Node(b) => b.is_const(),
        }
    }

    /// The valuations where environment proposition `p` (an index into
    /// `Symbols::env`) holds; none if it is not read.
    fn prop(&mut self, p: u16) -> Set {
        let Some(j) = self.env.index(p) else {
            return self.constant(false);
        };
        match &mut self.bdds {
            None => {
                // The valuations with bit `j` set, in a table of 2^k.
                let mut t = 0u64;
                for v in 0..64 - self.full.leading_zeros() {
                    if v >> j & 1 == 1 {
                        t |= 1 << v;
                    }
                }
                Set::Table(t)
            }
            // The most significant proposition on top: `Bdds::any_sat`, which prefers
            // low branches, then finds a set's numerically least valuation.
            Some(bdds) => Set::Node(bdds.var((self.env.props.len() - 1 - j) as u32)),
        }
    }

    /// The complement of `a`.
    pub(super) fn not(&mut self, a: Set) -> Set {
        match (a, &mut self.bdds) {
            (Set::Table(t), _) => Set::Table(!t & self.full),
            (Set::Node(b), Some(bdds)) => Set::Node(bdds.not(b)),
            (Set::Node(_), None) => a,
        }
    }

    /// The intersection.
    pub(super) fn and(&mut self, a: Set, b: Set) -> Set {
        match (a, b, &mut self.bdds) {
            (Set::Table(x), Set::Table(y), _) => Set::Table(x & y),
            (Set::Node(x), Set::Node(y), Some(bdds)) => Set::Node(bdds.and(x, y)),
            _ => a,
        }
    }

    /// The union.
    pub(super) fn or(&mut self, a: Set, b: Set) -> Set {
        match (a, b, &mut self.bdds) {
            (Set::Table(x), Set::Table(y), _) => Set::Table(x | y),
            (Set::Node(x), Set::Node(y), Some(bdds)) => Set::Node(bdds.or(x, y)),
            _ => a,
        }
    }

    /// The valuations where `a` and `b` agree.
    fn iff(&mut self, a: Set, b: Set) -> Set {
        match (a, b, &mut self.bdds) {
            (Set::Table(x), Set::Table(y), _) => Set::Table(!(x ^ y) & self.full),
            (Set::Node(x), Set::Node(y), Some(bdds)) => Set::Node(bdds.iff(x, y)),
            _ => a,
        }
    }

    /// One set per proposition read (where it holds) when every class must be one
    /// valuation (`EnvSpace::singletons`), else none.
    pub(super) fn singletons(&mut self) -> Vec<Set> {
        if !self.env.singletons {
            return Vec::new();
        }
        self.env
            .props
            .clone()
            .into_iter()
            .map(|p| self.prop(p))
            .collect()
    }

    /// The numerically least valuation of `a` (a bitset over `Symbols::env`), if any.
    pub(super) fn least(&self, a: Set) -> Option<u64> {
        match (a, &self.bdds) {
            (Set::Table(t), _) => (t != 0).then(|| self.valuation(t.trailing_zeros())),
            (Set::Node(b), Some(bdds)) => bdds.any_sat(b).map(|x| self.env.bits(x)),
            (Set::Node(_), None) => None,
        }
    }

    /// Whether valuation `bits` (a bitset over `Symbols::env`) is in `a`.
    pub(super) fn contains(&self, a: Set, bits: u64) -> bool {
        match (a, &self.bdds) {
            (Set::Table(t), _) => {
                let v = self
                    .env
                    .props
                    .iter()
                    .enumerate()
                    .filter(|(_, &p)| bits >> p & 1 == 1)
                    .fold(0u32, |acc, (j, _)| acc | 1 << j);
                t >> v & 1 == 1
            }
            (Set::Node(b), Some(bdds)) => bdds.eval(b, self.env.assignment(bits)),
            (Set::Node(_), None) => false,
        }
    }

    /// Valuation number `v` as a bitset over `Symbols::env`.
    fn valuation(&self, v: u32) -> u64 {
        self.env
            .props
            .iter()
            .enumerate()
            .filter(|(j, _)| v >> j & 1 == 1)
            .fold(0u64, |acc, (_, &p)| acc | 1 << p)
    }

    /// The valuations where `e` holds at a state labelled `label`.
    pub(super) fn formula(&mut self, e: &BoolExpr, label: u64) -> Set {
        match e {
            BoolExpr::Const(v) => self.constant(*v),
            BoolExpr::Prop(Prop::Agent(i)) => {
                self.constant(label.checked_shr(u32::from(*i)).unwrap_or(0) & 1 == 1)
            }
            BoolExpr::Prop(Prop::Env(i)) => self.prop(*i),
            BoolExpr::Not(a) => {
                let a = self.formula(a, label);
                self.not(a)
            }
            BoolExpr::And(a, b) => {
                let a = self.formula(a, label);
                if self.is_empty(a) {
                    return a;
                }
                let b = self.formula(b, label);
                self.and(a, b)
            }
            BoolExpr::Or(a, b) => {
                let a = self.formula(a, label);
                if a == self.all() {
                    return a;
                }
                let b = self.formula(b, label);
                self.or(a, b)
            }
            BoolExpr::Implies(a, b) => {
                let a = self.formula(a, label);
                let na = self.not(a);
                if na == self.all() {
                    return na;
                }
                let b = self.formula(b, label);
                self.or(na, b)
            }
            BoolExpr::Iff(a, b) => {
                let a = self.formula(a, label);
                let b = self.formula(b, label);
                self.iff(a, b)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ltl::Symbols;

    /// A random formula over agent propositions 0 and 1 and environment ones `env`.
    fn formula(next: &mut impl FnMut(usize) -> usize, env: &[u16], depth: u32) -> BoolExpr {
        if depth == 0 || next(4) == 0 {
            return match next(5) {
                0 => BoolExpr::Const(next(2) == 1),
                1 => BoolExpr::Prop(Prop::Agent(next(2) as u16)),
                _ => BoolExpr::Prop(Prop::Env(env[next(env.len())])),
            };
        }
        let a = Box::new(formula(next, env, depth - 1));
        let b = Box::new(formula(next, env, depth - 1));
        match next(5) {
            0 => BoolExpr::Not(a),
            1 => BoolExpr::And(a, b),
            2 => BoolExpr::Or(a, b),
            3 => BoolExpr::Implies(a, b),
            _ => BoolExpr::Iff(a, b),
        }
    }

    /// Tables and diagrams hold the valuations where the formula holds, and the least
    /// of a set is the numerically least valuation in it.
    #[test]
    fn tables_and_diagrams_agree_with_evaluation() {
        let symbols = Symbols {
            agent: vec!["a".into(), "b".into()],
            env: (0..12).map(|i| format!("e{i}")).collect(),
        };
        let read = [0u16, 2, 5];
        let small = EnvSpace::new(read.to_vec(), &symbols).unwrap();
        let large = EnvSpace::new(vec![0, 1, 2, 3, 5, 8, 11], &symbols).unwrap();
        let mut next = crate::verify::tests::xorshift(0x9e37_79b9_7f4a_7c15);
        let valuations: Vec<u64> = (0..8u64)
            .map(|v| {
                (0..3)
                    .filter(|j| v >> j & 1 == 1)
                    .fold(0, |acc, j| acc | 1 << read[j])
            })
            .collect();
        for env in [&small, &large] {
            let mut sets = Sets::new(env);
            assert_eq!(sets.bdds.is_none(), env.props.len() <= 6);
            for _ in 0..500 {
                let e = formula(&mut next, &read, 4);
                let label = next(4) as u64;
                let set = sets.formula(&e, label);
                // In the larger space the other propositions are free: the least
                // valuation has them false.
                let mut least = None;
                for &bits in &valuations {
                    assert_eq!(sets.contains(set, bits), e.eval(label, bits), "{e:?}");
                    if e.eval(label, bits) && least.is_none_or(|l| bits < l) {
                        least = Some(bits);
                    }
                }
                assert_eq!(sets.least(set), least, "{e:?}");
                assert_eq!(sets.is_empty(set), least.is_none());
            }
        }
    }
}
