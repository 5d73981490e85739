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
- beat: 1
  pose: {head_tilt: 0.4, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: -0.1, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: 0.1}
- beat: 2
  pose: {head_tilt: 0.4, l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: 0.5, r_ankle_roll: 0.12, r_elbow: 0.3, r_hip_roll: -0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: -0.5}
- beat: 3
  pose: {head_tilt: 0.4, l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: -0.1, r_ankle_roll: 0.12, r_elbow: 0.3, r_hip_roll: -0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: 0.1}
- beat: 4
  pose: {head_tilt: -0.1, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: 0.5, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: -0.5}
- beat: 5
  pose: {head_tilt: -0.1, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: -0.1, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: 0.1}
- beat: 6
  pose: {head_tilt: -0.1, l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: 0.5, r_ankle_roll: 0.12, r_elbow: 0.3, r_hip_roll: -0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: -0.5}
- beat: 7
  pose: {head_tilt: -0.1, l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: -0.1, r_ankle_roll: 0.12, r_elbow: 0.3, r_hip_roll: -0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: 0.1}
- beat: 8
  pose: {head_tilt: 0.4, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: 0.5, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: -0.5}
- beat: 9
  pose: {head_tilt: 0.4, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: -0.1, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: 0.1}
- beat: 10
  pose: {head_tilt: 0.4, l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: 0.5, r_ankle_roll: 0.12, r_elbow: 0.3, r_hip_roll: -0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: -0.5}
- beat: 11
  pose: {head_tilt: 0.4, l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: -0.1, r_ankle_roll: 0.12, r_elbow: 0.3, r_hip_roll: -0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: 0.1}
- beat: 12
  pose: {head_tilt: -0.1, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: 0.5, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: -0.5}
- beat: 13
  pose: {head_tilt: -0.1, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: -0.1, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: 0.1}
- beat: 14
  pose: {head_tilt: -0.1, l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: 0.5, r_ankle_roll: 0.12, r_elbow: 0.3, r_hip_roll: -0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: -0.5}
- beat: 15
  pose: {head_tilt: -0.1, l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: -0.1, r_ankle_roll: 0.12, r_elbow: 0.3, r_hip_roll: -0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: 0.1}
- beat: 16
  pose: {head_tilt: 0.4, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 2.2, l_shoulder_roll: 0.5, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: 2.2, r_shoulder_roll: -0.5}
