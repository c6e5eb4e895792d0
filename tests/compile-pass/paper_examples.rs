// The paper's examples and an inline explicit world compile without warnings, with
// attributes and visibilities on the module, and the generated API works.
#![deny(warnings)]

bt_synth_runtime::synthesize!(pub mod example_1 from "../examples/specs/paper-example-1.toml");
bt_synth_runtime::synthesize!(pub(crate) mod example_2 from "../examples/specs/paper-example-2.toml");
bt_synth_runtime::synthesize!(
    /// Example 3, the traps.
    mod example_3 from "../examples/specs/paper-example-3.toml"
);
bt_synth_runtime::synthesize!(mod errands = r#"
task = "F goal & G(type -> X !hall)"
environment = ["type"]
[world]
kind = "explicit"
states = ["home", "the hall", "lab 2"]
actions = ["go_on", "Self"]
initial = "home"
transitions = [
  { from = "home", action = "go_on", to = "the hall" },
  { from = "the hall", action = "go_on", to = "lab 2" },
  { from = "lab 2", action = "Self", to = "home" },
]
[world.labels]
"the hall" = ["hall"]
"lab 2" = ["goal"]
"#);

fn main() {
    use bt_synth_runtime::Status;

    let mut tree = example_1::Tree::new();
    let mut state = example_1::State::INITIAL;
    for t in 0..100u32 {
        let env = example_1::Env::from_bits((t % 3 == 0) as u8);
        let (_, action) = tree.tick(state, &env);
        state = example_1::tau(state, action);
    }
    assert!(example_1::State::COUNT == 390);
    assert_eq!(state.to_string(), state.name().to_string());
    assert!(example_1::Label::ALL.iter().all(|l| !l.name().is_empty()));
    assert_eq!(example_1::Env::NAMES, ["alarm"]);
    assert_eq!(example_1::CONJUNCTS[0].text, "G !obstacle");
    tree.reset();
    assert_eq!(tree, example_1::Tree::new());
    let _ = (example_2::Tree::new(), example_3::Tree::default());

    let mut tree = errands::Tree::new();
    let mut state = errands::StateName::Home.state();
    let mut status = Status::Running;
    for _ in 0..5 {
        let (s, action) = tree.tick(state, &errands::Env { r#type: false });
        status = s;
        state = errands::tau(state, action);
    }
    assert_ne!(status, Status::Failure);
    assert_eq!(state.name(), errands::StateName::Lab2);
    assert_eq!(state.name().as_str(), "lab 2");
    assert_eq!(state.to_string(), "lab 2");
    assert!(state.is_goal());
    assert_eq!(errands::Action::ALL[2], errands::Action::Self_);
}
