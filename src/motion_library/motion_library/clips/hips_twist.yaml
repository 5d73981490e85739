# composed by motion_library.choreography; edit freely
name: hips_twist
beats: 16
tempo_bpm: 104
description: arms hips_hands then hips_hands, legs twist, head still
tags: [hips, twist]
mirrorable: false
keyframes:
- beat: 0
  pose: {l_elbow: 1.9, l_hip_yaw: 0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: 0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 1
  pose: {l_elbow: 1.9, l_hip_yaw: 0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: 0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 2
  pose: {l_elbow: 1.9, l_hip_yaw: -0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: -0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 3
  pose: {l_elbow: 1.9, l_hip_yaw: -0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: -0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 4
  pose: {l_elbow: 1.9, l_hip_yaw: 0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: 0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 5
  pose: {l_elbow: 1.9, l_hip_yaw: 0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: 0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 6
  pose: {l_elbow: 1.9, l_hip_yaw: -0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: -0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 7
  pose: {l_elbow: 1.9, l_hip_yaw: -0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: -0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 8
  pose: {l_elbow: 1.9, l_hip_yaw: 0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: 0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 9
  pose: {l_elbow: 1.9, l_hip_yaw: 0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: 0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 10
  pose: {l_elbow: 1.9, l_hip_yaw: -0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: -0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 11
  pose: {l_elbow: 1.9, l_hip_yaw: -0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: -0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 12
  pose: {l_elbow: 1.9, l_hip_yaw: 0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: 0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 13
  pose: {l_elbow: 1.9, l_hip_yaw: 0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: 0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 14
  pose: {l_elbow: 1.9, l_hip_yaw: -0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: -0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 15
  pose: {l_elbow: 1.9, l_hip_yaw: -0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: -0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 16
  pose: {l_elbow: 1.9, l_hip_yaw: 0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: 0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
