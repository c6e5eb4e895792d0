//! Gridworlds (stub).
/// Grid moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    /// Up.
    North,
}
/// Raw grid spec (stub).
#[derive(Clone, Debug)]
pub struct GridSpec;
