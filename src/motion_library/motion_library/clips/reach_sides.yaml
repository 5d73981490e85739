# composed by motion_library.choreography; edit freely
name: reach_sides
beats: 16
tempo_bpm: 100
description: arms reach_side then reach_side, legs sway, head turn
tags: [arms, reach, sway]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.186, l_hip_roll: 0.12, l_shoulder_pitch: 0.277, l_shoulder_roll: 1.491, r_ankle_roll: -0.12, r_elbow: 1.114, r_hip_roll: 0.12, r_shoulder_pitch: 0.023,
    r_shoulder_roll: -0.309}
- beat: 1
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.186, l_hip_roll: 0.12, l_shoulder_pitch: 0.277, l_shoulder_roll: 1.491, r_ankle_roll: -0.12, r_elbow: 1.114, r_hip_roll: 0.12, r_shoulder_pitch: 0.023,
    r_shoulder_roll: -0.309}
- beat: 2
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 1.104, l_hip_roll: -0.12, l_shoulder_pitch: 0.026, l_shoulder_roll: 0.322, r_ankle_roll: 0.12, r_elbow: 0.196, r_hip_roll: -0.12, r_shoulder_pitch: 0.274,
    r_shoulder_roll: -1.478}
- beat: 3
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 1.104, l_hip_roll: -0.12, l_shoulder_pitch: 0.026, l_shoulder_roll: 0.322, r_ankle_roll: 0.12, r_elbow: 0.196, r_hip_roll: -0.12, r_shoulder_pitch: 0.274,
    r_shoulder_roll: -1.478}
- beat: 4
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.186, l_hip_roll: 0.12, l_shoulder_pitch: 0.277, l_shoulder_roll: 1.491, r_ankle_roll: -0.12, r_elbow: 1.114, r_hip_roll: 0.12, r_shoulder_pitch: 0.023,
    r_shoulder_roll: -0.309}
- beat: 5
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.186, l_hip_roll: 0.12, l_shoulder_pitch: 0.277, l_shoulder_roll: 1.491, r_ankle_roll: -0.12, r_elbow: 1.114, r_hip_roll: 0.12, r_shoulder_pitch: 0.023,
    r_shoulder_roll: -0.309}
- beat: 6
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 1.104, l_hip_roll: -0.12, l_shoulder_pitch: 0.026, l_shoulder_roll: 0.322, r_ankle_roll: 0.12, r_elbow: 0.196, r_hip_roll: -0.12, r_shoulder_pitch: 0.274,
    r_shoulder_roll: -1.478}
- beat: 7
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 1.104, l_hip_roll: -0.12, l_shoulder_pitch: 0.026, l_shoulder_roll: 0.322, r_ankle_roll: 0.12, r_elbow: 0.196, r_hip_roll: -0.12, r_shoulder_pitch: 0.274,
    r_shoulder_roll: -1.478}
- beat: 8
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.186, l_hip_roll: 0.12, l_shoulder_pitch: 0.277, l_shoulder_roll: 1.491, r_ankle_roll: -0.12, r_elbow: 1.114, r_hip_roll: 0.12, r_shoulder_pitch: 0.023,
    r_shoulder_roll: -0.309}
- beat: 9
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.186, l_hip_roll: 0.12, l_shoulder_pitch: 0.277, l_shoulder_roll: 1.491, r_ankle_roll: -0.12, r_elbow: 1.114, r_hip_roll: 0.12, r_shoulder_pitch: 0.023,
    r_shoulder_roll: -0.309}
- beat: 10
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 1.104, l_hip_roll: -0.12, l_shoulder_pitch: 0.026, l_shoulder_roll: 0.322, r_ankle_roll: 0.12, r_elbow: 0.196, r_hip_roll: -0.12, r_shoulder_pitch: 0.274,
    r_shoulder_roll: -1.478}
- beat: 11
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 1.104, l_hip_roll: -0.12, l_shoulder_pitch: 0.026, l_shoulder_roll: 0.322, r_ankle_roll: 0.12, r_elbow: 0.196, r_hip_roll: -0.12, r_shoulder_pitch: 0.274,
    r_shoulder_roll: -1.478}
- beat: 12
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.186, l_hip_roll: 0.12, l_shoulder_pitch: 0.277, l_shoulder_roll: 1.491, r_ankle_roll: -0.12, r_elbow: 1.114, r_hip_roll: 0.12, r_shoulder_pitch: 0.023,
    r_shoulder_roll: -0.309}
- beat: 13
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.186, l_hip_roll: 0.12, l_shoulder_pitch: 0.277, l_shoulder_roll: 1.491, r_ankle_roll: -0.12, r_elbow: 1.114, r_hip_roll: 0.12, r_shoulder_pitch: 0.023,
    r_shoulder_roll: -0.309}
- beat: 14
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 1.104, l_hip_roll: -0.12, l_shoulder_pitch: 0.026, l_shoulder_roll: 0.322, r_ankle_roll: 0.12, r_elbow: 0.196, r_hip_roll: -0.12, r_shoulder_pitch: 0.274,
    r_shoulder_roll: -1.478}
- beat: 15
  pose: {head_pan: -0.5, l_ankle_roll: 0.12, l_elbow: 1.104, l_hip_roll: -0.12, l_shoulder_pitch: 0.026, l_shoulder_roll: 0.322, r_ankle_roll: 0.12, r_elbow: 0.196, r_hip_roll: -0.12, r_shoulder_pitch: 0.274,
    r_shoulder_roll: -1.478}
- beat: 16
  pose: {head_pan: 0.5, l_ankle_roll: -0.12, l_elbow: 0.186, l_hip_roll: 0.12, l_shoulder_pitch: 0.277, l_shoulder_roll: 1.491, r_ankle_roll: -0.12, r_elbow: 1.114, r_hip_roll: 0.12, r_shoulder_pitch: 0.023,
    r_shoulder_roll: -0.309}
