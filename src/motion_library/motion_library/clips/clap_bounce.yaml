# composed by motion_library.choreography; edit freely
name: clap_bounce
beats: 16
tempo_bpm: 124
description: arms clap then clap_high, legs bounce_slow, head nod
tags: [arms, clap, bounce]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.392, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.183, l_shoulder_roll: 0.503, r_ankle_pitch: 0.55, r_elbow: 0.392, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 1.183, r_shoulder_roll: -0.503}
- beat: 1
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 0.392, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.183, l_shoulder_roll: -0.071, r_ankle_pitch: 0.37, r_elbow: 0.392, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.183, r_shoulder_roll: 0.071}
- beat: 2
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.392, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.183, l_shoulder_roll: 0.503, r_ankle_pitch: 0.55, r_elbow: 0.392, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 1.183, r_shoulder_roll: -0.503}
- beat: 3
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 0.392, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.183, l_shoulder_roll: -0.071, r_ankle_pitch: 0.37, r_elbow: 0.392, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.183, r_shoulder_roll: 0.071}
- beat: 4
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.392, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.183, l_shoulder_roll: 0.503, r_ankle_pitch: 0.55, r_elbow: 0.392, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 1.183, r_shoulder_roll: -0.503}
- beat: 5
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 0.392, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.183, l_shoulder_roll: -0.071, r_ankle_pitch: 0.37, r_elbow: 0.392, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.183, r_shoulder_roll: 0.071}
- beat: 6
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.392, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.183, l_shoulder_roll: 0.503, r_ankle_pitch: 0.55, r_elbow: 0.392, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 1.183, r_shoulder_roll: -0.503}
- beat: 7
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 0.392, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.183, l_shoulder_roll: -0.071, r_ankle_pitch: 0.37, r_elbow: 0.392, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.183, r_shoulder_roll: 0.071}
- beat: 8
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.307, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.126, l_shoulder_roll: 0.461, r_ankle_pitch: 0.55, r_elbow: 0.307, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.126, r_shoulder_roll: -0.461}
- beat: 9
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 0.307, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.126, l_shoulder_roll: -0.054, r_ankle_pitch: 0.37, r_elbow: 0.307, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.126, r_shoulder_roll: 0.054}
- beat: 10
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.307, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.126, l_shoulder_roll: 0.461, r_ankle_pitch: 0.55, r_elbow: 0.307, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.126, r_shoulder_roll: -0.461}
- beat: 11
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 0.307, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.126, l_shoulder_roll: -0.054, r_ankle_pitch: 0.37, r_elbow: 0.307, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.126, r_shoulder_roll: 0.054}
- beat: 12
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.307, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.126, l_shoulder_roll: 0.461, r_ankle_pitch: 0.55, r_elbow: 0.307, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.126, r_shoulder_roll: -0.461}
- beat: 13
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 0.307, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.126, l_shoulder_roll: -0.054, r_ankle_pitch: 0.37, r_elbow: 0.307, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.126, r_shoulder_roll: 0.054}
- beat: 14
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.307, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.126, l_shoulder_roll: 0.461, r_ankle_pitch: 0.55, r_elbow: 0.307, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.126, r_shoulder_roll: -0.461}
- beat: 15
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 0.307, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.126, l_shoulder_roll: -0.054, r_ankle_pitch: 0.37, r_elbow: 0.307, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.126, r_shoulder_roll: 0.054}
- beat: 16
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.307, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.126, l_shoulder_roll: 0.461, r_ankle_pitch: 0.55, r_elbow: 0.307, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.126, r_shoulder_roll: -0.461}
