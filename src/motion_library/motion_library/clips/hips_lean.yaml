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
- beat: 0.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.41, l_ankle_roll: -0.13, l_elbow: 1.9, l_hip_pitch: 0.41, l_hip_roll: 0.13, l_knee: 0.82, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.41,
    r_ankle_roll: -0.13, r_elbow: 1.9, r_hip_pitch: 0.41, r_hip_roll: 0.13, r_knee: 0.82, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 0.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.4, l_ankle_roll: -0.098, l_elbow: 1.9, l_hip_pitch: 0.4, l_hip_roll: 0.098, l_knee: 0.8, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.4,
    r_ankle_roll: -0.098, r_elbow: 1.9, r_hip_pitch: 0.4, r_hip_roll: 0.098, r_knee: 0.8, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 1.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.4, l_ankle_roll: -0.098, l_elbow: 1.9, l_hip_pitch: 0.4, l_hip_roll: 0.098, l_knee: 0.8, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.4,
    r_ankle_roll: -0.098, r_elbow: 1.9, r_hip_pitch: 0.4, r_hip_roll: 0.098, r_knee: 0.8, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 1.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.39, l_ankle_roll: -0.065, l_elbow: 1.9, l_hip_pitch: 0.39, l_hip_roll: 0.065, l_knee: 0.78, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.39,
    r_ankle_roll: -0.065, r_elbow: 1.9, r_hip_pitch: 0.39, r_hip_roll: 0.065, r_knee: 0.78, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 2.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.39, l_ankle_roll: -0.065, l_elbow: 1.9, l_hip_pitch: 0.39, l_hip_roll: 0.065, l_knee: 0.78, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.39,
    r_ankle_roll: -0.065, r_elbow: 1.9, r_hip_pitch: 0.39, r_hip_roll: 0.065, r_knee: 0.78, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 2.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.38, l_ankle_roll: -0.033, l_elbow: 1.9, l_hip_pitch: 0.38, l_hip_roll: 0.033, l_knee: 0.76, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.38,
    r_ankle_roll: -0.033, r_elbow: 1.9, r_hip_pitch: 0.38, r_hip_roll: 0.033, r_knee: 0.76, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 3.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.38, l_ankle_roll: -0.033, l_elbow: 1.9, l_hip_pitch: 0.38, l_hip_roll: 0.033, l_knee: 0.76, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.38,
    r_ankle_roll: -0.033, r_elbow: 1.9, r_hip_pitch: 0.38, r_hip_roll: 0.033, r_knee: 0.76, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 3.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.37, l_elbow: 1.9, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.37, r_elbow: 1.9, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 4.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.37, l_elbow: 1.9, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.37, r_elbow: 1.9, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 4.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.38, l_ankle_roll: -0.033, l_elbow: 1.9, l_hip_pitch: 0.38, l_hip_roll: 0.033, l_knee: 0.76, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.38,
    r_ankle_roll: -0.033, r_elbow: 1.9, r_hip_pitch: 0.38, r_hip_roll: 0.033, r_knee: 0.76, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 5.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.38, l_ankle_roll: -0.033, l_elbow: 1.9, l_hip_pitch: 0.38, l_hip_roll: 0.033, l_knee: 0.76, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.38,
    r_ankle_roll: -0.033, r_elbow: 1.9, r_hip_pitch: 0.38, r_hip_roll: 0.033, r_knee: 0.76, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 5.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.39, l_ankle_roll: -0.065, l_elbow: 1.9, l_hip_pitch: 0.39, l_hip_roll: 0.065, l_knee: 0.78, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.39,
    r_ankle_roll: -0.065, r_elbow: 1.9, r_hip_pitch: 0.39, r_hip_roll: 0.065, r_knee: 0.78, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 6.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.39, l_ankle_roll: -0.065, l_elbow: 1.9, l_hip_pitch: 0.39, l_hip_roll: 0.065, l_knee: 0.78, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.39,
    r_ankle_roll: -0.065, r_elbow: 1.9, r_hip_pitch: 0.39, r_hip_roll: 0.065, r_knee: 0.78, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 6.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.4, l_ankle_roll: -0.098, l_elbow: 1.9, l_hip_pitch: 0.4, l_hip_roll: 0.098, l_knee: 0.8, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.4,
    r_ankle_roll: -0.098, r_elbow: 1.9, r_hip_pitch: 0.4, r_hip_roll: 0.098, r_knee: 0.8, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 7.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.4, l_ankle_roll: -0.098, l_elbow: 1.9, l_hip_pitch: 0.4, l_hip_roll: 0.098, l_knee: 0.8, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.4,
    r_ankle_roll: -0.098, r_elbow: 1.9, r_hip_pitch: 0.4, r_hip_roll: 0.098, r_knee: 0.8, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 7.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.41, l_ankle_roll: -0.13, l_elbow: 1.9, l_hip_pitch: 0.41, l_hip_roll: 0.13, l_knee: 0.82, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.41,
    r_ankle_roll: -0.13, r_elbow: 1.9, r_hip_pitch: 0.41, r_hip_roll: 0.13, r_knee: 0.82, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 8.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.41, l_ankle_roll: -0.13, l_elbow: 1.9, l_hip_pitch: 0.41, l_hip_roll: 0.13, l_knee: 0.82, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.41,
    r_ankle_roll: -0.13, r_elbow: 1.9, r_hip_pitch: 0.41, r_hip_roll: 0.13, r_knee: 0.82, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 8.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.4, l_ankle_roll: -0.098, l_elbow: 1.9, l_hip_pitch: 0.4, l_hip_roll: 0.098, l_knee: 0.8, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.4,
    r_ankle_roll: -0.098, r_elbow: 1.9, r_hip_pitch: 0.4, r_hip_roll: 0.098, r_knee: 0.8, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 9.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.4, l_ankle_roll: -0.098, l_elbow: 1.9, l_hip_pitch: 0.4, l_hip_roll: 0.098, l_knee: 0.8, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.4,
    r_ankle_roll: -0.098, r_elbow: 1.9, r_hip_pitch: 0.4, r_hip_roll: 0.098, r_knee: 0.8, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 9.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.39, l_ankle_roll: -0.065, l_elbow: 1.9, l_hip_pitch: 0.39, l_hip_roll: 0.065, l_knee: 0.78, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.39,
    r_ankle_roll: -0.065, r_elbow: 1.9, r_hip_pitch: 0.39, r_hip_roll: 0.065, r_knee: 0.78, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 10.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.39, l_ankle_roll: -0.065, l_elbow: 1.9, l_hip_pitch: 0.39, l_hip_roll: 0.065, l_knee: 0.78, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.39,
    r_ankle_roll: -0.065, r_elbow: 1.9, r_hip_pitch: 0.39, r_hip_roll: 0.065, r_knee: 0.78, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 10.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.38, l_ankle_roll: -0.033, l_elbow: 1.9, l_hip_pitch: 0.38, l_hip_roll: 0.033, l_knee: 0.76, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.38,
    r_ankle_roll: -0.033, r_elbow: 1.9, r_hip_pitch: 0.38, r_hip_roll: 0.033, r_knee: 0.76, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 11.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.38, l_ankle_roll: -0.033, l_elbow: 1.9, l_hip_pitch: 0.38, l_hip_roll: 0.033, l_knee: 0.76, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.38,
    r_ankle_roll: -0.033, r_elbow: 1.9, r_hip_pitch: 0.38, r_hip_roll: 0.033, r_knee: 0.76, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 11.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.37, l_elbow: 1.9, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.37, r_elbow: 1.9, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 12.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.37, l_elbow: 1.9, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.37, r_elbow: 1.9, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 12.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.38, l_ankle_roll: -0.033, l_elbow: 1.9, l_hip_pitch: 0.38, l_hip_roll: 0.033, l_knee: 0.76, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.38,
    r_ankle_roll: -0.033, r_elbow: 1.9, r_hip_pitch: 0.38, r_hip_roll: 0.033, r_knee: 0.76, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 13.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.38, l_ankle_roll: -0.033, l_elbow: 1.9, l_hip_pitch: 0.38, l_hip_roll: 0.033, l_knee: 0.76, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.38,
    r_ankle_roll: -0.033, r_elbow: 1.9, r_hip_pitch: 0.38, r_hip_roll: 0.033, r_knee: 0.76, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 13.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.39, l_ankle_roll: -0.065, l_elbow: 1.9, l_hip_pitch: 0.39, l_hip_roll: 0.065, l_knee: 0.78, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.39,
    r_ankle_roll: -0.065, r_elbow: 1.9, r_hip_pitch: 0.39, r_hip_roll: 0.065, r_knee: 0.78, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 14.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.39, l_ankle_roll: -0.065, l_elbow: 1.9, l_hip_pitch: 0.39, l_hip_roll: 0.065, l_knee: 0.78, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.39,
    r_ankle_roll: -0.065, r_elbow: 1.9, r_hip_pitch: 0.39, r_hip_roll: 0.065, r_knee: 0.78, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 14.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.4, l_ankle_roll: -0.098, l_elbow: 1.9, l_hip_pitch: 0.4, l_hip_roll: 0.098, l_knee: 0.8, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.4,
    r_ankle_roll: -0.098, r_elbow: 1.9, r_hip_pitch: 0.4, r_hip_roll: 0.098, r_knee: 0.8, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 15.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.4, l_ankle_roll: -0.098, l_elbow: 1.9, l_hip_pitch: 0.4, l_hip_roll: 0.098, l_knee: 0.8, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.4,
    r_ankle_roll: -0.098, r_elbow: 1.9, r_hip_pitch: 0.4, r_hip_roll: 0.098, r_knee: 0.8, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 15.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.41, l_ankle_roll: -0.13, l_elbow: 1.9, l_hip_pitch: 0.41, l_hip_roll: 0.13, l_knee: 0.82, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.41,
    r_ankle_roll: -0.13, r_elbow: 1.9, r_hip_pitch: 0.41, r_hip_roll: 0.13, r_knee: 0.82, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 16
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.41, l_ankle_roll: -0.13, l_elbow: 1.9, l_hip_pitch: 0.41, l_hip_roll: 0.13, l_knee: 0.82, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_ankle_pitch: 0.41,
    r_ankle_roll: -0.13, r_elbow: 1.9, r_hip_pitch: 0.41, r_hip_roll: 0.13, r_knee: 0.82, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
