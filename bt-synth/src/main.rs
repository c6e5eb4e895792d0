//! The `bt-synth` command (stub).
fn main() {}
