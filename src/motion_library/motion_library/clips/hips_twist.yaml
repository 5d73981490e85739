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
- beat: 0.125
  pose: {l_elbow: 1.9, l_hip_yaw: 0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: 0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 0.875
  pose: {l_elbow: 1.9, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 1.125
  pose: {l_elbow: 1.9, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 1.875
  pose: {l_elbow: 1.9, l_hip_yaw: -0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: -0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 2.125
  pose: {l_elbow: 1.9, l_hip_yaw: -0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: -0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 2.875
  pose: {l_elbow: 1.9, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 3.125
  pose: {l_elbow: 1.9, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 3.875
  pose: {l_elbow: 1.9, l_hip_yaw: 0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: 0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 4.125
  pose: {l_elbow: 1.9, l_hip_yaw: 0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: 0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 4.875
  pose: {l_elbow: 1.9, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 5.125
  pose: {l_elbow: 1.9, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 5.875
  pose: {l_elbow: 1.9, l_hip_yaw: -0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: -0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 6.125
  pose: {l_elbow: 1.9, l_hip_yaw: -0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: -0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 6.875
  pose: {l_elbow: 1.9, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 7.125
  pose: {l_elbow: 1.9, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 7.875
  pose: {l_elbow: 1.9, l_hip_yaw: 0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: 0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 8.125
  pose: {l_elbow: 1.9, l_hip_yaw: 0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: 0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 8.875
  pose: {l_elbow: 1.9, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 9.125
  pose: {l_elbow: 1.9, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 9.875
  pose: {l_elbow: 1.9, l_hip_yaw: -0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: -0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 10.125
  pose: {l_elbow: 1.9, l_hip_yaw: -0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: -0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 10.875
  pose: {l_elbow: 1.9, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 11.125
  pose: {l_elbow: 1.9, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 11.875
  pose: {l_elbow: 1.9, l_hip_yaw: 0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: 0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 12.125
  pose: {l_elbow: 1.9, l_hip_yaw: 0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: 0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 12.875
  pose: {l_elbow: 1.9, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 13.125
  pose: {l_elbow: 1.9, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 13.875
  pose: {l_elbow: 1.9, l_hip_yaw: -0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: -0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 14.125
  pose: {l_elbow: 1.9, l_hip_yaw: -0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: -0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 14.875
  pose: {l_elbow: 1.9, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 15.125
  pose: {l_elbow: 1.9, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 15.875
  pose: {l_elbow: 1.9, l_hip_yaw: 0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: 0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
- beat: 16
  pose: {l_elbow: 1.9, l_hip_yaw: 0.16, l_shoulder_pitch: -0.2, l_shoulder_roll: 0.9, r_elbow: 1.9, r_hip_yaw: 0.16, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.9}
