# composed by motion_library.choreography; edit freely
name: walk_arms_twist
beats: 16
tempo_bpm: 96
description: arms arm_swing then arm_swing, legs twist, head turn
tags: [arms, swing, twist]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_pan: 0.5, l_elbow: 0.6, l_hip_yaw: 0.16, l_shoulder_pitch: 0.571, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_pitch: -0.371, r_shoulder_roll: -0.2}
- beat: 0.125
  pose: {head_pan: 0.5, l_elbow: 0.6, l_hip_yaw: 0.16, l_shoulder_pitch: 0.571, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_pitch: -0.371, r_shoulder_roll: -0.2}
- beat: 0.875
  pose: {l_elbow: 0.6, l_shoulder_pitch: -0.342, l_shoulder_roll: 0.2, r_elbow: 0.6, r_shoulder_pitch: 0.542, r_shoulder_roll: -0.2}
- beat: 1.125
  pose: {l_elbow: 0.6, l_shoulder_pitch: -0.342, l_shoulder_roll: 0.2, r_elbow: 0.6, r_shoulder_pitch: 0.542, r_shoulder_roll: -0.2}
- beat: 1.875
  pose: {head_pan: -0.5, l_elbow: 0.6, l_hip_yaw: -0.16, l_shoulder_pitch: 0.571, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: -0.16, r_shoulder_pitch: -0.371, r_shoulder_roll: -0.2}
- beat: 2.125
  pose: {head_pan: -0.5, l_elbow: 0.6, l_hip_yaw: -0.16, l_shoulder_pitch: 0.571, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: -0.16, r_shoulder_pitch: -0.371, r_shoulder_roll: -0.2}
- beat: 2.875
  pose: {l_elbow: 0.6, l_shoulder_pitch: -0.342, l_shoulder_roll: 0.2, r_elbow: 0.6, r_shoulder_pitch: 0.542, r_shoulder_roll: -0.2}
- beat: 3.125
  pose: {l_elbow: 0.6, l_shoulder_pitch: -0.342, l_shoulder_roll: 0.2, r_elbow: 0.6, r_shoulder_pitch: 0.542, r_shoulder_roll: -0.2}
- beat: 3.875
  pose: {head_pan: 0.5, l_elbow: 0.6, l_hip_yaw: 0.16, l_shoulder_pitch: 0.571, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_pitch: -0.371, r_shoulder_roll: -0.2}
- beat: 4.125
  pose: {head_pan: 0.5, l_elbow: 0.6, l_hip_yaw: 0.16, l_shoulder_pitch: 0.571, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_pitch: -0.371, r_shoulder_roll: -0.2}
- beat: 4.875
  pose: {l_elbow: 0.6, l_shoulder_pitch: -0.342, l_shoulder_roll: 0.2, r_elbow: 0.6, r_shoulder_pitch: 0.542, r_shoulder_roll: -0.2}
- beat: 5.125
  pose: {l_elbow: 0.6, l_shoulder_pitch: -0.342, l_shoulder_roll: 0.2, r_elbow: 0.6, r_shoulder_pitch: 0.542, r_shoulder_roll: -0.2}
- beat: 5.875
  pose: {head_pan: -0.5, l_elbow: 0.6, l_hip_yaw: -0.16, l_shoulder_pitch: 0.571, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: -0.16, r_shoulder_pitch: -0.371, r_shoulder_roll: -0.2}
- beat: 6.125
  pose: {head_pan: -0.5, l_elbow: 0.6, l_hip_yaw: -0.16, l_shoulder_pitch: 0.571, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: -0.16, r_shoulder_pitch: -0.371, r_shoulder_roll: -0.2}
- beat: 6.875
  pose: {l_elbow: 0.6, l_shoulder_pitch: -0.342, l_shoulder_roll: 0.2, r_elbow: 0.6, r_shoulder_pitch: 0.542, r_shoulder_roll: -0.2}
- beat: 7.125
  pose: {l_elbow: 0.6, l_shoulder_pitch: -0.342, l_shoulder_roll: 0.2, r_elbow: 0.6, r_shoulder_pitch: 0.542, r_shoulder_roll: -0.2}
- beat: 7.875
  pose: {head_pan: 0.5, l_elbow: 0.6, l_hip_yaw: 0.16, l_shoulder_pitch: 0.571, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_pitch: -0.371, r_shoulder_roll: -0.2}
- beat: 8.125
  pose: {head_pan: 0.5, l_elbow: 0.6, l_hip_yaw: 0.16, l_shoulder_pitch: 0.571, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_pitch: -0.371, r_shoulder_roll: -0.2}
- beat: 8.875
  pose: {l_elbow: 0.6, l_shoulder_pitch: -0.342, l_shoulder_roll: 0.2, r_elbow: 0.6, r_shoulder_pitch: 0.542, r_shoulder_roll: -0.2}
- beat: 9.125
  pose: {l_elbow: 0.6, l_shoulder_pitch: -0.342, l_shoulder_roll: 0.2, r_elbow: 0.6, r_shoulder_pitch: 0.542, r_shoulder_roll: -0.2}
- beat: 9.875
  pose: {head_pan: -0.5, l_elbow: 0.6, l_hip_yaw: -0.16, l_shoulder_pitch: 0.571, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: -0.16, r_shoulder_pitch: -0.371, r_shoulder_roll: -0.2}
- beat: 10.125
  pose: {head_pan: -0.5, l_elbow: 0.6, l_hip_yaw: -0.16, l_shoulder_pitch: 0.571, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: -0.16, r_shoulder_pitch: -0.371, r_shoulder_roll: -0.2}
- beat: 10.875
  pose: {l_elbow: 0.6, l_shoulder_pitch: -0.342, l_shoulder_roll: 0.2, r_elbow: 0.6, r_shoulder_pitch: 0.542, r_shoulder_roll: -0.2}
- beat: 11.125
  pose: {l_elbow: 0.6, l_shoulder_pitch: -0.342, l_shoulder_roll: 0.2, r_elbow: 0.6, r_shoulder_pitch: 0.542, r_shoulder_roll: -0.2}
- beat: 11.875
  pose: {head_pan: 0.5, l_elbow: 0.6, l_hip_yaw: 0.16, l_shoulder_pitch: 0.571, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_pitch: -0.371, r_shoulder_roll: -0.2}
- beat: 12.125
  pose: {head_pan: 0.5, l_elbow: 0.6, l_hip_yaw: 0.16, l_shoulder_pitch: 0.571, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_pitch: -0.371, r_shoulder_roll: -0.2}
- beat: 12.875
  pose: {l_elbow: 0.6, l_shoulder_pitch: -0.342, l_shoulder_roll: 0.2, r_elbow: 0.6, r_shoulder_pitch: 0.542, r_shoulder_roll: -0.2}
- beat: 13.125
  pose: {l_elbow: 0.6, l_shoulder_pitch: -0.342, l_shoulder_roll: 0.2, r_elbow: 0.6, r_shoulder_pitch: 0.542, r_shoulder_roll: -0.2}
- beat: 13.875
  pose: {head_pan: -0.5, l_elbow: 0.6, l_hip_yaw: -0.16, l_shoulder_pitch: 0.571, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: -0.16, r_shoulder_pitch: -0.371, r_shoulder_roll: -0.2}
- beat: 14.125
  pose: {head_pan: -0.5, l_elbow: 0.6, l_hip_yaw: -0.16, l_shoulder_pitch: 0.571, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: -0.16, r_shoulder_pitch: -0.371, r_shoulder_roll: -0.2}
- beat: 14.875
  pose: {l_elbow: 0.6, l_shoulder_pitch: -0.342, l_shoulder_roll: 0.2, r_elbow: 0.6, r_shoulder_pitch: 0.542, r_shoulder_roll: -0.2}
- beat: 15.125
  pose: {l_elbow: 0.6, l_shoulder_pitch: -0.342, l_shoulder_roll: 0.2, r_elbow: 0.6, r_shoulder_pitch: 0.542, r_shoulder_roll: -0.2}
- beat: 15.875
  pose: {head_pan: 0.5, l_elbow: 0.6, l_hip_yaw: 0.16, l_shoulder_pitch: 0.571, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_pitch: -0.371, r_shoulder_roll: -0.2}
- beat: 16
  pose: {head_pan: 0.5, l_elbow: 0.6, l_hip_yaw: 0.16, l_shoulder_pitch: 0.571, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_pitch: -0.371, r_shoulder_roll: -0.2}
