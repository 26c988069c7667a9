#!/usr/bin/env bash
# The subcommands run on the shipped scenes and write what they say they write.
set -u
ics="$1"; data="$2"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0; n=0
ok() { n=$((n + 1)); if ! eval "$1"; then echo "FAIL: $1"; fail=$((fail + 1)); fi; }
out=$("$ics" maxics "$data/paper-triangle.json" --disc 0 --dir 0,-1 --json)
ok '[[ "$out" == *"\"max_ics\": 0.3961434956"* ]]'
ok '[[ "$out" == *"\"event\""* ]]'
out=$("$ics" maxics "$data/paper-triangle-grasp-r0.05.json" --disc 1 --dir "0.866,0.5")
ok '[[ "$out" == "MaxICS = 0.38613"* ]]'
ok '"$ics" maxics "$data/pentagon-loose.json" --disc 1 --dir 1,0 > /dev/null'
# A loose cage (contact normals that miss each other) is said to be one; an immobilizing grasp is not.
out=$("$ics" maxics "$data/pentagon-loose.json" --disc 1 --dir 1,0)
ok '[[ "$out" == *"not an immobilizing grasp (its contact normals miss by 0.00177"* ]]'
out=$("$ics" maxics "$data/pentagon-loose.json" --disc 1 --dir 1,0 --criterion complete)
ok '[[ "$out" == *"not an immobilizing grasp"* ]]'
out=$("$ics" maxics "$data/paper-triangle-grasp-r0.05.json" --disc 1 --dir "0.866,0.5")
ok '[[ "$out" != *"not an immobilizing grasp"* ]]'
# A polygon written at 1e6 with the pose 0: a goal that turns the object's frame about its origin
# throws the polygon 1e6 away; the refusal says why and gives the goal that turns it in place, which
# plans (exit 0; the plan is certified before it is written).
cat > "$tmp/far.json" <<'JSON'
{"polygon": [[1000000.0, 1000000.0], [1000001.2, 1000000.1], [1000001.8, 1000000.9], [1000001.1, 1000001.7],
 [1000000.2, 1000001.5], [999999.7, 1000000.7]], "disc_radius": 0.04, "object_pose": [0, 0, 0],
 "grasp": {"edges": [0, 2, 4], "at": ["0.6082752550845462", "0.51087313547874", "0.4999999998015519"]}}
JSON
out=$("$ics" plan "$tmp/far.json" --goal 0,0,0.8 -o "$tmp/far-plan.json" 2>&1); st=$?
ok '[ $st -eq 2 ] && [[ "$out" == *"the goal is the pose of the object'"'"'s frame, whose origin lies 1.41e+06 from the polygon"* ]]'
in_place=$(printf '%s' "$out" | sed -n 's/.*--goal \([^ ]*\), plus.*/\1/p')
ok '[ -n "$in_place" ] && "$ics" plan "$tmp/far.json" --goal "$in_place" -o "$tmp/far-plan.json" > /dev/null'
ok '"$ics" curves "$data/paper-triangle.json" --disc 0 --dir 0,-1 --svg "$tmp/c.svg" > /dev/null && grep -q "<svg" "$tmp/c.svg"'
ok '"$ics" show "$data/pentagon-loose.json" --svg "$tmp/s.svg" > /dev/null && grep -q "<polygon" "$tmp/s.svg"'
ok '"$ics" demo --out "$tmp/demo" > /dev/null && [ -s "$tmp/demo/curves.svg" ]'
# Exit statuses of certify: 0 certified, 3 critical, 1 refuted.
cases="$data/../tests/cli/cases"
"$ics" certify "$cases/plan-certified.json" > /dev/null; st=$?; ok '[ $st -eq 0 ]'
"$ics" certify "$cases/plan-critical.json" > /dev/null; st=$?; ok '[ $st -eq 3 ]'
"$ics" certify "$cases/plan-refuted.json" > /dev/null; st=$?; ok '[ $st -eq 1 ]'
out=$("$ics" certify "$cases/plan-refuted.json" --json --fp)
ok '[[ "$out" == *"\"verdict\": \"refuted\""* && *"\"first_failure\": 1"* ]]'
ok '[[ "$out" == *"\"fp_disagreements\""* ]]'
out=$("$ics" maxics "$cases/../../../data/rational-triangle.json" --disc 0 --dir 0,-1 --exact --json)
ok '[[ "$out" == *"\"max_ics\": \"1.09807621135331594029116951226\""* ]]'
# Plans: written, certified; an existing file is not replaced without --force.
"$ics" plan "$data/paper-triangle-grasp-r0.05.json" --goal 0.5,0.2,0.3 -o "$tmp/p.json" > /dev/null
ok '[ -s "$tmp/p.json" ]'
ok '"$ics" plan "$data/paper-triangle-grasp-r0.05.json" --goal 0.5,0.2,0.3 -o "$tmp/p.json" --force > /dev/null'
ok '"$ics" grasp "$data/pentagon-loose.json" --top 3 --json > /dev/null'
# Every plan the planner writes certifies (issue 9): the README's example, the same grasp 1e6
# away at millimetre scale, and a plan the certifier rejects is not written (exit 5).
ok '"$ics" certify "$tmp/p.json" > /dev/null'
cat > "$tmp/far.json" <<'JSON'
{"polygon": [["1000000", "1000000"], ["1000000.001", "1000000"], ["1000000.0005", "1000000.0008660254037844386"]],
 "disc_radius": "0.00005", "object_pose": [0, 0, 0], "grasp": {"edges": [0, 1, 2], "at": ["1/2", "1/2", "1/2"]}}
JSON
out=$("$ics" plan "$tmp/far.json" --goal 0.0005,0.0002,0 -o "$tmp/farp.json" --json)
ok '[[ "$out" == *"\"exact_verdict\": \"certified\""* && *"\"lower_bound_moves\""* ]]'
ok '"$ics" certify "$tmp/farp.json" > /dev/null'
"$ics" plan "$data/paper-triangle-grasp-r0.05.json" --goal 0.5,0.2,0.3 -o "$tmp/s0.json" --slack 0 2> "$tmp/err"; st=$?
ok '[ $st -eq 5 ] && [ ! -e "$tmp/s0.json" ] && grep -q "no plan written" "$tmp/err"'
"$ics" plan "$data/paper-triangle-grasp-r0.05.json" --goal 1e6,0,0 -o "$tmp/x.json" 2> "$tmp/err"; st=$?
ok '[ $st -eq 2 ] && grep -q "needs at least" "$tmp/err" && [ ! -e "$tmp/x.json" ]'
# The floating-point check sees an approach that ends inside the object (r = 0).
cat > "$tmp/inside.json" <<'JSON'
{"format": "ics-plan/1", "scene": {"polygon": [[0, 0], [4, 0], [1, 3]], "disc_radius": 0, "object_pose": [0, 0, 0],
 "discs": [[2, -3], [5, 3], [-2, 2]], "contact_edges": [0, 1, 2]}, "steps": [{"disc": 0, "to": [2, 0.5], "approach": true}]}
JSON
out=$("$ics" certify "$tmp/inside.json" --fp --json); st=$?
ok '[ $st -eq 1 ] && [[ "$out" == *"\"fp_verdict\": \"refuted\""* && *"\"enters_at_s\""* ]]'
out=$("$ics" explain "$data/isosceles-symmetric-plan.json" --json)
ok '[[ "$out" == *"coincident-events"* && *"exactly-immobilizing"* ]]'
# Recorded poses: a pose outside the exact cage is a warning, a failure with --strict-poses;
# the planner's own plans record poses inside their cages.
python3 - "$tmp/p.json" "$tmp/p555.json" <<'PY'
import json, sys
p = json.load(open(sys.argv[1])); p["steps"][1]["object_pose"] = [5, 5, 5]; json.dump(p, open(sys.argv[2], "w"))
PY
out=$("$ics" certify "$tmp/p555.json"); st=$?
ok '[ $st -eq 0 ] && [[ "$out" == *"warning: step 1: the recorded object_pose is outside the exact cage"* ]]'
out=$("$ics" certify "$tmp/p555.json" --strict-poses --json); st=$?
ok '[ $st -eq 1 ] && [[ "$out" == *"\"pose_warnings\": ["*"\"step\": 1"* && "$out" == *"\"strict_poses\": \"failed\""* ]]'
ok '"$ics" certify "$tmp/p.json" --strict-poses > /dev/null'
# Version, in every JSON report; show on a plan and on a bare polygon.
ok '[[ "$("$ics" --version)" == "ics "[0-9]* ]]'
for cmd in "maxics $data/paper-triangle.json --disc 0 --dir 0,-1" "grasp $data/pentagon-loose.json" "certify $tmp/p.json" \
           "explain $data/isosceles-symmetric-plan.json" "maxics $data/rational-triangle.json --disc 0 --dir 0,-1 --exact"; do
  # shellcheck disable=SC2086
  out=$("$ics" $cmd --json)
  ok '[[ "$out" == "{"*"\"version\": \""* && "$out" != *"\"error\""* ]]'
done
out=$("$ics" plan "$data/paper-triangle-grasp-r0.05.json" --goal 0.5,0.2,0.3 -o "$tmp/pj.json" --json)
ok '[[ "$out" == *"\"plan_seconds\""* && "$out" == *"\"certify_seconds\""* ]]'
ok '"$ics" show "$tmp/p.json" --svg "$tmp/plan.svg" > /dev/null && grep -q "<polygon" "$tmp/plan.svg"'
echo '{"polygon": [[0, 0], [2, 0], [2.5, 1], [0, 1.5]]}' > "$tmp/poly.json"
ok '"$ics" show "$tmp/poly.json" --svg "$tmp/poly.svg" > /dev/null && grep -q "polygon only" "$tmp/poly.svg"'
echo "cli commands: $((n - fail)) passed, $fail failed"
[ "$fail" -eq 0 ]
