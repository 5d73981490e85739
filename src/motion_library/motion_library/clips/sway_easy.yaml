# composed by motion_library.choreography; edit freely
name: sway_easy
beats: 16
tempo_bpm: 82
description: arms rest then pendulum, legs sway, head still
tags: [legs, sway]
mirrorable: true
keyframes:
- beat: 0
  pose: {l_ankle_roll: -0.12, l_elbow: 0.454, l_hip_roll: 0.12, l_shoulder_pitch: 0.089, l_shoulder_roll: 0.261, r_ankle_roll: -0.12, r_hip_roll: 0.12}
- beat: 1
  pose: {l_ankle_roll: -0.12, l_elbow: 0.454, l_hip_roll: 0.12, l_shoulder_pitch: 0.089, l_shoulder_roll: 0.261, r_ankle_roll: -0.12, r_hip_roll: 0.12}
- beat: 2
  pose: {l_ankle_roll: 0.12, l_elbow: 0.454, l_hip_roll: -0.12, l_shoulder_pitch: 0.089, l_shoulder_roll: 0.261, r_ankle_roll: 0.12, r_hip_roll: -0.12}
- beat: 3
  pose: {l_ankle_roll: 0.12, l_elbow: 0.454, l_hip_roll: -0.12, l_shoulder_pitch: 0.089, l_shoulder_roll: 0.261, r_ankle_roll: 0.12, r_hip_roll: -0.12}
- beat: 4
  pose: {l_ankle_roll: -0.12, l_elbow: 0.454, l_hip_roll: 0.12, l_shoulder_pitch: 0.089, l_shoulder_roll: 0.261, r_ankle_roll: -0.12, r_hip_roll: 0.12}
- beat: 5
  pose: {l_ankle_roll: -0.12, l_elbow: 0.454, l_hip_roll: 0.12, l_shoulder_pitch: 0.089, l_shoulder_roll: 0.261, r_ankle_roll: -0.12, r_hip_roll: 0.12}
- beat: 6
  pose: {l_ankle_roll: 0.12, l_elbow: 0.454, l_hip_roll: -0.12, l_shoulder_pitch: 0.089, l_shoulder_roll: 0.261, r_ankle_roll: 0.12, r_hip_roll: -0.12}
- beat: 7
  pose: {l_ankle_roll: 0.12, l_elbow: 0.454, l_hip_roll: -0.12, l_shoulder_pitch: 0.089, l_shoulder_roll: 0.261, r_ankle_roll: 0.12, r_hip_roll: -0.12}
- beat: 8
  pose: {l_ankle_roll: -0.12, l_elbow: 0.34, l_hip_roll: 0.12, l_shoulder_pitch: 0.944, l_shoulder_roll: 0.29, r_ankle_roll: -0.12, r_hip_roll: 0.12}
- beat: 9
  pose: {l_ankle_roll: -0.12, l_elbow: 0.34, l_hip_roll: 0.12, l_shoulder_pitch: 0.944, l_shoulder_roll: 0.29, r_ankle_roll: -0.12, r_hip_roll: 0.12}
- beat: 10
  pose: {l_ankle_roll: 0.12, l_elbow: 0.34, l_hip_roll: -0.12, l_shoulder_pitch: -0.482, l_shoulder_roll: 0.29, r_ankle_roll: 0.12, r_hip_roll: -0.12}
- beat: 11
  pose: {l_ankle_roll: 0.12, l_elbow: 0.34, l_hip_roll: -0.12, l_shoulder_pitch: -0.482, l_shoulder_roll: 0.29, r_ankle_roll: 0.12, r_hip_roll: -0.12}
- beat: 12
  pose: {l_ankle_roll: -0.12, l_elbow: 0.34, l_hip_roll: 0.12, l_shoulder_pitch: 0.944, l_shoulder_roll: 0.29, r_ankle_roll: -0.12, r_hip_roll: 0.12}
- beat: 13
  pose: {l_ankle_roll: -0.12, l_elbow: 0.34, l_hip_roll: 0.12, l_shoulder_pitch: 0.944, l_shoulder_roll: 0.29, r_ankle_roll: -0.12, r_hip_roll: 0.12}
- beat: 14
  pose: {l_ankle_roll: 0.12, l_elbow: 0.34, l_hip_roll: -0.12, l_shoulder_pitch: -0.482, l_shoulder_roll: 0.29, r_ankle_roll: 0.12, r_hip_roll: -0.12}
- beat: 15
  pose: {l_ankle_roll: 0.12, l_elbow: 0.34, l_hip_roll: -0.12, l_shoulder_pitch: -0.482, l_shoulder_roll: 0.29, r_ankle_roll: 0.12, r_hip_roll: -0.12}
- beat: 16
  pose: {l_ankle_roll: -0.12, l_elbow: 0.34, l_hip_roll: 0.12, l_shoulder_pitch: 0.944, l_shoulder_roll: 0.29, r_ankle_roll: -0.12, r_hip_roll: 0.12}
