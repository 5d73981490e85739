# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_037_040
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 37-40, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0522, head_tilt: -0.1548, l_shoulder_pitch: 0.8745, l_shoulder_roll: 0.6975, l_elbow: 1.0234, r_shoulder_pitch: 1.6898, r_shoulder_roll: -0.1596, r_elbow: 1.8975, l_hip_yaw: 0.0078,
    l_hip_roll: -0.1447, l_hip_pitch: 0.8566, l_knee: 0.411, l_ankle_pitch: -0.2324, l_ankle_roll: 0.0755, r_hip_yaw: 0.0294, r_hip_roll: -0.0448, r_hip_pitch: 0.4118, r_knee: 0.9283, r_ankle_pitch: 0.7277,
    r_ankle_roll: -0.0267}
- beat: 0.125
  pose: {head_pan: -0.0507, head_tilt: -0.1573, l_shoulder_pitch: 0.8478, l_shoulder_roll: 0.683, l_elbow: 1.0426, r_shoulder_pitch: 1.6888, r_shoulder_roll: -0.1934, r_elbow: 1.9263, l_hip_yaw: 0.0102,
    l_hip_roll: -0.15, l_hip_pitch: 0.852, l_knee: 0.4131, l_ankle_pitch: -0.2286, l_ankle_roll: 0.0781, r_hip_yaw: 0.0315, r_hip_roll: -0.0503, r_hip_pitch: 0.4064, r_knee: 0.9268, r_ankle_pitch: 0.7286,
    r_ankle_roll: -0.0239}
- beat: 0.25
  pose: {head_pan: -0.0466, head_tilt: -0.1626, l_shoulder_pitch: 0.7707, l_shoulder_roll: 0.6526, l_elbow: 1.1196, r_shoulder_pitch: 1.6836, r_shoulder_roll: -0.2718, r_elbow: 1.9926, l_hip_yaw: 0.0105,
    l_hip_roll: -0.1609, l_hip_pitch: 0.8383, l_knee: 0.4204, l_ankle_pitch: -0.2176, l_ankle_roll: 0.0833, r_hip_yaw: 0.0307, r_hip_roll: -0.0616, r_hip_pitch: 0.3854, r_knee: 0.9194, r_ankle_pitch: 0.732,
    r_ankle_roll: -0.018}
- beat: 0.375
  pose: {head_pan: -0.042, head_tilt: -0.1658, l_shoulder_pitch: 0.6773, l_shoulder_roll: 0.6201, l_elbow: 1.23, r_shoulder_pitch: 1.6773, r_shoulder_roll: -0.3555, r_elbow: 2.043, l_hip_yaw: 0.0084, l_hip_roll: -0.1754,
    l_hip_pitch: 0.8173, l_knee: 0.4312, l_ankle_pitch: -0.2019, l_ankle_roll: 0.0899, r_hip_yaw: 0.0268, r_hip_roll: -0.0764, r_hip_pitch: 0.3525, r_knee: 0.9084, r_ankle_pitch: 0.7377, r_ankle_roll: -0.0107}
- beat: 0.5
  pose: {head_pan: -0.0402, head_tilt: -0.1631, l_shoulder_pitch: 0.6373, l_shoulder_roll: 0.6033, l_elbow: 1.3271, r_shoulder_pitch: 1.6715, r_shoulder_roll: -0.3745, r_elbow: 2.0174, l_hip_yaw: 0.0037,
    l_hip_roll: -0.1897, l_hip_pitch: 0.7961, l_knee: 0.4406, l_ankle_pitch: -0.1885, l_ankle_roll: 0.0956, r_hip_yaw: 0.0204, r_hip_roll: -0.0911, r_hip_pitch: 0.3208, r_knee: 0.9014, r_ankle_pitch: 0.7453,
    r_ankle_roll: -0.0043}
- beat: 0.625
  pose: {head_pan: -0.0409, head_tilt: -0.1567, l_shoulder_pitch: 0.6776, l_shoulder_roll: 0.6075, l_elbow: 1.3622, r_shoulder_pitch: 1.6651, r_shoulder_roll: -0.3141, r_elbow: 1.938, l_hip_yaw: -0.0011,
    l_hip_roll: -0.2009, l_hip_pitch: 0.7829, l_knee: 0.4438, l_ankle_pitch: -0.1833, l_ankle_roll: 0.099, r_hip_yaw: 0.0143, r_hip_roll: -0.1026, r_hip_pitch: 0.305, r_knee: 0.9044, r_ankle_pitch: 0.7528,
    r_ankle_roll: -0.0005}
- beat: 0.75
  pose: {head_pan: -0.042, head_tilt: -0.1526, l_shoulder_pitch: 0.7427, l_shoulder_roll: 0.6301, l_elbow: 1.3223, r_shoulder_pitch: 1.6579, r_shoulder_roll: -0.2272, r_elbow: 1.8708, l_hip_yaw: 0.0038,
    l_hip_roll: -0.2066, l_hip_pitch: 0.7789, l_knee: 0.4428, l_ankle_pitch: -0.1833, l_ankle_roll: 0.0997, r_hip_yaw: 0.019, r_hip_roll: -0.1087, r_hip_pitch: 0.3065, r_knee: 0.9113, r_ankle_pitch: 0.7552,
    r_ankle_roll: 0.0006}
- beat: 0.875
  pose: {head_pan: -0.0427, head_tilt: -0.1553, l_shoulder_pitch: 0.7458, l_shoulder_roll: 0.6434, l_elbow: 1.2817, r_shoulder_pitch: 1.6577, r_shoulder_roll: -0.1899, r_elbow: 1.8714, l_hip_yaw: 0.0254,
    l_hip_roll: -0.2074, l_hip_pitch: 0.7784, l_knee: 0.4436, l_ankle_pitch: -0.1803, l_ankle_roll: 0.0993, r_hip_yaw: 0.0407, r_hip_roll: -0.1099, r_hip_pitch: 0.3136, r_knee: 0.9104, r_ankle_pitch: 0.749,
    r_ankle_roll: 0.0006}
- beat: 1
  pose: {head_pan: -0.0439, head_tilt: -0.1613, l_shoulder_pitch: 0.6678, l_shoulder_roll: 0.6161, l_elbow: 1.3177, r_shoulder_pitch: 1.6736, r_shoulder_roll: -0.2389, r_elbow: 1.942, l_hip_yaw: 0.0543,
    l_hip_roll: -0.2057, l_hip_pitch: 0.776, l_knee: 0.449, l_ankle_pitch: -0.1713, l_ankle_roll: 0.0996, r_hip_yaw: 0.0695, r_hip_roll: -0.1089, r_hip_pitch: 0.3137, r_knee: 0.8978, r_ankle_pitch: 0.7375,
    r_ankle_roll: 0.0018}
- beat: 1.125
  pose: {head_pan: -0.0457, head_tilt: -0.164, l_shoulder_pitch: 0.5555, l_shoulder_roll: 0.5631, l_elbow: 1.4202, r_shoulder_pitch: 1.6986, r_shoulder_roll: -0.341, r_elbow: 2.0252, l_hip_yaw: 0.0792,
    l_hip_roll: -0.2049, l_hip_pitch: 0.7689, l_knee: 0.4582, l_ankle_pitch: -0.1579, l_ankle_roll: 0.1013, r_hip_yaw: 0.094, r_hip_roll: -0.109, r_hip_pitch: 0.3023, r_knee: 0.8789, r_ankle_pitch: 0.7271,
    r_ankle_roll: 0.0044}
- beat: 1.25
  pose: {head_pan: -0.0474, head_tilt: -0.1612, l_shoulder_pitch: 0.4668, l_shoulder_roll: 0.5278, l_elbow: 1.5326, r_shoulder_pitch: 1.7101, r_shoulder_roll: -0.4303, r_elbow: 2.0645, l_hip_yaw: 0.0984,
    l_hip_roll: -0.2083, l_hip_pitch: 0.7577, l_knee: 0.4675, l_ankle_pitch: -0.1439, l_ankle_roll: 0.104, r_hip_yaw: 0.1125, r_hip_roll: -0.1135, r_hip_pitch: 0.2861, r_knee: 0.8633, r_ankle_pitch: 0.7213,
    r_ankle_roll: 0.0082}
- beat: 1.375
  pose: {head_pan: -0.0492, head_tilt: -0.1558, l_shoulder_pitch: 0.4545, l_shoulder_roll: 0.5353, l_elbow: 1.5985, r_shoulder_pitch: 1.7011, r_shoulder_roll: -0.4555, r_elbow: 2.057, l_hip_yaw: 0.1106,
    l_hip_roll: -0.2145, l_hip_pitch: 0.7467, l_knee: 0.473, l_ankle_pitch: -0.1347, l_ankle_roll: 0.1064, r_hip_yaw: 0.1238, r_hip_roll: -0.1205, r_hip_pitch: 0.2737, r_knee: 0.8577, r_ankle_pitch: 0.7206,
    r_ankle_roll: 0.0115}
- beat: 1.5
  pose: {head_pan: -0.051, head_tilt: -0.1517, l_shoulder_pitch: 0.5165, l_shoulder_roll: 0.5804, l_elbow: 1.5778, r_shoulder_pitch: 1.6905, r_shoulder_roll: -0.4226, r_elbow: 2.0366, l_hip_yaw: 0.1188,
    l_hip_roll: -0.2174, l_hip_pitch: 0.74, l_knee: 0.4749, l_ankle_pitch: -0.1312, l_ankle_roll: 0.1066, r_hip_yaw: 0.1315, r_hip_roll: -0.1239, r_hip_pitch: 0.2691, r_knee: 0.8582, r_ankle_pitch: 0.7208,
    r_ankle_roll: 0.0122}
- beat: 1.625
  pose: {head_pan: -0.0535, head_tilt: -0.1525, l_shoulder_pitch: 0.613, l_shoulder_roll: 0.6488, l_elbow: 1.4778, r_shoulder_pitch: 1.6951, r_shoulder_roll: -0.3616, r_elbow: 2.0147, l_hip_yaw: 0.1291,
    l_hip_roll: -0.2139, l_hip_pitch: 0.7389, l_knee: 0.4757, l_ankle_pitch: -0.1308, l_ankle_roll: 0.1036, r_hip_yaw: 0.1416, r_hip_roll: -0.1208, r_hip_pitch: 0.2714, r_knee: 0.8586, r_ankle_pitch: 0.7175,
    r_ankle_roll: 0.0097}
- beat: 1.75
  pose: {head_pan: -0.0567, head_tilt: -0.1576, l_shoulder_pitch: 0.7046, l_shoulder_roll: 0.7176, l_elbow: 1.3552, r_shoulder_pitch: 1.7166, r_shoulder_roll: -0.2976, r_elbow: 1.9909, l_hip_yaw: 0.1438,
    l_hip_roll: -0.2072, l_hip_pitch: 0.7407, l_knee: 0.4763, l_ankle_pitch: -0.1308, l_ankle_roll: 0.0994, r_hip_yaw: 0.1563, r_hip_roll: -0.1147, r_hip_pitch: 0.2775, r_knee: 0.8569, r_ankle_pitch: 0.711,
    r_ankle_roll: 0.006}
- beat: 1.875
  pose: {head_pan: -0.0592, head_tilt: -0.1637, l_shoulder_pitch: 0.7727, l_shoulder_roll: 0.7651, l_elbow: 1.2338, r_shoulder_pitch: 1.7504, r_shoulder_roll: -0.2444, r_elbow: 1.9715, l_hip_yaw: 0.1603,
    l_hip_roll: -0.2041, l_hip_pitch: 0.7439, l_knee: 0.4747, l_ankle_pitch: -0.1319, l_ankle_roll: 0.0966, r_hip_yaw: 0.173, r_hip_roll: -0.1125, r_hip_pitch: 0.2883, r_knee: 0.8577, r_ankle_pitch: 0.7048,
    r_ankle_roll: 0.0041}
- beat: 2
  pose: {head_pan: -0.0606, head_tilt: -0.167, l_shoulder_pitch: 0.8073, l_shoulder_roll: 0.7818, l_elbow: 1.1362, r_shoulder_pitch: 1.7829, r_shoulder_roll: -0.2114, r_elbow: 1.9649, l_hip_yaw: 0.1742,
    l_hip_roll: -0.2089, l_hip_pitch: 0.7491, l_knee: 0.4686, l_ankle_pitch: -0.1361, l_ankle_roll: 0.0973, r_hip_yaw: 0.1874, r_hip_roll: -0.1186, r_hip_pitch: 0.3062, r_knee: 0.866, r_ankle_pitch: 0.7019,
    r_ankle_roll: 0.006}
- beat: 2.125
  pose: {head_pan: -0.0613, head_tilt: -0.1679, l_shoulder_pitch: 0.7997, l_shoulder_roll: 0.7665, l_elbow: 1.1153, r_shoulder_pitch: 1.8001, r_shoulder_roll: -0.2069, r_elbow: 1.9738, l_hip_yaw: 0.1829,
    l_hip_roll: -0.2203, l_hip_pitch: 0.7598, l_knee: 0.4571, l_ankle_pitch: -0.1457, l_ankle_roll: 0.1013, r_hip_yaw: 0.1971, r_hip_roll: -0.1314, r_hip_pitch: 0.335, r_knee: 0.8824, r_ankle_pitch: 0.7019,
    r_ankle_roll: 0.0113}
- beat: 2.25
  pose: {head_pan: -0.0616, head_tilt: -0.1686, l_shoulder_pitch: 0.7746, l_shoulder_roll: 0.7413, l_elbow: 1.1659, r_shoulder_pitch: 1.8004, r_shoulder_roll: -0.218, r_elbow: 1.9856, l_hip_yaw: 0.1874,
    l_hip_roll: -0.2295, l_hip_pitch: 0.7756, l_knee: 0.4441, l_ankle_pitch: -0.1583, l_ankle_roll: 0.1053, r_hip_yaw: 0.2029, r_hip_roll: -0.1416, r_hip_pitch: 0.3685, r_knee: 0.8991, r_ankle_pitch: 0.701,
    r_ankle_roll: 0.0161}
- beat: 2.375
  pose: {head_pan: -0.0603, head_tilt: -0.1684, l_shoulder_pitch: 0.7474, l_shoulder_roll: 0.7152, l_elbow: 1.2602, r_shoulder_pitch: 1.7896, r_shoulder_roll: -0.2313, r_elbow: 1.9909, l_hip_yaw: 0.1881,
    l_hip_roll: -0.2325, l_hip_pitch: 0.7957, l_knee: 0.4317, l_ankle_pitch: -0.1724, l_ankle_roll: 0.1074, r_hip_yaw: 0.2052, r_hip_roll: -0.1451, r_hip_pitch: 0.4028, r_knee: 0.9123, r_ankle_pitch: 0.6979,
    r_ankle_roll: 0.0184}
- beat: 2.5
  pose: {head_pan: -0.0577, head_tilt: -0.1665, l_shoulder_pitch: 0.7243, l_shoulder_roll: 0.6866, l_elbow: 1.3626, r_shoulder_pitch: 1.7774, r_shoulder_roll: -0.2376, r_elbow: 1.9896, l_hip_yaw: 0.1872,
    l_hip_roll: -0.232, l_hip_pitch: 0.8174, l_knee: 0.4201, l_ankle_pitch: -0.1868, l_ankle_roll: 0.1084, r_hip_yaw: 0.206, r_hip_roll: -0.1447, r_hip_pitch: 0.4367, r_knee: 0.9234, r_ankle_pitch: 0.6936,
    r_ankle_roll: 0.0192}
- beat: 2.625
  pose: {head_pan: -0.0551, head_tilt: -0.1636, l_shoulder_pitch: 0.7056, l_shoulder_roll: 0.6514, l_elbow: 1.4576, r_shoulder_pitch: 1.7643, r_shoulder_roll: -0.2375, r_elbow: 1.9845, l_hip_yaw: 0.1857,
    l_hip_roll: -0.2299, l_hip_pitch: 0.8378, l_knee: 0.41, l_ankle_pitch: -0.2, l_ankle_roll: 0.1088, r_hip_yaw: 0.2061, r_hip_roll: -0.1427, r_hip_pitch: 0.467, r_knee: 0.9323, r_ankle_pitch: 0.6892,
    r_ankle_roll: 0.0193}
- beat: 2.75
  pose: {head_pan: -0.0531, head_tilt: -0.1601, l_shoulder_pitch: 0.6882, l_shoulder_roll: 0.6132, l_elbow: 1.5378, r_shoulder_pitch: 1.7504, r_shoulder_roll: -0.2351, r_elbow: 1.979, l_hip_yaw: 0.1848,
    l_hip_roll: -0.2276, l_hip_pitch: 0.8548, l_knee: 0.402, l_ankle_pitch: -0.2108, l_ankle_roll: 0.109, r_hip_yaw: 0.2065, r_hip_roll: -0.1404, r_hip_pitch: 0.4919, r_knee: 0.939, r_ankle_pitch: 0.6852,
    r_ankle_roll: 0.0192}
- beat: 2.875
  pose: {head_pan: -0.0517, head_tilt: -0.1555, l_shoulder_pitch: 0.6695, l_shoulder_roll: 0.5751, l_elbow: 1.6052, r_shoulder_pitch: 1.7398, r_shoulder_roll: -0.2325, r_elbow: 1.976, l_hip_yaw: 0.1849,
    l_hip_roll: -0.2258, l_hip_pitch: 0.8679, l_knee: 0.3961, l_ankle_pitch: -0.2186, l_ankle_roll: 0.1092, r_hip_yaw: 0.2076, r_hip_roll: -0.1387, r_hip_pitch: 0.5107, r_knee: 0.9434, r_ankle_pitch: 0.6816,
    r_ankle_roll: 0.0193}
- beat: 3
  pose: {head_pan: -0.0507, head_tilt: -0.1505, l_shoulder_pitch: 0.6489, l_shoulder_roll: 0.5352, l_elbow: 1.667, r_shoulder_pitch: 1.735, r_shoulder_roll: -0.2314, r_elbow: 1.9759, l_hip_yaw: 0.185, l_hip_roll: -0.2245,
    l_hip_pitch: 0.8764, l_knee: 0.3926, l_ankle_pitch: -0.2234, l_ankle_roll: 0.1096, r_hip_yaw: 0.2084, r_hip_roll: -0.1375, r_hip_pitch: 0.5225, r_knee: 0.9453, r_ankle_pitch: 0.6791, r_ankle_roll: 0.0195}
- beat: 3.125
  pose: {head_pan: -0.0498, head_tilt: -0.1467, l_shoulder_pitch: 0.6301, l_shoulder_roll: 0.4942, l_elbow: 1.7197, r_shoulder_pitch: 1.7324, r_shoulder_roll: -0.2346, r_elbow: 1.9772, l_hip_yaw: 0.183,
    l_hip_roll: -0.2223, l_hip_pitch: 0.8786, l_knee: 0.3924, l_ankle_pitch: -0.2241, l_ankle_roll: 0.1095, r_hip_yaw: 0.2066, r_hip_roll: -0.135, r_hip_pitch: 0.5231, r_knee: 0.9434, r_ankle_pitch: 0.6782,
    r_ankle_roll: 0.0192}
- beat: 3.25
  pose: {head_pan: -0.0484, head_tilt: -0.1459, l_shoulder_pitch: 0.617, l_shoulder_roll: 0.4569, l_elbow: 1.7528, r_shoulder_pitch: 1.7246, r_shoulder_roll: -0.2438, r_elbow: 1.9773, l_hip_yaw: 0.1772,
    l_hip_roll: -0.2162, l_hip_pitch: 0.8728, l_knee: 0.3973, l_ankle_pitch: -0.2197, l_ankle_roll: 0.108, r_hip_yaw: 0.2003, r_hip_roll: -0.1281, r_hip_pitch: 0.5079, r_knee: 0.9351, r_ankle_pitch: 0.6789,
    r_ankle_roll: 0.0169}
- beat: 3.375
  pose: {head_pan: -0.0462, head_tilt: -0.1485, l_shoulder_pitch: 0.6097, l_shoulder_roll: 0.4266, l_elbow: 1.762, r_shoulder_pitch: 1.7096, r_shoulder_roll: -0.2574, r_elbow: 1.9751, l_hip_yaw: 0.1647,
    l_hip_roll: -0.2026, l_hip_pitch: 0.8596, l_knee: 0.4085, l_ankle_pitch: -0.2101, l_ankle_roll: 0.1036, r_hip_yaw: 0.1869, r_hip_roll: -0.1128, r_hip_pitch: 0.4746, r_knee: 0.9175, r_ankle_pitch: 0.6803,
    r_ankle_roll: 0.0112}
- beat: 3.5
  pose: {head_pan: -0.0431, head_tilt: -0.1529, l_shoulder_pitch: 0.6094, l_shoulder_roll: 0.4038, l_elbow: 1.7524, r_shoulder_pitch: 1.6946, r_shoulder_roll: -0.2696, r_elbow: 1.9725, l_hip_yaw: 0.1384,
    l_hip_roll: -0.1779, l_hip_pitch: 0.844, l_knee: 0.4247, l_ankle_pitch: -0.1987, l_ankle_roll: 0.0952, r_hip_yaw: 0.1591, r_hip_roll: -0.0853, r_hip_pitch: 0.426, r_knee: 0.8908, r_ankle_pitch: 0.6825,
    r_ankle_roll: 0.0003}
- beat: 3.625
  pose: {head_pan: -0.0391, head_tilt: -0.1568, l_shoulder_pitch: 0.6141, l_shoulder_roll: 0.3858, l_elbow: 1.7413, r_shoulder_pitch: 1.6875, r_shoulder_roll: -0.273, r_elbow: 1.9732, l_hip_yaw: 0.0899,
    l_hip_roll: -0.1429, l_hip_pitch: 0.8341, l_knee: 0.4407, l_ankle_pitch: -0.1922, l_ankle_roll: 0.0828, r_hip_yaw: 0.1094, r_hip_roll: -0.0469, r_hip_pitch: 0.3736, r_knee: 0.8613, r_ankle_pitch: 0.687,
    r_ankle_roll: -0.0152}
- beat: 3.75
  pose: {head_pan: -0.0335, head_tilt: -0.1584, l_shoulder_pitch: 0.6152, l_shoulder_roll: 0.3703, l_elbow: 1.7451, r_shoulder_pitch: 1.6888, r_shoulder_roll: -0.2632, r_elbow: 1.9806, l_hip_yaw: 0.0115,
    l_hip_roll: -0.1, l_hip_pitch: 0.8363, l_knee: 0.4507, l_ankle_pitch: -0.1972, l_ankle_roll: 0.0667, r_hip_yaw: 0.0302, r_hip_roll: -0.0015, r_hip_pitch: 0.3275, r_knee: 0.8367, r_ankle_pitch: 0.6966,
    r_ankle_roll: -0.0336}
- beat: 3.875
  pose: {head_pan: -0.0278, head_tilt: -0.1583, l_shoulder_pitch: 0.6026, l_shoulder_roll: 0.3586, l_elbow: 1.7632, r_shoulder_pitch: 1.6932, r_shoulder_roll: -0.2423, r_elbow: 1.9925, l_hip_yaw: -0.0875,
    l_hip_roll: -0.0533, l_hip_pitch: 0.8489, l_knee: 0.4538, l_ankle_pitch: -0.2122, l_ankle_roll: 0.048, r_hip_yaw: -0.0694, r_hip_roll: 0.0448, r_hip_pitch: 0.2917, r_knee: 0.8206, r_ankle_pitch: 0.7116,
    r_ankle_roll: -0.0518}
- beat: 4
  pose: {head_pan: -0.0237, head_tilt: -0.158, l_shoulder_pitch: 0.5689, l_shoulder_roll: 0.3558, l_elbow: 1.7819, r_shoulder_pitch: 1.6988, r_shoulder_roll: -0.2139, r_elbow: 2.0025, l_hip_yaw: -0.1941,
    l_hip_roll: -0.0055, l_hip_pitch: 0.8687, l_knee: 0.4513, l_ankle_pitch: -0.2336, l_ankle_roll: 0.0271, r_hip_yaw: -0.1767, r_hip_roll: 0.0878, r_hip_pitch: 0.2678, r_knee: 0.814, r_ankle_pitch: 0.7306,
    r_ankle_roll: -0.0678}
- beat: 4.125
  pose: {head_pan: -0.0221, head_tilt: -0.1586, l_shoulder_pitch: 0.5225, l_shoulder_roll: 0.3583, l_elbow: 1.7889, r_shoulder_pitch: 1.7063, r_shoulder_roll: -0.19, r_elbow: 2.0073, l_hip_yaw: -0.292,
    l_hip_roll: 0.0401, l_hip_pitch: 0.8891, l_knee: 0.4464, l_ankle_pitch: -0.2553, l_ankle_roll: 0.0061, r_hip_yaw: -0.2757, r_hip_roll: 0.1253, r_hip_pitch: 0.2518, r_knee: 0.8127, r_ankle_pitch: 0.7495,
    r_ankle_roll: -0.0807}
- beat: 4.25
  pose: {head_pan: -0.0237, head_tilt: -0.1602, l_shoulder_pitch: 0.4781, l_shoulder_roll: 0.3581, l_elbow: 1.7801, r_shoulder_pitch: 1.7147, r_shoulder_roll: -0.1822, r_elbow: 2.0056, l_hip_yaw: -0.3684,
    l_hip_roll: 0.0789, l_hip_pitch: 0.906, l_knee: 0.4396, l_ankle_pitch: -0.2741, l_ankle_roll: -0.0123, r_hip_yaw: -0.3535, r_hip_roll: 0.1548, r_hip_pitch: 0.2436, r_knee: 0.815, r_ankle_pitch: 0.7653,
    r_ankle_roll: -0.0896}
- beat: 4.375
  pose: {head_pan: -0.0265, head_tilt: -0.1619, l_shoulder_pitch: 0.4496, l_shoulder_roll: 0.3533, l_elbow: 1.7644, r_shoulder_pitch: 1.7213, r_shoulder_roll: -0.1844, r_elbow: 1.9999, l_hip_yaw: -0.4247,
    l_hip_roll: 0.1108, l_hip_pitch: 0.9197, l_knee: 0.4318, l_ankle_pitch: -0.2902, l_ankle_roll: -0.0275, r_hip_yaw: -0.411, r_hip_roll: 0.1782, r_hip_pitch: 0.2421, r_knee: 0.8203, r_ankle_pitch: 0.7779,
    r_ankle_roll: -0.0963}
- beat: 4.5
  pose: {head_pan: -0.029, head_tilt: -0.1628, l_shoulder_pitch: 0.4433, l_shoulder_roll: 0.3474, l_elbow: 1.7505, r_shoulder_pitch: 1.7244, r_shoulder_roll: -0.185, r_elbow: 1.9911, l_hip_yaw: -0.4572,
    l_hip_roll: 0.1338, l_hip_pitch: 0.9311, l_knee: 0.4233, l_ankle_pitch: -0.3034, l_ankle_roll: -0.0385, r_hip_yaw: -0.4442, r_hip_roll: 0.1955, r_hip_pitch: 0.2489, r_knee: 0.829, r_ankle_pitch: 0.7866,
    r_ankle_roll: -0.1014}
- beat: 4.625
  pose: {head_pan: -0.0302, head_tilt: -0.1628, l_shoulder_pitch: 0.4502, l_shoulder_roll: 0.3422, l_elbow: 1.744, r_shoulder_pitch: 1.7263, r_shoulder_roll: -0.179, r_elbow: 1.9827, l_hip_yaw: -0.4724,
    l_hip_roll: 0.1483, l_hip_pitch: 0.9404, l_knee: 0.4153, l_ankle_pitch: -0.3138, l_ankle_roll: -0.0452, r_hip_yaw: -0.4595, r_hip_roll: 0.2069, r_hip_pitch: 0.2611, r_knee: 0.8398, r_ankle_pitch: 0.7924,
    r_ankle_roll: -0.1052}
- beat: 4.75
  pose: {head_pan: -0.0302, head_tilt: -0.162, l_shoulder_pitch: 0.4647, l_shoulder_roll: 0.3376, l_elbow: 1.7467, r_shoulder_pitch: 1.7295, r_shoulder_roll: -0.1699, r_elbow: 1.9769, l_hip_yaw: -0.4713,
    l_hip_roll: 0.1504, l_hip_pitch: 0.9454, l_knee: 0.4097, l_ankle_pitch: -0.3193, l_ankle_roll: -0.0461, r_hip_yaw: -0.4582, r_hip_roll: 0.2091, r_hip_pitch: 0.2735, r_knee: 0.8497, r_ankle_pitch: 0.795,
    r_ankle_roll: -0.1063}
- beat: 4.875
  pose: {head_pan: -0.0297, head_tilt: -0.1619, l_shoulder_pitch: 0.4814, l_shoulder_roll: 0.3334, l_elbow: 1.7551, r_shoulder_pitch: 1.7317, r_shoulder_roll: -0.1635, r_elbow: 1.9721, l_hip_yaw: -0.4563,
    l_hip_roll: 0.1403, l_hip_pitch: 0.9431, l_knee: 0.4102, l_ankle_pitch: -0.3167, l_ankle_roll: -0.0414, r_hip_yaw: -0.4426, r_hip_roll: 0.2019, r_hip_pitch: 0.2776, r_knee: 0.8519, r_ankle_pitch: 0.7928,
    r_ankle_roll: -0.1044}
- beat: 5
  pose: {head_pan: -0.0296, head_tilt: -0.1641, l_shoulder_pitch: 0.499, l_shoulder_roll: 0.3297, l_elbow: 1.7636, r_shoulder_pitch: 1.73, r_shoulder_roll: -0.1664, r_elbow: 1.9677, l_hip_yaw: -0.4206,
    l_hip_roll: 0.1173, l_hip_pitch: 0.9289, l_knee: 0.4224, l_ankle_pitch: -0.3, l_ankle_roll: -0.0302, r_hip_yaw: -0.4063, r_hip_roll: 0.185, r_hip_pitch: 0.2644, r_knee: 0.837, r_ankle_pitch: 0.7812,
    r_ankle_roll: -0.0993}
- beat: 5.125
  pose: {head_pan: -0.0314, head_tilt: -0.1691, l_shoulder_pitch: 0.52, l_shoulder_roll: 0.3267, l_elbow: 1.7652, r_shoulder_pitch: 1.729, r_shoulder_roll: -0.1834, r_elbow: 1.9662, l_hip_yaw: -0.3598,
    l_hip_roll: 0.085, l_hip_pitch: 0.9041, l_knee: 0.446, l_ankle_pitch: -0.2694, l_ankle_roll: -0.0141, r_hip_yaw: -0.3452, r_hip_roll: 0.1615, r_hip_pitch: 0.2373, r_knee: 0.8067, r_ankle_pitch: 0.7599,
    r_ankle_roll: -0.092}
- beat: 5.25
  pose: {head_pan: -0.0367, head_tilt: -0.1768, l_shoulder_pitch: 0.5516, l_shoulder_roll: 0.3268, l_elbow: 1.7533, r_shoulder_pitch: 1.7367, r_shoulder_roll: -0.2123, r_elbow: 1.968, l_hip_yaw: -0.2723,
    l_hip_roll: 0.0485, l_hip_pitch: 0.8745, l_knee: 0.4739, l_ankle_pitch: -0.2311, l_ankle_roll: 0.0042, r_hip_yaw: -0.2575, r_hip_roll: 0.1349, r_hip_pitch: 0.2119, r_knee: 0.7738, r_ankle_pitch: 0.7328,
    r_ankle_roll: -0.0834}
- beat: 5.375
  pose: {head_pan: -0.0438, head_tilt: -0.1859, l_shoulder_pitch: 0.5973, l_shoulder_roll: 0.3319, l_elbow: 1.7332, r_shoulder_pitch: 1.7518, r_shoulder_roll: -0.2426, r_elbow: 1.9702, l_hip_yaw: -0.1678,
    l_hip_roll: 0.0126, l_hip_pitch: 0.8472, l_knee: 0.4963, l_ankle_pitch: -0.195, l_ankle_roll: 0.0218, r_hip_yaw: -0.153, r_hip_roll: 0.1071, r_hip_pitch: 0.2029, r_knee: 0.7519, r_ankle_pitch: 0.7057,
    r_ankle_roll: -0.0738}
- beat: 5.5
  pose: {head_pan: -0.0496, head_tilt: -0.1935, l_shoulder_pitch: 0.6495, l_shoulder_roll: 0.3429, l_elbow: 1.7222, r_shoulder_pitch: 1.7666, r_shoulder_roll: -0.2637, r_elbow: 1.9717, l_hip_yaw: -0.0633,
    l_hip_roll: -0.0212, l_hip_pitch: 0.8262, l_knee: 0.5066, l_ankle_pitch: -0.1687, l_ankle_roll: 0.0372, r_hip_yaw: -0.0483, r_hip_roll: 0.0777, r_hip_pitch: 0.2142, r_knee: 0.7464, r_ankle_pitch: 0.6835,
    r_ankle_roll: -0.0628}
- beat: 5.625
  pose: {head_pan: -0.0519, head_tilt: -0.1984, l_shoulder_pitch: 0.6943, l_shoulder_roll: 0.3578, l_elbow: 1.7296, r_shoulder_pitch: 1.7748, r_shoulder_roll: -0.2713, r_elbow: 1.9737, l_hip_yaw: 0.0269,
    l_hip_roll: -0.0541, l_hip_pitch: 0.8121, l_knee: 0.5043, l_ankle_pitch: -0.1542, l_ankle_roll: 0.0506, r_hip_yaw: 0.0422, r_hip_roll: 0.0451, r_hip_pitch: 0.2407, r_knee: 0.7559, r_ankle_pitch: 0.6687,
    r_ankle_roll: -0.0499}
- beat: 5.75
  pose: {head_pan: -0.0516, head_tilt: -0.201, l_shoulder_pitch: 0.7207, l_shoulder_roll: 0.3711, l_elbow: 1.7469, r_shoulder_pitch: 1.7746, r_shoulder_roll: -0.2702, r_elbow: 1.979, l_hip_yaw: 0.0976,
    l_hip_roll: -0.0863, l_hip_pitch: 0.804, l_knee: 0.4952, l_ankle_pitch: -0.1483, l_ankle_roll: 0.0625, r_hip_yaw: 0.1133, r_hip_roll: 0.011, r_hip_pitch: 0.2733, r_knee: 0.7737, r_ankle_pitch: 0.6603,
    r_ankle_roll: -0.036}
- beat: 5.875
  pose: {head_pan: -0.0512, head_tilt: -0.2006, l_shoulder_pitch: 0.7252, l_shoulder_roll: 0.3812, l_elbow: 1.7616, r_shoulder_pitch: 1.7702, r_shoulder_roll: -0.2671, r_elbow: 1.9886, l_hip_yaw: 0.1488,
    l_hip_roll: -0.115, l_hip_pitch: 0.8023, l_knee: 0.4828, l_ankle_pitch: -0.1488, l_ankle_roll: 0.0726, r_hip_yaw: 0.165, r_hip_roll: -0.0207, r_hip_pitch: 0.3078, r_knee: 0.7939, r_ankle_pitch: 0.6557,
    r_ankle_roll: -0.023}
- beat: 6
  pose: {head_pan: -0.0522, head_tilt: -0.1973, l_shoulder_pitch: 0.7187, l_shoulder_roll: 0.3926, l_elbow: 1.7644, r_shoulder_pitch: 1.7688, r_shoulder_roll: -0.2658, r_elbow: 1.9992, l_hip_yaw: 0.1869,
    l_hip_roll: -0.1385, l_hip_pitch: 0.8065, l_knee: 0.4695, l_ankle_pitch: -0.1535, l_ankle_roll: 0.0806, r_hip_yaw: 0.2037, r_hip_roll: -0.0474, r_hip_pitch: 0.3432, r_knee: 0.813, r_ankle_pitch: 0.6517,
    r_ankle_roll: -0.012}
- beat: 6.125
  pose: {head_pan: -0.0546, head_tilt: -0.1922, l_shoulder_pitch: 0.7127, l_shoulder_roll: 0.4102, l_elbow: 1.7492, r_shoulder_pitch: 1.7752, r_shoulder_roll: -0.2662, r_elbow: 2.0076, l_hip_yaw: 0.2133,
    l_hip_roll: -0.1559, l_hip_pitch: 0.8165, l_knee: 0.4562, l_ankle_pitch: -0.1617, l_ankle_roll: 0.0863, r_hip_yaw: 0.2311, r_hip_roll: -0.0676, r_hip_pitch: 0.3791, r_knee: 0.83, r_ankle_pitch: 0.6475,
    r_ankle_roll: -0.0038}
- beat: 6.25
  pose: {head_pan: -0.0576, head_tilt: -0.1869, l_shoulder_pitch: 0.714, l_shoulder_roll: 0.4326, l_elbow: 1.7216, r_shoulder_pitch: 1.7873, r_shoulder_roll: -0.2674, r_elbow: 2.0141, l_hip_yaw: 0.231,
    l_hip_roll: -0.1691, l_hip_pitch: 0.8299, l_knee: 0.4429, l_ankle_pitch: -0.1722, l_ankle_roll: 0.0905, r_hip_yaw: 0.2498, r_hip_roll: -0.0831, r_hip_pitch: 0.4146, r_knee: 0.846, r_ankle_pitch: 0.6437,
    r_ankle_roll: 0.0024}
- beat: 6.375
  pose: {head_pan: -0.0606, head_tilt: -0.1824, l_shoulder_pitch: 0.7215, l_shoulder_roll: 0.4571, l_elbow: 1.6913, r_shoulder_pitch: 1.8006, r_shoulder_roll: -0.2667, r_elbow: 2.02, l_hip_yaw: 0.2388,
    l_hip_roll: -0.1791, l_hip_pitch: 0.8442, l_knee: 0.4307, l_ankle_pitch: -0.1837, l_ankle_roll: 0.0936, r_hip_yaw: 0.2586, r_hip_roll: -0.0943, r_hip_pitch: 0.4465, r_knee: 0.8615, r_ankle_pitch: 0.642,
    r_ankle_roll: 0.0067}
- beat: 6.5
  pose: {head_pan: -0.0631, head_tilt: -0.1789, l_shoulder_pitch: 0.728, l_shoulder_roll: 0.4805, l_elbow: 1.6681, r_shoulder_pitch: 1.8109, r_shoulder_roll: -0.2619, r_elbow: 2.0248, l_hip_yaw: 0.24, l_hip_roll: -0.1867,
    l_hip_pitch: 0.8562, l_knee: 0.4208, l_ankle_pitch: -0.1938, l_ankle_roll: 0.0961, r_hip_yaw: 0.2608, r_hip_roll: -0.1026, r_hip_pitch: 0.4716, r_knee: 0.8755, r_ankle_pitch: 0.6425, r_ankle_roll: 0.0095}
- beat: 6.625
  pose: {head_pan: -0.0646, head_tilt: -0.1773, l_shoulder_pitch: 0.7303, l_shoulder_roll: 0.4973, l_elbow: 1.6569, r_shoulder_pitch: 1.8162, r_shoulder_roll: -0.2547, r_elbow: 2.0262, l_hip_yaw: 0.2346,
    l_hip_roll: -0.1908, l_hip_pitch: 0.8626, l_knee: 0.4151, l_ankle_pitch: -0.2001, l_ankle_roll: 0.0973, r_hip_yaw: 0.256, r_hip_roll: -0.1064, r_hip_pitch: 0.4842, r_knee: 0.8854, r_ankle_pitch: 0.6454,
    r_ankle_roll: 0.0104}
- beat: 6.75
  pose: {head_pan: -0.0654, head_tilt: -0.1773, l_shoulder_pitch: 0.7299, l_shoulder_roll: 0.5062, l_elbow: 1.6537, r_shoulder_pitch: 1.818, r_shoulder_roll: -0.25, r_elbow: 2.0247, l_hip_yaw: 0.2244, l_hip_roll: -0.1908,
    l_hip_pitch: 0.8639, l_knee: 0.4133, l_ankle_pitch: -0.203, l_ankle_roll: 0.0974, r_hip_yaw: 0.246, r_hip_roll: -0.1055, r_hip_pitch: 0.4853, r_knee: 0.8906, r_ankle_pitch: 0.6499, r_ankle_roll: 0.0094}
- beat: 6.875
  pose: {head_pan: -0.0656, head_tilt: -0.1778, l_shoulder_pitch: 0.7288, l_shoulder_roll: 0.5108, l_elbow: 1.6553, r_shoulder_pitch: 1.8182, r_shoulder_roll: -0.2512, r_elbow: 2.0226, l_hip_yaw: 0.2087,
    l_hip_roll: -0.1859, l_hip_pitch: 0.8621, l_knee: 0.4144, l_ankle_pitch: -0.2036, l_ankle_roll: 0.0958, r_hip_yaw: 0.2305, r_hip_roll: -0.0989, r_hip_pitch: 0.4769, r_knee: 0.8911, r_ankle_pitch: 0.6551,
    r_ankle_roll: 0.0062}
- beat: 7
  pose: {head_pan: -0.0649, head_tilt: -0.1773, l_shoulder_pitch: 0.7285, l_shoulder_roll: 0.5169, l_elbow: 1.6559, r_shoulder_pitch: 1.8198, r_shoulder_roll: -0.2545, r_elbow: 2.022, l_hip_yaw: 0.1897,
    l_hip_roll: -0.1781, l_hip_pitch: 0.8606, l_knee: 0.416, l_ankle_pitch: -0.2046, l_ankle_roll: 0.0932, r_hip_yaw: 0.2115, r_hip_roll: -0.0892, r_hip_pitch: 0.4666, r_knee: 0.8902, r_ankle_pitch: 0.6606,
    r_ankle_roll: 0.0017}
- beat: 7.125
  pose: {head_pan: -0.0631, head_tilt: -0.1756, l_shoulder_pitch: 0.7298, l_shoulder_roll: 0.526, l_elbow: 1.6511, r_shoulder_pitch: 1.8225, r_shoulder_roll: -0.2549, r_elbow: 2.0229, l_hip_yaw: 0.1695,
    l_hip_roll: -0.1692, l_hip_pitch: 0.8617, l_knee: 0.4162, l_ankle_pitch: -0.2075, l_ankle_roll: 0.0902, r_hip_yaw: 0.1916, r_hip_roll: -0.0783, r_hip_pitch: 0.4596, r_knee: 0.89, r_ankle_pitch: 0.6656,
    r_ankle_roll: -0.0034}
- beat: 7.25
  pose: {head_pan: -0.0616, head_tilt: -0.1736, l_shoulder_pitch: 0.7349, l_shoulder_roll: 0.5363, l_elbow: 1.6418, r_shoulder_pitch: 1.8231, r_shoulder_roll: -0.2526, r_elbow: 2.0242, l_hip_yaw: 0.15,
    l_hip_roll: -0.1583, l_hip_pitch: 0.8664, l_knee: 0.4151, l_ankle_pitch: -0.2126, l_ankle_roll: 0.0863, r_hip_yaw: 0.1725, r_hip_roll: -0.0656, r_hip_pitch: 0.4572, r_knee: 0.8901, r_ankle_pitch: 0.6691,
    r_ankle_roll: -0.0091}
- beat: 7.375
  pose: {head_pan: -0.0612, head_tilt: -0.1713, l_shoulder_pitch: 0.7424, l_shoulder_roll: 0.5443, l_elbow: 1.6322, r_shoulder_pitch: 1.8226, r_shoulder_roll: -0.2488, r_elbow: 2.0254, l_hip_yaw: 0.1318,
    l_hip_roll: -0.1453, l_hip_pitch: 0.8744, l_knee: 0.4128, l_ankle_pitch: -0.2196, l_ankle_roll: 0.0817, r_hip_yaw: 0.155, r_hip_roll: -0.0511, r_hip_pitch: 0.4592, r_knee: 0.8901, r_ankle_pitch: 0.6708,
    r_ankle_roll: -0.0154}
- beat: 7.5
  pose: {head_pan: -0.0615, head_tilt: -0.1689, l_shoulder_pitch: 0.7477, l_shoulder_roll: 0.5476, l_elbow: 1.627, r_shoulder_pitch: 1.8244, r_shoulder_roll: -0.2444, r_elbow: 2.0267, l_hip_yaw: 0.1148,
    l_hip_roll: -0.1318, l_hip_pitch: 0.8844, l_knee: 0.4094, l_ankle_pitch: -0.2277, l_ankle_roll: 0.0769, r_hip_yaw: 0.1389, r_hip_roll: -0.0363, r_hip_pitch: 0.4643, r_knee: 0.8907, r_ankle_pitch: 0.6717,
    r_ankle_roll: -0.0216}
- beat: 7.625
  pose: {head_pan: -0.0622, head_tilt: -0.1672, l_shoulder_pitch: 0.7518, l_shoulder_roll: 0.5465, l_elbow: 1.6254, r_shoulder_pitch: 1.8274, r_shoulder_roll: -0.2404, r_elbow: 2.0282, l_hip_yaw: 0.0984,
    l_hip_roll: -0.1176, l_hip_pitch: 0.8958, l_knee: 0.4054, l_ankle_pitch: -0.2367, l_ankle_roll: 0.0718, r_hip_yaw: 0.1234, r_hip_roll: -0.0211, r_hip_pitch: 0.4717, r_knee: 0.8919, r_ankle_pitch: 0.6722,
    r_ankle_roll: -0.0279}
- beat: 7.75
  pose: {head_pan: -0.0633, head_tilt: -0.166, l_shoulder_pitch: 0.7598, l_shoulder_roll: 0.5416, l_elbow: 1.6242, r_shoulder_pitch: 1.8291, r_shoulder_roll: -0.2381, r_elbow: 2.0289, l_hip_yaw: 0.0815,
    l_hip_roll: -0.1017, l_hip_pitch: 0.9082, l_knee: 0.401, l_ankle_pitch: -0.2464, l_ankle_roll: 0.0662, r_hip_yaw: 0.1074, r_hip_roll: -0.0043, r_hip_pitch: 0.4799, r_knee: 0.893, r_ankle_pitch: 0.6725,
    r_ankle_roll: -0.0347}
- beat: 7.875
  pose: {head_pan: -0.0645, head_tilt: -0.1649, l_shoulder_pitch: 0.7713, l_shoulder_roll: 0.5344, l_elbow: 1.6225, r_shoulder_pitch: 1.8295, r_shoulder_roll: -0.2379, r_elbow: 2.0288, l_hip_yaw: 0.0635,
    l_hip_roll: -0.0841, l_hip_pitch: 0.92, l_knee: 0.3974, l_ankle_pitch: -0.2557, l_ankle_roll: 0.0599, r_hip_yaw: 0.0903, r_hip_roll: 0.0141, r_hip_pitch: 0.4858, r_knee: 0.8926, r_ankle_pitch: 0.6728,
    r_ankle_roll: -0.042}
- beat: 8
  pose: {head_pan: -0.0655, head_tilt: -0.1639, l_shoulder_pitch: 0.7815, l_shoulder_roll: 0.5282, l_elbow: 1.6217, r_shoulder_pitch: 1.8298, r_shoulder_roll: -0.2402, r_elbow: 2.0287, l_hip_yaw: 0.0449,
    l_hip_roll: -0.0658, l_hip_pitch: 0.9284, l_knee: 0.3961, l_ankle_pitch: -0.2624, l_ankle_roll: 0.0532, r_hip_yaw: 0.0722, r_hip_roll: 0.0331, r_hip_pitch: 0.4852, r_knee: 0.889, r_ankle_pitch: 0.6733,
    r_ankle_roll: -0.0494}
- beat: 8.125
  pose: {head_pan: -0.0665, head_tilt: -0.1635, l_shoulder_pitch: 0.787, l_shoulder_roll: 0.5276, l_elbow: 1.6216, r_shoulder_pitch: 1.8301, r_shoulder_roll: -0.2445, r_elbow: 2.0289, l_hip_yaw: 0.0267,
    l_hip_roll: -0.0479, l_hip_pitch: 0.9322, l_knee: 0.3979, l_ankle_pitch: -0.2653, l_ankle_roll: 0.0465, r_hip_yaw: 0.0541, r_hip_roll: 0.0515, r_hip_pitch: 0.4764, r_knee: 0.881, r_ankle_pitch: 0.6736,
    r_ankle_roll: -0.0566}
- beat: 8.25
  pose: {head_pan: -0.0675, head_tilt: -0.1639, l_shoulder_pitch: 0.7872, l_shoulder_roll: 0.5334, l_elbow: 1.6208, r_shoulder_pitch: 1.8297, r_shoulder_roll: -0.2498, r_elbow: 2.0287, l_hip_yaw: 0.0101,
    l_hip_roll: -0.0325, l_hip_pitch: 0.9306, l_knee: 0.4029, l_ankle_pitch: -0.2638, l_ankle_roll: 0.0406, r_hip_yaw: 0.0371, r_hip_roll: 0.0672, r_hip_pitch: 0.4594, r_knee: 0.8691, r_ankle_pitch: 0.6739,
    r_ankle_roll: -0.0627}
- beat: 8.375
  pose: {head_pan: -0.0681, head_tilt: -0.1645, l_shoulder_pitch: 0.7837, l_shoulder_roll: 0.5388, l_elbow: 1.6192, r_shoulder_pitch: 1.829, r_shoulder_roll: -0.2548, r_elbow: 2.0275, l_hip_yaw: -0.0052,
    l_hip_roll: -0.0221, l_hip_pitch: 0.9251, l_knee: 0.4093, l_ankle_pitch: -0.2598, l_ankle_roll: 0.0365, r_hip_yaw: 0.021, r_hip_roll: 0.0778, r_hip_pitch: 0.4388, r_knee: 0.8574, r_ankle_pitch: 0.6754,
    r_ankle_roll: -0.0668}
- beat: 8.5
  pose: {head_pan: -0.0681, head_tilt: -0.1645, l_shoulder_pitch: 0.7764, l_shoulder_roll: 0.537, l_elbow: 1.6198, r_shoulder_pitch: 1.83, r_shoulder_roll: -0.2596, r_elbow: 2.0269, l_hip_yaw: -0.02, l_hip_roll: -0.0191,
    l_hip_pitch: 0.9181, l_knee: 0.4144, l_ankle_pitch: -0.2557, l_ankle_roll: 0.0352, r_hip_yaw: 0.0054, r_hip_roll: 0.081, r_hip_pitch: 0.4203, r_knee: 0.8511, r_ankle_pitch: 0.6795, r_ankle_roll: -0.0681}
- beat: 8.625
  pose: {head_pan: -0.0676, head_tilt: -0.1637, l_shoulder_pitch: 0.7694, l_shoulder_roll: 0.5279, l_elbow: 1.6234, r_shoulder_pitch: 1.8334, r_shoulder_roll: -0.265, r_elbow: 2.0277, l_hip_yaw: -0.0355,
    l_hip_roll: -0.0197, l_hip_pitch: 0.913, l_knee: 0.4166, l_ankle_pitch: -0.2542, l_ankle_roll: 0.0353, r_hip_yaw: -0.0107, r_hip_roll: 0.0806, r_hip_pitch: 0.4082, r_knee: 0.8509, r_ankle_pitch: 0.6857,
    r_ankle_roll: -0.0679}
- beat: 8.75
  pose: {head_pan: -0.0665, head_tilt: -0.1629, l_shoulder_pitch: 0.7691, l_shoulder_roll: 0.5142, l_elbow: 1.6257, r_shoulder_pitch: 1.8366, r_shoulder_roll: -0.2704, r_elbow: 2.0274, l_hip_yaw: -0.053,
    l_hip_roll: -0.0185, l_hip_pitch: 0.9125, l_knee: 0.4156, l_ankle_pitch: -0.2567, l_ankle_roll: 0.0348, r_hip_yaw: -0.0285, r_hip_roll: 0.0817, r_hip_pitch: 0.4034, r_knee: 0.8549, r_ankle_pitch: 0.6925,
    r_ankle_roll: -0.0683}
- beat: 8.875
  pose: {head_pan: -0.0648, head_tilt: -0.1622, l_shoulder_pitch: 0.7743, l_shoulder_roll: 0.5004, l_elbow: 1.6221, r_shoulder_pitch: 1.8368, r_shoulder_roll: -0.2741, r_elbow: 2.0246, l_hip_yaw: -0.0717,
    l_hip_roll: -0.0136, l_hip_pitch: 0.9144, l_knee: 0.4141, l_ankle_pitch: -0.2607, l_ankle_roll: 0.0328, r_hip_yaw: -0.0472, r_hip_roll: 0.0864, r_hip_pitch: 0.4003, r_knee: 0.8583, r_ankle_pitch: 0.6984,
    r_ankle_roll: -0.0701}
- beat: 9
  pose: {head_pan: -0.063, head_tilt: -0.1607, l_shoulder_pitch: 0.7805, l_shoulder_roll: 0.4901, l_elbow: 1.6138, r_shoulder_pitch: 1.8348, r_shoulder_roll: -0.2726, r_elbow: 2.0213, l_hip_yaw: -0.0874,
    l_hip_roll: -0.0066, l_hip_pitch: 0.9172, l_knee: 0.4128, l_ankle_pitch: -0.2647, l_ankle_roll: 0.03, r_hip_yaw: -0.0629, r_hip_roll: 0.0931, r_hip_pitch: 0.3983, r_knee: 0.8599, r_ankle_pitch: 0.7024,
    r_ankle_roll: -0.0726}
- beat: 9.125
  pose: {head_pan: -0.0621, head_tilt: -0.1592, l_shoulder_pitch: 0.7851, l_shoulder_roll: 0.4839, l_elbow: 1.607, r_shoulder_pitch: 1.8319, r_shoulder_roll: -0.2663, r_elbow: 2.0193, l_hip_yaw: -0.0963,
    l_hip_roll: -0.0001, l_hip_pitch: 0.9206, l_knee: 0.4115, l_ankle_pitch: -0.2681, l_ankle_roll: 0.0273, r_hip_yaw: -0.0718, r_hip_roll: 0.0993, r_hip_pitch: 0.3989, r_knee: 0.8604, r_ankle_pitch: 0.7038,
    r_ankle_roll: -0.075}
- beat: 9.25
  pose: {head_pan: -0.0625, head_tilt: -0.1593, l_shoulder_pitch: 0.7885, l_shoulder_roll: 0.4822, l_elbow: 1.6049, r_shoulder_pitch: 1.8301, r_shoulder_roll: -0.2584, r_elbow: 2.019, l_hip_yaw: -0.0954,
    l_hip_roll: 0.0049, l_hip_pitch: 0.9239, l_knee: 0.4107, l_ankle_pitch: -0.2699, l_ankle_roll: 0.0254, r_hip_yaw: -0.0707, r_hip_roll: 0.1042, r_hip_pitch: 0.402, r_knee: 0.8591, r_ankle_pitch: 0.7017,
    r_ankle_roll: -0.0769}
- beat: 9.375
  pose: {head_pan: -0.0626, head_tilt: -0.1598, l_shoulder_pitch: 0.793, l_shoulder_roll: 0.4856, l_elbow: 1.6054, r_shoulder_pitch: 1.8319, r_shoulder_roll: -0.2527, r_elbow: 2.0195, l_hip_yaw: -0.0863,
    l_hip_roll: 0.0078, l_hip_pitch: 0.9263, l_knee: 0.4107, l_ankle_pitch: -0.2698, l_ankle_roll: 0.0244, r_hip_yaw: -0.0613, r_hip_roll: 0.1072, r_hip_pitch: 0.4062, r_knee: 0.8559, r_ankle_pitch: 0.6969,
    r_ankle_roll: -0.078}
- beat: 9.5
  pose: {head_pan: -0.0605, head_tilt: -0.1587, l_shoulder_pitch: 0.8047, l_shoulder_roll: 0.491, l_elbow: 1.6038, r_shoulder_pitch: 1.8339, r_shoulder_roll: -0.2531, r_elbow: 2.0193, l_hip_yaw: -0.0687,
    l_hip_roll: 0.0081, l_hip_pitch: 0.9271, l_knee: 0.412, l_ankle_pitch: -0.2673, l_ankle_roll: 0.0246, r_hip_yaw: -0.0434, r_hip_roll: 0.1076, r_hip_pitch: 0.4105, r_knee: 0.8505, r_ankle_pitch: 0.6893,
    r_ankle_roll: -0.078}
- beat: 9.625
  pose: {head_pan: -0.0569, head_tilt: -0.156, l_shoulder_pitch: 0.8286, l_shoulder_roll: 0.4911, l_elbow: 1.5963, r_shoulder_pitch: 1.8296, r_shoulder_roll: -0.2608, r_elbow: 2.0165, l_hip_yaw: -0.042,
    l_hip_roll: 0.0063, l_hip_pitch: 0.9259, l_knee: 0.4154, l_ankle_pitch: -0.2618, l_ankle_roll: 0.0258, r_hip_yaw: -0.0166, r_hip_roll: 0.1059, r_hip_pitch: 0.4135, r_knee: 0.8417, r_ankle_pitch: 0.6782,
    r_ankle_roll: -0.0769}
- beat: 9.75
  pose: {head_pan: -0.0549, head_tilt: -0.1548, l_shoulder_pitch: 0.8651, l_shoulder_roll: 0.4833, l_elbow: 1.582, r_shoulder_pitch: 1.8217, r_shoulder_roll: -0.2725, r_elbow: 2.0086, l_hip_yaw: -0.0043,
    l_hip_roll: 0.0025, l_hip_pitch: 0.9224, l_knee: 0.4213, l_ankle_pitch: -0.2527, l_ankle_roll: 0.0279, r_hip_yaw: 0.0209, r_hip_roll: 0.1017, r_hip_pitch: 0.4152, r_knee: 0.8286, r_ankle_pitch: 0.6632,
    r_ankle_roll: -0.0744}
- beat: 9.875
  pose: {head_pan: -0.0558, head_tilt: -0.1585, l_shoulder_pitch: 0.9068, l_shoulder_roll: 0.4719, l_elbow: 1.5633, r_shoulder_pitch: 1.82, r_shoulder_roll: -0.2807, r_elbow: 1.9956, l_hip_yaw: 0.0431,
    l_hip_roll: -0.0057, l_hip_pitch: 0.9164, l_knee: 0.4285, l_ankle_pitch: -0.2407, l_ankle_roll: 0.0317, r_hip_yaw: 0.0679, r_hip_roll: 0.0925, r_hip_pitch: 0.4169, r_knee: 0.8146, r_ankle_pitch: 0.6459,
    r_ankle_roll: -0.0696}
- beat: 10
  pose: {head_pan: -0.0574, head_tilt: -0.1673, l_shoulder_pitch: 0.943, l_shoulder_roll: 0.4652, l_elbow: 1.5469, r_shoulder_pitch: 1.8262, r_shoulder_roll: -0.2811, r_elbow: 1.9809, l_hip_yaw: 0.0953,
    l_hip_roll: -0.0208, l_hip_pitch: 0.9081, l_knee: 0.435, l_ankle_pitch: -0.2275, l_ankle_roll: 0.0376, r_hip_yaw: 0.1195, r_hip_roll: 0.0756, r_hip_pitch: 0.4204, r_knee: 0.8043, r_ankle_pitch: 0.6301,
    r_ankle_roll: -0.0617}
- beat: 10.125
  pose: {head_pan: -0.0579, head_tilt: -0.1781, l_shoulder_pitch: 0.9666, l_shoulder_roll: 0.471, l_elbow: 1.5397, r_shoulder_pitch: 1.8324, r_shoulder_roll: -0.2753, r_elbow: 1.9691, l_hip_yaw: 0.1465,
    l_hip_roll: -0.042, l_hip_pitch: 0.8988, l_knee: 0.4391, l_ankle_pitch: -0.2153, l_ankle_roll: 0.0453, r_hip_yaw: 0.1698, r_hip_roll: 0.0518, r_hip_pitch: 0.4272, r_knee: 0.8005, r_ankle_pitch: 0.6179,
    r_ankle_roll: -0.0513}
- beat: 10.25
  pose: {head_pan: -0.0576, head_tilt: -0.1874, l_shoulder_pitch: 0.9776, l_shoulder_roll: 0.4876, l_elbow: 1.5415, r_shoulder_pitch: 1.833, r_shoulder_roll: -0.2677, r_elbow: 1.961, l_hip_yaw: 0.1908,
    l_hip_roll: -0.0653, l_hip_pitch: 0.89, l_knee: 0.4405, l_ankle_pitch: -0.2056, l_ankle_roll: 0.0533, r_hip_yaw: 0.2134, r_hip_roll: 0.0254, r_hip_pitch: 0.4359, r_knee: 0.8023, r_ankle_pitch: 0.6098,
    r_ankle_roll: -0.0402}
- beat: 10.375
  pose: {head_pan: -0.0569, head_tilt: -0.1929, l_shoulder_pitch: 0.9759, l_shoulder_roll: 0.5056, l_elbow: 1.5483, r_shoulder_pitch: 1.829, r_shoulder_roll: -0.2595, r_elbow: 1.956, l_hip_yaw: 0.223, l_hip_roll: -0.0867,
    l_hip_pitch: 0.882, l_knee: 0.4407, l_ankle_pitch: -0.1983, l_ankle_roll: 0.0604, r_hip_yaw: 0.2448, r_hip_roll: 0.0014, r_hip_pitch: 0.4428, r_knee: 0.8071, r_ankle_pitch: 0.6063, r_ankle_roll: -0.0303}
- beat: 10.5
  pose: {head_pan: -0.0558, head_tilt: -0.1941, l_shoulder_pitch: 0.9654, l_shoulder_roll: 0.5187, l_elbow: 1.5568, r_shoulder_pitch: 1.8249, r_shoulder_roll: -0.2517, r_elbow: 1.9553, l_hip_yaw: 0.2422,
    l_hip_roll: -0.1017, l_hip_pitch: 0.8745, l_knee: 0.4417, l_ankle_pitch: -0.1923, l_ankle_roll: 0.0653, r_hip_yaw: 0.2634, r_hip_roll: -0.0154, r_hip_pitch: 0.4442, r_knee: 0.8105, r_ankle_pitch: 0.6056,
    r_ankle_roll: -0.0234}
- beat: 10.625
  pose: {head_pan: -0.0546, head_tilt: -0.1912, l_shoulder_pitch: 0.9494, l_shoulder_roll: 0.5291, l_elbow: 1.5673, r_shoulder_pitch: 1.8247, r_shoulder_roll: -0.2463, r_elbow: 1.9619, l_hip_yaw: 0.2484,
    l_hip_roll: -0.1063, l_hip_pitch: 0.8691, l_knee: 0.4444, l_ankle_pitch: -0.1876, l_ankle_roll: 0.0667, r_hip_yaw: 0.269, r_hip_roll: -0.0207, r_hip_pitch: 0.4392, r_knee: 0.8095, r_ankle_pitch: 0.606,
    r_ankle_roll: -0.0215}
- beat: 10.75
  pose: {head_pan: -0.0534, head_tilt: -0.187, l_shoulder_pitch: 0.932, l_shoulder_roll: 0.5393, l_elbow: 1.5804, r_shoulder_pitch: 1.8293, r_shoulder_roll: -0.2434, r_elbow: 1.9734, l_hip_yaw: 0.2467,
    l_hip_roll: -0.1041, l_hip_pitch: 0.8663, l_knee: 0.4474, l_ankle_pitch: -0.1847, l_ankle_roll: 0.0656, r_hip_yaw: 0.2672, r_hip_roll: -0.0182, r_hip_pitch: 0.4323, r_knee: 0.8058, r_ankle_pitch: 0.6063,
    r_ankle_roll: -0.0227}
- beat: 10.875
  pose: {head_pan: -0.0527, head_tilt: -0.1834, l_shoulder_pitch: 0.9184, l_shoulder_roll: 0.5447, l_elbow: 1.5943, r_shoulder_pitch: 1.8379, r_shoulder_roll: -0.2434, r_elbow: 1.9863, l_hip_yaw: 0.2389,
    l_hip_roll: -0.0974, l_hip_pitch: 0.8677, l_knee: 0.4488, l_ankle_pitch: -0.1852, l_ankle_roll: 0.0632, r_hip_yaw: 0.2595, r_hip_roll: -0.0106, r_hip_pitch: 0.4281, r_knee: 0.802, r_ankle_pitch: 0.6065,
    r_ankle_roll: -0.026}
- beat: 11
  pose: {head_pan: -0.0525, head_tilt: -0.1812, l_shoulder_pitch: 0.9115, l_shoulder_roll: 0.5437, l_elbow: 1.6051, r_shoulder_pitch: 1.8472, r_shoulder_roll: -0.244, r_elbow: 1.9951, l_hip_yaw: 0.2276,
    l_hip_roll: -0.0885, l_hip_pitch: 0.872, l_knee: 0.4485, l_ankle_pitch: -0.1882, l_ankle_roll: 0.0601, r_hip_yaw: 0.2486, r_hip_roll: -0.0006, r_hip_pitch: 0.4267, r_knee: 0.7991, r_ankle_pitch: 0.6067,
    r_ankle_roll: -0.0302}
- beat: 11.125
  pose: {head_pan: -0.0524, head_tilt: -0.1799, l_shoulder_pitch: 0.9119, l_shoulder_roll: 0.5387, l_elbow: 1.611, r_shoulder_pitch: 1.8562, r_shoulder_roll: -0.2439, r_elbow: 1.9978, l_hip_yaw: 0.2136,
    l_hip_roll: -0.0781, l_hip_pitch: 0.8784, l_knee: 0.447, l_ankle_pitch: -0.1932, l_ankle_roll: 0.0566, r_hip_yaw: 0.2352, r_hip_roll: 0.011, r_hip_pitch: 0.4275, r_knee: 0.7973, r_ankle_pitch: 0.6073,
    r_ankle_roll: -0.0351}
- beat: 11.25
  pose: {head_pan: -0.0524, head_tilt: -0.1786, l_shoulder_pitch: 0.9157, l_shoulder_roll: 0.5349, l_elbow: 1.6143, r_shoulder_pitch: 1.8632, r_shoulder_roll: -0.2428, r_elbow: 1.9981, l_hip_yaw: 0.1984,
    l_hip_roll: -0.0672, l_hip_pitch: 0.8854, l_knee: 0.445, l_ankle_pitch: -0.199, l_ankle_roll: 0.0529, r_hip_yaw: 0.2206, r_hip_roll: 0.0232, r_hip_pitch: 0.429, r_knee: 0.7962, r_ankle_pitch: 0.6081,
    r_ankle_roll: -0.0402}
- beat: 11.375
  pose: {head_pan: -0.0525, head_tilt: -0.1774, l_shoulder_pitch: 0.919, l_shoulder_roll: 0.5337, l_elbow: 1.616, r_shoulder_pitch: 1.8648, r_shoulder_roll: -0.2415, r_elbow: 1.999, l_hip_yaw: 0.1827, l_hip_roll: -0.0565,
    l_hip_pitch: 0.892, l_knee: 0.443, l_ankle_pitch: -0.2047, l_ankle_roll: 0.0492, r_hip_yaw: 0.2055, r_hip_roll: 0.0351, r_hip_pitch: 0.4299, r_knee: 0.7954, r_ankle_pitch: 0.6094, r_ankle_roll: -0.0453}
- beat: 11.5
  pose: {head_pan: -0.0526, head_tilt: -0.1767, l_shoulder_pitch: 0.9191, l_shoulder_roll: 0.5342, l_elbow: 1.6165, r_shoulder_pitch: 1.862, r_shoulder_roll: -0.2411, r_elbow: 2.0008, l_hip_yaw: 0.167,
    l_hip_roll: -0.0469, l_hip_pitch: 0.8972, l_knee: 0.4415, l_ankle_pitch: -0.2097, l_ankle_roll: 0.0458, r_hip_yaw: 0.1903, r_hip_roll: 0.0459, r_hip_pitch: 0.4296, r_knee: 0.795, r_ankle_pitch: 0.6114,
    r_ankle_roll: -0.0498}
- beat: 11.625
  pose: {head_pan: -0.0524, head_tilt: -0.1761, l_shoulder_pitch: 0.9157, l_shoulder_roll: 0.5359, l_elbow: 1.6156, r_shoulder_pitch: 1.8579, r_shoulder_roll: -0.2423, r_elbow: 2.002, l_hip_yaw: 0.1521,
    l_hip_roll: -0.0403, l_hip_pitch: 0.9003, l_knee: 0.44, l_ankle_pitch: -0.2136, l_ankle_roll: 0.0435, r_hip_yaw: 0.1757, r_hip_roll: 0.0535, r_hip_pitch: 0.4282, r_knee: 0.796, r_ankle_pitch: 0.6147,
    r_ankle_roll: -0.0532}
- beat: 11.75
  pose: {head_pan: -0.0521, head_tilt: -0.1749, l_shoulder_pitch: 0.9106, l_shoulder_roll: 0.5374, l_elbow: 1.6144, r_shoulder_pitch: 1.8538, r_shoulder_roll: -0.2447, r_elbow: 2.0019, l_hip_yaw: 0.1387,
    l_hip_roll: -0.0377, l_hip_pitch: 0.9018, l_knee: 0.438, l_ankle_pitch: -0.217, l_ankle_roll: 0.0426, r_hip_yaw: 0.1626, r_hip_roll: 0.0569, r_hip_pitch: 0.4274, r_knee: 0.7996, r_ankle_pitch: 0.6191,
    r_ankle_roll: -0.055}
- beat: 11.875
  pose: {head_pan: -0.0525, head_tilt: -0.1731, l_shoulder_pitch: 0.9066, l_shoulder_roll: 0.5382, l_elbow: 1.6144, r_shoulder_pitch: 1.8484, r_shoulder_roll: -0.2484, r_elbow: 2.0009, l_hip_yaw: 0.1278,
    l_hip_roll: -0.0386, l_hip_pitch: 0.9028, l_knee: 0.4352, l_ankle_pitch: -0.2204, l_ankle_roll: 0.043, r_hip_yaw: 0.1519, r_hip_roll: 0.0567, r_hip_pitch: 0.4287, r_knee: 0.8054, r_ankle_pitch: 0.6241,
    r_ankle_roll: -0.0553}
- beat: 12
  pose: {head_pan: -0.0539, head_tilt: -0.1703, l_shoulder_pitch: 0.9075, l_shoulder_roll: 0.5395, l_elbow: 1.6161, r_shoulder_pitch: 1.8431, r_shoulder_roll: -0.2538, r_elbow: 2.0002, l_hip_yaw: 0.1191,
    l_hip_roll: -0.04, l_hip_pitch: 0.9048, l_knee: 0.4316, l_ankle_pitch: -0.2244, l_ankle_roll: 0.0437, r_hip_yaw: 0.1434, r_hip_roll: 0.0558, r_hip_pitch: 0.4326, r_knee: 0.8121, r_ankle_pitch: 0.6285,
    r_ankle_roll: -0.0552}
- beat: 12.125
  pose: {head_pan: -0.0561, head_tilt: -0.1661, l_shoulder_pitch: 0.9175, l_shoulder_roll: 0.5438, l_elbow: 1.6182, r_shoulder_pitch: 1.8421, r_shoulder_roll: -0.2597, r_elbow: 1.999, l_hip_yaw: 0.1112,
    l_hip_roll: -0.0385, l_hip_pitch: 0.91, l_knee: 0.4271, l_ankle_pitch: -0.2301, l_ankle_roll: 0.0432, r_hip_yaw: 0.136, r_hip_roll: 0.0577, r_hip_pitch: 0.44, r_knee: 0.8182, r_ankle_pitch: 0.6311,
    r_ankle_roll: -0.0562}
- beat: 12.25
  pose: {head_pan: -0.0585, head_tilt: -0.1614, l_shoulder_pitch: 0.9337, l_shoulder_roll: 0.5496, l_elbow: 1.62, r_shoulder_pitch: 1.8433, r_shoulder_roll: -0.2627, r_elbow: 1.9948, l_hip_yaw: 0.1035,
    l_hip_roll: -0.0326, l_hip_pitch: 0.9186, l_knee: 0.4218, l_ankle_pitch: -0.2377, l_ankle_roll: 0.041, r_hip_yaw: 0.1291, r_hip_roll: 0.0639, r_hip_pitch: 0.4506, r_knee: 0.823, r_ankle_pitch: 0.6319,
    r_ankle_roll: -0.0588}
- beat: 12.375
  pose: {head_pan: -0.0603, head_tilt: -0.1582, l_shoulder_pitch: 0.9484, l_shoulder_roll: 0.5525, l_elbow: 1.6209, r_shoulder_pitch: 1.8419, r_shoulder_roll: -0.2623, r_elbow: 1.9892, l_hip_yaw: 0.0956,
    l_hip_roll: -0.0232, l_hip_pitch: 0.9286, l_knee: 0.417, l_ankle_pitch: -0.2457, l_ankle_roll: 0.0375, r_hip_yaw: 0.122, r_hip_roll: 0.0734, r_hip_pitch: 0.4609, r_knee: 0.8257, r_ankle_pitch: 0.6314,
    r_ankle_roll: -0.0626}
- beat: 12.5
  pose: {head_pan: -0.0614, head_tilt: -0.1569, l_shoulder_pitch: 0.9573, l_shoulder_roll: 0.5487, l_elbow: 1.6204, r_shoulder_pitch: 1.8385, r_shoulder_roll: -0.2622, r_elbow: 1.9865, l_hip_yaw: 0.0863,
    l_hip_roll: -0.0118, l_hip_pitch: 0.9374, l_knee: 0.4137, l_ankle_pitch: -0.2525, l_ankle_roll: 0.0333, r_hip_yaw: 0.1133, r_hip_roll: 0.085, r_hip_pitch: 0.4672, r_knee: 0.8258, r_ankle_pitch: 0.6308,
    r_ankle_roll: -0.0672}
- beat: 12.625
  pose: {head_pan: -0.0618, head_tilt: -0.1559, l_shoulder_pitch: 0.961, l_shoulder_roll: 0.5411, l_elbow: 1.6199, r_shoulder_pitch: 1.8378, r_shoulder_roll: -0.2642, r_elbow: 1.9885, l_hip_yaw: 0.075,
    l_hip_roll: -0.0009, l_hip_pitch: 0.944, l_knee: 0.4115, l_ankle_pitch: -0.2579, l_ankle_roll: 0.0293, r_hip_yaw: 0.1024, r_hip_roll: 0.0961, r_hip_pitch: 0.4698, r_knee: 0.8252, r_ankle_pitch: 0.6313,
    r_ankle_roll: -0.0715}
- beat: 12.75
  pose: {head_pan: -0.0618, head_tilt: -0.154, l_shoulder_pitch: 0.9607, l_shoulder_roll: 0.5353, l_elbow: 1.6217, r_shoulder_pitch: 1.8421, r_shoulder_roll: -0.2669, r_elbow: 1.9935, l_hip_yaw: 0.0627,
    l_hip_roll: 0.0076, l_hip_pitch: 0.9489, l_knee: 0.4095, l_ankle_pitch: -0.2625, l_ankle_roll: 0.0262, r_hip_yaw: 0.0905, r_hip_roll: 0.1049, r_hip_pitch: 0.4709, r_knee: 0.8259, r_ankle_pitch: 0.6333,
    r_ankle_roll: -0.075}
- beat: 12.875
  pose: {head_pan: -0.062, head_tilt: -0.1512, l_shoulder_pitch: 0.9593, l_shoulder_roll: 0.5324, l_elbow: 1.6249, r_shoulder_pitch: 1.8477, r_shoulder_roll: -0.2688, r_elbow: 1.9985, l_hip_yaw: 0.0508,
    l_hip_roll: 0.0136, l_hip_pitch: 0.9527, l_knee: 0.4073, l_ankle_pitch: -0.2668, l_ankle_roll: 0.0239, r_hip_yaw: 0.0788, r_hip_roll: 0.1112, r_hip_pitch: 0.4723, r_knee: 0.8283, r_ankle_pitch: 0.6364,
    r_ankle_roll: -0.0776}
- beat: 13
  pose: {head_pan: -0.0626, head_tilt: -0.1484, l_shoulder_pitch: 0.9586, l_shoulder_roll: 0.5311, l_elbow: 1.627, r_shoulder_pitch: 1.8505, r_shoulder_roll: -0.2694, r_elbow: 2.0008, l_hip_yaw: 0.0399,
    l_hip_roll: 0.017, l_hip_pitch: 0.9557, l_knee: 0.4047, l_ankle_pitch: -0.2708, l_ankle_roll: 0.0226, r_hip_yaw: 0.0682, r_hip_roll: 0.1148, r_hip_pitch: 0.4743, r_knee: 0.8325, r_ankle_pitch: 0.6402,
    r_ankle_roll: -0.0792}
- beat: 13.125
  pose: {head_pan: -0.0636, head_tilt: -0.1467, l_shoulder_pitch: 0.9588, l_shoulder_roll: 0.5301, l_elbow: 1.6262, r_shoulder_pitch: 1.8493, r_shoulder_roll: -0.2697, r_elbow: 2.0001, l_hip_yaw: 0.0301,
    l_hip_roll: 0.0193, l_hip_pitch: 0.9576, l_knee: 0.4028, l_ankle_pitch: -0.274, l_ankle_roll: 0.0217, r_hip_yaw: 0.0585, r_hip_roll: 0.1173, r_hip_pitch: 0.4753, r_knee: 0.8365, r_ankle_pitch: 0.644,
    r_ankle_roll: -0.0804}
- beat: 13.25
  pose: {head_pan: -0.0644, head_tilt: -0.1466, l_shoulder_pitch: 0.959, l_shoulder_roll: 0.5283, l_elbow: 1.6223, r_shoulder_pitch: 1.8483, r_shoulder_roll: -0.2722, r_elbow: 1.9981, l_hip_yaw: 0.0204,
    l_hip_roll: 0.0209, l_hip_pitch: 0.9574, l_knee: 0.4023, l_ankle_pitch: -0.2754, l_ankle_roll: 0.021, r_hip_yaw: 0.0487, r_hip_roll: 0.1192, r_hip_pitch: 0.4727, r_knee: 0.8389, r_ankle_pitch: 0.6478,
    r_ankle_roll: -0.0812}
- beat: 13.375
  pose: {head_pan: -0.0646, head_tilt: -0.147, l_shoulder_pitch: 0.9577, l_shoulder_roll: 0.5245, l_elbow: 1.6189, r_shoulder_pitch: 1.8512, r_shoulder_roll: -0.2779, r_elbow: 1.9973, l_hip_yaw: 0.0094,
    l_hip_roll: 0.0214, l_hip_pitch: 0.9553, l_knee: 0.4027, l_ankle_pitch: -0.2756, l_ankle_roll: 0.0208, r_hip_yaw: 0.0375, r_hip_roll: 0.1199, r_hip_pitch: 0.4672, r_knee: 0.8407, r_ankle_pitch: 0.6524,
    r_ankle_roll: -0.0816}
- beat: 13.5
  pose: {head_pan: -0.0646, head_tilt: -0.1475, l_shoulder_pitch: 0.9552, l_shoulder_roll: 0.518, l_elbow: 1.6183, r_shoulder_pitch: 1.8555, r_shoulder_roll: -0.2858, r_elbow: 1.9981, l_hip_yaw: -0.0033,
    l_hip_roll: 0.0208, l_hip_pitch: 0.9521, l_knee: 0.4035, l_ankle_pitch: -0.2754, l_ankle_roll: 0.021, r_hip_yaw: 0.0245, r_hip_roll: 0.1196, r_hip_pitch: 0.4601, r_knee: 0.843, r_ankle_pitch: 0.6581,
    r_ankle_roll: -0.0816}
- beat: 13.625
  pose: {head_pan: -0.0646, head_tilt: -0.1479, l_shoulder_pitch: 0.9527, l_shoulder_roll: 0.5099, l_elbow: 1.6189, r_shoulder_pitch: 1.8563, r_shoulder_roll: -0.2927, r_elbow: 1.9981, l_hip_yaw: -0.0167,
    l_hip_roll: 0.0197, l_hip_pitch: 0.9492, l_knee: 0.4037, l_ankle_pitch: -0.2757, l_ankle_roll: 0.0215, r_hip_yaw: 0.0109, r_hip_roll: 0.1187, r_hip_pitch: 0.4537, r_knee: 0.8463, r_ankle_pitch: 0.6643,
    r_ankle_roll: -0.0813}
- beat: 13.75
  pose: {head_pan: -0.0643, head_tilt: -0.148, l_shoulder_pitch: 0.9494, l_shoulder_roll: 0.5014, l_elbow: 1.6196, r_shoulder_pitch: 1.8523, r_shoulder_roll: -0.2958, r_elbow: 1.9961, l_hip_yaw: -0.0289,
    l_hip_roll: 0.0187, l_hip_pitch: 0.9476, l_knee: 0.403, l_ankle_pitch: -0.277, l_ankle_roll: 0.0218, r_hip_yaw: -0.0015, r_hip_roll: 0.1178, r_hip_pitch: 0.4501, r_knee: 0.8508, r_ankle_pitch: 0.6702,
    r_ankle_roll: -0.081}
- beat: 13.875
  pose: {head_pan: -0.0641, head_tilt: -0.1472, l_shoulder_pitch: 0.9457, l_shoulder_roll: 0.495, l_elbow: 1.6188, r_shoulder_pitch: 1.8462, r_shoulder_roll: -0.295, r_elbow: 1.9935, l_hip_yaw: -0.0385,
    l_hip_roll: 0.0189, l_hip_pitch: 0.9482, l_knee: 0.4014, l_ankle_pitch: -0.2794, l_ankle_roll: 0.0216, r_hip_yaw: -0.0112, r_hip_roll: 0.1181, r_hip_pitch: 0.4501, r_knee: 0.8555, r_ankle_pitch: 0.6747,
    r_ankle_roll: -0.0813}
- beat: 14
  pose: {head_pan: -0.0638, head_tilt: -0.1457, l_shoulder_pitch: 0.9447, l_shoulder_roll: 0.4937, l_elbow: 1.614, r_shoulder_pitch: 1.8404, r_shoulder_roll: -0.291, r_elbow: 1.9907, l_hip_yaw: -0.0446,
    l_hip_roll: 0.0216, l_hip_pitch: 0.951, l_knee: 0.3993, l_ankle_pitch: -0.2827, l_ankle_roll: 0.0205, r_hip_yaw: -0.0171, r_hip_roll: 0.1208, r_hip_pitch: 0.4531, r_knee: 0.859, r_ankle_pitch: 0.6768,
    r_ankle_roll: -0.0824}
- beat: 14.125
  pose: {head_pan: -0.0633, head_tilt: -0.1439, l_shoulder_pitch: 0.9473, l_shoulder_roll: 0.4988, l_elbow: 1.6056, r_shoulder_pitch: 1.8386, r_shoulder_roll: -0.2854, r_elbow: 1.9872, l_hip_yaw: -0.0475,
    l_hip_roll: 0.0259, l_hip_pitch: 0.9549, l_knee: 0.3973, l_ankle_pitch: -0.2859, l_ankle_roll: 0.0186, r_hip_yaw: -0.0198, r_hip_roll: 0.125, r_hip_pitch: 0.4575, r_knee: 0.8608, r_ankle_pitch: 0.677,
    r_ankle_roll: -0.0842}
- beat: 14.25
  pose: {head_pan: -0.0627, head_tilt: -0.1428, l_shoulder_pitch: 0.9497, l_shoulder_roll: 0.509, l_elbow: 1.5964, r_shoulder_pitch: 1.8412, r_shoulder_roll: -0.28, r_elbow: 1.9828, l_hip_yaw: -0.0476,
    l_hip_roll: 0.0305, l_hip_pitch: 0.9582, l_knee: 0.3962, l_ankle_pitch: -0.2879, l_ankle_roll: 0.0166, r_hip_yaw: -0.0196, r_hip_roll: 0.1294, r_hip_pitch: 0.4607, r_knee: 0.8601, r_ankle_pitch: 0.6757,
    r_ankle_roll: -0.0861}
- beat: 14.375
  pose: {head_pan: -0.0626, head_tilt: -0.1425, l_shoulder_pitch: 0.9496, l_shoulder_roll: 0.5209, l_elbow: 1.5885, r_shoulder_pitch: 1.8456, r_shoulder_roll: -0.2767, r_elbow: 1.9801, l_hip_yaw: -0.0453,
    l_hip_roll: 0.0352, l_hip_pitch: 0.96, l_knee: 0.3969, l_ankle_pitch: -0.288, l_ankle_roll: 0.0146, r_hip_yaw: -0.0173, r_hip_roll: 0.1339, r_hip_pitch: 0.4609, r_knee: 0.8562, r_ankle_pitch: 0.6728,
    r_ankle_roll: -0.0879}
- beat: 14.5
  pose: {head_pan: -0.063, head_tilt: -0.1424, l_shoulder_pitch: 0.9471, l_shoulder_roll: 0.5316, l_elbow: 1.5825, r_shoulder_pitch: 1.8482, r_shoulder_roll: -0.2764, r_elbow: 1.9816, l_hip_yaw: -0.0419,
    l_hip_roll: 0.0406, l_hip_pitch: 0.9607, l_knee: 0.3988, l_ankle_pitch: -0.2866, l_ankle_roll: 0.0125, r_hip_yaw: -0.0138, r_hip_roll: 0.1391, r_hip_pitch: 0.4583, r_knee: 0.8494, r_ankle_pitch: 0.6688,
    r_ankle_roll: -0.0899}
- beat: 14.625
  pose: {head_pan: -0.0631, head_tilt: -0.1423, l_shoulder_pitch: 0.9436, l_shoulder_roll: 0.5398, l_elbow: 1.5773, r_shoulder_pitch: 1.8482, r_shoulder_roll: -0.2782, r_elbow: 1.9869, l_hip_yaw: -0.0386,
    l_hip_roll: 0.0468, l_hip_pitch: 0.961, l_knee: 0.4016, l_ankle_pitch: -0.2846, l_ankle_roll: 0.01, r_hip_yaw: -0.0107, r_hip_roll: 0.145, r_hip_pitch: 0.4541, r_knee: 0.841, r_ankle_pitch: 0.6643,
    r_ankle_roll: -0.0921}
- beat: 14.75
  pose: {head_pan: -0.0626, head_tilt: -0.1418, l_shoulder_pitch: 0.9402, l_shoulder_roll: 0.5456, l_elbow: 1.5721, r_shoulder_pitch: 1.8472, r_shoulder_roll: -0.2803, r_elbow: 1.9925, l_hip_yaw: -0.0366,
    l_hip_roll: 0.0528, l_hip_pitch: 0.9611, l_knee: 0.4042, l_ankle_pitch: -0.2828, l_ankle_roll: 0.0077, r_hip_yaw: -0.0087, r_hip_roll: 0.1508, r_hip_pitch: 0.4496, r_knee: 0.8332, r_ankle_pitch: 0.6605,
    r_ankle_roll: -0.0941}
- beat: 14.875
  pose: {head_pan: -0.062, head_tilt: -0.1405, l_shoulder_pitch: 0.9368, l_shoulder_roll: 0.5491, l_elbow: 1.5674, r_shoulder_pitch: 1.8471, r_shoulder_roll: -0.2818, r_elbow: 1.9963, l_hip_yaw: -0.0359,
    l_hip_roll: 0.0573, l_hip_pitch: 0.9612, l_knee: 0.406, l_ankle_pitch: -0.2816, l_ankle_roll: 0.0059, r_hip_yaw: -0.0081, r_hip_roll: 0.1551, r_hip_pitch: 0.4461, r_knee: 0.8276, r_ankle_pitch: 0.6579,
    r_ankle_roll: -0.0957}
- beat: 15
  pose: {head_pan: -0.0619, head_tilt: -0.139, l_shoulder_pitch: 0.9331, l_shoulder_roll: 0.5505, l_elbow: 1.5637, r_shoulder_pitch: 1.8472, r_shoulder_roll: -0.2832, r_elbow: 1.9991, l_hip_yaw: -0.0355,
    l_hip_roll: 0.0603, l_hip_pitch: 0.9612, l_knee: 0.4073, l_ankle_pitch: -0.2808, l_ankle_roll: 0.0048, r_hip_yaw: -0.0078, r_hip_roll: 0.158, r_hip_pitch: 0.4437, r_knee: 0.8238, r_ankle_pitch: 0.6563,
    r_ankle_roll: -0.0967}
- beat: 15.125
  pose: {head_pan: -0.0621, head_tilt: -0.1377, l_shoulder_pitch: 0.9298, l_shoulder_roll: 0.5507, l_elbow: 1.5613, r_shoulder_pitch: 1.8468, r_shoulder_roll: -0.2851, r_elbow: 2.0026, l_hip_yaw: -0.0341,
    l_hip_roll: 0.0615, l_hip_pitch: 0.9608, l_knee: 0.4085, l_ankle_pitch: -0.2797, l_ankle_roll: 0.0043, r_hip_yaw: -0.0065, r_hip_roll: 0.1592, r_hip_pitch: 0.4418, r_knee: 0.821, r_ankle_pitch: 0.6549,
    r_ankle_roll: -0.0971}
- beat: 15.25
  pose: {head_pan: -0.062, head_tilt: -0.1369, l_shoulder_pitch: 0.9272, l_shoulder_roll: 0.5506, l_elbow: 1.5595, r_shoulder_pitch: 1.8468, r_shoulder_roll: -0.2878, r_elbow: 2.0072, l_hip_yaw: -0.031,
    l_hip_roll: 0.0609, l_hip_pitch: 0.9596, l_knee: 0.4098, l_ankle_pitch: -0.2779, l_ankle_roll: 0.0047, r_hip_yaw: -0.0035, r_hip_roll: 0.1585, r_hip_pitch: 0.4399, r_knee: 0.8185, r_ankle_pitch: 0.6534,
    r_ankle_roll: -0.0967}
- beat: 15.375
  pose: {head_pan: -0.0618, head_tilt: -0.1365, l_shoulder_pitch: 0.9259, l_shoulder_roll: 0.5512, l_elbow: 1.5579, r_shoulder_pitch: 1.848, r_shoulder_roll: -0.2917, r_elbow: 2.0118, l_hip_yaw: -0.0253,
    l_hip_roll: 0.058, l_hip_pitch: 0.9572, l_knee: 0.4117, l_ankle_pitch: -0.2751, l_ankle_roll: 0.0059, r_hip_yaw: 0.0021, r_hip_roll: 0.1558, r_hip_pitch: 0.4378, r_knee: 0.8161, r_ankle_pitch: 0.6516,
    r_ankle_roll: -0.0956}
- beat: 15.5
  pose: {head_pan: -0.0617, head_tilt: -0.1364, l_shoulder_pitch: 0.9276, l_shoulder_roll: 0.5531, l_elbow: 1.5555, r_shoulder_pitch: 1.8484, r_shoulder_roll: -0.2965, r_elbow: 2.0147, l_hip_yaw: -0.0177,
    l_hip_roll: 0.054, l_hip_pitch: 0.9544, l_knee: 0.4136, l_ankle_pitch: -0.2718, l_ankle_roll: 0.0076, r_hip_yaw: 0.0095, r_hip_roll: 0.1518, r_hip_pitch: 0.4359, r_knee: 0.8137, r_ankle_pitch: 0.6495,
    r_ankle_roll: -0.0939}
- beat: 15.625
  pose: {head_pan: -0.0613, head_tilt: -0.1358, l_shoulder_pitch: 0.9355, l_shoulder_roll: 0.5554, l_elbow: 1.5502, r_shoulder_pitch: 1.8452, r_shoulder_roll: -0.3014, r_elbow: 2.0145, l_hip_yaw: -0.008,
    l_hip_roll: 0.0482, l_hip_pitch: 0.9516, l_knee: 0.4149, l_ankle_pitch: -0.2688, l_ankle_roll: 0.0099, r_hip_yaw: 0.0191, r_hip_roll: 0.1462, r_hip_pitch: 0.4361, r_knee: 0.8128, r_ankle_pitch: 0.6472,
    r_ankle_roll: -0.0917}
- beat: 15.75
  pose: {head_pan: -0.0601, head_tilt: -0.1339, l_shoulder_pitch: 0.9477, l_shoulder_roll: 0.5569, l_elbow: 1.5431, r_shoulder_pitch: 1.8388, r_shoulder_roll: -0.3057, r_elbow: 2.0128, l_hip_yaw: 0.0039,
    l_hip_roll: 0.0402, l_hip_pitch: 0.9498, l_knee: 0.4145, l_ankle_pitch: -0.267, l_ankle_roll: 0.0131, r_hip_yaw: 0.0311, r_hip_roll: 0.1383, r_hip_pitch: 0.4404, r_knee: 0.815, r_ankle_pitch: 0.6453,
    r_ankle_roll: -0.0886}
- beat: 15.875
  pose: {head_pan: -0.0575, head_tilt: -0.1306, l_shoulder_pitch: 0.9597, l_shoulder_roll: 0.5573, l_elbow: 1.5372, r_shoulder_pitch: 1.8306, r_shoulder_roll: -0.3091, r_elbow: 2.0114, l_hip_yaw: 0.0188,
    l_hip_roll: 0.0297, l_hip_pitch: 0.9494, l_knee: 0.4121, l_ankle_pitch: -0.2666, l_ankle_roll: 0.0173, r_hip_yaw: 0.0462, r_hip_roll: 0.1277, r_hip_pitch: 0.4502, r_knee: 0.8207, r_ankle_pitch: 0.6434,
    r_ankle_roll: -0.0845}
- beat: 16
  pose: {head_pan: -0.0547, head_tilt: -0.1275, l_shoulder_pitch: 0.9675, l_shoulder_roll: 0.5571, l_elbow: 1.5337, r_shoulder_pitch: 1.8238, r_shoulder_roll: -0.3117, r_elbow: 2.0108, l_hip_yaw: 0.0331,
    l_hip_roll: 0.0196, l_hip_pitch: 0.9496, l_knee: 0.4095, l_ankle_pitch: -0.2666, l_ankle_roll: 0.0213, r_hip_yaw: 0.0608, r_hip_roll: 0.1176, r_hip_pitch: 0.4603, r_knee: 0.8263, r_ankle_pitch: 0.6416,
    r_ankle_roll: -0.0805}
