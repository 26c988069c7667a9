#!/usr/bin/env python3
"""Certifies every plan file (*.json with "format": "ics-plan/1") in a folder on N threads.

    PYTHONPATH=build/python /usr/bin/python3 examples/certify_dir.py FOLDER [threads]

Prints one line per plan and a count per verdict; exits 1 if any plan is not certified.
"""
import collections
import glob
import json
import os
import sys

import ics


def plans_in(folder):
    out = []
    for p in sorted(glob.glob(os.path.join(folder, "*.json"))):
        try:
            with open(p, encoding="utf-8") as f:
                if json.load(f).get("format", "").startswith("ics-plan/"):
                    out.append(p)
        except (OSError, ValueError, AttributeError):
            pass
    return out


def main(folder, threads=2):
    paths = plans_in(folder)
    records = ics.certify_files(paths, threads)
    for r in records:
        extra = f" (first failure at step {r['first_failure']})" if r["first_failure"] is not None else ""
        print(f"{r['verdict']:9s} {r['file']}{extra}  {r['seconds'] * 1e3:.1f} ms")
    counts = collections.Counter(r["verdict"] for r in records)
    print(", ".join(f"{n} {v}" for v, n in sorted(counts.items())) or "no plans")
    return 0 if all(r["verdict"] == "certified" for r in records) else 1


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], int(sys.argv[2]) if len(sys.argv) == 3 else 2))
