# Contacts chosen on a mesh's surface for a spatial problem (docs/spatial.md, "Contact selection
# on surfaces"): ContactSelector `surface_sampler` on the 44 x 32 x 80 mm box with 5 mm rounded
# vertical edges (configs/objects/rounded_box.stl, scripts/make_rounded_box.py), gravity on,
# soft-finger torsion. Candidate tuples are scored by min_force + ferrari_canny's epsilon (the
# classic pair); the chosen tuple's forces are planned for the largest spatial Psi. No hand:
# reaching the contacts (palm search) is not part of this selector.
#
#   graspkit plan configs/spatial_surface.yaml
#   graspkit plan configs/spatial_surface.yaml --set stages.contacts.rank.forces.plugin=spatial_max_psi \
#       --set stages.contacts.rank.index.plugin=spatial_margin --set stages.contacts.rank.scalar=psi
#   # another object: only its mesh and mass (and its pose keys when it is not z-up on the table)
#   graspkit plan configs/spatial_surface.yaml --set object.mesh.file=../shared/objects/mug.obj \
#       --set object.mass=0.118
fingertip: {radius: 0.012, stiffness: 4.2e+5}
grasp:
  model: spatial
  friction: 0.5
  f_max: 5.0
  phi: 0.25
  gravity: [0.0, 0.0, -9.81]
  torsion: soft
  rotation_axes: [x, y, z]
object:
  mass: 0.05
  mesh: {file: objects/rounded_box.stl}
stages:
  contacts:
    plugin: surface_sampler
    with: {samples: 150, seed: 1, max_scored: 200, top_k: 5}
    rank:
      forces: {plugin: min_force}
      index:  {plugin: ferrari_canny}
      scalar: epsilon_l1
  forces: {plugin: spatial_max_psi}
  index:  {plugin: spatial_margin}
