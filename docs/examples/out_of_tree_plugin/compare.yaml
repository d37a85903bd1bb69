# The example ForceDistributor against graspkit's built-in least-force planner (min_force, the
# only built-in distributor that takes two contacts), both judged by the example index and by
# ferrari_canny. Run with the example plugins on GRASPKIT_PLUGIN_PATH or installed:
#   graspkit compare compare.yaml
base: two_finger.yaml
variants:
  - {name: uniform, set: {stages.forces.plugin: uniform_forces}}
  - {name: min_force, set: {stages.forces.plugin: min_force}}
problems:
  - base
  - {name: wide, config: two_finger.yaml, set: {stages.contacts.with.points: [[0.03, 0.0], [-0.03, 0.0]]}}
measures:
  - {name: weakest, plugin: min_normal_force}
  - {name: epsilon, plugin: ferrari_canny}
repeats: 1
