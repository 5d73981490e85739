# composed by motion_library.choreography; edit freely
name: wave_sway
beats: 16
tempo_bpm: 104
description: arms wave_high then wave_both, legs sway, head turn
tags: [arms, wave, sway]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.499, l_hip_roll: 0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.278, r_ankle_roll: -0.12, r_elbow: 0.58, r_hip_roll: 0.12, r_shoulder_pitch: 0.045,
    r_shoulder_roll: -0.687}
- beat: 1
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 1.076, l_hip_roll: 0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.278, r_ankle_roll: -0.12, r_elbow: 0.58, r_hip_roll: 0.12, r_shoulder_pitch: 0.045,
    r_shoulder_roll: -0.687}
- beat: 2
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.499, l_hip_roll: -0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.278, r_ankle_roll: 0.12, r_elbow: 0.58, r_hip_roll: -0.12, r_shoulder_pitch: 0.045,
    r_shoulder_roll: -0.687}
- beat: 3
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 1.076, l_hip_roll: -0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.278, r_ankle_roll: 0.12, r_elbow: 0.58, r_hip_roll: -0.12, r_shoulder_pitch: 0.045,
    r_shoulder_roll: -0.687}
- beat: 4
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.499, l_hip_roll: 0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.278, r_ankle_roll: -0.12, r_elbow: 0.58, r_hip_roll: 0.12, r_shoulder_pitch: 0.045,
    r_shoulder_roll: -0.687}
- beat: 5
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 1.076, l_hip_roll: 0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.278, r_ankle_roll: -0.12, r_elbow: 0.58, r_hip_roll: 0.12, r_shoulder_pitch: 0.045,
    r_shoulder_roll: -0.687}
- beat: 6
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.499, l_hip_roll: -0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.278, r_ankle_roll: 0.12, r_elbow: 0.58, r_hip_roll: -0.12, r_shoulder_pitch: 0.045,
    r_shoulder_roll: -0.687}
- beat: 7
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 1.076, l_hip_roll: -0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.278, r_ankle_roll: 0.12, r_elbow: 0.58, r_hip_roll: -0.12, r_shoulder_pitch: 0.045,
    r_shoulder_roll: -0.687}
- beat: 8
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.499, l_hip_roll: 0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.22, r_ankle_roll: -0.12, r_elbow: 1.041, r_hip_roll: 0.12, r_shoulder_pitch: 0.16,
    r_shoulder_roll: -1.811}
- beat: 9
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 1.076, l_hip_roll: 0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.22, r_ankle_roll: -0.12, r_elbow: 0.465, r_hip_roll: 0.12, r_shoulder_pitch: 0.16,
    r_shoulder_roll: -1.811}
- beat: 10
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.499, l_hip_roll: -0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.22, r_ankle_roll: 0.12, r_elbow: 1.041, r_hip_roll: -0.12, r_shoulder_pitch: 0.16,
    r_shoulder_roll: -1.811}
- beat: 11
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 1.076, l_hip_roll: -0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.22, r_ankle_roll: 0.12, r_elbow: 0.465, r_hip_roll: -0.12, r_shoulder_pitch: 0.16,
    r_shoulder_roll: -1.811}
- beat: 12
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.499, l_hip_roll: 0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.22, r_ankle_roll: -0.12, r_elbow: 1.041, r_hip_roll: 0.12, r_shoulder_pitch: 0.16,
    r_shoulder_roll: -1.811}
- beat: 13
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 1.076, l_hip_roll: 0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.22, r_ankle_roll: -0.12, r_elbow: 0.465, r_hip_roll: 0.12, r_shoulder_pitch: 0.16,
    r_shoulder_roll: -1.811}
- beat: 14
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.499, l_hip_roll: -0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.22, r_ankle_roll: 0.12, r_elbow: 1.041, r_hip_roll: -0.12, r_shoulder_pitch: 0.16,
    r_shoulder_roll: -1.811}
- beat: 15
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 1.076, l_hip_roll: -0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.22, r_ankle_roll: 0.12, r_elbow: 0.465, r_hip_roll: -0.12, r_shoulder_pitch: 0.16,
    r_shoulder_roll: -1.811}
- beat: 16
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.499, l_hip_roll: 0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.22, r_ankle_roll: -0.12, r_elbow: 1.041, r_hip_roll: 0.12, r_shoulder_pitch: 0.16,
    r_shoulder_roll: -1.811}
