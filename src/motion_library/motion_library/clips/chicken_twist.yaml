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
- beat: 0.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 1.198, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: 0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -1.198}
- beat: 0.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 0.415, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -0.415}
- beat: 1.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 0.415, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -0.415}
- beat: 1.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 1.198, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: 0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -1.198}
- beat: 2.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 1.198, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: 0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -1.198}
- beat: 2.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 0.415, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -0.415}
- beat: 3.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 0.415, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -0.415}
- beat: 3.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 1.198, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: 0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -1.198}
- beat: 4.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 1.198, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: 0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -1.198}
- beat: 4.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 0.415, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -0.415}
- beat: 5.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 0.415, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -0.415}
- beat: 5.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 1.198, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: 0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -1.198}
- beat: 6.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 1.198, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: 0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -1.198}
- beat: 6.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 0.415, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -0.415}
- beat: 7.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 0.415, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -0.415}
- beat: 7.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 1.198, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: 0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -1.198}
- beat: 8.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 1.198, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: 0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -1.198}
- beat: 8.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 0.415, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -0.415}
- beat: 9.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 0.415, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -0.415}
- beat: 9.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 1.198, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: 0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -1.198}
- beat: 10.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 1.198, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: 0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -1.198}
- beat: 10.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 0.415, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -0.415}
- beat: 11.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 0.415, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -0.415}
- beat: 11.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 1.198, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: 0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -1.198}
- beat: 12.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 1.198, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: 0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -1.198}
- beat: 12.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 0.415, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -0.415}
- beat: 13.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 0.415, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -0.415}
- beat: 13.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 1.198, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: 0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -1.198}
- beat: 14.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 1.198, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: 0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -1.198}
- beat: 14.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 0.415, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -0.415}
- beat: 15.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: -0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 0.415, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: -0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -0.415}
- beat: 15.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 1.198, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: 0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -1.198}
- beat: 16
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.43, l_elbow: 1.9, l_hip_pitch: 0.43, l_hip_yaw: 0.13, l_knee: 0.86, l_shoulder_pitch: 0.1, l_shoulder_roll: 1.198, r_ankle_pitch: 0.43, r_elbow: 1.9, r_hip_pitch: 0.43,
    r_hip_yaw: 0.13, r_knee: 0.86, r_shoulder_pitch: 0.1, r_shoulder_roll: -1.198}
