# composed by motion_library.choreography; edit freely
name: cross_squat
beats: 16
tempo_bpm: 80
description: arms cross_open then star, legs squat, head still
tags: [arms, cross, squat]
mirrorable: false
keyframes:
- beat: 0
  pose: {l_ankle_pitch: 0.7, l_elbow: 1.436, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 0.747, l_shoulder_roll: 0.222, r_ankle_pitch: 0.7, r_elbow: 1.436, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_pitch: 0.747,
    r_shoulder_roll: -0.222}
- beat: 1
  pose: {l_ankle_pitch: 0.7, l_elbow: 1.436, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 0.747, l_shoulder_roll: 0.222, r_ankle_pitch: 0.7, r_elbow: 1.436, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_pitch: 0.747,
    r_shoulder_roll: -0.222}
- beat: 2
  pose: {l_ankle_pitch: 0.7, l_elbow: 0.485, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 0.747, l_shoulder_roll: 1.14, r_ankle_pitch: 0.7, r_elbow: 0.485, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_pitch: 0.747,
    r_shoulder_roll: -1.14}
- beat: 3
  pose: {l_ankle_pitch: 0.7, l_elbow: 0.485, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 0.747, l_shoulder_roll: 1.14, r_ankle_pitch: 0.7, r_elbow: 0.485, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_pitch: 0.747,
    r_shoulder_roll: -1.14}
- beat: 4
  pose: {l_elbow: 1.436, l_shoulder_pitch: 0.747, l_shoulder_roll: 0.222, r_elbow: 1.436, r_shoulder_pitch: 0.747, r_shoulder_roll: -0.222}
- beat: 5
  pose: {l_elbow: 1.436, l_shoulder_pitch: 0.747, l_shoulder_roll: 0.222, r_elbow: 1.436, r_shoulder_pitch: 0.747, r_shoulder_roll: -0.222}
- beat: 6
  pose: {l_elbow: 0.485, l_shoulder_pitch: 0.747, l_shoulder_roll: 1.14, r_elbow: 0.485, r_shoulder_pitch: 0.747, r_shoulder_roll: -1.14}
- beat: 7
  pose: {l_elbow: 0.485, l_shoulder_pitch: 0.747, l_shoulder_roll: 1.14, r_elbow: 0.485, r_shoulder_pitch: 0.747, r_shoulder_roll: -1.14}
- beat: 8
  pose: {l_ankle_pitch: 0.7, l_elbow: 0.281, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 0.136, l_shoulder_roll: 1.955, r_ankle_pitch: 0.7, r_elbow: 0.281, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_pitch: 0.136,
    r_shoulder_roll: -1.955}
- beat: 9
  pose: {l_ankle_pitch: 0.7, l_elbow: 0.281, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 0.136, l_shoulder_roll: 1.955, r_ankle_pitch: 0.7, r_elbow: 0.281, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_pitch: 0.136,
    r_shoulder_roll: -1.955}
- beat: 10
  pose: {l_ankle_pitch: 0.7, l_elbow: 0.281, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 0.136, l_shoulder_roll: 1.955, r_ankle_pitch: 0.7, r_elbow: 0.281, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_pitch: 0.136,
    r_shoulder_roll: -1.955}
- beat: 11
  pose: {l_ankle_pitch: 0.7, l_elbow: 0.281, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 0.136, l_shoulder_roll: 1.955, r_ankle_pitch: 0.7, r_elbow: 0.281, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_pitch: 0.136,
    r_shoulder_roll: -1.955}
- beat: 12
  pose: {l_elbow: 0.553, l_shoulder_pitch: 0.136, l_shoulder_roll: 0.494, r_elbow: 0.553, r_shoulder_pitch: 0.136, r_shoulder_roll: -0.494}
- beat: 13
  pose: {l_elbow: 0.553, l_shoulder_pitch: 0.136, l_shoulder_roll: 0.494, r_elbow: 0.553, r_shoulder_pitch: 0.136, r_shoulder_roll: -0.494}
- beat: 14
  pose: {l_elbow: 0.553, l_shoulder_pitch: 0.136, l_shoulder_roll: 0.494, r_elbow: 0.553, r_shoulder_pitch: 0.136, r_shoulder_roll: -0.494}
- beat: 15
  pose: {l_elbow: 0.553, l_shoulder_pitch: 0.136, l_shoulder_roll: 0.494, r_elbow: 0.553, r_shoulder_pitch: 0.136, r_shoulder_roll: -0.494}
- beat: 16
  pose: {l_ankle_pitch: 0.7, l_elbow: 0.281, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 0.136, l_shoulder_roll: 1.955, r_ankle_pitch: 0.7, r_elbow: 0.281, r_hip_pitch: 0.7, r_knee: 1.4, r_shoulder_pitch: 0.136,
    r_shoulder_roll: -1.955}
