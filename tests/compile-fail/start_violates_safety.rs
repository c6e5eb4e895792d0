// The start cell is hot, and the task says never be in a hot cell.
bt_synth_runtime::synthesize!(mod mission from "specs/start-violates-safety.toml");

fn main() {}
