# A mesh object with contacts chosen by ContactSelector `force_closure`: a 44 x 32 x 80 mm box
# with 5 mm rounded vertical edges (configs/objects/rounded_box.stl, written by
# scripts/make_rounded_box.py), sliced at grasp.contact_height into its convex outline. The
# rounded corners are polygons whose vertices turn by 15 deg; corner_angle 0.35 rad (20 deg)
# treats them as smooth, so candidates run up to the flat faces' ends.
#
#   graspkit plan configs/rounded_box_auto.yaml
fingertip: {radius: 0.012, stiffness: 4.2e+5}
grasp: {friction: 0.5, f_max: 5.0, phi: 0.25, contact_height: 0.028}
object:
  mass: 0.05
  mesh: {file: objects/rounded_box.stl}
# The reference hand as in configs/paper_pentagon.yaml.
hand:
  model: hands/reference_hand.yaml
  palm_xyz: [0.0, 0.0, 0.145]
  palm_rpy: [3.141592653589793, 0.0, -0.8726646259971648]
stages:
  contacts:
    plugin: force_closure
    with: {spacing: 0.002, top_k: 10}
  forces:   {plugin: pinv_polygon}
  index:    {plugin: contact_margin, with: {samples: 101}}
  ik:       {plugin: analytic}
