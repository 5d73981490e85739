# composed by motion_library.choreography; edit freely
name: shoulder_bounce
beats: 16
tempo_bpm: 116
description: arms shoulder_bounce then shoulder_bounce, legs bounce_slow, head nod
tags: [shoulders, bounce]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 1.5, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.6, r_ankle_pitch: 0.55, r_elbow: 1.5, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 0.3, r_shoulder_roll: -0.6}
- beat: 1
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.5, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.5, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 0.3, r_shoulder_roll: -0.2}
- beat: 2
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 1.5, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.6, r_ankle_pitch: 0.55, r_elbow: 1.5, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 0.3, r_shoulder_roll: -0.6}
- beat: 3
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.5, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.5, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 0.3, r_shoulder_roll: -0.2}
- beat: 4
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 1.5, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.6, r_ankle_pitch: 0.55, r_elbow: 1.5, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 0.3, r_shoulder_roll: -0.6}
- beat: 5
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.5, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.5, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 0.3, r_shoulder_roll: -0.2}
- beat: 6
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 1.5, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.6, r_ankle_pitch: 0.55, r_elbow: 1.5, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 0.3, r_shoulder_roll: -0.6}
- beat: 7
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.5, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.5, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 0.3, r_shoulder_roll: -0.2}
- beat: 8
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 1.5, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.6, r_ankle_pitch: 0.55, r_elbow: 1.5, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 0.3, r_shoulder_roll: -0.6}
- beat: 9
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.5, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.5, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 0.3, r_shoulder_roll: -0.2}
- beat: 10
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 1.5, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.6, r_ankle_pitch: 0.55, r_elbow: 1.5, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 0.3, r_shoulder_roll: -0.6}
- beat: 11
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.5, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.5, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 0.3, r_shoulder_roll: -0.2}
- beat: 12
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 1.5, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.6, r_ankle_pitch: 0.55, r_elbow: 1.5, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 0.3, r_shoulder_roll: -0.6}
- beat: 13
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.5, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.5, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 0.3, r_shoulder_roll: -0.2}
- beat: 14
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 1.5, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.6, r_ankle_pitch: 0.55, r_elbow: 1.5, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 0.3, r_shoulder_roll: -0.6}
- beat: 15
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.5, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 1.5, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 0.3, r_shoulder_roll: -0.2}
- beat: 16
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 1.5, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.3, l_shoulder_roll: 0.6, r_ankle_pitch: 0.55, r_elbow: 1.5, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 0.3, r_shoulder_roll: -0.6}
