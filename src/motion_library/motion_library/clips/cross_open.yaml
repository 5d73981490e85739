# composed by motion_library.choreography; edit freely
name: cross_open
beats: 16
tempo_bpm: 96
description: arms cross_open then cross_open, legs still, head look_up
tags: [arms, cross]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_tilt: 0.4, l_elbow: 1.8, l_shoulder_pitch: 0.9, l_shoulder_roll: -0.15, r_elbow: 1.8, r_shoulder_pitch: 0.9, r_shoulder_roll: 0.15}
- beat: 0.125
  pose: {head_tilt: 0.4, l_elbow: 1.8, l_shoulder_pitch: 0.9, l_shoulder_roll: -0.15, r_elbow: 1.8, r_shoulder_pitch: 0.9, r_shoulder_roll: 0.15}
- beat: 0.875
  pose: {head_tilt: 0.275, l_elbow: 1.1, l_shoulder_pitch: 0.9, l_shoulder_roll: 0.525, r_elbow: 1.1, r_shoulder_pitch: 0.9, r_shoulder_roll: -0.525}
- beat: 1.125
  pose: {head_tilt: 0.275, l_elbow: 1.1, l_shoulder_pitch: 0.9, l_shoulder_roll: 0.525, r_elbow: 1.1, r_shoulder_pitch: 0.9, r_shoulder_roll: -0.525}
- beat: 1.875
  pose: {head_tilt: 0.15, l_elbow: 0.4, l_shoulder_pitch: 0.9, l_shoulder_roll: 1.2, r_elbow: 0.4, r_shoulder_pitch: 0.9, r_shoulder_roll: -1.2}
- beat: 2.125
  pose: {head_tilt: 0.15, l_elbow: 0.4, l_shoulder_pitch: 0.9, l_shoulder_roll: 1.2, r_elbow: 0.4, r_shoulder_pitch: 0.9, r_shoulder_roll: -1.2}
- beat: 2.875
  pose: {head_tilt: 0.025, l_elbow: 1.1, l_shoulder_pitch: 0.9, l_shoulder_roll: 0.525, r_elbow: 1.1, r_shoulder_pitch: 0.9, r_shoulder_roll: -0.525}
- beat: 3.125
  pose: {head_tilt: 0.025, l_elbow: 1.1, l_shoulder_pitch: 0.9, l_shoulder_roll: 0.525, r_elbow: 1.1, r_shoulder_pitch: 0.9, r_shoulder_roll: -0.525}
- beat: 3.875
  pose: {head_tilt: -0.1, l_elbow: 1.8, l_shoulder_pitch: 0.9, l_shoulder_roll: -0.15, r_elbow: 1.8, r_shoulder_pitch: 0.9, r_shoulder_roll: 0.15}
- beat: 4.125
  pose: {head_tilt: -0.1, l_elbow: 1.8, l_shoulder_pitch: 0.9, l_shoulder_roll: -0.15, r_elbow: 1.8, r_shoulder_pitch: 0.9, r_shoulder_roll: 0.15}
- beat: 4.875
  pose: {head_tilt: 0.025, l_elbow: 1.1, l_shoulder_pitch: 0.9, l_shoulder_roll: 0.525, r_elbow: 1.1, r_shoulder_pitch: 0.9, r_shoulder_roll: -0.525}
- beat: 5.125
  pose: {head_tilt: 0.025, l_elbow: 1.1, l_shoulder_pitch: 0.9, l_shoulder_roll: 0.525, r_elbow: 1.1, r_shoulder_pitch: 0.9, r_shoulder_roll: -0.525}
- beat: 5.875
  pose: {head_tilt: 0.15, l_elbow: 0.4, l_shoulder_pitch: 0.9, l_shoulder_roll: 1.2, r_elbow: 0.4, r_shoulder_pitch: 0.9, r_shoulder_roll: -1.2}
- beat: 6.125
  pose: {head_tilt: 0.15, l_elbow: 0.4, l_shoulder_pitch: 0.9, l_shoulder_roll: 1.2, r_elbow: 0.4, r_shoulder_pitch: 0.9, r_shoulder_roll: -1.2}
- beat: 6.875
  pose: {head_tilt: 0.275, l_elbow: 1.1, l_shoulder_pitch: 0.9, l_shoulder_roll: 0.525, r_elbow: 1.1, r_shoulder_pitch: 0.9, r_shoulder_roll: -0.525}
- beat: 7.125
  pose: {head_tilt: 0.275, l_elbow: 1.1, l_shoulder_pitch: 0.9, l_shoulder_roll: 0.525, r_elbow: 1.1, r_shoulder_pitch: 0.9, r_shoulder_roll: -0.525}
- beat: 7.875
  pose: {head_tilt: 0.4, l_elbow: 1.8, l_shoulder_pitch: 0.9, l_shoulder_roll: -0.15, r_elbow: 1.8, r_shoulder_pitch: 0.9, r_shoulder_roll: 0.15}
- beat: 8.125
  pose: {head_tilt: 0.4, l_elbow: 1.8, l_shoulder_pitch: 0.9, l_shoulder_roll: -0.15, r_elbow: 1.8, r_shoulder_pitch: 0.9, r_shoulder_roll: 0.15}
- beat: 8.875
  pose: {head_tilt: 0.275, l_elbow: 1.1, l_shoulder_pitch: 0.9, l_shoulder_roll: 0.525, r_elbow: 1.1, r_shoulder_pitch: 0.9, r_shoulder_roll: -0.525}
- beat: 9.125
  pose: {head_tilt: 0.275, l_elbow: 1.1, l_shoulder_pitch: 0.9, l_shoulder_roll: 0.525, r_elbow: 1.1, r_shoulder_pitch: 0.9, r_shoulder_roll: -0.525}
- beat: 9.875
  pose: {head_tilt: 0.15, l_elbow: 0.4, l_shoulder_pitch: 0.9, l_shoulder_roll: 1.2, r_elbow: 0.4, r_shoulder_pitch: 0.9, r_shoulder_roll: -1.2}
- beat: 10.125
  pose: {head_tilt: 0.15, l_elbow: 0.4, l_shoulder_pitch: 0.9, l_shoulder_roll: 1.2, r_elbow: 0.4, r_shoulder_pitch: 0.9, r_shoulder_roll: -1.2}
- beat: 10.875
  pose: {head_tilt: 0.025, l_elbow: 1.1, l_shoulder_pitch: 0.9, l_shoulder_roll: 0.525, r_elbow: 1.1, r_shoulder_pitch: 0.9, r_shoulder_roll: -0.525}
- beat: 11.125
  pose: {head_tilt: 0.025, l_elbow: 1.1, l_shoulder_pitch: 0.9, l_shoulder_roll: 0.525, r_elbow: 1.1, r_shoulder_pitch: 0.9, r_shoulder_roll: -0.525}
- beat: 11.875
  pose: {head_tilt: -0.1, l_elbow: 1.8, l_shoulder_pitch: 0.9, l_shoulder_roll: -0.15, r_elbow: 1.8, r_shoulder_pitch: 0.9, r_shoulder_roll: 0.15}
- beat: 12.125
  pose: {head_tilt: -0.1, l_elbow: 1.8, l_shoulder_pitch: 0.9, l_shoulder_roll: -0.15, r_elbow: 1.8, r_shoulder_pitch: 0.9, r_shoulder_roll: 0.15}
- beat: 12.875
  pose: {head_tilt: 0.025, l_elbow: 1.1, l_shoulder_pitch: 0.9, l_shoulder_roll: 0.525, r_elbow: 1.1, r_shoulder_pitch: 0.9, r_shoulder_roll: -0.525}
- beat: 13.125
  pose: {head_tilt: 0.025, l_elbow: 1.1, l_shoulder_pitch: 0.9, l_shoulder_roll: 0.525, r_elbow: 1.1, r_shoulder_pitch: 0.9, r_shoulder_roll: -0.525}
- beat: 13.875
  pose: {head_tilt: 0.15, l_elbow: 0.4, l_shoulder_pitch: 0.9, l_shoulder_roll: 1.2, r_elbow: 0.4, r_shoulder_pitch: 0.9, r_shoulder_roll: -1.2}
- beat: 14.125
  pose: {head_tilt: 0.15, l_elbow: 0.4, l_shoulder_pitch: 0.9, l_shoulder_roll: 1.2, r_elbow: 0.4, r_shoulder_pitch: 0.9, r_shoulder_roll: -1.2}
- beat: 14.875
  pose: {head_tilt: 0.275, l_elbow: 1.1, l_shoulder_pitch: 0.9, l_shoulder_roll: 0.525, r_elbow: 1.1, r_shoulder_pitch: 0.9, r_shoulder_roll: -0.525}
- beat: 15.125
  pose: {head_tilt: 0.275, l_elbow: 1.1, l_shoulder_pitch: 0.9, l_shoulder_roll: 0.525, r_elbow: 1.1, r_shoulder_pitch: 0.9, r_shoulder_roll: -0.525}
- beat: 15.875
  pose: {head_tilt: 0.4, l_elbow: 1.8, l_shoulder_pitch: 0.9, l_shoulder_roll: -0.15, r_elbow: 1.8, r_shoulder_pitch: 0.9, r_shoulder_roll: 0.15}
- beat: 16
  pose: {head_tilt: 0.4, l_elbow: 1.8, l_shoulder_pitch: 0.9, l_shoulder_roll: -0.15, r_elbow: 1.8, r_shoulder_pitch: 0.9, r_shoulder_roll: 0.15}
