# composed by motion_library.choreography; edit freely
name: knee_bounce
beats: 16
tempo_bpm: 120
description: arms rest then rest, legs bounce, head still
tags: [legs, bounce]
mirrorable: false
keyframes:
- beat: 0
  pose: {l_ankle_pitch: 0.51, l_hip_pitch: 0.51, l_knee: 1.02, r_ankle_pitch: 0.51, r_hip_pitch: 0.51, r_knee: 1.02}
- beat: 0.5
  pose: {l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 1
  pose: {l_ankle_pitch: 0.51, l_hip_pitch: 0.51, l_knee: 1.02, r_ankle_pitch: 0.51, r_hip_pitch: 0.51, r_knee: 1.02}
- beat: 1.5
  pose: {l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 2
  pose: {l_ankle_pitch: 0.51, l_hip_pitch: 0.51, l_knee: 1.02, r_ankle_pitch: 0.51, r_hip_pitch: 0.51, r_knee: 1.02}
- beat: 2.5
  pose: {l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 3
  pose: {l_ankle_pitch: 0.51, l_hip_pitch: 0.51, l_knee: 1.02, r_ankle_pitch: 0.51, r_hip_pitch: 0.51, r_knee: 1.02}
- beat: 3.5
  pose: {l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 4
  pose: {l_ankle_pitch: 0.51, l_hip_pitch: 0.51, l_knee: 1.02, r_ankle_pitch: 0.51, r_hip_pitch: 0.51, r_knee: 1.02}
- beat: 4.5
  pose: {l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 5
  pose: {l_ankle_pitch: 0.51, l_hip_pitch: 0.51, l_knee: 1.02, r_ankle_pitch: 0.51, r_hip_pitch: 0.51, r_knee: 1.02}
- beat: 5.5
  pose: {l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 6
  pose: {l_ankle_pitch: 0.51, l_hip_pitch: 0.51, l_knee: 1.02, r_ankle_pitch: 0.51, r_hip_pitch: 0.51, r_knee: 1.02}
- beat: 6.5
  pose: {l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 7
  pose: {l_ankle_pitch: 0.51, l_hip_pitch: 0.51, l_knee: 1.02, r_ankle_pitch: 0.51, r_hip_pitch: 0.51, r_knee: 1.02}
- beat: 7.5
  pose: {l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 8
  pose: {l_ankle_pitch: 0.51, l_hip_pitch: 0.51, l_knee: 1.02, r_ankle_pitch: 0.51, r_hip_pitch: 0.51, r_knee: 1.02}
- beat: 8.5
  pose: {l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 9
  pose: {l_ankle_pitch: 0.51, l_hip_pitch: 0.51, l_knee: 1.02, r_ankle_pitch: 0.51, r_hip_pitch: 0.51, r_knee: 1.02}
- beat: 9.5
  pose: {l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 10
  pose: {l_ankle_pitch: 0.51, l_hip_pitch: 0.51, l_knee: 1.02, r_ankle_pitch: 0.51, r_hip_pitch: 0.51, r_knee: 1.02}
- beat: 10.5
  pose: {l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 11
  pose: {l_ankle_pitch: 0.51, l_hip_pitch: 0.51, l_knee: 1.02, r_ankle_pitch: 0.51, r_hip_pitch: 0.51, r_knee: 1.02}
- beat: 11.5
  pose: {l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 12
  pose: {l_ankle_pitch: 0.51, l_hip_pitch: 0.51, l_knee: 1.02, r_ankle_pitch: 0.51, r_hip_pitch: 0.51, r_knee: 1.02}
- beat: 12.5
  pose: {l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 13
  pose: {l_ankle_pitch: 0.51, l_hip_pitch: 0.51, l_knee: 1.02, r_ankle_pitch: 0.51, r_hip_pitch: 0.51, r_knee: 1.02}
- beat: 13.5
  pose: {l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 14
  pose: {l_ankle_pitch: 0.51, l_hip_pitch: 0.51, l_knee: 1.02, r_ankle_pitch: 0.51, r_hip_pitch: 0.51, r_knee: 1.02}
- beat: 14.5
  pose: {l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 15
  pose: {l_ankle_pitch: 0.51, l_hip_pitch: 0.51, l_knee: 1.02, r_ankle_pitch: 0.51, r_hip_pitch: 0.51, r_knee: 1.02}
- beat: 15.5
  pose: {l_ankle_pitch: 0.37, l_hip_pitch: 0.37, l_knee: 0.74, r_ankle_pitch: 0.37, r_hip_pitch: 0.37, r_knee: 0.74}
- beat: 16
  pose: {l_ankle_pitch: 0.51, l_hip_pitch: 0.51, l_knee: 1.02, r_ankle_pitch: 0.51, r_hip_pitch: 0.51, r_knee: 1.02}
