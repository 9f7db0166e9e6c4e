<?xml version="1.0"?>
<!-- A three-link planar arm of uniform slender rods (our own numbers, chosen for a task like the
     thesis's at a smaller scale): lengths 0.5, 0.4, 0.3 m, masses 2.0, 1.5, 1.0 kg, each rod's
     centre of mass at its middle (Li/2, 0, 0) with inertia m Li^2 / 12 about the COM (about y
     and z; zero about the rod's own axis x). All joints rotate about z; the arm moves in the
     x-y plane (for a vertical arm, plant.gravity: [0, -9.81, 0]; a number is along -z, normal
     to the plane). The tool frame is the tip of link 3.
     Closed-form check (tests/urdf_arm_test.cpp): M = sum_k m_k Jk^T Jk + (m_k Lk^2/12) wk^T wk with
     Jk the Jacobian of rod k's COM and wk = [1..1 (k ones), 0..]; V = sum_k m_k Jk^T (dJk dq). -->
<robot name="three_link_planar">
  <link name="base"/>
  <joint name="joint1" type="continuous">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <mass value="2.0"/>
      <!-- 2.0 * 0.5^2 / 12 -->
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.041666666666666664" iyz="0" izz="0.041666666666666664"/>
    </inertial>
  </link>
  <joint name="joint2" type="continuous">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <!-- 1.5 * 0.4^2 / 12 -->
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/>
    </inertial>
  </link>
  <joint name="joint3" type="continuous">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <!-- 1.0 * 0.3^2 / 12 -->
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.0075" iyz="0" izz="0.0075"/>
    </inertial>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="link3"/>
    <child link="tool"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tool"/>
</robot>
