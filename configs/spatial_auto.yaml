# A spatial grasp chosen and reached end to end (docs/spatial.md, "Reaching"): contacts sampled on
# the shipped 44 x 32 x 80 mm rounded box (configs/objects/rounded_box.stl,
# scripts/make_rounded_box.py), standing on a table at z = 0, scored by min_force +
# ferrari_canny's epsilon; the reference hand's palm searched from any side (approach over the
# sphere, roll, stand-off, every finger-to-contact assignment), IK for every finger, joint
# margin, and FCL collision of every link with the box and the table. The chosen tuple's forces
# are planned for the largest spatial Psi.
#
#   graspkit plan configs/spatial_auto.yaml
#   graspkit run configs/spatial_auto.yaml     # the same, then held/lost in the simulator
#   # another object: only its mesh and mass (and its pose keys when it is not z-up on the table)
#   graspkit plan configs/spatial_auto.yaml --set object.mesh.file=../shared/objects/mug.obj \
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
hand:
  model: hands/reference_hand.yaml
  palm_pose: auto
  support_plane: true
  search_time_limit: 10
stages:
  contacts:
    plugin: surface_sampler
    with: {samples: 150, seed: 1, max_scored: 200, top_k: 3}
    rank:
      forces: {plugin: min_force}
      index:  {plugin: ferrari_canny}
      scalar: epsilon_l1
  forces: {plugin: spatial_max_psi}
  index:  {plugin: spatial_margin}
  ik:     {plugin: analytic}
  # Executed in the simulator on the mesh (docs/spatial.md, "Execution"): the box stands on the
  # table, the fingers close from open over execution.duration, hold 1 s, then lift it 5 cm.
  actuator:
    plugin: sim
    with: {start: approach, support: true, lift_height: 0.05}
