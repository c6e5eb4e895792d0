//! The game of a spec with the world explicit and the formula symbolic.
//!
//! A position is `(s, e, m)` as in [`crate::game::arena`], but a set of positions is,
//! per world state `s`, one decision diagram over the valuation variables `e` (the
//! environment propositions the formulas mention) and the monitor bits `m`. Every table
//! the explicit game keeps per `(class, valuation)` is here a diagram per label class,
//! so the game's size grows with the formula's structure, not with `2^|e| * 2^|m|`.
//!
//! The environment's answer at a node `(t, tr, m)` (the agent moved to `t` from a
//! position whose transition assumptions fired pattern `tr`) is a valuation `e'` of
//! [`SymArena::allowed`], and the monitors then update bit by bit: each bit is set where
//! a diagram over `e'` says so, cleared where another does, and kept elsewhere. That
//! shape lets both the predecessor ([`SymArena::node_all`]) and the successor
//! ([`SymArena::image`]) of a set be computed on the same variables, without primed
//! copies.

use std::collections::HashMap;

use crate::bdd::{Bdd, Bdds, FxMap, Var, VarSet};
use crate::error::{Error, ErrorKind, Result};
use crate::game::monitors::{mentioned_env, monitor_bits, repeated};
use crate::limits::{
    MAX_ENV_PROPS as MAX_ENV, MAX_MONITOR_BITS as MAX_BITS,
    MAX_TRANSITION_ASSUMPTIONS as MAX_TRANSITIONS,
};
use crate::ltl::{AssumptionPart, BoolExpr, Conjunct, TaskPart};
use crate::spec::Spec;
use crate::world::{LabelClasses, World};

pub(crate) use crate::game::arena::{BitKind, Goal};

/// How one monitor bit updates at a node: set where `set` holds, cleared where `clear`
/// holds (disjoint from `set`), kept elsewhere. Both are diagrams over the answer `e'`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Update {
    /// Where the bit becomes 1.
    pub set: Bdd,
    /// Where the bit becomes 0.
    pub clear: Bdd,
}

/// What a node does: the answers and the updates. A node kind is a target class with
/// the triggered transition assumptions that matter there (those whose `c` is not
/// `true` at it): the others allow every answer and record nothing.
#[derive(Clone, Debug)]
pub(crate) struct NodeKind {
    /// The class of the state the agent moved to.
    pub class: usize,
    /// The valuations the environment may answer with.
    pub allowed: Bdd,
    /// Per monitor bit.
    pub update: Vec<Update>,
    /// The substitution `m_j := set_j | (!clear_j & m_j)` for [`Bdds::compose`].
    subst: Vec<Option<Bdd>>,
    /// Number of answers, for the strategy's preference (more left to the environment
    /// first).
    pub freedom: f64,
    /// Whether the agent may move into it at all: some answer keeps the declared `FG`
    /// assumptions (and there is an answer).
    pub open: bool,
}

/// A symbolic condition on positions, per label class: a diagram over `(e, m)`.
pub(crate) type ClassCond = Vec<Bdd>;

/// The valuations at a state that trigger the same transition assumptions (among those
/// that matter after its moves), with the moves from them.
#[derive(Clone, Debug)]
pub(crate) struct Split {
    /// The triggered transition assumptions (bit `k`: the `k`-th).
    pub pattern: u32,
    /// The valuations.
    pub fires: Bdd,
    /// Every move of the world from the state, in action order.
    pub moves: Vec<Move>,
}

/// A move of the world from a part of a state's valuations.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Move {
    /// The world action.
    pub action: u8,
    /// The state it leads to.
    pub t: u32,
    /// The node kind it leads to (index into the arena's nodes).
    pub kind: usize,
    /// The valuations at which a `G(q -> X p)` forbids it.
    pub blocked: Bdd,
    /// Whether the agent may take it: the environment has an answer that keeps its
    /// assumptions' spirit, and one with which it is not doomed.
    pub enterable: bool,
}

/// The symbolic game of one spec under a list of assumptions.
pub(crate) struct SymArena<'a> {
    /// The world.
    pub world: &'a World,
    /// The decision diagrams.
    pub bdd: Bdds,
    /// The environment propositions the formulas mention (variable `i` is `env[i]`).
    pub env: Vec<u16>,
    /// The monitor bits (variable `env.len() + j` is bit `j`).
    pub bits: Vec<BitKind>,
    /// The valuation variables.
    pub env_vars: VarSet,
    /// The monitor variables.
    pub bit_vars: VarSet,
    /// Number of states.
    pub ns: usize,
    classes: &'a LabelClasses,
    /// Label of each class.
    pub class_label: &'a [u64],
    /// Per state: its valuations split by the transition assumptions that matter after
    /// its moves, each part with the moves from it.
    splits: Vec<Vec<Split>>,
    /// The node kinds that occur: a target class and the triggered transition
    /// assumptions that matter there.
    nodes: Vec<NodeKind>,
    /// `(target class, pattern)` to its index in [`SymArena::nodes`].
    kind_of: FxMap<(usize, u32), usize>,
    /// Per class: the transition assumptions whose `c` is not `true` there.
    matters: Vec<u32>,
    /// Per class: positions where a safety conjunct fails (over `e` and `m`).
    pub bad: ClassCond,
    /// The `G(q -> X p)` conjuncts: per class of the mover, each conjunct's `q`.
    nr_q: Vec<Vec<Bdd>>,
    /// Per class of the target: the `G(q -> X p)` conjuncts whose `p` fails there.
    nr_fail: Vec<u64>,
    /// `(class of s, nr_fail of the target)`: where moving there is forbidden.
    blocked: FxMap<(usize, u64), Bdd>,
    /// The agent's Büchi goals, each where it is met (per class).
    pub goals: Vec<(usize, ClassCond)>,
    /// The co-Büchi set (`FG p`, `G(q -> FG p)`), when there is one.
    pub stay: Option<ClassCond>,
    /// The environment's `GF b`: assumption index, per class where `b` holds.
    pub fair: Vec<(usize, ClassCond)>,
    /// The environment's `FG` assumptions: per class where they hold and no broken
    /// step is recorded.
    pub persist: Option<ClassCond>,
    /// The `FG b` assumptions alone: per class where every `b` holds (over the
    /// valuation variables).
    pub persistent: Option<ClassCond>,
    /// Per state: valuations from which the environment has doomed itself.
    pub doomed: Vec<Bdd>,
    /// The initial positions (at the initial state).
    pub initial: Bdd,
    /// The variable of each mentioned environment proposition.
    var_of: HashMap<u16, Var>,
}

impl<'a> SymArena<'a> {
    /// The game of `spec` with `task` (some of its conjuncts) under `assumptions`.
    pub(crate) fn for_task(
        spec: &'a Spec,
        task: &[Conjunct<TaskPart>],
        assumptions: &[AssumptionPart],
    ) -> Result<SymArena<'a>> {
        let arena = SymArena::build(spec, task, assumptions, false)?;
        // An `Offered` bit's monitor in the tree tells the last step's pattern from the
        // transition assumptions' `b` alone: the states must split on all of them.
        if arena.bits.iter().any(|b| matches!(b, BitKind::Offered(_))) {
            return SymArena::build(spec, task, assumptions, true);
        }
        Ok(arena)
    }

    /// [`SymArena::for_task`], each state's valuations split on every transition
    /// assumption's `b` when `full_split`, else on those that matter after its moves.
    fn build(
        spec: &'a Spec,
        task: &[Conjunct<TaskPart>],
        assumptions: &[AssumptionPart],
        full_split: bool,
    ) -> Result<SymArena<'a>> {
        let world = &spec.world;
        let env = mentioned_env(task, assumptions);
        if env.len() > MAX_ENV {
            return Err(spec.source.error(
                ErrorKind::Limit,
                spec.task_span.clone(),
                format!(
                    "the formulas mention {} environment propositions; synthesis supports at most {MAX_ENV}",
                    env.len()
                ),
            ));
        }
        let bits = monitor_bits(task, assumptions);
        let transitions: Vec<(usize, &BoolExpr, &BoolExpr, bool)> = assumptions
            .iter()
            .enumerate()
            .filter_map(|(j, a)| match a {
                AssumptionPart::Transition { b, c } => Some((j, b, c, true)),
                AssumptionPart::EventualTransition { b, c } => Some((j, b, c, false)),
                _ => None,
            })
            .collect();
        if transitions.len() > MAX_TRANSITIONS {
            return Err(spec.source.error(
                ErrorKind::Limit,
                spec.task_span.clone(),
                format!(
                    "{} transition assumptions G(b -> X c) / FG(b -> X c); synthesis supports at most {MAX_TRANSITIONS}",
                    transitions.len()
                ),
            ));
        }
        // `Offered` bits are decided below, once the answers are known: count them
        // against the limit there.
        let ne = env.len();
        let classes = world.label_classes();
        let class_label = classes.labels();
        let nc = class_label.len();
        let mut bdd = Bdds::new((ne + MAX_BITS.min(128 - ne)) as u32);
        let env_vars = (0..ne as Var).fold(VarSet::default(), VarSet::with);
        let var_of: HashMap<u16, Var> = env
            .iter()
            .enumerate()
            .map(|(i, &p)| (p, i as Var))
            .collect();
        let f = |bdd: &mut Bdds, e: &BoolExpr, label: u64| {
            e.to_bdd(bdd, label, &|p| var_of.get(&p).copied())
        };

        // Which transition assumptions matter at each class: those whose `c` is not
        // `true` there (the others allow every answer and break nothing).
        let mut matters = vec![0u32; nc];
        for (c, &label) in class_label.iter().enumerate() {
            for (k, t) in transitions.iter().enumerate() {
                if !f(&mut bdd, t.2, label).is_true() {
                    matters[c] |= 1 << k;
                }
            }
        }
        let ns = world.num_states();
        // Per state, its valuations split on the `b` of the assumptions that matter after
        // one of its moves; states of one class with the same ones share the split.
        let mut split_of: FxMap<(usize, u32), Vec<(u32, Bdd)>> = FxMap::default();
        let mut state_split: Vec<(usize, u32)> = Vec::with_capacity(ns);
        for s in 0..ns as u32 {
            let cs = classes.of(s);
            let after = if full_split {
                u32::MAX
            } else {
                world
                    .post(s)
                    .fold(0u32, |acc, t| acc | matters[classes.of(t)])
            };
            state_split.push((cs, after));
            if split_of.contains_key(&(cs, after)) {
                continue;
            }
            let label = class_label[cs];
            let mut parts = vec![(0u32, Bdd::TRUE)];
            for (k, t) in transitions.iter().enumerate() {
                if after >> k & 1 == 0 {
                    continue;
                }
                let b = f(&mut bdd, t.1, label);
                let mut next = Vec::with_capacity(parts.len() * 2);
                for (pat, set) in parts {
                    let on = bdd.and(set, b);
                    let off = bdd.and_not(set, b);
                    if !on.is_false() {
                        next.push((pat | 1 << k, on));
                    }
                    if !off.is_false() {
                        next.push((pat, off));
                    }
                }
                parts = next;
            }
            parts.sort_by_key(|&(pat, _)| pat);
            split_of.insert((cs, after), parts);
        }
        // The node kinds that occur, in order of first occurrence (the initial state's
        // first: its pattern is 0).
        let mut kinds: Vec<(usize, u32)> = Vec::new();
        let mut kind_of: FxMap<(usize, u32), usize> = FxMap::default();
        let mut kind = |ct: usize, pat: u32, kinds: &mut Vec<(usize, u32)>| -> usize {
            let key = (ct, pat & matters[ct]);
            *kind_of.entry(key).or_insert_with(|| {
                kinds.push(key);
                kinds.len() - 1
            })
        };
        let s0 = world.initial();
        kind(classes.of(s0), 0, &mut kinds);
        // Per state, per part: its pattern, valuations, and moves `(action, target, kind)`.
        type Part = (u32, Bdd, Vec<(u8, u32, usize)>);
        let mut state_moves: Vec<Vec<Part>> = Vec::with_capacity(ns);
        for s in 0..ns as u32 {
            let parts = &split_of[&state_split[s as usize]];
            let here = parts
                .iter()
                .map(|&(pat, fires)| {
                    let moves = world
                        .moves(s)
                        .map(|(a, t)| (a, t, kind(classes.of(t), pat, &mut kinds)))
                        .collect();
                    (pat, fires, moves)
                })
                .collect();
            state_moves.push(here);
        }
        let nk = kinds.len();

        // The bits decided by the answers: `Offered(j)` for a declared `GF b` the agent
        // must let the environment keep where that depends on the last step's pattern.
        let always: Vec<&BoolExpr> = assumptions
            .iter()
            .filter_map(|a| match a {
                AssumptionPart::Always { b } => Some(b),
                _ => None,
            })
            .collect();
        let mut base = vec![Bdd::TRUE; nc];
        for (c, &label) in class_label.iter().enumerate() {
            for b in &always {
                let x = f(&mut bdd, b, label);
                base[c] = bdd.and(base[c], x);
            }
        }
        let mut allowed = vec![Bdd::FALSE; nk];
        for (n, &(ct, pat)) in kinds.iter().enumerate() {
            let mut ok = base[ct];
            for (k, t) in transitions.iter().enumerate() {
                if t.3 && pat >> k & 1 == 1 {
                    let x = f(&mut bdd, t.2, class_label[ct]);
                    ok = bdd.and(ok, x);
                }
            }
            allowed[n] = ok;
        }
        let mut bits = bits;
        let mut obligations: Vec<(usize, Option<ClassCond>)> = Vec::new();
        for (j, a) in assumptions.iter().enumerate() {
            let AssumptionPart::Recurrent { b } = a else {
                continue;
            };
            let ce: Vec<Bdd> = class_label.iter().map(|&l| f(&mut bdd, b, l)).collect();
            // Per kind: whether the environment may answer with `b` there, when it may
            // answer at all.
            let live: Vec<Option<bool>> = kinds
                .iter()
                .enumerate()
                .map(|(n, &(ct, _))| {
                    (!allowed[n].is_false()).then(|| !bdd.and(allowed[n], ce[ct]).is_false())
                })
                .collect();
            if live.iter().all(|o| *o != Some(false)) {
                continue;
            }
            // Per class: whether every live kind offers `b`, and whether they agree.
            let mut per_class: Vec<Option<bool>> = vec![None; nc];
            let mut by_state = true;
            for (n, &(ct, _)) in kinds.iter().enumerate() {
                let Some(o) = live[n] else { continue };
                match per_class[ct] {
                    None => per_class[ct] = Some(o),
                    Some(p) if p != o => by_state = false,
                    Some(_) => {}
                }
            }
            if by_state {
                let per_class = per_class
                    .iter()
                    .map(|o| {
                        if *o == Some(false) {
                            Bdd::FALSE
                        } else {
                            Bdd::TRUE
                        }
                    })
                    .collect();
                obligations.push((j, Some(per_class)));
            } else {
                bits.push(BitKind::Offered(j));
                obligations.push((j, None));
            }
        }
        if bits.len() > MAX_BITS || ne + bits.len() > 128 {
            return Err(spec.source.error(
                ErrorKind::Limit,
                spec.task_span.clone(),
                format!(
                    "the task and assumptions need {} monitor bits and mention {ne} environment propositions; synthesis supports at most {MAX_BITS} bits and 128 of the two together",
                    bits.len()
                ),
            ));
        }
        let nb = bits.len();
        let bit_var = |j: usize| (ne + j) as Var;
        let bit_vars = (0..nb).fold(VarSet::default(), |s, j| s.with(bit_var(j)));

        // Monitor updates per node kind.
        let mut nodes = Vec::with_capacity(nk);
        {
            for (n, &(c, pat)) in kinds.iter().enumerate() {
                let label = class_label[c];
                let ok = allowed[n];
                let mut update = Vec::with_capacity(nb);
                for kind in &bits {
                    let (set, clear) = match kind {
                        BitKind::Done(i) => {
                            let TaskPart::Reach { p } = &task[*i].kind else {
                                unreachable!("a Done bit is a reach goal's")
                            };
                            (f(&mut bdd, p, label), Bdd::FALSE)
                        }
                        BitKind::Pending(i) => {
                            let TaskPart::Response { q, p } = &task[*i].kind else {
                                unreachable!("a Pending bit is a response's")
                            };
                            let p = f(&mut bdd, p, label);
                            let q = f(&mut bdd, q, label);
                            (bdd.and_not(q, p), p)
                        }
                        BitKind::Triggered(i) => {
                            let q = f(&mut bdd, task[*i].kind.formulas()[0], label);
                            (q, Bdd::FALSE)
                        }
                        BitKind::Offered(j) => {
                            let b = f(&mut bdd, assumptions[*j].formulas()[0], label);
                            let x = bdd.and(ok, b);
                            if x.is_false() {
                                (Bdd::FALSE, Bdd::TRUE)
                            } else {
                                (Bdd::TRUE, Bdd::FALSE)
                            }
                        }
                        BitKind::Broke(j) => {
                            let k = transitions.iter().position(|t| t.0 == *j).unwrap_or(0);
                            if pat >> k & 1 == 1 {
                                let cc = f(&mut bdd, transitions[k].2, label);
                                let broke = bdd.not(cc);
                                (broke, cc)
                            } else {
                                (Bdd::FALSE, Bdd::TRUE)
                            }
                        }
                    };
                    update.push(Update { set, clear });
                }
                let mut subst = vec![None; ne + nb];
                for (j, u) in update.iter().enumerate() {
                    if u.set.is_false() && u.clear.is_false() {
                        continue;
                    }
                    let v = bdd.var(bit_var(j));
                    let kept = bdd.and_not(v, u.clear);
                    subst[ne + j] = Some(bdd.or(u.set, kept));
                }
                let freedom = bdd.sat_count(ok, env_vars);
                nodes.push(NodeKind {
                    class: c,
                    allowed: ok,
                    update,
                    subst,
                    freedom,
                    open: !ok.is_false(),
                });
            }
        }

        // Safety.
        let repeated = repeated(task);
        let mut bad = vec![Bdd::FALSE; nc];
        let mut nr: Vec<(&BoolExpr, &BoolExpr)> = Vec::new();
        let bit_of = |i: usize| {
            bits.iter().position(|k| {
                matches!(k, BitKind::Done(x) | BitKind::Pending(x) | BitKind::Triggered(x) if *x == i)
            })
        };
        for (i, t) in task.iter().enumerate() {
            if repeated[i] {
                continue;
            }
            match &t.kind {
                TaskPart::Safety { p } => {
                    for (c, &label) in class_label.iter().enumerate() {
                        let x = f(&mut bdd, p, label);
                        let nx = bdd.not(x);
                        bad[c] = bdd.or(bad[c], nx);
                    }
                }
                TaskPart::ConditionalSafety { q, p } => {
                    for (c, &label) in class_label.iter().enumerate() {
                        let qq = f(&mut bdd, q, label);
                        let pp = f(&mut bdd, p, label);
                        let x = bdd.and_not(qq, pp);
                        bad[c] = bdd.or(bad[c], x);
                    }
                }
                TaskPart::Invariance { p, .. } => {
                    let v = bdd.var(bit_var(bit_of(i).unwrap_or(0)));
                    for (c, &label) in class_label.iter().enumerate() {
                        // `p` is over agent propositions: it fails at the whole class.
                        if !p.eval(label, 0) {
                            bad[c] = bdd.or(bad[c], v);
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
        let mut nr_q = vec![Vec::with_capacity(nr.len()); nc];
        let mut nr_fail = vec![0u64; nc];
        for (j, (q, p)) in nr.iter().enumerate() {
            for (c, &label) in class_label.iter().enumerate() {
                let x = f(&mut bdd, q, label);
                nr_q[c].push(x);
                if !p.eval(label, 0) {
                    nr_fail[c] |= 1 << j;
                }
            }
        }

        // Winning conditions.
        let mut goals = Vec::new();
        let mut stay: Option<ClassCond> = None;
        for (i, t) in task.iter().enumerate() {
            if repeated[i] {
                continue;
            }
            let bit = bit_of(i).map(|b| bdd.var(bit_var(b)));
            match &t.kind {
                TaskPart::Reach { .. } => {
                    goals.push((i, vec![bit.unwrap_or(Bdd::FALSE); nc]));
                }
                TaskPart::Response { .. } => {
                    let clear = bdd.not(bit.unwrap_or(Bdd::FALSE));
                    goals.push((i, vec![clear; nc]));
                }
                TaskPart::Recurrence { p, .. } => {
                    let clear = match bit {
                        Some(b) => bdd.not(b),
                        None => Bdd::FALSE,
                    };
                    let cond = class_label
                        .iter()
                        .map(|&l| {
                            let x = f(&mut bdd, p, l);
                            bdd.or(x, clear)
                        })
                        .collect();
                    goals.push((i, cond));
                }
                TaskPart::Persistence { p, .. } => {
                    let clear = match bit {
                        Some(b) => bdd.not(b),
                        None => Bdd::FALSE,
                    };
                    let cond: Vec<Bdd> = class_label
                        .iter()
                        .map(|&l| {
                            let x = f(&mut bdd, p, l);
                            bdd.or(x, clear)
                        })
                        .collect();
                    stay = Some(match stay {
                        None => cond,
                        Some(prev) => prev
                            .iter()
                            .zip(&cond)
                            .map(|(&a, &b)| bdd.and(a, b))
                            .collect(),
                    });
                }
                _ => {}
            }
        }
        let mut fair = Vec::new();
        let mut persist: Option<ClassCond> = None;
        for (j, a) in assumptions.iter().enumerate() {
            match a {
                AssumptionPart::Recurrent { b } => {
                    let ce = class_label.iter().map(|&l| f(&mut bdd, b, l)).collect();
                    fair.push((j, ce));
                }
                AssumptionPart::Persistent { b } => {
                    let ce: Vec<Bdd> = class_label.iter().map(|&l| f(&mut bdd, b, l)).collect();
                    persist = Some(match persist {
                        None => ce,
                        Some(prev) => prev.iter().zip(&ce).map(|(&a, &b)| bdd.and(a, b)).collect(),
                    });
                }
                _ => {}
            }
        }
        let persistent = persist.clone();
        let broke: Vec<usize> = (0..nb)
            .filter(|&j| matches!(bits[j], BitKind::Broke(_)))
            .collect();
        if !broke.is_empty() {
            let mut none_broke = Bdd::TRUE;
            for &j in &broke {
                let v = bdd.nvar(bit_var(j));
                none_broke = bdd.and(none_broke, v);
            }
            let ce = persist.unwrap_or_else(|| vec![Bdd::TRUE; nc]);
            persist = Some(ce.iter().map(|&x| bdd.and(x, none_broke)).collect());
        }
        for (j, per_class) in obligations {
            let cond = match per_class {
                Some(pc) => pc,
                None => {
                    let b = bits
                        .iter()
                        .position(|k| *k == BitKind::Offered(j))
                        .unwrap_or(0);
                    vec![bdd.var(bit_var(b)); nc]
                }
            };
            goals.push((Goal::OBLIGE + j, cond));
        }

        // A node is open where some answer keeps the `FG` assumptions' spirit: inside
        // their `b`, and breaking no `FG(b -> X c)` (its bit would be set).
        if let Some(pc) = &persist {
            for n in &mut nodes {
                // The persist condition after the update, with every bit's new value.
                let after = bdd.compose(pc[n.class], &n.subst);
                // Broken bits are set or cleared by `e'` alone: `after` does not depend
                // on the bits they replace. Any old value of the others will do.
                let calm = bdd.and(n.allowed, after);
                let calm = bdd.exists(calm, bit_vars);
                n.open = !calm.is_false();
            }
        }

        let mut arena = SymArena {
            world,
            bdd,
            env,
            bits,
            env_vars,
            bit_vars,
            ns,
            classes,
            class_label,
            splits: Vec::new(),
            nodes,
            kind_of,
            matters,
            bad,
            nr_q,
            nr_fail,
            blocked: FxMap::default(),
            goals,
            stay,
            fair,
            persist,
            persistent,
            doomed: Vec::new(),
            initial: Bdd::FALSE,
            var_of,
        };
        let mut splits = Vec::with_capacity(ns);
        for (s, here) in state_moves.into_iter().enumerate() {
            let cs = arena.class(s as u32);
            let mut out = Vec::with_capacity(here.len());
            for (pattern, fires, moves) in here {
                let moves = moves
                    .into_iter()
                    .map(|(action, t, kind)| {
                        let ct = arena.nodes[kind].class;
                        Move {
                            action,
                            t,
                            kind,
                            blocked: arena.blocked(cs, ct),
                            enterable: false,
                        }
                    })
                    .collect();
                out.push(Split {
                    pattern,
                    fires,
                    moves,
                });
            }
            splits.push(out);
        }
        arena.splits = splits;
        arena.doomed = super::doomed::doomed(&mut arena);
        for s in 0..ns {
            for i in 0..arena.splits[s].len() {
                for j in 0..arena.splits[s][i].moves.len() {
                    let m = arena.splits[s][i].moves[j];
                    let n = &arena.nodes[m.kind];
                    let invite = arena.bdd.and_not(n.allowed, arena.doomed[m.t as usize]);
                    arena.splits[s][i].moves[j].enterable = n.open && !invite.is_false();
                }
            }
        }
        // Every bit starts clear: at the start it is what the first update sets (the
        // initial state's kind, pattern 0, is the first).
        let n0 = arena.nodes[0].clone();
        let mut init = n0.allowed;
        for (j, u) in n0.update.iter().enumerate() {
            let v = arena.bdd.var(bit_var(j));
            let eq = arena.bdd.xor(v, u.set);
            let eq = arena.bdd.not(eq);
            init = arena.bdd.and(init, eq);
        }
        arena.initial = init;
        Ok(arena)
    }

    /// The label class of state `s`.
    #[inline]
    pub(crate) fn class(&self, s: u32) -> usize {
        self.classes.of(s)
    }

    /// The valuations of state `s` split by the transition assumptions they trigger, with
    /// the moves from each part.
    pub(crate) fn splits(&self, s: u32) -> &[Split] {
        &self.splits[s as usize]
    }

    /// The node kinds that occur.
    pub(crate) fn nodes(&self) -> &[NodeKind] {
        &self.nodes
    }

    /// Node kind `n`.
    pub(crate) fn node(&self, n: usize) -> &NodeKind {
        &self.nodes[n]
    }

    /// The kind of the node after a move to a state of class `ct` from valuations that
    /// trigger `pattern`, if such a node occurs in the game.
    pub(crate) fn kind_of(&self, ct: usize, pattern: u32) -> Option<usize> {
        self.kind_of.get(&(ct, pattern & self.matters[ct])).copied()
    }

    /// Where the agent at a state of class `cs` may not move to a state of class `ct`:
    /// the valuations that fire a `G(q -> X p)` whose `p` fails at `ct`.
    pub(crate) fn blocked(&mut self, cs: usize, ct: usize) -> Bdd {
        let fail = self.nr_fail[ct];
        if fail == 0 {
            return Bdd::FALSE;
        }
        if let Some(&b) = self.blocked.get(&(cs, fail)) {
            return b;
        }
        let mut out = Bdd::FALSE;
        for j in (0..64).filter(|j| fail >> j & 1 == 1) {
            out = self.bdd.or(out, self.nr_q[cs][j]);
        }
        self.blocked.insert((cs, fail), out);
        out
    }

    /// The monitor values at which every answer of a node of kind `kind` lies in `x` (a
    /// diagram over `(e, m)` at the node's state): `forall e'. allowed -> x[m := upd]`.
    pub(crate) fn node_all(&mut self, x: Bdd, kind: usize) -> Bdd {
        let n = &self.nodes[kind];
        let (allowed, subst) = (n.allowed, n.subst.clone());
        let after = self.bdd.compose(x, &subst);
        self.bdd.imp_forall(allowed, after, self.env_vars)
    }

    /// The monitor values at which some answer of a node of kind `kind` lies in `x`.
    pub(crate) fn node_some(&mut self, x: Bdd, kind: usize) -> Bdd {
        let n = &self.nodes[kind];
        let (allowed, subst) = (n.allowed, n.subst.clone());
        let after = self.bdd.compose(x, &subst);
        self.bdd.and_exists(allowed, after, self.env_vars)
    }

    /// The positions the environment may answer with at a node of kind `kind` from the
    /// monitor values `m` (a diagram over the bits): `allowed & m'` updated bit by bit.
    pub(crate) fn image(&mut self, m: Bdd, kind: usize) -> Bdd {
        let n = self.nodes[kind].clone();
        let mut r = self.bdd.and(m, n.allowed);
        for (j, u) in n.update.iter().enumerate() {
            if u.set.is_false() && u.clear.is_false() {
                continue;
            }
            let v = (self.env.len() + j) as Var;
            let any = self.bdd.exists(r, VarSet::default().with(v));
            let on = self.bdd.var(v);
            let off = self.bdd.not(on);
            let set = self.bdd.and(on, any);
            let clear = self.bdd.and(off, any);
            let kept = self.bdd.ite(u.clear, clear, r);
            r = self.bdd.ite(u.set, set, kept);
        }
        r
    }

    /// The variable of monitor bit `j`.
    pub(crate) fn bit_var(&self, j: usize) -> Var {
        (self.env.len() + j) as Var
    }

    /// `f` at a state labelled `label`, over the valuation variables (every environment
    /// proposition `f` names must be among the mentioned ones).
    pub(crate) fn formula(&mut self, f: &BoolExpr, label: u64) -> Bdd {
        let var_of = &self.var_of;
        f.to_bdd(&mut self.bdd, label, &|p| var_of.get(&p).copied())
    }

    /// The cube of monitor bits: those of `set` set and those of `clear` clear.
    pub(crate) fn bit_cube(&mut self, set: u64, clear: u64) -> Bdd {
        let lits: Vec<(Var, bool)> = (0..self.bits.len())
            .filter(|j| (set | clear) >> j & 1 == 1)
            .map(|j| (self.bit_var(j), set >> j & 1 == 1))
            .collect();
        self.bdd.cube(&lits)
    }
}
