# composed by motion_library.choreography; edit freely
name: wave_hello
beats: 16
tempo_bpm: 96
description: arms wave_high then wave_high, legs still, head look_left
tags: [arms, wave]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.341, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 1
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 1.254, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 2
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.341, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 3
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 1.254, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 4
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.341, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 5
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 1.254, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 6
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.341, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 7
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 1.254, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 8
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.341, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 9
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 1.254, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 10
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.341, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 11
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 1.254, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 12
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.341, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 13
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 1.254, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 14
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.341, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 15
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 1.254, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 16
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.341, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
