#!/usr/bin/env python3
"""Soak: random specs, bt-synth's verdicts against the omega referee.

    soak.py --seeds N [--start S] [--bin target/debug/bt-synth] [--jobs 2] [--out DIR]
            [--fatal CAT,CAT|all] [--json FILE] [--refusals count|disagree] [--timeout SECS]
            [--profile wide|classic] [--env-props LO-HI] [--reach-goals LO-HI] [--max-weight N]

For each generated spec (referee.py's own generator, its profile `wide` by default:
3-8 environment propositions, 0-8 reach goals, the mentioned environment propositions
plus the monitor conjuncts at most 10; `classic` has fewer propositions and goals;
referee.py's docstring has the rest) the referee decides strict realizability under the
declared assumptions, and the binary is run twice:

  strict  `bt-synth synth SPEC --mode strict --format json`: exit 0 (a tree) must meet
          "realizable", exit 1 (no solution) "unrealizable". A binary without strict
          mode (exit 2 with error kind `not_implemented`) has this category reported
          as not run.
  derive  `bt-synth synth SPEC --format json`:
          derive-tree-bare     a tree with no derived assumptions: must be realizable;
          derive-no-solution   exit 1: no assumption helps, so strict must be
                               unrealizable too;
          derived-realizable   a tree with derived assumptions D: realizable under
                               declared + D;
          derived-needed       each conjunct of D needed (dropping it: unrealizable);
          derived-keepable     declared + D keepable by the environment whatever the
                               agent does (referee.py's docstring says how);
          derived-minimal      each conjunct of D minimal per formula: no strictly
                               weaker one-literal weakening of it (`G(b & l -> X c)`,
                               `G(l -> b)`, `GF(b | l)`; `referee.weakenings`, at most
                               `referee.MAX_WEAKENINGS` tried) keeps declared + D
                               realizable; the detail names the conjunct and the
                               weakenings that still win.
  check   `bt-synth check SPEC` on every derive-mode tree: a tree the project's verifier
          passes (exit 0) is a witness, so the referee must call declared + D
          realizable (`check-verified`). This checks the referee against the
          project's verifier; a verifier verdict of vacuous (exit 3) proves nothing.
  Exit 2 on a spec the referee accepts is counted under `rejected`; a derived formula
  the referee cannot read is counted under `derived-unreadable`. Both are disagreements.
  refused-limit  exit 2 at one of the binary's documented size limits (error kind
          `not_implemented` or `limit`, "... supports at most N"): with `--refusals count` (the
          default, `REFUSALS` below) counted apart, neither agreement nor disagreement,
          and that mode's run is not compared; with `--refusals disagree` a
          disagreement in the category `refused-limit`.
  timed-out  a run of the binary over `--timeout` seconds: that spec's remaining
          comparisons are skipped, and it is counted apart.

Prints per-category agree/disagree counts, every disagreement's spec path (with the
tree's `bt-synth check` verdict, as a hint of which side is wrong), the refusals and
time-outs, the referee's and the binary's time per spec, and exits 1 when a
disagreement falls in a fatal category (all, unless --fatal narrows it). A disagreement
on a spec listed in `KNOWN` (a bt-synth bug with its file under
tests/referee/disagreements/) is printed as KNOWN and counted apart, not fatal. The
closing line reads `soak: A agree, D disagree, F fatal, R refused-limit (not compared),
K known (not fatal)`.
"""

import argparse
import hashlib
import json
import os
import subprocess
import sys
import time
from collections import Counter
from concurrent.futures import ProcessPoolExecutor

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import referee  # noqa: E402

CATEGORIES = [
    "strict",
    "derive-tree-bare",
    "derive-no-solution",
    "derived-realizable",
    "derived-needed",
    "derived-keepable",
    "derived-minimal",
    "check-verified",
    "rejected",
    "derived-unreadable",
    "refused-limit",
]
# What a refusal at a size limit is: "count" (apart) or "disagree". One line to make
# the limit refusals fatal once the binary has no such limit in the generator's range.
REFUSALS = "count"
# Known disagreements, each a bt-synth bug explained (and minimized) in a file under
# tests/referee/disagreements/: the first 16 hex digits of the sha256 of the generated
# spec's text, and that file. Their disagreements are reported as known, not fatal,
# and a known spec that agrees again is reported, to be taken out. Only that exact
# spec is excused: the same bug anywhere else is a disagreement.
KNOWN: dict = {}


def limit_refusal(code, out):
    """The message of a refusal at a documented size limit, or None."""
    err = (out or {}).get("error") or {}
    msg = err.get("message") or ""
    if code == 2 and err.get("kind") in ("not_implemented", "limit") and "supports at most" in msg:
        return msg
    return None


BIN_SECS = [0.0]  # this process's time in the binary
TIMEOUT = [300.0]  # seconds per run of the binary (--timeout)


class TimedOut(Exception):
    pass


def run(binary, args):
    t0 = time.perf_counter()
    try:
        p = subprocess.run([binary, *args], capture_output=True, text=True, timeout=TIMEOUT[0])
    except subprocess.TimeoutExpired:
        raise TimedOut(" ".join(args[:1] + args[2:]))
    finally:
        BIN_SECS[0] += time.perf_counter() - t0
    try:
        out = json.loads(p.stdout) if p.stdout.strip() else None
    except json.JSONDecodeError:
        out = None
    return p.returncode, out, p.stderr


def check_hint(binary, path):
    """`bt-synth check`'s verdict on the derive-mode tree, for the report."""
    code, _, err = run(binary, ["check", path])
    return f"check exit {code}: {err.strip().splitlines()[0] if err.strip() else ''}"


def one(job):
    seed, o = job
    path = os.path.join(o["out"], f"seed-{seed}.toml")
    text = referee.gen_spec(seed, o["profile"])
    with open(path, "w", encoding="utf-8") as fh:
        fh.write(text)
    res = {"seed": seed, "path": path, "results": [], "notes": []}
    known = KNOWN.get(hashlib.sha256(text.encode()).hexdigest()[:16])
    if known:
        res["known"] = known
    BIN_SECS[0] = 0.0
    TIMEOUT[0] = o["timeout"]
    try:
        return judge(res, text, path, o["bin"], o["refusals"])
    except TimedOut as e:
        res["timed_out"] = str(e)
        return res
    finally:
        res["bin_secs"] = BIN_SECS[0]


def judge(res, text, path, binary, refusals):
    t0 = time.perf_counter()
    try:
        ok, _ = referee.realizable(referee.load_text(text))
    except referee.Unsupported as e:
        res["unsupported"] = str(e)
        return res
    res["referee_secs"] = time.perf_counter() - t0
    res["realizable"] = ok

    def verdict(cat, agree, detail=""):
        res["results"].append((cat, agree, detail))

    def refused(mode, code, out):
        msg = limit_refusal(code, out)
        if msg is None:
            return False
        if refusals == "disagree":
            verdict("refused-limit", False, f"{mode}: {msg}")
        else:
            res.setdefault("refused", {})[mode] = msg
        return True

    code, out, err = run(binary, ["synth", path, "--mode", "strict", "--format", "json"])
    strict_refused = refused("strict", code, out)
    not_impl = code == 2 and out and out.get("error", {}).get("kind") == "not_implemented"
    res["strict_ran"] = not not_impl and not strict_refused
    if res["strict_ran"]:
        if code in (0, 1):
            verdict("strict", (code == 0) == ok, f"strict exit {code}, referee {ok}")
        else:
            verdict("rejected", False, f"strict exit {code}: {err.strip()[:200]}")

    code, out, err = run(binary, ["synth", path, "--format", "json"])
    if refused("derive", code, out):
        return res
    if code == 1:
        verdict("derive-no-solution", not ok, "derive: no solution, referee: realizable")
    elif code == 0:
        derived = [d["formula"] for d in out.get("derived_assumptions", [])]
        res["derived"] = derived
        verified = run(binary, ["check", path])[0] == 0
        if not derived:
            agree = ok
            verdict("derive-tree-bare", agree, "" if agree else check_hint(binary, path))
            if verified:
                verdict("check-verified", ok, "check verifies the tree, referee: unrealizable")
        else:
            t1 = time.perf_counter()
            try:
                d = referee.check_derived(text, derived, minimal=True)
            except referee.Unsupported as e:
                verdict("derived-unreadable", False, str(e))
                return res
            res["derived_secs"] = time.perf_counter() - t1
            hint = "" if d["realizable"] else check_hint(binary, path)
            verdict("derived-realizable", d["realizable"], f"D = {derived} {hint}")
            if verified:
                verdict("check-verified", d["realizable"], f"check verifies the tree under D = {derived}")
            for f, needed in zip(derived, d["needed"]):
                verdict("derived-needed", needed, f"not needed: {f}")
            verdict("derived-keepable", d["keepable"], f"not keepable: {derived}")
            res["untried"] = sum(d["untried"])
            for f, wins, untried in zip(derived, d["minimal"], d["untried"]):
                more = f" ({untried} further weakenings not tried)" if untried else ""
                verdict("derived-minimal", not wins,
                        f"not minimal: {f} weakens to {wins} and still wins, D = {derived}{more}")
    else:
        verdict("rejected", False, f"derive exit {code}: {err.strip()[:200]}")
    return res


def main(argv):
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(os.path.dirname(here))
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seeds", type=int, default=300)
    ap.add_argument("--start", type=int, default=0)
    ap.add_argument("--bin", default=os.path.join(root, "target", "debug", "bt-synth"))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default=os.path.join(root, "target", "referee-soak"))
    ap.add_argument("--fatal", default="all", help="comma-separated categories, or all")
    ap.add_argument("--json", help="write the summary here")
    ap.add_argument("--refusals", choices=["count", "disagree"], default=REFUSALS,
                    help="a refusal at a size limit: counted apart, or a disagreement")
    ap.add_argument("--timeout", type=float, default=300.0,
                    help="seconds per run of the binary; a spec that takes longer is counted apart")
    referee.add_profile_args(ap)
    a = ap.parse_args(argv)
    profile = referee.profile_from_args(a)
    fatal = set(CATEGORIES) if a.fatal == "all" else set(a.fatal.split(","))
    unknown = fatal - set(CATEGORIES)
    if unknown:
        ap.error(f"unknown categories {sorted(unknown)}")
    os.makedirs(a.out, exist_ok=True)
    started = time.perf_counter()
    opts = {"out": a.out, "bin": a.bin, "profile": profile, "refusals": a.refusals, "timeout": a.timeout}
    jobs = [(s, opts) for s in range(a.start, a.start + a.seeds)]
    with ProcessPoolExecutor(max_workers=a.jobs) as pool:
        results = list(pool.map(one, jobs, chunksize=4))
    wall = time.perf_counter() - started

    counts = {c: [0, 0] for c in CATEGORIES}
    disagreements = []
    known = []  # (category, path, detail, file)
    for r in results:
        for cat, agree, detail in r["results"]:
            if not agree and "known" in r:
                known.append((cat, r["path"], detail, r["known"]))
                continue
            counts[cat][0 if agree else 1] += 1
            if not agree:
                disagreements.append((cat, r["path"], detail))
    agree_again = [r for r in results if "known" in r and r["results"]
                   and all(agree for _, agree, _ in r["results"])]
    unsupported = [r for r in results if "unsupported" in r]
    judged = [r for r in results if "realizable" in r]
    strict_ran = sum(1 for r in judged if r.get("strict_ran"))
    ref_secs = sorted(r["referee_secs"] for r in judged)
    der_secs = [r["derived_secs"] for r in judged if "derived_secs" in r]
    refused = [r for r in judged if "refused" in r]
    reasons = Counter(msg for r in refused for msg in set(r["refused"].values()))

    print(f"generator: {profile.describe()}")
    print(f"specs: {len(results)} (seeds {a.start}..{a.start + a.seeds - 1}), "
          f"judged {len(judged)}, outside the referee's fragment {len(unsupported)}")
    print(f"referee: {sum(r['realizable'] for r in judged)} realizable, "
          f"{sum(not r['realizable'] for r in judged)} unrealizable")
    print(f"strict mode: {'ran on ' + str(strict_ran) if strict_ran else 'not implemented: not compared'}")
    for cat in CATEGORIES:
        ag, dis = counts[cat]
        if cat == "refused-limit" and a.refusals == "count":
            continue
        print(f"  {cat:20} agree {ag:6}  disagree {dis:4}{'  (fatal)' if cat in fatal and dis else ''}")
    if a.refusals == "count":
        print(f"  refused-limit        {len(refused):6} specs refused at a size limit, not compared "
              f"(neither agreement nor disagreement; referee: "
              f"{sum(r['realizable'] for r in refused)} of them realizable)")
        for msg, n in sorted(reasons.items()):
            print(f"    {n:6} x {msg}")
    untried = [r["untried"] for r in judged if r.get("untried")]
    if untried:
        print(f"  derived-minimal: {sum(untried)} weakenings past the cap of {referee.MAX_WEAKENINGS} "
              f"per conjunct not tried, on {len(untried)} specs")
    timed_out = [r for r in judged if "timed_out" in r]
    if timed_out:
        print(f"  timed-out            {len(timed_out):6} specs where a run of the binary took over "
              f"{a.timeout:g} s, not compared: {', '.join(r['path'] for r in timed_out[:10])}")
    if ref_secs:
        print(f"referee time per spec: median {ref_secs[len(ref_secs) // 2] * 1e3:.1f} ms, "
              f"max {ref_secs[-1] * 1e3:.1f} ms; derived checks {sum(der_secs):.1f} s in all "
              f"({len(der_secs)} sets); wall {wall:.1f} s with {a.jobs} jobs")
    bin_secs = sorted(r["bin_secs"] for r in results)
    print(f"bt-synth time per spec (synth, check): median {bin_secs[len(bin_secs) // 2] * 1e3:.1f} ms, "
          f"max {bin_secs[-1] * 1e3:.1f} ms, {sum(bin_secs):.1f} s in all")
    for cat, path, detail in disagreements:
        print(f"DISAGREE {cat}: {path}: {detail}")
    for cat, path, detail, why in known:
        print(f"KNOWN {cat}: {path}: {detail} (a bt-synth bug: tests/referee/disagreements/{why})")
    for r in agree_again:
        print(f"NOTE: {r['path']} is listed in soak.py's KNOWN ({r['known']}) but agrees now: "
              f"take it out")
    n_fatal = sum(1 for cat, _, _ in disagreements if cat in fatal)
    passed = sum(counts[c][0] for c in CATEGORIES)
    failed = sum(counts[c][1] for c in CATEGORIES)
    if a.json:
        with open(a.json, "w", encoding="utf-8") as fh:
            json.dump({"counts": counts, "strict_ran": strict_ran, "wall_secs": wall,
                       "disagreements": disagreements, "judged": len(judged),
                       "refused_limit": len(refused), "known": known,
                       "generator": profile.describe()}, fh, indent=1)
    print(f"soak: {passed} agree, {failed} disagree, {n_fatal} fatal, "
          f"{len(refused)} refused-limit (not compared), {len(known)} known (not fatal)")
    return 1 if n_fatal else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
