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
- beat: 0.125
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.55, l_elbow: 1.21, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.535, l_shoulder_roll: 0.483, r_ankle_pitch: 0.55, r_elbow: 1.21, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.535, r_shoulder_roll: -0.483}
- beat: 0.875
  pose: {head_tilt: 0.275, l_ankle_pitch: 0.37, l_elbow: 0.514, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.661, l_shoulder_roll: 0.419, r_ankle_pitch: 0.37, r_elbow: 0.514, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 2.661, r_shoulder_roll: -0.419}
- beat: 1.125
  pose: {head_tilt: 0.275, l_ankle_pitch: 0.37, l_elbow: 0.514, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.661, l_shoulder_roll: 0.419, r_ankle_pitch: 0.37, r_elbow: 0.514, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 2.661, r_shoulder_roll: -0.419}
- beat: 1.875
  pose: {head_tilt: 0.15, l_ankle_pitch: 0.55, l_elbow: 1.21, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.535, l_shoulder_roll: 0.483, r_ankle_pitch: 0.55, r_elbow: 1.21, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.535, r_shoulder_roll: -0.483}
- beat: 2.125
  pose: {head_tilt: 0.15, l_ankle_pitch: 0.55, l_elbow: 1.21, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.535, l_shoulder_roll: 0.483, r_ankle_pitch: 0.55, r_elbow: 1.21, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.535, r_shoulder_roll: -0.483}
- beat: 2.875
  pose: {head_tilt: 0.025, l_ankle_pitch: 0.37, l_elbow: 0.514, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.661, l_shoulder_roll: 0.419, r_ankle_pitch: 0.37, r_elbow: 0.514, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 2.661, r_shoulder_roll: -0.419}
- beat: 3.125
  pose: {head_tilt: 0.025, l_ankle_pitch: 0.37, l_elbow: 0.514, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.661, l_shoulder_roll: 0.419, r_ankle_pitch: 0.37, r_elbow: 0.514, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 2.661, r_shoulder_roll: -0.419}
- beat: 3.875
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.55, l_elbow: 1.21, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.535, l_shoulder_roll: 0.483, r_ankle_pitch: 0.55, r_elbow: 1.21, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.535, r_shoulder_roll: -0.483}
- beat: 4.125
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.55, l_elbow: 1.21, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.535, l_shoulder_roll: 0.483, r_ankle_pitch: 0.55, r_elbow: 1.21, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.535, r_shoulder_roll: -0.483}
- beat: 4.875
  pose: {head_tilt: 0.025, l_ankle_pitch: 0.37, l_elbow: 0.514, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.661, l_shoulder_roll: 0.419, r_ankle_pitch: 0.37, r_elbow: 0.514, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 2.661, r_shoulder_roll: -0.419}
- beat: 5.125
  pose: {head_tilt: 0.025, l_ankle_pitch: 0.37, l_elbow: 0.514, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.661, l_shoulder_roll: 0.419, r_ankle_pitch: 0.37, r_elbow: 0.514, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 2.661, r_shoulder_roll: -0.419}
- beat: 5.875
  pose: {head_tilt: 0.15, l_ankle_pitch: 0.55, l_elbow: 1.21, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.535, l_shoulder_roll: 0.483, r_ankle_pitch: 0.55, r_elbow: 1.21, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.535, r_shoulder_roll: -0.483}
- beat: 6.125
  pose: {head_tilt: 0.15, l_ankle_pitch: 0.55, l_elbow: 1.21, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.535, l_shoulder_roll: 0.483, r_ankle_pitch: 0.55, r_elbow: 1.21, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.535, r_shoulder_roll: -0.483}
- beat: 6.875
  pose: {head_tilt: 0.275, l_ankle_pitch: 0.37, l_elbow: 0.514, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.661, l_shoulder_roll: 0.419, r_ankle_pitch: 0.37, r_elbow: 0.514, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 2.661, r_shoulder_roll: -0.419}
- beat: 7.125
  pose: {head_tilt: 0.275, l_ankle_pitch: 0.37, l_elbow: 0.514, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.661, l_shoulder_roll: 0.419, r_ankle_pitch: 0.37, r_elbow: 0.514, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 2.661, r_shoulder_roll: -0.419}
- beat: 7.875
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.55, l_elbow: 1.21, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.535, l_shoulder_roll: 0.483, r_ankle_pitch: 0.55, r_elbow: 1.21, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.535, r_shoulder_roll: -0.483}
- beat: 8.125
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.55, l_elbow: 1.21, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.535, l_shoulder_roll: 0.483, r_ankle_pitch: 0.55, r_elbow: 1.21, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.535, r_shoulder_roll: -0.483}
- beat: 8.875
  pose: {head_tilt: 0.275, l_ankle_pitch: 0.37, l_elbow: 0.514, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.661, l_shoulder_roll: 0.419, r_ankle_pitch: 0.37, r_elbow: 0.514, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 2.661, r_shoulder_roll: -0.419}
- beat: 9.125
  pose: {head_tilt: 0.275, l_ankle_pitch: 0.37, l_elbow: 0.514, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.661, l_shoulder_roll: 0.419, r_ankle_pitch: 0.37, r_elbow: 0.514, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 2.661, r_shoulder_roll: -0.419}
- beat: 9.875
  pose: {head_tilt: 0.15, l_ankle_pitch: 0.55, l_elbow: 1.21, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.535, l_shoulder_roll: 0.483, r_ankle_pitch: 0.55, r_elbow: 1.21, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.535, r_shoulder_roll: -0.483}
- beat: 10.125
  pose: {head_tilt: 0.15, l_ankle_pitch: 0.55, l_elbow: 1.21, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.535, l_shoulder_roll: 0.483, r_ankle_pitch: 0.55, r_elbow: 1.21, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.535, r_shoulder_roll: -0.483}
- beat: 10.875
  pose: {head_tilt: 0.025, l_ankle_pitch: 0.37, l_elbow: 0.514, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.661, l_shoulder_roll: 0.419, r_ankle_pitch: 0.37, r_elbow: 0.514, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 2.661, r_shoulder_roll: -0.419}
- beat: 11.125
  pose: {head_tilt: 0.025, l_ankle_pitch: 0.37, l_elbow: 0.514, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.661, l_shoulder_roll: 0.419, r_ankle_pitch: 0.37, r_elbow: 0.514, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 2.661, r_shoulder_roll: -0.419}
- beat: 11.875
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.55, l_elbow: 1.21, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.535, l_shoulder_roll: 0.483, r_ankle_pitch: 0.55, r_elbow: 1.21, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.535, r_shoulder_roll: -0.483}
- beat: 12.125
  pose: {head_tilt: -0.1, l_ankle_pitch: 0.55, l_elbow: 1.21, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.535, l_shoulder_roll: 0.483, r_ankle_pitch: 0.55, r_elbow: 1.21, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.535, r_shoulder_roll: -0.483}
- beat: 12.875
  pose: {head_tilt: 0.025, l_ankle_pitch: 0.37, l_elbow: 0.514, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.661, l_shoulder_roll: 0.419, r_ankle_pitch: 0.37, r_elbow: 0.514, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 2.661, r_shoulder_roll: -0.419}
- beat: 13.125
  pose: {head_tilt: 0.025, l_ankle_pitch: 0.37, l_elbow: 0.514, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.661, l_shoulder_roll: 0.419, r_ankle_pitch: 0.37, r_elbow: 0.514, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 2.661, r_shoulder_roll: -0.419}
- beat: 13.875
  pose: {head_tilt: 0.15, l_ankle_pitch: 0.55, l_elbow: 1.21, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.535, l_shoulder_roll: 0.483, r_ankle_pitch: 0.55, r_elbow: 1.21, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.535, r_shoulder_roll: -0.483}
- beat: 14.125
  pose: {head_tilt: 0.15, l_ankle_pitch: 0.55, l_elbow: 1.21, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.535, l_shoulder_roll: 0.483, r_ankle_pitch: 0.55, r_elbow: 1.21, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.535, r_shoulder_roll: -0.483}
- beat: 14.875
  pose: {head_tilt: 0.275, l_ankle_pitch: 0.37, l_elbow: 0.514, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.661, l_shoulder_roll: 0.419, r_ankle_pitch: 0.37, r_elbow: 0.514, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 2.661, r_shoulder_roll: -0.419}
- beat: 15.125
  pose: {head_tilt: 0.275, l_ankle_pitch: 0.37, l_elbow: 0.514, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.661, l_shoulder_roll: 0.419, r_ankle_pitch: 0.37, r_elbow: 0.514, r_hip_pitch: 0.37,
    r_knee: 0.74, r_shoulder_pitch: 2.661, r_shoulder_roll: -0.419}
- beat: 15.875
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.55, l_elbow: 1.21, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.535, l_shoulder_roll: 0.483, r_ankle_pitch: 0.55, r_elbow: 1.21, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.535, r_shoulder_roll: -0.483}
- beat: 16
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.55, l_elbow: 1.21, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.535, l_shoulder_roll: 0.483, r_ankle_pitch: 0.55, r_elbow: 1.21, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.535, r_shoulder_roll: -0.483}
