# composed by motion_library.choreography; edit freely
name: hammer_twist
beats: 16
tempo_bpm: 118
description: arms hammer then punch_alt, legs twist_fast, head still
tags: [arms, hammer, twist]
mirrorable: false
keyframes:
- beat: 0
  pose: {l_ankle_pitch: 0.43, l_elbow: 1.424, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 1.27, l_shoulder_roll: 0.17, r_ankle_pitch: 0.43, r_elbow: 1.484, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 1.233, r_shoulder_roll: -0.17}
- beat: 0.125
  pose: {l_ankle_pitch: 0.43, l_elbow: 1.424, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 1.27, l_shoulder_roll: 0.17, r_ankle_pitch: 0.43, r_elbow: 1.484, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 1.233, r_shoulder_roll: -0.17}
- beat: 0.875
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.957, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.845, l_shoulder_roll: 0.17, r_ankle_pitch: 0.43, r_elbow: 1.017, r_hip_pitch: 0.43, r_hip_yaw: -0.13,
    r_knee: 0.86, r_shoulder_pitch: 0.808, r_shoulder_roll: -0.17}
- beat: 1.125
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.957, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.845, l_shoulder_roll: 0.17, r_ankle_pitch: 0.43, r_elbow: 1.017, r_hip_pitch: 0.43, r_hip_yaw: -0.13,
    r_knee: 0.86, r_shoulder_pitch: 0.808, r_shoulder_roll: -0.17}
- beat: 1.875
  pose: {l_ankle_pitch: 0.43, l_elbow: 1.424, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 1.27, l_shoulder_roll: 0.17, r_ankle_pitch: 0.43, r_elbow: 1.484, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 1.233, r_shoulder_roll: -0.17}
- beat: 2.125
  pose: {l_ankle_pitch: 0.43, l_elbow: 1.424, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 1.27, l_shoulder_roll: 0.17, r_ankle_pitch: 0.43, r_elbow: 1.484, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 1.233, r_shoulder_roll: -0.17}
- beat: 2.875
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.957, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.845, l_shoulder_roll: 0.17, r_ankle_pitch: 0.43, r_elbow: 1.017, r_hip_pitch: 0.43, r_hip_yaw: -0.13,
    r_knee: 0.86, r_shoulder_pitch: 0.808, r_shoulder_roll: -0.17}
- beat: 3.125
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.957, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.845, l_shoulder_roll: 0.17, r_ankle_pitch: 0.43, r_elbow: 1.017, r_hip_pitch: 0.43, r_hip_yaw: -0.13,
    r_knee: 0.86, r_shoulder_pitch: 0.808, r_shoulder_roll: -0.17}
- beat: 3.875
  pose: {l_ankle_pitch: 0.43, l_elbow: 1.424, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 1.27, l_shoulder_roll: 0.17, r_ankle_pitch: 0.43, r_elbow: 1.484, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 1.233, r_shoulder_roll: -0.17}
- beat: 4.125
  pose: {l_ankle_pitch: 0.43, l_elbow: 1.424, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 1.27, l_shoulder_roll: 0.17, r_ankle_pitch: 0.43, r_elbow: 1.484, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 1.233, r_shoulder_roll: -0.17}
- beat: 4.875
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.957, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.845, l_shoulder_roll: 0.17, r_ankle_pitch: 0.43, r_elbow: 1.017, r_hip_pitch: 0.43, r_hip_yaw: -0.13,
    r_knee: 0.86, r_shoulder_pitch: 0.808, r_shoulder_roll: -0.17}
- beat: 5.125
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.957, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.845, l_shoulder_roll: 0.17, r_ankle_pitch: 0.43, r_elbow: 1.017, r_hip_pitch: 0.43, r_hip_yaw: -0.13,
    r_knee: 0.86, r_shoulder_pitch: 0.808, r_shoulder_roll: -0.17}
- beat: 5.875
  pose: {l_ankle_pitch: 0.43, l_elbow: 1.424, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 1.27, l_shoulder_roll: 0.17, r_ankle_pitch: 0.43, r_elbow: 1.484, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 1.233, r_shoulder_roll: -0.17}
- beat: 6.125
  pose: {l_ankle_pitch: 0.43, l_elbow: 1.424, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 1.27, l_shoulder_roll: 0.17, r_ankle_pitch: 0.43, r_elbow: 1.484, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 1.233, r_shoulder_roll: -0.17}
- beat: 6.875
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.957, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.845, l_shoulder_roll: 0.17, r_ankle_pitch: 0.43, r_elbow: 1.017, r_hip_pitch: 0.43, r_hip_yaw: -0.13,
    r_knee: 0.86, r_shoulder_pitch: 0.808, r_shoulder_roll: -0.17}
- beat: 7.125
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.957, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.845, l_shoulder_roll: 0.17, r_ankle_pitch: 0.43, r_elbow: 1.017, r_hip_pitch: 0.43, r_hip_yaw: -0.13,
    r_knee: 0.86, r_shoulder_pitch: 0.808, r_shoulder_roll: -0.17}
- beat: 7.875
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.639, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 1.206, l_shoulder_roll: 0.127, r_ankle_pitch: 0.43, r_elbow: 1.441, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 0.702, r_shoulder_roll: -0.127}
- beat: 8.125
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.639, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 1.206, l_shoulder_roll: 0.127, r_ankle_pitch: 0.43, r_elbow: 1.441, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 0.702, r_shoulder_roll: -0.127}
- beat: 8.875
  pose: {l_ankle_pitch: 0.43, l_elbow: 1.382, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.739, l_shoulder_roll: 0.127, r_ankle_pitch: 0.43, r_elbow: 0.698, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 1.169, r_shoulder_roll: -0.127}
- beat: 9.125
  pose: {l_ankle_pitch: 0.43, l_elbow: 1.382, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.739, l_shoulder_roll: 0.127, r_ankle_pitch: 0.43, r_elbow: 0.698, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 1.169, r_shoulder_roll: -0.127}
- beat: 9.875
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.639, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 1.206, l_shoulder_roll: 0.127, r_ankle_pitch: 0.43, r_elbow: 1.441, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 0.702, r_shoulder_roll: -0.127}
- beat: 10.125
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.639, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 1.206, l_shoulder_roll: 0.127, r_ankle_pitch: 0.43, r_elbow: 1.441, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 0.702, r_shoulder_roll: -0.127}
- beat: 10.875
  pose: {l_ankle_pitch: 0.43, l_elbow: 1.382, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.739, l_shoulder_roll: 0.127, r_ankle_pitch: 0.43, r_elbow: 0.698, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 1.169, r_shoulder_roll: -0.127}
- beat: 11.125
  pose: {l_ankle_pitch: 0.43, l_elbow: 1.382, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.739, l_shoulder_roll: 0.127, r_ankle_pitch: 0.43, r_elbow: 0.698, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 1.169, r_shoulder_roll: -0.127}
- beat: 11.875
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.639, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 1.206, l_shoulder_roll: 0.127, r_ankle_pitch: 0.43, r_elbow: 1.441, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 0.702, r_shoulder_roll: -0.127}
- beat: 12.125
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.639, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 1.206, l_shoulder_roll: 0.127, r_ankle_pitch: 0.43, r_elbow: 1.441, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 0.702, r_shoulder_roll: -0.127}
- beat: 12.875
  pose: {l_ankle_pitch: 0.43, l_elbow: 1.382, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.739, l_shoulder_roll: 0.127, r_ankle_pitch: 0.43, r_elbow: 0.698, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 1.169, r_shoulder_roll: -0.127}
- beat: 13.125
  pose: {l_ankle_pitch: 0.43, l_elbow: 1.382, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.739, l_shoulder_roll: 0.127, r_ankle_pitch: 0.43, r_elbow: 0.698, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 1.169, r_shoulder_roll: -0.127}
- beat: 13.875
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.639, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 1.206, l_shoulder_roll: 0.127, r_ankle_pitch: 0.43, r_elbow: 1.441, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 0.702, r_shoulder_roll: -0.127}
- beat: 14.125
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.639, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 1.206, l_shoulder_roll: 0.127, r_ankle_pitch: 0.43, r_elbow: 1.441, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 0.702, r_shoulder_roll: -0.127}
- beat: 14.875
  pose: {l_ankle_pitch: 0.43, l_elbow: 1.382, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.739, l_shoulder_roll: 0.127, r_ankle_pitch: 0.43, r_elbow: 0.698, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 1.169, r_shoulder_roll: -0.127}
- beat: 15.125
  pose: {l_ankle_pitch: 0.43, l_elbow: 1.382, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.739, l_shoulder_roll: 0.127, r_ankle_pitch: 0.43, r_elbow: 0.698, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 1.169, r_shoulder_roll: -0.127}
- beat: 15.875
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.639, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 1.206, l_shoulder_roll: 0.127, r_ankle_pitch: 0.43, r_elbow: 1.441, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 0.702, r_shoulder_roll: -0.127}
- beat: 16
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.639, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 1.206, l_shoulder_roll: 0.127, r_ankle_pitch: 0.43, r_elbow: 1.441, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 0.702, r_shoulder_roll: -0.127}
