# composed by motion_library.choreography; edit freely
name: weight_shift
beats: 16
tempo_bpm: 108
description: arms reach_side then disco_point, legs weight_left, head look_left
tags: [weight_shift, arms]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.41, l_ankle_roll: -0.13, l_elbow: 0.252, l_hip_pitch: 0.41, l_hip_roll: 0.13, l_knee: 0.82, l_shoulder_pitch: 0.52, l_shoulder_roll: 0.999, r_ankle_pitch: 0.41,
    r_ankle_roll: -0.13, r_elbow: 0.841, r_hip_pitch: 0.41, r_hip_roll: 0.13, r_knee: 0.82, r_shoulder_pitch: 0.044, r_shoulder_roll: -0.438}
- beat: 0.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.41, l_ankle_roll: -0.13, l_elbow: 0.252, l_hip_pitch: 0.41, l_hip_roll: 0.13, l_knee: 0.82, l_shoulder_pitch: 0.52, l_shoulder_roll: 0.999, r_ankle_pitch: 0.41,
    r_ankle_roll: -0.13, r_elbow: 0.841, r_hip_pitch: 0.41, r_hip_roll: 0.13, r_knee: 0.82, r_shoulder_pitch: 0.044, r_shoulder_roll: -0.438}
- beat: 0.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.4, l_ankle_roll: -0.098, l_elbow: 0.46, l_hip_pitch: 0.4, l_hip_roll: 0.098, l_knee: 0.8, l_shoulder_pitch: 0.463, l_shoulder_roll: 0.735, r_ankle_pitch: 0.4,
    r_ankle_roll: -0.098, r_elbow: 0.634, r_hip_pitch: 0.4, r_hip_roll: 0.098, r_knee: 0.8, r_shoulder_pitch: 0.101, r_shoulder_roll: -0.702}
- beat: 1.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.4, l_ankle_roll: -0.098, l_elbow: 0.46, l_hip_pitch: 0.4, l_hip_roll: 0.098, l_knee: 0.8, l_shoulder_pitch: 0.463, l_shoulder_roll: 0.735, r_ankle_pitch: 0.4,
    r_ankle_roll: -0.098, r_elbow: 0.634, r_hip_pitch: 0.4, r_hip_roll: 0.098, r_knee: 0.8, r_shoulder_pitch: 0.101, r_shoulder_roll: -0.702}
- beat: 1.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.39, l_ankle_roll: -0.065, l_elbow: 0.667, l_hip_pitch: 0.39, l_hip_roll: 0.065, l_knee: 0.78, l_shoulder_pitch: 0.406, l_shoulder_roll: 0.471, r_ankle_pitch: 0.39,
    r_ankle_roll: -0.065, r_elbow: 0.426, r_hip_pitch: 0.39, r_hip_roll: 0.065, r_knee: 0.78, r_shoulder_pitch: 0.157, r_shoulder_roll: -0.967}
- beat: 2.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.39, l_ankle_roll: -0.065, l_elbow: 0.667, l_hip_pitch: 0.39, l_hip_roll: 0.065, l_knee: 0.78, l_shoulder_pitch: 0.406, l_shoulder_roll: 0.471, r_ankle_pitch: 0.39,
    r_ankle_roll: -0.065, r_elbow: 0.426, r_hip_pitch: 0.39, r_hip_roll: 0.065, r_knee: 0.78, r_shoulder_pitch: 0.157, r_shoulder_roll: -0.967}
- beat: 2.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.38, l_ankle_roll: -0.033, l_elbow: 0.46, l_hip_pitch: 0.38, l_hip_roll: 0.033, l_knee: 0.76, l_shoulder_pitch: 0.463, l_shoulder_roll: 0.735, r_ankle_pitch: 0.38,
    r_ankle_roll: -0.033, r_elbow: 0.634, r_hip_pitch: 0.38, r_hip_roll: 0.033, r_knee: 0.76, r_shoulder_pitch: 0.101, r_shoulder_roll: -0.702}
- beat: 3.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.38, l_ankle_roll: -0.033, l_elbow: 0.46, l_hip_pitch: 0.38, l_hip_roll: 0.033, l_knee: 0.76, l_shoulder_pitch: 0.463, l_shoulder_roll: 0.735, r_ankle_pitch: 0.38,
    r_ankle_roll: -0.033, r_elbow: 0.634, r_hip_pitch: 0.38, r_hip_roll: 0.033, r_knee: 0.76, r_shoulder_pitch: 0.101, r_shoulder_roll: -0.702}
- beat: 3.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.37, l_elbow: 0.252, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 0.52, l_shoulder_roll: 0.999, r_ankle_pitch: 0.37, r_elbow: 0.841, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 0.044, r_shoulder_roll: -0.438}
- beat: 4.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.37, l_elbow: 0.252, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 0.52, l_shoulder_roll: 0.999, r_ankle_pitch: 0.37, r_elbow: 0.841, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 0.044, r_shoulder_roll: -0.438}
- beat: 4.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.38, l_ankle_roll: -0.033, l_elbow: 0.46, l_hip_pitch: 0.38, l_hip_roll: 0.033, l_knee: 0.76, l_shoulder_pitch: 0.463, l_shoulder_roll: 0.735, r_ankle_pitch: 0.38,
    r_ankle_roll: -0.033, r_elbow: 0.634, r_hip_pitch: 0.38, r_hip_roll: 0.033, r_knee: 0.76, r_shoulder_pitch: 0.101, r_shoulder_roll: -0.702}
- beat: 5.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.38, l_ankle_roll: -0.033, l_elbow: 0.46, l_hip_pitch: 0.38, l_hip_roll: 0.033, l_knee: 0.76, l_shoulder_pitch: 0.463, l_shoulder_roll: 0.735, r_ankle_pitch: 0.38,
    r_ankle_roll: -0.033, r_elbow: 0.634, r_hip_pitch: 0.38, r_hip_roll: 0.033, r_knee: 0.76, r_shoulder_pitch: 0.101, r_shoulder_roll: -0.702}
- beat: 5.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.39, l_ankle_roll: -0.065, l_elbow: 0.667, l_hip_pitch: 0.39, l_hip_roll: 0.065, l_knee: 0.78, l_shoulder_pitch: 0.406, l_shoulder_roll: 0.471, r_ankle_pitch: 0.39,
    r_ankle_roll: -0.065, r_elbow: 0.426, r_hip_pitch: 0.39, r_hip_roll: 0.065, r_knee: 0.78, r_shoulder_pitch: 0.157, r_shoulder_roll: -0.967}
- beat: 6.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.39, l_ankle_roll: -0.065, l_elbow: 0.667, l_hip_pitch: 0.39, l_hip_roll: 0.065, l_knee: 0.78, l_shoulder_pitch: 0.406, l_shoulder_roll: 0.471, r_ankle_pitch: 0.39,
    r_ankle_roll: -0.065, r_elbow: 0.426, r_hip_pitch: 0.39, r_hip_roll: 0.065, r_knee: 0.78, r_shoulder_pitch: 0.157, r_shoulder_roll: -0.967}
- beat: 6.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.4, l_ankle_roll: -0.098, l_elbow: 0.46, l_hip_pitch: 0.4, l_hip_roll: 0.098, l_knee: 0.8, l_shoulder_pitch: 0.463, l_shoulder_roll: 0.735, r_ankle_pitch: 0.4,
    r_ankle_roll: -0.098, r_elbow: 0.634, r_hip_pitch: 0.4, r_hip_roll: 0.098, r_knee: 0.8, r_shoulder_pitch: 0.101, r_shoulder_roll: -0.702}
- beat: 7.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.4, l_ankle_roll: -0.098, l_elbow: 0.46, l_hip_pitch: 0.4, l_hip_roll: 0.098, l_knee: 0.8, l_shoulder_pitch: 0.463, l_shoulder_roll: 0.735, r_ankle_pitch: 0.4,
    r_ankle_roll: -0.098, r_elbow: 0.634, r_hip_pitch: 0.4, r_hip_roll: 0.098, r_knee: 0.8, r_shoulder_pitch: 0.101, r_shoulder_roll: -0.702}
- beat: 7.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.41, l_ankle_roll: -0.13, l_elbow: 0.233, l_hip_pitch: 0.41, l_hip_roll: 0.13, l_knee: 0.82, l_shoulder_pitch: 1.275, l_shoulder_roll: 0.697, r_ankle_pitch: 0.41,
    r_ankle_roll: -0.13, r_elbow: 0.615, r_hip_pitch: 0.41, r_hip_roll: 0.13, r_knee: 0.82, r_shoulder_pitch: 0.044, r_shoulder_roll: -0.476}
- beat: 8.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.41, l_ankle_roll: -0.13, l_elbow: 0.233, l_hip_pitch: 0.41, l_hip_roll: 0.13, l_knee: 0.82, l_shoulder_pitch: 1.275, l_shoulder_roll: 0.697, r_ankle_pitch: 0.41,
    r_ankle_roll: -0.13, r_elbow: 0.615, r_hip_pitch: 0.41, r_hip_roll: 0.13, r_knee: 0.82, r_shoulder_pitch: 0.044, r_shoulder_roll: -0.476}
- beat: 8.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.4, l_ankle_roll: -0.098, l_elbow: 0.243, l_hip_pitch: 0.4, l_hip_roll: 0.098, l_knee: 0.8, l_shoulder_pitch: 0.765, l_shoulder_roll: 0.528, r_ankle_pitch: 0.4,
    r_ankle_roll: -0.098, r_elbow: 0.615, r_hip_pitch: 0.4, r_hip_roll: 0.098, r_knee: 0.8, r_shoulder_pitch: 0.044, r_shoulder_roll: -0.476}
- beat: 9.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.4, l_ankle_roll: -0.098, l_elbow: 0.243, l_hip_pitch: 0.4, l_hip_roll: 0.098, l_knee: 0.8, l_shoulder_pitch: 0.765, l_shoulder_roll: 0.528, r_ankle_pitch: 0.4,
    r_ankle_roll: -0.098, r_elbow: 0.615, r_hip_pitch: 0.4, r_hip_roll: 0.098, r_knee: 0.8, r_shoulder_pitch: 0.044, r_shoulder_roll: -0.476}
- beat: 9.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.39, l_ankle_roll: -0.065, l_elbow: 0.252, l_hip_pitch: 0.39, l_hip_roll: 0.065, l_knee: 0.78, l_shoulder_pitch: 0.255, l_shoulder_roll: 0.358, r_ankle_pitch: 0.39,
    r_ankle_roll: -0.065, r_elbow: 0.615, r_hip_pitch: 0.39, r_hip_roll: 0.065, r_knee: 0.78, r_shoulder_pitch: 0.044, r_shoulder_roll: -0.476}
- beat: 10.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.39, l_ankle_roll: -0.065, l_elbow: 0.252, l_hip_pitch: 0.39, l_hip_roll: 0.065, l_knee: 0.78, l_shoulder_pitch: 0.255, l_shoulder_roll: 0.358, r_ankle_pitch: 0.39,
    r_ankle_roll: -0.065, r_elbow: 0.615, r_hip_pitch: 0.39, r_hip_roll: 0.065, r_knee: 0.78, r_shoulder_pitch: 0.044, r_shoulder_roll: -0.476}
- beat: 10.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.38, l_ankle_roll: -0.033, l_elbow: 0.243, l_hip_pitch: 0.38, l_hip_roll: 0.033, l_knee: 0.76, l_shoulder_pitch: 0.765, l_shoulder_roll: 0.528, r_ankle_pitch: 0.38,
    r_ankle_roll: -0.033, r_elbow: 0.615, r_hip_pitch: 0.38, r_hip_roll: 0.033, r_knee: 0.76, r_shoulder_pitch: 0.044, r_shoulder_roll: -0.476}
- beat: 11.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.38, l_ankle_roll: -0.033, l_elbow: 0.243, l_hip_pitch: 0.38, l_hip_roll: 0.033, l_knee: 0.76, l_shoulder_pitch: 0.765, l_shoulder_roll: 0.528, r_ankle_pitch: 0.38,
    r_ankle_roll: -0.033, r_elbow: 0.615, r_hip_pitch: 0.38, r_hip_roll: 0.033, r_knee: 0.76, r_shoulder_pitch: 0.044, r_shoulder_roll: -0.476}
- beat: 11.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.37, l_elbow: 0.233, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.275, l_shoulder_roll: 0.697, r_ankle_pitch: 0.37, r_elbow: 0.615, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 0.044, r_shoulder_roll: -0.476}
- beat: 12.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.37, l_elbow: 0.233, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.275, l_shoulder_roll: 0.697, r_ankle_pitch: 0.37, r_elbow: 0.615, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 0.044, r_shoulder_roll: -0.476}
- beat: 12.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.38, l_ankle_roll: -0.033, l_elbow: 0.243, l_hip_pitch: 0.38, l_hip_roll: 0.033, l_knee: 0.76, l_shoulder_pitch: 0.765, l_shoulder_roll: 0.528, r_ankle_pitch: 0.38,
    r_ankle_roll: -0.033, r_elbow: 0.615, r_hip_pitch: 0.38, r_hip_roll: 0.033, r_knee: 0.76, r_shoulder_pitch: 0.044, r_shoulder_roll: -0.476}
- beat: 13.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.38, l_ankle_roll: -0.033, l_elbow: 0.243, l_hip_pitch: 0.38, l_hip_roll: 0.033, l_knee: 0.76, l_shoulder_pitch: 0.765, l_shoulder_roll: 0.528, r_ankle_pitch: 0.38,
    r_ankle_roll: -0.033, r_elbow: 0.615, r_hip_pitch: 0.38, r_hip_roll: 0.033, r_knee: 0.76, r_shoulder_pitch: 0.044, r_shoulder_roll: -0.476}
- beat: 13.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.39, l_ankle_roll: -0.065, l_elbow: 0.252, l_hip_pitch: 0.39, l_hip_roll: 0.065, l_knee: 0.78, l_shoulder_pitch: 0.255, l_shoulder_roll: 0.358, r_ankle_pitch: 0.39,
    r_ankle_roll: -0.065, r_elbow: 0.615, r_hip_pitch: 0.39, r_hip_roll: 0.065, r_knee: 0.78, r_shoulder_pitch: 0.044, r_shoulder_roll: -0.476}
- beat: 14.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.39, l_ankle_roll: -0.065, l_elbow: 0.252, l_hip_pitch: 0.39, l_hip_roll: 0.065, l_knee: 0.78, l_shoulder_pitch: 0.255, l_shoulder_roll: 0.358, r_ankle_pitch: 0.39,
    r_ankle_roll: -0.065, r_elbow: 0.615, r_hip_pitch: 0.39, r_hip_roll: 0.065, r_knee: 0.78, r_shoulder_pitch: 0.044, r_shoulder_roll: -0.476}
- beat: 14.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.4, l_ankle_roll: -0.098, l_elbow: 0.243, l_hip_pitch: 0.4, l_hip_roll: 0.098, l_knee: 0.8, l_shoulder_pitch: 0.765, l_shoulder_roll: 0.528, r_ankle_pitch: 0.4,
    r_ankle_roll: -0.098, r_elbow: 0.615, r_hip_pitch: 0.4, r_hip_roll: 0.098, r_knee: 0.8, r_shoulder_pitch: 0.044, r_shoulder_roll: -0.476}
- beat: 15.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.4, l_ankle_roll: -0.098, l_elbow: 0.243, l_hip_pitch: 0.4, l_hip_roll: 0.098, l_knee: 0.8, l_shoulder_pitch: 0.765, l_shoulder_roll: 0.528, r_ankle_pitch: 0.4,
    r_ankle_roll: -0.098, r_elbow: 0.615, r_hip_pitch: 0.4, r_hip_roll: 0.098, r_knee: 0.8, r_shoulder_pitch: 0.044, r_shoulder_roll: -0.476}
- beat: 15.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.41, l_ankle_roll: -0.13, l_elbow: 0.233, l_hip_pitch: 0.41, l_hip_roll: 0.13, l_knee: 0.82, l_shoulder_pitch: 1.275, l_shoulder_roll: 0.697, r_ankle_pitch: 0.41,
    r_ankle_roll: -0.13, r_elbow: 0.615, r_hip_pitch: 0.41, r_hip_roll: 0.13, r_knee: 0.82, r_shoulder_pitch: 0.044, r_shoulder_roll: -0.476}
- beat: 16
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.41, l_ankle_roll: -0.13, l_elbow: 0.233, l_hip_pitch: 0.41, l_hip_roll: 0.13, l_knee: 0.82, l_shoulder_pitch: 1.275, l_shoulder_roll: 0.697, r_ankle_pitch: 0.41,
    r_ankle_roll: -0.13, r_elbow: 0.615, r_hip_pitch: 0.41, r_hip_roll: 0.13, r_knee: 0.82, r_shoulder_pitch: 0.044, r_shoulder_roll: -0.476}
