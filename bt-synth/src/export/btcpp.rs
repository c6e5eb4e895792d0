//! BehaviorTree.CPP v4 XML of a tree, with a sidecar JSON holding what the XML cannot:
//! the world, the per-state move tables, guards and regions that the custom leaves read.
//!
//! # Node mapping
//!
//! BT.CPP keeps a memory node's place in the node object, and a reactive ancestor
//! *halts* it (resetting it to its first child) whenever it stops ticking it; ours keeps
//! the place in a memory slot that nothing but the node itself changes
//! (`bt_runtime::tick_children`). So BT.CPP's `Sequence` / `Fallback` would restart a
//! `→*` that a reactive parent skipped for a tick, where ours resumes. To match tick for
//! tick, every control node becomes BT.CPP's reactive node of the same kind and a memory
//! node keeps its slot on the blackboard (`mem_N`, N its node index): child `i` is
//! skipped while the slot is past it (`_skipIf`), and its `_onSuccess` / `_onFailure`
//! write the slot as [`bt_runtime::Control::step`] and [`bt_runtime::resume_index`]
//! say. Halting cannot touch the blackboard.
//!
//! Flags live on the blackboard too (`flag_N`, set and tested by BT.CPP's own `Script`
//! and `ScriptCondition`); a `RunOnce` script initialises every key on the first tick.
//!
//! The closed loop around BT.CPP (`examples/btcpp/bt_synth_btcpp.py`: the leaves, and
//! the world's move by the sidecar's `next`) is a second writing of
//! [`Machine::step`](crate::tree::Machine::step) on purpose, in Python, where BT.CPP's
//! leaves run; `tests/tests/btcpp.rs` compares the two tick for tick.
//!
//! # Leaves a user implements
//!
//! | ID | kind | what it does |
//! | --- | --- | --- |
//! | `Holds` | condition | the formula (sidecar `leaves.Holds[name].formula`) holds over the current state's labels and the current environment |
//! | `InRegion` | condition | the current state is in the region (`leaves.InRegion[name].region`, states in `regions[i].states`) |
//! | `MoveGuard` | condition | move table `move` has an entry at slot `rank` in the current state, and that entry's guard (`guards[entry.guard]`) holds over the environment |
//! | `MoveStep` | stateful action | performs that entry's world action and returns `RUNNING` (from `onStart` and `onRunning` alike); `FAILURE` if the slot is empty |
//!
//! Each leaf is told apart by its `name`, the key of its parameters in the sidecar's
//! `leaves.ID`, so the XML loads with leaves registered without ports (as the Python
//! bindings do). With [`Options::ports`] the same parameters are also written as input
//! ports, declared in `<TreeNodesModel>`, for C++ leaves that read them with
//! `getInput`.

use std::collections::BTreeMap;
use std::fmt::Write;

use bt_runtime::{resume_index, Control, Status};
use serde::ser::SerializeMap;
use serde::{Serialize, Serializer};
use serde_json::{json, Value};

use super::json::Each;
use crate::error::{Error, ErrorKind, Result};
use crate::ltl::{BoolExpr, Prop, Symbols};
use crate::tree::{Action, Condition, Machine, MoveTable, Node, NodeId, Region, Tree};
use crate::Spec;

/// The version of the sidecar's layout.
pub const SIDECAR_SCHEMA: u32 = 1;

/// How to write the XML.
#[derive(Clone, Debug)]
pub struct Options {
    /// The `<BehaviorTree ID>` and `main_tree_to_execute`.
    pub main_tree: String,
    /// Also write each leaf's parameters as input ports (for C++ leaves that declare
    /// them; leaves registered without ports reject the XML then).
    pub ports: bool,
}

/// The XML and its sidecar.
#[derive(Clone, Debug)]
pub struct Btcpp<'a> {
    /// `<root BTCPP_format="4">` with the tree and the `<TreeNodesModel>`.
    pub xml: String,
    /// The world, tables and leaf parameters the leaves read.
    pub sidecar: Sidecar<'a>,
}

/// The sidecar JSON, for `serde`: written out as it goes
/// (`serde_json::to_writer(w, &btcpp.sidecar)`), or as a [`Value`] with
/// [`Sidecar::to_value`]. It has a row per world state in the world's tables and in
/// every move table; built as a [`Value`] first, a 1000 x 1000 map's 440 MB took
/// 2.4 GB.
///
/// Keys come in the order a [`Value`] object keeps them (sorted), so that both forms
/// print the same text.
#[derive(Clone)]
pub struct Sidecar<'a> {
    spec: &'a Spec,
    tree: &'a Tree,
    main_tree: String,
    leaves: BTreeMap<&'static str, BTreeMap<String, Value>>,
    memory: Vec<NodeId>,
}

impl std::fmt::Debug for Sidecar<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        // The world's tables are what the sidecar writes: not printed here.
        f.debug_struct("Sidecar")
            .field("main_tree", &self.main_tree)
            .field("states", &self.spec.world.num_states())
            .field("leaves", &self.leaves)
            .field("memory", &self.memory)
            .finish_non_exhaustive()
    }
}

impl Sidecar<'_> {
    /// The sidecar as a [`Value`].
    #[must_use]
    pub fn to_value(&self) -> Value {
        serde_json::to_value(self).unwrap_or(Value::Null)
    }
}

/// The tree's ID: the spec file's stem, in the characters an XML ID and Groot2 accept.
#[must_use]
pub fn tree_id(spec: &Spec) -> String {
    let name = &spec.source.name;
    let stem = name.rsplit('/').next().unwrap_or(name);
    let stem = stem.strip_suffix(".toml").unwrap_or(stem);
    let id: String = stem
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '_' || c == '-' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if id.is_empty() {
        "MainTree".to_string()
    } else {
        id
    }
}

/// The BT.CPP node that runs our control node `control` (its memory, if any, is put on
/// the blackboard, see the module docs).
pub(crate) fn control_id(control: Control) -> &'static str {
    match control {
        Control::Sequence => "ReactiveSequence",
        Control::Fallback => "ReactiveFallback",
    }
}

/// What a control node with no children returns, as a BT.CPP leaf.
fn empty_id(control: Control) -> &'static str {
    match control.exhausted() {
        Status::Success => "AlwaysSuccess",
        _ => "AlwaysFailure",
    }
}

/// The memory slot after child `i` of `len` returned `status` (`Success` or
/// `Failure`): the next child when the node moves on, 0 when it is exhausted or stops.
fn slot_after(control: Control, i: usize, len: usize, status: Status) -> usize {
    match control.step(status) {
        None if i + 1 < len => i + 1,
        None => 0,
        Some(stop) => usize::from(resume_index(i as u16, stop)),
    }
}

/// The leaves' IDs, kinds and descriptions, for `<TreeNodesModel>` and the docs.
const LEAVES: [(&str, &str, &str); 4] = [
    (
        "Holds",
        "Condition",
        "the formula holds over the current state's labels and the environment",
    ),
    (
        "InRegion",
        "Condition",
        "the current state is in the region",
    ),
    (
        "MoveGuard",
        "Condition",
        "the move table has an entry at this slot in the current state and its guard holds",
    ),
    (
        "MoveStep",
        "Action",
        "perform the entry's world action: RUNNING (FAILURE if the slot is empty)",
    ),
];

/// The BehaviorTree.CPP v4 XML of `tree` in `spec`'s world, and its sidecar.
pub fn export<'a>(spec: &'a Spec, tree: &'a Tree, options: &Options) -> Result<Btcpp<'a>> {
    Machine::new(tree).check().map_err(|e| {
        Error::new(
            ErrorKind::Tree,
            format!("cannot export a malformed tree: {e}"),
        )
    })?;
    let mut w = Writer {
        spec,
        tree,
        ports: options.ports,
        xml: String::new(),
        leaves: BTreeMap::new(),
    };
    let memory = memory_nodes(tree);
    let mut init: Vec<String> = (0..tree.flags.len())
        .map(|i| format!("flag_{i}:=false"))
        .collect();
    init.extend(memory.iter().map(|n| format!("mem_{n}:=0")));
    let mut body = String::new();
    w.node(
        tree.root,
        "",
        if init.is_empty() { 2 } else { 3 },
        &mut body,
    )?;

    let main = attr(&options.main_tree);
    let x = &mut w.xml;
    let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        x,
        r#"<root BTCPP_format="4" main_tree_to_execute="{main}">"#
    );
    let _ = writeln!(x, r#"  <BehaviorTree ID="{main}">"#);
    if init.is_empty() {
        x.push_str(&body);
    } else {
        // The blackboard keys exist before anything reads them; RunOnce is SKIPPED
        // afterwards, which a reactive sequence steps over.
        let _ = writeln!(x, r#"    <ReactiveSequence name="bt-synth memory">"#);
        let _ = writeln!(
            x,
            r#"      <RunOnce><Script name="initialise" code="{}"/></RunOnce>"#,
            attr(&init.join("; "))
        );
        x.push_str(&body);
        let _ = writeln!(x, "    </ReactiveSequence>");
    }
    let _ = writeln!(x, "  </BehaviorTree>");
    let _ = writeln!(x, "  <TreeNodesModel>");
    for (id, kind, doc) in LEAVES {
        if !w.leaves.contains_key(id) {
            continue;
        }
        let _ = writeln!(x, r#"    <{kind} ID="{id}">"#);
        if options.ports {
            for (port, port_doc) in ports_of(id) {
                let _ = writeln!(
                    x,
                    r#"      <input_port name="{port}" type="std::string">{}</input_port>"#,
                    text(port_doc)
                );
            }
        }
        let _ = writeln!(x, "      <description>{}</description>", text(doc));
        let _ = writeln!(x, "    </{kind}>");
    }
    let _ = writeln!(x, "  </TreeNodesModel>");
    let _ = writeln!(x, "</root>");

    Ok(Btcpp {
        xml: w.xml,
        sidecar: Sidecar {
            spec,
            tree,
            main_tree: options.main_tree.clone(),
            leaves: w.leaves,
            memory,
        },
    })
}

/// The input ports of leaf `id` in the ports variant.
fn ports_of(id: &str) -> &'static [(&'static str, &'static str)] {
    match id {
        "Holds" => &[("formula", "the formula, in bt-synth's syntax")],
        "InRegion" => &[("region", "index into the sidecar's regions")],
        _ => &[
            ("move", "index into the sidecar's moves"),
            ("rank", "the slot"),
        ],
    }
}

struct Writer<'a> {
    spec: &'a Spec,
    tree: &'a Tree,
    ports: bool,
    xml: String,
    /// Leaf ID -> name -> parameters; a name is the key a leaf finds its parameters by.
    leaves: BTreeMap<&'static str, BTreeMap<String, Value>>,
}

/// The memory nodes with children reachable from the root: the ones with a slot.
fn memory_nodes(tree: &Tree) -> Vec<NodeId> {
    let mut out = Vec::new();
    let mut stack = vec![tree.root];
    while let Some(id) = stack.pop() {
        if let Node::Sequence {
            children, memory, ..
        }
        | Node::Fallback {
            children, memory, ..
        } = &tree.nodes[usize::from(id)]
        {
            if *memory && !children.is_empty() {
                out.push(id);
            }
            stack.extend(children.iter().rev());
        }
    }
    out.sort_unstable();
    out
}

impl Writer<'_> {
    /// Writes node `id` with the extra attributes `extra` (set by a memory parent).
    fn node(&mut self, id: NodeId, extra: &str, depth: usize, out: &mut String) -> Result<()> {
        let pad = "  ".repeat(depth);
        let node = &self.tree.nodes[usize::from(id)];
        let symbols = &self.spec.symbols;
        match node {
            Node::Sequence {
                children,
                memory,
                label,
            }
            | Node::Fallback {
                children,
                memory,
                label,
            } => {
                let control = match node {
                    Node::Sequence { .. } => Control::Sequence,
                    _ => Control::Fallback,
                };
                let name = attr(&format!(
                    "{label}{}",
                    if *memory { " [memory]" } else { "" }
                ));
                if children.is_empty() {
                    let _ = writeln!(out, r#"{pad}<{} name="{name}"{extra}/>"#, empty_id(control));
                    return Ok(());
                }
                let _ = writeln!(
                    out,
                    r#"{pad}<{} name="{name}"{extra}>"#,
                    control_id(control)
                );
                for (i, &c) in children.iter().enumerate() {
                    let child_extra = if *memory {
                        let key = format!("mem_{id}");
                        let len = children.len();
                        // Children before the slot are skipped; the last never is.
                        let skip = if i + 1 < len {
                            format!(r#" _skipIf="{key} &gt; {i}""#)
                        } else {
                            String::new()
                        };
                        format!(
                            r#"{skip} _onSuccess="{key}:={}" _onFailure="{key}:={}""#,
                            slot_after(control, i, len, Status::Success),
                            slot_after(control, i, len, Status::Failure),
                        )
                    } else {
                        String::new()
                    };
                    self.node(c, &child_extra, depth + 1, out)?;
                }
                let _ = writeln!(out, "{pad}</{}>", control_id(control));
            }
            Node::Condition(Condition::Flag(f)) => {
                let flag = self.flag(*f)?;
                let _ = writeln!(
                    out,
                    r#"{pad}<ScriptCondition name="{}" code="flag_{f}"{extra}/>"#,
                    attr(flag)
                );
            }
            Node::Action(Action::SetFlag(f) | Action::ClearFlag(f)) => {
                let flag = self.flag(*f)?;
                let (verb, value) = match node {
                    Node::Action(Action::SetFlag(_)) => ("set", "true"),
                    _ => ("clear", "false"),
                };
                let _ = writeln!(
                    out,
                    r#"{pad}<Script name="{verb} {}" code="flag_{f}:={value}"{extra}/>"#,
                    attr(flag)
                );
            }
            Node::Condition(Condition::Formula(f)) => {
                let text = f.display(symbols);
                let params = json!({ "formula": expr_json(f, symbols), "text": text });
                let ports = [("formula", text.clone())];
                self.leaf("Holds", text, params, &ports, id, extra, &pad, out);
            }
            Node::Condition(Condition::InRegion(r)) => {
                let region = self.tree.regions.get(usize::from(*r)).ok_or_else(|| {
                    Error::new(ErrorKind::Tree, format!("node {id}: no region {r}"))
                })?;
                let name = format!("in {}", region.name);
                let ports = [("region", r.to_string())];
                self.leaf(
                    "InRegion",
                    name,
                    json!({ "region": r }),
                    &ports,
                    id,
                    extra,
                    &pad,
                    out,
                );
            }
            Node::Condition(Condition::Guard { mov, rank })
            | Node::Action(Action::Step { mov, rank }) => {
                let table = self.tree.moves.get(usize::from(*mov)).ok_or_else(|| {
                    Error::new(ErrorKind::Tree, format!("node {id}: no move table {mov}"))
                })?;
                let kind = match node {
                    Node::Condition(_) => "MoveGuard",
                    _ => "MoveStep",
                };
                let name = format!("{} #{rank}", table.name);
                let params = json!({ "move": mov, "rank": rank });
                let ports = [("move", mov.to_string()), ("rank", rank.to_string())];
                self.leaf(kind, name, params, &ports, id, extra, &pad, out);
            }
        }
        Ok(())
    }

    fn flag(&self, f: u16) -> Result<&str> {
        self.tree
            .flags
            .get(usize::from(f))
            .map(|f| f.name.as_str())
            .ok_or_else(|| Error::new(ErrorKind::Tree, format!("no flag {f}")))
    }

    /// Writes a custom leaf, naming it `name` (made unique among leaves of the same ID
    /// with other parameters) and recording its parameters under that name.
    #[allow(clippy::too_many_arguments)]
    fn leaf(
        &mut self,
        kind: &'static str,
        name: String,
        params: Value,
        ports: &[(&str, String)],
        id: NodeId,
        extra: &str,
        pad: &str,
        out: &mut String,
    ) {
        let names = self.leaves.entry(kind).or_default();
        let name = match names.get(&name) {
            Some(p) if *p != params => format!("{name} (node {id})"),
            _ => name,
        };
        names.insert(name.clone(), params);
        let mut port_attrs = String::new();
        if self.ports {
            for (port, value) in ports {
                let _ = write!(port_attrs, r#" {port}="{}""#, attr(value));
            }
        }
        let _ = writeln!(
            out,
            r#"{pad}<{kind} name="{}"{port_attrs}{extra}/>"#,
            attr(&name)
        );
    }
}

/// A Boolean formula as JSON: `true`, `false`, `{"label": name}` (a world label),
/// `{"env": name}`, `{"not": e}`, `{"and" | "or" | "implies" | "iff": [a, b]}`.
pub(crate) fn expr_json(e: &BoolExpr, symbols: &Symbols) -> Value {
    let pair = |op: &str, a: &BoolExpr, b: &BoolExpr| json!({ op: [expr_json(a, symbols), expr_json(b, symbols)] });
    match e {
        BoolExpr::Const(v) => json!(v),
        BoolExpr::Prop(p @ Prop::Agent(_)) => json!({ "label": symbols.name(*p) }),
        BoolExpr::Prop(p @ Prop::Env(_)) => json!({ "env": symbols.name(*p) }),
        BoolExpr::Not(a) => json!({ "not": expr_json(a, symbols) }),
        BoolExpr::And(a, b) => pair("and", a, b),
        BoolExpr::Or(a, b) => pair("or", a, b),
        BoolExpr::Implies(a, b) => pair("implies", a, b),
        BoolExpr::Iff(a, b) => pair("iff", a, b),
    }
}

impl Serialize for Sidecar<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        let (spec, tree) = (self.spec, self.tree);
        let symbols = &spec.symbols;
        let guards: Vec<Value> = tree.guards.iter().map(|g| expr_json(g, symbols)).collect();
        let flags: Vec<Value> = tree
            .flags
            .iter()
            .enumerate()
            .map(|(i, f)| json!({ "name": f.name, "doc": f.doc, "key": format!("flag_{i}") }))
            .collect();
        let memory: Vec<String> = self.memory.iter().map(|n| format!("mem_{n}")).collect();
        let mut m = s.serialize_map(Some(10))?;
        m.serialize_entry("environment", &symbols.env)?;
        m.serialize_entry("flags", &flags)?;
        m.serialize_entry("guards", &guards)?;
        m.serialize_entry("leaves", &self.leaves)?;
        m.serialize_entry("main_tree", &self.main_tree)?;
        m.serialize_entry("memory_keys", &memory)?;
        m.serialize_entry(
            "moves",
            &Each(tree.moves.len(), |i| Moves(spec, &tree.moves[i])),
        )?;
        m.serialize_entry(
            "regions",
            &Each(tree.regions.len(), |i| Members(spec, &tree.regions[i])),
        )?;
        m.serialize_entry("schema", &SIDECAR_SCHEMA)?;
        m.serialize_entry("world", &WorldJson(spec))?;
        m.end()
    }
}

/// The world as the leaves read it: per state its name, labels and successors.
struct WorldJson<'a>(&'a Spec);

impl Serialize for WorldJson<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        let (world, symbols) = (&self.0.world, &self.0.symbols);
        let n = world.num_states();
        let labels = |i: usize| {
            let bits = world.label(i as u32);
            (0..symbols.agent.len())
                .filter(|b| bits >> b & 1 == 1)
                .map(|b| symbols.agent[b].as_str())
                .collect::<Vec<&str>>()
        };
        let next = |i: usize| Each(world.num_actions(), move |a| world.tau(i as u32, a as u8));
        let mut m = s.serialize_map(Some(5))?;
        m.serialize_entry("actions", world.actions())?;
        m.serialize_entry("initial", &world.initial())?;
        m.serialize_entry("labels", &Each(n, labels))?;
        m.serialize_entry("next", &Each(n, next))?;
        m.serialize_entry("states", &Each(n, |i| world.state_name(i as u32)))?;
        m.end()
    }
}

/// A move table: per state, its slots (`null` where empty).
struct Moves<'a>(&'a Spec, &'a MoveTable);

impl Serialize for Moves<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        let (world, table) = (&self.0.world, self.1);
        let row = |i: usize| {
            Each(usize::from(table.ranks), move |r| {
                table.entry(i as u32, r as u8).map(|e| Slot {
                    action: world.actions().get(usize::from(e.action)),
                    guard: e.guard,
                })
            })
        };
        let mut m = s.serialize_map(Some(3))?;
        m.serialize_entry("name", &table.name)?;
        m.serialize_entry("ranks", &table.ranks)?;
        m.serialize_entry("table", &Each(world.num_states(), row))?;
        m.end()
    }
}

/// A move table's filled slot.
#[derive(Serialize)]
struct Slot<'a> {
    action: Option<&'a String>,
    guard: u16,
}

/// A region: its name, what it is, and its states.
struct Members<'a>(&'a Spec, &'a Region);

impl Serialize for Members<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        let region = self.1;
        let states: Vec<u32> = (0..self.0.world.num_states() as u32)
            .filter(|&s| region.contains(s))
            .collect();
        let mut m = s.serialize_map(Some(3))?;
        m.serialize_entry("doc", &region.doc)?;
        m.serialize_entry("name", &region.name)?;
        m.serialize_entry("states", &states)?;
        m.end()
    }
}

/// `s` escaped for an XML attribute value or text.
fn attr(s: &str) -> String {
    crate::render::xml_escape(s)
}

/// `s` escaped for XML text.
fn text(s: &str) -> String {
    attr(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn memory_slots_follow_the_runtime() {
        // A memory sequence moves on after a success and starts over after a failure.
        assert_eq!(slot_after(Control::Sequence, 0, 3, Status::Success), 1);
        assert_eq!(slot_after(Control::Sequence, 1, 3, Status::Failure), 0);
        assert_eq!(slot_after(Control::Sequence, 2, 3, Status::Success), 0);
        assert_eq!(slot_after(Control::Fallback, 0, 2, Status::Failure), 1);
        assert_eq!(slot_after(Control::Fallback, 1, 2, Status::Failure), 0);
        assert_eq!(slot_after(Control::Fallback, 0, 2, Status::Success), 0);
        assert_eq!(empty_id(Control::Sequence), "AlwaysSuccess");
        assert_eq!(empty_id(Control::Fallback), "AlwaysFailure");
    }
}
