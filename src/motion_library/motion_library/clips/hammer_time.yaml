# composed by motion_library.choreography; edit freely
name: hammer_time
beats: 16
tempo_bpm: 136
description: arms hammer then hammer, legs bounce, head nod
tags: [arms, hammer, bounce]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 1.575, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.305, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.575, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.305, r_shoulder_roll: -0.2}
- beat: 0.5
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.37, l_elbow: 1.575, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.305, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.575, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.305, r_shoulder_roll: -0.2}
- beat: 1
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 1.145, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 0.914, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.145, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 0.914, r_shoulder_roll: -0.2}
- beat: 1.5
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.145, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 0.914, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.145, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 0.914, r_shoulder_roll: -0.2}
- beat: 2
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 1.575, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.305, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.575, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.305, r_shoulder_roll: -0.2}
- beat: 2.5
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.37, l_elbow: 1.575, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.305, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.575, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.305, r_shoulder_roll: -0.2}
- beat: 3
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 1.145, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 0.914, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.145, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 0.914, r_shoulder_roll: -0.2}
- beat: 3.5
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.145, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 0.914, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.145, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 0.914, r_shoulder_roll: -0.2}
- beat: 4
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 1.575, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.305, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.575, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.305, r_shoulder_roll: -0.2}
- beat: 4.5
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.37, l_elbow: 1.575, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.305, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.575, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.305, r_shoulder_roll: -0.2}
- beat: 5
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 1.145, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 0.914, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.145, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 0.914, r_shoulder_roll: -0.2}
- beat: 5.5
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.145, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 0.914, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.145, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 0.914, r_shoulder_roll: -0.2}
- beat: 6
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 1.575, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.305, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.575, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.305, r_shoulder_roll: -0.2}
- beat: 6.5
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.37, l_elbow: 1.575, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.305, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.575, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.305, r_shoulder_roll: -0.2}
- beat: 7
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 1.145, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 0.914, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.145, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 0.914, r_shoulder_roll: -0.2}
- beat: 7.5
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.145, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 0.914, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.145, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 0.914, r_shoulder_roll: -0.2}
- beat: 8
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 1.575, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.305, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.575, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.305, r_shoulder_roll: -0.2}
- beat: 8.5
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.37, l_elbow: 1.575, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.305, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.575, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.305, r_shoulder_roll: -0.2}
- beat: 9
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 1.145, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 0.914, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.145, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 0.914, r_shoulder_roll: -0.2}
- beat: 9.5
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.145, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 0.914, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.145, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 0.914, r_shoulder_roll: -0.2}
- beat: 10
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 1.575, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.305, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.575, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.305, r_shoulder_roll: -0.2}
- beat: 10.5
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.37, l_elbow: 1.575, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.305, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.575, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.305, r_shoulder_roll: -0.2}
- beat: 11
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 1.145, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 0.914, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.145, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 0.914, r_shoulder_roll: -0.2}
- beat: 11.5
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.145, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 0.914, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.145, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 0.914, r_shoulder_roll: -0.2}
- beat: 12
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 1.575, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.305, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.575, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.305, r_shoulder_roll: -0.2}
- beat: 12.5
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.37, l_elbow: 1.575, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.305, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.575, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.305, r_shoulder_roll: -0.2}
- beat: 13
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 1.145, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 0.914, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.145, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 0.914, r_shoulder_roll: -0.2}
- beat: 13.5
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.145, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 0.914, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.145, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 0.914, r_shoulder_roll: -0.2}
- beat: 14
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 1.575, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.305, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.575, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.305, r_shoulder_roll: -0.2}
- beat: 14.5
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.37, l_elbow: 1.575, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.305, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.575, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.305, r_shoulder_roll: -0.2}
- beat: 15
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.51, l_elbow: 1.145, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 0.914, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.145, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 0.914, r_shoulder_roll: -0.2}
- beat: 15.5
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.145, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 0.914, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.145, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 0.914, r_shoulder_roll: -0.2}
- beat: 16
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.51, l_elbow: 1.575, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.305, l_shoulder_roll: 0.2, r_ankle_pitch: 0.51, r_elbow: 1.575, r_hip_pitch: 0.51, r_knee: 1.02,
    r_shoulder_pitch: 1.305, r_shoulder_roll: -0.2}
