//! Proposition names: the identifier rule, the limits of 64 per kind
//! ([`MAX_AGENT_PROPS`], [`MAX_ENV_PROPS`]), and the agent propositions collected from
//! world labels in first-appearance order.

use std::collections::HashMap;
use std::ops::Range;

use toml::Spanned;

use crate::error::{Error, ErrorKind, Result};
use crate::limits::{MAX_AGENT_PROPS, MAX_ENV_PROPS};
use crate::source::Source;
use crate::spec::strings;

/// The file range of a string value's *content* (inside the quotes), so carets sit
/// under the name itself.
pub(super) fn inner(source: &Source, s: &Spanned<String>) -> Range<usize> {
    strings::file_range(&source.text, s.span(), 0..s.get_ref().len())
}

/// An error of `kind` pointing at the content of the string value `s`.
pub(super) fn error_at(
    source: &Source,
    kind: ErrorKind,
    s: &Spanned<String>,
    message: impl Into<String>,
) -> Error {
    source.error(kind, inner(source, s), message)
}

/// Whether `name` can be written in a formula (and in generated code): an ASCII
/// identifier other than the constants `true` and `false`.
pub(super) fn is_proposition_name(name: &str) -> bool {
    let mut chars = name.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
        && name != "true"
        && name != "false"
}

const NAME_HELP: &str = "a name starts with a letter or `_` and continues with letters, \
digits or `_`; `true` and `false` are reserved";

/// Check that `name` is a valid proposition name (`what` says which list it is in).
pub(super) fn check_name(source: &Source, name: &Spanned<String>, what: &str) -> Result<()> {
    if is_proposition_name(name.get_ref()) {
        return Ok(());
    }
    Err(error_at(
        source,
        ErrorKind::Spec,
        name,
        format!("{:?} is not a valid {what} name", name.get_ref()),
    )
    .with_help(NAME_HELP))
}

/// The agent propositions, in the order the world first names them.
#[derive(Default)]
pub(super) struct AgentProps {
    names: Vec<String>,
    index: HashMap<String, u32>,
}

impl AgentProps {
    /// The bit of label `name`, declaring it on first sight.
    pub(super) fn bit(&mut self, source: &Source, name: &Spanned<String>) -> Result<u64> {
        if let Some(&i) = self.index.get(name.get_ref()) {
            return Ok(1 << i);
        }
        check_name(source, name, "label")?;
        if self.names.len() == MAX_AGENT_PROPS {
            return Err(error_at(
                source,
                ErrorKind::Limit,
                name,
                format!(
                    "`{}` would be agent proposition number {}; at most {MAX_AGENT_PROPS} are supported",
                    name.get_ref(),
                    MAX_AGENT_PROPS + 1
                ),
            ));
        }
        let i = self.names.len() as u32;
        self.names.push(name.get_ref().clone());
        self.index.insert(name.get_ref().clone(), i);
        Ok(1 << i)
    }

    /// The union of the bits of `labels`, rejecting a label listed twice in the same list.
    pub(super) fn bits(
        &mut self,
        source: &Source,
        labels: &[Spanned<String>],
        owner: &str,
    ) -> Result<u64> {
        let mut bits = 0;
        for (i, l) in labels.iter().enumerate() {
            if labels[..i].iter().any(|e| e.get_ref() == l.get_ref()) {
                return Err(error_at(
                    source,
                    ErrorKind::Spec,
                    l,
                    format!("label `{}` is listed twice for {owner}", l.get_ref()),
                ));
            }
            bits |= self.bit(source, l)?;
        }
        Ok(bits)
    }

    /// Declare the extra propositions of `propositions = [...]` (names no cell carries).
    pub(super) fn declare(&mut self, source: &Source, list: &[Spanned<String>]) -> Result<()> {
        self.bits(source, list, "`propositions`").map(|_| ())
    }

    /// The names, bit order.
    pub(super) fn into_names(self) -> Vec<String> {
        self.names
    }
}

/// Check the environment propositions against each other and the agent propositions.
pub(super) fn environment(
    source: &Source,
    list: &[Spanned<String>],
    agent: &[String],
) -> Result<Vec<String>> {
    let mut names: Vec<String> = Vec::with_capacity(list.len());
    for name in list {
        check_name(source, name, "environment proposition")?;
        let n = name.get_ref();
        let fail = |kind, message: String| Err(error_at(source, kind, name, message));
        if names.contains(n) {
            return fail(
                ErrorKind::Spec,
                format!("environment proposition `{n}` is declared twice"),
            );
        }
        if agent.contains(n) {
            return fail(
                ErrorKind::Spec,
                format!(
                    "`{n}` is both a world label and an environment proposition; \
                     the agent cannot both control and merely observe it"
                ),
            );
        }
        if names.len() == MAX_ENV_PROPS {
            return fail(
                ErrorKind::Limit,
                format!(
                    "`{n}` would be environment proposition number {}; at most {MAX_ENV_PROPS} are supported",
                    MAX_ENV_PROPS + 1
                ),
            );
        }
        names.push(n.clone());
    }
    Ok(names)
}

#[cfg(test)]
mod tests {
    use super::is_proposition_name;

    #[test]
    fn identifiers_are_names_and_constants_are_not() {
        for ok in ["A", "p1", "_x", "obstacle", "F", "G", "trap_2"] {
            assert!(is_proposition_name(ok), "{ok}");
        }
        for bad in ["", "1p", "a b", "a-b", "true", "false", "é"] {
            assert!(!is_proposition_name(bad), "{bad}");
        }
    }
}
