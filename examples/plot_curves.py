#!/usr/bin/env python3
"""The contact curve and the twelve critical curves of a scene in the (theta, delta) plane, to PNG.

    PYTHONPATH=build/python /usr/bin/python3 examples/plot_curves.py data/paper-triangle.json 0 0,-1 curves.png
"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import ics


def main(scene_path, disc, direction, out):
    scene = ics.Scene.load(scene_path)
    c = scene.curves(disc, direction, samples=1441)
    m = scene.max_ics(disc, direction)
    fig, ax = plt.subplots(figsize=(8, 5))
    ax.plot(c["theta"], c["contact"], color="black", lw=2, label="contact curve")
    for k, cond in enumerate(c["conditions"]):
        y = np.where(np.abs(c["critical"][k]) < 10 * max(1.0, m["value"]), c["critical"][k], np.nan)
        ax.plot(c["theta"], y, lw=0.8, label=f"critical {cond['i']}{cond['j']} end {cond['end']}")
    ax.axhline(m["value"], color="red", ls="--", lw=1, label=f"MaxICS = {m['value']:.6g}")
    ax.set_ylim(-0.5 * m["value"], 3 * m["value"])
    ax.set_xlabel("theta (rad)")
    ax.set_ylabel("delta (travel of disc %d)" % disc)
    ax.legend(fontsize=6, ncol=2, loc="upper right")
    ax.set_title(f"{scene_path}: disc {disc} along {direction}")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"wrote {out} (MaxICS {m['value']:.10g})")


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    main(sys.argv[1], int(sys.argv[2]), tuple(float(v) for v in sys.argv[3].split(",")), sys.argv[4])
