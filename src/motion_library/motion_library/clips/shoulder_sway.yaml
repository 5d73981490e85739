# composed by motion_library.choreography; edit freely
name: shoulder_sway
beats: 16
tempo_bpm: 92
description: arms shoulder_bounce then shoulder_bounce, legs sway, head turn
tags: [shoulders, sway]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 1.5, l_hip_roll: 0.12, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.6, r_ankle_roll: -0.12, r_elbow: 1.5, r_hip_roll: 0.12, r_shoulder_pitch: 0.3, r_shoulder_roll: -0.6}
- beat: 1
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 1.5, l_hip_roll: 0.12, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.2, r_ankle_roll: -0.12, r_elbow: 1.5, r_hip_roll: 0.12, r_shoulder_pitch: 0.3, r_shoulder_roll: -0.2}
- beat: 2
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 1.5, l_hip_roll: -0.12, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.6, r_ankle_roll: 0.12, r_elbow: 1.5, r_hip_roll: -0.12, r_shoulder_pitch: 0.3, r_shoulder_roll: -0.6}
- beat: 3
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 1.5, l_hip_roll: -0.12, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.2, r_ankle_roll: 0.12, r_elbow: 1.5, r_hip_roll: -0.12, r_shoulder_pitch: 0.3, r_shoulder_roll: -0.2}
- beat: 4
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 1.5, l_hip_roll: 0.12, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.6, r_ankle_roll: -0.12, r_elbow: 1.5, r_hip_roll: 0.12, r_shoulder_pitch: 0.3, r_shoulder_roll: -0.6}
- beat: 5
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 1.5, l_hip_roll: 0.12, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.2, r_ankle_roll: -0.12, r_elbow: 1.5, r_hip_roll: 0.12, r_shoulder_pitch: 0.3, r_shoulder_roll: -0.2}
- beat: 6
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 1.5, l_hip_roll: -0.12, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.6, r_ankle_roll: 0.12, r_elbow: 1.5, r_hip_roll: -0.12, r_shoulder_pitch: 0.3, r_shoulder_roll: -0.6}
- beat: 7
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 1.5, l_hip_roll: -0.12, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.2, r_ankle_roll: 0.12, r_elbow: 1.5, r_hip_roll: -0.12, r_shoulder_pitch: 0.3, r_shoulder_roll: -0.2}
- beat: 8
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 1.5, l_hip_roll: 0.12, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.6, r_ankle_roll: -0.12, r_elbow: 1.5, r_hip_roll: 0.12, r_shoulder_pitch: 0.3, r_shoulder_roll: -0.6}
- beat: 9
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 1.5, l_hip_roll: 0.12, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.2, r_ankle_roll: -0.12, r_elbow: 1.5, r_hip_roll: 0.12, r_shoulder_pitch: 0.3, r_shoulder_roll: -0.2}
- beat: 10
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 1.5, l_hip_roll: -0.12, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.6, r_ankle_roll: 0.12, r_elbow: 1.5, r_hip_roll: -0.12, r_shoulder_pitch: 0.3, r_shoulder_roll: -0.6}
- beat: 11
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 1.5, l_hip_roll: -0.12, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.2, r_ankle_roll: 0.12, r_elbow: 1.5, r_hip_roll: -0.12, r_shoulder_pitch: 0.3, r_shoulder_roll: -0.2}
- beat: 12
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 1.5, l_hip_roll: 0.12, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.6, r_ankle_roll: -0.12, r_elbow: 1.5, r_hip_roll: 0.12, r_shoulder_pitch: 0.3, r_shoulder_roll: -0.6}
- beat: 13
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 1.5, l_hip_roll: 0.12, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.2, r_ankle_roll: -0.12, r_elbow: 1.5, r_hip_roll: 0.12, r_shoulder_pitch: 0.3, r_shoulder_roll: -0.2}
- beat: 14
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 1.5, l_hip_roll: -0.12, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.6, r_ankle_roll: 0.12, r_elbow: 1.5, r_hip_roll: -0.12, r_shoulder_pitch: 0.3, r_shoulder_roll: -0.6}
- beat: 15
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 1.5, l_hip_roll: -0.12, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.2, r_ankle_roll: 0.12, r_elbow: 1.5, r_hip_roll: -0.12, r_shoulder_pitch: 0.3, r_shoulder_roll: -0.2}
- beat: 16
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 1.5, l_hip_roll: 0.12, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.6, r_ankle_roll: -0.12, r_elbow: 1.5, r_hip_roll: 0.12, r_shoulder_pitch: 0.3, r_shoulder_roll: -0.6}
