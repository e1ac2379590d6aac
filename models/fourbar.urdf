<?xml version="1.0"?>
<!--
  Planar four-bar linkage (Grashof crank-rocker) written as a tree, to be closed by a loop
  constraint between the frames `coupler_end` and `rocker_end`.

  Source: link lengths and masses are our choice (no published mechanism): ground
  O2O4 = d = 0.40 m, crank a = 0.10 m, coupler b = 0.35 m, rocker c = 0.30 m. Grashof:
  s + l = 0.10 + 0.40 = 0.50 < p + q = 0.35 + 0.30 = 0.65, the shortest link is the crank and it
  is adjacent to the ground, so the crank turns fully and the rocker oscillates.
  Each link is a uniform rod of 2 kg/m and radius r = 0.01 m (crank 0.2 kg, coupler 0.7 kg,
  rocker 0.6 kg) along its link-frame x axis, centre of mass at mid-length, inertia about the
  centre of mass ixx = m r^2 / 2, iyy = izz = m (3 r^2 + L^2) / 12.

  Frames and conventions. World z is up and gravity is (0, 0, -9.81). Both ground joints have
  rpy (pi/2, 0, 0) as in planar2.urdf: their x axes are world x, their y axes world z (up) and
  the joint axes (z) world -y, so the mechanism moves in the vertical world x-z plane (the
  normal of a planar loop closure is world y). The crank joint `crank_joint` is at the world
  origin O2, the rocker joint `rocker_joint` at O4 = (0.40, 0, 0); the coupler joint
  `coupler_joint` is at the crank's end. With all angles zero every link points along world +x;
  the crank angle q1 and the rocker angle q3 are the angles of Freudenstein's equation (from the
  ground line O2 -> O4, counter-clockwise when seen from world -y), the coupler's absolute angle
  is q1 + q2. Continuous joints. `coupler_end` = free end of the coupler (0.35 m along its x),
  `rocker_end` = free end of the rocker (0.30 m along its x).
-->
<robot name="fourbar">
  <link name="base_link"/>

  <joint name="crank_joint" type="continuous">
    <parent link="base_link"/>
    <child link="crank"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="crank">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="1.0e-5" ixy="0" ixz="0" iyy="1.7166666666666667e-4" iyz="0" izz="1.7166666666666667e-4"/>
    </inertial>
  </link>

  <joint name="coupler_joint" type="continuous">
    <parent link="crank"/>
    <child link="coupler"/>
    <origin xyz="0.10 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="coupler">
    <inertial>
      <origin xyz="0.175 0 0" rpy="0 0 0"/>
      <mass value="0.7"/>
      <inertia ixx="3.5e-5" ixy="0" ixz="0" iyy="7.163333333333333e-3" iyz="0" izz="7.163333333333333e-3"/>
    </inertial>
  </link>

  <joint name="coupler_end_joint" type="fixed">
    <parent link="coupler"/>
    <child link="coupler_end"/>
    <origin xyz="0.35 0 0" rpy="0 0 0"/>
  </joint>
  <link name="coupler_end"/>

  <joint name="rocker_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rocker"/>
    <origin xyz="0.40 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="rocker">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="3.0e-5" ixy="0" ixz="0" iyy="4.515e-3" iyz="0" izz="4.515e-3"/>
    </inertial>
  </link>

  <joint name="rocker_end_joint" type="fixed">
    <parent link="rocker"/>
    <child link="rocker_end"/>
    <origin xyz="0.30 0 0" rpy="0 0 0"/>
  </joint>
  <link name="rocker_end"/>
</robot>
