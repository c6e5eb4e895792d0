//! The per-state `static` tables of the generated module (labels, transitions, move
//! choices, regions) and the small functions that read them.
//!
//! Tables are plain integer arrays: compact in flash, quick to compile, and indexed by
//! `State::index`, so their size grows with the map while the code does not.

use proc_macro2::TokenStream;
use quote::quote;

use super::model::Model;
use super::tick::formula;
use super::types::{doc, lit, ulit};
use crate::tree::{Condition, Node};

/// Every table the module's code refers to, and the functions reading them.
pub fn tables(m: &Model) -> TokenStream {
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
    let n = ulit(world.num_states());
    let values = (0..world.num_states() as u32).map(|s| lit(world.label(s)));
    let props: Vec<String> = m
        .spec
        .symbols
        .agent
        .iter()
        .enumerate()
        .map(|(i, p)| format!("bit {i} `{p}`"))
        .collect();
    let d = doc(&format!(
        "The labels of each state, bit `i` for agent proposition `i`: {}.",
        props.join(", ")
    ));
    quote! {
        #d
        static LABELS: [#ty; #n] = [#(#values),*];
    }
}

/// `NEXT`: the transition table.
fn next(m: &Model) -> TokenStream {
    let world = m.world();
    let ty = &m.state_ty;
    let n = ulit(world.num_states());
    let a = ulit(world.num_actions());
    let rows = (0..world.num_states() as u32).map(|s| {
        let targets = (0..world.num_actions() as u8)
            .map(|act| lit(u64::from(world.tau(s, act).unwrap_or(s))));
        quote!([#(#targets),*])
    });
    quote! {
        /// `NEXT[s][a]`: the state action `a` leads to from state `s` (itself where the
        /// action is not available).
        static NEXT: [[#ty; #a]; #n] = [#(#rows),*];
    }
}

/// One move table: per state, its slots in the fallback's order.
fn move_table(m: &Model, i: usize) -> TokenStream {
    let table = &m.tree().moves[i];
    let name = &m.tables[i];
    let ty = &m.entry.ty;
    let n = ulit(m.world().num_states());
    let ranks = ulit(table.ranks as usize);
    let rows = table
        .entries
        .chunks(table.ranks.max(1) as usize)
        .map(|row| {
            let values = row.iter().map(|e| lit(m.entry.pack(e)));
            quote!([#(#values),*])
        });
    let rows: Vec<TokenStream> = if table.ranks == 0 {
        (0..m.world().num_states()).map(|_| quote!([])).collect()
    } else {
        rows.collect()
    };
    let d = doc(&format!(
        "`{}`: per state, its {} guarded actions in the order the move tries them (best \
         value first). An entry is 0 when the slot is empty, else the action's index plus \
         one in the low {} bits and the guard's number above them.",
        table.name, table.ranks, m.entry.action_bits
    ));
    quote! {
        #d
        static #name: [[#ty; #ranks]; #n] = [#(#rows),*];
    }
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
