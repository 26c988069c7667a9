#!/usr/bin/env python3
"""Plans and certifies a family of user scenes with `ics plan` and summarises the outcome.

The family (fixed seed): the rational 4:3:5 right triangle with r = 1/10 at offsets 0, 1e3, 1e6
and scales 1e-3, 1, 1e3 (the offset once in the polygon's coordinates, once in the object pose),
and random convex 3..12-gons with r = 0 or 0.05, a `grasp` scene (fractions from `ics grasp`) or
discs at home positions, offsets up to 1e6, scales 1e-3..1e3, goals up to 2 diameters away and
turned by up to pi. Every plan is certified by `ics plan` itself before it is written.

Usage: scripts/user_scenes.py [ICS] [--random N] [--seed S] [--verbose] [--keep DIR]
                              [--criterion ics|complete] [--timeout SECONDS]

--criterion is passed to `ics plan` (complete: every move caged under the complete criterion,
seconds to minutes per plan; where `ics plan` wrote the paper's plan instead, the reason is
listed); a plan that takes longer than --timeout is reported as such.
"""
import json
import math
import os
import random
import statistics
import subprocess
import sys
import tempfile


def convex_polygon(rng, n):
    angles = sorted(rng.uniform(0, 2 * math.pi) for _ in range(n))
    pts = sorted({(r * math.cos(a), r * math.sin(a)) for a, r in ((a, rng.uniform(0.6, 1.0)) for a in angles)})

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    hull = []
    for seq in (pts, list(reversed(pts))):
        part = []
        for p in seq:
            while len(part) >= 2 and cross(part[-2], part[-1], p) <= 1e-9:
                part.pop()
            part.append(p)
        hull += part[:-1]
    return hull


def fmt(v):
    return f"{v:.17g}"


def scene_case(ics, tmp, name, poly, r, off, scale, move, turn, home, in_pose, criterion="ics", timeout=None):
    """Writes the scene, plans with `ics plan --json`; returns a dict of the outcome."""
    po = 0 if in_pose else off
    pose = [off, off, 0] if in_pose else [0, 0, 0]
    base = {"polygon": [[fmt(x * scale + po), fmt(y * scale + po)] for x, y in poly],
            "disc_radius": fmt(r * scale), "object_pose": pose}
    path = os.path.join(tmp, name + ".json")
    with open(path, "w") as f:
        json.dump(base, f)
    g = subprocess.run([ics, "grasp", path, "--json", "--top", "1"], capture_output=True, text=True)
    if g.returncode != 0:
        return {"name": name, "status": "no grasp"}
    grasp = json.loads(g.stdout)["grasps"][0]
    scene = dict(base)
    if home:
        n = len(poly)
        discs = []
        for e, t in zip(grasp["edges"], grasp["at"]):
            a, b = poly[e], poly[(e + 1) % n]
            px, py = a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])
            L = math.hypot(b[0] - a[0], b[1] - a[1])
            nx, ny = (b[1] - a[1]) / L, -(b[0] - a[0]) / L
            discs.append([fmt((px + 3 * nx) * scale + off), fmt((py + 3 * ny) * scale + off)])
        scene["discs"] = discs
        scene["contact_edges"] = grasp["edges"]
    else:
        scene["grasp"] = {"edges": grasp["edges"], "at": [fmt(t) for t in grasp["at"]]}
    with open(path, "w") as f:
        json.dump(scene, f)
    # Goal: the centroid moves by `move` (polygon units) and the object turns by `turn`.
    cx = sum(p[0] for p in poly) / len(poly) * scale + po
    cy = sum(p[1] for p in poly) / len(poly) * scale + po
    tx = pose[0] + cx + move[0] * scale - (math.cos(turn) * cx - math.sin(turn) * cy)
    ty = pose[1] + cy + move[1] * scale - (math.sin(turn) * cx + math.cos(turn) * cy)
    out = os.path.join(tmp, name + "-plan.json")
    try:
        p = subprocess.run([ics, "plan", path, "--goal", f"{fmt(tx)},{fmt(ty)},{fmt(turn)}", "-o", out, "--json",
                            "--force", "--criterion", criterion], capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return {"name": name, "status": f"not planned within {timeout:g} s"}
    if p.returncode != 0:
        return {"name": name, "status": f"exit {p.returncode}: {p.stderr.strip()[:200]}"}
    j = json.loads(p.stdout)
    diam = max(math.dist(a, b) for a in poly for b in poly) * scale
    out = {"name": name, "status": j["exact_verdict"], "moves": j["steps"], "lb": j["lower_bound_moves"],
            "path": j["path_length"], "straight": j["straight_distance"], "diam": diam,
            "plan_ms": 1e3 * j["plan_seconds"], "certify_ms": 1e3 * j["certify_seconds"]}
    if "fallback_from" in j:  # --criterion complete: the paper's plan was written instead
        out["fallback"] = j["fallback_from"]
    return out


def main():
    args = sys.argv[1:]
    ics = args[0] if args and not args[0].startswith("--") else "build/ics"
    n_random = int(args[args.index("--random") + 1]) if "--random" in args else 40
    seed = int(args[args.index("--seed") + 1]) if "--seed" in args else 2026
    rng = random.Random(seed)
    cases = []
    keep = args[args.index("--keep") + 1] if "--keep" in args else None
    criterion = args[args.index("--criterion") + 1] if "--criterion" in args else "ics"
    timeout = float(args[args.index("--timeout") + 1]) if "--timeout" in args else None
    extra = {"criterion": criterion, "timeout": timeout}
    with tempfile.TemporaryDirectory() as tmp_dir:
        tmp = keep or tmp_dir
        os.makedirs(tmp, exist_ok=True)
        tri = [(0, 0), (0.8, 0), (0, 0.6)]
        for off in (0, 1e3, 1e6):
            for scale in (1e-3, 1, 1e3):
                for in_pose in (False, True):
                    cases.append(scene_case(ics, tmp, f"triangle-{off:g}-{scale:g}-{'pose' if in_pose else 'poly'}",
                                            tri, 0.1, off, scale, (0.5, 0.2), 0.3, False, in_pose, **extra))
        for i in range(n_random):
            poly = convex_polygon(rng, rng.randint(3, 12))
            cases.append(scene_case(ics, tmp, f"random-{i}", poly, rng.choice([0, 0.05]), rng.choice([0, 1e3, 1e6]),
                                    rng.choice([1e-3, 1, 1e3]), (rng.uniform(-2, 2), rng.uniform(-2, 2)),
                                    rng.uniform(-math.pi, math.pi), rng.random() < 0.4, rng.random() < 0.5, **extra))
    planned = [c for c in cases if "moves" in c]
    certified = [c for c in planned if c["status"] == "certified"]
    for c in cases:
        if "moves" not in c:
            print(f"{c['name']}: {c['status']}")
        elif "fallback" in c:
            f = c["fallback"]
            print(f"{c['name']}: {c['status']}, the paper's plan ({c['moves']} moves) instead of the complete one "
                  f"({f['moves']} moves): {f['reason'][:160]}")
        elif "--verbose" in args:
            print(f"{c['name']}: {c['status']}, {c['moves']} moves (lower bound {c['lb']}), path {c['path']:.4g} "
                  f"(straight {c['straight']:.4g}), planned in {c['plan_ms']:.1f} ms, certified in {c['certify_ms']:.0f} ms")
    ratios = sorted(c["moves"] / c["lb"] for c in planned if c["lb"] > 0)
    path_ok = [c for c in planned if c["path"] <= 1.2 * c["straight"] + c["diam"] * (1 + 1e-9)]
    excess = sorted(c["path"] / c["straight"] for c in planned if c["straight"] > 0)
    plan_ms = sorted(c["plan_ms"] for c in planned)
    cert_ms = sorted(c["certify_ms"] for c in planned)
    fallbacks = sum("fallback" in c for c in planned)
    print(f"scenes: {len(cases)}, planned: {len(planned)}, certified exactly: {len(certified)}"
          + (f" (of them {fallbacks} the paper's plan where the complete one was not certified)" if criterion == "complete" else ""))
    print(f"moves / lower bound: median {statistics.median(ratios):.3f}, 90th percentile "
          f"{ratios[int(0.9 * (len(ratios) - 1))]:.3f}, worst {ratios[-1]:.3f}; "
          f"within 1.5x: {sum(r <= 1.5 for r in ratios)} of {len(ratios)}")
    print(f"object path / straight distance: median {statistics.median(excess):.3f}, worst {excess[-1]:.3f}; "
          f"within 1.2 x straight + 1 diameter: {len(path_ok)} of {len(planned)}")
    print(f"planning time (ms): median {statistics.median(plan_ms):.1f}, worst {plan_ms[-1]:.1f}; "
          f"exact certification (ms): median {statistics.median(cert_ms):.1f}, worst {cert_ms[-1]:.1f}")
    return 0 if len(certified) == len(cases) else 1


if __name__ == "__main__":
    sys.exit(main())
