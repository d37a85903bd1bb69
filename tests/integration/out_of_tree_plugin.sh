#!/usr/bin/env bash
# Installs graspkit into a scratch prefix, builds docs/examples/out_of_tree_plugin against it
# with find_package(graspkit) (yaml-cpp hidden: a plugin needs Eigen alone), runs the *installed*
# graspkit with the example plugins found through GRASPKIT_PLUGIN_PATH, then installs them with
# the documented GRASPKIT_INSTALL_PLUGIN_DIR and runs again without it, and compares the example
# planner with the built-in min_force (the statistics in summary.json checked). Last, a Debug
# configure must stop with the build-tag advice. Arguments: BUILD_DIR SOURCE_DIR BUILD_TYPE CXX_FLAGS
set -euo pipefail
build_dir=$1; source_dir=$2; build_type=$3; cxx_flags=${4:-}
example="$source_dir/docs/examples/out_of_tree_plugin"
work="$build_dir/tests/out_of_tree"
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build_dir" --prefix "$work/prefix" > "$work/install.log"
test -f "$work/prefix/include/graspkit/mechanics/spatial_contacts.hpp"
test -f "$work/prefix/include/graspkit/sdk_version.hpp"
# The installed headers compile together with only the prefix and Eigen as include folders.
(cd "$work/prefix/include" && find graspkit -name '*.hpp' | sort | sed 's/.*/#include <&>/') \
  > "$work/all_headers.cpp"
"${CXX:-c++}" -std=c++20 -fsyntax-only -Wall -Wextra -Wpedantic -Werror -I "$work/prefix/include" \
  $(pkg-config --cflags eigen3) "$work/all_headers.cpp"
cmake -S "$example" -B "$work/build" -G Ninja \
  -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE="$build_type" \
  -DCMAKE_DISABLE_FIND_PACKAGE_yaml-cpp=ON -DCMAKE_EXPORT_COMPILE_COMMANDS=ON \
  -DCMAKE_CXX_FLAGS="$cxx_flags" -DCMAKE_MODULE_LINKER_FLAGS="$cxx_flags" > "$work/configure.log"
# graspkit_add_plugin gives the project's warnings by default
grep -E 'uniform_forces\.cpp' "$work/build/compile_commands.json" >/dev/null
grep -E '"command": .*-Wall -Wextra -Wpedantic.*min_normal_force\.cpp' \
  "$work/build/compile_commands.json" >/dev/null
cmake --build "$work/build" > "$work/build.log"
test -f "$work/build/plugins/uniform_forces.plugin.yaml"
test -f "$work/build/plugins/min_normal_force.plugin.yaml"

graspkit="$work/prefix/bin/graspkit"
plan_checks() {  # $1: folder the example libraries are loaded from
  local json
  json=$("$graspkit" plan "$example/two_finger.yaml" --json)
  grep -F '"method_used": "uniform"' <<<"$json"
  grep -F '"feasible": true' <<<"$json"
  grep -F "\"library\": \"$1/uniform_forces.so\"" <<<"$json"
  grep -F "\"library\": \"$1/min_normal_force.so\"" <<<"$json"
  grep -E '"min_normal_force": 3(\.0)?,?$' <<<"$json"
  # Its declared outputs (kOutputs) give the units in the plan's JSON.
  grep -F '"primary_better": "larger"' <<<"$json"
  python3 -c 'import json,sys; u = json.load(sys.stdin)["index"]["units"]; \
assert u == {"min_normal_force": "N", "weakest_finger": "1", "normal_force": "N"}, u' <<<"$json"
}
export GRASPKIT_PLUGIN_PATH="$work/build/plugins"
"$graspkit" plugins list | grep -E '^uniform_forces +graspkit.ForceDistributor +2.0 +Same normal force'
"$graspkit" plugins list | grep -E '^min_normal_force +graspkit.IndexEvaluator +1.2 '
"$graspkit" plugins show min_normal_force | grep -E '^  min_normal_force +scalar +N +primary, larger'
grep -F 'abi: 2' "$work/build/plugins/min_normal_force.plugin.yaml"     # declares outputs
grep -F 'abi: 1' "$work/build/plugins/uniform_forces.plugin.yaml"       # declares none
"$graspkit" plugins list | grep -E '^fixed +graspkit.ContactSelector'   # from the install prefix
"$graspkit" plugins show fixed | grep -F "$work/prefix/lib"
plan_checks "$work/build/plugins"
# An infeasible result from the plugin is reported with its reason, not as a feasible plan.
json=$("$graspkit" plan "$example/two_finger.yaml" --set stages.forces.with.force=6 --json || true)
grep -F '"feasible": false' <<<"$json"
grep -F 'force exceeds grasp.f_max' <<<"$json"

# The documented install line: beside the built-in plugins, found with no search path at all.
installed="$work/prefix/lib/graspkit/plugins"
grep -F "\"$installed\"" "$work/build/cmake_install.cmake" >/dev/null  # never outside the prefix
cmake --install "$work/build" > "$work/install_plugins.log"
export GRASPKIT_PLUGIN_PATH=
test -f "$installed/uniform_forces.so"
"$graspkit" plugins show uniform_forces | grep -F "$installed/uniform_forces.so"
plan_checks "$installed"

# Compared against the built-in least-force planner, judged by the example index: the test reads
# the comparison's statistics. Independent values: uniform_forces presses both fingertips with
# two_finger.yaml's force, 3 N; min_force's least total force without gravity puts each at its
# n_min, 0.01 N (min_force's default); epsilon depends on the contacts only, so it is the same.
"$graspkit" compare "$example/compare.yaml" --output "$work/compare" --quiet --threads 1 \
  > "$work/compare.log"
python3 - "$work/compare/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
m = {x["name"]: x for x in s["measures"]}
weakest, eps = m["weakest"]["summary"], m["epsilon"]["summary"]
assert m["weakest"]["common_count"] == 2, m["weakest"]
assert all(s["stats"][v]["planned"] == 2 for v in ("uniform", "min_force")), s["stats"]
assert weakest["uniform"]["median"] == 3.0, weakest
assert abs(weakest["min_force"]["median"] - 0.01) < 1e-6, weakest
assert eps["uniform"]["median"] > 0 and eps["uniform"]["median"] == eps["min_force"]["median"], eps
assert m["weakest"]["primary_unit"] == "N", m["weakest"]
assert m["epsilon"]["primary_unit"] == "1", m["epsilon"]
print("compare statistics: ok")
PY

# A Debug plugin against an NDEBUG graspkit (or the reverse) stops at configure time and says
# what to do, instead of failing the loader's build-tag check later.
if grep -q 'GRASPKIT_BUILT_WITH_NDEBUG ON' "$work/prefix/lib/cmake/graspkit/graspkitConfig.cmake"; then
  other_type=Debug; advice='Define NDEBUG .* or build RelWithDebInfo/Release, or build graspkit in Debug'
else
  other_type=Release; advice='Build the plugin in Debug too'
fi
if cmake -S "$example" -B "$work/debug" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" \
     -DCMAKE_BUILD_TYPE=$other_type > "$work/debug.log" 2>&1; then
  echo "a $other_type plugin build configured against this graspkit" >&2; exit 1
fi
tr -s ' \n' ' ' < "$work/debug.log" | grep -E "$advice"
echo "out-of-tree plugin: ok"
