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
- beat: 1
  pose: {head_pan: 0.5, l_hip_yaw: 0.16, r_hip_yaw: 0.16}
- beat: 2
  pose: {head_pan: -0.5, l_hip_yaw: -0.16, r_hip_yaw: -0.16}
- beat: 3
  pose: {head_pan: -0.5, l_hip_yaw: -0.16, r_hip_yaw: -0.16}
- beat: 4
  pose: {head_pan: 0.5, l_hip_yaw: 0.16, r_hip_yaw: 0.16}
- beat: 5
  pose: {head_pan: 0.5, l_hip_yaw: 0.16, r_hip_yaw: 0.16}
- beat: 6
  pose: {head_pan: -0.5, l_hip_yaw: -0.16, r_hip_yaw: -0.16}
- beat: 7
  pose: {head_pan: -0.5, l_hip_yaw: -0.16, r_hip_yaw: -0.16}
- beat: 8
  pose: {head_pan: 0.5, l_hip_yaw: 0.16, r_hip_yaw: 0.16}
- beat: 9
  pose: {head_pan: 0.5, l_hip_yaw: 0.16, r_hip_yaw: 0.16}
- beat: 10
  pose: {head_pan: -0.5, l_hip_yaw: -0.16, r_hip_yaw: -0.16}
- beat: 11
  pose: {head_pan: -0.5, l_hip_yaw: -0.16, r_hip_yaw: -0.16}
- beat: 12
  pose: {head_pan: 0.5, l_hip_yaw: 0.16, r_hip_yaw: 0.16}
- beat: 13
  pose: {head_pan: 0.5, l_hip_yaw: 0.16, r_hip_yaw: 0.16}
- beat: 14
  pose: {head_pan: -0.5, l_hip_yaw: -0.16, r_hip_yaw: -0.16}
- beat: 15
  pose: {head_pan: -0.5, l_hip_yaw: -0.16, r_hip_yaw: -0.16}
- beat: 16
  pose: {head_pan: 0.5, l_hip_yaw: 0.16, r_hip_yaw: 0.16}
