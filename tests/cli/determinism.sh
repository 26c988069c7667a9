#!/usr/bin/env bash
# The same input gives byte-identical output, run to run (JSON reports and plan files).
set -u
ics="$1"; data="$2"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0; n=0
same() {  # name, then the command; runs it twice and compares stdout byte for byte
  local name="$1"; shift
  n=$((n + 1))
  "$@" > "$tmp/a" 2>&1; "$@" > "$tmp/b" 2>&1
  if ! cmp -s "$tmp/a" "$tmp/b"; then echo "FAIL: $name differs between runs"; fail=$((fail + 1)); fi
}
cases="$data/../tests/cli/cases"
same "maxics --json" "$ics" maxics "$data/pentagon-loose.json" --disc 1 --dir 1,0 --json
same "maxics --exact --json" "$ics" maxics "$data/rational-triangle.json" --disc 0 --dir 0,-1 --exact --json
same "certify --json --fp" "$ics" certify "$cases/plan-refuted.json" --json --fp
same "grasp --json" "$ics" grasp "$data/pentagon-loose.json" --json
"$ics" plan "$data/paper-triangle-grasp-r0.05.json" --goal 0.5,0.2,0.3 -o "$tmp/p1.json" > /dev/null
"$ics" plan "$data/paper-triangle-grasp-r0.05.json" --goal 0.5,0.2,0.3 -o "$tmp/p2.json" > /dev/null
n=$((n + 1)); cmp -s "$tmp/p1.json" "$tmp/p2.json" || { echo "FAIL: plan files differ"; fail=$((fail + 1)); }
same "certify a planner plan --json" "$ics" certify "$tmp/p1.json" --json
echo "determinism: $((n - fail)) passed, $fail failed"
[ "$fail" -eq 0 ]
