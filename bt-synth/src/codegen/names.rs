//! Rust identifiers for the spec's names: snake case for methods and fields, camel case
//! for enum variants, upper snake case for statics; keywords and clashes resolved.
//!
//! Spec names are ASCII identifiers (propositions, actions) or free text (explicit state
//! names, node labels), so every function here accepts any string.

use std::collections::BTreeSet;

use proc_macro2::{Ident, Span};

/// Keywords that cannot be raw identifiers; they get a trailing `_` instead.
const NOT_RAW: [&str; 5] = ["self", "Self", "super", "crate", "_"];

/// Strict and reserved keywords (2015 to 2024 editions), which need `r#`.
const KEYWORDS: [&str; 50] = [
    "as", "break", "const", "continue", "crate", "else", "enum", "extern", "false", "fn", "for",
    "if", "impl", "in", "let", "loop", "match", "mod", "move", "mut", "pub", "ref", "return",
    "self", "Self", "static", "struct", "super", "trait", "true", "type", "unsafe", "use", "where",
    "while", "async", "await", "dyn", "abstract", "become", "box", "do", "final", "macro",
    "override", "priv", "typeof", "unsized", "virtual", "yield",
];

/// More reserved words (`try` since 2018, `gen` since 2024).
const RESERVED: [&str; 2] = ["try", "gen"];

/// The words of `name`: runs of ASCII letters and digits, split at non-alphanumerics
/// and at lower-to-upper case changes (`alarmOn` is `alarm`, `On`).
fn words(name: &str) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    let mut cur = String::new();
    let mut prev_lower = false;
    for c in name.chars() {
        if !c.is_ascii_alphanumeric() {
            if c == '*' {
                // The paper's memory flags are `p*`: keep the star as a word.
                if !cur.is_empty() {
                    out.push(std::mem::take(&mut cur));
                }
                out.push("star".to_string());
            } else if !cur.is_empty() {
                out.push(std::mem::take(&mut cur));
            }
            prev_lower = false;
            continue;
        }
        if c.is_ascii_uppercase() && prev_lower && !cur.is_empty() {
            out.push(std::mem::take(&mut cur));
        }
        prev_lower = c.is_ascii_lowercase() || c.is_ascii_digit();
        cur.push(c);
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

/// `name` in snake case (`alarmOn` is `alarm_on`), or `fallback` when it has no letters
/// or digits. Starts with a letter or `_`.
pub(super) fn snake(name: &str, fallback: &str) -> String {
    let w: Vec<String> = words(name).iter().map(|w| w.to_ascii_lowercase()).collect();
    let s = if w.is_empty() {
        fallback.to_string()
    } else {
        w.join("_")
    };
    if s.starts_with(|c: char| c.is_ascii_digit()) {
        format!("{fallback}_{s}")
    } else {
        s
    }
}

/// `name` in camel case (`go_home` is `GoHome`), or `fallback` when it has no letters or
/// digits. Starts with a letter.
pub(super) fn camel(name: &str, fallback: &str) -> String {
    let mut s = String::new();
    for w in words(name) {
        let mut cs = w.chars();
        if let Some(first) = cs.next() {
            s.push(first.to_ascii_uppercase());
            s.push_str(&cs.as_str().to_ascii_lowercase());
        }
    }
    if s.is_empty() {
        return fallback.to_string();
    }
    if s.starts_with(|c: char| c.is_ascii_digit()) {
        format!("{fallback}{s}")
    } else {
        s
    }
}

/// `name` in upper snake case, for statics.
pub(super) fn upper(name: &str, fallback: &str) -> String {
    snake(name, &fallback.to_ascii_lowercase()).to_ascii_uppercase()
}

/// An identifier for `name`, which must already be made of ASCII letters, digits and
/// `_`: raw for keywords, with a trailing `_` for keywords that cannot be raw.
pub(super) fn ident(name: &str) -> Ident {
    if NOT_RAW.contains(&name) {
        Ident::new(&format!("{name}_"), Span::call_site())
    } else if KEYWORDS.contains(&name) || RESERVED.contains(&name) {
        Ident::new_raw(name, Span::call_site())
    } else {
        Ident::new(name, Span::call_site())
    }
}

/// Hands out distinct names within one namespace: a clash gets `_2`, `_3`, ... (or `2`,
/// `3` for camel case), in the order names are asked for, so output is deterministic.
#[derive(Default)]
pub(super) struct Namespace {
    taken: BTreeSet<String>,
}

impl Namespace {
    /// A namespace where `reserved` are already taken.
    pub(super) fn with_reserved(reserved: &[&str]) -> Namespace {
        Namespace {
            taken: reserved.iter().map(|s| s.to_string()).collect(),
        }
    }

    /// `base` if free, else the first free `base{sep}{n}`, n = 2, 3, ...
    pub(super) fn claim(&mut self, base: String, sep: &str) -> String {
        let mut name = base.clone();
        let mut n = 2;
        while self.taken.contains(&name) {
            name = format!("{base}{sep}{n}");
            n += 1;
        }
        self.taken.insert(name.clone());
        name
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cases() {
        assert_eq!(snake("alarmOn", "p"), "alarm_on");
        assert_eq!(snake("A", "p"), "a");
        assert_eq!(snake("A*", "flag"), "a_star");
        assert_eq!(snake("BT4: GF C & GF E", "node"), "bt4_gf_c_gf_e");
        assert_eq!(snake("->", "node"), "node");
        assert_eq!(snake("1st", "s"), "s_1st");
        assert_eq!(camel("go_home", "A"), "GoHome");
        assert_eq!(camel("north", "A"), "North");
        assert_eq!(camel("room 2b", "S"), "Room2b");
        assert_eq!(camel("42", "S"), "S42");
        assert_eq!(upper("Move to C", "TABLE"), "MOVE_TO_C");
    }

    #[test]
    fn keywords() {
        assert_eq!(ident("type").to_string(), "r#type");
        assert_eq!(ident("self").to_string(), "self_");
        assert_eq!(ident("alarm").to_string(), "alarm");
    }

    #[test]
    fn clashes() {
        let mut ns = Namespace::with_reserved(&["new"]);
        assert_eq!(ns.claim("a".into(), "_"), "a");
        assert_eq!(ns.claim("a".into(), "_"), "a_2");
        assert_eq!(ns.claim("new".into(), "_"), "new_2");
    }
}
