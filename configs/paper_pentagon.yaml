# The worked example of Baba et al., "Robust Grasping Based on Joint Angle Control by a
# Multi-Fingered Hand", Sec. 6 (K. Baba, T. Tsuji, A. Kawamura, Y. Pyo, K. Tahara, K. Harada,
# T. Hasegawa, R. Kurazume; in Japanese; a copy is in ../shared/paper/ beside the project root).
# Derivations, residuals and the digit-by-digit comparison with Eqs. (15)/(16):
# docs/paper-reproduction.md; independent numbers: tests/reference/paper_pentagon_reference.py.
#
#   graspkit plan configs/paper_pentagon.yaml --json                                   -> Eq. (16)
#   graspkit plan configs/paper_pentagon.yaml --json --set stages.forces.with.maximize_psi=false
#                                                                                      -> Eq. (15)
#
# fingertip.radius     r = 12 mm (Sec. 3, hemispherical soft fingertip)
# fingertip.stiffness  k_e = 4.20e5 N/m^2 (Sec. 3, Eq. 1, measured, printed as "~4.20e5");
#                      written 4.2e+5 so that YAML 1.1 readers (PyYAML) also see a float
# grasp.friction       mu_0 = 0.5 (Sec. 6.1)
# grasp.f_max          5.0 N, the largest normal force n_i (Sec. 6.1)
# grasp.phi            0.25 rad, range of theta_obj in Eq. (11) (Sec. 6.1)
# grasp.contact_height 0.0280 m, z of every contact above the base (Sec. 6.2)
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
  # Contacts and normals exactly as printed in Sec. 6.1 (normals point from the fingertip
  # into the object; |n1| = 1.000285 as printed, the planner normalizes it).
  contacts: {plugin: fixed, with: {points: [[0.0120, -0.0180], [-0.0137, -0.00130], [0.00172, 0.0193]], normals: [[-0.663, 0.749], [1.0, 0.0], [0.0, -1.0]]}}
  # Eqs. (5)-(8) with the 4 rows of Eq. (14) (-> Eq. 16): pinv_polygon's defaults are
  # maximize_psi: true, fallback: balance; --set stages.forces.with.maximize_psi=false gives
  # Eq. (15). No `with:` block here, so that --set stages.forces.plugin=exact_max_psi (or
  # ipopt_max_psi, nlopt_max_psi) runs the same problem with another planner's defaults.
  forces:   {plugin: pinv_polygon}
  # Eqs. (10)-(11); 101 samples of theta in [-phi, phi] for the Fig. 5 curves.
  index:    {plugin: contact_margin, with: {samples: 101}}
  # Fingertip targets -> joint angles (closed form for the reference finger).
  ik:       {plugin: analytic}
  # `graspkit run` executes the joint targets here: the soft-fingertip simulation (Sec. 6.2,
  # docs/simulation.md). The fingertips start at the targets and the object at the plan's pose;
  # --set stages.actuator.with.initial_offset=[0.001,0.001,0] and
  # --set stages.actuator.with.initial_rotation=[0,0,-0.1] give Fig. 6's second case,
  # --set stages.actuator.with.lift_height=0.05 the lift of Sec. 6.3. `graspkit plan` only
  # validates this stage.
  actuator: {plugin: sim}
