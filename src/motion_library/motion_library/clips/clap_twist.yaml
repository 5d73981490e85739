# composed by motion_library.choreography; edit freely
name: clap_twist
beats: 16
tempo_bpm: 112
description: arms clap then clap, legs twist, head turn
tags: [arms, clap, twist]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_pan: 0.5, l_elbow: 0.4, l_hip_yaw: 0.16, l_shoulder_pitch: 1.1, l_shoulder_roll: 0.55, r_elbow: 0.4, r_hip_yaw: 0.16, r_shoulder_pitch: 1.1, r_shoulder_roll: -0.55}
- beat: 1
  pose: {head_pan: 0.5, l_elbow: 0.4, l_hip_yaw: 0.16, l_shoulder_pitch: 1.1, l_shoulder_roll: -0.12, r_elbow: 0.4, r_hip_yaw: 0.16, r_shoulder_pitch: 1.1, r_shoulder_roll: 0.12}
- beat: 2
  pose: {head_pan: -0.5, l_elbow: 0.4, l_hip_yaw: -0.16, l_shoulder_pitch: 1.1, l_shoulder_roll: 0.55, r_elbow: 0.4, r_hip_yaw: -0.16, r_shoulder_pitch: 1.1, r_shoulder_roll: -0.55}
- beat: 3
  pose: {head_pan: -0.5, l_elbow: 0.4, l_hip_yaw: -0.16, l_shoulder_pitch: 1.1, l_shoulder_roll: -0.12, r_elbow: 0.4, r_hip_yaw: -0.16, r_shoulder_pitch: 1.1, r_shoulder_roll: 0.12}
- beat: 4
  pose: {head_pan: 0.5, l_elbow: 0.4, l_hip_yaw: 0.16, l_shoulder_pitch: 1.1, l_shoulder_roll: 0.55, r_elbow: 0.4, r_hip_yaw: 0.16, r_shoulder_pitch: 1.1, r_shoulder_roll: -0.55}
- beat: 5
  pose: {head_pan: 0.5, l_elbow: 0.4, l_hip_yaw: 0.16, l_shoulder_pitch: 1.1, l_shoulder_roll: -0.12, r_elbow: 0.4, r_hip_yaw: 0.16, r_shoulder_pitch: 1.1, r_shoulder_roll: 0.12}
- beat: 6
  pose: {head_pan: -0.5, l_elbow: 0.4, l_hip_yaw: -0.16, l_shoulder_pitch: 1.1, l_shoulder_roll: 0.55, r_elbow: 0.4, r_hip_yaw: -0.16, r_shoulder_pitch: 1.1, r_shoulder_roll: -0.55}
- beat: 7
  pose: {head_pan: -0.5, l_elbow: 0.4, l_hip_yaw: -0.16, l_shoulder_pitch: 1.1, l_shoulder_roll: -0.12, r_elbow: 0.4, r_hip_yaw: -0.16, r_shoulder_pitch: 1.1, r_shoulder_roll: 0.12}
- beat: 8
  pose: {head_pan: 0.5, l_elbow: 0.4, l_hip_yaw: 0.16, l_shoulder_pitch: 1.1, l_shoulder_roll: 0.55, r_elbow: 0.4, r_hip_yaw: 0.16, r_shoulder_pitch: 1.1, r_shoulder_roll: -0.55}
- beat: 9
  pose: {head_pan: 0.5, l_elbow: 0.4, l_hip_yaw: 0.16, l_shoulder_pitch: 1.1, l_shoulder_roll: -0.12, r_elbow: 0.4, r_hip_yaw: 0.16, r_shoulder_pitch: 1.1, r_shoulder_roll: 0.12}
- beat: 10
  pose: {head_pan: -0.5, l_elbow: 0.4, l_hip_yaw: -0.16, l_shoulder_pitch: 1.1, l_shoulder_roll: 0.55, r_elbow: 0.4, r_hip_yaw: -0.16, r_shoulder_pitch: 1.1, r_shoulder_roll: -0.55}
- beat: 11
  pose: {head_pan: -0.5, l_elbow: 0.4, l_hip_yaw: -0.16, l_shoulder_pitch: 1.1, l_shoulder_roll: -0.12, r_elbow: 0.4, r_hip_yaw: -0.16, r_shoulder_pitch: 1.1, r_shoulder_roll: 0.12}
- beat: 12
  pose: {head_pan: 0.5, l_elbow: 0.4, l_hip_yaw: 0.16, l_shoulder_pitch: 1.1, l_shoulder_roll: 0.55, r_elbow: 0.4, r_hip_yaw: 0.16, r_shoulder_pitch: 1.1, r_shoulder_roll: -0.55}
- beat: 13
  pose: {head_pan: 0.5, l_elbow: 0.4, l_hip_yaw: 0.16, l_shoulder_pitch: 1.1, l_shoulder_roll: -0.12, r_elbow: 0.4, r_hip_yaw: 0.16, r_shoulder_pitch: 1.1, r_shoulder_roll: 0.12}
- beat: 14
  pose: {head_pan: -0.5, l_elbow: 0.4, l_hip_yaw: -0.16, l_shoulder_pitch: 1.1, l_shoulder_roll: 0.55, r_elbow: 0.4, r_hip_yaw: -0.16, r_shoulder_pitch: 1.1, r_shoulder_roll: -0.55}
- beat: 15
  pose: {head_pan: -0.5, l_elbow: 0.4, l_hip_yaw: -0.16, l_shoulder_pitch: 1.1, l_shoulder_roll: -0.12, r_elbow: 0.4, r_hip_yaw: -0.16, r_shoulder_pitch: 1.1, r_shoulder_roll: 0.12}
- beat: 16
  pose: {head_pan: 0.5, l_elbow: 0.4, l_hip_yaw: 0.16, l_shoulder_pitch: 1.1, l_shoulder_roll: 0.55, r_elbow: 0.4, r_hip_yaw: 0.16, r_shoulder_pitch: 1.1, r_shoulder_roll: -0.55}
