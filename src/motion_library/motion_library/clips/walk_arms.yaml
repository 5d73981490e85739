# composed by motion_library.choreography; edit freely
name: walk_arms
beats: 16
tempo_bpm: 110
description: arms arm_swing then arm_swing, legs bounce_slow, head still
tags: [arms, swing]
mirrorable: false
keyframes:
- beat: 0
  pose: {l_ankle_pitch: 0.55, l_elbow: 0.6, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.516, l_shoulder_roll: 0.2, r_ankle_pitch: 0.55, r_elbow: 0.6, r_hip_pitch: 0.55, r_knee: 1.1, r_shoulder_pitch: -0.316,
    r_shoulder_roll: -0.2}
- beat: 0.125
  pose: {l_ankle_pitch: 0.55, l_elbow: 0.6, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.516, l_shoulder_roll: 0.2, r_ankle_pitch: 0.55, r_elbow: 0.6, r_hip_pitch: 0.55, r_knee: 1.1, r_shoulder_pitch: -0.316,
    r_shoulder_roll: -0.2}
- beat: 0.875
  pose: {l_ankle_pitch: 0.37, l_elbow: 0.6, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: -0.281, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 0.6, r_hip_pitch: 0.37, r_knee: 0.74, r_shoulder_pitch: 0.481,
    r_shoulder_roll: -0.2}
- beat: 1.125
  pose: {l_ankle_pitch: 0.37, l_elbow: 0.6, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: -0.281, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 0.6, r_hip_pitch: 0.37, r_knee: 0.74, r_shoulder_pitch: 0.481,
    r_shoulder_roll: -0.2}
- beat: 1.875
  pose: {l_ankle_pitch: 0.55, l_elbow: 0.6, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.516, l_shoulder_roll: 0.2, r_ankle_pitch: 0.55, r_elbow: 0.6, r_hip_pitch: 0.55, r_knee: 1.1, r_shoulder_pitch: -0.316,
    r_shoulder_roll: -0.2}
- beat: 2.125
  pose: {l_ankle_pitch: 0.55, l_elbow: 0.6, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.516, l_shoulder_roll: 0.2, r_ankle_pitch: 0.55, r_elbow: 0.6, r_hip_pitch: 0.55, r_knee: 1.1, r_shoulder_pitch: -0.316,
    r_shoulder_roll: -0.2}
- beat: 2.875
  pose: {l_ankle_pitch: 0.37, l_elbow: 0.6, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: -0.281, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 0.6, r_hip_pitch: 0.37, r_knee: 0.74, r_shoulder_pitch: 0.481,
    r_shoulder_roll: -0.2}
- beat: 3.125
  pose: {l_ankle_pitch: 0.37, l_elbow: 0.6, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: -0.281, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 0.6, r_hip_pitch: 0.37, r_knee: 0.74, r_shoulder_pitch: 0.481,
    r_shoulder_roll: -0.2}
- beat: 3.875
  pose: {l_ankle_pitch: 0.55, l_elbow: 0.6, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.516, l_shoulder_roll: 0.2, r_ankle_pitch: 0.55, r_elbow: 0.6, r_hip_pitch: 0.55, r_knee: 1.1, r_shoulder_pitch: -0.316,
    r_shoulder_roll: -0.2}
- beat: 4.125
  pose: {l_ankle_pitch: 0.55, l_elbow: 0.6, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.516, l_shoulder_roll: 0.2, r_ankle_pitch: 0.55, r_elbow: 0.6, r_hip_pitch: 0.55, r_knee: 1.1, r_shoulder_pitch: -0.316,
    r_shoulder_roll: -0.2}
- beat: 4.875
  pose: {l_ankle_pitch: 0.37, l_elbow: 0.6, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: -0.281, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 0.6, r_hip_pitch: 0.37, r_knee: 0.74, r_shoulder_pitch: 0.481,
    r_shoulder_roll: -0.2}
- beat: 5.125
  pose: {l_ankle_pitch: 0.37, l_elbow: 0.6, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: -0.281, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 0.6, r_hip_pitch: 0.37, r_knee: 0.74, r_shoulder_pitch: 0.481,
    r_shoulder_roll: -0.2}
- beat: 5.875
  pose: {l_ankle_pitch: 0.55, l_elbow: 0.6, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.516, l_shoulder_roll: 0.2, r_ankle_pitch: 0.55, r_elbow: 0.6, r_hip_pitch: 0.55, r_knee: 1.1, r_shoulder_pitch: -0.316,
    r_shoulder_roll: -0.2}
- beat: 6.125
  pose: {l_ankle_pitch: 0.55, l_elbow: 0.6, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.516, l_shoulder_roll: 0.2, r_ankle_pitch: 0.55, r_elbow: 0.6, r_hip_pitch: 0.55, r_knee: 1.1, r_shoulder_pitch: -0.316,
    r_shoulder_roll: -0.2}
- beat: 6.875
  pose: {l_ankle_pitch: 0.37, l_elbow: 0.6, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: -0.281, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 0.6, r_hip_pitch: 0.37, r_knee: 0.74, r_shoulder_pitch: 0.481,
    r_shoulder_roll: -0.2}
- beat: 7.125
  pose: {l_ankle_pitch: 0.37, l_elbow: 0.6, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: -0.281, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 0.6, r_hip_pitch: 0.37, r_knee: 0.74, r_shoulder_pitch: 0.481,
    r_shoulder_roll: -0.2}
- beat: 7.875
  pose: {l_ankle_pitch: 0.55, l_elbow: 0.6, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.516, l_shoulder_roll: 0.2, r_ankle_pitch: 0.55, r_elbow: 0.6, r_hip_pitch: 0.55, r_knee: 1.1, r_shoulder_pitch: -0.316,
    r_shoulder_roll: -0.2}
- beat: 8.125
  pose: {l_ankle_pitch: 0.55, l_elbow: 0.6, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.516, l_shoulder_roll: 0.2, r_ankle_pitch: 0.55, r_elbow: 0.6, r_hip_pitch: 0.55, r_knee: 1.1, r_shoulder_pitch: -0.316,
    r_shoulder_roll: -0.2}
- beat: 8.875
  pose: {l_ankle_pitch: 0.37, l_elbow: 0.6, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: -0.281, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 0.6, r_hip_pitch: 0.37, r_knee: 0.74, r_shoulder_pitch: 0.481,
    r_shoulder_roll: -0.2}
- beat: 9.125
  pose: {l_ankle_pitch: 0.37, l_elbow: 0.6, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: -0.281, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 0.6, r_hip_pitch: 0.37, r_knee: 0.74, r_shoulder_pitch: 0.481,
    r_shoulder_roll: -0.2}
- beat: 9.875
  pose: {l_ankle_pitch: 0.55, l_elbow: 0.6, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.516, l_shoulder_roll: 0.2, r_ankle_pitch: 0.55, r_elbow: 0.6, r_hip_pitch: 0.55, r_knee: 1.1, r_shoulder_pitch: -0.316,
    r_shoulder_roll: -0.2}
- beat: 10.125
  pose: {l_ankle_pitch: 0.55, l_elbow: 0.6, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.516, l_shoulder_roll: 0.2, r_ankle_pitch: 0.55, r_elbow: 0.6, r_hip_pitch: 0.55, r_knee: 1.1, r_shoulder_pitch: -0.316,
    r_shoulder_roll: -0.2}
- beat: 10.875
  pose: {l_ankle_pitch: 0.37, l_elbow: 0.6, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: -0.281, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 0.6, r_hip_pitch: 0.37, r_knee: 0.74, r_shoulder_pitch: 0.481,
    r_shoulder_roll: -0.2}
- beat: 11.125
  pose: {l_ankle_pitch: 0.37, l_elbow: 0.6, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: -0.281, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 0.6, r_hip_pitch: 0.37, r_knee: 0.74, r_shoulder_pitch: 0.481,
    r_shoulder_roll: -0.2}
- beat: 11.875
  pose: {l_ankle_pitch: 0.55, l_elbow: 0.6, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.516, l_shoulder_roll: 0.2, r_ankle_pitch: 0.55, r_elbow: 0.6, r_hip_pitch: 0.55, r_knee: 1.1, r_shoulder_pitch: -0.316,
    r_shoulder_roll: -0.2}
- beat: 12.125
  pose: {l_ankle_pitch: 0.55, l_elbow: 0.6, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.516, l_shoulder_roll: 0.2, r_ankle_pitch: 0.55, r_elbow: 0.6, r_hip_pitch: 0.55, r_knee: 1.1, r_shoulder_pitch: -0.316,
    r_shoulder_roll: -0.2}
- beat: 12.875
  pose: {l_ankle_pitch: 0.37, l_elbow: 0.6, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: -0.281, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 0.6, r_hip_pitch: 0.37, r_knee: 0.74, r_shoulder_pitch: 0.481,
    r_shoulder_roll: -0.2}
- beat: 13.125
  pose: {l_ankle_pitch: 0.37, l_elbow: 0.6, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: -0.281, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 0.6, r_hip_pitch: 0.37, r_knee: 0.74, r_shoulder_pitch: 0.481,
    r_shoulder_roll: -0.2}
- beat: 13.875
  pose: {l_ankle_pitch: 0.55, l_elbow: 0.6, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.516, l_shoulder_roll: 0.2, r_ankle_pitch: 0.55, r_elbow: 0.6, r_hip_pitch: 0.55, r_knee: 1.1, r_shoulder_pitch: -0.316,
    r_shoulder_roll: -0.2}
- beat: 14.125
  pose: {l_ankle_pitch: 0.55, l_elbow: 0.6, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.516, l_shoulder_roll: 0.2, r_ankle_pitch: 0.55, r_elbow: 0.6, r_hip_pitch: 0.55, r_knee: 1.1, r_shoulder_pitch: -0.316,
    r_shoulder_roll: -0.2}
- beat: 14.875
  pose: {l_ankle_pitch: 0.37, l_elbow: 0.6, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: -0.281, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 0.6, r_hip_pitch: 0.37, r_knee: 0.74, r_shoulder_pitch: 0.481,
    r_shoulder_roll: -0.2}
- beat: 15.125
  pose: {l_ankle_pitch: 0.37, l_elbow: 0.6, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: -0.281, l_shoulder_roll: 0.2, r_ankle_pitch: 0.37, r_elbow: 0.6, r_hip_pitch: 0.37, r_knee: 0.74, r_shoulder_pitch: 0.481,
    r_shoulder_roll: -0.2}
- beat: 15.875
  pose: {l_ankle_pitch: 0.55, l_elbow: 0.6, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.516, l_shoulder_roll: 0.2, r_ankle_pitch: 0.55, r_elbow: 0.6, r_hip_pitch: 0.55, r_knee: 1.1, r_shoulder_pitch: -0.316,
    r_shoulder_roll: -0.2}
- beat: 16
  pose: {l_ankle_pitch: 0.55, l_elbow: 0.6, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 0.516, l_shoulder_roll: 0.2, r_ankle_pitch: 0.55, r_elbow: 0.6, r_hip_pitch: 0.55, r_knee: 1.1, r_shoulder_pitch: -0.316,
    r_shoulder_roll: -0.2}
