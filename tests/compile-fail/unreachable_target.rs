// A is walled off from the start.
bt_synth_runtime::synthesize!(mod mission from "specs/unreachable-target.toml");

fn main() {}
