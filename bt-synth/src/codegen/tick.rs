//! `Tree` in the generated module: its memory as fields, `tick`, and one private
//! function per control node, which ticks its children in turn.
//!
//! The semantics are `bt-runtime`'s (see its crate docs), and the generated code
//! calls its helpers for them: [`Control::step`](bt_runtime::Control::step) after each
//! child, [`Control::exhausted`](bt_runtime::Control::exhausted) after the last, and
//! for a node with memory [`start_index`](bt_runtime::start_index) and
//! [`resume_index`](bt_runtime::resume_index). Only the order is unrolled: one call per
//! child, each behind `if from <= i` in a node with memory, so no loop or closure
//! stands between a node and its children. The helpers are `#[inline]` `const fn`s and
//! compile away: Example 1's optimised `tick` is the same machine code as with the
//! semantics written out in `match`es.

use proc_macro2::TokenStream;
use quote::quote;

use super::model::Model;
use super::types::{doc, lit, ulit};
use crate::ltl::{BoolExpr, Prop};
use crate::tree::{Action, Condition, Node, NodeId};

/// What a piece of generated code reads: the state, the environment, the chosen action.
#[derive(Clone, Copy, Default)]
struct Uses {
    state: bool,
    env: bool,
    action: bool,
    formula: bool,
}

impl Uses {
    fn or(self, o: Uses) -> Uses {
        Uses {
            state: self.state || o.state,
            env: self.env || o.env,
            action: self.action || o.action,
            formula: self.formula || o.formula,
        }
    }
}

/// A Boolean formula as a Rust expression over `state` and `env`, and whether it reads
/// each. Constants are folded first, so no `x == true` or `!!x` appears.
pub(super) fn formula(m: &Model, e: &BoolExpr) -> (TokenStream, bool, bool) {
    let e = fold(e);
    let (mut s, mut v) = (false, false);
    e.any_prop(&mut |p| {
        match p {
            Prop::Agent(_) => s = true,
            Prop::Env(_) => v = true,
        }
        false
    });
    (expr(m, &e), s, v)
}

fn fold(e: &BoolExpr) -> BoolExpr {
    match e {
        BoolExpr::Const(_) | BoolExpr::Prop(_) => e.clone(),
        BoolExpr::Not(a) => fold(a).not(),
        BoolExpr::And(a, b) => fold(a).and(fold(b)),
        BoolExpr::Or(a, b) => fold(a).or(fold(b)),
        BoolExpr::Implies(a, b) => fold(a).not().or(fold(b)),
        BoolExpr::Iff(a, b) => match (fold(a), fold(b)) {
            (BoolExpr::Const(x), y) | (y, BoolExpr::Const(x)) => {
                if x {
                    y
                } else {
                    y.not()
                }
            }
            (x, y) => BoolExpr::Iff(Box::new(x), Box::new(y)),
        },
    }
}

fn is_atom(e: &BoolExpr) -> bool {
    match e {
        BoolExpr::Const(_) | BoolExpr::Prop(_) => true,
        BoolExpr::Not(a) => !matches!(**a, BoolExpr::Iff(..)),
        _ => false,
    }
}

/// `e` as an operand: parenthesized unless an atom or the same chain (`kind`).
fn operand(m: &Model, e: &BoolExpr, same: fn(&BoolExpr) -> bool) -> TokenStream {
    let t = expr(m, e);
    if is_atom(e) || same(e) {
        t
    } else {
        quote!((#t))
    }
}

fn expr(m: &Model, e: &BoolExpr) -> TokenStream {
    match e {
        BoolExpr::Const(true) => quote!(true),
        BoolExpr::Const(false) => quote!(false),
        BoolExpr::Prop(Prop::Agent(i)) => {
            let f = &m.props[*i as usize];
            quote!(state.#f())
        }
        BoolExpr::Prop(Prop::Env(i)) => {
            let f = &m.env_fields[*i as usize];
            quote!(env.#f)
        }
        BoolExpr::Not(a) => match &**a {
            BoolExpr::Iff(x, y) => {
                let (x, y) = (operand(m, x, |_| false), operand(m, y, |_| false));
                quote!(#x != #y)
            }
            a => {
                let t = operand(m, a, |_| false);
                quote!(!#t)
            }
        },
        BoolExpr::And(..) => chain(m, e, |e| matches!(e, BoolExpr::And(..)), quote!(&&)),
        BoolExpr::Or(..) => chain(m, e, |e| matches!(e, BoolExpr::Or(..)), quote!(||)),
        BoolExpr::Implies(a, b) => expr(m, &BoolExpr::Or(Box::new((**a).clone().not()), b.clone())),
        BoolExpr::Iff(a, b) => {
            let (a, b) = (operand(m, a, |_| false), operand(m, b, |_| false));
            quote!(#a == #b)
        }
    }
}

/// Operands joined without parentheses at most: rustc and prettyplease recurse once per
/// operand of a flat `a || b || ...`, so longer chains are grouped.
const GROUP: usize = 16;

/// The `&&` or `||` chain at `e` (`same` tells its nodes apart from its operands) as
/// groups of at most [`GROUP`] operands, nested in parentheses: the nesting is
/// logarithmic in the chain's length, however the formula associates.
fn chain(m: &Model, e: &BoolExpr, same: fn(&BoolExpr) -> bool, op: TokenStream) -> TokenStream {
    fn operands<'e>(e: &'e BoolExpr, same: fn(&BoolExpr) -> bool, out: &mut Vec<&'e BoolExpr>) {
        match e {
            BoolExpr::And(a, b) | BoolExpr::Or(a, b) if same(e) => {
                operands(a, same, out);
                operands(b, same, out);
            }
            _ => out.push(e),
        }
    }
    let mut list = Vec::new();
    operands(e, same, &mut list);
    let join = |items: &[TokenStream]| {
        let mut t = TokenStream::new();
        for (i, x) in items.iter().enumerate() {
            if i > 0 {
                t.extend(op.clone());
            }
            t.extend(x.clone());
        }
        t
    };
    let mut items: Vec<TokenStream> = list.iter().map(|x| operand(m, x, same)).collect();
    while items.len() > GROUP {
        items = items
            .chunks(GROUP)
            .map(|c| {
                if c.len() == 1 {
                    c[0].clone()
                } else {
                    let t = join(c);
                    quote!((#t))
                }
            })
            .collect();
    }
    join(&items)
}

/// A leaf as an expression of type `Status`, and what it reads.
fn leaf(m: &Model, id: NodeId) -> (TokenStream, Uses) {
    let status = quote!(Status);
    let tree = m.tree();
    let mut uses = Uses::default();
    let t = match &tree.nodes[id as usize] {
        Node::Condition(Condition::Formula(f)) => {
            let (e, s, v) = formula(m, f);
            uses.state = s;
            uses.env = v;
            uses.formula = true;
            quote!(#status::from_bool(#e))
        }
        Node::Condition(Condition::Flag(i)) => {
            let f = &m.flags[*i as usize];
            quote!(#status::from_bool(self.#f))
        }
        Node::Condition(Condition::InRegion(r)) => {
            let r = &m.regions[*r as usize];
            uses.state = true;
            quote!(#status::from_bool(in_region(&#r, state)))
        }
        Node::Condition(Condition::Guard { mov, rank }) => {
            let slot = super::tables::slot(m, *mov as usize, *rank as usize);
            uses.state = true;
            uses.env = true;
            quote!(#status::from_bool(guard(#slot, state, env)))
        }
        Node::Action(Action::SetFlag(i)) => {
            let f = &m.flags[*i as usize];
            quote!(set_flag(&mut self.#f, true))
        }
        Node::Action(Action::ClearFlag(i)) => {
            let f = &m.flags[*i as usize];
            quote!(set_flag(&mut self.#f, false))
        }
        Node::Action(Action::Step { mov, rank }) => {
            let slot = super::tables::slot(m, *mov as usize, *rank as usize);
            uses.state = true;
            uses.action = true;
            quote!(step(#slot, action))
        }
        Node::Sequence { .. } | Node::Fallback { .. } => unreachable!("not a leaf"),
    };
    (t, uses)
}

/// Node `id` as an expression of type `Status`, and what it reads: a call for control
/// nodes (which take all three arguments), the leaf itself otherwise.
/// Every node's status goes through `O::ticked`, which returns it: nothing for `tick`,
/// a report to the trace for `tick_traced`.
fn child(m: &Model, id: NodeId) -> (TokenStream, Uses) {
    let (t, uses) = match &m.node_fns[id as usize] {
        Some(f) => (
            quote!(self.#f(state, env, action, obs)),
            Uses {
                state: true,
                env: true,
                action: true,
                formula: false,
            },
        ),
        None => leaf(m, id),
    };
    let id = lit(u64::from(id));
    // The status first: it is computed with `obs` before `obs` is borrowed again.
    (quote!(O::ticked(#t, #id, obs)), uses)
}

/// The private function of control node `id`.
fn control(m: &Model, id: NodeId) -> TokenStream {
    let tree = m.tree();
    let (is_seq, children, memory) = match &tree.nodes[id as usize] {
        Node::Sequence {
            children, memory, ..
        } => (true, children, *memory),
        Node::Fallback {
            children, memory, ..
        } => (false, children, *memory),
        _ => unreachable!("not a control node"),
    };
    let name = m.node_fns[id as usize].as_ref().expect("control node");
    // The runtime's helpers decide, so the semantics have one definition: `step` whether
    // to move on, `exhausted` the status when every child did, and for a node with
    // memory `start_index` where to start and `resume_index` what to keep.
    let kind = if is_seq {
        quote!(Sequence)
    } else {
        quote!(Fallback)
    };
    let len = children.len();
    let mut uses = Uses::default();
    let mut body = quote!(const NODE: Control = Control::#kind;);
    let slot = m.memory[id as usize].as_ref();
    // The slot is a `u8` or a `u16` (a tree has at most `MAX_NODES` nodes), the
    // helpers' indices `u16`.
    let wide = len > 256;
    if let (Some(slot), true) = (slot, len > 0) {
        let n = ulit(len);
        let read = if wide {
            quote!(self.#slot)
        } else {
            quote!(u16::from(self.#slot))
        };
        body.extend(quote!(let from = start_index(#read, #n);));
    }
    for (i, &c) in children.iter().enumerate() {
        let (scrutinee, u) = child(m, c);
        uses = uses.or(u);
        let keep = slot.map(|slot| {
            let i = lit(i as u64);
            let index = if wide {
                quote!(resume_index(#i, status))
            } else {
                // Lossless: the index is below `len`, at most 256.
                quote!(resume_index(#i, status) as u8)
            };
            quote!(self.#slot = #index;)
        });
        let block = quote! {
            let child = #scrutinee;
            if let Some(status) = NODE.step(child) {
                #keep
                return status;
            }
        };
        body.extend(match (slot, i) {
            (None, _) => block,
            (Some(_), 0) => quote!(if from == 0 { #block }),
            (Some(_), i) => {
                let i = ulit(i);
                quote!(if from <= #i { #block })
            }
        });
    }
    if let Some(slot) = slot {
        body.extend(quote!(self.#slot = 0;));
    }
    body.extend(quote!(NODE.exhausted()));

    let arg = |used: bool, name: &str| {
        let id = quote::format_ident!("{}{}", if used { "" } else { "_" }, name);
        quote!(#id)
    };
    let (state, env, action, obs) = (
        arg(uses.state, "state"),
        arg(uses.env, "env"),
        arg(uses.action, "action"),
        arg(!children.is_empty(), "obs"),
    );
    let symbols = &m.spec.symbols;
    let kids: Vec<String> = children
        .iter()
        .map(|&c| format!("`{}`", tree.describe(c, symbols)))
        .collect();
    let what = match (is_seq, memory) {
        (true, false) => "A sequence: ticks its children in order while they succeed and returns the first `Failure` or `Running`, else `Success`.",
        (false, false) => "A fallback: ticks its children in order while they fail and returns the first `Success` or `Running`, else `Failure`.",
        (true, true) => "A sequence with memory: like a sequence, but it starts at the child that was running when it last returned, kept in its slot (0 after it returns `Success` or `Failure`).",
        (false, true) => "A fallback with memory: like a fallback, but it starts at the child that was running when it last returned, kept in its slot (0 after it returns `Success` or `Failure`).",
    };
    let d = doc(&format!(
        "`{}` (node {id}). {what}\n\nChildren: {}.",
        tree.describe(id, symbols),
        if kids.is_empty() {
            "none".to_string()
        } else {
            kids.join(", ")
        }
    ));
    let allow = uses.formula.then(|| {
        quote!(#[allow(clippy::nonminimal_bool, clippy::overly_complex_bool_expr, clippy::eq_op)])
    });
    quote! {
        #d
        #allow
        fn #name<O: Observer>(
            &mut self,
            #state: State,
            #env: &Env,
            #action: &mut Action,
            #obs: &mut O,
        ) -> Status {
            #body
        }
    }
}

/// `Tree`: its fields, `new`, `tick` and the node functions.
pub(super) fn tree(m: &Model) -> TokenStream {
    let tree = m.tree();
    let symbols = &m.spec.symbols;
    let mut fields = Vec::new();
    let mut inits = Vec::new();
    for (id, slot) in m.memory.iter().enumerate() {
        if let Some(slot) = slot {
            let len = tree.children(id as NodeId).len();
            let ty = super::model::uint_for(len.saturating_sub(1) as u64);
            let d = doc(&format!(
                "Memory of `{}` (node {id}): the child to start at on its next tick, 0 to \
                 start over.",
                tree.describe(id as NodeId, symbols)
            ));
            fields.push(quote!(#d #slot: #ty));
            inits.push(quote!(#slot: 0));
        }
    }
    for (i, f) in m.flags.iter().enumerate() {
        let flag = &tree.flags[i];
        let d = doc(&format!(
            "The memory flag `{}`: {}",
            flag.name,
            sentence(&flag.doc)
        ));
        fields.push(quote!(#d #f: bool));
        inits.push(quote!(#f: false));
    }
    let fns = (0..tree.nodes.len() as NodeId)
        .filter(|&id| m.node_fns[id as usize].is_some())
        .map(|id| control(m, id));
    let fns: Vec<TokenStream> = fns.collect();

    let root = tree.root;
    let (root_expr, uses) = child(m, root);
    let state = if uses.state {
        quote!(state)
    } else {
        quote!(_state)
    };
    let env = if uses.env { quote!(env) } else { quote!(_env) };
    let tick_body = if uses.action {
        quote! {
            let mut chosen = Action::Stay;
            let action = &mut chosen;
            let status = #root_expr;
            (status, chosen)
        }
    } else {
        quote!((#root_expr, Action::Stay))
    };
    let allow = uses.formula.then(|| {
        quote!(#[allow(clippy::nonminimal_bool, clippy::overly_complex_bool_expr, clippy::eq_op)])
    });
    let set_flag = tree
        .nodes
        .iter()
        .any(|n| matches!(n, Node::Action(Action::SetFlag(_) | Action::ClearFlag(_))))
        .then(|| {
            quote! {
                /// A flag-setting leaf: set `flag` to `value`; always succeeds.
                #[inline]
                fn set_flag(flag: &mut bool, value: bool) -> Status {
                    *flag = value;
                    Status::Success
                }
            }
        });
    let text = tree.to_text(symbols);
    let d = doc(&format!(
        "The synthesized behavior tree and its memory (memory nodes' positions and the \
         auxiliary flags, private: their layout follows synthesis, not the spec).\n\n\
         Tick it once per step with the current state and environment; apply the action it \
         returns with [`tau`]. `Tree::new()` is the initial memory, [`Tree::reset`] returns \
         to it. It is `Copy`, `Eq` and `Hash`, so its memory can be snapshot, compared and \
         explored. With the runtime's `trace` feature, `Tree::tick_traced` also reports \
         which node returned what.\n\n\
         ```text\n{text}```"
    ));
    let rt = &m.rt;
    // Only what the node functions call, or the import is unused.
    let controls = m.node_fns.iter().any(Option::is_some);
    let memory = m
        .memory
        .iter()
        .enumerate()
        .any(|(id, slot)| slot.is_some() && !tree.children(id as NodeId).is_empty());
    let imports = match (controls, memory) {
        (_, true) => quote!(use #rt::{resume_index, start_index, Control};),
        (true, false) => quote!(use #rt::Control;),
        (false, false) => TokenStream::new(),
    };
    let names = (0..tree.nodes.len() as NodeId).map(|id| tree.describe(id, symbols));
    let count = ulit(tree.nodes.len());
    quote! {
        #imports

        #d
        #[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
        pub struct Tree {
            #(#fields,)*
        }

        impl Default for Tree {
            fn default() -> Tree {
                Tree::new()
            }
        }

        impl Tree {
            /// The initial memory: every memory node at its first child, every flag clear.
            pub const fn new() -> Tree {
                Tree { #(#inits,)* }
            }

            /// Forgets what the tree remembers (which goals it has met, where its memory
            /// nodes were): back to [`Tree::new`], as at the start of a run.
            pub fn reset(&mut self) {
                *self = Tree::new();
            }

            /// Ticks the tree once in `state` with the environment `env`: the root's status
            /// and the action chosen (`Action::Stay` when no action ran). The next state
            /// is `tau(state, action)`.
            pub fn tick(&mut self, state: State, env: &Env) -> (Status, Action) {
                self.tick_with(state, env, &mut ())
            }

            /// [`Tree::tick`], reporting each node to `obs`.
            #allow
            fn tick_with<O: Observer>(
                &mut self,
                #state: State,
                #env: &Env,
                obs: &mut O,
            ) -> (Status, Action) {
                #tick_body
            }

            #(#fns)*
        }

        /// Where a tick reports each node's status: nowhere (`()`, for [`Tree::tick`]),
        /// or to a trace (`Tree::tick_traced`).
        trait Observer {
            /// Node `node` returned `status`; returns `status`.
            fn ticked(status: Status, node: u16, obs: &mut Self) -> Status;
        }

        impl Observer for () {
            #[inline(always)]
            fn ticked(status: Status, _node: u16, _obs: &mut ()) -> Status {
                status
            }
        }

        // With the runtime's `trace` feature only (the runtime decides: see `__if_trace`).
        #rt::__if_trace! {
            impl Observer for &mut dyn #rt::Trace {
                #[inline]
                fn ticked(status: Status, node: u16, obs: &mut Self) -> Status {
                    obs.node(node, status);
                    status
                }
            }

            impl Tree {
                /// Each node's description, indexed by the node numbers a trace reports
                /// (`→` sequence, `?` fallback, `*` with memory, `(...)` a condition,
                /// `[...]` an action). For reading traces: the numbering and the texts
                /// follow synthesis and may change with it.
                pub const NODE_NAMES: [&'static str; #count] = [#(#names),*];

                /// [`Tree::tick`], reporting to `trace` each node that returns, children
                /// before parents (the root last), by its number in
                /// [`Tree::NODE_NAMES`].
                pub fn tick_traced(
                    &mut self,
                    state: State,
                    env: &Env,
                    mut trace: &mut dyn #rt::Trace,
                ) -> (Status, Action) {
                    self.tick_with(state, env, &mut trace)
                }
            }
        }

        #set_flag
    }
}

/// `s` as a sentence: capitalised first letter and a final full stop.
fn sentence(s: &str) -> String {
    let mut out = String::new();
    let mut cs = s.trim().chars();
    if let Some(c) = cs.next() {
        out.extend(c.to_uppercase());
        out.push_str(cs.as_str());
    }
    if !out.ends_with('.') {
        out.push('.');
    }
    out
}
