# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_141_144
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 141-144, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0107, head_tilt: -0.127, l_shoulder_pitch: 1.0921, l_shoulder_roll: 0.1006, l_elbow: 0.4915, r_shoulder_pitch: -0.108, r_shoulder_roll: -0.4088, r_elbow: 1.2395, l_hip_yaw: 0.4976,
    l_hip_roll: 0.1038, l_hip_pitch: 0.0605, l_knee: 0.6601, l_ankle_pitch: 0.6261, l_ankle_roll: -0.1358, r_hip_yaw: 0.4886, r_hip_roll: -0.2327, r_hip_pitch: 0.635, r_knee: 0.6691, r_ankle_pitch: 0.0612,
    r_ankle_roll: 0.2007}
- beat: 0.125
  pose: {head_pan: 0.0067, head_tilt: -0.1273, l_shoulder_pitch: 1.0931, l_shoulder_roll: 0.1011, l_elbow: 0.4886, r_shoulder_pitch: -0.0998, r_shoulder_roll: -0.4076, r_elbow: 1.2327, l_hip_yaw: 0.4846,
    l_hip_roll: 0.101, l_hip_pitch: 0.0664, l_knee: 0.6614, l_ankle_pitch: 0.6233, l_ankle_roll: -0.1341, r_hip_yaw: 0.475, r_hip_roll: -0.2329, r_hip_pitch: 0.6349, r_knee: 0.6671, r_ankle_pitch: 0.0611,
    r_ankle_roll: 0.1999}
- beat: 0.25
  pose: {head_pan: -0.0007, head_tilt: -0.128, l_shoulder_pitch: 1.0946, l_shoulder_roll: 0.1022, l_elbow: 0.4844, r_shoulder_pitch: -0.0857, r_shoulder_roll: -0.4068, r_elbow: 1.2192, l_hip_yaw: 0.4598,
    l_hip_roll: 0.096, l_hip_pitch: 0.0772, l_knee: 0.6637, l_ankle_pitch: 0.6181, l_ankle_roll: -0.131, r_hip_yaw: 0.4493, r_hip_roll: -0.2333, r_hip_pitch: 0.6346, r_knee: 0.6636, r_ankle_pitch: 0.0613,
    r_ankle_roll: 0.1984}
- beat: 0.375
  pose: {head_pan: -0.0138, head_tilt: -0.1307, l_shoulder_pitch: 1.099, l_shoulder_roll: 0.1044, l_elbow: 0.4826, r_shoulder_pitch: -0.0689, r_shoulder_roll: -0.41, r_elbow: 1.2037, l_hip_yaw: 0.4146,
    l_hip_roll: 0.0874, l_hip_pitch: 0.0989, l_knee: 0.6678, l_ankle_pitch: 0.6078, l_ankle_roll: -0.1258, r_hip_yaw: 0.402, r_hip_roll: -0.2339, r_hip_pitch: 0.6354, r_knee: 0.6563, r_ankle_pitch: 0.0608,
    r_ankle_roll: 0.1957}
- beat: 0.5
  pose: {head_pan: -0.0312, head_tilt: -0.1379, l_shoulder_pitch: 1.1094, l_shoulder_roll: 0.1087, l_elbow: 0.4835, r_shoulder_pitch: -0.059, r_shoulder_roll: -0.4211, r_elbow: 1.2062, l_hip_yaw: 0.3547,
    l_hip_roll: 0.0765, l_hip_pitch: 0.1335, l_knee: 0.6741, l_ankle_pitch: 0.5928, l_ankle_roll: -0.1195, r_hip_yaw: 0.3383, r_hip_roll: -0.2351, r_hip_pitch: 0.6397, r_knee: 0.6433, r_ankle_pitch: 0.0572,
    r_ankle_roll: 0.1926}
- beat: 0.625
  pose: {head_pan: -0.0465, head_tilt: -0.1486, l_shoulder_pitch: 1.1199, l_shoulder_roll: 0.1136, l_elbow: 0.4844, r_shoulder_pitch: -0.0546, r_shoulder_roll: -0.4344, r_elbow: 1.2175, l_hip_yaw: 0.2969,
    l_hip_roll: 0.0642, l_hip_pitch: 0.1677, l_knee: 0.6777, l_ankle_pitch: 0.5763, l_ankle_roll: -0.1133, r_hip_yaw: 0.2765, r_hip_roll: -0.2396, r_hip_pitch: 0.6465, r_knee: 0.6323, r_ankle_pitch: 0.054,
    r_ankle_roll: 0.1911}
- beat: 0.75
  pose: {head_pan: -0.0546, head_tilt: -0.1564, l_shoulder_pitch: 1.1217, l_shoulder_roll: 0.1131, l_elbow: 0.4878, r_shoulder_pitch: -0.054, r_shoulder_roll: -0.44, r_elbow: 1.2261, l_hip_yaw: 0.2496,
    l_hip_roll: 0.0537, l_hip_pitch: 0.1885, l_knee: 0.6762, l_ankle_pitch: 0.5622, l_ankle_roll: -0.1084, r_hip_yaw: 0.227, r_hip_roll: -0.2448, r_hip_pitch: 0.6503, r_knee: 0.6298, r_ankle_pitch: 0.0562,
    r_ankle_roll: 0.1908}
- beat: 0.875
  pose: {head_pan: -0.0572, head_tilt: -0.1595, l_shoulder_pitch: 1.1194, l_shoulder_roll: 0.1111, l_elbow: 0.4903, r_shoulder_pitch: -0.0512, r_shoulder_roll: -0.4398, r_elbow: 1.23, l_hip_yaw: 0.2179,
    l_hip_roll: 0.0482, l_hip_pitch: 0.1977, l_knee: 0.6735, l_ankle_pitch: 0.5532, l_ankle_roll: -0.106, r_hip_yaw: 0.1946, r_hip_roll: -0.2473, r_hip_pitch: 0.6507, r_knee: 0.6316, r_ankle_pitch: 0.0606,
    r_ankle_roll: 0.1904}
- beat: 1
  pose: {head_pan: -0.058, head_tilt: -0.1607, l_shoulder_pitch: 1.1174, l_shoulder_roll: 0.1103, l_elbow: 0.4915, r_shoulder_pitch: -0.0473, r_shoulder_roll: -0.4385, r_elbow: 1.2314, l_hip_yaw: 0.199,
    l_hip_roll: 0.0459, l_hip_pitch: 0.2019, l_knee: 0.6716, l_ankle_pitch: 0.548, l_ankle_roll: -0.1049, r_hip_yaw: 0.1755, r_hip_roll: -0.248, r_hip_pitch: 0.6501, r_knee: 0.6335, r_ankle_pitch: 0.064,
    r_ankle_roll: 0.1899}
- beat: 1.125
  pose: {head_pan: -0.0582, head_tilt: -0.1614, l_shoulder_pitch: 1.1153, l_shoulder_roll: 0.1111, l_elbow: 0.4917, r_shoulder_pitch: -0.0407, r_shoulder_roll: -0.436, r_elbow: 1.2317, l_hip_yaw: 0.1806,
    l_hip_roll: 0.0446, l_hip_pitch: 0.2048, l_knee: 0.6698, l_ankle_pitch: 0.5433, l_ankle_roll: -0.1043, r_hip_yaw: 0.1573, r_hip_roll: -0.2479, r_hip_pitch: 0.6488, r_knee: 0.636, r_ankle_pitch: 0.068,
    r_ankle_roll: 0.1892}
- beat: 1.25
  pose: {head_pan: -0.058, head_tilt: -0.162, l_shoulder_pitch: 1.1121, l_shoulder_roll: 0.1156, l_elbow: 0.4898, r_shoulder_pitch: -0.0263, r_shoulder_roll: -0.43, r_elbow: 1.2315, l_hip_yaw: 0.1514, l_hip_roll: 0.0443,
    l_hip_pitch: 0.2078, l_knee: 0.6669, l_ankle_pitch: 0.5363, l_ankle_roll: -0.104, r_hip_yaw: 0.1286, r_hip_roll: -0.2462, r_hip_pitch: 0.6453, r_knee: 0.6409, r_ankle_pitch: 0.0752, r_ankle_roll: 0.1874}
- beat: 1.375
  pose: {head_pan: -0.057, head_tilt: -0.1615, l_shoulder_pitch: 1.1105, l_shoulder_roll: 0.131, l_elbow: 0.4816, r_shoulder_pitch: -0.0019, r_shoulder_roll: -0.4165, r_elbow: 1.2332, l_hip_yaw: 0.1133,
    l_hip_roll: 0.0488, l_hip_pitch: 0.2084, l_knee: 0.6637, l_ankle_pitch: 0.5287, l_ankle_roll: -0.1059, r_hip_yaw: 0.0918, r_hip_roll: -0.2396, r_hip_pitch: 0.6375, r_knee: 0.6488, r_ankle_pitch: 0.0866,
    r_ankle_roll: 0.1834}
- beat: 1.5
  pose: {head_pan: -0.0568, head_tilt: -0.1596, l_shoulder_pitch: 1.1133, l_shoulder_roll: 0.1542, l_elbow: 0.4753, r_shoulder_pitch: 0.0142, r_shoulder_roll: -0.4006, r_elbow: 1.24, l_hip_yaw: 0.0798,
    l_hip_roll: 0.0581, l_hip_pitch: 0.2067, l_knee: 0.6621, l_ankle_pitch: 0.5235, l_ankle_roll: -0.1097, r_hip_yaw: 0.06, r_hip_roll: -0.2289, r_hip_pitch: 0.628, r_knee: 0.656, r_ankle_pitch: 0.0979,
    r_ankle_roll: 0.1779}
- beat: 1.625
  pose: {head_pan: -0.058, head_tilt: -0.1581, l_shoulder_pitch: 1.118, l_shoulder_roll: 0.1678, l_elbow: 0.4777, r_shoulder_pitch: 0.0107, r_shoulder_roll: -0.3928, r_elbow: 1.244, l_hip_yaw: 0.0604, l_hip_roll: 0.0658,
    l_hip_pitch: 0.2063, l_knee: 0.6619, l_ankle_pitch: 0.5211, l_ankle_roll: -0.1128, r_hip_yaw: 0.0415, r_hip_roll: -0.2205, r_hip_pitch: 0.622, r_knee: 0.6592, r_ankle_pitch: 0.1042, r_ankle_roll: 0.174}
- beat: 1.75
  pose: {head_pan: -0.0593, head_tilt: -0.1576, l_shoulder_pitch: 1.1215, l_shoulder_roll: 0.1695, l_elbow: 0.4836, r_shoulder_pitch: 0.0023, r_shoulder_roll: -0.3919, r_elbow: 1.2448, l_hip_yaw: 0.0521,
    l_hip_roll: 0.0699, l_hip_pitch: 0.2075, l_knee: 0.6625, l_ankle_pitch: 0.5201, l_ankle_roll: -0.1143, r_hip_yaw: 0.0332, r_hip_roll: -0.2161, r_hip_pitch: 0.6198, r_knee: 0.6594, r_ankle_pitch: 0.106,
    r_ankle_roll: 0.1722}
- beat: 1.875
  pose: {head_pan: -0.06, head_tilt: -0.1577, l_shoulder_pitch: 1.1238, l_shoulder_roll: 0.168, l_elbow: 0.4882, r_shoulder_pitch: -0.0015, r_shoulder_roll: -0.3933, r_elbow: 1.2451, l_hip_yaw: 0.048, l_hip_roll: 0.0716,
    l_hip_pitch: 0.2086, l_knee: 0.6629, l_ankle_pitch: 0.5195, l_ankle_roll: -0.1149, r_hip_yaw: 0.0291, r_hip_roll: -0.2141, r_hip_pitch: 0.619, r_knee: 0.659, r_ankle_pitch: 0.1066, r_ankle_roll: 0.1715}
- beat: 2
  pose: {head_pan: -0.0603, head_tilt: -0.158, l_shoulder_pitch: 1.1252, l_shoulder_roll: 0.1665, l_elbow: 0.4907, r_shoulder_pitch: -0.0019, r_shoulder_roll: -0.3947, r_elbow: 1.2449, l_hip_yaw: 0.0456,
    l_hip_roll: 0.0724, l_hip_pitch: 0.2094, l_knee: 0.6631, l_ankle_pitch: 0.5191, l_ankle_roll: -0.1151, r_hip_yaw: 0.0268, r_hip_roll: -0.2133, r_hip_pitch: 0.6186, r_knee: 0.6588, r_ankle_pitch: 0.1069,
    r_ankle_roll: 0.1712}
- beat: 2.125
  pose: {head_pan: -0.0604, head_tilt: -0.1583, l_shoulder_pitch: 1.1268, l_shoulder_roll: 0.1649, l_elbow: 0.4929, r_shoulder_pitch: -0.0011, r_shoulder_roll: -0.3961, r_elbow: 1.2442, l_hip_yaw: 0.0432,
    l_hip_roll: 0.0731, l_hip_pitch: 0.2101, l_knee: 0.6634, l_ankle_pitch: 0.5187, l_ankle_roll: -0.1153, r_hip_yaw: 0.0243, r_hip_roll: -0.2125, r_hip_pitch: 0.6182, r_knee: 0.6586, r_ankle_pitch: 0.1071,
    r_ankle_roll: 0.1709}
- beat: 2.25
  pose: {head_pan: -0.0606, head_tilt: -0.159, l_shoulder_pitch: 1.1297, l_shoulder_roll: 0.1628, l_elbow: 0.4954, r_shoulder_pitch: 0.0037, r_shoulder_roll: -0.3982, r_elbow: 1.242, l_hip_yaw: 0.039, l_hip_roll: 0.074,
    l_hip_pitch: 0.2116, l_knee: 0.6638, l_ankle_pitch: 0.5178, l_ankle_roll: -0.1155, r_hip_yaw: 0.02, r_hip_roll: -0.2115, r_hip_pitch: 0.6177, r_knee: 0.6582, r_ankle_pitch: 0.1074, r_ankle_roll: 0.1706}
- beat: 2.375
  pose: {head_pan: -0.06, head_tilt: -0.1604, l_shoulder_pitch: 1.1341, l_shoulder_roll: 0.1639, l_elbow: 0.4974, r_shoulder_pitch: 0.0192, r_shoulder_roll: -0.4003, r_elbow: 1.2369, l_hip_yaw: 0.0332,
    l_hip_roll: 0.0733, l_hip_pitch: 0.2149, l_knee: 0.6638, l_ankle_pitch: 0.5157, l_ankle_roll: -0.1153, r_hip_yaw: 0.0139, r_hip_roll: -0.2121, r_hip_pitch: 0.6185, r_knee: 0.6574, r_ankle_pitch: 0.107,
    r_ankle_roll: 0.1707}
- beat: 2.5
  pose: {head_pan: -0.0591, head_tilt: -0.1629, l_shoulder_pitch: 1.1359, l_shoulder_roll: 0.1777, l_elbow: 0.4954, r_shoulder_pitch: 0.0415, r_shoulder_roll: -0.4014, r_elbow: 1.2342, l_hip_yaw: 0.0341,
    l_hip_roll: 0.0665, l_hip_pitch: 0.22, l_knee: 0.6622, l_ankle_pitch: 0.5127, l_ankle_roll: -0.1132, r_hip_yaw: 0.0137, r_hip_roll: -0.2189, r_hip_pitch: 0.6243, r_knee: 0.656, r_ankle_pitch: 0.1038,
    r_ankle_roll: 0.1729}
- beat: 2.625
  pose: {head_pan: -0.0605, head_tilt: -0.1658, l_shoulder_pitch: 1.1231, l_shoulder_roll: 0.1979, l_elbow: 0.4901, r_shoulder_pitch: 0.0551, r_shoulder_roll: -0.3998, r_elbow: 1.2357, l_hip_yaw: 0.047,
    l_hip_roll: 0.0564, l_hip_pitch: 0.2169, l_knee: 0.6589, l_ankle_pitch: 0.5131, l_ankle_roll: -0.1102, r_hip_yaw: 0.0264, r_hip_roll: -0.2295, r_hip_pitch: 0.6292, r_knee: 0.6584, r_ankle_pitch: 0.1021,
    r_ankle_roll: 0.1765}
- beat: 2.75
  pose: {head_pan: -0.0619, head_tilt: -0.1673, l_shoulder_pitch: 1.1001, l_shoulder_roll: 0.2108, l_elbow: 0.4925, r_shoulder_pitch: 0.0539, r_shoulder_roll: -0.3964, r_elbow: 1.2346, l_hip_yaw: 0.0612,
    l_hip_roll: 0.0457, l_hip_pitch: 0.2026, l_knee: 0.6539, l_ankle_pitch: 0.5164, l_ankle_roll: -0.1068, r_hip_yaw: 0.0422, r_hip_roll: -0.2411, r_hip_pitch: 0.6278, r_knee: 0.6678, r_ankle_pitch: 0.107,
    r_ankle_roll: 0.1806}
- beat: 2.875
  pose: {head_pan: -0.0624, head_tilt: -0.167, l_shoulder_pitch: 1.0853, l_shoulder_roll: 0.2157, l_elbow: 0.4951, r_shoulder_pitch: 0.0477, r_shoulder_roll: -0.395, r_elbow: 1.2353, l_hip_yaw: 0.0695,
    l_hip_roll: 0.0369, l_hip_pitch: 0.1895, l_knee: 0.6493, l_ankle_pitch: 0.519, l_ankle_roll: -0.1039, r_hip_yaw: 0.0522, r_hip_roll: -0.2507, r_hip_pitch: 0.6251, r_knee: 0.6772, r_ankle_pitch: 0.1131,
    r_ankle_roll: 0.1842}
- beat: 3
  pose: {head_pan: -0.0627, head_tilt: -0.1662, l_shoulder_pitch: 1.078, l_shoulder_roll: 0.2166, l_elbow: 0.4958, r_shoulder_pitch: 0.0437, r_shoulder_roll: -0.3947, r_elbow: 1.2362, l_hip_yaw: 0.0736,
    l_hip_roll: 0.0307, l_hip_pitch: 0.181, l_knee: 0.6463, l_ankle_pitch: 0.5204, l_ankle_roll: -0.1019, r_hip_yaw: 0.0574, r_hip_roll: -0.2574, r_hip_pitch: 0.6232, r_knee: 0.6837, r_ankle_pitch: 0.1175,
    r_ankle_roll: 0.1867}
- beat: 3.125
  pose: {head_pan: -0.0629, head_tilt: -0.1651, l_shoulder_pitch: 1.0717, l_shoulder_roll: 0.2165, l_elbow: 0.4962, r_shoulder_pitch: 0.0401, r_shoulder_roll: -0.3947, r_elbow: 1.2372, l_hip_yaw: 0.0771,
    l_hip_roll: 0.0241, l_hip_pitch: 0.1724, l_knee: 0.6431, l_ankle_pitch: 0.5216, l_ankle_roll: -0.0997, r_hip_yaw: 0.0621, r_hip_roll: -0.2645, r_hip_pitch: 0.6212, r_knee: 0.6905, r_ankle_pitch: 0.1221,
    r_ankle_roll: 0.1894}
- beat: 3.25
  pose: {head_pan: -0.0631, head_tilt: -0.163, l_shoulder_pitch: 1.0645, l_shoulder_roll: 0.2128, l_elbow: 0.4971, r_shoulder_pitch: 0.0365, r_shoulder_roll: -0.3942, r_elbow: 1.2378, l_hip_yaw: 0.08, l_hip_roll: 0.0121,
    l_hip_pitch: 0.1588, l_knee: 0.6376, l_ankle_pitch: 0.523, l_ankle_roll: -0.0956, r_hip_yaw: 0.067, r_hip_roll: -0.2774, r_hip_pitch: 0.6177, r_knee: 0.7025, r_ankle_pitch: 0.1306, r_ankle_roll: 0.1942}
- beat: 3.375
  pose: {head_pan: -0.0623, head_tilt: -0.1608, l_shoulder_pitch: 1.0585, l_shoulder_roll: 0.2026, l_elbow: 0.5023, r_shoulder_pitch: 0.0326, r_shoulder_roll: -0.3884, r_elbow: 1.2387, l_hip_yaw: 0.0763,
    l_hip_roll: -0.0058, l_hip_pitch: 0.1412, l_knee: 0.6299, l_ankle_pitch: 0.5231, l_ankle_roll: -0.0896, r_hip_yaw: 0.066, r_hip_roll: -0.2963, r_hip_pitch: 0.6121, r_knee: 0.7203, r_ankle_pitch: 0.1442,
    r_ankle_roll: 0.2011}
- beat: 3.5
  pose: {head_pan: -0.0602, head_tilt: -0.1612, l_shoulder_pitch: 1.0538, l_shoulder_roll: 0.197, l_elbow: 0.5065, r_shoulder_pitch: 0.0295, r_shoulder_roll: -0.3776, r_elbow: 1.2474, l_hip_yaw: 0.0601,
    l_hip_roll: -0.0188, l_hip_pitch: 0.1273, l_knee: 0.6238, l_ankle_pitch: 0.5215, l_ankle_roll: -0.0854, r_hip_yaw: 0.0525, r_hip_roll: -0.3099, r_hip_pitch: 0.6041, r_knee: 0.7372, r_ankle_pitch: 0.1594,
    r_ankle_roll: 0.2057}
- beat: 3.625
  pose: {head_pan: -0.0604, head_tilt: -0.1608, l_shoulder_pitch: 1.0535, l_shoulder_roll: 0.2109, l_elbow: 0.4958, r_shoulder_pitch: 0.0364, r_shoulder_roll: -0.3751, r_elbow: 1.2468, l_hip_yaw: 0.0408,
    l_hip_roll: -0.0133, l_hip_pitch: 0.1205, l_knee: 0.6241, l_ankle_pitch: 0.5215, l_ankle_roll: -0.0878, r_hip_yaw: 0.0355, r_hip_roll: -0.3038, r_hip_pitch: 0.5933, r_knee: 0.7441, r_ankle_pitch: 0.1696,
    r_ankle_roll: 0.2028}
- beat: 3.75
  pose: {head_pan: -0.0619, head_tilt: -0.1599, l_shoulder_pitch: 1.0569, l_shoulder_roll: 0.2228, l_elbow: 0.4886, r_shoulder_pitch: 0.0319, r_shoulder_roll: -0.3726, r_elbow: 1.2396, l_hip_yaw: 0.0176,
    l_hip_roll: 0.0042, l_hip_pitch: 0.1201, l_knee: 0.6285, l_ankle_pitch: 0.5219, l_ankle_roll: -0.0941, r_hip_yaw: 0.0136, r_hip_roll: -0.2854, r_hip_pitch: 0.5815, r_knee: 0.7433, r_ankle_pitch: 0.1759,
    r_ankle_roll: 0.1954}
- beat: 3.875
  pose: {head_pan: -0.0623, head_tilt: -0.1595, l_shoulder_pitch: 1.0599, l_shoulder_roll: 0.225, l_elbow: 0.4878, r_shoulder_pitch: 0.0226, r_shoulder_roll: -0.3721, r_elbow: 1.2356, l_hip_yaw: -0.0025,
    l_hip_roll: 0.0164, l_hip_pitch: 0.1226, l_knee: 0.6319, l_ankle_pitch: 0.5211, l_ankle_roll: -0.0985, r_hip_yaw: -0.006, r_hip_roll: -0.2725, r_hip_pitch: 0.5738, r_knee: 0.7412, r_ankle_pitch: 0.1796,
    r_ankle_roll: 0.1904}
- beat: 4
  pose: {head_pan: -0.0621, head_tilt: -0.1591, l_shoulder_pitch: 1.0617, l_shoulder_roll: 0.2247, l_elbow: 0.4881, r_shoulder_pitch: 0.0172, r_shoulder_roll: -0.3732, r_elbow: 1.2333, l_hip_yaw: -0.0154,
    l_hip_roll: 0.0228, l_hip_pitch: 0.1253, l_knee: 0.6338, l_ankle_pitch: 0.5199, l_ankle_roll: -0.1008, r_hip_yaw: -0.0188, r_hip_roll: -0.2657, r_hip_pitch: 0.5699, r_knee: 0.7395, r_ankle_pitch: 0.1815,
    r_ankle_roll: 0.1878}
- beat: 4.125
  pose: {head_pan: -0.0618, head_tilt: -0.1585, l_shoulder_pitch: 1.0636, l_shoulder_roll: 0.2236, l_elbow: 0.4886, r_shoulder_pitch: 0.0131, r_shoulder_roll: -0.3756, r_elbow: 1.2306, l_hip_yaw: -0.0285,
    l_hip_roll: 0.0283, l_hip_pitch: 0.1292, l_knee: 0.6355, l_ankle_pitch: 0.5183, l_ankle_roll: -0.1028, r_hip_yaw: -0.0321, r_hip_roll: -0.26, r_hip_pitch: 0.567, r_knee: 0.7373, r_ankle_pitch: 0.1827,
    r_ankle_roll: 0.1855}
- beat: 4.25
  pose: {head_pan: -0.0612, head_tilt: -0.1567, l_shoulder_pitch: 1.0664, l_shoulder_roll: 0.2224, l_elbow: 0.4895, r_shoulder_pitch: 0.0114, r_shoulder_roll: -0.3826, r_elbow: 1.2254, l_hip_yaw: -0.0488,
    l_hip_roll: 0.0351, l_hip_pitch: 0.1384, l_knee: 0.6377, l_ankle_pitch: 0.5143, l_ankle_roll: -0.1052, r_hip_yaw: -0.0532, r_hip_roll: -0.2529, r_hip_pitch: 0.5654, r_knee: 0.7326, r_ankle_pitch: 0.1827,
    r_ankle_roll: 0.1828}
- beat: 4.375
  pose: {head_pan: -0.0615, head_tilt: -0.1532, l_shoulder_pitch: 1.0669, l_shoulder_roll: 0.2271, l_elbow: 0.4895, r_shoulder_pitch: 0.0146, r_shoulder_roll: -0.3954, r_elbow: 1.2212, l_hip_yaw: -0.0719,
    l_hip_roll: 0.0412, l_hip_pitch: 0.1548, l_knee: 0.6396, l_ankle_pitch: 0.5073, l_ankle_roll: -0.1075, r_hip_yaw: -0.0785, r_hip_roll: -0.2467, r_hip_pitch: 0.5683, r_knee: 0.7247, r_ankle_pitch: 0.1795,
    r_ankle_roll: 0.1804}
- beat: 4.5
  pose: {head_pan: -0.0636, head_tilt: -0.1517, l_shoulder_pitch: 1.0565, l_shoulder_roll: 0.2413, l_elbow: 0.4893, r_shoulder_pitch: 0.0087, r_shoulder_roll: -0.3983, r_elbow: 1.2229, l_hip_yaw: -0.09,
    l_hip_roll: 0.0474, l_hip_pitch: 0.1652, l_knee: 0.6405, l_ankle_pitch: 0.5025, l_ankle_roll: -0.1102, r_hip_yaw: -0.0979, r_hip_roll: -0.2405, r_hip_pitch: 0.5694, r_knee: 0.7202, r_ankle_pitch: 0.1788,
    r_ankle_roll: 0.1778}
- beat: 4.625
  pose: {head_pan: -0.0635, head_tilt: -0.1498, l_shoulder_pitch: 1.0412, l_shoulder_roll: 0.2523, l_elbow: 0.4908, r_shoulder_pitch: -0.0047, r_shoulder_roll: -0.3902, r_elbow: 1.2247, l_hip_yaw: -0.1051,
    l_hip_roll: 0.0483, l_hip_pitch: 0.1686, l_knee: 0.6393, l_ankle_pitch: 0.4992, l_ankle_roll: -0.1112, r_hip_yaw: -0.1134, r_hip_roll: -0.24, r_hip_pitch: 0.5685, r_knee: 0.7213, r_ankle_pitch: 0.1821,
    r_ankle_roll: 0.1772}
- beat: 4.75
  pose: {head_pan: -0.062, head_tilt: -0.1464, l_shoulder_pitch: 1.0322, l_shoulder_roll: 0.2567, l_elbow: 0.4915, r_shoulder_pitch: -0.0063, r_shoulder_roll: -0.3889, r_elbow: 1.2238, l_hip_yaw: -0.1169,
    l_hip_roll: 0.0428, l_hip_pitch: 0.1734, l_knee: 0.6366, l_ankle_pitch: 0.4944, l_ankle_roll: -0.1098, r_hip_yaw: -0.1261, r_hip_roll: -0.246, r_hip_pitch: 0.5713, r_knee: 0.7227, r_ankle_pitch: 0.1837,
    r_ankle_roll: 0.1792}
- beat: 4.875
  pose: {head_pan: -0.0611, head_tilt: -0.1436, l_shoulder_pitch: 1.0312, l_shoulder_roll: 0.2589, l_elbow: 0.4903, r_shoulder_pitch: -0.0013, r_shoulder_roll: -0.3883, r_elbow: 1.2219, l_hip_yaw: -0.1239,
    l_hip_roll: 0.0388, l_hip_pitch: 0.1793, l_knee: 0.6347, l_ankle_pitch: 0.4903, l_ankle_roll: -0.1087, r_hip_yaw: -0.1342, r_hip_roll: -0.2504, r_hip_pitch: 0.5755, r_knee: 0.7223, r_ankle_pitch: 0.1828,
    r_ankle_roll: 0.1806}
- beat: 5
  pose: {head_pan: -0.0606, head_tilt: -0.1419, l_shoulder_pitch: 1.0321, l_shoulder_roll: 0.2599, l_elbow: 0.4887, r_shoulder_pitch: 0.0021, r_shoulder_roll: -0.387, r_elbow: 1.2208, l_hip_yaw: -0.128,
    l_hip_roll: 0.0369, l_hip_pitch: 0.1836, l_knee: 0.6337, l_ankle_pitch: 0.4877, l_ankle_roll: -0.1082, r_hip_yaw: -0.1391, r_hip_roll: -0.2525, r_hip_pitch: 0.5785, r_knee: 0.7214, r_ankle_pitch: 0.1818,
    r_ankle_roll: 0.1813}
- beat: 5.125
  pose: {head_pan: -0.0599, head_tilt: -0.1404, l_shoulder_pitch: 1.0344, l_shoulder_roll: 0.26, l_elbow: 0.4862, r_shoulder_pitch: 0.0039, r_shoulder_roll: -0.3839, r_elbow: 1.2201, l_hip_yaw: -0.1323,
    l_hip_roll: 0.0358, l_hip_pitch: 0.1886, l_knee: 0.6328, l_ankle_pitch: 0.4849, l_ankle_roll: -0.108, r_hip_yaw: -0.1443, r_hip_roll: -0.2536, r_hip_pitch: 0.5817, r_knee: 0.72, r_ankle_pitch: 0.1803,
    r_ankle_roll: 0.1817}
- beat: 5.25
  pose: {head_pan: -0.0583, head_tilt: -0.1384, l_shoulder_pitch: 1.0382, l_shoulder_roll: 0.2584, l_elbow: 0.4822, r_shoulder_pitch: 0.0023, r_shoulder_roll: -0.3778, r_elbow: 1.2206, l_hip_yaw: -0.1402,
    l_hip_roll: 0.0348, l_hip_pitch: 0.1969, l_knee: 0.6315, l_ankle_pitch: 0.4803, l_ankle_roll: -0.108, r_hip_yaw: -0.1537, r_hip_roll: -0.255, r_hip_pitch: 0.5867, r_knee: 0.7177, r_ankle_pitch: 0.1782,
    r_ankle_roll: 0.1821}
- beat: 5.375
  pose: {head_pan: -0.0551, head_tilt: -0.1366, l_shoulder_pitch: 1.0383, l_shoulder_roll: 0.2499, l_elbow: 0.4793, r_shoulder_pitch: -0.0118, r_shoulder_roll: -0.3716, r_elbow: 1.224, l_hip_yaw: -0.1534,
    l_hip_roll: 0.0331, l_hip_pitch: 0.207, l_knee: 0.6295, l_ankle_pitch: 0.4742, l_ankle_roll: -0.1077, r_hip_yaw: -0.1687, r_hip_roll: -0.2571, r_hip_pitch: 0.5921, r_knee: 0.7155, r_ankle_pitch: 0.1769,
    r_ankle_roll: 0.1829}
- beat: 5.5
  pose: {head_pan: -0.0523, head_tilt: -0.1364, l_shoulder_pitch: 1.0296, l_shoulder_roll: 0.2378, l_elbow: 0.481, r_shoulder_pitch: -0.0275, r_shoulder_roll: -0.3731, r_elbow: 1.2198, l_hip_yaw: -0.1647,
    l_hip_roll: 0.0313, l_hip_pitch: 0.214, l_knee: 0.6279, l_ankle_pitch: 0.4698, l_ankle_roll: -0.1071, r_hip_yaw: -0.1813, r_hip_roll: -0.2595, r_hip_pitch: 0.5954, r_knee: 0.7144, r_ankle_pitch: 0.1767,
    r_ankle_roll: 0.1841}
- beat: 5.625
  pose: {head_pan: -0.0508, head_tilt: -0.1372, l_shoulder_pitch: 1.0252, l_shoulder_roll: 0.2403, l_elbow: 0.4794, r_shoulder_pitch: -0.0302, r_shoulder_roll: -0.3731, r_elbow: 1.2139, l_hip_yaw: -0.1607,
    l_hip_roll: 0.0342, l_hip_pitch: 0.2162, l_knee: 0.6287, l_ankle_pitch: 0.4702, l_ankle_roll: -0.108, r_hip_yaw: -0.1778, r_hip_roll: -0.2563, r_hip_pitch: 0.5973, r_knee: 0.7118, r_ankle_pitch: 0.1741,
    r_ankle_roll: 0.1829}
- beat: 5.75
  pose: {head_pan: -0.0447, head_tilt: -0.1364, l_shoulder_pitch: 1.0264, l_shoulder_roll: 0.2534, l_elbow: 0.4724, r_shoulder_pitch: -0.0297, r_shoulder_roll: -0.3651, r_elbow: 1.2144, l_hip_yaw: -0.144,
    l_hip_roll: 0.0412, l_hip_pitch: 0.2142, l_knee: 0.6313, l_ankle_pitch: 0.4747, l_ankle_roll: -0.1103, r_hip_yaw: -0.1609, r_hip_roll: -0.2482, r_hip_pitch: 0.5979, r_knee: 0.7083, r_ankle_pitch: 0.1698,
    r_ankle_roll: 0.1796}
- beat: 5.875
  pose: {head_pan: -0.036, head_tilt: -0.1334, l_shoulder_pitch: 1.0277, l_shoulder_roll: 0.2626, l_elbow: 0.4668, r_shoulder_pitch: -0.0317, r_shoulder_roll: -0.3568, r_elbow: 1.2148, l_hip_yaw: -0.1279,
    l_hip_roll: 0.0485, l_hip_pitch: 0.2108, l_knee: 0.6342, l_ankle_pitch: 0.4798, l_ankle_roll: -0.1127, r_hip_yaw: -0.1444, r_hip_roll: -0.2401, r_hip_pitch: 0.597, r_knee: 0.7054, r_ankle_pitch: 0.1664,
    r_ankle_roll: 0.1763}
- beat: 6
  pose: {head_pan: -0.0291, head_tilt: -0.1305, l_shoulder_pitch: 1.0285, l_shoulder_roll: 0.2665, l_elbow: 0.464, r_shoulder_pitch: -0.0343, r_shoulder_roll: -0.3518, r_elbow: 1.2148, l_hip_yaw: -0.1168,
    l_hip_roll: 0.0542, l_hip_pitch: 0.2081, l_knee: 0.6365, l_ankle_pitch: 0.4837, l_ankle_roll: -0.1145, r_hip_yaw: -0.1329, r_hip_roll: -0.2338, r_hip_pitch: 0.5958, r_knee: 0.7033, r_ankle_pitch: 0.1642,
    r_ankle_roll: 0.1739}
- beat: 6.125
  pose: {head_pan: -0.0217, head_tilt: -0.1273, l_shoulder_pitch: 1.0296, l_shoulder_roll: 0.2688, l_elbow: 0.4621, r_shoulder_pitch: -0.0372, r_shoulder_roll: -0.3476, r_elbow: 1.2145, l_hip_yaw: -0.1049,
    l_hip_roll: 0.0607, l_hip_pitch: 0.2053, l_knee: 0.6392, l_ankle_pitch: 0.4879, l_ankle_roll: -0.1165, r_hip_yaw: -0.1206, r_hip_roll: -0.2268, r_hip_pitch: 0.5944, r_knee: 0.7008, r_ankle_pitch: 0.1617,
    r_ankle_roll: 0.1714}
- beat: 6.25
  pose: {head_pan: -0.0089, head_tilt: -0.1221, l_shoulder_pitch: 1.0322, l_shoulder_roll: 0.269, l_elbow: 0.4608, r_shoulder_pitch: -0.0417, r_shoulder_roll: -0.3436, r_elbow: 1.2134, l_hip_yaw: -0.0828,
    l_hip_roll: 0.0733, l_hip_pitch: 0.2007, l_knee: 0.6448, l_ankle_pitch: 0.496, l_ankle_roll: -0.1204, r_hip_yaw: -0.0978, r_hip_roll: -0.2133, r_hip_pitch: 0.5918, r_knee: 0.6953, r_ankle_pitch: 0.1565,
    r_ankle_roll: 0.1666}
- beat: 6.375
  pose: {head_pan: 0.0071, head_tilt: -0.1182, l_shoulder_pitch: 1.0379, l_shoulder_roll: 0.2629, l_elbow: 0.4637, r_shoulder_pitch: -0.0406, r_shoulder_roll: -0.3471, r_elbow: 1.2108, l_hip_yaw: -0.0407,
    l_hip_roll: 0.0957, l_hip_pitch: 0.1951, l_knee: 0.6556, l_ankle_pitch: 0.5102, l_ankle_roll: -0.1272, r_hip_yaw: -0.055, r_hip_roll: -0.19, r_hip_pitch: 0.5892, r_knee: 0.6835, r_ankle_pitch: 0.1447,
    r_ankle_roll: 0.1589}
- beat: 6.5
  pose: {head_pan: 0.0162, head_tilt: -0.1202, l_shoulder_pitch: 1.0447, l_shoulder_roll: 0.2527, l_elbow: 0.4719, r_shoulder_pitch: -0.0274, r_shoulder_roll: -0.359, r_elbow: 1.2109, l_hip_yaw: 0.0251,
    l_hip_roll: 0.1222, l_hip_pitch: 0.19, l_knee: 0.6702, l_ankle_pitch: 0.5295, l_ankle_roll: -0.1351, r_hip_yaw: 0.011, r_hip_roll: -0.1636, r_hip_pitch: 0.5907, r_knee: 0.6658, r_ankle_pitch: 0.1247,
    r_ankle_roll: 0.151}
- beat: 6.625
  pose: {head_pan: 0.0178, head_tilt: -0.1217, l_shoulder_pitch: 1.0505, l_shoulder_roll: 0.2391, l_elbow: 0.4859, r_shoulder_pitch: -0.022, r_shoulder_roll: -0.3642, r_elbow: 1.2129, l_hip_yaw: 0.0935,
    l_hip_roll: 0.1395, l_hip_pitch: 0.1853, l_knee: 0.6817, l_ankle_pitch: 0.5471, l_ankle_roll: -0.1405, r_hip_yaw: 0.0789, r_hip_roll: -0.148, r_hip_pitch: 0.5967, r_knee: 0.6506, r_ankle_pitch: 0.1047,
    r_ankle_roll: 0.1474}
- beat: 6.75
  pose: {head_pan: 0.0175, head_tilt: -0.1173, l_shoulder_pitch: 1.0562, l_shoulder_roll: 0.2228, l_elbow: 0.5002, r_shoulder_pitch: -0.0278, r_shoulder_roll: -0.3668, r_elbow: 1.2124, l_hip_yaw: 0.1397,
    l_hip_roll: 0.1414, l_hip_pitch: 0.1828, l_knee: 0.6863, l_ankle_pitch: 0.5569, l_ankle_roll: -0.1409, r_hip_yaw: 0.1242, r_hip_roll: -0.1482, r_hip_pitch: 0.6042, r_knee: 0.6424, r_ankle_pitch: 0.0917,
    r_ankle_roll: 0.1491}
- beat: 6.875
  pose: {head_pan: 0.0168, head_tilt: -0.1124, l_shoulder_pitch: 1.061, l_shoulder_roll: 0.2123, l_elbow: 0.5089, r_shoulder_pitch: -0.0298, r_shoulder_roll: -0.3705, r_elbow: 1.2104, l_hip_yaw: 0.1647,
    l_hip_roll: 0.1367, l_hip_pitch: 0.1827, l_knee: 0.6874, l_ankle_pitch: 0.5608, l_ankle_roll: -0.1392, r_hip_yaw: 0.1483, r_hip_roll: -0.1544, r_hip_pitch: 0.6104, r_knee: 0.6384, r_ankle_pitch: 0.0843,
    r_ankle_roll: 0.1523}
- beat: 7
  pose: {head_pan: 0.016, head_tilt: -0.1094, l_shoulder_pitch: 1.0647, l_shoulder_roll: 0.2072, l_elbow: 0.5131, r_shoulder_pitch: -0.0287, r_shoulder_roll: -0.3732, r_elbow: 1.2088, l_hip_yaw: 0.1779,
    l_hip_roll: 0.1316, l_hip_pitch: 0.1833, l_knee: 0.6874, l_ankle_pitch: 0.5623, l_ankle_roll: -0.1374, r_hip_yaw: 0.1609, r_hip_roll: -0.1603, r_hip_pitch: 0.6148, r_knee: 0.6363, r_ankle_pitch: 0.0799,
    r_ankle_roll: 0.155}
- beat: 7.125
  pose: {head_pan: 0.015, head_tilt: -0.1067, l_shoulder_pitch: 1.0689, l_shoulder_roll: 0.2029, l_elbow: 0.5165, r_shoulder_pitch: -0.0265, r_shoulder_roll: -0.3758, r_elbow: 1.2073, l_hip_yaw: 0.1904,
    l_hip_roll: 0.1255, l_hip_pitch: 0.1843, l_knee: 0.6872, l_ankle_pitch: 0.5633, l_ankle_roll: -0.1353, r_hip_yaw: 0.1726, r_hip_roll: -0.1672, r_hip_pitch: 0.6194, r_knee: 0.6342, r_ankle_pitch: 0.0756,
    r_ankle_roll: 0.158}
- beat: 7.25
  pose: {head_pan: 0.0127, head_tilt: -0.1036, l_shoulder_pitch: 1.0774, l_shoulder_roll: 0.1988, l_elbow: 0.5192, r_shoulder_pitch: -0.0202, r_shoulder_roll: -0.3791, r_elbow: 1.2065, l_hip_yaw: 0.2094,
    l_hip_roll: 0.1129, l_hip_pitch: 0.1871, l_knee: 0.6864, l_ankle_pitch: 0.5641, l_ankle_roll: -0.131, r_hip_yaw: 0.1902, r_hip_roll: -0.1813, r_hip_pitch: 0.628, r_knee: 0.6309, r_ankle_pitch: 0.0684,
    r_ankle_roll: 0.1638}
- beat: 7.375
  pose: {head_pan: 0.0078, head_tilt: -0.1024, l_shoulder_pitch: 1.0918, l_shoulder_roll: 0.1995, l_elbow: 0.5176, r_shoulder_pitch: -0.0074, r_shoulder_roll: -0.3811, r_elbow: 1.2097, l_hip_yaw: 0.2354,
    l_hip_roll: 0.0915, l_hip_pitch: 0.1931, l_knee: 0.6849, l_ankle_pitch: 0.564, l_ankle_roll: -0.1239, r_hip_yaw: 0.2138, r_hip_roll: -0.2048, r_hip_pitch: 0.6417, r_knee: 0.6253, r_ankle_pitch: 0.0571,
    r_ankle_roll: 0.1732}
- beat: 7.5
  pose: {head_pan: 0.0006, head_tilt: -0.1034, l_shoulder_pitch: 1.1036, l_shoulder_roll: 0.213, l_elbow: 0.5094, r_shoulder_pitch: 0.0075, r_shoulder_roll: -0.3764, r_elbow: 1.2128, l_hip_yaw: 0.2633,
    l_hip_roll: 0.0718, l_hip_pitch: 0.201, l_knee: 0.685, l_ankle_pitch: 0.5646, l_ankle_roll: -0.118, r_hip_yaw: 0.2389, r_hip_roll: -0.2272, r_hip_pitch: 0.656, r_knee: 0.6175, r_ankle_pitch: 0.044,
    r_ankle_roll: 0.182}
- beat: 7.625
  pose: {head_pan: -0.0046, head_tilt: -0.1063, l_shoulder_pitch: 1.1051, l_shoulder_roll: 0.2315, l_elbow: 0.4996, r_shoulder_pitch: 0.0108, r_shoulder_roll: -0.3674, r_elbow: 1.2138, l_hip_yaw: 0.286,
    l_hip_roll: 0.0656, l_hip_pitch: 0.2007, l_knee: 0.6855, l_ankle_pitch: 0.5677, l_ankle_roll: -0.1169, r_hip_yaw: 0.2606, r_hip_roll: -0.2358, r_hip_pitch: 0.662, r_knee: 0.6142, r_ankle_pitch: 0.0373,
    r_ankle_roll: 0.1856}
- beat: 7.75
  pose: {head_pan: -0.0064, head_tilt: -0.1098, l_shoulder_pitch: 1.1016, l_shoulder_roll: 0.2397, l_elbow: 0.4948, r_shoulder_pitch: 0.0046, r_shoulder_roll: -0.3645, r_elbow: 1.2174, l_hip_yaw: 0.2973,
    l_hip_roll: 0.0675, l_hip_pitch: 0.1881, l_knee: 0.6827, l_ankle_pitch: 0.5715, l_ankle_roll: -0.1181, r_hip_yaw: 0.2737, r_hip_roll: -0.2355, r_hip_pitch: 0.6582, r_knee: 0.6206, r_ankle_pitch: 0.0414,
    r_ankle_roll: 0.1858}
- beat: 7.875
  pose: {head_pan: -0.0072, head_tilt: -0.1108, l_shoulder_pitch: 1.0996, l_shoulder_roll: 0.2393, l_elbow: 0.4956, r_shoulder_pitch: -0.0007, r_shoulder_roll: -0.3645, r_elbow: 1.2194, l_hip_yaw: 0.3003,
    l_hip_roll: 0.0701, l_hip_pitch: 0.1761, l_knee: 0.6794, l_ankle_pitch: 0.5737, l_ankle_roll: -0.119, r_hip_yaw: 0.2786, r_hip_roll: -0.2335, r_hip_pitch: 0.6528, r_knee: 0.6282, r_ankle_pitch: 0.0477,
    r_ankle_roll: 0.1853}
- beat: 8
  pose: {head_pan: -0.0076, head_tilt: -0.1105, l_shoulder_pitch: 1.0992, l_shoulder_roll: 0.237, l_elbow: 0.4979, r_shoulder_pitch: -0.0036, r_shoulder_roll: -0.3641, r_elbow: 1.2195, l_hip_yaw: 0.3002,
    l_hip_roll: 0.0718, l_hip_pitch: 0.1692, l_knee: 0.6774, l_ankle_pitch: 0.5747, l_ankle_roll: -0.1196, r_hip_yaw: 0.2798, r_hip_roll: -0.232, r_hip_pitch: 0.6493, r_knee: 0.6329, r_ankle_pitch: 0.0518,
    r_ankle_roll: 0.1849}
- beat: 8.125
  pose: {head_pan: -0.008, head_tilt: -0.1096, l_shoulder_pitch: 1.0994, l_shoulder_roll: 0.2334, l_elbow: 0.5014, r_shoulder_pitch: -0.0062, r_shoulder_roll: -0.3631, r_elbow: 1.2188, l_hip_yaw: 0.2991,
    l_hip_roll: 0.0734, l_hip_pitch: 0.1628, l_knee: 0.6755, l_ankle_pitch: 0.5754, l_ankle_roll: -0.1201, r_hip_yaw: 0.2797, r_hip_roll: -0.2304, r_hip_pitch: 0.6458, r_knee: 0.6375, r_ankle_pitch: 0.056,
    r_ankle_roll: 0.1843}
- beat: 8.25
  pose: {head_pan: -0.0081, head_tilt: -0.1076, l_shoulder_pitch: 1.1001, l_shoulder_roll: 0.2242, l_elbow: 0.5101, r_shoulder_pitch: -0.01, r_shoulder_roll: -0.3604, r_elbow: 1.2156, l_hip_yaw: 0.2935,
    l_hip_roll: 0.0755, l_hip_pitch: 0.1557, l_knee: 0.6731, l_ankle_pitch: 0.5756, l_ankle_roll: -0.1205, r_hip_yaw: 0.2757, r_hip_roll: -0.2279, r_hip_pitch: 0.641, r_knee: 0.6434, r_ankle_pitch: 0.062,
    r_ankle_roll: 0.1834}
- beat: 8.375
  pose: {head_pan: -0.007, head_tilt: -0.1048, l_shoulder_pitch: 1.1006, l_shoulder_roll: 0.2098, l_elbow: 0.5257, r_shoulder_pitch: -0.0133, r_shoulder_roll: -0.3562, r_elbow: 1.2128, l_hip_yaw: 0.2811,
    l_hip_roll: 0.0774, l_hip_pitch: 0.155, l_knee: 0.6723, l_ankle_pitch: 0.5738, l_ankle_roll: -0.1206, r_hip_yaw: 0.2638, r_hip_roll: -0.2246, r_hip_pitch: 0.6377, r_knee: 0.6461, r_ankle_pitch: 0.0662,
    r_ankle_roll: 0.1819}
- beat: 8.5
  pose: {head_pan: -0.0069, head_tilt: -0.1019, l_shoulder_pitch: 1.1098, l_shoulder_roll: 0.2103, l_elbow: 0.5363, r_shoulder_pitch: -0.0058, r_shoulder_roll: -0.3464, r_elbow: 1.2197, l_hip_yaw: 0.2696,
    l_hip_roll: 0.0846, l_hip_pitch: 0.1784, l_knee: 0.6812, l_ankle_pitch: 0.5703, l_ankle_roll: -0.1229, r_hip_yaw: 0.2492, r_hip_roll: -0.2154, r_hip_pitch: 0.6439, r_knee: 0.6305, r_ankle_pitch: 0.0554,
    r_ankle_roll: 0.1778}
- beat: 8.625
  pose: {head_pan: -0.0096, head_tilt: -0.1003, l_shoulder_pitch: 1.1249, l_shoulder_roll: 0.2217, l_elbow: 0.5288, r_shoulder_pitch: 0.003, r_shoulder_roll: -0.3351, r_elbow: 1.2312, l_hip_yaw: 0.2657,
    l_hip_roll: 0.0973, l_hip_pitch: 0.2102, l_knee: 0.6955, l_ankle_pitch: 0.5685, l_ankle_roll: -0.1277, r_hip_yaw: 0.2407, r_hip_roll: -0.2013, r_hip_pitch: 0.6542, r_knee: 0.6072, r_ankle_pitch: 0.0376,
    r_ankle_roll: 0.1721}
- beat: 8.75
  pose: {head_pan: -0.0131, head_tilt: -0.097, l_shoulder_pitch: 1.1313, l_shoulder_roll: 0.2236, l_elbow: 0.5265, r_shoulder_pitch: -0.0021, r_shoulder_roll: -0.3344, r_elbow: 1.2386, l_hip_yaw: 0.2619,
    l_hip_roll: 0.107, l_hip_pitch: 0.2291, l_knee: 0.7046, l_ankle_pitch: 0.5679, l_ankle_roll: -0.131, r_hip_yaw: 0.2342, r_hip_roll: -0.1907, r_hip_pitch: 0.6595, r_knee: 0.594, r_ankle_pitch: 0.028,
    r_ankle_roll: 0.168}
- beat: 8.875
  pose: {head_pan: -0.0159, head_tilt: -0.0932, l_shoulder_pitch: 1.1323, l_shoulder_roll: 0.2205, l_elbow: 0.531, r_shoulder_pitch: -0.0063, r_shoulder_roll: -0.3391, r_elbow: 1.2407, l_hip_yaw: 0.2579,
    l_hip_roll: 0.1122, l_hip_pitch: 0.2376, l_knee: 0.7089, l_ankle_pitch: 0.5676, l_ankle_roll: -0.1326, r_hip_yaw: 0.2292, r_hip_roll: -0.1849, r_hip_pitch: 0.6611, r_knee: 0.5885, r_ankle_pitch: 0.0246,
    r_ankle_roll: 0.1658}
- beat: 9
  pose: {head_pan: -0.0177, head_tilt: -0.0907, l_shoulder_pitch: 1.1322, l_shoulder_roll: 0.2176, l_elbow: 0.5348, r_shoulder_pitch: -0.0077, r_shoulder_roll: -0.3432, r_elbow: 1.241, l_hip_yaw: 0.2551,
    l_hip_roll: 0.1151, l_hip_pitch: 0.2417, l_knee: 0.711, l_ankle_pitch: 0.5673, l_ankle_roll: -0.1335, r_hip_yaw: 0.2258, r_hip_roll: -0.1817, r_hip_pitch: 0.6616, r_knee: 0.5859, r_ankle_pitch: 0.0232,
    r_ankle_roll: 0.1647}
- beat: 9.125
  pose: {head_pan: -0.0197, head_tilt: -0.0882, l_shoulder_pitch: 1.1312, l_shoulder_roll: 0.2136, l_elbow: 0.5389, r_shoulder_pitch: -0.0073, r_shoulder_roll: -0.3477, r_elbow: 1.2407, l_hip_yaw: 0.2515,
    l_hip_roll: 0.1176, l_hip_pitch: 0.2449, l_knee: 0.7127, l_ankle_pitch: 0.5669, l_ankle_roll: -0.1341, r_hip_yaw: 0.222, r_hip_roll: -0.1787, r_hip_pitch: 0.6616, r_knee: 0.5841, r_ankle_pitch: 0.0226,
    r_ankle_roll: 0.1636}
- beat: 9.25
  pose: {head_pan: -0.0236, head_tilt: -0.0844, l_shoulder_pitch: 1.1271, l_shoulder_roll: 0.2058, l_elbow: 0.546, r_shoulder_pitch: -0.0053, r_shoulder_roll: -0.3548, r_elbow: 1.2407, l_hip_yaw: 0.2441,
    l_hip_roll: 0.1216, l_hip_pitch: 0.249, l_knee: 0.7147, l_ankle_pitch: 0.566, l_ankle_roll: -0.1351, r_hip_yaw: 0.2143, r_hip_roll: -0.1739, r_hip_pitch: 0.6609, r_knee: 0.5823, r_ankle_pitch: 0.0225,
    r_ankle_roll: 0.1619}
- beat: 9.375
  pose: {head_pan: -0.0308, head_tilt: -0.079, l_shoulder_pitch: 1.1082, l_shoulder_roll: 0.193, l_elbow: 0.5564, r_shoulder_pitch: -0.0031, r_shoulder_roll: -0.3608, r_elbow: 1.2445, l_hip_yaw: 0.2282,
    l_hip_roll: 0.127, l_hip_pitch: 0.2498, l_knee: 0.7146, l_ankle_pitch: 0.5639, l_ankle_roll: -0.1363, r_hip_yaw: 0.199, r_hip_roll: -0.1671, r_hip_pitch: 0.6568, r_knee: 0.5841, r_ankle_pitch: 0.027,
    r_ankle_roll: 0.1592}
- beat: 9.5
  pose: {head_pan: -0.0411, head_tilt: -0.0737, l_shoulder_pitch: 1.0546, l_shoulder_roll: 0.1811, l_elbow: 0.5604, r_shoulder_pitch: -0.0089, r_shoulder_roll: -0.358, r_elbow: 1.2491, l_hip_yaw: 0.2023,
    l_hip_roll: 0.1339, l_hip_pitch: 0.2364, l_knee: 0.7081, l_ankle_pitch: 0.5613, l_ankle_roll: -0.1381, r_hip_yaw: 0.1761, r_hip_roll: -0.1584, r_hip_pitch: 0.6441, r_knee: 0.5968, r_ankle_pitch: 0.0427,
    r_ankle_roll: 0.1554}
- beat: 9.625
  pose: {head_pan: -0.05, head_tilt: -0.071, l_shoulder_pitch: 0.9683, l_shoulder_roll: 0.1793, l_elbow: 0.5514, r_shoulder_pitch: -0.0276, r_shoulder_roll: -0.3469, r_elbow: 1.2496, l_hip_yaw: 0.1698,
    l_hip_roll: 0.142, l_hip_pitch: 0.2041, l_knee: 0.6954, l_ankle_pitch: 0.5606, l_ankle_roll: -0.1408, r_hip_yaw: 0.1496, r_hip_roll: -0.1488, r_hip_pitch: 0.6206, r_knee: 0.6227, r_ankle_pitch: 0.0715,
    r_ankle_roll: 0.1507}
- beat: 9.75
  pose: {head_pan: -0.0526, head_tilt: -0.0696, l_shoulder_pitch: 0.8907, l_shoulder_roll: 0.1859, l_elbow: 0.5472, r_shoulder_pitch: -0.0408, r_shoulder_roll: -0.3433, r_elbow: 1.249, l_hip_yaw: 0.1391,
    l_hip_roll: 0.144, l_hip_pitch: 0.1788, l_knee: 0.6845, l_ankle_pitch: 0.5589, l_ankle_roll: -0.1415, r_hip_yaw: 0.1237, r_hip_roll: -0.1455, r_hip_pitch: 0.602, r_knee: 0.6449, r_ankle_pitch: 0.0961,
    r_ankle_roll: 0.1484}
- beat: 9.875
  pose: {head_pan: -0.0525, head_tilt: -0.0688, l_shoulder_pitch: 0.8401, l_shoulder_roll: 0.1946, l_elbow: 0.5553, r_shoulder_pitch: -0.0433, r_shoulder_roll: -0.3486, r_elbow: 1.2486, l_hip_yaw: 0.1173,
    l_hip_roll: 0.1416, l_hip_pitch: 0.1715, l_knee: 0.6791, l_ankle_pitch: 0.5556, l_ankle_roll: -0.1407, r_hip_yaw: 0.1035, r_hip_roll: -0.1469, r_hip_pitch: 0.5949, r_knee: 0.6545, r_ankle_pitch: 0.1076,
    r_ankle_roll: 0.1482}
- beat: 10
  pose: {head_pan: -0.0523, head_tilt: -0.0681, l_shoulder_pitch: 0.8093, l_shoulder_roll: 0.2012, l_elbow: 0.5653, r_shoulder_pitch: -0.0434, r_shoulder_roll: -0.3548, r_elbow: 1.2495, l_hip_yaw: 0.1037,
    l_hip_roll: 0.1394, l_hip_pitch: 0.1707, l_knee: 0.6765, l_ankle_pitch: 0.5527, l_ankle_roll: -0.1399, r_hip_yaw: 0.0902, r_hip_roll: -0.1485, r_hip_pitch: 0.5926, r_knee: 0.6583, r_ankle_pitch: 0.1127,
    r_ankle_roll: 0.1483}
- beat: 10.125
  pose: {head_pan: -0.0522, head_tilt: -0.0669, l_shoulder_pitch: 0.7776, l_shoulder_roll: 0.2096, l_elbow: 0.5804, r_shoulder_pitch: -0.0425, r_shoulder_roll: -0.3637, r_elbow: 1.2518, l_hip_yaw: 0.0897,
    l_hip_roll: 0.1371, l_hip_pitch: 0.1731, l_knee: 0.6745, l_ankle_pitch: 0.5492, l_ankle_roll: -0.1391, r_hip_yaw: 0.076, r_hip_roll: -0.1502, r_hip_pitch: 0.5919, r_knee: 0.6602, r_ankle_pitch: 0.1162,
    r_ankle_roll: 0.1485}
- beat: 10.25
  pose: {head_pan: -0.0519, head_tilt: -0.0638, l_shoulder_pitch: 0.7225, l_shoulder_roll: 0.2281, l_elbow: 0.6141, r_shoulder_pitch: -0.0385, r_shoulder_roll: -0.3828, r_elbow: 1.2569, l_hip_yaw: 0.0666,
    l_hip_roll: 0.1334, l_hip_pitch: 0.1819, l_knee: 0.6719, l_ankle_pitch: 0.5423, l_ankle_roll: -0.1379, r_hip_yaw: 0.0516, r_hip_roll: -0.1529, r_hip_pitch: 0.5935, r_knee: 0.6604, r_ankle_pitch: 0.1193,
    r_ankle_roll: 0.1488}
- beat: 10.375
  pose: {head_pan: -0.0513, head_tilt: -0.0549, l_shoulder_pitch: 0.6302, l_shoulder_roll: 0.2722, l_elbow: 0.68, r_shoulder_pitch: -0.0219, r_shoulder_roll: -0.419, r_elbow: 1.2613, l_hip_yaw: 0.0364,
    l_hip_roll: 0.1296, l_hip_pitch: 0.2055, l_knee: 0.6698, l_ankle_pitch: 0.5302, l_ankle_roll: -0.1368, r_hip_yaw: 0.0177, r_hip_roll: -0.1554, r_hip_pitch: 0.6032, r_knee: 0.6539, r_ankle_pitch: 0.1168,
    r_ankle_roll: 0.1488}
- beat: 10.5
  pose: {head_pan: -0.0499, head_tilt: -0.0349, l_shoulder_pitch: 0.5117, l_shoulder_roll: 0.3433, l_elbow: 0.7393, r_shoulder_pitch: 0.0014, r_shoulder_roll: -0.4636, r_elbow: 1.2633, l_hip_yaw: 0.0145,
    l_hip_roll: 0.1298, l_hip_pitch: 0.241, l_knee: 0.6691, l_ankle_pitch: 0.5167, l_ankle_roll: -0.1375, r_hip_yaw: -0.0106, r_hip_roll: -0.1537, r_hip_pitch: 0.6221, r_knee: 0.6391, r_ankle_pitch: 0.1059,
    r_ankle_roll: 0.1472}
- beat: 10.625
  pose: {head_pan: -0.0484, head_tilt: -0.0086, l_shoulder_pitch: 0.4188, l_shoulder_roll: 0.4107, l_elbow: 0.7348, r_shoulder_pitch: 0.0066, r_shoulder_roll: -0.4926, r_elbow: 1.2779, l_hip_yaw: 0.0067,
    l_hip_roll: 0.1364, l_hip_pitch: 0.2771, l_knee: 0.671, l_ankle_pitch: 0.5065, l_ankle_roll: -0.1407, r_hip_yaw: -0.0252, r_hip_roll: -0.146, r_hip_pitch: 0.6432, r_knee: 0.6208, r_ankle_pitch: 0.0904,
    r_ankle_roll: 0.1435}
- beat: 10.75
  pose: {head_pan: -0.0477, head_tilt: 0.0101, l_shoulder_pitch: 0.3794, l_shoulder_roll: 0.4501, l_elbow: 0.6968, r_shoulder_pitch: 0.0121, r_shoulder_roll: -0.4977, r_elbow: 1.2954, l_hip_yaw: 0.0071,
    l_hip_roll: 0.1431, l_hip_pitch: 0.3078, l_knee: 0.6747, l_ankle_pitch: 0.4997, l_ankle_roll: -0.1439, r_hip_yaw: -0.0304, r_hip_roll: -0.1383, r_hip_pitch: 0.6614, r_knee: 0.6036, r_ankle_pitch: 0.0749,
    r_ankle_roll: 0.1401}
- beat: 10.875
  pose: {head_pan: -0.0478, head_tilt: 0.0193, l_shoulder_pitch: 0.3668, l_shoulder_roll: 0.4659, l_elbow: 0.6703, r_shoulder_pitch: 0.0243, r_shoulder_roll: -0.4963, r_elbow: 1.3064, l_hip_yaw: 0.0089,
    l_hip_roll: 0.1469, l_hip_pitch: 0.3273, l_knee: 0.6779, l_ankle_pitch: 0.4958, l_ankle_roll: -0.1456, r_hip_yaw: -0.032, r_hip_roll: -0.134, r_hip_pitch: 0.6731, r_knee: 0.5923, r_ankle_pitch: 0.0642,
    r_ankle_roll: 0.1382}
- beat: 11
  pose: {head_pan: -0.048, head_tilt: 0.0232, l_shoulder_pitch: 0.3637, l_shoulder_roll: 0.471, l_elbow: 0.657, r_shoulder_pitch: 0.0365, r_shoulder_roll: -0.4945, r_elbow: 1.3124, l_hip_yaw: 0.0105, l_hip_roll: 0.1488,
    l_hip_pitch: 0.3379, l_knee: 0.6802, l_ankle_pitch: 0.4939, l_ankle_roll: -0.1465, r_hip_yaw: -0.0322, r_hip_roll: -0.1317, r_hip_pitch: 0.6793, r_knee: 0.586, r_ankle_pitch: 0.058, r_ankle_roll: 0.1373}
- beat: 11.125
  pose: {head_pan: -0.0481, head_tilt: 0.0264, l_shoulder_pitch: 0.3622, l_shoulder_roll: 0.474, l_elbow: 0.6456, r_shoulder_pitch: 0.0509, r_shoulder_roll: -0.4924, r_elbow: 1.3179, l_hip_yaw: 0.0122,
    l_hip_roll: 0.1508, l_hip_pitch: 0.3478, l_knee: 0.6827, l_ankle_pitch: 0.4924, l_ankle_roll: -0.1473, r_hip_yaw: -0.0321, r_hip_roll: -0.1294, r_hip_pitch: 0.6848, r_knee: 0.58, r_ankle_pitch: 0.0522,
    r_ankle_roll: 0.1364}
- beat: 11.25
  pose: {head_pan: -0.0484, head_tilt: 0.0297, l_shoulder_pitch: 0.3642, l_shoulder_roll: 0.4731, l_elbow: 0.6326, r_shoulder_pitch: 0.0805, r_shoulder_roll: -0.487, r_elbow: 1.3247, l_hip_yaw: 0.0155,
    l_hip_roll: 0.155, l_hip_pitch: 0.362, l_knee: 0.6876, l_ankle_pitch: 0.4908, l_ankle_roll: -0.1489, r_hip_yaw: -0.031, r_hip_roll: -0.125, r_hip_pitch: 0.6921, r_knee: 0.571, r_ankle_pitch: 0.0434,
    r_ankle_roll: 0.1348}
- beat: 11.375
  pose: {head_pan: -0.0482, head_tilt: 0.0332, l_shoulder_pitch: 0.3746, l_shoulder_roll: 0.4561, l_elbow: 0.626, r_shoulder_pitch: 0.1304, r_shoulder_roll: -0.4695, r_elbow: 1.3281, l_hip_yaw: 0.0204,
    l_hip_roll: 0.1657, l_hip_pitch: 0.3791, l_knee: 0.6972, l_ankle_pitch: 0.4912, l_ankle_roll: -0.1527, r_hip_yaw: -0.0282, r_hip_roll: -0.114, r_hip_pitch: 0.6982, r_knee: 0.5587, r_ankle_pitch: 0.0324,
    r_ankle_roll: 0.1312}
- beat: 11.5
  pose: {head_pan: -0.0465, head_tilt: 0.0366, l_shoulder_pitch: 0.3797, l_shoulder_roll: 0.4097, l_elbow: 0.6329, r_shoulder_pitch: 0.1818, r_shoulder_roll: -0.4326, r_elbow: 1.3271, l_hip_yaw: 0.0295,
    l_hip_roll: 0.1848, l_hip_pitch: 0.3897, l_knee: 0.7113, l_ankle_pitch: 0.4972, l_ankle_roll: -0.159, r_hip_yaw: -0.0197, r_hip_roll: -0.0953, r_hip_pitch: 0.697, r_knee: 0.5474, r_ankle_pitch: 0.0238,
    r_ankle_roll: 0.1253}
- beat: 11.625
  pose: {head_pan: -0.0442, head_tilt: 0.0322, l_shoulder_pitch: 0.3692, l_shoulder_roll: 0.3477, l_elbow: 0.6399, r_shoulder_pitch: 0.2415, r_shoulder_roll: -0.4005, r_elbow: 1.3443, l_hip_yaw: 0.0484,
    l_hip_roll: 0.1951, l_hip_pitch: 0.3808, l_knee: 0.7218, l_ankle_pitch: 0.5086, l_ankle_roll: -0.1619, r_hip_yaw: 0.0013, r_hip_roll: -0.086, r_hip_pitch: 0.6883, r_knee: 0.5452, r_ankle_pitch: 0.0219,
    r_ankle_roll: 0.123}
- beat: 11.75
  pose: {head_pan: -0.0449, head_tilt: 0.0228, l_shoulder_pitch: 0.3765, l_shoulder_roll: 0.3067, l_elbow: 0.6496, r_shoulder_pitch: 0.3142, r_shoulder_roll: -0.3811, r_elbow: 1.3809, l_hip_yaw: 0.068,
    l_hip_roll: 0.1926, l_hip_pitch: 0.3653, l_knee: 0.7258, l_ankle_pitch: 0.5176, l_ankle_roll: -0.1606, r_hip_yaw: 0.0237, r_hip_roll: -0.0896, r_hip_pitch: 0.6808, r_knee: 0.5483, r_ankle_pitch: 0.0224,
    r_ankle_roll: 0.125}
- beat: 11.875
  pose: {head_pan: -0.047, head_tilt: 0.0156, l_shoulder_pitch: 0.3951, l_shoulder_roll: 0.2905, l_elbow: 0.6604, r_shoulder_pitch: 0.3652, r_shoulder_roll: -0.3709, r_elbow: 1.4143, l_hip_yaw: 0.0782,
    l_hip_roll: 0.188, l_hip_pitch: 0.3527, l_knee: 0.7258, l_ankle_pitch: 0.522, l_ankle_roll: -0.1589, r_hip_yaw: 0.0362, r_hip_roll: -0.0949, r_hip_pitch: 0.6754, r_knee: 0.5529, r_ankle_pitch: 0.0243,
    r_ankle_roll: 0.1271}
- beat: 12
  pose: {head_pan: -0.0488, head_tilt: 0.0116, l_shoulder_pitch: 0.4116, l_shoulder_roll: 0.2851, l_elbow: 0.6699, r_shoulder_pitch: 0.3942, r_shoulder_roll: -0.3664, r_elbow: 1.4389, l_hip_yaw: 0.0825,
    l_hip_roll: 0.1848, l_hip_pitch: 0.3442, l_knee: 0.7248, l_ankle_pitch: 0.524, l_ankle_roll: -0.1577, r_hip_yaw: 0.042, r_hip_roll: -0.0984, r_hip_pitch: 0.6717, r_knee: 0.5566, r_ankle_pitch: 0.0265,
    r_ankle_roll: 0.1283}
- beat: 12.125
  pose: {head_pan: -0.0508, head_tilt: 0.008, l_shoulder_pitch: 0.4308, l_shoulder_roll: 0.282, l_elbow: 0.6816, r_shoulder_pitch: 0.4223, r_shoulder_roll: -0.3626, r_elbow: 1.4661, l_hip_yaw: 0.0857, l_hip_roll: 0.1816,
    l_hip_pitch: 0.3353, l_knee: 0.7234, l_ankle_pitch: 0.5257, l_ankle_roll: -0.1566, r_hip_yaw: 0.0467, r_hip_roll: -0.1019, r_hip_pitch: 0.6677, r_knee: 0.5609, r_ankle_pitch: 0.0292, r_ankle_roll: 0.1296}
- beat: 12.25
  pose: {head_pan: -0.0542, head_tilt: 0.0046, l_shoulder_pitch: 0.4729, l_shoulder_roll: 0.2837, l_elbow: 0.7099, r_shoulder_pitch: 0.4666, r_shoulder_roll: -0.3589, r_elbow: 1.5205, l_hip_yaw: 0.0876,
    l_hip_roll: 0.1767, l_hip_pitch: 0.3205, l_knee: 0.7201, l_ankle_pitch: 0.5274, l_ankle_roll: -0.155, r_hip_yaw: 0.0514, r_hip_roll: -0.1073, r_hip_pitch: 0.6605, r_knee: 0.5688, r_ankle_pitch: 0.0347,
    r_ankle_roll: 0.1313}
- beat: 12.375
  pose: {head_pan: -0.0582, head_tilt: 0.0052, l_shoulder_pitch: 0.5606, l_shoulder_roll: 0.2946, l_elbow: 0.7651, r_shoulder_pitch: 0.5352, r_shoulder_roll: -0.3549, r_elbow: 1.6146, l_hip_yaw: 0.0854,
    l_hip_roll: 0.1699, l_hip_pitch: 0.3005, l_knee: 0.7149, l_ankle_pitch: 0.5283, l_ankle_roll: -0.1529, r_hip_yaw: 0.0531, r_hip_roll: -0.1146, r_hip_pitch: 0.6503, r_knee: 0.5807, r_ankle_pitch: 0.0435,
    r_ankle_roll: 0.1335}
- beat: 12.5
  pose: {head_pan: -0.0598, head_tilt: 0.0065, l_shoulder_pitch: 0.7094, l_shoulder_roll: 0.3074, l_elbow: 0.8237, r_shoulder_pitch: 0.6281, r_shoulder_roll: -0.3443, r_elbow: 1.7296, l_hip_yaw: 0.0787,
    l_hip_roll: 0.1622, l_hip_pitch: 0.2806, l_knee: 0.7091, l_ankle_pitch: 0.5277, l_ankle_roll: -0.1506, r_hip_yaw: 0.0505, r_hip_roll: -0.1226, r_hip_pitch: 0.6394, r_knee: 0.5941, r_ankle_pitch: 0.0533,
    r_ankle_roll: 0.1356}
- beat: 12.625
  pose: {head_pan: -0.0602, head_tilt: -0.0031, l_shoulder_pitch: 0.8656, l_shoulder_roll: 0.3195, l_elbow: 0.8616, r_shoulder_pitch: 0.7358, r_shoulder_roll: -0.328, r_elbow: 1.8198, l_hip_yaw: 0.0792,
    l_hip_roll: 0.1534, l_hip_pitch: 0.254, l_knee: 0.7024, l_ankle_pitch: 0.5301, l_ankle_roll: -0.1479, r_hip_yaw: 0.0559, r_hip_roll: -0.1322, r_hip_pitch: 0.6266, r_knee: 0.6106, r_ankle_pitch: 0.0654,
    r_ankle_roll: 0.1386}
- beat: 12.75
  pose: {head_pan: -0.0614, head_tilt: -0.0175, l_shoulder_pitch: 0.9746, l_shoulder_roll: 0.3294, l_elbow: 0.879, r_shoulder_pitch: 0.8237, r_shoulder_roll: -0.3199, r_elbow: 1.8698, l_hip_yaw: 0.0873,
    l_hip_roll: 0.1476, l_hip_pitch: 0.2201, l_knee: 0.6955, l_ankle_pitch: 0.5369, l_ankle_roll: -0.1461, r_hip_yaw: 0.0697, r_hip_roll: -0.139, r_hip_pitch: 0.6108, r_knee: 0.6299, r_ankle_pitch: 0.0806,
    r_ankle_roll: 0.1411}
- beat: 12.875
  pose: {head_pan: -0.0623, head_tilt: -0.0272, l_shoulder_pitch: 1.0321, l_shoulder_roll: 0.3292, l_elbow: 0.8864, r_shoulder_pitch: 0.8684, r_shoulder_roll: -0.3194, r_elbow: 1.8975, l_hip_yaw: 0.0927,
    l_hip_roll: 0.1457, l_hip_pitch: 0.1947, l_knee: 0.6908, l_ankle_pitch: 0.5427, l_ankle_roll: -0.1454, r_hip_yaw: 0.0793, r_hip_roll: -0.1416, r_hip_pitch: 0.5982, r_knee: 0.6443, r_ankle_pitch: 0.0926,
    r_ankle_roll: 0.1423}
- beat: 13
  pose: {head_pan: -0.0626, head_tilt: -0.0323, l_shoulder_pitch: 1.0607, l_shoulder_roll: 0.325, l_elbow: 0.892, r_shoulder_pitch: 0.8898, r_shoulder_roll: -0.3209, r_elbow: 1.9143, l_hip_yaw: 0.095, l_hip_roll: 0.1444,
    l_hip_pitch: 0.1804, l_knee: 0.6881, l_ankle_pitch: 0.5459, l_ankle_roll: -0.1448, r_hip_yaw: 0.0841, r_hip_roll: -0.1432, r_hip_pitch: 0.591, r_knee: 0.6526, r_ankle_pitch: 0.0999, r_ankle_roll: 0.1431}
- beat: 13.125
  pose: {head_pan: -0.0627, head_tilt: -0.0362, l_shoulder_pitch: 1.0839, l_shoulder_roll: 0.3168, l_elbow: 0.9004, r_shoulder_pitch: 0.9068, r_shoulder_roll: -0.3239, r_elbow: 1.9319, l_hip_yaw: 0.0963,
    l_hip_roll: 0.1423, l_hip_pitch: 0.1679, l_knee: 0.6853, l_ankle_pitch: 0.5484, l_ankle_roll: -0.1439, r_hip_yaw: 0.0874, r_hip_roll: -0.1457, r_hip_pitch: 0.5847, r_knee: 0.6602, r_ankle_pitch: 0.1065,
    r_ankle_roll: 0.1443}
- beat: 13.25
  pose: {head_pan: -0.0625, head_tilt: -0.0398, l_shoulder_pitch: 1.1123, l_shoulder_roll: 0.2955, l_elbow: 0.9224, r_shoulder_pitch: 0.9279, r_shoulder_roll: -0.331, r_elbow: 1.9648, l_hip_yaw: 0.0952,
    l_hip_roll: 0.1359, l_hip_pitch: 0.1536, l_knee: 0.6811, l_ankle_pitch: 0.5504, l_ankle_roll: -0.1411, r_hip_yaw: 0.0886, r_hip_roll: -0.1524, r_hip_pitch: 0.5779, r_knee: 0.6702, r_ankle_pitch: 0.1153,
    r_ankle_roll: 0.1472}
- beat: 13.375
  pose: {head_pan: -0.0627, head_tilt: -0.0373, l_shoulder_pitch: 1.1393, l_shoulder_roll: 0.2517, l_elbow: 0.9695, r_shoulder_pitch: 0.9435, r_shoulder_roll: -0.339, r_elbow: 2.0237, l_hip_yaw: 0.0831,
    l_hip_roll: 0.123, l_hip_pitch: 0.1503, l_knee: 0.6765, l_ankle_pitch: 0.5472, l_ankle_roll: -0.1358, r_hip_yaw: 0.077, r_hip_roll: -0.1648, r_hip_pitch: 0.5761, r_knee: 0.6766, r_ankle_pitch: 0.1216,
    r_ankle_roll: 0.1522}
- beat: 13.5
  pose: {head_pan: -0.0609, head_tilt: -0.0267, l_shoulder_pitch: 1.1786, l_shoulder_roll: 0.2014, l_elbow: 1.0144, r_shoulder_pitch: 0.9591, r_shoulder_roll: -0.3247, r_elbow: 2.0903, l_hip_yaw: 0.0572,
    l_hip_roll: 0.1128, l_hip_pitch: 0.1669, l_knee: 0.675, l_ankle_pitch: 0.5375, l_ankle_roll: -0.1316, r_hip_yaw: 0.0488, r_hip_roll: -0.174, r_hip_pitch: 0.5819, r_knee: 0.6729, r_ankle_pitch: 0.1207,
    r_ankle_roll: 0.1553}
- beat: 13.625
  pose: {head_pan: -0.0542, head_tilt: -0.0195, l_shoulder_pitch: 1.2295, l_shoulder_roll: 0.1683, l_elbow: 1.0073, r_shoulder_pitch: 0.9841, r_shoulder_roll: -0.2899, r_elbow: 2.1261, l_hip_yaw: 0.0328,
    l_hip_roll: 0.1084, l_hip_pitch: 0.19, l_knee: 0.6756, l_ankle_pitch: 0.5267, l_ankle_roll: -0.1301, r_hip_yaw: 0.021, r_hip_roll: -0.1774, r_hip_pitch: 0.5909, r_knee: 0.6643, r_ankle_pitch: 0.115,
    r_ankle_roll: 0.1559}
- beat: 13.75
  pose: {head_pan: -0.0505, head_tilt: -0.0157, l_shoulder_pitch: 1.2529, l_shoulder_roll: 0.1588, l_elbow: 1.0001, r_shoulder_pitch: 0.9957, r_shoulder_roll: -0.2648, r_elbow: 2.1374, l_hip_yaw: 0.019,
    l_hip_roll: 0.1071, l_hip_pitch: 0.2052, l_knee: 0.676, l_ankle_pitch: 0.5199, l_ankle_roll: -0.1299, r_hip_yaw: 0.005, r_hip_roll: -0.1783, r_hip_pitch: 0.5976, r_knee: 0.6585, r_ankle_pitch: 0.1105,
    r_ankle_roll: 0.1557}
- beat: 13.875
  pose: {head_pan: -0.0508, head_tilt: -0.0123, l_shoulder_pitch: 1.2486, l_shoulder_roll: 0.1596, l_elbow: 1.0187, r_shoulder_pitch: 0.9928, r_shoulder_roll: -0.252, r_elbow: 2.1452, l_hip_yaw: 0.0136,
    l_hip_roll: 0.1073, l_hip_pitch: 0.2138, l_knee: 0.6763, l_ankle_pitch: 0.5166, l_ankle_roll: -0.1302, r_hip_yaw: -0.0019, r_hip_roll: -0.1778, r_hip_pitch: 0.6019, r_knee: 0.6547, r_ankle_pitch: 0.1074,
    r_ankle_roll: 0.1553}
- beat: 14
  pose: {head_pan: -0.0517, head_tilt: -0.0103, l_shoulder_pitch: 1.2404, l_shoulder_roll: 0.1612, l_elbow: 1.0365, r_shoulder_pitch: 0.9877, r_shoulder_roll: -0.2452, r_elbow: 2.1513, l_hip_yaw: 0.0112,
    l_hip_roll: 0.1078, l_hip_pitch: 0.2186, l_knee: 0.6765, l_ankle_pitch: 0.5149, l_ankle_roll: -0.1306, r_hip_yaw: -0.0051, r_hip_roll: -0.1772, r_hip_pitch: 0.6045, r_knee: 0.6524, r_ankle_pitch: 0.1055,
    r_ankle_roll: 0.1549}
- beat: 14.125
  pose: {head_pan: -0.053, head_tilt: -0.0093, l_shoulder_pitch: 1.2277, l_shoulder_roll: 0.1635, l_elbow: 1.0577, r_shoulder_pitch: 0.9789, r_shoulder_roll: -0.2392, r_elbow: 2.1589, l_hip_yaw: 0.0097,
    l_hip_roll: 0.1087, l_hip_pitch: 0.2227, l_knee: 0.6768, l_ankle_pitch: 0.5136, l_ankle_roll: -0.131, r_hip_yaw: -0.0073, r_hip_roll: -0.1762, r_hip_pitch: 0.6067, r_knee: 0.6504, r_ankle_pitch: 0.1038,
    r_ankle_roll: 0.1543}
- beat: 14.25
  pose: {head_pan: -0.0551, head_tilt: -0.0098, l_shoulder_pitch: 1.2037, l_shoulder_roll: 0.1684, l_elbow: 1.0909, r_shoulder_pitch: 0.9605, r_shoulder_roll: -0.2303, r_elbow: 2.1724, l_hip_yaw: 0.0081,
    l_hip_roll: 0.1105, l_hip_pitch: 0.2275, l_knee: 0.6772, l_ankle_pitch: 0.5123, l_ankle_roll: -0.1319, r_hip_yaw: -0.0098, r_hip_roll: -0.1742, r_hip_pitch: 0.6092, r_knee: 0.6479, r_ankle_pitch: 0.1019,
    r_ankle_roll: 0.1534}
- beat: 14.375
  pose: {head_pan: -0.0569, head_tilt: -0.0166, l_shoulder_pitch: 1.1659, l_shoulder_roll: 0.1811, l_elbow: 1.1207, r_shoulder_pitch: 0.9246, r_shoulder_roll: -0.2195, r_elbow: 2.1884, l_hip_yaw: 0.0089,
    l_hip_roll: 0.1145, l_hip_pitch: 0.2235, l_knee: 0.677, l_ankle_pitch: 0.514, l_ankle_roll: -0.1336, r_hip_yaw: -0.0084, r_hip_roll: -0.1703, r_hip_pitch: 0.6065, r_knee: 0.6497, r_ankle_pitch: 0.1043,
    r_ankle_roll: 0.1517}
- beat: 14.5
  pose: {head_pan: -0.0583, head_tilt: -0.0246, l_shoulder_pitch: 1.1228, l_shoulder_roll: 0.21, l_elbow: 1.1236, r_shoulder_pitch: 0.8756, r_shoulder_roll: -0.2119, r_elbow: 2.1956, l_hip_yaw: 0.0159,
    l_hip_roll: 0.1225, l_hip_pitch: 0.1979, l_knee: 0.6755, l_ankle_pitch: 0.5232, l_ankle_roll: -0.137, r_hip_yaw: 0.0029, r_hip_roll: -0.1628, r_hip_pitch: 0.5911, r_knee: 0.6623, r_ankle_pitch: 0.117,
    r_ankle_roll: 0.1486}
- beat: 14.625
  pose: {head_pan: -0.0609, head_tilt: -0.0227, l_shoulder_pitch: 1.0841, l_shoulder_roll: 0.2441, l_elbow: 1.1145, r_shoulder_pitch: 0.8261, r_shoulder_roll: -0.2179, r_elbow: 2.2072, l_hip_yaw: 0.0227,
    l_hip_roll: 0.1347, l_hip_pitch: 0.1678, l_knee: 0.6746, l_ankle_pitch: 0.5344, l_ankle_roll: -0.1419, r_hip_yaw: 0.0148, r_hip_roll: -0.1511, r_hip_pitch: 0.5719, r_knee: 0.6764, r_ankle_pitch: 0.1321,
    r_ankle_roll: 0.1441}
- beat: 14.75
  pose: {head_pan: -0.0616, head_tilt: -0.0199, l_shoulder_pitch: 1.0574, l_shoulder_roll: 0.2654, l_elbow: 1.1067, r_shoulder_pitch: 0.7979, r_shoulder_roll: -0.2325, r_elbow: 2.2215, l_hip_yaw: 0.023,
    l_hip_roll: 0.141, l_hip_pitch: 0.1531, l_knee: 0.6739, l_ankle_pitch: 0.5395, l_ankle_roll: -0.1444, r_hip_yaw: 0.0177, r_hip_roll: -0.1451, r_hip_pitch: 0.562, r_knee: 0.6838, r_ankle_pitch: 0.1406,
    r_ankle_roll: 0.1417}
- beat: 14.875
  pose: {head_pan: -0.0608, head_tilt: -0.0195, l_shoulder_pitch: 1.0452, l_shoulder_roll: 0.278, l_elbow: 1.1008, r_shoulder_pitch: 0.7938, r_shoulder_roll: -0.2421, r_elbow: 2.2282, l_hip_yaw: 0.0226,
    l_hip_roll: 0.1416, l_hip_pitch: 0.1492, l_knee: 0.6732, l_ankle_pitch: 0.5405, l_ankle_roll: -0.1448, r_hip_yaw: 0.0179, r_hip_roll: -0.1445, r_hip_pitch: 0.5596, r_knee: 0.6863, r_ankle_pitch: 0.1432,
    r_ankle_roll: 0.1414}
- beat: 15
  pose: {head_pan: -0.0605, head_tilt: -0.0201, l_shoulder_pitch: 1.0417, l_shoulder_roll: 0.2849, l_elbow: 1.0963, r_shoulder_pitch: 0.7975, r_shoulder_roll: -0.2469, r_elbow: 2.2308, l_hip_yaw: 0.0224,
    l_hip_roll: 0.1412, l_hip_pitch: 0.1489, l_knee: 0.6728, l_ankle_pitch: 0.5403, l_ankle_roll: -0.1447, r_hip_yaw: 0.0177, r_hip_roll: -0.1449, r_hip_pitch: 0.5597, r_knee: 0.6867, r_ankle_pitch: 0.1435,
    r_ankle_roll: 0.1415}
- beat: 15.125
  pose: {head_pan: -0.0606, head_tilt: -0.0212, l_shoulder_pitch: 1.0404, l_shoulder_roll: 0.2908, l_elbow: 1.0913, r_shoulder_pitch: 0.8031, r_shoulder_roll: -0.2515, r_elbow: 2.2331, l_hip_yaw: 0.0219,
    l_hip_roll: 0.1406, l_hip_pitch: 0.1495, l_knee: 0.6726, l_ankle_pitch: 0.5399, l_ankle_roll: -0.1446, r_hip_yaw: 0.0171, r_hip_roll: -0.1455, r_hip_pitch: 0.5602, r_knee: 0.6867, r_ankle_pitch: 0.1434,
    r_ankle_roll: 0.1416}
- beat: 15.25
  pose: {head_pan: -0.0618, head_tilt: -0.0237, l_shoulder_pitch: 1.043, l_shoulder_roll: 0.297, l_elbow: 1.0822, r_shoulder_pitch: 0.815, r_shoulder_roll: -0.2592, r_elbow: 2.237, l_hip_yaw: 0.0199, l_hip_roll: 0.1394,
    l_hip_pitch: 0.1518, l_knee: 0.6723, l_ankle_pitch: 0.5387, l_ankle_roll: -0.1442, r_hip_yaw: 0.0147, r_hip_roll: -0.1467, r_hip_pitch: 0.5615, r_knee: 0.686, r_ankle_pitch: 0.1427, r_ankle_roll: 0.1419}
- beat: 15.375
  pose: {head_pan: -0.0662, head_tilt: -0.0266, l_shoulder_pitch: 1.0536, l_shoulder_roll: 0.2966, l_elbow: 1.0705, r_shoulder_pitch: 0.8258, r_shoulder_roll: -0.2753, r_elbow: 2.246, l_hip_yaw: 0.0111,
    l_hip_roll: 0.1372, l_hip_pitch: 0.1562, l_knee: 0.672, l_ankle_pitch: 0.5358, l_ankle_roll: -0.1434, r_hip_yaw: 0.0053, r_hip_roll: -0.1487, r_hip_pitch: 0.5624, r_knee: 0.6853, r_ankle_pitch: 0.143,
    r_ankle_roll: 0.1426}
- beat: 15.5
  pose: {head_pan: -0.0726, head_tilt: -0.0255, l_shoulder_pitch: 1.0686, l_shoulder_roll: 0.2924, l_elbow: 1.0703, r_shoulder_pitch: 0.8153, r_shoulder_roll: -0.3105, r_elbow: 2.2549, l_hip_yaw: -0.01,
    l_hip_roll: 0.1339, l_hip_pitch: 0.1624, l_knee: 0.6711, l_ankle_pitch: 0.5307, l_ankle_roll: -0.142, r_hip_yaw: -0.0163, r_hip_roll: -0.1519, r_hip_pitch: 0.5614, r_knee: 0.6856, r_ankle_pitch: 0.1462,
    r_ankle_roll: 0.1437}
- beat: 15.625
  pose: {head_pan: -0.0756, head_tilt: -0.0297, l_shoulder_pitch: 1.0828, l_shoulder_roll: 0.3027, l_elbow: 1.0777, r_shoulder_pitch: 0.8135, r_shoulder_roll: -0.3607, r_elbow: 2.2566, l_hip_yaw: -0.034,
    l_hip_roll: 0.1296, l_hip_pitch: 0.1673, l_knee: 0.6694, l_ankle_pitch: 0.5251, l_ankle_roll: -0.1405, r_hip_yaw: -0.0406, r_hip_roll: -0.1562, r_hip_pitch: 0.5595, r_knee: 0.6875, r_ankle_pitch: 0.1512,
    r_ankle_roll: 0.1453}
- beat: 15.75
  pose: {head_pan: -0.0772, head_tilt: -0.0414, l_shoulder_pitch: 1.0974, l_shoulder_roll: 0.3199, l_elbow: 1.0733, r_shoulder_pitch: 0.8371, r_shoulder_roll: -0.4214, r_elbow: 2.2691, l_hip_yaw: -0.054,
    l_hip_roll: 0.1276, l_hip_pitch: 0.1672, l_knee: 0.6682, l_ankle_pitch: 0.5222, l_ankle_roll: -0.1399, r_hip_yaw: -0.0601, r_hip_roll: -0.1584, r_hip_pitch: 0.5546, r_knee: 0.691, r_ankle_pitch: 0.1576,
    r_ankle_roll: 0.1461}
- beat: 15.875
  pose: {head_pan: -0.0782, head_tilt: -0.0499, l_shoulder_pitch: 1.1063, l_shoulder_roll: 0.3319, l_elbow: 1.0665, r_shoulder_pitch: 0.858, r_shoulder_roll: -0.4687, r_elbow: 2.2808, l_hip_yaw: -0.0667,
    l_hip_roll: 0.1277, l_hip_pitch: 0.1652, l_knee: 0.6678, l_ankle_pitch: 0.5213, l_ankle_roll: -0.14, r_hip_yaw: -0.0721, r_hip_roll: -0.1585, r_hip_pitch: 0.5498, r_knee: 0.6937, r_ankle_pitch: 0.1627,
    r_ankle_roll: 0.1462}
- beat: 16
  pose: {head_pan: -0.0787, head_tilt: -0.054, l_shoulder_pitch: 1.1102, l_shoulder_roll: 0.338, l_elbow: 1.0626, r_shoulder_pitch: 0.8693, r_shoulder_roll: -0.494, r_elbow: 2.2865, l_hip_yaw: -0.073, l_hip_roll: 0.1281,
    l_hip_pitch: 0.1637, l_knee: 0.6678, l_ankle_pitch: 0.5211, l_ankle_roll: -0.1401, r_hip_yaw: -0.0778, r_hip_roll: -0.1582, r_hip_pitch: 0.5469, r_knee: 0.6953, r_ankle_pitch: 0.1655, r_ankle_roll: 0.1462}
