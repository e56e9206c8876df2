<?xml version="1.0"?>
<!-- Not a real robot: the quirks real URDFs have, for the loader and the MuJoCo check.
     A stray root link, package:// and absolute meshes, rotated joint and inertial frames,
     continuous and prismatic joints, a fixed chain carrying moving links, a massless
     intermediate link, a gazebo block. -->
<robot name="quirky">
  <gazebo><plugin name="x" filename="libx.so"/></gazebo>
  <link name="base"/>
  <link name="body">
    <visual><geometry><mesh filename="package://quirky/meshes/body.dae"/></geometry></visual>
    <collision><geometry><mesh filename="/opt/meshes/body.stl"/></geometry></collision>
    <inertial>
      <origin xyz="0.02 -0.01 0.03" rpy="0.3 -0.2 0.5"/>
      <mass value="5.0"/>
      <inertia ixx="0.05" ixy="0.002" ixz="-0.001" iyy="0.08" iyz="0.003" izz="0.07"/>
    </inertial>
  </link>
  <joint name="mount" type="fixed">
    <parent link="body"/><child link="bracket"/>
    <origin xyz="0.1 0.05 -0.02" rpy="0.1 0.2 -0.3"/>
  </joint>
  <link name="bracket"/>
  <joint name="swivel" type="continuous">
    <parent link="bracket"/><child link="upper"/>
    <origin xyz="0.0 0.0 -0.05" rpy="-0.4 0.0 0.7"/>
    <axis xyz="0.3 0.4 0.866"/>
  </joint>
  <link name="upper">
    <inertial>
      <origin xyz="0.0 0.02 -0.1" rpy="0.5 0.1 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.004" ixy="0.0001" ixz="0" iyy="0.003" iyz="0.0002" izz="0.002"/>
    </inertial>
  </link>
  <joint name="extend" type="prismatic">
    <parent link="upper"/><child link="lower"/>
    <origin xyz="0 0 -0.2" rpy="0 0.3 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.15" effort="100" velocity="1"/>
  </joint>
  <link name="lower">
    <inertial>
      <origin xyz="0.01 0 -0.05" rpy="0 0 0.2"/>
      <mass value="0.4"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.0012" iyz="0" izz="0.0005"/>
    </inertial>
  </link>
  <joint name="tip_fixed" type="fixed">
    <parent link="lower"/><child link="tip"/>
    <origin xyz="0 0 -0.1" rpy="0.2 0.2 0.2"/>
  </joint>
  <link name="tip">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial>
  </link>
  <joint name="wrist" type="revolute">
    <parent link="tip"/><child link="hand"/>
    <origin xyz="0.02 0 -0.01" rpy="0 -0.5 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.0" upper="1.2" effort="5" velocity="3"/>
  </joint>
  <link name="hand">
    <inertial>
      <origin xyz="0 0.01 -0.02"/>
      <mass value="0.1"/>
      <inertia ixx="2e-5" ixy="0" ixz="0" iyy="3e-5" iyz="0" izz="4e-5"/>
    </inertial>
  </link>
  <joint name="side" type="revolute">
    <parent link="body"/><child link="flap"/>
    <origin xyz="-0.1 -0.1 0" rpy="1.5707963 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="0.5" effort="5" velocity="3"/>
  </joint>
  <link name="flap">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0.1 0.2 0.3"/>
      <mass value="0.3"/>
      <inertia ixx="3e-4" ixy="1e-5" ixz="2e-5" iyy="2.5e-4" iyz="0" izz="1.5e-4"/>
    </inertial>
  </link>
</robot>
