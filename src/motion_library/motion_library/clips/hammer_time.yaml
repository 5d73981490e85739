# composed by motion_library.choreography; edit freely
name: hammer_time
beats: 16
tempo_bpm: 136
description: arms hammer then hammer, legs bounce, head nod
tags: [arms, hammer, bounce]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 1.68, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.4, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.68, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.4, r_shoulder_roll: -0.2}
- beat: 0.0625
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 1.68, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.4, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.68, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.4, r_shoulder_roll: -0.2}
- beat: 0.4375
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 1.357, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.106, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.357, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.106, r_shoulder_roll: -0.2}
- beat: 0.5625
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 1.357, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.106, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.357, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.106, r_shoulder_roll: -0.2}
- beat: 0.9375
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 1.034, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 0.812, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.034, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 0.812, r_shoulder_roll: -0.2}
- beat: 1.0625
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 1.034, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 0.812, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.034, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 0.812, r_shoulder_roll: -0.2}
- beat: 1.4375
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 1.357, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.106, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.357, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.106, r_shoulder_roll: -0.2}
- beat: 1.5625
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 1.357, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.106, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.357, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.106, r_shoulder_roll: -0.2}
- beat: 1.9375
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 1.68, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.4, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.68, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.4, r_shoulder_roll: -0.2}
- beat: 2.0625
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 1.68, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.4, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.68, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.4, r_shoulder_roll: -0.2}
- beat: 2.4375
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 1.357, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.106, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.357, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.106, r_shoulder_roll: -0.2}
- beat: 2.5625
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 1.357, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.106, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.357, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.106, r_shoulder_roll: -0.2}
- beat: 2.9375
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 1.034, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 0.812, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.034, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 0.812, r_shoulder_roll: -0.2}
- beat: 3.0625
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 1.034, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 0.812, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.034, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 0.812, r_shoulder_roll: -0.2}
- beat: 3.4375
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 1.357, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.106, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.357, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.106, r_shoulder_roll: -0.2}
- beat: 3.5625
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 1.357, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.106, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.357, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.106, r_shoulder_roll: -0.2}
- beat: 3.9375
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 1.68, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.4, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.68, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.4, r_shoulder_roll: -0.2}
- beat: 4.0625
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 1.68, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.4, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.68, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.4, r_shoulder_roll: -0.2}
- beat: 4.4375
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 1.357, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.106, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.357, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.106, r_shoulder_roll: -0.2}
- beat: 4.5625
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 1.357, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.106, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.357, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.106, r_shoulder_roll: -0.2}
- beat: 4.9375
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 1.034, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 0.812, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.034, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 0.812, r_shoulder_roll: -0.2}
- beat: 5.0625
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 1.034, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 0.812, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.034, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 0.812, r_shoulder_roll: -0.2}
- beat: 5.4375
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 1.357, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.106, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.357, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.106, r_shoulder_roll: -0.2}
- beat: 5.5625
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 1.357, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.106, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.357, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.106, r_shoulder_roll: -0.2}
- beat: 5.9375
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 1.68, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.4, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.68, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.4, r_shoulder_roll: -0.2}
- beat: 6.0625
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 1.68, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.4, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.68, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.4, r_shoulder_roll: -0.2}
- beat: 6.4375
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 1.357, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.106, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.357, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.106, r_shoulder_roll: -0.2}
- beat: 6.5625
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 1.357, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.106, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.357, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.106, r_shoulder_roll: -0.2}
- beat: 6.9375
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 1.034, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 0.812, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.034, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 0.812, r_shoulder_roll: -0.2}
- beat: 7.0625
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 1.034, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 0.812, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.034, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 0.812, r_shoulder_roll: -0.2}
- beat: 7.4375
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 1.357, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.106, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.357, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.106, r_shoulder_roll: -0.2}
- beat: 7.5625
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 1.357, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.106, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.357, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.106, r_shoulder_roll: -0.2}
- beat: 7.9375
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 1.68, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.4, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.68, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.4, r_shoulder_roll: -0.2}
- beat: 8.0625
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 1.68, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.4, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.68, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.4, r_shoulder_roll: -0.2}
- beat: 8.4375
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 1.357, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.106, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.357, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.106, r_shoulder_roll: -0.2}
- beat: 8.5625
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 1.357, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.106, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.357, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.106, r_shoulder_roll: -0.2}
- beat: 8.9375
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 1.034, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 0.812, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.034, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 0.812, r_shoulder_roll: -0.2}
- beat: 9.0625
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 1.034, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 0.812, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.034, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 0.812, r_shoulder_roll: -0.2}
- beat: 9.4375
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 1.357, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.106, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.357, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.106, r_shoulder_roll: -0.2}
- beat: 9.5625
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 1.357, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.106, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.357, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.106, r_shoulder_roll: -0.2}
- beat: 9.9375
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 1.68, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.4, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.68, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.4, r_shoulder_roll: -0.2}
- beat: 10.0625
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 1.68, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.4, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.68, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.4, r_shoulder_roll: -0.2}
- beat: 10.4375
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 1.357, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.106, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.357, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.106, r_shoulder_roll: -0.2}
- beat: 10.5625
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 1.357, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.106, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.357, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.106, r_shoulder_roll: -0.2}
- beat: 10.9375
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 1.034, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 0.812, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.034, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 0.812, r_shoulder_roll: -0.2}
- beat: 11.0625
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 1.034, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 0.812, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.034, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 0.812, r_shoulder_roll: -0.2}
- beat: 11.4375
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 1.357, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.106, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.357, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.106, r_shoulder_roll: -0.2}
- beat: 11.5625
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 1.357, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.106, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.357, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.106, r_shoulder_roll: -0.2}
- beat: 11.9375
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 1.68, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.4, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.68, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.4, r_shoulder_roll: -0.2}
- beat: 12.0625
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 1.68, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.4, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.68, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.4, r_shoulder_roll: -0.2}
- beat: 12.4375
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 1.357, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.106, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.357, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.106, r_shoulder_roll: -0.2}
- beat: 12.5625
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 1.357, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.106, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.357, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.106, r_shoulder_roll: -0.2}
- beat: 12.9375
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 1.034, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 0.812, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.034, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 0.812, r_shoulder_roll: -0.2}
- beat: 13.0625
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 1.034, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 0.812, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.034, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 0.812, r_shoulder_roll: -0.2}
- beat: 13.4375
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 1.357, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.106, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.357, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.106, r_shoulder_roll: -0.2}
- beat: 13.5625
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 1.357, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.106, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.357, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.106, r_shoulder_roll: -0.2}
- beat: 13.9375
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 1.68, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.4, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.68, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.4, r_shoulder_roll: -0.2}
- beat: 14.0625
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 1.68, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.4, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.68, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.4, r_shoulder_roll: -0.2}
- beat: 14.4375
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 1.357, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.106, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.357, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.106, r_shoulder_roll: -0.2}
- beat: 14.5625
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 1.357, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.106, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.357, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.106, r_shoulder_roll: -0.2}
- beat: 14.9375
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 1.034, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 0.812, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.034, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 0.812, r_shoulder_roll: -0.2}
- beat: 15.0625
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 1.034, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 0.812, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.034, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 0.812, r_shoulder_roll: -0.2}
- beat: 15.4375
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 1.357, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.106, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.357, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.106, r_shoulder_roll: -0.2}
- beat: 15.5625
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 1.357, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.106, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.357, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.106, r_shoulder_roll: -0.2}
- beat: 15.9375
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 1.68, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.4, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.68, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.4, r_shoulder_roll: -0.2}
- beat: 16
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 1.68, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.4, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.68, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.4, r_shoulder_roll: -0.2}
