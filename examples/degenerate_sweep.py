#!/usr/bin/env python3
"""A contact sliding toward an edge end in steps of 10^-k: floating point against exact.

The triangle (0,0), (4,0), (1,3) is grasped where the contact normals meet at a rational point
c_k, chosen so that the contact on edge 2 sits 10^-k (of the edge) from its end at (0, 0): an
immobilizing grasp written exactly with rational numbers. For each k the floating-point MaxICS
of disc 2 moving straight out is compared with the exact one (30 digits), and a one-step plan
that moves disc 2 by the floating-point MaxICS is certified exactly: where floating point
overshoots, the exact certifier refutes its move. Plots both to PNG.

    PYTHONPATH=build/python /usr/bin/python3 examples/degenerate_sweep.py sweep.png [kmax]
"""
import sys
from fractions import Fraction as F

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

import ics

V = [(F(0), F(0)), (F(4), F(0)), (F(1), F(3))]


def foot(c, a, b):
    """Foot of the perpendicular from c on the line ab (exact)."""
    ex, ey = b[0] - a[0], b[1] - a[1]
    t = ((c[0] - a[0]) * ex + (c[1] - a[1]) * ey) / (ex * ex + ey * ey)
    return (a[0] + t * ex, a[1] + t * ey), t


def scene_for(k):
    t = 1 - F(1, 10**k)                     # along edge 2, from (1, 3) to (0, 0)
    p = (V[2][0] + t * (V[0][0] - V[2][0]), V[2][1] + t * (V[0][1] - V[2][1]))
    lam = F(1, 10**k)                        # inward along edge 2's normal (3, -1)
    c = (p[0] + 3 * lam, p[1] - lam)
    discs = [foot(c, V[e], V[(e + 1) % 3])[0] for e in range(3)]
    s = lambda x: f"{x.numerator}/{x.denominator}"
    return {"polygon": [[0, 0], [4, 0], [1, 3]], "disc_radius": 0, "object_pose": [0, 0, 0],
            "discs": [[s(d[0]), s(d[1])] for d in discs], "contact_edges": [0, 1, 2]}, discs


def main(out, kmax=14):
    ks, rel, verdicts = [], [], []
    out_dir = (-3.0, 1.0)  # edge 2's outward normal: disc 2 moves straight out
    for k in range(1, kmax + 1):
        spec, discs = scene_for(k)
        scene = ics.Scene.load(spec)
        fp = scene.max_ics(2, out_dir)["value"]
        ex = scene.max_ics(2, out_dir, exact=True, digits=30)
        lo, hi = ex["interval"]
        exact = (lo + hi) / 2
        # A plan moving disc 2 by the floating-point MaxICS, written with the double's digits.
        ux, uy = -3 / 10**0.5, 1 / 10**0.5
        to = [repr(float(discs[2][0]) + fp * ux), repr(float(discs[2][1]) + fp * uy)]
        plan = ics.Plan.load({"format": "ics-plan/1", "scene": spec,
                              "steps": [{"disc": 2, "to": to, "label": "out by the fp MaxICS"}]})
        v = plan.certify()["verdict"]
        ks.append(k)
        rel.append(abs(F(fp) - exact) / exact)
        verdicts.append(v)
        print(f"k = {k:2d}: fp {fp:.17g}  exact {ex['value']}  relative difference {float(rel[-1]):.3g}  "
              f"exact verdict of the fp move: {v}")
    fig, ax = plt.subplots(figsize=(7, 4))
    colours = {"certified": "tab:green", "critical": "tab:orange", "refuted": "tab:red"}
    ax.semilogy(ks, [max(float(r), 1e-18) for r in rel], color="grey", lw=1)
    for k, r, v in zip(ks, rel, verdicts):
        ax.semilogy([k], [max(float(r), 1e-18)], "o", color=colours[v])
    for v, c in colours.items():
        ax.plot([], [], "o", color=c, label=f"fp move {v} exactly")
    ax.set_xlabel("k (contact 10^-k of the edge from its end)")
    ax.set_ylabel("|fp MaxICS - exact| / exact")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")
    return ks, rel, verdicts


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    main(sys.argv[1], int(sys.argv[2]) if len(sys.argv) == 3 else 14)
