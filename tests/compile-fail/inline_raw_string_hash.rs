// An inline grid spec in `r#"..."#` whose legend line `"#" = ["obstacle"]` ends the
// string early: the error says so and suggests `r##"`.
bt_synth_runtime::synthesize!(mod mission = r#"
task = "G !obstacle & F goal"
[world]
kind = "grid"
start = "S"
map = """
####
#SG#
####
"""
[world.legend]
"#" = ["obstacle"]
"G" = ["goal"]
"#);

fn main() {}
