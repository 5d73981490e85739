# composed by motion_library.choreography; edit freely
name: hips_sway
beats: 16
tempo_bpm: 94
description: arms hips_hands then hips_hands, legs sway, head turn
tags: [hips, sway]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 1.9, l_hip_roll: 0.12, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_roll: -0.12, r_elbow: 1.9, r_hip_roll: 0.12, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 1
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 1.9, l_hip_roll: 0.12, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_roll: -0.12, r_elbow: 1.9, r_hip_roll: 0.12, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 2
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 1.9, l_hip_roll: -0.12, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_roll: 0.12, r_elbow: 1.9, r_hip_roll: -0.12, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 3
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 1.9, l_hip_roll: -0.12, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_roll: 0.12, r_elbow: 1.9, r_hip_roll: -0.12, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 4
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 1.9, l_hip_roll: 0.12, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_roll: -0.12, r_elbow: 1.9, r_hip_roll: 0.12, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 5
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 1.9, l_hip_roll: 0.12, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_roll: -0.12, r_elbow: 1.9, r_hip_roll: 0.12, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 6
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 1.9, l_hip_roll: -0.12, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_roll: 0.12, r_elbow: 1.9, r_hip_roll: -0.12, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 7
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 1.9, l_hip_roll: -0.12, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_roll: 0.12, r_elbow: 1.9, r_hip_roll: -0.12, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 8
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 1.9, l_hip_roll: 0.12, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_roll: -0.12, r_elbow: 1.9, r_hip_roll: 0.12, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 9
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 1.9, l_hip_roll: 0.12, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_roll: -0.12, r_elbow: 1.9, r_hip_roll: 0.12, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 10
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 1.9, l_hip_roll: -0.12, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_roll: 0.12, r_elbow: 1.9, r_hip_roll: -0.12, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 11
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 1.9, l_hip_roll: -0.12, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_roll: 0.12, r_elbow: 1.9, r_hip_roll: -0.12, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 12
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 1.9, l_hip_roll: 0.12, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_roll: -0.12, r_elbow: 1.9, r_hip_roll: 0.12, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 13
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 1.9, l_hip_roll: 0.12, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_roll: -0.12, r_elbow: 1.9, r_hip_roll: 0.12, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 14
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 1.9, l_hip_roll: -0.12, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_roll: 0.12, r_elbow: 1.9, r_hip_roll: -0.12, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 15
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 1.9, l_hip_roll: -0.12, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_roll: 0.12, r_elbow: 1.9, r_hip_roll: -0.12, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 16
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 1.9, l_hip_roll: 0.12, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_roll: -0.12, r_elbow: 1.9, r_hip_roll: 0.12, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
