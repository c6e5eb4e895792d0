// An inline spec with no solution: the location is within the string.
bt_synth_runtime::synthesize!(mod mission = r#"
task = "F goal"
[world]
kind = "explicit"
states = ["home", "lab"]
actions = ["go"]
initial = "home"
transitions = [{ from = "lab", action = "go", to = "home" }]
[world.labels]
lab = ["goal"]
"#);

fn main() {}
