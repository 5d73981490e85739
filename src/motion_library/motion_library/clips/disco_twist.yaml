# composed by motion_library.choreography; edit freely
name: disco_twist
beats: 16
tempo_bpm: 106
description: arms disco_point then disco_point, legs twist, head turn
tags: [arms, point, twist]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.5, l_elbow: 0.064, l_hip_yaw: 0.16, l_shoulder_pitch: 1.548, l_shoulder_roll: 0.549, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_roll: -0.3}
- beat: 1
  pose: {head_pan: 0.5, l_elbow: 0.064, l_hip_yaw: 0.16, l_shoulder_pitch: 1.548, l_shoulder_roll: 0.549, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_roll: -0.3}
- beat: 2
  pose: {head_pan: -0.5, l_elbow: 0.084, l_hip_yaw: -0.16, l_shoulder_pitch: 0.446, l_shoulder_roll: 0.182, r_elbow: 0.6, r_hip_yaw: -0.16, r_shoulder_roll: -0.3}
- beat: 3
  pose: {head_pan: -0.5, l_elbow: 0.084, l_hip_yaw: -0.16, l_shoulder_pitch: 0.446, l_shoulder_roll: 0.182, r_elbow: 0.6, r_hip_yaw: -0.16, r_shoulder_roll: -0.3}
- beat: 4
  pose: {head_pan: 0.5, l_elbow: 0.064, l_hip_yaw: 0.16, l_shoulder_pitch: 1.548, l_shoulder_roll: 0.549, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_roll: -0.3}
- beat: 5
  pose: {head_pan: 0.5, l_elbow: 0.064, l_hip_yaw: 0.16, l_shoulder_pitch: 1.548, l_shoulder_roll: 0.549, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_roll: -0.3}
- beat: 6
  pose: {head_pan: -0.5, l_elbow: 0.084, l_hip_yaw: -0.16, l_shoulder_pitch: 0.446, l_shoulder_roll: 0.182, r_elbow: 0.6, r_hip_yaw: -0.16, r_shoulder_roll: -0.3}
- beat: 7
  pose: {head_pan: -0.5, l_elbow: 0.084, l_hip_yaw: -0.16, l_shoulder_pitch: 0.446, l_shoulder_roll: 0.182, r_elbow: 0.6, r_hip_yaw: -0.16, r_shoulder_roll: -0.3}
- beat: 8
  pose: {head_pan: 0.5, l_elbow: 0.064, l_hip_yaw: 0.16, l_shoulder_pitch: 1.548, l_shoulder_roll: 0.549, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_roll: -0.3}
- beat: 9
  pose: {head_pan: 0.5, l_elbow: 0.064, l_hip_yaw: 0.16, l_shoulder_pitch: 1.548, l_shoulder_roll: 0.549, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_roll: -0.3}
- beat: 10
  pose: {head_pan: -0.5, l_elbow: 0.084, l_hip_yaw: -0.16, l_shoulder_pitch: 0.446, l_shoulder_roll: 0.182, r_elbow: 0.6, r_hip_yaw: -0.16, r_shoulder_roll: -0.3}
- beat: 11
  pose: {head_pan: -0.5, l_elbow: 0.084, l_hip_yaw: -0.16, l_shoulder_pitch: 0.446, l_shoulder_roll: 0.182, r_elbow: 0.6, r_hip_yaw: -0.16, r_shoulder_roll: -0.3}
- beat: 12
  pose: {head_pan: 0.5, l_elbow: 0.064, l_hip_yaw: 0.16, l_shoulder_pitch: 1.548, l_shoulder_roll: 0.549, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_roll: -0.3}
- beat: 13
  pose: {head_pan: 0.5, l_elbow: 0.064, l_hip_yaw: 0.16, l_shoulder_pitch: 1.548, l_shoulder_roll: 0.549, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_roll: -0.3}
- beat: 14
  pose: {head_pan: -0.5, l_elbow: 0.084, l_hip_yaw: -0.16, l_shoulder_pitch: 0.446, l_shoulder_roll: 0.182, r_elbow: 0.6, r_hip_yaw: -0.16, r_shoulder_roll: -0.3}
- beat: 15
  pose: {head_pan: -0.5, l_elbow: 0.084, l_hip_yaw: -0.16, l_shoulder_pitch: 0.446, l_shoulder_roll: 0.182, r_elbow: 0.6, r_hip_yaw: -0.16, r_shoulder_roll: -0.3}
- beat: 16
  pose: {head_pan: 0.5, l_elbow: 0.064, l_hip_yaw: 0.16, l_shoulder_pitch: 1.548, l_shoulder_roll: 0.549, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_roll: -0.3}
