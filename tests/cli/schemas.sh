#!/usr/bin/env bash
# The JSON Schemas in schemas/ accept every scene and plan file the project ships or writes and
# the JSON the tool prints (certify reports, maxics, caged, escape, batch records, errors, explain,
# grasp, plan and demo summaries), and
# reject structurally wrong files.
set -u
ics="$1"; root="$2"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
# Debian's interpreter (python3-jsonschema), else whichever python3 has the module.
py=""
for p in /usr/bin/python3 python3; do
  if "$p" -c "import jsonschema" 2> /dev/null; then py="$p"; break; fi
done
[ -n "$py" ] || { echo "FAIL: no python3 with jsonschema (scripts/install-deps.sh test installs python3-jsonschema)"; exit 1; }
"$ics" plan "$root/data/paper-triangle-grasp-r0.05.json" --goal 1,0.5,0.5 -o "$tmp/plan-written.json" > /dev/null
"$ics" plan "$root/data/rational-triangle.json" --goal 0.5,0,0.2 -o "$tmp/plan-rational.json" > /dev/null
for p in "$root/data/isosceles-symmetric-plan.json" "$root/tests/cli/cases/plan-certified.json" \
         "$root/tests/cli/cases/plan-critical.json" "$root/tests/cli/cases/plan-refuted.json" "$tmp"/plan-*.json; do
  b=$(basename "$p" .json)
  "$ics" certify "$p" --json > "$tmp/report-$b.json"
  "$ics" certify "$p" --json --fp --strict-poses > "$tmp/report-fp-$b.json"
  "$ics" certify "$p" --json --exact-only > "$tmp/report-exact-$b.json"
  "$ics" certify "$p" --json --criterion complete > "$tmp/report-complete-$b.json" || true
done
# A move past the unit triangle's complete MaxICS (0.396143): an escape with its path.
cat > "$tmp/past.json" <<'JSON'
{"format": "ics-plan/1", "scene": {"polygon": [[0, 0], [1, 0], ["1/2", "0.8660254037844386"]], "disc_radius": 0,
 "object_pose": [0, 0, 0], "discs": [["1/2", 0], ["3/4", "0.4330127018922193"], ["1/4", "0.4330127018922193"]],
 "contact_edges": [0, 1, 2]},
 "steps": [{"disc": 0, "to": ["1/2", "-0.5"]}]}
JSON
"$ics" certify "$tmp/past.json" --json --criterion complete > "$tmp/report-complete-escape.json" || true
# A plan the complete criterion's certificates cannot decide (verdict "undecided"): a nonagon
# whose step 7 crushes a part of the hole split off from the one the proof follows.
"$ics" certify "$root/tests/certify/cases/nonagon-complete-plan-squeezes-split-part.json" --json > "$tmp/report-complete-undecided.json" || true
$py -c "import json,sys; assert json.load(open(sys.argv[1]))['verdict'] == 'undecided'" "$tmp/report-complete-undecided.json" ||
  { echo "FAIL: the nonagon whose step 7 crushes a split-off part is not undecided"; exit 1; }
# A squeeze located exactly (the triangle of three edge contacts closes: a root of a quadratic).
"$ics" certify "$root/tests/cli/cases/plan-complete-squeeze-located.json" --json > "$tmp/report-complete-squeeze-located.json" || true
$py -c "import json,sys; assert json.load(open(sys.argv[1]))['steps'][0]['witness']['kind'] == 'squeeze'" "$tmp/report-complete-squeeze-located.json" ||
  { echo "FAIL: the closing move just past the squeeze is not refuted by a squeeze"; exit 1; }
# A pair that touches exactly across the object's width at the end of the move (critical).
"$ics" certify "$root/tests/certify/cases/pentagon-complete-plan-pair-touches-across-width.json" --json \
    > "$tmp/report-complete-critical.json" || true
$py -c "import json,sys; assert json.load(open(sys.argv[1]))['verdict'] == 'critical'" "$tmp/report-complete-critical.json" ||
  { echo "FAIL: the move onto the width is not critical"; exit 1; }
# A squeeze (witness "squeeze").
"$ics" certify "$root/tests/certify/cases/pentagon-complete-plan-closing-move-past-immobilization.json" --json \
    > "$tmp/report-complete-squeeze.json" || true
"$ics" maxics "$root/data/paper-triangle.json" --disc 0 --dir 0,-1 --criterion complete --exact --json > "$tmp/out-maxics-complete-exact.json"
$py -c "import json,sys; json.dump(json.load(open(sys.argv[1]))['scene'], open(sys.argv[2], 'w'))" \
    "$root/tests/cli/cases/plan-complete-squeeze-located.json" "$tmp/squeeze-scene.json"
"$ics" maxics "$tmp/squeeze-scene.json" --disc 0 --criterion complete --exact --json \
    --dir=-14530947997533789605259/312500000000000000000000,46499033592108126736829/500000000000000000000000 \
    > "$tmp/out-maxics-complete-exact-squeeze.json"
$py -c "import json,sys; assert len(json.load(open(sys.argv[1]))['event']['edges']) == 3" "$tmp/out-maxics-complete-exact-squeeze.json" ||
  { echo "FAIL: the located squeeze's maxics has no edges"; exit 1; }
# The other JSON the tool prints: maxics (three ways), caged, escape, batch records, errors.
"$ics" maxics "$root/data/pentagon-loose.json" --disc 0 --dir 1,-2 --json > "$tmp/out-maxics-fp.json"
"$ics" maxics "$root/data/rational-triangle.json" --disc 0 --dir 0,-1 --exact --json > "$tmp/out-maxics-exact.json"
"$ics" maxics "$root/data/pentagon-loose.json" --disc 0 --dir 1,-2 --criterion complete --json > "$tmp/out-maxics-complete.json"
"$ics" caged "$root/data/pentagon-loose.json" --json > "$tmp/out-caged-yes.json"
cat > "$tmp/loose.json" <<'JSON'
{"polygon": [[0, 0], [2, 0], [2.5, 1.2], [1, 2], [-0.5, 1.1]], "disc_radius": "0.1",
 "object_pose": ["0.3", "-0.2", "0.25"], "contact_edges": [0, 2, 3],
 "discs": [[1.2, -0.55], [2.75, 1.9], [-0.3, 1.9]]}
JSON
"$ics" caged "$tmp/loose.json" --json > "$tmp/out-caged-no.json"
"$ics" escape "$tmp/loose.json" --json > "$tmp/out-escape-found.json"
"$ics" escape "$root/data/pentagon-loose.json" --json > "$tmp/out-escape-caged.json"
"$ics" certify "$root/tests/cli/cases/plan-certified.json" "$root/tests/cli/cases/plan-refuted.json" /nonexistent.json -j 2 > "$tmp/out-batch.jsonl" 2> /dev/null
"$ics" certify "$root/tests/cli/cases/plan-certified.json" "$tmp/past.json" --criterion complete >> "$tmp/out-batch.jsonl" 2> /dev/null
"$ics" maxics /nonexistent.json --disc 0 --dir 1,0 --json > "$tmp/out-error.json" 2> /dev/null
"$ics" explain "$root/data/paper-triangle.json" --json > "$tmp/out-explain-scene.json"
"$ics" explain "$root/data/isosceles-symmetric-plan.json" --json > "$tmp/out-explain-plan.json"
"$ics" grasp "$root/data/pentagon-loose.json" --top 3 --json > "$tmp/out-grasp.json"
"$ics" plan "$root/data/paper-triangle-grasp-r0.05.json" --goal 0.5,0.2,0.3 -o "$tmp/p-sum.json" --json > "$tmp/out-plan-summary.json"
"$ics" demo --out "$tmp/demo" --json > "$tmp/out-demo.json"
"$py" - "$root/schemas" "$root" "$tmp" <<'PY'
import glob, json, os, sys, warnings
warnings.simplefilter("ignore")
import jsonschema
schemas_dir, root, tmp = sys.argv[1:4]
store = {}
for f in glob.glob(os.path.join(schemas_dir, "*.schema.json")):
    s = json.load(open(f))
    jsonschema.Draft202012Validator.check_schema(s)
    store[s["$id"]] = s
try:  # jsonschema >= 4.18: the referencing registry
    import referencing, referencing.jsonschema
    registry = referencing.Registry().with_resources(
        [(i, referencing.Resource.from_contents(s, default_specification=referencing.jsonschema.DRAFT202012))
         for i, s in store.items()])
    def validator(name):
        return jsonschema.Draft202012Validator(store["https://ics.invalid/schemas/" + name], registry=registry)
except ImportError:  # Debian 12's jsonschema 4.10: RefResolver with a store
    def validator(name):
        s = store["https://ics.invalid/schemas/" + name]
        return jsonschema.Draft202012Validator(s, resolver=jsonschema.RefResolver(base_uri=s["$id"], referrer=s, store=store))
scene, plan, report = validator("scene.schema.json"), validator("plan.schema.json"), validator("certify-report.schema.json")
fail = n = 0
def expect(v, path, valid):
    global fail, n
    n += 1
    errors = list(v.iter_errors(json.load(open(path))))
    if bool(errors) == valid:
        fail += 1
        print(f"FAIL: {os.path.basename(path)} should be {'valid' if valid else 'invalid'}"
              + (f": {errors[0].message}" if errors else ""))
for f in sorted(glob.glob(os.path.join(root, "data", "*.json"))):
    expect(plan if json.load(open(f)).get("format") else scene, f, True)
for f in ["plan-certified.json", "plan-critical.json", "plan-refuted.json", "plan-not-caged.json", "plan-late-approach.json"]:
    expect(plan, os.path.join(root, "tests/cli/cases", f), True)
for f in sorted(glob.glob(os.path.join(tmp, "plan-*.json"))):
    expect(plan, f, True)
for f in sorted(glob.glob(os.path.join(tmp, "report-*.json"))):
    expect(report, f, True)
for name, schema in [("maxics-fp", "maxics"), ("maxics-exact", "maxics"), ("maxics-complete", "maxics"),
                     ("maxics-complete-exact", "maxics"), ("maxics-complete-exact-squeeze", "maxics"),
                     ("caged-yes", "complete-cage"), ("caged-no", "complete-cage"), ("escape-found", "escape"),
                     ("escape-caged", "escape"), ("error", "error"), ("explain-scene", "explain"),
                     ("explain-plan", "explain"), ("grasp", "grasp"), ("plan-summary", "plan-summary"),
                     ("demo", "plan-summary")]:
    expect(validator(schema + ".schema.json"), os.path.join(tmp, "out-" + name + ".json"), True)
batch = validator("batch-record.schema.json")
for k, line in enumerate(open(os.path.join(tmp, "out-batch.jsonl"))):
    p = os.path.join(tmp, f"batch-{k}.json")
    open(p, "w").write(line)
    expect(batch, p, True)
# Structurally wrong: unknown format, missing edges, a typo'd key, a disc index out of range.
for f in ["plan-unknown-format.json", "missing-edges.json"]:
    expect(plan if "plan" in f else scene, os.path.join(root, "tests/cli/cases", f), False)
bad = json.load(open(os.path.join(root, "tests/cli/cases/plan-certified.json")))
bad["scene"]["disc_raduis"] = bad["scene"].pop("disc_radius")
json.dump(bad, open(os.path.join(tmp, "typo.json"), "w"))
expect(plan, os.path.join(tmp, "typo.json"), False)
bad = json.load(open(os.path.join(root, "tests/cli/cases/plan-certified.json")))
bad["steps"][0]["disc"] = 3
json.dump(bad, open(os.path.join(tmp, "disc3.json"), "w"))
expect(plan, os.path.join(tmp, "disc3.json"), False)
print(f"schemas: {n - fail} of {n} passed")
sys.exit(1 if fail or n < 30 else 0)
PY
