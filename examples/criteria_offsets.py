#!/usr/bin/env python3
"""Both criteria on two scenes posed far from the origin and scaled: the plans must not change.

The pentagon grasp (r = 0.1) and the unit triangle (midpoints, r = 0.05), each at offsets 0, 1e3,
1e6 (scale 1), at scales 1e-3, 1, 1e3 (offset 0; polygon, radius and goal scaled exactly), and at
the two extreme mixtures. Each is planned to 1 left, 0.5 up (times the scale), turned pi/3, with
`criterion="ics"` and `"complete"`, and certified exactly by the criterion its plan names.
Prints one line per plan: moves, planning and certification time, verdict.

    PYTHONPATH=build/python /usr/bin/python3 examples/criteria_offsets.py [out.txt]
"""
import math
import sys
from fractions import Fraction

import ics

PENTAGON = ("pent r=0.1", [[0, 0], [2, 0], [2.5, 1.2], [1, 2], [-0.5, 1.1]], "0.1", [0, 2, 3],
            ["0.521762", "0.5", "0.485913"])
TRIANGLE = ("tri r=0.05", [[0, 0], [1, 0], ["1/2", "0.8660254037844386"]], "0.05", [0, 1, 2],
            ["1/2", "1/2", "1/2"])
# (offset, scale): the offsets at scale 1, the scales at offset 0, then both at once.
POSES = [(0, 1e-3), (0, 1), (0, 1e3), (1e3, 1), (1e6, 1)]
MIXED = [(PENTAGON, 1e6, 1e3), (TRIANGLE, 1e6, 1e-3)]


def scaled(x, scale):
    """x * scale as an exact fraction's text (x a number or a fraction's text)."""
    return str(Fraction(str(x)) * Fraction(str(scale)))


def run(out, family, offset, scale):
    name, polygon, r, edges, at = family
    scene = ics.Scene.load({"polygon": [[scaled(x, scale), scaled(y, scale)] for x, y in polygon],
                            "disc_radius": scaled(r, scale), "object_pose": [offset, offset, 0],
                            "grasp": {"edges": edges, "at": at}})
    goal = (repr(offset - scale), repr(offset + 0.5 * scale), repr(math.pi / 3))
    for criterion in ("ics", "complete"):
        head = f"{name:11} off {offset:8g} scale {scale:6g} {criterion:8}"
        try:
            plan = ics.plan(scene, goal, criterion=criterion)  # certified as written, by its criterion
            sm = plan.summary
            fallback = sm.get("fallback_from")
            note = f" (the paper's plan: the complete one, {fallback['moves']} moves, was not certified)" if fallback else ""
            print(f"{head} moves {len(plan):3d} plan {sm['plan_seconds']:6.2f}s certify {sm['certify_seconds']:6.2f}s "
                  f"{sm['exact_verdict']}{note}", file=out, flush=True)
        except Exception as e:  # a failure is a result here: print it and go on
            print(f"{head} ERROR {type(e).__name__}: {str(e)[:200]}", file=out, flush=True)


def main():
    out = open(sys.argv[1], "w") if len(sys.argv) > 1 else sys.stdout
    for family in (PENTAGON, TRIANGLE):
        for offset, scale in POSES:
            run(out, family, offset, scale)
    for family, offset, scale in MIXED:
        run(out, family, offset, scale)


if __name__ == "__main__":
    main()
