//! Formula parser (stub).
