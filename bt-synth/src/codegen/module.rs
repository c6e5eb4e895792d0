//! The generated module's skeleton: its documentation (task, assumptions, guarantee),
//! the spec constants, the rebuild tracking, and the order of its items.

use bt_runtime::{ConjunctKind, Origin};
use proc_macro2::TokenStream;
use quote::{format_ident, quote};

use super::model::Model;
use super::types::{doc, lit};
use super::{tables, tick, types};
use crate::ltl::{AssumptionPart, Symbols, TaskPart};
use crate::world::Layout;

/// The whole module item.
pub(super) fn module(m: &Model) -> TokenStream {
    let attrs = &m.opts.attributes;
    let vis = &m.opts.visibility;
    let name = &m.module;
    let rt = &m.rt;
    let docs = doc(&module_doc(m));
    let track = m.opts.track.as_ref().map(|p| {
        let p = p.display().to_string();
        quote! {
            // Makes Cargo rebuild the crate when the spec changes.
            const _: &str = include_str!(#p);
        }
    });
    let task = m
        .spec
        .task
        .iter()
        .map(|c| c.text.as_str())
        .collect::<Vec<_>>()
        .join(" & ");
    let declared: Vec<&str> = m.spec.assumptions.iter().map(|a| a.text.as_str()).collect();
    let derived: Vec<&str> = m.syn.derived.iter().map(|d| d.formula.as_str()).collect();
    let all = declared.iter().chain(&derived);
    let conjuncts = conjuncts(m);
    let state = types::state(m);
    let action = types::action(m);
    let env = types::env(m);
    let tau = types::tau(m);
    let tree = tick::tree(m);
    let tables = tables::tables(m);
    quote! {
        #attrs
        #docs
        // The module is an API; a crate uses only part of it.
        #[allow(dead_code)]
        #vis mod #name {
            #track

            /// The status a tick returns, and the spec's conjuncts as data (the runtime's
            /// types, shared by every generated module).
            pub use #rt::{Conjunct, ConjunctKind, Origin, Status};

            /// The task, its conjuncts as the spec writes them.
            pub const TASK: &str = #task;

            /// Every conjunct as data: the task's ([`Origin::Task`]), then the
            /// assumptions as in [`ASSUMPTIONS`] (declared, then derived), each with its
            /// form in the fragment and its line in the spec.
            pub const CONJUNCTS: &[Conjunct] = &[#(#conjuncts),*];

            /// Every environment assumption the guarantee rests on: the declared ones
            /// ([`DECLARED_ASSUMPTIONS`]), then those synthesis derived
            /// ([`DERIVED_ASSUMPTIONS`]).
            pub const ASSUMPTIONS: &[&str] = &[#(#all),*];

            /// The assumptions the spec declares.
            pub const DECLARED_ASSUMPTIONS: &[&str] = &[#(#declared),*];

            /// The assumptions synthesis derived: what the environment must also do.
            pub const DERIVED_ASSUMPTIONS: &[&str] = &[#(#derived),*];

            #state
            #action
            #tau
            #env
            #tree
            #tables
        }
    }
}

/// The `Conjunct` values of [`module`]'s `CONJUNCTS`.
fn conjuncts(m: &Model) -> Vec<TokenStream> {
    let source = &m.spec.source;
    let one = |text: &str, kind: ConjunctKind, origin: Origin, line: Option<usize>| {
        // The runtime's variant names, spelled by its own `Debug`, so the two cannot drift.
        let kind = format_ident!("{kind:?}");
        let origin = format_ident!("{origin:?}");
        let line = match line {
            Some(l) => {
                let l = lit(l as u64);
                quote!(Some(#l))
            }
            None => quote!(None),
        };
        quote! {
            Conjunct {
                text: #text,
                kind: ConjunctKind::#kind,
                origin: Origin::#origin,
                line: #line,
            }
        }
    };
    let line = |span: &std::ops::Range<usize>| Some(source.location(span.clone()).line);
    let task = m
        .spec
        .task
        .iter()
        .map(|c| one(&c.text, task_kind(&c.kind), Origin::Task, line(&c.span)));
    let declared = m.spec.assumptions.iter().map(|a| {
        one(
            &a.text,
            assumption_kind(&a.kind),
            Origin::Declared,
            line(&a.span),
        )
    });
    let derived = m
        .syn
        .derived
        .iter()
        .map(|d| one(&d.formula, assumption_kind(&d.kind), Origin::Derived, None));
    task.chain(declared).chain(derived).collect()
}

/// The runtime's name for a task conjunct's form.
fn task_kind(part: &TaskPart) -> ConjunctKind {
    match part {
        TaskPart::Safety { .. } => ConjunctKind::Safety,
        TaskPart::Reach { .. } => ConjunctKind::Reach,
        TaskPart::Response { .. } => ConjunctKind::Response,
        TaskPart::Recurrence { .. } => ConjunctKind::Recurrence,
        TaskPart::Persistence { .. } => ConjunctKind::Persistence,
        TaskPart::NextResponse { .. } => ConjunctKind::NextResponse,
        TaskPart::ConditionalSafety { .. } => ConjunctKind::ConditionalSafety,
        TaskPart::Invariance { .. } => ConjunctKind::Invariance,
    }
}

/// The runtime's name for an assumption's form.
fn assumption_kind(part: &AssumptionPart) -> ConjunctKind {
    match part {
        AssumptionPart::Always { .. } => ConjunctKind::Always,
        AssumptionPart::Recurrent { .. } => ConjunctKind::Recurrent,
        AssumptionPart::Persistent { .. } => ConjunctKind::Persistent,
        AssumptionPart::Transition { .. } => ConjunctKind::Transition,
        AssumptionPart::EventualTransition { .. } => ConjunctKind::EventualTransition,
    }
}

/// The module's documentation.
fn module_doc(m: &Model) -> String {
    let spec = m.spec;
    let world = m.world();
    let sym = &spec.symbols;
    let list = |names: &[String]| {
        if names.is_empty() {
            "none".to_string()
        } else {
            names
                .iter()
                .map(|n| format!("`{n}`"))
                .collect::<Vec<_>>()
                .join(", ")
        }
    };
    let shape = match world.layout() {
        Layout::Grid { rows, cols, .. } => format!("a {rows} x {cols} grid"),
        Layout::Explicit { .. } => "an explicit transition system".to_string(),
    };
    let mut d = String::new();
    let from = if m.opts.spec_name.is_empty() {
        String::new()
    } else {
        format!(" from `{}`", m.opts.spec_name)
    };
    d.push_str(&format!(
        "Behavior tree synthesized by bt-synth{from}.\n\n\
         World: {shape} of {} states starting in `{}`; actions {}. Agent propositions: {}. \
         Environment propositions: {}.\n\n",
        world.num_states(),
        world.state_name(world.initial()),
        list(world.actions()),
        list(&sym.agent),
        list(&sym.env),
    ));
    d.push_str("# Task\n\n");
    let task: Vec<&str> = spec.task.iter().map(|c| c.text.as_str()).collect();
    d.push_str(&format!("`{}`\n\n", task.join(" & ")));

    d.push_str("# Guarantee\n\n");
    d.push_str(
        "On every run in which the environment keeps all the assumptions below, starting in \
         `State::INITIAL` with `Tree::new()`, ticking the tree once per step and moving by \
         `tau(state, action)`:\n\n",
    );
    for c in &spec.task {
        d.push_str(&format!("- `{}`: {}\n", c.text, in_words(&c.kind, sym)));
    }
    d.push('\n');

    d.push_str("# Assumptions\n\n");
    if spec.assumptions.is_empty() {
        d.push_str("Declared in the spec: none.\n\n");
    } else {
        d.push_str("Declared in the spec:\n\n");
        for a in &spec.assumptions {
            d.push_str(&format!("- `{}`\n", a.text));
        }
        d.push('\n');
    }
    if m.syn.derived.is_empty() {
        d.push_str("Derived by synthesis: none (the declared ones suffice).\n\n");
    } else {
        d.push_str("Derived by synthesis (needed beyond the declared ones):\n\n");
        for a in &m.syn.derived {
            d.push_str(&format!("- `{}`: {}\n", a.formula, a.reason));
        }
        d.push('\n');
    }
    d.push_str("All of them, declared first, are `ASSUMPTIONS`.\n\n");
    d.push_str("# Use\n\n");
    d.push_str(
        "```text\n\
         let mut tree = Tree::new();\n\
         let mut state = State::INITIAL;\n\
         loop {\n\
         \x20   let env = Env::from_bits(sensors());\n\
         \x20   let (_status, action) = tree.tick(state, &env);\n\
         \x20   state = tau(state, action); // or: perform `action`, observe the new state\n\
         }\n\
         ```",
    );
    d
}

/// What a task conjunct guarantees, in words.
fn in_words(part: &TaskPart, sym: &Symbols) -> String {
    let f = |e: &crate::ltl::BoolExpr| format!("`{}`", e.display(sym));
    let when = |q: &crate::ltl::BoolExpr| {
        if matches!(q, crate::ltl::BoolExpr::Const(true)) {
            None
        } else {
            Some(f(q))
        }
    };
    match part {
        TaskPart::Safety { p } => format!("{} holds at every step.", f(p)),
        TaskPart::Reach { p } => format!("{} holds at some step.", f(p)),
        TaskPart::Response { q, p } => {
            format!("whenever {} holds, {} holds then or later.", f(q), f(p))
        }
        TaskPart::Recurrence { q, p } => match when(q) {
            None => format!("{} holds infinitely often.", f(p)),
            Some(q) => format!("once {q} has held, {} holds infinitely often.", f(p)),
        },
        TaskPart::Persistence { q, p } => match when(q) {
            None => format!("from some step on, {} holds forever.", f(p)),
            Some(q) => format!(
                "once {q} has held, from some step on {} holds forever.",
                f(p)
            ),
        },
        TaskPart::NextResponse { q, p } => {
            format!("whenever {} holds, {} holds at the next step.", f(q), f(p))
        }
        TaskPart::ConditionalSafety { q, p } => {
            format!("at every step where {} holds, {} holds.", f(q), f(p))
        }
        TaskPart::Invariance { q, p } => format!(
            "once {} has held, {} holds at every step from then on.",
            f(q),
            f(p)
        ),
    }
}
