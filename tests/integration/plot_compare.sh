#!/usr/bin/env bash
# plot_compare.sh SOURCE_DIR: `scripts/plot compare` on a synthetic results folder
# (tests/reference/make_fake_compare_results.py) writes every plot as a non-empty PNG and one
# stdout line per file; without the optional files it skips their plots (exit 0, a line each on
# stderr); without summary.json it fails with exit 2 and one line on stderr naming the file.
# Exit 77 (skipped) when Debian's python3 has no matplotlib.
set -euo pipefail
src=$1
plot="$src/scripts/plot"
make_fake=(/usr/bin/python3 "$src/tests/reference/make_fake_compare_results.py")
if ! /usr/bin/python3 -c "import matplotlib, numpy" 2> /dev/null; then
  echo "skipped: /usr/bin/python3 has no matplotlib/numpy"
  exit 77
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "plot_compare: $*" >&2; exit 1; }

is_png() { # non-empty, and the 8 PNG magic bytes 89 50 4E 47 0D 0A 1A 0A
  [ -s "$1" ] || return 1
  [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ]
}

# 1. Everything present: six PNGs in DIR/plots, one "wrote" line each.
"${make_fake[@]}" "$tmp/full" --seed 1
problem=$(/usr/bin/python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["curves_problem"])' \
  "$tmp/full/summary.json")
code=0
"$plot" compare "$tmp/full" > "$tmp/full.out" 2> "$tmp/full.err" || code=$?
[ "$code" -eq 0 ] || { cat "$tmp/full.err" >&2; fail "exit status $code on the full folder"; }
[ ! -s "$tmp/full.err" ] || { cat "$tmp/full.err" >&2; fail "stderr not empty on the full folder"; }
expected=(psi_per_problem kept_vs_error time_per_planner "fig5_$problem" psi_vs_kept hold_vs_psi)
for stem in "${expected[@]}"; do
  f="$tmp/full/plots/$stem.png"
  is_png "$f" || fail "$f: missing, empty or not a PNG"
  grep -q "^wrote $f" "$tmp/full.out" || fail "no stdout line for $f"
done
lines=$(wc -l < "$tmp/full.out")
[ "$lines" -eq ${#expected[@]} ] || fail "$lines stdout lines, expected ${#expected[@]}"
leftover=$(find "$tmp/full/plots" -name '.tmp-plot-*' | wc -l)
[ "$leftover" -eq 0 ] || fail "$leftover temporary files left in $tmp/full/plots"

# 2. Without the optional files, into -o OUTDIR: three plots, three skip lines, exit 0.
"${make_fake[@]}" "$tmp/bare" --seed 2 --omit kept_vs_error.csv --omit curves.csv \
  --omit sim_hold_rate.csv
code=0
"$plot" compare "$tmp/bare" -o "$tmp/bare-plots" > "$tmp/bare.out" 2> "$tmp/bare.err" || code=$?
[ "$code" -eq 0 ] || { cat "$tmp/bare.err" >&2; fail "exit status $code without the optional files"; }
for stem in psi_per_problem time_per_planner psi_vs_kept; do
  is_png "$tmp/bare-plots/$stem.png" || fail "$tmp/bare-plots/$stem.png: missing or not a PNG"
done
for stem in kept_vs_error "fig5_$problem" hold_vs_psi; do
  [ ! -e "$tmp/bare-plots/$stem.png" ] || fail "$stem.png written without its input file"
done
for file in kept_vs_error.csv curves.csv sim_hold_rate.csv; do
  grep -q "skipped .*$file: no such file" "$tmp/bare.err" || fail "no skip line for $file"
done
[ "$(wc -l < "$tmp/bare.err")" -eq 3 ] || { cat "$tmp/bare.err" >&2; fail "expected 3 stderr lines"; }
[ "$(wc -l < "$tmp/bare.out")" -eq 3 ] || fail "expected 3 stdout lines without the optional files"

# 3. No summary.json: exit 2, one line on stderr naming the file, nothing written.
"${make_fake[@]}" "$tmp/nosummary" --omit summary.json
code=0
"$plot" compare "$tmp/nosummary" > "$tmp/nosummary.out" 2> "$tmp/nosummary.err" || code=$?
[ "$code" -eq 2 ] || fail "exit status $code without summary.json, expected 2"
[ "$(wc -l < "$tmp/nosummary.err")" -eq 1 ] \
  || { cat "$tmp/nosummary.err" >&2; fail "expected one stderr line"; }
grep -q "summary.json" "$tmp/nosummary.err" || fail "the error does not name summary.json"
[ ! -e "$tmp/nosummary/plots" ] || fail "plots folder created although summary.json is missing"
echo "scripts/plot compare: ${#expected[@]} PNGs, optional plots skipped, missing summary.json is exit 2"
