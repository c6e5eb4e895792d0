//! Sets of environment valuations as bitmasks, and back to readable formulas.
//!
//! Only the environment propositions that the task or the assumptions mention matter;
//! with at most [`MAX_ENV`] of them, a set of valuations fits in one `u64`.

use crate::ltl::{BoolExpr, Prop};

/// Most environment propositions one spec's formulas may mention together.
pub(crate) const MAX_ENV: usize = 6;

/// The environment bitset (bit `i` = env proposition `i`) of valuation number `v` over
/// the propositions `props`: bit `k` of `v` is the value of `props[k]`.
pub(crate) fn valuation_of(props: &[u16], v: u64) -> u64 {
    props
        .iter()
        .enumerate()
        .filter(|&(k, _)| v >> k & 1 == 1)
        .fold(0, |acc, (_, &p)| acc | 1 << p)
}

/// A set of environment valuations: bit `v` stands for valuation number `v`.
pub(crate) type EnvMask = u64;

/// The relevant environment propositions and their valuations.
#[derive(Clone, Debug)]
pub(crate) struct EnvSpace {
    /// Environment proposition indices, in declaration order.
    props: Vec<u16>,
}

impl EnvSpace {
    /// The space over `props` (at most [`MAX_ENV`]).
    pub(crate) fn new(mut props: Vec<u16>) -> EnvSpace {
        props.sort_unstable();
        props.dedup();
        debug_assert!(props.len() <= MAX_ENV);
        EnvSpace { props }
    }

    /// Number of valuations.
    pub(crate) fn size(&self) -> usize {
        1 << self.props.len()
    }

    /// Every valuation.
    pub(crate) fn full(&self) -> EnvMask {
        if self.size() == 64 {
            u64::MAX
        } else {
            (1u64 << self.size()) - 1
        }
    }

    /// The environment bitset (bit `i` = env proposition `i`) of valuation number `v`.
    pub(crate) fn valuation(&self, v: usize) -> u64 {
        valuation_of(&self.props, v as u64)
    }

    /// The valuations at which `f` holds, with the agent's labels fixed to `label`.
    pub(crate) fn mask(&self, f: &BoolExpr, label: u64) -> EnvMask {
        (0..self.size())
            .filter(|&v| f.eval(label, self.valuation(v)))
            .fold(0, |m, v| m | 1 << v)
    }

    /// A small formula over the environment propositions true exactly on `on`, free
    /// to be true or false on `dont_care`.
    pub(crate) fn formula(&self, on: EnvMask, dont_care: EnvMask) -> BoolExpr {
        let n = self.props.len();
        let care_on = on & !dont_care;
        let allowed = (on | dont_care) & self.full();
        if care_on == 0 {
            return BoolExpr::Const(false);
        }
        if allowed == self.full() {
            return BoolExpr::Const(true);
        }
        // Cubes as (mask of fixed variables, their values); try all 3^n, keep implicants.
        let mut implicants: Vec<(usize, usize, EnvMask)> = Vec::new();
        for fixed in 0..1usize << n {
            let mut values = 0usize;
            loop {
                let cover = (0..self.size())
                    .filter(|&v| v & fixed == values)
                    .fold(0u64, |m, v| m | 1 << v);
                if cover & !allowed == 0 && cover & care_on != 0 {
                    implicants.push((fixed, values, cover));
                }
                // Next subset `values` of `fixed`.
                if values == fixed {
                    break;
                }
                values = (values.wrapping_sub(fixed)) & fixed;
            }
        }
        // Greedy cover of the care set, preferring cubes with fewer literals.
        let mut left = care_on;
        let mut chosen: Vec<(usize, usize)> = Vec::new();
        while left != 0 {
            let best = implicants
                .iter()
                .max_by_key(|(fixed, _, cover)| {
                    ((cover & left).count_ones(), n as u32 - fixed.count_ones())
                })
                .copied();
            let Some((fixed, values, cover)) = best else {
                break;
            };
            chosen.push((fixed, values));
            left &= !cover;
        }
        chosen.sort();
        chosen
            .into_iter()
            .map(|(fixed, values)| self.cube(fixed, values))
            .reduce(BoolExpr::or)
            .unwrap_or(BoolExpr::Const(false))
    }

    fn cube(&self, fixed: usize, values: usize) -> BoolExpr {
        (0..self.props.len())
            .filter(|i| fixed >> i & 1 == 1)
            .map(|i| {
                let lit = BoolExpr::Prop(Prop::Env(self.props[i]));
                if values >> i & 1 == 1 {
                    lit
                } else {
                    lit.not()
                }
            })
            .reduce(BoolExpr::and)
            .unwrap_or(BoolExpr::Const(true))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ltl::Symbols;

    fn symbols() -> Symbols {
        Symbols {
            agent: vec![],
            env: vec!["alarm".into(), "w".into()],
        }
    }

    #[test]
    fn formula_of_a_single_literal() {
        let space = EnvSpace::new(vec![0]);
        let not_alarm = space.mask(&BoolExpr::Prop(Prop::Env(0)).not(), 0);
        assert_eq!(space.formula(not_alarm, 0).display(&symbols()), "!alarm");
    }

    #[test]
    fn formula_uses_dont_cares() {
        let space = EnvSpace::new(vec![0, 1]);
        // Valuation 0 (both false) on, valuation 2 (w only) don't care: `!alarm`.
        assert_eq!(space.formula(0b0001, 0b0100).display(&symbols()), "!alarm");
        assert_eq!(
            space.formula(0b1001, 0).display(&symbols()),
            "!alarm & !w | alarm & w"
        );
    }
}
