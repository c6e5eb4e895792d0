#!/usr/bin/env python3
r"""Independent referee for bt-synth verdicts.

Reads a bt-synth spec (TOML) itself, builds the world's transition system itself,
and decides realizability with omega's exact GR(1) solver (omega 0.4.0, dd 0.6.0 with
CUDD). Nothing here uses the project's Rust spec loader, world model, generator or
verifier: the point is independence.

Usage:
    referee.py realizable SPEC.toml [--assume F]... [--plain]   # realizable / unrealizable
    referee.py derived SPEC.toml --assume F [--assume F]... [--minimal]   # checks a derived set
    referee.py weakenings SPEC.toml F                 # the one-literal weakenings of F
    referee.py gen --seed N --out DIR [--count K] [PROFILE]   # writes random small specs
    referee.py selftest                               # the hand-made ground truth
    referee.py crosscheck [--seed N] [--count K] [PROFILE]   # the internal cross-checks

PROFILE: `--profile wide|classic` (default wide), `--env-props LO-HI`, `--reach-goals LO-HI`,
`--max-weight N` (0: no cap).

Exit codes: 0 realizable (derived: all checks pass), 1 unrealizable (derived: a check
fails), 2 bad input or outside the GR(1)-expressible fragment.

Encoding decisions
==================

Timing (shared/DESIGN.md). At tick t the agent is in s_t and sees e_t; it picks a_t;
s_{t+1} = tau(s_t, a_t); then the environment picks e_{t+1} knowing s_{t+1}. The trace
letter is w_t = labels(s_t) | e_t. This is omega's Moore game: `aut.moore = True`
(the system picks its next value y' without seeing the environment's next x', and the
environment's action may read y'). `aut.plus_one = False`: the environment's action
is made total (below), so the "plus one" safety convention never matters.

Variables. The system (agent) owns one integer `s` (the world state, numbered in
row-major order for grids, in list order for explicit worlds) and the invitation
booleans `i<k>` (below). The environment owns one boolean per declared environment
proposition that some formula (task or assumption) mentions (one no formula mentions
changes nothing and is left out), one boolean per task monitor, `bad`, the sinks `lost`
and `won`, `fol`, and the counters `cb`, `cg` (below). A game state (x, y) is one
tick: it fixes w_t.

Initial condition. The start s0 is fixed, so the system's initial condition is
`s = s0` and the environment's initial condition is written over environment
variables only, with s0 substituted: G b(s0, e) and each monitor's initial value.
(Letting it read `s` would let the system pick an `s` falsifying it.) With
`qinit = '\A \E'` omega's check is then exactly "for every initial valuation allowed
by the assumptions at s0, the system wins" (the invitations' initial values are the
system's to pick).

Moves. The system's action is `s' in succ(s)`: the targets of the available actions
(grid: stay/north/south/east/west, where a move off the map or into a cell whose
legend forbids entering it that way stays put; explicit: the listed transitions plus
the implicit `stay`). Only the target matters, as the trace depends on states only.
Safety of the task is NOT put in the system's action: every task part is judged on the
trace by the environment-side monitors, which is exact and also covers races.

Monitors (deterministic environment-side bits, updated from the next letter w_{t+1}
= labels(s') | e'; the initial values are fixed by w_0):
  * `F p`:          done_0 = p(w_0);        done' = done | p(w')       goal: GF done
  * `GF p`:         (no bit)                                           goal: GF p
  * `G(q -> F p)`:  pend_0 = q & !p (w_0);  pend' = (pend | q(w')) & !p(w')
                                                                       goal: GF !pend
  * `G(q -> GF p)`: seen_0 = q(w_0);        seen' = seen | q(w')       goal: GF(!seen | p)
  * `G(q -> G p)`:  trig_0 = q(w_0);        trig' = trig | q(w');  bad if trig' & !p(w')
  * `G p`, `G(q -> p)` (a race when q or p read the environment): bad if !(q -> p)(w')
  * `G(q -> X p)`:  bad if q(w) & !p(w')  (reads the current and the next letter)
  `bad` is absorbing (bad' = bad | ...; bad_0 from w_0) and the goal GF !bad is
  therefore G !bad: every safety part of the task. FG forms are outside (exit 2).

Assumptions. `G b` constrains every letter: b(w_0) in the environment's initial
condition and b(w') in its action. `G(b -> X c)`: b(w) -> c(w') in its action (b over
state and environment at t, c over next state and next environment). `GF b`: the
environment's liveness. FG forms: exit 2.

What winning means (the project's reading; plain GR(1) is more generous). The agent
may not win by taking away the environment's ability to keep its assumptions, but it
does win where the environment took that ability away itself:
  * doomed(s, e): no infinite path from (s, e), both players cooperating, keeps the
    `G b` / `G(b -> X c)` assumptions and visits every `GF b` infinitely often
    (Emerson-Lei fixpoint over the world's moves and the legal environment moves,
    independent of the task). doomed is closed under legal moves.
  * A doomed position is the agent's win: whatever happens next, the assumptions
    fail, and the agent did not cause it (see below). This covers "the environment
    raised e0 though `G(e0 -> X e0) & G(e0 -> X !e0)`" and "the environment raised e0
    though `GF !e0 & G(e0 -> X e0)`", at tick 0 or later.
  * From a position that is not doomed the agent must keep the environment able to
    keep its assumptions, for ever: the obliging-game condition (Chatterjee, Horn,
    Loeding, CONCUR 2010) "from every history, some cooperative continuation keeps
    the assumptions", on top of the strong condition "every play that keeps the
    assumptions meets the task". Reduction: with every move the agent also names an
    invitation, a valuation for the environment's next move (system booleans
    `i<k>`), which must be legal and lead to a non-doomed position; the environment
    bit `fol` records whether the environment's last move followed it. The agent must
    meet (GF A -> task) and (FG fol -> GF A), A the GF assumptions. That is exact:
    the invitations can walk along a cooperative continuation from every history
    (and must be legal and non-doomed, so following them is a real continuation).
  * An environment dead end (no legal e' after the agent's move, from a non-doomed
    position) sends the play to the absorbing sink `lost`; the invitation rule makes
    it unreachable, the sink only keeps omega's action total. Without it, with
    `plus_one = False`, a move into a dead end would win vacuously (omega's step is
    "env_action => ...").
  * A start at which no initial valuation is allowed, or every allowed one is
    doomed, is vacuous: reported as unrealizable with that reason.
Solving. The objective is a parity condition with 4 priorities, solved by the nested
fixpoint nu Z4. mu Z3. nu Z2. mu Z1 over omega's controllable predecessor
`omega.symbolic.fixpoint.step` (Moore, plus_one = False), then omega's
`gr1.is_realizable` with `qinit = '\A \E'`:
  4: B (a round over [W] + the task goals, degeneralized by an environment counter
     `cg`) or doomed or `won`;  3: W (a round over the GF assumptions, counter `cb`);
  2: !fol;  1: the rest, and `lost`.
So: GF B (assumptions kept infinitely often and the task met) wins; else FG !W (an
assumption broken) wins only with GF !fol (the environment left the invitations
infinitely often, i.e. the agent did not cause it).
Cross-check: `realizable_gr1` solves the plain GR(1) game with omega's own
`gr1.solve_streett_game` (an environment dead end is then the agent's win, a GF
assumption made impossible too). Our verdict may only be stricter, and only when
there are assumptions: `selftest` and `crosscheck` check that.

Derived-assumption checks (`derived` mode) for a set D of derived conjuncts:
  (a) realizable under declared + D;
  (b) each d in D needed: realizable under declared + D - {d} is false;
  (c) keepable: the environment has a strategy that keeps declared + D for ever against
      every agent behaviour. Computed exactly with omega on the swapped game: omega's
      "sys" is the environment (the booleans e), omega's "env" is the agent (`s`, any
      available move), Mealy (`moore = False`: the environment chooses e' after seeing
      s', as in our timing), `G b` and `G(b -> X c)` in the environment's action and
      initial condition (a dead end is then a loss for the environment), `GF b` as its
      recurrence goals, the agent's init `s = s0`, `qinit = '\A \E'` (the agent's s0
      first, then the environment picks e0: some good e0 suffices, as it is the
      environment's to pick). Winning from the start means every situation reachable
      under that strategy, whatever the agent does, is one from which the environment
      can go on keeping the assumptions. When the declared assumptions alone are not
      keepable in that sense (a declared `GF ra` the agent can break by staying
      away), that is no fault of D: (c) is then judged on the declared `G b` and
      `G(b -> X c)` plus D.
  (d) minimal per formula (`derived --minimal`): no d in D can be replaced by a
      strictly weaker one-literal weakening (`weakenings`) under which declared + D
      is still realizable (in the reading of (b)): `G(b -> X c)` as `G(b & l -> X c)`,
      `G b` as `G(l -> b)`, `GF b` as `GF(b | l)`, `l` a literal over the agent
      propositions d names and the mentioned environment propositions (for `GF b`
      only those), strictly weaker at some letter (a world label with a valuation of
      the mentioned environment propositions) and not true at every letter (that is
      dropping d, which (b) judges). At most `MAX_WEAKENINGS` per conjunct are tried.

Random specs (`gen`, the class `Profile`): grids of 1-3 rows and 2-4 columns of free
cells, walls (`obstacle`), one-way cells (`> < ^ v`: entered only by that move) and
rooms labelled `ra`, `rb`, ..., or explicit worlds of 2-5 states with random
`go`/`back` moves and labels `obstacle`, `r1`, ...; task conjuncts of the
GR(1)-expressible fragment (optionally `G !obstacle`), with small Boolean `p` over
labels and `q` over labels and environment; declared `G b`, `GF b` or `G(b -> X c)`
when there are environment propositions. Two profiles:
  * `classic`: 0-3 environment
    propositions, 1-3 rooms, 1-3 conjuncts of the eight forms, 0-2 assumptions.
  * `wide` (the default): 3-8 environment propositions, 2-5 room labels on
    more room cells (45% instead of 30%), 0-3 conjuncts of the eight forms and 0-8
    distinct reach goals `F p` (`p` a room the world has, mostly), shuffled; `q`, `b`,
    `c` of 1-3 distinct propositions, each atom even odds an environment proposition
    not drawn yet (so that the formulas mention most of them); 0-4 assumptions. The
    world is redrawn (seeded) until some state carries a room. The
    reach goals are drawn last, as many as keep the weight (environment propositions
    the formulas mention plus distinct monitor conjuncts) at most 10: bt-synth's
    explicit game is exponential in that sum, and CI judges 300 specs.
    `--max-weight 0` lifts the cap.
`--env-props`, `--reach-goals` and `--max-weight` override a profile's settings.
Deterministic in the seed and the profile; a spec's first line is the `gen` command
that writes it.

Formulas: our ASCII syntax (`G F X U ! & | -> <-> true false`, parentheses, also `[]`
`<>` `&&` `||` `~` and the Unicode operators), precedence tightest first: unary, `U`
(right), `&`, `|`, `->` (right), `<->`. A name made only of G, F, X before an operand
is a chain of operators (`GF p`); otherwise a proposition.
"""

import contextlib
import dataclasses
import functools
import io
import os
import random
import sys
import tomllib


class Unsupported(Exception):
    """Bad input, or outside the GR(1)-expressible fragment: exit 2."""


# ---------------------------------------------------------------- formulas


def tokenize(text):
    toks = []
    i = 0
    two = {"&&": "&", "||": "|", "->": "->", "=>": "->", "[]": "G", "<>": "F"}
    uni = {"□": "G", "◇": "F", "○": "X", "¬": "!", "∧": "&", "∨": "|", "⇒": "->",
           "→": "->", "⇔": "<->", "↔": "<->", "~": "!"}
    while i < len(text):
        c = text[i]
        if c.isspace():
            i += 1
        elif text.startswith("<->", i):
            toks.append(("op", "<->"))
            i += 3
        elif text[i:i + 2] in two:
            t = two[text[i:i + 2]]
            toks.append(("op", t) if t not in "GF" else ("un", t))
            i += 2
        elif c in uni:
            t = uni[c]
            toks.append(("un", t) if t in ("G", "F", "X", "!") else ("op", t))
            i += 1
        elif c in "!":
            toks.append(("un", "!"))
            i += 1
        elif c in "&|()":
            toks.append(("op", c))
            i += 1
        elif c.isalpha() or c == "_":
            j = i
            while j < len(text) and (text[j].isalnum() or text[j] == "_"):
                j += 1
            toks.append(("id", text[i:j]))
            i = j
        else:
            raise Unsupported(f"unexpected character {c!r} in formula {text!r}")
    return toks


class Parser:
    def __init__(self, text):
        self.text = text
        self.toks = tokenize(text)
        self.i = 0

    def peek(self, k=0):
        j = self.i + k
        return self.toks[j] if j < len(self.toks) else None

    def take(self):
        t = self.peek()
        self.i += 1
        return t

    def expect(self, tok):
        t = self.take()
        if t != tok:
            raise Unsupported(f"expected {tok[1]!r} in {self.text!r}")

    def parse(self):
        f = self.iff()
        if self.peek() is not None:
            raise Unsupported(f"trailing input in {self.text!r}")
        return f

    def iff(self):
        f = self.imp()
        while self.peek() == ("op", "<->"):
            self.take()
            f = ("iff", f, self.imp())
        return f

    def imp(self):
        f = self.disj()
        if self.peek() == ("op", "->"):
            self.take()
            return ("imp", f, self.imp())
        return f

    def disj(self):
        fs = [self.conj()]
        while self.peek() == ("op", "|"):
            self.take()
            fs.append(self.conj())
        return fs[0] if len(fs) == 1 else ("or", fs)

    def conj(self):
        fs = [self.until()]
        while self.peek() == ("op", "&"):
            self.take()
            fs.append(self.until())
        return fs[0] if len(fs) == 1 else ("and", fs)

    def until(self):
        f = self.unary()
        if self.peek() == ("id", "U"):
            self.take()
            return ("U", f, self.until())
        return f

    def starts_operand(self, t):
        return t is not None and (t[0] in ("id", "un") or t == ("op", "("))

    def unary(self):
        t = self.take()
        if t is None:
            raise Unsupported(f"formula {self.text!r} ends early")
        if t[0] == "un":
            return (t[1], self.unary()) if t[1] != "!" else ("not", self.unary())
        if t == ("op", "("):
            f = self.iff()
            self.expect(("op", ")"))
            return f
        if t[0] == "id":
            name = t[1]
            if name == "true":
                return ("const", True)
            if name == "false":
                return ("const", False)
            # A chain of G/F/X before an operand is operators, else a proposition.
            if set(name) <= set("GFX") and self.starts_operand(self.peek()) and not (
                self.peek() == ("id", "U")
            ):
                f = self.unary()
                for op in reversed(name):
                    f = (op, f)
                return f
            return ("prop", name)
        raise Unsupported(f"unexpected {t[1]!r} in {self.text!r}")


def parse(text):
    return Parser(text).parse()


def is_bool(f):
    k = f[0]
    if k in ("const", "prop"):
        return True
    if k == "not":
        return is_bool(f[1])
    if k in ("and", "or"):
        return all(is_bool(g) for g in f[1])
    if k in ("imp", "iff"):
        return is_bool(f[1]) and is_bool(f[2])
    return False


def props_of(f, out=None):
    out = set() if out is None else out
    if f[0] == "prop":
        out.add(f[1])
    elif f[0] in ("and", "or"):
        for g in f[1]:
            props_of(g, out)
    elif f[0] != "const":
        for g in f[1:]:
            props_of(g, out)
    return out


def show(f):
    """Print a formula back in our syntax (fully parenthesised below the top)."""
    k = f[0]
    if k == "const":
        return "true" if f[1] else "false"
    if k == "prop":
        return f[1]
    if k == "not":
        return "!" + show_atom(f[1])
    if k in ("G", "F", "X"):
        return k + show_atom(f[1]) if f[1][0] in ("G", "F", "X") else k + " " + show_atom(f[1])
    if k == "and":
        return " & ".join(show_atom(g) for g in f[1])
    if k == "or":
        return " | ".join(show_atom(g) for g in f[1])
    if k == "imp":
        return f"{show_atom(f[1])} -> {show_atom(f[2])}"
    if k == "iff":
        return f"{show_atom(f[1])} <-> {show_atom(f[2])}"
    if k == "U":
        return f"{show_atom(f[1])} U {show_atom(f[2])}"
    raise ValueError(f)


def show_atom(f):
    if f[0] in ("const", "prop", "not", "G", "F", "X"):
        return show(f)
    return "(" + show(f) + ")"


def conjuncts(f):
    if f[0] == "and":
        out = []
        for g in f[1]:
            out.extend(conjuncts(g))
        return out
    if f == ("const", True):
        return []
    return [f]


def classify_task(f):
    """One task conjunct as (kind, q, p) of the GR(1)-expressible fragment."""
    T = ("const", True)
    if f[0] == "F" and is_bool(f[1]):
        return ("F", T, f[1])
    if f[0] == "G":
        g = f[1]
        if is_bool(g):
            return ("safe", T, g)  # G p and G(q -> p): a letter-wise invariant
        if g[0] == "F" and is_bool(g[1]):
            return ("GF", T, g[1])
        if g[0] == "imp" and is_bool(g[1]):
            q, r = g[1], g[2]
            if r[0] == "F" and is_bool(r[1]):
                return ("resp", q, r[1])
            if r[0] == "G" and r[1][0] == "F" and is_bool(r[1][1]):
                return ("cgf", q, r[1][1])
            if r[0] == "X" and is_bool(r[1]):
                return ("next", q, r[1])
            if r[0] == "G" and is_bool(r[1]):
                return ("trig", q, r[1])
    raise Unsupported(f"task conjunct `{show(f)}` is outside the GR(1)-expressible fragment")


def classify_assumption(f):
    if f[0] == "G":
        g = f[1]
        if is_bool(g):
            return ("G", g, None)
        if g[0] == "F" and is_bool(g[1]):
            return ("GF", g[1], None)
        if g[0] == "imp" and is_bool(g[1]) and g[2][0] == "X" and is_bool(g[2][1]):
            return ("trans", g[1], g[2][1])
    raise Unsupported(f"assumption `{show(f)}` is outside the GR(1)-expressible fragment")


# ---------------------------------------------------------------- the spec file

MOVES = {"north": (-1, 0), "south": (1, 0), "east": (0, 1), "west": (0, -1)}


class World:
    """A finite transition system: states, labels, successors, start."""

    def __init__(self, names, labels, succ, s0, props):
        self.names = names  # state names, for messages
        self.labels = labels  # list of sets of agent propositions
        self.succ = succ  # list of sets of successor states (stay included)
        self.s0 = s0
        self.props = props  # every agent proposition a formula may name


def as_list(v):
    if v is None:
        return []
    return [v] if isinstance(v, str) else list(v)


def read_grid(w):
    legend = {}
    props = []
    for ch, entry in (w.get("legend") or {}).items():
        if len(ch) != 1:
            raise Unsupported(f"legend key {ch!r} is not one character")
        if isinstance(entry, dict):
            labels = list(entry.get("labels", []))
            enter = entry.get("enter")
            enter = set(MOVES) if enter is None else set(enter)
        else:
            labels, enter = list(entry), set(MOVES)
        for lab in labels:
            if lab not in props:
                props.append(lab)
        legend[ch] = (frozenset(labels), enter)
    for lab in w.get("propositions", []):  # labels no cell carries
        if lab not in props:
            props.append(lab)
    lines = w["map"].split("\n")
    while lines and lines[-1] == "":
        lines.pop()
    if not lines:
        raise Unsupported("empty map")
    cols = len(lines[0])
    if any(len(line) != cols for line in lines):
        raise Unsupported("ragged map")
    rows = len(lines)
    start = w.get("start", "S")
    cells = []
    start_cell = None
    for r, line in enumerate(lines):
        for c, ch in enumerate(line):
            if isinstance(start, str) and ch == start:
                if start_cell is not None:
                    raise Unsupported("two start cells")
                start_cell = (r, c)
                cells.append(legend.get(ch, (frozenset(), set(MOVES))))
            elif ch in legend:
                cells.append(legend[ch])
            else:
                raise Unsupported(f"map character {ch!r} not in the legend")
    if isinstance(start, list):
        start_cell = (int(start[0]), int(start[1]))
        if not (0 <= start_cell[0] < rows and 0 <= start_cell[1] < cols):
            raise Unsupported("start outside the map")
    if start_cell is None:
        raise Unsupported("no start cell")
    n = rows * cols
    succ = []
    for r in range(rows):
        for c in range(cols):
            out = {r * cols + c}
            for move, (dr, dc) in MOVES.items():
                r2, c2 = r + dr, c + dc
                if 0 <= r2 < rows and 0 <= c2 < cols and move in cells[r2 * cols + c2][1]:
                    out.add(r2 * cols + c2)
            succ.append(out)
    names = [f"({r},{c})" for r in range(rows) for c in range(cols)]
    labels = [set(cells[i][0]) for i in range(n)]
    return World(names, labels, succ, start_cell[0] * cols + start_cell[1], props)


def read_explicit(w):
    names = list(w["states"])
    index = {s: i for i, s in enumerate(names)}
    if len(index) != len(names) or not names:
        raise Unsupported("bad state list")
    actions = set(w.get("actions", []))
    succ = [{i} for i in range(len(names))]
    for t in w.get("transitions", []):
        if t["action"] not in actions and t["action"] != "stay":
            raise Unsupported(f"unknown action {t['action']!r}")
        succ[index[t["from"]]].add(index[t["to"]])
    props = list(w.get("propositions", []))
    labels = [set() for _ in names]
    for s, labs in (w.get("labels") or {}).items():
        if s not in index:
            raise Unsupported(f"labels for unknown state {s!r}")
        for lab in labs:
            labels[index[s]].add(lab)
            if lab not in props:
                props.append(lab)
    if "initial" not in w or w["initial"] not in index:
        raise Unsupported("no initial state")
    return World(names, labels, succ, index[w["initial"]], props)


class Spec:
    def __init__(self, world, env, task, assumptions):
        self.world = world
        self.env = env  # environment proposition names
        self.task = task  # list of classified task parts
        self.assumptions = assumptions  # list of classified assumption parts


def load_text(text, extra_assumptions=()):
    try:
        raw = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise Unsupported(f"TOML: {e}")
    w = raw.get("world") or {}
    kind = w.get("kind")
    if kind == "grid":
        world = read_grid(w)
    elif kind == "explicit":
        world = read_explicit(w)
    else:
        raise Unsupported(f"unknown world kind {kind!r}")
    env = list(raw.get("environment", []))
    known = set(env) | set(world.props)
    task = []
    for f in conjuncts(parse(raw["task"])):
        task.append(classify_task(f))
    assumptions = []
    for text_a in as_list(raw.get("assumptions")) + list(extra_assumptions):
        for f in conjuncts(parse(text_a)):
            assumptions.append(classify_assumption(f))
    mentioned = set()
    for part in task + assumptions:
        for g in part[1:]:
            if g is not None:
                unknown = props_of(g) - known
                if unknown:
                    raise Unsupported(f"unknown proposition(s) {sorted(unknown)}")
                mentioned |= props_of(g)
    # An environment proposition no formula mentions changes nothing: left out.
    return Spec(world, [e for e in env if e in mentioned], task, assumptions)


def load(path, extra_assumptions=()):
    with open(path, encoding="utf-8") as fh:
        return load_text(fh.read(), extra_assumptions)


# ---------------------------------------------------------------- the omega game


CUDD_CACHE_SLOTS = 2**12


class _SmallCudd:
    """What omega's `fol` module calls for a new BDD manager: CUDD with a 4096-slot
    computed table instead of dd's 2^18 (8 MB to allocate and clear for every game, a
    third of a small spec's time). CUDD grows the table as it needs: only speed changes."""

    @staticmethod
    def BDD():
        import dd.cudd

        return dd.cudd.BDD(initial_cache_size=CUDD_CACHE_SLOTS)


def _omega():
    from omega.games import gr1
    from omega.symbolic import fol
    from omega.symbolic import temporal as trl

    if getattr(fol, "_bdd", None).__name__ == "dd.cudd":
        fol._bdd = _SmallCudd
    return gr1, trl


def _expr(aut, text):
    """`aut.add_expr(text)`, once per automaton: the same small expressions (`s' = 3`,
    `e1'`) recur, and omega parses each afresh."""
    cache = aut.__dict__.setdefault("_referee_exprs", {})
    if text not in cache:
        cache[text] = aut.add_expr(text)
    return cache[text]


class Encoder:
    """Boolean formulas over labels and environment propositions as BDDs."""

    def __init__(self, aut, world, env_var):
        self.aut = aut
        self.world = world
        self.env_var = env_var  # env proposition -> omega variable name
        self.cache = {}

    def state_is(self, k, primed):
        return _expr(self.aut, f"s{chr(39) if primed else ''} = {k}")

    def label(self, name, where):
        key = (name, where)
        if key not in self.cache:
            states = [k for k, labs in enumerate(self.world.labels) if name in labs]
            if isinstance(where, int):  # a constant state
                u = self.aut.true if where in states else self.aut.false
            else:
                u = self.aut.false
                for k in states:
                    u |= self.state_is(k, where == "next")
            self.cache[key] = u
        return self.cache[key]

    def bdd(self, f, where):
        """`where`: "cur" (s, e), "next" (s', e'), or a state index (that state, e)."""
        a = self.aut
        k = f[0]
        if k == "const":
            return a.true if f[1] else a.false
        if k == "prop":
            if f[1] in self.env_var:
                v = self.env_var[f[1]]
                return _expr(a, v + "'" if where == "next" else v)
            return self.label(f[1], where)
        if k == "not":
            return ~self.bdd(f[1], where)
        if k == "and":
            u = a.true
            for g in f[1]:
                u &= self.bdd(g, where)
            return u
        if k == "or":
            u = a.false
            for g in f[1]:
                u |= self.bdd(g, where)
            return u
        if k == "imp":
            return ~self.bdd(f[1], where) | self.bdd(f[2], where)
        if k == "iff":
            return a.apply("<=>", self.bdd(f[1], where), self.bdd(f[2], where))
        raise ValueError(f)


def _iff(aut, u, v):
    return aut.apply("<=>", u, v)


def _new_aut(trl, world, env_names, extra_env_bits, env_is_sys_player=False):
    aut = trl.Automaton()
    n = len(world.succ)
    env_var = {name: f"e{i}" for i, name in enumerate(env_names)}
    bits = {v: "bool" for v in env_var.values()}
    bits.update({b: "bool" for b in extra_env_bits})
    decl = dict(bits)
    decl["s"] = (0, max(n - 1, 1))
    aut.declare_variables(**decl)
    envs = list(env_var.values()) + list(extra_env_bits)
    if env_is_sys_player:
        aut.varlist = {"env": ["s"], "sys": envs}
    else:
        aut.varlist = {"env": envs, "sys": ["s"]}
    aut.prime_varlists()
    return aut, Encoder(aut, world, env_var)


def _moves(aut, world):
    u = aut.false
    for k, out in enumerate(world.succ):
        v = aut.false
        for j in out:
            v |= _expr(aut, f"s' = {j}")
        u |= _expr(aut, f"s = {k}") & v
    return u


def _env_safety(aut, enc, spec, where_now, where_next):
    """The `G b` and `G(b -> X c)` assumptions on one environment move."""
    u = aut.true
    for kind, b, c in spec.assumptions:
        if kind == "G":
            u &= enc.bdd(b, where_next)
        elif kind == "trans":
            u &= ~enc.bdd(b, where_now) | enc.bdd(c, where_next)
    return u


def _initial_env(aut, enc, spec):
    u = aut.true
    for kind, b, _ in spec.assumptions:
        if kind == "G":
            u &= enc.bdd(b, spec.world.s0)
    return u


def _fair(aut, enc, spec, relation):
    """States (s, e) with an infinite path, both players cooperating, that keeps the
    safety assumptions (`relation`) and visits every `GF b` infinitely often
    (Emerson-Lei: nu Z. /\_j EX E[true U (Z & b_j)])."""
    from omega.symbolic import prime as prm

    nxt = ["s'"] + [v + "'" for v in enc.env_var.values()]

    def ex(z):
        return aut.exist(nxt, relation & prm.prime(z, aut))

    bs = [enc.bdd(b, "cur") for kind, b, _ in spec.assumptions if kind == "GF"] or [aut.true]
    z = aut.true
    while True:
        new = z
        for b in bs:
            y = aut.false
            while True:
                y2 = (z & b) | ex(y)
                if y2 == y:
                    break
                y = y2
            new &= ex(y)
        if new == z:
            return z
        z = new


def _task_game(spec, plain):
    """The agent's game, or a string saying why the start is vacuous.

    `plain`: standard LTL, an environment dead end is the agent's win.
    Otherwise (the project's reading): positions from which the environment cannot keep
    its assumptions even with a cooperating agent (`doomed`) are the agent's win, the
    agent picks an invitation (booleans `i<k>`) for the environment's next valuation
    that keeps a non-doomed position non-doomed, and the environment bit `fol` says
    whether the last valuation followed it.
    """
    gr1, trl = _omega()
    mon = []  # (bit, kind, q, p)
    for i, (kind, q, p) in enumerate(spec.task):
        if kind in ("F", "resp", "cgf", "trig"):
            mon.append((f"m{i}", kind, q, p))
    live = [b for kind, b, _ in spec.assumptions if kind == "GF"]
    extra = [m[0] for m in mon] + ["bad", "lost", "won"] + ([] if plain else ["fol"])
    aut, enc = _new_aut(trl, spec.world, spec.env, extra)
    invs = [] if plain else [f"i{k}" for k in range(len(spec.env))]
    if invs:
        aut.declare_variables(**{v: "bool" for v in invs})
        aut.varlist["sys"] = aut.varlist["sys"] + invs
    if not plain and len(live) > 1:
        aut.declare_variables(cb=(0, len(live) - 1))
        aut.varlist["env"] = aut.varlist["env"] + ["cb"]
    aut.prime_varlists()
    s0 = spec.world.s0
    A = functools.partial(_expr, aut)
    bad, lost, won = A("bad"), A("lost"), A("won")
    badp, lostp, wonp = A("bad'"), A("lost'"), A("won'")
    env_vars = list(enc.env_var.values())
    primed_env = [v + "'" for v in env_vars]

    core = _env_safety(aut, enc, spec, "cur", "next")
    moves = _moves(aut, spec.world)
    dead = ~aut.exist(primed_env, core) if primed_env else ~core
    if plain:
        doomed = aut.false
    else:
        doomed = ~_fair(aut, enc, spec, moves & core)

    # Initial condition: over environment variables only, s0 substituted.
    init_env = _initial_env(aut, enc, spec)
    if aut.exist(env_vars, init_env) == aut.false:
        return "vacuous start: no initial valuation satisfies the G b assumptions"
    at_s0 = aut.let({"s": s0}, doomed)
    if aut.exist(env_vars, init_env & ~at_s0) == aut.false:
        return "vacuous start: the environment cannot keep its assumptions from any initial valuation"
    viol0 = aut.false
    for bit, kind, q, p in mon:
        v = A(bit)
        qs, ps = enc.bdd(q, s0), enc.bdd(p, s0)
        if kind == "F":
            init_env &= _iff(aut, v, ps)
        elif kind == "resp":
            init_env &= _iff(aut, v, qs & ~ps)
        elif kind == "cgf":
            init_env &= _iff(aut, v, qs)
        elif kind == "trig":
            init_env &= _iff(aut, v, qs)
            viol0 |= qs & ~ps
    for kind, q, p in spec.task:
        if kind == "safe":
            viol0 |= ~enc.bdd(p, s0)
    init_env &= _iff(aut, bad, viol0) & ~lost & ~won

    # The environment's move: assumptions, then deterministic monitor updates.
    upd = aut.true
    viol = aut.false
    for bit, kind, q, p in mon:
        v, vp = A(bit), A(bit + "'")
        qn, pn = enc.bdd(q, "next"), enc.bdd(p, "next")
        if kind == "F":
            upd &= _iff(aut, vp, v | pn)
        elif kind == "resp":
            upd &= _iff(aut, vp, (v | qn) & ~pn)
        elif kind == "cgf":
            upd &= _iff(aut, vp, v | qn)
        elif kind == "trig":
            upd &= _iff(aut, vp, v | qn)
            viol |= (v | qn) & ~pn
    for kind, q, p in spec.task:
        if kind == "safe":
            viol |= ~enc.bdd(p, "next")
        elif kind == "next":
            viol |= enc.bdd(q, "cur") & ~enc.bdd(p, "next")
    upd &= _iff(aut, badp, bad | viol)
    sys_action = moves
    wrap = aut.true
    if not plain:
        from omega.symbolic import prime as prm

        follow = aut.true
        for e, i in zip(env_vars, invs):
            follow &= _iff(aut, A(e + "'"), A(i + "'"))
        upd &= _iff(aut, A("fol'"), follow)
        init_env &= A("fol")
        rename = {e + "'": i + "'" for e, i in zip(env_vars, invs)}
        legal = aut.let(rename, core & ~prm.prime(doomed, aut)) if rename else core & ~prm.prime(doomed, aut)
        sys_action &= lost | won | doomed | legal
        # Degeneralized GF assumptions: `wrap` when the counter completes a round.
        bs = [enc.bdd(b, "cur") for b in live]
        if len(bs) == 1:
            wrap = bs[0]
        elif bs:
            n = len(bs)
            init_env &= A("cb = 0")
            wrap = A(f"cb = {n - 1}") & bs[-1]
            for j, bj in enumerate(bs):
                here = A(f"cb = {j}")
                upd &= ~here | (bj & A(f"cb' = {(j + 1) % n}")) | (~bj & A(f"cb' = {j}"))
    free = ~lost & ~won
    if plain:
        env_action = ((free & ~lostp & ~wonp & core & upd) | (free & dead & wonp & ~lostp)
                      | (lost & lostp & ~wonp) | (won & wonp & ~lostp))
    else:
        env_action = ((free & ~doomed & ~lostp & ~wonp & core & upd)
                      | (free & ~doomed & dead & lostp & ~wonp)
                      | (free & doomed & wonp & ~lostp)
                      | (lost & lostp & ~wonp) | (won & wonp & ~lostp))

    goals = [~bad]
    for bit, kind, q, p in mon:
        if kind == "F":
            goals.append(A(bit))
        elif kind == "resp":
            goals.append(~A(bit))
        elif kind == "cgf":
            goals.append(~A(bit) | enc.bdd(p, "cur"))
    for kind, q, p in spec.task:
        if kind == "GF":
            goals.append(enc.bdd(p, "cur"))
    # The sinks: `lost` meets no goal and every assumption, `won` every goal.
    goals = [(g & ~lost) | won for g in goals]
    env_live = [(enc.bdd(b, "cur") & ~won) | lost for b in live]

    aut.init["env"] = init_env
    aut.init["sys"] = A(f"s = {s0}")
    aut.action["env"] = env_action
    aut.action["sys"] = sys_action
    aut.moore = True
    aut.plus_one = False
    aut.qinit = r"\A \E"
    aut.build()
    win_now = free & doomed | won
    return aut, goals, env_live, (wrap & free) | won, win_now


def _initially_winning(gr1, aut, z):
    with contextlib.redirect_stdout(io.StringIO()):
        return gr1.is_realizable(z, aut)


def realizable_gr1(spec):
    """Standard GR(1) with omega's Streett solver: the agent wins whenever the
    environment breaks an assumption, a dead end or a `GF b` it made impossible."""
    gr1, _ = _omega()
    game = _task_game(spec, plain=True)
    if isinstance(game, str):
        return False, game
    aut, goals, env_live, _, _ = game
    aut.win["[]<>"] = goals
    aut.win["<>[]"] = [~b for b in env_live] or [aut.false]
    z, _, _ = gr1.solve_streett_game(aut)
    ok = _initially_winning(gr1, aut, z)
    return ok, "" if ok else "the environment wins from some allowed initial valuation"


def _counter_goal(aut, goals, name):
    """Degeneralize GF g_0 & ... & GF g_n-1 into GF done with a counter `name`."""
    n = len(goals)
    if n == 1:
        return goals[0], aut.true, aut.true
    aut.declare_variables(**{name: (0, n - 1)})
    aut.varlist["env"] = aut.varlist["env"] + [name]
    aut.prime_varlists()
    A = functools.partial(_expr, aut)
    upd = aut.true
    for j, g in enumerate(goals):
        here = A(f"{name} = {j}")
        upd &= ~here | (g & A(f"{name}' = {(j + 1) % n}")) | (~g & A(f"{name}' = {j}"))
    return A(f"{name} = {n - 1}") & goals[-1], upd, A(f"{name} = 0")


def _parity4(aut, prios):
    """Win set of max-parity with priorities 4 > 3 > 2 > 1 (even wins): nested fixpoints."""
    from omega.symbolic import fixpoint as fx

    ea, sa = aut.action["env"], aut.action["sys"]

    def cpre(z):
        return fx.step(ea, sa, z, aut)

    p4, p3, p2, p1 = prios
    z4 = aut.true
    while True:
        c4 = p4 & cpre(z4)
        z3 = aut.false
        while True:
            c3 = c4 | (p3 & cpre(z3))
            z2 = aut.true
            while True:
                c2 = c3 | (p2 & cpre(z2))
                z1 = aut.false
                while True:
                    n1 = c2 | (p1 & cpre(z1))
                    if n1 == z1:
                        break
                    z1 = n1
                if z1 == z2:
                    break
                z2 = z1
            if z2 == z3:
                break
            z3 = z2
        if z3 == z4:
            return z4
        z4 = z3


def realizable(spec):
    """(bool, reason) in the project's reading (see the module docstring)."""
    gr1, _ = _omega()
    game = _task_game(spec, plain=False)
    if isinstance(game, str):
        return False, game
    aut, goals, _, wrap, win_now = game
    # Strong objective (A -> T), weak objective (FG fol -> A) off the doomed positions:
    # the parity condition GF(B | doomed) | (FG !W & GF !fol), B the round over
    # [W] + goals, W the round over the GF assumptions.
    big, upd, init = _counter_goal(aut, [wrap] + goals, "cg")
    aut.action["env"] = aut.action["env"] & upd
    aut.init["env"] = aut.init["env"] & init
    lost = aut.add_expr("lost")
    p4 = (big | win_now) & ~lost
    p3 = wrap & ~p4 & ~lost
    p2 = ~aut.add_expr("fol") & ~p4 & ~p3 & ~lost
    p1 = ~p4 & ~p3 & ~p2
    z = _parity4(aut, (p4, p3, p2, p1))
    ok = _initially_winning(gr1, aut, z)
    return ok, "" if ok else "the environment wins from some allowed initial valuation"


def keepable(spec):
    """Whether the environment can keep all the spec's assumptions against any agent."""
    gr1, trl = _omega()
    aut, enc = _new_aut(trl, spec.world, spec.env, [], env_is_sys_player=True)
    init = _initial_env(aut, enc, spec)
    aut.init["env"] = aut.add_expr(f"s = {spec.world.s0}")
    aut.init["sys"] = init
    aut.action["env"] = _moves(aut, spec.world)
    aut.action["sys"] = _env_safety(aut, enc, spec, "cur", "next")
    goals = [enc.bdd(b, "cur") for kind, b, _ in spec.assumptions if kind == "GF"]
    aut.win["[]<>"] = goals or [aut.true]
    aut.win["<>[]"] = [aut.false]
    aut.moore = False
    aut.plus_one = False
    aut.qinit = r"\A \E"
    if init == aut.false:
        return False
    z, _, _ = gr1.solve_streett_game(aut)
    with contextlib.redirect_stdout(io.StringIO()):
        return gr1.is_realizable(z, aut)


def check_derived(text, derived, minimal=False):
    """(a) realizable with declared + derived, (b) each needed, (c) keepable; with
    `minimal`, also (d) `minimal`: per conjunct, the one-literal weakenings under which
    the agent still wins, and `untried`: per conjunct, the weakenings past
    `MAX_WEAKENINGS` left out (`derived_minimal`).

    (c) is judged on declared + derived when the declared assumptions are keepable on
    their own; when they are not (a declared `GF b` the agent alone can break, say),
    that is no fault of the derived set, and (c) is judged on the declared `G b` and
    `G(b -> X c)` plus the derived set.
    """
    full = load_text(text, derived)
    a, _ = realizable(full)
    needed = []
    for i in range(len(derived)):
        rest = derived[:i] + derived[i + 1:]
        needed.append(not realizable(load_text(text, rest))[0])
    declared = load_text(text)
    if keepable(declared):
        keep = keepable(full)
    else:
        n = len(declared.assumptions)
        safety = [p for p in declared.assumptions if p[0] != "GF"]
        keep = keepable(Spec(full.world, full.env, full.task, safety + full.assumptions[n:]))
    res = {"realizable": a, "needed": needed, "keepable": keep}
    if minimal:
        m = derived_minimal(text, derived)
        res["minimal"] = [wins for wins, _ in m]
        res["untried"] = [left for _, left in m]
    return res


# ---------------------------------------------------------------- minimality of derived sets

MAX_WEAKENINGS = 16  # per derived conjunct, the realizability checks `derived_minimal` makes


def _letters(spec):
    """The spec's letters: every distinct world label x every valuation of the mentioned
    environment propositions, as (labels, true environment propositions) pairs."""
    import itertools

    labels = []
    for labs in spec.world.labels:
        if frozenset(labs) not in labels:
            labels.append(frozenset(labs))
    vals = [frozenset(n for n, bit in zip(spec.env, bits) if bit)
            for bits in itertools.product([False, True], repeat=len(spec.env))]
    return [(labs, e) for labs in labels for e in vals]


def _holds_somewhere(f, letters):
    return any(_eval(f, labs, e) for labs, e in letters)


def weakenings(text, formula, limit=None):
    """The strictly weaker one-literal forms of a derived `formula` on the spec `text`'s
    world (at most `limit`, in a fixed order), as formula texts:
      * `G(b -> X c)` as `G((b) & l -> X(c))`, strictly weaker when `b & !l` holds at
        some letter;
      * `G b` as `G(l -> (b))`, strictly weaker when `!b & !l` holds at some letter;
      * `GF b` as `GF((b) | l)`, strictly weaker when `l & !b` holds at some letter.
    A letter is a label of some world state with a valuation of the environment
    propositions the spec (with `formula`) mentions. `l` ranges over the literals (atom,
    then its negation) of the agent propositions the conjunct's own formulas name
    (in the order the world declares them), then of the mentioned environment
    propositions (in declaration order); for `GF b` over environment propositions only. A weakening
    that holds on every letter (`b & l`, resp. `l & !b`, `!b & !l`, holds nowhere) is
    equivalent to dropping the conjunct, which `check_derived`'s `needed` judges: left
    out. Other forms (none the referee reads) have no weakening."""
    spec = load_text(text, [formula])
    letters = _letters(spec)
    parts = conjuncts(parse(formula))
    out = []
    for i, f in enumerate(parts):
        kind, b, c = classify_assumption(f)
        own = props_of(b) | (props_of(c) if c is not None else set())
        atoms = ([] if kind == "GF" else [p for p in spec.world.props if p in own]) + list(spec.env)
        for atom in atoms:
            for lit in (("prop", atom), ("not", ("prop", atom))):
                if kind == "trans":
                    strict = _holds_somewhere(("and", [b, ("not", lit)]), letters)
                    useful = _holds_somewhere(("and", [b, lit]), letters)
                    new = f"G(({show(b)}) & {show(lit)} -> X({show(c)}))"
                elif kind == "G":
                    strict = _holds_somewhere(("and", [("not", b), ("not", lit)]), letters)
                    useful = _holds_somewhere(("and", [("not", b), lit]), letters)
                    new = f"G({show(lit)} -> ({show(b)}))"
                else:  # GF
                    strict = _holds_somewhere(("and", [lit, ("not", b)]), letters)
                    useful = _holds_somewhere(("and", [("not", b), ("not", lit)]), letters)
                    new = f"GF(({show(b)}) | {show(lit)})"
                if strict and useful:
                    rest = [show(g) for g in parts[:i] + parts[i + 1:]]
                    out.append(" & ".join([new] + rest) if rest else new)
    return out if limit is None else out[:limit]


def derived_minimal(text, derived, limit=MAX_WEAKENINGS):
    """Per derived conjunct, (the weakenings among the first `limit` of `weakenings`
    under which declared + the other derived conjuncts + the weakening is still
    realizable, in the reading `realizable` and `check_derived`'s `needed` use; how many
    weakenings past `limit` were not tried). Minimal: every list empty."""
    out = []
    for i, d in enumerate(derived):
        ws = weakenings(text, d)
        wins = [w for w in ws[:limit]
                if realizable(load_text(text, derived[:i] + [w] + derived[i + 1:]))[0]]
        out.append((wins, max(0, len(ws) - limit)))
    return out


# ---------------------------------------------------------------- random specs

LABELS = ["ra", "rb", "rc", "rd", "re", "rf"]  # grid rooms; the map character is the second letter
EXPLICIT_LABELS = ["r1", "r2", "r3", "r4", "r5", "r6"]
ONE_WAY = {">": "east", "<": "west", "^": "north", "v": "south"}
FORMS = ["G", "F", "GF", "resp", "cgf", "next", "race", "trig"]


@dataclasses.dataclass(frozen=True)
class Profile:
    """What `gen_spec` draws. Every count is drawn with `rng.choice` from a tuple (a
    value listed twice is twice as likely): `env` environment propositions, `other`
    conjuncts of the eight forms below, `reach` further `F p` conjuncts (with any, the
    task's conjuncts are then shuffled), `assumptions` declared assumptions (when there
    are environment propositions), `labels` room labels (of the first `max(labels)`);
    `atoms` the count of distinct propositions in each Boolean `q`, `b` and `c` (empty:
    the first generator's `_bool`, one or two), `fresh` the chance that an atom is an
    environment proposition not drawn yet (so that the formulas mention more of them),
    `rooms` the share of room cells (and of room labels per explicit state). `max_weight` (0: none) caps the reach
    goals: the environment propositions the formulas mention plus the monitor conjuncts
    (`F p`, `G(q -> F p)`, `G(q -> GF p)`, `G(q -> G p)`, distinct) stay within it, the
    reach goals drawn last among the values of `reach` that fit. `flags`: the overrides,
    as `gen`'s options, to name in the spec's first line."""

    name: str
    env: tuple
    other: tuple
    reach: tuple = ()
    assumptions: tuple = (0, 0, 1, 1, 2)
    labels: tuple = (1, 2, 3)
    atoms: tuple = ()
    fresh: float = 0.0
    rooms: float = 0.3
    max_weight: int = 0
    flags: str = ""

    def with_ranges(self, env=None, reach=None, max_weight=None):
        """The profile with `env` / `reach` (a (lo, hi) pair, inclusive) drawn uniformly,
        and `max_weight` if given."""
        p = self
        if max_weight is not None:
            p = dataclasses.replace(p, max_weight=max_weight, flags=p.flags + f" --max-weight {max_weight}")
        if env is not None:
            p = dataclasses.replace(p, env=tuple(range(env[0], env[1] + 1)),
                                    flags=p.flags + f" --env-props {env[0]}-{env[1]}")
        if reach is not None:
            p = dataclasses.replace(p, reach=tuple(range(reach[0], reach[1] + 1)),
                                    flags=p.flags + f" --reach-goals {reach[0]}-{reach[1]}")
        return p

    def describe(self):
        def span(t):
            return f"{min(t)}-{max(t)}" if t else "none"

        return (f"{self.name}{self.flags} (environment propositions {span(self.env)}, reach goals "
                f"{span(self.reach)}, other conjuncts {span(self.other)}, assumptions "
                f"{span(self.assumptions)}, weight {self.max_weight or 'not'} capped)")


PROFILES = {
    # Small specs: 0-3 environment propositions, 1-3
    # conjuncts of the eight forms, 0-2 assumptions.
    "classic": Profile("classic", env=(0, 1, 1, 2, 2, 3), other=(1, 2, 3)),
    # 3-8 environment propositions, 0-8 reach goals mixed with 0-3
    # conjuncts of the eight forms, 0-4 assumptions, on the same small worlds.
    "wide": Profile("wide", env=tuple(range(3, 9)), other=(0, 1, 1, 2, 2, 3),
                    reach=tuple(range(0, 9)), assumptions=(0, 1, 1, 2, 2, 3, 4),
                    labels=(2, 3, 4, 4, 5), atoms=(1, 2, 2, 3), fresh=0.5, rooms=0.45,
                    max_weight=10),
}
DEFAULT_PROFILE = "wide"


def parse_range(text):
    """`LO-HI` (or one number) as an inclusive (lo, hi) pair."""
    lo, _, hi = text.partition("-")
    lo, hi = int(lo), int(hi or lo)
    if not 0 <= lo <= hi:
        raise ValueError(f"bad range {text!r}")
    return lo, hi


def add_profile_args(ap):
    ap.add_argument("--profile", choices=sorted(PROFILES), default=DEFAULT_PROFILE,
                    help=f"the random specs' shape (default {DEFAULT_PROFILE})")
    ap.add_argument("--env-props", type=parse_range, metavar="LO-HI",
                    help="environment propositions, overriding the profile's")
    ap.add_argument("--reach-goals", type=parse_range, metavar="LO-HI",
                    help="reach goals `F p`, overriding the profile's")
    ap.add_argument("--max-weight", type=int, metavar="N",
                    help="cap on mentioned environment propositions + monitor conjuncts (0: none)")


def profile_from_args(a):
    return PROFILES[a.profile].with_ranges(a.env_props, a.reach_goals, a.max_weight)


def weight(task, assumptions, env):
    """The environment propositions `task` and `assumptions` (formula texts) mention,
    plus the distinct monitor conjuncts of `task`."""
    mentioned = set(env) & set().union(*(props_of(parse(t)) for t in task + assumptions))
    parts = [parse(t) for t in task]
    monitors = {show(f) for f in parts if classify_task(f)[0] in ("F", "resp", "cgf", "trig")}
    return len(mentioned) + len(monitors)


def _bool(rng, props, depth=1):
    """A small Boolean formula over `props`."""
    if not props:
        return "true"
    r = rng.random()
    atom = rng.choice(props)
    if depth <= 0 or r < 0.45:
        return atom
    rest = [p for p in props if p != atom]
    if r < 0.65 or not rest:
        return "!" + atom
    other = _bool(rng, rest, depth - 1)
    op = rng.choice(["&", "|", "->"])
    return f"({atom} {op} {other})"


def _cond(rng, props, prof, env, seen):
    """A Boolean `q`, `b` or `c` over `props` as the profile draws it. With `atoms`, each
    atom is, with chance `fresh`, an environment proposition no formula mentions yet
    (`seen` holds those some formula does), else any proposition of `props` not in it
    yet."""
    if not prof.atoms or not props:
        return _bool(rng, props)
    atoms = []
    for _ in range(min(rng.choice(prof.atoms), len(props))):
        new = [p for p in props if p in env and p not in seen and p not in atoms]
        if new and rng.random() < prof.fresh:
            atoms.append(rng.choice(new))
        else:
            atoms.append(rng.choice([p for p in props if p not in atoms]))
        if atoms[-1] in env:
            seen.add(atoms[-1])
    f = None
    for a in atoms:
        a = "!" + a if rng.random() < 0.3 else a
        f = a if f is None else f"({a} {rng.choice(['&', '|', '->'])} {f})"
    return f


def _gen_world(rng, labels, rooms):
    """A grid of 1-3 rows and 2-4 columns, or an explicit world of 2-5 states: (its
    TOML lines, its propositions, the labels some state carries). `rooms`: the chance
    that a cell is a room, or that a state carries a given room label."""
    if rng.random() < 0.6:
        rows, cols = rng.randint(1, 3), rng.randint(2, 4)
        if rows * cols < 3:
            cols = 3
        used = rng.sample(LABELS[:max(labels)], rng.choice(labels))
        cells = []
        for _ in range(rows * cols):
            r = rng.random()
            if r < 0.75 - rooms:
                cells.append(".")
            elif r < 0.9 - rooms:
                cells.append("#")
            elif r < 1 - rooms:
                cells.append(rng.choice(list(ONE_WAY)))
            else:
                cells.append(rng.choice(used)[1])  # 'a' for ra, ...
        free = [i for i, c in enumerate(cells) if c != "#"]
        if not free:
            cells[0] = "."
            free = [0]
        start = rng.choice(free)
        grid = ["".join(cells[r * cols:(r + 1) * cols]) for r in range(rows)]
        props = ["obstacle"] + used
        world = ["[world]", 'kind = "grid"', f"start = [{start // cols}, {start % cols}]",
                 'map = """', *grid, '"""', "", "[world.legend]",
                 '"#" = ["obstacle"]', '"." = []']
        for lab in used:
            world.append(f'"{lab[1]}" = ["{lab}"]')
        for ch, move in ONE_WAY.items():
            world.append(f'"{ch}" = {{ labels = [], enter = ["{move}"] }}')
        return world, props, [lab for lab in used if lab[1] in cells]
    n = rng.randint(2, 5)
    states = [f"s{i}" for i in range(n)]
    used = EXPLICIT_LABELS[: rng.choice(labels)]
    props = ["obstacle"] + used
    trans = []
    for i in range(n):
        for act in ("go", "back"):
            if rng.random() < 0.6:
                trans.append(f'{{ from = "s{i}", action = "{act}", to = "s{rng.randrange(n)}" }}')
    world = ["[world]", 'kind = "explicit"', f"states = {states!r}".replace("'", '"'),
             'actions = ["go", "back"]', 'initial = "s0"',
             f"propositions = {props!r}".replace("'", '"'),
             "transitions = [" + ", ".join(trans) + "]", "", "[world.labels]"]
    present = set()
    for i in range(1, n):
        labs = [p for p in props if rng.random() < (0.12 if p == "obstacle" else rooms)]
        if labs:
            world.append(f"s{i} = {labs!r}".replace("'", '"'))
            present.update(labs)
    return world, props, [lab for lab in used if lab in present]


def _unary(op, p):
    return f"{op} {p}" if p[0] != "(" else f"{op}{p}"


def _reach_goals(rng, rooms, n):
    """`n` distinct reach goals `F p` (fewer if the rooms do not make that many), `p`
    over the rooms the world has: a room (chance 0.7 while one is left), else its
    negation, a disjunction or an implication of two. Goals on a label no state
    carries, or on two rooms at once (no grid cell is), would leave few realizable
    specs. (`p` reads no environment proposition: bt-synth's `F p` is over agent
    propositions.)"""
    single = list(rooms)
    other = [f"!{a}" for a in rooms] + [f"({a} | {b})" for i, a in enumerate(rooms) for b in rooms[i + 1:]]
    other += [f"({a} -> {b})" for a in rooms for b in rooms if a != b]
    goals = []
    for _ in range(n):
        pool = single if single and (rng.random() < 0.7 or not other) else other
        if not pool:
            break
        goals.append(_unary("F", pool.pop(rng.randrange(len(pool)))))
    return goals


def gen_spec(seed, profile=None):
    """A random spec, deterministic in (seed, profile); the default profile is
    `DEFAULT_PROFILE`. The first line names both, to regenerate it."""
    prof = profile or PROFILES[DEFAULT_PROFILE]
    rng = random.Random(seed)
    env = [f"e{i}" for i in range(rng.choice(prof.env))]
    lines = [f"# referee gen seed {seed}: referee.py gen --seed {seed} --profile {prof.name}{prof.flags}"]
    world, props, present = _gen_world(rng, prof.labels, prof.rooms)
    for _ in range(20):  # a world with a room, for the reach goals (a redraw is seeded too)
        if present or not prof.reach:
            break
        world, props, present = _gen_world(rng, prof.labels, prof.rooms)
    labs = [p for p in props if p != "obstacle"]
    seen = set()  # the environment propositions drawn so far
    task = []
    if rng.random() < 0.5:
        task.append("G !obstacle")
    for _ in range(rng.choice(prof.other)):
        p = _bool(rng, labs)
        q = _cond(rng, labs + env, prof, env, seen)
        form = rng.choice(FORMS)
        task.append({
            "G": _unary("G", p),
            "F": _unary("F", p),
            "GF": _unary("GF", p),
            "resp": f"G({q} -> F {p})",
            "cgf": f"G({q} -> GF {p})",
            "next": f"G({q} -> X {p})",
            "race": f"G({q} -> {p})",
            "trig": f"G({q} -> G {p})",
        }[form])
    assumptions = []
    if env:
        for _ in range(rng.choice(prof.assumptions)):
            b = _cond(rng, env + labs, prof, env, seen)
            c = _cond(rng, env, prof, env, seen)
            form = rng.choice(["G", "GF", "GF", "trans", "trans"])
            assumptions.append({"G": f"G({b})", "GF": f"GF({b})", "trans": f"G({b} -> X({c}))"}[form])
    if prof.reach:
        rooms = present or labs
        spare = prof.max_weight - weight(task, assumptions, env) if prof.max_weight else max(prof.reach)
        fits = [k for k in prof.reach if k <= spare] or [0]
        task += _reach_goals(rng, rooms, rng.choice(fits))
        if not [t for t in task if t != "G !obstacle"]:
            task += _reach_goals(rng, rooms, 1)
        rng.shuffle(task)
    head = [f'task = "{" & ".join(task)}"']
    if env:
        head.append(f"environment = {env!r}".replace("'", '"'))
    if assumptions:
        head.append(f"assumptions = {assumptions!r}".replace("'", '"'))
    return "\n".join(lines + head + [""] + world) + "\n"


# ---------------------------------------------------------------- hand-made ground truth

CORRIDOR = """
[world]
kind = "grid"
start = [0, 1]
map = \"\"\"
b.a
\"\"\"
[world.legend]
"." = []
"a" = ["ra"]
"b" = ["rb"]
"""

GRID2 = """
[world]
kind = "grid"
start = [0, 0]
map = \"\"\"
.a
..
\"\"\"
[world.legend]
"." = []
"a" = ["ra"]
"""

ONEWAY = """
[world]
kind = "grid"
start = [0, 0]
map = \"\"\"
.>a
\"\"\"
[world.legend]
"." = []
"a" = ["ra"]
">" = { labels = [], enter = ["west"] }
"""

# tests/regressions/wait-ended-only-by-self-doom.toml: rd on no cell.
PARK = """
[world]
kind = "grid"
start = [0, 1]
propositions = ["rd"]
map = \"\"\"
a.
\"\"\"
[world.legend]
"." = []
"a" = ["ra"]
"""

# (name, spec text, extra assumptions, expected realizable, why)
SELFTEST = [
    ("F ra & G(rb -> G !ra), corridor rb . ra", 'task = "F ra & G(rb -> G !ra)"\n' + CORRIDOR,
     [], True, "step east and stay: rb never holds"),
    ("reach the far room", 'task = "F ra"\n' + CORRIDOR, [], True, "one step east"),
    ("G(rb -> G !ra) with F rb & F ra", 'task = "F ra & F rb & G(rb -> G !ra)"\n' + CORRIDOR,
     [], True, "ra first, then rb"),
    ("rb first then ra forbidden", 'task = "GF ra & F rb & G(rb -> G !ra)"\n' + CORRIDOR,
     [], False, "after rb, ra may never hold again"),
    ("both ends forever", 'task = "GF ra & GF rb"\n' + CORRIDOR, [], True, "shuttle"),
    ("race without assumption", 'task = "G(e0 -> !ra) & GF ra"\nenvironment = ["e0"]\n' + CORRIDOR,
     [], False, "e0 may rise whenever the agent is in ra"),
    ("race with GF e0 & G(e0 -> X !e0)",
     'task = "G(e0 -> !ra) & GF ra"\nenvironment = ["e0"]\nassumptions = "GF e0 & G(e0 -> X !e0)"\n'
     + CORRIDOR, [], True, "wait next to ra for e0, step in (e0 is off next), step out"),
    ("race with GF e0 only", 'task = "G(e0 -> !ra) & GF ra"\nenvironment = ["e0"]\nassumptions = "GF e0"\n'
     + CORRIDOR, [], False, "e0 may rise every time the agent enters ra"),
    ("X is in the agent's hands", 'task = "G(e0 -> X !ra) & GF ra"\nenvironment = ["e0"]\n' + CORRIDOR,
     [], False, "e0 always on keeps the agent out of ra"),
    ("X is in the agent's hands, GF !e0", 'task = "G(e0 -> X !ra) & GF ra"\nenvironment = ["e0"]\n'
     'assumptions = "GF !e0"\n' + CORRIDOR, [], True, "enter ra right after a tick with !e0"),
    ("race at the start", 'task = "G(e0 -> ra)"\nenvironment = ["e0"]\n' + CORRIDOR, [], False,
     "e0 at tick 0 while the agent is not in ra"),
    ("G b rules the race out", 'task = "G(e0 -> ra)"\nenvironment = ["e0"]\nassumptions = "G !e0"\n'
     + CORRIDOR, [], True, "e0 never holds"),
    ("vacuous start", 'task = "F ra"\nenvironment = ["e0"]\nassumptions = "G(e0 & !e0)"\n' + CORRIDOR,
     [], False, "no initial valuation: no solution"),
    ("dead end is a loss", 'task = "F ra"\nenvironment = ["e0"]\nassumptions = "G(ra -> e0) & G(ra -> !e0)"\n'
     + CORRIDOR, [], False, "entering ra leaves the environment no move: a loss, not a vacuous win"),
    ("no dead end, no loss", 'task = "F ra"\nenvironment = ["e0"]\nassumptions = "G(ra -> e0)"\n' + CORRIDOR,
     [], True, "the environment can always answer e0"),
    ("dead end avoided", 'task = "F ra"\nenvironment = ["e0"]\nassumptions = "G(e0 -> X !ra)"\n' + CORRIDOR,
     [], False, "e0 on for ever forbids ra: entering it is a dead end"),
    ("dead end avoided with GF !e0", 'task = "F ra"\nenvironment = ["e0"]\n'
     'assumptions = "G(e0 -> X !ra) & GF !e0"\n' + CORRIDOR, [], True,
     "enter ra after a tick with !e0: the environment can then move"),
    ("response", 'task = "G(e0 -> F ra) & G(e1 -> F rb)"\nenvironment = ["e0", "e1"]\n' + CORRIDOR,
     [], True, "shuttle between the ends"),
    ("conditional recurrence never triggered", 'task = "G(rb -> GF ra) & G !rb"\n' + CORRIDOR,
     [], True, "never enter rb"),
    ("one-way cell", 'task = "F ra"\n' + ONEWAY, [], False, "the middle cell can only be entered westwards"),
    ("2x2: race guard on the target cell", 'task = "G(e1 -> !ra) & G(e0 -> F ra)"\n'
     'environment = ["e0", "e1"]\nassumptions = "G(ra -> !e0)"\n' + GRID2, [], False,
     "e0 and e1 both on while outside ra: ra must be reached, and e1 may rise there"),
    ("start violates G !rb, GF !rb: no win by parking", 'task = "G !rb"\nenvironment = ["e0"]\n'
     'assumptions = "GF !rb"\n' + CORRIDOR.replace("[0, 1]", "[0, 0]"), [], False,
     "tick 0 breaks the task; staying in rb would only make the assumption false"),
    ("avoiding where the environment keeps its promise", 'task = "G(e0 -> F ra) & G !ra"\n'
     'environment = ["e0"]\nassumptions = "GF(e0 & rb)"\n' + CORRIDOR, [], False,
     "never visiting rb breaks GF(e0 & rb) by the agent's doing; visiting it lets e0 demand ra"),
    ("keeping the environment's chance", 'task = "G(e0 -> F rb)"\nenvironment = ["e0"]\n'
     'assumptions = "GF(e0 & rb)"\n' + CORRIDOR, [], True, "shuttle to rb: every e0 is answered there"),
    ("the environment dooms itself: no loss for the agent", 'task = "G(e0 -> ra) & GF rb"\n'
     'environment = ["e0"]\nassumptions = "G(e0 -> X e0) & G(e0 -> X !e0)"\n' + CORRIDOR, [], True,
     "raising e0 leaves the environment itself no next move, whatever the agent does"),
    ("the same without the dead end", 'task = "G(e0 -> ra) & GF rb"\nenvironment = ["e0"]\n'
     'assumptions = "G(e0 -> X e0)"\n' + CORRIDOR, [], False, "e0 for ever keeps the agent in ra"),
    ("the environment breaks its own GF: no loss", 'task = "G(e0 -> ra) & GF rb"\n'
     'environment = ["e0"]\nassumptions = "GF !e0 & G(e0 -> X e0)"\n' + CORRIDOR, [], True,
     "raising e0 makes GF !e0 false, whatever the agent does"),
    ("the environment dooms itself only with the agent's help", 'task = "G(e0 -> ra) & GF rb"\n'
     'environment = ["e0"]\nassumptions = "GF(!e0 | ra) & G(e0 -> X e0)"\n' + CORRIDOR, [], False,
     "after e0 the agent must sit in ra for GF(!e0 | ra), and GF rb fails"),
    ("no win by parking when the environment could doom itself",
     'task = "G(e0 -> F rd)"\nenvironment = ["e0", "e2"]\nassumptions = ["GF !ra", "G(e2 -> X false)"]\n'
     + PARK, [], False, "e0 leaves F rd (no state has rd) pending for ever; parking in ra breaks GF !ra"),
    ("the same with e2 forbidden", 'task = "G(e0 -> F rd)"\nenvironment = ["e0", "e2"]\n'
     'assumptions = ["GF !ra", "G !e2"]\n' + PARK, [], False,
     "the environment's strategies are the same: never e2"),
    ("derived race assumption makes it realizable", 'task = "G(e0 -> !ra) & GF ra"\nenvironment = ["e0"]\n'
     + CORRIDOR, ["G(!e0 -> X(ra -> !e0))", "GF !e0"], True, "enter ra only on !e0; it stays off"),
]

# (name, spec, derived, expected {"realizable", "needed", "keepable"})
SELFTEST_DERIVED = [
    ("race derived set", 'task = "G(e0 -> !ra) & GF ra"\nenvironment = ["e0"]\n' + CORRIDOR,
     ["G(!e0 -> X(ra -> !e0))", "GF !e0"],
     {"realizable": True, "needed": [True, True], "keepable": True}),
    ("a needless conjunct", 'task = "GF ra"\nenvironment = ["e0"]\n' + CORRIDOR,
     ["GF !e0"], {"realizable": True, "needed": [False], "keepable": True}),
    ("an unkeepable set", 'task = "GF ra"\nenvironment = ["e0"]\n' + CORRIDOR,
     ["G(ra -> e0)", "G(ra -> !e0)"], {"realizable": False, "needed": [False, False], "keepable": False}),
    ("a declared demand on the agent is not the derived set's fault", 'task = "G(!e0 -> !ra)"\n'
     'environment = ["e0"]\nassumptions = "GF ra"\n' + CORRIDOR, ["G(ra -> e0)"],
     {"realizable": True, "needed": [True], "keepable": True}),
    ("a demand on the agent is not keepable", 'task = "G(e0 -> F ra)"\nenvironment = ["e0"]\n' + CORRIDOR,
     ["GF e0", "G(rb -> !e0)"], {"realizable": True, "needed": [False, False], "keepable": False}),
]

# Weakenings written out by hand, on the corridor rb . ra (letters: {}, {ra}, {rb}, each
# with every valuation of e0, e1). (name, spec, formula, expected weakenings)
RACE2 = 'task = "G(e0 -> !ra) & GF ra & G(e1 -> F rb)"\nenvironment = ["e0", "e1"]\n' + CORRIDOR
SELFTEST_WEAKENINGS = [
    # b = !e0, atoms ra (named in c), e0, e1: ra and !ra both split b; e0 makes b false
    # everywhere (dropping), !e0 changes nothing; e1 and !e1 split b.
    ("race, exit form", RACE2, "G(!e0 -> X(ra -> !e0))",
     ["G((!e0) & ra -> X(ra -> !e0))", "G((!e0) & !ra -> X(ra -> !e0))",
      "G((!e0) & e1 -> X(ra -> !e0))", "G((!e0) & !e1 -> X(ra -> !e0))"]),
    # b = !e0 & !ra: ra and e0 make it false everywhere, !ra and !e0 change nothing.
    ("race, entry form", RACE2, "G(!e0 & !ra -> X(ra -> !e0))",
     ["G((!e0 & !ra) & e1 -> X(ra -> !e0))", "G((!e0 & !ra) & !e1 -> X(ra -> !e0))"]),
    # !b = ra & e0: ra and e0 change nothing, !ra and !e0 make it true everywhere.
    ("G b", RACE2, "G(ra -> !e0)", ["G(e1 -> (ra -> !e0))", "G(!e1 -> (ra -> !e0))"]),
    # Environment literals only: e0 makes it true everywhere, !e0 changes nothing.
    ("GF b", RACE2, "GF !e0", ["GF((!e0) | e1)", "GF((!e0) | !e1)"]),
]

# (name, spec, derived, expected `minimal`): the winning weakenings per conjunct.
SELFTEST_MINIMAL = [
    # Entering ra from the middle after a tick with !e0 keeps e0 off there; in ra
    # itself nothing needs to hold, the agent leaves. Entering on the exit form's
    # `ra` instead lets e0 rise at the entry.
    ("the race's exit form weakens to its entry form",
     'task = "G(e0 -> !ra) & GF ra"\nenvironment = ["e0"]\n' + CORRIDOR,
     ["G(!e0 -> X(ra -> !e0))", "GF !e0"], [["G((!e0) & !ra -> X(ra -> !e0))"], []]),
    ("the entry form is minimal", 'task = "G(e0 -> !ra) & GF ra"\nenvironment = ["e0"]\n' + CORRIDOR,
     ["G(!e0 & !ra -> X(ra -> !e0))", "GF !e0"], [[], []]),
]


def consistent(spec, ours, plain):
    """Our reading only takes wins away from standard GR(1), and only through
    assumptions: without any, both must agree."""
    return (ours == plain) if not spec.assumptions else (plain or not ours)


def _eval(f, labels, env):
    """A Boolean formula on one letter, explicitly (no BDDs)."""
    k = f[0]
    if k == "const":
        return f[1]
    if k == "prop":
        return f[1] in labels or f[1] in env
    if k == "not":
        return not _eval(f[1], labels, env)
    if k == "and":
        return all(_eval(g, labels, env) for g in f[1])
    if k == "or":
        return any(_eval(g, labels, env) for g in f[1])
    if k == "imp":
        return not _eval(f[1], labels, env) or _eval(f[2], labels, env)
    if k == "iff":
        return _eval(f[1], labels, env) == _eval(f[2], labels, env)
    raise ValueError(f)


def doomed_explicit(spec):
    """The doomed positions by graph search: no path to a cycle (an SCC with an edge)
    that meets every GF assumption. Independent of the BDD fixpoint in `_fair`."""
    import itertools

    import networkx as nx

    w = spec.world
    vals = [frozenset(n for n, bit in zip(spec.env, bits) if bit)
            for bits in itertools.product([False, True], repeat=len(spec.env))]
    g = nx.DiGraph()
    for s_ in range(len(w.succ)):
        for e in vals:
            g.add_node((s_, e))
            for t in w.succ[s_]:
                for e2 in vals:
                    ok = True
                    for kind, b, c in spec.assumptions:
                        if kind == "G" and not _eval(b, w.labels[t], e2):
                            ok = False
                        if kind == "trans" and _eval(b, w.labels[s_], e) and not _eval(c, w.labels[t], e2):
                            ok = False
                    if ok:
                        g.add_edge((s_, e), (t, e2))
    live = [b for kind, b, _ in spec.assumptions if kind == "GF"]
    fair = set()
    for scc in nx.strongly_connected_components(g):
        v = next(iter(scc))
        if len(scc) == 1 and not g.has_edge(v, v):
            continue
        if all(any(_eval(b, w.labels[x[0]], x[1]) for x in scc) for b in live):
            fair |= scc
    reach = set(fair)
    for v in fair:
        reach |= nx.ancestors(g, v)
    return {v for v in g.nodes if v not in reach}, vals


def doomed_symbolic(spec, vals):
    """The doomed positions as `_fair` computes them, enumerated."""
    _, trl = _omega()
    aut, enc = _new_aut(trl, spec.world, spec.env, [])
    core = _env_safety(aut, enc, spec, "cur", "next")
    fair = _fair(aut, enc, spec, _moves(aut, spec.world) & core)
    out = set()
    for s_ in range(len(spec.world.succ)):
        for e in vals:
            at = {"s": s_}
            at.update({enc.env_var[n]: n in e for n in spec.env})
            if aut.let(at, fair) == aut.false:
                out.add((s_, e))
    return out


EXPLICIT_MAX_ENV = 4  # the explicit graph search enumerates 2^(2 env) moves per state


def crosscheck(start, count, profile=None):
    """Random specs: (1) our verdict and plain GR(1) (omega's own Streett solver) agree
    without assumptions, and ours is never more generous; (2) the doomed positions of
    the BDD fixpoint are those of an explicit graph search (on specs with at most
    `EXPLICIT_MAX_ENV` environment propositions)."""
    bad = n = explicit_n = 0
    for seed in range(start, start + count):
        try:
            spec = load_text(gen_spec(seed, profile))
        except Unsupported:
            continue
        n += 1
        ob, _ = realizable(spec)
        gr, _ = realizable_gr1(spec)
        if not consistent(spec, ob, gr):
            bad += 1
            print(f"FAIL seed {seed}: obliging {ob}, plain GR(1) {gr}")
        if len(spec.env) <= EXPLICIT_MAX_ENV:
            explicit_n += 1
            explicit, vals = doomed_explicit(spec)
            if doomed_symbolic(spec, vals) != explicit:
                bad += 1
                print(f"FAIL seed {seed}: doomed positions differ")
    print(f"crosscheck: {n - bad} passed, {bad} failed (doomed positions searched explicitly "
          f"on {explicit_n} with at most {EXPLICIT_MAX_ENV} environment propositions)")
    return 1 if bad else 0


def selftest():
    bad = 0
    for name, text, extra, want, why in SELFTEST:
        spec = load_text(text, extra)
        got, reason = realizable(spec)
        plain, _ = realizable_gr1(spec)
        ok = got == want and consistent(spec, got, plain)
        bad += not ok
        print(f"{'ok  ' if ok else 'FAIL'} {name}: {'realizable' if got else 'unrealizable'} ({why})")
    for name, text, derived, want in SELFTEST_DERIVED:
        got = check_derived(text, derived)
        ok = got == want
        bad += not ok
        print(f"{'ok  ' if ok else 'FAIL'} derived: {name}: {got}")
    for name, text, formula, want in SELFTEST_WEAKENINGS:
        got = weakenings(text, formula)
        ok = got == want
        bad += not ok
        print(f"{'ok  ' if ok else 'FAIL'} weakenings: {name}: {formula}: {got}")
    for name, text, derived, want in SELFTEST_MINIMAL:
        got = check_derived(text, derived, minimal=True)["minimal"]
        ok = got == want
        bad += not ok
        print(f"{'ok  ' if ok else 'FAIL'} minimal: {name}: {got}")
    total = len(SELFTEST) + len(SELFTEST_DERIVED) + len(SELFTEST_WEAKENINGS) + len(SELFTEST_MINIMAL)
    print(f"{total - bad} passed, {bad} failed")
    return 1 if bad else 0


# ---------------------------------------------------------------- command line


def main(argv):
    import argparse

    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("realizable")
    r.add_argument("spec")
    r.add_argument("--assume", action="append", default=[], help="a further assumption")
    r.add_argument("--plain", action="store_true",
                   help="standard GR(1): breaking an assumption, even by the agent's doing, wins")
    d = sub.add_parser("derived")
    d.add_argument("spec")
    d.add_argument("--assume", action="append", default=[])
    d.add_argument("--minimal", action="store_true",
                   help="also try each conjunct's one-literal weakenings (check (d))")
    wk = sub.add_parser("weakenings")
    wk.add_argument("spec")
    wk.add_argument("formula")
    g = sub.add_parser("gen")
    g.add_argument("--seed", type=int, required=True)
    g.add_argument("--count", type=int, default=1)
    g.add_argument("--out", required=True)
    add_profile_args(g)
    sub.add_parser("selftest")
    c = sub.add_parser("crosscheck")
    c.add_argument("--seed", type=int, default=0)
    c.add_argument("--count", type=int, default=200)
    add_profile_args(c)
    a = ap.parse_args(argv)
    try:
        if a.cmd == "realizable":
            solve = realizable_gr1 if a.plain else realizable
            ok, reason = solve(load(a.spec, a.assume))
            print("realizable" if ok else "unrealizable")
            if reason:
                print(f"why: {reason}", file=sys.stderr)
            return 0 if ok else 1
        if a.cmd == "derived":
            with open(a.spec, encoding="utf-8") as fh:
                res = check_derived(fh.read(), a.assume, minimal=a.minimal)
            import json

            print(json.dumps(res))
            ok = res["realizable"] and all(res["needed"]) and res["keepable"]
            return 0 if ok and not any(res.get("minimal", [])) else 1
        if a.cmd == "weakenings":
            with open(a.spec, encoding="utf-8") as fh:
                for w in weakenings(fh.read(), a.formula):
                    print(w)
            return 0
        if a.cmd == "gen":
            os.makedirs(a.out, exist_ok=True)
            for seed in range(a.seed, a.seed + a.count):
                path = os.path.join(a.out, f"seed-{seed}.toml")
                with open(path, "w", encoding="utf-8") as fh:
                    fh.write(gen_spec(seed, profile_from_args(a)))
                print(path)
            return 0
        if a.cmd == "selftest":
            return selftest()
        if a.cmd == "crosscheck":
            return crosscheck(a.seed, a.count, profile_from_args(a))
    except Unsupported as e:
        print(f"unsupported: {e}", file=sys.stderr)
        return 2
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
