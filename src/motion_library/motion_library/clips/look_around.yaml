# composed by motion_library.choreography; edit freely
name: look_around
beats: 16
tempo_bpm: 84
description: arms rest then hips_hands, legs still, head turn
tags: [head]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_pan: 0.5, l_elbow: 0.689, l_shoulder_pitch: -0.027, l_shoulder_roll: 0.338, r_elbow: 0.689, r_shoulder_pitch: -0.027, r_shoulder_roll: -0.338}
- beat: 0.125
  pose: {head_pan: 0.5, l_elbow: 0.689, l_shoulder_pitch: -0.027, l_shoulder_roll: 0.338, r_elbow: 0.689, r_shoulder_pitch: -0.027, r_shoulder_roll: -0.338}
- beat: 0.875
  pose: {l_elbow: 0.689, l_shoulder_pitch: -0.027, l_shoulder_roll: 0.338, r_elbow: 0.689, r_shoulder_pitch: -0.027, r_shoulder_roll: -0.338}
- beat: 1.125
  pose: {l_elbow: 0.689, l_shoulder_pitch: -0.027, l_shoulder_roll: 0.338, r_elbow: 0.689, r_shoulder_pitch: -0.027, r_shoulder_roll: -0.338}
- beat: 1.875
  pose: {head_pan: -0.5, l_elbow: 0.689, l_shoulder_pitch: -0.027, l_shoulder_roll: 0.338, r_elbow: 0.689, r_shoulder_pitch: -0.027, r_shoulder_roll: -0.338}
- beat: 2.125
  pose: {head_pan: -0.5, l_elbow: 0.689, l_shoulder_pitch: -0.027, l_shoulder_roll: 0.338, r_elbow: 0.689, r_shoulder_pitch: -0.027, r_shoulder_roll: -0.338}
- beat: 2.875
  pose: {l_elbow: 0.689, l_shoulder_pitch: -0.027, l_shoulder_roll: 0.338, r_elbow: 0.689, r_shoulder_pitch: -0.027, r_shoulder_roll: -0.338}
- beat: 3.125
  pose: {l_elbow: 0.689, l_shoulder_pitch: -0.027, l_shoulder_roll: 0.338, r_elbow: 0.689, r_shoulder_pitch: -0.027, r_shoulder_roll: -0.338}
- beat: 3.875
  pose: {head_pan: 0.5, l_elbow: 0.689, l_shoulder_pitch: -0.027, l_shoulder_roll: 0.338, r_elbow: 0.689, r_shoulder_pitch: -0.027, r_shoulder_roll: -0.338}
- beat: 4.125
  pose: {head_pan: 0.5, l_elbow: 0.689, l_shoulder_pitch: -0.027, l_shoulder_roll: 0.338, r_elbow: 0.689, r_shoulder_pitch: -0.027, r_shoulder_roll: -0.338}
- beat: 4.875
  pose: {l_elbow: 0.689, l_shoulder_pitch: -0.027, l_shoulder_roll: 0.338, r_elbow: 0.689, r_shoulder_pitch: -0.027, r_shoulder_roll: -0.338}
- beat: 5.125
  pose: {l_elbow: 0.689, l_shoulder_pitch: -0.027, l_shoulder_roll: 0.338, r_elbow: 0.689, r_shoulder_pitch: -0.027, r_shoulder_roll: -0.338}
- beat: 5.875
  pose: {head_pan: -0.5, l_elbow: 0.689, l_shoulder_pitch: -0.027, l_shoulder_roll: 0.338, r_elbow: 0.689, r_shoulder_pitch: -0.027, r_shoulder_roll: -0.338}
- beat: 6.125
  pose: {head_pan: -0.5, l_elbow: 0.689, l_shoulder_pitch: -0.027, l_shoulder_roll: 0.338, r_elbow: 0.689, r_shoulder_pitch: -0.027, r_shoulder_roll: -0.338}
- beat: 6.875
  pose: {l_elbow: 0.689, l_shoulder_pitch: -0.027, l_shoulder_roll: 0.338, r_elbow: 0.689, r_shoulder_pitch: -0.027, r_shoulder_roll: -0.338}
- beat: 7.125
  pose: {l_elbow: 0.689, l_shoulder_pitch: -0.027, l_shoulder_roll: 0.338, r_elbow: 0.689, r_shoulder_pitch: -0.027, r_shoulder_roll: -0.338}
- beat: 7.875
  pose: {head_pan: 0.5, l_elbow: 1.732, l_shoulder_pitch: -0.176, l_shoulder_roll: 0.822, r_elbow: 1.732, r_shoulder_pitch: -0.176, r_shoulder_roll: -0.822}
- beat: 8.125
  pose: {head_pan: 0.5, l_elbow: 1.732, l_shoulder_pitch: -0.176, l_shoulder_roll: 0.822, r_elbow: 1.732, r_shoulder_pitch: -0.176, r_shoulder_roll: -0.822}
- beat: 8.875
  pose: {l_elbow: 1.732, l_shoulder_pitch: -0.176, l_shoulder_roll: 0.822, r_elbow: 1.732, r_shoulder_pitch: -0.176, r_shoulder_roll: -0.822}
- beat: 9.125
  pose: {l_elbow: 1.732, l_shoulder_pitch: -0.176, l_shoulder_roll: 0.822, r_elbow: 1.732, r_shoulder_pitch: -0.176, r_shoulder_roll: -0.822}
- beat: 9.875
  pose: {head_pan: -0.5, l_elbow: 1.732, l_shoulder_pitch: -0.176, l_shoulder_roll: 0.822, r_elbow: 1.732, r_shoulder_pitch: -0.176, r_shoulder_roll: -0.822}
- beat: 10.125
  pose: {head_pan: -0.5, l_elbow: 1.732, l_shoulder_pitch: -0.176, l_shoulder_roll: 0.822, r_elbow: 1.732, r_shoulder_pitch: -0.176, r_shoulder_roll: -0.822}
- beat: 10.875
  pose: {l_elbow: 1.732, l_shoulder_pitch: -0.176, l_shoulder_roll: 0.822, r_elbow: 1.732, r_shoulder_pitch: -0.176, r_shoulder_roll: -0.822}
- beat: 11.125
  pose: {l_elbow: 1.732, l_shoulder_pitch: -0.176, l_shoulder_roll: 0.822, r_elbow: 1.732, r_shoulder_pitch: -0.176, r_shoulder_roll: -0.822}
- beat: 11.875
  pose: {head_pan: 0.5, l_elbow: 1.732, l_shoulder_pitch: -0.176, l_shoulder_roll: 0.822, r_elbow: 1.732, r_shoulder_pitch: -0.176, r_shoulder_roll: -0.822}
- beat: 12.125
  pose: {head_pan: 0.5, l_elbow: 1.732, l_shoulder_pitch: -0.176, l_shoulder_roll: 0.822, r_elbow: 1.732, r_shoulder_pitch: -0.176, r_shoulder_roll: -0.822}
- beat: 12.875
  pose: {l_elbow: 1.732, l_shoulder_pitch: -0.176, l_shoulder_roll: 0.822, r_elbow: 1.732, r_shoulder_pitch: -0.176, r_shoulder_roll: -0.822}
- beat: 13.125
  pose: {l_elbow: 1.732, l_shoulder_pitch: -0.176, l_shoulder_roll: 0.822, r_elbow: 1.732, r_shoulder_pitch: -0.176, r_shoulder_roll: -0.822}
- beat: 13.875
  pose: {head_pan: -0.5, l_elbow: 1.732, l_shoulder_pitch: -0.176, l_shoulder_roll: 0.822, r_elbow: 1.732, r_shoulder_pitch: -0.176, r_shoulder_roll: -0.822}
- beat: 14.125
  pose: {head_pan: -0.5, l_elbow: 1.732, l_shoulder_pitch: -0.176, l_shoulder_roll: 0.822, r_elbow: 1.732, r_shoulder_pitch: -0.176, r_shoulder_roll: -0.822}
- beat: 14.875
  pose: {l_elbow: 1.732, l_shoulder_pitch: -0.176, l_shoulder_roll: 0.822, r_elbow: 1.732, r_shoulder_pitch: -0.176, r_shoulder_roll: -0.822}
- beat: 15.125
  pose: {l_elbow: 1.732, l_shoulder_pitch: -0.176, l_shoulder_roll: 0.822, r_elbow: 1.732, r_shoulder_pitch: -0.176, r_shoulder_roll: -0.822}
- beat: 15.875
  pose: {head_pan: 0.5, l_elbow: 1.732, l_shoulder_pitch: -0.176, l_shoulder_roll: 0.822, r_elbow: 1.732, r_shoulder_pitch: -0.176, r_shoulder_roll: -0.822}
- beat: 16
  pose: {head_pan: 0.5, l_elbow: 1.732, l_shoulder_pitch: -0.176, l_shoulder_roll: 0.822, r_elbow: 1.732, r_shoulder_pitch: -0.176, r_shoulder_roll: -0.822}
