<?xml version='1.0' encoding='utf-8'?>
<!-- Franka Emika Panda arm (7 joints, no hand), expanded by hand from the maker's xacro: only
     .xacro is stored there, so this file is the macro `franka_arm` written out, every number kept
     as published (pi/2 and pi/4 written as Python prints them, as xacro does).
     Repository: github.com/frankaemika/franka_ros
     Paths and revisions:
       franka_description/robots/common/franka_arm.xacro   commit b2a62ff6052db4deff8b5ad734658deea2403390
       franka_description/robots/common/utils.xacro        commit b2a62ff6052db4deff8b5ad734658deea2403390
       franka_description/robots/panda/joint_limits.yaml   commit b2a62ff6052db4deff8b5ad734658deea2403390
       franka_description/robots/common/inertial.yaml      commit c11f000c2737acc22ed8dfeff40555b2644a4294
     Licence: Apache License 2.0 (franka_ros).
     Arguments: arm_id = panda, connected_to = '' (no joint to a parent link), gazebo = true (the
     <inertial> blocks from inertial.yaml are written only then; the self-collision capsules only
     without it). Not written: the gazebo and transmission tags of panda.urdf.xacro.
     inertial.yaml says of itself: not the official inertial properties; the values are the
     identification of C. Gaz, M. Cognetti, A. Oliva, P. Robuffo Giordano, A. De Luca,
     "Dynamic identification of the Franka Emika Panda robot with retrieval of feasible parameters
     using penalty-based optimization" (2019).
     Every link has a fixed child `panda_linkN_sc` (a tree): name the tip, `arm.tip: panda_link8`
     (the flange, 0.107 m past joint 7). Base z up: gravity (0, 0, -9.81) m/s^2. -->
<robot name="panda">
  <link name="panda_link0">
    <visual>
      <geometry>
        <mesh filename="package://franka_description/meshes/visual/link0.dae" />
      </geometry>
    </visual>
    <collision>
      <geometry>
        <mesh filename="package://franka_description/meshes/collision/link0.stl" />
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="-0.041018 -0.00014 0.049974" />
      <mass value="0.629769" />
      <inertia ixx="0.00315" ixy="8.2904E-07" ixz="0.00015" iyy="0.00388" iyz="8.2299E-06" izz="0.004285" />
    </inertial>
  </link>
  <link name="panda_link0_sc">
  </link>
  <joint name="panda_link0_sc_joint" type="fixed">
    <origin rpy="0 0 0" />
    <parent link="panda_link0" />
    <child link="panda_link0_sc" />
  </joint>
  <link name="panda_link1">
    <visual>
      <geometry>
        <mesh filename="package://franka_description/meshes/visual/link1.dae" />
      </geometry>
    </visual>
    <collision>
      <geometry>
        <mesh filename="package://franka_description/meshes/collision/link1.stl" />
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="0.003875 0.002081 -0.04762" />
      <mass value="4.970684" />
      <inertia ixx="0.70337" ixy="-0.00013900" ixz="0.0067720" iyy="0.70661" iyz="0.019169" izz="0.0091170" />
    </inertial>
  </link>
  <link name="panda_link1_sc">
  </link>
  <joint name="panda_link1_sc_joint" type="fixed">
    <origin rpy="0 0 0" />
    <parent link="panda_link1" />
    <child link="panda_link1_sc" />
  </joint>
  <joint name="panda_joint1" type="revolute">
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-2.8973" soft_upper_limit="2.8973" />
    <origin rpy="0 0 0" xyz="0 0 0.333" />
    <parent link="panda_link0" />
    <child link="panda_link1" />
    <axis xyz="0 0 1" />
    <limit effort="87" lower="-2.8973" upper="2.8973" velocity="2.1750" />
    <dynamics D="1" K="7000" damping="0.003" friction="0.0" mu_coulomb="0" mu_viscous="16" />
  </joint>
  <link name="panda_link2">
    <visual>
      <geometry>
        <mesh filename="package://franka_description/meshes/visual/link2.dae" />
      </geometry>
    </visual>
    <collision>
      <geometry>
        <mesh filename="package://franka_description/meshes/collision/link2.stl" />
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="-0.003141 -0.02872 0.003495" />
      <mass value="0.646926" />
      <inertia ixx="0.0079620" ixy="-3.9250e-3" ixz="1.0254e-02" iyy="2.8110e-02" iyz="7.0400e-04" izz="2.5995e-02" />
    </inertial>
  </link>
  <link name="panda_link2_sc">
  </link>
  <joint name="panda_link2_sc_joint" type="fixed">
    <origin rpy="0 0 0" />
    <parent link="panda_link2" />
    <child link="panda_link2_sc" />
  </joint>
  <joint name="panda_joint2" type="revolute">
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-1.7628" soft_upper_limit="1.7628" />
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0" />
    <parent link="panda_link1" />
    <child link="panda_link2" />
    <axis xyz="0 0 1" />
    <limit effort="87" lower="-1.7628" upper="1.7628" velocity="2.1750" />
    <dynamics D="1" K="7000" damping="0.003" friction="0.0" mu_coulomb="0" mu_viscous="16" />
  </joint>
  <link name="panda_link3">
    <visual>
      <geometry>
        <mesh filename="package://franka_description/meshes/visual/link3.dae" />
      </geometry>
    </visual>
    <collision>
      <geometry>
        <mesh filename="package://franka_description/meshes/collision/link3.stl" />
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="2.7518e-02 3.9252e-02 -6.6502e-02" />
      <mass value="3.228604" />
      <inertia ixx="3.7242e-02" ixy="-4.7610e-03" ixz="-1.1396e-02" iyy="3.6155e-02" iyz="-1.2805e-02" izz="1.0830e-02" />
    </inertial>
  </link>
  <link name="panda_link3_sc">
  </link>
  <joint name="panda_link3_sc_joint" type="fixed">
    <origin rpy="0 0 0" />
    <parent link="panda_link3" />
    <child link="panda_link3_sc" />
  </joint>
  <joint name="panda_joint3" type="revolute">
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-2.8973" soft_upper_limit="2.8973" />
    <origin rpy="1.5707963267948966 0 0" xyz="0 -0.316 0" />
    <parent link="panda_link2" />
    <child link="panda_link3" />
    <axis xyz="0 0 1" />
    <limit effort="87" lower="-2.8973" upper="2.8973" velocity="2.1750" />
    <dynamics D="1" K="7000" damping="0.003" friction="0.0" mu_coulomb="0" mu_viscous="16" />
  </joint>
  <link name="panda_link4">
    <visual>
      <geometry>
        <mesh filename="package://franka_description/meshes/visual/link4.dae" />
      </geometry>
    </visual>
    <collision>
      <geometry>
        <mesh filename="package://franka_description/meshes/collision/link4.stl" />
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="-5.317e-02 1.04419e-01 2.7454e-02" />
      <mass value="3.587895" />
      <inertia ixx="2.5853e-02" ixy="7.7960e-03" ixz="-1.3320e-03" iyy="1.9552e-02" iyz="8.6410e-03" izz="2.8323e-02" />
    </inertial>
  </link>
  <link name="panda_link4_sc">
  </link>
  <joint name="panda_link4_sc_joint" type="fixed">
    <origin rpy="0 0 0" />
    <parent link="panda_link4" />
    <child link="panda_link4_sc" />
  </joint>
  <joint name="panda_joint4" type="revolute">
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-3.0718" soft_upper_limit="-0.0698" />
    <origin rpy="1.5707963267948966 0 0" xyz="0.0825 0 0" />
    <parent link="panda_link3" />
    <child link="panda_link4" />
    <axis xyz="0 0 1" />
    <limit effort="87" lower="-3.0718" upper="-0.0698" velocity="2.1750" />
    <dynamics D="1" K="7000" damping="0.003" friction="0.0" mu_coulomb="0" mu_viscous="16" />
  </joint>
  <link name="panda_link5">
    <visual>
      <geometry>
        <mesh filename="package://franka_description/meshes/visual/link5.dae" />
      </geometry>
    </visual>
    <collision>
      <geometry>
        <mesh filename="package://franka_description/meshes/collision/link5.stl" />
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="-1.1953e-02 4.1065e-02 -3.8437e-02" />
      <mass value="1.225946" />
      <inertia ixx="3.5549e-02" ixy="-2.1170e-03" ixz="-4.0370e-03" iyy="2.9474e-02" iyz="2.2900e-04" izz="8.6270e-03" />
    </inertial>
  </link>
  <link name="panda_link5_sc">
  </link>
  <joint name="panda_link5_sc_joint" type="fixed">
    <origin rpy="0 0 0" />
    <parent link="panda_link5" />
    <child link="panda_link5_sc" />
  </joint>
  <joint name="panda_joint5" type="revolute">
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-2.8973" soft_upper_limit="2.8973" />
    <origin rpy="-1.5707963267948966 0 0" xyz="-0.0825 0.384 0" />
    <parent link="panda_link4" />
    <child link="panda_link5" />
    <axis xyz="0 0 1" />
    <limit effort="12" lower="-2.8973" upper="2.8973" velocity="2.6100" />
    <dynamics D="1" K="7000" damping="0.003" friction="0.0" mu_coulomb="0" mu_viscous="16" />
  </joint>
  <link name="panda_link6">
    <visual>
      <geometry>
        <mesh filename="package://franka_description/meshes/visual/link6.dae" />
      </geometry>
    </visual>
    <collision>
      <geometry>
        <mesh filename="package://franka_description/meshes/collision/link6.stl" />
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="6.0149e-02 -1.4117e-02 -1.0517e-02" />
      <mass value="1.666555" />
      <inertia ixx="1.9640e-03" ixy="1.0900e-04" ixz="-1.1580e-03" iyy="4.3540e-03" iyz="3.4100e-04" izz="5.4330e-03" />
    </inertial>
  </link>
  <link name="panda_link6_sc">
  </link>
  <joint name="panda_link6_sc_joint" type="fixed">
    <origin rpy="0 0 0" />
    <parent link="panda_link6" />
    <child link="panda_link6_sc" />
  </joint>
  <joint name="panda_joint6" type="revolute">
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-0.0175" soft_upper_limit="3.7525" />
    <origin rpy="1.5707963267948966 0 0" xyz="0 0 0" />
    <parent link="panda_link5" />
    <child link="panda_link6" />
    <axis xyz="0 0 1" />
    <limit effort="12" lower="-0.0175" upper="3.7525" velocity="2.6100" />
    <dynamics D="1" K="7000" damping="0.003" friction="0.0" mu_coulomb="0" mu_viscous="16" />
  </joint>
  <link name="panda_link7">
    <visual>
      <geometry>
        <mesh filename="package://franka_description/meshes/visual/link7.dae" />
      </geometry>
    </visual>
    <collision>
      <geometry>
        <mesh filename="package://franka_description/meshes/collision/link7.stl" />
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="1.0517e-02 -4.252e-03 6.1597e-02" />
      <mass value="7.35522e-01" />
      <inertia ixx="1.2516e-02" ixy="-4.2800e-04" ixz="-1.1960e-03" iyy="1.0027e-02" iyz="-7.4100e-04" izz="4.8150e-03" />
    </inertial>
  </link>
  <link name="panda_link7_sc">
  </link>
  <joint name="panda_link7_sc_joint" type="fixed">
    <origin rpy="0 0 0.7853981633974483" />
    <parent link="panda_link7" />
    <child link="panda_link7_sc" />
  </joint>
  <joint name="panda_joint7" type="revolute">
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-2.8973" soft_upper_limit="2.8973" />
    <origin rpy="1.5707963267948966 0 0" xyz="0.088 0 0" />
    <parent link="panda_link6" />
    <child link="panda_link7" />
    <axis xyz="0 0 1" />
    <limit effort="12" lower="-2.8973" upper="2.8973" velocity="2.6100" />
    <dynamics D="1" K="7000" damping="0.003" friction="0.0" mu_coulomb="0" mu_viscous="16" />
  </joint>
  <link name="panda_link8" />
  <joint name="panda_joint8" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.107" />
    <parent link="panda_link7" />
    <child link="panda_link8" />
  </joint>
</robot>
