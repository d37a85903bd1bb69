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
sleep 1
kill -INT "$pid"
wait "$pid"; code=$?
cat "$out.err"
if [ "$code" != 130 ]; then echo "exit code $code, expected 130" >&2; exit 1; fi
grep -q '"interrupted": true' "$out.json" || { echo "no \"interrupted\": true in the output" >&2; exit 1; }
grep -q 'the actuator was deactivated' "$out.json" || { echo "no deactivation in the reason" >&2; exit 1; }
stem=$(basename "$config" .yaml)
[ -s "$out/$stem-run.json" ] || { echo "$out/$stem-run.json not written" >&2; exit 1; }
echo "interrupted cleanly (exit 130)"
