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
- beat: 0.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.341, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 0.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 1.254, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 1.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 1.254, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 1.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.341, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 2.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.341, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 2.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 1.254, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 3.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 1.254, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 3.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.341, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 4.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.341, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 4.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 1.254, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 5.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 1.254, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 5.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.341, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 6.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.341, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 6.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 1.254, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 7.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 1.254, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 7.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.341, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 8.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.341, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 8.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 1.254, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 9.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 1.254, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 9.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.341, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 10.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.341, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 10.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 1.254, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 11.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 1.254, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 11.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.341, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 12.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.341, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 12.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 1.254, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 13.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 1.254, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 13.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.341, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 14.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.341, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 14.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 1.254, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 15.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 1.254, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 15.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.341, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
- beat: 16
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.341, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.3}
