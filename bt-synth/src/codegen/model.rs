//! What the generator needs to know before it writes a token: the validated tree, the
//! integer widths, and every generated name, chosen once so that all parts agree.

use proc_macro2::{Ident, Span, TokenStream};

use super::names::{camel, ident, snake, upper, Namespace};
use super::{tables, Options};
use crate::error::{Error, ErrorKind, Result};
use crate::spec::Spec;
use crate::synth::Synthesis;
use crate::tree::{Action, Condition, Entry, Node, Tree};
use crate::world::{Layout, World};

/// How a move-table entry is packed into one unsigned integer: bits `0..action_bits`
/// hold the action index plus one (0 for an empty slot), the bits above the guard index.
pub(super) struct EntryCode {
    /// The integer type.
    pub ty: Ident,
    /// Bits for the action.
    pub action_bits: u32,
}

impl EntryCode {
    /// The packed value of `entry`.
    pub(super) fn pack(&self, entry: &Entry) -> u64 {
        if entry.action == Entry::NONE {
            0
        } else {
            (u64::from(entry.guard) << self.action_bits) | (u64::from(entry.action) + 1)
        }
    }

    /// The mask of the action bits.
    pub(super) fn mask(&self) -> u64 {
        (1u64 << self.action_bits) - 1
    }
}

/// Everything generation decides up front.
pub(super) struct Model<'a> {
    /// The spec.
    pub spec: &'a Spec,
    /// The synthesis result.
    pub syn: &'a Synthesis,
    /// The options.
    pub opts: &'a Options,
    /// The module's name.
    pub module: Ident,
    /// The runtime crate's path.
    pub rt: TokenStream,
    /// The integer inside `State`.
    pub state_ty: Ident,
    /// The integer of one `LABELS` entry (`None` without agent propositions).
    pub label_ty: Option<Ident>,
    /// The integer of `Env::bits`.
    pub env_ty: Ident,
    /// `is_<prop>` method names, one per agent proposition.
    pub props: Vec<Ident>,
    /// `Label` variants, one per agent proposition.
    pub labels: Vec<Ident>,
    /// `Env` field names, one per environment proposition.
    pub env_fields: Vec<Ident>,
    /// `Action` variants, one per world action (`Stay` first).
    pub actions: Vec<Ident>,
    /// `StateName` variants, for explicit worlds.
    pub state_names: Option<Vec<Ident>>,
    /// Move-table entry packing.
    pub entry: EntryCode,
    /// Static names of the move tables' distinct rows.
    pub tables: Vec<Ident>,
    /// Static names of the move tables' per-state row indices.
    pub table_index: Vec<Ident>,
    /// Bytes of one per-state row index, per move table.
    pub table_index_width: Vec<usize>,
    /// On grids, each action's step in state indices (see [`tables::grid_steps`]).
    pub grid_steps: Option<Vec<i64>>,
    /// Static names of the regions.
    pub regions: Vec<Ident>,
    /// `Tree` fields of the flags.
    pub flags: Vec<Ident>,
    /// `Tree` field of each memory node's slot (`None` for other nodes).
    pub memory: Vec<Option<Ident>>,
    /// Function of each control node (`None` for leaves).
    pub node_fns: Vec<Option<Ident>>,
}

/// The smallest unsigned integer type holding `max`.
pub(super) fn uint_for(max: u64) -> Ident {
    let name = if max <= u64::from(u8::MAX) {
        "u8"
    } else if max <= u64::from(u16::MAX) {
        "u16"
    } else if max <= u64::from(u32::MAX) {
        "u32"
    } else {
        "u64"
    };
    Ident::new(name, Span::call_site())
}

/// Bits needed to write `max`.
fn bits_for(max: u64) -> u32 {
    64 - max.leading_zeros()
}

fn internal(message: String) -> Error {
    Error::new(
        ErrorKind::Codegen,
        format!("internal error: the synthesized tree is malformed: {message}"),
    )
}

impl<'a> Model<'a> {
    /// Validate the inputs and choose every name.
    pub(super) fn new(spec: &'a Spec, syn: &'a Synthesis, opts: &'a Options) -> Result<Model<'a>> {
        let world = &spec.world;
        let tree = &syn.tree;
        if !is_plain_ident(&opts.module) {
            return Err(Error::new(
                ErrorKind::Codegen,
                format!("`{}` is not a valid module name", opts.module),
            )
            .with_help("a module name is a Rust identifier such as `patrol`"));
        }
        validate(world, tree)?;
        let n = world.num_states() as u64;

        let mut methods = Namespace::with_reserved(&[
            "index",
            "from_index",
            "row",
            "col",
            "at",
            "name",
            "labels",
            "has",
        ]);
        let props = spec
            .symbols
            .agent
            .iter()
            .map(|p| ident(&methods.claim(format!("is_{}", snake(p, "p")), "_")))
            .collect();
        let mut label_variants = Namespace::default();
        let labels = spec
            .symbols
            .agent
            .iter()
            .map(|p| ident(&label_variants.claim(camel(p, "Label"), "")))
            .collect();
        let mut fields = Namespace::default();
        let env_fields = spec
            .symbols
            .env
            .iter()
            .map(|p| ident(&fields.claim(snake(p, "q"), "_")))
            .collect();
        let mut variants = Namespace::default();
        let actions = world
            .actions()
            .iter()
            .map(|a| ident(&variants.claim(camel(a, "Action"), "")))
            .collect();
        let state_names = match world.layout() {
            Layout::Explicit { names } => {
                let mut ns = Namespace::default();
                Some(
                    names
                        .iter()
                        .map(|s| ident(&ns.claim(camel(s, "S"), "")))
                        .collect(),
                )
            }
            Layout::Grid { .. } => None,
        };

        let max_guard = tree.guards.len().saturating_sub(1) as u64;
        let action_bits = bits_for(world.num_actions() as u64);
        let entry = EntryCode {
            ty: uint_for((max_guard << action_bits) | ((1 << action_bits) - 1)),
            action_bits,
        };

        let mut statics = Namespace::with_reserved(&["LABELS", "NEXT", "MOVES"]);
        let mut tables = Vec::new();
        let mut table_index = Vec::new();
        for t in &tree.moves {
            let name = statics.claim(upper(&t.name, "TABLE"), "_");
            table_index.push(ident(&statics.claim(format!("{name}_ROW"), "_")));
            tables.push(ident(&name));
        }
        let table_index_width = tree
            .moves
            .iter()
            .map(|t| {
                let rows = tables::distinct_rows(t, |e| entry.pack(e));
                tables::width_for(rows as u64 - 1)
            })
            .collect();
        let regions = tree
            .regions
            .iter()
            .map(|r| ident(&statics.claim(format!("REGION_{}", upper(&r.name, "REGION")), "_")))
            .collect();

        let mut tree_fields = Namespace::default();
        let flags = tree
            .flags
            .iter()
            .map(|f| ident(&tree_fields.claim(snake(&f.name, "flag"), "_")))
            .collect();
        let mut fns = Namespace::with_reserved(&["new", "tick", "tick_traced", "reset", "default"]);
        let mut memory = Vec::new();
        let mut node_fns = Vec::new();
        for (i, node) in tree.nodes.iter().enumerate() {
            let (kind, memo, label) = match node {
                Node::Sequence { memory, label, .. } => ("sequence", *memory, label),
                Node::Fallback { memory, label, .. } => ("fallback", *memory, label),
                _ => {
                    memory.push(None);
                    node_fns.push(None);
                    continue;
                }
            };
            let slug = snake(label, "node");
            memory.push(memo.then(|| ident(&tree_fields.claim(format!("mem_{slug}"), "_"))));
            node_fns.push(Some(ident(
                &fns.claim(format!("{kind}_{i}_{}", shorten(&slug)), "_"),
            )));
        }

        Ok(Model {
            spec,
            syn,
            opts,
            module: Ident::new(&opts.module, Span::call_site()),
            rt: opts.runtime.clone(),
            state_ty: uint_for(n.saturating_sub(1)),
            label_ty: (!spec.symbols.agent.is_empty())
                .then(|| uint_for(bit_max(spec.symbols.agent.len()))),
            env_ty: uint_for(bit_max(spec.symbols.env.len().max(1))),
            props,
            labels,
            env_fields,
            actions,
            state_names,
            entry,
            tables,
            table_index,
            table_index_width,
            grid_steps: tables::grid_steps(world),
            regions,
            flags,
            memory,
            node_fns,
        })
    }

    /// The tree.
    pub(super) fn tree(&self) -> &Tree {
        &self.syn.tree
    }

    /// The world.
    pub(super) fn world(&self) -> &World {
        &self.spec.world
    }

    /// Bytes of one `LABELS` entry.
    pub(super) fn label_width(&self) -> usize {
        tables::width_for(bit_max(self.spec.symbols.agent.len()))
    }

    /// Bytes of one state index in a table.
    pub(super) fn state_width(&self) -> usize {
        tables::width_for(self.world().num_states().saturating_sub(1) as u64)
    }
}

/// The largest value of a `bits`-bit bitset.
fn bit_max(bits: usize) -> u64 {
    if bits >= 64 {
        u64::MAX
    } else {
        (1u64 << bits) - 1
    }
}

/// At most four words of a label, so function names stay readable.
fn shorten(slug: &str) -> String {
    slug.split('_').take(4).collect::<Vec<_>>().join("_")
}

/// A non-keyword ASCII identifier.
fn is_plain_ident(s: &str) -> bool {
    let mut cs = s.chars();
    cs.next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && cs.all(|c| c.is_ascii_alphanumeric() || c == '_')
        && s != "_"
        && ident(s) == s
}

/// The tree must be a tree over valid indices, so that the generated code and the
/// interpreter agree without either having to handle a malformed case.
fn validate(world: &World, tree: &Tree) -> Result<()> {
    crate::tree::Machine::new(tree)
        .check()
        .map_err(|e| internal(e.to_string()))?;
    let n = world.num_states();
    for (i, m) in tree.moves.iter().enumerate() {
        if m.entries.len() != n * m.ranks as usize {
            return Err(internal(format!(
                "move table {i} has {} entries for {n} states of {} slots",
                m.entries.len(),
                m.ranks
            )));
        }
        for e in &m.entries {
            if e.action != Entry::NONE
                && (e.action as usize >= world.num_actions()
                    || e.guard as usize >= tree.guards.len())
            {
                return Err(internal(format!(
                    "move table {i} has an entry out of range"
                )));
            }
        }
    }
    for (i, r) in tree.regions.iter().enumerate() {
        if r.bits.len() * 64 < n {
            return Err(internal(format!("region {i} is shorter than the world")));
        }
    }
    for (i, node) in tree.nodes.iter().enumerate() {
        let ok = match node {
            Node::Condition(Condition::Flag(f))
            | Node::Action(Action::SetFlag(f))
            | Node::Action(Action::ClearFlag(f)) => (*f as usize) < tree.flags.len(),
            Node::Condition(Condition::InRegion(r)) => (*r as usize) < tree.regions.len(),
            Node::Condition(Condition::Guard { mov, rank })
            | Node::Action(Action::Step { mov, rank }) => tree
                .moves
                .get(*mov as usize)
                .is_some_and(|m| *rank < m.ranks),
            _ => true,
        };
        if !ok {
            return Err(internal(format!(
                "leaf {i} refers to a missing flag, region or slot"
            )));
        }
    }
    Ok(())
}
