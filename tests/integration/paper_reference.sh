#!/usr/bin/env bash
# Plans the paper's example with graspkit and checks every number against the independent
# numpy calculation (tests/reference/paper_pentagon_reference.py) to 1e-9 relative.
#   paper_reference.sh GRASPKIT SOURCE_DIR eq15|eq16
set -euo pipefail
graspkit=$1; source_dir=$2; mode=$3
set_args=()
[ "$mode" = eq15 ] && set_args=(--set stages.forces.with.maximize_psi=false)
json=$(mktemp)
trap 'rm -f "$json"' EXIT
"$graspkit" plan "$source_dir/configs/paper_pentagon.yaml" --json "${set_args[@]}" > "$json"
/usr/bin/python3 "$source_dir/tests/reference/paper_pentagon_reference.py" --mode "$mode" --check "$json"
