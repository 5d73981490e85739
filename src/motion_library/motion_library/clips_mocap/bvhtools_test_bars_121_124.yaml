# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_121_124
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 121-124, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0226, head_tilt: -0.0672, l_shoulder_pitch: 0.4452, l_shoulder_roll: 0.0503, l_elbow: 1.25, r_shoulder_pitch: 0.9042, r_shoulder_roll: 0.1515, r_elbow: 0.6188, l_hip_yaw: -0.0442,
    l_hip_roll: 0.094, l_hip_pitch: 0.7345, l_knee: 0.6564, l_ankle_pitch: 0.1058, l_ankle_roll: -0.005, r_hip_yaw: -0.0269, r_hip_roll: 0.1857, r_hip_pitch: 0.4271, r_knee: 0.5949, r_ankle_pitch: 0.3542,
    r_ankle_roll: -0.0983}
- beat: 0.125
  pose: {head_pan: -0.0297, head_tilt: -0.0658, l_shoulder_pitch: 0.4291, l_shoulder_roll: 0.0675, l_elbow: 1.2558, r_shoulder_pitch: 0.8917, r_shoulder_roll: 0.1668, r_elbow: 0.6124, l_hip_yaw: -0.0189,
    l_hip_roll: 0.1042, l_hip_pitch: 0.7433, l_knee: 0.6699, l_ankle_pitch: 0.1147, l_ankle_roll: -0.0085, r_hip_yaw: -0.0012, r_hip_roll: 0.1956, r_hip_pitch: 0.4306, r_knee: 0.582, r_ankle_pitch: 0.3422,
    r_ankle_roll: -0.1016}
- beat: 0.25
  pose: {head_pan: -0.0379, head_tilt: -0.0654, l_shoulder_pitch: 0.41, l_shoulder_roll: 0.0737, l_elbow: 1.26, r_shoulder_pitch: 0.875, r_shoulder_roll: 0.1715, r_elbow: 0.6124, l_hip_yaw: 0.0002, l_hip_roll: 0.1165,
    l_hip_pitch: 0.7453, l_knee: 0.6904, l_ankle_pitch: 0.1297, l_ankle_roll: -0.0125, r_hip_yaw: 0.0175, r_hip_roll: 0.2074, r_hip_pitch: 0.4219, r_knee: 0.57, r_ankle_pitch: 0.3355, r_ankle_roll: -0.1051}
- beat: 0.375
  pose: {head_pan: -0.0459, head_tilt: -0.0654, l_shoulder_pitch: 0.3948, l_shoulder_roll: 0.066, l_elbow: 1.2608, r_shoulder_pitch: 0.861, r_shoulder_roll: 0.164, r_elbow: 0.6192, l_hip_yaw: 0.0156, l_hip_roll: 0.1256,
    l_hip_pitch: 0.7372, l_knee: 0.7136, l_ankle_pitch: 0.1493, l_ankle_roll: -0.0151, r_hip_yaw: 0.0318, r_hip_roll: 0.2163, r_hip_pitch: 0.4032, r_knee: 0.5626, r_ankle_pitch: 0.335, r_ankle_roll: -0.1071}
- beat: 0.5
  pose: {head_pan: -0.0531, head_tilt: -0.0641, l_shoulder_pitch: 0.3907, l_shoulder_roll: 0.0581, l_elbow: 1.2585, r_shoulder_pitch: 0.8543, r_shoulder_roll: 0.1553, r_elbow: 0.6261, l_hip_yaw: 0.0316,
    l_hip_roll: 0.1311, l_hip_pitch: 0.7233, l_knee: 0.7356, l_ankle_pitch: 0.17, l_ankle_roll: -0.0163, r_hip_yaw: 0.0463, r_hip_roll: 0.2216, r_hip_pitch: 0.3819, r_knee: 0.5589, r_ankle_pitch: 0.3373,
    r_ankle_roll: -0.108}
- beat: 0.625
  pose: {head_pan: -0.0589, head_tilt: -0.0608, l_shoulder_pitch: 0.3992, l_shoulder_roll: 0.0567, l_elbow: 1.2565, r_shoulder_pitch: 0.8584, r_shoulder_roll: 0.1519, r_elbow: 0.6298, l_hip_yaw: 0.049,
    l_hip_roll: 0.1312, l_hip_pitch: 0.7042, l_knee: 0.7525, l_ankle_pitch: 0.1892, l_ankle_roll: -0.016, r_hip_yaw: 0.0622, r_hip_roll: 0.2217, r_hip_pitch: 0.3611, r_knee: 0.5596, r_ankle_pitch: 0.3417,
    r_ankle_roll: -0.1074}
- beat: 0.75
  pose: {head_pan: -0.0635, head_tilt: -0.0568, l_shoulder_pitch: 0.4125, l_shoulder_roll: 0.0575, l_elbow: 1.2592, r_shoulder_pitch: 0.871, r_shoulder_roll: 0.1528, r_elbow: 0.6323, l_hip_yaw: 0.0664,
    l_hip_roll: 0.1248, l_hip_pitch: 0.6819, l_knee: 0.762, l_ankle_pitch: 0.2046, l_ankle_roll: -0.0136, r_hip_yaw: 0.078, r_hip_roll: 0.2155, r_hip_pitch: 0.3434, r_knee: 0.5646, r_ankle_pitch: 0.3477,
    r_ankle_roll: -0.105}
- beat: 0.875
  pose: {head_pan: -0.0685, head_tilt: -0.0536, l_shoulder_pitch: 0.4249, l_shoulder_roll: 0.0558, l_elbow: 1.2698, r_shoulder_pitch: 0.893, r_shoulder_roll: 0.1556, r_elbow: 0.6376, l_hip_yaw: 0.0839,
    l_hip_roll: 0.1094, l_hip_pitch: 0.6583, l_knee: 0.7605, l_ankle_pitch: 0.2135, l_ankle_roll: -0.0081, r_hip_yaw: 0.0942, r_hip_roll: 0.2005, r_hip_pitch: 0.3326, r_knee: 0.5743, r_ankle_pitch: 0.3545,
    r_ankle_roll: -0.0997}
- beat: 1
  pose: {head_pan: -0.0754, head_tilt: -0.053, l_shoulder_pitch: 0.4326, l_shoulder_roll: 0.0527, l_elbow: 1.2881, r_shoulder_pitch: 0.9246, r_shoulder_roll: 0.1603, r_elbow: 0.647, l_hip_yaw: 0.104, l_hip_roll: 0.0866,
    l_hip_pitch: 0.6368, l_knee: 0.7488, l_ankle_pitch: 0.2153, l_ankle_roll: -0.0, r_hip_yaw: 0.1137, r_hip_roll: 0.1779, r_hip_pitch: 0.3318, r_knee: 0.5871, r_ankle_pitch: 0.3599, r_ankle_roll: -0.0919}
- beat: 1.125
  pose: {head_pan: -0.0833, head_tilt: -0.0566, l_shoulder_pitch: 0.4309, l_shoulder_roll: 0.0505, l_elbow: 1.3121, r_shoulder_pitch: 0.9628, r_shoulder_roll: 0.17, r_elbow: 0.659, l_hip_yaw: 0.129, l_hip_roll: 0.0571,
    l_hip_pitch: 0.6209, l_knee: 0.7277, l_ankle_pitch: 0.2099, l_ankle_roll: 0.0101, r_hip_yaw: 0.1385, r_hip_roll: 0.1483, r_hip_pitch: 0.3442, r_knee: 0.6021, r_ankle_pitch: 0.362, r_ankle_roll: -0.0816}
- beat: 1.25
  pose: {head_pan: -0.0896, head_tilt: -0.0625, l_shoulder_pitch: 0.4189, l_shoulder_roll: 0.0493, l_elbow: 1.3363, r_shoulder_pitch: 0.9963, r_shoulder_roll: 0.1834, r_elbow: 0.6715, l_hip_yaw: 0.1559,
    l_hip_roll: 0.0223, l_hip_pitch: 0.6115, l_knee: 0.6992, l_ankle_pitch: 0.198, l_ankle_roll: 0.0219, r_hip_yaw: 0.1659, r_hip_roll: 0.1127, r_hip_pitch: 0.3685, r_knee: 0.6192, r_ankle_pitch: 0.3616,
    r_ankle_roll: -0.0691}
- beat: 1.375
  pose: {head_pan: -0.0938, head_tilt: -0.067, l_shoulder_pitch: 0.4046, l_shoulder_roll: 0.0491, l_elbow: 1.3517, r_shoulder_pitch: 1.0134, r_shoulder_roll: 0.1926, r_elbow: 0.6816, l_hip_yaw: 0.1786,
    l_hip_roll: -0.0157, l_hip_pitch: 0.6083, l_knee: 0.6663, l_ankle_pitch: 0.1811, l_ankle_roll: 0.0346, r_hip_yaw: 0.1897, r_hip_roll: 0.0736, r_hip_pitch: 0.401, r_knee: 0.6382, r_ankle_pitch: 0.3605,
    r_ankle_roll: -0.0555}
- beat: 1.5
  pose: {head_pan: -0.0976, head_tilt: -0.0695, l_shoulder_pitch: 0.3975, l_shoulder_roll: 0.0489, l_elbow: 1.3485, r_shoulder_pitch: 1.0107, r_shoulder_roll: 0.1908, r_elbow: 0.6862, l_hip_yaw: 0.1923,
    l_hip_roll: -0.0498, l_hip_pitch: 0.6107, l_knee: 0.6357, l_ankle_pitch: 0.1628, l_ankle_roll: 0.0461, r_hip_yaw: 0.2045, r_hip_roll: 0.0386, r_hip_pitch: 0.4342, r_knee: 0.6559, r_ankle_pitch: 0.3595,
    r_ankle_roll: -0.0432}
- beat: 1.625
  pose: {head_pan: -0.1018, head_tilt: -0.0727, l_shoulder_pitch: 0.3954, l_shoulder_roll: 0.045, l_elbow: 1.3267, r_shoulder_pitch: 0.9918, r_shoulder_roll: 0.1777, r_elbow: 0.6861, l_hip_yaw: 0.1954,
    l_hip_roll: -0.0711, l_hip_pitch: 0.6152, l_knee: 0.6157, l_ankle_pitch: 0.1495, l_ankle_roll: 0.0536, r_hip_yaw: 0.2086, r_hip_roll: 0.0169, r_hip_pitch: 0.4567, r_knee: 0.6675, r_ankle_pitch: 0.3593,
    r_ankle_roll: -0.0354}
- beat: 1.75
  pose: {head_pan: -0.1052, head_tilt: -0.078, l_shoulder_pitch: 0.3883, l_shoulder_roll: 0.0361, l_elbow: 1.3011, r_shoulder_pitch: 0.9653, r_shoulder_roll: 0.1589, r_elbow: 0.6858, l_hip_yaw: 0.1894,
    l_hip_roll: -0.0768, l_hip_pitch: 0.6147, l_knee: 0.6105, l_ankle_pitch: 0.1461, l_ankle_roll: 0.056, r_hip_yaw: 0.2028, r_hip_roll: 0.0116, r_hip_pitch: 0.4594, r_knee: 0.672, r_ankle_pitch: 0.3625,
    r_ankle_roll: -0.0334}
- beat: 1.875
  pose: {head_pan: -0.1068, head_tilt: -0.0842, l_shoulder_pitch: 0.3772, l_shoulder_roll: 0.0295, l_elbow: 1.2896, r_shoulder_pitch: 0.9477, r_shoulder_roll: 0.1459, r_elbow: 0.6885, l_hip_yaw: 0.1778,
    l_hip_roll: -0.0736, l_hip_pitch: 0.6044, l_knee: 0.6158, l_ankle_pitch: 0.1518, l_ankle_roll: 0.0552, r_hip_yaw: 0.1904, r_hip_roll: 0.0157, r_hip_pitch: 0.4431, r_knee: 0.6741, r_ankle_pitch: 0.3711,
    r_ankle_roll: -0.035}
- beat: 2
  pose: {head_pan: -0.1054, head_tilt: -0.0924, l_shoulder_pitch: 0.3791, l_shoulder_roll: 0.0349, l_elbow: 1.2987, r_shoulder_pitch: 0.9563, r_shoulder_roll: 0.149, r_elbow: 0.6916, l_hip_yaw: 0.1622,
    l_hip_roll: -0.0679, l_hip_pitch: 0.5832, l_knee: 0.6269, l_ankle_pitch: 0.1637, l_ankle_roll: 0.0532, r_hip_yaw: 0.1731, r_hip_roll: 0.0228, r_hip_pitch: 0.4121, r_knee: 0.6781, r_ankle_pitch: 0.3858,
    r_ankle_roll: -0.0383}
- beat: 2.125
  pose: {head_pan: -0.1021, head_tilt: -0.1044, l_shoulder_pitch: 0.4061, l_shoulder_roll: 0.0529, l_elbow: 1.323, r_shoulder_pitch: 0.9954, r_shoulder_roll: 0.1659, r_elbow: 0.693, l_hip_yaw: 0.1434, l_hip_roll: -0.0636,
    l_hip_pitch: 0.5567, l_knee: 0.6389, l_ankle_pitch: 0.1769, l_ankle_roll: 0.0511, r_hip_yaw: 0.1521, r_hip_roll: 0.0286, r_hip_pitch: 0.3755, r_knee: 0.6848, r_ankle_pitch: 0.4039, r_ankle_roll: -0.0416}
- beat: 2.25
  pose: {head_pan: -0.0989, head_tilt: -0.1203, l_shoulder_pitch: 0.4624, l_shoulder_roll: 0.0785, l_elbow: 1.3627, r_shoulder_pitch: 1.0657, r_shoulder_roll: 0.1854, r_elbow: 0.6959, l_hip_yaw: 0.1198,
    l_hip_roll: -0.0617, l_hip_pitch: 0.5304, l_knee: 0.6497, l_ankle_pitch: 0.1884, l_ankle_roll: 0.0497, r_hip_yaw: 0.1262, r_hip_roll: 0.0321, r_hip_pitch: 0.3386, r_knee: 0.6929, r_ankle_pitch: 0.4232,
    r_ankle_roll: -0.0444}
- beat: 2.375
  pose: {head_pan: -0.0977, head_tilt: -0.1359, l_shoulder_pitch: 0.5343, l_shoulder_roll: 0.1038, l_elbow: 1.4132, r_shoulder_pitch: 1.1531, r_shoulder_roll: 0.1968, r_elbow: 0.7027, l_hip_yaw: 0.0923,
    l_hip_roll: -0.0607, l_hip_pitch: 0.5093, l_knee: 0.6587, l_ankle_pitch: 0.1965, l_ankle_roll: 0.0486, r_hip_yaw: 0.0968, r_hip_roll: 0.0345, r_hip_pitch: 0.3059, r_knee: 0.6997, r_ankle_pitch: 0.4408,
    r_ankle_roll: -0.0467}
- beat: 2.5
  pose: {head_pan: -0.0996, head_tilt: -0.1472, l_shoulder_pitch: 0.6127, l_shoulder_roll: 0.1258, l_elbow: 1.4696, r_shoulder_pitch: 1.2483, r_shoulder_roll: 0.1995, r_elbow: 0.7134, l_hip_yaw: 0.0624,
    l_hip_roll: -0.0587, l_hip_pitch: 0.4992, l_knee: 0.6649, l_ankle_pitch: 0.1993, l_ankle_roll: 0.0472, r_hip_yaw: 0.0656, r_hip_roll: 0.0375, r_hip_pitch: 0.2831, r_knee: 0.7028, r_ankle_pitch: 0.4533,
    r_ankle_roll: -0.049}
- beat: 2.625
  pose: {head_pan: -0.1034, head_tilt: -0.1541, l_shoulder_pitch: 0.6887, l_shoulder_roll: 0.1465, l_elbow: 1.5214, r_shoulder_pitch: 1.3401, r_shoulder_roll: 0.2, r_elbow: 0.726, l_hip_yaw: 0.0324, l_hip_roll: -0.0541,
    l_hip_pitch: 0.5005, l_knee: 0.6679, l_ankle_pitch: 0.1966, l_ankle_roll: 0.0449, r_hip_yaw: 0.0352, r_hip_roll: 0.0428, r_hip_pitch: 0.2717, r_knee: 0.7022, r_ankle_pitch: 0.4598, r_ankle_roll: -0.052}
- beat: 2.75
  pose: {head_pan: -0.1081, head_tilt: -0.1554, l_shoulder_pitch: 0.7554, l_shoulder_roll: 0.1662, l_elbow: 1.5612, r_shoulder_pitch: 1.4201, r_shoulder_roll: 0.2, r_elbow: 0.7389, l_hip_yaw: 0.0038, l_hip_roll: -0.0452,
    l_hip_pitch: 0.5161, l_knee: 0.6661, l_ankle_pitch: 0.1866, l_ankle_roll: 0.041, r_hip_yaw: 0.0073, r_hip_roll: 0.0519, r_hip_pitch: 0.2757, r_knee: 0.6977, r_ankle_pitch: 0.4585, r_ankle_roll: -0.0561}
- beat: 2.875
  pose: {head_pan: -0.1119, head_tilt: -0.1529, l_shoulder_pitch: 0.8103, l_shoulder_roll: 0.1842, l_elbow: 1.5923, r_shoulder_pitch: 1.4844, r_shoulder_roll: 0.2, r_elbow: 0.7504, l_hip_yaw: -0.0232, l_hip_roll: -0.0321,
    l_hip_pitch: 0.5413, l_knee: 0.6612, l_ankle_pitch: 0.1716, l_ankle_roll: 0.0356, r_hip_yaw: -0.0182, r_hip_roll: 0.0647, r_hip_pitch: 0.2904, r_knee: 0.6904, r_ankle_pitch: 0.4518, r_ankle_roll: -0.0614}
- beat: 3
  pose: {head_pan: -0.1135, head_tilt: -0.151, l_shoulder_pitch: 0.8449, l_shoulder_roll: 0.1984, l_elbow: 1.6169, r_shoulder_pitch: 1.5248, r_shoulder_roll: 0.2, r_elbow: 0.7598, l_hip_yaw: -0.0485, l_hip_roll: -0.015,
    l_hip_pitch: 0.5707, l_knee: 0.6556, l_ankle_pitch: 0.155, l_ankle_roll: 0.0288, r_hip_yaw: -0.0417, r_hip_roll: 0.0813, r_hip_pitch: 0.3092, r_knee: 0.6812, r_ankle_pitch: 0.4424, r_ankle_roll: -0.0678}
- beat: 3.125
  pose: {head_pan: -0.1129, head_tilt: -0.1528, l_shoulder_pitch: 0.8559, l_shoulder_roll: 0.2069, l_elbow: 1.6368, r_shoulder_pitch: 1.5428, r_shoulder_roll: 0.2, r_elbow: 0.7665, l_hip_yaw: -0.0741, l_hip_roll: 0.0028,
    l_hip_pitch: 0.596, l_knee: 0.6524, l_ankle_pitch: 0.1414, l_ankle_roll: 0.0217, r_hip_yaw: -0.066, r_hip_roll: 0.0982, r_hip_pitch: 0.3223, r_knee: 0.6721, r_ankle_pitch: 0.4352, r_ankle_roll: -0.0741}
- beat: 3.25
  pose: {head_pan: -0.1109, head_tilt: -0.1571, l_shoulder_pitch: 0.8427, l_shoulder_roll: 0.2073, l_elbow: 1.651, r_shoulder_pitch: 1.5398, r_shoulder_roll: 0.2, r_elbow: 0.7696, l_hip_yaw: -0.1024, l_hip_roll: 0.0173,
    l_hip_pitch: 0.61, l_knee: 0.6539, l_ankle_pitch: 0.1345, l_ankle_roll: 0.0156, r_hip_yaw: -0.0938, r_hip_roll: 0.1116, r_hip_pitch: 0.322, r_knee: 0.6655, r_ankle_pitch: 0.4347, r_ankle_roll: -0.0791}
- beat: 3.375
  pose: {head_pan: -0.109, head_tilt: -0.1598, l_shoulder_pitch: 0.8197, l_shoulder_roll: 0.2028, l_elbow: 1.6586, r_shoulder_pitch: 1.5271, r_shoulder_roll: 0.2, r_elbow: 0.7699, l_hip_yaw: -0.1337, l_hip_roll: 0.0274,
    l_hip_pitch: 0.613, l_knee: 0.6597, l_ankle_pitch: 0.1339, l_ankle_roll: 0.011, r_hip_yaw: -0.1255, r_hip_roll: 0.1203, r_hip_pitch: 0.3086, r_knee: 0.6616, r_ankle_pitch: 0.4407, r_ankle_roll: -0.0823}
- beat: 3.5
  pose: {head_pan: -0.1081, head_tilt: -0.159, l_shoulder_pitch: 0.8038, l_shoulder_roll: 0.1974, l_elbow: 1.66, r_shoulder_pitch: 1.5164, r_shoulder_roll: 0.2, r_elbow: 0.7683, l_hip_yaw: -0.1678, l_hip_roll: 0.0331,
    l_hip_pitch: 0.6082, l_knee: 0.6684, l_ankle_pitch: 0.1377, l_ankle_roll: 0.0077, r_hip_yaw: -0.1606, r_hip_roll: 0.1243, r_hip_pitch: 0.2861, r_knee: 0.6597, r_ankle_pitch: 0.4516, r_ankle_roll: -0.0838}
- beat: 3.625
  pose: {head_pan: -0.107, head_tilt: -0.1557, l_shoulder_pitch: 0.8011, l_shoulder_roll: 0.1926, l_elbow: 1.6587, r_shoulder_pitch: 1.5129, r_shoulder_roll: 0.2, r_elbow: 0.767, l_hip_yaw: -0.2027, l_hip_roll: 0.0353,
    l_hip_pitch: 0.6, l_knee: 0.6776, l_ankle_pitch: 0.1428, l_ankle_roll: 0.0054, r_hip_yaw: -0.1968, r_hip_roll: 0.1244, r_hip_pitch: 0.2605, r_knee: 0.6594, r_ankle_pitch: 0.4645, r_ankle_roll: -0.0838}
- beat: 3.75
  pose: {head_pan: -0.1041, head_tilt: -0.1523, l_shoulder_pitch: 0.8048, l_shoulder_roll: 0.1888, l_elbow: 1.6613, r_shoulder_pitch: 1.515, r_shoulder_roll: 0.2, r_elbow: 0.7682, l_hip_yaw: -0.2349, l_hip_roll: 0.0337,
    l_hip_pitch: 0.5909, l_knee: 0.6849, l_ankle_pitch: 0.1474, l_ankle_roll: 0.0045, r_hip_yaw: -0.2302, r_hip_roll: 0.1206, r_hip_pitch: 0.2369, r_knee: 0.6607, r_ankle_pitch: 0.4775, r_ankle_roll: -0.0824}
- beat: 3.875
  pose: {head_pan: -0.0972, head_tilt: -0.1506, l_shoulder_pitch: 0.8036, l_shoulder_roll: 0.1854, l_elbow: 1.6729, r_shoulder_pitch: 1.5181, r_shoulder_roll: 0.2, r_elbow: 0.773, l_hip_yaw: -0.2592, l_hip_roll: 0.0278,
    l_hip_pitch: 0.5814, l_knee: 0.6889, l_ankle_pitch: 0.1509, l_ankle_roll: 0.0055, r_hip_yaw: -0.2554, r_hip_roll: 0.1129, r_hip_pitch: 0.2183, r_knee: 0.6637, r_ankle_pitch: 0.4891, r_ankle_roll: -0.0796}
- beat: 4
  pose: {head_pan: -0.0855, head_tilt: -0.1508, l_shoulder_pitch: 0.7924, l_shoulder_roll: 0.1789, l_elbow: 1.6922, r_shoulder_pitch: 1.5163, r_shoulder_roll: 0.2, r_elbow: 0.7808, l_hip_yaw: -0.2702, l_hip_roll: 0.0193,
    l_hip_pitch: 0.5718, l_knee: 0.691, l_ankle_pitch: 0.1547, l_ankle_roll: 0.0081, r_hip_yaw: -0.2672, r_hip_roll: 0.1036, r_hip_pitch: 0.2056, r_knee: 0.6674, r_ankle_pitch: 0.4974, r_ankle_roll: -0.0763}
- beat: 4.125
  pose: {head_pan: -0.0702, head_tilt: -0.1534, l_shoulder_pitch: 0.7727, l_shoulder_roll: 0.1666, l_elbow: 1.7121, r_shoulder_pitch: 1.5068, r_shoulder_roll: 0.2, r_elbow: 0.7874, l_hip_yaw: -0.2609, l_hip_roll: 0.0133,
    l_hip_pitch: 0.5645, l_knee: 0.6931, l_ankle_pitch: 0.1598, l_ankle_roll: 0.0109, r_hip_yaw: -0.2582, r_hip_roll: 0.0985, r_hip_pitch: 0.2012, r_knee: 0.6688, r_ankle_pitch: 0.4989, r_ankle_roll: -0.0743}
- beat: 4.25
  pose: {head_pan: -0.0555, head_tilt: -0.1577, l_shoulder_pitch: 0.7484, l_shoulder_roll: 0.1538, l_elbow: 1.724, r_shoulder_pitch: 1.491, r_shoulder_roll: 0.2, r_elbow: 0.7875, l_hip_yaw: -0.2292, l_hip_roll: 0.015,
    l_hip_pitch: 0.5623, l_knee: 0.6977, l_ankle_pitch: 0.1669, l_ankle_roll: 0.012, r_hip_yaw: -0.2264, r_hip_roll: 0.1025, r_hip_pitch: 0.206, r_knee: 0.6652, r_ankle_pitch: 0.4908, r_ankle_roll: -0.0756}
- beat: 4.375
  pose: {head_pan: -0.0469, head_tilt: -0.1615, l_shoulder_pitch: 0.7216, l_shoulder_roll: 0.1467, l_elbow: 1.7183, r_shoulder_pitch: 1.4657, r_shoulder_roll: 0.2, r_elbow: 0.7769, l_hip_yaw: -0.1731, l_hip_roll: 0.0273,
    l_hip_pitch: 0.5666, l_knee: 0.7073, l_ankle_pitch: 0.1775, l_ankle_roll: 0.0102, r_hip_yaw: -0.1697, r_hip_roll: 0.118, r_hip_pitch: 0.2196, r_knee: 0.6541, r_ankle_pitch: 0.4716, r_ankle_roll: -0.0806}
- beat: 4.5
  pose: {head_pan: -0.0467, head_tilt: -0.162, l_shoulder_pitch: 0.6958, l_shoulder_roll: 0.1426, l_elbow: 1.6929, r_shoulder_pitch: 1.4289, r_shoulder_roll: 0.2, r_elbow: 0.7562, l_hip_yaw: -0.1027, l_hip_roll: 0.0448,
    l_hip_pitch: 0.5737, l_knee: 0.7212, l_ankle_pitch: 0.1915, l_ankle_roll: 0.0067, r_hip_yaw: -0.0986, r_hip_roll: 0.1381, r_hip_pitch: 0.2368, r_knee: 0.6388, r_ankle_pitch: 0.4464, r_ankle_roll: -0.0866}
- beat: 4.625
  pose: {head_pan: -0.0555, head_tilt: -0.1587, l_shoulder_pitch: 0.6743, l_shoulder_roll: 0.1333, l_elbow: 1.6494, r_shoulder_pitch: 1.384, r_shoulder_roll: 0.2, r_elbow: 0.7323, l_hip_yaw: -0.025, l_hip_roll: 0.0588,
    l_hip_pitch: 0.5815, l_knee: 0.7333, l_ankle_pitch: 0.2051, l_ankle_roll: 0.0043, r_hip_yaw: -0.0199, r_hip_roll: 0.1529, r_hip_pitch: 0.2586, r_knee: 0.6242, r_ankle_pitch: 0.4194, r_ankle_roll: -0.09}
- beat: 4.75
  pose: {head_pan: -0.0676, head_tilt: -0.1545, l_shoulder_pitch: 0.6626, l_shoulder_roll: 0.1172, l_elbow: 1.6046, r_shoulder_pitch: 1.3471, r_shoulder_roll: 0.2, r_elbow: 0.7189, l_hip_yaw: 0.052, l_hip_roll: 0.0627,
    l_hip_pitch: 0.5896, l_knee: 0.7367, l_ankle_pitch: 0.213, l_ankle_roll: 0.0049, r_hip_yaw: 0.0582, r_hip_roll: 0.1562, r_hip_pitch: 0.2875, r_knee: 0.6147, r_ankle_pitch: 0.3937, r_ankle_roll: -0.0888}
- beat: 4.875
  pose: {head_pan: -0.0781, head_tilt: -0.1542, l_shoulder_pitch: 0.6702, l_shoulder_roll: 0.1007, l_elbow: 1.5783, r_shoulder_pitch: 1.3368, r_shoulder_roll: 0.2, r_elbow: 0.7285, l_hip_yaw: 0.1213, l_hip_roll: 0.0533,
    l_hip_pitch: 0.5957, l_knee: 0.729, l_ankle_pitch: 0.2137, l_ankle_roll: 0.0096, r_hip_yaw: 0.1287, r_hip_roll: 0.1447, r_hip_pitch: 0.3211, r_knee: 0.6125, r_ankle_pitch: 0.3725, r_ankle_roll: -0.0821}
- beat: 5
  pose: {head_pan: -0.084, head_tilt: -0.1602, l_shoulder_pitch: 0.6895, l_shoulder_roll: 0.0951, l_elbow: 1.5798, r_shoulder_pitch: 1.3532, r_shoulder_roll: 0.2, r_elbow: 0.7528, l_hip_yaw: 0.1807, l_hip_roll: 0.0363,
    l_hip_pitch: 0.5964, l_knee: 0.717, l_ankle_pitch: 0.2124, l_ankle_roll: 0.0161, r_hip_yaw: 0.1889, r_hip_roll: 0.125, r_hip_pitch: 0.3507, r_knee: 0.6155, r_ankle_pitch: 0.3573, r_ankle_roll: -0.0729}
- beat: 5.125
  pose: {head_pan: -0.0844, head_tilt: -0.1714, l_shoulder_pitch: 0.7166, l_shoulder_roll: 0.1131, l_elbow: 1.6147, r_shoulder_pitch: 1.3962, r_shoulder_roll: 0.2, r_elbow: 0.781, l_hip_yaw: 0.2262, l_hip_roll: 0.0168,
    l_hip_pitch: 0.5903, l_knee: 0.7047, l_ankle_pitch: 0.2118, l_ankle_roll: 0.0228, r_hip_yaw: 0.2346, r_hip_roll: 0.1027, r_hip_pitch: 0.3705, r_knee: 0.6222, r_ankle_pitch: 0.3496, r_ankle_roll: -0.0635}
- beat: 5.25
  pose: {head_pan: -0.0826, head_tilt: -0.1831, l_shoulder_pitch: 0.7496, l_shoulder_roll: 0.1477, l_elbow: 1.6655, r_shoulder_pitch: 1.4518, r_shoulder_roll: 0.2, r_elbow: 0.8035, l_hip_yaw: 0.2571, l_hip_roll: -0.0007,
    l_hip_pitch: 0.581, l_knee: 0.694, l_ankle_pitch: 0.2116, l_ankle_roll: 0.0283, r_hip_yaw: 0.2654, r_hip_roll: 0.0829, r_hip_pitch: 0.382, r_knee: 0.6305, r_ankle_pitch: 0.3474, r_ankle_roll: -0.0557}
- beat: 5.375
  pose: {head_pan: -0.0809, head_tilt: -0.1912, l_shoulder_pitch: 0.7849, l_shoulder_roll: 0.1855, l_elbow: 1.7144, r_shoulder_pitch: 1.5101, r_shoulder_roll: 0.2, r_elbow: 0.8157, l_hip_yaw: 0.2685, l_hip_roll: -0.0163,
    l_hip_pitch: 0.5703, l_knee: 0.6838, l_ankle_pitch: 0.2101, l_ankle_roll: 0.0331, r_hip_yaw: 0.2765, r_hip_roll: 0.0666, r_hip_pitch: 0.3861, r_knee: 0.6408, r_ankle_pitch: 0.3515, r_ankle_roll: -0.0501}
- beat: 5.5
  pose: {head_pan: -0.08, head_tilt: -0.1941, l_shoulder_pitch: 0.8156, l_shoulder_roll: 0.2158, l_elbow: 1.7494, r_shoulder_pitch: 1.5588, r_shoulder_roll: 0.2, r_elbow: 0.8182, l_hip_yaw: 0.2615, l_hip_roll: -0.0308,
    l_hip_pitch: 0.5593, l_knee: 0.6731, l_ankle_pitch: 0.2063, l_ankle_roll: 0.0377, r_hip_yaw: 0.2692, r_hip_roll: 0.0528, r_hip_pitch: 0.3849, r_knee: 0.6534, r_ankle_pitch: 0.361, r_ankle_roll: -0.0462}
- beat: 5.625
  pose: {head_pan: -0.0796, head_tilt: -0.1921, l_shoulder_pitch: 0.8351, l_shoulder_roll: 0.2358, l_elbow: 1.7669, r_shoulder_pitch: 1.5863, r_shoulder_roll: 0.2, r_elbow: 0.8161, l_hip_yaw: 0.239, l_hip_roll: -0.0424,
    l_hip_pitch: 0.5491, l_knee: 0.6639, l_ankle_pitch: 0.2013, l_ankle_roll: 0.0415, r_hip_yaw: 0.2464, r_hip_roll: 0.0433, r_hip_pitch: 0.3784, r_knee: 0.6663, r_ankle_pitch: 0.3744, r_ankle_roll: -0.0445}
- beat: 5.75
  pose: {head_pan: -0.0793, head_tilt: -0.1891, l_shoulder_pitch: 0.8424, l_shoulder_roll: 0.2475, l_elbow: 1.7723, r_shoulder_pitch: 1.5938, r_shoulder_roll: 0.2, r_elbow: 0.8156, l_hip_yaw: 0.2096, l_hip_roll: -0.0484,
    l_hip_pitch: 0.5399, l_knee: 0.6592, l_ankle_pitch: 0.1981, l_ankle_roll: 0.0435, r_hip_yaw: 0.2165, r_hip_roll: 0.0397, r_hip_pitch: 0.3665, r_knee: 0.6763, r_ankle_pitch: 0.3886, r_ankle_roll: -0.0449}
- beat: 5.875
  pose: {head_pan: -0.0794, head_tilt: -0.1891, l_shoulder_pitch: 0.8408, l_shoulder_roll: 0.2541, l_elbow: 1.7722, r_shoulder_pitch: 1.5897, r_shoulder_roll: 0.2, r_elbow: 0.8167, l_hip_yaw: 0.1821, l_hip_roll: -0.047,
    l_hip_pitch: 0.5329, l_knee: 0.6609, l_ankle_pitch: 0.1986, l_ankle_roll: 0.0429, r_hip_yaw: 0.1885, r_hip_roll: 0.0433, r_hip_pitch: 0.351, r_knee: 0.6805, r_ankle_pitch: 0.4, r_ankle_roll: -0.0476}
- beat: 6
  pose: {head_pan: -0.0794, head_tilt: -0.1919, l_shoulder_pitch: 0.8375, l_shoulder_roll: 0.2585, l_elbow: 1.7711, r_shoulder_pitch: 1.5835, r_shoulder_roll: 0.2, r_elbow: 0.8161, l_hip_yaw: 0.1614, l_hip_roll: -0.0398,
    l_hip_pitch: 0.5297, l_knee: 0.6673, l_ankle_pitch: 0.2014, l_ankle_roll: 0.0403, r_hip_yaw: 0.1672, r_hip_roll: 0.052, r_hip_pitch: 0.3362, r_knee: 0.6789, r_ankle_pitch: 0.4066, r_ankle_roll: -0.0516}
- beat: 6.125
  pose: {head_pan: -0.0784, head_tilt: -0.1941, l_shoulder_pitch: 0.835, l_shoulder_roll: 0.2612, l_elbow: 1.7714, r_shoulder_pitch: 1.5799, r_shoulder_roll: 0.2, r_elbow: 0.8145, l_hip_yaw: 0.1475, l_hip_roll: -0.0334,
    l_hip_pitch: 0.5288, l_knee: 0.6726, l_ankle_pitch: 0.2036, l_ankle_roll: 0.038, r_hip_yaw: 0.153, r_hip_roll: 0.0592, r_hip_pitch: 0.3262, r_knee: 0.6763, r_ankle_pitch: 0.41, r_ankle_roll: -0.0548}
- beat: 6.25
  pose: {head_pan: -0.0765, head_tilt: -0.1943, l_shoulder_pitch: 0.8311, l_shoulder_roll: 0.2621, l_elbow: 1.7741, r_shoulder_pitch: 1.5776, r_shoulder_roll: 0.2, r_elbow: 0.815, l_hip_yaw: 0.1403, l_hip_roll: -0.0333,
    l_hip_pitch: 0.5269, l_knee: 0.6732, l_ankle_pitch: 0.2039, l_ankle_roll: 0.0379, r_hip_yaw: 0.1456, r_hip_roll: 0.0598, r_hip_pitch: 0.3219, r_knee: 0.6773, r_ankle_pitch: 0.413, r_ankle_roll: -0.0553}
- beat: 6.375
  pose: {head_pan: -0.0755, head_tilt: -0.1933, l_shoulder_pitch: 0.8271, l_shoulder_roll: 0.2614, l_elbow: 1.7763, r_shoulder_pitch: 1.5764, r_shoulder_roll: 0.2, r_elbow: 0.8168, l_hip_yaw: 0.1382, l_hip_roll: -0.0385,
    l_hip_pitch: 0.5231, l_knee: 0.6702, l_ankle_pitch: 0.2031, l_ankle_roll: 0.0397, r_hip_yaw: 0.1435, r_hip_roll: 0.0548, r_hip_pitch: 0.3211, r_knee: 0.6815, r_ankle_pitch: 0.4164, r_ankle_roll: -0.0537}
- beat: 6.5
  pose: {head_pan: -0.0764, head_tilt: -0.1918, l_shoulder_pitch: 0.8267, l_shoulder_roll: 0.2589, l_elbow: 1.7752, r_shoulder_pitch: 1.5796, r_shoulder_roll: 0.2, r_elbow: 0.8154, l_hip_yaw: 0.1397, l_hip_roll: -0.0462,
    l_hip_pitch: 0.5174, l_knee: 0.6658, l_ankle_pitch: 0.2023, l_ankle_roll: 0.0424, r_hip_yaw: 0.1447, r_hip_roll: 0.047, r_hip_pitch: 0.3213, r_knee: 0.6876, r_ankle_pitch: 0.4203, r_ankle_roll: -0.0509}
- beat: 6.625
  pose: {head_pan: -0.0782, head_tilt: -0.1898, l_shoulder_pitch: 0.8307, l_shoulder_roll: 0.255, l_elbow: 1.7729, r_shoulder_pitch: 1.587, r_shoulder_roll: 0.2, r_elbow: 0.8136, l_hip_yaw: 0.1424, l_hip_roll: -0.0542,
    l_hip_pitch: 0.5114, l_knee: 0.6615, l_ankle_pitch: 0.202, l_ankle_roll: 0.0452, r_hip_yaw: 0.1472, r_hip_roll: 0.0389, r_hip_pitch: 0.3215, r_knee: 0.6938, r_ankle_pitch: 0.4241, r_ankle_roll: -0.0479}
- beat: 6.75
  pose: {head_pan: -0.08, head_tilt: -0.1873, l_shoulder_pitch: 0.8381, l_shoulder_roll: 0.2516, l_elbow: 1.7718, r_shoulder_pitch: 1.5965, r_shoulder_roll: 0.2, r_elbow: 0.815, l_hip_yaw: 0.1451, l_hip_roll: -0.0613,
    l_hip_pitch: 0.5066, l_knee: 0.6575, l_ankle_pitch: 0.2013, l_ankle_roll: 0.0478, r_hip_yaw: 0.1498, r_hip_roll: 0.0316, r_hip_pitch: 0.3225, r_knee: 0.6993, r_ankle_pitch: 0.4271, r_ankle_roll: -0.0452}
- beat: 6.875
  pose: {head_pan: -0.0813, head_tilt: -0.1855, l_shoulder_pitch: 0.8458, l_shoulder_roll: 0.2516, l_elbow: 1.7711, r_shoulder_pitch: 1.6048, r_shoulder_roll: 0.2, r_elbow: 0.8167, l_hip_yaw: 0.1476, l_hip_roll: -0.0663,
    l_hip_pitch: 0.5033, l_knee: 0.6546, l_ankle_pitch: 0.2009, l_ankle_roll: 0.0495, r_hip_yaw: 0.1522, r_hip_roll: 0.0264, r_hip_pitch: 0.3235, r_knee: 0.7031, r_ankle_pitch: 0.429, r_ankle_roll: -0.0433}
- beat: 7
  pose: {head_pan: -0.0822, head_tilt: -0.1858, l_shoulder_pitch: 0.8503, l_shoulder_roll: 0.2557, l_elbow: 1.7686, r_shoulder_pitch: 1.6066, r_shoulder_roll: 0.2, r_elbow: 0.8161, l_hip_yaw: 0.1505, l_hip_roll: -0.0653,
    l_hip_pitch: 0.5001, l_knee: 0.6569, l_ankle_pitch: 0.2037, l_ankle_roll: 0.0491, r_hip_yaw: 0.1548, r_hip_roll: 0.0273, r_hip_pitch: 0.32, r_knee: 0.7028, r_ankle_pitch: 0.4297, r_ankle_roll: -0.0436}
- beat: 7.125
  pose: {head_pan: -0.0829, head_tilt: -0.187, l_shoulder_pitch: 0.8498, l_shoulder_roll: 0.2603, l_elbow: 1.7654, r_shoulder_pitch: 1.6019, r_shoulder_roll: 0.2, r_elbow: 0.8158, l_hip_yaw: 0.1543, l_hip_roll: -0.0585,
    l_hip_pitch: 0.496, l_knee: 0.6645, l_ankle_pitch: 0.2105, l_ankle_roll: 0.0467, r_hip_yaw: 0.1582, r_hip_roll: 0.034, r_hip_pitch: 0.3111, r_knee: 0.6987, r_ankle_pitch: 0.4296, r_ankle_roll: -0.0458}
- beat: 7.25
  pose: {head_pan: -0.0833, head_tilt: -0.1877, l_shoulder_pitch: 0.844, l_shoulder_roll: 0.2624, l_elbow: 1.7636, r_shoulder_pitch: 1.5942, r_shoulder_roll: 0.2, r_elbow: 0.8162, l_hip_yaw: 0.159, l_hip_roll: -0.0477,
    l_hip_pitch: 0.4917, l_knee: 0.6756, l_ankle_pitch: 0.2197, l_ankle_roll: 0.043, r_hip_yaw: 0.1623, r_hip_roll: 0.0446, r_hip_pitch: 0.2992, r_knee: 0.692, r_ankle_pitch: 0.4286, r_ankle_roll: -0.0494}
- beat: 7.375
  pose: {head_pan: -0.0835, head_tilt: -0.1878, l_shoulder_pitch: 0.8384, l_shoulder_roll: 0.2616, l_elbow: 1.7617, r_shoulder_pitch: 1.5888, r_shoulder_roll: 0.2, r_elbow: 0.8153, l_hip_yaw: 0.163, l_hip_roll: -0.0376,
    l_hip_pitch: 0.4893, l_knee: 0.6854, l_ankle_pitch: 0.2274, l_ankle_roll: 0.0395, r_hip_yaw: 0.1659, r_hip_roll: 0.0545, r_hip_pitch: 0.2899, r_knee: 0.6856, r_ankle_pitch: 0.427, r_ankle_roll: -0.0526}
- beat: 7.5
  pose: {head_pan: -0.0839, head_tilt: -0.188, l_shoulder_pitch: 0.8373, l_shoulder_roll: 0.2578, l_elbow: 1.7573, r_shoulder_pitch: 1.5863, r_shoulder_roll: 0.2, r_elbow: 0.8152, l_hip_yaw: 0.1652, l_hip_roll: -0.0308,
    l_hip_pitch: 0.4904, l_knee: 0.691, l_ankle_pitch: 0.2309, l_ankle_roll: 0.0372, r_hip_yaw: 0.168, r_hip_roll: 0.0611, r_hip_pitch: 0.2865, r_knee: 0.6809, r_ankle_pitch: 0.4247, r_ankle_roll: -0.0548}
- beat: 7.625
  pose: {head_pan: -0.0842, head_tilt: -0.1879, l_shoulder_pitch: 0.8409, l_shoulder_roll: 0.2535, l_elbow: 1.7511, r_shoulder_pitch: 1.5851, r_shoulder_roll: 0.2, r_elbow: 0.8163, l_hip_yaw: 0.1663, l_hip_roll: -0.0263,
    l_hip_pitch: 0.4956, l_knee: 0.693, l_ankle_pitch: 0.2304, l_ankle_roll: 0.0357, r_hip_yaw: 0.1693, r_hip_roll: 0.0656, r_hip_pitch: 0.289, r_knee: 0.6769, r_ankle_pitch: 0.421, r_ankle_roll: -0.0562}
- beat: 7.75
  pose: {head_pan: -0.0838, head_tilt: -0.1868, l_shoulder_pitch: 0.8478, l_shoulder_roll: 0.2496, l_elbow: 1.7451, r_shoulder_pitch: 1.5875, r_shoulder_roll: 0.2, r_elbow: 0.8146, l_hip_yaw: 0.1668, l_hip_roll: -0.0226,
    l_hip_pitch: 0.5052, l_knee: 0.6925, l_ankle_pitch: 0.2268, l_ankle_roll: 0.0345, r_hip_yaw: 0.1704, r_hip_roll: 0.0691, r_hip_pitch: 0.297, r_knee: 0.6726, r_ankle_pitch: 0.4152, r_ankle_roll: -0.0573}
- beat: 7.875
  pose: {head_pan: -0.0833, head_tilt: -0.1846, l_shoulder_pitch: 0.856, l_shoulder_roll: 0.2426, l_elbow: 1.7408, r_shoulder_pitch: 1.5956, r_shoulder_roll: 0.2, r_elbow: 0.8091, l_hip_yaw: 0.1668, l_hip_roll: -0.0183,
    l_hip_pitch: 0.5181, l_knee: 0.6914, l_ankle_pitch: 0.2215, l_ankle_roll: 0.033, r_hip_yaw: 0.1713, r_hip_roll: 0.0733, r_hip_pitch: 0.3079, r_knee: 0.6673, r_ankle_pitch: 0.4078, r_ankle_roll: -0.0587}
- beat: 8
  pose: {head_pan: -0.0839, head_tilt: -0.1806, l_shoulder_pitch: 0.8629, l_shoulder_roll: 0.2261, l_elbow: 1.7378, r_shoulder_pitch: 1.6063, r_shoulder_roll: 0.2, r_elbow: 0.802, l_hip_yaw: 0.165, l_hip_roll: -0.0123,
    l_hip_pitch: 0.5333, l_knee: 0.6909, l_ankle_pitch: 0.2156, l_ankle_roll: 0.0312, r_hip_yaw: 0.1704, r_hip_roll: 0.0792, r_hip_pitch: 0.3193, r_knee: 0.6606, r_ankle_pitch: 0.3995, r_ankle_roll: -0.0605}
- beat: 8.125
  pose: {head_pan: -0.0857, head_tilt: -0.174, l_shoulder_pitch: 0.8612, l_shoulder_roll: 0.198, l_elbow: 1.7352, r_shoulder_pitch: 1.6095, r_shoulder_roll: 0.2, r_elbow: 0.7957, l_hip_yaw: 0.16, l_hip_roll: -0.0051,
    l_hip_pitch: 0.5503, l_knee: 0.6908, l_ankle_pitch: 0.209, l_ankle_roll: 0.029, r_hip_yaw: 0.1663, r_hip_roll: 0.0865, r_hip_pitch: 0.3307, r_knee: 0.6529, r_ankle_pitch: 0.391, r_ankle_roll: -0.0628}
- beat: 8.25
  pose: {head_pan: -0.0884, head_tilt: -0.1658, l_shoulder_pitch: 0.8423, l_shoulder_roll: 0.1629, l_elbow: 1.7305, r_shoulder_pitch: 1.5934, r_shoulder_roll: 0.2, r_elbow: 0.7911, l_hip_yaw: 0.1496, l_hip_roll: 0.0043,
    l_hip_pitch: 0.5692, l_knee: 0.6915, l_ankle_pitch: 0.2018, l_ankle_roll: 0.0261, r_hip_yaw: 0.157, r_hip_roll: 0.0961, r_hip_pitch: 0.341, r_knee: 0.6443, r_ankle_pitch: 0.3831, r_ankle_roll: -0.066}
- beat: 8.375
  pose: {head_pan: -0.0913, head_tilt: -0.1579, l_shoulder_pitch: 0.8032, l_shoulder_roll: 0.1305, l_elbow: 1.719, r_shoulder_pitch: 1.5513, r_shoulder_roll: 0.2, r_elbow: 0.7861, l_hip_yaw: 0.1306, l_hip_roll: 0.0191,
    l_hip_pitch: 0.5902, l_knee: 0.6953, l_ankle_pitch: 0.1948, l_ankle_roll: 0.0213, r_hip_yaw: 0.1389, r_hip_roll: 0.1114, r_hip_pitch: 0.3475, r_knee: 0.6335, r_ankle_pitch: 0.3762, r_ankle_roll: -0.0715}
- beat: 8.5
  pose: {head_pan: -0.0928, head_tilt: -0.15, l_shoulder_pitch: 0.7494, l_shoulder_roll: 0.1105, l_elbow: 1.7005, r_shoulder_pitch: 1.4875, r_shoulder_roll: 0.2, r_elbow: 0.7766, l_hip_yaw: 0.1021, l_hip_roll: 0.041,
    l_hip_pitch: 0.6141, l_knee: 0.7031, l_ankle_pitch: 0.1883, l_ankle_roll: 0.0136, r_hip_yaw: 0.1115, r_hip_roll: 0.1338, r_hip_pitch: 0.3499, r_knee: 0.62, r_ankle_pitch: 0.3703, r_ankle_roll: -0.0797}
- beat: 8.625
  pose: {head_pan: -0.0924, head_tilt: -0.1411, l_shoulder_pitch: 0.6859, l_shoulder_roll: 0.1074, l_elbow: 1.6783, r_shoulder_pitch: 1.4083, r_shoulder_roll: 0.2, r_elbow: 0.7612, l_hip_yaw: 0.0656, l_hip_roll: 0.07,
    l_hip_pitch: 0.6426, l_knee: 0.7133, l_ankle_pitch: 0.181, l_ankle_roll: 0.0029, r_hip_yaw: 0.076, r_hip_roll: 0.1628, r_hip_pitch: 0.351, r_knee: 0.6041, r_ankle_pitch: 0.3646, r_ankle_roll: -0.0905}
- beat: 8.75
  pose: {head_pan: -0.0916, head_tilt: -0.1319, l_shoulder_pitch: 0.6204, l_shoulder_roll: 0.1154, l_elbow: 1.6561, r_shoulder_pitch: 1.3257, r_shoulder_roll: 0.2, r_elbow: 0.7406, l_hip_yaw: 0.026, l_hip_roll: 0.1034,
    l_hip_pitch: 0.6755, l_knee: 0.7235, l_ankle_pitch: 0.172, l_ankle_roll: -0.0097, r_hip_yaw: 0.0377, r_hip_roll: 0.1955, r_hip_pitch: 0.3544, r_knee: 0.5869, r_ankle_pitch: 0.3583, r_ankle_roll: -0.1025}
- beat: 8.875
  pose: {head_pan: -0.0911, head_tilt: -0.123, l_shoulder_pitch: 0.5595, l_shoulder_roll: 0.1273, l_elbow: 1.6358, r_shoulder_pitch: 1.2513, r_shoulder_roll: 0.2, r_elbow: 0.7187, l_hip_yaw: -0.0122, l_hip_roll: 0.1363,
    l_hip_pitch: 0.7091, l_knee: 0.7301, l_ankle_pitch: 0.1608, l_ankle_roll: -0.0223, r_hip_yaw: 0.0009, r_hip_roll: 0.2268, r_hip_pitch: 0.3615, r_knee: 0.5714, r_ankle_pitch: 0.3522, r_ankle_roll: -0.1137}
- beat: 9
  pose: {head_pan: -0.0913, head_tilt: -0.1152, l_shoulder_pitch: 0.5047, l_shoulder_roll: 0.135, l_elbow: 1.618, r_shoulder_pitch: 1.1865, r_shoulder_roll: 0.2, r_elbow: 0.7031, l_hip_yaw: -0.0461, l_hip_roll: 0.1628,
    l_hip_pitch: 0.7377, l_knee: 0.7312, l_ankle_pitch: 0.1486, l_ankle_roll: -0.0325, r_hip_yaw: -0.0318, r_hip_roll: 0.2515, r_hip_pitch: 0.3702, r_knee: 0.5603, r_ankle_pitch: 0.3481, r_ankle_roll: -0.1223}
- beat: 9.125
  pose: {head_pan: -0.0923, head_tilt: -0.1097, l_shoulder_pitch: 0.4593, l_shoulder_roll: 0.1332, l_elbow: 1.5993, r_shoulder_pitch: 1.1306, r_shoulder_roll: 0.2, r_elbow: 0.6962, l_hip_yaw: -0.0741, l_hip_roll: 0.1789,
    l_hip_pitch: 0.7563, l_knee: 0.727, l_ankle_pitch: 0.1371, l_ankle_roll: -0.0389, r_hip_yaw: -0.059, r_hip_roll: 0.266, r_hip_pitch: 0.3774, r_knee: 0.5552, r_ankle_pitch: 0.3476, r_ankle_roll: -0.1272}
- beat: 9.25
  pose: {head_pan: -0.0939, head_tilt: -0.1054, l_shoulder_pitch: 0.4232, l_shoulder_roll: 0.1258, l_elbow: 1.5771, r_shoulder_pitch: 1.082, r_shoulder_roll: 0.2, r_elbow: 0.6907, l_hip_yaw: -0.0977, l_hip_roll: 0.1877,
    l_hip_pitch: 0.7668, l_knee: 0.7207, l_ankle_pitch: 0.1276, l_ankle_roll: -0.0424, r_hip_yaw: -0.082, r_hip_roll: 0.2735, r_hip_pitch: 0.3817, r_knee: 0.5541, r_ankle_pitch: 0.3497, r_ankle_roll: -0.1296}
- beat: 9.375
  pose: {head_pan: -0.0958, head_tilt: -0.1006, l_shoulder_pitch: 0.3976, l_shoulder_roll: 0.1174, l_elbow: 1.5541, r_shoulder_pitch: 1.0452, r_shoulder_roll: 0.2, r_elbow: 0.6829, l_hip_yaw: -0.1138, l_hip_roll: 0.1888,
    l_hip_pitch: 0.7699, l_knee: 0.7136, l_ankle_pitch: 0.1209, l_ankle_roll: -0.043, r_hip_yaw: -0.0979, r_hip_roll: 0.2741, r_hip_pitch: 0.3838, r_knee: 0.5561, r_ankle_pitch: 0.3532, r_ankle_roll: -0.1296}
- beat: 9.5
  pose: {head_pan: -0.0978, head_tilt: -0.095, l_shoulder_pitch: 0.3801, l_shoulder_roll: 0.1106, l_elbow: 1.536, r_shoulder_pitch: 1.0201, r_shoulder_roll: 0.2, r_elbow: 0.675, l_hip_yaw: -0.1224, l_hip_roll: 0.1847,
    l_hip_pitch: 0.7697, l_knee: 0.7053, l_ankle_pitch: 0.1152, l_ankle_roll: -0.0416, r_hip_yaw: -0.1063, r_hip_roll: 0.2699, r_hip_pitch: 0.3869, r_knee: 0.5597, r_ankle_pitch: 0.3561, r_ankle_roll: -0.1282}
- beat: 9.625
  pose: {head_pan: -0.0991, head_tilt: -0.0899, l_shoulder_pitch: 0.3725, l_shoulder_roll: 0.1047, l_elbow: 1.5257, r_shoulder_pitch: 1.01, r_shoulder_roll: 0.2, r_elbow: 0.6707, l_hip_yaw: -0.1233, l_hip_roll: 0.1746,
    l_hip_pitch: 0.7669, l_knee: 0.6946, l_ankle_pitch: 0.1096, l_ankle_roll: -0.0378, r_hip_yaw: -0.107, r_hip_roll: 0.2603, r_hip_pitch: 0.3929, r_knee: 0.5656, r_ankle_pitch: 0.3581, r_ankle_roll: -0.125}
- beat: 9.75
  pose: {head_pan: -0.0995, head_tilt: -0.0874, l_shoulder_pitch: 0.3731, l_shoulder_roll: 0.0987, l_elbow: 1.521, r_shoulder_pitch: 1.0108, r_shoulder_roll: 0.2, r_elbow: 0.6692, l_hip_yaw: -0.1198, l_hip_roll: 0.16,
    l_hip_pitch: 0.7613, l_knee: 0.6826, l_ankle_pitch: 0.1043, l_ankle_roll: -0.0324, r_hip_yaw: -0.1032, r_hip_roll: 0.2467, r_hip_pitch: 0.3995, r_knee: 0.5734, r_ankle_pitch: 0.3603, r_ankle_roll: -0.1206}
- beat: 9.875
  pose: {head_pan: -0.0999, head_tilt: -0.0891, l_shoulder_pitch: 0.3807, l_shoulder_roll: 0.0936, l_elbow: 1.5202, r_shoulder_pitch: 1.0203, r_shoulder_roll: 0.2, r_elbow: 0.6685, l_hip_yaw: -0.1142, l_hip_roll: 0.1439,
    l_hip_pitch: 0.7528, l_knee: 0.6723, l_ankle_pitch: 0.1012, l_ankle_roll: -0.0264, r_hip_yaw: -0.0976, r_hip_roll: 0.2317, r_hip_pitch: 0.4036, r_knee: 0.5819, r_ankle_pitch: 0.3632, r_ankle_roll: -0.1158}
- beat: 10
  pose: {head_pan: -0.1008, head_tilt: -0.0937, l_shoulder_pitch: 0.3942, l_shoulder_roll: 0.0899, l_elbow: 1.5204, r_shoulder_pitch: 1.0364, r_shoulder_roll: 0.2, r_elbow: 0.6687, l_hip_yaw: -0.1094, l_hip_roll: 0.1313,
    l_hip_pitch: 0.7444, l_knee: 0.6662, l_ankle_pitch: 0.1004, l_ankle_roll: -0.0218, r_hip_yaw: -0.093, r_hip_roll: 0.2201, r_hip_pitch: 0.4041, r_knee: 0.5887, r_ankle_pitch: 0.3661, r_ankle_roll: -0.112}
- beat: 10.125
  pose: {head_pan: -0.1032, head_tilt: -0.0986, l_shoulder_pitch: 0.414, l_shoulder_roll: 0.0874, l_elbow: 1.5197, r_shoulder_pitch: 1.0576, r_shoulder_roll: 0.2, r_elbow: 0.67, l_hip_yaw: -0.1089, l_hip_roll: 0.1274,
    l_hip_pitch: 0.7396, l_knee: 0.6659, l_ankle_pitch: 0.1014, l_ankle_roll: -0.0205, r_hip_yaw: -0.0928, r_hip_roll: 0.2165, r_hip_pitch: 0.4013, r_knee: 0.5913, r_ankle_pitch: 0.3679, r_ankle_roll: -0.111}
- beat: 10.25
  pose: {head_pan: -0.1071, head_tilt: -0.1027, l_shoulder_pitch: 0.4374, l_shoulder_roll: 0.0851, l_elbow: 1.5187, r_shoulder_pitch: 1.0798, r_shoulder_roll: 0.2, r_elbow: 0.6716, l_hip_yaw: -0.1136, l_hip_roll: 0.1316,
    l_hip_pitch: 0.7392, l_knee: 0.6694, l_ankle_pitch: 0.1027, l_ankle_roll: -0.0222, r_hip_yaw: -0.0977, r_hip_roll: 0.2204, r_hip_pitch: 0.3966, r_knee: 0.5901, r_ankle_pitch: 0.3688, r_ankle_roll: -0.1123}
- beat: 10.375
  pose: {head_pan: -0.1118, head_tilt: -0.1073, l_shoulder_pitch: 0.458, l_shoulder_roll: 0.0807, l_elbow: 1.5204, r_shoulder_pitch: 1.0986, r_shoulder_roll: 0.2, r_elbow: 0.675, l_hip_yaw: -0.1224, l_hip_roll: 0.1367,
    l_hip_pitch: 0.7388, l_knee: 0.6726, l_ankle_pitch: 0.1034, l_ankle_roll: -0.0243, r_hip_yaw: -0.1069, r_hip_roll: 0.2249, r_hip_pitch: 0.3909, r_knee: 0.5893, r_ankle_pitch: 0.3708, r_ankle_roll: -0.1138}
- beat: 10.5
  pose: {head_pan: -0.116, head_tilt: -0.1158, l_shoulder_pitch: 0.4715, l_shoulder_roll: 0.0749, l_elbow: 1.5266, r_shoulder_pitch: 1.1151, r_shoulder_roll: 0.2, r_elbow: 0.6808, l_hip_yaw: -0.1332, l_hip_roll: 0.1336,
    l_hip_pitch: 0.7314, l_knee: 0.6728, l_ankle_pitch: 0.1045, l_ankle_roll: -0.0236, r_hip_yaw: -0.1184, r_hip_roll: 0.2217, r_hip_pitch: 0.3819, r_knee: 0.5935, r_ankle_pitch: 0.3773, r_ankle_roll: -0.1129}
- beat: 10.625
  pose: {head_pan: -0.1178, head_tilt: -0.1293, l_shoulder_pitch: 0.4859, l_shoulder_roll: 0.0745, l_elbow: 1.5366, r_shoulder_pitch: 1.1377, r_shoulder_roll: 0.2, r_elbow: 0.6855, l_hip_yaw: -0.1447, l_hip_roll: 0.1181,
    l_hip_pitch: 0.7119, l_knee: 0.6705, l_ankle_pitch: 0.1082, l_ankle_roll: -0.0186, r_hip_yaw: -0.1311, r_hip_roll: 0.2066, r_hip_pitch: 0.3663, r_knee: 0.6051, r_ankle_pitch: 0.3906, r_ankle_roll: -0.1081}
- beat: 10.75
  pose: {head_pan: -0.1162, head_tilt: -0.1464, l_shoulder_pitch: 0.5146, l_shoulder_roll: 0.0866, l_elbow: 1.5523, r_shoulder_pitch: 1.1781, r_shoulder_roll: 0.2, r_elbow: 0.6886, l_hip_yaw: -0.1537, l_hip_roll: 0.0903,
    l_hip_pitch: 0.6799, l_knee: 0.667, l_ankle_pitch: 0.1155, l_ankle_roll: -0.0095, r_hip_yaw: -0.142, r_hip_roll: 0.1798, r_hip_pitch: 0.3435, r_knee: 0.6235, r_ankle_pitch: 0.4101, r_ankle_roll: -0.0997}
- beat: 10.875
  pose: {head_pan: -0.1119, head_tilt: -0.1632, l_shoulder_pitch: 0.5609, l_shoulder_roll: 0.1097, l_elbow: 1.5757, r_shoulder_pitch: 1.2379, r_shoulder_roll: 0.2, r_elbow: 0.6944, l_hip_yaw: -0.1561, l_hip_roll: 0.0556,
    l_hip_pitch: 0.6407, l_knee: 0.6643, l_ankle_pitch: 0.1265, l_ankle_roll: 0.0021, r_hip_yaw: -0.1466, r_hip_roll: 0.1465, r_hip_pitch: 0.3168, r_knee: 0.6449, r_ankle_pitch: 0.4321, r_ankle_roll: -0.0893}
- beat: 11
  pose: {head_pan: -0.1066, head_tilt: -0.1763, l_shoulder_pitch: 0.6189, l_shoulder_roll: 0.1366, l_elbow: 1.6043, r_shoulder_pitch: 1.3104, r_shoulder_roll: 0.2, r_elbow: 0.7035, l_hip_yaw: -0.1484, l_hip_roll: 0.0192,
    l_hip_pitch: 0.5987, l_knee: 0.6641, l_ankle_pitch: 0.1412, l_ankle_roll: 0.0146, r_hip_yaw: -0.1413, r_hip_roll: 0.1117, r_hip_pitch: 0.2887, r_knee: 0.6659, r_ankle_pitch: 0.4535, r_ankle_roll: -0.0782}
- beat: 11.125
  pose: {head_pan: -0.1026, head_tilt: -0.1851, l_shoulder_pitch: 0.6719, l_shoulder_roll: 0.1588, l_elbow: 1.632, r_shoulder_pitch: 1.3788, r_shoulder_roll: 0.2, r_elbow: 0.7117, l_hip_yaw: -0.1313, l_hip_roll: -0.0132,
    l_hip_pitch: 0.5576, l_knee: 0.6669, l_ankle_pitch: 0.1586, l_ankle_roll: 0.0261, r_hip_yaw: -0.1266, r_hip_roll: 0.0808, r_hip_pitch: 0.2613, r_knee: 0.6836, r_ankle_pitch: 0.4719, r_ankle_roll: -0.0681}
- beat: 11.25
  pose: {head_pan: -0.1015, head_tilt: -0.1894, l_shoulder_pitch: 0.7043, l_shoulder_roll: 0.1699, l_elbow: 1.6527, r_shoulder_pitch: 1.4256, r_shoulder_roll: 0.2, r_elbow: 0.7179, l_hip_yaw: -0.1048, l_hip_roll: -0.0361,
    l_hip_pitch: 0.5211, l_knee: 0.6741, l_ankle_pitch: 0.1786, l_ankle_roll: 0.0348, r_hip_yaw: -0.1024, r_hip_roll: 0.0593, r_hip_pitch: 0.2359, r_knee: 0.6951, r_ankle_pitch: 0.4848, r_ankle_roll: -0.0606}
- beat: 11.375
  pose: {head_pan: -0.1031, head_tilt: -0.1905, l_shoulder_pitch: 0.7189, l_shoulder_roll: 0.1722, l_elbow: 1.6634, r_shoulder_pitch: 1.4495, r_shoulder_roll: 0.2, r_elbow: 0.7238, l_hip_yaw: -0.0745, l_hip_roll: -0.0483,
    l_hip_pitch: 0.492, l_knee: 0.6841, l_ankle_pitch: 0.1983, l_ankle_roll: 0.04, r_hip_yaw: -0.0739, r_hip_roll: 0.0482, r_hip_pitch: 0.2148, r_knee: 0.7002, r_ankle_pitch: 0.4917, r_ankle_roll: -0.0565}
- beat: 11.5
  pose: {head_pan: -0.1068, head_tilt: -0.1885, l_shoulder_pitch: 0.7233, l_shoulder_roll: 0.1695, l_elbow: 1.6612, r_shoulder_pitch: 1.4546, r_shoulder_roll: 0.2, r_elbow: 0.7286, l_hip_yaw: -0.0452, l_hip_roll: -0.0466,
    l_hip_pitch: 0.4783, l_knee: 0.6945, l_ankle_pitch: 0.213, l_ankle_roll: 0.0404, r_hip_yaw: -0.0455, r_hip_roll: 0.0505, r_hip_pitch: 0.2048, r_knee: 0.6976, r_ankle_pitch: 0.4896, r_ankle_roll: -0.0567}
- beat: 11.625
  pose: {head_pan: -0.1105, head_tilt: -0.1846, l_shoulder_pitch: 0.7312, l_shoulder_roll: 0.1673, l_elbow: 1.6529, r_shoulder_pitch: 1.459, r_shoulder_roll: 0.2, r_elbow: 0.733, l_hip_yaw: -0.0196, l_hip_roll: -0.0358,
    l_hip_pitch: 0.4807, l_knee: 0.7021, l_ankle_pitch: 0.2199, l_ankle_roll: 0.0374, r_hip_yaw: -0.0197, r_hip_roll: 0.0616, r_hip_pitch: 0.2086, r_knee: 0.6896, r_ankle_pitch: 0.4795, r_ankle_roll: -0.06}
- beat: 11.75
  pose: {head_pan: -0.1116, head_tilt: -0.1781, l_shoulder_pitch: 0.7487, l_shoulder_roll: 0.1674, l_elbow: 1.646, r_shoulder_pitch: 1.472, r_shoulder_roll: 0.2, r_elbow: 0.7387, l_hip_yaw: 0.0016, l_hip_roll: -0.0218,
    l_hip_pitch: 0.4992, l_knee: 0.7025, l_ankle_pitch: 0.2161, l_ankle_roll: 0.033, r_hip_yaw: 0.0028, r_hip_roll: 0.0754, r_hip_pitch: 0.2297, r_knee: 0.6793, r_ankle_pitch: 0.4625, r_ankle_roll: -0.0642}
- beat: 11.875
  pose: {head_pan: -0.1097, head_tilt: -0.1701, l_shoulder_pitch: 0.7687, l_shoulder_roll: 0.1682, l_elbow: 1.6437, r_shoulder_pitch: 1.4875, r_shoulder_roll: 0.2, r_elbow: 0.7444, l_hip_yaw: 0.021, l_hip_roll: -0.0121,
    l_hip_pitch: 0.5226, l_knee: 0.6964, l_ankle_pitch: 0.2062, l_ankle_roll: 0.0301, r_hip_yaw: 0.0242, r_hip_roll: 0.0847, r_hip_pitch: 0.2595, r_knee: 0.6713, r_ankle_pitch: 0.4443, r_ankle_roll: -0.0668}
- beat: 12
  pose: {head_pan: -0.1062, head_tilt: -0.1643, l_shoulder_pitch: 0.7797, l_shoulder_roll: 0.1679, l_elbow: 1.6442, r_shoulder_pitch: 1.4939, r_shoulder_roll: 0.2, r_elbow: 0.7482, l_hip_yaw: 0.0404, l_hip_roll: -0.009,
    l_hip_pitch: 0.541, l_knee: 0.6879, l_ankle_pitch: 0.1965, l_ankle_roll: 0.0294, r_hip_yaw: 0.0452, r_hip_roll: 0.0873, r_hip_pitch: 0.2873, r_knee: 0.667, r_ankle_pitch: 0.4295, r_ankle_roll: -0.0671}
- beat: 12.125
  pose: {head_pan: -0.1029, head_tilt: -0.1625, l_shoulder_pitch: 0.777, l_shoulder_roll: 0.1662, l_elbow: 1.6433, r_shoulder_pitch: 1.4879, r_shoulder_roll: 0.2, r_elbow: 0.749, l_hip_yaw: 0.0606, l_hip_roll: -0.0093,
    l_hip_pitch: 0.5499, l_knee: 0.6826, l_ankle_pitch: 0.1922, l_ankle_roll: 0.0299, r_hip_yaw: 0.0663, r_hip_roll: 0.0865, r_hip_pitch: 0.3053, r_knee: 0.665, r_ankle_pitch: 0.4195, r_ankle_roll: -0.0662}
- beat: 12.25
  pose: {head_pan: -0.1007, head_tilt: -0.1631, l_shoulder_pitch: 0.7657, l_shoulder_roll: 0.1633, l_elbow: 1.6403, r_shoulder_pitch: 1.4752, r_shoulder_roll: 0.2, r_elbow: 0.7468, l_hip_yaw: 0.0824, l_hip_roll: -0.0102,
    l_hip_pitch: 0.5485, l_knee: 0.6831, l_ankle_pitch: 0.1955, l_ankle_roll: 0.0305, r_hip_yaw: 0.0882, r_hip_roll: 0.085, r_hip_pitch: 0.3109, r_knee: 0.664, r_ankle_pitch: 0.4142, r_ankle_roll: -0.0648}
- beat: 12.375
  pose: {head_pan: -0.0992, head_tilt: -0.1632, l_shoulder_pitch: 0.7586, l_shoulder_roll: 0.1605, l_elbow: 1.6376, r_shoulder_pitch: 1.4676, r_shoulder_roll: 0.2, r_elbow: 0.7452, l_hip_yaw: 0.106, l_hip_roll: -0.01,
    l_hip_pitch: 0.5406, l_knee: 0.6881, l_ankle_pitch: 0.2042, l_ankle_roll: 0.0308, r_hip_yaw: 0.1114, r_hip_roll: 0.0844, r_hip_pitch: 0.3083, r_knee: 0.6629, r_ankle_pitch: 0.4115, r_ankle_roll: -0.0637}
- beat: 12.5
  pose: {head_pan: -0.0977, head_tilt: -0.1625, l_shoulder_pitch: 0.7635, l_shoulder_roll: 0.1588, l_elbow: 1.6374, r_shoulder_pitch: 1.4709, r_shoulder_roll: 0.2, r_elbow: 0.7464, l_hip_yaw: 0.1304, l_hip_roll: -0.008,
    l_hip_pitch: 0.5298, l_knee: 0.6957, l_ankle_pitch: 0.2156, l_ankle_roll: 0.0304, r_hip_yaw: 0.1351, r_hip_roll: 0.0854, r_hip_pitch: 0.3015, r_knee: 0.6615, r_ankle_pitch: 0.4099, r_ankle_roll: -0.0631}
- beat: 12.625
  pose: {head_pan: -0.0952, head_tilt: -0.1626, l_shoulder_pitch: 0.776, l_shoulder_roll: 0.1584, l_elbow: 1.6408, r_shoulder_pitch: 1.4812, r_shoulder_roll: 0.2, r_elbow: 0.7509, l_hip_yaw: 0.1538, l_hip_roll: -0.0046,
    l_hip_pitch: 0.5181, l_knee: 0.7043, l_ankle_pitch: 0.2279, l_ankle_roll: 0.0294, r_hip_yaw: 0.1577, r_hip_roll: 0.0876, r_hip_pitch: 0.2929, r_knee: 0.6601, r_ankle_pitch: 0.4091, r_ankle_roll: -0.0629}
- beat: 12.75
  pose: {head_pan: -0.0919, head_tilt: -0.1633, l_shoulder_pitch: 0.7886, l_shoulder_roll: 0.1582, l_elbow: 1.6473, r_shoulder_pitch: 1.4912, r_shoulder_roll: 0.2, r_elbow: 0.7578, l_hip_yaw: 0.1731, l_hip_roll: -0.001,
    l_hip_pitch: 0.5073, l_knee: 0.7121, l_ankle_pitch: 0.2389, l_ankle_roll: 0.0283, r_hip_yaw: 0.1763, r_hip_roll: 0.0901, r_hip_pitch: 0.2843, r_knee: 0.659, r_ankle_pitch: 0.409, r_ankle_roll: -0.0629}
- beat: 12.875
  pose: {head_pan: -0.0883, head_tilt: -0.1627, l_shoulder_pitch: 0.7977, l_shoulder_roll: 0.1555, l_elbow: 1.6549, r_shoulder_pitch: 1.4972, r_shoulder_roll: 0.2, r_elbow: 0.7672, l_hip_yaw: 0.1841, l_hip_roll: 0.0014,
    l_hip_pitch: 0.5005, l_knee: 0.7169, l_ankle_pitch: 0.2457, l_ankle_roll: 0.0275, r_hip_yaw: 0.1868, r_hip_roll: 0.0918, r_hip_pitch: 0.2786, r_knee: 0.6585, r_ankle_pitch: 0.4093, r_ankle_roll: -0.063}
- beat: 13
  pose: {head_pan: -0.0845, head_tilt: -0.1595, l_shoulder_pitch: 0.801, l_shoulder_roll: 0.1493, l_elbow: 1.6618, r_shoulder_pitch: 1.4962, r_shoulder_roll: 0.2, r_elbow: 0.7763, l_hip_yaw: 0.1847, l_hip_roll: 0.002,
    l_hip_pitch: 0.5016, l_knee: 0.7172, l_ankle_pitch: 0.2457, l_ankle_roll: 0.0274, r_hip_yaw: 0.1874, r_hip_roll: 0.0924, r_hip_pitch: 0.2794, r_knee: 0.6578, r_ankle_pitch: 0.4086, r_ankle_roll: -0.0631}
- beat: 13.125
  pose: {head_pan: -0.0802, head_tilt: -0.1556, l_shoulder_pitch: 0.7912, l_shoulder_roll: 0.1389, l_elbow: 1.6642, r_shoulder_pitch: 1.4816, r_shoulder_roll: 0.2, r_elbow: 0.7787, l_hip_yaw: 0.1731, l_hip_roll: 0.0027,
    l_hip_pitch: 0.5144, l_knee: 0.713, l_ankle_pitch: 0.2372, l_ankle_roll: 0.0272, r_hip_yaw: 0.1766, r_hip_roll: 0.0937, r_hip_pitch: 0.289, r_knee: 0.6552, r_ankle_pitch: 0.405, r_ankle_roll: -0.0639}
- beat: 13.25
  pose: {head_pan: -0.0767, head_tilt: -0.1523, l_shoulder_pitch: 0.7604, l_shoulder_roll: 0.1217, l_elbow: 1.6569, r_shoulder_pitch: 1.4483, r_shoulder_roll: 0.2, r_elbow: 0.7716, l_hip_yaw: 0.1501, l_hip_roll: 0.0049,
    l_hip_pitch: 0.5364, l_knee: 0.7057, l_ankle_pitch: 0.2223, l_ankle_roll: 0.0266, r_hip_yaw: 0.155, r_hip_roll: 0.097, r_hip_pitch: 0.3045, r_knee: 0.651, r_ankle_pitch: 0.3998, r_ankle_roll: -0.0656}
- beat: 13.375
  pose: {head_pan: -0.0748, head_tilt: -0.1462, l_shoulder_pitch: 0.7035, l_shoulder_roll: 0.097, l_elbow: 1.6317, r_shoulder_pitch: 1.3879, r_shoulder_roll: 0.2, r_elbow: 0.7558, l_hip_yaw: 0.1131, l_hip_roll: 0.0087,
    l_hip_pitch: 0.5666, l_knee: 0.6934, l_ankle_pitch: 0.2001, l_ankle_roll: 0.0253, r_hip_yaw: 0.12, r_hip_roll: 0.1021, r_hip_pitch: 0.3256, r_knee: 0.6465, r_ankle_pitch: 0.3946, r_ankle_roll: -0.0684}
- beat: 13.5
  pose: {head_pan: -0.0739, head_tilt: -0.1356, l_shoulder_pitch: 0.6361, l_shoulder_roll: 0.0767, l_elbow: 1.5885, r_shoulder_pitch: 1.3057, r_shoulder_roll: 0.2, r_elbow: 0.7336, l_hip_yaw: 0.0663, l_hip_roll: 0.0162,
    l_hip_pitch: 0.6029, l_knee: 0.6774, l_ankle_pitch: 0.1724, l_ankle_roll: 0.0224, r_hip_yaw: 0.0756, r_hip_roll: 0.1105, r_hip_pitch: 0.351, r_knee: 0.6418, r_ankle_pitch: 0.3894, r_ankle_roll: -0.0725}
- beat: 13.625
  pose: {head_pan: -0.0736, head_tilt: -0.1226, l_shoulder_pitch: 0.5694, l_shoulder_roll: 0.0751, l_elbow: 1.5303, r_shoulder_pitch: 1.2084, r_shoulder_roll: 0.2, r_elbow: 0.7056, l_hip_yaw: 0.0115, l_hip_roll: 0.0342,
    l_hip_pitch: 0.643, l_knee: 0.6632, l_ankle_pitch: 0.1442, l_ankle_roll: 0.0151, r_hip_yaw: 0.0234, r_hip_roll: 0.1285, r_hip_pitch: 0.3745, r_knee: 0.6341, r_ankle_pitch: 0.3845, r_ankle_roll: -0.0799}
- beat: 13.75
  pose: {head_pan: -0.0733, head_tilt: -0.1112, l_shoulder_pitch: 0.5073, l_shoulder_roll: 0.0886, l_elbow: 1.4745, r_shoulder_pitch: 1.1118, r_shoulder_roll: 0.2, r_elbow: 0.6813, l_hip_yaw: -0.047, l_hip_roll: 0.0613,
    l_hip_pitch: 0.6795, l_knee: 0.6551, l_ankle_pitch: 0.1209, l_ankle_roll: 0.0042, r_hip_yaw: -0.0333, r_hip_roll: 0.1543, r_hip_pitch: 0.3883, r_knee: 0.624, r_ankle_pitch: 0.3824, r_ankle_roll: -0.0898}
- beat: 13.875
  pose: {head_pan: -0.072, head_tilt: -0.1035, l_shoulder_pitch: 0.4531, l_shoulder_roll: 0.1084, l_elbow: 1.4382, r_shoulder_pitch: 1.0268, r_shoulder_roll: 0.1998, r_elbow: 0.674, l_hip_yaw: -0.1079,
    l_hip_roll: 0.0914, l_hip_pitch: 0.7057, l_knee: 0.6524, l_ankle_pitch: 0.1047, l_ankle_roll: -0.0083, r_hip_yaw: -0.0933, r_hip_roll: 0.1817, r_hip_pitch: 0.3889, r_knee: 0.6155, r_ankle_pitch: 0.3865,
    r_ankle_roll: -0.0997}
- beat: 14
  pose: {head_pan: -0.0702, head_tilt: -0.0993, l_shoulder_pitch: 0.4079, l_shoulder_roll: 0.125, l_elbow: 1.4199, r_shoulder_pitch: 0.9567, r_shoulder_roll: 0.1989, r_elbow: 0.6817, l_hip_yaw: -0.1678,
    l_hip_roll: 0.1166, l_hip_pitch: 0.7212, l_knee: 0.6506, l_ankle_pitch: 0.0929, l_ankle_roll: -0.0192, r_hip_yaw: -0.1532, r_hip_roll: 0.2032, r_hip_pitch: 0.3813, r_knee: 0.6115, r_ankle_pitch: 0.396,
    r_ankle_roll: -0.1071}
- beat: 14.125
  pose: {head_pan: -0.0692, head_tilt: -0.099, l_shoulder_pitch: 0.375, l_shoulder_roll: 0.1363, l_elbow: 1.4138, r_shoulder_pitch: 0.9056, r_shoulder_roll: 0.1954, r_elbow: 0.6974, l_hip_yaw: -0.2209,
    l_hip_roll: 0.1332, l_hip_pitch: 0.726, l_knee: 0.6499, l_ankle_pitch: 0.0861, l_ankle_roll: -0.0271, r_hip_yaw: -0.2071, r_hip_roll: 0.2159, r_hip_pitch: 0.3675, r_knee: 0.6118, r_ankle_pitch: 0.4089,
    r_ankle_roll: -0.1109}
- beat: 14.25
  pose: {head_pan: -0.0694, head_tilt: -0.1001, l_shoulder_pitch: 0.3528, l_shoulder_roll: 0.1441, l_elbow: 1.4126, r_shoulder_pitch: 0.8702, r_shoulder_roll: 0.1888, r_elbow: 0.7145, l_hip_yaw: -0.2635,
    l_hip_roll: 0.1437, l_hip_pitch: 0.7251, l_knee: 0.6511, l_ankle_pitch: 0.0833, l_ankle_roll: -0.0325, r_hip_yaw: -0.2507, r_hip_roll: 0.2228, r_hip_pitch: 0.3517, r_knee: 0.6134, r_ankle_pitch: 0.4213,
    r_ankle_roll: -0.1126}
- beat: 14.375
  pose: {head_pan: -0.0697, head_tilt: -0.1003, l_shoulder_pitch: 0.3413, l_shoulder_roll: 0.1461, l_elbow: 1.4129, r_shoulder_pitch: 0.8514, r_shoulder_roll: 0.1805, r_elbow: 0.728, l_hip_yaw: -0.2917,
    l_hip_roll: 0.1485, l_hip_pitch: 0.7219, l_knee: 0.6529, l_ankle_pitch: 0.0829, l_ankle_roll: -0.0353, r_hip_yaw: -0.2797, r_hip_roll: 0.2251, r_hip_pitch: 0.3387, r_knee: 0.6152, r_ankle_pitch: 0.4305,
    r_ankle_roll: -0.1127}
- beat: 14.5
  pose: {head_pan: -0.07, head_tilt: -0.0997, l_shoulder_pitch: 0.3399, l_shoulder_roll: 0.1411, l_elbow: 1.4103, r_shoulder_pitch: 0.8456, r_shoulder_roll: 0.1712, r_elbow: 0.7354, l_hip_yaw: -0.3071,
    l_hip_roll: 0.1488, l_hip_pitch: 0.7187, l_knee: 0.6531, l_ankle_pitch: 0.0824, l_ankle_roll: -0.0358, r_hip_yaw: -0.2956, r_hip_roll: 0.2239, r_hip_pitch: 0.3314, r_knee: 0.6175, r_ankle_pitch: 0.4363,
    r_ankle_roll: -0.1118}
- beat: 14.625
  pose: {head_pan: -0.0705, head_tilt: -0.0989, l_shoulder_pitch: 0.3477, l_shoulder_roll: 0.1299, l_elbow: 1.4028, r_shoulder_pitch: 0.8475, r_shoulder_roll: 0.1608, r_elbow: 0.7377, l_hip_yaw: -0.3106,
    l_hip_roll: 0.1453, l_hip_pitch: 0.7172, l_knee: 0.6496, l_ankle_pitch: 0.0801, l_ankle_roll: -0.0344, r_hip_yaw: -0.2991, r_hip_roll: 0.2203, r_hip_pitch: 0.3323, r_knee: 0.6208, r_ankle_pitch: 0.4383,
    r_ankle_roll: -0.1103}
- beat: 14.75
  pose: {head_pan: -0.0715, head_tilt: -0.098, l_shoulder_pitch: 0.3598, l_shoulder_roll: 0.1171, l_elbow: 1.3927, r_shoulder_pitch: 0.8516, r_shoulder_roll: 0.1514, r_elbow: 0.737, l_hip_yaw: -0.3031,
    l_hip_roll: 0.1402, l_hip_pitch: 0.7188, l_knee: 0.6429, l_ankle_pitch: 0.0757, l_ankle_roll: -0.032, r_hip_yaw: -0.2912, r_hip_roll: 0.2161, r_hip_pitch: 0.3417, r_knee: 0.6241, r_ankle_pitch: 0.4361,
    r_ankle_roll: -0.1088}
- beat: 14.875
  pose: {head_pan: -0.0726, head_tilt: -0.0963, l_shoulder_pitch: 0.371, l_shoulder_roll: 0.1092, l_elbow: 1.3837, r_shoulder_pitch: 0.8546, r_shoulder_roll: 0.1477, r_elbow: 0.7325, l_hip_yaw: -0.2859,
    l_hip_roll: 0.1369, l_hip_pitch: 0.7248, l_knee: 0.6356, l_ankle_pitch: 0.0706, l_ankle_roll: -0.0298, r_hip_yaw: -0.2731, r_hip_roll: 0.2145, r_hip_pitch: 0.3579, r_knee: 0.6249, r_ankle_pitch: 0.4291,
    r_ankle_roll: -0.1085}
- beat: 15
  pose: {head_pan: -0.0724, head_tilt: -0.0932, l_shoulder_pitch: 0.3776, l_shoulder_roll: 0.111, l_elbow: 1.3785, r_shoulder_pitch: 0.8544, r_shoulder_roll: 0.1531, r_elbow: 0.7223, l_hip_yaw: -0.263,
    l_hip_roll: 0.1375, l_hip_pitch: 0.7346, l_knee: 0.6301, l_ankle_pitch: 0.0662, l_ankle_roll: -0.0291, r_hip_yaw: -0.2489, r_hip_roll: 0.2169, r_hip_pitch: 0.3767, r_knee: 0.622, r_ankle_pitch: 0.4184,
    r_ankle_roll: -0.1097}
- beat: 15.125
  pose: {head_pan: -0.0709, head_tilt: -0.0891, l_shoulder_pitch: 0.3726, l_shoulder_roll: 0.1208, l_elbow: 1.3802, r_shoulder_pitch: 0.8484, r_shoulder_roll: 0.1639, r_elbow: 0.7121, l_hip_yaw: -0.241,
    l_hip_roll: 0.1404, l_hip_pitch: 0.7442, l_knee: 0.6287, l_ankle_pitch: 0.0647, l_ankle_roll: -0.0294, r_hip_yaw: -0.2259, r_hip_roll: 0.2214, r_hip_pitch: 0.3917, r_knee: 0.6166, r_ankle_pitch: 0.4079,
    r_ankle_roll: -0.1117}
- beat: 15.25
  pose: {head_pan: -0.07, head_tilt: -0.0848, l_shoulder_pitch: 0.3513, l_shoulder_roll: 0.1326, l_elbow: 1.391, r_shoulder_pitch: 0.8359, r_shoulder_roll: 0.1742, r_elbow: 0.7116, l_hip_yaw: -0.2243, l_hip_roll: 0.1449,
    l_hip_pitch: 0.7499, l_knee: 0.634, l_ankle_pitch: 0.0685, l_ankle_roll: -0.0305, r_hip_yaw: -0.2086, r_hip_roll: 0.2269, r_hip_pitch: 0.3963, r_knee: 0.6091, r_ankle_pitch: 0.4002, r_ankle_roll: -0.1139}
- beat: 15.375
  pose: {head_pan: -0.0705, head_tilt: -0.0817, l_shoulder_pitch: 0.3217, l_shoulder_roll: 0.1417, l_elbow: 1.4061, r_shoulder_pitch: 0.82, r_shoulder_roll: 0.1816, r_elbow: 0.7196, l_hip_yaw: -0.2141,
    l_hip_roll: 0.1516, l_hip_pitch: 0.7507, l_knee: 0.647, l_ankle_pitch: 0.0783, l_ankle_roll: -0.0324, r_hip_yaw: -0.1985, r_hip_roll: 0.2339, r_hip_pitch: 0.389, r_knee: 0.6001, r_ankle_pitch: 0.3961,
    r_ankle_roll: -0.1162}
- beat: 15.5
  pose: {head_pan: -0.0709, head_tilt: -0.0806, l_shoulder_pitch: 0.2962, l_shoulder_roll: 0.147, l_elbow: 1.4192, r_shoulder_pitch: 0.8053, r_shoulder_roll: 0.185, r_elbow: 0.728, l_hip_yaw: -0.2124, l_hip_roll: 0.1601,
    l_hip_pitch: 0.7461, l_knee: 0.6669, l_ankle_pitch: 0.0932, l_ankle_roll: -0.0353, r_hip_yaw: -0.1976, r_hip_roll: 0.2422, r_hip_pitch: 0.3699, r_knee: 0.5911, r_ankle_pitch: 0.3966, r_ankle_roll: -0.1187}
- beat: 15.625
  pose: {head_pan: -0.0706, head_tilt: -0.0808, l_shoulder_pitch: 0.2814, l_shoulder_roll: 0.1483, l_elbow: 1.4267, r_shoulder_pitch: 0.7961, r_shoulder_roll: 0.1841, r_elbow: 0.7333, l_hip_yaw: -0.2171,
    l_hip_roll: 0.1682, l_hip_pitch: 0.738, l_knee: 0.6885, l_ankle_pitch: 0.1094, l_ankle_roll: -0.0383, r_hip_yaw: -0.2037, r_hip_roll: 0.2496, r_hip_pitch: 0.3452, r_knee: 0.584, r_ankle_pitch: 0.4006,
    r_ankle_roll: -0.1208}
- beat: 15.75
  pose: {head_pan: -0.0696, head_tilt: -0.0818, l_shoulder_pitch: 0.2815, l_shoulder_roll: 0.1448, l_elbow: 1.4274, r_shoulder_pitch: 0.7953, r_shoulder_roll: 0.1783, r_elbow: 0.7365, l_hip_yaw: -0.2274,
    l_hip_roll: 0.1736, l_hip_pitch: 0.7277, l_knee: 0.7075, l_ankle_pitch: 0.1239, l_ankle_roll: -0.0404, r_hip_yaw: -0.2154, r_hip_roll: 0.2542, r_hip_pitch: 0.3197, r_knee: 0.5804, r_ankle_pitch: 0.4073,
    r_ankle_roll: -0.1219}
- beat: 15.875
  pose: {head_pan: -0.0681, head_tilt: -0.084, l_shoulder_pitch: 0.2933, l_shoulder_roll: 0.1397, l_elbow: 1.4232, r_shoulder_pitch: 0.7996, r_shoulder_roll: 0.17, r_elbow: 0.7388, l_hip_yaw: -0.2406, l_hip_roll: 0.1762,
    l_hip_pitch: 0.7173, l_knee: 0.7218, l_ankle_pitch: 0.1347, l_ankle_roll: -0.0418, r_hip_yaw: -0.2298, r_hip_roll: 0.2559, r_hip_pitch: 0.2971, r_knee: 0.5795, r_ankle_pitch: 0.4149, r_ankle_roll: -0.1221}
- beat: 16
  pose: {head_pan: -0.0662, head_tilt: -0.0873, l_shoulder_pitch: 0.3115, l_shoulder_roll: 0.1356, l_elbow: 1.4156, r_shoulder_pitch: 0.805, r_shoulder_roll: 0.1615, r_elbow: 0.7396, l_hip_yaw: -0.2537,
    l_hip_roll: 0.176, l_hip_pitch: 0.7092, l_knee: 0.7289, l_ankle_pitch: 0.1402, l_ankle_roll: -0.0422, r_hip_yaw: -0.2438, r_hip_roll: 0.2547, r_hip_pitch: 0.2818, r_knee: 0.5809, r_ankle_pitch: 0.4217,
    r_ankle_roll: -0.1215}
