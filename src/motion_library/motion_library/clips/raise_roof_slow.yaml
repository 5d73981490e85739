# composed by motion_library.choreography; edit freely
name: raise_roof_slow
beats: 16
tempo_bpm: 84
description: arms raise_roof then star, legs squat, head look_up
tags: [arms, squat]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.7, l_elbow: 0.987, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 1.881, l_shoulder_roll: 0.731, r_ankle_pitch: 0.7, r_elbow: 0.987, r_hip_pitch: 0.7, r_knee: 1.4,
    r_shoulder_pitch: 1.881, r_shoulder_roll: -0.731}
- beat: 1
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.7, l_elbow: 0.42, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 1.984, l_shoulder_roll: 0.679, r_ankle_pitch: 0.7, r_elbow: 0.42, r_hip_pitch: 0.7, r_knee: 1.4,
    r_shoulder_pitch: 1.984, r_shoulder_roll: -0.679}
- beat: 2
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.7, l_elbow: 0.987, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 1.881, l_shoulder_roll: 0.731, r_ankle_pitch: 0.7, r_elbow: 0.987, r_hip_pitch: 0.7, r_knee: 1.4,
    r_shoulder_pitch: 1.881, r_shoulder_roll: -0.731}
- beat: 3
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.7, l_elbow: 0.42, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 1.984, l_shoulder_roll: 0.679, r_ankle_pitch: 0.7, r_elbow: 0.42, r_hip_pitch: 0.7, r_knee: 1.4,
    r_shoulder_pitch: 1.984, r_shoulder_roll: -0.679}
- beat: 4
  pose: {head_tilt: -0.1, l_elbow: 0.987, l_shoulder_pitch: 1.881, l_shoulder_roll: 0.731, r_elbow: 0.987, r_shoulder_pitch: 1.881, r_shoulder_roll: -0.731}
- beat: 5
  pose: {head_tilt: -0.1, l_elbow: 0.42, l_shoulder_pitch: 1.984, l_shoulder_roll: 0.679, r_elbow: 0.42, r_shoulder_pitch: 1.984, r_shoulder_roll: -0.679}
- beat: 6
  pose: {head_tilt: -0.1, l_elbow: 0.987, l_shoulder_pitch: 1.881, l_shoulder_roll: 0.731, r_elbow: 0.987, r_shoulder_pitch: 1.881, r_shoulder_roll: -0.731}
- beat: 7
  pose: {head_tilt: -0.1, l_elbow: 0.42, l_shoulder_pitch: 1.984, l_shoulder_roll: 0.679, r_elbow: 0.42, r_shoulder_pitch: 1.984, r_shoulder_roll: -0.679}
- beat: 8
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.7, l_elbow: 0.317, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 0.593, l_shoulder_roll: 1.71, r_ankle_pitch: 0.7, r_elbow: 0.317, r_hip_pitch: 0.7, r_knee: 1.4,
    r_shoulder_pitch: 0.593, r_shoulder_roll: -1.71}
- beat: 9
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.7, l_elbow: 0.317, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 0.593, l_shoulder_roll: 1.71, r_ankle_pitch: 0.7, r_elbow: 0.317, r_hip_pitch: 0.7, r_knee: 1.4,
    r_shoulder_pitch: 0.593, r_shoulder_roll: -1.71}
- beat: 10
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.7, l_elbow: 0.317, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 0.593, l_shoulder_roll: 1.71, r_ankle_pitch: 0.7, r_elbow: 0.317, r_hip_pitch: 0.7, r_knee: 1.4,
    r_shoulder_pitch: 0.593, r_shoulder_roll: -1.71}
- beat: 11
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.7, l_elbow: 0.317, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 0.593, l_shoulder_roll: 1.71, r_ankle_pitch: 0.7, r_elbow: 0.317, r_hip_pitch: 0.7, r_knee: 1.4,
    r_shoulder_pitch: 0.593, r_shoulder_roll: -1.71}
- beat: 12
  pose: {head_tilt: -0.1, l_elbow: 0.523, l_shoulder_pitch: 0.593, l_shoulder_roll: 0.602, r_elbow: 0.523, r_shoulder_pitch: 0.593, r_shoulder_roll: -0.602}
- beat: 13
  pose: {head_tilt: -0.1, l_elbow: 0.523, l_shoulder_pitch: 0.593, l_shoulder_roll: 0.602, r_elbow: 0.523, r_shoulder_pitch: 0.593, r_shoulder_roll: -0.602}
- beat: 14
  pose: {head_tilt: -0.1, l_elbow: 0.523, l_shoulder_pitch: 0.593, l_shoulder_roll: 0.602, r_elbow: 0.523, r_shoulder_pitch: 0.593, r_shoulder_roll: -0.602}
- beat: 15
  pose: {head_tilt: -0.1, l_elbow: 0.523, l_shoulder_pitch: 0.593, l_shoulder_roll: 0.602, r_elbow: 0.523, r_shoulder_pitch: 0.593, r_shoulder_roll: -0.602}
- beat: 16
  pose: {head_tilt: 0.4, l_ankle_pitch: 0.7, l_elbow: 0.317, l_hip_pitch: 0.7, l_knee: 1.4, l_shoulder_pitch: 0.593, l_shoulder_roll: 1.71, r_ankle_pitch: 0.7, r_elbow: 0.317, r_hip_pitch: 0.7, r_knee: 1.4,
    r_shoulder_pitch: 0.593, r_shoulder_roll: -1.71}
