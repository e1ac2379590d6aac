<?xml version="1.0"?>
<!--
  Humanoid-like benchmark tree, 31 revolute joints, written by scripts/generate_tree_models.py
  (do not edit by hand). Load it with a free-flyer root: tether_rbd
  `Model::from_urdf_file_with_free_flyer`, Pinocchio `buildModelFromUrdf(path,
  JointModelFreeFlyer())`; then nq = 38, nv = 37.

  Root link `pelvis`; two 6-DOF legs (hip yaw z, hip roll x, hip pitch y, knee y, ankle pitch y,
  ankle roll x), a 3-DOF torso (yaw z, pitch y, roll x) carrying `chest`, on it two 7-DOF arms
  (shoulder pitch y, roll x, yaw z, elbow y, wrist yaw z, pitch y, roll x) and a 2-DOF neck (yaw z,
  pitch y) carrying `head`. About 1.95 m tall and 76 kg: segment masses and lengths in the
  proportions of adult anthropometric tables (Winter, Biomechanics and Motor Control of Human
  Movement, 4th ed., Table 4.1), each segment a solid box or cylinder (principal axes along the link
  frame, inertia about the centre of mass), each actuator link a small cylinder. x forward, y
  left, z up, all joint angles zero = standing with arms down. Frames: `l_sole`, `r_sole`, `l_palm`,
  `r_palm` (massless fixed children), `head`.
-->
<robot name="humanoid">
  <link name="pelvis">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="9"/>
      <inertia ixx="0.084375" ixy="0" ixz="0" iyy="0.046875" iyz="0" izz="0.0975"/>
    </inertial>
  </link>
  <joint name="l_hip_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="l_hip_yaw_link"/>
    <origin xyz="0 0.09 -0.08" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="150" velocity="8"/>
  </joint>
  <link name="l_hip_yaw_link">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.00115833" ixy="0" ixz="0" iyy="0.00115833" iyz="0" izz="0.00125"/>
    </inertial>
  </link>
  <joint name="l_hip_roll" type="revolute">
    <parent link="l_hip_yaw_link"/>
    <child link="l_hip_roll_link"/>
    <origin xyz="0 0 -0.06" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.6" upper="2.6" effort="150" velocity="8"/>
  </joint>
  <link name="l_hip_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.0015" ixy="0" ixz="0" iyy="0.00175" iyz="0" izz="0.00175"/>
    </inertial>
  </link>
  <joint name="l_hip_pitch" type="revolute">
    <parent link="l_hip_roll_link"/>
    <child link="l_hip_pitch_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="200" velocity="8"/>
  </joint>
  <link name="l_hip_pitch_link">
    <inertial>
      <origin xyz="0 0 -0.18" rpy="0 0 0"/>
      <mass value="7"/>
      <inertia ixx="0.114333" ixy="0" ixz="0" iyy="0.114333" iyz="0" izz="0.0228667"/>
    </inertial>
  </link>
  <joint name="l_knee" type="revolute">
    <parent link="l_hip_pitch_link"/>
    <child link="l_knee_link"/>
    <origin xyz="0 0 -0.42" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.6" effort="250" velocity="8"/>
  </joint>
  <link name="l_knee_link">
    <inertial>
      <origin xyz="0 0 -0.17" rpy="0 0 0"/>
      <mass value="3.2"/>
      <inertia ixx="0.0497067" ixy="0" ixz="0" iyy="0.0497067" iyz="0" izz="0.00533333"/>
    </inertial>
  </link>
  <joint name="l_ankle_pitch" type="revolute">
    <parent link="l_knee_link"/>
    <child link="l_ankle_pitch_link"/>
    <origin xyz="0 0 -0.42" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="150" velocity="8"/>
  </joint>
  <link name="l_ankle_pitch_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000373333" ixy="0" ixz="0" iyy="0.00032" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="l_ankle_roll" type="revolute">
    <parent link="l_ankle_pitch_link"/>
    <child link="l_ankle_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.6" upper="2.6" effort="150" velocity="8"/>
  </joint>
  <link name="l_ankle_roll_link">
    <inertial>
      <origin xyz="0.04 0 -0.05" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.00113333" ixy="0" ixz="0" iyy="0.0051" iyz="0" izz="0.00563333"/>
    </inertial>
  </link>
  <joint name="l_sole_joint" type="fixed">
    <parent link="l_ankle_roll_link"/>
    <child link="l_sole"/>
    <origin xyz="0.04 0 -0.08" rpy="0 0 0"/>
  </joint>
  <link name="l_sole"/>
  <joint name="r_hip_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="r_hip_yaw_link"/>
    <origin xyz="0 -0.09 -0.08" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="150" velocity="8"/>
  </joint>
  <link name="r_hip_yaw_link">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.00115833" ixy="0" ixz="0" iyy="0.00115833" iyz="0" izz="0.00125"/>
    </inertial>
  </link>
  <joint name="r_hip_roll" type="revolute">
    <parent link="r_hip_yaw_link"/>
    <child link="r_hip_roll_link"/>
    <origin xyz="0 0 -0.06" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.6" upper="2.6" effort="150" velocity="8"/>
  </joint>
  <link name="r_hip_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.0015" ixy="0" ixz="0" iyy="0.00175" iyz="0" izz="0.00175"/>
    </inertial>
  </link>
  <joint name="r_hip_pitch" type="revolute">
    <parent link="r_hip_roll_link"/>
    <child link="r_hip_pitch_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="200" velocity="8"/>
  </joint>
  <link name="r_hip_pitch_link">
    <inertial>
      <origin xyz="0 0 -0.18" rpy="0 0 0"/>
      <mass value="7"/>
      <inertia ixx="0.114333" ixy="0" ixz="0" iyy="0.114333" iyz="0" izz="0.0228667"/>
    </inertial>
  </link>
  <joint name="r_knee" type="revolute">
    <parent link="r_hip_pitch_link"/>
    <child link="r_knee_link"/>
    <origin xyz="0 0 -0.42" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.6" effort="250" velocity="8"/>
  </joint>
  <link name="r_knee_link">
    <inertial>
      <origin xyz="0 0 -0.17" rpy="0 0 0"/>
      <mass value="3.2"/>
      <inertia ixx="0.0497067" ixy="0" ixz="0" iyy="0.0497067" iyz="0" izz="0.00533333"/>
    </inertial>
  </link>
  <joint name="r_ankle_pitch" type="revolute">
    <parent link="r_knee_link"/>
    <child link="r_ankle_pitch_link"/>
    <origin xyz="0 0 -0.42" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="150" velocity="8"/>
  </joint>
  <link name="r_ankle_pitch_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000373333" ixy="0" ixz="0" iyy="0.00032" iyz="0" izz="0.000373333"/>
    </inertial>
  </link>
  <joint name="r_ankle_roll" type="revolute">
    <parent link="r_ankle_pitch_link"/>
    <child link="r_ankle_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.6" upper="2.6" effort="150" velocity="8"/>
  </joint>
  <link name="r_ankle_roll_link">
    <inertial>
      <origin xyz="0.04 0 -0.05" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.00113333" ixy="0" ixz="0" iyy="0.0051" iyz="0" izz="0.00563333"/>
    </inertial>
  </link>
  <joint name="r_sole_joint" type="fixed">
    <parent link="r_ankle_roll_link"/>
    <child link="r_sole"/>
    <origin xyz="0.04 0 -0.08" rpy="0 0 0"/>
  </joint>
  <link name="r_sole"/>
  <joint name="torso_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="torso_yaw_link"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="300" velocity="6"/>
  </joint>
  <link name="torso_yaw_link">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.0012" ixy="0" ixz="0" iyy="0.0012" iyz="0" izz="0.0018"/>
    </inertial>
  </link>
  <joint name="torso_pitch" type="revolute">
    <parent link="torso_yaw_link"/>
    <child link="torso_pitch_link"/>
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="300" velocity="6"/>
  </joint>
  <link name="torso_pitch_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.0021" ixy="0" ixz="0" iyy="0.0018" iyz="0" izz="0.0021"/>
    </inertial>
  </link>
  <joint name="torso_roll" type="revolute">
    <parent link="torso_pitch_link"/>
    <child link="chest"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="300" velocity="6"/>
  </joint>
  <link name="chest">
    <inertial>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <mass value="22"/>
      <inertia ixx="0.583183" ixy="0" ixz="0" iyy="0.459983" iyz="0" izz="0.300667"/>
    </inertial>
  </link>
  <joint name="l_shoulder_pitch" type="revolute">
    <parent link="chest"/>
    <child link="l_shoulder_pitch_link"/>
    <origin xyz="0 0.2 0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="60" velocity="8"/>
  </joint>
  <link name="l_shoulder_pitch_link">
    <inertial>
      <origin xyz="0 0.03 0" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.000831667" ixy="0" ixz="0" iyy="0.00081" iyz="0" izz="0.000831667"/>
    </inertial>
  </link>
  <joint name="l_shoulder_roll" type="revolute">
    <parent link="l_shoulder_pitch_link"/>
    <child link="l_shoulder_roll_link"/>
    <origin xyz="0 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.6" upper="2.6" effort="60" velocity="8"/>
  </joint>
  <link name="l_shoulder_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0006075" ixy="0" ixz="0" iyy="0.00062375" iyz="0" izz="0.00062375"/>
    </inertial>
  </link>
  <joint name="l_shoulder_yaw" type="revolute">
    <parent link="l_shoulder_roll_link"/>
    <child link="l_shoulder_yaw_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="60" velocity="8"/>
  </joint>
  <link name="l_shoulder_yaw_link">
    <inertial>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <mass value="1.9"/>
      <inertia ixx="0.0133752" ixy="0" ixz="0" iyy="0.0133752" iyz="0" izz="0.00192375"/>
    </inertial>
  </link>
  <joint name="l_elbow" type="revolute">
    <parent link="l_shoulder_yaw_link"/>
    <child link="l_elbow_link"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.6" effort="60" velocity="8"/>
  </joint>
  <link name="l_elbow_link">
    <inertial>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <mass value="1.1"/>
      <inertia ixx="0.00663667" ixy="0" ixz="0" iyy="0.00663667" iyz="0" izz="0.00088"/>
    </inertial>
  </link>
  <joint name="l_wrist_yaw" type="revolute">
    <parent link="l_elbow_link"/>
    <child link="l_wrist_yaw_link"/>
    <origin xyz="0 0 -0.26" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="60" velocity="8"/>
  </joint>
  <link name="l_wrist_yaw_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.00013" ixy="0" ixz="0" iyy="0.00013" iyz="0" izz="0.000135"/>
    </inertial>
  </link>
  <joint name="l_wrist_pitch" type="revolute">
    <parent link="l_wrist_yaw_link"/>
    <child link="l_wrist_pitch_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="60" velocity="8"/>
  </joint>
  <link name="l_wrist_pitch_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="8.66667e-05" ixy="0" ixz="0" iyy="9e-05" iyz="0" izz="8.66667e-05"/>
    </inertial>
  </link>
  <joint name="l_wrist_roll" type="revolute">
    <parent link="l_wrist_pitch_link"/>
    <child link="l_wrist_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.6" upper="2.6" effort="60" velocity="8"/>
  </joint>
  <link name="l_wrist_roll_link">
    <inertial>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <mass value="0.45"/>
      <inertia ixx="0.0012" ixy="0" ixz="0" iyy="0.00102" iyz="0" izz="0.0003"/>
    </inertial>
  </link>
  <joint name="l_palm_joint" type="fixed">
    <parent link="l_wrist_roll_link"/>
    <child link="l_palm"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
  </joint>
  <link name="l_palm"/>
  <joint name="neck_yaw" type="revolute">
    <parent link="chest"/>
    <child link="neck_yaw_link"/>
    <origin xyz="0 0 0.45" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2" upper="1.2" effort="30" velocity="6"/>
  </joint>
  <link name="neck_yaw_link">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.00035" ixy="0" ixz="0" iyy="0.00035" iyz="0" izz="0.0004"/>
    </inertial>
  </link>
  <joint name="neck_pitch" type="revolute">
    <parent link="neck_yaw_link"/>
    <child link="head"/>
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" effort="30" velocity="6"/>
  </joint>
  <link name="head">
    <inertial>
      <origin xyz="0.02 0 0.12" rpy="0 0 0"/>
      <mass value="4.5"/>
      <inertia ixx="0.0312" ixy="0" ixz="0" iyy="0.0366" iyz="0" izz="0.0246"/>
    </inertial>
  </link>
  <joint name="r_shoulder_pitch" type="revolute">
    <parent link="chest"/>
    <child link="r_shoulder_pitch_link"/>
    <origin xyz="0 -0.2 0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="60" velocity="8"/>
  </joint>
  <link name="r_shoulder_pitch_link">
    <inertial>
      <origin xyz="0 -0.03 0" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.000831667" ixy="0" ixz="0" iyy="0.00081" iyz="0" izz="0.000831667"/>
    </inertial>
  </link>
  <joint name="r_shoulder_roll" type="revolute">
    <parent link="r_shoulder_pitch_link"/>
    <child link="r_shoulder_roll_link"/>
    <origin xyz="0 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.6" upper="2.6" effort="60" velocity="8"/>
  </joint>
  <link name="r_shoulder_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0006075" ixy="0" ixz="0" iyy="0.00062375" iyz="0" izz="0.00062375"/>
    </inertial>
  </link>
  <joint name="r_shoulder_yaw" type="revolute">
    <parent link="r_shoulder_roll_link"/>
    <child link="r_shoulder_yaw_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="60" velocity="8"/>
  </joint>
  <link name="r_shoulder_yaw_link">
    <inertial>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <mass value="1.9"/>
      <inertia ixx="0.0133752" ixy="0" ixz="0" iyy="0.0133752" iyz="0" izz="0.00192375"/>
    </inertial>
  </link>
  <joint name="r_elbow" type="revolute">
    <parent link="r_shoulder_yaw_link"/>
    <child link="r_elbow_link"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.6" effort="60" velocity="8"/>
  </joint>
  <link name="r_elbow_link">
    <inertial>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <mass value="1.1"/>
      <inertia ixx="0.00663667" ixy="0" ixz="0" iyy="0.00663667" iyz="0" izz="0.00088"/>
    </inertial>
  </link>
  <joint name="r_wrist_yaw" type="revolute">
    <parent link="r_elbow_link"/>
    <child link="r_wrist_yaw_link"/>
    <origin xyz="0 0 -0.26" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="60" velocity="8"/>
  </joint>
  <link name="r_wrist_yaw_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.00013" ixy="0" ixz="0" iyy="0.00013" iyz="0" izz="0.000135"/>
    </inertial>
  </link>
  <joint name="r_wrist_pitch" type="revolute">
    <parent link="r_wrist_yaw_link"/>
    <child link="r_wrist_pitch_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="60" velocity="8"/>
  </joint>
  <link name="r_wrist_pitch_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="8.66667e-05" ixy="0" ixz="0" iyy="9e-05" iyz="0" izz="8.66667e-05"/>
    </inertial>
  </link>
  <joint name="r_wrist_roll" type="revolute">
    <parent link="r_wrist_pitch_link"/>
    <child link="r_wrist_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.6" upper="2.6" effort="60" velocity="8"/>
  </joint>
  <link name="r_wrist_roll_link">
    <inertial>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <mass value="0.45"/>
      <inertia ixx="0.0012" ixy="0" ixz="0" iyy="0.00102" iyz="0" izz="0.0003"/>
    </inertial>
  </link>
  <joint name="r_palm_joint" type="fixed">
    <parent link="r_wrist_roll_link"/>
    <child link="r_palm"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
  </joint>
  <link name="r_palm"/>
</robot>
