//! The game with the world explicit and the formula symbolic: sets of positions are,
//! per world state, decision diagrams over the valuation and monitor variables
//! ([`arena`]), solved by the same fixpoints as the explicit game ([`solve`]), with the
//! environment's self-doom ([`doomed`]), where it can keep its assumptions ([`keep`]) and the tree ([`extract`]) read off the same
//! diagrams. Its cost grows with the diagrams' sizes, not with `2^|e| * 2^|m|`.

pub(crate) mod arena;
pub(crate) mod doomed;
pub(crate) mod extract;
pub(crate) mod keep;
pub(crate) mod solve;

#[cfg(test)]
mod tests;
