<?xml version="1.0"?>
<!--
  Schunk LWA-4D, 7 DOF, with a simple fixed parallel gripper. Written by hand for tooluse; no meshes.

  Kinematics: the post-2015 ROS description (ipa320/schunk_modular_robotics,
  schunk_description/urdf/lwa4d/lwa4d.urdf.xacro), see /work/shared/notes/lwa4d.md:
  every joint turns about its local +z; limits already include the 0.02 rad safety margin.
  At q = 0 the arm points straight up: shoulder (joints 1-3) z = 0.240, elbow (joint 4)
  z = 0.568, wrist (joints 5-7) z = 0.891, flange z = 0.9734, tcp z = 1.0934, all with the
  base's orientation (tcp +z = approach direction).

  Geometry: primitives only, identical in <visual> and <collision>. Roll links (1, 3, 5, 7)
  carry a cylinder along their z axis; pitch links (2, 4, 6) carry the joint sphere
  (shoulder / elbow / wrist) and a cylinder along their x axis, which is the arm's direction.
  Adjacent links touch or overlap by a few millimetres at the spheres: self-collision is NOT
  checked (DART's default), so this is harmless; enable it only with a collision filter for
  adjacent links.

  Inertia: realistic masses (links 1-7: 3.6, 2.0, 2.0, 1.2, 1.2, 1.9, 0.05 kg, the values the
  public description keeps commented out), each with the full inertia tensor of the link's
  main cylinder about its centre (ixx = iyy = m(3r^2 + h^2)/12, izz = m r^2/2 for a cylinder
  along z; axes permuted for a cylinder along x; all products zero). The inertial origin is
  the cylinder's centre.

  Frame links (lwa4d_flange, tcp) get a negligible explicit inertial (1e-6 kg): DART gives a
  link without <inertial> 1 kg and identity inertia, and warns about a zero mass.
-->
<robot name="lwa4d">
  <material name="schunk_grey"><color rgba="0.6 0.6 0.62 1"/></material>
  <material name="schunk_blue"><color rgba="0.15 0.3 0.6 1"/></material>
  <material name="gripper_dark"><color rgba="0.2 0.2 0.2 1"/></material>

  <!-- ============================== arm ============================== -->
  <link name="lwa4d_base_link">
    <inertial>  <!-- cylinder r=0.08 h=0.05 along z -->
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="7.233333e-03" ixy="0" ixz="0" iyy="7.233333e-03" iyz="0" izz="1.280000e-02"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.05"/></geometry>
      <material name="schunk_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.05"/></geometry>
    </collision>
  </link>

  <joint name="lwa4d_joint_1" type="revolute">
    <parent link="lwa4d_base_link"/>
    <child link="lwa4d_link_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1216" upper="3.1216" velocity="0.43633" effort="216"/>
    <dynamics damping="2.0" friction="0"/>
  </joint>
  <link name="lwa4d_link_1">
    <inertial>  <!-- main cylinder r=0.06 h=0.125 along z, z 0.05..0.175 -->
      <origin xyz="0 0 0.1125" rpy="0 0 0"/>
      <mass value="3.6"/>
      <inertia ixx="7.927500e-03" ixy="0" ixz="0" iyy="7.927500e-03" iyz="0" izz="6.480000e-03"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.125"/></geometry>
      <material name="schunk_blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.1125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.125"/></geometry>
    </collision>
  </link>

  <joint name="lwa4d_joint_2" type="revolute">
    <parent link="lwa4d_link_1"/>
    <child link="lwa4d_link_2"/>
    <origin xyz="0 0 0.240" rpy="-1.5707963267949 -1.5707963267949 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.12" upper="2.12" velocity="0.43633" effort="216"/>
    <dynamics damping="2.0" friction="0"/>
  </joint>
  <link name="lwa4d_link_2">
    <inertial>  <!-- main cylinder r=0.05 h=0.16 along x -->
      <origin xyz="0.08 0 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="2.500000e-03" ixy="0" ixz="0" iyy="5.516667e-03" iyz="0" izz="5.516667e-03"/>
    </inertial>
    <!-- shoulder sphere -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.07"/></geometry>
      <material name="schunk_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
    <!-- segment cylinder along this link's x axis (the arm's direction), x 0..0.16 -->
    <visual>
      <origin xyz="0.08 0 0" rpy="0 1.5707963267949 0"/>
      <geometry><cylinder radius="0.05" length="0.16"/></geometry>
      <material name="schunk_blue"/>
    </visual>
    <collision>
      <origin xyz="0.08 0 0" rpy="0 1.5707963267949 0"/>
      <geometry><cylinder radius="0.05" length="0.16"/></geometry>
    </collision>
  </link>

  <joint name="lwa4d_joint_3" type="revolute">
    <parent link="lwa4d_link_2"/>
    <child link="lwa4d_link_3"/>
    <origin xyz="0 0 0" rpy="1.5707963267949 0 1.5707963267949"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1216" upper="3.1216" velocity="0.4189" effort="81.5"/>
    <dynamics damping="1.0" friction="0"/>
  </joint>
  <link name="lwa4d_link_3">
    <inertial>  <!-- main cylinder r=0.05 h=0.108 along z, z 0.16..0.268 -->
      <origin xyz="0 0 0.214" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="3.194000e-03" ixy="0" ixz="0" iyy="3.194000e-03" iyz="0" izz="2.500000e-03"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.214" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.108"/></geometry>
      <material name="schunk_blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.214" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.108"/></geometry>
    </collision>
  </link>

  <joint name="lwa4d_joint_4" type="revolute">
    <parent link="lwa4d_link_3"/>
    <child link="lwa4d_link_4"/>
    <origin xyz="0 0 0.328" rpy="-1.5707963267949 -1.5707963267949 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.16" upper="2.16" velocity="0.4189" effort="81.5"/>
    <dynamics damping="1.0" friction="0"/>
  </joint>
  <link name="lwa4d_link_4">
    <inertial>  <!-- main cylinder r=0.045 h=0.16 along x -->
      <origin xyz="0.08 0 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="1.215000e-03" ixy="0" ixz="0" iyy="3.167500e-03" iyz="0" izz="3.167500e-03"/>
    </inertial>
    <!-- elbow sphere -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
      <material name="schunk_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
    <!-- segment cylinder along this link's x axis (the arm's direction), x 0..0.16 -->
    <visual>
      <origin xyz="0.08 0 0" rpy="0 1.5707963267949 0"/>
      <geometry><cylinder radius="0.045" length="0.16"/></geometry>
      <material name="schunk_blue"/>
    </visual>
    <collision>
      <origin xyz="0.08 0 0" rpy="0 1.5707963267949 0"/>
      <geometry><cylinder radius="0.045" length="0.16"/></geometry>
    </collision>
  </link>

  <joint name="lwa4d_joint_5" type="revolute">
    <parent link="lwa4d_link_4"/>
    <child link="lwa4d_link_5"/>
    <origin xyz="0 0 0" rpy="1.5707963267949 0 1.5707963267949"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1216" upper="3.1216" velocity="0.43633" effort="20.7"/>
    <dynamics damping="0.5" friction="0"/>
  </joint>
  <link name="lwa4d_link_5">
    <inertial>  <!-- main cylinder r=0.045 h=0.113 along z, z 0.16..0.273 -->
      <origin xyz="0 0 0.2165" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="1.884400e-03" ixy="0" ixz="0" iyy="1.884400e-03" iyz="0" izz="1.215000e-03"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.2165" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.113"/></geometry>
      <material name="schunk_blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.2165" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.113"/></geometry>
    </collision>
  </link>

  <joint name="lwa4d_joint_6" type="revolute">
    <parent link="lwa4d_link_5"/>
    <child link="lwa4d_link_6"/>
    <origin xyz="0 0 0.323" rpy="-1.5707963267949 -1.5707963267949 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.07" upper="2.07" velocity="1.2566" effort="15"/>
    <dynamics damping="0.2" friction="0"/>
  </joint>
  <link name="lwa4d_link_6">
    <inertial>  <!-- main cylinder r=0.045 h=0.07 along x -->
      <origin xyz="0.035 0 0" rpy="0 0 0"/>
      <mass value="1.9"/>
      <inertia ixx="1.923750e-03" ixy="0" ixz="0" iyy="1.737708e-03" iyz="0" izz="1.737708e-03"/>
    </inertial>
    <!-- wrist sphere -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
      <material name="schunk_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
    <!-- segment cylinder along this link's x axis (the arm's direction), x 0..0.07 -->
    <visual>
      <origin xyz="0.035 0 0" rpy="0 1.5707963267949 0"/>
      <geometry><cylinder radius="0.045" length="0.07"/></geometry>
      <material name="schunk_blue"/>
    </visual>
    <collision>
      <origin xyz="0.035 0 0" rpy="0 1.5707963267949 0"/>
      <geometry><cylinder radius="0.045" length="0.07"/></geometry>
    </collision>
  </link>

  <joint name="lwa4d_joint_7" type="revolute">
    <parent link="lwa4d_link_6"/>
    <child link="lwa4d_link_7"/>
    <origin xyz="0 0 0" rpy="1.5707963267949 0 1.5707963267949"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.94" upper="2.94" velocity="1.2566" effort="15"/>
    <dynamics damping="0.2" friction="0"/>
  </joint>
  <link name="lwa4d_link_7">
    <inertial>  <!-- main cylinder r=0.04 h=0.0124 along z, z 0.07..0.0824 -->
      <origin xyz="0 0 0.0762" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="2.064067e-05" ixy="0" ixz="0" iyy="2.064067e-05" iyz="0" izz="4.000000e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0762" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.0124"/></geometry>
      <material name="schunk_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0762" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.0124"/></geometry>
    </collision>
  </link>

  <joint name="lwa4d_flange_joint" type="fixed">
    <parent link="lwa4d_link_7"/>
    <child link="lwa4d_flange"/>
    <origin xyz="0 0 0.0824" rpy="0 0 0"/>
  </joint>
  <link name="lwa4d_flange">
    <inertial>  <!-- frame only: negligible mass -->
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-06"/>
      <inertia ixx="1e-11" ixy="0" ixz="0" iyy="1e-11" iyz="0" izz="1e-11"/>
    </inertial>
  </link>

  <!-- ==================== gripper (fixed, parallel) ==================== -->
  <joint name="gripper_palm_joint" type="fixed">
    <parent link="lwa4d_flange"/>
    <child link="gripper_palm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="gripper_palm">
    <!-- cylinder r 0.04, length 0.06 along flange +z, starting at the flange -->
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="2.800000e-04" ixy="0" ixz="0" iyy="2.800000e-04" iyz="0" izz="3.200000e-04"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.06"/></geometry>
      <material name="gripper_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.06"/></geometry>
    </collision>
  </link>
  <joint name="gripper_finger_left_joint" type="fixed">
    <parent link="gripper_palm"/>
    <child link="gripper_finger_left"/>
    <origin xyz="0.022 0 0.10" rpy="0 0 0"/>
  </joint>
  <link name="gripper_finger_left">
    <!-- box 0.01 x 0.02 x 0.06 centred at x = 0.022, z = 0.10: spans z 0.07..0.13 from the flange -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.666667e-05" ixy="0" ixz="0" iyy="1.541667e-05" iyz="0" izz="2.083333e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.01 0.02 0.06"/></geometry>
      <material name="gripper_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.01 0.02 0.06"/></geometry>
    </collision>
  </link>
  <joint name="gripper_finger_right_joint" type="fixed">
    <parent link="gripper_palm"/>
    <child link="gripper_finger_right"/>
    <origin xyz="-0.022 0 0.10" rpy="0 0 0"/>
  </joint>
  <link name="gripper_finger_right">
    <!-- box 0.01 x 0.02 x 0.06 centred at x = -0.022, z = 0.10: spans z 0.07..0.13 from the flange -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.666667e-05" ixy="0" ixz="0" iyy="1.541667e-05" iyz="0" izz="2.083333e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.01 0.02 0.06"/></geometry>
      <material name="gripper_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.01 0.02 0.06"/></geometry>
    </collision>
  </link>

  <!-- tool centre point: flange z + 0.12, flange orientation; +z = approach direction -->
  <joint name="tcp_joint" type="fixed">
    <parent link="gripper_palm"/>
    <child link="tcp"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
  </joint>
  <link name="tcp">
    <inertial>  <!-- frame only: negligible mass -->
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-06"/>
      <inertia ixx="1e-11" ixy="0" ixz="0" iyy="1e-11" iyz="0" izz="1e-11"/>
    </inertial>
  </link>
</robot>
