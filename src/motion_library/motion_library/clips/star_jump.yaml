# composed by motion_library.choreography; edit freely
name: star_jump
beats: 16
tempo_bpm: 88
description: arms star then star, legs squat, head look_up
tags: [arms, star, squat]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.7, l_elbow: 0.1, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_roll: 2.4, r_ankle_pitch: 0.7, r_elbow: 0.1, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_roll: -2.4}
- beat: 0.125
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.7, l_elbow: 0.1, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_roll: 2.4, r_ankle_pitch: 0.7, r_elbow: 0.1, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_roll: -2.4}
- beat: 0.875
  pose: {head_tilt: 0.275, l_ankle_pitch: 0.612, l_elbow: 0.2, l_hip_pitch: 0.612, l_knee: 1.225, l_shoulder_roll: 1.862, r_ankle_pitch: 0.612, r_elbow: 0.2, r_hip_pitch: 0.612, r_knee: 1.225, r_shoulder_roll: -1.862}
- beat: 1.125
  pose: {head_tilt: 0.275, l_ankle_pitch: 0.612, l_elbow: 0.2, l_hip_pitch: 0.612, l_knee: 1.225, l_shoulder_roll: 1.862, r_ankle_pitch: 0.612, r_elbow: 0.2, r_hip_pitch: 0.612, r_knee: 1.225, r_shoulder_roll: -1.862}
- beat: 1.875
  pose: {head_tilt: 0.15, l_ankle_pitch: 0.525, l_elbow: 0.3, l_hip_pitch: 0.525, l_knee: 1.05, l_shoulder_roll: 1.325, r_ankle_pitch: 0.525, r_elbow: 0.3, r_hip_pitch: 0.525, r_knee: 1.05, r_shoulder_roll: -1.325}
- beat: 2.125
  pose: {head_tilt: 0.15, l_ankle_pitch: 0.525, l_elbow: 0.3, l_hip_pitch: 0.525, l_knee: 1.05, l_shoulder_roll: 1.325, r_ankle_pitch: 0.525, r_elbow: 0.3, r_hip_pitch: 0.525, r_knee: 1.05, r_shoulder_roll: -1.325}
- beat: 2.875
  pose: {head_tilt: 0.025, l_ankle_pitch: 0.437, l_elbow: 0.4, l_hip_pitch: 0.437, l_knee: 0.875, l_shoulder_roll: 0.787, r_ankle_pitch: 0.437, r_elbow: 0.4, r_hip_pitch: 0.437, r_knee: 0.875, r_shoulder_roll: -0.787}
- beat: 3.125
  pose: {head_tilt: 0.025, l_ankle_pitch: 0.437, l_elbow: 0.4, l_hip_pitch: 0.437, l_knee: 0.875, l_shoulder_roll: 0.787, r_ankle_pitch: 0.437, r_elbow: 0.4, r_hip_pitch: 0.437, r_knee: 0.875, r_shoulder_roll: -0.787}
- beat: 3.875
  pose: {head_tilt: -0.1}
- beat: 4.125
  pose: {head_tilt: -0.1}
- beat: 4.875
  pose: {head_tilt: 0.025, l_ankle_pitch: 0.437, l_elbow: 0.4, l_hip_pitch: 0.437, l_knee: 0.875, l_shoulder_roll: 0.787, r_ankle_pitch: 0.437, r_elbow: 0.4, r_hip_pitch: 0.437, r_knee: 0.875, r_shoulder_roll: -0.787}
- beat: 5.125
  pose: {head_tilt: 0.025, l_ankle_pitch: 0.437, l_elbow: 0.4, l_hip_pitch: 0.437, l_knee: 0.875, l_shoulder_roll: 0.787, r_ankle_pitch: 0.437, r_elbow: 0.4, r_hip_pitch: 0.437, r_knee: 0.875, r_shoulder_roll: -0.787}
- beat: 5.875
  pose: {head_tilt: 0.15, l_ankle_pitch: 0.525, l_elbow: 0.3, l_hip_pitch: 0.525, l_knee: 1.05, l_shoulder_roll: 1.325, r_ankle_pitch: 0.525, r_elbow: 0.3, r_hip_pitch: 0.525, r_knee: 1.05, r_shoulder_roll: -1.325}
- beat: 6.125
  pose: {head_tilt: 0.15, l_ankle_pitch: 0.525, l_elbow: 0.3, l_hip_pitch: 0.525, l_knee: 1.05, l_shoulder_roll: 1.325, r_ankle_pitch: 0.525, r_elbow: 0.3, r_hip_pitch: 0.525, r_knee: 1.05, r_shoulder_roll: -1.325}
- beat: 6.875
  pose: {head_tilt: 0.275, l_ankle_pitch: 0.612, l_elbow: 0.2, l_hip_pitch: 0.612, l_knee: 1.225, l_shoulder_roll: 1.862, r_ankle_pitch: 0.612, r_elbow: 0.2, r_hip_pitch: 0.612, r_knee: 1.225, r_shoulder_roll: -1.862}
- beat: 7.125
  pose: {head_tilt: 0.275, l_ankle_pitch: 0.612, l_elbow: 0.2, l_hip_pitch: 0.612, l_knee: 1.225, l_shoulder_roll: 1.862, r_ankle_pitch: 0.612, r_elbow: 0.2, r_hip_pitch: 0.612, r_knee: 1.225, r_shoulder_roll: -1.862}
- beat: 7.875
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.7, l_elbow: 0.1, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_roll: 2.4, r_ankle_pitch: 0.7, r_elbow: 0.1, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_roll: -2.4}
- beat: 8.125
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.7, l_elbow: 0.1, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_roll: 2.4, r_ankle_pitch: 0.7, r_elbow: 0.1, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_roll: -2.4}
- beat: 8.875
  pose: {head_tilt: 0.275, l_ankle_pitch: 0.612, l_elbow: 0.2, l_hip_pitch: 0.612, l_knee: 1.225, l_shoulder_roll: 1.862, r_ankle_pitch: 0.612, r_elbow: 0.2, r_hip_pitch: 0.612, r_knee: 1.225, r_shoulder_roll: -1.862}
- beat: 9.125
  pose: {head_tilt: 0.275, l_ankle_pitch: 0.612, l_elbow: 0.2, l_hip_pitch: 0.612, l_knee: 1.225, l_shoulder_roll: 1.862, r_ankle_pitch: 0.612, r_elbow: 0.2, r_hip_pitch: 0.612, r_knee: 1.225, r_shoulder_roll: -1.862}
- beat: 9.875
  pose: {head_tilt: 0.15, l_ankle_pitch: 0.525, l_elbow: 0.3, l_hip_pitch: 0.525, l_knee: 1.05, l_shoulder_roll: 1.325, r_ankle_pitch: 0.525, r_elbow: 0.3, r_hip_pitch: 0.525, r_knee: 1.05, r_shoulder_roll: -1.325}
- beat: 10.125
  pose: {head_tilt: 0.15, l_ankle_pitch: 0.525, l_elbow: 0.3, l_hip_pitch: 0.525, l_knee: 1.05, l_shoulder_roll: 1.325, r_ankle_pitch: 0.525, r_elbow: 0.3, r_hip_pitch: 0.525, r_knee: 1.05, r_shoulder_roll: -1.325}
- beat: 10.875
  pose: {head_tilt: 0.025, l_ankle_pitch: 0.437, l_elbow: 0.4, l_hip_pitch: 0.437, l_knee: 0.875, l_shoulder_roll: 0.787, r_ankle_pitch: 0.437, r_elbow: 0.4, r_hip_pitch: 0.437, r_knee: 0.875, r_shoulder_roll: -0.787}
- beat: 11.125
  pose: {head_tilt: 0.025, l_ankle_pitch: 0.437, l_elbow: 0.4, l_hip_pitch: 0.437, l_knee: 0.875, l_shoulder_roll: 0.787, r_ankle_pitch: 0.437, r_elbow: 0.4, r_hip_pitch: 0.437, r_knee: 0.875, r_shoulder_roll: -0.787}
- beat: 11.875
  pose: {head_tilt: -0.1}
- beat: 12.125
  pose: {head_tilt: -0.1}
- beat: 12.875
  pose: {head_tilt: 0.025, l_ankle_pitch: 0.437, l_elbow: 0.4, l_hip_pitch: 0.437, l_knee: 0.875, l_shoulder_roll: 0.787, r_ankle_pitch: 0.437, r_elbow: 0.4, r_hip_pitch: 0.437, r_knee: 0.875, r_shoulder_roll: -0.787}
- beat: 13.125
  pose: {head_tilt: 0.025, l_ankle_pitch: 0.437, l_elbow: 0.4, l_hip_pitch: 0.437, l_knee: 0.875, l_shoulder_roll: 0.787, r_ankle_pitch: 0.437, r_elbow: 0.4, r_hip_pitch: 0.437, r_knee: 0.875, r_shoulder_roll: -0.787}
- beat: 13.875
  pose: {head_tilt: 0.15, l_ankle_pitch: 0.525, l_elbow: 0.3, l_hip_pitch: 0.525, l_knee: 1.05, l_shoulder_roll: 1.325, r_ankle_pitch: 0.525, r_elbow: 0.3, r_hip_pitch: 0.525, r_knee: 1.05, r_shoulder_roll: -1.325}
- beat: 14.125
  pose: {head_tilt: 0.15, l_ankle_pitch: 0.525, l_elbow: 0.3, l_hip_pitch: 0.525, l_knee: 1.05, l_shoulder_roll: 1.325, r_ankle_pitch: 0.525, r_elbow: 0.3, r_hip_pitch: 0.525, r_knee: 1.05, r_shoulder_roll: -1.325}
- beat: 14.875
  pose: {head_tilt: 0.275, l_ankle_pitch: 0.612, l_elbow: 0.2, l_hip_pitch: 0.612, l_knee: 1.225, l_shoulder_roll: 1.862, r_ankle_pitch: 0.612, r_elbow: 0.2, r_hip_pitch: 0.612, r_knee: 1.225, r_shoulder_roll: -1.862}
- beat: 15.125
  pose: {head_tilt: 0.275, l_ankle_pitch: 0.612, l_elbow: 0.2, l_hip_pitch: 0.612, l_knee: 1.225, l_shoulder_roll: 1.862, r_ankle_pitch: 0.612, r_elbow: 0.2, r_hip_pitch: 0.612, r_knee: 1.225, r_shoulder_roll: -1.862}
- beat: 15.875
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.7, l_elbow: 0.1, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_roll: 2.4, r_ankle_pitch: 0.7, r_elbow: 0.1, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_roll: -2.4}
- beat: 16
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.7, l_elbow: 0.1, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_roll: 2.4, r_ankle_pitch: 0.7, r_elbow: 0.1, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_roll: -2.4}
