# composed by motion_library.choreography; edit freely
name: punch_bounce
beats: 16
tempo_bpm: 128
description: arms punch_alt then punch_up, legs bounce_slow, head nod
tags: [arms, punch, bounce]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.661, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.385, l_shoulder_roll: 0.154, r_ankle_pitch: 0.55, r_elbow: 1.246, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 0.977, r_shoulder_roll: -0.158}
- beat: 0.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.661, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.385, l_shoulder_roll: 0.154, r_ankle_pitch: 0.55, r_elbow: 1.246, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 0.977, r_shoulder_roll: -0.158}
- beat: 0.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.171, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.065, l_shoulder_roll: 0.154, r_ankle_pitch: 0.37, r_elbow: 0.736, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.298, r_shoulder_roll: -0.158}
- beat: 1.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.171, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.065, l_shoulder_roll: 0.154, r_ankle_pitch: 0.37, r_elbow: 0.736, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.298, r_shoulder_roll: -0.158}
- beat: 1.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.661, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.385, l_shoulder_roll: 0.154, r_ankle_pitch: 0.55, r_elbow: 1.246, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 0.977, r_shoulder_roll: -0.158}
- beat: 2.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.661, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.385, l_shoulder_roll: 0.154, r_ankle_pitch: 0.55, r_elbow: 1.246, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 0.977, r_shoulder_roll: -0.158}
- beat: 2.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.171, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.065, l_shoulder_roll: 0.154, r_ankle_pitch: 0.37, r_elbow: 0.736, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.298, r_shoulder_roll: -0.158}
- beat: 3.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.171, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.065, l_shoulder_roll: 0.154, r_ankle_pitch: 0.37, r_elbow: 0.736, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.298, r_shoulder_roll: -0.158}
- beat: 3.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.661, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.385, l_shoulder_roll: 0.154, r_ankle_pitch: 0.55, r_elbow: 1.246, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 0.977, r_shoulder_roll: -0.158}
- beat: 4.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.661, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.385, l_shoulder_roll: 0.154, r_ankle_pitch: 0.55, r_elbow: 1.246, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 0.977, r_shoulder_roll: -0.158}
- beat: 4.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.171, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.065, l_shoulder_roll: 0.154, r_ankle_pitch: 0.37, r_elbow: 0.736, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.298, r_shoulder_roll: -0.158}
- beat: 5.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.171, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.065, l_shoulder_roll: 0.154, r_ankle_pitch: 0.37, r_elbow: 0.736, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.298, r_shoulder_roll: -0.158}
- beat: 5.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.661, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.385, l_shoulder_roll: 0.154, r_ankle_pitch: 0.55, r_elbow: 1.246, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 0.977, r_shoulder_roll: -0.158}
- beat: 6.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.661, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.385, l_shoulder_roll: 0.154, r_ankle_pitch: 0.55, r_elbow: 1.246, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 0.977, r_shoulder_roll: -0.158}
- beat: 6.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.171, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.065, l_shoulder_roll: 0.154, r_ankle_pitch: 0.37, r_elbow: 0.736, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.298, r_shoulder_roll: -0.158}
- beat: 7.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.171, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.065, l_shoulder_roll: 0.154, r_ankle_pitch: 0.37, r_elbow: 0.736, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.298, r_shoulder_roll: -0.158}
- beat: 7.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.675, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.75, l_shoulder_roll: 0.183, r_ankle_pitch: 0.55, r_elbow: 1.275, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 1.05, r_shoulder_roll: -0.217}
- beat: 8.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.675, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.75, l_shoulder_roll: 0.183, r_ankle_pitch: 0.55, r_elbow: 1.275, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 1.05, r_shoulder_roll: -0.217}
- beat: 8.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.2, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.138, l_shoulder_roll: 0.212, r_ankle_pitch: 0.37, r_elbow: 0.75, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.662, r_shoulder_roll: -0.187}
- beat: 9.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.2, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.138, l_shoulder_roll: 0.212, r_ankle_pitch: 0.37, r_elbow: 0.75, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.662, r_shoulder_roll: -0.187}
- beat: 9.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.675, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.75, l_shoulder_roll: 0.183, r_ankle_pitch: 0.55, r_elbow: 1.275, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 1.05, r_shoulder_roll: -0.217}
- beat: 10.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.675, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.75, l_shoulder_roll: 0.183, r_ankle_pitch: 0.55, r_elbow: 1.275, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 1.05, r_shoulder_roll: -0.217}
- beat: 10.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.2, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.138, l_shoulder_roll: 0.212, r_ankle_pitch: 0.37, r_elbow: 0.75, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.662, r_shoulder_roll: -0.187}
- beat: 11.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.2, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.138, l_shoulder_roll: 0.212, r_ankle_pitch: 0.37, r_elbow: 0.75, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.662, r_shoulder_roll: -0.187}
- beat: 11.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.675, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.75, l_shoulder_roll: 0.183, r_ankle_pitch: 0.55, r_elbow: 1.275, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 1.05, r_shoulder_roll: -0.217}
- beat: 12.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.675, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.75, l_shoulder_roll: 0.183, r_ankle_pitch: 0.55, r_elbow: 1.275, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 1.05, r_shoulder_roll: -0.217}
- beat: 12.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.2, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.138, l_shoulder_roll: 0.212, r_ankle_pitch: 0.37, r_elbow: 0.75, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.662, r_shoulder_roll: -0.187}
- beat: 13.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.2, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.138, l_shoulder_roll: 0.212, r_ankle_pitch: 0.37, r_elbow: 0.75, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.662, r_shoulder_roll: -0.187}
- beat: 13.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.675, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.75, l_shoulder_roll: 0.183, r_ankle_pitch: 0.55, r_elbow: 1.275, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 1.05, r_shoulder_roll: -0.217}
- beat: 14.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.675, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.75, l_shoulder_roll: 0.183, r_ankle_pitch: 0.55, r_elbow: 1.275, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 1.05, r_shoulder_roll: -0.217}
- beat: 14.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.2, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.138, l_shoulder_roll: 0.212, r_ankle_pitch: 0.37, r_elbow: 0.75, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.662, r_shoulder_roll: -0.187}
- beat: 15.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_elbow: 1.2, l_hip_pitch: 0.37, l_knee: 0.74, l_shoulder_pitch: 1.138, l_shoulder_roll: 0.212, r_ankle_pitch: 0.37, r_elbow: 0.75, r_hip_pitch: 0.37, r_knee: 0.74,
    r_shoulder_pitch: 1.662, r_shoulder_roll: -0.187}
- beat: 15.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.675, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.75, l_shoulder_roll: 0.183, r_ankle_pitch: 0.55, r_elbow: 1.275, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 1.05, r_shoulder_roll: -0.217}
- beat: 16
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.55, l_elbow: 0.675, l_hip_pitch: 0.55, l_knee: 1.1, l_shoulder_pitch: 1.75, l_shoulder_roll: 0.183, r_ankle_pitch: 0.55, r_elbow: 1.275, r_hip_pitch: 0.55, r_knee: 1.1,
    r_shoulder_pitch: 1.05, r_shoulder_roll: -0.217}
