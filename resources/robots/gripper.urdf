<?xml version="1.0"?>
<!-- Floating parallel-jaw gripper for HBF Workbench: prismatic x, y, z and a revolute yaw about z,
     pointing down (approach along world -z). A palm and two fingers, all boxes; the fingers are fixed
     open with a 0.10 m gap (grasping attaches the object). The tcp frame sits between the fingertips
     with its z axis along the approach (down) and its y axis across the gap, as on the Panda's hand.
     See docs/robots.md. -->
<robot name="gripper">
  <link name="base"/>
  <joint name="x" type="prismatic">
    <parent link="base"/><child link="carriage_x"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.0" upper="2.0" velocity="0.5" effort="100"/>
  </joint>
  <link name="carriage_x"/>
  <joint name="y" type="prismatic">
    <parent link="carriage_x"/><child link="carriage_y"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" velocity="0.5" effort="100"/>
  </joint>
  <link name="carriage_y"/>
  <joint name="z" type="prismatic">
    <parent link="carriage_y"/><child link="carriage_z"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="1.5" velocity="0.5" effort="100"/>
  </joint>
  <link name="carriage_z"/>
  <joint name="yaw" type="revolute">
    <parent link="carriage_z"/><child link="palm"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159265359" upper="3.14159265359" velocity="1.5" effort="100"/>
  </joint>
  <!-- Palm frame: origin at the fingertips' lower ends; fingers 0.11 m long, palm above them. -->
  <link name="palm">
    <collision>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><box size="0.04 0.14 0.03"/></geometry>
    </collision>
  </link>
  <joint name="left_finger_joint" type="fixed">
    <parent link="palm"/><child link="left_finger"/>
    <origin xyz="0 0.06 0.055" rpy="0 0 0"/>
  </joint>
  <link name="left_finger">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.03 0.02 0.11"/></geometry>
    </collision>
  </link>
  <joint name="right_finger_joint" type="fixed">
    <parent link="palm"/><child link="right_finger"/>
    <origin xyz="0 -0.06 0.055" rpy="0 0 0"/>
  </joint>
  <link name="right_finger">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.03 0.02 0.11"/></geometry>
    </collision>
  </link>
  <!-- Tool centre point: between the fingertips, 0.01 m above their ends; rotated by pi about x so
       its z axis points down, along the approach. -->
  <joint name="tcp_joint" type="fixed">
    <parent link="palm"/><child link="tcp"/>
    <origin xyz="0 0 0.01" rpy="3.14159265358979 0 0"/>
  </joint>
  <link name="tcp"/>
</robot>
