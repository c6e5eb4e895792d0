//! The JSON documents `bt-synth` prints, schema 1 (`schema/bt-synth-1.schema.json`).
//!
//! Every document carries `"schema": 1`. In a tree, a move table's empty slot is `null`
//! and a state where a table does not apply has value `null`; the IR's in-memory
//! sentinels ([`Entry::NONE`], `u32::MAX`) never appear. Reading accepts schema 1 and
//! the earlier unversioned form (a bare tree with sentinels).

use serde_json::{json, Map, Value};

use crate::tree::{Entry, Tree};

/// The version of the JSON documents' layout.
pub const SCHEMA: u32 = 1;

/// `fields` as a schema-1 document: the same object with `"schema": 1`.
#[must_use]
pub fn document(fields: Value) -> Value {
    let mut obj = match fields {
        Value::Object(obj) => obj,
        other => {
            let mut obj = Map::new();
            obj.insert("value".to_string(), other);
            obj
        }
    };
    obj.insert("schema".to_string(), json!(SCHEMA));
    Value::Object(obj)
}

/// A tree as schema-1 JSON.
pub fn tree_to_json(tree: &Tree) -> Value {
    let mut value = serde_json::to_value(tree).unwrap_or(Value::Null);
    for table in tables(&mut value) {
        if let Some(Value::Array(entries)) = table.get_mut("entries") {
            for e in entries.iter_mut() {
                if e.get("action").and_then(Value::as_u64) == Some(u64::from(Entry::NONE)) {
                    *e = Value::Null;
                }
            }
        }
        if let Some(Value::Array(values)) = table.get_mut("value") {
            for v in values.iter_mut() {
                if v.as_u64() == Some(u64::from(u32::MAX)) {
                    *v = Value::Null;
                }
            }
        }
    }
    value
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

    #[test]
    fn sentinels_become_null_and_back() {
        let path = std::path::PathBuf::from(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../examples/specs/paper-example-1.toml"
        ));
        let spec = Spec::load(&path).unwrap();
        let tree = synthesize(&spec).unwrap().tree;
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
}
