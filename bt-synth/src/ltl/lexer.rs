//! Tokens of the formula syntax (stub).
