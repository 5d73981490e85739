# composed by motion_library.choreography; edit freely
name: disco_twist
beats: 16
tempo_bpm: 106
description: arms disco_point then disco_point, legs twist, head turn
tags: [arms, point, twist]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.5, l_elbow: 0.059, l_hip_yaw: 0.16, l_shoulder_pitch: 1.808, l_shoulder_roll: 0.636, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_roll: -0.3}
- beat: 0.125
  pose: {head_pan: 0.5, l_elbow: 0.059, l_hip_yaw: 0.16, l_shoulder_pitch: 1.808, l_shoulder_roll: 0.636, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_roll: -0.3}
- beat: 0.875
  pose: {l_elbow: 0.074, l_shoulder_pitch: 0.981, l_shoulder_roll: 0.36, r_elbow: 0.6, r_shoulder_roll: -0.3}
- beat: 1.125
  pose: {l_elbow: 0.074, l_shoulder_pitch: 0.981, l_shoulder_roll: 0.36, r_elbow: 0.6, r_shoulder_roll: -0.3}
- beat: 1.875
  pose: {head_pan: -0.5, l_elbow: 0.09, l_hip_yaw: -0.16, l_shoulder_pitch: 0.154, l_shoulder_roll: 0.085, r_elbow: 0.6, r_hip_yaw: -0.16, r_shoulder_roll: -0.3}
- beat: 2.125
  pose: {head_pan: -0.5, l_elbow: 0.09, l_hip_yaw: -0.16, l_shoulder_pitch: 0.154, l_shoulder_roll: 0.085, r_elbow: 0.6, r_hip_yaw: -0.16, r_shoulder_roll: -0.3}
- beat: 2.875
  pose: {l_elbow: 0.074, l_shoulder_pitch: 0.981, l_shoulder_roll: 0.36, r_elbow: 0.6, r_shoulder_roll: -0.3}
- beat: 3.125
  pose: {l_elbow: 0.074, l_shoulder_pitch: 0.981, l_shoulder_roll: 0.36, r_elbow: 0.6, r_shoulder_roll: -0.3}
- beat: 3.875
  pose: {head_pan: 0.5, l_elbow: 0.059, l_hip_yaw: 0.16, l_shoulder_pitch: 1.808, l_shoulder_roll: 0.636, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_roll: -0.3}
- beat: 4.125
  pose: {head_pan: 0.5, l_elbow: 0.059, l_hip_yaw: 0.16, l_shoulder_pitch: 1.808, l_shoulder_roll: 0.636, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_roll: -0.3}
- beat: 4.875
  pose: {l_elbow: 0.074, l_shoulder_pitch: 0.981, l_shoulder_roll: 0.36, r_elbow: 0.6, r_shoulder_roll: -0.3}
- beat: 5.125
  pose: {l_elbow: 0.074, l_shoulder_pitch: 0.981, l_shoulder_roll: 0.36, r_elbow: 0.6, r_shoulder_roll: -0.3}
- beat: 5.875
  pose: {head_pan: -0.5, l_elbow: 0.09, l_hip_yaw: -0.16, l_shoulder_pitch: 0.154, l_shoulder_roll: 0.085, r_elbow: 0.6, r_hip_yaw: -0.16, r_shoulder_roll: -0.3}
- beat: 6.125
  pose: {head_pan: -0.5, l_elbow: 0.09, l_hip_yaw: -0.16, l_shoulder_pitch: 0.154, l_shoulder_roll: 0.085, r_elbow: 0.6, r_hip_yaw: -0.16, r_shoulder_roll: -0.3}
- beat: 6.875
  pose: {l_elbow: 0.074, l_shoulder_pitch: 0.981, l_shoulder_roll: 0.36, r_elbow: 0.6, r_shoulder_roll: -0.3}
- beat: 7.125
  pose: {l_elbow: 0.074, l_shoulder_pitch: 0.981, l_shoulder_roll: 0.36, r_elbow: 0.6, r_shoulder_roll: -0.3}
- beat: 7.875
  pose: {head_pan: 0.5, l_elbow: 0.059, l_hip_yaw: 0.16, l_shoulder_pitch: 1.808, l_shoulder_roll: 0.636, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_roll: -0.3}
- beat: 8.125
  pose: {head_pan: 0.5, l_elbow: 0.059, l_hip_yaw: 0.16, l_shoulder_pitch: 1.808, l_shoulder_roll: 0.636, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_roll: -0.3}
- beat: 8.875
  pose: {l_elbow: 0.074, l_shoulder_pitch: 0.981, l_shoulder_roll: 0.36, r_elbow: 0.6, r_shoulder_roll: -0.3}
- beat: 9.125
  pose: {l_elbow: 0.074, l_shoulder_pitch: 0.981, l_shoulder_roll: 0.36, r_elbow: 0.6, r_shoulder_roll: -0.3}
- beat: 9.875
  pose: {head_pan: -0.5, l_elbow: 0.09, l_hip_yaw: -0.16, l_shoulder_pitch: 0.154, l_shoulder_roll: 0.085, r_elbow: 0.6, r_hip_yaw: -0.16, r_shoulder_roll: -0.3}
- beat: 10.125
  pose: {head_pan: -0.5, l_elbow: 0.09, l_hip_yaw: -0.16, l_shoulder_pitch: 0.154, l_shoulder_roll: 0.085, r_elbow: 0.6, r_hip_yaw: -0.16, r_shoulder_roll: -0.3}
- beat: 10.875
  pose: {l_elbow: 0.074, l_shoulder_pitch: 0.981, l_shoulder_roll: 0.36, r_elbow: 0.6, r_shoulder_roll: -0.3}
- beat: 11.125
  pose: {l_elbow: 0.074, l_shoulder_pitch: 0.981, l_shoulder_roll: 0.36, r_elbow: 0.6, r_shoulder_roll: -0.3}
- beat: 11.875
  pose: {head_pan: 0.5, l_elbow: 0.059, l_hip_yaw: 0.16, l_shoulder_pitch: 1.808, l_shoulder_roll: 0.636, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_roll: -0.3}
- beat: 12.125
  pose: {head_pan: 0.5, l_elbow: 0.059, l_hip_yaw: 0.16, l_shoulder_pitch: 1.808, l_shoulder_roll: 0.636, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_roll: -0.3}
- beat: 12.875
  pose: {l_elbow: 0.074, l_shoulder_pitch: 0.981, l_shoulder_roll: 0.36, r_elbow: 0.6, r_shoulder_roll: -0.3}
- beat: 13.125
  pose: {l_elbow: 0.074, l_shoulder_pitch: 0.981, l_shoulder_roll: 0.36, r_elbow: 0.6, r_shoulder_roll: -0.3}
- beat: 13.875
  pose: {head_pan: -0.5, l_elbow: 0.09, l_hip_yaw: -0.16, l_shoulder_pitch: 0.154, l_shoulder_roll: 0.085, r_elbow: 0.6, r_hip_yaw: -0.16, r_shoulder_roll: -0.3}
- beat: 14.125
  pose: {head_pan: -0.5, l_elbow: 0.09, l_hip_yaw: -0.16, l_shoulder_pitch: 0.154, l_shoulder_roll: 0.085, r_elbow: 0.6, r_hip_yaw: -0.16, r_shoulder_roll: -0.3}
- beat: 14.875
  pose: {l_elbow: 0.074, l_shoulder_pitch: 0.981, l_shoulder_roll: 0.36, r_elbow: 0.6, r_shoulder_roll: -0.3}
- beat: 15.125
  pose: {l_elbow: 0.074, l_shoulder_pitch: 0.981, l_shoulder_roll: 0.36, r_elbow: 0.6, r_shoulder_roll: -0.3}
- beat: 15.875
  pose: {head_pan: 0.5, l_elbow: 0.059, l_hip_yaw: 0.16, l_shoulder_pitch: 1.808, l_shoulder_roll: 0.636, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_roll: -0.3}
- beat: 16
  pose: {head_pan: 0.5, l_elbow: 0.059, l_hip_yaw: 0.16, l_shoulder_pitch: 1.808, l_shoulder_roll: 0.636, r_elbow: 0.6, r_hip_yaw: 0.16, r_shoulder_roll: -0.3}
