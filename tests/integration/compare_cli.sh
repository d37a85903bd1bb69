#!/usr/bin/env bash
# compare_cli.sh GRASPKIT SOURCE_DIR OUT: `graspkit compare` as a user runs it, on
# tests/fixtures/configs/compare_tiny.yaml (3 variants x 4 problems): the table and files, values
# equal to `graspkit plan` of one variant, the same files with 1 and 2 threads, the OMPL log
# against the grammar, the pipeline-config form with --variant, Ctrl-C keeping finished rows,
# and the plots of the real folder.
set -euo pipefail
graspkit=$1; src=$2; out=$3
py=/usr/bin/python3
tiny="$src/tests/fixtures/configs/compare_tiny.yaml"
rm -rf "$out"; mkdir -p "$out"
fail() { echo "compare_cli: $*" >&2; exit 1; }

"$graspkit" compare "$tiny" --output "$out/t2" --threads 2 > "$out/t2.txt" 2> "$out/t2.err"
grep -q "3 variants x 4 problems, 12/12 cells, 2 threads" "$out/t2.txt" || fail "no table header: $(head -2 "$out/t2.txt")"
grep -Eq "^over 4 problems +eq15 +eq16 +exact" "$out/t2.txt" || fail "variants are not the columns"
grep -q "compare \[##############################\] 12/12 cells" "$out/t2.err" || fail "no final progress line"
for f in summary.json cells.csv psi.csv epsilon.csv kept.csv kept_vs_error.csv curves.csv time_total.csv benchmark.log; do
  [ -s "$out/t2/$f" ] || fail "$f not written"
done

# The paper problem's Eq. 16 Psi equals planning that variant alone.
"$graspkit" plan "$src/configs/paper_pentagon.yaml" --json --set 'stages.forces.with={maximize_psi: true}' > "$out/plan.json"
"$py" - "$out/t2/psi.csv" "$out/plan.json" <<'PY'
import csv, json, sys
rows = {r["problem"]: r for r in csv.DictReader(open(sys.argv[1]))}
compared = float(rows["paper_pentagon"]["eq16"])
planned = json.load(open(sys.argv[2]))["index"]["psi"]
if compared != planned:
    sys.exit(f"psi.csv eq16 {compared!r} != graspkit plan {planned!r}")
print(f"eq16 psi {compared} equals graspkit plan")
PY

"$graspkit" compare "$tiny" --output "$out/t1" --threads 1 --quiet > /dev/null
for f in cells.csv psi.csv epsilon.csv kept.csv kept_vs_error.csv curves.csv; do
  cmp -s "$out/t1/$f" "$out/t2/$f" || fail "$f differs between 1 and 2 threads"
done

summary=$("$py" "$src/tests/reference/ompl_log_check.py" "$out/t2/benchmark.log") || fail "benchmark.log: $summary"
grep -q '"eq15": 4, "eq16": 4, "exact": 4' <<<"$summary" || fail "OMPL log planners: $summary"

"$graspkit" compare "$src/configs/paper_pentagon.yaml" --output "$out/flags" --quiet \
  --variant eq15:stages.forces.with.maximize_psi=false --variant ipopt:stages.forces.plugin=ipopt_max_psi \
  --random-planar 2:5 > "$out/flags.txt"
grep -q "2 variants x 3 problems, 6/6 cells" "$out/flags.txt" || fail "--variant form: $(head -1 "$out/flags.txt")"

# Ctrl-C: 6000 cells take many seconds; stop after the first progress line.
"$graspkit" compare "$tiny" --output "$out/int" --set 'problems=[{random_planar: {count: 2000, seed: 1}}]' \
  --set repeats=20 --set curves=null > "$out/int.txt" 2> "$out/int.err" &
pid=$!
for _ in $(seq 1 300); do grep -q "compare \[" "$out/int.err" 2>/dev/null && break; sleep 0.1; done
kill -INT "$pid"
set +e; wait "$pid"; code=$?; set -e
[ "$code" = 130 ] || fail "interrupted compare exited $code, expected 130"
"$py" - "$out/int" <<'PY'
import csv, json, sys
d = json.load(open(sys.argv[1] + "/summary.json"))
rows = list(csv.DictReader(open(sys.argv[1] + "/cells.csv")))
assert d["interrupted"] and not d["complete"], d["interrupted"]
assert 0 < d["cells_done"] < d["cells_total"] == 6000, (d["cells_done"], d["cells_total"])
assert len(rows) == d["cells_done"], (len(rows), d["cells_done"])
assert all(r["planned"] == "1" for r in rows)
print(f"interrupted after {d['cells_done']} of {d['cells_total']} cells; all kept")
PY

# matplotlib comes with scripts/setup (python3-matplotlib): its absence is a failure, not a skip.
"$src/scripts/plot" compare "$out/t2" > "$out/plot.txt" || fail "scripts/plot compare failed"
for f in psi_per_problem kept_vs_error time_per_planner fig5_paper_pentagon psi_vs_kept; do
  [ -s "$out/t2/plots/$f.png" ] || fail "plot $f.png not written"
done
echo "compare: table, files, plan equality, threads, OMPL log, --variant, Ctrl-C and plots ok"
