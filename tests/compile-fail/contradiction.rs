// Never hot, and eventually hot.
bt_runtime::synthesize!(mod mission from "specs/contradiction.toml");

fn main() {}
