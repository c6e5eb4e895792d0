//! The game's tables, one function each, from the formulas evaluated per label class
//! `c` (states with equal labels behave alike) and valuation `e`. A table indexed by
//! `[c * T + tr]` is per class and trigger pattern, `[c * V + e]` per class and
//! valuation ([`Classes::ce`], [`Classes::ct`]).

use std::collections::HashMap;

use super::{BitKind, Cond, Goal};
use crate::error::{Error, ErrorKind, Result};
use crate::game::envspace::EnvSpace;
use crate::ltl::{AssumptionPart, BoolExpr, Conjunct, TaskPart};

/// The label classes the tables are over, and the valuations.
pub(super) struct Classes<'s> {
    pub space: &'s EnvSpace,
    /// Label of each class.
    pub labels: &'s [u64],
    /// Number of valuations `V`.
    pub nv: usize,
}

impl Classes<'_> {
    fn nc(&self) -> usize {
        self.labels.len()
    }

    /// Valuations (as a mask over the space) at which `f` holds at class `c`.
    fn mask(&self, f: &BoolExpr, c: usize) -> u64 {
        self.space.mask(f, self.labels[c])
    }

    /// Per class, the valuations at which `f` holds.
    fn per_class(&self, f: &BoolExpr) -> Vec<u64> {
        (0..self.nc()).map(|c| self.mask(f, c)).collect()
    }

    /// Index of `(c, e)` in a `[c * V + e]` table.
    pub(super) fn ce(&self, c: usize, e: usize) -> usize {
        c * self.nv + e
    }

    /// Index of `(c, tr)` in a `[c * T + tr]` table of `ntrig` patterns.
    pub(super) fn ct(c: usize, ntrig: usize, tr: usize) -> usize {
        c * ntrig + tr
    }
}

/// A transition assumption: its index among the assumptions, `b`, `c`, and whether it
/// holds at every step (`G(b -> X c)`) rather than eventually (`FG(b -> X c)`).
pub(super) type Transition<'f> = (usize, &'f BoolExpr, &'f BoolExpr, bool);

/// The transition assumptions, in order.
pub(super) fn transitions(assumptions: &[AssumptionPart]) -> Vec<Transition<'_>> {
    assumptions
        .iter()
        .enumerate()
        .filter_map(|(j, a)| match a {
            AssumptionPart::Transition { b, c } => Some((j, b, c, true)),
            AssumptionPart::EventualTransition { b, c } => Some((j, b, c, false)),
            _ => None,
        })
        .collect()
}

/// The trigger patterns (bit `k`: the `k`-th transition assumption is triggered;
/// pattern 0 triggers nothing) and `[c * V + e]`: the pattern of each position.
pub(super) fn trigger_patterns(
    cl: &Classes<'_>,
    transitions: &[Transition<'_>],
) -> (Vec<u32>, Vec<u16>) {
    let mut pattern_ids: HashMap<u32, u16> = HashMap::from([(0, 0)]);
    let mut patterns: Vec<u32> = vec![0];
    let mut trig_of = vec![0u16; cl.nc() * cl.nv];
    for c in 0..cl.nc() {
        for e in 0..cl.nv {
            let env = cl.space.valuation(e);
            let pat = transitions
                .iter()
                .enumerate()
                .filter(|(_, t)| t.1.eval(cl.labels[c], env))
                .fold(0u32, |acc, (k, _)| acc | 1 << k);
            let id = *pattern_ids.entry(pat).or_insert_with(|| {
                patterns.push(pat);
                patterns.len() as u16 - 1
            });
            trig_of[cl.ce(c, e)] = id;
        }
    }
    (patterns, trig_of)
}

/// `[c * T + tr]`: the valuations the environment may pick at a state of class `c`
/// after a step that triggered pattern `tr` (the declared `G b`, and the `c` of every
/// triggered `G(b -> X c)`).
pub(super) fn allowed(
    cl: &Classes<'_>,
    assumptions: &[AssumptionPart],
    transitions: &[Transition<'_>],
    patterns: &[u32],
) -> Vec<u64> {
    let always: Vec<&BoolExpr> = assumptions
        .iter()
        .filter_map(|a| match a {
            AssumptionPart::Always { b } => Some(b),
            _ => None,
        })
        .collect();
    let ntrig = patterns.len();
    let mut allowed = vec![0u64; cl.nc() * ntrig];
    for c in 0..cl.nc() {
        let base = always
            .iter()
            .fold(cl.space.full(), |m, b| m & cl.mask(b, c));
        for (tr, &pat) in patterns.iter().enumerate() {
            let mut ok = base;
            for (k, t) in transitions.iter().enumerate() {
                if t.3 && pat >> k & 1 == 1 {
                    ok &= cl.mask(t.2, c);
                }
            }
            allowed[Classes::ct(c, ntrig, tr)] = ok;
        }
    }
    allowed
}

/// The agent's obligations toward the declared `GF b`: it must come, again and again,
/// where the environment may answer with `b`. Per assumption index: per class where it
/// is met, when that depends only on the state; else empty, and a monitor bit
/// (pushed onto `bits`) records "the last move left the environment `b`".
pub(super) fn obligations(
    cl: &Classes<'_>,
    assumptions: &[AssumptionPart],
    allowed: &[u64],
    ntrig: usize,
    bits: &mut Vec<BitKind>,
) -> Vec<(usize, Vec<u64>)> {
    let nc = cl.nc();
    let full = cl.space.full();
    let mut obligations = Vec::new();
    for (j, a) in assumptions.iter().enumerate() {
        let AssumptionPart::Recurrent { b } = a else {
            continue;
        };
        let ce = cl.per_class(b);
        let offers = |c: usize, tr: usize| allowed[Classes::ct(c, ntrig, tr)] & ce[c] != 0;
        let live = |c: usize, tr: usize| allowed[Classes::ct(c, ntrig, tr)] != 0;
        if (0..nc).all(|c| (0..ntrig).all(|tr| !live(c, tr) || offers(c, tr))) {
            continue;
        }
        let by_state = (0..nc).all(|c| {
            let mut here = (0..ntrig).filter(|&tr| live(c, tr)).map(|tr| offers(c, tr));
            let first = here.next();
            here.all(|o| Some(o) == first)
        });
        if by_state {
            let per_class = (0..nc)
                .map(|c| {
                    let o = (0..ntrig).filter(|&tr| live(c, tr)).all(|tr| offers(c, tr));
                    if o {
                        full
                    } else {
                        0
                    }
                })
                .collect();
            obligations.push((j, per_class));
        } else {
            bits.push(BitKind::Offered(j));
            obligations.push((j, Vec::new()));
        }
    }
    obligations
}

/// `[(c * T + tr) * V + e']`: the monitor update `m' = (m & keep) | set` on entering a
/// state of class `c` with valuation `e'` after a step that triggered pattern `tr`.
pub(super) fn updates(
    cl: &Classes<'_>,
    task: &[Conjunct<TaskPart>],
    assumptions: &[AssumptionPart],
    transitions: &[Transition<'_>],
    patterns: &[u32],
    bits: &[BitKind],
    allowed: &[u64],
) -> Vec<(u32, u32)> {
    let (nc, nv, ntrig) = (cl.nc(), cl.nv, patterns.len());
    let mut upd = vec![(0u32, 0u32); nc * ntrig * nv];
    for c in 0..nc {
        let label = cl.labels[c];
        for (tr, &pat) in patterns.iter().enumerate() {
            for e in 0..nv {
                let env = cl.space.valuation(e);
                let mut keep = 0u32;
                let mut set = 0u32;
                for (b, kind) in bits.iter().enumerate() {
                    let bit = 1u32 << b;
                    match kind {
                        BitKind::Done(i) => {
                            let TaskPart::Reach { p } = &task[*i].kind else {
                                continue;
                            };
                            if p.eval(label, env) {
                                set |= bit;
                            } else {
                                keep |= bit;
                            }
                        }
                        BitKind::Pending(i) => {
                            let TaskPart::Response { q, p } = &task[*i].kind else {
                                continue;
                            };
                            if p.eval(label, env) {
                            } else if q.eval(label, env) {
                                set |= bit;
                            } else {
                                keep |= bit;
                            }
                        }
                        BitKind::Triggered(i) => {
                            let q = task[*i].kind.formulas()[0];
                            if q.eval(label, env) {
                                set |= bit;
                            } else {
                                keep |= bit;
                            }
                        }
                        BitKind::Offered(j) => {
                            let b = assumptions[*j].formulas()[0];
                            if allowed[Classes::ct(c, ntrig, tr)] & cl.mask(b, c) != 0 {
                                set |= bit;
                            }
                        }
                        BitKind::Broke(j) => {
                            let k = transitions.iter().position(|t| t.0 == *j).unwrap_or(0);
                            if pat >> k & 1 == 1 && !transitions[k].2.eval(label, env) {
                                set |= bit;
                            }
                        }
                    }
                }
                upd[Classes::ct(c, ntrig, tr) * nv + e] = (keep, set);
            }
        }
    }
    upd
}

/// The safety tables of the task.
pub(super) struct Safety {
    /// `[c * V + e]`: a safety conjunct fails there.
    pub bad_ce: Vec<bool>,
    /// Per class: triggered `G(q -> G p)` bits whose `p` fails there.
    pub inv_fail: Vec<u32>,
    /// `[c * V + e]`: the `G(q -> X p)` conjuncts triggered.
    pub nr_trig: Vec<u64>,
    /// Per class of the next state: the `G(q -> X p)` whose `p` fails there.
    pub nr_fail: Vec<u64>,
}

/// [`Safety`] of `task` (its repeated conjuncts counted once).
pub(super) fn safety(
    cl: &Classes<'_>,
    task: &[Conjunct<TaskPart>],
    repeated: &[bool],
    bit_of: &HashMap<usize, usize>,
) -> Result<Safety> {
    let (nc, nv) = (cl.nc(), cl.nv);
    let mut bad_ce = vec![false; nc * nv];
    let mut inv_fail = vec![0u32; nc];
    let mut nr: Vec<(&BoolExpr, &BoolExpr)> = Vec::new();
    for (i, t) in task.iter().enumerate() {
        if repeated[i] {
            continue;
        }
        match &t.kind {
            TaskPart::Safety { p } => {
                for c in 0..nc {
                    let m = cl.mask(p, c);
                    for e in 0..nv {
                        bad_ce[cl.ce(c, e)] |= m >> e & 1 == 0;
                    }
                }
            }
            TaskPart::ConditionalSafety { q, p } => {
                for c in 0..nc {
                    let m = cl.mask(&q.clone().and(p.clone().not()), c);
                    for e in 0..nv {
                        bad_ce[cl.ce(c, e)] |= m >> e & 1 == 1;
                    }
                }
            }
            TaskPart::Invariance { p, .. } => {
                for (c, fail) in inv_fail.iter_mut().enumerate() {
                    if cl.mask(p, c) != cl.space.full() {
                        // `p` is over agent propositions: it fails at the whole class.
                        *fail |= 1 << bit_of[&i];
                    }
                }
            }
            TaskPart::NextResponse { q, p } => nr.push((q, p)),
            _ => {}
        }
    }
    if nr.len() > 64 {
        return Err(Error::new(
            ErrorKind::NotImplemented,
            "more than 64 conjuncts of the form G(q -> X p)",
        ));
    }
    let mut nr_trig = vec![0u64; nc * nv];
    let mut nr_fail = vec![0u64; nc];
    for (j, (q, p)) in nr.iter().enumerate() {
        for c in 0..nc {
            let qm = cl.mask(q, c);
            for e in 0..nv {
                if qm >> e & 1 == 1 {
                    nr_trig[cl.ce(c, e)] |= 1 << j;
                }
            }
            if !p.eval(cl.labels[c], 0) {
                nr_fail[c] |= 1 << j;
            }
        }
    }
    Ok(Safety {
        bad_ce,
        inv_fail,
        nr_trig,
        nr_fail,
    })
}

/// The winning conditions: the agent's Büchi goals and co-Büchi sets, the
/// environment's `GF b` and `FG` forms.
pub(super) struct Winning {
    pub goals: Vec<Goal>,
    pub stay: Vec<Cond>,
    pub fair: Vec<(usize, Vec<u64>)>,
    pub persist: Option<(Vec<u64>, u32)>,
}

/// [`Winning`] of `task` under `assumptions`, with the `obligations` toward the
/// declared `GF b` as goals.
pub(super) fn winning(
    cl: &Classes<'_>,
    task: &[Conjunct<TaskPart>],
    repeated: &[bool],
    bit_of: &HashMap<usize, usize>,
    assumptions: &[AssumptionPart],
    bits: &[BitKind],
    obligations: Vec<(usize, Vec<u64>)>,
) -> Winning {
    let nc = cl.nc();
    let none = vec![0u64; nc];
    let mut goals = Vec::new();
    let mut stay = Vec::new();
    for (i, t) in task.iter().enumerate() {
        if repeated[i] {
            continue;
        }
        let bit = bit_of.get(&i).map(|&b| 1u32 << b).unwrap_or(0);
        match &t.kind {
            TaskPart::Reach { .. } => goals.push(Goal {
                conjunct: i,
                cond: Cond {
                    ce: none.clone(),
                    any: bit,
                    none: 0,
                },
            }),
            TaskPart::Response { .. } => goals.push(Goal {
                conjunct: i,
                cond: Cond {
                    ce: none.clone(),
                    any: 0,
                    none: bit,
                },
            }),
            TaskPart::Recurrence { p, .. } => goals.push(Goal {
                conjunct: i,
                cond: Cond {
                    ce: cl.per_class(p),
                    any: 0,
                    none: bit,
                },
            }),
            TaskPart::Persistence { p, .. } => stay.push(Cond {
                ce: cl.per_class(p),
                any: 0,
                none: bit,
            }),
            _ => {}
        }
    }
    let mut fair = Vec::new();
    let mut persist_ce: Option<Vec<u64>> = None;
    for (j, a) in assumptions.iter().enumerate() {
        match a {
            AssumptionPart::Recurrent { b } => fair.push((j, cl.per_class(b))),
            AssumptionPart::Persistent { b } => {
                let m = cl.per_class(b);
                persist_ce = Some(match persist_ce {
                    None => m,
                    Some(prev) => prev.iter().zip(&m).map(|(x, y)| x & y).collect(),
                });
            }
            _ => {}
        }
    }
    let broke_mask = bits
        .iter()
        .enumerate()
        .filter(|(_, k)| matches!(k, BitKind::Broke(_)))
        .fold(0u32, |m, (b, _)| m | 1 << b);
    for (j, per_class) in obligations {
        let cond = if per_class.is_empty() {
            let bit = bits
                .iter()
                .position(|k| *k == BitKind::Offered(j))
                .unwrap_or(0);
            Cond {
                ce: vec![0; nc],
                any: 1 << bit,
                none: 0,
            }
        } else {
            Cond {
                ce: per_class,
                any: 0,
                none: 0,
            }
        };
        goals.push(Goal {
            conjunct: Goal::OBLIGE + j,
            cond,
        });
    }
    let persist = match (persist_ce, broke_mask) {
        (None, 0) => None,
        (ce, bm) => Some((ce.unwrap_or_else(|| vec![cl.space.full(); nc]), bm)),
    };
    Winning {
        goals,
        stay,
        fair,
        persist,
    }
}

/// `[c * T + tr]`: whether the agent may move there: the environment has a legal
/// answer, and one that keeps the declared `FG` assumptions (inside their `b`, breaking
/// no `FG(b -> X c)`), so that a strategy never forces the environment to break them.
pub(super) fn open(
    cl: &Classes<'_>,
    allowed: &[u64],
    ntrig: usize,
    persist: Option<&(Vec<u64>, u32)>,
    upd: &[(u32, u32)],
) -> Vec<bool> {
    let (nc, nv) = (cl.nc(), cl.nv);
    let mut open = vec![false; nc * ntrig];
    for c in 0..nc {
        for tr in 0..ntrig {
            let at = Classes::ct(c, ntrig, tr);
            let ok = allowed[at];
            let calm = match persist {
                None => ok,
                Some((ce, broke)) => (0..nv)
                    .filter(|&e| {
                        ok >> e & 1 == 1 && ce[c] >> e & 1 == 1 && upd[at * nv + e].1 & broke == 0
                    })
                    .fold(0u64, |m, e| m | 1 << e),
            };
            open[at] = calm != 0;
        }
    }
    open
}

/// `[c * T + tr]`: the valuations at which a position of class `c` triggers pattern
/// `tr` (the inverse of `trig_of`, for the backward searches).
pub(super) fn with_trig(cl: &Classes<'_>, trig_of: &[u16], ntrig: usize) -> Vec<u64> {
    let mut with_trig = vec![0u64; cl.nc() * ntrig];
    for c in 0..cl.nc() {
        for e in 0..cl.nv {
            with_trig[Classes::ct(c, ntrig, trig_of[cl.ce(c, e)] as usize)] |= 1 << e;
        }
    }
    with_trig
}
