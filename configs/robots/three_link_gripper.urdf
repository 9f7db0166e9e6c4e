<?xml version="1.0"?>
<!-- configs/robots/three_link_planar.urdf's arm (the same three rods, our own numbers) as a tree:
     a rotated base frame and a gripper with two fingers, the shapes published descriptions have.
       world to base, a fixed joint of rpy (pi/2, 0, 0) lifted 0.2 m: the arm's x-y plane is the world's x-z plane, so
         with gravity (0, 0, -9.81) m/s^2 in the world (the chain's base when `arm.base` is not
         given) the arm moves in a vertical plane under gravity;
       link3 to hand (a 0.4 kg box at the tip, fixed), hand to left_finger and right_finger
         (prismatic along y, 0.05 kg each): a tree whose leaves are the two fingers, so the chain needs
         `arm.tip: hand` (without it the candidate tips are listed); with `arm.lump_past_tip: true`
         the fingers at their zero opening (+-0.02 m in y) are lumped into the hand.
     The hand-pruned chain (world, base, link1-3, hand) is tests/data/three_link_gripper_pruned.urdf. -->
<robot name="three_link_gripper">
  <link name="world"/>
  <joint name="base_mount" type="fixed">
    <parent link="world"/>
    <child link="base"/>
    <origin xyz="0 0 0.2" rpy="1.5707963267948966 0 0"/>
  </joint>
  <link name="base"/>
  <joint name="joint1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" effort="60" velocity="3.0"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.041666666666666664" iyz="0" izz="0.041666666666666664"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://no_such_package/meshes/link1.stl"/>
      </geometry>
    </visual>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" effort="40" velocity="3.0"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/>
    </inertial>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" effort="20" velocity="3.0"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.0075" iyz="0" izz="0.0075"/>
    </inertial>
  </link>
  <joint name="hand_joint" type="fixed">
    <parent link="link3"/>
    <child link="hand"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
  </joint>
  <link name="hand">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <!-- a 0.04 x 0.08 x 0.04 m box: m (b^2 + c^2) / 12 -->
      <inertia ixx="0.00026666666666666668" ixy="0" ixz="0" iyy="0.00010666666666666668" iyz="0" izz="0.00026666666666666668"/>
    </inertial>
  </link>
  <joint name="left_finger_joint" type="prismatic">
    <parent link="hand"/>
    <child link="left_finger"/>
    <origin xyz="0.05 0.02 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.03" effort="20" velocity="0.1"/>
  </joint>
  <link name="left_finger">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1e-06" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/>
    </inertial>
  </link>
  <joint name="right_finger_joint" type="prismatic">
    <parent link="hand"/>
    <child link="right_finger"/>
    <origin xyz="0.05 -0.02 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.03" effort="20" velocity="0.1"/>
  </joint>
  <link name="right_finger">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1e-06" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/>
    </inertial>
  </link>
</robot>
