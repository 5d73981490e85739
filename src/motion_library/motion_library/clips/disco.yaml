# composed by motion_library.choreography; edit freely
name: disco
beats: 16
tempo_bpm: 120
description: arms disco_point then disco_point, legs sway, head look_left
tags: [arms, point, sway]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: -0.12, l_elbow: 0.065, l_hip_roll: 0.12, l_shoulder_pitch: 1.488, l_shoulder_roll: 0.529, r_ankle_roll: -0.12, r_elbow: 0.6, r_hip_roll: 0.12, r_shoulder_roll: -0.3}
- beat: 1
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: -0.12, l_elbow: 0.065, l_hip_roll: 0.12, l_shoulder_pitch: 1.488, l_shoulder_roll: 0.529, r_ankle_roll: -0.12, r_elbow: 0.6, r_hip_roll: 0.12, r_shoulder_roll: -0.3}
- beat: 2
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: 0.12, l_elbow: 0.083, l_hip_roll: -0.12, l_shoulder_pitch: 0.514, l_shoulder_roll: 0.205, r_ankle_roll: 0.12, r_elbow: 0.6, r_hip_roll: -0.12, r_shoulder_roll: -0.3}
- beat: 3
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: 0.12, l_elbow: 0.083, l_hip_roll: -0.12, l_shoulder_pitch: 0.514, l_shoulder_roll: 0.205, r_ankle_roll: 0.12, r_elbow: 0.6, r_hip_roll: -0.12, r_shoulder_roll: -0.3}
- beat: 4
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: -0.12, l_elbow: 0.065, l_hip_roll: 0.12, l_shoulder_pitch: 1.488, l_shoulder_roll: 0.529, r_ankle_roll: -0.12, r_elbow: 0.6, r_hip_roll: 0.12, r_shoulder_roll: -0.3}
- beat: 5
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: -0.12, l_elbow: 0.065, l_hip_roll: 0.12, l_shoulder_pitch: 1.488, l_shoulder_roll: 0.529, r_ankle_roll: -0.12, r_elbow: 0.6, r_hip_roll: 0.12, r_shoulder_roll: -0.3}
- beat: 6
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: 0.12, l_elbow: 0.083, l_hip_roll: -0.12, l_shoulder_pitch: 0.514, l_shoulder_roll: 0.205, r_ankle_roll: 0.12, r_elbow: 0.6, r_hip_roll: -0.12, r_shoulder_roll: -0.3}
- beat: 7
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: 0.12, l_elbow: 0.083, l_hip_roll: -0.12, l_shoulder_pitch: 0.514, l_shoulder_roll: 0.205, r_ankle_roll: 0.12, r_elbow: 0.6, r_hip_roll: -0.12, r_shoulder_roll: -0.3}
- beat: 8
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: -0.12, l_elbow: 0.065, l_hip_roll: 0.12, l_shoulder_pitch: 1.488, l_shoulder_roll: 0.529, r_ankle_roll: -0.12, r_elbow: 0.6, r_hip_roll: 0.12, r_shoulder_roll: -0.3}
- beat: 9
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: -0.12, l_elbow: 0.065, l_hip_roll: 0.12, l_shoulder_pitch: 1.488, l_shoulder_roll: 0.529, r_ankle_roll: -0.12, r_elbow: 0.6, r_hip_roll: 0.12, r_shoulder_roll: -0.3}
- beat: 10
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: 0.12, l_elbow: 0.083, l_hip_roll: -0.12, l_shoulder_pitch: 0.514, l_shoulder_roll: 0.205, r_ankle_roll: 0.12, r_elbow: 0.6, r_hip_roll: -0.12, r_shoulder_roll: -0.3}
- beat: 11
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: 0.12, l_elbow: 0.083, l_hip_roll: -0.12, l_shoulder_pitch: 0.514, l_shoulder_roll: 0.205, r_ankle_roll: 0.12, r_elbow: 0.6, r_hip_roll: -0.12, r_shoulder_roll: -0.3}
- beat: 12
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: -0.12, l_elbow: 0.065, l_hip_roll: 0.12, l_shoulder_pitch: 1.488, l_shoulder_roll: 0.529, r_ankle_roll: -0.12, r_elbow: 0.6, r_hip_roll: 0.12, r_shoulder_roll: -0.3}
- beat: 13
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: -0.12, l_elbow: 0.065, l_hip_roll: 0.12, l_shoulder_pitch: 1.488, l_shoulder_roll: 0.529, r_ankle_roll: -0.12, r_elbow: 0.6, r_hip_roll: 0.12, r_shoulder_roll: -0.3}
- beat: 14
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: 0.12, l_elbow: 0.083, l_hip_roll: -0.12, l_shoulder_pitch: 0.514, l_shoulder_roll: 0.205, r_ankle_roll: 0.12, r_elbow: 0.6, r_hip_roll: -0.12, r_shoulder_roll: -0.3}
- beat: 15
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: 0.12, l_elbow: 0.083, l_hip_roll: -0.12, l_shoulder_pitch: 0.514, l_shoulder_roll: 0.205, r_ankle_roll: 0.12, r_elbow: 0.6, r_hip_roll: -0.12, r_shoulder_roll: -0.3}
- beat: 16
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: -0.12, l_elbow: 0.065, l_hip_roll: 0.12, l_shoulder_pitch: 1.488, l_shoulder_roll: 0.529, r_ankle_roll: -0.12, r_elbow: 0.6, r_hip_roll: 0.12, r_shoulder_roll: -0.3}
