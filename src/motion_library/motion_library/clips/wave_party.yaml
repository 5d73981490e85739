# composed by motion_library.choreography; edit freely
name: wave_party
beats: 16
tempo_bpm: 118
description: arms wave_both then wave_both, legs bounce_slow, head nod
tags: [arms, wave, bounce]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.421, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.2, r_ankle_pitch: 0.55, r_elbow: 1.179, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 0.2, r_shoulder_roll: -2.2}
- beat: 1
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.164, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.2, r_ankle_pitch: 0.37, r_elbow: 0.436, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 0.2, r_shoulder_roll: -2.2}
- beat: 2
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.421, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.2, r_ankle_pitch: 0.55, r_elbow: 1.179, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 0.2, r_shoulder_roll: -2.2}
- beat: 3
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.164, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.2, r_ankle_pitch: 0.37, r_elbow: 0.436, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 0.2, r_shoulder_roll: -2.2}
- beat: 4
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.421, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.2, r_ankle_pitch: 0.55, r_elbow: 1.179, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 0.2, r_shoulder_roll: -2.2}
- beat: 5
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.164, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.2, r_ankle_pitch: 0.37, r_elbow: 0.436, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 0.2, r_shoulder_roll: -2.2}
- beat: 6
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.421, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.2, r_ankle_pitch: 0.55, r_elbow: 1.179, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 0.2, r_shoulder_roll: -2.2}
- beat: 7
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.164, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.2, r_ankle_pitch: 0.37, r_elbow: 0.436, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 0.2, r_shoulder_roll: -2.2}
- beat: 8
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.421, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.2, r_ankle_pitch: 0.55, r_elbow: 1.179, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 0.2, r_shoulder_roll: -2.2}
- beat: 9
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.164, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.2, r_ankle_pitch: 0.37, r_elbow: 0.436, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 0.2, r_shoulder_roll: -2.2}
- beat: 10
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.421, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.2, r_ankle_pitch: 0.55, r_elbow: 1.179, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 0.2, r_shoulder_roll: -2.2}
- beat: 11
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.164, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.2, r_ankle_pitch: 0.37, r_elbow: 0.436, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 0.2, r_shoulder_roll: -2.2}
- beat: 12
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.421, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.2, r_ankle_pitch: 0.55, r_elbow: 1.179, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 0.2, r_shoulder_roll: -2.2}
- beat: 13
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.164, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.2, r_ankle_pitch: 0.37, r_elbow: 0.436, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 0.2, r_shoulder_roll: -2.2}
- beat: 14
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.421, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.2, r_ankle_pitch: 0.55, r_elbow: 1.179, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 0.2, r_shoulder_roll: -2.2}
- beat: 15
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.164, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.2, r_ankle_pitch: 0.37, r_elbow: 0.436, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 0.2, r_shoulder_roll: -2.2}
- beat: 16
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.421, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.2, l_shoulder_roll: 2.2, r_ankle_pitch: 0.55, r_elbow: 1.179, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 0.2, r_shoulder_roll: -2.2}
