# composed by motion_library.choreography; edit freely
name: weight_shift
beats: 16
tempo_bpm: 108
description: arms reach_side then disco_point, legs weight_left, head look_left
tags: [weight_shift, arms]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.41, l_ankle_roll: -0.13, l_elbow: 0.246, l_hip_pitch: 0.41, l_hip_roll: 0.13, l_knee: 0.82, l_shoulder_pitch: 0.511, l_shoulder_roll: 1.022, r_ankle_pitch: 0.41,
    r_ankle_roll: -0.13, r_elbow: 0.855, r_hip_pitch: 0.41, r_hip_roll: 0.13, r_knee: 0.82, r_shoulder_pitch: 0.042, r_shoulder_roll: -0.429}
- beat: 1
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.41, l_ankle_roll: -0.13, l_elbow: 0.246, l_hip_pitch: 0.41, l_hip_roll: 0.13, l_knee: 0.82, l_shoulder_pitch: 0.511, l_shoulder_roll: 1.022, r_ankle_pitch: 0.41,
    r_ankle_roll: -0.13, r_elbow: 0.855, r_hip_pitch: 0.41, r_hip_roll: 0.13, r_knee: 0.82, r_shoulder_pitch: 0.042, r_shoulder_roll: -0.429}
- beat: 2
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.41, l_ankle_roll: -0.13, l_elbow: 0.687, l_hip_pitch: 0.41, l_hip_roll: 0.13, l_knee: 0.82, l_shoulder_pitch: 0.391, l_shoulder_roll: 0.461, r_ankle_pitch: 0.41,
    r_ankle_roll: -0.13, r_elbow: 0.414, r_hip_pitch: 0.41, r_hip_roll: 0.13, r_knee: 0.82, r_shoulder_pitch: 0.163, r_shoulder_roll: -0.99}
- beat: 3
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.41, l_ankle_roll: -0.13, l_elbow: 0.687, l_hip_pitch: 0.41, l_hip_roll: 0.13, l_knee: 0.82, l_shoulder_pitch: 0.391, l_shoulder_roll: 0.461, r_ankle_pitch: 0.41,
    r_ankle_roll: -0.13, r_elbow: 0.414, r_hip_pitch: 0.41, r_hip_roll: 0.13, r_knee: 0.82, r_shoulder_pitch: 0.163, r_shoulder_roll: -0.99}
- beat: 4
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.37, l_elbow: 0.246, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 0.511, l_shoulder_roll: 1.022, r_ankle_pitch: 0.37, r_elbow: 0.855, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 0.042, r_shoulder_roll: -0.429}
- beat: 5
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.37, l_elbow: 0.246, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 0.511, l_shoulder_roll: 1.022, r_ankle_pitch: 0.37, r_elbow: 0.855, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 0.042, r_shoulder_roll: -0.429}
- beat: 6
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.37, l_elbow: 0.687, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 0.391, l_shoulder_roll: 0.461, r_ankle_pitch: 0.37, r_elbow: 0.414, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 0.163, r_shoulder_roll: -0.99}
- beat: 7
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.37, l_elbow: 0.687, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 0.391, l_shoulder_roll: 0.461, r_ankle_pitch: 0.37, r_elbow: 0.414, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 0.163, r_shoulder_roll: -0.99}
- beat: 8
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.41, l_ankle_roll: -0.13, l_elbow: 0.226, l_hip_pitch: 0.41, l_hip_roll: 0.13, l_knee: 0.82, l_shoulder_pitch: 1.313, l_shoulder_roll: 0.701, r_ankle_pitch: 0.41,
    r_ankle_roll: -0.13, r_elbow: 0.614, r_hip_pitch: 0.41, r_hip_roll: 0.13, r_knee: 0.82, r_shoulder_pitch: 0.042, r_shoulder_roll: -0.469}
- beat: 9
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.41, l_ankle_roll: -0.13, l_elbow: 0.226, l_hip_pitch: 0.41, l_hip_roll: 0.13, l_knee: 0.82, l_shoulder_pitch: 1.313, l_shoulder_roll: 0.701, r_ankle_pitch: 0.41,
    r_ankle_roll: -0.13, r_elbow: 0.614, r_hip_pitch: 0.41, r_hip_roll: 0.13, r_knee: 0.82, r_shoulder_pitch: 0.042, r_shoulder_roll: -0.469}
- beat: 10
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.41, l_ankle_roll: -0.13, l_elbow: 0.246, l_hip_pitch: 0.41, l_hip_roll: 0.13, l_knee: 0.82, l_shoulder_pitch: 0.231, l_shoulder_roll: 0.341, r_ankle_pitch: 0.41,
    r_ankle_roll: -0.13, r_elbow: 0.614, r_hip_pitch: 0.41, r_hip_roll: 0.13, r_knee: 0.82, r_shoulder_pitch: 0.042, r_shoulder_roll: -0.469}
- beat: 11
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.41, l_ankle_roll: -0.13, l_elbow: 0.246, l_hip_pitch: 0.41, l_hip_roll: 0.13, l_knee: 0.82, l_shoulder_pitch: 0.231, l_shoulder_roll: 0.341, r_ankle_pitch: 0.41,
    r_ankle_roll: -0.13, r_elbow: 0.614, r_hip_pitch: 0.41, r_hip_roll: 0.13, r_knee: 0.82, r_shoulder_pitch: 0.042, r_shoulder_roll: -0.469}
- beat: 12
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.37, l_elbow: 0.226, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.313, l_shoulder_roll: 0.701, r_ankle_pitch: 0.37, r_elbow: 0.614, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 0.042, r_shoulder_roll: -0.469}
- beat: 13
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.37, l_elbow: 0.226, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.313, l_shoulder_roll: 0.701, r_ankle_pitch: 0.37, r_elbow: 0.614, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 0.042, r_shoulder_roll: -0.469}
- beat: 14
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.37, l_elbow: 0.246, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 0.231, l_shoulder_roll: 0.341, r_ankle_pitch: 0.37, r_elbow: 0.614, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 0.042, r_shoulder_roll: -0.469}
- beat: 15
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.37, l_elbow: 0.246, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 0.231, l_shoulder_roll: 0.341, r_ankle_pitch: 0.37, r_elbow: 0.614, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 0.042, r_shoulder_roll: -0.469}
- beat: 16
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_pitch: 0.41, l_ankle_roll: -0.13, l_elbow: 0.226, l_hip_pitch: 0.41, l_hip_roll: 0.13, l_knee: 0.82, l_shoulder_pitch: 1.313, l_shoulder_roll: 0.701, r_ankle_pitch: 0.41,
    r_ankle_roll: -0.13, r_elbow: 0.614, r_hip_pitch: 0.41, r_hip_roll: 0.13, r_knee: 0.82, r_shoulder_pitch: 0.042, r_shoulder_roll: -0.469}
