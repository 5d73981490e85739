# composed by motion_library.choreography; edit freely
name: hips_lean
beats: 16
tempo_bpm: 100
description: arms hips_hands then hips_hands, legs weight_left, head look_left
tags: [hips, weight_shift]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.41, l_ankle_roll: -0.13, l_elbow: 1.9, l_hip_pitch: 0.41, l_hip_roll: 0.13, l_knee: 0.82, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.41,
    r_ankle_roll: -0.13, r_elbow: 1.9, r_hip_pitch: 0.41, r_hip_roll: 0.13, r_knee: 0.82, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 1
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.41, l_ankle_roll: -0.13, l_elbow: 1.9, l_hip_pitch: 0.41, l_hip_roll: 0.13, l_knee: 0.82, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.41,
    r_ankle_roll: -0.13, r_elbow: 1.9, r_hip_pitch: 0.41, r_hip_roll: 0.13, r_knee: 0.82, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 2
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.41, l_ankle_roll: -0.13, l_elbow: 1.9, l_hip_pitch: 0.41, l_hip_roll: 0.13, l_knee: 0.82, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.41,
    r_ankle_roll: -0.13, r_elbow: 1.9, r_hip_pitch: 0.41, r_hip_roll: 0.13, r_knee: 0.82, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 3
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.41, l_ankle_roll: -0.13, l_elbow: 1.9, l_hip_pitch: 0.41, l_hip_roll: 0.13, l_knee: 0.82, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.41,
    r_ankle_roll: -0.13, r_elbow: 1.9, r_hip_pitch: 0.41, r_hip_roll: 0.13, r_knee: 0.82, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 4
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.37, l_elbow: 1.9, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.37, r_elbow: 1.9, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 5
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.37, l_elbow: 1.9, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.37, r_elbow: 1.9, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 6
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.37, l_elbow: 1.9, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.37, r_elbow: 1.9, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 7
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.37, l_elbow: 1.9, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.37, r_elbow: 1.9, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 8
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.41, l_ankle_roll: -0.13, l_elbow: 1.9, l_hip_pitch: 0.41, l_hip_roll: 0.13, l_knee: 0.82, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.41,
    r_ankle_roll: -0.13, r_elbow: 1.9, r_hip_pitch: 0.41, r_hip_roll: 0.13, r_knee: 0.82, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 9
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.41, l_ankle_roll: -0.13, l_elbow: 1.9, l_hip_pitch: 0.41, l_hip_roll: 0.13, l_knee: 0.82, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.41,
    r_ankle_roll: -0.13, r_elbow: 1.9, r_hip_pitch: 0.41, r_hip_roll: 0.13, r_knee: 0.82, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 10
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.41, l_ankle_roll: -0.13, l_elbow: 1.9, l_hip_pitch: 0.41, l_hip_roll: 0.13, l_knee: 0.82, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.41,
    r_ankle_roll: -0.13, r_elbow: 1.9, r_hip_pitch: 0.41, r_hip_roll: 0.13, r_knee: 0.82, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 11
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.41, l_ankle_roll: -0.13, l_elbow: 1.9, l_hip_pitch: 0.41, l_hip_roll: 0.13, l_knee: 0.82, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.41,
    r_ankle_roll: -0.13, r_elbow: 1.9, r_hip_pitch: 0.41, r_hip_roll: 0.13, r_knee: 0.82, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 12
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.37, l_elbow: 1.9, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.37, r_elbow: 1.9, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 13
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.37, l_elbow: 1.9, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.37, r_elbow: 1.9, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 14
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.37, l_elbow: 1.9, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.37, r_elbow: 1.9, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 15
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.37, l_elbow: 1.9, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.37, r_elbow: 1.9, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 16
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.41, l_ankle_roll: -0.13, l_elbow: 1.9, l_hip_pitch: 0.41, l_hip_roll: 0.13, l_knee: 0.82, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.41,
    r_ankle_roll: -0.13, r_elbow: 1.9, r_hip_pitch: 0.41, r_hip_roll: 0.13, r_knee: 0.82, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
