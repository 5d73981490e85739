# composed by motion_library.choreography; edit freely
name: groove_mix
beats: 16
tempo_bpm: 104
description: arms arm_swing then shoulder_bounce, legs sway_bounce, head turn
tags: [mix, sway]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_pan: 0.5, l_ankle_pitch: 0.49, l_ankle_roll: -0.11, l_elbow: 0.79, l_hip_pitch: 0.49, l_hip_roll: 0.11, l_knee: 0.98, l_shoulder_pitch: 0.564, l_shoulder_roll: 0.247, r_ankle_pitch: 0.49,
    r_ankle_roll: -0.11, r_elbow: 0.79, r_hip_pitch: 0.49, r_hip_roll: 0.11, r_knee: 0.98, r_shoulder_pitch: -0.279, r_shoulder_roll: -0.247}
- beat: 0.125
  pose: {head_pan: 0.5, l_ankle_pitch: 0.49, l_ankle_roll: -0.11, l_elbow: 0.79, l_hip_pitch: 0.49, l_hip_roll: 0.11, l_knee: 0.98, l_shoulder_pitch: 0.564, l_shoulder_roll: 0.247, r_ankle_pitch: 0.49,
    r_ankle_roll: -0.11, r_elbow: 0.79, r_hip_pitch: 0.49, r_hip_roll: 0.11, r_knee: 0.98, r_shoulder_pitch: -0.279, r_shoulder_roll: -0.247}
- beat: 0.875
  pose: {l_ankle_pitch: 0.37, l_ankle_roll: -0.11, l_elbow: 0.79, l_hip_pitch: 0.37, l_hip_roll: 0.11, l_knee: 0.74, l_shoulder_pitch: -0.279, l_shoulder_roll: 0.247, r_ankle_pitch: 0.37, r_ankle_roll: -0.11,
    r_elbow: 0.79, r_hip_pitch: 0.37, r_hip_roll: 0.11, r_knee: 0.74, r_shoulder_pitch: 0.564, r_shoulder_roll: -0.247}
- beat: 1.125
  pose: {l_ankle_pitch: 0.37, l_ankle_roll: -0.11, l_elbow: 0.79, l_hip_pitch: 0.37, l_hip_roll: 0.11, l_knee: 0.74, l_shoulder_pitch: -0.279, l_shoulder_roll: 0.247, r_ankle_pitch: 0.37, r_ankle_roll: -0.11,
    r_elbow: 0.79, r_hip_pitch: 0.37, r_hip_roll: 0.11, r_knee: 0.74, r_shoulder_pitch: 0.564, r_shoulder_roll: -0.247}
- beat: 1.875
  pose: {head_pan: -0.5, l_ankle_pitch: 0.49, l_ankle_roll: 0.11, l_elbow: 0.79, l_hip_pitch: 0.49, l_hip_roll: -0.11, l_knee: 0.98, l_shoulder_pitch: 0.564, l_shoulder_roll: 0.247, r_ankle_pitch: 0.49,
    r_ankle_roll: 0.11, r_elbow: 0.79, r_hip_pitch: 0.49, r_hip_roll: -0.11, r_knee: 0.98, r_shoulder_pitch: -0.279, r_shoulder_roll: -0.247}
- beat: 2.125
  pose: {head_pan: -0.5, l_ankle_pitch: 0.49, l_ankle_roll: 0.11, l_elbow: 0.79, l_hip_pitch: 0.49, l_hip_roll: -0.11, l_knee: 0.98, l_shoulder_pitch: 0.564, l_shoulder_roll: 0.247, r_ankle_pitch: 0.49,
    r_ankle_roll: 0.11, r_elbow: 0.79, r_hip_pitch: 0.49, r_hip_roll: -0.11, r_knee: 0.98, r_shoulder_pitch: -0.279, r_shoulder_roll: -0.247}
- beat: 2.875
  pose: {l_ankle_pitch: 0.37, l_ankle_roll: 0.11, l_elbow: 0.79, l_hip_pitch: 0.37, l_hip_roll: -0.11, l_knee: 0.74, l_shoulder_pitch: -0.279, l_shoulder_roll: 0.247, r_ankle_pitch: 0.37, r_ankle_roll: 0.11,
    r_elbow: 0.79, r_hip_pitch: 0.37, r_hip_roll: -0.11, r_knee: 0.74, r_shoulder_pitch: 0.564, r_shoulder_roll: -0.247}
- beat: 3.125
  pose: {l_ankle_pitch: 0.37, l_ankle_roll: 0.11, l_elbow: 0.79, l_hip_pitch: 0.37, l_hip_roll: -0.11, l_knee: 0.74, l_shoulder_pitch: -0.279, l_shoulder_roll: 0.247, r_ankle_pitch: 0.37, r_ankle_roll: 0.11,
    r_elbow: 0.79, r_hip_pitch: 0.37, r_hip_roll: -0.11, r_knee: 0.74, r_shoulder_pitch: 0.564, r_shoulder_roll: -0.247}
- beat: 3.875
  pose: {head_pan: 0.5, l_ankle_pitch: 0.49, l_ankle_roll: -0.11, l_elbow: 0.79, l_hip_pitch: 0.49, l_hip_roll: 0.11, l_knee: 0.98, l_shoulder_pitch: 0.564, l_shoulder_roll: 0.247, r_ankle_pitch: 0.49,
    r_ankle_roll: -0.11, r_elbow: 0.79, r_hip_pitch: 0.49, r_hip_roll: 0.11, r_knee: 0.98, r_shoulder_pitch: -0.279, r_shoulder_roll: -0.247}
- beat: 4.125
  pose: {head_pan: 0.5, l_ankle_pitch: 0.49, l_ankle_roll: -0.11, l_elbow: 0.79, l_hip_pitch: 0.49, l_hip_roll: 0.11, l_knee: 0.98, l_shoulder_pitch: 0.564, l_shoulder_roll: 0.247, r_ankle_pitch: 0.49,
    r_ankle_roll: -0.11, r_elbow: 0.79, r_hip_pitch: 0.49, r_hip_roll: 0.11, r_knee: 0.98, r_shoulder_pitch: -0.279, r_shoulder_roll: -0.247}
- beat: 4.875
  pose: {l_ankle_pitch: 0.37, l_ankle_roll: -0.11, l_elbow: 0.79, l_hip_pitch: 0.37, l_hip_roll: 0.11, l_knee: 0.74, l_shoulder_pitch: -0.279, l_shoulder_roll: 0.247, r_ankle_pitch: 0.37, r_ankle_roll: -0.11,
    r_elbow: 0.79, r_hip_pitch: 0.37, r_hip_roll: 0.11, r_knee: 0.74, r_shoulder_pitch: 0.564, r_shoulder_roll: -0.247}
- beat: 5.125
  pose: {l_ankle_pitch: 0.37, l_ankle_roll: -0.11, l_elbow: 0.79, l_hip_pitch: 0.37, l_hip_roll: 0.11, l_knee: 0.74, l_shoulder_pitch: -0.279, l_shoulder_roll: 0.247, r_ankle_pitch: 0.37, r_ankle_roll: -0.11,
    r_elbow: 0.79, r_hip_pitch: 0.37, r_hip_roll: 0.11, r_knee: 0.74, r_shoulder_pitch: 0.564, r_shoulder_roll: -0.247}
- beat: 5.875
  pose: {head_pan: -0.5, l_ankle_pitch: 0.49, l_ankle_roll: 0.11, l_elbow: 0.79, l_hip_pitch: 0.49, l_hip_roll: -0.11, l_knee: 0.98, l_shoulder_pitch: 0.564, l_shoulder_roll: 0.247, r_ankle_pitch: 0.49,
    r_ankle_roll: 0.11, r_elbow: 0.79, r_hip_pitch: 0.49, r_hip_roll: -0.11, r_knee: 0.98, r_shoulder_pitch: -0.279, r_shoulder_roll: -0.247}
- beat: 6.125
  pose: {head_pan: -0.5, l_ankle_pitch: 0.49, l_ankle_roll: 0.11, l_elbow: 0.79, l_hip_pitch: 0.49, l_hip_roll: -0.11, l_knee: 0.98, l_shoulder_pitch: 0.564, l_shoulder_roll: 0.247, r_ankle_pitch: 0.49,
    r_ankle_roll: 0.11, r_elbow: 0.79, r_hip_pitch: 0.49, r_hip_roll: -0.11, r_knee: 0.98, r_shoulder_pitch: -0.279, r_shoulder_roll: -0.247}
- beat: 6.875
  pose: {l_ankle_pitch: 0.37, l_ankle_roll: 0.11, l_elbow: 0.79, l_hip_pitch: 0.37, l_hip_roll: -0.11, l_knee: 0.74, l_shoulder_pitch: -0.279, l_shoulder_roll: 0.247, r_ankle_pitch: 0.37, r_ankle_roll: 0.11,
    r_elbow: 0.79, r_hip_pitch: 0.37, r_hip_roll: -0.11, r_knee: 0.74, r_shoulder_pitch: 0.564, r_shoulder_roll: -0.247}
- beat: 7.125
  pose: {l_ankle_pitch: 0.37, l_ankle_roll: 0.11, l_elbow: 0.79, l_hip_pitch: 0.37, l_hip_roll: -0.11, l_knee: 0.74, l_shoulder_pitch: -0.279, l_shoulder_roll: 0.247, r_ankle_pitch: 0.37, r_ankle_roll: 0.11,
    r_elbow: 0.79, r_hip_pitch: 0.37, r_hip_roll: -0.11, r_knee: 0.74, r_shoulder_pitch: 0.564, r_shoulder_roll: -0.247}
- beat: 7.875
  pose: {head_pan: 0.5, l_ankle_pitch: 0.49, l_ankle_roll: -0.11, l_elbow: 1.331, l_hip_pitch: 0.49, l_hip_roll: 0.11, l_knee: 0.98, l_shoulder_pitch: 0.263, l_shoulder_roll: 0.488, r_ankle_pitch: 0.49,
    r_ankle_roll: -0.11, r_elbow: 1.331, r_hip_pitch: 0.49, r_hip_roll: 0.11, r_knee: 0.98, r_shoulder_pitch: 0.263, r_shoulder_roll: -0.488}
- beat: 8.125
  pose: {head_pan: 0.5, l_ankle_pitch: 0.49, l_ankle_roll: -0.11, l_elbow: 1.331, l_hip_pitch: 0.49, l_hip_roll: 0.11, l_knee: 0.98, l_shoulder_pitch: 0.263, l_shoulder_roll: 0.488, r_ankle_pitch: 0.49,
    r_ankle_roll: -0.11, r_elbow: 1.331, r_hip_pitch: 0.49, r_hip_roll: 0.11, r_knee: 0.98, r_shoulder_pitch: 0.263, r_shoulder_roll: -0.488}
- beat: 8.875
  pose: {l_ankle_pitch: 0.37, l_ankle_roll: -0.11, l_elbow: 1.331, l_hip_pitch: 0.37, l_hip_roll: 0.11, l_knee: 0.74, l_shoulder_pitch: 0.263, l_shoulder_roll: 0.247, r_ankle_pitch: 0.37, r_ankle_roll: -0.11,
    r_elbow: 1.331, r_hip_pitch: 0.37, r_hip_roll: 0.11, r_knee: 0.74, r_shoulder_pitch: 0.263, r_shoulder_roll: -0.247}
- beat: 9.125
  pose: {l_ankle_pitch: 0.37, l_ankle_roll: -0.11, l_elbow: 1.331, l_hip_pitch: 0.37, l_hip_roll: 0.11, l_knee: 0.74, l_shoulder_pitch: 0.263, l_shoulder_roll: 0.247, r_ankle_pitch: 0.37, r_ankle_roll: -0.11,
    r_elbow: 1.331, r_hip_pitch: 0.37, r_hip_roll: 0.11, r_knee: 0.74, r_shoulder_pitch: 0.263, r_shoulder_roll: -0.247}
- beat: 9.875
  pose: {head_pan: -0.5, l_ankle_pitch: 0.49, l_ankle_roll: 0.11, l_elbow: 1.331, l_hip_pitch: 0.49, l_hip_roll: -0.11, l_knee: 0.98, l_shoulder_pitch: 0.263, l_shoulder_roll: 0.488, r_ankle_pitch: 0.49,
    r_ankle_roll: 0.11, r_elbow: 1.331, r_hip_pitch: 0.49, r_hip_roll: -0.11, r_knee: 0.98, r_shoulder_pitch: 0.263, r_shoulder_roll: -0.488}
- beat: 10.125
  pose: {head_pan: -0.5, l_ankle_pitch: 0.49, l_ankle_roll: 0.11, l_elbow: 1.331, l_hip_pitch: 0.49, l_hip_roll: -0.11, l_knee: 0.98, l_shoulder_pitch: 0.263, l_shoulder_roll: 0.488, r_ankle_pitch: 0.49,
    r_ankle_roll: 0.11, r_elbow: 1.331, r_hip_pitch: 0.49, r_hip_roll: -0.11, r_knee: 0.98, r_shoulder_pitch: 0.263, r_shoulder_roll: -0.488}
- beat: 10.875
  pose: {l_ankle_pitch: 0.37, l_ankle_roll: 0.11, l_elbow: 1.331, l_hip_pitch: 0.37, l_hip_roll: -0.11, l_knee: 0.74, l_shoulder_pitch: 0.263, l_shoulder_roll: 0.247, r_ankle_pitch: 0.37, r_ankle_roll: 0.11,
    r_elbow: 1.331, r_hip_pitch: 0.37, r_hip_roll: -0.11, r_knee: 0.74, r_shoulder_pitch: 0.263, r_shoulder_roll: -0.247}
- beat: 11.125
  pose: {l_ankle_pitch: 0.37, l_ankle_roll: 0.11, l_elbow: 1.331, l_hip_pitch: 0.37, l_hip_roll: -0.11, l_knee: 0.74, l_shoulder_pitch: 0.263, l_shoulder_roll: 0.247, r_ankle_pitch: 0.37, r_ankle_roll: 0.11,
    r_elbow: 1.331, r_hip_pitch: 0.37, r_hip_roll: -0.11, r_knee: 0.74, r_shoulder_pitch: 0.263, r_shoulder_roll: -0.247}
- beat: 11.875
  pose: {head_pan: 0.5, l_ankle_pitch: 0.49, l_ankle_roll: -0.11, l_elbow: 1.331, l_hip_pitch: 0.49, l_hip_roll: 0.11, l_knee: 0.98, l_shoulder_pitch: 0.263, l_shoulder_roll: 0.488, r_ankle_pitch: 0.49,
    r_ankle_roll: -0.11, r_elbow: 1.331, r_hip_pitch: 0.49, r_hip_roll: 0.11, r_knee: 0.98, r_shoulder_pitch: 0.263, r_shoulder_roll: -0.488}
- beat: 12.125
  pose: {head_pan: 0.5, l_ankle_pitch: 0.49, l_ankle_roll: -0.11, l_elbow: 1.331, l_hip_pitch: 0.49, l_hip_roll: 0.11, l_knee: 0.98, l_shoulder_pitch: 0.263, l_shoulder_roll: 0.488, r_ankle_pitch: 0.49,
    r_ankle_roll: -0.11, r_elbow: 1.331, r_hip_pitch: 0.49, r_hip_roll: 0.11, r_knee: 0.98, r_shoulder_pitch: 0.263, r_shoulder_roll: -0.488}
- beat: 12.875
  pose: {l_ankle_pitch: 0.37, l_ankle_roll: -0.11, l_elbow: 1.331, l_hip_pitch: 0.37, l_hip_roll: 0.11, l_knee: 0.74, l_shoulder_pitch: 0.263, l_shoulder_roll: 0.247, r_ankle_pitch: 0.37, r_ankle_roll: -0.11,
    r_elbow: 1.331, r_hip_pitch: 0.37, r_hip_roll: 0.11, r_knee: 0.74, r_shoulder_pitch: 0.263, r_shoulder_roll: -0.247}
- beat: 13.125
  pose: {l_ankle_pitch: 0.37, l_ankle_roll: -0.11, l_elbow: 1.331, l_hip_pitch: 0.37, l_hip_roll: 0.11, l_knee: 0.74, l_shoulder_pitch: 0.263, l_shoulder_roll: 0.247, r_ankle_pitch: 0.37, r_ankle_roll: -0.11,
    r_elbow: 1.331, r_hip_pitch: 0.37, r_hip_roll: 0.11, r_knee: 0.74, r_shoulder_pitch: 0.263, r_shoulder_roll: -0.247}
- beat: 13.875
  pose: {head_pan: -0.5, l_ankle_pitch: 0.49, l_ankle_roll: 0.11, l_elbow: 1.331, l_hip_pitch: 0.49, l_hip_roll: -0.11, l_knee: 0.98, l_shoulder_pitch: 0.263, l_shoulder_roll: 0.488, r_ankle_pitch: 0.49,
    r_ankle_roll: 0.11, r_elbow: 1.331, r_hip_pitch: 0.49, r_hip_roll: -0.11, r_knee: 0.98, r_shoulder_pitch: 0.263, r_shoulder_roll: -0.488}
- beat: 14.125
  pose: {head_pan: -0.5, l_ankle_pitch: 0.49, l_ankle_roll: 0.11, l_elbow: 1.331, l_hip_pitch: 0.49, l_hip_roll: -0.11, l_knee: 0.98, l_shoulder_pitch: 0.263, l_shoulder_roll: 0.488, r_ankle_pitch: 0.49,
    r_ankle_roll: 0.11, r_elbow: 1.331, r_hip_pitch: 0.49, r_hip_roll: -0.11, r_knee: 0.98, r_shoulder_pitch: 0.263, r_shoulder_roll: -0.488}
- beat: 14.875
  pose: {l_ankle_pitch: 0.37, l_ankle_roll: 0.11, l_elbow: 1.331, l_hip_pitch: 0.37, l_hip_roll: -0.11, l_knee: 0.74, l_shoulder_pitch: 0.263, l_shoulder_roll: 0.247, r_ankle_pitch: 0.37, r_ankle_roll: 0.11,
    r_elbow: 1.331, r_hip_pitch: 0.37, r_hip_roll: -0.11, r_knee: 0.74, r_shoulder_pitch: 0.263, r_shoulder_roll: -0.247}
- beat: 15.125
  pose: {l_ankle_pitch: 0.37, l_ankle_roll: 0.11, l_elbow: 1.331, l_hip_pitch: 0.37, l_hip_roll: -0.11, l_knee: 0.74, l_shoulder_pitch: 0.263, l_shoulder_roll: 0.247, r_ankle_pitch: 0.37, r_ankle_roll: 0.11,
    r_elbow: 1.331, r_hip_pitch: 0.37, r_hip_roll: -0.11, r_knee: 0.74, r_shoulder_pitch: 0.263, r_shoulder_roll: -0.247}
- beat: 15.875
  pose: {head_pan: 0.5, l_ankle_pitch: 0.49, l_ankle_roll: -0.11, l_elbow: 1.331, l_hip_pitch: 0.49, l_hip_roll: 0.11, l_knee: 0.98, l_shoulder_pitch: 0.263, l_shoulder_roll: 0.488, r_ankle_pitch: 0.49,
    r_ankle_roll: -0.11, r_elbow: 1.331, r_hip_pitch: 0.49, r_hip_roll: 0.11, r_knee: 0.98, r_shoulder_pitch: 0.263, r_shoulder_roll: -0.488}
- beat: 16
  pose: {head_pan: 0.5, l_ankle_pitch: 0.49, l_ankle_roll: -0.11, l_elbow: 1.331, l_hip_pitch: 0.49, l_hip_roll: 0.11, l_knee: 0.98, l_shoulder_pitch: 0.263, l_shoulder_roll: 0.488, r_ankle_pitch: 0.49,
    r_ankle_roll: -0.11, r_elbow: 1.331, r_hip_pitch: 0.49, r_hip_roll: 0.11, r_knee: 0.98, r_shoulder_pitch: 0.263, r_shoulder_roll: -0.488}
