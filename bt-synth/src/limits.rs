//! Every size limit of bt-synth in one place, so the README's Limits section, the
//! errors and the tests name the same numbers.
//!
//! Each limit is checked before the work it bounds, and exceeding one is an error
//! ([`ErrorKind::Limit`](crate::ErrorKind::Limit), exit code 2) that names the figure,
//! never a panic, an abort or a silently truncated result.

/// The largest spec file read, in bytes (32 MiB: a 2048 x 2048 map is about 4.2 MB).
pub const MAX_SPEC_BYTES: u64 = 32 << 20;

/// The largest tree file (`bt-synth check --tree`) read, in bytes, besides
/// [`MAX_TREE_BYTES_PER_STATE`] for each state of the spec's world ([`max_tree_bytes`]).
pub const MAX_TREE_BYTES: u64 = 256 << 20;

/// What a tree file may hold more for each state of the world, in bytes: a tree's move
/// tables have a row per state (`synth --format json` on the 1000 x 1000 benchmark map,
/// six tables of one or two slots, writes 272 MB).
pub const MAX_TREE_BYTES_PER_STATE: u64 = 1 << 10;

/// The largest tree file read for a world of `states` states.
#[must_use]
pub const fn max_tree_bytes(states: usize) -> u64 {
    MAX_TREE_BYTES.saturating_add((states as u64).saturating_mul(MAX_TREE_BYTES_PER_STATE))
}

/// The longest formula string, in bytes (a task, or one assumption string).
pub const MAX_FORMULA_BYTES: usize = 1 << 20;

/// The most conjuncts of the task, and separately of the declared assumptions.
pub const MAX_CONJUNCTS: usize = 10_000;

/// The deepest nesting of operators in one formula (longer `&`/`|` chains are
/// regrouped and do not count against it): it bounds every later recursion over the
/// formula.
pub const MAX_FORMULA_DEPTH: usize = 256;

/// The most nodes of a tree: node ids are `u16` (`bt-synth-runtime`'s `MAX_NODES`).
pub const MAX_TREE_NODES: usize = bt_runtime::MAX_NODES;

/// The deepest tree accepted, in levels: the interpreter and the runtime's check
/// recurse once per level, so depth is bounded to keep the stack bounded (synthesized
/// trees are about six levels deep).
pub const MAX_TREE_DEPTH: usize = 256;

/// The most cells of a grid (2048 x 2048). The world's tables take a few dozen bytes
/// per cell and synthesis is far slower than loading, so a larger map is almost
/// certainly a mistake; failing early beats exhausting memory.
pub const MAX_GRID_CELLS: usize = 1 << 22;

/// The most actions an explicit world may name besides `stay` (actions are `u8`).
pub const MAX_ACTIONS: usize = u8::MAX as usize - 1;

/// The most agent propositions of a spec: a state's labels are a `u64` bitset.
pub const MAX_AGENT_PROPS: usize = 64;

/// The most environment propositions of a spec, mentioned by its formulas or not: a
/// valuation is a `u64` bitset wherever it is passed (the interpreter, the simulator,
/// the generated `Env::bits`, the exports' readers), so every part of the pipeline,
/// synthesis included, takes all of them. The verifier has its own cap (below).
pub const MAX_ENV_PROPS: usize = 64;

/// The most monitor bits of the synthesis game (one per distinct `F p`, response and
/// triggered conjunct, and some assumptions).
pub const MAX_MONITOR_BITS: usize = 64;

/// The most transition assumptions (`G(b -> X c)`, `FG(b -> X c)`) of the synthesis
/// game: which of them a step triggers is a `u32` bitset.
pub const MAX_TRANSITION_ASSUMPTIONS: usize = 32;

/// The most environment propositions the verifier reads: a spec has at most 64, and a
/// valuation is a `u64`.
pub const MAX_VERIFY_ENV_PROPS: usize = 64;

/// The most monitor bits of the verifier's closed loop (a product state carries them).
pub const MAX_VERIFY_MONITORS: usize = 64;

/// The most states of the verifier's closed loop explored before giving up (about 1 GB
/// of tables).
pub const MAX_PRODUCT_STATES: usize = 1 << 23;

/// The most edges of the verifier's closed loop stored (1 GB of successor lists).
pub const MAX_PRODUCT_EDGES: usize = 1 << 28;

/// The most ticks of one `bt-synth simulate` run.
pub const MAX_SIM_STEPS: u64 = 100_000_000;

/// The longest name for which "did you mean" looks for a near declared name: the edit
/// distance is quadratic in the names' lengths.
pub const MAX_SUGGEST_LEN: usize = 128;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_tree_file_may_grow_with_the_world() {
        assert_eq!(max_tree_bytes(0), MAX_TREE_BYTES);
        // What `synth --format json` wrote for the 1000 x 1000 benchmark map.
        assert!(max_tree_bytes(1_000_000) > 272_302_382);
        assert_eq!(max_tree_bytes(usize::MAX), u64::MAX);
    }
}
