<?xml version="1.0"?>
<!-- pushsim test robot: a 10-joint biped whose legs have no ankle roll (hip yaw, roll,
     pitch, knee, ankle pitch). Standing on both flat feet, its contact Jacobian has rank 11
     of 12: the feet can squeeze each other along the line through the hips. -->
<robot name="biped5">
  <link name="pelvis">
    <inertial><origin xyz="0 0 0.15"/><mass value="12.0"/>
      <inertia ixx="0.25" ixy="0" ixz="0" iyy="0.2" iyz="0" izz="0.1"/></inertial>
    <visual><origin xyz="0 0 0.15"/><geometry><box size="0.2 0.3 0.4"/></geometry></visual>
    <collision><origin xyz="0 0 0.15"/><geometry><box size="0.2 0.3 0.4"/></geometry></collision>
  </link>
  <link name="left_hip_yaw_link">
    <inertial><origin xyz="0 0 0"/><mass value="0.5"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/></inertial>
  </link>
  <link name="left_hip_roll_link">
    <inertial><origin xyz="0 0 0"/><mass value="0.5"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/></inertial>
  </link>
  <link name="left_thigh">
    <inertial><origin xyz="0 0 -0.17"/><mass value="3.0"/>
      <inertia ixx="0.03" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.004"/></inertial>
    <visual><origin xyz="0 0 -0.175"/><geometry><box size="0.08 0.08 0.3"/></geometry></visual>
    <collision><origin xyz="0 0 -0.175"/><geometry><box size="0.08 0.08 0.3"/></geometry></collision>
  </link>
  <link name="left_shin">
    <inertial><origin xyz="0 0 -0.17"/><mass value="2.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.003"/></inertial>
    <visual><origin xyz="0 0 -0.175"/><geometry><box size="0.07 0.07 0.3"/></geometry></visual>
    <collision><origin xyz="0 0 -0.175"/><geometry><box size="0.07 0.07 0.3"/></geometry></collision>
  </link>
  <link name="left_foot">
    <inertial><origin xyz="0.03 0 -0.03"/><mass value="0.8"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.003"/></inertial>
    <visual><origin xyz="0.03 0 -0.035"/><geometry><box size="0.22 0.11 0.03"/></geometry></visual>
    <collision><origin xyz="0.03 0 -0.035"/><geometry><box size="0.22 0.11 0.03"/></geometry></collision>
  </link>
  <link name="left_sole"/>
  <link name="right_hip_yaw_link">
    <inertial><origin xyz="0 0 0"/><mass value="0.5"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/></inertial>
  </link>
  <link name="right_hip_roll_link">
    <inertial><origin xyz="0 0 0"/><mass value="0.5"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/></inertial>
  </link>
  <link name="right_thigh">
    <inertial><origin xyz="0 0 -0.17"/><mass value="3.0"/>
      <inertia ixx="0.03" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.004"/></inertial>
    <visual><origin xyz="0 0 -0.175"/><geometry><box size="0.08 0.08 0.3"/></geometry></visual>
    <collision><origin xyz="0 0 -0.175"/><geometry><box size="0.08 0.08 0.3"/></geometry></collision>
  </link>
  <link name="right_shin">
    <inertial><origin xyz="0 0 -0.17"/><mass value="2.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.003"/></inertial>
    <visual><origin xyz="0 0 -0.175"/><geometry><box size="0.07 0.07 0.3"/></geometry></visual>
    <collision><origin xyz="0 0 -0.175"/><geometry><box size="0.07 0.07 0.3"/></geometry></collision>
  </link>
  <link name="right_foot">
    <inertial><origin xyz="0.03 0 -0.03"/><mass value="0.8"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.003"/></inertial>
    <visual><origin xyz="0.03 0 -0.035"/><geometry><box size="0.22 0.11 0.03"/></geometry></visual>
    <collision><origin xyz="0.03 0 -0.035"/><geometry><box size="0.22 0.11 0.03"/></geometry></collision>
  </link>
  <link name="right_sole"/>
  <joint name="left_hip_yaw" type="revolute">
    <parent link="pelvis"/><child link="left_hip_yaw_link"/>
    <origin xyz="0 0.1 -0.05"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="200" velocity="10"/>
  </joint>
  <joint name="left_hip_roll" type="revolute">
    <parent link="left_hip_yaw_link"/><child link="left_hip_roll_link"/>
    <origin xyz="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.5" upper="2.5" effort="200" velocity="10"/>
  </joint>
  <joint name="left_hip_pitch" type="revolute">
    <parent link="left_hip_roll_link"/><child link="left_thigh"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="200" velocity="10"/>
  </joint>
  <joint name="left_knee" type="revolute">
    <parent link="left_thigh"/><child link="left_shin"/>
    <origin xyz="0 0 -0.35"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="200" velocity="10"/>
  </joint>
  <joint name="left_ankle_pitch" type="revolute">
    <parent link="left_shin"/><child link="left_foot"/>
    <origin xyz="0 0 -0.35"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="200" velocity="10"/>
  </joint>
  <joint name="left_sole_joint" type="fixed">
    <parent link="left_foot"/><child link="left_sole"/>
    <origin xyz="0.03 0 -0.05"/>
  </joint>
  <joint name="right_hip_yaw" type="revolute">
    <parent link="pelvis"/><child link="right_hip_yaw_link"/>
    <origin xyz="0 -0.1 -0.05"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="200" velocity="10"/>
  </joint>
  <joint name="right_hip_roll" type="revolute">
    <parent link="right_hip_yaw_link"/><child link="right_hip_roll_link"/>
    <origin xyz="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.5" upper="2.5" effort="200" velocity="10"/>
  </joint>
  <joint name="right_hip_pitch" type="revolute">
    <parent link="right_hip_roll_link"/><child link="right_thigh"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="200" velocity="10"/>
  </joint>
  <joint name="right_knee" type="revolute">
    <parent link="right_thigh"/><child link="right_shin"/>
    <origin xyz="0 0 -0.35"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="200" velocity="10"/>
  </joint>
  <joint name="right_ankle_pitch" type="revolute">
    <parent link="right_shin"/><child link="right_foot"/>
    <origin xyz="0 0 -0.35"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="200" velocity="10"/>
  </joint>
  <joint name="right_sole_joint" type="fixed">
    <parent link="right_foot"/><child link="right_sole"/>
    <origin xyz="0.03 0 -0.05"/>
  </joint>
</robot>
