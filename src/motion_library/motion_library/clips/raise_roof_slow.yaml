# composed by motion_library.choreography; edit freely
name: raise_roof_slow
beats: 16
tempo_bpm: 84
description: arms raise_roof then star, legs squat, head look_up
tags: [arms, squat]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.7, l_elbow: 0.877, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 1.717, l_shoulder_roll: 0.792, r_ankle_pitch: 0.7, r_elbow: 0.877, r_hip_pitch: 0.7, r_knee: 1.4,
    r_shoulder_pitch: 1.717, r_shoulder_roll: -0.792}
- beat: 0.125
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.7, l_elbow: 0.877, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 1.717, l_shoulder_roll: 0.792, r_ankle_pitch: 0.7, r_elbow: 0.877, r_hip_pitch: 0.7, r_knee: 1.4,
    r_shoulder_pitch: 1.717, r_shoulder_roll: -0.792}
- beat: 0.875
  pose: {head_tilt: 0.275, l_ankle_pitch: 0.612, l_elbow: 0.452, l_hip_pitch: 0.612, l_knee: 1.225, l_shoulder_pitch: 1.794, l_shoulder_roll: 0.754, r_ankle_pitch: 0.612, r_elbow: 0.452, r_hip_pitch: 0.612,
    r_knee: 1.225, r_shoulder_pitch: 1.794, r_shoulder_roll: -0.754}
- beat: 1.125
  pose: {head_tilt: 0.275, l_ankle_pitch: 0.612, l_elbow: 0.452, l_hip_pitch: 0.612, l_knee: 1.225, l_shoulder_pitch: 1.794, l_shoulder_roll: 0.754, r_ankle_pitch: 0.612, r_elbow: 0.452, r_hip_pitch: 0.612,
    r_knee: 1.225, r_shoulder_pitch: 1.794, r_shoulder_roll: -0.754}
- beat: 1.875
  pose: {head_tilt: 0.15, l_ankle_pitch: 0.525, l_elbow: 0.877, l_hip_pitch: 0.525, l_knee: 1.05, l_shoulder_pitch: 1.717, l_shoulder_roll: 0.792, r_ankle_pitch: 0.525, r_elbow: 0.877, r_hip_pitch: 0.525,
    r_knee: 1.05, r_shoulder_pitch: 1.717, r_shoulder_roll: -0.792}
- beat: 2.125
  pose: {head_tilt: 0.15, l_ankle_pitch: 0.525, l_elbow: 0.877, l_hip_pitch: 0.525, l_knee: 1.05, l_shoulder_pitch: 1.717, l_shoulder_roll: 0.792, r_ankle_pitch: 0.525, r_elbow: 0.877, r_hip_pitch: 0.525,
    r_knee: 1.05, r_shoulder_pitch: 1.717, r_shoulder_roll: -0.792}
- beat: 2.875
  pose: {head_tilt: 0.025, l_ankle_pitch: 0.437, l_elbow: 0.452, l_hip_pitch: 0.437, l_knee: 0.875, l_shoulder_pitch: 1.794, l_shoulder_roll: 0.754, r_ankle_pitch: 0.437, r_elbow: 0.452, r_hip_pitch: 0.437,
    r_knee: 0.875, r_shoulder_pitch: 1.794, r_shoulder_roll: -0.754}
- beat: 3.125
  pose: {head_tilt: 0.025, l_ankle_pitch: 0.437, l_elbow: 0.452, l_hip_pitch: 0.437, l_knee: 0.875, l_shoulder_pitch: 1.794, l_shoulder_roll: 0.754, r_ankle_pitch: 0.437, r_elbow: 0.452, r_hip_pitch: 0.437,
    r_knee: 0.875, r_shoulder_pitch: 1.794, r_shoulder_roll: -0.754}
- beat: 3.875
  pose: {head_tilt: -0.1, l_elbow: 0.877, l_shoulder_pitch: 1.717, l_shoulder_roll: 0.792, r_elbow: 0.877, r_shoulder_pitch: 1.717, r_shoulder_roll: -0.792}
- beat: 4.125
  pose: {head_tilt: -0.1, l_elbow: 0.877, l_shoulder_pitch: 1.717, l_shoulder_roll: 0.792, r_elbow: 0.877, r_shoulder_pitch: 1.717, r_shoulder_roll: -0.792}
- beat: 4.875
  pose: {head_tilt: 0.025, l_ankle_pitch: 0.437, l_elbow: 0.452, l_hip_pitch: 0.437, l_knee: 0.875, l_shoulder_pitch: 1.794, l_shoulder_roll: 0.754, r_ankle_pitch: 0.437, r_elbow: 0.452, r_hip_pitch: 0.437,
    r_knee: 0.875, r_shoulder_pitch: 1.794, r_shoulder_roll: -0.754}
- beat: 5.125
  pose: {head_tilt: 0.025, l_ankle_pitch: 0.437, l_elbow: 0.452, l_hip_pitch: 0.437, l_knee: 0.875, l_shoulder_pitch: 1.794, l_shoulder_roll: 0.754, r_ankle_pitch: 0.437, r_elbow: 0.452, r_hip_pitch: 0.437,
    r_knee: 0.875, r_shoulder_pitch: 1.794, r_shoulder_roll: -0.754}
- beat: 5.875
  pose: {head_tilt: 0.15, l_ankle_pitch: 0.525, l_elbow: 0.877, l_hip_pitch: 0.525, l_knee: 1.05, l_shoulder_pitch: 1.717, l_shoulder_roll: 0.792, r_ankle_pitch: 0.525, r_elbow: 0.877, r_hip_pitch: 0.525,
    r_knee: 1.05, r_shoulder_pitch: 1.717, r_shoulder_roll: -0.792}
- beat: 6.125
  pose: {head_tilt: 0.15, l_ankle_pitch: 0.525, l_elbow: 0.877, l_hip_pitch: 0.525, l_knee: 1.05, l_shoulder_pitch: 1.717, l_shoulder_roll: 0.792, r_ankle_pitch: 0.525, r_elbow: 0.877, r_hip_pitch: 0.525,
    r_knee: 1.05, r_shoulder_pitch: 1.717, r_shoulder_roll: -0.792}
- beat: 6.875
  pose: {head_tilt: 0.275, l_ankle_pitch: 0.612, l_elbow: 0.452, l_hip_pitch: 0.612, l_knee: 1.225, l_shoulder_pitch: 1.794, l_shoulder_roll: 0.754, r_ankle_pitch: 0.612, r_elbow: 0.452, r_hip_pitch: 0.612,
    r_knee: 1.225, r_shoulder_pitch: 1.794, r_shoulder_roll: -0.754}
- beat: 7.125
  pose: {head_tilt: 0.275, l_ankle_pitch: 0.612, l_elbow: 0.452, l_hip_pitch: 0.612, l_knee: 1.225, l_shoulder_pitch: 1.794, l_shoulder_roll: 0.754, r_ankle_pitch: 0.612, r_elbow: 0.452, r_hip_pitch: 0.612,
    r_knee: 1.225, r_shoulder_pitch: 1.794, r_shoulder_roll: -0.754}
- beat: 7.875
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.7, l_elbow: 0.374, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 0.751, l_shoulder_roll: 1.527, r_ankle_pitch: 0.7, r_elbow: 0.374, r_hip_pitch: 0.7, r_knee: 1.4,
    r_shoulder_pitch: 0.751, r_shoulder_roll: -1.527}
- beat: 8.125
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.7, l_elbow: 0.374, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 0.751, l_shoulder_roll: 1.527, r_ankle_pitch: 0.7, r_elbow: 0.374, r_hip_pitch: 0.7, r_knee: 1.4,
    r_shoulder_pitch: 0.751, r_shoulder_roll: -1.527}
- beat: 8.875
  pose: {head_tilt: 0.275, l_ankle_pitch: 0.612, l_elbow: 0.413, l_hip_pitch: 0.612, l_knee: 1.225, l_shoulder_pitch: 0.751, l_shoulder_roll: 1.319, r_ankle_pitch: 0.612, r_elbow: 0.413, r_hip_pitch: 0.612,
    r_knee: 1.225, r_shoulder_pitch: 0.751, r_shoulder_roll: -1.319}
- beat: 9.125
  pose: {head_tilt: 0.275, l_ankle_pitch: 0.612, l_elbow: 0.413, l_hip_pitch: 0.612, l_knee: 1.225, l_shoulder_pitch: 0.751, l_shoulder_roll: 1.319, r_ankle_pitch: 0.612, r_elbow: 0.413, r_hip_pitch: 0.612,
    r_knee: 1.225, r_shoulder_pitch: 0.751, r_shoulder_roll: -1.319}
- beat: 9.875
  pose: {head_tilt: 0.15, l_ankle_pitch: 0.525, l_elbow: 0.452, l_hip_pitch: 0.525, l_knee: 1.05, l_shoulder_pitch: 0.751, l_shoulder_roll: 1.111, r_ankle_pitch: 0.525, r_elbow: 0.452, r_hip_pitch: 0.525,
    r_knee: 1.05, r_shoulder_pitch: 0.751, r_shoulder_roll: -1.111}
- beat: 10.125
  pose: {head_tilt: 0.15, l_ankle_pitch: 0.525, l_elbow: 0.452, l_hip_pitch: 0.525, l_knee: 1.05, l_shoulder_pitch: 0.751, l_shoulder_roll: 1.111, r_ankle_pitch: 0.525, r_elbow: 0.452, r_hip_pitch: 0.525,
    r_knee: 1.05, r_shoulder_pitch: 0.751, r_shoulder_roll: -1.111}
- beat: 10.875
  pose: {head_tilt: 0.025, l_ankle_pitch: 0.437, l_elbow: 0.49, l_hip_pitch: 0.437, l_knee: 0.875, l_shoulder_pitch: 0.751, l_shoulder_roll: 0.903, r_ankle_pitch: 0.437, r_elbow: 0.49, r_hip_pitch: 0.437,
    r_knee: 0.875, r_shoulder_pitch: 0.751, r_shoulder_roll: -0.903}
- beat: 11.125
  pose: {head_tilt: 0.025, l_ankle_pitch: 0.437, l_elbow: 0.49, l_hip_pitch: 0.437, l_knee: 0.875, l_shoulder_pitch: 0.751, l_shoulder_roll: 0.903, r_ankle_pitch: 0.437, r_elbow: 0.49, r_hip_pitch: 0.437,
    r_knee: 0.875, r_shoulder_pitch: 0.751, r_shoulder_roll: -0.903}
- beat: 11.875
  pose: {head_tilt: -0.1, l_elbow: 0.529, l_shoulder_pitch: 0.751, l_shoulder_roll: 0.696, r_elbow: 0.529, r_shoulder_pitch: 0.751, r_shoulder_roll: -0.696}
- beat: 12.125
  pose: {head_tilt: -0.1, l_elbow: 0.529, l_shoulder_pitch: 0.751, l_shoulder_roll: 0.696, r_elbow: 0.529, r_shoulder_pitch: 0.751, r_shoulder_roll: -0.696}
- beat: 12.875
  pose: {head_tilt: 0.025, l_ankle_pitch: 0.437, l_elbow: 0.49, l_hip_pitch: 0.437, l_knee: 0.875, l_shoulder_pitch: 0.751, l_shoulder_roll: 0.903, r_ankle_pitch: 0.437, r_elbow: 0.49, r_hip_pitch: 0.437,
    r_knee: 0.875, r_shoulder_pitch: 0.751, r_shoulder_roll: -0.903}
- beat: 13.125
  pose: {head_tilt: 0.025, l_ankle_pitch: 0.437, l_elbow: 0.49, l_hip_pitch: 0.437, l_knee: 0.875, l_shoulder_pitch: 0.751, l_shoulder_roll: 0.903, r_ankle_pitch: 0.437, r_elbow: 0.49, r_hip_pitch: 0.437,
    r_knee: 0.875, r_shoulder_pitch: 0.751, r_shoulder_roll: -0.903}
- beat: 13.875
  pose: {head_tilt: 0.15, l_ankle_pitch: 0.525, l_elbow: 0.452, l_hip_pitch: 0.525, l_knee: 1.05, l_shoulder_pitch: 0.751, l_shoulder_roll: 1.111, r_ankle_pitch: 0.525, r_elbow: 0.452, r_hip_pitch: 0.525,
    r_knee: 1.05, r_shoulder_pitch: 0.751, r_shoulder_roll: -1.111}
- beat: 14.125
  pose: {head_tilt: 0.15, l_ankle_pitch: 0.525, l_elbow: 0.452, l_hip_pitch: 0.525, l_knee: 1.05, l_shoulder_pitch: 0.751, l_shoulder_roll: 1.111, r_ankle_pitch: 0.525, r_elbow: 0.452, r_hip_pitch: 0.525,
    r_knee: 1.05, r_shoulder_pitch: 0.751, r_shoulder_roll: -1.111}
- beat: 14.875
  pose: {head_tilt: 0.275, l_ankle_pitch: 0.612, l_elbow: 0.413, l_hip_pitch: 0.612, l_knee: 1.225, l_shoulder_pitch: 0.751, l_shoulder_roll: 1.319, r_ankle_pitch: 0.612, r_elbow: 0.413, r_hip_pitch: 0.612,
    r_knee: 1.225, r_shoulder_pitch: 0.751, r_shoulder_roll: -1.319}
- beat: 15.125
  pose: {head_tilt: 0.275, l_ankle_pitch: 0.612, l_elbow: 0.413, l_hip_pitch: 0.612, l_knee: 1.225, l_shoulder_pitch: 0.751, l_shoulder_roll: 1.319, r_ankle_pitch: 0.612, r_elbow: 0.413, r_hip_pitch: 0.612,
    r_knee: 1.225, r_shoulder_pitch: 0.751, r_shoulder_roll: -1.319}
- beat: 15.875
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.7, l_elbow: 0.374, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 0.751, l_shoulder_roll: 1.527, r_ankle_pitch: 0.7, r_elbow: 0.374, r_hip_pitch: 0.7, r_knee: 1.4,
    r_shoulder_pitch: 0.751, r_shoulder_roll: -1.527}
- beat: 16
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.7, l_elbow: 0.374, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 0.751, l_shoulder_roll: 1.527, r_ankle_pitch: 0.7, r_elbow: 0.374, r_hip_pitch: 0.7, r_knee: 1.4,
    r_shoulder_pitch: 0.751, r_shoulder_roll: -1.527}
