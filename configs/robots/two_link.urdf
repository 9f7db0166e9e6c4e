<?xml version="1.0"?>
<!-- The thesis's two-link planar arm (SPEC §1, thesis Table 4.2): L1 = L2 = 1 m, point masses
     m1 = m2 = 0.6 kg at the far end of each link, no link inertia. Both joints rotate about z;
     the arm moves in the x-y plane: for the vertical arm give plant.gravity: [0, -9.81, 0]
     (along -y, as the closed form's number g does; a number with this file is along -z, normal
     to the plane, and exerts no torque). A link's <inertial> origin is relative to its own link frame, which sits at the
     joint it turns on: the mass at the end of link i is at (Li, 0, 0). The tool frame is the tip
     of link 2. Must agree with the closed form (model/arm.hpp) to 1e-12 (tests/urdf_arm_test.cpp). -->
<robot name="two_link">
  <link name="base"/>
  <joint name="joint1" type="continuous">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="1 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="joint2" type="continuous">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="1 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="link2"/>
    <child link="tool"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tool"/>
</robot>
