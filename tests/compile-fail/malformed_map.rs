// The map's second row is shorter than the others.
bt_synth_runtime::synthesize!(mod mission from "specs/malformed-map.toml");

fn main() {}
