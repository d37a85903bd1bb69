#!/usr/bin/env bash
# output_safety.sh GRASPKIT SOURCE_DIR OUT (issue 14): run and compare never delete or mix what
# they did not write. compare replaces only a folder it wrote (its marker lists the files);
# default run folders are unique; a run refuses a foreign --output before running and replaces
# an older run's files cleanly; a folder that cannot take the files (in the way, impossible,
# read-only) fails before the run.
set -uo pipefail
graspkit=$1; src=$2; out=$3
paper="$src/configs/paper_pentagon.yaml"
tiny="$src/tests/fixtures/configs/compare_tiny.yaml"
rm -rf "$out"; mkdir -p "$out"
fail() { echo "output_safety: $*" >&2; exit 1; }
fast=(--set stages.actuator.with.hold_time=0.1)

# 1. compare into a folder that merely holds a summary.json among unrelated things: refused,
#    nothing deleted (was: the whole folder deleted).
mkdir -p "$out/mine/photos"; echo '{}' > "$out/mine/summary.json"; echo keep > "$out/mine/notes.txt"
"$graspkit" compare "$tiny" --output "$out/mine" --quiet \
  > /dev/null 2> "$out/mine.err"; code=$?
[ "$code" = 3 ] || fail "compare into a foreign folder exited $code, expected 3"
grep -q "is not a graspkit compare results folder" "$out/mine.err" || fail "message: $(cat "$out/mine.err")"
[ -f "$out/mine/notes.txt" ] && [ -d "$out/mine/photos" ] || fail "compare deleted files it did not write"

# 2. A folder compare wrote is replaced; with a foreign file added it is refused, file kept.
"$graspkit" compare "$tiny" --output "$out/cmp" --quiet > /dev/null || fail "first compare failed"
[ -f "$out/cmp/.graspkit-compare" ] || fail "no marker file"
grep -q "^spec_hash [0-9a-f]\{16\}$" "$out/cmp/.graspkit-compare" || fail "marker has no spec hash"
"$graspkit" compare "$tiny" --output "$out/cmp" --quiet > /dev/null || fail "replacing its own folder failed"
echo keep > "$out/cmp/mine.txt"
"$graspkit" compare "$tiny" --output "$out/cmp" --quiet > /dev/null 2> "$out/cmp.err"; code=$?
[ "$code" = 3 ] || fail "compare over a folder with a foreign file exited $code, expected 3"
grep -q "also holds what graspkit did not write (mine.txt)" "$out/cmp.err" || fail "message: $(cat "$out/cmp.err")"
[ -f "$out/cmp/mine.txt" ] && [ -f "$out/cmp/summary.json" ] || fail "files lost"

# 3. Two runs started together with the default folder: two folders (was: one lost).
mkdir -p "$out/cwd"
( cd "$out/cwd" && "$graspkit" run "$paper" "${fast[@]}" > a.txt ) & a=$!
( cd "$out/cwd" && "$graspkit" run "$paper" "${fast[@]}" > b.txt ) & b=$!
wait $a || fail "run a failed"; wait $b || fail "run b failed"
n=$(ls -d "$out"/cwd/results/run-paper_pentagon-* | wc -l)
[ "$n" = 2 ] || fail "$n results folders for two runs, expected 2"
for d in "$out"/cwd/results/run-paper_pentagon-*; do
  [ -s "$d/paper_pentagon-run.json" ] || fail "$d has no run.json"
done

# 4. --output holding foreign files: refused before running; the files stay.
mkdir -p "$out/foreign"; echo keep > "$out/foreign/data.csv"
"$graspkit" run "$paper" "${fast[@]}" --output "$out/foreign" > "$out/foreign.out" 2> "$out/foreign.err"; code=$?
[ "$code" = 3 ] || fail "run into a foreign folder exited $code, expected 3"
grep -q "holds files graspkit did not write for a run (data.csv)" "$out/foreign.err" || fail "message: $(cat "$out/foreign.err")"
[ ! -s "$out/foreign.out" ] || fail "the run ran although its folder was refused"
[ "$(ls "$out/foreign")" = data.csv ] || fail "files appeared in the refused folder: $(ls "$out/foreign")"

# 5. A rerun into its own folder removes the older run's files first: an unreachable plan writes
#    only run.json, and the first run's CSVs are gone (was: stale files beside the new run).
"$graspkit" run "$paper" "${fast[@]}" --output "$out/again" > /dev/null || fail "first run failed"
[ -f "$out/again/paper_pentagon-sim.csv" ] || fail "no sim CSV after the first run"
"$graspkit" run "$paper" --output "$out/again" --set "hand.palm_xyz=[0,0,0.5]" > /dev/null || fail "rerun failed"
[ ! -e "$out/again/paper_pentagon-sim.csv" ] && [ ! -e "$out/again/paper_pentagon-joints.csv" ] \
  || fail "stale CSVs of the first run remain: $(ls "$out/again")"
grep -q '"executed": false' "$out/again/paper_pentagon-run.json" || fail "run.json is not the rerun's"

# 6. A folder in the way of <stem>-run.json: refused before the run, not "cannot replace: Success"
#    after it; an --output that cannot be created fails before the run too (exit 3, not 2).
mkdir -p "$out/inway/paper_pentagon-run.json/x"
"$graspkit" run "$paper" "${fast[@]}" --output "$out/inway" > "$out/inway.out" 2> "$out/inway.err"; code=$?
[ "$code" = 3 ] || fail "run with a folder in the way exited $code, expected 3"
grep -q "paper_pentagon-run.json" "$out/inway.err" || fail "message: $(cat "$out/inway.err")"
echo file > "$out/plainfile"
"$graspkit" run "$paper" "${fast[@]}" --output "$out/plainfile/sub" > "$out/nodir.out" 2> "$out/nodir.err"; code=$?
[ "$code" = 3 ] || fail "run into an impossible folder exited $code, expected 3"
grep -q "cannot create" "$out/nodir.err" || fail "message: $(cat "$out/nodir.err")"
[ ! -s "$out/nodir.out" ] || fail "the run ran although its folder cannot exist"

# 7. A read-only --output: refused before the run (exit 3, "cannot write into it"), nothing
#    written (was: exit 2 "plugin 'sim' report() threw" after the run). Root may write anywhere,
#    so as root the case runs as the unprivileged user nobody (setpriv, from util-linux).
as_user=()
if [ "$(id -u)" = 0 ]; then
  command -v setpriv > /dev/null || fail "as root a read-only folder needs setpriv (util-linux) to test"
  as_user=(setpriv --reuid=65534 --regid=65534 --clear-groups)
fi
mkdir -p "$out/readonly"; chmod 555 "$out/readonly"
"${as_user[@]}" "$graspkit" run "$paper" "${fast[@]}" --output "$out/readonly" \
  > "$out/readonly.out" 2> "$out/readonly.err"; code=$?
[ "$code" = 3 ] || fail "run into a read-only folder exited $code, expected 3: $(cat "$out/readonly.err")"
grep -qF -- "--output $out/readonly: cannot write into it: Permission denied" "$out/readonly.err" \
  || fail "message: $(cat "$out/readonly.err")"
[ ! -s "$out/readonly.out" ] || fail "the run ran although its folder is read-only"
[ -z "$(ls -A "$out/readonly")" ] || fail "files appeared in the read-only folder: $(ls -A "$out/readonly")"
# A new --output inside a read-only folder cannot be created: refused before the run too.
"${as_user[@]}" "$graspkit" run "$paper" "${fast[@]}" --output "$out/readonly/sub" \
  > "$out/rosub.out" 2> "$out/rosub.err"; code=$?
[ "$code" = 3 ] || fail "run into a folder under a read-only one exited $code, expected 3"
grep -qF -- "--output $out/readonly/sub: cannot create: Permission denied" "$out/rosub.err" \
  || fail "message: $(cat "$out/rosub.err")"
[ ! -s "$out/rosub.out" ] && [ -z "$(ls -A "$out/readonly")" ] || fail "the run ran or wrote"
chmod 755 "$out/readonly"
# The same user into a folder it may write: the run works, so the refusals above were the folder's.
mkdir -p "$out/writable"
[ "$(id -u)" != 0 ] || chown 65534:65534 "$out/writable"
"${as_user[@]}" "$graspkit" run "$paper" "${fast[@]}" --output "$out/writable" > /dev/null \
  2> "$out/writable.err" || fail "the same run into a writable folder failed: $(cat "$out/writable.err")"
[ -s "$out/writable/paper_pentagon-run.json" ] || fail "no run.json in the writable folder"

echo "output folders: foreign files kept, own folders replaced, default folders unique"
