#!/usr/bin/env bash
# `ics view` in a real browser (headless Chromium): the page loads without script errors, opens
# the step of its URL, shows the plan's recorded pose there and the exact verdict; screenshots of
# the first and last steps differ; the page is self-contained; the rules for outputs hold.
set -u
ics="$1"; data="$2"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0; n=0
ok() { n=$((n + 1)); if ! eval "$1"; then echo "FAIL: $1"; fail=$((fail + 1)); fi; }
command -v chromium > /dev/null || { echo "FAIL: chromium is not installed (scripts/install-deps.sh test installs it)"; exit 1; }
browser() { timeout 120 chromium --headless --no-sandbox --disable-gpu --user-data-dir="$tmp/profile" "$@" 2> /dev/null; }
dom() { browser --dump-dom "file://$1"; }
state() { grep -o '<div id="state"[^>]*>' <<< "$1"; }

"$ics" plan "$data/paper-triangle-grasp-r0.05.json" --goal 1.5,0.5,1 -o "$tmp/p.json" > /dev/null
ok '"$ics" view "$tmp/p.json" -o "$tmp/v.html" > /dev/null'
ok '! grep -Eqi "(src|href)=\"?(https?:)?//|<script src|<link " "$tmp/v.html"'
steps=$(python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["steps"]))' "$tmp/p.json")
# The pose the plan records after k steps (the scene's before any is recorded).
pose_after() {
  python3 - "$tmp/p.json" "$1" <<'PY'
import json, sys
plan = json.load(open(sys.argv[1])); k = int(sys.argv[2])
pose = plan["scene"]["object_pose"]
for st in plan["steps"][:k]:
    pose = st.get("object_pose", pose)
print(",".join(repr(float(eval(str(v).replace("/", "/1.0/")) if isinstance(v, str) else v)) for v in pose))
PY
}
same_pose() {  # $1: data-pose from the page, $2: the plan's, equal to 1e-12
  python3 -c 'import sys; a=[float(x) for x in sys.argv[1].split(",")]; b=[float(x) for x in sys.argv[2].split(",")]; sys.exit(0 if all(abs(x-y) <= 1e-12*(1+abs(y)) for x,y in zip(a,b)) else 1)' "$1" "$2"
}
for k in 0 $((steps / 2)) "$steps"; do
  s=$(state "$(dom "$tmp/v.html#step=$k")")
  ok '[[ "$s" == *"data-step=\"$k\""* ]]'
  ok '[[ "$s" == *"data-steps=\"$steps\""* ]]'
  ok '[[ "$s" == *"data-errors=\"0\""* ]]'
  ok '[[ "$s" == *"data-verdict=\"certified\""* ]]'
  page_pose=$(sed -E 's/.*data-pose="([^"]*)".*/\1/' <<< "$s")
  ok 'same_pose "$page_pose" "$(pose_after $k)"'
done
# The cage slice is drawn from where the discs cage the object: at every step of a plan from a
# grasp, and in a plan from home positions only once its approach moves end (before, the three
# lines' triangle was drawn as if it were a cage).
ok '[[ "$(state "$(dom "$tmp/v.html#step=0")")" == *"data-slice=\"shown\""* ]]'
# The paper's demo scene: the unit triangle, the discs 1.5 out along its midpoints' normals.
cat > "$tmp/home-scene.json" <<'JSON'
{"polygon": [[0, 0], [1, 0], ["1/2", "0.8660254037844386"]], "disc_radius": "0.05", "object_pose": [0, 0, 0],
 "discs": [["0.5", "-1.5"], ["2.049038105676658", "1.183012701892219"], ["-1.049038105676658", "1.183012701892219"]],
 "contact_edges": [0, 1, 2]}
JSON
"$ics" plan "$tmp/home-scene.json" --goal 1.5,0.5,1 -o "$tmp/home.json" > /dev/null
ok '"$ics" view "$tmp/home.json" -o "$tmp/home.html" > /dev/null'
approach=$(python3 -c 'import json,sys; s=json.load(open(sys.argv[1]))["steps"]; print(next(i for i, x in enumerate(s) if not x.get("approach")))' "$tmp/home.json")
ok '[ "$approach" -gt 0 ]'
ok '[[ "$(state "$(dom "$tmp/home.html#step=0")")" == *"data-slice=\"before the cage\""* ]]'
ok '[[ "$(state "$(dom "$tmp/home.html#step=$((approach - 1))")")" == *"data-slice=\"before the cage\""* ]]'
ok '[[ "$(state "$(dom "$tmp/home.html#step=$approach")")" == *"data-slice=\"shown\""* ]]'
# Screenshots: the first and the last step look different; both are real PNGs.
(cd "$tmp" && browser --window-size=1280,800 --screenshot="$tmp/first.png" "file://$tmp/v.html#step=0" > /dev/null)
(cd "$tmp" && browser --window-size=1280,800 --screenshot="$tmp/last.png" "file://$tmp/v.html#step=$steps" > /dev/null)
ok '[ "$(head -c 8 "$tmp/first.png" | od -An -c | tr -d " ")" = "211PNG\r\n032\n" ]'
ok '! cmp -s "$tmp/first.png" "$tmp/last.png"'
# A long plan (hundreds of moves) loads and opens at its last step.
"$ics" plan "$data/paper-triangle-grasp-r0.05.json" --goal 60,0,10 -o "$tmp/long.json" > /dev/null
ok '"$ics" view "$tmp/long.json" -o "$tmp/long.html" > /dev/null'
long=$(python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["steps"]))' "$tmp/long.json")
s=$(state "$(dom "$tmp/long.html#step=$long")")
ok '[[ "$s" == *"data-step=\"$long\""* && "$s" == *"data-errors=\"0\""* ]]'
# A complete-criterion plan: the label says which criterion decided (a move onto the width: critical).
ok '"$ics" view "$data/../tests/certify/cases/pentagon-complete-plan-pair-touches-across-width.json" -o "$tmp/vc.html" > /dev/null &&
    grep -q "\"verdict_source\":\"ics certify --criterion complete (boxes" "$tmp/vc.html" && grep -q "\"verdict\":\"critical\"" "$tmp/vc.html"'
# Verdicts from a report, none, a report of another plan; outputs are never replaced unasked.
"$ics" certify "$tmp/p.json" --json > "$tmp/r.json"
ok '"$ics" view "$tmp/p.json" --report "$tmp/r.json" -o "$tmp/vr.html" > /dev/null'
ok '[[ "$(state "$(dom "$tmp/vr.html")")" == *"data-verdict=\"certified\""* ]]'
ok '"$ics" view "$tmp/p.json" --no-certify -o "$tmp/vn.html" > /dev/null'
ok '[[ "$(state "$(dom "$tmp/vn.html")")" == *"data-verdict=\"not certified\""* ]]'
"$ics" certify "$tmp/long.json" --json > "$tmp/rl.json"
"$ics" view "$tmp/p.json" --report "$tmp/rl.json" -o "$tmp/bad.html" > /dev/null 2> "$tmp/err"; st=$?
ok '[ $st -eq 2 ] && grep -q "another plan" "$tmp/err" && [ ! -e "$tmp/bad.html" ]'
echo keep > "$tmp/keep.html"
"$ics" view "$tmp/p.json" -o "$tmp/keep.html" > /dev/null 2>&1; st=$?
ok '[ $st -eq 2 ] && grep -q keep "$tmp/keep.html"'
ok '"$ics" view "$tmp/p.json" > /dev/null && [ -s "$tmp/p.html" ]'
# A polygon written 5e5 from its frame's origin: the area centroid the page draws (and labels the
# discs from) is the polygon's, computed here in exact rationals. About the origin the page's
# sum lost the area to cancellation and put the centroid off the picture.
"$ics" plan "$data/../tests/cli/cases/far-frame-grasp-hexagon.json" --goal 0.001,0.0005,0 -o "$tmp/far-plan.json" > /dev/null
ok '"$ics" view "$tmp/far-plan.json" -o "$tmp/far.html" > /dev/null'
fc=$(sed -E 's/.*data-centroid="([^"]*)".*/\1/' <<< "$(state "$(dom "$tmp/far.html#step=0")")")
ok 'python3 - "$data/../tests/cli/cases/far-frame-grasp-hexagon.json" "$fc" <<'"'"'PY'"'"'
import json, sys
from fractions import Fraction as F
P = [(F(x), F(y)) for x, y in json.load(open(sys.argv[1]))["polygon"]]
a = cx = cy = F(0)
for (x0, y0), (x1, y1) in zip(P, P[1:] + P[:1]):
    w = x0 * y1 - x1 * y0
    a += w; cx += (x0 + x1) * w; cy += (y0 + y1) * w
want = (cx / (3 * a), cy / (3 * a))
got = [float(v) for v in sys.argv[2].split(",")]
sys.exit(0 if all(abs(g - float(w)) <= 1e-9 for g, w in zip(got, want)) else 1)
PY'
echo "viewer: $((n - fail)) passed, $fail failed"
[ "$fail" -eq 0 ]
