#!/usr/bin/env bash
# Batch certification: one JSON Lines record per plan in input order, the worst exit status,
# the same records on 1 and on 2 threads.
set -u
ics="$1"; cases="$2"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0; n=0
ok() { n=$((n + 1)); if ! eval "$1"; then echo "FAIL: $1"; fail=$((fail + 1)); fi; }
py=/usr/bin/python3
echo '{"format": "ics-plan/1"' > "$tmp/broken.json"
list=()
for i in $(seq 1 6); do
  list+=("$cases/plan-certified.json" "$cases/plan-refuted.json" "$cases/plan-critical.json")
done
list+=("$tmp/broken.json" "$tmp/missing.json")
"$ics" certify "${list[@]}" -j 2 > "$tmp/j2.jsonl"; st2=$?
"$ics" certify "${list[@]}" -j 1 > "$tmp/j1.jsonl"; st1=$?
ok '[ $st1 -eq 2 ] && [ $st2 -eq 2 ]'  # an invalid file is the worst verdict
ok '[ $(wc -l < "$tmp/j2.jsonl") -eq ${#list[@]} ]'
ok '$py - "$tmp/j1.jsonl" "$tmp/j2.jsonl" "${list[@]}" <<'"'"'PY'"'"'
import json, sys
a = [json.loads(l) for l in open(sys.argv[1])]
b = [json.loads(l) for l in open(sys.argv[2])]
files = sys.argv[3:]
assert [r["file"] for r in a] == files and [r["file"] for r in b] == files   # input order
strip = lambda r: {k: v for k, v in r.items() if k != "seconds"}
assert [strip(r) for r in a] == [strip(r) for r in b]                       # same on 1 and 2 threads
want = ["certified", "refuted", "critical"] * 6 + ["invalid", "invalid"]
assert [r["verdict"] for r in a] == want, [r["verdict"] for r in a]
assert a[1]["first_failure"] == 1 and a[0]["first_failure"] is None
assert "error" in a[-1] and "missing.json" in a[-1]["error"]
assert all(r["seconds"] >= 0 for r in a)
PY'
# The worst verdict without invalid files: refuted (1); without refuted: critical (3).
"$ics" certify "$cases/plan-certified.json" "$cases/plan-critical.json" "$cases/plan-refuted.json" -j 2 > /dev/null; st=$?
ok '[ $st -eq 1 ]'
"$ics" certify "$cases/plan-certified.json" "$cases/plan-critical.json" -j 2 > /dev/null; st=$?
ok '[ $st -eq 3 ]'
"$ics" certify "$cases/plan-certified.json" "$cases/plan-certified.json" > /dev/null; st=$?
ok '[ $st -eq 0 ]'
# Options that only make sense for one plan are refused with several.
"$ics" certify "$cases/plan-certified.json" "$cases/plan-certified.json" --fp > /dev/null 2>&1; st=$?
ok '[ $st -eq 2 ]'
"$ics" certify "$cases/plan-certified.json" -j 0 > /dev/null 2>&1; st=$?
ok '[ $st -eq 2 ]'
echo "$((n - fail)) of $n checks passed"
[ $fail -eq 0 ]
