//! From a winning strategy to a behavior tree of the paper's form (eq. 13):
//! `→(monitors, BT2, BT4, BT6)`.
//!
//! - `monitors` update one flag per monitor bit from the current state and valuation,
//!   first on every tick, exactly as the game updates its bits;
//! - `BT2` is `→` of `?(p*, Move p)` for each `F p`, in task order;
//! - `BT4` is `→*` of one child per `GF p`, `G(q -> GF p)` and `G(q -> F p)`: the memory
//!   sequence is the strategy's goal counter;
//! - `BT6` holds the agent in the winning region when every goal is met at once.
//!
//! A goal's strategy can depend on the monitor bits as well as on the state and the
//! valuation. Each `Move` is then a fallback over the bit patterns the closed loop can
//! reach, most bits first, each guarded by its flags: the first child whose flags are
//! all set is the current pattern's. `FG p` needs no subtree: the moves keep to `p`.
//!
//! The skeleton is built here once for both games; what a `Move` holds comes from the
//! game that was solved ([`Solved`]): the explicit one below, the symbolic one in
//! [`super::symbolic::extract`].

use std::collections::HashMap;

use super::arena::{Arena, BitKind, Goal};
use super::solve::{Solution, NO_ACTION};
use crate::ltl::{AssumptionPart, BoolExpr, TaskPart};
use crate::spec::Spec;
use crate::tree::{Action, Condition, Entry, Flag, MoveTable, Node, NodeId, Region, Tree};

const INF: u32 = u32::MAX;

/// Which monitor values a `Move` serves: those with every bit of `set` set and every
/// bit of `clear` clear.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) struct Keep {
    /// Bits that must be set.
    pub set: u64,
    /// Bits that must be clear.
    pub clear: u64,
}

impl Keep {
    /// Whether monitor value `m` is served.
    pub(crate) fn admits(self, m: u64) -> bool {
        m & self.set == self.set && m & self.clear == 0
    }
}

/// The guards of a tree, each formula once.
#[derive(Default)]
pub(crate) struct Guards {
    list: Vec<BoolExpr>,
    index: HashMap<BoolExpr, u16>,
}

impl Guards {
    /// The index of `f`, added if new.
    pub(crate) fn intern(&mut self, f: BoolExpr) -> u16 {
        let next = self.list.len() as u16;
        *self.index.entry(f.clone()).or_insert_with(|| {
            self.list.push(f);
            next
        })
    }
}

/// What the skeleton needs of a solved game.
pub(crate) trait Solved {
    /// The monitor bits.
    fn bits(&self) -> &[BitKind];
    /// Per Büchi goal: its task conjunct, or [`Goal::OBLIGE`] plus an assumption index.
    fn goal_conjuncts(&self) -> Vec<usize>;
    /// For an obligation goal: the `Offered` bit it is met on, if it is met on one.
    fn offered_bit(&self, k: usize) -> Option<usize>;
    /// For an obligation goal met on states: those states.
    fn obligation_states(&mut self, k: usize) -> Vec<bool>;
    /// The trigger patterns of the transition assumptions.
    fn patterns(&self) -> Vec<u32>;
    /// The states where the environment may answer with `b` after a step of pattern `tr`.
    fn offers_after(&mut self, tr: usize, b: &BoolExpr) -> Vec<bool>;
    /// The monitor values at which goal `k`'s strategy acts in the closed loop, among
    /// those `keep` admits, as bitsets over the bits the strategy reads (others 0).
    fn acting(&mut self, k: usize, keep: Keep) -> Vec<u64>;
    /// Goal `k`'s `Move` table under monitor pattern `m` (from [`Solved::acting`]).
    fn move_table(
        &mut self,
        k: usize,
        m: u64,
        keep: Keep,
        name: &str,
        guards: &mut Guards,
    ) -> MoveTable;
}

struct Builder<'s, S> {
    spec: &'s Spec,
    game: &'s mut S,
    tree: Tree,
    guards: Guards,
    /// The flag of each monitor bit.
    flag_of: Vec<u16>,
}

/// The explicit game solved, for the skeleton.
struct Explicit<'b, 'a> {
    g: &'b Arena<'a>,
    sol: &'b Solution,
    /// The positions the closed loop reaches, ascending.
    reached: Vec<usize>,
    /// Each guard by the valuations it takes and those it need not care about: most
    /// states share a few, and building the formula for each would cost more than the
    /// rest of the table.
    guard_of: HashMap<(u64, u64), u16>,
}

/// The tree implementing `sol` (which must win).
pub(crate) fn extract(
    spec: &Spec,
    g: &Arena<'_>,
    sol: &Solution,
    assumptions: &[AssumptionPart],
) -> Tree {
    let mut game = Explicit {
        g,
        sol,
        reached: reachable(g, sol),
        guard_of: HashMap::new(),
    };
    build(spec, &mut game, assumptions)
}

/// The tree of the paper's form for a solved game.
pub(crate) fn build<S: Solved>(spec: &Spec, game: &mut S, assumptions: &[AssumptionPart]) -> Tree {
    let mut b = Builder {
        spec,
        game,
        tree: Tree::default(),
        guards: Guards::default(),
        flag_of: Vec::new(),
    };
    let mut root = Vec::new();
    if let Some(m) = b.monitors(assumptions) {
        root.push(m);
    }
    let bits = b.game.bits().to_vec();
    let goals = b.game.goal_conjuncts();
    let uses = goal_uses(spec, &bits, &goals);

    // BT2: the reach goals in task order; goal `k` runs once the earlier ones are met.
    let mut bt2 = Vec::new();
    for (k, &i) in goals.iter().enumerate() {
        let Some(TaskPart::Reach { p }) = spec.task.get(i).map(|t| &t.kind) else {
            continue;
        };
        let bit = bits
            .iter()
            .position(|b| *b == BitKind::Done(i))
            .unwrap_or(0);
        let flag = b.flag_of[bit];
        let name = show(spec, p);
        let was = b.cond(Condition::Flag(flag));
        let sel = b.select(k, &format!("Move to {name}"), uses.reach[k]);
        bt2.push(b.fallback(vec![was, sel], &format!("BT2: {}", spec.task[i].text)));
    }
    if !bt2.is_empty() {
        root.push(b.seq(bt2, false, "BT2: reach"));
    }
    let all_done = uses.all_done;

    // BT4: the recurrence and response goals, served in turn.
    let mut bt4 = Vec::new();
    for (k, &i) in goals.iter().enumerate() {
        if let Some(j) = i.checked_sub(Goal::OBLIGE) {
            // An obligation toward a declared `GF b`: be where the environment may give `b`.
            let shown = match assumptions.get(j) {
                Some(AssumptionPart::Recurrent { b }) => show(spec, b),
                _ => String::new(),
            };
            let inside = if let Some(bit) = b.game.offered_bit(k) {
                b.cond(Condition::Flag(b.flag_of[bit]))
            } else {
                let states = b.game.obligation_states(k);
                let region = b.region(
                    format!("may give {shown}"),
                    format!("the states where the environment may answer with `{shown}`"),
                    &states,
                );
                b.cond(Condition::InRegion(region))
            };
            let name = format!("Move to where the environment may give {shown}");
            let sel = b.select(k, &name, all_done);
            let label = format!("BT4: let the environment keep GF {shown}");
            bt4.push(b.fallback(vec![inside, sel], &label));
            continue;
        }
        let text = spec.task[i].text.clone();
        let child = match &spec.task[i].kind {
            TaskPart::Reach { .. } => continue,
            TaskPart::Response { p, .. } => {
                let bit = b.bit_of(i);
                let sel = b.select(k, &format!("Move to {}", show(spec, p)), all_done);
                let pending = b.cond(Condition::Flag(b.flag_of[bit]));
                let serve = b.seq(vec![pending, sel], false, "serve");
                let t = b.cond(Condition::Formula(BoolExpr::Const(true)));
                b.fallback(vec![serve, t], &format!("BT4: {text}"))
            }
            TaskPart::Recurrence { q, p } if *q != BoolExpr::Const(true) => {
                let bit = b.bit_of(i);
                let cp = b.cond(Condition::Formula(p.clone()));
                let sel = b.select(k, &format!("Move to {}", show(spec, p)), all_done);
                let on = b.cond(Condition::Flag(b.flag_of[bit]));
                let go = b.seq(vec![on, sel], false, "go");
                let t = b.cond(Condition::Formula(BoolExpr::Const(true)));
                b.fallback(vec![cp, go, t], &format!("BT4: {text}"))
            }
            TaskPart::Recurrence { p, .. } => {
                let cp = b.cond(Condition::Formula(p.clone()));
                let sel = b.select(k, &format!("Move to {}", show(spec, p)), all_done);
                b.fallback(vec![cp, sel], &format!("BT4: {text}"))
            }
            _ => continue,
        };
        bt4.push(child);
    }
    if !bt4.is_empty() {
        root.push(b.seq(bt4, true, "BT4: steady cycle"));
    }
    // BT6: every goal met at once (or there is none): keep to the winning region,
    // heading for the first goal of the cycle.
    let hold = b.select(uses.hold, "Hold safe", all_done);
    if let Node::Fallback { label, .. } = &mut b.tree.nodes[hold as usize] {
        *label = format!("BT6: {label}");
    }
    root.push(hold);
    let id = b.seq(root, false, "root");
    b.tree.root = id;
    b.tree.guards = b.guards.list;
    b.tree
}

/// Which goal's strategy the tree follows at which monitor values.
pub(crate) struct GoalUses {
    /// Per goal: for a reach goal, the values at which `BT2` pursues it (the earlier
    /// reach goals met, its own not); unused for the others.
    pub reach: Vec<Keep>,
    /// Every reach goal met: where `BT4` and `BT6` run.
    pub all_done: Keep,
    /// The goal whose strategy `BT6` follows.
    pub hold: usize,
}

impl GoalUses {
    /// The monitor values at which the tree may follow goal `k`'s strategy.
    pub(crate) fn of(&self, spec: &Spec, goals: &[usize], k: usize) -> Vec<Keep> {
        let is_reach = matches!(
            spec.task.get(goals[k]).map(|t| &t.kind),
            Some(TaskPart::Reach { .. })
        );
        let mut out = Vec::new();
        if is_reach {
            out.push(self.reach[k]);
        }
        if !is_reach || k == self.hold {
            out.push(self.all_done);
        }
        out
    }
}

/// [`GoalUses`] of the skeleton [`build`] makes for these goals.
pub(crate) fn goal_uses(spec: &Spec, bits: &[BitKind], goals: &[usize]) -> GoalUses {
    let mut reach = vec![Keep { set: 0, clear: 0 }; goals.len()];
    let mut earlier = 0u64;
    let mut first_other = None;
    for (k, &i) in goals.iter().enumerate() {
        if !matches!(
            spec.task.get(i).map(|t| &t.kind),
            Some(TaskPart::Reach { .. })
        ) {
            first_other.get_or_insert(k);
            continue;
        }
        let bit = bits
            .iter()
            .position(|b| *b == BitKind::Done(i))
            .unwrap_or(0);
        reach[k] = Keep {
            set: earlier,
            clear: 1 << bit,
        };
        earlier |= 1 << bit;
    }
    let done_bits: u64 = bits
        .iter()
        .enumerate()
        .filter(|(_, k)| matches!(k, BitKind::Done(_)))
        .fold(0, |acc, (i, _)| acc | 1 << i);
    GoalUses {
        reach,
        all_done: Keep {
            set: done_bits,
            clear: 0,
        },
        hold: first_other.unwrap_or(0),
    }
}

/// The positions the closed loop can reach from the start, whatever goal it pursues.
fn reachable(g: &Arena<'_>, sol: &Solution) -> Vec<usize> {
    let mut seen = vec![false; g.num_positions()];
    let mut stack: Vec<usize> = g.initial.clone();
    for &p in &stack {
        seen[p] = true;
    }
    let mut all = stack.clone();
    while let Some(p) = stack.pop() {
        let (m, s, e) = g.decode(p);
        for k in 0..sol.strategy.goals() {
            let a = sol.strategy.act(k, p);
            if a == NO_ACTION {
                continue;
            }
            let Some(t) = g.world.tau(s, a) else { continue };
            let Some(n) = g.node_after(m, s, e, t) else {
                continue;
            };
            g.answers(n, |q| {
                if !seen[q] && sol.win[q] {
                    seen[q] = true;
                    stack.push(q);
                    all.push(q);
                }
            });
        }
    }
    all.sort_unstable();
    all
}

fn show(spec: &Spec, f: &BoolExpr) -> String {
    f.display(&spec.symbols)
}

impl<S: Solved> Builder<'_, S> {
    fn add(&mut self, node: Node) -> NodeId {
        self.tree.nodes.push(node);
        (self.tree.nodes.len() - 1) as NodeId
    }

    fn cond(&mut self, c: Condition) -> NodeId {
        self.add(Node::Condition(c))
    }

    fn seq(&mut self, children: Vec<NodeId>, memory: bool, label: &str) -> NodeId {
        self.add(Node::Sequence {
            children,
            memory,
            label: label.to_string(),
        })
    }

    fn fallback(&mut self, children: Vec<NodeId>, label: &str) -> NodeId {
        self.add(Node::Fallback {
            children,
            memory: false,
            label: label.to_string(),
        })
    }

    fn region(&mut self, name: String, doc: String, set: &[bool]) -> u16 {
        let mut bits = vec![0u64; set.len().div_ceil(64)];
        for (s, _) in set.iter().enumerate().filter(|(_, &b)| b) {
            bits[s / 64] |= 1 << (s % 64);
        }
        self.tree.regions.push(Region { name, doc, bits });
        (self.tree.regions.len() - 1) as u16
    }

    fn flag(&mut self, name: String, doc: String) -> u16 {
        self.tree.flags.push(Flag { name, doc });
        (self.tree.flags.len() - 1) as u16
    }

    fn bit_of(&self, conjunct: usize) -> usize {
        self.game
            .bits()
            .iter()
            .position(|b| {
                matches!(b, BitKind::Pending(i) | BitKind::Triggered(i) | BitKind::Done(i) if *i == conjunct)
            })
            .unwrap_or(0)
    }

    /// One flag per monitor bit, and the monitors that keep them equal to the game's bits.
    fn monitors(&mut self, assumptions: &[AssumptionPart]) -> Option<NodeId> {
        let spec = self.spec;
        let yes = || Condition::Formula(BoolExpr::Const(true));
        let mut children = Vec::new();
        // The transition assumptions' `b`, remembered for one tick where a bit needs them.
        let transitions: Vec<(&BoolExpr, &BoolExpr)> = assumptions
            .iter()
            .filter_map(|a| match a {
                AssumptionPart::Transition { b, c }
                | AssumptionPart::EventualTransition { b, c } => Some((b, c)),
                _ => None,
            })
            .collect();
        let needs_before = self
            .game
            .bits()
            .iter()
            .any(|k| matches!(k, BitKind::Broke(_) | BitKind::Offered(_)));
        let before: Vec<u16> = if needs_before {
            transitions
                .iter()
                .map(|(b, _)| {
                    self.flag(
                        format!("before[{}]", show(spec, b)),
                        format!(
                            "`{}` held at the previous tick (memory beyond eq. 13: which transition assumptions the last step triggered)",
                            show(spec, b)
                        ),
                    )
                })
                .collect()
        } else {
            Vec::new()
        };
        for kind in self.game.bits().to_vec() {
            match kind {
                BitKind::Done(i) => {
                    let TaskPart::Reach { p } = &spec.task[i].kind else {
                        continue;
                    };
                    let f = self.flag(
                        format!("{}*", show(spec, p)),
                        format!("`{}` has been met", spec.task[i].text),
                    );
                    self.flag_of.push(f);
                    let cp = self.cond(Condition::Formula(p.clone()));
                    let set = self.add(Node::Action(Action::SetFlag(f)));
                    let met = self.seq(vec![cp, set], false, "met");
                    let t = self.cond(yes());
                    children.push(
                        self.fallback(vec![met, t], &format!("monitor {}", spec.task[i].text)),
                    );
                }
                BitKind::Pending(i) => {
                    let TaskPart::Response { q, p } = &spec.task[i].kind else {
                        continue;
                    };
                    let f = self.flag(
                        format!("pending[{}]", show(spec, p)),
                        format!("`{}`: triggered, not yet met", spec.task[i].text),
                    );
                    self.flag_of.push(f);
                    let cp = self.cond(Condition::Formula(p.clone()));
                    let clear = self.add(Node::Action(Action::ClearFlag(f)));
                    let met = self.seq(vec![cp, clear], false, "met");
                    let cq = self.cond(Condition::Formula(q.clone()));
                    let set = self.add(Node::Action(Action::SetFlag(f)));
                    let trig = self.seq(vec![cq, set], false, "triggered");
                    let t = self.cond(yes());
                    children.push(self.fallback(
                        vec![met, trig, t],
                        &format!("monitor {}", spec.task[i].text),
                    ));
                }
                BitKind::Triggered(i) => {
                    let q = spec.task[i].kind.formulas()[0].clone();
                    let f = self.flag(
                        format!("triggered[{}]", show(spec, &q)),
                        format!("`{}`: its trigger has held", spec.task[i].text),
                    );
                    self.flag_of.push(f);
                    let cq = self.cond(Condition::Formula(q));
                    let set = self.add(Node::Action(Action::SetFlag(f)));
                    let trig = self.seq(vec![cq, set], false, "triggered");
                    let t = self.cond(yes());
                    children.push(
                        self.fallback(vec![trig, t], &format!("monitor {}", spec.task[i].text)),
                    );
                }
                BitKind::Broke(j) => {
                    let Some(AssumptionPart::EventualTransition { b, c }) = assumptions.get(j)
                    else {
                        continue;
                    };
                    let text = format!("FG({} -> X {})", show(spec, b), show(spec, c));
                    let f = self.flag(
                        format!("broke[{}]", show(spec, c)),
                        format!("the last step broke `{text}` (memory beyond eq. 13: the strategy may depend on it)"),
                    );
                    self.flag_of.push(f);
                    let k = transitions
                        .iter()
                        .position(|(tb, tc)| *tb == b && *tc == c)
                        .unwrap_or(0);
                    let was = self.cond(Condition::Flag(before[k]));
                    let not_c = self.cond(Condition::Formula(c.clone().not()));
                    let set = self.add(Node::Action(Action::SetFlag(f)));
                    let broke = self.seq(vec![was, not_c, set], false, "broke");
                    let clear = self.add(Node::Action(Action::ClearFlag(f)));
                    children.push(self.fallback(vec![broke, clear], &format!("monitor {text}")));
                }
                BitKind::Offered(j) => {
                    let Some(AssumptionPart::Recurrent { b }) = assumptions.get(j) else {
                        continue;
                    };
                    let shown = show(spec, b);
                    let f = self.flag(
                        format!("offered[{shown}]"),
                        format!("the last move left the environment a way to give `{shown}` (memory beyond eq. 13: for `GF {shown}`)"),
                    );
                    self.flag_of.push(f);
                    // One child per trigger pattern, most triggers first: the first whose
                    // `before` flags are all set is the last step's pattern.
                    let patterns = self.game.patterns();
                    let mut order: Vec<usize> = (0..patterns.len()).collect();
                    order.sort_by_key(|&tr| std::cmp::Reverse(patterns[tr].count_ones()));
                    let mut options = Vec::new();
                    for tr in order {
                        let states = self.game.offers_after(tr, b);
                        let region = self.region(
                            format!("may give {shown} (pattern {tr})"),
                            format!("where the environment may answer with `{shown}` after a step triggering pattern {tr}"),
                            &states,
                        );
                        let inside = self.cond(Condition::InRegion(region));
                        let set = self.add(Node::Action(Action::SetFlag(f)));
                        let yes_branch = self.seq(vec![inside, set], false, "offered");
                        let clear = self.add(Node::Action(Action::ClearFlag(f)));
                        let decide = self.fallback(vec![yes_branch, clear], "offered?");
                        let mut seq: Vec<NodeId> = (0..transitions.len())
                            .filter(|k| patterns[tr] >> k & 1 == 1)
                            .map(|k| self.cond(Condition::Flag(before[k])))
                            .collect();
                        seq.push(decide);
                        options.push(self.seq(seq, false, "after the last step"));
                    }
                    children.push(self.fallback(options, &format!("monitor GF {shown}")));
                }
            }
        }
        for (k, (b, _)) in transitions.iter().enumerate().filter(|_| needs_before) {
            let cb = self.cond(Condition::Formula((*b).clone()));
            let set = self.add(Node::Action(Action::SetFlag(before[k])));
            let now = self.seq(vec![cb, set], false, "holds now");
            let clear = self.add(Node::Action(Action::ClearFlag(before[k])));
            children.push(self.fallback(vec![now, clear], &format!("remember {}", show(spec, b))));
        }
        (!children.is_empty()).then(|| self.seq(children, false, "monitors"))
    }

    /// Goal `k`'s strategy as a `Move` per reachable bit pattern accepted by `keep`,
    /// selected by the pattern's flags.
    fn select(&mut self, k: usize, name: &str, keep: Keep) -> NodeId {
        let mut patterns = self.game.acting(k, keep);
        if patterns.is_empty() {
            patterns.push(0);
        }
        // Most bits first, so the first child whose flags are all set is the current one.
        patterns.sort_by_key(|m| (std::cmp::Reverse(m.count_ones()), *m));
        // One reachable pattern needs no selection: the table is only used there.
        if patterns.len() == 1 {
            return self.move_node(k, patterns[0], keep, name);
        }
        let nbits = self.game.bits().len();
        let mut children = Vec::new();
        for &m in &patterns {
            let mov = self.move_node(k, m, keep, &format!("{name} ({})", self.pattern_name(m)));
            if m == 0 {
                children.push(mov);
                continue;
            }
            let mut seq = Vec::new();
            for b in 0..nbits {
                if m >> b & 1 == 1 {
                    let f = self.flag_of[b];
                    seq.push(self.cond(Condition::Flag(f)));
                }
            }
            seq.push(mov);
            children.push(self.seq(seq, false, "when"));
        }
        self.fallback(children, name)
    }

    fn pattern_name(&self, m: u64) -> String {
        let names: Vec<&str> = (0..self.game.bits().len())
            .filter(|b| m >> b & 1 == 1)
            .map(|b| self.tree.flags[self.flag_of[b] as usize].name.as_str())
            .collect();
        if names.is_empty() {
            "no flag".to_string()
        } else {
            names.join(", ")
        }
    }

    /// The `Move` of goal `k` under bit pattern `m`, with one guarded action per slot.
    fn move_node(&mut self, k: usize, m: u64, keep: Keep, name: &str) -> NodeId {
        let table = self.game.move_table(k, m, keep, name, &mut self.guards);
        let ranks = table.ranks;
        let mov = self.tree.moves.len() as u16;
        self.tree.moves.push(table);
        let slots: Vec<NodeId> = (0..ranks)
            .map(|rank| {
                let c = self.cond(Condition::Guard { mov, rank });
                let s = self.add(Node::Action(Action::Step { mov, rank }));
                self.seq(vec![c, s], false, "guarded action")
            })
            .collect();
        self.fallback(slots, name)
    }
}

impl Solved for Explicit<'_, '_> {
    fn bits(&self) -> &[BitKind] {
        &self.g.bits
    }

    fn goal_conjuncts(&self) -> Vec<usize> {
        self.g.goals.iter().map(|goal| goal.conjunct).collect()
    }

    fn offered_bit(&self, k: usize) -> Option<usize> {
        let cond = &self.g.goals[k].cond;
        (cond.any != 0).then(|| cond.any.trailing_zeros() as usize)
    }

    fn obligation_states(&mut self, k: usize) -> Vec<bool> {
        let g = self.g;
        let cond = &g.goals[k].cond;
        (0..g.ns).map(|s| cond.ce[g.class(s as u32)] != 0).collect()
    }

    fn patterns(&self) -> Vec<u32> {
        self.g.patterns.clone()
    }

    fn offers_after(&mut self, tr: usize, b: &BoolExpr) -> Vec<bool> {
        let g = self.g;
        (0..g.ns)
            .map(|t| {
                let c = g.class(t as u32);
                let label = g.class_label[c];
                g.allowed_at(c, tr) & g.space.mask(b, label) != 0
            })
            .collect()
    }

    fn acting(&mut self, k: usize, keep: Keep) -> Vec<u64> {
        (0..self.g.nm as u32)
            .filter(|&m| {
                keep.admits(u64::from(m))
                    && self
                        .reached_at(m)
                        .iter()
                        .any(|&p| self.sol.strategy.act(k, p) != NO_ACTION)
            })
            .map(u64::from)
            .collect()
    }

    /// Per state, the actions the strategy takes, each guarded by the valuations it
    /// takes it at, by ascending rank.
    fn move_table(
        &mut self,
        k: usize,
        m: u64,
        _keep: Keep,
        name: &str,
        guards: &mut Guards,
    ) -> MoveTable {
        let m = m as u32;
        let g = self.g;
        let strategy = &self.sol.strategy;
        // Each state's row, all in one buffer: `rows[start[s]..start[s + 1]]`.
        let mut rows: Vec<(u8, u64, u32)> = Vec::new();
        let mut start = Vec::with_capacity(g.ns + 1);
        let mut care = vec![0u64; g.ns];
        let mut value = vec![INF; g.ns];
        // The reached positions of `m`, in order: each state's are the next ones.
        let mut reached = self.reached_at(m).iter().peekable();
        for s in 0..g.ns as u32 {
            let first = rows.len();
            start.push(first as u32);
            let next_state = g.pos(m, s + 1, 0);
            while let Some(&p) = reached.next_if(|&&p| p < next_state) {
                let e = p - g.pos(m, s, 0);
                let a = strategy.act(k, p);
                if a == NO_ACTION {
                    continue;
                }
                care[s as usize] |= 1 << e;
                let r = strategy.rank(k, p);
                value[s as usize] = value[s as usize].min(r);
                match rows[first..].iter_mut().find(|o| o.0 == a) {
                    Some(o) => {
                        o.1 |= 1 << e;
                        o.2 = o.2.min(r);
                    }
                    None => rows.push((a, 1 << e, r)),
                }
            }
            rows[first..].sort_by_key(|o| (o.2, o.0));
        }
        start.push(rows.len() as u32);
        let row = |s: usize| &rows[start[s] as usize..start[s + 1] as usize];
        let ranks = (0..g.ns).map(|s| row(s).len()).max().unwrap_or(0).max(1) as u8;
        let mut entries = vec![Entry::EMPTY; g.ns * ranks as usize];
        let full = g.space.full();
        for s in 0..g.ns {
            for (r, &(action, mask, _)) in row(s).iter().enumerate() {
                let dont_care = full & !care[s];
                let guard = *self
                    .guard_of
                    .entry((mask, dont_care))
                    .or_insert_with(|| guards.intern(g.space.formula(mask, dont_care)));
                entries[s * ranks as usize + r] = Entry { action, guard };
            }
        }
        MoveTable {
            name: name.to_string(),
            ranks,
            entries,
            value,
        }
    }
}

impl Explicit<'_, '_> {
    /// The reached positions with monitor value `m`, ascending.
    fn reached_at(&self, m: u32) -> &[usize] {
        let block = self.g.ns * self.g.nv;
        let (lo, hi) = (m as usize * block, (m as usize + 1) * block);
        let from = self.reached.partition_point(|&p| p < lo);
        let to = self.reached.partition_point(|&p| p < hi);
        &self.reached[from..to]
    }
}
