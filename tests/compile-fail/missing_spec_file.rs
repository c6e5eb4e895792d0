// The spec file does not exist.
bt_synth_runtime::synthesize!(mod mission from "specs/no-such-spec.toml");

fn main() {}
