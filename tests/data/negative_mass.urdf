<?xml version="1.0"?>
<!-- A pendulum whose pole has a negative mass: loading must fail naming the link. -->
<robot name="bad_pendulum">
  <link name="world"/>
  <joint name="hinge" type="revolute">
    <parent link="world"/>
    <child link="pole"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="10" velocity="10"/>
  </joint>
  <link name="pole">
    <inertial>
      <origin xyz="0 0 -0.5"/>
      <mass value="-1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
</robot>
