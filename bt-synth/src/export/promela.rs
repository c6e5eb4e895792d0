//! The closed loop (world, tree, free environment) as a Promela model for SPIN, with
//! the task under the assumptions as an `ltl` claim.
//!
//! One tick of the design's timing is one `d_step` that ticks the tree once in
//! `(s_t, e_t)`, moves the world to `s_{t+1} = tau(s_t, a_t)` and sets the environment
//! to `e_{t+1}`. The environment chooses `e_{t+1}` before it, one proposition per step
//! (`if :: nx_e = 0 :: nx_e = 1 fi`) into `nx_*` bits that no claim reads, so a model
//! grows with the number of propositions, not with the `2^k` valuations, and the claims
//! see those steps as stuttering, which no `X`-free formula can tell from one step.
//! Every environment valuation is allowed: the assumptions are the antecedent of the
//! claim, not a restriction of the model, so SPIN needs no fairness option.
//!
//! Debian's `spin` is built without the next operator `X`, so the claim has none:
//! each `X` conjunct's trigger is recorded at the tick it holds in a `was_*` bit that
//! the next tick's state carries, and `G(q -> X p)` becomes `G(was_q -> p)`. A few
//! steps (filling the constant tables, choosing `e_0`) precede tick 0; the `started`
//! bit keeps them out of every conjunct.
//!
//! Constant tables (`tau`, move tables, labels, regions) are `hidden`, so the state
//! vector holds only the world state, the environment and its next valuation, the
//! flags, the memory nodes' slots and the `was_*` bits. Each tick prints `tick s=.. act=.. <env>=..`, which
//! SPIN shows in simulations and in a counterexample's replay (`spin -t model.pml`).
//!
//! The model writes the node semantics and the closed loop's step a second time, in
//! Promela, on purpose: SPIN checks only what it reads. `tests/tests/spin.rs` keeps the
//! two writings together, replaying SPIN's runs tick by tick against
//! [`Machine::step`](crate::tree::Machine::step).

use std::fmt::Write;

use crate::error::{Error, ErrorKind, Result};
use crate::ltl::{AssumptionPart, BoolExpr, Prop, Symbols, TaskPart};
use crate::spec::Spec;
use crate::synth::Synthesis;
use crate::tree::{Action, Condition, Entry, Machine, Node, NodeId, Tree};
use crate::world::STAY;

/// Statements per table-filling `d_step`, below SPIN's limit of 2048.
const INIT_CHUNK: usize = 1500;

/// The closed loop of `syn`'s tree in `spec`'s world, under the declared and the
/// derived assumptions.
pub fn export(spec: &Spec, syn: &Synthesis) -> Result<String> {
    let assumptions: Vec<AssumptionPart> = spec
        .assumptions
        .iter()
        .map(|a| a.kind.clone())
        .chain(syn.derived.iter().map(|d| d.kind.clone()))
        .collect();
    export_tree(spec, &syn.tree, &assumptions)
}

/// The closed loop of any `tree` (a hand-edited or mutated one) in `spec`'s world,
/// checked against `spec`'s task under `assumptions`.
pub fn export_tree(spec: &Spec, tree: &Tree, assumptions: &[AssumptionPart]) -> Result<String> {
    Machine::new(tree).check().map_err(|e| {
        Error::new(
            ErrorKind::Spec,
            format!("cannot export a malformed tree: {e}"),
        )
    })?;
    let model = Model::new(spec, tree, assumptions)?;
    let mut out = String::new();
    model.header(&mut out);
    model.state(&mut out);
    model.tables(&mut out);
    model.guards(&mut out);
    model.nodes(tree.root, &mut out);
    model.tick(&mut out);
    model.process(&mut out);
    model.claims(&mut out);
    Ok(out)
}

/// What the writer needs to know beyond the spec and the tree.
struct Model<'a> {
    spec: &'a Spec,
    tree: &'a Tree,
    assumptions: &'a [AssumptionPart],
    /// Agent propositions some formula, condition or guard reads.
    agent: Vec<u16>,
    /// Environment propositions some formula, condition or guard reads; the others
    /// cannot matter and are left out of the model.
    env: Vec<u16>,
    /// The distinct triggers of `X` conjuncts, each recorded in a `was_i` bit.
    was: Vec<BoolExpr>,
    /// The Promela type of states and of `tau`'s entries.
    state_type: &'static str,
}

impl<'a> Model<'a> {
    fn new(spec: &'a Spec, tree: &'a Tree, assumptions: &'a [AssumptionPart]) -> Result<Self> {
        let mut formulas: Vec<&BoolExpr> = Vec::new();
        let mut was: Vec<BoolExpr> = Vec::new();
        for c in &spec.task {
            formulas.extend(c.kind.formulas());
            if let TaskPart::NextResponse { q, .. } = &c.kind {
                push_unique(&mut was, q);
            }
        }
        for a in assumptions {
            formulas.extend(a.formulas());
            if let AssumptionPart::Transition { b, .. }
            | AssumptionPart::EventualTransition { b, .. } = a
            {
                push_unique(&mut was, b);
            }
        }
        for n in &tree.nodes {
            if let Node::Condition(Condition::Formula(f)) = n {
                formulas.push(f);
            }
        }
        formulas.extend(&tree.guards);
        let (mut agent, mut env) = (Vec::new(), Vec::new());
        for f in formulas {
            f.any_prop(&mut |p| {
                match p {
                    Prop::Agent(i) => agent.push(i),
                    Prop::Env(i) => env.push(i),
                }
                false
            });
        }
        for v in [&mut agent, &mut env] {
            v.sort_unstable();
            v.dedup();
        }
        let state_type = if spec.world.num_states() < i16::MAX as usize {
            "short"
        } else {
            "int"
        };
        Ok(Model {
            spec,
            tree,
            assumptions,
            agent,
            env,
            was,
            state_type,
        })
    }

    fn symbols(&self) -> &Symbols {
        &self.spec.symbols
    }

    fn header(&self, out: &mut String) {
        let world = &self.spec.world;
        let _ = writeln!(
            out,
            "/* bt-synth: the closed loop of `{}` for SPIN.",
            safe(&self.spec.source.name)
        );
        let _ = writeln!(
            out,
            " * World: {} states, actions {}; tree: {} nodes, {} flags, {} move tables.",
            world.num_states(),
            world.actions().join(", "),
            self.tree.nodes.len(),
            self.tree.flags.len(),
            self.tree.moves.len()
        );
        out.push_str(
            " * One tick: the environment picks its next valuation into nx_*, one proposition\n \
* per step; then one d_step ticks the tree in (s, env), sets s to tau(s, action)\n \
* and env to nx_*.\n \
* The claim `spec` is (assumptions) -> (task); `task_<i>` checks conjunct i alone.\n \
* Run: spin -a model.pml && gcc -DNOREDUCE -O2 -o pan pan.c && ./pan -a [-N task_0];\n \
* then `spin -t model.pml` replays a counterexample as `tick` lines.\n */\n\n",
        );
        out.push_str("#define SUCCESS 0\n#define FAILURE 1\n#define RUNNING 2\n");
        let _ = writeln!(out, "#define STAY {STAY}\n#define NONE {}", Entry::NONE);
        out.push_str("#define NO_STATE (-1)\n");
        let _ = writeln!(
            out,
            "#define STATES {}\n#define ACTIONS {}\n",
            world.num_states(),
            world.num_actions()
        );
    }

    /// The state vector.
    fn state(&self, out: &mut String) {
        let world = &self.spec.world;
        out.push_str("/* The state vector. */\n");
        let _ = writeln!(
            out,
            "{} s = {};  /* the world state, {} */",
            self.state_type,
            world.initial(),
            safe(&world.state_name(world.initial()))
        );
        out.push_str("bit started;  /* tick 0 has begun: e_0 is chosen */\n");
        for &i in &self.env {
            let _ = writeln!(out, "bit {};", env_name(self.symbols(), i));
        }
        for &i in &self.env {
            let _ = writeln!(
                out,
                "bit {};  /* its next value */",
                next_name(self.symbols(), i)
            );
        }
        for (i, f) in self.tree.flags.iter().enumerate() {
            let _ = writeln!(
                out,
                "bit flag_{i};  /* {}: {} */",
                safe(&f.name),
                safe(&f.doc)
            );
        }
        for (id, n) in self.tree.nodes.iter().enumerate() {
            if let Node::Sequence {
                memory: true,
                children,
                label,
            }
            | Node::Fallback {
                memory: true,
                children,
                label,
            } = n
            {
                let ty = if children.len() <= u8::MAX as usize {
                    "byte"
                } else {
                    "short"
                };
                let _ = writeln!(
                    out,
                    "{ty} slot_n{id};  /* the running child of memory node {id} ({}) */",
                    safe(label)
                );
            }
        }
        for (i, q) in self.was.iter().enumerate() {
            let _ = writeln!(
                out,
                "bit was_{i};  /* `{}` held at the previous tick */",
                q.display(self.symbols())
            );
        }
        out.push('\n');
    }

    /// Hidden constant tables and scratch variables, and the macros that read them.
    fn tables(&self, out: &mut String) {
        let world = &self.spec.world;
        let st = self.state_type;
        out.push_str("/* Constant tables and scratch: hidden, not in the state vector. */\n");
        let _ = writeln!(
            out,
            "hidden {st} tau[{}];  /* tau[s * ACTIONS + a], NO_STATE if unavailable */",
            world.num_states() * world.num_actions()
        );
        for &i in &self.agent {
            let _ = writeln!(
                out,
                "hidden byte lab_{i}[STATES];  /* states labelled {} */",
                self.symbols().agent[i as usize]
            );
        }
        for (i, r) in self.tree.regions.iter().enumerate() {
            let _ = writeln!(
                out,
                "hidden byte reg_{i}[STATES];  /* region {}: {} */",
                safe(&r.name),
                safe(&r.doc)
            );
        }
        let guard_type = if self.tree.guards.len() <= u8::MAX as usize {
            "byte"
        } else {
            "short"
        };
        for (m, t) in self.tree.moves.iter().enumerate() {
            let _ = writeln!(
                out,
                "hidden byte mv{m}_act[{n}];  /* {}: action of slot r in s at s * {} + r */\nhidden {guard_type} mv{m}_grd[{n}];  /* its guard's index */",
                safe(&t.name),
                t.ranks,
                n = t.entries.len().max(1)
            );
        }
        out.push_str(
            "hidden byte st;  /* status of the node just ticked */\n\
hidden byte act;  /* the action chosen this tick */\n\
hidden byte ok;  /* a guard's value */\n\
hidden int ix;  /* a table index */\n",
        );
        let _ = writeln!(out, "hidden {st} nxt;  /* the next state */");
        for (id, n) in self.tree.nodes.iter().enumerate() {
            if matches!(n, Node::Sequence { .. } | Node::Fallback { .. }) {
                let _ = writeln!(out, "hidden short k_n{id};  /* node {id}'s child index */");
            }
        }
        out.push('\n');
        for &i in &self.agent {
            let _ = writeln!(
                out,
                "#define {} (lab_{i}[s] == 1)",
                agent_name(self.symbols(), i)
            );
        }
        out.push('\n');
    }

    /// The process's first steps: fill the hidden tables (once; they never change).
    /// Written into the process, not an inline (SPIN caps an inline's text at 64 kB),
    /// and split into several `d_step`s (SPIN caps one at about 2000 statements).
    fn init_tables(&self, out: &mut String) {
        let world = &self.spec.world;
        let na = world.num_actions();
        // Lines of statements, each with its number of statements.
        let mut lines: Vec<(String, usize)> = Vec::new();
        let fill = |array: &str, len: usize, value: &str| {
            (
                format!("  ix = 0;\n  do\n  :: ix < {len} -> {array}[ix] = {value}; ix++\n  :: else -> break\n  od;"),
                4,
            )
        };
        // Default every move to `stay`, then list the moves that go elsewhere.
        lines.push(fill("tau", world.num_states() * na, "ix / ACTIONS"));
        for s in 0..world.num_states() as u32 {
            let mut line = format!("  /* {} */", safe(&world.state_name(s)));
            let mut n = 0;
            for a in 0..na as u8 {
                let t = world.tau(s, a);
                if t != Some(s) {
                    let v = t.map_or("NO_STATE".to_string(), |t| t.to_string());
                    let _ = write!(line, " tau[{}] = {v};", s as usize * na + a as usize);
                    n += 1;
                }
            }
            if n > 0 {
                lines.push((line, n));
            }
        }
        let sets = self
            .agent
            .iter()
            .map(|&i| {
                let states: Vec<u32> = (0..world.num_states() as u32)
                    .filter(|&s| world.label(s) >> i & 1 == 1)
                    .collect();
                (format!("lab_{i}"), states)
            })
            .chain(self.tree.regions.iter().enumerate().map(|(i, r)| {
                let states: Vec<u32> = (0..world.num_states() as u32)
                    .filter(|&s| r.contains(s))
                    .collect();
                (format!("reg_{i}"), states)
            }));
        for (array, states) in sets {
            for chunk in states.chunks(8) {
                let mut line = String::from(" ");
                for s in chunk {
                    let _ = write!(line, " {array}[{s}] = 1;");
                }
                lines.push((line, chunk.len()));
            }
        }
        for (m, t) in self.tree.moves.iter().enumerate() {
            lines.push((format!("  /* {} */", safe(&t.name)), 0));
            lines.push(fill(&format!("mv{m}_act"), t.entries.len(), "NONE"));
            let ranks = t.ranks.max(1) as usize;
            for (s, row) in t.entries.chunks(ranks).enumerate() {
                let mut line = format!("  /* {} */", safe(&world.state_name(s as u32)));
                let mut n = 0;
                for (r, e) in row.iter().enumerate() {
                    if e.action == Entry::NONE {
                        continue;
                    }
                    let at = s * ranks + r;
                    let _ = write!(line, " mv{m}_act[{at}] = {};", e.action);
                    n += 1;
                    if e.guard != 0 {
                        let _ = write!(line, " mv{m}_grd[{at}] = {};", e.guard);
                        n += 1;
                    }
                }
                if n > 0 {
                    lines.push((line, n));
                }
            }
        }
        out.push_str("  /* fill the constant tables */\n  d_step {\n");
        let mut count = 0;
        for (line, n) in lines {
            if count + n > INIT_CHUNK {
                out.push_str("  skip\n  };\n  d_step {\n");
                count = 0;
            }
            out.push_str(&line);
            out.push('\n');
            count += n;
        }
        out.push_str("  skip\n  };\n");
    }

    /// `guard(g)` sets `ok` to the value of guard `g` (false for an unknown index).
    fn guards(&self, out: &mut String) {
        out.push_str("inline guard(g) {\n  if\n");
        for (i, g) in self.tree.guards.iter().enumerate() {
            let _ = writeln!(out, "  :: g == {i} -> ok = {}", self.expr(g));
        }
        out.push_str("  :: else -> ok = false\n  fi\n}\n\n");
    }

    /// One inline per node, children first, each leaving the node's status in `st`.
    fn nodes(&self, id: NodeId, out: &mut String) {
        for &c in self.tree.children(id) {
            self.nodes(c, out);
        }
        let what = self.tree.describe(id, self.symbols());
        let _ = writeln!(out, "inline n{id}() {{  /* {} */", safe(&what));
        match &self.tree.nodes[id as usize] {
            Node::Sequence {
                children, memory, ..
            } => self.control(id, children, *memory, "SUCCESS", out),
            Node::Fallback {
                children, memory, ..
            } => self.control(id, children, *memory, "FAILURE", out),
            Node::Condition(c) => self.condition(c, out),
            Node::Action(a) => self.action(a, out),
        }
        out.push_str("}\n\n");
    }

    /// A sequence (`next` = SUCCESS) or fallback (`next` = FAILURE): tick children from
    /// the start index while they return `next`; a memory node keeps a running child's
    /// index in its slot and resets it to 0 otherwise, as `bt-runtime` does.
    fn control(&self, id: NodeId, children: &[NodeId], memory: bool, next: &str, out: &mut String) {
        let n = children.len();
        if memory {
            let _ = writeln!(out, "  k_n{id} = (slot_n{id} < {n} -> slot_n{id} : 0);");
        } else {
            let _ = writeln!(out, "  k_n{id} = 0;");
        }
        out.push_str("  do\n");
        for (i, c) in children.iter().enumerate() {
            let _ = writeln!(
                out,
                "  :: k_n{id} == {i} -> n{c}(); if :: st == {next} -> k_n{id} = {} :: else -> break fi",
                i + 1
            );
        }
        let _ = writeln!(out, "  :: else -> st = {next}; break\n  od;");
        if memory {
            let _ = writeln!(out, "  slot_n{id} = (st == RUNNING -> k_n{id} : 0);");
        }
        out.push_str("  skip\n");
    }

    fn condition(&self, c: &Condition, out: &mut String) {
        match c {
            Condition::Formula(f) => {
                let _ = writeln!(out, "  st = ({} -> SUCCESS : FAILURE)", self.expr(f));
            }
            Condition::Flag(i) if (*i as usize) < self.tree.flags.len() => {
                let _ = writeln!(out, "  st = (flag_{i} -> SUCCESS : FAILURE)");
            }
            Condition::InRegion(r) if (*r as usize) < self.tree.regions.len() => {
                let _ = writeln!(out, "  st = (reg_{r}[s] == 1 -> SUCCESS : FAILURE)");
            }
            Condition::Guard { mov, rank } if (*mov as usize) < self.tree.moves.len() => {
                let _ = writeln!(
                    out,
                    "  {};\n  if\n  :: {} -> guard(mv{mov}_grd[ix]); st = (ok -> SUCCESS : FAILURE)\n  :: else -> st = FAILURE\n  fi",
                    self.index(*mov, *rank),
                    self.filled(*mov, *rank)
                );
            }
            // What the interpreter does with an index out of range.
            _ => out.push_str("  st = FAILURE\n"),
        }
    }

    fn action(&self, a: &Action, out: &mut String) {
        match a {
            Action::SetFlag(i) | Action::ClearFlag(i) if (*i as usize) < self.tree.flags.len() => {
                let v = u8::from(matches!(a, Action::SetFlag(_)));
                let _ = writeln!(out, "  flag_{i} = {v}; st = SUCCESS");
            }
            Action::Step { mov, rank } if (*mov as usize) < self.tree.moves.len() => {
                let _ = writeln!(
                    out,
                    "  {};\n  if\n  :: {} -> act = mv{mov}_act[ix]; st = RUNNING\n  :: else -> st = FAILURE\n  fi",
                    self.index(*mov, *rank),
                    self.filled(*mov, *rank)
                );
            }
            _ => out.push_str("  st = FAILURE\n"),
        }
    }

    /// Sets `ix` to slot `rank` of the current state in move `mov` (as
    /// [`crate::tree::MoveTable::entry`] computes it, unchecked rank included).
    fn index(&self, mov: u16, rank: u8) -> String {
        let ranks = self.tree.moves[mov as usize].ranks;
        format!("ix = s * {ranks} + {rank}")
    }

    /// Whether `ix` is a filled slot of move `mov`; bounds-checked only where slot
    /// `rank` of some state can lie outside the table.
    fn filled(&self, mov: u16, rank: u8) -> String {
        let table = &self.tree.moves[mov as usize];
        let len = table.entries.len();
        let states = self.spec.world.num_states();
        if rank < table.ranks && len >= states * table.ranks as usize {
            format!("mv{mov}_act[ix] != NONE")
        } else {
            format!("ix < {len} && mv{mov}_act[ix] != NONE")
        }
    }

    fn tick(&self, out: &mut String) {
        out.push_str("/* One tick in (s, env): the tree, the triggers of X conjuncts, the move. */\ninline tick() {\n  act = STAY;\n");
        let _ = writeln!(out, "  n{}();", self.tree.root);
        // Shown by SPIN's simulations and trail replays (`spin -t`), not by `pan`.
        let mut format = String::from("tick s=%d act=%d");
        let mut args = String::from("s, act");
        for &i in &self.env {
            let _ = write!(format, " {}=%d", self.symbols().env[i as usize]);
            let _ = write!(args, ", {}", env_name(self.symbols(), i));
        }
        let _ = writeln!(out, "  printf(\"{format}\\n\", {args});");
        for (i, q) in self.was.iter().enumerate() {
            let _ = writeln!(out, "  was_{i} = {};", self.expr(q));
        }
        out.push_str(
            "  nxt = tau[s * ACTIONS + act];\n  assert(nxt != NO_STATE);  /* the tree chose an action unavailable in s */\n  s = nxt\n}\n\n",
        );
    }

    fn process(&self, out: &mut String) {
        // The environment's choice, one proposition per step: 2 transitions each where a
        // `d_step` per valuation would take 2^k.
        out.push_str("/* The environment picks its next valuation, one proposition per step. */\ninline choose() {\n");
        for &i in &self.env {
            let nx = next_name(self.symbols(), i);
            let _ = writeln!(out, "  if :: {nx} = 0 :: {nx} = 1 fi;");
        }
        out.push_str("  skip\n}\n\n");
        let take: Vec<String> = self
            .env
            .iter()
            .map(|&i| {
                let sym = self.symbols();
                format!("{} = {}", env_name(sym, i), next_name(sym, i))
            })
            .collect();
        let d_step = |first: &str| {
            let body: Vec<&str> = [first]
                .into_iter()
                .chain(take.iter().map(String::as_str))
                .collect();
            format!("d_step {{ {} }}", body.join("; "))
        };
        out.push_str("active proctype closed_loop() {\n");
        self.init_tables(out);
        let _ = writeln!(
            out,
            "  /* the environment's first valuation: tick 0 begins */\n  choose();\n  {};",
            d_step("started = 1")
        );
        let _ = writeln!(
            out,
            "  /* each step: the next valuation, then the tick, which takes it */\n  do\n  :: choose(); {}\n  od\n}}\n",
            d_step("tick()")
        );
    }

    fn claims(&self, out: &mut String) {
        let sym = self.symbols();
        let assumptions: Vec<String> = self
            .assumptions
            .iter()
            .map(|a| self.assumption(a))
            .collect();
        let antecedent = if assumptions.is_empty() {
            "true".to_string()
        } else {
            assumptions.join(" && ")
        };
        let tasks: Vec<String> = self.spec.task.iter().map(|c| self.task(&c.kind)).collect();
        out.push_str("/* Assumptions:\n");
        for a in self.assumptions {
            let _ = writeln!(out, " *   {}", assumption_text(a, sym));
        }
        let _ = writeln!(
            out,
            " * Task: {}\n */",
            self.spec
                .task
                .iter()
                .map(|c| safe(&c.text))
                .collect::<Vec<_>>()
                .join(" & ")
        );
        let _ = writeln!(
            out,
            "ltl spec {{ ({antecedent}) -> ({}) }}\n",
            if tasks.is_empty() {
                "true".to_string()
            } else {
                tasks.join(" && ")
            }
        );
        for (i, (c, t)) in self.spec.task.iter().zip(&tasks).enumerate() {
            let _ = writeln!(
                out,
                "/* {} */\nltl task_{i} {{ ({antecedent}) -> {t} }}",
                safe(&c.text)
            );
        }
    }

    /// A task conjunct in SPIN's LTL, with `X` replaced by its `was_*` bit.
    fn task(&self, part: &TaskPart) -> String {
        let e = |f: &BoolExpr| self.expr(f);
        match part {
            TaskPart::Safety { p } => format!("([] (started -> {}))", e(p)),
            TaskPart::Reach { p } => format!("(<> (started && {}))", e(p)),
            TaskPart::Response { q, p } => format!("([] ((started && {}) -> <> {}))", e(q), e(p)),
            TaskPart::Recurrence { q, p } => {
                format!("([] ((started && {}) -> [] <> {}))", e(q), e(p))
            }
            TaskPart::Persistence { q, p } => {
                format!("([] ((started && {}) -> <> [] {}))", e(q), e(p))
            }
            TaskPart::NextResponse { q, p } => {
                format!("([] ({} -> {}))", self.was_name(q), e(p))
            }
            TaskPart::ConditionalSafety { q, p } => {
                format!("([] ((started && {}) -> {}))", e(q), e(p))
            }
            TaskPart::Invariance { q, p } => {
                format!("([] ((started && {}) -> [] {}))", e(q), e(p))
            }
        }
    }

    /// An assumption in SPIN's LTL, with `X` replaced by its `was_*` bit.
    fn assumption(&self, part: &AssumptionPart) -> String {
        let e = |f: &BoolExpr| self.expr(f);
        match part {
            AssumptionPart::Always { b } => format!("([] (started -> {}))", e(b)),
            AssumptionPart::Recurrent { b } => format!("([] <> (started && {}))", e(b)),
            AssumptionPart::Persistent { b } => format!("(<> [] (started && {}))", e(b)),
            AssumptionPart::Transition { b, c } => {
                format!("([] ({} -> {}))", self.was_name(b), e(c))
            }
            AssumptionPart::EventualTransition { b, c } => {
                format!("(<> [] ({} -> {}))", self.was_name(b), e(c))
            }
        }
    }

    fn was_name(&self, q: &BoolExpr) -> String {
        // Every trigger was collected in `new`.
        let i = self.was.iter().position(|w| w == q).unwrap_or(usize::MAX);
        format!("was_{i}")
    }

    /// A Boolean formula as a Promela expression over the label macros and the
    /// environment bits, fully parenthesised; `<->` is spelled out, since `==` between
    /// compound operands is not something SPIN's LTL parser takes.
    fn expr(&self, e: &BoolExpr) -> String {
        let sym = self.symbols();
        match e {
            BoolExpr::Const(v) => v.to_string(),
            BoolExpr::Prop(Prop::Agent(i)) => agent_name(sym, *i),
            BoolExpr::Prop(Prop::Env(i)) => env_name(sym, *i),
            BoolExpr::Not(a) => format!("!{}", self.expr(a)),
            BoolExpr::And(a, b) => format!("({} && {})", self.expr(a), self.expr(b)),
            BoolExpr::Or(a, b) => format!("({} || {})", self.expr(a), self.expr(b)),
            BoolExpr::Implies(a, b) => format!("(!{} || {})", self.expr(a), self.expr(b)),
            BoolExpr::Iff(a, b) => {
                let (a, b) = (self.expr(a), self.expr(b));
                format!("(({a} && {b}) || (!{a} && !{b}))")
            }
        }
    }
}

/// Names get a prefix so that no proposition can clash with a Promela keyword or an
/// LTL operator (`F`, `G`, `X`, `U` are all room names somewhere).
fn agent_name(sym: &Symbols, i: u16) -> String {
    format!("ap_{}", sym.agent[i as usize])
}

fn env_name(sym: &Symbols, i: u16) -> String {
    format!("env_{}", sym.env[i as usize])
}

/// The bit holding an environment proposition's value for the next tick.
fn next_name(sym: &Symbols, i: u16) -> String {
    format!("nx_{}", sym.env[i as usize])
}

/// `text` made safe inside a Promela comment.
fn safe(text: &str) -> String {
    text.replace("*/", "* /")
}

fn push_unique(list: &mut Vec<BoolExpr>, e: &BoolExpr) {
    if !list.contains(e) {
        list.push(e.clone());
    }
}

/// An assumption in the spec's syntax, for the model's comments.
fn assumption_text(part: &AssumptionPart, sym: &Symbols) -> String {
    let d = |f: &BoolExpr| f.display(sym);
    match part {
        AssumptionPart::Always { b } => format!("G({})", d(b)),
        AssumptionPart::Recurrent { b } => format!("GF({})", d(b)),
        AssumptionPart::Persistent { b } => format!("FG({})", d(b)),
        AssumptionPart::Transition { b, c } => format!("G({} -> X({}))", d(b), d(c)),
        AssumptionPart::EventualTransition { b, c } => format!("FG({} -> X({}))", d(b), d(c)),
    }
}
