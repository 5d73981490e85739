# composed by motion_library.choreography; edit freely
name: punch_sway
beats: 16
tempo_bpm: 100
description: arms punch_alt then punch_alt, legs sway, head turn
tags: [arms, punch, sway]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.461, l_hip_roll: 0.12, l_shoulder_pitch: 1.192, l_shoulder_roll: 0.1, r_ankle_roll: -0.12, r_elbow: 1.389, r_hip_roll: 0.12, r_shoulder_pitch: 0.608,
    r_shoulder_roll: -0.1}
- beat: 1
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 1.338, l_hip_roll: 0.12, l_shoulder_pitch: 0.641, l_shoulder_roll: 0.1, r_ankle_roll: -0.12, r_elbow: 0.512, r_hip_roll: 0.12, r_shoulder_pitch: 1.159,
    r_shoulder_roll: -0.1}
- beat: 2
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.461, l_hip_roll: -0.12, l_shoulder_pitch: 1.192, l_shoulder_roll: 0.1, r_ankle_roll: 0.12, r_elbow: 1.389, r_hip_roll: -0.12, r_shoulder_pitch: 0.608,
    r_shoulder_roll: -0.1}
- beat: 3
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 1.338, l_hip_roll: -0.12, l_shoulder_pitch: 0.641, l_shoulder_roll: 0.1, r_ankle_roll: 0.12, r_elbow: 0.512, r_hip_roll: -0.12, r_shoulder_pitch: 1.159,
    r_shoulder_roll: -0.1}
- beat: 4
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.461, l_hip_roll: 0.12, l_shoulder_pitch: 1.192, l_shoulder_roll: 0.1, r_ankle_roll: -0.12, r_elbow: 1.389, r_hip_roll: 0.12, r_shoulder_pitch: 0.608,
    r_shoulder_roll: -0.1}
- beat: 5
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 1.338, l_hip_roll: 0.12, l_shoulder_pitch: 0.641, l_shoulder_roll: 0.1, r_ankle_roll: -0.12, r_elbow: 0.512, r_hip_roll: 0.12, r_shoulder_pitch: 1.159,
    r_shoulder_roll: -0.1}
- beat: 6
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.461, l_hip_roll: -0.12, l_shoulder_pitch: 1.192, l_shoulder_roll: 0.1, r_ankle_roll: 0.12, r_elbow: 1.389, r_hip_roll: -0.12, r_shoulder_pitch: 0.608,
    r_shoulder_roll: -0.1}
- beat: 7
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 1.338, l_hip_roll: -0.12, l_shoulder_pitch: 0.641, l_shoulder_roll: 0.1, r_ankle_roll: 0.12, r_elbow: 0.512, r_hip_roll: -0.12, r_shoulder_pitch: 1.159,
    r_shoulder_roll: -0.1}
- beat: 8
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.461, l_hip_roll: 0.12, l_shoulder_pitch: 1.192, l_shoulder_roll: 0.1, r_ankle_roll: -0.12, r_elbow: 1.389, r_hip_roll: 0.12, r_shoulder_pitch: 0.608,
    r_shoulder_roll: -0.1}
- beat: 9
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 1.338, l_hip_roll: 0.12, l_shoulder_pitch: 0.641, l_shoulder_roll: 0.1, r_ankle_roll: -0.12, r_elbow: 0.512, r_hip_roll: 0.12, r_shoulder_pitch: 1.159,
    r_shoulder_roll: -0.1}
- beat: 10
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.461, l_hip_roll: -0.12, l_shoulder_pitch: 1.192, l_shoulder_roll: 0.1, r_ankle_roll: 0.12, r_elbow: 1.389, r_hip_roll: -0.12, r_shoulder_pitch: 0.608,
    r_shoulder_roll: -0.1}
- beat: 11
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 1.338, l_hip_roll: -0.12, l_shoulder_pitch: 0.641, l_shoulder_roll: 0.1, r_ankle_roll: 0.12, r_elbow: 0.512, r_hip_roll: -0.12, r_shoulder_pitch: 1.159,
    r_shoulder_roll: -0.1}
- beat: 12
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.461, l_hip_roll: 0.12, l_shoulder_pitch: 1.192, l_shoulder_roll: 0.1, r_ankle_roll: -0.12, r_elbow: 1.389, r_hip_roll: 0.12, r_shoulder_pitch: 0.608,
    r_shoulder_roll: -0.1}
- beat: 13
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 1.338, l_hip_roll: 0.12, l_shoulder_pitch: 0.641, l_shoulder_roll: 0.1, r_ankle_roll: -0.12, r_elbow: 0.512, r_hip_roll: 0.12, r_shoulder_pitch: 1.159,
    r_shoulder_roll: -0.1}
- beat: 14
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.461, l_hip_roll: -0.12, l_shoulder_pitch: 1.192, l_shoulder_roll: 0.1, r_ankle_roll: 0.12, r_elbow: 1.389, r_hip_roll: -0.12, r_shoulder_pitch: 0.608,
    r_shoulder_roll: -0.1}
- beat: 15
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 1.338, l_hip_roll: -0.12, l_shoulder_pitch: 0.641, l_shoulder_roll: 0.1, r_ankle_roll: 0.12, r_elbow: 0.512, r_hip_roll: -0.12, r_shoulder_pitch: 1.159,
    r_shoulder_roll: -0.1}
- beat: 16
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.461, l_hip_roll: 0.12, l_shoulder_pitch: 1.192, l_shoulder_roll: 0.1, r_ankle_roll: -0.12, r_elbow: 1.389, r_hip_roll: 0.12, r_shoulder_pitch: 0.608,
    r_shoulder_roll: -0.1}
