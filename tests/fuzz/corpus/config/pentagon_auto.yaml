# The paper's pentagon (configs/paper_pentagon.yaml) with the contacts chosen by graspkit
# instead of taken from the paper: ContactSelector `force_closure` samples candidate contacts
# every 2 mm along the edges, keeps the frictional force-closure triples, ranks them by Psi after
# the paper's planner (pinv_polygon + contact_margin, the default ranking written out below) and
# keeps those the reference hand reaches from the paper config's palm pose (analytic IK).
# docs/contacts.md explains each step and compares the result with the printed contacts.
#
#   graspkit plan configs/pentagon_auto.yaml           # chosen contacts, scores, drop counts
#   graspkit plan configs/pentagon_auto.yaml --json    # the same under "selection"
fingertip: {radius: 0.012, stiffness: 4.2e+5}
grasp: {friction: 0.5, f_max: 5.0, phi: 0.25, contact_height: 0.028}
object:
  # 0.0481 kg, height 0.100 m (Sec. 6).
  mass: 0.0481
  prism:
    height: 0.100
    # Fig. 3 is not in the text: rebuilt from AB = 0.0450, BC = 0.0160, DE = 0.0220,
    # EA = 0.0420 m and the three contacts lying on edges (P2 on AB, P1 on CD, P3 on EA).
    # A = (p2x, p3y); B, E at the printed lengths along AB, EA; C, D where the line through
    # P1 (outward normal -n1) meets the circles (B, 0.016) and (E, 0.022). All residuals are
    # zero (lengths and contact-to-edge distances < 1e-17 m); CD = 0.0361074 m (not printed).
    # Frame: O_obj = centroid of the contact triangle (the printed p_i sum to (2e-5, 0)).
    # Not used here: the rectilinear reading A(-0.0137,0.0193) B(-0.0137,-0.0257)
    # C(0.0023,-0.0257) D(0.0283,-0.0027) E(0.0283,0.0193) (a 42 x 45 mm rectangle with a
    # corner cut off) fits the printed lengths and n1 equally well, but leaves the printed
    # P1 0.660 mm outside face CD; see docs/paper-reproduction.md.
    polygon: [[-0.0137, 0.0193], [-0.0137, -0.0257],
              [0.00227415046091570, -0.0266091298323270],
              [0.0293108655353287, -0.00267676388528312],
              [0.0283, 0.0193]]
# The reference hand (docs/hand.md) above the object, palm normal down (roll pi), yawed -50 deg
# so that finger i reaches Eq. 16 target i with margin to every joint limit.
hand:
  model: hands/reference_hand.yaml
  palm_xyz: [0.0, 0.0, 0.145]
  palm_rpy: [3.141592653589793, 0.0, -0.8726646259971648]
stages:
  contacts:
    plugin: force_closure
    with: {spacing: 0.002, edge_margin: 0.001, top_k: 10, min_separation: 0.005}
    rank:
      forces: {plugin: pinv_polygon}
      index: {plugin: contact_margin, with: {samples: 0}}
      scalar: psi
  forces:   {plugin: pinv_polygon}
  index:    {plugin: contact_margin, with: {samples: 101}}
  ik:       {plugin: analytic}
