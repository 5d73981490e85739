# retargeted by dance import-bvh from test2.bvh
name: bvhtools_test2_bars_061_064
beats: 16
tempo_bpm: 128.9
description: retargeted from test2.bvh, bars 61-64, amplitude 60%, feet planted, slowed to 70% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0103, head_tilt: -0.1387, l_shoulder_pitch: -0.1437, l_shoulder_roll: 0.4254, l_elbow: 0.9325, r_shoulder_pitch: 0.4301, r_shoulder_roll: -1.0204, r_elbow: 1.4499, l_hip_yaw: -0.1213,
    l_hip_roll: 0.0985, l_hip_pitch: 0.6099, l_knee: 0.5726, l_ankle_pitch: 0.247, l_ankle_roll: -0.1255, r_hip_yaw: -0.2037, r_hip_roll: -0.1826, r_hip_pitch: 0.7516, r_knee: 0.5988, r_ankle_pitch: 0.1349,
    r_ankle_roll: 0.1673}
- beat: 0.125
  pose: {head_pan: -0.0016, head_tilt: -0.1332, l_shoulder_pitch: -0.1578, l_shoulder_roll: 0.4285, l_elbow: 0.9714, r_shoulder_pitch: 0.3566, r_shoulder_roll: -1.002, r_elbow: 1.5501, l_hip_yaw: -0.107,
    l_hip_roll: 0.0904, l_hip_pitch: 0.6147, l_knee: 0.5713, l_ankle_pitch: 0.2471, l_ankle_roll: -0.1233, r_hip_yaw: -0.1911, r_hip_roll: -0.1896, r_hip_pitch: 0.7611, r_knee: 0.5945, r_ankle_pitch: 0.1282,
    r_ankle_roll: 0.1689}
- beat: 0.25
  pose: {head_pan: 0.0093, head_tilt: -0.1274, l_shoulder_pitch: -0.1909, l_shoulder_roll: 0.4462, l_elbow: 1.0074, r_shoulder_pitch: 0.2408, r_shoulder_roll: -0.9836, r_elbow: 1.6766, l_hip_yaw: -0.0814,
    l_hip_roll: 0.0751, l_hip_pitch: 0.6137, l_knee: 0.5722, l_ankle_pitch: 0.2529, l_ankle_roll: -0.1189, r_hip_yaw: -0.1667, r_hip_roll: -0.2037, r_hip_pitch: 0.7686, r_knee: 0.5898, r_ankle_pitch: 0.1212,
    r_ankle_roll: 0.1725}
- beat: 0.375
  pose: {head_pan: 0.0168, head_tilt: -0.125, l_shoulder_pitch: -0.2274, l_shoulder_roll: 0.4792, l_elbow: 1.0298, r_shoulder_pitch: 0.1335, r_shoulder_roll: -0.9877, r_elbow: 1.7956, l_hip_yaw: -0.0474,
    l_hip_roll: 0.0655, l_hip_pitch: 0.6095, l_knee: 0.5802, l_ankle_pitch: 0.2652, l_ankle_roll: -0.1164, r_hip_yaw: -0.1325, r_hip_roll: -0.2121, r_hip_pitch: 0.7689, r_knee: 0.5812, r_ankle_pitch: 0.1131,
    r_ankle_roll: 0.1738}
- beat: 0.5
  pose: {head_pan: 0.0163, head_tilt: -0.1336, l_shoulder_pitch: -0.2133, l_shoulder_roll: 0.5098, l_elbow: 1.0157, r_shoulder_pitch: 0.1289, r_shoulder_roll: -1.012, r_elbow: 1.7943, l_hip_yaw: -0.0291,
    l_hip_roll: 0.0743, l_hip_pitch: 0.6132, l_knee: 0.5908, l_ankle_pitch: 0.2726, l_ankle_roll: -0.1196, r_hip_yaw: -0.1139, r_hip_roll: -0.2026, r_hip_pitch: 0.766, r_knee: 0.5703, r_ankle_pitch: 0.1048,
    r_ankle_roll: 0.1698}
- beat: 0.625
  pose: {head_pan: 0.0114, head_tilt: -0.152, l_shoulder_pitch: -0.1635, l_shoulder_roll: 0.5282, l_elbow: 0.9874, r_shoulder_pitch: 0.1544, r_shoulder_roll: -1.0681, r_elbow: 1.671, l_hip_yaw: -0.0358,
    l_hip_roll: 0.0815, l_hip_pitch: 0.611, l_knee: 0.5942, l_ankle_pitch: 0.2733, l_ankle_roll: -0.1213, r_hip_yaw: -0.1191, r_hip_roll: -0.1959, r_hip_pitch: 0.7587, r_knee: 0.5708, r_ankle_pitch: 0.107,
    r_ankle_roll: 0.1682}
- beat: 0.75
  pose: {head_pan: 0.0081, head_tilt: -0.1618, l_shoulder_pitch: -0.1405, l_shoulder_roll: 0.5402, l_elbow: 0.9925, r_shoulder_pitch: 0.1005, r_shoulder_roll: -1.092, r_elbow: 1.6142, l_hip_yaw: -0.0493,
    l_hip_roll: 0.081, l_hip_pitch: 0.5988, l_knee: 0.5916, l_ankle_pitch: 0.2737, l_ankle_roll: -0.1208, r_hip_yaw: -0.1303, r_hip_roll: -0.1975, r_hip_pitch: 0.7488, r_knee: 0.5808, r_ankle_pitch: 0.1178,
    r_ankle_roll: 0.1691}
- beat: 0.875
  pose: {head_pan: 0.0073, head_tilt: -0.1629, l_shoulder_pitch: -0.1391, l_shoulder_roll: 0.5319, l_elbow: 1.0121, r_shoulder_pitch: 0.0689, r_shoulder_roll: -1.0575, r_elbow: 1.6578, l_hip_yaw: -0.0605,
    l_hip_roll: 0.077, l_hip_pitch: 0.5908, l_knee: 0.5861, l_ankle_pitch: 0.2718, l_ankle_roll: -0.1198, r_hip_yaw: -0.1404, r_hip_roll: -0.2023, r_hip_pitch: 0.7455, r_knee: 0.5903, r_ankle_pitch: 0.1264,
    r_ankle_roll: 0.1706}
- beat: 1
  pose: {head_pan: 0.0063, head_tilt: -0.1627, l_shoulder_pitch: -0.1416, l_shoulder_roll: 0.5139, l_elbow: 1.027, r_shoulder_pitch: 0.0893, r_shoulder_roll: -1.0128, r_elbow: 1.7129, l_hip_yaw: -0.0703,
    l_hip_roll: 0.0716, l_hip_pitch: 0.5864, l_knee: 0.5803, l_ankle_pitch: 0.2684, l_ankle_roll: -0.1184, r_hip_yaw: -0.1498, r_hip_roll: -0.2083, r_hip_pitch: 0.7456, r_knee: 0.5981, r_ankle_pitch: 0.1323,
    r_ankle_roll: 0.1725}
- beat: 1.125
  pose: {head_pan: 0.0039, head_tilt: -0.1628, l_shoulder_pitch: -0.1449, l_shoulder_roll: 0.497, l_elbow: 1.0383, r_shoulder_pitch: 0.144, r_shoulder_roll: -0.9756, r_elbow: 1.7397, l_hip_yaw: -0.0798,
    l_hip_roll: 0.0664, l_hip_pitch: 0.5823, l_knee: 0.5755, l_ankle_pitch: 0.2652, l_ankle_roll: -0.1168, r_hip_yaw: -0.1589, r_hip_roll: -0.2141, r_hip_pitch: 0.7455, r_knee: 0.6051, r_ankle_pitch: 0.1376,
    r_ankle_roll: 0.1745}
- beat: 1.25
  pose: {head_pan: -0.0008, head_tilt: -0.1616, l_shoulder_pitch: -0.1544, l_shoulder_roll: 0.4926, l_elbow: 1.0516, r_shoulder_pitch: 0.1932, r_shoulder_roll: -0.9585, r_elbow: 1.7007, l_hip_yaw: -0.0847,
    l_hip_roll: 0.0614, l_hip_pitch: 0.5768, l_knee: 0.5736, l_ankle_pitch: 0.2649, l_ankle_roll: -0.115, r_hip_yaw: -0.1628, r_hip_roll: -0.2197, r_hip_pitch: 0.7427, r_knee: 0.6102, r_ankle_pitch: 0.1419,
    r_ankle_roll: 0.1766}
- beat: 1.375
  pose: {head_pan: -0.0048, head_tilt: -0.1574, l_shoulder_pitch: -0.1797, l_shoulder_roll: 0.4959, l_elbow: 1.0678, r_shoulder_pitch: 0.1644, r_shoulder_roll: -0.9311, r_elbow: 1.6327, l_hip_yaw: -0.0722,
    l_hip_roll: 0.0495, l_hip_pitch: 0.5664, l_knee: 0.5749, l_ankle_pitch: 0.2716, l_ankle_roll: -0.1108, r_hip_yaw: -0.1491, r_hip_roll: -0.2319, r_hip_pitch: 0.7391, r_knee: 0.6125, r_ankle_pitch: 0.1436,
    r_ankle_roll: 0.1808}
- beat: 1.5
  pose: {head_pan: -0.0061, head_tilt: -0.1535, l_shoulder_pitch: -0.2106, l_shoulder_roll: 0.4787, l_elbow: 1.0796, r_shoulder_pitch: 0.1081, r_shoulder_roll: -0.8406, r_elbow: 1.6268, l_hip_yaw: -0.0375,
    l_hip_roll: 0.0215, l_hip_pitch: 0.5449, l_knee: 0.577, l_ankle_pitch: 0.286, l_ankle_roll: -0.1018, r_hip_yaw: -0.1123, r_hip_roll: -0.2605, r_hip_pitch: 0.7349, r_knee: 0.6167, r_ankle_pitch: 0.1447,
    r_ankle_roll: 0.1897}
- beat: 1.625
  pose: {head_pan: -0.0083, head_tilt: -0.1526, l_shoulder_pitch: -0.2233, l_shoulder_roll: 0.4488, l_elbow: 1.0963, r_shoulder_pitch: 0.1318, r_shoulder_roll: -0.764, r_elbow: 1.5812, l_hip_yaw: 0.0031,
    l_hip_roll: -0.0125, l_hip_pitch: 0.5159, l_knee: 0.5801, l_ankle_pitch: 0.3032, l_ankle_roll: -0.0907, r_hip_yaw: -0.0683, r_hip_roll: -0.2962, r_hip_pitch: 0.7269, r_knee: 0.6239, r_ankle_pitch: 0.147,
    r_ankle_roll: 0.2017}
- beat: 1.75
  pose: {head_pan: -0.0095, head_tilt: -0.1546, l_shoulder_pitch: -0.2364, l_shoulder_roll: 0.4328, l_elbow: 1.1185, r_shoulder_pitch: 0.1052, r_shoulder_roll: -0.7441, r_elbow: 1.4811, l_hip_yaw: 0.0472,
    l_hip_roll: -0.038, l_hip_pitch: 0.485, l_knee: 0.5856, l_ankle_pitch: 0.3233, l_ankle_roll: -0.0822, r_hip_yaw: -0.0203, r_hip_roll: -0.3243, r_hip_pitch: 0.7146, r_knee: 0.6296, r_ankle_pitch: 0.1501,
    r_ankle_roll: 0.2117}
- beat: 1.875
  pose: {head_pan: -0.0069, head_tilt: -0.1584, l_shoulder_pitch: -0.2599, l_shoulder_roll: 0.423, l_elbow: 1.135, r_shoulder_pitch: 0.0353, r_shoulder_roll: -0.7116, r_elbow: 1.4478, l_hip_yaw: 0.0893,
    l_hip_roll: -0.0557, l_hip_pitch: 0.4556, l_knee: 0.5895, l_ankle_pitch: 0.3422, l_ankle_roll: -0.0772, r_hip_yaw: 0.0253, r_hip_roll: -0.3449, r_hip_pitch: 0.7028, r_knee: 0.6362, r_ankle_pitch: 0.1545,
    r_ankle_roll: 0.2187}
- beat: 2
  pose: {head_pan: -0.0036, head_tilt: -0.1621, l_shoulder_pitch: -0.2841, l_shoulder_roll: 0.4123, l_elbow: 1.1459, r_shoulder_pitch: -0.0055, r_shoulder_roll: -0.6599, r_elbow: 1.4557, l_hip_yaw: 0.1239,
    l_hip_roll: -0.0682, l_hip_pitch: 0.4293, l_knee: 0.5918, l_ankle_pitch: 0.3574, l_ankle_roll: -0.0744, r_hip_yaw: 0.0632, r_hip_roll: -0.3602, r_hip_pitch: 0.6922, r_knee: 0.6441, r_ankle_pitch: 0.1598,
    r_ankle_roll: 0.2236}
- beat: 2.125
  pose: {head_pan: -0.0011, head_tilt: -0.1647, l_shoulder_pitch: -0.3062, l_shoulder_roll: 0.3993, l_elbow: 1.154, r_shoulder_pitch: -0.0022, r_shoulder_roll: -0.5965, r_elbow: 1.46, l_hip_yaw: 0.1537,
    l_hip_roll: -0.0777, l_hip_pitch: 0.403, l_knee: 0.5935, l_ankle_pitch: 0.371, l_ankle_roll: -0.0727, r_hip_yaw: 0.0968, r_hip_roll: -0.3726, r_hip_pitch: 0.6805, r_knee: 0.6538, r_ankle_pitch: 0.1665,
    r_ankle_roll: 0.2274}
- beat: 2.25
  pose: {head_pan: -0.0009, head_tilt: -0.1637, l_shoulder_pitch: -0.317, l_shoulder_roll: 0.3878, l_elbow: 1.1588, r_shoulder_pitch: 0.0466, r_shoulder_roll: -0.5376, r_elbow: 1.406, l_hip_yaw: 0.1724,
    l_hip_roll: -0.0841, l_hip_pitch: 0.3751, l_knee: 0.5945, l_ankle_pitch: 0.3824, l_ankle_roll: -0.0715, r_hip_yaw: 0.1205, r_hip_roll: -0.3816, r_hip_pitch: 0.665, r_knee: 0.6674, r_ankle_pitch: 0.1775,
    r_ankle_roll: 0.2304}
- beat: 2.375
  pose: {head_pan: -0.0028, head_tilt: -0.1558, l_shoulder_pitch: -0.3028, l_shoulder_roll: 0.3872, l_elbow: 1.1648, r_shoulder_pitch: 0.06, r_shoulder_roll: -0.5108, r_elbow: 1.2909, l_hip_yaw: 0.1616,
    l_hip_roll: -0.0871, l_hip_pitch: 0.3513, l_knee: 0.592, l_ankle_pitch: 0.3869, l_ankle_roll: -0.0703, r_hip_yaw: 0.1148, r_hip_roll: -0.3858, r_hip_pitch: 0.6472, r_knee: 0.6863, r_ankle_pitch: 0.1963,
    r_ankle_roll: 0.2318}
- beat: 2.5
  pose: {head_pan: -0.0041, head_tilt: -0.1419, l_shoulder_pitch: -0.2657, l_shoulder_roll: 0.3921, l_elbow: 1.1961, r_shoulder_pitch: -0.0301, r_shoulder_roll: -0.4906, r_elbow: 1.2052, l_hip_yaw: 0.1051,
    l_hip_roll: -0.089, l_hip_pitch: 0.3438, l_knee: 0.5825, l_ankle_pitch: 0.3771, l_ankle_roll: -0.069, r_hip_yaw: 0.061, r_hip_roll: -0.3864, r_hip_pitch: 0.6355, r_knee: 0.7085, r_ankle_pitch: 0.2219,
    r_ankle_roll: 0.2315}
- beat: 2.625
  pose: {head_pan: -0.0048, head_tilt: -0.133, l_shoulder_pitch: -0.2234, l_shoulder_roll: 0.3811, l_elbow: 1.2637, r_shoulder_pitch: -0.0728, r_shoulder_roll: -0.4303, r_elbow: 1.1408, l_hip_yaw: 0.0241,
    l_hip_roll: -0.0891, l_hip_pitch: 0.3584, l_knee: 0.57, l_ankle_pitch: 0.3545, l_ankle_roll: -0.0687, r_hip_yaw: -0.0212, r_hip_roll: -0.385, r_hip_pitch: 0.6366, r_knee: 0.7247, r_ankle_pitch: 0.2416,
    r_ankle_roll: 0.2304}
- beat: 2.75
  pose: {head_pan: -0.0059, head_tilt: -0.1332, l_shoulder_pitch: -0.1672, l_shoulder_roll: 0.3678, l_elbow: 1.3383, r_shoulder_pitch: 0.0045, r_shoulder_roll: -0.4067, r_elbow: 1.0193, l_hip_yaw: -0.0479,
    l_hip_roll: -0.0804, l_hip_pitch: 0.3905, l_knee: 0.5609, l_ankle_pitch: 0.3274, l_ankle_roll: -0.071, r_hip_yaw: -0.0974, r_hip_roll: -0.3754, r_hip_pitch: 0.6493, r_knee: 0.7259, r_ankle_pitch: 0.2448,
    r_ankle_roll: 0.2279}
- beat: 2.875
  pose: {head_pan: -0.0056, head_tilt: -0.1377, l_shoulder_pitch: -0.1001, l_shoulder_roll: 0.3656, l_elbow: 1.4008, r_shoulder_pitch: 0.0796, r_shoulder_roll: -0.4345, r_elbow: 0.9185, l_hip_yaw: -0.0942,
    l_hip_roll: -0.0634, l_hip_pitch: 0.4271, l_knee: 0.5558, l_ankle_pitch: 0.3043, l_ankle_roll: -0.0758, r_hip_yaw: -0.149, r_hip_roll: -0.3574, r_hip_pitch: 0.6672, r_knee: 0.7164, r_ankle_pitch: 0.2362,
    r_ankle_roll: 0.223}
- beat: 3
  pose: {head_pan: -0.0039, head_tilt: -0.1426, l_shoulder_pitch: -0.0342, l_shoulder_roll: 0.3657, l_elbow: 1.454, r_shoulder_pitch: 0.1279, r_shoulder_roll: -0.4662, r_elbow: 0.8744, l_hip_yaw: -0.1217,
    l_hip_roll: -0.0435, l_hip_pitch: 0.4622, l_knee: 0.5523, l_ankle_pitch: 0.2852, l_ankle_roll: -0.0818, r_hip_yaw: -0.1821, r_hip_roll: -0.336, r_hip_pitch: 0.6869, r_knee: 0.7032, r_ankle_pitch: 0.2226,
    r_ankle_roll: 0.2168}
- beat: 3.125
  pose: {head_pan: -0.0009, head_tilt: -0.1471, l_shoulder_pitch: 0.0343, l_shoulder_roll: 0.3599, l_elbow: 1.5079, r_shoulder_pitch: 0.1708, r_shoulder_roll: -0.4829, r_elbow: 0.8863, l_hip_yaw: -0.1397,
    l_hip_roll: -0.0196, l_hip_pitch: 0.5008, l_knee: 0.5487, l_ankle_pitch: 0.266, l_ankle_roll: -0.0895, r_hip_yaw: -0.2064, r_hip_roll: -0.3103, r_hip_pitch: 0.711, r_knee: 0.6866, r_ankle_pitch: 0.2044,
    r_ankle_roll: 0.2086}
- beat: 3.25
  pose: {head_pan: 0.0034, head_tilt: -0.1503, l_shoulder_pitch: 0.1065, l_shoulder_roll: 0.3338, l_elbow: 1.5668, r_shoulder_pitch: 0.2361, r_shoulder_roll: -0.4689, r_elbow: 0.9665, l_hip_yaw: -0.1477,
    l_hip_roll: 0.0119, l_hip_pitch: 0.5507, l_knee: 0.5447, l_ankle_pitch: 0.2433, l_ankle_roll: -0.1003, r_hip_yaw: -0.2227, r_hip_roll: -0.2758, r_hip_pitch: 0.7446, r_knee: 0.6625, r_ankle_pitch: 0.1767,
    r_ankle_roll: 0.1969}
- beat: 3.375
  pose: {head_pan: 0.0064, head_tilt: -0.1512, l_shoulder_pitch: 0.1726, l_shoulder_roll: 0.2829, l_elbow: 1.6202, r_shoulder_pitch: 0.3338, r_shoulder_roll: -0.4581, r_elbow: 1.0661, l_hip_yaw: -0.1432,
    l_hip_roll: 0.0498, l_hip_pitch: 0.6137, l_knee: 0.5425, l_ankle_pitch: 0.2185, l_ankle_roll: -0.1131, r_hip_yaw: -0.2288, r_hip_roll: -0.2334, r_hip_pitch: 0.7871, r_knee: 0.6276, r_ankle_pitch: 0.1378,
    r_ankle_roll: 0.1827}
- beat: 3.5
  pose: {head_pan: 0.0049, head_tilt: -0.1474, l_shoulder_pitch: 0.2243, l_shoulder_roll: 0.2349, l_elbow: 1.6525, r_shoulder_pitch: 0.3792, r_shoulder_roll: -0.5263, r_elbow: 1.1405, l_hip_yaw: -0.1291,
    l_hip_roll: 0.0853, l_hip_pitch: 0.682, l_knee: 0.5434, l_ankle_pitch: 0.1963, l_ankle_roll: -0.1238, r_hip_yaw: -0.2263, r_hip_roll: -0.1925, r_hip_pitch: 0.8313, r_knee: 0.5855, r_ankle_pitch: 0.0941,
    r_ankle_roll: 0.1705}
- beat: 3.625
  pose: {head_pan: 0.0035, head_tilt: -0.1401, l_shoulder_pitch: 0.2558, l_shoulder_roll: 0.2181, l_elbow: 1.6675, r_shoulder_pitch: 0.2907, r_shoulder_roll: -0.5857, r_elbow: 1.2365, l_hip_yaw: -0.1075,
    l_hip_roll: 0.1037, l_hip_pitch: 0.7376, l_knee: 0.5455, l_ankle_pitch: 0.1829, l_ankle_roll: -0.1291, r_hip_yaw: -0.2149, r_hip_roll: -0.169, r_hip_pitch: 0.8695, r_knee: 0.5488, r_ankle_pitch: 0.0576,
    r_ankle_roll: 0.1639}
- beat: 3.75
  pose: {head_pan: 0.0044, head_tilt: -0.1331, l_shoulder_pitch: 0.2589, l_shoulder_roll: 0.217, l_elbow: 1.6683, r_shoulder_pitch: 0.1847, r_shoulder_roll: -0.5302, r_elbow: 1.2685, l_hip_yaw: -0.0798,
    l_hip_roll: 0.1007, l_hip_pitch: 0.7625, l_knee: 0.5507, l_ankle_pitch: 0.1837, l_ankle_roll: -0.1287, r_hip_yaw: -0.1925, r_hip_roll: -0.1686, r_hip_pitch: 0.8896, r_knee: 0.5265, r_ankle_pitch: 0.0363,
    r_ankle_roll: 0.1631}
- beat: 3.875
  pose: {head_pan: 0.0041, head_tilt: -0.1238, l_shoulder_pitch: 0.2436, l_shoulder_roll: 0.2193, l_elbow: 1.6532, r_shoulder_pitch: 0.1126, r_shoulder_roll: -0.4466, r_elbow: 1.2146, l_hip_yaw: -0.0615,
    l_hip_roll: 0.0914, l_hip_pitch: 0.7579, l_knee: 0.5559, l_ankle_pitch: 0.1929, l_ankle_roll: -0.1263, r_hip_yaw: -0.1738, r_hip_roll: -0.1771, r_hip_pitch: 0.8881, r_knee: 0.522, r_ankle_pitch: 0.0337,
    r_ankle_roll: 0.1647}
- beat: 4
  pose: {head_pan: 0.0026, head_tilt: -0.1094, l_shoulder_pitch: 0.2187, l_shoulder_roll: 0.2241, l_elbow: 1.6251, r_shoulder_pitch: 0.0478, r_shoulder_roll: -0.3815, r_elbow: 1.1458, l_hip_yaw: -0.0551,
    l_hip_roll: 0.0833, l_hip_pitch: 0.7391, l_knee: 0.5579, l_ankle_pitch: 0.2032, l_ankle_roll: -0.1241, r_hip_yaw: -0.1646, r_hip_roll: -0.186, r_hip_pitch: 0.876, r_knee: 0.5291, r_ankle_pitch: 0.0431,
    r_ankle_roll: 0.1665}
- beat: 4.125
  pose: {head_pan: 0.0012, head_tilt: -0.0869, l_shoulder_pitch: 0.1821, l_shoulder_roll: 0.2322, l_elbow: 1.5824, r_shoulder_pitch: -0.0285, r_shoulder_roll: -0.3256, r_elbow: 1.0925, l_hip_yaw: -0.0568,
    l_hip_roll: 0.0751, l_hip_pitch: 0.7145, l_knee: 0.5554, l_ankle_pitch: 0.2119, l_ankle_roll: -0.1219, r_hip_yaw: -0.1629, r_hip_roll: -0.1955, r_hip_pitch: 0.8615, r_knee: 0.5432, r_ankle_pitch: 0.0591,
    r_ankle_roll: 0.1687}
- beat: 4.25
  pose: {head_pan: -0.0003, head_tilt: -0.0511, l_shoulder_pitch: 0.1238, l_shoulder_roll: 0.247, l_elbow: 1.5095, r_shoulder_pitch: -0.1155, r_shoulder_roll: -0.2659, r_elbow: 1.0897, l_hip_yaw: -0.0611,
    l_hip_roll: 0.0648, l_hip_pitch: 0.6908, l_knee: 0.5485, l_ankle_pitch: 0.2178, l_ankle_roll: -0.1195, r_hip_yaw: -0.1644, r_hip_roll: -0.2072, r_hip_pitch: 0.8511, r_knee: 0.5601, r_ankle_pitch: 0.0764,
    r_ankle_roll: 0.1713}
- beat: 4.375
  pose: {head_pan: -0.0072, head_tilt: -0.0104, l_shoulder_pitch: 0.06, l_shoulder_roll: 0.2686, l_elbow: 1.3861, r_shoulder_pitch: -0.1609, r_shoulder_roll: -0.2195, r_elbow: 1.1525, l_hip_yaw: -0.0585,
    l_hip_roll: 0.0585, l_hip_pitch: 0.6725, l_knee: 0.5463, l_ankle_pitch: 0.2248, l_ankle_roll: -0.1186, r_hip_yaw: -0.1595, r_hip_roll: -0.2142, r_hip_pitch: 0.8417, r_knee: 0.5704, r_ankle_pitch: 0.0877,
    r_ankle_roll: 0.1721}
- beat: 4.5
  pose: {head_pan: -0.0212, head_tilt: 0.0158, l_shoulder_pitch: 0.0597, l_shoulder_roll: 0.2771, l_elbow: 1.2086, r_shoulder_pitch: -0.0995, r_shoulder_roll: -0.248, r_elbow: 1.2396, l_hip_yaw: -0.061,
    l_hip_roll: 0.0686, l_hip_pitch: 0.655, l_knee: 0.5543, l_ankle_pitch: 0.2339, l_ankle_roll: -0.1219, r_hip_yaw: -0.1572, r_hip_roll: -0.2057, r_hip_pitch: 0.82, r_knee: 0.5758, r_ankle_pitch: 0.0973,
    r_ankle_roll: 0.1686}
- beat: 4.625
  pose: {head_pan: -0.0244, head_tilt: 0.0223, l_shoulder_pitch: 0.0972, l_shoulder_roll: 0.2529, l_elbow: 1.0315, r_shoulder_pitch: 0.0464, r_shoulder_roll: -0.3148, r_elbow: 1.2998, l_hip_yaw: -0.075,
    l_hip_roll: 0.0954, l_hip_pitch: 0.6344, l_knee: 0.5693, l_ankle_pitch: 0.2448, l_ankle_roll: -0.1298, r_hip_yaw: -0.1641, r_hip_roll: -0.1815, r_hip_pitch: 0.7846, r_knee: 0.581, r_ankle_pitch: 0.1103,
    r_ankle_roll: 0.1609}
- beat: 4.75
  pose: {head_pan: -0.0111, head_tilt: 0.0205, l_shoulder_pitch: 0.0563, l_shoulder_roll: 0.2532, l_elbow: 0.946, r_shoulder_pitch: 0.185, r_shoulder_roll: -0.3534, r_elbow: 1.3497, l_hip_yaw: -0.0847,
    l_hip_roll: 0.1293, l_hip_pitch: 0.6109, l_knee: 0.5882, l_ankle_pitch: 0.2612, l_ankle_roll: -0.1408, r_hip_yaw: -0.1661, r_hip_roll: -0.15, r_hip_pitch: 0.744, r_knee: 0.5837, r_ankle_pitch: 0.1247,
    r_ankle_roll: 0.1501}
- beat: 4.875
  pose: {head_pan: 0.007, head_tilt: 0.0182, l_shoulder_pitch: -0.0366, l_shoulder_roll: 0.2963, l_elbow: 0.9723, r_shoulder_pitch: 0.2653, r_shoulder_roll: -0.3875, r_elbow: 1.3943, l_hip_yaw: -0.0927,
    l_hip_roll: 0.1591, l_hip_pitch: 0.5894, l_knee: 0.6035, l_ankle_pitch: 0.2768, l_ankle_roll: -0.1511, r_hip_yaw: -0.1679, r_hip_roll: -0.1223, r_hip_pitch: 0.7092, r_knee: 0.5864, r_ankle_pitch: 0.1389,
    r_ankle_roll: 0.1402}
- beat: 5
  pose: {head_pan: 0.0235, head_tilt: 0.0173, l_shoulder_pitch: -0.1348, l_shoulder_roll: 0.3495, l_elbow: 1.0443, r_shoulder_pitch: 0.3151, r_shoulder_roll: -0.4321, r_elbow: 1.4141, l_hip_yaw: -0.0995,
    l_hip_roll: 0.1817, l_hip_pitch: 0.5707, l_knee: 0.6157, l_ankle_pitch: 0.2904, l_ankle_roll: -0.1589, r_hip_yaw: -0.1699, r_hip_roll: -0.1014, r_hip_pitch: 0.6808, r_knee: 0.5891, r_ankle_pitch: 0.1512,
    r_ankle_roll: 0.1328}
- beat: 5.125
  pose: {head_pan: 0.0389, head_tilt: 0.0176, l_shoulder_pitch: -0.2397, l_shoulder_roll: 0.4007, l_elbow: 1.1317, r_shoulder_pitch: 0.3706, r_shoulder_roll: -0.4905, r_elbow: 1.4, l_hip_yaw: -0.1036, l_hip_roll: 0.1993,
    l_hip_pitch: 0.5526, l_knee: 0.6275, l_ankle_pitch: 0.304, l_ankle_roll: -0.1646, r_hip_yaw: -0.1693, r_hip_roll: -0.0854, r_hip_pitch: 0.6548, r_knee: 0.5913, r_ankle_pitch: 0.162, r_ankle_roll: 0.1275}
- beat: 5.25
  pose: {head_pan: 0.0511, head_tilt: 0.0187, l_shoulder_pitch: -0.3578, l_shoulder_roll: 0.4328, l_elbow: 1.2225, r_shoulder_pitch: 0.4656, r_shoulder_roll: -0.5641, r_elbow: 1.3288, l_hip_yaw: -0.0999,
    l_hip_roll: 0.2096, l_hip_pitch: 0.5355, l_knee: 0.6404, l_ankle_pitch: 0.3188, l_ankle_roll: -0.167, r_hip_yaw: -0.1613, r_hip_roll: -0.0761, r_hip_pitch: 0.6321, r_knee: 0.5914, r_ankle_pitch: 0.1691,
    r_ankle_roll: 0.1252}
- beat: 5.375
  pose: {head_pan: 0.0474, head_tilt: 0.0211, l_shoulder_pitch: -0.445, l_shoulder_roll: 0.418, l_elbow: 1.2854, r_shoulder_pitch: 0.5855, r_shoulder_roll: -0.6316, r_elbow: 1.2201, l_hip_yaw: -0.0872,
    l_hip_roll: 0.2197, l_hip_pitch: 0.5272, l_knee: 0.6557, l_ankle_pitch: 0.3329, l_ankle_roll: -0.1687, r_hip_yaw: -0.1458, r_hip_roll: -0.0665, r_hip_pitch: 0.6169, r_knee: 0.5855, r_ankle_pitch: 0.1685,
    r_ankle_roll: 0.1234}
- beat: 5.5
  pose: {head_pan: 0.0217, head_tilt: 0.0275, l_shoulder_pitch: -0.3981, l_shoulder_roll: 0.3715, l_elbow: 1.293, r_shoulder_pitch: 0.6069, r_shoulder_roll: -0.67, r_elbow: 1.1874, l_hip_yaw: -0.0838, l_hip_roll: 0.2568,
    l_hip_pitch: 0.5373, l_knee: 0.6754, l_ankle_pitch: 0.3418, l_ankle_roll: -0.1805, r_hip_yaw: -0.1424, r_hip_roll: -0.0306, r_hip_pitch: 0.606, r_knee: 0.5708, r_ankle_pitch: 0.1619, r_ankle_roll: 0.1127}
- beat: 5.625
  pose: {head_pan: 0.0024, head_tilt: 0.0322, l_shoulder_pitch: -0.2388, l_shoulder_roll: 0.3417, l_elbow: 1.2819, r_shoulder_pitch: 0.4778, r_shoulder_roll: -0.6642, r_elbow: 1.2303, l_hip_yaw: -0.0962,
    l_hip_roll: 0.2949, l_hip_pitch: 0.5582, l_knee: 0.6849, l_ankle_pitch: 0.3383, l_ankle_roll: -0.1941, r_hip_yaw: -0.1574, r_hip_roll: 0.006, r_hip_pitch: 0.6058, r_knee: 0.5591, r_ankle_pitch: 0.1556,
    r_ankle_roll: 0.101}
- beat: 5.75
  pose: {head_pan: -0.0047, head_tilt: 0.0345, l_shoulder_pitch: -0.0745, l_shoulder_roll: 0.3079, l_elbow: 1.2646, r_shoulder_pitch: 0.3362, r_shoulder_roll: -0.594, r_elbow: 1.1953, l_hip_yaw: -0.0936,
    l_hip_roll: 0.2939, l_hip_pitch: 0.5803, l_knee: 0.6801, l_ankle_pitch: 0.3272, l_ankle_roll: -0.1943, r_hip_yaw: -0.1592, r_hip_roll: 0.0061, r_hip_pitch: 0.6262, r_knee: 0.5531, r_ankle_pitch: 0.1444,
    r_ankle_roll: 0.1008}
- beat: 5.875
  pose: {head_pan: -0.0051, head_tilt: 0.0426, l_shoulder_pitch: 0.0504, l_shoulder_roll: 0.2635, l_elbow: 1.243, r_shoulder_pitch: 0.2633, r_shoulder_roll: -0.4929, r_elbow: 1.1033, l_hip_yaw: -0.0762,
    l_hip_roll: 0.2598, l_hip_pitch: 0.5941, l_knee: 0.6686, l_ankle_pitch: 0.3166, l_ankle_roll: -0.183, r_hip_yaw: -0.1458, r_hip_roll: -0.0257, r_hip_pitch: 0.6555, r_knee: 0.5538, r_ankle_pitch: 0.1324,
    r_ankle_roll: 0.1107}
- beat: 6
  pose: {head_pan: -0.0025, head_tilt: 0.0559, l_shoulder_pitch: 0.1345, l_shoulder_roll: 0.224, l_elbow: 1.2314, r_shoulder_pitch: 0.2432, r_shoulder_roll: -0.394, r_elbow: 1.0044, l_hip_yaw: -0.0539,
    l_hip_roll: 0.2047, l_hip_pitch: 0.5968, l_knee: 0.6522, l_ankle_pitch: 0.3075, l_ankle_roll: -0.1647, r_hip_yaw: -0.1264, r_hip_roll: -0.0787, r_hip_pitch: 0.6856, r_knee: 0.5612, r_ankle_pitch: 0.1234,
    r_ankle_roll: 0.1277}
- beat: 6.125
  pose: {head_pan: -0.001, head_tilt: 0.0725, l_shoulder_pitch: 0.189, l_shoulder_roll: 0.1953, l_elbow: 1.2306, r_shoulder_pitch: 0.2489, r_shoulder_roll: -0.2964, r_elbow: 0.9003, l_hip_yaw: -0.0262,
    l_hip_roll: 0.1295, l_hip_pitch: 0.5886, l_knee: 0.6291, l_ankle_pitch: 0.299, l_ankle_roll: -0.14, r_hip_yaw: -0.1012, r_hip_roll: -0.1525, r_hip_pitch: 0.7167, r_knee: 0.5738, r_ankle_pitch: 0.1168,
    r_ankle_roll: 0.1516}
- beat: 6.25
  pose: {head_pan: -0.0074, head_tilt: 0.0879, l_shoulder_pitch: 0.209, l_shoulder_roll: 0.1885, l_elbow: 1.2313, r_shoulder_pitch: 0.2728, r_shoulder_roll: -0.2023, r_elbow: 0.7872, l_hip_yaw: 0.0131,
    l_hip_roll: 0.0285, l_hip_pitch: 0.5641, l_knee: 0.5973, l_ankle_pitch: 0.2928, l_ankle_roll: -0.1076, r_hip_yaw: -0.064, r_hip_roll: -0.2543, r_hip_pitch: 0.7475, r_knee: 0.5914, r_ankle_pitch: 0.1124,
    r_ankle_roll: 0.1852}
- beat: 6.375
  pose: {head_pan: -0.0201, head_tilt: 0.0883, l_shoulder_pitch: 0.2016, l_shoulder_roll: 0.2017, l_elbow: 1.2041, r_shoulder_pitch: 0.3054, r_shoulder_roll: -0.1388, r_elbow: 0.7016, l_hip_yaw: 0.0592,
    l_hip_roll: -0.0737, l_hip_pitch: 0.5294, l_knee: 0.5693, l_ankle_pitch: 0.2937, l_ankle_roll: -0.0755, r_hip_yaw: -0.0196, r_hip_roll: -0.3605, r_hip_pitch: 0.7706, r_knee: 0.612, r_ankle_pitch: 0.1123,
    r_ankle_roll: 0.2212}
- beat: 6.5
  pose: {head_pan: -0.016, head_tilt: 0.0695, l_shoulder_pitch: 0.1929, l_shoulder_roll: 0.1976, l_elbow: 1.1531, r_shoulder_pitch: 0.3193, r_shoulder_roll: -0.1321, r_elbow: 0.6955, l_hip_yaw: 0.0814,
    l_hip_roll: -0.1307, l_hip_pitch: 0.5064, l_knee: 0.5585, l_ankle_pitch: 0.2983, l_ankle_roll: -0.0575, r_hip_yaw: 0.0022, r_hip_roll: -0.4215, r_hip_pitch: 0.7802, r_knee: 0.6308, r_ankle_pitch: 0.1187,
    r_ankle_roll: 0.243}
- beat: 6.625
  pose: {head_pan: 0.0006, head_tilt: 0.0425, l_shoulder_pitch: 0.1874, l_shoulder_roll: 0.1813, l_elbow: 1.1667, r_shoulder_pitch: 0.2819, r_shoulder_roll: -0.159, r_elbow: 0.7523, l_hip_yaw: 0.076, l_hip_roll: -0.1179,
    l_hip_pitch: 0.5011, l_knee: 0.5667, l_ankle_pitch: 0.3046, l_ankle_roll: -0.0607, r_hip_yaw: -0.0005, r_hip_roll: -0.4086, r_hip_pitch: 0.769, r_knee: 0.6365, r_ankle_pitch: 0.1268, r_ankle_roll: 0.239}
- beat: 6.75
  pose: {head_pan: 0.0085, head_tilt: 0.0151, l_shoulder_pitch: 0.1918, l_shoulder_roll: 0.1781, l_elbow: 1.268, r_shoulder_pitch: 0.2202, r_shoulder_roll: -0.1885, r_elbow: 0.822, l_hip_yaw: 0.0666, l_hip_roll: -0.0463,
    l_hip_pitch: 0.5157, l_knee: 0.5954, l_ankle_pitch: 0.3159, l_ankle_roll: -0.0829, r_hip_yaw: -0.006, r_hip_roll: -0.3335, r_hip_pitch: 0.7446, r_knee: 0.6194, r_ankle_pitch: 0.1251, r_ankle_roll: 0.2128}
- beat: 6.875
  pose: {head_pan: 0.0099, head_tilt: -0.0016, l_shoulder_pitch: 0.2212, l_shoulder_roll: 0.1715, l_elbow: 1.3866, r_shoulder_pitch: 0.166, r_shoulder_roll: -0.2241, r_elbow: 0.8524, l_hip_yaw: 0.0516,
    l_hip_roll: 0.0346, l_hip_pitch: 0.5406, l_knee: 0.6244, l_ankle_pitch: 0.3232, l_ankle_roll: -0.1083, r_hip_yaw: -0.0193, r_hip_roll: -0.2494, r_hip_pitch: 0.7233, r_knee: 0.594, r_ankle_pitch: 0.1179,
    r_ankle_roll: 0.1841}
- beat: 7
  pose: {head_pan: 0.009, head_tilt: -0.01, l_shoulder_pitch: 0.2591, l_shoulder_roll: 0.1618, l_elbow: 1.4887, r_shoulder_pitch: 0.1171, r_shoulder_roll: -0.2618, r_elbow: 0.8396, l_hip_yaw: 0.0335, l_hip_roll: 0.1058,
    l_hip_pitch: 0.5627, l_knee: 0.647, l_ankle_pitch: 0.3275, l_ankle_roll: -0.131, r_hip_yaw: -0.0371, r_hip_roll: -0.1766, r_hip_pitch: 0.7047, r_knee: 0.5713, r_ankle_pitch: 0.1124, r_ankle_roll: 0.1599}
- beat: 7.125
  pose: {head_pan: 0.0064, head_tilt: -0.0158, l_shoulder_pitch: 0.2928, l_shoulder_roll: 0.1531, l_elbow: 1.5796, r_shoulder_pitch: 0.0661, r_shoulder_roll: -0.2999, r_elbow: 0.7906, l_hip_yaw: 0.0155,
    l_hip_roll: 0.1732, l_hip_pitch: 0.5795, l_knee: 0.6676, l_ankle_pitch: 0.3329, l_ankle_roll: -0.1528, r_hip_yaw: -0.0547, r_hip_roll: -0.1088, r_hip_pitch: 0.6841, r_knee: 0.5513, r_ankle_pitch: 0.1099,
    r_ankle_roll: 0.1378}
- beat: 7.25
  pose: {head_pan: 0.0014, head_tilt: -0.0232, l_shoulder_pitch: 0.3132, l_shoulder_roll: 0.1456, l_elbow: 1.6523, r_shoulder_pitch: 0.0086, r_shoulder_roll: -0.3401, r_elbow: 0.6968, l_hip_yaw: 0.0021,
    l_hip_roll: 0.2385, l_hip_pitch: 0.5861, l_knee: 0.6906, l_ankle_pitch: 0.3448, l_ankle_roll: -0.1741, r_hip_yaw: -0.0665, r_hip_roll: -0.0448, r_hip_pitch: 0.6573, r_knee: 0.536, r_ankle_pitch: 0.1125,
    r_ankle_roll: 0.1173}
- beat: 7.375
  pose: {head_pan: -0.0053, head_tilt: -0.0367, l_shoulder_pitch: 0.3213, l_shoulder_roll: 0.1351, l_elbow: 1.6892, r_shoulder_pitch: -0.0588, r_shoulder_roll: -0.3869, r_elbow: 0.5976, l_hip_yaw: 0.0005,
    l_hip_roll: 0.2859, l_hip_pitch: 0.5748, l_knee: 0.7144, l_ankle_pitch: 0.3654, l_ankle_roll: -0.1892, r_hip_yaw: -0.0641, r_hip_roll: 0.0001, r_hip_pitch: 0.6256, r_knee: 0.5304, r_ankle_pitch: 0.1213,
    r_ankle_roll: 0.1036}
- beat: 7.5
  pose: {head_pan: -0.0087, head_tilt: -0.0495, l_shoulder_pitch: 0.3316, l_shoulder_roll: 0.1383, l_elbow: 1.7119, r_shoulder_pitch: -0.1607, r_shoulder_roll: -0.4387, r_elbow: 0.6106, l_hip_yaw: 0.0138,
    l_hip_roll: 0.2996, l_hip_pitch: 0.5585, l_knee: 0.7286, l_ankle_pitch: 0.3834, l_ankle_roll: -0.1931, r_hip_yaw: -0.0475, r_hip_roll: 0.0125, r_hip_pitch: 0.6068, r_knee: 0.5305, r_ankle_pitch: 0.1273,
    r_ankle_roll: 0.1003}
- beat: 7.625
  pose: {head_pan: -0.0098, head_tilt: -0.052, l_shoulder_pitch: 0.3359, l_shoulder_roll: 0.183, l_elbow: 1.6956, r_shoulder_pitch: -0.2813, r_shoulder_roll: -0.4411, r_elbow: 0.7518, l_hip_yaw: 0.0324,
    l_hip_roll: 0.2988, l_hip_pitch: 0.5662, l_knee: 0.7306, l_ankle_pitch: 0.3857, l_ankle_roll: -0.1939, r_hip_yaw: -0.0311, r_hip_roll: 0.0123, r_hip_pitch: 0.616, r_knee: 0.5249, r_ankle_pitch: 0.1204,
    r_ankle_roll: 0.0994}
- beat: 7.75
  pose: {head_pan: -0.0117, head_tilt: -0.0618, l_shoulder_pitch: 0.3444, l_shoulder_roll: 0.2308, l_elbow: 1.5933, r_shoulder_pitch: -0.3328, r_shoulder_roll: -0.3828, r_elbow: 0.9144, l_hip_yaw: 0.0382,
    l_hip_roll: 0.2891, l_hip_pitch: 0.5884, l_knee: 0.7205, l_ankle_pitch: 0.3723, l_ankle_roll: -0.1928, r_hip_yaw: -0.0305, r_hip_roll: 0.0043, r_hip_pitch: 0.6411, r_knee: 0.5196, r_ankle_pitch: 0.1087,
    r_ankle_roll: 0.0999}
- beat: 7.875
  pose: {head_pan: -0.0096, head_tilt: -0.083, l_shoulder_pitch: 0.3754, l_shoulder_roll: 0.2447, l_elbow: 1.4716, r_shoulder_pitch: -0.3085, r_shoulder_roll: -0.3315, r_elbow: 1.0479, l_hip_yaw: 0.0305,
    l_hip_roll: 0.266, l_hip_pitch: 0.6073, l_knee: 0.7026, l_ankle_pitch: 0.3518, l_ankle_roll: -0.1863, r_hip_yaw: -0.0426, r_hip_roll: -0.0166, r_hip_pitch: 0.6676, r_knee: 0.5198, r_ankle_pitch: 0.0996,
    r_ankle_roll: 0.1054}
- beat: 8
  pose: {head_pan: -0.0034, head_tilt: -0.1046, l_shoulder_pitch: 0.4085, l_shoulder_roll: 0.2306, l_elbow: 1.363, r_shoulder_pitch: -0.2449, r_shoulder_roll: -0.306, r_elbow: 1.1563, l_hip_yaw: 0.0201,
    l_hip_roll: 0.2381, l_hip_pitch: 0.6205, l_knee: 0.6846, l_ankle_pitch: 0.3323, l_ankle_roll: -0.1772, r_hip_yaw: -0.056, r_hip_roll: -0.0427, r_hip_pitch: 0.6907, r_knee: 0.5224, r_ankle_pitch: 0.0925,
    r_ankle_roll: 0.1135}
- beat: 8.125
  pose: {head_pan: 0.0063, head_tilt: -0.1197, l_shoulder_pitch: 0.4248, l_shoulder_roll: 0.2038, l_elbow: 1.253, r_shoulder_pitch: -0.1553, r_shoulder_roll: -0.2928, r_elbow: 1.2608, l_hip_yaw: 0.012,
    l_hip_roll: 0.2067, l_hip_pitch: 0.6325, l_knee: 0.6671, l_ankle_pitch: 0.3139, l_ankle_roll: -0.1666, r_hip_yaw: -0.0672, r_hip_roll: -0.0723, r_hip_pitch: 0.7143, r_knee: 0.5249, r_ankle_pitch: 0.0849,
    r_ankle_roll: 0.1234}
- beat: 8.25
  pose: {head_pan: 0.0197, head_tilt: -0.1184, l_shoulder_pitch: 0.4009, l_shoulder_roll: 0.1782, l_elbow: 1.1194, r_shoulder_pitch: -0.0278, r_shoulder_roll: -0.2761, r_elbow: 1.3777, l_hip_yaw: 0.004,
    l_hip_roll: 0.1709, l_hip_pitch: 0.6475, l_knee: 0.6459, l_ankle_pitch: 0.2928, l_ankle_roll: -0.1547, r_hip_yaw: -0.0794, r_hip_roll: -0.1062, r_hip_pitch: 0.7439, r_knee: 0.5279, r_ankle_pitch: 0.0758,
    r_ankle_roll: 0.1347}
- beat: 8.375
  pose: {head_pan: 0.0323, head_tilt: -0.0895, l_shoulder_pitch: 0.3329, l_shoulder_roll: 0.1775, l_elbow: 0.9587, r_shoulder_pitch: 0.1392, r_shoulder_roll: -0.2447, r_elbow: 1.5152, l_hip_yaw: -0.0191,
    l_hip_roll: 0.1386, l_hip_pitch: 0.6636, l_knee: 0.6147, l_ankle_pitch: 0.2639, l_ankle_roll: -0.1449, r_hip_yaw: -0.1079, r_hip_roll: -0.137, r_hip_pitch: 0.7783, r_knee: 0.538, r_ankle_pitch: 0.0726,
    r_ankle_roll: 0.1446}
- beat: 8.5
  pose: {head_pan: 0.0389, head_tilt: -0.0461, l_shoulder_pitch: 0.2612, l_shoulder_roll: 0.1984, l_elbow: 0.8133, r_shoulder_pitch: 0.3309, r_shoulder_roll: -0.2387, r_elbow: 1.6621, l_hip_yaw: -0.0659,
    l_hip_roll: 0.1092, l_hip_pitch: 0.6646, l_knee: 0.5754, l_ankle_pitch: 0.2325, l_ankle_roll: -0.1365, r_hip_yaw: -0.1581, r_hip_roll: -0.1669, r_hip_pitch: 0.8037, r_knee: 0.566, r_ankle_pitch: 0.0867,
    r_ankle_roll: 0.1545}
- beat: 8.625
  pose: {head_pan: 0.0307, head_tilt: -0.0373, l_shoulder_pitch: 0.2245, l_shoulder_roll: 0.215, l_elbow: 0.7282, r_shoulder_pitch: 0.5169, r_shoulder_roll: -0.3038, r_elbow: 1.7156, l_hip_yaw: -0.0951,
    l_hip_roll: 0.0714, l_hip_pitch: 0.6491, l_knee: 0.5514, l_ankle_pitch: 0.2182, l_ankle_roll: -0.1236, r_hip_yaw: -0.1869, r_hip_roll: -0.2068, r_hip_pitch: 0.8129, r_knee: 0.5934, r_ankle_pitch: 0.1026,
    r_ankle_roll: 0.1691}
- beat: 8.75
  pose: {head_pan: 0.011, head_tilt: -0.0704, l_shoulder_pitch: 0.2361, l_shoulder_roll: 0.2254, l_elbow: 0.6801, r_shoulder_pitch: 0.6383, r_shoulder_roll: -0.3901, r_elbow: 1.6422, l_hip_yaw: -0.0789,
    l_hip_roll: 0.055, l_hip_pitch: 0.6479, l_knee: 0.5582, l_ankle_pitch: 0.2235, l_ankle_roll: -0.1167, r_hip_yaw: -0.1702, r_hip_roll: -0.223, r_hip_pitch: 0.8137, r_knee: 0.5871, r_ankle_pitch: 0.0944,
    r_ankle_roll: 0.1758}
- beat: 8.875
  pose: {head_pan: 0.0025, head_tilt: -0.1051, l_shoulder_pitch: 0.2722, l_shoulder_roll: 0.2179, l_elbow: 0.6514, r_shoulder_pitch: 0.6596, r_shoulder_roll: -0.4349, r_elbow: 1.5391, l_hip_yaw: -0.046,
    l_hip_roll: 0.0687, l_hip_pitch: 0.6613, l_knee: 0.5818, l_ankle_pitch: 0.2369, l_ankle_roll: -0.1199, r_hip_yaw: -0.1375, r_hip_roll: -0.208, r_hip_pitch: 0.8096, r_knee: 0.5612, r_ankle_pitch: 0.0745,
    r_ankle_roll: 0.1713}
- beat: 9
  pose: {head_pan: 0.0047, head_tilt: -0.127, l_shoulder_pitch: 0.3144, l_shoulder_roll: 0.1862, l_elbow: 0.6328, r_shoulder_pitch: 0.6167, r_shoulder_roll: -0.4311, r_elbow: 1.4403, l_hip_yaw: -0.0157,
    l_hip_roll: 0.0944, l_hip_pitch: 0.678, l_knee: 0.6087, l_ankle_pitch: 0.2515, l_ankle_roll: -0.1276, r_hip_yaw: -0.1076, r_hip_roll: -0.1811, r_hip_pitch: 0.8035, r_knee: 0.5349, r_ankle_pitch: 0.0561,
    r_ankle_roll: 0.1627}
- beat: 9.125
  pose: {head_pan: 0.0096, head_tilt: -0.1385, l_shoulder_pitch: 0.3577, l_shoulder_roll: 0.1321, l_elbow: 0.6184, r_shoulder_pitch: 0.5493, r_shoulder_roll: -0.3873, r_elbow: 1.3346, l_hip_yaw: 0.0124,
    l_hip_roll: 0.1228, l_hip_pitch: 0.6959, l_knee: 0.6364, l_ankle_pitch: 0.2662, l_ankle_roll: -0.1366, r_hip_yaw: -0.0803, r_hip_roll: -0.1519, r_hip_pitch: 0.7979, r_knee: 0.5106, r_ankle_pitch: 0.0397,
    r_ankle_roll: 0.1532}
- beat: 9.25
  pose: {head_pan: 0.0116, head_tilt: -0.1378, l_shoulder_pitch: 0.3938, l_shoulder_roll: 0.0569, l_elbow: 0.6161, r_shoulder_pitch: 0.4774, r_shoulder_roll: -0.2934, r_elbow: 1.2018, l_hip_yaw: 0.0383,
    l_hip_roll: 0.1454, l_hip_pitch: 0.7148, l_knee: 0.6606, l_ankle_pitch: 0.2786, l_ankle_roll: -0.144, r_hip_yaw: -0.056, r_hip_roll: -0.1287, r_hip_pitch: 0.7973, r_knee: 0.4899, r_ankle_pitch: 0.0246,
    r_ankle_roll: 0.1457}
- beat: 9.375
  pose: {head_pan: 0.0051, head_tilt: -0.1245, l_shoulder_pitch: 0.3968, l_shoulder_roll: 0.0008, l_elbow: 0.6511, r_shoulder_pitch: 0.4386, r_shoulder_roll: -0.1671, r_elbow: 1.0349, l_hip_yaw: 0.0506,
    l_hip_roll: 0.1318, l_hip_pitch: 0.7241, l_knee: 0.6597, l_ankle_pitch: 0.2776, l_ankle_roll: -0.1404, r_hip_yaw: -0.0465, r_hip_roll: -0.1415, r_hip_pitch: 0.811, r_knee: 0.4847, r_ankle_pitch: 0.0163,
    r_ankle_roll: 0.1495}
- beat: 9.5
  pose: {head_pan: -0.0106, head_tilt: -0.1063, l_shoulder_pitch: 0.3654, l_shoulder_roll: 0.0143, l_elbow: 0.6987, r_shoulder_pitch: 0.4553, r_shoulder_roll: -0.0583, r_elbow: 0.8569, l_hip_yaw: 0.0428,
    l_hip_roll: 0.057, l_hip_pitch: 0.7037, l_knee: 0.6175, l_ankle_pitch: 0.2588, l_ankle_roll: -0.1174, r_hip_yaw: -0.057, r_hip_roll: -0.2165, r_hip_pitch: 0.8378, r_knee: 0.5076, r_ankle_pitch: 0.023,
    r_ankle_roll: 0.1735}
- beat: 9.625
  pose: {head_pan: -0.0318, head_tilt: -0.0957, l_shoulder_pitch: 0.3512, l_shoulder_roll: 0.0587, l_elbow: 0.6562, r_shoulder_pitch: 0.4772, r_shoulder_roll: 0.0215, r_elbow: 0.7334, l_hip_yaw: 0.0452,
    l_hip_roll: -0.0214, l_hip_pitch: 0.6619, l_knee: 0.5804, l_ankle_pitch: 0.2515, l_ankle_roll: -0.0937, r_hip_yaw: -0.0538, r_hip_roll: -0.2977, r_hip_pitch: 0.8489, r_knee: 0.5386, r_ankle_pitch: 0.0385,
    r_ankle_roll: 0.1993}
- beat: 9.75
  pose: {head_pan: -0.0416, head_tilt: -0.097, l_shoulder_pitch: 0.3624, l_shoulder_roll: 0.0892, l_elbow: 0.5607, r_shoulder_pitch: 0.4794, r_shoulder_roll: 0.0438, r_elbow: 0.7014, l_hip_yaw: 0.0601,
    l_hip_roll: -0.0394, l_hip_pitch: 0.638, l_knee: 0.5802, l_ankle_pitch: 0.2614, l_ankle_roll: -0.0886, r_hip_yaw: -0.0356, r_hip_roll: -0.3176, r_hip_pitch: 0.8387, r_knee: 0.5485, r_ankle_pitch: 0.0461,
    r_ankle_roll: 0.205}
- beat: 9.875
  pose: {head_pan: -0.0349, head_tilt: -0.0985, l_shoulder_pitch: 0.3758, l_shoulder_roll: 0.0985, l_elbow: 0.5115, r_shoulder_pitch: 0.4737, r_shoulder_roll: 0.0022, r_elbow: 0.7137, l_hip_yaw: 0.0653,
    l_hip_roll: -0.0204, l_hip_pitch: 0.643, l_knee: 0.5931, l_ankle_pitch: 0.2681, l_ankle_roll: -0.0942, r_hip_yaw: -0.0294, r_hip_roll: -0.2981, r_hip_pitch: 0.8307, r_knee: 0.541, r_ankle_pitch: 0.0434,
    r_ankle_roll: 0.1987}
- beat: 10
  pose: {head_pan: -0.0235, head_tilt: -0.0993, l_shoulder_pitch: 0.3843, l_shoulder_roll: 0.0954, l_elbow: 0.5198, r_shoulder_pitch: 0.4578, r_shoulder_roll: -0.0708, r_elbow: 0.7282, l_hip_yaw: 0.0616,
    l_hip_roll: 0.0131, l_hip_pitch: 0.6638, l_knee: 0.6087, l_ankle_pitch: 0.2702, l_ankle_roll: -0.1038, r_hip_yaw: -0.0339, r_hip_roll: -0.2631, r_hip_pitch: 0.828, r_knee: 0.5273, r_ankle_pitch: 0.0365,
    r_ankle_roll: 0.1881}
- beat: 10.125
  pose: {head_pan: -0.0139, head_tilt: -0.1017, l_shoulder_pitch: 0.3893, l_shoulder_roll: 0.083, l_elbow: 0.5625, r_shoulder_pitch: 0.4263, r_shoulder_roll: -0.1589, r_elbow: 0.7281, l_hip_yaw: 0.054,
    l_hip_roll: 0.0618, l_hip_pitch: 0.6931, l_knee: 0.6287, l_ankle_pitch: 0.2718, l_ankle_roll: -0.1182, r_hip_yaw: -0.0433, r_hip_roll: -0.2127, r_hip_pitch: 0.8247, r_knee: 0.51, r_ankle_pitch: 0.0286,
    r_ankle_roll: 0.1728}
- beat: 10.25
  pose: {head_pan: -0.0085, head_tilt: -0.1053, l_shoulder_pitch: 0.3925, l_shoulder_roll: 0.0523, l_elbow: 0.6306, r_shoulder_pitch: 0.3654, r_shoulder_roll: -0.2638, r_elbow: 0.6969, l_hip_yaw: 0.0418,
    l_hip_roll: 0.1399, l_hip_pitch: 0.7346, l_knee: 0.6563, l_ankle_pitch: 0.2739, l_ankle_roll: -0.1424, r_hip_yaw: -0.0587, r_hip_roll: -0.1333, r_hip_pitch: 0.8175, r_knee: 0.4861, r_ankle_pitch: 0.02,
    r_ankle_roll: 0.1485}
- beat: 10.375
  pose: {head_pan: -0.009, head_tilt: -0.1059, l_shoulder_pitch: 0.3965, l_shoulder_roll: 0.0063, l_elbow: 0.6909, r_shoulder_pitch: 0.2631, r_shoulder_roll: -0.3572, r_elbow: 0.6399, l_hip_yaw: 0.0253,
    l_hip_roll: 0.2506, l_hip_pitch: 0.7887, l_knee: 0.6865, l_ankle_pitch: 0.2739, l_ankle_roll: -0.1785, r_hip_yaw: -0.0817, r_hip_roll: -0.023, r_hip_pitch: 0.8073, r_knee: 0.456, r_ankle_pitch: 0.0119,
    r_ankle_roll: 0.1147}
- beat: 10.5
  pose: {head_pan: -0.0155, head_tilt: -0.1024, l_shoulder_pitch: 0.3971, l_shoulder_roll: -0.0078, l_elbow: 0.6939, r_shoulder_pitch: 0.139, r_shoulder_roll: -0.3717, r_elbow: 0.6315, l_hip_yaw: 0.0049,
    l_hip_roll: 0.3644, l_hip_pitch: 0.8318, l_knee: 0.7043, l_ankle_pitch: 0.2707, l_ankle_roll: -0.2187, r_hip_yaw: -0.1102, r_hip_roll: 0.0875, r_hip_pitch: 0.7943, r_knee: 0.4364, r_ankle_pitch: 0.0139,
    r_ankle_roll: 0.0798}
- beat: 10.625
  pose: {head_pan: -0.0238, head_tilt: -0.1007, l_shoulder_pitch: 0.3857, l_shoulder_roll: 0.0187, l_elbow: 0.6503, r_shoulder_pitch: 0.0648, r_shoulder_roll: -0.3237, r_elbow: 0.7026, l_hip_yaw: -0.0302,
    l_hip_roll: 0.4132, l_hip_pitch: 0.8234, l_knee: 0.6948, l_ankle_pitch: 0.2648, l_ankle_roll: -0.2375, r_hip_yaw: -0.1455, r_hip_roll: 0.1324, r_hip_pitch: 0.7757, r_knee: 0.4498, r_ankle_pitch: 0.0359,
    r_ankle_roll: 0.0643}
- beat: 10.75
  pose: {head_pan: -0.0277, head_tilt: -0.0999, l_shoulder_pitch: 0.3761, l_shoulder_roll: 0.0628, l_elbow: 0.6002, r_shoulder_pitch: 0.0817, r_shoulder_roll: -0.2804, r_elbow: 0.7942, l_hip_yaw: -0.0618,
    l_hip_roll: 0.3743, l_hip_pitch: 0.7793, l_knee: 0.6681, l_ankle_pitch: 0.2579, l_ankle_roll: -0.225, r_hip_yaw: -0.1694, r_hip_roll: 0.0932, r_hip_pitch: 0.7656, r_knee: 0.4823, r_ankle_pitch: 0.0602,
    r_ankle_roll: 0.0748}
- beat: 10.875
  pose: {head_pan: -0.0264, head_tilt: -0.0965, l_shoulder_pitch: 0.3809, l_shoulder_roll: 0.1236, l_elbow: 0.5495, r_shoulder_pitch: 0.155, r_shoulder_roll: -0.2374, r_elbow: 0.8655, l_hip_yaw: -0.0677,
    l_hip_roll: 0.3032, l_hip_pitch: 0.748, l_knee: 0.6419, l_ankle_pitch: 0.2493, l_ankle_roll: -0.2018, r_hip_yaw: -0.1699, r_hip_roll: 0.0244, r_hip_pitch: 0.7776, r_knee: 0.507, r_ankle_pitch: 0.0678,
    r_ankle_roll: 0.0944}
- beat: 11
  pose: {head_pan: -0.0227, head_tilt: -0.0906, l_shoulder_pitch: 0.3919, l_shoulder_roll: 0.1993, l_elbow: 0.5011, r_shoulder_pitch: 0.2423, r_shoulder_roll: -0.1833, r_elbow: 0.9166, l_hip_yaw: -0.059,
    l_hip_roll: 0.231, l_hip_pitch: 0.7377, l_knee: 0.615, l_ankle_pitch: 0.2356, l_ankle_roll: -0.1794, r_hip_yaw: -0.1613, r_hip_roll: -0.0445, r_hip_pitch: 0.8079, r_knee: 0.5207, r_ankle_pitch: 0.0618,
    r_ankle_roll: 0.1141}
- beat: 11.125
  pose: {head_pan: -0.0183, head_tilt: -0.0852, l_shoulder_pitch: 0.3975, l_shoulder_roll: 0.292, l_elbow: 0.4593, r_shoulder_pitch: 0.3318, r_shoulder_roll: -0.117, r_elbow: 0.9613, l_hip_yaw: -0.0484,
    l_hip_roll: 0.1556, l_hip_pitch: 0.7377, l_knee: 0.5824, l_ankle_pitch: 0.2158, l_ankle_roll: -0.1568, r_hip_yaw: -0.1543, r_hip_roll: -0.1167, r_hip_pitch: 0.8507, r_knee: 0.5313, r_ankle_pitch: 0.0505,
    r_ankle_roll: 0.1352}
- beat: 11.25
  pose: {head_pan: -0.0153, head_tilt: -0.0851, l_shoulder_pitch: 0.3798, l_shoulder_roll: 0.4159, l_elbow: 0.4414, r_shoulder_pitch: 0.4214, r_shoulder_roll: -0.0394, r_elbow: 1.0133, l_hip_yaw: -0.0387,
    l_hip_roll: 0.0669, l_hip_pitch: 0.7405, l_knee: 0.5421, l_ankle_pitch: 0.1914, l_ankle_roll: -0.1308, r_hip_yaw: -0.1514, r_hip_roll: -0.2032, r_hip_pitch: 0.9052, r_knee: 0.5448, r_ankle_pitch: 0.0379,
    r_ankle_roll: 0.1615}
- beat: 11.375
  pose: {head_pan: -0.0156, head_tilt: -0.0944, l_shoulder_pitch: 0.3082, l_shoulder_roll: 0.5619, l_elbow: 0.4985, r_shoulder_pitch: 0.4845, r_shoulder_roll: 0.007, r_elbow: 1.0912, l_hip_yaw: -0.03, l_hip_roll: -0.0296,
    l_hip_pitch: 0.7321, l_knee: 0.5053, l_ankle_pitch: 0.1745, l_ankle_roll: -0.1021, r_hip_yaw: -0.1499, r_hip_roll: -0.3006, r_hip_pitch: 0.9537, r_knee: 0.565, r_ankle_pitch: 0.0328, r_ankle_roll: 0.1932}
- beat: 11.5
  pose: {head_pan: -0.0135, head_tilt: -0.1041, l_shoulder_pitch: 0.183, l_shoulder_roll: 0.6748, l_elbow: 0.6535, r_shoulder_pitch: 0.482, r_shoulder_roll: -0.0601, r_elbow: 1.1633, l_hip_yaw: -0.0212,
    l_hip_roll: -0.1228, l_hip_pitch: 0.7009, l_knee: 0.4827, l_ankle_pitch: 0.1759, l_ankle_roll: -0.0718, r_hip_yaw: -0.1453, r_hip_roll: -0.3991, r_hip_pitch: 0.975, r_knee: 0.5911, r_ankle_pitch: 0.0426,
    r_ankle_roll: 0.2291}
- beat: 11.625
  pose: {head_pan: -0.0103, head_tilt: -0.1168, l_shoulder_pitch: 0.0565, l_shoulder_roll: 0.7501, l_elbow: 0.8409, r_shoulder_pitch: 0.4109, r_shoulder_roll: -0.1955, r_elbow: 1.1277, l_hip_yaw: -0.004,
    l_hip_roll: -0.1876, l_hip_pitch: 0.6486, l_knee: 0.4804, l_ankle_pitch: 0.1974, l_ankle_roll: -0.0488, r_hip_yaw: -0.1251, r_hip_roll: -0.4712, r_hip_pitch: 0.9578, r_knee: 0.6186, r_ankle_pitch: 0.066,
    r_ankle_roll: 0.257}
- beat: 11.75
  pose: {head_pan: -0.0125, head_tilt: -0.1369, l_shoulder_pitch: 0.0079, l_shoulder_roll: 0.8528, l_elbow: 1.0087, r_shoulder_pitch: 0.3172, r_shoulder_roll: -0.2892, r_elbow: 1.0102, l_hip_yaw: 0.0108,
    l_hip_roll: -0.1916, l_hip_pitch: 0.6021, l_knee: 0.4946, l_ankle_pitch: 0.2235, l_ankle_roll: -0.0459, r_hip_yaw: -0.1, r_hip_roll: -0.4791, r_hip_pitch: 0.9144, r_knee: 0.6373, r_ankle_pitch: 0.0909,
    r_ankle_roll: 0.26}
- beat: 11.875
  pose: {head_pan: -0.0135, head_tilt: -0.1513, l_shoulder_pitch: 0.0346, l_shoulder_roll: 0.9684, l_elbow: 1.1428, r_shoulder_pitch: 0.2272, r_shoulder_roll: -0.3398, r_elbow: 0.9077, l_hip_yaw: 0.005,
    l_hip_roll: -0.168, l_hip_pitch: 0.5857, l_knee: 0.5036, l_ankle_pitch: 0.2328, l_ankle_roll: -0.0524, r_hip_yaw: -0.0986, r_hip_roll: -0.4554, r_hip_pitch: 0.8872, r_knee: 0.6452, r_ankle_pitch: 0.1053,
    r_ankle_roll: 0.2513}
- beat: 12
  pose: {head_pan: -0.0095, head_tilt: -0.1573, l_shoulder_pitch: 0.0655, l_shoulder_roll: 1.073, l_elbow: 1.2527, r_shoulder_pitch: 0.1361, r_shoulder_roll: -0.374, r_elbow: 0.8614, l_hip_yaw: -0.0115,
    l_hip_roll: -0.1515, l_hip_pitch: 0.5923, l_knee: 0.5019, l_ankle_pitch: 0.2278, l_ankle_roll: -0.057, r_hip_yaw: -0.1146, r_hip_roll: -0.4375, r_hip_pitch: 0.8861, r_knee: 0.6465, r_ankle_pitch: 0.1088,
    r_ankle_roll: 0.2454}
- beat: 12.125
  pose: {head_pan: -0.0027, head_tilt: -0.1601, l_shoulder_pitch: 0.0586, l_shoulder_roll: 1.1728, l_elbow: 1.3601, r_shoulder_pitch: 0.0339, r_shoulder_roll: -0.4093, r_elbow: 0.8668, l_hip_yaw: -0.0255,
    l_hip_roll: -0.1451, l_hip_pitch: 0.6081, l_knee: 0.4963, l_ankle_pitch: 0.2186, l_ankle_roll: -0.0583, r_hip_yaw: -0.1318, r_hip_roll: -0.4293, r_hip_pitch: 0.8982, r_knee: 0.6428, r_ankle_pitch: 0.1054,
    r_ankle_roll: 0.2436}
- beat: 12.25
  pose: {head_pan: 0.0037, head_tilt: -0.1629, l_shoulder_pitch: -0.0114, l_shoulder_roll: 1.2749, l_elbow: 1.4737, r_shoulder_pitch: -0.0949, r_shoulder_roll: -0.4665, r_elbow: 0.9318, l_hip_yaw: -0.0266,
    l_hip_roll: -0.1432, l_hip_pitch: 0.6265, l_knee: 0.4943, l_ankle_pitch: 0.2133, l_ankle_roll: -0.0577, r_hip_yaw: -0.1371, r_hip_roll: -0.4255, r_hip_pitch: 0.9122, r_knee: 0.6302, r_ankle_pitch: 0.0949,
    r_ankle_roll: 0.2437}
- beat: 12.375
  pose: {head_pan: 0.0056, head_tilt: -0.1657, l_shoulder_pitch: -0.1128, l_shoulder_roll: 1.3586, l_elbow: 1.5334, r_shoulder_pitch: -0.2324, r_shoulder_roll: -0.5791, r_elbow: 1.0515, l_hip_yaw: 0.0024,
    l_hip_roll: -0.1381, l_hip_pitch: 0.627, l_knee: 0.509, l_ankle_pitch: 0.2271, l_ankle_roll: -0.0575, r_hip_yaw: -0.1073, r_hip_roll: -0.4192, r_hip_pitch: 0.9019, r_knee: 0.6087, r_ankle_pitch: 0.0823,
    r_ankle_roll: 0.2427}
- beat: 12.5
  pose: {head_pan: 0.004, head_tilt: -0.1617, l_shoulder_pitch: -0.0912, l_shoulder_roll: 1.3555, l_elbow: 1.4366, r_shoulder_pitch: -0.2689, r_shoulder_roll: -0.7268, r_elbow: 1.2142, l_hip_yaw: 0.0544,
    l_hip_roll: -0.1308, l_hip_pitch: 0.5875, l_knee: 0.5383, l_ankle_pitch: 0.2627, l_ankle_roll: -0.0585, r_hip_yaw: -0.0446, r_hip_roll: -0.4146, r_hip_pitch: 0.8539, r_knee: 0.5991, r_ankle_pitch: 0.0842,
    r_ankle_roll: 0.241}
- beat: 12.625
  pose: {head_pan: -0.0021, head_tilt: -0.1452, l_shoulder_pitch: 0.0465, l_shoulder_roll: 1.224, l_elbow: 1.257, r_shoulder_pitch: -0.1506, r_shoulder_roll: -0.7948, r_elbow: 1.3868, l_hip_yaw: 0.0898,
    l_hip_roll: -0.1259, l_hip_pitch: 0.5297, l_knee: 0.5585, l_ankle_pitch: 0.2947, l_ankle_roll: -0.0601, r_hip_yaw: 0.005, r_hip_roll: -0.4143, r_hip_pitch: 0.7995, r_knee: 0.6152, r_ankle_pitch: 0.1045,
    r_ankle_roll: 0.2398}
- beat: 12.75
  pose: {head_pan: -0.012, head_tilt: -0.1226, l_shoulder_pitch: 0.1257, l_shoulder_roll: 1.0625, l_elbow: 1.0895, r_shoulder_pitch: 0.0084, r_shoulder_roll: -0.7721, r_elbow: 1.4762, l_hip_yaw: 0.1042,
    l_hip_roll: -0.1299, l_hip_pitch: 0.4696, l_knee: 0.5649, l_ankle_pitch: 0.3175, l_ankle_roll: -0.0593, r_hip_yaw: 0.0326, r_hip_roll: -0.4231, r_hip_pitch: 0.7536, r_knee: 0.6485, r_ankle_pitch: 0.1366,
    r_ankle_roll: 0.2421}
- beat: 12.875
  pose: {head_pan: -0.0225, head_tilt: -0.1024, l_shoulder_pitch: 0.1081, l_shoulder_roll: 0.9287, l_elbow: 0.9563, r_shoulder_pitch: 0.141, r_shoulder_roll: -0.7313, r_elbow: 1.4581, l_hip_yaw: 0.1133,
    l_hip_roll: -0.1378, l_hip_pitch: 0.4101, l_knee: 0.568, l_ankle_pitch: 0.3389, l_ankle_roll: -0.0568, r_hip_yaw: 0.0542, r_hip_roll: -0.4354, r_hip_pitch: 0.7109, r_knee: 0.6855, r_ankle_pitch: 0.1723,
    r_ankle_roll: 0.2466}
- beat: 13
  pose: {head_pan: -0.0316, head_tilt: -0.0888, l_shoulder_pitch: 0.0397, l_shoulder_roll: 0.8184, l_elbow: 0.8516, r_shoulder_pitch: 0.2435, r_shoulder_roll: -0.7009, r_elbow: 1.3836, l_hip_yaw: 0.1219,
    l_hip_roll: -0.1409, l_hip_pitch: 0.3525, l_knee: 0.5729, l_ankle_pitch: 0.3619, l_ankle_roll: -0.0554, r_hip_yaw: 0.0753, r_hip_roll: -0.4421, r_hip_pitch: 0.6669, r_knee: 0.7199, r_ankle_pitch: 0.208,
    r_ankle_roll: 0.2497}
- beat: 13.125
  pose: {head_pan: -0.0382, head_tilt: -0.0806, l_shoulder_pitch: -0.0472, l_shoulder_roll: 0.7083, l_elbow: 0.761, r_shoulder_pitch: 0.325, r_shoulder_roll: -0.6802, r_elbow: 1.2943, l_hip_yaw: 0.1284,
    l_hip_roll: -0.1379, l_hip_pitch: 0.2916, l_knee: 0.5799, l_ankle_pitch: 0.3875, l_ankle_roll: -0.0555, r_hip_yaw: 0.0954, r_hip_roll: -0.442, r_hip_pitch: 0.6163, r_knee: 0.7537, r_ankle_pitch: 0.2464,
    r_ankle_roll: 0.2508}
- beat: 13.25
  pose: {head_pan: -0.0385, head_tilt: -0.0747, l_shoulder_pitch: -0.1438, l_shoulder_roll: 0.5763, l_elbow: 0.6939, r_shoulder_pitch: 0.3622, r_shoulder_roll: -0.6564, r_elbow: 1.2118, l_hip_yaw: 0.1257,
    l_hip_roll: -0.1253, l_hip_pitch: 0.2219, l_knee: 0.5895, l_ankle_pitch: 0.4174, l_ankle_roll: -0.0583, r_hip_yaw: 0.109, r_hip_roll: -0.4312, r_hip_pitch: 0.5514, r_knee: 0.7888, r_ankle_pitch: 0.2922,
    r_ankle_roll: 0.2485}
- beat: 13.375
  pose: {head_pan: -0.0276, head_tilt: -0.0621, l_shoulder_pitch: -0.198, l_shoulder_roll: 0.431, l_elbow: 0.7147, r_shoulder_pitch: 0.2849, r_shoulder_roll: -0.587, r_elbow: 1.2067, l_hip_yaw: 0.0969,
    l_hip_roll: -0.0922, l_hip_pitch: 0.1644, l_knee: 0.6024, l_ankle_pitch: 0.4428, l_ankle_roll: -0.0676, r_hip_yaw: 0.0951, r_hip_roll: -0.3966, r_hip_pitch: 0.4816, r_knee: 0.8104, r_ankle_pitch: 0.3343,
    r_ankle_roll: 0.237}
- beat: 13.5
  pose: {head_pan: -0.0168, head_tilt: -0.0416, l_shoulder_pitch: -0.139, l_shoulder_roll: 0.3696, l_elbow: 0.8577, r_shoulder_pitch: 0.1191, r_shoulder_roll: -0.5013, r_elbow: 1.2921, l_hip_yaw: 0.0487,
    l_hip_roll: -0.0356, l_hip_pitch: 0.1504, l_knee: 0.62, l_ankle_pitch: 0.4536, l_ankle_roll: -0.0857, r_hip_yaw: 0.0536, r_hip_roll: -0.3355, r_hip_pitch: 0.4348, r_knee: 0.801, r_ankle_pitch: 0.3494,
    r_ankle_roll: 0.2142}
- beat: 13.625
  pose: {head_pan: -0.0167, head_tilt: -0.0246, l_shoulder_pitch: 0.0059, l_shoulder_roll: 0.4635, l_elbow: 1.0438, r_shoulder_pitch: 0.0104, r_shoulder_roll: -0.5426, r_elbow: 1.4024, l_hip_yaw: 0.0186,
    l_hip_roll: 0.0211, l_hip_pitch: 0.1487, l_knee: 0.6393, l_ankle_pitch: 0.4621, l_ankle_roll: -0.1047, r_hip_yaw: 0.0272, r_hip_roll: -0.2753, r_hip_pitch: 0.4041, r_knee: 0.7831, r_ankle_pitch: 0.3496,
    r_ankle_roll: 0.1918}
- beat: 13.75
  pose: {head_pan: -0.0192, head_tilt: -0.0058, l_shoulder_pitch: 0.152, l_shoulder_roll: 0.6148, l_elbow: 1.2087, r_shoulder_pitch: 0.0441, r_shoulder_roll: -0.6503, r_elbow: 1.4858, l_hip_yaw: 0.0157,
    l_hip_roll: 0.0582, l_hip_pitch: 0.132, l_knee: 0.6538, l_ankle_pitch: 0.4749, l_ankle_roll: -0.1174, r_hip_yaw: 0.0297, r_hip_roll: -0.2369, r_hip_pitch: 0.3771, r_knee: 0.7774, r_ankle_pitch: 0.3523,
    r_ankle_roll: 0.1781}
- beat: 13.875
  pose: {head_pan: -0.0214, head_tilt: 0.011, l_shoulder_pitch: 0.2702, l_shoulder_roll: 0.7457, l_elbow: 1.3264, r_shoulder_pitch: 0.1441, r_shoulder_roll: -0.7387, r_elbow: 1.4924, l_hip_yaw: 0.0221,
    l_hip_roll: 0.0779, l_hip_pitch: 0.1095, l_knee: 0.6626, l_ankle_pitch: 0.4874, l_ankle_roll: -0.1241, r_hip_yaw: 0.0416, r_hip_roll: -0.2169, r_hip_pitch: 0.3546, r_knee: 0.7799, r_ankle_pitch: 0.3585,
    r_ankle_roll: 0.1714}
- beat: 14
  pose: {head_pan: -0.0245, head_tilt: 0.024, l_shoulder_pitch: 0.3729, l_shoulder_roll: 0.8475, l_elbow: 1.3833, r_shoulder_pitch: 0.2492, r_shoulder_roll: -0.804, r_elbow: 1.4362, l_hip_yaw: 0.0266, l_hip_roll: 0.0888,
    l_hip_pitch: 0.092, l_knee: 0.6679, l_ankle_pitch: 0.4965, l_ankle_roll: -0.1277, r_hip_yaw: 0.0502, r_hip_roll: -0.206, r_hip_pitch: 0.3385, r_knee: 0.7834, r_ankle_pitch: 0.3642, r_ankle_roll: 0.1681}
- beat: 14.125
  pose: {head_pan: -0.0293, head_tilt: 0.0357, l_shoulder_pitch: 0.4798, l_shoulder_roll: 0.9343, l_elbow: 1.3885, r_shoulder_pitch: 0.3584, r_shoulder_roll: -0.8603, r_elbow: 1.3504, l_hip_yaw: 0.0291,
    l_hip_roll: 0.0978, l_hip_pitch: 0.0827, l_knee: 0.6719, l_ankle_pitch: 0.5021, l_ankle_roll: -0.1306, r_hip_yaw: 0.055, r_hip_roll: -0.1969, r_hip_pitch: 0.3289, r_knee: 0.784, r_ankle_pitch: 0.3666,
    r_ankle_roll: 0.1652}
- beat: 14.25
  pose: {head_pan: -0.0363, head_tilt: 0.0459, l_shoulder_pitch: 0.6096, l_shoulder_roll: 1.008, l_elbow: 1.3404, r_shoulder_pitch: 0.4919, r_shoulder_roll: -0.9115, r_elbow: 1.2418, l_hip_yaw: 0.0308,
    l_hip_roll: 0.1071, l_hip_pitch: 0.0845, l_knee: 0.6752, l_ankle_pitch: 0.5033, l_ankle_roll: -0.1336, r_hip_yaw: 0.0567, r_hip_roll: -0.1874, r_hip_pitch: 0.3281, r_knee: 0.7797, r_ankle_pitch: 0.3631,
    r_ankle_roll: 0.1621}
- beat: 14.375
  pose: {head_pan: -0.0441, head_tilt: 0.0451, l_shoulder_pitch: 0.744, l_shoulder_roll: 1.0502, l_elbow: 1.2926, r_shoulder_pitch: 0.6511, r_shoulder_roll: -0.9451, r_elbow: 1.1568, l_hip_yaw: 0.0323,
    l_hip_roll: 0.1132, l_hip_pitch: 0.0968, l_knee: 0.6769, l_ankle_pitch: 0.4998, l_ankle_roll: -0.1354, r_hip_yaw: 0.056, r_hip_roll: -0.1812, r_hip_pitch: 0.3365, r_knee: 0.7719, r_ankle_pitch: 0.3544,
    r_ankle_roll: 0.1599}
- beat: 14.5
  pose: {head_pan: -0.0508, head_tilt: 0.0245, l_shoulder_pitch: 0.7766, l_shoulder_roll: 1.0716, l_elbow: 1.3591, r_shoulder_pitch: 0.7667, r_shoulder_roll: -0.969, r_elbow: 1.1681, l_hip_yaw: 0.0285,
    l_hip_roll: 0.1123, l_hip_pitch: 0.118, l_knee: 0.6765, l_ankle_pitch: 0.4916, l_ankle_roll: -0.1345, r_hip_yaw: 0.0483, r_hip_roll: -0.1818, r_hip_pitch: 0.3512, r_knee: 0.7622, r_ankle_pitch: 0.3435,
    r_ankle_roll: 0.1604}
- beat: 14.625
  pose: {head_pan: -0.0513, head_tilt: -0.0096, l_shoulder_pitch: 0.6836, l_shoulder_roll: 1.1007, l_elbow: 1.5104, r_shoulder_pitch: 0.7315, r_shoulder_roll: -1.0069, r_elbow: 1.281, l_hip_yaw: 0.0103,
    l_hip_roll: 0.1177, l_hip_pitch: 0.1616, l_knee: 0.6768, l_ankle_pitch: 0.4753, l_ankle_roll: -0.1358, r_hip_yaw: 0.0221, r_hip_roll: -0.1758, r_hip_pitch: 0.3769, r_knee: 0.7419, r_ankle_pitch: 0.3246,
    r_ankle_roll: 0.158}
- beat: 14.75
  pose: {head_pan: -0.0415, head_tilt: -0.0471, l_shoulder_pitch: 0.5846, l_shoulder_roll: 1.1225, l_elbow: 1.6389, r_shoulder_pitch: 0.599, r_shoulder_roll: -1.0124, r_elbow: 1.4254, l_hip_yaw: -0.0239,
    l_hip_roll: 0.1408, l_hip_pitch: 0.212, l_knee: 0.6811, l_ankle_pitch: 0.4576, l_ankle_roll: -0.1442, r_hip_yaw: -0.0205, r_hip_roll: -0.1523, r_hip_pitch: 0.399, r_knee: 0.7162, r_ankle_pitch: 0.3056,
    r_ankle_roll: 0.1489}
- beat: 14.875
  pose: {head_pan: -0.0262, head_tilt: -0.0761, l_shoulder_pitch: 0.5054, l_shoulder_roll: 1.1117, l_elbow: 1.6842, r_shoulder_pitch: 0.4692, r_shoulder_roll: -0.9655, r_elbow: 1.5252, l_hip_yaw: -0.0609,
    l_hip_roll: 0.1624, l_hip_pitch: 0.2504, l_knee: 0.6838, l_ankle_pitch: 0.4423, l_ankle_roll: -0.1528, r_hip_yaw: -0.0635, r_hip_roll: -0.1307, r_hip_pitch: 0.4128, r_knee: 0.6985, r_ankle_pitch: 0.2944,
    r_ankle_roll: 0.1403}
- beat: 15
  pose: {head_pan: -0.0095, head_tilt: -0.0929, l_shoulder_pitch: 0.4252, l_shoulder_roll: 1.0623, l_elbow: 1.6517, r_shoulder_pitch: 0.3595, r_shoulder_roll: -0.8906, r_elbow: 1.5528, l_hip_yaw: -0.0915,
    l_hip_roll: 0.1676, l_hip_pitch: 0.2795, l_knee: 0.6796, l_ankle_pitch: 0.4262, l_ankle_roll: -0.1557, r_hip_yaw: -0.0992, r_hip_roll: -0.1257, r_hip_pitch: 0.4281, r_knee: 0.6903, r_ankle_pitch: 0.2882,
    r_ankle_roll: 0.1378}
- beat: 15.125
  pose: {head_pan: 0.008, head_tilt: -0.1008, l_shoulder_pitch: 0.3313, l_shoulder_roll: 0.9823, l_elbow: 1.5757, r_shoulder_pitch: 0.2516, r_shoulder_roll: -0.8022, r_elbow: 1.5231, l_hip_yaw: -0.1162,
    l_hip_roll: 0.1586, l_hip_pitch: 0.3093, l_knee: 0.6682, l_ankle_pitch: 0.4062, l_ankle_roll: -0.1534, r_hip_yaw: -0.1301, r_hip_roll: -0.1349, r_hip_pitch: 0.4522, r_knee: 0.6866, r_ankle_pitch: 0.2818,
    r_ankle_roll: 0.1406}
- beat: 15.25
  pose: {head_pan: 0.0244, head_tilt: -0.0965, l_shoulder_pitch: 0.2076, l_shoulder_roll: 0.8603, l_elbow: 1.4535, r_shoulder_pitch: 0.1328, r_shoulder_roll: -0.6903, r_elbow: 1.4278, l_hip_yaw: -0.1328,
    l_hip_roll: 0.1367, l_hip_pitch: 0.349, l_knee: 0.6479, l_ankle_pitch: 0.3789, l_ankle_roll: -0.1462, r_hip_yaw: -0.1563, r_hip_roll: -0.1563, r_hip_pitch: 0.4938, r_knee: 0.6835, r_ankle_pitch: 0.2702,
    r_ankle_roll: 0.1481}
- beat: 15.375
  pose: {head_pan: 0.0212, head_tilt: -0.0692, l_shoulder_pitch: 0.0658, l_shoulder_roll: 0.6943, l_elbow: 1.287, r_shoulder_pitch: 0.0468, r_shoulder_roll: -0.5483, r_elbow: 1.268, l_hip_yaw: -0.1298,
    l_hip_roll: 0.1225, l_hip_pitch: 0.4052, l_knee: 0.6256, l_ankle_pitch: 0.3485, l_ankle_roll: -0.141, r_hip_yaw: -0.1672, r_hip_roll: -0.1684, r_hip_pitch: 0.5536, r_knee: 0.67, r_ankle_pitch: 0.2453,
    r_ankle_roll: 0.1526}
- beat: 15.5
  pose: {head_pan: -0.0126, head_tilt: -0.0273, l_shoulder_pitch: -0.0295, l_shoulder_roll: 0.5087, l_elbow: 1.0988, r_shoulder_pitch: 0.0487, r_shoulder_roll: -0.3862, r_elbow: 1.0963, l_hip_yaw: -0.1085,
    l_hip_roll: 0.1462, l_hip_pitch: 0.4834, l_knee: 0.6155, l_ankle_pitch: 0.321, l_ankle_roll: -0.1486, r_hip_yaw: -0.1629, r_hip_roll: -0.1404, r_hip_pitch: 0.6194, r_knee: 0.6324, r_ankle_pitch: 0.2014,
    r_ankle_roll: 0.1435}
- beat: 15.625
  pose: {head_pan: -0.0385, head_tilt: -0.0029, l_shoulder_pitch: -0.0792, l_shoulder_roll: 0.3757, l_elbow: 0.9445, r_shoulder_pitch: 0.065, r_shoulder_roll: -0.2802, r_elbow: 1.0169, l_hip_yaw: -0.079,
    l_hip_roll: 0.1715, l_hip_pitch: 0.5671, l_knee: 0.6117, l_ankle_pitch: 0.2964, l_ankle_roll: -0.1569, r_hip_yaw: -0.1508, r_hip_roll: -0.1099, r_hip_pitch: 0.6858, r_knee: 0.5882, r_ankle_pitch: 0.1519,
    r_ankle_roll: 0.1337}
- beat: 15.75
  pose: {head_pan: -0.0325, head_tilt: 0.0011, l_shoulder_pitch: -0.104, l_shoulder_roll: 0.3589, l_elbow: 0.8779, r_shoulder_pitch: 0.0707, r_shoulder_roll: -0.2549, r_elbow: 1.0432, l_hip_yaw: -0.049,
    l_hip_roll: 0.1755, l_hip_pitch: 0.6264, l_knee: 0.6093, l_ankle_pitch: 0.2799, l_ankle_roll: -0.1589, r_hip_yaw: -0.133, r_hip_roll: -0.1015, r_hip_pitch: 0.7371, r_knee: 0.5572, r_ankle_pitch: 0.1139,
    r_ankle_roll: 0.1307}
- beat: 15.875
  pose: {head_pan: -0.0135, head_tilt: 0.0002, l_shoulder_pitch: -0.1001, l_shoulder_roll: 0.3866, l_elbow: 0.8602, r_shoulder_pitch: 0.0658, r_shoulder_roll: -0.2565, r_elbow: 1.0796, l_hip_yaw: -0.0288,
    l_hip_roll: 0.1664, l_hip_pitch: 0.6602, l_knee: 0.6052, l_ankle_pitch: 0.2688, l_ankle_roll: -0.1567, r_hip_yaw: -0.1201, r_hip_roll: -0.1077, r_hip_pitch: 0.7712, r_knee: 0.5405, r_ankle_pitch: 0.0904,
    r_ankle_roll: 0.1322}
- beat: 16
  pose: {head_pan: 0.0009, head_tilt: -0.001, l_shoulder_pitch: -0.087, l_shoulder_roll: 0.4005, l_elbow: 0.852, r_shoulder_pitch: 0.0538, r_shoulder_roll: -0.265, r_elbow: 1.0993, l_hip_yaw: -0.0174, l_hip_roll: 0.1533,
    l_hip_pitch: 0.6774, l_knee: 0.6012, l_ankle_pitch: 0.2622, l_ankle_roll: -0.1526, r_hip_yaw: -0.1127, r_hip_roll: -0.1192, r_hip_pitch: 0.792, r_knee: 0.5325, r_ankle_pitch: 0.0773, r_ankle_roll: 0.136}
