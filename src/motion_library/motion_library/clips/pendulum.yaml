# composed by motion_library.choreography; edit freely
name: pendulum
beats: 16
tempo_bpm: 88
description: arms pendulum then pendulum, legs sway, head still
tags: [arms, swing, sway]
mirrorable: true
keyframes:
- beat: 0
  pose: {l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 0.949, l_shoulder_roll: 0.3, r_ankle_roll: -0.12, r_hip_roll: 0.12}
- beat: 1
  pose: {l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 0.949, l_shoulder_roll: 0.3, r_ankle_roll: -0.12, r_hip_roll: 0.12}
- beat: 2
  pose: {l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: -0.38, l_shoulder_roll: 0.3, r_ankle_roll: 0.12, r_hip_roll: -0.12}
- beat: 3
  pose: {l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: -0.38, l_shoulder_roll: 0.3, r_ankle_roll: 0.12, r_hip_roll: -0.12}
- beat: 4
  pose: {l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 0.949, l_shoulder_roll: 0.3, r_ankle_roll: -0.12, r_hip_roll: 0.12}
- beat: 5
  pose: {l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 0.949, l_shoulder_roll: 0.3, r_ankle_roll: -0.12, r_hip_roll: 0.12}
- beat: 6
  pose: {l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: -0.38, l_shoulder_roll: 0.3, r_ankle_roll: 0.12, r_hip_roll: -0.12}
- beat: 7
  pose: {l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: -0.38, l_shoulder_roll: 0.3, r_ankle_roll: 0.12, r_hip_roll: -0.12}
- beat: 8
  pose: {l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 0.949, l_shoulder_roll: 0.3, r_ankle_roll: -0.12, r_hip_roll: 0.12}
- beat: 9
  pose: {l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 0.949, l_shoulder_roll: 0.3, r_ankle_roll: -0.12, r_hip_roll: 0.12}
- beat: 10
  pose: {l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: -0.38, l_shoulder_roll: 0.3, r_ankle_roll: 0.12, r_hip_roll: -0.12}
- beat: 11
  pose: {l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: -0.38, l_shoulder_roll: 0.3, r_ankle_roll: 0.12, r_hip_roll: -0.12}
- beat: 12
  pose: {l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 0.949, l_shoulder_roll: 0.3, r_ankle_roll: -0.12, r_hip_roll: 0.12}
- beat: 13
  pose: {l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 0.949, l_shoulder_roll: 0.3, r_ankle_roll: -0.12, r_hip_roll: 0.12}
- beat: 14
  pose: {l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: -0.38, l_shoulder_roll: 0.3, r_ankle_roll: 0.12, r_hip_roll: -0.12}
- beat: 15
  pose: {l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: -0.38, l_shoulder_roll: 0.3, r_ankle_roll: 0.12, r_hip_roll: -0.12}
- beat: 16
  pose: {l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 0.949, l_shoulder_roll: 0.3, r_ankle_roll: -0.12, r_hip_roll: 0.12}
