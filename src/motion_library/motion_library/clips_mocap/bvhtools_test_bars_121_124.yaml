# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_121_124
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 121-124, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0226, head_tilt: -0.0672, l_shoulder_pitch: 0.4452, l_shoulder_roll: 0.0503, l_elbow: 1.25, r_shoulder_pitch: 0.9042, r_shoulder_roll: 0.1515, r_elbow: 0.6188, l_hip_yaw: -0.0442,
    l_hip_roll: 0.094, l_hip_pitch: 0.7345, l_knee: 0.6564, l_ankle_pitch: 0.1058, l_ankle_roll: -0.005, r_hip_yaw: -0.0269, r_hip_roll: 0.1857, r_hip_pitch: 0.4271, r_knee: 0.5949, r_ankle_pitch: 0.3542,
    r_ankle_roll: -0.0983}
- beat: 0.125
  pose: {head_pan: -0.0257, head_tilt: -0.0665, l_shoulder_pitch: 0.4383, l_shoulder_roll: 0.0591, l_elbow: 1.2529, r_shoulder_pitch: 0.8992, r_shoulder_roll: 0.1596, r_elbow: 0.6153, l_hip_yaw: -0.0318,
    l_hip_roll: 0.0981, l_hip_pitch: 0.7392, l_knee: 0.6615, l_ankle_pitch: 0.1091, l_ankle_roll: -0.0065, r_hip_yaw: -0.0142, r_hip_roll: 0.1897, r_hip_pitch: 0.4303, r_knee: 0.5891, r_ankle_pitch: 0.3482,
    r_ankle_roll: -0.0997}
- beat: 0.25
  pose: {head_pan: -0.0316, head_tilt: -0.0656, l_shoulder_pitch: 0.4249, l_shoulder_roll: 0.0707, l_elbow: 1.257, r_shoulder_pitch: 0.8881, r_shoulder_roll: 0.1695, r_elbow: 0.6115, l_hip_yaw: -0.0137,
    l_hip_roll: 0.1071, l_hip_pitch: 0.7448, l_knee: 0.6741, l_ankle_pitch: 0.1176, l_ankle_roll: -0.0095, r_hip_yaw: 0.004, r_hip_roll: 0.1984, r_hip_pitch: 0.4299, r_knee: 0.5789, r_ankle_pitch: 0.3399,
    r_ankle_roll: -0.1025}
- beat: 0.375
  pose: {head_pan: -0.0417, head_tilt: -0.0655, l_shoulder_pitch: 0.402, l_shoulder_roll: 0.0706, l_elbow: 1.2608, r_shoulder_pitch: 0.8678, r_shoulder_roll: 0.1686, r_elbow: 0.6153, l_hip_yaw: 0.0073,
    l_hip_roll: 0.1211, l_hip_pitch: 0.7423, l_knee: 0.7011, l_ankle_pitch: 0.1385, l_ankle_roll: -0.0139, r_hip_yaw: 0.0241, r_hip_roll: 0.2119, r_hip_pitch: 0.4138, r_knee: 0.5661, r_ankle_pitch: 0.3349,
    r_ankle_roll: -0.1061}
- beat: 0.5
  pose: {head_pan: -0.0531, head_tilt: -0.0641, l_shoulder_pitch: 0.3907, l_shoulder_roll: 0.0581, l_elbow: 1.2585, r_shoulder_pitch: 0.8543, r_shoulder_roll: 0.1553, r_elbow: 0.6261, l_hip_yaw: 0.0316,
    l_hip_roll: 0.1311, l_hip_pitch: 0.7233, l_knee: 0.7356, l_ankle_pitch: 0.17, l_ankle_roll: -0.0163, r_hip_yaw: 0.0463, r_hip_roll: 0.2216, r_hip_pitch: 0.3819, r_knee: 0.5589, r_ankle_pitch: 0.3373,
    r_ankle_roll: -0.108}
- beat: 0.625
  pose: {head_pan: -0.0615, head_tilt: -0.0587, l_shoulder_pitch: 0.4061, l_shoulder_roll: 0.0572, l_elbow: 1.2572, r_shoulder_pitch: 0.8641, r_shoulder_roll: 0.152, r_elbow: 0.6311, l_hip_yaw: 0.0585,
    l_hip_roll: 0.1287, l_hip_pitch: 0.6926, l_knee: 0.7589, l_ankle_pitch: 0.1982, l_ankle_roll: -0.015, r_hip_yaw: 0.0708, r_hip_roll: 0.2193, r_hip_pitch: 0.351, r_knee: 0.5617, r_ankle_pitch: 0.3447,
    r_ankle_roll: -0.1064}
- beat: 0.75
  pose: {head_pan: -0.0671, head_tilt: -0.054, l_shoulder_pitch: 0.4225, l_shoulder_roll: 0.0566, l_elbow: 1.2661, r_shoulder_pitch: 0.8865, r_shoulder_roll: 0.1548, r_elbow: 0.6357, l_hip_yaw: 0.0795,
    l_hip_roll: 0.1142, l_hip_pitch: 0.6637, l_knee: 0.7623, l_ankle_pitch: 0.2124, l_ankle_roll: -0.0098, r_hip_yaw: 0.0901, r_hip_roll: 0.2052, r_hip_pitch: 0.3339, r_knee: 0.5715, r_ankle_pitch: 0.353,
    r_ankle_roll: -0.1014}
- beat: 0.875
  pose: {head_pan: -0.0719, head_tilt: -0.0527, l_shoulder_pitch: 0.43, l_shoulder_roll: 0.0541, l_elbow: 1.2786, r_shoulder_pitch: 0.9087, r_shoulder_roll: 0.1576, r_elbow: 0.6421, l_hip_yaw: 0.0942, l_hip_roll: 0.0981,
    l_hip_pitch: 0.6461, l_knee: 0.7556, l_ankle_pitch: 0.2155, l_ankle_roll: -0.0041, r_hip_yaw: 0.104, r_hip_roll: 0.1893, r_hip_pitch: 0.3305, r_knee: 0.5808, r_ankle_pitch: 0.3578, r_ankle_roll: -0.0959}
- beat: 1
  pose: {head_pan: -0.0754, head_tilt: -0.053, l_shoulder_pitch: 0.4326, l_shoulder_roll: 0.0527, l_elbow: 1.2881, r_shoulder_pitch: 0.9246, r_shoulder_roll: 0.1603, r_elbow: 0.647, l_hip_yaw: 0.104, l_hip_roll: 0.0866,
    l_hip_pitch: 0.6368, l_knee: 0.7488, l_ankle_pitch: 0.2153, l_ankle_roll: -0.0, r_hip_yaw: 0.1137, r_hip_roll: 0.1779, r_hip_pitch: 0.3318, r_knee: 0.5871, r_ankle_pitch: 0.3599, r_ankle_roll: -0.0919}
- beat: 1.125
  pose: {head_pan: -0.0791, head_tilt: -0.0542, l_shoulder_pitch: 0.433, l_shoulder_roll: 0.0516, l_elbow: 1.2988, r_shoulder_pitch: 0.942, r_shoulder_roll: 0.1642, r_elbow: 0.6523, l_hip_yaw: 0.1151, l_hip_roll: 0.0737,
    l_hip_pitch: 0.6288, l_knee: 0.74, l_ankle_pitch: 0.2136, l_ankle_roll: 0.0044, r_hip_yaw: 0.1246, r_hip_roll: 0.165, r_hip_pitch: 0.3361, r_knee: 0.5937, r_ankle_pitch: 0.3612, r_ankle_roll: -0.0874}
- beat: 1.25
  pose: {head_pan: -0.085, head_tilt: -0.058, l_shoulder_pitch: 0.4288, l_shoulder_roll: 0.0501, l_elbow: 1.3181, r_shoulder_pitch: 0.9717, r_shoulder_roll: 0.1731, r_elbow: 0.662, l_hip_yaw: 0.1354, l_hip_roll: 0.0493,
    l_hip_pitch: 0.6182, l_knee: 0.7215, l_ankle_pitch: 0.2076, l_ankle_roll: 0.0127, r_hip_yaw: 0.145, r_hip_roll: 0.1404, r_hip_pitch: 0.349, r_knee: 0.6059, r_ankle_pitch: 0.362, r_ankle_roll: -0.0788}
- beat: 1.375
  pose: {head_pan: -0.0917, head_tilt: -0.0648, l_shoulder_pitch: 0.412, l_shoulder_roll: 0.0491, l_elbow: 1.3449, r_shoulder_pitch: 1.0062, r_shoulder_roll: 0.1885, r_elbow: 0.6766, l_hip_yaw: 0.1671,
    l_hip_roll: 0.0049, l_hip_pitch: 0.6093, l_knee: 0.6843, l_ankle_pitch: 0.1907, l_ankle_roll: 0.0277, r_hip_yaw: 0.1776, r_hip_roll: 0.0948, r_hip_pitch: 0.3829, r_knee: 0.6278, r_ankle_pitch: 0.3611,
    r_ankle_roll: -0.0629}
- beat: 1.5
  pose: {head_pan: -0.0976, head_tilt: -0.0695, l_shoulder_pitch: 0.3975, l_shoulder_roll: 0.0489, l_elbow: 1.3485, r_shoulder_pitch: 1.0107, r_shoulder_roll: 0.1908, r_elbow: 0.6862, l_hip_yaw: 0.1923,
    l_hip_roll: -0.0498, l_hip_pitch: 0.6107, l_knee: 0.6357, l_ankle_pitch: 0.1628, l_ankle_roll: 0.0461, r_hip_yaw: 0.2045, r_hip_roll: 0.0386, r_hip_pitch: 0.4342, r_knee: 0.6559, r_ankle_pitch: 0.3595,
    r_ankle_roll: -0.0432}
- beat: 1.625
  pose: {head_pan: -0.1039, head_tilt: -0.0754, l_shoulder_pitch: 0.393, l_shoulder_roll: 0.0406, l_elbow: 1.3115, r_shoulder_pitch: 0.9773, r_shoulder_roll: 0.1675, r_elbow: 0.6854, l_hip_yaw: 0.1933,
    l_hip_roll: -0.0762, l_hip_pitch: 0.6164, l_knee: 0.6107, l_ankle_pitch: 0.1459, l_ankle_roll: 0.0556, r_hip_yaw: 0.2068, r_hip_roll: 0.0118, r_hip_pitch: 0.4616, r_knee: 0.6707, r_ankle_pitch: 0.3602,
    r_ankle_roll: -0.0336}
- beat: 1.75
  pose: {head_pan: -0.1066, head_tilt: -0.0827, l_shoulder_pitch: 0.3795, l_shoulder_roll: 0.0304, l_elbow: 1.2907, r_shoulder_pitch: 0.9503, r_shoulder_roll: 0.1479, r_elbow: 0.6877, l_hip_yaw: 0.1809,
    l_hip_roll: -0.0748, l_hip_pitch: 0.6077, l_knee: 0.6139, l_ankle_pitch: 0.1498, l_ankle_roll: 0.0556, r_hip_yaw: 0.1937, r_hip_roll: 0.0143, r_hip_pitch: 0.4483, r_knee: 0.6736, r_ankle_pitch: 0.3685,
    r_ankle_roll: -0.0345}
- beat: 1.875
  pose: {head_pan: -0.1065, head_tilt: -0.0881, l_shoulder_pitch: 0.3747, l_shoulder_roll: 0.0303, l_elbow: 1.2918, r_shoulder_pitch: 0.9476, r_shoulder_roll: 0.1449, r_elbow: 0.6905, l_hip_yaw: 0.1699,
    l_hip_roll: -0.0704, l_hip_pitch: 0.5941, l_knee: 0.6214, l_ankle_pitch: 0.1578, l_ankle_roll: 0.0542, r_hip_yaw: 0.1816, r_hip_roll: 0.0197, r_hip_pitch: 0.4277, r_knee: 0.6758, r_ankle_pitch: 0.3783,
    r_ankle_roll: -0.0367}
- beat: 2
  pose: {head_pan: -0.1054, head_tilt: -0.0924, l_shoulder_pitch: 0.3791, l_shoulder_roll: 0.0349, l_elbow: 1.2987, r_shoulder_pitch: 0.9563, r_shoulder_roll: 0.149, r_elbow: 0.6916, l_hip_yaw: 0.1622,
    l_hip_roll: -0.0679, l_hip_pitch: 0.5832, l_knee: 0.6269, l_ankle_pitch: 0.1637, l_ankle_roll: 0.0532, r_hip_yaw: 0.1731, r_hip_roll: 0.0228, r_hip_pitch: 0.4121, r_knee: 0.6781, r_ankle_pitch: 0.3858,
    r_ankle_roll: -0.0383}
- beat: 2.125
  pose: {head_pan: -0.1041, head_tilt: -0.0974, l_shoulder_pitch: 0.3881, l_shoulder_roll: 0.0418, l_elbow: 1.3081, r_shoulder_pitch: 0.9705, r_shoulder_roll: 0.1554, r_elbow: 0.6924, l_hip_yaw: 0.154,
    l_hip_roll: -0.0657, l_hip_pitch: 0.5714, l_knee: 0.6324, l_ankle_pitch: 0.1698, l_ankle_roll: 0.0522, r_hip_yaw: 0.164, r_hip_roll: 0.0257, r_hip_pitch: 0.3957, r_knee: 0.6809, r_ankle_pitch: 0.3938,
    r_ankle_roll: -0.0398}
- beat: 2.25
  pose: {head_pan: -0.1013, head_tilt: -0.1081, l_shoulder_pitch: 0.4181, l_shoulder_roll: 0.0588, l_elbow: 1.3316, r_shoulder_pitch: 1.0106, r_shoulder_roll: 0.1709, r_elbow: 0.6934, l_hip_yaw: 0.1381,
    l_hip_roll: -0.0631, l_hip_pitch: 0.5502, l_knee: 0.6416, l_ankle_pitch: 0.1798, l_ankle_roll: 0.0507, r_hip_yaw: 0.1463, r_hip_roll: 0.0295, r_hip_pitch: 0.3666, r_knee: 0.6868, r_ankle_pitch: 0.4085,
    r_ankle_roll: -0.0423}
- beat: 2.375
  pose: {head_pan: -0.0981, head_tilt: -0.1277, l_shoulder_pitch: 0.4939, l_shoulder_roll: 0.0904, l_elbow: 1.3847, r_shoulder_pitch: 1.1041, r_shoulder_roll: 0.1919, r_elbow: 0.6985, l_hip_yaw: 0.1076,
    l_hip_roll: -0.0612, l_hip_pitch: 0.5198, l_knee: 0.6541, l_ankle_pitch: 0.1926, l_ankle_roll: 0.0491, r_hip_yaw: 0.1131, r_hip_roll: 0.0332, r_hip_pitch: 0.3228, r_knee: 0.6963, r_ankle_pitch: 0.4316,
    r_ankle_roll: -0.0455}
- beat: 2.5
  pose: {head_pan: -0.0996, head_tilt: -0.1472, l_shoulder_pitch: 0.6127, l_shoulder_roll: 0.1258, l_elbow: 1.4696, r_shoulder_pitch: 1.2483, r_shoulder_roll: 0.1995, r_elbow: 0.7134, l_hip_yaw: 0.0624,
    l_hip_roll: -0.0587, l_hip_pitch: 0.4992, l_knee: 0.6649, l_ankle_pitch: 0.1993, l_ankle_roll: 0.0472, r_hip_yaw: 0.0656, r_hip_roll: 0.0375, r_hip_pitch: 0.2831, r_knee: 0.7028, r_ankle_pitch: 0.4533,
    r_ankle_roll: -0.049}
- beat: 2.625
  pose: {head_pan: -0.106, head_tilt: -0.1554, l_shoulder_pitch: 0.726, l_shoulder_roll: 0.1573, l_elbow: 1.5442, r_shoulder_pitch: 1.385, r_shoulder_roll: 0.2, r_elbow: 0.7331, l_hip_yaw: 0.0168, l_hip_roll: -0.0498,
    l_hip_pitch: 0.5076, l_knee: 0.6674, l_ankle_pitch: 0.192, l_ankle_roll: 0.043, r_hip_yaw: 0.0199, r_hip_roll: 0.0473, r_hip_pitch: 0.2724, r_knee: 0.7001, r_ankle_pitch: 0.4598, r_ankle_roll: -0.0541}
- beat: 2.75
  pose: {head_pan: -0.1111, head_tilt: -0.1537, l_shoulder_pitch: 0.7982, l_shoulder_roll: 0.1801, l_elbow: 1.5855, r_shoulder_pitch: 1.4704, r_shoulder_roll: 0.2, r_elbow: 0.7478, l_hip_yaw: -0.0169, l_hip_roll: -0.0355,
    l_hip_pitch: 0.5348, l_knee: 0.6625, l_ankle_pitch: 0.1754, l_ankle_roll: 0.037, r_hip_yaw: -0.0123, r_hip_roll: 0.0614, r_hip_pitch: 0.2864, r_knee: 0.6923, r_ankle_pitch: 0.4537, r_ankle_roll: -0.06}
- beat: 2.875
  pose: {head_pan: -0.1131, head_tilt: -0.1515, l_shoulder_pitch: 0.8316, l_shoulder_roll: 0.1924, l_elbow: 1.6061, r_shoulder_pitch: 1.5089, r_shoulder_roll: 0.2, r_elbow: 0.7557, l_hip_yaw: -0.0369, l_hip_roll: -0.0231,
    l_hip_pitch: 0.5573, l_knee: 0.658, l_ankle_pitch: 0.1625, l_ankle_roll: 0.032, r_hip_yaw: -0.0309, r_hip_roll: 0.0734, r_hip_pitch: 0.3008, r_knee: 0.6855, r_ankle_pitch: 0.4467, r_ankle_roll: -0.0648}
- beat: 3
  pose: {head_pan: -0.1135, head_tilt: -0.151, l_shoulder_pitch: 0.8449, l_shoulder_roll: 0.1984, l_elbow: 1.6169, r_shoulder_pitch: 1.5248, r_shoulder_roll: 0.2, r_elbow: 0.7598, l_hip_yaw: -0.0485, l_hip_roll: -0.015,
    l_hip_pitch: 0.5707, l_knee: 0.6556, l_ankle_pitch: 0.155, l_ankle_roll: 0.0288, r_hip_yaw: -0.0417, r_hip_roll: 0.0813, r_hip_pitch: 0.3092, r_knee: 0.6812, r_ankle_pitch: 0.4424, r_ankle_roll: -0.0678}
- beat: 3.125
  pose: {head_pan: -0.1136, head_tilt: -0.1512, l_shoulder_pitch: 0.8541, l_shoulder_roll: 0.2035, l_elbow: 1.6268, r_shoulder_pitch: 1.5368, r_shoulder_roll: 0.2, r_elbow: 0.7634, l_hip_yaw: -0.06, l_hip_roll: -0.0067,
    l_hip_pitch: 0.5836, l_knee: 0.6536, l_ankle_pitch: 0.148, l_ankle_roll: 0.0254, r_hip_yaw: -0.0525, r_hip_roll: 0.0893, r_hip_pitch: 0.3168, r_knee: 0.6768, r_ankle_pitch: 0.4383, r_ankle_roll: -0.0708}
- beat: 3.25
  pose: {head_pan: -0.1125, head_tilt: -0.1538, l_shoulder_pitch: 0.8545, l_shoulder_roll: 0.2077, l_elbow: 1.6407, r_shoulder_pitch: 1.5436, r_shoulder_roll: 0.2, r_elbow: 0.7675, l_hip_yaw: -0.0805, l_hip_roll: 0.0066,
    l_hip_pitch: 0.6003, l_knee: 0.6523, l_ankle_pitch: 0.1392, l_ankle_roll: 0.0201, r_hip_yaw: -0.0722, r_hip_roll: 0.1018, r_hip_pitch: 0.3235, r_knee: 0.6703, r_ankle_pitch: 0.4344, r_ankle_roll: -0.0754}
- beat: 3.375
  pose: {head_pan: -0.1099, head_tilt: -0.1589, l_shoulder_pitch: 0.8323, l_shoulder_roll: 0.2057, l_elbow: 1.6557, r_shoulder_pitch: 1.5346, r_shoulder_roll: 0.2, r_elbow: 0.7703, l_hip_yaw: -0.1163, l_hip_roll: 0.0227,
    l_hip_pitch: 0.6131, l_knee: 0.6558, l_ankle_pitch: 0.1332, l_ankle_roll: 0.0132, r_hip_yaw: -0.1077, r_hip_roll: 0.1164, r_hip_pitch: 0.3179, r_knee: 0.6633, r_ankle_pitch: 0.4364, r_ankle_roll: -0.0809}
- beat: 3.5
  pose: {head_pan: -0.1081, head_tilt: -0.159, l_shoulder_pitch: 0.8038, l_shoulder_roll: 0.1974, l_elbow: 1.66, r_shoulder_pitch: 1.5164, r_shoulder_roll: 0.2, r_elbow: 0.7683, l_hip_yaw: -0.1678, l_hip_roll: 0.0331,
    l_hip_pitch: 0.6082, l_knee: 0.6684, l_ankle_pitch: 0.1377, l_ankle_roll: 0.0077, r_hip_yaw: -0.1606, r_hip_roll: 0.1243, r_hip_pitch: 0.2861, r_knee: 0.6597, r_ankle_pitch: 0.4516, r_ankle_roll: -0.0838}
- beat: 3.625
  pose: {head_pan: -0.1057, head_tilt: -0.1538, l_shoulder_pitch: 0.803, l_shoulder_roll: 0.1904, l_elbow: 1.6593, r_shoulder_pitch: 1.5137, r_shoulder_roll: 0.2, r_elbow: 0.7674, l_hip_yaw: -0.2207, l_hip_roll: 0.0349,
    l_hip_pitch: 0.5951, l_knee: 0.6818, l_ankle_pitch: 0.1454, l_ankle_roll: 0.0048, r_hip_yaw: -0.2155, r_hip_roll: 0.1227, r_hip_pitch: 0.2474, r_knee: 0.6599, r_ankle_pitch: 0.4716, r_ankle_roll: -0.0832}
- beat: 3.75
  pose: {head_pan: -0.0992, head_tilt: -0.1509, l_shoulder_pitch: 0.8048, l_shoulder_roll: 0.1863, l_elbow: 1.6693, r_shoulder_pitch: 1.5176, r_shoulder_roll: 0.2, r_elbow: 0.7716, l_hip_yaw: -0.2544, l_hip_roll: 0.0295,
    l_hip_pitch: 0.5837, l_knee: 0.6882, l_ankle_pitch: 0.1501, l_ankle_roll: 0.0051, r_hip_yaw: -0.2504, r_hip_roll: 0.115, r_hip_pitch: 0.2222, r_knee: 0.6628, r_ankle_pitch: 0.4865, r_ankle_roll: -0.0804}
- beat: 3.875
  pose: {head_pan: -0.0914, head_tilt: -0.1505, l_shoulder_pitch: 0.7986, l_shoulder_roll: 0.1824, l_elbow: 1.6828, r_shoulder_pitch: 1.5178, r_shoulder_roll: 0.2, r_elbow: 0.777, l_hip_yaw: -0.2669, l_hip_roll: 0.0233,
    l_hip_pitch: 0.5762, l_knee: 0.6902, l_ankle_pitch: 0.1529, l_ankle_roll: 0.0068, r_hip_yaw: -0.2635, r_hip_roll: 0.1078, r_hip_pitch: 0.2108, r_knee: 0.6657, r_ankle_pitch: 0.4941, r_ankle_roll: -0.0778}
- beat: 4
  pose: {head_pan: -0.0855, head_tilt: -0.1508, l_shoulder_pitch: 0.7924, l_shoulder_roll: 0.1789, l_elbow: 1.6922, r_shoulder_pitch: 1.5163, r_shoulder_roll: 0.2, r_elbow: 0.7808, l_hip_yaw: -0.2702, l_hip_roll: 0.0193,
    l_hip_pitch: 0.5718, l_knee: 0.691, l_ankle_pitch: 0.1547, l_ankle_roll: 0.0081, r_hip_yaw: -0.2672, r_hip_roll: 0.1036, r_hip_pitch: 0.2056, r_knee: 0.6674, r_ankle_pitch: 0.4974, r_ankle_roll: -0.0763}
- beat: 4.125
  pose: {head_pan: -0.0787, head_tilt: -0.1517, l_shoulder_pitch: 0.784, l_shoulder_roll: 0.1738, l_elbow: 1.702, r_shoulder_pitch: 1.5128, r_shoulder_roll: 0.2, r_elbow: 0.7845, l_hip_yaw: -0.2689, l_hip_roll: 0.0157,
    l_hip_pitch: 0.5679, l_knee: 0.6917, l_ankle_pitch: 0.1568, l_ankle_roll: 0.0096, r_hip_yaw: -0.2661, r_hip_roll: 0.1002, r_hip_pitch: 0.2024, r_knee: 0.6686, r_ankle_pitch: 0.4993, r_ankle_roll: -0.075}
- beat: 4.25
  pose: {head_pan: -0.0665, head_tilt: -0.1542, l_shoulder_pitch: 0.7675, l_shoulder_roll: 0.1633, l_elbow: 1.7163, r_shoulder_pitch: 1.5039, r_shoulder_roll: 0.2, r_elbow: 0.7885, l_hip_yaw: -0.2566, l_hip_roll: 0.0124,
    l_hip_pitch: 0.5632, l_knee: 0.6938, l_ankle_pitch: 0.1611, l_ankle_roll: 0.0115, r_hip_yaw: -0.254, r_hip_roll: 0.098, r_hip_pitch: 0.201, r_knee: 0.6688, r_ankle_pitch: 0.4984, r_ankle_roll: -0.0741}
- beat: 4.375
  pose: {head_pan: -0.0505, head_tilt: -0.1598, l_shoulder_pitch: 0.7361, l_shoulder_roll: 0.1498, l_elbow: 1.7239, r_shoulder_pitch: 1.4808, r_shoulder_roll: 0.2, r_elbow: 0.784, l_hip_yaw: -0.2057, l_hip_roll: 0.0196,
    l_hip_pitch: 0.5637, l_knee: 0.7015, l_ankle_pitch: 0.1713, l_ankle_roll: 0.0115, r_hip_yaw: -0.2027, r_hip_roll: 0.1086, r_hip_pitch: 0.2116, r_knee: 0.6609, r_ankle_pitch: 0.483, r_ankle_roll: -0.0776}
- beat: 4.5
  pose: {head_pan: -0.0467, head_tilt: -0.162, l_shoulder_pitch: 0.6958, l_shoulder_roll: 0.1426, l_elbow: 1.6929, r_shoulder_pitch: 1.4289, r_shoulder_roll: 0.2, r_elbow: 0.7562, l_hip_yaw: -0.1027, l_hip_roll: 0.0448,
    l_hip_pitch: 0.5737, l_knee: 0.7212, l_ankle_pitch: 0.1915, l_ankle_roll: 0.0067, r_hip_yaw: -0.0986, r_hip_roll: 0.1381, r_hip_pitch: 0.2368, r_knee: 0.6388, r_ankle_pitch: 0.4464, r_ankle_roll: -0.0866}
- beat: 4.625
  pose: {head_pan: -0.0619, head_tilt: -0.1564, l_shoulder_pitch: 0.6665, l_shoulder_roll: 0.1253, l_elbow: 1.6247, r_shoulder_pitch: 1.3624, r_shoulder_roll: 0.2, r_elbow: 0.7233, l_hip_yaw: 0.017, l_hip_roll: 0.0623,
    l_hip_pitch: 0.5858, l_knee: 0.7364, l_ankle_pitch: 0.2102, l_ankle_roll: 0.0042, r_hip_yaw: 0.0226, r_hip_roll: 0.1562, r_hip_pitch: 0.2733, r_knee: 0.6184, r_ankle_pitch: 0.4053, r_ankle_roll: -0.0899}
- beat: 4.75
  pose: {head_pan: -0.0761, head_tilt: -0.1535, l_shoulder_pitch: 0.6666, l_shoulder_roll: 0.1037, l_elbow: 1.5813, r_shoulder_pitch: 1.3359, r_shoulder_roll: 0.2, r_elbow: 0.7239, l_hip_yaw: 0.1061, l_hip_roll: 0.0566,
    l_hip_pitch: 0.5948, l_knee: 0.7316, l_ankle_pitch: 0.2139, l_ankle_roll: 0.0082, r_hip_yaw: 0.1132, r_hip_roll: 0.1486, r_hip_pitch: 0.3133, r_knee: 0.6123, r_ankle_pitch: 0.3768, r_ankle_roll: -0.0841}
- beat: 4.875
  pose: {head_pan: -0.082, head_tilt: -0.1566, l_shoulder_pitch: 0.6796, l_shoulder_roll: 0.0956, l_elbow: 1.5751, r_shoulder_pitch: 1.3422, r_shoulder_roll: 0.2, r_elbow: 0.7402, l_hip_yaw: 0.1547, l_hip_roll: 0.0448,
    l_hip_pitch: 0.5969, l_knee: 0.7228, l_ankle_pitch: 0.213, l_ankle_roll: 0.013, r_hip_yaw: 0.1626, r_hip_roll: 0.1348, r_hip_pitch: 0.3379, r_knee: 0.6135, r_ankle_pitch: 0.3634, r_ankle_roll: -0.0774}
- beat: 5
  pose: {head_pan: -0.084, head_tilt: -0.1602, l_shoulder_pitch: 0.6895, l_shoulder_roll: 0.0951, l_elbow: 1.5798, r_shoulder_pitch: 1.3532, r_shoulder_roll: 0.2, r_elbow: 0.7528, l_hip_yaw: 0.1807, l_hip_roll: 0.0363,
    l_hip_pitch: 0.5964, l_knee: 0.717, l_ankle_pitch: 0.2124, l_ankle_roll: 0.0161, r_hip_yaw: 0.1889, r_hip_roll: 0.125, r_hip_pitch: 0.3507, r_knee: 0.6155, r_ankle_pitch: 0.3573, r_ankle_roll: -0.0729}
- beat: 5.125
  pose: {head_pan: -0.0846, head_tilt: -0.1651, l_shoulder_pitch: 0.7013, l_shoulder_roll: 0.1011, l_elbow: 1.5934, r_shoulder_pitch: 1.3711, r_shoulder_roll: 0.2, r_elbow: 0.7661, l_hip_yaw: 0.2031, l_hip_roll: 0.0272,
    l_hip_pitch: 0.594, l_knee: 0.7112, l_ankle_pitch: 0.212, l_ankle_roll: 0.0193, r_hip_yaw: 0.2114, r_hip_roll: 0.1146, r_hip_pitch: 0.3607, r_knee: 0.6184, r_ankle_pitch: 0.3531, r_ankle_roll: -0.0685}
- beat: 5.25
  pose: {head_pan: -0.0841, head_tilt: -0.1743, l_shoulder_pitch: 0.7239, l_shoulder_roll: 0.1201, l_elbow: 1.6259, r_shoulder_pitch: 1.4085, r_shoulder_roll: 0.2, r_elbow: 0.7871, l_hip_yaw: 0.2351, l_hip_roll: 0.0124,
    l_hip_pitch: 0.5883, l_knee: 0.702, l_ankle_pitch: 0.2117, l_ankle_roll: 0.0242, r_hip_yaw: 0.2435, r_hip_roll: 0.0977, r_hip_pitch: 0.374, r_knee: 0.624, r_ankle_pitch: 0.3485, r_ankle_roll: -0.0615}
- beat: 5.375
  pose: {head_pan: -0.0818, head_tilt: -0.1873, l_shoulder_pitch: 0.766, l_shoulder_roll: 0.1655, l_elbow: 1.689, r_shoulder_pitch: 1.479, r_shoulder_roll: 0.2, r_elbow: 0.8102, l_hip_yaw: 0.2644, l_hip_roll: -0.008,
    l_hip_pitch: 0.5762, l_knee: 0.6894, l_ankle_pitch: 0.2111, l_ankle_roll: 0.0305, r_hip_yaw: 0.2725, r_hip_roll: 0.0751, r_hip_pitch: 0.3846, r_knee: 0.635, r_ankle_pitch: 0.3486, r_ankle_roll: -0.053}
- beat: 5.5
  pose: {head_pan: -0.08, head_tilt: -0.1941, l_shoulder_pitch: 0.8156, l_shoulder_roll: 0.2158, l_elbow: 1.7494, r_shoulder_pitch: 1.5588, r_shoulder_roll: 0.2, r_elbow: 0.8182, l_hip_yaw: 0.2615, l_hip_roll: -0.0308,
    l_hip_pitch: 0.5593, l_knee: 0.6731, l_ankle_pitch: 0.2063, l_ankle_roll: 0.0377, r_hip_yaw: 0.2692, r_hip_roll: 0.0528, r_hip_pitch: 0.3849, r_knee: 0.6534, r_ankle_pitch: 0.361, r_ankle_roll: -0.0462}
- beat: 5.625
  pose: {head_pan: -0.0794, head_tilt: -0.1902, l_shoulder_pitch: 0.8408, l_shoulder_roll: 0.2432, l_elbow: 1.7712, r_shoulder_pitch: 1.5929, r_shoulder_roll: 0.2, r_elbow: 0.8153, l_hip_yaw: 0.2235, l_hip_roll: -0.0467,
    l_hip_pitch: 0.5439, l_knee: 0.6604, l_ankle_pitch: 0.1991, l_ankle_roll: 0.043, r_hip_yaw: 0.2307, r_hip_roll: 0.0403, r_hip_pitch: 0.3728, r_knee: 0.6724, r_ankle_pitch: 0.3822, r_ankle_roll: -0.0444}
- beat: 5.75
  pose: {head_pan: -0.0793, head_tilt: -0.1888, l_shoulder_pitch: 0.8416, l_shoulder_roll: 0.2528, l_elbow: 1.7725, r_shoulder_pitch: 1.5912, r_shoulder_roll: 0.2, r_elbow: 0.8166, l_hip_yaw: 0.1879, l_hip_roll: -0.0481,
    l_hip_pitch: 0.5342, l_knee: 0.6599, l_ankle_pitch: 0.1981, l_ankle_roll: 0.0433, r_hip_yaw: 0.1944, r_hip_roll: 0.0418, r_hip_pitch: 0.3547, r_knee: 0.6802, r_ankle_pitch: 0.3979, r_ankle_roll: -0.0468}
- beat: 5.875
  pose: {head_pan: -0.0795, head_tilt: -0.1905, l_shoulder_pitch: 0.8388, l_shoulder_roll: 0.2567, l_elbow: 1.7715, r_shoulder_pitch: 1.586, r_shoulder_roll: 0.2, r_elbow: 0.8168, l_hip_yaw: 0.1697, l_hip_roll: -0.0436,
    l_hip_pitch: 0.5305, l_knee: 0.664, l_ankle_pitch: 0.2, l_ankle_roll: 0.0417, r_hip_yaw: 0.1757, r_hip_roll: 0.0476, r_hip_pitch: 0.3424, r_knee: 0.6803, r_ankle_pitch: 0.4044, r_ankle_roll: -0.0497}
- beat: 6
  pose: {head_pan: -0.0794, head_tilt: -0.1919, l_shoulder_pitch: 0.8375, l_shoulder_roll: 0.2585, l_elbow: 1.7711, r_shoulder_pitch: 1.5835, r_shoulder_roll: 0.2, r_elbow: 0.8161, l_hip_yaw: 0.1614, l_hip_roll: -0.0398,
    l_hip_pitch: 0.5297, l_knee: 0.6673, l_ankle_pitch: 0.2014, l_ankle_roll: 0.0403, r_hip_yaw: 0.1672, r_hip_roll: 0.052, r_hip_pitch: 0.3362, r_knee: 0.6789, r_ankle_pitch: 0.4066, r_ankle_roll: -0.0516}
- beat: 6.125
  pose: {head_pan: -0.0791, head_tilt: -0.1931, l_shoulder_pitch: 0.8364, l_shoulder_roll: 0.26, l_elbow: 1.771, r_shoulder_pitch: 1.5815, r_shoulder_roll: 0.2, r_elbow: 0.8153, l_hip_yaw: 0.1542, l_hip_roll: -0.0364,
    l_hip_pitch: 0.5292, l_knee: 0.6701, l_ankle_pitch: 0.2026, l_ankle_roll: 0.0391, r_hip_yaw: 0.1599, r_hip_roll: 0.0558, r_hip_pitch: 0.331, r_knee: 0.6775, r_ankle_pitch: 0.4083, r_ankle_roll: -0.0533}
- beat: 6.25
  pose: {head_pan: -0.0779, head_tilt: -0.1943, l_shoulder_pitch: 0.8342, l_shoulder_roll: 0.2615, l_elbow: 1.772, r_shoulder_pitch: 1.5793, r_shoulder_roll: 0.2, r_elbow: 0.8144, l_hip_yaw: 0.1453, l_hip_roll: -0.0329,
    l_hip_pitch: 0.5285, l_knee: 0.6731, l_ankle_pitch: 0.2038, l_ankle_roll: 0.0378, r_hip_yaw: 0.1508, r_hip_roll: 0.0599, r_hip_pitch: 0.3248, r_knee: 0.6763, r_ankle_pitch: 0.4107, r_ankle_roll: -0.0551}
- beat: 6.375
  pose: {head_pan: -0.0759, head_tilt: -0.1939, l_shoulder_pitch: 0.8291, l_shoulder_roll: 0.262, l_elbow: 1.7753, r_shoulder_pitch: 1.5768, r_shoulder_roll: 0.2, r_elbow: 0.8159, l_hip_yaw: 0.1388, l_hip_roll: -0.0352,
    l_hip_pitch: 0.5254, l_knee: 0.6721, l_ankle_pitch: 0.2036, l_ankle_roll: 0.0385, r_hip_yaw: 0.1441, r_hip_roll: 0.058, r_hip_pitch: 0.3212, r_knee: 0.6789, r_ankle_pitch: 0.4145, r_ankle_roll: -0.0548}
- beat: 6.5
  pose: {head_pan: -0.0764, head_tilt: -0.1918, l_shoulder_pitch: 0.8267, l_shoulder_roll: 0.2589, l_elbow: 1.7752, r_shoulder_pitch: 1.5796, r_shoulder_roll: 0.2, r_elbow: 0.8154, l_hip_yaw: 0.1397, l_hip_roll: -0.0462,
    l_hip_pitch: 0.5174, l_knee: 0.6658, l_ankle_pitch: 0.2023, l_ankle_roll: 0.0424, r_hip_yaw: 0.1447, r_hip_roll: 0.047, r_hip_pitch: 0.3213, r_knee: 0.6876, r_ankle_pitch: 0.4203, r_ankle_roll: -0.0509}
- beat: 6.625
  pose: {head_pan: -0.0793, head_tilt: -0.1885, l_shoulder_pitch: 0.8345, l_shoulder_roll: 0.2528, l_elbow: 1.7722, r_shoulder_pitch: 1.5921, r_shoulder_roll: 0.2, r_elbow: 0.8141, l_hip_yaw: 0.1439, l_hip_roll: -0.0582,
    l_hip_pitch: 0.5085, l_knee: 0.6593, l_ankle_pitch: 0.2017, l_ankle_roll: 0.0467, r_hip_yaw: 0.1486, r_hip_roll: 0.0347, r_hip_pitch: 0.3219, r_knee: 0.6969, r_ankle_pitch: 0.4258, r_ankle_roll: -0.0464}
- beat: 6.75
  pose: {head_pan: -0.0811, head_tilt: -0.1858, l_shoulder_pitch: 0.8441, l_shoulder_roll: 0.2514, l_elbow: 1.7713, r_shoulder_pitch: 1.603, r_shoulder_roll: 0.2, r_elbow: 0.8164, l_hip_yaw: 0.1471, l_hip_roll: -0.0653,
    l_hip_pitch: 0.504, l_knee: 0.6552, l_ankle_pitch: 0.201, l_ankle_roll: 0.0492, r_hip_yaw: 0.1517, r_hip_roll: 0.0275, r_hip_pitch: 0.3233, r_knee: 0.7023, r_ankle_pitch: 0.4287, r_ankle_roll: -0.0437}
- beat: 6.875
  pose: {head_pan: -0.0818, head_tilt: -0.1854, l_shoulder_pitch: 0.8488, l_shoulder_roll: 0.2536, l_elbow: 1.7699, r_shoulder_pitch: 1.6067, r_shoulder_roll: 0.2, r_elbow: 0.8164, l_hip_yaw: 0.149, l_hip_roll: -0.0666,
    l_hip_pitch: 0.5017, l_knee: 0.6551, l_ankle_pitch: 0.2019, l_ankle_roll: 0.0496, r_hip_yaw: 0.1535, r_hip_roll: 0.0261, r_hip_pitch: 0.3224, r_knee: 0.7035, r_ankle_pitch: 0.4295, r_ankle_roll: -0.0432}
- beat: 7
  pose: {head_pan: -0.0822, head_tilt: -0.1858, l_shoulder_pitch: 0.8503, l_shoulder_roll: 0.2557, l_elbow: 1.7686, r_shoulder_pitch: 1.6066, r_shoulder_roll: 0.2, r_elbow: 0.8161, l_hip_yaw: 0.1505, l_hip_roll: -0.0653,
    l_hip_pitch: 0.5001, l_knee: 0.6569, l_ankle_pitch: 0.2037, l_ankle_roll: 0.0491, r_hip_yaw: 0.1548, r_hip_roll: 0.0273, r_hip_pitch: 0.32, r_knee: 0.7028, r_ankle_pitch: 0.4297, r_ankle_roll: -0.0436}
- beat: 7.125
  pose: {head_pan: -0.0826, head_tilt: -0.1863, l_shoulder_pitch: 0.8509, l_shoulder_roll: 0.2579, l_elbow: 1.7671, r_shoulder_pitch: 1.6053, r_shoulder_roll: 0.2, r_elbow: 0.8157, l_hip_yaw: 0.1521, l_hip_roll: -0.063,
    l_hip_pitch: 0.4984, l_knee: 0.6596, l_ankle_pitch: 0.2063, l_ankle_roll: 0.0483, r_hip_yaw: 0.1562, r_hip_roll: 0.0296, r_hip_pitch: 0.3167, r_knee: 0.7015, r_ankle_pitch: 0.4298, r_ankle_roll: -0.0443}
- beat: 7.25
  pose: {head_pan: -0.083, head_tilt: -0.1872, l_shoulder_pitch: 0.8486, l_shoulder_roll: 0.261, l_elbow: 1.7649, r_shoulder_pitch: 1.6, r_shoulder_roll: 0.2, r_elbow: 0.8159, l_hip_yaw: 0.1554, l_hip_roll: -0.056,
    l_hip_pitch: 0.4949, l_knee: 0.6671, l_ankle_pitch: 0.2127, l_ankle_roll: 0.0459, r_hip_yaw: 0.1592, r_hip_roll: 0.0364, r_hip_pitch: 0.3083, r_knee: 0.6972, r_ankle_pitch: 0.4294, r_ankle_roll: -0.0466}
- beat: 7.375
  pose: {head_pan: -0.0834, head_tilt: -0.1878, l_shoulder_pitch: 0.8411, l_shoulder_roll: 0.2626, l_elbow: 1.7629, r_shoulder_pitch: 1.5912, r_shoulder_roll: 0.2, r_elbow: 0.816, l_hip_yaw: 0.161, l_hip_roll: -0.0427,
    l_hip_pitch: 0.4902, l_knee: 0.6806, l_ankle_pitch: 0.2237, l_ankle_roll: 0.0413, r_hip_yaw: 0.1641, r_hip_roll: 0.0495, r_hip_pitch: 0.2943, r_knee: 0.6888, r_ankle_pitch: 0.4279, r_ankle_roll: -0.051}
- beat: 7.5
  pose: {head_pan: -0.0839, head_tilt: -0.188, l_shoulder_pitch: 0.8373, l_shoulder_roll: 0.2578, l_elbow: 1.7573, r_shoulder_pitch: 1.5863, r_shoulder_roll: 0.2, r_elbow: 0.8152, l_hip_yaw: 0.1652, l_hip_roll: -0.0308,
    l_hip_pitch: 0.4904, l_knee: 0.691, l_ankle_pitch: 0.2309, l_ankle_roll: 0.0372, r_hip_yaw: 0.168, r_hip_roll: 0.0611, r_hip_pitch: 0.2865, r_knee: 0.6809, r_ankle_pitch: 0.4247, r_ankle_roll: -0.0548}
- beat: 7.625
  pose: {head_pan: -0.084, head_tilt: -0.1874, l_shoulder_pitch: 0.8444, l_shoulder_roll: 0.2515, l_elbow: 1.7476, r_shoulder_pitch: 1.5858, r_shoulder_roll: 0.2, r_elbow: 0.8159, l_hip_yaw: 0.1666, l_hip_roll: -0.0243,
    l_hip_pitch: 0.5004, l_knee: 0.6929, l_ankle_pitch: 0.2287, l_ankle_roll: 0.035, r_hip_yaw: 0.1699, r_hip_roll: 0.0675, r_hip_pitch: 0.2929, r_knee: 0.6747, r_ankle_pitch: 0.418, r_ankle_roll: -0.0568}
- beat: 7.75
  pose: {head_pan: -0.0834, head_tilt: -0.1852, l_shoulder_pitch: 0.854, l_shoulder_roll: 0.2447, l_elbow: 1.7417, r_shoulder_pitch: 1.5932, r_shoulder_roll: 0.2, r_elbow: 0.8106, l_hip_yaw: 0.1669, l_hip_roll: -0.0194,
    l_hip_pitch: 0.5149, l_knee: 0.6916, l_ankle_pitch: 0.2228, l_ankle_roll: 0.0334, r_hip_yaw: 0.1711, r_hip_roll: 0.0722, r_hip_pitch: 0.3052, r_knee: 0.6687, r_ankle_pitch: 0.4096, r_ankle_roll: -0.0583}
- beat: 7.875
  pose: {head_pan: -0.0835, head_tilt: -0.1827, l_shoulder_pitch: 0.8602, l_shoulder_roll: 0.2349, l_elbow: 1.7391, r_shoulder_pitch: 1.6016, r_shoulder_roll: 0.2, r_elbow: 0.8053, l_hip_yaw: 0.1661, l_hip_roll: -0.0153,
    l_hip_pitch: 0.5261, l_knee: 0.691, l_ankle_pitch: 0.2184, l_ankle_roll: 0.0321, r_hip_yaw: 0.1711, r_hip_roll: 0.0763, r_hip_pitch: 0.3141, r_knee: 0.6638, r_ankle_pitch: 0.4033, r_ankle_roll: -0.0596}
- beat: 8
  pose: {head_pan: -0.0839, head_tilt: -0.1806, l_shoulder_pitch: 0.8629, l_shoulder_roll: 0.2261, l_elbow: 1.7378, r_shoulder_pitch: 1.6063, r_shoulder_roll: 0.2, r_elbow: 0.802, l_hip_yaw: 0.165, l_hip_roll: -0.0123,
    l_hip_pitch: 0.5333, l_knee: 0.6909, l_ankle_pitch: 0.2156, l_ankle_roll: 0.0312, r_hip_yaw: 0.1704, r_hip_roll: 0.0792, r_hip_pitch: 0.3193, r_knee: 0.6606, r_ankle_pitch: 0.3995, r_ankle_roll: -0.0605}
- beat: 8.125
  pose: {head_pan: -0.0846, head_tilt: -0.178, l_shoulder_pitch: 0.8642, l_shoulder_roll: 0.2148, l_elbow: 1.7367, r_shoulder_pitch: 1.61, r_shoulder_roll: 0.2, r_elbow: 0.7989, l_hip_yaw: 0.1633, l_hip_roll: -0.0092,
    l_hip_pitch: 0.5409, l_knee: 0.6908, l_ankle_pitch: 0.2127, l_ankle_roll: 0.0302, r_hip_yaw: 0.1691, r_hip_roll: 0.0824, r_hip_pitch: 0.3246, r_knee: 0.6571, r_ankle_pitch: 0.3956, r_ankle_roll: -0.0615}
- beat: 8.25
  pose: {head_pan: -0.0862, head_tilt: -0.1722, l_shoulder_pitch: 0.8591, l_shoulder_roll: 0.1903, l_elbow: 1.7345, r_shoulder_pitch: 1.6084, r_shoulder_roll: 0.2, r_elbow: 0.7944, l_hip_yaw: 0.1583, l_hip_roll: -0.0032,
    l_hip_pitch: 0.5546, l_knee: 0.6908, l_ankle_pitch: 0.2074, l_ankle_roll: 0.0284, r_hip_yaw: 0.1649, r_hip_roll: 0.0884, r_hip_pitch: 0.3334, r_knee: 0.651, r_ankle_pitch: 0.3891, r_ankle_roll: -0.0634}
- beat: 8.375
  pose: {head_pan: -0.0899, head_tilt: -0.1621, l_shoulder_pitch: 0.8269, l_shoulder_roll: 0.1467, l_elbow: 1.7264, r_shoulder_pitch: 1.5776, r_shoulder_roll: 0.2, r_elbow: 0.7892, l_hip_yaw: 0.1423, l_hip_roll: 0.0101,
    l_hip_pitch: 0.5785, l_knee: 0.6926, l_ankle_pitch: 0.1984, l_ankle_roll: 0.0243, r_hip_yaw: 0.1501, r_hip_roll: 0.1021, r_hip_pitch: 0.3447, r_knee: 0.6397, r_ankle_pitch: 0.3798, r_ankle_roll: -0.0681}
- beat: 8.5
  pose: {head_pan: -0.0928, head_tilt: -0.15, l_shoulder_pitch: 0.7494, l_shoulder_roll: 0.1105, l_elbow: 1.7005, r_shoulder_pitch: 1.4875, r_shoulder_roll: 0.2, r_elbow: 0.7766, l_hip_yaw: 0.1021, l_hip_roll: 0.041,
    l_hip_pitch: 0.6141, l_knee: 0.7031, l_ankle_pitch: 0.1883, l_ankle_roll: 0.0136, r_hip_yaw: 0.1115, r_hip_roll: 0.1338, r_hip_pitch: 0.3499, r_knee: 0.62, r_ankle_pitch: 0.3703, r_ankle_roll: -0.0797}
- beat: 8.625
  pose: {head_pan: -0.092, head_tilt: -0.1361, l_shoulder_pitch: 0.6505, l_shoulder_roll: 0.1108, l_elbow: 1.6662, r_shoulder_pitch: 1.3635, r_shoulder_roll: 0.2, r_elbow: 0.7506, l_hip_yaw: 0.0443, l_hip_roll: 0.0877,
    l_hip_pitch: 0.66, l_knee: 0.7189, l_ankle_pitch: 0.1764, l_ankle_roll: -0.0037, r_hip_yaw: 0.0554, r_hip_roll: 0.1802, r_hip_pitch: 0.3525, r_knee: 0.5949, r_ankle_pitch: 0.3613, r_ankle_roll: -0.0969}
- beat: 8.75
  pose: {head_pan: -0.0912, head_tilt: -0.1251, l_shoulder_pitch: 0.5733, l_shoulder_roll: 0.1247, l_elbow: 1.6403, r_shoulder_pitch: 1.2677, r_shoulder_roll: 0.2, r_elbow: 0.7235, l_hip_yaw: -0.0036, l_hip_roll: 0.1291,
    l_hip_pitch: 0.7015, l_knee: 0.7291, l_ankle_pitch: 0.1636, l_ankle_roll: -0.0195, r_hip_yaw: 0.0092, r_hip_roll: 0.22, r_hip_pitch: 0.3596, r_knee: 0.5747, r_ankle_pitch: 0.3535, r_ankle_roll: -0.1113}
- beat: 8.875
  pose: {head_pan: -0.0911, head_tilt: -0.1186, l_shoulder_pitch: 0.5292, l_shoulder_roll: 0.1322, l_elbow: 1.626, r_shoulder_pitch: 1.2153, r_shoulder_roll: 0.2, r_elbow: 0.7093, l_hip_yaw: -0.031, l_hip_roll: 0.1515,
    l_hip_pitch: 0.7253, l_knee: 0.7313, l_ankle_pitch: 0.1543, l_ankle_roll: -0.0282, r_hip_yaw: -0.0173, r_hip_roll: 0.241, r_hip_pitch: 0.3661, r_knee: 0.5649, r_ankle_pitch: 0.3497, r_ankle_roll: -0.1187}
- beat: 9
  pose: {head_pan: -0.0913, head_tilt: -0.1152, l_shoulder_pitch: 0.5047, l_shoulder_roll: 0.135, l_elbow: 1.618, r_shoulder_pitch: 1.1865, r_shoulder_roll: 0.2, r_elbow: 0.7031, l_hip_yaw: -0.0461, l_hip_roll: 0.1628,
    l_hip_pitch: 0.7377, l_knee: 0.7312, l_ankle_pitch: 0.1486, l_ankle_roll: -0.0325, r_hip_yaw: -0.0318, r_hip_roll: 0.2515, r_hip_pitch: 0.3702, r_knee: 0.5603, r_ankle_pitch: 0.3481, r_ankle_roll: -0.1223}
- beat: 9.125
  pose: {head_pan: -0.0917, head_tilt: -0.1124, l_shoulder_pitch: 0.4827, l_shoulder_roll: 0.135, l_elbow: 1.6098, r_shoulder_pitch: 1.16, r_shoulder_roll: 0.2, r_elbow: 0.6995, l_hip_yaw: -0.0595, l_hip_roll: 0.1711,
    l_hip_pitch: 0.7472, l_knee: 0.7296, l_ankle_pitch: 0.1431, l_ankle_roll: -0.0358, r_hip_yaw: -0.0448, r_hip_roll: 0.259, r_hip_pitch: 0.3738, r_knee: 0.5575, r_ankle_pitch: 0.3475, r_ankle_roll: -0.1249}
- beat: 9.25
  pose: {head_pan: -0.0926, head_tilt: -0.1086, l_shoulder_pitch: 0.4497, l_shoulder_roll: 0.1319, l_elbow: 1.5945, r_shoulder_pitch: 1.1182, r_shoulder_roll: 0.2, r_elbow: 0.695, l_hip_yaw: -0.0802, l_hip_roll: 0.1818,
    l_hip_pitch: 0.7597, l_knee: 0.7257, l_ankle_pitch: 0.1346, l_ankle_roll: -0.04, r_hip_yaw: -0.0649, r_hip_roll: 0.2686, r_hip_pitch: 0.3788, r_knee: 0.5546, r_ankle_pitch: 0.3478, r_ankle_roll: -0.128}
- beat: 9.375
  pose: {head_pan: -0.0947, head_tilt: -0.1033, l_shoulder_pitch: 0.4105, l_shoulder_roll: 0.1218, l_elbow: 1.5662, r_shoulder_pitch: 1.0638, r_shoulder_roll: 0.2, r_elbow: 0.6873, l_hip_yaw: -0.1059, l_hip_roll: 0.1888,
    l_hip_pitch: 0.7687, l_knee: 0.7175, l_ankle_pitch: 0.1243, l_ankle_roll: -0.0429, r_hip_yaw: -0.0901, r_hip_roll: 0.2743, r_hip_pitch: 0.3826, r_knee: 0.5548, r_ankle_pitch: 0.3513, r_ankle_roll: -0.1298}
- beat: 9.5
  pose: {head_pan: -0.0978, head_tilt: -0.095, l_shoulder_pitch: 0.3801, l_shoulder_roll: 0.1106, l_elbow: 1.536, r_shoulder_pitch: 1.0201, r_shoulder_roll: 0.2, r_elbow: 0.675, l_hip_yaw: -0.1224, l_hip_roll: 0.1847,
    l_hip_pitch: 0.7697, l_knee: 0.7053, l_ankle_pitch: 0.1152, l_ankle_roll: -0.0416, r_hip_yaw: -0.1063, r_hip_roll: 0.2699, r_hip_pitch: 0.3869, r_knee: 0.5597, r_ankle_pitch: 0.3561, r_ankle_roll: -0.1282}
- beat: 9.625
  pose: {head_pan: -0.0994, head_tilt: -0.0881, l_shoulder_pitch: 0.3718, l_shoulder_roll: 0.1015, l_elbow: 1.5225, r_shoulder_pitch: 1.0091, r_shoulder_roll: 0.2, r_elbow: 0.6696, l_hip_yaw: -0.1219, l_hip_roll: 0.1672,
    l_hip_pitch: 0.7643, l_knee: 0.6882, l_ankle_pitch: 0.1066, l_ankle_roll: -0.0351, r_hip_yaw: -0.1054, r_hip_roll: 0.2535, r_hip_pitch: 0.3965, r_knee: 0.5695, r_ankle_pitch: 0.3592, r_ankle_roll: -0.1228}
- beat: 9.75
  pose: {head_pan: -0.0997, head_tilt: -0.0882, l_shoulder_pitch: 0.3781, l_shoulder_roll: 0.0946, l_elbow: 1.5201, r_shoulder_pitch: 1.0171, r_shoulder_roll: 0.2, r_elbow: 0.6686, l_hip_yaw: -0.1155, l_hip_roll: 0.1474,
    l_hip_pitch: 0.755, l_knee: 0.6742, l_ankle_pitch: 0.1015, l_ankle_roll: -0.0277, r_hip_yaw: -0.0989, r_hip_roll: 0.235, r_hip_pitch: 0.4031, r_knee: 0.58, r_ankle_pitch: 0.3624, r_ankle_roll: -0.1168}
- beat: 9.875
  pose: {head_pan: -0.1002, head_tilt: -0.0913, l_shoulder_pitch: 0.3871, l_shoulder_roll: 0.0914, l_elbow: 1.5203, r_shoulder_pitch: 1.0281, r_shoulder_roll: 0.2, r_elbow: 0.6684, l_hip_yaw: -0.1113, l_hip_roll: 0.1361,
    l_hip_pitch: 0.748, l_knee: 0.6682, l_ankle_pitch: 0.1004, l_ankle_roll: -0.0236, r_hip_yaw: -0.0947, r_hip_roll: 0.2246, r_hip_pitch: 0.4044, r_knee: 0.586, r_ankle_pitch: 0.3648, r_ankle_roll: -0.1135}
- beat: 10
  pose: {head_pan: -0.1008, head_tilt: -0.0937, l_shoulder_pitch: 0.3942, l_shoulder_roll: 0.0899, l_elbow: 1.5204, r_shoulder_pitch: 1.0364, r_shoulder_roll: 0.2, r_elbow: 0.6687, l_hip_yaw: -0.1094, l_hip_roll: 0.1313,
    l_hip_pitch: 0.7444, l_knee: 0.6662, l_ankle_pitch: 0.1004, l_ankle_roll: -0.0218, r_hip_yaw: -0.093, r_hip_roll: 0.2201, r_hip_pitch: 0.4041, r_knee: 0.5887, r_ankle_pitch: 0.3661, r_ankle_roll: -0.112}
- beat: 10.125
  pose: {head_pan: -0.1018, head_tilt: -0.096, l_shoulder_pitch: 0.4027, l_shoulder_roll: 0.0887, l_elbow: 1.5202, r_shoulder_pitch: 1.0458, r_shoulder_roll: 0.2, r_elbow: 0.6692, l_hip_yaw: -0.1086, l_hip_roll: 0.1285,
    l_hip_pitch: 0.7417, l_knee: 0.6655, l_ankle_pitch: 0.1008, l_ankle_roll: -0.0208, r_hip_yaw: -0.0924, r_hip_roll: 0.2175, r_hip_pitch: 0.4031, r_knee: 0.5904, r_ankle_pitch: 0.3671, r_ankle_roll: -0.1112}
- beat: 10.25
  pose: {head_pan: -0.104, head_tilt: -0.0996, l_shoulder_pitch: 0.4194, l_shoulder_roll: 0.0869, l_elbow: 1.5194, r_shoulder_pitch: 1.063, r_shoulder_roll: 0.2, r_elbow: 0.6704, l_hip_yaw: -0.1096, l_hip_roll: 0.128,
    l_hip_pitch: 0.7392, l_knee: 0.6665, l_ankle_pitch: 0.1017, l_ankle_roll: -0.0207, r_hip_yaw: -0.0935, r_hip_roll: 0.217, r_hip_pitch: 0.4002, r_knee: 0.5912, r_ankle_pitch: 0.3681, r_ankle_roll: -0.1111}
- beat: 10.375
  pose: {head_pan: -0.1092, head_tilt: -0.1046, l_shoulder_pitch: 0.4475, l_shoulder_roll: 0.0834, l_elbow: 1.519, r_shoulder_pitch: 1.0889, r_shoulder_roll: 0.2, r_elbow: 0.6729, l_hip_yaw: -0.1173, l_hip_roll: 0.1343,
    l_hip_pitch: 0.7393, l_knee: 0.6711, l_ankle_pitch: 0.103, l_ankle_roll: -0.0233, r_hip_yaw: -0.1016, r_hip_roll: 0.2228, r_hip_pitch: 0.3941, r_knee: 0.5895, r_ankle_pitch: 0.3694, r_ankle_roll: -0.1131}
- beat: 10.5
  pose: {head_pan: -0.116, head_tilt: -0.1158, l_shoulder_pitch: 0.4715, l_shoulder_roll: 0.0749, l_elbow: 1.5266, r_shoulder_pitch: 1.1151, r_shoulder_roll: 0.2, r_elbow: 0.6808, l_hip_yaw: -0.1332, l_hip_roll: 0.1336,
    l_hip_pitch: 0.7314, l_knee: 0.6728, l_ankle_pitch: 0.1045, l_ankle_roll: -0.0236, r_hip_yaw: -0.1184, r_hip_roll: 0.2217, r_hip_pitch: 0.3819, r_knee: 0.5935, r_ankle_pitch: 0.3773, r_ankle_roll: -0.1129}
- beat: 10.625
  pose: {head_pan: -0.1175, head_tilt: -0.1383, l_shoulder_pitch: 0.4984, l_shoulder_roll: 0.0789, l_elbow: 1.5438, r_shoulder_pitch: 1.1561, r_shoulder_roll: 0.2, r_elbow: 0.687, l_hip_yaw: -0.1504, l_hip_roll: 0.1046,
    l_hip_pitch: 0.6962, l_knee: 0.6685, l_ankle_pitch: 0.1115, l_ankle_roll: -0.0142, r_hip_yaw: -0.1377, r_hip_roll: 0.1935, r_hip_pitch: 0.3549, r_knee: 0.6143, r_ankle_pitch: 0.4005, r_ankle_roll: -0.104}
- beat: 10.75
  pose: {head_pan: -0.113, head_tilt: -0.1594, l_shoulder_pitch: 0.5488, l_shoulder_roll: 0.1037, l_elbow: 1.5696, r_shoulder_pitch: 1.2225, r_shoulder_roll: 0.2, r_elbow: 0.6927, l_hip_yaw: -0.1562, l_hip_roll: 0.0641,
    l_hip_pitch: 0.6503, l_knee: 0.6648, l_ankle_pitch: 0.1237, l_ankle_roll: -0.0007, r_hip_yaw: -0.1462, r_hip_roll: 0.1546, r_hip_pitch: 0.3232, r_knee: 0.6397, r_ankle_pitch: 0.4269, r_ankle_roll: -0.0919}
- beat: 10.875
  pose: {head_pan: -0.1089, head_tilt: -0.171, l_shoulder_pitch: 0.592, l_shoulder_roll: 0.1246, l_elbow: 1.5909, r_shoulder_pitch: 1.2767, r_shoulder_roll: 0.2, r_elbow: 0.6992, l_hip_yaw: -0.1534, l_hip_roll: 0.0356,
    l_hip_pitch: 0.618, l_knee: 0.6638, l_ankle_pitch: 0.134, l_ankle_roll: 0.0089, r_hip_yaw: -0.1452, r_hip_roll: 0.1274, r_hip_pitch: 0.3016, r_knee: 0.6566, r_ankle_pitch: 0.444, r_ankle_roll: -0.0833}
- beat: 11
  pose: {head_pan: -0.1066, head_tilt: -0.1763, l_shoulder_pitch: 0.6189, l_shoulder_roll: 0.1366, l_elbow: 1.6043, r_shoulder_pitch: 1.3104, r_shoulder_roll: 0.2, r_elbow: 0.7035, l_hip_yaw: -0.1484, l_hip_roll: 0.0192,
    l_hip_pitch: 0.5987, l_knee: 0.6641, l_ankle_pitch: 0.1412, l_ankle_roll: 0.0146, r_hip_yaw: -0.1413, r_hip_roll: 0.1117, r_hip_pitch: 0.2887, r_knee: 0.6659, r_ankle_pitch: 0.4535, r_ankle_roll: -0.0782}
- beat: 11.125
  pose: {head_pan: -0.1045, head_tilt: -0.1809, l_shoulder_pitch: 0.6447, l_shoulder_roll: 0.1477, l_elbow: 1.6174, r_shoulder_pitch: 1.3431, r_shoulder_roll: 0.2, r_elbow: 0.7075, l_hip_yaw: -0.1417, l_hip_roll: 0.0036,
    l_hip_pitch: 0.5795, l_knee: 0.6649, l_ankle_pitch: 0.1488, l_ankle_roll: 0.02, r_hip_yaw: -0.1358, r_hip_roll: 0.0968, r_hip_pitch: 0.276, r_knee: 0.6746, r_ankle_pitch: 0.4624, r_ankle_roll: -0.0734}
- beat: 11.25
  pose: {head_pan: -0.1021, head_tilt: -0.1864, l_shoulder_pitch: 0.6808, l_shoulder_roll: 0.162, l_elbow: 1.6374, r_shoulder_pitch: 1.3913, r_shoulder_roll: 0.2, r_elbow: 0.7132, l_hip_yaw: -0.1254, l_hip_roll: -0.0193,
    l_hip_pitch: 0.5486, l_knee: 0.6684, l_ankle_pitch: 0.1633, l_ankle_roll: 0.0283, r_hip_yaw: -0.1213, r_hip_roll: 0.0751, r_hip_pitch: 0.2551, r_knee: 0.6867, r_ankle_pitch: 0.4753, r_ankle_roll: -0.0661}
- beat: 11.375
  pose: {head_pan: -0.1019, head_tilt: -0.1903, l_shoulder_pitch: 0.7132, l_shoulder_roll: 0.172, l_elbow: 1.6591, r_shoulder_pitch: 1.4396, r_shoulder_roll: 0.2, r_elbow: 0.7206, l_hip_yaw: -0.0912, l_hip_roll: -0.0432,
    l_hip_pitch: 0.5065, l_knee: 0.6784, l_ankle_pitch: 0.1878, l_ankle_roll: 0.0377, r_hip_yaw: -0.0897, r_hip_roll: 0.0527, r_hip_pitch: 0.2255, r_knee: 0.6983, r_ankle_pitch: 0.4888, r_ankle_roll: -0.0582}
- beat: 11.5
  pose: {head_pan: -0.1068, head_tilt: -0.1885, l_shoulder_pitch: 0.7233, l_shoulder_roll: 0.1695, l_elbow: 1.6612, r_shoulder_pitch: 1.4546, r_shoulder_roll: 0.2, r_elbow: 0.7286, l_hip_yaw: -0.0452, l_hip_roll: -0.0466,
    l_hip_pitch: 0.4783, l_knee: 0.6945, l_ankle_pitch: 0.213, l_ankle_roll: 0.0404, r_hip_yaw: -0.0455, r_hip_roll: 0.0505, r_hip_pitch: 0.2048, r_knee: 0.6976, r_ankle_pitch: 0.4896, r_ankle_roll: -0.0567}
- beat: 11.625
  pose: {head_pan: -0.1115, head_tilt: -0.1814, l_shoulder_pitch: 0.7399, l_shoulder_roll: 0.1672, l_elbow: 1.6486, r_shoulder_pitch: 1.4653, r_shoulder_roll: 0.2, r_elbow: 0.736, l_hip_yaw: -0.0079, l_hip_roll: -0.0279,
    l_hip_pitch: 0.4897, l_knee: 0.7032, l_ankle_pitch: 0.2188, l_ankle_roll: 0.0349, r_hip_yaw: -0.0073, r_hip_roll: 0.0694, r_hip_pitch: 0.2185, r_knee: 0.6839, r_ankle_pitch: 0.4707, r_ankle_roll: -0.0624}
- beat: 11.75
  pose: {head_pan: -0.1104, head_tilt: -0.172, l_shoulder_pitch: 0.7641, l_shoulder_roll: 0.168, l_elbow: 1.644, r_shoulder_pitch: 1.484, r_shoulder_roll: 0.2, r_elbow: 0.7431, l_hip_yaw: 0.0165, l_hip_roll: -0.014,
    l_hip_pitch: 0.517, l_knee: 0.6982, l_ankle_pitch: 0.2088, l_ankle_roll: 0.0306, r_hip_yaw: 0.0192, r_hip_roll: 0.0829, r_hip_pitch: 0.2521, r_knee: 0.6729, r_ankle_pitch: 0.4485, r_ankle_roll: -0.0664}
- beat: 11.875
  pose: {head_pan: -0.1078, head_tilt: -0.1665, l_shoulder_pitch: 0.7762, l_shoulder_roll: 0.1682, l_elbow: 1.644, r_shoulder_pitch: 1.4924, r_shoulder_roll: 0.2, r_elbow: 0.7468, l_hip_yaw: 0.0314, l_hip_roll: -0.0099,
    l_hip_pitch: 0.5335, l_knee: 0.6917, l_ankle_pitch: 0.2005, l_ankle_roll: 0.0295, r_hip_yaw: 0.0355, r_hip_roll: 0.0867, r_hip_pitch: 0.2754, r_knee: 0.6687, r_ankle_pitch: 0.4357, r_ankle_roll: -0.0672}
- beat: 12
  pose: {head_pan: -0.1062, head_tilt: -0.1643, l_shoulder_pitch: 0.7797, l_shoulder_roll: 0.1679, l_elbow: 1.6442, r_shoulder_pitch: 1.4939, r_shoulder_roll: 0.2, r_elbow: 0.7482, l_hip_yaw: 0.0404, l_hip_roll: -0.009,
    l_hip_pitch: 0.541, l_knee: 0.6879, l_ankle_pitch: 0.1965, l_ankle_roll: 0.0294, r_hip_yaw: 0.0452, r_hip_roll: 0.0873, r_hip_pitch: 0.2873, r_knee: 0.667, r_ankle_pitch: 0.4295, r_ankle_roll: -0.0671}
- beat: 12.125
  pose: {head_pan: -0.1045, head_tilt: -0.1628, l_shoulder_pitch: 0.7808, l_shoulder_roll: 0.1674, l_elbow: 1.6443, r_shoulder_pitch: 1.4932, r_shoulder_roll: 0.2, r_elbow: 0.7492, l_hip_yaw: 0.0495, l_hip_roll: -0.0088,
    l_hip_pitch: 0.5468, l_knee: 0.6846, l_ankle_pitch: 0.1933, l_ankle_roll: 0.0295, r_hip_yaw: 0.0549, r_hip_roll: 0.0873, r_hip_pitch: 0.2976, r_knee: 0.6659, r_ankle_pitch: 0.424, r_ankle_roll: -0.0668}
- beat: 12.25
  pose: {head_pan: -0.1023, head_tilt: -0.1625, l_shoulder_pitch: 0.7748, l_shoulder_roll: 0.1656, l_elbow: 1.6428, r_shoulder_pitch: 1.4852, r_shoulder_roll: 0.2, r_elbow: 0.7486, l_hip_yaw: 0.0655, l_hip_roll: -0.0095,
    l_hip_pitch: 0.5504, l_knee: 0.6822, l_ankle_pitch: 0.1923, l_ankle_roll: 0.03, r_hip_yaw: 0.0714, r_hip_roll: 0.0862, r_hip_pitch: 0.3077, r_knee: 0.6647, r_ankle_pitch: 0.4178, r_ankle_roll: -0.0659}
- beat: 12.375
  pose: {head_pan: -0.0999, head_tilt: -0.1633, l_shoulder_pitch: 0.7607, l_shoulder_roll: 0.1619, l_elbow: 1.6388, r_shoulder_pitch: 1.47, r_shoulder_roll: 0.2, r_elbow: 0.7457, l_hip_yaw: 0.093, l_hip_roll: -0.0104,
    l_hip_pitch: 0.5456, l_knee: 0.6848, l_ankle_pitch: 0.1988, l_ankle_roll: 0.0308, r_hip_yaw: 0.0987, r_hip_roll: 0.0845, r_hip_pitch: 0.3107, r_knee: 0.6635, r_ankle_pitch: 0.4127, r_ankle_roll: -0.0643}
- beat: 12.5
  pose: {head_pan: -0.0977, head_tilt: -0.1625, l_shoulder_pitch: 0.7635, l_shoulder_roll: 0.1588, l_elbow: 1.6374, r_shoulder_pitch: 1.4709, r_shoulder_roll: 0.2, r_elbow: 0.7464, l_hip_yaw: 0.1304, l_hip_roll: -0.008,
    l_hip_pitch: 0.5298, l_knee: 0.6957, l_ankle_pitch: 0.2156, l_ankle_roll: 0.0304, r_hip_yaw: 0.1351, r_hip_roll: 0.0854, r_hip_pitch: 0.3015, r_knee: 0.6615, r_ankle_pitch: 0.4099, r_ankle_roll: -0.0631}
- beat: 12.625
  pose: {head_pan: -0.0935, head_tilt: -0.163, l_shoulder_pitch: 0.783, l_shoulder_roll: 0.1585, l_elbow: 1.6441, r_shoulder_pitch: 1.4869, r_shoulder_roll: 0.2, r_elbow: 0.7544, l_hip_yaw: 0.1649, l_hip_roll: -0.0026,
    l_hip_pitch: 0.512, l_knee: 0.7087, l_ankle_pitch: 0.2341, l_ankle_roll: 0.0288, r_hip_yaw: 0.1683, r_hip_roll: 0.089, r_hip_pitch: 0.2881, r_knee: 0.6595, r_ankle_pitch: 0.4089, r_ankle_roll: -0.0629}
- beat: 12.75
  pose: {head_pan: -0.0892, head_tilt: -0.1631, l_shoulder_pitch: 0.7959, l_shoulder_roll: 0.1565, l_elbow: 1.6531, r_shoulder_pitch: 1.4963, r_shoulder_roll: 0.2, r_elbow: 0.7648, l_hip_yaw: 0.1825, l_hip_roll: 0.001,
    l_hip_pitch: 0.5016, l_knee: 0.7162, l_ankle_pitch: 0.2447, l_ankle_roll: 0.0276, r_hip_yaw: 0.1852, r_hip_roll: 0.0916, r_hip_pitch: 0.2795, r_knee: 0.6586, r_ankle_pitch: 0.4092, r_ankle_roll: -0.063}
- beat: 12.875
  pose: {head_pan: -0.0863, head_tilt: -0.1612, l_shoulder_pitch: 0.8003, l_shoulder_roll: 0.1525, l_elbow: 1.6588, r_shoulder_pitch: 1.4977, r_shoulder_roll: 0.2, r_elbow: 0.7724, l_hip_yaw: 0.1856, l_hip_roll: 0.0019,
    l_hip_pitch: 0.5001, l_knee: 0.7176, l_ankle_pitch: 0.2465, l_ankle_roll: 0.0274, r_hip_yaw: 0.1883, r_hip_roll: 0.0922, r_hip_pitch: 0.2782, r_knee: 0.6582, r_ankle_pitch: 0.4091, r_ankle_roll: -0.063}
- beat: 13
  pose: {head_pan: -0.0845, head_tilt: -0.1595, l_shoulder_pitch: 0.801, l_shoulder_roll: 0.1493, l_elbow: 1.6618, r_shoulder_pitch: 1.4962, r_shoulder_roll: 0.2, r_elbow: 0.7763, l_hip_yaw: 0.1847, l_hip_roll: 0.002,
    l_hip_pitch: 0.5016, l_knee: 0.7172, l_ankle_pitch: 0.2457, l_ankle_roll: 0.0274, r_hip_yaw: 0.1874, r_hip_roll: 0.0924, r_hip_pitch: 0.2794, r_knee: 0.6578, r_ankle_pitch: 0.4086, r_ankle_roll: -0.0631}
- beat: 13.125
  pose: {head_pan: -0.0825, head_tilt: -0.1576, l_shoulder_pitch: 0.7989, l_shoulder_roll: 0.1452, l_elbow: 1.6639, r_shoulder_pitch: 1.4917, r_shoulder_roll: 0.2, r_elbow: 0.7787, l_hip_yaw: 0.1808, l_hip_roll: 0.0021,
    l_hip_pitch: 0.5061, l_knee: 0.7157, l_ankle_pitch: 0.2427, l_ankle_roll: 0.0274, r_hip_yaw: 0.1839, r_hip_roll: 0.0928, r_hip_pitch: 0.2828, r_knee: 0.6569, r_ankle_pitch: 0.4073, r_ankle_roll: -0.0633}
- beat: 13.25
  pose: {head_pan: -0.0793, head_tilt: -0.1548, l_shoulder_pitch: 0.7871, l_shoulder_roll: 0.1359, l_elbow: 1.664, r_shoulder_pitch: 1.4765, r_shoulder_roll: 0.2, r_elbow: 0.7783, l_hip_yaw: 0.1692, l_hip_roll: 0.003,
    l_hip_pitch: 0.5185, l_knee: 0.7117, l_ankle_pitch: 0.2345, l_ankle_roll: 0.0271, r_hip_yaw: 0.173, r_hip_roll: 0.0942, r_hip_pitch: 0.2919, r_knee: 0.6544, r_ankle_pitch: 0.4039, r_ankle_roll: -0.0642}
- beat: 13.375
  pose: {head_pan: -0.0756, head_tilt: -0.1501, l_shoulder_pitch: 0.7363, l_shoulder_roll: 0.1105, l_elbow: 1.6476, r_shoulder_pitch: 1.4235, r_shoulder_roll: 0.2, r_elbow: 0.7651, l_hip_yaw: 0.1345, l_hip_roll: 0.0064,
    l_hip_pitch: 0.5495, l_knee: 0.7006, l_ankle_pitch: 0.2129, l_ankle_roll: 0.0261, r_hip_yaw: 0.1403, r_hip_roll: 0.0991, r_hip_pitch: 0.3136, r_knee: 0.6489, r_ankle_pitch: 0.3973, r_ankle_roll: -0.0668}
- beat: 13.5
  pose: {head_pan: -0.0739, head_tilt: -0.1356, l_shoulder_pitch: 0.6361, l_shoulder_roll: 0.0767, l_elbow: 1.5885, r_shoulder_pitch: 1.3057, r_shoulder_roll: 0.2, r_elbow: 0.7336, l_hip_yaw: 0.0663, l_hip_roll: 0.0162,
    l_hip_pitch: 0.6029, l_knee: 0.6774, l_ankle_pitch: 0.1724, l_ankle_roll: 0.0224, r_hip_yaw: 0.0756, r_hip_roll: 0.1105, r_hip_pitch: 0.351, r_knee: 0.6418, r_ankle_pitch: 0.3894, r_ankle_roll: -0.0725}
- beat: 13.625
  pose: {head_pan: -0.0735, head_tilt: -0.1161, l_shoulder_pitch: 0.5353, l_shoulder_roll: 0.0808, l_elbow: 1.4991, r_shoulder_pitch: 1.1557, r_shoulder_roll: 0.2, r_elbow: 0.6915, l_hip_yaw: -0.0197, l_hip_roll: 0.0479,
    l_hip_pitch: 0.6634, l_knee: 0.658, l_ankle_pitch: 0.1309, l_ankle_roll: 0.0096, r_hip_yaw: -0.0067, r_hip_roll: 0.1416, r_hip_pitch: 0.3834, r_knee: 0.6288, r_ankle_pitch: 0.3829, r_ankle_roll: -0.085}
- beat: 13.75
  pose: {head_pan: -0.0724, head_tilt: -0.1049, l_shoulder_pitch: 0.4649, l_shoulder_roll: 0.1039, l_elbow: 1.4442, r_shoulder_pitch: 1.0451, r_shoulder_roll: 0.1999, r_elbow: 0.6736, l_hip_yaw: -0.0935,
    l_hip_roll: 0.0847, l_hip_pitch: 0.7008, l_knee: 0.6529, l_ankle_pitch: 0.108, l_ankle_roll: -0.0055, r_hip_yaw: -0.079, r_hip_roll: 0.1758, r_hip_pitch: 0.3899, r_knee: 0.6169, r_ankle_pitch: 0.3848,
    r_ankle_roll: -0.0977}
- beat: 13.875
  pose: {head_pan: -0.071, head_tilt: -0.1007, l_shoulder_pitch: 0.4274, l_shoulder_roll: 0.118, l_elbow: 1.4262, r_shoulder_pitch: 0.9868, r_shoulder_roll: 0.1995, r_elbow: 0.6765, l_hip_yaw: -0.1406,
    l_hip_roll: 0.1059, l_hip_pitch: 0.7155, l_knee: 0.6514, l_ankle_pitch: 0.0978, l_ankle_roll: -0.0145, r_hip_yaw: -0.1259, r_hip_roll: 0.1943, r_hip_pitch: 0.3857, r_knee: 0.6126, r_ankle_pitch: 0.391,
    r_ankle_roll: -0.1041}
- beat: 14
  pose: {head_pan: -0.0702, head_tilt: -0.0993, l_shoulder_pitch: 0.4079, l_shoulder_roll: 0.125, l_elbow: 1.4199, r_shoulder_pitch: 0.9567, r_shoulder_roll: 0.1989, r_elbow: 0.6817, l_hip_yaw: -0.1678,
    l_hip_roll: 0.1166, l_hip_pitch: 0.7212, l_knee: 0.6506, l_ankle_pitch: 0.0929, l_ankle_roll: -0.0192, r_hip_yaw: -0.1532, r_hip_roll: 0.2032, r_hip_pitch: 0.3813, r_knee: 0.6115, r_ankle_pitch: 0.396,
    r_ankle_roll: -0.1071}
- beat: 14.125
  pose: {head_pan: -0.0696, head_tilt: -0.0989, l_shoulder_pitch: 0.3915, l_shoulder_roll: 0.1306, l_elbow: 1.4163, r_shoulder_pitch: 0.9314, r_shoulder_roll: 0.1976, r_elbow: 0.6886, l_hip_yaw: -0.1932,
    l_hip_roll: 0.125, l_hip_pitch: 0.7242, l_knee: 0.6501, l_ankle_pitch: 0.0893, l_ankle_roll: -0.0232, r_hip_yaw: -0.1789, r_hip_roll: 0.2098, r_hip_pitch: 0.3754, r_knee: 0.6114, r_ankle_pitch: 0.4018,
    r_ankle_roll: -0.1092}
- beat: 14.25
  pose: {head_pan: -0.0691, head_tilt: -0.0992, l_shoulder_pitch: 0.3688, l_shoulder_roll: 0.1385, l_elbow: 1.4132, r_shoulder_pitch: 0.8957, r_shoulder_roll: 0.1941, r_elbow: 0.7015, l_hip_yaw: -0.2322,
    l_hip_roll: 0.1362, l_hip_pitch: 0.7261, l_knee: 0.65, l_ankle_pitch: 0.0851, l_ankle_roll: -0.0286, r_hip_yaw: -0.2185, r_hip_roll: 0.218, r_hip_pitch: 0.3638, r_knee: 0.6122, r_ankle_pitch: 0.412,
    r_ankle_roll: -0.1115}
- beat: 14.375
  pose: {head_pan: -0.0696, head_tilt: -0.1003, l_shoulder_pitch: 0.3465, l_shoulder_roll: 0.1457, l_elbow: 1.4128, r_shoulder_pitch: 0.8599, r_shoulder_roll: 0.1851, r_elbow: 0.7213, l_hip_yaw: -0.278,
    l_hip_roll: 0.1464, l_hip_pitch: 0.7237, l_knee: 0.652, l_ankle_pitch: 0.083, l_ankle_roll: -0.034, r_hip_yaw: -0.2655, r_hip_roll: 0.2242, r_hip_pitch: 0.3453, r_knee: 0.6142, r_ankle_pitch: 0.4259,
    r_ankle_roll: -0.1128}
- beat: 14.5
  pose: {head_pan: -0.07, head_tilt: -0.0997, l_shoulder_pitch: 0.3399, l_shoulder_roll: 0.1411, l_elbow: 1.4103, r_shoulder_pitch: 0.8456, r_shoulder_roll: 0.1712, r_elbow: 0.7354, l_hip_yaw: -0.3071,
    l_hip_roll: 0.1488, l_hip_pitch: 0.7187, l_knee: 0.6531, l_ankle_pitch: 0.0824, l_ankle_roll: -0.0358, r_hip_yaw: -0.2956, r_hip_roll: 0.2239, r_hip_pitch: 0.3314, r_knee: 0.6175, r_ankle_pitch: 0.4363,
    r_ankle_roll: -0.1118}
- beat: 14.625
  pose: {head_pan: -0.071, head_tilt: -0.0985, l_shoulder_pitch: 0.354, l_shoulder_roll: 0.1228, l_elbow: 1.3974, r_shoulder_pitch: 0.8497, r_shoulder_roll: 0.1553, r_elbow: 0.7377, l_hip_yaw: -0.3082,
    l_hip_roll: 0.1425, l_hip_pitch: 0.7174, l_knee: 0.6463, l_ankle_pitch: 0.078, l_ankle_roll: -0.0332, r_hip_yaw: -0.2967, r_hip_roll: 0.2179, r_hip_pitch: 0.3361, r_knee: 0.6228, r_ankle_pitch: 0.4378,
    r_ankle_roll: -0.1094}
- beat: 14.75
  pose: {head_pan: -0.0725, head_tilt: -0.0969, l_shoulder_pitch: 0.3687, l_shoulder_roll: 0.1101, l_elbow: 1.3855, r_shoulder_pitch: 0.8542, r_shoulder_roll: 0.1477, r_elbow: 0.7342, l_hip_yaw: -0.2907,
    l_hip_roll: 0.1373, l_hip_pitch: 0.7229, l_knee: 0.6372, l_ankle_pitch: 0.0718, l_ankle_roll: -0.0302, r_hip_yaw: -0.2782, r_hip_roll: 0.2145, r_hip_pitch: 0.3536, r_knee: 0.6251, r_ankle_pitch: 0.4312,
    r_ankle_roll: -0.1084}
- beat: 14.875
  pose: {head_pan: -0.0728, head_tilt: -0.0949, l_shoulder_pitch: 0.3759, l_shoulder_roll: 0.1084, l_elbow: 1.38, r_shoulder_pitch: 0.8553, r_shoulder_roll: 0.1492, r_elbow: 0.7278, l_hip_yaw: -0.2738,
    l_hip_roll: 0.1366, l_hip_pitch: 0.7298, l_knee: 0.6321, l_ankle_pitch: 0.0679, l_ankle_roll: -0.0292, r_hip_yaw: -0.2604, r_hip_roll: 0.2153, r_hip_pitch: 0.3682, r_knee: 0.6239, r_ankle_pitch: 0.4236,
    r_ankle_roll: -0.1089}
- beat: 15
  pose: {head_pan: -0.0724, head_tilt: -0.0932, l_shoulder_pitch: 0.3776, l_shoulder_roll: 0.111, l_elbow: 1.3785, r_shoulder_pitch: 0.8544, r_shoulder_roll: 0.1531, r_elbow: 0.7223, l_hip_yaw: -0.263,
    l_hip_roll: 0.1375, l_hip_pitch: 0.7346, l_knee: 0.6301, l_ankle_pitch: 0.0662, l_ankle_roll: -0.0291, r_hip_yaw: -0.2489, r_hip_roll: 0.2169, r_hip_pitch: 0.3767, r_knee: 0.622, r_ankle_pitch: 0.4184,
    r_ankle_roll: -0.1097}
- beat: 15.125
  pose: {head_pan: -0.0718, head_tilt: -0.0914, l_shoulder_pitch: 0.377, l_shoulder_roll: 0.1148, l_elbow: 1.3784, r_shoulder_pitch: 0.8523, r_shoulder_roll: 0.1577, r_elbow: 0.7172, l_hip_yaw: -0.2525,
    l_hip_roll: 0.1386, l_hip_pitch: 0.7393, l_knee: 0.6289, l_ankle_pitch: 0.0651, l_ankle_roll: -0.0291, r_hip_yaw: -0.2379, r_hip_roll: 0.2188, r_hip_pitch: 0.3844, r_knee: 0.6197, r_ankle_pitch: 0.4134,
    r_ankle_roll: -0.1106}
- beat: 15.25
  pose: {head_pan: -0.0706, head_tilt: -0.0881, l_shoulder_pitch: 0.3685, l_shoulder_roll: 0.1237, l_elbow: 1.3823, r_shoulder_pitch: 0.8458, r_shoulder_roll: 0.1665, r_elbow: 0.7112, l_hip_yaw: -0.2366,
    l_hip_roll: 0.1413, l_hip_pitch: 0.7459, l_knee: 0.6294, l_ankle_pitch: 0.0651, l_ankle_roll: -0.0296, r_hip_yaw: -0.2213, r_hip_roll: 0.2226, r_hip_pitch: 0.3936, r_knee: 0.6149, r_ankle_pitch: 0.4058,
    r_ankle_roll: -0.1122}
- beat: 15.375
  pose: {head_pan: -0.0701, head_tilt: -0.0832, l_shoulder_pitch: 0.3381, l_shoulder_roll: 0.1372, l_elbow: 1.3977, r_shoulder_pitch: 0.8289, r_shoulder_roll: 0.178, r_elbow: 0.7146, l_hip_yaw: -0.2187,
    l_hip_roll: 0.1477, l_hip_pitch: 0.7509, l_knee: 0.639, l_ankle_pitch: 0.0723, l_ankle_roll: -0.0313, r_hip_yaw: -0.203, r_hip_roll: 0.2299, r_hip_pitch: 0.3944, r_knee: 0.6051, r_ankle_pitch: 0.3978,
    r_ankle_roll: -0.1149}
- beat: 15.5
  pose: {head_pan: -0.0709, head_tilt: -0.0806, l_shoulder_pitch: 0.2962, l_shoulder_roll: 0.147, l_elbow: 1.4192, r_shoulder_pitch: 0.8053, r_shoulder_roll: 0.185, r_elbow: 0.728, l_hip_yaw: -0.2124, l_hip_roll: 0.1601,
    l_hip_pitch: 0.7461, l_knee: 0.6669, l_ankle_pitch: 0.0932, l_ankle_roll: -0.0353, r_hip_yaw: -0.1976, r_hip_roll: 0.2422, r_hip_pitch: 0.3699, r_knee: 0.5911, r_ankle_pitch: 0.3966, r_ankle_roll: -0.1187}
- beat: 15.625
  pose: {head_pan: -0.0701, head_tilt: -0.0812, l_shoulder_pitch: 0.2797, l_shoulder_roll: 0.1468, l_elbow: 1.4278, r_shoulder_pitch: 0.7948, r_shoulder_roll: 0.1815, r_elbow: 0.7351, l_hip_yaw: -0.2222,
    l_hip_roll: 0.1715, l_hip_pitch: 0.7325, l_knee: 0.6993, l_ankle_pitch: 0.1177, l_ankle_roll: -0.0395, r_hip_yaw: -0.2095, r_hip_roll: 0.2525, r_hip_pitch: 0.3312, r_knee: 0.5816, r_ankle_pitch: 0.404,
    r_ankle_roll: -0.1215}
- beat: 15.75
  pose: {head_pan: -0.0685, head_tilt: -0.0834, l_shoulder_pitch: 0.2899, l_shoulder_roll: 0.1409, l_elbow: 1.4245, r_shoulder_pitch: 0.7983, r_shoulder_roll: 0.1721, r_elbow: 0.7383, l_hip_yaw: -0.2374,
    l_hip_roll: 0.1758, l_hip_pitch: 0.7197, l_knee: 0.7187, l_ankle_pitch: 0.1324, l_ankle_roll: -0.0415, r_hip_yaw: -0.2263, r_hip_roll: 0.2557, r_hip_pitch: 0.3022, r_knee: 0.5795, r_ankle_pitch: 0.4131,
    r_ankle_roll: -0.1221}
- beat: 15.875
  pose: {head_pan: -0.0671, head_tilt: -0.0858, l_shoulder_pitch: 0.3034, l_shoulder_roll: 0.1373, l_elbow: 1.419, r_shoulder_pitch: 0.8027, r_shoulder_roll: 0.1652, r_elbow: 0.7393, l_hip_yaw: -0.2481,
    l_hip_roll: 0.1763, l_hip_pitch: 0.7125, l_knee: 0.7263, l_ankle_pitch: 0.1382, l_ankle_roll: -0.0421, r_hip_yaw: -0.2379, r_hip_roll: 0.2554, r_hip_pitch: 0.2879, r_knee: 0.5802, r_ankle_pitch: 0.4189,
    r_ankle_roll: -0.1218}
- beat: 16
  pose: {head_pan: -0.0662, head_tilt: -0.0873, l_shoulder_pitch: 0.3115, l_shoulder_roll: 0.1356, l_elbow: 1.4156, r_shoulder_pitch: 0.805, r_shoulder_roll: 0.1615, r_elbow: 0.7396, l_hip_yaw: -0.2537,
    l_hip_roll: 0.176, l_hip_pitch: 0.7092, l_knee: 0.7289, l_ankle_pitch: 0.1402, l_ankle_roll: -0.0422, r_hip_yaw: -0.2438, r_hip_roll: 0.2547, r_hip_pitch: 0.2818, r_knee: 0.5809, r_ankle_pitch: 0.4217,
    r_ankle_roll: -0.1215}
