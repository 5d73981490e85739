# composed by motion_library.choreography; edit freely
name: hype_mix
beats: 16
tempo_bpm: 156
description: arms raise_roof then punch_up, legs bounce, head nod
tags: [mix, bounce]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_tilt: -0.288, l_ankle_pitch: 0.51, l_elbow: 0.989, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.206, l_shoulder_roll: 0.373, r_ankle_pitch: 0.51, r_elbow: 1.034, r_hip_pitch: 0.51,
    r_knee: 1.02, r_shoulder_pitch: 2.154, r_shoulder_roll: -0.376}
- beat: 0.5
  pose: {head_tilt: -0.288, l_ankle_pitch: 0.37, l_elbow: 0.989, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.206, l_shoulder_roll: 0.373, r_ankle_pitch: 0.37, r_elbow: 1.034, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 2.154, r_shoulder_roll: -0.376}
- beat: 1
  pose: {head_tilt: 0.087, l_ankle_pitch: 0.51, l_elbow: 0.793, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.242, l_shoulder_roll: 0.355, r_ankle_pitch: 0.51, r_elbow: 0.838, r_hip_pitch: 0.51,
    r_knee: 1.02, r_shoulder_pitch: 2.19, r_shoulder_roll: -0.358}
- beat: 1.5
  pose: {head_tilt: 0.087, l_ankle_pitch: 0.37, l_elbow: 0.793, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.242, l_shoulder_roll: 0.355, r_ankle_pitch: 0.37, r_elbow: 0.838, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 2.19, r_shoulder_roll: -0.358}
- beat: 2
  pose: {head_tilt: -0.288, l_ankle_pitch: 0.51, l_elbow: 0.989, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.206, l_shoulder_roll: 0.373, r_ankle_pitch: 0.51, r_elbow: 1.034, r_hip_pitch: 0.51,
    r_knee: 1.02, r_shoulder_pitch: 2.154, r_shoulder_roll: -0.376}
- beat: 2.5
  pose: {head_tilt: -0.288, l_ankle_pitch: 0.37, l_elbow: 0.989, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.206, l_shoulder_roll: 0.373, r_ankle_pitch: 0.37, r_elbow: 1.034, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 2.154, r_shoulder_roll: -0.376}
- beat: 3
  pose: {head_tilt: 0.087, l_ankle_pitch: 0.51, l_elbow: 0.793, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.242, l_shoulder_roll: 0.355, r_ankle_pitch: 0.51, r_elbow: 0.838, r_hip_pitch: 0.51,
    r_knee: 1.02, r_shoulder_pitch: 2.19, r_shoulder_roll: -0.358}
- beat: 3.5
  pose: {head_tilt: 0.087, l_ankle_pitch: 0.37, l_elbow: 0.793, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.242, l_shoulder_roll: 0.355, r_ankle_pitch: 0.37, r_elbow: 0.838, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 2.19, r_shoulder_roll: -0.358}
- beat: 4
  pose: {head_tilt: -0.288, l_ankle_pitch: 0.51, l_elbow: 0.989, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.206, l_shoulder_roll: 0.373, r_ankle_pitch: 0.51, r_elbow: 1.034, r_hip_pitch: 0.51,
    r_knee: 1.02, r_shoulder_pitch: 2.154, r_shoulder_roll: -0.376}
- beat: 4.5
  pose: {head_tilt: -0.288, l_ankle_pitch: 0.37, l_elbow: 0.989, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.206, l_shoulder_roll: 0.373, r_ankle_pitch: 0.37, r_elbow: 1.034, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 2.154, r_shoulder_roll: -0.376}
- beat: 5
  pose: {head_tilt: 0.087, l_ankle_pitch: 0.51, l_elbow: 0.793, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.242, l_shoulder_roll: 0.355, r_ankle_pitch: 0.51, r_elbow: 0.838, r_hip_pitch: 0.51,
    r_knee: 1.02, r_shoulder_pitch: 2.19, r_shoulder_roll: -0.358}
- beat: 5.5
  pose: {head_tilt: 0.087, l_ankle_pitch: 0.37, l_elbow: 0.793, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.242, l_shoulder_roll: 0.355, r_ankle_pitch: 0.37, r_elbow: 0.838, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 2.19, r_shoulder_roll: -0.358}
- beat: 6
  pose: {head_tilt: -0.288, l_ankle_pitch: 0.51, l_elbow: 0.989, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.206, l_shoulder_roll: 0.373, r_ankle_pitch: 0.51, r_elbow: 1.034, r_hip_pitch: 0.51,
    r_knee: 1.02, r_shoulder_pitch: 2.154, r_shoulder_roll: -0.376}
- beat: 6.5
  pose: {head_tilt: -0.288, l_ankle_pitch: 0.37, l_elbow: 0.989, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.206, l_shoulder_roll: 0.373, r_ankle_pitch: 0.37, r_elbow: 1.034, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 2.154, r_shoulder_roll: -0.376}
- beat: 7
  pose: {head_tilt: 0.087, l_ankle_pitch: 0.51, l_elbow: 0.793, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.242, l_shoulder_roll: 0.355, r_ankle_pitch: 0.51, r_elbow: 0.838, r_hip_pitch: 0.51,
    r_knee: 1.02, r_shoulder_pitch: 2.19, r_shoulder_roll: -0.358}
- beat: 7.5
  pose: {head_tilt: 0.087, l_ankle_pitch: 0.37, l_elbow: 0.793, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.242, l_shoulder_roll: 0.355, r_ankle_pitch: 0.37, r_elbow: 0.838, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 2.19, r_shoulder_roll: -0.358}
- beat: 8
  pose: {head_tilt: -0.288, l_ankle_pitch: 0.51, l_elbow: 0.757, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.242, l_shoulder_roll: 0.32, r_ankle_pitch: 0.51, r_elbow: 1.123, r_hip_pitch: 0.51,
    r_knee: 1.02, r_shoulder_pitch: 1.815, r_shoulder_roll: -0.34}
- beat: 8.5
  pose: {head_tilt: -0.288, l_ankle_pitch: 0.37, l_elbow: 0.757, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.242, l_shoulder_roll: 0.32, r_ankle_pitch: 0.37, r_elbow: 1.123, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 1.815, r_shoulder_roll: -0.34}
- beat: 9
  pose: {head_tilt: 0.087, l_ankle_pitch: 0.51, l_elbow: 1.078, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.867, l_shoulder_roll: 0.337, r_ankle_pitch: 0.51, r_elbow: 0.802, r_hip_pitch: 0.51,
    r_knee: 1.02, r_shoulder_pitch: 2.19, r_shoulder_roll: -0.322}
- beat: 9.5
  pose: {head_tilt: 0.087, l_ankle_pitch: 0.37, l_elbow: 1.078, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.867, l_shoulder_roll: 0.337, r_ankle_pitch: 0.37, r_elbow: 0.802, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 2.19, r_shoulder_roll: -0.322}
- beat: 10
  pose: {head_tilt: -0.288, l_ankle_pitch: 0.51, l_elbow: 0.757, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.242, l_shoulder_roll: 0.32, r_ankle_pitch: 0.51, r_elbow: 1.123, r_hip_pitch: 0.51,
    r_knee: 1.02, r_shoulder_pitch: 1.815, r_shoulder_roll: -0.34}
- beat: 10.5
  pose: {head_tilt: -0.288, l_ankle_pitch: 0.37, l_elbow: 0.757, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.242, l_shoulder_roll: 0.32, r_ankle_pitch: 0.37, r_elbow: 1.123, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 1.815, r_shoulder_roll: -0.34}
- beat: 11
  pose: {head_tilt: 0.087, l_ankle_pitch: 0.51, l_elbow: 1.078, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.867, l_shoulder_roll: 0.337, r_ankle_pitch: 0.51, r_elbow: 0.802, r_hip_pitch: 0.51,
    r_knee: 1.02, r_shoulder_pitch: 2.19, r_shoulder_roll: -0.322}
- beat: 11.5
  pose: {head_tilt: 0.087, l_ankle_pitch: 0.37, l_elbow: 1.078, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.867, l_shoulder_roll: 0.337, r_ankle_pitch: 0.37, r_elbow: 0.802, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 2.19, r_shoulder_roll: -0.322}
- beat: 12
  pose: {head_tilt: -0.288, l_ankle_pitch: 0.51, l_elbow: 0.757, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.242, l_shoulder_roll: 0.32, r_ankle_pitch: 0.51, r_elbow: 1.123, r_hip_pitch: 0.51,
    r_knee: 1.02, r_shoulder_pitch: 1.815, r_shoulder_roll: -0.34}
- beat: 12.5
  pose: {head_tilt: -0.288, l_ankle_pitch: 0.37, l_elbow: 0.757, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.242, l_shoulder_roll: 0.32, r_ankle_pitch: 0.37, r_elbow: 1.123, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 1.815, r_shoulder_roll: -0.34}
- beat: 13
  pose: {head_tilt: 0.087, l_ankle_pitch: 0.51, l_elbow: 1.078, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.867, l_shoulder_roll: 0.337, r_ankle_pitch: 0.51, r_elbow: 0.802, r_hip_pitch: 0.51,
    r_knee: 1.02, r_shoulder_pitch: 2.19, r_shoulder_roll: -0.322}
- beat: 13.5
  pose: {head_tilt: 0.087, l_ankle_pitch: 0.37, l_elbow: 1.078, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.867, l_shoulder_roll: 0.337, r_ankle_pitch: 0.37, r_elbow: 0.802, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 2.19, r_shoulder_roll: -0.322}
- beat: 14
  pose: {head_tilt: -0.288, l_ankle_pitch: 0.51, l_elbow: 0.757, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.242, l_shoulder_roll: 0.32, r_ankle_pitch: 0.51, r_elbow: 1.123, r_hip_pitch: 0.51,
    r_knee: 1.02, r_shoulder_pitch: 1.815, r_shoulder_roll: -0.34}
- beat: 14.5
  pose: {head_tilt: -0.288, l_ankle_pitch: 0.37, l_elbow: 0.757, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.242, l_shoulder_roll: 0.32, r_ankle_pitch: 0.37, r_elbow: 1.123, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 1.815, r_shoulder_roll: -0.34}
- beat: 15
  pose: {head_tilt: 0.087, l_ankle_pitch: 0.51, l_elbow: 1.078, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 1.867, l_shoulder_roll: 0.337, r_ankle_pitch: 0.51, r_elbow: 0.802, r_hip_pitch: 0.51,
    r_knee: 1.02, r_shoulder_pitch: 2.19, r_shoulder_roll: -0.322}
- beat: 15.5
  pose: {head_tilt: 0.087, l_ankle_pitch: 0.37, l_elbow: 1.078, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.867, l_shoulder_roll: 0.337, r_ankle_pitch: 0.37, r_elbow: 0.802, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 2.19, r_shoulder_roll: -0.322}
- beat: 16
  pose: {head_tilt: -0.288, l_ankle_pitch: 0.51, l_elbow: 0.757, l_hip_pitch: 0.51, l_knee: 1.02, l_shoulder_pitch: 2.242, l_shoulder_roll: 0.32, r_ankle_pitch: 0.51, r_elbow: 1.123, r_hip_pitch: 0.51,
    r_knee: 1.02, r_shoulder_pitch: 1.815, r_shoulder_roll: -0.34}
