//! The JSON documents `bt-synth` prints, schema 1 (`schema/bt-synth-1.schema.json`).
//!
//! Every document carries `"schema": 1`. In a tree, a move table's empty slot is `null`
//! and a state where a table does not apply has value `null`; the IR's in-memory
//! sentinels ([`Entry::NONE`], `u32::MAX`) never appear. Reading accepts schema 1 and
//! the earlier unversioned form (a bare tree with sentinels).

use serde::ser::{SerializeMap, SerializeSeq};
use serde::{Serialize, Serializer};
use serde_json::{json, Map, Value};

use crate::tree::{Entry, MoveTable, Tree};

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
pub fn tree_to_json(tree: &Tree) -> Value {
    serde_json::to_value(TreeJson(tree)).unwrap_or(Value::Null)
}

/// A tree as schema-1 JSON for `serde`: what [`tree_to_json`] gives, written out as it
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
        m.serialize_entry("moves", &Tables(&t.moves))?;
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

/// The move tables, each with its sorted keys and its sentinels as `null`.
struct Tables<'a>(&'a [MoveTable]);

impl Serialize for Tables<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut seq = s.serialize_seq(Some(self.0.len()))?;
        for table in self.0 {
            seq.serialize_element(&Table(table))?;
        }
        seq.end()
    }
}

struct Table<'a>(&'a MoveTable);

impl Serialize for Table<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let t = self.0;
        let mut m = s.serialize_map(Some(4))?;
        m.serialize_entry("entries", &Slots(&t.entries))?;
        m.serialize_entry("name", &t.name)?;
        m.serialize_entry("ranks", &t.ranks)?;
        m.serialize_entry("value", &Values(&t.value))?;
        m.end()
    }
}

/// A table's slots: an empty one ([`Entry::NONE`]) is `null`.
struct Slots<'a>(&'a [Entry]);

impl Serialize for Slots<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut seq = s.serialize_seq(Some(self.0.len()))?;
        for e in self.0 {
            seq.serialize_element(&(e.action != Entry::NONE).then_some(e))?;
        }
        seq.end()
    }
}

/// A value function: `u32::MAX` (the table does not apply) is `null`.
struct Values<'a>(&'a [u32]);

impl Serialize for Values<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut seq = s.serialize_seq(Some(self.0.len()))?;
        for &v in self.0 {
            seq.serialize_element(&(v != u32::MAX).then_some(v))?;
        }
        seq.end()
    }
}

/// [`document`] with a tree under `"tree"`, for `serde`: the same text as
/// `document(fields)` with [`tree_to_json`] inserted, without building the tree's
/// [`Value`].
pub struct DocumentWithTree<'a> {
    fields: Map<String, Value>,
    tree: TreeJson<'a>,
}

/// `fields` and `tree` as a schema-1 document, for `serde`: the text [`document`] prints
/// with [`tree_to_json`] under `"tree"`, the tree written as it goes ([`TreeJson`]).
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
pub fn tree_from_json(mut value: Value) -> Result<Tree, serde_json::Error> {
    for table in tables(&mut value) {
        if let Some(Value::Array(entries)) = table.get_mut("entries") {
            for e in entries.iter_mut().filter(|e| e.is_null()) {
                *e = json!({ "action": Entry::NONE, "guard": 0 });
            }
        }
        if let Some(Value::Array(values)) = table.get_mut("value") {
            for v in values.iter_mut().filter(|v| v.is_null()) {
                *v = json!(u32::MAX);
            }
        }
    }
    serde_json::from_value(value)
}

/// The move tables of a tree's JSON.
fn tables(tree: &mut Value) -> impl Iterator<Item = &mut Map<String, Value>> {
    tree.get_mut("moves")
        .and_then(Value::as_array_mut)
        .into_iter()
        .flatten()
        .filter_map(Value::as_object_mut)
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
        let value = tree_to_json(&tree);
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
        assert_eq!(tree_from_json(value).unwrap(), tree);
        // The unversioned form still reads.
        assert_eq!(
            tree_from_json(serde_json::to_value(&tree).unwrap()).unwrap(),
            tree
        );
        assert_eq!(document(json!({ "ok": true }))["schema"], 1);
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
        assert_eq!(tree_to_json(&tree), expected);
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
