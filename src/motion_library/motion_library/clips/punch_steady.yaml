# composed by motion_library.choreography; edit freely
name: punch_steady
beats: 16
tempo_bpm: 108
description: arms punch_alt then punch_alt, legs still, head still
tags: [arms, punch]
mirrorable: false
keyframes:
- beat: 0
  pose: {l_elbow: 0.492, l_shoulder_pitch: 1.172, l_shoulder_roll: 0.1, r_elbow: 1.358, r_shoulder_pitch: 0.628, r_shoulder_roll: -0.1}
- beat: 0.125
  pose: {l_elbow: 0.492, l_shoulder_pitch: 1.172, l_shoulder_roll: 0.1, r_elbow: 1.358, r_shoulder_pitch: 0.628, r_shoulder_roll: -0.1}
- beat: 0.875
  pose: {l_elbow: 1.303, l_shoulder_pitch: 0.662, l_shoulder_roll: 0.1, r_elbow: 0.547, r_shoulder_pitch: 1.138, r_shoulder_roll: -0.1}
- beat: 1.125
  pose: {l_elbow: 1.303, l_shoulder_pitch: 0.662, l_shoulder_roll: 0.1, r_elbow: 0.547, r_shoulder_pitch: 1.138, r_shoulder_roll: -0.1}
- beat: 1.875
  pose: {l_elbow: 0.492, l_shoulder_pitch: 1.172, l_shoulder_roll: 0.1, r_elbow: 1.358, r_shoulder_pitch: 0.628, r_shoulder_roll: -0.1}
- beat: 2.125
  pose: {l_elbow: 0.492, l_shoulder_pitch: 1.172, l_shoulder_roll: 0.1, r_elbow: 1.358, r_shoulder_pitch: 0.628, r_shoulder_roll: -0.1}
- beat: 2.875
  pose: {l_elbow: 1.303, l_shoulder_pitch: 0.662, l_shoulder_roll: 0.1, r_elbow: 0.547, r_shoulder_pitch: 1.138, r_shoulder_roll: -0.1}
- beat: 3.125
  pose: {l_elbow: 1.303, l_shoulder_pitch: 0.662, l_shoulder_roll: 0.1, r_elbow: 0.547, r_shoulder_pitch: 1.138, r_shoulder_roll: -0.1}
- beat: 3.875
  pose: {l_elbow: 0.492, l_shoulder_pitch: 1.172, l_shoulder_roll: 0.1, r_elbow: 1.358, r_shoulder_pitch: 0.628, r_shoulder_roll: -0.1}
- beat: 4.125
  pose: {l_elbow: 0.492, l_shoulder_pitch: 1.172, l_shoulder_roll: 0.1, r_elbow: 1.358, r_shoulder_pitch: 0.628, r_shoulder_roll: -0.1}
- beat: 4.875
  pose: {l_elbow: 1.303, l_shoulder_pitch: 0.662, l_shoulder_roll: 0.1, r_elbow: 0.547, r_shoulder_pitch: 1.138, r_shoulder_roll: -0.1}
- beat: 5.125
  pose: {l_elbow: 1.303, l_shoulder_pitch: 0.662, l_shoulder_roll: 0.1, r_elbow: 0.547, r_shoulder_pitch: 1.138, r_shoulder_roll: -0.1}
- beat: 5.875
  pose: {l_elbow: 0.492, l_shoulder_pitch: 1.172, l_shoulder_roll: 0.1, r_elbow: 1.358, r_shoulder_pitch: 0.628, r_shoulder_roll: -0.1}
- beat: 6.125
  pose: {l_elbow: 0.492, l_shoulder_pitch: 1.172, l_shoulder_roll: 0.1, r_elbow: 1.358, r_shoulder_pitch: 0.628, r_shoulder_roll: -0.1}
- beat: 6.875
  pose: {l_elbow: 1.303, l_shoulder_pitch: 0.662, l_shoulder_roll: 0.1, r_elbow: 0.547, r_shoulder_pitch: 1.138, r_shoulder_roll: -0.1}
- beat: 7.125
  pose: {l_elbow: 1.303, l_shoulder_pitch: 0.662, l_shoulder_roll: 0.1, r_elbow: 0.547, r_shoulder_pitch: 1.138, r_shoulder_roll: -0.1}
- beat: 7.875
  pose: {l_elbow: 0.492, l_shoulder_pitch: 1.172, l_shoulder_roll: 0.1, r_elbow: 1.358, r_shoulder_pitch: 0.628, r_shoulder_roll: -0.1}
- beat: 8.125
  pose: {l_elbow: 0.492, l_shoulder_pitch: 1.172, l_shoulder_roll: 0.1, r_elbow: 1.358, r_shoulder_pitch: 0.628, r_shoulder_roll: -0.1}
- beat: 8.875
  pose: {l_elbow: 1.303, l_shoulder_pitch: 0.662, l_shoulder_roll: 0.1, r_elbow: 0.547, r_shoulder_pitch: 1.138, r_shoulder_roll: -0.1}
- beat: 9.125
  pose: {l_elbow: 1.303, l_shoulder_pitch: 0.662, l_shoulder_roll: 0.1, r_elbow: 0.547, r_shoulder_pitch: 1.138, r_shoulder_roll: -0.1}
- beat: 9.875
  pose: {l_elbow: 0.492, l_shoulder_pitch: 1.172, l_shoulder_roll: 0.1, r_elbow: 1.358, r_shoulder_pitch: 0.628, r_shoulder_roll: -0.1}
- beat: 10.125
  pose: {l_elbow: 0.492, l_shoulder_pitch: 1.172, l_shoulder_roll: 0.1, r_elbow: 1.358, r_shoulder_pitch: 0.628, r_shoulder_roll: -0.1}
- beat: 10.875
  pose: {l_elbow: 1.303, l_shoulder_pitch: 0.662, l_shoulder_roll: 0.1, r_elbow: 0.547, r_shoulder_pitch: 1.138, r_shoulder_roll: -0.1}
- beat: 11.125
  pose: {l_elbow: 1.303, l_shoulder_pitch: 0.662, l_shoulder_roll: 0.1, r_elbow: 0.547, r_shoulder_pitch: 1.138, r_shoulder_roll: -0.1}
- beat: 11.875
  pose: {l_elbow: 0.492, l_shoulder_pitch: 1.172, l_shoulder_roll: 0.1, r_elbow: 1.358, r_shoulder_pitch: 0.628, r_shoulder_roll: -0.1}
- beat: 12.125
  pose: {l_elbow: 0.492, l_shoulder_pitch: 1.172, l_shoulder_roll: 0.1, r_elbow: 1.358, r_shoulder_pitch: 0.628, r_shoulder_roll: -0.1}
- beat: 12.875
  pose: {l_elbow: 1.303, l_shoulder_pitch: 0.662, l_shoulder_roll: 0.1, r_elbow: 0.547, r_shoulder_pitch: 1.138, r_shoulder_roll: -0.1}
- beat: 13.125
  pose: {l_elbow: 1.303, l_shoulder_pitch: 0.662, l_shoulder_roll: 0.1, r_elbow: 0.547, r_shoulder_pitch: 1.138, r_shoulder_roll: -0.1}
- beat: 13.875
  pose: {l_elbow: 0.492, l_shoulder_pitch: 1.172, l_shoulder_roll: 0.1, r_elbow: 1.358, r_shoulder_pitch: 0.628, r_shoulder_roll: -0.1}
- beat: 14.125
  pose: {l_elbow: 0.492, l_shoulder_pitch: 1.172, l_shoulder_roll: 0.1, r_elbow: 1.358, r_shoulder_pitch: 0.628, r_shoulder_roll: -0.1}
- beat: 14.875
  pose: {l_elbow: 1.303, l_shoulder_pitch: 0.662, l_shoulder_roll: 0.1, r_elbow: 0.547, r_shoulder_pitch: 1.138, r_shoulder_roll: -0.1}
- beat: 15.125
  pose: {l_elbow: 1.303, l_shoulder_pitch: 0.662, l_shoulder_roll: 0.1, r_elbow: 0.547, r_shoulder_pitch: 1.138, r_shoulder_roll: -0.1}
- beat: 15.875
  pose: {l_elbow: 0.492, l_shoulder_pitch: 1.172, l_shoulder_roll: 0.1, r_elbow: 1.358, r_shoulder_pitch: 0.628, r_shoulder_roll: -0.1}
- beat: 16
  pose: {l_elbow: 0.492, l_shoulder_pitch: 1.172, l_shoulder_roll: 0.1, r_elbow: 1.358, r_shoulder_pitch: 0.628, r_shoulder_roll: -0.1}
