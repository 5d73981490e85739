# composed by motion_library.choreography; edit freely
name: swim
beats: 16
tempo_bpm: 98
description: arms swim then swim, legs sway, head turn
tags: [arms, swim, sway]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 1.385, l_shoulder_roll: 0.3, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: 0.115,
    r_shoulder_roll: -0.3}
- beat: 1
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 1.385, l_shoulder_roll: 0.3, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: 0.115,
    r_shoulder_roll: -0.3}
- beat: 2
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: 0.192, l_shoulder_roll: 0.3, r_ankle_roll: 0.12, r_elbow: 0.3, r_hip_roll: -0.12, r_shoulder_pitch: 1.308,
    r_shoulder_roll: -0.3}
- beat: 3
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: 0.192, l_shoulder_roll: 0.3, r_ankle_roll: 0.12, r_elbow: 0.3, r_hip_roll: -0.12, r_shoulder_pitch: 1.308,
    r_shoulder_roll: -0.3}
- beat: 4
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 1.385, l_shoulder_roll: 0.3, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: 0.115,
    r_shoulder_roll: -0.3}
- beat: 5
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 1.385, l_shoulder_roll: 0.3, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: 0.115,
    r_shoulder_roll: -0.3}
- beat: 6
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: 0.192, l_shoulder_roll: 0.3, r_ankle_roll: 0.12, r_elbow: 0.3, r_hip_roll: -0.12, r_shoulder_pitch: 1.308,
    r_shoulder_roll: -0.3}
- beat: 7
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: 0.192, l_shoulder_roll: 0.3, r_ankle_roll: 0.12, r_elbow: 0.3, r_hip_roll: -0.12, r_shoulder_pitch: 1.308,
    r_shoulder_roll: -0.3}
- beat: 8
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 1.385, l_shoulder_roll: 0.3, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: 0.115,
    r_shoulder_roll: -0.3}
- beat: 9
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 1.385, l_shoulder_roll: 0.3, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: 0.115,
    r_shoulder_roll: -0.3}
- beat: 10
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: 0.192, l_shoulder_roll: 0.3, r_ankle_roll: 0.12, r_elbow: 0.3, r_hip_roll: -0.12, r_shoulder_pitch: 1.308,
    r_shoulder_roll: -0.3}
- beat: 11
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: 0.192, l_shoulder_roll: 0.3, r_ankle_roll: 0.12, r_elbow: 0.3, r_hip_roll: -0.12, r_shoulder_pitch: 1.308,
    r_shoulder_roll: -0.3}
- beat: 12
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 1.385, l_shoulder_roll: 0.3, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: 0.115,
    r_shoulder_roll: -0.3}
- beat: 13
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 1.385, l_shoulder_roll: 0.3, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: 0.115,
    r_shoulder_roll: -0.3}
- beat: 14
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: 0.192, l_shoulder_roll: 0.3, r_ankle_roll: 0.12, r_elbow: 0.3, r_hip_roll: -0.12, r_shoulder_pitch: 1.308,
    r_shoulder_roll: -0.3}
- beat: 15
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: 0.192, l_shoulder_roll: 0.3, r_ankle_roll: 0.12, r_elbow: 0.3, r_hip_roll: -0.12, r_shoulder_pitch: 1.308,
    r_shoulder_roll: -0.3}
- beat: 16
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 1.385, l_shoulder_roll: 0.3, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: 0.115,
    r_shoulder_roll: -0.3}
