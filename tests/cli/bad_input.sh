#!/usr/bin/env bash
# Every bad input: exit status 2 and exactly one line on stderr that names the problem.
set -u
ics="$1"; cases="$2"
fail=0; n=0
check() {  # expected-substring, then the command's arguments
  local want="$1"; shift
  local err status lines
  err=$("$ics" "$@" 2>&1 >/dev/null); status=$?
  lines=$(printf '%s\n' "$err" | wc -l)
  n=$((n + 1))
  if [ "$status" -ne 2 ] || [ "$lines" -ne 1 ] || [[ "$err" != *"$want"* ]]; then
    echo "FAIL: ics $* -> status $status, stderr: $err (wanted: $want)"
    fail=$((fail + 1))
  fi
}
mx() { check "$1" maxics "$cases/$2" --disc 0 --dir 0,-1; }
mx "is empty" empty.json
mx "not valid JSON" notjson.json
mx "contact_edges: missing field" missing-edges.json
mx "at least 3 vertices" two-vertices.json
mx "clockwise" clockwise.json
mx "not convex" nonconvex.json
mx "collinear" collinear.json
mx "repeated" repeated.json
mx "disc_radius: must be >= 0" negative-radius.json
mx "disc 0 overlaps the object" overlap.json
mx "the start configuration is not an ICS region" not-caged.json
mx "contact_edges[2]: edge 7 out of range" edge-range.json
mx "used twice" edge-repeated.json
mx "polygon[2][1]: not a number" nan.json
mx "polygon[2][1]: number out of double range" inf.json
mx "discs[1]: must have 2 entries" short-point.json
mx "parallel" parallel.json
check "no such file" maxics "$cases/does-not-exist.json" --disc 0 --dir 0,-1
check "is a directory" maxics "$cases" --disc 0 --dir 0,-1
check "disc index 5 out of range" maxics "$cases/../../../data/paper-triangle.json" --disc 5 --dir 0,-1
check "non-zero" maxics "$cases/../../../data/paper-triangle.json" --disc 0 --dir 0,0
check "pushes disc 0 into the object" maxics "$cases/../../../data/paper-triangle.json" --disc 0 --dir 0,1
check "--dir" maxics "$cases/../../../data/paper-triangle.json" --disc 0 --dir 0,x
check "--dir" maxics "$cases/../../../data/paper-triangle.json" --disc 0 --dir 1
check "cannot" curves "$cases/../../../data/paper-triangle.json" --disc 0 --dir 0,-1 --svg /proc/forbidden/x.svg
check "unknown format" certify "$cases/plan-unknown-format.json"
check "steps[0].disc: disc 3 does not exist" certify "$cases/plan-missing-disc.json"
check "steps[1].approach" certify "$cases/plan-late-approach.json"
check "does not start caged" certify "$cases/plan-not-caged.json"
check "does not start caged (complete criterion, proven: at the start discs 0 and 1 are proven apart" certify "$cases/plan-not-caged.json" --criterion complete
check "is a directory" certify "$cases"
check "exists; pass --force" plan "$cases/../../../data/paper-triangle.json" --goal 0,0,1 -o "$cases/plan-certified.json"
check "--goal" plan "$cases/../../../data/paper-triangle.json" --goal 0,0 -o /tmp/never-written.json
check "--method" plan "$cases/../../../data/paper-triangle.json" --goal 0,0,1 --method fast -o /tmp/never-written.json
check "positively span" grasp "$cases/parallel.json"
check "closes it" maxics "$cases/../../../data/rational-triangle.json" --disc 0 --dir 0,1 --exact
check "grasp.at: the grasp is not immobilizing" plan "$cases/../../../data/pentagon-loose.json" --goal 0,0,1 -o /tmp/never-written.json
check "required" maxics
check "ics --help" frobnicate
echo "cli bad input: $((n - fail)) passed, $fail failed"
[ "$fail" -eq 0 ]
