// `goal` is neither a label of the map nor an environment proposition.
bt_synth_runtime::synthesize!(mod mission from "specs/unknown-proposition.toml");

fn main() {}
