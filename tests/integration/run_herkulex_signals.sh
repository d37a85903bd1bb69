#!/usr/bin/env bash
# run_herkulex_signals.sh GRASPKIT CONFIG OUTDIR (issue 14): SIGINT, SIGTERM, SIGHUP and SIGQUIT
# in the middle of a `graspkit run` on the herkulex actuator (servo emulator): exit 128 + the
# signal, `execution.interrupted: true` naming it, no servo blamed for the torque the signal
# guard turned off, the CSV rows recorded so far and a run.json in the folder, torque off.
set -u
graspkit=$1 config=$2 outdir=$3
fail() { echo "run_herkulex_signals: $*" >&2; exit 1; }
emu=$(mktemp); trap 'kill "$pid" 2>/dev/null || true; rm -f "$emu"' EXIT
"$graspkit" servo emulate --servos 9 --no-pacing >"$emu" 2>/dev/null &
pid=$!
for _ in $(seq 100); do [ -s "$emu" ] && break; sleep 0.05; done
port=$(head -1 "$emu")
stem=$(basename "$config" .yaml)
rm -rf "$outdir"; mkdir -p "$outdir"
# One attempt: run, signal after DELAY s, check exit code, report and files. Prints why on failure.
attempt() {
  local sig=$1 delay=$2 out="$outdir/$1"
  rm -rf "$out" "$out.json" "$out.err"
  # A 4 s playtime: the signal lands mid-motion, DELAY s after the output folder exists (it is
  # prepared right before the actuator is configured).
  "$graspkit" run "$config" --json --output "$out" --set stages.actuator.plugin=herkulex \
    --set "stages.actuator.with.port=$port" --set execution.duration=4.0 \
    > "$out.json" 2> "$out.err" &
  local run=$!
  for _ in $(seq 400); do [ -e "$out/.graspkit-run" ] && break; sleep 0.05; done
  sleep "$delay"
  kill -"$sig" "$run"
  wait "$run"; local code=$?
  local expected=$((128 + $(kill -l "$sig")))
  [ "$code" = "$expected" ] || { cat "$out.err" >&2; echo "SIG$sig: exit $code, expected $expected"; return 1; }
  /usr/bin/python3 - "$out.json" "SIG$sig" <<'PY' || { echo "SIG$sig: the report"; return 1; }
import json, sys
doc = json.load(open(sys.argv[1]))
ex = doc["execution"]
assert ex["interrupted"] is True, ex["interrupted"]
assert ex["interrupted_by"] == sys.argv[2], ex["interrupted_by"]
assert "interrupted by " + sys.argv[2] in ex["reason"], ex["reason"]
assert "torque went off" not in json.dumps(ex), ex["reason"]
assert ex["actuator_status"] == "ok", ex["actuator_reason"]
PY
  for f in "$stem-run.json" "$stem-joints.csv" "${stem}_servo.csv"; do
    [ -s "$out/$f" ] || { echo "SIG$sig: $f not written"; return 1; }
  done
  local rows=$(($(wc -l < "$out/$stem-joints.csv") - 1))
  [ "$rows" -ge 5 ] || { echo "SIG$sig: only $rows joint samples recorded"; return 1; }
  echo "SIG$sig: exit $code, $rows samples recorded, interrupted_by SIG$sig"
}
for sig in INT TERM HUP QUIT; do
  # On a loaded machine planning and configuring can outlast the first delay, so the signal may
  # land before the motion: one retry with a later signal, the same checks.
  attempt "$sig" 1.0 || attempt "$sig" 2.5 || fail "SIG$sig failed twice (see above)"
done
for id in 1 5 9; do
  "$graspkit" servo read --port "$port" --id "$id" --json | grep -q '"torque_control": 0' \
    || fail "servo $id still has torque on"
done
kill -INT "$pid"; wait "$pid" || true
echo "every signal stopped the run cleanly; torque off"
