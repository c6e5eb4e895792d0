//! The per-state `static` tables of the generated module (labels, transitions, move
//! choices, regions) and the small functions that read them.
//!
//! A table with an entry per state is one byte-string literal of little-endian
//! integers, read by `table_entry`: a single token however large the map, so that
//! neither rustc nor the formatter holds millions of tokens (a 2048 x 2048 grid would
//! otherwise need gigabytes to build). Move tables are deduplicated: a small array of
//! the distinct rows, and per state the index of its row. On grids the transition table
//! is one byte per state (which moves leave the cell), the target being arithmetic.

use proc_macro2::{Literal, TokenStream};
use quote::quote;

use super::model::Model;
use super::tick::formula;
use super::types::{doc, lit, ulit};
use std::collections::{HashMap, HashSet};

use crate::tree::{Condition, Entry, MoveTable, Node};
use crate::world::{Layout, World};

/// Bytes of the smallest unsigned integer holding `max`.
pub(super) fn width_for(max: u64) -> usize {
    match max {
        0..=0xFF => 1,
        0x100..=0xFFFF => 2,
        0x1_0000..=0xFFFF_FFFF => 4,
        _ => 8,
    }
}

/// `values`, each as `width` little-endian bytes, as one byte-string literal.
fn byte_table(values: impl Iterator<Item = u64>, width: usize) -> Literal {
    let mut bytes = Vec::new();
    for v in values {
        bytes.extend_from_slice(&v.to_le_bytes()[..width]);
    }
    Literal::byte_string(&bytes)
}

/// `table_entry`: entry `i` of a byte table of `width`-byte integers.
fn entry_fn() -> TokenStream {
    quote! {
        /// Entry `i` of a table of `width`-byte little-endian integers.
        #[inline]
        const fn table_entry(table: &[u8], i: usize, width: usize) -> u64 {
            let mut value = 0;
            let mut k = 0;
            while k < width {
                value |= (table[i * width + k] as u64) << (8 * k);
                k += 1;
            }
            value
        }
    }
}

/// For a grid whose every move either stays or steps to the neighbouring cell, the
/// step of each action (`0` for stay, `-cols`, `+cols`, `+1`, `-1`).
pub(super) fn grid_steps(world: &World) -> Option<Vec<i64>> {
    let Layout::Grid { cols, .. } = world.layout() else {
        return None;
    };
    let cols = *cols as i64;
    let steps: Vec<i64> = world
        .actions()
        .iter()
        .map(|a| match a.as_str() {
            "north" => Some(-cols),
            "south" => Some(cols),
            "east" => Some(1),
            "west" => Some(-1),
            "stay" => Some(0),
            _ => None,
        })
        .collect::<Option<_>>()?;
    let fits = (0..world.num_states() as u32).all(|s| {
        steps.iter().enumerate().all(|(a, d)| {
            let t = world.after(s, a as u8);
            t == s || i64::from(t) == i64::from(s) + d
        })
    });
    (fits && world.num_actions() <= 8).then_some(steps)
}

/// Every table the module's code refers to, and the functions reading them.
pub(super) fn tables(m: &Model) -> TokenStream {
    let mut out = TokenStream::new();
    out.extend(labels(m));
    out.extend(next(m));
    let tree = m.tree();
    let mut uses_guard = false;
    let mut uses_step = false;
    let mut used_tables = vec![false; tree.moves.len()];
    let mut used_regions = vec![false; tree.regions.len()];
    for node in &tree.nodes {
        match node {
            Node::Condition(Condition::Guard { mov, .. }) => {
                uses_guard = true;
                used_tables[*mov as usize] = true;
            }
            Node::Action(crate::tree::Action::Step { mov, .. }) => {
                uses_step = true;
                used_tables[*mov as usize] = true;
            }
            Node::Condition(Condition::InRegion(r)) => used_regions[*r as usize] = true,
            _ => {}
        }
    }
    for (i, used) in used_tables.iter().enumerate() {
        if *used {
            out.extend(move_table(m, i));
        }
    }
    for (i, used) in used_regions.iter().enumerate() {
        if *used {
            out.extend(region(m, i));
        }
    }
    if m.label_ty.is_some() || m.grid_steps.is_none() || used_tables.iter().any(|u| *u) {
        out.extend(entry_fn());
    }
    if uses_step {
        out.extend(step_fn(m));
    }
    if uses_guard {
        out.extend(guard_fn(m));
    }
    if used_regions.iter().any(|u| *u) {
        out.extend(quote! {
            /// Whether `state` is in the region whose bit set is `bits` (bit `i % 32` of
            /// word `i / 32` for state `i`).
            #[inline]
            fn in_region(bits: &[u32], state: State) -> bool {
                bits[state.index() / 32] & (1 << (state.index() % 32)) != 0
            }
        });
    }
    out
}

/// `LABELS`: each state's agent propositions as a bit set.
fn labels(m: &Model) -> TokenStream {
    let Some(ty) = &m.label_ty else {
        return TokenStream::new();
    };
    let world = m.world();
    let width = m.label_width();
    let n = ulit(world.num_states() * width);
    let values = byte_table(
        (0..world.num_states() as u32).map(|s| world.label(s)),
        width,
    );
    let props: Vec<String> = m
        .spec
        .symbols
        .agent
        .iter()
        .enumerate()
        .map(|(i, p)| format!("bit {i} `{p}`"))
        .collect();
    let d = doc(&format!(
        "The labels of each state ({width}-byte `{ty}`s), bit `i` for agent proposition `i`: {}.",
        props.join(", ")
    ));
    quote! {
        #d
        static LABELS: &[u8; #n] = #values;
    }
}

/// `MOVES` (grids: bit `a` of a state's byte set when action `a` leaves the cell) or
/// `NEXT` (the target of each state and action).
fn next(m: &Model) -> TokenStream {
    let world = m.world();
    let n = world.num_states();
    if m.grid_steps.is_some() {
        let bits = (0..n as u32).map(|s| {
            (0..world.num_actions() as u8)
                .filter(|&a| world.tau(s, a).is_some_and(|t| t != s))
                .fold(0u64, |acc, a| acc | 1 << a)
        });
        let table = byte_table(bits, 1);
        let len = ulit(n);
        return quote! {
            /// Per state, bit `a` set when action `a` moves the agent to the neighbouring
            /// cell (clear: the move is blocked and leaves it where it is).
            static MOVES: &[u8; #len] = #table;
        };
    }
    let width = m.state_width();
    let a = world.num_actions();
    let targets =
        (0..n as u32).flat_map(|s| (0..a as u8).map(move |act| u64::from(world.after(s, act))));
    let table = byte_table(targets, width);
    let len = ulit(n * a * width);
    let d = doc(&format!(
        "The state action `a` leads to from state `s` (itself where the action is not \
         available): entry `s * {a} + a`, {width}-byte integers."
    ));
    quote! {
        #d
        static NEXT: &[u8; #len] = #table;
    }
}

/// One move table: its distinct rows (the slots in the fallback's order), and per
/// state the index of its row.
fn move_table(m: &Model, i: usize) -> TokenStream {
    let table = &m.tree().moves[i];
    let (rows_name, index_name) = (&m.tables[i], &m.table_index[i]);
    let ty = &m.entry.ty;
    let n = m.world().num_states();
    let (rows, index) = dedup_rows(m, i);
    let width = m.table_index_width[i];
    let row_tokens = rows.iter().map(|row| {
        let values = row.iter().map(|&v| lit(v));
        quote!([#(#values),*])
    });
    let count = ulit(rows.len());
    let slots = ulit(table.ranks as usize);
    let index_lit = byte_table(index.into_iter(), width);
    let len = ulit(n * width);
    let d = doc(&format!(
        "`{}`: the distinct rows of the move, each its {} guarded actions in the order the \
         move tries them (best value first). An entry is 0 when the slot is empty, else the \
         action's index plus one in the low {} bits and the guard's number above them.",
        table.name, table.ranks, m.entry.action_bits
    ));
    let di = doc(&format!(
        "`{}`: per state, the index of its row of [`{rows_name}`] ({width}-byte integers).",
        table.name
    ));
    quote! {
        #d
        static #rows_name: [[#ty; #slots]; #count] = [#(#row_tokens),*];
        #di
        static #index_name: &[u8; #len] = #index_lit;
    }
}

/// Move table `i`'s distinct rows of packed entries, in order of first use, and each
/// state's row.
fn dedup_rows(m: &Model, i: usize) -> (Vec<Vec<u64>>, Vec<u64>) {
    let table = &m.tree().moves[i];
    let ranks = table.ranks as usize;
    let mut rows: Vec<Vec<u64>> = Vec::new();
    let mut seen: HashMap<Vec<u64>, u64> = HashMap::new();
    let index = (0..m.world().num_states())
        .map(|s| {
            let row: Vec<u64> = table.entries[s * ranks..(s + 1) * ranks]
                .iter()
                .map(|e| m.entry.pack(e))
                .collect();
            *seen.entry(row.clone()).or_insert_with(|| {
                rows.push(row);
                rows.len() as u64 - 1
            })
        })
        .collect();
    if rows.is_empty() {
        // No state: one empty row keeps the array's type well formed.
        rows.push(vec![0; ranks]);
    }
    (rows, index)
}

/// The number of distinct rows of move table `i` (at least one).
pub(super) fn distinct_rows(table: &MoveTable, pack: impl Fn(&Entry) -> u64) -> usize {
    let ranks = table.ranks as usize;
    let rows: HashSet<Vec<u64>> = table
        .entries
        .chunks(ranks.max(1))
        .map(|row| {
            if ranks == 0 {
                Vec::new()
            } else {
                row.iter().map(&pack).collect()
            }
        })
        .collect();
    rows.len().max(1)
}

/// The expression for slot `rank` of move table `mov` in `state`.
pub(super) fn slot(m: &Model, mov: usize, rank: usize) -> TokenStream {
    let (rows, index) = (&m.tables[mov], &m.table_index[mov]);
    let width = ulit(m.table_index_width[mov]);
    let r = ulit(rank);
    quote!(#rows[table_entry(#index, state.index(), #width) as usize][#r])
}

/// One region as a bit set.
fn region(m: &Model, i: usize) -> TokenStream {
    let r = &m.tree().regions[i];
    let name = &m.regions[i];
    let n = m.world().num_states();
    let words = n.div_ceil(32);
    let values = (0..words).map(|w| {
        let mut v = 0u64;
        for b in 0..32 {
            let s = w * 32 + b;
            if s < n && r.contains(s as u32) {
                v |= 1 << b;
            }
        }
        lit(v)
    });
    let len = ulit(words);
    let d = doc(&format!("Region `{}`: {}.", r.name, r.doc));
    quote! {
        #d
        static #name: [u32; #len] = [#(#values),*];
    }
}

/// `step`: the Step leaf of a move slot.
fn step_fn(m: &Model) -> TokenStream {
    let ty = &m.entry.ty;
    let mask = lit(m.entry.mask());
    quote! {
        /// A move's step leaf: choose the slot's action and return `Running`, or return
        /// `Failure` for an empty slot.
        #[inline]
        fn step(entry: #ty, action: &mut Action) -> Status {
            match Action::from_index(((entry & #mask) as usize).wrapping_sub(1)) {
                Some(chosen) => {
                    *action = chosen;
                    Status::Running
                }
                None => Status::Failure,
            }
        }
    }
}

/// `guard`: the guard leaf of a move slot, with every guard formula.
fn guard_fn(m: &Model) -> TokenStream {
    let ty = &m.entry.ty;
    let mask = lit(m.entry.mask());
    let shift = lit(u64::from(m.entry.action_bits));
    let guards = &m.tree().guards;
    let mut uses_state = false;
    let mut uses_env = false;
    let arms = guards.iter().enumerate().map(|(g, e)| {
        let (expr, s, v) = formula(m, e);
        uses_state |= s;
        uses_env |= v;
        let g = lit(g as u64);
        quote!(#g => #expr)
    });
    let arms: Vec<TokenStream> = arms.collect();
    let state = if uses_state {
        quote!(state)
    } else {
        quote!(_state)
    };
    let env = if uses_env { quote!(env) } else { quote!(_env) };
    let listed: Vec<String> = guards
        .iter()
        .enumerate()
        .map(|(g, e)| format!("{g}: `{}`", e.display(&m.spec.symbols)))
        .collect();
    let d = doc(&format!(
        "A move's guard leaf: whether the slot is filled and its guard holds now. Guards: \
         {}.",
        listed.join(", ")
    ));
    if arms.is_empty() {
        // No table has a filled slot: every guard leaf fails.
        return quote! {
            #d
            #[inline]
            fn guard(_entry: #ty, _state: State, _env: &Env) -> bool {
                false
            }
        };
    }
    quote! {
        #d
        #[inline]
        // Guards come from the spec as written; some fold to constants.
        #[allow(
            clippy::nonminimal_bool,
            clippy::overly_complex_bool_expr,
            clippy::eq_op,
            clippy::match_like_matches_macro
        )]
        fn guard(entry: #ty, #state: State, #env: &Env) -> bool {
            if entry & #mask == 0 {
                return false;
            }
            match entry >> #shift {
                #(#arms,)*
                _ => false,
            }
        }
    }
}
