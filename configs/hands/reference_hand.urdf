<?xml version="1.0"?>
<!-- graspkit reference hand: 3 fingers x 3 revolute joints (9 DOF), 12 mm hemispherical soft
     fingertips, HerkuleX DRS-0201 servos. Layout, dimensions and limits: docs/hand.md.
     Frames: the palm link's frame is H (origin at the centre of the palm's finger-side face,
     z = palm normal pointing towards the fingers). Each finger i sits on a circle of radius
     0.045 m at angle 0, 120, 240 deg about z; its base_link x points radially outwards.
     Per finger: abduction about z (palm normal), then two flexion joints about -y (positive
     = curling towards the palm centre); at q = 0 the finger points straight along z.
     The tip link's origin is the fingertip (hemisphere) centre. Lengths in m, angles in rad. -->
<robot name="graspkit_reference_hand">
  <link name="palm">
    <visual><origin xyz="0 0 -0.01"/><geometry><cylinder radius="0.06" length="0.02"/></geometry></visual>
    <collision><origin xyz="0 0 -0.01"/><geometry><cylinder radius="0.06" length="0.02"/></geometry></collision>
  </link>

  <!-- finger 1: base at 0 deg on the palm circle -->
  <link name="f1_base_link"/>
  <joint name="f1_base_mount" type="fixed">
    <parent link="palm"/><child link="f1_base_link"/>
    <origin xyz="0.045 0 0" rpy="0 0 0"/>
  </joint>
  <link name="f1_knuckle_link">
    <collision><origin xyz="0 0 0.0075"/><geometry><cylinder radius="0.012" length="0.015"/></geometry></collision>
  </link>
  <joint name="f1_abduction" type="revolute">
    <parent link="f1_base_link"/><child link="f1_knuckle_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-0.785398" upper="0.785398" effort="2.3" velocity="6.0"/>
  </joint>
  <link name="f1_proximal_link">
    <collision><origin xyz="0 0 0.0325"/><geometry><cylinder radius="0.008" length="0.065"/></geometry></collision>
  </link>
  <joint name="f1_flexion1" type="revolute">
    <parent link="f1_knuckle_link"/><child link="f1_proximal_link"/>
    <origin xyz="0 0 0.015" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-0.610865" upper="1.570796" effort="2.3" velocity="6.0"/>
  </joint>
  <link name="f1_distal_link">
    <collision><origin xyz="0 0 0.025"/><geometry><cylinder radius="0.007" length="0.05"/></geometry></collision>
  </link>
  <joint name="f1_flexion2" type="revolute">
    <parent link="f1_proximal_link"/><child link="f1_distal_link"/>
    <origin xyz="0 0 0.065" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-0.349066" upper="1.919862" effort="2.3" velocity="6.0"/>
  </joint>
  <link name="f1_tip_link">
    <collision><geometry><sphere radius="0.012"/></geometry></collision>
  </link>
  <joint name="f1_tip_mount" type="fixed">
    <parent link="f1_distal_link"/><child link="f1_tip_link"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
  </joint>

  <!-- finger 2: base at 120 deg on the palm circle -->
  <link name="f2_base_link"/>
  <joint name="f2_base_mount" type="fixed">
    <parent link="palm"/><child link="f2_base_link"/>
    <origin xyz="-0.0225 0.0389711432 0" rpy="0 0 2.09439510239"/>
  </joint>
  <link name="f2_knuckle_link">
    <collision><origin xyz="0 0 0.0075"/><geometry><cylinder radius="0.012" length="0.015"/></geometry></collision>
  </link>
  <joint name="f2_abduction" type="revolute">
    <parent link="f2_base_link"/><child link="f2_knuckle_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-0.785398" upper="0.785398" effort="2.3" velocity="6.0"/>
  </joint>
  <link name="f2_proximal_link">
    <collision><origin xyz="0 0 0.0325"/><geometry><cylinder radius="0.008" length="0.065"/></geometry></collision>
  </link>
  <joint name="f2_flexion1" type="revolute">
    <parent link="f2_knuckle_link"/><child link="f2_proximal_link"/>
    <origin xyz="0 0 0.015" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-0.610865" upper="1.570796" effort="2.3" velocity="6.0"/>
  </joint>
  <link name="f2_distal_link">
    <collision><origin xyz="0 0 0.025"/><geometry><cylinder radius="0.007" length="0.05"/></geometry></collision>
  </link>
  <joint name="f2_flexion2" type="revolute">
    <parent link="f2_proximal_link"/><child link="f2_distal_link"/>
    <origin xyz="0 0 0.065" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-0.349066" upper="1.919862" effort="2.3" velocity="6.0"/>
  </joint>
  <link name="f2_tip_link">
    <collision><geometry><sphere radius="0.012"/></geometry></collision>
  </link>
  <joint name="f2_tip_mount" type="fixed">
    <parent link="f2_distal_link"/><child link="f2_tip_link"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
  </joint>

  <!-- finger 3: base at 240 deg on the palm circle -->
  <link name="f3_base_link"/>
  <joint name="f3_base_mount" type="fixed">
    <parent link="palm"/><child link="f3_base_link"/>
    <origin xyz="-0.0225 -0.0389711432 0" rpy="0 0 4.18879020479"/>
  </joint>
  <link name="f3_knuckle_link">
    <collision><origin xyz="0 0 0.0075"/><geometry><cylinder radius="0.012" length="0.015"/></geometry></collision>
  </link>
  <joint name="f3_abduction" type="revolute">
    <parent link="f3_base_link"/><child link="f3_knuckle_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-0.785398" upper="0.785398" effort="2.3" velocity="6.0"/>
  </joint>
  <link name="f3_proximal_link">
    <collision><origin xyz="0 0 0.0325"/><geometry><cylinder radius="0.008" length="0.065"/></geometry></collision>
  </link>
  <joint name="f3_flexion1" type="revolute">
    <parent link="f3_knuckle_link"/><child link="f3_proximal_link"/>
    <origin xyz="0 0 0.015" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-0.610865" upper="1.570796" effort="2.3" velocity="6.0"/>
  </joint>
  <link name="f3_distal_link">
    <collision><origin xyz="0 0 0.025"/><geometry><cylinder radius="0.007" length="0.05"/></geometry></collision>
  </link>
  <joint name="f3_flexion2" type="revolute">
    <parent link="f3_proximal_link"/><child link="f3_distal_link"/>
    <origin xyz="0 0 0.065" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-0.349066" upper="1.919862" effort="2.3" velocity="6.0"/>
  </joint>
  <link name="f3_tip_link">
    <collision><geometry><sphere radius="0.012"/></geometry></collision>
  </link>
  <joint name="f3_tip_mount" type="fixed">
    <parent link="f3_distal_link"/><child link="f3_tip_link"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
  </joint>
</robot>
