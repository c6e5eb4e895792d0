//! From byte offsets in a decoded TOML string to byte offsets in the file.
//!
//! The formula parser and the map reader see a string's *value*; errors must point at
//! the file. The two differ by the opening delimiter, escapes (`\t`, `\u00e9`, ...),
//! the first newline TOML drops after `"""` / `'''`, `\r\n` (decoded as `\n`) and, in
//! multi-line basic strings, a line-ending backslash that swallows all whitespace up to
//! the next non-blank character. These functions re-walk the raw literal to undo that.
//! One walk places all of a formula's conjuncts ([`file_ranges`]), so loading stays
//! linear in the file; a span that is not a string literal degrades to plain addition.

use std::ops::Range;

/// The four TOML string kinds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Basic,
    Literal,
    MultiBasic,
    MultiLiteral,
}

impl Kind {
    fn of(raw: &str) -> Option<(Kind, usize)> {
        let kind = if raw.starts_with("\"\"\"") {
            (Kind::MultiBasic, 3)
        } else if raw.starts_with("'''") {
            (Kind::MultiLiteral, 3)
        } else if raw.starts_with('"') {
            (Kind::Basic, 1)
        } else if raw.starts_with('\'') {
            (Kind::Literal, 1)
        } else {
            return None;
        };
        (raw.len() >= 2 * kind.1).then_some(kind)
    }

    fn escapes(self) -> bool {
        matches!(self, Kind::Basic | Kind::MultiBasic)
    }

    fn multi_line(self) -> bool {
        matches!(self, Kind::MultiBasic | Kind::MultiLiteral)
    }
}

/// One piece of the raw content and what it decodes to: `raw` is a byte range in the
/// file, `decoded` the number of bytes it contributes to the value (0 for swallowed
/// whitespace).
#[derive(Clone, Copy, Debug)]
struct Unit {
    raw: (usize, usize),
    decoded: usize,
}

/// The units of the string literal at `span` in `text`, and the file offset where its
/// content ends (the closing delimiter). `None` if `span` is not a string literal.
fn units(text: &str, span: Range<usize>) -> Option<(impl Iterator<Item = Unit> + '_, usize)> {
    let raw = text.get(span.clone())?;
    let (kind, delim) = Kind::of(raw)?;
    let mut pos = span.start + delim;
    let end = span.end - delim;
    let content = text.get(pos..end)?;
    if kind.multi_line() {
        // TOML drops a newline right after the opening delimiter.
        if content.starts_with('\n') {
            pos += 1;
        } else if content.starts_with("\r\n") {
            pos += 2;
        }
    }
    let iter = std::iter::from_fn(move || {
        let rest = text.get(pos..end).filter(|r| !r.is_empty())?;
        let start = pos;
        let mut chars = rest.chars();
        let c = chars.next()?;
        let (len, decoded) = if c == '\r' && rest[1..].starts_with('\n') {
            (2, 1)
        } else if c == '\\' && kind.escapes() {
            escape(&rest[1..], kind)
        } else {
            (c.len_utf8(), c.len_utf8())
        };
        pos = start + len.max(1);
        Some(Unit {
            raw: (start, pos),
            decoded,
        })
    });
    Some((iter, end))
}

/// The raw length (including the backslash) and decoded length of the escape whose text
/// after the backslash is `after`. Malformed escapes cannot occur in a parsed document;
/// they count as one plain byte so the walk still terminates.
fn escape(after: &str, kind: Kind) -> (usize, usize) {
    let hex = |n: usize| {
        after
            .get(1..1 + n)
            .and_then(|h| u32::from_str_radix(h, 16).ok())
            .and_then(char::from_u32)
            .map_or((1, 1), |c| (2 + n, c.len_utf8()))
    };
    match after.as_bytes().first() {
        Some(b'u') => hex(4),
        Some(b'U') => hex(8),
        Some(b' ' | b'\t' | b'\r' | b'\n') if kind == Kind::MultiBasic => {
            // Line-ending backslash: everything up to the next non-blank is dropped.
            let blank = after
                .find(|c: char| !matches!(c, ' ' | '\t' | '\r' | '\n'))
                .unwrap_or(after.len());
            (1 + blank, 0)
        }
        Some(_) => (2, 1),
        None => (1, 1),
    }
}

/// The file offset of byte `offset` of the decoded value of the string literal at
/// `span` (quotes included) in `text`. An offset at or past the value's end maps to the
/// closing delimiter; an offset inside an escape maps to the escape's backslash.
#[cfg(test)]
pub(crate) fn file_offset(text: &str, span: Range<usize>, offset: usize) -> usize {
    file_range(text, span, offset..offset).start
}

/// The file byte range of the decoded byte range `range` of the string literal at `span`
/// in `text`: from the start of the unit holding `range.start` to the end of the unit
/// holding the last byte of `range`.
pub(crate) fn file_range(text: &str, span: Range<usize>, range: Range<usize>) -> Range<usize> {
    let start = range.start;
    file_ranges(text, span.clone(), std::slice::from_ref(&range))
        .pop()
        .unwrap_or(span.start + start..span.start + start)
}

/// [`file_range`] of each of `ranges`, in one walk over the literal when they are sorted
/// and do not overlap (a formula's conjuncts), so that mapping them all is linear.
pub(crate) fn file_ranges(
    text: &str,
    span: Range<usize>,
    ranges: &[Range<usize>],
) -> Vec<Range<usize>> {
    let in_order = ranges.windows(2).all(|w| w[0].end <= w[1].start);
    if !in_order && ranges.len() > 1 {
        return ranges
            .iter()
            .map(|r| file_range(text, span.clone(), r.clone()))
            .collect();
    }
    let Some((units, content_end)) = units(text, span.clone()) else {
        return ranges
            .iter()
            .map(|range| {
                let start = span.start.saturating_add(range.start).min(span.end);
                let end = span.start.saturating_add(range.end).clamp(start, span.end);
                start..end
            })
            .collect();
    };
    let mut units = units.filter(|u| u.decoded > 0).peekable();
    // Decoded bytes before the unit `units.peek()` returns.
    let mut decoded = 0usize;
    let mut out = Vec::with_capacity(ranges.len());
    for range in ranges {
        while let Some(u) = units.next_if(|u| decoded + u.decoded <= range.start) {
            decoded += u.decoded;
        }
        let Some(first) = units.peek() else {
            out.push(content_end..content_end);
            continue;
        };
        let s = first.raw.0;
        if range.end <= range.start {
            out.push(s..s);
            continue;
        }
        // The unit holding the range's last byte ends it; it is not consumed, since the
        // next range may start inside it.
        let mut end = content_end;
        while let Some(u) = units.peek() {
            if range.end <= decoded + u.decoded {
                end = u.raw.1;
                break;
            }
            decoded += u.decoded;
            units.next();
        }
        out.push(s..end.max(s));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Parse `key = <literal>` and return the decoded value and its span.
    fn value(text: &str) -> (String, Range<usize>) {
        #[derive(serde::Deserialize)]
        struct Doc {
            v: toml::Spanned<String>,
        }
        let doc: Doc = toml::from_str(text).unwrap();
        (doc.v.get_ref().clone(), doc.v.span())
    }

    /// Every unescaped character of the value must be found at its mapped file offset,
    /// and every escaped one at a backslash.
    fn check(text: &str) {
        let (decoded, span) = value(text);
        let mut last = 0;
        for (i, c) in decoded.char_indices() {
            let at = file_offset(text, span.clone(), i);
            assert!(at >= last, "offsets go backwards in {text:?}");
            last = at;
            let raw = &text[at..];
            let plain = raw.starts_with(c) || (c == '\n' && raw.starts_with("\r\n"));
            assert!(
                plain || raw.starts_with('\\'),
                "{text:?}: byte {i} ({c:?}) maps to {raw:?}"
            );
        }
        assert_eq!(
            file_offset(text, span.clone(), decoded.len()),
            span.end - delim(text, &span)
        );
    }

    fn delim(text: &str, span: &Range<usize>) -> usize {
        Kind::of(&text[span.clone()]).unwrap().1
    }

    #[test]
    fn basic_strings_with_escapes() {
        check(r#"v = "G !a & F b""#);
        check(r#"v = "a\tb\"c\\d\u00e9e\U0001F600f\ng""#);
        check("v = \"é□◇ x\"");
        let text = r#"v = "\u0041BC""#;
        let (_, span) = value(text);
        assert_eq!(file_offset(text, span.clone(), 1), text.find('B').unwrap());
    }

    #[test]
    fn literal_strings() {
        check(r"v = 'G(a -> \X b)'");
        check("v = ''");
    }

    #[test]
    fn multi_line_basic_strings() {
        check("v = \"\"\"\n#S.#\n#..#\n\"\"\"");
        check("v = \"\"\"\r\n#S.#\r\n#..#\r\n\"\"\"");
        check("v = \"\"\"first \\\n     second \\   \n\n  third\\tx\"\"\"");
        check("v = \"\"\"quote\"\" inside\"\"\"\"\"");
        let text = "v = \"\"\"\nab \\\n   cd\"\"\"";
        let (decoded, span) = value(text);
        assert_eq!(decoded, "ab cd");
        assert_eq!(file_offset(text, span, 3), text.find("cd").unwrap());
    }

    #[test]
    fn multi_line_literal_strings() {
        check("v = '''\n#S.#\n#..#\n'''");
        check("v = '''\r\nx\r\ny\\n'''");
        check("v = '''no first newline'''");
    }

    #[test]
    fn ranges_cover_whole_escapes() {
        let text = r#"v = "a\u00e9b""#;
        let (_, span) = value(text);
        let r = file_range(text, span, 1..3);
        assert_eq!(&text[r], r"\u00e9");
    }

    #[test]
    fn one_walk_places_sorted_ranges_as_single_calls_do() {
        let text = "v = \"a\\u00e9b & c\\td & eee\"";
        let (decoded, span) = value(text);
        let ranges = [0..1, 1..3, 3..4, 4..4, 7..9, 12..decoded.len(), 20..30];
        let batch = file_ranges(text, span.clone(), &ranges);
        let single: Vec<_> = ranges
            .iter()
            .map(|r| {
                let mut one = file_ranges(text, span.clone(), std::slice::from_ref(r));
                one.pop().unwrap()
            })
            .collect();
        assert_eq!(batch, single);
        assert_eq!(&text[batch[1].clone()], "\\u00e9");
        // Out of order: each is placed on its own, with the same result.
        let rev: Vec<_> = ranges.iter().rev().cloned().collect();
        let mut back = file_ranges(text, span, &rev);
        back.reverse();
        assert_eq!(back, batch);
    }

    #[test]
    fn non_strings_degrade_to_addition() {
        assert_eq!(file_offset("v = 12", 4..6, 1), 5);
        assert_eq!(file_offset("v = 12", 4..6, 99), 6);
    }
}
