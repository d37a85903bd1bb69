# The headline comparison (docs/comparison.md): the paper's planner with Eq. 15's and Eq. 16's
# choice of forces against three planners that maximise Psi directly, on the paper's pentagon
# and on 200 generated force-closure problems.
#
#   graspkit compare configs/compare_paper.yaml                     # ~1000 plans, no simulation
#   graspkit compare configs/compare_paper.yaml --set simulate.samples=10 --set problems[1]...
#   scripts/plot compare results/compare-compare_paper-<time>/
#
# Every variant starts from the base pipeline config; `set:` holds --set style overrides.
base: paper_pentagon.yaml
variants:
  - {name: eq15, set: {stages.forces: {plugin: pinv_polygon, with: {maximize_psi: false}}}}
  - {name: eq16, set: {stages.forces: {plugin: pinv_polygon, with: {maximize_psi: true}}}}
  - {name: ipopt, set: {stages.forces.plugin: ipopt_max_psi}}
  - {name: nlopt, set: {stages.forces.plugin: nlopt_max_psi}}
  - {name: exact, set: {stages.forces.plugin: exact_max_psi}}
problems:
  - base                                   # the paper's pentagon and printed contacts (Sec. 6)
  - random_planar: {count: 200, seed: 1}   # planner only: no hand, ik or actuator
# Every plan is judged by the same index plugins, whatever its own index stage is. The
# Monte-Carlo seed is fixed, so every plan meets the same sampled pose errors.
measures:
  - {name: psi, plugin: contact_margin, with: {samples: 101}}
  - {name: epsilon, plugin: ferrari_canny}
  - {name: kept, plugin: monte_carlo_contact, with: {samples: 10000, max_translation: 0.004}}
# Contact-kept rate at several translation bounds (rotation grasp.phi), for the kept-vs-error plot.
error_sweep: {translations: [0.001, 0.002, 0.004, 0.008], samples: 2000}
# Simulated executions per plan (0: off). A plan needs joint targets to be simulated, so only
# problems with a hand are (the base problem here; see docs/comparison.md for random problems
# with a hand).
simulate:
  samples: 0
  max_translation: 0.004
  max_rotation: 0.1
  with: {hold_time: 0.5, lift_height: 0.03}
repeats: 3
curves: paper_pentagon
