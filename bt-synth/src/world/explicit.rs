//! Explicit worlds: named states, named actions and a transition list.
//!
//! `stay` is implicit at action index 0 in every state; any other action is available
//! only in the states that have a transition for it. Like the grid builder, this module
//! knows nothing about TOML: the spec layer reports located errors first.

// `crate::Error` is large (message, location with snippet, help, notes) and fixed by the
// crate's interface; errors are cold and returned once per load, so boxing buys nothing.

use crate::error::{Error, ErrorKind, Result};
use crate::limits::MAX_ACTIONS;
use crate::world::{Layout, World, NO_STATE};

/// One transition of an explicit world.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Transition {
    /// Source state index.
    pub from: u32,
    /// Index into [`ExplicitSpec::actions`] (so `0` is the first named action, not `stay`).
    pub action: usize,
    /// Target state index.
    pub to: u32,
}

/// An explicit world ready to be built.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct ExplicitSpec {
    /// State names; state `i` is `states[i]`.
    pub states: Vec<String>,
    /// Action names, without the implicit `stay`.
    pub actions: Vec<String>,
    /// The transitions; at most one per (state, action).
    pub transitions: Vec<Transition>,
    /// The initial state's index.
    pub initial: u32,
    /// The label bitset of each state (bit `i` is `props[i]`).
    pub labels: Vec<u64>,
    /// Agent proposition names, at most 64.
    pub props: Vec<String>,
}

impl ExplicitSpec {
    /// Build the transition system, with `stay` at index 0 and the named actions after it.
    /// Linear in states x actions plus transitions. Fails (without a location) only if the
    /// parts are inconsistent, which the spec loader rules out with located errors first.
    pub(crate) fn build(self) -> Result<World> {
        let ExplicitSpec {
            states,
            actions,
            transitions,
            initial,
            labels,
            props,
        } = self;
        let n = states.len();
        let bad = |message: String| Err(Error::new(ErrorKind::World, message));
        if n == 0 || n >= NO_STATE as usize {
            return bad(format!(
                "an explicit world needs 1 to {} states",
                NO_STATE - 1
            ));
        }
        if labels.len() != n || initial as usize >= n {
            return bad("labels must have one entry per state, and initial must be a state".into());
        }
        if actions.len() > MAX_ACTIONS {
            return bad(format!("at most {MAX_ACTIONS} actions besides stay"));
        }
        if props.len() > 64 {
            return bad("at most 64 agent propositions".into());
        }
        let na = actions.len() + 1;
        let mut next = vec![NO_STATE; n * na];
        for s in 0..n {
            next[s * na] = s as u32;
        }
        for t in &transitions {
            if t.from as usize >= n || t.to as usize >= n || t.action >= actions.len() {
                return bad(format!(
                    "transition {t:?} names a state or action that does not exist"
                ));
            }
            let slot = &mut next[t.from as usize * na + t.action + 1];
            if *slot != NO_STATE {
                return bad(format!(
                    "two transitions from `{}` by `{}`",
                    states[t.from as usize], actions[t.action]
                ));
            }
            *slot = t.to;
        }
        let names = std::iter::once("stay".to_string()).chain(actions).collect();
        Ok(World::from_parts(
            names,
            next,
            initial,
            props,
            labels,
            Layout::Explicit { names: states },
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec() -> ExplicitSpec {
        ExplicitSpec {
            states: vec!["home".into(), "hall".into()],
            actions: vec!["forward".into(), "back".into()],
            transitions: vec![
                Transition {
                    from: 0,
                    action: 0,
                    to: 1,
                },
                Transition {
                    from: 1,
                    action: 1,
                    to: 0,
                },
            ],
            initial: 0,
            labels: vec![0, 1],
            props: vec!["goal".into()],
        }
    }

    #[test]
    fn unlisted_actions_are_unavailable_and_stay_is_everywhere() {
        let w = spec().build().unwrap();
        assert_eq!(w.actions(), ["stay", "forward", "back"]);
        assert_eq!(w.tau(0, 0), Some(0));
        assert_eq!(w.tau(0, 1), Some(1));
        assert_eq!(w.tau(0, 2), None);
        assert_eq!(w.tau(1, 2), Some(0));
        assert_eq!(w.state_name(1), "hall");
    }

    #[test]
    fn duplicate_transitions_are_errors() {
        let mut s = spec();
        s.transitions.push(Transition {
            from: 0,
            action: 0,
            to: 0,
        });
        assert!(s.build().is_err());
    }

    #[test]
    fn dangling_indices_are_errors_not_panics() {
        let mut s = spec();
        s.transitions.push(Transition {
            from: 5,
            action: 0,
            to: 0,
        });
        assert!(s.build().is_err());
        let mut s = spec();
        s.initial = 2;
        assert!(s.build().is_err());
    }
}
