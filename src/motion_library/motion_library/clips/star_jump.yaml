# composed by motion_library.choreography; edit freely
name: star_jump
beats: 16
tempo_bpm: 88
description: arms star then star, legs squat, head look_up
tags: [arms, star, squat]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.7, l_elbow: 0.172, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_roll: 2.013, r_ankle_pitch: 0.7, r_elbow: 0.172, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_roll: -2.013}
- beat: 1
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.7, l_elbow: 0.172, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_roll: 2.013, r_ankle_pitch: 0.7, r_elbow: 0.172, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_roll: -2.013}
- beat: 2
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.7, l_elbow: 0.172, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_roll: 2.013, r_ankle_pitch: 0.7, r_elbow: 0.172, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_roll: -2.013}
- beat: 3
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.7, l_elbow: 0.172, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_roll: 2.013, r_ankle_pitch: 0.7, r_elbow: 0.172, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_roll: -2.013}
- beat: 4
  pose: {head_tilt: -0.1, l_elbow: 0.419, l_shoulder_roll: 0.685, r_elbow: 0.419, r_shoulder_roll: -0.685}
- beat: 5
  pose: {head_tilt: -0.1, l_elbow: 0.419, l_shoulder_roll: 0.685, r_elbow: 0.419, r_shoulder_roll: -0.685}
- beat: 6
  pose: {head_tilt: -0.1, l_elbow: 0.419, l_shoulder_roll: 0.685, r_elbow: 0.419, r_shoulder_roll: -0.685}
- beat: 7
  pose: {head_tilt: -0.1, l_elbow: 0.419, l_shoulder_roll: 0.685, r_elbow: 0.419, r_shoulder_roll: -0.685}
- beat: 8
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.7, l_elbow: 0.172, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_roll: 2.013, r_ankle_pitch: 0.7, r_elbow: 0.172, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_roll: -2.013}
- beat: 9
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.7, l_elbow: 0.172, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_roll: 2.013, r_ankle_pitch: 0.7, r_elbow: 0.172, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_roll: -2.013}
- beat: 10
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.7, l_elbow: 0.172, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_roll: 2.013, r_ankle_pitch: 0.7, r_elbow: 0.172, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_roll: -2.013}
- beat: 11
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.7, l_elbow: 0.172, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_roll: 2.013, r_ankle_pitch: 0.7, r_elbow: 0.172, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_roll: -2.013}
- beat: 12
  pose: {head_tilt: -0.1, l_elbow: 0.419, l_shoulder_roll: 0.685, r_elbow: 0.419, r_shoulder_roll: -0.685}
- beat: 13
  pose: {head_tilt: -0.1, l_elbow: 0.419, l_shoulder_roll: 0.685, r_elbow: 0.419, r_shoulder_roll: -0.685}
- beat: 14
  pose: {head_tilt: -0.1, l_elbow: 0.419, l_shoulder_roll: 0.685, r_elbow: 0.419, r_shoulder_roll: -0.685}
- beat: 15
  pose: {head_tilt: -0.1, l_elbow: 0.419, l_shoulder_roll: 0.685, r_elbow: 0.419, r_shoulder_roll: -0.685}
- beat: 16
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.7, l_elbow: 0.172, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_roll: 2.013, r_ankle_pitch: 0.7, r_elbow: 0.172, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_roll: -2.013}
