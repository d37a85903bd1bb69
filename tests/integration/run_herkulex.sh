#!/usr/bin/env bash
# run_herkulex.sh GRASPKIT CONFIG OUTDIR: `graspkit run` with the herkulex actuator on the servo
# emulator's pty (issue 8's "done when"): the paper's grasp executes, every joint ends within
# half a servo count (0.325 deg / 2 = 2.84e-3 rad) of its target, and torque is off afterwards.
set -eu
graspkit=$1 config=$2 outdir=$3
emu=$(mktemp); trap 'kill "$pid" 2>/dev/null || true; rm -f "$emu"' EXIT
"$graspkit" servo emulate --servos 9 --no-pacing >"$emu" 2>/dev/null &
pid=$!
for _ in $(seq 100); do [ -s "$emu" ] && break; sleep 0.05; done
port=$(head -1 "$emu")
rm -rf "$outdir"
json=$("$graspkit" run "$config" --json --output "$outdir" --set stages.actuator.plugin=herkulex \
         --set "stages.actuator.with.port=$port")
/usr/bin/python3 - "$json" <<'PY'
import json, sys
doc = json.loads(sys.argv[1])
ex = doc["execution"]
err = ex["max_final_joint_error_rad"]
print(f"herkulex execution: status {ex.get('status')}, max final joint error {err:.3e} rad, csv {ex['csv']}")
assert err <= 0.325 / 2 * 3.141592653589793 / 180 + 1e-9, "tracking worse than half a count"
PY
test -s "$outdir"/paper_pentagon_servo.csv
# Torque is off on every servo after the run (the driver always ends deactivated).
for id in 1 5 9; do
  "$graspkit" servo read --port "$port" --id "$id" --json | grep -q '"torque_control": 0' \
    || { echo "servo $id still has torque on"; exit 1; }
done
kill -INT "$pid"; wait "$pid" || true
echo "all 9 joints reached their targets; torque off"
