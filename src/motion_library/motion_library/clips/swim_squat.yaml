# composed by motion_library.choreography; edit freely
name: swim_squat
beats: 16
tempo_bpm: 86
description: arms swim then swim, legs squat, head still
tags: [arms, swim, squat]
mirrorable: false
keyframes:
- beat: 0
  pose: {l_ankle_pitch: 0.7, l_elbow: 0.3, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 1.463, l_shoulder_roll: 0.3, r_ankle_pitch: 0.7, r_elbow: 0.3, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_pitch: 0.037,
    r_shoulder_roll: -0.3}
- beat: 1
  pose: {l_ankle_pitch: 0.7, l_elbow: 0.3, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 1.463, l_shoulder_roll: 0.3, r_ankle_pitch: 0.7, r_elbow: 0.3, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_pitch: 0.037,
    r_shoulder_roll: -0.3}
- beat: 2
  pose: {l_ankle_pitch: 0.7, l_elbow: 0.3, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 0.104, l_shoulder_roll: 0.3, r_ankle_pitch: 0.7, r_elbow: 0.3, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_pitch: 1.396,
    r_shoulder_roll: -0.3}
- beat: 3
  pose: {l_ankle_pitch: 0.7, l_elbow: 0.3, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 0.104, l_shoulder_roll: 0.3, r_ankle_pitch: 0.7, r_elbow: 0.3, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_pitch: 1.396,
    r_shoulder_roll: -0.3}
- beat: 4
  pose: {l_elbow: 0.3, l_shoulder_pitch: 1.463, l_shoulder_roll: 0.3, r_elbow: 0.3, r_shoulder_pitch: 0.037, r_shoulder_roll: -0.3}
- beat: 5
  pose: {l_elbow: 0.3, l_shoulder_pitch: 1.463, l_shoulder_roll: 0.3, r_elbow: 0.3, r_shoulder_pitch: 0.037, r_shoulder_roll: -0.3}
- beat: 6
  pose: {l_elbow: 0.3, l_shoulder_pitch: 0.104, l_shoulder_roll: 0.3, r_elbow: 0.3, r_shoulder_pitch: 1.396, r_shoulder_roll: -0.3}
- beat: 7
  pose: {l_elbow: 0.3, l_shoulder_pitch: 0.104, l_shoulder_roll: 0.3, r_elbow: 0.3, r_shoulder_pitch: 1.396, r_shoulder_roll: -0.3}
- beat: 8
  pose: {l_ankle_pitch: 0.7, l_elbow: 0.3, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 1.463, l_shoulder_roll: 0.3, r_ankle_pitch: 0.7, r_elbow: 0.3, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_pitch: 0.037,
    r_shoulder_roll: -0.3}
- beat: 9
  pose: {l_ankle_pitch: 0.7, l_elbow: 0.3, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 1.463, l_shoulder_roll: 0.3, r_ankle_pitch: 0.7, r_elbow: 0.3, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_pitch: 0.037,
    r_shoulder_roll: -0.3}
- beat: 10
  pose: {l_ankle_pitch: 0.7, l_elbow: 0.3, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 0.104, l_shoulder_roll: 0.3, r_ankle_pitch: 0.7, r_elbow: 0.3, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_pitch: 1.396,
    r_shoulder_roll: -0.3}
- beat: 11
  pose: {l_ankle_pitch: 0.7, l_elbow: 0.3, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 0.104, l_shoulder_roll: 0.3, r_ankle_pitch: 0.7, r_elbow: 0.3, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_pitch: 1.396,
    r_shoulder_roll: -0.3}
- beat: 12
  pose: {l_elbow: 0.3, l_shoulder_pitch: 1.463, l_shoulder_roll: 0.3, r_elbow: 0.3, r_shoulder_pitch: 0.037, r_shoulder_roll: -0.3}
- beat: 13
  pose: {l_elbow: 0.3, l_shoulder_pitch: 1.463, l_shoulder_roll: 0.3, r_elbow: 0.3, r_shoulder_pitch: 0.037, r_shoulder_roll: -0.3}
- beat: 14
  pose: {l_elbow: 0.3, l_shoulder_pitch: 0.104, l_shoulder_roll: 0.3, r_elbow: 0.3, r_shoulder_pitch: 1.396, r_shoulder_roll: -0.3}
- beat: 15
  pose: {l_elbow: 0.3, l_shoulder_pitch: 0.104, l_shoulder_roll: 0.3, r_elbow: 0.3, r_shoulder_pitch: 1.396, r_shoulder_roll: -0.3}
- beat: 16
  pose: {l_ankle_pitch: 0.7, l_elbow: 0.3, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 1.463, l_shoulder_roll: 0.3, r_ankle_pitch: 0.7, r_elbow: 0.3, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_pitch: 0.037,
    r_shoulder_roll: -0.3}
