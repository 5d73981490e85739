# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_069_072
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 69-72, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0182, head_tilt: 0.0291, l_shoulder_pitch: 0.7136, l_shoulder_roll: 0.0451, l_elbow: 1.3183, r_shoulder_pitch: 0.6876, r_shoulder_roll: -0.446, r_elbow: 1.9185, l_hip_yaw: 0.1276,
    l_hip_roll: 0.294, l_hip_pitch: 1.1877, l_knee: 0.291, l_ankle_pitch: -0.3759, l_ankle_roll: -0.1683, r_hip_yaw: 0.0329, r_hip_roll: 0.1285, r_hip_pitch: 0.8769, r_knee: 0.9042, r_ankle_pitch: 0.5281,
    r_ankle_roll: 0.0213}
- beat: 0.125
  pose: {head_pan: -0.0067, head_tilt: 0.0342, l_shoulder_pitch: 0.7209, l_shoulder_roll: 0.0446, l_elbow: 1.3271, r_shoulder_pitch: 0.6461, r_shoulder_roll: -0.4368, r_elbow: 1.9175, l_hip_yaw: 0.1324,
    l_hip_roll: 0.2888, l_hip_pitch: 1.1969, l_knee: 0.2871, l_ankle_pitch: -0.3806, l_ankle_roll: -0.1667, r_hip_yaw: 0.0364, r_hip_roll: 0.1241, r_hip_pitch: 0.8929, r_knee: 0.9105, r_ankle_pitch: 0.5271,
    r_ankle_roll: 0.0229}
- beat: 0.25
  pose: {head_pan: -0.001, head_tilt: 0.0386, l_shoulder_pitch: 0.7319, l_shoulder_roll: 0.0461, l_elbow: 1.3321, r_shoulder_pitch: 0.6172, r_shoulder_roll: -0.4264, r_elbow: 1.912, l_hip_yaw: 0.1366, l_hip_roll: 0.2839,
    l_hip_pitch: 1.2054, l_knee: 0.2834, l_ankle_pitch: -0.3852, l_ankle_roll: -0.1652, r_hip_yaw: 0.0393, r_hip_roll: 0.1198, r_hip_pitch: 0.9079, r_knee: 0.9169, r_ankle_pitch: 0.5263, r_ankle_roll: 0.0244}
- beat: 0.375
  pose: {head_pan: -0.0011, head_tilt: 0.042, l_shoulder_pitch: 0.7428, l_shoulder_roll: 0.0497, l_elbow: 1.3343, r_shoulder_pitch: 0.5986, r_shoulder_roll: -0.4139, r_elbow: 1.9016, l_hip_yaw: 0.1411,
    l_hip_roll: 0.2816, l_hip_pitch: 1.212, l_knee: 0.2806, l_ankle_pitch: -0.3886, l_ankle_roll: -0.1648, r_hip_yaw: 0.0428, r_hip_roll: 0.118, r_hip_pitch: 0.9187, r_knee: 0.9204, r_ankle_pitch: 0.5248,
    r_ankle_roll: 0.0251}
- beat: 0.5
  pose: {head_pan: -0.0064, head_tilt: 0.0429, l_shoulder_pitch: 0.7523, l_shoulder_roll: 0.0589, l_elbow: 1.3329, r_shoulder_pitch: 0.5907, r_shoulder_roll: -0.399, r_elbow: 1.8893, l_hip_yaw: 0.1474,
    l_hip_roll: 0.2828, l_hip_pitch: 1.2161, l_knee: 0.2793, l_ankle_pitch: -0.3902, l_ankle_roll: -0.1657, r_hip_yaw: 0.0483, r_hip_roll: 0.1193, r_hip_pitch: 0.9238, r_knee: 0.9186, r_ankle_pitch: 0.5215,
    r_ankle_roll: 0.0244}
- beat: 0.625
  pose: {head_pan: -0.0136, head_tilt: 0.042, l_shoulder_pitch: 0.7635, l_shoulder_roll: 0.0767, l_elbow: 1.3263, r_shoulder_pitch: 0.5935, r_shoulder_roll: -0.3827, r_elbow: 1.8791, l_hip_yaw: 0.1554,
    l_hip_roll: 0.2853, l_hip_pitch: 1.2191, l_knee: 0.2788, l_ankle_pitch: -0.3909, l_ankle_roll: -0.1672, r_hip_yaw: 0.0556, r_hip_roll: 0.1217, r_hip_pitch: 0.9263, r_knee: 0.9142, r_ankle_pitch: 0.5171,
    r_ankle_roll: 0.0232}
- beat: 0.75
  pose: {head_pan: -0.0186, head_tilt: 0.041, l_shoulder_pitch: 0.7801, l_shoulder_roll: 0.1038, l_elbow: 1.3103, r_shoulder_pitch: 0.6053, r_shoulder_roll: -0.3648, r_elbow: 1.8734, l_hip_yaw: 0.1633,
    l_hip_roll: 0.2864, l_hip_pitch: 1.2221, l_knee: 0.2782, l_ankle_pitch: -0.3918, l_ankle_roll: -0.1685, r_hip_yaw: 0.0629, r_hip_roll: 0.1229, r_hip_pitch: 0.9301, r_knee: 0.9115, r_ankle_pitch: 0.513,
    r_ankle_roll: 0.0222}
- beat: 0.875
  pose: {head_pan: -0.0204, head_tilt: 0.041, l_shoulder_pitch: 0.8006, l_shoulder_roll: 0.1341, l_elbow: 1.2867, r_shoulder_pitch: 0.6192, r_shoulder_roll: -0.3448, r_elbow: 1.8699, l_hip_yaw: 0.1691,
    l_hip_roll: 0.2856, l_hip_pitch: 1.2258, l_knee: 0.2768, l_ankle_pitch: -0.3937, l_ankle_roll: -0.1692, r_hip_yaw: 0.0682, r_hip_roll: 0.1222, r_hip_pitch: 0.9367, r_knee: 0.9128, r_ankle_pitch: 0.5107,
    r_ankle_roll: 0.0218}
- beat: 1
  pose: {head_pan: -0.0194, head_tilt: 0.0427, l_shoulder_pitch: 0.8195, l_shoulder_roll: 0.1614, l_elbow: 1.261, r_shoulder_pitch: 0.6347, r_shoulder_roll: -0.3223, r_elbow: 1.864, l_hip_yaw: 0.1725, l_hip_roll: 0.2829,
    l_hip_pitch: 1.2311, l_knee: 0.2744, l_ankle_pitch: -0.3972, l_ankle_roll: -0.1693, r_hip_yaw: 0.0708, r_hip_roll: 0.1198, r_hip_pitch: 0.9473, r_knee: 0.9188, r_ankle_pitch: 0.5105, r_ankle_roll: 0.0219}
- beat: 1.125
  pose: {head_pan: -0.0174, head_tilt: 0.0457, l_shoulder_pitch: 0.8328, l_shoulder_roll: 0.1831, l_elbow: 1.2393, r_shoulder_pitch: 0.6547, r_shoulder_roll: -0.2989, r_elbow: 1.8523, l_hip_yaw: 0.1752,
    l_hip_roll: 0.2791, l_hip_pitch: 1.2381, l_knee: 0.2712, l_ankle_pitch: -0.4018, l_ankle_roll: -0.1688, r_hip_yaw: 0.0725, r_hip_roll: 0.1163, r_hip_pitch: 0.9612, r_knee: 0.9273, r_ankle_pitch: 0.5109,
    r_ankle_roll: 0.0225}
- beat: 1.25
  pose: {head_pan: -0.0154, head_tilt: 0.0482, l_shoulder_pitch: 0.8382, l_shoulder_roll: 0.1983, l_elbow: 1.2215, r_shoulder_pitch: 0.6784, r_shoulder_roll: -0.2753, r_elbow: 1.8344, l_hip_yaw: 0.1775,
    l_hip_roll: 0.2755, l_hip_pitch: 1.2455, l_knee: 0.2679, l_ankle_pitch: -0.4066, l_ankle_roll: -0.1684, r_hip_yaw: 0.0737, r_hip_roll: 0.1132, r_hip_pitch: 0.9752, r_knee: 0.9358, r_ankle_pitch: 0.5115,
    r_ankle_roll: 0.0231}
- beat: 1.375
  pose: {head_pan: -0.0138, head_tilt: 0.0486, l_shoulder_pitch: 0.838, l_shoulder_roll: 0.2091, l_elbow: 1.204, r_shoulder_pitch: 0.6984, r_shoulder_roll: -0.253, r_elbow: 1.8181, l_hip_yaw: 0.1784, l_hip_roll: 0.2744,
    l_hip_pitch: 1.2509, l_knee: 0.2653, l_ankle_pitch: -0.4103, l_ankle_roll: -0.1688, r_hip_yaw: 0.0738, r_hip_roll: 0.1124, r_hip_pitch: 0.985, r_knee: 0.9424, r_ankle_pitch: 0.5124, r_ankle_roll: 0.0229}
- beat: 1.5
  pose: {head_pan: -0.0125, head_tilt: 0.0474, l_shoulder_pitch: 0.8322, l_shoulder_roll: 0.216, l_elbow: 1.1869, r_shoulder_pitch: 0.7081, r_shoulder_roll: -0.2353, r_elbow: 1.812, l_hip_yaw: 0.1764, l_hip_roll: 0.2768,
    l_hip_pitch: 1.2525, l_knee: 0.2641, l_ankle_pitch: -0.4119, l_ankle_roll: -0.1702, r_hip_yaw: 0.0715, r_hip_roll: 0.1147, r_hip_pitch: 0.9875, r_knee: 0.9461, r_ankle_pitch: 0.5145, r_ankle_roll: 0.0216}
- beat: 1.625
  pose: {head_pan: -0.0105, head_tilt: 0.046, l_shoulder_pitch: 0.8224, l_shoulder_roll: 0.2193, l_elbow: 1.1724, r_shoulder_pitch: 0.7077, r_shoulder_roll: -0.2232, r_elbow: 1.8159, l_hip_yaw: 0.1707,
    l_hip_roll: 0.2809, l_hip_pitch: 1.2506, l_knee: 0.2642, l_ankle_pitch: -0.4117, l_ankle_roll: -0.1721, r_hip_yaw: 0.0661, r_hip_roll: 0.1185, r_hip_pitch: 0.984, r_knee: 0.9487, r_ankle_pitch: 0.5184,
    r_ankle_roll: 0.0198}
- beat: 1.75
  pose: {head_pan: -0.0071, head_tilt: 0.0451, l_shoulder_pitch: 0.8084, l_shoulder_roll: 0.2178, l_elbow: 1.1641, r_shoulder_pitch: 0.6992, r_shoulder_roll: -0.2179, r_elbow: 1.8252, l_hip_yaw: 0.1606,
    l_hip_roll: 0.2839, l_hip_pitch: 1.2455, l_knee: 0.2654, l_ankle_pitch: -0.4101, l_ankle_roll: -0.1732, r_hip_yaw: 0.0568, r_hip_roll: 0.1213, r_hip_pitch: 0.9765, r_knee: 0.952, r_ankle_pitch: 0.5245,
    r_ankle_roll: 0.0185}
- beat: 1.875
  pose: {head_pan: -0.0033, head_tilt: 0.0449, l_shoulder_pitch: 0.7907, l_shoulder_roll: 0.2117, l_elbow: 1.163, r_shoulder_pitch: 0.6893, r_shoulder_roll: -0.217, r_elbow: 1.8336, l_hip_yaw: 0.1484, l_hip_roll: 0.284,
    l_hip_pitch: 1.2389, l_knee: 0.2669, l_ankle_pitch: -0.4078, l_ankle_roll: -0.173, r_hip_yaw: 0.0458, r_hip_roll: 0.1211, r_hip_pitch: 0.9683, r_knee: 0.9565, r_ankle_pitch: 0.5316, r_ankle_roll: 0.0184}
- beat: 2
  pose: {head_pan: -0.0008, head_tilt: 0.0454, l_shoulder_pitch: 0.7704, l_shoulder_roll: 0.2018, l_elbow: 1.1682, r_shoulder_pitch: 0.6834, r_shoulder_roll: -0.2177, r_elbow: 1.8401, l_hip_yaw: 0.1377,
    l_hip_roll: 0.2809, l_hip_pitch: 1.2327, l_knee: 0.2684, l_ankle_pitch: -0.4055, l_ankle_roll: -0.1714, r_hip_yaw: 0.0362, r_hip_roll: 0.1179, r_hip_pitch: 0.9618, r_knee: 0.9609, r_ankle_pitch: 0.5377,
    r_ankle_roll: 0.0195}
- beat: 2.125
  pose: {head_pan: -0.0013, head_tilt: 0.0471, l_shoulder_pitch: 0.7501, l_shoulder_roll: 0.1907, l_elbow: 1.1763, r_shoulder_pitch: 0.681, r_shoulder_roll: -0.2172, r_elbow: 1.847, l_hip_yaw: 0.131, l_hip_roll: 0.2767,
    l_hip_pitch: 1.2284, l_knee: 0.2694, l_ankle_pitch: -0.4038, l_ankle_roll: -0.1693, r_hip_yaw: 0.0303, r_hip_roll: 0.1137, r_hip_pitch: 0.9579, r_knee: 0.9636, r_ankle_pitch: 0.5413, r_ankle_roll: 0.0211}
- beat: 2.25
  pose: {head_pan: -0.0053, head_tilt: 0.05, l_shoulder_pitch: 0.7339, l_shoulder_roll: 0.181, l_elbow: 1.1817, r_shoulder_pitch: 0.6781, r_shoulder_roll: -0.2151, r_elbow: 1.8563, l_hip_yaw: 0.1284, l_hip_roll: 0.2731,
    l_hip_pitch: 1.2267, l_knee: 0.2699, l_ankle_pitch: -0.4028, l_ankle_roll: -0.1677, r_hip_yaw: 0.0281, r_hip_roll: 0.1103, r_hip_pitch: 0.9569, r_knee: 0.9647, r_ankle_pitch: 0.5426, r_ankle_roll: 0.0225}
- beat: 2.375
  pose: {head_pan: -0.0107, head_tilt: 0.0534, l_shoulder_pitch: 0.7258, l_shoulder_roll: 0.1755, l_elbow: 1.1798, r_shoulder_pitch: 0.6721, r_shoulder_roll: -0.2135, r_elbow: 1.8668, l_hip_yaw: 0.1282,
    l_hip_roll: 0.2706, l_hip_pitch: 1.2282, l_knee: 0.2693, l_ankle_pitch: -0.4034, l_ankle_roll: -0.1666, r_hip_yaw: 0.0278, r_hip_roll: 0.108, r_hip_pitch: 0.96, r_knee: 0.9664, r_ankle_pitch: 0.5429,
    r_ankle_roll: 0.0234}
- beat: 2.5
  pose: {head_pan: -0.0155, head_tilt: 0.0563, l_shoulder_pitch: 0.7263, l_shoulder_roll: 0.1739, l_elbow: 1.171, r_shoulder_pitch: 0.6647, r_shoulder_roll: -0.2138, r_elbow: 1.8751, l_hip_yaw: 0.1292,
    l_hip_roll: 0.2681, l_hip_pitch: 1.2333, l_knee: 0.2675, l_ankle_pitch: -0.406, l_ankle_roll: -0.1658, r_hip_yaw: 0.0281, r_hip_roll: 0.1059, r_hip_pitch: 0.9687, r_knee: 0.9709, r_ankle_pitch: 0.5431,
    r_ankle_roll: 0.0243}
- beat: 2.625
  pose: {head_pan: -0.0197, head_tilt: 0.058, l_shoulder_pitch: 0.7338, l_shoulder_roll: 0.1733, l_elbow: 1.1598, r_shoulder_pitch: 0.6595, r_shoulder_roll: -0.2144, r_elbow: 1.878, l_hip_yaw: 0.1319, l_hip_roll: 0.2653,
    l_hip_pitch: 1.2421, l_knee: 0.2642, l_ankle_pitch: -0.4107, l_ankle_roll: -0.1651, r_hip_yaw: 0.0295, r_hip_roll: 0.1036, r_hip_pitch: 0.983, r_knee: 0.9776, r_ankle_pitch: 0.5429, r_ankle_roll: 0.0252}
- beat: 2.75
  pose: {head_pan: -0.0238, head_tilt: 0.0594, l_shoulder_pitch: 0.7442, l_shoulder_roll: 0.1713, l_elbow: 1.1517, r_shoulder_pitch: 0.6584, r_shoulder_roll: -0.214, r_elbow: 1.8769, l_hip_yaw: 0.1372,
    l_hip_roll: 0.262, l_hip_pitch: 1.2534, l_knee: 0.2602, l_ankle_pitch: -0.4166, l_ankle_roll: -0.1643, r_hip_yaw: 0.0331, r_hip_roll: 0.101, r_hip_pitch: 1.001, r_knee: 0.9845, r_ankle_pitch: 0.5412,
    r_ankle_roll: 0.0264}
- beat: 2.875
  pose: {head_pan: -0.0295, head_tilt: 0.0606, l_shoulder_pitch: 0.7531, l_shoulder_roll: 0.1674, l_elbow: 1.1495, r_shoulder_pitch: 0.6609, r_shoulder_roll: -0.2123, r_elbow: 1.8747, l_hip_yaw: 0.1457,
    l_hip_roll: 0.2587, l_hip_pitch: 1.2657, l_knee: 0.2561, l_ankle_pitch: -0.4226, l_ankle_roll: -0.1634, r_hip_yaw: 0.0398, r_hip_roll: 0.0985, r_hip_pitch: 1.0197, r_knee: 0.9888, r_ankle_pitch: 0.5372,
    r_ankle_roll: 0.0276}
- beat: 3
  pose: {head_pan: -0.0387, head_tilt: 0.0593, l_shoulder_pitch: 0.757, l_shoulder_roll: 0.162, l_elbow: 1.1509, r_shoulder_pitch: 0.6627, r_shoulder_roll: -0.2103, r_elbow: 1.8744, l_hip_yaw: 0.1556, l_hip_roll: 0.2572,
    l_hip_pitch: 1.276, l_knee: 0.2528, l_ankle_pitch: -0.427, l_ankle_roll: -0.1631, r_hip_yaw: 0.048, r_hip_roll: 0.0975, r_hip_pitch: 1.0339, r_knee: 0.9888, r_ankle_pitch: 0.5319, r_ankle_roll: 0.0284}
- beat: 3.125
  pose: {head_pan: -0.0542, head_tilt: 0.0516, l_shoulder_pitch: 0.7551, l_shoulder_roll: 0.1548, l_elbow: 1.1544, r_shoulder_pitch: 0.6607, r_shoulder_roll: -0.2086, r_elbow: 1.8776, l_hip_yaw: 0.1642,
    l_hip_roll: 0.2595, l_hip_pitch: 1.2819, l_knee: 0.2512, l_ankle_pitch: -0.429, l_ankle_roll: -0.164, r_hip_yaw: 0.0555, r_hip_roll: 0.1001, r_hip_pitch: 1.0397, r_knee: 0.9843, r_ankle_pitch: 0.5267,
    r_ankle_roll: 0.0278}
- beat: 3.25
  pose: {head_pan: -0.0729, head_tilt: 0.0377, l_shoulder_pitch: 0.7532, l_shoulder_roll: 0.1458, l_elbow: 1.1578, r_shoulder_pitch: 0.6534, r_shoulder_roll: -0.207, r_elbow: 1.8832, l_hip_yaw: 0.1696,
    l_hip_roll: 0.2655, l_hip_pitch: 1.2851, l_knee: 0.2507, l_ankle_pitch: -0.4298, l_ankle_roll: -0.1663, r_hip_yaw: 0.0601, r_hip_roll: 0.1061, r_hip_pitch: 1.0398, r_knee: 0.9789, r_ankle_pitch: 0.5233,
    r_ankle_roll: 0.026}
- beat: 3.375
  pose: {head_pan: -0.0889, head_tilt: 0.0198, l_shoulder_pitch: 0.7553, l_shoulder_roll: 0.1339, l_elbow: 1.1605, r_shoulder_pitch: 0.6386, r_shoulder_roll: -0.2061, r_elbow: 1.8897, l_hip_yaw: 0.171,
    l_hip_roll: 0.2743, l_hip_pitch: 1.2866, l_knee: 0.2505, l_ankle_pitch: -0.4303, l_ankle_roll: -0.1696, r_hip_yaw: 0.0609, r_hip_roll: 0.1145, r_hip_pitch: 1.037, r_knee: 0.9752, r_ankle_pitch: 0.5226,
    r_ankle_roll: 0.0231}
- beat: 3.5
  pose: {head_pan: -0.0992, head_tilt: 0.0039, l_shoulder_pitch: 0.7611, l_shoulder_roll: 0.1212, l_elbow: 1.163, r_shoulder_pitch: 0.62, r_shoulder_roll: -0.2058, r_elbow: 1.8953, l_hip_yaw: 0.1718, l_hip_roll: 0.2832,
    l_hip_pitch: 1.2883, l_knee: 0.2503, l_ankle_pitch: -0.4309, l_ankle_roll: -0.173, r_hip_yaw: 0.0611, r_hip_roll: 0.123, r_hip_pitch: 1.0345, r_knee: 0.9721, r_ankle_pitch: 0.5223, r_ankle_roll: 0.0203}
- beat: 3.625
  pose: {head_pan: -0.1044, head_tilt: -0.0068, l_shoulder_pitch: 0.7727, l_shoulder_roll: 0.1102, l_elbow: 1.1626, r_shoulder_pitch: 0.6016, r_shoulder_roll: -0.2059, r_elbow: 1.899, l_hip_yaw: 0.1755,
    l_hip_roll: 0.2911, l_hip_pitch: 1.2918, l_knee: 0.2496, l_ankle_pitch: -0.4321, l_ankle_roll: -0.176, r_hip_yaw: 0.064, r_hip_roll: 0.1307, r_hip_pitch: 1.0345, r_knee: 0.9683, r_ankle_pitch: 0.5203,
    r_ankle_roll: 0.0179}
- beat: 3.75
  pose: {head_pan: -0.1079, head_tilt: -0.0136, l_shoulder_pitch: 0.7913, l_shoulder_roll: 0.1019, l_elbow: 1.1556, r_shoulder_pitch: 0.5857, r_shoulder_roll: -0.2065, r_elbow: 1.9014, l_hip_yaw: 0.1826,
    l_hip_roll: 0.298, l_hip_pitch: 1.2969, l_knee: 0.2485, l_ankle_pitch: -0.4339, l_ankle_roll: -0.1788, r_hip_yaw: 0.0699, r_hip_roll: 0.1375, r_hip_pitch: 1.0371, r_knee: 0.9633, r_ankle_pitch: 0.5163,
    r_ankle_roll: 0.0157}
- beat: 3.875
  pose: {head_pan: -0.1109, head_tilt: -0.018, l_shoulder_pitch: 0.8164, l_shoulder_roll: 0.0961, l_elbow: 1.139, r_shoulder_pitch: 0.5729, r_shoulder_roll: -0.209, r_elbow: 1.9039, l_hip_yaw: 0.1928, l_hip_roll: 0.3027,
    l_hip_pitch: 1.3031, l_knee: 0.2472, l_ankle_pitch: -0.4359, l_ankle_roll: -0.1808, r_hip_yaw: 0.0787, r_hip_roll: 0.1422, r_hip_pitch: 1.0415, r_knee: 0.957, r_ankle_pitch: 0.5103, r_ankle_roll: 0.0144}
- beat: 4
  pose: {head_pan: -0.1135, head_tilt: -0.0214, l_shoulder_pitch: 0.8429, l_shoulder_roll: 0.0908, l_elbow: 1.1164, r_shoulder_pitch: 0.5615, r_shoulder_roll: -0.2137, r_elbow: 1.9073, l_hip_yaw: 0.2047,
    l_hip_roll: 0.3046, l_hip_pitch: 1.3093, l_knee: 0.2461, l_ankle_pitch: -0.4375, l_ankle_roll: -0.1816, r_hip_yaw: 0.0893, r_hip_roll: 0.1441, r_hip_pitch: 1.0468, r_knee: 0.9498, r_ankle_pitch: 0.5029,
    r_ankle_roll: 0.0142}
- beat: 4.125
  pose: {head_pan: -0.1155, head_tilt: -0.0243, l_shoulder_pitch: 0.866, l_shoulder_roll: 0.0846, l_elbow: 1.0919, r_shoulder_pitch: 0.5495, r_shoulder_roll: -0.2203, r_elbow: 1.912, l_hip_yaw: 0.2167,
    l_hip_roll: 0.3024, l_hip_pitch: 1.3144, l_knee: 0.2454, l_ankle_pitch: -0.4385, l_ankle_roll: -0.1807, r_hip_yaw: 0.1003, r_hip_roll: 0.1422, r_hip_pitch: 1.0521, r_knee: 0.9423, r_ankle_pitch: 0.4949,
    r_ankle_roll: 0.0155}
- beat: 4.25
  pose: {head_pan: -0.1164, head_tilt: -0.0267, l_shoulder_pitch: 0.8833, l_shoulder_roll: 0.0764, l_elbow: 1.0696, r_shoulder_pitch: 0.5369, r_shoulder_roll: -0.2288, r_elbow: 1.9179, l_hip_yaw: 0.2271,
    l_hip_roll: 0.2954, l_hip_pitch: 1.3175, l_knee: 0.2453, l_ankle_pitch: -0.4384, l_ankle_roll: -0.1777, r_hip_yaw: 0.1103, r_hip_roll: 0.1356, r_hip_pitch: 1.0567, r_knee: 0.9353, r_ankle_pitch: 0.4872,
    r_ankle_roll: 0.0186}
- beat: 4.375
  pose: {head_pan: -0.1157, head_tilt: -0.0286, l_shoulder_pitch: 0.893, l_shoulder_roll: 0.0657, l_elbow: 1.0539, r_shoulder_pitch: 0.5255, r_shoulder_roll: -0.2383, r_elbow: 1.9235, l_hip_yaw: 0.2355,
    l_hip_roll: 0.283, l_hip_pitch: 1.3179, l_knee: 0.246, l_ankle_pitch: -0.4369, l_ankle_roll: -0.1722, r_hip_yaw: 0.1189, r_hip_roll: 0.1237, r_hip_pitch: 1.06, r_knee: 0.9289, r_ankle_pitch: 0.4801,
    r_ankle_roll: 0.0236}
- beat: 4.5
  pose: {head_pan: -0.1136, head_tilt: -0.0296, l_shoulder_pitch: 0.896, l_shoulder_roll: 0.0539, l_elbow: 1.0477, r_shoulder_pitch: 0.5173, r_shoulder_roll: -0.2461, r_elbow: 1.9264, l_hip_yaw: 0.2424,
    l_hip_roll: 0.2665, l_hip_pitch: 1.3158, l_knee: 0.2475, l_ankle_pitch: -0.4341, l_ankle_roll: -0.1651, r_hip_yaw: 0.1265, r_hip_roll: 0.1079, r_hip_pitch: 1.0619, r_knee: 0.9227, r_ankle_pitch: 0.4733,
    r_ankle_roll: 0.0301}
- beat: 4.625
  pose: {head_pan: -0.1107, head_tilt: -0.0294, l_shoulder_pitch: 0.8965, l_shoulder_roll: 0.0456, l_elbow: 1.0484, r_shoulder_pitch: 0.5118, r_shoulder_roll: -0.2485, r_elbow: 1.9252, l_hip_yaw: 0.2483,
    l_hip_roll: 0.2495, l_hip_pitch: 1.313, l_knee: 0.2491, l_ankle_pitch: -0.4311, l_ankle_roll: -0.1579, r_hip_yaw: 0.1332, r_hip_roll: 0.0914, r_hip_pitch: 1.0633, r_knee: 0.9174, r_ankle_pitch: 0.4673,
    r_ankle_roll: 0.0366}
- beat: 4.75
  pose: {head_pan: -0.1077, head_tilt: -0.0287, l_shoulder_pitch: 0.8974, l_shoulder_roll: 0.0431, l_elbow: 1.0524, r_shoulder_pitch: 0.507, r_shoulder_roll: -0.2453, r_elbow: 1.9213, l_hip_yaw: 0.2524,
    l_hip_roll: 0.2348, l_hip_pitch: 1.3103, l_knee: 0.2504, l_ankle_pitch: -0.4285, l_ankle_roll: -0.1518, r_hip_yaw: 0.1381, r_hip_roll: 0.0771, r_hip_pitch: 1.0645, r_knee: 0.914, r_ankle_pitch: 0.4629,
    r_ankle_roll: 0.0421}
- beat: 4.875
  pose: {head_pan: -0.1051, head_tilt: -0.0284, l_shoulder_pitch: 0.8974, l_shoulder_roll: 0.0441, l_elbow: 1.0584, r_shoulder_pitch: 0.5009, r_shoulder_roll: -0.2411, r_elbow: 1.9183, l_hip_yaw: 0.2542,
    l_hip_roll: 0.2236, l_hip_pitch: 1.3068, l_knee: 0.2518, l_ankle_pitch: -0.4259, l_ankle_roll: -0.1472, r_hip_yaw: 0.1406, r_hip_roll: 0.0662, r_hip_pitch: 1.0639, r_knee: 0.912, r_ankle_pitch: 0.4606,
    r_ankle_roll: 0.0461}
- beat: 5
  pose: {head_pan: -0.1035, head_tilt: -0.0292, l_shoulder_pitch: 0.8959, l_shoulder_roll: 0.0456, l_elbow: 1.0654, r_shoulder_pitch: 0.493, r_shoulder_roll: -0.2387, r_elbow: 1.918, l_hip_yaw: 0.2524,
    l_hip_roll: 0.2169, l_hip_pitch: 1.3013, l_knee: 0.2535, l_ankle_pitch: -0.4229, l_ankle_roll: -0.1444, r_hip_yaw: 0.1398, r_hip_roll: 0.0594, r_hip_pitch: 1.0595, r_knee: 0.9111, r_ankle_pitch: 0.4609,
    r_ankle_roll: 0.0485}
- beat: 5.125
  pose: {head_pan: -0.102, head_tilt: -0.0297, l_shoulder_pitch: 0.895, l_shoulder_roll: 0.0456, l_elbow: 1.0719, r_shoulder_pitch: 0.4859, r_shoulder_roll: -0.2384, r_elbow: 1.9193, l_hip_yaw: 0.2474,
    l_hip_roll: 0.2129, l_hip_pitch: 1.2941, l_knee: 0.2557, l_ankle_pitch: -0.4195, l_ankle_roll: -0.1425, r_hip_yaw: 0.1361, r_hip_roll: 0.0554, r_hip_pitch: 1.0521, r_knee: 0.9117, r_ankle_pitch: 0.4635,
    r_ankle_roll: 0.0498}
- beat: 5.25
  pose: {head_pan: -0.0996, head_tilt: -0.0286, l_shoulder_pitch: 0.8974, l_shoulder_roll: 0.042, l_elbow: 1.0778, r_shoulder_pitch: 0.4831, r_shoulder_roll: -0.2395, r_elbow: 1.9223, l_hip_yaw: 0.2396,
    l_hip_roll: 0.21, l_hip_pitch: 1.2864, l_knee: 0.2577, l_ankle_pitch: -0.4164, l_ankle_roll: -0.1409, r_hip_yaw: 0.1298, r_hip_roll: 0.0522, r_hip_pitch: 1.0446, r_knee: 0.915, r_ankle_pitch: 0.4682,
    r_ankle_roll: 0.0507}
- beat: 5.375
  pose: {head_pan: -0.0971, head_tilt: -0.0271, l_shoulder_pitch: 0.9042, l_shoulder_roll: 0.0356, l_elbow: 1.0841, r_shoulder_pitch: 0.4855, r_shoulder_roll: -0.2394, r_elbow: 1.9256, l_hip_yaw: 0.2309,
    l_hip_roll: 0.2074, l_hip_pitch: 1.2802, l_knee: 0.2591, l_ankle_pitch: -0.4146, l_ankle_roll: -0.1396, r_hip_yaw: 0.1223, r_hip_roll: 0.0495, r_hip_pitch: 1.0395, r_knee: 0.9206, r_ankle_pitch: 0.4737,
    r_ankle_roll: 0.0515}
- beat: 5.5
  pose: {head_pan: -0.0958, head_tilt: -0.0272, l_shoulder_pitch: 0.916, l_shoulder_roll: 0.0285, l_elbow: 1.0908, r_shoulder_pitch: 0.4927, r_shoulder_roll: -0.2357, r_elbow: 1.9262, l_hip_yaw: 0.2226,
    l_hip_roll: 0.2066, l_hip_pitch: 1.277, l_knee: 0.2593, l_ankle_pitch: -0.4147, l_ankle_roll: -0.1391, r_hip_yaw: 0.1148, r_hip_roll: 0.0486, r_hip_pitch: 1.038, r_knee: 0.9281, r_ankle_pitch: 0.4793,
    r_ankle_roll: 0.0516}
- beat: 5.625
  pose: {head_pan: -0.0956, head_tilt: -0.0288, l_shoulder_pitch: 0.9292, l_shoulder_roll: 0.0225, l_elbow: 1.0989, r_shoulder_pitch: 0.5007, r_shoulder_roll: -0.2309, r_elbow: 1.9254, l_hip_yaw: 0.2148,
    l_hip_roll: 0.2074, l_hip_pitch: 1.2759, l_knee: 0.2588, l_ankle_pitch: -0.4159, l_ankle_roll: -0.1394, r_hip_yaw: 0.1074, r_hip_roll: 0.0494, r_hip_pitch: 1.0387, r_knee: 0.9363, r_ankle_pitch: 0.4848,
    r_ankle_roll: 0.0511}
- beat: 5.75
  pose: {head_pan: -0.0959, head_tilt: -0.0311, l_shoulder_pitch: 0.9397, l_shoulder_roll: 0.0199, l_elbow: 1.1107, r_shoulder_pitch: 0.5082, r_shoulder_roll: -0.2297, r_elbow: 1.9266, l_hip_yaw: 0.207,
    l_hip_roll: 0.2092, l_hip_pitch: 1.2762, l_knee: 0.2578, l_ankle_pitch: -0.418, l_ankle_roll: -0.1401, r_hip_yaw: 0.0998, r_hip_roll: 0.0512, r_hip_pitch: 1.041, r_knee: 0.9453, r_ankle_pitch: 0.4906,
    r_ankle_roll: 0.0503}
- beat: 5.875
  pose: {head_pan: -0.0963, head_tilt: -0.033, l_shoulder_pitch: 0.9455, l_shoulder_roll: 0.0195, l_elbow: 1.1272, r_shoulder_pitch: 0.5155, r_shoulder_roll: -0.2333, r_elbow: 1.9293, l_hip_yaw: 0.1987,
    l_hip_roll: 0.2111, l_hip_pitch: 1.2766, l_knee: 0.2568, l_ankle_pitch: -0.4201, l_ankle_roll: -0.141, r_hip_yaw: 0.0916, r_hip_roll: 0.0531, r_hip_pitch: 1.0434, r_knee: 0.9546, r_ankle_pitch: 0.4967,
    r_ankle_roll: 0.0494}
- beat: 6
  pose: {head_pan: -0.0971, head_tilt: -0.0338, l_shoulder_pitch: 0.9443, l_shoulder_roll: 0.0175, l_elbow: 1.1482, r_shoulder_pitch: 0.5211, r_shoulder_roll: -0.2407, r_elbow: 1.9309, l_hip_yaw: 0.1892,
    l_hip_roll: 0.2131, l_hip_pitch: 1.2758, l_knee: 0.256, l_ankle_pitch: -0.4215, l_ankle_roll: -0.1417, r_hip_yaw: 0.0824, r_hip_roll: 0.0551, r_hip_pitch: 1.0439, r_knee: 0.9634, r_ankle_pitch: 0.5034,
    r_ankle_roll: 0.0485}
- beat: 6.125
  pose: {head_pan: -0.0979, head_tilt: -0.0337, l_shoulder_pitch: 0.9371, l_shoulder_roll: 0.0117, l_elbow: 1.1693, r_shoulder_pitch: 0.5231, r_shoulder_roll: -0.2492, r_elbow: 1.9304, l_hip_yaw: 0.1784,
    l_hip_roll: 0.2148, l_hip_pitch: 1.2727, l_knee: 0.2561, l_ankle_pitch: -0.4217, l_ankle_roll: -0.1421, r_hip_yaw: 0.0723, r_hip_roll: 0.0566, r_hip_pitch: 1.041, r_knee: 0.971, r_ankle_pitch: 0.5105,
    r_ankle_roll: 0.0478}
- beat: 6.25
  pose: {head_pan: -0.0983, head_tilt: -0.0327, l_shoulder_pitch: 0.9261, l_shoulder_roll: 0.0025, l_elbow: 1.1843, r_shoulder_pitch: 0.5219, r_shoulder_roll: -0.257, r_elbow: 1.9286, l_hip_yaw: 0.1673,
    l_hip_roll: 0.2147, l_hip_pitch: 1.2668, l_knee: 0.2572, l_ankle_pitch: -0.4201, l_ankle_roll: -0.1416, r_hip_yaw: 0.0622, r_hip_roll: 0.0562, r_hip_pitch: 1.0345, r_knee: 0.9767, r_ankle_pitch: 0.5173,
    r_ankle_roll: 0.0479}
- beat: 6.375
  pose: {head_pan: -0.0979, head_tilt: -0.0306, l_shoulder_pitch: 0.915, l_shoulder_roll: -0.0091, l_elbow: 1.1902, r_shoulder_pitch: 0.5203, r_shoulder_roll: -0.264, r_elbow: 1.9277, l_hip_yaw: 0.1567,
    l_hip_roll: 0.2108, l_hip_pitch: 1.2594, l_knee: 0.2589, l_ankle_pitch: -0.4175, l_ankle_roll: -0.1396, r_hip_yaw: 0.0529, r_hip_roll: 0.0522, r_hip_pitch: 1.0272, r_knee: 0.9814, r_ankle_pitch: 0.5235,
    r_ankle_roll: 0.0495}
- beat: 6.5
  pose: {head_pan: -0.095, head_tilt: -0.0257, l_shoulder_pitch: 0.9052, l_shoulder_roll: -0.0235, l_elbow: 1.187, r_shoulder_pitch: 0.5189, r_shoulder_roll: -0.2713, r_elbow: 1.9293, l_hip_yaw: 0.1462,
    l_hip_roll: 0.2007, l_hip_pitch: 1.2518, l_knee: 0.2606, l_ankle_pitch: -0.4146, l_ankle_roll: -0.135, r_hip_yaw: 0.0439, r_hip_roll: 0.0421, r_hip_pitch: 1.0223, r_knee: 0.9876, r_ankle_pitch: 0.5294,
    r_ankle_roll: 0.0534}
- beat: 6.625
  pose: {head_pan: -0.087, head_tilt: -0.0162, l_shoulder_pitch: 0.8966, l_shoulder_roll: -0.0397, l_elbow: 1.179, r_shoulder_pitch: 0.5174, r_shoulder_roll: -0.28, r_elbow: 1.9341, l_hip_yaw: 0.1347, l_hip_roll: 0.1841,
    l_hip_pitch: 1.2458, l_knee: 0.2616, l_ankle_pitch: -0.4125, l_ankle_roll: -0.1279, r_hip_yaw: 0.0335, r_hip_roll: 0.0256, r_hip_pitch: 1.0228, r_knee: 0.998, r_ankle_pitch: 0.5361, r_ankle_roll: 0.0597}
- beat: 6.75
  pose: {head_pan: -0.0738, head_tilt: -0.0026, l_shoulder_pitch: 0.8898, l_shoulder_roll: -0.054, l_elbow: 1.1721, r_shoulder_pitch: 0.5194, r_shoulder_roll: -0.288, r_elbow: 1.9386, l_hip_yaw: 0.123,
    l_hip_roll: 0.1643, l_hip_pitch: 1.2437, l_knee: 0.261, l_ankle_pitch: -0.4128, l_ankle_roll: -0.1198, r_hip_yaw: 0.0224, r_hip_roll: 0.0062, r_hip_pitch: 1.0309, r_knee: 1.013, r_ankle_pitch: 0.5434,
    r_ankle_roll: 0.0673}
- beat: 6.875
  pose: {head_pan: -0.0591, head_tilt: 0.0112, l_shoulder_pitch: 0.8851, l_shoulder_roll: -0.0608, l_elbow: 1.1698, r_shoulder_pitch: 0.5307, r_shoulder_roll: -0.2904, r_elbow: 1.9364, l_hip_yaw: 0.1157,
    l_hip_roll: 0.1455, l_hip_pitch: 1.247, l_knee: 0.2587, l_ankle_pitch: -0.4156, l_ankle_roll: -0.1125, r_hip_yaw: 0.0148, r_hip_roll: -0.012, r_hip_pitch: 1.046, r_knee: 1.0283, r_ankle_pitch: 0.5482,
    r_ankle_roll: 0.0744}
- beat: 7
  pose: {head_pan: -0.0483, head_tilt: 0.0205, l_shoulder_pitch: 0.8802, l_shoulder_roll: -0.0577, l_elbow: 1.1697, r_shoulder_pitch: 0.5464, r_shoulder_roll: -0.2847, r_elbow: 1.9276, l_hip_yaw: 0.1163,
    l_hip_roll: 0.1308, l_hip_pitch: 1.253, l_knee: 0.2559, l_ankle_pitch: -0.4188, l_ankle_roll: -0.1071, r_hip_yaw: 0.0145, r_hip_roll: -0.0261, r_hip_pitch: 1.062, r_knee: 1.0371, r_ankle_pitch: 0.548,
    r_ankle_roll: 0.0798}
- beat: 7.125
  pose: {head_pan: -0.0437, head_tilt: 0.0241, l_shoulder_pitch: 0.8722, l_shoulder_roll: -0.0449, l_elbow: 1.1686, r_shoulder_pitch: 0.5543, r_shoulder_roll: -0.2724, r_elbow: 1.9191, l_hip_yaw: 0.1241,
    l_hip_roll: 0.1232, l_hip_pitch: 1.2589, l_knee: 0.2538, l_ankle_pitch: -0.4208, l_ankle_roll: -0.1046, r_hip_yaw: 0.0213, r_hip_roll: -0.0331, r_hip_pitch: 1.0732, r_knee: 1.0367, r_ankle_pitch: 0.5431,
    r_ankle_roll: 0.0824}
- beat: 7.25
  pose: {head_pan: -0.0429, head_tilt: 0.0253, l_shoulder_pitch: 0.8605, l_shoulder_roll: -0.0274, l_elbow: 1.167, r_shoulder_pitch: 0.5488, r_shoulder_roll: -0.2575, r_elbow: 1.9149, l_hip_yaw: 0.1339,
    l_hip_roll: 0.1236, l_hip_pitch: 1.2642, l_knee: 0.2525, l_ankle_pitch: -0.4219, l_ankle_roll: -0.1053, r_hip_yaw: 0.0302, r_hip_roll: -0.0323, r_hip_pitch: 1.0791, r_knee: 1.0312, r_ankle_pitch: 0.5371,
    r_ankle_roll: 0.0818}
- beat: 7.375
  pose: {head_pan: -0.0428, head_tilt: 0.0265, l_shoulder_pitch: 0.8455, l_shoulder_roll: -0.0116, l_elbow: 1.167, r_shoulder_pitch: 0.531, r_shoulder_roll: -0.2435, r_elbow: 1.9157, l_hip_yaw: 0.1407,
    l_hip_roll: 0.1333, l_hip_pitch: 1.2691, l_knee: 0.2515, l_ankle_pitch: -0.4233, l_ankle_roll: -0.1098, r_hip_yaw: 0.0361, r_hip_roll: -0.0224, r_hip_pitch: 1.0804, r_knee: 1.0255, r_ankle_pitch: 0.5335,
    r_ankle_roll: 0.0776}
- beat: 7.5
  pose: {head_pan: -0.0405, head_tilt: 0.0298, l_shoulder_pitch: 0.8292, l_shoulder_roll: -0.0028, l_elbow: 1.1698, r_shoulder_pitch: 0.5111, r_shoulder_roll: -0.2345, r_elbow: 1.9195, l_hip_yaw: 0.1418,
    l_hip_roll: 0.1479, l_hip_pitch: 1.274, l_knee: 0.2504, l_ankle_pitch: -0.4255, l_ankle_roll: -0.116, r_hip_yaw: 0.0365, r_hip_roll: -0.0078, r_hip_pitch: 1.0804, r_knee: 1.0237, r_ankle_pitch: 0.534,
    r_ankle_roll: 0.0718}
- beat: 7.625
  pose: {head_pan: -0.0345, head_tilt: 0.0364, l_shoulder_pitch: 0.8132, l_shoulder_roll: -0.0036, l_elbow: 1.1759, r_shoulder_pitch: 0.5004, r_shoulder_roll: -0.235, r_elbow: 1.9232, l_hip_yaw: 0.1364,
    l_hip_roll: 0.1624, l_hip_pitch: 1.2787, l_knee: 0.2489, l_ankle_pitch: -0.4288, l_ankle_roll: -0.122, r_hip_yaw: 0.0305, r_hip_roll: 0.0066, r_hip_pitch: 1.0813, r_knee: 1.028, r_ankle_pitch: 0.5387,
    r_ankle_roll: 0.0662}
- beat: 7.75
  pose: {head_pan: -0.0264, head_tilt: 0.0437, l_shoulder_pitch: 0.7984, l_shoulder_roll: -0.0084, l_elbow: 1.1827, r_shoulder_pitch: 0.5011, r_shoulder_roll: -0.242, r_elbow: 1.923, l_hip_yaw: 0.1287,
    l_hip_roll: 0.1734, l_hip_pitch: 1.2825, l_knee: 0.2474, l_ankle_pitch: -0.4321, l_ankle_roll: -0.1264, r_hip_yaw: 0.0221, r_hip_roll: 0.0174, r_hip_pitch: 1.0832, r_knee: 1.0352, r_ankle_pitch: 0.5448,
    r_ankle_roll: 0.0622}
- beat: 7.875
  pose: {head_pan: -0.0182, head_tilt: 0.0487, l_shoulder_pitch: 0.7861, l_shoulder_roll: -0.0118, l_elbow: 1.1886, r_shoulder_pitch: 0.5119, r_shoulder_roll: -0.2502, r_elbow: 1.9186, l_hip_yaw: 0.1218,
    l_hip_roll: 0.1787, l_hip_pitch: 1.2847, l_knee: 0.2461, l_ankle_pitch: -0.4346, l_ankle_roll: -0.1285, r_hip_yaw: 0.0149, r_hip_roll: 0.0226, r_hip_pitch: 1.0854, r_knee: 1.0421, r_ankle_pitch: 0.5499,
    r_ankle_roll: 0.0603}
- beat: 8
  pose: {head_pan: -0.0112, head_tilt: 0.0522, l_shoulder_pitch: 0.7772, l_shoulder_roll: -0.0124, l_elbow: 1.1928, r_shoulder_pitch: 0.5258, r_shoulder_roll: -0.2547, r_elbow: 1.9142, l_hip_yaw: 0.1174,
    l_hip_roll: 0.1792, l_hip_pitch: 1.2859, l_knee: 0.2453, l_ankle_pitch: -0.4361, l_ankle_roll: -0.1287, r_hip_yaw: 0.0104, r_hip_roll: 0.023, r_hip_pitch: 1.088, r_knee: 1.0474, r_ankle_pitch: 0.553,
    r_ankle_roll: 0.0601}
- beat: 8.125
  pose: {head_pan: -0.0064, head_tilt: 0.0554, l_shoulder_pitch: 0.7736, l_shoulder_roll: -0.0119, l_elbow: 1.1941, r_shoulder_pitch: 0.5394, r_shoulder_roll: -0.2542, r_elbow: 1.9121, l_hip_yaw: 0.116,
    l_hip_roll: 0.1751, l_hip_pitch: 1.2867, l_knee: 0.2447, l_ankle_pitch: -0.4369, l_ankle_roll: -0.1272, r_hip_yaw: 0.0089, r_hip_roll: 0.0191, r_hip_pitch: 1.0917, r_knee: 1.0509, r_ankle_pitch: 0.5539,
    r_ankle_roll: 0.0616}
- beat: 8.25
  pose: {head_pan: -0.004, head_tilt: 0.0587, l_shoulder_pitch: 0.7744, l_shoulder_roll: -0.012, l_elbow: 1.1938, r_shoulder_pitch: 0.5511, r_shoulder_roll: -0.2516, r_elbow: 1.9112, l_hip_yaw: 0.1162,
    l_hip_roll: 0.1686, l_hip_pitch: 1.2878, l_knee: 0.2442, l_ankle_pitch: -0.4375, l_ankle_roll: -0.1247, r_hip_yaw: 0.0091, r_hip_roll: 0.0128, r_hip_pitch: 1.0965, r_knee: 1.0537, r_ankle_pitch: 0.5536,
    r_ankle_roll: 0.0641}
- beat: 8.375
  pose: {head_pan: -0.0038, head_tilt: 0.0607, l_shoulder_pitch: 0.7783, l_shoulder_roll: -0.0135, l_elbow: 1.1929, r_shoulder_pitch: 0.5605, r_shoulder_roll: -0.2497, r_elbow: 1.91, l_hip_yaw: 0.1173,
    l_hip_roll: 0.1597, l_hip_pitch: 1.2888, l_knee: 0.2437, l_ankle_pitch: -0.4378, l_ankle_roll: -0.1212, r_hip_yaw: 0.0101, r_hip_roll: 0.0041, r_hip_pitch: 1.102, r_knee: 1.0561, r_ankle_pitch: 0.5524,
    r_ankle_roll: 0.0674}
- beat: 8.5
  pose: {head_pan: -0.0046, head_tilt: 0.0602, l_shoulder_pitch: 0.7818, l_shoulder_roll: -0.0158, l_elbow: 1.1924, r_shoulder_pitch: 0.5693, r_shoulder_roll: -0.2499, r_elbow: 1.9085, l_hip_yaw: 0.1188,
    l_hip_roll: 0.1482, l_hip_pitch: 1.2885, l_knee: 0.2436, l_ankle_pitch: -0.4374, l_ankle_roll: -0.1165, r_hip_yaw: 0.0117, r_hip_roll: -0.007, r_hip_pitch: 1.1067, r_knee: 1.0574, r_ankle_pitch: 0.5507,
    r_ankle_roll: 0.0719}
- beat: 8.625
  pose: {head_pan: -0.0052, head_tilt: 0.0577, l_shoulder_pitch: 0.783, l_shoulder_roll: -0.0181, l_elbow: 1.1922, r_shoulder_pitch: 0.5775, r_shoulder_roll: -0.2511, r_elbow: 1.9081, l_hip_yaw: 0.1206,
    l_hip_roll: 0.1338, l_hip_pitch: 1.286, l_knee: 0.2441, l_ankle_pitch: -0.4354, l_ankle_roll: -0.1106, r_hip_yaw: 0.0138, r_hip_roll: -0.0212, r_hip_pitch: 1.1092, r_knee: 1.0572, r_ankle_pitch: 0.5484,
    r_ankle_roll: 0.0774}
- beat: 8.75
  pose: {head_pan: -0.0051, head_tilt: 0.0549, l_shoulder_pitch: 0.783, l_shoulder_roll: -0.0195, l_elbow: 1.192, r_shoulder_pitch: 0.5845, r_shoulder_roll: -0.2508, r_elbow: 1.9092, l_hip_yaw: 0.1224,
    l_hip_roll: 0.1174, l_hip_pitch: 1.2819, l_knee: 0.2452, l_ankle_pitch: -0.4325, l_ankle_roll: -0.104, r_hip_yaw: 0.0161, r_hip_roll: -0.0375, r_hip_pitch: 1.1102, r_knee: 1.0563, r_ankle_pitch: 0.546,
    r_ankle_roll: 0.0837}
- beat: 8.875
  pose: {head_pan: -0.0053, head_tilt: 0.0533, l_shoulder_pitch: 0.7845, l_shoulder_roll: -0.0187, l_elbow: 1.1922, r_shoulder_pitch: 0.5884, r_shoulder_roll: -0.2464, r_elbow: 1.9116, l_hip_yaw: 0.1235,
    l_hip_roll: 0.1012, l_hip_pitch: 1.2783, l_knee: 0.2462, l_ankle_pitch: -0.4298, l_ankle_roll: -0.0975, r_hip_yaw: 0.0176, r_hip_roll: -0.0535, r_hip_pitch: 1.1118, r_knee: 1.0564, r_ankle_pitch: 0.5443,
    r_ankle_roll: 0.0899}
- beat: 9
  pose: {head_pan: -0.0058, head_tilt: 0.0534, l_shoulder_pitch: 0.7883, l_shoulder_roll: -0.0161, l_elbow: 1.1932, r_shoulder_pitch: 0.5885, r_shoulder_roll: -0.2377, r_elbow: 1.9124, l_hip_yaw: 0.1234,
    l_hip_roll: 0.086, l_hip_pitch: 1.276, l_knee: 0.2466, l_ankle_pitch: -0.4281, l_ankle_roll: -0.0917, r_hip_yaw: 0.0176, r_hip_roll: -0.0687, r_hip_pitch: 1.1155, r_knee: 1.0587, r_ankle_pitch: 0.5436,
    r_ankle_roll: 0.0956}
- beat: 9.125
  pose: {head_pan: -0.0055, head_tilt: 0.0531, l_shoulder_pitch: 0.7911, l_shoulder_roll: -0.0137, l_elbow: 1.1951, r_shoulder_pitch: 0.5865, r_shoulder_roll: -0.2284, r_elbow: 1.9107, l_hip_yaw: 0.1227,
    l_hip_roll: 0.0704, l_hip_pitch: 1.274, l_knee: 0.2467, l_ankle_pitch: -0.4265, l_ankle_roll: -0.0857, r_hip_yaw: 0.0168, r_hip_roll: -0.0842, r_hip_pitch: 1.1198, r_knee: 1.0617, r_ankle_pitch: 0.5434,
    r_ankle_roll: 0.1016}
- beat: 9.25
  pose: {head_pan: -0.0042, head_tilt: 0.0507, l_shoulder_pitch: 0.7918, l_shoulder_roll: -0.0127, l_elbow: 1.1964, r_shoulder_pitch: 0.5829, r_shoulder_roll: -0.2223, r_elbow: 1.9097, l_hip_yaw: 0.1213,
    l_hip_roll: 0.0548, l_hip_pitch: 1.2709, l_knee: 0.2471, l_ankle_pitch: -0.4244, l_ankle_roll: -0.0797, r_hip_yaw: 0.0156, r_hip_roll: -0.0999, r_hip_pitch: 1.1225, r_knee: 1.0643, r_ankle_pitch: 0.5435,
    r_ankle_roll: 0.1076}
- beat: 9.375
  pose: {head_pan: -0.003, head_tilt: 0.0467, l_shoulder_pitch: 0.7927, l_shoulder_roll: -0.0128, l_elbow: 1.1961, r_shoulder_pitch: 0.5799, r_shoulder_roll: -0.2199, r_elbow: 1.9096, l_hip_yaw: 0.1196,
    l_hip_roll: 0.0403, l_hip_pitch: 1.2669, l_knee: 0.2478, l_ankle_pitch: -0.422, l_ankle_roll: -0.074, r_hip_yaw: 0.014, r_hip_roll: -0.1145, r_hip_pitch: 1.1234, r_knee: 1.0664, r_ankle_pitch: 0.544,
    r_ankle_roll: 0.1133}
- beat: 9.5
  pose: {head_pan: -0.0015, head_tilt: 0.0414, l_shoulder_pitch: 0.7918, l_shoulder_roll: -0.0136, l_elbow: 1.1961, r_shoulder_pitch: 0.5791, r_shoulder_roll: -0.2208, r_elbow: 1.9081, l_hip_yaw: 0.1184,
    l_hip_roll: 0.0268, l_hip_pitch: 1.2612, l_knee: 0.249, l_ankle_pitch: -0.4186, l_ankle_roll: -0.0687, r_hip_yaw: 0.0132, r_hip_roll: -0.1283, r_hip_pitch: 1.1213, r_knee: 1.0666, r_ankle_pitch: 0.5442,
    r_ankle_roll: 0.1186}
- beat: 9.625
  pose: {head_pan: 0.0005, head_tilt: 0.035, l_shoulder_pitch: 0.7872, l_shoulder_roll: -0.0138, l_elbow: 1.1971, r_shoulder_pitch: 0.5782, r_shoulder_roll: -0.2232, r_elbow: 1.9062, l_hip_yaw: 0.1184,
    l_hip_roll: 0.0148, l_hip_pitch: 1.253, l_knee: 0.2511, l_ankle_pitch: -0.4137, l_ankle_roll: -0.0638, r_hip_yaw: 0.0139, r_hip_roll: -0.1407, r_hip_pitch: 1.1145, r_knee: 1.0636, r_ankle_pitch: 0.5439,
    r_ankle_roll: 0.1234}
- beat: 9.75
  pose: {head_pan: 0.0022, head_tilt: 0.029, l_shoulder_pitch: 0.7804, l_shoulder_roll: -0.013, l_elbow: 1.1971, r_shoulder_pitch: 0.5737, r_shoulder_roll: -0.2253, r_elbow: 1.9055, l_hip_yaw: 0.1198, l_hip_roll: 0.0065,
    l_hip_pitch: 1.2426, l_knee: 0.2543, l_ankle_pitch: -0.4074, l_ankle_roll: -0.0604, r_hip_yaw: 0.0165, r_hip_roll: -0.1496, r_hip_pitch: 1.1025, r_knee: 1.0571, r_ankle_pitch: 0.5429, r_ankle_roll: 0.1266}
- beat: 9.875
  pose: {head_pan: 0.0022, head_tilt: 0.0248, l_shoulder_pitch: 0.7745, l_shoulder_roll: -0.0114, l_elbow: 1.1954, r_shoulder_pitch: 0.5643, r_shoulder_roll: -0.2259, r_elbow: 1.9056, l_hip_yaw: 0.1219,
    l_hip_roll: 0.0036, l_hip_pitch: 1.2318, l_knee: 0.2579, l_ankle_pitch: -0.401, l_ankle_roll: -0.0591, r_hip_yaw: 0.02, r_hip_roll: -0.153, r_hip_pitch: 1.0874, r_knee: 1.0487, r_ankle_pitch: 0.5418,
    r_ankle_roll: 0.1275}
- beat: 10
  pose: {head_pan: 0.0003, head_tilt: 0.0239, l_shoulder_pitch: 0.7715, l_shoulder_roll: -0.0091, l_elbow: 1.1929, r_shoulder_pitch: 0.5507, r_shoulder_roll: -0.2249, r_elbow: 1.9057, l_hip_yaw: 0.124,
    l_hip_roll: 0.0089, l_hip_pitch: 1.223, l_knee: 0.2614, l_ankle_pitch: -0.3958, l_ankle_roll: -0.061, r_hip_yaw: 0.0235, r_hip_roll: -0.1481, r_hip_pitch: 1.0715, r_knee: 1.0397, r_ankle_pitch: 0.5411,
    r_ankle_roll: 0.1252}
- beat: 10.125
  pose: {head_pan: -0.0021, head_tilt: 0.0256, l_shoulder_pitch: 0.7714, l_shoulder_roll: -0.0052, l_elbow: 1.1922, r_shoulder_pitch: 0.539, r_shoulder_roll: -0.2236, r_elbow: 1.9064, l_hip_yaw: 0.1256,
    l_hip_roll: 0.0195, l_hip_pitch: 1.2172, l_knee: 0.2641, l_ankle_pitch: -0.3925, l_ankle_roll: -0.065, r_hip_yaw: 0.0263, r_hip_roll: -0.1378, r_hip_pitch: 1.0578, r_knee: 1.0319, r_ankle_pitch: 0.5406,
    r_ankle_roll: 0.1208}
- beat: 10.25
  pose: {head_pan: -0.0042, head_tilt: 0.0311, l_shoulder_pitch: 0.7756, l_shoulder_roll: 0.0011, l_elbow: 1.1937, r_shoulder_pitch: 0.5355, r_shoulder_roll: -0.2225, r_elbow: 1.9097, l_hip_yaw: 0.126,
    l_hip_roll: 0.033, l_hip_pitch: 1.2161, l_knee: 0.2652, l_ankle_pitch: -0.3923, l_ankle_roll: -0.0703, r_hip_yaw: 0.0273, r_hip_roll: -0.1243, r_hip_pitch: 1.0501, r_knee: 1.0278, r_ankle_pitch: 0.5408,
    r_ankle_roll: 0.1153}
- beat: 10.375
  pose: {head_pan: -0.0061, head_tilt: 0.0388, l_shoulder_pitch: 0.7837, l_shoulder_roll: 0.0075, l_elbow: 1.1971, r_shoulder_pitch: 0.5404, r_shoulder_roll: -0.2223, r_elbow: 1.9146, l_hip_yaw: 0.1244,
    l_hip_roll: 0.046, l_hip_pitch: 1.2187, l_knee: 0.2649, l_ankle_pitch: -0.3946, l_ankle_roll: -0.0755, r_hip_yaw: 0.0258, r_hip_roll: -0.1112, r_hip_pitch: 1.0486, r_knee: 1.0284, r_ankle_pitch: 0.5422,
    r_ankle_roll: 0.11}
- beat: 10.5
  pose: {head_pan: -0.0085, head_tilt: 0.0473, l_shoulder_pitch: 0.7933, l_shoulder_roll: 0.0113, l_elbow: 1.2045, r_shoulder_pitch: 0.5537, r_shoulder_roll: -0.2237, r_elbow: 1.9177, l_hip_yaw: 0.1211,
    l_hip_roll: 0.0565, l_hip_pitch: 1.2247, l_knee: 0.2631, l_ankle_pitch: -0.3991, l_ankle_roll: -0.0797, r_hip_yaw: 0.022, r_hip_roll: -0.1005, r_hip_pitch: 1.0538, r_knee: 1.0338, r_ankle_pitch: 0.5447,
    r_ankle_roll: 0.106}
- beat: 10.625
  pose: {head_pan: -0.0114, head_tilt: 0.0545, l_shoulder_pitch: 0.8028, l_shoulder_roll: 0.0121, l_elbow: 1.2161, r_shoulder_pitch: 0.5712, r_shoulder_roll: -0.2262, r_elbow: 1.9182, l_hip_yaw: 0.1172,
    l_hip_roll: 0.0649, l_hip_pitch: 1.233, l_knee: 0.2603, l_ankle_pitch: -0.405, l_ankle_roll: -0.0832, r_hip_yaw: 0.0172, r_hip_roll: -0.0919, r_hip_pitch: 1.0635, r_knee: 1.0419, r_ankle_pitch: 0.5475,
    r_ankle_roll: 0.1028}
- beat: 10.75
  pose: {head_pan: -0.0142, head_tilt: 0.0588, l_shoulder_pitch: 0.8134, l_shoulder_roll: 0.0106, l_elbow: 1.2282, r_shoulder_pitch: 0.5888, r_shoulder_roll: -0.2286, r_elbow: 1.9176, l_hip_yaw: 0.113,
    l_hip_roll: 0.0731, l_hip_pitch: 1.2427, l_knee: 0.2569, l_ankle_pitch: -0.4117, l_ankle_roll: -0.0866, r_hip_yaw: 0.0118, r_hip_roll: -0.0834, r_hip_pitch: 1.0755, r_knee: 1.0515, r_ankle_pitch: 0.5507,
    r_ankle_roll: 0.0998}
- beat: 10.875
  pose: {head_pan: -0.0164, head_tilt: 0.0606, l_shoulder_pitch: 0.8255, l_shoulder_roll: 0.008, l_elbow: 1.2369, r_shoulder_pitch: 0.6018, r_shoulder_roll: -0.2297, r_elbow: 1.9176, l_hip_yaw: 0.1083,
    l_hip_roll: 0.0829, l_hip_pitch: 1.252, l_knee: 0.2535, l_ankle_pitch: -0.4184, l_ankle_roll: -0.0906, r_hip_yaw: 0.0061, r_hip_roll: -0.0734, r_hip_pitch: 1.0863, r_knee: 1.061, r_ankle_pitch: 0.5543,
    r_ankle_roll: 0.0961}
- beat: 11
  pose: {head_pan: -0.0176, head_tilt: 0.061, l_shoulder_pitch: 0.836, l_shoulder_roll: 0.0045, l_elbow: 1.2415, r_shoulder_pitch: 0.6067, r_shoulder_roll: -0.23, r_elbow: 1.9186, l_hip_yaw: 0.1025, l_hip_roll: 0.0947,
    l_hip_pitch: 1.2582, l_knee: 0.2511, l_ankle_pitch: -0.4236, l_ankle_roll: -0.0954, r_hip_yaw: -0.0003, r_hip_roll: -0.0616, r_hip_pitch: 1.0917, r_knee: 1.0686, r_ankle_pitch: 0.5587, r_ankle_roll: 0.0916}
- beat: 11.125
  pose: {head_pan: -0.0176, head_tilt: 0.0615, l_shoulder_pitch: 0.8412, l_shoulder_roll: 0.0001, l_elbow: 1.2433, r_shoulder_pitch: 0.6033, r_shoulder_roll: -0.2307, r_elbow: 1.9206, l_hip_yaw: 0.0953,
    l_hip_roll: 0.1076, l_hip_pitch: 1.2593, l_knee: 0.2503, l_ankle_pitch: -0.426, l_ankle_roll: -0.1006, r_hip_yaw: -0.0075, r_hip_roll: -0.0491, r_hip_pitch: 1.0891, r_knee: 1.0732, r_ankle_pitch: 0.5641,
    r_ankle_roll: 0.0868}
- beat: 11.25
  pose: {head_pan: -0.0168, head_tilt: 0.0625, l_shoulder_pitch: 0.8396, l_shoulder_roll: -0.0059, l_elbow: 1.2433, r_shoulder_pitch: 0.5947, r_shoulder_roll: -0.2327, r_elbow: 1.9229, l_hip_yaw: 0.0864,
    l_hip_roll: 0.1198, l_hip_pitch: 1.2554, l_knee: 0.2511, l_ankle_pitch: -0.4257, l_ankle_roll: -0.1052, r_hip_yaw: -0.0157, r_hip_roll: -0.0375, r_hip_pitch: 1.0792, r_knee: 1.0751, r_ankle_pitch: 0.5702,
    r_ankle_roll: 0.0822}
- beat: 11.375
  pose: {head_pan: -0.0158, head_tilt: 0.0641, l_shoulder_pitch: 0.8322, l_shoulder_roll: -0.013, l_elbow: 1.2415, r_shoulder_pitch: 0.5846, r_shoulder_roll: -0.2363, r_elbow: 1.9246, l_hip_yaw: 0.076,
    l_hip_roll: 0.1289, l_hip_pitch: 1.2476, l_knee: 0.2532, l_ankle_pitch: -0.4232, l_ankle_roll: -0.1086, r_hip_yaw: -0.025, r_hip_roll: -0.0291, r_hip_pitch: 1.0648, r_knee: 1.0756, r_ankle_pitch: 0.577,
    r_ankle_roll: 0.0788}
- beat: 11.5
  pose: {head_pan: -0.0152, head_tilt: 0.0662, l_shoulder_pitch: 0.8208, l_shoulder_roll: -0.0193, l_elbow: 1.2388, r_shoulder_pitch: 0.5759, r_shoulder_roll: -0.2407, r_elbow: 1.9247, l_hip_yaw: 0.0654,
    l_hip_roll: 0.133, l_hip_pitch: 1.238, l_knee: 0.2559, l_ankle_pitch: -0.4194, l_ankle_roll: -0.1099, r_hip_yaw: -0.0341, r_hip_roll: -0.0258, r_hip_pitch: 1.0497, r_knee: 1.0758, r_ankle_pitch: 0.5835,
    r_ankle_roll: 0.0774}
- beat: 11.625
  pose: {head_pan: -0.0156, head_tilt: 0.0685, l_shoulder_pitch: 0.8069, l_shoulder_roll: -0.0235, l_elbow: 1.236, r_shoulder_pitch: 0.5702, r_shoulder_roll: -0.245, r_elbow: 1.9238, l_hip_yaw: 0.0567,
    l_hip_roll: 0.1312, l_hip_pitch: 1.2284, l_knee: 0.2587, l_ankle_pitch: -0.4151, l_ankle_roll: -0.1089, r_hip_yaw: -0.0414, r_hip_roll: -0.0281, r_hip_pitch: 1.0367, r_knee: 1.0756, r_ankle_pitch: 0.5885,
    r_ankle_roll: 0.0782}
- beat: 11.75
  pose: {head_pan: -0.0169, head_tilt: 0.0712, l_shoulder_pitch: 0.7941, l_shoulder_roll: -0.026, l_elbow: 1.2341, r_shoulder_pitch: 0.5685, r_shoulder_roll: -0.2492, r_elbow: 1.9233, l_hip_yaw: 0.0511,
    l_hip_roll: 0.1251, l_hip_pitch: 1.2212, l_knee: 0.2608, l_ankle_pitch: -0.4115, l_ankle_roll: -0.1062, r_hip_yaw: -0.046, r_hip_roll: -0.0346, r_hip_pitch: 1.029, r_knee: 1.0761, r_ankle_pitch: 0.5916,
    r_ankle_roll: 0.0806}
- beat: 11.875
  pose: {head_pan: -0.0192, head_tilt: 0.0746, l_shoulder_pitch: 0.7866, l_shoulder_roll: -0.0268, l_elbow: 1.2343, r_shoulder_pitch: 0.5743, r_shoulder_roll: -0.2532, r_elbow: 1.9224, l_hip_yaw: 0.0503,
    l_hip_roll: 0.1155, l_hip_pitch: 1.2202, l_knee: 0.261, l_ankle_pitch: -0.4106, l_ankle_roll: -0.1024, r_hip_yaw: -0.0468, r_hip_roll: -0.0441, r_hip_pitch: 1.0317, r_knee: 1.0786, r_ankle_pitch: 0.592,
    r_ankle_roll: 0.0843}
- beat: 12
  pose: {head_pan: -0.022, head_tilt: 0.0778, l_shoulder_pitch: 0.7842, l_shoulder_roll: -0.0255, l_elbow: 1.2341, r_shoulder_pitch: 0.5854, r_shoulder_roll: -0.2552, r_elbow: 1.9191, l_hip_yaw: 0.0538,
    l_hip_roll: 0.1052, l_hip_pitch: 1.2245, l_knee: 0.2596, l_ankle_pitch: -0.4121, l_ankle_roll: -0.0984, r_hip_yaw: -0.0439, r_hip_roll: -0.0539, r_hip_pitch: 1.0425, r_knee: 1.082, r_ankle_pitch: 0.5898,
    r_ankle_roll: 0.0883}
- beat: 12.125
  pose: {head_pan: -0.026, head_tilt: 0.079, l_shoulder_pitch: 0.7846, l_shoulder_roll: -0.0224, l_elbow: 1.2289, r_shoulder_pitch: 0.5925, r_shoulder_roll: -0.2525, r_elbow: 1.9144, l_hip_yaw: 0.0609,
    l_hip_roll: 0.0973, l_hip_pitch: 1.2313, l_knee: 0.2574, l_ankle_pitch: -0.4146, l_ankle_roll: -0.0955, r_hip_yaw: -0.038, r_hip_roll: -0.0612, r_hip_pitch: 1.0555, r_knee: 1.0834, r_ankle_pitch: 0.5853,
    r_ankle_roll: 0.0913}
- beat: 12.25
  pose: {head_pan: -0.0311, head_tilt: 0.0796, l_shoulder_pitch: 0.7825, l_shoulder_roll: -0.0192, l_elbow: 1.2216, r_shoulder_pitch: 0.592, r_shoulder_roll: -0.2473, r_elbow: 1.9121, l_hip_yaw: 0.0692,
    l_hip_roll: 0.0923, l_hip_pitch: 1.2374, l_knee: 0.2556, l_ankle_pitch: -0.4165, l_ankle_roll: -0.0936, r_hip_yaw: -0.0306, r_hip_roll: -0.0657, r_hip_pitch: 1.0658, r_knee: 1.0818, r_ankle_pitch: 0.58,
    r_ankle_roll: 0.0931}
- beat: 12.375
  pose: {head_pan: -0.0395, head_tilt: 0.0809, l_shoulder_pitch: 0.7773, l_shoulder_roll: -0.0156, l_elbow: 1.217, r_shoulder_pitch: 0.587, r_shoulder_roll: -0.2405, r_elbow: 1.9128, l_hip_yaw: 0.0784,
    l_hip_roll: 0.0926, l_hip_pitch: 1.2437, l_knee: 0.2541, l_ankle_pitch: -0.4182, l_ankle_roll: -0.0939, r_hip_yaw: -0.0224, r_hip_roll: -0.0648, r_hip_pitch: 1.0734, r_knee: 1.0777, r_ankle_pitch: 0.5741,
    r_ankle_roll: 0.0929}
- beat: 12.5
  pose: {head_pan: -0.0515, head_tilt: 0.0816, l_shoulder_pitch: 0.7742, l_shoulder_roll: -0.0121, l_elbow: 1.2137, r_shoulder_pitch: 0.5806, r_shoulder_roll: -0.233, r_elbow: 1.915, l_hip_yaw: 0.0865,
    l_hip_roll: 0.0994, l_hip_pitch: 1.2512, l_knee: 0.2523, l_ankle_pitch: -0.421, l_ankle_roll: -0.0968, r_hip_yaw: -0.0153, r_hip_roll: -0.0574, r_hip_pitch: 1.0801, r_knee: 1.0737, r_ankle_pitch: 0.5692,
    r_ankle_roll: 0.0901}
- beat: 12.625
  pose: {head_pan: -0.0651, head_tilt: 0.0798, l_shoulder_pitch: 0.7745, l_shoulder_roll: -0.0101, l_elbow: 1.2131, r_shoulder_pitch: 0.5738, r_shoulder_roll: -0.2277, r_elbow: 1.9185, l_hip_yaw: 0.0916,
    l_hip_roll: 0.1126, l_hip_pitch: 1.2595, l_knee: 0.2503, l_ankle_pitch: -0.425, l_ankle_roll: -0.1023, r_hip_yaw: -0.0113, r_hip_roll: -0.0439, r_hip_pitch: 1.0856, r_knee: 1.0716, r_ankle_pitch: 0.5666,
    r_ankle_roll: 0.0849}
- beat: 12.75
  pose: {head_pan: -0.0777, head_tilt: 0.0762, l_shoulder_pitch: 0.7749, l_shoulder_roll: -0.0102, l_elbow: 1.2184, r_shoulder_pitch: 0.5704, r_shoulder_roll: -0.227, r_elbow: 1.9225, l_hip_yaw: 0.0945,
    l_hip_roll: 0.128, l_hip_pitch: 1.2679, l_knee: 0.2481, l_ankle_pitch: -0.4295, l_ankle_roll: -0.1086, r_hip_yaw: -0.0096, r_hip_roll: -0.0283, r_hip_pitch: 1.0906, r_knee: 1.0713, r_ankle_pitch: 0.5657,
    r_ankle_roll: 0.079}
- beat: 12.875
  pose: {head_pan: -0.0882, head_tilt: 0.0709, l_shoulder_pitch: 0.7754, l_shoulder_roll: -0.0119, l_elbow: 1.23, r_shoulder_pitch: 0.5738, r_shoulder_roll: -0.2311, r_elbow: 1.9255, l_hip_yaw: 0.0969,
    l_hip_roll: 0.1426, l_hip_pitch: 1.2773, l_knee: 0.2456, l_ankle_pitch: -0.4347, l_ankle_roll: -0.1146, r_hip_yaw: -0.0084, r_hip_roll: -0.0136, r_hip_pitch: 1.0975, r_knee: 1.0725, r_ankle_pitch: 0.5652,
    r_ankle_roll: 0.0736}
- beat: 13
  pose: {head_pan: -0.097, head_tilt: 0.0627, l_shoulder_pitch: 0.7775, l_shoulder_roll: -0.0138, l_elbow: 1.2446, r_shoulder_pitch: 0.5818, r_shoulder_roll: -0.2368, r_elbow: 1.9267, l_hip_yaw: 0.101,
    l_hip_roll: 0.1559, l_hip_pitch: 1.2884, l_knee: 0.2426, l_ankle_pitch: -0.4405, l_ankle_roll: -0.1201, r_hip_yaw: -0.006, r_hip_roll: 0.0001, r_hip_pitch: 1.1072, r_knee: 1.0742, r_ankle_pitch: 0.5639,
    r_ankle_roll: 0.0687}
- beat: 13.125
  pose: {head_pan: -0.1034, head_tilt: 0.0524, l_shoulder_pitch: 0.7831, l_shoulder_roll: -0.0156, l_elbow: 1.2578, r_shoulder_pitch: 0.59, r_shoulder_roll: -0.2409, r_elbow: 1.9271, l_hip_yaw: 0.1076,
    l_hip_roll: 0.1687, l_hip_pitch: 1.301, l_knee: 0.2391, l_ankle_pitch: -0.4469, l_ankle_roll: -0.1255, r_hip_yaw: -0.0013, r_hip_roll: 0.0131, r_hip_pitch: 1.119, r_knee: 1.0751, r_ankle_pitch: 0.561,
    r_ankle_roll: 0.064}
- beat: 13.25
  pose: {head_pan: -0.1075, head_tilt: 0.043, l_shoulder_pitch: 0.7914, l_shoulder_roll: -0.0176, l_elbow: 1.2662, r_shoulder_pitch: 0.5952, r_shoulder_roll: -0.2423, r_elbow: 1.9275, l_hip_yaw: 0.1164,
    l_hip_roll: 0.1805, l_hip_pitch: 1.3138, l_knee: 0.2357, l_ankle_pitch: -0.453, l_ankle_roll: -0.1306, r_hip_yaw: 0.0054, r_hip_roll: 0.0254, r_hip_pitch: 1.131, r_knee: 1.0743, r_ankle_pitch: 0.5569,
    r_ankle_roll: 0.0597}
- beat: 13.375
  pose: {head_pan: -0.1104, head_tilt: 0.0357, l_shoulder_pitch: 0.8012, l_shoulder_roll: -0.0194, l_elbow: 1.2685, r_shoulder_pitch: 0.5982, r_shoulder_roll: -0.2414, r_elbow: 1.9274, l_hip_yaw: 0.1269,
    l_hip_roll: 0.1907, l_hip_pitch: 1.3254, l_knee: 0.2327, l_ankle_pitch: -0.4581, l_ankle_roll: -0.1351, r_hip_yaw: 0.014, r_hip_roll: 0.036, r_hip_pitch: 1.1415, r_knee: 1.0713, r_ankle_pitch: 0.5514,
    r_ankle_roll: 0.056}
- beat: 13.5
  pose: {head_pan: -0.1134, head_tilt: 0.0302, l_shoulder_pitch: 0.8122, l_shoulder_roll: -0.0205, l_elbow: 1.2639, r_shoulder_pitch: 0.5997, r_shoulder_roll: -0.2394, r_elbow: 1.9263, l_hip_yaw: 0.1382,
    l_hip_roll: 0.1989, l_hip_pitch: 1.335, l_knee: 0.2303, l_ankle_pitch: -0.462, l_ankle_roll: -0.1387, r_hip_yaw: 0.0237, r_hip_roll: 0.0445, r_hip_pitch: 1.1498, r_knee: 1.0663, r_ankle_pitch: 0.5452,
    r_ankle_roll: 0.053}
- beat: 13.625
  pose: {head_pan: -0.1164, head_tilt: 0.026, l_shoulder_pitch: 0.8224, l_shoulder_roll: -0.0212, l_elbow: 1.2554, r_shoulder_pitch: 0.5988, r_shoulder_roll: -0.2378, r_elbow: 1.9253, l_hip_yaw: 0.1483,
    l_hip_roll: 0.205, l_hip_pitch: 1.342, l_knee: 0.2287, l_ankle_pitch: -0.4646, l_ankle_roll: -0.1413, r_hip_yaw: 0.0325, r_hip_roll: 0.0508, r_hip_pitch: 1.1551, r_knee: 1.0606, r_ankle_pitch: 0.5394,
    r_ankle_roll: 0.0508}
- beat: 13.75
  pose: {head_pan: -0.1182, head_tilt: 0.0232, l_shoulder_pitch: 0.8274, l_shoulder_roll: -0.0214, l_elbow: 1.248, r_shoulder_pitch: 0.5948, r_shoulder_roll: -0.2379, r_elbow: 1.9253, l_hip_yaw: 0.1553,
    l_hip_roll: 0.2075, l_hip_pitch: 1.3448, l_knee: 0.2282, l_ankle_pitch: -0.4651, l_ankle_roll: -0.1424, r_hip_yaw: 0.039, r_hip_roll: 0.0536, r_hip_pitch: 1.1563, r_knee: 1.055, r_ankle_pitch: 0.535,
    r_ankle_roll: 0.0499}
- beat: 13.875
  pose: {head_pan: -0.1178, head_tilt: 0.0226, l_shoulder_pitch: 0.8248, l_shoulder_roll: -0.0214, l_elbow: 1.2449, r_shoulder_pitch: 0.5896, r_shoulder_roll: -0.2395, r_elbow: 1.9268, l_hip_yaw: 0.1589,
    l_hip_roll: 0.2054, l_hip_pitch: 1.3429, l_knee: 0.229, l_ankle_pitch: -0.4633, l_ankle_roll: -0.1413, r_hip_yaw: 0.0429, r_hip_roll: 0.0515, r_hip_pitch: 1.1534, r_knee: 1.0496, r_ankle_pitch: 0.5319,
    r_ankle_roll: 0.0508}
- beat: 14
  pose: {head_pan: -0.1152, head_tilt: 0.0251, l_shoulder_pitch: 0.8158, l_shoulder_roll: -0.0213, l_elbow: 1.2465, r_shoulder_pitch: 0.5854, r_shoulder_roll: -0.2421, r_elbow: 1.9304, l_hip_yaw: 0.1591,
    l_hip_roll: 0.1979, l_hip_pitch: 1.3371, l_knee: 0.2308, l_ankle_pitch: -0.4597, l_ankle_roll: -0.138, r_hip_yaw: 0.0439, r_hip_roll: 0.044, r_hip_pitch: 1.1478, r_knee: 1.0456, r_ankle_pitch: 0.5304,
    r_ankle_roll: 0.0537}
- beat: 14.125
  pose: {head_pan: -0.112, head_tilt: 0.03, l_shoulder_pitch: 0.8072, l_shoulder_roll: -0.0208, l_elbow: 1.2495, r_shoulder_pitch: 0.5816, r_shoulder_roll: -0.2434, r_elbow: 1.9351, l_hip_yaw: 0.1564, l_hip_roll: 0.1879,
    l_hip_pitch: 1.3312, l_knee: 0.2327, l_ankle_pitch: -0.4563, l_ankle_roll: -0.1336, r_hip_yaw: 0.0424, r_hip_roll: 0.034, r_hip_pitch: 1.1438, r_knee: 1.045, r_ankle_pitch: 0.5307, r_ankle_roll: 0.0574}
- beat: 14.25
  pose: {head_pan: -0.108, head_tilt: 0.0365, l_shoulder_pitch: 0.8029, l_shoulder_roll: -0.0206, l_elbow: 1.2514, r_shoulder_pitch: 0.5788, r_shoulder_roll: -0.2417, r_elbow: 1.9355, l_hip_yaw: 0.1512,
    l_hip_roll: 0.1776, l_hip_pitch: 1.3274, l_knee: 0.2336, l_ankle_pitch: -0.4545, l_ankle_roll: -0.1294, r_hip_yaw: 0.0379, r_hip_roll: 0.0238, r_hip_pitch: 1.1439, r_knee: 1.0493, r_ankle_pitch: 0.5332,
    r_ankle_roll: 0.0611}
- beat: 14.375
  pose: {head_pan: -0.1032, head_tilt: 0.043, l_shoulder_pitch: 0.7981, l_shoulder_roll: -0.0222, l_elbow: 1.2543, r_shoulder_pitch: 0.5768, r_shoulder_roll: -0.2403, r_elbow: 1.9321, l_hip_yaw: 0.1452,
    l_hip_roll: 0.1682, l_hip_pitch: 1.325, l_knee: 0.234, l_ankle_pitch: -0.4537, l_ankle_roll: -0.1256, r_hip_yaw: 0.0324, r_hip_roll: 0.0146, r_hip_pitch: 1.1459, r_knee: 1.0553, r_ankle_pitch: 0.5364,
    r_ankle_roll: 0.0646}
- beat: 14.5
  pose: {head_pan: -0.0995, head_tilt: 0.0478, l_shoulder_pitch: 0.7901, l_shoulder_roll: -0.026, l_elbow: 1.2602, r_shoulder_pitch: 0.5753, r_shoulder_roll: -0.2439, r_elbow: 1.9307, l_hip_yaw: 0.1395,
    l_hip_roll: 0.1611, l_hip_pitch: 1.3236, l_knee: 0.2339, l_ankle_pitch: -0.4535, l_ankle_roll: -0.1226, r_hip_yaw: 0.0271, r_hip_roll: 0.0076, r_hip_pitch: 1.148, r_knee: 1.0609, r_ankle_pitch: 0.5396,
    r_ankle_roll: 0.0673}
- beat: 14.625
  pose: {head_pan: -0.0974, head_tilt: 0.0511, l_shoulder_pitch: 0.7844, l_shoulder_roll: -0.03, l_elbow: 1.2654, r_shoulder_pitch: 0.576, r_shoulder_roll: -0.2508, r_elbow: 1.9318, l_hip_yaw: 0.1343, l_hip_roll: 0.1563,
    l_hip_pitch: 1.3241, l_knee: 0.2334, l_ankle_pitch: -0.4542, l_ankle_roll: -0.1206, r_hip_yaw: 0.022, r_hip_roll: 0.0029, r_hip_pitch: 1.1517, r_knee: 1.0671, r_ankle_pitch: 0.5427, r_ankle_roll: 0.0693}
- beat: 14.75
  pose: {head_pan: -0.0956, head_tilt: 0.053, l_shoulder_pitch: 0.7845, l_shoulder_roll: -0.032, l_elbow: 1.2665, r_shoulder_pitch: 0.5795, r_shoulder_roll: -0.2579, r_elbow: 1.9322, l_hip_yaw: 0.1294,
    l_hip_roll: 0.1534, l_hip_pitch: 1.3269, l_knee: 0.2323, l_ankle_pitch: -0.4564, l_ankle_roll: -0.1195, r_hip_yaw: 0.0167, r_hip_roll: 0.0002, r_hip_pitch: 1.1582, r_knee: 1.0748, r_ankle_pitch: 0.5461,
    r_ankle_roll: 0.0705}
- beat: 14.875
  pose: {head_pan: -0.0936, head_tilt: 0.0538, l_shoulder_pitch: 0.787, l_shoulder_roll: -0.0318, l_elbow: 1.2655, r_shoulder_pitch: 0.5838, r_shoulder_roll: -0.2638, r_elbow: 1.9317, l_hip_yaw: 0.1247,
    l_hip_roll: 0.1513, l_hip_pitch: 1.3304, l_knee: 0.2308, l_ankle_pitch: -0.4591, l_ankle_roll: -0.1188, r_hip_yaw: 0.0115, r_hip_roll: -0.0018, r_hip_pitch: 1.1656, r_knee: 1.083, r_ankle_pitch: 0.5494,
    r_ankle_roll: 0.0713}
- beat: 15
  pose: {head_pan: -0.0919, head_tilt: 0.054, l_shoulder_pitch: 0.7903, l_shoulder_roll: -0.0294, l_elbow: 1.2643, r_shoulder_pitch: 0.588, r_shoulder_roll: -0.2677, r_elbow: 1.9316, l_hip_yaw: 0.1208,
    l_hip_roll: 0.15, l_hip_pitch: 1.334, l_knee: 0.2293, l_ankle_pitch: -0.4617, l_ankle_roll: -0.1185, r_hip_yaw: 0.0071, r_hip_roll: -0.0029, r_hip_pitch: 1.1726, r_knee: 1.0904, r_ankle_pitch: 0.5524,
    r_ankle_roll: 0.0718}
- beat: 15.125
  pose: {head_pan: -0.0909, head_tilt: 0.0543, l_shoulder_pitch: 0.7937, l_shoulder_roll: -0.0255, l_elbow: 1.2632, r_shoulder_pitch: 0.5902, r_shoulder_roll: -0.2693, r_elbow: 1.9318, l_hip_yaw: 0.1174,
    l_hip_roll: 0.15, l_hip_pitch: 1.3376, l_knee: 0.2279, l_ankle_pitch: -0.4643, l_ankle_roll: -0.1187, r_hip_yaw: 0.0032, r_hip_roll: -0.0028, r_hip_pitch: 1.1789, r_knee: 1.0971, r_ankle_pitch: 0.5551,
    r_ankle_roll: 0.0718}
- beat: 15.25
  pose: {head_pan: -0.0901, head_tilt: 0.0551, l_shoulder_pitch: 0.7975, l_shoulder_roll: -0.0212, l_elbow: 1.2622, r_shoulder_pitch: 0.5903, r_shoulder_roll: -0.2688, r_elbow: 1.9319, l_hip_yaw: 0.114,
    l_hip_roll: 0.1517, l_hip_pitch: 1.3409, l_knee: 0.2266, l_ankle_pitch: -0.4668, l_ankle_roll: -0.1197, r_hip_yaw: -0.0006, r_hip_roll: -0.0011, r_hip_pitch: 1.1841, r_knee: 1.1032, r_ankle_pitch: 0.558,
    r_ankle_roll: 0.071}
- beat: 15.375
  pose: {head_pan: -0.0886, head_tilt: 0.0573, l_shoulder_pitch: 0.8012, l_shoulder_roll: -0.0176, l_elbow: 1.2621, r_shoulder_pitch: 0.5897, r_shoulder_roll: -0.2677, r_elbow: 1.9319, l_hip_yaw: 0.1108,
    l_hip_roll: 0.1548, l_hip_pitch: 1.344, l_knee: 0.2253, l_ankle_pitch: -0.4692, l_ankle_roll: -0.1213, r_hip_yaw: -0.0043, r_hip_roll: 0.002, r_hip_pitch: 1.1883, r_knee: 1.1088, r_ankle_pitch: 0.5609,
    r_ankle_roll: 0.0697}
- beat: 15.5
  pose: {head_pan: -0.0849, head_tilt: 0.0625, l_shoulder_pitch: 0.8045, l_shoulder_roll: -0.0158, l_elbow: 1.2628, r_shoulder_pitch: 0.5886, r_shoulder_roll: -0.2675, r_elbow: 1.9323, l_hip_yaw: 0.1077,
    l_hip_roll: 0.1591, l_hip_pitch: 1.3465, l_knee: 0.2243, l_ankle_pitch: -0.4712, l_ankle_roll: -0.1233, r_hip_yaw: -0.0078, r_hip_roll: 0.0063, r_hip_pitch: 1.191, r_knee: 1.1135, r_ankle_pitch: 0.5638,
    r_ankle_roll: 0.068}
- beat: 15.625
  pose: {head_pan: -0.0762, head_tilt: 0.0713, l_shoulder_pitch: 0.8066, l_shoulder_roll: -0.0162, l_elbow: 1.264, r_shoulder_pitch: 0.5871, r_shoulder_roll: -0.269, r_elbow: 1.9329, l_hip_yaw: 0.1051,
    l_hip_roll: 0.1645, l_hip_pitch: 1.348, l_knee: 0.2236, l_ankle_pitch: -0.4727, l_ankle_roll: -0.1255, r_hip_yaw: -0.0106, r_hip_roll: 0.0114, r_hip_pitch: 1.1916, r_knee: 1.1164, r_ankle_pitch: 0.5663,
    r_ankle_roll: 0.066}
- beat: 15.75
  pose: {head_pan: -0.0611, head_tilt: 0.0814, l_shoulder_pitch: 0.8067, l_shoulder_roll: -0.0175, l_elbow: 1.2666, r_shoulder_pitch: 0.5854, r_shoulder_roll: -0.2716, r_elbow: 1.9335, l_hip_yaw: 0.1036,
    l_hip_roll: 0.1703, l_hip_pitch: 1.3486, l_knee: 0.2233, l_ankle_pitch: -0.4735, l_ankle_roll: -0.1279, r_hip_yaw: -0.0123, r_hip_roll: 0.017, r_hip_pitch: 1.1902, r_knee: 1.1173, r_ankle_pitch: 0.568,
    r_ankle_roll: 0.0638}
- beat: 15.875
  pose: {head_pan: -0.0412, head_tilt: 0.0884, l_shoulder_pitch: 0.8053, l_shoulder_roll: -0.019, l_elbow: 1.2706, r_shoulder_pitch: 0.5841, r_shoulder_roll: -0.2744, r_elbow: 1.9346, l_hip_yaw: 0.1034,
    l_hip_roll: 0.176, l_hip_pitch: 1.3489, l_knee: 0.2231, l_ankle_pitch: -0.4739, l_ankle_roll: -0.1303, r_hip_yaw: -0.0126, r_hip_roll: 0.0226, r_hip_pitch: 1.1882, r_knee: 1.1166, r_ankle_pitch: 0.5688,
    r_ankle_roll: 0.0616}
- beat: 16
  pose: {head_pan: -0.023, head_tilt: 0.0902, l_shoulder_pitch: 0.8042, l_shoulder_roll: -0.0203, l_elbow: 1.2741, r_shoulder_pitch: 0.5834, r_shoulder_roll: -0.2763, r_elbow: 1.9359, l_hip_yaw: 0.1041,
    l_hip_roll: 0.181, l_hip_pitch: 1.3497, l_knee: 0.223, l_ankle_pitch: -0.4743, l_ankle_roll: -0.1323, r_hip_yaw: -0.0121, r_hip_roll: 0.0275, r_hip_pitch: 1.1869, r_knee: 1.1155, r_ankle_pitch: 0.5688,
    r_ankle_roll: 0.0597}
