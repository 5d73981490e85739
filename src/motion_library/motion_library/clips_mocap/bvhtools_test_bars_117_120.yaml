# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_117_120
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 117-120, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0033, head_tilt: -0.0387, l_shoulder_pitch: 0.4038, l_shoulder_roll: 0.0289, l_elbow: 1.4914, r_shoulder_pitch: 1.0827, r_shoulder_roll: 0.2, r_elbow: 0.7456, l_hip_yaw: -0.1217, l_hip_roll: 0.0882,
    l_hip_pitch: 0.9791, l_knee: 0.4531, l_ankle_pitch: -0.3647, l_ankle_roll: -0.0073, r_hip_yaw: -0.1047, r_hip_roll: 0.1914, r_hip_pitch: 0.0702, r_knee: 0.7384, r_ankle_pitch: 0.8319, r_ankle_roll: -0.1118}
- beat: 0.125
  pose: {head_pan: 0.0033, head_tilt: -0.0347, l_shoulder_pitch: 0.4048, l_shoulder_roll: 0.0295, l_elbow: 1.5007, r_shoulder_pitch: 1.0907, r_shoulder_roll: 0.2, r_elbow: 0.7485, l_hip_yaw: -0.1178, l_hip_roll: 0.0833,
    l_hip_pitch: 0.9761, l_knee: 0.4545, l_ankle_pitch: -0.3622, l_ankle_roll: -0.0053, r_hip_yaw: -0.1009, r_hip_roll: 0.1868, r_hip_pitch: 0.0683, r_knee: 0.7384, r_ankle_pitch: 0.8318, r_ankle_roll: -0.1101}
- beat: 0.25
  pose: {head_pan: 0.0011, head_tilt: -0.0286, l_shoulder_pitch: 0.4084, l_shoulder_roll: 0.0304, l_elbow: 1.5158, r_shoulder_pitch: 1.1049, r_shoulder_roll: 0.2, r_elbow: 0.7536, l_hip_yaw: -0.1121, l_hip_roll: 0.0742,
    l_hip_pitch: 0.9708, l_knee: 0.4567, l_ankle_pitch: -0.3582, l_ankle_roll: -0.0016, r_hip_yaw: -0.0955, r_hip_roll: 0.1784, r_hip_pitch: 0.0646, r_knee: 0.7391, r_ankle_pitch: 0.8324, r_ankle_roll: -0.1071}
- beat: 0.375
  pose: {head_pan: -0.0085, head_tilt: -0.0219, l_shoulder_pitch: 0.4183, l_shoulder_roll: 0.0316, l_elbow: 1.5363, r_shoulder_pitch: 1.1263, r_shoulder_roll: 0.2, r_elbow: 0.763, l_hip_yaw: -0.1079, l_hip_roll: 0.0632,
    l_hip_pitch: 0.9628, l_knee: 0.4621, l_ankle_pitch: -0.3515, l_ankle_roll: 0.0027, r_hip_yaw: -0.092, r_hip_roll: 0.168, r_hip_pitch: 0.0552, r_knee: 0.7371, r_ankle_pitch: 0.8331, r_ankle_roll: -0.1033}
- beat: 0.5
  pose: {head_pan: -0.0288, head_tilt: -0.0232, l_shoulder_pitch: 0.4382, l_shoulder_roll: 0.036, l_elbow: 1.5507, r_shoulder_pitch: 1.1444, r_shoulder_roll: 0.2, r_elbow: 0.7747, l_hip_yaw: -0.112, l_hip_roll: 0.068,
    l_hip_pitch: 0.9591, l_knee: 0.4743, l_ankle_pitch: -0.3433, l_ankle_roll: 0.0006, r_hip_yaw: -0.0969, r_hip_roll: 0.1725, r_hip_pitch: 0.0366, r_knee: 0.7221, r_ankle_pitch: 0.8287, r_ankle_roll: -0.105}
- beat: 0.625
  pose: {head_pan: -0.048, head_tilt: -0.0322, l_shoulder_pitch: 0.4486, l_shoulder_roll: 0.0463, l_elbow: 1.5584, r_shoulder_pitch: 1.1457, r_shoulder_roll: 0.2, r_elbow: 0.7747, l_hip_yaw: -0.1186, l_hip_roll: 0.0911,
    l_hip_pitch: 0.9634, l_knee: 0.4903, l_ankle_pitch: -0.336, l_ankle_roll: -0.0086, r_hip_yaw: -0.1041, r_hip_roll: 0.1943, r_hip_pitch: 0.0178, r_knee: 0.6968, r_ankle_pitch: 0.8181, r_ankle_roll: -0.1128}
- beat: 0.75
  pose: {head_pan: -0.0574, head_tilt: -0.0406, l_shoulder_pitch: 0.4404, l_shoulder_roll: 0.0534, l_elbow: 1.5629, r_shoulder_pitch: 1.1368, r_shoulder_roll: 0.2, r_elbow: 0.7681, l_hip_yaw: -0.1203, l_hip_roll: 0.1044,
    l_hip_pitch: 0.9659, l_knee: 0.5015, l_ankle_pitch: -0.3301, l_ankle_roll: -0.0138, r_hip_yaw: -0.1062, r_hip_roll: 0.2067, r_hip_pitch: 0.0061, r_knee: 0.6805, r_ankle_pitch: 0.8109, r_ankle_roll: -0.1171}
- beat: 0.875
  pose: {head_pan: -0.0618, head_tilt: -0.0465, l_shoulder_pitch: 0.429, l_shoulder_roll: 0.0544, l_elbow: 1.5638, r_shoulder_pitch: 1.1264, r_shoulder_roll: 0.2, r_elbow: 0.7677, l_hip_yaw: -0.1197, l_hip_roll: 0.1064,
    l_hip_pitch: 0.9652, l_knee: 0.5079, l_ankle_pitch: -0.3256, l_ankle_roll: -0.0145, r_hip_yaw: -0.1059, r_hip_roll: 0.2087, r_hip_pitch: -0.0011, r_knee: 0.6733, r_ankle_pitch: 0.8083, r_ankle_roll: -0.1177}
- beat: 1
  pose: {head_pan: -0.0643, head_tilt: -0.0507, l_shoulder_pitch: 0.4202, l_shoulder_roll: 0.0537, l_elbow: 1.5633, r_shoulder_pitch: 1.1189, r_shoulder_roll: 0.2, r_elbow: 0.7696, l_hip_yaw: -0.119, l_hip_roll: 0.1056,
    l_hip_pitch: 0.9639, l_knee: 0.512, l_ankle_pitch: -0.3223, l_ankle_roll: -0.0141, r_hip_yaw: -0.1054, r_hip_roll: 0.2079, r_hip_pitch: -0.006, r_knee: 0.6696, r_ankle_pitch: 0.8072, r_ankle_roll: -0.1173}
- beat: 1.125
  pose: {head_pan: -0.0668, head_tilt: -0.0553, l_shoulder_pitch: 0.4105, l_shoulder_roll: 0.0524, l_elbow: 1.5623, r_shoulder_pitch: 1.1109, r_shoulder_roll: 0.2, r_elbow: 0.7724, l_hip_yaw: -0.1181, l_hip_roll: 0.1037,
    l_hip_pitch: 0.962, l_knee: 0.5163, l_ankle_pitch: -0.3186, l_ankle_roll: -0.0133, r_hip_yaw: -0.1048, r_hip_roll: 0.2062, r_hip_pitch: -0.0113, r_knee: 0.666, r_ankle_pitch: 0.8065, r_ankle_roll: -0.1166}
- beat: 1.25
  pose: {head_pan: -0.0709, head_tilt: -0.0644, l_shoulder_pitch: 0.393, l_shoulder_roll: 0.05, l_elbow: 1.5593, r_shoulder_pitch: 1.099, r_shoulder_roll: 0.2, r_elbow: 0.7779, l_hip_yaw: -0.1165, l_hip_roll: 0.0984,
    l_hip_pitch: 0.9575, l_knee: 0.5249, l_ankle_pitch: -0.311, l_ankle_roll: -0.011, r_hip_yaw: -0.1036, r_hip_roll: 0.2013, r_hip_pitch: -0.0222, r_knee: 0.6599, r_ankle_pitch: 0.8056, r_ankle_roll: -0.1147}
- beat: 1.375
  pose: {head_pan: -0.0767, head_tilt: -0.0783, l_shoulder_pitch: 0.3734, l_shoulder_roll: 0.0482, l_elbow: 1.5541, r_shoulder_pitch: 1.0904, r_shoulder_roll: 0.2, r_elbow: 0.7837, l_hip_yaw: -0.1147, l_hip_roll: 0.088,
    l_hip_pitch: 0.9491, l_knee: 0.5388, l_ankle_pitch: -0.2986, l_ankle_roll: -0.0069, r_hip_yaw: -0.103, r_hip_roll: 0.1915, r_hip_pitch: -0.041, r_knee: 0.6512, r_ankle_pitch: 0.8055, r_ankle_roll: -0.111}
- beat: 1.5
  pose: {head_pan: -0.0815, head_tilt: -0.0894, l_shoulder_pitch: 0.3837, l_shoulder_roll: 0.051, l_elbow: 1.5471, r_shoulder_pitch: 1.0998, r_shoulder_roll: 0.2, r_elbow: 0.787, l_hip_yaw: -0.121, l_hip_roll: 0.0766,
    l_hip_pitch: 0.9394, l_knee: 0.5536, l_ankle_pitch: -0.2867, l_ankle_roll: -0.0028, r_hip_yaw: -0.1106, r_hip_roll: 0.1805, r_hip_pitch: -0.0645, r_knee: 0.6433, r_ankle_pitch: 0.8082, r_ankle_roll: -0.1073}
- beat: 1.625
  pose: {head_pan: -0.0821, head_tilt: -0.0933, l_shoulder_pitch: 0.4181, l_shoulder_roll: 0.0619, l_elbow: 1.5431, r_shoulder_pitch: 1.1162, r_shoulder_roll: 0.2, r_elbow: 0.791, l_hip_yaw: -0.1388, l_hip_roll: 0.0707,
    l_hip_pitch: 0.9322, l_knee: 0.5724, l_ankle_pitch: -0.275, l_ankle_roll: -0.0016, r_hip_yaw: -0.1299, r_hip_roll: 0.1743, r_hip_pitch: -0.0939, r_knee: 0.6322, r_ankle_pitch: 0.812, r_ankle_roll: -0.1056}
- beat: 1.75
  pose: {head_pan: -0.0785, head_tilt: -0.094, l_shoulder_pitch: 0.4446, l_shoulder_roll: 0.0722, l_elbow: 1.5391, r_shoulder_pitch: 1.126, r_shoulder_roll: 0.2, r_elbow: 0.791, l_hip_yaw: -0.1578, l_hip_roll: 0.0673,
    l_hip_pitch: 0.9272, l_knee: 0.5936, l_ankle_pitch: -0.2626, l_ankle_roll: -0.0013, r_hip_yaw: -0.1504, r_hip_roll: 0.1703, r_hip_pitch: -0.1241, r_knee: 0.6192, r_ankle_pitch: 0.8152, r_ankle_roll: -0.1046}
- beat: 1.875
  pose: {head_pan: -0.0739, head_tilt: -0.0944, l_shoulder_pitch: 0.4555, l_shoulder_roll: 0.0744, l_elbow: 1.5355, r_shoulder_pitch: 1.1296, r_shoulder_roll: 0.2, r_elbow: 0.7897, l_hip_yaw: -0.17, l_hip_roll: 0.0632,
    l_hip_pitch: 0.9235, l_knee: 0.6081, l_ankle_pitch: -0.2538, l_ankle_roll: -0.0004, r_hip_yaw: -0.1636, r_hip_roll: 0.1659, r_hip_pitch: -0.1445, r_knee: 0.611, r_ankle_pitch: 0.8178, r_ankle_roll: -0.1032}
- beat: 2
  pose: {head_pan: -0.0707, head_tilt: -0.095, l_shoulder_pitch: 0.4601, l_shoulder_roll: 0.0735, l_elbow: 1.5332, r_shoulder_pitch: 1.1313, r_shoulder_roll: 0.1999, r_elbow: 0.7892, l_hip_yaw: -0.1766,
    l_hip_roll: 0.0602, l_hip_pitch: 0.9212, l_knee: 0.6164, l_ankle_pitch: -0.2486, l_ankle_roll: 0.0005, r_hip_yaw: -0.1708, r_hip_roll: 0.1626, r_hip_pitch: -0.1561, r_knee: 0.6066, r_ankle_pitch: 0.8195,
    r_ankle_roll: -0.1021}
- beat: 2.125
  pose: {head_pan: -0.0676, head_tilt: -0.096, l_shoulder_pitch: 0.4636, l_shoulder_roll: 0.071, l_elbow: 1.5307, r_shoulder_pitch: 1.133, r_shoulder_roll: 0.1998, r_elbow: 0.7892, l_hip_yaw: -0.1824, l_hip_roll: 0.0567,
    l_hip_pitch: 0.9188, l_knee: 0.6242, l_ankle_pitch: -0.2436, l_ankle_roll: 0.0016, r_hip_yaw: -0.1772, r_hip_roll: 0.159, r_hip_pitch: -0.1669, r_knee: 0.6027, r_ankle_pitch: 0.8211, r_ankle_roll: -0.1008}
- beat: 2.25
  pose: {head_pan: -0.0639, head_tilt: -0.0988, l_shoulder_pitch: 0.4708, l_shoulder_roll: 0.0647, l_elbow: 1.5248, r_shoulder_pitch: 1.1378, r_shoulder_roll: 0.1993, r_elbow: 0.789, l_hip_yaw: -0.1896,
    l_hip_roll: 0.0513, l_hip_pitch: 0.915, l_knee: 0.6362, l_ankle_pitch: -0.2358, l_ankle_roll: 0.0034, r_hip_yaw: -0.1852, r_hip_roll: 0.1534, r_hip_pitch: -0.1828, r_knee: 0.5972, r_ankle_pitch: 0.8234,
    r_ankle_roll: -0.0988}
- beat: 2.375
  pose: {head_pan: -0.0643, head_tilt: -0.107, l_shoulder_pitch: 0.4956, l_shoulder_roll: 0.0559, l_elbow: 1.5086, r_shoulder_pitch: 1.1533, r_shoulder_roll: 0.1966, r_elbow: 0.7803, l_hip_yaw: -0.1928,
    l_hip_roll: 0.0458, l_hip_pitch: 0.9098, l_knee: 0.6528, l_ankle_pitch: -0.2245, l_ankle_roll: 0.0054, r_hip_yaw: -0.1894, r_hip_roll: 0.148, r_hip_pitch: -0.2019, r_knee: 0.5903, r_ankle_pitch: 0.8249,
    r_ankle_roll: -0.0969}
- beat: 2.5
  pose: {head_pan: -0.0698, head_tilt: -0.1221, l_shoulder_pitch: 0.5502, l_shoulder_roll: 0.0584, l_elbow: 1.4937, r_shoulder_pitch: 1.1969, r_shoulder_roll: 0.196, r_elbow: 0.7592, l_hip_yaw: -0.1799,
    l_hip_roll: 0.0384, l_hip_pitch: 0.901, l_knee: 0.6679, l_ankle_pitch: -0.2114, l_ankle_roll: 0.0085, r_hip_yaw: -0.1777, r_hip_roll: 0.1417, r_hip_pitch: -0.216, r_knee: 0.5864, r_ankle_pitch: 0.8243,
    r_ankle_roll: -0.0948}
- beat: 2.625
  pose: {head_pan: -0.075, head_tilt: -0.139, l_shoulder_pitch: 0.6336, l_shoulder_roll: 0.0818, l_elbow: 1.5051, r_shoulder_pitch: 1.2808, r_shoulder_roll: 0.1992, r_elbow: 0.7504, l_hip_yaw: -0.1468,
    l_hip_roll: 0.0255, l_hip_pitch: 0.8868, l_knee: 0.6734, l_ankle_pitch: -0.1998, l_ankle_roll: 0.0141, r_hip_yaw: -0.1454, r_hip_roll: 0.131, r_hip_pitch: -0.2185, r_knee: 0.5897, r_ankle_pitch: 0.822,
    r_ankle_roll: -0.0914}
- beat: 2.75
  pose: {head_pan: -0.0794, head_tilt: -0.1538, l_shoulder_pitch: 0.7194, l_shoulder_roll: 0.106, l_elbow: 1.5206, r_shoulder_pitch: 1.3624, r_shoulder_roll: 0.2, r_elbow: 0.7488, l_hip_yaw: -0.1146, l_hip_roll: 0.0151,
    l_hip_pitch: 0.8747, l_knee: 0.6736, l_ankle_pitch: -0.192, l_ankle_roll: 0.0187, r_hip_yaw: -0.1136, r_hip_roll: 0.1221, r_hip_pitch: -0.2155, r_knee: 0.5948, r_ankle_pitch: 0.8194, r_ankle_roll: -0.0883}
- beat: 2.875
  pose: {head_pan: -0.0828, head_tilt: -0.164, l_shoulder_pitch: 0.7735, l_shoulder_roll: 0.1188, l_elbow: 1.5292, r_shoulder_pitch: 1.4142, r_shoulder_roll: 0.2, r_elbow: 0.7439, l_hip_yaw: -0.0932, l_hip_roll: 0.0081,
    l_hip_pitch: 0.8672, l_knee: 0.6707, l_ankle_pitch: -0.1888, l_ankle_roll: 0.0218, r_hip_yaw: -0.0924, r_hip_roll: 0.1159, r_hip_pitch: -0.2107, r_knee: 0.5995, r_ankle_pitch: 0.8178, r_ankle_roll: -0.086}
- beat: 3
  pose: {head_pan: -0.0848, head_tilt: -0.1701, l_shoulder_pitch: 0.803, l_shoulder_roll: 0.1248, l_elbow: 1.5344, r_shoulder_pitch: 1.4441, r_shoulder_roll: 0.2, r_elbow: 0.7396, l_hip_yaw: -0.0804, l_hip_roll: 0.0036,
    l_hip_pitch: 0.8628, l_knee: 0.6678, l_ankle_pitch: -0.1877, l_ankle_roll: 0.0238, r_hip_yaw: -0.0796, r_hip_roll: 0.1118, r_hip_pitch: -0.2066, r_knee: 0.603, r_ankle_pitch: 0.817, r_ankle_roll: -0.0843}
- beat: 3.125
  pose: {head_pan: -0.0868, head_tilt: -0.1757, l_shoulder_pitch: 0.827, l_shoulder_roll: 0.129, l_elbow: 1.5409, r_shoulder_pitch: 1.472, r_shoulder_roll: 0.2, r_elbow: 0.735, l_hip_yaw: -0.0674, l_hip_roll: -0.0014,
    l_hip_pitch: 0.8586, l_knee: 0.6628, l_ankle_pitch: -0.1878, l_ankle_roll: 0.0261, r_hip_yaw: -0.0665, r_hip_roll: 0.1071, r_hip_pitch: -0.2007, r_knee: 0.6076, r_ankle_pitch: 0.8164, r_ankle_roll: -0.0824}
- beat: 3.25
  pose: {head_pan: -0.0898, head_tilt: -0.1837, l_shoulder_pitch: 0.859, l_shoulder_roll: 0.1346, l_elbow: 1.5551, r_shoulder_pitch: 1.5147, r_shoulder_roll: 0.2, r_elbow: 0.7298, l_hip_yaw: -0.0459, l_hip_roll: -0.0102,
    l_hip_pitch: 0.8523, l_knee: 0.6514, l_ankle_pitch: -0.19, l_ankle_roll: 0.0299, r_hip_yaw: -0.0447, r_hip_roll: 0.0986, r_hip_pitch: -0.1875, r_knee: 0.6171, r_ankle_pitch: 0.8155, r_ankle_roll: -0.0789}
- beat: 3.375
  pose: {head_pan: -0.0923, head_tilt: -0.1909, l_shoulder_pitch: 0.881, l_shoulder_roll: 0.1425, l_elbow: 1.5862, r_shoulder_pitch: 1.5604, r_shoulder_roll: 0.2, r_elbow: 0.7368, l_hip_yaw: -0.0146, l_hip_roll: -0.0235,
    l_hip_pitch: 0.8464, l_knee: 0.6245, l_ankle_pitch: -0.2006, l_ankle_roll: 0.0357, r_hip_yaw: -0.0123, r_hip_roll: 0.0854, r_hip_pitch: -0.1563, r_knee: 0.6373, r_ankle_pitch: 0.815, r_ankle_roll: -0.0732}
- beat: 3.5
  pose: {head_pan: -0.0898, head_tilt: -0.1932, l_shoulder_pitch: 0.8683, l_shoulder_roll: 0.159, l_elbow: 1.6281, r_shoulder_pitch: 1.5782, r_shoulder_roll: 0.2, r_elbow: 0.7579, l_hip_yaw: 0.02, l_hip_roll: -0.035,
    l_hip_pitch: 0.8478, l_knee: 0.5827, l_ankle_pitch: -0.2226, l_ankle_roll: 0.0406, r_hip_yaw: 0.0246, r_hip_roll: 0.0735, r_hip_pitch: -0.1033, r_knee: 0.6688, r_ankle_pitch: 0.8146, r_ankle_roll: -0.0679}
- beat: 3.625
  pose: {head_pan: -0.0865, head_tilt: -0.1914, l_shoulder_pitch: 0.8407, l_shoulder_roll: 0.1742, l_elbow: 1.6553, r_shoulder_pitch: 1.5705, r_shoulder_roll: 0.2, r_elbow: 0.7695, l_hip_yaw: 0.0481, l_hip_roll: -0.031,
    l_hip_pitch: 0.8597, l_knee: 0.5487, l_ankle_pitch: -0.2447, l_ankle_roll: 0.0395, r_hip_yaw: 0.0552, r_hip_roll: 0.0765, r_hip_pitch: -0.0498, r_knee: 0.694, r_ankle_pitch: 0.8102, r_ankle_roll: -0.0682}
- beat: 3.75
  pose: {head_pan: -0.0881, head_tilt: -0.1885, l_shoulder_pitch: 0.8185, l_shoulder_roll: 0.1717, l_elbow: 1.6643, r_shoulder_pitch: 1.5567, r_shoulder_roll: 0.2, r_elbow: 0.7729, l_hip_yaw: 0.0647, l_hip_roll: -0.0191,
    l_hip_pitch: 0.8708, l_knee: 0.5365, l_ankle_pitch: -0.2545, l_ankle_roll: 0.0354, r_hip_yaw: 0.0732, r_hip_roll: 0.0876, r_hip_pitch: -0.0223, r_knee: 0.7009, r_ankle_pitch: 0.8032, r_ankle_roll: -0.0716}
- beat: 3.875
  pose: {head_pan: -0.0908, head_tilt: -0.1865, l_shoulder_pitch: 0.8052, l_shoulder_roll: 0.1657, l_elbow: 1.6659, r_shoulder_pitch: 1.5475, r_shoulder_roll: 0.2, r_elbow: 0.7729, l_hip_yaw: 0.0738, l_hip_roll: -0.0112,
    l_hip_pitch: 0.8759, l_knee: 0.5345, l_ankle_pitch: -0.2566, l_ankle_roll: 0.0327, r_hip_yaw: 0.0828, r_hip_roll: 0.095, r_hip_pitch: -0.0128, r_knee: 0.7003, r_ankle_pitch: 0.7983, r_ankle_roll: -0.0738}
- beat: 4
  pose: {head_pan: -0.0928, head_tilt: -0.1856, l_shoulder_pitch: 0.7993, l_shoulder_roll: 0.1621, l_elbow: 1.6651, r_shoulder_pitch: 1.5424, r_shoulder_roll: 0.2, r_elbow: 0.7719, l_hip_yaw: 0.0786, l_hip_roll: -0.007,
    l_hip_pitch: 0.8779, l_knee: 0.535, l_ankle_pitch: -0.2565, l_ankle_roll: 0.0313, r_hip_yaw: 0.0878, r_hip_roll: 0.0989, r_hip_pitch: -0.0099, r_knee: 0.6987, r_ankle_pitch: 0.7955, r_ankle_roll: -0.075}
- beat: 4.125
  pose: {head_pan: -0.0948, head_tilt: -0.185, l_shoulder_pitch: 0.7949, l_shoulder_roll: 0.1592, l_elbow: 1.6634, r_shoulder_pitch: 1.5375, r_shoulder_roll: 0.2, r_elbow: 0.7703, l_hip_yaw: 0.0829, l_hip_roll: -0.0033,
    l_hip_pitch: 0.8793, l_knee: 0.5364, l_ankle_pitch: -0.2556, l_ankle_roll: 0.03, r_hip_yaw: 0.0922, r_hip_roll: 0.1023, r_hip_pitch: -0.0086, r_knee: 0.6965, r_ankle_pitch: 0.7929, r_ankle_roll: -0.076}
- beat: 4.25
  pose: {head_pan: -0.098, head_tilt: -0.1851, l_shoulder_pitch: 0.791, l_shoulder_roll: 0.1564, l_elbow: 1.6598, r_shoulder_pitch: 1.5306, r_shoulder_roll: 0.2, r_elbow: 0.7667, l_hip_yaw: 0.0889, l_hip_roll: 0.0015,
    l_hip_pitch: 0.8801, l_knee: 0.5405, l_ankle_pitch: -0.2526, l_ankle_roll: 0.0283, r_hip_yaw: 0.0981, r_hip_roll: 0.1068, r_hip_pitch: -0.01, r_knee: 0.6918, r_ankle_pitch: 0.7891, r_ankle_roll: -0.0773}
- beat: 4.375
  pose: {head_pan: -0.1012, head_tilt: -0.1868, l_shoulder_pitch: 0.7906, l_shoulder_roll: 0.1568, l_elbow: 1.6595, r_shoulder_pitch: 1.5252, r_shoulder_roll: 0.2, r_elbow: 0.7629, l_hip_yaw: 0.0947, l_hip_roll: 0.0035,
    l_hip_pitch: 0.8771, l_knee: 0.5491, l_ankle_pitch: -0.2455, l_ankle_roll: 0.0277, r_hip_yaw: 0.1034, r_hip_roll: 0.1085, r_hip_pitch: -0.0186, r_knee: 0.6845, r_ankle_pitch: 0.7862, r_ankle_roll: -0.0777}
- beat: 4.5
  pose: {head_pan: -0.1022, head_tilt: -0.1871, l_shoulder_pitch: 0.7883, l_shoulder_roll: 0.1607, l_elbow: 1.6806, r_shoulder_pitch: 1.5293, r_shoulder_roll: 0.2, r_elbow: 0.7705, l_hip_yaw: 0.0982, l_hip_roll: -0.0059,
    l_hip_pitch: 0.8691, l_knee: 0.5546, l_ankle_pitch: -0.2384, l_ankle_roll: 0.0312, r_hip_yaw: 0.1062, r_hip_roll: 0.0991, r_hip_pitch: -0.0289, r_knee: 0.683, r_ankle_pitch: 0.7884, r_ankle_roll: -0.0742}
- beat: 4.625
  pose: {head_pan: -0.1038, head_tilt: -0.1851, l_shoulder_pitch: 0.7747, l_shoulder_roll: 0.1641, l_elbow: 1.7198, r_shoulder_pitch: 1.5374, r_shoulder_roll: 0.2, r_elbow: 0.7878, l_hip_yaw: 0.0983, l_hip_roll: -0.02,
    l_hip_pitch: 0.8617, l_knee: 0.5538, l_ankle_pitch: -0.2356, l_ankle_roll: 0.0364, r_hip_yaw: 0.106, r_hip_roll: 0.0853, r_hip_pitch: -0.0335, r_knee: 0.6875, r_ankle_pitch: 0.7936, r_ankle_roll: -0.0691}
- beat: 4.75
  pose: {head_pan: -0.1072, head_tilt: -0.1829, l_shoulder_pitch: 0.7652, l_shoulder_roll: 0.1684, l_elbow: 1.7485, r_shoulder_pitch: 1.541, r_shoulder_roll: 0.2, r_elbow: 0.801, l_hip_yaw: 0.0907, l_hip_roll: -0.0223,
    l_hip_pitch: 0.8628, l_knee: 0.5505, l_ankle_pitch: -0.2387, l_ankle_roll: 0.0371, r_hip_yaw: 0.0986, r_hip_roll: 0.0834, r_hip_pitch: -0.0323, r_knee: 0.6902, r_ankle_pitch: 0.7964, r_ankle_roll: -0.0688}
- beat: 4.875
  pose: {head_pan: -0.1095, head_tilt: -0.1808, l_shoulder_pitch: 0.7646, l_shoulder_roll: 0.174, l_elbow: 1.7624, r_shoulder_pitch: 1.5448, r_shoulder_roll: 0.2, r_elbow: 0.8083, l_hip_yaw: 0.0804, l_hip_roll: -0.0178,
    l_hip_pitch: 0.8683, l_knee: 0.5459, l_ankle_pitch: -0.2447, l_ankle_roll: 0.0353, r_hip_yaw: 0.0887, r_hip_roll: 0.0882, r_hip_pitch: -0.0278, r_knee: 0.6918, r_ankle_pitch: 0.7975, r_ankle_roll: -0.0711}
- beat: 5
  pose: {head_pan: -0.1106, head_tilt: -0.1789, l_shoulder_pitch: 0.7668, l_shoulder_roll: 0.1788, l_elbow: 1.7693, r_shoulder_pitch: 1.5486, r_shoulder_roll: 0.2, r_elbow: 0.8129, l_hip_yaw: 0.0717, l_hip_roll: -0.013,
    l_hip_pitch: 0.8734, l_knee: 0.5419, l_ankle_pitch: -0.2501, l_ankle_roll: 0.0333, r_hip_yaw: 0.0804, r_hip_roll: 0.0932, r_hip_pitch: -0.0233, r_knee: 0.6932, r_ankle_pitch: 0.7982, r_ankle_roll: -0.0733}
- beat: 5.125
  pose: {head_pan: -0.1115, head_tilt: -0.1768, l_shoulder_pitch: 0.7698, l_shoulder_roll: 0.1841, l_elbow: 1.7757, r_shoulder_pitch: 1.553, r_shoulder_roll: 0.2, r_elbow: 0.818, l_hip_yaw: 0.0617, l_hip_roll: -0.0076,
    l_hip_pitch: 0.8791, l_knee: 0.5372, l_ankle_pitch: -0.2564, l_ankle_roll: 0.031, r_hip_yaw: 0.0709, r_hip_roll: 0.0989, r_hip_pitch: -0.0183, r_knee: 0.6949, r_ankle_pitch: 0.7991, r_ankle_roll: -0.0759}
- beat: 5.25
  pose: {head_pan: -0.1123, head_tilt: -0.1726, l_shoulder_pitch: 0.7763, l_shoulder_roll: 0.1928, l_elbow: 1.7856, r_shoulder_pitch: 1.5611, r_shoulder_roll: 0.2, r_elbow: 0.8278, l_hip_yaw: 0.0411, l_hip_roll: 0.0024,
    l_hip_pitch: 0.8901, l_knee: 0.5276, l_ankle_pitch: -0.269, l_ankle_roll: 0.0267, r_hip_yaw: 0.0512, r_hip_roll: 0.1092, r_hip_pitch: -0.0085, r_knee: 0.6993, r_ankle_pitch: 0.8018, r_ankle_roll: -0.0806}
- beat: 5.375
  pose: {head_pan: -0.1117, head_tilt: -0.1664, l_shoulder_pitch: 0.782, l_shoulder_roll: 0.201, l_elbow: 1.7975, r_shoulder_pitch: 1.5689, r_shoulder_roll: 0.2, r_elbow: 0.8431, l_hip_yaw: 0.0017, l_hip_roll: 0.0152,
    l_hip_pitch: 0.9064, l_knee: 0.5103, l_ankle_pitch: -0.2907, l_ankle_roll: 0.021, r_hip_yaw: 0.0132, r_hip_roll: 0.1225, r_hip_pitch: 0.0061, r_knee: 0.7098, r_ankle_pitch: 0.8099, r_ankle_roll: -0.0869}
- beat: 5.5
  pose: {head_pan: -0.108, head_tilt: -0.1625, l_shoulder_pitch: 0.7694, l_shoulder_roll: 0.1997, l_elbow: 1.798, r_shoulder_pitch: 1.5586, r_shoulder_roll: 0.2, r_elbow: 0.8498, l_hip_yaw: -0.0556, l_hip_roll: 0.0222,
    l_hip_pitch: 0.9186, l_knee: 0.4958, l_ankle_pitch: -0.3111, l_ankle_roll: 0.0168, r_hip_yaw: -0.0435, r_hip_roll: 0.1294, r_hip_pitch: 0.0077, r_knee: 0.7204, r_ankle_pitch: 0.8253, r_ankle_roll: -0.0911}
- beat: 5.625
  pose: {head_pan: -0.1026, head_tilt: -0.1585, l_shoulder_pitch: 0.7525, l_shoulder_roll: 0.1973, l_elbow: 1.7877, r_shoulder_pitch: 1.5421, r_shoulder_roll: 0.2, r_elbow: 0.842, l_hip_yaw: -0.113, l_hip_roll: 0.0214,
    l_hip_pitch: 0.9203, l_knee: 0.4966, l_ankle_pitch: -0.3178, l_ankle_roll: 0.0152, r_hip_yaw: -0.1016, r_hip_roll: 0.1275, r_hip_pitch: -0.0149, r_knee: 0.7184, r_ankle_pitch: 0.84, r_ankle_roll: -0.0916}
- beat: 5.75
  pose: {head_pan: -0.0991, head_tilt: -0.1532, l_shoulder_pitch: 0.7533, l_shoulder_roll: 0.1993, l_elbow: 1.7857, r_shoulder_pitch: 1.5396, r_shoulder_roll: 0.2, r_elbow: 0.8395, l_hip_yaw: -0.1512, l_hip_roll: 0.0175,
    l_hip_pitch: 0.9181, l_knee: 0.5016, l_ankle_pitch: -0.3182, l_ankle_roll: 0.0152, r_hip_yaw: -0.1408, r_hip_roll: 0.1224, r_hip_pitch: -0.0375, r_knee: 0.7129, r_ankle_pitch: 0.8494, r_ankle_roll: -0.0902}
- beat: 5.875
  pose: {head_pan: -0.0976, head_tilt: -0.1504, l_shoulder_pitch: 0.7587, l_shoulder_roll: 0.2008, l_elbow: 1.7896, r_shoulder_pitch: 1.5439, r_shoulder_roll: 0.2, r_elbow: 0.842, l_hip_yaw: -0.1711, l_hip_roll: 0.0145,
    l_hip_pitch: 0.9168, l_knee: 0.5041, l_ankle_pitch: -0.3183, l_ankle_roll: 0.0155, r_hip_yaw: -0.1612, r_hip_roll: 0.1185, r_hip_pitch: -0.0494, r_knee: 0.7101, r_ankle_pitch: 0.8545, r_ankle_roll: -0.089}
- beat: 6
  pose: {head_pan: -0.0968, head_tilt: -0.1491, l_shoulder_pitch: 0.7627, l_shoulder_roll: 0.2013, l_elbow: 1.7931, r_shoulder_pitch: 1.5479, r_shoulder_roll: 0.2, r_elbow: 0.8444, l_hip_yaw: -0.1819, l_hip_roll: 0.0128,
    l_hip_pitch: 0.9162, l_knee: 0.505, l_ankle_pitch: -0.3187, l_ankle_roll: 0.0157, r_hip_yaw: -0.1722, r_hip_roll: 0.1163, r_hip_pitch: -0.0551, r_knee: 0.7091, r_ankle_pitch: 0.8573, r_ankle_roll: -0.0882}
- beat: 6.125
  pose: {head_pan: -0.0962, head_tilt: -0.1479, l_shoulder_pitch: 0.7668, l_shoulder_roll: 0.2015, l_elbow: 1.7972, r_shoulder_pitch: 1.5524, r_shoulder_roll: 0.2, r_elbow: 0.8471, l_hip_yaw: -0.192, l_hip_roll: 0.0113,
    l_hip_pitch: 0.916, l_knee: 0.5054, l_ankle_pitch: -0.3194, l_ankle_roll: 0.0158, r_hip_yaw: -0.1826, r_hip_roll: 0.1142, r_hip_pitch: -0.0599, r_knee: 0.7085, r_ankle_pitch: 0.8601, r_ankle_roll: -0.0875}
- beat: 6.25
  pose: {head_pan: -0.0949, head_tilt: -0.146, l_shoulder_pitch: 0.7732, l_shoulder_roll: 0.2009, l_elbow: 1.8031, r_shoulder_pitch: 1.5589, r_shoulder_roll: 0.2, r_elbow: 0.8502, l_hip_yaw: -0.2084, l_hip_roll: 0.0099,
    l_hip_pitch: 0.9165, l_knee: 0.5046, l_ankle_pitch: -0.3219, l_ankle_roll: 0.0156, r_hip_yaw: -0.1992, r_hip_roll: 0.1118, r_hip_pitch: -0.0653, r_knee: 0.7088, r_ankle_pitch: 0.8647, r_ankle_roll: -0.0867}
- beat: 6.375
  pose: {head_pan: -0.0924, head_tilt: -0.1423, l_shoulder_pitch: 0.7776, l_shoulder_roll: 0.2008, l_elbow: 1.809, r_shoulder_pitch: 1.563, r_shoulder_roll: 0.2, r_elbow: 0.8498, l_hip_yaw: -0.2309, l_hip_roll: 0.0129,
    l_hip_pitch: 0.9201, l_knee: 0.5012, l_ankle_pitch: -0.3279, l_ankle_roll: 0.0134, r_hip_yaw: -0.2217, r_hip_roll: 0.113, r_hip_pitch: -0.0682, r_knee: 0.7105, r_ankle_pitch: 0.8702, r_ankle_roll: -0.0872}
- beat: 6.5
  pose: {head_pan: -0.0892, head_tilt: -0.1414, l_shoulder_pitch: 0.7646, l_shoulder_roll: 0.2071, l_elbow: 1.8198, r_shoulder_pitch: 1.5542, r_shoulder_roll: 0.2, r_elbow: 0.8529, l_hip_yaw: -0.2373, l_hip_roll: 0.0317,
    l_hip_pitch: 0.9292, l_knee: 0.5005, l_ankle_pitch: -0.3325, l_ankle_roll: 0.0057, r_hip_yaw: -0.2277, r_hip_roll: 0.1307, r_hip_pitch: -0.0637, r_knee: 0.7057, r_ankle_pitch: 0.8663, r_ankle_roll: -0.0938}
- beat: 6.625
  pose: {head_pan: -0.0884, head_tilt: -0.1524, l_shoulder_pitch: 0.7421, l_shoulder_roll: 0.2088, l_elbow: 1.828, r_shoulder_pitch: 1.5414, r_shoulder_roll: 0.2, r_elbow: 0.8567, l_hip_yaw: -0.2016, l_hip_roll: 0.0622,
    l_hip_pitch: 0.9387, l_knee: 0.5104, l_ankle_pitch: -0.326, l_ankle_roll: -0.0044, r_hip_yaw: -0.1912, r_hip_roll: 0.1625, r_hip_pitch: -0.0537, r_knee: 0.688, r_ankle_pitch: 0.8451, r_ankle_roll: -0.1052}
- beat: 6.75
  pose: {head_pan: -0.0908, head_tilt: -0.1658, l_shoulder_pitch: 0.7405, l_shoulder_roll: 0.205, l_elbow: 1.8144, r_shoulder_pitch: 1.5386, r_shoulder_roll: 0.2, r_elbow: 0.8447, l_hip_yaw: -0.1468, l_hip_roll: 0.0813,
    l_hip_pitch: 0.9419, l_knee: 0.522, l_ankle_pitch: -0.3141, l_ankle_roll: -0.0094, r_hip_yaw: -0.1357, r_hip_roll: 0.1835, r_hip_pitch: -0.042, r_knee: 0.6731, r_ankle_pitch: 0.8223, r_ankle_roll: -0.1122}
- beat: 6.875
  pose: {head_pan: -0.0928, head_tilt: -0.173, l_shoulder_pitch: 0.7534, l_shoulder_roll: 0.202, l_elbow: 1.7954, r_shoulder_pitch: 1.5414, r_shoulder_roll: 0.2, r_elbow: 0.8333, l_hip_yaw: -0.1055, l_hip_roll: 0.0866,
    l_hip_pitch: 0.941, l_knee: 0.5277, l_ankle_pitch: -0.3058, l_ankle_roll: -0.0099, r_hip_yaw: -0.0942, r_hip_roll: 0.19, r_hip_pitch: -0.0321, r_knee: 0.6676, r_ankle_pitch: 0.8088, r_ankle_roll: -0.1139}
- beat: 7
  pose: {head_pan: -0.0938, head_tilt: -0.1767, l_shoulder_pitch: 0.7647, l_shoulder_roll: 0.1999, l_elbow: 1.7824, r_shoulder_pitch: 1.5443, r_shoulder_roll: 0.2, r_elbow: 0.8272, l_hip_yaw: -0.0805, l_hip_roll: 0.0874,
    l_hip_pitch: 0.9395, l_knee: 0.5302, l_ankle_pitch: -0.301, l_ankle_roll: -0.0094, r_hip_yaw: -0.0691, r_hip_roll: 0.1914, r_hip_pitch: -0.0258, r_knee: 0.6659, r_ankle_pitch: 0.8016, r_ankle_roll: -0.1139}
- beat: 7.125
  pose: {head_pan: -0.0943, head_tilt: -0.1798, l_shoulder_pitch: 0.7783, l_shoulder_roll: 0.1975, l_elbow: 1.7691, r_shoulder_pitch: 1.5483, r_shoulder_roll: 0.2, r_elbow: 0.8232, l_hip_yaw: -0.0559, l_hip_roll: 0.0853,
    l_hip_pitch: 0.9368, l_knee: 0.5318, l_ankle_pitch: -0.2963, l_ankle_roll: -0.0077, r_hip_yaw: -0.0444, r_hip_roll: 0.1897, r_hip_pitch: -0.0195, r_knee: 0.666, r_ankle_pitch: 0.7958, r_ankle_roll: -0.1127}
- beat: 7.25
  pose: {head_pan: -0.0942, head_tilt: -0.1843, l_shoulder_pitch: 0.8021, l_shoulder_roll: 0.193, l_elbow: 1.749, r_shoulder_pitch: 1.557, r_shoulder_roll: 0.2, r_elbow: 0.8202, l_hip_yaw: -0.0162, l_hip_roll: 0.0781,
    l_hip_pitch: 0.9306, l_knee: 0.5337, l_ankle_pitch: -0.2883, l_ankle_roll: -0.0037, r_hip_yaw: -0.0046, r_hip_roll: 0.1829, r_hip_pitch: -0.01, r_knee: 0.6679, r_ankle_pitch: 0.7879, r_ankle_roll: -0.1092}
- beat: 7.375
  pose: {head_pan: -0.0922, head_tilt: -0.1882, l_shoulder_pitch: 0.8366, l_shoulder_roll: 0.1864, l_elbow: 1.7301, r_shoulder_pitch: 1.5774, r_shoulder_roll: 0.2, r_elbow: 0.8238, l_hip_yaw: 0.0387, l_hip_roll: 0.0575,
    l_hip_pitch: 0.9166, l_knee: 0.5351, l_ankle_pitch: -0.2758, l_ankle_roll: 0.0055, r_hip_yaw: 0.0499, r_hip_roll: 0.1624, r_hip_pitch: 0.0008, r_knee: 0.675, r_ankle_pitch: 0.7811, r_ankle_roll: -0.0999}
- beat: 7.5
  pose: {head_pan: -0.0885, head_tilt: -0.1879, l_shoulder_pitch: 0.8663, l_shoulder_roll: 0.1846, l_elbow: 1.7267, r_shoulder_pitch: 1.6069, r_shoulder_roll: 0.2, r_elbow: 0.8288, l_hip_yaw: 0.0926, l_hip_roll: 0.0235,
    l_hip_pitch: 0.896, l_knee: 0.5332, l_ankle_pitch: -0.2626, l_ankle_roll: 0.0195, r_hip_yaw: 0.1032, r_hip_roll: 0.1277, r_hip_pitch: 0.0098, r_knee: 0.6893, r_ankle_pitch: 0.7805, r_ankle_roll: -0.0852}
- beat: 7.625
  pose: {head_pan: -0.0863, head_tilt: -0.1846, l_shoulder_pitch: 0.8742, l_shoulder_roll: 0.191, l_elbow: 1.7325, r_shoulder_pitch: 1.6197, r_shoulder_roll: 0.2, r_elbow: 0.8312, l_hip_yaw: 0.1275, l_hip_roll: -0.009,
    l_hip_pitch: 0.8758, l_knee: 0.5325, l_ankle_pitch: -0.251, l_ankle_roll: 0.0321, r_hip_yaw: 0.137, r_hip_roll: 0.0942, r_hip_pitch: 0.0101, r_knee: 0.7021, r_ankle_pitch: 0.7848, r_ankle_roll: -0.0716}
- beat: 7.75
  pose: {head_pan: -0.0866, head_tilt: -0.1821, l_shoulder_pitch: 0.8679, l_shoulder_roll: 0.198, l_elbow: 1.7355, r_shoulder_pitch: 1.6132, r_shoulder_roll: 0.2, r_elbow: 0.8334, l_hip_yaw: 0.1456, l_hip_roll: -0.0276,
    l_hip_pitch: 0.8616, l_knee: 0.5372, l_ankle_pitch: -0.2403, l_ankle_roll: 0.0391, r_hip_yaw: 0.1543, r_hip_roll: 0.0748, r_hip_pitch: 0.0021, r_knee: 0.7053, r_ankle_pitch: 0.7875, r_ankle_roll: -0.0637}
- beat: 7.875
  pose: {head_pan: -0.0873, head_tilt: -0.1816, l_shoulder_pitch: 0.8584, l_shoulder_roll: 0.2006, l_elbow: 1.737, r_shoulder_pitch: 1.603, r_shoulder_roll: 0.2, r_elbow: 0.836, l_hip_yaw: 0.1541, l_hip_roll: -0.0351,
    l_hip_pitch: 0.8542, l_knee: 0.542, l_ankle_pitch: -0.2335, l_ankle_roll: 0.0419, r_hip_yaw: 0.1621, r_hip_roll: 0.0668, r_hip_pitch: -0.005, r_knee: 0.7044, r_ankle_pitch: 0.7882, r_ankle_roll: -0.0604}
- beat: 8
  pose: {head_pan: -0.0877, head_tilt: -0.182, l_shoulder_pitch: 0.8514, l_shoulder_roll: 0.2008, l_elbow: 1.7376, r_shoulder_pitch: 1.596, r_shoulder_roll: 0.2, r_elbow: 0.8377, l_hip_yaw: 0.158, l_hip_roll: -0.0385,
    l_hip_pitch: 0.8505, l_knee: 0.5448, l_ankle_pitch: -0.2298, l_ankle_roll: 0.0432, r_hip_yaw: 0.1657, r_hip_roll: 0.0633, r_hip_pitch: -0.0091, r_knee: 0.7034, r_ankle_pitch: 0.7885, r_ankle_roll: -0.0589}
- beat: 8.125
  pose: {head_pan: -0.0879, head_tilt: -0.1831, l_shoulder_pitch: 0.8439, l_shoulder_roll: 0.1995, l_elbow: 1.7375, r_shoulder_pitch: 1.5888, r_shoulder_roll: 0.2, r_elbow: 0.8389, l_hip_yaw: 0.1604, l_hip_roll: -0.0409,
    l_hip_pitch: 0.8476, l_knee: 0.5472, l_ankle_pitch: -0.2268, l_ankle_roll: 0.0441, r_hip_yaw: 0.1679, r_hip_roll: 0.0607, r_hip_pitch: -0.0129, r_knee: 0.7023, r_ankle_pitch: 0.7888, r_ankle_roll: -0.0578}
- beat: 8.25
  pose: {head_pan: -0.0882, head_tilt: -0.1855, l_shoulder_pitch: 0.8321, l_shoulder_roll: 0.1945, l_elbow: 1.7354, r_shoulder_pitch: 1.5776, r_shoulder_roll: 0.2, r_elbow: 0.8396, l_hip_yaw: 0.1616, l_hip_roll: -0.0438,
    l_hip_pitch: 0.8443, l_knee: 0.5503, l_ankle_pitch: -0.2235, l_ankle_roll: 0.0453, r_hip_yaw: 0.1687, r_hip_roll: 0.0578, r_hip_pitch: -0.0181, r_knee: 0.7009, r_ankle_pitch: 0.7895, r_ankle_roll: -0.0566}
- beat: 8.375
  pose: {head_pan: -0.0879, head_tilt: -0.1871, l_shoulder_pitch: 0.8222, l_shoulder_roll: 0.1815, l_elbow: 1.7285, r_shoulder_pitch: 1.5683, r_shoulder_roll: 0.2, r_elbow: 0.8389, l_hip_yaw: 0.1546, l_hip_roll: -0.0464,
    l_hip_pitch: 0.8435, l_knee: 0.5497, l_ankle_pitch: -0.2244, l_ankle_roll: 0.0464, r_hip_yaw: 0.1617, r_hip_roll: 0.0557, r_hip_pitch: -0.0208, r_knee: 0.7019, r_ankle_pitch: 0.792, r_ankle_roll: -0.056}
- beat: 8.5
  pose: {head_pan: -0.0859, head_tilt: -0.1826, l_shoulder_pitch: 0.8258, l_shoulder_roll: 0.1699, l_elbow: 1.725, r_shoulder_pitch: 1.5736, r_shoulder_roll: 0.2, r_elbow: 0.8392, l_hip_yaw: 0.1389, l_hip_roll: -0.048,
    l_hip_pitch: 0.8474, l_knee: 0.5422, l_ankle_pitch: -0.2325, l_ankle_roll: 0.0471, r_hip_yaw: 0.1464, r_hip_roll: 0.0551, r_hip_pitch: -0.0161, r_knee: 0.7077, r_ankle_pitch: 0.7967, r_ankle_roll: -0.0563}
- beat: 8.625
  pose: {head_pan: -0.0831, head_tilt: -0.1793, l_shoulder_pitch: 0.8309, l_shoulder_roll: 0.1744, l_elbow: 1.7367, r_shoulder_pitch: 1.5857, r_shoulder_roll: 0.2, r_elbow: 0.8412, l_hip_yaw: 0.1266, l_hip_roll: -0.0457,
    l_hip_pitch: 0.8515, l_knee: 0.539, l_ankle_pitch: -0.2374, l_ankle_roll: 0.0461, r_hip_yaw: 0.1345, r_hip_roll: 0.0582, r_hip_pitch: -0.0145, r_knee: 0.7091, r_ankle_pitch: 0.7988, r_ankle_roll: -0.0581}
- beat: 8.75
  pose: {head_pan: -0.082, head_tilt: -0.178, l_shoulder_pitch: 0.8331, l_shoulder_roll: 0.1832, l_elbow: 1.7512, r_shoulder_pitch: 1.5965, r_shoulder_roll: 0.2, r_elbow: 0.8452, l_hip_yaw: 0.1197, l_hip_roll: -0.0415,
    l_hip_pitch: 0.8541, l_knee: 0.5403, l_ankle_pitch: -0.2382, l_ankle_roll: 0.0443, r_hip_yaw: 0.1276, r_hip_roll: 0.0628, r_hip_pitch: -0.0167, r_knee: 0.7061, r_ankle_pitch: 0.7985, r_ankle_roll: -0.0603}
- beat: 8.875
  pose: {head_pan: -0.0818, head_tilt: -0.1773, l_shoulder_pitch: 0.835, l_shoulder_roll: 0.1877, l_elbow: 1.7583, r_shoulder_pitch: 1.6018, r_shoulder_roll: 0.2, r_elbow: 0.847, l_hip_yaw: 0.1157, l_hip_roll: -0.0383,
    l_hip_pitch: 0.8559, l_knee: 0.5413, l_ankle_pitch: -0.2387, l_ankle_roll: 0.043, r_hip_yaw: 0.1236, r_hip_roll: 0.0662, r_hip_pitch: -0.0181, r_knee: 0.704, r_ankle_pitch: 0.798, r_ankle_roll: -0.0618}
- beat: 9
  pose: {head_pan: -0.0817, head_tilt: -0.1771, l_shoulder_pitch: 0.8364, l_shoulder_roll: 0.1897, l_elbow: 1.7607, r_shoulder_pitch: 1.6033, r_shoulder_roll: 0.2, r_elbow: 0.8471, l_hip_yaw: 0.1133, l_hip_roll: -0.0362,
    l_hip_pitch: 0.8571, l_knee: 0.5418, l_ankle_pitch: -0.2391, l_ankle_roll: 0.0422, r_hip_yaw: 0.1213, r_hip_roll: 0.0685, r_hip_pitch: -0.0186, r_knee: 0.7027, r_ankle_pitch: 0.7977, r_ankle_roll: -0.0628}
- beat: 9.125
  pose: {head_pan: -0.0817, head_tilt: -0.1771, l_shoulder_pitch: 0.8378, l_shoulder_roll: 0.1914, l_elbow: 1.7622, r_shoulder_pitch: 1.6041, r_shoulder_roll: 0.2, r_elbow: 0.8469, l_hip_yaw: 0.1109, l_hip_roll: -0.0339,
    l_hip_pitch: 0.8583, l_knee: 0.5423, l_ankle_pitch: -0.2396, l_ankle_roll: 0.0413, r_hip_yaw: 0.1189, r_hip_roll: 0.0709, r_hip_pitch: -0.0192, r_knee: 0.7015, r_ankle_pitch: 0.7973, r_ankle_roll: -0.0638}
- beat: 9.25
  pose: {head_pan: -0.0817, head_tilt: -0.1774, l_shoulder_pitch: 0.8395, l_shoulder_roll: 0.1935, l_elbow: 1.7625, r_shoulder_pitch: 1.603, r_shoulder_roll: 0.2, r_elbow: 0.846, l_hip_yaw: 0.1065, l_hip_roll: -0.0295,
    l_hip_pitch: 0.8608, l_knee: 0.5433, l_ankle_pitch: -0.2404, l_ankle_roll: 0.0396, r_hip_yaw: 0.1146, r_hip_roll: 0.0754, r_hip_pitch: -0.0201, r_knee: 0.6991, r_ankle_pitch: 0.7965, r_ankle_roll: -0.0657}
- beat: 9.375
  pose: {head_pan: -0.0821, head_tilt: -0.1792, l_shoulder_pitch: 0.8398, l_shoulder_roll: 0.1944, l_elbow: 1.7603, r_shoulder_pitch: 1.5967, r_shoulder_roll: 0.2, r_elbow: 0.8462, l_hip_yaw: 0.0976, l_hip_roll: -0.02,
    l_hip_pitch: 0.8656, l_knee: 0.5462, l_ankle_pitch: -0.2416, l_ankle_roll: 0.0359, r_hip_yaw: 0.1058, r_hip_roll: 0.0853, r_hip_pitch: -0.0231, r_knee: 0.6934, r_ankle_pitch: 0.7945, r_ankle_roll: -0.0697}
- beat: 9.5
  pose: {head_pan: -0.083, head_tilt: -0.1845, l_shoulder_pitch: 0.836, l_shoulder_roll: 0.1918, l_elbow: 1.7594, r_shoulder_pitch: 1.5824, r_shoulder_roll: 0.2, r_elbow: 0.8517, l_hip_yaw: 0.0783, l_hip_roll: 0.0023,
    l_hip_pitch: 0.8764, l_knee: 0.5558, l_ankle_pitch: -0.2421, l_ankle_roll: 0.0273, r_hip_yaw: 0.0866, r_hip_roll: 0.108, r_hip_pitch: -0.0323, r_knee: 0.6784, r_ankle_pitch: 0.7896, r_ankle_roll: -0.0787}
- beat: 9.625
  pose: {head_pan: -0.0831, head_tilt: -0.1893, l_shoulder_pitch: 0.8257, l_shoulder_roll: 0.1893, l_elbow: 1.7685, r_shoulder_pitch: 1.5638, r_shoulder_roll: 0.2, r_elbow: 0.8598, l_hip_yaw: 0.0426, l_hip_roll: 0.0363,
    l_hip_pitch: 0.8935, l_knee: 0.5712, l_ankle_pitch: -0.2432, l_ankle_roll: 0.0138, r_hip_yaw: 0.0511, r_hip_roll: 0.1422, r_hip_pitch: -0.0487, r_knee: 0.6555, r_ankle_pitch: 0.7839, r_ankle_roll: -0.0924}
- beat: 9.75
  pose: {head_pan: -0.0814, head_tilt: -0.1894, l_shoulder_pitch: 0.8094, l_shoulder_roll: 0.186, l_elbow: 1.7856, r_shoulder_pitch: 1.5495, r_shoulder_roll: 0.2, r_elbow: 0.8695, l_hip_yaw: -0.0012, l_hip_roll: 0.0639,
    l_hip_pitch: 0.9096, l_knee: 0.5814, l_ankle_pitch: -0.2482, l_ankle_roll: 0.0023, r_hip_yaw: 0.0074, r_hip_roll: 0.1696, r_hip_pitch: -0.0638, r_knee: 0.6385, r_ankle_pitch: 0.7834, r_ankle_roll: -0.1036}
- beat: 9.875
  pose: {head_pan: -0.0795, head_tilt: -0.1881, l_shoulder_pitch: 0.7908, l_shoulder_roll: 0.1835, l_elbow: 1.7985, r_shoulder_pitch: 1.5363, r_shoulder_roll: 0.2, r_elbow: 0.8765, l_hip_yaw: -0.0355, l_hip_roll: 0.0792,
    l_hip_pitch: 0.9197, l_knee: 0.585, l_ankle_pitch: -0.2536, l_ankle_roll: -0.0044, r_hip_yaw: -0.0268, r_hip_roll: 0.1842, r_hip_pitch: -0.0734, r_knee: 0.6303, r_ankle_pitch: 0.7858, r_ankle_roll: -0.1098}
- beat: 10
  pose: {head_pan: -0.0782, head_tilt: -0.1869, l_shoulder_pitch: 0.7749, l_shoulder_roll: 0.1818, l_elbow: 1.8044, r_shoulder_pitch: 1.5241, r_shoulder_roll: 0.2, r_elbow: 0.8786, l_hip_yaw: -0.0582, l_hip_roll: 0.0874,
    l_hip_pitch: 0.9256, l_knee: 0.5859, l_ankle_pitch: -0.2579, l_ankle_roll: -0.0083, r_hip_yaw: -0.0495, r_hip_roll: 0.1919, r_hip_pitch: -0.079, r_knee: 0.6264, r_ankle_pitch: 0.7884, r_ankle_roll: -0.1131}
- beat: 10.125
  pose: {head_pan: -0.077, head_tilt: -0.1855, l_shoulder_pitch: 0.7558, l_shoulder_roll: 0.1796, l_elbow: 1.8084, r_shoulder_pitch: 1.5089, r_shoulder_roll: 0.2, r_elbow: 0.8787, l_hip_yaw: -0.0823, l_hip_roll: 0.0954,
    l_hip_pitch: 0.9315, l_knee: 0.5861, l_ankle_pitch: -0.2628, l_ankle_roll: -0.0121, r_hip_yaw: -0.0736, r_hip_roll: 0.1991, r_hip_pitch: -0.0845, r_knee: 0.6232, r_ankle_pitch: 0.7915, r_ankle_roll: -0.1161}
- beat: 10.25
  pose: {head_pan: -0.0757, head_tilt: -0.1814, l_shoulder_pitch: 0.7123, l_shoulder_roll: 0.1727, l_elbow: 1.803, r_shoulder_pitch: 1.4704, r_shoulder_roll: 0.2, r_elbow: 0.8673, l_hip_yaw: -0.128, l_hip_roll: 0.1093,
    l_hip_pitch: 0.9419, l_knee: 0.5831, l_ankle_pitch: -0.2737, l_ankle_roll: -0.019, r_hip_yaw: -0.1192, r_hip_roll: 0.2107, r_hip_pitch: -0.0925, r_knee: 0.6197, r_ankle_pitch: 0.7987, r_ankle_roll: -0.1208}
- beat: 10.375
  pose: {head_pan: -0.0778, head_tilt: -0.1666, l_shoulder_pitch: 0.634, l_shoulder_roll: 0.1532, l_elbow: 1.7585, r_shoulder_pitch: 1.3871, r_shoulder_roll: 0.2, r_elbow: 0.8231, l_hip_yaw: -0.2081, l_hip_roll: 0.1364,
    l_hip_pitch: 0.9609, l_knee: 0.5703, l_ankle_pitch: -0.2979, l_ankle_roll: -0.0329, r_hip_yaw: -0.1991, r_hip_roll: 0.2318, r_hip_pitch: -0.0996, r_knee: 0.6188, r_ankle_pitch: 0.8126, r_ankle_roll: -0.1287}
- beat: 10.5
  pose: {head_pan: -0.0873, head_tilt: -0.1285, l_shoulder_pitch: 0.5638, l_shoulder_roll: 0.1144, l_elbow: 1.6302, r_shoulder_pitch: 1.2602, r_shoulder_roll: 0.2, r_elbow: 0.7411, l_hip_yaw: -0.3123, l_hip_roll: 0.1896,
    l_hip_pitch: 0.9906, l_knee: 0.5375, l_ankle_pitch: -0.3411, l_ankle_roll: -0.0591, r_hip_yaw: -0.3028, r_hip_roll: 0.2719, r_hip_pitch: -0.091, r_knee: 0.6271, r_ankle_pitch: 0.8322, r_ankle_roll: -0.1419}
- beat: 10.625
  pose: {head_pan: -0.093, head_tilt: -0.0861, l_shoulder_pitch: 0.5175, l_shoulder_roll: 0.0705, l_elbow: 1.4735, r_shoulder_pitch: 1.1319, r_shoulder_roll: 0.2, r_elbow: 0.6569, l_hip_yaw: -0.4002, l_hip_roll: 0.251,
    l_hip_pitch: 1.0196, l_knee: 0.5005, l_ankle_pitch: -0.384, l_ankle_roll: -0.0885, r_hip_yaw: -0.3908, r_hip_roll: 0.3177, r_hip_pitch: -0.0729, r_knee: 0.6403, r_ankle_pitch: 0.8509, r_ankle_roll: -0.1557}
- beat: 10.75
  pose: {head_pan: -0.0946, head_tilt: -0.063, l_shoulder_pitch: 0.4782, l_shoulder_roll: 0.0457, l_elbow: 1.3738, r_shoulder_pitch: 1.0385, r_shoulder_roll: 0.2, r_elbow: 0.6065, l_hip_yaw: -0.4519, l_hip_roll: 0.2923,
    l_hip_pitch: 1.0366, l_knee: 0.4844, l_ankle_pitch: -0.4046, l_ankle_roll: -0.1078, r_hip_yaw: -0.4432, r_hip_roll: 0.3475, r_hip_pitch: -0.0677, r_knee: 0.6429, r_ankle_pitch: 0.8609, r_ankle_roll: -0.1637}
- beat: 10.875
  pose: {head_pan: -0.096, head_tilt: -0.0552, l_shoulder_pitch: 0.4514, l_shoulder_roll: 0.0373, l_elbow: 1.3325, r_shoulder_pitch: 0.9891, r_shoulder_roll: 0.2, r_elbow: 0.5863, l_hip_yaw: -0.4756, l_hip_roll: 0.3124,
    l_hip_pitch: 1.044, l_knee: 0.4837, l_ankle_pitch: -0.4093, l_ankle_roll: -0.1171, r_hip_yaw: -0.4676, r_hip_roll: 0.3619, r_hip_pitch: -0.0722, r_knee: 0.6375, r_ankle_pitch: 0.8633, r_ankle_roll: -0.1672}
- beat: 11
  pose: {head_pan: -0.0971, head_tilt: -0.0524, l_shoulder_pitch: 0.4354, l_shoulder_roll: 0.0347, l_elbow: 1.3158, r_shoulder_pitch: 0.9646, r_shoulder_roll: 0.2, r_elbow: 0.5773, l_hip_yaw: -0.4865, l_hip_roll: 0.3224,
    l_hip_pitch: 1.0474, l_knee: 0.4859, l_ankle_pitch: -0.4097, l_ankle_roll: -0.1216, r_hip_yaw: -0.4788, r_hip_roll: 0.3691, r_hip_pitch: -0.0768, r_knee: 0.6323, r_ankle_pitch: 0.8633, r_ankle_roll: -0.1688}
- beat: 11.125
  pose: {head_pan: -0.0984, head_tilt: -0.0509, l_shoulder_pitch: 0.4198, l_shoulder_roll: 0.034, l_elbow: 1.3061, r_shoulder_pitch: 0.9453, r_shoulder_roll: 0.2, r_elbow: 0.5699, l_hip_yaw: -0.4942, l_hip_roll: 0.3307,
    l_hip_pitch: 1.0501, l_knee: 0.49, l_ankle_pitch: -0.4085, l_ankle_roll: -0.1253, r_hip_yaw: -0.4869, r_hip_roll: 0.3752, r_hip_pitch: -0.0824, r_knee: 0.6258, r_ankle_pitch: 0.8622, r_ankle_roll: -0.1702}
- beat: 11.25
  pose: {head_pan: -0.1, head_tilt: -0.0493, l_shoulder_pitch: 0.3961, l_shoulder_roll: 0.0347, l_elbow: 1.301, r_shoulder_pitch: 0.9238, r_shoulder_roll: 0.2, r_elbow: 0.5589, l_hip_yaw: -0.5009, l_hip_roll: 0.342,
    l_hip_pitch: 1.0537, l_knee: 0.498, l_ankle_pitch: -0.4049, l_ankle_roll: -0.1299, r_hip_yaw: -0.494, r_hip_roll: 0.384, r_hip_pitch: -0.091, r_knee: 0.6145, r_ankle_pitch: 0.8587, r_ankle_roll: -0.1724}
- beat: 11.375
  pose: {head_pan: -0.1008, head_tilt: -0.048, l_shoulder_pitch: 0.3716, l_shoulder_roll: 0.0362, l_elbow: 1.3134, r_shoulder_pitch: 0.9184, r_shoulder_roll: 0.2, r_elbow: 0.5486, l_hip_yaw: -0.495, l_hip_roll: 0.352,
    l_hip_pitch: 1.0565, l_knee: 0.5039, l_ankle_pitch: -0.4011, l_ankle_roll: -0.1329, r_hip_yaw: -0.488, r_hip_roll: 0.3939, r_hip_pitch: -0.0953, r_knee: 0.6017, r_ankle_pitch: 0.8509, r_ankle_roll: -0.1753}
- beat: 11.5
  pose: {head_pan: -0.1024, head_tilt: -0.0496, l_shoulder_pitch: 0.3607, l_shoulder_roll: 0.0366, l_elbow: 1.3404, r_shoulder_pitch: 0.9336, r_shoulder_roll: 0.2, r_elbow: 0.5609, l_hip_yaw: -0.4676, l_hip_roll: 0.3533,
    l_hip_pitch: 1.0549, l_knee: 0.4943, l_ankle_pitch: -0.4037, l_ankle_roll: -0.1306, r_hip_yaw: -0.4597, r_hip_roll: 0.3992, r_hip_pitch: -0.0844, r_knee: 0.5946, r_ankle_pitch: 0.8388, r_ankle_roll: -0.1771}
- beat: 11.625
  pose: {head_pan: -0.1003, head_tilt: -0.0519, l_shoulder_pitch: 0.3619, l_shoulder_roll: 0.039, l_elbow: 1.3569, r_shoulder_pitch: 0.9428, r_shoulder_roll: 0.2, r_elbow: 0.5772, l_hip_yaw: -0.4208, l_hip_roll: 0.3443,
    l_hip_pitch: 1.0549, l_knee: 0.4864, l_ankle_pitch: -0.404, l_ankle_roll: -0.1234, r_hip_yaw: -0.4111, r_hip_roll: 0.3981, r_hip_pitch: -0.0603, r_knee: 0.6001, r_ankle_pitch: 0.8283, r_ankle_roll: -0.178}
- beat: 11.75
  pose: {head_pan: -0.0923, head_tilt: -0.0512, l_shoulder_pitch: 0.3566, l_shoulder_roll: 0.0433, l_elbow: 1.3627, r_shoulder_pitch: 0.9389, r_shoulder_roll: 0.2, r_elbow: 0.5817, l_hip_yaw: -0.3738, l_hip_roll: 0.3274,
    l_hip_pitch: 1.0561, l_knee: 0.4929, l_ankle_pitch: -0.3956, l_ankle_roll: -0.1139, r_hip_yaw: -0.3624, r_hip_roll: 0.3896, r_hip_pitch: -0.0404, r_knee: 0.6097, r_ankle_pitch: 0.8218, r_ankle_roll: -0.1769}
- beat: 11.875
  pose: {head_pan: -0.0858, head_tilt: -0.0475, l_shoulder_pitch: 0.3502, l_shoulder_roll: 0.0463, l_elbow: 1.3674, r_shoulder_pitch: 0.9363, r_shoulder_roll: 0.2, r_elbow: 0.5858, l_hip_yaw: -0.3407, l_hip_roll: 0.3091,
    l_hip_pitch: 1.0535, l_knee: 0.495, l_ankle_pitch: -0.3896, l_ankle_roll: -0.1046, r_hip_yaw: -0.3282, r_hip_roll: 0.3773, r_hip_pitch: -0.0275, r_knee: 0.6174, r_ankle_pitch: 0.818, r_ankle_roll: -0.1737}
- beat: 12
  pose: {head_pan: -0.0819, head_tilt: -0.0444, l_shoulder_pitch: 0.3471, l_shoulder_roll: 0.048, l_elbow: 1.3706, r_shoulder_pitch: 0.9361, r_shoulder_roll: 0.2, r_elbow: 0.5887, l_hip_yaw: -0.3204, l_hip_roll: 0.296,
    l_hip_pitch: 1.0508, l_knee: 0.494, l_ankle_pitch: -0.3869, l_ankle_roll: -0.0981, r_hip_yaw: -0.3072, r_hip_roll: 0.3678, r_hip_pitch: -0.0188, r_knee: 0.6232, r_ankle_pitch: 0.816, r_ankle_roll: -0.171}
- beat: 12.125
  pose: {head_pan: -0.0783, head_tilt: -0.0407, l_shoulder_pitch: 0.3466, l_shoulder_roll: 0.0498, l_elbow: 1.374, r_shoulder_pitch: 0.9384, r_shoulder_roll: 0.2, r_elbow: 0.5915, l_hip_yaw: -0.2993, l_hip_roll: 0.2809,
    l_hip_pitch: 1.0471, l_knee: 0.4899, l_ankle_pitch: -0.3858, l_ankle_roll: -0.0908, r_hip_yaw: -0.2853, r_hip_roll: 0.3563, r_hip_pitch: -0.0076, r_knee: 0.6317, r_ankle_pitch: 0.815, r_ankle_roll: -0.1674}
- beat: 12.25
  pose: {head_pan: -0.0728, head_tilt: -0.0346, l_shoulder_pitch: 0.3508, l_shoulder_roll: 0.0532, l_elbow: 1.3794, r_shoulder_pitch: 0.9463, r_shoulder_roll: 0.2, r_elbow: 0.5961, l_hip_yaw: -0.2631, l_hip_roll: 0.2535,
    l_hip_pitch: 1.0406, l_knee: 0.4789, l_ankle_pitch: -0.3863, l_ankle_roll: -0.078, r_hip_yaw: -0.2477, r_hip_roll: 0.335, r_hip_pitch: 0.0155, r_knee: 0.6507, r_ankle_pitch: 0.8149, r_ankle_roll: -0.1608}
- beat: 12.375
  pose: {head_pan: -0.0676, head_tilt: -0.0271, l_shoulder_pitch: 0.3724, l_shoulder_roll: 0.0606, l_elbow: 1.3859, r_shoulder_pitch: 0.9692, r_shoulder_roll: 0.2, r_elbow: 0.6026, l_hip_yaw: -0.2065, l_hip_roll: 0.2096,
    l_hip_pitch: 1.0326, l_knee: 0.4532, l_ankle_pitch: -0.3935, l_ankle_roll: -0.0582, r_hip_yaw: -0.1887, r_hip_roll: 0.2994, r_hip_pitch: 0.064, r_knee: 0.6933, r_ankle_pitch: 0.8196, r_ankle_roll: -0.1497}
- beat: 12.5
  pose: {head_pan: -0.0671, head_tilt: -0.0239, l_shoulder_pitch: 0.411, l_shoulder_roll: 0.0727, l_elbow: 1.3894, r_shoulder_pitch: 1.0021, r_shoulder_roll: 0.2, r_elbow: 0.6085, l_hip_yaw: -0.1431, l_hip_roll: 0.1633,
    l_hip_pitch: 1.0292, l_knee: 0.422, l_ankle_pitch: -0.4053, l_ankle_roll: -0.0378, r_hip_yaw: -0.1225, r_hip_roll: 0.2605, r_hip_pitch: 0.1287, r_knee: 0.7503, r_ankle_pitch: 0.8278, r_ankle_roll: -0.1371}
- beat: 12.625
  pose: {head_pan: -0.0701, head_tilt: -0.0255, l_shoulder_pitch: 0.4389, l_shoulder_roll: 0.0792, l_elbow: 1.3885, r_shoulder_pitch: 1.0192, r_shoulder_roll: 0.2, r_elbow: 0.6135, l_hip_yaw: -0.0953, l_hip_roll: 0.1372,
    l_hip_pitch: 1.0302, l_knee: 0.406, l_ankle_pitch: -0.4107, l_ankle_roll: -0.0261, r_hip_yaw: -0.0729, r_hip_roll: 0.238, r_hip_pitch: 0.1725, r_knee: 0.7839, r_ankle_pitch: 0.8291, r_ankle_roll: -0.1293}
- beat: 12.75
  pose: {head_pan: -0.0719, head_tilt: -0.0246, l_shoulder_pitch: 0.4433, l_shoulder_roll: 0.0769, l_elbow: 1.3848, r_shoulder_pitch: 1.0165, r_shoulder_roll: 0.2, r_elbow: 0.6176, l_hip_yaw: -0.0682, l_hip_roll: 0.1325,
    l_hip_pitch: 1.0323, l_knee: 0.4032, l_ankle_pitch: -0.41, l_ankle_roll: -0.0233, r_hip_yaw: -0.045, r_hip_roll: 0.234, r_hip_pitch: 0.1889, r_knee: 0.7888, r_ankle_pitch: 0.8231, r_ankle_roll: -0.1273}
- beat: 12.875
  pose: {head_pan: -0.0712, head_tilt: -0.0229, l_shoulder_pitch: 0.4407, l_shoulder_roll: 0.0737, l_elbow: 1.3805, r_shoulder_pitch: 1.0103, r_shoulder_roll: 0.2, r_elbow: 0.6177, l_hip_yaw: -0.0542, l_hip_roll: 0.1329,
    l_hip_pitch: 1.034, l_knee: 0.403, l_ankle_pitch: -0.409, l_ankle_roll: -0.0229, r_hip_yaw: -0.0307, r_hip_roll: 0.2344, r_hip_pitch: 0.1956, r_knee: 0.7875, r_ankle_pitch: 0.8182, r_ankle_roll: -0.127}
- beat: 13
  pose: {head_pan: -0.0695, head_tilt: -0.0217, l_shoulder_pitch: 0.4387, l_shoulder_roll: 0.0724, l_elbow: 1.3774, r_shoulder_pitch: 1.0066, r_shoulder_roll: 0.2, r_elbow: 0.6165, l_hip_yaw: -0.0466, l_hip_roll: 0.1329,
    l_hip_pitch: 1.0349, l_knee: 0.4028, l_ankle_pitch: -0.4085, l_ankle_roll: -0.0227, r_hip_yaw: -0.0229, r_hip_roll: 0.2344, r_hip_pitch: 0.1994, r_knee: 0.787, r_ankle_pitch: 0.8156, r_ankle_roll: -0.1268}
- beat: 13.125
  pose: {head_pan: -0.0671, head_tilt: -0.0207, l_shoulder_pitch: 0.437, l_shoulder_roll: 0.0717, l_elbow: 1.3745, r_shoulder_pitch: 1.0034, r_shoulder_roll: 0.2, r_elbow: 0.6149, l_hip_yaw: -0.0392, l_hip_roll: 0.1323,
    l_hip_pitch: 1.0357, l_knee: 0.4024, l_ankle_pitch: -0.408, l_ankle_roll: -0.0222, r_hip_yaw: -0.0153, r_hip_roll: 0.2338, r_hip_pitch: 0.2033, r_knee: 0.7871, r_ankle_pitch: 0.8133, r_ankle_roll: -0.1264}
- beat: 13.25
  pose: {head_pan: -0.0613, head_tilt: -0.0195, l_shoulder_pitch: 0.435, l_shoulder_roll: 0.0722, l_elbow: 1.3699, r_shoulder_pitch: 0.9991, r_shoulder_roll: 0.2, r_elbow: 0.6125, l_hip_yaw: -0.027, l_hip_roll: 0.1291,
    l_hip_pitch: 1.0362, l_knee: 0.4015, l_ankle_pitch: -0.4072, l_ankle_roll: -0.0206, r_hip_yaw: -0.0028, r_hip_roll: 0.2308, r_hip_pitch: 0.2099, r_knee: 0.7887, r_ankle_pitch: 0.8105, r_ankle_roll: -0.125}
- beat: 13.375
  pose: {head_pan: -0.0482, head_tilt: -0.0215, l_shoulder_pitch: 0.431, l_shoulder_roll: 0.0736, l_elbow: 1.3637, r_shoulder_pitch: 0.9916, r_shoulder_roll: 0.1995, r_elbow: 0.614, l_hip_yaw: -0.0107,
    l_hip_roll: 0.1198, l_hip_pitch: 1.0337, l_knee: 0.4016, l_ankle_pitch: -0.404, l_ankle_roll: -0.0166, r_hip_yaw: 0.0135, r_hip_roll: 0.2219, r_hip_pitch: 0.2154, r_knee: 0.7912, r_ankle_pitch: 0.808,
    r_ankle_roll: -0.1214}
- beat: 13.5
  pose: {head_pan: -0.0282, head_tilt: -0.0328, l_shoulder_pitch: 0.4215, l_shoulder_roll: 0.0665, l_elbow: 1.3501, r_shoulder_pitch: 0.9775, r_shoulder_roll: 0.1953, r_elbow: 0.6221, l_hip_yaw: -0.0023,
    l_hip_roll: 0.1069, l_hip_pitch: 1.024, l_knee: 0.4085, l_ankle_pitch: -0.3946, l_ankle_roll: -0.0112, r_hip_yaw: 0.0213, r_hip_roll: 0.2097, r_hip_pitch: 0.2041, r_knee: 0.7857, r_ankle_pitch: 0.8062,
    r_ankle_roll: -0.1165}
- beat: 13.625
  pose: {head_pan: -0.0134, head_tilt: -0.046, l_shoulder_pitch: 0.4202, l_shoulder_roll: 0.0595, l_elbow: 1.3326, r_shoulder_pitch: 0.9679, r_shoulder_roll: 0.1868, r_elbow: 0.625, l_hip_yaw: -0.0046,
    l_hip_roll: 0.0981, l_hip_pitch: 1.0123, l_knee: 0.4187, l_ankle_pitch: -0.3839, l_ankle_roll: -0.0075, r_hip_yaw: 0.0178, r_hip_roll: 0.2014, r_hip_pitch: 0.1822, r_knee: 0.7745, r_ankle_pitch: 0.8054,
    r_ankle_roll: -0.1132}
- beat: 13.75
  pose: {head_pan: -0.009, head_tilt: -0.0518, l_shoulder_pitch: 0.429, l_shoulder_roll: 0.0644, l_elbow: 1.3233, r_shoulder_pitch: 0.9672, r_shoulder_roll: 0.1829, r_elbow: 0.6253, l_hip_yaw: -0.0099,
    l_hip_roll: 0.0942, l_hip_pitch: 1.0045, l_knee: 0.4263, l_ankle_pitch: -0.3769, l_ankle_roll: -0.0061, r_hip_yaw: 0.0117, r_hip_roll: 0.1978, r_hip_pitch: 0.1652, r_knee: 0.7662, r_ankle_pitch: 0.8054,
    r_ankle_roll: -0.112}
- beat: 13.875
  pose: {head_pan: -0.0086, head_tilt: -0.0538, l_shoulder_pitch: 0.4356, l_shoulder_roll: 0.0703, l_elbow: 1.3189, r_shoulder_pitch: 0.9674, r_shoulder_roll: 0.1827, r_elbow: 0.6242, l_hip_yaw: -0.0146,
    l_hip_roll: 0.0918, l_hip_pitch: 0.9994, l_knee: 0.4313, l_ankle_pitch: -0.3725, l_ankle_roll: -0.0054, r_hip_yaw: 0.0063, r_hip_roll: 0.1957, r_hip_pitch: 0.1535, r_knee: 0.7609, r_ankle_pitch: 0.8059,
    r_ankle_roll: -0.1114}
- beat: 14
  pose: {head_pan: -0.009, head_tilt: -0.0548, l_shoulder_pitch: 0.4384, l_shoulder_roll: 0.0739, l_elbow: 1.3167, r_shoulder_pitch: 0.9666, r_shoulder_roll: 0.1833, r_elbow: 0.623, l_hip_yaw: -0.0181,
    l_hip_roll: 0.0898, l_hip_pitch: 0.996, l_knee: 0.4346, l_ankle_pitch: -0.3697, l_ankle_roll: -0.0049, r_hip_yaw: 0.0025, r_hip_roll: 0.1938, r_hip_pitch: 0.1459, r_knee: 0.7577, r_ankle_pitch: 0.8065,
    r_ankle_roll: -0.1109}
- beat: 14.125
  pose: {head_pan: -0.0097, head_tilt: -0.0559, l_shoulder_pitch: 0.4404, l_shoulder_roll: 0.077, l_elbow: 1.3148, r_shoulder_pitch: 0.9652, r_shoulder_roll: 0.1839, r_elbow: 0.6216, l_hip_yaw: -0.022,
    l_hip_roll: 0.0872, l_hip_pitch: 0.9925, l_knee: 0.4377, l_ankle_pitch: -0.3668, l_ankle_roll: -0.0041, r_hip_yaw: -0.0018, r_hip_roll: 0.1915, r_hip_pitch: 0.1381, r_knee: 0.7548, r_ankle_pitch: 0.8075,
    r_ankle_roll: -0.1102}
- beat: 14.25
  pose: {head_pan: -0.011, head_tilt: -0.0583, l_shoulder_pitch: 0.4404, l_shoulder_roll: 0.0791, l_elbow: 1.3121, r_shoulder_pitch: 0.9605, r_shoulder_roll: 0.184, r_elbow: 0.6195, l_hip_yaw: -0.0298,
    l_hip_roll: 0.0802, l_hip_pitch: 0.986, l_knee: 0.4421, l_ankle_pitch: -0.3625, l_ankle_roll: -0.0016, r_hip_yaw: -0.0103, r_hip_roll: 0.1849, r_hip_pitch: 0.1255, r_knee: 0.7521, r_ankle_pitch: 0.8107,
    r_ankle_roll: -0.1081}
- beat: 14.375
  pose: {head_pan: -0.0122, head_tilt: -0.0653, l_shoulder_pitch: 0.4355, l_shoulder_roll: 0.0716, l_elbow: 1.3042, r_shoulder_pitch: 0.9496, r_shoulder_roll: 0.1779, r_elbow: 0.6192, l_hip_yaw: -0.0445,
    l_hip_roll: 0.0632, l_hip_pitch: 0.9765, l_knee: 0.4436, l_ankle_pitch: -0.3594, l_ankle_roll: 0.0047, r_hip_yaw: -0.0258, r_hip_roll: 0.1687, r_hip_pitch: 0.1125, r_knee: 0.7572, r_ankle_pitch: 0.8203,
    r_ankle_roll: -0.1025}
- beat: 14.5
  pose: {head_pan: -0.0136, head_tilt: -0.0794, l_shoulder_pitch: 0.4323, l_shoulder_roll: 0.0515, l_elbow: 1.2765, r_shoulder_pitch: 0.931, r_shoulder_roll: 0.1581, r_elbow: 0.6221, l_hip_yaw: -0.0657,
    l_hip_roll: 0.0443, l_hip_pitch: 0.969, l_knee: 0.4412, l_ankle_pitch: -0.3603, l_ankle_roll: 0.012, r_hip_yaw: -0.0475, r_hip_roll: 0.1505, r_hip_pitch: 0.1034, r_knee: 0.7683, r_ankle_pitch: 0.8341,
    r_ankle_roll: -0.0957}
- beat: 14.625
  pose: {head_pan: -0.016, head_tilt: -0.0891, l_shoulder_pitch: 0.435, l_shoulder_roll: 0.0349, l_elbow: 1.2442, r_shoulder_pitch: 0.9059, r_shoulder_roll: 0.1343, r_elbow: 0.6268, l_hip_yaw: -0.0854,
    l_hip_roll: 0.0391, l_hip_pitch: 0.965, l_knee: 0.4442, l_ankle_pitch: -0.3592, l_ankle_roll: 0.0143, r_hip_yaw: -0.068, r_hip_roll: 0.1453, r_hip_pitch: 0.0896, r_knee: 0.7667, r_ankle_pitch: 0.8404,
    r_ankle_roll: -0.0934}
- beat: 14.75
  pose: {head_pan: -0.0158, head_tilt: -0.0889, l_shoulder_pitch: 0.4254, l_shoulder_roll: 0.0322, l_elbow: 1.2386, r_shoulder_pitch: 0.8886, r_shoulder_roll: 0.1284, r_elbow: 0.6278, l_hip_yaw: -0.0911,
    l_hip_roll: 0.0422, l_hip_pitch: 0.9636, l_knee: 0.4502, l_ankle_pitch: -0.3552, l_ankle_roll: 0.0132, r_hip_yaw: -0.074, r_hip_roll: 0.1482, r_hip_pitch: 0.0784, r_knee: 0.757, r_ankle_pitch: 0.8383,
    r_ankle_roll: -0.0942}
- beat: 14.875
  pose: {head_pan: -0.0145, head_tilt: -0.0853, l_shoulder_pitch: 0.4147, l_shoulder_roll: 0.0367, l_elbow: 1.2442, r_shoulder_pitch: 0.8819, r_shoulder_roll: 0.1316, r_elbow: 0.6273, l_hip_yaw: -0.0886,
    l_hip_roll: 0.0461, l_hip_pitch: 0.9633, l_knee: 0.4547, l_ankle_pitch: -0.3517, l_ankle_roll: 0.0117, r_hip_yaw: -0.0717, r_hip_roll: 0.152, r_hip_pitch: 0.0732, r_knee: 0.749, r_ankle_pitch: 0.8344,
    r_ankle_roll: -0.0955}
- beat: 15
  pose: {head_pan: -0.0135, head_tilt: -0.0824, l_shoulder_pitch: 0.4093, l_shoulder_roll: 0.0403, l_elbow: 1.2487, r_shoulder_pitch: 0.8799, r_shoulder_roll: 0.1344, r_elbow: 0.6271, l_hip_yaw: -0.0855,
    l_hip_roll: 0.0487, l_hip_pitch: 0.9634, l_knee: 0.4571, l_ankle_pitch: -0.3498, l_ankle_roll: 0.0107, r_hip_yaw: -0.0686, r_hip_roll: 0.1545, r_hip_pitch: 0.0713, r_knee: 0.7446, r_ankle_pitch: 0.8316,
    r_ankle_roll: -0.0964}
- beat: 15.125
  pose: {head_pan: -0.0126, head_tilt: -0.079, l_shoulder_pitch: 0.4056, l_shoulder_roll: 0.044, l_elbow: 1.2532, r_shoulder_pitch: 0.8793, r_shoulder_roll: 0.1372, r_elbow: 0.6269, l_hip_yaw: -0.0814,
    l_hip_roll: 0.0514, l_hip_pitch: 0.9638, l_knee: 0.4591, l_ankle_pitch: -0.3481, l_ankle_roll: 0.0097, r_hip_yaw: -0.0645, r_hip_roll: 0.1571, r_hip_pitch: 0.0705, r_knee: 0.7408, r_ankle_pitch: 0.8287,
    r_ankle_roll: -0.0974}
- beat: 15.25
  pose: {head_pan: -0.0115, head_tilt: -0.073, l_shoulder_pitch: 0.406, l_shoulder_roll: 0.0482, l_elbow: 1.2587, r_shoulder_pitch: 0.8825, r_shoulder_roll: 0.1406, r_elbow: 0.6265, l_hip_yaw: -0.0727,
    l_hip_roll: 0.0554, l_hip_pitch: 0.965, l_knee: 0.4603, l_ankle_pitch: -0.3468, l_ankle_roll: 0.0083, r_hip_yaw: -0.0557, r_hip_roll: 0.1611, r_hip_pitch: 0.0729, r_knee: 0.7373, r_ankle_pitch: 0.8242,
    r_ankle_roll: -0.0987}
- beat: 15.375
  pose: {head_pan: -0.0121, head_tilt: -0.0639, l_shoulder_pitch: 0.4186, l_shoulder_roll: 0.048, l_elbow: 1.2615, r_shoulder_pitch: 0.8944, r_shoulder_roll: 0.1417, r_elbow: 0.6264, l_hip_yaw: -0.0548,
    l_hip_roll: 0.0593, l_hip_pitch: 0.968, l_knee: 0.4579, l_ankle_pitch: -0.3475, l_ankle_roll: 0.0073, r_hip_yaw: -0.0373, r_hip_roll: 0.1649, r_hip_pitch: 0.0845, r_knee: 0.7386, r_ankle_pitch: 0.8184,
    r_ankle_roll: -0.0998}
- beat: 15.5
  pose: {head_pan: -0.0153, head_tilt: -0.0578, l_shoulder_pitch: 0.4416, l_shoulder_roll: 0.0417, l_elbow: 1.2577, r_shoulder_pitch: 0.9095, r_shoulder_roll: 0.1371, r_elbow: 0.6291, l_hip_yaw: -0.0229,
    l_hip_roll: 0.0567, l_hip_pitch: 0.97, l_knee: 0.4524, l_ankle_pitch: -0.3484, l_ankle_roll: 0.0093, r_hip_yaw: -0.0046, r_hip_roll: 0.1623, r_hip_pitch: 0.1056, r_knee: 0.7463, r_ankle_pitch: 0.8119,
    r_ankle_roll: -0.0979}
- beat: 15.625
  pose: {head_pan: -0.0166, head_tilt: -0.0595, l_shoulder_pitch: 0.4582, l_shoulder_roll: 0.0338, l_elbow: 1.248, r_shoulder_pitch: 0.9137, r_shoulder_roll: 0.1299, r_elbow: 0.6315, l_hip_yaw: 0.025, l_hip_roll: 0.0395,
    l_hip_pitch: 0.9683, l_knee: 0.4444, l_ankle_pitch: -0.347, l_ankle_roll: 0.0169, r_hip_yaw: 0.044, r_hip_roll: 0.1448, r_hip_pitch: 0.1346, r_knee: 0.7621, r_ankle_pitch: 0.8061, r_ankle_roll: -0.09}
- beat: 15.75
  pose: {head_pan: -0.0175, head_tilt: -0.0604, l_shoulder_pitch: 0.458, l_shoulder_roll: 0.0335, l_elbow: 1.2446, r_shoulder_pitch: 0.9112, r_shoulder_roll: 0.1328, r_elbow: 0.6282, l_hip_yaw: 0.0778,
    l_hip_roll: 0.0172, l_hip_pitch: 0.9678, l_knee: 0.4341, l_ankle_pitch: -0.3463, l_ankle_roll: 0.0259, r_hip_yaw: 0.0976, r_hip_roll: 0.121, r_hip_pitch: 0.17, r_knee: 0.7822, r_ankle_pitch: 0.8009,
    r_ankle_roll: -0.0798}
- beat: 15.875
  pose: {head_pan: -0.0196, head_tilt: -0.0596, l_shoulder_pitch: 0.4518, l_shoulder_roll: 0.0412, l_elbow: 1.2472, r_shoulder_pitch: 0.9086, r_shoulder_roll: 0.1426, r_elbow: 0.6231, l_hip_yaw: 0.1148,
    l_hip_roll: 0.0047, l_hip_pitch: 0.9696, l_knee: 0.4274, l_ankle_pitch: -0.3463, l_ankle_roll: 0.0305, r_hip_yaw: 0.1351, r_hip_roll: 0.1069, r_hip_pitch: 0.1957, r_knee: 0.7943, r_ankle_pitch: 0.7957,
    r_ankle_roll: -0.0737}
- beat: 16
  pose: {head_pan: -0.0213, head_tilt: -0.0589, l_shoulder_pitch: 0.4474, l_shoulder_roll: 0.0478, l_elbow: 1.2496, r_shoulder_pitch: 0.907, r_shoulder_roll: 0.1498, r_elbow: 0.6197, l_hip_yaw: 0.1355,
    l_hip_roll: -0.001, l_hip_pitch: 0.9713, l_knee: 0.4239, l_ankle_pitch: -0.3463, l_ankle_roll: 0.0325, r_hip_yaw: 0.1562, r_hip_roll: 0.1, r_hip_pitch: 0.2099, r_knee: 0.8, r_ankle_pitch: 0.7922, r_ankle_roll: -0.0707}
