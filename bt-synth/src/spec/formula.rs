//! Calling the LTL parser on a formula string of the spec, and moving what it returns
//! (error spans, conjunct spans) from offsets in the string to offsets in the file.

use std::ops::Range;

use toml::Spanned;

use crate::error::{ErrorKind, Result};
use crate::limits::MAX_FORMULA_BYTES;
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
    if text.len() > MAX_FORMULA_BYTES {
        return Err(source.error(
            ErrorKind::Limit,
            to_file(MAX_FORMULA_BYTES..MAX_FORMULA_BYTES + 1),
            format!(
                "the formula is {} bytes long; at most {MAX_FORMULA_BYTES} are supported",
                text.len()
            ),
        ));
    }
    match parse(text) {
        Ok(mut conjuncts) => {
            let ranges: Vec<Range<usize>> = conjuncts
                .iter()
                .map(|c| clamp(text, c.span.clone()))
                .collect();
            let placed = strings::file_ranges(&source.text, formula.span(), &ranges);
            for (c, span) in conjuncts.iter_mut().zip(placed) {
                c.span = span;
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
