//! Calling the LTL parser on a formula string of the spec, and moving what it returns
//! (error spans, conjunct spans) from offsets in the string to offsets in the file.

use std::ops::Range;

use toml::Spanned;

use crate::error::Result;
use crate::ltl::{Conjunct, FormulaError};
use crate::source::Source;
use crate::spec::strings;

/// `range` clamped into `text` and widened to character boundaries, so that a parser
/// reporting an odd span still yields a location rather than a panic.
fn clamp(text: &str, range: Range<usize>) -> Range<usize> {
    let mut start = range.start.min(text.len());
    while !text.is_char_boundary(start) {
        start -= 1;
    }
    let mut end = range.end.clamp(start, text.len());
    while !text.is_char_boundary(end) {
        end += 1;
    }
    start..end
}

/// Parse the formula string `formula` with `parse`, returning its conjuncts with spans
/// in the file, or the parser's error located in the file.
pub(super) fn parse<K>(
    source: &Source,
    formula: &Spanned<String>,
    parse: impl FnOnce(&str) -> Result<Vec<Conjunct<K>>, FormulaError>,
) -> Result<Vec<Conjunct<K>>> {
    let text = formula.get_ref();
    let to_file =
        |range: Range<usize>| strings::file_range(&source.text, formula.span(), clamp(text, range));
    match parse(text) {
        Ok(mut conjuncts) => {
            for c in &mut conjuncts {
                c.span = to_file(c.span.clone());
            }
            Ok(conjuncts)
        }
        Err(e) => {
            let err = source.error(e.kind, to_file(e.span), e.message);
            Err(match e.help {
                Some(h) => err.with_help(h),
                None => err,
            })
        }
    }
}
