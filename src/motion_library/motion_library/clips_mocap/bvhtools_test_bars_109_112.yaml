# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_109_112
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 109-112, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0614, head_tilt: -0.1546, l_shoulder_pitch: 0.616, l_shoulder_roll: 0.1048, l_elbow: 1.7986, r_shoulder_pitch: 1.4273, r_shoulder_roll: 0.2, r_elbow: 1.0205, l_hip_yaw: 0.0772, l_hip_roll: 0.2616,
    l_hip_pitch: 0.5797, l_knee: 0.6462, l_ankle_pitch: 0.1462, l_ankle_roll: -0.2185, r_hip_yaw: 0.0477, r_hip_roll: -0.1149, r_hip_pitch: 0.3039, r_knee: 0.6678, r_ankle_pitch: 0.4414, r_ankle_roll: 0.1591}
- beat: 0.125
  pose: {head_pan: -0.0652, head_tilt: -0.1602, l_shoulder_pitch: 0.6235, l_shoulder_roll: 0.1119, l_elbow: 1.8018, r_shoulder_pitch: 1.4318, r_shoulder_roll: 0.2, r_elbow: 1.0169, l_hip_yaw: 0.0888, l_hip_roll: 0.2584,
    l_hip_pitch: 0.5797, l_knee: 0.6458, l_ankle_pitch: 0.1471, l_ankle_roll: -0.2173, r_hip_yaw: 0.0587, r_hip_roll: -0.1182, r_hip_pitch: 0.3081, r_knee: 0.6674, r_ankle_pitch: 0.4382, r_ankle_roll: 0.1604}
- beat: 0.25
  pose: {head_pan: -0.0701, head_tilt: -0.1665, l_shoulder_pitch: 0.6303, l_shoulder_roll: 0.1203, l_elbow: 1.8069, r_shoulder_pitch: 1.4369, r_shoulder_roll: 0.2, r_elbow: 1.0142, l_hip_yaw: 0.1084, l_hip_roll: 0.2535,
    l_hip_pitch: 0.5784, l_knee: 0.6465, l_ankle_pitch: 0.1502, l_ankle_roll: -0.2154, r_hip_yaw: 0.0779, r_hip_roll: -0.1234, r_hip_pitch: 0.313, r_knee: 0.6663, r_ankle_pitch: 0.4334, r_ankle_roll: 0.1627}
- beat: 0.375
  pose: {head_pan: -0.0762, head_tilt: -0.1726, l_shoulder_pitch: 0.6339, l_shoulder_roll: 0.1304, l_elbow: 1.8158, r_shoulder_pitch: 1.4417, r_shoulder_roll: 0.2, r_elbow: 1.013, l_hip_yaw: 0.1359, l_hip_roll: 0.2473,
    l_hip_pitch: 0.577, l_knee: 0.6477, l_ankle_pitch: 0.1546, l_ankle_roll: -0.213, r_hip_yaw: 0.1046, r_hip_roll: -0.1303, r_hip_pitch: 0.3199, r_knee: 0.6643, r_ankle_pitch: 0.4264, r_ankle_roll: 0.1658}
- beat: 0.5
  pose: {head_pan: -0.083, head_tilt: -0.178, l_shoulder_pitch: 0.6345, l_shoulder_roll: 0.1406, l_elbow: 1.8288, r_shoulder_pitch: 1.4489, r_shoulder_roll: 0.2, r_elbow: 1.0134, l_hip_yaw: 0.1678, l_hip_roll: 0.24,
    l_hip_pitch: 0.5775, l_knee: 0.6484, l_ankle_pitch: 0.1584, l_ankle_roll: -0.2104, r_hip_yaw: 0.135, r_hip_roll: -0.1386, r_hip_pitch: 0.3301, r_knee: 0.6615, r_ankle_pitch: 0.4173, r_ankle_roll: 0.1696}
- beat: 0.625
  pose: {head_pan: -0.0893, head_tilt: -0.1818, l_shoulder_pitch: 0.6337, l_shoulder_roll: 0.1481, l_elbow: 1.8445, r_shoulder_pitch: 1.4605, r_shoulder_roll: 0.2, r_elbow: 1.0158, l_hip_yaw: 0.1985, l_hip_roll: 0.2318,
    l_hip_pitch: 0.5807, l_knee: 0.6476, l_ankle_pitch: 0.1603, l_ankle_roll: -0.2074, r_hip_yaw: 0.1634, r_hip_roll: -0.1479, r_hip_pitch: 0.3429, r_knee: 0.6582, r_ankle_pitch: 0.4073, r_ankle_roll: 0.1739}
- beat: 0.75
  pose: {head_pan: -0.0938, head_tilt: -0.184, l_shoulder_pitch: 0.6296, l_shoulder_roll: 0.1507, l_elbow: 1.8608, r_shoulder_pitch: 1.4721, r_shoulder_roll: 0.2, r_elbow: 1.0198, l_hip_yaw: 0.2244, l_hip_roll: 0.2232,
    l_hip_pitch: 0.5843, l_knee: 0.6466, l_ankle_pitch: 0.1615, l_ankle_roll: -0.2044, r_hip_yaw: 0.1869, r_hip_roll: -0.1576, r_hip_pitch: 0.3546, r_knee: 0.6553, r_ankle_pitch: 0.3986, r_ankle_roll: 0.1782}
- beat: 0.875
  pose: {head_pan: -0.0966, head_tilt: -0.1858, l_shoulder_pitch: 0.6187, l_shoulder_roll: 0.1472, l_elbow: 1.8771, r_shoulder_pitch: 1.4779, r_shoulder_roll: 0.2, r_elbow: 1.025, l_hip_yaw: 0.244, l_hip_roll: 0.2157,
    l_hip_pitch: 0.5844, l_knee: 0.647, l_ankle_pitch: 0.1641, l_ankle_roll: -0.2017, r_hip_yaw: 0.2055, r_hip_roll: -0.1662, r_hip_pitch: 0.3607, r_knee: 0.6534, r_ankle_pitch: 0.3932, r_ankle_roll: 0.1821}
- beat: 1
  pose: {head_pan: -0.098, head_tilt: -0.1875, l_shoulder_pitch: 0.6006, l_shoulder_roll: 0.1373, l_elbow: 1.894, r_shoulder_pitch: 1.4767, r_shoulder_roll: 0.2, r_elbow: 1.0323, l_hip_yaw: 0.2557, l_hip_roll: 0.2105,
    l_hip_pitch: 0.5797, l_knee: 0.6495, l_ankle_pitch: 0.169, l_ankle_roll: -0.1998, r_hip_yaw: 0.218, r_hip_roll: -0.1723, r_hip_pitch: 0.3591, r_knee: 0.6529, r_ankle_pitch: 0.3923, r_ankle_roll: 0.1849}
- beat: 1.125
  pose: {head_pan: -0.0993, head_tilt: -0.1895, l_shoulder_pitch: 0.581, l_shoulder_roll: 0.1254, l_elbow: 1.9107, r_shoulder_pitch: 1.4713, r_shoulder_roll: 0.2, r_elbow: 1.0404, l_hip_yaw: 0.2604, l_hip_roll: 0.2078,
    l_hip_pitch: 0.5721, l_knee: 0.6528, l_ankle_pitch: 0.1747, l_ankle_roll: -0.1987, r_hip_yaw: 0.2246, r_hip_roll: -0.1758, r_hip_pitch: 0.3524, r_knee: 0.6537, r_ankle_pitch: 0.3947, r_ankle_roll: 0.1865}
- beat: 1.25
  pose: {head_pan: -0.1009, head_tilt: -0.1923, l_shoulder_pitch: 0.564, l_shoulder_roll: 0.115, l_elbow: 1.9268, r_shoulder_pitch: 1.4643, r_shoulder_roll: 0.2, r_elbow: 1.0474, l_hip_yaw: 0.2583, l_hip_roll: 0.2079,
    l_hip_pitch: 0.5639, l_knee: 0.6563, l_ankle_pitch: 0.1799, l_ankle_roll: -0.1986, r_hip_yaw: 0.2249, r_hip_roll: -0.1759, r_hip_pitch: 0.343, r_knee: 0.6553, r_ankle_pitch: 0.3992, r_ankle_roll: 0.1866}
- beat: 1.375
  pose: {head_pan: -0.1027, head_tilt: -0.1958, l_shoulder_pitch: 0.5508, l_shoulder_roll: 0.1087, l_elbow: 1.944, r_shoulder_pitch: 1.4597, r_shoulder_roll: 0.2, r_elbow: 1.0538, l_hip_yaw: 0.2522, l_hip_roll: 0.2097,
    l_hip_pitch: 0.558, l_knee: 0.6587, l_ankle_pitch: 0.1831, l_ankle_roll: -0.1991, r_hip_yaw: 0.2208, r_hip_roll: -0.174, r_hip_pitch: 0.3348, r_knee: 0.6567, r_ankle_pitch: 0.4037, r_ankle_roll: 0.1858}
- beat: 1.5
  pose: {head_pan: -0.1046, head_tilt: -0.1991, l_shoulder_pitch: 0.5439, l_shoulder_roll: 0.1097, l_elbow: 1.9632, r_shoulder_pitch: 1.4618, r_shoulder_roll: 0.2, r_elbow: 1.0602, l_hip_yaw: 0.2428, l_hip_roll: 0.212,
    l_hip_pitch: 0.5573, l_knee: 0.6587, l_ankle_pitch: 0.1825, l_ankle_roll: -0.1999, r_hip_yaw: 0.212, r_hip_roll: -0.171, r_hip_pitch: 0.3313, r_knee: 0.6577, r_ankle_pitch: 0.4068, r_ankle_roll: 0.1843}
- beat: 1.625
  pose: {head_pan: -0.1066, head_tilt: -0.2019, l_shoulder_pitch: 0.5425, l_shoulder_roll: 0.1157, l_elbow: 1.9821, r_shoulder_pitch: 1.4691, r_shoulder_roll: 0.2, r_elbow: 1.0658, l_hip_yaw: 0.2311, l_hip_roll: 0.2142,
    l_hip_pitch: 0.5602, l_knee: 0.6568, l_ankle_pitch: 0.179, l_ankle_roll: -0.2007, r_hip_yaw: 0.1999, r_hip_roll: -0.1679, r_hip_pitch: 0.3313, r_knee: 0.6584, r_ankle_pitch: 0.4089, r_ankle_roll: 0.1827}
- beat: 1.75
  pose: {head_pan: -0.1084, head_tilt: -0.2042, l_shoulder_pitch: 0.5454, l_shoulder_roll: 0.1243, l_elbow: 1.997, r_shoulder_pitch: 1.4785, r_shoulder_roll: 0.2, r_elbow: 1.0682, l_hip_yaw: 0.2167, l_hip_roll: 0.2164,
    l_hip_pitch: 0.5647, l_knee: 0.6538, l_ankle_pitch: 0.1739, l_ankle_roll: -0.2016, r_hip_yaw: 0.1847, r_hip_roll: -0.1647, r_hip_pitch: 0.3324, r_knee: 0.6594, r_ankle_pitch: 0.411, r_ankle_roll: 0.1808}
- beat: 1.875
  pose: {head_pan: -0.1102, head_tilt: -0.206, l_shoulder_pitch: 0.5491, l_shoulder_roll: 0.1327, l_elbow: 2.0072, r_shoulder_pitch: 1.4864, r_shoulder_roll: 0.2, r_elbow: 1.0678, l_hip_yaw: 0.2007, l_hip_roll: 0.2191,
    l_hip_pitch: 0.568, l_knee: 0.6512, l_ankle_pitch: 0.1693, l_ankle_roll: -0.2026, r_hip_yaw: 0.1683, r_hip_roll: -0.1609, r_hip_pitch: 0.3318, r_knee: 0.6608, r_ankle_pitch: 0.4141, r_ankle_roll: 0.1788}
- beat: 2
  pose: {head_pan: -0.1119, head_tilt: -0.2073, l_shoulder_pitch: 0.552, l_shoulder_roll: 0.1389, l_elbow: 2.0126, r_shoulder_pitch: 1.4915, r_shoulder_roll: 0.2, r_elbow: 1.0666, l_hip_yaw: 0.1839, l_hip_roll: 0.223,
    l_hip_pitch: 0.569, l_knee: 0.6501, l_ankle_pitch: 0.1663, l_ankle_roll: -0.2041, r_hip_yaw: 0.1519, r_hip_roll: -0.1562, r_hip_pitch: 0.3281, r_knee: 0.6624, r_ankle_pitch: 0.4184, r_ankle_roll: 0.1764}
- beat: 2.125
  pose: {head_pan: -0.1133, head_tilt: -0.2075, l_shoulder_pitch: 0.5541, l_shoulder_roll: 0.1424, l_elbow: 2.0151, r_shoulder_pitch: 1.4951, r_shoulder_roll: 0.2, r_elbow: 1.066, l_hip_yaw: 0.1674, l_hip_roll: 0.2277,
    l_hip_pitch: 0.5686, l_knee: 0.65, l_ankle_pitch: 0.1645, l_ankle_roll: -0.2058, r_hip_yaw: 0.1363, r_hip_roll: -0.1508, r_hip_pitch: 0.3225, r_knee: 0.6637, r_ankle_pitch: 0.4231, r_ankle_roll: 0.174}
- beat: 2.25
  pose: {head_pan: -0.1142, head_tilt: -0.2069, l_shoulder_pitch: 0.5564, l_shoulder_roll: 0.1432, l_elbow: 2.0156, r_shoulder_pitch: 1.4985, r_shoulder_roll: 0.2, r_elbow: 1.0661, l_hip_yaw: 0.1521, l_hip_roll: 0.2328,
    l_hip_pitch: 0.5677, l_knee: 0.6507, l_ankle_pitch: 0.1636, l_ankle_roll: -0.2077, r_hip_yaw: 0.122, r_hip_roll: -0.1453, r_hip_pitch: 0.3162, r_knee: 0.6647, r_ankle_pitch: 0.4277, r_ankle_roll: 0.1715}
- beat: 2.375
  pose: {head_pan: -0.1143, head_tilt: -0.2062, l_shoulder_pitch: 0.5596, l_shoulder_roll: 0.1427, l_elbow: 2.0146, r_shoulder_pitch: 1.5016, r_shoulder_roll: 0.2, r_elbow: 1.0653, l_hip_yaw: 0.1377, l_hip_roll: 0.2379,
    l_hip_pitch: 0.5667, l_knee: 0.6517, l_ankle_pitch: 0.1629, l_ankle_roll: -0.2096, r_hip_yaw: 0.1086, r_hip_roll: -0.1397, r_hip_pitch: 0.3099, r_knee: 0.6654, r_ankle_pitch: 0.4319, r_ankle_roll: 0.1691}
- beat: 2.5
  pose: {head_pan: -0.114, head_tilt: -0.206, l_shoulder_pitch: 0.5645, l_shoulder_roll: 0.1428, l_elbow: 2.0117, r_shoulder_pitch: 1.5042, r_shoulder_roll: 0.2, r_elbow: 1.0628, l_hip_yaw: 0.1235, l_hip_roll: 0.2431,
    l_hip_pitch: 0.5657, l_knee: 0.6528, l_ankle_pitch: 0.1624, l_ankle_roll: -0.2116, r_hip_yaw: 0.0955, r_hip_roll: -0.1343, r_hip_pitch: 0.3036, r_knee: 0.666, r_ankle_pitch: 0.4361, r_ankle_roll: 0.1668}
- beat: 2.625
  pose: {head_pan: -0.1137, head_tilt: -0.2062, l_shoulder_pitch: 0.5696, l_shoulder_roll: 0.1453, l_elbow: 2.008, r_shoulder_pitch: 1.5059, r_shoulder_roll: 0.2, r_elbow: 1.0592, l_hip_yaw: 0.1096, l_hip_roll: 0.2486,
    l_hip_pitch: 0.5652, l_knee: 0.6538, l_ankle_pitch: 0.1616, l_ankle_roll: -0.2137, r_hip_yaw: 0.0825, r_hip_roll: -0.1286, r_hip_pitch: 0.2978, r_knee: 0.6665, r_ankle_pitch: 0.4399, r_ankle_roll: 0.1644}
- beat: 2.75
  pose: {head_pan: -0.1138, head_tilt: -0.2065, l_shoulder_pitch: 0.5721, l_shoulder_roll: 0.1495, l_elbow: 2.0056, r_shoulder_pitch: 1.5063, r_shoulder_roll: 0.2, r_elbow: 1.0563, l_hip_yaw: 0.0968, l_hip_roll: 0.2545,
    l_hip_pitch: 0.5656, l_knee: 0.6544, l_ankle_pitch: 0.1604, l_ankle_roll: -0.2161, r_hip_yaw: 0.0702, r_hip_roll: -0.1225, r_hip_pitch: 0.2932, r_knee: 0.6666, r_ankle_pitch: 0.4431, r_ankle_roll: 0.1619}
- beat: 2.875
  pose: {head_pan: -0.1144, head_tilt: -0.2066, l_shoulder_pitch: 0.571, l_shoulder_roll: 0.1521, l_elbow: 2.0047, r_shoulder_pitch: 1.5039, r_shoulder_roll: 0.2, r_elbow: 1.0555, l_hip_yaw: 0.0857, l_hip_roll: 0.2612,
    l_hip_pitch: 0.5677, l_knee: 0.6545, l_ankle_pitch: 0.1584, l_ankle_roll: -0.2187, r_hip_yaw: 0.0591, r_hip_roll: -0.1158, r_hip_pitch: 0.2908, r_knee: 0.6661, r_ankle_pitch: 0.445, r_ankle_roll: 0.1592}
- beat: 3
  pose: {head_pan: -0.1156, head_tilt: -0.2068, l_shoulder_pitch: 0.5667, l_shoulder_roll: 0.1498, l_elbow: 2.0038, r_shoulder_pitch: 1.4997, r_shoulder_roll: 0.2, r_elbow: 1.056, l_hip_yaw: 0.0764, l_hip_roll: 0.2679,
    l_hip_pitch: 0.5716, l_knee: 0.6538, l_ankle_pitch: 0.1555, l_ankle_roll: -0.2212, r_hip_yaw: 0.0492, r_hip_roll: -0.1089, r_hip_pitch: 0.2908, r_knee: 0.6653, r_ankle_pitch: 0.4456, r_ankle_roll: 0.1566}
- beat: 3.125
  pose: {head_pan: -0.1167, head_tilt: -0.2078, l_shoulder_pitch: 0.5596, l_shoulder_roll: 0.1429, l_elbow: 2.0007, r_shoulder_pitch: 1.4956, r_shoulder_roll: 0.2, r_elbow: 1.0553, l_hip_yaw: 0.0685, l_hip_roll: 0.2736,
    l_hip_pitch: 0.5763, l_knee: 0.6524, l_ankle_pitch: 0.1521, l_ankle_roll: -0.2233, r_hip_yaw: 0.0404, r_hip_roll: -0.1032, r_hip_pitch: 0.2923, r_knee: 0.6644, r_ankle_pitch: 0.4457, r_ankle_roll: 0.1545}
- beat: 3.25
  pose: {head_pan: -0.1172, head_tilt: -0.2093, l_shoulder_pitch: 0.5533, l_shoulder_roll: 0.1351, l_elbow: 1.9941, r_shoulder_pitch: 1.4923, r_shoulder_roll: 0.2, r_elbow: 1.0523, l_hip_yaw: 0.0609, l_hip_roll: 0.2775,
    l_hip_pitch: 0.5797, l_knee: 0.6512, l_ankle_pitch: 0.1492, l_ankle_roll: -0.2247, r_hip_yaw: 0.0321, r_hip_roll: -0.0992, r_hip_pitch: 0.2929, r_knee: 0.6641, r_ankle_pitch: 0.4462, r_ankle_roll: 0.153}
- beat: 3.375
  pose: {head_pan: -0.1165, head_tilt: -0.2107, l_shoulder_pitch: 0.5508, l_shoulder_roll: 0.1295, l_elbow: 1.9852, r_shoulder_pitch: 1.4897, r_shoulder_roll: 0.2, r_elbow: 1.0482, l_hip_yaw: 0.0533, l_hip_roll: 0.2785,
    l_hip_pitch: 0.5791, l_knee: 0.6516, l_ankle_pitch: 0.1487, l_ankle_roll: -0.2252, r_hip_yaw: 0.025, r_hip_roll: -0.0982, r_hip_pitch: 0.2899, r_knee: 0.6646, r_ankle_pitch: 0.4484, r_ankle_roll: 0.1525}
- beat: 3.5
  pose: {head_pan: -0.1147, head_tilt: -0.2114, l_shoulder_pitch: 0.5515, l_shoulder_roll: 0.1255, l_elbow: 1.9766, r_shoulder_pitch: 1.4896, r_shoulder_roll: 0.2, r_elbow: 1.0445, l_hip_yaw: 0.046, l_hip_roll: 0.2759,
    l_hip_pitch: 0.5736, l_knee: 0.6539, l_ankle_pitch: 0.1514, l_ankle_roll: -0.2243, r_hip_yaw: 0.0197, r_hip_roll: -0.101, r_hip_pitch: 0.282, r_knee: 0.666, r_ankle_pitch: 0.4527, r_ankle_roll: 0.1535}
- beat: 3.625
  pose: {head_pan: -0.1125, head_tilt: -0.211, l_shoulder_pitch: 0.5541, l_shoulder_roll: 0.1218, l_elbow: 1.9705, r_shoulder_pitch: 1.4919, r_shoulder_roll: 0.2, r_elbow: 1.0425, l_hip_yaw: 0.0398, l_hip_roll: 0.2683,
    l_hip_pitch: 0.5624, l_knee: 0.6587, l_ankle_pitch: 0.1578, l_ankle_roll: -0.2215, r_hip_yaw: 0.017, r_hip_roll: -0.1088, r_hip_pitch: 0.2687, r_knee: 0.6683, r_ankle_pitch: 0.4592, r_ankle_roll: 0.1562}
- beat: 3.75
  pose: {head_pan: -0.1108, head_tilt: -0.2103, l_shoulder_pitch: 0.5557, l_shoulder_roll: 0.119, l_elbow: 1.9672, r_shoulder_pitch: 1.4939, r_shoulder_roll: 0.2, r_elbow: 1.0427, l_hip_yaw: 0.0355, l_hip_roll: 0.258,
    l_hip_pitch: 0.5484, l_knee: 0.6645, l_ankle_pitch: 0.1661, l_ankle_roll: -0.2178, r_hip_yaw: 0.017, r_hip_roll: -0.1193, r_hip_pitch: 0.2533, r_knee: 0.671, r_ankle_pitch: 0.4664, r_ankle_roll: 0.16}
- beat: 3.875
  pose: {head_pan: -0.11, head_tilt: -0.2102, l_shoulder_pitch: 0.5533, l_shoulder_roll: 0.1191, l_elbow: 1.967, r_shoulder_pitch: 1.4939, r_shoulder_roll: 0.2, r_elbow: 1.0439, l_hip_yaw: 0.0349, l_hip_roll: 0.2472,
    l_hip_pitch: 0.5339, l_knee: 0.6705, l_ankle_pitch: 0.1752, l_ankle_roll: -0.2139, r_hip_yaw: 0.0206, r_hip_roll: -0.1304, r_hip_pitch: 0.2382, r_knee: 0.6736, r_ankle_pitch: 0.473, r_ankle_roll: 0.1639}
- beat: 4
  pose: {head_pan: -0.1092, head_tilt: -0.2107, l_shoulder_pitch: 0.5486, l_shoulder_roll: 0.12, l_elbow: 1.9675, r_shoulder_pitch: 1.493, r_shoulder_roll: 0.2, r_elbow: 1.0439, l_hip_yaw: 0.0369, l_hip_roll: 0.2374,
    l_hip_pitch: 0.52, l_knee: 0.6763, l_ankle_pitch: 0.1842, l_ankle_roll: -0.2103, r_hip_yaw: 0.0265, r_hip_roll: -0.1405, r_hip_pitch: 0.2245, r_knee: 0.6758, r_ankle_pitch: 0.4787, r_ankle_roll: 0.1677}
- beat: 4.125
  pose: {head_pan: -0.1086, head_tilt: -0.2114, l_shoulder_pitch: 0.5445, l_shoulder_roll: 0.1173, l_elbow: 1.9668, r_shoulder_pitch: 1.4923, r_shoulder_roll: 0.2, r_elbow: 1.0432, l_hip_yaw: 0.0398, l_hip_roll: 0.2295,
    l_hip_pitch: 0.5075, l_knee: 0.6819, l_ankle_pitch: 0.1927, l_ankle_roll: -0.2074, r_hip_yaw: 0.033, r_hip_roll: -0.1485, r_hip_pitch: 0.212, r_knee: 0.6775, r_ankle_pitch: 0.4835, r_ankle_roll: 0.1707}
- beat: 4.25
  pose: {head_pan: -0.1082, head_tilt: -0.2118, l_shoulder_pitch: 0.5416, l_shoulder_roll: 0.1107, l_elbow: 1.9645, r_shoulder_pitch: 1.4911, r_shoulder_roll: 0.2, r_elbow: 1.0435, l_hip_yaw: 0.0422, l_hip_roll: 0.2242,
    l_hip_pitch: 0.4967, l_knee: 0.6872, l_ankle_pitch: 0.2003, l_ankle_roll: -0.2054, r_hip_yaw: 0.0385, r_hip_roll: -0.1541, r_hip_pitch: 0.2007, r_knee: 0.6786, r_ankle_pitch: 0.4876, r_ankle_roll: 0.1729}
- beat: 4.375
  pose: {head_pan: -0.1082, head_tilt: -0.212, l_shoulder_pitch: 0.5401, l_shoulder_roll: 0.1048, l_elbow: 1.9602, r_shoulder_pitch: 1.4886, r_shoulder_roll: 0.2, r_elbow: 1.0442, l_hip_yaw: 0.0434, l_hip_roll: 0.2226,
    l_hip_pitch: 0.4894, l_knee: 0.6914, l_ankle_pitch: 0.2058, l_ankle_roll: -0.2047, r_hip_yaw: 0.042, r_hip_roll: -0.1559, r_hip_pitch: 0.1924, r_knee: 0.6789, r_ankle_pitch: 0.4903, r_ankle_roll: 0.1737}
- beat: 4.5
  pose: {head_pan: -0.1083, head_tilt: -0.212, l_shoulder_pitch: 0.5431, l_shoulder_roll: 0.1051, l_elbow: 1.953, r_shoulder_pitch: 1.4866, r_shoulder_roll: 0.2, r_elbow: 1.0435, l_hip_yaw: 0.043, l_hip_roll: 0.2261,
    l_hip_pitch: 0.488, l_knee: 0.6935, l_ankle_pitch: 0.2076, l_ankle_roll: -0.206, r_hip_yaw: 0.0422, r_hip_roll: -0.1525, r_hip_pitch: 0.1895, r_knee: 0.6781, r_ankle_pitch: 0.4906, r_ankle_roll: 0.1725}
- beat: 4.625
  pose: {head_pan: -0.1082, head_tilt: -0.2121, l_shoulder_pitch: 0.5551, l_shoulder_roll: 0.1142, l_elbow: 1.9435, r_shoulder_pitch: 1.4887, r_shoulder_roll: 0.2, r_elbow: 1.0405, l_hip_yaw: 0.0406, l_hip_roll: 0.2358,
    l_hip_pitch: 0.4945, l_knee: 0.6925, l_ankle_pitch: 0.2041, l_ankle_roll: -0.2097, r_hip_yaw: 0.0383, r_hip_roll: -0.1427, r_hip_pitch: 0.1942, r_knee: 0.6761, r_ankle_pitch: 0.4879, r_ankle_roll: 0.1688}
- beat: 4.75
  pose: {head_pan: -0.1069, head_tilt: -0.2125, l_shoulder_pitch: 0.5763, l_shoulder_roll: 0.1293, l_elbow: 1.9347, r_shoulder_pitch: 1.4955, r_shoulder_roll: 0.2, r_elbow: 1.0361, l_hip_yaw: 0.0377, l_hip_roll: 0.2499,
    l_hip_pitch: 0.5077, l_knee: 0.6883, l_ankle_pitch: 0.1961, l_ankle_roll: -0.2151, r_hip_yaw: 0.0319, r_hip_roll: -0.1286, r_hip_pitch: 0.206, r_knee: 0.6732, r_ankle_pitch: 0.4823, r_ankle_roll: 0.1634}
- beat: 4.875
  pose: {head_pan: -0.1041, head_tilt: -0.2137, l_shoulder_pitch: 0.6033, l_shoulder_roll: 0.1461, l_elbow: 1.9294, r_shoulder_pitch: 1.5049, r_shoulder_roll: 0.2, r_elbow: 1.0324, l_hip_yaw: 0.0371, l_hip_roll: 0.2656,
    l_hip_pitch: 0.5257, l_knee: 0.6812, l_ankle_pitch: 0.1848, l_ankle_roll: -0.2211, r_hip_yaw: 0.0263, r_hip_roll: -0.1126, r_hip_pitch: 0.224, r_knee: 0.6699, r_ankle_pitch: 0.4742, r_ankle_roll: 0.1574}
- beat: 5
  pose: {head_pan: -0.1003, head_tilt: -0.2158, l_shoulder_pitch: 0.6289, l_shoulder_roll: 0.1608, l_elbow: 1.9264, r_shoulder_pitch: 1.5133, r_shoulder_roll: 0.2, r_elbow: 1.0293, l_hip_yaw: 0.0394, l_hip_roll: 0.2801,
    l_hip_pitch: 0.5454, l_knee: 0.6723, l_ankle_pitch: 0.172, l_ankle_roll: -0.2265, r_hip_yaw: 0.0227, r_hip_roll: -0.0979, r_hip_pitch: 0.2453, r_knee: 0.6669, r_ankle_pitch: 0.4649, r_ankle_roll: 0.1519}
- beat: 5.125
  pose: {head_pan: -0.0966, head_tilt: -0.2179, l_shoulder_pitch: 0.6446, l_shoulder_roll: 0.1702, l_elbow: 1.923, r_shoulder_pitch: 1.5172, r_shoulder_roll: 0.2, r_elbow: 1.0245, l_hip_yaw: 0.0429, l_hip_roll: 0.29,
    l_hip_pitch: 0.5621, l_knee: 0.664, l_ankle_pitch: 0.1607, l_ankle_roll: -0.2302, r_hip_yaw: 0.0211, r_hip_roll: -0.0876, r_hip_pitch: 0.2644, r_knee: 0.6647, r_ankle_pitch: 0.4568, r_ankle_roll: 0.1481}
- beat: 5.25
  pose: {head_pan: -0.0941, head_tilt: -0.2194, l_shoulder_pitch: 0.6461, l_shoulder_roll: 0.1741, l_elbow: 1.9189, r_shoulder_pitch: 1.5141, r_shoulder_roll: 0.2, r_elbow: 1.0186, l_hip_yaw: 0.0472, l_hip_roll: 0.295,
    l_hip_pitch: 0.5728, l_knee: 0.6583, l_ankle_pitch: 0.1536, l_ankle_roll: -0.2321, r_hip_yaw: 0.022, r_hip_roll: -0.0824, r_hip_pitch: 0.2775, r_knee: 0.6634, r_ankle_pitch: 0.4512, r_ankle_roll: 0.1462}
- beat: 5.375
  pose: {head_pan: -0.0934, head_tilt: -0.2202, l_shoulder_pitch: 0.6388, l_shoulder_roll: 0.1747, l_elbow: 1.9147, r_shoulder_pitch: 1.5071, r_shoulder_roll: 0.2, r_elbow: 1.0129, l_hip_yaw: 0.0521, l_hip_roll: 0.2976,
    l_hip_pitch: 0.5775, l_knee: 0.6563, l_ankle_pitch: 0.1511, l_ankle_roll: -0.2329, r_hip_yaw: 0.0254, r_hip_roll: -0.0797, r_hip_pitch: 0.2838, r_knee: 0.6623, r_ankle_pitch: 0.4479, r_ankle_roll: 0.1453}
- beat: 5.5
  pose: {head_pan: -0.0939, head_tilt: -0.2198, l_shoulder_pitch: 0.6306, l_shoulder_roll: 0.1729, l_elbow: 1.9098, r_shoulder_pitch: 1.5017, r_shoulder_roll: 0.2, r_elbow: 1.0057, l_hip_yaw: 0.0569, l_hip_roll: 0.2991,
    l_hip_pitch: 0.5763, l_knee: 0.6581, l_ankle_pitch: 0.1532, l_ankle_roll: -0.2334, r_hip_yaw: 0.0305, r_hip_roll: -0.0784, r_hip_pitch: 0.283, r_knee: 0.6613, r_ankle_pitch: 0.4468, r_ankle_roll: 0.145}
- beat: 5.625
  pose: {head_pan: -0.0948, head_tilt: -0.2174, l_shoulder_pitch: 0.6273, l_shoulder_roll: 0.1701, l_elbow: 1.9045, r_shoulder_pitch: 1.5003, r_shoulder_roll: 0.2, r_elbow: 0.9974, l_hip_yaw: 0.061, l_hip_roll: 0.2999,
    l_hip_pitch: 0.5723, l_knee: 0.6615, l_ankle_pitch: 0.1573, l_ankle_roll: -0.2336, r_hip_yaw: 0.0358, r_hip_roll: -0.0777, r_hip_pitch: 0.2787, r_knee: 0.6606, r_ankle_pitch: 0.4471, r_ankle_roll: 0.1449}
- beat: 5.75
  pose: {head_pan: -0.0957, head_tilt: -0.2138, l_shoulder_pitch: 0.629, l_shoulder_roll: 0.1685, l_elbow: 1.9017, r_shoulder_pitch: 1.5007, r_shoulder_roll: 0.2, r_elbow: 0.9921, l_hip_yaw: 0.0646, l_hip_roll: 0.3001,
    l_hip_pitch: 0.5675, l_knee: 0.665, l_ankle_pitch: 0.1616, l_ankle_roll: -0.2336, r_hip_yaw: 0.0408, r_hip_roll: -0.0778, r_hip_pitch: 0.2738, r_knee: 0.6602, r_ankle_pitch: 0.4479, r_ankle_roll: 0.145}
- beat: 5.875
  pose: {head_pan: -0.0959, head_tilt: -0.2111, l_shoulder_pitch: 0.6313, l_shoulder_roll: 0.1689, l_elbow: 1.9029, r_shoulder_pitch: 1.5008, r_shoulder_roll: 0.2, r_elbow: 0.992, l_hip_yaw: 0.0689, l_hip_roll: 0.2993,
    l_hip_pitch: 0.5631, l_knee: 0.6679, l_ankle_pitch: 0.1656, l_ankle_roll: -0.2332, r_hip_yaw: 0.0464, r_hip_roll: -0.0787, r_hip_pitch: 0.2697, r_knee: 0.66, r_ankle_pitch: 0.4485, r_ankle_roll: 0.1455}
- beat: 6
  pose: {head_pan: -0.0952, head_tilt: -0.2113, l_shoulder_pitch: 0.6328, l_shoulder_roll: 0.171, l_elbow: 1.9079, r_shoulder_pitch: 1.5022, r_shoulder_roll: 0.2, r_elbow: 0.9966, l_hip_yaw: 0.0742, l_hip_roll: 0.2976,
    l_hip_pitch: 0.5589, l_knee: 0.6703, l_ankle_pitch: 0.1693, l_ankle_roll: -0.2325, r_hip_yaw: 0.0527, r_hip_roll: -0.0807, r_hip_pitch: 0.2668, r_knee: 0.66, r_ankle_pitch: 0.4488, r_ankle_roll: 0.1463}
- beat: 6.125
  pose: {head_pan: -0.0942, head_tilt: -0.2128, l_shoulder_pitch: 0.635, l_shoulder_roll: 0.1728, l_elbow: 1.9132, r_shoulder_pitch: 1.5059, r_shoulder_roll: 0.2, r_elbow: 1.0009, l_hip_yaw: 0.0794, l_hip_roll: 0.295,
    l_hip_pitch: 0.5545, l_knee: 0.6724, l_ankle_pitch: 0.1729, l_ankle_roll: -0.2315, r_hip_yaw: 0.059, r_hip_roll: -0.0833, r_hip_pitch: 0.2638, r_knee: 0.6603, r_ankle_pitch: 0.4493, r_ankle_roll: 0.1473}
- beat: 6.25
  pose: {head_pan: -0.0936, head_tilt: -0.2134, l_shoulder_pitch: 0.6392, l_shoulder_roll: 0.1747, l_elbow: 1.9169, r_shoulder_pitch: 1.5103, r_shoulder_roll: 0.2, r_elbow: 1.0026, l_hip_yaw: 0.084, l_hip_roll: 0.292,
    l_hip_pitch: 0.5497, l_knee: 0.6744, l_ankle_pitch: 0.1765, l_ankle_roll: -0.2304, r_hip_yaw: 0.0648, r_hip_roll: -0.0865, r_hip_pitch: 0.2605, r_knee: 0.6609, r_ankle_pitch: 0.4501, r_ankle_roll: 0.1486}
- beat: 6.375
  pose: {head_pan: -0.0933, head_tilt: -0.2122, l_shoulder_pitch: 0.6444, l_shoulder_roll: 0.1774, l_elbow: 1.9203, r_shoulder_pitch: 1.5136, r_shoulder_roll: 0.2, r_elbow: 1.0037, l_hip_yaw: 0.0889, l_hip_roll: 0.2891,
    l_hip_pitch: 0.5452, l_knee: 0.6762, l_ankle_pitch: 0.1798, l_ankle_roll: -0.2293, r_hip_yaw: 0.0708, r_hip_roll: -0.0895, r_hip_pitch: 0.2576, r_knee: 0.6615, r_ankle_pitch: 0.4508, r_ankle_roll: 0.1497}
- beat: 6.5
  pose: {head_pan: -0.0936, head_tilt: -0.2096, l_shoulder_pitch: 0.6481, l_shoulder_roll: 0.1798, l_elbow: 1.9253, r_shoulder_pitch: 1.5147, r_shoulder_roll: 0.2, r_elbow: 1.0069, l_hip_yaw: 0.0949, l_hip_roll: 0.287,
    l_hip_pitch: 0.5425, l_knee: 0.6773, l_ankle_pitch: 0.1822, l_ankle_roll: -0.2285, r_hip_yaw: 0.0773, r_hip_roll: -0.0917, r_hip_pitch: 0.2569, r_knee: 0.6616, r_ankle_pitch: 0.4504, r_ankle_roll: 0.1507}
- beat: 6.625
  pose: {head_pan: -0.0944, head_tilt: -0.2064, l_shoulder_pitch: 0.6479, l_shoulder_roll: 0.1804, l_elbow: 1.9319, r_shoulder_pitch: 1.5128, r_shoulder_roll: 0.2, r_elbow: 1.013, l_hip_yaw: 0.1023, l_hip_roll: 0.2858,
    l_hip_pitch: 0.5423, l_knee: 0.6773, l_ankle_pitch: 0.1831, l_ankle_roll: -0.2279, r_hip_yaw: 0.0844, r_hip_roll: -0.0931, r_hip_pitch: 0.259, r_knee: 0.6613, r_ankle_pitch: 0.4486, r_ankle_roll: 0.1513}
- beat: 6.75
  pose: {head_pan: -0.0961, head_tilt: -0.2037, l_shoulder_pitch: 0.6423, l_shoulder_roll: 0.179, l_elbow: 1.9381, r_shoulder_pitch: 1.5077, r_shoulder_roll: 0.2, r_elbow: 1.0206, l_hip_yaw: 0.1111, l_hip_roll: 0.2849,
    l_hip_pitch: 0.5449, l_knee: 0.6761, l_ankle_pitch: 0.1825, l_ankle_roll: -0.2275, r_hip_yaw: 0.092, r_hip_roll: -0.0941, r_hip_pitch: 0.2645, r_knee: 0.6604, r_ankle_pitch: 0.4453, r_ankle_roll: 0.1519}
- beat: 6.875
  pose: {head_pan: -0.098, head_tilt: -0.2017, l_shoulder_pitch: 0.634, l_shoulder_roll: 0.1764, l_elbow: 1.9407, r_shoulder_pitch: 1.502, r_shoulder_roll: 0.2, r_elbow: 1.0258, l_hip_yaw: 0.121, l_hip_roll: 0.2834,
    l_hip_pitch: 0.5492, l_knee: 0.6738, l_ankle_pitch: 0.1806, l_ankle_roll: -0.2268, r_hip_yaw: 0.1002, r_hip_roll: -0.0956, r_hip_pitch: 0.2725, r_knee: 0.6593, r_ankle_pitch: 0.4409, r_ankle_roll: 0.1528}
- beat: 7
  pose: {head_pan: -0.1, head_tilt: -0.2001, l_shoulder_pitch: 0.6275, l_shoulder_roll: 0.1728, l_elbow: 1.9374, r_shoulder_pitch: 1.4977, r_shoulder_roll: 0.2, r_elbow: 1.0261, l_hip_yaw: 0.1307, l_hip_roll: 0.2801,
    l_hip_pitch: 0.5537, l_knee: 0.6708, l_ankle_pitch: 0.1781, l_ankle_roll: -0.2255, r_hip_yaw: 0.108, r_hip_roll: -0.099, r_hip_pitch: 0.2812, r_knee: 0.6587, r_ankle_pitch: 0.4365, r_ankle_roll: 0.1542}
- beat: 7.125
  pose: {head_pan: -0.1014, head_tilt: -0.1985, l_shoulder_pitch: 0.6241, l_shoulder_roll: 0.169, l_elbow: 1.9301, r_shoulder_pitch: 1.4954, r_shoulder_roll: 0.2, r_elbow: 1.0229, l_hip_yaw: 0.139, l_hip_roll: 0.2748,
    l_hip_pitch: 0.5559, l_knee: 0.6684, l_ankle_pitch: 0.1767, l_ankle_roll: -0.2234, r_hip_yaw: 0.1151, r_hip_roll: -0.1042, r_hip_pitch: 0.2874, r_knee: 0.6589, r_ankle_pitch: 0.4336, r_ankle_roll: 0.1564}
- beat: 7.25
  pose: {head_pan: -0.1022, head_tilt: -0.1961, l_shoulder_pitch: 0.6228, l_shoulder_roll: 0.1648, l_elbow: 1.9228, r_shoulder_pitch: 1.4958, r_shoulder_roll: 0.2, r_elbow: 1.0192, l_hip_yaw: 0.1455, l_hip_roll: 0.2677,
    l_hip_pitch: 0.5534, l_knee: 0.6678, l_ankle_pitch: 0.1778, l_ankle_roll: -0.2207, r_hip_yaw: 0.1219, r_hip_roll: -0.1115, r_hip_pitch: 0.2887, r_knee: 0.6602, r_ankle_pitch: 0.4331, r_ankle_roll: 0.1592}
- beat: 7.375
  pose: {head_pan: -0.1022, head_tilt: -0.1934, l_shoulder_pitch: 0.6216, l_shoulder_roll: 0.1587, l_elbow: 1.9185, r_shoulder_pitch: 1.4979, r_shoulder_roll: 0.2, r_elbow: 1.0182, l_hip_yaw: 0.1512, l_hip_roll: 0.2582,
    l_hip_pitch: 0.5461, l_knee: 0.6689, l_ankle_pitch: 0.1819, l_ankle_roll: -0.2171, r_hip_yaw: 0.1291, r_hip_roll: -0.1213, r_hip_pitch: 0.2848, r_knee: 0.6625, r_ankle_pitch: 0.4352, r_ankle_roll: 0.163}
- beat: 7.5
  pose: {head_pan: -0.1023, head_tilt: -0.1916, l_shoulder_pitch: 0.6183, l_shoulder_roll: 0.1526, l_elbow: 1.9175, r_shoulder_pitch: 1.4991, r_shoulder_roll: 0.2, r_elbow: 1.0191, l_hip_yaw: 0.1573, l_hip_roll: 0.2471,
    l_hip_pitch: 0.5353, l_knee: 0.6711, l_ankle_pitch: 0.1879, l_ankle_roll: -0.213, r_hip_yaw: 0.1378, r_hip_roll: -0.1328, r_hip_pitch: 0.2778, r_knee: 0.6656, r_ankle_pitch: 0.4387, r_ankle_roll: 0.1674}
- beat: 7.625
  pose: {head_pan: -0.1027, head_tilt: -0.1913, l_shoulder_pitch: 0.6139, l_shoulder_roll: 0.1507, l_elbow: 1.9175, r_shoulder_pitch: 1.4986, r_shoulder_roll: 0.2, r_elbow: 1.0199, l_hip_yaw: 0.1648, l_hip_roll: 0.2368,
    l_hip_pitch: 0.5234, l_knee: 0.6739, l_ankle_pitch: 0.1949, l_ankle_roll: -0.2092, r_hip_yaw: 0.1481, r_hip_roll: -0.1437, r_hip_pitch: 0.2698, r_knee: 0.6687, r_ankle_pitch: 0.4425, r_ankle_roll: 0.1716}
- beat: 7.75
  pose: {head_pan: -0.1036, head_tilt: -0.1918, l_shoulder_pitch: 0.6107, l_shoulder_roll: 0.1517, l_elbow: 1.9157, r_shoulder_pitch: 1.4971, r_shoulder_roll: 0.2, r_elbow: 1.0193, l_hip_yaw: 0.1726, l_hip_roll: 0.229,
    l_hip_pitch: 0.5125, l_knee: 0.6768, l_ankle_pitch: 0.2016, l_ankle_roll: -0.2064, r_hip_yaw: 0.1586, r_hip_roll: -0.1521, r_hip_pitch: 0.2623, r_knee: 0.6713, r_ankle_pitch: 0.4456, r_ankle_roll: 0.175}
- beat: 7.875
  pose: {head_pan: -0.1041, head_tilt: -0.1929, l_shoulder_pitch: 0.6089, l_shoulder_roll: 0.1516, l_elbow: 1.9115, r_shoulder_pitch: 1.4939, r_shoulder_roll: 0.2, r_elbow: 1.0177, l_hip_yaw: 0.1796, l_hip_roll: 0.2242,
    l_hip_pitch: 0.5035, l_knee: 0.6795, l_ankle_pitch: 0.2073, l_ankle_roll: -0.2046, r_hip_yaw: 0.1678, r_hip_roll: -0.1575, r_hip_pitch: 0.2561, r_knee: 0.6731, r_ankle_pitch: 0.448, r_ankle_roll: 0.1773}
- beat: 8
  pose: {head_pan: -0.104, head_tilt: -0.1937, l_shoulder_pitch: 0.6073, l_shoulder_roll: 0.1499, l_elbow: 1.9067, r_shoulder_pitch: 1.4898, r_shoulder_roll: 0.2, r_elbow: 1.0167, l_hip_yaw: 0.186, l_hip_roll: 0.221,
    l_hip_pitch: 0.4967, l_knee: 0.6817, l_ankle_pitch: 0.2119, l_ankle_roll: -0.2034, r_hip_yaw: 0.1759, r_hip_roll: -0.1612, r_hip_pitch: 0.2514, r_knee: 0.6744, r_ankle_pitch: 0.4495, r_ankle_roll: 0.1789}
- beat: 8.125
  pose: {head_pan: -0.1036, head_tilt: -0.1935, l_shoulder_pitch: 0.6078, l_shoulder_roll: 0.1488, l_elbow: 1.9025, r_shoulder_pitch: 1.4868, r_shoulder_roll: 0.2, r_elbow: 1.0174, l_hip_yaw: 0.1913, l_hip_roll: 0.2192,
    l_hip_pitch: 0.4937, l_knee: 0.6825, l_ankle_pitch: 0.214, l_ankle_roll: -0.2028, r_hip_yaw: 0.1817, r_hip_roll: -0.1634, r_hip_pitch: 0.2503, r_knee: 0.6749, r_ankle_pitch: 0.4495, r_ankle_roll: 0.18}
- beat: 8.25
  pose: {head_pan: -0.1037, head_tilt: -0.1921, l_shoulder_pitch: 0.613, l_shoulder_roll: 0.1493, l_elbow: 1.8987, r_shoulder_pitch: 1.487, r_shoulder_roll: 0.2, r_elbow: 1.02, l_hip_yaw: 0.1944, l_hip_roll: 0.2187,
    l_hip_pitch: 0.4957, l_knee: 0.6815, l_ankle_pitch: 0.2129, l_ankle_roll: -0.2026, r_hip_yaw: 0.1841, r_hip_roll: -0.164, r_hip_pitch: 0.2536, r_knee: 0.6745, r_ankle_pitch: 0.4478, r_ankle_roll: 0.1803}
- beat: 8.375
  pose: {head_pan: -0.1047, head_tilt: -0.1896, l_shoulder_pitch: 0.6252, l_shoulder_roll: 0.1515, l_elbow: 1.8967, r_shoulder_pitch: 1.4923, r_shoulder_roll: 0.2, r_elbow: 1.0255, l_hip_yaw: 0.1928, l_hip_roll: 0.2205,
    l_hip_pitch: 0.5059, l_knee: 0.6774, l_ankle_pitch: 0.2064, l_ankle_roll: -0.2032, r_hip_yaw: 0.1796, r_hip_roll: -0.1618, r_hip_pitch: 0.2637, r_knee: 0.6728, r_ankle_pitch: 0.4435, r_ankle_roll: 0.1793}
- beat: 8.5
  pose: {head_pan: -0.1058, head_tilt: -0.1874, l_shoulder_pitch: 0.6398, l_shoulder_roll: 0.1534, l_elbow: 1.8964, r_shoulder_pitch: 1.5, r_shoulder_roll: 0.2, r_elbow: 1.0327, l_hip_yaw: 0.1841, l_hip_roll: 0.2246,
    l_hip_pitch: 0.523, l_knee: 0.6704, l_ankle_pitch: 0.1947, l_ankle_roll: -0.2047, r_hip_yaw: 0.1663, r_hip_roll: -0.1566, r_hip_pitch: 0.2789, r_knee: 0.6704, r_ankle_pitch: 0.438, r_ankle_roll: 0.1769}
- beat: 8.625
  pose: {head_pan: -0.1058, head_tilt: -0.1869, l_shoulder_pitch: 0.6472, l_shoulder_roll: 0.1533, l_elbow: 1.899, r_shoulder_pitch: 1.504, r_shoulder_roll: 0.2, r_elbow: 1.0383, l_hip_yaw: 0.1633, l_hip_roll: 0.2299,
    l_hip_pitch: 0.5443, l_knee: 0.6604, l_ankle_pitch: 0.1781, l_ankle_roll: -0.2068, r_hip_yaw: 0.14, r_hip_roll: -0.1497, r_hip_pitch: 0.2958, r_knee: 0.6689, r_ankle_pitch: 0.4342, r_ankle_roll: 0.1736}
- beat: 8.75
  pose: {head_pan: -0.1046, head_tilt: -0.1882, l_shoulder_pitch: 0.638, l_shoulder_roll: 0.1529, l_elbow: 1.9076, r_shoulder_pitch: 1.5005, r_shoulder_roll: 0.2, r_elbow: 1.041, l_hip_yaw: 0.1318, l_hip_roll: 0.234,
    l_hip_pitch: 0.5641, l_knee: 0.649, l_ankle_pitch: 0.1602, l_ankle_roll: -0.2085, r_hip_yaw: 0.1037, r_hip_roll: -0.1438, r_hip_pitch: 0.3093, r_knee: 0.6698, r_ankle_pitch: 0.4345, r_ankle_roll: 0.1704}
- beat: 8.875
  pose: {head_pan: -0.1023, head_tilt: -0.1904, l_shoulder_pitch: 0.6053, l_shoulder_roll: 0.1539, l_elbow: 1.9289, r_shoulder_pitch: 1.4871, r_shoulder_roll: 0.2, r_elbow: 1.0444, l_hip_yaw: 0.092, l_hip_roll: 0.2355,
    l_hip_pitch: 0.5784, l_knee: 0.6378, l_ankle_pitch: 0.1437, l_ankle_roll: -0.2094, r_hip_yaw: 0.0606, r_hip_roll: -0.1409, r_hip_pitch: 0.3162, r_knee: 0.6738, r_ankle_pitch: 0.4404, r_ankle_roll: 0.1683}
- beat: 9
  pose: {head_pan: -0.0989, head_tilt: -0.1934, l_shoulder_pitch: 0.5522, l_shoulder_roll: 0.1545, l_elbow: 1.966, r_shoulder_pitch: 1.4665, r_shoulder_roll: 0.2, r_elbow: 1.0551, l_hip_yaw: 0.0476, l_hip_roll: 0.2353,
    l_hip_pitch: 0.587, l_knee: 0.6285, l_ankle_pitch: 0.1303, l_ankle_roll: -0.21, r_hip_yaw: 0.0147, r_hip_roll: -0.1405, r_hip_pitch: 0.316, r_knee: 0.6793, r_ankle_pitch: 0.4504, r_ankle_roll: 0.1672}
- beat: 9.125
  pose: {head_pan: -0.0942, head_tilt: -0.1972, l_shoulder_pitch: 0.4842, l_shoulder_roll: 0.1531, l_elbow: 2.0182, r_shoulder_pitch: 1.4436, r_shoulder_roll: 0.2, r_elbow: 1.0784, l_hip_yaw: 0.001, l_hip_roll: 0.2357,
    l_hip_pitch: 0.5903, l_knee: 0.6232, l_ankle_pitch: 0.1214, l_ankle_roll: -0.2109, r_hip_yaw: -0.0319, r_hip_roll: -0.1404, r_hip_pitch: 0.3079, r_knee: 0.6843, r_ankle_pitch: 0.4633, r_ankle_roll: 0.1666}
- beat: 9.25
  pose: {head_pan: -0.0895, head_tilt: -0.2007, l_shoulder_pitch: 0.4166, l_shoulder_roll: 0.1494, l_elbow: 2.0759, r_shoulder_pitch: 1.4244, r_shoulder_roll: 0.2, r_elbow: 1.1089, l_hip_yaw: -0.0465, l_hip_roll: 0.2392,
    l_hip_pitch: 0.5899, l_knee: 0.6224, l_ankle_pitch: 0.1168, l_ankle_roll: -0.2131, r_hip_yaw: -0.0779, r_hip_roll: -0.1383, r_hip_pitch: 0.2926, r_knee: 0.6873, r_ankle_pitch: 0.4774, r_ankle_roll: 0.1657}
- beat: 9.375
  pose: {head_pan: -0.0864, head_tilt: -0.2033, l_shoulder_pitch: 0.3694, l_shoulder_roll: 0.1421, l_elbow: 2.1272, r_shoulder_pitch: 1.4127, r_shoulder_roll: 0.2, r_elbow: 1.1369, l_hip_yaw: -0.0943, l_hip_roll: 0.2474,
    l_hip_pitch: 0.5878, l_knee: 0.6257, l_ankle_pitch: 0.1153, l_ankle_roll: -0.2172, r_hip_yaw: -0.1233, r_hip_roll: -0.1324, r_hip_pitch: 0.2721, r_knee: 0.6877, r_ankle_pitch: 0.4913, r_ankle_roll: 0.1638}
- beat: 9.5
  pose: {head_pan: -0.0857, head_tilt: -0.205, l_shoulder_pitch: 0.3501, l_shoulder_roll: 0.1313, l_elbow: 2.1657, r_shoulder_pitch: 1.4089, r_shoulder_roll: 0.2, r_elbow: 1.1595, l_hip_yaw: -0.1406, l_hip_roll: 0.2603,
    l_hip_pitch: 0.5852, l_knee: 0.6319, l_ankle_pitch: 0.1157, l_ankle_roll: -0.2231, r_hip_yaw: -0.1666, r_hip_roll: -0.1227, r_hip_pitch: 0.2491, r_knee: 0.6857, r_ankle_pitch: 0.5038, r_ankle_roll: 0.1607}
- beat: 9.625
  pose: {head_pan: -0.086, head_tilt: -0.2062, l_shoulder_pitch: 0.3503, l_shoulder_roll: 0.1201, l_elbow: 2.1908, r_shoulder_pitch: 1.4108, r_shoulder_roll: 0.2, r_elbow: 1.1765, l_hip_yaw: -0.1822, l_hip_roll: 0.2749,
    l_hip_pitch: 0.5826, l_knee: 0.6398, l_ankle_pitch: 0.1175, l_ankle_roll: -0.2298, r_hip_yaw: -0.205, r_hip_roll: -0.1115, r_hip_pitch: 0.2263, r_knee: 0.6822, r_ankle_pitch: 0.5144, r_ankle_roll: 0.1573}
- beat: 9.75
  pose: {head_pan: -0.0863, head_tilt: -0.2078, l_shoulder_pitch: 0.3601, l_shoulder_roll: 0.1122, l_elbow: 2.2011, r_shoulder_pitch: 1.4151, r_shoulder_roll: 0.2, r_elbow: 1.1831, l_hip_yaw: -0.2154, l_hip_roll: 0.2879,
    l_hip_pitch: 0.5794, l_knee: 0.6483, l_ankle_pitch: 0.1207, l_ankle_roll: -0.2358, r_hip_yaw: -0.2352, r_hip_roll: -0.1018, r_hip_pitch: 0.2054, r_knee: 0.6782, r_ankle_pitch: 0.5227, r_ankle_roll: 0.1544}
- beat: 9.875
  pose: {head_pan: -0.0859, head_tilt: -0.2101, l_shoulder_pitch: 0.3712, l_shoulder_roll: 0.1093, l_elbow: 2.2005, r_shoulder_pitch: 1.419, r_shoulder_roll: 0.2, r_elbow: 1.1796, l_hip_yaw: -0.239, l_hip_roll: 0.2971,
    l_hip_pitch: 0.5758, l_knee: 0.6559, l_ankle_pitch: 0.1243, l_ankle_roll: -0.2402, r_hip_yaw: -0.256, r_hip_roll: -0.0952, r_hip_pitch: 0.1886, r_knee: 0.6748, r_ankle_pitch: 0.5287, r_ankle_roll: 0.1524}
- beat: 10
  pose: {head_pan: -0.085, head_tilt: -0.2112, l_shoulder_pitch: 0.3812, l_shoulder_roll: 0.1093, l_elbow: 2.1946, r_shoulder_pitch: 1.4225, r_shoulder_roll: 0.2, r_elbow: 1.1732, l_hip_yaw: -0.2506, l_hip_roll: 0.301,
    l_hip_pitch: 0.5737, l_knee: 0.6598, l_ankle_pitch: 0.1262, l_ankle_roll: -0.2422, r_hip_yaw: -0.266, r_hip_roll: -0.0926, r_hip_pitch: 0.18, r_knee: 0.6732, r_ankle_pitch: 0.5318, r_ankle_roll: 0.1516}
- beat: 10.125
  pose: {head_pan: -0.0841, head_tilt: -0.2102, l_shoulder_pitch: 0.3903, l_shoulder_roll: 0.1077, l_elbow: 2.1899, r_shoulder_pitch: 1.4262, r_shoulder_roll: 0.2, r_elbow: 1.1716, l_hip_yaw: -0.252, l_hip_roll: 0.3008,
    l_hip_pitch: 0.5742, l_knee: 0.6588, l_ankle_pitch: 0.1252, l_ankle_roll: -0.2422, r_hip_yaw: -0.2676, r_hip_roll: -0.0928, r_hip_pitch: 0.1807, r_knee: 0.6738, r_ankle_pitch: 0.532, r_ankle_roll: 0.1518}
- beat: 10.25
  pose: {head_pan: -0.0834, head_tilt: -0.2077, l_shoulder_pitch: 0.399, l_shoulder_roll: 0.1008, l_elbow: 2.1877, r_shoulder_pitch: 1.4294, r_shoulder_roll: 0.2, r_elbow: 1.1751, l_hip_yaw: -0.2441, l_hip_roll: 0.2969,
    l_hip_pitch: 0.5783, l_knee: 0.652, l_ankle_pitch: 0.1201, l_ankle_roll: -0.2403, r_hip_yaw: -0.2619, r_hip_roll: -0.0958, r_hip_pitch: 0.1919, r_knee: 0.6767, r_ankle_pitch: 0.5293, r_ankle_roll: 0.1527}
- beat: 10.375
  pose: {head_pan: -0.0829, head_tilt: -0.205, l_shoulder_pitch: 0.406, l_shoulder_roll: 0.0905, l_elbow: 2.1853, r_shoulder_pitch: 1.4321, r_shoulder_roll: 0.2, r_elbow: 1.1787, l_hip_yaw: -0.2316, l_hip_roll: 0.2909,
    l_hip_pitch: 0.5848, l_knee: 0.6419, l_ankle_pitch: 0.1123, l_ankle_roll: -0.2374, r_hip_yaw: -0.2527, r_hip_roll: -0.1002, r_hip_pitch: 0.2094, r_knee: 0.6811, r_ankle_pitch: 0.525, r_ankle_roll: 0.1542}
- beat: 10.5
  pose: {head_pan: -0.0827, head_tilt: -0.2027, l_shoulder_pitch: 0.4087, l_shoulder_roll: 0.0813, l_elbow: 2.1818, r_shoulder_pitch: 1.4338, r_shoulder_roll: 0.2, r_elbow: 1.1802, l_hip_yaw: -0.2165, l_hip_roll: 0.2845,
    l_hip_pitch: 0.5927, l_knee: 0.6305, l_ankle_pitch: 0.1037, l_ankle_roll: -0.2344, r_hip_yaw: -0.2417, r_hip_roll: -0.1048, r_hip_pitch: 0.2297, r_knee: 0.686, r_ankle_pitch: 0.5198, r_ankle_roll: 0.1557}
- beat: 10.625
  pose: {head_pan: -0.0824, head_tilt: -0.2012, l_shoulder_pitch: 0.4079, l_shoulder_roll: 0.0759, l_elbow: 2.1779, r_shoulder_pitch: 1.4348, r_shoulder_roll: 0.2, r_elbow: 1.1804, l_hip_yaw: -0.201, l_hip_roll: 0.2795,
    l_hip_pitch: 0.6, l_knee: 0.6207, l_ankle_pitch: 0.0963, l_ankle_roll: -0.2318, r_hip_yaw: -0.2297, r_hip_roll: -0.108, r_hip_pitch: 0.2486, r_knee: 0.69, r_ankle_pitch: 0.5144, r_ankle_roll: 0.1568}
- beat: 10.75
  pose: {head_pan: -0.0816, head_tilt: -0.2015, l_shoulder_pitch: 0.4054, l_shoulder_roll: 0.0734, l_elbow: 2.1743, r_shoulder_pitch: 1.4347, r_shoulder_roll: 0.2, r_elbow: 1.1802, l_hip_yaw: -0.1867, l_hip_roll: 0.2763,
    l_hip_pitch: 0.6051, l_knee: 0.6145, l_ankle_pitch: 0.0919, l_ankle_roll: -0.2301, r_hip_yaw: -0.218, r_hip_roll: -0.1097, r_hip_pitch: 0.2624, r_knee: 0.6922, r_ankle_pitch: 0.5097, r_ankle_roll: 0.1572}
- beat: 10.875
  pose: {head_pan: -0.0801, head_tilt: -0.2031, l_shoulder_pitch: 0.4027, l_shoulder_roll: 0.0711, l_elbow: 2.1715, r_shoulder_pitch: 1.4348, r_shoulder_roll: 0.2, r_elbow: 1.1802, l_hip_yaw: -0.1748, l_hip_roll: 0.2742,
    l_hip_pitch: 0.6077, l_knee: 0.6116, l_ankle_pitch: 0.0904, l_ankle_roll: -0.2288, r_hip_yaw: -0.2076, r_hip_roll: -0.1107, r_hip_pitch: 0.2708, r_knee: 0.693, r_ankle_pitch: 0.5059, r_ankle_roll: 0.1574}
- beat: 11
  pose: {head_pan: -0.0787, head_tilt: -0.2044, l_shoulder_pitch: 0.401, l_shoulder_roll: 0.0689, l_elbow: 2.17, r_shoulder_pitch: 1.4362, r_shoulder_roll: 0.2, r_elbow: 1.1804, l_hip_yaw: -0.1661, l_hip_roll: 0.2719,
    l_hip_pitch: 0.6073, l_knee: 0.6119, l_ankle_pitch: 0.0916, l_ankle_roll: -0.2276, r_hip_yaw: -0.199, r_hip_roll: -0.1122, r_hip_pitch: 0.2732, r_knee: 0.6926, r_ankle_pitch: 0.5038, r_ankle_roll: 0.1579}
- beat: 11.125
  pose: {head_pan: -0.078, head_tilt: -0.2047, l_shoulder_pitch: 0.4012, l_shoulder_roll: 0.0673, l_elbow: 2.1695, r_shoulder_pitch: 1.4383, r_shoulder_roll: 0.2, r_elbow: 1.1806, l_hip_yaw: -0.1591, l_hip_roll: 0.2685,
    l_hip_pitch: 0.6047, l_knee: 0.614, l_ankle_pitch: 0.0947, l_ankle_roll: -0.2261, r_hip_yaw: -0.1914, r_hip_roll: -0.1151, r_hip_pitch: 0.272, r_knee: 0.6919, r_ankle_pitch: 0.5027, r_ankle_roll: 0.1588}
- beat: 11.25
  pose: {head_pan: -0.0782, head_tilt: -0.205, l_shoulder_pitch: 0.4025, l_shoulder_roll: 0.0669, l_elbow: 2.1698, r_shoulder_pitch: 1.4399, r_shoulder_roll: 0.2, r_elbow: 1.1807, l_hip_yaw: -0.1524, l_hip_roll: 0.264,
    l_hip_pitch: 0.6009, l_knee: 0.6169, l_ankle_pitch: 0.0986, l_ankle_roll: -0.2242, r_hip_yaw: -0.1836, r_hip_roll: -0.1191, r_hip_pitch: 0.2692, r_knee: 0.691, r_ankle_pitch: 0.5022, r_ankle_roll: 0.1601}
- beat: 11.375
  pose: {head_pan: -0.079, head_tilt: -0.2059, l_shoulder_pitch: 0.4039, l_shoulder_roll: 0.0682, l_elbow: 2.1705, r_shoulder_pitch: 1.4411, r_shoulder_roll: 0.2, r_elbow: 1.1805, l_hip_yaw: -0.145, l_hip_roll: 0.2591,
    l_hip_pitch: 0.5967, l_knee: 0.6199, l_ankle_pitch: 0.1028, l_ankle_roll: -0.2221, r_hip_yaw: -0.175, r_hip_roll: -0.1235, r_hip_pitch: 0.2664, r_knee: 0.6903, r_ankle_pitch: 0.5016, r_ankle_roll: 0.1616}
- beat: 11.5
  pose: {head_pan: -0.0803, head_tilt: -0.2072, l_shoulder_pitch: 0.4067, l_shoulder_roll: 0.0707, l_elbow: 2.1709, r_shoulder_pitch: 1.4428, r_shoulder_roll: 0.2, r_elbow: 1.18, l_hip_yaw: -0.137, l_hip_roll: 0.2542,
    l_hip_pitch: 0.5928, l_knee: 0.6224, l_ankle_pitch: 0.1067, l_ankle_roll: -0.22, r_hip_yaw: -0.166, r_hip_roll: -0.1278, r_hip_pitch: 0.2643, r_knee: 0.6898, r_ankle_pitch: 0.5008, r_ankle_roll: 0.163}
- beat: 11.625
  pose: {head_pan: -0.0815, head_tilt: -0.2082, l_shoulder_pitch: 0.412, l_shoulder_roll: 0.0722, l_elbow: 2.1705, r_shoulder_pitch: 1.4444, r_shoulder_roll: 0.2, r_elbow: 1.18, l_hip_yaw: -0.1295, l_hip_roll: 0.2496,
    l_hip_pitch: 0.5899, l_knee: 0.6241, l_ankle_pitch: 0.1096, l_ankle_roll: -0.2181, r_hip_yaw: -0.1579, r_hip_roll: -0.1319, r_hip_pitch: 0.2634, r_knee: 0.6896, r_ankle_pitch: 0.4999, r_ankle_roll: 0.1644}
- beat: 11.75
  pose: {head_pan: -0.0823, head_tilt: -0.2085, l_shoulder_pitch: 0.4186, l_shoulder_roll: 0.0714, l_elbow: 2.1702, r_shoulder_pitch: 1.4449, r_shoulder_roll: 0.2, r_elbow: 1.1812, l_hip_yaw: -0.1234, l_hip_roll: 0.2451,
    l_hip_pitch: 0.5884, l_knee: 0.6241, l_ankle_pitch: 0.1107, l_ankle_roll: -0.2163, r_hip_yaw: -0.1517, r_hip_roll: -0.136, r_hip_pitch: 0.2647, r_knee: 0.6901, r_ankle_pitch: 0.4989, r_ankle_roll: 0.1658}
- beat: 11.875
  pose: {head_pan: -0.0827, head_tilt: -0.2079, l_shoulder_pitch: 0.4236, l_shoulder_roll: 0.0684, l_elbow: 2.1704, r_shoulder_pitch: 1.4434, r_shoulder_roll: 0.2, r_elbow: 1.1843, l_hip_yaw: -0.119, l_hip_roll: 0.2408,
    l_hip_pitch: 0.5893, l_knee: 0.6219, l_ankle_pitch: 0.1094, l_ankle_roll: -0.2146, r_hip_yaw: -0.1479, r_hip_roll: -0.1399, r_hip_pitch: 0.269, r_knee: 0.6914, r_ankle_pitch: 0.4978, r_ankle_roll: 0.1672}
- beat: 12
  pose: {head_pan: -0.0834, head_tilt: -0.206, l_shoulder_pitch: 0.4253, l_shoulder_roll: 0.0654, l_elbow: 2.1711, r_shoulder_pitch: 1.4415, r_shoulder_roll: 0.2, r_elbow: 1.1876, l_hip_yaw: -0.116, l_hip_roll: 0.2372,
    l_hip_pitch: 0.5932, l_knee: 0.6169, l_ankle_pitch: 0.1051, l_ankle_roll: -0.2131, r_hip_yaw: -0.1467, r_hip_roll: -0.1431, r_hip_pitch: 0.2774, r_knee: 0.6936, r_ankle_pitch: 0.4962, r_ankle_roll: 0.1684}
- beat: 12.125
  pose: {head_pan: -0.0845, head_tilt: -0.2027, l_shoulder_pitch: 0.4262, l_shoulder_roll: 0.0645, l_elbow: 2.1696, r_shoulder_pitch: 1.4408, r_shoulder_roll: 0.2, r_elbow: 1.1882, l_hip_yaw: -0.116, l_hip_roll: 0.2355,
    l_hip_pitch: 0.6007, l_knee: 0.6088, l_ankle_pitch: 0.0972, l_ankle_roll: -0.2125, r_hip_yaw: -0.1495, r_hip_roll: -0.1446, r_hip_pitch: 0.2901, r_knee: 0.697, r_ankle_pitch: 0.4944, r_ankle_roll: 0.169}
- beat: 12.25
  pose: {head_pan: -0.0859, head_tilt: -0.1994, l_shoulder_pitch: 0.4289, l_shoulder_roll: 0.0652, l_elbow: 2.165, r_shoulder_pitch: 1.4416, r_shoulder_roll: 0.2, r_elbow: 1.1859, l_hip_yaw: -0.1198, l_hip_roll: 0.2359,
    l_hip_pitch: 0.6099, l_knee: 0.5993, l_ankle_pitch: 0.0873, l_ankle_roll: -0.2129, r_hip_yaw: -0.1566, r_hip_roll: -0.1442, r_hip_pitch: 0.3042, r_knee: 0.7011, r_ankle_pitch: 0.4931, r_ankle_roll: 0.1689}
- beat: 12.375
  pose: {head_pan: -0.0867, head_tilt: -0.1972, l_shoulder_pitch: 0.4312, l_shoulder_roll: 0.0662, l_elbow: 2.1599, r_shoulder_pitch: 1.4435, r_shoulder_roll: 0.2, r_elbow: 1.1824, l_hip_yaw: -0.1271, l_hip_roll: 0.2374,
    l_hip_pitch: 0.6183, l_knee: 0.5908, l_ankle_pitch: 0.0779, l_ankle_roll: -0.2137, r_hip_yaw: -0.1668, r_hip_roll: -0.1429, r_hip_pitch: 0.3156, r_knee: 0.7052, r_ankle_pitch: 0.4931, r_ankle_roll: 0.1686}
- beat: 12.5
  pose: {head_pan: -0.0868, head_tilt: -0.1965, l_shoulder_pitch: 0.4304, l_shoulder_roll: 0.0671, l_elbow: 2.1569, r_shoulder_pitch: 1.445, r_shoulder_roll: 0.2, r_elbow: 1.1799, l_hip_yaw: -0.1358, l_hip_roll: 0.239,
    l_hip_pitch: 0.6231, l_knee: 0.5857, l_ankle_pitch: 0.0719, l_ankle_roll: -0.2147, r_hip_yaw: -0.177, r_hip_roll: -0.1417, r_hip_pitch: 0.321, r_knee: 0.7081, r_ankle_pitch: 0.4945, r_ankle_roll: 0.1683}
- beat: 12.625
  pose: {head_pan: -0.0865, head_tilt: -0.1976, l_shoulder_pitch: 0.4275, l_shoulder_roll: 0.0693, l_elbow: 2.156, r_shoulder_pitch: 1.4446, r_shoulder_roll: 0.2, r_elbow: 1.18, l_hip_yaw: -0.1459, l_hip_roll: 0.2419,
    l_hip_pitch: 0.622, l_knee: 0.587, l_ankle_pitch: 0.0721, l_ankle_roll: -0.2161, r_hip_yaw: -0.1863, r_hip_roll: -0.1397, r_hip_pitch: 0.3156, r_knee: 0.7081, r_ankle_pitch: 0.4975, r_ankle_roll: 0.1676}
- beat: 12.75
  pose: {head_pan: -0.0863, head_tilt: -0.199, l_shoulder_pitch: 0.4249, l_shoulder_roll: 0.0726, l_elbow: 2.1558, r_shoulder_pitch: 1.4432, r_shoulder_roll: 0.2, r_elbow: 1.1813, l_hip_yaw: -0.1573, l_hip_roll: 0.2462,
    l_hip_pitch: 0.6167, l_knee: 0.5931, l_ankle_pitch: 0.0768, l_ankle_roll: -0.2181, r_hip_yaw: -0.1952, r_hip_roll: -0.1365, r_hip_pitch: 0.3021, r_knee: 0.7056, r_ankle_pitch: 0.5017, r_ankle_roll: 0.1665}
- beat: 12.875
  pose: {head_pan: -0.0862, head_tilt: -0.2003, l_shoulder_pitch: 0.4233, l_shoulder_roll: 0.0751, l_elbow: 2.1552, r_shoulder_pitch: 1.4417, r_shoulder_roll: 0.2, r_elbow: 1.1819, l_hip_yaw: -0.17, l_hip_roll: 0.2519,
    l_hip_pitch: 0.6081, l_knee: 0.6035, l_ankle_pitch: 0.0852, l_ankle_roll: -0.2206, r_hip_yaw: -0.2041, r_hip_roll: -0.1322, r_hip_pitch: 0.2821, r_knee: 0.7011, r_ankle_pitch: 0.5068, r_ankle_roll: 0.165}
- beat: 13
  pose: {head_pan: -0.0864, head_tilt: -0.2013, l_shoulder_pitch: 0.4239, l_shoulder_roll: 0.076, l_elbow: 2.1541, r_shoulder_pitch: 1.4409, r_shoulder_roll: 0.2, r_elbow: 1.182, l_hip_yaw: -0.1838, l_hip_roll: 0.2587,
    l_hip_pitch: 0.5988, l_knee: 0.6153, l_ankle_pitch: 0.0947, l_ankle_roll: -0.2236, r_hip_yaw: -0.2135, r_hip_roll: -0.127, r_hip_pitch: 0.26, r_knee: 0.6957, r_ankle_pitch: 0.512, r_ankle_roll: 0.1632}
- beat: 13.125
  pose: {head_pan: -0.0867, head_tilt: -0.2018, l_shoulder_pitch: 0.427, l_shoulder_roll: 0.0766, l_elbow: 2.1526, r_shoulder_pitch: 1.4408, r_shoulder_roll: 0.2, r_elbow: 1.1819, l_hip_yaw: -0.1985, l_hip_roll: 0.2657,
    l_hip_pitch: 0.5905, l_knee: 0.6266, l_ankle_pitch: 0.1035, l_ankle_roll: -0.2267, r_hip_yaw: -0.2241, r_hip_roll: -0.1216, r_hip_pitch: 0.2389, r_knee: 0.6906, r_ankle_pitch: 0.5172, r_ankle_roll: 0.1614}
- beat: 13.25
  pose: {head_pan: -0.0869, head_tilt: -0.2022, l_shoulder_pitch: 0.43, l_shoulder_roll: 0.0784, l_elbow: 2.1515, r_shoulder_pitch: 1.4414, r_shoulder_roll: 0.2, r_elbow: 1.1816, l_hip_yaw: -0.2135, l_hip_roll: 0.2716,
    l_hip_pitch: 0.5835, l_knee: 0.6365, l_ankle_pitch: 0.1108, l_ankle_roll: -0.2296, r_hip_yaw: -0.2356, r_hip_roll: -0.1173, r_hip_pitch: 0.2201, r_knee: 0.6863, r_ankle_pitch: 0.5222, r_ankle_roll: 0.16}
- beat: 13.375
  pose: {head_pan: -0.0871, head_tilt: -0.2025, l_shoulder_pitch: 0.4327, l_shoulder_roll: 0.082, l_elbow: 2.1509, r_shoulder_pitch: 1.443, r_shoulder_roll: 0.2, r_elbow: 1.1815, l_hip_yaw: -0.2281, l_hip_roll: 0.2756,
    l_hip_pitch: 0.5781, l_knee: 0.6441, l_ankle_pitch: 0.1162, l_ankle_roll: -0.2317, r_hip_yaw: -0.2473, r_hip_roll: -0.115, r_hip_pitch: 0.2048, r_knee: 0.6831, r_ankle_pitch: 0.5269, r_ankle_roll: 0.1593}
- beat: 13.5
  pose: {head_pan: -0.0872, head_tilt: -0.2022, l_shoulder_pitch: 0.4376, l_shoulder_roll: 0.0871, l_elbow: 2.1499, r_shoulder_pitch: 1.4468, r_shoulder_roll: 0.2, r_elbow: 1.1808, l_hip_yaw: -0.241, l_hip_roll: 0.2777,
    l_hip_pitch: 0.5745, l_knee: 0.6491, l_ankle_pitch: 0.1194, l_ankle_roll: -0.2331, r_hip_yaw: -0.2582, r_hip_roll: -0.1142, r_hip_pitch: 0.1937, r_knee: 0.6813, r_ankle_pitch: 0.5309, r_ankle_roll: 0.1592}
- beat: 13.625
  pose: {head_pan: -0.0866, head_tilt: -0.2009, l_shoulder_pitch: 0.4484, l_shoulder_roll: 0.0934, l_elbow: 2.1454, r_shoulder_pitch: 1.4527, r_shoulder_roll: 0.2, r_elbow: 1.1784, l_hip_yaw: -0.2499, l_hip_roll: 0.278,
    l_hip_pitch: 0.5733, l_knee: 0.6503, l_ankle_pitch: 0.1195, l_ankle_roll: -0.2338, r_hip_yaw: -0.2663, r_hip_roll: -0.1149, r_hip_pitch: 0.189, r_knee: 0.6813, r_ankle_pitch: 0.5334, r_ankle_roll: 0.1595}
- beat: 13.75
  pose: {head_pan: -0.0841, head_tilt: -0.1991, l_shoulder_pitch: 0.4663, l_shoulder_roll: 0.0999, l_elbow: 2.1339, r_shoulder_pitch: 1.4586, r_shoulder_roll: 0.2, r_elbow: 1.1737, l_hip_yaw: -0.2515, l_hip_roll: 0.2763,
    l_hip_pitch: 0.5748, l_knee: 0.647, l_ankle_pitch: 0.1165, l_ankle_roll: -0.2334, r_hip_yaw: -0.2686, r_hip_roll: -0.1167, r_hip_pitch: 0.1924, r_knee: 0.6832, r_ankle_pitch: 0.5337, r_ankle_roll: 0.16}
- beat: 13.875
  pose: {head_pan: -0.0794, head_tilt: -0.1976, l_shoulder_pitch: 0.4883, l_shoulder_roll: 0.1042, l_elbow: 2.1134, r_shoulder_pitch: 1.462, r_shoulder_roll: 0.2, r_elbow: 1.1668, l_hip_yaw: -0.241, l_hip_roll: 0.2726,
    l_hip_pitch: 0.5783, l_knee: 0.6404, l_ankle_pitch: 0.1118, l_ankle_roll: -0.2317, r_hip_yaw: -0.2601, r_hip_roll: -0.1192, r_hip_pitch: 0.2042, r_knee: 0.6866, r_ankle_pitch: 0.5305, r_ankle_roll: 0.1606}
- beat: 14
  pose: {head_pan: -0.0734, head_tilt: -0.197, l_shoulder_pitch: 0.5103, l_shoulder_roll: 0.1061, l_elbow: 2.0843, r_shoulder_pitch: 1.4633, r_shoulder_roll: 0.2, r_elbow: 1.1574, l_hip_yaw: -0.2148, l_hip_roll: 0.2684,
    l_hip_pitch: 0.5826, l_knee: 0.6332, l_ankle_pitch: 0.1079, l_ankle_roll: -0.2291, r_hip_yaw: -0.2367, r_hip_roll: -0.1209, r_hip_pitch: 0.2223, r_knee: 0.6895, r_ankle_pitch: 0.5229, r_ankle_roll: 0.1607}
- beat: 14.125
  pose: {head_pan: -0.0686, head_tilt: -0.1977, l_shoulder_pitch: 0.5303, l_shoulder_roll: 0.1078, l_elbow: 2.0481, r_shoulder_pitch: 1.4646, r_shoulder_roll: 0.2, r_elbow: 1.1433, l_hip_yaw: -0.1728, l_hip_roll: 0.2658,
    l_hip_pitch: 0.5863, l_knee: 0.6286, l_ankle_pitch: 0.1076, l_ankle_roll: -0.2266, r_hip_yaw: -0.1976, r_hip_roll: -0.1198, r_hip_pitch: 0.2426, r_knee: 0.6901, r_ankle_pitch: 0.5109, r_ankle_roll: 0.1598}
- beat: 14.25
  pose: {head_pan: -0.0678, head_tilt: -0.2013, l_shoulder_pitch: 0.545, l_shoulder_roll: 0.1121, l_elbow: 2.0081, r_shoulder_pitch: 1.4653, r_shoulder_roll: 0.2, r_elbow: 1.1223, l_hip_yaw: -0.1147, l_hip_roll: 0.2664,
    l_hip_pitch: 0.5873, l_knee: 0.6299, l_ankle_pitch: 0.1139, l_ankle_roll: -0.225, r_hip_yaw: -0.1414, r_hip_roll: -0.1155, r_hip_pitch: 0.2613, r_knee: 0.6867, r_ankle_pitch: 0.4946, r_ankle_roll: 0.1578}
- beat: 14.375
  pose: {head_pan: -0.0712, head_tilt: -0.2092, l_shoulder_pitch: 0.5515, l_shoulder_roll: 0.1194, l_elbow: 1.971, r_shoulder_pitch: 1.466, r_shoulder_roll: 0.2, r_elbow: 1.0962, l_hip_yaw: -0.044, l_hip_roll: 0.2682,
    l_hip_pitch: 0.5837, l_knee: 0.6382, l_ankle_pitch: 0.1278, l_ankle_roll: -0.2238, r_hip_yaw: -0.0713, r_hip_roll: -0.1108, r_hip_pitch: 0.2752, r_knee: 0.6803, r_ankle_pitch: 0.4762, r_ankle_roll: 0.1563}
- beat: 14.5
  pose: {head_pan: -0.0762, head_tilt: -0.2198, l_shoulder_pitch: 0.5553, l_shoulder_roll: 0.1251, l_elbow: 1.9399, r_shoulder_pitch: 1.4704, r_shoulder_roll: 0.2, r_elbow: 1.0694, l_hip_yaw: 0.0352, l_hip_roll: 0.2661,
    l_hip_pitch: 0.5736, l_knee: 0.6509, l_ankle_pitch: 0.1481, l_ankle_roll: -0.2214, r_hip_yaw: 0.0089, r_hip_roll: -0.1121, r_hip_pitch: 0.2836, r_knee: 0.6731, r_ankle_pitch: 0.4581, r_ankle_roll: 0.1576}
- beat: 14.625
  pose: {head_pan: -0.0793, head_tilt: -0.2281, l_shoulder_pitch: 0.5675, l_shoulder_roll: 0.1245, l_elbow: 1.9121, r_shoulder_pitch: 1.4768, r_shoulder_roll: 0.2, r_elbow: 1.0485, l_hip_yaw: 0.115, l_hip_roll: 0.2566,
    l_hip_pitch: 0.559, l_knee: 0.6624, l_ankle_pitch: 0.1693, l_ankle_roll: -0.2168, r_hip_yaw: 0.0904, r_hip_roll: -0.1226, r_hip_pitch: 0.2898, r_knee: 0.6675, r_ankle_pitch: 0.4418, r_ankle_roll: 0.1631}
- beat: 14.75
  pose: {head_pan: -0.08, head_tilt: -0.2302, l_shoulder_pitch: 0.5922, l_shoulder_roll: 0.1194, l_elbow: 1.8841, r_shoulder_pitch: 1.4808, r_shoulder_roll: 0.2, r_elbow: 1.0366, l_hip_yaw: 0.1914, l_hip_roll: 0.239,
    l_hip_pitch: 0.5421, l_knee: 0.6699, l_ankle_pitch: 0.1884, l_ankle_roll: -0.2099, r_hip_yaw: 0.1686, r_hip_roll: -0.1434, r_hip_pitch: 0.2959, r_knee: 0.6645, r_ankle_pitch: 0.428, r_ankle_roll: 0.1732}
- beat: 14.875
  pose: {head_pan: -0.0794, head_tilt: -0.2275, l_shoulder_pitch: 0.6224, l_shoulder_roll: 0.1152, l_elbow: 1.8521, r_shoulder_pitch: 1.4842, r_shoulder_roll: 0.2, r_elbow: 1.0258, l_hip_yaw: 0.2644, l_hip_roll: 0.2179,
    l_hip_pitch: 0.5255, l_knee: 0.6748, l_ankle_pitch: 0.2053, l_ankle_roll: -0.2024, r_hip_yaw: 0.2429, r_hip_roll: -0.1695, r_hip_pitch: 0.3029, r_knee: 0.663, r_ankle_pitch: 0.4156, r_ankle_roll: 0.1856}
- beat: 15
  pose: {head_pan: -0.0782, head_tilt: -0.2209, l_shoulder_pitch: 0.6563, l_shoulder_roll: 0.1114, l_elbow: 1.8104, r_shoulder_pitch: 1.4917, r_shoulder_roll: 0.1999, r_elbow: 1.0087, l_hip_yaw: 0.3311,
    l_hip_roll: 0.197, l_hip_pitch: 0.5106, l_knee: 0.678, l_ankle_pitch: 0.2197, l_ankle_roll: -0.1955, r_hip_yaw: 0.3106, r_hip_roll: -0.1968, r_hip_pitch: 0.3099, r_knee: 0.6619, r_ankle_pitch: 0.4044,
    r_ankle_roll: 0.1988}
- beat: 15.125
  pose: {head_pan: -0.0774, head_tilt: -0.213, l_shoulder_pitch: 0.6918, l_shoulder_roll: 0.1054, l_elbow: 1.7618, r_shoulder_pitch: 1.5004, r_shoulder_roll: 0.1993, r_elbow: 0.9888, l_hip_yaw: 0.3902,
    l_hip_roll: 0.1804, l_hip_pitch: 0.4975, l_knee: 0.6813, l_ankle_pitch: 0.2327, l_ankle_roll: -0.1903, r_hip_yaw: 0.3706, r_hip_roll: -0.2203, r_hip_pitch: 0.3151, r_knee: 0.6604, r_ankle_pitch: 0.3946,
    r_ankle_roll: 0.2108}
- beat: 15.25
  pose: {head_pan: -0.0775, head_tilt: -0.2046, l_shoulder_pitch: 0.7259, l_shoulder_roll: 0.0986, l_elbow: 1.7115, r_shoulder_pitch: 1.5031, r_shoulder_roll: 0.1936, r_elbow: 0.9773, l_hip_yaw: 0.438,
    l_hip_roll: 0.1732, l_hip_pitch: 0.4879, l_knee: 0.6859, l_ankle_pitch: 0.2441, l_ankle_roll: -0.1886, r_hip_yaw: 0.4193, r_hip_roll: -0.2341, r_hip_pitch: 0.3181, r_knee: 0.6578, r_ankle_pitch: 0.3863,
    r_ankle_roll: 0.2192}
- beat: 15.375
  pose: {head_pan: -0.0789, head_tilt: -0.1955, l_shoulder_pitch: 0.7571, l_shoulder_roll: 0.0941, l_elbow: 1.6658, r_shoulder_pitch: 1.4972, r_shoulder_roll: 0.1766, r_elbow: 0.9814, l_hip_yaw: 0.4745,
    l_hip_roll: 0.176, l_hip_pitch: 0.4837, l_knee: 0.6914, l_ankle_pitch: 0.2529, l_ankle_roll: -0.1901, r_hip_yaw: 0.4558, r_hip_roll: -0.2367, r_hip_pitch: 0.3207, r_knee: 0.6532, r_ankle_pitch: 0.3784,
    r_ankle_roll: 0.2231}
- beat: 15.5
  pose: {head_pan: -0.0825, head_tilt: -0.187, l_shoulder_pitch: 0.7832, l_shoulder_roll: 0.0916, l_elbow: 1.6307, r_shoulder_pitch: 1.4847, r_shoulder_roll: 0.1471, r_elbow: 1.0004, l_hip_yaw: 0.4971,
    l_hip_roll: 0.1901, l_hip_pitch: 0.489, l_knee: 0.6973, l_ankle_pitch: 0.2574, l_ankle_roll: -0.1952, r_hip_yaw: 0.4767, r_hip_roll: -0.2259, r_hip_pitch: 0.3255, r_knee: 0.6455, r_ankle_pitch: 0.3694,
    r_ankle_roll: 0.2213}
- beat: 15.625
  pose: {head_pan: -0.0871, head_tilt: -0.1817, l_shoulder_pitch: 0.8002, l_shoulder_roll: 0.0892, l_elbow: 1.6081, r_shoulder_pitch: 1.4706, r_shoulder_roll: 0.1207, r_elbow: 1.0197, l_hip_yaw: 0.5089,
    l_hip_roll: 0.212, l_hip_pitch: 0.5029, l_knee: 0.7029, l_ankle_pitch: 0.2574, l_ankle_roll: -0.2029, r_hip_yaw: 0.4851, r_hip_roll: -0.2054, r_hip_pitch: 0.3337, r_knee: 0.6353, r_ankle_pitch: 0.3589,
    r_ankle_roll: 0.2152}
- beat: 15.75
  pose: {head_pan: -0.0905, head_tilt: -0.1805, l_shoulder_pitch: 0.8035, l_shoulder_roll: 0.0885, l_elbow: 1.6014, r_shoulder_pitch: 1.46, r_shoulder_roll: 0.1129, r_elbow: 1.0269, l_hip_yaw: 0.5142, l_hip_roll: 0.2357,
    l_hip_pitch: 0.5215, l_knee: 0.7069, l_ankle_pitch: 0.2541, l_ankle_roll: -0.2115, r_hip_yaw: 0.4859, r_hip_roll: -0.1819, r_hip_pitch: 0.3445, r_knee: 0.6248, r_ankle_pitch: 0.348, r_ankle_roll: 0.2071}
- beat: 15.875
  pose: {head_pan: -0.0929, head_tilt: -0.1811, l_shoulder_pitch: 0.7965, l_shoulder_roll: 0.0923, l_elbow: 1.6094, r_shoulder_pitch: 1.456, r_shoulder_roll: 0.1217, r_elbow: 1.0247, l_hip_yaw: 0.5173,
    l_hip_roll: 0.2553, l_hip_pitch: 0.5401, l_knee: 0.7091, l_ankle_pitch: 0.2491, l_ankle_roll: -0.2189, r_hip_yaw: 0.4843, r_hip_roll: -0.1621, r_hip_pitch: 0.3562, r_knee: 0.6157, r_ankle_pitch: 0.338,
    r_ankle_roll: 0.1998}
- beat: 16
  pose: {head_pan: -0.095, head_tilt: -0.1816, l_shoulder_pitch: 0.7884, l_shoulder_roll: 0.0993, l_elbow: 1.6237, r_shoulder_pitch: 1.4565, r_shoulder_roll: 0.1351, r_elbow: 1.0224, l_hip_yaw: 0.5194,
    l_hip_roll: 0.2672, l_hip_pitch: 0.5555, l_knee: 0.7098, l_ankle_pitch: 0.2442, l_ankle_roll: -0.2237, r_hip_yaw: 0.4825, r_hip_roll: -0.1499, r_hip_pitch: 0.3666, r_knee: 0.6089, r_ankle_pitch: 0.33,
    r_ankle_roll: 0.195}
