# composed by motion_library.choreography; edit freely
name: head_bang
beats: 16
tempo_bpm: 140
description: arms rest then rest, legs bounce_slow, head nod
tags: [head, bounce]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_hip_pitch: 0.55, l_knee: 1.1, r_ankle_pitch: 0.55, r_hip_pitch: 0.55, r_knee: 1.1}
- beat: 0.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_hip_pitch: 0.55, l_knee: 1.1, r_ankle_pitch: 0.55, r_hip_pitch: 0.55, r_knee: 1.1}
- beat: 0.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 1.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 1.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_hip_pitch: 0.55, l_knee: 1.1, r_ankle_pitch: 0.55, r_hip_pitch: 0.55, r_knee: 1.1}
- beat: 2.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_hip_pitch: 0.55, l_knee: 1.1, r_ankle_pitch: 0.55, r_hip_pitch: 0.55, r_knee: 1.1}
- beat: 2.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 3.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 3.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_hip_pitch: 0.55, l_knee: 1.1, r_ankle_pitch: 0.55, r_hip_pitch: 0.55, r_knee: 1.1}
- beat: 4.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_hip_pitch: 0.55, l_knee: 1.1, r_ankle_pitch: 0.55, r_hip_pitch: 0.55, r_knee: 1.1}
- beat: 4.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 5.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 5.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_hip_pitch: 0.55, l_knee: 1.1, r_ankle_pitch: 0.55, r_hip_pitch: 0.55, r_knee: 1.1}
- beat: 6.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_hip_pitch: 0.55, l_knee: 1.1, r_ankle_pitch: 0.55, r_hip_pitch: 0.55, r_knee: 1.1}
- beat: 6.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 7.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 7.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_hip_pitch: 0.55, l_knee: 1.1, r_ankle_pitch: 0.55, r_hip_pitch: 0.55, r_knee: 1.1}
- beat: 8.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_hip_pitch: 0.55, l_knee: 1.1, r_ankle_pitch: 0.55, r_hip_pitch: 0.55, r_knee: 1.1}
- beat: 8.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 9.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 9.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_hip_pitch: 0.55, l_knee: 1.1, r_ankle_pitch: 0.55, r_hip_pitch: 0.55, r_knee: 1.1}
- beat: 10.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_hip_pitch: 0.55, l_knee: 1.1, r_ankle_pitch: 0.55, r_hip_pitch: 0.55, r_knee: 1.1}
- beat: 10.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 11.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 11.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_hip_pitch: 0.55, l_knee: 1.1, r_ankle_pitch: 0.55, r_hip_pitch: 0.55, r_knee: 1.1}
- beat: 12.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_hip_pitch: 0.55, l_knee: 1.1, r_ankle_pitch: 0.55, r_hip_pitch: 0.55, r_knee: 1.1}
- beat: 12.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 13.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 13.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_hip_pitch: 0.55, l_knee: 1.1, r_ankle_pitch: 0.55, r_hip_pitch: 0.55, r_knee: 1.1}
- beat: 14.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_hip_pitch: 0.55, l_knee: 1.1, r_ankle_pitch: 0.55, r_hip_pitch: 0.55, r_knee: 1.1}
- beat: 14.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 15.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 15.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_hip_pitch: 0.55, l_knee: 1.1, r_ankle_pitch: 0.55, r_hip_pitch: 0.55, r_knee: 1.1}
- beat: 16
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_hip_pitch: 0.55, l_knee: 1.1, r_ankle_pitch: 0.55, r_hip_pitch: 0.55, r_knee: 1.1}
