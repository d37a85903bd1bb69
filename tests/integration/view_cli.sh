#!/usr/bin/env bash
# view_cli.sh GRASPKIT SOURCE_DIR OUT: `graspkit view` as a user runs it. Writes the pages the
# browser test opens (OUT/plan-view.html, OUT/spatial-view.html, OUT/run/paper_pentagon-view.html,
# OUT/compare/view.html),
# checks that they are self-contained and that the same input gives the same bytes, and that bad
# input exits 1 with one clear message and writes nothing.
set -euo pipefail
graspkit=$1; src=$2; out=$3
paper="$src/configs/paper_pentagon.yaml"
rm -rf "$out"; mkdir -p "$out"
fail() { echo "view_cli: $*" >&2; exit 1; }

# A plan JSON: the page goes beside it and its path is printed.
"$graspkit" plan "$paper" --json > "$out/plan.json"
printed=$("$graspkit" view "$out/plan.json")
[ "$printed" = "$out/plan-view.html" ] || fail "printed '$printed', expected $out/plan-view.html"
page="$out/plan-view.html"
grep -q 'id="graspkit-view-data"' "$page" || fail "no scene data in the page"
grep -q 'REVISION="111"' "$page" || fail "three.js r111 is not inlined"
grep -q 'THREE.OrbitControls\|OrbitControls = OrbitControls' "$page" || fail "OrbitControls is not inlined"
if grep -Eiq '<script[^>]+src=|<link[^>]+href=' "$page"; then fail "the page loads something from outside"; fi
# The panel's L1 epsilon of the paper's printed contacts: 0.2069, the value of the independent
# tests/reference/epsilon_reference.py (docs/indices.md); epsilon depends on the contacts only.
/usr/bin/python3 - "$page" <<'PY' || fail "the page's epsilon"
import json, re, sys
text = open(sys.argv[1]).read()
doc = json.loads(re.search(r'id="graspkit-view-data">(.*?)</script>', text, re.S).group(1))
rows = {k: v for s in doc["plans"][0]["panel"] if s["title"].startswith("L1 epsilon") for k, v in s["rows"]}
assert rows["epsilon_l1"].startswith("0.2069"), rows
PY
# Same input, same bytes.
"$graspkit" view "$out/plan.json" -o "$out/plan-again.html" > /dev/null
cmp -s "$page" "$out/plan-again.html" || fail "two views of the same plan differ"

# A spatial plan as the lead's spatial planners will write it (problem.grasp.model "spatial",
# forces.torsion, forces.tangent_frames, tangential as [t1, t2]): made from the paper plan.
/usr/bin/python3 - "$out/plan.json" "$out/spatial.json" <<'PY'
import json, sys
plan = json.load(open(sys.argv[1]))
plan["problem"]["grasp"]["model"] = "spatial"
n = plan["contacts"]["normals"]
plan["forces"]["tangent_frames"] = [[[-v[1], v[0], 0.0], [0.0, 0.0, 1.0]] for v in n]
plan["forces"]["tangential"] = [[t, 0.0] for t in plan["forces"]["tangential"]]
plan["forces"]["torsion"] = [0.002, -0.001, 0.0015]
json.dump(plan, open(sys.argv[2], "w"), indent=2)
PY
"$graspkit" view "$out/spatial.json" > /dev/null
[ -s "$out/spatial-view.html" ] || fail "no page for the spatial plan"

# A run: --view writes the page into the run folder; viewing the folder later gives the same page.
"$graspkit" run "$paper" --output "$out/run" --set stages.actuator.with.hold_time=0.3 --view > "$out/run.txt"
grep -q "paper_pentagon-view.html" "$out/run.txt" || fail "run --view does not list the page: $(cat "$out/run.txt")"
[ -s "$out/run/paper_pentagon-view.html" ] || fail "run --view wrote no page"
"$graspkit" view "$out/run" -o "$out/run-folder.html" > /dev/null
cmp -s "$out/run/paper_pentagon-view.html" "$out/run-folder.html" ||
  fail "graspkit view RUN_FOLDER differs from run --view"

# A comparison: two planners on the paper problem and one generated problem (cheap measures).
cat > "$out/compare.yaml" <<YAML
base: $paper
variants:
  - {name: eq15, set: {stages.forces.with: {maximize_psi: false}}}
  - {name: exact, set: {stages.forces.plugin: exact_max_psi}}
problems: [base, {random_planar: {count: 1, seed: 5}}]
measures:
  - {name: psi, plugin: contact_margin, with: {samples: 21}}
  - {name: epsilon, plugin: ferrari_canny}
YAML
"$graspkit" compare "$out/compare.yaml" --output "$out/compare" --quiet > /dev/null
printed=$("$graspkit" view "$out/compare")
[ "$printed" = "$out/compare/view.html" ] || fail "compare: printed '$printed'"
"$graspkit" view "$out/compare/summary.json" -o "$out/compare-again.html" > /dev/null
cmp -s "$out/compare/view.html" "$out/compare-again.html" || fail "two views of the same comparison differ"

# Bad input: exit 1, one line naming the file, nothing written.
expect() {  # expect REGEX RESULT: exit 1, the message matches, no page written
  local regex=$1 result=$2 err code
  set +e; err=$("$graspkit" view "$result" -o "$out/bad.html" 2>&1 >/dev/null); code=$?; set -e
  [ "$code" = 1 ] || fail "view $result: exit $code, expected 1 ($err)"
  grep -Eq "$regex" <<<"$err" || fail "view $result: message '$err' does not match '$regex'"
  [ "$(wc -l <<<"$err")" = 1 ] || fail "view $result: more than one line: $err"
  [ ! -e "$out/bad.html" ] || fail "view $result: wrote a page anyway"
}
echo '{"name": "not a result", "values": [1, 2]}' > "$out/other.json"
expect "^graspkit: view: .*other.json: not a graspkit result" "$out/other.json"
echo 'feasible: true' > "$out/yaml.json"
expect "^graspkit: view: .*yaml.json: not JSON \(byte [0-9]+\)" "$out/yaml.json"
mkdir -p "$out/run-without-csv"
cp "$out/run/paper_pentagon-run.json" "$out/run/paper_pentagon-joints.csv" "$out/run-without-csv/"
expect "^graspkit: view: .*paper_pentagon-run.json: the run's time series .*paper_pentagon-sim.csv is missing" \
  "$out/run-without-csv"
mkdir -p "$out/empty"
expect "^graspkit: view: .*empty: not a graspkit results folder" "$out/empty"
expect "^graspkit: view: .*nonexistent: no such file or folder" "$out/nonexistent"
echo "view_cli: plan, run and compare pages written; deterministic; bad input refused"
