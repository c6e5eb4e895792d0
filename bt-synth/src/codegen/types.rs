//! The world's types in the generated module: `State` (with label queries and, for
//! explicit worlds, `StateName`), `Action`, `Env`, and `tau`.

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use super::model::Model;
use crate::world::Layout;

/// `#[doc = " text"]`, the attribute a `/// text` comment is.
pub(super) fn doc(text: &str) -> TokenStream {
    let lines: Vec<TokenStream> = text
        .lines()
        .map(|l| {
            let l = if l.is_empty() {
                String::new()
            } else {
                format!(" {l}")
            };
            quote!(#[doc = #l])
        })
        .collect();
    quote!(#(#lines)*)
}

/// An unsuffixed integer literal.
pub(super) fn lit(v: u64) -> Literal {
    Literal::u64_unsuffixed(v)
}

/// A `usize` literal without suffix.
pub(super) fn ulit(v: usize) -> Literal {
    Literal::usize_unsuffixed(v)
}

/// `State` and its queries, its name, and `Label`.
pub(super) fn state(m: &Model) -> TokenStream {
    let world = m.world();
    let ty = &m.state_ty;
    let count = ulit(world.num_states());
    let initial = lit(u64::from(world.initial()));
    let initial_name = world.state_name(world.initial());
    let initial_doc = doc(&format!("The start state, `{initial_name}`."));
    let struct_doc = doc(&format!(
        "A state of the world: one of [`State::COUNT`], numbered densely from 0.\n\n\
         A newtype over the smallest integer that holds every index, so it is only ever a \
         valid state: make one with [`State::INITIAL`], [`State::from_index`]{} or [`tau`]. \
         It displays as its name ([`State::name`]).",
        match world.layout() {
            Layout::Grid { .. } => ", [`State::at`]",
            Layout::Explicit { .. } => ", [`StateName::state`]",
        }
    ));

    let labels = m.label_ty.as_ref().map(|_| {
        let width = ulit(m.label_width());
        let methods = m
            .props
            .iter()
            .zip(&m.labels)
            .enumerate()
            .map(|(i, (name, label))| {
                let prop = &m.spec.symbols.agent[i];
                let d = doc(&format!("Whether the state is labelled `{prop}`."));
                quote! {
                    #d
                    #[inline]
                    pub const fn #name(self) -> bool {
                        self.has(Label::#label)
                    }
                }
            });
        quote! {
            /// Whether the state is labelled `label`.
            #[inline]
            pub const fn has(self, label: Label) -> bool {
                table_entry(LABELS, self.index(), #width) >> label.index() & 1 != 0
            }
            #(#methods)*
        }
    });
    let labels = labels.unwrap_or_else(|| {
        quote! {
            /// Whether the state is labelled `label` (the world has no labels).
            pub const fn has(self, label: Label) -> bool {
                match label {}
            }
        }
    });

    let layout = match world.layout() {
        Layout::Grid { rows, cols, .. } => {
            let (r, c) = (ulit(*rows), ulit(*cols));
            quote! {
                /// Rows of the grid (row 0 is the top row).
                pub const ROWS: usize = #r;
                /// Columns of the grid.
                pub const COLS: usize = #c;

                /// The cell in row `row`, column `col`, if on the map (state
                /// `row * COLS + col`).
                pub const fn at(row: usize, col: usize) -> Option<State> {
                    if row < Self::ROWS && col < Self::COLS {
                        State::from_index(row * Self::COLS + col)
                    } else {
                        None
                    }
                }

                /// The row of the cell (0 is the top row).
                pub const fn row(self) -> usize {
                    self.index() / Self::COLS
                }

                /// The column of the cell.
                pub const fn col(self) -> usize {
                    self.index() % Self::COLS
                }

                /// The state's name: its cell, which displays as `(row, col)`.
                pub const fn name(self) -> StateName {
                    StateName(self)
                }
            }
        }
        Layout::Explicit { .. } => quote! {
            /// The state's name, which displays as the spec writes it.
            pub const fn name(self) -> StateName {
                StateName::ALL[self.index()]
            }
        },
    };

    let state_name = state_name(m);
    let label = label(m);
    quote! {
        #struct_doc
        #[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Debug)]
        pub struct State(#ty);

        impl State {
            /// The number of states.
            pub const COUNT: usize = #count;
            #initial_doc
            pub const INITIAL: State = State(#initial);

            /// State number `index`, if `index < State::COUNT`.
            pub const fn from_index(index: usize) -> Option<State> {
                if index < Self::COUNT {
                    Some(State(index as #ty))
                } else {
                    None
                }
            }

            /// The state's number, below [`State::COUNT`].
            pub const fn index(self) -> usize {
                self.0 as usize
            }

            /// The state's labels, in [`Label::ALL`]'s order.
            pub fn labels(self) -> impl Iterator<Item = Label> {
                Label::ALL.into_iter().filter(move |&label| self.has(label))
            }

            #layout
            #labels
        }

        impl core::fmt::Display for State {
            /// The state's name: `(row, col)` on a grid, the spec's name otherwise.
            fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                core::fmt::Display::fmt(&self.name(), f)
            }
        }

        #state_name
        #label
    }
}

/// `StateName`: what [`State::name`] returns, for both kinds of world.
fn state_name(m: &Model) -> TokenStream {
    let rt = &m.rt;
    let Layout::Explicit { names: written } = m.world().layout() else {
        return quote! {
            /// A cell's name: its row and column (the spec's `[row, col]`), displayed as
            /// `(row, col)`.
            #[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Debug)]
            pub struct StateName(State);

            impl StateName {
                /// The state.
                pub const fn state(self) -> State {
                    self.0
                }

                /// The row (0 is the top row).
                pub const fn row(self) -> usize {
                    self.0.row()
                }

                /// The column.
                pub const fn col(self) -> usize {
                    self.0.col()
                }
            }

            impl core::fmt::Display for StateName {
                fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                    #rt::fmt_cell(self.row(), self.col(), f)
                }
            }

            impl From<StateName> for State {
                fn from(name: StateName) -> State {
                    name.state()
                }
            }
        };
    };
    let names = m
        .state_names
        .as_ref()
        .expect("explicit worlds have state names");
    let count = ulit(names.len());
    let variants = names.iter().zip(written).enumerate().map(|(i, (v, w))| {
        let d = doc(&format!("`{w}` (state {i})."));
        quote!(#d #v)
    });
    let all = names.iter();
    let strs = written.iter();
    let ty = &m.state_ty;
    quote! {
        /// The states by name, as the spec lists them; displayed as the spec writes them.
        #[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Debug)]
        pub enum StateName {
            #(#variants,)*
        }

        impl StateName {
            /// Every state name, in state order.
            pub const ALL: [StateName; #count] = [#(StateName::#all),*];

            /// The state.
            pub const fn state(self) -> State {
                State(self as #ty)
            }

            /// The name as the spec writes it.
            pub const fn as_str(self) -> &'static str {
                [#(#strs),*][self as usize]
            }
        }

        impl core::fmt::Display for StateName {
            fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                f.write_str(self.as_str())
            }
        }

        impl From<StateName> for State {
            fn from(name: StateName) -> State {
                name.state()
            }
        }
    }
}

/// `Label`: the agent propositions (the world's labels).
fn label(m: &Model) -> TokenStream {
    let props = &m.spec.symbols.agent;
    let count = ulit(props.len());
    let variants = m.labels.iter().zip(props).enumerate().map(|(i, (v, p))| {
        let d = doc(&format!("`{p}` (bit {i} of the state's labels)."));
        quote!(#d #v)
    });
    let all = m.labels.iter();
    // A world without labels has an empty `Label`, which `as` cannot cast.
    let (index, name) = if props.is_empty() {
        (quote!(match self {}), quote!(match self {}))
    } else {
        (quote!(self as usize), quote!([#(#props),*][self as usize]))
    };
    quote! {
        /// A label of the world's states: one of the spec's agent propositions, in the
        /// spec's order. [`State::has`] and [`State::labels`] query a state's.
        #[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Debug)]
        pub enum Label {
            #(#variants,)*
        }

        impl Label {
            /// The number of labels.
            pub const COUNT: usize = #count;
            /// Every label, in the spec's order.
            pub const ALL: [Label; #count] = [#(Label::#all),*];

            /// The label's number, below [`Label::COUNT`].
            pub const fn index(self) -> usize {
                #index
            }

            /// The proposition's name as the spec writes it.
            pub const fn name(self) -> &'static str {
                #name
            }
        }

        impl core::fmt::Display for Label {
            fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                f.write_str(self.name())
            }
        }
    }
}

/// `Action`.
pub(super) fn action(m: &Model) -> TokenStream {
    let world = m.world();
    let count = ulit(world.num_actions());
    let variants = m
        .actions
        .iter()
        .zip(world.actions())
        .enumerate()
        .map(|(i, (v, a))| {
            let text = if i == 0 {
                format!("`{a}`: the null action, available in every state (the default).")
            } else {
                format!("`{a}`.")
            };
            let d = doc(&text);
            let default = (i == 0).then(|| quote!(#[default]));
            let i = lit(i as u64);
            quote!(#d #default #v = #i)
        });
    let all = m.actions.iter();
    let from = m.actions.iter().enumerate().map(|(i, v)| {
        let i = ulit(i);
        quote!(#i => Some(Action::#v))
    });
    let names = world.actions().iter();
    quote! {
        /// An action of the world. `tau` says where each leads.
        #[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Debug, Default)]
        #[repr(u8)]
        pub enum Action {
            #(#variants,)*
        }

        impl Action {
            /// The number of actions, `stay` included.
            pub const COUNT: usize = #count;
            /// Every action, in index order.
            pub const ALL: [Action; #count] = [#(Action::#all),*];

            /// Action number `index`, if `index < Action::COUNT`.
            pub const fn from_index(index: usize) -> Option<Action> {
                match index {
                    #(#from,)*
                    _ => None,
                }
            }

            /// The action's number, below [`Action::COUNT`].
            pub const fn index(self) -> usize {
                self as usize
            }

            /// The action's name as the spec writes it.
            pub const fn name(self) -> &'static str {
                [#(#names),*][self as usize]
            }
        }
    }
}

/// `tau`.
pub(super) fn tau(m: &Model) -> TokenStream {
    let text = match m.world().layout() {
        Layout::Grid { .. } => {
            "The world's transition function: where `action` leads from `state`.\n\n\
             A move off the map or into a cell that may not be entered that way leaves the \
             agent where it is."
        }
        Layout::Explicit { .. } => {
            "The world's transition function: where `action` leads from `state`.\n\n\
             An action that `state` has no transition for leaves the agent where it is (the \
             tree never chooses one)."
        }
    };
    let d = doc(text);
    let ty = &m.state_ty;
    let body = match &m.grid_steps {
        Some(steps) => {
            let n = ulit(steps.len());
            let steps = steps.iter().map(|&d| {
                let v = Literal::i64_unsuffixed(d.abs());
                if d < 0 {
                    quote!(-#v)
                } else {
                    quote!(#v)
                }
            });
            quote! {
                // The step of each action in state indices.
                const STEP: [isize; #n] = [#(#steps),*];
                let (i, a) = (state.index(), action.index());
                if MOVES[i] >> a & 1 == 0 {
                    return state;
                }
                State(i.wrapping_add_signed(STEP[a]) as #ty)
            }
        }
        None => {
            let width = ulit(m.state_width());
            let actions = ulit(m.world().num_actions());
            quote! {
                State(table_entry(NEXT, state.index() * #actions + action.index(), #width) as #ty)
            }
        }
    };
    quote! {
        #d
        #[inline]
        pub fn tau(state: State, action: Action) -> State {
            #body
        }
    }
}

/// `Env`.
pub(super) fn env(m: &Model) -> TokenStream {
    let names = &m.spec.symbols.env;
    let ty = &m.env_ty;
    let n = names.len();
    let fields = m
        .env_fields
        .iter()
        .zip(names)
        .enumerate()
        .map(|(i, (f, name))| {
            let d = doc(&format!("`{name}`: bit {i} of [`Env::bits`]."));
            quote!(#d pub #f: bool)
        });
    let from = m.env_fields.iter().enumerate().map(|(i, f)| {
        let mask = lit(1u64 << i);
        quote!(#f: bits & #mask != 0)
    });
    let to: Vec<TokenStream> = m
        .env_fields
        .iter()
        .enumerate()
        .map(|(i, f)| {
            if i == 0 {
                quote!(self.#f as #ty)
            } else {
                let i = lit(i as u64);
                quote!((self.#f as #ty) << #i)
            }
        })
        .collect();
    let bits_body = if to.is_empty() {
        quote!(0)
    } else {
        quote!(#(#to)|*)
    };
    let bits_param = if n == 0 {
        format_ident!("_bits")
    } else {
        format_ident!("bits")
    };
    let count = (n <= 16).then(|| {
        let c = ulit(1usize << n);
        quote! {
            /// The number of valuations: `Env::from_bits(b)` for `b` in `0..COUNT` are all
            /// of them.
            pub const COUNT: usize = #c;
        }
    });
    let bits = lit(n as u64);
    let nlen = ulit(n);
    let list = if names.is_empty() {
        "The spec declares none.".to_string()
    } else {
        format!(
            "Bit `i` of [`Env::bits`] is the `i`-th, in the spec's order: {}.",
            names
                .iter()
                .map(|n| format!("`{n}`"))
                .collect::<Vec<_>>()
                .join(", ")
        )
    };
    let d = doc(&format!(
        "What the agent observes of the environment at a tick: one `bool` per environment \
         proposition.\n\n{list}"
    ));
    quote! {
        #d
        #[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Debug, Default)]
        pub struct Env {
            #(#fields,)*
        }

        impl Env {
            /// The number of environment propositions.
            pub const BITS: u32 = #bits;
            /// The environment propositions' names as the spec writes them, in bit order:
            /// `NAMES[i]` is bit `i` of [`Env::bits`].
            pub const NAMES: [&'static str; #nlen] = [#(#names),*];
            #count

            /// The valuation whose proposition `i` is bit `i` of `bits` (higher bits are
            /// ignored).
            pub const fn from_bits(#bits_param: #ty) -> Env {
                Env { #(#from,)* }
            }

            /// The valuation as bits: proposition `i` is bit `i`.
            pub const fn bits(self) -> #ty {
                #bits_body
            }
        }
    }
}
