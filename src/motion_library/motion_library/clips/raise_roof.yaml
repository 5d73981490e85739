# composed by motion_library.choreography; edit freely
name: raise_roof
beats: 16
tempo_bpm: 126
description: arms raise_roof then raise_roof, legs bounce_slow, head look_up
tags: [arms, bounce]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.55, l_elbow: 1.21, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.535, l_shoulder_roll: 0.483, r_ankle_pitch: 0.55, r_elbow: 1.21, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.535, r_shoulder_roll: -0.483}
- beat: 1
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.37, l_elbow: 0.514, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.661, l_shoulder_roll: 0.419, r_ankle_pitch: 0.37, r_elbow: 0.514, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.661, r_shoulder_roll: -0.419}
- beat: 2
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.55, l_elbow: 1.21, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.535, l_shoulder_roll: 0.483, r_ankle_pitch: 0.55, r_elbow: 1.21, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.535, r_shoulder_roll: -0.483}
- beat: 3
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.37, l_elbow: 0.514, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.661, l_shoulder_roll: 0.419, r_ankle_pitch: 0.37, r_elbow: 0.514, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.661, r_shoulder_roll: -0.419}
- beat: 4
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.55, l_elbow: 1.21, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.535, l_shoulder_roll: 0.483, r_ankle_pitch: 0.55, r_elbow: 1.21, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.535, r_shoulder_roll: -0.483}
- beat: 5
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.514, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.661, l_shoulder_roll: 0.419, r_ankle_pitch: 0.37, r_elbow: 0.514, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.661, r_shoulder_roll: -0.419}
- beat: 6
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.55, l_elbow: 1.21, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.535, l_shoulder_roll: 0.483, r_ankle_pitch: 0.55, r_elbow: 1.21, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.535, r_shoulder_roll: -0.483}
- beat: 7
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.514, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.661, l_shoulder_roll: 0.419, r_ankle_pitch: 0.37, r_elbow: 0.514, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.661, r_shoulder_roll: -0.419}
- beat: 8
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.55, l_elbow: 1.21, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.535, l_shoulder_roll: 0.483, r_ankle_pitch: 0.55, r_elbow: 1.21, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.535, r_shoulder_roll: -0.483}
- beat: 9
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.37, l_elbow: 0.514, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.661, l_shoulder_roll: 0.419, r_ankle_pitch: 0.37, r_elbow: 0.514, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.661, r_shoulder_roll: -0.419}
- beat: 10
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.55, l_elbow: 1.21, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.535, l_shoulder_roll: 0.483, r_ankle_pitch: 0.55, r_elbow: 1.21, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.535, r_shoulder_roll: -0.483}
- beat: 11
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.37, l_elbow: 0.514, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.661, l_shoulder_roll: 0.419, r_ankle_pitch: 0.37, r_elbow: 0.514, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.661, r_shoulder_roll: -0.419}
- beat: 12
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.55, l_elbow: 1.21, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.535, l_shoulder_roll: 0.483, r_ankle_pitch: 0.55, r_elbow: 1.21, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.535, r_shoulder_roll: -0.483}
- beat: 13
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.514, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.661, l_shoulder_roll: 0.419, r_ankle_pitch: 0.37, r_elbow: 0.514, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.661, r_shoulder_roll: -0.419}
- beat: 14
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.55, l_elbow: 1.21, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.535, l_shoulder_roll: 0.483, r_ankle_pitch: 0.55, r_elbow: 1.21, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.535, r_shoulder_roll: -0.483}
- beat: 15
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.37, l_elbow: 0.514, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.661, l_shoulder_roll: 0.419, r_ankle_pitch: 0.37, r_elbow: 0.514, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.661, r_shoulder_roll: -0.419}
- beat: 16
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.55, l_elbow: 1.21, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.535, l_shoulder_roll: 0.483, r_ankle_pitch: 0.55, r_elbow: 1.21, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.535, r_shoulder_roll: -0.483}
