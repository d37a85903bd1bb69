#!/usr/bin/env bash
# servo_read_failures.sh GRASPKIT (issue 14): a servo that answers STAT but not its reads is an
# error (exit 3, the JSON lists the failed reads), not "count -1 angle nan torque ?" and exit 0;
# a healthy servo's read shows the emulator's realistic values (stray position bits masked, a
# room-temperature raw value).
set -u
graspkit=$1
fail() { echo "servo_read_failures: $*" >&2; exit 1; }
out=$(mktemp); trap 'kill "$pid" 2>/dev/null || true; rm -f "$out"' EXIT
"$graspkit" servo emulate --servos 2 --no-pacing --faults 2:stat_only >"$out" 2>/dev/null &
pid=$!
for _ in $(seq 100); do [ -s "$out" ] && break; sleep 0.05; done
port=$(head -1 "$out")
json=$("$graspkit" servo read --port "$port" --id 2 --json --retries 0 2>/tmp/servo_read_err.$$); code=$?
[ "$code" = 3 ] || fail "read of a servo without read answers exited $code, expected 3"
grep -q "servo 2 answered STAT but not: EEP_READ 0-1 (model number); RAM_READ 48-59" /tmp/servo_read_err.$$ \
  || fail "message: $(cat /tmp/servo_read_err.$$)"
/usr/bin/python3 -c 'import json,sys; d=json.loads(sys.argv[1]); assert len(d["failed_reads"]) == 2, d' "$json" \
  || fail "JSON: $json"
text=$("$graspkit" servo read --port "$port" --id 2 --retries 0 2>/dev/null); code=$?
[ "$code" = 3 ] || fail "text read exited $code, expected 3"
grep -q "count -1\|nan" <<<"$text" && fail "half a reading printed: $text"
good=$("$graspkit" servo read --port "$port" --id 1 --json) || fail "healthy servo read failed"
/usr/bin/python3 - "$good" <<'PY' || fail "healthy servo: $good"
import json, sys
d = json.loads(sys.argv[1])
assert d["position_count"] == 512, d["position_count"]   # raw 0x6200: bits 0x6000 masked
assert d["failed_reads"] == [], d["failed_reads"]
assert 0x60 <= d["temperature_raw"] <= 0x80, d["temperature_raw"]  # about room temperature
PY
rm -f /tmp/servo_read_err.$$
kill -INT "$pid"; wait "$pid"
echo "failed reads are errors; healthy reads are realistic"
