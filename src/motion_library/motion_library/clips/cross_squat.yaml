# composed by motion_library.choreography; edit freely
name: cross_squat
beats: 16
tempo_bpm: 80
description: arms cross_open then star, legs squat, head still
tags: [arms, cross, squat]
mirrorable: false
keyframes:
- beat: 0
  pose: {l_ankle_pitch: 0.7, l_elbow: 1.328, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 0.702, l_shoulder_roll: 0.333, r_ankle_pitch: 0.7, r_elbow: 1.328, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_pitch: 0.702,
    r_shoulder_roll: -0.333}
- beat: 0.125
  pose: {l_ankle_pitch: 0.7, l_elbow: 1.328, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 0.702, l_shoulder_roll: 0.333, r_ankle_pitch: 0.7, r_elbow: 1.328, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_pitch: 0.702,
    r_shoulder_roll: -0.333}
- beat: 0.875
  pose: {l_ankle_pitch: 0.612, l_elbow: 0.919, l_hip_pitch: 0.612, l_knee: 1.225, l_shoulder_pitch: 0.702, l_shoulder_roll: 0.727, r_ankle_pitch: 0.612, r_elbow: 0.919, r_hip_pitch: 0.612, r_knee: 1.225,
    r_shoulder_pitch: 0.702, r_shoulder_roll: -0.727}
- beat: 1.125
  pose: {l_ankle_pitch: 0.612, l_elbow: 0.919, l_hip_pitch: 0.612, l_knee: 1.225, l_shoulder_pitch: 0.702, l_shoulder_roll: 0.727, r_ankle_pitch: 0.612, r_elbow: 0.919, r_hip_pitch: 0.612, r_knee: 1.225,
    r_shoulder_pitch: 0.702, r_shoulder_roll: -0.727}
- beat: 1.875
  pose: {l_ankle_pitch: 0.525, l_elbow: 0.51, l_hip_pitch: 0.525, l_knee: 1.05, l_shoulder_pitch: 0.702, l_shoulder_roll: 1.122, r_ankle_pitch: 0.525, r_elbow: 0.51, r_hip_pitch: 0.525, r_knee: 1.05, r_shoulder_pitch: 0.702,
    r_shoulder_roll: -1.122}
- beat: 2.125
  pose: {l_ankle_pitch: 0.525, l_elbow: 0.51, l_hip_pitch: 0.525, l_knee: 1.05, l_shoulder_pitch: 0.702, l_shoulder_roll: 1.122, r_ankle_pitch: 0.525, r_elbow: 0.51, r_hip_pitch: 0.525, r_knee: 1.05, r_shoulder_pitch: 0.702,
    r_shoulder_roll: -1.122}
- beat: 2.875
  pose: {l_ankle_pitch: 0.437, l_elbow: 0.919, l_hip_pitch: 0.437, l_knee: 0.875, l_shoulder_pitch: 0.702, l_shoulder_roll: 0.727, r_ankle_pitch: 0.437, r_elbow: 0.919, r_hip_pitch: 0.437, r_knee: 0.875,
    r_shoulder_pitch: 0.702, r_shoulder_roll: -0.727}
- beat: 3.125
  pose: {l_ankle_pitch: 0.437, l_elbow: 0.919, l_hip_pitch: 0.437, l_knee: 0.875, l_shoulder_pitch: 0.702, l_shoulder_roll: 0.727, r_ankle_pitch: 0.437, r_elbow: 0.919, r_hip_pitch: 0.437, r_knee: 0.875,
    r_shoulder_pitch: 0.702, r_shoulder_roll: -0.727}
- beat: 3.875
  pose: {l_elbow: 1.328, l_shoulder_pitch: 0.702, l_shoulder_roll: 0.333, r_elbow: 1.328, r_shoulder_pitch: 0.702, r_shoulder_roll: -0.333}
- beat: 4.125
  pose: {l_elbow: 1.328, l_shoulder_pitch: 0.702, l_shoulder_roll: 0.333, r_elbow: 1.328, r_shoulder_pitch: 0.702, r_shoulder_roll: -0.333}
- beat: 4.875
  pose: {l_ankle_pitch: 0.437, l_elbow: 0.919, l_hip_pitch: 0.437, l_knee: 0.875, l_shoulder_pitch: 0.702, l_shoulder_roll: 0.727, r_ankle_pitch: 0.437, r_elbow: 0.919, r_hip_pitch: 0.437, r_knee: 0.875,
    r_shoulder_pitch: 0.702, r_shoulder_roll: -0.727}
- beat: 5.125
  pose: {l_ankle_pitch: 0.437, l_elbow: 0.919, l_hip_pitch: 0.437, l_knee: 0.875, l_shoulder_pitch: 0.702, l_shoulder_roll: 0.727, r_ankle_pitch: 0.437, r_elbow: 0.919, r_hip_pitch: 0.437, r_knee: 0.875,
    r_shoulder_pitch: 0.702, r_shoulder_roll: -0.727}
- beat: 5.875
  pose: {l_ankle_pitch: 0.525, l_elbow: 0.51, l_hip_pitch: 0.525, l_knee: 1.05, l_shoulder_pitch: 0.702, l_shoulder_roll: 1.122, r_ankle_pitch: 0.525, r_elbow: 0.51, r_hip_pitch: 0.525, r_knee: 1.05, r_shoulder_pitch: 0.702,
    r_shoulder_roll: -1.122}
- beat: 6.125
  pose: {l_ankle_pitch: 0.525, l_elbow: 0.51, l_hip_pitch: 0.525, l_knee: 1.05, l_shoulder_pitch: 0.702, l_shoulder_roll: 1.122, r_ankle_pitch: 0.525, r_elbow: 0.51, r_hip_pitch: 0.525, r_knee: 1.05, r_shoulder_pitch: 0.702,
    r_shoulder_roll: -1.122}
- beat: 6.875
  pose: {l_ankle_pitch: 0.612, l_elbow: 0.919, l_hip_pitch: 0.612, l_knee: 1.225, l_shoulder_pitch: 0.702, l_shoulder_roll: 0.727, r_ankle_pitch: 0.612, r_elbow: 0.919, r_hip_pitch: 0.612, r_knee: 1.225,
    r_shoulder_pitch: 0.702, r_shoulder_roll: -0.727}
- beat: 7.125
  pose: {l_ankle_pitch: 0.612, l_elbow: 0.919, l_hip_pitch: 0.612, l_knee: 1.225, l_shoulder_pitch: 0.702, l_shoulder_roll: 0.727, r_ankle_pitch: 0.612, r_elbow: 0.919, r_hip_pitch: 0.612, r_knee: 1.225,
    r_shoulder_pitch: 0.702, r_shoulder_roll: -0.727}
- beat: 7.875
  pose: {l_ankle_pitch: 0.7, l_elbow: 0.335, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 0.176, l_shoulder_roll: 1.823, r_ankle_pitch: 0.7, r_elbow: 0.335, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_pitch: 0.176,
    r_shoulder_roll: -1.823}
- beat: 8.125
  pose: {l_ankle_pitch: 0.7, l_elbow: 0.335, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 0.176, l_shoulder_roll: 1.823, r_ankle_pitch: 0.7, r_elbow: 0.335, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_pitch: 0.176,
    r_shoulder_roll: -1.823}
- beat: 8.875
  pose: {l_ankle_pitch: 0.612, l_elbow: 0.393, l_hip_pitch: 0.612, l_knee: 1.225, l_shoulder_pitch: 0.176, l_shoulder_roll: 1.509, r_ankle_pitch: 0.612, r_elbow: 0.393, r_hip_pitch: 0.612, r_knee: 1.225,
    r_shoulder_pitch: 0.176, r_shoulder_roll: -1.509}
- beat: 9.125
  pose: {l_ankle_pitch: 0.612, l_elbow: 0.393, l_hip_pitch: 0.612, l_knee: 1.225, l_shoulder_pitch: 0.176, l_shoulder_roll: 1.509, r_ankle_pitch: 0.612, r_elbow: 0.393, r_hip_pitch: 0.612, r_knee: 1.225,
    r_shoulder_pitch: 0.176, r_shoulder_roll: -1.509}
- beat: 9.875
  pose: {l_ankle_pitch: 0.525, l_elbow: 0.452, l_hip_pitch: 0.525, l_knee: 1.05, l_shoulder_pitch: 0.176, l_shoulder_roll: 1.195, r_ankle_pitch: 0.525, r_elbow: 0.452, r_hip_pitch: 0.525, r_knee: 1.05,
    r_shoulder_pitch: 0.176, r_shoulder_roll: -1.195}
- beat: 10.125
  pose: {l_ankle_pitch: 0.525, l_elbow: 0.452, l_hip_pitch: 0.525, l_knee: 1.05, l_shoulder_pitch: 0.176, l_shoulder_roll: 1.195, r_ankle_pitch: 0.525, r_elbow: 0.452, r_hip_pitch: 0.525, r_knee: 1.05,
    r_shoulder_pitch: 0.176, r_shoulder_roll: -1.195}
- beat: 10.875
  pose: {l_ankle_pitch: 0.437, l_elbow: 0.51, l_hip_pitch: 0.437, l_knee: 0.875, l_shoulder_pitch: 0.176, l_shoulder_roll: 0.881, r_ankle_pitch: 0.437, r_elbow: 0.51, r_hip_pitch: 0.437, r_knee: 0.875,
    r_shoulder_pitch: 0.176, r_shoulder_roll: -0.881}
- beat: 11.125
  pose: {l_ankle_pitch: 0.437, l_elbow: 0.51, l_hip_pitch: 0.437, l_knee: 0.875, l_shoulder_pitch: 0.176, l_shoulder_roll: 0.881, r_ankle_pitch: 0.437, r_elbow: 0.51, r_hip_pitch: 0.437, r_knee: 0.875,
    r_shoulder_pitch: 0.176, r_shoulder_roll: -0.881}
- beat: 11.875
  pose: {l_elbow: 0.568, l_shoulder_pitch: 0.176, l_shoulder_roll: 0.567, r_elbow: 0.568, r_shoulder_pitch: 0.176, r_shoulder_roll: -0.567}
- beat: 12.125
  pose: {l_elbow: 0.568, l_shoulder_pitch: 0.176, l_shoulder_roll: 0.567, r_elbow: 0.568, r_shoulder_pitch: 0.176, r_shoulder_roll: -0.567}
- beat: 12.875
  pose: {l_ankle_pitch: 0.437, l_elbow: 0.51, l_hip_pitch: 0.437, l_knee: 0.875, l_shoulder_pitch: 0.176, l_shoulder_roll: 0.881, r_ankle_pitch: 0.437, r_elbow: 0.51, r_hip_pitch: 0.437, r_knee: 0.875,
    r_shoulder_pitch: 0.176, r_shoulder_roll: -0.881}
- beat: 13.125
  pose: {l_ankle_pitch: 0.437, l_elbow: 0.51, l_hip_pitch: 0.437, l_knee: 0.875, l_shoulder_pitch: 0.176, l_shoulder_roll: 0.881, r_ankle_pitch: 0.437, r_elbow: 0.51, r_hip_pitch: 0.437, r_knee: 0.875,
    r_shoulder_pitch: 0.176, r_shoulder_roll: -0.881}
- beat: 13.875
  pose: {l_ankle_pitch: 0.525, l_elbow: 0.452, l_hip_pitch: 0.525, l_knee: 1.05, l_shoulder_pitch: 0.176, l_shoulder_roll: 1.195, r_ankle_pitch: 0.525, r_elbow: 0.452, r_hip_pitch: 0.525, r_knee: 1.05,
    r_shoulder_pitch: 0.176, r_shoulder_roll: -1.195}
- beat: 14.125
  pose: {l_ankle_pitch: 0.525, l_elbow: 0.452, l_hip_pitch: 0.525, l_knee: 1.05, l_shoulder_pitch: 0.176, l_shoulder_roll: 1.195, r_ankle_pitch: 0.525, r_elbow: 0.452, r_hip_pitch: 0.525, r_knee: 1.05,
    r_shoulder_pitch: 0.176, r_shoulder_roll: -1.195}
- beat: 14.875
  pose: {l_ankle_pitch: 0.612, l_elbow: 0.393, l_hip_pitch: 0.612, l_knee: 1.225, l_shoulder_pitch: 0.176, l_shoulder_roll: 1.509, r_ankle_pitch: 0.612, r_elbow: 0.393, r_hip_pitch: 0.612, r_knee: 1.225,
    r_shoulder_pitch: 0.176, r_shoulder_roll: -1.509}
- beat: 15.125
  pose: {l_ankle_pitch: 0.612, l_elbow: 0.393, l_hip_pitch: 0.612, l_knee: 1.225, l_shoulder_pitch: 0.176, l_shoulder_roll: 1.509, r_ankle_pitch: 0.612, r_elbow: 0.393, r_hip_pitch: 0.612, r_knee: 1.225,
    r_shoulder_pitch: 0.176, r_shoulder_roll: -1.509}
- beat: 15.875
  pose: {l_ankle_pitch: 0.7, l_elbow: 0.335, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 0.176, l_shoulder_roll: 1.823, r_ankle_pitch: 0.7, r_elbow: 0.335, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_pitch: 0.176,
    r_shoulder_roll: -1.823}
- beat: 16
  pose: {l_ankle_pitch: 0.7, l_elbow: 0.335, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 0.176, l_shoulder_roll: 1.823, r_ankle_pitch: 0.7, r_elbow: 0.335, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_pitch: 0.176,
    r_shoulder_roll: -1.823}
