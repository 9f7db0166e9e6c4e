<!-- Kinova Gen3, 6 joints, no vision module, as Kinova publishes it (unchanged below this comment).
     Repository: github.com/Kinovarobotics/ros_kortex
     Path: kortex_description/arms/gen3/6dof/urdf/GEN3-6DOF_NO-VISION_URDF_ARM_V01.urdf
     Revision: commit 085b694280a77eb7be14ff2af86958ba18b633cf
     Licence: BSD 3-Clause, Copyright (c) 2018, Kinova Robotics (the repository's LICENSE).
     Base z up: give gravity (0, 0, -9.81) m/s^2. Mesh URIs are never opened by fdcmac.
     The end effector link's inertial has mass 0 and a zero inertia: fdcmac takes it as a
     massless frame (as a link without <inertial>). -->
<robot name="GEN3-6DOF_NO-VISION_URDF_ARM_V01" version="1.0">
  <link name="base_link">
    <inertial>
      <origin xyz="-0.000648 -0.000166 0.084487" rpy="0 0 0" />
      <mass value="1.697" />
      <inertia ixx="0.004622" ixy="9E-06" ixz="6E-05" iyy="0.004495" iyz="9E-06" izz="0.002079" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://kortex_description/arms/gen3/6dof/meshes/base_link.STL" />
      </geometry>
      <material name="">
        <color rgba="0.75294 0.75294 0.75294 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://kortex_description/arms/gen3/6dof/meshes/base_link.STL" />
      </geometry>
    </collision>
  </link>
  <link name="shoulder_link">
    <inertial>
      <origin xyz="-2.3E-05 -0.010364 -0.07336" rpy="0 0 0" />
      <mass value="1.377" />
      <inertia ixx="0.00457" ixy="1E-06" ixz="2E-06" iyy="0.004831" iyz="0.000448" izz="0.001409" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://kortex_description/arms/gen3/6dof/meshes/shoulder_link.STL" />
      </geometry>
      <material name="">
        <color rgba="0.75294 0.75294 0.75294 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://kortex_description/arms/gen3/6dof/meshes/shoulder_link.STL" />
      </geometry>
    </collision>
  </link>
  <joint name="joint_1" type="continuous">
    <origin xyz="0 0 0.15643" rpy="-3.1416 0 0" />
    <parent link="base_link" />
    <child link="shoulder_link" />
    <axis xyz="0 0 1" />
    <limit effort="39" velocity="1.3963" />
  </joint>
  <link name="bicep_link">
    <inertial>
      <origin xyz="3.5E-05 -0.208207 -0.01889" rpy="0 0 0" />
      <mass value="1.262" />
      <inertia ixx="0.046752" ixy="-9E-06" ixz="0" iyy="0.00085" iyz="-9.8E-05" izz="0.047188" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://kortex_description/arms/gen3/6dof/meshes/bicep_link.STL" />
      </geometry>
      <material name="">
        <color rgba="0.75294 0.75294 0.75294 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://kortex_description/arms/gen3/6dof/meshes/bicep_link.STL" />
      </geometry>
    </collision>
  </link>
  <joint name="joint_2" type="revolute">
    <origin xyz="0 0.005375 -0.12838" rpy="1.5708 0 0" />
    <parent link="shoulder_link" />
    <child link="bicep_link" />
    <axis xyz="0 0 1" />
    <limit lower="-2.24" upper="2.24" effort="39" velocity="1.3963" />
  </joint>
  <link name="forearm_link">
    <inertial>
      <origin xyz="1.8E-05 0.076168 -0.01397" rpy="0 0 0" />
      <mass value="0.93" />
      <inertia ixx="0.008292" ixy="-1E-06" ixz="0" iyy="0.000628" iyz="0.000432" izz="0.008464" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://kortex_description/arms/gen3/6dof/meshes/forearm_link.STL" />
      </geometry>
      <material name="">
        <color rgba="0.75294 0.75294 0.75294 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://kortex_description/arms/gen3/6dof/meshes/forearm_link.STL" />
      </geometry>
    </collision>
  </link>
  <joint name="joint_3" type="revolute">
    <origin xyz="0 -0.41 0" rpy="3.1416 0 0" />
    <parent link="bicep_link" />
    <child link="forearm_link" />
    <axis xyz="0 0 1" />
    <limit lower="-2.57" upper="2.57" effort="39" velocity="1.3963" />
  </joint>
  <link name="spherical_wrist_1_link">
    <inertial>
      <origin xyz="-1E-06 0.008486 -0.062937" rpy="0 0 0" />
      <mass value="0.678" />
      <inertia ixx="0.001645" ixy="0" ixz="0" iyy="0.001666" iyz="-0.000234" izz="0.000389" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://kortex_description/arms/gen3/6dof/meshes/spherical_wrist_1_link.STL" />
      </geometry>
      <material name="">
        <color rgba="0.75294 0.75294 0.75294 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://kortex_description/arms/gen3/6dof/meshes/spherical_wrist_1_link.STL" />
      </geometry>
    </collision>
  </link>
  <joint name="joint_4" type="continuous">
    <origin xyz="0 0.20843 -0.006375" rpy="1.5708 0 0" />
    <parent link="forearm_link" />
    <child link="spherical_wrist_1_link" />
    <axis xyz="0 0 1" />
    <limit effort="9" velocity="1.2218" />
  </joint>
  <link name="spherical_wrist_2_link">
    <inertial>
      <origin xyz="-1E-06 0.046429 -0.008704" rpy="0 0 0" />
      <mass value="0.678" />
      <inertia ixx="0.001685" ixy="0" ixz="0" iyy="0.0004" iyz="0.000255" izz="0.001696" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://kortex_description/arms/gen3/6dof/meshes/spherical_wrist_2_link.STL" />
      </geometry>
      <material name="">
        <color rgba="0.75294 0.75294 0.75294 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://kortex_description/arms/gen3/6dof/meshes/spherical_wrist_2_link.STL" />
      </geometry>
    </collision>
  </link>
  <joint name="joint_5" type="revolute">
    <origin xyz="0 -0.00017505 -0.10593" rpy="-1.5708 0 0" />
    <parent link="spherical_wrist_1_link" />
    <child link="spherical_wrist_2_link" />
    <axis xyz="0 0 1" />
    <limit lower="-2.09" upper="2.09" effort="9" velocity="1.2218" />
  </joint>
  <link name="bracelet_link">
    <inertial>
      <origin xyz="-9.3E-05 0.000132 -0.022905" rpy="0 0 0" />
      <mass value="0.364" />
      <inertia ixx="0.000214" ixy="0" ixz="1E-06" iyy="0.000223" iyz="-2E-06" izz="0.00024" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://kortex_description/arms/gen3/6dof/meshes/bracelet_no_vision_link.STL" />
      </geometry>
      <material name="">
        <color rgba="0.75294 0.75294 0.75294 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://kortex_description/arms/gen3/6dof/meshes/bracelet_no_vision_link.STL" />
      </geometry>
    </collision>
  </link>
  <joint name="joint_6" type="continuous">
    <origin xyz="0 0.10593 -0.00017505" rpy="1.5708 0 0" />
    <parent link="spherical_wrist_2_link" />
    <child link="bracelet_link" />
    <axis xyz="0 0 1" />
    <limit effort="9" velocity="1.2218" />
  </joint>
  <link name="end_effector_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="0" />
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0" />
    </inertial>
  </link>
  <joint name="end_effector" type="fixed">
    <origin xyz="0 0 -0.061525" rpy="3.1416 0 -3.1416" />
    <parent link="bracelet_link" />
    <child link="end_effector_link" />
    <axis xyz="0 0 0" />
  </joint>
</robot>