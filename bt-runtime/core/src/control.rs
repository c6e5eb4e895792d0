//! The semantics of sequence and fallback nodes as small pure helpers.
//!
//! The interpreter and generated code both call these, so the two share one
//! definition (see the crate docs, "Node semantics"). They are `#[inline]`: generated
//! code calls them once per child, in another crate.

use core::convert::Infallible;

use crate::Status;

/// The two kinds of control-flow node.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Control {
    /// `→`: succeeds when all children succeed, in order.
    Sequence,
    /// `?`: succeeds when one child succeeds, tried in order.
    Fallback,
}

impl Control {
    /// What the node does after a child returned `child`: `None` means "tick the next
    /// child" (`Success` for a sequence, `Failure` for a fallback); `Some(status)` means
    /// "stop and return `status`" (which is `child`).
    #[inline]
    pub const fn step(self, child: Status) -> Option<Status> {
        match (self, child) {
            (Control::Sequence, Status::Success) | (Control::Fallback, Status::Failure) => None,
            _ => Some(child),
        }
    }

    /// What the node returns when every ticked child moved it on, or it has no
    /// children: `Success` for a sequence, `Failure` for a fallback.
    #[inline]
    pub const fn exhausted(self) -> Status {
        match self {
            Control::Sequence => Status::Success,
            Control::Fallback => Status::Failure,
        }
    }
}

/// The child a memory node starts at, given its memory slot and its number of
/// children: `slot`, or 0 when `slot` is out of range (a corrupt slot restarts the
/// node rather than skipping everything).
#[inline]
pub const fn start_index(slot: u16, len: usize) -> usize {
    // `u16 as usize` is lossless on every target with at least 16-bit pointers.
    let slot = slot as usize;
    if slot < len {
        slot
    } else {
        0
    }
}

/// The value a memory node stores in its slot after returning `result` from child
/// `child`: `child` when `result` is `Running` (resume there next tick), 0 otherwise
/// (start over next tick).
#[inline]
pub const fn resume_index(child: u16, result: Status) -> u16 {
    match result {
        Status::Running => child,
        Status::Success | Status::Failure => 0,
    }
}

/// Ticks one sequence or fallback node whose `len` children are ticked by
/// `tick_child(i)`, `i` in `0..len`.
///
/// `memory` is the node's memory slot for a node with memory, `None` for a reactive
/// node. Memory nodes must have at most 65536 children so that every index fits the
/// slot (a checked [`Tree`](crate::Tree) always does); beyond that, a running child's
/// index is not kept and the node restarts at 0.
///
/// ```
/// use bt_synth_runtime::{tick_children, Control, Status};
///
/// let mut slot = 0u16;
/// let children = [Status::Success, Status::Running, Status::Success];
/// let status = tick_children(Control::Sequence, Some(&mut slot), 3, |i| children[i]);
/// assert_eq!((status, slot), (Status::Running, 1));
/// ```
pub fn tick_children<F>(
    control: Control,
    memory: Option<&mut u16>,
    len: usize,
    mut tick_child: F,
) -> Status
where
    F: FnMut(usize) -> Status,
{
    match try_tick_children(control, memory, len, |i| Ok::<_, Infallible>(tick_child(i))) {
        Ok(status) => status,
        Err(never) => match never {},
    }
}

/// [`tick_children`] for children whose tick can fail with an error `E`: the first
/// error stops the node at once and is returned, leaving the slot unchanged.
pub fn try_tick_children<E, F>(
    control: Control,
    mut memory: Option<&mut u16>,
    len: usize,
    mut tick_child: F,
) -> Result<Status, E>
where
    F: FnMut(usize) -> Result<Status, E>,
{
    let start = match &memory {
        Some(slot) => start_index(**slot, len),
        None => 0,
    };
    for i in start..len {
        if let Some(status) = control.step(tick_child(i)?) {
            if let Some(slot) = memory.as_mut() {
                **slot = u16::try_from(i).map_or(0, |i| resume_index(i, status));
            }
            return Ok(status);
        }
    }
    if let Some(slot) = memory {
        *slot = 0;
    }
    Ok(control.exhausted())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::{vec, vec::Vec};
    use Status::{Failure, Running, Success};

    /// Ticks a node over scripted child statuses and returns (status, ticked children).
    fn run(control: Control, slot: Option<&mut u16>, children: &[Status]) -> (Status, Vec<usize>) {
        let mut ticked = Vec::new();
        let status = tick_children(control, slot, children.len(), |i| {
            ticked.push(i);
            children[i]
        });
        (status, ticked)
    }

    #[test]
    fn step_and_exhausted() {
        assert_eq!(Control::Sequence.step(Success), None);
        assert_eq!(Control::Sequence.step(Failure), Some(Failure));
        assert_eq!(Control::Sequence.step(Running), Some(Running));
        assert_eq!(Control::Fallback.step(Failure), None);
        assert_eq!(Control::Fallback.step(Success), Some(Success));
        assert_eq!(Control::Fallback.step(Running), Some(Running));
        assert_eq!(Control::Sequence.exhausted(), Success);
        assert_eq!(Control::Fallback.exhausted(), Failure);
    }

    #[test]
    fn start_and_resume_index() {
        assert_eq!(start_index(2, 3), 2);
        assert_eq!(start_index(3, 3), 0);
        assert_eq!(start_index(0, 0), 0);
        assert_eq!(resume_index(4, Running), 4);
        assert_eq!(resume_index(4, Success), 0);
        assert_eq!(resume_index(4, Failure), 0);
    }

    #[test]
    fn reactive_nodes_start_at_first_child() {
        assert_eq!(
            run(Control::Sequence, None, &[Success, Running, Success]),
            (Running, vec![0, 1])
        );
        assert_eq!(
            run(Control::Sequence, None, &[Success, Failure, Success]),
            (Failure, vec![0, 1])
        );
        assert_eq!(
            run(Control::Sequence, None, &[Success, Success]),
            (Success, vec![0, 1])
        );
        assert_eq!(
            run(Control::Fallback, None, &[Failure, Running, Failure]),
            (Running, vec![0, 1])
        );
        assert_eq!(
            run(Control::Fallback, None, &[Failure, Success, Failure]),
            (Success, vec![0, 1])
        );
        assert_eq!(
            run(Control::Fallback, None, &[Failure, Failure]),
            (Failure, vec![0, 1])
        );
    }

    #[test]
    fn empty_nodes() {
        assert_eq!(run(Control::Sequence, None, &[]), (Success, vec![]));
        assert_eq!(run(Control::Fallback, None, &[]), (Failure, vec![]));
        let mut slot = 0;
        assert_eq!(
            run(Control::Sequence, Some(&mut slot), &[]),
            (Success, vec![])
        );
    }

    #[test]
    fn memory_slot_updates() {
        let mut slot = 0;
        assert_eq!(
            run(
                Control::Sequence,
                Some(&mut slot),
                &[Success, Running, Success]
            ),
            (Running, vec![0, 1])
        );
        assert_eq!(slot, 1);
        assert_eq!(
            run(
                Control::Sequence,
                Some(&mut slot),
                &[Failure, Success, Running]
            ),
            (Running, vec![1, 2])
        );
        assert_eq!(slot, 2);
        assert_eq!(
            run(
                Control::Sequence,
                Some(&mut slot),
                &[Failure, Failure, Success]
            ),
            (Success, vec![2])
        );
        assert_eq!(slot, 0);

        let mut slot = 1;
        assert_eq!(
            run(Control::Fallback, Some(&mut slot), &[Success, Success]),
            (Success, vec![1])
        );
        assert_eq!(slot, 0);
    }

    #[test]
    fn corrupt_slot_restarts() {
        let mut slot = 7;
        assert_eq!(
            run(Control::Sequence, Some(&mut slot), &[Success, Running]),
            (Running, vec![0, 1])
        );
        assert_eq!(slot, 1);
    }

    #[test]
    fn error_stops_and_keeps_slot() {
        let mut slot = 1;
        let result = try_tick_children(Control::Sequence, Some(&mut slot), 3, |i| {
            if i == 2 {
                Err("bad")
            } else {
                Ok(Success)
            }
        });
        assert_eq!(result, Err("bad"));
        assert_eq!(slot, 1);
    }
}
