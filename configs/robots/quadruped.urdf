<?xml version="1.0"?>
<!-- Aliengo-class quadruped, 12 joints, about 25 kg. Written by generate_models.py; edit that, not this. -->
<robot name="quadruped">
  <link name="trunk">
    <inertial>
      <origin xyz="0.008811 0.003839 0.000273" rpy="0 0 0"/>
      <mass value="11.644"/>
      <inertia ixx="0.051944892" ixy="0.001703617" ixz="0.000235941" iyy="0.24693924" iyz="0.000119783" izz="0.270948307"/>
    </inertial>
  </link>
  <joint name="FL_hip_joint" type="revolute">
    <parent link="trunk"/>
    <child link="FL_hip"/>
    <origin xyz="0.2407 0.051 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.22" upper="1.22" effort="44.0" velocity="20.0"/>
  </joint>
  <link name="FL_hip">
    <inertial>
      <origin xyz="-0.022191 0.015144 -1.5e-05" rpy="0 0 0"/>
      <mass value="1.993"/>
      <inertia ixx="0.002446735" ixy="-0.00059805" ixz="1.945e-06" iyy="0.003925876" iyz="1.284e-06" izz="0.004148145"/>
    </inertial>
  </link>
  <joint name="FL_hip_rotor_joint" type="fixed">
    <parent link="trunk"/>
    <child link="FL_hip_rotor"/>
    <origin xyz="0.139985 0.051 0" rpy="0 0 0"/>
  </joint>
  <link name="FL_hip_rotor">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.146"/>
      <inertia ixx="0.000138702" ixy="0" ixz="0" iyy="8.3352e-05" iyz="0" izz="8.3352e-05"/>
    </inertial>
  </link>
  <joint name="FL_thigh_joint" type="revolute">
    <parent link="FL_hip"/>
    <child link="FL_thigh"/>
    <origin xyz="0 0.0868 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.57" upper="1.57" effort="44.0" velocity="20.0"/>
  </joint>
  <link name="FL_thigh">
    <inertial>
      <origin xyz="-0.005607 -0.003877 -0.048199" rpy="0 0 0"/>
      <mass value="0.639"/>
      <inertia ixx="0.004173855" ixy="1.0284e-05" ixz="-0.000318874" iyy="0.004343802" iyz="0.000109233" izz="0.000340136"/>
    </inertial>
  </link>
  <joint name="FL_thigh_rotor_joint" type="fixed">
    <parent link="FL_hip"/>
    <child link="FL_thigh_rotor"/>
    <origin xyz="0 0.0298 0" rpy="0 0 0"/>
  </joint>
  <link name="FL_thigh_rotor">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.146"/>
      <inertia ixx="8.3352e-05" ixy="0" ixz="0" iyy="0.000138702" iyz="0" izz="8.3352e-05"/>
    </inertial>
  </link>
  <joint name="FL_calf_joint" type="revolute">
    <parent link="FL_thigh"/>
    <child link="FL_calf"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.775" upper="-0.646" effort="44.0" velocity="15.89"/>
  </joint>
  <link name="FL_calf">
    <inertial>
      <origin xyz="0.002781 6.3e-05 -0.142518" rpy="0 0 0"/>
      <mass value="0.207"/>
      <inertia ixx="0.002129279" ixy="3.9e-08" ixz="5.757e-06" iyy="0.002141463" iyz="-5.16e-07" izz="3.7583e-05"/>
    </inertial>
  </link>
  <joint name="FL_calf_rotor_joint" type="fixed">
    <parent link="FL_thigh"/>
    <child link="FL_calf_rotor"/>
    <origin xyz="0 -0.0997 0" rpy="0 0 0"/>
  </joint>
  <link name="FL_calf_rotor">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.132"/>
      <inertia ixx="0.000145463" ixy="0" ixz="0" iyy="0.000133031" iyz="0" izz="0.000145463"/>
    </inertial>
  </link>
  <joint name="FL_foot_joint" type="fixed">
    <parent link="FL_calf"/>
    <child link="FL_foot"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
  </joint>
  <link name="FL_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="1.6854e-05" ixy="0" ixz="0" iyy="1.6854e-05" iyz="0" izz="1.6854e-05"/>
    </inertial>
    <collision>
      <geometry>
        <sphere radius="0.0265"/>
      </geometry>
    </collision>
  </link>
  <joint name="FR_hip_joint" type="revolute">
    <parent link="trunk"/>
    <child link="FR_hip"/>
    <origin xyz="0.2407 -0.051 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.22" upper="1.22" effort="44.0" velocity="20.0"/>
  </joint>
  <link name="FR_hip">
    <inertial>
      <origin xyz="-0.022191 -0.015144 -1.5e-05" rpy="0 0 0"/>
      <mass value="1.993"/>
      <inertia ixx="0.002446735" ixy="0.00059805" ixz="1.945e-06" iyy="0.003925876" iyz="-1.284e-06" izz="0.004148145"/>
    </inertial>
  </link>
  <joint name="FR_hip_rotor_joint" type="fixed">
    <parent link="trunk"/>
    <child link="FR_hip_rotor"/>
    <origin xyz="0.139985 -0.051 0" rpy="0 0 0"/>
  </joint>
  <link name="FR_hip_rotor">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.146"/>
      <inertia ixx="0.000138702" ixy="0" ixz="0" iyy="8.3352e-05" iyz="0" izz="8.3352e-05"/>
    </inertial>
  </link>
  <joint name="FR_thigh_joint" type="revolute">
    <parent link="FR_hip"/>
    <child link="FR_thigh"/>
    <origin xyz="0 -0.0868 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.57" upper="1.57" effort="44.0" velocity="20.0"/>
  </joint>
  <link name="FR_thigh">
    <inertial>
      <origin xyz="-0.005607 0.003877 -0.048199" rpy="0 0 0"/>
      <mass value="0.639"/>
      <inertia ixx="0.004173855" ixy="-1.0284e-05" ixz="-0.000318874" iyy="0.004343802" iyz="-0.000109233" izz="0.000340136"/>
    </inertial>
  </link>
  <joint name="FR_thigh_rotor_joint" type="fixed">
    <parent link="FR_hip"/>
    <child link="FR_thigh_rotor"/>
    <origin xyz="0 -0.0298 0" rpy="0 0 0"/>
  </joint>
  <link name="FR_thigh_rotor">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.146"/>
      <inertia ixx="8.3352e-05" ixy="0" ixz="0" iyy="0.000138702" iyz="0" izz="8.3352e-05"/>
    </inertial>
  </link>
  <joint name="FR_calf_joint" type="revolute">
    <parent link="FR_thigh"/>
    <child link="FR_calf"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.775" upper="-0.646" effort="44.0" velocity="15.89"/>
  </joint>
  <link name="FR_calf">
    <inertial>
      <origin xyz="0.002781 6.3e-05 -0.142518" rpy="0 0 0"/>
      <mass value="0.207"/>
      <inertia ixx="0.002129279" ixy="3.9e-08" ixz="5.757e-06" iyy="0.002141463" iyz="-5.16e-07" izz="3.7583e-05"/>
    </inertial>
  </link>
  <joint name="FR_calf_rotor_joint" type="fixed">
    <parent link="FR_thigh"/>
    <child link="FR_calf_rotor"/>
    <origin xyz="0 0.0997 0" rpy="0 0 0"/>
  </joint>
  <link name="FR_calf_rotor">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.132"/>
      <inertia ixx="0.000145463" ixy="0" ixz="0" iyy="0.000133031" iyz="0" izz="0.000145463"/>
    </inertial>
  </link>
  <joint name="FR_foot_joint" type="fixed">
    <parent link="FR_calf"/>
    <child link="FR_foot"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
  </joint>
  <link name="FR_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="1.6854e-05" ixy="0" ixz="0" iyy="1.6854e-05" iyz="0" izz="1.6854e-05"/>
    </inertial>
    <collision>
      <geometry>
        <sphere radius="0.0265"/>
      </geometry>
    </collision>
  </link>
  <joint name="RL_hip_joint" type="revolute">
    <parent link="trunk"/>
    <child link="RL_hip"/>
    <origin xyz="-0.2407 0.051 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.22" upper="1.22" effort="44.0" velocity="20.0"/>
  </joint>
  <link name="RL_hip">
    <inertial>
      <origin xyz="0.022191 0.015144 -1.5e-05" rpy="0 0 0"/>
      <mass value="1.993"/>
      <inertia ixx="0.002446735" ixy="0.00059805" ixz="-1.945e-06" iyy="0.003925876" iyz="1.284e-06" izz="0.004148145"/>
    </inertial>
  </link>
  <joint name="RL_hip_rotor_joint" type="fixed">
    <parent link="trunk"/>
    <child link="RL_hip_rotor"/>
    <origin xyz="-0.139985 0.051 0" rpy="0 0 0"/>
  </joint>
  <link name="RL_hip_rotor">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.146"/>
      <inertia ixx="0.000138702" ixy="0" ixz="0" iyy="8.3352e-05" iyz="0" izz="8.3352e-05"/>
    </inertial>
  </link>
  <joint name="RL_thigh_joint" type="revolute">
    <parent link="RL_hip"/>
    <child link="RL_thigh"/>
    <origin xyz="0 0.0868 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.57" upper="1.57" effort="44.0" velocity="20.0"/>
  </joint>
  <link name="RL_thigh">
    <inertial>
      <origin xyz="-0.005607 -0.003877 -0.048199" rpy="0 0 0"/>
      <mass value="0.639"/>
      <inertia ixx="0.004173855" ixy="1.0284e-05" ixz="-0.000318874" iyy="0.004343802" iyz="0.000109233" izz="0.000340136"/>
    </inertial>
  </link>
  <joint name="RL_thigh_rotor_joint" type="fixed">
    <parent link="RL_hip"/>
    <child link="RL_thigh_rotor"/>
    <origin xyz="0 0.0298 0" rpy="0 0 0"/>
  </joint>
  <link name="RL_thigh_rotor">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.146"/>
      <inertia ixx="8.3352e-05" ixy="0" ixz="0" iyy="0.000138702" iyz="0" izz="8.3352e-05"/>
    </inertial>
  </link>
  <joint name="RL_calf_joint" type="revolute">
    <parent link="RL_thigh"/>
    <child link="RL_calf"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.775" upper="-0.646" effort="44.0" velocity="15.89"/>
  </joint>
  <link name="RL_calf">
    <inertial>
      <origin xyz="0.002781 6.3e-05 -0.142518" rpy="0 0 0"/>
      <mass value="0.207"/>
      <inertia ixx="0.002129279" ixy="3.9e-08" ixz="5.757e-06" iyy="0.002141463" iyz="-5.16e-07" izz="3.7583e-05"/>
    </inertial>
  </link>
  <joint name="RL_calf_rotor_joint" type="fixed">
    <parent link="RL_thigh"/>
    <child link="RL_calf_rotor"/>
    <origin xyz="0 -0.0997 0" rpy="0 0 0"/>
  </joint>
  <link name="RL_calf_rotor">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.132"/>
      <inertia ixx="0.000145463" ixy="0" ixz="0" iyy="0.000133031" iyz="0" izz="0.000145463"/>
    </inertial>
  </link>
  <joint name="RL_foot_joint" type="fixed">
    <parent link="RL_calf"/>
    <child link="RL_foot"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
  </joint>
  <link name="RL_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="1.6854e-05" ixy="0" ixz="0" iyy="1.6854e-05" iyz="0" izz="1.6854e-05"/>
    </inertial>
    <collision>
      <geometry>
        <sphere radius="0.0265"/>
      </geometry>
    </collision>
  </link>
  <joint name="RR_hip_joint" type="revolute">
    <parent link="trunk"/>
    <child link="RR_hip"/>
    <origin xyz="-0.2407 -0.051 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.22" upper="1.22" effort="44.0" velocity="20.0"/>
  </joint>
  <link name="RR_hip">
    <inertial>
      <origin xyz="0.022191 -0.015144 -1.5e-05" rpy="0 0 0"/>
      <mass value="1.993"/>
      <inertia ixx="0.002446735" ixy="-0.00059805" ixz="-1.945e-06" iyy="0.003925876" iyz="-1.284e-06" izz="0.004148145"/>
    </inertial>
  </link>
  <joint name="RR_hip_rotor_joint" type="fixed">
    <parent link="trunk"/>
    <child link="RR_hip_rotor"/>
    <origin xyz="-0.139985 -0.051 0" rpy="0 0 0"/>
  </joint>
  <link name="RR_hip_rotor">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.146"/>
      <inertia ixx="0.000138702" ixy="0" ixz="0" iyy="8.3352e-05" iyz="0" izz="8.3352e-05"/>
    </inertial>
  </link>
  <joint name="RR_thigh_joint" type="revolute">
    <parent link="RR_hip"/>
    <child link="RR_thigh"/>
    <origin xyz="0 -0.0868 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.57" upper="1.57" effort="44.0" velocity="20.0"/>
  </joint>
  <link name="RR_thigh">
    <inertial>
      <origin xyz="-0.005607 0.003877 -0.048199" rpy="0 0 0"/>
      <mass value="0.639"/>
      <inertia ixx="0.004173855" ixy="-1.0284e-05" ixz="-0.000318874" iyy="0.004343802" iyz="-0.000109233" izz="0.000340136"/>
    </inertial>
  </link>
  <joint name="RR_thigh_rotor_joint" type="fixed">
    <parent link="RR_hip"/>
    <child link="RR_thigh_rotor"/>
    <origin xyz="0 -0.0298 0" rpy="0 0 0"/>
  </joint>
  <link name="RR_thigh_rotor">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.146"/>
      <inertia ixx="8.3352e-05" ixy="0" ixz="0" iyy="0.000138702" iyz="0" izz="8.3352e-05"/>
    </inertial>
  </link>
  <joint name="RR_calf_joint" type="revolute">
    <parent link="RR_thigh"/>
    <child link="RR_calf"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.775" upper="-0.646" effort="44.0" velocity="15.89"/>
  </joint>
  <link name="RR_calf">
    <inertial>
      <origin xyz="0.002781 6.3e-05 -0.142518" rpy="0 0 0"/>
      <mass value="0.207"/>
      <inertia ixx="0.002129279" ixy="3.9e-08" ixz="5.757e-06" iyy="0.002141463" iyz="-5.16e-07" izz="3.7583e-05"/>
    </inertial>
  </link>
  <joint name="RR_calf_rotor_joint" type="fixed">
    <parent link="RR_thigh"/>
    <child link="RR_calf_rotor"/>
    <origin xyz="0 0.0997 0" rpy="0 0 0"/>
  </joint>
  <link name="RR_calf_rotor">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.132"/>
      <inertia ixx="0.000145463" ixy="0" ixz="0" iyy="0.000133031" iyz="0" izz="0.000145463"/>
    </inertial>
  </link>
  <joint name="RR_foot_joint" type="fixed">
    <parent link="RR_calf"/>
    <child link="RR_foot"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
  </joint>
  <link name="RR_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="1.6854e-05" ixy="0" ixz="0" iyy="1.6854e-05" iyz="0" izz="1.6854e-05"/>
    </inertial>
    <collision>
      <geometry>
        <sphere radius="0.0265"/>
      </geometry>
    </collision>
  </link>
</robot>
