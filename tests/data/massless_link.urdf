<robot name="m">
  <!-- A massless link between two joints (common in real URDFs), and a link whose inertia
       violates A + B >= C (common in CAD exports). -->
  <link name="base"><inertial><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="hip_x" type="revolute"><parent link="base"/><child link="dummy"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <link name="dummy"/>
  <joint name="hip_y" type="revolute"><parent link="dummy"/><child link="thigh"/><axis xyz="0 1 0"/><origin xyz="0 0 -0.1"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <link name="thigh"><inertial><origin xyz="0 0 -0.1"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.03"/></inertial></link>
</robot>
