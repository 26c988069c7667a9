#!/usr/bin/env python3
"""Lengthens each step of complete-criterion plans and certifies the result: how often the
certifier decides (certified, refuted by an escape or a squeeze) and how often it cannot (undecided).

For every caged step i of each plan and each factor f (1.5, 2, 3): the plan's steps 0..i, step i's
segment made f times as long (exact decimal arithmetic on the file's numbers; the recorded pose of
step i dropped), certified with `ics certify --json --fp`. The last step's exact verdict and
witness kind are tallied, with the floating-point check's verdict of that step beside it
(the kernel's walk of the reachable orientations, carried from step to step).

Usage: scripts/lengthened_steps.py ICS PLAN.json ... [--factors 1.5,2,3] [--jobs N] [--keep DIR]
                                  [--no-paper-first]

--no-paper-first is passed to `ics certify`: the complete criterion's own certificates decide every
step (without it, a step the paper's certifier shows caged is decided by that).
"""
import argparse
import collections
import json
import os
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from decimal import Decimal, getcontext
from fractions import Fraction

getcontext().prec = 40


def exact(x):
    return Fraction(x) if isinstance(x, str) else Fraction(repr(x)) if isinstance(x, float) else Fraction(x)


def decimal(q):
    return str(Decimal(q.numerator) / Decimal(q.denominator))


def lengthened(plan, factors):
    """(step index, factor, plan) for every caged step and factor."""
    pos = [[exact(c) for c in d] for d in plan["scene"]["discs"]]
    for i, st in enumerate(plan["steps"]):
        k, to = st["disc"], [exact(c) for c in st["to"]]
        if not st.get("approach"):
            for f in factors:
                q = json.loads(json.dumps(plan))
                q["steps"] = q["steps"][: i + 1]
                q["steps"][i]["to"] = [decimal(pos[k][c] + f * (to[c] - pos[k][c])) for c in range(2)]
                q["steps"][i].pop("object_pose", None)
                yield i, f, q
        pos[k] = to


def certify(ics, path, extra=()):
    t0 = time.monotonic()
    r = subprocess.run([ics, "certify", path, "--json", "--fp", *extra], capture_output=True, text=True, timeout=1800)
    seconds = time.monotonic() - t0
    try:
        rep = json.loads(r.stdout)
    except json.JSONDecodeError:
        return {"exit": r.returncode, "verdict": "error", "kind": r.stderr.strip()[:120], "fp": "-", "seconds": seconds}
    last = rep["steps"][-1]
    w = last.get("witness") or {}
    return {"exit": r.returncode, "verdict": rep["verdict"], "kind": w.get("kind", "-"),
            "fp": last.get("fp_verdict", "-"), "seconds": seconds}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("ics")
    ap.add_argument("plans", nargs="+")
    ap.add_argument("--factors", default="1.5,2,3")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--keep", help="write the lengthened plans here (else a temporary directory)")
    ap.add_argument("--no-paper-first", action="store_true",
                    help="pass --no-paper-first to ics certify (the complete criterion's own certificates only)")
    a = ap.parse_args()
    factors = [Fraction(x) for x in a.factors.split(",")]
    out_dir = a.keep or tempfile.mkdtemp(prefix="lengthened-")
    os.makedirs(out_dir, exist_ok=True)
    jobs = []
    for path in a.plans:
        name = os.path.splitext(os.path.basename(path))[0]
        for i, f, q in lengthened(json.load(open(path)), factors):
            p = os.path.join(out_dir, "%s-step%d-x%s.json" % (name, i, str(float(f))))
            if os.path.exists(p):
                sys.exit("lengthened_steps: %s exists (choose an empty --keep directory)" % p)
            with open(p, "w") as fh:
                json.dump(q, fh)
            jobs.append((name, i, f, p))
    tally = collections.Counter()
    per_plan = collections.defaultdict(collections.Counter)
    seconds = []
    with ThreadPoolExecutor(a.jobs) as ex:
        for (name, i, f, p), r in zip(jobs, ex.map(lambda j: certify(a.ics, j[3], ("--no-paper-first",) if a.no_paper_first else ()), jobs)):
            key = (r["verdict"], r["kind"], r["fp"])
            tally[key] += 1
            per_plan[name][r["verdict"]] += 1
            seconds.append(r["seconds"])
            print("%-60s step %3d x%-4s %-10s %-9s fp %-9s %6.2f s" % (name, i, float(f), r["verdict"], r["kind"],
                                                                       r["fp"], r["seconds"]), flush=True)
    print("\n%d lengthened plans from %d plans (factors %s)" % (len(jobs), len(a.plans), a.factors))
    print("%-10s %-9s %-18s %s" % ("verdict", "witness", "fp verdict (step)", "count"))
    for (v, k, fp), n in sorted(tally.items(), key=lambda kv: -kv[1]):
        print("%-10s %-9s %-18s %d" % (v, k, fp, n))
    for name, c in per_plan.items():
        print("%-60s %s" % (name, ", ".join("%s %d" % kv for kv in sorted(c.items()))))
    seconds.sort()
    print("certification seconds: median %.2f, max %.2f" % (seconds[len(seconds) // 2], seconds[-1]))
    disagree = sum(n for (v, _, fp), n in tally.items() if (v == "certified") != (fp == "certified") and v != "undecided")
    print("exact and floating point disagree on %d (undecided ones not counted)" % disagree)


if __name__ == "__main__":
    main()
