<?xml version="1.0"?>
<!-- Planar disk pusher for HBF Workbench (the seed slides' cabinet pushing example). Two prismatic
     joints move a disk of radius 0.05 m and height 0.05 m over the table; z of the base frame is the
     disk's bottom face, so place the base on the table surface. See docs/robots.md. -->
<robot name="pusher">
  <link name="base"/>
  <joint name="x" type="prismatic">
    <parent link="base"/><child link="slider_x"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.0" upper="2.0" velocity="0.5" effort="100"/>
  </joint>
  <link name="slider_x"/>
  <joint name="y" type="prismatic">
    <parent link="slider_x"/><child link="disk"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" velocity="0.5" effort="100"/>
  </joint>
  <link name="disk">
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.05"/></geometry>
    </collision>
  </link>
  <!-- Tool frame at the disk's centre, half-way up its rim: the height at which it pushes. -->
  <joint name="tcp_joint" type="fixed">
    <parent link="disk"/><child link="tcp"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
  </joint>
  <link name="tcp"/>
</robot>
