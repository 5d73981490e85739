# composed by motion_library.choreography; edit freely
name: chicken_twist
beats: 16
tempo_bpm: 112
description: arms flap then flap, legs twist_fast, head nod
tags: [arms, flap, twist]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 1.198, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: 0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -1.198}
- beat: 1
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 0.415, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -0.415}
- beat: 2
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 1.198, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: 0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -1.198}
- beat: 3
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 0.415, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -0.415}
- beat: 4
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 1.198, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: 0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -1.198}
- beat: 5
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 0.415, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -0.415}
- beat: 6
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 1.198, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: 0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -1.198}
- beat: 7
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 0.415, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -0.415}
- beat: 8
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 1.198, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: 0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -1.198}
- beat: 9
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 0.415, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -0.415}
- beat: 10
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 1.198, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: 0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -1.198}
- beat: 11
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 0.415, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -0.415}
- beat: 12
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 1.198, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: 0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -1.198}
- beat: 13
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 0.415, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -0.415}
- beat: 14
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 1.198, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: 0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -1.198}
- beat: 15
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 0.415, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -0.415}
- beat: 16
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 1.198, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: 0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -1.198}
