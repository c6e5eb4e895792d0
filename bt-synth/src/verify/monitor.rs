//! The task as observers over the trace `w_t = label(s_t) ∪ e_t`: which conjuncts need a
//! monitor bit in the product state, when a state or an edge is bad (safety parts), and
//! which cycles violate a liveness part.
//!
//! A monitor bit at tick t summarizes `w_0 .. w_t` (the current tick included), so every
//! check is a function of one product state, or of one edge for `G(q -> X p)`.

use crate::error::{Error, ErrorKind, Result};
use crate::limits::MAX_VERIFY_MONITORS;
use crate::ltl::{BoolExpr, Conjunct, TaskPart};

/// How one task conjunct is checked.
#[derive(Clone, Debug)]
pub(super) enum Watch {
    /// Bad state where `bad(w)` holds (`G p`: `!p`; `G(q -> p)`: `q & !p`).
    State(BoolExpr),
    /// Bad edge where `q(w) & !p(w')` (`G(q -> X p)`).
    Edge { q: BoolExpr, p: BoolExpr },
    /// `G(q -> G p)`: bit `triggered` (`q` has held); bad state where it is set and `!p`.
    Invariance { bit: u8, p: BoolExpr },
    /// `F p`: bit `seen p`; violated by a fair cycle where it stays clear.
    Reach { bit: u8 },
    /// `G(q -> F p)`: bit `pending` (set on `q & !p`, cleared on `p`); violated by a
    /// fair cycle where it stays set.
    Response { bit: u8 },
    /// `G(q -> GF p)`: violated by a fair cycle in triggered `!p` states. `bit` is
    /// `None` for `q = true` (always triggered).
    Recurrence { bit: Option<u8>, p: BoolExpr },
    /// `G(q -> FG p)`: violated by a fair cycle in triggered states with a `!p` state.
    Persistence { bit: Option<u8>, p: BoolExpr },
}

/// How a monitor bit evolves from one tick to the next.
#[derive(Clone, Debug, PartialEq)]
enum Update {
    /// `bit |= e(w)`.
    Latch(BoolExpr),
    /// `bit = (bit | q(w)) & !p(w)`.
    Pending { q: BoolExpr, p: BoolExpr },
}

/// A predicate over `(monitor bits, label, env)`.
pub(super) type StatePred<'a> = Box<dyn Fn(u64, u64, u64) -> bool + 'a>;

/// What a liveness violation looks like in the product.
pub(super) struct Cycle<'a> {
    /// States the cycle must stay in.
    pub stay: StatePred<'a>,
    /// A state the cycle must visit, if any.
    pub visit: Option<StatePred<'a>>,
}

/// The observers of a whole task.
pub(super) struct Monitors {
    /// One per task conjunct, in order.
    pub watches: Vec<Watch>,
    updates: Vec<Update>,
}

impl Monitors {
    /// The observers of `task`; an error if it needs more than [`MAX_VERIFY_MONITORS`] bits.
    pub(super) fn new(task: &[Conjunct<TaskPart>]) -> Result<Monitors> {
        let mut updates: Vec<Update> = Vec::new();
        // Conjuncts written twice watch the same bit: it evolves identically.
        let bit = |u: Update, updates: &mut Vec<Update>| {
            if let Some(i) = updates.iter().position(|x| *x == u) {
                return i as u8;
            }
            updates.push(u);
            (updates.len() - 1) as u8
        };
        let yes = BoolExpr::Const(true);
        let mut watches = Vec::with_capacity(task.len());
        for c in task {
            let w = match &c.kind {
                TaskPart::Safety { p } => Watch::State(p.clone().not()),
                TaskPart::ConditionalSafety { q, p } => {
                    Watch::State(q.clone().and(p.clone().not()))
                }
                TaskPart::NextResponse { q, p } => Watch::Edge {
                    q: q.clone(),
                    p: p.clone(),
                },
                TaskPart::Invariance { q, p } => Watch::Invariance {
                    bit: bit(Update::Latch(q.clone()), &mut updates),
                    p: p.clone(),
                },
                TaskPart::Reach { p } => Watch::Reach {
                    bit: bit(Update::Latch(p.clone()), &mut updates),
                },
                TaskPart::Response { q, p } => Watch::Response {
                    bit: bit(
                        Update::Pending {
                            q: q.clone(),
                            p: p.clone(),
                        },
                        &mut updates,
                    ),
                },
                TaskPart::Recurrence { q, p } => Watch::Recurrence {
                    bit: (*q != yes).then(|| bit(Update::Latch(q.clone()), &mut updates)),
                    p: p.clone(),
                },
                TaskPart::Persistence { q, p } => Watch::Persistence {
                    bit: (*q != yes).then(|| bit(Update::Latch(q.clone()), &mut updates)),
                    p: p.clone(),
                },
            };
            watches.push(w);
            if updates.len() > MAX_VERIFY_MONITORS {
                return Err(Error::new(
                    ErrorKind::NotImplemented,
                    format!(
                        "the task needs more than {MAX_VERIFY_MONITORS} monitor bits (one per F, response and triggered conjunct); the verifier supports at most {MAX_VERIFY_MONITORS}"
                    ),
                ));
            }
        }
        Ok(Monitors { watches, updates })
    }

    /// Number of monitor bits.
    pub(super) fn bits(&self) -> usize {
        self.updates.len()
    }

    /// The monitor bit of conjunct `k`, if it has one.
    pub(super) fn bit(&self, k: usize) -> Option<u8> {
        match &self.watches[k] {
            Watch::Invariance { bit, .. } | Watch::Reach { bit } | Watch::Response { bit } => {
                Some(*bit)
            }
            Watch::Recurrence { bit, .. } | Watch::Persistence { bit, .. } => *bit,
            Watch::State(_) | Watch::Edge { .. } => None,
        }
    }

    /// The bits after observing `w = (label, env)`, from `bits` before it (0 at tick 0).
    pub(super) fn update(&self, bits: u64, label: u64, env: u64) -> u64 {
        let mut out = bits;
        for (i, u) in self.updates.iter().enumerate() {
            let on = match u {
                Update::Latch(e) => bits >> i & 1 == 1 || e.eval(label, env),
                Update::Pending { q, p } => {
                    (bits >> i & 1 == 1 || q.eval(label, env)) && !p.eval(label, env)
                }
            };
            out = out & !(1 << i) | u64::from(on) << i;
        }
        out
    }

    /// Whether conjunct `k` is violated in the state with `bits`, `label`, `env`.
    pub(super) fn bad_state(&self, k: usize, bits: u64, label: u64, env: u64) -> bool {
        match &self.watches[k] {
            Watch::State(bad) => bad.eval(label, env),
            Watch::Invariance { bit, p } => bits >> bit & 1 == 1 && !p.eval(label, env),
            _ => false,
        }
    }

    /// Whether conjunct `k` is violated by the step from `(label, env)` to
    /// `(label2, env2)`.
    pub(super) fn bad_edge(&self, k: usize, from: (u64, u64), to: (u64, u64)) -> bool {
        match &self.watches[k] {
            Watch::Edge { q, p } => q.eval(from.0, from.1) && !p.eval(to.0, to.1),
            _ => false,
        }
    }

    /// The formulas whose value at a state can change a monitor there, whatever its
    /// neighbours: the bit updates (applied at the state entered), the bad-state
    /// conditions, the `p` of `G(q -> X p)` (read at the step's target) and the cycle
    /// conditions of the liveness parts. The `q` of `G(q -> X p)` is in [`Self::edges`].
    pub(super) fn atoms(&self) -> Vec<&BoolExpr> {
        let mut out: Vec<&BoolExpr> = Vec::new();
        for u in &self.updates {
            match u {
                Update::Latch(e) => out.push(e),
                Update::Pending { q, p } => out.extend([q, p]),
            }
        }
        for w in &self.watches {
            match w {
                Watch::State(e)
                | Watch::Invariance { p: e, .. }
                | Watch::Edge { p: e, .. }
                | Watch::Recurrence { p: e, .. }
                | Watch::Persistence { p: e, .. } => out.push(e),
                Watch::Reach { .. } | Watch::Response { .. } => {}
            }
        }
        out
    }

    /// The `(q, p)` of every `G(q -> X p)`: `q` matters at a state only where a
    /// successor can violate `p`.
    pub(super) fn edges(&self) -> Vec<(&BoolExpr, &BoolExpr)> {
        self.watches
            .iter()
            .filter_map(|w| match w {
                Watch::Edge { q, p } => Some((q, p)),
                _ => None,
            })
            .collect()
    }

    /// Whether conjunct `k` is a safety part (checked by reachability).
    pub(super) fn is_safety(&self, k: usize) -> bool {
        matches!(
            self.watches[k],
            Watch::State(_) | Watch::Edge { .. } | Watch::Invariance { .. }
        )
    }

    /// For a liveness conjunct `k`, the cycles that violate it; predicates take
    /// `(bits, label, env)`.
    pub(super) fn cycle(&self, k: usize) -> Option<Cycle<'_>> {
        let set = |bit: u8| move |bits: u64, _: u64, _: u64| bits >> bit & 1 == 1;
        let on = move |bit: Option<u8>, bits: u64| bit.is_none_or(|b| bits >> b & 1 == 1);
        Some(match &self.watches[k] {
            Watch::Reach { bit } => Cycle {
                stay: Box::new(move |bits, l, e| !set(*bit)(bits, l, e)),
                visit: None,
            },
            Watch::Response { bit } => Cycle {
                stay: Box::new(set(*bit)),
                visit: None,
            },
            Watch::Recurrence { bit, p } => Cycle {
                stay: Box::new(move |bits, l, e| on(*bit, bits) && !p.eval(l, e)),
                visit: None,
            },
            Watch::Persistence { bit, p } => Cycle {
                stay: Box::new(move |bits, _, _| on(*bit, bits)),
                visit: Some(Box::new(move |_, l, e| !p.eval(l, e))),
            },
            Watch::State(_) | Watch::Edge { .. } | Watch::Invariance { .. } => return None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ltl::{parse_task, Symbols};

    fn monitors(task: &str) -> Monitors {
        let symbols = Symbols {
            agent: vec!["A".into(), "B".into()],
            env: vec!["q".into()],
        };
        Monitors::new(&parse_task(task, &symbols).unwrap()).unwrap()
    }

    const A: u64 = 1;
    const B: u64 = 2;
    const Q: u64 = 1;

    #[test]
    fn response_pending_is_set_by_q_and_cleared_by_p() {
        let m = monitors("G(q -> F A)");
        let b = m.update(0, 0, Q);
        assert_eq!(b, 1, "q without A: pending");
        assert_eq!(m.update(b, B, 0), 1, "still pending");
        assert_eq!(m.update(b, A, 0), 0, "A clears it");
        assert_eq!(m.update(0, A, Q), 0, "q and A at once: met at once");
    }

    #[test]
    fn invariance_holds_from_the_trigger_tick() {
        let m = monitors("G(q -> G A)");
        let b = m.update(0, B, Q);
        assert!(m.bad_state(0, b, B, Q), "q and !A at the same tick is bad");
        let b = m.update(0, A, Q);
        assert!(!m.bad_state(0, b, A, Q));
        assert!(m.bad_state(0, m.update(b, B, 0), B, 0), "stays armed");
        assert!(
            !m.bad_state(0, m.update(0, B, 0), B, 0),
            "not armed without q"
        );
    }

    #[test]
    fn next_response_is_an_edge_check() {
        let m = monitors("G(q -> X A)");
        assert!(m.bad_edge(0, (B, Q), (B, 0)));
        assert!(!m.bad_edge(0, (B, Q), (A, 0)));
        assert!(!m.bad_edge(0, (B, 0), (B, 0)));
        assert!(!m.is_safety(0) || m.cycle(0).is_none());
    }

    #[test]
    fn plain_recurrence_needs_no_bit() {
        let m = monitors("GF A & FG B & F A");
        assert_eq!(m.updates.len(), 1, "only F A needs a bit");
        let c = m.cycle(0).unwrap();
        assert!((c.stay)(0, B, 0) && !(c.stay)(0, A, 0));
        let c = m.cycle(1).unwrap();
        assert!((c.stay)(0, A, 0) && (c.visit.unwrap())(0, A, 0));
    }
}
