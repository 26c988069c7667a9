#!/usr/bin/env python3
"""Moves per plan with the paper's criterion and with the complete one, on a family of scenes.

Each scene is planned to the paper's goal (-1, 0.5, pi/3) twice: `criterion="ics"` (every move
inside the paper's MaxICS) and `criterion="complete"` (every move caged under the complete
criterion, checked with the ICS first). Both plans are certified exactly, each by the criterion
it names. Prints one row per scene: moves, largest translation per cycle, planning time, verdicts.

    PYTHONPATH=build/python /usr/bin/python3 examples/criteria_moves.py [out.txt]
"""
import math
import sys

import ics

GOAL = ("-1", "0.5", repr(math.pi / 3))

# The paper's unit triangle (midpoint grasp) for three radii, and a pentagon with the best grasp
# `ics grasp` ranks for it, r = 0 and r = 0.1.
TRIANGLE = [[0, 0], [1, 0], ["1/2", "0.8660254037844386"]]
PENTAGON = [[0, 0], [2, 0], [2.5, 1.2], [1, 2], [-0.5, 1.1]]
SCENES = [
    ("unit triangle, r = 0", TRIANGLE, "0", [0, 1, 2], ["1/2", "1/2", "1/2"]),
    ("unit triangle, r = 0.05", TRIANGLE, "0.05", [0, 1, 2], ["1/2", "1/2", "1/2"]),
    ("unit triangle, r = 0.1", TRIANGLE, "0.1", [0, 1, 2], ["1/2", "1/2", "1/2"]),
    ("pentagon, r = 0", PENTAGON, "0", [0, 2, 3], ["0.521762", "0.5", "0.485913"]),
    ("pentagon, r = 0.1", PENTAGON, "0.1", [0, 2, 3], ["0.521762", "0.5", "0.485913"]),
]


def scene(polygon, r, edges, at):
    return ics.Scene.load({"polygon": polygon, "disc_radius": r, "object_pose": [0, 0, 0],
                           "grasp": {"edges": edges, "at": at}})


def main():
    out = open(sys.argv[1], "w") if len(sys.argv) > 1 else sys.stdout
    head = f"{'scene':26} {'moves ics':>9} {'complete':>9} {'time ics':>9} {'complete':>9}  verdicts (ics, complete)"
    print(head, file=out, flush=True)
    for name, poly, r, edges, at in SCENES:
        row = {}
        for criterion in ("ics", "complete"):
            p = ics.plan(scene(poly, r, edges, at), GOAL, criterion=criterion)  # certified as written
            verdict = p.summary["exact_verdict"] + (" (paper's plan)" if "fallback_from" in p.summary else "")
            row[criterion] = (len(p), p.summary["plan_seconds"], verdict)
        (mi, ti, vi), (mc, tc, vc) = row["ics"], row["complete"]
        print(f"{name:26} {mi:9d} {mc:9d} {ti:8.2f}s {tc:8.2f}s  {vi}, {vc}", file=out, flush=True)


if __name__ == "__main__":
    main()
