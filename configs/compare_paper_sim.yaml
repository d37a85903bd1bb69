# The headline comparison with the simulator (docs/comparison.md): the same five planners, each
# plan executed 10 times in the `sim` actuator with the object displaced by a sampled pose error
# (the same errors for every planner), then lifted. Random problems keep the reference hand and
# search its palm pose, since a plan needs joint targets to be simulated. About 5 minutes on
# 2 cores.
#
#   graspkit compare configs/compare_paper_sim.yaml
#   graspkit compare configs/compare_paper_sim.yaml --set simulate.plugin=mujoco   # in MuJoCo
base: paper_pentagon.yaml
variants:
  - {name: eq15, set: {stages.forces: {plugin: pinv_polygon, with: {maximize_psi: false}}}}
  - {name: eq16, set: {stages.forces: {plugin: pinv_polygon, with: {maximize_psi: true}}}}
  - {name: ipopt, set: {stages.forces.plugin: ipopt_max_psi}}
  - {name: nlopt, set: {stages.forces.plugin: nlopt_max_psi}}
  - {name: exact, set: {stages.forces.plugin: exact_max_psi}}
problems:
  - base
  - random_planar: {count: 200, seed: 1, hand: true}
# The Monte-Carlo measure samples the same bounds as the simulation: 4 mm, and rotations within
# grasp.phi (0.25 rad).
measures:
  - {name: psi, plugin: contact_margin, with: {samples: 101}}
  - {name: epsilon, plugin: ferrari_canny}
  - {name: kept, plugin: monte_carlo_contact, with: {samples: 10000, max_translation: 0.004}}
simulate:
  plugin: sim   # the Actuator that simulates: sim or mujoco (the same parameters below)
  samples: 10
  max_translation: 0.004
  max_rotation: 0.25
  with: {hold_time: 0.5, lift_height: 0.03}
repeats: 1
curves: paper_pentagon
