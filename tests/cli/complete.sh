#!/usr/bin/env bash
# The complete criterion from the command line: caged, escape, maxics --criterion, certify --criterion,
# capture-region.
set -u
ics="$1"; data="$2"; here=$(cd "$(dirname "$0")" && pwd)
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

# --tolerance (relative to the diameter, as for `ics maxics`): the grasp with disc 0 pushed 1e-6
# diameters into its edge overlaps the object (exit 2, named); with a tolerance of 1e-5 it touches,
# and the grasp is caged (exit 0; `escape`: exit 1). Out of range: exit 2.
$py - "$data/pentagon-loose.json" "$tmp/pushed.json" <<'PY'
import json, math, sys
s = json.load(open(sys.argv[1])); P = s["polygon"]; r = float(s["disc_radius"])
x0, y0, th = (float(v) for v in s["object_pose"]); c, sn = math.cos(th), math.sin(th)
d = max(math.dist(a, b) for a in P for b in P)
discs = []
for k, (e, t) in enumerate(zip(s["grasp"]["edges"], s["grasp"]["at"])):
    a, b = P[e], P[(e + 1) % len(P)]; t = float(t)
    px, py = a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])
    L = math.dist(a, b); nx, ny = (b[1] - a[1]) / L, -(b[0] - a[0]) / L  # outward (counter-clockwise)
    out = r - (1e-6 * d if k == 0 else -1e-12 * d)
    qx, qy = px + out * nx, py + out * ny
    discs.append([repr(x0 + c * qx - sn * qy), repr(y0 + sn * qx + c * qy)])
s["discs"] = discs; s["contact_edges"] = s["grasp"]["edges"]; del s["grasp"]
json.dump(s, open(sys.argv[2], "w"))
PY
"$ics" caged "$tmp/pushed.json" > /dev/null 2> "$tmp/pushed.err"; st=$?
ok '[ $st -eq 2 ] && grep -qi "overlap" "$tmp/pushed.err"'
"$ics" caged "$tmp/pushed.json" --tolerance 1e-5 > "$tmp/pushed.txt"; st=$?
ok '[ $st -eq 0 ] && grep -q "^caged" "$tmp/pushed.txt"'
"$ics" escape "$tmp/pushed.json" --tolerance 1e-5 > /dev/null; st=$?; ok '[ $st -eq 1 ]'
"$ics" caged "$tmp/pushed.json" --tolerance 0.5 > /dev/null 2> "$tmp/tol.err"; st=$?
ok '[ $st -eq 2 ] && grep -q "^ics: --tolerance: must be a number in \[0, 0.01)" "$tmp/tol.err"'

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
ok '$py -c "import json,sys; e=json.load(open(sys.argv[1])); s=json.load(open(sys.argv[2]))
assert e[\"status\"]==\"found\" and e[\"path\"][0]==[float(x) for x in s[\"object_pose\"]]
json.dump(e[\"path\"], open(sys.argv[3], \"w\"))" "$tmp/e.json" "$tmp/loose.json" "$tmp/e-path.json" &&
    $py "$here/check_path.py" "$tmp/loose.json" "$tmp/e-path.json"'

# MaxICS with both criteria: the complete one is longer here.
out=$("$ics" maxics "$data/pentagon-loose.json" --disc 0 --dir 1,-2 --criterion complete --json)
ok '$py -c "import json,sys; j=json.loads(sys.argv[1]); assert j[\"criterion\"]==\"complete\" and j[\"max_ics\"] >= j[\"ics_max_ics\"]" "$out"'
# --exact: a rigorous bracket; where the two criteria agree (the unit triangle, midpoint
# contacts) it holds the paper's exact MaxICS. A grasp scene has no rational disc centres: exit 2.
out=$("$ics" maxics "$data/paper-triangle.json" --disc 0 --dir 0,-1 --criterion complete --exact --json); st=$?
ex=$("$ics" maxics "$data/paper-triangle.json" --disc 0 --dir 0,-1 --exact --json)
ok '[ $st -eq 0 ] && $py -c "
import json,sys; from fractions import Fraction as F
c=json.loads(sys.argv[1]); e=json.loads(sys.argv[2])
assert c[\"criterion\"]==\"complete\" and c[\"event\"][\"kind\"]==\"opening\"
lo,hi=map(F,c[\"interval\"]); elo,ehi=map(F,e[\"interval\"])
assert max(lo,elo)<=min(hi,ehi) and (hi-lo)/hi<1e-6, (lo,hi,elo,ehi)" "$out" "$ex"'
"$ics" maxics "$data/pentagon-loose.json" --disc 0 --dir 1,-2 --criterion complete --exact > /dev/null 2> "$tmp/err.txt"; st=$?
ok '[ $st -eq 2 ] && grep -q "rational disc centres" "$tmp/err.txt" && [ $(wc -l < "$tmp/err.txt") -eq 1 ]'
# A grasp with r = 0 at pose angle 0 has rational centres: the same bracket far from the origin
# (the unit triangle's midpoint grasp at (1e6, 1e6), disc 1 along (0, 1), where the criteria
# agree: it holds the paper's exact MaxICS of the same scene).
cat > "$tmp/far-grasp.json" <<'JSON'
{"polygon": [[0, 0], [1, 0], ["1/2", "0.8660254037844386"]], "disc_radius": 0, "object_pose": [1000000, 1000000, 0],
 "grasp": {"edges": [0, 1, 2], "at": ["1/2", "1/2", "1/2"]}}
JSON
out=$("$ics" maxics "$tmp/far-grasp.json" --disc 1 --dir 0,1 --criterion complete --exact --json); st=$?
ex=$("$ics" maxics "$tmp/far-grasp.json" --disc 1 --dir 0,1 --exact --json)
ok '[ $st -eq 0 ] && $py -c "
import json,sys; from fractions import Fraction as F
c=json.loads(sys.argv[1]); e=json.loads(sys.argv[2])
lo,hi=map(F,c[\"interval\"]); elo,ehi=map(F,e[\"interval\"])
assert max(lo,elo)<=min(hi,ehi) and (hi-lo)/hi<1e-6, (lo,hi,elo,ehi)" "$out" "$ex"'

# A move closing exactly onto immobilization: the paper's certifier says critical (exit 3), and
# so does the complete criterion (decided by it; the box certificates cannot prove a point hole).
"$ics" certify "$here/cases/plan-critical.json" --criterion complete --json > "$tmp/crit.json"; st=$?
ok '[ $st -eq 3 ] && $py -c "
import json,sys; r=json.load(open(sys.argv[1]))
assert r[\"verdict\"]==\"critical\" and r[\"criterion\"]==\"complete\" and \"paper\" in r[\"note\"]
assert r[\"arithmetic\"].startswith(\"interval filter\") or r[\"arithmetic\"].startswith(\"exact\")" "$tmp/crit.json"'

# --no-paper-first: the complete criterion's own certificates decide every step. The 5-5-6
# triangle (rational edge lengths) with r = 1/10 closing exactly onto its midpoint grasp: critical
# by them too (the triangle's closing value is zero, decided by CORE::Expr), and the note says so;
# 1e-10 past: refuted at the squeeze, its s shown inside the step (not rounded to 1).
"$ics" certify "$here/cases/plan-critical-r10.json" --criterion complete --no-paper-first > "$tmp/own.txt"; st=$?
ok '[ $st -eq 3 ] && grep -q "closes exactly at the step.s end" "$tmp/own.txt" && ! grep -q "paper" "$tmp/own.txt"'
# It starts from that grasp: a point hole at s = 0, then the triangle (exact), no gap left.
ok 'grep -q "a point at s = 0 of the first caged step" "$tmp/own.txt"'
sed 's/"to": \[0, "-0.1"\]/"to": [0, "-0.0999999999"]/' "$here/cases/plan-critical-r10.json" > "$tmp/past.json"
"$ics" certify "$tmp/past.json" --criterion complete --no-paper-first > "$tmp/past.txt"; st=$?
ok '[ $st -eq 1 ] && grep -q "squeeze at s = 0.9999999998" "$tmp/past.txt"'
# The help lists every exit status, undecided (4) too (it did not).
ok '"$ics" certify --help | grep -q "4 undecided"'
# It is a switch of the complete criterion: with the paper's, a usage error (exit 2, one line).
"$ics" certify "$here/cases/plan-critical-r10.json" --no-paper-first > "$tmp/u.txt" 2> "$tmp/u.err"; st=$?
ok '[ $st -eq 2 ] && [ $(wc -l < "$tmp/u.err") -eq 1 ] && grep -q "only with the complete criterion" "$tmp/u.err"'

# ics certify --criterion complete: a move inside the complete MaxICS but past the paper's one
# (the unit triangle, r = 1/10, disc 1 along (0, 1): ICS 0.37564, complete 0.42848).
cat > "$tmp/r10.json" <<'JSON'
{"format": "ics-plan/1", "scene": {"polygon": [[0, 0], [1, 0], [0.5, 0.8660254037844386]], "disc_radius": 0.1,
 "object_pose": [0, 0, 0], "contact_edges": [0, 1, 2],
 "discs": [[0.5, -0.1], [0.83660254037844388, 0.48301270189221932], [0.16339745962155614, 0.48301270189221932]]},
 "steps": [{"disc": 1, "to": [0.83660254037844388, 0.88301270189221932]}]}
JSON
"$ics" certify "$tmp/r10.json" --criterion complete --json > "$tmp/r10-report.json"; st=$?
ok '[ $st -eq 0 ] && grep -q "\"criterion\": \"complete\"" "$tmp/r10-report.json"'
# The plan may name its criterion; --criterion overrides it.
sed 's/"format": "ics-plan\/1",/"format": "ics-plan\/1", "criterion": "complete",/' "$tmp/r10.json" > "$tmp/r10-named.json"
"$ics" certify "$tmp/r10-named.json" > "$tmp/named.txt"; st=$?
ok '[ $st -eq 0 ] && grep -q "certified (complete criterion)" "$tmp/named.txt"'
"$ics" certify "$tmp/r10-named.json" --criterion ics > /dev/null 2>&1; st=$?
ok '[ $st -ne 0 ]'
# Past the complete MaxICS: refuted (exit 1) with a proven escape and its path, which an
# independent sampler checks against the discs where the escape was proven.
cp "$here/cases/plan-r10-past-complete.json" "$tmp/past.json"
"$ics" certify "$tmp/past.json" --criterion complete --json > "$tmp/past-report.json"; st=$?
ok '[ $st -eq 1 ]'
ok '$py -c "import json,sys; rep=json.load(open(sys.argv[1])); plan=json.load(open(sys.argv[2]))
w=rep[\"steps\"][0][\"witness\"]; assert rep[\"verdict\"]==\"refuted\" and w[\"kind\"]==\"escape\", w
s=plan[\"scene\"]; s[\"discs\"][plan[\"steps\"][0][\"disc\"]]=w[\"disc_position\"]
json.dump(s, open(sys.argv[3], \"w\")); json.dump(w[\"path\"], open(sys.argv[4], \"w\"))" \
    "$tmp/past-report.json" "$tmp/past.json" "$tmp/past-scene.json" "$tmp/past-path.json" &&
    $py "$here/check_path.py" "$tmp/past-scene.json" "$tmp/past-path.json" --from-second'
# 1e-20 past the unit triangle's exact MaxICS (where the two criteria agree: a pair parts across
# the triangle's width): the escape is proven exactly (exit 1, decided exactly); 1e-20 short of it
# certified.
"$ics" maxics "$data/paper-triangle.json" --disc 0 --dir 0,-1 --exact --digits 40 --json > "$tmp/mx.json"
for off in 1e-20 -1e-20; do
  $py -c "import json,sys; from decimal import Decimal as D, getcontext; getcontext().prec = 60
hi = D(json.load(open(sys.argv[1]))[\"interval\"][1]); s = json.load(open(sys.argv[2]))
json.dump({\"format\": \"ics-plan/1\", \"criterion\": \"complete\", \"scene\": s,
           \"steps\": [{\"disc\": 0, \"to\": [\"1/2\", str(-(hi + D(sys.argv[4])))]}]}, open(sys.argv[3], \"w\"))" \
      "$tmp/mx.json" "$data/paper-triangle.json" "$tmp/w$off.json" "$off"
done
"$ics" certify "$tmp/w1e-20.json" --json > "$tmp/w-past.json"; st=$?
ok '[ $st -eq 1 ] && $py -c "import json,sys; r=json.load(open(sys.argv[1])); s=r[\"steps\"][0]
assert r[\"verdict\"]==\"refuted\" and s[\"witness\"][\"kind\"]==\"escape\" and s[\"decided_by\"]==\"exact\", s
assert s[\"witness\"][\"pair\"]==[0, 1] or sorted(s[\"witness\"][\"pair\"])==[0, 2], s" "$tmp/w-past.json"'
"$ics" certify "$tmp/w-1e-20.json" > /dev/null; st=$?
ok '[ $st -eq 0 ]'
# A closing move of a loose pentagon ending 2e-5 of the step past where its hole vanishes: until
# 2026-12-20 `undecided` (the squeeze too shallow for the boxes there); the hole is the triangle of
# three edge contacts, whose end is a root of a quadratic: refuted, witness `squeeze`, exact.
"$ics" certify "$here/cases/plan-complete-squeeze-located.json" --json > "$tmp/sq.json"; st=$?
ok '[ $st -eq 1 ] && $py -c "import json,sys; r=json.load(open(sys.argv[1])); s=r[\"steps\"][0]
assert r[\"verdict\"]==\"refuted\" and r[\"start\"]==\"certified\", r[\"verdict\"]
assert s[\"witness\"][\"kind\"]==\"squeeze\" and \"a root of a quadratic\" in s[\"witness\"][\"note\"], s" "$tmp/sq.json"'
# A plan the certificates cannot decide: a nonagon whose step 7 crushes a part of the hole split
# off from the one the proof follows (the floating-point walk of every part sees it): `undecided`,
# exit 4, never `refuted` (nothing is proven) nor `certified`. A batch with it and a refuted plan:
# the worst, 1.
und="$here/../certify/cases/nonagon-complete-plan-squeezes-split-part.json"
"$ics" certify "$und" --json > "$tmp/und.json"; st=$?
ok '[ $st -eq 4 ] && $py -c "import json,sys; r=json.load(open(sys.argv[1])); s=r[\"steps\"]
assert r[\"verdict\"]==\"undecided\" and r[\"first_failure\"]==7 and r[\"start\"]==\"certified\", r[\"verdict\"]
assert [x[\"verdict\"] for x in s[7:]]==[\"undecided\"] * 19 and s[7][\"witness\"][\"kind\"]==\"unproven\"" "$tmp/und.json"'
"$ics" certify "$und" "$tmp/past.json" --criterion complete > "$tmp/und-batch.jsonl"; st=$?
ok '[ $st -eq 1 ] && $py -c "import json,sys; r=[json.loads(l) for l in open(sys.argv[1])]
assert [(x[\"verdict\"], x[\"exit_status\"]) for x in r]==[(\"undecided\", 4), (\"refuted\", 1)], r" "$tmp/und-batch.jsonl"'
# A move ending exactly where a pair touches across the object's width (|q0 - q1| = 11/5 = 2 + 2r
# exactly, the width across edge 0 being 2): critical (exit 3), decided exactly.
"$ics" certify "$here/../certify/cases/pentagon-complete-plan-pair-touches-across-width.json" --json > "$tmp/touch.json"; st=$?
ok '[ $st -eq 3 ] && $py -c "import json,sys; r=json.load(open(sys.argv[1]))
assert r[\"verdict\"]==\"critical\" and r[\"steps\"][0][\"decided_by\"]==\"exact\", r" "$tmp/touch.json"'
# maxics --exact of a width event: 30 digits (a root of a quadratic isolated exactly).
$py -c "import json,sys; json.dump(json.load(open(sys.argv[1]))[\"scene\"], open(sys.argv[2], \"w\"))" \
    "$here/../certify/cases/pentagon-complete-plan-pair-touches-across-width.json" "$tmp/wscene.json"
"$ics" maxics "$tmp/wscene.json" --disc 0 --dir 1,-2 --criterion complete --exact --json > "$tmp/wmx.json"; st=$?
ok '[ $st -eq 0 ] && $py -c "import json,sys; from fractions import Fraction as F
r=json.load(open(sys.argv[1])); lo,hi=map(F,r[\"interval\"])
assert r[\"event\"][\"pair\"]==[0, 1] and abs(r[\"event\"][\"width\"]-2.2)<1e-12 and (hi-lo)/hi < F(1, 10**28), r" "$tmp/wmx.json"'
# Options the complete criterion does not take: exit 2.
# --exact-only: every box in MPFI (no Interval_nt filter first): the same verdict.
"$ics" certify "$tmp/r10.json" --criterion complete --exact-only --json > "$tmp/r10-mpfi.json"; st=$?
ok '[ $st -eq 0 ] && grep -q "\"decided_by\": \"exact\"" "$tmp/r10-mpfi.json"'
# --fp with the complete criterion: the kernel's walk, the reachable orientations carried from step
# to step; it agrees with the exact verdicts on both sides of the complete MaxICS.
"$ics" certify "$tmp/r10.json" --criterion complete --fp > "$tmp/r10-fp.txt"; st=$?
ok '[ $st -eq 0 ] && grep -q "floating point disagrees with exact on 0 step" "$tmp/r10-fp.txt"'
"$ics" certify "$tmp/past.json" --criterion complete --fp > "$tmp/past-fp.txt"; st=$?
ok '[ $st -eq 1 ] && grep -q "floating point: refuted" "$tmp/past-fp.txt" && grep -q "disagrees with exact on 0 step" "$tmp/past-fp.txt"'
"$ics" certify "$tmp/r10.json" --criterion strict > /dev/null 2>&1; st=$?; ok '[ $st -eq 2 ]'
"$ics" maxics "$data/pentagon-loose.json" --disc 0 --dir 1,-2 --criterion nonsense > /dev/null 2>&1; st=$?
ok '[ $st -eq 2 ]'

# ics plan --criterion complete: every move checked with the complete criterion (ICS first); the
# plan names its criterion, and the exact certifier (which reads the plan only) certifies it. A
# pentagon turned by 58 degrees about its centroid (a goal without translation: no survey).
cat > "$tmp/pent.json" <<'JSON'
{"polygon": [[0, 0], [2, 0], [2.5, 1.2], [1, 2], [-0.5, 1.1]], "disc_radius": "0.1", "object_pose": [0, 0, 0],
 "grasp": {"edges": [0, 2, 3], "at": ["0.521762", "0.5", "0.485913"]}}
JSON
goal=$($py -c "
import math
P=[(0,0),(2,0),(2.5,1.2),(1,2),(-0.5,1.1)]
A=cx=cy=0
for i in range(5):
    (x0,y0),(x1,y1)=P[i],P[(i+1)%5]; c=x0*y1-x1*y0; A+=c; cx+=(x0+x1)*c; cy+=(y0+y1)*c
A/=2; cx/=6*A; cy/=6*A; t=math.radians(58)
print('%.17g,%.17g,%.17g' % (cx-(math.cos(t)*cx-math.sin(t)*cy), cy-(math.sin(t)*cx+math.cos(t)*cy), t))")
"$ics" plan "$tmp/pent.json" --goal="$goal" --criterion complete -o "$tmp/pent-plan.json" --json > "$tmp/pent-sum.json"; st=$?
ok '[ $st -eq 0 ] && $py -c "import json,sys; j=json.load(open(sys.argv[1])); p=json.load(open(sys.argv[2]))
assert j[\"criterion\"]==\"complete\" and j[\"exact_verdict\"]==\"certified\" and p[\"criterion\"]==\"complete\", (j, p.get(\"criterion\"))" "$tmp/pent-sum.json" "$tmp/pent-plan.json"'
"$ics" certify "$tmp/pent-plan.json" --fp > "$tmp/pent-cert.txt"; st=$?
ok '[ $st -eq 0 ] && grep -q "certified (complete criterion)" "$tmp/pent-cert.txt" && grep -q "disagrees with exact on 0 step" "$tmp/pent-cert.txt"'
"$ics" plan "$tmp/pent.json" --goal="$goal" --criterion complete --method paper -o "$tmp/x.json" > /dev/null 2> "$tmp/err.txt"; st=$?
ok '[ $st -eq 2 ] && grep -q "criterion" "$tmp/err.txt" && [ ! -e "$tmp/x.json" ]'
"$ics" plan "$tmp/pent.json" --goal="$goal" --criterion strict -o "$tmp/x.json" > /dev/null 2>&1; st=$?
ok '[ $st -eq 2 ] && [ ! -e "$tmp/x.json" ]'

# ics demo --complete: a third column, the direct method with the complete criterion, its plan
# written beside the others and certified with the criterion it names.
"$ics" demo --complete --out "$tmp/demo" --json > "$tmp/demo.json"; st=$?
ok '[ $st -eq 0 ] && [ -s "$tmp/demo/plan-direct-complete.json" ] && $py -c "import json,sys
j=json.load(open(sys.argv[1])); c=j[\"methods\"][\"direct-complete\"]
assert c[\"criterion\"]==\"complete\" and c[\"exact_verdict\"]==\"certified\" and c[\"fp_verdict\"]==\"certified\", c
assert j[\"methods\"][\"direct\"][\"criterion\"]==\"ics\"" "$tmp/demo.json"'
"$ics" certify "$tmp/demo/plan-direct-complete.json" > "$tmp/demo-cert.txt"; st=$?
ok '[ $st -eq 0 ] && grep -q "certified (complete criterion)" "$tmp/demo-cert.txt"'

# The capture region: a picture, a count; bad --fixed is a usage error; nothing overwritten.
"$ics" capture-region "$data/pentagon-loose.json" --fixed 0,1 --svg "$tmp/cap.svg" --grid 30 > "$tmp/cap.txt"; st=$?
ok '[ $st -eq 0 ] && grep -q "<svg" "$tmp/cap.svg" && grep -q "positions of disc 2 cage the object" "$tmp/cap.txt"'
"$ics" capture-region "$data/pentagon-loose.json" --fixed 0,1 --svg "$tmp/cap.svg" --grid 30 > /dev/null 2>&1; st=$?
ok '[ $st -eq 2 ]'
"$ics" capture-region "$data/pentagon-loose.json" --fixed 1,1 --svg "$tmp/c2.svg" > /dev/null 2>&1; st=$?
ok '[ $st -eq 2 ] && [ ! -e "$tmp/c2.svg" ]'
echo "$((n - fail)) of $n checks passed"
[ $fail -eq 0 ]
