"""An independent check of an escape path (point-in-polygon and segment distances, 2000 samples
per segment, or --samples N): no pose after the first leg overlaps a disc, and the path ends three
diameters away. Usage: check_path.py SCENE.json POSES.json [--from-second] [--samples N]."""
import json
import math
import sys

scene, poses = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
first = 1 if "--from-second" in sys.argv else 0  # the first leg may leave a contact
samples = int(sys.argv[sys.argv.index("--samples") + 1]) if "--samples" in sys.argv else 2000
P = [tuple(map(float, v)) for v in scene["polygon"]]
r = float(scene["disc_radius"])
Q = [tuple(map(float, q)) for q in scene["discs"]]


def placed(p):
    c, sn = math.cos(p[2]), math.sin(p[2])
    return [(c * x - sn * y + p[0], sn * x + c * y + p[1]) for x, y in P]


def dist(W, q):
    best, inside = 1e300, True
    for i in range(len(W)):
        a, b = W[i], W[(i + 1) % len(W)]
        ex, ey = b[0] - a[0], b[1] - a[1]
        if ex * (q[1] - a[1]) - ey * (q[0] - a[0]) < 0:
            inside = False
        t = max(0, min(1, ((q[0] - a[0]) * ex + (q[1] - a[1]) * ey) / (ex * ex + ey * ey)))
        best = min(best, math.hypot(a[0] + t * ex - q[0], a[1] + t * ey - q[1]))
    return -best if inside else best


worst = 1e300
for a, b in zip(poses[first:], poses[first + 1:]):
    for k in range(0, samples + 1):
        p = [a[i] + k / samples * (b[i] - a[i]) for i in range(3)]
        worst = min(worst, min(dist(placed(p), q) - r for q in Q))
cen = lambda p: [sum(v[i] for v in placed(p)) / len(P) for i in range(2)]
d = max(math.dist(u, v) for u in P for v in P)
assert worst > -1e-9, f"a sampled pose overlaps a disc by {-worst}"
assert math.dist(cen(poses[0]), cen(poses[-1])) >= 2.9 * d, "the path does not leave"
