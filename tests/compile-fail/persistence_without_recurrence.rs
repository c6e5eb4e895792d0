// The agent must eventually stay in `safe` cells forever, yet visit A infinitely often,
bt_synth_runtime::synthesize!(mod mission from "specs/persistence-without-recurrence.toml");

fn main() {}
