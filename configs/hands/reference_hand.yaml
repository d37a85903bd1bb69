# The graspkit reference hand (docs/hand.md): 3 fingers x 3 revolute joints, 12 mm hemispherical
# soft fingertips (k_e = 4.2e5 N/m^2, paper Eq. 1), HerkuleX DRS-0201 servos on one serial line.
# Read by graspkit::kinematics::load_hand; paths are relative to this file.
#
# Per finger: the chain base_link -> tip_link in the URDF (the tip link's origin is the fingertip
# centre), the fingertip model, the preferred posture (rad, one per joint: abduction, flexion1,
# flexion2; IK uses it to choose among branches), and one servo per joint in chain order.
# Servo command: count = center_count + direction * (q - offset) * counts_per_rad, clamped to
# [min_count, max_count]; the servo limits below equal the URDF joint limits (rad).
name: reference_hand
urdf: reference_hand.urdf
palm_link: palm
servo_model:
  # DRS-0101/0201: 0..1023, 0.325 deg/count, centre 512, factory limits 21..1002 (+-159.6 deg).
  model: DRS-0201
  counts_per_rad: 176.2947   # 180 / (pi * 0.325)
  center_count: 512
  min_count: 21
  max_count: 1002
fingers:
  - name: f1
    base_link: f1_base_link
    tip_link: f1_tip_link
    tip_radius: 0.012
    tip_stiffness: 4.2e+5
    preferred_posture: [0.0, -0.2, 0.9]
    servos:
      - {joint: f1_abduction, id: 1, offset: 0.0, direction: 1, lower: -0.785398, upper: 0.785398}
      - {joint: f1_flexion1, id: 2, offset: 0.0, direction: 1, lower: -0.610865, upper: 1.570796}
      - {joint: f1_flexion2, id: 3, offset: 0.0, direction: -1, lower: -0.349066, upper: 1.919862}
  - name: f2
    base_link: f2_base_link
    tip_link: f2_tip_link
    tip_radius: 0.012
    tip_stiffness: 4.2e+5
    preferred_posture: [0.0, -0.2, 0.9]
    servos:
      - {joint: f2_abduction, id: 4, offset: 0.0, direction: 1, lower: -0.785398, upper: 0.785398}
      - {joint: f2_flexion1, id: 5, offset: 0.0, direction: 1, lower: -0.610865, upper: 1.570796}
      - {joint: f2_flexion2, id: 6, offset: 0.0, direction: -1, lower: -0.349066, upper: 1.919862}
  - name: f3
    base_link: f3_base_link
    tip_link: f3_tip_link
    tip_radius: 0.012
    tip_stiffness: 4.2e+5
    preferred_posture: [0.0, -0.2, 0.9]
    servos:
      - {joint: f3_abduction, id: 7, offset: 0.0, direction: 1, lower: -0.785398, upper: 0.785398}
      - {joint: f3_flexion1, id: 8, offset: 0.0, direction: 1, lower: -0.610865, upper: 1.570796}
      - {joint: f3_flexion2, id: 9, offset: 0.0, direction: -1, lower: -0.349066, upper: 1.919862}
