#!/usr/bin/env python3
r"""bt-synth against slugs on the formula benchmark's instances.

Usage:
    slugs.py run --slugs SLUGS [--bt-synth BIN] [--rounds N] [--with-derived] DIR
    slugs.py translate SPEC.toml [--assume F]...       # print the structuredslugs text
    slugs.py selfcheck --slugs SLUGS [--bt-synth BIN] [--count N] [--seed S]

`run` reads the specs `BT_FORMULA_DUMP=DIR cargo bench -p bt-synth --bench formula`
wrote, translates each into slugs' structuredslugs format and times, in interleaved
pairs (bt-synth, slugs, bt-synth, slugs, ...), `bt-synth synth SPEC` against slugs'
whole tool chain: its structuredslugs compiler (`tools/StructuredSlugsParser/
compiler.py`, beside the binary) and `slugs FILE.slugsin` (a plain realizability
check: slugs extracts no strategy unless asked). It prints min and median times, both
verdicts, and DISAGREE where they differ. `selfcheck` runs the referee's random specs
through both tools to test the encoding below.

Spec reading and the world are the referee's (`tests/referee/referee.py`, imported):
the same parser, the same states (row-major cells, obstacles included) and successors.

Timing, and the shift (shared/DESIGN.md "Timing"). bt-synth: at tick t the agent in
s_t sees e_t and moves; then the environment picks e_{t+1} knowing s_{t+1}; the letter
is w_t = labels(s_t) | e_t. slugs is Mealy: at step t the environment picks x_t, then
the system picks y_t knowing x_t. The referee gets bt-synth's order from omega's Moore
game; slugs has none, so the environment's propositions are shifted by one step:

    slugs step t:  y_t = s_t (output `s`),  x_t = e_{t-1} (inputs; x_0 is a dummy)

Then y_t is chosen knowing e_{t-1} and x_{t+1} = e_t knowing y_t = s_t, exactly
bt-synth's order, and the letter w_t is read on the slugs transition t -> t+1 as the
unprimed state and the primed inputs, (s, e'). Every formula over a letter becomes a
transition formula that way; the next letter's labels are s'. Since x_0 stands for
no letter, no constraint reads the unprimed inputs except where an assumption reads
the letter before (below), and x_0 is left free: slugs must win for every x_0,
which includes the one that constrains the environment least, i.e. none.

Encoding (following the referee's choices, with its monitors moved to the system's side
and lagged by one step, so that they read only letters slugs has when it sets them):
  * world: `s` in 0..n-1, SYS_INIT s = s0, SYS_TRANS s = k -> (s' in succ(k)).
  * `G p`, `G(q -> p)`: SYS_TRANS (q -> p)(s, e') - a race when q reads the
    environment: the environment picks e' after the agent stands in s, and the agent
    loses if the letter breaks it.
  * `G(q -> X p)` (p over labels, as bt-synth's fragment has it):
    SYS_TRANS q(s, e') -> p(s'); the agent sees e' before it picks s'.
  * `F p`: output m, SYS_INIT !m, SYS_TRANS m' <-> (m | p(s, e')), SYS_LIVENESS m.
  * `GF p`: SYS_LIVENESS p(s, e') (slugs' liveness may read the next step).
  * `G(q -> F p)`: output r, SYS_INIT !r, SYS_TRANS r' <-> ((r | q(s, e')) & !p(s, e')),
    SYS_LIVENESS !r (r at step t+1 is the referee's pend_t).
  * `G(q -> GF p)`: output c, SYS_INIT !c, SYS_TRANS c' <-> (c | q(s, e')),
    SYS_LIVENESS !c' | p(s, e').
  * `G(q -> G p)`: output g, SYS_INIT !g, SYS_TRANS g' <-> (g | q(s, e')), g' -> p(s, e').
  * assumption `G b`: ENV_TRANS b(s, e') (at step 0 this is b(s0, e0), the referee's
    initial condition).
  * assumption `GF b`: ENV_LIVENESS b(s, e').
  * assumption `G(b -> X c)`: b reads the letter before. Over the environment alone it
    is the unprimed inputs: ENV_TRANS b(e) -> c(s, e'). With labels, an input bit a
    remembers it: ENV_INIT !a, ENV_TRANS a' <-> b(s, e'), a -> c(s, e').
  * `FG` forms: outside GR(1), refused (as the referee does).

Where slugs' plain GR(1) reading and the project's (the referee's docstring) can
differ: slugs lets the agent win when the environment is left without a legal move (at
the start too: a vacuous start, which bt-synth and the referee call no solution) or can
no longer keep a `GF b`, even by the agent's doing; bt-synth (strict mode) does not,
and it excuses the agent where the environment doomed itself even if the task's safety
then fails. None of that arises in the benchmark families (their only assumptions are
`GF !e`, which the environment keeps whatever the agent does), and `selfcheck` asks for
exact agreement only on specs with no declared assumptions.

Verdicts compared: slugs decides the task under the declared assumptions, which is
bt-synth's strict mode. Derive mode adds assumptions only when the declared ones do
not suffice, so its answer implies strict mode's: "no derived assumptions" means
realizable under the declared ones, anything else (derived assumptions, or no
solution) means unrealizable; derive rows are compared that way (marked `via derive`).
`--with-derived` also asks slugs, once and untimed, whether the task is realizable under
the declared plus the derived assumptions: it should be.
"""

import argparse
import json
import os
import re
import resource
import statistics
import subprocess
import sys
import tempfile
import time

# The one try a tool gets on an instance larger than one it gave up on, in seconds.
SHORT_TRY_SECONDS = 5.0

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "tests", "referee"))

import referee  # noqa: E402  (the project's independent spec reader and world builder)

# ---------------------------------------------------------------- translation


class Slugs:
    """A structuredslugs specification being built: variables and the six sections."""

    SECTIONS = ["INPUT", "OUTPUT", "ENV_INIT", "SYS_INIT", "ENV_TRANS", "SYS_TRANS",
                "ENV_LIVENESS", "SYS_LIVENESS"]

    def __init__(self, spec):
        self.spec = spec
        self.lines = {k: [] for k in self.SECTIONS}
        # Environment propositions as `x<i>`: spec names could clash with slugs' keywords
        # (X, F, G, U, W, next, TRUE, FALSE) or with the bits added here.
        self.env = {name: f"x{i}" for i, name in enumerate(spec.env)}
        self.fresh = 0

    def add(self, section, line):
        self.lines[section].append(line)

    def bit(self, section, prefix):
        """A new Boolean variable in INPUT or OUTPUT."""
        name = f"{prefix}{self.fresh}"
        self.fresh += 1
        self.add(section, name)
        return name

    def label(self, name, primed):
        """A label as the states that carry it."""
        s = "s'" if primed else "s"
        cells = [k for k, labs in enumerate(self.spec.world.labels) if name in labs]
        if not cells:
            return "FALSE"
        return "(" + " | ".join(f"{s} = {k}" for k in cells) + ")"

    def formula(self, f, state_primed=False, env_primed=True):
        """A Boolean formula over one letter. The default is the letter w_t on the slugs
        transition t -> t+1: labels of the unprimed state, primed inputs."""
        k = f[0]
        if k == "const":
            return "TRUE" if f[1] else "FALSE"
        if k == "prop":
            if f[1] in self.env:
                return self.env[f[1]] + ("'" if env_primed else "")
            return self.label(f[1], state_primed)
        sub = f[1] if k in ("and", "or") else f[1:]
        parts = [self.formula(g, state_primed, env_primed) for g in sub]
        if k == "not":
            return f"!{parts[0]}"
        if k in ("and", "or"):
            if not parts:
                return "TRUE" if k == "and" else "FALSE"
            return "(" + (" & " if k == "and" else " | ").join(parts) + ")"
        if k == "imp":
            return f"({parts[0]} -> {parts[1]})"
        if k == "iff":
            return f"({parts[0]} <-> {parts[1]})"
        raise referee.Unsupported(f"not a Boolean formula: {referee.show(f)}")

    def reads_env(self, f):
        return bool(referee.props_of(f) & set(self.env))

    def reads_labels(self, f):
        return bool(referee.props_of(f) - set(self.env))

    def text(self):
        out = []
        for section in self.SECTIONS:
            out.append(f"[{section}]")
            out.extend(self.lines[section])
            out.append("")
        return "\n".join(out)


def translate(spec):
    """The structuredslugs text for a referee `Spec` (see the module docstring)."""
    sl = Slugs(spec)
    w = spec.world
    for name, var in sl.env.items():
        sl.add("INPUT", var)
    sl.add("OUTPUT", f"s:0...{max(len(w.succ) - 1, 1)}")
    sl.add("SYS_INIT", f"s = {w.s0}")
    if len(w.succ) == 1:  # s ranges over 0..1 then: keep it on the one state
        sl.add("SYS_TRANS", "s' = 0")
    for k, out in enumerate(w.succ):
        sl.add("SYS_TRANS", f"s = {k} -> (" + " | ".join(f"s' = {j}" for j in sorted(out)) + ")")
    for kind, q, p in spec.task:
        qw, pw = sl.formula(q), sl.formula(p)
        if kind == "safe":
            sl.add("SYS_TRANS", pw)  # classify_task keeps G(q -> p) whole in p
        elif kind == "next":
            if sl.reads_env(p):
                raise referee.Unsupported("G(q -> X p) with p reading the environment")
            sl.add("SYS_TRANS", f"{qw} -> {sl.formula(p, state_primed=True)}")
        elif kind == "GF":
            sl.add("SYS_LIVENESS", pw)
        else:
            m = sl.bit("OUTPUT", {"F": "f", "resp": "r", "cgf": "c", "trig": "g"}[kind])
            sl.add("SYS_INIT", f"!{m}")
            if kind == "F":
                sl.add("SYS_TRANS", f"{m}' <-> ({m} | {pw})")
                sl.add("SYS_LIVENESS", m)
            elif kind == "resp":
                sl.add("SYS_TRANS", f"{m}' <-> (({m} | {qw}) & !{pw})")
                sl.add("SYS_LIVENESS", f"!{m}")
            elif kind == "cgf":
                sl.add("SYS_TRANS", f"{m}' <-> ({m} | {qw})")
                sl.add("SYS_LIVENESS", f"!{m}' | {pw}")
            else:  # trig
                sl.add("SYS_TRANS", f"{m}' <-> ({m} | {qw})")
                sl.add("SYS_TRANS", f"{m}' -> {pw}")
    for kind, b, c in spec.assumptions:
        if kind == "G":
            sl.add("ENV_TRANS", sl.formula(b))
        elif kind == "GF":
            sl.add("ENV_LIVENESS", sl.formula(b))
        elif kind == "trans":
            if sl.reads_labels(b):
                a = sl.bit("INPUT", "a")
                sl.add("ENV_INIT", f"!{a}")
                sl.add("ENV_TRANS", f"{a}' <-> {sl.formula(b)}")
                before = a
            else:
                before = sl.formula(b, env_primed=False)
            sl.add("ENV_TRANS", f"{before} -> {sl.formula(c)}")
        else:
            raise referee.Unsupported(f"assumption kind {kind}")
    return sl.text()


# ---------------------------------------------------------------- running the tools


def limit_memory(gib):
    def apply():
        if gib:
            size = int(gib * 2**30)
            resource.setrlimit(resource.RLIMIT_AS, (size, size))
    return apply


def timed(cmd, timeout, mem_gib, stdout=subprocess.PIPE):
    """(seconds, CompletedProcess or None on timeout)."""
    start = time.perf_counter()
    try:
        proc = subprocess.run(cmd, stdout=stdout, stderr=subprocess.PIPE, text=True,
                              timeout=timeout, preexec_fn=limit_memory(mem_gib))
    except subprocess.TimeoutExpired:
        return time.perf_counter() - start, None
    return time.perf_counter() - start, proc


def first_line(text):
    for line in (text or "").splitlines():
        if line.strip():
            return line.strip()
    return ""


class Result:
    """One run: its time, and a verdict: realizable, unrealizable, or a failure text."""

    def __init__(self, seconds, verdict, detail="", parts=None):
        self.seconds, self.verdict, self.detail = seconds, verdict, detail
        self.parts = parts or {}  # named sub-times (slugs: compile, solve)

    @property
    def decided(self):
        return self.verdict in ("realizable", "unrealizable")


def run_bt_synth(binary, spec_path, timeout, mem_gib):
    seconds, proc = timed([binary, "synth", "-q", spec_path], timeout, mem_gib)
    if proc is None:
        return Result(seconds, "timeout")
    if proc.returncode == 0:
        m = re.search(r"^derived assumptions: (.*)$", proc.stdout, re.M)
        derived = m.group(1).strip() if m else ""
        return Result(seconds, "realizable", "" if derived in ("", "true") else derived)
    if proc.returncode == 1:
        return Result(seconds, "unrealizable")
    return Result(seconds, "refused" if proc.returncode == 2 else f"failed ({proc.returncode})",
                  first_line(proc.stderr).removeprefix("error: "))


def bt_synth_stats(binary, spec_path, timeout, mem_gib):
    """The game's size from `synth --format json` (an untimed run), or None."""
    _, proc = timed([binary, "synth", "-q", "--format", "json", spec_path], timeout, mem_gib)
    if proc is None or proc.returncode != 0:
        return None
    try:
        return json.loads(proc.stdout)["stats"]
    except (ValueError, KeyError):
        return None


def run_slugs(slugs, compiler, structured_path, timeout, mem_gib):
    """Compile structuredslugs to slugsin, then check realizability: the whole tool chain."""
    slugsin = structured_path.removesuffix(".structuredslugs") + ".slugsin"
    with open(slugsin, "w", encoding="utf-8") as out:
        t_compile, proc = timed([sys.executable, compiler, structured_path], timeout, mem_gib,
                                stdout=out)
    if proc is None:
        return Result(t_compile, "timeout", "in the compiler")
    if proc.returncode != 0:
        return Result(t_compile, f"failed ({proc.returncode})",
                      "compiler: " + first_line(proc.stderr))
    t_solve, proc = timed([slugs, slugsin], max(timeout - t_compile, 1), mem_gib)
    parts = {"compile": t_compile, "solve": t_solve}
    total = t_compile + t_solve
    if proc is None:
        return Result(total, "timeout", parts=parts)
    if "RESULT: Specification is realizable." in proc.stderr:
        return Result(total, "realizable", parts=parts)
    if "RESULT: Specification is unrealizable." in proc.stderr:
        return Result(total, "unrealizable", parts=parts)
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip() and not ln.startswith("SLUGS:")]
    why = lines[-1] if lines else f"exit {proc.returncode}"
    if proc.returncode < 0 or "bad_alloc" in proc.stderr or "memory" in proc.stderr.lower():
        why = f"out of memory or killed ({why})"
    return Result(total, f"failed ({proc.returncode})", why, parts)


def default_compiler(slugs):
    return os.path.join(os.path.dirname(os.path.abspath(slugs)), "..", "tools",
                        "StructuredSlugsParser", "compiler.py")


# ---------------------------------------------------------------- the benchmark


def instance_key(path):
    """(family, mode, size tuple, name) from `family-size-mode.toml`."""
    name = os.path.basename(path).removesuffix(".toml")
    family, size, mode = name.split("-") if name.count("-") == 2 else (name, "0", "")
    return family, mode, tuple(int(n) for n in size.split("x")), name


def expected_strict(bt):
    """What bt-synth's result says about the task under the declared assumptions alone."""
    if bt.verdict == "realizable":
        return "unrealizable" if bt.detail else "realizable"
    return bt.verdict


def fmt_times(results):
    """min / median of the decided runs; `> T` when every run timed out."""
    ts = sorted(r.seconds for r in results if r.decided)
    if ts:
        return f"{fmt_s(ts[0])} / {fmt_s(statistics.median(ts))}"
    if any(r.verdict == "timeout" for r in results):
        return f"> {fmt_s(min(r.seconds for r in results))}"
    return "-"


def fmt_s(s):
    return f"{s * 1000:.0f} ms" if s < 1 else f"{s:.2f} s"


def median(results):
    return statistics.median(r.seconds for r in results) if results else None


def cmd_run(a):
    specs = sorted((os.path.join(a.dir, f) for f in os.listdir(a.dir) if f.endswith(".toml")),
                   key=instance_key)
    if a.only:
        specs = [p for p in specs if a.only in os.path.basename(p)]
    if not specs:
        sys.exit(f"no .toml specs in {a.dir}")
    compiler = a.compiler or default_compiler(a.slugs)
    work = a.work or tempfile.mkdtemp(prefix="bt-slugs-")
    os.makedirs(work, exist_ok=True)
    print(f"bt-synth: {a.bt_synth}\nslugs:    {a.slugs}\ncompiler: {compiler}\nwork:     {work}\n"
          f"rounds: {a.rounds}, timeout {a.timeout:g} s, memory limit {a.mem_gib:g} GiB\n")
    # A tool that timed out or failed on an instance gets one short try on the larger
    # ones of its family and mode: the families grow monotonically, so the next size
    # would only time out again, but a quick refusal is worth reporting.
    given_up = {}
    rows = []
    for path in specs:
        family, mode, _, name = instance_key(path)
        try:
            with open(path, encoding="utf-8") as fh:
                text = fh.read()
            spec = referee.load_text(text)
            t0 = time.perf_counter()
            structured = translate(spec)
            t_translate = time.perf_counter() - t0
        except referee.Unsupported as e:
            print(f"{name}: cannot translate: {e}")
            continue
        structured_path = os.path.join(work, name + ".structuredslugs")
        with open(structured_path, "w", encoding="utf-8") as fh:
            fh.write(structured)
        run = {"bt": lambda t: run_bt_synth(a.bt_synth, path, t, a.mem_gib),
               "slugs": lambda t: run_slugs(a.slugs, compiler, structured_path, t, a.mem_gib)}
        runs = {"bt": [], "slugs": []}
        skipped, live = {}, {}
        for tool in run:
            gave_up = given_up.get((family, mode, tool))
            live[tool] = not gave_up
            if gave_up:
                # One short try: a refusal (bt-synth's limits) shows, a long run does not.
                r = run[tool](min(a.timeout, SHORT_TRY_SECONDS))
                if r.verdict == "refused":
                    runs[tool].append(r)
                elif r.decided:
                    live[tool] = True
                else:
                    skipped[tool] = gave_up
        for _ in range(a.rounds):
            for tool in run:
                if not live[tool]:
                    continue
                r = run[tool](a.timeout)
                runs[tool].append(r)
                if not r.decided:
                    # A refusal is the same every time; a timeout or a failure would be too.
                    live[tool] = False
                    if r.verdict != "refused":
                        given_up[(family, mode, tool)] = name
        # The game's size, from one more (untimed) run, where bt-synth has an answer.
        stats = None
        if any(r.verdict == "realizable" for r in runs["bt"]):
            stats = bt_synth_stats(a.bt_synth, path, a.timeout, a.mem_gib)
        row = {"name": name, "mode": mode, "stats": stats, "runs": runs,
               "translate": t_translate, "skipped": skipped}
        if a.with_derived and runs["bt"] and runs["bt"][0].detail and runs["bt"][0].decided:
            ext = referee.load_text(text, [runs["bt"][0].detail])
            ext_path = os.path.join(work, name + "-with-derived.structuredslugs")
            with open(ext_path, "w", encoding="utf-8") as fh:
                fh.write(translate(ext))
            row["with_derived"] = run_slugs(a.slugs, compiler, ext_path, a.timeout, a.mem_gib)
        rows.append(row)
        report_row(row)
    print_table(rows)
    return 1 if any(r.get("disagree") for r in rows) else 0


def verdict_text(results, skipped):
    if skipped:
        return f"skipped (gave up at {skipped})"
    if not results:
        return "-"
    r = results[-1]
    text = r.verdict
    if r.verdict == "realizable" and r.detail:
        text += " with derived"
    elif r.detail and not r.decided:
        # The gist: the limit's figures, without the parenthetical explanation.
        text += ": " + re.sub(r" \(.*?\)", "", r.detail)
    if len({x.verdict for x in results}) > 1:
        text += " (varies: " + ", ".join(x.verdict for x in results) + ")"
    return text


def report_row(row):
    bt, sl = row["runs"]["bt"], row["runs"]["slugs"]
    row["disagree"] = False
    row["compared"] = ""
    if bt and sl and bt[-1].decided and sl[-1].decided:
        want = expected_strict(bt[-1])
        row["compared"] = "agree" if want == sl[-1].verdict else "DISAGREE"
        if row["mode"] != "strict":
            row["compared"] += " via derive"
        row["disagree"] = want != sl[-1].verdict
    wd = row.get("with_derived")
    if wd is not None and wd.decided and wd.verdict != "realizable":
        row["disagree"] = True
        row["compared"] += "; DISAGREE: slugs finds the derived assumptions insufficient"
    line = (f"{row['name']}: bt-synth {fmt_times(bt)} {verdict_text(bt, row['skipped'].get('bt'))}; "
            f"slugs {fmt_times(sl)} {verdict_text(sl, row['skipped'].get('slugs'))}")
    parts = [r.parts for r in sl if r.parts]
    if parts:
        line += (f" (compile {fmt_s(statistics.median(p['compile'] for p in parts))}, "
                 f"solve {fmt_s(statistics.median(p['solve'] for p in parts))})")
    if wd is not None:
        line += f"; slugs with the derived assumptions: {wd.verdict} in {fmt_s(wd.seconds)}"
    if row["compared"]:
        line += f"; {row['compared']}"
    if row["disagree"]:
        line = "!!!!!!!! " + line
    print(line, flush=True)


def print_table(rows):
    head = ["instance", "game positions", "bt-synth min / median", "bt-synth verdict",
            "slugs min / median", "slugs solve (median)", "slugs verdict", "slugs / bt-synth",
            "verdicts"]
    body = []
    for row in rows:
        bt, sl = row["runs"]["bt"], row["runs"]["slugs"]
        st = row["stats"]
        ratio = ""
        mb, ms = median([r for r in bt if r.decided]), median([r for r in sl if r.decided])
        if mb and ms:
            ratio = f"{ms / mb:.2f}"
        solve = [r.parts["solve"] for r in sl if r.parts and r.decided]
        body.append([
            row["name"],
            f"{st['positions']:,}" if st else "-",
            fmt_times(bt),
            verdict_text(bt, row["skipped"].get("bt")),
            fmt_times(sl),
            fmt_s(statistics.median(solve)) if solve else "-",
            verdict_text(sl, row["skipped"].get("slugs"))
            + (f"; with the derived: {row['with_derived'].verdict}" if "with_derived" in row else ""),
            ratio,
            row["compared"] or "-",
        ])
    print()
    print("| " + " | ".join(head) + " |")
    print("|" + "|".join("---" for _ in head) + "|")
    for b in body:
        print("| " + " | ".join(b) + " |")
    bad = [r["name"] for r in rows if r["disagree"]]
    if bad:
        print(f"\nDISAGREE on {len(bad)} instance(s): {', '.join(bad)}")
    else:
        print(f"\nverdicts agree on every instance both tools decided ({len(rows)} instances)")


# ---------------------------------------------------------------- self-check


def cmd_selfcheck(a):
    """Random referee specs through slugs and `bt-synth synth --mode strict`: equal
    verdicts without declared assumptions; with them, only slugs may be more generous
    (see the module docstring), and the other direction is reported."""
    compiler = a.compiler or default_compiler(a.slugs)
    work = a.work or tempfile.mkdtemp(prefix="bt-slugs-check-")
    os.makedirs(work, exist_ok=True)
    counts = {"agree without assumptions": 0, "agree with assumptions": 0,
              "slugs more generous (with assumptions)": 0, "skipped": 0}
    bad = 0
    for seed in range(a.seed, a.seed + a.count):
        text = referee.gen_spec(seed)
        try:
            spec = referee.load_text(text)
            structured = translate(spec)
        except referee.Unsupported:
            counts["skipped"] += 1
            continue
        path = os.path.join(work, f"seed-{seed}.toml")
        with open(path, "w", encoding="utf-8") as fh:
            fh.write(text)
        spath = os.path.join(work, f"seed-{seed}.structuredslugs")
        with open(spath, "w", encoding="utf-8") as fh:
            fh.write(structured)
        _, proc = timed([a.bt_synth, "synth", "-q", "--mode", "strict", path], a.timeout, a.mem_gib)
        sl = run_slugs(a.slugs, compiler, spath, a.timeout, a.mem_gib)
        if proc is None or proc.returncode not in (0, 1) or not sl.decided:
            counts["skipped"] += 1
            continue
        ours = "realizable" if proc.returncode == 0 else "unrealizable"
        if ours == sl.verdict:
            counts["agree with assumptions" if spec.assumptions else "agree without assumptions"] += 1
        elif spec.assumptions and sl.verdict == "realizable":
            counts["slugs more generous (with assumptions)"] += 1
        else:
            bad += 1
            print(f"DISAGREE seed {seed}: bt-synth strict {ours}, slugs {sl.verdict} ({path})")
    print(f"selfcheck seeds {a.seed}..{a.seed + a.count - 1}: "
          + ", ".join(f"{v} {k}" for k, v in counts.items()) + f", {bad} disagreements")
    return 1 if bad else 0


# ---------------------------------------------------------------- command line


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)

    def tools(p):
        p.add_argument("--slugs", required=True, help="the slugs binary (its src/slugs)")
        p.add_argument("--compiler", help="slugs' compiler.py (default: ../tools/"
                       "StructuredSlugsParser/compiler.py from the binary)")
        p.add_argument("--bt-synth", default=os.path.join(ROOT, "target", "release", "bt-synth"),
                       help="the bt-synth binary (default target/release/bt-synth)")
        p.add_argument("--timeout", type=float, default=60.0, help="seconds per run (default 60)")
        p.add_argument("--mem-gib", type=float, default=4.0,
                       help="address-space limit per run, GiB (default 4; 0: none)")
        p.add_argument("--work", help="where the translations go (default: a new temp dir)")

    r = sub.add_parser("run", help="time both tools on the dumped instances")
    tools(r)
    r.add_argument("dir", help="the specs BT_FORMULA_DUMP wrote")
    r.add_argument("--rounds", type=int, default=3, help="timed pairs per instance (default 3)")
    r.add_argument("--only", help="only instances whose name contains this")
    r.add_argument("--with-derived", action="store_true",
                   help="also check, once, that slugs finds the task realizable under "
                        "bt-synth's derived assumptions")
    t = sub.add_parser("translate", help="print one spec's structuredslugs text")
    t.add_argument("spec")
    t.add_argument("--assume", action="append", default=[], help="a further assumption")
    c = sub.add_parser("selfcheck", help="random referee specs through both tools")
    tools(c)
    c.add_argument("--seed", type=int, default=0)
    c.add_argument("--count", type=int, default=200)
    a = ap.parse_args(argv)
    if a.cmd == "translate":
        try:
            print(translate(referee.load(a.spec, a.assume)))
        except referee.Unsupported as e:
            print(f"unsupported: {e}", file=sys.stderr)
            return 2
        return 0
    for tool in (a.slugs, a.bt_synth):
        if not os.access(tool, os.X_OK):
            sys.exit(f"not an executable: {tool}")
    return cmd_run(a) if a.cmd == "run" else cmd_selfcheck(a)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
