<!-- humanoid20: an OP3-class 20-DoF Dynamixel humanoid, about 0.5 m tall and 3 kg.
     x forward, y left, z up. Joint axes are chosen so that mirroring a pose is: swap l_ and r_,
     negate roll and yaw joints (see joints.yaml). Actuators model XM430-W350 servos at 12 V:
     4.1 N m stall torque, position-controlled with stiffness kp and damping kv; the servo speed
     limit (4.8 rad/s) is enforced by the executor's safety filter, not by MuJoCo. -->
<mujoco model="humanoid20">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" integrator="implicitfast"/>
  <visual>
    <global offwidth="1280" offheight="720"/>
    <headlight ambient="0.4 0.4 0.4" diffuse="0.6 0.6 0.6"/>
  </visual>
  <default>
    <joint damping="0.15" armature="0.012" frictionloss="0.02"/>
    <position kp="21" kv="0.4" forcerange="-4.1 4.1"/>
    <geom contype="0" conaffinity="0" rgba="0.85 0.85 0.88 1" density="0"/>
    <default class="servo">
      <geom type="box" size="0.0142 0.0171 0.0233" rgba="0.15 0.15 0.17 1"/>
    </default>
    <default class="foot">
      <geom type="box" size="0.062 0.035 0.006" contype="1" conaffinity="1" friction="1.0 0.02 0.002"
            condim="4" rgba="0.2 0.2 0.22 1"/>
    </default>
  </default>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.72 0.74 0.78" rgb2="0.62 0.64 0.68" width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.1"/>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.35 0.45 0.6" rgb2="0.05 0.05 0.1" width="256" height="256"/>
  </asset>
  <worldbody>
    <light pos="0.5 -0.8 2.0" dir="-0.3 0.4 -1" diffuse="0.7 0.7 0.7"/>
    <geom name="floor" type="plane" size="5 5 0.05" material="grid" contype="1" conaffinity="1" friction="1.0 0.02 0.002" condim="4"/>
    <camera name="front" pos="0.95 -0.42 0.36" xyaxes="0.4 0.92 0 -0.12 0.05 0.99" fovy="40"/>
    <body name="torso" pos="0 0 0.262">
      <freejoint name="root"/>
      <site name="imu" pos="0 0 0.06"/>
      <inertial pos="-0.01 0 0.09" mass="1.15" diaginertia="0.0065 0.0052 0.0042"/>
      <geom type="box" pos="-0.01 0 0.095" size="0.045 0.062 0.075" rgba="0.92 0.92 0.95 1"/>
      <geom type="box" pos="-0.01 0 0.015" size="0.04 0.05 0.015" rgba="0.3 0.3 0.34 1"/>
      <body name="head_pan_link" pos="0 0 0.18">
        <inertial pos="0 0 0.01" mass="0.08" diaginertia="3e-5 3e-5 2e-5"/>
        <joint name="head_pan" axis="0 0 1" range="-1.6 1.6"/>
        <geom class="servo" pos="0 0 0.005"/>
        <body name="head_tilt_link" pos="0 0 0.03">
          <inertial pos="0.01 0 0.03" mass="0.14" diaginertia="1.4e-4 1.3e-4 1.1e-4"/>
          <joint name="head_tilt" axis="0 -1 0" range="-0.7 0.9"/>
          <geom type="sphere" pos="0.005 0 0.035" size="0.045" rgba="0.95 0.95 0.97 1"/>
          <geom type="box" pos="0.045 0 0.04" size="0.004 0.03 0.012" rgba="0.1 0.4 0.9 1"/>
          <site name="head" pos="0.05 0 0.04"/>
        </body>
      </body>
      <!-- arms: shoulder pitch (axis -y: + raises forward), shoulder roll (axis x: + tilts left), elbow (axis -y: + flexes) -->
      <body name="l_shoulder_pitch_link" pos="0 0.082 0.15">
        <inertial pos="0 0.015 0" mass="0.08" diaginertia="3e-5 3e-5 3e-5"/>
        <joint name="l_shoulder_pitch" axis="0 -1 0" range="-3.0 3.0"/>
        <geom class="servo" pos="0 0.015 0"/>
        <body name="l_shoulder_roll_link" pos="0 0.03 0">
          <inertial pos="0 0 -0.04" mass="0.09" diaginertia="6e-5 6e-5 2e-5"/>
          <joint name="l_shoulder_roll" axis="1 0 0" range="-0.3 2.8"/>
          <geom type="capsule" fromto="0 0 0 0 0 -0.08" size="0.016"/>
          <body name="l_elbow_link" pos="0 0 -0.09">
            <inertial pos="0 0 -0.055" mass="0.1" diaginertia="9e-5 9e-5 2e-5"/>
            <joint name="l_elbow" axis="0 -1 0" range="0.0 2.5"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.11" size="0.014"/>
            <site name="l_hand" pos="0 0 -0.125"/>
          </body>
        </body>
      </body>
      <body name="r_shoulder_pitch_link" pos="0 -0.082 0.15">
        <inertial pos="0 -0.015 0" mass="0.08" diaginertia="3e-5 3e-5 3e-5"/>
        <joint name="r_shoulder_pitch" axis="0 -1 0" range="-3.0 3.0"/>
        <geom class="servo" pos="0 -0.015 0"/>
        <body name="r_shoulder_roll_link" pos="0 -0.03 0">
          <inertial pos="0 0 -0.04" mass="0.09" diaginertia="6e-5 6e-5 2e-5"/>
          <joint name="r_shoulder_roll" axis="1 0 0" range="-2.8 0.3"/>
          <geom type="capsule" fromto="0 0 0 0 0 -0.08" size="0.016"/>
          <body name="r_elbow_link" pos="0 0 -0.09">
            <inertial pos="0 0 -0.055" mass="0.1" diaginertia="9e-5 9e-5 2e-5"/>
            <joint name="r_elbow" axis="0 -1 0" range="0.0 2.5"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.11" size="0.014"/>
            <site name="r_hand" pos="0 0 -0.125"/>
          </body>
        </body>
      </body>
      <!-- legs: hip yaw (z), hip roll (x), hip pitch (-y: + flexes forward), knee (y: + flexes),
           ankle pitch (-y: + toes up), ankle roll (x) -->
      <body name="l_hip_yaw_link" pos="0 0.037 0">
        <inertial pos="0 0 -0.01" mass="0.06" diaginertia="2e-5 2e-5 2e-5"/>
        <joint name="l_hip_yaw" axis="0 0 1" range="-0.9 0.9"/>
        <body name="l_hip_roll_link" pos="0 0 -0.028">
          <inertial pos="0 0 0" mass="0.12" diaginertia="4e-5 4e-5 4e-5"/>
          <joint name="l_hip_roll" axis="1 0 0" range="-0.5 0.8"/>
          <geom class="servo" pos="0 0 0"/>
          <body name="l_hip_pitch_link" pos="0 0 0">
            <inertial pos="0 0 -0.055" mass="0.16" diaginertia="2e-4 2e-4 5e-5"/>
            <joint name="l_hip_pitch" axis="0 -1 0" range="-1.0 1.8"/>
            <geom type="box" pos="0 0 -0.055" size="0.02 0.024 0.05"/>
            <body name="l_knee_link" pos="0 0 -0.11">
              <inertial pos="0 0 -0.055" mass="0.12" diaginertia="1.5e-4 1.5e-4 4e-5"/>
              <joint name="l_knee" axis="0 1 0" range="0.0 2.2"/>
              <geom type="box" pos="0 0 -0.055" size="0.02 0.024 0.05"/>
              <body name="l_ankle_pitch_link" pos="0 0 -0.11">
                <inertial pos="0 0 0" mass="0.1" diaginertia="3e-5 3e-5 3e-5"/>
                <joint name="l_ankle_pitch" axis="0 -1 0" range="-1.2 1.2"/>
                <geom class="servo" pos="0 0 0"/>
                <body name="l_ankle_roll_link" pos="0 0 0">
                  <inertial pos="0.01 0 -0.025" mass="0.12" diaginertia="5e-5 1.5e-4 1.8e-4"/>
                  <joint name="l_ankle_roll" axis="1 0 0" range="-0.6 0.6"/>
                  <geom name="l_foot" class="foot" pos="0.01 0.003 -0.0295"/>
                  <site name="l_sole" pos="0.01 0.003 -0.0355"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="r_hip_yaw_link" pos="0 -0.037 0">
        <inertial pos="0 0 -0.01" mass="0.06" diaginertia="2e-5 2e-5 2e-5"/>
        <joint name="r_hip_yaw" axis="0 0 1" range="-0.9 0.9"/>
        <body name="r_hip_roll_link" pos="0 0 -0.028">
          <inertial pos="0 0 0" mass="0.12" diaginertia="4e-5 4e-5 4e-5"/>
          <joint name="r_hip_roll" axis="1 0 0" range="-0.8 0.5"/>
          <geom class="servo" pos="0 0 0"/>
          <body name="r_hip_pitch_link" pos="0 0 0">
            <inertial pos="0 0 -0.055" mass="0.16" diaginertia="2e-4 2e-4 5e-5"/>
            <joint name="r_hip_pitch" axis="0 -1 0" range="-1.0 1.8"/>
            <geom type="box" pos="0 0 -0.055" size="0.02 0.024 0.05"/>
            <body name="r_knee_link" pos="0 0 -0.11">
              <inertial pos="0 0 -0.055" mass="0.12" diaginertia="1.5e-4 1.5e-4 4e-5"/>
              <joint name="r_knee" axis="0 1 0" range="0.0 2.2"/>
              <geom type="box" pos="0 0 -0.055" size="0.02 0.024 0.05"/>
              <body name="r_ankle_pitch_link" pos="0 0 -0.11">
                <inertial pos="0 0 0" mass="0.1" diaginertia="3e-5 3e-5 3e-5"/>
                <joint name="r_ankle_pitch" axis="0 -1 0" range="-1.2 1.2"/>
                <geom class="servo" pos="0 0 0"/>
                <body name="r_ankle_roll_link" pos="0 0 0">
                  <inertial pos="0.01 0 -0.025" mass="0.12" diaginertia="5e-5 1.5e-4 1.8e-4"/>
                  <joint name="r_ankle_roll" axis="1 0 0" range="-0.6 0.6"/>
                  <geom name="r_foot" class="foot" pos="0.01 -0.003 -0.0295"/>
                  <site name="r_sole" pos="0.01 -0.003 -0.0355"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position name="head_pan" joint="head_pan"/>
    <position name="head_tilt" joint="head_tilt"/>
    <position name="l_shoulder_pitch" joint="l_shoulder_pitch"/>
    <position name="l_shoulder_roll" joint="l_shoulder_roll"/>
    <position name="l_elbow" joint="l_elbow"/>
    <position name="r_shoulder_pitch" joint="r_shoulder_pitch"/>
    <position name="r_shoulder_roll" joint="r_shoulder_roll"/>
    <position name="r_elbow" joint="r_elbow"/>
    <position name="l_hip_yaw" joint="l_hip_yaw"/>
    <position name="l_hip_roll" joint="l_hip_roll"/>
    <position name="l_hip_pitch" joint="l_hip_pitch"/>
    <position name="l_knee" joint="l_knee"/>
    <position name="l_ankle_pitch" joint="l_ankle_pitch"/>
    <position name="l_ankle_roll" joint="l_ankle_roll"/>
    <position name="r_hip_yaw" joint="r_hip_yaw"/>
    <position name="r_hip_roll" joint="r_hip_roll"/>
    <position name="r_hip_pitch" joint="r_hip_pitch"/>
    <position name="r_knee" joint="r_knee"/>
    <position name="r_ankle_pitch" joint="r_ankle_pitch"/>
    <position name="r_ankle_roll" joint="r_ankle_roll"/>
  </actuator>
  <sensor>
    <framequat name="torso_orientation" objtype="site" objname="imu"/>
  </sensor>
</mujoco>
