//! `kind = "explicit"`: named states and actions and a transition list, checked with
//! located errors, then handed to [`ExplicitSpec::build`].

use std::collections::HashMap;

use toml::Spanned;

use crate::error::{Error, ErrorKind, Result};
use crate::limits::MAX_ACTIONS;
use crate::source::Source;
use crate::spec::names::{check_name, error_at, AgentProps};
use crate::spec::raw::RawWorld;
use crate::world::{ExplicitSpec, Transition, World, GRID_ACTIONS, STAY};

/// Name -> index, rejecting duplicates (`what` names the list in messages).
fn index<'a>(
    source: &Source,
    list: &'a [Spanned<String>],
    what: &str,
) -> Result<HashMap<&'a str, usize>> {
    let mut index = HashMap::with_capacity(list.len());
    for (i, name) in list.iter().enumerate() {
        if index.insert(name.get_ref().as_str(), i).is_some() {
            return Err(error_at(
                source,
                ErrorKind::World,
                name,
                format!("{what} `{}` is declared twice", name.get_ref()),
            ));
        }
    }
    Ok(index)
}

/// A located "unknown name" error listing (some of) the declared names.
fn unknown(
    source: &Source,
    name: &Spanned<String>,
    what: &str,
    declared: &[Spanned<String>],
) -> Error {
    let mut list: Vec<&str> = declared
        .iter()
        .take(12)
        .map(|s| s.get_ref().as_str())
        .collect();
    if declared.len() > list.len() {
        list.push("...");
    }
    let help = if list.is_empty() {
        format!("no {what}s are declared")
    } else {
        format!("declared {what}s: {}", list.join(", "))
    };
    error_at(
        source,
        ErrorKind::World,
        name,
        format!("unknown {what} `{}`", name.get_ref()),
    )
    .with_help(help)
}

/// Build the explicit world of `world`, whose `kind` is `explicit`.
pub(super) fn build(source: &Source, world: &RawWorld) -> Result<World> {
    let kind_span = world.kind.span();
    let states: &[Spanned<String>] = world.states.as_deref().unwrap_or_default();
    if states.is_empty() {
        return Err(source
            .error(
                ErrorKind::World,
                kind_span,
                "an explicit world needs at least one state",
            )
            .with_help("add states = [\"home\", ...] to [world]"));
    }
    for s in states {
        if s.get_ref().trim().is_empty() {
            return Err(error_at(
                source,
                ErrorKind::World,
                s,
                "a state name may not be blank",
            ));
        }
    }
    let state_index = index(source, states, "state")?;
    let actions: &[Spanned<String>] = world.actions.as_deref().unwrap_or_default();
    for (i, a) in actions.iter().enumerate() {
        if a.get_ref() == GRID_ACTIONS[STAY as usize] {
            return Err(error_at(
                source,
                ErrorKind::World,
                a,
                "`stay` is implicit: every state has it, so it may not be listed",
            ));
        }
        check_name(source, a, "action")?;
        if i == MAX_ACTIONS {
            return Err(error_at(
                source,
                ErrorKind::World,
                a,
                format!("at most {MAX_ACTIONS} actions are supported besides `stay`"),
            ));
        }
    }
    let action_index = index(source, actions, "action")?;
    let Some(initial) = &world.initial else {
        return Err(source
            .error(
                ErrorKind::World,
                kind_span,
                "an explicit world needs an `initial` state",
            )
            .with_help(format!(
                "add initial = {:?} to [world]",
                states[0].get_ref()
            )));
    };
    let Some(&initial_index) = state_index.get(initial.get_ref().as_str()) else {
        return Err(unknown(source, initial, "state", states));
    };

    let state = |name: &Spanned<String>| {
        state_index
            .get(name.get_ref().as_str())
            .map(|&i| i as u32)
            .ok_or_else(|| unknown(source, name, "state", states))
    };
    let mut transitions = Vec::new();
    // The first transition of each (from, action), to name it when a second one comes.
    let mut first: HashMap<(u32, usize), u32> = HashMap::new();
    for t in world.transitions.as_deref().unwrap_or_default() {
        let raw = t.get_ref();
        let from = state(&raw.from)?;
        let to = state(&raw.to)?;
        let Some(&action) = action_index.get(raw.action.get_ref().as_str()) else {
            let err = if raw.action.get_ref() == GRID_ACTIONS[STAY as usize] {
                error_at(
                    source,
                    ErrorKind::World,
                    &raw.action,
                    "`stay` is implicit and always leads back to the same state",
                )
            } else {
                unknown(source, &raw.action, "action", actions)
            };
            return Err(err);
        };
        if let Some(&earlier) = first.get(&(from, action)) {
            return Err(source
                .error(
                    ErrorKind::World,
                    t.span(),
                    format!(
                        "a second transition from `{}` by `{}`; the first goes to `{}`",
                        raw.from.get_ref(),
                        raw.action.get_ref(),
                        states[earlier as usize].get_ref()
                    ),
                )
                .with_help("actions are deterministic: one target per state and action"));
        }
        first.insert((from, action), to);
        transitions.push(Transition { from, action, to });
    }

    let mut props = AgentProps::default();
    let mut labels = vec![0u64; states.len()];
    for (name, list) in world.labels.as_ref().map_or(&[][..], |l| &l.0[..]) {
        let s = state(name)?;
        labels[s as usize] = props.bits(source, list, &format!("state `{}`", name.get_ref()))?;
    }
    if let Some(list) = &world.propositions {
        props.declare(source, list)?;
    }
    ExplicitSpec {
        states: states.iter().map(|s| s.get_ref().clone()).collect(),
        actions: actions.iter().map(|a| a.get_ref().clone()).collect(),
        transitions,
        initial: initial_index as u32,
        labels,
        props: props.into_names(),
    }
    .build()
}
