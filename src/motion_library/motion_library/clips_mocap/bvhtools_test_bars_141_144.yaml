# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_141_144
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 141-144, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0107, head_tilt: -0.127, l_shoulder_pitch: 1.0921, l_shoulder_roll: 0.1006, l_elbow: 0.4915, r_shoulder_pitch: -0.108, r_shoulder_roll: -0.4088, r_elbow: 1.2395, l_hip_yaw: 0.4976,
    l_hip_roll: 0.1038, l_hip_pitch: 0.0605, l_knee: 0.6601, l_ankle_pitch: 0.6261, l_ankle_roll: -0.1358, r_hip_yaw: 0.4886, r_hip_roll: -0.2327, r_hip_pitch: 0.635, r_knee: 0.6691, r_ankle_pitch: 0.0612,
    r_ankle_roll: 0.2007}
- beat: 0.125
  pose: {head_pan: 0.0016, head_tilt: -0.1277, l_shoulder_pitch: 1.0942, l_shoulder_roll: 0.1018, l_elbow: 0.4856, r_shoulder_pitch: -0.09, r_shoulder_roll: -0.407, r_elbow: 1.2234, l_hip_yaw: 0.4676, l_hip_roll: 0.0975,
    l_hip_pitch: 0.0738, l_knee: 0.663, l_ankle_pitch: 0.6197, l_ankle_roll: -0.132, r_hip_yaw: 0.4574, r_hip_roll: -0.2332, r_hip_pitch: 0.6347, r_knee: 0.6646, r_ankle_pitch: 0.0612, r_ankle_roll: 0.1989}
- beat: 0.25
  pose: {head_pan: -0.0087, head_tilt: -0.1294, l_shoulder_pitch: 1.0969, l_shoulder_roll: 0.1035, l_elbow: 0.4825, r_shoulder_pitch: -0.0739, r_shoulder_roll: -0.408, r_elbow: 1.2074, l_hip_yaw: 0.4323,
    l_hip_roll: 0.0907, l_hip_pitch: 0.0899, l_knee: 0.6661, l_ankle_pitch: 0.6119, l_ankle_roll: -0.1278, r_hip_yaw: 0.4206, r_hip_roll: -0.2337, r_hip_pitch: 0.6348, r_knee: 0.6595, r_ankle_pitch: 0.0612,
    r_ankle_roll: 0.1968}
- beat: 0.375
  pose: {head_pan: -0.0199, head_tilt: -0.1328, l_shoulder_pitch: 1.1021, l_shoulder_roll: 0.1056, l_elbow: 0.4829, r_shoulder_pitch: -0.0644, r_shoulder_roll: -0.4132, r_elbow: 1.2022, l_hip_yaw: 0.3936,
    l_hip_roll: 0.0836, l_hip_pitch: 0.1104, l_knee: 0.67, l_ankle_pitch: 0.6027, l_ankle_roll: -0.1236, r_hip_yaw: 0.3797, r_hip_roll: -0.2342, r_hip_pitch: 0.6365, r_knee: 0.6521, r_ankle_pitch: 0.0599,
    r_ankle_roll: 0.1946}
- beat: 0.5
  pose: {head_pan: -0.0312, head_tilt: -0.1379, l_shoulder_pitch: 1.1094, l_shoulder_roll: 0.1087, l_elbow: 0.4835, r_shoulder_pitch: -0.059, r_shoulder_roll: -0.4211, r_elbow: 1.2062, l_hip_yaw: 0.3547,
    l_hip_roll: 0.0765, l_hip_pitch: 0.1335, l_knee: 0.6741, l_ankle_pitch: 0.5928, l_ankle_roll: -0.1195, r_hip_yaw: 0.3383, r_hip_roll: -0.2351, r_hip_pitch: 0.6397, r_knee: 0.6433, r_ankle_pitch: 0.0572,
    r_ankle_roll: 0.1926}
- beat: 0.625
  pose: {head_pan: -0.0416, head_tilt: -0.1447, l_shoulder_pitch: 1.1169, l_shoulder_roll: 0.1122, l_elbow: 0.4837, r_shoulder_pitch: -0.0556, r_shoulder_roll: -0.4301, r_elbow: 1.2136, l_hip_yaw: 0.3171,
    l_hip_roll: 0.0687, l_hip_pitch: 0.1564, l_knee: 0.677, l_ankle_pitch: 0.5822, l_ankle_roll: -0.1155, r_hip_yaw: 0.298, r_hip_roll: -0.2376, r_hip_pitch: 0.6441, r_knee: 0.6354, r_ankle_pitch: 0.0546,
    r_ankle_roll: 0.1915}
- beat: 0.75
  pose: {head_pan: -0.0501, head_tilt: -0.1518, l_shoulder_pitch: 1.1215, l_shoulder_roll: 0.1141, l_elbow: 0.4854, r_shoulder_pitch: -0.0542, r_shoulder_roll: -0.4374, r_elbow: 1.2208, l_hip_yaw: 0.2796,
    l_hip_roll: 0.0602, l_hip_pitch: 0.1764, l_knee: 0.6776, l_ankle_pitch: 0.5711, l_ankle_roll: -0.1114, r_hip_yaw: 0.2582, r_hip_roll: -0.2415, r_hip_pitch: 0.6483, r_knee: 0.6305, r_ankle_pitch: 0.0541,
    r_ankle_roll: 0.191}
- beat: 0.875
  pose: {head_pan: -0.0555, head_tilt: -0.1574, l_shoulder_pitch: 1.1211, l_shoulder_roll: 0.1125, l_elbow: 0.4886, r_shoulder_pitch: -0.0534, r_shoulder_roll: -0.4401, r_elbow: 1.2274, l_hip_yaw: 0.24,
    l_hip_roll: 0.0519, l_hip_pitch: 0.1914, l_knee: 0.6754, l_ankle_pitch: 0.5594, l_ankle_roll: -0.1077, r_hip_yaw: 0.2172, r_hip_roll: -0.2456, r_hip_pitch: 0.6505, r_knee: 0.6302, r_ankle_pitch: 0.0574,
    r_ankle_roll: 0.1907}
- beat: 1
  pose: {head_pan: -0.058, head_tilt: -0.1607, l_shoulder_pitch: 1.1174, l_shoulder_roll: 0.1103, l_elbow: 0.4915, r_shoulder_pitch: -0.0473, r_shoulder_roll: -0.4385, r_elbow: 1.2314, l_hip_yaw: 0.199,
    l_hip_roll: 0.0459, l_hip_pitch: 0.2019, l_knee: 0.6716, l_ankle_pitch: 0.548, l_ankle_roll: -0.1049, r_hip_yaw: 0.1755, r_hip_roll: -0.248, r_hip_pitch: 0.6501, r_knee: 0.6335, r_ankle_pitch: 0.064,
    r_ankle_roll: 0.1899}
- beat: 1.125
  pose: {head_pan: -0.0581, head_tilt: -0.1619, l_shoulder_pitch: 1.113, l_shoulder_roll: 0.1137, l_elbow: 0.4907, r_shoulder_pitch: -0.0311, r_shoulder_roll: -0.4321, r_elbow: 1.2316, l_hip_yaw: 0.16,
    l_hip_roll: 0.0441, l_hip_pitch: 0.2072, l_knee: 0.6677, l_ankle_pitch: 0.5383, l_ankle_roll: -0.104, r_hip_yaw: 0.1369, r_hip_roll: -0.247, r_hip_pitch: 0.6465, r_knee: 0.6393, r_ankle_pitch: 0.073,
    r_ankle_roll: 0.188}
- beat: 1.25
  pose: {head_pan: -0.0573, head_tilt: -0.1619, l_shoulder_pitch: 1.1105, l_shoulder_roll: 0.1242, l_elbow: 0.485, r_shoulder_pitch: -0.0103, r_shoulder_roll: -0.4219, r_elbow: 1.2319, l_hip_yaw: 0.1263,
    l_hip_roll: 0.0465, l_hip_pitch: 0.2086, l_knee: 0.6646, l_ankle_pitch: 0.531, l_ankle_roll: -0.1049, r_hip_yaw: 0.1042, r_hip_roll: -0.2426, r_hip_pitch: 0.6406, r_knee: 0.6459, r_ankle_pitch: 0.0825,
    r_ankle_roll: 0.185}
- beat: 1.375
  pose: {head_pan: -0.0567, head_tilt: -0.1609, l_shoulder_pitch: 1.111, l_shoulder_roll: 0.1394, l_elbow: 0.4781, r_shoulder_pitch: 0.0063, r_shoulder_roll: -0.4103, r_elbow: 1.2353, l_hip_yaw: 0.0997,
    l_hip_roll: 0.0519, l_hip_pitch: 0.2078, l_knee: 0.6629, l_ankle_pitch: 0.5264, l_ankle_roll: -0.1072, r_hip_yaw: 0.0789, r_hip_roll: -0.2358, r_hip_pitch: 0.6339, r_knee: 0.6518, r_ankle_pitch: 0.0911,
    r_ankle_roll: 0.1814}
- beat: 1.5
  pose: {head_pan: -0.0568, head_tilt: -0.1596, l_shoulder_pitch: 1.1133, l_shoulder_roll: 0.1542, l_elbow: 0.4753, r_shoulder_pitch: 0.0142, r_shoulder_roll: -0.4006, r_elbow: 1.24, l_hip_yaw: 0.0798,
    l_hip_roll: 0.0581, l_hip_pitch: 0.2067, l_knee: 0.6621, l_ankle_pitch: 0.5235, l_ankle_roll: -0.1097, r_hip_yaw: 0.06, r_hip_roll: -0.2289, r_hip_pitch: 0.628, r_knee: 0.656, r_ankle_pitch: 0.0979,
    r_ankle_roll: 0.1779}
- beat: 1.625
  pose: {head_pan: -0.0575, head_tilt: -0.1585, l_shoulder_pitch: 1.1163, l_shoulder_roll: 0.1645, l_elbow: 0.4762, r_shoulder_pitch: 0.0134, r_shoulder_roll: -0.3947, r_elbow: 1.2432, l_hip_yaw: 0.0659,
    l_hip_roll: 0.0634, l_hip_pitch: 0.2062, l_knee: 0.6618, l_ankle_pitch: 0.5217, l_ankle_roll: -0.1119, r_hip_yaw: 0.0468, r_hip_roll: -0.2231, r_hip_pitch: 0.6237, r_knee: 0.6585, r_ankle_pitch: 0.1025,
    r_ankle_roll: 0.1752}
- beat: 1.75
  pose: {head_pan: -0.0585, head_tilt: -0.1578, l_shoulder_pitch: 1.1193, l_shoulder_roll: 0.1691, l_elbow: 0.4797, r_shoulder_pitch: 0.0075, r_shoulder_roll: -0.3921, r_elbow: 1.2443, l_hip_yaw: 0.0569,
    l_hip_roll: 0.0675, l_hip_pitch: 0.2067, l_knee: 0.6621, l_ankle_pitch: 0.5206, l_ankle_roll: -0.1135, r_hip_yaw: 0.0381, r_hip_roll: -0.2186, r_hip_pitch: 0.621, r_knee: 0.6594, r_ankle_pitch: 0.105,
    r_ankle_roll: 0.1732}
- beat: 1.875
  pose: {head_pan: -0.0596, head_tilt: -0.1576, l_shoulder_pitch: 1.1222, l_shoulder_roll: 0.1692, l_elbow: 0.485, r_shoulder_pitch: 0.001, r_shoulder_roll: -0.3921, r_elbow: 1.2449, l_hip_yaw: 0.0508,
    l_hip_roll: 0.0705, l_hip_pitch: 0.2078, l_knee: 0.6626, l_ankle_pitch: 0.5199, l_ankle_roll: -0.1145, r_hip_yaw: 0.0319, r_hip_roll: -0.2154, r_hip_pitch: 0.6196, r_knee: 0.6593, r_ankle_pitch: 0.1063,
    r_ankle_roll: 0.172}
- beat: 2
  pose: {head_pan: -0.0603, head_tilt: -0.158, l_shoulder_pitch: 1.1252, l_shoulder_roll: 0.1665, l_elbow: 0.4907, r_shoulder_pitch: -0.0019, r_shoulder_roll: -0.3947, r_elbow: 1.2449, l_hip_yaw: 0.0456,
    l_hip_roll: 0.0724, l_hip_pitch: 0.2094, l_knee: 0.6631, l_ankle_pitch: 0.5191, l_ankle_roll: -0.1151, r_hip_yaw: 0.0268, r_hip_roll: -0.2133, r_hip_pitch: 0.6186, r_knee: 0.6588, r_ankle_pitch: 0.1069,
    r_ankle_roll: 0.1712}
- beat: 2.125
  pose: {head_pan: -0.0606, head_tilt: -0.1588, l_shoulder_pitch: 1.1288, l_shoulder_roll: 0.1633, l_elbow: 0.4949, r_shoulder_pitch: 0.0015, r_shoulder_roll: -0.3977, r_elbow: 1.2429, l_hip_yaw: 0.0403,
    l_hip_roll: 0.0738, l_hip_pitch: 0.2111, l_knee: 0.6637, l_ankle_pitch: 0.5181, l_ankle_roll: -0.1155, r_hip_yaw: 0.0214, r_hip_roll: -0.2118, r_hip_pitch: 0.6178, r_knee: 0.6583, r_ankle_pitch: 0.1074,
    r_ankle_roll: 0.1707}
- beat: 2.25
  pose: {head_pan: -0.0603, head_tilt: -0.1598, l_shoulder_pitch: 1.1326, l_shoulder_roll: 0.1626, l_elbow: 0.4969, r_shoulder_pitch: 0.0125, r_shoulder_roll: -0.3997, r_elbow: 1.2389, l_hip_yaw: 0.035,
    l_hip_roll: 0.074, l_hip_pitch: 0.2134, l_knee: 0.6639, l_ankle_pitch: 0.5166, l_ankle_roll: -0.1155, r_hip_yaw: 0.0159, r_hip_roll: -0.2114, r_hip_pitch: 0.6178, r_knee: 0.6578, r_ankle_pitch: 0.1074,
    r_ankle_roll: 0.1705}
- beat: 2.375
  pose: {head_pan: -0.0595, head_tilt: -0.1612, l_shoulder_pitch: 1.1357, l_shoulder_roll: 0.167, l_elbow: 0.4976, r_shoulder_pitch: 0.0277, r_shoulder_roll: -0.4009, r_elbow: 1.2348, l_hip_yaw: 0.0319,
    l_hip_roll: 0.0717, l_hip_pitch: 0.2169, l_knee: 0.6635, l_ankle_pitch: 0.5145, l_ankle_roll: -0.1148, r_hip_yaw: 0.0123, r_hip_roll: -0.2137, r_hip_pitch: 0.62, r_knee: 0.6569, r_ankle_pitch: 0.1062,
    r_ankle_roll: 0.1712}
- beat: 2.5
  pose: {head_pan: -0.0591, head_tilt: -0.1629, l_shoulder_pitch: 1.1359, l_shoulder_roll: 0.1777, l_elbow: 0.4954, r_shoulder_pitch: 0.0415, r_shoulder_roll: -0.4014, r_elbow: 1.2342, l_hip_yaw: 0.0341,
    l_hip_roll: 0.0665, l_hip_pitch: 0.22, l_knee: 0.6622, l_ankle_pitch: 0.5127, l_ankle_roll: -0.1132, r_hip_yaw: 0.0137, r_hip_roll: -0.2189, r_hip_pitch: 0.6243, r_knee: 0.656, r_ankle_pitch: 0.1038,
    r_ankle_roll: 0.1729}
- beat: 2.625
  pose: {head_pan: -0.0598, head_tilt: -0.1648, l_shoulder_pitch: 1.1305, l_shoulder_roll: 0.191, l_elbow: 0.4913, r_shoulder_pitch: 0.0519, r_shoulder_roll: -0.4009, r_elbow: 1.2357, l_hip_yaw: 0.0412,
    l_hip_roll: 0.0602, l_hip_pitch: 0.22, l_knee: 0.6604, l_ankle_pitch: 0.5123, l_ankle_roll: -0.1113, r_hip_yaw: 0.0204, r_hip_roll: -0.2254, r_hip_pitch: 0.6283, r_knee: 0.6565, r_ankle_pitch: 0.1019,
    r_ankle_roll: 0.1751}
- beat: 2.75
  pose: {head_pan: -0.0611, head_tilt: -0.1666, l_shoulder_pitch: 1.1151, l_shoulder_roll: 0.2033, l_elbow: 0.4903, r_shoulder_pitch: 0.0561, r_shoulder_roll: -0.3986, r_elbow: 1.2352, l_hip_yaw: 0.0523,
    l_hip_roll: 0.0528, l_hip_pitch: 0.2126, l_knee: 0.6573, l_ankle_pitch: 0.5141, l_ankle_roll: -0.109, r_hip_yaw: 0.0321, r_hip_roll: -0.2334, r_hip_pitch: 0.6291, r_knee: 0.6611, r_ankle_pitch: 0.1032,
    r_ankle_roll: 0.1779}
- beat: 2.875
  pose: {head_pan: -0.0621, head_tilt: -0.1674, l_shoulder_pitch: 1.0953, l_shoulder_roll: 0.2129, l_elbow: 0.4934, r_shoulder_pitch: 0.0526, r_shoulder_roll: -0.3958, r_elbow: 1.2345, l_hip_yaw: 0.0639,
    l_hip_roll: 0.0434, l_hip_pitch: 0.199, l_knee: 0.6527, l_ankle_pitch: 0.5172, l_ankle_roll: -0.1061, r_hip_yaw: 0.0453, r_hip_roll: -0.2437, r_hip_pitch: 0.6272, r_knee: 0.6702, r_ankle_pitch: 0.1085,
    r_ankle_roll: 0.1816}
- beat: 3
  pose: {head_pan: -0.0627, head_tilt: -0.1662, l_shoulder_pitch: 1.078, l_shoulder_roll: 0.2166, l_elbow: 0.4958, r_shoulder_pitch: 0.0437, r_shoulder_roll: -0.3947, r_elbow: 1.2362, l_hip_yaw: 0.0736,
    l_hip_roll: 0.0307, l_hip_pitch: 0.181, l_knee: 0.6463, l_ankle_pitch: 0.5204, l_ankle_roll: -0.1019, r_hip_yaw: 0.0574, r_hip_roll: -0.2574, r_hip_pitch: 0.6232, r_knee: 0.6837, r_ankle_pitch: 0.1175,
    r_ankle_roll: 0.1867}
- beat: 3.125
  pose: {head_pan: -0.0631, head_tilt: -0.1636, l_shoulder_pitch: 1.0663, l_shoulder_roll: 0.2143, l_elbow: 0.4965, r_shoulder_pitch: 0.0373, r_shoulder_roll: -0.3946, r_elbow: 1.2377, l_hip_yaw: 0.0797,
    l_hip_roll: 0.0158, l_hip_pitch: 0.1627, l_knee: 0.6393, l_ankle_pitch: 0.5227, l_ankle_roll: -0.0968, r_hip_yaw: 0.066, r_hip_roll: -0.2735, r_hip_pitch: 0.6188, r_knee: 0.6989, r_ankle_pitch: 0.128,
    r_ankle_roll: 0.1927}
- beat: 3.25
  pose: {head_pan: -0.0627, head_tilt: -0.1614, l_shoulder_pitch: 1.0603, l_shoulder_roll: 0.2068, l_elbow: 0.4999, r_shoulder_pitch: 0.0342, r_shoulder_roll: -0.3913, r_elbow: 1.238, l_hip_yaw: 0.0788,
    l_hip_roll: 0.0006, l_hip_pitch: 0.1472, l_knee: 0.6326, l_ankle_pitch: 0.5233, l_ankle_roll: -0.0917, r_hip_yaw: 0.0675, r_hip_roll: -0.2896, r_hip_pitch: 0.6142, r_knee: 0.7138, r_ankle_pitch: 0.1391,
    r_ankle_roll: 0.1987}
- beat: 3.375
  pose: {head_pan: -0.0615, head_tilt: -0.1608, l_shoulder_pitch: 1.0566, l_shoulder_roll: 0.1986, l_elbow: 0.5052, r_shoulder_pitch: 0.0304, r_shoulder_roll: -0.3839, r_elbow: 1.2414, l_hip_yaw: 0.0713,
    l_hip_roll: -0.012, l_hip_pitch: 0.1355, l_knee: 0.6271, l_ankle_pitch: 0.5225, l_ankle_roll: -0.0875, r_hip_yaw: 0.062, r_hip_roll: -0.3027, r_hip_pitch: 0.6094, r_knee: 0.7271, r_ankle_pitch: 0.15,
    r_ankle_roll: 0.2034}
- beat: 3.5
  pose: {head_pan: -0.0602, head_tilt: -0.1612, l_shoulder_pitch: 1.0538, l_shoulder_roll: 0.197, l_elbow: 0.5065, r_shoulder_pitch: 0.0295, r_shoulder_roll: -0.3776, r_elbow: 1.2474, l_hip_yaw: 0.0601,
    l_hip_roll: -0.0188, l_hip_pitch: 0.1273, l_knee: 0.6238, l_ankle_pitch: 0.5215, l_ankle_roll: -0.0854, r_hip_yaw: 0.0525, r_hip_roll: -0.3099, r_hip_pitch: 0.6041, r_knee: 0.7372, r_ankle_pitch: 0.1594,
    r_ankle_roll: 0.2057}
- beat: 3.625
  pose: {head_pan: -0.0599, head_tilt: -0.1612, l_shoulder_pitch: 1.0529, l_shoulder_roll: 0.2045, l_elbow: 0.5005, r_shoulder_pitch: 0.0341, r_shoulder_roll: -0.3756, r_elbow: 1.2489, l_hip_yaw: 0.0483,
    l_hip_roll: -0.0179, l_hip_pitch: 0.1221, l_knee: 0.6231, l_ankle_pitch: 0.5213, l_ankle_roll: -0.086, r_hip_yaw: 0.0422, r_hip_roll: -0.3088, r_hip_pitch: 0.5976, r_knee: 0.743, r_ankle_pitch: 0.1666,
    r_ankle_roll: 0.2049}
- beat: 3.75
  pose: {head_pan: -0.061, head_tilt: -0.1605, l_shoulder_pitch: 1.0545, l_shoulder_roll: 0.2162, l_elbow: 0.4922, r_shoulder_pitch: 0.0367, r_shoulder_roll: -0.3743, r_elbow: 1.2443, l_hip_yaw: 0.0334,
    l_hip_roll: -0.0077, l_hip_pitch: 0.1197, l_knee: 0.6255, l_ankle_pitch: 0.5218, l_ankle_roll: -0.0898, r_hip_yaw: 0.0286, r_hip_roll: -0.2979, r_hip_pitch: 0.5892, r_knee: 0.7444, r_ankle_pitch: 0.172,
    r_ankle_roll: 0.2004}
- beat: 3.875
  pose: {head_pan: -0.0621, head_tilt: -0.1598, l_shoulder_pitch: 1.0578, l_shoulder_roll: 0.224, l_elbow: 0.4881, r_shoulder_pitch: 0.0293, r_shoulder_roll: -0.3721, r_elbow: 1.2383, l_hip_yaw: 0.0119,
    l_hip_roll: 0.008, l_hip_pitch: 0.1205, l_knee: 0.6296, l_ankle_pitch: 0.5218, l_ankle_roll: -0.0955, r_hip_yaw: 0.0081, r_hip_roll: -0.2813, r_hip_pitch: 0.579, r_knee: 0.7428, r_ankle_pitch: 0.1771,
    r_ankle_roll: 0.1938}
- beat: 4
  pose: {head_pan: -0.0621, head_tilt: -0.1591, l_shoulder_pitch: 1.0617, l_shoulder_roll: 0.2247, l_elbow: 0.4881, r_shoulder_pitch: 0.0172, r_shoulder_roll: -0.3732, r_elbow: 1.2333, l_hip_yaw: -0.0154,
    l_hip_roll: 0.0228, l_hip_pitch: 0.1253, l_knee: 0.6338, l_ankle_pitch: 0.5199, l_ankle_roll: -0.1008, r_hip_yaw: -0.0188, r_hip_roll: -0.2657, r_hip_pitch: 0.5699, r_knee: 0.7395, r_ankle_pitch: 0.1815,
    r_ankle_roll: 0.1878}
- beat: 4.125
  pose: {head_pan: -0.0614, head_tilt: -0.1573, l_shoulder_pitch: 1.0656, l_shoulder_roll: 0.2227, l_elbow: 0.4892, r_shoulder_pitch: 0.0117, r_shoulder_roll: -0.3804, r_elbow: 1.227, l_hip_yaw: -0.0427,
    l_hip_roll: 0.0332, l_hip_pitch: 0.1355, l_knee: 0.6371, l_ankle_pitch: 0.5155, l_ankle_roll: -0.1045, r_hip_yaw: -0.0468, r_hip_roll: -0.2549, r_hip_pitch: 0.5657, r_knee: 0.7341, r_ankle_pitch: 0.1828,
    r_ankle_roll: 0.1836}
- beat: 4.25
  pose: {head_pan: -0.0612, head_tilt: -0.1544, l_shoulder_pitch: 1.0676, l_shoulder_roll: 0.2243, l_elbow: 0.4897, r_shoulder_pitch: 0.0136, r_shoulder_roll: -0.391, r_elbow: 1.2218, l_hip_yaw: -0.0645,
    l_hip_roll: 0.0392, l_hip_pitch: 0.1491, l_knee: 0.639, l_ankle_pitch: 0.5097, l_ankle_roll: -0.1067, r_hip_yaw: -0.0702, r_hip_roll: -0.2487, r_hip_pitch: 0.567, r_knee: 0.7274, r_ankle_pitch: 0.1808,
    r_ankle_roll: 0.1812}
- beat: 4.375
  pose: {head_pan: -0.0622, head_tilt: -0.1524, l_shoulder_pitch: 1.0644, l_shoulder_roll: 0.2315, l_elbow: 0.4892, r_shoulder_pitch: 0.0141, r_shoulder_roll: -0.3985, r_elbow: 1.2215, l_hip_yaw: -0.0791,
    l_hip_roll: 0.0434, l_hip_pitch: 0.1598, l_knee: 0.64, l_ankle_pitch: 0.5051, l_ankle_roll: -0.1085, r_hip_yaw: -0.0864, r_hip_roll: -0.2445, r_hip_pitch: 0.5693, r_knee: 0.7223, r_ankle_pitch: 0.1786,
    r_ankle_roll: 0.1795}
- beat: 4.5
  pose: {head_pan: -0.0636, head_tilt: -0.1517, l_shoulder_pitch: 1.0565, l_shoulder_roll: 0.2413, l_elbow: 0.4893, r_shoulder_pitch: 0.0087, r_shoulder_roll: -0.3983, r_elbow: 1.2229, l_hip_yaw: -0.09,
    l_hip_roll: 0.0474, l_hip_pitch: 0.1652, l_knee: 0.6405, l_ankle_pitch: 0.5025, l_ankle_roll: -0.1102, r_hip_yaw: -0.0979, r_hip_roll: -0.2405, r_hip_pitch: 0.5694, r_knee: 0.7202, r_ankle_pitch: 0.1788,
    r_ankle_roll: 0.1778}
- beat: 4.625
  pose: {head_pan: -0.0639, head_tilt: -0.1508, l_shoulder_pitch: 1.0465, l_shoulder_roll: 0.2494, l_elbow: 0.4903, r_shoulder_pitch: -0.0006, r_shoulder_roll: -0.3926, r_elbow: 1.2242, l_hip_yaw: -0.0997,
    l_hip_roll: 0.049, l_hip_pitch: 0.1674, l_knee: 0.64, l_ankle_pitch: 0.5006, l_ankle_roll: -0.1113, r_hip_yaw: -0.1079, r_hip_roll: -0.2391, r_hip_pitch: 0.5684, r_knee: 0.7206, r_ankle_pitch: 0.1809,
    r_ankle_roll: 0.177}
- beat: 4.75
  pose: {head_pan: -0.063, head_tilt: -0.1487, l_shoulder_pitch: 1.037, l_shoulder_roll: 0.2542, l_elbow: 0.4912, r_shoulder_pitch: -0.0071, r_shoulder_roll: -0.3889, r_elbow: 1.2248, l_hip_yaw: -0.1097,
    l_hip_roll: 0.0468, l_hip_pitch: 0.1698, l_knee: 0.6384, l_ankle_pitch: 0.4977, l_ankle_roll: -0.1109, r_hip_yaw: -0.1182, r_hip_roll: -0.2417, r_hip_pitch: 0.5689, r_knee: 0.722, r_ankle_pitch: 0.183,
    r_ankle_roll: 0.1777}
- beat: 4.875
  pose: {head_pan: -0.0617, head_tilt: -0.1455, l_shoulder_pitch: 1.0316, l_shoulder_roll: 0.2574, l_elbow: 0.4913, r_shoulder_pitch: -0.0049, r_shoulder_roll: -0.3889, r_elbow: 1.2232, l_hip_yaw: -0.119,
    l_hip_roll: 0.0415, l_hip_pitch: 0.1751, l_knee: 0.636, l_ankle_pitch: 0.4932, l_ankle_roll: -0.1094, r_hip_yaw: -0.1285, r_hip_roll: -0.2474, r_hip_pitch: 0.5724, r_knee: 0.7227, r_ankle_pitch: 0.1835,
    r_ankle_roll: 0.1797}
- beat: 5
  pose: {head_pan: -0.0606, head_tilt: -0.1419, l_shoulder_pitch: 1.0321, l_shoulder_roll: 0.2599, l_elbow: 0.4887, r_shoulder_pitch: 0.0021, r_shoulder_roll: -0.387, r_elbow: 1.2208, l_hip_yaw: -0.128,
    l_hip_roll: 0.0369, l_hip_pitch: 0.1836, l_knee: 0.6337, l_ankle_pitch: 0.4877, l_ankle_roll: -0.1082, r_hip_yaw: -0.1391, r_hip_roll: -0.2525, r_hip_pitch: 0.5785, r_knee: 0.7214, r_ankle_pitch: 0.1818,
    r_ankle_roll: 0.1813}
- beat: 5.125
  pose: {head_pan: -0.0589, head_tilt: -0.1389, l_shoulder_pitch: 1.0371, l_shoulder_roll: 0.2591, l_elbow: 0.4834, r_shoulder_pitch: 0.0033, r_shoulder_roll: -0.3798, r_elbow: 1.2202, l_hip_yaw: -0.1377,
    l_hip_roll: 0.035, l_hip_pitch: 0.1944, l_knee: 0.6319, l_ankle_pitch: 0.4817, l_ankle_roll: -0.108, r_hip_yaw: -0.1508, r_hip_roll: -0.2547, r_hip_pitch: 0.5853, r_knee: 0.7184, r_ankle_pitch: 0.1788,
    r_ankle_roll: 0.182}
- beat: 5.25
  pose: {head_pan: -0.0563, head_tilt: -0.1371, l_shoulder_pitch: 1.0396, l_shoulder_roll: 0.2539, l_elbow: 0.4796, r_shoulder_pitch: -0.0056, r_shoulder_roll: -0.3728, r_elbow: 1.223, l_hip_yaw: -0.1486,
    l_hip_roll: 0.0339, l_hip_pitch: 0.2038, l_knee: 0.6302, l_ankle_pitch: 0.4763, l_ankle_roll: -0.1079, r_hip_yaw: -0.1633, r_hip_roll: -0.2562, r_hip_pitch: 0.5905, r_knee: 0.716, r_ankle_pitch: 0.177,
    r_ankle_roll: 0.1825}
- beat: 5.375
  pose: {head_pan: -0.0538, head_tilt: -0.1363, l_shoulder_pitch: 1.0358, l_shoulder_roll: 0.2451, l_elbow: 0.4795, r_shoulder_pitch: -0.0186, r_shoulder_roll: -0.3713, r_elbow: 1.2239, l_hip_yaw: -0.1584,
    l_hip_roll: 0.0322, l_hip_pitch: 0.2101, l_knee: 0.6287, l_ankle_pitch: 0.4722, l_ankle_roll: -0.1075, r_hip_yaw: -0.1743, r_hip_roll: -0.2583, r_hip_pitch: 0.5936, r_knee: 0.7151, r_ankle_pitch: 0.1768,
    r_ankle_roll: 0.1834}
- beat: 5.5
  pose: {head_pan: -0.0523, head_tilt: -0.1364, l_shoulder_pitch: 1.0296, l_shoulder_roll: 0.2378, l_elbow: 0.481, r_shoulder_pitch: -0.0275, r_shoulder_roll: -0.3731, r_elbow: 1.2198, l_hip_yaw: -0.1647,
    l_hip_roll: 0.0313, l_hip_pitch: 0.214, l_knee: 0.6279, l_ankle_pitch: 0.4698, l_ankle_roll: -0.1071, r_hip_yaw: -0.1813, r_hip_roll: -0.2595, r_hip_pitch: 0.5954, r_knee: 0.7144, r_ankle_pitch: 0.1767,
    r_ankle_roll: 0.1841}
- beat: 5.625
  pose: {head_pan: -0.0515, head_tilt: -0.1369, l_shoulder_pitch: 1.0259, l_shoulder_roll: 0.2375, l_elbow: 0.4808, r_shoulder_pitch: -0.0303, r_shoulder_roll: -0.3741, r_elbow: 1.2151, l_hip_yaw: -0.164,
    l_hip_roll: 0.0325, l_hip_pitch: 0.2159, l_knee: 0.6281, l_ankle_pitch: 0.4695, l_ankle_roll: -0.1075, r_hip_yaw: -0.181, r_hip_roll: -0.2582, r_hip_pitch: 0.5967, r_knee: 0.7129, r_ankle_pitch: 0.1754,
    r_ankle_roll: 0.1837}
- beat: 5.75
  pose: {head_pan: -0.0493, head_tilt: -0.1372, l_shoulder_pitch: 1.0255, l_shoulder_roll: 0.2446, l_elbow: 0.4772, r_shoulder_pitch: -0.0298, r_shoulder_roll: -0.371, r_elbow: 1.2139, l_hip_yaw: -0.1557,
    l_hip_roll: 0.0363, l_hip_pitch: 0.2159, l_knee: 0.6295, l_ankle_pitch: 0.4714, l_ankle_roll: -0.1087, r_hip_yaw: -0.1728, r_hip_roll: -0.2538, r_hip_pitch: 0.5977, r_knee: 0.7106, r_ankle_pitch: 0.1726,
    r_ankle_roll: 0.1819}
- beat: 5.875
  pose: {head_pan: -0.0422, head_tilt: -0.1356, l_shoulder_pitch: 1.0268, l_shoulder_roll: 0.2563, l_elbow: 0.4707, r_shoulder_pitch: -0.0302, r_shoulder_roll: -0.3627, r_elbow: 1.2145, l_hip_yaw: -0.1393,
    l_hip_roll: 0.0433, l_hip_pitch: 0.2133, l_knee: 0.6321, l_ankle_pitch: 0.4761, l_ankle_roll: -0.111, r_hip_yaw: -0.1561, r_hip_roll: -0.2459, r_hip_pitch: 0.5977, r_knee: 0.7074, r_ankle_pitch: 0.1688,
    r_ankle_roll: 0.1786}
- beat: 6
  pose: {head_pan: -0.0291, head_tilt: -0.1305, l_shoulder_pitch: 1.0285, l_shoulder_roll: 0.2665, l_elbow: 0.464, r_shoulder_pitch: -0.0343, r_shoulder_roll: -0.3518, r_elbow: 1.2148, l_hip_yaw: -0.1168,
    l_hip_roll: 0.0542, l_hip_pitch: 0.2081, l_knee: 0.6365, l_ankle_pitch: 0.4837, l_ankle_roll: -0.1145, r_hip_yaw: -0.1329, r_hip_roll: -0.2338, r_hip_pitch: 0.5958, r_knee: 0.7033, r_ankle_pitch: 0.1642,
    r_ankle_roll: 0.1739}
- beat: 6.125
  pose: {head_pan: -0.0127, head_tilt: -0.1235, l_shoulder_pitch: 1.0313, l_shoulder_roll: 0.2696, l_elbow: 0.4608, r_shoulder_pitch: -0.0406, r_shoulder_roll: -0.3442, r_elbow: 1.2139, l_hip_yaw: -0.0899,
    l_hip_roll: 0.0692, l_hip_pitch: 0.202, l_knee: 0.6429, l_ankle_pitch: 0.4934, l_ankle_roll: -0.1192, r_hip_yaw: -0.1051, r_hip_roll: -0.2177, r_hip_pitch: 0.5926, r_knee: 0.6972, r_ankle_pitch: 0.1583,
    r_ankle_roll: 0.1681}
- beat: 6.25
  pose: {head_pan: 0.002, head_tilt: -0.1189, l_shoulder_pitch: 1.0356, l_shoulder_roll: 0.2657, l_elbow: 0.4621, r_shoulder_pitch: -0.0425, r_shoulder_roll: -0.3445, r_elbow: 1.2117, l_hip_yaw: -0.0577,
    l_hip_roll: 0.0872, l_hip_pitch: 0.197, l_knee: 0.6513, l_ankle_pitch: 0.5046, l_ankle_roll: -0.1246, r_hip_yaw: -0.0722, r_hip_roll: -0.1988, r_hip_pitch: 0.5898, r_knee: 0.6884, r_ankle_pitch: 0.1497,
    r_ankle_roll: 0.1617}
- beat: 6.375
  pose: {head_pan: 0.0118, head_tilt: -0.1182, l_shoulder_pitch: 1.0405, l_shoulder_roll: 0.2594, l_elbow: 0.4661, r_shoulder_pitch: -0.0367, r_shoulder_roll: -0.3512, r_elbow: 1.2102, l_hip_yaw: -0.0191,
    l_hip_roll: 0.1056, l_hip_pitch: 0.1932, l_knee: 0.6608, l_ankle_pitch: 0.5169, l_ankle_roll: -0.1301, r_hip_yaw: -0.0332, r_hip_roll: -0.1799, r_hip_pitch: 0.589, r_knee: 0.6774, r_ankle_pitch: 0.1381,
    r_ankle_roll: 0.1557}
- beat: 6.5
  pose: {head_pan: 0.0162, head_tilt: -0.1202, l_shoulder_pitch: 1.0447, l_shoulder_roll: 0.2527, l_elbow: 0.4719, r_shoulder_pitch: -0.0274, r_shoulder_roll: -0.359, r_elbow: 1.2109, l_hip_yaw: 0.0251,
    l_hip_roll: 0.1222, l_hip_pitch: 0.19, l_knee: 0.6702, l_ankle_pitch: 0.5295, l_ankle_roll: -0.1351, r_hip_yaw: 0.011, r_hip_roll: -0.1636, r_hip_pitch: 0.5907, r_knee: 0.6658, r_ankle_pitch: 0.1247,
    r_ankle_roll: 0.151}
- beat: 6.625
  pose: {head_pan: 0.0176, head_tilt: -0.1218, l_shoulder_pitch: 1.0485, l_shoulder_roll: 0.2446, l_elbow: 0.4803, r_shoulder_pitch: -0.0218, r_shoulder_roll: -0.3634, r_elbow: 1.2124, l_hip_yaw: 0.0703,
    l_hip_roll: 0.1349, l_hip_pitch: 0.1869, l_knee: 0.6783, l_ankle_pitch: 0.5414, l_ankle_roll: -0.1391, r_hip_yaw: 0.0559, r_hip_roll: -0.1518, r_hip_pitch: 0.5942, r_knee: 0.6553, r_ankle_pitch: 0.1113,
    r_ankle_roll: 0.148}
- beat: 6.75
  pose: {head_pan: 0.0177, head_tilt: -0.1206, l_shoulder_pitch: 1.0525, l_shoulder_roll: 0.2333, l_elbow: 0.4912, r_shoulder_pitch: -0.0239, r_shoulder_roll: -0.3648, r_elbow: 1.213, l_hip_yaw: 0.1118,
    l_hip_roll: 0.1414, l_hip_pitch: 0.1842, l_knee: 0.6838, l_ankle_pitch: 0.5513, l_ankle_roll: -0.1411, r_hip_yaw: 0.0969, r_hip_roll: -0.1469, r_hip_pitch: 0.5993, r_knee: 0.6472, r_ankle_pitch: 0.0996,
    r_ankle_roll: 0.1476}
- beat: 6.875
  pose: {head_pan: 0.0173, head_tilt: -0.116, l_shoulder_pitch: 1.0574, l_shoulder_roll: 0.2194, l_elbow: 0.503, r_shoulder_pitch: -0.0289, r_shoulder_roll: -0.3676, r_elbow: 1.212, l_hip_yaw: 0.1478, l_hip_roll: 0.1407,
    l_hip_pitch: 0.1826, l_knee: 0.6868, l_ankle_pitch: 0.5584, l_ankle_roll: -0.1406, r_hip_yaw: 0.1321, r_hip_roll: -0.1493, r_hip_pitch: 0.6059, r_knee: 0.641, r_ankle_pitch: 0.0894, r_ankle_roll: 0.1498}
- beat: 7
  pose: {head_pan: 0.016, head_tilt: -0.1094, l_shoulder_pitch: 1.0647, l_shoulder_roll: 0.2072, l_elbow: 0.5131, r_shoulder_pitch: -0.0287, r_shoulder_roll: -0.3732, r_elbow: 1.2088, l_hip_yaw: 0.1779,
    l_hip_roll: 0.1316, l_hip_pitch: 0.1833, l_knee: 0.6874, l_ankle_pitch: 0.5623, l_ankle_roll: -0.1374, r_hip_yaw: 0.1609, r_hip_roll: -0.1603, r_hip_pitch: 0.6148, r_knee: 0.6363, r_ankle_pitch: 0.0799,
    r_ankle_roll: 0.155}
- beat: 7.125
  pose: {head_pan: 0.0136, head_tilt: -0.1042, l_shoulder_pitch: 1.0746, l_shoulder_roll: 0.1994, l_elbow: 0.519, r_shoulder_pitch: -0.0224, r_shoulder_roll: -0.3784, r_elbow: 1.2062, l_hip_yaw: 0.204,
    l_hip_roll: 0.1171, l_hip_pitch: 0.1861, l_knee: 0.6867, l_ankle_pitch: 0.564, l_ankle_roll: -0.1324, r_hip_yaw: 0.1853, r_hip_roll: -0.1767, r_hip_pitch: 0.6253, r_knee: 0.6319, r_ankle_pitch: 0.0706,
    r_ankle_roll: 0.162}
- beat: 7.25
  pose: {head_pan: 0.0098, head_tilt: -0.1025, l_shoulder_pitch: 1.0866, l_shoulder_roll: 0.1982, l_elbow: 0.5188, r_shoulder_pitch: -0.0124, r_shoulder_roll: -0.3808, r_elbow: 1.2081, l_hip_yaw: 0.2261,
    l_hip_roll: 0.0995, l_hip_pitch: 0.1907, l_knee: 0.6854, l_ankle_pitch: 0.5641, l_ankle_roll: -0.1265, r_hip_yaw: 0.2054, r_hip_roll: -0.1961, r_hip_pitch: 0.6366, r_knee: 0.6275, r_ankle_pitch: 0.0613,
    r_ankle_roll: 0.1697}
- beat: 7.375
  pose: {head_pan: 0.0052, head_tilt: -0.1027, l_shoulder_pitch: 1.0972, l_shoulder_roll: 0.2027, l_elbow: 0.5152, r_shoulder_pitch: -0.0014, r_shoulder_roll: -0.3805, r_elbow: 1.2115, l_hip_yaw: 0.2458,
    l_hip_roll: 0.083, l_hip_pitch: 0.1962, l_knee: 0.6847, l_ankle_pitch: 0.564, l_ankle_roll: -0.1212, r_hip_yaw: 0.2231, r_hip_roll: -0.2142, r_hip_pitch: 0.6474, r_knee: 0.6226, r_ankle_pitch: 0.0522,
    r_ankle_roll: 0.1769}
- beat: 7.5
  pose: {head_pan: 0.0006, head_tilt: -0.1034, l_shoulder_pitch: 1.1036, l_shoulder_roll: 0.213, l_elbow: 0.5094, r_shoulder_pitch: 0.0075, r_shoulder_roll: -0.3764, r_elbow: 1.2128, l_hip_yaw: 0.2633,
    l_hip_roll: 0.0718, l_hip_pitch: 0.201, l_knee: 0.685, l_ankle_pitch: 0.5646, l_ankle_roll: -0.118, r_hip_yaw: 0.2389, r_hip_roll: -0.2272, r_hip_pitch: 0.656, r_knee: 0.6175, r_ankle_pitch: 0.044,
    r_ankle_roll: 0.182}
- beat: 7.625
  pose: {head_pan: -0.0032, head_tilt: -0.1049, l_shoulder_pitch: 1.1057, l_shoulder_roll: 0.2254, l_elbow: 0.5029, r_shoulder_pitch: 0.0115, r_shoulder_roll: -0.3703, r_elbow: 1.2131, l_hip_yaw: 0.2789,
    l_hip_roll: 0.0662, l_hip_pitch: 0.2027, l_knee: 0.6857, l_ankle_pitch: 0.5663, l_ankle_roll: -0.1167, r_hip_yaw: 0.2535, r_hip_roll: -0.2344, r_hip_pitch: 0.6613, r_knee: 0.6141, r_ankle_pitch: 0.0382,
    r_ankle_roll: 0.1849}
- beat: 7.75
  pose: {head_pan: -0.0054, head_tilt: -0.1076, l_shoulder_pitch: 1.104, l_shoulder_roll: 0.2357, l_elbow: 0.4972, r_shoulder_pitch: 0.0091, r_shoulder_roll: -0.3657, r_elbow: 1.2149, l_hip_yaw: 0.2911,
    l_hip_roll: 0.0658, l_hip_pitch: 0.1973, l_knee: 0.6849, l_ankle_pitch: 0.5691, l_ankle_roll: -0.1172, r_hip_yaw: 0.2661, r_hip_roll: -0.2362, r_hip_pitch: 0.6615, r_knee: 0.6156, r_ankle_pitch: 0.0378,
    r_ankle_roll: 0.1858}
- beat: 7.875
  pose: {head_pan: -0.0066, head_tilt: -0.1104, l_shoulder_pitch: 1.1008, l_shoulder_roll: 0.2403, l_elbow: 0.4945, r_shoulder_pitch: 0.003, r_shoulder_roll: -0.3645, r_elbow: 1.2182, l_hip_yaw: 0.2987,
    l_hip_roll: 0.0682, l_hip_pitch: 0.1847, l_knee: 0.6818, l_ankle_pitch: 0.5722, l_ankle_roll: -0.1184, r_hip_yaw: 0.2756, r_hip_roll: -0.235, r_hip_pitch: 0.6567, r_knee: 0.6227, r_ankle_pitch: 0.043,
    r_ankle_roll: 0.1857}
- beat: 8
  pose: {head_pan: -0.0076, head_tilt: -0.1105, l_shoulder_pitch: 1.0992, l_shoulder_roll: 0.237, l_elbow: 0.4979, r_shoulder_pitch: -0.0036, r_shoulder_roll: -0.3641, r_elbow: 1.2195, l_hip_yaw: 0.3002,
    l_hip_roll: 0.0718, l_hip_pitch: 0.1692, l_knee: 0.6774, l_ankle_pitch: 0.5747, l_ankle_roll: -0.1196, r_hip_yaw: 0.2798, r_hip_roll: -0.232, r_hip_pitch: 0.6493, r_knee: 0.6329, r_ankle_pitch: 0.0518,
    r_ankle_roll: 0.1849}
- beat: 8.125
  pose: {head_pan: -0.0081, head_tilt: -0.1082, l_shoulder_pitch: 1.0999, l_shoulder_roll: 0.2271, l_elbow: 0.5073, r_shoulder_pitch: -0.0089, r_shoulder_roll: -0.3612, r_elbow: 1.2165, l_hip_yaw: 0.2954,
    l_hip_roll: 0.0749, l_hip_pitch: 0.1575, l_knee: 0.6738, l_ankle_pitch: 0.5756, l_ankle_roll: -0.1204, r_hip_yaw: 0.2772, r_hip_roll: -0.2286, r_hip_pitch: 0.6423, r_knee: 0.6418, r_ankle_pitch: 0.0603,
    r_ankle_roll: 0.1837}
- beat: 8.25
  pose: {head_pan: -0.0075, head_tilt: -0.1058, l_shoulder_pitch: 1.1003, l_shoulder_roll: 0.2146, l_elbow: 0.5199, r_shoulder_pitch: -0.0126, r_shoulder_roll: -0.3578, r_elbow: 1.2131, l_hip_yaw: 0.2859,
    l_hip_roll: 0.0766, l_hip_pitch: 0.1536, l_knee: 0.672, l_ankle_pitch: 0.5747, l_ankle_roll: -0.1205, r_hip_yaw: 0.2687, r_hip_roll: -0.2259, r_hip_pitch: 0.6382, r_knee: 0.6463, r_ankle_pitch: 0.0656,
    r_ankle_roll: 0.1825}
- beat: 8.375
  pose: {head_pan: -0.0066, head_tilt: -0.1037, l_shoulder_pitch: 1.1024, l_shoulder_roll: 0.2075, l_elbow: 0.5313, r_shoulder_pitch: -0.0122, r_shoulder_roll: -0.3535, r_elbow: 1.2143, l_hip_yaw: 0.2761,
    l_hip_roll: 0.0791, l_hip_pitch: 0.1608, l_knee: 0.6742, l_ankle_pitch: 0.5725, l_ankle_roll: -0.121, r_hip_yaw: 0.2581, r_hip_roll: -0.2222, r_hip_pitch: 0.6388, r_knee: 0.6426, r_ankle_pitch: 0.0642,
    r_ankle_roll: 0.1807}
- beat: 8.5
  pose: {head_pan: -0.0069, head_tilt: -0.1019, l_shoulder_pitch: 1.1098, l_shoulder_roll: 0.2103, l_elbow: 0.5363, r_shoulder_pitch: -0.0058, r_shoulder_roll: -0.3464, r_elbow: 1.2197, l_hip_yaw: 0.2696,
    l_hip_roll: 0.0846, l_hip_pitch: 0.1784, l_knee: 0.6812, l_ankle_pitch: 0.5703, l_ankle_roll: -0.1229, r_hip_yaw: 0.2492, r_hip_roll: -0.2154, r_hip_pitch: 0.6439, r_knee: 0.6305, r_ankle_pitch: 0.0554,
    r_ankle_roll: 0.1778}
- beat: 8.625
  pose: {head_pan: -0.0084, head_tilt: -0.1009, l_shoulder_pitch: 1.1202, l_shoulder_roll: 0.2183, l_elbow: 0.5323, r_shoulder_pitch: 0.0017, r_shoulder_roll: -0.3382, r_elbow: 1.2272, l_hip_yaw: 0.2669,
    l_hip_roll: 0.0927, l_hip_pitch: 0.1997, l_knee: 0.6906, l_ankle_pitch: 0.569, l_ankle_roll: -0.126, r_hip_yaw: 0.2433, r_hip_roll: -0.2064, r_hip_pitch: 0.6508, r_knee: 0.6149, r_ankle_pitch: 0.0434,
    r_ankle_roll: 0.1741}
- beat: 8.75
  pose: {head_pan: -0.0107, head_tilt: -0.0996, l_shoulder_pitch: 1.1282, l_shoulder_roll: 0.2236, l_elbow: 0.5264, r_shoulder_pitch: 0.0024, r_shoulder_roll: -0.3335, r_elbow: 1.2345, l_hip_yaw: 0.2646,
    l_hip_roll: 0.1012, l_hip_pitch: 0.2183, l_knee: 0.6994, l_ankle_pitch: 0.5683, l_ankle_roll: -0.129, r_hip_yaw: 0.2384, r_hip_roll: -0.1972, r_hip_pitch: 0.6566, r_knee: 0.6014, r_ankle_pitch: 0.0333,
    r_ankle_roll: 0.1704}
- beat: 8.875
  pose: {head_pan: -0.0139, head_tilt: -0.0959, l_shoulder_pitch: 1.1318, l_shoulder_roll: 0.2229, l_elbow: 0.5276, r_shoulder_pitch: -0.0037, r_shoulder_roll: -0.3355, r_elbow: 1.2395, l_hip_yaw: 0.2608,
    l_hip_roll: 0.1086, l_hip_pitch: 0.2319, l_knee: 0.706, l_ankle_pitch: 0.5678, l_ankle_roll: -0.1315, r_hip_yaw: 0.2328, r_hip_roll: -0.1889, r_hip_pitch: 0.6601, r_knee: 0.5921, r_ankle_pitch: 0.0268,
    r_ankle_roll: 0.1673}
- beat: 9
  pose: {head_pan: -0.0177, head_tilt: -0.0907, l_shoulder_pitch: 1.1322, l_shoulder_roll: 0.2176, l_elbow: 0.5348, r_shoulder_pitch: -0.0077, r_shoulder_roll: -0.3432, r_elbow: 1.241, l_hip_yaw: 0.2551,
    l_hip_roll: 0.1151, l_hip_pitch: 0.2417, l_knee: 0.711, l_ankle_pitch: 0.5673, l_ankle_roll: -0.1335, r_hip_yaw: 0.2258, r_hip_roll: -0.1817, r_hip_pitch: 0.6616, r_knee: 0.5859, r_ankle_pitch: 0.0232,
    r_ankle_roll: 0.1647}
- beat: 9.125
  pose: {head_pan: -0.0224, head_tilt: -0.0856, l_shoulder_pitch: 1.1285, l_shoulder_roll: 0.2082, l_elbow: 0.5438, r_shoulder_pitch: -0.006, r_shoulder_roll: -0.3527, r_elbow: 1.2406, l_hip_yaw: 0.2465,
    l_hip_roll: 0.1205, l_hip_pitch: 0.2479, l_knee: 0.7142, l_ankle_pitch: 0.5663, l_ankle_roll: -0.1348, r_hip_yaw: 0.2168, r_hip_roll: -0.1753, r_hip_pitch: 0.6612, r_knee: 0.5827, r_ankle_pitch: 0.0225,
    r_ankle_roll: 0.1624}
- beat: 9.25
  pose: {head_pan: -0.028, head_tilt: -0.081, l_shoulder_pitch: 1.1179, l_shoulder_roll: 0.1976, l_elbow: 0.5529, r_shoulder_pitch: -0.0033, r_shoulder_roll: -0.3596, r_elbow: 1.2426, l_hip_yaw: 0.2349,
    l_hip_roll: 0.1251, l_hip_pitch: 0.2507, l_knee: 0.7153, l_ankle_pitch: 0.5648, l_ankle_roll: -0.1359, r_hip_yaw: 0.2053, r_hip_roll: -0.1695, r_hip_pitch: 0.6589, r_knee: 0.5825, r_ankle_pitch: 0.0245,
    r_ankle_roll: 0.1602}
- beat: 9.375
  pose: {head_pan: -0.0343, head_tilt: -0.0769, l_shoulder_pitch: 1.0932, l_shoulder_roll: 0.1881, l_elbow: 0.5593, r_shoulder_pitch: -0.0039, r_shoulder_roll: -0.3611, r_elbow: 1.2466, l_hip_yaw: 0.2198,
    l_hip_roll: 0.1292, l_hip_pitch: 0.2471, l_knee: 0.7131, l_ankle_pitch: 0.5628, l_ankle_roll: -0.1369, r_hip_yaw: 0.1913, r_hip_roll: -0.1642, r_hip_pitch: 0.6534, r_knee: 0.5872, r_ankle_pitch: 0.0312,
    r_ankle_roll: 0.158}
- beat: 9.5
  pose: {head_pan: -0.0411, head_tilt: -0.0737, l_shoulder_pitch: 1.0546, l_shoulder_roll: 0.1811, l_elbow: 0.5604, r_shoulder_pitch: -0.0089, r_shoulder_roll: -0.358, r_elbow: 1.2491, l_hip_yaw: 0.2023,
    l_hip_roll: 0.1339, l_hip_pitch: 0.2364, l_knee: 0.7081, l_ankle_pitch: 0.5613, l_ankle_roll: -0.1381, r_hip_yaw: 0.1761, r_hip_roll: -0.1584, r_hip_pitch: 0.6441, r_knee: 0.5968, r_ankle_pitch: 0.0427,
    r_ankle_roll: 0.1554}
- beat: 9.625
  pose: {head_pan: -0.0474, head_tilt: -0.0718, l_shoulder_pitch: 1.0008, l_shoulder_roll: 0.1788, l_elbow: 0.5551, r_shoulder_pitch: -0.0202, r_shoulder_roll: -0.3508, r_elbow: 1.2495, l_hip_yaw: 0.1819,
    l_hip_roll: 0.1394, l_hip_pitch: 0.2165, l_knee: 0.7002, l_ankle_pitch: 0.5607, l_ankle_roll: -0.1399, r_hip_yaw: 0.1595, r_hip_roll: -0.1519, r_hip_pitch: 0.6295, r_knee: 0.6127, r_ankle_pitch: 0.0605,
    r_ankle_roll: 0.1523}
- beat: 9.75
  pose: {head_pan: -0.0516, head_tilt: -0.0704, l_shoulder_pitch: 0.9394, l_shoulder_roll: 0.1808, l_elbow: 0.5484, r_shoulder_pitch: -0.0338, r_shoulder_roll: -0.3443, r_elbow: 1.2496, l_hip_yaw: 0.1588,
    l_hip_roll: 0.1436, l_hip_pitch: 0.1933, l_knee: 0.6911, l_ankle_pitch: 0.5603, l_ankle_roll: -0.1414, r_hip_yaw: 0.1406, r_hip_roll: -0.1467, r_hip_pitch: 0.613, r_knee: 0.6316, r_ankle_pitch: 0.0812,
    r_ankle_roll: 0.1495}
- beat: 9.875
  pose: {head_pan: -0.0526, head_tilt: -0.0694, l_shoulder_pitch: 0.8754, l_shoulder_roll: 0.1884, l_elbow: 0.5492, r_shoulder_pitch: -0.0417, r_shoulder_roll: -0.3447, r_elbow: 1.2488, l_hip_yaw: 0.1325,
    l_hip_roll: 0.1433, l_hip_pitch: 0.1763, l_knee: 0.6828, l_ankle_pitch: 0.558, l_ankle_roll: -0.1413, r_hip_yaw: 0.1177, r_hip_roll: -0.1458, r_hip_pitch: 0.5997, r_knee: 0.648, r_ankle_pitch: 0.0997,
    r_ankle_roll: 0.1483}
- beat: 10
  pose: {head_pan: -0.0523, head_tilt: -0.0681, l_shoulder_pitch: 0.8093, l_shoulder_roll: 0.2012, l_elbow: 0.5653, r_shoulder_pitch: -0.0434, r_shoulder_roll: -0.3548, r_elbow: 1.2495, l_hip_yaw: 0.1037,
    l_hip_roll: 0.1394, l_hip_pitch: 0.1707, l_knee: 0.6765, l_ankle_pitch: 0.5527, l_ankle_roll: -0.1399, r_hip_yaw: 0.0902, r_hip_roll: -0.1485, r_hip_pitch: 0.5926, r_knee: 0.6583, r_ankle_pitch: 0.1127,
    r_ankle_roll: 0.1483}
- beat: 10.125
  pose: {head_pan: -0.052, head_tilt: -0.0649, l_shoulder_pitch: 0.7395, l_shoulder_roll: 0.2217, l_elbow: 0.6026, r_shoulder_pitch: -0.0402, r_shoulder_roll: -0.3764, r_elbow: 1.2553, l_hip_yaw: 0.0735,
    l_hip_roll: 0.1345, l_hip_pitch: 0.1785, l_knee: 0.6726, l_ankle_pitch: 0.5445, l_ankle_roll: -0.1382, r_hip_yaw: 0.059, r_hip_roll: -0.1521, r_hip_pitch: 0.5926, r_knee: 0.6608, r_ankle_pitch: 0.1188,
    r_ankle_roll: 0.1487}
- beat: 10.25
  pose: {head_pan: -0.0516, head_tilt: -0.0589, l_shoulder_pitch: 0.6656, l_shoulder_roll: 0.2534, l_elbow: 0.6551, r_shoulder_pitch: -0.0295, r_shoulder_roll: -0.405, r_elbow: 1.2606, l_hip_yaw: 0.0463,
    l_hip_roll: 0.1306, l_hip_pitch: 0.1956, l_knee: 0.6704, l_ankle_pitch: 0.5347, l_ankle_roll: -0.137, r_hip_yaw: 0.0292, r_hip_roll: -0.1548, r_hip_pitch: 0.5986, r_knee: 0.6572, r_ankle_pitch: 0.1187,
    r_ankle_roll: 0.1489}
- beat: 10.375
  pose: {head_pan: -0.0508, head_tilt: -0.0491, l_shoulder_pitch: 0.588, l_shoulder_roll: 0.2963, l_elbow: 0.7068, r_shoulder_pitch: -0.0125, r_shoulder_roll: -0.4354, r_elbow: 1.2615, l_hip_yaw: 0.0266,
    l_hip_roll: 0.1289, l_hip_pitch: 0.2177, l_knee: 0.6693, l_ankle_pitch: 0.525, l_ankle_roll: -0.1367, r_hip_yaw: 0.0058, r_hip_roll: -0.1555, r_hip_pitch: 0.6093, r_knee: 0.6493, r_ankle_pitch: 0.1137,
    r_ankle_roll: 0.1484}
- beat: 10.5
  pose: {head_pan: -0.0499, head_tilt: -0.0349, l_shoulder_pitch: 0.5117, l_shoulder_roll: 0.3433, l_elbow: 0.7393, r_shoulder_pitch: 0.0014, r_shoulder_roll: -0.4636, r_elbow: 1.2633, l_hip_yaw: 0.0145,
    l_hip_roll: 0.1298, l_hip_pitch: 0.241, l_knee: 0.6691, l_ankle_pitch: 0.5167, l_ankle_roll: -0.1375, r_hip_yaw: -0.0106, r_hip_roll: -0.1537, r_hip_pitch: 0.6221, r_knee: 0.6391, r_ankle_pitch: 0.1059,
    r_ankle_roll: 0.1472}
- beat: 10.625
  pose: {head_pan: -0.0489, head_tilt: -0.018, l_shoulder_pitch: 0.4468, l_shoulder_roll: 0.3883, l_elbow: 0.7431, r_shoulder_pitch: 0.0064, r_shoulder_roll: -0.4849, r_elbow: 1.2712, l_hip_yaw: 0.0083,
    l_hip_roll: 0.1336, l_hip_pitch: 0.2643, l_knee: 0.67, l_ankle_pitch: 0.5098, l_ankle_roll: -0.1394, r_hip_yaw: -0.0212, r_hip_roll: -0.1492, r_hip_pitch: 0.6356, r_knee: 0.6276, r_ankle_pitch: 0.0963,
    r_ankle_roll: 0.145}
- beat: 10.75
  pose: {head_pan: -0.0481, head_tilt: -0.0011, l_shoulder_pitch: 0.4013, l_shoulder_roll: 0.4272, l_elbow: 0.7218, r_shoulder_pitch: 0.0074, r_shoulder_roll: -0.4957, r_elbow: 1.2845, l_hip_yaw: 0.0065,
    l_hip_roll: 0.1389, l_hip_pitch: 0.2885, l_knee: 0.6722, l_ankle_pitch: 0.5039, l_ankle_roll: -0.1419, r_hip_yaw: -0.0275, r_hip_roll: -0.1431, r_hip_pitch: 0.6499, r_knee: 0.6145, r_ankle_pitch: 0.0848,
    r_ankle_roll: 0.1422}
- beat: 10.875
  pose: {head_pan: -0.0477, head_tilt: 0.0132, l_shoulder_pitch: 0.3746, l_shoulder_roll: 0.4557, l_elbow: 0.6887, r_shoulder_pitch: 0.015, r_shoulder_roll: -0.4976, r_elbow: 1.2988, l_hip_yaw: 0.0075,
    l_hip_roll: 0.1443, l_hip_pitch: 0.3137, l_knee: 0.6756, l_ankle_pitch: 0.4985, l_ankle_roll: -0.1444, r_hip_yaw: -0.031, r_hip_roll: -0.137, r_hip_pitch: 0.665, r_knee: 0.6002, r_ankle_pitch: 0.0717,
    r_ankle_roll: 0.1395}
- beat: 11
  pose: {head_pan: -0.048, head_tilt: 0.0232, l_shoulder_pitch: 0.3637, l_shoulder_roll: 0.471, l_elbow: 0.657, r_shoulder_pitch: 0.0365, r_shoulder_roll: -0.4945, r_elbow: 1.3124, l_hip_yaw: 0.0105, l_hip_roll: 0.1488,
    l_hip_pitch: 0.3379, l_knee: 0.6802, l_ankle_pitch: 0.4939, l_ankle_roll: -0.1465, r_hip_yaw: -0.0322, r_hip_roll: -0.1317, r_hip_pitch: 0.6793, r_knee: 0.586, r_ankle_pitch: 0.058, r_ankle_roll: 0.1373}
- beat: 11.125
  pose: {head_pan: -0.0484, head_tilt: 0.029, l_shoulder_pitch: 0.3628, l_shoulder_roll: 0.4746, l_elbow: 0.6353, r_shoulder_pitch: 0.0708, r_shoulder_roll: -0.4892, r_elbow: 1.3232, l_hip_yaw: 0.0145,
    l_hip_roll: 0.1535, l_hip_pitch: 0.3582, l_knee: 0.6859, l_ankle_pitch: 0.4911, l_ankle_roll: -0.1483, r_hip_yaw: -0.0314, r_hip_roll: -0.1266, r_hip_pitch: 0.6904, r_knee: 0.5735, r_ankle_pitch: 0.0458,
    r_ankle_roll: 0.1354}
- beat: 11.25
  pose: {head_pan: -0.0484, head_tilt: 0.0319, l_shoulder_pitch: 0.3703, l_shoulder_roll: 0.4647, l_elbow: 0.6267, r_shoulder_pitch: 0.1122, r_shoulder_roll: -0.4775, r_elbow: 1.3278, l_hip_yaw: 0.0186,
    l_hip_roll: 0.161, l_hip_pitch: 0.3733, l_knee: 0.6933, l_ankle_pitch: 0.4907, l_ankle_roll: -0.151, r_hip_yaw: -0.0294, r_hip_roll: -0.1188, r_hip_pitch: 0.6966, r_knee: 0.5631, r_ankle_pitch: 0.0362,
    r_ankle_roll: 0.1328}
- beat: 11.375
  pose: {head_pan: -0.0478, head_tilt: 0.0348, l_shoulder_pitch: 0.3792, l_shoulder_roll: 0.443, l_elbow: 0.6273, r_shoulder_pitch: 0.1503, r_shoulder_roll: -0.4577, r_elbow: 1.3274, l_hip_yaw: 0.0228,
    l_hip_roll: 0.1722, l_hip_pitch: 0.3849, l_knee: 0.7022, l_ankle_pitch: 0.4925, l_ankle_roll: -0.1549, r_hip_yaw: -0.0264, r_hip_roll: -0.1075, r_hip_pitch: 0.699, r_knee: 0.5538, r_ankle_pitch: 0.0284,
    r_ankle_roll: 0.1291}
- beat: 11.5
  pose: {head_pan: -0.0465, head_tilt: 0.0366, l_shoulder_pitch: 0.3797, l_shoulder_roll: 0.4097, l_elbow: 0.6329, r_shoulder_pitch: 0.1818, r_shoulder_roll: -0.4326, r_elbow: 1.3271, l_hip_yaw: 0.0295,
    l_hip_roll: 0.1848, l_hip_pitch: 0.3897, l_knee: 0.7113, l_ankle_pitch: 0.4972, l_ankle_roll: -0.159, r_hip_yaw: -0.0197, r_hip_roll: -0.0953, r_hip_pitch: 0.697, r_knee: 0.5474, r_ankle_pitch: 0.0238,
    r_ankle_roll: 0.1253}
- beat: 11.625
  pose: {head_pan: -0.0448, head_tilt: 0.035, l_shoulder_pitch: 0.3725, l_shoulder_roll: 0.3698, l_elbow: 0.6375, r_shoulder_pitch: 0.2162, r_shoulder_roll: -0.4102, r_elbow: 1.3341, l_hip_yaw: 0.0403,
    l_hip_roll: 0.1936, l_hip_pitch: 0.3862, l_knee: 0.7188, l_ankle_pitch: 0.5043, l_ankle_roll: -0.1617, r_hip_yaw: -0.0078, r_hip_roll: -0.0871, r_hip_pitch: 0.6918, r_knee: 0.5449, r_ankle_pitch: 0.0221,
    r_ankle_roll: 0.1231}
- beat: 11.75
  pose: {head_pan: -0.0441, head_tilt: 0.0291, l_shoulder_pitch: 0.3692, l_shoulder_roll: 0.3305, l_elbow: 0.6428, r_shoulder_pitch: 0.2668, r_shoulder_roll: -0.3928, r_elbow: 1.3559, l_hip_yaw: 0.0558,
    l_hip_roll: 0.195, l_hip_pitch: 0.3756, l_knee: 0.7237, l_ankle_pitch: 0.5122, l_ankle_roll: -0.1617, r_hip_yaw: 0.0097, r_hip_roll: -0.0865, r_hip_pitch: 0.6855, r_knee: 0.5459, r_ankle_pitch: 0.0219,
    r_ankle_roll: 0.1235}
- beat: 11.875
  pose: {head_pan: -0.0453, head_tilt: 0.0207, l_shoulder_pitch: 0.3802, l_shoulder_roll: 0.3004, l_elbow: 0.6521, r_shoulder_pitch: 0.3297, r_shoulder_roll: -0.3776, r_elbow: 1.3896, l_hip_yaw: 0.0716,
    l_hip_roll: 0.1914, l_hip_pitch: 0.3619, l_knee: 0.7261, l_ankle_pitch: 0.5191, l_ankle_roll: -0.1601, r_hip_yaw: 0.0279, r_hip_roll: -0.0909, r_hip_pitch: 0.6793, r_knee: 0.5493, r_ankle_pitch: 0.0226,
    r_ankle_roll: 0.1256}
- beat: 12
  pose: {head_pan: -0.0488, head_tilt: 0.0116, l_shoulder_pitch: 0.4116, l_shoulder_roll: 0.2851, l_elbow: 0.6699, r_shoulder_pitch: 0.3942, r_shoulder_roll: -0.3664, r_elbow: 1.4389, l_hip_yaw: 0.0825,
    l_hip_roll: 0.1848, l_hip_pitch: 0.3442, l_knee: 0.7248, l_ankle_pitch: 0.524, l_ankle_roll: -0.1577, r_hip_yaw: 0.042, r_hip_roll: -0.0984, r_hip_pitch: 0.6717, r_knee: 0.5566, r_ankle_pitch: 0.0265,
    r_ankle_roll: 0.1283}
- beat: 12.125
  pose: {head_pan: -0.0532, head_tilt: 0.0053, l_shoulder_pitch: 0.4588, l_shoulder_roll: 0.2826, l_elbow: 0.7003, r_shoulder_pitch: 0.4533, r_shoulder_roll: -0.3599, r_elbow: 1.5032, l_hip_yaw: 0.0874,
    l_hip_roll: 0.1781, l_hip_pitch: 0.3248, l_knee: 0.7212, l_ankle_pitch: 0.527, l_ankle_roll: -0.1554, r_hip_yaw: 0.0504, r_hip_roll: -0.1058, r_hip_pitch: 0.6627, r_knee: 0.5664, r_ankle_pitch: 0.033,
    r_ankle_roll: 0.1309}
- beat: 12.25
  pose: {head_pan: -0.0569, head_tilt: 0.0044, l_shoulder_pitch: 0.5249, l_shoulder_roll: 0.29, l_elbow: 0.7438, r_shoulder_pitch: 0.5093, r_shoulder_roll: -0.3564, r_elbow: 1.5788, l_hip_yaw: 0.0868, l_hip_roll: 0.1723,
    l_hip_pitch: 0.3075, l_knee: 0.7168, l_ankle_pitch: 0.5282, l_ankle_roll: -0.1536, r_hip_yaw: 0.053, r_hip_roll: -0.112, r_hip_pitch: 0.6539, r_knee: 0.5764, r_ankle_pitch: 0.0403, r_ankle_roll: 0.1327}
- beat: 12.375
  pose: {head_pan: -0.0591, head_tilt: 0.0064, l_shoulder_pitch: 0.6096, l_shoulder_roll: 0.2998, l_elbow: 0.7882, r_shoulder_pitch: 0.5667, r_shoulder_roll: -0.3522, r_elbow: 1.6564, l_hip_yaw: 0.083,
    l_hip_roll: 0.1672, l_hip_pitch: 0.2933, l_knee: 0.7128, l_ankle_pitch: 0.5281, l_ankle_roll: -0.1521, r_hip_yaw: 0.0522, r_hip_roll: -0.1175, r_hip_pitch: 0.6463, r_knee: 0.5855, r_ankle_pitch: 0.047,
    r_ankle_roll: 0.1342}
- beat: 12.5
  pose: {head_pan: -0.0598, head_tilt: 0.0065, l_shoulder_pitch: 0.7094, l_shoulder_roll: 0.3074, l_elbow: 0.8237, r_shoulder_pitch: 0.6281, r_shoulder_roll: -0.3443, r_elbow: 1.7296, l_hip_yaw: 0.0787,
    l_hip_roll: 0.1622, l_hip_pitch: 0.2806, l_knee: 0.7091, l_ankle_pitch: 0.5277, l_ankle_roll: -0.1506, r_hip_yaw: 0.0505, r_hip_roll: -0.1226, r_hip_pitch: 0.6394, r_knee: 0.5941, r_ankle_pitch: 0.0533,
    r_ankle_roll: 0.1356}
- beat: 12.625
  pose: {head_pan: -0.06, head_tilt: 0.0017, l_shoulder_pitch: 0.8126, l_shoulder_roll: 0.3147, l_elbow: 0.8503, r_shoulder_pitch: 0.696, r_shoulder_roll: -0.3336, r_elbow: 1.7923, l_hip_yaw: 0.0775, l_hip_roll: 0.1566,
    l_hip_pitch: 0.2652, l_knee: 0.7051, l_ankle_pitch: 0.5286, l_ankle_roll: -0.1489, r_hip_yaw: 0.0523, r_hip_roll: -0.1286, r_hip_pitch: 0.6318, r_knee: 0.6039, r_ankle_pitch: 0.0605, r_ankle_roll: 0.1374}
- beat: 12.75
  pose: {head_pan: -0.0606, head_tilt: -0.008, l_shoulder_pitch: 0.9088, l_shoulder_roll: 0.3238, l_elbow: 0.8696, r_shoulder_pitch: 0.77, r_shoulder_roll: -0.324, r_elbow: 1.8404, l_hip_yaw: 0.0817, l_hip_roll: 0.1507,
    l_hip_pitch: 0.2427, l_knee: 0.6999, l_ankle_pitch: 0.5321, l_ankle_roll: -0.1471, r_hip_yaw: 0.0603, r_hip_roll: -0.1351, r_hip_pitch: 0.6215, r_knee: 0.6172, r_ankle_pitch: 0.0704, r_ankle_roll: 0.1396}
- beat: 12.875
  pose: {head_pan: -0.0617, head_tilt: -0.0206, l_shoulder_pitch: 0.9934, l_shoulder_roll: 0.3304, l_elbow: 0.8812, r_shoulder_pitch: 0.8387, r_shoulder_roll: -0.3192, r_elbow: 1.8782, l_hip_yaw: 0.0891,
    l_hip_roll: 0.147, l_hip_pitch: 0.2124, l_knee: 0.694, l_ankle_pitch: 0.5386, l_ankle_roll: -0.1459, r_hip_yaw: 0.0728, r_hip_roll: -0.1398, r_hip_pitch: 0.607, r_knee: 0.6343, r_ankle_pitch: 0.0841,
    r_ankle_roll: 0.1415}
- beat: 13
  pose: {head_pan: -0.0626, head_tilt: -0.0323, l_shoulder_pitch: 1.0607, l_shoulder_roll: 0.325, l_elbow: 0.892, r_shoulder_pitch: 0.8898, r_shoulder_roll: -0.3209, r_elbow: 1.9143, l_hip_yaw: 0.095, l_hip_roll: 0.1444,
    l_hip_pitch: 0.1804, l_knee: 0.6881, l_ankle_pitch: 0.5459, l_ankle_roll: -0.1448, r_hip_yaw: 0.0841, r_hip_roll: -0.1432, r_hip_pitch: 0.591, r_knee: 0.6526, r_ankle_pitch: 0.0999, r_ankle_roll: 0.1431}
- beat: 13.125
  pose: {head_pan: -0.0626, head_tilt: -0.0388, l_shoulder_pitch: 1.1041, l_shoulder_roll: 0.3023, l_elbow: 0.9153, r_shoulder_pitch: 0.9218, r_shoulder_roll: -0.3288, r_elbow: 1.9547, l_hip_yaw: 0.0956,
    l_hip_roll: 0.1379, l_hip_pitch: 0.1577, l_knee: 0.6824, l_ankle_pitch: 0.5499, l_ankle_roll: -0.142, r_hip_yaw: 0.0884, r_hip_roll: -0.1502, r_hip_pitch: 0.5798, r_knee: 0.6673, r_ankle_pitch: 0.1127,
    r_ankle_roll: 0.1463}
- beat: 13.25
  pose: {head_pan: -0.0626, head_tilt: -0.0392, l_shoulder_pitch: 1.1299, l_shoulder_roll: 0.2685, l_elbow: 0.9514, r_shoulder_pitch: 0.9394, r_shoulder_roll: -0.3373, r_elbow: 2.0011, l_hip_yaw: 0.089,
    l_hip_roll: 0.1276, l_hip_pitch: 0.1493, l_knee: 0.6778, l_ankle_pitch: 0.5491, l_ankle_roll: -0.1377, r_hip_yaw: 0.0831, r_hip_roll: -0.1605, r_hip_pitch: 0.5759, r_knee: 0.6754, r_ankle_pitch: 0.1201,
    r_ankle_roll: 0.1505}
- beat: 13.375
  pose: {head_pan: -0.0625, head_tilt: -0.0339, l_shoulder_pitch: 1.1514, l_shoulder_roll: 0.2328, l_elbow: 0.9888, r_shoulder_pitch: 0.948, r_shoulder_roll: -0.3372, r_elbow: 2.0491, l_hip_yaw: 0.0746,
    l_hip_roll: 0.1186, l_hip_pitch: 0.1543, l_knee: 0.6755, l_ankle_pitch: 0.5442, l_ankle_roll: -0.1339, r_hip_yaw: 0.068, r_hip_roll: -0.1689, r_hip_pitch: 0.5774, r_knee: 0.6764, r_ankle_pitch: 0.1222,
    r_ankle_roll: 0.1536}
- beat: 13.5
  pose: {head_pan: -0.0609, head_tilt: -0.0267, l_shoulder_pitch: 1.1786, l_shoulder_roll: 0.2014, l_elbow: 1.0144, r_shoulder_pitch: 0.9591, r_shoulder_roll: -0.3247, r_elbow: 2.0903, l_hip_yaw: 0.0572,
    l_hip_roll: 0.1128, l_hip_pitch: 0.1669, l_knee: 0.675, l_ankle_pitch: 0.5375, l_ankle_roll: -0.1316, r_hip_yaw: 0.0488, r_hip_roll: -0.174, r_hip_pitch: 0.5819, r_knee: 0.6729, r_ankle_pitch: 0.1207,
    r_ankle_roll: 0.1553}
- beat: 13.625
  pose: {head_pan: -0.0567, head_tilt: -0.0214, l_shoulder_pitch: 1.2123, l_shoulder_roll: 0.1776, l_elbow: 1.0141, r_shoulder_pitch: 0.9755, r_shoulder_roll: -0.3025, r_elbow: 2.1172, l_hip_yaw: 0.0406,
    l_hip_roll: 0.1096, l_hip_pitch: 0.1822, l_knee: 0.6754, l_ankle_pitch: 0.5303, l_ankle_roll: -0.1305, r_hip_yaw: 0.03, r_hip_roll: -0.1765, r_hip_pitch: 0.5878, r_knee: 0.6672, r_ankle_pitch: 0.117,
    r_ankle_roll: 0.1559}
- beat: 13.75
  pose: {head_pan: -0.0523, head_tilt: -0.0183, l_shoulder_pitch: 1.2426, l_shoulder_roll: 0.1625, l_elbow: 1.0004, r_shoulder_pitch: 0.9906, r_shoulder_roll: -0.2796, r_elbow: 2.1314, l_hip_yaw: 0.0267,
    l_hip_roll: 0.1077, l_hip_pitch: 0.1961, l_knee: 0.6758, l_ankle_pitch: 0.5239, l_ankle_roll: -0.1299, r_hip_yaw: 0.0141, r_hip_roll: -0.1779, r_hip_pitch: 0.5934, r_knee: 0.662, r_ankle_pitch: 0.1133,
    r_ankle_roll: 0.1559}
- beat: 13.875
  pose: {head_pan: -0.0505, head_tilt: -0.0147, l_shoulder_pitch: 1.2525, l_shoulder_roll: 0.1588, l_elbow: 1.0046, r_shoulder_pitch: 0.9954, r_shoulder_roll: -0.2608, r_elbow: 2.1395, l_hip_yaw: 0.0172,
    l_hip_roll: 0.1071, l_hip_pitch: 0.2078, l_knee: 0.6761, l_ankle_pitch: 0.5189, l_ankle_roll: -0.13, r_hip_yaw: 0.0028, r_hip_roll: -0.1782, r_hip_pitch: 0.5989, r_knee: 0.6573, r_ankle_pitch: 0.1096,
    r_ankle_roll: 0.1556}
- beat: 14
  pose: {head_pan: -0.0517, head_tilt: -0.0103, l_shoulder_pitch: 1.2404, l_shoulder_roll: 0.1612, l_elbow: 1.0365, r_shoulder_pitch: 0.9877, r_shoulder_roll: -0.2452, r_elbow: 2.1513, l_hip_yaw: 0.0112,
    l_hip_roll: 0.1078, l_hip_pitch: 0.2186, l_knee: 0.6765, l_ankle_pitch: 0.5149, l_ankle_roll: -0.1306, r_hip_yaw: -0.0051, r_hip_roll: -0.1772, r_hip_pitch: 0.6045, r_knee: 0.6524, r_ankle_pitch: 0.1055,
    r_ankle_roll: 0.1549}
- beat: 14.125
  pose: {head_pan: -0.0545, head_tilt: -0.0093, l_shoulder_pitch: 1.2112, l_shoulder_roll: 0.1668, l_elbow: 1.0813, r_shoulder_pitch: 0.9666, r_shoulder_roll: -0.2329, r_elbow: 2.1682, l_hip_yaw: 0.0084,
    l_hip_roll: 0.1099, l_hip_pitch: 0.2263, l_knee: 0.6771, l_ankle_pitch: 0.5126, l_ankle_roll: -0.1316, r_hip_yaw: -0.0092, r_hip_roll: -0.1748, r_hip_pitch: 0.6086, r_knee: 0.6485, r_ankle_pitch: 0.1024,
    r_ankle_roll: 0.1537}
- beat: 14.25
  pose: {head_pan: -0.0564, head_tilt: -0.0134, l_shoulder_pitch: 1.1795, l_shoulder_roll: 0.1751, l_elbow: 1.1138, r_shoulder_pitch: 0.9388, r_shoulder_roll: -0.2231, r_elbow: 2.1839, l_hip_yaw: 0.008,
    l_hip_roll: 0.1128, l_hip_pitch: 0.2273, l_knee: 0.6772, l_ankle_pitch: 0.5126, l_ankle_roll: -0.1329, r_hip_yaw: -0.0099, r_hip_roll: -0.1719, r_hip_pitch: 0.6088, r_knee: 0.6479, r_ankle_pitch: 0.1023,
    r_ankle_roll: 0.1524}
- beat: 14.375
  pose: {head_pan: -0.0574, head_tilt: -0.0203, l_shoulder_pitch: 1.1504, l_shoulder_roll: 0.1896, l_elbow: 1.1248, r_shoulder_pitch: 0.9076, r_shoulder_roll: -0.2159, r_elbow: 2.192, l_hip_yaw: 0.0107,
    l_hip_roll: 0.1167, l_hip_pitch: 0.2167, l_knee: 0.6765, l_ankle_pitch: 0.5165, l_ankle_roll: -0.1346, r_hip_yaw: -0.0055, r_hip_roll: -0.1681, r_hip_pitch: 0.6024, r_knee: 0.6531, r_ankle_pitch: 0.1078,
    r_ankle_roll: 0.1507}
- beat: 14.5
  pose: {head_pan: -0.0583, head_tilt: -0.0246, l_shoulder_pitch: 1.1228, l_shoulder_roll: 0.21, l_elbow: 1.1236, r_shoulder_pitch: 0.8756, r_shoulder_roll: -0.2119, r_elbow: 2.1956, l_hip_yaw: 0.0159,
    l_hip_roll: 0.1225, l_hip_pitch: 0.1979, l_knee: 0.6755, l_ankle_pitch: 0.5232, l_ankle_roll: -0.137, r_hip_yaw: 0.0029, r_hip_roll: -0.1628, r_hip_pitch: 0.5911, r_knee: 0.6623, r_ankle_pitch: 0.117,
    r_ankle_roll: 0.1486}
- beat: 14.625
  pose: {head_pan: -0.0599, head_tilt: -0.0241, l_shoulder_pitch: 1.0971, l_shoulder_roll: 0.2327, l_elbow: 1.1179, r_shoulder_pitch: 0.8431, r_shoulder_roll: -0.2141, r_elbow: 2.2018, l_hip_yaw: 0.021,
    l_hip_roll: 0.1303, l_hip_pitch: 0.1774, l_knee: 0.6748, l_ankle_pitch: 0.5308, l_ankle_roll: -0.1402, r_hip_yaw: 0.0114, r_hip_roll: -0.1554, r_hip_pitch: 0.5783, r_knee: 0.6719, r_ankle_pitch: 0.1272,
    r_ankle_roll: 0.1457}
- beat: 14.75
  pose: {head_pan: -0.0615, head_tilt: -0.0214, l_shoulder_pitch: 1.0736, l_shoulder_roll: 0.2525, l_elbow: 1.1117, r_shoulder_pitch: 0.8133, r_shoulder_roll: -0.2229, r_elbow: 2.2127, l_hip_yaw: 0.0231,
    l_hip_roll: 0.1378, l_hip_pitch: 0.1613, l_knee: 0.6745, l_ankle_pitch: 0.5368, l_ankle_roll: -0.1431, r_hip_yaw: 0.0164, r_hip_roll: -0.1482, r_hip_pitch: 0.5674, r_knee: 0.6795, r_ankle_pitch: 0.1358,
    r_ankle_roll: 0.1429}
- beat: 14.875
  pose: {head_pan: -0.0614, head_tilt: -0.0197, l_shoulder_pitch: 1.0534, l_shoulder_roll: 0.2693, l_elbow: 1.105, r_shoulder_pitch: 0.796, r_shoulder_roll: -0.2354, r_elbow: 2.2237, l_hip_yaw: 0.0229,
    l_hip_roll: 0.1413, l_hip_pitch: 0.1517, l_knee: 0.6737, l_ankle_pitch: 0.5399, l_ankle_roll: -0.1446, r_hip_yaw: 0.0178, r_hip_roll: -0.1448, r_hip_pitch: 0.5611, r_knee: 0.6846, r_ankle_pitch: 0.1415,
    r_ankle_roll: 0.1416}
- beat: 15
  pose: {head_pan: -0.0605, head_tilt: -0.0201, l_shoulder_pitch: 1.0417, l_shoulder_roll: 0.2849, l_elbow: 1.0963, r_shoulder_pitch: 0.7975, r_shoulder_roll: -0.2469, r_elbow: 2.2308, l_hip_yaw: 0.0224,
    l_hip_roll: 0.1412, l_hip_pitch: 0.1489, l_knee: 0.6728, l_ankle_pitch: 0.5403, l_ankle_roll: -0.1447, r_hip_yaw: 0.0177, r_hip_roll: -0.1449, r_hip_pitch: 0.5597, r_knee: 0.6867, r_ankle_pitch: 0.1435,
    r_ankle_roll: 0.1415}
- beat: 15.125
  pose: {head_pan: -0.0612, head_tilt: -0.0229, l_shoulder_pitch: 1.0415, l_shoulder_roll: 0.2959, l_elbow: 1.085, r_shoulder_pitch: 0.8114, r_shoulder_roll: -0.2568, r_elbow: 2.2357, l_hip_yaw: 0.0208,
    l_hip_roll: 0.1398, l_hip_pitch: 0.151, l_knee: 0.6724, l_ankle_pitch: 0.5391, l_ankle_roll: -0.1444, r_hip_yaw: 0.0158, r_hip_roll: -0.1463, r_hip_pitch: 0.5611, r_knee: 0.6863, r_ankle_pitch: 0.1429,
    r_ankle_roll: 0.1418}
- beat: 15.25
  pose: {head_pan: -0.0643, head_tilt: -0.0259, l_shoulder_pitch: 1.0492, l_shoulder_roll: 0.2979, l_elbow: 1.074, r_shoulder_pitch: 0.8239, r_shoulder_roll: -0.2682, r_elbow: 2.2422, l_hip_yaw: 0.0154,
    l_hip_roll: 0.1381, l_hip_pitch: 0.1545, l_knee: 0.6721, l_ankle_pitch: 0.537, l_ankle_roll: -0.1437, r_hip_yaw: 0.0098, r_hip_roll: -0.1479, r_hip_pitch: 0.5623, r_knee: 0.6854, r_ankle_pitch: 0.1426,
    r_ankle_roll: 0.1423}
- beat: 15.375
  pose: {head_pan: -0.0686, head_tilt: -0.0267, l_shoulder_pitch: 1.0591, l_shoulder_roll: 0.2943, l_elbow: 1.0681, r_shoulder_pitch: 0.8247, r_shoulder_roll: -0.2853, r_elbow: 2.2504, l_hip_yaw: 0.0047,
    l_hip_roll: 0.1361, l_hip_pitch: 0.1583, l_knee: 0.6718, l_ankle_pitch: 0.5342, l_ankle_roll: -0.1429, r_hip_yaw: -0.0012, r_hip_roll: -0.1497, r_hip_pitch: 0.5622, r_knee: 0.6852, r_ankle_pitch: 0.1438,
    r_ankle_roll: 0.143}
- beat: 15.5
  pose: {head_pan: -0.0726, head_tilt: -0.0255, l_shoulder_pitch: 1.0686, l_shoulder_roll: 0.2924, l_elbow: 1.0703, r_shoulder_pitch: 0.8153, r_shoulder_roll: -0.3105, r_elbow: 2.2549, l_hip_yaw: -0.01,
    l_hip_roll: 0.1339, l_hip_pitch: 0.1624, l_knee: 0.6711, l_ankle_pitch: 0.5307, l_ankle_roll: -0.142, r_hip_yaw: -0.0163, r_hip_roll: -0.1519, r_hip_pitch: 0.5614, r_knee: 0.6856, r_ankle_pitch: 0.1462,
    r_ankle_roll: 0.1437}
- beat: 15.625
  pose: {head_pan: -0.0749, head_tilt: -0.0267, l_shoulder_pitch: 1.0775, l_shoulder_roll: 0.297, l_elbow: 1.0758, r_shoulder_pitch: 0.8101, r_shoulder_roll: -0.3411, r_elbow: 2.2554, l_hip_yaw: -0.0256,
    l_hip_roll: 0.1311, l_hip_pitch: 0.166, l_knee: 0.6701, l_ankle_pitch: 0.527, l_ankle_roll: -0.141, r_hip_yaw: -0.0321, r_hip_roll: -0.1546, r_hip_pitch: 0.5604, r_knee: 0.6865, r_ankle_pitch: 0.1492,
    r_ankle_roll: 0.1447}
- beat: 15.75
  pose: {head_pan: -0.0762, head_tilt: -0.0336, l_shoulder_pitch: 1.088, l_shoulder_roll: 0.3087, l_elbow: 1.0772, r_shoulder_pitch: 0.8205, r_shoulder_roll: -0.381, r_elbow: 2.26, l_hip_yaw: -0.0414, l_hip_roll: 0.1285,
    l_hip_pitch: 0.1677, l_knee: 0.6689, l_ankle_pitch: 0.5238, l_ankle_roll: -0.1402, r_hip_yaw: -0.0478, r_hip_roll: -0.1572, r_hip_pitch: 0.5581, r_knee: 0.6887, r_ankle_pitch: 0.1533, r_ankle_roll: 0.1456}
- beat: 15.875
  pose: {head_pan: -0.0775, head_tilt: -0.044, l_shoulder_pitch: 1.1004, l_shoulder_roll: 0.3236, l_elbow: 1.0715, r_shoulder_pitch: 0.8431, r_shoulder_roll: -0.4351, r_elbow: 2.2725, l_hip_yaw: -0.058,
    l_hip_roll: 0.1275, l_hip_pitch: 0.1668, l_knee: 0.668, l_ankle_pitch: 0.5217, l_ankle_roll: -0.1399, r_hip_yaw: -0.0639, r_hip_roll: -0.1586, r_hip_pitch: 0.5533, r_knee: 0.6918, r_ankle_pitch: 0.1591,
    r_ankle_roll: 0.1462}
- beat: 16
  pose: {head_pan: -0.0787, head_tilt: -0.054, l_shoulder_pitch: 1.1102, l_shoulder_roll: 0.338, l_elbow: 1.0626, r_shoulder_pitch: 0.8693, r_shoulder_roll: -0.494, r_elbow: 2.2865, l_hip_yaw: -0.073, l_hip_roll: 0.1281,
    l_hip_pitch: 0.1637, l_knee: 0.6678, l_ankle_pitch: 0.5211, l_ankle_roll: -0.1401, r_hip_yaw: -0.0778, r_hip_roll: -0.1582, r_hip_pitch: 0.5469, r_knee: 0.6953, r_ankle_pitch: 0.1655, r_ankle_roll: 0.1462}
