<?xml version="1.0"?>
<!-- Franka Emika Panda for HBF Workbench: kinematics from Franka's published modified (Craig) DH
     table, joint limits from the Panda datasheet, coarse capsule/box collision geometry written
     for this project (a capsule is a cylinder plus a sphere on each end). See docs/robots.md. -->
<robot name="panda">
  <link name="panda_link0">
    <collision><origin xyz="0 0 0.11" rpy="0 0 0"/><geometry><cylinder radius="0.075" length="0.12"/></geometry></collision>
    <collision><origin xyz="0 0 0.05" rpy="0 0 0"/><geometry><sphere radius="0.075"/></geometry></collision>
    <collision><origin xyz="0 0 0.17" rpy="0 0 0"/><geometry><sphere radius="0.075"/></geometry></collision>
    <collision><origin xyz="-0.035 0 0.05" rpy="0 1.570796327 0"/><geometry><cylinder radius="0.075" length="0.07"/></geometry></collision>
    <collision><origin xyz="-0.07 0 0.05" rpy="0 0 0"/><geometry><sphere radius="0.075"/></geometry></collision>
    <collision><origin xyz="0 0 0.05" rpy="0 0 0"/><geometry><sphere radius="0.075"/></geometry></collision>
  </link>
  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/><child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link1">
    <collision><origin xyz="0 0 -0.125" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.13"/></geometry></collision>
    <collision><origin xyz="0 0 -0.19" rpy="0 0 0"/><geometry><sphere radius="0.06"/></geometry></collision>
    <collision><origin xyz="0 0 -0.06" rpy="0 0 0"/><geometry><sphere radius="0.06"/></geometry></collision>
  </link>
  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/><child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link2">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.12"/></geometry></collision>
    <collision><origin xyz="0 0 -0.06" rpy="0 0 0"/><geometry><sphere radius="0.06"/></geometry></collision>
    <collision><origin xyz="0 0 0.06" rpy="0 0 0"/><geometry><sphere radius="0.06"/></geometry></collision>
    <collision><origin xyz="0 -0.09 0" rpy="1.570796327 0 0"/><geometry><cylinder radius="0.06" length="0.18"/></geometry></collision>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.06"/></geometry></collision>
    <collision><origin xyz="0 -0.18 0" rpy="0 0 0"/><geometry><sphere radius="0.06"/></geometry></collision>
  </link>
  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2"/><child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link3">
    <collision><origin xyz="0 0 -0.07" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.14"/></geometry></collision>
    <collision><origin xyz="0 0 -0.14" rpy="0 0 0"/><geometry><sphere radius="0.06"/></geometry></collision>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.06"/></geometry></collision>
    <collision><origin xyz="0.04125 0 0" rpy="0 1.570796327 0"/><geometry><cylinder radius="0.055" length="0.0825"/></geometry></collision>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.055"/></geometry></collision>
    <collision><origin xyz="0.0825 0 0" rpy="0 0 0"/><geometry><sphere radius="0.055"/></geometry></collision>
  </link>
  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3"/><child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link4">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.055" length="0.11"/></geometry></collision>
    <collision><origin xyz="0 0 -0.055" rpy="0 0 0"/><geometry><sphere radius="0.055"/></geometry></collision>
    <collision><origin xyz="0 0 0.055" rpy="0 0 0"/><geometry><sphere radius="0.055"/></geometry></collision>
    <collision><origin xyz="-0.04125 0.05 0" rpy="-0.8809962821 -1.570796327 0"/><geometry><cylinder radius="0.055" length="0.1296389216"/></geometry></collision>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.055"/></geometry></collision>
    <collision><origin xyz="-0.0825 0.1 0" rpy="0 0 0"/><geometry><sphere radius="0.055"/></geometry></collision>
  </link>
  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4"/><child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.61" effort="12"/>
  </joint>
  <link name="panda_link5">
    <collision><origin xyz="0 0 -0.22" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.08"/></geometry></collision>
    <collision><origin xyz="0 0 -0.26" rpy="0 0 0"/><geometry><sphere radius="0.06"/></geometry></collision>
    <collision><origin xyz="0 0 -0.18" rpy="0 0 0"/><geometry><sphere radius="0.06"/></geometry></collision>
    <collision><origin xyz="0 0.075 -0.105" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.13"/></geometry></collision>
    <collision><origin xyz="0 0.075 -0.17" rpy="0 0 0"/><geometry><sphere radius="0.04"/></geometry></collision>
    <collision><origin xyz="0 0.075 -0.04" rpy="0 0 0"/><geometry><sphere radius="0.04"/></geometry></collision>
  </link>
  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5"/><child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" velocity="2.61" effort="12"/>
  </joint>
  <link name="panda_link6">
    <collision><origin xyz="0 0 -0.005" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.07"/></geometry></collision>
    <collision><origin xyz="0 0 -0.04" rpy="0 0 0"/><geometry><sphere radius="0.05"/></geometry></collision>
    <collision><origin xyz="0 0 0.03" rpy="0 0 0"/><geometry><sphere radius="0.05"/></geometry></collision>
    <collision><origin xyz="0.044 0 0" rpy="0 1.570796327 0"/><geometry><cylinder radius="0.045" length="0.088"/></geometry></collision>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.045"/></geometry></collision>
    <collision><origin xyz="0.088 0 0" rpy="0 0 0"/><geometry><sphere radius="0.045"/></geometry></collision>
  </link>
  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6"/><child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.61" effort="12"/>
  </joint>
  <link name="panda_link7">
    <collision><origin xyz="0 0 0.03" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.1"/></geometry></collision>
    <collision><origin xyz="0 0 -0.02" rpy="0 0 0"/><geometry><sphere radius="0.045"/></geometry></collision>
    <collision><origin xyz="0 0 0.08" rpy="0 0 0"/><geometry><sphere radius="0.045"/></geometry></collision>
  </link>
  <joint name="panda_joint8" type="fixed"><parent link="panda_link7"/><child link="panda_link8"/><origin xyz="0 0 0.107" rpy="0 0 0"/></joint>
  <link name="panda_link8">
  </link>
  <joint name="panda_hand_joint" type="fixed"><parent link="panda_link8"/><child link="panda_hand"/><origin xyz="0 0 0" rpy="0 0 -0.7853981634"/></joint>
  <link name="panda_hand">
    <collision><origin xyz="0 0 0.03" rpy="0 0 0"/><geometry><box size="0.06 0.2 0.06"/></geometry></collision>
  </link>
  <!-- Fingers fixed fully open (0.04 m each, an 8 cm gap): grasping attaches the object, it is not simulated. -->
  <joint name="panda_finger_joint1" type="fixed"><parent link="panda_hand"/><child link="panda_leftfinger"/><origin xyz="0 0.04 0.0584" rpy="0 0 0"/></joint>
  <link name="panda_leftfinger">
    <collision><origin xyz="0 0.01 0.025" rpy="0 0 0"/><geometry><box size="0.02 0.02 0.05"/></geometry></collision>
  </link>
  <joint name="panda_finger_joint2" type="fixed"><parent link="panda_hand"/><child link="panda_rightfinger"/><origin xyz="0 -0.04 0.0584" rpy="0 0 0"/></joint>
  <link name="panda_rightfinger">
    <collision><origin xyz="0 -0.01 0.025" rpy="0 0 0"/><geometry><box size="0.02 0.02 0.05"/></geometry></collision>
  </link>
  <!-- Tool centre point: midway between the fingertips, z along the approach direction. -->
  <joint name="panda_tcp_joint" type="fixed"><parent link="panda_hand"/><child link="tcp"/><origin xyz="0 0 0.1034" rpy="0 0 0"/></joint>
  <link name="tcp"/>
  <!-- Collision pairs that touch by construction (as the SRDF element): the wrist capsules overlap. -->
  <disable_collisions link1="panda_link5" link2="panda_link7"/>
  <disable_collisions link1="panda_link6" link2="panda_link8"/>
  <disable_collisions link1="panda_link6" link2="panda_hand"/>
</robot>
