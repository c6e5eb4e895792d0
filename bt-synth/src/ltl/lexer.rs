//! Tokens of the formula syntax: ASCII and Unicode operators, names and parentheses.
//!
//! Names are not interpreted here: whether `F` is "eventually" or a proposition called
//! `F`, and whether `U` is "until", depends on where it stands, so the parser decides.

use std::ops::Range;

use super::FormulaError;
use crate::error::ErrorKind;

/// A token's kind.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Tok {
    /// `[A-Za-z_][A-Za-z0-9_]*`: a proposition, `true`, `false`, `U`, or a run of
    /// `G`/`F`/`X` letters.
    Ident,
    LParen,
    RParen,
    Not,
    /// `[]` or `□`; the letter `G` is an [`Tok::Ident`].
    Always,
    /// `<>` or `◇`; the letter `F` is an [`Tok::Ident`].
    Eventually,
    /// `○`; the letter `X` is an [`Tok::Ident`].
    Next,
    And,
    Or,
    Implies,
    Iff,
}

/// A token and its byte range in the formula.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(super) struct Token {
    pub tok: Tok,
    pub span: Range<usize>,
}

/// Operator spellings. Longer ASCII spellings come before their prefixes (`<->` before
/// `<>`, `&&` before `&`) because the first match wins.
const SYMBOLS: &[(&str, Tok)] = &[
    ("<->", Tok::Iff),
    ("->", Tok::Implies),
    ("<>", Tok::Eventually),
    ("[]", Tok::Always),
    ("&&", Tok::And),
    ("||", Tok::Or),
    ("&", Tok::And),
    ("|", Tok::Or),
    ("!", Tok::Not),
    ("~", Tok::Not),
    ("(", Tok::LParen),
    (")", Tok::RParen),
    ("□", Tok::Always),
    ("◻", Tok::Always),
    ("◇", Tok::Eventually),
    ("◊", Tok::Eventually),
    ("○", Tok::Next),
    ("¬", Tok::Not),
    ("∧", Tok::And),
    ("∨", Tok::Or),
    ("⇒", Tok::Implies),
    ("→", Tok::Implies),
    ("⇔", Tok::Iff),
    ("↔", Tok::Iff),
];

/// Split `text` into tokens, skipping whitespace.
pub(super) fn tokenize(text: &str) -> Result<Vec<Token>, FormulaError> {
    let mut tokens = Vec::new();
    let mut i = 0;
    while let Some(c) = text[i..].chars().next() {
        let rest = &text[i..];
        if c.is_whitespace() {
            i += c.len_utf8();
            continue;
        }
        let (tok, len) = if c.is_ascii_alphabetic() || c == '_' {
            (Tok::Ident, word_len(rest))
        } else if let Some((s, tok)) = SYMBOLS.iter().find(|(s, _)| rest.starts_with(s)) {
            (*tok, s.len())
        } else {
            return Err(unexpected(rest, i));
        };
        tokens.push(Token {
            tok,
            span: i..i + len,
        });
        i += len;
    }
    Ok(tokens)
}

/// Length of the identifier (or digit run) at the start of `s`.
fn word_len(s: &str) -> usize {
    s.find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .unwrap_or(s.len())
}

/// The error for a character that starts no token, with a hint for near misses.
fn unexpected(rest: &str, at: usize) -> FormulaError {
    let c = rest.chars().next().unwrap_or(' ');
    if c.is_ascii_digit() {
        let len = word_len(rest);
        let word = &rest[..len];
        return FormulaError {
            kind: ErrorKind::Formula,
            span: at..at + len,
            message: format!(
                "unexpected `{word}`; expected a proposition (names start with a letter or `_`)"
            ),
            help: matches!(word, "0" | "1").then(|| "write `true` or `false`".to_string()),
        };
    }
    let help = match c {
        '-' | '=' => Some("implication is written `->`, equivalence `<->`"),
        '<' => Some("equivalence is written `<->`, eventually `<>`"),
        '[' => Some("always is written `[]` or `G`"),
        '^' => Some("conjunction is written `&`"),
        _ => None,
    };
    FormulaError {
        kind: ErrorKind::Formula,
        span: at..at + c.len_utf8(),
        message: format!(
            "unexpected character `{}`; expected a proposition, an operator or a parenthesis",
            c.escape_debug()
        ),
        help: help.map(str::to_string),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kinds(text: &str) -> Vec<Tok> {
        tokenize(text).unwrap().into_iter().map(|t| t.tok).collect()
    }

    #[test]
    fn ascii_and_unicode_spellings_agree() {
        use Tok::*;
        let expected = vec![
            Always, Eventually, Not, Ident, And, Ident, Or, Ident, Implies, Ident, Iff, Ident,
        ];
        assert_eq!(kinds("[] <> !a & b | c -> d <-> e"), expected);
        assert_eq!(kinds("[]<>~a&&b||c->d<->e"), expected);
        assert_eq!(kinds("□◇¬a ∧ b ∨ c ⇒ d ⇔ e"), expected);
        assert_eq!(kinds("□◇¬a∧b∨c→d↔e"), expected);
        assert_eq!(kinds("○(x)"), vec![Next, LParen, Ident, RParen]);
    }

    #[test]
    fn spans_are_byte_ranges() {
        let tokens = tokenize("□¬ob_1 ∧ GF").unwrap();
        let spans: Vec<_> = tokens.iter().map(|t| t.span.clone()).collect();
        assert_eq!(spans, vec![0..3, 3..5, 5..9, 10..13, 14..16]);
    }

    #[test]
    fn junk_is_reported_where_it_is() {
        let err = tokenize("a & é").unwrap_err();
        assert_eq!(err.kind, ErrorKind::Formula);
        assert_eq!(err.span, 4..6);
        assert!(err.message.contains("expected"), "{}", err.message);

        let err = tokenize("a = b").unwrap_err();
        assert_eq!(err.span, 2..3);
        assert!(err.help.unwrap().contains("->"));

        let err = tokenize("a & 12x").unwrap_err();
        assert_eq!(err.span, 4..7);

        let err = tokenize("a <- b").unwrap_err();
        assert_eq!(err.span, 2..3);
    }
}
