# Force planners and selector rankings compared over the five YCB scans in ../shared/objects
# (docs/comparison.md, "Over a set of objects"): each object is configs/spatial_auto.yaml with
# its mesh and its YCB mass (kg, from the YCB object list), contacts sampled on the scan, the
# reference hand's palm searched from any side, standing on the table.
#   graspkit compare configs/compare_ycb.yaml --output results/ycb   # ~9 s on 2 cores (2026-12-21)
#   scripts/plot success results/ycb        # planned / reachable / feasible / held per object and variant
# The palm search is the slow part (docs/spatial.md, "Numbers"): an unreachable candidate costs
# the selector seconds on a 16k-triangle scan. So every cell has a budget: hand.search_time_limit
# (30 s here, 10 s in spatial_auto.yaml) bounds the selector's palm checks, and top_k 1 stops the
# selector at the first reachable candidate. A budget that ends the search leaves the best found
# so far (none: not planned), so the reachable counts can depend on the machine's load.
# Mesh paths are relative to this file: ../../shared is the shared folder beside the checkout.
base: spatial_auto.yaml
variants:
  # With the hand: the selector returns only tuples it can reach, so planned = reachable here.
  # Its ranking (min_force + epsilon) does not depend on the forces stage: the two planners get
  # the same contacts and differ in the forces (and, in simulation, in what holds).
  - {name: max_psi, set: {stages.forces.plugin: spatial_max_psi}}
  - {name: min_force, set: {stages.forces.plugin: min_force}}
  # Without the hand (planning only, no palm search): what the planners and the selector's two
  # rankings give on each scan when reaching is left out.
  - {name: max_psi_free, set: {stages.forces.plugin: spatial_max_psi, hand: null, stages.ik: null, stages.actuator: null}}
  - {name: min_force_free, set: {stages.forces.plugin: min_force, hand: null, stages.ik: null, stages.actuator: null}}
  - name: rank_psi_free
    set:
      stages.forces.plugin: spatial_max_psi
      stages.contacts.rank: {forces: {plugin: spatial_max_psi}, index: {plugin: spatial_margin}, scalar: psi}
      hand: null
      stages.ik: null
      stages.actuator: null
problems:
  - {name: cracker_box, mesh: ../../shared/objects/cracker_box.obj, mass: 0.411, set: &budget {hand.search_time_limit: 30, stages.contacts.with.top_k: 1}}
  - {name: mustard_bottle, mesh: ../../shared/objects/mustard_bottle.stl, mass: 0.603, set: *budget}
  - {name: mug, mesh: ../../shared/objects/mug.obj, mass: 0.118, set: *budget}
  - {name: banana, mesh: ../../shared/objects/banana.ply, mass: 0.066, set: *budget}
  - {name: power_drill, mesh: ../../shared/objects/power_drill.stl, mass: 0.895, set: *budget}
# Each reachable plan executed once in the `sim` actuator as `graspkit run` executes it (the
# base config's actuator: the fingers close from a pre-grasp, the object on the table, a 5 cm
# lift): no pose error, so `held` is the lift's verdict.
simulate: {samples: 1, max_translation: 0, max_rotation: 0}
measures:
  - {name: psi, plugin: spatial_margin}
  - {name: epsilon, plugin: ferrari_canny}
curves: null
# Each variant's own planned problems: the variants with the hand may plan none of them, so the
# common subset (the default) would be empty.
statistics: per_variant
