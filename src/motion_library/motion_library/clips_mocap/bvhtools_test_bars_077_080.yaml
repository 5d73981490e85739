# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_077_080
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 77-80, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0843, head_tilt: 0.0309, l_shoulder_pitch: 0.7427, l_shoulder_roll: 0.1861, l_elbow: 1.3796, r_shoulder_pitch: 0.6658, r_shoulder_roll: -0.1104, r_elbow: 1.9108, l_hip_yaw: 0.1459,
    l_hip_roll: 0.3009, l_hip_pitch: 1.1599, l_knee: 0.7505, l_ankle_pitch: 0.2157, l_ankle_roll: -0.2566, r_hip_yaw: -0.0883, r_hip_roll: -0.0348, r_hip_pitch: 1.1131, r_knee: 0.3061, r_ankle_pitch: -0.2136,
    r_ankle_roll: 0.1509}
- beat: 0.125
  pose: {head_pan: 0.0873, head_tilt: 0.0212, l_shoulder_pitch: 0.7574, l_shoulder_roll: 0.1669, l_elbow: 1.37, r_shoulder_pitch: 0.6708, r_shoulder_roll: -0.1205, r_elbow: 1.9069, l_hip_yaw: 0.1429, l_hip_roll: 0.3036,
    l_hip_pitch: 1.1787, l_knee: 0.7451, l_ankle_pitch: 0.2058, l_ankle_roll: -0.2581, r_hip_yaw: -0.0961, r_hip_roll: -0.0294, r_hip_pitch: 1.1276, r_knee: 0.3016, r_ankle_pitch: -0.22, r_ankle_roll: 0.1498}
- beat: 0.25
  pose: {head_pan: 0.0862, head_tilt: 0.0119, l_shoulder_pitch: 0.7628, l_shoulder_roll: 0.152, l_elbow: 1.3642, r_shoulder_pitch: 0.6706, r_shoulder_roll: -0.1334, r_elbow: 1.9068, l_hip_yaw: 0.1408, l_hip_roll: 0.2987,
    l_hip_pitch: 1.1882, l_knee: 0.7438, l_ankle_pitch: 0.2017, l_ankle_roll: -0.2562, r_hip_yaw: -0.1006, r_hip_roll: -0.0327, r_hip_pitch: 1.1366, r_knee: 0.2988, r_ankle_pitch: -0.2243, r_ankle_roll: 0.1517}
- beat: 0.375
  pose: {head_pan: 0.0824, head_tilt: 0.0061, l_shoulder_pitch: 0.7664, l_shoulder_roll: 0.1408, l_elbow: 1.358, r_shoulder_pitch: 0.6639, r_shoulder_roll: -0.1423, r_elbow: 1.9082, l_hip_yaw: 0.1392, l_hip_roll: 0.2914,
    l_hip_pitch: 1.1925, l_knee: 0.7444, l_ankle_pitch: 0.2006, l_ankle_roll: -0.2534, r_hip_yaw: -0.1031, r_hip_roll: -0.0391, r_hip_pitch: 1.142, r_knee: 0.2971, r_ankle_pitch: -0.2272, r_ankle_roll: 0.1546}
- beat: 0.5
  pose: {head_pan: 0.0776, head_tilt: 0.0052, l_shoulder_pitch: 0.7752, l_shoulder_roll: 0.1329, l_elbow: 1.3476, r_shoulder_pitch: 0.6539, r_shoulder_roll: -0.1436, r_elbow: 1.9081, l_hip_yaw: 0.1379,
    l_hip_roll: 0.284, l_hip_pitch: 1.1952, l_knee: 0.7452, l_ankle_pitch: 0.2003, l_ankle_roll: -0.2505, r_hip_yaw: -0.1049, r_hip_roll: -0.0459, r_hip_pitch: 1.1462, r_knee: 0.2957, r_ankle_pitch: -0.2296,
    r_ankle_roll: 0.1574}
- beat: 0.625
  pose: {head_pan: 0.0736, head_tilt: 0.0064, l_shoulder_pitch: 0.7901, l_shoulder_roll: 0.1272, l_elbow: 1.333, r_shoulder_pitch: 0.6457, r_shoulder_roll: -0.1416, r_elbow: 1.9077, l_hip_yaw: 0.1361, l_hip_roll: 0.2765,
    l_hip_pitch: 1.1982, l_knee: 0.7449, l_ankle_pitch: 0.199, l_ankle_roll: -0.2477, r_hip_yaw: -0.1074, r_hip_roll: -0.0527, r_hip_pitch: 1.1511, r_knee: 0.2944, r_ankle_pitch: -0.2322, r_ankle_roll: 0.1601}
- beat: 0.75
  pose: {head_pan: 0.0709, head_tilt: 0.0072, l_shoulder_pitch: 0.8081, l_shoulder_roll: 0.1238, l_elbow: 1.3156, r_shoulder_pitch: 0.6418, r_shoulder_roll: -0.1416, r_elbow: 1.9088, l_hip_yaw: 0.1326,
    l_hip_roll: 0.2681, l_hip_pitch: 1.2008, l_knee: 0.7427, l_ankle_pitch: 0.1963, l_ankle_roll: -0.2446, r_hip_yaw: -0.1117, r_hip_roll: -0.0603, r_hip_pitch: 1.1567, r_knee: 0.2932, r_ankle_pitch: -0.2348,
    r_ankle_roll: 0.1631}
- beat: 0.875
  pose: {head_pan: 0.0682, head_tilt: 0.007, l_shoulder_pitch: 0.8251, l_shoulder_roll: 0.1233, l_elbow: 1.297, r_shoulder_pitch: 0.6407, r_shoulder_roll: -0.145, r_elbow: 1.911, l_hip_yaw: 0.1275, l_hip_roll: 0.2598,
    l_hip_pitch: 1.2015, l_knee: 0.7383, l_ankle_pitch: 0.1928, l_ankle_roll: -0.2415, r_hip_yaw: -0.1172, r_hip_roll: -0.0678, r_hip_pitch: 1.1616, r_knee: 0.2928, r_ankle_pitch: -0.2367, r_ankle_roll: 0.166}
- beat: 1
  pose: {head_pan: 0.0648, head_tilt: 0.0057, l_shoulder_pitch: 0.8413, l_shoulder_roll: 0.129, l_elbow: 1.2763, r_shoulder_pitch: 0.6403, r_shoulder_roll: -0.1498, r_elbow: 1.9131, l_hip_yaw: 0.1211, l_hip_roll: 0.2543,
    l_hip_pitch: 1.2003, l_knee: 0.7309, l_ankle_pitch: 0.1878, l_ankle_roll: -0.2395, r_hip_yaw: -0.1239, r_hip_roll: -0.0725, r_hip_pitch: 1.165, r_knee: 0.2933, r_ankle_pitch: -0.2372, r_ankle_roll: 0.1677}
- beat: 1.125
  pose: {head_pan: 0.0603, head_tilt: 0.0029, l_shoulder_pitch: 0.8593, l_shoulder_roll: 0.1433, l_elbow: 1.2525, r_shoulder_pitch: 0.6393, r_shoulder_roll: -0.1529, r_elbow: 1.9142, l_hip_yaw: 0.114, l_hip_roll: 0.2539,
    l_hip_pitch: 1.1975, l_knee: 0.72, l_ankle_pitch: 0.1808, l_ankle_roll: -0.2395, r_hip_yaw: -0.1312, r_hip_roll: -0.0724, r_hip_pitch: 1.1669, r_knee: 0.295, r_ankle_pitch: -0.2361, r_ankle_roll: 0.1673}
- beat: 1.25
  pose: {head_pan: 0.0551, head_tilt: -0.0016, l_shoulder_pitch: 0.8801, l_shoulder_roll: 0.1653, l_elbow: 1.2257, r_shoulder_pitch: 0.64, r_shoulder_roll: -0.1528, r_elbow: 1.9136, l_hip_yaw: 0.1057, l_hip_roll: 0.2588,
    l_hip_pitch: 1.1923, l_knee: 0.705, l_ankle_pitch: 0.1719, l_ankle_roll: -0.2417, r_hip_yaw: -0.1394, r_hip_roll: -0.067, r_hip_pitch: 1.1666, r_knee: 0.2983, r_ankle_pitch: -0.2329, r_ankle_roll: 0.1647}
- beat: 1.375
  pose: {head_pan: 0.0499, head_tilt: -0.0064, l_shoulder_pitch: 0.903, l_shoulder_roll: 0.1889, l_elbow: 1.1997, r_shoulder_pitch: 0.6487, r_shoulder_roll: -0.1507, r_elbow: 1.911, l_hip_yaw: 0.0973, l_hip_roll: 0.2663,
    l_hip_pitch: 1.1866, l_knee: 0.6885, l_ankle_pitch: 0.1619, l_ankle_roll: -0.2449, r_hip_yaw: -0.1478, r_hip_roll: -0.0593, r_hip_pitch: 1.1657, r_knee: 0.3022, r_ankle_pitch: -0.2292, r_ankle_roll: 0.1611}
- beat: 1.5
  pose: {head_pan: 0.0447, head_tilt: -0.0097, l_shoulder_pitch: 0.9232, l_shoulder_roll: 0.2057, l_elbow: 1.1808, r_shoulder_pitch: 0.6667, r_shoulder_roll: -0.149, r_elbow: 1.9057, l_hip_yaw: 0.0899,
    l_hip_roll: 0.2724, l_hip_pitch: 1.184, l_knee: 0.6739, l_ankle_pitch: 0.1523, l_ankle_roll: -0.2477, r_hip_yaw: -0.1557, r_hip_roll: -0.0527, r_hip_pitch: 1.167, r_knee: 0.305, r_ankle_pitch: -0.227,
    r_ankle_roll: 0.1581}
- beat: 1.625
  pose: {head_pan: 0.0397, head_tilt: -0.0117, l_shoulder_pitch: 0.9332, l_shoulder_roll: 0.2098, l_elbow: 1.1732, r_shoulder_pitch: 0.6851, r_shoulder_roll: -0.1504, r_elbow: 1.8993, l_hip_yaw: 0.0829,
    l_hip_roll: 0.2753, l_hip_pitch: 1.183, l_knee: 0.6616, l_ankle_pitch: 0.1438, l_ankle_roll: -0.249, r_hip_yaw: -0.1635, r_hip_roll: -0.0491, r_hip_pitch: 1.1698, r_knee: 0.307, r_ankle_pitch: -0.2259,
    r_ankle_roll: 0.1567}
- beat: 1.75
  pose: {head_pan: 0.036, head_tilt: -0.0132, l_shoulder_pitch: 0.9306, l_shoulder_roll: 0.2041, l_elbow: 1.1772, r_shoulder_pitch: 0.6989, r_shoulder_roll: -0.1567, r_elbow: 1.8956, l_hip_yaw: 0.0753,
    l_hip_roll: 0.2738, l_hip_pitch: 1.18, l_knee: 0.6511, l_ankle_pitch: 0.1373, l_ankle_roll: -0.2482, r_hip_yaw: -0.1713, r_hip_roll: -0.0501, r_hip_pitch: 1.1718, r_knee: 0.3091, r_ankle_pitch: -0.2246,
    r_ankle_roll: 0.1572}
- beat: 1.875
  pose: {head_pan: 0.033, head_tilt: -0.012, l_shoulder_pitch: 0.9167, l_shoulder_roll: 0.1954, l_elbow: 1.1919, r_shoulder_pitch: 0.7116, r_shoulder_roll: -0.1672, r_elbow: 1.8948, l_hip_yaw: 0.0683, l_hip_roll: 0.2677,
    l_hip_pitch: 1.1739, l_knee: 0.6448, l_ankle_pitch: 0.1346, l_ankle_roll: -0.2454, r_hip_yaw: -0.1774, r_hip_roll: -0.0564, r_hip_pitch: 1.1715, r_knee: 0.3114, r_ankle_pitch: -0.2228, r_ankle_roll: 0.1598}
- beat: 2
  pose: {head_pan: 0.0272, head_tilt: -0.0061, l_shoulder_pitch: 0.8969, l_shoulder_roll: 0.1904, l_elbow: 1.2109, r_shoulder_pitch: 0.7247, r_shoulder_roll: -0.1777, r_elbow: 1.895, l_hip_yaw: 0.0636,
    l_hip_roll: 0.2588, l_hip_pitch: 1.1648, l_knee: 0.6435, l_ankle_pitch: 0.1363, l_ankle_roll: -0.2413, r_hip_yaw: -0.1801, r_hip_roll: -0.0661, r_hip_pitch: 1.1678, r_knee: 0.3137, r_ankle_pitch: -0.2204,
    r_ankle_roll: 0.1635}
- beat: 2.125
  pose: {head_pan: 0.0132, head_tilt: 0.005, l_shoulder_pitch: 0.8761, l_shoulder_roll: 0.1914, l_elbow: 1.2311, r_shoulder_pitch: 0.7361, r_shoulder_roll: -0.1858, r_elbow: 1.8971, l_hip_yaw: 0.0622, l_hip_roll: 0.249,
    l_hip_pitch: 1.1545, l_knee: 0.6478, l_ankle_pitch: 0.1423, l_ankle_roll: -0.2369, r_hip_yaw: -0.1787, r_hip_roll: -0.0774, r_hip_pitch: 1.1615, r_knee: 0.3156, r_ankle_pitch: -0.218, r_ankle_roll: 0.1676}
- beat: 2.25
  pose: {head_pan: -0.0092, head_tilt: 0.0159, l_shoulder_pitch: 0.8595, l_shoulder_roll: 0.1952, l_elbow: 1.2504, r_shoulder_pitch: 0.7434, r_shoulder_roll: -0.1912, r_elbow: 1.9013, l_hip_yaw: 0.0636,
    l_hip_roll: 0.2405, l_hip_pitch: 1.1463, l_knee: 0.655, l_ankle_pitch: 0.1497, l_ankle_roll: -0.2331, r_hip_yaw: -0.1748, r_hip_roll: -0.0873, r_hip_pitch: 1.1553, r_knee: 0.3165, r_ankle_pitch: -0.2163,
    r_ankle_roll: 0.1711}
- beat: 2.375
  pose: {head_pan: -0.0363, head_tilt: 0.0197, l_shoulder_pitch: 0.8517, l_shoulder_roll: 0.1992, l_elbow: 1.2668, r_shoulder_pitch: 0.7447, r_shoulder_roll: -0.1941, r_elbow: 1.9063, l_hip_yaw: 0.0673,
    l_hip_roll: 0.2354, l_hip_pitch: 1.1436, l_knee: 0.6634, l_ankle_pitch: 0.1564, l_ankle_roll: -0.231, r_hip_yaw: -0.1697, r_hip_roll: -0.0933, r_hip_pitch: 1.1517, r_knee: 0.3158, r_ankle_pitch: -0.2165,
    r_ankle_roll: 0.1733}
- beat: 2.5
  pose: {head_pan: -0.0601, head_tilt: 0.0172, l_shoulder_pitch: 0.8507, l_shoulder_roll: 0.2024, l_elbow: 1.2794, r_shoulder_pitch: 0.7437, r_shoulder_roll: -0.195, r_elbow: 1.9097, l_hip_yaw: 0.0729,
    l_hip_roll: 0.2339, l_hip_pitch: 1.1457, l_knee: 0.6723, l_ankle_pitch: 0.1619, l_ankle_roll: -0.2304, r_hip_yaw: -0.1639, r_hip_roll: -0.0951, r_hip_pitch: 1.1506, r_knee: 0.3139, r_ankle_pitch: -0.2181,
    r_ankle_roll: 0.174}
- beat: 2.625
  pose: {head_pan: -0.0755, head_tilt: 0.0117, l_shoulder_pitch: 0.8528, l_shoulder_roll: 0.2047, l_elbow: 1.2849, r_shoulder_pitch: 0.7437, r_shoulder_roll: -0.1925, r_elbow: 1.9074, l_hip_yaw: 0.0808,
    l_hip_roll: 0.2359, l_hip_pitch: 1.1511, l_knee: 0.6829, l_ankle_pitch: 0.1676, l_ankle_roll: -0.2313, r_hip_yaw: -0.1563, r_hip_roll: -0.0934, r_hip_pitch: 1.1502, r_knee: 0.3111, r_ankle_pitch: -0.2205,
    r_ankle_roll: 0.1735}
- beat: 2.75
  pose: {head_pan: -0.0845, head_tilt: 0.008, l_shoulder_pitch: 0.852, l_shoulder_roll: 0.2058, l_elbow: 1.284, r_shoulder_pitch: 0.7447, r_shoulder_roll: -0.1876, r_elbow: 1.9004, l_hip_yaw: 0.0901, l_hip_roll: 0.239,
    l_hip_pitch: 1.1556, l_knee: 0.6954, l_ankle_pitch: 0.1749, l_ankle_roll: -0.2326, r_hip_yaw: -0.1469, r_hip_roll: -0.0909, r_hip_pitch: 1.1483, r_knee: 0.3086, r_ankle_pitch: -0.2225, r_ankle_roll: 0.1725}
- beat: 2.875
  pose: {head_pan: -0.0889, head_tilt: 0.0069, l_shoulder_pitch: 0.845, l_shoulder_roll: 0.2033, l_elbow: 1.2749, r_shoulder_pitch: 0.7456, r_shoulder_roll: -0.182, r_elbow: 1.8894, l_hip_yaw: 0.0995, l_hip_roll: 0.2426,
    l_hip_pitch: 1.1556, l_knee: 0.7084, l_ankle_pitch: 0.1839, l_ankle_roll: -0.2338, r_hip_yaw: -0.1363, r_hip_roll: -0.0885, r_hip_pitch: 1.1426, r_knee: 0.3075, r_ankle_pitch: -0.2225, r_ankle_roll: 0.1716}
- beat: 3
  pose: {head_pan: -0.0906, head_tilt: 0.0063, l_shoulder_pitch: 0.8345, l_shoulder_roll: 0.1962, l_elbow: 1.2583, r_shoulder_pitch: 0.747, r_shoulder_roll: -0.1785, r_elbow: 1.8732, l_hip_yaw: 0.1069,
    l_hip_roll: 0.2475, l_hip_pitch: 1.1502, l_knee: 0.7191, l_ankle_pitch: 0.1929, l_ankle_roll: -0.2353, r_hip_yaw: -0.1266, r_hip_roll: -0.0854, r_hip_pitch: 1.1331, r_knee: 0.3084, r_ankle_pitch: -0.2198,
    r_ankle_roll: 0.1703}
- beat: 3.125
  pose: {head_pan: -0.0905, head_tilt: 0.0058, l_shoulder_pitch: 0.823, l_shoulder_roll: 0.1858, l_elbow: 1.241, r_shoulder_pitch: 0.7521, r_shoulder_roll: -0.1789, r_elbow: 1.8489, l_hip_yaw: 0.1102, l_hip_roll: 0.2561,
    l_hip_pitch: 1.1393, l_knee: 0.7241, l_ankle_pitch: 0.1997, l_ankle_roll: -0.2378, r_hip_yaw: -0.1201, r_hip_roll: -0.0791, r_hip_pitch: 1.1201, r_knee: 0.3119, r_ankle_pitch: -0.214, r_ankle_roll: 0.1678}
- beat: 3.25
  pose: {head_pan: -0.0903, head_tilt: 0.0059, l_shoulder_pitch: 0.8115, l_shoulder_roll: 0.1771, l_elbow: 1.2378, r_shoulder_pitch: 0.765, r_shoulder_roll: -0.182, r_elbow: 1.8192, l_hip_yaw: 0.1094, l_hip_roll: 0.2699,
    l_hip_pitch: 1.1256, l_knee: 0.7228, l_ankle_pitch: 0.2027, l_ankle_roll: -0.2421, r_hip_yaw: -0.1175, r_hip_roll: -0.0675, r_hip_pitch: 1.1052, r_knee: 0.3174, r_ankle_pitch: -0.2057, r_ankle_roll: 0.1632}
- beat: 3.375
  pose: {head_pan: -0.0901, head_tilt: 0.0054, l_shoulder_pitch: 0.8058, l_shoulder_roll: 0.1757, l_elbow: 1.2539, r_shoulder_pitch: 0.7912, r_shoulder_roll: -0.1828, r_elbow: 1.7847, l_hip_yaw: 0.1038,
    l_hip_roll: 0.2909, l_hip_pitch: 1.111, l_knee: 0.7136, l_ankle_pitch: 0.2002, l_ankle_roll: -0.2494, r_hip_yaw: -0.1202, r_hip_roll: -0.0486, r_hip_pitch: 1.0902, r_knee: 0.3247, r_ankle_pitch: -0.1954,
    r_ankle_roll: 0.1558}
- beat: 3.5
  pose: {head_pan: -0.0878, head_tilt: 0.0033, l_shoulder_pitch: 0.8202, l_shoulder_roll: 0.1809, l_elbow: 1.2678, r_shoulder_pitch: 0.8342, r_shoulder_roll: -0.1784, r_elbow: 1.7428, l_hip_yaw: 0.0912,
    l_hip_roll: 0.3173, l_hip_pitch: 1.0957, l_knee: 0.6936, l_ankle_pitch: 0.19, l_ankle_roll: -0.2591, r_hip_yaw: -0.1307, r_hip_roll: -0.0239, r_hip_pitch: 1.077, r_knee: 0.3347, r_ankle_pitch: -0.1831,
    r_ankle_roll: 0.146}
- beat: 3.625
  pose: {head_pan: -0.0809, head_tilt: 0.0013, l_shoulder_pitch: 0.8633, l_shoulder_roll: 0.1904, l_elbow: 1.2575, r_shoulder_pitch: 0.8984, r_shoulder_roll: -0.169, r_elbow: 1.6936, l_hip_yaw: 0.0693,
    l_hip_roll: 0.3414, l_hip_pitch: 1.0787, l_knee: 0.6611, l_ankle_pitch: 0.1709, l_ankle_roll: -0.2683, r_hip_yaw: -0.1513, r_hip_roll: -0.0012, r_hip_pitch: 1.0684, r_knee: 0.3482, r_ankle_pitch: -0.1697,
    r_ankle_roll: 0.1368}
- beat: 3.75
  pose: {head_pan: -0.0701, head_tilt: 0.0004, l_shoulder_pitch: 0.9206, l_shoulder_roll: 0.2101, l_elbow: 1.2311, r_shoulder_pitch: 0.9866, r_shoulder_roll: -0.1558, r_elbow: 1.6536, l_hip_yaw: 0.0416,
    l_hip_roll: 0.3552, l_hip_pitch: 1.0602, l_knee: 0.6216, l_ankle_pitch: 0.1471, l_ankle_roll: -0.2741, r_hip_yaw: -0.1779, r_hip_roll: 0.0119, r_hip_pitch: 1.0658, r_knee: 0.3643, r_ankle_pitch: -0.1566,
    r_ankle_roll: 0.1307}
- beat: 3.875
  pose: {head_pan: -0.0592, head_tilt: -0.003, l_shoulder_pitch: 0.9731, l_shoulder_roll: 0.2524, l_elbow: 1.2114, r_shoulder_pitch: 1.0941, r_shoulder_roll: -0.1386, r_elbow: 1.6512, l_hip_yaw: 0.0158,
    l_hip_roll: 0.358, l_hip_pitch: 1.0416, l_knee: 0.585, l_ankle_pitch: 0.1256, l_ankle_roll: -0.2763, r_hip_yaw: -0.2024, r_hip_roll: 0.0141, r_hip_pitch: 1.067, r_knee: 0.3808, r_ankle_pitch: -0.1451,
    r_ankle_roll: 0.1283}
- beat: 4
  pose: {head_pan: -0.0503, head_tilt: -0.0143, l_shoulder_pitch: 1.0187, l_shoulder_roll: 0.3265, l_elbow: 1.2059, r_shoulder_pitch: 1.2143, r_shoulder_roll: -0.1132, r_elbow: 1.7001, l_hip_yaw: -0.0031,
    l_hip_roll: 0.3542, l_hip_pitch: 1.023, l_knee: 0.5575, l_ankle_pitch: 0.1112, l_ankle_roll: -0.2765, r_hip_yaw: -0.2193, r_hip_roll: 0.0096, r_hip_pitch: 1.068, r_knee: 0.3963, r_ankle_pitch: -0.1348,
    r_ankle_roll: 0.1277}
- beat: 4.125
  pose: {head_pan: -0.0427, head_tilt: -0.031, l_shoulder_pitch: 1.0657, l_shoulder_roll: 0.4243, l_elbow: 1.2085, r_shoulder_pitch: 1.3398, r_shoulder_roll: -0.0809, r_elbow: 1.779, l_hip_yaw: -0.0154,
    l_hip_roll: 0.3505, l_hip_pitch: 1.0051, l_knee: 0.5385, l_ankle_pitch: 0.1032, l_ankle_roll: -0.2769, r_hip_yaw: -0.229, r_hip_roll: 0.005, r_hip_pitch: 1.0665, r_knee: 0.4103, r_ankle_pitch: -0.1249,
    r_ankle_roll: 0.1269}
- beat: 4.25
  pose: {head_pan: -0.0351, head_tilt: -0.0454, l_shoulder_pitch: 1.1203, l_shoulder_roll: 0.5301, l_elbow: 1.215, r_shoulder_pitch: 1.4666, r_shoulder_roll: -0.0517, r_elbow: 1.8563, l_hip_yaw: -0.0236,
    l_hip_roll: 0.349, l_hip_pitch: 0.99, l_knee: 0.5247, l_ankle_pitch: 0.0985, l_ankle_roll: -0.2781, r_hip_yaw: -0.235, r_hip_roll: 0.0026, r_hip_pitch: 1.0645, r_knee: 0.4227, r_ankle_pitch: -0.1156,
    r_ankle_roll: 0.1254}
- beat: 4.375
  pose: {head_pan: -0.0266, head_tilt: -0.0542, l_shoulder_pitch: 1.1776, l_shoulder_roll: 0.6249, l_elbow: 1.2223, r_shoulder_pitch: 1.5909, r_shoulder_roll: -0.0351, r_elbow: 1.9079, l_hip_yaw: -0.0316,
    l_hip_roll: 0.3475, l_hip_pitch: 0.9777, l_knee: 0.5121, l_ankle_pitch: 0.094, l_ankle_roll: -0.2789, r_hip_yaw: -0.2415, r_hip_roll: 0.0004, r_hip_pitch: 1.0638, r_knee: 0.4343, r_ankle_pitch: -0.107,
    r_ankle_roll: 0.1244}
- beat: 4.5
  pose: {head_pan: -0.0179, head_tilt: -0.0588, l_shoulder_pitch: 1.2238, l_shoulder_roll: 0.6939, l_elbow: 1.2314, r_shoulder_pitch: 1.697, r_shoulder_roll: -0.0357, r_elbow: 1.9307, l_hip_yaw: -0.0413,
    l_hip_roll: 0.3439, l_hip_pitch: 0.9668, l_knee: 0.5009, l_ankle_pitch: 0.0897, l_ankle_roll: -0.2782, r_hip_yaw: -0.2498, r_hip_roll: -0.0039, r_hip_pitch: 1.064, r_knee: 0.4456, r_ankle_pitch: -0.0988,
    r_ankle_roll: 0.1251}
- beat: 4.625
  pose: {head_pan: -0.0103, head_tilt: -0.0615, l_shoulder_pitch: 1.2523, l_shoulder_roll: 0.7382, l_elbow: 1.2441, r_shoulder_pitch: 1.7679, r_shoulder_roll: -0.0469, r_elbow: 1.9421, l_hip_yaw: -0.0515,
    l_hip_roll: 0.3392, l_hip_pitch: 0.9563, l_knee: 0.4919, l_ankle_pitch: 0.0866, l_ankle_roll: -0.2766, r_hip_yaw: -0.2585, r_hip_roll: -0.0094, r_hip_pitch: 1.0633, r_knee: 0.4563, r_ankle_pitch: -0.0907,
    r_ankle_roll: 0.1268}
- beat: 4.75
  pose: {head_pan: -0.0057, head_tilt: -0.0621, l_shoulder_pitch: 1.2596, l_shoulder_roll: 0.7558, l_elbow: 1.2599, r_shoulder_pitch: 1.7921, r_shoulder_roll: -0.0646, r_elbow: 1.948, l_hip_yaw: -0.0608,
    l_hip_roll: 0.3359, l_hip_pitch: 0.9455, l_knee: 0.4869, l_ankle_pitch: 0.086, l_ankle_roll: -0.275, r_hip_yaw: -0.2657, r_hip_roll: -0.014, r_hip_pitch: 1.0595, r_knee: 0.4654, r_ankle_pitch: -0.0829,
    r_ankle_roll: 0.1286}
- beat: 4.875
  pose: {head_pan: -0.0038, head_tilt: -0.0622, l_shoulder_pitch: 1.2547, l_shoulder_roll: 0.7597, l_elbow: 1.2756, r_shoulder_pitch: 1.7966, r_shoulder_roll: -0.0822, r_elbow: 1.9515, l_hip_yaw: -0.0679,
    l_hip_roll: 0.3354, l_hip_pitch: 0.9337, l_knee: 0.4858, l_ankle_pitch: 0.0885, l_ankle_roll: -0.2742, r_hip_yaw: -0.2701, r_hip_roll: -0.0161, r_hip_pitch: 1.0515, r_knee: 0.4729, r_ankle_pitch: -0.0751,
    r_ankle_roll: 0.1295}
- beat: 5
  pose: {head_pan: -0.0049, head_tilt: -0.0643, l_shoulder_pitch: 1.2435, l_shoulder_roll: 0.7567, l_elbow: 1.2871, r_shoulder_pitch: 1.7944, r_shoulder_roll: -0.0945, r_elbow: 1.9539, l_hip_yaw: -0.0719,
    l_hip_roll: 0.339, l_hip_pitch: 0.9199, l_knee: 0.4898, l_ankle_pitch: 0.0951, l_ankle_roll: -0.2747, r_hip_yaw: -0.2702, r_hip_roll: -0.0146, r_hip_pitch: 1.0377, r_knee: 0.4782, r_ankle_pitch: -0.0669,
    r_ankle_roll: 0.1289}
- beat: 5.125
  pose: {head_pan: -0.0074, head_tilt: -0.0689, l_shoulder_pitch: 1.233, l_shoulder_roll: 0.7539, l_elbow: 1.2934, r_shoulder_pitch: 1.7935, r_shoulder_roll: -0.1007, r_elbow: 1.9567, l_hip_yaw: -0.0732,
    l_hip_roll: 0.3447, l_hip_pitch: 0.9052, l_knee: 0.497, l_ankle_pitch: 0.1043, l_ankle_roll: -0.2761, r_hip_yaw: -0.267, r_hip_roll: -0.0113, r_hip_pitch: 1.0207, r_knee: 0.4817, r_ankle_pitch: -0.0591,
    r_ankle_roll: 0.1274}
- beat: 5.25
  pose: {head_pan: -0.0098, head_tilt: -0.0747, l_shoulder_pitch: 1.2205, l_shoulder_roll: 0.7537, l_elbow: 1.2975, r_shoulder_pitch: 1.795, r_shoulder_roll: -0.1008, r_elbow: 1.9593, l_hip_yaw: -0.0716,
    l_hip_roll: 0.3496, l_hip_pitch: 0.8914, l_knee: 0.5064, l_ankle_pitch: 0.1151, l_ankle_roll: -0.2772, r_hip_yaw: -0.2609, r_hip_roll: -0.0084, r_hip_pitch: 1.0033, r_knee: 0.4829, r_ankle_pitch: -0.053,
    r_ankle_roll: 0.126}
- beat: 5.375
  pose: {head_pan: -0.0114, head_tilt: -0.08, l_shoulder_pitch: 1.2014, l_shoulder_roll: 0.7542, l_elbow: 1.3026, r_shoulder_pitch: 1.7953, r_shoulder_roll: -0.0988, r_elbow: 1.9611, l_hip_yaw: -0.0681,
    l_hip_roll: 0.352, l_hip_pitch: 0.8786, l_knee: 0.5173, l_ankle_pitch: 0.1267, l_ankle_roll: -0.2774, r_hip_yaw: -0.2529, r_hip_roll: -0.0078, r_hip_pitch: 0.9868, r_knee: 0.4825, r_ankle_pitch: -0.0485,
    r_ankle_roll: 0.1253}
- beat: 5.5
  pose: {head_pan: -0.0117, head_tilt: -0.0852, l_shoulder_pitch: 1.1747, l_shoulder_roll: 0.7519, l_elbow: 1.308, r_shoulder_pitch: 1.7944, r_shoulder_roll: -0.0988, r_elbow: 1.9624, l_hip_yaw: -0.0632,
    l_hip_roll: 0.35, l_hip_pitch: 0.8671, l_knee: 0.529, l_ankle_pitch: 0.1385, l_ankle_roll: -0.276, r_hip_yaw: -0.2438, r_hip_roll: -0.0111, r_hip_pitch: 0.9723, r_knee: 0.4808, r_ankle_pitch: -0.0459,
    r_ankle_roll: 0.1261}
- beat: 5.625
  pose: {head_pan: -0.0112, head_tilt: -0.0912, l_shoulder_pitch: 1.1445, l_shoulder_roll: 0.7467, l_elbow: 1.3129, r_shoulder_pitch: 1.7944, r_shoulder_roll: -0.1029, r_elbow: 1.9637, l_hip_yaw: -0.0578,
    l_hip_roll: 0.3442, l_hip_pitch: 0.8579, l_knee: 0.5401, l_ankle_pitch: 0.1493, l_ankle_roll: -0.2731, r_hip_yaw: -0.2347, r_hip_roll: -0.0178, r_hip_pitch: 0.9611, r_knee: 0.4782, r_ankle_pitch: -0.0451,
    r_ankle_roll: 0.1284}
- beat: 5.75
  pose: {head_pan: -0.0105, head_tilt: -0.0971, l_shoulder_pitch: 1.1162, l_shoulder_roll: 0.7416, l_elbow: 1.3181, r_shoulder_pitch: 1.7966, r_shoulder_roll: -0.1091, r_elbow: 1.9648, l_hip_yaw: -0.0518,
    l_hip_roll: 0.3363, l_hip_pitch: 0.8528, l_knee: 0.5497, l_ankle_pitch: 0.1577, l_ankle_roll: -0.2695, r_hip_yaw: -0.2263, r_hip_roll: -0.0261, r_hip_pitch: 0.9546, r_knee: 0.4746, r_ankle_pitch: -0.0467,
    r_ankle_roll: 0.1314}
- beat: 5.875
  pose: {head_pan: -0.0103, head_tilt: -0.1016, l_shoulder_pitch: 1.0934, l_shoulder_roll: 0.7377, l_elbow: 1.3258, r_shoulder_pitch: 1.8003, r_shoulder_roll: -0.114, r_elbow: 1.966, l_hip_yaw: -0.0453,
    l_hip_roll: 0.3284, l_hip_pitch: 0.8537, l_knee: 0.5567, l_ankle_pitch: 0.1627, l_ankle_roll: -0.2662, r_hip_yaw: -0.2192, r_hip_roll: -0.0337, r_hip_pitch: 0.954, r_knee: 0.4696, r_ankle_pitch: -0.0508,
    r_ankle_roll: 0.1342}
- beat: 6
  pose: {head_pan: -0.0107, head_tilt: -0.1038, l_shoulder_pitch: 1.0766, l_shoulder_roll: 0.7321, l_elbow: 1.3368, r_shoulder_pitch: 1.8015, r_shoulder_roll: -0.1163, r_elbow: 1.9673, l_hip_yaw: -0.0402,
    l_hip_roll: 0.3227, l_hip_pitch: 0.8602, l_knee: 0.56, l_ankle_pitch: 0.1631, l_ankle_roll: -0.2641, r_hip_yaw: -0.2154, r_hip_roll: -0.0385, r_hip_pitch: 0.9588, r_knee: 0.4642, r_ankle_pitch: -0.0565,
    r_ankle_roll: 0.1362}
- beat: 6.125
  pose: {head_pan: -0.0111, head_tilt: -0.1031, l_shoulder_pitch: 1.0651, l_shoulder_roll: 0.7242, l_elbow: 1.3482, r_shoulder_pitch: 1.7979, r_shoulder_roll: -0.116, r_elbow: 1.9676, l_hip_yaw: -0.0381,
    l_hip_roll: 0.3205, l_hip_pitch: 0.8706, l_knee: 0.5584, l_ankle_pitch: 0.159, l_ankle_roll: -0.2634, r_hip_yaw: -0.216, r_hip_roll: -0.0395, r_hip_pitch: 0.9679, r_knee: 0.4598, r_ankle_pitch: -0.0623,
    r_ankle_roll: 0.1369}
- beat: 6.25
  pose: {head_pan: -0.0111, head_tilt: -0.1002, l_shoulder_pitch: 1.0582, l_shoulder_roll: 0.7177, l_elbow: 1.3559, r_shoulder_pitch: 1.7932, r_shoulder_roll: -0.1137, r_elbow: 1.9668, l_hip_yaw: -0.0383,
    l_hip_roll: 0.3215, l_hip_pitch: 0.8822, l_knee: 0.5535, l_ankle_pitch: 0.152, l_ankle_roll: -0.2642, r_hip_yaw: -0.2197, r_hip_roll: -0.037, r_hip_pitch: 0.9787, r_knee: 0.4569, r_ankle_pitch: -0.0673,
    r_ankle_roll: 0.1364}
- beat: 6.375
  pose: {head_pan: -0.0109, head_tilt: -0.0963, l_shoulder_pitch: 1.0549, l_shoulder_roll: 0.7151, l_elbow: 1.359, r_shoulder_pitch: 1.7912, r_shoulder_roll: -0.11, r_elbow: 1.9655, l_hip_yaw: -0.0399,
    l_hip_roll: 0.3256, l_hip_pitch: 0.8928, l_knee: 0.5467, l_ankle_pitch: 0.144, l_ankle_roll: -0.2662, r_hip_yaw: -0.2248, r_hip_roll: -0.0318, r_hip_pitch: 0.9888, r_knee: 0.4557, r_ankle_pitch: -0.0706,
    r_ankle_roll: 0.1348}
- beat: 6.5
  pose: {head_pan: -0.0106, head_tilt: -0.0923, l_shoulder_pitch: 1.0523, l_shoulder_roll: 0.7173, l_elbow: 1.3603, r_shoulder_pitch: 1.7914, r_shoulder_roll: -0.1055, r_elbow: 1.965, l_hip_yaw: -0.0418,
    l_hip_roll: 0.3314, l_hip_pitch: 0.9011, l_knee: 0.5399, l_ankle_pitch: 0.1369, l_ankle_roll: -0.2689, r_hip_yaw: -0.2296, r_hip_roll: -0.025, r_hip_pitch: 0.9967, r_knee: 0.4556, r_ankle_pitch: -0.0723,
    r_ankle_roll: 0.1325}
- beat: 6.625
  pose: {head_pan: -0.01, head_tilt: -0.088, l_shoulder_pitch: 1.0513, l_shoulder_roll: 0.7234, l_elbow: 1.3613, r_shoulder_pitch: 1.7919, r_shoulder_roll: -0.1014, r_elbow: 1.9657, l_hip_yaw: -0.0441,
    l_hip_roll: 0.3387, l_hip_pitch: 0.9061, l_knee: 0.5337, l_ankle_pitch: 0.1312, l_ankle_roll: -0.2721, r_hip_yaw: -0.234, r_hip_roll: -0.0172, r_hip_pitch: 1.0015, r_knee: 0.4569, r_ankle_pitch: -0.072,
    r_ankle_roll: 0.1297}
- beat: 6.75
  pose: {head_pan: -0.0089, head_tilt: -0.0829, l_shoulder_pitch: 1.0554, l_shoulder_roll: 0.7295, l_elbow: 1.3619, r_shoulder_pitch: 1.7915, r_shoulder_roll: -0.0996, r_elbow: 1.9662, l_hip_yaw: -0.0473,
    l_hip_roll: 0.3464, l_hip_pitch: 0.9083, l_knee: 0.5277, l_ankle_pitch: 0.1264, l_ankle_roll: -0.2753, r_hip_yaw: -0.2385, r_hip_roll: -0.0094, r_hip_pitch: 1.0041, r_knee: 0.4597, r_ankle_pitch: -0.07,
    r_ankle_roll: 0.1268}
- beat: 6.875
  pose: {head_pan: -0.007, head_tilt: -0.0761, l_shoulder_pitch: 1.0706, l_shoulder_roll: 0.7334, l_elbow: 1.3606, r_shoulder_pitch: 1.7889, r_shoulder_roll: -0.1012, r_elbow: 1.9653, l_hip_yaw: -0.0513,
    l_hip_roll: 0.3538, l_hip_pitch: 0.9079, l_knee: 0.5224, l_ankle_pitch: 0.1228, l_ankle_roll: -0.2783, r_hip_yaw: -0.2432, r_hip_roll: -0.0023, r_hip_pitch: 1.0044, r_knee: 0.4635, r_ankle_pitch: -0.0668,
    r_ankle_roll: 0.1243}
- beat: 7
  pose: {head_pan: -0.0034, head_tilt: -0.0677, l_shoulder_pitch: 1.0957, l_shoulder_roll: 0.7346, l_elbow: 1.3578, r_shoulder_pitch: 1.7843, r_shoulder_roll: -0.1051, r_elbow: 1.9636, l_hip_yaw: -0.0551,
    l_hip_roll: 0.3605, l_hip_pitch: 0.9062, l_knee: 0.5185, l_ankle_pitch: 0.1204, l_ankle_roll: -0.2809, r_hip_yaw: -0.247, r_hip_roll: 0.0039, r_hip_pitch: 1.0032, r_knee: 0.4672, r_ankle_pitch: -0.0634,
    r_ankle_roll: 0.122}
- beat: 7.125
  pose: {head_pan: 0.0032, head_tilt: -0.0583, l_shoulder_pitch: 1.129, l_shoulder_roll: 0.7326, l_elbow: 1.3555, r_shoulder_pitch: 1.7783, r_shoulder_roll: -0.1114, r_elbow: 1.962, l_hip_yaw: -0.0568,
    l_hip_roll: 0.3656, l_hip_pitch: 0.904, l_knee: 0.5177, l_ankle_pitch: 0.1203, l_ankle_roll: -0.2828, r_hip_yaw: -0.2483, r_hip_roll: 0.0085, r_hip_pitch: 1.0004, r_knee: 0.4692, r_ankle_pitch: -0.0609,
    r_ankle_roll: 0.1204}
- beat: 7.25
  pose: {head_pan: 0.0123, head_tilt: -0.0496, l_shoulder_pitch: 1.1618, l_shoulder_roll: 0.7284, l_elbow: 1.3573, r_shoulder_pitch: 1.7716, r_shoulder_roll: -0.1201, r_elbow: 1.9612, l_hip_yaw: -0.0551,
    l_hip_roll: 0.3686, l_hip_pitch: 0.9031, l_knee: 0.5209, l_ankle_pitch: 0.1226, l_ankle_roll: -0.2837, r_hip_yaw: -0.246, r_hip_roll: 0.011, r_hip_pitch: 0.997, r_knee: 0.4679, r_ankle_pitch: -0.061,
    r_ankle_roll: 0.1195}
- beat: 7.375
  pose: {head_pan: 0.0214, head_tilt: -0.0447, l_shoulder_pitch: 1.1867, l_shoulder_roll: 0.7215, l_elbow: 1.366, r_shoulder_pitch: 1.762, r_shoulder_roll: -0.1331, r_elbow: 1.962, l_hip_yaw: -0.0468, l_hip_roll: 0.3681,
    l_hip_pitch: 0.9065, l_knee: 0.5305, l_ankle_pitch: 0.1282, l_ankle_roll: -0.2832, r_hip_yaw: -0.2375, r_hip_roll: 0.0107, r_hip_pitch: 0.9944, r_knee: 0.4607, r_ankle_pitch: -0.066, r_ankle_roll: 0.1197}
- beat: 7.5
  pose: {head_pan: 0.0278, head_tilt: -0.0437, l_shoulder_pitch: 1.2047, l_shoulder_roll: 0.7103, l_elbow: 1.3767, r_shoulder_pitch: 1.7442, r_shoulder_roll: -0.1522, r_elbow: 1.9655, l_hip_yaw: -0.0323,
    l_hip_roll: 0.3643, l_hip_pitch: 0.9146, l_knee: 0.5465, l_ankle_pitch: 0.1371, l_ankle_roll: -0.2814, r_hip_yaw: -0.2231, r_hip_roll: 0.0075, r_hip_pitch: 0.9931, r_knee: 0.448, r_ankle_pitch: -0.0757,
    r_ankle_roll: 0.1211}
- beat: 7.625
  pose: {head_pan: 0.0319, head_tilt: -0.0448, l_shoulder_pitch: 1.2232, l_shoulder_roll: 0.69, l_elbow: 1.3806, r_shoulder_pitch: 1.7169, r_shoulder_roll: -0.1824, r_elbow: 1.9733, l_hip_yaw: -0.0134,
    l_hip_roll: 0.3553, l_hip_pitch: 0.9261, l_knee: 0.5686, l_ankle_pitch: 0.1491, l_ankle_roll: -0.2774, r_hip_yaw: -0.2044, r_hip_roll: -0.0006, r_hip_pitch: 0.9933, r_knee: 0.432, r_ankle_pitch: -0.0891,
    r_ankle_roll: 0.1246}
- beat: 7.75
  pose: {head_pan: 0.0349, head_tilt: -0.0464, l_shoulder_pitch: 1.2533, l_shoulder_roll: 0.6572, l_elbow: 1.3725, r_shoulder_pitch: 1.6832, r_shoulder_roll: -0.2238, r_elbow: 1.9859, l_hip_yaw: 0.007,
    l_hip_roll: 0.3414, l_hip_pitch: 0.9392, l_knee: 0.5947, l_ankle_pitch: 0.1631, l_ankle_roll: -0.2713, r_hip_yaw: -0.1842, r_hip_roll: -0.0137, r_hip_pitch: 0.9951, r_knee: 0.4153, r_ankle_pitch: -0.104,
    r_ankle_roll: 0.1302}
- beat: 7.875
  pose: {head_pan: 0.0356, head_tilt: -0.0481, l_shoulder_pitch: 1.3049, l_shoulder_roll: 0.6068, l_elbow: 1.3505, r_shoulder_pitch: 1.637, r_shoulder_roll: -0.2735, r_elbow: 2.0041, l_hip_yaw: 0.028, l_hip_roll: 0.3269,
    l_hip_pitch: 0.9538, l_knee: 0.6235, l_ankle_pitch: 0.1782, l_ankle_roll: -0.2648, r_hip_yaw: -0.1635, r_hip_roll: -0.0277, r_hip_pitch: 0.9978, r_knee: 0.3993, r_ankle_pitch: -0.119, r_ankle_roll: 0.1366}
- beat: 8
  pose: {head_pan: 0.034, head_tilt: -0.0487, l_shoulder_pitch: 1.3741, l_shoulder_roll: 0.5381, l_elbow: 1.3188, r_shoulder_pitch: 1.5713, r_shoulder_roll: -0.3225, r_elbow: 2.0271, l_hip_yaw: 0.0497,
    l_hip_roll: 0.3164, l_hip_pitch: 0.9704, l_knee: 0.6541, l_ankle_pitch: 0.1939, l_ankle_roll: -0.2598, r_hip_yaw: -0.1427, r_hip_roll: -0.0381, r_hip_pitch: 1.0007, r_knee: 0.3845, r_ankle_pitch: -0.1333,
    r_ankle_roll: 0.1421}
- beat: 8.125
  pose: {head_pan: 0.0318, head_tilt: -0.0474, l_shoulder_pitch: 1.4437, l_shoulder_roll: 0.4595, l_elbow: 1.288, r_shoulder_pitch: 1.4892, r_shoulder_roll: -0.3557, r_elbow: 2.0508, l_hip_yaw: 0.0737,
    l_hip_roll: 0.3103, l_hip_pitch: 0.9892, l_knee: 0.6872, l_ankle_pitch: 0.2107, l_ankle_roll: -0.2566, r_hip_yaw: -0.12, r_hip_roll: -0.0444, r_hip_pitch: 1.0042, r_knee: 0.3706, r_ankle_pitch: -0.1471,
    r_ankle_roll: 0.1462}
- beat: 8.25
  pose: {head_pan: 0.0306, head_tilt: -0.0452, l_shoulder_pitch: 1.4991, l_shoulder_roll: 0.3845, l_elbow: 1.2674, r_shoulder_pitch: 1.4039, r_shoulder_roll: -0.3616, r_elbow: 2.0717, l_hip_yaw: 0.1019,
    l_hip_roll: 0.3059, l_hip_pitch: 1.0097, l_knee: 0.7237, l_ankle_pitch: 0.2298, l_ankle_roll: -0.2544, r_hip_yaw: -0.0936, r_hip_roll: -0.0494, r_hip_pitch: 1.0085, r_knee: 0.3573, r_ankle_pitch: -0.1609,
    r_ankle_roll: 0.1499}
- beat: 8.375
  pose: {head_pan: 0.0297, head_tilt: -0.0421, l_shoulder_pitch: 1.5392, l_shoulder_roll: 0.3219, l_elbow: 1.2578, r_shoulder_pitch: 1.3309, r_shoulder_roll: -0.3437, r_elbow: 2.0893, l_hip_yaw: 0.1337,
    l_hip_roll: 0.3002, l_hip_pitch: 1.0312, l_knee: 0.7627, l_ankle_pitch: 0.2508, l_ankle_roll: -0.2523, r_hip_yaw: -0.064, r_hip_roll: -0.056, r_hip_pitch: 1.0145, r_knee: 0.3448, r_ankle_pitch: -0.175,
    r_ankle_roll: 0.1539}
- beat: 8.5
  pose: {head_pan: 0.0283, head_tilt: -0.0374, l_shoulder_pitch: 1.5691, l_shoulder_roll: 0.2754, l_elbow: 1.2537, r_shoulder_pitch: 1.2806, r_shoulder_roll: -0.312, r_elbow: 2.1026, l_hip_yaw: 0.1671,
    l_hip_roll: 0.2913, l_hip_pitch: 1.0527, l_knee: 0.8021, l_ankle_pitch: 0.2724, l_ankle_roll: -0.2494, r_hip_yaw: -0.0331, r_hip_roll: -0.0662, r_hip_pitch: 1.0225, r_knee: 0.3333, r_ankle_pitch: -0.1892,
    r_ankle_roll: 0.1592}
- beat: 8.625
  pose: {head_pan: 0.0257, head_tilt: -0.0312, l_shoulder_pitch: 1.5965, l_shoulder_roll: 0.2405, l_elbow: 1.2465, r_shoulder_pitch: 1.2494, r_shoulder_roll: -0.2777, r_elbow: 2.112, l_hip_yaw: 0.2001,
    l_hip_roll: 0.2792, l_hip_pitch: 1.0727, l_knee: 0.8402, l_ankle_pitch: 0.2937, l_ankle_roll: -0.2456, r_hip_yaw: -0.0028, r_hip_roll: -0.0798, r_hip_pitch: 1.0316, r_knee: 0.3231, r_ankle_pitch: -0.2029,
    r_ankle_roll: 0.1657}
- beat: 8.75
  pose: {head_pan: 0.0205, head_tilt: -0.024, l_shoulder_pitch: 1.6259, l_shoulder_roll: 0.212, l_elbow: 1.2302, r_shoulder_pitch: 1.2275, r_shoulder_roll: -0.2443, r_elbow: 2.1205, l_hip_yaw: 0.2317, l_hip_roll: 0.2661,
    l_hip_pitch: 1.0897, l_knee: 0.8761, l_ankle_pitch: 0.3144, l_ankle_roll: -0.2415, r_hip_yaw: 0.0264, r_hip_roll: -0.0951, r_hip_pitch: 1.0401, r_knee: 0.3146, r_ankle_pitch: -0.2152, r_ankle_roll: 0.1729}
- beat: 8.875
  pose: {head_pan: 0.012, head_tilt: -0.0163, l_shoulder_pitch: 1.6565, l_shoulder_roll: 0.184, l_elbow: 1.2082, r_shoulder_pitch: 1.2022, r_shoulder_roll: -0.2096, r_elbow: 2.1316, l_hip_yaw: 0.2621, l_hip_roll: 0.2552,
    l_hip_pitch: 1.1037, l_knee: 0.9094, l_ankle_pitch: 0.3345, l_ankle_roll: -0.2384, r_hip_yaw: 0.0547, r_hip_roll: -0.1085, r_hip_pitch: 1.0467, r_knee: 0.3077, r_ankle_pitch: -0.2256, r_ankle_roll: 0.1794}
- beat: 9
  pose: {head_pan: 0.0016, head_tilt: -0.009, l_shoulder_pitch: 1.6813, l_shoulder_roll: 0.155, l_elbow: 1.1913, r_shoulder_pitch: 1.1672, r_shoulder_roll: -0.1696, r_elbow: 2.1462, l_hip_yaw: 0.2891, l_hip_roll: 0.2485,
    l_hip_pitch: 1.1135, l_knee: 0.9372, l_ankle_pitch: 0.3522, l_ankle_roll: -0.2368, r_hip_yaw: 0.0801, r_hip_roll: -0.1178, r_hip_pitch: 1.0506, r_knee: 0.3027, r_ankle_pitch: -0.2332, r_ankle_roll: 0.1842}
- beat: 9.125
  pose: {head_pan: -0.0079, head_tilt: -0.0029, l_shoulder_pitch: 1.6946, l_shoulder_roll: 0.1276, l_elbow: 1.1913, r_shoulder_pitch: 1.1278, r_shoulder_roll: -0.1259, r_elbow: 2.1613, l_hip_yaw: 0.3104,
    l_hip_roll: 0.2439, l_hip_pitch: 1.1199, l_knee: 0.9583, l_ankle_pitch: 0.3663, l_ankle_roll: -0.2358, r_hip_yaw: 0.1002, r_hip_roll: -0.1248, r_hip_pitch: 1.0529, r_knee: 0.2992, r_ankle_pitch: -0.2385,
    r_ankle_roll: 0.1879}
- beat: 9.25
  pose: {head_pan: -0.0141, head_tilt: -0.0, l_shoulder_pitch: 1.6914, l_shoulder_roll: 0.1084, l_elbow: 1.2191, r_shoulder_pitch: 1.0926, r_shoulder_roll: -0.0854, r_elbow: 2.1742, l_hip_yaw: 0.3223, l_hip_roll: 0.2388,
    l_hip_pitch: 1.1221, l_knee: 0.9695, l_ankle_pitch: 0.3745, l_ankle_roll: -0.2343, r_hip_yaw: 0.1115, r_hip_roll: -0.1312, r_hip_pitch: 1.0542, r_knee: 0.2974, r_ankle_pitch: -0.2412, r_ankle_roll: 0.1908}
- beat: 9.375
  pose: {head_pan: -0.0172, head_tilt: -0.0009, l_shoulder_pitch: 1.6765, l_shoulder_roll: 0.101, l_elbow: 1.2636, r_shoulder_pitch: 1.0666, r_shoulder_roll: -0.0554, r_elbow: 2.1826, l_hip_yaw: 0.3269,
    l_hip_roll: 0.2316, l_hip_pitch: 1.1198, l_knee: 0.9733, l_ankle_pitch: 0.3789, l_ankle_roll: -0.2318, r_hip_yaw: 0.1163, r_hip_roll: -0.1391, r_hip_pitch: 1.0542, r_knee: 0.2969, r_ankle_pitch: -0.2419,
    r_ankle_roll: 0.1938}
- beat: 9.5
  pose: {head_pan: -0.0193, head_tilt: -0.0059, l_shoulder_pitch: 1.657, l_shoulder_roll: 0.1112, l_elbow: 1.3109, r_shoulder_pitch: 1.0562, r_shoulder_roll: -0.0401, r_elbow: 2.1838, l_hip_yaw: 0.3273,
    l_hip_roll: 0.2221, l_hip_pitch: 1.1138, l_knee: 0.9729, l_ankle_pitch: 0.3812, l_ankle_roll: -0.2282, r_hip_yaw: 0.1176, r_hip_roll: -0.1489, r_hip_pitch: 1.0531, r_knee: 0.2974, r_ankle_pitch: -0.2413,
    r_ankle_roll: 0.1973}
- beat: 9.625
  pose: {head_pan: -0.0235, head_tilt: -0.0131, l_shoulder_pitch: 1.6436, l_shoulder_roll: 0.1329, l_elbow: 1.3474, r_shoulder_pitch: 1.0611, r_shoulder_roll: -0.0329, r_elbow: 2.1794, l_hip_yaw: 0.329,
    l_hip_roll: 0.2132, l_hip_pitch: 1.11, l_knee: 0.9739, l_ankle_pitch: 0.3837, l_ankle_roll: -0.2252, r_hip_yaw: 0.1198, r_hip_roll: -0.1582, r_hip_pitch: 1.0532, r_knee: 0.2975, r_ankle_pitch: -0.2417,
    r_ankle_roll: 0.2005}
- beat: 9.75
  pose: {head_pan: -0.0304, head_tilt: -0.0209, l_shoulder_pitch: 1.6379, l_shoulder_roll: 0.155, l_elbow: 1.3652, r_shoulder_pitch: 1.0789, r_shoulder_roll: -0.0311, r_elbow: 2.1718, l_hip_yaw: 0.3329,
    l_hip_roll: 0.208, l_hip_pitch: 1.1121, l_knee: 0.9779, l_ankle_pitch: 0.3859, l_ankle_roll: -0.2237, r_hip_yaw: 0.123, r_hip_roll: -0.1638, r_hip_pitch: 1.0559, r_knee: 0.2965, r_ankle_pitch: -0.2439,
    r_ankle_roll: 0.2026}
- beat: 9.875
  pose: {head_pan: -0.0377, head_tilt: -0.0283, l_shoulder_pitch: 1.6347, l_shoulder_roll: 0.1701, l_elbow: 1.3681, r_shoulder_pitch: 1.1029, r_shoulder_roll: -0.0343, r_elbow: 2.1641, l_hip_yaw: 0.3359,
    l_hip_roll: 0.2052, l_hip_pitch: 1.1183, l_knee: 0.9821, l_ankle_pitch: 0.3867, l_ankle_roll: -0.2231, r_hip_yaw: 0.1247, r_hip_roll: -0.1666, r_hip_pitch: 1.0604, r_knee: 0.2947, r_ankle_pitch: -0.2471,
    r_ankle_roll: 0.2038}
- beat: 10
  pose: {head_pan: -0.0442, head_tilt: -0.0346, l_shoulder_pitch: 1.6319, l_shoulder_roll: 0.1802, l_elbow: 1.3619, r_shoulder_pitch: 1.1312, r_shoulder_roll: -0.0418, r_elbow: 2.1549, l_hip_yaw: 0.3369,
    l_hip_roll: 0.2025, l_hip_pitch: 1.1269, l_knee: 0.9856, l_ankle_pitch: 0.3858, l_ankle_roll: -0.2225, r_hip_yaw: 0.1238, r_hip_roll: -0.1687, r_hip_pitch: 1.0666, r_knee: 0.2924, r_ankle_pitch: -0.2508,
    r_ankle_roll: 0.2049}
- beat: 10.125
  pose: {head_pan: -0.0505, head_tilt: -0.0402, l_shoulder_pitch: 1.6286, l_shoulder_roll: 0.1906, l_elbow: 1.3539, r_shoulder_pitch: 1.1602, r_shoulder_roll: -0.0497, r_elbow: 2.1434, l_hip_yaw: 0.3364,
    l_hip_roll: 0.1999, l_hip_pitch: 1.1369, l_knee: 0.9881, l_ankle_pitch: 0.3836, l_ankle_roll: -0.2219, r_hip_yaw: 0.1211, r_hip_roll: -0.1703, r_hip_pitch: 1.0739, r_knee: 0.2899, r_ankle_pitch: -0.2548,
    r_ankle_roll: 0.2058}
- beat: 10.25
  pose: {head_pan: -0.0572, head_tilt: -0.0451, l_shoulder_pitch: 1.6254, l_shoulder_roll: 0.204, l_elbow: 1.3486, r_shoulder_pitch: 1.1858, r_shoulder_roll: -0.0551, r_elbow: 2.1314, l_hip_yaw: 0.3351,
    l_hip_roll: 0.1987, l_hip_pitch: 1.1477, l_knee: 0.9896, l_ankle_pitch: 0.3804, l_ankle_roll: -0.2219, r_hip_yaw: 0.1175, r_hip_roll: -0.1704, r_hip_pitch: 1.0817, r_knee: 0.2874, r_ankle_pitch: -0.2588,
    r_ankle_roll: 0.2059}
- beat: 10.375
  pose: {head_pan: -0.0638, head_tilt: -0.0493, l_shoulder_pitch: 1.6244, l_shoulder_roll: 0.2204, l_elbow: 1.3471, r_shoulder_pitch: 1.2078, r_shoulder_roll: -0.0579, r_elbow: 2.1205, l_hip_yaw: 0.3335,
    l_hip_roll: 0.1992, l_hip_pitch: 1.1598, l_knee: 0.9903, l_ankle_pitch: 0.3762, l_ankle_roll: -0.2228, r_hip_yaw: 0.1133, r_hip_roll: -0.1685, r_hip_pitch: 1.09, r_knee: 0.2848, r_ankle_pitch: -0.2629,
    r_ankle_roll: 0.2052}
- beat: 10.5
  pose: {head_pan: -0.0694, head_tilt: -0.0522, l_shoulder_pitch: 1.6274, l_shoulder_roll: 0.2384, l_elbow: 1.3483, r_shoulder_pitch: 1.2281, r_shoulder_roll: -0.0608, r_elbow: 2.1109, l_hip_yaw: 0.3315,
    l_hip_roll: 0.2012, l_hip_pitch: 1.1729, l_knee: 0.9903, l_ankle_pitch: 0.3712, l_ankle_roll: -0.2242, r_hip_yaw: 0.1084, r_hip_roll: -0.1649, r_hip_pitch: 1.0988, r_knee: 0.2822, r_ankle_pitch: -0.267,
    r_ankle_roll: 0.2038}
- beat: 10.625
  pose: {head_pan: -0.0735, head_tilt: -0.0535, l_shoulder_pitch: 1.6342, l_shoulder_roll: 0.2571, l_elbow: 1.3513, r_shoulder_pitch: 1.2466, r_shoulder_roll: -0.0658, r_elbow: 2.1032, l_hip_yaw: 0.3284,
    l_hip_roll: 0.2041, l_hip_pitch: 1.1854, l_knee: 0.9887, l_ankle_pitch: 0.3652, l_ankle_roll: -0.2261, r_hip_yaw: 0.1025, r_hip_roll: -0.1601, r_hip_pitch: 1.1073, r_knee: 0.2797, r_ankle_pitch: -0.2706,
    r_ankle_roll: 0.2019}
- beat: 10.75
  pose: {head_pan: -0.0765, head_tilt: -0.0538, l_shoulder_pitch: 1.6428, l_shoulder_roll: 0.2767, l_elbow: 1.3549, r_shoulder_pitch: 1.2628, r_shoulder_roll: -0.0725, r_elbow: 2.0972, l_hip_yaw: 0.3236,
    l_hip_roll: 0.207, l_hip_pitch: 1.1954, l_knee: 0.9849, l_ankle_pitch: 0.3587, l_ankle_roll: -0.2277, r_hip_yaw: 0.0955, r_hip_roll: -0.1554, r_hip_pitch: 1.1143, r_knee: 0.2779, r_ankle_pitch: -0.2732,
    r_ankle_roll: 0.1998}
- beat: 10.875
  pose: {head_pan: -0.0777, head_tilt: -0.0536, l_shoulder_pitch: 1.6512, l_shoulder_roll: 0.2993, l_elbow: 1.3575, r_shoulder_pitch: 1.2779, r_shoulder_roll: -0.0788, r_elbow: 2.0909, l_hip_yaw: 0.3172,
    l_hip_roll: 0.2076, l_hip_pitch: 1.2003, l_knee: 0.9787, l_ankle_pitch: 0.3522, l_ankle_roll: -0.2283, r_hip_yaw: 0.0879, r_hip_roll: -0.1531, r_hip_pitch: 1.1189, r_knee: 0.277, r_ankle_pitch: -0.2744,
    r_ankle_roll: 0.1985}
- beat: 11
  pose: {head_pan: -0.0761, head_tilt: -0.0539, l_shoulder_pitch: 1.6553, l_shoulder_roll: 0.3269, l_elbow: 1.3572, r_shoulder_pitch: 1.294, r_shoulder_roll: -0.0832, r_elbow: 2.0808, l_hip_yaw: 0.3096,
    l_hip_roll: 0.2042, l_hip_pitch: 1.1982, l_knee: 0.9708, l_ankle_pitch: 0.3471, l_ankle_roll: -0.2271, r_hip_yaw: 0.0804, r_hip_roll: -0.1555, r_hip_pitch: 1.1201, r_knee: 0.2775, r_ankle_pitch: -0.2738,
    r_ankle_roll: 0.1987}
- beat: 11.125
  pose: {head_pan: -0.0723, head_tilt: -0.0559, l_shoulder_pitch: 1.6512, l_shoulder_roll: 0.3611, l_elbow: 1.3541, r_shoulder_pitch: 1.3122, r_shoulder_roll: -0.0856, r_elbow: 2.0653, l_hip_yaw: 0.3017,
    l_hip_roll: 0.1959, l_hip_pitch: 1.1871, l_knee: 0.9618, l_ankle_pitch: 0.3444, l_ankle_roll: -0.2237, r_hip_yaw: 0.0746, r_hip_roll: -0.1636, r_hip_pitch: 1.1166, r_knee: 0.2797, r_ankle_pitch: -0.271,
    r_ankle_roll: 0.2008}
- beat: 11.25
  pose: {head_pan: -0.0695, head_tilt: -0.0598, l_shoulder_pitch: 1.6428, l_shoulder_roll: 0.3993, l_elbow: 1.3507, r_shoulder_pitch: 1.3307, r_shoulder_roll: -0.0875, r_elbow: 2.0489, l_hip_yaw: 0.2953,
    l_hip_roll: 0.186, l_hip_pitch: 1.1722, l_knee: 0.9537, l_ankle_pitch: 0.3438, l_ankle_roll: -0.2197, r_hip_yaw: 0.071, r_hip_roll: -0.174, r_hip_pitch: 1.1108, r_knee: 0.2826, r_ankle_pitch: -0.2673,
    r_ankle_roll: 0.2038}
- beat: 11.375
  pose: {head_pan: -0.0687, head_tilt: -0.0664, l_shoulder_pitch: 1.6305, l_shoulder_roll: 0.4382, l_elbow: 1.3495, r_shoulder_pitch: 1.3456, r_shoulder_roll: -0.0901, r_elbow: 2.0355, l_hip_yaw: 0.2923,
    l_hip_roll: 0.1766, l_hip_pitch: 1.1565, l_knee: 0.9482, l_ankle_pitch: 0.3456, l_ankle_roll: -0.2159, r_hip_yaw: 0.0709, r_hip_roll: -0.1843, r_hip_pitch: 1.1038, r_knee: 0.2858, r_ankle_pitch: -0.2633,
    r_ankle_roll: 0.2068}
- beat: 11.5
  pose: {head_pan: -0.0686, head_tilt: -0.0752, l_shoulder_pitch: 1.6132, l_shoulder_roll: 0.4744, l_elbow: 1.3509, r_shoulder_pitch: 1.3554, r_shoulder_roll: -0.0946, r_elbow: 2.0247, l_hip_yaw: 0.292,
    l_hip_roll: 0.1685, l_hip_pitch: 1.1403, l_knee: 0.9448, l_ankle_pitch: 0.3493, l_ankle_roll: -0.2127, r_hip_yaw: 0.0737, r_hip_roll: -0.1939, r_hip_pitch: 1.0956, r_knee: 0.289, r_ankle_pitch: -0.2591,
    r_ankle_roll: 0.2097}
- beat: 11.625
  pose: {head_pan: -0.0687, head_tilt: -0.0843, l_shoulder_pitch: 1.5921, l_shoulder_roll: 0.5054, l_elbow: 1.3532, r_shoulder_pitch: 1.3606, r_shoulder_roll: -0.1033, r_elbow: 2.0167, l_hip_yaw: 0.2939,
    l_hip_roll: 0.1613, l_hip_pitch: 1.1244, l_knee: 0.9435, l_ankle_pitch: 0.3544, l_ankle_roll: -0.2097, r_hip_yaw: 0.0788, r_hip_roll: -0.2028, r_hip_pitch: 1.0868, r_knee: 0.2921, r_ankle_pitch: -0.2549,
    r_ankle_roll: 0.2125}
- beat: 11.75
  pose: {head_pan: -0.0686, head_tilt: -0.0905, l_shoulder_pitch: 1.5743, l_shoulder_roll: 0.5318, l_elbow: 1.3542, r_shoulder_pitch: 1.3645, r_shoulder_roll: -0.1148, r_elbow: 2.0115, l_hip_yaw: 0.2964,
    l_hip_roll: 0.1539, l_hip_pitch: 1.1119, l_knee: 0.9436, l_ankle_pitch: 0.3594, l_ankle_roll: -0.2068, r_hip_yaw: 0.0836, r_hip_roll: -0.2117, r_hip_pitch: 1.0803, r_knee: 0.2943, r_ankle_pitch: -0.2519,
    r_ankle_roll: 0.2156}
- beat: 11.875
  pose: {head_pan: -0.0674, head_tilt: -0.0921, l_shoulder_pitch: 1.5666, l_shoulder_roll: 0.5522, l_elbow: 1.3531, r_shoulder_pitch: 1.3691, r_shoulder_roll: -0.1252, r_elbow: 2.0094, l_hip_yaw: 0.2984,
    l_hip_roll: 0.1451, l_hip_pitch: 1.1065, l_knee: 0.9451, l_ankle_pitch: 0.3628, l_ankle_roll: -0.2034, r_hip_yaw: 0.0863, r_hip_roll: -0.2213, r_hip_pitch: 1.0789, r_knee: 0.2948, r_ankle_pitch: -0.2516,
    r_ankle_roll: 0.2192}
- beat: 12
  pose: {head_pan: -0.0658, head_tilt: -0.091, l_shoulder_pitch: 1.5665, l_shoulder_roll: 0.5667, l_elbow: 1.3523, r_shoulder_pitch: 1.374, r_shoulder_roll: -0.132, r_elbow: 2.0089, l_hip_yaw: 0.2996, l_hip_roll: 0.1347,
    l_hip_pitch: 1.1071, l_knee: 0.9476, l_ankle_pitch: 0.3649, l_ankle_roll: -0.1997, r_hip_yaw: 0.0867, r_hip_roll: -0.2318, r_hip_pitch: 1.082, r_knee: 0.2936, r_ankle_pitch: -0.2535, r_ankle_roll: 0.2235}
- beat: 12.125
  pose: {head_pan: -0.065, head_tilt: -0.089, l_shoulder_pitch: 1.5705, l_shoulder_roll: 0.5751, l_elbow: 1.3526, r_shoulder_pitch: 1.3783, r_shoulder_roll: -0.135, r_elbow: 2.0099, l_hip_yaw: 0.3009, l_hip_roll: 0.1233,
    l_hip_pitch: 1.1119, l_knee: 0.9518, l_ankle_pitch: 0.3665, l_ankle_roll: -0.1956, r_hip_yaw: 0.0863, r_hip_roll: -0.2431, r_hip_pitch: 1.0882, r_knee: 0.2913, r_ankle_pitch: -0.2572, r_ankle_roll: 0.2282}
- beat: 12.25
  pose: {head_pan: -0.0653, head_tilt: -0.0873, l_shoulder_pitch: 1.5777, l_shoulder_roll: 0.5782, l_elbow: 1.3525, r_shoulder_pitch: 1.3828, r_shoulder_roll: -0.137, r_elbow: 2.0127, l_hip_yaw: 0.303,
    l_hip_roll: 0.1121, l_hip_pitch: 1.1187, l_knee: 0.9575, l_ankle_pitch: 0.3684, l_ankle_roll: -0.1916, r_hip_yaw: 0.0862, r_hip_roll: -0.2542, r_hip_pitch: 1.0954, r_knee: 0.2885, r_ankle_pitch: -0.2615,
    r_ankle_roll: 0.233}
- beat: 12.375
  pose: {head_pan: -0.066, head_tilt: -0.0864, l_shoulder_pitch: 1.5875, l_shoulder_roll: 0.5763, l_elbow: 1.3513, r_shoulder_pitch: 1.3891, r_shoulder_roll: -0.1401, r_elbow: 2.0166, l_hip_yaw: 0.3058,
    l_hip_roll: 0.1015, l_hip_pitch: 1.1254, l_knee: 0.9639, l_ankle_pitch: 0.371, l_ankle_roll: -0.1878, r_hip_yaw: 0.0868, r_hip_roll: -0.2647, r_hip_pitch: 1.1022, r_knee: 0.2857, r_ankle_pitch: -0.2658,
    r_ankle_roll: 0.2378}
- beat: 12.5
  pose: {head_pan: -0.0666, head_tilt: -0.0859, l_shoulder_pitch: 1.5972, l_shoulder_roll: 0.57, l_elbow: 1.3514, r_shoulder_pitch: 1.3967, r_shoulder_roll: -0.1444, r_elbow: 2.0205, l_hip_yaw: 0.309, l_hip_roll: 0.0921,
    l_hip_pitch: 1.1308, l_knee: 0.9706, l_ankle_pitch: 0.3741, l_ankle_roll: -0.1844, r_hip_yaw: 0.0883, r_hip_roll: -0.2743, r_hip_pitch: 1.1076, r_knee: 0.2833, r_ankle_pitch: -0.2695, r_ankle_roll: 0.2422}
- beat: 12.625
  pose: {head_pan: -0.0671, head_tilt: -0.0861, l_shoulder_pitch: 1.6034, l_shoulder_roll: 0.561, l_elbow: 1.3542, r_shoulder_pitch: 1.4039, r_shoulder_roll: -0.1491, r_elbow: 2.0232, l_hip_yaw: 0.3128,
    l_hip_roll: 0.0845, l_hip_pitch: 1.1337, l_knee: 0.9768, l_ankle_pitch: 0.3778, l_ankle_roll: -0.1815, r_hip_yaw: 0.0909, r_hip_roll: -0.2824, r_hip_pitch: 1.1107, r_knee: 0.2816, r_ankle_pitch: -0.272,
    r_ankle_roll: 0.246}
- beat: 12.75
  pose: {head_pan: -0.0674, head_tilt: -0.0869, l_shoulder_pitch: 1.6044, l_shoulder_roll: 0.5512, l_elbow: 1.3583, r_shoulder_pitch: 1.4093, r_shoulder_roll: -0.154, r_elbow: 2.0249, l_hip_yaw: 0.317,
    l_hip_roll: 0.0792, l_hip_pitch: 1.1326, l_knee: 0.9818, l_ankle_pitch: 0.3821, l_ankle_roll: -0.1793, r_hip_yaw: 0.095, r_hip_roll: -0.2887, r_hip_pitch: 1.1104, r_knee: 0.281, r_ankle_pitch: -0.2728,
    r_ankle_roll: 0.249}
- beat: 12.875
  pose: {head_pan: -0.0677, head_tilt: -0.0878, l_shoulder_pitch: 1.601, l_shoulder_roll: 0.5432, l_elbow: 1.3612, r_shoulder_pitch: 1.4139, r_shoulder_roll: -0.1589, r_elbow: 2.026, l_hip_yaw: 0.3213,
    l_hip_roll: 0.0754, l_hip_pitch: 1.127, l_knee: 0.9851, l_ankle_pitch: 0.3868, l_ankle_roll: -0.1776, r_hip_yaw: 0.1003, r_hip_roll: -0.2937, r_hip_pitch: 1.1068, r_knee: 0.2816, r_ankle_pitch: -0.2718,
    r_ankle_roll: 0.2513}
- beat: 13
  pose: {head_pan: -0.0682, head_tilt: -0.0888, l_shoulder_pitch: 1.5941, l_shoulder_roll: 0.5391, l_elbow: 1.3633, r_shoulder_pitch: 1.4194, r_shoulder_roll: -0.1642, r_elbow: 2.0276, l_hip_yaw: 0.3249,
    l_hip_roll: 0.0726, l_hip_pitch: 1.1182, l_knee: 0.9863, l_ankle_pitch: 0.3912, l_ankle_roll: -0.1763, r_hip_yaw: 0.1057, r_hip_roll: -0.298, r_hip_pitch: 1.1009, r_knee: 0.2832, r_ankle_pitch: -0.2694,
    r_ankle_roll: 0.253}
- beat: 13.125
  pose: {head_pan: -0.0687, head_tilt: -0.0901, l_shoulder_pitch: 1.5852, l_shoulder_roll: 0.5391, l_elbow: 1.3672, r_shoulder_pitch: 1.4263, r_shoulder_roll: -0.1699, r_elbow: 2.0296, l_hip_yaw: 0.3272,
    l_hip_roll: 0.0708, l_hip_pitch: 1.1093, l_knee: 0.986, l_ankle_pitch: 0.3944, l_ankle_roll: -0.1753, r_hip_yaw: 0.1098, r_hip_roll: -0.301, r_hip_pitch: 1.0951, r_knee: 0.285, r_ankle_pitch: -0.2668,
    r_ankle_roll: 0.254}
- beat: 13.25
  pose: {head_pan: -0.0695, head_tilt: -0.0925, l_shoulder_pitch: 1.5748, l_shoulder_roll: 0.5425, l_elbow: 1.376, r_shoulder_pitch: 1.4338, r_shoulder_roll: -0.1758, r_elbow: 2.031, l_hip_yaw: 0.3265,
    l_hip_roll: 0.0723, l_hip_pitch: 1.1041, l_knee: 0.9834, l_ankle_pitch: 0.3945, l_ankle_roll: -0.1756, r_hip_yaw: 0.1103, r_hip_roll: -0.2998, r_hip_pitch: 1.0913, r_knee: 0.2864, r_ankle_pitch: -0.2646,
    r_ankle_roll: 0.2534}
- beat: 13.375
  pose: {head_pan: -0.0706, head_tilt: -0.0956, l_shoulder_pitch: 1.5633, l_shoulder_roll: 0.547, l_elbow: 1.3891, r_shoulder_pitch: 1.4392, r_shoulder_roll: -0.1815, r_elbow: 2.0313, l_hip_yaw: 0.3219,
    l_hip_roll: 0.0801, l_hip_pitch: 1.1034, l_knee: 0.9777, l_ankle_pitch: 0.3904, l_ankle_roll: -0.1784, r_hip_yaw: 0.1064, r_hip_roll: -0.2912, r_hip_pitch: 1.0894, r_knee: 0.2876, r_ankle_pitch: -0.2626,
    r_ankle_roll: 0.2496}
- beat: 13.5
  pose: {head_pan: -0.0714, head_tilt: -0.099, l_shoulder_pitch: 1.5528, l_shoulder_roll: 0.5509, l_elbow: 1.4012, r_shoulder_pitch: 1.4426, r_shoulder_roll: -0.1854, r_elbow: 2.0299, l_hip_yaw: 0.3109,
    l_hip_roll: 0.0983, l_hip_pitch: 1.1076, l_knee: 0.966, l_ankle_pitch: 0.3795, l_ankle_roll: -0.1851, r_hip_yaw: 0.0957, r_hip_roll: -0.2706, r_hip_pitch: 1.0891, r_knee: 0.2891, r_ankle_pitch: -0.26,
    r_ankle_roll: 0.2409}
- beat: 13.625
  pose: {head_pan: -0.0706, head_tilt: -0.1022, l_shoulder_pitch: 1.5434, l_shoulder_roll: 0.5528, l_elbow: 1.4076, r_shoulder_pitch: 1.4494, r_shoulder_roll: -0.1866, r_elbow: 2.027, l_hip_yaw: 0.2937,
    l_hip_roll: 0.1238, l_hip_pitch: 1.1131, l_knee: 0.9473, l_ankle_pitch: 0.3627, l_ankle_roll: -0.1946, r_hip_yaw: 0.0787, r_hip_roll: -0.2416, r_hip_pitch: 1.0889, r_knee: 0.2912, r_ankle_pitch: -0.2562,
    r_ankle_roll: 0.2285}
- beat: 13.75
  pose: {head_pan: -0.0672, head_tilt: -0.1047, l_shoulder_pitch: 1.5298, l_shoulder_roll: 0.554, l_elbow: 1.4087, r_shoulder_pitch: 1.4641, r_shoulder_roll: -0.1858, r_elbow: 2.024, l_hip_yaw: 0.2692,
    l_hip_roll: 0.155, l_hip_pitch: 1.1163, l_knee: 0.9189, l_ankle_pitch: 0.3397, l_ankle_roll: -0.2061, r_hip_yaw: 0.0545, r_hip_roll: -0.2063, r_hip_pitch: 1.0875, r_knee: 0.295, r_ankle_pitch: -0.2498,
    r_ankle_roll: 0.2134}
- beat: 13.875
  pose: {head_pan: -0.0629, head_tilt: -0.1058, l_shoulder_pitch: 1.5106, l_shoulder_roll: 0.5593, l_elbow: 1.4088, r_shoulder_pitch: 1.4838, r_shoulder_roll: -0.1855, r_elbow: 2.0236, l_hip_yaw: 0.2403,
    l_hip_roll: 0.1888, l_hip_pitch: 1.1155, l_knee: 0.8835, l_ankle_pitch: 0.3133, l_ankle_roll: -0.2186, r_hip_yaw: 0.026, r_hip_roll: -0.1683, r_hip_pitch: 1.0844, r_knee: 0.3005, r_ankle_pitch: -0.2408,
    r_ankle_roll: 0.1972}
- beat: 14
  pose: {head_pan: -0.0592, head_tilt: -0.1048, l_shoulder_pitch: 1.4865, l_shoulder_roll: 0.573, l_elbow: 1.409, r_shoulder_pitch: 1.5033, r_shoulder_roll: -0.1876, r_elbow: 2.0258, l_hip_yaw: 0.2092,
    l_hip_roll: 0.2236, l_hip_pitch: 1.1095, l_knee: 0.8426, l_ankle_pitch: 0.2853, l_ankle_roll: -0.2315, r_hip_yaw: -0.0045, r_hip_roll: -0.1299, r_hip_pitch: 1.0792, r_knee: 0.3081, r_ankle_pitch: -0.2291,
    r_ankle_roll: 0.1808}
- beat: 14.125
  pose: {head_pan: -0.0567, head_tilt: -0.1026, l_shoulder_pitch: 1.4599, l_shoulder_roll: 0.593, l_elbow: 1.4096, r_shoulder_pitch: 1.5179, r_shoulder_roll: -0.1916, r_elbow: 2.0281, l_hip_yaw: 0.1785,
    l_hip_roll: 0.2573, l_hip_pitch: 1.0995, l_knee: 0.7999, l_ankle_pitch: 0.2579, l_ankle_roll: -0.2441, r_hip_yaw: -0.0348, r_hip_roll: -0.0934, r_hip_pitch: 1.0726, r_knee: 0.3171, r_ankle_pitch: -0.2157,
    r_ankle_roll: 0.1653}
- beat: 14.25
  pose: {head_pan: -0.0558, head_tilt: -0.0998, l_shoulder_pitch: 1.4334, l_shoulder_roll: 0.6156, l_elbow: 1.4111, r_shoulder_pitch: 1.526, r_shoulder_roll: -0.1953, r_elbow: 2.0293, l_hip_yaw: 0.1504,
    l_hip_roll: 0.2879, l_hip_pitch: 1.0873, l_knee: 0.759, l_ankle_pitch: 0.233, l_ankle_roll: -0.2556, r_hip_yaw: -0.0625, r_hip_roll: -0.0609, r_hip_pitch: 1.0656, r_knee: 0.327, r_ankle_pitch: -0.2019,
    r_ankle_roll: 0.1517}
- beat: 14.375
  pose: {head_pan: -0.056, head_tilt: -0.0968, l_shoulder_pitch: 1.4109, l_shoulder_roll: 0.6367, l_elbow: 1.4133, r_shoulder_pitch: 1.532, r_shoulder_roll: -0.1967, r_elbow: 2.0305, l_hip_yaw: 0.1261,
    l_hip_roll: 0.3147, l_hip_pitch: 1.0755, l_knee: 0.7224, l_ankle_pitch: 0.2113, l_ankle_roll: -0.2657, r_hip_yaw: -0.0869, r_hip_roll: -0.0329, r_hip_pitch: 1.0596, r_knee: 0.3368, r_ankle_pitch: -0.1889,
    r_ankle_roll: 0.1402}
- beat: 14.5
  pose: {head_pan: -0.0567, head_tilt: -0.0936, l_shoulder_pitch: 1.396, l_shoulder_roll: 0.6533, l_elbow: 1.4155, r_shoulder_pitch: 1.5411, r_shoulder_roll: -0.1946, r_elbow: 2.0322, l_hip_yaw: 0.1064,
    l_hip_roll: 0.3369, l_hip_pitch: 1.0659, l_knee: 0.6914, l_ankle_pitch: 0.193, l_ankle_roll: -0.2742, r_hip_yaw: -0.1072, r_hip_roll: -0.0099, r_hip_pitch: 1.0555, r_knee: 0.3455, r_ankle_pitch: -0.1778,
    r_ankle_roll: 0.1309}
- beat: 14.625
  pose: {head_pan: -0.0575, head_tilt: -0.09, l_shoulder_pitch: 1.389, l_shoulder_roll: 0.664, l_elbow: 1.4174, r_shoulder_pitch: 1.5544, r_shoulder_roll: -0.1895, r_elbow: 2.0333, l_hip_yaw: 0.0911, l_hip_roll: 0.3544,
    l_hip_pitch: 1.0592, l_knee: 0.6664, l_ankle_pitch: 0.1781, l_ankle_roll: -0.2811, r_hip_yaw: -0.1234, r_hip_roll: 0.0081, r_hip_pitch: 1.0535, r_knee: 0.3527, r_ankle_pitch: -0.1693, r_ankle_roll: 0.1238}
- beat: 14.75
  pose: {head_pan: -0.0582, head_tilt: -0.0854, l_shoulder_pitch: 1.388, l_shoulder_roll: 0.669, l_elbow: 1.4193, r_shoulder_pitch: 1.5684, r_shoulder_roll: -0.1826, r_elbow: 2.0343, l_hip_yaw: 0.0804,
    l_hip_roll: 0.3667, l_hip_pitch: 1.0559, l_knee: 0.6479, l_ankle_pitch: 0.1665, l_ankle_roll: -0.286, r_hip_yaw: -0.1354, r_hip_roll: 0.021, r_hip_pitch: 1.0537, r_knee: 0.3578, r_ankle_pitch: -0.1637,
    r_ankle_roll: 0.1188}
- beat: 14.875
  pose: {head_pan: -0.0593, head_tilt: -0.0804, l_shoulder_pitch: 1.3911, l_shoulder_roll: 0.6705, l_elbow: 1.4212, r_shoulder_pitch: 1.5797, r_shoulder_roll: -0.1758, r_elbow: 2.0365, l_hip_yaw: 0.0743,
    l_hip_roll: 0.3742, l_hip_pitch: 1.0561, l_knee: 0.6362, l_ankle_pitch: 0.1585, l_ankle_roll: -0.2891, r_hip_yaw: -0.1428, r_hip_roll: 0.029, r_hip_pitch: 1.0557, r_knee: 0.3603, r_ankle_pitch: -0.1613,
    r_ankle_roll: 0.1157}
- beat: 15
  pose: {head_pan: -0.0611, head_tilt: -0.0759, l_shoulder_pitch: 1.3978, l_shoulder_roll: 0.6709, l_elbow: 1.423, r_shoulder_pitch: 1.5864, r_shoulder_roll: -0.1708, r_elbow: 2.0402, l_hip_yaw: 0.0728,
    l_hip_roll: 0.3787, l_hip_pitch: 1.0598, l_knee: 0.6307, l_ankle_pitch: 0.1538, l_ankle_roll: -0.2912, r_hip_yaw: -0.146, r_hip_roll: 0.0342, r_hip_pitch: 1.059, r_knee: 0.3602, r_ankle_pitch: -0.1616,
    r_ankle_roll: 0.1138}
- beat: 15.125
  pose: {head_pan: -0.0631, head_tilt: -0.0723, l_shoulder_pitch: 1.4093, l_shoulder_roll: 0.671, l_elbow: 1.424, r_shoulder_pitch: 1.5894, r_shoulder_roll: -0.1686, r_elbow: 2.0447, l_hip_yaw: 0.0751,
    l_hip_roll: 0.3815, l_hip_pitch: 1.067, l_knee: 0.6304, l_ankle_pitch: 0.1515, l_ankle_roll: -0.2927, r_hip_yaw: -0.1456, r_hip_roll: 0.0377, r_hip_pitch: 1.0636, r_knee: 0.3577, r_ankle_pitch: -0.1644,
    r_ankle_roll: 0.1126}
- beat: 15.25
  pose: {head_pan: -0.0637, head_tilt: -0.0701, l_shoulder_pitch: 1.421, l_shoulder_roll: 0.6706, l_elbow: 1.4253, r_shoulder_pitch: 1.5899, r_shoulder_roll: -0.1675, r_elbow: 2.0475, l_hip_yaw: 0.0794,
    l_hip_roll: 0.3821, l_hip_pitch: 1.0762, l_knee: 0.633, l_ankle_pitch: 0.1507, l_ankle_roll: -0.2934, r_hip_yaw: -0.1434, r_hip_roll: 0.0393, r_hip_pitch: 1.0692, r_knee: 0.354, r_ankle_pitch: -0.1687,
    r_ankle_roll: 0.1121}
- beat: 15.375
  pose: {head_pan: -0.0623, head_tilt: -0.0694, l_shoulder_pitch: 1.4242, l_shoulder_roll: 0.6697, l_elbow: 1.4297, r_shoulder_pitch: 1.5876, r_shoulder_roll: -0.1655, r_elbow: 2.0477, l_hip_yaw: 0.0847,
    l_hip_roll: 0.3787, l_hip_pitch: 1.0863, l_knee: 0.6383, l_ankle_pitch: 0.1513, l_ankle_roll: -0.2925, r_hip_yaw: -0.1399, r_hip_roll: 0.0369, r_hip_pitch: 1.0757, r_knee: 0.3493, r_ankle_pitch: -0.1744,
    r_ankle_roll: 0.1132}
- beat: 15.5
  pose: {head_pan: -0.0609, head_tilt: -0.0694, l_shoulder_pitch: 1.4206, l_shoulder_roll: 0.6686, l_elbow: 1.4359, r_shoulder_pitch: 1.5841, r_shoulder_roll: -0.1634, r_elbow: 2.0472, l_hip_yaw: 0.091,
    l_hip_roll: 0.3726, l_hip_pitch: 1.0964, l_knee: 0.6464, l_ankle_pitch: 0.1537, l_ankle_roll: -0.2905, r_hip_yaw: -0.1352, r_hip_roll: 0.0317, r_hip_pitch: 1.0823, r_knee: 0.344, r_ankle_pitch: -0.1808,
    r_ankle_roll: 0.1154}
- beat: 15.625
  pose: {head_pan: -0.061, head_tilt: -0.0699, l_shoulder_pitch: 1.4182, l_shoulder_roll: 0.6669, l_elbow: 1.4396, r_shoulder_pitch: 1.5816, r_shoulder_roll: -0.162, r_elbow: 2.0472, l_hip_yaw: 0.0985,
    l_hip_roll: 0.3655, l_hip_pitch: 1.1067, l_knee: 0.6569, l_ankle_pitch: 0.1577, l_ankle_roll: -0.2882, r_hip_yaw: -0.1291, r_hip_roll: 0.0254, r_hip_pitch: 1.0885, r_knee: 0.3384, r_ankle_pitch: -0.1876,
    r_ankle_roll: 0.1179}
- beat: 15.75
  pose: {head_pan: -0.0609, head_tilt: -0.0703, l_shoulder_pitch: 1.4186, l_shoulder_roll: 0.6638, l_elbow: 1.4406, r_shoulder_pitch: 1.581, r_shoulder_roll: -0.1615, r_elbow: 2.047, l_hip_yaw: 0.1059,
    l_hip_roll: 0.3575, l_hip_pitch: 1.1164, l_knee: 0.6682, l_ankle_pitch: 0.1624, l_ankle_roll: -0.2854, r_hip_yaw: -0.1228, r_hip_roll: 0.018, r_hip_pitch: 1.0943, r_knee: 0.3331, r_ankle_pitch: -0.1942,
    r_ankle_roll: 0.121}
- beat: 15.875
  pose: {head_pan: -0.0599, head_tilt: -0.0702, l_shoulder_pitch: 1.4195, l_shoulder_roll: 0.6606, l_elbow: 1.4412, r_shoulder_pitch: 1.5819, r_shoulder_roll: -0.1618, r_elbow: 2.0467, l_hip_yaw: 0.1119,
    l_hip_roll: 0.3483, l_hip_pitch: 1.1237, l_knee: 0.6787, l_ankle_pitch: 0.1671, l_ankle_roll: -0.2821, r_hip_yaw: -0.1174, r_hip_roll: 0.0093, r_hip_pitch: 1.0991, r_knee: 0.3287, r_ankle_pitch: -0.1998,
    r_ankle_roll: 0.1245}
- beat: 16
  pose: {head_pan: -0.0591, head_tilt: -0.07, l_shoulder_pitch: 1.42, l_shoulder_roll: 0.6586, l_elbow: 1.4421, r_shoulder_pitch: 1.5827, r_shoulder_roll: -0.1624, r_elbow: 2.0465, l_hip_yaw: 0.116, l_hip_roll: 0.3406,
    l_hip_pitch: 1.1282, l_knee: 0.6867, l_ankle_pitch: 0.171, l_ankle_roll: -0.2792, r_hip_yaw: -0.1134, r_hip_roll: 0.0018, r_hip_pitch: 1.1023, r_knee: 0.3258, r_ankle_pitch: -0.2038, r_ankle_roll: 0.1274}
