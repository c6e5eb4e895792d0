//! Tick traces (the `trace` feature): which node returned what during a tick, for
//! debugging a tree on a target, without allocation.
//!
//! A generated module's `Tree::tick_traced` reports every node it ticks to a [`Trace`]:
//! a closure `FnMut(u16, Status)`, a [`TraceBuffer`] (a fixed-capacity ring buffer), or
//! your own implementation (say, one writing to a UART). Node numbers index the
//! module's `Tree::NODE_NAMES`.

use crate::Status;

/// Receives the nodes of a tick as they return.
///
/// A node is reported when it returns, so children come before their parent and the
/// root is the last report of a tick; a node that the tick skips (a memory node's
/// earlier children, the children after the one that decided) is not reported.
pub trait Trace {
    /// Node `node` returned `status`.
    fn node(&mut self, node: u16, status: Status);
}

impl<F: FnMut(u16, Status)> Trace for F {
    fn node(&mut self, node: u16, status: Status) {
        self(node, status)
    }
}

/// One report of a [`Trace`]: node `node` returned `status`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct TraceEvent {
    /// The node's number (an index into the generated `Tree::NODE_NAMES`).
    pub node: u16,
    /// What it returned.
    pub status: Status,
}

/// A [`Trace`] that keeps the last `N` events in a fixed array (a ring buffer): when
/// full, each new event overwrites the oldest, and [`TraceBuffer::dropped`] counts them.
///
/// ```
/// use bt_synth_runtime::{Status, Trace, TraceBuffer, TraceEvent};
///
/// let mut buffer = TraceBuffer::<2>::new();
/// buffer.node(3, Status::Failure);
/// buffer.node(4, Status::Success);
/// buffer.node(0, Status::Running);
/// let kept: Vec<TraceEvent> = buffer.iter().collect();
/// assert_eq!(kept, [TraceEvent { node: 4, status: Status::Success },
///                   TraceEvent { node: 0, status: Status::Running }]);
/// assert_eq!(buffer.dropped(), 1);
/// ```
#[derive(Clone, Debug)]
pub struct TraceBuffer<const N: usize> {
    events: [TraceEvent; N],
    /// Where the next event goes.
    next: usize,
    /// Events held, at most `N`.
    len: usize,
    /// Events overwritten since the last clear.
    dropped: usize,
}

impl<const N: usize> TraceBuffer<N> {
    /// An empty buffer.
    pub const fn new() -> Self {
        TraceBuffer {
            events: [TraceEvent {
                node: 0,
                status: Status::Failure,
            }; N],
            next: 0,
            len: 0,
            dropped: 0,
        }
    }

    /// Forgets every event (say, before a tick, to keep that tick's only).
    pub fn clear(&mut self) {
        self.next = 0;
        self.len = 0;
        self.dropped = 0;
    }

    /// The number of events held, at most `N`.
    pub const fn len(&self) -> usize {
        self.len
    }

    /// Whether no event is held.
    pub const fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The number of events overwritten (or, with `N = 0`, not kept) since the last
    /// clear: nonzero means [`TraceBuffer::iter`] misses the oldest ones.
    pub const fn dropped(&self) -> usize {
        self.dropped
    }

    /// The events held, oldest first.
    pub fn iter(&self) -> impl Iterator<Item = TraceEvent> + '_ {
        // The oldest event is `len` places before `next`, wrapping around.
        let start = if self.len < N { 0 } else { self.next };
        (0..self.len).map(move |i| self.events[(start + i) % N])
    }
}

impl<const N: usize> Default for TraceBuffer<N> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const N: usize> Trace for TraceBuffer<N> {
    fn node(&mut self, node: u16, status: Status) {
        if N == 0 {
            self.dropped += 1;
            return;
        }
        self.events[self.next] = TraceEvent { node, status };
        self.next = (self.next + 1) % N;
        if self.len < N {
            self.len += 1;
        } else {
            self.dropped += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::vec::Vec;
    use Status::{Failure, Running, Success};

    fn nodes<const N: usize>(b: &TraceBuffer<N>) -> Vec<u16> {
        b.iter().map(|e| e.node).collect()
    }

    #[test]
    fn keeps_the_last_n_in_order() {
        let mut b = TraceBuffer::<3>::new();
        assert!(b.is_empty());
        b.node(1, Success);
        b.node(2, Failure);
        assert_eq!(nodes(&b), [1, 2]);
        b.node(3, Running);
        b.node(4, Success);
        b.node(5, Success);
        assert_eq!(nodes(&b), [3, 4, 5]);
        assert_eq!((b.len(), b.dropped()), (3, 2));
        b.clear();
        assert_eq!((b.len(), b.dropped()), (0, 0));
        b.node(6, Running);
        assert_eq!(
            b.iter().collect::<Vec<_>>(),
            [TraceEvent {
                node: 6,
                status: Running
            }]
        );
    }

    #[test]
    fn zero_capacity_counts_only() {
        let mut b = TraceBuffer::<0>::new();
        b.node(1, Success);
        assert_eq!((b.len(), b.dropped()), (0, 1));
        assert_eq!(b.iter().count(), 0);
    }

    #[test]
    fn closures_are_traces() {
        let mut seen = Vec::new();
        let mut t = |node, status| seen.push((node, status));
        let dynamic: &mut dyn Trace = &mut t;
        dynamic.node(7, Failure);
        assert_eq!(seen, [(7, Failure)]);
    }
}
