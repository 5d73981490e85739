# composed by motion_library.choreography; edit freely
name: swim
beats: 16
tempo_bpm: 98
description: arms swim then swim, legs sway, head turn
tags: [arms, swim, sway]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 1.665, l_shoulder_roll: 0.3, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: -0.165,
    r_shoulder_roll: -0.3}
- beat: 0.125
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 1.665, l_shoulder_roll: 0.3, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: -0.165,
    r_shoulder_roll: -0.3}
- beat: 0.875
  pose: {l_elbow: 0.3, l_shoulder_pitch: 0.771, l_shoulder_roll: 0.3, r_elbow: 0.3, r_shoulder_pitch: 0.729, r_shoulder_roll: -0.3}
- beat: 1.125
  pose: {l_elbow: 0.3, l_shoulder_pitch: 0.771, l_shoulder_roll: 0.3, r_elbow: 0.3, r_shoulder_pitch: 0.729, r_shoulder_roll: -0.3}
- beat: 1.875
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: -0.123, l_shoulder_roll: 0.3, r_ankle_roll: 0.12, r_elbow: 0.3, r_hip_roll: -0.12, r_shoulder_pitch: 1.623,
    r_shoulder_roll: -0.3}
- beat: 2.125
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: -0.123, l_shoulder_roll: 0.3, r_ankle_roll: 0.12, r_elbow: 0.3, r_hip_roll: -0.12, r_shoulder_pitch: 1.623,
    r_shoulder_roll: -0.3}
- beat: 2.875
  pose: {l_elbow: 0.3, l_shoulder_pitch: 0.771, l_shoulder_roll: 0.3, r_elbow: 0.3, r_shoulder_pitch: 0.729, r_shoulder_roll: -0.3}
- beat: 3.125
  pose: {l_elbow: 0.3, l_shoulder_pitch: 0.771, l_shoulder_roll: 0.3, r_elbow: 0.3, r_shoulder_pitch: 0.729, r_shoulder_roll: -0.3}
- beat: 3.875
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 1.665, l_shoulder_roll: 0.3, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: -0.165,
    r_shoulder_roll: -0.3}
- beat: 4.125
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 1.665, l_shoulder_roll: 0.3, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: -0.165,
    r_shoulder_roll: -0.3}
- beat: 4.875
  pose: {l_elbow: 0.3, l_shoulder_pitch: 0.771, l_shoulder_roll: 0.3, r_elbow: 0.3, r_shoulder_pitch: 0.729, r_shoulder_roll: -0.3}
- beat: 5.125
  pose: {l_elbow: 0.3, l_shoulder_pitch: 0.771, l_shoulder_roll: 0.3, r_elbow: 0.3, r_shoulder_pitch: 0.729, r_shoulder_roll: -0.3}
- beat: 5.875
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: -0.123, l_shoulder_roll: 0.3, r_ankle_roll: 0.12, r_elbow: 0.3, r_hip_roll: -0.12, r_shoulder_pitch: 1.623,
    r_shoulder_roll: -0.3}
- beat: 6.125
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: -0.123, l_shoulder_roll: 0.3, r_ankle_roll: 0.12, r_elbow: 0.3, r_hip_roll: -0.12, r_shoulder_pitch: 1.623,
    r_shoulder_roll: -0.3}
- beat: 6.875
  pose: {l_elbow: 0.3, l_shoulder_pitch: 0.771, l_shoulder_roll: 0.3, r_elbow: 0.3, r_shoulder_pitch: 0.729, r_shoulder_roll: -0.3}
- beat: 7.125
  pose: {l_elbow: 0.3, l_shoulder_pitch: 0.771, l_shoulder_roll: 0.3, r_elbow: 0.3, r_shoulder_pitch: 0.729, r_shoulder_roll: -0.3}
- beat: 7.875
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 1.665, l_shoulder_roll: 0.3, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: -0.165,
    r_shoulder_roll: -0.3}
- beat: 8.125
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 1.665, l_shoulder_roll: 0.3, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: -0.165,
    r_shoulder_roll: -0.3}
- beat: 8.875
  pose: {l_elbow: 0.3, l_shoulder_pitch: 0.771, l_shoulder_roll: 0.3, r_elbow: 0.3, r_shoulder_pitch: 0.729, r_shoulder_roll: -0.3}
- beat: 9.125
  pose: {l_elbow: 0.3, l_shoulder_pitch: 0.771, l_shoulder_roll: 0.3, r_elbow: 0.3, r_shoulder_pitch: 0.729, r_shoulder_roll: -0.3}
- beat: 9.875
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: -0.123, l_shoulder_roll: 0.3, r_ankle_roll: 0.12, r_elbow: 0.3, r_hip_roll: -0.12, r_shoulder_pitch: 1.623,
    r_shoulder_roll: -0.3}
- beat: 10.125
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: -0.123, l_shoulder_roll: 0.3, r_ankle_roll: 0.12, r_elbow: 0.3, r_hip_roll: -0.12, r_shoulder_pitch: 1.623,
    r_shoulder_roll: -0.3}
- beat: 10.875
  pose: {l_elbow: 0.3, l_shoulder_pitch: 0.771, l_shoulder_roll: 0.3, r_elbow: 0.3, r_shoulder_pitch: 0.729, r_shoulder_roll: -0.3}
- beat: 11.125
  pose: {l_elbow: 0.3, l_shoulder_pitch: 0.771, l_shoulder_roll: 0.3, r_elbow: 0.3, r_shoulder_pitch: 0.729, r_shoulder_roll: -0.3}
- beat: 11.875
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 1.665, l_shoulder_roll: 0.3, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: -0.165,
    r_shoulder_roll: -0.3}
- beat: 12.125
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 1.665, l_shoulder_roll: 0.3, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: -0.165,
    r_shoulder_roll: -0.3}
- beat: 12.875
  pose: {l_elbow: 0.3, l_shoulder_pitch: 0.771, l_shoulder_roll: 0.3, r_elbow: 0.3, r_shoulder_pitch: 0.729, r_shoulder_roll: -0.3}
- beat: 13.125
  pose: {l_elbow: 0.3, l_shoulder_pitch: 0.771, l_shoulder_roll: 0.3, r_elbow: 0.3, r_shoulder_pitch: 0.729, r_shoulder_roll: -0.3}
- beat: 13.875
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: -0.123, l_shoulder_roll: 0.3, r_ankle_roll: 0.12, r_elbow: 0.3, r_hip_roll: -0.12, r_shoulder_pitch: 1.623,
    r_shoulder_roll: -0.3}
- beat: 14.125
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 0.3, l_hip_roll: -0.12, l_shoulder_pitch: -0.123, l_shoulder_roll: 0.3, r_ankle_roll: 0.12, r_elbow: 0.3, r_hip_roll: -0.12, r_shoulder_pitch: 1.623,
    r_shoulder_roll: -0.3}
- beat: 14.875
  pose: {l_elbow: 0.3, l_shoulder_pitch: 0.771, l_shoulder_roll: 0.3, r_elbow: 0.3, r_shoulder_pitch: 0.729, r_shoulder_roll: -0.3}
- beat: 15.125
  pose: {l_elbow: 0.3, l_shoulder_pitch: 0.771, l_shoulder_roll: 0.3, r_elbow: 0.3, r_shoulder_pitch: 0.729, r_shoulder_roll: -0.3}
- beat: 15.875
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 1.665, l_shoulder_roll: 0.3, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: -0.165,
    r_shoulder_roll: -0.3}
- beat: 16
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.3, l_hip_roll: 0.12, l_shoulder_pitch: 1.665, l_shoulder_roll: 0.3, r_ankle_roll: -0.12, r_elbow: 0.3, r_hip_roll: 0.12, r_shoulder_pitch: -0.165,
    r_shoulder_roll: -0.3}
