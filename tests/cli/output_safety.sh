#!/usr/bin/env bash
# One rule for every output of every command (issue 10): never write over an input, never replace
# an existing file without --force, check every output before writing the first; "-" is stdout.
set -u
ics="$1"; data="$2"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0; n=0
ok() { n=$((n + 1)); if ! eval "$1"; then echo "FAIL: $1"; fail=$((fail + 1)); fi; }
scene="$tmp/scene.json"; cp "$data/paper-triangle-grasp-r0.05.json" "$scene"
sum=$(md5sum < "$scene")
unchanged() { [ "$(md5sum < "$scene")" = "$sum" ]; }
refuses() { "$ics" "$@" > /dev/null 2> "$tmp/err"; [ $? -eq 2 ] && [ "$(wc -l < "$tmp/err")" -eq 1 ]; }
# Never over an input, whatever the command and even with --force.
ok 'refuses show "$scene" --svg "$scene" && unchanged'
ok 'refuses show "$scene" --svg "$scene" --force && unchanged'
ok 'refuses curves "$scene" --disc 0 --dir 0,-1 --svg "$scene" && unchanged'
ok 'refuses plan "$scene" --goal 0.1,0,0 -o "$scene" --force && unchanged'
# Existing outputs: refused without --force, replaced with it.
echo keep > "$tmp/s.svg"
ok 'refuses show "$scene" --svg "$tmp/s.svg" && grep -q keep "$tmp/s.svg"'
ok '"$ics" show "$scene" --svg "$tmp/s.svg" --force > /dev/null && grep -q "<svg" "$tmp/s.svg"'
echo keep > "$tmp/c.svg"
ok 'refuses curves "$scene" --disc 0 --dir 0,-1 --svg "$tmp/c.svg" && grep -q keep "$tmp/c.svg"'
echo keep > "$tmp/plan.json"
ok 'refuses plan "$scene" --goal 0.1,0,0 -o "$tmp/plan.json" && grep -q keep "$tmp/plan.json"'
# Every output is checked before the first is written: an existing picture stops the plan too.
mkdir -p "$tmp/pics"; echo keep > "$tmp/pics/viewer.html"
ok 'refuses plan "$scene" --goal 0.1,0,0 -o "$tmp/new.json" --svg-dir "$tmp/pics" && [ ! -e "$tmp/new.json" ]'
ok '"$ics" plan "$scene" --goal 0.1,0,0 -o "$tmp/new.json" --svg-dir "$tmp/pics" --force > /dev/null && [ -s "$tmp/new.json" ]'
ok '! grep -q keep "$tmp/pics/viewer.html"'
# bench checks its folder before a run of a minute, not after it.
mkdir -p "$tmp/bench"; echo keep > "$tmp/bench/bench.json"
start=$(date +%s)
ok 'refuses bench --quick --out "$tmp/bench" && grep -q keep "$tmp/bench/bench.json" && [ $(( $(date +%s) - start )) -lt 5 ]'
# Standard input and output.
ok '"$ics" plan "$scene" --goal 0.1,0,0 -o - 2> /dev/null | "$ics" certify - > /dev/null'
ok '"$ics" show - --svg - < "$scene" | grep -q "<svg"'
ok 'refuses plan "$scene" --goal 0.1,0,0 -o - --json'
# demo replaces only its own files in its own folder.
ok '"$ics" demo --out "$tmp/demo" > /dev/null && "$ics" demo --out "$tmp/demo" > /dev/null && [ -s "$tmp/demo/plan.json" ]'
echo "output safety: $((n - fail)) passed, $fail failed"
[ "$fail" -eq 0 ]
