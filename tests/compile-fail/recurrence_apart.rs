// A one-way cell (`>`, entered only by moving east) lets the agent go from A to B but
bt_synth_runtime::synthesize!(mod mission from "specs/recurrence-apart.toml");

fn main() {}
