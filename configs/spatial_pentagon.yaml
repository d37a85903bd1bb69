# The paper's worked example (Baba et al., Sec. 6; configs/paper_pentagon.yaml) as a spatial
# problem (docs/spatial.md): the same prism, the printed contacts at z = 0.028 m, but in 3-D
# with gravity on the 0.0481 kg prism, soft-finger torsion and the index averaged over
# rotations about x, y and z.
#
#   graspkit plan configs/spatial_pentagon.yaml
#   graspkit plan configs/spatial_pentagon.yaml --set stages.forces.plugin=min_force
#   graspkit plan configs/spatial_pentagon.yaml --set stages.forces.plugin=ipopt_max_psi
#   # the planar limit: the paper's Eq. (16) Psi, 1.840686e-3 m rad
#   graspkit plan configs/spatial_pentagon.yaml --set grasp.gravity=[0,0,0] \
#       --set grasp.rotation_axes=[z] --set grasp.torsion=none
fingertip: {radius: 0.012, stiffness: 4.2e+5}
grasp:
  model: spatial
  friction: 0.5
  f_max: 5.0
  phi: 0.25
  gravity: [0.0, 0.0, -9.81]   # m/s^2 in the object frame: the prism stands upright
  torsion: soft                # the pressed disc resists a moment about the normal
  rotation_axes: [x, y, z]     # the index averages rotation errors about these axes
object:
  mass: 0.0481
  prism:
    height: 0.100
    # The paper's pentagon as rebuilt in configs/paper_pentagon.yaml.
    polygon: [[-0.0137, 0.0193], [-0.0137, -0.0257],
              [0.00227415046091570, -0.0266091298323270],
              [0.0293108655353287, -0.00267676388528312],
              [0.0283, 0.0193]]
hand:
  model: hands/reference_hand.yaml
  palm_xyz: [0.0, 0.0, 0.145]
  palm_rpy: [3.141592653589793, 0.0, -0.8726646259971648]
stages:
  contacts: {plugin: fixed, with: {points: [[0.0120, -0.0180, 0.028], [-0.0137, -0.00130, 0.028], [0.00172, 0.0193, 0.028]], normals: [[-0.663, 0.749, 0.0], [1.0, 0.0, 0.0], [0.0, -1.0, 0.0]]}}
  forces:   {plugin: spatial_max_psi}
  index:    {plugin: spatial_margin}
  ik:       {plugin: analytic}
  actuator: {plugin: sim}
