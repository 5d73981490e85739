# composed by motion_library.choreography; edit freely
name: clap_bounce
beats: 16
tempo_bpm: 124
description: arms clap then clap_high, legs bounce_slow, head nod
tags: [arms, clap, bounce]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.381, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.308, l_shoulder_roll: 0.434, r_ankle_pitch: 0.55, r_elbow: 0.381, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 1.308, r_shoulder_roll: -0.434}
- beat: 0.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.381, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.308, l_shoulder_roll: 0.434, r_ankle_pitch: 0.55, r_elbow: 0.381, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 1.308, r_shoulder_roll: -0.434}
- beat: 0.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 0.381, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.308, l_shoulder_roll: 0.003, r_ankle_pitch: 0.37, r_elbow: 0.381, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.308, r_shoulder_roll: -0.003}
- beat: 1.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 0.381, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.308, l_shoulder_roll: 0.003, r_ankle_pitch: 0.37, r_elbow: 0.381, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.308, r_shoulder_roll: -0.003}
- beat: 1.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.381, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.308, l_shoulder_roll: 0.434, r_ankle_pitch: 0.55, r_elbow: 0.381, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 1.308, r_shoulder_roll: -0.434}
- beat: 2.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.381, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.308, l_shoulder_roll: 0.434, r_ankle_pitch: 0.55, r_elbow: 0.381, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 1.308, r_shoulder_roll: -0.434}
- beat: 2.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 0.381, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.308, l_shoulder_roll: 0.003, r_ankle_pitch: 0.37, r_elbow: 0.381, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.308, r_shoulder_roll: -0.003}
- beat: 3.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 0.381, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.308, l_shoulder_roll: 0.003, r_ankle_pitch: 0.37, r_elbow: 0.381, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.308, r_shoulder_roll: -0.003}
- beat: 3.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.381, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.308, l_shoulder_roll: 0.434, r_ankle_pitch: 0.55, r_elbow: 0.381, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 1.308, r_shoulder_roll: -0.434}
- beat: 4.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.381, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.308, l_shoulder_roll: 0.434, r_ankle_pitch: 0.55, r_elbow: 0.381, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 1.308, r_shoulder_roll: -0.434}
- beat: 4.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 0.381, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.308, l_shoulder_roll: 0.003, r_ankle_pitch: 0.37, r_elbow: 0.381, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.308, r_shoulder_roll: -0.003}
- beat: 5.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 0.381, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.308, l_shoulder_roll: 0.003, r_ankle_pitch: 0.37, r_elbow: 0.381, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.308, r_shoulder_roll: -0.003}
- beat: 5.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.381, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.308, l_shoulder_roll: 0.434, r_ankle_pitch: 0.55, r_elbow: 0.381, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 1.308, r_shoulder_roll: -0.434}
- beat: 6.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.381, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.308, l_shoulder_roll: 0.434, r_ankle_pitch: 0.55, r_elbow: 0.381, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 1.308, r_shoulder_roll: -0.434}
- beat: 6.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 0.381, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.308, l_shoulder_roll: 0.003, r_ankle_pitch: 0.37, r_elbow: 0.381, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.308, r_shoulder_roll: -0.003}
- beat: 7.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 0.381, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.308, l_shoulder_roll: 0.003, r_ankle_pitch: 0.37, r_elbow: 0.381, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.308, r_shoulder_roll: -0.003}
- beat: 7.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.317, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.015, l_shoulder_roll: 0.402, r_ankle_pitch: 0.55, r_elbow: 0.317, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.015, r_shoulder_roll: -0.402}
- beat: 8.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.317, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.015, l_shoulder_roll: 0.402, r_ankle_pitch: 0.55, r_elbow: 0.317, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.015, r_shoulder_roll: -0.402}
- beat: 8.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 0.317, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.015, l_shoulder_roll: 0.016, r_ankle_pitch: 0.37, r_elbow: 0.317, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.015, r_shoulder_roll: -0.016}
- beat: 9.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 0.317, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.015, l_shoulder_roll: 0.016, r_ankle_pitch: 0.37, r_elbow: 0.317, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.015, r_shoulder_roll: -0.016}
- beat: 9.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.317, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.015, l_shoulder_roll: 0.402, r_ankle_pitch: 0.55, r_elbow: 0.317, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.015, r_shoulder_roll: -0.402}
- beat: 10.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.317, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.015, l_shoulder_roll: 0.402, r_ankle_pitch: 0.55, r_elbow: 0.317, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.015, r_shoulder_roll: -0.402}
- beat: 10.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 0.317, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.015, l_shoulder_roll: 0.016, r_ankle_pitch: 0.37, r_elbow: 0.317, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.015, r_shoulder_roll: -0.016}
- beat: 11.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 0.317, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.015, l_shoulder_roll: 0.016, r_ankle_pitch: 0.37, r_elbow: 0.317, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.015, r_shoulder_roll: -0.016}
- beat: 11.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.317, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.015, l_shoulder_roll: 0.402, r_ankle_pitch: 0.55, r_elbow: 0.317, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.015, r_shoulder_roll: -0.402}
- beat: 12.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.317, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.015, l_shoulder_roll: 0.402, r_ankle_pitch: 0.55, r_elbow: 0.317, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.015, r_shoulder_roll: -0.402}
- beat: 12.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 0.317, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.015, l_shoulder_roll: 0.016, r_ankle_pitch: 0.37, r_elbow: 0.317, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.015, r_shoulder_roll: -0.016}
- beat: 13.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 0.317, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.015, l_shoulder_roll: 0.016, r_ankle_pitch: 0.37, r_elbow: 0.317, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.015, r_shoulder_roll: -0.016}
- beat: 13.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.317, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.015, l_shoulder_roll: 0.402, r_ankle_pitch: 0.55, r_elbow: 0.317, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.015, r_shoulder_roll: -0.402}
- beat: 14.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.317, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.015, l_shoulder_roll: 0.402, r_ankle_pitch: 0.55, r_elbow: 0.317, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.015, r_shoulder_roll: -0.402}
- beat: 14.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 0.317, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.015, l_shoulder_roll: 0.016, r_ankle_pitch: 0.37, r_elbow: 0.317, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.015, r_shoulder_roll: -0.016}
- beat: 15.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 0.317, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 2.015, l_shoulder_roll: 0.016, r_ankle_pitch: 0.37, r_elbow: 0.317, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 2.015, r_shoulder_roll: -0.016}
- beat: 15.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.317, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.015, l_shoulder_roll: 0.402, r_ankle_pitch: 0.55, r_elbow: 0.317, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.015, r_shoulder_roll: -0.402}
- beat: 16
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.317, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 2.015, l_shoulder_roll: 0.402, r_ankle_pitch: 0.55, r_elbow: 0.317, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 2.015, r_shoulder_roll: -0.402}
