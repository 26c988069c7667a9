#!/usr/bin/env bash
# The complete criterion decides the scene as written wherever it sits: `ics caged`, `escape` and
# `capture-region` work in the scene's frame (as `maxics` and `plan` do) and report in its units.
set -u
ics="$1"; cases="$2"; here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0; n=0
ok() { n=$((n + 1)); if ! eval "$1"; then echo "FAIL: $1"; fail=$((fail + 1)); fi; }
py=/usr/bin/python3

# The oracle of each check: the same scene moved exactly (rational arithmetic in Python) to the
# origin and to scale 1: writing it 1e6 away at scale 1e-3 must change no verdict.
exact_copy() {  # exact_copy IN OUT OFFSET FACTOR: every coordinate c -> (c - OFFSET) * FACTOR
  $py - "$@" <<'PY'
import json, sys
from decimal import Decimal, getcontext
from fractions import Fraction as F
getcontext().prec = 80
src, dst, off, k = sys.argv[1], sys.argv[2], F(sys.argv[3]), F(sys.argv[4])
def text(q):
    d = Decimal(q.numerator) / Decimal(q.denominator)
    assert F(d) == q
    return str(d)
s = json.load(open(src))
m = lambda v: text((F(v) - off) * k)
s["polygon"] = [[m(x), m(y)] for x, y in s["polygon"]]
s["discs"] = [[m(x), m(y)] for x, y in s["discs"]]
s["disc_radius"] = text(F(s["disc_radius"]) * k)
json.dump(s, open(dst, "w"))
PY
}

# Regression: in world doubles `ics caged` called this scene caged (its tolerance, 16 ulps of 1e6,
# is 3.6e-6 of the object's 1e-3), while `ics maxics --criterion complete` (in the frame) said the
# start escapes. The scene as written escapes: its copy at the origin does, through a pair at
# theta = -0.2349 (its discs sit 5e-8 of the object from an immobilizing grasp whose lower wall is
# that thin).
f="$cases/far-small-escapes.json"
exact_copy "$f" "$tmp/near.json" 1000000 1000
"$ics" caged "$f" --json > "$tmp/far.out"; st_far=$?
"$ics" caged "$tmp/near.json" --json > "$tmp/near.out"; st_near=$?
ok '[ $st_far -eq 1 ] && [ $st_near -eq 1 ]'
ok '$py -c "import json,sys; a,b=(json.load(open(p)) for p in sys.argv[1:3])
assert a[\"lower\"][\"kind\"]==b[\"lower\"][\"kind\"]==\"opening\" and abs(a[\"lower\"][\"theta\"]-b[\"lower\"][\"theta\"])<1e-6, (a,b)
assert a[\"lower\"][\"pair\"]==b[\"lower\"][\"pair\"]" "$tmp/far.out" "$tmp/near.out"'
"$ics" maxics "$f" --disc 1 --dir 1,0 --criterion complete > /dev/null 2> "$tmp/m.err"; st=$?
ok '[ $st -eq 2 ] && grep -q "not caged at the start" "$tmp/m.err"'

# An overlap is named in the scene's units: its depth against an exact computation (rationals,
# square roots to 40 digits) of the disc's distance to the polygon. The frame's units (a power of
# two near the 1e-3 diameter) made `maxics` report 512 times the depth.
f="$cases/far-small-overlap.json"
"$ics" caged "$f" 2> "$tmp/o1.err"; st1=$?
"$ics" maxics "$f" --disc 0 --dir 1,0 2> "$tmp/o2.err"; st2=$?
# `ics plan` named it in the frame's units too (1024 times the depth at this scale).
"$ics" plan "$f" --goal 0,0,0 -o "$tmp/o3.json" 2> "$tmp/o3.err"; st3=$?
ok '[ $st1 -eq 2 ] && [ $st2 -eq 2 ] && [ $st3 -eq 2 ] && [ ! -e "$tmp/o3.json" ]'
ok '$py - "$f" "$tmp/o1.err" "$tmp/o2.err" "$tmp/o3.err" <<'"'"'PY'"'"'
import json, re, sys
from decimal import Decimal, getcontext
from fractions import Fraction as F
getcontext().prec = 40
s = json.load(open(sys.argv[1]))
P = [(F(x), F(y)) for x, y in s["polygon"]]
r = F(s["disc_radius"])
def depth(q):  # r - signed distance (inside: the disc centre overlaps by r + its distance to the boundary)
    best, inside = None, True
    for i in range(len(P)):
        a, b = P[i], P[(i + 1) % len(P)]
        ex, ey = b[0] - a[0], b[1] - a[1]
        if ex * (q[1] - a[1]) - ey * (q[0] - a[0]) < 0: inside = False
        t = max(F(0), min(F(1), ((q[0] - a[0]) * ex + (q[1] - a[1]) * ey) / (ex * ex + ey * ey)))
        dx, dy = a[0] + t * ex - q[0], a[1] + t * ey - q[1]
        d2 = dx * dx + dy * dy
        best = d2 if best is None else min(best, d2)
    d = Decimal(best.numerator).sqrt() / Decimal(best.denominator).sqrt()
    return Decimal(r.numerator) / r.denominator + (d if inside else -d)
want = max(depth((F(x), F(y))) for x, y in s["discs"])
for path in sys.argv[2:]:
    got = Decimal(re.search(r"by ([0-9.e+-]+)", open(path).read()).group(1))
    assert abs(got / want - 1) < Decimal("1e-4"), (path, got, want)
PY'

# An escape path when the object's own frame is far from it (the polygon written 5e5 from its
# frame's origin at scale 7): the path is found in the frame of the polygon's centre, and the
# file's poses (linear in the object's frame) follow it in pieces; the independent sampled check
# passes, the path leaves three diameters, and the copy at the origin escapes the same way.
f="$cases/far-frame-opening.json"
"$ics" escape "$f" --json > "$tmp/e.json"; st=$?
ok '[ $st -eq 0 ]'
ok '$py -c "import json,sys; e=json.load(open(sys.argv[1])); s=json.load(open(sys.argv[2]))
assert e[\"status\"]==\"found\" and e[\"path\"][0]==[float(x) for x in s[\"object_pose\"]] and e[\"clearance\"] > 0
assert e[\"cage\"][\"lower\"][\"kind\"]==\"opening\" or e[\"cage\"][\"upper\"][\"kind\"]==\"opening\"
json.dump(e[\"path\"], open(sys.argv[3], \"w\"))" "$tmp/e.json" "$f" "$tmp/e-path.json" &&
    $py "$here/check_path.py" "$f" "$tmp/e-path.json" --samples 50'

# The certifier's escape witness, wherever the plan sits: a move of disc 1 past the unit
# triangle's complete MaxICS (r = 1/10), moved exactly 1e6 away with the polygon written there
# (its object frame 1.4e6 diameters from it). Its path was searched in the user's doubles, where
# it crawled: 1779 poses at scale 1, and at scale 1e-3 `ics certify` ran for over ten minutes.
# Now it is found near the object and written as poses of the plan's frame: at scale 1 a path the
# independent sampler passes; at scale 1e-3 (1.4e9 diameters) none can be written within 20000
# pieces a turn, and the witness says so at once.
cp "$cases/plan-r10-past-complete.json" "$tmp/past.json"
far_plan() {  # far_plan IN OUT FACTOR: every coordinate c -> c * FACTOR + 1e6, exactly
  $py - "$@" <<'PY'
import json, sys
from decimal import Decimal, getcontext
from fractions import Fraction as F
getcontext().prec = 80
def text(q):
    d = Decimal(q.numerator) / Decimal(q.denominator)
    assert F(d) == q
    return str(d)
p, k = json.load(open(sys.argv[1])), F(sys.argv[3])
s, m = p["scene"], lambda v: text(F(v) * k + 10**6)
s["polygon"] = [[m(x), m(y)] for x, y in s["polygon"]]
s["discs"] = [[m(x), m(y)] for x, y in s["discs"]]
s["disc_radius"] = text(F(s["disc_radius"]) * k)
for st in p["steps"]:
    st["to"] = [m(v) for v in st["to"]]
json.dump(p, open(sys.argv[2], "w"))
PY
}
witness_check() {  # witness_check REPORT PLAN: refuted by a proven escape; its scene and path written
  $py - "$@" <<'PY'
import json, sys
rep, plan = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
w = rep["steps"][0]["witness"]
assert rep["verdict"] == "refuted" and w["kind"] == "escape", w
s = plan["scene"]
s["discs"][plan["steps"][0]["disc"]] = w["disc_position"]
json.dump(s, open(sys.argv[2] + ".scene", "w"))
json.dump(w.get("path", []), open(sys.argv[2] + ".path", "w"))
print(len(w.get("path", [])), w["note"])
PY
}
for k in 1 0.001; do
  far_plan "$tmp/past.json" "$tmp/past-$k.json" $k
  "$ics" certify "$tmp/past-$k.json" --criterion complete --json > "$tmp/past-$k.out"; st=$?
  ok '[ $st -eq 1 ]'
  witness_check "$tmp/past-$k.out" "$tmp/past-$k.json" > "$tmp/past-$k.w"
  ok '[ -s "$tmp/past-$k.w" ]'
done
ok '[ "$(cut -d" " -f1 "$tmp/past-1.w")" -gt 1 ] &&
    $py "$here/check_path.py" "$tmp/past-1.json.scene" "$tmp/past-1.json.path" --from-second --samples 50'
ok '[ "$(cut -d" " -f1 "$tmp/past-0.001.w")" -eq 0 ] && grep -q "no escape path is written: .*1.41e+09 of its diameters" "$tmp/past-0.001.w"'

# The capture region is the same set of cells wherever the scene sits: pentagon-loose (a grasp
# scene) with its pose moved exactly by 1e6.
$py - "$cases/../../../data/pentagon-loose.json" "$tmp/pent.json" "$tmp/pent-far.json" <<'PY'
import json, sys
from fractions import Fraction as F
s = json.load(open(sys.argv[1]))
json.dump(s, open(sys.argv[2], "w"))
s["object_pose"] = [str(F(s["object_pose"][0]) + 10**6), str(F(s["object_pose"][1]) + 10**6), s["object_pose"][2]]
s["object_pose"] = [str(float(F(v))) if "/" not in v else v for v in s["object_pose"]]
json.dump(s, open(sys.argv[3], "w"))
PY
"$ics" capture-region "$tmp/pent.json" --fixed 0,1 --grid 24 --svg "$tmp/a.svg" --json > "$tmp/a.json"; st1=$?
"$ics" capture-region "$tmp/pent-far.json" --fixed 0,1 --grid 24 --svg "$tmp/b.svg" --json > "$tmp/b.json"; st2=$?
ok '[ $st1 -eq 0 ] && [ $st2 -eq 0 ]'
ok '$py -c "import json,sys; a,b=(json.load(open(p)) for p in sys.argv[1:3])
assert a[\"caged_cells\"] > 0 and a[\"caged_cells\"]==b[\"caged_cells\"], (a, b)
assert abs(b[\"origin\"][0]-a[\"origin\"][0]-1e6) < 1e-6 and abs(b[\"cell\"]-a[\"cell\"]) < 1e-9" "$tmp/a.json" "$tmp/b.json"'
echo "$((n - fail)) of $n checks passed"
[ $fail -eq 0 ]
