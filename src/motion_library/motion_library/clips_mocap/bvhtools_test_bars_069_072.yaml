# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_069_072
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 69-72, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0182, head_tilt: 0.0291, l_shoulder_pitch: 0.7136, l_shoulder_roll: 0.0451, l_elbow: 1.3183, r_shoulder_pitch: 0.6876, r_shoulder_roll: -0.446, r_elbow: 1.9185, l_hip_yaw: 0.1276,
    l_hip_roll: 0.294, l_hip_pitch: 1.1877, l_knee: 0.291, l_ankle_pitch: -0.3759, l_ankle_roll: -0.1683, r_hip_yaw: 0.0329, r_hip_roll: 0.1285, r_hip_pitch: 0.8769, r_knee: 0.9042, r_ankle_pitch: 0.5281,
    r_ankle_roll: 0.0213}
- beat: 0.125
  pose: {head_pan: -0.0124, head_tilt: 0.0316, l_shoulder_pitch: 0.7163, l_shoulder_roll: 0.0446, l_elbow: 1.3227, r_shoulder_pitch: 0.667, r_shoulder_roll: -0.4419, r_elbow: 1.9184, l_hip_yaw: 0.1299,
    l_hip_roll: 0.2917, l_hip_pitch: 1.192, l_knee: 0.2892, l_ankle_pitch: -0.378, l_ankle_roll: -0.1676, r_hip_yaw: 0.0346, r_hip_roll: 0.1266, r_hip_pitch: 0.8842, r_knee: 0.9069, r_ankle_pitch: 0.5276,
    r_ankle_roll: 0.022}
- beat: 0.25
  pose: {head_pan: -0.0049, head_tilt: 0.0353, l_shoulder_pitch: 0.7235, l_shoulder_roll: 0.0448, l_elbow: 1.3285, r_shoulder_pitch: 0.6384, r_shoulder_roll: -0.4345, r_elbow: 1.9166, l_hip_yaw: 0.1334,
    l_hip_roll: 0.2875, l_hip_pitch: 1.199, l_knee: 0.2861, l_ankle_pitch: -0.3817, l_ankle_roll: -0.1663, r_hip_yaw: 0.0371, r_hip_roll: 0.1229, r_hip_pitch: 0.8966, r_knee: 0.9121, r_ankle_pitch: 0.5269,
    r_ankle_roll: 0.0233}
- beat: 0.375
  pose: {head_pan: -0.0004, head_tilt: 0.0403, l_shoulder_pitch: 0.7371, l_shoulder_roll: 0.0474, l_elbow: 1.3334, r_shoulder_pitch: 0.6075, r_shoulder_roll: -0.4209, r_elbow: 1.9077, l_hip_yaw: 0.1386,
    l_hip_roll: 0.2825, l_hip_pitch: 1.2087, l_knee: 0.2819, l_ankle_pitch: -0.3869, l_ankle_roll: -0.1649, r_hip_yaw: 0.0408, r_hip_roll: 0.1186, r_hip_pitch: 0.9135, r_knee: 0.919, r_ankle_pitch: 0.5257,
    r_ankle_roll: 0.0249}
- beat: 0.5
  pose: {head_pan: -0.0064, head_tilt: 0.0429, l_shoulder_pitch: 0.7523, l_shoulder_roll: 0.0589, l_elbow: 1.3329, r_shoulder_pitch: 0.5907, r_shoulder_roll: -0.399, r_elbow: 1.8893, l_hip_yaw: 0.1474,
    l_hip_roll: 0.2828, l_hip_pitch: 1.2161, l_knee: 0.2793, l_ankle_pitch: -0.3902, l_ankle_roll: -0.1657, r_hip_yaw: 0.0483, r_hip_roll: 0.1193, r_hip_pitch: 0.9238, r_knee: 0.9186, r_ankle_pitch: 0.5215,
    r_ankle_roll: 0.0244}
- beat: 0.625
  pose: {head_pan: -0.0168, head_tilt: 0.0413, l_shoulder_pitch: 0.7717, l_shoulder_roll: 0.0906, l_elbow: 1.3189, r_shoulder_pitch: 0.5993, r_shoulder_roll: -0.3733, r_elbow: 1.8755, l_hip_yaw: 0.1599,
    l_hip_roll: 0.2862, l_hip_pitch: 1.2206, l_knee: 0.2785, l_ankle_pitch: -0.3912, l_ankle_roll: -0.168, r_hip_yaw: 0.0598, r_hip_roll: 0.1226, r_hip_pitch: 0.928, r_knee: 0.9122, r_ankle_pitch: 0.5146,
    r_ankle_roll: 0.0226}
- beat: 0.75
  pose: {head_pan: -0.0202, head_tilt: 0.0409, l_shoulder_pitch: 0.7956, l_shoulder_roll: 0.1269, l_elbow: 1.2926, r_shoulder_pitch: 0.6159, r_shoulder_roll: -0.3496, r_elbow: 1.8707, l_hip_yaw: 0.1679,
    l_hip_roll: 0.2859, l_hip_pitch: 1.2249, l_knee: 0.2772, l_ankle_pitch: -0.3932, l_ankle_roll: -0.1691, r_hip_yaw: 0.0671, r_hip_roll: 0.1224, r_hip_pitch: 0.935, r_knee: 0.9122, r_ankle_pitch: 0.5111,
    r_ankle_roll: 0.0218}
- beat: 0.875
  pose: {head_pan: -0.02, head_tilt: 0.0417, l_shoulder_pitch: 0.8115, l_shoulder_roll: 0.1496, l_elbow: 1.2724, r_shoulder_pitch: 0.6271, r_shoulder_roll: -0.3328, r_elbow: 1.8674, l_hip_yaw: 0.1711, l_hip_roll: 0.2844,
    l_hip_pitch: 1.2284, l_knee: 0.2757, l_ankle_pitch: -0.3954, l_ankle_roll: -0.1693, r_hip_yaw: 0.0698, r_hip_roll: 0.1211, r_hip_pitch: 0.942, r_knee: 0.9156, r_ankle_pitch: 0.5105, r_ankle_roll: 0.0217}
- beat: 1
  pose: {head_pan: -0.0194, head_tilt: 0.0427, l_shoulder_pitch: 0.8195, l_shoulder_roll: 0.1614, l_elbow: 1.261, r_shoulder_pitch: 0.6347, r_shoulder_roll: -0.3223, r_elbow: 1.864, l_hip_yaw: 0.1725, l_hip_roll: 0.2829,
    l_hip_pitch: 1.2311, l_knee: 0.2744, l_ankle_pitch: -0.3972, l_ankle_roll: -0.1693, r_hip_yaw: 0.0708, r_hip_roll: 0.1198, r_hip_pitch: 0.9473, r_knee: 0.9188, r_ankle_pitch: 0.5105, r_ankle_roll: 0.0219}
- beat: 1.125
  pose: {head_pan: -0.0186, head_tilt: 0.044, l_shoulder_pitch: 0.8266, l_shoulder_roll: 0.1722, l_elbow: 1.2503, r_shoulder_pitch: 0.6432, r_shoulder_roll: -0.3117, r_elbow: 1.8596, l_hip_yaw: 0.1738,
    l_hip_roll: 0.2813, l_hip_pitch: 1.2341, l_knee: 0.2731, l_ankle_pitch: -0.3992, l_ankle_roll: -0.1691, r_hip_yaw: 0.0716, r_hip_roll: 0.1183, r_hip_pitch: 0.9533, r_knee: 0.9225, r_ankle_pitch: 0.5106,
    r_ankle_roll: 0.0221}
- beat: 1.25
  pose: {head_pan: -0.0169, head_tilt: 0.0464, l_shoulder_pitch: 0.8345, l_shoulder_roll: 0.187, l_elbow: 1.235, r_shoulder_pitch: 0.6603, r_shoulder_roll: -0.2933, r_elbow: 1.8483, l_hip_yaw: 0.1758, l_hip_roll: 0.2781,
    l_hip_pitch: 1.2399, l_knee: 0.2704, l_ankle_pitch: -0.403, l_ankle_roll: -0.1687, r_hip_yaw: 0.0728, r_hip_roll: 0.1155, r_hip_pitch: 0.9646, r_knee: 0.9294, r_ankle_pitch: 0.511, r_ankle_roll: 0.0227}
- beat: 1.375
  pose: {head_pan: -0.0146, head_tilt: 0.0487, l_shoulder_pitch: 0.8389, l_shoulder_roll: 0.2039, l_elbow: 1.2135, r_shoulder_pitch: 0.6886, r_shoulder_roll: -0.2647, r_elbow: 1.8261, l_hip_yaw: 0.1782,
    l_hip_roll: 0.2746, l_hip_pitch: 1.2484, l_knee: 0.2665, l_ankle_pitch: -0.4086, l_ankle_roll: -0.1684, r_hip_yaw: 0.074, r_hip_roll: 0.1124, r_hip_pitch: 0.9806, r_knee: 0.9392, r_ankle_pitch: 0.5118,
    r_ankle_roll: 0.0232}
- beat: 1.5
  pose: {head_pan: -0.0125, head_tilt: 0.0474, l_shoulder_pitch: 0.8322, l_shoulder_roll: 0.216, l_elbow: 1.1869, r_shoulder_pitch: 0.7081, r_shoulder_roll: -0.2353, r_elbow: 1.812, l_hip_yaw: 0.1764, l_hip_roll: 0.2768,
    l_hip_pitch: 1.2525, l_knee: 0.2641, l_ankle_pitch: -0.4119, l_ankle_roll: -0.1702, r_hip_yaw: 0.0715, r_hip_roll: 0.1147, r_hip_pitch: 0.9875, r_knee: 0.9461, r_ankle_pitch: 0.5145, r_ankle_roll: 0.0216}
- beat: 1.625
  pose: {head_pan: -0.0088, head_tilt: 0.0455, l_shoulder_pitch: 0.8153, l_shoulder_roll: 0.219, l_elbow: 1.1671, r_shoulder_pitch: 0.7036, r_shoulder_roll: -0.2197, r_elbow: 1.8208, l_hip_yaw: 0.1656,
    l_hip_roll: 0.2828, l_hip_pitch: 1.2481, l_knee: 0.2648, l_ankle_pitch: -0.4109, l_ankle_roll: -0.1728, r_hip_yaw: 0.0614, r_hip_roll: 0.1203, r_hip_pitch: 0.9802, r_knee: 0.9503, r_ankle_pitch: 0.5215,
    r_ankle_roll: 0.019}
- beat: 1.75
  pose: {head_pan: -0.0042, head_tilt: 0.0449, l_shoulder_pitch: 0.7951, l_shoulder_roll: 0.2135, l_elbow: 1.1627, r_shoulder_pitch: 0.6915, r_shoulder_roll: -0.2169, r_elbow: 1.8318, l_hip_yaw: 0.1513,
    l_hip_roll: 0.2842, l_hip_pitch: 1.2405, l_knee: 0.2665, l_ankle_pitch: -0.4083, l_ankle_roll: -0.1732, r_hip_yaw: 0.0484, r_hip_roll: 0.1214, r_hip_pitch: 0.9702, r_knee: 0.9554, r_ankle_pitch: 0.5299,
    r_ankle_roll: 0.0183}
- beat: 1.875
  pose: {head_pan: -0.0016, head_tilt: 0.0451, l_shoulder_pitch: 0.7799, l_shoulder_roll: 0.2066, l_elbow: 1.1653, r_shoulder_pitch: 0.6856, r_shoulder_roll: -0.2174, r_elbow: 1.8372, l_hip_yaw: 0.1422,
    l_hip_roll: 0.2826, l_hip_pitch: 1.2354, l_knee: 0.2677, l_ankle_pitch: -0.4065, l_ankle_roll: -0.1722, r_hip_yaw: 0.0403, r_hip_roll: 0.1196, r_hip_pitch: 0.9645, r_knee: 0.959, r_ankle_pitch: 0.5351,
    r_ankle_roll: 0.0189}
- beat: 2
  pose: {head_pan: -0.0008, head_tilt: 0.0454, l_shoulder_pitch: 0.7704, l_shoulder_roll: 0.2018, l_elbow: 1.1682, r_shoulder_pitch: 0.6834, r_shoulder_roll: -0.2177, r_elbow: 1.8401, l_hip_yaw: 0.1377,
    l_hip_roll: 0.2809, l_hip_pitch: 1.2327, l_knee: 0.2684, l_ankle_pitch: -0.4055, l_ankle_roll: -0.1714, r_hip_yaw: 0.0362, r_hip_roll: 0.1179, r_hip_pitch: 0.9618, r_knee: 0.9609, r_ankle_pitch: 0.5377,
    r_ankle_roll: 0.0195}
- beat: 2.125
  pose: {head_pan: -0.0004, head_tilt: 0.046, l_shoulder_pitch: 0.7607, l_shoulder_roll: 0.1967, l_elbow: 1.1719, r_shoulder_pitch: 0.682, r_shoulder_roll: -0.2179, r_elbow: 1.8429, l_hip_yaw: 0.1338, l_hip_roll: 0.2789,
    l_hip_pitch: 1.2304, l_knee: 0.2689, l_ankle_pitch: -0.4046, l_ankle_roll: -0.1704, r_hip_yaw: 0.0328, r_hip_roll: 0.116, r_hip_pitch: 0.9596, r_knee: 0.9625, r_ankle_pitch: 0.5398, r_ankle_roll: 0.0202}
- beat: 2.25
  pose: {head_pan: -0.0019, head_tilt: 0.0476, l_shoulder_pitch: 0.7456, l_shoulder_roll: 0.1881, l_elbow: 1.1781, r_shoulder_pitch: 0.6805, r_shoulder_roll: -0.2169, r_elbow: 1.8489, l_hip_yaw: 0.1299,
    l_hip_roll: 0.2757, l_hip_pitch: 1.2277, l_knee: 0.2696, l_ankle_pitch: -0.4034, l_ankle_roll: -0.1689, r_hip_yaw: 0.0294, r_hip_roll: 0.1128, r_hip_pitch: 0.9574, r_knee: 0.964, r_ankle_pitch: 0.5418,
    r_ankle_roll: 0.0215}
- beat: 2.375
  pose: {head_pan: -0.0077, head_tilt: 0.0516, l_shoulder_pitch: 0.7289, l_shoulder_roll: 0.1778, l_elbow: 1.182, r_shoulder_pitch: 0.6758, r_shoulder_roll: -0.2141, r_elbow: 1.8611, l_hip_yaw: 0.1281,
    l_hip_roll: 0.2719, l_hip_pitch: 1.2269, l_knee: 0.2698, l_ankle_pitch: -0.4028, l_ankle_roll: -0.1671, r_hip_yaw: 0.0279, r_hip_roll: 0.1092, r_hip_pitch: 0.9576, r_knee: 0.9652, r_ankle_pitch: 0.5428,
    r_ankle_roll: 0.023}
- beat: 2.5
  pose: {head_pan: -0.0155, head_tilt: 0.0563, l_shoulder_pitch: 0.7263, l_shoulder_roll: 0.1739, l_elbow: 1.171, r_shoulder_pitch: 0.6647, r_shoulder_roll: -0.2138, r_elbow: 1.8751, l_hip_yaw: 0.1292,
    l_hip_roll: 0.2681, l_hip_pitch: 1.2333, l_knee: 0.2675, l_ankle_pitch: -0.406, l_ankle_roll: -0.1658, r_hip_yaw: 0.0281, r_hip_roll: 0.1059, r_hip_pitch: 0.9687, r_knee: 0.9709, r_ankle_pitch: 0.5431,
    r_ankle_roll: 0.0243}
- beat: 2.625
  pose: {head_pan: -0.0219, head_tilt: 0.0588, l_shoulder_pitch: 0.7392, l_shoulder_roll: 0.1724, l_elbow: 1.1549, r_shoulder_pitch: 0.6584, r_shoulder_roll: -0.2144, r_elbow: 1.8777, l_hip_yaw: 0.1344,
    l_hip_roll: 0.2635, l_hip_pitch: 1.248, l_knee: 0.2621, l_ankle_pitch: -0.4138, l_ankle_roll: -0.1647, r_hip_yaw: 0.0312, r_hip_roll: 0.1022, r_hip_pitch: 0.9924, r_knee: 0.9814, r_ankle_pitch: 0.5421,
    r_ankle_roll: 0.0259}
- beat: 2.75
  pose: {head_pan: -0.0279, head_tilt: 0.0604, l_shoulder_pitch: 0.7515, l_shoulder_roll: 0.1685, l_elbow: 1.1496, r_shoulder_pitch: 0.6602, r_shoulder_roll: -0.2128, r_elbow: 1.8751, l_hip_yaw: 0.1435,
    l_hip_roll: 0.2594, l_hip_pitch: 1.2629, l_knee: 0.257, l_ankle_pitch: -0.4213, l_ankle_roll: -0.1636, r_hip_yaw: 0.038, r_hip_roll: 0.099, r_hip_pitch: 1.0156, r_knee: 0.9882, r_ankle_pitch: 0.5384,
    r_ankle_roll: 0.0274}
- beat: 2.875
  pose: {head_pan: -0.034, head_tilt: 0.0603, l_shoulder_pitch: 0.7559, l_shoulder_roll: 0.1646, l_elbow: 1.1499, r_shoulder_pitch: 0.6621, r_shoulder_roll: -0.2112, r_elbow: 1.8743, l_hip_yaw: 0.151, l_hip_roll: 0.2576,
    l_hip_pitch: 1.2716, l_knee: 0.2542, l_ankle_pitch: -0.4252, l_ankle_roll: -0.1632, r_hip_yaw: 0.0441, r_hip_roll: 0.0978, r_hip_pitch: 1.0281, r_knee: 0.9893, r_ankle_pitch: 0.5345, r_ankle_roll: 0.0281}
- beat: 3
  pose: {head_pan: -0.0387, head_tilt: 0.0593, l_shoulder_pitch: 0.757, l_shoulder_roll: 0.162, l_elbow: 1.1509, r_shoulder_pitch: 0.6627, r_shoulder_roll: -0.2103, r_elbow: 1.8744, l_hip_yaw: 0.1556, l_hip_roll: 0.2572,
    l_hip_pitch: 1.276, l_knee: 0.2528, l_ankle_pitch: -0.427, l_ankle_roll: -0.1631, r_hip_yaw: 0.048, r_hip_roll: 0.0975, r_hip_pitch: 1.0339, r_knee: 0.9888, r_ankle_pitch: 0.5319, r_ankle_roll: 0.0284}
- beat: 3.125
  pose: {head_pan: -0.0452, head_tilt: 0.0566, l_shoulder_pitch: 0.7563, l_shoulder_roll: 0.1589, l_elbow: 1.1524, r_shoulder_pitch: 0.6623, r_shoulder_roll: -0.2095, r_elbow: 1.8755, l_hip_yaw: 0.1599,
    l_hip_roll: 0.2577, l_hip_pitch: 1.2791, l_knee: 0.2519, l_ankle_pitch: -0.4282, l_ankle_roll: -0.1633, r_hip_yaw: 0.0517, r_hip_roll: 0.0983, r_hip_pitch: 1.0373, r_knee: 0.987, r_ankle_pitch: 0.5294,
    r_ankle_roll: 0.0283}
- beat: 3.25
  pose: {head_pan: -0.0584, head_tilt: 0.0491, l_shoulder_pitch: 0.7545, l_shoulder_roll: 0.1529, l_elbow: 1.1553, r_shoulder_pitch: 0.6597, r_shoulder_roll: -0.2082, r_elbow: 1.8787, l_hip_yaw: 0.166,
    l_hip_roll: 0.2605, l_hip_pitch: 1.283, l_knee: 0.251, l_ankle_pitch: -0.4293, l_ankle_roll: -0.1644, r_hip_yaw: 0.057, r_hip_roll: 0.1011, r_hip_pitch: 1.0403, r_knee: 0.983, r_ankle_pitch: 0.5256,
    r_ankle_roll: 0.0275}
- beat: 3.375
  pose: {head_pan: -0.0809, head_tilt: 0.0294, l_shoulder_pitch: 0.7538, l_shoulder_roll: 0.1405, l_elbow: 1.159, r_shoulder_pitch: 0.6472, r_shoulder_roll: -0.2065, r_elbow: 1.8862, l_hip_yaw: 0.1705,
    l_hip_roll: 0.2695, l_hip_pitch: 1.2858, l_knee: 0.2506, l_ankle_pitch: -0.43, l_ankle_roll: -0.1678, r_hip_yaw: 0.0607, r_hip_roll: 0.1099, r_hip_pitch: 1.0386, r_knee: 0.977, r_ankle_pitch: 0.5229,
    r_ankle_roll: 0.0247}
- beat: 3.5
  pose: {head_pan: -0.0992, head_tilt: 0.0039, l_shoulder_pitch: 0.7611, l_shoulder_roll: 0.1212, l_elbow: 1.163, r_shoulder_pitch: 0.62, r_shoulder_roll: -0.2058, r_elbow: 1.8953, l_hip_yaw: 0.1718, l_hip_roll: 0.2832,
    l_hip_pitch: 1.2883, l_knee: 0.2503, l_ankle_pitch: -0.4309, l_ankle_roll: -0.173, r_hip_yaw: 0.0611, r_hip_roll: 0.123, r_hip_pitch: 1.0345, r_knee: 0.9721, r_ankle_pitch: 0.5223, r_ankle_roll: 0.0203}
- beat: 3.625
  pose: {head_pan: -0.1064, head_tilt: -0.0109, l_shoulder_pitch: 0.7818, l_shoulder_roll: 0.1053, l_elbow: 1.16, r_shoulder_pitch: 0.5926, r_shoulder_roll: -0.2061, r_elbow: 1.9004, l_hip_yaw: 0.1789,
    l_hip_roll: 0.295, l_hip_pitch: 1.2943, l_knee: 0.249, l_ankle_pitch: -0.433, l_ankle_roll: -0.1776, r_hip_yaw: 0.0667, r_hip_roll: 0.1345, r_hip_pitch: 1.0356, r_knee: 0.9657, r_ankle_pitch: 0.5184,
    r_ankle_roll: 0.0167}
- beat: 3.75
  pose: {head_pan: -0.1102, head_tilt: -0.0171, l_shoulder_pitch: 0.81, l_shoulder_roll: 0.0974, l_elbow: 1.144, r_shoulder_pitch: 0.5756, r_shoulder_roll: -0.2081, r_elbow: 1.9032, l_hip_yaw: 0.1901, l_hip_roll: 0.302,
    l_hip_pitch: 1.3016, l_knee: 0.2475, l_ankle_pitch: -0.4354, l_ankle_roll: -0.1805, r_hip_yaw: 0.0763, r_hip_roll: 0.1414, r_hip_pitch: 1.0403, r_knee: 0.9587, r_ankle_pitch: 0.5119, r_ankle_roll: 0.0146}
- beat: 3.875
  pose: {head_pan: -0.1124, head_tilt: -0.0199, l_shoulder_pitch: 0.8309, l_shoulder_roll: 0.0933, l_elbow: 1.1274, r_shoulder_pitch: 0.5667, r_shoulder_roll: -0.2113, r_elbow: 1.9055, l_hip_yaw: 0.1991,
    l_hip_roll: 0.3042, l_hip_pitch: 1.3065, l_knee: 0.2466, l_ankle_pitch: -0.4368, l_ankle_roll: -0.1815, r_hip_yaw: 0.0842, r_hip_roll: 0.1437, r_hip_pitch: 1.0443, r_knee: 0.9533, r_ankle_pitch: 0.5064,
    r_ankle_roll: 0.0142}
- beat: 4
  pose: {head_pan: -0.1135, head_tilt: -0.0214, l_shoulder_pitch: 0.8429, l_shoulder_roll: 0.0908, l_elbow: 1.1164, r_shoulder_pitch: 0.5615, r_shoulder_roll: -0.2137, r_elbow: 1.9073, l_hip_yaw: 0.2047,
    l_hip_roll: 0.3046, l_hip_pitch: 1.3093, l_knee: 0.2461, l_ankle_pitch: -0.4375, l_ankle_roll: -0.1816, r_hip_yaw: 0.0893, r_hip_roll: 0.1441, r_hip_pitch: 1.0468, r_knee: 0.9498, r_ankle_pitch: 0.5029,
    r_ankle_roll: 0.0142}
- beat: 4.125
  pose: {head_pan: -0.1145, head_tilt: -0.0228, l_shoulder_pitch: 0.8541, l_shoulder_roll: 0.0881, l_elbow: 1.1051, r_shoulder_pitch: 0.5561, r_shoulder_roll: -0.2166, r_elbow: 1.9093, l_hip_yaw: 0.2103,
    l_hip_roll: 0.304, l_hip_pitch: 1.3118, l_knee: 0.2457, l_ankle_pitch: -0.4381, l_ankle_roll: -0.1814, r_hip_yaw: 0.0944, r_hip_roll: 0.1437, r_hip_pitch: 1.0492, r_knee: 0.9464, r_ankle_pitch: 0.4992,
    r_ankle_roll: 0.0147}
- beat: 4.25
  pose: {head_pan: -0.1158, head_tilt: -0.0249, l_shoulder_pitch: 0.8707, l_shoulder_roll: 0.0829, l_elbow: 1.0863, r_shoulder_pitch: 0.5466, r_shoulder_roll: -0.2222, r_elbow: 1.9133, l_hip_yaw: 0.2193,
    l_hip_roll: 0.3012, l_hip_pitch: 1.3154, l_knee: 0.2453, l_ankle_pitch: -0.4386, l_ankle_roll: -0.1802, r_hip_yaw: 0.1028, r_hip_roll: 0.1411, r_hip_pitch: 1.0533, r_knee: 0.9406, r_ankle_pitch: 0.493,
    r_ankle_roll: 0.0161}
- beat: 4.375
  pose: {head_pan: -0.1162, head_tilt: -0.0276, l_shoulder_pitch: 0.8886, l_shoulder_roll: 0.0717, l_elbow: 1.0615, r_shoulder_pitch: 0.5315, r_shoulder_roll: -0.2332, r_elbow: 1.9206, l_hip_yaw: 0.2312,
    l_hip_roll: 0.2902, l_hip_pitch: 1.318, l_knee: 0.2456, l_ankle_pitch: -0.4379, l_ankle_roll: -0.1754, r_hip_yaw: 0.1144, r_hip_roll: 0.1307, r_hip_pitch: 1.0584, r_knee: 0.9323, r_ankle_pitch: 0.4839,
    r_ankle_roll: 0.0207}
- beat: 4.5
  pose: {head_pan: -0.1136, head_tilt: -0.0296, l_shoulder_pitch: 0.896, l_shoulder_roll: 0.0539, l_elbow: 1.0477, r_shoulder_pitch: 0.5173, r_shoulder_roll: -0.2461, r_elbow: 1.9264, l_hip_yaw: 0.2424,
    l_hip_roll: 0.2665, l_hip_pitch: 1.3158, l_knee: 0.2475, l_ankle_pitch: -0.4341, l_ankle_roll: -0.1651, r_hip_yaw: 0.1265, r_hip_roll: 0.1079, r_hip_pitch: 1.0619, r_knee: 0.9227, r_ankle_pitch: 0.4733,
    r_ankle_roll: 0.0301}
- beat: 4.625
  pose: {head_pan: -0.1091, head_tilt: -0.029, l_shoulder_pitch: 0.897, l_shoulder_roll: 0.0434, l_elbow: 1.0502, r_shoulder_pitch: 0.5093, r_shoulder_roll: -0.2473, r_elbow: 1.9232, l_hip_yaw: 0.2509,
    l_hip_roll: 0.2411, l_hip_pitch: 1.3115, l_knee: 0.2499, l_ankle_pitch: -0.4296, l_ankle_roll: -0.1544, r_hip_yaw: 0.1362, r_hip_roll: 0.0832, r_hip_pitch: 1.0641, r_knee: 0.9153, r_ankle_pitch: 0.4646,
    r_ankle_roll: 0.0398}
- beat: 4.75
  pose: {head_pan: -0.1057, head_tilt: -0.0284, l_shoulder_pitch: 0.8976, l_shoulder_roll: 0.0438, l_elbow: 1.0568, r_shoulder_pitch: 0.5025, r_shoulder_roll: -0.242, r_elbow: 1.9188, l_hip_yaw: 0.254,
    l_hip_roll: 0.2259, l_hip_pitch: 1.3077, l_knee: 0.2514, l_ankle_pitch: -0.4266, l_ankle_roll: -0.1482, r_hip_yaw: 0.1402, r_hip_roll: 0.0684, r_hip_pitch: 1.0644, r_knee: 0.9124, r_ankle_pitch: 0.461,
    r_ankle_roll: 0.0453}
- beat: 4.875
  pose: {head_pan: -0.1042, head_tilt: -0.0288, l_shoulder_pitch: 0.8967, l_shoulder_roll: 0.0451, l_elbow: 1.0622, r_shoulder_pitch: 0.4967, r_shoulder_roll: -0.2395, r_elbow: 1.9178, l_hip_yaw: 0.2537,
    l_hip_roll: 0.2194, l_hip_pitch: 1.3041, l_knee: 0.2527, l_ankle_pitch: -0.4244, l_ankle_roll: -0.1455, r_hip_yaw: 0.1407, r_hip_roll: 0.062, r_hip_pitch: 1.0621, r_knee: 0.9114, r_ankle_pitch: 0.4604,
    r_ankle_roll: 0.0476}
- beat: 5
  pose: {head_pan: -0.1035, head_tilt: -0.0292, l_shoulder_pitch: 0.8959, l_shoulder_roll: 0.0456, l_elbow: 1.0654, r_shoulder_pitch: 0.493, r_shoulder_roll: -0.2387, r_elbow: 1.918, l_hip_yaw: 0.2524,
    l_hip_roll: 0.2169, l_hip_pitch: 1.3013, l_knee: 0.2535, l_ankle_pitch: -0.4229, l_ankle_roll: -0.1444, r_hip_yaw: 0.1398, r_hip_roll: 0.0594, r_hip_pitch: 1.0595, r_knee: 0.9111, r_ankle_pitch: 0.4609,
    r_ankle_roll: 0.0485}
- beat: 5.125
  pose: {head_pan: -0.1029, head_tilt: -0.0295, l_shoulder_pitch: 0.8953, l_shoulder_roll: 0.0459, l_elbow: 1.0685, r_shoulder_pitch: 0.4895, r_shoulder_roll: -0.2384, r_elbow: 1.9184, l_hip_yaw: 0.2505,
    l_hip_roll: 0.2148, l_hip_pitch: 1.2981, l_knee: 0.2545, l_ankle_pitch: -0.4213, l_ankle_roll: -0.1434, r_hip_yaw: 0.1385, r_hip_roll: 0.0573, r_hip_pitch: 1.0563, r_knee: 0.9112, r_ankle_pitch: 0.4619,
    r_ankle_roll: 0.0492}
- beat: 5.25
  pose: {head_pan: -0.1014, head_tilt: -0.0295, l_shoulder_pitch: 0.8953, l_shoulder_roll: 0.045, l_elbow: 1.0733, r_shoulder_pitch: 0.4849, r_shoulder_roll: -0.2387, r_elbow: 1.9199, l_hip_yaw: 0.2457,
    l_hip_roll: 0.2122, l_hip_pitch: 1.2922, l_knee: 0.2562, l_ankle_pitch: -0.4187, l_ankle_roll: -0.1421, r_hip_yaw: 0.1347, r_hip_roll: 0.0546, r_hip_pitch: 1.0502, r_knee: 0.9123, r_ankle_pitch: 0.4646,
    r_ankle_roll: 0.05}
- beat: 5.375
  pose: {head_pan: -0.0985, head_tilt: -0.0279, l_shoulder_pitch: 0.8999, l_shoulder_roll: 0.0393, l_elbow: 1.0807, r_shoulder_pitch: 0.4835, r_shoulder_roll: -0.2397, r_elbow: 1.9239, l_hip_yaw: 0.2356,
    l_hip_roll: 0.2087, l_hip_pitch: 1.2833, l_knee: 0.2585, l_ankle_pitch: -0.4154, l_ankle_roll: -0.1403, r_hip_yaw: 0.1264, r_hip_roll: 0.0509, r_hip_pitch: 1.0419, r_knee: 0.9173, r_ankle_pitch: 0.4706,
    r_ankle_roll: 0.0511}
- beat: 5.5
  pose: {head_pan: -0.0958, head_tilt: -0.0272, l_shoulder_pitch: 0.916, l_shoulder_roll: 0.0285, l_elbow: 1.0908, r_shoulder_pitch: 0.4927, r_shoulder_roll: -0.2357, r_elbow: 1.9262, l_hip_yaw: 0.2226,
    l_hip_roll: 0.2066, l_hip_pitch: 1.277, l_knee: 0.2593, l_ankle_pitch: -0.4147, l_ankle_roll: -0.1391, r_hip_yaw: 0.1148, r_hip_roll: 0.0486, r_hip_pitch: 1.038, r_knee: 0.9281, r_ankle_pitch: 0.4793,
    r_ankle_roll: 0.0516}
- beat: 5.625
  pose: {head_pan: -0.0958, head_tilt: -0.0301, l_shoulder_pitch: 0.9353, l_shoulder_roll: 0.0207, l_elbow: 1.1047, r_shoulder_pitch: 0.5048, r_shoulder_roll: -0.2296, r_elbow: 1.9258, l_hip_yaw: 0.2107,
    l_hip_roll: 0.2083, l_hip_pitch: 1.276, l_knee: 0.2583, l_ankle_pitch: -0.417, l_ankle_roll: -0.1398, r_hip_yaw: 0.1033, r_hip_roll: 0.0503, r_hip_pitch: 1.0399, r_knee: 0.9411, r_ankle_pitch: 0.4879,
    r_ankle_roll: 0.0507}
- beat: 5.75
  pose: {head_pan: -0.0962, head_tilt: -0.0326, l_shoulder_pitch: 0.9445, l_shoulder_roll: 0.0195, l_elbow: 1.123, r_shoulder_pitch: 0.5138, r_shoulder_roll: -0.2321, r_elbow: 1.9286, l_hip_yaw: 0.2007,
    l_hip_roll: 0.2106, l_hip_pitch: 1.2765, l_knee: 0.257, l_ankle_pitch: -0.4196, l_ankle_roll: -0.1408, r_hip_yaw: 0.0935, r_hip_roll: 0.0526, r_hip_pitch: 1.0429, r_knee: 0.9524, r_ankle_pitch: 0.4952,
    r_ankle_roll: 0.0496}
- beat: 5.875
  pose: {head_pan: -0.0967, head_tilt: -0.0335, l_shoulder_pitch: 0.9456, l_shoulder_roll: 0.0189, l_elbow: 1.1383, r_shoulder_pitch: 0.5189, r_shoulder_roll: -0.2371, r_elbow: 1.9304, l_hip_yaw: 0.1937,
    l_hip_roll: 0.2122, l_hip_pitch: 1.2764, l_knee: 0.2563, l_ankle_pitch: -0.421, l_ankle_roll: -0.1414, r_hip_yaw: 0.0867, r_hip_roll: 0.0542, r_hip_pitch: 1.0441, r_knee: 0.9595, r_ankle_pitch: 0.5002,
    r_ankle_roll: 0.0489}
- beat: 6
  pose: {head_pan: -0.0971, head_tilt: -0.0338, l_shoulder_pitch: 0.9443, l_shoulder_roll: 0.0175, l_elbow: 1.1482, r_shoulder_pitch: 0.5211, r_shoulder_roll: -0.2407, r_elbow: 1.9309, l_hip_yaw: 0.1892,
    l_hip_roll: 0.2131, l_hip_pitch: 1.2758, l_knee: 0.256, l_ankle_pitch: -0.4215, l_ankle_roll: -0.1417, r_hip_yaw: 0.0824, r_hip_roll: 0.0551, r_hip_pitch: 1.0439, r_knee: 0.9634, r_ankle_pitch: 0.5034,
    r_ankle_roll: 0.0485}
- beat: 6.125
  pose: {head_pan: -0.0975, head_tilt: -0.0339, l_shoulder_pitch: 0.9419, l_shoulder_roll: 0.0155, l_elbow: 1.1583, r_shoulder_pitch: 0.5227, r_shoulder_roll: -0.2446, r_elbow: 1.931, l_hip_yaw: 0.1844,
    l_hip_roll: 0.214, l_hip_pitch: 1.2748, l_knee: 0.2559, l_ankle_pitch: -0.4219, l_ankle_roll: -0.142, r_hip_yaw: 0.0778, r_hip_roll: 0.0559, r_hip_pitch: 1.0432, r_knee: 0.9672, r_ankle_pitch: 0.5066,
    r_ankle_roll: 0.0481}
- beat: 6.25
  pose: {head_pan: -0.098, head_tilt: -0.0335, l_shoulder_pitch: 0.9347, l_shoulder_roll: 0.0097, l_elbow: 1.1735, r_shoulder_pitch: 0.523, r_shoulder_roll: -0.2511, r_elbow: 1.93, l_hip_yaw: 0.1758, l_hip_roll: 0.215,
    l_hip_pitch: 1.2715, l_knee: 0.2563, l_ankle_pitch: -0.4215, l_ankle_roll: -0.1421, r_hip_yaw: 0.0698, r_hip_roll: 0.0567, r_hip_pitch: 1.0397, r_knee: 0.9725, r_ankle_pitch: 0.5121, r_ankle_roll: 0.0478}
- beat: 6.375
  pose: {head_pan: -0.0983, head_tilt: -0.032, l_shoulder_pitch: 0.9208, l_shoulder_roll: -0.0025, l_elbow: 1.1888, r_shoulder_pitch: 0.5211, r_shoulder_roll: -0.2603, r_elbow: 1.9279, l_hip_yaw: 0.1623,
    l_hip_roll: 0.2138, l_hip_pitch: 1.2635, l_knee: 0.2579, l_ankle_pitch: -0.419, l_ankle_roll: -0.141, r_hip_yaw: 0.0578, r_hip_roll: 0.0552, r_hip_pitch: 1.0311, r_knee: 0.9789, r_ankle_pitch: 0.5203,
    r_ankle_roll: 0.0483}
- beat: 6.5
  pose: {head_pan: -0.095, head_tilt: -0.0257, l_shoulder_pitch: 0.9052, l_shoulder_roll: -0.0235, l_elbow: 1.187, r_shoulder_pitch: 0.5189, r_shoulder_roll: -0.2713, r_elbow: 1.9293, l_hip_yaw: 0.1462,
    l_hip_roll: 0.2007, l_hip_pitch: 1.2518, l_knee: 0.2606, l_ankle_pitch: -0.4146, l_ankle_roll: -0.135, r_hip_yaw: 0.0439, r_hip_roll: 0.0421, r_hip_pitch: 1.0223, r_knee: 0.9876, r_ankle_pitch: 0.5294,
    r_ankle_roll: 0.0534}
- beat: 6.625
  pose: {head_pan: -0.0803, head_tilt: -0.0091, l_shoulder_pitch: 0.8927, l_shoulder_roll: -0.048, l_elbow: 1.1749, r_shoulder_pitch: 0.5178, r_shoulder_roll: -0.2846, r_elbow: 1.9369, l_hip_yaw: 0.1282,
    l_hip_roll: 0.1735, l_hip_pitch: 1.2441, l_knee: 0.2615, l_ankle_pitch: -0.4124, l_ankle_roll: -0.1235, r_hip_yaw: 0.0274, r_hip_roll: 0.0152, r_hip_pitch: 1.0263, r_knee: 1.0057, r_ankle_pitch: 0.5401,
    r_ankle_roll: 0.0638}
- beat: 6.75
  pose: {head_pan: -0.0624, head_tilt: 0.0082, l_shoulder_pitch: 0.8861, l_shoulder_roll: -0.0601, l_elbow: 1.17, r_shoulder_pitch: 0.5272, r_shoulder_roll: -0.2906, r_elbow: 1.9377, l_hip_yaw: 0.1168,
    l_hip_roll: 0.1497, l_hip_pitch: 1.2459, l_knee: 0.2594, l_ankle_pitch: -0.4148, l_ankle_roll: -0.1141, r_hip_yaw: 0.016, r_hip_roll: -0.008, r_hip_pitch: 1.0421, r_knee: 1.025, r_ankle_pitch: 0.5475,
    r_ankle_roll: 0.0728}
- beat: 6.875
  pose: {head_pan: -0.0527, head_tilt: 0.0168, l_shoulder_pitch: 0.8826, l_shoulder_roll: -0.0602, l_elbow: 1.1697, r_shoulder_pitch: 0.5393, r_shoulder_roll: -0.2882, r_elbow: 1.932, l_hip_yaw: 0.1151,
    l_hip_roll: 0.137, l_hip_pitch: 1.2501, l_knee: 0.2572, l_ankle_pitch: -0.4174, l_ankle_roll: -0.1093, r_hip_yaw: 0.0138, r_hip_roll: -0.0202, r_hip_pitch: 1.0549, r_knee: 1.034, r_ankle_pitch: 0.5487,
    r_ankle_roll: 0.0776}
- beat: 7
  pose: {head_pan: -0.0483, head_tilt: 0.0205, l_shoulder_pitch: 0.8802, l_shoulder_roll: -0.0577, l_elbow: 1.1697, r_shoulder_pitch: 0.5464, r_shoulder_roll: -0.2847, r_elbow: 1.9276, l_hip_yaw: 0.1163,
    l_hip_roll: 0.1308, l_hip_pitch: 1.253, l_knee: 0.2559, l_ankle_pitch: -0.4188, l_ankle_roll: -0.1071, r_hip_yaw: 0.0145, r_hip_roll: -0.0261, r_hip_pitch: 1.062, r_knee: 1.0371, r_ankle_pitch: 0.548,
    r_ankle_roll: 0.0798}
- beat: 7.125
  pose: {head_pan: -0.0454, head_tilt: 0.0227, l_shoulder_pitch: 0.877, l_shoulder_roll: -0.0527, l_elbow: 1.1694, r_shoulder_pitch: 0.5519, r_shoulder_roll: -0.2796, r_elbow: 1.9231, l_hip_yaw: 0.1193,
    l_hip_roll: 0.1263, l_hip_pitch: 1.2558, l_knee: 0.2548, l_ankle_pitch: -0.4199, l_ankle_roll: -0.1055, r_hip_yaw: 0.017, r_hip_roll: -0.0304, r_hip_pitch: 1.068, r_knee: 1.0379, r_ankle_pitch: 0.5461,
    r_ankle_roll: 0.0814}
- beat: 7.25
  pose: {head_pan: -0.0431, head_tilt: 0.0246, l_shoulder_pitch: 0.87, l_shoulder_roll: -0.0412, l_elbow: 1.1682, r_shoulder_pitch: 0.5549, r_shoulder_roll: -0.2691, r_elbow: 1.9174, l_hip_yaw: 0.1263,
    l_hip_roll: 0.1221, l_hip_pitch: 1.2602, l_knee: 0.2534, l_ankle_pitch: -0.4211, l_ankle_roll: -0.1043, r_hip_yaw: 0.0233, r_hip_roll: -0.0341, r_hip_pitch: 1.0753, r_knee: 1.0359, r_ankle_pitch: 0.5417,
    r_ankle_roll: 0.0827}
- beat: 7.375
  pose: {head_pan: -0.043, head_tilt: 0.0257, l_shoulder_pitch: 0.8539, l_shoulder_roll: -0.0194, l_elbow: 1.1667, r_shoulder_pitch: 0.5414, r_shoulder_roll: -0.2506, r_elbow: 1.9148, l_hip_yaw: 0.1377,
    l_hip_roll: 0.1272, l_hip_pitch: 1.2665, l_knee: 0.252, l_ankle_pitch: -0.4225, l_ankle_roll: -0.107, r_hip_yaw: 0.0336, r_hip_roll: -0.0286, r_hip_pitch: 1.08, r_knee: 1.0282, r_ankle_pitch: 0.535,
    r_ankle_roll: 0.0802}
- beat: 7.5
  pose: {head_pan: -0.0405, head_tilt: 0.0298, l_shoulder_pitch: 0.8292, l_shoulder_roll: -0.0028, l_elbow: 1.1698, r_shoulder_pitch: 0.5111, r_shoulder_roll: -0.2345, r_elbow: 1.9195, l_hip_yaw: 0.1418,
    l_hip_roll: 0.1479, l_hip_pitch: 1.274, l_knee: 0.2504, l_ankle_pitch: -0.4255, l_ankle_roll: -0.116, r_hip_yaw: 0.0365, r_hip_roll: -0.0078, r_hip_pitch: 1.0804, r_knee: 1.0237, r_ankle_pitch: 0.534,
    r_ankle_roll: 0.0718}
- beat: 7.625
  pose: {head_pan: -0.0303, head_tilt: 0.0404, l_shoulder_pitch: 0.805, l_shoulder_roll: -0.006, l_elbow: 1.1796, r_shoulder_pitch: 0.4995, r_shoulder_roll: -0.2382, r_elbow: 1.9236, l_hip_yaw: 0.1324,
    l_hip_roll: 0.1688, l_hip_pitch: 1.2809, l_knee: 0.2481, l_ankle_pitch: -0.4306, l_ankle_roll: -0.1246, r_hip_yaw: 0.0261, r_hip_roll: 0.0129, r_hip_pitch: 1.0822, r_knee: 1.0317, r_ankle_pitch: 0.5419,
    r_ankle_roll: 0.0638}
- beat: 7.75
  pose: {head_pan: -0.02, head_tilt: 0.0478, l_shoulder_pitch: 0.7886, l_shoulder_roll: -0.0113, l_elbow: 1.1874, r_shoulder_pitch: 0.5088, r_shoulder_roll: -0.2486, r_elbow: 1.9198, l_hip_yaw: 0.1231,
    l_hip_roll: 0.178, l_hip_pitch: 1.2843, l_knee: 0.2464, l_ankle_pitch: -0.4341, l_ankle_roll: -0.1282, r_hip_yaw: 0.0163, r_hip_roll: 0.0219, r_hip_pitch: 1.0849, r_knee: 1.0406, r_ankle_pitch: 0.5489,
    r_ankle_roll: 0.0605}
- beat: 7.875
  pose: {head_pan: -0.0142, head_tilt: 0.0507, l_shoulder_pitch: 0.7807, l_shoulder_roll: -0.0125, l_elbow: 1.1912, r_shoulder_pitch: 0.5192, r_shoulder_roll: -0.2532, r_elbow: 1.916, l_hip_yaw: 0.119,
    l_hip_roll: 0.1795, l_hip_pitch: 1.2854, l_knee: 0.2456, l_ankle_pitch: -0.4355, l_ankle_roll: -0.1289, r_hip_yaw: 0.0121, r_hip_roll: 0.0234, r_hip_pitch: 1.0867, r_knee: 1.0452, r_ankle_pitch: 0.5518,
    r_ankle_roll: 0.06}
- beat: 8
  pose: {head_pan: -0.0112, head_tilt: 0.0522, l_shoulder_pitch: 0.7772, l_shoulder_roll: -0.0124, l_elbow: 1.1928, r_shoulder_pitch: 0.5258, r_shoulder_roll: -0.2547, r_elbow: 1.9142, l_hip_yaw: 0.1174,
    l_hip_roll: 0.1792, l_hip_pitch: 1.2859, l_knee: 0.2453, l_ankle_pitch: -0.4361, l_ankle_roll: -0.1287, r_hip_yaw: 0.0104, r_hip_roll: 0.023, r_hip_pitch: 1.088, r_knee: 1.0474, r_ankle_pitch: 0.553,
    r_ankle_roll: 0.0601}
- beat: 8.125
  pose: {head_pan: -0.0087, head_tilt: 0.0536, l_shoulder_pitch: 0.775, l_shoulder_roll: -0.0122, l_elbow: 1.1937, r_shoulder_pitch: 0.5323, r_shoulder_roll: -0.2549, r_elbow: 1.913, l_hip_yaw: 0.1165,
    l_hip_roll: 0.1777, l_hip_pitch: 1.2863, l_knee: 0.245, l_ankle_pitch: -0.4365, l_ankle_roll: -0.1282, r_hip_yaw: 0.0095, r_hip_roll: 0.0215, r_hip_pitch: 1.0896, r_knee: 1.0491, r_ankle_pitch: 0.5536,
    r_ankle_roll: 0.0607}
- beat: 8.25
  pose: {head_pan: -0.0056, head_tilt: 0.0562, l_shoulder_pitch: 0.7734, l_shoulder_roll: -0.0118, l_elbow: 1.1942, r_shoulder_pitch: 0.5424, r_shoulder_roll: -0.2537, r_elbow: 1.9119, l_hip_yaw: 0.1159,
    l_hip_roll: 0.1738, l_hip_pitch: 1.287, l_knee: 0.2446, l_ankle_pitch: -0.437, l_ankle_roll: -0.1267, r_hip_yaw: 0.0088, r_hip_roll: 0.0178, r_hip_pitch: 1.0927, r_knee: 1.0516, r_ankle_pitch: 0.5539,
    r_ankle_roll: 0.0621}
- beat: 8.375
  pose: {head_pan: -0.0037, head_tilt: 0.0598, l_shoulder_pitch: 0.7761, l_shoulder_roll: -0.0126, l_elbow: 1.1934, r_shoulder_pitch: 0.5555, r_shoulder_roll: -0.2505, r_elbow: 1.9107, l_hip_yaw: 0.1166,
    l_hip_roll: 0.1647, l_hip_pitch: 1.2883, l_knee: 0.244, l_ankle_pitch: -0.4377, l_ankle_roll: -0.1232, r_hip_yaw: 0.0095, r_hip_roll: 0.009, r_hip_pitch: 1.0991, r_knee: 1.0549, r_ankle_pitch: 0.5531,
    r_ankle_roll: 0.0655}
- beat: 8.5
  pose: {head_pan: -0.0046, head_tilt: 0.0602, l_shoulder_pitch: 0.7818, l_shoulder_roll: -0.0158, l_elbow: 1.1924, r_shoulder_pitch: 0.5693, r_shoulder_roll: -0.2499, r_elbow: 1.9085, l_hip_yaw: 0.1188,
    l_hip_roll: 0.1482, l_hip_pitch: 1.2885, l_knee: 0.2436, l_ankle_pitch: -0.4374, l_ankle_roll: -0.1165, r_hip_yaw: 0.0117, r_hip_roll: -0.007, r_hip_pitch: 1.1067, r_knee: 1.0574, r_ankle_pitch: 0.5507,
    r_ankle_roll: 0.0719}
- beat: 8.625
  pose: {head_pan: -0.0052, head_tilt: 0.0561, l_shoulder_pitch: 0.783, l_shoulder_roll: -0.0192, l_elbow: 1.1921, r_shoulder_pitch: 0.5816, r_shoulder_roll: -0.2514, r_elbow: 1.9084, l_hip_yaw: 0.1216,
    l_hip_roll: 0.1251, l_hip_pitch: 1.2839, l_knee: 0.2447, l_ankle_pitch: -0.4339, l_ankle_roll: -0.1071, r_hip_yaw: 0.0151, r_hip_roll: -0.0298, r_hip_pitch: 1.1098, r_knee: 1.0567, r_ankle_pitch: 0.5471,
    r_ankle_roll: 0.0808}
- beat: 8.75
  pose: {head_pan: -0.0052, head_tilt: 0.0535, l_shoulder_pitch: 0.7838, l_shoulder_roll: -0.0191, l_elbow: 1.1921, r_shoulder_pitch: 0.5879, r_shoulder_roll: -0.2479, r_elbow: 1.911, l_hip_yaw: 0.1234,
    l_hip_roll: 0.1049, l_hip_pitch: 1.279, l_knee: 0.246, l_ankle_pitch: -0.4304, l_ankle_roll: -0.099, r_hip_yaw: 0.0174, r_hip_roll: -0.0499, r_hip_pitch: 1.1112, r_knee: 1.0561, r_ankle_pitch: 0.5446,
    r_ankle_roll: 0.0885}
- beat: 8.875
  pose: {head_pan: -0.0056, head_tilt: 0.0532, l_shoulder_pitch: 0.7864, l_shoulder_roll: -0.0174, l_elbow: 1.1925, r_shoulder_pitch: 0.5889, r_shoulder_roll: -0.2422, r_elbow: 1.9126, l_hip_yaw: 0.1236,
    l_hip_roll: 0.093, l_hip_pitch: 1.2769, l_knee: 0.2465, l_ankle_pitch: -0.4288, l_ankle_roll: -0.0943, r_hip_yaw: 0.0178, r_hip_roll: -0.0617, r_hip_pitch: 1.1135, r_knee: 1.0573, r_ankle_pitch: 0.5438,
    r_ankle_roll: 0.093}
- beat: 9
  pose: {head_pan: -0.0058, head_tilt: 0.0534, l_shoulder_pitch: 0.7883, l_shoulder_roll: -0.0161, l_elbow: 1.1932, r_shoulder_pitch: 0.5885, r_shoulder_roll: -0.2377, r_elbow: 1.9124, l_hip_yaw: 0.1234,
    l_hip_roll: 0.086, l_hip_pitch: 1.276, l_knee: 0.2466, l_ankle_pitch: -0.4281, l_ankle_roll: -0.0917, r_hip_yaw: 0.0176, r_hip_roll: -0.0687, r_hip_pitch: 1.1155, r_knee: 1.0587, r_ankle_pitch: 0.5436,
    r_ankle_roll: 0.0956}
- beat: 9.125
  pose: {head_pan: -0.0058, head_tilt: 0.0534, l_shoulder_pitch: 0.7899, l_shoulder_roll: -0.0149, l_elbow: 1.194, r_shoulder_pitch: 0.5878, r_shoulder_roll: -0.2333, r_elbow: 1.9118, l_hip_yaw: 0.1231,
    l_hip_roll: 0.0789, l_hip_pitch: 1.2752, l_knee: 0.2466, l_ankle_pitch: -0.4274, l_ankle_roll: -0.089, r_hip_yaw: 0.0173, r_hip_roll: -0.0757, r_hip_pitch: 1.1175, r_knee: 1.0601, r_ankle_pitch: 0.5435,
    r_ankle_roll: 0.0983}
- beat: 9.25
  pose: {head_pan: -0.0052, head_tilt: 0.0526, l_shoulder_pitch: 0.7913, l_shoulder_roll: -0.0134, l_elbow: 1.1956, r_shoulder_pitch: 0.5857, r_shoulder_roll: -0.2267, r_elbow: 1.9104, l_hip_yaw: 0.1224,
    l_hip_roll: 0.0666, l_hip_pitch: 1.2734, l_knee: 0.2468, l_ankle_pitch: -0.4261, l_ankle_roll: -0.0842, r_hip_yaw: 0.0166, r_hip_roll: -0.088, r_hip_pitch: 1.1206, r_knee: 1.0624, r_ankle_pitch: 0.5434,
    r_ankle_roll: 0.103}
- beat: 9.375
  pose: {head_pan: -0.0036, head_tilt: 0.049, l_shoulder_pitch: 0.7922, l_shoulder_roll: -0.0126, l_elbow: 1.1964, r_shoulder_pitch: 0.5813, r_shoulder_roll: -0.2208, r_elbow: 1.9097, l_hip_yaw: 0.1206,
    l_hip_roll: 0.048, l_hip_pitch: 1.2692, l_knee: 0.2474, l_ankle_pitch: -0.4234, l_ankle_roll: -0.077, r_hip_yaw: 0.0149, r_hip_roll: -0.1067, r_hip_pitch: 1.1231, r_knee: 1.0653, r_ankle_pitch: 0.5437,
    r_ankle_roll: 0.1103}
- beat: 9.5
  pose: {head_pan: -0.0015, head_tilt: 0.0414, l_shoulder_pitch: 0.7918, l_shoulder_roll: -0.0136, l_elbow: 1.1961, r_shoulder_pitch: 0.5791, r_shoulder_roll: -0.2208, r_elbow: 1.9081, l_hip_yaw: 0.1184,
    l_hip_roll: 0.0268, l_hip_pitch: 1.2612, l_knee: 0.249, l_ankle_pitch: -0.4186, l_ankle_roll: -0.0687, r_hip_yaw: 0.0132, r_hip_roll: -0.1283, r_hip_pitch: 1.1213, r_knee: 1.0666, r_ankle_pitch: 0.5442,
    r_ankle_roll: 0.1186}
- beat: 9.625
  pose: {head_pan: 0.0016, head_tilt: 0.0315, l_shoulder_pitch: 0.7835, l_shoulder_roll: -0.0135, l_elbow: 1.1974, r_shoulder_pitch: 0.5765, r_shoulder_roll: -0.2245, r_elbow: 1.9057, l_hip_yaw: 0.119,
    l_hip_roll: 0.0096, l_hip_pitch: 1.2475, l_knee: 0.2527, l_ankle_pitch: -0.4104, l_ankle_roll: -0.0617, r_hip_yaw: 0.0151, r_hip_roll: -0.1462, r_hip_pitch: 1.1086, r_knee: 1.0605, r_ankle_pitch: 0.5434,
    r_ankle_roll: 0.1254}
- beat: 9.75
  pose: {head_pan: 0.0023, head_tilt: 0.0257, l_shoulder_pitch: 0.7758, l_shoulder_roll: -0.0118, l_elbow: 1.1959, r_shoulder_pitch: 0.5668, r_shoulder_roll: -0.2259, r_elbow: 1.9055, l_hip_yaw: 0.1214,
    l_hip_roll: 0.0039, l_hip_pitch: 1.2343, l_knee: 0.257, l_ankle_pitch: -0.4025, l_ankle_roll: -0.0593, r_hip_yaw: 0.0191, r_hip_roll: -0.1525, r_hip_pitch: 1.0911, r_knee: 1.0507, r_ankle_pitch: 0.5421,
    r_ankle_roll: 0.1274}
- beat: 9.875
  pose: {head_pan: 0.0013, head_tilt: 0.024, l_shoulder_pitch: 0.7725, l_shoulder_roll: -0.0103, l_elbow: 1.1939, r_shoulder_pitch: 0.557, r_shoulder_roll: -0.2255, r_elbow: 1.9057, l_hip_yaw: 0.1231, l_hip_roll: 0.0057,
    l_hip_pitch: 1.2267, l_knee: 0.2599, l_ankle_pitch: -0.3979, l_ankle_roll: -0.0599, r_hip_yaw: 0.0219, r_hip_roll: -0.1511, r_hip_pitch: 1.0786, r_knee: 1.0437, r_ankle_pitch: 0.5414, r_ankle_roll: 0.1266}
- beat: 10
  pose: {head_pan: 0.0003, head_tilt: 0.0239, l_shoulder_pitch: 0.7715, l_shoulder_roll: -0.0091, l_elbow: 1.1929, r_shoulder_pitch: 0.5507, r_shoulder_roll: -0.2249, r_elbow: 1.9057, l_hip_yaw: 0.124,
    l_hip_roll: 0.0089, l_hip_pitch: 1.223, l_knee: 0.2614, l_ankle_pitch: -0.3958, l_ankle_roll: -0.061, r_hip_yaw: 0.0235, r_hip_roll: -0.1481, r_hip_pitch: 1.0715, r_knee: 1.0397, r_ankle_pitch: 0.5411,
    r_ankle_roll: 0.1252}
- beat: 10.125
  pose: {head_pan: -0.0008, head_tilt: 0.0242, l_shoulder_pitch: 0.771, l_shoulder_roll: -0.0076, l_elbow: 1.1923, r_shoulder_pitch: 0.5447, r_shoulder_roll: -0.2243, r_elbow: 1.9059, l_hip_yaw: 0.1248,
    l_hip_roll: 0.0131, l_hip_pitch: 1.2198, l_knee: 0.2628, l_ankle_pitch: -0.394, l_ankle_roll: -0.0626, r_hip_yaw: 0.0249, r_hip_roll: -0.144, r_hip_pitch: 1.0647, r_knee: 1.0358, r_ankle_pitch: 0.5408,
    r_ankle_roll: 0.1234}
- beat: 10.25
  pose: {head_pan: -0.0026, head_tilt: 0.0267, l_shoulder_pitch: 0.7721, l_shoulder_roll: -0.0038, l_elbow: 1.1924, r_shoulder_pitch: 0.5376, r_shoulder_roll: -0.2233, r_elbow: 1.907, l_hip_yaw: 0.1258,
    l_hip_roll: 0.0226, l_hip_pitch: 1.2167, l_knee: 0.2645, l_ankle_pitch: -0.3923, l_ankle_roll: -0.0662, r_hip_yaw: 0.0267, r_hip_roll: -0.1347, r_hip_pitch: 1.0556, r_knee: 1.0306, r_ankle_pitch: 0.5405,
    r_ankle_roll: 0.1195}
- beat: 10.375
  pose: {head_pan: -0.0051, head_tilt: 0.0344, l_shoulder_pitch: 0.7788, l_shoulder_roll: 0.0042, l_elbow: 1.1949, r_shoulder_pitch: 0.5364, r_shoulder_roll: -0.2222, r_elbow: 1.9118, l_hip_yaw: 0.1256,
    l_hip_roll: 0.0392, l_hip_pitch: 1.2167, l_knee: 0.2653, l_ankle_pitch: -0.393, l_ankle_roll: -0.0728, r_hip_yaw: 0.027, r_hip_roll: -0.118, r_hip_pitch: 1.0484, r_knee: 1.0273, r_ankle_pitch: 0.5412,
    r_ankle_roll: 0.1128}
- beat: 10.5
  pose: {head_pan: -0.0085, head_tilt: 0.0473, l_shoulder_pitch: 0.7933, l_shoulder_roll: 0.0113, l_elbow: 1.2045, r_shoulder_pitch: 0.5537, r_shoulder_roll: -0.2237, r_elbow: 1.9177, l_hip_yaw: 0.1211,
    l_hip_roll: 0.0565, l_hip_pitch: 1.2247, l_knee: 0.2631, l_ankle_pitch: -0.3991, l_ankle_roll: -0.0797, r_hip_yaw: 0.022, r_hip_roll: -0.1005, r_hip_pitch: 1.0538, r_knee: 1.0338, r_ankle_pitch: 0.5447,
    r_ankle_roll: 0.106}
- beat: 10.625
  pose: {head_pan: -0.013, head_tilt: 0.0571, l_shoulder_pitch: 0.8083, l_shoulder_roll: 0.0114, l_elbow: 1.2229, r_shoulder_pitch: 0.581, r_shoulder_roll: -0.2276, r_elbow: 1.9178, l_hip_yaw: 0.115, l_hip_roll: 0.0693,
    l_hip_pitch: 1.2382, l_knee: 0.2584, l_ankle_pitch: -0.4086, l_ankle_roll: -0.0849, r_hip_yaw: 0.0144, r_hip_roll: -0.0874, r_hip_pitch: 1.0699, r_knee: 1.047, r_ankle_pitch: 0.5492, r_ankle_roll: 0.1012}
- beat: 10.75
  pose: {head_pan: -0.016, head_tilt: 0.0603, l_shoulder_pitch: 0.8226, l_shoulder_roll: 0.0087, l_elbow: 1.2352, r_shoulder_pitch: 0.5993, r_shoulder_roll: -0.2296, r_elbow: 1.9175, l_hip_yaw: 0.1095,
    l_hip_roll: 0.0805, l_hip_pitch: 1.2499, l_knee: 0.2543, l_ankle_pitch: -0.4169, l_ankle_roll: -0.0896, r_hip_yaw: 0.0075, r_hip_roll: -0.0759, r_hip_pitch: 1.084, r_knee: 1.0588, r_ankle_pitch: 0.5534,
    r_ankle_roll: 0.097}
- beat: 10.875
  pose: {head_pan: -0.0172, head_tilt: 0.0609, l_shoulder_pitch: 0.8316, l_shoulder_roll: 0.0062, l_elbow: 1.2397, r_shoulder_pitch: 0.6054, r_shoulder_roll: -0.2299, r_elbow: 1.918, l_hip_yaw: 0.1053,
    l_hip_roll: 0.0891, l_hip_pitch: 1.2558, l_knee: 0.2521, l_ankle_pitch: -0.4214, l_ankle_roll: -0.0932, r_hip_yaw: 0.0027, r_hip_roll: -0.0672, r_hip_pitch: 1.09, r_knee: 1.0654, r_ankle_pitch: 0.5566,
    r_ankle_roll: 0.0938}
- beat: 11
  pose: {head_pan: -0.0176, head_tilt: 0.061, l_shoulder_pitch: 0.836, l_shoulder_roll: 0.0045, l_elbow: 1.2415, r_shoulder_pitch: 0.6067, r_shoulder_roll: -0.23, r_elbow: 1.9186, l_hip_yaw: 0.1025, l_hip_roll: 0.0947,
    l_hip_pitch: 1.2582, l_knee: 0.2511, l_ankle_pitch: -0.4236, l_ankle_roll: -0.0954, r_hip_yaw: -0.0003, r_hip_roll: -0.0616, r_hip_pitch: 1.0917, r_knee: 1.0686, r_ankle_pitch: 0.5587, r_ankle_roll: 0.0916}
- beat: 11.125
  pose: {head_pan: -0.0178, head_tilt: 0.0612, l_shoulder_pitch: 0.8394, l_shoulder_roll: 0.0027, l_elbow: 1.2426, r_shoulder_pitch: 0.6062, r_shoulder_roll: -0.2301, r_elbow: 1.9194, l_hip_yaw: 0.0995,
    l_hip_roll: 0.1006, l_hip_pitch: 1.2596, l_knee: 0.2505, l_ankle_pitch: -0.4252, l_ankle_roll: -0.0978, r_hip_yaw: -0.0035, r_hip_roll: -0.0558, r_hip_pitch: 1.0918, r_knee: 1.0712, r_ankle_pitch: 0.5611,
    r_ankle_roll: 0.0894}
- beat: 11.25
  pose: {head_pan: -0.0175, head_tilt: 0.0616, l_shoulder_pitch: 0.8416, l_shoulder_roll: -0.0012, l_elbow: 1.2435, r_shoulder_pitch: 0.6017, r_shoulder_roll: -0.231, r_elbow: 1.9211, l_hip_yaw: 0.0934,
    l_hip_roll: 0.1106, l_hip_pitch: 1.259, l_knee: 0.2503, l_ankle_pitch: -0.4263, l_ankle_roll: -0.1017, r_hip_yaw: -0.0093, r_hip_roll: -0.0461, r_hip_pitch: 1.0876, r_knee: 1.0739, r_ankle_pitch: 0.5654,
    r_ankle_roll: 0.0856}
- beat: 11.375
  pose: {head_pan: -0.0163, head_tilt: 0.0631, l_shoulder_pitch: 0.8369, l_shoulder_roll: -0.0092, l_elbow: 1.2426, r_shoulder_pitch: 0.59, r_shoulder_roll: -0.2342, r_elbow: 1.9239, l_hip_yaw: 0.0818,
    l_hip_roll: 0.1246, l_hip_pitch: 1.2522, l_knee: 0.2519, l_ankle_pitch: -0.4248, l_ankle_roll: -0.107, r_hip_yaw: -0.0199, r_hip_roll: -0.033, r_hip_pitch: 1.0729, r_knee: 1.0754, r_ankle_pitch: 0.5733,
    r_ankle_roll: 0.0804}
- beat: 11.5
  pose: {head_pan: -0.0152, head_tilt: 0.0662, l_shoulder_pitch: 0.8208, l_shoulder_roll: -0.0193, l_elbow: 1.2388, r_shoulder_pitch: 0.5759, r_shoulder_roll: -0.2407, r_elbow: 1.9247, l_hip_yaw: 0.0654,
    l_hip_roll: 0.133, l_hip_pitch: 1.238, l_knee: 0.2559, l_ankle_pitch: -0.4194, l_ankle_roll: -0.1099, r_hip_yaw: -0.0341, r_hip_roll: -0.0258, r_hip_pitch: 1.0497, r_knee: 1.0758, r_ankle_pitch: 0.5835,
    r_ankle_roll: 0.0774}
- beat: 11.625
  pose: {head_pan: -0.0162, head_tilt: 0.0699, l_shoulder_pitch: 0.7997, l_shoulder_roll: -0.025, l_elbow: 1.2349, r_shoulder_pitch: 0.5687, r_shoulder_roll: -0.2473, r_elbow: 1.9235, l_hip_yaw: 0.0533,
    l_hip_roll: 0.1284, l_hip_pitch: 1.2241, l_knee: 0.2599, l_ankle_pitch: -0.413, l_ankle_roll: -0.1076, r_hip_yaw: -0.0442, r_hip_roll: -0.0312, r_hip_pitch: 1.0317, r_knee: 1.0757, r_ankle_pitch: 0.5904,
    r_ankle_roll: 0.0793}
- beat: 11.75
  pose: {head_pan: -0.0186, head_tilt: 0.0738, l_shoulder_pitch: 0.7877, l_shoulder_roll: -0.0268, l_elbow: 1.2341, r_shoulder_pitch: 0.5721, r_shoulder_roll: -0.2524, r_elbow: 1.9228, l_hip_yaw: 0.05,
    l_hip_roll: 0.118, l_hip_pitch: 1.2197, l_knee: 0.2612, l_ankle_pitch: -0.4105, l_ankle_roll: -0.1033, r_hip_yaw: -0.047, r_hip_roll: -0.0417, r_hip_pitch: 1.0299, r_knee: 1.0778, r_ankle_pitch: 0.5922,
    r_ankle_roll: 0.0834}
- beat: 11.875
  pose: {head_pan: -0.0206, head_tilt: 0.0764, l_shoulder_pitch: 0.7848, l_shoulder_roll: -0.0263, l_elbow: 1.2344, r_shoulder_pitch: 0.5799, r_shoulder_roll: -0.2546, r_elbow: 1.9209, l_hip_yaw: 0.0517,
    l_hip_roll: 0.1099, l_hip_pitch: 1.222, l_knee: 0.2604, l_ankle_pitch: -0.4112, l_ankle_roll: -0.1002, r_hip_yaw: -0.0456, r_hip_roll: -0.0495, r_hip_pitch: 1.0368, r_knee: 1.0804, r_ankle_pitch: 0.5911,
    r_ankle_roll: 0.0865}
- beat: 12
  pose: {head_pan: -0.022, head_tilt: 0.0778, l_shoulder_pitch: 0.7842, l_shoulder_roll: -0.0255, l_elbow: 1.2341, r_shoulder_pitch: 0.5854, r_shoulder_roll: -0.2552, r_elbow: 1.9191, l_hip_yaw: 0.0538,
    l_hip_roll: 0.1052, l_hip_pitch: 1.2245, l_knee: 0.2596, l_ankle_pitch: -0.4121, l_ankle_roll: -0.0984, r_hip_yaw: -0.0439, r_hip_roll: -0.0539, r_hip_pitch: 1.0425, r_knee: 1.082, r_ankle_pitch: 0.5898,
    r_ankle_roll: 0.0883}
- beat: 12.125
  pose: {head_pan: -0.0237, head_tilt: 0.0785, l_shoulder_pitch: 0.7845, l_shoulder_roll: -0.0241, l_elbow: 1.2322, r_shoulder_pitch: 0.5896, r_shoulder_roll: -0.2543, r_elbow: 1.9167, l_hip_yaw: 0.0569,
    l_hip_roll: 0.1013, l_hip_pitch: 1.2277, l_knee: 0.2586, l_ankle_pitch: -0.4133, l_ankle_roll: -0.0969, r_hip_yaw: -0.0414, r_hip_roll: -0.0576, r_hip_pitch: 1.0488, r_knee: 1.083, r_ankle_pitch: 0.5878,
    r_ankle_roll: 0.0898}
- beat: 12.25
  pose: {head_pan: -0.027, head_tilt: 0.0792, l_shoulder_pitch: 0.7846, l_shoulder_roll: -0.0216, l_elbow: 1.2271, r_shoulder_pitch: 0.5932, r_shoulder_roll: -0.2515, r_elbow: 1.9134, l_hip_yaw: 0.0628,
    l_hip_roll: 0.0958, l_hip_pitch: 1.2329, l_knee: 0.257, l_ankle_pitch: -0.4151, l_ankle_roll: -0.0949, r_hip_yaw: -0.0364, r_hip_roll: -0.0626, r_hip_pitch: 1.0584, r_knee: 1.0834, r_ankle_pitch: 0.5841,
    r_ankle_roll: 0.0919}
- beat: 12.375
  pose: {head_pan: -0.0345, head_tilt: 0.0802, l_shoulder_pitch: 0.7801, l_shoulder_roll: -0.0176, l_elbow: 1.2193, r_shoulder_pitch: 0.5898, r_shoulder_roll: -0.2443, r_elbow: 1.9122, l_hip_yaw: 0.0734,
    l_hip_roll: 0.0917, l_hip_pitch: 1.2402, l_knee: 0.2549, l_ankle_pitch: -0.4172, l_ankle_roll: -0.0935, r_hip_yaw: -0.0268, r_hip_roll: -0.0659, r_hip_pitch: 1.0695, r_knee: 1.08, r_ankle_pitch: 0.5772,
    r_ankle_roll: 0.0933}
- beat: 12.5
  pose: {head_pan: -0.0515, head_tilt: 0.0816, l_shoulder_pitch: 0.7742, l_shoulder_roll: -0.0121, l_elbow: 1.2137, r_shoulder_pitch: 0.5806, r_shoulder_roll: -0.233, r_elbow: 1.915, l_hip_yaw: 0.0865,
    l_hip_roll: 0.0994, l_hip_pitch: 1.2512, l_knee: 0.2523, l_ankle_pitch: -0.421, l_ankle_roll: -0.0968, r_hip_yaw: -0.0153, r_hip_roll: -0.0574, r_hip_pitch: 1.0801, r_knee: 1.0737, r_ankle_pitch: 0.5692,
    r_ankle_roll: 0.0901}
- beat: 12.625
  pose: {head_pan: -0.0722, head_tilt: 0.0781, l_shoulder_pitch: 0.7748, l_shoulder_roll: -0.0099, l_elbow: 1.215, r_shoulder_pitch: 0.5712, r_shoulder_roll: -0.2266, r_elbow: 1.9207, l_hip_yaw: 0.0934,
    l_hip_roll: 0.1208, l_hip_pitch: 1.264, l_knee: 0.2492, l_ankle_pitch: -0.4274, l_ankle_roll: -0.1057, r_hip_yaw: -0.0101, r_hip_roll: -0.0355, r_hip_pitch: 1.0882, r_knee: 1.0712, r_ankle_pitch: 0.566,
    r_ankle_roll: 0.0817}
- beat: 12.75
  pose: {head_pan: -0.086, head_tilt: 0.0725, l_shoulder_pitch: 0.7751, l_shoulder_roll: -0.0114, l_elbow: 1.2267, r_shoulder_pitch: 0.5723, r_shoulder_roll: -0.2297, r_elbow: 1.925, l_hip_yaw: 0.0962,
    l_hip_roll: 0.1393, l_hip_pitch: 1.2749, l_knee: 0.2463, l_ankle_pitch: -0.4333, l_ankle_roll: -0.1132, r_hip_yaw: -0.0088, r_hip_roll: -0.0169, r_hip_pitch: 1.0954, r_knee: 1.0721, r_ankle_pitch: 0.5654,
    r_ankle_roll: 0.0748}
- beat: 12.875
  pose: {head_pan: -0.0933, head_tilt: 0.067, l_shoulder_pitch: 0.7762, l_shoulder_roll: -0.013, l_elbow: 1.2377, r_shoulder_pitch: 0.5777, r_shoulder_roll: -0.2342, r_elbow: 1.9263, l_hip_yaw: 0.0988,
    l_hip_roll: 0.1499, l_hip_pitch: 1.283, l_knee: 0.2441, l_ankle_pitch: -0.4377, l_ankle_roll: -0.1176, r_hip_yaw: -0.0074, r_hip_roll: -0.0061, r_hip_pitch: 1.1023, r_knee: 1.0735, r_ankle_pitch: 0.5647,
    r_ankle_roll: 0.0709}
- beat: 13
  pose: {head_pan: -0.097, head_tilt: 0.0627, l_shoulder_pitch: 0.7775, l_shoulder_roll: -0.0138, l_elbow: 1.2446, r_shoulder_pitch: 0.5818, r_shoulder_roll: -0.2368, r_elbow: 1.9267, l_hip_yaw: 0.101,
    l_hip_roll: 0.1559, l_hip_pitch: 1.2884, l_knee: 0.2426, l_ankle_pitch: -0.4405, l_ankle_roll: -0.1201, r_hip_yaw: -0.006, r_hip_roll: 0.0001, r_hip_pitch: 1.1072, r_knee: 1.0742, r_ankle_pitch: 0.5639,
    r_ankle_roll: 0.0687}
- beat: 13.125
  pose: {head_pan: -0.1002, head_tilt: 0.0581, l_shoulder_pitch: 0.7797, l_shoulder_roll: -0.0146, l_elbow: 1.2511, r_shoulder_pitch: 0.5858, r_shoulder_roll: -0.2389, r_elbow: 1.9269, l_hip_yaw: 0.1038,
    l_hip_roll: 0.1618, l_hip_pitch: 1.2941, l_knee: 0.241, l_ankle_pitch: -0.4434, l_ankle_roll: -0.1226, r_hip_yaw: -0.0041, r_hip_roll: 0.0061, r_hip_pitch: 1.1125, r_knee: 1.0747, r_ankle_pitch: 0.5627,
    r_ankle_roll: 0.0665}
- beat: 13.25
  pose: {head_pan: -0.1045, head_tilt: 0.05, l_shoulder_pitch: 0.7849, l_shoulder_roll: -0.0161, l_elbow: 1.2603, r_shoulder_pitch: 0.5915, r_shoulder_roll: -0.2414, r_elbow: 1.9272, l_hip_yaw: 0.1095,
    l_hip_roll: 0.1716, l_hip_pitch: 1.3041, l_knee: 0.2383, l_ankle_pitch: -0.4484, l_ankle_roll: -0.1268, r_hip_yaw: 0.0001, r_hip_roll: 0.0161, r_hip_pitch: 1.1219, r_knee: 1.0751, r_ankle_pitch: 0.5602,
    r_ankle_roll: 0.063}
- beat: 13.375
  pose: {head_pan: -0.1089, head_tilt: 0.0394, l_shoulder_pitch: 0.7958, l_shoulder_roll: -0.0185, l_elbow: 1.268, r_shoulder_pitch: 0.5968, r_shoulder_roll: -0.2421, r_elbow: 1.9276, l_hip_yaw: 0.1211,
    l_hip_roll: 0.1854, l_hip_pitch: 1.3193, l_knee: 0.2342, l_ankle_pitch: -0.4555, l_ankle_roll: -0.1327, r_hip_yaw: 0.0092, r_hip_roll: 0.0304, r_hip_pitch: 1.1361, r_knee: 1.0732, r_ankle_pitch: 0.5545,
    r_ankle_roll: 0.0579}
- beat: 13.5
  pose: {head_pan: -0.1134, head_tilt: 0.0302, l_shoulder_pitch: 0.8122, l_shoulder_roll: -0.0205, l_elbow: 1.2639, r_shoulder_pitch: 0.5997, r_shoulder_roll: -0.2394, r_elbow: 1.9263, l_hip_yaw: 0.1382,
    l_hip_roll: 0.1989, l_hip_pitch: 1.335, l_knee: 0.2303, l_ankle_pitch: -0.462, l_ankle_roll: -0.1387, r_hip_yaw: 0.0237, r_hip_roll: 0.0445, r_hip_pitch: 1.1498, r_knee: 1.0663, r_ankle_pitch: 0.5452,
    r_ankle_roll: 0.053}
- beat: 13.625
  pose: {head_pan: -0.1177, head_tilt: 0.0242, l_shoulder_pitch: 0.8263, l_shoulder_roll: -0.0214, l_elbow: 1.2508, r_shoulder_pitch: 0.597, r_shoulder_roll: -0.2376, r_elbow: 1.9251, l_hip_yaw: 0.1526,
    l_hip_roll: 0.207, l_hip_pitch: 1.3443, l_knee: 0.2282, l_ankle_pitch: -0.4652, l_ankle_roll: -0.1422, r_hip_yaw: 0.0364, r_hip_roll: 0.053, r_hip_pitch: 1.1565, r_knee: 1.0576, r_ankle_pitch: 0.5368,
    r_ankle_roll: 0.0501}
- beat: 13.75
  pose: {head_pan: -0.1181, head_tilt: 0.0225, l_shoulder_pitch: 0.826, l_shoulder_roll: -0.0214, l_elbow: 1.2452, r_shoulder_pitch: 0.5908, r_shoulder_roll: -0.239, r_elbow: 1.9263, l_hip_yaw: 0.1584,
    l_hip_roll: 0.2063, l_hip_pitch: 1.3437, l_knee: 0.2287, l_ankle_pitch: -0.4639, l_ankle_roll: -0.1418, r_hip_yaw: 0.0421, r_hip_roll: 0.0524, r_hip_pitch: 1.1543, r_knee: 1.0508, r_ankle_pitch: 0.5325,
    r_ankle_roll: 0.0505}
- beat: 13.875
  pose: {head_pan: -0.1165, head_tilt: 0.0235, l_shoulder_pitch: 0.8203, l_shoulder_roll: -0.0214, l_elbow: 1.2453, r_shoulder_pitch: 0.5872, r_shoulder_roll: -0.241, r_elbow: 1.9284, l_hip_yaw: 0.1595,
    l_hip_roll: 0.2019, l_hip_pitch: 1.34, l_knee: 0.2299, l_ankle_pitch: -0.4615, l_ankle_roll: -0.1397, r_hip_yaw: 0.0438, r_hip_roll: 0.048, r_hip_pitch: 1.1504, r_knee: 1.047, r_ankle_pitch: 0.5308,
    r_ankle_roll: 0.0521}
- beat: 14
  pose: {head_pan: -0.1152, head_tilt: 0.0251, l_shoulder_pitch: 0.8158, l_shoulder_roll: -0.0213, l_elbow: 1.2465, r_shoulder_pitch: 0.5854, r_shoulder_roll: -0.2421, r_elbow: 1.9304, l_hip_yaw: 0.1591,
    l_hip_roll: 0.1979, l_hip_pitch: 1.3371, l_knee: 0.2308, l_ankle_pitch: -0.4597, l_ankle_roll: -0.138, r_hip_yaw: 0.0439, r_hip_roll: 0.044, r_hip_pitch: 1.1478, r_knee: 1.0456, r_ankle_pitch: 0.5304,
    r_ankle_roll: 0.0537}
- beat: 14.125
  pose: {head_pan: -0.1137, head_tilt: 0.0271, l_shoulder_pitch: 0.8115, l_shoulder_roll: -0.0211, l_elbow: 1.2479, r_shoulder_pitch: 0.5836, r_shoulder_roll: -0.243, r_elbow: 1.9326, l_hip_yaw: 0.1582,
    l_hip_roll: 0.1935, l_hip_pitch: 1.3343, l_knee: 0.2317, l_ankle_pitch: -0.458, l_ankle_roll: -0.136, r_hip_yaw: 0.0436, r_hip_roll: 0.0396, r_hip_pitch: 1.1456, r_knee: 1.0448, r_ankle_pitch: 0.5303,
    r_ankle_roll: 0.0553}
- beat: 14.25
  pose: {head_pan: -0.1111, head_tilt: 0.0315, l_shoulder_pitch: 0.8061, l_shoulder_roll: -0.0206, l_elbow: 1.25, r_shoulder_pitch: 0.5809, r_shoulder_roll: -0.2431, r_elbow: 1.9355, l_hip_yaw: 0.1552,
    l_hip_roll: 0.1854, l_hip_pitch: 1.3302, l_knee: 0.2329, l_ankle_pitch: -0.4558, l_ankle_roll: -0.1326, r_hip_yaw: 0.0414, r_hip_roll: 0.0316, r_hip_pitch: 1.1436, r_knee: 1.0458, r_ankle_pitch: 0.5313,
    r_ankle_roll: 0.0583}
- beat: 14.375
  pose: {head_pan: -0.1059, head_tilt: 0.0396, l_shoulder_pitch: 0.801, l_shoulder_roll: -0.021, l_elbow: 1.2524, r_shoulder_pitch: 0.5778, r_shoulder_roll: -0.2408, r_elbow: 1.9342, l_hip_yaw: 0.1485,
    l_hip_roll: 0.1731, l_hip_pitch: 1.3262, l_knee: 0.2338, l_ankle_pitch: -0.4541, l_ankle_roll: -0.1276, r_hip_yaw: 0.0354, r_hip_roll: 0.0194, r_hip_pitch: 1.1447, r_knee: 1.052, r_ankle_pitch: 0.5347,
    r_ankle_roll: 0.0628}
- beat: 14.5
  pose: {head_pan: -0.0995, head_tilt: 0.0478, l_shoulder_pitch: 0.7901, l_shoulder_roll: -0.026, l_elbow: 1.2602, r_shoulder_pitch: 0.5753, r_shoulder_roll: -0.2439, r_elbow: 1.9307, l_hip_yaw: 0.1395,
    l_hip_roll: 0.1611, l_hip_pitch: 1.3236, l_knee: 0.2339, l_ankle_pitch: -0.4535, l_ankle_roll: -0.1226, r_hip_yaw: 0.0271, r_hip_roll: 0.0076, r_hip_pitch: 1.148, r_knee: 1.0609, r_ankle_pitch: 0.5396,
    r_ankle_roll: 0.0673}
- beat: 14.625
  pose: {head_pan: -0.0965, head_tilt: 0.0523, l_shoulder_pitch: 0.784, l_shoulder_roll: -0.0313, l_elbow: 1.2664, r_shoulder_pitch: 0.5778, r_shoulder_roll: -0.2547, r_elbow: 1.9322, l_hip_yaw: 0.1317,
    l_hip_roll: 0.1546, l_hip_pitch: 1.3254, l_knee: 0.2329, l_ankle_pitch: -0.4553, l_ankle_roll: -0.1199, r_hip_yaw: 0.0191, r_hip_roll: 0.0013, r_hip_pitch: 1.1551, r_knee: 1.0712, r_ankle_pitch: 0.5445,
    r_ankle_roll: 0.07}
- beat: 14.75
  pose: {head_pan: -0.0941, head_tilt: 0.0537, l_shoulder_pitch: 0.7863, l_shoulder_roll: -0.032, l_elbow: 1.2658, r_shoulder_pitch: 0.5828, r_shoulder_roll: -0.2625, r_elbow: 1.9319, l_hip_yaw: 0.1258,
    l_hip_roll: 0.1518, l_hip_pitch: 1.3296, l_knee: 0.2312, l_ankle_pitch: -0.4584, l_ankle_roll: -0.1189, r_hip_yaw: 0.0127, r_hip_roll: -0.0013, r_hip_pitch: 1.1638, r_knee: 1.0811, r_ankle_pitch: 0.5487,
    r_ankle_roll: 0.0711}
- beat: 14.875
  pose: {head_pan: -0.0926, head_tilt: 0.0539, l_shoulder_pitch: 0.7888, l_shoulder_roll: -0.0307, l_elbow: 1.2648, r_shoulder_pitch: 0.5862, r_shoulder_roll: -0.2662, r_elbow: 1.9316, l_hip_yaw: 0.1225,
    l_hip_roll: 0.1505, l_hip_pitch: 1.3324, l_knee: 0.23, l_ankle_pitch: -0.4605, l_ankle_roll: -0.1185, r_hip_yaw: 0.0091, r_hip_roll: -0.0025, r_hip_pitch: 1.1695, r_knee: 1.0871, r_ankle_pitch: 0.551,
    r_ankle_roll: 0.0716}
- beat: 15
  pose: {head_pan: -0.0919, head_tilt: 0.054, l_shoulder_pitch: 0.7903, l_shoulder_roll: -0.0294, l_elbow: 1.2643, r_shoulder_pitch: 0.588, r_shoulder_roll: -0.2677, r_elbow: 1.9316, l_hip_yaw: 0.1208,
    l_hip_roll: 0.15, l_hip_pitch: 1.334, l_knee: 0.2293, l_ankle_pitch: -0.4617, l_ankle_roll: -0.1185, r_hip_yaw: 0.0071, r_hip_roll: -0.0029, r_hip_pitch: 1.1726, r_knee: 1.0904, r_ankle_pitch: 0.5524,
    r_ankle_roll: 0.0718}
- beat: 15.125
  pose: {head_pan: -0.0914, head_tilt: 0.0542, l_shoulder_pitch: 0.7918, l_shoulder_roll: -0.0278, l_elbow: 1.2638, r_shoulder_pitch: 0.5894, r_shoulder_roll: -0.2689, r_elbow: 1.9317, l_hip_yaw: 0.1192,
    l_hip_roll: 0.1497, l_hip_pitch: 1.3357, l_knee: 0.2286, l_ankle_pitch: -0.4629, l_ankle_roll: -0.1185, r_hip_yaw: 0.0053, r_hip_roll: -0.0031, r_hip_pitch: 1.1757, r_knee: 1.0936, r_ankle_pitch: 0.5536,
    r_ankle_roll: 0.0719}
- beat: 15.25
  pose: {head_pan: -0.0907, head_tilt: 0.0545, l_shoulder_pitch: 0.7946, l_shoulder_roll: -0.0245, l_elbow: 1.2629, r_shoulder_pitch: 0.5904, r_shoulder_roll: -0.2694, r_elbow: 1.9318, l_hip_yaw: 0.1166,
    l_hip_roll: 0.1503, l_hip_pitch: 1.3384, l_knee: 0.2276, l_ankle_pitch: -0.4649, l_ankle_roll: -0.1189, r_hip_yaw: 0.0023, r_hip_roll: -0.0025, r_hip_pitch: 1.1802, r_knee: 1.0986, r_ankle_pitch: 0.5558,
    r_ankle_roll: 0.0716}
- beat: 15.375
  pose: {head_pan: -0.0896, head_tilt: 0.0557, l_shoulder_pitch: 0.7992, l_shoulder_roll: -0.0194, l_elbow: 1.262, r_shoulder_pitch: 0.5901, r_shoulder_roll: -0.2683, r_elbow: 1.9319, l_hip_yaw: 0.1125,
    l_hip_roll: 0.1529, l_hip_pitch: 1.3424, l_knee: 0.226, l_ankle_pitch: -0.4679, l_ankle_roll: -0.1204, r_hip_yaw: -0.0023, r_hip_roll: 0.0001, r_hip_pitch: 1.1862, r_knee: 1.1059, r_ankle_pitch: 0.5593,
    r_ankle_roll: 0.0705}
- beat: 15.5
  pose: {head_pan: -0.0849, head_tilt: 0.0625, l_shoulder_pitch: 0.8045, l_shoulder_roll: -0.0158, l_elbow: 1.2628, r_shoulder_pitch: 0.5886, r_shoulder_roll: -0.2675, r_elbow: 1.9323, l_hip_yaw: 0.1077,
    l_hip_roll: 0.1591, l_hip_pitch: 1.3465, l_knee: 0.2243, l_ankle_pitch: -0.4712, l_ankle_roll: -0.1233, r_hip_yaw: -0.0078, r_hip_roll: 0.0063, r_hip_pitch: 1.191, r_knee: 1.1135, r_ankle_pitch: 0.5638,
    r_ankle_roll: 0.068}
- beat: 15.625
  pose: {head_pan: -0.0687, head_tilt: 0.0768, l_shoulder_pitch: 0.8069, l_shoulder_roll: -0.0169, l_elbow: 1.2652, r_shoulder_pitch: 0.5862, r_shoulder_roll: -0.2703, r_elbow: 1.9332, l_hip_yaw: 0.1042,
    l_hip_roll: 0.1676, l_hip_pitch: 1.3484, l_knee: 0.2234, l_ankle_pitch: -0.4732, l_ankle_roll: -0.1268, r_hip_yaw: -0.0117, r_hip_roll: 0.0144, r_hip_pitch: 1.191, r_knee: 1.1171, r_ankle_pitch: 0.5673,
    r_ankle_roll: 0.0648}
- beat: 15.75
  pose: {head_pan: -0.046, head_tilt: 0.0872, l_shoulder_pitch: 0.8057, l_shoulder_roll: -0.0187, l_elbow: 1.2697, r_shoulder_pitch: 0.5843, r_shoulder_roll: -0.2738, r_elbow: 1.9343, l_hip_yaw: 0.1033,
    l_hip_roll: 0.1747, l_hip_pitch: 1.3488, l_knee: 0.2232, l_ankle_pitch: -0.4738, l_ankle_roll: -0.1297, r_hip_yaw: -0.0126, r_hip_roll: 0.0213, r_hip_pitch: 1.1886, r_knee: 1.1168, r_ankle_pitch: 0.5687,
    r_ankle_roll: 0.0621}
- beat: 15.875
  pose: {head_pan: -0.0309, head_tilt: 0.0899, l_shoulder_pitch: 0.8046, l_shoulder_roll: -0.0198, l_elbow: 1.2726, r_shoulder_pitch: 0.5836, r_shoulder_roll: -0.2755, r_elbow: 1.9353, l_hip_yaw: 0.1037,
    l_hip_roll: 0.1788, l_hip_pitch: 1.3493, l_knee: 0.2231, l_ankle_pitch: -0.4741, l_ankle_roll: -0.1314, r_hip_yaw: -0.0124, r_hip_roll: 0.0254, r_hip_pitch: 1.1874, r_knee: 1.116, r_ankle_pitch: 0.5689,
    r_ankle_roll: 0.0605}
- beat: 16
  pose: {head_pan: -0.023, head_tilt: 0.0902, l_shoulder_pitch: 0.8042, l_shoulder_roll: -0.0203, l_elbow: 1.2741, r_shoulder_pitch: 0.5834, r_shoulder_roll: -0.2763, r_elbow: 1.9359, l_hip_yaw: 0.1041,
    l_hip_roll: 0.181, l_hip_pitch: 1.3497, l_knee: 0.223, l_ankle_pitch: -0.4743, l_ankle_roll: -0.1323, r_hip_yaw: -0.0121, r_hip_roll: 0.0275, r_hip_pitch: 1.1869, r_knee: 1.1155, r_ankle_pitch: 0.5688,
    r_ankle_roll: 0.0597}
