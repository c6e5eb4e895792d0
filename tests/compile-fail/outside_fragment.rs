// `U` (until) is not in the fragment.
bt_synth_runtime::synthesize!(mod mission from "specs/outside-fragment.toml");

fn main() {}
