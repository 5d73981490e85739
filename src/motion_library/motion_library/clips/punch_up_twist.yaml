# composed by motion_library.choreography; edit freely
name: punch_up_twist
beats: 16
tempo_bpm: 120
description: arms punch_up then punch_up, legs twist_fast, head still
tags: [arms, punch, twist]
mirrorable: false
keyframes:
- beat: 0
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.652, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 2.055, l_shoulder_roll: 0.231, r_ankle_pitch: 0.43, r_elbow: 1.348, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 1.245, r_shoulder_roll: -0.269}
- beat: 0.125
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.652, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 2.055, l_shoulder_roll: 0.231, r_ankle_pitch: 0.43, r_elbow: 1.348, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 1.245, r_shoulder_roll: -0.269}
- beat: 0.875
  pose: {l_ankle_pitch: 0.43, l_elbow: 1.279, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 1.325, l_shoulder_roll: 0.265, r_ankle_pitch: 0.43, r_elbow: 0.721, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 1.975, r_shoulder_roll: -0.235}
- beat: 1.125
  pose: {l_ankle_pitch: 0.43, l_elbow: 1.279, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 1.325, l_shoulder_roll: 0.265, r_ankle_pitch: 0.43, r_elbow: 0.721, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 1.975, r_shoulder_roll: -0.235}
- beat: 1.875
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.652, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 2.055, l_shoulder_roll: 0.231, r_ankle_pitch: 0.43, r_elbow: 1.348, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 1.245, r_shoulder_roll: -0.269}
- beat: 2.125
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.652, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 2.055, l_shoulder_roll: 0.231, r_ankle_pitch: 0.43, r_elbow: 1.348, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 1.245, r_shoulder_roll: -0.269}
- beat: 2.875
  pose: {l_ankle_pitch: 0.43, l_elbow: 1.279, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 1.325, l_shoulder_roll: 0.265, r_ankle_pitch: 0.43, r_elbow: 0.721, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 1.975, r_shoulder_roll: -0.235}
- beat: 3.125
  pose: {l_ankle_pitch: 0.43, l_elbow: 1.279, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 1.325, l_shoulder_roll: 0.265, r_ankle_pitch: 0.43, r_elbow: 0.721, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 1.975, r_shoulder_roll: -0.235}
- beat: 3.875
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.652, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 2.055, l_shoulder_roll: 0.231, r_ankle_pitch: 0.43, r_elbow: 1.348, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 1.245, r_shoulder_roll: -0.269}
- beat: 4.125
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.652, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 2.055, l_shoulder_roll: 0.231, r_ankle_pitch: 0.43, r_elbow: 1.348, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 1.245, r_shoulder_roll: -0.269}
- beat: 4.875
  pose: {l_ankle_pitch: 0.43, l_elbow: 1.279, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 1.325, l_shoulder_roll: 0.265, r_ankle_pitch: 0.43, r_elbow: 0.721, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 1.975, r_shoulder_roll: -0.235}
- beat: 5.125
  pose: {l_ankle_pitch: 0.43, l_elbow: 1.279, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 1.325, l_shoulder_roll: 0.265, r_ankle_pitch: 0.43, r_elbow: 0.721, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 1.975, r_shoulder_roll: -0.235}
- beat: 5.875
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.652, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 2.055, l_shoulder_roll: 0.231, r_ankle_pitch: 0.43, r_elbow: 1.348, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 1.245, r_shoulder_roll: -0.269}
- beat: 6.125
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.652, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 2.055, l_shoulder_roll: 0.231, r_ankle_pitch: 0.43, r_elbow: 1.348, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 1.245, r_shoulder_roll: -0.269}
- beat: 6.875
  pose: {l_ankle_pitch: 0.43, l_elbow: 1.279, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 1.325, l_shoulder_roll: 0.265, r_ankle_pitch: 0.43, r_elbow: 0.721, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 1.975, r_shoulder_roll: -0.235}
- beat: 7.125
  pose: {l_ankle_pitch: 0.43, l_elbow: 1.279, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 1.325, l_shoulder_roll: 0.265, r_ankle_pitch: 0.43, r_elbow: 0.721, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 1.975, r_shoulder_roll: -0.235}
- beat: 7.875
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.652, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 2.055, l_shoulder_roll: 0.231, r_ankle_pitch: 0.43, r_elbow: 1.348, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 1.245, r_shoulder_roll: -0.269}
- beat: 8.125
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.652, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 2.055, l_shoulder_roll: 0.231, r_ankle_pitch: 0.43, r_elbow: 1.348, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 1.245, r_shoulder_roll: -0.269}
- beat: 8.875
  pose: {l_ankle_pitch: 0.43, l_elbow: 1.279, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 1.325, l_shoulder_roll: 0.265, r_ankle_pitch: 0.43, r_elbow: 0.721, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 1.975, r_shoulder_roll: -0.235}
- beat: 9.125
  pose: {l_ankle_pitch: 0.43, l_elbow: 1.279, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 1.325, l_shoulder_roll: 0.265, r_ankle_pitch: 0.43, r_elbow: 0.721, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 1.975, r_shoulder_roll: -0.235}
- beat: 9.875
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.652, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 2.055, l_shoulder_roll: 0.231, r_ankle_pitch: 0.43, r_elbow: 1.348, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 1.245, r_shoulder_roll: -0.269}
- beat: 10.125
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.652, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 2.055, l_shoulder_roll: 0.231, r_ankle_pitch: 0.43, r_elbow: 1.348, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 1.245, r_shoulder_roll: -0.269}
- beat: 10.875
  pose: {l_ankle_pitch: 0.43, l_elbow: 1.279, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 1.325, l_shoulder_roll: 0.265, r_ankle_pitch: 0.43, r_elbow: 0.721, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 1.975, r_shoulder_roll: -0.235}
- beat: 11.125
  pose: {l_ankle_pitch: 0.43, l_elbow: 1.279, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 1.325, l_shoulder_roll: 0.265, r_ankle_pitch: 0.43, r_elbow: 0.721, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 1.975, r_shoulder_roll: -0.235}
- beat: 11.875
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.652, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 2.055, l_shoulder_roll: 0.231, r_ankle_pitch: 0.43, r_elbow: 1.348, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 1.245, r_shoulder_roll: -0.269}
- beat: 12.125
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.652, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 2.055, l_shoulder_roll: 0.231, r_ankle_pitch: 0.43, r_elbow: 1.348, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 1.245, r_shoulder_roll: -0.269}
- beat: 12.875
  pose: {l_ankle_pitch: 0.43, l_elbow: 1.279, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 1.325, l_shoulder_roll: 0.265, r_ankle_pitch: 0.43, r_elbow: 0.721, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 1.975, r_shoulder_roll: -0.235}
- beat: 13.125
  pose: {l_ankle_pitch: 0.43, l_elbow: 1.279, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 1.325, l_shoulder_roll: 0.265, r_ankle_pitch: 0.43, r_elbow: 0.721, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 1.975, r_shoulder_roll: -0.235}
- beat: 13.875
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.652, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 2.055, l_shoulder_roll: 0.231, r_ankle_pitch: 0.43, r_elbow: 1.348, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 1.245, r_shoulder_roll: -0.269}
- beat: 14.125
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.652, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 2.055, l_shoulder_roll: 0.231, r_ankle_pitch: 0.43, r_elbow: 1.348, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 1.245, r_shoulder_roll: -0.269}
- beat: 14.875
  pose: {l_ankle_pitch: 0.43, l_elbow: 1.279, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 1.325, l_shoulder_roll: 0.265, r_ankle_pitch: 0.43, r_elbow: 0.721, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 1.975, r_shoulder_roll: -0.235}
- beat: 15.125
  pose: {l_ankle_pitch: 0.43, l_elbow: 1.279, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 1.325, l_shoulder_roll: 0.265, r_ankle_pitch: 0.43, r_elbow: 0.721, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 1.975, r_shoulder_roll: -0.235}
- beat: 15.875
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.652, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 2.055, l_shoulder_roll: 0.231, r_ankle_pitch: 0.43, r_elbow: 1.348, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 1.245, r_shoulder_roll: -0.269}
- beat: 16
  pose: {l_ankle_pitch: 0.43, l_elbow: 0.652, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 2.055, l_shoulder_roll: 0.231, r_ankle_pitch: 0.43, r_elbow: 1.348, r_hip_pitch: 0.43, r_hip_yaw: 0.13,
    r_knee: 0.86, r_shoulder_pitch: 1.245, r_shoulder_roll: -0.269}
