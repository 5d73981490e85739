# composed by motion_library.choreography; edit freely
name: wave_sway
beats: 16
tempo_bpm: 104
description: arms wave_high then wave_both, legs sway, head turn
tags: [arms, wave, sway]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.567, l_hip_roll: 0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.27, r_ankle_roll: -0.12, r_elbow: 0.607, r_hip_roll: 0.12, r_shoulder_pitch: 0.06,
    r_shoulder_roll: -0.836}
- beat: 0.125
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.567, l_hip_roll: 0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.27, r_ankle_roll: -0.12, r_elbow: 0.607, r_hip_roll: 0.12, r_shoulder_pitch: 0.06,
    r_shoulder_roll: -0.836}
- beat: 0.875
  pose: {l_elbow: 0.999, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.27, r_elbow: 0.607, r_shoulder_pitch: 0.06, r_shoulder_roll: -0.836}
- beat: 1.125
  pose: {l_elbow: 0.999, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.27, r_elbow: 0.607, r_shoulder_pitch: 0.06, r_shoulder_roll: -0.836}
- beat: 1.875
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.567, l_hip_roll: -0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.27, r_ankle_roll: 0.12, r_elbow: 0.607, r_hip_roll: -0.12, r_shoulder_pitch: 0.06,
    r_shoulder_roll: -0.836}
- beat: 2.125
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.567, l_hip_roll: -0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.27, r_ankle_roll: 0.12, r_elbow: 0.607, r_hip_roll: -0.12, r_shoulder_pitch: 0.06,
    r_shoulder_roll: -0.836}
- beat: 2.875
  pose: {l_elbow: 0.999, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.27, r_elbow: 0.607, r_shoulder_pitch: 0.06, r_shoulder_roll: -0.836}
- beat: 3.125
  pose: {l_elbow: 0.999, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.27, r_elbow: 0.607, r_shoulder_pitch: 0.06, r_shoulder_roll: -0.836}
- beat: 3.875
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.567, l_hip_roll: 0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.27, r_ankle_roll: -0.12, r_elbow: 0.607, r_hip_roll: 0.12, r_shoulder_pitch: 0.06,
    r_shoulder_roll: -0.836}
- beat: 4.125
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.567, l_hip_roll: 0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.27, r_ankle_roll: -0.12, r_elbow: 0.607, r_hip_roll: 0.12, r_shoulder_pitch: 0.06,
    r_shoulder_roll: -0.836}
- beat: 4.875
  pose: {l_elbow: 0.999, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.27, r_elbow: 0.607, r_shoulder_pitch: 0.06, r_shoulder_roll: -0.836}
- beat: 5.125
  pose: {l_elbow: 0.999, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.27, r_elbow: 0.607, r_shoulder_pitch: 0.06, r_shoulder_roll: -0.836}
- beat: 5.875
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.567, l_hip_roll: -0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.27, r_ankle_roll: 0.12, r_elbow: 0.607, r_hip_roll: -0.12, r_shoulder_pitch: 0.06,
    r_shoulder_roll: -0.836}
- beat: 6.125
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.567, l_hip_roll: -0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.27, r_ankle_roll: 0.12, r_elbow: 0.607, r_hip_roll: -0.12, r_shoulder_pitch: 0.06,
    r_shoulder_roll: -0.836}
- beat: 6.875
  pose: {l_elbow: 0.999, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.27, r_elbow: 0.607, r_shoulder_pitch: 0.06, r_shoulder_roll: -0.836}
- beat: 7.125
  pose: {l_elbow: 0.999, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.27, r_elbow: 0.607, r_shoulder_pitch: 0.06, r_shoulder_roll: -0.836}
- beat: 7.875
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.567, l_hip_roll: 0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.227, r_ankle_roll: -0.12, r_elbow: 0.953, r_hip_roll: 0.12, r_shoulder_pitch: 0.147,
    r_shoulder_roll: -1.679}
- beat: 8.125
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.567, l_hip_roll: 0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.227, r_ankle_roll: -0.12, r_elbow: 0.953, r_hip_roll: 0.12, r_shoulder_pitch: 0.147,
    r_shoulder_roll: -1.679}
- beat: 8.875
  pose: {l_elbow: 0.999, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.227, r_elbow: 0.52, r_shoulder_pitch: 0.147, r_shoulder_roll: -1.679}
- beat: 9.125
  pose: {l_elbow: 0.999, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.227, r_elbow: 0.52, r_shoulder_pitch: 0.147, r_shoulder_roll: -1.679}
- beat: 9.875
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.567, l_hip_roll: -0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.227, r_ankle_roll: 0.12, r_elbow: 0.953, r_hip_roll: -0.12, r_shoulder_pitch: 0.147,
    r_shoulder_roll: -1.679}
- beat: 10.125
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.567, l_hip_roll: -0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.227, r_ankle_roll: 0.12, r_elbow: 0.953, r_hip_roll: -0.12, r_shoulder_pitch: 0.147,
    r_shoulder_roll: -1.679}
- beat: 10.875
  pose: {l_elbow: 0.999, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.227, r_elbow: 0.52, r_shoulder_pitch: 0.147, r_shoulder_roll: -1.679}
- beat: 11.125
  pose: {l_elbow: 0.999, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.227, r_elbow: 0.52, r_shoulder_pitch: 0.147, r_shoulder_roll: -1.679}
- beat: 11.875
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.567, l_hip_roll: 0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.227, r_ankle_roll: -0.12, r_elbow: 0.953, r_hip_roll: 0.12, r_shoulder_pitch: 0.147,
    r_shoulder_roll: -1.679}
- beat: 12.125
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.567, l_hip_roll: 0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.227, r_ankle_roll: -0.12, r_elbow: 0.953, r_hip_roll: 0.12, r_shoulder_pitch: 0.147,
    r_shoulder_roll: -1.679}
- beat: 12.875
  pose: {l_elbow: 0.999, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.227, r_elbow: 0.52, r_shoulder_pitch: 0.147, r_shoulder_roll: -1.679}
- beat: 13.125
  pose: {l_elbow: 0.999, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.227, r_elbow: 0.52, r_shoulder_pitch: 0.147, r_shoulder_roll: -1.679}
- beat: 13.875
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.567, l_hip_roll: -0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.227, r_ankle_roll: 0.12, r_elbow: 0.953, r_hip_roll: -0.12, r_shoulder_pitch: 0.147,
    r_shoulder_roll: -1.679}
- beat: 14.125
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.567, l_hip_roll: -0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.227, r_ankle_roll: 0.12, r_elbow: 0.953, r_hip_roll: -0.12, r_shoulder_pitch: 0.147,
    r_shoulder_roll: -1.679}
- beat: 14.875
  pose: {l_elbow: 0.999, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.227, r_elbow: 0.52, r_shoulder_pitch: 0.147, r_shoulder_roll: -1.679}
- beat: 15.125
  pose: {l_elbow: 0.999, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.227, r_elbow: 0.52, r_shoulder_pitch: 0.147, r_shoulder_roll: -1.679}
- beat: 15.875
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.567, l_hip_roll: 0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.227, r_ankle_roll: -0.12, r_elbow: 0.953, r_hip_roll: 0.12, r_shoulder_pitch: 0.147,
    r_shoulder_roll: -1.679}
- beat: 16
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.567, l_hip_roll: 0.12, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.227, r_ankle_roll: -0.12, r_elbow: 0.953, r_hip_roll: 0.12, r_shoulder_pitch: 0.147,
    r_shoulder_roll: -1.679}
