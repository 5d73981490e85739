# composed by motion_library.choreography; edit freely
name: clap_high_sway
beats: 16
tempo_bpm: 90
description: arms clap_high then clap_high, legs sway, head look_up
tags: [arms, clap, sway]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_tilt: 0.4, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: 0.5, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: -0.5}
- beat: 0.125
  pose: {head_tilt: 0.4, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: 0.5, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: -0.5}
- beat: 0.875
  pose: {head_tilt: 0.275, l_elbow: 0.3, l_shoulder_pitch: 2.2, l_shoulder_roll: -0.1, r_elbow: 0.3, r_shoulder_pitch: 2.2, r_shoulder_roll: 0.1}
- beat: 1.125
  pose: {head_tilt: 0.275, l_elbow: 0.3, l_shoulder_pitch: 2.2, l_shoulder_roll: -0.1, r_elbow: 0.3, r_shoulder_pitch: 2.2, r_shoulder_roll: 0.1}
- beat: 1.875
  pose: {head_tilt: 0.15, l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: 0.5, r_ankle_roll: 0.12, r_elbow: 0.3, r_hip_roll: -0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: -0.5}
- beat: 2.125
  pose: {head_tilt: 0.15, l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: 0.5, r_ankle_roll: 0.12, r_elbow: 0.3, r_hip_roll: -0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: -0.5}
- beat: 2.875
  pose: {head_tilt: 0.025, l_elbow: 0.3, l_shoulder_pitch: 2.2, l_shoulder_roll: -0.1, r_elbow: 0.3, r_shoulder_pitch: 2.2, r_shoulder_roll: 0.1}
- beat: 3.125
  pose: {head_tilt: 0.025, l_elbow: 0.3, l_shoulder_pitch: 2.2, l_shoulder_roll: -0.1, r_elbow: 0.3, r_shoulder_pitch: 2.2, r_shoulder_roll: 0.1}
- beat: 3.875
  pose: {head_tilt: -0.1, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: 0.5, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: -0.5}
- beat: 4.125
  pose: {head_tilt: -0.1, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: 0.5, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: -0.5}
- beat: 4.875
  pose: {head_tilt: 0.025, l_elbow: 0.3, l_shoulder_pitch: 2.2, l_shoulder_roll: -0.1, r_elbow: 0.3, r_shoulder_pitch: 2.2, r_shoulder_roll: 0.1}
- beat: 5.125
  pose: {head_tilt: 0.025, l_elbow: 0.3, l_shoulder_pitch: 2.2, l_shoulder_roll: -0.1, r_elbow: 0.3, r_shoulder_pitch: 2.2, r_shoulder_roll: 0.1}
- beat: 5.875
  pose: {head_tilt: 0.15, l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: 0.5, r_ankle_roll: 0.12, r_elbow: 0.3, r_hip_roll: -0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: -0.5}
- beat: 6.125
  pose: {head_tilt: 0.15, l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: 0.5, r_ankle_roll: 0.12, r_elbow: 0.3, r_hip_roll: -0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: -0.5}
- beat: 6.875
  pose: {head_tilt: 0.275, l_elbow: 0.3, l_shoulder_pitch: 2.2, l_shoulder_roll: -0.1, r_elbow: 0.3, r_shoulder_pitch: 2.2, r_shoulder_roll: 0.1}
- beat: 7.125
  pose: {head_tilt: 0.275, l_elbow: 0.3, l_shoulder_pitch: 2.2, l_shoulder_roll: -0.1, r_elbow: 0.3, r_shoulder_pitch: 2.2, r_shoulder_roll: 0.1}
- beat: 7.875
  pose: {head_tilt: 0.4, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: 0.5, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: -0.5}
- beat: 8.125
  pose: {head_tilt: 0.4, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: 0.5, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: -0.5}
- beat: 8.875
  pose: {head_tilt: 0.275, l_elbow: 0.3, l_shoulder_pitch: 2.2, l_shoulder_roll: -0.1, r_elbow: 0.3, r_shoulder_pitch: 2.2, r_shoulder_roll: 0.1}
- beat: 9.125
  pose: {head_tilt: 0.275, l_elbow: 0.3, l_shoulder_pitch: 2.2, l_shoulder_roll: -0.1, r_elbow: 0.3, r_shoulder_pitch: 2.2, r_shoulder_roll: 0.1}
- beat: 9.875
  pose: {head_tilt: 0.15, l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: 0.5, r_ankle_roll: 0.12, r_elbow: 0.3, r_hip_roll: -0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: -0.5}
- beat: 10.125
  pose: {head_tilt: 0.15, l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: 0.5, r_ankle_roll: 0.12, r_elbow: 0.3, r_hip_roll: -0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: -0.5}
- beat: 10.875
  pose: {head_tilt: 0.025, l_elbow: 0.3, l_shoulder_pitch: 2.2, l_shoulder_roll: -0.1, r_elbow: 0.3, r_shoulder_pitch: 2.2, r_shoulder_roll: 0.1}
- beat: 11.125
  pose: {head_tilt: 0.025, l_elbow: 0.3, l_shoulder_pitch: 2.2, l_shoulder_roll: -0.1, r_elbow: 0.3, r_shoulder_pitch: 2.2, r_shoulder_roll: 0.1}
- beat: 11.875
  pose: {head_tilt: -0.1, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: 0.5, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: -0.5}
- beat: 12.125
  pose: {head_tilt: -0.1, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: 0.5, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: -0.5}
- beat: 12.875
  pose: {head_tilt: 0.025, l_elbow: 0.3, l_shoulder_pitch: 2.2, l_shoulder_roll: -0.1, r_elbow: 0.3, r_shoulder_pitch: 2.2, r_shoulder_roll: 0.1}
- beat: 13.125
  pose: {head_tilt: 0.025, l_elbow: 0.3, l_shoulder_pitch: 2.2, l_shoulder_roll: -0.1, r_elbow: 0.3, r_shoulder_pitch: 2.2, r_shoulder_roll: 0.1}
- beat: 13.875
  pose: {head_tilt: 0.15, l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: 0.5, r_ankle_roll: 0.12, r_elbow: 0.3, r_hip_roll: -0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: -0.5}
- beat: 14.125
  pose: {head_tilt: 0.15, l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: 0.5, r_ankle_roll: 0.12, r_elbow: 0.3, r_hip_roll: -0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: -0.5}
- beat: 14.875
  pose: {head_tilt: 0.275, l_elbow: 0.3, l_shoulder_pitch: 2.2, l_shoulder_roll: -0.1, r_elbow: 0.3, r_shoulder_pitch: 2.2, r_shoulder_roll: 0.1}
- beat: 15.125
  pose: {head_tilt: 0.275, l_elbow: 0.3, l_shoulder_pitch: 2.2, l_shoulder_roll: -0.1, r_elbow: 0.3, r_shoulder_pitch: 2.2, r_shoulder_roll: 0.1}
- beat: 15.875
  pose: {head_tilt: 0.4, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: 0.5, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: -0.5}
- beat: 16
  pose: {head_tilt: 0.4, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: 0.5, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: -0.5}
