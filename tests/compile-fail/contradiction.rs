// Never hot, and eventually hot.
bt_synth_runtime::synthesize!(mod mission from "specs/contradiction.toml");

fn main() {}
