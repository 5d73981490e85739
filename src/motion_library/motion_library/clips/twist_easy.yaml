# composed by motion_library.choreography; edit freely
name: twist_easy
beats: 16
tempo_bpm: 90
description: arms rest then rest, legs twist, head turn
tags: [legs, twist]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_pan: 0.5, l_hip_yaw: 0.16, r_hip_yaw: 0.16}
- beat: 0.125
  pose: {head_pan: 0.5, l_hip_yaw: 0.16, r_hip_yaw: 0.16}
- beat: 0.875
  pose: {}
- beat: 1.125
  pose: {}
- beat: 1.875
  pose: {head_pan: -0.5, l_hip_yaw: -0.16, r_hip_yaw: -0.16}
- beat: 2.125
  pose: {head_pan: -0.5, l_hip_yaw: -0.16, r_hip_yaw: -0.16}
- beat: 2.875
  pose: {}
- beat: 3.125
  pose: {}
- beat: 3.875
  pose: {head_pan: 0.5, l_hip_yaw: 0.16, r_hip_yaw: 0.16}
- beat: 4.125
  pose: {head_pan: 0.5, l_hip_yaw: 0.16, r_hip_yaw: 0.16}
- beat: 4.875
  pose: {}
- beat: 5.125
  pose: {}
- beat: 5.875
  pose: {head_pan: -0.5, l_hip_yaw: -0.16, r_hip_yaw: -0.16}
- beat: 6.125
  pose: {head_pan: -0.5, l_hip_yaw: -0.16, r_hip_yaw: -0.16}
- beat: 6.875
  pose: {}
- beat: 7.125
  pose: {}
- beat: 7.875
  pose: {head_pan: 0.5, l_hip_yaw: 0.16, r_hip_yaw: 0.16}
- beat: 8.125
  pose: {head_pan: 0.5, l_hip_yaw: 0.16, r_hip_yaw: 0.16}
- beat: 8.875
  pose: {}
- beat: 9.125
  pose: {}
- beat: 9.875
  pose: {head_pan: -0.5, l_hip_yaw: -0.16, r_hip_yaw: -0.16}
- beat: 10.125
  pose: {head_pan: -0.5, l_hip_yaw: -0.16, r_hip_yaw: -0.16}
- beat: 10.875
  pose: {}
- beat: 11.125
  pose: {}
- beat: 11.875
  pose: {head_pan: 0.5, l_hip_yaw: 0.16, r_hip_yaw: 0.16}
- beat: 12.125
  pose: {head_pan: 0.5, l_hip_yaw: 0.16, r_hip_yaw: 0.16}
- beat: 12.875
  pose: {}
- beat: 13.125
  pose: {}
- beat: 13.875
  pose: {head_pan: -0.5, l_hip_yaw: -0.16, r_hip_yaw: -0.16}
- beat: 14.125
  pose: {head_pan: -0.5, l_hip_yaw: -0.16, r_hip_yaw: -0.16}
- beat: 14.875
  pose: {}
- beat: 15.125
  pose: {}
- beat: 15.875
  pose: {head_pan: 0.5, l_hip_yaw: 0.16, r_hip_yaw: 0.16}
- beat: 16
  pose: {head_pan: 0.5, l_hip_yaw: 0.16, r_hip_yaw: 0.16}
