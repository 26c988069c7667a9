#!/usr/bin/env bash
# Every figure the tool draws renders (rsvg-convert to PNG), has 4 to 8 ticks per axis, and no
# two of its texts overlap (the SVG writer records each text's box as data-box); scenes at
# 1e-6 scale and 1e6 away included.
set -u
ics="$1"; data="$2"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
pre=0  # failures of the commands before the pictures are checked (echoed only, until 2026-12-21)
bad() { echo "FAIL: $*"; pre=$((pre + 1)); }
command -v rsvg-convert > /dev/null || { echo "FAIL: rsvg-convert is not installed (scripts/install-deps.sh test installs it)"; exit 1; }
"$ics" demo --out "$tmp/demo" > /dev/null || { echo "FAIL: ics demo"; exit 1; }
python3 - "$data/paper-triangle.json" "$tmp" <<'PY'
import json, sys
from fractions import Fraction
s = json.load(open(sys.argv[1]))
num = lambda v: float(Fraction(v)) if isinstance(v, str) else float(v)
def scaled(k, off):
    t = json.loads(json.dumps(s))
    t["polygon"] = [[num(x) * k for x in v] for v in s["polygon"]]
    t["discs"] = [[num(x) * k + off for x in v] for v in s["discs"]]
    t["disc_radius"] = num(s["disc_radius"]) * k
    t["object_pose"] = [num(s["object_pose"][0]) * k + off, num(s["object_pose"][1]) * k + off, num(s["object_pose"][2])]
    return t
json.dump(scaled(1e-6, 0), open(sys.argv[2] + "/tiny.json", "w"))
json.dump(scaled(1, 1e6), open(sys.argv[2] + "/far.json", "w"))
PY
for sc in tiny far; do
  "$ics" curves "$tmp/$sc.json" --disc 0 --dir 0,-1 --svg "$tmp/curves-$sc.svg" > /dev/null || bad "curves $sc"
  "$ics" show "$tmp/$sc.json" --svg "$tmp/show-$sc.svg" > /dev/null || bad "show $sc"
done
# A grasp with r > 0 written 5e5 from the origin: `ics curves` and `ics show` refused it ("disc 0 overlaps the
# object by 1.49e-11": its MaxICS was taken in the scene's doubles), which `ics maxics` accepts
# (taken in the object's frame). The same MaxICS now.
far_grasp="$data/../tests/cli/cases/far-frame-grasp-hexagon.json"
c_max=$("$ics" curves "$far_grasp" --disc 0 --dir 0,-1 --svg "$tmp/curves-far-grasp.svg" | sed -E 's/.*MaxICS = ([^)]*)\).*/\1/')
m_max=$("$ics" maxics "$far_grasp" --disc 0 --dir 0,-1 | sed -nE 's/^MaxICS = ([^ ]*).*/\1/p')
[ -n "$c_max" ] && [ "$c_max" = "$m_max" ] || bad "curves of a far grasp: '$c_max' against maxics '$m_max'"
"$ics" show "$far_grasp" --svg "$tmp/show-far-grasp.svg" > /dev/null || bad "show far grasp"  # refused as curves was
"$ics" bench --quick --out "$tmp/bench" > /dev/null || bad "bench"
# The complete criterion's pictures: an escape path, capture regions (one 1e6 away).
"$ics" escape "$data/pentagon-past-complete-maxics.json" --svg "$tmp/escape.svg" > /dev/null || bad "escape"
# Two discs level with each other (the unit triangle, disc 0 pulled away): their labels, both once
# written to the right of the disc, overlapped.
cat > "$tmp/level.json" <<'JSON'
{"polygon": [[0, 0], [1, 0], ["1/2", "0.8660254037844386"]], "disc_radius": "1/20", "object_pose": [0, 0, 0],
 "contact_edges": [0, 1, 2], "discs": [["1/2", "-1/2"], ["0.80196152422706632", "0.46301270189221932"],
 ["0.19803847577293368", "0.46301270189221932"]]}
JSON
"$ics" escape "$tmp/level.json" --svg "$tmp/escape-level.svg" > /dev/null || bad "escape level"
"$ics" show "$tmp/level.json" --svg "$tmp/show-level.svg" > /dev/null || bad "show level"
"$ics" capture-region "$data/pentagon-loose.json" --fixed 0,1 --svg "$tmp/capture.svg" --grid 40 > /dev/null || bad "capture"
"$ics" capture-region "$tmp/far.json" --fixed 0,1 --svg "$tmp/capture-far.svg" --grid 30 > /dev/null || bad "capture far"
fail=0; n=0
for f in "$tmp"/demo/*.svg "$tmp"/*.svg "$tmp"/bench/*.svg; do
  n=$((n + 1))
  if ! rsvg-convert "$f" -o "${f%.svg}.png" 2> "$tmp/err" || [ ! -s "${f%.svg}.png" ]; then
    echo "FAIL: $(basename "$f") does not render: $(cat "$tmp/err")"; fail=$((fail + 1)); continue
  fi
  if ! python3 - "$f" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
bad = 0
for m in re.finditer(r'data-ticks="(\d+),(\d+)"', text):
    for axis, k in zip("xy", map(int, m.groups())):
        if not 4 <= k <= 8:
            print(f"FAIL: {sys.argv[1]}: {k} ticks on the {axis} axis"); bad += 1
size = re.search(r'<svg[^>]*width="([0-9.]+)"[^>]*height="([0-9.]+)"', text)
W, H = (float(size.group(1)), float(size.group(2))) if size else (1e9, 1e9)
boxes = []
for m in re.finditer(r'<text[^>]*data-box="([^"]+)"[^>]*>([^<]*)<', text):
    boxes.append((list(map(float, m.group(1).split(","))), m.group(2)))
for b, t in boxes:
    if b[0] < -1 or b[2] > W + 1 or b[1] < -1 or b[3] > H + 1:
        print(f"FAIL: {sys.argv[1].split('/')[-1]}: '{t}' leaves the picture"); bad += 1
for i in range(len(boxes)):
    for j in range(i + 1, len(boxes)):
        (a, ta), (b, tb) = boxes[i], boxes[j]
        if a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]:
            print(f"FAIL: {sys.argv[1].split('/')[-1]}: '{ta}' overlaps '{tb}'"); bad += 1
sys.exit(1 if bad else 0)
PY
  then fail=$((fail + 1)); fi
done
echo "figures: $((n - fail)) of $n passed, $pre command(s) failed"
[ "$fail" -eq 0 ] && [ "$pre" -eq 0 ] && [ "$n" -ge 10 ]
