#!/usr/bin/env python3
"""Exact squeezes of closing moves against the paper's exact immobilization, on random scenes.

For random convex 3..12-gons (fixed seed) with r = 0 or r = 0.05, at offsets up to 1e6 and scales
1e-3..1e3: the best immobilizing grasp (`ics grasp`), one disc pulled back along its edge's
outward normal by 0.1% to 3% of the diameter (a loose cage), then moved back along that normal.
Under the complete criterion the object's hole closes where the discs immobilize it, which is
where the paper's criterion ends the move too (event "immobilized"): two exact computations by
different code (a root of a quadratic in the travel, proven by box certificates and the triangle
structure; a Sturm-isolated root of the contact curves' polynomial). Both are asked for 30 digits
and compared digit for digit.

Usage: scripts/squeeze_events.py [ICS] [--random N] [--seed S] [--verbose] [--keep DIR]
"""
import json
import math
import os
import random
import statistics
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from user_scenes import convex_polygon, fmt  # noqa: E402


def maxics(ics, path, disc, d, complete):
    cmd = [ics, "maxics", path, "--disc", str(disc), "--dir", d, "--exact", "--json", "--digits", "30"]
    if complete:
        cmd += ["--criterion", "complete"]
    t = time.time()
    p = subprocess.run(cmd, capture_output=True, text=True)
    dt = time.time() - t
    if p.returncode != 0:
        return {"error": p.stderr.strip()[:160], "seconds": dt}
    j = json.loads(p.stdout)
    return {"value": j["max_ics"], "event": j["event"]["kind"], "edges": j["event"].get("edges"), "seconds": dt}


def main():
    args = sys.argv[1:]
    ics = args[0] if args and not args[0].startswith("--") else "build/ics"
    n_cases = int(args[args.index("--random") + 1]) if "--random" in args else 12
    seed = int(args[args.index("--seed") + 1]) if "--seed" in args else 7
    verbose = "--verbose" in args
    keep = args[args.index("--keep") + 1] if "--keep" in args else None
    rng = random.Random(seed)
    rows = []
    with tempfile.TemporaryDirectory() as tmp_dir:
        tmp = keep or tmp_dir
        os.makedirs(tmp, exist_ok=True)
        for c in range(n_cases):
            n = rng.randint(3, 12)
            poly = convex_polygon(rng, n)
            r = rng.choice([0.0, 0.05])
            off = rng.choice([0.0, 1e3, 1e6])
            scale = rng.choice([1e-3, 1.0, 1e3])
            pull = math.exp(rng.uniform(math.log(1e-3), math.log(3e-2)))
            disc = rng.randrange(3)
            name = f"case{c}"
            path = os.path.join(tmp, name + ".json")
            base = {"polygon": [[fmt(x * scale), fmt(y * scale)] for x, y in poly], "disc_radius": fmt(r * scale),
                    "object_pose": [off, off, 0]}
            with open(path, "w") as f:
                json.dump(base, f)
            g = subprocess.run([ics, "grasp", path, "--json", "--top", "1"], capture_output=True, text=True)
            if g.returncode != 0:
                rows.append({"name": name, "n": len(poly), "status": "no grasp"})
                continue
            grasp = json.loads(g.stdout)["grasps"][0]
            diam = max(math.dist(a, b) for a in poly for b in poly)
            discs, normals = [], []
            for e, t in zip(grasp["edges"], grasp["at"]):
                a, b = poly[e], poly[(e + 1) % len(poly)]
                L = math.hypot(b[0] - a[0], b[1] - a[1])
                nx, ny = (b[1] - a[1]) / L, -(b[0] - a[0]) / L
                px, py = a[0] + t * (b[0] - a[0]) + r * nx, a[1] + t * (b[1] - a[1]) + r * ny
                normals.append((nx, ny))
                discs.append([px, py])
            nx, ny = normals[disc]
            discs[disc] = [discs[disc][0] + pull * diam * nx, discs[disc][1] + pull * diam * ny]
            scene = dict(base)
            scene["discs"] = [[fmt(x * scale + off), fmt(y * scale + off)] for x, y in discs]
            scene["contact_edges"] = grasp["edges"]
            with open(path, "w") as f:
                json.dump(scene, f)
            d = f"{fmt(-nx)},{fmt(-ny)}"
            row_cmd = f"{ics} maxics {path} --disc {disc} --dir={d} --exact --criterion complete"
            complete = maxics(ics, path, disc, d, True)
            paper = maxics(ics, path, disc, d, False)
            row = {"name": name, "n": len(poly), "r": r, "off": off, "scale": scale, "pull": pull,
                   "complete": complete, "paper": paper, "command": row_cmd}
            if "value" in complete and "value" in paper:
                a, b = complete["value"], paper["value"]
                same = 0
                for x, y in zip(a.lstrip("0."), b.lstrip("0.")):
                    if x != y:
                        break
                    same += 1
                row["status"] = "equal" if a == b else f"{same} digits agree"
            else:
                row["status"] = "complete: " + complete.get("error", "ok") + "; paper: " + paper.get("error", "ok")
            rows.append(row)
            if verbose:
                print(json.dumps(row), flush=True)
    print(f"{'case':8} {'n':>3} {'r':>5} {'offset':>7} {'scale':>6}  {'complete event':22} {'s':>6}  "
          f"{'paper':>6}  result")
    for row in rows:
        if "complete" not in row:
            print(f"{row['name']:8} {row['n']:3d}  {row['status']}")
            continue
        c, p = row["complete"], row["paper"]
        ev = c.get("event", "error") + (f" {c['edges']}" if c.get("edges") else "")
        print(f"{row['name']:8} {row['n']:3d} {row['r']:5g} {row['off']:7g} {row['scale']:6g}  {ev:22} "
              f"{c['seconds']:6.2f}  {p['seconds']:6.2f}  {row['status']}")
    done = [r for r in rows if r.get("status") == "equal"]
    times = [r["complete"]["seconds"] for r in done]
    print(f"\n{len(done)} of {len(rows)} equal to 30 digits" +
          (f"; complete --exact median {statistics.median(times):.2f} s, worst {max(times):.2f} s" if times else ""))


if __name__ == "__main__":
    main()
