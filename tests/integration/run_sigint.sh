#!/usr/bin/env bash
# run_sigint.sh GRASPKIT CONFIG OUTDIR: Ctrl-C (SIGINT) during `graspkit run` stops it cleanly:
# exit 130, the summary says interrupted, the files are written.
set -u
graspkit=$1; config=$2; out=$3
rm -rf "$out"
# A 600 s hold (several seconds of computing): the signal arrives during the execution loop.
"$graspkit" run "$config" --json --output "$out" --set stages.actuator.with.hold_time=600 \
  --set execution.timeout=1000 > "$out.json" 2> "$out.err" &
pid=$!
# The handler is installed when the execution starts, after planning (a few seconds under ASan
# on a loaded machine): a background job started by a script ignores SIGINT until then, so
# wait for the run's folder (made just before the execution) and repeat the signal until the
# run ends (the handler takes any number of them).
for _ in $(seq 600); do [ -d "$out" ] && break; sleep 0.1; done
for _ in $(seq 120); do
  kill -INT "$pid" 2>/dev/null || break
  sleep 0.5
  kill -0 "$pid" 2>/dev/null || break
done
wait "$pid"; code=$?
cat "$out.err"
if [ "$code" != 130 ]; then echo "exit code $code, expected 130" >&2; exit 1; fi
grep -q '"interrupted": true' "$out.json" || { echo "no \"interrupted\": true in the output" >&2; exit 1; }
grep -q 'the actuator was deactivated' "$out.json" || { echo "no deactivation in the reason" >&2; exit 1; }
stem=$(basename "$config" .yaml)
[ -s "$out/$stem-run.json" ] || { echo "$out/$stem-run.json not written" >&2; exit 1; }
echo "interrupted cleanly (exit 130)"
