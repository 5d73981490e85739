# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_133_136
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 133-136, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0152, head_tilt: -0.029, l_shoulder_pitch: 0.1835, l_shoulder_roll: 0.2526, l_elbow: 1.1837, r_shoulder_pitch: -0.0082, r_shoulder_roll: -0.4808, r_elbow: 1.5845, l_hip_yaw: -0.1371,
    l_hip_roll: -0.0015, l_hip_pitch: 0.9004, l_knee: 0.5987, l_ankle_pitch: -0.2055, l_ankle_roll: 0.0363, r_hip_yaw: -0.1271, r_hip_roll: 0.1021, r_hip_pitch: -0.073, r_knee: 0.6197, r_ankle_pitch: 0.7895,
    r_ankle_roll: -0.0678}
- beat: 0.125
  pose: {head_pan: -0.0135, head_tilt: -0.0283, l_shoulder_pitch: 0.1914, l_shoulder_roll: 0.256, l_elbow: 1.1769, r_shoulder_pitch: -0.0112, r_shoulder_roll: -0.4847, r_elbow: 1.585, l_hip_yaw: -0.1423,
    l_hip_roll: 0.0019, l_hip_pitch: 0.9027, l_knee: 0.5982, l_ankle_pitch: -0.2073, l_ankle_roll: 0.0349, r_hip_yaw: -0.1321, r_hip_roll: 0.1053, r_hip_pitch: -0.0729, r_knee: 0.6191, r_ankle_pitch: 0.7897,
    r_ankle_roll: -0.0689}
- beat: 0.25
  pose: {head_pan: -0.0119, head_tilt: -0.0282, l_shoulder_pitch: 0.2032, l_shoulder_roll: 0.2621, l_elbow: 1.1664, r_shoulder_pitch: -0.0215, r_shoulder_roll: -0.4883, r_elbow: 1.5847, l_hip_yaw: -0.1482,
    l_hip_roll: 0.0068, l_hip_pitch: 0.9054, l_knee: 0.6004, l_ankle_pitch: -0.2078, l_ankle_roll: 0.033, r_hip_yaw: -0.1381, r_hip_roll: 0.1098, r_hip_pitch: -0.075, r_knee: 0.6166, r_ankle_pitch: 0.7894,
    r_ankle_roll: -0.0705}
- beat: 0.375
  pose: {head_pan: -0.0114, head_tilt: -0.0293, l_shoulder_pitch: 0.2188, l_shoulder_roll: 0.2773, l_elbow: 1.1534, r_shoulder_pitch: -0.0461, r_shoulder_roll: -0.485, r_elbow: 1.5831, l_hip_yaw: -0.152,
    l_hip_roll: 0.0153, l_hip_pitch: 0.9086, l_knee: 0.6115, l_ankle_pitch: -0.2025, l_ankle_roll: 0.0295, r_hip_yaw: -0.1422, r_hip_roll: 0.118, r_hip_pitch: -0.0836, r_knee: 0.6081, r_ankle_pitch: 0.7869,
    r_ankle_roll: -0.0737}
- beat: 0.5
  pose: {head_pan: -0.0113, head_tilt: -0.0336, l_shoulder_pitch: 0.2324, l_shoulder_roll: 0.3, l_elbow: 1.14, r_shoulder_pitch: -0.0844, r_shoulder_roll: -0.4615, r_elbow: 1.5735, l_hip_yaw: -0.1471, l_hip_roll: 0.0275,
    l_hip_pitch: 0.9114, l_knee: 0.6379, l_ankle_pitch: -0.1863, l_ankle_roll: 0.0245, r_hip_yaw: -0.138, r_hip_roll: 0.1303, r_hip_pitch: -0.1018, r_knee: 0.5913, r_ankle_pitch: 0.7809, r_ankle_roll: -0.0786}
- beat: 0.625
  pose: {head_pan: -0.0132, head_tilt: -0.0393, l_shoulder_pitch: 0.2278, l_shoulder_roll: 0.3116, l_elbow: 1.1361, r_shoulder_pitch: -0.1091, r_shoulder_roll: -0.4313, r_elbow: 1.5615, l_hip_yaw: -0.1237,
    l_hip_roll: 0.0348, l_hip_pitch: 0.9109, l_knee: 0.6622, l_ankle_pitch: -0.1677, l_ankle_roll: 0.0218, r_hip_yaw: -0.1152, r_hip_roll: 0.1385, r_hip_pitch: -0.113, r_knee: 0.5783, r_ankle_pitch: 0.7729,
    r_ankle_roll: -0.0821}
- beat: 0.75
  pose: {head_pan: -0.0171, head_tilt: -0.0406, l_shoulder_pitch: 0.2139, l_shoulder_roll: 0.3117, l_elbow: 1.1384, r_shoulder_pitch: -0.1074, r_shoulder_roll: -0.4164, r_elbow: 1.5596, l_hip_yaw: -0.0878,
    l_hip_roll: 0.0332, l_hip_pitch: 0.9075, l_knee: 0.6635, l_ankle_pitch: -0.1608, l_ankle_roll: 0.0227, r_hip_yaw: -0.079, r_hip_roll: 0.1378, r_hip_pitch: -0.1027, r_knee: 0.5787, r_ankle_pitch: 0.7652,
    r_ankle_roll: -0.0822}
- beat: 0.875
  pose: {head_pan: -0.0206, head_tilt: -0.0406, l_shoulder_pitch: 0.2027, l_shoulder_roll: 0.3091, l_elbow: 1.1387, r_shoulder_pitch: -0.0995, r_shoulder_roll: -0.4142, r_elbow: 1.5631, l_hip_yaw: -0.0583,
    l_hip_roll: 0.0276, l_hip_pitch: 0.9034, l_knee: 0.6562, l_ankle_pitch: -0.16, l_ankle_roll: 0.0251, r_hip_yaw: -0.0491, r_hip_roll: 0.1326, r_hip_pitch: -0.0885, r_knee: 0.5838, r_ankle_pitch: 0.7603,
    r_ankle_roll: -0.0804}
- beat: 1
  pose: {head_pan: -0.023, head_tilt: -0.0409, l_shoulder_pitch: 0.1963, l_shoulder_roll: 0.3072, l_elbow: 1.1381, r_shoulder_pitch: -0.0951, r_shoulder_roll: -0.4144, r_elbow: 1.566, l_hip_yaw: -0.04,
    l_hip_roll: 0.0233, l_hip_pitch: 0.9006, l_knee: 0.6507, l_ankle_pitch: -0.1599, l_ankle_roll: 0.0268, r_hip_yaw: -0.0305, r_hip_roll: 0.1285, r_hip_pitch: -0.0792, r_knee: 0.5876, r_ankle_pitch: 0.7575,
    r_ankle_roll: -0.0789}
- beat: 1.125
  pose: {head_pan: -0.0261, head_tilt: -0.0419, l_shoulder_pitch: 0.1909, l_shoulder_roll: 0.3049, l_elbow: 1.1369, r_shoulder_pitch: -0.0939, r_shoulder_roll: -0.4152, r_elbow: 1.5691, l_hip_yaw: -0.0221,
    l_hip_roll: 0.0184, l_hip_pitch: 0.8976, l_knee: 0.6453, l_ankle_pitch: -0.1597, l_ankle_roll: 0.0286, r_hip_yaw: -0.0123, r_hip_roll: 0.1238, r_hip_pitch: -0.0702, r_knee: 0.5915, r_ankle_pitch: 0.7549,
    r_ankle_roll: -0.0771}
- beat: 1.25
  pose: {head_pan: -0.0323, head_tilt: -0.0441, l_shoulder_pitch: 0.1843, l_shoulder_roll: 0.3008, l_elbow: 1.1365, r_shoulder_pitch: -0.0985, r_shoulder_roll: -0.4163, r_elbow: 1.5742, l_hip_yaw: 0.0057,
    l_hip_roll: 0.0105, l_hip_pitch: 0.8928, l_knee: 0.6375, l_ankle_pitch: -0.159, l_ankle_roll: 0.0316, r_hip_yaw: 0.0159, r_hip_roll: 0.1158, r_hip_pitch: -0.0568, r_knee: 0.5974, r_ankle_pitch: 0.7511,
    r_ankle_roll: -0.0741}
- beat: 1.375
  pose: {head_pan: -0.0432, head_tilt: -0.0468, l_shoulder_pitch: 0.1845, l_shoulder_roll: 0.2969, l_elbow: 1.1448, r_shoulder_pitch: -0.1223, r_shoulder_roll: -0.4159, r_elbow: 1.5814, l_hip_yaw: 0.0381,
    l_hip_roll: -0.0, l_hip_pitch: 0.8873, l_knee: 0.6271, l_ankle_pitch: -0.1588, l_ankle_roll: 0.0354, r_hip_yaw: 0.0488, r_hip_roll: 0.1049, r_hip_pitch: -0.0398, r_knee: 0.6052, r_ankle_pitch: 0.747,
    r_ankle_roll: -0.07}
- beat: 1.5
  pose: {head_pan: -0.0536, head_tilt: -0.0455, l_shoulder_pitch: 0.2066, l_shoulder_roll: 0.2963, l_elbow: 1.1617, r_shoulder_pitch: -0.1574, r_shoulder_roll: -0.4082, r_elbow: 1.5866, l_hip_yaw: 0.0583,
    l_hip_roll: -0.0106, l_hip_pitch: 0.8842, l_knee: 0.6117, l_ankle_pitch: -0.1643, l_ankle_roll: 0.039, r_hip_yaw: 0.0697, r_hip_roll: 0.0938, r_hip_pitch: -0.0212, r_knee: 0.616, r_ankle_pitch: 0.7459,
    r_ankle_roll: -0.066}
- beat: 1.625
  pose: {head_pan: -0.0577, head_tilt: -0.0424, l_shoulder_pitch: 0.2384, l_shoulder_roll: 0.2895, l_elbow: 1.1791, r_shoulder_pitch: -0.1806, r_shoulder_roll: -0.391, r_elbow: 1.5906, l_hip_yaw: 0.0566,
    l_hip_roll: -0.0181, l_hip_pitch: 0.8837, l_knee: 0.5971, l_ankle_pitch: -0.1734, l_ankle_roll: 0.0415, r_hip_yaw: 0.0685, r_hip_roll: 0.0864, r_hip_pitch: -0.0094, r_knee: 0.6262, r_ankle_pitch: 0.7491,
    r_ankle_roll: -0.0636}
- beat: 1.75
  pose: {head_pan: -0.0586, head_tilt: -0.0429, l_shoulder_pitch: 0.2556, l_shoulder_roll: 0.2765, l_elbow: 1.1925, r_shoulder_pitch: -0.1819, r_shoulder_roll: -0.3799, r_elbow: 1.5956, l_hip_yaw: 0.0446,
    l_hip_roll: -0.0245, l_hip_pitch: 0.8819, l_knee: 0.5895, l_ankle_pitch: -0.1792, l_ankle_roll: 0.0439, r_hip_yaw: 0.0566, r_hip_roll: 0.0804, r_hip_pitch: -0.0084, r_knee: 0.6328, r_ankle_pitch: 0.7547,
    r_ankle_roll: -0.0616}
- beat: 1.875
  pose: {head_pan: -0.0587, head_tilt: -0.0456, l_shoulder_pitch: 0.2591, l_shoulder_roll: 0.264, l_elbow: 1.1967, r_shoulder_pitch: -0.1729, r_shoulder_roll: -0.3769, r_elbow: 1.596, l_hip_yaw: 0.0335,
    l_hip_roll: -0.0308, l_hip_pitch: 0.8786, l_knee: 0.5872, l_ankle_pitch: -0.181, l_ankle_roll: 0.0464, r_hip_yaw: 0.0451, r_hip_roll: 0.0744, r_hip_pitch: -0.0132, r_knee: 0.6362, r_ankle_pitch: 0.76,
    r_ankle_roll: -0.0595}
- beat: 2
  pose: {head_pan: -0.0586, head_tilt: -0.0479, l_shoulder_pitch: 0.2581, l_shoulder_roll: 0.2554, l_elbow: 1.197, r_shoulder_pitch: -0.166, r_shoulder_roll: -0.3758, r_elbow: 1.5946, l_hip_yaw: 0.026,
    l_hip_roll: -0.0352, l_hip_pitch: 0.8759, l_knee: 0.5871, l_ankle_pitch: -0.1812, l_ankle_roll: 0.0481, r_hip_yaw: 0.0374, r_hip_roll: 0.0703, r_hip_pitch: -0.018, r_knee: 0.6377, r_ankle_pitch: 0.7635,
    r_ankle_roll: -0.058}
- beat: 2.125
  pose: {head_pan: -0.0585, head_tilt: -0.0507, l_shoulder_pitch: 0.255, l_shoulder_roll: 0.2465, l_elbow: 1.1953, r_shoulder_pitch: -0.1594, r_shoulder_roll: -0.3747, r_elbow: 1.5925, l_hip_yaw: 0.0176,
    l_hip_roll: -0.0398, l_hip_pitch: 0.8729, l_knee: 0.588, l_ankle_pitch: -0.1807, l_ankle_roll: 0.0499, r_hip_yaw: 0.0286, r_hip_roll: 0.0659, r_hip_pitch: -0.0244, r_knee: 0.6386, r_ankle_pitch: 0.7673,
    r_ankle_roll: -0.0564}
- beat: 2.25
  pose: {head_pan: -0.0583, head_tilt: -0.0559, l_shoulder_pitch: 0.2477, l_shoulder_roll: 0.2317, l_elbow: 1.1894, r_shoulder_pitch: -0.1501, r_shoulder_roll: -0.3734, r_elbow: 1.5884, l_hip_yaw: 0.0014,
    l_hip_roll: -0.0477, l_hip_pitch: 0.8678, l_knee: 0.5904, l_ankle_pitch: -0.1794, l_ankle_roll: 0.0529, r_hip_yaw: 0.0118, r_hip_roll: 0.0584, r_hip_pitch: -0.0368, r_knee: 0.6392, r_ankle_pitch: 0.774,
    r_ankle_roll: -0.0537}
- beat: 2.375
  pose: {head_pan: -0.0582, head_tilt: -0.0637, l_shoulder_pitch: 0.2391, l_shoulder_roll: 0.2132, l_elbow: 1.1768, r_shoulder_pitch: -0.1404, r_shoulder_roll: -0.3763, r_elbow: 1.5847, l_hip_yaw: -0.0294,
    l_hip_roll: -0.058, l_hip_pitch: 0.862, l_knee: 0.5937, l_ankle_pitch: -0.1793, l_ankle_roll: 0.0568, r_hip_yaw: -0.0199, r_hip_roll: 0.0483, r_hip_pitch: -0.0564, r_knee: 0.6395, r_ankle_pitch: 0.7848,
    r_ankle_roll: -0.05}
- beat: 2.5
  pose: {head_pan: -0.0581, head_tilt: -0.0712, l_shoulder_pitch: 0.2422, l_shoulder_roll: 0.2087, l_elbow: 1.1614, r_shoulder_pitch: -0.1299, r_shoulder_roll: -0.3908, r_elbow: 1.5812, l_hip_yaw: -0.0701,
    l_hip_roll: -0.0615, l_hip_pitch: 0.8607, l_knee: 0.5998, l_ankle_pitch: -0.1807, l_ankle_roll: 0.0581, r_hip_yaw: -0.0615, r_hip_roll: 0.0446, r_hip_pitch: -0.0788, r_knee: 0.636, r_ankle_pitch: 0.795,
    r_ankle_roll: -0.0485}
- beat: 2.625
  pose: {head_pan: -0.0522, head_tilt: -0.0759, l_shoulder_pitch: 0.2464, l_shoulder_roll: 0.2274, l_elbow: 1.1473, r_shoulder_pitch: -0.1259, r_shoulder_roll: -0.4081, r_elbow: 1.5764, l_hip_yaw: -0.0958,
    l_hip_roll: -0.0556, l_hip_pitch: 0.8619, l_knee: 0.6171, l_ankle_pitch: -0.174, l_ankle_roll: 0.0556, r_hip_yaw: -0.0883, r_hip_roll: 0.0503, r_hip_pitch: -0.1035, r_knee: 0.6237, r_ankle_pitch: 0.7979,
    r_ankle_roll: -0.0505}
- beat: 2.75
  pose: {head_pan: -0.0412, head_tilt: -0.0757, l_shoulder_pitch: 0.2416, l_shoulder_roll: 0.2508, l_elbow: 1.1448, r_shoulder_pitch: -0.1339, r_shoulder_roll: -0.4219, r_elbow: 1.5828, l_hip_yaw: -0.0975,
    l_hip_roll: -0.0493, l_hip_pitch: 0.8613, l_knee: 0.638, l_ankle_pitch: -0.1611, l_ankle_roll: 0.0532, r_hip_yaw: -0.0909, r_hip_roll: 0.0567, r_hip_pitch: -0.1227, r_knee: 0.6107, r_ankle_pitch: 0.7955,
    r_ankle_roll: -0.053}
- beat: 2.875
  pose: {head_pan: -0.0325, head_tilt: -0.0742, l_shoulder_pitch: 0.2395, l_shoulder_roll: 0.2657, l_elbow: 1.1456, r_shoulder_pitch: -0.1435, r_shoulder_roll: -0.4301, r_elbow: 1.5901, l_hip_yaw: -0.092,
    l_hip_roll: -0.0456, l_hip_pitch: 0.8601, l_knee: 0.6521, l_ankle_pitch: -0.1512, l_ankle_roll: 0.0518, r_hip_yaw: -0.086, r_hip_roll: 0.0607, r_hip_pitch: -0.1334, r_knee: 0.6028, r_ankle_pitch: 0.793,
    r_ankle_roll: -0.0546}
- beat: 3
  pose: {head_pan: -0.027, head_tilt: -0.073, l_shoulder_pitch: 0.2396, l_shoulder_roll: 0.2737, l_elbow: 1.1464, r_shoulder_pitch: -0.1507, r_shoulder_roll: -0.4345, r_elbow: 1.5943, l_hip_yaw: -0.0862,
    l_hip_roll: -0.0438, l_hip_pitch: 0.8589, l_knee: 0.6603, l_ankle_pitch: -0.1449, l_ankle_roll: 0.0511, r_hip_yaw: -0.0804, r_hip_roll: 0.0627, r_hip_pitch: -0.1389, r_knee: 0.5987, r_ankle_pitch: 0.7913,
    r_ankle_roll: -0.0555}
- beat: 3.125
  pose: {head_pan: -0.0217, head_tilt: -0.0719, l_shoulder_pitch: 0.2402, l_shoulder_roll: 0.2812, l_elbow: 1.1472, r_shoulder_pitch: -0.1584, r_shoulder_roll: -0.4386, r_elbow: 1.5979, l_hip_yaw: -0.0791,
    l_hip_roll: -0.0422, l_hip_pitch: 0.8574, l_knee: 0.6684, l_ankle_pitch: -0.1384, l_ankle_roll: 0.0506, r_hip_yaw: -0.0737, r_hip_roll: 0.0644, r_hip_pitch: -0.144, r_knee: 0.5949, r_ankle_pitch: 0.7895,
    r_ankle_roll: -0.0562}
- beat: 3.25
  pose: {head_pan: -0.0134, head_tilt: -0.0703, l_shoulder_pitch: 0.2428, l_shoulder_roll: 0.2929, l_elbow: 1.1481, r_shoulder_pitch: -0.1724, r_shoulder_roll: -0.4449, r_elbow: 1.6028, l_hip_yaw: -0.0637,
    l_hip_roll: -0.0402, l_hip_pitch: 0.8541, l_knee: 0.6816, l_ankle_pitch: -0.127, l_ankle_roll: 0.0499, r_hip_yaw: -0.0589, r_hip_roll: 0.0667, r_hip_pitch: -0.1514, r_knee: 0.5893, r_ankle_pitch: 0.7862,
    r_ankle_roll: -0.0572}
- beat: 3.375
  pose: {head_pan: -0.0039, head_tilt: -0.0689, l_shoulder_pitch: 0.2526, l_shoulder_roll: 0.3115, l_elbow: 1.1461, r_shoulder_pitch: -0.192, r_shoulder_roll: -0.4516, r_elbow: 1.6069, l_hip_yaw: -0.0319,
    l_hip_roll: -0.0366, l_hip_pitch: 0.8479, l_knee: 0.7007, l_ankle_pitch: -0.109, l_ankle_roll: 0.0485, r_hip_yaw: -0.0278, r_hip_roll: 0.0706, r_hip_pitch: -0.1592, r_knee: 0.5825, r_ankle_pitch: 0.78,
    r_ankle_roll: -0.0588}
- beat: 3.5
  pose: {head_pan: 0.0021, head_tilt: -0.0692, l_shoulder_pitch: 0.2808, l_shoulder_roll: 0.332, l_elbow: 1.1361, r_shoulder_pitch: -0.2123, r_shoulder_roll: -0.443, r_elbow: 1.603, l_hip_yaw: 0.0147, l_hip_roll: -0.0283,
    l_hip_pitch: 0.8415, l_knee: 0.7188, l_ankle_pitch: -0.0898, l_ankle_roll: 0.0451, r_hip_yaw: 0.0182, r_hip_roll: 0.0786, r_hip_pitch: -0.1604, r_knee: 0.5769, r_ankle_pitch: 0.7702, r_ankle_roll: -0.0619}
- beat: 3.625
  pose: {head_pan: 0.006, head_tilt: -0.0715, l_shoulder_pitch: 0.3024, l_shoulder_roll: 0.3283, l_elbow: 1.1369, r_shoulder_pitch: -0.2318, r_shoulder_roll: -0.4265, r_elbow: 1.5958, l_hip_yaw: 0.0616,
    l_hip_roll: -0.0257, l_hip_pitch: 0.833, l_knee: 0.7278, l_ankle_pitch: -0.0754, l_ankle_roll: 0.0438, r_hip_yaw: 0.0647, r_hip_roll: 0.0801, r_hip_pitch: -0.156, r_knee: 0.5761, r_ankle_pitch: 0.762,
    r_ankle_roll: -0.062}
- beat: 3.75
  pose: {head_pan: 0.0092, head_tilt: -0.0738, l_shoulder_pitch: 0.3036, l_shoulder_roll: 0.3097, l_elbow: 1.1498, r_shoulder_pitch: -0.235, r_shoulder_roll: -0.4159, r_elbow: 1.5924, l_hip_yaw: 0.1011,
    l_hip_roll: -0.0286, l_hip_pitch: 0.8254, l_knee: 0.7249, l_ankle_pitch: -0.0695, l_ankle_roll: 0.0446, r_hip_yaw: 0.1043, r_hip_roll: 0.0756, r_hip_pitch: -0.1447, r_knee: 0.5799, r_ankle_pitch: 0.7557,
    r_ankle_roll: -0.0596}
- beat: 3.875
  pose: {head_pan: 0.011, head_tilt: -0.0746, l_shoulder_pitch: 0.3027, l_shoulder_roll: 0.2988, l_elbow: 1.1578, r_shoulder_pitch: -0.2314, r_shoulder_roll: -0.4052, r_elbow: 1.591, l_hip_yaw: 0.127, l_hip_roll: -0.03,
    l_hip_pitch: 0.8224, l_knee: 0.7183, l_ankle_pitch: -0.0692, l_ankle_roll: 0.0448, r_hip_yaw: 0.1306, r_hip_roll: 0.0727, r_hip_pitch: -0.132, r_knee: 0.5837, r_ankle_pitch: 0.7508, r_ankle_roll: -0.0579}
- beat: 4
  pose: {head_pan: 0.0121, head_tilt: -0.0743, l_shoulder_pitch: 0.3024, l_shoulder_roll: 0.294, l_elbow: 1.1616, r_shoulder_pitch: -0.2281, r_shoulder_roll: -0.3969, r_elbow: 1.5905, l_hip_yaw: 0.1426,
    l_hip_roll: -0.0308, l_hip_pitch: 0.8213, l_knee: 0.7126, l_ankle_pitch: -0.0703, l_ankle_roll: 0.0448, r_hip_yaw: 0.1465, r_hip_roll: 0.0708, r_hip_pitch: -0.1225, r_knee: 0.5866, r_ankle_pitch: 0.7475,
    r_ankle_roll: -0.0569}
- beat: 4.125
  pose: {head_pan: 0.0131, head_tilt: -0.0737, l_shoulder_pitch: 0.3023, l_shoulder_roll: 0.2901, l_elbow: 1.1648, r_shoulder_pitch: -0.2244, r_shoulder_roll: -0.3875, r_elbow: 1.5902, l_hip_yaw: 0.1583,
    l_hip_roll: -0.0317, l_hip_pitch: 0.8206, l_knee: 0.706, l_ankle_pitch: -0.0722, l_ankle_roll: 0.0447, r_hip_yaw: 0.1626, r_hip_roll: 0.0688, r_hip_pitch: -0.1118, r_knee: 0.5898, r_ankle_pitch: 0.7441,
    r_ankle_roll: -0.0559}
- beat: 4.25
  pose: {head_pan: 0.0141, head_tilt: -0.0714, l_shoulder_pitch: 0.3022, l_shoulder_roll: 0.2846, l_elbow: 1.1676, r_shoulder_pitch: -0.2187, r_shoulder_roll: -0.3706, r_elbow: 1.5902, l_hip_yaw: 0.1849,
    l_hip_roll: -0.0342, l_hip_pitch: 0.8201, l_knee: 0.6926, l_ankle_pitch: -0.077, l_ankle_roll: 0.0449, r_hip_yaw: 0.1898, r_hip_roll: 0.0642, r_hip_pitch: -0.0915, r_knee: 0.5962, r_ankle_pitch: 0.7383,
    r_ankle_roll: -0.0536}
- beat: 4.375
  pose: {head_pan: 0.0131, head_tilt: -0.0678, l_shoulder_pitch: 0.3018, l_shoulder_roll: 0.2723, l_elbow: 1.1641, r_shoulder_pitch: -0.2179, r_shoulder_roll: -0.347, r_elbow: 1.5902, l_hip_yaw: 0.2236,
    l_hip_roll: -0.0398, l_hip_pitch: 0.8197, l_knee: 0.6719, l_ankle_pitch: -0.0846, l_ankle_roll: 0.0457, r_hip_yaw: 0.2296, r_hip_roll: 0.055, r_hip_pitch: -0.0607, r_knee: 0.6063, r_ankle_pitch: 0.7302,
    r_ankle_roll: -0.0493}
- beat: 4.5
  pose: {head_pan: 0.007, head_tilt: -0.0645, l_shoulder_pitch: 0.2951, l_shoulder_roll: 0.249, l_elbow: 1.1617, r_shoulder_pitch: -0.2333, r_shoulder_roll: -0.3333, r_elbow: 1.5917, l_hip_yaw: 0.2605,
    l_hip_roll: -0.0468, l_hip_pitch: 0.8195, l_knee: 0.6552, l_ankle_pitch: -0.0897, l_ankle_roll: 0.0471, r_hip_yaw: 0.2673, r_hip_roll: 0.0441, r_hip_pitch: -0.0336, r_knee: 0.6148, r_ankle_pitch: 0.7229,
    r_ankle_roll: -0.044}
- beat: 4.625
  pose: {head_pan: -0.0023, head_tilt: -0.0612, l_shoulder_pitch: 0.2862, l_shoulder_roll: 0.2348, l_elbow: 1.1781, r_shoulder_pitch: -0.2408, r_shoulder_roll: -0.3319, r_elbow: 1.5937, l_hip_yaw: 0.2824,
    l_hip_roll: -0.0504, l_hip_pitch: 0.8208, l_knee: 0.6458, l_ankle_pitch: -0.0929, l_ankle_roll: 0.0478, r_hip_yaw: 0.2896, r_hip_roll: 0.038, r_hip_pitch: -0.0167, r_knee: 0.6193, r_ankle_pitch: 0.718,
    r_ankle_roll: -0.0408}
- beat: 4.75
  pose: {head_pan: -0.0122, head_tilt: -0.0629, l_shoulder_pitch: 0.2864, l_shoulder_roll: 0.2302, l_elbow: 1.1894, r_shoulder_pitch: -0.2355, r_shoulder_roll: -0.3303, r_elbow: 1.5911, l_hip_yaw: 0.2851,
    l_hip_roll: -0.0511, l_hip_pitch: 0.8225, l_knee: 0.6413, l_ankle_pitch: -0.096, l_ankle_roll: 0.0481, r_hip_yaw: 0.2926, r_hip_roll: 0.0369, r_hip_pitch: -0.0105, r_knee: 0.6213, r_ankle_pitch: 0.7169,
    r_ankle_roll: -0.0402}
- beat: 4.875
  pose: {head_pan: -0.0191, head_tilt: -0.067, l_shoulder_pitch: 0.2889, l_shoulder_roll: 0.2266, l_elbow: 1.1901, r_shoulder_pitch: -0.2299, r_shoulder_roll: -0.331, r_elbow: 1.5887, l_hip_yaw: 0.2788,
    l_hip_roll: -0.0527, l_hip_pitch: 0.8222, l_knee: 0.64, l_ankle_pitch: -0.0976, l_ankle_roll: 0.049, r_hip_yaw: 0.2863, r_hip_roll: 0.036, r_hip_pitch: -0.0118, r_knee: 0.6224, r_ankle_pitch: 0.7188,
    r_ankle_roll: -0.04}
- beat: 5
  pose: {head_pan: -0.0231, head_tilt: -0.0703, l_shoulder_pitch: 0.2899, l_shoulder_roll: 0.2238, l_elbow: 1.1885, r_shoulder_pitch: -0.2262, r_shoulder_roll: -0.3327, r_elbow: 1.5872, l_hip_yaw: 0.2726,
    l_hip_roll: -0.0543, l_hip_pitch: 0.8214, l_knee: 0.6398, l_ankle_pitch: -0.0982, l_ankle_roll: 0.0499, r_hip_yaw: 0.28, r_hip_roll: 0.0351, r_hip_pitch: -0.0145, r_knee: 0.623, r_ankle_pitch: 0.7208,
    r_ankle_roll: -0.0398}
- beat: 5.125
  pose: {head_pan: -0.027, head_tilt: -0.0742, l_shoulder_pitch: 0.2895, l_shoulder_roll: 0.2207, l_elbow: 1.1855, r_shoulder_pitch: -0.2222, r_shoulder_roll: -0.3354, r_elbow: 1.5854, l_hip_yaw: 0.2642,
    l_hip_roll: -0.0563, l_hip_pitch: 0.8201, l_knee: 0.6403, l_ankle_pitch: -0.0986, l_ankle_roll: 0.051, r_hip_yaw: 0.2716, r_hip_roll: 0.034, r_hip_pitch: -0.019, r_knee: 0.6234, r_ankle_pitch: 0.7236,
    r_ankle_roll: -0.0396}
- beat: 5.25
  pose: {head_pan: -0.0327, head_tilt: -0.0816, l_shoulder_pitch: 0.2862, l_shoulder_roll: 0.2156, l_elbow: 1.1788, r_shoulder_pitch: -0.2149, r_shoulder_roll: -0.3404, r_elbow: 1.5813, l_hip_yaw: 0.2464,
    l_hip_roll: -0.0598, l_hip_pitch: 0.8178, l_knee: 0.6418, l_ankle_pitch: -0.0991, l_ankle_roll: 0.053, r_hip_yaw: 0.2535, r_hip_roll: 0.0324, r_hip_pitch: -0.0287, r_knee: 0.6237, r_ankle_pitch: 0.7292,
    r_ankle_roll: -0.0395}
- beat: 5.375
  pose: {head_pan: -0.0383, head_tilt: -0.0934, l_shoulder_pitch: 0.282, l_shoulder_roll: 0.2084, l_elbow: 1.1634, r_shoulder_pitch: -0.2029, r_shoulder_roll: -0.3448, r_elbow: 1.5706, l_hip_yaw: 0.2066,
    l_hip_roll: -0.0644, l_hip_pitch: 0.8178, l_knee: 0.6412, l_ankle_pitch: -0.1045, l_ankle_roll: 0.0559, r_hip_yaw: 0.2135, r_hip_roll: 0.0315, r_hip_pitch: -0.0429, r_knee: 0.6246, r_ankle_pitch: 0.7395,
    r_ankle_roll: -0.0403}
- beat: 5.5
  pose: {head_pan: -0.0409, head_tilt: -0.1032, l_shoulder_pitch: 0.2862, l_shoulder_roll: 0.1939, l_elbow: 1.1484, r_shoulder_pitch: -0.1892, r_shoulder_roll: -0.3572, r_elbow: 1.5579, l_hip_yaw: 0.1398,
    l_hip_roll: -0.0684, l_hip_pitch: 0.8266, l_knee: 0.6286, l_ankle_pitch: -0.1239, l_ankle_roll: 0.0592, r_hip_yaw: 0.1472, r_hip_roll: 0.0324, r_hip_pitch: -0.0502, r_knee: 0.6297, r_ankle_pitch: 0.7537,
    r_ankle_roll: -0.0419}
- beat: 5.625
  pose: {head_pan: -0.0422, head_tilt: -0.1068, l_shoulder_pitch: 0.2808, l_shoulder_roll: 0.1812, l_elbow: 1.1592, r_shoulder_pitch: -0.1741, r_shoulder_roll: -0.3968, r_elbow: 1.5581, l_hip_yaw: 0.0714,
    l_hip_roll: -0.0649, l_hip_pitch: 0.8415, l_knee: 0.6145, l_ankle_pitch: -0.1467, l_ankle_roll: 0.0598, r_hip_yaw: 0.0797, r_hip_roll: 0.0395, r_hip_pitch: -0.0521, r_knee: 0.6333, r_ankle_pitch: 0.7655,
    r_ankle_roll: -0.0448}
- beat: 5.75
  pose: {head_pan: -0.0428, head_tilt: -0.1075, l_shoulder_pitch: 0.2663, l_shoulder_roll: 0.1773, l_elbow: 1.1773, r_shoulder_pitch: -0.1631, r_shoulder_roll: -0.4357, r_elbow: 1.5638, l_hip_yaw: 0.0276,
    l_hip_roll: -0.0577, l_hip_pitch: 0.8533, l_knee: 0.607, l_ankle_pitch: -0.1611, l_ankle_roll: 0.0584, r_hip_yaw: 0.0366, r_hip_roll: 0.0481, r_hip_pitch: -0.0529, r_knee: 0.6335, r_ankle_pitch: 0.7715,
    r_ankle_roll: -0.0478}
- beat: 5.875
  pose: {head_pan: -0.0433, head_tilt: -0.1068, l_shoulder_pitch: 0.257, l_shoulder_roll: 0.1769, l_elbow: 1.1879, r_shoulder_pitch: -0.1589, r_shoulder_roll: -0.4584, r_elbow: 1.57, l_hip_yaw: 0.0053,
    l_hip_roll: -0.0522, l_hip_pitch: 0.8603, l_knee: 0.6032, l_ankle_pitch: -0.1688, l_ankle_roll: 0.0568, r_hip_yaw: 0.0147, r_hip_roll: 0.0539, r_hip_pitch: -0.0527, r_knee: 0.6333, r_ankle_pitch: 0.7742,
    r_ankle_roll: -0.0497}
- beat: 6
  pose: {head_pan: -0.0435, head_tilt: -0.1062, l_shoulder_pitch: 0.2529, l_shoulder_roll: 0.1772, l_elbow: 1.193, r_shoulder_pitch: -0.1565, r_shoulder_roll: -0.4707, r_elbow: 1.5738, l_hip_yaw: -0.0066,
    l_hip_roll: -0.0488, l_hip_pitch: 0.8643, l_knee: 0.601, l_ankle_pitch: -0.1732, l_ankle_roll: 0.0558, r_hip_yaw: 0.003, r_hip_roll: 0.0575, r_hip_pitch: -0.0522, r_knee: 0.6332, r_ankle_pitch: 0.7755,
    r_ankle_roll: -0.0509}
- beat: 6.125
  pose: {head_pan: -0.0436, head_tilt: -0.1058, l_shoulder_pitch: 0.2511, l_shoulder_roll: 0.1776, l_elbow: 1.196, r_shoulder_pitch: -0.1533, r_shoulder_roll: -0.4811, r_elbow: 1.5764, l_hip_yaw: -0.0174,
    l_hip_roll: -0.0454, l_hip_pitch: 0.8679, l_knee: 0.599, l_ankle_pitch: -0.1772, l_ankle_roll: 0.0548, r_hip_yaw: -0.0076, r_hip_roll: 0.0609, r_hip_pitch: -0.0518, r_knee: 0.6331, r_ankle_pitch: 0.7766,
    r_ankle_roll: -0.052}
- beat: 6.25
  pose: {head_pan: -0.0436, head_tilt: -0.1057, l_shoulder_pitch: 0.2503, l_shoulder_roll: 0.1776, l_elbow: 1.1986, r_shoulder_pitch: -0.1465, r_shoulder_roll: -0.4955, r_elbow: 1.5781, l_hip_yaw: -0.0339,
    l_hip_roll: -0.0398, l_hip_pitch: 0.8733, l_knee: 0.5965, l_ankle_pitch: -0.183, l_ankle_roll: 0.053, r_hip_yaw: -0.0239, r_hip_roll: 0.0665, r_hip_pitch: -0.0517, r_knee: 0.6327, r_ankle_pitch: 0.7783,
    r_ankle_roll: -0.0538}
- beat: 6.375
  pose: {head_pan: -0.0435, head_tilt: -0.1074, l_shoulder_pitch: 0.2494, l_shoulder_roll: 0.1749, l_elbow: 1.2, r_shoulder_pitch: -0.1331, r_shoulder_roll: -0.5084, r_elbow: 1.576, l_hip_yaw: -0.0544,
    l_hip_roll: -0.0301, l_hip_pitch: 0.8799, l_knee: 0.599, l_ankle_pitch: -0.1868, l_ankle_roll: 0.0497, r_hip_yaw: -0.0443, r_hip_roll: 0.0761, r_hip_pitch: -0.0566, r_knee: 0.6285, r_ankle_pitch: 0.7794,
    r_ankle_roll: -0.057}
- beat: 6.5
  pose: {head_pan: -0.044, head_tilt: -0.1094, l_shoulder_pitch: 0.2459, l_shoulder_roll: 0.1766, l_elbow: 1.2007, r_shoulder_pitch: -0.1161, r_shoulder_roll: -0.505, r_elbow: 1.5731, l_hip_yaw: -0.073,
    l_hip_roll: -0.01, l_hip_pitch: 0.8884, l_knee: 0.6187, l_ankle_pitch: -0.1807, l_ankle_roll: 0.0423, r_hip_yaw: -0.0636, r_hip_roll: 0.0958, r_hip_pitch: -0.0742, r_knee: 0.6125, r_ankle_pitch: 0.7762,
    r_ankle_roll: -0.0639}
- beat: 6.625
  pose: {head_pan: -0.0436, head_tilt: -0.109, l_shoulder_pitch: 0.2432, l_shoulder_roll: 0.1841, l_elbow: 1.1967, r_shoulder_pitch: -0.104, r_shoulder_roll: -0.4805, r_elbow: 1.5628, l_hip_yaw: -0.089,
    l_hip_roll: 0.0166, l_hip_pitch: 0.8989, l_knee: 0.6503, l_ankle_pitch: -0.1674, l_ankle_roll: 0.0322, r_hip_yaw: -0.0804, r_hip_roll: 0.1217, r_hip_pitch: -0.0988, r_knee: 0.5901, r_ankle_pitch: 0.7706,
    r_ankle_roll: -0.0733}
- beat: 6.75
  pose: {head_pan: -0.0428, head_tilt: -0.1081, l_shoulder_pitch: 0.2358, l_shoulder_roll: 0.1857, l_elbow: 1.1927, r_shoulder_pitch: -0.0922, r_shoulder_roll: -0.4615, r_elbow: 1.5496, l_hip_yaw: -0.0959,
    l_hip_roll: 0.0344, l_hip_pitch: 0.9065, l_knee: 0.6703, l_ankle_pitch: -0.1589, l_ankle_roll: 0.0255, r_hip_yaw: -0.0878, r_hip_roll: 0.139, r_hip_pitch: -0.1117, r_knee: 0.5769, r_ankle_pitch: 0.7665,
    r_ankle_roll: -0.0795}
- beat: 6.875
  pose: {head_pan: -0.0427, head_tilt: -0.1071, l_shoulder_pitch: 0.2306, l_shoulder_roll: 0.1872, l_elbow: 1.1878, r_shoulder_pitch: -0.082, r_shoulder_roll: -0.4511, r_elbow: 1.5411, l_hip_yaw: -0.0958,
    l_hip_roll: 0.0441, l_hip_pitch: 0.9113, l_knee: 0.6768, l_ankle_pitch: -0.1568, l_ankle_roll: 0.0218, r_hip_yaw: -0.0876, r_hip_roll: 0.1484, r_hip_pitch: -0.113, r_knee: 0.5721, r_ankle_pitch: 0.7635,
    r_ankle_roll: -0.0828}
- beat: 7
  pose: {head_pan: -0.0428, head_tilt: -0.1059, l_shoulder_pitch: 0.2282, l_shoulder_roll: 0.1895, l_elbow: 1.184, r_shoulder_pitch: -0.0758, r_shoulder_roll: -0.4452, r_elbow: 1.5372, l_hip_yaw: -0.0937,
    l_hip_roll: 0.0491, l_hip_pitch: 0.9141, l_knee: 0.6772, l_ankle_pitch: -0.1574, l_ankle_roll: 0.0199, r_hip_yaw: -0.0853, r_hip_roll: 0.1533, r_hip_pitch: -0.1103, r_knee: 0.5708, r_ankle_pitch: 0.7614,
    r_ankle_roll: -0.0846}
- beat: 7.125
  pose: {head_pan: -0.0427, head_tilt: -0.104, l_shoulder_pitch: 0.2261, l_shoulder_roll: 0.1928, l_elbow: 1.1805, r_shoulder_pitch: -0.0704, r_shoulder_roll: -0.4395, r_elbow: 1.5347, l_hip_yaw: -0.0908,
    l_hip_roll: 0.0535, l_hip_pitch: 0.9168, l_knee: 0.6762, l_ankle_pitch: -0.1586, l_ankle_roll: 0.0182, r_hip_yaw: -0.0821, r_hip_roll: 0.1576, r_hip_pitch: -0.1062, r_knee: 0.5702, r_ankle_pitch: 0.7593,
    r_ankle_roll: -0.0862}
- beat: 7.25
  pose: {head_pan: -0.042, head_tilt: -0.0994, l_shoulder_pitch: 0.2233, l_shoulder_roll: 0.2009, l_elbow: 1.1759, r_shoulder_pitch: -0.064, r_shoulder_roll: -0.4306, r_elbow: 1.5342, l_hip_yaw: -0.084,
    l_hip_roll: 0.0595, l_hip_pitch: 0.921, l_knee: 0.6713, l_ankle_pitch: -0.1623, l_ankle_roll: 0.0159, r_hip_yaw: -0.0748, r_hip_roll: 0.1634, r_hip_pitch: -0.0964, r_knee: 0.5708, r_ankle_pitch: 0.7557,
    r_ankle_roll: -0.0885}
- beat: 7.375
  pose: {head_pan: -0.0383, head_tilt: -0.0888, l_shoulder_pitch: 0.22, l_shoulder_roll: 0.2168, l_elbow: 1.1754, r_shoulder_pitch: -0.066, r_shoulder_roll: -0.4199, r_elbow: 1.5402, l_hip_yaw: -0.0723,
    l_hip_roll: 0.0648, l_hip_pitch: 0.9259, l_knee: 0.6609, l_ankle_pitch: -0.1687, l_ankle_roll: 0.0136, r_hip_yaw: -0.0622, r_hip_roll: 0.1686, r_hip_pitch: -0.08, r_knee: 0.5736, r_ankle_pitch: 0.751,
    r_ankle_roll: -0.0907}
- beat: 7.5
  pose: {head_pan: -0.0297, head_tilt: -0.0739, l_shoulder_pitch: 0.2182, l_shoulder_roll: 0.2334, l_elbow: 1.1885, r_shoulder_pitch: -0.0896, r_shoulder_roll: -0.4166, r_elbow: 1.5499, l_hip_yaw: -0.0624,
    l_hip_roll: 0.064, l_hip_pitch: 0.9279, l_knee: 0.6502, l_ankle_pitch: -0.1741, l_ankle_roll: 0.0136, r_hip_yaw: -0.0514, r_hip_roll: 0.1679, r_hip_pitch: -0.0661, r_knee: 0.5776, r_ankle_pitch: 0.7485,
    r_ankle_roll: -0.0908}
- beat: 7.625
  pose: {head_pan: -0.0195, head_tilt: -0.0623, l_shoulder_pitch: 0.2258, l_shoulder_roll: 0.2467, l_elbow: 1.2076, r_shoulder_pitch: -0.1158, r_shoulder_roll: -0.4245, r_elbow: 1.5569, l_hip_yaw: -0.0602,
    l_hip_roll: 0.0556, l_hip_pitch: 0.9252, l_knee: 0.6395, l_ankle_pitch: -0.179, l_ankle_roll: 0.0165, r_hip_yaw: -0.0489, r_hip_roll: 0.1597, r_hip_pitch: -0.0587, r_knee: 0.5841, r_ankle_pitch: 0.7506,
    r_ankle_roll: -0.0882}
- beat: 7.75
  pose: {head_pan: -0.0117, head_tilt: -0.0603, l_shoulder_pitch: 0.2396, l_shoulder_roll: 0.259, l_elbow: 1.2161, r_shoulder_pitch: -0.1282, r_shoulder_roll: -0.4302, r_elbow: 1.5537, l_hip_yaw: -0.0642,
    l_hip_roll: 0.0462, l_hip_pitch: 0.9197, l_knee: 0.6366, l_ankle_pitch: -0.1793, l_ankle_roll: 0.0197, r_hip_yaw: -0.0532, r_hip_roll: 0.1506, r_hip_pitch: -0.0621, r_knee: 0.5878, r_ankle_pitch: 0.7548,
    r_ankle_roll: -0.0853}
- beat: 7.875
  pose: {head_pan: -0.0073, head_tilt: -0.0621, l_shoulder_pitch: 0.2492, l_shoulder_roll: 0.2664, l_elbow: 1.2178, r_shoulder_pitch: -0.1332, r_shoulder_roll: -0.4326, r_elbow: 1.5478, l_hip_yaw: -0.0687,
    l_hip_roll: 0.039, l_hip_pitch: 0.9145, l_knee: 0.6395, l_ankle_pitch: -0.1762, l_ankle_roll: 0.0222, r_hip_yaw: -0.0582, r_hip_roll: 0.1436, r_hip_pitch: -0.0703, r_knee: 0.5884, r_ankle_pitch: 0.7584,
    r_ankle_roll: -0.083}
- beat: 8
  pose: {head_pan: -0.0051, head_tilt: -0.0634, l_shoulder_pitch: 0.2556, l_shoulder_roll: 0.2697, l_elbow: 1.2171, r_shoulder_pitch: -0.1351, r_shoulder_roll: -0.4341, r_elbow: 1.5432, l_hip_yaw: -0.0718,
    l_hip_roll: 0.0338, l_hip_pitch: 0.9107, l_knee: 0.6416, l_ankle_pitch: -0.174, l_ankle_roll: 0.024, r_hip_yaw: -0.0617, r_hip_roll: 0.1386, r_hip_pitch: -0.0761, r_knee: 0.5889, r_ankle_pitch: 0.7609,
    r_ankle_roll: -0.0814}
- beat: 8.125
  pose: {head_pan: -0.0033, head_tilt: -0.0645, l_shoulder_pitch: 0.2628, l_shoulder_roll: 0.2724, l_elbow: 1.2153, r_shoulder_pitch: -0.1362, r_shoulder_roll: -0.4356, r_elbow: 1.5379, l_hip_yaw: -0.0748,
    l_hip_roll: 0.0282, l_hip_pitch: 0.9067, l_knee: 0.6432, l_ankle_pitch: -0.172, l_ankle_roll: 0.0259, r_hip_yaw: -0.0651, r_hip_roll: 0.1332, r_hip_pitch: -0.0817, r_knee: 0.5897, r_ankle_pitch: 0.7636,
    r_ankle_roll: -0.0795}
- beat: 8.25
  pose: {head_pan: -0.0017, head_tilt: -0.0653, l_shoulder_pitch: 0.2789, l_shoulder_roll: 0.2766, l_elbow: 1.2077, r_shoulder_pitch: -0.1348, r_shoulder_roll: -0.4379, r_elbow: 1.5255, l_hip_yaw: -0.0788,
    l_hip_roll: 0.0179, l_hip_pitch: 0.8999, l_knee: 0.643, l_ankle_pitch: -0.1705, l_ankle_roll: 0.0295, r_hip_yaw: -0.0697, r_hip_roll: 0.1232, r_hip_pitch: -0.0884, r_knee: 0.5927, r_ankle_pitch: 0.7682,
    r_ankle_roll: -0.0762}
- beat: 8.375
  pose: {head_pan: -0.0023, head_tilt: -0.0644, l_shoulder_pitch: 0.321, l_shoulder_roll: 0.2954, l_elbow: 1.1826, r_shoulder_pitch: -0.124, r_shoulder_roll: -0.4386, r_elbow: 1.4957, l_hip_yaw: -0.08,
    l_hip_roll: 0.0037, l_hip_pitch: 0.8899, l_knee: 0.6393, l_ankle_pitch: -0.1699, l_ankle_roll: 0.0342, r_hip_yaw: -0.0714, r_hip_roll: 0.1093, r_hip_pitch: -0.0937, r_knee: 0.599, r_ankle_pitch: 0.7738,
    r_ankle_roll: -0.0718}
- beat: 8.5
  pose: {head_pan: -0.0039, head_tilt: -0.0615, l_shoulder_pitch: 0.4421, l_shoulder_roll: 0.357, l_elbow: 1.122, r_shoulder_pitch: -0.0835, r_shoulder_roll: -0.4452, r_elbow: 1.434, l_hip_yaw: -0.0707,
    l_hip_roll: -0.0125, l_hip_pitch: 0.8746, l_knee: 0.6356, l_ankle_pitch: -0.1676, l_ankle_roll: 0.0389, r_hip_yaw: -0.0631, r_hip_roll: 0.0937, r_hip_pitch: -0.099, r_knee: 0.6082, r_ankle_pitch: 0.7789,
    r_ankle_roll: -0.0675}
- beat: 8.625
  pose: {head_pan: -0.0032, head_tilt: -0.056, l_shoulder_pitch: 0.6242, l_shoulder_roll: 0.4151, l_elbow: 1.0338, r_shoulder_pitch: 0.0215, r_shoulder_roll: -0.4616, r_elbow: 1.3196, l_hip_yaw: -0.0458,
    l_hip_roll: -0.0341, l_hip_pitch: 0.8508, l_knee: 0.633, l_ankle_pitch: -0.1612, l_ankle_roll: 0.046, r_hip_yaw: -0.0397, r_hip_roll: 0.0726, r_hip_pitch: -0.1058, r_knee: 0.6212, r_ankle_pitch: 0.7836,
    r_ankle_roll: -0.0609}
- beat: 8.75
  pose: {head_pan: -0.0011, head_tilt: -0.0452, l_shoulder_pitch: 0.7794, l_shoulder_roll: 0.4156, l_elbow: 0.9266, r_shoulder_pitch: 0.1528, r_shoulder_roll: -0.4555, r_elbow: 1.1846, l_hip_yaw: -0.0132,
    l_hip_roll: -0.0576, l_hip_pitch: 0.8256, l_knee: 0.6287, l_ankle_pitch: -0.1546, l_ankle_roll: 0.0546, r_hip_yaw: -0.0087, r_hip_roll: 0.0492, r_hip_pitch: -0.1092, r_knee: 0.6363, r_ankle_pitch: 0.7879,
    r_ankle_roll: -0.0523}
- beat: 8.875
  pose: {head_pan: 0.0014, head_tilt: -0.0344, l_shoulder_pitch: 0.8779, l_shoulder_roll: 0.393, l_elbow: 0.8397, r_shoulder_pitch: 0.239, r_shoulder_roll: -0.439, r_elbow: 1.0921, l_hip_yaw: 0.0115, l_hip_roll: -0.0758,
    l_hip_pitch: 0.8075, l_knee: 0.6237, l_ankle_pitch: -0.1504, l_ankle_roll: 0.0616, r_hip_yaw: 0.0151, r_hip_roll: 0.0307, r_hip_pitch: -0.1096, r_knee: 0.6484, r_ankle_pitch: 0.7913, r_ankle_roll: -0.045}
- beat: 9
  pose: {head_pan: 0.0032, head_tilt: -0.0273, l_shoulder_pitch: 0.9352, l_shoulder_roll: 0.3753, l_elbow: 0.7849, r_shoulder_pitch: 0.2832, r_shoulder_roll: -0.4277, r_elbow: 1.0415, l_hip_yaw: 0.0271,
    l_hip_roll: -0.0872, l_hip_pitch: 0.7966, l_knee: 0.6207, l_ankle_pitch: -0.1477, l_ankle_roll: 0.0659, r_hip_yaw: 0.0301, r_hip_roll: 0.019, r_hip_pitch: -0.1096, r_knee: 0.6558, r_ankle_pitch: 0.7935,
    r_ankle_roll: -0.0403}
- beat: 9.125
  pose: {head_pan: 0.0052, head_tilt: -0.0205, l_shoulder_pitch: 0.9914, l_shoulder_roll: 0.3564, l_elbow: 0.7295, r_shoulder_pitch: 0.3193, r_shoulder_roll: -0.4168, r_elbow: 0.9968, l_hip_yaw: 0.0433,
    l_hip_roll: -0.0985, l_hip_pitch: 0.7856, l_knee: 0.6181, l_ankle_pitch: -0.1445, l_ankle_roll: 0.0703, r_hip_yaw: 0.0458, r_hip_roll: 0.0072, r_hip_pitch: -0.1098, r_knee: 0.6629, r_ankle_pitch: 0.7957,
    r_ankle_roll: -0.0355}
- beat: 9.25
  pose: {head_pan: 0.0083, head_tilt: -0.0129, l_shoulder_pitch: 1.0754, l_shoulder_roll: 0.3319, l_elbow: 0.6468, r_shoulder_pitch: 0.3436, r_shoulder_roll: -0.4076, r_elbow: 0.9587, l_hip_yaw: 0.0713,
    l_hip_roll: -0.1153, l_hip_pitch: 0.7683, l_knee: 0.6175, l_ankle_pitch: -0.1364, l_ankle_roll: 0.0767, r_hip_yaw: 0.0728, r_hip_roll: -0.0107, r_hip_pitch: -0.1125, r_knee: 0.6713, r_ankle_pitch: 0.7982,
    r_ankle_roll: -0.0279}
- beat: 9.375
  pose: {head_pan: 0.0113, head_tilt: -0.0156, l_shoulder_pitch: 1.1537, l_shoulder_roll: 0.3244, l_elbow: 0.5925, r_shoulder_pitch: 0.2868, r_shoulder_roll: -0.4274, r_elbow: 1.0112, l_hip_yaw: 0.1136,
    l_hip_roll: -0.1345, l_hip_pitch: 0.7443, l_knee: 0.6282, l_ankle_pitch: -0.1158, l_ankle_roll: 0.0838, r_hip_yaw: 0.1136, r_hip_roll: -0.0321, r_hip_pitch: -0.1261, r_knee: 0.6731, r_ankle_pitch: 0.7995,
    r_ankle_roll: -0.0186}
- beat: 9.5
  pose: {head_pan: 0.0136, head_tilt: -0.0349, l_shoulder_pitch: 1.1523, l_shoulder_roll: 0.3262, l_elbow: 0.6834, r_shoulder_pitch: 0.1182, r_shoulder_roll: -0.4932, r_elbow: 1.1843, l_hip_yaw: 0.1565,
    l_hip_roll: -0.1509, l_hip_pitch: 0.7213, l_knee: 0.6486, l_ankle_pitch: -0.0873, l_ankle_roll: 0.0898, r_hip_yaw: 0.1551, r_hip_roll: -0.0514, r_hip_pitch: -0.1481, r_knee: 0.6656, r_ankle_pitch: 0.7993,
    r_ankle_roll: -0.0097}
- beat: 9.625
  pose: {head_pan: 0.0128, head_tilt: -0.0551, l_shoulder_pitch: 1.1379, l_shoulder_roll: 0.2597, l_elbow: 0.7193, r_shoulder_pitch: -0.043, r_shoulder_roll: -0.5075, r_elbow: 1.3249, l_hip_yaw: 0.1932,
    l_hip_roll: -0.1555, l_hip_pitch: 0.7129, l_knee: 0.6569, l_ankle_pitch: -0.0723, l_ankle_roll: 0.0919, r_hip_yaw: 0.1916, r_hip_roll: -0.059, r_hip_pitch: -0.1492, r_knee: 0.6615, r_ankle_pitch: 0.7944,
    r_ankle_roll: -0.0047}
- beat: 9.75
  pose: {head_pan: 0.0096, head_tilt: -0.065, l_shoulder_pitch: 1.1415, l_shoulder_roll: 0.1929, l_elbow: 0.6399, r_shoulder_pitch: -0.0991, r_shoulder_roll: -0.4602, r_elbow: 1.3339, l_hip_yaw: 0.232,
    l_hip_roll: -0.1508, l_hip_pitch: 0.7153, l_knee: 0.6501, l_ankle_pitch: -0.0717, l_ankle_roll: 0.0899, r_hip_yaw: 0.2314, r_hip_roll: -0.0578, r_hip_pitch: -0.1261, r_knee: 0.6649, r_ankle_pitch: 0.7844,
    r_ankle_roll: -0.003}
- beat: 9.875
  pose: {head_pan: 0.0084, head_tilt: -0.0666, l_shoulder_pitch: 1.1335, l_shoulder_roll: 0.1712, l_elbow: 0.597, r_shoulder_pitch: -0.1079, r_shoulder_roll: -0.4247, r_elbow: 1.3169, l_hip_yaw: 0.2623,
    l_hip_roll: -0.1484, l_hip_pitch: 0.718, l_knee: 0.641, l_ankle_pitch: -0.0743, l_ankle_roll: 0.0882, r_hip_yaw: 0.2624, r_hip_roll: -0.0586, r_hip_pitch: -0.104, r_knee: 0.6703, r_ankle_pitch: 0.7769,
    r_ankle_roll: -0.0015}
- beat: 10
  pose: {head_pan: 0.0079, head_tilt: -0.0665, l_shoulder_pitch: 1.1245, l_shoulder_roll: 0.1654, l_elbow: 0.5836, r_shoulder_pitch: -0.1121, r_shoulder_roll: -0.406, r_elbow: 1.3112, l_hip_yaw: 0.2808,
    l_hip_roll: -0.1476, l_hip_pitch: 0.7194, l_knee: 0.6352, l_ankle_pitch: -0.0759, l_ankle_roll: 0.0872, r_hip_yaw: 0.2815, r_hip_roll: -0.06, r_hip_pitch: -0.0905, r_knee: 0.6738, r_ankle_pitch: 0.7726,
    r_ankle_roll: -0.0004}
- beat: 10.125
  pose: {head_pan: 0.0071, head_tilt: -0.0658, l_shoulder_pitch: 1.1125, l_shoulder_roll: 0.165, l_elbow: 0.5837, r_shoulder_pitch: -0.1189, r_shoulder_roll: -0.3919, r_elbow: 1.3142, l_hip_yaw: 0.2993,
    l_hip_roll: -0.1473, l_hip_pitch: 0.7204, l_knee: 0.6303, l_ankle_pitch: -0.0767, l_ankle_roll: 0.0863, r_hip_yaw: 0.3004, r_hip_roll: -0.062, r_hip_pitch: -0.0783, r_knee: 0.6769, r_ankle_pitch: 0.7684,
    r_ankle_roll: 0.0009}
- beat: 10.25
  pose: {head_pan: 0.0052, head_tilt: -0.0643, l_shoulder_pitch: 1.0929, l_shoulder_roll: 0.166, l_elbow: 0.5875, r_shoulder_pitch: -0.1314, r_shoulder_roll: -0.3746, r_elbow: 1.3226, l_hip_yaw: 0.3299,
    l_hip_roll: -0.147, l_hip_pitch: 0.7214, l_knee: 0.6241, l_ankle_pitch: -0.0768, l_ankle_roll: 0.0848, r_hip_yaw: 0.3315, r_hip_roll: -0.0656, r_hip_pitch: -0.0604, r_knee: 0.6809, r_ankle_pitch: 0.7617,
    r_ankle_roll: 0.0033}
- beat: 10.375
  pose: {head_pan: 0.0013, head_tilt: -0.0618, l_shoulder_pitch: 1.07, l_shoulder_roll: 0.1646, l_elbow: 0.5785, r_shoulder_pitch: -0.142, r_shoulder_roll: -0.3657, r_elbow: 1.3257, l_hip_yaw: 0.3754, l_hip_roll: -0.1463,
    l_hip_pitch: 0.7206, l_knee: 0.6201, l_ankle_pitch: -0.073, l_ankle_roll: 0.0827, r_hip_yaw: 0.3775, r_hip_roll: -0.0713, r_hip_pitch: -0.0409, r_knee: 0.6838, r_ankle_pitch: 0.752, r_ankle_roll: 0.0076}
- beat: 10.5
  pose: {head_pan: -0.0033, head_tilt: -0.0611, l_shoulder_pitch: 1.0528, l_shoulder_roll: 0.1586, l_elbow: 0.5518, r_shoulder_pitch: -0.144, r_shoulder_roll: -0.3685, r_elbow: 1.3126, l_hip_yaw: 0.4225,
    l_hip_roll: -0.1437, l_hip_pitch: 0.7179, l_knee: 0.6218, l_ankle_pitch: -0.0649, l_ankle_roll: 0.08, r_hip_yaw: 0.4246, r_hip_roll: -0.0759, r_hip_pitch: -0.0281, r_knee: 0.6831, r_ankle_pitch: 0.742,
    r_ankle_roll: 0.0122}
- beat: 10.625
  pose: {head_pan: -0.0057, head_tilt: -0.0639, l_shoulder_pitch: 1.042, l_shoulder_roll: 0.1493, l_elbow: 0.5351, r_shoulder_pitch: -0.156, r_shoulder_roll: -0.3736, r_elbow: 1.3105, l_hip_yaw: 0.4495,
    l_hip_roll: -0.1377, l_hip_pitch: 0.716, l_knee: 0.6288, l_ankle_pitch: -0.0564, l_ankle_roll: 0.0769, r_hip_yaw: 0.4515, r_hip_roll: -0.0741, r_hip_pitch: -0.0267, r_knee: 0.678, r_ankle_pitch: 0.7353,
    r_ankle_roll: 0.0133}
- beat: 10.75
  pose: {head_pan: -0.006, head_tilt: -0.0637, l_shoulder_pitch: 1.0369, l_shoulder_roll: 0.1414, l_elbow: 0.5302, r_shoulder_pitch: -0.1625, r_shoulder_roll: -0.3802, r_elbow: 1.3114, l_hip_yaw: 0.4589,
    l_hip_roll: -0.1319, l_hip_pitch: 0.7156, l_knee: 0.6351, l_ankle_pitch: -0.051, l_ankle_roll: 0.0747, r_hip_yaw: 0.4607, r_hip_roll: -0.0697, r_hip_pitch: -0.0297, r_knee: 0.6731, r_ankle_pitch: 0.7321,
    r_ankle_roll: 0.0125}
- beat: 10.875
  pose: {head_pan: -0.0067, head_tilt: -0.061, l_shoulder_pitch: 1.0358, l_shoulder_roll: 0.1362, l_elbow: 0.5312, r_shoulder_pitch: -0.1609, r_shoulder_roll: -0.3854, r_elbow: 1.3095, l_hip_yaw: 0.4595,
    l_hip_roll: -0.1287, l_hip_pitch: 0.7161, l_knee: 0.6381, l_ankle_pitch: -0.0491, l_ankle_roll: 0.0738, r_hip_yaw: 0.4613, r_hip_roll: -0.0666, r_hip_pitch: -0.0317, r_knee: 0.6706, r_ankle_pitch: 0.731,
    r_ankle_roll: 0.0116}
- beat: 11
  pose: {head_pan: -0.0077, head_tilt: -0.0589, l_shoulder_pitch: 1.0359, l_shoulder_roll: 0.1325, l_elbow: 0.5326, r_shoulder_pitch: -0.1584, r_shoulder_roll: -0.3885, r_elbow: 1.308, l_hip_yaw: 0.4577,
    l_hip_roll: -0.1272, l_hip_pitch: 0.7168, l_knee: 0.6393, l_ankle_pitch: -0.0488, l_ankle_roll: 0.0736, r_hip_yaw: 0.4595, r_hip_roll: -0.0647, r_hip_pitch: -0.0328, r_knee: 0.6695, r_ankle_pitch: 0.7308,
    r_ankle_roll: 0.011}
- beat: 11.125
  pose: {head_pan: -0.0092, head_tilt: -0.0572, l_shoulder_pitch: 1.0366, l_shoulder_roll: 0.1279, l_elbow: 0.5342, r_shoulder_pitch: -0.1554, r_shoulder_roll: -0.3915, r_elbow: 1.3065, l_hip_yaw: 0.4539,
    l_hip_roll: -0.1262, l_hip_pitch: 0.7178, l_knee: 0.6399, l_ankle_pitch: -0.0492, l_ankle_roll: 0.0736, r_hip_yaw: 0.4557, r_hip_roll: -0.063, r_hip_pitch: -0.0339, r_knee: 0.6686, r_ankle_pitch: 0.731,
    r_ankle_roll: 0.0103}
- beat: 11.25
  pose: {head_pan: -0.0127, head_tilt: -0.0556, l_shoulder_pitch: 1.038, l_shoulder_roll: 0.1185, l_elbow: 0.537, r_shoulder_pitch: -0.1498, r_shoulder_roll: -0.3967, r_elbow: 1.3042, l_hip_yaw: 0.4429,
    l_hip_roll: -0.1252, l_hip_pitch: 0.72, l_knee: 0.6401, l_ankle_pitch: -0.0512, l_ankle_roll: 0.0741, r_hip_yaw: 0.4447, r_hip_roll: -0.0601, r_hip_pitch: -0.036, r_knee: 0.6677, r_ankle_pitch: 0.7322,
    r_ankle_roll: 0.009}
- beat: 11.375
  pose: {head_pan: -0.0197, head_tilt: -0.0592, l_shoulder_pitch: 1.0396, l_shoulder_roll: 0.1017, l_elbow: 0.5423, r_shoulder_pitch: -0.1437, r_shoulder_roll: -0.4062, r_elbow: 1.3007, l_hip_yaw: 0.4122,
    l_hip_roll: -0.1256, l_hip_pitch: 0.7246, l_knee: 0.6389, l_ankle_pitch: -0.0572, l_ankle_roll: 0.0762, r_hip_yaw: 0.4142, r_hip_roll: -0.0556, r_hip_pitch: -0.0417, r_knee: 0.6672, r_ankle_pitch: 0.7371,
    r_ankle_roll: 0.0061}
- beat: 11.5
  pose: {head_pan: -0.0268, head_tilt: -0.0673, l_shoulder_pitch: 1.0427, l_shoulder_roll: 0.0857, l_elbow: 0.5444, r_shoulder_pitch: -0.1448, r_shoulder_roll: -0.4274, r_elbow: 1.2978, l_hip_yaw: 0.3562,
    l_hip_roll: -0.1279, l_hip_pitch: 0.7308, l_knee: 0.6375, l_ankle_pitch: -0.067, l_ankle_roll: 0.0799, r_hip_yaw: 0.3582, r_hip_roll: -0.0496, r_hip_pitch: -0.0552, r_knee: 0.6662, r_ankle_pitch: 0.7474,
    r_ankle_roll: 0.0015}
- beat: 11.625
  pose: {head_pan: -0.0317, head_tilt: -0.0689, l_shoulder_pitch: 1.0547, l_shoulder_roll: 0.0822, l_elbow: 0.5337, r_shoulder_pitch: -0.145, r_shoulder_roll: -0.4596, r_elbow: 1.2985, l_hip_yaw: 0.2952,
    l_hip_roll: -0.1303, l_hip_pitch: 0.7366, l_knee: 0.6374, l_ankle_pitch: -0.0768, l_ankle_roll: 0.0834, r_hip_yaw: 0.2972, r_hip_roll: -0.0439, r_hip_pitch: -0.0724, r_knee: 0.6645, r_ankle_pitch: 0.7591,
    r_ankle_roll: -0.003}
- beat: 11.75
  pose: {head_pan: -0.0364, head_tilt: -0.0704, l_shoulder_pitch: 1.0683, l_shoulder_roll: 0.089, l_elbow: 0.5232, r_shoulder_pitch: -0.1373, r_shoulder_roll: -0.4831, r_elbow: 1.3023, l_hip_yaw: 0.2524,
    l_hip_roll: -0.13, l_hip_pitch: 0.7408, l_knee: 0.6392, l_ankle_pitch: -0.083, l_ankle_roll: 0.0848, r_hip_yaw: 0.2541, r_hip_roll: -0.0387, r_hip_pitch: -0.0864, r_knee: 0.6619, r_ankle_pitch: 0.7669,
    r_ankle_roll: -0.0066}
- beat: 11.875
  pose: {head_pan: -0.0401, head_tilt: -0.0748, l_shoulder_pitch: 1.0754, l_shoulder_roll: 0.095, l_elbow: 0.519, r_shoulder_pitch: -0.1312, r_shoulder_roll: -0.4937, r_elbow: 1.3061, l_hip_yaw: 0.2282,
    l_hip_roll: -0.1287, l_hip_pitch: 0.7429, l_knee: 0.6424, l_ankle_pitch: -0.0851, l_ankle_roll: 0.085, r_hip_yaw: 0.2296, r_hip_roll: -0.0348, r_hip_pitch: -0.0966, r_knee: 0.6591, r_ankle_pitch: 0.7711,
    r_ankle_roll: -0.0089}
- beat: 12
  pose: {head_pan: -0.0424, head_tilt: -0.0791, l_shoulder_pitch: 1.078, l_shoulder_roll: 0.0983, l_elbow: 0.5181, r_shoulder_pitch: -0.1281, r_shoulder_roll: -0.4978, r_elbow: 1.3083, l_hip_yaw: 0.215,
    l_hip_roll: -0.1279, l_hip_pitch: 0.7436, l_knee: 0.6455, l_ankle_pitch: -0.0853, l_ankle_roll: 0.085, r_hip_yaw: 0.2162, r_hip_roll: -0.0327, r_hip_pitch: -0.1038, r_knee: 0.6569, r_ankle_pitch: 0.7734,
    r_ankle_roll: -0.0102}
- beat: 12.125
  pose: {head_pan: -0.0445, head_tilt: -0.084, l_shoulder_pitch: 1.0795, l_shoulder_roll: 0.1012, l_elbow: 0.5178, r_shoulder_pitch: -0.1254, r_shoulder_roll: -0.5009, r_elbow: 1.3099, l_hip_yaw: 0.2022,
    l_hip_roll: -0.1272, l_hip_pitch: 0.7438, l_knee: 0.649, l_ankle_pitch: -0.085, l_ankle_roll: 0.085, r_hip_yaw: 0.2031, r_hip_roll: -0.0309, r_hip_pitch: -0.1116, r_knee: 0.6545, r_ankle_pitch: 0.7759,
    r_ankle_roll: -0.0114}
- beat: 12.25
  pose: {head_pan: -0.0471, head_tilt: -0.0927, l_shoulder_pitch: 1.0789, l_shoulder_roll: 0.1041, l_elbow: 0.519, r_shoulder_pitch: -0.1221, r_shoulder_roll: -0.5024, r_elbow: 1.3101, l_hip_yaw: 0.1817,
    l_hip_roll: -0.1272, l_hip_pitch: 0.7432, l_knee: 0.6561, l_ankle_pitch: -0.0833, l_ankle_roll: 0.0853, r_hip_yaw: 0.182, r_hip_roll: -0.029, r_hip_pitch: -0.1262, r_knee: 0.6502, r_ankle_pitch: 0.7803,
    r_ankle_roll: -0.0129}
- beat: 12.375
  pose: {head_pan: -0.0473, head_tilt: -0.1022, l_shoulder_pitch: 1.0739, l_shoulder_roll: 0.1043, l_elbow: 0.5238, r_shoulder_pitch: -0.1193, r_shoulder_roll: -0.4952, r_elbow: 1.3025, l_hip_yaw: 0.1515,
    l_hip_roll: -0.1291, l_hip_pitch: 0.7416, l_knee: 0.6661, l_ankle_pitch: -0.0807, l_ankle_roll: 0.0863, r_hip_yaw: 0.151, r_hip_roll: -0.0286, r_hip_pitch: -0.1481, r_knee: 0.6444, r_ankle_pitch: 0.7874,
    r_ankle_roll: -0.0142}
- beat: 12.5
  pose: {head_pan: -0.0431, head_tilt: -0.1025, l_shoulder_pitch: 1.0725, l_shoulder_roll: 0.1016, l_elbow: 0.5339, r_shoulder_pitch: -0.1142, r_shoulder_roll: -0.4729, r_elbow: 1.2893, l_hip_yaw: 0.1191,
    l_hip_roll: -0.1341, l_hip_pitch: 0.7438, l_knee: 0.6643, l_ankle_pitch: -0.0869, l_ankle_roll: 0.088, r_hip_yaw: 0.1184, r_hip_roll: -0.0316, r_hip_pitch: -0.1575, r_knee: 0.6448, r_ankle_pitch: 0.7949,
    r_ankle_roll: -0.0144}
- beat: 12.625
  pose: {head_pan: -0.04, head_tilt: -0.0992, l_shoulder_pitch: 1.0819, l_shoulder_roll: 0.1008, l_elbow: 0.5409, r_shoulder_pitch: -0.0957, r_shoulder_roll: -0.4523, r_elbow: 1.2887, l_hip_yaw: 0.0976,
    l_hip_roll: -0.1395, l_hip_pitch: 0.7535, l_knee: 0.6383, l_ankle_pitch: -0.1094, l_ankle_roll: 0.0897, r_hip_yaw: 0.0982, r_hip_roll: -0.0362, r_hip_pitch: -0.1346, r_knee: 0.659, r_ankle_pitch: 0.7993,
    r_ankle_roll: -0.0136}
- beat: 12.75
  pose: {head_pan: -0.0404, head_tilt: -0.1007, l_shoulder_pitch: 1.0949, l_shoulder_roll: 0.1059, l_elbow: 0.5425, r_shoulder_pitch: -0.0738, r_shoulder_roll: -0.4377, r_elbow: 1.2942, l_hip_yaw: 0.0909,
    l_hip_roll: -0.1375, l_hip_pitch: 0.7668, l_knee: 0.6106, l_ankle_pitch: -0.1323, l_ankle_roll: 0.0887, r_hip_yaw: 0.0934, r_hip_roll: -0.0341, r_hip_pitch: -0.1005, r_knee: 0.6745, r_ankle_pitch: 0.7987,
    r_ankle_roll: -0.0148}
- beat: 12.875
  pose: {head_pan: -0.0413, head_tilt: -0.1032, l_shoulder_pitch: 1.1003, l_shoulder_roll: 0.1109, l_elbow: 0.5409, r_shoulder_pitch: -0.063, r_shoulder_roll: -0.4277, r_elbow: 1.2978, l_hip_yaw: 0.0917,
    l_hip_roll: -0.1331, l_hip_pitch: 0.7757, l_knee: 0.5967, l_ankle_pitch: -0.1441, l_ankle_roll: 0.0868, r_hip_yaw: 0.0953, r_hip_roll: -0.0297, r_hip_pitch: -0.0796, r_knee: 0.6822, r_ankle_pitch: 0.7964,
    r_ankle_roll: -0.0166}
- beat: 13
  pose: {head_pan: -0.0419, head_tilt: -0.1045, l_shoulder_pitch: 1.1006, l_shoulder_roll: 0.1138, l_elbow: 0.5391, r_shoulder_pitch: -0.0599, r_shoulder_roll: -0.4217, r_elbow: 1.2999, l_hip_yaw: 0.0938,
    l_hip_roll: -0.13, l_hip_pitch: 0.7802, l_knee: 0.5908, l_ankle_pitch: -0.149, l_ankle_roll: 0.0856, r_hip_yaw: 0.098, r_hip_roll: -0.0266, r_hip_pitch: -0.0695, r_knee: 0.6852, r_ankle_pitch: 0.7946,
    r_ankle_roll: -0.0178}
- beat: 13.125
  pose: {head_pan: -0.0423, head_tilt: -0.1056, l_shoulder_pitch: 1.0991, l_shoulder_roll: 0.1164, l_elbow: 0.537, r_shoulder_pitch: -0.059, r_shoulder_roll: -0.4159, r_elbow: 1.3019, l_hip_yaw: 0.0967,
    l_hip_roll: -0.1269, l_hip_pitch: 0.7841, l_knee: 0.5864, l_ankle_pitch: -0.1527, l_ankle_roll: 0.0844, r_hip_yaw: 0.1013, r_hip_roll: -0.0237, r_hip_pitch: -0.0608, r_knee: 0.6873, r_ankle_pitch: 0.7927,
    r_ankle_roll: -0.019}
- beat: 13.25
  pose: {head_pan: -0.043, head_tilt: -0.1061, l_shoulder_pitch: 1.0904, l_shoulder_roll: 0.1187, l_elbow: 0.534, r_shoulder_pitch: -0.0651, r_shoulder_roll: -0.4082, r_elbow: 1.3054, l_hip_yaw: 0.1029,
    l_hip_roll: -0.123, l_hip_pitch: 0.7881, l_knee: 0.5831, l_ankle_pitch: -0.1552, l_ankle_roll: 0.0828, r_hip_yaw: 0.1081, r_hip_roll: -0.02, r_hip_pitch: -0.0518, r_knee: 0.6884, r_ankle_pitch: 0.7897,
    r_ankle_roll: -0.0203}
- beat: 13.375
  pose: {head_pan: -0.0446, head_tilt: -0.1044, l_shoulder_pitch: 1.071, l_shoulder_roll: 0.117, l_elbow: 0.5321, r_shoulder_pitch: -0.0823, r_shoulder_roll: -0.403, r_elbow: 1.3091, l_hip_yaw: 0.1129,
    l_hip_roll: -0.1207, l_hip_pitch: 0.7895, l_knee: 0.5835, l_ankle_pitch: -0.1537, l_ankle_roll: 0.0818, r_hip_yaw: 0.1183, r_hip_roll: -0.0183, r_hip_pitch: -0.0471, r_knee: 0.6872, r_ankle_pitch: 0.7864,
    r_ankle_roll: -0.0207}
- beat: 13.5
  pose: {head_pan: -0.0464, head_tilt: -0.101, l_shoulder_pitch: 1.0538, l_shoulder_roll: 0.1087, l_elbow: 0.5333, r_shoulder_pitch: -0.0987, r_shoulder_roll: -0.4119, r_elbow: 1.312, l_hip_yaw: 0.1232,
    l_hip_roll: -0.1248, l_hip_pitch: 0.7826, l_knee: 0.5915, l_ankle_pitch: -0.1445, l_ankle_roll: 0.0834, r_hip_yaw: 0.128, r_hip_roll: -0.023, r_hip_pitch: -0.0566, r_knee: 0.683, r_ankle_pitch: 0.7859,
    r_ankle_roll: -0.0185}
- beat: 13.625
  pose: {head_pan: -0.0469, head_tilt: -0.0979, l_shoulder_pitch: 1.0534, l_shoulder_roll: 0.1016, l_elbow: 0.5339, r_shoulder_pitch: -0.1013, r_shoulder_roll: -0.4279, r_elbow: 1.3168, l_hip_yaw: 0.1322,
    l_hip_roll: -0.1316, l_hip_pitch: 0.7691, l_knee: 0.6074, l_ankle_pitch: -0.1288, l_ankle_roll: 0.0862, r_hip_yaw: 0.1355, r_hip_roll: -0.0303, r_hip_pitch: -0.0794, r_knee: 0.6757, r_ankle_pitch: 0.7877,
    r_ankle_roll: -0.0152}
- beat: 13.75
  pose: {head_pan: -0.047, head_tilt: -0.0978, l_shoulder_pitch: 1.0552, l_shoulder_roll: 0.0982, l_elbow: 0.5344, r_shoulder_pitch: -0.0983, r_shoulder_roll: -0.435, r_elbow: 1.3174, l_hip_yaw: 0.1372,
    l_hip_roll: -0.1343, l_hip_pitch: 0.7565, l_knee: 0.628, l_ankle_pitch: -0.1113, l_ankle_roll: 0.0873, r_hip_yaw: 0.1389, r_hip_roll: -0.0332, r_hip_pitch: -0.107, r_knee: 0.6654, r_ankle_pitch: 0.7894,
    r_ankle_roll: -0.0139}
- beat: 13.875
  pose: {head_pan: -0.047, head_tilt: -0.0994, l_shoulder_pitch: 1.0525, l_shoulder_roll: 0.0969, l_elbow: 0.5371, r_shoulder_pitch: -0.0965, r_shoulder_roll: -0.4341, r_elbow: 1.3157, l_hip_yaw: 0.1379,
    l_hip_roll: -0.1339, l_hip_pitch: 0.749, l_knee: 0.6442, l_ankle_pitch: -0.0988, l_ankle_roll: 0.0872, r_hip_yaw: 0.1385, r_hip_roll: -0.0326, r_hip_pitch: -0.1275, r_knee: 0.6568, r_ankle_pitch: 0.7904,
    r_ankle_roll: -0.014}
- beat: 14
  pose: {head_pan: -0.0469, head_tilt: -0.1006, l_shoulder_pitch: 1.0493, l_shoulder_roll: 0.0963, l_elbow: 0.5402, r_shoulder_pitch: -0.095, r_shoulder_roll: -0.4318, r_elbow: 1.314, l_hip_yaw: 0.1373,
    l_hip_roll: -0.1333, l_hip_pitch: 0.7452, l_knee: 0.6534, l_ankle_pitch: -0.0919, l_ankle_roll: 0.087, r_hip_yaw: 0.1373, r_hip_roll: -0.032, r_hip_pitch: -0.1393, r_knee: 0.6519, r_ankle_pitch: 0.7911,
    r_ankle_roll: -0.0143}
- beat: 14.125
  pose: {head_pan: -0.0467, head_tilt: -0.1019, l_shoulder_pitch: 1.0446, l_shoulder_roll: 0.0958, l_elbow: 0.5449, r_shoulder_pitch: -0.0923, r_shoulder_roll: -0.4283, r_elbow: 1.311, l_hip_yaw: 0.1355,
    l_hip_roll: -0.1331, l_hip_pitch: 0.7421, l_knee: 0.661, l_ankle_pitch: -0.0865, l_ankle_roll: 0.0869, r_hip_yaw: 0.135, r_hip_roll: -0.0316, r_hip_pitch: -0.1494, r_knee: 0.6479, r_ankle_pitch: 0.792,
    r_ankle_roll: -0.0146}
- beat: 14.25
  pose: {head_pan: -0.0461, head_tilt: -0.104, l_shoulder_pitch: 1.0353, l_shoulder_roll: 0.0952, l_elbow: 0.5548, r_shoulder_pitch: -0.0848, r_shoulder_roll: -0.4215, r_elbow: 1.3043, l_hip_yaw: 0.1307,
    l_hip_roll: -0.1341, l_hip_pitch: 0.7386, l_knee: 0.6684, l_ankle_pitch: -0.0814, l_ankle_roll: 0.0873, r_hip_yaw: 0.1295, r_hip_roll: -0.0322, r_hip_pitch: -0.1609, r_knee: 0.6443, r_ankle_pitch: 0.794,
    r_ankle_roll: -0.0146}
- beat: 14.375
  pose: {head_pan: -0.0462, head_tilt: -0.1056, l_shoulder_pitch: 1.0265, l_shoulder_roll: 0.0923, l_elbow: 0.5665, r_shoulder_pitch: -0.0663, r_shoulder_roll: -0.4131, r_elbow: 1.2957, l_hip_yaw: 0.1181,
    l_hip_roll: -0.1393, l_hip_pitch: 0.7401, l_knee: 0.6598, l_ankle_pitch: -0.0891, l_ankle_roll: 0.0891, r_hip_yaw: 0.1172, r_hip_roll: -0.0369, r_hip_pitch: -0.1571, r_knee: 0.6496, r_ankle_pitch: 0.7978,
    r_ankle_roll: -0.0133}
- beat: 14.5
  pose: {head_pan: -0.0514, head_tilt: -0.1046, l_shoulder_pitch: 1.0415, l_shoulder_roll: 0.082, l_elbow: 0.5677, r_shoulder_pitch: -0.0379, r_shoulder_roll: -0.4165, r_elbow: 1.2984, l_hip_yaw: 0.0972,
    l_hip_roll: -0.1462, l_hip_pitch: 0.7544, l_knee: 0.6216, l_ankle_pitch: -0.1208, l_ankle_roll: 0.0918, r_hip_yaw: 0.0985, r_hip_roll: -0.0432, r_hip_pitch: -0.1184, r_knee: 0.672, r_ankle_pitch: 0.8023,
    r_ankle_roll: -0.0112}
- beat: 14.625
  pose: {head_pan: -0.0576, head_tilt: -0.1057, l_shoulder_pitch: 1.072, l_shoulder_roll: 0.0706, l_elbow: 0.5641, r_shoulder_pitch: -0.0155, r_shoulder_roll: -0.4358, r_elbow: 1.3064, l_hip_yaw: 0.0794,
    l_hip_roll: -0.1495, l_hip_pitch: 0.7766, l_knee: 0.5741, l_ankle_pitch: -0.1604, l_ankle_roll: 0.0937, r_hip_yaw: 0.0837, r_hip_roll: -0.0461, r_hip_pitch: -0.0611, r_knee: 0.704, r_ankle_pitch: 0.8066,
    r_ankle_roll: -0.0099}
- beat: 14.75
  pose: {head_pan: -0.0592, head_tilt: -0.1086, l_shoulder_pitch: 1.0874, l_shoulder_roll: 0.0668, l_elbow: 0.5586, r_shoulder_pitch: -0.012, r_shoulder_roll: -0.4516, r_elbow: 1.3087, l_hip_yaw: 0.0719,
    l_hip_roll: -0.1501, l_hip_pitch: 0.793, l_knee: 0.5444, l_ankle_pitch: -0.1855, l_ankle_roll: 0.0943, r_hip_yaw: 0.0785, r_hip_roll: -0.0466, r_hip_pitch: -0.02, r_knee: 0.7268, r_ankle_pitch: 0.8093,
    r_ankle_roll: -0.0095}
- beat: 14.875
  pose: {head_pan: -0.0593, head_tilt: -0.11, l_shoulder_pitch: 1.0893, l_shoulder_roll: 0.0689, l_elbow: 0.5545, r_shoulder_pitch: -0.0155, r_shoulder_roll: -0.4586, r_elbow: 1.3089, l_hip_yaw: 0.0716,
    l_hip_roll: -0.1494, l_hip_pitch: 0.8006, l_knee: 0.5328, l_ankle_pitch: -0.1952, l_ankle_roll: 0.0941, r_hip_yaw: 0.0791, r_hip_roll: -0.0459, r_hip_pitch: -0.0015, r_knee: 0.7363, r_ankle_pitch: 0.8097,
    r_ankle_roll: -0.0096}
- beat: 15
  pose: {head_pan: -0.0594, head_tilt: -0.1105, l_shoulder_pitch: 1.0882, l_shoulder_roll: 0.0713, l_elbow: 0.552, r_shoulder_pitch: -0.0182, r_shoulder_roll: -0.4615, r_elbow: 1.3089, l_hip_yaw: 0.0728,
    l_hip_roll: -0.1487, l_hip_pitch: 0.8039, l_knee: 0.5282, l_ankle_pitch: -0.1989, l_ankle_roll: 0.0939, r_hip_yaw: 0.0808, r_hip_roll: -0.0453, r_hip_pitch: 0.0067, r_knee: 0.7401, r_ankle_pitch: 0.8094,
    r_ankle_roll: -0.0098}
- beat: 15.125
  pose: {head_pan: -0.0598, head_tilt: -0.1106, l_shoulder_pitch: 1.0852, l_shoulder_roll: 0.0745, l_elbow: 0.5492, r_shoulder_pitch: -0.0209, r_shoulder_roll: -0.4634, r_elbow: 1.3095, l_hip_yaw: 0.0751,
    l_hip_roll: -0.1479, l_hip_pitch: 0.8059, l_knee: 0.5261, l_ankle_pitch: -0.2005, l_ankle_roll: 0.0936, r_hip_yaw: 0.0833, r_hip_roll: -0.0445, r_hip_pitch: 0.0116, r_knee: 0.7417, r_ankle_pitch: 0.8086,
    r_ankle_roll: -0.0101}
- beat: 15.25
  pose: {head_pan: -0.0608, head_tilt: -0.1105, l_shoulder_pitch: 1.0778, l_shoulder_roll: 0.0801, l_elbow: 0.5443, r_shoulder_pitch: -0.0257, r_shoulder_roll: -0.4657, r_elbow: 1.3115, l_hip_yaw: 0.08,
    l_hip_roll: -0.1464, l_hip_pitch: 0.807, l_knee: 0.5261, l_ankle_pitch: -0.2001, l_ankle_roll: 0.0929, r_hip_yaw: 0.0884, r_hip_roll: -0.0432, r_hip_pitch: 0.0145, r_knee: 0.7414, r_ankle_pitch: 0.8068,
    r_ankle_roll: -0.0105}
- beat: 15.375
  pose: {head_pan: -0.0634, head_tilt: -0.1104, l_shoulder_pitch: 1.0619, l_shoulder_roll: 0.0877, l_elbow: 0.5392, r_shoulder_pitch: -0.0328, r_shoulder_roll: -0.469, r_elbow: 1.3174, l_hip_yaw: 0.0871,
    l_hip_roll: -0.144, l_hip_pitch: 0.8025, l_knee: 0.5363, l_ankle_pitch: -0.1911, l_ankle_roll: 0.0919, r_hip_yaw: 0.0948, r_hip_roll: -0.0411, r_hip_pitch: 0.0027, r_knee: 0.7319, r_ankle_pitch: 0.8035,
    r_ankle_roll: -0.0113}
- beat: 15.5
  pose: {head_pan: -0.0665, head_tilt: -0.1105, l_shoulder_pitch: 1.0453, l_shoulder_roll: 0.0937, l_elbow: 0.5338, r_shoulder_pitch: -0.0396, r_shoulder_roll: -0.474, r_elbow: 1.3232, l_hip_yaw: 0.0877,
    l_hip_roll: -0.1408, l_hip_pitch: 0.7894, l_knee: 0.5641, l_ankle_pitch: -0.1692, l_ankle_roll: 0.0907, r_hip_yaw: 0.0935, r_hip_roll: -0.0376, r_hip_pitch: -0.0367, r_knee: 0.7085, r_ankle_pitch: 0.8008,
    r_ankle_roll: -0.0127}
- beat: 15.625
  pose: {head_pan: -0.0669, head_tilt: -0.1079, l_shoulder_pitch: 1.0419, l_shoulder_roll: 0.0955, l_elbow: 0.5246, r_shoulder_pitch: -0.0452, r_shoulder_roll: -0.4792, r_elbow: 1.3234, l_hip_yaw: 0.075,
    l_hip_roll: -0.1388, l_hip_pitch: 0.7742, l_knee: 0.5999, l_ankle_pitch: -0.1437, l_ankle_roll: 0.09, r_hip_yaw: 0.0782, r_hip_roll: -0.0348, r_hip_pitch: -0.09, r_knee: 0.6816, r_ankle_pitch: 0.8018,
    r_ankle_roll: -0.0141}
- beat: 15.75
  pose: {head_pan: -0.0645, head_tilt: -0.1033, l_shoulder_pitch: 1.0479, l_shoulder_roll: 0.0967, l_elbow: 0.5198, r_shoulder_pitch: -0.0453, r_shoulder_roll: -0.4797, r_elbow: 1.3165, l_hip_yaw: 0.059,
    l_hip_roll: -0.1394, l_hip_pitch: 0.7659, l_knee: 0.6214, l_ankle_pitch: -0.1298, l_ankle_roll: 0.0902, r_hip_yaw: 0.0606, r_hip_roll: -0.0347, r_hip_pitch: -0.1239, r_knee: 0.6668, r_ankle_pitch: 0.8052,
    r_ankle_roll: -0.0146}
- beat: 15.875
  pose: {head_pan: -0.0624, head_tilt: -0.1011, l_shoulder_pitch: 1.0529, l_shoulder_roll: 0.0979, l_elbow: 0.5184, r_shoulder_pitch: -0.0448, r_shoulder_roll: -0.4766, r_elbow: 1.3099, l_hip_yaw: 0.0495,
    l_hip_roll: -0.1399, l_hip_pitch: 0.7633, l_knee: 0.6295, l_ankle_pitch: -0.1253, l_ankle_roll: 0.0903, r_hip_yaw: 0.0504, r_hip_roll: -0.0348, r_hip_pitch: -0.1374, r_knee: 0.6614, r_ankle_pitch: 0.8072,
    r_ankle_roll: -0.0148}
- beat: 16
  pose: {head_pan: -0.0614, head_tilt: -0.1005, l_shoulder_pitch: 1.055, l_shoulder_roll: 0.0985, l_elbow: 0.5182, r_shoulder_pitch: -0.0451, r_shoulder_roll: -0.4742, r_elbow: 1.3066, l_hip_yaw: 0.0454,
    l_hip_roll: -0.1401, l_hip_pitch: 0.7627, l_knee: 0.6321, l_ankle_pitch: -0.124, l_ankle_roll: 0.0903, r_hip_yaw: 0.0461, r_hip_roll: -0.0348, r_hip_pitch: -0.142, r_knee: 0.6597, r_ankle_pitch: 0.8081,
    r_ankle_roll: -0.0149}
