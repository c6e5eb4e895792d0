//! The JSON documents `bt-synth` prints, schema 1 (`schema/bt-synth-1.schema.json`).
//!
//! Every document carries `"schema": 1`. In a tree, a move table's empty slot is `null`
//! and a state where a table does not apply has value `null`; the IR's in-memory
//! sentinels ([`Entry::NONE`], `u32::MAX`) never appear. Reading accepts schema 1 and
//! the earlier unversioned form (a bare tree with sentinels).
//!
//! A tree is written ([`TreeJson`]) and read ([`TreeDocument`]) straight between text and
//! the IR: its move tables have a row per world state, and a [`Value`] of them costs
//! gigabytes on a large map.

use serde::de::{Deserializer as _, IgnoredAny, MapAccess, Visitor};
use serde::ser::{SerializeMap, SerializeSeq};
use serde::{Deserialize, Serialize, Serializer};
use serde_json::{json, Map, Value};

use crate::ltl::BoolExpr;
use crate::tree::{Entry, Flag, MoveTable, Node, NodeId, Region, Tree};

/// The version of the JSON documents' layout.
pub const SCHEMA: u32 = 1;

/// `fields` as a schema-1 document: the same object with `"schema": 1`.
#[must_use]
pub fn document(fields: Value) -> Value {
    Value::Object(document_map(fields))
}

/// [`document`]'s object.
fn document_map(fields: Value) -> Map<String, Value> {
    let mut obj = match fields {
        Value::Object(obj) => obj,
        other => {
            let mut obj = Map::new();
            obj.insert("value".to_string(), other);
            obj
        }
    };
    obj.insert("schema".to_string(), json!(SCHEMA));
    obj
}

/// A tree as schema-1 JSON.
pub fn export(tree: &Tree) -> Value {
    serde_json::to_value(TreeJson(tree)).unwrap_or(Value::Null)
}

/// A tree as schema-1 JSON for `serde`: what [`export`] gives, written out as it
/// goes (`serde_json::to_writer(w, &TreeJson(&tree))`). A large world's move tables
/// hold millions of entries; built as a [`Value`] first, those of a 1000 x 1000 map took
/// 8 GB.
///
/// Keys come in the order a [`Value`] object keeps them (sorted), so that both forms
/// print the same text.
pub struct TreeJson<'a>(pub &'a Tree);

impl Serialize for TreeJson<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let t = self.0;
        let mut m = s.serialize_map(Some(6))?;
        m.serialize_entry("flags", &small::<_, S::Error>(&t.flags)?)?;
        m.serialize_entry("guards", &small::<_, S::Error>(&t.guards)?)?;
        m.serialize_entry("moves", &Each(t.moves.len(), |i| Table(&t.moves[i])))?;
        m.serialize_entry("nodes", &small::<_, S::Error>(&t.nodes)?)?;
        m.serialize_entry("regions", &small::<_, S::Error>(&t.regions)?)?;
        m.serialize_entry("root", &t.root)?;
        m.end()
    }
}

/// A part of the tree small enough to build as a [`Value`] first, which sorts its keys.
fn small<T: Serialize, E: serde::ser::Error>(x: &T) -> Result<Value, E> {
    serde_json::to_value(x).map_err(E::custom)
}

/// A sequence written element by element: `.0` elements, the `i`-th `.1(i)`. The
/// tables with a row per world state are written through it, never collected first.
pub(crate) struct Each<F>(pub usize, pub F);

impl<T: Serialize, F: Fn(usize) -> T> Serialize for Each<F> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut seq = s.serialize_seq(Some(self.0))?;
        for i in 0..self.0 {
            seq.serialize_element(&(self.1)(i))?;
        }
        seq.end()
    }
}

/// A move table with its sorted keys and its sentinels as `null`: an empty slot
/// ([`Entry::NONE`]) and a state where the table does not apply (`u32::MAX`).
struct Table<'a>(&'a MoveTable);

impl Serialize for Table<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let t = self.0;
        let slot = |i: usize| {
            let e = &t.entries[i];
            (e.action != Entry::NONE).then_some(e)
        };
        let value = |i: usize| (t.value[i] != u32::MAX).then_some(t.value[i]);
        let mut m = s.serialize_map(Some(4))?;
        m.serialize_entry("entries", &Each(t.entries.len(), slot))?;
        m.serialize_entry("name", &t.name)?;
        m.serialize_entry("ranks", &t.ranks)?;
        m.serialize_entry("value", &Each(t.value.len(), value))?;
        m.end()
    }
}

/// [`document`] with a tree under `"tree"`, for `serde`: the same text as
/// `document(fields)` with [`export`] inserted, without building the tree's
/// [`Value`].
pub struct DocumentWithTree<'a> {
    fields: Map<String, Value>,
    tree: TreeJson<'a>,
}

/// `fields` and `tree` as a schema-1 document, for `serde`: the text [`document`] prints
/// with [`export`] under `"tree"`, the tree written as it goes ([`TreeJson`]).
#[must_use]
pub fn document_with_tree(fields: Value, tree: &Tree) -> DocumentWithTree<'_> {
    let mut fields = document_map(fields);
    fields.remove("tree");
    DocumentWithTree {
        fields,
        tree: TreeJson(tree),
    }
}

impl Serialize for DocumentWithTree<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(Some(self.fields.len() + 1))?;
        // A `Value` object keeps its keys sorted (serde_json without `preserve_order`,
        // which the test below would catch): the tree goes where that order puts it.
        let mut tree_done = false;
        for (k, v) in &self.fields {
            if !tree_done && k.as_str() > "tree" {
                m.serialize_entry("tree", &self.tree)?;
                tree_done = true;
            }
            m.serialize_entry(k, v)?;
        }
        if !tree_done {
            m.serialize_entry("tree", &self.tree)?;
        }
        m.end()
    }
}

/// A tree from schema-1 JSON (or the unversioned form), not yet validated against a
/// world.
pub fn import(value: Value) -> Result<Tree, serde_json::Error> {
    TreeIn::deserialize(value).map(Tree::from)
}

/// A tree as read from JSON: a move table's slot or value may be `null` (schema 1) or the
/// IR's sentinel (the unversioned form). Read straight from text, a large tree never
/// exists as a [`Value`]. Errors name it as the type it is read into.
#[derive(Deserialize)]
#[serde(expecting = "struct Tree")]
struct TreeIn {
    nodes: Vec<Node>,
    root: NodeId,
    flags: Vec<Flag>,
    moves: Vec<TableIn>,
    regions: Vec<Region>,
    guards: Vec<BoolExpr>,
}

#[derive(Deserialize)]
#[serde(expecting = "struct MoveTable")]
struct TableIn {
    name: String,
    ranks: u8,
    entries: Vec<Option<Entry>>,
    value: Vec<Option<u32>>,
}

impl From<TreeIn> for Tree {
    fn from(t: TreeIn) -> Tree {
        let moves = t
            .moves
            .into_iter()
            .map(|m| MoveTable {
                name: m.name,
                ranks: m.ranks,
                entries: m
                    .entries
                    .into_iter()
                    .map(|e| e.unwrap_or(Entry::EMPTY))
                    .collect(),
                value: m.value.into_iter().map(|v| v.unwrap_or(u32::MAX)).collect(),
            })
            .collect();
        Tree {
            nodes: t.nodes,
            root: t.root,
            flags: t.flags,
            moves,
            regions: t.regions,
            guards: t.guards,
        }
    }
}

/// What `bt-synth check --tree` reads: the output of `synth --format json` (its `tree`,
/// and its `derived_assumptions` as they stand), or a bare tree. Read from text without
/// building a [`Value`] of the tree.
#[derive(Default)]
pub struct TreeDocument {
    /// The document's `schema`, if it names one. When it is not [`SCHEMA`], nothing after
    /// it is read (`tree` is `None`): the caller reports the schema.
    pub schema: Option<Value>,
    /// The tree, not yet validated against a world.
    pub tree: Option<Tree>,
    /// The document's `derived_assumptions`, unread.
    pub derived: Option<Value>,
}

impl TreeDocument {
    /// The document in `text`.
    pub fn parse(text: &str) -> Result<TreeDocument, serde_json::Error> {
        let mut de = serde_json::Deserializer::from_str(text);
        let doc = de.deserialize_map(DocumentVisitor)?;
        de.end()?;
        Ok(doc)
    }
}

/// A bare tree's fields, as they come.
#[derive(Default)]
struct Bare {
    nodes: Option<Vec<Node>>,
    root: Option<NodeId>,
    flags: Option<Vec<Flag>>,
    moves: Option<Vec<TableIn>>,
    regions: Option<Vec<Region>>,
    guards: Option<Vec<BoolExpr>>,
}

impl Bare {
    fn tree<E: serde::de::Error>(self) -> Result<Tree, E> {
        let need = |field: &'static str| E::missing_field(field);
        Ok(Tree::from(TreeIn {
            nodes: self.nodes.ok_or_else(|| need("nodes"))?,
            root: self.root.ok_or_else(|| need("root"))?,
            flags: self.flags.ok_or_else(|| need("flags"))?,
            moves: self.moves.ok_or_else(|| need("moves"))?,
            regions: self.regions.ok_or_else(|| need("regions"))?,
            guards: self.guards.ok_or_else(|| need("guards"))?,
        }))
    }
}

struct DocumentVisitor;

impl<'de> Visitor<'de> for DocumentVisitor {
    type Value = TreeDocument;

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("a tree, or an object with a `tree`")
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<TreeDocument, A::Error> {
        let mut doc = TreeDocument::default();
        let mut bare = Bare::default();
        while let Some(key) = map.next_key::<String>()? {
            match key.as_str() {
                "schema" => {
                    let v: Value = map.next_value()?;
                    let known = v.as_u64() == Some(u64::from(SCHEMA));
                    doc.schema = Some(v);
                    if !known {
                        while map.next_entry::<IgnoredAny, IgnoredAny>()?.is_some() {}
                        return Ok(doc);
                    }
                }
                "tree" => doc.tree = Some(map.next_value::<TreeIn>()?.into()),
                "derived_assumptions" => doc.derived = Some(map.next_value()?),
                "nodes" => bare.nodes = Some(map.next_value()?),
                "root" => bare.root = Some(map.next_value()?),
                "flags" => bare.flags = Some(map.next_value()?),
                "moves" => bare.moves = Some(map.next_value()?),
                "regions" => bare.regions = Some(map.next_value()?),
                "guards" => bare.guards = Some(map.next_value()?),
                _ => {
                    map.next_value::<IgnoredAny>()?;
                }
            }
        }
        if doc.tree.is_none() {
            doc.tree = Some(bare.tree()?);
        }
        Ok(doc)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::synth::synthesize;
    use crate::Spec;

    fn example_tree(name: &str) -> Tree {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../examples/specs");
        let spec = Spec::load(&std::path::Path::new(dir).join(format!("{name}.toml"))).unwrap();
        synthesize(&spec).unwrap().tree
    }

    #[test]
    fn sentinels_become_null_and_back() {
        let tree = example_tree("paper-example-1");
        let value = export(&tree);
        for m in value["moves"].as_array().unwrap() {
            for e in m["entries"].as_array().unwrap() {
                assert!(e.is_null() || e["action"].as_u64() < Some(255), "{e}");
            }
            for v in m["value"].as_array().unwrap() {
                assert!(v.is_null() || v.as_u64() < Some(u64::from(u32::MAX)), "{v}");
            }
        }
        let m = &value["moves"][0];
        assert!(m["entries"].as_array().unwrap().iter().any(Value::is_null));
        assert!(m["value"].as_array().unwrap().iter().any(Value::is_null));
        assert_eq!(import(value).unwrap(), tree);
        // The unversioned form still reads.
        assert_eq!(import(serde_json::to_value(&tree).unwrap()).unwrap(), tree);
        assert_eq!(document(json!({ "ok": true }))["schema"], 1);
    }

    /// `check --tree` reads the document `synth --format json` prints, a bare tree in
    /// schema 1 and in the unversioned form, stops at an unknown schema, and names a
    /// missing field.
    #[test]
    fn documents_read_without_a_value() {
        let tree = example_tree("paper-example-1");
        let fields = json!({ "ok": true, "derived_assumptions": [{ "formula": "GF e" }] });
        let doc = TreeDocument::parse(&pretty(&document_with_tree(fields, &tree))).unwrap();
        assert_eq!(doc.tree.as_ref(), Some(&tree));
        assert_eq!(doc.schema, Some(json!(1)));
        assert_eq!(doc.derived, Some(json!([{ "formula": "GF e" }])));
        let bare = TreeDocument::parse(&pretty(&TreeJson(&tree))).unwrap();
        assert_eq!(bare.tree.as_ref(), Some(&tree));
        assert_eq!(bare.schema, None);
        let unversioned = TreeDocument::parse(&serde_json::to_string(&tree).unwrap()).unwrap();
        assert_eq!(unversioned.tree, Some(tree));
        let later = TreeDocument::parse(r#"{"schema": 2, "tree": {"nodes": 7}}"#).unwrap();
        assert!(later.tree.is_none());
        assert_eq!(later.schema, Some(json!(2)));
        let e = TreeDocument::parse(r#"{"nodes": [], "root": 0}"#)
            .err()
            .unwrap();
        assert!(e.to_string().contains("missing field `flags`"), "{e}");
        assert!(TreeDocument::parse("[1]").is_err());
        // Errors name the tree's types as the user knows them, and where in the text.
        let e = TreeDocument::parse(r#"{"tree": "x"}"#).err().unwrap();
        assert!(
            e.to_string().contains("expected struct Tree at line 1"),
            "{e}"
        );
        assert!(TreeDocument::parse(r#"{"tree": null}"#).is_err());
    }

    fn pretty<T: Serialize>(v: &T) -> String {
        serde_json::to_string_pretty(v).unwrap()
    }

    /// The streamed form prints what the tree's derived `Value` with its sentinels
    /// replaced prints, inside a document too.
    #[test]
    fn streamed_tree_prints_as_its_value() {
        let tree = example_tree("paper-example-2");
        let mut expected = serde_json::to_value(&tree).unwrap();
        for m in expected["moves"].as_array_mut().unwrap() {
            for e in m["entries"].as_array_mut().unwrap() {
                if e["action"] == json!(Entry::NONE) {
                    *e = Value::Null;
                }
            }
            for v in m["value"].as_array_mut().unwrap() {
                if *v == json!(u32::MAX) {
                    *v = Value::Null;
                }
            }
        }
        assert_eq!(export(&tree), expected);
        assert_eq!(pretty(&TreeJson(&tree)), pretty(&expected));
        let fields = json!({ "ok": true, "stats": { "nodes": 1 }, "alternatives": [] });
        let mut whole = fields.clone();
        whole["tree"] = expected;
        assert_eq!(
            pretty(&document_with_tree(fields, &tree)),
            pretty(&document(whole))
        );
    }
}
