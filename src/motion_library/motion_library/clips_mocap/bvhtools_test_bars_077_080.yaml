# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_077_080
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 77-80, amplitude 60%, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0512, head_tilt: 0.0245, l_shoulder_pitch: 0.4519, l_shoulder_roll: 0.2306, l_elbow: 1.0622, r_shoulder_pitch: 0.3872, r_shoulder_roll: -0.1449, r_elbow: 1.3891, l_hip_yaw: 0.1441,
    l_hip_roll: 0.2985, l_hip_pitch: 1.1426, l_knee: 0.7426, l_ankle_pitch: 0.2247, l_ankle_roll: -0.2537, r_hip_yaw: -0.089, r_hip_roll: -0.0359, r_hip_pitch: 1.1026, r_knee: 0.31, r_ankle_pitch: -0.1991,
    r_ankle_roll: 0.1522}
- beat: 0.125
  pose: {head_pan: 0.0523, head_tilt: 0.0219, l_shoulder_pitch: 0.4568, l_shoulder_roll: 0.225, l_elbow: 1.0601, r_shoulder_pitch: 0.3888, r_shoulder_roll: -0.1476, r_elbow: 1.389, l_hip_yaw: 0.1428, l_hip_roll: 0.3009,
    l_hip_pitch: 1.1519, l_knee: 0.7397, l_ankle_pitch: 0.2197, l_ankle_roll: -0.2548, r_hip_yaw: -0.0928, r_hip_roll: -0.0321, r_hip_pitch: 1.1095, r_knee: 0.3079, r_ankle_pitch: -0.202, r_ankle_roll: 0.1512}
- beat: 0.25
  pose: {head_pan: 0.053, head_tilt: 0.0173, l_shoulder_pitch: 0.4626, l_shoulder_roll: 0.2159, l_elbow: 1.0577, r_shoulder_pitch: 0.3908, r_shoulder_roll: -0.1539, r_elbow: 1.388, l_hip_yaw: 0.1406, l_hip_roll: 0.3003,
    l_hip_pitch: 1.1634, l_knee: 0.7365, l_ankle_pitch: 0.2138, l_ankle_roll: -0.2548, r_hip_yaw: -0.0979, r_hip_roll: -0.0308, r_hip_pitch: 1.1193, r_knee: 0.3049, r_ankle_pitch: -0.2062, r_ankle_roll: 0.1514}
- beat: 0.375
  pose: {head_pan: 0.0515, head_tilt: 0.011, l_shoulder_pitch: 0.4664, l_shoulder_roll: 0.2047, l_elbow: 1.055, r_shoulder_pitch: 0.3891, r_shoulder_roll: -0.1633, r_elbow: 1.3877, l_hip_yaw: 0.1383, l_hip_roll: 0.2933,
    l_hip_pitch: 1.1725, l_knee: 0.7351, l_ankle_pitch: 0.21, l_ankle_roll: -0.2523, r_hip_yaw: -0.1025, r_hip_roll: -0.0361, r_hip_pitch: 1.1286, r_knee: 0.302, r_ankle_pitch: -0.2108, r_ankle_roll: 0.1539}
- beat: 0.5
  pose: {head_pan: 0.0472, head_tilt: 0.0086, l_shoulder_pitch: 0.4735, l_shoulder_roll: 0.1957, l_elbow: 1.0477, r_shoulder_pitch: 0.3809, r_shoulder_roll: -0.1667, r_elbow: 1.3882, l_hip_yaw: 0.1364,
    l_hip_roll: 0.282, l_hip_pitch: 1.1765, l_knee: 0.7358, l_ankle_pitch: 0.2091, l_ankle_roll: -0.248, r_hip_yaw: -0.1052, r_hip_roll: -0.0465, r_hip_pitch: 1.1353, r_knee: 0.3, r_ankle_pitch: -0.2144,
    r_ankle_roll: 0.1581}
- beat: 0.625
  pose: {head_pan: 0.0439, head_tilt: 0.0095, l_shoulder_pitch: 0.489, l_shoulder_roll: 0.1912, l_elbow: 1.0337, r_shoulder_pitch: 0.3749, r_shoulder_roll: -0.1653, r_elbow: 1.3888, l_hip_yaw: 0.1329, l_hip_roll: 0.2701,
    l_hip_pitch: 1.1806, l_knee: 0.7339, l_ankle_pitch: 0.2064, l_ankle_roll: -0.2437, r_hip_yaw: -0.1098, r_hip_roll: -0.0571, r_hip_pitch: 1.1432, r_knee: 0.2981, r_ankle_pitch: -0.2182, r_ankle_roll: 0.1622}
- beat: 0.75
  pose: {head_pan: 0.042, head_tilt: 0.0094, l_shoulder_pitch: 0.5024, l_shoulder_roll: 0.1906, l_elbow: 1.02, r_shoulder_pitch: 0.3732, r_shoulder_roll: -0.1668, r_elbow: 1.3892, l_hip_yaw: 0.1274, l_hip_roll: 0.2598,
    l_hip_pitch: 1.1819, l_knee: 0.7289, l_ankle_pitch: 0.2024, l_ankle_roll: -0.2399, r_hip_yaw: -0.116, r_hip_roll: -0.0664, r_hip_pitch: 1.1493, r_knee: 0.2974, r_ankle_pitch: -0.2205, r_ankle_roll: 0.1657}
- beat: 0.875
  pose: {head_pan: 0.0406, head_tilt: 0.0089, l_shoulder_pitch: 0.5101, l_shoulder_roll: 0.1926, l_elbow: 1.0102, r_shoulder_pitch: 0.3726, r_shoulder_roll: -0.1688, r_elbow: 1.3887, l_hip_yaw: 0.1228,
    l_hip_roll: 0.2545, l_hip_pitch: 1.1811, l_knee: 0.7239, l_ankle_pitch: 0.199, l_ankle_roll: -0.238, r_hip_yaw: -0.1209, r_hip_roll: -0.0711, r_hip_pitch: 1.1523, r_knee: 0.2976, r_ankle_pitch: -0.2211,
    r_ankle_roll: 0.1674}
- beat: 1
  pose: {head_pan: 0.0396, head_tilt: 0.0084, l_shoulder_pitch: 0.5147, l_shoulder_roll: 0.1952, l_elbow: 1.0038, r_shoulder_pitch: 0.3722, r_shoulder_roll: -0.1699, r_elbow: 1.3881, l_hip_yaw: 0.1198,
    l_hip_roll: 0.2525, l_hip_pitch: 1.1803, l_knee: 0.72, l_ankle_pitch: 0.1966, l_ankle_roll: -0.2372, r_hip_yaw: -0.124, r_hip_roll: -0.0728, r_hip_pitch: 1.1537, r_knee: 0.2981, r_ankle_pitch: -0.221,
    r_ankle_roll: 0.168}
- beat: 1.125
  pose: {head_pan: 0.0384, head_tilt: 0.0078, l_shoulder_pitch: 0.5195, l_shoulder_roll: 0.1988, l_elbow: 0.997, r_shoulder_pitch: 0.3717, r_shoulder_roll: -0.1709, r_elbow: 1.3873, l_hip_yaw: 0.1166, l_hip_roll: 0.2513,
    l_hip_pitch: 1.1792, l_knee: 0.7156, l_ankle_pitch: 0.1938, l_ankle_roll: -0.2368, r_hip_yaw: -0.1273, r_hip_roll: -0.0736, r_hip_pitch: 1.1548, r_knee: 0.2987, r_ankle_pitch: -0.2207, r_ankle_roll: 0.1682}
- beat: 1.25
  pose: {head_pan: 0.0362, head_tilt: 0.0059, l_shoulder_pitch: 0.5283, l_shoulder_roll: 0.2084, l_elbow: 0.9842, r_shoulder_pitch: 0.3709, r_shoulder_roll: -0.1715, r_elbow: 1.3854, l_hip_yaw: 0.1106,
    l_hip_roll: 0.2526, l_hip_pitch: 1.1763, l_knee: 0.706, l_ankle_pitch: 0.188, l_ankle_roll: -0.2374, r_hip_yaw: -0.1333, r_hip_roll: -0.072, r_hip_pitch: 1.1555, r_knee: 0.3005, r_ankle_pitch: -0.219,
    r_ankle_roll: 0.1674}
- beat: 1.375
  pose: {head_pan: 0.0323, head_tilt: 0.0021, l_shoulder_pitch: 0.5439, l_shoulder_roll: 0.2284, l_elbow: 0.9625, r_shoulder_pitch: 0.3722, r_shoulder_roll: -0.1702, r_elbow: 1.3814, l_hip_yaw: 0.1, l_hip_roll: 0.26,
    l_hip_pitch: 1.1692, l_knee: 0.6871, l_ankle_pitch: 0.177, l_ankle_roll: -0.2404, r_hip_yaw: -0.1438, r_hip_roll: -0.0642, r_hip_pitch: 1.1543, r_knee: 0.3053, r_ankle_pitch: -0.2142, r_ankle_roll: 0.1639}
- beat: 1.5
  pose: {head_pan: 0.0274, head_tilt: -0.0016, l_shoulder_pitch: 0.5631, l_shoulder_roll: 0.2494, l_elbow: 0.9416, r_shoulder_pitch: 0.386, r_shoulder_roll: -0.1682, r_elbow: 1.374, l_hip_yaw: 0.0879, l_hip_roll: 0.2698,
    l_hip_pitch: 1.1637, l_knee: 0.6644, l_ankle_pitch: 0.1627, l_ankle_roll: -0.2445, r_hip_yaw: -0.1564, r_hip_roll: -0.0537, r_hip_pitch: 1.155, r_knee: 0.3103, r_ankle_pitch: -0.2096, r_ankle_roll: 0.1594}
- beat: 1.625
  pose: {head_pan: 0.0232, head_tilt: -0.0036, l_shoulder_pitch: 0.5694, l_shoulder_roll: 0.252, l_elbow: 0.9359, r_shoulder_pitch: 0.4011, r_shoulder_roll: -0.1711, r_elbow: 1.3664, l_hip_yaw: 0.0767,
    l_hip_roll: 0.2724, l_hip_pitch: 1.1611, l_knee: 0.6462, l_ankle_pitch: 0.1506, l_ankle_roll: -0.2455, r_hip_yaw: -0.1685, r_hip_roll: -0.0502, r_hip_pitch: 1.1589, r_knee: 0.3137, r_ankle_pitch: -0.2074,
    r_ankle_roll: 0.1581}
- beat: 1.75
  pose: {head_pan: 0.0209, head_tilt: -0.0037, l_shoulder_pitch: 0.5622, l_shoulder_roll: 0.2453, l_elbow: 0.9427, r_shoulder_pitch: 0.4096, r_shoulder_roll: -0.1783, r_elbow: 1.3629, l_hip_yaw: 0.0679,
    l_hip_roll: 0.267, l_hip_pitch: 1.1549, l_knee: 0.636, l_ankle_pitch: 0.1453, l_ankle_roll: -0.243, r_hip_yaw: -0.1769, r_hip_roll: -0.0554, r_hip_pitch: 1.1598, r_knee: 0.3166, r_ankle_pitch: -0.2053,
    r_ankle_roll: 0.1602}
- beat: 1.875
  pose: {head_pan: 0.0188, head_tilt: -0.0018, l_shoulder_pitch: 0.5535, l_shoulder_roll: 0.2417, l_elbow: 0.9503, r_shoulder_pitch: 0.415, r_shoulder_roll: -0.1837, r_elbow: 1.3612, l_hip_yaw: 0.0636,
    l_hip_roll: 0.2608, l_hip_pitch: 1.1485, l_knee: 0.6334, l_ankle_pitch: 0.1453, l_ankle_roll: -0.2403, r_hip_yaw: -0.1798, r_hip_roll: -0.0622, r_hip_pitch: 1.1579, r_knee: 0.3186, r_ankle_pitch: -0.2036,
    r_ankle_roll: 0.1627}
- beat: 2
  pose: {head_pan: 0.0169, head_tilt: 0.0001, l_shoulder_pitch: 0.5476, l_shoulder_roll: 0.2403, l_elbow: 0.9552, r_shoulder_pitch: 0.4182, r_shoulder_roll: -0.1867, r_elbow: 1.3604, l_hip_yaw: 0.0618,
    l_hip_roll: 0.2565, l_hip_pitch: 1.144, l_knee: 0.6332, l_ankle_pitch: 0.1464, l_ankle_roll: -0.2384, r_hip_yaw: -0.1806, r_hip_roll: -0.0669, r_hip_pitch: 1.156, r_knee: 0.3197, r_ankle_pitch: -0.2025,
    r_ankle_roll: 0.1644}
- beat: 2.125
  pose: {head_pan: 0.0138, head_tilt: 0.003, l_shoulder_pitch: 0.5414, l_shoulder_roll: 0.24, l_elbow: 0.9603, r_shoulder_pitch: 0.4212, r_shoulder_roll: -0.1893, r_elbow: 1.3601, l_hip_yaw: 0.0608, l_hip_roll: 0.2521,
    l_hip_pitch: 1.1392, l_knee: 0.6345, l_ankle_pitch: 0.1487, l_ankle_roll: -0.2365, r_hip_yaw: -0.1803, r_hip_roll: -0.072, r_hip_pitch: 1.1533, r_knee: 0.3207, r_ankle_pitch: -0.2014, r_ankle_roll: 0.1662}
- beat: 2.25
  pose: {head_pan: 0.006, head_tilt: 0.0085, l_shoulder_pitch: 0.5316, l_shoulder_roll: 0.2407, l_elbow: 0.9689, r_shoulder_pitch: 0.4255, r_shoulder_roll: -0.1929, r_elbow: 1.3609, l_hip_yaw: 0.0606, l_hip_roll: 0.2447,
    l_hip_pitch: 1.1315, l_knee: 0.6385, l_ankle_pitch: 0.1536, l_ankle_roll: -0.2333, r_hip_yaw: -0.1784, r_hip_roll: -0.0805, r_hip_pitch: 1.1483, r_knee: 0.322, r_ankle_pitch: -0.1998, r_ankle_roll: 0.1692}
- beat: 2.375
  pose: {head_pan: -0.0125, head_tilt: 0.0151, l_shoulder_pitch: 0.5211, l_shoulder_roll: 0.2437, l_elbow: 0.9823, r_shoulder_pitch: 0.4285, r_shoulder_roll: -0.1963, r_elbow: 1.3654, l_hip_yaw: 0.0637,
    l_hip_roll: 0.2358, l_hip_pitch: 1.1239, l_knee: 0.6478, l_ankle_pitch: 0.1622, l_ankle_roll: -0.2296, r_hip_yaw: -0.1728, r_hip_roll: -0.0909, r_hip_pitch: 1.142, r_knee: 0.3223, r_ankle_pitch: -0.1988,
    r_ankle_roll: 0.1728}
- beat: 2.5
  pose: {head_pan: -0.0356, head_tilt: 0.0151, l_shoulder_pitch: 0.5182, l_shoulder_roll: 0.247, l_elbow: 0.9962, r_shoulder_pitch: 0.4281, r_shoulder_roll: -0.1978, r_elbow: 1.3715, l_hip_yaw: 0.0715,
    l_hip_roll: 0.2321, l_hip_pitch: 1.1253, l_knee: 0.661, l_ankle_pitch: 0.1708, l_ankle_roll: -0.2281, r_hip_yaw: -0.1641, r_hip_roll: -0.0954, r_hip_pitch: 1.1393, r_knee: 0.3196, r_ankle_pitch: -0.201,
    r_ankle_roll: 0.1744}
- beat: 2.625
  pose: {head_pan: -0.0482, head_tilt: 0.0112, l_shoulder_pitch: 0.5196, l_shoulder_roll: 0.2492, l_elbow: 1.0008, r_shoulder_pitch: 0.4288, r_shoulder_roll: -0.1949, r_elbow: 1.3681, l_hip_yaw: 0.0843,
    l_hip_roll: 0.2356, l_hip_pitch: 1.1332, l_knee: 0.6782, l_ankle_pitch: 0.1803, l_ankle_roll: -0.2297, r_hip_yaw: -0.1516, r_hip_roll: -0.0923, r_hip_pitch: 1.1381, r_knee: 0.3152, r_ankle_pitch: -0.2047,
    r_ankle_roll: 0.1733}
- beat: 2.75
  pose: {head_pan: -0.0526, head_tilt: 0.0101, l_shoulder_pitch: 0.5161, l_shoulder_roll: 0.2481, l_elbow: 0.9956, r_shoulder_pitch: 0.43, r_shoulder_roll: -0.1906, r_elbow: 1.3586, l_hip_yaw: 0.0961, l_hip_roll: 0.2397,
    l_hip_pitch: 1.1357, l_knee: 0.6942, l_ankle_pitch: 0.1907, l_ankle_roll: -0.2312, r_hip_yaw: -0.139, r_hip_roll: -0.0894, r_hip_pitch: 1.133, r_knee: 0.3129, r_ankle_pitch: -0.2059, r_ankle_roll: 0.1722}
- beat: 2.875
  pose: {head_pan: -0.0537, head_tilt: 0.01, l_shoulder_pitch: 0.5115, l_shoulder_roll: 0.2448, l_elbow: 0.9871, r_shoulder_pitch: 0.4307, r_shoulder_roll: -0.1884, r_elbow: 1.3486, l_hip_yaw: 0.1025, l_hip_roll: 0.2431,
    l_hip_pitch: 1.1328, l_knee: 0.7033, l_ankle_pitch: 0.198, l_ankle_roll: -0.2322, r_hip_yaw: -0.131, r_hip_roll: -0.0873, r_hip_pitch: 1.1265, r_knee: 0.313, r_ankle_pitch: -0.2045, r_ankle_roll: 0.1713}
- beat: 3
  pose: {head_pan: -0.054, head_tilt: 0.0098, l_shoulder_pitch: 0.5084, l_shoulder_roll: 0.242, l_elbow: 0.9807, r_shoulder_pitch: 0.4313, r_shoulder_roll: -0.1876, r_elbow: 1.3408, l_hip_yaw: 0.1056, l_hip_roll: 0.2456,
    l_hip_pitch: 1.1295, l_knee: 0.7077, l_ankle_pitch: 0.2021, l_ankle_roll: -0.233, r_hip_yaw: -0.1268, r_hip_roll: -0.0857, r_hip_pitch: 1.1215, r_knee: 0.3137, r_ankle_pitch: -0.2028, r_ankle_roll: 0.1707}
- beat: 3.125
  pose: {head_pan: -0.054, head_tilt: 0.0097, l_shoulder_pitch: 0.5053, l_shoulder_roll: 0.2387, l_elbow: 0.9743, r_shoulder_pitch: 0.4325, r_shoulder_roll: -0.1876, r_elbow: 1.331, l_hip_yaw: 0.1076, l_hip_roll: 0.2491,
    l_hip_pitch: 1.1249, l_knee: 0.7107, l_ankle_pitch: 0.2055, l_ankle_roll: -0.2339, r_hip_yaw: -0.1234, r_hip_roll: -0.0832, r_hip_pitch: 1.1158, r_knee: 0.3151, r_ankle_pitch: -0.2004, r_ankle_roll: 0.1697}
- beat: 3.25
  pose: {head_pan: -0.0539, head_tilt: 0.0095, l_shoulder_pitch: 0.5, l_shoulder_roll: 0.233, l_elbow: 0.9658, r_shoulder_pitch: 0.4359, r_shoulder_roll: -0.1886, r_elbow: 1.3113, l_hip_yaw: 0.1091, l_hip_roll: 0.2568,
    l_hip_pitch: 1.1154, l_knee: 0.7131, l_ankle_pitch: 0.2101, l_ankle_roll: -0.2362, r_hip_yaw: -0.1193, r_hip_roll: -0.0772, r_hip_pitch: 1.105, r_knee: 0.3184, r_ankle_pitch: -0.1951, r_ankle_roll: 0.1673}
- beat: 3.375
  pose: {head_pan: -0.0539, head_tilt: 0.0095, l_shoulder_pitch: 0.4924, l_shoulder_roll: 0.2276, l_elbow: 0.9689, r_shoulder_pitch: 0.4485, r_shoulder_roll: -0.1914, r_elbow: 1.2744, l_hip_yaw: 0.106,
    l_hip_roll: 0.2767, l_hip_pitch: 1.0982, l_knee: 0.7089, l_ankle_pitch: 0.212, l_ankle_roll: -0.2426, r_hip_yaw: -0.1184, r_hip_roll: -0.0602, r_hip_pitch: 1.0865, r_knee: 0.3259, r_ankle_pitch: -0.1839,
    r_ankle_roll: 0.1608}
- beat: 3.5
  pose: {head_pan: -0.0525, head_tilt: 0.0077, l_shoulder_pitch: 0.5001, l_shoulder_roll: 0.2316, l_elbow: 0.9864, r_shoulder_pitch: 0.4847, r_shoulder_roll: -0.1916, r_elbow: 1.2231, l_hip_yaw: 0.0894,
    l_hip_roll: 0.3146, l_hip_pitch: 1.0756, l_knee: 0.6849, l_ankle_pitch: 0.2009, l_ankle_roll: -0.2558, r_hip_yaw: -0.1314, r_hip_roll: -0.0252, r_hip_pitch: 1.0649, r_knee: 0.3401, r_ankle_pitch: -0.1656,
    r_ankle_roll: 0.1475}
- beat: 3.625
  pose: {head_pan: -0.045, head_tilt: 0.0055, l_shoulder_pitch: 0.5455, l_shoulder_roll: 0.2466, l_elbow: 0.9749, r_shoulder_pitch: 0.5522, r_shoulder_roll: -0.1879, r_elbow: 1.1747, l_hip_yaw: 0.0522,
    l_hip_roll: 0.3473, l_hip_pitch: 1.0493, l_knee: 0.6342, l_ankle_pitch: 0.1711, l_ankle_roll: -0.2679, r_hip_yaw: -0.1667, r_hip_roll: 0.0057, r_hip_pitch: 1.0532, r_knee: 0.3621, r_ankle_pitch: -0.144,
    r_ankle_roll: 0.1354}
- beat: 3.75
  pose: {head_pan: -0.0367, head_tilt: 0.0034, l_shoulder_pitch: 0.5851, l_shoulder_roll: 0.278, l_elbow: 0.9591, r_shoulder_pitch: 0.6282, r_shoulder_roll: -0.1819, r_elbow: 1.1736, l_hip_yaw: 0.0185,
    l_hip_roll: 0.354, l_hip_pitch: 1.0274, l_knee: 0.5894, l_ankle_pitch: 0.1442, l_ankle_roll: -0.2711, r_hip_yaw: -0.1989, r_hip_roll: 0.0115, r_hip_pitch: 1.0535, r_knee: 0.3823, r_ankle_pitch: -0.1292,
    r_ankle_roll: 0.132}
- beat: 3.875
  pose: {head_pan: -0.0322, head_tilt: -0.0005, l_shoulder_pitch: 0.6044, l_shoulder_roll: 0.3126, l_elbow: 0.9555, r_shoulder_pitch: 0.6818, r_shoulder_roll: -0.1745, r_elbow: 1.2045, l_hip_yaw: 0.0013,
    l_hip_roll: 0.3519, l_hip_pitch: 1.0142, l_knee: 0.5664, l_ankle_pitch: 0.1308, l_ankle_roll: -0.2713, r_hip_yaw: -0.2149, r_hip_roll: 0.0088, r_hip_pitch: 1.0551, r_knee: 0.3944, r_ankle_pitch: -0.1216,
    r_ankle_roll: 0.1317}
- beat: 4
  pose: {head_pan: -0.03, head_tilt: -0.0046, l_shoulder_pitch: 0.6135, l_shoulder_roll: 0.3406, l_elbow: 0.9563, r_shoulder_pitch: 0.715, r_shoulder_roll: -0.1678, r_elbow: 1.2371, l_hip_yaw: -0.0062,
    l_hip_roll: 0.3497, l_hip_pitch: 1.0066, l_knee: 0.5563, l_ankle_pitch: 0.1253, l_ankle_roll: -0.2711, r_hip_yaw: -0.2213, r_hip_roll: 0.0062, r_hip_pitch: 1.0554, r_knee: 0.4008, r_ankle_pitch: -0.1177,
    r_ankle_roll: 0.1317}
- beat: 4.125
  pose: {head_pan: -0.0278, head_tilt: -0.0091, l_shoulder_pitch: 0.6221, l_shoulder_roll: 0.3714, l_elbow: 0.9579, r_shoulder_pitch: 0.7486, r_shoulder_roll: -0.1603, r_elbow: 1.2746, l_hip_yaw: -0.0126,
    l_hip_roll: 0.3477, l_hip_pitch: 0.9994, l_knee: 0.5476, l_ankle_pitch: 0.1208, l_ankle_roll: -0.2711, r_hip_yaw: -0.2266, r_hip_roll: 0.0037, r_hip_pitch: 1.0554, r_knee: 0.4069, r_ankle_pitch: -0.114,
    r_ankle_roll: 0.1316}
- beat: 4.25
  pose: {head_pan: -0.0244, head_tilt: -0.0172, l_shoulder_pitch: 0.6355, l_shoulder_roll: 0.4301, l_elbow: 0.963, r_shoulder_pitch: 0.8063, r_shoulder_roll: -0.1473, r_elbow: 1.3482, l_hip_yaw: -0.0206,
    l_hip_roll: 0.3454, l_hip_pitch: 0.9881, l_knee: 0.5362, l_ankle_pitch: 0.1154, l_ankle_roll: -0.2716, r_hip_yaw: -0.2327, r_hip_roll: 0.0005, r_hip_pitch: 1.0545, r_knee: 0.4162, r_ankle_pitch: -0.1082,
    r_ankle_roll: 0.131}
- beat: 4.375
  pose: {head_pan: -0.0187, head_tilt: -0.0266, l_shoulder_pitch: 0.6564, l_shoulder_roll: 0.525, l_elbow: 0.9735, r_shoulder_pitch: 0.894, r_shoulder_roll: -0.1359, r_elbow: 1.4621, l_hip_yaw: -0.0303,
    l_hip_roll: 0.3437, l_hip_pitch: 0.974, l_knee: 0.5218, l_ankle_pitch: 0.1085, l_ankle_roll: -0.273, r_hip_yaw: -0.2402, r_hip_roll: -0.0024, r_hip_pitch: 1.0538, r_knee: 0.4292, r_ankle_pitch: -0.1001,
    r_ankle_roll: 0.1296}
- beat: 4.5
  pose: {head_pan: -0.0106, head_tilt: -0.0319, l_shoulder_pitch: 0.6758, l_shoulder_roll: 0.6179, l_elbow: 0.9885, r_shoulder_pitch: 0.9757, r_shoulder_roll: -0.147, r_elbow: 1.5496, l_hip_yaw: -0.0442,
    l_hip_roll: 0.3393, l_hip_pitch: 0.9596, l_knee: 0.5051, l_ankle_pitch: 0.1001, l_ankle_roll: -0.2729, r_hip_yaw: -0.2522, r_hip_roll: -0.008, r_hip_pitch: 1.0551, r_knee: 0.4452, r_ankle_pitch: -0.0903,
    r_ankle_roll: 0.1299}
- beat: 4.625
  pose: {head_pan: -0.0043, head_tilt: -0.0339, l_shoulder_pitch: 0.6803, l_shoulder_roll: 0.6622, l_elbow: 1.0097, r_shoulder_pitch: 1.0074, r_shoulder_roll: -0.1723, r_elbow: 1.5676, l_hip_yaw: -0.0595,
    l_hip_roll: 0.3328, l_hip_pitch: 0.9448, l_knee: 0.493, l_ankle_pitch: 0.0952, l_ankle_roll: -0.2706, r_hip_yaw: -0.2649, r_hip_roll: -0.0161, r_hip_pitch: 1.0538, r_knee: 0.4602, r_ankle_pitch: -0.0796,
    r_ankle_roll: 0.1324}
- beat: 4.75
  pose: {head_pan: -0.0023, head_tilt: -0.0341, l_shoulder_pitch: 0.6766, l_shoulder_roll: 0.6682, l_elbow: 1.0291, r_shoulder_pitch: 1.0098, r_shoulder_roll: -0.1919, r_elbow: 1.5556, l_hip_yaw: -0.069,
    l_hip_roll: 0.3312, l_hip_pitch: 0.9314, l_knee: 0.4902, l_ankle_pitch: 0.0964, l_ankle_roll: -0.2694, r_hip_yaw: -0.2714, r_hip_roll: -0.0197, r_hip_pitch: 1.0461, r_knee: 0.4696, r_ankle_pitch: -0.0708,
    r_ankle_roll: 0.1338}
- beat: 4.875
  pose: {head_pan: -0.0023, head_tilt: -0.0346, l_shoulder_pitch: 0.6727, l_shoulder_roll: 0.6657, l_elbow: 1.0398, r_shoulder_pitch: 1.0082, r_shoulder_roll: -0.2015, r_elbow: 1.5476, l_hip_yaw: -0.073,
    l_hip_roll: 0.3328, l_hip_pitch: 0.9217, l_knee: 0.492, l_ankle_pitch: 0.1002, l_ankle_roll: -0.2695, r_hip_yaw: -0.2727, r_hip_roll: -0.0195, r_hip_pitch: 1.0371, r_knee: 0.4741, r_ankle_pitch: -0.065,
    r_ankle_roll: 0.1338}
- beat: 5
  pose: {head_pan: -0.0028, head_tilt: -0.0354, l_shoulder_pitch: 0.6703, l_shoulder_roll: 0.6636, l_elbow: 1.0445, r_shoulder_pitch: 1.0073, r_shoulder_roll: -0.2056, r_elbow: 1.5451, l_hip_yaw: -0.0745,
    l_hip_roll: 0.3348, l_hip_pitch: 0.9154, l_knee: 0.4944, l_ankle_pitch: 0.1035, l_ankle_roll: -0.2698, r_hip_yaw: -0.2723, r_hip_roll: -0.0186, r_hip_pitch: 1.0303, r_knee: 0.4761, r_ankle_pitch: -0.0615,
    r_ankle_roll: 0.1334}
- beat: 5.125
  pose: {head_pan: -0.0034, head_tilt: -0.0365, l_shoulder_pitch: 0.668, l_shoulder_roll: 0.6614, l_elbow: 1.0483, r_shoulder_pitch: 1.0065, r_shoulder_roll: -0.2088, r_elbow: 1.5442, l_hip_yaw: -0.0755,
    l_hip_roll: 0.3372, l_hip_pitch: 0.9089, l_knee: 0.4975, l_ankle_pitch: 0.1073, l_ankle_roll: -0.2703, r_hip_yaw: -0.2713, r_hip_roll: -0.0173, r_hip_pitch: 1.0228, r_knee: 0.4778, r_ankle_pitch: -0.058,
    r_ankle_roll: 0.1329}
- beat: 5.25
  pose: {head_pan: -0.0047, head_tilt: -0.0391, l_shoulder_pitch: 0.6639, l_shoulder_roll: 0.6588, l_elbow: 1.052, r_shoulder_pitch: 1.0065, r_shoulder_roll: -0.2114, r_elbow: 1.5469, l_hip_yaw: -0.0756,
    l_hip_roll: 0.3416, l_hip_pitch: 0.898, l_knee: 0.5042, l_ankle_pitch: 0.115, l_ankle_roll: -0.2714, r_hip_yaw: -0.2679, r_hip_roll: -0.0147, r_hip_pitch: 1.0093, r_knee: 0.4796, r_ankle_pitch: -0.0528,
    r_ankle_roll: 0.1318}
- beat: 5.375
  pose: {head_pan: -0.0063, head_tilt: -0.0433, l_shoulder_pitch: 0.6543, l_shoulder_roll: 0.6559, l_elbow: 1.0551, r_shoulder_pitch: 1.0073, r_shoulder_roll: -0.2107, r_elbow: 1.551, l_hip_yaw: -0.0728,
    l_hip_roll: 0.3467, l_hip_pitch: 0.8821, l_knee: 0.5168, l_ankle_pitch: 0.1284, l_ankle_roll: -0.2724, r_hip_yaw: -0.2596, r_hip_roll: -0.012, r_hip_pitch: 0.9885, r_knee: 0.4801, r_ankle_pitch: -0.0465,
    r_ankle_roll: 0.1304}
- beat: 5.5
  pose: {head_pan: -0.0069, head_tilt: -0.0481, l_shoulder_pitch: 0.6338, l_shoulder_roll: 0.6484, l_elbow: 1.0542, r_shoulder_pitch: 1.0054, r_shoulder_roll: -0.2089, r_elbow: 1.5413, l_hip_yaw: -0.0658,
    l_hip_roll: 0.3454, l_hip_pitch: 0.8644, l_knee: 0.535, l_ankle_pitch: 0.1463, l_ankle_roll: -0.2707, r_hip_yaw: -0.246, r_hip_roll: -0.0156, r_hip_pitch: 0.9656, r_knee: 0.4777, r_ankle_pitch: -0.0423,
    r_ankle_roll: 0.1312}
- beat: 5.625
  pose: {head_pan: -0.0064, head_tilt: -0.0537, l_shoulder_pitch: 0.6108, l_shoulder_roll: 0.636, l_elbow: 1.0502, r_shoulder_pitch: 1.0046, r_shoulder_roll: -0.2148, r_elbow: 1.5267, l_hip_yaw: -0.0571,
    l_hip_roll: 0.3354, l_hip_pitch: 0.8522, l_knee: 0.5516, l_ankle_pitch: 0.1618, l_ankle_roll: -0.2659, r_hip_yaw: -0.2322, r_hip_roll: -0.0269, r_hip_pitch: 0.9506, r_knee: 0.4734, r_ankle_pitch: -0.0422,
    r_ankle_roll: 0.1351}
- beat: 5.75
  pose: {head_pan: -0.006, head_tilt: -0.0574, l_shoulder_pitch: 0.5953, l_shoulder_roll: 0.6282, l_elbow: 1.0507, r_shoulder_pitch: 1.0065, r_shoulder_roll: -0.2211, r_elbow: 1.5213, l_hip_yaw: -0.0493,
    l_hip_roll: 0.3254, l_hip_pitch: 0.8507, l_knee: 0.5614, l_ankle_pitch: 0.1694, l_ankle_roll: -0.2617, r_hip_yaw: -0.2229, r_hip_roll: -0.0367, r_hip_pitch: 0.9474, r_knee: 0.468, r_ankle_pitch: -0.0461,
    r_ankle_roll: 0.1387}
- beat: 5.875
  pose: {head_pan: -0.0061, head_tilt: -0.0588, l_shoulder_pitch: 0.5882, l_shoulder_roll: 0.6238, l_elbow: 1.0537, r_shoulder_pitch: 1.0076, r_shoulder_roll: -0.2236, r_elbow: 1.5219, l_hip_yaw: -0.0448,
    l_hip_roll: 0.3203, l_hip_pitch: 0.8543, l_knee: 0.5649, l_ankle_pitch: 0.171, l_ankle_roll: -0.2597, r_hip_yaw: -0.2189, r_hip_roll: -0.0412, r_hip_pitch: 0.9499, r_knee: 0.464, r_ankle_pitch: -0.0502,
    r_ankle_roll: 0.1404}
- beat: 6
  pose: {head_pan: -0.0062, head_tilt: -0.0592, l_shoulder_pitch: 0.585, l_shoulder_roll: 0.6211, l_elbow: 1.0561, r_shoulder_pitch: 1.0076, r_shoulder_roll: -0.2244, r_elbow: 1.5232, l_hip_yaw: -0.0427,
    l_hip_roll: 0.3181, l_hip_pitch: 0.8577, l_knee: 0.5658, l_ankle_pitch: 0.1708, l_ankle_roll: -0.2589, r_hip_yaw: -0.2175, r_hip_roll: -0.043, r_hip_pitch: 0.9526, r_knee: 0.4616, r_ankle_pitch: -0.0528,
    r_ankle_roll: 0.1412}
- beat: 6.125
  pose: {head_pan: -0.0064, head_tilt: -0.0593, l_shoulder_pitch: 0.5825, l_shoulder_roll: 0.618, l_elbow: 1.0586, r_shoulder_pitch: 1.007, r_shoulder_roll: -0.2245, r_elbow: 1.5251, l_hip_yaw: -0.0413,
    l_hip_roll: 0.3166, l_hip_pitch: 0.862, l_knee: 0.5656, l_ankle_pitch: 0.1695, l_ankle_roll: -0.2584, r_hip_yaw: -0.2173, r_hip_roll: -0.0439, r_hip_pitch: 0.9564, r_knee: 0.4596, r_ankle_pitch: -0.0554,
    r_ankle_roll: 0.1417}
- beat: 6.25
  pose: {head_pan: -0.0065, head_tilt: -0.0585, l_shoulder_pitch: 0.5797, l_shoulder_roll: 0.6131, l_elbow: 1.0625, r_shoulder_pitch: 1.0051, r_shoulder_roll: -0.2234, r_elbow: 1.5287, l_hip_yaw: -0.0403,
    l_hip_roll: 0.3157, l_hip_pitch: 0.8703, l_knee: 0.5632, l_ankle_pitch: 0.1655, l_ankle_roll: -0.2582, r_hip_yaw: -0.2187, r_hip_roll: -0.0438, r_hip_pitch: 0.964, r_knee: 0.4567, r_ankle_pitch: -0.0594,
    r_ankle_roll: 0.1419}
- beat: 6.375
  pose: {head_pan: -0.0065, head_tilt: -0.0559, l_shoulder_pitch: 0.5776, l_shoulder_roll: 0.6083, l_elbow: 1.0651, r_shoulder_pitch: 1.0027, r_shoulder_roll: -0.2198, r_elbow: 1.5335, l_hip_yaw: -0.0415,
    l_hip_roll: 0.3185, l_hip_pitch: 0.8838, l_knee: 0.5558, l_ankle_pitch: 0.1564, l_ankle_roll: -0.2598, r_hip_yaw: -0.2242, r_hip_roll: -0.0393, r_hip_pitch: 0.9769, r_knee: 0.4542, r_ankle_pitch: -0.0642,
    r_ankle_roll: 0.1406}
- beat: 6.5
  pose: {head_pan: -0.0062, head_tilt: -0.0522, l_shoulder_pitch: 0.5749, l_shoulder_roll: 0.609, l_elbow: 1.0644, r_shoulder_pitch: 1.0031, r_shoulder_roll: -0.2142, r_elbow: 1.5398, l_hip_yaw: -0.0445,
    l_hip_roll: 0.3268, l_hip_pitch: 0.8972, l_knee: 0.5454, l_ankle_pitch: 0.1454, l_ankle_roll: -0.2636, r_hip_yaw: -0.2319, r_hip_roll: -0.0294, r_hip_pitch: 0.9897, r_knee: 0.4535, r_ankle_pitch: -0.0672,
    r_ankle_roll: 0.1374}
- beat: 6.625
  pose: {head_pan: -0.0055, head_tilt: -0.048, l_shoulder_pitch: 0.5729, l_shoulder_roll: 0.6155, l_elbow: 1.0645, r_shoulder_pitch: 1.0039, r_shoulder_roll: -0.21, r_elbow: 1.5502, l_hip_yaw: -0.0485,
    l_hip_roll: 0.3381, l_hip_pitch: 0.9037, l_knee: 0.5362, l_ankle_pitch: 0.1373, l_ankle_roll: -0.2684, r_hip_yaw: -0.2387, r_hip_roll: -0.0175, r_hip_pitch: 0.9959, r_knee: 0.456, r_ankle_pitch: -0.0661,
    r_ankle_roll: 0.1332}
- beat: 6.75
  pose: {head_pan: -0.0044, head_tilt: -0.0436, l_shoulder_pitch: 0.5787, l_shoulder_roll: 0.6213, l_elbow: 1.0664, r_shoulder_pitch: 1.0034, r_shoulder_roll: -0.2106, r_elbow: 1.5595, l_hip_yaw: -0.0532,
    l_hip_roll: 0.3473, l_hip_pitch: 0.9044, l_knee: 0.5295, l_ankle_pitch: 0.1323, l_ankle_roll: -0.2721, r_hip_yaw: -0.2445, r_hip_roll: -0.0085, r_hip_pitch: 0.9971, r_knee: 0.46, r_ankle_pitch: -0.0627,
    r_ankle_roll: 0.1301}
- beat: 6.875
  pose: {head_pan: -0.003, head_tilt: -0.0399, l_shoulder_pitch: 0.588, l_shoulder_roll: 0.6246, l_elbow: 1.0686, r_shoulder_pitch: 1.0023, r_shoulder_roll: -0.2127, r_elbow: 1.5656, l_hip_yaw: -0.0563,
    l_hip_roll: 0.3527, l_hip_pitch: 0.9034, l_knee: 0.5261, l_ankle_pitch: 0.1302, l_ankle_roll: -0.2742, r_hip_yaw: -0.2478, r_hip_roll: -0.0035, r_hip_pitch: 0.9965, r_knee: 0.4629, r_ankle_pitch: -0.06,
    r_ankle_roll: 0.1283}
- beat: 7
  pose: {head_pan: -0.0019, head_tilt: -0.0375, l_shoulder_pitch: 0.595, l_shoulder_roll: 0.6265, l_elbow: 1.0703, r_shoulder_pitch: 1.0015, r_shoulder_roll: -0.2145, r_elbow: 1.5693, l_hip_yaw: -0.0579,
    l_hip_roll: 0.3556, l_hip_pitch: 0.9025, l_knee: 0.5246, l_ankle_pitch: 0.1293, l_ankle_roll: -0.2754, r_hip_yaw: -0.2494, r_hip_roll: -0.0008, r_hip_pitch: 0.9957, r_knee: 0.4645, r_ankle_pitch: -0.0585,
    r_ankle_roll: 0.1273}
- beat: 7.125
  pose: {head_pan: -0.0002, head_tilt: -0.0349, l_shoulder_pitch: 0.6036, l_shoulder_roll: 0.6282, l_elbow: 1.0726, r_shoulder_pitch: 1.0004, r_shoulder_roll: -0.2167, r_elbow: 1.5735, l_hip_yaw: -0.059,
    l_hip_roll: 0.3582, l_hip_pitch: 0.9014, l_knee: 0.5239, l_ankle_pitch: 0.129, l_ankle_roll: -0.2763, r_hip_yaw: -0.2503, r_hip_roll: 0.0015, r_hip_pitch: 0.9945, r_knee: 0.4657, r_ankle_pitch: -0.0572,
    r_ankle_roll: 0.1264}
- beat: 7.25
  pose: {head_pan: 0.0033, head_tilt: -0.0305, l_shoulder_pitch: 0.6189, l_shoulder_roll: 0.6304, l_elbow: 1.0781, r_shoulder_pitch: 0.9984, r_shoulder_roll: -0.2214, r_elbow: 1.5813, l_hip_yaw: -0.0597,
    l_hip_roll: 0.3618, l_hip_pitch: 0.8999, l_knee: 0.5241, l_ankle_pitch: 0.1294, l_ankle_roll: -0.2776, r_hip_yaw: -0.2506, r_hip_roll: 0.0047, r_hip_pitch: 0.9921, r_knee: 0.4666, r_ankle_pitch: -0.0558,
    r_ankle_roll: 0.1253}
- beat: 7.375
  pose: {head_pan: 0.0103, head_tilt: -0.0249, l_shoulder_pitch: 0.6412, l_shoulder_roll: 0.6313, l_elbow: 1.0938, r_shoulder_pitch: 0.9946, r_shoulder_roll: -0.2319, r_elbow: 1.5974, l_hip_yaw: -0.0548,
    l_hip_roll: 0.3639, l_hip_pitch: 0.9005, l_knee: 0.5308, l_ankle_pitch: 0.1337, l_ankle_roll: -0.2782, r_hip_yaw: -0.2451, r_hip_roll: 0.0065, r_hip_pitch: 0.9883, r_knee: 0.4626, r_ankle_pitch: -0.0579,
    r_ankle_roll: 0.1247}
- beat: 7.5
  pose: {head_pan: 0.017, head_tilt: -0.0229, l_shoulder_pitch: 0.6623, l_shoulder_roll: 0.6247, l_elbow: 1.1215, r_shoulder_pitch: 0.9825, r_shoulder_roll: -0.2531, r_elbow: 1.6258, l_hip_yaw: -0.0351,
    l_hip_roll: 0.3595, l_hip_pitch: 0.9106, l_knee: 0.5523, l_ankle_pitch: 0.146, l_ankle_roll: -0.2759, r_hip_yaw: -0.2254, r_hip_roll: 0.003, r_hip_pitch: 0.9858, r_knee: 0.446, r_ankle_pitch: -0.0704,
    r_ankle_roll: 0.1262}
- beat: 7.625
  pose: {head_pan: 0.0206, head_tilt: -0.0238, l_shoulder_pitch: 0.6895, l_shoulder_roll: 0.6034, l_elbow: 1.1387, r_shoulder_pitch: 0.9565, r_shoulder_roll: -0.2912, r_elbow: 1.6611, l_hip_yaw: -0.0052,
    l_hip_roll: 0.3437, l_hip_pitch: 0.9279, l_knee: 0.5871, l_ankle_pitch: 0.1654, l_ankle_roll: -0.269, r_hip_yaw: -0.1958, r_hip_roll: -0.0114, r_hip_pitch: 0.9868, r_knee: 0.4222, r_ankle_pitch: -0.0905,
    r_ankle_roll: 0.1323}
- beat: 7.75
  pose: {head_pan: 0.0219, head_tilt: -0.025, l_shoulder_pitch: 0.7332, l_shoulder_roll: 0.5732, l_elbow: 1.1382, r_shoulder_pitch: 0.9259, r_shoulder_roll: -0.333, r_elbow: 1.6959, l_hip_yaw: 0.0205, l_hip_roll: 0.3257,
    l_hip_pitch: 0.9436, l_knee: 0.6195, l_ankle_pitch: 0.1833, l_ankle_roll: -0.2614, r_hip_yaw: -0.1704, r_hip_roll: -0.0286, r_hip_pitch: 0.99, r_knee: 0.4034, r_ankle_pitch: -0.1078, r_ankle_roll: 0.1395}
- beat: 7.875
  pose: {head_pan: 0.0215, head_tilt: -0.0255, l_shoulder_pitch: 0.774, l_shoulder_roll: 0.5459, l_elbow: 1.1322, r_shoulder_pitch: 0.8986, r_shoulder_roll: -0.359, r_elbow: 1.7222, l_hip_yaw: 0.0373, l_hip_roll: 0.3166,
    l_hip_pitch: 0.9547, l_knee: 0.6412, l_ankle_pitch: 0.1951, l_ankle_roll: -0.2574, r_hip_yaw: -0.1541, r_hip_roll: -0.0374, r_hip_pitch: 0.9922, r_knee: 0.3924, r_ankle_pitch: -0.1183, r_ankle_roll: 0.1436}
- beat: 8
  pose: {head_pan: 0.0209, head_tilt: -0.0254, l_shoulder_pitch: 0.8015, l_shoulder_roll: 0.5262, l_elbow: 1.1274, r_shoulder_pitch: 0.8792, r_shoulder_roll: -0.3714, r_elbow: 1.739, l_hip_yaw: 0.0476,
    l_hip_roll: 0.3129, l_hip_pitch: 0.9619, l_knee: 0.6545, l_ankle_pitch: 0.2022, l_ankle_roll: -0.2557, r_hip_yaw: -0.1442, r_hip_roll: -0.0411, r_hip_pitch: 0.9936, r_knee: 0.3862, r_ankle_pitch: -0.1243,
    r_ankle_roll: 0.1455}
- beat: 8.125
  pose: {head_pan: 0.0202, head_tilt: -0.0251, l_shoulder_pitch: 0.8289, l_shoulder_roll: 0.5051, l_elbow: 1.1226, r_shoulder_pitch: 0.8589, r_shoulder_roll: -0.3806, r_elbow: 1.7561, l_hip_yaw: 0.0585,
    l_hip_roll: 0.31, l_hip_pitch: 0.9695, l_knee: 0.6684, l_ankle_pitch: 0.2095, l_ankle_roll: -0.2544, r_hip_yaw: -0.1339, r_hip_roll: -0.044, r_hip_pitch: 0.995, r_knee: 0.3801, r_ankle_pitch: -0.1302,
    r_ankle_roll: 0.1471}
- beat: 8.25
  pose: {head_pan: 0.0194, head_tilt: -0.0242, l_shoulder_pitch: 0.8723, l_shoulder_roll: 0.4673, l_elbow: 1.1159, r_shoulder_pitch: 0.8241, r_shoulder_roll: -0.387, r_elbow: 1.7849, l_hip_yaw: 0.0784,
    l_hip_roll: 0.3065, l_hip_pitch: 0.9834, l_knee: 0.6932, l_ankle_pitch: 0.2227, l_ankle_roll: -0.2528, r_hip_yaw: -0.1152, r_hip_roll: -0.0476, r_hip_pitch: 0.9978, r_knee: 0.37, r_ankle_pitch: -0.1403,
    r_ankle_roll: 0.1495}
- beat: 8.375
  pose: {head_pan: 0.0186, head_tilt: -0.0223, l_shoulder_pitch: 0.9254, l_shoulder_roll: 0.4097, l_elbow: 1.1123, r_shoulder_pitch: 0.7769, r_shoulder_roll: -0.3733, r_elbow: 1.8281, l_hip_yaw: 0.1149,
    l_hip_roll: 0.3013, l_hip_pitch: 1.0075, l_knee: 0.7368, l_ankle_pitch: 0.2463, l_ankle_roll: -0.2509, r_hip_yaw: -0.081, r_hip_roll: -0.0535, r_hip_pitch: 1.0036, r_knee: 0.3545, r_ankle_pitch: -0.1567,
    r_ankle_roll: 0.1531}
- beat: 8.5
  pose: {head_pan: 0.0174, head_tilt: -0.0181, l_shoulder_pitch: 0.9684, l_shoulder_roll: 0.3546, l_elbow: 1.1163, r_shoulder_pitch: 0.7421, r_shoulder_roll: -0.334, r_elbow: 1.8752, l_hip_yaw: 0.1661,
    l_hip_roll: 0.2896, l_hip_pitch: 1.0396, l_knee: 0.7957, l_ankle_pitch: 0.2788, l_ankle_roll: -0.2474, r_hip_yaw: -0.0335, r_hip_roll: -0.0669, r_hip_pitch: 1.0149, r_knee: 0.3363, r_ankle_pitch: -0.1785,
    r_ankle_roll: 0.16}
- beat: 8.625
  pose: {head_pan: 0.0145, head_tilt: -0.0118, l_shoulder_pitch: 1.0018, l_shoulder_roll: 0.3191, l_elbow: 1.1128, r_shoulder_pitch: 0.7291, r_shoulder_roll: -0.2945, r_elbow: 1.9123, l_hip_yaw: 0.2165,
    l_hip_roll: 0.2705, l_hip_pitch: 1.0688, l_knee: 0.8524, l_ankle_pitch: 0.3108, l_ankle_roll: -0.2417, r_hip_yaw: 0.0129, r_hip_roll: -0.0884, r_hip_pitch: 1.0289, r_knee: 0.3211, r_ankle_pitch: -0.1993,
    r_ankle_roll: 0.1699}
- beat: 8.75
  pose: {head_pan: 0.0089, head_tilt: -0.0061, l_shoulder_pitch: 1.0295, l_shoulder_roll: 0.2959, l_elbow: 1.0976, r_shoulder_pitch: 0.7196, r_shoulder_roll: -0.2644, r_elbow: 1.9404, l_hip_yaw: 0.2544,
    l_hip_roll: 0.2563, l_hip_pitch: 1.087, l_knee: 0.8936, l_ankle_pitch: 0.3352, l_ankle_roll: -0.2377, r_hip_yaw: 0.0481, r_hip_roll: -0.1055, r_hip_pitch: 1.0378, r_knee: 0.312, r_ankle_pitch: -0.2131,
    r_ankle_roll: 0.1779}
- beat: 8.875
  pose: {head_pan: 0.0042, head_tilt: -0.0025, l_shoulder_pitch: 1.0458, l_shoulder_roll: 0.2801, l_elbow: 1.0867, r_shoulder_pitch: 0.7098, r_shoulder_roll: -0.2431, r_elbow: 1.9583, l_hip_yaw: 0.2768,
    l_hip_roll: 0.2501, l_hip_pitch: 1.096, l_knee: 0.917, l_ankle_pitch: 0.3497, l_ankle_roll: -0.2361, r_hip_yaw: 0.0691, r_hip_roll: -0.1139, r_hip_pitch: 1.0417, r_knee: 0.3074, r_ankle_pitch: -0.2201,
    r_ankle_roll: 0.1821}
- beat: 9
  pose: {head_pan: 0.0013, head_tilt: -0.0005, l_shoulder_pitch: 1.0534, l_shoulder_roll: 0.27, l_elbow: 1.0827, r_shoulder_pitch: 0.7022, r_shoulder_roll: -0.2293, r_elbow: 1.9679, l_hip_yaw: 0.2885, l_hip_roll: 0.2475,
    l_hip_pitch: 1.1001, l_knee: 0.929, l_ankle_pitch: 0.3573, l_ankle_roll: -0.2356, r_hip_yaw: 0.0802, r_hip_roll: -0.1177, r_hip_pitch: 1.0433, r_knee: 0.3053, r_ankle_pitch: -0.2233, r_ankle_roll: 0.184}
- beat: 9.125
  pose: {head_pan: -0.0015, head_tilt: 0.0014, l_shoulder_pitch: 1.0593, l_shoulder_roll: 0.2598, l_elbow: 1.081, r_shoulder_pitch: 0.6941, r_shoulder_roll: -0.215, r_elbow: 1.9769, l_hip_yaw: 0.2992, l_hip_roll: 0.2452,
    l_hip_pitch: 1.1036, l_knee: 0.9397, l_ankle_pitch: 0.3642, l_ankle_roll: -0.2351, r_hip_yaw: 0.0902, r_hip_roll: -0.1211, r_hip_pitch: 1.0446, r_knee: 0.3035, r_ankle_pitch: -0.2262, r_ankle_roll: 0.1858}
- beat: 9.25
  pose: {head_pan: -0.0055, head_tilt: 0.0038, l_shoulder_pitch: 1.0635, l_shoulder_roll: 0.2432, l_elbow: 1.0882, r_shoulder_pitch: 0.6795, r_shoulder_roll: -0.1906, r_elbow: 1.9891, l_hip_yaw: 0.3131,
    l_hip_roll: 0.2418, l_hip_pitch: 1.1077, l_knee: 0.9533, l_ankle_pitch: 0.3734, l_ankle_roll: -0.2343, r_hip_yaw: 0.1034, r_hip_roll: -0.1261, r_hip_pitch: 1.0463, r_knee: 0.3012, r_ankle_pitch: -0.2298,
    r_ankle_roll: 0.1884}
- beat: 9.375
  pose: {head_pan: -0.0093, head_tilt: 0.0052, l_shoulder_pitch: 1.0566, l_shoulder_roll: 0.2239, l_elbow: 1.1226, r_shoulder_pitch: 0.6588, r_shoulder_roll: -0.1577, r_elbow: 1.9999, l_hip_yaw: 0.3248,
    l_hip_roll: 0.2347, l_hip_pitch: 1.1092, l_knee: 0.9645, l_ankle_pitch: 0.3818, l_ankle_roll: -0.2321, r_hip_yaw: 0.1145, r_hip_roll: -0.1345, r_hip_pitch: 1.0477, r_knee: 0.2993, r_ankle_pitch: -0.2327,
    r_ankle_roll: 0.1921}
- beat: 9.5
  pose: {head_pan: -0.0113, head_tilt: 0.0017, l_shoulder_pitch: 1.033, l_shoulder_roll: 0.2256, l_elbow: 1.1843, r_shoulder_pitch: 0.6453, r_shoulder_roll: -0.1361, r_elbow: 1.9953, l_hip_yaw: 0.3267,
    l_hip_roll: 0.2209, l_hip_pitch: 1.1016, l_knee: 0.9654, l_ankle_pitch: 0.3859, l_ankle_roll: -0.2269, r_hip_yaw: 0.1176, r_hip_roll: -0.149, r_hip_pitch: 1.0465, r_knee: 0.2997, r_ankle_pitch: -0.2324,
    r_ankle_roll: 0.1973}
- beat: 9.625
  pose: {head_pan: -0.016, head_tilt: -0.0051, l_shoulder_pitch: 1.0178, l_shoulder_roll: 0.2519, l_elbow: 1.2303, r_shoulder_pitch: 0.652, r_shoulder_roll: -0.1294, r_elbow: 1.9885, l_hip_yaw: 0.3304,
    l_hip_roll: 0.2088, l_hip_pitch: 1.0983, l_knee: 0.9684, l_ankle_pitch: 0.3896, l_ankle_roll: -0.2229, r_hip_yaw: 0.1216, r_hip_roll: -0.1617, r_hip_pitch: 1.0478, r_knee: 0.2993, r_ankle_pitch: -0.2338,
    r_ankle_roll: 0.2018}
- beat: 9.75
  pose: {head_pan: -0.0214, head_tilt: -0.0104, l_shoulder_pitch: 1.0143, l_shoulder_roll: 0.2699, l_elbow: 1.2431, r_shoulder_pitch: 0.6667, r_shoulder_roll: -0.1307, r_elbow: 1.9877, l_hip_yaw: 0.3347,
    l_hip_roll: 0.2046, l_hip_pitch: 1.1041, l_knee: 0.9734, l_ankle_pitch: 0.3914, l_ankle_roll: -0.2219, r_hip_yaw: 0.1245, r_hip_roll: -0.166, r_hip_pitch: 1.0525, r_knee: 0.2974, r_ankle_pitch: -0.2372,
    r_ankle_roll: 0.2036}
- beat: 9.875
  pose: {head_pan: -0.0246, head_tilt: -0.0134, l_shoulder_pitch: 1.0137, l_shoulder_roll: 0.2774, l_elbow: 1.2424, r_shoulder_pitch: 0.678, r_shoulder_roll: -0.1343, r_elbow: 1.9865, l_hip_yaw: 0.336,
    l_hip_roll: 0.2026, l_hip_pitch: 1.1099, l_knee: 0.9761, l_ankle_pitch: 0.3911, l_ankle_roll: -0.2214, r_hip_yaw: 0.1244, r_hip_roll: -0.1677, r_hip_pitch: 1.0567, r_knee: 0.2958, r_ankle_pitch: -0.2397,
    r_ankle_roll: 0.2044}
- beat: 10
  pose: {head_pan: -0.0263, head_tilt: -0.0151, l_shoulder_pitch: 1.0135, l_shoulder_roll: 0.2814, l_elbow: 1.2403, r_shoulder_pitch: 0.6851, r_shoulder_roll: -0.137, r_elbow: 1.9845, l_hip_yaw: 0.3362,
    l_hip_roll: 0.2013, l_hip_pitch: 1.1139, l_knee: 0.9775, l_ankle_pitch: 0.3906, l_ankle_roll: -0.2211, r_hip_yaw: 0.1238, r_hip_roll: -0.1687, r_hip_pitch: 1.0597, r_knee: 0.2948, r_ankle_pitch: -0.2414,
    r_ankle_roll: 0.2048}
- beat: 10.125
  pose: {head_pan: -0.0281, head_tilt: -0.0166, l_shoulder_pitch: 1.0133, l_shoulder_roll: 0.2853, l_elbow: 1.2376, r_shoulder_pitch: 0.6923, r_shoulder_roll: -0.1398, r_elbow: 1.9815, l_hip_yaw: 0.3362,
    l_hip_roll: 0.2, l_hip_pitch: 1.1181, l_knee: 0.9786, l_ankle_pitch: 0.3898, l_ankle_roll: -0.2208, r_hip_yaw: 0.1228, r_hip_roll: -0.1696, r_hip_pitch: 1.0628, r_knee: 0.2937, r_ankle_pitch: -0.2431,
    r_ankle_roll: 0.2053}
- beat: 10.25
  pose: {head_pan: -0.0311, head_tilt: -0.0189, l_shoulder_pitch: 1.0126, l_shoulder_roll: 0.2931, l_elbow: 1.2332, r_shoulder_pitch: 0.7037, r_shoulder_roll: -0.1439, r_elbow: 1.9735, l_hip_yaw: 0.3355,
    l_hip_roll: 0.1983, l_hip_pitch: 1.1258, l_knee: 0.9801, l_ankle_pitch: 0.3879, l_ankle_roll: -0.2205, r_hip_yaw: 0.1204, r_hip_roll: -0.1705, r_hip_pitch: 1.0685, r_knee: 0.2918, r_ankle_pitch: -0.246,
    r_ankle_roll: 0.2058}
- beat: 10.375
  pose: {head_pan: -0.0361, head_tilt: -0.0222, l_shoulder_pitch: 1.0111, l_shoulder_roll: 0.3087, l_elbow: 1.2298, r_shoulder_pitch: 0.7189, r_shoulder_roll: -0.1478, r_elbow: 1.9588, l_hip_yaw: 0.3337,
    l_hip_roll: 0.1974, l_hip_pitch: 1.1391, l_knee: 0.9813, l_ankle_pitch: 0.3838, l_ankle_roll: -0.2208, r_hip_yaw: 0.1157, r_hip_roll: -0.1697, r_hip_pitch: 1.0779, r_knee: 0.2888, r_ankle_pitch: -0.2506,
    r_ankle_roll: 0.2056}
- beat: 10.5
  pose: {head_pan: -0.0417, head_tilt: -0.0249, l_shoulder_pitch: 1.0127, l_shoulder_roll: 0.3333, l_elbow: 1.2347, r_shoulder_pitch: 0.7352, r_shoulder_roll: -0.1511, r_elbow: 1.9437, l_hip_yaw: 0.3307,
    l_hip_roll: 0.1998, l_hip_pitch: 1.1587, l_knee: 0.9817, l_ankle_pitch: 0.3767, l_ankle_roll: -0.2227, r_hip_yaw: 0.1084, r_hip_roll: -0.1649, r_hip_pitch: 1.0911, r_knee: 0.2847, r_ankle_pitch: -0.2567,
    r_ankle_roll: 0.2038}
- beat: 10.625
  pose: {head_pan: -0.0452, head_tilt: -0.0256, l_shoulder_pitch: 1.0186, l_shoulder_roll: 0.3604, l_elbow: 1.2465, r_shoulder_pitch: 0.7489, r_shoulder_roll: -0.1578, r_elbow: 1.9311, l_hip_yaw: 0.325,
    l_hip_roll: 0.2042, l_hip_pitch: 1.1769, l_knee: 0.9785, l_ankle_pitch: 0.3675, l_ankle_roll: -0.2252, r_hip_yaw: 0.0987, r_hip_roll: -0.1576, r_hip_pitch: 1.1034, r_knee: 0.2811, r_ankle_pitch: -0.2617,
    r_ankle_roll: 0.2009}
- beat: 10.75
  pose: {head_pan: -0.0466, head_tilt: -0.0255, l_shoulder_pitch: 1.0232, l_shoulder_roll: 0.3846, l_elbow: 1.2566, r_shoulder_pitch: 0.7574, r_shoulder_roll: -0.1638, r_elbow: 1.9184, l_hip_yaw: 0.3179,
    l_hip_roll: 0.2062, l_hip_pitch: 1.1856, l_knee: 0.9723, l_ankle_pitch: 0.3596, l_ankle_roll: -0.2264, r_hip_yaw: 0.0895, r_hip_roll: -0.1535, r_hip_pitch: 1.1102, r_knee: 0.2796, r_ankle_pitch: -0.2638,
    r_ankle_roll: 0.1989}
- beat: 10.875
  pose: {head_pan: -0.0463, head_tilt: -0.0255, l_shoulder_pitch: 1.0238, l_shoulder_roll: 0.4024, l_elbow: 1.2596, r_shoulder_pitch: 0.7625, r_shoulder_roll: -0.1664, r_elbow: 1.9046, l_hip_yaw: 0.3122,
    l_hip_roll: 0.2046, l_hip_pitch: 1.186, l_knee: 0.9666, l_ankle_pitch: 0.3552, l_ankle_roll: -0.2259, r_hip_yaw: 0.0836, r_hip_roll: -0.1541, r_hip_pitch: 1.1121, r_knee: 0.2796, r_ankle_pitch: -0.2638,
    r_ankle_roll: 0.1987}
- beat: 11
  pose: {head_pan: -0.0457, head_tilt: -0.0257, l_shoulder_pitch: 1.0227, l_shoulder_roll: 0.4138, l_elbow: 1.2597, r_shoulder_pitch: 0.7655, r_shoulder_roll: -0.1675, r_elbow: 1.8938, l_hip_yaw: 0.3085,
    l_hip_roll: 0.2025, l_hip_pitch: 1.1841, l_knee: 0.9628, l_ankle_pitch: 0.353, l_ankle_roll: -0.2251, r_hip_yaw: 0.0802, r_hip_roll: -0.1558, r_hip_pitch: 1.1122, r_knee: 0.28, r_ankle_pitch: -0.2633,
    r_ankle_roll: 0.199}
- beat: 11.125
  pose: {head_pan: -0.0446, head_tilt: -0.0262, l_shoulder_pitch: 1.0196, l_shoulder_roll: 0.4262, l_elbow: 1.2577, r_shoulder_pitch: 0.7688, r_shoulder_roll: -0.168, r_elbow: 1.8796, l_hip_yaw: 0.3047,
    l_hip_roll: 0.199, l_hip_pitch: 1.1797, l_knee: 0.9587, l_ankle_pitch: 0.3515, l_ankle_roll: -0.2237, r_hip_yaw: 0.0772, r_hip_roll: -0.1591, r_hip_pitch: 1.111, r_knee: 0.2809, r_ankle_pitch: -0.2622,
    r_ankle_roll: 0.1999}
- beat: 11.25
  pose: {head_pan: -0.0428, head_tilt: -0.0275, l_shoulder_pitch: 1.012, l_shoulder_roll: 0.4484, l_elbow: 1.2525, r_shoulder_pitch: 0.7745, r_shoulder_roll: -0.1685, r_elbow: 1.8535, l_hip_yaw: 0.2989,
    l_hip_roll: 0.1919, l_hip_pitch: 1.1698, l_knee: 0.9518, l_ankle_pitch: 0.3499, l_ankle_roll: -0.2208, r_hip_yaw: 0.0732, r_hip_roll: -0.1663, r_hip_pitch: 1.1076, r_knee: 0.2828, r_ankle_pitch: -0.2597,
    r_ankle_roll: 0.2019}
- beat: 11.375
  pose: {head_pan: -0.0414, head_tilt: -0.0312, l_shoulder_pitch: 0.995, l_shoulder_roll: 0.485, l_elbow: 1.2435, r_shoulder_pitch: 0.7831, r_shoulder_roll: -0.1694, r_elbow: 1.8152, l_hip_yaw: 0.2925,
    l_hip_roll: 0.1798, l_hip_pitch: 1.1511, l_knee: 0.9429, l_ankle_pitch: 0.3502, l_ankle_roll: -0.2159, r_hip_yaw: 0.0704, r_hip_roll: -0.1792, r_hip_pitch: 1.1, r_knee: 0.2866, r_ankle_pitch: -0.255,
    r_ankle_roll: 0.2057}
- beat: 11.5
  pose: {head_pan: -0.0412, head_tilt: -0.0389, l_shoulder_pitch: 0.9665, l_shoulder_roll: 0.5257, l_elbow: 1.2349, r_shoulder_pitch: 0.7896, r_shoulder_roll: -0.1728, r_elbow: 1.7773, l_hip_yaw: 0.2909,
    l_hip_roll: 0.1667, l_hip_pitch: 1.1266, l_knee: 0.937, l_ankle_pitch: 0.355, l_ankle_roll: -0.2106, r_hip_yaw: 0.0734, r_hip_roll: -0.1944, r_hip_pitch: 1.088, r_knee: 0.2915, r_ankle_pitch: -0.2488,
    r_ankle_roll: 0.2103}
- beat: 11.625
  pose: {head_pan: -0.0414, head_tilt: -0.0467, l_shoulder_pitch: 0.935, l_shoulder_roll: 0.5548, l_elbow: 1.2259, r_shoulder_pitch: 0.7916, r_shoulder_roll: -0.1829, r_elbow: 1.7503, l_hip_yaw: 0.2942,
    l_hip_roll: 0.1556, l_hip_pitch: 1.1035, l_knee: 0.9354, l_ankle_pitch: 0.3628, l_ankle_roll: -0.2061, r_hip_yaw: 0.0812, r_hip_roll: -0.2081, r_hip_pitch: 1.0753, r_knee: 0.296, r_ankle_pitch: -0.2428,
    r_ankle_roll: 0.2148}
- beat: 11.75
  pose: {head_pan: -0.0409, head_tilt: -0.0492, l_shoulder_pitch: 0.9186, l_shoulder_roll: 0.5734, l_elbow: 1.2199, r_shoulder_pitch: 0.7934, r_shoulder_roll: -0.1932, r_elbow: 1.7397, l_hip_yaw: 0.2971,
    l_hip_roll: 0.1457, l_hip_pitch: 1.0934, l_knee: 0.9366, l_ankle_pitch: 0.3677, l_ankle_roll: -0.2023, r_hip_yaw: 0.0857, r_hip_roll: -0.2194, r_hip_pitch: 1.0712, r_knee: 0.2974, r_ankle_pitch: -0.2412,
    r_ankle_roll: 0.2189}
- beat: 11.875
  pose: {head_pan: -0.0401, head_tilt: -0.049, l_shoulder_pitch: 0.9143, l_shoulder_roll: 0.5829, l_elbow: 1.218, r_shoulder_pitch: 0.795, r_shoulder_roll: -0.1981, r_elbow: 1.7375, l_hip_yaw: 0.2981, l_hip_roll: 0.138,
    l_hip_pitch: 1.0926, l_knee: 0.9382, l_ankle_pitch: 0.3694, l_ankle_roll: -0.1995, r_hip_yaw: 0.0865, r_hip_roll: -0.2273, r_hip_pitch: 1.0726, r_knee: 0.2969, r_ankle_pitch: -0.2422, r_ankle_roll: 0.2219}
- beat: 12
  pose: {head_pan: -0.0396, head_tilt: -0.0485, l_shoulder_pitch: 0.9132, l_shoulder_roll: 0.5877, l_elbow: 1.2177, r_shoulder_pitch: 0.7959, r_shoulder_roll: -0.2001, r_elbow: 1.7366, l_hip_yaw: 0.2986,
    l_hip_roll: 0.133, l_hip_pitch: 1.0935, l_knee: 0.9394, l_ankle_pitch: 0.3702, l_ankle_roll: -0.1978, r_hip_yaw: 0.0865, r_hip_roll: -0.2322, r_hip_pitch: 1.0746, r_knee: 0.2962, r_ankle_pitch: -0.2434,
    r_ankle_roll: 0.2239}
- beat: 12.125
  pose: {head_pan: -0.0393, head_tilt: -0.0479, l_shoulder_pitch: 0.913, l_shoulder_roll: 0.5915, l_elbow: 1.218, r_shoulder_pitch: 0.7966, r_shoulder_roll: -0.2014, r_elbow: 1.7356, l_hip_yaw: 0.2992,
    l_hip_roll: 0.1279, l_hip_pitch: 1.0954, l_knee: 0.941, l_ankle_pitch: 0.3708, l_ankle_roll: -0.196, r_hip_yaw: 0.0863, r_hip_roll: -0.2373, r_hip_pitch: 1.0773, r_knee: 0.2952, r_ankle_pitch: -0.245,
    r_ankle_roll: 0.226}
- beat: 12.25
  pose: {head_pan: -0.0391, head_tilt: -0.047, l_shoulder_pitch: 0.9142, l_shoulder_roll: 0.5965, l_elbow: 1.219, r_shoulder_pitch: 0.7975, r_shoulder_roll: -0.2028, r_elbow: 1.7337, l_hip_yaw: 0.3005,
    l_hip_roll: 0.1191, l_hip_pitch: 1.0997, l_knee: 0.9445, l_ankle_pitch: 0.372, l_ankle_roll: -0.1929, r_hip_yaw: 0.0861, r_hip_roll: -0.246, r_hip_pitch: 1.0825, r_knee: 0.2933, r_ankle_pitch: -0.2481,
    r_ankle_roll: 0.2296}
- beat: 12.375
  pose: {head_pan: -0.0394, head_tilt: -0.0458, l_shoulder_pitch: 0.9202, l_shoulder_roll: 0.6003, l_elbow: 1.2214, r_shoulder_pitch: 0.7989, r_shoulder_roll: -0.2049, r_elbow: 1.7309, l_hip_yaw: 0.3034,
    l_hip_roll: 0.1057, l_hip_pitch: 1.108, l_knee: 0.9515, l_ankle_pitch: 0.3745, l_ankle_roll: -0.1883, r_hip_yaw: 0.0864, r_hip_roll: -0.2592, r_hip_pitch: 1.0912, r_knee: 0.2898, r_ankle_pitch: -0.2534,
    r_ankle_roll: 0.2353}
- beat: 12.5
  pose: {head_pan: -0.04, head_tilt: -0.0452, l_shoulder_pitch: 0.932, l_shoulder_roll: 0.5979, l_elbow: 1.2268, r_shoulder_pitch: 0.8024, r_shoulder_roll: -0.2099, r_elbow: 1.7302, l_hip_yaw: 0.3083, l_hip_roll: 0.0909,
    l_hip_pitch: 1.1169, l_knee: 0.9613, l_ankle_pitch: 0.3788, l_ankle_roll: -0.1831, r_hip_yaw: 0.0884, r_hip_roll: -0.2741, r_hip_pitch: 1.1003, r_knee: 0.2858, r_ankle_pitch: -0.2595, r_ankle_roll: 0.242}
- beat: 12.625
  pose: {head_pan: -0.0404, head_tilt: -0.0454, l_shoulder_pitch: 0.9408, l_shoulder_roll: 0.5884, l_elbow: 1.2354, r_shoulder_pitch: 0.8065, r_shoulder_roll: -0.2163, r_elbow: 1.7315, l_hip_yaw: 0.3144,
    l_hip_roll: 0.0803, l_hip_pitch: 1.1199, l_knee: 0.9703, l_ankle_pitch: 0.3845, l_ankle_roll: -0.1791, r_hip_yaw: 0.0931, r_hip_roll: -0.2858, r_hip_pitch: 1.1039, r_knee: 0.2836, r_ankle_pitch: -0.2628,
    r_ankle_roll: 0.2474}
- beat: 12.75
  pose: {head_pan: -0.0407, head_tilt: -0.0461, l_shoulder_pitch: 0.9424, l_shoulder_roll: 0.5794, l_elbow: 1.2385, r_shoulder_pitch: 0.8087, r_shoulder_roll: -0.2212, r_elbow: 1.7309, l_hip_yaw: 0.3198,
    l_hip_roll: 0.0753, l_hip_pitch: 1.1148, l_knee: 0.9749, l_ankle_pitch: 0.39, l_ankle_roll: -0.177, r_hip_yaw: 0.0993, r_hip_roll: -0.2922, r_hip_pitch: 1.1007, r_knee: 0.284, r_ankle_pitch: -0.2624,
    r_ankle_roll: 0.2503}
- beat: 12.875
  pose: {head_pan: -0.0409, head_tilt: -0.0465, l_shoulder_pitch: 0.9409, l_shoulder_roll: 0.5749, l_elbow: 1.2383, r_shoulder_pitch: 0.8101, r_shoulder_roll: -0.2245, r_elbow: 1.7297, l_hip_yaw: 0.3229,
    l_hip_roll: 0.073, l_hip_pitch: 1.1087, l_knee: 0.9765, l_ankle_pitch: 0.3935, l_ankle_roll: -0.1759, r_hip_yaw: 0.1036, r_hip_roll: -0.2957, r_hip_pitch: 1.0966, r_knee: 0.285, r_ankle_pitch: -0.261,
    r_ankle_roll: 0.2517}
- beat: 13
  pose: {head_pan: -0.041, head_tilt: -0.0468, l_shoulder_pitch: 0.9389, l_shoulder_roll: 0.5731, l_elbow: 1.2378, r_shoulder_pitch: 0.811, r_shoulder_roll: -0.2266, r_elbow: 1.7289, l_hip_yaw: 0.3245,
    l_hip_roll: 0.0718, l_hip_pitch: 1.1045, l_knee: 0.9768, l_ankle_pitch: 0.3954, l_ankle_roll: -0.1753, r_hip_yaw: 0.106, r_hip_roll: -0.2975, r_hip_pitch: 1.0938, r_knee: 0.2858, r_ankle_pitch: -0.2599,
    r_ankle_roll: 0.2524}
- beat: 13.125
  pose: {head_pan: -0.0412, head_tilt: -0.0471, l_shoulder_pitch: 0.9366, l_shoulder_roll: 0.5719, l_elbow: 1.2376, r_shoulder_pitch: 0.812, r_shoulder_roll: -0.2287, r_elbow: 1.7279, l_hip_yaw: 0.3257,
    l_hip_roll: 0.0708, l_hip_pitch: 1.1003, l_knee: 0.9768, l_ankle_pitch: 0.397, l_ankle_roll: -0.1748, r_hip_yaw: 0.1081, r_hip_roll: -0.2991, r_hip_pitch: 1.0911, r_knee: 0.2866, r_ankle_pitch: -0.2587,
    r_ankle_roll: 0.253}
- beat: 13.25
  pose: {head_pan: -0.0415, head_tilt: -0.0479, l_shoulder_pitch: 0.9318, l_shoulder_roll: 0.5711, l_elbow: 1.2389, r_shoulder_pitch: 0.8141, r_shoulder_roll: -0.2325, r_elbow: 1.7261, l_hip_yaw: 0.3268,
    l_hip_roll: 0.07, l_hip_pitch: 1.0944, l_knee: 0.9761, l_ankle_pitch: 0.3988, l_ankle_roll: -0.1743, r_hip_yaw: 0.1104, r_hip_roll: -0.3007, r_hip_pitch: 1.0871, r_knee: 0.2879, r_ankle_pitch: -0.2568,
    r_ankle_roll: 0.2535}
- beat: 13.375
  pose: {head_pan: -0.0422, head_tilt: -0.0498, l_shoulder_pitch: 0.9223, l_shoulder_roll: 0.5717, l_elbow: 1.2469, r_shoulder_pitch: 0.8169, r_shoulder_roll: -0.2383, r_elbow: 1.7207, l_hip_yaw: 0.3245,
    l_hip_roll: 0.074, l_hip_pitch: 1.09, l_knee: 0.9722, l_ankle_pitch: 0.3974, l_ankle_roll: -0.1755, r_hip_yaw: 0.1093, r_hip_roll: -0.2967, r_hip_pitch: 1.0834, r_knee: 0.2895, r_ankle_pitch: -0.2543,
    r_ankle_roll: 0.2517}
- beat: 13.5
  pose: {head_pan: -0.0431, head_tilt: -0.053, l_shoulder_pitch: 0.9101, l_shoulder_roll: 0.5728, l_elbow: 1.2614, r_shoulder_pitch: 0.8178, r_shoulder_roll: -0.2432, r_elbow: 1.7057, l_hip_yaw: 0.3102,
    l_hip_roll: 0.0969, l_hip_pitch: 1.0947, l_knee: 0.9577, l_ankle_pitch: 0.3841, l_ankle_roll: -0.1836, r_hip_yaw: 0.0956, r_hip_roll: -0.2707, r_hip_pitch: 1.0823, r_knee: 0.2915, r_ankle_pitch: -0.2507,
    r_ankle_roll: 0.241}
- beat: 13.625
  pose: {head_pan: -0.0416, head_tilt: -0.0561, l_shoulder_pitch: 0.9, l_shoulder_roll: 0.5714, l_elbow: 1.2607, r_shoulder_pitch: 0.8221, r_shoulder_roll: -0.2435, r_elbow: 1.6791, l_hip_yaw: 0.28, l_hip_roll: 0.1384,
    l_hip_pitch: 1.1029, l_knee: 0.926, l_ankle_pitch: 0.3562, l_ankle_roll: -0.1985, r_hip_yaw: 0.0658, r_hip_roll: -0.2237, r_hip_pitch: 1.0814, r_knee: 0.2954, r_ankle_pitch: -0.2435, r_ankle_roll: 0.2214}
- beat: 13.75
  pose: {head_pan: -0.0386, head_tilt: -0.0577, l_shoulder_pitch: 0.8863, l_shoulder_roll: 0.571, l_elbow: 1.2492, r_shoulder_pitch: 0.8305, r_shoulder_roll: -0.2436, r_elbow: 1.6545, l_hip_yaw: 0.2459,
    l_hip_roll: 0.1782, l_hip_pitch: 1.104, l_knee: 0.8868, l_ankle_pitch: 0.3259, l_ankle_roll: -0.2128, r_hip_yaw: 0.0322, r_hip_roll: -0.1788, r_hip_pitch: 1.0781, r_knee: 0.3014, r_ankle_pitch: -0.2335,
    r_ankle_roll: 0.2026}
- beat: 13.875
  pose: {head_pan: -0.0367, head_tilt: -0.0578, l_shoulder_pitch: 0.8738, l_shoulder_roll: 0.574, l_elbow: 1.2402, r_shoulder_pitch: 0.8365, r_shoulder_roll: -0.245, r_elbow: 1.6413, l_hip_yaw: 0.2219,
    l_hip_roll: 0.2048, l_hip_pitch: 1.1013, l_knee: 0.8573, l_ankle_pitch: 0.3048, l_ankle_roll: -0.2223, r_hip_yaw: 0.0085, r_hip_roll: -0.1492, r_hip_pitch: 1.0746, r_knee: 0.3066, r_ankle_pitch: -0.2251,
    r_ankle_roll: 0.1903}
- beat: 14
  pose: {head_pan: -0.0357, head_tilt: -0.0576, l_shoulder_pitch: 0.865, l_shoulder_roll: 0.5773, l_elbow: 1.2348, r_shoulder_pitch: 0.8398, r_shoulder_roll: -0.2465, r_elbow: 1.635, l_hip_yaw: 0.2074,
    l_hip_roll: 0.2206, l_hip_pitch: 1.0983, l_knee: 0.8387, l_ankle_pitch: 0.2922, l_ankle_roll: -0.228, r_hip_yaw: -0.0058, r_hip_roll: -0.1319, r_hip_pitch: 1.072, r_knee: 0.3102, r_ankle_pitch: -0.2195,
    r_ankle_roll: 0.1831}
- beat: 14.125
  pose: {head_pan: -0.0348, head_tilt: -0.0572, l_shoulder_pitch: 0.8556, l_shoulder_roll: 0.5814, l_elbow: 1.2293, r_shoulder_pitch: 0.8429, r_shoulder_roll: -0.2482, r_elbow: 1.6297, l_hip_yaw: 0.1929,
    l_hip_roll: 0.2362, l_hip_pitch: 1.0946, l_knee: 0.8198, l_ankle_pitch: 0.2797, l_ankle_roll: -0.2337, r_hip_yaw: -0.02, r_hip_roll: -0.1149, r_hip_pitch: 1.0691, r_knee: 0.3141, r_ankle_pitch: -0.2136,
    r_ankle_roll: 0.1761}
- beat: 14.25
  pose: {head_pan: -0.0339, head_tilt: -0.0562, l_shoulder_pitch: 0.8385, l_shoulder_roll: 0.59, l_elbow: 1.2204, r_shoulder_pitch: 0.8466, r_shoulder_roll: -0.2515, r_elbow: 1.6245, l_hip_yaw: 0.1694,
    l_hip_roll: 0.2613, l_hip_pitch: 1.0865, l_knee: 0.788, l_ankle_pitch: 0.2595, l_ankle_roll: -0.2428, r_hip_yaw: -0.0432, r_hip_roll: -0.088, r_hip_pitch: 1.0636, r_knee: 0.3214, r_ankle_pitch: -0.2029,
    r_ankle_roll: 0.165}
- beat: 14.375
  pose: {head_pan: -0.0336, head_tilt: -0.0543, l_shoulder_pitch: 0.8123, l_shoulder_roll: 0.6047, l_elbow: 1.2082, r_shoulder_pitch: 0.8506, r_shoulder_roll: -0.2555, r_elbow: 1.6251, l_hip_yaw: 0.136,
    l_hip_roll: 0.297, l_hip_pitch: 1.0722, l_knee: 0.741, l_ankle_pitch: 0.231, l_ankle_roll: -0.2559, r_hip_yaw: -0.0763, r_hip_roll: -0.0504, r_hip_pitch: 1.0551, r_knee: 0.3333, r_ankle_pitch: -0.1862,
    r_ankle_roll: 0.1498}
- beat: 14.5
  pose: {head_pan: -0.0341, head_tilt: -0.0516, l_shoulder_pitch: 0.7893, l_shoulder_roll: 0.6201, l_elbow: 1.1994, r_shoulder_pitch: 0.8583, r_shoulder_roll: -0.2565, r_elbow: 1.6387, l_hip_yaw: 0.1036,
    l_hip_roll: 0.3326, l_hip_pitch: 1.0574, l_knee: 0.6929, l_ankle_pitch: 0.2022, l_ankle_roll: -0.2692, r_hip_yaw: -0.1093, r_hip_roll: -0.0136, r_hip_pitch: 1.0479, r_knee: 0.3469, r_ankle_pitch: -0.1687,
    r_ankle_roll: 0.1352}
- beat: 14.625
  pose: {head_pan: -0.0348, head_tilt: -0.048, l_shoulder_pitch: 0.7805, l_shoulder_roll: 0.6287, l_elbow: 1.1987, r_shoulder_pitch: 0.8711, r_shoulder_roll: -0.2533, r_elbow: 1.6548, l_hip_yaw: 0.0818,
    l_hip_roll: 0.3571, l_hip_pitch: 1.0493, l_knee: 0.6586, l_ankle_pitch: 0.1811, l_ankle_roll: -0.2786, r_hip_yaw: -0.1327, r_hip_roll: 0.0116, r_hip_pitch: 1.0456, r_knee: 0.3568, r_ankle_pitch: -0.1571,
    r_ankle_roll: 0.1255}
- beat: 14.75
  pose: {head_pan: -0.0355, head_tilt: -0.0444, l_shoulder_pitch: 0.7808, l_shoulder_roll: 0.6312, l_elbow: 1.2027, r_shoulder_pitch: 0.8804, r_shoulder_roll: -0.2492, r_elbow: 1.6673, l_hip_yaw: 0.0721,
    l_hip_roll: 0.3682, l_hip_pitch: 1.0484, l_knee: 0.642, l_ankle_pitch: 0.17, l_ankle_roll: -0.283, r_hip_yaw: -0.1439, r_hip_roll: 0.0233, r_hip_pitch: 1.0473, r_knee: 0.3608, r_ankle_pitch: -0.1529,
    r_ankle_roll: 0.1211}
- beat: 14.875
  pose: {head_pan: -0.0362, head_tilt: -0.0422, l_shoulder_pitch: 0.7831, l_shoulder_roll: 0.6323, l_elbow: 1.2062, r_shoulder_pitch: 0.8842, r_shoulder_roll: -0.2469, r_elbow: 1.6753, l_hip_yaw: 0.0698,
    l_hip_roll: 0.3722, l_hip_pitch: 1.0505, l_knee: 0.6364, l_ankle_pitch: 0.1656, l_ankle_roll: -0.2848, r_hip_yaw: -0.1475, r_hip_roll: 0.0279, r_hip_pitch: 1.0496, r_knee: 0.3613, r_ankle_pitch: -0.1526,
    r_ankle_roll: 0.1195}
- beat: 15
  pose: {head_pan: -0.0367, head_tilt: -0.041, l_shoulder_pitch: 0.7851, l_shoulder_roll: 0.633, l_elbow: 1.2085, r_shoulder_pitch: 0.8858, r_shoulder_roll: -0.2458, r_elbow: 1.68, l_hip_yaw: 0.0695, l_hip_roll: 0.3741,
    l_hip_pitch: 1.0526, l_knee: 0.6346, l_ankle_pitch: 0.1638, l_ankle_roll: -0.2856, r_hip_yaw: -0.1485, r_hip_roll: 0.03, r_hip_pitch: 1.0512, r_knee: 0.3609, r_ankle_pitch: -0.153, r_ankle_roll: 0.1187}
- beat: 15.125
  pose: {head_pan: -0.0373, head_tilt: -0.0399, l_shoulder_pitch: 0.7878, l_shoulder_roll: 0.634, l_elbow: 1.2109, r_shoulder_pitch: 0.8868, r_shoulder_roll: -0.2452, r_elbow: 1.6846, l_hip_yaw: 0.0702,
    l_hip_roll: 0.3755, l_hip_pitch: 1.0556, l_knee: 0.634, l_ankle_pitch: 0.1625, l_ankle_roll: -0.2863, r_hip_yaw: -0.1487, r_hip_roll: 0.0318, r_hip_pitch: 1.0531, r_knee: 0.36, r_ankle_pitch: -0.1541,
    r_ankle_roll: 0.1181}
- beat: 15.25
  pose: {head_pan: -0.0381, head_tilt: -0.0383, l_shoulder_pitch: 0.7936, l_shoulder_roll: 0.6359, l_elbow: 1.215, r_shoulder_pitch: 0.8879, r_shoulder_roll: -0.2448, r_elbow: 1.6918, l_hip_yaw: 0.0726,
    l_hip_roll: 0.3773, l_hip_pitch: 1.0618, l_knee: 0.6346, l_ankle_pitch: 0.1612, l_ankle_roll: -0.2874, r_hip_yaw: -0.1478, r_hip_roll: 0.0343, r_hip_pitch: 1.0569, r_knee: 0.3578, r_ankle_pitch: -0.1566,
    r_ankle_roll: 0.1173}
- beat: 15.375
  pose: {head_pan: -0.0379, head_tilt: -0.0371, l_shoulder_pitch: 0.8004, l_shoulder_roll: 0.6376, l_elbow: 1.2218, r_shoulder_pitch: 0.8877, r_shoulder_roll: -0.2437, r_elbow: 1.6972, l_hip_yaw: 0.0784,
    l_hip_roll: 0.3764, l_hip_pitch: 1.0735, l_knee: 0.639, l_ankle_pitch: 0.1608, l_ankle_roll: -0.2876, r_hip_yaw: -0.1445, r_hip_roll: 0.0345, r_hip_pitch: 1.0643, r_knee: 0.3527, r_ankle_pitch: -0.1625,
    r_ankle_roll: 0.1174}
- beat: 15.5
  pose: {head_pan: -0.0366, head_tilt: -0.0369, l_shoulder_pitch: 0.7991, l_shoulder_roll: 0.6356, l_elbow: 1.2311, r_shoulder_pitch: 0.885, r_shoulder_roll: -0.2403, r_elbow: 1.6961, l_hip_yaw: 0.0876,
    l_hip_roll: 0.368, l_hip_pitch: 1.0886, l_knee: 0.6498, l_ankle_pitch: 0.1638, l_ankle_roll: -0.2849, r_hip_yaw: -0.1378, r_hip_roll: 0.0276, r_hip_pitch: 1.0744, r_knee: 0.3451, r_ankle_pitch: -0.1718,
    r_ankle_roll: 0.1202}
- beat: 15.625
  pose: {head_pan: -0.0366, head_tilt: -0.0373, l_shoulder_pitch: 0.7986, l_shoulder_roll: 0.6327, l_elbow: 1.2355, r_shoulder_pitch: 0.8834, r_shoulder_roll: -0.2384, r_elbow: 1.6958, l_hip_yaw: 0.0992,
    l_hip_roll: 0.3568, l_hip_pitch: 1.1038, l_knee: 0.6658, l_ankle_pitch: 0.1702, l_ankle_roll: -0.2812, r_hip_yaw: -0.1282, r_hip_roll: 0.0176, r_hip_pitch: 1.0836, r_knee: 0.3367, r_ankle_pitch: -0.1819,
    r_ankle_roll: 0.1243}
- beat: 15.75
  pose: {head_pan: -0.036, head_tilt: -0.0373, l_shoulder_pitch: 0.8006, l_shoulder_roll: 0.6298, l_elbow: 1.2368, r_shoulder_pitch: 0.8838, r_shoulder_roll: -0.2386, r_elbow: 1.6957, l_hip_yaw: 0.1073,
    l_hip_roll: 0.346, l_hip_pitch: 1.1136, l_knee: 0.6787, l_ankle_pitch: 0.1758, l_ankle_roll: -0.2774, r_hip_yaw: -0.121, r_hip_roll: 0.0074, r_hip_pitch: 1.0901, r_knee: 0.331, r_ankle_pitch: -0.1892,
    r_ankle_roll: 0.1283}
- beat: 15.875
  pose: {head_pan: -0.0356, head_tilt: -0.0373, l_shoulder_pitch: 0.8014, l_shoulder_roll: 0.6285, l_elbow: 1.2381, r_shoulder_pitch: 0.8842, r_shoulder_roll: -0.2391, r_elbow: 1.6956, l_hip_yaw: 0.1111,
    l_hip_roll: 0.3394, l_hip_pitch: 1.1177, l_knee: 0.6853, l_ankle_pitch: 0.1791, l_ankle_roll: -0.275, r_hip_yaw: -0.1175, r_hip_roll: 0.0011, r_hip_pitch: 1.093, r_knee: 0.3284, r_ankle_pitch: -0.1926,
    r_ankle_roll: 0.1307}
- beat: 16
  pose: {head_pan: -0.0353, head_tilt: -0.0372, l_shoulder_pitch: 0.8017, l_shoulder_roll: 0.628, l_elbow: 1.239, r_shoulder_pitch: 0.8844, r_shoulder_roll: -0.2393, r_elbow: 1.6956, l_hip_yaw: 0.1128,
    l_hip_roll: 0.3362, l_hip_pitch: 1.1193, l_knee: 0.6885, l_ankle_pitch: 0.1807, l_ankle_roll: -0.2738, r_hip_yaw: -0.1158, r_hip_roll: -0.002, r_hip_pitch: 1.0942, r_knee: 0.3273, r_ankle_pitch: -0.1942,
    r_ankle_roll: 0.1319}
