<?xml version="1.0"?>
<!-- The quadruped with a Z1-class 6-DoF arm on the trunk, 18 joints. Written by generate_models.py; edit that, not this. -->
<robot name="quadruped_arm">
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
  <joint name="arm_mount_joint" type="fixed">
    <parent link="trunk"/>
    <child link="arm_link00"/>
    <origin xyz="0.05 0 0.057" rpy="0 0 0"/>
  </joint>
  <link name="arm_link00">
    <inertial>
      <origin xyz="-0.00334984 -0.00013615 0.02495843" rpy="0 0 0"/>
      <mass value="0.47247481"/>
      <inertia ixx="0.00037937" ixy="-3.5e-07" ixz="-1.037e-05" iyy="0.00041521" iyz="-9.9e-07" izz="0.00053066"/>
    </inertial>
  </link>
  <joint name="arm_joint1" type="revolute">
    <parent link="arm_link00"/>
    <child link="arm_link01"/>
    <origin xyz="0 0 0.0585" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.618" upper="2.618" effort="30.0" velocity="3.1415"/>
  </joint>
  <link name="arm_link01">
    <inertial>
      <origin xyz="2.47e-06 -0.00025198 0.02317169" rpy="0 0 0"/>
      <mass value="0.67332551"/>
      <inertia ixx="0.00128328" ixy="-6e-08" ixz="-4e-07" iyy="0.00071931" iyz="5e-07" izz="0.00083936"/>
    </inertial>
  </link>
  <joint name="arm_joint2" type="revolute">
    <parent link="arm_link01"/>
    <child link="arm_link02"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="2.967" effort="60.0" velocity="3.1415"/>
  </joint>
  <link name="arm_link02">
    <inertial>
      <origin xyz="-0.11012601 0.00240029 0.00158266" rpy="0 0 0"/>
      <mass value="1.19132258"/>
      <inertia ixx="0.00102138" ixy="0.00062358" ixz="5.13e-06" iyy="0.02429457" iyz="-2.1e-06" izz="0.02466114"/>
    </inertial>
  </link>
  <joint name="arm_joint3" type="revolute">
    <parent link="arm_link02"/>
    <child link="arm_link03"/>
    <origin xyz="-0.35 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.88" upper="0.0" effort="30.0" velocity="3.1415"/>
  </joint>
  <link name="arm_link03">
    <inertial>
      <origin xyz="0.10609208 -0.00541815 0.03476383" rpy="0 0 0"/>
      <mass value="0.83940874"/>
      <inertia ixx="0.00108061" ixy="-8.669e-05" ixz="-0.00208102" iyy="0.00954238" iyz="-1.332e-05" izz="0.00886621"/>
    </inertial>
  </link>
  <joint name="arm_joint4" type="revolute">
    <parent link="arm_link03"/>
    <child link="arm_link04"/>
    <origin xyz="0.218 0 0.057" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.518" upper="1.518" effort="30.0" velocity="3.1415"/>
  </joint>
  <link name="arm_link04">
    <inertial>
      <origin xyz="0.04366681 0.00364738 -0.00170192" rpy="0 0 0"/>
      <mass value="0.56404563"/>
      <inertia ixx="0.00031576" ixy="8.13e-05" ixz="4.091e-05" iyy="0.00092996" iyz="-5.96e-06" izz="0.00097912"/>
    </inertial>
  </link>
  <joint name="arm_joint5" type="revolute">
    <parent link="arm_link04"/>
    <child link="arm_link05"/>
    <origin xyz="0.07 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.344" upper="1.344" effort="30.0" velocity="3.1415"/>
  </joint>
  <link name="arm_link05">
    <inertial>
      <origin xyz="0.03121533 0.0 0.00646316" rpy="0 0 0"/>
      <mass value="0.38938492"/>
      <inertia ixx="0.00017605" ixy="4e-07" ixz="5.689e-05" iyy="0.00055896" iyz="-1.3e-07" izz="0.0005386"/>
    </inertial>
  </link>
  <joint name="arm_joint6" type="revolute">
    <parent link="arm_link05"/>
    <child link="arm_link06"/>
    <origin xyz="0.0492 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.793" upper="2.793" effort="30.0" velocity="3.1415"/>
  </joint>
  <link name="arm_link06">
    <inertial>
      <origin xyz="0.0241569 -0.00017355 -0.00143876" rpy="0 0 0"/>
      <mass value="0.28875807"/>
      <inertia ixx="0.00018328" ixy="1.22e-06" ixz="5.4e-07" iyy="0.0001475" iyz="8e-08" izz="0.0001468"/>
    </inertial>
  </link>
  <joint name="arm_gripper_joint" type="fixed">
    <parent link="arm_link06"/>
    <child link="arm_gripper"/>
    <origin xyz="0.051 0 0" rpy="0 0 0"/>
  </joint>
  <link name="arm_gripper">
    <inertial>
      <origin xyz="0.04764427 -0.00035819 -0.00249162" rpy="0 0 0"/>
      <mass value="0.52603655"/>
      <inertia ixx="0.00038683" ixy="-3.59e-06" ixz="7.662e-05" iyy="0.00068614" iyz="2.09e-06" izz="0.00066293"/>
    </inertial>
  </link>
  <joint name="arm_gripper_jaw_joint" type="fixed">
    <parent link="arm_gripper"/>
    <child link="arm_gripper_jaw"/>
    <origin xyz="0.049 0 0" rpy="0 0 0"/>
  </joint>
  <link name="arm_gripper_jaw">
    <inertial>
      <origin xyz="0.01320633 0.00476708 0.00380534" rpy="0 0 0"/>
      <mass value="0.27621302"/>
      <inertia ixx="0.00017716" ixy="1.683e-05" ixz="-1.786e-05" iyy="0.00026787" iyz="2.62e-06" izz="0.00035728"/>
    </inertial>
  </link>
  <joint name="arm_ee_joint" type="fixed">
    <parent link="arm_gripper"/>
    <child link="arm_ee"/>
    <origin xyz="0.12 0 0" rpy="0 0 0"/>
  </joint>
  <link name="arm_ee">
  </link>
</robot>
