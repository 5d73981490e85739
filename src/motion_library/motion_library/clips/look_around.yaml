# composed by motion_library.choreography; edit freely
name: look_around
beats: 16
tempo_bpm: 84
description: arms rest then hips_hands, legs still, head turn
tags: [head]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_pan: 0.5, l_elbow: 0.505, l_shoulder_pitch: -0.001, l_shoulder_roll: 0.252, r_elbow: 0.505, r_shoulder_pitch: -0.001, r_shoulder_roll: -0.252}
- beat: 1
  pose: {head_pan: 0.5, l_elbow: 0.505, l_shoulder_pitch: -0.001, l_shoulder_roll: 0.252, r_elbow: 0.505, r_shoulder_pitch: -0.001, r_shoulder_roll: -0.252}
- beat: 2
  pose: {head_pan: -0.5, l_elbow: 0.505, l_shoulder_pitch: -0.001, l_shoulder_roll: 0.252, r_elbow: 0.505, r_shoulder_pitch: -0.001, r_shoulder_roll: -0.252}
- beat: 3
  pose: {head_pan: -0.5, l_elbow: 0.505, l_shoulder_pitch: -0.001, l_shoulder_roll: 0.252, r_elbow: 0.505, r_shoulder_pitch: -0.001, r_shoulder_roll: -0.252}
- beat: 4
  pose: {head_pan: 0.5, l_elbow: 0.505, l_shoulder_pitch: -0.001, l_shoulder_roll: 0.252, r_elbow: 0.505, r_shoulder_pitch: -0.001, r_shoulder_roll: -0.252}
- beat: 5
  pose: {head_pan: 0.5, l_elbow: 0.505, l_shoulder_pitch: -0.001, l_shoulder_roll: 0.252, r_elbow: 0.505, r_shoulder_pitch: -0.001, r_shoulder_roll: -0.252}
- beat: 6
  pose: {head_pan: -0.5, l_elbow: 0.505, l_shoulder_pitch: -0.001, l_shoulder_roll: 0.252, r_elbow: 0.505, r_shoulder_pitch: -0.001, r_shoulder_roll: -0.252}
- beat: 7
  pose: {head_pan: -0.5, l_elbow: 0.505, l_shoulder_pitch: -0.001, l_shoulder_roll: 0.252, r_elbow: 0.505, r_shoulder_pitch: -0.001, r_shoulder_roll: -0.252}
- beat: 8
  pose: {head_pan: 0.5, l_elbow: 1.896, l_shoulder_pitch: -0.199, l_shoulder_roll: 0.898, r_elbow: 1.896, r_shoulder_pitch: -0.199, r_shoulder_roll: -0.898}
- beat: 9
  pose: {head_pan: 0.5, l_elbow: 1.896, l_shoulder_pitch: -0.199, l_shoulder_roll: 0.898, r_elbow: 1.896, r_shoulder_pitch: -0.199, r_shoulder_roll: -0.898}
- beat: 10
  pose: {head_pan: -0.5, l_elbow: 1.896, l_shoulder_pitch: -0.199, l_shoulder_roll: 0.898, r_elbow: 1.896, r_shoulder_pitch: -0.199, r_shoulder_roll: -0.898}
- beat: 11
  pose: {head_pan: -0.5, l_elbow: 1.896, l_shoulder_pitch: -0.199, l_shoulder_roll: 0.898, r_elbow: 1.896, r_shoulder_pitch: -0.199, r_shoulder_roll: -0.898}
- beat: 12
  pose: {head_pan: 0.5, l_elbow: 1.896, l_shoulder_pitch: -0.199, l_shoulder_roll: 0.898, r_elbow: 1.896, r_shoulder_pitch: -0.199, r_shoulder_roll: -0.898}
- beat: 13
  pose: {head_pan: 0.5, l_elbow: 1.896, l_shoulder_pitch: -0.199, l_shoulder_roll: 0.898, r_elbow: 1.896, r_shoulder_pitch: -0.199, r_shoulder_roll: -0.898}
- beat: 14
  pose: {head_pan: -0.5, l_elbow: 1.896, l_shoulder_pitch: -0.199, l_shoulder_roll: 0.898, r_elbow: 1.896, r_shoulder_pitch: -0.199, r_shoulder_roll: -0.898}
- beat: 15
  pose: {head_pan: -0.5, l_elbow: 1.896, l_shoulder_pitch: -0.199, l_shoulder_roll: 0.898, r_elbow: 1.896, r_shoulder_pitch: -0.199, r_shoulder_roll: -0.898}
- beat: 16
  pose: {head_pan: 0.5, l_elbow: 1.896, l_shoulder_pitch: -0.199, l_shoulder_roll: 0.898, r_elbow: 1.896, r_shoulder_pitch: -0.199, r_shoulder_roll: -0.898}
