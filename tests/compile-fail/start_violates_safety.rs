// The start cell is hot, and the task says never be in a hot cell.
bt_runtime::synthesize!(mod mission from "specs/start-violates-safety.toml");

fn main() {}
