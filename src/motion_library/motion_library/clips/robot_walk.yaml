# composed by motion_library.choreography; edit freely
name: robot_walk
beats: 16
tempo_bpm: 100
description: arms robot_arms then robot_arms, legs still, head turn
tags: [arms, robot]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_pan: 0.5, l_elbow: 1.57, l_shoulder_pitch: 0.689, l_shoulder_roll: 0.2, r_elbow: 1.57, r_shoulder_pitch: -0.189, r_shoulder_roll: -0.2}
- beat: 1
  pose: {head_pan: 0.5, l_elbow: 1.57, l_shoulder_pitch: -0.188, l_shoulder_roll: 0.2, r_elbow: 1.57, r_shoulder_pitch: 0.688, r_shoulder_roll: -0.2}
- beat: 2
  pose: {head_pan: -0.5, l_elbow: 1.57, l_shoulder_pitch: 0.689, l_shoulder_roll: 0.2, r_elbow: 1.57, r_shoulder_pitch: -0.189, r_shoulder_roll: -0.2}
- beat: 3
  pose: {head_pan: -0.5, l_elbow: 1.57, l_shoulder_pitch: -0.188, l_shoulder_roll: 0.2, r_elbow: 1.57, r_shoulder_pitch: 0.688, r_shoulder_roll: -0.2}
- beat: 4
  pose: {head_pan: 0.5, l_elbow: 1.57, l_shoulder_pitch: 0.689, l_shoulder_roll: 0.2, r_elbow: 1.57, r_shoulder_pitch: -0.189, r_shoulder_roll: -0.2}
- beat: 5
  pose: {head_pan: 0.5, l_elbow: 1.57, l_shoulder_pitch: -0.188, l_shoulder_roll: 0.2, r_elbow: 1.57, r_shoulder_pitch: 0.688, r_shoulder_roll: -0.2}
- beat: 6
  pose: {head_pan: -0.5, l_elbow: 1.57, l_shoulder_pitch: 0.689, l_shoulder_roll: 0.2, r_elbow: 1.57, r_shoulder_pitch: -0.189, r_shoulder_roll: -0.2}
- beat: 7
  pose: {head_pan: -0.5, l_elbow: 1.57, l_shoulder_pitch: -0.188, l_shoulder_roll: 0.2, r_elbow: 1.57, r_shoulder_pitch: 0.688, r_shoulder_roll: -0.2}
- beat: 8
  pose: {head_pan: 0.5, l_elbow: 1.57, l_shoulder_pitch: 0.689, l_shoulder_roll: 0.2, r_elbow: 1.57, r_shoulder_pitch: -0.189, r_shoulder_roll: -0.2}
- beat: 9
  pose: {head_pan: 0.5, l_elbow: 1.57, l_shoulder_pitch: -0.188, l_shoulder_roll: 0.2, r_elbow: 1.57, r_shoulder_pitch: 0.688, r_shoulder_roll: -0.2}
- beat: 10
  pose: {head_pan: -0.5, l_elbow: 1.57, l_shoulder_pitch: 0.689, l_shoulder_roll: 0.2, r_elbow: 1.57, r_shoulder_pitch: -0.189, r_shoulder_roll: -0.2}
- beat: 11
  pose: {head_pan: -0.5, l_elbow: 1.57, l_shoulder_pitch: -0.188, l_shoulder_roll: 0.2, r_elbow: 1.57, r_shoulder_pitch: 0.688, r_shoulder_roll: -0.2}
- beat: 12
  pose: {head_pan: 0.5, l_elbow: 1.57, l_shoulder_pitch: 0.689, l_shoulder_roll: 0.2, r_elbow: 1.57, r_shoulder_pitch: -0.189, r_shoulder_roll: -0.2}
- beat: 13
  pose: {head_pan: 0.5, l_elbow: 1.57, l_shoulder_pitch: -0.188, l_shoulder_roll: 0.2, r_elbow: 1.57, r_shoulder_pitch: 0.688, r_shoulder_roll: -0.2}
- beat: 14
  pose: {head_pan: -0.5, l_elbow: 1.57, l_shoulder_pitch: 0.689, l_shoulder_roll: 0.2, r_elbow: 1.57, r_shoulder_pitch: -0.189, r_shoulder_roll: -0.2}
- beat: 15
  pose: {head_pan: -0.5, l_elbow: 1.57, l_shoulder_pitch: -0.188, l_shoulder_roll: 0.2, r_elbow: 1.57, r_shoulder_pitch: 0.688, r_shoulder_roll: -0.2}
- beat: 16
  pose: {head_pan: 0.5, l_elbow: 1.57, l_shoulder_pitch: 0.689, l_shoulder_roll: 0.2, r_elbow: 1.57, r_shoulder_pitch: -0.189, r_shoulder_roll: -0.2}
