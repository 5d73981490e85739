# composed by motion_library.choreography; edit freely
name: party_mix
beats: 16
tempo_bpm: 126
description: arms punch_up then clap_high, legs sway_bounce, head nod
tags: [mix, bounce, sway]
mirrorable: false
keyframes:
- beat: 0
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.49, l_ankle_roll: -0.11, l_elbow: 0.454, l_hip_pitch: 0.49, l_hip_roll: 0.11, l_knee: 0.98, l_shoulder_pitch: 2.193, l_shoulder_roll: 0.228, r_ankle_pitch: 0.49,
    r_ankle_roll: -0.11, r_elbow: 1.05, r_hip_pitch: 0.49, r_hip_roll: 0.11, r_knee: 0.98, r_shoulder_pitch: 1.497, r_shoulder_roll: -0.261}
- beat: 0.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.49, l_ankle_roll: -0.11, l_elbow: 0.454, l_hip_pitch: 0.49, l_hip_roll: 0.11, l_knee: 0.98, l_shoulder_pitch: 2.193, l_shoulder_roll: 0.228, r_ankle_pitch: 0.49,
    r_ankle_roll: -0.11, r_elbow: 1.05, r_hip_pitch: 0.49, r_hip_roll: 0.11, r_knee: 0.98, r_shoulder_pitch: 1.497, r_shoulder_roll: -0.261}
- beat: 0.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_ankle_roll: -0.11, l_elbow: 1.05, l_hip_pitch: 0.37, l_hip_roll: 0.11, l_knee: 0.74, l_shoulder_pitch: 1.497, l_shoulder_roll: 0.261, r_ankle_pitch: 0.37,
    r_ankle_roll: -0.11, r_elbow: 0.454, r_hip_pitch: 0.37, r_hip_roll: 0.11, r_knee: 0.74, r_shoulder_pitch: 2.193, r_shoulder_roll: -0.228}
- beat: 1.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_ankle_roll: -0.11, l_elbow: 1.05, l_hip_pitch: 0.37, l_hip_roll: 0.11, l_knee: 0.74, l_shoulder_pitch: 1.497, l_shoulder_roll: 0.261, r_ankle_pitch: 0.37,
    r_ankle_roll: -0.11, r_elbow: 0.454, r_hip_pitch: 0.37, r_hip_roll: 0.11, r_knee: 0.74, r_shoulder_pitch: 2.193, r_shoulder_roll: -0.228}
- beat: 1.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.49, l_ankle_roll: 0.11, l_elbow: 0.454, l_hip_pitch: 0.49, l_hip_roll: -0.11, l_knee: 0.98, l_shoulder_pitch: 2.193, l_shoulder_roll: 0.228, r_ankle_pitch: 0.49,
    r_ankle_roll: 0.11, r_elbow: 1.05, r_hip_pitch: 0.49, r_hip_roll: -0.11, r_knee: 0.98, r_shoulder_pitch: 1.497, r_shoulder_roll: -0.261}
- beat: 2.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.49, l_ankle_roll: 0.11, l_elbow: 0.454, l_hip_pitch: 0.49, l_hip_roll: -0.11, l_knee: 0.98, l_shoulder_pitch: 2.193, l_shoulder_roll: 0.228, r_ankle_pitch: 0.49,
    r_ankle_roll: 0.11, r_elbow: 1.05, r_hip_pitch: 0.49, r_hip_roll: -0.11, r_knee: 0.98, r_shoulder_pitch: 1.497, r_shoulder_roll: -0.261}
- beat: 2.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_ankle_roll: 0.11, l_elbow: 1.05, l_hip_pitch: 0.37, l_hip_roll: -0.11, l_knee: 0.74, l_shoulder_pitch: 1.497, l_shoulder_roll: 0.261, r_ankle_pitch: 0.37,
    r_ankle_roll: 0.11, r_elbow: 0.454, r_hip_pitch: 0.37, r_hip_roll: -0.11, r_knee: 0.74, r_shoulder_pitch: 2.193, r_shoulder_roll: -0.228}
- beat: 3.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_ankle_roll: 0.11, l_elbow: 1.05, l_hip_pitch: 0.37, l_hip_roll: -0.11, l_knee: 0.74, l_shoulder_pitch: 1.497, l_shoulder_roll: 0.261, r_ankle_pitch: 0.37,
    r_ankle_roll: 0.11, r_elbow: 0.454, r_hip_pitch: 0.37, r_hip_roll: -0.11, r_knee: 0.74, r_shoulder_pitch: 2.193, r_shoulder_roll: -0.228}
- beat: 3.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.49, l_ankle_roll: -0.11, l_elbow: 0.454, l_hip_pitch: 0.49, l_hip_roll: 0.11, l_knee: 0.98, l_shoulder_pitch: 2.193, l_shoulder_roll: 0.228, r_ankle_pitch: 0.49,
    r_ankle_roll: -0.11, r_elbow: 1.05, r_hip_pitch: 0.49, r_hip_roll: 0.11, r_knee: 0.98, r_shoulder_pitch: 1.497, r_shoulder_roll: -0.261}
- beat: 4.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.49, l_ankle_roll: -0.11, l_elbow: 0.454, l_hip_pitch: 0.49, l_hip_roll: 0.11, l_knee: 0.98, l_shoulder_pitch: 2.193, l_shoulder_roll: 0.228, r_ankle_pitch: 0.49,
    r_ankle_roll: -0.11, r_elbow: 1.05, r_hip_pitch: 0.49, r_hip_roll: 0.11, r_knee: 0.98, r_shoulder_pitch: 1.497, r_shoulder_roll: -0.261}
- beat: 4.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_ankle_roll: -0.11, l_elbow: 1.05, l_hip_pitch: 0.37, l_hip_roll: 0.11, l_knee: 0.74, l_shoulder_pitch: 1.497, l_shoulder_roll: 0.261, r_ankle_pitch: 0.37,
    r_ankle_roll: -0.11, r_elbow: 0.454, r_hip_pitch: 0.37, r_hip_roll: 0.11, r_knee: 0.74, r_shoulder_pitch: 2.193, r_shoulder_roll: -0.228}
- beat: 5.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_ankle_roll: -0.11, l_elbow: 1.05, l_hip_pitch: 0.37, l_hip_roll: 0.11, l_knee: 0.74, l_shoulder_pitch: 1.497, l_shoulder_roll: 0.261, r_ankle_pitch: 0.37,
    r_ankle_roll: -0.11, r_elbow: 0.454, r_hip_pitch: 0.37, r_hip_roll: 0.11, r_knee: 0.74, r_shoulder_pitch: 2.193, r_shoulder_roll: -0.228}
- beat: 5.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.49, l_ankle_roll: 0.11, l_elbow: 0.454, l_hip_pitch: 0.49, l_hip_roll: -0.11, l_knee: 0.98, l_shoulder_pitch: 2.193, l_shoulder_roll: 0.228, r_ankle_pitch: 0.49,
    r_ankle_roll: 0.11, r_elbow: 1.05, r_hip_pitch: 0.49, r_hip_roll: -0.11, r_knee: 0.98, r_shoulder_pitch: 1.497, r_shoulder_roll: -0.261}
- beat: 6.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.49, l_ankle_roll: 0.11, l_elbow: 0.454, l_hip_pitch: 0.49, l_hip_roll: -0.11, l_knee: 0.98, l_shoulder_pitch: 2.193, l_shoulder_roll: 0.228, r_ankle_pitch: 0.49,
    r_ankle_roll: 0.11, r_elbow: 1.05, r_hip_pitch: 0.49, r_hip_roll: -0.11, r_knee: 0.98, r_shoulder_pitch: 1.497, r_shoulder_roll: -0.261}
- beat: 6.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_ankle_roll: 0.11, l_elbow: 1.05, l_hip_pitch: 0.37, l_hip_roll: -0.11, l_knee: 0.74, l_shoulder_pitch: 1.497, l_shoulder_roll: 0.261, r_ankle_pitch: 0.37,
    r_ankle_roll: 0.11, r_elbow: 0.454, r_hip_pitch: 0.37, r_hip_roll: -0.11, r_knee: 0.74, r_shoulder_pitch: 2.193, r_shoulder_roll: -0.228}
- beat: 7.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_ankle_roll: 0.11, l_elbow: 1.05, l_hip_pitch: 0.37, l_hip_roll: -0.11, l_knee: 0.74, l_shoulder_pitch: 1.497, l_shoulder_roll: 0.261, r_ankle_pitch: 0.37,
    r_ankle_roll: 0.11, r_elbow: 0.454, r_hip_pitch: 0.37, r_hip_roll: -0.11, r_knee: 0.74, r_shoulder_pitch: 2.193, r_shoulder_roll: -0.228}
- beat: 7.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.49, l_ankle_roll: -0.11, l_elbow: 0.52, l_hip_pitch: 0.49, l_hip_roll: 0.11, l_knee: 0.98, l_shoulder_pitch: 2.027, l_shoulder_roll: 0.327, r_ankle_pitch: 0.49,
    r_ankle_roll: -0.11, r_elbow: 0.52, r_hip_pitch: 0.49, r_hip_roll: 0.11, r_knee: 0.98, r_shoulder_pitch: 2.027, r_shoulder_roll: -0.327}
- beat: 8.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.49, l_ankle_roll: -0.11, l_elbow: 0.52, l_hip_pitch: 0.49, l_hip_roll: 0.11, l_knee: 0.98, l_shoulder_pitch: 2.027, l_shoulder_roll: 0.327, r_ankle_pitch: 0.49,
    r_ankle_roll: -0.11, r_elbow: 0.52, r_hip_pitch: 0.49, r_hip_roll: 0.11, r_knee: 0.98, r_shoulder_pitch: 2.027, r_shoulder_roll: -0.327}
- beat: 8.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_ankle_roll: -0.11, l_elbow: 0.52, l_hip_pitch: 0.37, l_hip_roll: 0.11, l_knee: 0.74, l_shoulder_pitch: 2.027, l_shoulder_roll: 0.128, r_ankle_pitch: 0.37,
    r_ankle_roll: -0.11, r_elbow: 0.52, r_hip_pitch: 0.37, r_hip_roll: 0.11, r_knee: 0.74, r_shoulder_pitch: 2.027, r_shoulder_roll: -0.128}
- beat: 9.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_ankle_roll: -0.11, l_elbow: 0.52, l_hip_pitch: 0.37, l_hip_roll: 0.11, l_knee: 0.74, l_shoulder_pitch: 2.027, l_shoulder_roll: 0.128, r_ankle_pitch: 0.37,
    r_ankle_roll: -0.11, r_elbow: 0.52, r_hip_pitch: 0.37, r_hip_roll: 0.11, r_knee: 0.74, r_shoulder_pitch: 2.027, r_shoulder_roll: -0.128}
- beat: 9.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.49, l_ankle_roll: 0.11, l_elbow: 0.52, l_hip_pitch: 0.49, l_hip_roll: -0.11, l_knee: 0.98, l_shoulder_pitch: 2.027, l_shoulder_roll: 0.327, r_ankle_pitch: 0.49,
    r_ankle_roll: 0.11, r_elbow: 0.52, r_hip_pitch: 0.49, r_hip_roll: -0.11, r_knee: 0.98, r_shoulder_pitch: 2.027, r_shoulder_roll: -0.327}
- beat: 10.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.49, l_ankle_roll: 0.11, l_elbow: 0.52, l_hip_pitch: 0.49, l_hip_roll: -0.11, l_knee: 0.98, l_shoulder_pitch: 2.027, l_shoulder_roll: 0.327, r_ankle_pitch: 0.49,
    r_ankle_roll: 0.11, r_elbow: 0.52, r_hip_pitch: 0.49, r_hip_roll: -0.11, r_knee: 0.98, r_shoulder_pitch: 2.027, r_shoulder_roll: -0.327}
- beat: 10.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_ankle_roll: 0.11, l_elbow: 0.52, l_hip_pitch: 0.37, l_hip_roll: -0.11, l_knee: 0.74, l_shoulder_pitch: 2.027, l_shoulder_roll: 0.128, r_ankle_pitch: 0.37,
    r_ankle_roll: 0.11, r_elbow: 0.52, r_hip_pitch: 0.37, r_hip_roll: -0.11, r_knee: 0.74, r_shoulder_pitch: 2.027, r_shoulder_roll: -0.128}
- beat: 11.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_ankle_roll: 0.11, l_elbow: 0.52, l_hip_pitch: 0.37, l_hip_roll: -0.11, l_knee: 0.74, l_shoulder_pitch: 2.027, l_shoulder_roll: 0.128, r_ankle_pitch: 0.37,
    r_ankle_roll: 0.11, r_elbow: 0.52, r_hip_pitch: 0.37, r_hip_roll: -0.11, r_knee: 0.74, r_shoulder_pitch: 2.027, r_shoulder_roll: -0.128}
- beat: 11.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.49, l_ankle_roll: -0.11, l_elbow: 0.52, l_hip_pitch: 0.49, l_hip_roll: 0.11, l_knee: 0.98, l_shoulder_pitch: 2.027, l_shoulder_roll: 0.327, r_ankle_pitch: 0.49,
    r_ankle_roll: -0.11, r_elbow: 0.52, r_hip_pitch: 0.49, r_hip_roll: 0.11, r_knee: 0.98, r_shoulder_pitch: 2.027, r_shoulder_roll: -0.327}
- beat: 12.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.49, l_ankle_roll: -0.11, l_elbow: 0.52, l_hip_pitch: 0.49, l_hip_roll: 0.11, l_knee: 0.98, l_shoulder_pitch: 2.027, l_shoulder_roll: 0.327, r_ankle_pitch: 0.49,
    r_ankle_roll: -0.11, r_elbow: 0.52, r_hip_pitch: 0.49, r_hip_roll: 0.11, r_knee: 0.98, r_shoulder_pitch: 2.027, r_shoulder_roll: -0.327}
- beat: 12.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_ankle_roll: -0.11, l_elbow: 0.52, l_hip_pitch: 0.37, l_hip_roll: 0.11, l_knee: 0.74, l_shoulder_pitch: 2.027, l_shoulder_roll: 0.128, r_ankle_pitch: 0.37,
    r_ankle_roll: -0.11, r_elbow: 0.52, r_hip_pitch: 0.37, r_hip_roll: 0.11, r_knee: 0.74, r_shoulder_pitch: 2.027, r_shoulder_roll: -0.128}
- beat: 13.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_ankle_roll: -0.11, l_elbow: 0.52, l_hip_pitch: 0.37, l_hip_roll: 0.11, l_knee: 0.74, l_shoulder_pitch: 2.027, l_shoulder_roll: 0.128, r_ankle_pitch: 0.37,
    r_ankle_roll: -0.11, r_elbow: 0.52, r_hip_pitch: 0.37, r_hip_roll: 0.11, r_knee: 0.74, r_shoulder_pitch: 2.027, r_shoulder_roll: -0.128}
- beat: 13.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.49, l_ankle_roll: 0.11, l_elbow: 0.52, l_hip_pitch: 0.49, l_hip_roll: -0.11, l_knee: 0.98, l_shoulder_pitch: 2.027, l_shoulder_roll: 0.327, r_ankle_pitch: 0.49,
    r_ankle_roll: 0.11, r_elbow: 0.52, r_hip_pitch: 0.49, r_hip_roll: -0.11, r_knee: 0.98, r_shoulder_pitch: 2.027, r_shoulder_roll: -0.327}
- beat: 14.125
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.49, l_ankle_roll: 0.11, l_elbow: 0.52, l_hip_pitch: 0.49, l_hip_roll: -0.11, l_knee: 0.98, l_shoulder_pitch: 2.027, l_shoulder_roll: 0.327, r_ankle_pitch: 0.49,
    r_ankle_roll: 0.11, r_elbow: 0.52, r_hip_pitch: 0.49, r_hip_roll: -0.11, r_knee: 0.98, r_shoulder_pitch: 2.027, r_shoulder_roll: -0.327}
- beat: 14.875
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_ankle_roll: 0.11, l_elbow: 0.52, l_hip_pitch: 0.37, l_hip_roll: -0.11, l_knee: 0.74, l_shoulder_pitch: 2.027, l_shoulder_roll: 0.128, r_ankle_pitch: 0.37,
    r_ankle_roll: 0.11, r_elbow: 0.52, r_hip_pitch: 0.37, r_hip_roll: -0.11, r_knee: 0.74, r_shoulder_pitch: 2.027, r_shoulder_roll: -0.128}
- beat: 15.125
  pose: {head_tilt: 0.1, l_ankle_pitch: 0.37, l_ankle_roll: 0.11, l_elbow: 0.52, l_hip_pitch: 0.37, l_hip_roll: -0.11, l_knee: 0.74, l_shoulder_pitch: 2.027, l_shoulder_roll: 0.128, r_ankle_pitch: 0.37,
    r_ankle_roll: 0.11, r_elbow: 0.52, r_hip_pitch: 0.37, r_hip_roll: -0.11, r_knee: 0.74, r_shoulder_pitch: 2.027, r_shoulder_roll: -0.128}
- beat: 15.875
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.49, l_ankle_roll: -0.11, l_elbow: 0.52, l_hip_pitch: 0.49, l_hip_roll: 0.11, l_knee: 0.98, l_shoulder_pitch: 2.027, l_shoulder_roll: 0.327, r_ankle_pitch: 0.49,
    r_ankle_roll: -0.11, r_elbow: 0.52, r_hip_pitch: 0.49, r_hip_roll: 0.11, r_knee: 0.98, r_shoulder_pitch: 2.027, r_shoulder_roll: -0.327}
- beat: 16
  pose: {head_tilt: -0.3, l_ankle_pitch: 0.49, l_ankle_roll: -0.11, l_elbow: 0.52, l_hip_pitch: 0.49, l_hip_roll: 0.11, l_knee: 0.98, l_shoulder_pitch: 2.027, l_shoulder_roll: 0.327, r_ankle_pitch: 0.49,
    r_ankle_roll: -0.11, r_elbow: 0.52, r_hip_pitch: 0.49, r_hip_roll: 0.11, r_knee: 0.98, r_shoulder_pitch: 2.027, r_shoulder_roll: -0.327}
