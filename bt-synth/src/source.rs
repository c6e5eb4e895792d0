//! A spec's text with its display name, and byte offsets turned into [`Location`]s.

use std::ops::Range;

use crate::error::{Error, ErrorKind, Location};

/// A spec file's text and the name errors show for it.
#[derive(Clone, Debug)]
pub struct Source {
    /// The display name: the path as the user gave it, or a label such as `<inline>`.
    pub name: String,
    /// The whole text.
    pub text: String,
}

impl Source {
    /// A source named `name` holding `text`.
    pub fn new(name: impl Into<String>, text: impl Into<String>) -> Self {
        Source {
            name: name.into(),
            text: text.into(),
        }
    }

    /// The location of the byte range `span` (clamped to the text): line, column and a
    /// snippet of the first line it touches with carets under the span.
    #[must_use]
    pub fn location(&self, span: Range<usize>) -> Location {
        let len = self.text.len();
        let mut start = span.start.min(len);
        while !self.text.is_char_boundary(start) {
            start -= 1;
        }
        let mut end = span.end.clamp(start, len);
        while !self.text.is_char_boundary(end) {
            end += 1;
        }
        let line_start = self.text[..start].rfind('\n').map_or(0, |i| i + 1);
        let line_end = self.text[start..].find('\n').map_or(len, |i| start + i);
        let line = self.text[..start].bytes().filter(|&b| b == b'\n').count() + 1;
        let before = &self.text[line_start..start];
        let column = before.chars().count() + 1;
        let src = self.text[line_start..line_end].trim_end_matches('\r');
        let shown_end = end.min(line_end);
        let carets = self.text[start..shown_end].chars().count().max(1);
        // Long lines (a 10 MB map row) would make the snippet unreadable: cut around the span.
        let (src_shown, pad) = if src.chars().count() > 160 {
            let skip = (column - 1).saturating_sub(40);
            let shown: String = src.chars().skip(skip).take(120).collect();
            let dots = if skip > 0 { "..." } else { "" };
            (format!("{dots}{shown}"), column - 1 - skip + dots.len())
        } else {
            (src.to_string(), before.chars().count())
        };
        let carets = carets.min(120);
        Location {
            file: self.name.clone(),
            line,
            column,
            snippet: format!("{src_shown}\n{}{}", " ".repeat(pad), "^".repeat(carets)),
        }
    }

    /// An error of `kind` at `span`.
    pub fn error(&self, kind: ErrorKind, span: Range<usize>, message: impl Into<String>) -> Error {
        Error::new(kind, message).at(self.location(span))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn location_counts_lines_and_columns_from_one() {
        let src = Source::new("spec.toml", "a = 1\nbad = x\n");
        let loc = src.location(6 + 6..6 + 7);
        assert_eq!((loc.line, loc.column), (2, 7));
        assert_eq!(loc.snippet, "bad = x\n      ^");
    }

    #[test]
    fn location_clamps_out_of_range_spans() {
        let src = Source::new("s", "ab");
        let loc = src.location(10..20);
        assert_eq!((loc.line, loc.column), (1, 3));
    }
}
