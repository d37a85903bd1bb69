graspkit_manifest: 1
library: x.so
abi: 1
build_tag: t
classes:
  - {name: a, interface: i, version_major: 1, version_minor: 0, parameters: [{name: p, type: double, min: .nan, default: .inf}]}
