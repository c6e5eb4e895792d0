//! The spec file as serde sees it: every value that an error may point at is wrapped in
//! [`Spanned`] to keep its byte range in the file.
//!
//! Values that take one of several shapes (`assumptions`, `start`, legend entries) have
//! hand-written visitors instead of `#[serde(untagged)]`: untagged enums buffer their
//! input and lose the spans. Containers (tables, arrays of tables) are not wrapped in
//! `Spanned`, because TOML gives implicit and dotted tables no span; errors about them
//! point at their first entry instead.

use std::fmt;
use std::marker::PhantomData;

use serde::de::value::MapAccessDeserializer;
use serde::de::{Deserialize, Deserializer, MapAccess, SeqAccess, Visitor};
use toml::Spanned;

/// The whole file.
#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawSpec {
    pub task: Spanned<String>,
    #[serde(default)]
    pub environment: Vec<Spanned<String>>,
    pub assumptions: Option<Spanned<Formulas>>,
    /// Checked by the loader rather than by an enum: serde's message for a mistyped
    /// enum ("wanted string or table") does not say which values are allowed.
    pub mode: Option<Spanned<String>>,
    #[serde(default)]
    pub verify: bool,
    pub world: RawWorld,
}

/// `[world]`: the fields of both kinds, all optional here; the loader checks that each
/// present field belongs to the declared kind (one struct, so serde's unknown-field
/// error stays located and spans survive, which an internally tagged enum would lose).
#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawWorld {
    /// `"grid"` or `"explicit"`, checked by the loader (see `mode`).
    pub kind: Spanned<String>,
    pub propositions: Option<Vec<Spanned<String>>>,
    pub start: Option<Spanned<RawStart>>,
    pub map: Option<Spanned<String>>,
    pub legend: Option<Ordered<Spanned<String>, Spanned<LegendEntry>>>,
    pub states: Option<Vec<Spanned<String>>>,
    pub actions: Option<Vec<Spanned<String>>>,
    pub initial: Option<Spanned<String>>,
    pub transitions: Option<Vec<Spanned<RawTransition>>>,
    pub labels: Option<Ordered<Spanned<String>, Vec<Spanned<String>>>>,
}

/// One transition of an explicit world.
#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawTransition {
    pub from: Spanned<String>,
    pub action: Spanned<String>,
    pub to: Spanned<String>,
}

/// A table's entries in file order (the legend's order fixes the propositions' order).
pub(crate) struct Ordered<K, V>(pub Vec<(K, V)>);

impl<'de, K: Deserialize<'de>, V: Deserialize<'de>> Deserialize<'de> for Ordered<K, V> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct OrderedVisitor<K, V>(PhantomData<(K, V)>);
        impl<'de, K: Deserialize<'de>, V: Deserialize<'de>> Visitor<'de> for OrderedVisitor<K, V> {
            type Value = Ordered<K, V>;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a table")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Self::Value, A::Error> {
                let mut entries = Vec::new();
                while let Some(entry) = map.next_entry()? {
                    entries.push(entry);
                }
                Ok(Ordered(entries))
            }
        }
        d.deserialize_map(OrderedVisitor(PhantomData))
    }
}

/// `assumptions`: one formula string, or a list of them.
pub(crate) enum Formulas {
    One(String),
    Many(Vec<Spanned<String>>),
}

impl Formulas {
    /// Each formula with its span; `span` is the span of the whole value.
    pub(super) fn into_list(self, span: std::ops::Range<usize>) -> Vec<Spanned<String>> {
        match self {
            Formulas::One(s) => vec![Spanned::new(span, s)],
            Formulas::Many(list) => list,
        }
    }
}

impl<'de> Deserialize<'de> for Formulas {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Formulas;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a formula string or a list of formula strings")
            }
            fn visit_str<E: serde::de::Error>(self, s: &str) -> Result<Formulas, E> {
                Ok(Formulas::One(s.to_string()))
            }
            fn visit_string<E: serde::de::Error>(self, s: String) -> Result<Formulas, E> {
                Ok(Formulas::One(s))
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Formulas, A::Error> {
                let mut list = Vec::new();
                while let Some(s) = seq.next_element()? {
                    list.push(s);
                }
                Ok(Formulas::Many(list))
            }
        }
        d.deserialize_any(V)
    }
}

/// `start`: a map character, or `[row, col]`.
pub(crate) enum RawStart {
    Char(String),
    Cell(Vec<i64>),
}

impl<'de> Deserialize<'de> for RawStart {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = RawStart;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a map character such as \"S\", or [row, col]")
            }
            fn visit_str<E: serde::de::Error>(self, s: &str) -> Result<RawStart, E> {
                Ok(RawStart::Char(s.to_string()))
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<RawStart, A::Error> {
                let mut cell = Vec::new();
                while let Some(i) = seq.next_element()? {
                    cell.push(i);
                }
                Ok(RawStart::Cell(cell))
            }
        }
        d.deserialize_any(V)
    }
}

/// A legend entry: a list of labels, or `{ labels = [...], enter = [...] }`.
pub(crate) struct LegendEntry {
    pub labels: Vec<Spanned<String>>,
    /// The moves that may enter such a cell; `None` means any.
    pub enter: Option<Vec<Spanned<String>>>,
}

/// The table form of a legend entry.
#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct LegendTable {
    #[serde(default)]
    labels: Vec<Spanned<String>>,
    enter: Option<Vec<Spanned<String>>>,
}

impl<'de> Deserialize<'de> for LegendEntry {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = LegendEntry;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a list of labels, or a table { labels = [...], enter = [...] }")
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<LegendEntry, A::Error> {
                let mut labels = Vec::new();
                while let Some(l) = seq.next_element()? {
                    labels.push(l);
                }
                Ok(LegendEntry {
                    labels,
                    enter: None,
                })
            }
            fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<LegendEntry, A::Error> {
                let t = LegendTable::deserialize(MapAccessDeserializer::new(map))?;
                Ok(LegendEntry {
                    labels: t.labels,
                    enter: t.enter,
                })
            }
        }
        d.deserialize_any(V)
    }
}
