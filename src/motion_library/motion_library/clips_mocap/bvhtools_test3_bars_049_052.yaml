# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_049_052
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 49-52
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.008, head_tilt: -0.1785, l_shoulder_pitch: -0.1372, l_shoulder_roll: 0.1774, l_elbow: 0.4645, r_shoulder_pitch: -0.3957, r_shoulder_roll: -0.5542, r_elbow: 1.2908, l_hip_yaw: -0.0256,
    l_hip_roll: 0.0509, l_hip_pitch: 0.0503, l_knee: 0.6552, l_ankle_pitch: 0.5571, l_ankle_roll: -0.054, r_hip_yaw: -0.0195, r_hip_roll: -0.0771, r_hip_pitch: 0.4186, r_knee: 0.7772, r_ankle_pitch: 0.3108,
    r_ankle_roll: 0.0741}
- beat: 0.125
  pose: {head_pan: 0.0111, head_tilt: -0.1806, l_shoulder_pitch: -0.1558, l_shoulder_roll: 0.1756, l_elbow: 0.4828, r_shoulder_pitch: -0.3809, r_shoulder_roll: -0.5526, r_elbow: 1.2939, l_hip_yaw: -0.0326,
    l_hip_roll: 0.0427, l_hip_pitch: 0.0491, l_knee: 0.6527, l_ankle_pitch: 0.5549, l_ankle_roll: -0.0513, r_hip_yaw: -0.0264, r_hip_roll: -0.0853, r_hip_pitch: 0.4181, r_knee: 0.7818, r_ankle_pitch: 0.3148,
    r_ankle_roll: 0.077}
- beat: 0.25
  pose: {head_pan: 0.0149, head_tilt: -0.1836, l_shoulder_pitch: -0.1692, l_shoulder_roll: 0.1752, l_elbow: 0.489, r_shoulder_pitch: -0.3494, r_shoulder_roll: -0.543, r_elbow: 1.2802, l_hip_yaw: -0.0383,
    l_hip_roll: 0.0348, l_hip_pitch: 0.048, l_knee: 0.6503, l_ankle_pitch: 0.5526, l_ankle_roll: -0.0487, r_hip_yaw: -0.0319, r_hip_roll: -0.0934, r_hip_pitch: 0.4182, r_knee: 0.7862, r_ankle_pitch: 0.3182,
    r_ankle_roll: 0.0797}
- beat: 0.375
  pose: {head_pan: 0.0182, head_tilt: -0.1873, l_shoulder_pitch: -0.1779, l_shoulder_roll: 0.1752, l_elbow: 0.4826, r_shoulder_pitch: -0.3059, r_shoulder_roll: -0.528, r_elbow: 1.2532, l_hip_yaw: -0.0444,
    l_hip_roll: 0.0282, l_hip_pitch: 0.0468, l_knee: 0.6487, l_ankle_pitch: 0.5507, l_ankle_roll: -0.0467, r_hip_yaw: -0.0378, r_hip_roll: -0.1001, r_hip_pitch: 0.4173, r_knee: 0.79, r_ankle_pitch: 0.3213,
    r_ankle_roll: 0.0819}
- beat: 0.5
  pose: {head_pan: 0.02, head_tilt: -0.1915, l_shoulder_pitch: -0.179, l_shoulder_roll: 0.1752, l_elbow: 0.464, r_shoulder_pitch: -0.261, r_shoulder_roll: -0.5085, r_elbow: 1.2174, l_hip_yaw: -0.0528, l_hip_roll: 0.024,
    l_hip_pitch: 0.0459, l_knee: 0.6484, l_ankle_pitch: 0.5492, l_ankle_roll: -0.0454, r_hip_yaw: -0.046, r_hip_roll: -0.1046, r_hip_pitch: 0.4146, r_knee: 0.7925, r_ankle_pitch: 0.3243, r_ankle_roll: 0.0833}
- beat: 0.625
  pose: {head_pan: 0.02, head_tilt: -0.1954, l_shoulder_pitch: -0.17, l_shoulder_roll: 0.1748, l_elbow: 0.4377, r_shoulder_pitch: -0.2244, r_shoulder_roll: -0.4848, r_elbow: 1.1753, l_hip_yaw: -0.0635,
    l_hip_roll: 0.0225, l_hip_pitch: 0.0458, l_knee: 0.6496, l_ankle_pitch: 0.5481, l_ankle_roll: -0.0452, r_hip_yaw: -0.0563, r_hip_roll: -0.1063, r_hip_pitch: 0.4104, r_knee: 0.7931, r_ankle_pitch: 0.3268,
    r_ankle_roll: 0.0837}
- beat: 0.75
  pose: {head_pan: 0.0187, head_tilt: -0.1983, l_shoulder_pitch: -0.1579, l_shoulder_roll: 0.1739, l_elbow: 0.4147, r_shoulder_pitch: -0.2006, r_shoulder_roll: -0.4602, r_elbow: 1.1349, l_hip_yaw: -0.0738,
    l_hip_roll: 0.0226, l_hip_pitch: 0.0461, l_knee: 0.6511, l_ankle_pitch: 0.5474, l_ankle_roll: -0.0456, r_hip_yaw: -0.0664, r_hip_roll: -0.1063, r_hip_pitch: 0.4061, r_knee: 0.7927, r_ankle_pitch: 0.3288,
    r_ankle_roll: 0.0836}
- beat: 0.875
  pose: {head_pan: 0.017, head_tilt: -0.2001, l_shoulder_pitch: -0.1504, l_shoulder_roll: 0.1732, l_elbow: 0.4022, r_shoulder_pitch: -0.1912, r_shoulder_roll: -0.4396, r_elbow: 1.1072, l_hip_yaw: -0.082,
    l_hip_roll: 0.0228, l_hip_pitch: 0.0462, l_knee: 0.6522, l_ankle_pitch: 0.547, l_ankle_roll: -0.0459, r_hip_yaw: -0.0743, r_hip_roll: -0.1063, r_hip_pitch: 0.4026, r_knee: 0.7925, r_ankle_pitch: 0.3306,
    r_ankle_roll: 0.0835}
- beat: 1
  pose: {head_pan: 0.0159, head_tilt: -0.2007, l_shoulder_pitch: -0.1497, l_shoulder_roll: 0.173, l_elbow: 0.4023, r_shoulder_pitch: -0.1963, r_shoulder_roll: -0.426, r_elbow: 1.0973, l_hip_yaw: -0.0879,
    l_hip_roll: 0.0224, l_hip_pitch: 0.046, l_knee: 0.6525, l_ankle_pitch: 0.5467, l_ankle_roll: -0.0459, r_hip_yaw: -0.0801, r_hip_roll: -0.1069, r_hip_pitch: 0.4002, r_knee: 0.7929, r_ankle_pitch: 0.3324,
    r_ankle_roll: 0.0836}
- beat: 1.125
  pose: {head_pan: 0.0153, head_tilt: -0.2007, l_shoulder_pitch: -0.1543, l_shoulder_roll: 0.1728, l_elbow: 0.4145, r_shoulder_pitch: -0.2173, r_shoulder_roll: -0.4216, r_elbow: 1.1094, l_hip_yaw: -0.0928,
    l_hip_roll: 0.0218, l_hip_pitch: 0.0459, l_knee: 0.6526, l_ankle_pitch: 0.5465, l_ankle_roll: -0.0458, r_hip_yaw: -0.085, r_hip_roll: -0.1077, r_hip_pitch: 0.3985, r_knee: 0.7932, r_ankle_pitch: 0.3342,
    r_ankle_roll: 0.0839}
- beat: 1.25
  pose: {head_pan: 0.0148, head_tilt: -0.2012, l_shoulder_pitch: -0.1626, l_shoulder_roll: 0.1719, l_elbow: 0.4349, r_shoulder_pitch: -0.2566, r_shoulder_roll: -0.4283, r_elbow: 1.1499, l_hip_yaw: -0.0981,
    l_hip_roll: 0.0215, l_hip_pitch: 0.0454, l_knee: 0.6527, l_ankle_pitch: 0.5467, l_ankle_roll: -0.0456, r_hip_yaw: -0.0902, r_hip_roll: -0.1081, r_hip_pitch: 0.3961, r_knee: 0.7934, r_ankle_pitch: 0.3363,
    r_ankle_roll: 0.0842}
- beat: 1.375
  pose: {head_pan: 0.0139, head_tilt: -0.2025, l_shoulder_pitch: -0.1747, l_shoulder_roll: 0.1704, l_elbow: 0.4619, r_shoulder_pitch: -0.3131, r_shoulder_roll: -0.4469, r_elbow: 1.218, l_hip_yaw: -0.1034,
    l_hip_roll: 0.0214, l_hip_pitch: 0.0444, l_knee: 0.6531, l_ankle_pitch: 0.5473, l_ankle_roll: -0.0454, r_hip_yaw: -0.0954, r_hip_roll: -0.1084, r_hip_pitch: 0.3932, r_knee: 0.7936, r_ankle_pitch: 0.3388,
    r_ankle_roll: 0.0847}
- beat: 1.5
  pose: {head_pan: 0.0129, head_tilt: -0.2031, l_shoulder_pitch: -0.1915, l_shoulder_roll: 0.1692, l_elbow: 0.4975, r_shoulder_pitch: -0.3804, r_shoulder_roll: -0.4754, r_elbow: 1.301, l_hip_yaw: -0.1072,
    l_hip_roll: 0.0214, l_hip_pitch: 0.0434, l_knee: 0.6532, l_ankle_pitch: 0.5482, l_ankle_roll: -0.045, r_hip_yaw: -0.0991, r_hip_roll: -0.1085, r_hip_pitch: 0.3908, r_knee: 0.7937, r_ankle_pitch: 0.341,
    r_ankle_roll: 0.0852}
- beat: 1.625
  pose: {head_pan: 0.0125, head_tilt: -0.2024, l_shoulder_pitch: -0.2136, l_shoulder_roll: 0.1681, l_elbow: 0.545, r_shoulder_pitch: -0.4516, r_shoulder_roll: -0.5082, r_elbow: 1.3834, l_hip_yaw: -0.1079,
    l_hip_roll: 0.0214, l_hip_pitch: 0.0426, l_knee: 0.6527, l_ankle_pitch: 0.549, l_ankle_roll: -0.0446, r_hip_yaw: -0.1, r_hip_roll: -0.1085, r_hip_pitch: 0.39, r_knee: 0.7939, r_ankle_pitch: 0.3424,
    r_ankle_roll: 0.0856}
- beat: 1.75
  pose: {head_pan: 0.0127, head_tilt: -0.2019, l_shoulder_pitch: -0.2375, l_shoulder_roll: 0.1664, l_elbow: 0.6033, r_shoulder_pitch: -0.5211, r_shoulder_roll: -0.5389, r_elbow: 1.4589, l_hip_yaw: -0.1061,
    l_hip_roll: 0.0208, l_hip_pitch: 0.0411, l_knee: 0.6518, l_ankle_pitch: 0.55, l_ankle_roll: -0.044, r_hip_yaw: -0.0981, r_hip_roll: -0.1091, r_hip_pitch: 0.39, r_knee: 0.7948, r_ankle_pitch: 0.3437,
    r_ankle_roll: 0.0861}
- beat: 1.875
  pose: {head_pan: 0.0135, head_tilt: -0.2026, l_shoulder_pitch: -0.2556, l_shoulder_roll: 0.1641, l_elbow: 0.6667, r_shoulder_pitch: -0.5806, r_shoulder_roll: -0.566, r_elbow: 1.5246, l_hip_yaw: -0.1023,
    l_hip_roll: 0.0188, l_hip_pitch: 0.0385, l_knee: 0.6502, l_ankle_pitch: 0.5508, l_ankle_roll: -0.043, r_hip_yaw: -0.0943, r_hip_roll: -0.1111, r_hip_pitch: 0.3906, r_knee: 0.7971, r_ankle_pitch: 0.3452,
    r_ankle_roll: 0.0871}
- beat: 2
  pose: {head_pan: 0.0148, head_tilt: -0.2033, l_shoulder_pitch: -0.2566, l_shoulder_roll: 0.1618, l_elbow: 0.7222, r_shoulder_pitch: -0.618, r_shoulder_roll: -0.5906, r_elbow: 1.5743, l_hip_yaw: -0.0964,
    l_hip_roll: 0.0153, l_hip_pitch: 0.036, l_knee: 0.6484, l_ankle_pitch: 0.551, l_ankle_roll: -0.0417, r_hip_yaw: -0.0884, r_hip_roll: -0.1144, r_hip_pitch: 0.3925, r_knee: 0.8, r_ankle_pitch: 0.3458,
    r_ankle_roll: 0.0883}
- beat: 2.125
  pose: {head_pan: 0.0165, head_tilt: -0.2019, l_shoulder_pitch: -0.2333, l_shoulder_roll: 0.1599, l_elbow: 0.7528, r_shoulder_pitch: -0.6231, r_shoulder_roll: -0.6128, r_elbow: 1.6018, l_hip_yaw: -0.0872,
    l_hip_roll: 0.0123, l_hip_pitch: 0.0349, l_knee: 0.6468, l_ankle_pitch: 0.5507, l_ankle_roll: -0.0405, r_hip_yaw: -0.0792, r_hip_roll: -0.1172, r_hip_pitch: 0.3965, r_knee: 0.802, r_ankle_pitch: 0.3439,
    r_ankle_roll: 0.0893}
- beat: 2.25
  pose: {head_pan: 0.0176, head_tilt: -0.1987, l_shoulder_pitch: -0.2008, l_shoulder_roll: 0.1577, l_elbow: 0.765, r_shoulder_pitch: -0.6026, r_shoulder_roll: -0.6299, r_elbow: 1.6101, l_hip_yaw: -0.0745,
    l_hip_roll: 0.0122, l_hip_pitch: 0.0343, l_knee: 0.6463, l_ankle_pitch: 0.5509, l_ankle_roll: -0.0404, r_hip_yaw: -0.0666, r_hip_roll: -0.117, r_hip_pitch: 0.401, r_knee: 0.8024, r_ankle_pitch: 0.3401,
    r_ankle_roll: 0.0891}
- beat: 2.375
  pose: {head_pan: 0.0179, head_tilt: -0.196, l_shoulder_pitch: -0.1755, l_shoulder_roll: 0.1551, l_elbow: 0.7791, r_shoulder_pitch: -0.5632, r_shoulder_roll: -0.6377, r_elbow: 1.5992, l_hip_yaw: -0.0595,
    l_hip_roll: 0.0152, l_hip_pitch: 0.0324, l_knee: 0.6468, l_ankle_pitch: 0.5527, l_ankle_roll: -0.0413, r_hip_yaw: -0.0515, r_hip_roll: -0.1137, r_hip_pitch: 0.4041, r_knee: 0.802, r_ankle_pitch: 0.3358,
    r_ankle_roll: 0.0878}
- beat: 2.5
  pose: {head_pan: 0.0177, head_tilt: -0.1951, l_shoulder_pitch: -0.1565, l_shoulder_roll: 0.1535, l_elbow: 0.8041, r_shoulder_pitch: -0.5037, r_shoulder_roll: -0.6303, r_elbow: 1.5667, l_hip_yaw: -0.0435,
    l_hip_roll: 0.02, l_hip_pitch: 0.0286, l_knee: 0.6479, l_ankle_pitch: 0.5555, l_ankle_roll: -0.043, r_hip_yaw: -0.0353, r_hip_roll: -0.1086, r_hip_pitch: 0.4056, r_knee: 0.8016, r_ankle_pitch: 0.3319,
    r_ankle_roll: 0.0859}
- beat: 2.625
  pose: {head_pan: 0.0176, head_tilt: -0.1955, l_shoulder_pitch: -0.1333, l_shoulder_roll: 0.1549, l_elbow: 0.8381, r_shoulder_pitch: -0.4252, r_shoulder_roll: -0.6015, r_elbow: 1.5177, l_hip_yaw: -0.0286,
    l_hip_roll: 0.0249, l_hip_pitch: 0.0247, l_knee: 0.6493, l_ankle_pitch: 0.5581, l_ankle_roll: -0.0449, r_hip_yaw: -0.02, r_hip_roll: -0.1035, r_hip_pitch: 0.4065, r_knee: 0.8014, r_ankle_pitch: 0.328,
    r_ankle_roll: 0.0837}
- beat: 2.75
  pose: {head_pan: 0.0174, head_tilt: -0.196, l_shoulder_pitch: -0.1063, l_shoulder_roll: 0.1573, l_elbow: 0.8798, r_shoulder_pitch: -0.3446, r_shoulder_roll: -0.5562, r_elbow: 1.4695, l_hip_yaw: -0.0165,
    l_hip_roll: 0.0291, l_hip_pitch: 0.0223, l_knee: 0.6507, l_ankle_pitch: 0.5596, l_ankle_roll: -0.0469, r_hip_yaw: -0.0076, r_hip_roll: -0.0991, r_hip_pitch: 0.4078, r_knee: 0.8008, r_ankle_pitch: 0.324,
    r_ankle_roll: 0.0816}
- beat: 2.875
  pose: {head_pan: 0.0169, head_tilt: -0.1967, l_shoulder_pitch: -0.0821, l_shoulder_roll: 0.1564, l_elbow: 0.9297, r_shoulder_pitch: -0.2743, r_shoulder_roll: -0.5032, r_elbow: 1.4304, l_hip_yaw: -0.0076,
    l_hip_roll: 0.0325, l_hip_pitch: 0.0216, l_knee: 0.6519, l_ankle_pitch: 0.5602, l_ankle_roll: -0.0487, r_hip_yaw: 0.0014, r_hip_roll: -0.0957, r_hip_pitch: 0.4094, r_knee: 0.7999, r_ankle_pitch: 0.3202,
    r_ankle_roll: 0.0798}
- beat: 3
  pose: {head_pan: 0.0162, head_tilt: -0.1982, l_shoulder_pitch: -0.06, l_shoulder_roll: 0.1508, l_elbow: 0.9839, r_shoulder_pitch: -0.2133, r_shoulder_roll: -0.4453, r_elbow: 1.3942, l_hip_yaw: -0.0015,
    l_hip_roll: 0.0351, l_hip_pitch: 0.022, l_knee: 0.653, l_ankle_pitch: 0.5602, l_ankle_roll: -0.0502, r_hip_yaw: 0.0076, r_hip_roll: -0.093, r_hip_pitch: 0.411, r_knee: 0.7988, r_ankle_pitch: 0.3167,
    r_ankle_roll: 0.0783}
- beat: 3.125
  pose: {head_pan: 0.0155, head_tilt: -0.2, l_shoulder_pitch: -0.0351, l_shoulder_roll: 0.1441, l_elbow: 1.0343, r_shoulder_pitch: -0.1559, r_shoulder_roll: -0.3805, r_elbow: 1.3486, l_hip_yaw: 0.0025,
    l_hip_roll: 0.0377, l_hip_pitch: 0.0233, l_knee: 0.6542, l_ankle_pitch: 0.5596, l_ankle_roll: -0.0518, r_hip_yaw: 0.0117, r_hip_roll: -0.0904, r_hip_pitch: 0.4125, r_knee: 0.7972, r_ankle_pitch: 0.3131,
    r_ankle_roll: 0.0766}
- beat: 3.25
  pose: {head_pan: 0.0148, head_tilt: -0.2009, l_shoulder_pitch: -0.0082, l_shoulder_roll: 0.1408, l_elbow: 1.0758, r_shoulder_pitch: -0.1062, r_shoulder_roll: -0.3141, r_elbow: 1.2965, l_hip_yaw: 0.0049,
    l_hip_roll: 0.0409, l_hip_pitch: 0.0255, l_knee: 0.6557, l_ankle_pitch: 0.5589, l_ankle_roll: -0.0538, r_hip_yaw: 0.014, r_hip_roll: -0.0872, r_hip_pitch: 0.4139, r_knee: 0.795, r_ankle_pitch: 0.3096,
    r_ankle_roll: 0.0746}
- beat: 3.375
  pose: {head_pan: 0.0141, head_tilt: -0.2011, l_shoulder_pitch: 0.0148, l_shoulder_roll: 0.1414, l_elbow: 1.1093, r_shoulder_pitch: -0.0719, r_shoulder_roll: -0.2571, r_elbow: 1.2535, l_hip_yaw: 0.0057,
    l_hip_roll: 0.0442, l_hip_pitch: 0.0283, l_knee: 0.6571, l_ankle_pitch: 0.5581, l_ankle_roll: -0.0558, r_hip_yaw: 0.0148, r_hip_roll: -0.0838, r_hip_pitch: 0.4152, r_knee: 0.7926, r_ankle_pitch: 0.3065,
    r_ankle_roll: 0.0726}
- beat: 3.5
  pose: {head_pan: 0.0134, head_tilt: -0.201, l_shoulder_pitch: 0.0304, l_shoulder_roll: 0.1458, l_elbow: 1.1391, r_shoulder_pitch: -0.0514, r_shoulder_roll: -0.2159, r_elbow: 1.2281, l_hip_yaw: 0.0054,
    l_hip_roll: 0.047, l_hip_pitch: 0.0312, l_knee: 0.6581, l_ankle_pitch: 0.5571, l_ankle_roll: -0.0574, r_hip_yaw: 0.0144, r_hip_roll: -0.081, r_hip_pitch: 0.4165, r_knee: 0.7903, r_ankle_pitch: 0.3039,
    r_ankle_roll: 0.0709}
- beat: 3.625
  pose: {head_pan: 0.0129, head_tilt: -0.2015, l_shoulder_pitch: 0.0372, l_shoulder_roll: 0.1554, l_elbow: 1.1696, r_shoulder_pitch: -0.0362, r_shoulder_roll: -0.1885, r_elbow: 1.2153, l_hip_yaw: 0.0052,
    l_hip_roll: 0.0491, l_hip_pitch: 0.0335, l_knee: 0.6588, l_ankle_pitch: 0.5564, l_ankle_roll: -0.0587, r_hip_yaw: 0.014, r_hip_roll: -0.0789, r_hip_pitch: 0.4176, r_knee: 0.7886, r_ankle_pitch: 0.302,
    r_ankle_roll: 0.0696}
- beat: 3.75
  pose: {head_pan: 0.0127, head_tilt: -0.2029, l_shoulder_pitch: 0.0359, l_shoulder_roll: 0.171, l_elbow: 1.2013, r_shoulder_pitch: -0.0236, r_shoulder_roll: -0.1692, r_elbow: 1.2084, l_hip_yaw: 0.0055,
    l_hip_roll: 0.0512, l_hip_pitch: 0.0343, l_knee: 0.6593, l_ankle_pitch: 0.5563, l_ankle_roll: -0.06, r_hip_yaw: 0.0143, r_hip_roll: -0.0767, r_hip_pitch: 0.4178, r_knee: 0.7878, r_ankle_pitch: 0.3011,
    r_ankle_roll: 0.0683}
- beat: 3.875
  pose: {head_pan: 0.0125, head_tilt: -0.205, l_shoulder_pitch: 0.0269, l_shoulder_roll: 0.1902, l_elbow: 1.2338, r_shoulder_pitch: -0.0192, r_shoulder_roll: -0.1576, r_elbow: 1.2098, l_hip_yaw: 0.0051,
    l_hip_roll: 0.0535, l_hip_pitch: 0.0339, l_knee: 0.6598, l_ankle_pitch: 0.5567, l_ankle_roll: -0.0613, r_hip_yaw: 0.014, r_hip_roll: -0.0745, r_hip_pitch: 0.417, r_knee: 0.7875, r_ankle_pitch: 0.3012,
    r_ankle_roll: 0.067}
- beat: 4
  pose: {head_pan: 0.012, head_tilt: -0.2073, l_shoulder_pitch: 0.0116, l_shoulder_roll: 0.2101, l_elbow: 1.2673, r_shoulder_pitch: -0.0253, r_shoulder_roll: -0.154, r_elbow: 1.2217, l_hip_yaw: 0.0033,
    l_hip_roll: 0.0555, l_hip_pitch: 0.0334, l_knee: 0.6601, l_ankle_pitch: 0.5572, l_ankle_roll: -0.0624, r_hip_yaw: 0.0122, r_hip_roll: -0.0724, r_hip_pitch: 0.4157, r_knee: 0.7873, r_ankle_pitch: 0.302,
    r_ankle_roll: 0.0659}
- beat: 4.125
  pose: {head_pan: 0.0116, head_tilt: -0.2102, l_shoulder_pitch: -0.0055, l_shoulder_roll: 0.2278, l_elbow: 1.3005, r_shoulder_pitch: -0.0391, r_shoulder_roll: -0.1557, r_elbow: 1.2421, l_hip_yaw: 0.0009,
    l_hip_roll: 0.0573, l_hip_pitch: 0.0338, l_knee: 0.6604, l_ankle_pitch: 0.5574, l_ankle_roll: -0.0632, r_hip_yaw: 0.0097, r_hip_roll: -0.0706, r_hip_pitch: 0.4148, r_knee: 0.7867, r_ankle_pitch: 0.3026,
    r_ankle_roll: 0.065}
- beat: 4.25
  pose: {head_pan: 0.0117, head_tilt: -0.2142, l_shoulder_pitch: -0.0204, l_shoulder_roll: 0.2425, l_elbow: 1.3311, r_shoulder_pitch: -0.0575, r_shoulder_roll: -0.1604, r_elbow: 1.269, l_hip_yaw: -0.0001,
    l_hip_roll: 0.0593, l_hip_pitch: 0.0347, l_knee: 0.6607, l_ankle_pitch: 0.5577, l_ankle_roll: -0.064, r_hip_yaw: 0.0087, r_hip_roll: -0.0686, r_hip_pitch: 0.4147, r_knee: 0.7855, r_ankle_pitch: 0.3025,
    r_ankle_roll: 0.0642}
- beat: 4.375
  pose: {head_pan: 0.0119, head_tilt: -0.2187, l_shoulder_pitch: -0.0347, l_shoulder_roll: 0.2547, l_elbow: 1.3602, r_shoulder_pitch: -0.0797, r_shoulder_roll: -0.1681, r_elbow: 1.3035, l_hip_yaw: 0.0003,
    l_hip_roll: 0.0617, l_hip_pitch: 0.0361, l_knee: 0.661, l_ankle_pitch: 0.558, l_ankle_roll: -0.0649, r_hip_yaw: 0.0089, r_hip_roll: -0.0662, r_hip_pitch: 0.4153, r_knee: 0.7839, r_ankle_pitch: 0.3017,
    r_ankle_roll: 0.0633}
- beat: 4.5
  pose: {head_pan: 0.0116, head_tilt: -0.2229, l_shoulder_pitch: -0.0519, l_shoulder_roll: 0.2641, l_elbow: 1.3911, r_shoulder_pitch: -0.1036, r_shoulder_roll: -0.1783, r_elbow: 1.3441, l_hip_yaw: 0.0003,
    l_hip_roll: 0.0642, l_hip_pitch: 0.0384, l_knee: 0.6614, l_ankle_pitch: 0.5582, l_ankle_roll: -0.0657, r_hip_yaw: 0.0086, r_hip_roll: -0.0637, r_hip_pitch: 0.4163, r_knee: 0.7817, r_ankle_pitch: 0.3005,
    r_ankle_roll: 0.0625}
- beat: 4.625
  pose: {head_pan: 0.0105, head_tilt: -0.2265, l_shoulder_pitch: -0.0724, l_shoulder_roll: 0.269, l_elbow: 1.4251, r_shoulder_pitch: -0.1248, r_shoulder_roll: -0.1896, r_elbow: 1.3852, l_hip_yaw: -0.0017,
    l_hip_roll: 0.0666, l_hip_pitch: 0.042, l_knee: 0.6622, l_ankle_pitch: 0.5578, l_ankle_roll: -0.0663, r_hip_yaw: 0.0063, r_hip_roll: -0.0613, r_hip_pitch: 0.4173, r_knee: 0.7787, r_ankle_pitch: 0.2991,
    r_ankle_roll: 0.0618}
- beat: 4.75
  pose: {head_pan: 0.0092, head_tilt: -0.2299, l_shoulder_pitch: -0.0917, l_shoulder_roll: 0.2698, l_elbow: 1.4602, r_shoulder_pitch: -0.1416, r_shoulder_roll: -0.2011, r_elbow: 1.4236, l_hip_yaw: -0.005,
    l_hip_roll: 0.0689, l_hip_pitch: 0.0464, l_knee: 0.6632, l_ankle_pitch: 0.5572, l_ankle_roll: -0.0669, r_hip_yaw: 0.0026, r_hip_roll: -0.059, r_hip_pitch: 0.4182, r_knee: 0.7752, r_ankle_pitch: 0.2975,
    r_ankle_roll: 0.0612}
- beat: 4.875
  pose: {head_pan: 0.0082, head_tilt: -0.233, l_shoulder_pitch: -0.1066, l_shoulder_roll: 0.2684, l_elbow: 1.4939, r_shoulder_pitch: -0.1557, r_shoulder_roll: -0.2127, r_elbow: 1.4606, l_hip_yaw: -0.0079,
    l_hip_roll: 0.0711, l_hip_pitch: 0.0506, l_knee: 0.6643, l_ankle_pitch: 0.5566, l_ankle_roll: -0.0674, r_hip_yaw: -0.0006, r_hip_roll: -0.0567, r_hip_pitch: 0.4191, r_knee: 0.7718, r_ankle_pitch: 0.2957,
    r_ankle_roll: 0.0606}
- beat: 5
  pose: {head_pan: 0.0077, head_tilt: -0.2362, l_shoulder_pitch: -0.1176, l_shoulder_roll: 0.2662, l_elbow: 1.5244, r_shoulder_pitch: -0.1695, r_shoulder_roll: -0.2242, r_elbow: 1.4979, l_hip_yaw: -0.0097,
    l_hip_roll: 0.0733, l_hip_pitch: 0.0539, l_knee: 0.6653, l_ankle_pitch: 0.5563, l_ankle_roll: -0.0679, r_hip_yaw: -0.0026, r_hip_roll: -0.0546, r_hip_pitch: 0.4198, r_knee: 0.7689, r_ankle_pitch: 0.2942,
    r_ankle_roll: 0.0601}
- beat: 5.125
  pose: {head_pan: 0.0081, head_tilt: -0.24, l_shoulder_pitch: -0.1268, l_shoulder_roll: 0.2637, l_elbow: 1.5496, r_shoulder_pitch: -0.1841, r_shoulder_roll: -0.2348, r_elbow: 1.5334, l_hip_yaw: -0.0098,
    l_hip_roll: 0.0751, l_hip_pitch: 0.0558, l_knee: 0.6659, l_ankle_pitch: 0.5564, l_ankle_roll: -0.0683, r_hip_yaw: -0.0029, r_hip_roll: -0.0527, r_hip_pitch: 0.4203, r_knee: 0.7669, r_ankle_pitch: 0.293,
    r_ankle_roll: 0.0597}
- beat: 5.25
  pose: {head_pan: 0.0091, head_tilt: -0.2446, l_shoulder_pitch: -0.1344, l_shoulder_roll: 0.2615, l_elbow: 1.5694, r_shoulder_pitch: -0.1991, r_shoulder_roll: -0.243, r_elbow: 1.5631, l_hip_yaw: -0.0089,
    l_hip_roll: 0.0766, l_hip_pitch: 0.0567, l_knee: 0.6663, l_ankle_pitch: 0.5568, l_ankle_roll: -0.0687, r_hip_yaw: -0.0021, r_hip_roll: -0.0513, r_hip_pitch: 0.4207, r_knee: 0.7657, r_ankle_pitch: 0.2922,
    r_ankle_roll: 0.0593}
- beat: 5.375
  pose: {head_pan: 0.0102, head_tilt: -0.2492, l_shoulder_pitch: -0.1394, l_shoulder_roll: 0.2606, l_elbow: 1.5846, r_shoulder_pitch: -0.2122, r_shoulder_roll: -0.2481, r_elbow: 1.5856, l_hip_yaw: -0.0078,
    l_hip_roll: 0.0777, l_hip_pitch: 0.0573, l_knee: 0.6665, l_ankle_pitch: 0.5571, l_ankle_roll: -0.069, r_hip_yaw: -0.0011, r_hip_roll: -0.0501, r_hip_pitch: 0.4212, r_knee: 0.7648, r_ankle_pitch: 0.2917,
    r_ankle_roll: 0.059}
- beat: 5.5
  pose: {head_pan: 0.0111, head_tilt: -0.2526, l_shoulder_pitch: -0.1415, l_shoulder_roll: 0.261, l_elbow: 1.5968, r_shoulder_pitch: -0.2218, r_shoulder_roll: -0.2498, r_elbow: 1.6013, l_hip_yaw: -0.0068,
    l_hip_roll: 0.0788, l_hip_pitch: 0.0582, l_knee: 0.6667, l_ankle_pitch: 0.5572, l_ankle_roll: -0.0693, r_hip_yaw: -0.0002, r_hip_roll: -0.049, r_hip_pitch: 0.4219, r_knee: 0.7639, r_ankle_pitch: 0.2908,
    r_ankle_roll: 0.0587}
- beat: 5.625
  pose: {head_pan: 0.0115, head_tilt: -0.2542, l_shoulder_pitch: -0.1423, l_shoulder_roll: 0.2621, l_elbow: 1.6079, r_shoulder_pitch: -0.2265, r_shoulder_roll: -0.2482, r_elbow: 1.6117, l_hip_yaw: -0.0055,
    l_hip_roll: 0.08, l_hip_pitch: 0.0599, l_knee: 0.6669, l_ankle_pitch: 0.5571, l_ankle_roll: -0.0698, r_hip_yaw: 0.0009, r_hip_roll: -0.0479, r_hip_pitch: 0.4232, r_knee: 0.7625, r_ankle_pitch: 0.2894,
    r_ankle_roll: 0.0582}
- beat: 5.75
  pose: {head_pan: 0.0116, head_tilt: -0.2545, l_shoulder_pitch: -0.1431, l_shoulder_roll: 0.2632, l_elbow: 1.6191, r_shoulder_pitch: -0.2268, r_shoulder_roll: -0.2442, r_elbow: 1.6182, l_hip_yaw: -0.0033,
    l_hip_roll: 0.0812, l_hip_pitch: 0.0618, l_knee: 0.6672, l_ankle_pitch: 0.5569, l_ankle_roll: -0.0703, r_hip_yaw: 0.0029, r_hip_roll: -0.0466, r_hip_pitch: 0.425, r_knee: 0.761, r_ankle_pitch: 0.2876,
    r_ankle_roll: 0.0577}
- beat: 5.875
  pose: {head_pan: 0.0116, head_tilt: -0.2544, l_shoulder_pitch: -0.1432, l_shoulder_roll: 0.264, l_elbow: 1.6293, r_shoulder_pitch: -0.2229, r_shoulder_roll: -0.2402, r_elbow: 1.6218, l_hip_yaw: -0.0004,
    l_hip_roll: 0.0825, l_hip_pitch: 0.0634, l_knee: 0.6674, l_ankle_pitch: 0.5568, l_ankle_roll: -0.0708, r_hip_yaw: 0.0057, r_hip_roll: -0.0454, r_hip_pitch: 0.4268, r_knee: 0.7596, r_ankle_pitch: 0.2857,
    r_ankle_roll: 0.0572}
- beat: 6
  pose: {head_pan: 0.0116, head_tilt: -0.2539, l_shoulder_pitch: -0.1413, l_shoulder_roll: 0.2647, l_elbow: 1.6363, r_shoulder_pitch: -0.2149, r_shoulder_roll: -0.2385, r_elbow: 1.6226, l_hip_yaw: 0.0027,
    l_hip_roll: 0.0834, l_hip_pitch: 0.0645, l_knee: 0.6676, l_ankle_pitch: 0.5568, l_ankle_roll: -0.0711, r_hip_yaw: 0.0086, r_hip_roll: -0.0444, r_hip_pitch: 0.4284, r_knee: 0.7585, r_ankle_pitch: 0.2839,
    r_ankle_roll: 0.0569}
- beat: 6.125
  pose: {head_pan: 0.0115, head_tilt: -0.2533, l_shoulder_pitch: -0.1363, l_shoulder_roll: 0.2658, l_elbow: 1.6393, r_shoulder_pitch: -0.203, r_shoulder_roll: -0.2406, r_elbow: 1.6213, l_hip_yaw: 0.0048,
    l_hip_roll: 0.0838, l_hip_pitch: 0.0657, l_knee: 0.6679, l_ankle_pitch: 0.5566, l_ankle_roll: -0.0712, r_hip_yaw: 0.0107, r_hip_roll: -0.044, r_hip_pitch: 0.4297, r_knee: 0.7575, r_ankle_pitch: 0.2824,
    r_ankle_roll: 0.0567}
- beat: 6.25
  pose: {head_pan: 0.0115, head_tilt: -0.2527, l_shoulder_pitch: -0.1297, l_shoulder_roll: 0.2677, l_elbow: 1.6405, r_shoulder_pitch: -0.1902, r_shoulder_roll: -0.245, r_elbow: 1.6197, l_hip_yaw: 0.0059,
    l_hip_roll: 0.0835, l_hip_pitch: 0.0669, l_knee: 0.6681, l_ankle_pitch: 0.5561, l_ankle_roll: -0.0711, r_hip_yaw: 0.0116, r_hip_roll: -0.0443, r_hip_pitch: 0.4309, r_knee: 0.7568, r_ankle_pitch: 0.2811,
    r_ankle_roll: 0.0569}
- beat: 6.375
  pose: {head_pan: 0.0117, head_tilt: -0.252, l_shoulder_pitch: -0.1242, l_shoulder_roll: 0.2694, l_elbow: 1.6417, r_shoulder_pitch: -0.1803, r_shoulder_roll: -0.249, r_elbow: 1.6195, l_hip_yaw: 0.0059,
    l_hip_roll: 0.0827, l_hip_pitch: 0.0682, l_knee: 0.668, l_ankle_pitch: 0.5554, l_ankle_roll: -0.0708, r_hip_yaw: 0.0116, r_hip_roll: -0.0451, r_hip_pitch: 0.4319, r_knee: 0.7564, r_ankle_pitch: 0.2802,
    r_ankle_roll: 0.0572}
- beat: 6.5
  pose: {head_pan: 0.012, head_tilt: -0.2512, l_shoulder_pitch: -0.1206, l_shoulder_roll: 0.2697, l_elbow: 1.6432, r_shoulder_pitch: -0.1744, r_shoulder_roll: -0.2511, r_elbow: 1.6207, l_hip_yaw: 0.005,
    l_hip_roll: 0.0815, l_hip_pitch: 0.0697, l_knee: 0.6678, l_ankle_pitch: 0.5545, l_ankle_roll: -0.0703, r_hip_yaw: 0.0105, r_hip_roll: -0.0463, r_hip_pitch: 0.433, r_knee: 0.7561, r_ankle_pitch: 0.2797,
    r_ankle_roll: 0.0576}
- beat: 6.625
  pose: {head_pan: 0.0121, head_tilt: -0.2503, l_shoulder_pitch: -0.1177, l_shoulder_roll: 0.2685, l_elbow: 1.644, r_shoulder_pitch: -0.1711, r_shoulder_roll: -0.2507, r_elbow: 1.6216, l_hip_yaw: 0.0034,
    l_hip_roll: 0.0801, l_hip_pitch: 0.0715, l_knee: 0.6675, l_ankle_pitch: 0.5534, l_ankle_roll: -0.0698, r_hip_yaw: 0.0088, r_hip_roll: -0.0477, r_hip_pitch: 0.4341, r_knee: 0.7559, r_ankle_pitch: 0.2793,
    r_ankle_roll: 0.0581}
- beat: 6.75
  pose: {head_pan: 0.0123, head_tilt: -0.2493, l_shoulder_pitch: -0.1143, l_shoulder_roll: 0.2672, l_elbow: 1.6442, r_shoulder_pitch: -0.1682, r_shoulder_roll: -0.2484, r_elbow: 1.6209, l_hip_yaw: 0.0017,
    l_hip_roll: 0.0787, l_hip_pitch: 0.0732, l_knee: 0.6671, l_ankle_pitch: 0.5523, l_ankle_roll: -0.0693, r_hip_yaw: 0.007, r_hip_roll: -0.0491, r_hip_pitch: 0.4352, r_knee: 0.7556, r_ankle_pitch: 0.2789,
    r_ankle_roll: 0.0585}
- beat: 6.875
  pose: {head_pan: 0.0124, head_tilt: -0.2489, l_shoulder_pitch: -0.1105, l_shoulder_roll: 0.2661, l_elbow: 1.6441, r_shoulder_pitch: -0.1663, r_shoulder_roll: -0.2453, r_elbow: 1.6192, l_hip_yaw: 0.0002,
    l_hip_roll: 0.0773, l_hip_pitch: 0.0747, l_knee: 0.6668, l_ankle_pitch: 0.5512, l_ankle_roll: -0.0689, r_hip_yaw: 0.0054, r_hip_roll: -0.0504, r_hip_pitch: 0.4362, r_knee: 0.7556, r_ankle_pitch: 0.2786,
    r_ankle_roll: 0.059}
- beat: 7
  pose: {head_pan: 0.0123, head_tilt: -0.2495, l_shoulder_pitch: -0.1065, l_shoulder_roll: 0.2646, l_elbow: 1.6436, r_shoulder_pitch: -0.1667, r_shoulder_roll: -0.2429, r_elbow: 1.6177, l_hip_yaw: -0.0012,
    l_hip_roll: 0.0759, l_hip_pitch: 0.0758, l_knee: 0.6664, l_ankle_pitch: 0.5504, l_ankle_roll: -0.0684, r_hip_yaw: 0.0039, r_hip_roll: -0.0518, r_hip_pitch: 0.437, r_knee: 0.7557, r_ankle_pitch: 0.2786,
    r_ankle_roll: 0.0594}
- beat: 7.125
  pose: {head_pan: 0.012, head_tilt: -0.2509, l_shoulder_pitch: -0.1016, l_shoulder_roll: 0.2625, l_elbow: 1.6419, r_shoulder_pitch: -0.1695, r_shoulder_roll: -0.2423, r_elbow: 1.6172, l_hip_yaw: -0.0026,
    l_hip_roll: 0.0744, l_hip_pitch: 0.0765, l_knee: 0.6659, l_ankle_pitch: 0.5496, l_ankle_roll: -0.0679, r_hip_yaw: 0.0025, r_hip_roll: -0.0533, r_hip_pitch: 0.4375, r_knee: 0.756, r_ankle_pitch: 0.2787,
    r_ankle_roll: 0.0599}
- beat: 7.25
  pose: {head_pan: 0.0116, head_tilt: -0.2524, l_shoulder_pitch: -0.0962, l_shoulder_roll: 0.2602, l_elbow: 1.639, r_shoulder_pitch: -0.1729, r_shoulder_roll: -0.2433, r_elbow: 1.6178, l_hip_yaw: -0.0034,
    l_hip_roll: 0.0727, l_hip_pitch: 0.0769, l_knee: 0.6654, l_ankle_pitch: 0.5489, l_ankle_roll: -0.0673, r_hip_yaw: 0.0016, r_hip_roll: -0.055, r_hip_pitch: 0.4382, r_knee: 0.7565, r_ankle_pitch: 0.2789,
    r_ankle_roll: 0.0605}
- beat: 7.375
  pose: {head_pan: 0.0111, head_tilt: -0.2534, l_shoulder_pitch: -0.0916, l_shoulder_roll: 0.258, l_elbow: 1.6361, r_shoulder_pitch: -0.1756, r_shoulder_roll: -0.2445, r_elbow: 1.6195, l_hip_yaw: -0.0037,
    l_hip_roll: 0.0713, l_hip_pitch: 0.0774, l_knee: 0.6648, l_ankle_pitch: 0.5483, l_ankle_roll: -0.0667, r_hip_yaw: 0.0013, r_hip_roll: -0.0564, r_hip_pitch: 0.4389, r_knee: 0.757, r_ankle_pitch: 0.279,
    r_ankle_roll: 0.0611}
- beat: 7.5
  pose: {head_pan: 0.0105, head_tilt: -0.2541, l_shoulder_pitch: -0.0884, l_shoulder_roll: 0.2558, l_elbow: 1.6339, r_shoulder_pitch: -0.1771, r_shoulder_roll: -0.2442, r_elbow: 1.6215, l_hip_yaw: -0.0038,
    l_hip_roll: 0.0703, l_hip_pitch: 0.0779, l_knee: 0.6645, l_ankle_pitch: 0.5479, l_ankle_roll: -0.0664, r_hip_yaw: 0.0012, r_hip_roll: -0.0574, r_hip_pitch: 0.4396, r_knee: 0.7571, r_ankle_pitch: 0.2789,
    r_ankle_roll: 0.0614}
- beat: 7.625
  pose: {head_pan: 0.0099, head_tilt: -0.2549, l_shoulder_pitch: -0.0868, l_shoulder_roll: 0.2537, l_elbow: 1.633, r_shoulder_pitch: -0.1771, r_shoulder_roll: -0.2418, r_elbow: 1.6224, l_hip_yaw: -0.0038,
    l_hip_roll: 0.07, l_hip_pitch: 0.0785, l_knee: 0.6644, l_ankle_pitch: 0.5476, l_ankle_roll: -0.0663, r_hip_yaw: 0.0011, r_hip_roll: -0.0576, r_hip_pitch: 0.4401, r_knee: 0.757, r_ankle_pitch: 0.2785,
    r_ankle_roll: 0.0615}
- beat: 7.75
  pose: {head_pan: 0.0093, head_tilt: -0.2556, l_shoulder_pitch: -0.0858, l_shoulder_roll: 0.2522, l_elbow: 1.6326, r_shoulder_pitch: -0.1752, r_shoulder_roll: -0.239, r_elbow: 1.6221, l_hip_yaw: -0.0037,
    l_hip_roll: 0.0702, l_hip_pitch: 0.0791, l_knee: 0.6645, l_ankle_pitch: 0.5474, l_ankle_roll: -0.0663, r_hip_yaw: 0.0012, r_hip_roll: -0.0575, r_hip_pitch: 0.4406, r_knee: 0.7566, r_ankle_pitch: 0.2781,
    r_ankle_roll: 0.0614}
- beat: 7.875
  pose: {head_pan: 0.0089, head_tilt: -0.2562, l_shoulder_pitch: -0.0843, l_shoulder_roll: 0.2516, l_elbow: 1.6319, r_shoulder_pitch: -0.1711, r_shoulder_roll: -0.2372, r_elbow: 1.621, l_hip_yaw: -0.0034,
    l_hip_roll: 0.0703, l_hip_pitch: 0.0797, l_knee: 0.6646, l_ankle_pitch: 0.5472, l_ankle_roll: -0.0664, r_hip_yaw: 0.0014, r_hip_roll: -0.0573, r_hip_pitch: 0.441, r_knee: 0.7562, r_ankle_pitch: 0.2775,
    r_ankle_roll: 0.0614}
- beat: 8
  pose: {head_pan: 0.0087, head_tilt: -0.2567, l_shoulder_pitch: -0.0817, l_shoulder_roll: 0.2517, l_elbow: 1.6305, r_shoulder_pitch: -0.1649, r_shoulder_roll: -0.2367, r_elbow: 1.6194, l_hip_yaw: -0.0032,
    l_hip_roll: 0.0704, l_hip_pitch: 0.0804, l_knee: 0.6648, l_ankle_pitch: 0.547, l_ankle_roll: -0.0664, r_hip_yaw: 0.0016, r_hip_roll: -0.0573, r_hip_pitch: 0.4415, r_knee: 0.7557, r_ankle_pitch: 0.2769,
    r_ankle_roll: 0.0613}
- beat: 8.125
  pose: {head_pan: 0.0089, head_tilt: -0.2572, l_shoulder_pitch: -0.0786, l_shoulder_roll: 0.2526, l_elbow: 1.6288, r_shoulder_pitch: -0.1579, r_shoulder_roll: -0.2366, r_elbow: 1.617, l_hip_yaw: -0.0033,
    l_hip_roll: 0.0703, l_hip_pitch: 0.0812, l_knee: 0.6649, l_ankle_pitch: 0.5467, l_ankle_roll: -0.0664, r_hip_yaw: 0.0015, r_hip_roll: -0.0573, r_hip_pitch: 0.4419, r_knee: 0.7553, r_ankle_pitch: 0.2764,
    r_ankle_roll: 0.0613}
- beat: 8.25
  pose: {head_pan: 0.0094, head_tilt: -0.2577, l_shoulder_pitch: -0.0764, l_shoulder_roll: 0.2541, l_elbow: 1.6277, r_shoulder_pitch: -0.1522, r_shoulder_roll: -0.2357, r_elbow: 1.6137, l_hip_yaw: -0.0032,
    l_hip_roll: 0.0699, l_hip_pitch: 0.0817, l_knee: 0.6648, l_ankle_pitch: 0.5463, l_ankle_roll: -0.0663, r_hip_yaw: 0.0015, r_hip_roll: -0.0578, r_hip_pitch: 0.4424, r_knee: 0.7552, r_ankle_pitch: 0.276,
    r_ankle_roll: 0.0614}
- beat: 8.375
  pose: {head_pan: 0.0104, head_tilt: -0.2585, l_shoulder_pitch: -0.076, l_shoulder_roll: 0.2558, l_elbow: 1.6275, r_shoulder_pitch: -0.1482, r_shoulder_roll: -0.2338, r_elbow: 1.6096, l_hip_yaw: -0.0024,
    l_hip_roll: 0.0692, l_hip_pitch: 0.0816, l_knee: 0.6644, l_ankle_pitch: 0.5461, l_ankle_roll: -0.0661, r_hip_yaw: 0.0023, r_hip_roll: -0.0585, r_hip_pitch: 0.443, r_knee: 0.7556, r_ankle_pitch: 0.2759,
    r_ankle_roll: 0.0616}
- beat: 8.5
  pose: {head_pan: 0.0114, head_tilt: -0.2595, l_shoulder_pitch: -0.0767, l_shoulder_roll: 0.2575, l_elbow: 1.6282, r_shoulder_pitch: -0.1454, r_shoulder_roll: -0.2317, r_elbow: 1.606, l_hip_yaw: -0.0011,
    l_hip_roll: 0.0684, l_hip_pitch: 0.0809, l_knee: 0.664, l_ankle_pitch: 0.5461, l_ankle_roll: -0.0659, r_hip_yaw: 0.0036, r_hip_roll: -0.0593, r_hip_pitch: 0.4434, r_knee: 0.7564, r_ankle_pitch: 0.2761,
    r_ankle_roll: 0.0618}
- beat: 8.625
  pose: {head_pan: 0.012, head_tilt: -0.2605, l_shoulder_pitch: -0.0779, l_shoulder_roll: 0.2592, l_elbow: 1.63, r_shoulder_pitch: -0.1443, r_shoulder_roll: -0.2302, r_elbow: 1.6057, l_hip_yaw: -0.0, l_hip_roll: 0.0679,
    l_hip_pitch: 0.08, l_knee: 0.6636, l_ankle_pitch: 0.5463, l_ankle_roll: -0.0658, r_hip_yaw: 0.0047, r_hip_roll: -0.0598, r_hip_pitch: 0.4434, r_knee: 0.7571, r_ankle_pitch: 0.2764, r_ankle_roll: 0.062}
- beat: 8.75
  pose: {head_pan: 0.0123, head_tilt: -0.2613, l_shoulder_pitch: -0.0793, l_shoulder_roll: 0.261, l_elbow: 1.6328, r_shoulder_pitch: -0.1445, r_shoulder_roll: -0.2299, r_elbow: 1.6095, l_hip_yaw: 0.0009,
    l_hip_roll: 0.0675, l_hip_pitch: 0.0791, l_knee: 0.6633, l_ankle_pitch: 0.5465, l_ankle_roll: -0.0657, r_hip_yaw: 0.0057, r_hip_roll: -0.0602, r_hip_pitch: 0.4433, r_knee: 0.7578, r_ankle_pitch: 0.2768,
    r_ankle_roll: 0.0621}
- beat: 8.875
  pose: {head_pan: 0.0126, head_tilt: -0.2618, l_shoulder_pitch: -0.0812, l_shoulder_roll: 0.2627, l_elbow: 1.6359, r_shoulder_pitch: -0.1455, r_shoulder_roll: -0.2303, r_elbow: 1.6156, l_hip_yaw: 0.002,
    l_hip_roll: 0.0671, l_hip_pitch: 0.0781, l_knee: 0.6629, l_ankle_pitch: 0.5468, l_ankle_roll: -0.0656, r_hip_yaw: 0.0068, r_hip_roll: -0.0606, r_hip_pitch: 0.4433, r_knee: 0.7586, r_ankle_pitch: 0.2772,
    r_ankle_roll: 0.0622}
- beat: 9
  pose: {head_pan: 0.0128, head_tilt: -0.2621, l_shoulder_pitch: -0.0833, l_shoulder_roll: 0.2644, l_elbow: 1.6388, r_shoulder_pitch: -0.1469, r_shoulder_roll: -0.2309, r_elbow: 1.6218, l_hip_yaw: 0.0031,
    l_hip_roll: 0.0667, l_hip_pitch: 0.0769, l_knee: 0.6626, l_ankle_pitch: 0.5471, l_ankle_roll: -0.0655, r_hip_yaw: 0.008, r_hip_roll: -0.061, r_hip_pitch: 0.4431, r_knee: 0.7594, r_ankle_pitch: 0.2777,
    r_ankle_roll: 0.0623}
- beat: 9.125
  pose: {head_pan: 0.0128, head_tilt: -0.2624, l_shoulder_pitch: -0.0843, l_shoulder_roll: 0.2663, l_elbow: 1.6407, r_shoulder_pitch: -0.1488, r_shoulder_roll: -0.2311, r_elbow: 1.6267, l_hip_yaw: 0.0036,
    l_hip_roll: 0.0663, l_hip_pitch: 0.0757, l_knee: 0.6623, l_ankle_pitch: 0.5474, l_ankle_roll: -0.0654, r_hip_yaw: 0.0086, r_hip_roll: -0.0614, r_hip_pitch: 0.4427, r_knee: 0.7602, r_ankle_pitch: 0.2784,
    r_ankle_roll: 0.0624}
- beat: 9.25
  pose: {head_pan: 0.0125, head_tilt: -0.2631, l_shoulder_pitch: -0.0836, l_shoulder_roll: 0.2684, l_elbow: 1.6409, r_shoulder_pitch: -0.1511, r_shoulder_roll: -0.2305, r_elbow: 1.6299, l_hip_yaw: 0.003,
    l_hip_roll: 0.066, l_hip_pitch: 0.0746, l_knee: 0.6621, l_ankle_pitch: 0.5476, l_ankle_roll: -0.0653, r_hip_yaw: 0.0081, r_hip_roll: -0.0618, r_hip_pitch: 0.4419, r_knee: 0.7611, r_ankle_pitch: 0.2793,
    r_ankle_roll: 0.0625}
- beat: 9.375
  pose: {head_pan: 0.0121, head_tilt: -0.264, l_shoulder_pitch: -0.0816, l_shoulder_roll: 0.2705, l_elbow: 1.6396, r_shoulder_pitch: -0.1536, r_shoulder_roll: -0.2295, r_elbow: 1.6322, l_hip_yaw: 0.0017,
    l_hip_roll: 0.0657, l_hip_pitch: 0.0735, l_knee: 0.662, l_ankle_pitch: 0.5478, l_ankle_roll: -0.0653, r_hip_yaw: 0.0069, r_hip_roll: -0.062, r_hip_pitch: 0.4408, r_knee: 0.7619, r_ankle_pitch: 0.2803,
    r_ankle_roll: 0.0625}
- beat: 9.5
  pose: {head_pan: 0.0117, head_tilt: -0.2648, l_shoulder_pitch: -0.0795, l_shoulder_roll: 0.2723, l_elbow: 1.6382, r_shoulder_pitch: -0.156, r_shoulder_roll: -0.2286, r_elbow: 1.6346, l_hip_yaw: 0.0004,
    l_hip_roll: 0.0656, l_hip_pitch: 0.0725, l_knee: 0.6621, l_ankle_pitch: 0.5479, l_ankle_roll: -0.0653, r_hip_yaw: 0.0057, r_hip_roll: -0.0621, r_hip_pitch: 0.4397, r_knee: 0.7625, r_ankle_pitch: 0.2813,
    r_ankle_roll: 0.0625}
- beat: 9.625
  pose: {head_pan: 0.0114, head_tilt: -0.2652, l_shoulder_pitch: -0.0787, l_shoulder_roll: 0.2738, l_elbow: 1.6386, r_shoulder_pitch: -0.1579, r_shoulder_roll: -0.2278, r_elbow: 1.6369, l_hip_yaw: -0.0005,
    l_hip_roll: 0.0655, l_hip_pitch: 0.0716, l_knee: 0.6621, l_ankle_pitch: 0.5482, l_ankle_roll: -0.0653, r_hip_yaw: 0.0049, r_hip_roll: -0.0622, r_hip_pitch: 0.4387, r_knee: 0.7631, r_ankle_pitch: 0.2821,
    r_ankle_roll: 0.0625}
- beat: 9.75
  pose: {head_pan: 0.0113, head_tilt: -0.2652, l_shoulder_pitch: -0.0792, l_shoulder_roll: 0.2749, l_elbow: 1.6411, r_shoulder_pitch: -0.1588, r_shoulder_roll: -0.2269, r_elbow: 1.6379, l_hip_yaw: -0.0005,
    l_hip_roll: 0.0654, l_hip_pitch: 0.0704, l_knee: 0.662, l_ankle_pitch: 0.5485, l_ankle_roll: -0.0653, r_hip_yaw: 0.005, r_hip_roll: -0.0624, r_hip_pitch: 0.438, r_knee: 0.7638, r_ankle_pitch: 0.2828,
    r_ankle_roll: 0.0626}
- beat: 9.875
  pose: {head_pan: 0.0114, head_tilt: -0.265, l_shoulder_pitch: -0.0804, l_shoulder_roll: 0.2759, l_elbow: 1.6446, r_shoulder_pitch: -0.1589, r_shoulder_roll: -0.2257, r_elbow: 1.6374, l_hip_yaw: 0.0001,
    l_hip_roll: 0.0652, l_hip_pitch: 0.0691, l_knee: 0.6617, l_ankle_pitch: 0.5489, l_ankle_roll: -0.0652, r_hip_yaw: 0.0057, r_hip_roll: -0.0626, r_hip_pitch: 0.4374, r_knee: 0.7647, r_ankle_pitch: 0.2835,
    r_ankle_roll: 0.0626}
- beat: 10
  pose: {head_pan: 0.0116, head_tilt: -0.2647, l_shoulder_pitch: -0.0813, l_shoulder_roll: 0.2766, l_elbow: 1.648, r_shoulder_pitch: -0.158, r_shoulder_roll: -0.2238, r_elbow: 1.636, l_hip_yaw: 0.001, l_hip_roll: 0.0649,
    l_hip_pitch: 0.0677, l_knee: 0.6615, l_ankle_pitch: 0.5493, l_ankle_roll: -0.0652, r_hip_yaw: 0.0067, r_hip_roll: -0.0629, r_hip_pitch: 0.437, r_knee: 0.7655, r_ankle_pitch: 0.2841, r_ankle_roll: 0.0627}
- beat: 10.125
  pose: {head_pan: 0.0119, head_tilt: -0.2645, l_shoulder_pitch: -0.0813, l_shoulder_roll: 0.2773, l_elbow: 1.6507, r_shoulder_pitch: -0.1551, r_shoulder_roll: -0.221, r_elbow: 1.6327, l_hip_yaw: 0.0019,
    l_hip_roll: 0.0646, l_hip_pitch: 0.0666, l_knee: 0.6613, l_ankle_pitch: 0.5496, l_ankle_roll: -0.0651, r_hip_yaw: 0.0076, r_hip_roll: -0.0632, r_hip_pitch: 0.4367, r_knee: 0.7663, r_ankle_pitch: 0.2845,
    r_ankle_roll: 0.0628}
- beat: 10.25
  pose: {head_pan: 0.0121, head_tilt: -0.2647, l_shoulder_pitch: -0.0805, l_shoulder_roll: 0.2781, l_elbow: 1.6522, r_shoulder_pitch: -0.1493, r_shoulder_roll: -0.217, r_elbow: 1.6263, l_hip_yaw: 0.0024,
    l_hip_roll: 0.0643, l_hip_pitch: 0.0656, l_knee: 0.6611, l_ankle_pitch: 0.5497, l_ankle_roll: -0.0651, r_hip_yaw: 0.0082, r_hip_roll: -0.0635, r_hip_pitch: 0.4363, r_knee: 0.767, r_ankle_pitch: 0.2849,
    r_ankle_roll: 0.0628}
- beat: 10.375
  pose: {head_pan: 0.0123, head_tilt: -0.2652, l_shoulder_pitch: -0.0798, l_shoulder_roll: 0.2789, l_elbow: 1.6528, r_shoulder_pitch: -0.1421, r_shoulder_roll: -0.2125, r_elbow: 1.6181, l_hip_yaw: 0.0027,
    l_hip_roll: 0.0639, l_hip_pitch: 0.0647, l_knee: 0.661, l_ankle_pitch: 0.5499, l_ankle_roll: -0.0651, r_hip_yaw: 0.0086, r_hip_roll: -0.0639, r_hip_pitch: 0.4359, r_knee: 0.7676, r_ankle_pitch: 0.2853,
    r_ankle_roll: 0.0629}
- beat: 10.5
  pose: {head_pan: 0.0125, head_tilt: -0.2659, l_shoulder_pitch: -0.0801, l_shoulder_roll: 0.2798, l_elbow: 1.6532, r_shoulder_pitch: -0.1366, r_shoulder_roll: -0.209, r_elbow: 1.6114, l_hip_yaw: 0.0025,
    l_hip_roll: 0.0636, l_hip_pitch: 0.0639, l_knee: 0.6609, l_ankle_pitch: 0.55, l_ankle_roll: -0.065, r_hip_yaw: 0.0085, r_hip_roll: -0.0642, r_hip_pitch: 0.4354, r_knee: 0.7683, r_ankle_pitch: 0.2858,
    r_ankle_roll: 0.0629}
- beat: 10.625
  pose: {head_pan: 0.0124, head_tilt: -0.2667, l_shoulder_pitch: -0.0821, l_shoulder_roll: 0.2805, l_elbow: 1.6538, r_shoulder_pitch: -0.1356, r_shoulder_roll: -0.208, r_elbow: 1.6089, l_hip_yaw: 0.0015,
    l_hip_roll: 0.0633, l_hip_pitch: 0.0631, l_knee: 0.6609, l_ankle_pitch: 0.5501, l_ankle_roll: -0.0649, r_hip_yaw: 0.0076, r_hip_roll: -0.0645, r_hip_pitch: 0.4346, r_knee: 0.7689, r_ankle_pitch: 0.2866,
    r_ankle_roll: 0.063}
- beat: 10.75
  pose: {head_pan: 0.0121, head_tilt: -0.2675, l_shoulder_pitch: -0.0852, l_shoulder_roll: 0.2809, l_elbow: 1.6549, r_shoulder_pitch: -0.1386, r_shoulder_roll: -0.2092, r_elbow: 1.6105, l_hip_yaw: 0.0,
    l_hip_roll: 0.0631, l_hip_pitch: 0.0623, l_knee: 0.6609, l_ankle_pitch: 0.5503, l_ankle_roll: -0.0648, r_hip_yaw: 0.0062, r_hip_roll: -0.0647, r_hip_pitch: 0.4336, r_knee: 0.7694, r_ankle_pitch: 0.2876,
    r_ankle_roll: 0.0631}
- beat: 10.875
  pose: {head_pan: 0.0117, head_tilt: -0.268, l_shoulder_pitch: -0.088, l_shoulder_roll: 0.2811, l_elbow: 1.6561, r_shoulder_pitch: -0.1432, r_shoulder_roll: -0.2117, r_elbow: 1.6148, l_hip_yaw: -0.0014,
    l_hip_roll: 0.0631, l_hip_pitch: 0.0617, l_knee: 0.6609, l_ankle_pitch: 0.5504, l_ankle_roll: -0.0648, r_hip_yaw: 0.0048, r_hip_roll: -0.0647, r_hip_pitch: 0.4326, r_knee: 0.7698, r_ankle_pitch: 0.2884,
    r_ankle_roll: 0.0631}
- beat: 11
  pose: {head_pan: 0.0113, head_tilt: -0.2683, l_shoulder_pitch: -0.0899, l_shoulder_roll: 0.2813, l_elbow: 1.6571, r_shoulder_pitch: -0.1481, r_shoulder_roll: -0.2147, r_elbow: 1.6204, l_hip_yaw: -0.0026,
    l_hip_roll: 0.0631, l_hip_pitch: 0.0614, l_knee: 0.661, l_ankle_pitch: 0.5505, l_ankle_roll: -0.0648, r_hip_yaw: 0.0037, r_hip_roll: -0.0647, r_hip_pitch: 0.4319, r_knee: 0.77, r_ankle_pitch: 0.289,
    r_ankle_roll: 0.0632}
- beat: 11.125
  pose: {head_pan: 0.0111, head_tilt: -0.2684, l_shoulder_pitch: -0.0906, l_shoulder_roll: 0.2814, l_elbow: 1.6579, r_shoulder_pitch: -0.1522, r_shoulder_roll: -0.2181, r_elbow: 1.6266, l_hip_yaw: -0.0033,
    l_hip_roll: 0.0631, l_hip_pitch: 0.0611, l_knee: 0.661, l_ankle_pitch: 0.5507, l_ankle_roll: -0.0647, r_hip_yaw: 0.003, r_hip_roll: -0.0647, r_hip_pitch: 0.4314, r_knee: 0.7701, r_ankle_pitch: 0.2894,
    r_ankle_roll: 0.0632}
- beat: 11.25
  pose: {head_pan: 0.0109, head_tilt: -0.2686, l_shoulder_pitch: -0.0906, l_shoulder_roll: 0.2815, l_elbow: 1.6584, r_shoulder_pitch: -0.1548, r_shoulder_roll: -0.2218, r_elbow: 1.632, l_hip_yaw: -0.0037,
    l_hip_roll: 0.063, l_hip_pitch: 0.0608, l_knee: 0.661, l_ankle_pitch: 0.5508, l_ankle_roll: -0.0647, r_hip_yaw: 0.0026, r_hip_roll: -0.0647, r_hip_pitch: 0.431, r_knee: 0.7702, r_ankle_pitch: 0.2897,
    r_ankle_roll: 0.0633}
- beat: 11.375
  pose: {head_pan: 0.0109, head_tilt: -0.2688, l_shoulder_pitch: -0.0902, l_shoulder_roll: 0.2817, l_elbow: 1.6588, r_shoulder_pitch: -0.1555, r_shoulder_roll: -0.2246, r_elbow: 1.6355, l_hip_yaw: -0.0039,
    l_hip_roll: 0.0629, l_hip_pitch: 0.0603, l_knee: 0.661, l_ankle_pitch: 0.5509, l_ankle_roll: -0.0646, r_hip_yaw: 0.0025, r_hip_roll: -0.0649, r_hip_pitch: 0.4307, r_knee: 0.7705, r_ankle_pitch: 0.29,
    r_ankle_roll: 0.0634}
- beat: 11.5
  pose: {head_pan: 0.0108, head_tilt: -0.269, l_shoulder_pitch: -0.0893, l_shoulder_roll: 0.2818, l_elbow: 1.6592, r_shoulder_pitch: -0.1551, r_shoulder_roll: -0.226, r_elbow: 1.6373, l_hip_yaw: -0.004,
    l_hip_roll: 0.0627, l_hip_pitch: 0.0598, l_knee: 0.661, l_ankle_pitch: 0.551, l_ankle_roll: -0.0645, r_hip_yaw: 0.0024, r_hip_roll: -0.0651, r_hip_pitch: 0.4303, r_knee: 0.7708, r_ankle_pitch: 0.2904,
    r_ankle_roll: 0.0635}
- beat: 11.625
  pose: {head_pan: 0.0109, head_tilt: -0.2691, l_shoulder_pitch: -0.0882, l_shoulder_roll: 0.282, l_elbow: 1.6595, r_shoulder_pitch: -0.1545, r_shoulder_roll: -0.226, r_elbow: 1.6391, l_hip_yaw: -0.0041,
    l_hip_roll: 0.0625, l_hip_pitch: 0.0594, l_knee: 0.6609, l_ankle_pitch: 0.5511, l_ankle_roll: -0.0644, r_hip_yaw: 0.0023, r_hip_roll: -0.0653, r_hip_pitch: 0.4301, r_knee: 0.7712, r_ankle_pitch: 0.2906,
    r_ankle_roll: 0.0635}
- beat: 11.75
  pose: {head_pan: 0.0108, head_tilt: -0.2692, l_shoulder_pitch: -0.0869, l_shoulder_roll: 0.2824, l_elbow: 1.6596, r_shoulder_pitch: -0.1538, r_shoulder_roll: -0.2256, r_elbow: 1.6417, l_hip_yaw: -0.0044,
    l_hip_roll: 0.0623, l_hip_pitch: 0.0592, l_knee: 0.6609, l_ankle_pitch: 0.551, l_ankle_roll: -0.0644, r_hip_yaw: 0.0021, r_hip_roll: -0.0655, r_hip_pitch: 0.4299, r_knee: 0.7714, r_ankle_pitch: 0.2908,
    r_ankle_roll: 0.0636}
- beat: 11.875
  pose: {head_pan: 0.0108, head_tilt: -0.2695, l_shoulder_pitch: -0.0859, l_shoulder_roll: 0.283, l_elbow: 1.6598, r_shoulder_pitch: -0.1526, r_shoulder_roll: -0.2251, r_elbow: 1.6457, l_hip_yaw: -0.0048,
    l_hip_roll: 0.0621, l_hip_pitch: 0.0591, l_knee: 0.6609, l_ankle_pitch: 0.551, l_ankle_roll: -0.0643, r_hip_yaw: 0.0017, r_hip_roll: -0.0657, r_hip_pitch: 0.4297, r_knee: 0.7715, r_ankle_pitch: 0.291,
    r_ankle_roll: 0.0636}
- beat: 12
  pose: {head_pan: 0.0106, head_tilt: -0.2698, l_shoulder_pitch: -0.0853, l_shoulder_roll: 0.2838, l_elbow: 1.6609, r_shoulder_pitch: -0.1513, r_shoulder_roll: -0.2242, r_elbow: 1.6519, l_hip_yaw: -0.0053,
    l_hip_roll: 0.0621, l_hip_pitch: 0.0591, l_knee: 0.661, l_ankle_pitch: 0.5509, l_ankle_roll: -0.0644, r_hip_yaw: 0.0012, r_hip_roll: -0.0657, r_hip_pitch: 0.4295, r_knee: 0.7716, r_ankle_pitch: 0.2911,
    r_ankle_roll: 0.0636}
- beat: 12.125
  pose: {head_pan: 0.0104, head_tilt: -0.2701, l_shoulder_pitch: -0.0848, l_shoulder_roll: 0.2848, l_elbow: 1.6649, r_shoulder_pitch: -0.1505, r_shoulder_roll: -0.2227, r_elbow: 1.6612, l_hip_yaw: -0.0056,
    l_hip_roll: 0.0622, l_hip_pitch: 0.059, l_knee: 0.661, l_ankle_pitch: 0.5509, l_ankle_roll: -0.0645, r_hip_yaw: 0.0009, r_hip_roll: -0.0656, r_hip_pitch: 0.4293, r_knee: 0.7716, r_ankle_pitch: 0.2912,
    r_ankle_roll: 0.0635}
- beat: 12.25
  pose: {head_pan: 0.0102, head_tilt: -0.2704, l_shoulder_pitch: -0.0836, l_shoulder_roll: 0.2861, l_elbow: 1.6732, r_shoulder_pitch: -0.1498, r_shoulder_roll: -0.221, r_elbow: 1.6725, l_hip_yaw: -0.0057,
    l_hip_roll: 0.0625, l_hip_pitch: 0.059, l_knee: 0.6611, l_ankle_pitch: 0.551, l_ankle_roll: -0.0646, r_hip_yaw: 0.0008, r_hip_roll: -0.0653, r_hip_pitch: 0.4292, r_knee: 0.7715, r_ankle_pitch: 0.2912,
    r_ankle_roll: 0.0634}
- beat: 12.375
  pose: {head_pan: 0.0099, head_tilt: -0.2708, l_shoulder_pitch: -0.082, l_shoulder_roll: 0.2876, l_elbow: 1.6862, r_shoulder_pitch: -0.1472, r_shoulder_roll: -0.2191, r_elbow: 1.6842, l_hip_yaw: -0.0057,
    l_hip_roll: 0.0627, l_hip_pitch: 0.0591, l_knee: 0.6612, l_ankle_pitch: 0.551, l_ankle_roll: -0.0647, r_hip_yaw: 0.0008, r_hip_roll: -0.0651, r_hip_pitch: 0.4291, r_knee: 0.7714, r_ankle_pitch: 0.2911,
    r_ankle_roll: 0.0632}
- beat: 12.5
  pose: {head_pan: 0.0096, head_tilt: -0.2713, l_shoulder_pitch: -0.0812, l_shoulder_roll: 0.2893, l_elbow: 1.7034, r_shoulder_pitch: -0.1411, r_shoulder_roll: -0.2178, r_elbow: 1.6959, l_hip_yaw: -0.0058,
    l_hip_roll: 0.0631, l_hip_pitch: 0.0593, l_knee: 0.6615, l_ankle_pitch: 0.551, l_ankle_roll: -0.0648, r_hip_yaw: 0.0007, r_hip_roll: -0.0647, r_hip_pitch: 0.4291, r_knee: 0.7711, r_ankle_pitch: 0.2908,
    r_ankle_roll: 0.0631}
- beat: 12.625
  pose: {head_pan: 0.0091, head_tilt: -0.2721, l_shoulder_pitch: -0.0816, l_shoulder_roll: 0.2912, l_elbow: 1.7243, r_shoulder_pitch: -0.1302, r_shoulder_roll: -0.2187, r_elbow: 1.7089, l_hip_yaw: -0.0062,
    l_hip_roll: 0.0634, l_hip_pitch: 0.0598, l_knee: 0.6618, l_ankle_pitch: 0.5508, l_ankle_roll: -0.065, r_hip_yaw: 0.0004, r_hip_roll: -0.0644, r_hip_pitch: 0.4291, r_knee: 0.7706, r_ankle_pitch: 0.2904,
    r_ankle_roll: 0.063}
- beat: 12.75
  pose: {head_pan: 0.0086, head_tilt: -0.2732, l_shoulder_pitch: -0.0817, l_shoulder_roll: 0.2937, l_elbow: 1.7487, r_shoulder_pitch: -0.1177, r_shoulder_roll: -0.2221, r_elbow: 1.728, l_hip_yaw: -0.0068,
    l_hip_roll: 0.0637, l_hip_pitch: 0.0605, l_knee: 0.6622, l_ankle_pitch: 0.5506, l_ankle_roll: -0.065, r_hip_yaw: -0.0003, r_hip_roll: -0.0641, r_hip_pitch: 0.429, r_knee: 0.77, r_ankle_pitch: 0.2899,
    r_ankle_roll: 0.0629}
- beat: 12.875
  pose: {head_pan: 0.0082, head_tilt: -0.2747, l_shoulder_pitch: -0.0807, l_shoulder_roll: 0.2969, l_elbow: 1.7778, r_shoulder_pitch: -0.1066, r_shoulder_roll: -0.226, r_elbow: 1.7572, l_hip_yaw: -0.0078,
    l_hip_roll: 0.0639, l_hip_pitch: 0.0612, l_knee: 0.6625, l_ankle_pitch: 0.5504, l_ankle_roll: -0.065, r_hip_yaw: -0.0013, r_hip_roll: -0.0639, r_hip_pitch: 0.429, r_knee: 0.7695, r_ankle_pitch: 0.2896,
    r_ankle_roll: 0.0629}
- beat: 13
  pose: {head_pan: 0.0079, head_tilt: -0.2766, l_shoulder_pitch: -0.0795, l_shoulder_roll: 0.3004, l_elbow: 1.8112, r_shoulder_pitch: -0.0968, r_shoulder_roll: -0.2285, r_elbow: 1.7936, l_hip_yaw: -0.0088,
    l_hip_roll: 0.0638, l_hip_pitch: 0.0618, l_knee: 0.6627, l_ankle_pitch: 0.5501, l_ankle_roll: -0.065, r_hip_yaw: -0.0023, r_hip_roll: -0.0639, r_hip_pitch: 0.4289, r_knee: 0.7692, r_ankle_pitch: 0.2895,
    r_ankle_roll: 0.0629}
- beat: 13.125
  pose: {head_pan: 0.008, head_tilt: -0.2786, l_shoulder_pitch: -0.079, l_shoulder_roll: 0.3038, l_elbow: 1.8459, r_shoulder_pitch: -0.0866, r_shoulder_roll: -0.2291, r_elbow: 1.8263, l_hip_yaw: -0.0094,
    l_hip_roll: 0.0635, l_hip_pitch: 0.062, l_knee: 0.6627, l_ankle_pitch: 0.5499, l_ankle_roll: -0.0649, r_hip_yaw: -0.0029, r_hip_roll: -0.0642, r_hip_pitch: 0.429, r_knee: 0.7692, r_ankle_pitch: 0.2895,
    r_ankle_roll: 0.063}
- beat: 13.25
  pose: {head_pan: 0.0083, head_tilt: -0.2805, l_shoulder_pitch: -0.0783, l_shoulder_roll: 0.3064, l_elbow: 1.8778, r_shoulder_pitch: -0.0772, r_shoulder_roll: -0.2291, r_elbow: 1.8484, l_hip_yaw: -0.0095,
    l_hip_roll: 0.0631, l_hip_pitch: 0.062, l_knee: 0.6625, l_ankle_pitch: 0.5497, l_ankle_roll: -0.0648, r_hip_yaw: -0.003, r_hip_roll: -0.0647, r_hip_pitch: 0.4291, r_knee: 0.7694, r_ankle_pitch: 0.2895,
    r_ankle_roll: 0.0631}
- beat: 13.375
  pose: {head_pan: 0.0087, head_tilt: -0.2824, l_shoulder_pitch: -0.0769, l_shoulder_roll: 0.3076, l_elbow: 1.9051, r_shoulder_pitch: -0.0711, r_shoulder_roll: -0.2293, r_elbow: 1.8643, l_hip_yaw: -0.0094,
    l_hip_roll: 0.0625, l_hip_pitch: 0.062, l_knee: 0.6624, l_ankle_pitch: 0.5496, l_ankle_roll: -0.0646, r_hip_yaw: -0.0029, r_hip_roll: -0.0652, r_hip_pitch: 0.4293, r_knee: 0.7697, r_ankle_pitch: 0.2896,
    r_ankle_roll: 0.0633}
- beat: 13.5
  pose: {head_pan: 0.0092, head_tilt: -0.2843, l_shoulder_pitch: -0.0758, l_shoulder_roll: 0.3074, l_elbow: 1.9279, r_shoulder_pitch: -0.0683, r_shoulder_roll: -0.23, r_elbow: 1.879, l_hip_yaw: -0.0094,
    l_hip_roll: 0.062, l_hip_pitch: 0.0618, l_knee: 0.6621, l_ankle_pitch: 0.5495, l_ankle_roll: -0.0644, r_hip_yaw: -0.0029, r_hip_roll: -0.0658, r_hip_pitch: 0.4294, r_knee: 0.77, r_ankle_pitch: 0.2898,
    r_ankle_roll: 0.0636}
- beat: 13.625
  pose: {head_pan: 0.0097, head_tilt: -0.2862, l_shoulder_pitch: -0.0763, l_shoulder_roll: 0.3059, l_elbow: 1.9464, r_shoulder_pitch: -0.0664, r_shoulder_roll: -0.2311, r_elbow: 1.8931, l_hip_yaw: -0.0093,
    l_hip_roll: 0.0613, l_hip_pitch: 0.0615, l_knee: 0.6619, l_ankle_pitch: 0.5495, l_ankle_roll: -0.0641, r_hip_yaw: -0.0028, r_hip_roll: -0.0665, r_hip_pitch: 0.4294, r_knee: 0.7704, r_ankle_pitch: 0.2901,
    r_ankle_roll: 0.0638}
- beat: 13.75
  pose: {head_pan: 0.0103, head_tilt: -0.2881, l_shoulder_pitch: -0.0772, l_shoulder_roll: 0.3041, l_elbow: 1.9612, r_shoulder_pitch: -0.0637, r_shoulder_roll: -0.2329, r_elbow: 1.9052, l_hip_yaw: -0.009,
    l_hip_roll: 0.0606, l_hip_pitch: 0.0613, l_knee: 0.6616, l_ankle_pitch: 0.5494, l_ankle_roll: -0.0638, r_hip_yaw: -0.0025, r_hip_roll: -0.0671, r_hip_pitch: 0.4297, r_knee: 0.7708, r_ankle_pitch: 0.2902,
    r_ankle_roll: 0.0641}
- beat: 13.875
  pose: {head_pan: 0.0109, head_tilt: -0.2895, l_shoulder_pitch: -0.077, l_shoulder_roll: 0.3029, l_elbow: 1.9726, r_shoulder_pitch: -0.059, r_shoulder_roll: -0.235, r_elbow: 1.916, l_hip_yaw: -0.0089,
    l_hip_roll: 0.0601, l_hip_pitch: 0.0616, l_knee: 0.6614, l_ankle_pitch: 0.5492, l_ankle_roll: -0.0636, r_hip_yaw: -0.0024, r_hip_roll: -0.0677, r_hip_pitch: 0.43, r_knee: 0.7709, r_ankle_pitch: 0.2901,
    r_ankle_roll: 0.0644}
- beat: 14
  pose: {head_pan: 0.011, head_tilt: -0.2905, l_shoulder_pitch: -0.0747, l_shoulder_roll: 0.3031, l_elbow: 1.981, r_shoulder_pitch: -0.052, r_shoulder_roll: -0.2364, r_elbow: 1.9258, l_hip_yaw: -0.0098,
    l_hip_roll: 0.0598, l_hip_pitch: 0.0626, l_knee: 0.6615, l_ankle_pitch: 0.5487, l_ankle_roll: -0.0635, r_hip_yaw: -0.0034, r_hip_roll: -0.068, r_hip_pitch: 0.4305, r_knee: 0.7704, r_ankle_pitch: 0.2897,
    r_ankle_roll: 0.0645}
- beat: 14.125
  pose: {head_pan: 0.0105, head_tilt: -0.2908, l_shoulder_pitch: -0.0695, l_shoulder_roll: 0.3048, l_elbow: 1.9871, r_shoulder_pitch: -0.0444, r_shoulder_roll: -0.2358, r_elbow: 1.9348, l_hip_yaw: -0.0124,
    l_hip_roll: 0.06, l_hip_pitch: 0.0646, l_knee: 0.6619, l_ankle_pitch: 0.5479, l_ankle_roll: -0.0636, r_hip_yaw: -0.0061, r_hip_roll: -0.0678, r_hip_pitch: 0.4308, r_knee: 0.7693, r_ankle_pitch: 0.2891,
    r_ankle_roll: 0.0644}
- beat: 14.25
  pose: {head_pan: 0.0095, head_tilt: -0.2908, l_shoulder_pitch: -0.062, l_shoulder_roll: 0.3072, l_elbow: 1.9921, r_shoulder_pitch: -0.037, r_shoulder_roll: -0.2329, r_elbow: 1.9422, l_hip_yaw: -0.0163,
    l_hip_roll: 0.0606, l_hip_pitch: 0.0673, l_knee: 0.6627, l_ankle_pitch: 0.5469, l_ankle_roll: -0.0638, r_hip_yaw: -0.0101, r_hip_roll: -0.0672, r_hip_pitch: 0.4308, r_knee: 0.7677, r_ankle_pitch: 0.2884,
    r_ankle_roll: 0.0641}
- beat: 14.375
  pose: {head_pan: 0.0083, head_tilt: -0.2911, l_shoulder_pitch: -0.0529, l_shoulder_roll: 0.3099, l_elbow: 1.9961, r_shoulder_pitch: -0.0222, r_shoulder_roll: -0.2244, r_elbow: 1.943, l_hip_yaw: -0.0208,
    l_hip_roll: 0.0614, l_hip_pitch: 0.0701, l_knee: 0.6636, l_ankle_pitch: 0.5457, l_ankle_roll: -0.0642, r_hip_yaw: -0.0147, r_hip_roll: -0.0664, r_hip_pitch: 0.4307, r_knee: 0.7661, r_ankle_pitch: 0.2876,
    r_ankle_roll: 0.0637}
- beat: 14.5
  pose: {head_pan: 0.0071, head_tilt: -0.2923, l_shoulder_pitch: -0.0429, l_shoulder_roll: 0.313, l_elbow: 1.9983, r_shoulder_pitch: 0.0067, r_shoulder_roll: -0.208, r_elbow: 1.9333, l_hip_yaw: -0.0255,
    l_hip_roll: 0.0623, l_hip_pitch: 0.0726, l_knee: 0.6647, l_ankle_pitch: 0.5446, l_ankle_roll: -0.0648, r_hip_yaw: -0.0194, r_hip_roll: -0.0655, r_hip_pitch: 0.4302, r_knee: 0.7645, r_ankle_pitch: 0.2868,
    r_ankle_roll: 0.0631}
- beat: 14.625
  pose: {head_pan: 0.0062, head_tilt: -0.2942, l_shoulder_pitch: -0.0337, l_shoulder_roll: 0.3162, l_elbow: 1.999, r_shoulder_pitch: 0.0389, r_shoulder_roll: -0.19, r_elbow: 1.9203, l_hip_yaw: -0.0295,
    l_hip_roll: 0.063, l_hip_pitch: 0.0743, l_knee: 0.6657, l_ankle_pitch: 0.5437, l_ankle_roll: -0.0653, r_hip_yaw: -0.0234, r_hip_roll: -0.0648, r_hip_pitch: 0.4295, r_knee: 0.7634, r_ankle_pitch: 0.2863,
    r_ankle_roll: 0.0626}
- beat: 14.75
  pose: {head_pan: 0.0058, head_tilt: -0.2963, l_shoulder_pitch: -0.0269, l_shoulder_roll: 0.3189, l_elbow: 2.0003, r_shoulder_pitch: 0.0536, r_shoulder_roll: -0.1816, r_elbow: 1.9167, l_hip_yaw: -0.032,
    l_hip_roll: 0.0633, l_hip_pitch: 0.0747, l_knee: 0.6662, l_ankle_pitch: 0.5433, l_ankle_roll: -0.0656, r_hip_yaw: -0.0259, r_hip_roll: -0.0645, r_hip_pitch: 0.4286, r_knee: 0.7632, r_ankle_pitch: 0.2864,
    r_ankle_roll: 0.0624}
- beat: 14.875
  pose: {head_pan: 0.0058, head_tilt: -0.2983, l_shoulder_pitch: -0.0228, l_shoulder_roll: 0.3211, l_elbow: 2.0028, r_shoulder_pitch: 0.0478, r_shoulder_roll: -0.1844, r_elbow: 1.9237, l_hip_yaw: -0.0331,
    l_hip_roll: 0.0632, l_hip_pitch: 0.074, l_knee: 0.6662, l_ankle_pitch: 0.5435, l_ankle_roll: -0.0655, r_hip_yaw: -0.0269, r_hip_roll: -0.0646, r_hip_pitch: 0.4277, r_knee: 0.7636, r_ankle_pitch: 0.2872,
    r_ankle_roll: 0.0624}
- beat: 15
  pose: {head_pan: 0.006, head_tilt: -0.3001, l_shoulder_pitch: -0.0206, l_shoulder_roll: 0.323, l_elbow: 2.0057, r_shoulder_pitch: 0.0275, r_shoulder_roll: -0.1942, r_elbow: 1.9368, l_hip_yaw: -0.0334,
    l_hip_roll: 0.063, l_hip_pitch: 0.0725, l_knee: 0.666, l_ankle_pitch: 0.5441, l_ankle_roll: -0.0654, r_hip_yaw: -0.027, r_hip_roll: -0.0648, r_hip_pitch: 0.4267, r_knee: 0.7644, r_ankle_pitch: 0.2883,
    r_ankle_roll: 0.0626}
- beat: 15.125
  pose: {head_pan: 0.0064, head_tilt: -0.3017, l_shoulder_pitch: -0.021, l_shoulder_roll: 0.3241, l_elbow: 2.0089, r_shoulder_pitch: -0.0036, r_shoulder_roll: -0.2082, r_elbow: 1.9542, l_hip_yaw: -0.0327,
    l_hip_roll: 0.0626, l_hip_pitch: 0.0705, l_knee: 0.6655, l_ankle_pitch: 0.5449, l_ankle_roll: -0.0651, r_hip_yaw: -0.0263, r_hip_roll: -0.0652, r_hip_pitch: 0.4257, r_knee: 0.7656, r_ankle_pitch: 0.2898,
    r_ankle_roll: 0.0629}
- beat: 15.25
  pose: {head_pan: 0.0072, head_tilt: -0.3031, l_shoulder_pitch: -0.024, l_shoulder_roll: 0.3244, l_elbow: 2.0129, r_shoulder_pitch: -0.0371, r_shoulder_roll: -0.2226, r_elbow: 1.9724, l_hip_yaw: -0.0309,
    l_hip_roll: 0.062, l_hip_pitch: 0.0679, l_knee: 0.6648, l_ankle_pitch: 0.546, l_ankle_roll: -0.0647, r_hip_yaw: -0.0244, r_hip_roll: -0.0658, r_hip_pitch: 0.425, r_knee: 0.7671, r_ankle_pitch: 0.2913,
    r_ankle_roll: 0.0633}
- beat: 15.375
  pose: {head_pan: 0.0083, head_tilt: -0.3042, l_shoulder_pitch: -0.0283, l_shoulder_roll: 0.324, l_elbow: 2.0175, r_shoulder_pitch: -0.0616, r_shoulder_roll: -0.233, r_elbow: 1.9855, l_hip_yaw: -0.0284,
    l_hip_roll: 0.0615, l_hip_pitch: 0.0656, l_knee: 0.664, l_ankle_pitch: 0.547, l_ankle_roll: -0.0644, r_hip_yaw: -0.0219, r_hip_roll: -0.0664, r_hip_pitch: 0.4246, r_knee: 0.7685, r_ankle_pitch: 0.2925,
    r_ankle_roll: 0.0636}
- beat: 15.5
  pose: {head_pan: 0.0092, head_tilt: -0.305, l_shoulder_pitch: -0.0322, l_shoulder_roll: 0.3231, l_elbow: 2.0217, r_shoulder_pitch: -0.0725, r_shoulder_roll: -0.2379, r_elbow: 1.9906, l_hip_yaw: -0.0261,
    l_hip_roll: 0.061, l_hip_pitch: 0.0638, l_knee: 0.6635, l_ankle_pitch: 0.5477, l_ankle_roll: -0.0641, r_hip_yaw: -0.0195, r_hip_roll: -0.0668, r_hip_pitch: 0.4244, r_knee: 0.7696, r_ankle_pitch: 0.2932,
    r_ankle_roll: 0.0639}
- beat: 15.625
  pose: {head_pan: 0.0101, head_tilt: -0.3053, l_shoulder_pitch: -0.0366, l_shoulder_roll: 0.3216, l_elbow: 2.0245, r_shoulder_pitch: -0.0748, r_shoulder_roll: -0.2404, r_elbow: 1.9906, l_hip_yaw: -0.024,
    l_hip_roll: 0.0606, l_hip_pitch: 0.0624, l_knee: 0.6631, l_ankle_pitch: 0.5482, l_ankle_roll: -0.0639, r_hip_yaw: -0.0173, r_hip_roll: -0.0672, r_hip_pitch: 0.4244, r_knee: 0.7705, r_ankle_pitch: 0.2936,
    r_ankle_roll: 0.064}
- beat: 15.75
  pose: {head_pan: 0.011, head_tilt: -0.3054, l_shoulder_pitch: -0.0449, l_shoulder_roll: 0.3188, l_elbow: 2.0244, r_shoulder_pitch: -0.0769, r_shoulder_roll: -0.2436, r_elbow: 1.988, l_hip_yaw: -0.0213,
    l_hip_roll: 0.0601, l_hip_pitch: 0.0606, l_knee: 0.6626, l_ankle_pitch: 0.5489, l_ankle_roll: -0.0637, r_hip_yaw: -0.0145, r_hip_roll: -0.0677, r_hip_pitch: 0.4244, r_knee: 0.7716, r_ankle_pitch: 0.294,
    r_ankle_roll: 0.0643}
- beat: 15.875
  pose: {head_pan: 0.012, head_tilt: -0.3055, l_shoulder_pitch: -0.0571, l_shoulder_roll: 0.315, l_elbow: 2.0182, r_shoulder_pitch: -0.0806, r_shoulder_roll: -0.2468, r_elbow: 1.9782, l_hip_yaw: -0.018,
    l_hip_roll: 0.0596, l_hip_pitch: 0.0584, l_knee: 0.6619, l_ankle_pitch: 0.5498, l_ankle_roll: -0.0634, r_hip_yaw: -0.0111, r_hip_roll: -0.0682, r_hip_pitch: 0.4244, r_knee: 0.7729, r_ankle_pitch: 0.2946,
    r_ankle_roll: 0.0646}
- beat: 16
  pose: {head_pan: 0.0127, head_tilt: -0.3052, l_shoulder_pitch: -0.0699, l_shoulder_roll: 0.3112, l_elbow: 2.0007, r_shoulder_pitch: -0.0845, r_shoulder_roll: -0.2476, r_elbow: 1.9534, l_hip_yaw: -0.015,
    l_hip_roll: 0.0594, l_hip_pitch: 0.0566, l_knee: 0.6615, l_ankle_pitch: 0.5505, l_ankle_roll: -0.0633, r_hip_yaw: -0.0081, r_hip_roll: -0.0685, r_hip_pitch: 0.4244, r_knee: 0.7739, r_ankle_pitch: 0.295,
    r_ankle_roll: 0.0647}
