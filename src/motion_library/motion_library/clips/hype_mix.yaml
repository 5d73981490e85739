# composed by motion_library.choreography; edit freely
name: hype_mix
beats: 16
tempo_bpm: 156
description: arms raise_roof then punch_up, legs bounce, head nod
tags: [mix, bounce]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 0.97, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.193, l_shoulder_roll: 0.367, r_ankle_pitch: 0.51, r_elbow: 1.017, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 2.138, r_shoulder_roll: -0.37}
- beat: 0.0625
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 0.97, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.193, l_shoulder_roll: 0.367, r_ankle_pitch: 0.51, r_elbow: 1.017, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 2.138, r_shoulder_roll: -0.37}
- beat: 0.4375
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.893, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.207, l_shoulder_roll: 0.36, r_ankle_pitch: 0.37, r_elbow: 0.94, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.152, r_shoulder_roll: -0.363}
- beat: 0.5625
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.893, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.207, l_shoulder_roll: 0.36, r_ankle_pitch: 0.37, r_elbow: 0.94, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.152, r_shoulder_roll: -0.363}
- beat: 0.9375
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 0.815, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.221, l_shoulder_roll: 0.353, r_ankle_pitch: 0.51, r_elbow: 0.862, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 2.166, r_shoulder_roll: -0.356}
- beat: 1.0625
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 0.815, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.221, l_shoulder_roll: 0.353, r_ankle_pitch: 0.51, r_elbow: 0.862, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 2.166, r_shoulder_roll: -0.356}
- beat: 1.4375
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.893, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.207, l_shoulder_roll: 0.36, r_ankle_pitch: 0.37, r_elbow: 0.94, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.152, r_shoulder_roll: -0.363}
- beat: 1.5625
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.893, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.207, l_shoulder_roll: 0.36, r_ankle_pitch: 0.37, r_elbow: 0.94, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.152, r_shoulder_roll: -0.363}
- beat: 1.9375
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 0.97, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.193, l_shoulder_roll: 0.367, r_ankle_pitch: 0.51, r_elbow: 1.017, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 2.138, r_shoulder_roll: -0.37}
- beat: 2.0625
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 0.97, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.193, l_shoulder_roll: 0.367, r_ankle_pitch: 0.51, r_elbow: 1.017, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 2.138, r_shoulder_roll: -0.37}
- beat: 2.4375
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.893, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.207, l_shoulder_roll: 0.36, r_ankle_pitch: 0.37, r_elbow: 0.94, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.152, r_shoulder_roll: -0.363}
- beat: 2.5625
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.893, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.207, l_shoulder_roll: 0.36, r_ankle_pitch: 0.37, r_elbow: 0.94, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.152, r_shoulder_roll: -0.363}
- beat: 2.9375
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 0.815, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.221, l_shoulder_roll: 0.353, r_ankle_pitch: 0.51, r_elbow: 0.862, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 2.166, r_shoulder_roll: -0.356}
- beat: 3.0625
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 0.815, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.221, l_shoulder_roll: 0.353, r_ankle_pitch: 0.51, r_elbow: 0.862, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 2.166, r_shoulder_roll: -0.356}
- beat: 3.4375
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.893, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.207, l_shoulder_roll: 0.36, r_ankle_pitch: 0.37, r_elbow: 0.94, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.152, r_shoulder_roll: -0.363}
- beat: 3.5625
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.893, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.207, l_shoulder_roll: 0.36, r_ankle_pitch: 0.37, r_elbow: 0.94, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.152, r_shoulder_roll: -0.363}
- beat: 3.9375
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 0.97, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.193, l_shoulder_roll: 0.367, r_ankle_pitch: 0.51, r_elbow: 1.017, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 2.138, r_shoulder_roll: -0.37}
- beat: 4.0625
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 0.97, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.193, l_shoulder_roll: 0.367, r_ankle_pitch: 0.51, r_elbow: 1.017, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 2.138, r_shoulder_roll: -0.37}
- beat: 4.4375
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.893, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.207, l_shoulder_roll: 0.36, r_ankle_pitch: 0.37, r_elbow: 0.94, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.152, r_shoulder_roll: -0.363}
- beat: 4.5625
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.893, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.207, l_shoulder_roll: 0.36, r_ankle_pitch: 0.37, r_elbow: 0.94, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.152, r_shoulder_roll: -0.363}
- beat: 4.9375
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 0.815, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.221, l_shoulder_roll: 0.353, r_ankle_pitch: 0.51, r_elbow: 0.862, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 2.166, r_shoulder_roll: -0.356}
- beat: 5.0625
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 0.815, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.221, l_shoulder_roll: 0.353, r_ankle_pitch: 0.51, r_elbow: 0.862, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 2.166, r_shoulder_roll: -0.356}
- beat: 5.4375
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.893, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.207, l_shoulder_roll: 0.36, r_ankle_pitch: 0.37, r_elbow: 0.94, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.152, r_shoulder_roll: -0.363}
- beat: 5.5625
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.893, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.207, l_shoulder_roll: 0.36, r_ankle_pitch: 0.37, r_elbow: 0.94, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.152, r_shoulder_roll: -0.363}
- beat: 5.9375
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 0.97, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.193, l_shoulder_roll: 0.367, r_ankle_pitch: 0.51, r_elbow: 1.017, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 2.138, r_shoulder_roll: -0.37}
- beat: 6.0625
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 0.97, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.193, l_shoulder_roll: 0.367, r_ankle_pitch: 0.51, r_elbow: 1.017, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 2.138, r_shoulder_roll: -0.37}
- beat: 6.4375
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.893, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.207, l_shoulder_roll: 0.36, r_ankle_pitch: 0.37, r_elbow: 0.94, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.152, r_shoulder_roll: -0.363}
- beat: 6.5625
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.893, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.207, l_shoulder_roll: 0.36, r_ankle_pitch: 0.37, r_elbow: 0.94, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.152, r_shoulder_roll: -0.363}
- beat: 6.9375
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 0.815, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.221, l_shoulder_roll: 0.353, r_ankle_pitch: 0.51, r_elbow: 0.862, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 2.166, r_shoulder_roll: -0.356}
- beat: 7.0625
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 0.815, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.221, l_shoulder_roll: 0.353, r_ankle_pitch: 0.51, r_elbow: 0.862, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 2.166, r_shoulder_roll: -0.356}
- beat: 7.4375
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.893, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.207, l_shoulder_roll: 0.36, r_ankle_pitch: 0.37, r_elbow: 0.94, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.152, r_shoulder_roll: -0.363}
- beat: 7.5625
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.893, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.207, l_shoulder_roll: 0.36, r_ankle_pitch: 0.37, r_elbow: 0.94, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.152, r_shoulder_roll: -0.363}
- beat: 7.9375
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 0.787, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.221, l_shoulder_roll: 0.325, r_ankle_pitch: 0.51, r_elbow: 1.088, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.87, r_shoulder_roll: -0.342}
- beat: 8.0625
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 0.787, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.221, l_shoulder_roll: 0.325, r_ankle_pitch: 0.51, r_elbow: 1.088, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.87, r_shoulder_roll: -0.342}
- beat: 8.4375
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.914, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.073, l_shoulder_roll: 0.332, r_ankle_pitch: 0.37, r_elbow: 0.961, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.018, r_shoulder_roll: -0.335}
- beat: 8.5625
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.914, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.073, l_shoulder_roll: 0.332, r_ankle_pitch: 0.37, r_elbow: 0.961, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.018, r_shoulder_roll: -0.335}
- beat: 8.9375
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 1.041, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.925, l_shoulder_roll: 0.339, r_ankle_pitch: 0.51, r_elbow: 0.834, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 2.166, r_shoulder_roll: -0.328}
- beat: 9.0625
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 1.041, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.925, l_shoulder_roll: 0.339, r_ankle_pitch: 0.51, r_elbow: 0.834, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 2.166, r_shoulder_roll: -0.328}
- beat: 9.4375
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.914, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.073, l_shoulder_roll: 0.332, r_ankle_pitch: 0.37, r_elbow: 0.961, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.018, r_shoulder_roll: -0.335}
- beat: 9.5625
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.914, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.073, l_shoulder_roll: 0.332, r_ankle_pitch: 0.37, r_elbow: 0.961, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.018, r_shoulder_roll: -0.335}
- beat: 9.9375
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 0.787, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.221, l_shoulder_roll: 0.325, r_ankle_pitch: 0.51, r_elbow: 1.088, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.87, r_shoulder_roll: -0.342}
- beat: 10.0625
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 0.787, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.221, l_shoulder_roll: 0.325, r_ankle_pitch: 0.51, r_elbow: 1.088, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.87, r_shoulder_roll: -0.342}
- beat: 10.4375
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.914, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.073, l_shoulder_roll: 0.332, r_ankle_pitch: 0.37, r_elbow: 0.961, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.018, r_shoulder_roll: -0.335}
- beat: 10.5625
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.914, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.073, l_shoulder_roll: 0.332, r_ankle_pitch: 0.37, r_elbow: 0.961, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.018, r_shoulder_roll: -0.335}
- beat: 10.9375
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 1.041, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.925, l_shoulder_roll: 0.339, r_ankle_pitch: 0.51, r_elbow: 0.834, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 2.166, r_shoulder_roll: -0.328}
- beat: 11.0625
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 1.041, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.925, l_shoulder_roll: 0.339, r_ankle_pitch: 0.51, r_elbow: 0.834, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 2.166, r_shoulder_roll: -0.328}
- beat: 11.4375
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.914, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.073, l_shoulder_roll: 0.332, r_ankle_pitch: 0.37, r_elbow: 0.961, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.018, r_shoulder_roll: -0.335}
- beat: 11.5625
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.914, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.073, l_shoulder_roll: 0.332, r_ankle_pitch: 0.37, r_elbow: 0.961, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.018, r_shoulder_roll: -0.335}
- beat: 11.9375
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 0.787, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.221, l_shoulder_roll: 0.325, r_ankle_pitch: 0.51, r_elbow: 1.088, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.87, r_shoulder_roll: -0.342}
- beat: 12.0625
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 0.787, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.221, l_shoulder_roll: 0.325, r_ankle_pitch: 0.51, r_elbow: 1.088, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.87, r_shoulder_roll: -0.342}
- beat: 12.4375
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.914, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.073, l_shoulder_roll: 0.332, r_ankle_pitch: 0.37, r_elbow: 0.961, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.018, r_shoulder_roll: -0.335}
- beat: 12.5625
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.914, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.073, l_shoulder_roll: 0.332, r_ankle_pitch: 0.37, r_elbow: 0.961, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.018, r_shoulder_roll: -0.335}
- beat: 12.9375
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 1.041, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.925, l_shoulder_roll: 0.339, r_ankle_pitch: 0.51, r_elbow: 0.834, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 2.166, r_shoulder_roll: -0.328}
- beat: 13.0625
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 1.041, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.925, l_shoulder_roll: 0.339, r_ankle_pitch: 0.51, r_elbow: 0.834, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 2.166, r_shoulder_roll: -0.328}
- beat: 13.4375
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.914, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.073, l_shoulder_roll: 0.332, r_ankle_pitch: 0.37, r_elbow: 0.961, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.018, r_shoulder_roll: -0.335}
- beat: 13.5625
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.914, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.073, l_shoulder_roll: 0.332, r_ankle_pitch: 0.37, r_elbow: 0.961, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.018, r_shoulder_roll: -0.335}
- beat: 13.9375
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 0.787, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.221, l_shoulder_roll: 0.325, r_ankle_pitch: 0.51, r_elbow: 1.088, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.87, r_shoulder_roll: -0.342}
- beat: 14.0625
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 0.787, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.221, l_shoulder_roll: 0.325, r_ankle_pitch: 0.51, r_elbow: 1.088, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.87, r_shoulder_roll: -0.342}
- beat: 14.4375
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.914, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.073, l_shoulder_roll: 0.332, r_ankle_pitch: 0.37, r_elbow: 0.961, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.018, r_shoulder_roll: -0.335}
- beat: 14.5625
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.914, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.073, l_shoulder_roll: 0.332, r_ankle_pitch: 0.37, r_elbow: 0.961, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.018, r_shoulder_roll: -0.335}
- beat: 14.9375
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 1.041, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.925, l_shoulder_roll: 0.339, r_ankle_pitch: 0.51, r_elbow: 0.834, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 2.166, r_shoulder_roll: -0.328}
- beat: 15.0625
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 1.041, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.925, l_shoulder_roll: 0.339, r_ankle_pitch: 0.51, r_elbow: 0.834, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 2.166, r_shoulder_roll: -0.328}
- beat: 15.4375
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.914, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.073, l_shoulder_roll: 0.332, r_ankle_pitch: 0.37, r_elbow: 0.961, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.018, r_shoulder_roll: -0.335}
- beat: 15.5625
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.914, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.073, l_shoulder_roll: 0.332, r_ankle_pitch: 0.37, r_elbow: 0.961, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.018, r_shoulder_roll: -0.335}
- beat: 15.9375
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 0.787, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.221, l_shoulder_roll: 0.325, r_ankle_pitch: 0.51, r_elbow: 1.088, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.87, r_shoulder_roll: -0.342}
- beat: 16
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 0.787, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.221, l_shoulder_roll: 0.325, r_ankle_pitch: 0.51, r_elbow: 1.088, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.87, r_shoulder_roll: -0.342}
