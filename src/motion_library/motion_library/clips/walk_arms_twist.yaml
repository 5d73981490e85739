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
- beat: 1
  pose: {head_pan: 0.5, l_elbow: 0.6, l_hip_yaw: 0.16, l_shoulder_pitch: -0.342, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_pitch: 0.542, r_shoulder_roll: -0.2}
- beat: 2
  pose: {head_pan: -0.5, l_elbow: 0.6, l_hip_yaw: -0.16, l_shoulder_pitch: 0.571, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: -0.16, r_shoulder_pitch: -0.371, r_shoulder_roll: -0.2}
- beat: 3
  pose: {head_pan: -0.5, l_elbow: 0.6, l_hip_yaw: -0.16, l_shoulder_pitch: -0.342, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: -0.16, r_shoulder_pitch: 0.542, r_shoulder_roll: -0.2}
- beat: 4
  pose: {head_pan: 0.5, l_elbow: 0.6, l_hip_yaw: 0.16, l_shoulder_pitch: 0.571, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_pitch: -0.371, r_shoulder_roll: -0.2}
- beat: 5
  pose: {head_pan: 0.5, l_elbow: 0.6, l_hip_yaw: 0.16, l_shoulder_pitch: -0.342, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_pitch: 0.542, r_shoulder_roll: -0.2}
- beat: 6
  pose: {head_pan: -0.5, l_elbow: 0.6, l_hip_yaw: -0.16, l_shoulder_pitch: 0.571, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: -0.16, r_shoulder_pitch: -0.371, r_shoulder_roll: -0.2}
- beat: 7
  pose: {head_pan: -0.5, l_elbow: 0.6, l_hip_yaw: -0.16, l_shoulder_pitch: -0.342, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: -0.16, r_shoulder_pitch: 0.542, r_shoulder_roll: -0.2}
- beat: 8
  pose: {head_pan: 0.5, l_elbow: 0.6, l_hip_yaw: 0.16, l_shoulder_pitch: 0.571, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_pitch: -0.371, r_shoulder_roll: -0.2}
- beat: 9
  pose: {head_pan: 0.5, l_elbow: 0.6, l_hip_yaw: 0.16, l_shoulder_pitch: -0.342, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_pitch: 0.542, r_shoulder_roll: -0.2}
- beat: 10
  pose: {head_pan: -0.5, l_elbow: 0.6, l_hip_yaw: -0.16, l_shoulder_pitch: 0.571, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: -0.16, r_shoulder_pitch: -0.371, r_shoulder_roll: -0.2}
- beat: 11
  pose: {head_pan: -0.5, l_elbow: 0.6, l_hip_yaw: -0.16, l_shoulder_pitch: -0.342, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: -0.16, r_shoulder_pitch: 0.542, r_shoulder_roll: -0.2}
- beat: 12
  pose: {head_pan: 0.5, l_elbow: 0.6, l_hip_yaw: 0.16, l_shoulder_pitch: 0.571, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_pitch: -0.371, r_shoulder_roll: -0.2}
- beat: 13
  pose: {head_pan: 0.5, l_elbow: 0.6, l_hip_yaw: 0.16, l_shoulder_pitch: -0.342, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_pitch: 0.542, r_shoulder_roll: -0.2}
- beat: 14
  pose: {head_pan: -0.5, l_elbow: 0.6, l_hip_yaw: -0.16, l_shoulder_pitch: 0.571, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: -0.16, r_shoulder_pitch: -0.371, r_shoulder_roll: -0.2}
- beat: 15
  pose: {head_pan: -0.5, l_elbow: 0.6, l_hip_yaw: -0.16, l_shoulder_pitch: -0.342, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: -0.16, r_shoulder_pitch: 0.542, r_shoulder_roll: -0.2}
- beat: 16
  pose: {head_pan: 0.5, l_elbow: 0.6, l_hip_yaw: 0.16, l_shoulder_pitch: 0.571, l_shoulder_roll: 0.2, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_pitch: -0.371, r_shoulder_roll: -0.2}
