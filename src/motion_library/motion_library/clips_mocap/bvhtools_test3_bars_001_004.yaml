# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_001_004
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 1-4, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.001, head_tilt: -0.1608, l_shoulder_pitch: -0.0222, l_shoulder_roll: 0.17, l_elbow: 0.2866, r_shoulder_pitch: -0.0284, r_shoulder_roll: -0.1196, r_elbow: 0.322, l_hip_yaw: 0.0301,
    l_hip_roll: 0.0355, l_hip_pitch: 0.2239, l_knee: 0.7418, l_ankle_pitch: 0.4896, l_ankle_roll: 0.0122, r_hip_yaw: 0.028, r_hip_roll: 0.1087, r_hip_pitch: 0.3025, r_knee: 0.6797, r_ankle_pitch: 0.3488,
    r_ankle_roll: -0.061}
- beat: 0.125
  pose: {head_pan: -0.001, head_tilt: -0.1611, l_shoulder_pitch: -0.0244, l_shoulder_roll: 0.169, l_elbow: 0.283, r_shoulder_pitch: -0.0283, r_shoulder_roll: -0.1197, r_elbow: 0.3214, l_hip_yaw: 0.0292,
    l_hip_roll: 0.0353, l_hip_pitch: 0.2237, l_knee: 0.7419, l_ankle_pitch: 0.4897, l_ankle_roll: 0.0123, r_hip_yaw: 0.0271, r_hip_roll: 0.1085, r_hip_pitch: 0.302, r_knee: 0.6798, r_ankle_pitch: 0.3493,
    r_ankle_roll: -0.0609}
- beat: 0.25
  pose: {head_pan: -0.0011, head_tilt: -0.1617, l_shoulder_pitch: -0.0293, l_shoulder_roll: 0.1681, l_elbow: 0.2782, r_shoulder_pitch: -0.0282, r_shoulder_roll: -0.1201, r_elbow: 0.3208, l_hip_yaw: 0.0272,
    l_hip_roll: 0.035, l_hip_pitch: 0.2234, l_knee: 0.742, l_ankle_pitch: 0.4898, l_ankle_roll: 0.0125, r_hip_yaw: 0.025, r_hip_roll: 0.1083, r_hip_pitch: 0.301, r_knee: 0.6801, r_ankle_pitch: 0.3501, r_ankle_roll: -0.0608}
- beat: 0.375
  pose: {head_pan: -0.0013, head_tilt: -0.163, l_shoulder_pitch: -0.04, l_shoulder_roll: 0.1693, l_elbow: 0.2755, r_shoulder_pitch: -0.0275, r_shoulder_roll: -0.1217, r_elbow: 0.3185, l_hip_yaw: 0.0217,
    l_hip_roll: 0.0343, l_hip_pitch: 0.2231, l_knee: 0.742, l_ankle_pitch: 0.4895, l_ankle_roll: 0.0127, r_hip_yaw: 0.0196, r_hip_roll: 0.1077, r_hip_pitch: 0.299, r_knee: 0.6804, r_ankle_pitch: 0.3519,
    r_ankle_roll: -0.0606}
- beat: 0.5
  pose: {head_pan: -0.0015, head_tilt: -0.1652, l_shoulder_pitch: -0.0586, l_shoulder_roll: 0.1761, l_elbow: 0.2875, r_shoulder_pitch: -0.0231, r_shoulder_roll: -0.1238, r_elbow: 0.3104, l_hip_yaw: 0.0122,
    l_hip_roll: 0.0318, l_hip_pitch: 0.2244, l_knee: 0.741, l_ankle_pitch: 0.4875, l_ankle_roll: 0.0136, r_hip_yaw: 0.01, r_hip_roll: 0.1052, r_hip_pitch: 0.2977, r_knee: 0.6813, r_ankle_pitch: 0.3544,
    r_ankle_roll: -0.0599}
- beat: 0.625
  pose: {head_pan: -0.0005, head_tilt: -0.1652, l_shoulder_pitch: -0.0784, l_shoulder_roll: 0.1866, l_elbow: 0.3079, r_shoulder_pitch: -0.0194, r_shoulder_roll: -0.1217, r_elbow: 0.3013, l_hip_yaw: 0.0029,
    l_hip_roll: 0.0271, l_hip_pitch: 0.226, l_knee: 0.7379, l_ankle_pitch: 0.484, l_ankle_roll: 0.0149, r_hip_yaw: 0.0009, r_hip_roll: 0.1006, r_hip_pitch: 0.2984, r_knee: 0.6834, r_ankle_pitch: 0.357,
    r_ankle_roll: -0.0586}
- beat: 0.75
  pose: {head_pan: 0.0004, head_tilt: -0.163, l_shoulder_pitch: -0.0878, l_shoulder_roll: 0.1968, l_elbow: 0.3206, r_shoulder_pitch: -0.0182, r_shoulder_roll: -0.1204, r_elbow: 0.2949, l_hip_yaw: -0.0056,
    l_hip_roll: 0.022, l_hip_pitch: 0.2273, l_knee: 0.7345, l_ankle_pitch: 0.4804, l_ankle_roll: 0.0164, r_hip_yaw: -0.0075, r_hip_roll: 0.0956, r_hip_pitch: 0.2994, r_knee: 0.6857, r_ankle_pitch: 0.3594,
    r_ankle_roll: -0.0572}
- beat: 0.875
  pose: {head_pan: 0.0003, head_tilt: -0.1613, l_shoulder_pitch: -0.0902, l_shoulder_roll: 0.2036, l_elbow: 0.326, r_shoulder_pitch: -0.0178, r_shoulder_roll: -0.1219, r_elbow: 0.2906, l_hip_yaw: -0.0124,
    l_hip_roll: 0.0185, l_hip_pitch: 0.2283, l_knee: 0.7324, l_ankle_pitch: 0.4779, l_ankle_roll: 0.0175, r_hip_yaw: -0.0143, r_hip_roll: 0.0921, r_hip_pitch: 0.2997, r_knee: 0.6874, r_ankle_pitch: 0.3613,
    r_ankle_roll: -0.0561}
- beat: 1
  pose: {head_pan: -0.0001, head_tilt: -0.1603, l_shoulder_pitch: -0.0908, l_shoulder_roll: 0.2076, l_elbow: 0.3282, r_shoulder_pitch: -0.0176, r_shoulder_roll: -0.1238, r_elbow: 0.2881, l_hip_yaw: -0.0168,
    l_hip_roll: 0.0163, l_hip_pitch: 0.2287, l_knee: 0.7311, l_ankle_pitch: 0.4764, l_ankle_roll: 0.0182, r_hip_yaw: -0.0188, r_hip_roll: 0.0899, r_hip_pitch: 0.2997, r_knee: 0.6884, r_ankle_pitch: 0.3626,
    r_ankle_roll: -0.0555}
- beat: 1.125
  pose: {head_pan: -0.001, head_tilt: -0.1596, l_shoulder_pitch: -0.0912, l_shoulder_roll: 0.2108, l_elbow: 0.3288, r_shoulder_pitch: -0.0177, r_shoulder_roll: -0.1261, r_elbow: 0.2861, l_hip_yaw: -0.0213,
    l_hip_roll: 0.0141, l_hip_pitch: 0.2289, l_knee: 0.73, l_ankle_pitch: 0.475, l_ankle_roll: 0.0189, r_hip_yaw: -0.0232, r_hip_roll: 0.0878, r_hip_pitch: 0.2994, r_knee: 0.6896, r_ankle_pitch: 0.364,
    r_ankle_roll: -0.0547}
- beat: 1.25
  pose: {head_pan: -0.0027, head_tilt: -0.159, l_shoulder_pitch: -0.0922, l_shoulder_roll: 0.2147, l_elbow: 0.3277, r_shoulder_pitch: -0.0179, r_shoulder_roll: -0.13, r_elbow: 0.2843, l_hip_yaw: -0.028,
    l_hip_roll: 0.0105, l_hip_pitch: 0.2285, l_knee: 0.7281, l_ankle_pitch: 0.4731, l_ankle_roll: 0.0202, r_hip_yaw: -0.0299, r_hip_roll: 0.0842, r_hip_pitch: 0.2984, r_knee: 0.6917, r_ankle_pitch: 0.3666,
    r_ankle_roll: -0.0535}
- beat: 1.375
  pose: {head_pan: -0.0057, head_tilt: -0.159, l_shoulder_pitch: -0.0958, l_shoulder_roll: 0.2149, l_elbow: 0.3226, r_shoulder_pitch: -0.0176, r_shoulder_roll: -0.1343, r_elbow: 0.2867, l_hip_yaw: -0.034,
    l_hip_roll: 0.0052, l_hip_pitch: 0.2254, l_knee: 0.7253, l_ankle_pitch: 0.4716, l_ankle_roll: 0.022, r_hip_yaw: -0.0361, r_hip_roll: 0.0788, r_hip_pitch: 0.2964, r_knee: 0.6956, r_ankle_pitch: 0.3707,
    r_ankle_roll: -0.0516}
- beat: 1.5
  pose: {head_pan: -0.0092, head_tilt: -0.1579, l_shoulder_pitch: -0.1036, l_shoulder_roll: 0.2053, l_elbow: 0.3213, r_shoulder_pitch: -0.0136, r_shoulder_roll: -0.1341, r_elbow: 0.2963, l_hip_yaw: -0.0307,
    l_hip_roll: -0.0011, l_hip_pitch: 0.2181, l_knee: 0.7214, l_ankle_pitch: 0.4717, l_ankle_roll: 0.0243, r_hip_yaw: -0.0331, r_hip_roll: 0.0727, r_hip_pitch: 0.2951, r_knee: 0.7014, r_ankle_pitch: 0.3746,
    r_ankle_roll: -0.0495}
- beat: 1.625
  pose: {head_pan: -0.0124, head_tilt: -0.1525, l_shoulder_pitch: -0.1095, l_shoulder_roll: 0.1908, l_elbow: 0.3265, r_shoulder_pitch: -0.0083, r_shoulder_roll: -0.1318, r_elbow: 0.3103, l_hip_yaw: -0.0233,
    l_hip_roll: -0.0079, l_hip_pitch: 0.2117, l_knee: 0.7165, l_ankle_pitch: 0.4712, l_ankle_roll: 0.0267, r_hip_yaw: -0.0258, r_hip_roll: 0.066, r_hip_pitch: 0.2966, r_knee: 0.7075, r_ankle_pitch: 0.3772,
    r_ankle_roll: -0.0473}
- beat: 1.75
  pose: {head_pan: -0.0138, head_tilt: -0.1477, l_shoulder_pitch: -0.1069, l_shoulder_roll: 0.175, l_elbow: 0.3262, r_shoulder_pitch: -0.0063, r_shoulder_roll: -0.1325, r_elbow: 0.3294, l_hip_yaw: -0.0174,
    l_hip_roll: -0.0146, l_hip_pitch: 0.2069, l_knee: 0.7119, l_ankle_pitch: 0.4701, l_ankle_roll: 0.0292, r_hip_yaw: -0.02, r_hip_roll: 0.0594, r_hip_pitch: 0.2988, r_knee: 0.713, r_ankle_pitch: 0.3793,
    r_ankle_roll: -0.0449}
- beat: 1.875
  pose: {head_pan: -0.014, head_tilt: -0.1461, l_shoulder_pitch: -0.1016, l_shoulder_roll: 0.1632, l_elbow: 0.3208, r_shoulder_pitch: -0.0076, r_shoulder_roll: -0.1344, r_elbow: 0.3451, l_hip_yaw: -0.014,
    l_hip_roll: -0.0196, l_hip_pitch: 0.2029, l_knee: 0.7086, l_ankle_pitch: 0.4694, l_ankle_roll: 0.0311, r_hip_yaw: -0.0167, r_hip_roll: 0.0545, r_hip_pitch: 0.2996, r_knee: 0.7173, r_ankle_pitch: 0.3813,
    r_ankle_roll: -0.0431}
- beat: 2
  pose: {head_pan: -0.0139, head_tilt: -0.1458, l_shoulder_pitch: -0.0976, l_shoulder_roll: 0.156, l_elbow: 0.3155, r_shoulder_pitch: -0.0094, r_shoulder_roll: -0.1358, r_elbow: 0.3551, l_hip_yaw: -0.0121,
    l_hip_roll: -0.0227, l_hip_pitch: 0.2001, l_knee: 0.7067, l_ankle_pitch: 0.4691, l_ankle_roll: 0.0322, r_hip_yaw: -0.0149, r_hip_roll: 0.0514, r_hip_pitch: 0.2998, r_knee: 0.7201, r_ankle_pitch: 0.3828,
    r_ankle_roll: -0.042}
- beat: 2.125
  pose: {head_pan: -0.0136, head_tilt: -0.1464, l_shoulder_pitch: -0.0937, l_shoulder_roll: 0.1502, l_elbow: 0.3085, r_shoulder_pitch: -0.012, r_shoulder_roll: -0.1372, r_elbow: 0.3639, l_hip_yaw: -0.0105,
    l_hip_roll: -0.0257, l_hip_pitch: 0.1968, l_knee: 0.705, l_ankle_pitch: 0.4691, l_ankle_roll: 0.0333, r_hip_yaw: -0.0134, r_hip_roll: 0.0484, r_hip_pitch: 0.2993, r_knee: 0.723, r_ankle_pitch: 0.3846,
    r_ankle_roll: -0.0409}
- beat: 2.25
  pose: {head_pan: -0.0131, head_tilt: -0.1481, l_shoulder_pitch: -0.0882, l_shoulder_roll: 0.1429, l_elbow: 0.2967, r_shoulder_pitch: -0.0159, r_shoulder_roll: -0.1389, r_elbow: 0.3751, l_hip_yaw: -0.0077,
    l_hip_roll: -0.0306, l_hip_pitch: 0.1906, l_knee: 0.7023, l_ankle_pitch: 0.4695, l_ankle_roll: 0.0351, r_hip_yaw: -0.0108, r_hip_roll: 0.0436, r_hip_pitch: 0.2978, r_knee: 0.728, r_ankle_pitch: 0.3881,
    r_ankle_roll: -0.0392}
- beat: 2.375
  pose: {head_pan: -0.0118, head_tilt: -0.1514, l_shoulder_pitch: -0.0847, l_shoulder_roll: 0.1395, l_elbow: 0.2851, r_shoulder_pitch: -0.0181, r_shoulder_roll: -0.1389, r_elbow: 0.3781, l_hip_yaw: -0.0019,
    l_hip_roll: -0.0372, l_hip_pitch: 0.1799, l_knee: 0.6985, l_ankle_pitch: 0.4711, l_ankle_roll: 0.0372, r_hip_yaw: -0.0054, r_hip_roll: 0.0371, r_hip_pitch: 0.2948, r_knee: 0.7359, r_ankle_pitch: 0.3936,
    r_ankle_roll: -0.0371}
- beat: 2.5
  pose: {head_pan: -0.0086, head_tilt: -0.1541, l_shoulder_pitch: -0.0861, l_shoulder_roll: 0.1426, l_elbow: 0.2928, r_shoulder_pitch: -0.0168, r_shoulder_roll: -0.1412, r_elbow: 0.3694, l_hip_yaw: 0.0099,
    l_hip_roll: -0.0447, l_hip_pitch: 0.1669, l_knee: 0.6934, l_ankle_pitch: 0.4731, l_ankle_roll: 0.0395, r_hip_yaw: 0.0059, r_hip_roll: 0.0295, r_hip_pitch: 0.2931, r_knee: 0.7458, r_ankle_pitch: 0.3993,
    r_ankle_roll: -0.0349}
- beat: 2.625
  pose: {head_pan: -0.0049, head_tilt: -0.1551, l_shoulder_pitch: -0.0818, l_shoulder_roll: 0.1445, l_elbow: 0.3075, r_shoulder_pitch: -0.0258, r_shoulder_roll: -0.1576, r_elbow: 0.3834, l_hip_yaw: 0.0231,
    l_hip_roll: -0.0518, l_hip_pitch: 0.1573, l_knee: 0.6882, l_ankle_pitch: 0.4741, l_ankle_roll: 0.0419, r_hip_yaw: 0.0189, r_hip_roll: 0.0224, r_hip_pitch: 0.2947, r_knee: 0.7542, r_ankle_pitch: 0.4027,
    r_ankle_roll: -0.0324}
- beat: 2.75
  pose: {head_pan: -0.0033, head_tilt: -0.1549, l_shoulder_pitch: -0.0743, l_shoulder_roll: 0.1433, l_elbow: 0.316, r_shoulder_pitch: -0.037, r_shoulder_roll: -0.1765, r_elbow: 0.4051, l_hip_yaw: 0.0329,
    l_hip_roll: -0.0553, l_hip_pitch: 0.1524, l_knee: 0.6853, l_ankle_pitch: 0.4748, l_ankle_roll: 0.0434, r_hip_yaw: 0.0286, r_hip_roll: 0.0188, r_hip_pitch: 0.2969, r_knee: 0.7585, r_ankle_pitch: 0.4036,
    r_ankle_roll: -0.0308}
- beat: 2.875
  pose: {head_pan: -0.003, head_tilt: -0.1546, l_shoulder_pitch: -0.0697, l_shoulder_roll: 0.1413, l_elbow: 0.3211, r_shoulder_pitch: -0.0428, r_shoulder_roll: -0.1879, r_elbow: 0.4149, l_hip_yaw: 0.0387,
    l_hip_roll: -0.0566, l_hip_pitch: 0.15, l_knee: 0.6842, l_ankle_pitch: 0.4754, l_ankle_roll: 0.044, r_hip_yaw: 0.0343, r_hip_roll: 0.0174, r_hip_pitch: 0.2979, r_knee: 0.7604, r_ankle_pitch: 0.4038,
    r_ankle_roll: -0.0301}
- beat: 3
  pose: {head_pan: -0.0029, head_tilt: -0.1545, l_shoulder_pitch: -0.0673, l_shoulder_roll: 0.1398, l_elbow: 0.3244, r_shoulder_pitch: -0.0455, r_shoulder_roll: -0.194, r_elbow: 0.4181, l_hip_yaw: 0.0419,
    l_hip_roll: -0.0572, l_hip_pitch: 0.1486, l_knee: 0.6836, l_ankle_pitch: 0.4758, l_ankle_roll: 0.0443, r_hip_yaw: 0.0375, r_hip_roll: 0.0168, r_hip_pitch: 0.2985, r_knee: 0.7613, r_ankle_pitch: 0.4038,
    r_ankle_roll: -0.0298}
- beat: 3.125
  pose: {head_pan: -0.0027, head_tilt: -0.1544, l_shoulder_pitch: -0.0653, l_shoulder_roll: 0.1381, l_elbow: 0.3287, r_shoulder_pitch: -0.0472, r_shoulder_roll: -0.1991, r_elbow: 0.4173, l_hip_yaw: 0.0448,
    l_hip_roll: -0.0577, l_hip_pitch: 0.1475, l_knee: 0.6831, l_ankle_pitch: 0.4761, l_ankle_roll: 0.0446, r_hip_yaw: 0.0404, r_hip_roll: 0.0163, r_hip_pitch: 0.299, r_knee: 0.7622, r_ankle_pitch: 0.4038,
    r_ankle_roll: -0.0295}
- beat: 3.25
  pose: {head_pan: -0.0024, head_tilt: -0.154, l_shoulder_pitch: -0.0623, l_shoulder_roll: 0.135, l_elbow: 0.3369, r_shoulder_pitch: -0.0493, r_shoulder_roll: -0.2065, r_elbow: 0.4122, l_hip_yaw: 0.0492,
    l_hip_roll: -0.0586, l_hip_pitch: 0.1458, l_knee: 0.6821, l_ankle_pitch: 0.4765, l_ankle_roll: 0.0451, r_hip_yaw: 0.0448, r_hip_roll: 0.0153, r_hip_pitch: 0.3, r_knee: 0.7635, r_ankle_pitch: 0.4038,
    r_ankle_roll: -0.0289}
- beat: 3.375
  pose: {head_pan: -0.0019, head_tilt: -0.1524, l_shoulder_pitch: -0.0566, l_shoulder_roll: 0.1298, l_elbow: 0.3519, r_shoulder_pitch: -0.0506, r_shoulder_roll: -0.2148, r_elbow: 0.3966, l_hip_yaw: 0.0546,
    l_hip_roll: -0.0604, l_hip_pitch: 0.1446, l_knee: 0.6805, l_ankle_pitch: 0.4764, l_ankle_roll: 0.0459, r_hip_yaw: 0.0502, r_hip_roll: 0.0134, r_hip_pitch: 0.3023, r_knee: 0.7652, r_ankle_pitch: 0.4035,
    r_ankle_roll: -0.028}
- beat: 3.5
  pose: {head_pan: -0.0022, head_tilt: -0.1498, l_shoulder_pitch: -0.0446, l_shoulder_roll: 0.1245, l_elbow: 0.3692, r_shoulder_pitch: -0.0491, r_shoulder_roll: -0.2219, r_elbow: 0.3721, l_hip_yaw: 0.0562,
    l_hip_roll: -0.0619, l_hip_pitch: 0.1457, l_knee: 0.6795, l_ankle_pitch: 0.4753, l_ankle_roll: 0.0467, r_hip_yaw: 0.0519, r_hip_roll: 0.0118, r_hip_pitch: 0.3048, r_knee: 0.7658, r_ankle_pitch: 0.4026,
    r_ankle_roll: -0.0272}
- beat: 3.625
  pose: {head_pan: -0.0028, head_tilt: -0.1493, l_shoulder_pitch: -0.0326, l_shoulder_roll: 0.1217, l_elbow: 0.378, r_shoulder_pitch: -0.0504, r_shoulder_roll: -0.2287, r_elbow: 0.3477, l_hip_yaw: 0.0528,
    l_hip_roll: -0.0637, l_hip_pitch: 0.1465, l_knee: 0.679, l_ankle_pitch: 0.4742, l_ankle_roll: 0.0475, r_hip_yaw: 0.0485, r_hip_roll: 0.0101, r_hip_pitch: 0.3048, r_knee: 0.7663, r_ankle_pitch: 0.4033,
    r_ankle_roll: -0.0264}
- beat: 3.75
  pose: {head_pan: -0.0027, head_tilt: -0.1496, l_shoulder_pitch: -0.0273, l_shoulder_roll: 0.1223, l_elbow: 0.3771, r_shoulder_pitch: -0.0559, r_shoulder_roll: -0.2335, r_elbow: 0.3326, l_hip_yaw: 0.0493,
    l_hip_roll: -0.0664, l_hip_pitch: 0.1458, l_knee: 0.6779, l_ankle_pitch: 0.4733, l_ankle_roll: 0.0485, r_hip_yaw: 0.0449, r_hip_roll: 0.0075, r_hip_pitch: 0.3041, r_knee: 0.768, r_ankle_pitch: 0.4052,
    r_ankle_roll: -0.0254}
- beat: 3.875
  pose: {head_pan: -0.0027, head_tilt: -0.1499, l_shoulder_pitch: -0.0256, l_shoulder_roll: 0.1239, l_elbow: 0.3745, r_shoulder_pitch: -0.0608, r_shoulder_roll: -0.2357, r_elbow: 0.3264, l_hip_yaw: 0.0471,
    l_hip_roll: -0.0683, l_hip_pitch: 0.1449, l_knee: 0.6771, l_ankle_pitch: 0.4729, l_ankle_roll: 0.0492, r_hip_yaw: 0.0427, r_hip_roll: 0.0056, r_hip_pitch: 0.3035, r_knee: 0.7694, r_ankle_pitch: 0.4067,
    r_ankle_roll: -0.0248}
- beat: 4
  pose: {head_pan: -0.0028, head_tilt: -0.1502, l_shoulder_pitch: -0.025, l_shoulder_roll: 0.1251, l_elbow: 0.3727, r_shoulder_pitch: -0.0641, r_shoulder_roll: -0.2366, r_elbow: 0.3241, l_hip_yaw: 0.0459,
    l_hip_roll: -0.0693, l_hip_pitch: 0.1443, l_knee: 0.6766, l_ankle_pitch: 0.4727, l_ankle_roll: 0.0495, r_hip_yaw: 0.0415, r_hip_roll: 0.0045, r_hip_pitch: 0.3031, r_knee: 0.7703, r_ankle_pitch: 0.4076,
    r_ankle_roll: -0.0245}
- beat: 4.125
  pose: {head_pan: -0.003, head_tilt: -0.1506, l_shoulder_pitch: -0.0248, l_shoulder_roll: 0.1263, l_elbow: 0.3709, r_shoulder_pitch: -0.0677, r_shoulder_roll: -0.237, r_elbow: 0.3233, l_hip_yaw: 0.0448,
    l_hip_roll: -0.0703, l_hip_pitch: 0.1436, l_knee: 0.6763, l_ankle_pitch: 0.4726, l_ankle_roll: 0.0498, r_hip_yaw: 0.0404, r_hip_roll: 0.0036, r_hip_pitch: 0.3026, r_knee: 0.7711, r_ankle_pitch: 0.4086,
    r_ankle_roll: -0.0242}
- beat: 4.25
  pose: {head_pan: -0.0033, head_tilt: -0.1515, l_shoulder_pitch: -0.0246, l_shoulder_roll: 0.128, l_elbow: 0.367, r_shoulder_pitch: -0.0738, r_shoulder_roll: -0.2366, r_elbow: 0.3229, l_hip_yaw: 0.0431,
    l_hip_roll: -0.0717, l_hip_pitch: 0.1423, l_knee: 0.6757, l_ankle_pitch: 0.4725, l_ankle_roll: 0.0502, r_hip_yaw: 0.0387, r_hip_roll: 0.0022, r_hip_pitch: 0.3016, r_knee: 0.7725, r_ankle_pitch: 0.4102,
    r_ankle_roll: -0.0238}
- beat: 4.375
  pose: {head_pan: -0.0038, head_tilt: -0.1532, l_shoulder_pitch: -0.0237, l_shoulder_roll: 0.1298, l_elbow: 0.3572, r_shoulder_pitch: -0.0813, r_shoulder_roll: -0.2332, r_elbow: 0.3216, l_hip_yaw: 0.041,
    l_hip_roll: -0.0733, l_hip_pitch: 0.1404, l_knee: 0.6751, l_ankle_pitch: 0.4726, l_ankle_roll: 0.0507, r_hip_yaw: 0.0364, r_hip_roll: 0.0006, r_hip_pitch: 0.2999, r_knee: 0.7742, r_ankle_pitch: 0.4124,
    r_ankle_roll: -0.0234}
- beat: 4.5
  pose: {head_pan: -0.0039, head_tilt: -0.1545, l_shoulder_pitch: -0.022, l_shoulder_roll: 0.1315, l_elbow: 0.3359, r_shoulder_pitch: -0.0826, r_shoulder_roll: -0.2257, r_elbow: 0.3175, l_hip_yaw: 0.0393,
    l_hip_roll: -0.0745, l_hip_pitch: 0.1394, l_knee: 0.6745, l_ankle_pitch: 0.4725, l_ankle_roll: 0.0508, r_hip_yaw: 0.0347, r_hip_roll: -0.0005, r_hip_pitch: 0.2991, r_knee: 0.7754, r_ankle_pitch: 0.4138,
    r_ankle_roll: -0.0232}
- beat: 4.625
  pose: {head_pan: -0.0037, head_tilt: -0.1542, l_shoulder_pitch: -0.0229, l_shoulder_roll: 0.1322, l_elbow: 0.3118, r_shoulder_pitch: -0.0799, r_shoulder_roll: -0.2184, r_elbow: 0.3272, l_hip_yaw: 0.0385,
    l_hip_roll: -0.075, l_hip_pitch: 0.14, l_knee: 0.6741, l_ankle_pitch: 0.4719, l_ankle_roll: 0.0508, r_hip_yaw: 0.0339, r_hip_roll: -0.0011, r_hip_pitch: 0.2998, r_knee: 0.7756, r_ankle_pitch: 0.4139,
    r_ankle_roll: -0.0233}
- beat: 4.75
  pose: {head_pan: -0.0034, head_tilt: -0.1529, l_shoulder_pitch: -0.0255, l_shoulder_roll: 0.132, l_elbow: 0.2943, r_shoulder_pitch: -0.0776, r_shoulder_roll: -0.2137, r_elbow: 0.3439, l_hip_yaw: 0.0377,
    l_hip_roll: -0.0759, l_hip_pitch: 0.1408, l_knee: 0.6734, l_ankle_pitch: 0.4711, l_ankle_roll: 0.051, r_hip_yaw: 0.0332, r_hip_roll: -0.002, r_hip_pitch: 0.3008, r_knee: 0.7759, r_ankle_pitch: 0.4138,
    r_ankle_roll: -0.0231}
- beat: 4.875
  pose: {head_pan: -0.0032, head_tilt: -0.1517, l_shoulder_pitch: -0.0273, l_shoulder_roll: 0.1317, l_elbow: 0.2849, r_shoulder_pitch: -0.0756, r_shoulder_roll: -0.2116, r_elbow: 0.3531, l_hip_yaw: 0.0369,
    l_hip_roll: -0.0769, l_hip_pitch: 0.1414, l_knee: 0.6728, l_ankle_pitch: 0.4704, l_ankle_roll: 0.0513, r_hip_yaw: 0.0324, r_hip_roll: -0.0029, r_hip_pitch: 0.3017, r_knee: 0.7763, r_ankle_pitch: 0.4139,
    r_ankle_roll: -0.0228}
- beat: 5
  pose: {head_pan: -0.0029, head_tilt: -0.1508, l_shoulder_pitch: -0.0283, l_shoulder_roll: 0.1315, l_elbow: 0.28, r_shoulder_pitch: -0.0742, r_shoulder_roll: -0.2106, r_elbow: 0.3573, l_hip_yaw: 0.0362,
    l_hip_roll: -0.0776, l_hip_pitch: 0.1419, l_knee: 0.6723, l_ankle_pitch: 0.4699, l_ankle_roll: 0.0515, r_hip_yaw: 0.0317, r_hip_roll: -0.0036, r_hip_pitch: 0.3022, r_knee: 0.7766, r_ankle_pitch: 0.414,
    r_ankle_roll: -0.0226}
- beat: 5.125
  pose: {head_pan: -0.0026, head_tilt: -0.1498, l_shoulder_pitch: -0.0288, l_shoulder_roll: 0.1314, l_elbow: 0.276, r_shoulder_pitch: -0.0725, r_shoulder_roll: -0.2101, r_elbow: 0.3592, l_hip_yaw: 0.0352,
    l_hip_roll: -0.0784, l_hip_pitch: 0.1425, l_knee: 0.6719, l_ankle_pitch: 0.4693, l_ankle_roll: 0.0517, r_hip_yaw: 0.0308, r_hip_roll: -0.0044, r_hip_pitch: 0.3028, r_knee: 0.7769, r_ankle_pitch: 0.4142,
    r_ankle_roll: -0.0223}
- beat: 5.25
  pose: {head_pan: -0.0021, head_tilt: -0.148, l_shoulder_pitch: -0.0291, l_shoulder_roll: 0.131, l_elbow: 0.2703, r_shoulder_pitch: -0.0694, r_shoulder_roll: -0.2099, r_elbow: 0.36, l_hip_yaw: 0.0332,
    l_hip_roll: -0.0797, l_hip_pitch: 0.1436, l_knee: 0.6712, l_ankle_pitch: 0.4681, l_ankle_roll: 0.0522, r_hip_yaw: 0.0288, r_hip_roll: -0.0058, r_hip_pitch: 0.3037, r_knee: 0.7773, r_ankle_pitch: 0.4144,
    r_ankle_roll: -0.0219}
- beat: 5.375
  pose: {head_pan: -0.0008, head_tilt: -0.1447, l_shoulder_pitch: -0.0281, l_shoulder_roll: 0.1306, l_elbow: 0.2642, r_shoulder_pitch: -0.0643, r_shoulder_roll: -0.2114, r_elbow: 0.3563, l_hip_yaw: 0.0287,
    l_hip_roll: -0.0819, l_hip_pitch: 0.1458, l_knee: 0.6702, l_ankle_pitch: 0.4662, l_ankle_roll: 0.053, r_hip_yaw: 0.0243, r_hip_roll: -0.008, r_hip_pitch: 0.3049, r_knee: 0.7777, r_ankle_pitch: 0.4147,
    r_ankle_roll: -0.0211}
- beat: 5.5
  pose: {head_pan: 0.0011, head_tilt: -0.1404, l_shoulder_pitch: -0.0244, l_shoulder_roll: 0.1312, l_elbow: 0.2639, r_shoulder_pitch: -0.0623, r_shoulder_roll: -0.2152, r_elbow: 0.3521, l_hip_yaw: 0.0198,
    l_hip_roll: -0.0842, l_hip_pitch: 0.1498, l_knee: 0.6695, l_ankle_pitch: 0.4633, l_ankle_roll: 0.0539, r_hip_yaw: 0.0156, r_hip_roll: -0.0102, r_hip_pitch: 0.3058, r_knee: 0.7773, r_ankle_pitch: 0.4152,
    r_ankle_roll: -0.0202}
- beat: 5.625
  pose: {head_pan: 0.0024, head_tilt: -0.1367, l_shoulder_pitch: -0.0193, l_shoulder_roll: 0.1326, l_elbow: 0.2677, r_shoulder_pitch: -0.0701, r_shoulder_roll: -0.219, r_elbow: 0.3603, l_hip_yaw: 0.0086,
    l_hip_roll: -0.086, l_hip_pitch: 0.1543, l_knee: 0.6694, l_ankle_pitch: 0.4604, l_ankle_roll: 0.0546, r_hip_yaw: 0.0045, r_hip_roll: -0.0121, r_hip_pitch: 0.3059, r_knee: 0.7762, r_ankle_pitch: 0.4158,
    r_ankle_roll: -0.0195}
- beat: 5.75
  pose: {head_pan: 0.0032, head_tilt: -0.134, l_shoulder_pitch: -0.0173, l_shoulder_roll: 0.1333, l_elbow: 0.269, r_shoulder_pitch: -0.0783, r_shoulder_roll: -0.2201, r_elbow: 0.3713, l_hip_yaw: 0.0012,
    l_hip_roll: -0.0873, l_hip_pitch: 0.1565, l_knee: 0.6693, l_ankle_pitch: 0.4587, l_ankle_roll: 0.0551, r_hip_yaw: -0.0028, r_hip_roll: -0.0133, r_hip_pitch: 0.3053, r_knee: 0.7759, r_ankle_pitch: 0.4167,
    r_ankle_roll: -0.019}
- beat: 5.875
  pose: {head_pan: 0.0038, head_tilt: -0.1326, l_shoulder_pitch: -0.0179, l_shoulder_roll: 0.1337, l_elbow: 0.2703, r_shoulder_pitch: -0.0814, r_shoulder_roll: -0.2191, r_elbow: 0.3759, l_hip_yaw: -0.0023,
    l_hip_roll: -0.0879, l_hip_pitch: 0.1573, l_knee: 0.6692, l_ankle_pitch: 0.458, l_ankle_roll: 0.0553, r_hip_yaw: -0.0063, r_hip_roll: -0.014, r_hip_pitch: 0.3049, r_knee: 0.7759, r_ankle_pitch: 0.4173,
    r_ankle_roll: -0.0188}
- beat: 6
  pose: {head_pan: 0.0043, head_tilt: -0.1319, l_shoulder_pitch: -0.0188, l_shoulder_roll: 0.134, l_elbow: 0.2716, r_shoulder_pitch: -0.0824, r_shoulder_roll: -0.218, r_elbow: 0.3774, l_hip_yaw: -0.004,
    l_hip_roll: -0.0883, l_hip_pitch: 0.1576, l_knee: 0.6691, l_ankle_pitch: 0.4577, l_ankle_roll: 0.0554, r_hip_yaw: -0.008, r_hip_roll: -0.0144, r_hip_pitch: 0.3047, r_knee: 0.7759, r_ankle_pitch: 0.4177,
    r_ankle_roll: -0.0187}
- beat: 6.125
  pose: {head_pan: 0.0047, head_tilt: -0.1313, l_shoulder_pitch: -0.0201, l_shoulder_roll: 0.1344, l_elbow: 0.2737, r_shoulder_pitch: -0.0826, r_shoulder_roll: -0.2161, r_elbow: 0.3774, l_hip_yaw: -0.0057,
    l_hip_roll: -0.0885, l_hip_pitch: 0.158, l_knee: 0.6691, l_ankle_pitch: 0.4574, l_ankle_roll: 0.0554, r_hip_yaw: -0.0096, r_hip_roll: -0.0146, r_hip_pitch: 0.3044, r_knee: 0.7759, r_ankle_pitch: 0.4179,
    r_ankle_roll: -0.0186}
- beat: 6.25
  pose: {head_pan: 0.0055, head_tilt: -0.1305, l_shoulder_pitch: -0.0221, l_shoulder_roll: 0.1354, l_elbow: 0.2774, r_shoulder_pitch: -0.0825, r_shoulder_roll: -0.2123, r_elbow: 0.3761, l_hip_yaw: -0.0085,
    l_hip_roll: -0.0887, l_hip_pitch: 0.1586, l_knee: 0.6692, l_ankle_pitch: 0.4569, l_ankle_roll: 0.0554, r_hip_yaw: -0.0124, r_hip_roll: -0.0149, r_hip_pitch: 0.3039, r_knee: 0.7757, r_ankle_pitch: 0.4184,
    r_ankle_roll: -0.0186}
- beat: 6.375
  pose: {head_pan: 0.0069, head_tilt: -0.1299, l_shoulder_pitch: -0.0246, l_shoulder_roll: 0.1374, l_elbow: 0.2823, r_shoulder_pitch: -0.082, r_shoulder_roll: -0.2047, r_elbow: 0.3719, l_hip_yaw: -0.0134,
    l_hip_roll: -0.0886, l_hip_pitch: 0.1599, l_knee: 0.6697, l_ankle_pitch: 0.4563, l_ankle_roll: 0.0552, r_hip_yaw: -0.0174, r_hip_roll: -0.0148, r_hip_pitch: 0.3029, r_knee: 0.775, r_ankle_pitch: 0.4189,
    r_ankle_roll: -0.0188}
- beat: 6.5
  pose: {head_pan: 0.0086, head_tilt: -0.1298, l_shoulder_pitch: -0.0265, l_shoulder_roll: 0.1386, l_elbow: 0.2852, r_shoulder_pitch: -0.081, r_shoulder_roll: -0.1944, r_elbow: 0.3696, l_hip_yaw: -0.0193,
    l_hip_roll: -0.0879, l_hip_pitch: 0.1615, l_knee: 0.6706, l_ankle_pitch: 0.4557, l_ankle_roll: 0.0547, r_hip_yaw: -0.0232, r_hip_roll: -0.014, r_hip_pitch: 0.3013, r_knee: 0.7738, r_ankle_pitch: 0.4193,
    r_ankle_roll: -0.0192}
- beat: 6.625
  pose: {head_pan: 0.0099, head_tilt: -0.1291, l_shoulder_pitch: -0.0283, l_shoulder_roll: 0.1374, l_elbow: 0.2867, r_shoulder_pitch: -0.0784, r_shoulder_roll: -0.186, r_elbow: 0.3685, l_hip_yaw: -0.0229,
    l_hip_roll: -0.0873, l_hip_pitch: 0.1626, l_knee: 0.6712, l_ankle_pitch: 0.4553, l_ankle_roll: 0.0544, r_hip_yaw: -0.0268, r_hip_roll: -0.0135, r_hip_pitch: 0.3004, r_knee: 0.7729, r_ankle_pitch: 0.4195,
    r_ankle_roll: -0.0195}
- beat: 6.75
  pose: {head_pan: 0.0107, head_tilt: -0.1286, l_shoulder_pitch: -0.0295, l_shoulder_roll: 0.1362, l_elbow: 0.2875, r_shoulder_pitch: -0.0737, r_shoulder_roll: -0.1814, r_elbow: 0.3598, l_hip_yaw: -0.0251,
    l_hip_roll: -0.0871, l_hip_pitch: 0.1632, l_knee: 0.6715, l_ankle_pitch: 0.4551, l_ankle_roll: 0.0543, r_hip_yaw: -0.029, r_hip_roll: -0.0133, r_hip_pitch: 0.2999, r_knee: 0.7725, r_ankle_pitch: 0.4196,
    r_ankle_roll: -0.0196}
- beat: 6.875
  pose: {head_pan: 0.0112, head_tilt: -0.1286, l_shoulder_pitch: -0.0303, l_shoulder_roll: 0.1358, l_elbow: 0.2886, r_shoulder_pitch: -0.0696, r_shoulder_roll: -0.1794, r_elbow: 0.3516, l_hip_yaw: -0.0263,
    l_hip_roll: -0.087, l_hip_pitch: 0.1635, l_knee: 0.6717, l_ankle_pitch: 0.4549, l_ankle_roll: 0.0542, r_hip_yaw: -0.0302, r_hip_roll: -0.0132, r_hip_pitch: 0.2995, r_knee: 0.7723, r_ankle_pitch: 0.4197,
    r_ankle_roll: -0.0197}
- beat: 7
  pose: {head_pan: 0.0116, head_tilt: -0.1287, l_shoulder_pitch: -0.0308, l_shoulder_roll: 0.1357, l_elbow: 0.2895, r_shoulder_pitch: -0.067, r_shoulder_roll: -0.1784, r_elbow: 0.3465, l_hip_yaw: -0.0269,
    l_hip_roll: -0.087, l_hip_pitch: 0.1637, l_knee: 0.6718, l_ankle_pitch: 0.4548, l_ankle_roll: 0.0542, r_hip_yaw: -0.0308, r_hip_roll: -0.0132, r_hip_pitch: 0.2994, r_knee: 0.7722, r_ankle_pitch: 0.4197,
    r_ankle_roll: -0.0197}
- beat: 7.125
  pose: {head_pan: 0.0118, head_tilt: -0.1289, l_shoulder_pitch: -0.0313, l_shoulder_roll: 0.1359, l_elbow: 0.2908, r_shoulder_pitch: -0.0646, r_shoulder_roll: -0.178, r_elbow: 0.3423, l_hip_yaw: -0.0274,
    l_hip_roll: -0.0869, l_hip_pitch: 0.1639, l_knee: 0.6719, l_ankle_pitch: 0.4548, l_ankle_roll: 0.0542, r_hip_yaw: -0.0314, r_hip_roll: -0.0131, r_hip_pitch: 0.2993, r_knee: 0.7721, r_ankle_pitch: 0.4197,
    r_ankle_roll: -0.0197}
- beat: 7.25
  pose: {head_pan: 0.0122, head_tilt: -0.1293, l_shoulder_pitch: -0.032, l_shoulder_roll: 0.1365, l_elbow: 0.2934, r_shoulder_pitch: -0.0613, r_shoulder_roll: -0.1778, r_elbow: 0.3364, l_hip_yaw: -0.0283,
    l_hip_roll: -0.0866, l_hip_pitch: 0.1643, l_knee: 0.6722, l_ankle_pitch: 0.4546, l_ankle_roll: 0.0541, r_hip_yaw: -0.0322, r_hip_roll: -0.0128, r_hip_pitch: 0.2991, r_knee: 0.7717, r_ankle_pitch: 0.4196,
    r_ankle_roll: -0.0198}
- beat: 7.375
  pose: {head_pan: 0.0123, head_tilt: -0.1292, l_shoulder_pitch: -0.0325, l_shoulder_roll: 0.138, l_elbow: 0.2979, r_shoulder_pitch: -0.0587, r_shoulder_roll: -0.1789, r_elbow: 0.3304, l_hip_yaw: -0.0299,
    l_hip_roll: -0.0858, l_hip_pitch: 0.1656, l_knee: 0.6727, l_ankle_pitch: 0.4544, l_ankle_roll: 0.0538, r_hip_yaw: -0.0338, r_hip_roll: -0.012, r_hip_pitch: 0.2991, r_knee: 0.7707, r_ankle_pitch: 0.419,
    r_ankle_roll: -0.02}
- beat: 7.5
  pose: {head_pan: 0.012, head_tilt: -0.1286, l_shoulder_pitch: -0.0315, l_shoulder_roll: 0.1396, l_elbow: 0.3009, r_shoulder_pitch: -0.0582, r_shoulder_roll: -0.1794, r_elbow: 0.3207, l_hip_yaw: -0.0328,
    l_hip_roll: -0.0846, l_hip_pitch: 0.1683, l_knee: 0.6734, l_ankle_pitch: 0.4536, l_ankle_roll: 0.0534, r_hip_yaw: -0.0366, r_hip_roll: -0.0109, r_hip_pitch: 0.2996, r_knee: 0.7688, r_ankle_pitch: 0.418,
    r_ankle_roll: -0.0204}
- beat: 7.625
  pose: {head_pan: 0.0121, head_tilt: -0.1292, l_shoulder_pitch: -0.0295, l_shoulder_roll: 0.1402, l_elbow: 0.2995, r_shoulder_pitch: -0.0563, r_shoulder_roll: -0.1775, r_elbow: 0.304, l_hip_yaw: -0.0362,
    l_hip_roll: -0.084, l_hip_pitch: 0.1706, l_knee: 0.6737, l_ankle_pitch: 0.4528, l_ankle_roll: 0.0532, r_hip_yaw: -0.0399, r_hip_roll: -0.0103, r_hip_pitch: 0.2999, r_knee: 0.7676, r_ankle_pitch: 0.4175,
    r_ankle_roll: -0.0206}
- beat: 7.75
  pose: {head_pan: 0.0124, head_tilt: -0.1302, l_shoulder_pitch: -0.0282, l_shoulder_roll: 0.1397, l_elbow: 0.2966, r_shoulder_pitch: -0.0558, r_shoulder_roll: -0.1767, r_elbow: 0.2954, l_hip_yaw: -0.0383,
    l_hip_roll: -0.084, l_hip_pitch: 0.1714, l_knee: 0.6738, l_ankle_pitch: 0.4524, l_ankle_roll: 0.0532, r_hip_yaw: -0.042, r_hip_roll: -0.0104, r_hip_pitch: 0.2998, r_knee: 0.7672, r_ankle_pitch: 0.4176,
    r_ankle_roll: -0.0205}
- beat: 7.875
  pose: {head_pan: 0.0126, head_tilt: -0.1308, l_shoulder_pitch: -0.0277, l_shoulder_roll: 0.1393, l_elbow: 0.2949, r_shoulder_pitch: -0.0567, r_shoulder_roll: -0.177, r_elbow: 0.2939, l_hip_yaw: -0.0394,
    l_hip_roll: -0.0842, l_hip_pitch: 0.1717, l_knee: 0.6738, l_ankle_pitch: 0.4522, l_ankle_roll: 0.0533, r_hip_yaw: -0.0431, r_hip_roll: -0.0105, r_hip_pitch: 0.2995, r_knee: 0.7672, r_ankle_pitch: 0.4178,
    r_ankle_roll: -0.0205}
- beat: 8
  pose: {head_pan: 0.0127, head_tilt: -0.1312, l_shoulder_pitch: -0.0273, l_shoulder_roll: 0.1392, l_elbow: 0.294, r_shoulder_pitch: -0.0576, r_shoulder_roll: -0.1774, r_elbow: 0.2941, l_hip_yaw: -0.0401,
    l_hip_roll: -0.0843, l_hip_pitch: 0.1718, l_knee: 0.6739, l_ankle_pitch: 0.4521, l_ankle_roll: 0.0533, r_hip_yaw: -0.0438, r_hip_roll: -0.0106, r_hip_pitch: 0.2994, r_knee: 0.7671, r_ankle_pitch: 0.4179,
    r_ankle_roll: -0.0204}
- beat: 8.125
  pose: {head_pan: 0.0129, head_tilt: -0.1315, l_shoulder_pitch: -0.027, l_shoulder_roll: 0.1391, l_elbow: 0.2934, r_shoulder_pitch: -0.0585, r_shoulder_roll: -0.178, r_elbow: 0.2948, l_hip_yaw: -0.0408,
    l_hip_roll: -0.0843, l_hip_pitch: 0.1719, l_knee: 0.6739, l_ankle_pitch: 0.452, l_ankle_roll: 0.0534, r_hip_yaw: -0.0445, r_hip_roll: -0.0107, r_hip_pitch: 0.2993, r_knee: 0.7671, r_ankle_pitch: 0.4181,
    r_ankle_roll: -0.0203}
- beat: 8.25
  pose: {head_pan: 0.0132, head_tilt: -0.1319, l_shoulder_pitch: -0.0267, l_shoulder_roll: 0.1391, l_elbow: 0.2928, r_shoulder_pitch: -0.0597, r_shoulder_roll: -0.179, r_elbow: 0.296, l_hip_yaw: -0.0419,
    l_hip_roll: -0.0845, l_hip_pitch: 0.1723, l_knee: 0.6739, l_ankle_pitch: 0.4517, l_ankle_roll: 0.0534, r_hip_yaw: -0.0456, r_hip_roll: -0.011, r_hip_pitch: 0.2992, r_knee: 0.767, r_ankle_pitch: 0.4182,
    r_ankle_roll: -0.0202}
- beat: 8.375
  pose: {head_pan: 0.0139, head_tilt: -0.1319, l_shoulder_pitch: -0.0268, l_shoulder_roll: 0.1388, l_elbow: 0.2929, r_shoulder_pitch: -0.0607, r_shoulder_roll: -0.1805, r_elbow: 0.2974, l_hip_yaw: -0.0434,
    l_hip_roll: -0.085, l_hip_pitch: 0.1731, l_knee: 0.6736, l_ankle_pitch: 0.4511, l_ankle_roll: 0.0536, r_hip_yaw: -0.0471, r_hip_roll: -0.0114, r_hip_pitch: 0.2996, r_knee: 0.767, r_ankle_pitch: 0.4182,
    r_ankle_roll: -0.02}
- beat: 8.5
  pose: {head_pan: 0.0151, head_tilt: -0.1313, l_shoulder_pitch: -0.0283, l_shoulder_roll: 0.1369, l_elbow: 0.2933, r_shoulder_pitch: -0.0616, r_shoulder_roll: -0.1817, r_elbow: 0.2989, l_hip_yaw: -0.0447,
    l_hip_roll: -0.0859, l_hip_pitch: 0.1739, l_knee: 0.673, l_ankle_pitch: 0.4504, l_ankle_roll: 0.054, r_hip_yaw: -0.0483, r_hip_roll: -0.0124, r_hip_pitch: 0.3003, r_knee: 0.7672, r_ankle_pitch: 0.4184,
    r_ankle_roll: -0.0196}
- beat: 8.625
  pose: {head_pan: 0.0164, head_tilt: -0.131, l_shoulder_pitch: -0.0306, l_shoulder_roll: 0.1345, l_elbow: 0.2924, r_shoulder_pitch: -0.0606, r_shoulder_roll: -0.1812, r_elbow: 0.2978, l_hip_yaw: -0.0462,
    l_hip_roll: -0.0864, l_hip_pitch: 0.1743, l_knee: 0.6729, l_ankle_pitch: 0.45, l_ankle_roll: 0.0542, r_hip_yaw: -0.0498, r_hip_roll: -0.0129, r_hip_pitch: 0.3003, r_knee: 0.7674, r_ankle_pitch: 0.4187,
    r_ankle_roll: -0.0194}
- beat: 8.75
  pose: {head_pan: 0.0174, head_tilt: -0.131, l_shoulder_pitch: -0.0332, l_shoulder_roll: 0.1334, l_elbow: 0.2927, r_shoulder_pitch: -0.0582, r_shoulder_roll: -0.1796, r_elbow: 0.2949, l_hip_yaw: -0.0475,
    l_hip_roll: -0.0864, l_hip_pitch: 0.1748, l_knee: 0.6729, l_ankle_pitch: 0.4497, l_ankle_roll: 0.0542, r_hip_yaw: -0.051, r_hip_roll: -0.0129, r_hip_pitch: 0.3002, r_knee: 0.7671, r_ankle_pitch: 0.4187,
    r_ankle_roll: -0.0194}
- beat: 8.875
  pose: {head_pan: 0.0181, head_tilt: -0.1311, l_shoulder_pitch: -0.0351, l_shoulder_roll: 0.1335, l_elbow: 0.2951, r_shoulder_pitch: -0.058, r_shoulder_roll: -0.1791, r_elbow: 0.2944, l_hip_yaw: -0.0486,
    l_hip_roll: -0.0862, l_hip_pitch: 0.1754, l_knee: 0.673, l_ankle_pitch: 0.4495, l_ankle_roll: 0.0541, r_hip_yaw: -0.0521, r_hip_roll: -0.0128, r_hip_pitch: 0.3002, r_knee: 0.7668, r_ankle_pitch: 0.4186,
    r_ankle_roll: -0.0194}
- beat: 9
  pose: {head_pan: 0.0185, head_tilt: -0.1312, l_shoulder_pitch: -0.0364, l_shoulder_roll: 0.1338, l_elbow: 0.2974, r_shoulder_pitch: -0.0586, r_shoulder_roll: -0.1791, r_elbow: 0.295, l_hip_yaw: -0.0495,
    l_hip_roll: -0.0861, l_hip_pitch: 0.1759, l_knee: 0.6731, l_ankle_pitch: 0.4493, l_ankle_roll: 0.0541, r_hip_yaw: -0.053, r_hip_roll: -0.0127, r_hip_pitch: 0.3002, r_knee: 0.7665, r_ankle_pitch: 0.4186,
    r_ankle_roll: -0.0194}
- beat: 9.125
  pose: {head_pan: 0.0189, head_tilt: -0.1314, l_shoulder_pitch: -0.0378, l_shoulder_roll: 0.1344, l_elbow: 0.3011, r_shoulder_pitch: -0.0599, r_shoulder_roll: -0.1794, r_elbow: 0.2963, l_hip_yaw: -0.0508,
    l_hip_roll: -0.086, l_hip_pitch: 0.1765, l_knee: 0.6732, l_ankle_pitch: 0.4491, l_ankle_roll: 0.0541, r_hip_yaw: -0.0543, r_hip_roll: -0.0126, r_hip_pitch: 0.3001, r_knee: 0.7662, r_ankle_pitch: 0.4186,
    r_ankle_roll: -0.0194}
- beat: 9.25
  pose: {head_pan: 0.0195, head_tilt: -0.132, l_shoulder_pitch: -0.0403, l_shoulder_roll: 0.1357, l_elbow: 0.308, r_shoulder_pitch: -0.0617, r_shoulder_roll: -0.18, r_elbow: 0.2983, l_hip_yaw: -0.0533,
    l_hip_roll: -0.0858, l_hip_pitch: 0.1776, l_knee: 0.6735, l_ankle_pitch: 0.4487, l_ankle_roll: 0.054, r_hip_yaw: -0.0568, r_hip_roll: -0.0124, r_hip_pitch: 0.2999, r_knee: 0.7656, r_ankle_pitch: 0.4186,
    r_ankle_roll: -0.0194}
- beat: 9.375
  pose: {head_pan: 0.0201, head_tilt: -0.1335, l_shoulder_pitch: -0.0436, l_shoulder_roll: 0.1377, l_elbow: 0.3192, r_shoulder_pitch: -0.0627, r_shoulder_roll: -0.1805, r_elbow: 0.299, l_hip_yaw: -0.0587,
    l_hip_roll: -0.0853, l_hip_pitch: 0.1799, l_knee: 0.6741, l_ankle_pitch: 0.4477, l_ankle_roll: 0.0538, r_hip_yaw: -0.0621, r_hip_roll: -0.0121, r_hip_pitch: 0.2994, r_knee: 0.7643, r_ankle_pitch: 0.4186,
    r_ankle_roll: -0.0195}
- beat: 9.5
  pose: {head_pan: 0.0197, head_tilt: -0.135, l_shoulder_pitch: -0.0463, l_shoulder_roll: 0.1382, l_elbow: 0.3303, r_shoulder_pitch: -0.0621, r_shoulder_roll: -0.1807, r_elbow: 0.298, l_hip_yaw: -0.0674,
    l_hip_roll: -0.0843, l_hip_pitch: 0.1837, l_knee: 0.6753, l_ankle_pitch: 0.4462, l_ankle_roll: 0.0535, r_hip_yaw: -0.0707, r_hip_roll: -0.0112, r_hip_pitch: 0.2985, r_knee: 0.762, r_ankle_pitch: 0.4184,
    r_ankle_roll: -0.0196}
- beat: 9.625
  pose: {head_pan: 0.0193, head_tilt: -0.1352, l_shoulder_pitch: -0.0521, l_shoulder_roll: 0.137, l_elbow: 0.3423, r_shoulder_pitch: -0.0641, r_shoulder_roll: -0.1808, r_elbow: 0.3024, l_hip_yaw: -0.0739,
    l_hip_roll: -0.0834, l_hip_pitch: 0.1866, l_knee: 0.6762, l_ankle_pitch: 0.4452, l_ankle_roll: 0.0532, r_hip_yaw: -0.0771, r_hip_roll: -0.0105, r_hip_pitch: 0.2977, r_knee: 0.7602, r_ankle_pitch: 0.4182,
    r_ankle_roll: -0.0197}
- beat: 9.75
  pose: {head_pan: 0.0196, head_tilt: -0.1347, l_shoulder_pitch: -0.0562, l_shoulder_roll: 0.1356, l_elbow: 0.3505, r_shoulder_pitch: -0.0649, r_shoulder_roll: -0.179, r_elbow: 0.306, l_hip_yaw: -0.0772,
    l_hip_roll: -0.0829, l_hip_pitch: 0.1883, l_knee: 0.6765, l_ankle_pitch: 0.4445, l_ankle_roll: 0.0531, r_hip_yaw: -0.0804, r_hip_roll: -0.0101, r_hip_pitch: 0.2976, r_knee: 0.7592, r_ankle_pitch: 0.418,
    r_ankle_roll: -0.0198}
- beat: 9.875
  pose: {head_pan: 0.0198, head_tilt: -0.1344, l_shoulder_pitch: -0.057, l_shoulder_roll: 0.1342, l_elbow: 0.3539, r_shoulder_pitch: -0.0642, r_shoulder_roll: -0.177, r_elbow: 0.3064, l_hip_yaw: -0.0793,
    l_hip_roll: -0.0828, l_hip_pitch: 0.1894, l_knee: 0.6767, l_ankle_pitch: 0.444, l_ankle_roll: 0.053, r_hip_yaw: -0.0825, r_hip_roll: -0.0101, r_hip_pitch: 0.2977, r_knee: 0.7588, r_ankle_pitch: 0.4179,
    r_ankle_roll: -0.0197}
- beat: 10
  pose: {head_pan: 0.0199, head_tilt: -0.1344, l_shoulder_pitch: -0.057, l_shoulder_roll: 0.1331, l_elbow: 0.3554, r_shoulder_pitch: -0.0633, r_shoulder_roll: -0.1756, r_elbow: 0.3057, l_hip_yaw: -0.0807,
    l_hip_roll: -0.0828, l_hip_pitch: 0.1901, l_knee: 0.6767, l_ankle_pitch: 0.4436, l_ankle_roll: 0.053, r_hip_yaw: -0.0839, r_hip_roll: -0.0101, r_hip_pitch: 0.2977, r_knee: 0.7585, r_ankle_pitch: 0.4179,
    r_ankle_roll: -0.0197}
- beat: 10.125
  pose: {head_pan: 0.02, head_tilt: -0.1347, l_shoulder_pitch: -0.0567, l_shoulder_roll: 0.1318, l_elbow: 0.3564, r_shoulder_pitch: -0.0619, r_shoulder_roll: -0.1741, r_elbow: 0.304, l_hip_yaw: -0.0822,
    l_hip_roll: -0.0828, l_hip_pitch: 0.1906, l_knee: 0.6768, l_ankle_pitch: 0.4433, l_ankle_roll: 0.053, r_hip_yaw: -0.0853, r_hip_roll: -0.0102, r_hip_pitch: 0.2976, r_knee: 0.7583, r_ankle_pitch: 0.418,
    r_ankle_roll: -0.0197}
- beat: 10.25
  pose: {head_pan: 0.0201, head_tilt: -0.1356, l_shoulder_pitch: -0.056, l_shoulder_roll: 0.1295, l_elbow: 0.3576, r_shoulder_pitch: -0.0593, r_shoulder_roll: -0.1718, r_elbow: 0.3002, l_hip_yaw: -0.0848,
    l_hip_roll: -0.083, l_hip_pitch: 0.1914, l_knee: 0.6769, l_ankle_pitch: 0.4427, l_ankle_roll: 0.0531, r_hip_yaw: -0.0879, r_hip_roll: -0.0104, r_hip_pitch: 0.2973, r_knee: 0.7581, r_ankle_pitch: 0.4182,
    r_ankle_roll: -0.0195}
- beat: 10.375
  pose: {head_pan: 0.0202, head_tilt: -0.1377, l_shoulder_pitch: -0.0547, l_shoulder_roll: 0.126, l_elbow: 0.3583, r_shoulder_pitch: -0.0554, r_shoulder_roll: -0.1692, r_elbow: 0.2934, l_hip_yaw: -0.0889,
    l_hip_roll: -0.0832, l_hip_pitch: 0.1922, l_knee: 0.6773, l_ankle_pitch: 0.4421, l_ankle_roll: 0.0532, r_hip_yaw: -0.092, r_hip_roll: -0.0108, r_hip_pitch: 0.2963, r_knee: 0.7578, r_ankle_pitch: 0.4187,
    r_ankle_roll: -0.0193}
- beat: 10.5
  pose: {head_pan: 0.0203, head_tilt: -0.141, l_shoulder_pitch: -0.0522, l_shoulder_roll: 0.1234, l_elbow: 0.358, r_shoulder_pitch: -0.0532, r_shoulder_roll: -0.1683, r_elbow: 0.2888, l_hip_yaw: -0.0941,
    l_hip_roll: -0.083, l_hip_pitch: 0.1934, l_knee: 0.678, l_ankle_pitch: 0.4415, l_ankle_roll: 0.0531, r_hip_yaw: -0.0972, r_hip_roll: -0.0108, r_hip_pitch: 0.2949, r_knee: 0.7571, r_ankle_pitch: 0.4192,
    r_ankle_roll: -0.0192}
- beat: 10.625
  pose: {head_pan: 0.0199, head_tilt: -0.144, l_shoulder_pitch: -0.05, l_shoulder_roll: 0.1222, l_elbow: 0.3591, r_shoulder_pitch: -0.0509, r_shoulder_roll: -0.1679, r_elbow: 0.2872, l_hip_yaw: -0.099,
    l_hip_roll: -0.0826, l_hip_pitch: 0.1952, l_knee: 0.6787, l_ankle_pitch: 0.4407, l_ankle_roll: 0.053, r_hip_yaw: -0.1021, r_hip_roll: -0.0105, r_hip_pitch: 0.2941, r_knee: 0.756, r_ankle_pitch: 0.4192,
    r_ankle_roll: -0.0192}
- beat: 10.75
  pose: {head_pan: 0.0196, head_tilt: -0.1454, l_shoulder_pitch: -0.0497, l_shoulder_roll: 0.1222, l_elbow: 0.3614, r_shoulder_pitch: -0.0469, r_shoulder_roll: -0.167, r_elbow: 0.2835, l_hip_yaw: -0.102,
    l_hip_roll: -0.082, l_hip_pitch: 0.197, l_knee: 0.6791, l_ankle_pitch: 0.4399, l_ankle_roll: 0.0528, r_hip_yaw: -0.105, r_hip_roll: -0.01, r_hip_pitch: 0.2942, r_knee: 0.755, r_ankle_pitch: 0.4188,
    r_ankle_roll: -0.0193}
- beat: 10.875
  pose: {head_pan: 0.0193, head_tilt: -0.1458, l_shoulder_pitch: -0.0503, l_shoulder_roll: 0.1231, l_elbow: 0.3632, r_shoulder_pitch: -0.0439, r_shoulder_roll: -0.1662, r_elbow: 0.2797, l_hip_yaw: -0.1033,
    l_hip_roll: -0.0816, l_hip_pitch: 0.198, l_knee: 0.6793, l_ankle_pitch: 0.4395, l_ankle_roll: 0.0526, r_hip_yaw: -0.1063, r_hip_roll: -0.0097, r_hip_pitch: 0.2944, r_knee: 0.7545, r_ankle_pitch: 0.4185,
    r_ankle_roll: -0.0194}
- beat: 11
  pose: {head_pan: 0.0192, head_tilt: -0.146, l_shoulder_pitch: -0.0509, l_shoulder_roll: 0.1239, l_elbow: 0.3641, r_shoulder_pitch: -0.0422, r_shoulder_roll: -0.1656, r_elbow: 0.2772, l_hip_yaw: -0.1039,
    l_hip_roll: -0.0814, l_hip_pitch: 0.1986, l_knee: 0.6794, l_ankle_pitch: 0.4393, l_ankle_roll: 0.0525, r_hip_yaw: -0.1069, r_hip_roll: -0.0095, r_hip_pitch: 0.2946, r_knee: 0.7542, r_ankle_pitch: 0.4183,
    r_ankle_roll: -0.0195}
- beat: 11.125
  pose: {head_pan: 0.0191, head_tilt: -0.1462, l_shoulder_pitch: -0.0517, l_shoulder_roll: 0.125, l_elbow: 0.3646, r_shoulder_pitch: -0.041, r_shoulder_roll: -0.1651, r_elbow: 0.2755, l_hip_yaw: -0.1043,
    l_hip_roll: -0.0811, l_hip_pitch: 0.199, l_knee: 0.6795, l_ankle_pitch: 0.4392, l_ankle_roll: 0.0524, r_hip_yaw: -0.1072, r_hip_roll: -0.0092, r_hip_pitch: 0.2947, r_knee: 0.7539, r_ankle_pitch: 0.4181,
    r_ankle_roll: -0.0196}
- beat: 11.25
  pose: {head_pan: 0.0188, head_tilt: -0.1465, l_shoulder_pitch: -0.053, l_shoulder_roll: 0.1271, l_elbow: 0.3647, r_shoulder_pitch: -0.0397, r_shoulder_roll: -0.1643, r_elbow: 0.274, l_hip_yaw: -0.1048,
    l_hip_roll: -0.0806, l_hip_pitch: 0.1996, l_knee: 0.6797, l_ankle_pitch: 0.4391, l_ankle_roll: 0.0521, r_hip_yaw: -0.1077, r_hip_roll: -0.0087, r_hip_pitch: 0.2947, r_knee: 0.7534, r_ankle_pitch: 0.4178,
    r_ankle_roll: -0.0198}
- beat: 11.375
  pose: {head_pan: 0.0181, head_tilt: -0.1472, l_shoulder_pitch: -0.0541, l_shoulder_roll: 0.1298, l_elbow: 0.3624, r_shoulder_pitch: -0.04, r_shoulder_roll: -0.1632, r_elbow: 0.2756, l_hip_yaw: -0.1055,
    l_hip_roll: -0.0797, l_hip_pitch: 0.2002, l_knee: 0.6802, l_ankle_pitch: 0.4392, l_ankle_roll: 0.0518, r_hip_yaw: -0.1085, r_hip_roll: -0.0078, r_hip_pitch: 0.2945, r_knee: 0.7527, r_ankle_pitch: 0.4175,
    r_ankle_roll: -0.0202}
- beat: 11.5
  pose: {head_pan: 0.0167, head_tilt: -0.1473, l_shoulder_pitch: -0.0525, l_shoulder_roll: 0.1295, l_elbow: 0.358, r_shoulder_pitch: -0.0404, r_shoulder_roll: -0.1622, r_elbow: 0.2795, l_hip_yaw: -0.1067,
    l_hip_roll: -0.0788, l_hip_pitch: 0.2015, l_knee: 0.6807, l_ankle_pitch: 0.439, l_ankle_roll: 0.0514, r_hip_yaw: -0.1096, r_hip_roll: -0.007, r_hip_pitch: 0.2947, r_knee: 0.7517, r_ankle_pitch: 0.4169,
    r_ankle_roll: -0.0204}
- beat: 11.625
  pose: {head_pan: 0.0157, head_tilt: -0.1465, l_shoulder_pitch: -0.0491, l_shoulder_roll: 0.1276, l_elbow: 0.3546, r_shoulder_pitch: -0.0368, r_shoulder_roll: -0.1603, r_elbow: 0.2784, l_hip_yaw: -0.1079,
    l_hip_roll: -0.0782, l_hip_pitch: 0.2036, l_knee: 0.6807, l_ankle_pitch: 0.4381, l_ankle_roll: 0.0512, r_hip_yaw: -0.1107, r_hip_roll: -0.0064, r_hip_pitch: 0.2959, r_knee: 0.7508, r_ankle_pitch: 0.416,
    r_ankle_roll: -0.0206}
- beat: 11.75
  pose: {head_pan: 0.0146, head_tilt: -0.1462, l_shoulder_pitch: -0.0456, l_shoulder_roll: 0.1269, l_elbow: 0.3508, r_shoulder_pitch: -0.0314, r_shoulder_roll: -0.1583, r_elbow: 0.2734, l_hip_yaw: -0.1089,
    l_hip_roll: -0.077, l_hip_pitch: 0.2048, l_knee: 0.6814, l_ankle_pitch: 0.4379, l_ankle_roll: 0.0508, r_hip_yaw: -0.1116, r_hip_roll: -0.0052, r_hip_pitch: 0.296, r_knee: 0.7497, r_ankle_pitch: 0.4152,
    r_ankle_roll: -0.021}
- beat: 11.875
  pose: {head_pan: 0.0136, head_tilt: -0.146, l_shoulder_pitch: -0.0442, l_shoulder_roll: 0.1273, l_elbow: 0.3487, r_shoulder_pitch: -0.0275, r_shoulder_roll: -0.1571, r_elbow: 0.27, l_hip_yaw: -0.109,
    l_hip_roll: -0.0755, l_hip_pitch: 0.2053, l_knee: 0.6824, l_ankle_pitch: 0.4384, l_ankle_roll: 0.0503, r_hip_yaw: -0.1118, r_hip_roll: -0.0038, r_hip_pitch: 0.2954, r_knee: 0.7486, r_ankle_pitch: 0.4146,
    r_ankle_roll: -0.0215}
- beat: 12
  pose: {head_pan: 0.0129, head_tilt: -0.1459, l_shoulder_pitch: -0.044, l_shoulder_roll: 0.128, l_elbow: 0.348, r_shoulder_pitch: -0.0254, r_shoulder_roll: -0.1565, r_elbow: 0.2684, l_hip_yaw: -0.1089,
    l_hip_roll: -0.0745, l_hip_pitch: 0.2054, l_knee: 0.6831, l_ankle_pitch: 0.4388, l_ankle_roll: 0.05, r_hip_yaw: -0.1117, r_hip_roll: -0.0027, r_hip_pitch: 0.2949, r_knee: 0.7479, r_ankle_pitch: 0.4142,
    r_ankle_roll: -0.0219}
- beat: 12.125
  pose: {head_pan: 0.0122, head_tilt: -0.1458, l_shoulder_pitch: -0.0445, l_shoulder_roll: 0.1291, l_elbow: 0.3477, r_shoulder_pitch: -0.0239, r_shoulder_roll: -0.1561, r_elbow: 0.2679, l_hip_yaw: -0.1083,
    l_hip_roll: -0.0734, l_hip_pitch: 0.2054, l_knee: 0.6839, l_ankle_pitch: 0.4394, l_ankle_roll: 0.0496, r_hip_yaw: -0.1112, r_hip_roll: -0.0015, r_hip_pitch: 0.2943, r_knee: 0.7472, r_ankle_pitch: 0.4138,
    r_ankle_roll: -0.0223}
- beat: 12.25
  pose: {head_pan: 0.0112, head_tilt: -0.1458, l_shoulder_pitch: -0.0461, l_shoulder_roll: 0.1313, l_elbow: 0.3475, r_shoulder_pitch: -0.0221, r_shoulder_roll: -0.1553, r_elbow: 0.2681, l_hip_yaw: -0.1071,
    l_hip_roll: -0.0714, l_hip_pitch: 0.2051, l_knee: 0.6852, l_ankle_pitch: 0.4405, l_ankle_roll: 0.0489, r_hip_yaw: -0.11, r_hip_roll: 0.0005, r_hip_pitch: 0.2933, r_knee: 0.746, r_ankle_pitch: 0.4132,
    r_ankle_roll: -0.023}
- beat: 12.375
  pose: {head_pan: 0.0098, head_tilt: -0.146, l_shoulder_pitch: -0.049, l_shoulder_roll: 0.1351, l_elbow: 0.3464, r_shoulder_pitch: -0.022, r_shoulder_roll: -0.1545, r_elbow: 0.2718, l_hip_yaw: -0.1047,
    l_hip_roll: -0.0684, l_hip_pitch: 0.2041, l_knee: 0.6872, l_ankle_pitch: 0.4425, l_ankle_roll: 0.0479, r_hip_yaw: -0.1076, r_hip_roll: 0.0036, r_hip_pitch: 0.2914, r_knee: 0.7444, r_ankle_pitch: 0.4125,
    r_ankle_roll: -0.0242}
- beat: 12.5
  pose: {head_pan: 0.0081, head_tilt: -0.1466, l_shoulder_pitch: -0.05, l_shoulder_roll: 0.1396, l_elbow: 0.3443, r_shoulder_pitch: -0.0262, r_shoulder_roll: -0.1545, r_elbow: 0.2836, l_hip_yaw: -0.1022,
    l_hip_roll: -0.0648, l_hip_pitch: 0.2023, l_knee: 0.6899, l_ankle_pitch: 0.4453, l_ankle_roll: 0.0466, r_hip_yaw: -0.1052, r_hip_roll: 0.0073, r_hip_pitch: 0.2883, r_knee: 0.7425, r_ankle_pitch: 0.412,
    r_ankle_roll: -0.0256}
- beat: 12.625
  pose: {head_pan: 0.0066, head_tilt: -0.148, l_shoulder_pitch: -0.0497, l_shoulder_roll: 0.1442, l_elbow: 0.3421, r_shoulder_pitch: -0.0345, r_shoulder_roll: -0.1529, r_elbow: 0.2991, l_hip_yaw: -0.0983,
    l_hip_roll: -0.0608, l_hip_pitch: 0.1993, l_knee: 0.6929, l_ankle_pitch: 0.4489, l_ankle_roll: 0.0453, r_hip_yaw: -0.1015, r_hip_roll: 0.0115, r_hip_pitch: 0.2843, r_knee: 0.7408, r_ankle_pitch: 0.4118,
    r_ankle_roll: -0.0271}
- beat: 12.75
  pose: {head_pan: 0.0055, head_tilt: -0.1497, l_shoulder_pitch: -0.0478, l_shoulder_roll: 0.1477, l_elbow: 0.3386, r_shoulder_pitch: -0.0418, r_shoulder_roll: -0.1503, r_elbow: 0.3097, l_hip_yaw: -0.0927,
    l_hip_roll: -0.0575, l_hip_pitch: 0.1963, l_knee: 0.6951, l_ankle_pitch: 0.4521, l_ankle_roll: 0.0441, r_hip_yaw: -0.0961, r_hip_roll: 0.015, r_hip_pitch: 0.2818, r_knee: 0.7397, r_ankle_pitch: 0.4113,
    r_ankle_roll: -0.0285}
- beat: 12.875
  pose: {head_pan: 0.005, head_tilt: -0.1504, l_shoulder_pitch: -0.0457, l_shoulder_roll: 0.1499, l_elbow: 0.3361, r_shoulder_pitch: -0.045, r_shoulder_roll: -0.1491, r_elbow: 0.3152, l_hip_yaw: -0.0882,
    l_hip_roll: -0.0556, l_hip_pitch: 0.1948, l_knee: 0.6961, l_ankle_pitch: 0.4538, l_ankle_roll: 0.0434, r_hip_yaw: -0.0916, r_hip_roll: 0.0171, r_hip_pitch: 0.2811, r_knee: 0.7392, r_ankle_pitch: 0.4106,
    r_ankle_roll: -0.0294}
- beat: 13
  pose: {head_pan: 0.0048, head_tilt: -0.1507, l_shoulder_pitch: -0.0443, l_shoulder_roll: 0.1511, l_elbow: 0.3346, r_shoulder_pitch: -0.0462, r_shoulder_roll: -0.1488, r_elbow: 0.3183, l_hip_yaw: -0.0852,
    l_hip_roll: -0.0545, l_hip_pitch: 0.194, l_knee: 0.6966, l_ankle_pitch: 0.4547, l_ankle_roll: 0.0431, r_hip_yaw: -0.0887, r_hip_roll: 0.0183, r_hip_pitch: 0.2811, r_knee: 0.7388, r_ankle_pitch: 0.41,
    r_ankle_roll: -0.0298}
- beat: 13.125
  pose: {head_pan: 0.0046, head_tilt: -0.1507, l_shoulder_pitch: -0.0431, l_shoulder_roll: 0.152, l_elbow: 0.3328, r_shoulder_pitch: -0.0468, r_shoulder_roll: -0.1489, r_elbow: 0.3214, l_hip_yaw: -0.0819,
    l_hip_roll: -0.0535, l_hip_pitch: 0.1934, l_knee: 0.697, l_ankle_pitch: 0.4556, l_ankle_roll: 0.0427, r_hip_yaw: -0.0854, r_hip_roll: 0.0194, r_hip_pitch: 0.2813, r_knee: 0.7385, r_ankle_pitch: 0.4093,
    r_ankle_roll: -0.0303}
- beat: 13.25
  pose: {head_pan: 0.0045, head_tilt: -0.1505, l_shoulder_pitch: -0.0415, l_shoulder_roll: 0.1531, l_elbow: 0.3288, r_shoulder_pitch: -0.0476, r_shoulder_roll: -0.1495, r_elbow: 0.3269, l_hip_yaw: -0.076,
    l_hip_roll: -0.0518, l_hip_pitch: 0.1922, l_knee: 0.6976, l_ankle_pitch: 0.457, l_ankle_roll: 0.0421, r_hip_yaw: -0.0796, r_hip_roll: 0.0213, r_hip_pitch: 0.2817, r_knee: 0.738, r_ankle_pitch: 0.408,
    r_ankle_roll: -0.031}
- beat: 13.375
  pose: {head_pan: 0.0043, head_tilt: -0.1502, l_shoulder_pitch: -0.0398, l_shoulder_roll: 0.1533, l_elbow: 0.3205, r_shoulder_pitch: -0.0508, r_shoulder_roll: -0.1514, r_elbow: 0.3368, l_hip_yaw: -0.0666,
    l_hip_roll: -0.049, l_hip_pitch: 0.1903, l_knee: 0.6986, l_ankle_pitch: 0.4595, l_ankle_roll: 0.0413, r_hip_yaw: -0.0702, r_hip_roll: 0.0244, r_hip_pitch: 0.2823, r_knee: 0.7372, r_ankle_pitch: 0.4062,
    r_ankle_roll: -0.0322}
- beat: 13.5
  pose: {head_pan: 0.0036, head_tilt: -0.1512, l_shoulder_pitch: -0.0369, l_shoulder_roll: 0.1522, l_elbow: 0.3098, r_shoulder_pitch: -0.0618, r_shoulder_roll: -0.1553, r_elbow: 0.3508, l_hip_yaw: -0.0564,
    l_hip_roll: -0.0456, l_hip_pitch: 0.1878, l_knee: 0.6999, l_ankle_pitch: 0.4627, l_ankle_roll: 0.0403, r_hip_yaw: -0.06, r_hip_roll: 0.0281, r_hip_pitch: 0.2823, r_knee: 0.7361, r_ankle_pitch: 0.4043,
    r_ankle_roll: -0.0334}
- beat: 13.625
  pose: {head_pan: 0.0029, head_tilt: -0.1545, l_shoulder_pitch: -0.0333, l_shoulder_roll: 0.1519, l_elbow: 0.3034, r_shoulder_pitch: -0.0716, r_shoulder_roll: -0.1579, r_elbow: 0.3595, l_hip_yaw: -0.0465,
    l_hip_roll: -0.0422, l_hip_pitch: 0.1852, l_knee: 0.7013, l_ankle_pitch: 0.4658, l_ankle_roll: 0.0392, r_hip_yaw: -0.0502, r_hip_roll: 0.0317, r_hip_pitch: 0.2822, r_knee: 0.7351, r_ankle_pitch: 0.4026,
    r_ankle_roll: -0.0347}
- beat: 13.75
  pose: {head_pan: 0.0024, head_tilt: -0.1567, l_shoulder_pitch: -0.0334, l_shoulder_roll: 0.1521, l_elbow: 0.302, r_shoulder_pitch: -0.0732, r_shoulder_roll: -0.1573, r_elbow: 0.3592, l_hip_yaw: -0.038,
    l_hip_roll: -0.0392, l_hip_pitch: 0.1833, l_knee: 0.7024, l_ankle_pitch: 0.4682, l_ankle_roll: 0.0383, r_hip_yaw: -0.0417, r_hip_roll: 0.0347, r_hip_pitch: 0.2824, r_knee: 0.7343, r_ankle_pitch: 0.401,
    r_ankle_roll: -0.0358}
- beat: 13.875
  pose: {head_pan: 0.002, head_tilt: -0.1571, l_shoulder_pitch: -0.0353, l_shoulder_roll: 0.1522, l_elbow: 0.3022, r_shoulder_pitch: -0.0723, r_shoulder_roll: -0.156, r_elbow: 0.357, l_hip_yaw: -0.0324,
    l_hip_roll: -0.0372, l_hip_pitch: 0.1824, l_knee: 0.7031, l_ankle_pitch: 0.4697, l_ankle_roll: 0.0375, r_hip_yaw: -0.0362, r_hip_roll: 0.0369, r_hip_pitch: 0.2828, r_knee: 0.7335, r_ankle_pitch: 0.3997,
    r_ankle_roll: -0.0366}
- beat: 14
  pose: {head_pan: 0.0017, head_tilt: -0.1569, l_shoulder_pitch: -0.037, l_shoulder_roll: 0.1523, l_elbow: 0.3025, r_shoulder_pitch: -0.0714, r_shoulder_roll: -0.155, r_elbow: 0.3555, l_hip_yaw: -0.0291,
    l_hip_roll: -0.0359, l_hip_pitch: 0.182, l_knee: 0.7036, l_ankle_pitch: 0.4706, l_ankle_roll: 0.0371, r_hip_yaw: -0.0329, r_hip_roll: 0.0382, r_hip_pitch: 0.2832, r_knee: 0.733, r_ankle_pitch: 0.3988,
    r_ankle_roll: -0.0371}
- beat: 14.125
  pose: {head_pan: 0.0014, head_tilt: -0.1564, l_shoulder_pitch: -0.0389, l_shoulder_roll: 0.1525, l_elbow: 0.3029, r_shoulder_pitch: -0.0701, r_shoulder_roll: -0.154, r_elbow: 0.3539, l_hip_yaw: -0.0258,
    l_hip_roll: -0.0345, l_hip_pitch: 0.1817, l_knee: 0.704, l_ankle_pitch: 0.4714, l_ankle_roll: 0.0366, r_hip_yaw: -0.0296, r_hip_roll: 0.0396, r_hip_pitch: 0.2836, r_knee: 0.7324, r_ankle_pitch: 0.3979,
    r_ankle_roll: -0.0376}
- beat: 14.25
  pose: {head_pan: 0.0006, head_tilt: -0.1555, l_shoulder_pitch: -0.0425, l_shoulder_roll: 0.153, l_elbow: 0.3038, r_shoulder_pitch: -0.067, r_shoulder_roll: -0.1523, r_elbow: 0.3508, l_hip_yaw: -0.0204,
    l_hip_roll: -0.0321, l_hip_pitch: 0.1813, l_knee: 0.7049, l_ankle_pitch: 0.4728, l_ankle_roll: 0.0358, r_hip_yaw: -0.0242, r_hip_roll: 0.042, r_hip_pitch: 0.2843, r_knee: 0.7313, r_ankle_pitch: 0.3963,
    r_ankle_roll: -0.0385}
- beat: 14.375
  pose: {head_pan: -0.0009, head_tilt: -0.154, l_shoulder_pitch: -0.0483, l_shoulder_roll: 0.154, l_elbow: 0.3056, r_shoulder_pitch: -0.0604, r_shoulder_roll: -0.1503, r_elbow: 0.345, l_hip_yaw: -0.0123,
    l_hip_roll: -0.0285, l_hip_pitch: 0.181, l_knee: 0.7062, l_ankle_pitch: 0.4748, l_ankle_roll: 0.0345, r_hip_yaw: -0.0161, r_hip_roll: 0.0458, r_hip_pitch: 0.2854, r_knee: 0.7295, r_ankle_pitch: 0.3938,
    r_ankle_roll: -0.0398}
- beat: 14.5
  pose: {head_pan: -0.0033, head_tilt: -0.1515, l_shoulder_pitch: -0.0548, l_shoulder_roll: 0.1539, l_elbow: 0.3066, r_shoulder_pitch: -0.0533, r_shoulder_roll: -0.149, r_elbow: 0.339, l_hip_yaw: -0.0038,
    l_hip_roll: -0.024, l_hip_pitch: 0.182, l_knee: 0.7078, l_ankle_pitch: 0.4767, l_ankle_roll: 0.0329, r_hip_yaw: -0.0074, r_hip_roll: 0.0502, r_hip_pitch: 0.2875, r_knee: 0.7269, r_ankle_pitch: 0.3903,
    r_ankle_roll: -0.0414}
- beat: 14.625
  pose: {head_pan: -0.005, head_tilt: -0.1487, l_shoulder_pitch: -0.0558, l_shoulder_roll: 0.1522, l_elbow: 0.2987, r_shoulder_pitch: -0.0491, r_shoulder_roll: -0.148, r_elbow: 0.3374, l_hip_yaw: 0.0035,
    l_hip_roll: -0.0199, l_hip_pitch: 0.1839, l_knee: 0.7093, l_ankle_pitch: 0.4781, l_ankle_roll: 0.0316, r_hip_yaw: -0.0001, r_hip_roll: 0.0543, r_hip_pitch: 0.2899, r_knee: 0.724, r_ankle_pitch: 0.3868,
    r_ankle_roll: -0.0427}
- beat: 14.75
  pose: {head_pan: -0.0055, head_tilt: -0.1471, l_shoulder_pitch: -0.0513, l_shoulder_roll: 0.1511, l_elbow: 0.2851, r_shoulder_pitch: -0.0463, r_shoulder_roll: -0.1471, r_elbow: 0.3353, l_hip_yaw: 0.0084,
    l_hip_roll: -0.0173, l_hip_pitch: 0.1849, l_knee: 0.7103, l_ankle_pitch: 0.479, l_ankle_roll: 0.0307, r_hip_yaw: 0.0049, r_hip_roll: 0.0569, r_hip_pitch: 0.2914, r_knee: 0.7222, r_ankle_pitch: 0.3844,
    r_ankle_roll: -0.0436}
- beat: 14.875
  pose: {head_pan: -0.0055, head_tilt: -0.1465, l_shoulder_pitch: -0.0471, l_shoulder_roll: 0.1509, l_elbow: 0.2749, r_shoulder_pitch: -0.0446, r_shoulder_roll: -0.1463, r_elbow: 0.3336, l_hip_yaw: 0.0112,
    l_hip_roll: -0.0158, l_hip_pitch: 0.1853, l_knee: 0.7109, l_ankle_pitch: 0.4796, l_ankle_roll: 0.0301, r_hip_yaw: 0.0078, r_hip_roll: 0.0584, r_hip_pitch: 0.2921, r_knee: 0.7213, r_ankle_pitch: 0.3832,
    r_ankle_roll: -0.0441}
- beat: 15
  pose: {head_pan: -0.0054, head_tilt: -0.1464, l_shoulder_pitch: -0.0444, l_shoulder_roll: 0.1511, l_elbow: 0.2688, r_shoulder_pitch: -0.0436, r_shoulder_roll: -0.1458, r_elbow: 0.3327, l_hip_yaw: 0.0129,
    l_hip_roll: -0.0149, l_hip_pitch: 0.1854, l_knee: 0.7113, l_ankle_pitch: 0.48, l_ankle_roll: 0.0298, r_hip_yaw: 0.0095, r_hip_roll: 0.0592, r_hip_pitch: 0.2924, r_knee: 0.7208, r_ankle_pitch: 0.3825,
    r_ankle_roll: -0.0444}
- beat: 15.125
  pose: {head_pan: -0.0053, head_tilt: -0.1467, l_shoulder_pitch: -0.0415, l_shoulder_roll: 0.1514, l_elbow: 0.2629, r_shoulder_pitch: -0.0425, r_shoulder_roll: -0.1451, r_elbow: 0.3319, l_hip_yaw: 0.0143,
    l_hip_roll: -0.0141, l_hip_pitch: 0.1855, l_knee: 0.7116, l_ankle_pitch: 0.4803, l_ankle_roll: 0.0295, r_hip_yaw: 0.0109, r_hip_roll: 0.06, r_hip_pitch: 0.2926, r_knee: 0.7204, r_ankle_pitch: 0.382,
    r_ankle_roll: -0.0447}
- beat: 15.25
  pose: {head_pan: -0.0051, head_tilt: -0.1477, l_shoulder_pitch: -0.0366, l_shoulder_roll: 0.1522, l_elbow: 0.2534, r_shoulder_pitch: -0.0402, r_shoulder_roll: -0.1438, r_elbow: 0.3307, l_hip_yaw: 0.0166,
    l_hip_roll: -0.0129, l_hip_pitch: 0.1855, l_knee: 0.7122, l_ankle_pitch: 0.4809, l_ankle_roll: 0.029, r_hip_yaw: 0.0132, r_hip_roll: 0.0612, r_hip_pitch: 0.2928, r_knee: 0.7198, r_ankle_pitch: 0.3811,
    r_ankle_roll: -0.0452}
- beat: 15.375
  pose: {head_pan: -0.0047, head_tilt: -0.1501, l_shoulder_pitch: -0.0292, l_shoulder_roll: 0.1537, l_elbow: 0.2411, r_shoulder_pitch: -0.0358, r_shoulder_roll: -0.1418, r_elbow: 0.3288, l_hip_yaw: 0.0195,
    l_hip_roll: -0.0113, l_hip_pitch: 0.1853, l_knee: 0.713, l_ankle_pitch: 0.4817, l_ankle_roll: 0.0284, r_hip_yaw: 0.0161, r_hip_roll: 0.0628, r_hip_pitch: 0.293, r_knee: 0.7191, r_ankle_pitch: 0.38,
    r_ankle_roll: -0.0458}
- beat: 15.5
  pose: {head_pan: -0.0042, head_tilt: -0.1526, l_shoulder_pitch: -0.0227, l_shoulder_roll: 0.1554, l_elbow: 0.2329, r_shoulder_pitch: -0.0304, r_shoulder_roll: -0.1403, r_elbow: 0.3272, l_hip_yaw: 0.0225,
    l_hip_roll: -0.0099, l_hip_pitch: 0.1852, l_knee: 0.7137, l_ankle_pitch: 0.4823, l_ankle_roll: 0.0278, r_hip_yaw: 0.019, r_hip_roll: 0.0642, r_hip_pitch: 0.2933, r_knee: 0.7184, r_ankle_pitch: 0.3789,
    r_ankle_roll: -0.0463}
- beat: 15.625
  pose: {head_pan: -0.004, head_tilt: -0.1531, l_shoulder_pitch: -0.0193, l_shoulder_roll: 0.1552, l_elbow: 0.2303, r_shoulder_pitch: -0.0284, r_shoulder_roll: -0.1398, r_elbow: 0.329, l_hip_yaw: 0.0239,
    l_hip_roll: -0.0091, l_hip_pitch: 0.1857, l_knee: 0.7139, l_ankle_pitch: 0.4824, l_ankle_roll: 0.0276, r_hip_yaw: 0.0205, r_hip_roll: 0.0649, r_hip_pitch: 0.294, r_knee: 0.7179, r_ankle_pitch: 0.378,
    r_ankle_roll: -0.0465}
- beat: 15.75
  pose: {head_pan: -0.0042, head_tilt: -0.1526, l_shoulder_pitch: -0.017, l_shoulder_roll: 0.1541, l_elbow: 0.2298, r_shoulder_pitch: -0.0287, r_shoulder_roll: -0.14, r_elbow: 0.3314, l_hip_yaw: 0.024,
    l_hip_roll: -0.0089, l_hip_pitch: 0.1867, l_knee: 0.714, l_ankle_pitch: 0.4821, l_ankle_roll: 0.0275, r_hip_yaw: 0.0207, r_hip_roll: 0.0651, r_hip_pitch: 0.2947, r_knee: 0.7174, r_ankle_pitch: 0.3774,
    r_ankle_roll: -0.0466}
- beat: 15.875
  pose: {head_pan: -0.0044, head_tilt: -0.1523, l_shoulder_pitch: -0.0153, l_shoulder_roll: 0.1534, l_elbow: 0.2291, r_shoulder_pitch: -0.0292, r_shoulder_roll: -0.1403, r_elbow: 0.3321, l_hip_yaw: 0.0238,
    l_hip_roll: -0.0089, l_hip_pitch: 0.1874, l_knee: 0.714, l_ankle_pitch: 0.4818, l_ankle_roll: 0.0276, r_hip_yaw: 0.0204, r_hip_roll: 0.0651, r_hip_pitch: 0.2952, r_knee: 0.7172, r_ankle_pitch: 0.3771,
    r_ankle_roll: -0.0465}
- beat: 16
  pose: {head_pan: -0.0045, head_tilt: -0.1522, l_shoulder_pitch: -0.0141, l_shoulder_roll: 0.153, l_elbow: 0.2285, r_shoulder_pitch: -0.0296, r_shoulder_roll: -0.1406, r_elbow: 0.3321, l_hip_yaw: 0.0235,
    l_hip_roll: -0.009, l_hip_pitch: 0.1879, l_knee: 0.7139, l_ankle_pitch: 0.4816, l_ankle_roll: 0.0276, r_hip_yaw: 0.0202, r_hip_roll: 0.0651, r_hip_pitch: 0.2956, r_knee: 0.717, r_ankle_pitch: 0.3769,
    r_ankle_roll: -0.0465}
