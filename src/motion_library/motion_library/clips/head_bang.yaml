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
- beat: 1
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 2
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_hip_pitch: 0.55, l_knee: 1.1, r_ankle_pitch: 0.55, r_hip_pitch: 0.55, r_knee: 1.1}
- beat: 3
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 4
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_hip_pitch: 0.55, l_knee: 1.1, r_ankle_pitch: 0.55, r_hip_pitch: 0.55, r_knee: 1.1}
- beat: 5
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 6
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_hip_pitch: 0.55, l_knee: 1.1, r_ankle_pitch: 0.55, r_hip_pitch: 0.55, r_knee: 1.1}
- beat: 7
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 8
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_hip_pitch: 0.55, l_knee: 1.1, r_ankle_pitch: 0.55, r_hip_pitch: 0.55, r_knee: 1.1}
- beat: 9
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 10
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_hip_pitch: 0.55, l_knee: 1.1, r_ankle_pitch: 0.55, r_hip_pitch: 0.55, r_knee: 1.1}
- beat: 11
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 12
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_hip_pitch: 0.55, l_knee: 1.1, r_ankle_pitch: 0.55, r_hip_pitch: 0.55, r_knee: 1.1}
- beat: 13
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 14
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_hip_pitch: 0.55, l_knee: 1.1, r_ankle_pitch: 0.55, r_hip_pitch: 0.55, r_knee: 1.1}
- beat: 15
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 16
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_hip_pitch: 0.55, l_knee: 1.1, r_ankle_pitch: 0.55, r_hip_pitch: 0.55, r_knee: 1.1}
