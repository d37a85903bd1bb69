#!/usr/bin/env bash
# servo_emulate.sh GRASPKIT: `graspkit servo emulate` on a pty, then `servo scan`, `servo move`
# and `servo read` against it, as a user would try the driver without a hand.
set -eu
graspkit=$1
out=$(mktemp); trap 'kill "$pid" 2>/dev/null || true; rm -f "$out"' EXIT
"$graspkit" servo emulate --servos 3 --first-id 4 --no-pacing >"$out" 2>/dev/null &
pid=$!
for _ in $(seq 100); do [ -s "$out" ] && break; sleep 0.05; done
port=$(head -1 "$out")
scan=$("$graspkit" servo scan --port "$port" --to 10)
echo "$scan"
[ "$(grep -c 'DRS-0201' <<<"$scan")" = 3 ] || { echo "expected 3 servos"; exit 1; }
grep -Eq '^ +6  DRS-0201 +512 ' <<<"$scan" || { echo "servo 6 missing"; exit 1; }
"$graspkit" servo move --port "$port" --id 5 --count 600 --playtime 0.1 | tee /dev/stderr | grep -q 'reached 600'
"$graspkit" servo read --port "$port" --id 5 --json | grep -q '"torque_control": 0'
kill -INT "$pid"; wait "$pid"
