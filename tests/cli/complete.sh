#!/usr/bin/env bash
# The complete criterion from the command line: caged, escape, maxics --criterion, capture-region.
set -u
ics="$1"; data="$2"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0; n=0
ok() { n=$((n + 1)); if ! eval "$1"; then echo "FAIL: $1"; fail=$((fail + 1)); fi; }
py=/usr/bin/python3

# A grasp the paper's criterion and the complete one both call caged (exit 0).
"$ics" caged "$data/pentagon-loose.json" > "$tmp/c.txt"; st=$?
ok '[ $st -eq 0 ] && grep -q "^caged" "$tmp/c.txt"'
out=$("$ics" caged "$data/pentagon-loose.json" --json)
ok '[[ "$out" == *"\"criterion\": \"complete\""* && *"\"caged\": true"* && *"\"kind\": \"jam\""* ]]'
# No escape from it: exit 1, nothing written.
"$ics" escape "$data/pentagon-loose.json" --svg "$tmp/none.svg" > /dev/null; st=$?
ok '[ $st -eq 1 ] && [ ! -e "$tmp/none.svg" ]'

# The same object with disc 1 moved away: escapes, with a path.
cat > "$tmp/loose.json" <<'JSON'
{"polygon": [[0, 0], [2, 0], [2.5, 1.2], [1, 2], [-0.5, 1.1]], "disc_radius": "0.1",
 "object_pose": ["0.3", "-0.2", "0.25"], "contact_edges": [0, 2, 3],
 "discs": [[1.2, -0.55], [2.75, 1.9], [-0.3, 1.9]]}
JSON
"$ics" caged "$tmp/loose.json" > /dev/null; st=$?; ok '[ $st -eq 1 ]'
"$ics" escape "$tmp/loose.json" --json --svg "$tmp/e.svg" > "$tmp/e.json"; st=$?
ok '[ $st -eq 0 ] && grep -q "<svg" "$tmp/e.svg"'
# The path: starts at the object's pose, ends three diameters away, no sampled pose overlaps a
# disc (an independent check in Python: point-in-polygon and segment distances).
ok '$py - "$tmp/e.json" "$tmp/loose.json" <<'"'"'PY'"'"'
import json, math, sys
e = json.load(open(sys.argv[1])); s = json.load(open(sys.argv[2]))
P = [tuple(map(float, v)) for v in s["polygon"]]; r = float(s["disc_radius"])
Q = [tuple(map(float, q)) for q in s["discs"]]; pose0 = [float(x) for x in s["object_pose"]]
path = e["path"]
assert e["status"] == "found" and path[0] == pose0, path[0]
def placed(p):
    c, sn = math.cos(p[2]), math.sin(p[2])
    return [(c * x - sn * y + p[0], sn * x + c * y + p[1]) for x, y in P]
def dist(W, q):
    best, inside = 1e300, True
    for i in range(len(W)):
        a, b = W[i], W[(i + 1) % len(W)]
        ex, ey = b[0] - a[0], b[1] - a[1]
        if ex * (q[1] - a[1]) - ey * (q[0] - a[0]) < 0: inside = False
        t = max(0, min(1, ((q[0] - a[0]) * ex + (q[1] - a[1]) * ey) / (ex * ex + ey * ey)))
        best = min(best, math.hypot(a[0] + t * ex - q[0], a[1] + t * ey - q[1]))
    return -best if inside else best
worst = 1e300
for a, b in zip(path, path[1:]):
    for k in range(1, 2001):
        l = k / 2000
        p = [a[i] + l * (b[i] - a[i]) for i in range(3)]
        W = placed(p)
        worst = min(worst, min(dist(W, q) - r for q in Q))
cen = lambda p: [sum(v[i] for v in placed(p)) / len(P) for i in range(2)]
d = max(math.dist(u, v) for u in P for v in P)
assert worst > -1e-12, worst
assert math.dist(cen(path[0]), cen(path[-1])) >= 3 * d
PY'

# MaxICS with both criteria: the complete one is longer here.
out=$("$ics" maxics "$data/pentagon-loose.json" --disc 0 --dir 1,-2 --criterion complete --json)
ok '$py -c "import json,sys; j=json.loads(sys.argv[1]); assert j[\"criterion\"]==\"complete\" and j[\"max_ics\"] >= j[\"ics_max_ics\"]" "$out"'
"$ics" maxics "$data/pentagon-loose.json" --disc 0 --dir 1,-2 --criterion complete --exact > /dev/null 2>&1; st=$?
ok '[ $st -eq 2 ]'
"$ics" maxics "$data/pentagon-loose.json" --disc 0 --dir 1,-2 --criterion nonsense > /dev/null 2>&1; st=$?
ok '[ $st -eq 2 ]'

# The capture region: a picture, a count; bad --fixed is a usage error; nothing overwritten.
"$ics" capture-region "$data/pentagon-loose.json" --fixed 0,1 --svg "$tmp/cap.svg" --grid 30 > "$tmp/cap.txt"; st=$?
ok '[ $st -eq 0 ] && grep -q "<svg" "$tmp/cap.svg" && grep -q "positions of disc 2 cage the object" "$tmp/cap.txt"'
"$ics" capture-region "$data/pentagon-loose.json" --fixed 0,1 --svg "$tmp/cap.svg" --grid 30 > /dev/null 2>&1; st=$?
ok '[ $st -eq 2 ]'
"$ics" capture-region "$data/pentagon-loose.json" --fixed 1,1 --svg "$tmp/c2.svg" > /dev/null 2>&1; st=$?
ok '[ $st -eq 2 ] && [ ! -e "$tmp/c2.svg" ]'
echo "$((n - fail)) of $n checks passed"
[ $fail -eq 0 ]
