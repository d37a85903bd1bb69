#!/usr/bin/env bash
# run_determinism.sh GRASPKIT CONFIG OUTDIR: the same config run twice writes the same CSV bytes.
set -eu
graspkit=$1; config=$2; out=$3
rm -rf "$out"
for k in a b; do
  "$graspkit" run "$config" --output "$out/$k" \
    --set "stages.actuator.with.initial_offset=[0.001,0.001,0]" \
    --set "stages.actuator.with.initial_rotation=[0,0,-0.1]" \
    --set stages.actuator.with.hold_time=0.3 > /dev/null
done
stem=$(basename "$config" .yaml)
cmp "$out/a/$stem-sim.csv" "$out/b/$stem-sim.csv"
lines=$(wc -l < "$out/a/$stem-sim.csv")
[ "$lines" -gt 100 ] || { echo "only $lines lines in the CSV" >&2; exit 1; }
echo "same CSV bytes ($lines lines)"
