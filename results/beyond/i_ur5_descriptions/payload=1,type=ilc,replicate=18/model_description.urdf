<?xml version="1.0"?>
<!-- Universal Robots UR5, a six-joint vertical arm (give gravity (0, 0, -9.81) m/s^2, base z up).
     Source: Universal Robots, "DH parameters for calculations of kinematics and dynamics"
     (universal-robots.com/articles/ur/application-installation/dh-parameters-for-calculations-
     of-kinematics-and-dynamics/), UR5 table:
       d     = 0.089159, 0, 0, 0.10915, 0.09465, 0.0823 m
       a     = 0, -0.425, -0.39225, 0, 0, 0 m
       alpha = pi/2, 0, 0, pi/2, -pi/2, 0 rad
       mass  = 3.7, 8.393, 2.275, 1.219, 1.219, 0.1879 kg
       centre of mass in DH frame i: [0, -0.02561, 0.00193], [0.2125, 0, 0.11336], [0.15, 0, 0.0265],
         [0, -0.0018, 0.01634], [0, 0.0018, 0.01634], [0, 0, -0.001159] m
     Frames: link i's URDF frame is DH frame i-1 turned by q_i about its z axis, so joint i's
     <origin> is Tz(d_{i-1}) Tx(a_{i-1}) Rx(alpha_{i-1}), i.e. xyz = (a_{i-1}, 0, d_{i-1}),
     rpy = (alpha_{i-1}, 0, 0); the COM of link i is (a_i, 0, d_i) + Rx(alpha_i) c_i with rpy
     (alpha_i, 0, 0), so the inertia tensor is in DH frame i's axes. The tool frame is DH frame 6
     (the flange). Joint limits are not modelled.
     Rotational inertia: NOT published by UR. Ours: uniform solid cylinders about the COM, radius
     0.06 m (links 1-3) and 0.045 m (links 4-6), length 0.1, 0.425, 0.39225, 0.1, 0.1, 0.0823 m,
     axis along DH y1, x2, x3, z4, z5, z6: I_axis = m r^2 / 2, I_perp = m (3 r^2 + l^2) / 12.
     Checked against an independent DH computation (tests/urdf_arm_test.cpp). -->
<robot name="ur5">
  <link name="base"/>
  <joint name="joint1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.15"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0 -0.00193 0.063549" rpy="1.5707963267948966 0 0"/>
      <mass value="3.7"/>
      <inertia ixx="0.006413" ixy="0" ixz="0" iyy="0.00666" iyz="0" izz="0.006413"/>
    </inertial>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.089159" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.15"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="-0.2125 0 0.11336" rpy="0 0 0"/>
      <mass value="8.393"/>
      <inertia ixx="0.0151074" ixy="0" ixz="0" iyy="0.133886" iyz="0" izz="0.133886"/>
    </inertial>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.15"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="-0.24225 0 0.0265" rpy="0 0 0"/>
      <mass value="2.275"/>
      <inertia ixx="0.004095" ixy="0" ixz="0" iyy="0.031217" iyz="0" izz="0.031217"/>
    </inertial>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="-0.39225 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.15"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="0 -0.01634 0.10735" rpy="1.5707963267948966 0 0"/>
      <mass value="1.219"/>
      <inertia ixx="0.0016329" ixy="0" ixz="0" iyy="0.0016329" iyz="0" izz="0.0012343"/>
    </inertial>
  </link>
  <joint name="joint5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0 0.10915" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.15"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="0 0.01634 0.09285" rpy="-1.5707963267948966 0 0"/>
      <mass value="1.219"/>
      <inertia ixx="0.0016329" ixy="0" ixz="0" iyy="0.0016329" iyz="0" izz="0.0012343"/>
    </inertial>
  </link>
  <joint name="joint6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0.09465" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.15"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="0 0 0.081141" rpy="0 0 0"/>
      <mass value="0.1879"/>
      <inertia ixx="0.00020118" ixy="0" ixz="0" iyy="0.00020118" iyz="0" izz="0.00019025"/>
    </inertial>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="link6"/>
    <child link="tool"/>
    <origin xyz="0 0 0.0823" rpy="0 0 0"/>
  </joint>
  <link name="tool"/>
</robot>
