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
- beat: 0.125
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.461, l_hip_roll: 0.12, l_shoulder_pitch: 1.192, l_shoulder_roll: 0.1, r_ankle_roll: -0.12, r_elbow: 1.389, r_hip_roll: 0.12, r_shoulder_pitch: 0.608,
    r_shoulder_roll: -0.1}
- beat: 0.875
  pose: {l_elbow: 1.338, l_shoulder_pitch: 0.641, l_shoulder_roll: 0.1, r_elbow: 0.512, r_shoulder_pitch: 1.159, r_shoulder_roll: -0.1}
- beat: 1.125
  pose: {l_elbow: 1.338, l_shoulder_pitch: 0.641, l_shoulder_roll: 0.1, r_elbow: 0.512, r_shoulder_pitch: 1.159, r_shoulder_roll: -0.1}
- beat: 1.875
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.461, l_hip_roll: -0.12, l_shoulder_pitch: 1.192, l_shoulder_roll: 0.1, r_ankle_roll: 0.12, r_elbow: 1.389, r_hip_roll: -0.12, r_shoulder_pitch: 0.608,
    r_shoulder_roll: -0.1}
- beat: 2.125
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.461, l_hip_roll: -0.12, l_shoulder_pitch: 1.192, l_shoulder_roll: 0.1, r_ankle_roll: 0.12, r_elbow: 1.389, r_hip_roll: -0.12, r_shoulder_pitch: 0.608,
    r_shoulder_roll: -0.1}
- beat: 2.875
  pose: {l_elbow: 1.338, l_shoulder_pitch: 0.641, l_shoulder_roll: 0.1, r_elbow: 0.512, r_shoulder_pitch: 1.159, r_shoulder_roll: -0.1}
- beat: 3.125
  pose: {l_elbow: 1.338, l_shoulder_pitch: 0.641, l_shoulder_roll: 0.1, r_elbow: 0.512, r_shoulder_pitch: 1.159, r_shoulder_roll: -0.1}
- beat: 3.875
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.461, l_hip_roll: 0.12, l_shoulder_pitch: 1.192, l_shoulder_roll: 0.1, r_ankle_roll: -0.12, r_elbow: 1.389, r_hip_roll: 0.12, r_shoulder_pitch: 0.608,
    r_shoulder_roll: -0.1}
- beat: 4.125
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.461, l_hip_roll: 0.12, l_shoulder_pitch: 1.192, l_shoulder_roll: 0.1, r_ankle_roll: -0.12, r_elbow: 1.389, r_hip_roll: 0.12, r_shoulder_pitch: 0.608,
    r_shoulder_roll: -0.1}
- beat: 4.875
  pose: {l_elbow: 1.338, l_shoulder_pitch: 0.641, l_shoulder_roll: 0.1, r_elbow: 0.512, r_shoulder_pitch: 1.159, r_shoulder_roll: -0.1}
- beat: 5.125
  pose: {l_elbow: 1.338, l_shoulder_pitch: 0.641, l_shoulder_roll: 0.1, r_elbow: 0.512, r_shoulder_pitch: 1.159, r_shoulder_roll: -0.1}
- beat: 5.875
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.461, l_hip_roll: -0.12, l_shoulder_pitch: 1.192, l_shoulder_roll: 0.1, r_ankle_roll: 0.12, r_elbow: 1.389, r_hip_roll: -0.12, r_shoulder_pitch: 0.608,
    r_shoulder_roll: -0.1}
- beat: 6.125
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.461, l_hip_roll: -0.12, l_shoulder_pitch: 1.192, l_shoulder_roll: 0.1, r_ankle_roll: 0.12, r_elbow: 1.389, r_hip_roll: -0.12, r_shoulder_pitch: 0.608,
    r_shoulder_roll: -0.1}
- beat: 6.875
  pose: {l_elbow: 1.338, l_shoulder_pitch: 0.641, l_shoulder_roll: 0.1, r_elbow: 0.512, r_shoulder_pitch: 1.159, r_shoulder_roll: -0.1}
- beat: 7.125
  pose: {l_elbow: 1.338, l_shoulder_pitch: 0.641, l_shoulder_roll: 0.1, r_elbow: 0.512, r_shoulder_pitch: 1.159, r_shoulder_roll: -0.1}
- beat: 7.875
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.461, l_hip_roll: 0.12, l_shoulder_pitch: 1.192, l_shoulder_roll: 0.1, r_ankle_roll: -0.12, r_elbow: 1.389, r_hip_roll: 0.12, r_shoulder_pitch: 0.608,
    r_shoulder_roll: -0.1}
- beat: 8.125
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.461, l_hip_roll: 0.12, l_shoulder_pitch: 1.192, l_shoulder_roll: 0.1, r_ankle_roll: -0.12, r_elbow: 1.389, r_hip_roll: 0.12, r_shoulder_pitch: 0.608,
    r_shoulder_roll: -0.1}
- beat: 8.875
  pose: {l_elbow: 1.338, l_shoulder_pitch: 0.641, l_shoulder_roll: 0.1, r_elbow: 0.512, r_shoulder_pitch: 1.159, r_shoulder_roll: -0.1}
- beat: 9.125
  pose: {l_elbow: 1.338, l_shoulder_pitch: 0.641, l_shoulder_roll: 0.1, r_elbow: 0.512, r_shoulder_pitch: 1.159, r_shoulder_roll: -0.1}
- beat: 9.875
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.461, l_hip_roll: -0.12, l_shoulder_pitch: 1.192, l_shoulder_roll: 0.1, r_ankle_roll: 0.12, r_elbow: 1.389, r_hip_roll: -0.12, r_shoulder_pitch: 0.608,
    r_shoulder_roll: -0.1}
- beat: 10.125
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.461, l_hip_roll: -0.12, l_shoulder_pitch: 1.192, l_shoulder_roll: 0.1, r_ankle_roll: 0.12, r_elbow: 1.389, r_hip_roll: -0.12, r_shoulder_pitch: 0.608,
    r_shoulder_roll: -0.1}
- beat: 10.875
  pose: {l_elbow: 1.338, l_shoulder_pitch: 0.641, l_shoulder_roll: 0.1, r_elbow: 0.512, r_shoulder_pitch: 1.159, r_shoulder_roll: -0.1}
- beat: 11.125
  pose: {l_elbow: 1.338, l_shoulder_pitch: 0.641, l_shoulder_roll: 0.1, r_elbow: 0.512, r_shoulder_pitch: 1.159, r_shoulder_roll: -0.1}
- beat: 11.875
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.461, l_hip_roll: 0.12, l_shoulder_pitch: 1.192, l_shoulder_roll: 0.1, r_ankle_roll: -0.12, r_elbow: 1.389, r_hip_roll: 0.12, r_shoulder_pitch: 0.608,
    r_shoulder_roll: -0.1}
- beat: 12.125
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.461, l_hip_roll: 0.12, l_shoulder_pitch: 1.192, l_shoulder_roll: 0.1, r_ankle_roll: -0.12, r_elbow: 1.389, r_hip_roll: 0.12, r_shoulder_pitch: 0.608,
    r_shoulder_roll: -0.1}
- beat: 12.875
  pose: {l_elbow: 1.338, l_shoulder_pitch: 0.641, l_shoulder_roll: 0.1, r_elbow: 0.512, r_shoulder_pitch: 1.159, r_shoulder_roll: -0.1}
- beat: 13.125
  pose: {l_elbow: 1.338, l_shoulder_pitch: 0.641, l_shoulder_roll: 0.1, r_elbow: 0.512, r_shoulder_pitch: 1.159, r_shoulder_roll: -0.1}
- beat: 13.875
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.461, l_hip_roll: -0.12, l_shoulder_pitch: 1.192, l_shoulder_roll: 0.1, r_ankle_roll: 0.12, r_elbow: 1.389, r_hip_roll: -0.12, r_shoulder_pitch: 0.608,
    r_shoulder_roll: -0.1}
- beat: 14.125
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.461, l_hip_roll: -0.12, l_shoulder_pitch: 1.192, l_shoulder_roll: 0.1, r_ankle_roll: 0.12, r_elbow: 1.389, r_hip_roll: -0.12, r_shoulder_pitch: 0.608,
    r_shoulder_roll: -0.1}
- beat: 14.875
  pose: {l_elbow: 1.338, l_shoulder_pitch: 0.641, l_shoulder_roll: 0.1, r_elbow: 0.512, r_shoulder_pitch: 1.159, r_shoulder_roll: -0.1}
- beat: 15.125
  pose: {l_elbow: 1.338, l_shoulder_pitch: 0.641, l_shoulder_roll: 0.1, r_elbow: 0.512, r_shoulder_pitch: 1.159, r_shoulder_roll: -0.1}
- beat: 15.875
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.461, l_hip_roll: 0.12, l_shoulder_pitch: 1.192, l_shoulder_roll: 0.1, r_ankle_roll: -0.12, r_elbow: 1.389, r_hip_roll: 0.12, r_shoulder_pitch: 0.608,
    r_shoulder_roll: -0.1}
- beat: 16
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.461, l_hip_roll: 0.12, l_shoulder_pitch: 1.192, l_shoulder_roll: 0.1, r_ankle_roll: -0.12, r_elbow: 1.389, r_hip_roll: 0.12, r_shoulder_pitch: 0.608,
    r_shoulder_roll: -0.1}
