# Spatial planners compared (docs/spatial.md): the largest spatial Psi (barrier and Ipopt) against the least total
# force (min_force, the Buss/Boyd grasp-force optimisation) on the paper's prism as a spatial
# problem and on random holdable prisms with gravity and soft torsion.
#   graspkit compare configs/compare_spatial.yaml
base: spatial_pentagon.yaml
variants:
  - {name: max_psi, set: {stages.forces.plugin: spatial_max_psi}}
  - {name: ipopt, set: {stages.forces.plugin: ipopt_max_psi}}
  - {name: min_force, set: {stages.forces.plugin: min_force}}
problems:
  - {name: spatial_pentagon, config: spatial_pentagon.yaml, set: {hand: null, stages.ik: null, stages.actuator: null}}
  - random_spatial: {count: 100, seed: 1}
measures:
  - {name: psi, plugin: spatial_margin}
repeats: 1
