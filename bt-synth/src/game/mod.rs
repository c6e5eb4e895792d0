//! The exact game behind synthesis.
//!
//! A position is `(s, e, m)`: the world state, the valuation of the environment
//! propositions the formulas mention, and the monitor bits the fragment needs (`F p`
//! met, `G(q -> F p)` pending, `G(q -> GF p)` seen, `G(q -> G p)` / `G(q -> FG p)`
//! triggered, and, for each declared `FG(b -> X c)`, "the last step broke it"). The
//! agent picks an action from `(s, e, m)`; the world moves to `s'`; then the
//! environment picks `e'` among the valuations the declared `G b` and `G(b -> X c)`
//! allow, and the monitors update on `(s', e')`. This is the README's timing: the
//! environment answers after the agent has moved.
//!
//! [`arena`] builds this graph (implicitly: edges are computed, not stored), [`solve`]
//! computes the winning region and a winning strategy with nested fixpoints, and
//! [`extract`] turns the strategy into a behavior tree of the paper's form; the sets of
//! positions the solver works with are [`bits`].
//!
//! The agent never wins by leaving the environment no legal valuation: an action
//! after which the declared assumptions allow no `e'` is not an action the agent may
//! take (a tree that wins that way only meets the task vacuously).

pub(crate) mod arena;
pub(crate) mod bits;
pub(crate) mod envspace;
pub(crate) mod extract;
pub(crate) mod keep;
pub(crate) mod monitors;
pub(crate) mod solve;
pub(crate) mod symbolic;
#[cfg(test)]
pub(crate) mod tests;
