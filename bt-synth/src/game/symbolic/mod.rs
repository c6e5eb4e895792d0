//! The game with the world explicit and the formula symbolic: sets of positions are,
//! per world state, decision diagrams over the valuation and monitor variables
//! ([`arena`]), solved by the same fixpoints as the explicit game ([`solve`]), with the
//! environment's self-doom ([`doomed`]), where it can keep its assumptions ([`keep`]) and the tree ([`extract`]) read off the same
//! diagrams. Its cost grows with the diagrams' sizes, not with `2^|e| * 2^|m|`.

pub mod arena;
pub mod doomed;
pub mod extract;
pub mod keep;
pub mod solve;

#[cfg(test)]
mod tests;
