# composed by motion_library.choreography; edit freely
name: disco
beats: 16
tempo_bpm: 120
description: arms disco_point then disco_point, legs sway, head look_left
tags: [arms, point, sway]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: -0.12, l_elbow: 0.061, l_hip_roll: 0.12, l_shoulder_pitch: 1.717, l_shoulder_roll: 0.606, r_ankle_roll: -0.12, r_elbow: 0.6, r_hip_roll: 0.12, r_shoulder_roll: -0.3}
- beat: 0.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: -0.12, l_elbow: 0.061, l_hip_roll: 0.12, l_shoulder_pitch: 1.717, l_shoulder_roll: 0.606, r_ankle_roll: -0.12, r_elbow: 0.6, r_hip_roll: 0.12, r_shoulder_roll: -0.3}
- beat: 0.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.074, l_shoulder_pitch: 0.986, l_shoulder_roll: 0.362, r_elbow: 0.6, r_shoulder_roll: -0.3}
- beat: 1.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.074, l_shoulder_pitch: 0.986, l_shoulder_roll: 0.362, r_elbow: 0.6, r_shoulder_roll: -0.3}
- beat: 1.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: 0.12, l_elbow: 0.088, l_hip_roll: -0.12, l_shoulder_pitch: 0.256, l_shoulder_roll: 0.119, r_ankle_roll: 0.12, r_elbow: 0.6, r_hip_roll: -0.12, r_shoulder_roll: -0.3}
- beat: 2.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: 0.12, l_elbow: 0.088, l_hip_roll: -0.12, l_shoulder_pitch: 0.256, l_shoulder_roll: 0.119, r_ankle_roll: 0.12, r_elbow: 0.6, r_hip_roll: -0.12, r_shoulder_roll: -0.3}
- beat: 2.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.074, l_shoulder_pitch: 0.986, l_shoulder_roll: 0.362, r_elbow: 0.6, r_shoulder_roll: -0.3}
- beat: 3.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.074, l_shoulder_pitch: 0.986, l_shoulder_roll: 0.362, r_elbow: 0.6, r_shoulder_roll: -0.3}
- beat: 3.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: -0.12, l_elbow: 0.061, l_hip_roll: 0.12, l_shoulder_pitch: 1.717, l_shoulder_roll: 0.606, r_ankle_roll: -0.12, r_elbow: 0.6, r_hip_roll: 0.12, r_shoulder_roll: -0.3}
- beat: 4.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: -0.12, l_elbow: 0.061, l_hip_roll: 0.12, l_shoulder_pitch: 1.717, l_shoulder_roll: 0.606, r_ankle_roll: -0.12, r_elbow: 0.6, r_hip_roll: 0.12, r_shoulder_roll: -0.3}
- beat: 4.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.074, l_shoulder_pitch: 0.986, l_shoulder_roll: 0.362, r_elbow: 0.6, r_shoulder_roll: -0.3}
- beat: 5.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.074, l_shoulder_pitch: 0.986, l_shoulder_roll: 0.362, r_elbow: 0.6, r_shoulder_roll: -0.3}
- beat: 5.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: 0.12, l_elbow: 0.088, l_hip_roll: -0.12, l_shoulder_pitch: 0.256, l_shoulder_roll: 0.119, r_ankle_roll: 0.12, r_elbow: 0.6, r_hip_roll: -0.12, r_shoulder_roll: -0.3}
- beat: 6.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: 0.12, l_elbow: 0.088, l_hip_roll: -0.12, l_shoulder_pitch: 0.256, l_shoulder_roll: 0.119, r_ankle_roll: 0.12, r_elbow: 0.6, r_hip_roll: -0.12, r_shoulder_roll: -0.3}
- beat: 6.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.074, l_shoulder_pitch: 0.986, l_shoulder_roll: 0.362, r_elbow: 0.6, r_shoulder_roll: -0.3}
- beat: 7.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.074, l_shoulder_pitch: 0.986, l_shoulder_roll: 0.362, r_elbow: 0.6, r_shoulder_roll: -0.3}
- beat: 7.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: -0.12, l_elbow: 0.061, l_hip_roll: 0.12, l_shoulder_pitch: 1.717, l_shoulder_roll: 0.606, r_ankle_roll: -0.12, r_elbow: 0.6, r_hip_roll: 0.12, r_shoulder_roll: -0.3}
- beat: 8.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: -0.12, l_elbow: 0.061, l_hip_roll: 0.12, l_shoulder_pitch: 1.717, l_shoulder_roll: 0.606, r_ankle_roll: -0.12, r_elbow: 0.6, r_hip_roll: 0.12, r_shoulder_roll: -0.3}
- beat: 8.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.074, l_shoulder_pitch: 0.986, l_shoulder_roll: 0.362, r_elbow: 0.6, r_shoulder_roll: -0.3}
- beat: 9.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.074, l_shoulder_pitch: 0.986, l_shoulder_roll: 0.362, r_elbow: 0.6, r_shoulder_roll: -0.3}
- beat: 9.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: 0.12, l_elbow: 0.088, l_hip_roll: -0.12, l_shoulder_pitch: 0.256, l_shoulder_roll: 0.119, r_ankle_roll: 0.12, r_elbow: 0.6, r_hip_roll: -0.12, r_shoulder_roll: -0.3}
- beat: 10.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: 0.12, l_elbow: 0.088, l_hip_roll: -0.12, l_shoulder_pitch: 0.256, l_shoulder_roll: 0.119, r_ankle_roll: 0.12, r_elbow: 0.6, r_hip_roll: -0.12, r_shoulder_roll: -0.3}
- beat: 10.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.074, l_shoulder_pitch: 0.986, l_shoulder_roll: 0.362, r_elbow: 0.6, r_shoulder_roll: -0.3}
- beat: 11.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.074, l_shoulder_pitch: 0.986, l_shoulder_roll: 0.362, r_elbow: 0.6, r_shoulder_roll: -0.3}
- beat: 11.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: -0.12, l_elbow: 0.061, l_hip_roll: 0.12, l_shoulder_pitch: 1.717, l_shoulder_roll: 0.606, r_ankle_roll: -0.12, r_elbow: 0.6, r_hip_roll: 0.12, r_shoulder_roll: -0.3}
- beat: 12.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: -0.12, l_elbow: 0.061, l_hip_roll: 0.12, l_shoulder_pitch: 1.717, l_shoulder_roll: 0.606, r_ankle_roll: -0.12, r_elbow: 0.6, r_hip_roll: 0.12, r_shoulder_roll: -0.3}
- beat: 12.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.074, l_shoulder_pitch: 0.986, l_shoulder_roll: 0.362, r_elbow: 0.6, r_shoulder_roll: -0.3}
- beat: 13.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.074, l_shoulder_pitch: 0.986, l_shoulder_roll: 0.362, r_elbow: 0.6, r_shoulder_roll: -0.3}
- beat: 13.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: 0.12, l_elbow: 0.088, l_hip_roll: -0.12, l_shoulder_pitch: 0.256, l_shoulder_roll: 0.119, r_ankle_roll: 0.12, r_elbow: 0.6, r_hip_roll: -0.12, r_shoulder_roll: -0.3}
- beat: 14.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: 0.12, l_elbow: 0.088, l_hip_roll: -0.12, l_shoulder_pitch: 0.256, l_shoulder_roll: 0.119, r_ankle_roll: 0.12, r_elbow: 0.6, r_hip_roll: -0.12, r_shoulder_roll: -0.3}
- beat: 14.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.074, l_shoulder_pitch: 0.986, l_shoulder_roll: 0.362, r_elbow: 0.6, r_shoulder_roll: -0.3}
- beat: 15.125
  pose: {head_pan: 0.6, head_tilt: 0.2, l_elbow: 0.074, l_shoulder_pitch: 0.986, l_shoulder_roll: 0.362, r_elbow: 0.6, r_shoulder_roll: -0.3}
- beat: 15.875
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: -0.12, l_elbow: 0.061, l_hip_roll: 0.12, l_shoulder_pitch: 1.717, l_shoulder_roll: 0.606, r_ankle_roll: -0.12, r_elbow: 0.6, r_hip_roll: 0.12, r_shoulder_roll: -0.3}
- beat: 16
  pose: {head_pan: 0.6, head_tilt: 0.2, l_ankle_roll: -0.12, l_elbow: 0.061, l_hip_roll: 0.12, l_shoulder_pitch: 1.717, l_shoulder_roll: 0.606, r_ankle_roll: -0.12, r_elbow: 0.6, r_hip_roll: 0.12, r_shoulder_roll: -0.3}
