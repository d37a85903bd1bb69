# Two opposed fingertips on a 40 mm wide object, pressed with the example plugins' forces and
# scored by the example index.
grasp: {f_max: 5.0, contact_height: 0.02}
stages:
  contacts:
    plugin: fixed
    with:
      points: [[0.02, 0.0], [-0.02, 0.0]]
      normals: [[-1, 0], [1, 0]]
  forces:
    plugin: uniform_forces
    with: {force: 3.0}
  index:
    plugin: min_normal_force
