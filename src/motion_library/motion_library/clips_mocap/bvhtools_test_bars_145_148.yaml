# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_145_148
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 145-148, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0788, head_tilt: -0.0567, l_shoulder_pitch: 1.1097, l_shoulder_roll: 0.3433, l_elbow: 1.0613, r_shoulder_pitch: 0.8854, r_shoulder_roll: -0.5194, r_elbow: 2.2878, l_hip_yaw: 0.0737,
    l_hip_roll: 0.0458, l_hip_pitch: 0.087, l_knee: 0.6625, l_ankle_pitch: 0.5867, l_ankle_roll: -0.0601, r_hip_yaw: 0.0722, r_hip_roll: -0.0915, r_hip_pitch: 0.6052, r_knee: 0.6998, r_ankle_pitch: 0.1058,
    r_ankle_roll: 0.0771}
- beat: 0.125
  pose: {head_pan: -0.08, head_tilt: -0.067, l_shoulder_pitch: 1.1101, l_shoulder_roll: 0.3622, l_elbow: 1.0537, r_shoulder_pitch: 0.9358, r_shoulder_roll: -0.6069, r_elbow: 2.3005, l_hip_yaw: 0.067, l_hip_roll: 0.0496,
    l_hip_pitch: 0.0749, l_knee: 0.6613, l_ankle_pitch: 0.5897, l_ankle_roll: -0.0611, r_hip_yaw: 0.0666, r_hip_roll: -0.0876, r_hip_pitch: 0.5957, r_knee: 0.7077, r_ankle_pitch: 0.1154, r_ankle_roll: 0.076}
- beat: 0.25
  pose: {head_pan: -0.0823, head_tilt: -0.0729, l_shoulder_pitch: 1.0972, l_shoulder_roll: 0.3751, l_elbow: 1.0483, r_shoulder_pitch: 0.9905, r_shoulder_roll: -0.6816, r_elbow: 2.3161, l_hip_yaw: 0.0578,
    l_hip_roll: 0.0527, l_hip_pitch: 0.0637, l_knee: 0.6599, l_ankle_pitch: 0.592, l_ankle_roll: -0.062, r_hip_yaw: 0.0583, r_hip_roll: -0.0843, r_hip_pitch: 0.5861, r_knee: 0.7157, r_ankle_pitch: 0.1255,
    r_ankle_roll: 0.075}
- beat: 0.375
  pose: {head_pan: -0.0865, head_tilt: -0.0755, l_shoulder_pitch: 1.0824, l_shoulder_roll: 0.3817, l_elbow: 1.0356, r_shoulder_pitch: 1.0458, r_shoulder_roll: -0.7402, r_elbow: 2.3391, l_hip_yaw: 0.0467,
    l_hip_roll: 0.0551, l_hip_pitch: 0.0564, l_knee: 0.659, l_ankle_pitch: 0.5932, l_ankle_roll: -0.0627, r_hip_yaw: 0.048, r_hip_roll: -0.0816, r_hip_pitch: 0.5783, r_knee: 0.7215, r_ankle_pitch: 0.1337,
    r_ankle_roll: 0.0741}
- beat: 0.5
  pose: {head_pan: -0.0927, head_tilt: -0.0747, l_shoulder_pitch: 1.0847, l_shoulder_roll: 0.3851, l_elbow: 1.0042, r_shoulder_pitch: 1.1166, r_shoulder_roll: -0.792, r_elbow: 2.3666, l_hip_yaw: 0.0341,
    l_hip_roll: 0.0577, l_hip_pitch: 0.0547, l_knee: 0.6592, l_ankle_pitch: 0.5929, l_ankle_roll: -0.0635, r_hip_yaw: 0.0357, r_hip_roll: -0.0789, r_hip_pitch: 0.5731, r_knee: 0.7235, r_ankle_pitch: 0.1388,
    r_ankle_roll: 0.073}
- beat: 0.625
  pose: {head_pan: -0.0986, head_tilt: -0.0711, l_shoulder_pitch: 1.1074, l_shoulder_roll: 0.3887, l_elbow: 0.9654, r_shoulder_pitch: 1.213, r_shoulder_roll: -0.8431, r_elbow: 2.3883, l_hip_yaw: 0.0218,
    l_hip_roll: 0.0593, l_hip_pitch: 0.0587, l_knee: 0.66, l_ankle_pitch: 0.5911, l_ankle_roll: -0.0641, r_hip_yaw: 0.0232, r_hip_roll: -0.077, r_hip_pitch: 0.5714, r_knee: 0.7221, r_ankle_pitch: 0.1404,
    r_ankle_roll: 0.0722}
- beat: 0.75
  pose: {head_pan: -0.1023, head_tilt: -0.0668, l_shoulder_pitch: 1.1381, l_shoulder_roll: 0.3944, l_elbow: 0.9417, r_shoulder_pitch: 1.3256, r_shoulder_roll: -0.8826, r_elbow: 2.3975, l_hip_yaw: 0.0136,
    l_hip_roll: 0.0588, l_hip_pitch: 0.069, l_knee: 0.6609, l_ankle_pitch: 0.5876, l_ankle_roll: -0.0639, r_hip_yaw: 0.0142, r_hip_roll: -0.0773, r_hip_pitch: 0.5753, r_knee: 0.7168, r_ankle_pitch: 0.1372,
    r_ankle_roll: 0.0723}
- beat: 0.875
  pose: {head_pan: -0.1031, head_tilt: -0.0655, l_shoulder_pitch: 1.158, l_shoulder_roll: 0.4015, l_elbow: 0.943, r_shoulder_pitch: 1.422, r_shoulder_roll: -0.9044, r_elbow: 2.3997, l_hip_yaw: 0.0105, l_hip_roll: 0.0573,
    l_hip_pitch: 0.0818, l_knee: 0.6618, l_ankle_pitch: 0.5838, l_ankle_roll: -0.0633, r_hip_yaw: 0.0099, r_hip_roll: -0.0787, r_hip_pitch: 0.5825, r_knee: 0.7096, r_ankle_pitch: 0.1309, r_ankle_roll: 0.0727}
- beat: 1
  pose: {head_pan: -0.102, head_tilt: -0.0682, l_shoulder_pitch: 1.1593, l_shoulder_roll: 0.4066, l_elbow: 0.964, r_shoulder_pitch: 1.4651, r_shoulder_roll: -0.9118, r_elbow: 2.3998, l_hip_yaw: 0.0104,
    l_hip_roll: 0.0569, l_hip_pitch: 0.0932, l_knee: 0.6632, l_ankle_pitch: 0.581, l_ankle_roll: -0.0631, r_hip_yaw: 0.0089, r_hip_roll: -0.079, r_hip_pitch: 0.5892, r_knee: 0.7026, r_ankle_pitch: 0.1243,
    r_ankle_roll: 0.0728}
- beat: 1.125
  pose: {head_pan: -0.1, head_tilt: -0.0696, l_shoulder_pitch: 1.1498, l_shoulder_roll: 0.4054, l_elbow: 0.9903, r_shoulder_pitch: 1.4484, r_shoulder_roll: -0.9072, r_elbow: 2.398, l_hip_yaw: 0.0103, l_hip_roll: 0.0578,
    l_hip_pitch: 0.1037, l_knee: 0.6655, l_ankle_pitch: 0.5788, l_ankle_roll: -0.0634, r_hip_yaw: 0.008, r_hip_roll: -0.078, r_hip_pitch: 0.5946, r_knee: 0.6953, r_ankle_pitch: 0.1178, r_ankle_roll: 0.0724}
- beat: 1.25
  pose: {head_pan: -0.0976, head_tilt: -0.0648, l_shoulder_pitch: 1.1403, l_shoulder_roll: 0.3954, l_elbow: 1.0117, r_shoulder_pitch: 1.3884, r_shoulder_roll: -0.8809, r_elbow: 2.3906, l_hip_yaw: 0.009,
    l_hip_roll: 0.0584, l_hip_pitch: 0.1168, l_knee: 0.6686, l_ankle_pitch: 0.5758, l_ankle_roll: -0.0636, r_hip_yaw: 0.0057, r_hip_roll: -0.0773, r_hip_pitch: 0.6009, r_knee: 0.6865, r_ankle_pitch: 0.1097,
    r_ankle_roll: 0.0721}
- beat: 1.375
  pose: {head_pan: -0.0948, head_tilt: -0.0546, l_shoulder_pitch: 1.1388, l_shoulder_roll: 0.3766, l_elbow: 1.0192, r_shoulder_pitch: 1.3083, r_shoulder_roll: -0.8266, r_elbow: 2.3755, l_hip_yaw: 0.0059,
    l_hip_roll: 0.0564, l_hip_pitch: 0.1324, l_knee: 0.6713, l_ankle_pitch: 0.5712, l_ankle_roll: -0.0629, r_hip_yaw: 0.0016, r_hip_roll: -0.0791, r_hip_pitch: 0.6089, r_knee: 0.6772, r_ankle_pitch: 0.1005,
    r_ankle_roll: 0.0727}
- beat: 1.5
  pose: {head_pan: -0.0925, head_tilt: -0.0418, l_shoulder_pitch: 1.1487, l_shoulder_roll: 0.3511, l_elbow: 1.0095, r_shoulder_pitch: 1.2303, r_shoulder_roll: -0.7504, r_elbow: 2.3599, l_hip_yaw: 0.0009,
    l_hip_roll: 0.0509, l_hip_pitch: 0.1474, l_knee: 0.6725, l_ankle_pitch: 0.5652, l_ankle_roll: -0.0611, r_hip_yaw: -0.0045, r_hip_roll: -0.0845, r_hip_pitch: 0.6177, r_knee: 0.6701, r_ankle_pitch: 0.0926,
    r_ankle_roll: 0.0745}
- beat: 1.625
  pose: {head_pan: -0.0917, head_tilt: -0.0279, l_shoulder_pitch: 1.1661, l_shoulder_roll: 0.3204, l_elbow: 0.9904, r_shoulder_pitch: 1.1662, r_shoulder_roll: -0.6611, r_elbow: 2.3509, l_hip_yaw: -0.0047,
    l_hip_roll: 0.0423, l_hip_pitch: 0.1581, l_knee: 0.6712, l_ankle_pitch: 0.559, l_ankle_roll: -0.0583, r_hip_yaw: -0.0109, r_hip_roll: -0.0931, r_hip_pitch: 0.6255, r_knee: 0.6672, r_ankle_pitch: 0.0877,
    r_ankle_roll: 0.0773}
- beat: 1.75
  pose: {head_pan: -0.0928, head_tilt: -0.0138, l_shoulder_pitch: 1.1835, l_shoulder_roll: 0.2861, l_elbow: 0.9726, r_shoulder_pitch: 1.1151, r_shoulder_roll: -0.5709, r_elbow: 2.3489, l_hip_yaw: -0.0092,
    l_hip_roll: 0.032, l_hip_pitch: 0.1618, l_knee: 0.6678, l_ankle_pitch: 0.554, l_ankle_roll: -0.0549, r_hip_yaw: -0.0158, r_hip_roll: -0.1035, r_hip_pitch: 0.6305, r_knee: 0.6693, r_ankle_pitch: 0.0871,
    r_ankle_roll: 0.0808}
- beat: 1.875
  pose: {head_pan: -0.0951, head_tilt: 0.0002, l_shoulder_pitch: 1.1964, l_shoulder_roll: 0.2509, l_elbow: 0.9584, r_shoulder_pitch: 1.0739, r_shoulder_roll: -0.492, r_elbow: 2.352, l_hip_yaw: -0.0111,
    l_hip_roll: 0.0199, l_hip_pitch: 0.156, l_knee: 0.662, l_ankle_pitch: 0.5512, l_ankle_roll: -0.0507, r_hip_yaw: -0.0173, r_hip_roll: -0.1158, r_hip_pitch: 0.6315, r_knee: 0.6777, r_ankle_pitch: 0.0918,
    r_ankle_roll: 0.0851}
- beat: 2
  pose: {head_pan: -0.0973, head_tilt: 0.0126, l_shoulder_pitch: 1.2029, l_shoulder_roll: 0.2202, l_elbow: 0.9479, r_shoulder_pitch: 1.0402, r_shoulder_roll: -0.4302, r_elbow: 2.355, l_hip_yaw: -0.009,
    l_hip_roll: 0.0068, l_hip_pitch: 0.1427, l_knee: 0.6548, l_ankle_pitch: 0.5508, l_ankle_roll: -0.0461, r_hip_yaw: -0.0143, r_hip_roll: -0.1292, r_hip_pitch: 0.6297, r_knee: 0.6909, r_ankle_pitch: 0.1002,
    r_ankle_roll: 0.09}
- beat: 2.125
  pose: {head_pan: -0.0995, head_tilt: 0.0192, l_shoulder_pitch: 1.2006, l_shoulder_roll: 0.1999, l_elbow: 0.9449, r_shoulder_pitch: 1.0185, r_shoulder_roll: -0.3894, r_elbow: 2.3537, l_hip_yaw: 0.0001,
    l_hip_roll: -0.0064, l_hip_pitch: 0.1236, l_knee: 0.6472, l_ankle_pitch: 0.553, l_ankle_roll: -0.0414, r_hip_yaw: -0.004, r_hip_roll: -0.1429, r_hip_pitch: 0.6263, r_knee: 0.707, r_ankle_pitch: 0.1104,
    r_ankle_roll: 0.0952}
- beat: 2.25
  pose: {head_pan: -0.1021, head_tilt: 0.0176, l_shoulder_pitch: 1.1931, l_shoulder_roll: 0.1904, l_elbow: 0.9457, r_shoulder_pitch: 1.0072, r_shoulder_roll: -0.3612, r_elbow: 2.3468, l_hip_yaw: 0.0162,
    l_hip_roll: -0.0183, l_hip_pitch: 0.1009, l_knee: 0.6399, l_ankle_pitch: 0.5575, l_ankle_roll: -0.037, r_hip_yaw: 0.0136, r_hip_roll: -0.1555, r_hip_pitch: 0.6223, r_knee: 0.7245, r_ankle_pitch: 0.121,
    r_ankle_roll: 0.1002}
- beat: 2.375
  pose: {head_pan: -0.1046, head_tilt: 0.0082, l_shoulder_pitch: 1.187, l_shoulder_roll: 0.1941, l_elbow: 0.9454, r_shoulder_pitch: 1.0065, r_shoulder_roll: -0.3409, r_elbow: 2.3343, l_hip_yaw: 0.0405,
    l_hip_roll: -0.0257, l_hip_pitch: 0.0767, l_knee: 0.6342, l_ankle_pitch: 0.5647, l_ankle_roll: -0.0344, r_hip_yaw: 0.0395, r_hip_roll: -0.1637, r_hip_pitch: 0.6181, r_knee: 0.7405, r_ankle_pitch: 0.1296,
    r_ankle_roll: 0.1036}
- beat: 2.5
  pose: {head_pan: -0.1066, head_tilt: -0.002, l_shoulder_pitch: 1.1862, l_shoulder_roll: 0.2038, l_elbow: 0.947, r_shoulder_pitch: 1.0097, r_shoulder_roll: -0.3246, r_elbow: 2.3222, l_hip_yaw: 0.0673,
    l_hip_roll: -0.0269, l_hip_pitch: 0.0575, l_knee: 0.6315, l_ankle_pitch: 0.5725, l_ankle_roll: -0.034, r_hip_yaw: 0.0676, r_hip_roll: -0.1657, r_hip_pitch: 0.6152, r_knee: 0.7503, r_ankle_pitch: 0.1336,
    r_ankle_roll: 0.1049}
- beat: 2.625
  pose: {head_pan: -0.1076, head_tilt: -0.0111, l_shoulder_pitch: 1.1871, l_shoulder_roll: 0.2139, l_elbow: 0.9527, r_shoulder_pitch: 1.0095, r_shoulder_roll: -0.3137, r_elbow: 2.3131, l_hip_yaw: 0.0907,
    l_hip_roll: -0.0211, l_hip_pitch: 0.0481, l_knee: 0.6325, l_ankle_pitch: 0.5792, l_ankle_roll: -0.0361, r_hip_yaw: 0.0914, r_hip_roll: -0.1606, r_hip_pitch: 0.6142, r_knee: 0.7511, r_ankle_pitch: 0.1316,
    r_ankle_roll: 0.1034}
- beat: 2.75
  pose: {head_pan: -0.1076, head_tilt: -0.0197, l_shoulder_pitch: 1.1841, l_shoulder_roll: 0.2208, l_elbow: 0.9577, r_shoulder_pitch: 1.0039, r_shoulder_roll: -0.3083, r_elbow: 2.3066, l_hip_yaw: 0.1077,
    l_hip_roll: -0.0124, l_hip_pitch: 0.0454, l_knee: 0.6354, l_ankle_pitch: 0.5842, l_ankle_roll: -0.0392, r_hip_yaw: 0.1085, r_hip_roll: -0.1524, r_hip_pitch: 0.614, r_knee: 0.7466, r_ankle_pitch: 0.1267,
    r_ankle_roll: 0.1008}
- beat: 2.875
  pose: {head_pan: -0.1072, head_tilt: -0.0258, l_shoulder_pitch: 1.175, l_shoulder_roll: 0.224, l_elbow: 0.9604, r_shoulder_pitch: 0.997, r_shoulder_roll: -0.3092, r_elbow: 2.3025, l_hip_yaw: 0.1163, l_hip_roll: -0.0036,
    l_hip_pitch: 0.0474, l_knee: 0.6391, l_ankle_pitch: 0.5872, l_ankle_roll: -0.0423, r_hip_yaw: 0.1169, r_hip_roll: -0.1437, r_hip_pitch: 0.6139, r_knee: 0.74, r_ankle_pitch: 0.1215, r_ankle_roll: 0.0978}
- beat: 3
  pose: {head_pan: -0.1073, head_tilt: -0.0276, l_shoulder_pitch: 1.1615, l_shoulder_roll: 0.2248, l_elbow: 0.9629, r_shoulder_pitch: 0.993, r_shoulder_roll: -0.3129, r_elbow: 2.3006, l_hip_yaw: 0.1179,
    l_hip_roll: 0.0037, l_hip_pitch: 0.0502, l_knee: 0.6423, l_ankle_pitch: 0.5887, l_ankle_roll: -0.0448, r_hip_yaw: 0.1183, r_hip_roll: -0.1363, r_hip_pitch: 0.6129, r_knee: 0.7346, r_ankle_pitch: 0.1183,
    r_ankle_roll: 0.0951}
- beat: 3.125
  pose: {head_pan: -0.1075, head_tilt: -0.0269, l_shoulder_pitch: 1.1469, l_shoulder_roll: 0.2246, l_elbow: 0.9645, r_shoulder_pitch: 0.9924, r_shoulder_roll: -0.3161, r_elbow: 2.2995, l_hip_yaw: 0.113,
    l_hip_roll: 0.009, l_hip_pitch: 0.0503, l_knee: 0.6441, l_ankle_pitch: 0.5894, l_ankle_roll: -0.0467, r_hip_yaw: 0.1136, r_hip_roll: -0.1307, r_hip_pitch: 0.6096, r_knee: 0.7331, r_ankle_pitch: 0.1191,
    r_ankle_roll: 0.0929}
- beat: 3.25
  pose: {head_pan: -0.107, head_tilt: -0.0277, l_shoulder_pitch: 1.1372, l_shoulder_roll: 0.226, l_elbow: 0.9623, r_shoulder_pitch: 0.9942, r_shoulder_roll: -0.3165, r_elbow: 2.2958, l_hip_yaw: 0.1034,
    l_hip_roll: 0.013, l_hip_pitch: 0.0469, l_knee: 0.6448, l_ankle_pitch: 0.5899, l_ankle_roll: -0.0482, r_hip_yaw: 0.1045, r_hip_roll: -0.1262, r_hip_pitch: 0.6037, r_knee: 0.7356, r_ankle_pitch: 0.1239,
    r_ankle_roll: 0.091}
- beat: 3.375
  pose: {head_pan: -0.1056, head_tilt: -0.0306, l_shoulder_pitch: 1.1357, l_shoulder_roll: 0.2291, l_elbow: 0.9579, r_shoulder_pitch: 0.9948, r_shoulder_roll: -0.3136, r_elbow: 2.2878, l_hip_yaw: 0.09,
    l_hip_roll: 0.0171, l_hip_pitch: 0.0417, l_knee: 0.6453, l_ankle_pitch: 0.5904, l_ankle_roll: -0.0499, r_hip_yaw: 0.0918, r_hip_roll: -0.1215, r_hip_pitch: 0.5957, r_knee: 0.7399, r_ankle_pitch: 0.1309,
    r_ankle_roll: 0.0888}
- beat: 3.5
  pose: {head_pan: -0.1038, head_tilt: -0.0321, l_shoulder_pitch: 1.1363, l_shoulder_roll: 0.2311, l_elbow: 0.9583, r_shoulder_pitch: 0.9881, r_shoulder_roll: -0.3088, r_elbow: 2.278, l_hip_yaw: 0.0725,
    l_hip_roll: 0.0211, l_hip_pitch: 0.0375, l_knee: 0.646, l_ankle_pitch: 0.5902, l_ankle_roll: -0.0515, r_hip_yaw: 0.0751, r_hip_roll: -0.117, r_hip_pitch: 0.587, r_knee: 0.744, r_ankle_pitch: 0.1386,
    r_ankle_roll: 0.0866}
- beat: 3.625
  pose: {head_pan: -0.1033, head_tilt: -0.0299, l_shoulder_pitch: 1.1306, l_shoulder_roll: 0.2313, l_elbow: 0.9662, r_shoulder_pitch: 0.9744, r_shoulder_roll: -0.3041, r_elbow: 2.272, l_hip_yaw: 0.0513,
    l_hip_roll: 0.0224, l_hip_pitch: 0.0366, l_knee: 0.6463, l_ankle_pitch: 0.5882, l_ankle_roll: -0.0522, r_hip_yaw: 0.0543, r_hip_roll: -0.115, r_hip_pitch: 0.5799, r_knee: 0.7473, r_ankle_pitch: 0.1457,
    r_ankle_roll: 0.0853}
- beat: 3.75
  pose: {head_pan: -0.1043, head_tilt: -0.0259, l_shoulder_pitch: 1.1243, l_shoulder_roll: 0.2327, l_elbow: 0.972, r_shoulder_pitch: 0.9656, r_shoulder_roll: -0.3019, r_elbow: 2.2717, l_hip_yaw: 0.0274,
    l_hip_roll: 0.0213, l_hip_pitch: 0.0416, l_knee: 0.6466, l_ankle_pitch: 0.5838, l_ankle_roll: -0.0522, r_hip_yaw: 0.0303, r_hip_roll: -0.1157, r_hip_pitch: 0.5763, r_knee: 0.7479, r_ankle_pitch: 0.1503,
    r_ankle_roll: 0.0849}
- beat: 3.875
  pose: {head_pan: -0.1061, head_tilt: -0.0229, l_shoulder_pitch: 1.1296, l_shoulder_roll: 0.2343, l_elbow: 0.9686, r_shoulder_pitch: 0.9694, r_shoulder_roll: -0.3039, r_elbow: 2.2738, l_hip_yaw: 0.0019,
    l_hip_roll: 0.0217, l_hip_pitch: 0.0534, l_knee: 0.6484, l_ankle_pitch: 0.5779, l_ankle_roll: -0.0527, r_hip_yaw: 0.0042, r_hip_roll: -0.1149, r_hip_pitch: 0.5755, r_knee: 0.7434, r_ankle_pitch: 0.1508,
    r_ankle_roll: 0.084}
- beat: 4
  pose: {head_pan: -0.1071, head_tilt: -0.0231, l_shoulder_pitch: 1.1452, l_shoulder_roll: 0.2329, l_elbow: 0.9653, r_shoulder_pitch: 0.978, r_shoulder_roll: -0.3101, r_elbow: 2.2748, l_hip_yaw: -0.0234,
    l_hip_roll: 0.0259, l_hip_pitch: 0.0719, l_knee: 0.6524, l_ankle_pitch: 0.5713, l_ankle_roll: -0.0545, r_hip_yaw: -0.0221, r_hip_roll: -0.1106, r_hip_pitch: 0.5773, r_knee: 0.7331, r_ankle_pitch: 0.1466,
    r_ankle_roll: 0.0819}
- beat: 4.125
  pose: {head_pan: -0.1062, head_tilt: -0.0262, l_shoulder_pitch: 1.1576, l_shoulder_roll: 0.2306, l_elbow: 0.9715, r_shoulder_pitch: 0.9761, r_shoulder_roll: -0.3149, r_elbow: 2.2743, l_hip_yaw: -0.0456,
    l_hip_roll: 0.0322, l_hip_pitch: 0.0935, l_knee: 0.6573, l_ankle_pitch: 0.5645, l_ankle_roll: -0.0571, r_hip_yaw: -0.0457, r_hip_roll: -0.1042, r_hip_pitch: 0.5813, r_knee: 0.7199, r_ankle_pitch: 0.1393,
    r_ankle_roll: 0.0793}
- beat: 4.25
  pose: {head_pan: -0.1035, head_tilt: -0.0292, l_shoulder_pitch: 1.1611, l_shoulder_roll: 0.2304, l_elbow: 0.9831, r_shoulder_pitch: 0.9588, r_shoulder_roll: -0.3131, r_elbow: 2.2747, l_hip_yaw: -0.0637,
    l_hip_roll: 0.0398, l_hip_pitch: 0.1163, l_knee: 0.6623, l_ankle_pitch: 0.558, l_ankle_roll: -0.0602, r_hip_yaw: -0.0654, r_hip_roll: -0.0967, r_hip_pitch: 0.5874, r_knee: 0.7056, r_ankle_pitch: 0.1303,
    r_ankle_roll: 0.0762}
- beat: 4.375
  pose: {head_pan: -0.1004, head_tilt: -0.028, l_shoulder_pitch: 1.1611, l_shoulder_roll: 0.2312, l_elbow: 0.9899, r_shoulder_pitch: 0.9421, r_shoulder_roll: -0.3071, r_elbow: 2.2758, l_hip_yaw: -0.0792,
    l_hip_roll: 0.0475, l_hip_pitch: 0.1397, l_knee: 0.6672, l_ankle_pitch: 0.5515, l_ankle_roll: -0.0634, r_hip_yaw: -0.0825, r_hip_roll: -0.089, r_hip_pitch: 0.5949, r_knee: 0.6912, r_ankle_pitch: 0.1204,
    r_ankle_roll: 0.0732}
- beat: 4.5
  pose: {head_pan: -0.0986, head_tilt: -0.0223, l_shoulder_pitch: 1.1602, l_shoulder_roll: 0.2305, l_elbow: 0.9891, r_shoulder_pitch: 0.9413, r_shoulder_roll: -0.2992, r_elbow: 2.275, l_hip_yaw: -0.0913,
    l_hip_roll: 0.0543, l_hip_pitch: 0.1626, l_knee: 0.6716, l_ankle_pitch: 0.5452, l_ankle_roll: -0.0662, r_hip_yaw: -0.0963, r_hip_roll: -0.0823, r_hip_pitch: 0.6036, r_knee: 0.6775, r_ankle_pitch: 0.1101,
    r_ankle_roll: 0.0705}
- beat: 4.625
  pose: {head_pan: -0.098, head_tilt: -0.0163, l_shoulder_pitch: 1.1581, l_shoulder_roll: 0.2285, l_elbow: 0.9851, r_shoulder_pitch: 0.9498, r_shoulder_roll: -0.2921, r_elbow: 2.2729, l_hip_yaw: -0.1001,
    l_hip_roll: 0.0591, l_hip_pitch: 0.1818, l_knee: 0.675, l_ankle_pitch: 0.5398, l_ankle_roll: -0.0682, r_hip_yaw: -0.1065, r_hip_roll: -0.0777, r_hip_pitch: 0.6118, r_knee: 0.6663, r_ankle_pitch: 0.1011,
    r_ankle_roll: 0.0687}
- beat: 4.75
  pose: {head_pan: -0.0986, head_tilt: -0.0119, l_shoulder_pitch: 1.1569, l_shoulder_roll: 0.226, l_elbow: 0.9811, r_shoulder_pitch: 0.9579, r_shoulder_roll: -0.2874, r_elbow: 2.2726, l_hip_yaw: -0.1048,
    l_hip_roll: 0.0605, l_hip_pitch: 0.1941, l_knee: 0.6765, l_ankle_pitch: 0.5359, l_ankle_roll: -0.0689, r_hip_yaw: -0.1121, r_hip_roll: -0.0763, r_hip_pitch: 0.618, r_knee: 0.6596, r_ankle_pitch: 0.0953,
    r_ankle_roll: 0.0681}
- beat: 4.875
  pose: {head_pan: -0.0993, head_tilt: -0.0079, l_shoulder_pitch: 1.1616, l_shoulder_roll: 0.2226, l_elbow: 0.9795, r_shoulder_pitch: 0.9603, r_shoulder_roll: -0.2837, r_elbow: 2.2755, l_hip_yaw: -0.1076,
    l_hip_roll: 0.0607, l_hip_pitch: 0.2032, l_knee: 0.6771, l_ankle_pitch: 0.5329, l_ankle_roll: -0.069, r_hip_yaw: -0.1157, r_hip_roll: -0.0762, r_hip_pitch: 0.6232, r_knee: 0.6551, r_ankle_pitch: 0.0909,
    r_ankle_roll: 0.0681}
- beat: 5
  pose: {head_pan: -0.099, head_tilt: -0.0059, l_shoulder_pitch: 1.1717, l_shoulder_roll: 0.2173, l_elbow: 0.9822, r_shoulder_pitch: 0.9572, r_shoulder_roll: -0.2799, r_elbow: 2.2789, l_hip_yaw: -0.1098,
    l_hip_roll: 0.06, l_hip_pitch: 0.2086, l_knee: 0.6772, l_ankle_pitch: 0.5308, l_ankle_roll: -0.0687, r_hip_yaw: -0.1183, r_hip_roll: -0.0769, r_hip_pitch: 0.6265, r_knee: 0.6527, r_ankle_pitch: 0.0885,
    r_ankle_roll: 0.0684}
- beat: 5.125
  pose: {head_pan: -0.097, head_tilt: -0.0074, l_shoulder_pitch: 1.1779, l_shoulder_roll: 0.2142, l_elbow: 0.988, r_shoulder_pitch: 0.9548, r_shoulder_roll: -0.276, r_elbow: 2.2777, l_hip_yaw: -0.1098,
    l_hip_roll: 0.0573, l_hip_pitch: 0.2057, l_knee: 0.6757, l_ankle_pitch: 0.5308, l_ankle_roll: -0.0678, r_hip_yaw: -0.1181, r_hip_roll: -0.0796, r_hip_pitch: 0.6257, r_knee: 0.6553, r_ankle_pitch: 0.0904,
    r_ankle_roll: 0.0694}
- beat: 5.25
  pose: {head_pan: -0.0949, head_tilt: -0.0097, l_shoulder_pitch: 1.1772, l_shoulder_roll: 0.2168, l_elbow: 0.9933, r_shoulder_pitch: 0.96, r_shoulder_roll: -0.2743, r_elbow: 2.2714, l_hip_yaw: -0.104,
    l_hip_roll: 0.0532, l_hip_pitch: 0.1917, l_knee: 0.673, l_ankle_pitch: 0.5344, l_ankle_roll: -0.0662, r_hip_yaw: -0.1113, r_hip_roll: -0.0837, r_hip_pitch: 0.6198, r_knee: 0.6636, r_ankle_pitch: 0.097,
    r_ankle_roll: 0.0709}
- beat: 5.375
  pose: {head_pan: -0.0943, head_tilt: -0.0097, l_shoulder_pitch: 1.1742, l_shoulder_roll: 0.2211, l_elbow: 0.9943, r_shoulder_pitch: 0.9706, r_shoulder_roll: -0.2772, r_elbow: 2.2641, l_hip_yaw: -0.0924,
    l_hip_roll: 0.0503, l_hip_pitch: 0.173, l_knee: 0.6709, l_ankle_pitch: 0.5408, l_ankle_roll: -0.0649, r_hip_yaw: -0.0983, r_hip_roll: -0.0863, r_hip_pitch: 0.6116, r_knee: 0.6731, r_ankle_pitch: 0.1045,
    r_ankle_roll: 0.0719}
- beat: 5.5
  pose: {head_pan: -0.095, head_tilt: -0.009, l_shoulder_pitch: 1.172, l_shoulder_roll: 0.224, l_elbow: 0.9932, r_shoulder_pitch: 0.9761, r_shoulder_roll: -0.283, r_elbow: 2.2601, l_hip_yaw: -0.0759, l_hip_roll: 0.051,
    l_hip_pitch: 0.1579, l_knee: 0.671, l_ankle_pitch: 0.548, l_ankle_roll: -0.0647, r_hip_yaw: -0.0806, r_hip_roll: -0.0853, r_hip_pitch: 0.6055, r_knee: 0.6784, r_ankle_pitch: 0.1079, r_ankle_roll: 0.0717}
- beat: 5.625
  pose: {head_pan: -0.0955, head_tilt: -0.0106, l_shoulder_pitch: 1.1702, l_shoulder_roll: 0.2287, l_elbow: 0.9944, r_shoulder_pitch: 0.9682, r_shoulder_roll: -0.2869, r_elbow: 2.261, l_hip_yaw: -0.0555,
    l_hip_roll: 0.0554, l_hip_pitch: 0.1509, l_knee: 0.6736, l_ankle_pitch: 0.5547, l_ankle_roll: -0.0658, r_hip_yaw: -0.0599, r_hip_roll: -0.0805, r_hip_pitch: 0.6039, r_knee: 0.6771, r_ankle_pitch: 0.1052,
    r_ankle_roll: 0.0702}
- beat: 5.75
  pose: {head_pan: -0.0953, head_tilt: -0.0138, l_shoulder_pitch: 1.1674, l_shoulder_roll: 0.237, l_elbow: 0.995, r_shoulder_pitch: 0.9499, r_shoulder_roll: -0.2866, r_elbow: 2.2641, l_hip_yaw: -0.0314,
    l_hip_roll: 0.0615, l_hip_pitch: 0.1501, l_knee: 0.6777, l_ankle_pitch: 0.5608, l_ankle_roll: -0.0676, r_hip_yaw: -0.0359, r_hip_roll: -0.0742, r_hip_pitch: 0.6066, r_knee: 0.6709, r_ankle_pitch: 0.0976,
    r_ankle_roll: 0.0682}
- beat: 5.875
  pose: {head_pan: -0.0963, head_tilt: -0.016, l_shoulder_pitch: 1.1646, l_shoulder_roll: 0.2433, l_elbow: 0.9902, r_shoulder_pitch: 0.932, r_shoulder_roll: -0.2862, r_elbow: 2.2671, l_hip_yaw: -0.0054,
    l_hip_roll: 0.0669, l_hip_pitch: 0.1527, l_knee: 0.6823, l_ankle_pitch: 0.5663, l_ankle_roll: -0.0692, r_hip_yaw: -0.0103, r_hip_roll: -0.0686, r_hip_pitch: 0.6119, r_knee: 0.6626, r_ankle_pitch: 0.0874,
    r_ankle_roll: 0.0665}
- beat: 6
  pose: {head_pan: -0.1, head_tilt: -0.0168, l_shoulder_pitch: 1.1608, l_shoulder_roll: 0.2426, l_elbow: 0.9837, r_shoulder_pitch: 0.9202, r_shoulder_roll: -0.2904, r_elbow: 2.2688, l_hip_yaw: 0.0186, l_hip_roll: 0.0703,
    l_hip_pitch: 0.1548, l_knee: 0.6862, l_ankle_pitch: 0.5711, l_ankle_roll: -0.0699, r_hip_yaw: 0.0132, r_hip_roll: -0.0653, r_hip_pitch: 0.617, r_knee: 0.6555, r_ankle_pitch: 0.0782, r_ankle_roll: 0.0658}
- beat: 6.125
  pose: {head_pan: -0.1057, head_tilt: -0.0176, l_shoulder_pitch: 1.1553, l_shoulder_roll: 0.2354, l_elbow: 0.984, r_shoulder_pitch: 0.9138, r_shoulder_roll: -0.298, r_elbow: 2.2689, l_hip_yaw: 0.037, l_hip_roll: 0.0715,
    l_hip_pitch: 0.1547, l_knee: 0.6884, l_ankle_pitch: 0.575, l_ankle_roll: -0.0699, r_hip_yaw: 0.0315, r_hip_roll: -0.0644, r_hip_pitch: 0.6203, r_knee: 0.6514, r_ankle_pitch: 0.0723, r_ankle_roll: 0.0661}
- beat: 6.25
  pose: {head_pan: -0.1113, head_tilt: -0.0184, l_shoulder_pitch: 1.1514, l_shoulder_roll: 0.225, l_elbow: 0.9949, r_shoulder_pitch: 0.9097, r_shoulder_roll: -0.3036, r_elbow: 2.2689, l_hip_yaw: 0.0497,
    l_hip_roll: 0.0716, l_hip_pitch: 0.1542, l_knee: 0.6898, l_ankle_pitch: 0.5776, l_ankle_roll: -0.0695, r_hip_yaw: 0.044, r_hip_roll: -0.0645, r_hip_pitch: 0.6225, r_knee: 0.6489, r_ankle_pitch: 0.0685,
    r_ankle_roll: 0.0667}
- beat: 6.375
  pose: {head_pan: -0.1147, head_tilt: -0.0199, l_shoulder_pitch: 1.1511, l_shoulder_roll: 0.2143, l_elbow: 1.0147, r_shoulder_pitch: 0.9061, r_shoulder_roll: -0.3039, r_elbow: 2.2689, l_hip_yaw: 0.0571,
    l_hip_roll: 0.0708, l_hip_pitch: 0.1551, l_knee: 0.6905, l_ankle_pitch: 0.5787, l_ankle_roll: -0.0689, r_hip_yaw: 0.0512, r_hip_roll: -0.0654, r_hip_pitch: 0.6247, r_knee: 0.647, r_ankle_pitch: 0.0656,
    r_ankle_roll: 0.0675}
- beat: 6.5
  pose: {head_pan: -0.1159, head_tilt: -0.0232, l_shoulder_pitch: 1.1532, l_shoulder_roll: 0.2061, l_elbow: 1.034, r_shoulder_pitch: 0.9004, r_shoulder_roll: -0.3006, r_elbow: 2.268, l_hip_yaw: 0.0625,
    l_hip_roll: 0.0688, l_hip_pitch: 0.1559, l_knee: 0.6904, l_ankle_pitch: 0.5791, l_ankle_roll: -0.068, r_hip_yaw: 0.0564, r_hip_roll: -0.0675, r_hip_pitch: 0.6269, r_knee: 0.646, r_ankle_pitch: 0.0636,
    r_ankle_roll: 0.0685}
- beat: 6.625
  pose: {head_pan: -0.1155, head_tilt: -0.0281, l_shoulder_pitch: 1.1555, l_shoulder_roll: 0.2018, l_elbow: 1.0441, r_shoulder_pitch: 0.889, r_shoulder_roll: -0.2968, r_elbow: 2.266, l_hip_yaw: 0.0684,
    l_hip_roll: 0.0659, l_hip_pitch: 0.1534, l_knee: 0.6891, l_ankle_pitch: 0.5798, l_ankle_roll: -0.0668, r_hip_yaw: 0.0624, r_hip_roll: -0.0706, r_hip_pitch: 0.6281, r_knee: 0.6474, r_ankle_pitch: 0.0634,
    r_ankle_roll: 0.0698}
- beat: 6.75
  pose: {head_pan: -0.1143, head_tilt: -0.033, l_shoulder_pitch: 1.153, l_shoulder_roll: 0.1999, l_elbow: 1.0465, r_shoulder_pitch: 0.8711, r_shoulder_roll: -0.2952, r_elbow: 2.2648, l_hip_yaw: 0.0755,
    l_hip_roll: 0.0625, l_hip_pitch: 0.1455, l_knee: 0.6862, l_ankle_pitch: 0.5814, l_ankle_roll: -0.0655, r_hip_yaw: 0.0699, r_hip_roll: -0.0743, r_hip_pitch: 0.6269, r_knee: 0.6524, r_ankle_pitch: 0.0662,
    r_ankle_roll: 0.0714}
- beat: 6.875
  pose: {head_pan: -0.1105, head_tilt: -0.0369, l_shoulder_pitch: 1.1371, l_shoulder_roll: 0.199, l_elbow: 1.0445, r_shoulder_pitch: 0.8501, r_shoulder_roll: -0.2977, r_elbow: 2.2666, l_hip_yaw: 0.082,
    l_hip_roll: 0.0567, l_hip_pitch: 0.1286, l_knee: 0.6799, l_ankle_pitch: 0.5838, l_ankle_roll: -0.0634, r_hip_yaw: 0.0775, r_hip_roll: -0.0804, r_hip_pitch: 0.6222, r_knee: 0.6646, r_ankle_pitch: 0.075,
    r_ankle_roll: 0.0738}
- beat: 7
  pose: {head_pan: -0.1044, head_tilt: -0.0398, l_shoulder_pitch: 1.1136, l_shoulder_roll: 0.197, l_elbow: 1.0399, r_shoulder_pitch: 0.8353, r_shoulder_roll: -0.3015, r_elbow: 2.271, l_hip_yaw: 0.0861,
    l_hip_roll: 0.0483, l_hip_pitch: 0.1084, l_knee: 0.6715, l_ankle_pitch: 0.5856, l_ankle_roll: -0.0603, r_hip_yaw: 0.083, r_hip_roll: -0.0892, r_hip_pitch: 0.6164, r_knee: 0.6807, r_ankle_pitch: 0.0869,
    r_ankle_roll: 0.0772}
- beat: 7.125
  pose: {head_pan: -0.098, head_tilt: -0.0418, l_shoulder_pitch: 1.0966, l_shoulder_roll: 0.192, l_elbow: 1.0299, r_shoulder_pitch: 0.8345, r_shoulder_roll: -0.3043, r_elbow: 2.2775, l_hip_yaw: 0.0867,
    l_hip_roll: 0.0394, l_hip_pitch: 0.0936, l_knee: 0.6644, l_ankle_pitch: 0.5859, l_ankle_roll: -0.0571, r_hip_yaw: 0.0846, r_hip_roll: -0.0983, r_hip_pitch: 0.6125, r_knee: 0.694, r_ankle_pitch: 0.0967,
    r_ankle_roll: 0.0806}
- beat: 7.25
  pose: {head_pan: -0.0936, head_tilt: -0.0422, l_shoulder_pitch: 1.092, l_shoulder_roll: 0.1846, l_elbow: 1.0174, r_shoulder_pitch: 0.845, r_shoulder_roll: -0.3058, r_elbow: 2.283, l_hip_yaw: 0.0847, l_hip_roll: 0.0336,
    l_hip_pitch: 0.0876, l_knee: 0.6608, l_ankle_pitch: 0.5852, l_ankle_roll: -0.0549, r_hip_yaw: 0.083, r_hip_roll: -0.1041, r_hip_pitch: 0.6111, r_knee: 0.7005, r_ankle_pitch: 0.1015, r_ankle_roll: 0.0828}
- beat: 7.375
  pose: {head_pan: -0.0921, head_tilt: -0.0402, l_shoulder_pitch: 1.0984, l_shoulder_roll: 0.1764, l_elbow: 1.009, r_shoulder_pitch: 0.8613, r_shoulder_roll: -0.3049, r_elbow: 2.2843, l_hip_yaw: 0.0814,
    l_hip_roll: 0.0336, l_hip_pitch: 0.0907, l_knee: 0.6615, l_ankle_pitch: 0.5842, l_ankle_roll: -0.0548, r_hip_yaw: 0.0796, r_hip_roll: -0.1041, r_hip_pitch: 0.6116, r_knee: 0.6988, r_ankle_pitch: 0.1005,
    r_ankle_roll: 0.0828}
- beat: 7.5
  pose: {head_pan: -0.0923, head_tilt: -0.0365, l_shoulder_pitch: 1.1093, l_shoulder_roll: 0.1692, l_elbow: 1.0039, r_shoulder_pitch: 0.8738, r_shoulder_roll: -0.3012, r_elbow: 2.2836, l_hip_yaw: 0.0783,
    l_hip_roll: 0.039, l_hip_pitch: 0.0978, l_knee: 0.6655, l_ankle_pitch: 0.5839, l_ankle_roll: -0.0566, r_hip_yaw: 0.0761, r_hip_roll: -0.0984, r_hip_pitch: 0.6122, r_knee: 0.6921, r_ankle_pitch: 0.0963,
    r_ankle_roll: 0.0808}
- beat: 7.625
  pose: {head_pan: -0.0929, head_tilt: -0.0309, l_shoulder_pitch: 1.1208, l_shoulder_roll: 0.1643, l_elbow: 0.9986, r_shoulder_pitch: 0.8795, r_shoulder_roll: -0.2968, r_elbow: 2.2855, l_hip_yaw: 0.0757,
    l_hip_roll: 0.0491, l_hip_pitch: 0.1047, l_knee: 0.6713, l_ankle_pitch: 0.5852, l_ankle_roll: -0.0602, r_hip_yaw: 0.0732, r_hip_roll: -0.0881, r_hip_pitch: 0.6109, r_knee: 0.684, r_ankle_pitch: 0.0918,
    r_ankle_roll: 0.077}
- beat: 7.75
  pose: {head_pan: -0.0933, head_tilt: -0.0211, l_shoulder_pitch: 1.1318, l_shoulder_roll: 0.1612, l_elbow: 0.9951, r_shoulder_pitch: 0.8825, r_shoulder_roll: -0.2929, r_elbow: 2.2913, l_hip_yaw: 0.0732,
    l_hip_roll: 0.062, l_hip_pitch: 0.1099, l_knee: 0.6778, l_ankle_pitch: 0.5877, l_ankle_roll: -0.0648, r_hip_yaw: 0.0705, r_hip_roll: -0.075, r_hip_pitch: 0.6078, r_knee: 0.6762, r_ankle_pitch: 0.0882,
    r_ankle_roll: 0.0723}
- beat: 7.875
  pose: {head_pan: -0.0938, head_tilt: -0.0077, l_shoulder_pitch: 1.1397, l_shoulder_roll: 0.1575, l_elbow: 0.9981, r_shoulder_pitch: 0.8845, r_shoulder_roll: -0.2895, r_elbow: 2.2978, l_hip_yaw: 0.0701,
    l_hip_roll: 0.0753, l_hip_pitch: 0.1149, l_knee: 0.6844, l_ankle_pitch: 0.5903, l_ankle_roll: -0.0696, r_hip_yaw: 0.0673, r_hip_roll: -0.0616, r_hip_pitch: 0.6044, r_knee: 0.6687, r_ankle_pitch: 0.0851,
    r_ankle_roll: 0.0674}
- beat: 8
  pose: {head_pan: -0.094, head_tilt: 0.0026, l_shoulder_pitch: 1.1414, l_shoulder_roll: 0.1511, l_elbow: 1.0079, r_shoulder_pitch: 0.882, r_shoulder_roll: -0.2865, r_elbow: 2.3009, l_hip_yaw: 0.0647, l_hip_roll: 0.0856,
    l_hip_pitch: 0.1198, l_knee: 0.6897, l_ankle_pitch: 0.5918, l_ankle_roll: -0.0732, r_hip_yaw: 0.0617, r_hip_roll: -0.0512, r_hip_pitch: 0.6016, r_knee: 0.6628, r_ankle_pitch: 0.083, r_ankle_roll: 0.0636}
- beat: 8.125
  pose: {head_pan: -0.0925, head_tilt: 0.0018, l_shoulder_pitch: 1.1349, l_shoulder_roll: 0.1428, l_elbow: 1.0203, r_shoulder_pitch: 0.8726, r_shoulder_roll: -0.2842, r_elbow: 2.2983, l_hip_yaw: 0.0546,
    l_hip_roll: 0.0883, l_hip_pitch: 0.1219, l_knee: 0.691, l_ankle_pitch: 0.5908, l_ankle_roll: -0.0742, r_hip_yaw: 0.0516, r_hip_roll: -0.0482, r_hip_pitch: 0.599, r_knee: 0.6622, r_ankle_pitch: 0.0848,
    r_ankle_roll: 0.0624}
- beat: 8.25
  pose: {head_pan: -0.0897, head_tilt: -0.0127, l_shoulder_pitch: 1.1191, l_shoulder_roll: 0.1397, l_elbow: 1.033, r_shoulder_pitch: 0.8576, r_shoulder_roll: -0.2817, r_elbow: 2.2895, l_hip_yaw: 0.0387,
    l_hip_roll: 0.0806, l_hip_pitch: 0.116, l_knee: 0.6858, l_ankle_pitch: 0.5873, l_ankle_roll: -0.0715, r_hip_yaw: 0.0363, r_hip_roll: -0.0557, r_hip_pitch: 0.5948, r_knee: 0.6714, r_ankle_pitch: 0.094,
    r_ankle_roll: 0.0648}
- beat: 8.375
  pose: {head_pan: -0.087, head_tilt: -0.0317, l_shoulder_pitch: 1.0972, l_shoulder_roll: 0.149, l_elbow: 1.0424, r_shoulder_pitch: 0.8413, r_shoulder_roll: -0.2763, r_elbow: 2.2782, l_hip_yaw: 0.0199,
    l_hip_roll: 0.066, l_hip_pitch: 0.1007, l_knee: 0.6757, l_ankle_pitch: 0.5832, l_ankle_roll: -0.0668, r_hip_yaw: 0.0188, r_hip_roll: -0.0701, r_hip_pitch: 0.5877, r_knee: 0.69, r_ankle_pitch: 0.1106,
    r_ankle_roll: 0.0693}
- beat: 8.5
  pose: {head_pan: -0.0848, head_tilt: -0.0439, l_shoulder_pitch: 1.0792, l_shoulder_roll: 0.1701, l_elbow: 1.0396, r_shoulder_pitch: 0.8289, r_shoulder_roll: -0.2659, r_elbow: 2.2696, l_hip_yaw: 0.0014,
    l_hip_roll: 0.0503, l_hip_pitch: 0.0814, l_knee: 0.6648, l_ankle_pitch: 0.58, l_ankle_roll: -0.062, r_hip_yaw: 0.0018, r_hip_roll: -0.0858, r_hip_pitch: 0.5787, r_knee: 0.7121, r_ankle_pitch: 0.13,
    r_ankle_roll: 0.0741}
- beat: 8.625
  pose: {head_pan: -0.0826, head_tilt: -0.0469, l_shoulder_pitch: 1.0756, l_shoulder_roll: 0.1919, l_elbow: 1.0229, r_shoulder_pitch: 0.8236, r_shoulder_roll: -0.2518, r_elbow: 2.2667, l_hip_yaw: -0.015,
    l_hip_roll: 0.0387, l_hip_pitch: 0.068, l_knee: 0.6571, l_ankle_pitch: 0.5773, l_ankle_roll: -0.0588, r_hip_yaw: -0.0134, r_hip_roll: -0.0975, r_hip_pitch: 0.5719, r_knee: 0.7285, r_ankle_pitch: 0.1448,
    r_ankle_roll: 0.0775}
- beat: 8.75
  pose: {head_pan: -0.0806, head_tilt: -0.0456, l_shoulder_pitch: 1.0893, l_shoulder_roll: 0.2061, l_elbow: 1.0014, r_shoulder_pitch: 0.8276, r_shoulder_roll: -0.237, r_elbow: 2.2692, l_hip_yaw: -0.0272,
    l_hip_roll: 0.0346, l_hip_pitch: 0.0686, l_knee: 0.655, l_ankle_pitch: 0.5741, l_ankle_roll: -0.058, r_hip_yaw: -0.0255, r_hip_roll: -0.1016, r_hip_pitch: 0.571, r_knee: 0.7322, r_ankle_pitch: 0.1488,
    r_ankle_roll: 0.0783}
- beat: 8.875
  pose: {head_pan: -0.0794, head_tilt: -0.0467, l_shoulder_pitch: 1.1062, l_shoulder_roll: 0.2103, l_elbow: 0.9882, r_shoulder_pitch: 0.834, r_shoulder_roll: -0.227, r_elbow: 2.2724, l_hip_yaw: -0.0348,
    l_hip_roll: 0.0357, l_hip_pitch: 0.0795, l_knee: 0.6566, l_ankle_pitch: 0.5704, l_ankle_roll: -0.0588, r_hip_yaw: -0.0339, r_hip_roll: -0.1005, r_hip_pitch: 0.575, r_knee: 0.7261, r_ankle_pitch: 0.1444,
    r_ankle_roll: 0.0775}
- beat: 9
  pose: {head_pan: -0.0803, head_tilt: -0.0498, l_shoulder_pitch: 1.1106, l_shoulder_roll: 0.202, l_elbow: 0.9922, r_shoulder_pitch: 0.8344, r_shoulder_roll: -0.2281, r_elbow: 2.2725, l_hip_yaw: -0.0386,
    l_hip_roll: 0.0398, l_hip_pitch: 0.0959, l_knee: 0.6604, l_ankle_pitch: 0.5668, l_ankle_roll: -0.0601, r_hip_yaw: -0.0389, r_hip_roll: -0.0963, r_hip_pitch: 0.5819, r_knee: 0.7145, r_ankle_pitch: 0.1349,
    r_ankle_roll: 0.076}
- beat: 9.125
  pose: {head_pan: -0.0827, head_tilt: -0.0497, l_shoulder_pitch: 1.1038, l_shoulder_roll: 0.1895, l_elbow: 1.0057, r_shoulder_pitch: 0.8307, r_shoulder_roll: -0.2363, r_elbow: 2.27, l_hip_yaw: -0.0417,
    l_hip_roll: 0.0443, l_hip_pitch: 0.113, l_knee: 0.6645, l_ankle_pitch: 0.5634, l_ankle_roll: -0.0614, r_hip_yaw: -0.0433, r_hip_roll: -0.0917, r_hip_pitch: 0.5892, r_knee: 0.7021, r_ankle_pitch: 0.1249,
    r_ankle_roll: 0.0746}
- beat: 9.25
  pose: {head_pan: -0.0853, head_tilt: -0.0458, l_shoulder_pitch: 1.0962, l_shoulder_roll: 0.1799, l_elbow: 1.0181, r_shoulder_pitch: 0.8321, r_shoulder_roll: -0.2453, r_elbow: 2.2662, l_hip_yaw: -0.0459,
    l_hip_roll: 0.0478, l_hip_pitch: 0.129, l_knee: 0.6681, l_ankle_pitch: 0.5599, l_ankle_roll: -0.0624, r_hip_yaw: -0.0487, r_hip_roll: -0.0881, r_hip_pitch: 0.596, r_knee: 0.6912, r_ankle_pitch: 0.1162,
    r_ankle_roll: 0.0735}
- beat: 9.375
  pose: {head_pan: -0.0868, head_tilt: -0.0439, l_shoulder_pitch: 1.094, l_shoulder_roll: 0.1749, l_elbow: 1.027, r_shoulder_pitch: 0.8401, r_shoulder_roll: -0.2511, r_elbow: 2.2632, l_hip_yaw: -0.0518,
    l_hip_roll: 0.0501, l_hip_pitch: 0.1431, l_knee: 0.6707, l_ankle_pitch: 0.5561, l_ankle_roll: -0.0631, r_hip_yaw: -0.0557, r_hip_roll: -0.0858, r_hip_pitch: 0.6019, r_knee: 0.6826, r_ankle_pitch: 0.1093,
    r_ankle_roll: 0.0728}
- beat: 9.5
  pose: {head_pan: -0.0874, head_tilt: -0.0469, l_shoulder_pitch: 1.0954, l_shoulder_roll: 0.1764, l_elbow: 1.0392, r_shoulder_pitch: 0.8476, r_shoulder_roll: -0.2535, r_elbow: 2.2627, l_hip_yaw: -0.0594,
    l_hip_roll: 0.0516, l_hip_pitch: 0.1539, l_knee: 0.6722, l_ankle_pitch: 0.5525, l_ankle_roll: -0.0638, r_hip_yaw: -0.064, r_hip_roll: -0.0843, r_hip_pitch: 0.6061, r_knee: 0.6769, r_ankle_pitch: 0.1051,
    r_ankle_roll: 0.0721}
- beat: 9.625
  pose: {head_pan: -0.0876, head_tilt: -0.0514, l_shoulder_pitch: 1.0959, l_shoulder_roll: 0.1829, l_elbow: 1.0559, r_shoulder_pitch: 0.8482, r_shoulder_roll: -0.2528, r_elbow: 2.2632, l_hip_yaw: -0.0682,
    l_hip_roll: 0.0537, l_hip_pitch: 0.1604, l_knee: 0.6732, l_ankle_pitch: 0.55, l_ankle_roll: -0.0649, r_hip_yaw: -0.0732, r_hip_roll: -0.0823, r_hip_pitch: 0.6073, r_knee: 0.674, r_ankle_pitch: 0.104,
    r_ankle_roll: 0.0712}
- beat: 9.75
  pose: {head_pan: -0.0873, head_tilt: -0.0534, l_shoulder_pitch: 1.0908, l_shoulder_roll: 0.1893, l_elbow: 1.0705, r_shoulder_pitch: 0.8414, r_shoulder_roll: -0.2476, r_elbow: 2.2612, l_hip_yaw: -0.0791,
    l_hip_roll: 0.0565, l_hip_pitch: 0.1597, l_knee: 0.6734, l_ankle_pitch: 0.5491, l_ankle_roll: -0.0663, r_hip_yaw: -0.084, r_hip_roll: -0.0798, r_hip_pitch: 0.6033, r_knee: 0.6755, r_ankle_pitch: 0.1078,
    r_ankle_roll: 0.0701}
- beat: 9.875
  pose: {head_pan: -0.0868, head_tilt: -0.0531, l_shoulder_pitch: 1.0799, l_shoulder_roll: 0.1928, l_elbow: 1.0761, r_shoulder_pitch: 0.8348, r_shoulder_roll: -0.24, r_elbow: 2.2565, l_hip_yaw: -0.0931,
    l_hip_roll: 0.0587, l_hip_pitch: 0.1525, l_knee: 0.6726, l_ankle_pitch: 0.5495, l_ankle_roll: -0.0676, r_hip_yaw: -0.0972, r_hip_roll: -0.078, r_hip_pitch: 0.5947, r_knee: 0.6815, r_ankle_pitch: 0.1163,
    r_ankle_roll: 0.0692}
- beat: 10
  pose: {head_pan: -0.0868, head_tilt: -0.0516, l_shoulder_pitch: 1.0718, l_shoulder_roll: 0.1951, l_elbow: 1.0682, r_shoulder_pitch: 0.8375, r_shoulder_roll: -0.235, r_elbow: 2.2531, l_hip_yaw: -0.1106,
    l_hip_roll: 0.0608, l_hip_pitch: 0.1437, l_knee: 0.6717, l_ankle_pitch: 0.55, l_ankle_roll: -0.069, r_hip_yaw: -0.1136, r_hip_roll: -0.0766, r_hip_pitch: 0.584, r_knee: 0.6888, r_ankle_pitch: 0.1268,
    r_ankle_roll: 0.0685}
- beat: 10.125
  pose: {head_pan: -0.0874, head_tilt: -0.0489, l_shoulder_pitch: 1.0754, l_shoulder_roll: 0.1969, l_elbow: 1.0489, r_shoulder_pitch: 0.8505, r_shoulder_roll: -0.2353, r_elbow: 2.2546, l_hip_yaw: -0.131,
    l_hip_roll: 0.0648, l_hip_pitch: 0.138, l_knee: 0.6722, l_ankle_pitch: 0.5498, l_ankle_roll: -0.0711, r_hip_yaw: -0.1331, r_hip_roll: -0.0736, r_hip_pitch: 0.5735, r_knee: 0.6938, r_ankle_pitch: 0.136,
    r_ankle_roll: 0.0672}
- beat: 10.25
  pose: {head_pan: -0.087, head_tilt: -0.0444, l_shoulder_pitch: 1.0882, l_shoulder_roll: 0.1969, l_elbow: 1.0273, r_shoulder_pitch: 0.8651, r_shoulder_roll: -0.239, r_elbow: 2.2589, l_hip_yaw: -0.1525,
    l_hip_roll: 0.0708, l_hip_pitch: 0.1361, l_knee: 0.6741, l_ankle_pitch: 0.5493, l_ankle_roll: -0.074, r_hip_yaw: -0.1541, r_hip_roll: -0.0685, r_hip_pitch: 0.564, r_knee: 0.6957, r_ankle_pitch: 0.143,
    r_ankle_roll: 0.0654}
- beat: 10.375
  pose: {head_pan: -0.0847, head_tilt: -0.0392, l_shoulder_pitch: 1.1026, l_shoulder_roll: 0.1958, l_elbow: 1.012, r_shoulder_pitch: 0.8727, r_shoulder_roll: -0.243, r_elbow: 2.2626, l_hip_yaw: -0.1729,
    l_hip_roll: 0.078, l_hip_pitch: 0.137, l_knee: 0.6768, l_ankle_pitch: 0.5484, l_ankle_roll: -0.0772, r_hip_yaw: -0.1741, r_hip_roll: -0.0625, r_hip_pitch: 0.5562, r_knee: 0.6954, r_ankle_pitch: 0.1478,
    r_ankle_roll: 0.0632}
- beat: 10.5
  pose: {head_pan: -0.0816, head_tilt: -0.034, l_shoulder_pitch: 1.1159, l_shoulder_roll: 0.1949, l_elbow: 1.0047, r_shoulder_pitch: 0.8744, r_shoulder_roll: -0.2468, r_elbow: 2.2655, l_hip_yaw: -0.1903,
    l_hip_roll: 0.0857, l_hip_pitch: 0.1419, l_knee: 0.6798, l_ankle_pitch: 0.5468, l_ankle_roll: -0.0806, r_hip_yaw: -0.1916, r_hip_roll: -0.0559, r_hip_pitch: 0.5519, r_knee: 0.6925, r_ankle_pitch: 0.1496,
    r_ankle_roll: 0.061}
- beat: 10.625
  pose: {head_pan: -0.0792, head_tilt: -0.0289, l_shoulder_pitch: 1.1265, l_shoulder_roll: 0.1929, l_elbow: 1.0064, r_shoulder_pitch: 0.8752, r_shoulder_roll: -0.2509, r_elbow: 2.268, l_hip_yaw: -0.2041,
    l_hip_roll: 0.0932, l_hip_pitch: 0.153, l_knee: 0.6828, l_ankle_pitch: 0.5435, l_ankle_roll: -0.0837, r_hip_yaw: -0.206, r_hip_roll: -0.0492, r_hip_pitch: 0.553, r_knee: 0.6862, r_ankle_pitch: 0.1468,
    r_ankle_roll: 0.0587}
- beat: 10.75
  pose: {head_pan: -0.0773, head_tilt: -0.0256, l_shoulder_pitch: 1.1307, l_shoulder_roll: 0.1902, l_elbow: 1.0164, r_shoulder_pitch: 0.8741, r_shoulder_roll: -0.2543, r_elbow: 2.2695, l_hip_yaw: -0.2141,
    l_hip_roll: 0.0992, l_hip_pitch: 0.1679, l_knee: 0.6851, l_ankle_pitch: 0.5387, l_ankle_roll: -0.0862, r_hip_yaw: -0.2172, r_hip_roll: -0.044, r_hip_pitch: 0.5587, r_knee: 0.6782, r_ankle_pitch: 0.141,
    r_ankle_roll: 0.057}
- beat: 10.875
  pose: {head_pan: -0.0748, head_tilt: -0.0252, l_shoulder_pitch: 1.1254, l_shoulder_roll: 0.1896, l_elbow: 1.0321, r_shoulder_pitch: 0.8676, r_shoulder_roll: -0.2566, r_elbow: 2.2693, l_hip_yaw: -0.2194,
    l_hip_roll: 0.1018, l_hip_pitch: 0.1819, l_knee: 0.6859, l_ankle_pitch: 0.5339, l_ankle_roll: -0.0872, r_hip_yaw: -0.2237, r_hip_roll: -0.0417, r_hip_pitch: 0.5665, r_knee: 0.6715, r_ankle_pitch: 0.1348,
    r_ankle_roll: 0.0563}
- beat: 11
  pose: {head_pan: -0.0714, head_tilt: -0.0252, l_shoulder_pitch: 1.1171, l_shoulder_roll: 0.1918, l_elbow: 1.0463, r_shoulder_pitch: 0.8593, r_shoulder_roll: -0.2589, r_elbow: 2.2682, l_hip_yaw: -0.2204,
    l_hip_roll: 0.1026, l_hip_pitch: 0.1914, l_knee: 0.686, l_ankle_pitch: 0.5306, l_ankle_roll: -0.0875, r_hip_yaw: -0.2256, r_hip_roll: -0.0409, r_hip_pitch: 0.5729, r_knee: 0.667, r_ankle_pitch: 0.1299,
    r_ankle_roll: 0.056}
- beat: 11.125
  pose: {head_pan: -0.0668, head_tilt: -0.0229, l_shoulder_pitch: 1.1149, l_shoulder_roll: 0.1944, l_elbow: 1.0535, r_shoulder_pitch: 0.8559, r_shoulder_roll: -0.2624, r_elbow: 2.2672, l_hip_yaw: -0.2162,
    l_hip_roll: 0.1047, l_hip_pitch: 0.1957, l_knee: 0.6872, l_ankle_pitch: 0.5305, l_ankle_roll: -0.0881, r_hip_yaw: -0.2218, r_hip_roll: -0.0385, r_hip_pitch: 0.5761, r_knee: 0.6635, r_ankle_pitch: 0.1262,
    r_ankle_roll: 0.0552}
- beat: 11.25
  pose: {head_pan: -0.061, head_tilt: -0.0197, l_shoulder_pitch: 1.1177, l_shoulder_roll: 0.1949, l_elbow: 1.056, r_shoulder_pitch: 0.8552, r_shoulder_roll: -0.2659, r_elbow: 2.2668, l_hip_yaw: -0.2076,
    l_hip_roll: 0.1091, l_hip_pitch: 0.196, l_knee: 0.6901, l_ankle_pitch: 0.5333, l_ankle_roll: -0.0893, r_hip_yaw: -0.2132, r_hip_roll: -0.0335, r_hip_pitch: 0.5763, r_knee: 0.6602, r_ankle_pitch: 0.123,
    r_ankle_roll: 0.0534}
- beat: 11.375
  pose: {head_pan: -0.0531, head_tilt: -0.0178, l_shoulder_pitch: 1.1176, l_shoulder_roll: 0.1944, l_elbow: 1.057, r_shoulder_pitch: 0.8518, r_shoulder_roll: -0.2682, r_elbow: 2.2666, l_hip_yaw: -0.1926,
    l_hip_roll: 0.1148, l_hip_pitch: 0.1912, l_knee: 0.694, l_ankle_pitch: 0.5395, l_ankle_roll: -0.0908, r_hip_yaw: -0.1978, r_hip_roll: -0.0269, r_hip_pitch: 0.5737, r_knee: 0.6578, r_ankle_pitch: 0.1205,
    r_ankle_roll: 0.051}
- beat: 11.5
  pose: {head_pan: -0.0439, head_tilt: -0.0162, l_shoulder_pitch: 1.1147, l_shoulder_roll: 0.1957, l_elbow: 1.0569, r_shoulder_pitch: 0.8468, r_shoulder_roll: -0.2698, r_elbow: 2.2672, l_hip_yaw: -0.1712,
    l_hip_roll: 0.1211, l_hip_pitch: 0.1855, l_knee: 0.6986, l_ankle_pitch: 0.5472, l_ankle_roll: -0.0923, r_hip_yaw: -0.176, r_hip_roll: -0.0194, r_hip_pitch: 0.5718, r_knee: 0.6546, r_ankle_pitch: 0.1165,
    r_ankle_roll: 0.0483}
- beat: 11.625
  pose: {head_pan: -0.0352, head_tilt: -0.0134, l_shoulder_pitch: 1.1137, l_shoulder_roll: 0.1985, l_elbow: 1.0522, r_shoulder_pitch: 0.8454, r_shoulder_roll: -0.2738, r_elbow: 2.2692, l_hip_yaw: -0.1425,
    l_hip_roll: 0.1273, l_hip_pitch: 0.1839, l_knee: 0.704, l_ankle_pitch: 0.5548, l_ankle_roll: -0.0936, r_hip_yaw: -0.1474, r_hip_roll: -0.0119, r_hip_pitch: 0.5744, r_knee: 0.6482, r_ankle_pitch: 0.1082,
    r_ankle_roll: 0.0457}
- beat: 11.75
  pose: {head_pan: -0.029, head_tilt: -0.0099, l_shoulder_pitch: 1.1169, l_shoulder_roll: 0.2001, l_elbow: 1.0418, r_shoulder_pitch: 0.8498, r_shoulder_roll: -0.2801, r_elbow: 2.2705, l_hip_yaw: -0.1093,
    l_hip_roll: 0.1315, l_hip_pitch: 0.1859, l_knee: 0.7093, l_ankle_pitch: 0.5617, l_ankle_roll: -0.0941, r_hip_yaw: -0.1145, r_hip_roll: -0.0064, r_hip_pitch: 0.5812, r_knee: 0.6399, r_ankle_pitch: 0.0965,
    r_ankle_roll: 0.0439}
- beat: 11.875
  pose: {head_pan: -0.0272, head_tilt: -0.007, l_shoulder_pitch: 1.1227, l_shoulder_roll: 0.1972, l_elbow: 1.0293, r_shoulder_pitch: 0.8577, r_shoulder_roll: -0.2868, r_elbow: 2.2702, l_hip_yaw: -0.0746,
    l_hip_roll: 0.1331, l_hip_pitch: 0.1891, l_knee: 0.7141, l_ankle_pitch: 0.5678, l_ankle_roll: -0.0937, r_hip_yaw: -0.0804, r_hip_roll: -0.0038, r_hip_pitch: 0.59, r_knee: 0.6314, r_ankle_pitch: 0.0838,
    r_ankle_roll: 0.0434}
- beat: 12
  pose: {head_pan: -0.0286, head_tilt: -0.0042, l_shoulder_pitch: 1.1279, l_shoulder_roll: 0.1901, l_elbow: 1.0201, r_shoulder_pitch: 0.865, r_shoulder_roll: -0.2925, r_elbow: 2.2695, l_hip_yaw: -0.0422,
    l_hip_roll: 0.1329, l_hip_pitch: 0.1908, l_knee: 0.7179, l_ankle_pitch: 0.5736, l_ankle_roll: -0.0927, r_hip_yaw: -0.0485, r_hip_roll: -0.0034, r_hip_pitch: 0.5978, r_knee: 0.6245, r_ankle_pitch: 0.0728,
    r_ankle_roll: 0.0438}
- beat: 12.125
  pose: {head_pan: -0.0309, head_tilt: 0.0005, l_shoulder_pitch: 1.1327, l_shoulder_roll: 0.18, l_elbow: 1.0156, r_shoulder_pitch: 0.8725, r_shoulder_roll: -0.2952, r_elbow: 2.2686, l_hip_yaw: -0.0148,
    l_hip_roll: 0.1314, l_hip_pitch: 0.1896, l_knee: 0.7202, l_ankle_pitch: 0.5788, l_ankle_roll: -0.0914, r_hip_yaw: -0.0213, r_hip_roll: -0.0046, r_hip_pitch: 0.6034, r_knee: 0.6205, r_ankle_pitch: 0.065,
    r_ankle_roll: 0.0448}
- beat: 12.25
  pose: {head_pan: -0.0328, head_tilt: 0.0075, l_shoulder_pitch: 1.1381, l_shoulder_roll: 0.168, l_elbow: 1.0139, r_shoulder_pitch: 0.8808, r_shoulder_roll: -0.2939, r_elbow: 2.2684, l_hip_yaw: 0.0072,
    l_hip_roll: 0.1293, l_hip_pitch: 0.1859, l_knee: 0.721, l_ankle_pitch: 0.5833, l_ankle_roll: -0.0901, r_hip_yaw: 0.0006, r_hip_roll: -0.0067, r_hip_pitch: 0.6066, r_knee: 0.6191, r_ankle_pitch: 0.0603,
    r_ankle_roll: 0.0461}
- beat: 12.375
  pose: {head_pan: -0.0341, head_tilt: 0.0157, l_shoulder_pitch: 1.1438, l_shoulder_roll: 0.1561, l_elbow: 1.0133, r_shoulder_pitch: 0.8891, r_shoulder_roll: -0.2897, r_elbow: 2.2693, l_hip_yaw: 0.024,
    l_hip_roll: 0.1277, l_hip_pitch: 0.1796, l_knee: 0.7208, l_ankle_pitch: 0.5873, l_ankle_roll: -0.0891, r_hip_yaw: 0.0177, r_hip_roll: -0.0084, r_hip_pitch: 0.6073, r_knee: 0.62, r_ankle_pitch: 0.0586,
    r_ankle_roll: 0.0473}
- beat: 12.5
  pose: {head_pan: -0.0355, head_tilt: 0.0234, l_shoulder_pitch: 1.1487, l_shoulder_roll: 0.1465, l_elbow: 1.011, r_shoulder_pitch: 0.8965, r_shoulder_roll: -0.284, r_elbow: 2.2697, l_hip_yaw: 0.0365, l_hip_roll: 0.1275,
    l_hip_pitch: 0.1693, l_knee: 0.7194, l_ankle_pitch: 0.5915, l_ankle_roll: -0.0887, r_hip_yaw: 0.0309, r_hip_roll: -0.0089, r_hip_pitch: 0.6045, r_knee: 0.6239, r_ankle_pitch: 0.0604, r_ankle_roll: 0.0478}
- beat: 12.625
  pose: {head_pan: -0.0376, head_tilt: 0.0298, l_shoulder_pitch: 1.1492, l_shoulder_roll: 0.1397, l_elbow: 1.0052, r_shoulder_pitch: 0.9013, r_shoulder_roll: -0.2773, r_elbow: 2.2682, l_hip_yaw: 0.0447,
    l_hip_roll: 0.1283, l_hip_pitch: 0.1511, l_knee: 0.716, l_ankle_pitch: 0.5965, l_ankle_roll: -0.0888, r_hip_yaw: 0.0404, r_hip_roll: -0.0084, r_hip_pitch: 0.5964, r_knee: 0.633, r_ankle_pitch: 0.068,
    r_ankle_roll: 0.0479}
- beat: 12.75
  pose: {head_pan: -0.0399, head_tilt: 0.0352, l_shoulder_pitch: 1.1412, l_shoulder_roll: 0.1348, l_elbow: 0.9964, r_shoulder_pitch: 0.9012, r_shoulder_roll: -0.2706, r_elbow: 2.2664, l_hip_yaw: 0.0464,
    l_hip_roll: 0.1293, l_hip_pitch: 0.1219, l_knee: 0.7095, l_ankle_pitch: 0.6026, l_ankle_roll: -0.0892, r_hip_yaw: 0.0443, r_hip_roll: -0.0076, r_hip_pitch: 0.581, r_knee: 0.65, r_ankle_pitch: 0.0839,
    r_ankle_roll: 0.0478}
- beat: 12.875
  pose: {head_pan: -0.0415, head_tilt: 0.0412, l_shoulder_pitch: 1.1262, l_shoulder_roll: 0.1307, l_elbow: 0.9875, r_shoulder_pitch: 0.899, r_shoulder_roll: -0.2648, r_elbow: 2.2668, l_hip_yaw: 0.0402,
    l_hip_roll: 0.1291, l_hip_pitch: 0.086, l_knee: 0.7009, l_ankle_pitch: 0.6085, l_ankle_roll: -0.0892, r_hip_yaw: 0.0411, r_hip_roll: -0.008, r_hip_pitch: 0.5605, r_knee: 0.6731, r_ankle_pitch: 0.1063,
    r_ankle_roll: 0.0479}
- beat: 13
  pose: {head_pan: -0.0433, head_tilt: 0.0489, l_shoulder_pitch: 1.1144, l_shoulder_roll: 0.1286, l_elbow: 0.9801, r_shoulder_pitch: 0.9022, r_shoulder_roll: -0.2604, r_elbow: 2.2706, l_hip_yaw: 0.025,
    l_hip_roll: 0.1264, l_hip_pitch: 0.053, l_knee: 0.6925, l_ankle_pitch: 0.6126, l_ankle_roll: -0.0885, r_hip_yaw: 0.0287, r_hip_roll: -0.0106, r_hip_pitch: 0.5395, r_knee: 0.6965, r_ankle_pitch: 0.1303,
    r_ankle_roll: 0.0486}
- beat: 13.125
  pose: {head_pan: -0.0452, head_tilt: 0.0577, l_shoulder_pitch: 1.116, l_shoulder_roll: 0.1275, l_elbow: 0.9717, r_shoulder_pitch: 0.9115, r_shoulder_roll: -0.2579, r_elbow: 2.2761, l_hip_yaw: 0.0025,
    l_hip_roll: 0.1219, l_hip_pitch: 0.03, l_knee: 0.6864, l_ankle_pitch: 0.6138, l_ankle_roll: -0.0873, r_hip_yaw: 0.0083, r_hip_roll: -0.0149, r_hip_pitch: 0.5218, r_knee: 0.715, r_ankle_pitch: 0.1509,
    r_ankle_roll: 0.0497}
- beat: 13.25
  pose: {head_pan: -0.0454, head_tilt: 0.0644, l_shoulder_pitch: 1.1317, l_shoulder_roll: 0.1258, l_elbow: 0.9634, r_shoulder_pitch: 0.9187, r_shoulder_roll: -0.257, r_elbow: 2.2788, l_hip_yaw: -0.0272,
    l_hip_roll: 0.1166, l_hip_pitch: 0.0196, l_knee: 0.6836, l_ankle_pitch: 0.6119, l_ankle_roll: -0.0859, r_hip_yaw: -0.02, r_hip_roll: -0.0202, r_hip_pitch: 0.5083, r_knee: 0.7263, r_ankle_pitch: 0.1662,
    r_ankle_roll: 0.0511}
- beat: 13.375
  pose: {head_pan: -0.0435, head_tilt: 0.0668, l_shoulder_pitch: 1.1496, l_shoulder_roll: 0.1254, l_elbow: 0.9614, r_shoulder_pitch: 0.9161, r_shoulder_roll: -0.2563, r_elbow: 2.2773, l_hip_yaw: -0.0588,
    l_hip_roll: 0.1118, l_hip_pitch: 0.0165, l_knee: 0.6827, l_ankle_pitch: 0.6085, l_ankle_roll: -0.0849, r_hip_yaw: -0.0509, r_hip_roll: -0.0253, r_hip_pitch: 0.4977, r_knee: 0.7329, r_ankle_pitch: 0.1779,
    r_ankle_roll: 0.0524}
- beat: 13.5
  pose: {head_pan: -0.0413, head_tilt: 0.0656, l_shoulder_pitch: 1.1609, l_shoulder_roll: 0.1273, l_elbow: 0.9682, r_shoulder_pitch: 0.9059, r_shoulder_roll: -0.2589, r_elbow: 2.2737, l_hip_yaw: -0.0878,
    l_hip_roll: 0.108, l_hip_pitch: 0.0187, l_knee: 0.6828, l_ankle_pitch: 0.6044, l_ankle_roll: -0.0843, r_hip_yaw: -0.0796, r_hip_roll: -0.0296, r_hip_pitch: 0.4907, r_knee: 0.7356, r_ankle_pitch: 0.1855,
    r_ankle_roll: 0.0535}
- beat: 13.625
  pose: {head_pan: -0.0404, head_tilt: 0.0638, l_shoulder_pitch: 1.1652, l_shoulder_roll: 0.1288, l_elbow: 0.9784, r_shoulder_pitch: 0.8997, r_shoulder_roll: -0.2662, r_elbow: 2.2707, l_hip_yaw: -0.1115,
    l_hip_roll: 0.1036, l_hip_pitch: 0.0247, l_knee: 0.6829, l_ankle_pitch: 0.5995, l_ankle_roll: -0.0833, r_hip_yaw: -0.1034, r_hip_roll: -0.0345, r_hip_pitch: 0.488, r_knee: 0.7358, r_ankle_pitch: 0.1895,
    r_ankle_roll: 0.0551}
- beat: 13.75
  pose: {head_pan: -0.0415, head_tilt: 0.0603, l_shoulder_pitch: 1.163, l_shoulder_roll: 0.1305, l_elbow: 0.9879, r_shoulder_pitch: 0.9013, r_shoulder_roll: -0.2749, r_elbow: 2.2687, l_hip_yaw: -0.127,
    l_hip_roll: 0.0975, l_hip_pitch: 0.0349, l_knee: 0.6819, l_ankle_pitch: 0.5934, l_ankle_roll: -0.0814, r_hip_yaw: -0.1196, r_hip_roll: -0.0411, r_hip_pitch: 0.4915, r_knee: 0.734, r_ankle_pitch: 0.189,
    r_ankle_roll: 0.0574}
- beat: 13.875
  pose: {head_pan: -0.0426, head_tilt: 0.0529, l_shoulder_pitch: 1.1593, l_shoulder_roll: 0.1343, l_elbow: 0.9942, r_shoulder_pitch: 0.9038, r_shoulder_roll: -0.2809, r_elbow: 2.2675, l_hip_yaw: -0.1355,
    l_hip_roll: 0.0903, l_hip_pitch: 0.0477, l_knee: 0.6802, l_ankle_pitch: 0.5865, l_ankle_roll: -0.0791, r_hip_yaw: -0.1292, r_hip_roll: -0.0485, r_hip_pitch: 0.4998, r_knee: 0.7308, r_ankle_pitch: 0.1852,
    r_ankle_roll: 0.0599}
- beat: 14
  pose: {head_pan: -0.0412, head_tilt: 0.0395, l_shoulder_pitch: 1.1579, l_shoulder_roll: 0.1403, l_elbow: 0.9991, r_shoulder_pitch: 0.9018, r_shoulder_roll: -0.2839, r_elbow: 2.2667, l_hip_yaw: -0.1369,
    l_hip_roll: 0.0834, l_hip_pitch: 0.062, l_knee: 0.6781, l_ankle_pitch: 0.5798, l_ankle_roll: -0.0767, r_hip_yaw: -0.1319, r_hip_roll: -0.0555, r_hip_pitch: 0.5116, r_knee: 0.7263, r_ankle_pitch: 0.1784,
    r_ankle_roll: 0.0623}
- beat: 14.125
  pose: {head_pan: -0.0363, head_tilt: 0.0222, l_shoulder_pitch: 1.1582, l_shoulder_roll: 0.1462, l_elbow: 1.0072, r_shoulder_pitch: 0.893, r_shoulder_roll: -0.2854, r_elbow: 2.2656, l_hip_yaw: -0.1319,
    l_hip_roll: 0.0777, l_hip_pitch: 0.0754, l_knee: 0.6764, l_ankle_pitch: 0.5744, l_ankle_roll: -0.0745, r_hip_yaw: -0.1282, r_hip_roll: -0.0609, r_hip_pitch: 0.5243, r_knee: 0.721, r_ankle_pitch: 0.1701,
    r_ankle_roll: 0.0641}
- beat: 14.25
  pose: {head_pan: -0.0291, head_tilt: 0.005, l_shoulder_pitch: 1.155, l_shoulder_roll: 0.1506, l_elbow: 1.018, r_shoulder_pitch: 0.8748, r_shoulder_roll: -0.2861, r_elbow: 2.2638, l_hip_yaw: -0.1185, l_hip_roll: 0.0747,
    l_hip_pitch: 0.0848, l_knee: 0.6755, l_ankle_pitch: 0.572, l_ankle_roll: -0.0731, r_hip_yaw: -0.1159, r_hip_roll: -0.0634, r_hip_pitch: 0.5359, r_knee: 0.7156, r_ankle_pitch: 0.1611, r_ankle_roll: 0.065}
- beat: 14.375
  pose: {head_pan: -0.0226, head_tilt: -0.0081, l_shoulder_pitch: 1.1489, l_shoulder_roll: 0.1542, l_elbow: 1.0251, r_shoulder_pitch: 0.8528, r_shoulder_roll: -0.2874, r_elbow: 2.2624, l_hip_yaw: -0.0966,
    l_hip_roll: 0.0764, l_hip_pitch: 0.0909, l_knee: 0.6766, l_ankle_pitch: 0.5733, l_ankle_roll: -0.0731, r_hip_yaw: -0.0948, r_hip_roll: -0.0609, r_hip_pitch: 0.5456, r_knee: 0.7088, r_ankle_pitch: 0.1508,
    r_ankle_roll: 0.0642}
- beat: 14.5
  pose: {head_pan: -0.0178, head_tilt: -0.0153, l_shoulder_pitch: 1.1467, l_shoulder_roll: 0.1577, l_elbow: 1.0233, r_shoulder_pitch: 0.8388, r_shoulder_roll: -0.2903, r_elbow: 2.2635, l_hip_yaw: -0.0672,
    l_hip_roll: 0.0836, l_hip_pitch: 0.0967, l_knee: 0.6806, l_ankle_pitch: 0.5775, l_ankle_roll: -0.075, r_hip_yaw: -0.0663, r_hip_roll: -0.0531, r_hip_pitch: 0.5547, r_knee: 0.6987, r_ankle_pitch: 0.1377,
    r_ankle_roll: 0.0617}
- beat: 14.625
  pose: {head_pan: -0.0139, head_tilt: -0.0167, l_shoulder_pitch: 1.1496, l_shoulder_roll: 0.16, l_elbow: 1.0159, r_shoulder_pitch: 0.8388, r_shoulder_roll: -0.295, r_elbow: 2.2673, l_hip_yaw: -0.0331,
    l_hip_roll: 0.0928, l_hip_pitch: 0.1027, l_knee: 0.686, l_ankle_pitch: 0.5833, l_ankle_roll: -0.0775, r_hip_yaw: -0.0331, r_hip_roll: -0.0435, r_hip_pitch: 0.564, r_knee: 0.6867, r_ankle_pitch: 0.1227,
    r_ankle_roll: 0.0587}
- beat: 14.75
  pose: {head_pan: -0.0112, head_tilt: -0.0144, l_shoulder_pitch: 1.1519, l_shoulder_roll: 0.1593, l_elbow: 1.01, r_shoulder_pitch: 0.8466, r_shoulder_roll: -0.3005, r_elbow: 2.2727, l_hip_yaw: 0.0032,
    l_hip_roll: 0.1009, l_hip_pitch: 0.1074, l_knee: 0.6914, l_ankle_pitch: 0.5898, l_ankle_roll: -0.0797, r_hip_yaw: 0.0024, r_hip_roll: -0.0353, r_hip_pitch: 0.5731, r_knee: 0.6754, r_ankle_pitch: 0.108,
    r_ankle_roll: 0.0565}
- beat: 14.875
  pose: {head_pan: -0.0107, head_tilt: -0.0104, l_shoulder_pitch: 1.1492, l_shoulder_roll: 0.1551, l_elbow: 1.01, r_shoulder_pitch: 0.8529, r_shoulder_roll: -0.3068, r_elbow: 2.279, l_hip_yaw: 0.039, l_hip_roll: 0.1064,
    l_hip_pitch: 0.1092, l_knee: 0.6954, l_ankle_pitch: 0.5964, l_ankle_roll: -0.0811, r_hip_yaw: 0.0376, r_hip_roll: -0.0303, r_hip_pitch: 0.5813, r_knee: 0.6666, r_ankle_pitch: 0.0954, r_ankle_roll: 0.0557}
- beat: 15
  pose: {head_pan: -0.0116, head_tilt: -0.0061, l_shoulder_pitch: 1.1433, l_shoulder_roll: 0.1506, l_elbow: 1.0125, r_shoulder_pitch: 0.8587, r_shoulder_roll: -0.3136, r_elbow: 2.2828, l_hip_yaw: 0.0732,
    l_hip_roll: 0.1086, l_hip_pitch: 0.1067, l_knee: 0.6971, l_ankle_pitch: 0.6027, l_ankle_roll: -0.0814, r_hip_yaw: 0.0715, r_hip_roll: -0.029, r_hip_pitch: 0.588, r_knee: 0.662, r_ankle_pitch: 0.0862,
    r_ankle_roll: 0.0562}
- beat: 15.125
  pose: {head_pan: -0.0138, head_tilt: -0.0015, l_shoulder_pitch: 1.1373, l_shoulder_roll: 0.1482, l_elbow: 1.0138, r_shoulder_pitch: 0.8667, r_shoulder_roll: -0.3173, r_elbow: 2.2812, l_hip_yaw: 0.106,
    l_hip_roll: 0.109, l_hip_pitch: 0.0985, l_knee: 0.6963, l_ankle_pitch: 0.6091, l_ankle_roll: -0.0812, r_hip_yaw: 0.1045, r_hip_roll: -0.0299, r_hip_pitch: 0.5922, r_knee: 0.662, r_ankle_pitch: 0.0809,
    r_ankle_roll: 0.0576}
- beat: 15.25
  pose: {head_pan: -0.0163, head_tilt: 0.0028, l_shoulder_pitch: 1.1309, l_shoulder_roll: 0.1471, l_elbow: 1.0154, r_shoulder_pitch: 0.872, r_shoulder_roll: -0.3171, r_elbow: 2.2786, l_hip_yaw: 0.1369,
    l_hip_roll: 0.1101, l_hip_pitch: 0.0859, l_knee: 0.6942, l_ankle_pitch: 0.6158, l_ankle_roll: -0.0816, r_hip_yaw: 0.1359, r_hip_roll: -0.0304, r_hip_pitch: 0.5939, r_knee: 0.6652, r_ankle_pitch: 0.0788,
    r_ankle_roll: 0.0589}
- beat: 15.375
  pose: {head_pan: -0.0172, head_tilt: 0.006, l_shoulder_pitch: 1.1214, l_shoulder_roll: 0.1472, l_elbow: 1.0195, r_shoulder_pitch: 0.8708, r_shoulder_roll: -0.316, r_elbow: 2.279, l_hip_yaw: 0.1643, l_hip_roll: 0.1114,
    l_hip_pitch: 0.0701, l_knee: 0.6906, l_ankle_pitch: 0.6223, l_ankle_roll: -0.0821, r_hip_yaw: 0.1641, r_hip_roll: -0.0308, r_hip_pitch: 0.5935, r_knee: 0.6716, r_ankle_pitch: 0.0799, r_ankle_roll: 0.0601}
- beat: 15.5
  pose: {head_pan: -0.0168, head_tilt: 0.0079, l_shoulder_pitch: 1.1093, l_shoulder_roll: 0.1478, l_elbow: 1.0232, r_shoulder_pitch: 0.8662, r_shoulder_roll: -0.3155, r_elbow: 2.2806, l_hip_yaw: 0.1886,
    l_hip_roll: 0.1109, l_hip_pitch: 0.0533, l_knee: 0.6854, l_ankle_pitch: 0.6277, l_ankle_roll: -0.0821, r_hip_yaw: 0.1893, r_hip_roll: -0.0331, r_hip_pitch: 0.5928, r_knee: 0.6802, r_ankle_pitch: 0.0829,
    r_ankle_roll: 0.0619}
- beat: 15.625
  pose: {head_pan: -0.0177, head_tilt: 0.0084, l_shoulder_pitch: 1.0975, l_shoulder_roll: 0.1492, l_elbow: 1.0225, r_shoulder_pitch: 0.8614, r_shoulder_roll: -0.314, r_elbow: 2.2808, l_hip_yaw: 0.2103,
    l_hip_roll: 0.1079, l_hip_pitch: 0.0385, l_knee: 0.6796, l_ankle_pitch: 0.6315, l_ankle_roll: -0.0812, r_hip_yaw: 0.2117, r_hip_roll: -0.0379, r_hip_pitch: 0.5935, r_knee: 0.6889, r_ankle_pitch: 0.0859,
    r_ankle_roll: 0.0646}
- beat: 15.75
  pose: {head_pan: -0.0205, head_tilt: 0.0088, l_shoulder_pitch: 1.0907, l_shoulder_roll: 0.1531, l_elbow: 1.0181, r_shoulder_pitch: 0.8611, r_shoulder_roll: -0.3128, r_elbow: 2.2802, l_hip_yaw: 0.2302,
    l_hip_roll: 0.1046, l_hip_pitch: 0.0271, l_knee: 0.6747, l_ankle_pitch: 0.6345, l_ankle_roll: -0.0803, r_hip_yaw: 0.2321, r_hip_roll: -0.0429, r_hip_pitch: 0.5954, r_knee: 0.6958, r_ankle_pitch: 0.0873,
    r_ankle_roll: 0.0672}
- beat: 15.875
  pose: {head_pan: -0.0241, head_tilt: 0.0102, l_shoulder_pitch: 1.0921, l_shoulder_roll: 0.1586, l_elbow: 1.0138, r_shoulder_pitch: 0.8702, r_shoulder_roll: -0.3143, r_elbow: 2.2797, l_hip_yaw: 0.2469,
    l_hip_roll: 0.1017, l_hip_pitch: 0.0204, l_knee: 0.6714, l_ankle_pitch: 0.6366, l_ankle_roll: -0.0796, r_hip_yaw: 0.2491, r_hip_roll: -0.0474, r_hip_pitch: 0.5983, r_knee: 0.6996, r_ankle_pitch: 0.0868,
    r_ankle_roll: 0.0696}
- beat: 16
  pose: {head_pan: -0.0272, head_tilt: 0.0121, l_shoulder_pitch: 1.0966, l_shoulder_roll: 0.1625, l_elbow: 1.0127, r_shoulder_pitch: 0.8821, r_shoulder_roll: -0.3167, r_elbow: 2.2791, l_hip_yaw: 0.2592,
    l_hip_roll: 0.0989, l_hip_pitch: 0.0174, l_knee: 0.6695, l_ankle_pitch: 0.6377, l_ankle_roll: -0.0788, r_hip_yaw: 0.2614, r_hip_roll: -0.0514, r_hip_pitch: 0.6014, r_knee: 0.701, r_ankle_pitch: 0.0853,
    r_ankle_roll: 0.0715}
