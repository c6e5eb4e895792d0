// The macro's own syntax: `from` or `=` must follow the module name.
bt_synth_runtime::synthesize!(mod mission "specs/contradiction.toml");

fn main() {}
