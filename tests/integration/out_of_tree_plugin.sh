#!/usr/bin/env bash
# Installs graspkit into a scratch prefix, builds docs/examples/out_of_tree_plugin against it
# with find_package(graspkit), and runs the *installed* graspkit with the example plugin found
# through GRASPKIT_PLUGIN_PATH. Arguments: BUILD_DIR SOURCE_DIR BUILD_TYPE CXX_FLAGS
set -euo pipefail
build_dir=$1; source_dir=$2; build_type=$3; cxx_flags=${4:-}
work="$build_dir/tests/out_of_tree"
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build_dir" --prefix "$work/prefix" > "$work/install.log"
cmake -S "$source_dir/docs/examples/out_of_tree_plugin" -B "$work/build" -G Ninja \
  -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE="$build_type" \
  -DCMAKE_CXX_FLAGS="$cxx_flags" -DCMAKE_MODULE_LINKER_FLAGS="$cxx_flags" > "$work/configure.log"
cmake --build "$work/build" > "$work/build.log"
test -f "$work/build/plugins/uniform_forces.plugin.yaml"

graspkit="$work/prefix/bin/graspkit"
export GRASPKIT_PLUGIN_PATH="$work/build/plugins"
"$graspkit" plugins list | grep -E '^uniform_forces +graspkit.ForceDistributor +2.0 +Same normal force'
"$graspkit" plugins list | grep -E '^fixed +graspkit.ContactSelector'   # from the install prefix
"$graspkit" plugins show fixed | grep -F "$work/prefix/lib"
json=$("$graspkit" plan "$source_dir/docs/examples/out_of_tree_plugin/two_finger.yaml" --json)
grep -F '"method_used": "uniform"' <<<"$json"
grep -F '"feasible": true' <<<"$json"
grep -F "\"library\": \"$work/build/plugins/uniform_forces.so\"" <<<"$json"
echo "out-of-tree plugin: ok"
