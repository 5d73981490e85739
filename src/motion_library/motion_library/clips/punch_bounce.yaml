# composed by motion_library.choreography; edit freely
name: punch_bounce
beats: 16
tempo_bpm: 128
description: arms punch_alt then punch_up, legs bounce_slow, head nod
tags: [arms, punch, bounce]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.631, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.389, l_shoulder_roll: 0.152, r_ankle_pitch: 0.55, r_elbow: 1.273, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 0.947, r_shoulder_roll: -0.155}
- beat: 1
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.201, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.03, l_shoulder_roll: 0.152, r_ankle_pitch: 0.37, r_elbow: 0.702, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.305, r_shoulder_roll: -0.155}
- beat: 2
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.631, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.389, l_shoulder_roll: 0.152, r_ankle_pitch: 0.55, r_elbow: 1.273, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 0.947, r_shoulder_roll: -0.155}
- beat: 3
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.201, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.03, l_shoulder_roll: 0.152, r_ankle_pitch: 0.37, r_elbow: 0.702, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.305, r_shoulder_roll: -0.155}
- beat: 4
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.631, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.389, l_shoulder_roll: 0.152, r_ankle_pitch: 0.55, r_elbow: 1.273, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 0.947, r_shoulder_roll: -0.155}
- beat: 5
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.201, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.03, l_shoulder_roll: 0.152, r_ankle_pitch: 0.37, r_elbow: 0.702, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.305, r_shoulder_roll: -0.155}
- beat: 6
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.631, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.389, l_shoulder_roll: 0.152, r_ankle_pitch: 0.55, r_elbow: 1.273, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 0.947, r_shoulder_roll: -0.155}
- beat: 7
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.201, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.03, l_shoulder_roll: 0.152, r_ankle_pitch: 0.37, r_elbow: 0.702, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.305, r_shoulder_roll: -0.155}
- beat: 8
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.647, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.796, l_shoulder_roll: 0.184, r_ankle_pitch: 0.55, r_elbow: 1.305, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 1.028, r_shoulder_roll: -0.221}
- beat: 9
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.234, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.111, l_shoulder_roll: 0.217, r_ankle_pitch: 0.37, r_elbow: 0.718, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.713, r_shoulder_roll: -0.188}
- beat: 10
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.647, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.796, l_shoulder_roll: 0.184, r_ankle_pitch: 0.55, r_elbow: 1.305, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 1.028, r_shoulder_roll: -0.221}
- beat: 11
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.234, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.111, l_shoulder_roll: 0.217, r_ankle_pitch: 0.37, r_elbow: 0.718, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.713, r_shoulder_roll: -0.188}
- beat: 12
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.647, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.796, l_shoulder_roll: 0.184, r_ankle_pitch: 0.55, r_elbow: 1.305, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 1.028, r_shoulder_roll: -0.221}
- beat: 13
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.234, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.111, l_shoulder_roll: 0.217, r_ankle_pitch: 0.37, r_elbow: 0.718, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.713, r_shoulder_roll: -0.188}
- beat: 14
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.647, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.796, l_shoulder_roll: 0.184, r_ankle_pitch: 0.55, r_elbow: 1.305, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 1.028, r_shoulder_roll: -0.221}
- beat: 15
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.234, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.111, l_shoulder_roll: 0.217, r_ankle_pitch: 0.37, r_elbow: 0.718, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.713, r_shoulder_roll: -0.188}
- beat: 16
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.647, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.796, l_shoulder_roll: 0.184, r_ankle_pitch: 0.55, r_elbow: 1.305, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 1.028, r_shoulder_roll: -0.221}
