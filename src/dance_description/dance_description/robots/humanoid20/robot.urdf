<?xml version="1.0"?>
<!-- generated from robot.xml by: python -m dance_description.urdf humanoid20 -->
<robot name="humanoid20">
  <link name="torso">
    <inertial>
      <origin xyz="-0.01 0 0.09" rpy="0 0 0" />
      <mass value="1.15" />
      <inertia ixx="0.0065" iyy="0.0052" izz="0.0042" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="-0.01 0 0.095" rpy="0 0 0" />
      <geometry>
        <box size="0.09 0.124 0.15" />
      </geometry>
    </visual>
    <visual>
      <origin xyz="-0.01 0 0.015" rpy="0 0 0" />
      <geometry>
        <box size="0.08 0.1 0.03" />
      </geometry>
    </visual>
  </link>
  <link name="head_pan_link">
    <inertial>
      <origin xyz="0 0 0.01" rpy="0 0 0" />
      <mass value="0.08" />
      <inertia ixx="3e-05" iyy="3e-05" izz="2e-05" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.005" rpy="0 0 0" />
      <geometry>
        <box size="0.0284 0.0342 0.0466" />
      </geometry>
    </visual>
  </link>
  <joint name="head_pan" type="revolute">
    <parent link="torso" />
    <child link="head_pan_link" />
    <origin xyz="0 0 0.18" rpy="0 0 0" />
    <axis xyz="0 0 1" />
    <limit lower="-1.5" upper="1.5" velocity="3.36" effort="4.1" />
  </joint>
  <link name="head_tilt_link">
    <inertial>
      <origin xyz="0.01 0 0.03" rpy="0 0 0" />
      <mass value="0.14" />
      <inertia ixx="0.00014" iyy="0.00013" izz="0.00011" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0.005 0 0.035" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.045" />
      </geometry>
    </visual>
    <visual>
      <origin xyz="0.045 0 0.04" rpy="0 0 0" />
      <geometry>
        <box size="0.008 0.06 0.024" />
      </geometry>
    </visual>
  </link>
  <joint name="head_tilt" type="revolute">
    <parent link="head_pan_link" />
    <child link="head_tilt_link" />
    <origin xyz="0 0 0.03" rpy="0 0 0" />
    <axis xyz="0 -1 0" />
    <limit lower="-0.6" upper="0.8" velocity="3.36" effort="4.1" />
  </joint>
  <link name="l_shoulder_pitch_link">
    <inertial>
      <origin xyz="0 0.015 0" rpy="0 0 0" />
      <mass value="0.08" />
      <inertia ixx="3e-05" iyy="3e-05" izz="3e-05" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0.015 0" rpy="0 0 0" />
      <geometry>
        <box size="0.0284 0.0342 0.0466" />
      </geometry>
    </visual>
  </link>
  <joint name="l_shoulder_pitch" type="revolute">
    <parent link="torso" />
    <child link="l_shoulder_pitch_link" />
    <origin xyz="0 0.082 0.15" rpy="0 0 0" />
    <axis xyz="0 -1 0" />
    <limit lower="-2.9" upper="2.9" velocity="3.36" effort="4.1" />
  </joint>
  <link name="l_shoulder_roll_link">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0" />
      <mass value="0.09" />
      <inertia ixx="6e-05" iyy="6e-05" izz="2e-05" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 -0.04" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.016" length="0.08" />
      </geometry>
    </visual>
  </link>
  <joint name="l_shoulder_roll" type="revolute">
    <parent link="l_shoulder_pitch_link" />
    <child link="l_shoulder_roll_link" />
    <origin xyz="0 0.03 0" rpy="0 0 0" />
    <axis xyz="1 0 0" />
    <limit lower="-0.2" upper="2.7" velocity="3.36" effort="4.1" />
  </joint>
  <link name="l_elbow_link">
    <inertial>
      <origin xyz="0 0 -0.055" rpy="0 0 0" />
      <mass value="0.1" />
      <inertia ixx="9e-05" iyy="9e-05" izz="2e-05" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 -0.055" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.014" length="0.11" />
      </geometry>
    </visual>
  </link>
  <joint name="l_elbow" type="revolute">
    <parent link="l_shoulder_roll_link" />
    <child link="l_elbow_link" />
    <origin xyz="0 0 -0.09" rpy="0 0 0" />
    <axis xyz="0 -1 0" />
    <limit lower="0" upper="2.4" velocity="3.36" effort="4.1" />
  </joint>
  <link name="r_shoulder_pitch_link">
    <inertial>
      <origin xyz="0 -0.015 0" rpy="0 0 0" />
      <mass value="0.08" />
      <inertia ixx="3e-05" iyy="3e-05" izz="3e-05" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 -0.015 0" rpy="0 0 0" />
      <geometry>
        <box size="0.0284 0.0342 0.0466" />
      </geometry>
    </visual>
  </link>
  <joint name="r_shoulder_pitch" type="revolute">
    <parent link="torso" />
    <child link="r_shoulder_pitch_link" />
    <origin xyz="0 -0.082 0.15" rpy="0 0 0" />
    <axis xyz="0 -1 0" />
    <limit lower="-2.9" upper="2.9" velocity="3.36" effort="4.1" />
  </joint>
  <link name="r_shoulder_roll_link">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0" />
      <mass value="0.09" />
      <inertia ixx="6e-05" iyy="6e-05" izz="2e-05" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 -0.04" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.016" length="0.08" />
      </geometry>
    </visual>
  </link>
  <joint name="r_shoulder_roll" type="revolute">
    <parent link="r_shoulder_pitch_link" />
    <child link="r_shoulder_roll_link" />
    <origin xyz="0 -0.03 0" rpy="0 0 0" />
    <axis xyz="1 0 0" />
    <limit lower="-2.7" upper="0.2" velocity="3.36" effort="4.1" />
  </joint>
  <link name="r_elbow_link">
    <inertial>
      <origin xyz="0 0 -0.055" rpy="0 0 0" />
      <mass value="0.1" />
      <inertia ixx="9e-05" iyy="9e-05" izz="2e-05" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 -0.055" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.014" length="0.11" />
      </geometry>
    </visual>
  </link>
  <joint name="r_elbow" type="revolute">
    <parent link="r_shoulder_roll_link" />
    <child link="r_elbow_link" />
    <origin xyz="0 0 -0.09" rpy="0 0 0" />
    <axis xyz="0 -1 0" />
    <limit lower="0" upper="2.4" velocity="3.36" effort="4.1" />
  </joint>
  <link name="l_hip_yaw_link">
    <inertial>
      <origin xyz="0 0 -0.01" rpy="0 0 0" />
      <mass value="0.06" />
      <inertia ixx="2e-05" iyy="2e-05" izz="2e-05" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <joint name="l_hip_yaw" type="revolute">
    <parent link="torso" />
    <child link="l_hip_yaw_link" />
    <origin xyz="0 0.037 0" rpy="0 0 0" />
    <axis xyz="0 0 1" />
    <limit lower="-0.8" upper="0.8" velocity="3.36" effort="4.1" />
  </joint>
  <link name="l_hip_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="0.12" />
      <inertia ixx="4e-05" iyy="4e-05" izz="4e-05" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.0284 0.0342 0.0466" />
      </geometry>
    </visual>
  </link>
  <joint name="l_hip_roll" type="revolute">
    <parent link="l_hip_yaw_link" />
    <child link="l_hip_roll_link" />
    <origin xyz="0 0 -0.028" rpy="0 0 0" />
    <axis xyz="1 0 0" />
    <limit lower="-0.4" upper="0.7" velocity="3.36" effort="4.1" />
  </joint>
  <link name="l_hip_pitch_link">
    <inertial>
      <origin xyz="0 0 -0.055" rpy="0 0 0" />
      <mass value="0.16" />
      <inertia ixx="0.0002" iyy="0.0002" izz="5e-05" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 -0.055" rpy="0 0 0" />
      <geometry>
        <box size="0.04 0.048 0.1" />
      </geometry>
    </visual>
  </link>
  <joint name="l_hip_pitch" type="revolute">
    <parent link="l_hip_roll_link" />
    <child link="l_hip_pitch_link" />
    <origin xyz="0 0 0" rpy="0 0 0" />
    <axis xyz="0 -1 0" />
    <limit lower="-0.9" upper="1.7" velocity="3.36" effort="4.1" />
  </joint>
  <link name="l_knee_link">
    <inertial>
      <origin xyz="0 0 -0.055" rpy="0 0 0" />
      <mass value="0.12" />
      <inertia ixx="0.00015" iyy="0.00015" izz="4e-05" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 -0.055" rpy="0 0 0" />
      <geometry>
        <box size="0.04 0.048 0.1" />
      </geometry>
    </visual>
  </link>
  <joint name="l_knee" type="revolute">
    <parent link="l_hip_pitch_link" />
    <child link="l_knee_link" />
    <origin xyz="0 0 -0.11" rpy="0 0 0" />
    <axis xyz="0 1 0" />
    <limit lower="0" upper="2.1" velocity="3.36" effort="4.1" />
  </joint>
  <link name="l_ankle_pitch_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="0.1" />
      <inertia ixx="3e-05" iyy="3e-05" izz="3e-05" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.0284 0.0342 0.0466" />
      </geometry>
    </visual>
  </link>
  <joint name="l_ankle_pitch" type="revolute">
    <parent link="l_knee_link" />
    <child link="l_ankle_pitch_link" />
    <origin xyz="0 0 -0.11" rpy="0 0 0" />
    <axis xyz="0 -1 0" />
    <limit lower="-1.1" upper="1.1" velocity="3.36" effort="4.1" />
  </joint>
  <link name="l_ankle_roll_link">
    <inertial>
      <origin xyz="0.01 0 -0.025" rpy="0 0 0" />
      <mass value="0.12" />
      <inertia ixx="5e-05" iyy="0.00015" izz="0.00018" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0.01 0.003 -0.0295" rpy="0 0 0" />
      <geometry>
        <box size="0.124 0.07 0.012" />
      </geometry>
    </visual>
  </link>
  <joint name="l_ankle_roll" type="revolute">
    <parent link="l_ankle_pitch_link" />
    <child link="l_ankle_roll_link" />
    <origin xyz="0 0 0" rpy="0 0 0" />
    <axis xyz="1 0 0" />
    <limit lower="-0.5" upper="0.5" velocity="3.36" effort="4.1" />
  </joint>
  <link name="r_hip_yaw_link">
    <inertial>
      <origin xyz="0 0 -0.01" rpy="0 0 0" />
      <mass value="0.06" />
      <inertia ixx="2e-05" iyy="2e-05" izz="2e-05" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <joint name="r_hip_yaw" type="revolute">
    <parent link="torso" />
    <child link="r_hip_yaw_link" />
    <origin xyz="0 -0.037 0" rpy="0 0 0" />
    <axis xyz="0 0 1" />
    <limit lower="-0.8" upper="0.8" velocity="3.36" effort="4.1" />
  </joint>
  <link name="r_hip_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="0.12" />
      <inertia ixx="4e-05" iyy="4e-05" izz="4e-05" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.0284 0.0342 0.0466" />
      </geometry>
    </visual>
  </link>
  <joint name="r_hip_roll" type="revolute">
    <parent link="r_hip_yaw_link" />
    <child link="r_hip_roll_link" />
    <origin xyz="0 0 -0.028" rpy="0 0 0" />
    <axis xyz="1 0 0" />
    <limit lower="-0.7" upper="0.4" velocity="3.36" effort="4.1" />
  </joint>
  <link name="r_hip_pitch_link">
    <inertial>
      <origin xyz="0 0 -0.055" rpy="0 0 0" />
      <mass value="0.16" />
      <inertia ixx="0.0002" iyy="0.0002" izz="5e-05" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 -0.055" rpy="0 0 0" />
      <geometry>
        <box size="0.04 0.048 0.1" />
      </geometry>
    </visual>
  </link>
  <joint name="r_hip_pitch" type="revolute">
    <parent link="r_hip_roll_link" />
    <child link="r_hip_pitch_link" />
    <origin xyz="0 0 0" rpy="0 0 0" />
    <axis xyz="0 -1 0" />
    <limit lower="-0.9" upper="1.7" velocity="3.36" effort="4.1" />
  </joint>
  <link name="r_knee_link">
    <inertial>
      <origin xyz="0 0 -0.055" rpy="0 0 0" />
      <mass value="0.12" />
      <inertia ixx="0.00015" iyy="0.00015" izz="4e-05" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 -0.055" rpy="0 0 0" />
      <geometry>
        <box size="0.04 0.048 0.1" />
      </geometry>
    </visual>
  </link>
  <joint name="r_knee" type="revolute">
    <parent link="r_hip_pitch_link" />
    <child link="r_knee_link" />
    <origin xyz="0 0 -0.11" rpy="0 0 0" />
    <axis xyz="0 1 0" />
    <limit lower="0" upper="2.1" velocity="3.36" effort="4.1" />
  </joint>
  <link name="r_ankle_pitch_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="0.1" />
      <inertia ixx="3e-05" iyy="3e-05" izz="3e-05" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.0284 0.0342 0.0466" />
      </geometry>
    </visual>
  </link>
  <joint name="r_ankle_pitch" type="revolute">
    <parent link="r_knee_link" />
    <child link="r_ankle_pitch_link" />
    <origin xyz="0 0 -0.11" rpy="0 0 0" />
    <axis xyz="0 -1 0" />
    <limit lower="-1.1" upper="1.1" velocity="3.36" effort="4.1" />
  </joint>
  <link name="r_ankle_roll_link">
    <inertial>
      <origin xyz="0.01 0 -0.025" rpy="0 0 0" />
      <mass value="0.12" />
      <inertia ixx="5e-05" iyy="0.00015" izz="0.00018" ixy="0" ixz="0" iyz="0" />
    </inertial>
    <visual>
      <origin xyz="0.01 -0.003 -0.0295" rpy="0 0 0" />
      <geometry>
        <box size="0.124 0.07 0.012" />
      </geometry>
    </visual>
  </link>
  <joint name="r_ankle_roll" type="revolute">
    <parent link="r_ankle_pitch_link" />
    <child link="r_ankle_roll_link" />
    <origin xyz="0 0 0" rpy="0 0 0" />
    <axis xyz="1 0 0" />
    <limit lower="-0.5" upper="0.5" velocity="3.36" effort="4.1" />
  </joint>
</robot>
