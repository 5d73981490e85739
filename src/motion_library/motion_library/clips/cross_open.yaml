# composed by motion_library.choreography; edit freely
name: cross_open
beats: 16
tempo_bpm: 96
description: arms cross_open then cross_open, legs still, head look_up
tags: [arms, cross]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_tilt: 0.4, l_elbow: 1.714, l_shoulder_pitch: 0.9, l_shoulder_roll: -0.067, r_elbow: 1.714, r_shoulder_pitch: 0.9, r_shoulder_roll: 0.067}
- beat: 1
  pose: {head_tilt: 0.4, l_elbow: 1.714, l_shoulder_pitch: 0.9, l_shoulder_roll: -0.067, r_elbow: 1.714, r_shoulder_pitch: 0.9, r_shoulder_roll: 0.067}
- beat: 2
  pose: {head_tilt: 0.4, l_elbow: 0.497, l_shoulder_pitch: 0.9, l_shoulder_roll: 1.107, r_elbow: 0.497, r_shoulder_pitch: 0.9, r_shoulder_roll: -1.107}
- beat: 3
  pose: {head_tilt: 0.4, l_elbow: 0.497, l_shoulder_pitch: 0.9, l_shoulder_roll: 1.107, r_elbow: 0.497, r_shoulder_pitch: 0.9, r_shoulder_roll: -1.107}
- beat: 4
  pose: {head_tilt: -0.1, l_elbow: 1.714, l_shoulder_pitch: 0.9, l_shoulder_roll: -0.067, r_elbow: 1.714, r_shoulder_pitch: 0.9, r_shoulder_roll: 0.067}
- beat: 5
  pose: {head_tilt: -0.1, l_elbow: 1.714, l_shoulder_pitch: 0.9, l_shoulder_roll: -0.067, r_elbow: 1.714, r_shoulder_pitch: 0.9, r_shoulder_roll: 0.067}
- beat: 6
  pose: {head_tilt: -0.1, l_elbow: 0.497, l_shoulder_pitch: 0.9, l_shoulder_roll: 1.107, r_elbow: 0.497, r_shoulder_pitch: 0.9, r_shoulder_roll: -1.107}
- beat: 7
  pose: {head_tilt: -0.1, l_elbow: 0.497, l_shoulder_pitch: 0.9, l_shoulder_roll: 1.107, r_elbow: 0.497, r_shoulder_pitch: 0.9, r_shoulder_roll: -1.107}
- beat: 8
  pose: {head_tilt: 0.4, l_elbow: 1.714, l_shoulder_pitch: 0.9, l_shoulder_roll: -0.067, r_elbow: 1.714, r_shoulder_pitch: 0.9, r_shoulder_roll: 0.067}
- beat: 9
  pose: {head_tilt: 0.4, l_elbow: 1.714, l_shoulder_pitch: 0.9, l_shoulder_roll: -0.067, r_elbow: 1.714, r_shoulder_pitch: 0.9, r_shoulder_roll: 0.067}
- beat: 10
  pose: {head_tilt: 0.4, l_elbow: 0.497, l_shoulder_pitch: 0.9, l_shoulder_roll: 1.107, r_elbow: 0.497, r_shoulder_pitch: 0.9, r_shoulder_roll: -1.107}
- beat: 11
  pose: {head_tilt: 0.4, l_elbow: 0.497, l_shoulder_pitch: 0.9, l_shoulder_roll: 1.107, r_elbow: 0.497, r_shoulder_pitch: 0.9, r_shoulder_roll: -1.107}
- beat: 12
  pose: {head_tilt: -0.1, l_elbow: 1.714, l_shoulder_pitch: 0.9, l_shoulder_roll: -0.067, r_elbow: 1.714, r_shoulder_pitch: 0.9, r_shoulder_roll: 0.067}
- beat: 13
  pose: {head_tilt: -0.1, l_elbow: 1.714, l_shoulder_pitch: 0.9, l_shoulder_roll: -0.067, r_elbow: 1.714, r_shoulder_pitch: 0.9, r_shoulder_roll: 0.067}
- beat: 14
  pose: {head_tilt: -0.1, l_elbow: 0.497, l_shoulder_pitch: 0.9, l_shoulder_roll: 1.107, r_elbow: 0.497, r_shoulder_pitch: 0.9, r_shoulder_roll: -1.107}
- beat: 15
  pose: {head_tilt: -0.1, l_elbow: 0.497, l_shoulder_pitch: 0.9, l_shoulder_roll: 1.107, r_elbow: 0.497, r_shoulder_pitch: 0.9, r_shoulder_roll: -1.107}
- beat: 16
  pose: {head_tilt: 0.4, l_elbow: 1.714, l_shoulder_pitch: 0.9, l_shoulder_roll: -0.067, r_elbow: 1.714, r_shoulder_pitch: 0.9, r_shoulder_roll: 0.067}
