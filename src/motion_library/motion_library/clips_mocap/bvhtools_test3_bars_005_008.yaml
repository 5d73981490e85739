# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_005_008
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 5-8
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0045, head_tilt: -0.1522, l_shoulder_pitch: -0.0141, l_shoulder_roll: 0.153, l_elbow: 0.2285, r_shoulder_pitch: -0.0296, r_shoulder_roll: -0.1406, r_elbow: 0.3321, l_hip_yaw: 0.0235,
    l_hip_roll: -0.009, l_hip_pitch: 0.1879, l_knee: 0.7139, l_ankle_pitch: 0.4816, l_ankle_roll: 0.0276, r_hip_yaw: 0.0202, r_hip_roll: 0.0651, r_hip_pitch: 0.2956, r_knee: 0.717, r_ankle_pitch: 0.3769,
    r_ankle_roll: -0.0465}
- beat: 0.125
  pose: {head_pan: -0.0047, head_tilt: -0.1518, l_shoulder_pitch: -0.0106, l_shoulder_roll: 0.1519, l_elbow: 0.2264, r_shoulder_pitch: -0.0307, r_shoulder_roll: -0.1412, r_elbow: 0.3317, l_hip_yaw: 0.0227,
    l_hip_roll: -0.0094, l_hip_pitch: 0.1891, l_knee: 0.7137, l_ankle_pitch: 0.4809, l_ankle_roll: 0.0278, r_hip_yaw: 0.0194, r_hip_roll: 0.0647, r_hip_pitch: 0.2965, r_knee: 0.7168, r_ankle_pitch: 0.3765,
    r_ankle_roll: -0.0463}
- beat: 0.25
  pose: {head_pan: -0.0049, head_tilt: -0.1514, l_shoulder_pitch: -0.007, l_shoulder_roll: 0.1508, l_elbow: 0.2239, r_shoulder_pitch: -0.0319, r_shoulder_roll: -0.142, r_elbow: 0.3308, l_hip_yaw: 0.0216,
    l_hip_roll: -0.0099, l_hip_pitch: 0.1906, l_knee: 0.7133, l_ankle_pitch: 0.48, l_ankle_roll: 0.028, r_hip_yaw: 0.0184, r_hip_roll: 0.0641, r_hip_pitch: 0.2976, r_knee: 0.7165, r_ankle_pitch: 0.3761,
    r_ankle_roll: -0.0461}
- beat: 0.375
  pose: {head_pan: -0.0051, head_tilt: -0.1509, l_shoulder_pitch: -0.0048, l_shoulder_roll: 0.15, l_elbow: 0.2221, r_shoulder_pitch: -0.0323, r_shoulder_roll: -0.1428, r_elbow: 0.3288, l_hip_yaw: 0.0208,
    l_hip_roll: -0.0105, l_hip_pitch: 0.1918, l_knee: 0.7128, l_ankle_pitch: 0.4792, l_ankle_roll: 0.0282, r_hip_yaw: 0.0177, r_hip_roll: 0.0636, r_hip_pitch: 0.2987, r_knee: 0.7164, r_ankle_pitch: 0.3757,
    r_ankle_roll: -0.0459}
- beat: 0.5
  pose: {head_pan: -0.005, head_tilt: -0.1506, l_shoulder_pitch: -0.0049, l_shoulder_roll: 0.1494, l_elbow: 0.2216, r_shoulder_pitch: -0.0317, r_shoulder_roll: -0.1435, r_elbow: 0.3257, l_hip_yaw: 0.0207,
    l_hip_roll: -0.0111, l_hip_pitch: 0.1925, l_knee: 0.7123, l_ankle_pitch: 0.4786, l_ankle_roll: 0.0285, r_hip_yaw: 0.0177, r_hip_roll: 0.063, r_hip_pitch: 0.2997, r_knee: 0.7165, r_ankle_pitch: 0.3755,
    r_ankle_roll: -0.0457}
- beat: 0.625
  pose: {head_pan: -0.0047, head_tilt: -0.15, l_shoulder_pitch: -0.007, l_shoulder_roll: 0.1491, l_elbow: 0.2229, r_shoulder_pitch: -0.0308, r_shoulder_roll: -0.1451, r_elbow: 0.3235, l_hip_yaw: 0.021,
    l_hip_roll: -0.0121, l_hip_pitch: 0.1928, l_knee: 0.7116, l_ankle_pitch: 0.4781, l_ankle_roll: 0.0288, r_hip_yaw: 0.0179, r_hip_roll: 0.062, r_hip_pitch: 0.3006, r_knee: 0.7169, r_ankle_pitch: 0.3755,
    r_ankle_roll: -0.0453}
- beat: 0.75
  pose: {head_pan: -0.0042, head_tilt: -0.1488, l_shoulder_pitch: -0.0096, l_shoulder_roll: 0.1489, l_elbow: 0.2258, r_shoulder_pitch: -0.0312, r_shoulder_roll: -0.1478, r_elbow: 0.3247, l_hip_yaw: 0.0205,
    l_hip_roll: -0.0136, l_hip_pitch: 0.1931, l_knee: 0.7105, l_ankle_pitch: 0.4772, l_ankle_roll: 0.0294, r_hip_yaw: 0.0175, r_hip_roll: 0.0605, r_hip_pitch: 0.3017, r_knee: 0.7176, r_ankle_pitch: 0.3758,
    r_ankle_roll: -0.0448}
- beat: 0.875
  pose: {head_pan: -0.0036, head_tilt: -0.1472, l_shoulder_pitch: -0.0121, l_shoulder_roll: 0.1489, l_elbow: 0.2301, r_shoulder_pitch: -0.0338, r_shoulder_roll: -0.1511, r_elbow: 0.3294, l_hip_yaw: 0.0186,
    l_hip_roll: -0.0155, l_hip_pitch: 0.1939, l_knee: 0.7092, l_ankle_pitch: 0.4759, l_ankle_roll: 0.0301, r_hip_yaw: 0.0157, r_hip_roll: 0.0586, r_hip_pitch: 0.3027, r_knee: 0.7184, r_ankle_pitch: 0.3763,
    r_ankle_roll: -0.0441}
- beat: 1
  pose: {head_pan: -0.0031, head_tilt: -0.1456, l_shoulder_pitch: -0.014, l_shoulder_roll: 0.1496, l_elbow: 0.2354, r_shoulder_pitch: -0.0381, r_shoulder_roll: -0.1541, r_elbow: 0.3348, l_hip_yaw: 0.0155,
    l_hip_roll: -0.0176, l_hip_pitch: 0.1949, l_knee: 0.708, l_ankle_pitch: 0.4745, l_ankle_roll: 0.0308, r_hip_yaw: 0.0127, r_hip_roll: 0.0565, r_hip_pitch: 0.3036, r_knee: 0.7192, r_ankle_pitch: 0.377,
    r_ankle_roll: -0.0433}
- beat: 1.125
  pose: {head_pan: -0.0027, head_tilt: -0.1448, l_shoulder_pitch: -0.0152, l_shoulder_roll: 0.1518, l_elbow: 0.2413, r_shoulder_pitch: -0.0428, r_shoulder_roll: -0.1565, r_elbow: 0.3387, l_hip_yaw: 0.0118,
    l_hip_roll: -0.0196, l_hip_pitch: 0.1956, l_knee: 0.7069, l_ankle_pitch: 0.4731, l_ankle_roll: 0.0315, r_hip_yaw: 0.0089, r_hip_roll: 0.0546, r_hip_pitch: 0.3038, r_knee: 0.72, r_ankle_pitch: 0.378,
    r_ankle_roll: -0.0427}
- beat: 1.25
  pose: {head_pan: -0.0023, head_tilt: -0.1451, l_shoulder_pitch: -0.0157, l_shoulder_roll: 0.1553, l_elbow: 0.2468, r_shoulder_pitch: -0.047, r_shoulder_roll: -0.1579, r_elbow: 0.3418, l_hip_yaw: 0.0083,
    l_hip_roll: -0.0212, l_hip_pitch: 0.1961, l_knee: 0.7061, l_ankle_pitch: 0.4721, l_ankle_roll: 0.032, r_hip_yaw: 0.0055, r_hip_roll: 0.053, r_hip_pitch: 0.3037, r_knee: 0.7208, r_ankle_pitch: 0.379,
    r_ankle_roll: -0.0422}
- beat: 1.375
  pose: {head_pan: -0.0018, head_tilt: -0.146, l_shoulder_pitch: -0.0162, l_shoulder_roll: 0.1587, l_elbow: 0.2518, r_shoulder_pitch: -0.0506, r_shoulder_roll: -0.1579, r_elbow: 0.3444, l_hip_yaw: 0.0053,
    l_hip_roll: -0.0228, l_hip_pitch: 0.196, l_knee: 0.7053, l_ankle_pitch: 0.4712, l_ankle_roll: 0.0325, r_hip_yaw: 0.0025, r_hip_roll: 0.0514, r_hip_pitch: 0.3035, r_knee: 0.7218, r_ankle_pitch: 0.3801,
    r_ankle_roll: -0.0417}
- beat: 1.5
  pose: {head_pan: -0.0008, head_tilt: -0.1472, l_shoulder_pitch: -0.0169, l_shoulder_roll: 0.161, l_elbow: 0.2568, r_shoulder_pitch: -0.053, r_shoulder_roll: -0.1567, r_elbow: 0.3446, l_hip_yaw: 0.0023,
    l_hip_roll: -0.0251, l_hip_pitch: 0.1956, l_knee: 0.7041, l_ankle_pitch: 0.4701, l_ankle_roll: 0.0332, r_hip_yaw: -0.0006, r_hip_roll: 0.0491, r_hip_pitch: 0.3033, r_knee: 0.7233, r_ankle_pitch: 0.3816,
    r_ankle_roll: -0.0411}
- beat: 1.625
  pose: {head_pan: 0.0005, head_tilt: -0.1489, l_shoulder_pitch: -0.0171, l_shoulder_roll: 0.1618, l_elbow: 0.2624, r_shoulder_pitch: -0.054, r_shoulder_roll: -0.1557, r_elbow: 0.3408, l_hip_yaw: -0.0019,
    l_hip_roll: -0.0283, l_hip_pitch: 0.1947, l_knee: 0.7025, l_ankle_pitch: 0.4688, l_ankle_roll: 0.0342, r_hip_yaw: -0.0048, r_hip_roll: 0.0459, r_hip_pitch: 0.3027, r_knee: 0.7255, r_ankle_pitch: 0.3838,
    r_ankle_roll: -0.0401}
- beat: 1.75
  pose: {head_pan: 0.0016, head_tilt: -0.1507, l_shoulder_pitch: -0.0161, l_shoulder_roll: 0.1618, l_elbow: 0.2683, r_shoulder_pitch: -0.0541, r_shoulder_roll: -0.1555, r_elbow: 0.3343, l_hip_yaw: -0.007,
    l_hip_roll: -0.0315, l_hip_pitch: 0.194, l_knee: 0.701, l_ankle_pitch: 0.4674, l_ankle_roll: 0.0353, r_hip_yaw: -0.01, r_hip_roll: 0.0427, r_hip_pitch: 0.3018, r_knee: 0.7276, r_ankle_pitch: 0.3861,
    r_ankle_roll: -0.039}
- beat: 1.875
  pose: {head_pan: 0.0024, head_tilt: -0.1522, l_shoulder_pitch: -0.014, l_shoulder_roll: 0.1604, l_elbow: 0.2718, r_shoulder_pitch: -0.0533, r_shoulder_roll: -0.1552, r_elbow: 0.3267, l_hip_yaw: -0.0123,
    l_hip_roll: -0.0341, l_hip_pitch: 0.1939, l_knee: 0.6999, l_ankle_pitch: 0.466, l_ankle_roll: 0.0362, r_hip_yaw: -0.0153, r_hip_roll: 0.0401, r_hip_pitch: 0.3011, r_knee: 0.7291, r_ankle_pitch: 0.3879,
    r_ankle_roll: -0.0381}
- beat: 2
  pose: {head_pan: 0.0032, head_tilt: -0.1532, l_shoulder_pitch: -0.0113, l_shoulder_roll: 0.1569, l_elbow: 0.2711, r_shoulder_pitch: -0.0517, r_shoulder_roll: -0.1551, r_elbow: 0.3199, l_hip_yaw: -0.0172,
    l_hip_roll: -0.0365, l_hip_pitch: 0.1942, l_knee: 0.699, l_ankle_pitch: 0.4646, l_ankle_roll: 0.037, r_hip_yaw: -0.0201, r_hip_roll: 0.0377, r_hip_pitch: 0.3007, r_knee: 0.7303, r_ankle_pitch: 0.3894,
    r_ankle_roll: -0.0372}
- beat: 2.125
  pose: {head_pan: 0.0042, head_tilt: -0.1539, l_shoulder_pitch: -0.0099, l_shoulder_roll: 0.1523, l_elbow: 0.2673, r_shoulder_pitch: -0.0501, r_shoulder_roll: -0.156, r_elbow: 0.3178, l_hip_yaw: -0.0212,
    l_hip_roll: -0.0389, l_hip_pitch: 0.1943, l_knee: 0.6979, l_ankle_pitch: 0.4633, l_ankle_roll: 0.038, r_hip_yaw: -0.0242, r_hip_roll: 0.0352, r_hip_pitch: 0.3004, r_knee: 0.7316, r_ankle_pitch: 0.3908,
    r_ankle_roll: -0.0362}
- beat: 2.25
  pose: {head_pan: 0.0055, head_tilt: -0.1549, l_shoulder_pitch: -0.011, l_shoulder_roll: 0.1487, l_elbow: 0.2663, r_shoulder_pitch: -0.049, r_shoulder_roll: -0.1574, r_elbow: 0.3205, l_hip_yaw: -0.0244,
    l_hip_roll: -0.0414, l_hip_pitch: 0.1936, l_knee: 0.6968, l_ankle_pitch: 0.4623, l_ankle_roll: 0.0389, r_hip_yaw: -0.0274, r_hip_roll: 0.0327, r_hip_pitch: 0.2999, r_knee: 0.7332, r_ankle_pitch: 0.3924,
    r_ankle_roll: -0.0353}
- beat: 2.375
  pose: {head_pan: 0.0069, head_tilt: -0.1564, l_shoulder_pitch: -0.0139, l_shoulder_roll: 0.1465, l_elbow: 0.2707, r_shoulder_pitch: -0.0475, r_shoulder_roll: -0.1582, r_elbow: 0.324, l_hip_yaw: -0.0268,
    l_hip_roll: -0.0436, l_hip_pitch: 0.1928, l_knee: 0.6958, l_ankle_pitch: 0.4615, l_ankle_roll: 0.0397, r_hip_yaw: -0.0299, r_hip_roll: 0.0304, r_hip_pitch: 0.2994, r_knee: 0.7347, r_ankle_pitch: 0.3939,
    r_ankle_roll: -0.0344}
- beat: 2.5
  pose: {head_pan: 0.0081, head_tilt: -0.1577, l_shoulder_pitch: -0.0181, l_shoulder_roll: 0.1443, l_elbow: 0.2783, r_shoulder_pitch: -0.0459, r_shoulder_roll: -0.1581, r_elbow: 0.3258, l_hip_yaw: -0.0288,
    l_hip_roll: -0.046, l_hip_pitch: 0.1923, l_knee: 0.6945, l_ankle_pitch: 0.4605, l_ankle_roll: 0.0405, r_hip_yaw: -0.0319, r_hip_roll: 0.0281, r_hip_pitch: 0.2996, r_knee: 0.7363, r_ankle_pitch: 0.3951,
    r_ankle_roll: -0.0336}
- beat: 2.625
  pose: {head_pan: 0.0092, head_tilt: -0.1581, l_shoulder_pitch: -0.0229, l_shoulder_roll: 0.1411, l_elbow: 0.2844, r_shoulder_pitch: -0.0453, r_shoulder_roll: -0.1577, r_elbow: 0.3267, l_hip_yaw: -0.0307,
    l_hip_roll: -0.0486, l_hip_pitch: 0.1922, l_knee: 0.6929, l_ankle_pitch: 0.4593, l_ankle_roll: 0.0414, r_hip_yaw: -0.0337, r_hip_roll: 0.0254, r_hip_pitch: 0.3004, r_knee: 0.7379, r_ankle_pitch: 0.3962,
    r_ankle_roll: -0.0327}
- beat: 2.75
  pose: {head_pan: 0.0098, head_tilt: -0.1582, l_shoulder_pitch: -0.0286, l_shoulder_roll: 0.1388, l_elbow: 0.2888, r_shoulder_pitch: -0.0457, r_shoulder_roll: -0.1587, r_elbow: 0.3289, l_hip_yaw: -0.0326,
    l_hip_roll: -0.0513, l_hip_pitch: 0.1918, l_knee: 0.6913, l_ankle_pitch: 0.4582, l_ankle_roll: 0.0424, r_hip_yaw: -0.0357, r_hip_roll: 0.0226, r_hip_pitch: 0.3009, r_knee: 0.7397, r_ankle_pitch: 0.3976,
    r_ankle_roll: -0.0317}
- beat: 2.875
  pose: {head_pan: 0.0099, head_tilt: -0.1585, l_shoulder_pitch: -0.0344, l_shoulder_roll: 0.1388, l_elbow: 0.2941, r_shoulder_pitch: -0.046, r_shoulder_roll: -0.1618, r_elbow: 0.333, l_hip_yaw: -0.0348,
    l_hip_roll: -0.0538, l_hip_pitch: 0.1911, l_knee: 0.6901, l_ankle_pitch: 0.4574, l_ankle_roll: 0.0432, r_hip_yaw: -0.0379, r_hip_roll: 0.0201, r_hip_pitch: 0.3008, r_knee: 0.7414, r_ankle_pitch: 0.3991,
    r_ankle_roll: -0.0308}
- beat: 3
  pose: {head_pan: 0.0096, head_tilt: -0.1588, l_shoulder_pitch: -0.0387, l_shoulder_roll: 0.1407, l_elbow: 0.3005, r_shoulder_pitch: -0.0454, r_shoulder_roll: -0.1657, r_elbow: 0.3382, l_hip_yaw: -0.0372,
    l_hip_roll: -0.0557, l_hip_pitch: 0.1909, l_knee: 0.6891, l_ankle_pitch: 0.4565, l_ankle_roll: 0.0439, r_hip_yaw: -0.0403, r_hip_roll: 0.0182, r_hip_pitch: 0.3007, r_knee: 0.7426, r_ankle_pitch: 0.4002,
    r_ankle_roll: -0.0301}
- beat: 3.125
  pose: {head_pan: 0.0092, head_tilt: -0.1584, l_shoulder_pitch: -0.0395, l_shoulder_roll: 0.1428, l_elbow: 0.3043, r_shoulder_pitch: -0.0437, r_shoulder_roll: -0.1673, r_elbow: 0.3414, l_hip_yaw: -0.0392,
    l_hip_roll: -0.0569, l_hip_pitch: 0.1918, l_knee: 0.6884, l_ankle_pitch: 0.4554, l_ankle_roll: 0.0443, r_hip_yaw: -0.0422, r_hip_roll: 0.017, r_hip_pitch: 0.3015, r_knee: 0.743, r_ankle_pitch: 0.4004,
    r_ankle_roll: -0.0297}
- beat: 3.25
  pose: {head_pan: 0.0089, head_tilt: -0.1575, l_shoulder_pitch: -0.0379, l_shoulder_roll: 0.1439, l_elbow: 0.3033, r_shoulder_pitch: -0.0408, r_shoulder_roll: -0.1655, r_elbow: 0.3406, l_hip_yaw: -0.04,
    l_hip_roll: -0.0575, l_hip_pitch: 0.1934, l_knee: 0.6877, l_ankle_pitch: 0.4543, l_ankle_roll: 0.0444, r_hip_yaw: -0.0429, r_hip_roll: 0.0163, r_hip_pitch: 0.3031, r_knee: 0.743, r_ankle_pitch: 0.3999,
    r_ankle_roll: -0.0295}
- beat: 3.375
  pose: {head_pan: 0.0089, head_tilt: -0.1568, l_shoulder_pitch: -0.0353, l_shoulder_roll: 0.1439, l_elbow: 0.2982, r_shoulder_pitch: -0.0369, r_shoulder_roll: -0.162, r_elbow: 0.3361, l_hip_yaw: -0.0395,
    l_hip_roll: -0.0583, l_hip_pitch: 0.1945, l_knee: 0.6868, l_ankle_pitch: 0.4533, l_ankle_roll: 0.0445, r_hip_yaw: -0.0424, r_hip_roll: 0.0156, r_hip_pitch: 0.3049, r_knee: 0.7432, r_ankle_pitch: 0.3993,
    r_ankle_roll: -0.0294}
- beat: 3.5
  pose: {head_pan: 0.009, head_tilt: -0.1568, l_shoulder_pitch: -0.0318, l_shoulder_roll: 0.1425, l_elbow: 0.2902, r_shoulder_pitch: -0.0325, r_shoulder_roll: -0.1581, r_elbow: 0.3285, l_hip_yaw: -0.0383,
    l_hip_roll: -0.0594, l_hip_pitch: 0.1948, l_knee: 0.6858, l_ankle_pitch: 0.4526, l_ankle_roll: 0.0448, r_hip_yaw: -0.0412, r_hip_roll: 0.0144, r_hip_pitch: 0.3066, r_knee: 0.744, r_ankle_pitch: 0.3991,
    r_ankle_roll: -0.0291}
- beat: 3.625
  pose: {head_pan: 0.0093, head_tilt: -0.1576, l_shoulder_pitch: -0.0269, l_shoulder_roll: 0.1398, l_elbow: 0.2818, r_shoulder_pitch: -0.0282, r_shoulder_roll: -0.1544, r_elbow: 0.3179, l_hip_yaw: -0.0372,
    l_hip_roll: -0.0611, l_hip_pitch: 0.1945, l_knee: 0.6845, l_ankle_pitch: 0.4518, l_ankle_roll: 0.0453, r_hip_yaw: -0.04, r_hip_roll: 0.0128, r_hip_pitch: 0.3079, r_knee: 0.7453, r_ankle_pitch: 0.3993,
    r_ankle_roll: -0.0286}
- beat: 3.75
  pose: {head_pan: 0.0098, head_tilt: -0.1585, l_shoulder_pitch: -0.0213, l_shoulder_roll: 0.137, l_elbow: 0.2757, r_shoulder_pitch: -0.0248, r_shoulder_roll: -0.1512, r_elbow: 0.3075, l_hip_yaw: -0.0361,
    l_hip_roll: -0.0629, l_hip_pitch: 0.1941, l_knee: 0.6831, l_ankle_pitch: 0.4511, l_ankle_roll: 0.0459, r_hip_yaw: -0.0389, r_hip_roll: 0.0109, r_hip_pitch: 0.3093, r_knee: 0.7467, r_ankle_pitch: 0.3996,
    r_ankle_roll: -0.028}
- beat: 3.875
  pose: {head_pan: 0.0104, head_tilt: -0.1588, l_shoulder_pitch: -0.016, l_shoulder_roll: 0.135, l_elbow: 0.2712, r_shoulder_pitch: -0.0232, r_shoulder_roll: -0.1493, r_elbow: 0.3016, l_hip_yaw: -0.0343,
    l_hip_roll: -0.0647, l_hip_pitch: 0.1938, l_knee: 0.6817, l_ankle_pitch: 0.4504, l_ankle_roll: 0.0465, r_hip_yaw: -0.0371, r_hip_roll: 0.0092, r_hip_pitch: 0.3109, r_knee: 0.7481, r_ankle_pitch: 0.3997,
    r_ankle_roll: -0.0275}
- beat: 4
  pose: {head_pan: 0.0109, head_tilt: -0.1584, l_shoulder_pitch: -0.0108, l_shoulder_roll: 0.1335, l_elbow: 0.2663, r_shoulder_pitch: -0.0235, r_shoulder_roll: -0.149, r_elbow: 0.3022, l_hip_yaw: -0.0317,
    l_hip_roll: -0.0661, l_hip_pitch: 0.1936, l_knee: 0.6805, l_ankle_pitch: 0.4498, l_ankle_roll: 0.0469, r_hip_yaw: -0.0344, r_hip_roll: 0.0078, r_hip_pitch: 0.3129, r_knee: 0.7492, r_ankle_pitch: 0.3994,
    r_ankle_roll: -0.027}
- beat: 4.125
  pose: {head_pan: 0.0114, head_tilt: -0.1575, l_shoulder_pitch: -0.0052, l_shoulder_roll: 0.1312, l_elbow: 0.2602, r_shoulder_pitch: -0.0239, r_shoulder_roll: -0.15, r_elbow: 0.3064, l_hip_yaw: -0.0285,
    l_hip_roll: -0.0671, l_hip_pitch: 0.1938, l_knee: 0.6794, l_ankle_pitch: 0.4493, l_ankle_roll: 0.0473, r_hip_yaw: -0.0312, r_hip_roll: 0.0068, r_hip_pitch: 0.3151, r_knee: 0.7499, r_ankle_pitch: 0.3987,
    r_ankle_roll: -0.0267}
- beat: 4.25
  pose: {head_pan: 0.0116, head_tilt: -0.1565, l_shoulder_pitch: 0.0007, l_shoulder_roll: 0.1281, l_elbow: 0.2542, r_shoulder_pitch: -0.0232, r_shoulder_roll: -0.1516, r_elbow: 0.3101, l_hip_yaw: -0.0254,
    l_hip_roll: -0.0678, l_hip_pitch: 0.1944, l_knee: 0.6785, l_ankle_pitch: 0.4487, l_ankle_roll: 0.0476, r_hip_yaw: -0.028, r_hip_roll: 0.0061, r_hip_pitch: 0.3174, r_knee: 0.7503, r_ankle_pitch: 0.3976,
    r_ankle_roll: -0.0264}
- beat: 4.375
  pose: {head_pan: 0.0116, head_tilt: -0.1561, l_shoulder_pitch: 0.0056, l_shoulder_roll: 0.1257, l_elbow: 0.2502, r_shoulder_pitch: -0.0227, r_shoulder_roll: -0.1544, r_elbow: 0.3132, l_hip_yaw: -0.0224,
    l_hip_roll: -0.0684, l_hip_pitch: 0.1949, l_knee: 0.6777, l_ankle_pitch: 0.4483, l_ankle_roll: 0.0479, r_hip_yaw: -0.025, r_hip_roll: 0.0056, r_hip_pitch: 0.3195, r_knee: 0.7506, r_ankle_pitch: 0.3967,
    r_ankle_roll: -0.0261}
- beat: 4.5
  pose: {head_pan: 0.0114, head_tilt: -0.1566, l_shoulder_pitch: 0.008, l_shoulder_roll: 0.1254, l_elbow: 0.2495, r_shoulder_pitch: -0.0247, r_shoulder_roll: -0.1588, r_elbow: 0.3189, l_hip_yaw: -0.0192,
    l_hip_roll: -0.0688, l_hip_pitch: 0.1947, l_knee: 0.6771, l_ankle_pitch: 0.4483, l_ankle_roll: 0.0481, r_hip_yaw: -0.0217, r_hip_roll: 0.0052, r_hip_pitch: 0.321, r_knee: 0.751, r_ankle_pitch: 0.396,
    r_ankle_roll: -0.026}
- beat: 4.625
  pose: {head_pan: 0.0111, head_tilt: -0.1573, l_shoulder_pitch: 0.0073, l_shoulder_roll: 0.1276, l_elbow: 0.2518, r_shoulder_pitch: -0.0306, r_shoulder_roll: -0.1653, r_elbow: 0.331, l_hip_yaw: -0.0155,
    l_hip_roll: -0.0689, l_hip_pitch: 0.194, l_knee: 0.6767, l_ankle_pitch: 0.4488, l_ankle_roll: 0.0482, r_hip_yaw: -0.018, r_hip_roll: 0.0051, r_hip_pitch: 0.322, r_knee: 0.7513, r_ankle_pitch: 0.3955,
    r_ankle_roll: -0.0259}
- beat: 4.75
  pose: {head_pan: 0.0108, head_tilt: -0.1574, l_shoulder_pitch: 0.0051, l_shoulder_roll: 0.1303, l_elbow: 0.2545, r_shoulder_pitch: -0.0382, r_shoulder_roll: -0.1729, r_elbow: 0.3478, l_hip_yaw: -0.0118,
    l_hip_roll: -0.0691, l_hip_pitch: 0.1933, l_knee: 0.6762, l_ankle_pitch: 0.4492, l_ankle_roll: 0.0483, r_hip_yaw: -0.0142, r_hip_roll: 0.005, r_hip_pitch: 0.3231, r_knee: 0.7517, r_ankle_pitch: 0.3951,
    r_ankle_roll: -0.0258}
- beat: 4.875
  pose: {head_pan: 0.0104, head_tilt: -0.1568, l_shoulder_pitch: 0.0031, l_shoulder_roll: 0.1321, l_elbow: 0.2562, r_shoulder_pitch: -0.0443, r_shoulder_roll: -0.1802, r_elbow: 0.3638, l_hip_yaw: -0.0082,
    l_hip_roll: -0.0695, l_hip_pitch: 0.1927, l_knee: 0.6756, l_ankle_pitch: 0.4495, l_ankle_roll: 0.0485, r_hip_yaw: -0.0107, r_hip_roll: 0.0046, r_hip_pitch: 0.3243, r_knee: 0.7522, r_ankle_pitch: 0.3946,
    r_ankle_roll: -0.0256}
- beat: 5
  pose: {head_pan: 0.0098, head_tilt: -0.1563, l_shoulder_pitch: 0.0011, l_shoulder_roll: 0.1329, l_elbow: 0.2571, r_shoulder_pitch: -0.0474, r_shoulder_roll: -0.1859, r_elbow: 0.3752, l_hip_yaw: -0.0046,
    l_hip_roll: -0.07, l_hip_pitch: 0.1919, l_knee: 0.6749, l_ankle_pitch: 0.4498, l_ankle_roll: 0.0488, r_hip_yaw: -0.0071, r_hip_roll: 0.004, r_hip_pitch: 0.3254, r_knee: 0.7529, r_ankle_pitch: 0.3943,
    r_ankle_roll: -0.0253}
- beat: 5.125
  pose: {head_pan: 0.009, head_tilt: -0.1562, l_shoulder_pitch: -0.0014, l_shoulder_roll: 0.1337, l_elbow: 0.2587, r_shoulder_pitch: -0.0472, r_shoulder_roll: -0.19, r_elbow: 0.3818, l_hip_yaw: -0.0007,
    l_hip_roll: -0.0707, l_hip_pitch: 0.1908, l_knee: 0.6742, l_ankle_pitch: 0.4501, l_ankle_roll: 0.049, r_hip_yaw: -0.0031, r_hip_roll: 0.0033, r_hip_pitch: 0.3265, r_knee: 0.7538, r_ankle_pitch: 0.3941,
    r_ankle_roll: -0.025}
- beat: 5.25
  pose: {head_pan: 0.0084, head_tilt: -0.1559, l_shoulder_pitch: -0.0038, l_shoulder_roll: 0.1353, l_elbow: 0.2612, r_shoulder_pitch: -0.0452, r_shoulder_roll: -0.1937, r_elbow: 0.387, l_hip_yaw: 0.0035,
    l_hip_roll: -0.0717, l_hip_pitch: 0.1895, l_knee: 0.6732, l_ankle_pitch: 0.4504, l_ankle_roll: 0.0494, r_hip_yaw: 0.001, r_hip_roll: 0.0023, r_hip_pitch: 0.3278, r_knee: 0.755, r_ankle_pitch: 0.394,
    r_ankle_roll: -0.0247}
- beat: 5.375
  pose: {head_pan: 0.0079, head_tilt: -0.155, l_shoulder_pitch: -0.0057, l_shoulder_roll: 0.1371, l_elbow: 0.2636, r_shoulder_pitch: -0.0423, r_shoulder_roll: -0.1974, r_elbow: 0.3915, l_hip_yaw: 0.0072,
    l_hip_roll: -0.073, l_hip_pitch: 0.1881, l_knee: 0.6722, l_ankle_pitch: 0.4505, l_ankle_roll: 0.0498, r_hip_yaw: 0.0048, r_hip_roll: 0.0011, r_hip_pitch: 0.3289, r_knee: 0.7564, r_ankle_pitch: 0.394,
    r_ankle_roll: -0.0243}
- beat: 5.5
  pose: {head_pan: 0.0073, head_tilt: -0.1533, l_shoulder_pitch: -0.0077, l_shoulder_roll: 0.138, l_elbow: 0.2649, r_shoulder_pitch: -0.0391, r_shoulder_roll: -0.2008, r_elbow: 0.3942, l_hip_yaw: 0.0104,
    l_hip_roll: -0.0743, l_hip_pitch: 0.1864, l_knee: 0.6713, l_ankle_pitch: 0.4508, l_ankle_roll: 0.0502, r_hip_yaw: 0.0079, r_hip_roll: -0.0003, r_hip_pitch: 0.3295, r_knee: 0.758, r_ankle_pitch: 0.3944,
    r_ankle_roll: -0.0238}
- beat: 5.625
  pose: {head_pan: 0.0067, head_tilt: -0.1504, l_shoulder_pitch: -0.0107, l_shoulder_roll: 0.1378, l_elbow: 0.2648, r_shoulder_pitch: -0.0354, r_shoulder_roll: -0.203, r_elbow: 0.3937, l_hip_yaw: 0.0134,
    l_hip_roll: -0.0754, l_hip_pitch: 0.1847, l_knee: 0.6704, l_ankle_pitch: 0.4511, l_ankle_roll: 0.0506, r_hip_yaw: 0.0108, r_hip_roll: -0.0014, r_hip_pitch: 0.33, r_knee: 0.7594, r_ankle_pitch: 0.3949,
    r_ankle_roll: -0.0234}
- beat: 5.75
  pose: {head_pan: 0.0063, head_tilt: -0.1461, l_shoulder_pitch: -0.0134, l_shoulder_roll: 0.1379, l_elbow: 0.2646, r_shoulder_pitch: -0.0306, r_shoulder_roll: -0.204, r_elbow: 0.3911, l_hip_yaw: 0.0168,
    l_hip_roll: -0.0763, l_hip_pitch: 0.1835, l_knee: 0.6696, l_ankle_pitch: 0.4513, l_ankle_roll: 0.0509, r_hip_yaw: 0.0142, r_hip_roll: -0.0023, r_hip_pitch: 0.3309, r_knee: 0.7605, r_ankle_pitch: 0.3949,
    r_ankle_roll: -0.0231}
- beat: 5.875
  pose: {head_pan: 0.0059, head_tilt: -0.141, l_shoulder_pitch: -0.0143, l_shoulder_roll: 0.139, l_elbow: 0.2668, r_shoulder_pitch: -0.0254, r_shoulder_roll: -0.2043, r_elbow: 0.3874, l_hip_yaw: 0.0202,
    l_hip_roll: -0.077, l_hip_pitch: 0.1828, l_knee: 0.6688, l_ankle_pitch: 0.4514, l_ankle_roll: 0.051, r_hip_yaw: 0.0177, r_hip_roll: -0.0031, r_hip_pitch: 0.3323, r_knee: 0.7614, r_ankle_pitch: 0.3945,
    r_ankle_roll: -0.0229}
- beat: 6
  pose: {head_pan: 0.0052, head_tilt: -0.1357, l_shoulder_pitch: -0.0146, l_shoulder_roll: 0.1408, l_elbow: 0.2738, r_shoulder_pitch: -0.0204, r_shoulder_roll: -0.2038, r_elbow: 0.3835, l_hip_yaw: 0.0233,
    l_hip_roll: -0.0774, l_hip_pitch: 0.1826, l_knee: 0.6683, l_ankle_pitch: 0.4513, l_ankle_roll: 0.0511, r_hip_yaw: 0.0207, r_hip_roll: -0.0034, r_hip_pitch: 0.3337, r_knee: 0.7618, r_ankle_pitch: 0.3939,
    r_ankle_roll: -0.0229}
- beat: 6.125
  pose: {head_pan: 0.0042, head_tilt: -0.1312, l_shoulder_pitch: -0.0161, l_shoulder_roll: 0.1428, l_elbow: 0.2847, r_shoulder_pitch: -0.0158, r_shoulder_roll: -0.2024, r_elbow: 0.3797, l_hip_yaw: 0.0261,
    l_hip_roll: -0.0771, l_hip_pitch: 0.1825, l_knee: 0.6681, l_ankle_pitch: 0.4515, l_ankle_roll: 0.0509, r_hip_yaw: 0.0236, r_hip_roll: -0.0032, r_hip_pitch: 0.3348, r_knee: 0.7619, r_ankle_pitch: 0.3932,
    r_ankle_roll: -0.023}
- beat: 6.25
  pose: {head_pan: 0.0032, head_tilt: -0.1276, l_shoulder_pitch: -0.0185, l_shoulder_roll: 0.1453, l_elbow: 0.2953, r_shoulder_pitch: -0.0109, r_shoulder_roll: -0.2005, r_elbow: 0.3762, l_hip_yaw: 0.0294,
    l_hip_roll: -0.0762, l_hip_pitch: 0.1825, l_knee: 0.6682, l_ankle_pitch: 0.452, l_ankle_roll: 0.0505, r_hip_yaw: 0.0269, r_hip_roll: -0.0024, r_hip_pitch: 0.3356, r_knee: 0.7615, r_ankle_pitch: 0.3921,
    r_ankle_roll: -0.0234}
- beat: 6.375
  pose: {head_pan: 0.0023, head_tilt: -0.125, l_shoulder_pitch: -0.02, l_shoulder_roll: 0.1482, l_elbow: 0.3041, r_shoulder_pitch: -0.0057, r_shoulder_roll: -0.1984, r_elbow: 0.3729, l_hip_yaw: 0.0332,
    l_hip_roll: -0.075, l_hip_pitch: 0.1823, l_knee: 0.6686, l_ankle_pitch: 0.4526, l_ankle_roll: 0.0499, r_hip_yaw: 0.0307, r_hip_roll: -0.0011, r_hip_pitch: 0.3364, r_knee: 0.7608, r_ankle_pitch: 0.3909,
    r_ankle_roll: -0.0239}
- beat: 6.5
  pose: {head_pan: 0.0014, head_tilt: -0.1233, l_shoulder_pitch: -0.02, l_shoulder_roll: 0.151, l_elbow: 0.3122, r_shoulder_pitch: -0.0009, r_shoulder_roll: -0.1965, r_elbow: 0.3697, l_hip_yaw: 0.0367,
    l_hip_roll: -0.0737, l_hip_pitch: 0.182, l_knee: 0.6691, l_ankle_pitch: 0.4533, l_ankle_roll: 0.0494, r_hip_yaw: 0.0342, r_hip_roll: 0.0001, r_hip_pitch: 0.3369, r_knee: 0.7603, r_ankle_pitch: 0.3898,
    r_ankle_roll: -0.0244}
- beat: 6.625
  pose: {head_pan: 0.0009, head_tilt: -0.1221, l_shoulder_pitch: -0.0194, l_shoulder_roll: 0.1528, l_elbow: 0.3199, r_shoulder_pitch: 0.0028, r_shoulder_roll: -0.1948, r_elbow: 0.3669, l_hip_yaw: 0.0394,
    l_hip_roll: -0.0727, l_hip_pitch: 0.1816, l_knee: 0.6695, l_ankle_pitch: 0.454, l_ankle_roll: 0.049, r_hip_yaw: 0.0369, r_hip_roll: 0.0011, r_hip_pitch: 0.337, r_knee: 0.7599, r_ankle_pitch: 0.3891,
    r_ankle_roll: -0.0248}
- beat: 6.75
  pose: {head_pan: 0.0006, head_tilt: -0.121, l_shoulder_pitch: -0.019, l_shoulder_roll: 0.1534, l_elbow: 0.3251, r_shoulder_pitch: 0.0051, r_shoulder_roll: -0.1933, r_elbow: 0.3644, l_hip_yaw: 0.0414,
    l_hip_roll: -0.072, l_hip_pitch: 0.181, l_knee: 0.6698, l_ankle_pitch: 0.4545, l_ankle_roll: 0.0487, r_hip_yaw: 0.0388, r_hip_roll: 0.0017, r_hip_pitch: 0.3369, r_knee: 0.7598, r_ankle_pitch: 0.3887,
    r_ankle_roll: -0.0251}
- beat: 6.875
  pose: {head_pan: 0.0006, head_tilt: -0.1199, l_shoulder_pitch: -0.0185, l_shoulder_roll: 0.1531, l_elbow: 0.3274, r_shoulder_pitch: 0.0059, r_shoulder_roll: -0.1919, r_elbow: 0.3627, l_hip_yaw: 0.0425,
    l_hip_roll: -0.0715, l_hip_pitch: 0.1805, l_knee: 0.6701, l_ankle_pitch: 0.455, l_ankle_roll: 0.0485, r_hip_yaw: 0.0399, r_hip_roll: 0.0022, r_hip_pitch: 0.3366, r_knee: 0.7597, r_ankle_pitch: 0.3886,
    r_ankle_roll: -0.0253}
- beat: 7
  pose: {head_pan: 0.0007, head_tilt: -0.1187, l_shoulder_pitch: -0.0181, l_shoulder_roll: 0.1522, l_elbow: 0.3279, r_shoulder_pitch: 0.0053, r_shoulder_roll: -0.1907, r_elbow: 0.3618, l_hip_yaw: 0.0429,
    l_hip_roll: -0.0712, l_hip_pitch: 0.1798, l_knee: 0.6704, l_ankle_pitch: 0.4555, l_ankle_roll: 0.0484, r_hip_yaw: 0.0404, r_hip_roll: 0.0026, r_hip_pitch: 0.336, r_knee: 0.7597, r_ankle_pitch: 0.3887,
    r_ankle_roll: -0.0254}
- beat: 7.125
  pose: {head_pan: 0.0009, head_tilt: -0.1173, l_shoulder_pitch: -0.0186, l_shoulder_roll: 0.1513, l_elbow: 0.3279, r_shoulder_pitch: 0.003, r_shoulder_roll: -0.189, r_elbow: 0.3618, l_hip_yaw: 0.0432,
    l_hip_roll: -0.0708, l_hip_pitch: 0.179, l_knee: 0.6706, l_ankle_pitch: 0.456, l_ankle_roll: 0.0483, r_hip_yaw: 0.0406, r_hip_roll: 0.0029, r_hip_pitch: 0.3352, r_knee: 0.7598, r_ankle_pitch: 0.3891,
    r_ankle_roll: -0.0255}
- beat: 7.25
  pose: {head_pan: 0.0011, head_tilt: -0.1161, l_shoulder_pitch: -0.0202, l_shoulder_roll: 0.1502, l_elbow: 0.3277, r_shoulder_pitch: -0.001, r_shoulder_roll: -0.1869, r_elbow: 0.3631, l_hip_yaw: 0.0433,
    l_hip_roll: -0.0706, l_hip_pitch: 0.1783, l_knee: 0.6707, l_ankle_pitch: 0.4564, l_ankle_roll: 0.0482, r_hip_yaw: 0.0406, r_hip_roll: 0.0032, r_hip_pitch: 0.3345, r_knee: 0.7599, r_ankle_pitch: 0.3895,
    r_ankle_roll: -0.0256}
- beat: 7.375
  pose: {head_pan: 0.0013, head_tilt: -0.1152, l_shoulder_pitch: -0.0215, l_shoulder_roll: 0.1487, l_elbow: 0.3253, r_shoulder_pitch: -0.0059, r_shoulder_roll: -0.1854, r_elbow: 0.3647, l_hip_yaw: 0.0428,
    l_hip_roll: -0.0707, l_hip_pitch: 0.1775, l_knee: 0.6708, l_ankle_pitch: 0.4568, l_ankle_roll: 0.0482, r_hip_yaw: 0.0401, r_hip_roll: 0.0031, r_hip_pitch: 0.3336, r_knee: 0.7602, r_ankle_pitch: 0.3902,
    r_ankle_roll: -0.0256}
- beat: 7.5
  pose: {head_pan: 0.0015, head_tilt: -0.1151, l_shoulder_pitch: -0.021, l_shoulder_roll: 0.1469, l_elbow: 0.3185, r_shoulder_pitch: -0.0105, r_shoulder_roll: -0.1849, r_elbow: 0.3651, l_hip_yaw: 0.0414,
    l_hip_roll: -0.071, l_hip_pitch: 0.1767, l_knee: 0.6708, l_ankle_pitch: 0.457, l_ankle_roll: 0.0483, r_hip_yaw: 0.0387, r_hip_roll: 0.0028, r_hip_pitch: 0.3325, r_knee: 0.7607, r_ankle_pitch: 0.3912,
    r_ankle_roll: -0.0255}
- beat: 7.625
  pose: {head_pan: 0.0018, head_tilt: -0.1157, l_shoulder_pitch: -0.0186, l_shoulder_roll: 0.1451, l_elbow: 0.3074, r_shoulder_pitch: -0.0146, r_shoulder_roll: -0.1849, r_elbow: 0.3642, l_hip_yaw: 0.0394,
    l_hip_roll: -0.0714, l_hip_pitch: 0.1759, l_knee: 0.6709, l_ankle_pitch: 0.4572, l_ankle_roll: 0.0485, r_hip_yaw: 0.0366, r_hip_roll: 0.0024, r_hip_pitch: 0.3311, r_knee: 0.7611, r_ankle_pitch: 0.3923,
    r_ankle_roll: -0.0254}
- beat: 7.75
  pose: {head_pan: 0.0023, head_tilt: -0.1165, l_shoulder_pitch: -0.0165, l_shoulder_roll: 0.1431, l_elbow: 0.295, r_shoulder_pitch: -0.02, r_shoulder_roll: -0.1846, r_elbow: 0.3642, l_hip_yaw: 0.0369,
    l_hip_roll: -0.0716, l_hip_pitch: 0.1751, l_knee: 0.6712, l_ankle_pitch: 0.4574, l_ankle_roll: 0.0487, r_hip_yaw: 0.034, r_hip_roll: 0.0023, r_hip_pitch: 0.3294, r_knee: 0.7614, r_ankle_pitch: 0.3935,
    r_ankle_roll: -0.0253}
- beat: 7.875
  pose: {head_pan: 0.0029, head_tilt: -0.1173, l_shoulder_pitch: -0.0153, l_shoulder_roll: 0.1409, l_elbow: 0.2816, r_shoulder_pitch: -0.0263, r_shoulder_roll: -0.1842, r_elbow: 0.3654, l_hip_yaw: 0.0339,
    l_hip_roll: -0.0717, l_hip_pitch: 0.1744, l_knee: 0.6715, l_ankle_pitch: 0.4577, l_ankle_roll: 0.0488, r_hip_yaw: 0.031, r_hip_roll: 0.0022, r_hip_pitch: 0.3276, r_knee: 0.7616, r_ankle_pitch: 0.3948,
    r_ankle_roll: -0.0252}
- beat: 8
  pose: {head_pan: 0.0035, head_tilt: -0.118, l_shoulder_pitch: -0.0143, l_shoulder_roll: 0.1393, l_elbow: 0.2672, r_shoulder_pitch: -0.032, r_shoulder_roll: -0.1837, r_elbow: 0.3665, l_hip_yaw: 0.031,
    l_hip_roll: -0.0718, l_hip_pitch: 0.1736, l_knee: 0.6719, l_ankle_pitch: 0.4581, l_ankle_roll: 0.0488, r_hip_yaw: 0.028, r_hip_roll: 0.0021, r_hip_pitch: 0.3256, r_knee: 0.7618, r_ankle_pitch: 0.3961,
    r_ankle_roll: -0.0252}
- beat: 8.125
  pose: {head_pan: 0.0042, head_tilt: -0.1184, l_shoulder_pitch: -0.0128, l_shoulder_roll: 0.1389, l_elbow: 0.254, r_shoulder_pitch: -0.0352, r_shoulder_roll: -0.1829, r_elbow: 0.3665, l_hip_yaw: 0.0285,
    l_hip_roll: -0.0715, l_hip_pitch: 0.173, l_knee: 0.6725, l_ankle_pitch: 0.4584, l_ankle_roll: 0.0487, r_hip_yaw: 0.0255, r_hip_roll: 0.0025, r_hip_pitch: 0.3238, r_knee: 0.7617, r_ankle_pitch: 0.397,
    r_ankle_roll: -0.0253}
- beat: 8.25
  pose: {head_pan: 0.0046, head_tilt: -0.1179, l_shoulder_pitch: -0.0117, l_shoulder_roll: 0.1388, l_elbow: 0.2438, r_shoulder_pitch: -0.036, r_shoulder_roll: -0.1814, r_elbow: 0.3661, l_hip_yaw: 0.0265,
    l_hip_roll: -0.0706, l_hip_pitch: 0.1732, l_knee: 0.6732, l_ankle_pitch: 0.4588, l_ankle_roll: 0.0485, r_hip_yaw: 0.0234, r_hip_roll: 0.0034, r_hip_pitch: 0.3224, r_knee: 0.761, r_ankle_pitch: 0.3973,
    r_ankle_roll: -0.0256}
- beat: 8.375
  pose: {head_pan: 0.0048, head_tilt: -0.1167, l_shoulder_pitch: -0.0113, l_shoulder_roll: 0.1382, l_elbow: 0.236, r_shoulder_pitch: -0.0351, r_shoulder_roll: -0.1798, r_elbow: 0.3659, l_hip_yaw: 0.0247,
    l_hip_roll: -0.0695, l_hip_pitch: 0.1742, l_knee: 0.674, l_ankle_pitch: 0.4587, l_ankle_roll: 0.0481, r_hip_yaw: 0.0216, r_hip_roll: 0.0045, r_hip_pitch: 0.3219, r_knee: 0.7598, r_ankle_pitch: 0.3969,
    r_ankle_roll: -0.026}
- beat: 8.5
  pose: {head_pan: 0.0047, head_tilt: -0.115, l_shoulder_pitch: -0.0112, l_shoulder_roll: 0.1372, l_elbow: 0.2304, r_shoulder_pitch: -0.033, r_shoulder_roll: -0.1788, r_elbow: 0.3659, l_hip_yaw: 0.023,
    l_hip_roll: -0.0688, l_hip_pitch: 0.1759, l_knee: 0.6745, l_ankle_pitch: 0.4583, l_ankle_roll: 0.0479, r_hip_yaw: 0.02, r_hip_roll: 0.0053, r_hip_pitch: 0.3223, r_knee: 0.7586, r_ankle_pitch: 0.3962,
    r_ankle_roll: -0.0262}
- beat: 8.625
  pose: {head_pan: 0.0046, head_tilt: -0.1138, l_shoulder_pitch: -0.0112, l_shoulder_roll: 0.1368, l_elbow: 0.2282, r_shoulder_pitch: -0.0312, r_shoulder_roll: -0.179, r_elbow: 0.367, l_hip_yaw: 0.0215,
    l_hip_roll: -0.0685, l_hip_pitch: 0.1777, l_knee: 0.6746, l_ankle_pitch: 0.4576, l_ankle_roll: 0.0478, r_hip_yaw: 0.0186, r_hip_roll: 0.0056, r_hip_pitch: 0.323, r_knee: 0.7577, r_ankle_pitch: 0.3955,
    r_ankle_roll: -0.0263}
- beat: 8.75
  pose: {head_pan: 0.0044, head_tilt: -0.1132, l_shoulder_pitch: -0.0113, l_shoulder_roll: 0.1365, l_elbow: 0.228, r_shoulder_pitch: -0.0306, r_shoulder_roll: -0.1801, r_elbow: 0.3698, l_hip_yaw: 0.0199,
    l_hip_roll: -0.0684, l_hip_pitch: 0.1791, l_knee: 0.6747, l_ankle_pitch: 0.457, l_ankle_roll: 0.0478, r_hip_yaw: 0.0171, r_hip_roll: 0.0057, r_hip_pitch: 0.3235, r_knee: 0.7571, r_ankle_pitch: 0.3951,
    r_ankle_roll: -0.0263}
- beat: 8.875
  pose: {head_pan: 0.004, head_tilt: -0.1133, l_shoulder_pitch: -0.0111, l_shoulder_roll: 0.1358, l_elbow: 0.2275, r_shoulder_pitch: -0.0314, r_shoulder_roll: -0.1812, r_elbow: 0.3733, l_hip_yaw: 0.0179,
    l_hip_roll: -0.0683, l_hip_pitch: 0.1802, l_knee: 0.6748, l_ankle_pitch: 0.4566, l_ankle_roll: 0.0479, r_hip_yaw: 0.015, r_hip_roll: 0.0058, r_hip_pitch: 0.3235, r_knee: 0.7565, r_ankle_pitch: 0.395,
    r_ankle_roll: -0.0262}
- beat: 9
  pose: {head_pan: 0.0036, head_tilt: -0.1136, l_shoulder_pitch: -0.0114, l_shoulder_roll: 0.1349, l_elbow: 0.2277, r_shoulder_pitch: -0.0332, r_shoulder_roll: -0.1818, r_elbow: 0.3765, l_hip_yaw: 0.0155,
    l_hip_roll: -0.0682, l_hip_pitch: 0.1809, l_knee: 0.6751, l_ankle_pitch: 0.4562, l_ankle_roll: 0.0479, r_hip_yaw: 0.0127, r_hip_roll: 0.0058, r_hip_pitch: 0.3231, r_knee: 0.7561, r_ankle_pitch: 0.3952,
    r_ankle_roll: -0.0262}
- beat: 9.125
  pose: {head_pan: 0.0035, head_tilt: -0.1141, l_shoulder_pitch: -0.0138, l_shoulder_roll: 0.1349, l_elbow: 0.2313, r_shoulder_pitch: -0.0356, r_shoulder_roll: -0.1818, r_elbow: 0.3786, l_hip_yaw: 0.0135,
    l_hip_roll: -0.0682, l_hip_pitch: 0.1811, l_knee: 0.6753, l_ankle_pitch: 0.4561, l_ankle_roll: 0.0479, r_hip_yaw: 0.0106, r_hip_roll: 0.0058, r_hip_pitch: 0.3224, r_knee: 0.756, r_ankle_pitch: 0.3956,
    r_ankle_roll: -0.0262}
- beat: 9.25
  pose: {head_pan: 0.0036, head_tilt: -0.1146, l_shoulder_pitch: -0.0178, l_shoulder_roll: 0.1359, l_elbow: 0.2373, r_shoulder_pitch: -0.038, r_shoulder_roll: -0.1815, r_elbow: 0.3797, l_hip_yaw: 0.0118,
    l_hip_roll: -0.0683, l_hip_pitch: 0.1809, l_knee: 0.6755, l_ankle_pitch: 0.4562, l_ankle_roll: 0.048, r_hip_yaw: 0.009, r_hip_roll: 0.0058, r_hip_pitch: 0.3216, r_knee: 0.756, r_ankle_pitch: 0.3962,
    r_ankle_roll: -0.0262}
- beat: 9.375
  pose: {head_pan: 0.0038, head_tilt: -0.1151, l_shoulder_pitch: -0.0212, l_shoulder_roll: 0.137, l_elbow: 0.2417, r_shoulder_pitch: -0.0401, r_shoulder_roll: -0.1811, r_elbow: 0.38, l_hip_yaw: 0.0104,
    l_hip_roll: -0.0684, l_hip_pitch: 0.1807, l_knee: 0.6755, l_ankle_pitch: 0.4562, l_ankle_roll: 0.048, r_hip_yaw: 0.0075, r_hip_roll: 0.0057, r_hip_pitch: 0.3208, r_knee: 0.7561, r_ankle_pitch: 0.3968,
    r_ankle_roll: -0.0262}
- beat: 9.5
  pose: {head_pan: 0.004, head_tilt: -0.1155, l_shoulder_pitch: -0.0226, l_shoulder_roll: 0.1377, l_elbow: 0.2434, r_shoulder_pitch: -0.0417, r_shoulder_roll: -0.1809, r_elbow: 0.3795, l_hip_yaw: 0.0091,
    l_hip_roll: -0.0686, l_hip_pitch: 0.1805, l_knee: 0.6756, l_ankle_pitch: 0.4562, l_ankle_roll: 0.048, r_hip_yaw: 0.0062, r_hip_roll: 0.0055, r_hip_pitch: 0.3201, r_knee: 0.7563, r_ankle_pitch: 0.3973,
    r_ankle_roll: -0.0261}
- beat: 9.625
  pose: {head_pan: 0.0041, head_tilt: -0.1158, l_shoulder_pitch: -0.0223, l_shoulder_roll: 0.138, l_elbow: 0.2438, r_shoulder_pitch: -0.0425, r_shoulder_roll: -0.1803, r_elbow: 0.3777, l_hip_yaw: 0.0082,
    l_hip_roll: -0.0688, l_hip_pitch: 0.1803, l_knee: 0.6756, l_ankle_pitch: 0.4562, l_ankle_roll: 0.0481, r_hip_yaw: 0.0053, r_hip_roll: 0.0053, r_hip_pitch: 0.3197, r_knee: 0.7564, r_ankle_pitch: 0.3977,
    r_ankle_roll: -0.0261}
- beat: 9.75
  pose: {head_pan: 0.0043, head_tilt: -0.116, l_shoulder_pitch: -0.0213, l_shoulder_roll: 0.1383, l_elbow: 0.2446, r_shoulder_pitch: -0.042, r_shoulder_roll: -0.1793, r_elbow: 0.3741, l_hip_yaw: 0.0078,
    l_hip_roll: -0.0689, l_hip_pitch: 0.1802, l_knee: 0.6756, l_ankle_pitch: 0.4561, l_ankle_roll: 0.0481, r_hip_yaw: 0.0049, r_hip_roll: 0.0052, r_hip_pitch: 0.3196, r_knee: 0.7566, r_ankle_pitch: 0.3979,
    r_ankle_roll: -0.0261}
- beat: 9.875
  pose: {head_pan: 0.0044, head_tilt: -0.1161, l_shoulder_pitch: -0.0201, l_shoulder_roll: 0.1386, l_elbow: 0.2455, r_shoulder_pitch: -0.0407, r_shoulder_roll: -0.1779, r_elbow: 0.369, l_hip_yaw: 0.0079,
    l_hip_roll: -0.069, l_hip_pitch: 0.1802, l_knee: 0.6755, l_ankle_pitch: 0.4561, l_ankle_roll: 0.0481, r_hip_yaw: 0.005, r_hip_roll: 0.0051, r_hip_pitch: 0.3197, r_knee: 0.7567, r_ankle_pitch: 0.3979,
    r_ankle_roll: -0.0261}
- beat: 10
  pose: {head_pan: 0.0047, head_tilt: -0.1164, l_shoulder_pitch: -0.0191, l_shoulder_roll: 0.1387, l_elbow: 0.2466, r_shoulder_pitch: -0.039, r_shoulder_roll: -0.1765, r_elbow: 0.3637, l_hip_yaw: 0.0084,
    l_hip_roll: -0.0691, l_hip_pitch: 0.18, l_knee: 0.6754, l_ankle_pitch: 0.456, l_ankle_roll: 0.0481, r_hip_yaw: 0.0054, r_hip_roll: 0.005, r_hip_pitch: 0.3198, r_knee: 0.7569, r_ankle_pitch: 0.3979,
    r_ankle_roll: -0.0261}
- beat: 10.125
  pose: {head_pan: 0.0053, head_tilt: -0.1169, l_shoulder_pitch: -0.0182, l_shoulder_roll: 0.1384, l_elbow: 0.2481, r_shoulder_pitch: -0.0379, r_shoulder_roll: -0.1754, r_elbow: 0.3593, l_hip_yaw: 0.0088,
    l_hip_roll: -0.0693, l_hip_pitch: 0.1798, l_knee: 0.6752, l_ankle_pitch: 0.456, l_ankle_roll: 0.0481, r_hip_yaw: 0.0058, r_hip_roll: 0.0048, r_hip_pitch: 0.3199, r_knee: 0.7571, r_ankle_pitch: 0.3979,
    r_ankle_roll: -0.026}
- beat: 10.25
  pose: {head_pan: 0.006, head_tilt: -0.1173, l_shoulder_pitch: -0.0167, l_shoulder_roll: 0.1379, l_elbow: 0.25, r_shoulder_pitch: -0.0377, r_shoulder_roll: -0.1748, r_elbow: 0.3563, l_hip_yaw: 0.0088,
    l_hip_roll: -0.0697, l_hip_pitch: 0.1794, l_knee: 0.675, l_ankle_pitch: 0.456, l_ankle_roll: 0.0483, r_hip_yaw: 0.0059, r_hip_roll: 0.0044, r_hip_pitch: 0.3199, r_knee: 0.7575, r_ankle_pitch: 0.3982,
    r_ankle_roll: -0.0259}
- beat: 10.375
  pose: {head_pan: 0.0068, head_tilt: -0.1175, l_shoulder_pitch: -0.0147, l_shoulder_roll: 0.1373, l_elbow: 0.252, r_shoulder_pitch: -0.0384, r_shoulder_roll: -0.1747, r_elbow: 0.3544, l_hip_yaw: 0.0084,
    l_hip_roll: -0.0703, l_hip_pitch: 0.1791, l_knee: 0.6748, l_ankle_pitch: 0.4558, l_ankle_roll: 0.0485, r_hip_yaw: 0.0055, r_hip_roll: 0.0038, r_hip_pitch: 0.3197, r_knee: 0.758, r_ankle_pitch: 0.3985,
    r_ankle_roll: -0.0257}
- beat: 10.5
  pose: {head_pan: 0.0078, head_tilt: -0.1174, l_shoulder_pitch: -0.0128, l_shoulder_roll: 0.1365, l_elbow: 0.2543, r_shoulder_pitch: -0.0396, r_shoulder_roll: -0.1748, r_elbow: 0.354, l_hip_yaw: 0.0077,
    l_hip_roll: -0.0711, l_hip_pitch: 0.1788, l_knee: 0.6745, l_ankle_pitch: 0.4556, l_ankle_roll: 0.0487, r_hip_yaw: 0.0047, r_hip_roll: 0.003, r_hip_pitch: 0.3195, r_knee: 0.7586, r_ankle_pitch: 0.399,
    r_ankle_roll: -0.0254}
- beat: 10.625
  pose: {head_pan: 0.0089, head_tilt: -0.1172, l_shoulder_pitch: -0.0113, l_shoulder_roll: 0.1358, l_elbow: 0.2566, r_shoulder_pitch: -0.0413, r_shoulder_roll: -0.1752, r_elbow: 0.3552, l_hip_yaw: 0.0066,
    l_hip_roll: -0.0718, l_hip_pitch: 0.1786, l_knee: 0.6742, l_ankle_pitch: 0.4553, l_ankle_roll: 0.049, r_hip_yaw: 0.0036, r_hip_roll: 0.0023, r_hip_pitch: 0.3194, r_knee: 0.7591, r_ankle_pitch: 0.3996,
    r_ankle_roll: -0.0251}
- beat: 10.75
  pose: {head_pan: 0.0099, head_tilt: -0.117, l_shoulder_pitch: -0.0093, l_shoulder_roll: 0.1354, l_elbow: 0.2582, r_shoulder_pitch: -0.043, r_shoulder_roll: -0.1757, r_elbow: 0.3566, l_hip_yaw: 0.0049,
    l_hip_roll: -0.0725, l_hip_pitch: 0.1787, l_knee: 0.674, l_ankle_pitch: 0.4549, l_ankle_roll: 0.0492, r_hip_yaw: 0.0019, r_hip_roll: 0.0016, r_hip_pitch: 0.3191, r_knee: 0.7594, r_ankle_pitch: 0.4001,
    r_ankle_roll: -0.0249}
- beat: 10.875
  pose: {head_pan: 0.0107, head_tilt: -0.1169, l_shoulder_pitch: -0.0064, l_shoulder_roll: 0.1354, l_elbow: 0.2588, r_shoulder_pitch: -0.0443, r_shoulder_roll: -0.1759, r_elbow: 0.3567, l_hip_yaw: 0.0025,
    l_hip_roll: -0.0732, l_hip_pitch: 0.179, l_knee: 0.6738, l_ankle_pitch: 0.4544, l_ankle_roll: 0.0495, r_hip_yaw: -0.0005, r_hip_roll: 0.0009, r_hip_pitch: 0.3187, r_knee: 0.7597, r_ankle_pitch: 0.4006,
    r_ankle_roll: -0.0246}
- beat: 11
  pose: {head_pan: 0.0113, head_tilt: -0.1168, l_shoulder_pitch: -0.003, l_shoulder_roll: 0.1357, l_elbow: 0.2588, r_shoulder_pitch: -0.0442, r_shoulder_roll: -0.1752, r_elbow: 0.3538, l_hip_yaw: -0.0005,
    l_hip_roll: -0.0738, l_hip_pitch: 0.1795, l_knee: 0.6737, l_ankle_pitch: 0.4537, l_ankle_roll: 0.0497, r_hip_yaw: -0.0035, r_hip_roll: 0.0002, r_hip_pitch: 0.3183, r_knee: 0.7599, r_ankle_pitch: 0.4012,
    r_ankle_roll: -0.0244}
- beat: 11.125
  pose: {head_pan: 0.0117, head_tilt: -0.1164, l_shoulder_pitch: -0.0001, l_shoulder_roll: 0.136, l_elbow: 0.2592, r_shoulder_pitch: -0.0421, r_shoulder_roll: -0.1731, r_elbow: 0.3468, l_hip_yaw: -0.0036,
    l_hip_roll: -0.0743, l_hip_pitch: 0.1804, l_knee: 0.6737, l_ankle_pitch: 0.4529, l_ankle_roll: 0.0498, r_hip_yaw: -0.0066, r_hip_roll: -0.0002, r_hip_pitch: 0.3181, r_knee: 0.7598, r_ankle_pitch: 0.4015,
    r_ankle_roll: -0.0243}
- beat: 11.25
  pose: {head_pan: 0.0118, head_tilt: -0.1157, l_shoulder_pitch: 0.0014, l_shoulder_roll: 0.1364, l_elbow: 0.2611, r_shoulder_pitch: -0.0387, r_shoulder_roll: -0.1701, r_elbow: 0.337, l_hip_yaw: -0.0066,
    l_hip_roll: -0.0745, l_hip_pitch: 0.1817, l_knee: 0.6737, l_ankle_pitch: 0.4521, l_ankle_roll: 0.0498, r_hip_yaw: -0.0095, r_hip_roll: -0.0005, r_hip_pitch: 0.3181, r_knee: 0.7595, r_ankle_pitch: 0.4016,
    r_ankle_roll: -0.0243}
- beat: 11.375
  pose: {head_pan: 0.0118, head_tilt: -0.115, l_shoulder_pitch: 0.0011, l_shoulder_roll: 0.1371, l_elbow: 0.2653, r_shoulder_pitch: -0.0355, r_shoulder_roll: -0.1672, r_elbow: 0.3276, l_hip_yaw: -0.0093,
    l_hip_roll: -0.0746, l_hip_pitch: 0.1829, l_knee: 0.6738, l_ankle_pitch: 0.4514, l_ankle_roll: 0.0498, r_hip_yaw: -0.0122, r_hip_roll: -0.0006, r_hip_pitch: 0.3181, r_knee: 0.7591, r_ankle_pitch: 0.4017,
    r_ankle_roll: -0.0243}
- beat: 11.5
  pose: {head_pan: 0.0119, head_tilt: -0.1144, l_shoulder_pitch: -0.0008, l_shoulder_roll: 0.138, l_elbow: 0.2713, r_shoulder_pitch: -0.0338, r_shoulder_roll: -0.165, r_elbow: 0.3216, l_hip_yaw: -0.0119,
    l_hip_roll: -0.0749, l_hip_pitch: 0.1839, l_knee: 0.6737, l_ankle_pitch: 0.4508, l_ankle_roll: 0.0498, r_hip_yaw: -0.0148, r_hip_roll: -0.0009, r_hip_pitch: 0.3182, r_knee: 0.7589, r_ankle_pitch: 0.4018,
    r_ankle_roll: -0.0242}
- beat: 11.625
  pose: {head_pan: 0.0122, head_tilt: -0.1139, l_shoulder_pitch: -0.003, l_shoulder_roll: 0.1386, l_elbow: 0.2771, r_shoulder_pitch: -0.0344, r_shoulder_roll: -0.1641, r_elbow: 0.3203, l_hip_yaw: -0.0142,
    l_hip_roll: -0.0754, l_hip_pitch: 0.1847, l_knee: 0.6735, l_ankle_pitch: 0.4501, l_ankle_roll: 0.05, r_hip_yaw: -0.0171, r_hip_roll: -0.0014, r_hip_pitch: 0.3182, r_knee: 0.7589, r_ankle_pitch: 0.4021,
    r_ankle_roll: -0.0241}
- beat: 11.75
  pose: {head_pan: 0.0126, head_tilt: -0.1135, l_shoulder_pitch: -0.0047, l_shoulder_roll: 0.1387, l_elbow: 0.281, r_shoulder_pitch: -0.0362, r_shoulder_roll: -0.164, r_elbow: 0.3221, l_hip_yaw: -0.0164,
    l_hip_roll: -0.076, l_hip_pitch: 0.1855, l_knee: 0.6732, l_ankle_pitch: 0.4494, l_ankle_roll: 0.0502, r_hip_yaw: -0.0193, r_hip_roll: -0.002, r_hip_pitch: 0.3184, r_knee: 0.759, r_ankle_pitch: 0.4024,
    r_ankle_roll: -0.0238}
- beat: 11.875
  pose: {head_pan: 0.013, head_tilt: -0.1129, l_shoulder_pitch: -0.0059, l_shoulder_roll: 0.1383, l_elbow: 0.2827, r_shoulder_pitch: -0.0382, r_shoulder_roll: -0.1641, r_elbow: 0.3248, l_hip_yaw: -0.0182,
    l_hip_roll: -0.0766, l_hip_pitch: 0.1862, l_knee: 0.6728, l_ankle_pitch: 0.4488, l_ankle_roll: 0.0504, r_hip_yaw: -0.021, r_hip_roll: -0.0027, r_hip_pitch: 0.3187, r_knee: 0.7591, r_ankle_pitch: 0.4027,
    r_ankle_roll: -0.0236}
- beat: 12
  pose: {head_pan: 0.0132, head_tilt: -0.112, l_shoulder_pitch: -0.0068, l_shoulder_roll: 0.1374, l_elbow: 0.2827, r_shoulder_pitch: -0.0396, r_shoulder_roll: -0.1644, r_elbow: 0.3277, l_hip_yaw: -0.0193,
    l_hip_roll: -0.0771, l_hip_pitch: 0.1868, l_knee: 0.6725, l_ankle_pitch: 0.4483, l_ankle_roll: 0.0506, r_hip_yaw: -0.0221, r_hip_roll: -0.0031, r_hip_pitch: 0.3191, r_knee: 0.7591, r_ankle_pitch: 0.4028,
    r_ankle_roll: -0.0234}
- beat: 12.125
  pose: {head_pan: 0.0133, head_tilt: -0.111, l_shoulder_pitch: -0.0074, l_shoulder_roll: 0.1363, l_elbow: 0.2815, r_shoulder_pitch: -0.0404, r_shoulder_roll: -0.1645, r_elbow: 0.3303, l_hip_yaw: -0.0201,
    l_hip_roll: -0.0773, l_hip_pitch: 0.1875, l_knee: 0.6723, l_ankle_pitch: 0.4479, l_ankle_roll: 0.0507, r_hip_yaw: -0.0228, r_hip_roll: -0.0034, r_hip_pitch: 0.3196, r_knee: 0.7591, r_ankle_pitch: 0.4027,
    r_ankle_roll: -0.0233}
- beat: 12.25
  pose: {head_pan: 0.0133, head_tilt: -0.11, l_shoulder_pitch: -0.0077, l_shoulder_roll: 0.1352, l_elbow: 0.2801, r_shoulder_pitch: -0.0407, r_shoulder_roll: -0.1643, r_elbow: 0.3311, l_hip_yaw: -0.0206,
    l_hip_roll: -0.0775, l_hip_pitch: 0.1881, l_knee: 0.6722, l_ankle_pitch: 0.4475, l_ankle_roll: 0.0507, r_hip_yaw: -0.0233, r_hip_roll: -0.0036, r_hip_pitch: 0.32, r_knee: 0.7589, r_ankle_pitch: 0.4025,
    r_ankle_roll: -0.0232}
- beat: 12.375
  pose: {head_pan: 0.0133, head_tilt: -0.1094, l_shoulder_pitch: -0.0077, l_shoulder_roll: 0.1343, l_elbow: 0.279, r_shoulder_pitch: -0.0402, r_shoulder_roll: -0.1635, r_elbow: 0.3291, l_hip_yaw: -0.0212,
    l_hip_roll: -0.0776, l_hip_pitch: 0.1886, l_knee: 0.6721, l_ankle_pitch: 0.4473, l_ankle_roll: 0.0508, r_hip_yaw: -0.0238, r_hip_roll: -0.0037, r_hip_pitch: 0.3203, r_knee: 0.7588, r_ankle_pitch: 0.4024,
    r_ankle_roll: -0.0231}
- beat: 12.5
  pose: {head_pan: 0.0133, head_tilt: -0.1089, l_shoulder_pitch: -0.0078, l_shoulder_roll: 0.1335, l_elbow: 0.2784, r_shoulder_pitch: -0.0385, r_shoulder_roll: -0.1622, r_elbow: 0.3239, l_hip_yaw: -0.0216,
    l_hip_roll: -0.0776, l_hip_pitch: 0.189, l_knee: 0.672, l_ankle_pitch: 0.447, l_ankle_roll: 0.0508, r_hip_yaw: -0.0242, r_hip_roll: -0.0037, r_hip_pitch: 0.3206, r_knee: 0.7587, r_ankle_pitch: 0.4023,
    r_ankle_roll: -0.0231}
- beat: 12.625
  pose: {head_pan: 0.0134, head_tilt: -0.1084, l_shoulder_pitch: -0.0082, l_shoulder_roll: 0.1328, l_elbow: 0.2781, r_shoulder_pitch: -0.0356, r_shoulder_roll: -0.1605, r_elbow: 0.3159, l_hip_yaw: -0.0219,
    l_hip_roll: -0.0777, l_hip_pitch: 0.1893, l_knee: 0.6719, l_ankle_pitch: 0.4468, l_ankle_roll: 0.0508, r_hip_yaw: -0.0245, r_hip_roll: -0.0038, r_hip_pitch: 0.3208, r_knee: 0.7587, r_ankle_pitch: 0.4023,
    r_ankle_roll: -0.0231}
- beat: 12.75
  pose: {head_pan: 0.0134, head_tilt: -0.1077, l_shoulder_pitch: -0.0087, l_shoulder_roll: 0.1323, l_elbow: 0.2779, r_shoulder_pitch: -0.0322, r_shoulder_roll: -0.1584, r_elbow: 0.3066, l_hip_yaw: -0.0219,
    l_hip_roll: -0.0778, l_hip_pitch: 0.1895, l_knee: 0.6718, l_ankle_pitch: 0.4467, l_ankle_roll: 0.0508, r_hip_yaw: -0.0246, r_hip_roll: -0.0039, r_hip_pitch: 0.321, r_knee: 0.7587, r_ankle_pitch: 0.4022,
    r_ankle_roll: -0.0231}
- beat: 12.875
  pose: {head_pan: 0.0134, head_tilt: -0.1067, l_shoulder_pitch: -0.0097, l_shoulder_roll: 0.1321, l_elbow: 0.2779, r_shoulder_pitch: -0.0293, r_shoulder_roll: -0.1567, r_elbow: 0.298, l_hip_yaw: -0.0218,
    l_hip_roll: -0.0778, l_hip_pitch: 0.1896, l_knee: 0.6717, l_ankle_pitch: 0.4467, l_ankle_roll: 0.0508, r_hip_yaw: -0.0244, r_hip_roll: -0.0039, r_hip_pitch: 0.3212, r_knee: 0.7587, r_ankle_pitch: 0.4022,
    r_ankle_roll: -0.0232}
- beat: 13
  pose: {head_pan: 0.0133, head_tilt: -0.1055, l_shoulder_pitch: -0.011, l_shoulder_roll: 0.1322, l_elbow: 0.2782, r_shoulder_pitch: -0.028, r_shoulder_roll: -0.1559, r_elbow: 0.2926, l_hip_yaw: -0.0216,
    l_hip_roll: -0.0779, l_hip_pitch: 0.1895, l_knee: 0.6716, l_ankle_pitch: 0.4467, l_ankle_roll: 0.0508, r_hip_yaw: -0.0242, r_hip_roll: -0.004, r_hip_pitch: 0.3212, r_knee: 0.7588, r_ankle_pitch: 0.4022,
    r_ankle_roll: -0.0232}
- beat: 13.125
  pose: {head_pan: 0.0132, head_tilt: -0.1044, l_shoulder_pitch: -0.0125, l_shoulder_roll: 0.1325, l_elbow: 0.2788, r_shoulder_pitch: -0.0288, r_shoulder_roll: -0.1562, r_elbow: 0.2918, l_hip_yaw: -0.0215,
    l_hip_roll: -0.078, l_hip_pitch: 0.1891, l_knee: 0.6716, l_ankle_pitch: 0.4468, l_ankle_roll: 0.0508, r_hip_yaw: -0.0242, r_hip_roll: -0.0041, r_hip_pitch: 0.3211, r_knee: 0.759, r_ankle_pitch: 0.4025,
    r_ankle_roll: -0.0231}
- beat: 13.25
  pose: {head_pan: 0.013, head_tilt: -0.1035, l_shoulder_pitch: -0.0139, l_shoulder_roll: 0.1327, l_elbow: 0.2795, r_shoulder_pitch: -0.0311, r_shoulder_roll: -0.157, r_elbow: 0.2938, l_hip_yaw: -0.0215,
    l_hip_roll: -0.0781, l_hip_pitch: 0.1886, l_knee: 0.6715, l_ankle_pitch: 0.4471, l_ankle_roll: 0.0509, r_hip_yaw: -0.0241, r_hip_roll: -0.0042, r_hip_pitch: 0.3207, r_knee: 0.7592, r_ankle_pitch: 0.4028,
    r_ankle_roll: -0.0231}
- beat: 13.375
  pose: {head_pan: 0.0129, head_tilt: -0.1029, l_shoulder_pitch: -0.0153, l_shoulder_roll: 0.1327, l_elbow: 0.2802, r_shoulder_pitch: -0.0334, r_shoulder_roll: -0.1578, r_elbow: 0.296, l_hip_yaw: -0.0213,
    l_hip_roll: -0.0783, l_hip_pitch: 0.1879, l_knee: 0.6715, l_ankle_pitch: 0.4473, l_ankle_roll: 0.0509, r_hip_yaw: -0.024, r_hip_roll: -0.0044, r_hip_pitch: 0.3202, r_knee: 0.7596, r_ankle_pitch: 0.4033,
    r_ankle_roll: -0.023}
- beat: 13.5
  pose: {head_pan: 0.013, head_tilt: -0.1026, l_shoulder_pitch: -0.0166, l_shoulder_roll: 0.1327, l_elbow: 0.281, r_shoulder_pitch: -0.0344, r_shoulder_roll: -0.1584, r_elbow: 0.2962, l_hip_yaw: -0.0209,
    l_hip_roll: -0.0786, l_hip_pitch: 0.1871, l_knee: 0.6714, l_ankle_pitch: 0.4476, l_ankle_roll: 0.051, r_hip_yaw: -0.0236, r_hip_roll: -0.0047, r_hip_pitch: 0.3198, r_knee: 0.76, r_ankle_pitch: 0.4037,
    r_ankle_roll: -0.0229}
- beat: 13.625
  pose: {head_pan: 0.0131, head_tilt: -0.1026, l_shoulder_pitch: -0.0177, l_shoulder_roll: 0.1326, l_elbow: 0.2816, r_shoulder_pitch: -0.0336, r_shoulder_roll: -0.1587, r_elbow: 0.2932, l_hip_yaw: -0.0205,
    l_hip_roll: -0.079, l_hip_pitch: 0.1862, l_knee: 0.6713, l_ankle_pitch: 0.4479, l_ankle_roll: 0.0512, r_hip_yaw: -0.0233, r_hip_roll: -0.0051, r_hip_pitch: 0.3194, r_knee: 0.7606, r_ankle_pitch: 0.4042,
    r_ankle_roll: -0.0228}
- beat: 13.75
  pose: {head_pan: 0.0134, head_tilt: -0.1029, l_shoulder_pitch: -0.0186, l_shoulder_roll: 0.1325, l_elbow: 0.2821, r_shoulder_pitch: -0.0317, r_shoulder_roll: -0.1588, r_elbow: 0.2882, l_hip_yaw: -0.0201,
    l_hip_roll: -0.0795, l_hip_pitch: 0.1853, l_knee: 0.6711, l_ankle_pitch: 0.4481, l_ankle_roll: 0.0513, r_hip_yaw: -0.0229, r_hip_roll: -0.0056, r_hip_pitch: 0.3189, r_knee: 0.7612, r_ankle_pitch: 0.4047,
    r_ankle_roll: -0.0226}
- beat: 13.875
  pose: {head_pan: 0.0137, head_tilt: -0.1032, l_shoulder_pitch: -0.0194, l_shoulder_roll: 0.1321, l_elbow: 0.2825, r_shoulder_pitch: -0.0295, r_shoulder_roll: -0.1585, r_elbow: 0.2829, l_hip_yaw: -0.0197,
    l_hip_roll: -0.0799, l_hip_pitch: 0.1844, l_knee: 0.6709, l_ankle_pitch: 0.4483, l_ankle_roll: 0.0515, r_hip_yaw: -0.0226, r_hip_roll: -0.006, r_hip_pitch: 0.3185, r_knee: 0.7618, r_ankle_pitch: 0.4052,
    r_ankle_roll: -0.0225}
- beat: 14
  pose: {head_pan: 0.014, head_tilt: -0.1031, l_shoulder_pitch: -0.0198, l_shoulder_roll: 0.1316, l_elbow: 0.2829, r_shoulder_pitch: -0.0269, r_shoulder_roll: -0.1578, r_elbow: 0.2779, l_hip_yaw: -0.0194,
    l_hip_roll: -0.0802, l_hip_pitch: 0.1838, l_knee: 0.6708, l_ankle_pitch: 0.4484, l_ankle_roll: 0.0516, r_hip_yaw: -0.0222, r_hip_roll: -0.0063, r_hip_pitch: 0.3183, r_knee: 0.7622, r_ankle_pitch: 0.4054,
    r_ankle_roll: -0.0224}
- beat: 14.125
  pose: {head_pan: 0.0141, head_tilt: -0.1026, l_shoulder_pitch: -0.0195, l_shoulder_roll: 0.131, l_elbow: 0.2833, r_shoulder_pitch: -0.0238, r_shoulder_roll: -0.1567, r_elbow: 0.2735, l_hip_yaw: -0.0192,
    l_hip_roll: -0.0803, l_hip_pitch: 0.1836, l_knee: 0.6708, l_ankle_pitch: 0.4484, l_ankle_roll: 0.0516, r_hip_yaw: -0.0221, r_hip_roll: -0.0064, r_hip_pitch: 0.3183, r_knee: 0.7624, r_ankle_pitch: 0.4055,
    r_ankle_roll: -0.0223}
- beat: 14.25
  pose: {head_pan: 0.0143, head_tilt: -0.1017, l_shoulder_pitch: -0.0186, l_shoulder_roll: 0.1305, l_elbow: 0.2841, r_shoulder_pitch: -0.0209, r_shoulder_roll: -0.1558, r_elbow: 0.2698, l_hip_yaw: -0.0196,
    l_hip_roll: -0.0803, l_hip_pitch: 0.1837, l_knee: 0.6708, l_ankle_pitch: 0.4484, l_ankle_roll: 0.0516, r_hip_yaw: -0.0225, r_hip_roll: -0.0064, r_hip_pitch: 0.3182, r_knee: 0.7623, r_ankle_pitch: 0.4055,
    r_ankle_roll: -0.0223}
- beat: 14.375
  pose: {head_pan: 0.0144, head_tilt: -0.1012, l_shoulder_pitch: -0.0178, l_shoulder_roll: 0.1302, l_elbow: 0.2861, r_shoulder_pitch: -0.0193, r_shoulder_roll: -0.1551, r_elbow: 0.268, l_hip_yaw: -0.0208,
    l_hip_roll: -0.0801, l_hip_pitch: 0.1838, l_knee: 0.6712, l_ankle_pitch: 0.4484, l_ankle_roll: 0.0515, r_hip_yaw: -0.0237, r_hip_roll: -0.0062, r_hip_pitch: 0.3175, r_knee: 0.7621, r_ankle_pitch: 0.4056,
    r_ankle_roll: -0.0224}
- beat: 14.5
  pose: {head_pan: 0.0143, head_tilt: -0.1015, l_shoulder_pitch: -0.0175, l_shoulder_roll: 0.1304, l_elbow: 0.2901, r_shoulder_pitch: -0.0205, r_shoulder_roll: -0.1547, r_elbow: 0.2692, l_hip_yaw: -0.0235,
    l_hip_roll: -0.0796, l_hip_pitch: 0.1837, l_knee: 0.672, l_ankle_pitch: 0.4486, l_ankle_roll: 0.0514, r_hip_yaw: -0.0264, r_hip_roll: -0.0057, r_hip_pitch: 0.3159, r_knee: 0.7617, r_ankle_pitch: 0.4062,
    r_ankle_roll: -0.0226}
- beat: 14.625
  pose: {head_pan: 0.0139, head_tilt: -0.1034, l_shoulder_pitch: -0.0181, l_shoulder_roll: 0.1317, l_elbow: 0.2973, r_shoulder_pitch: -0.0251, r_shoulder_roll: -0.1548, r_elbow: 0.2738, l_hip_yaw: -0.0279,
    l_hip_roll: -0.0789, l_hip_pitch: 0.1832, l_knee: 0.6732, l_ankle_pitch: 0.449, l_ankle_roll: 0.0512, r_hip_yaw: -0.031, r_hip_roll: -0.0051, r_hip_pitch: 0.3129, r_knee: 0.7612, r_ankle_pitch: 0.4074,
    r_ankle_roll: -0.0227}
- beat: 14.75
  pose: {head_pan: 0.0134, head_tilt: -0.1066, l_shoulder_pitch: -0.0191, l_shoulder_roll: 0.1338, l_elbow: 0.3057, r_shoulder_pitch: -0.0315, r_shoulder_roll: -0.1554, r_elbow: 0.2795, l_hip_yaw: -0.0337,
    l_hip_roll: -0.0785, l_hip_pitch: 0.1825, l_knee: 0.6744, l_ankle_pitch: 0.4494, l_ankle_roll: 0.051, r_hip_yaw: -0.0369, r_hip_roll: -0.0048, r_hip_pitch: 0.3093, r_knee: 0.7608, r_ankle_pitch: 0.4091,
    r_ankle_roll: -0.0228}
- beat: 14.875
  pose: {head_pan: 0.0132, head_tilt: -0.1102, l_shoulder_pitch: -0.0197, l_shoulder_roll: 0.1361, l_elbow: 0.3117, r_shoulder_pitch: -0.0366, r_shoulder_roll: -0.1561, r_elbow: 0.2836, l_hip_yaw: -0.0398,
    l_hip_roll: -0.0784, l_hip_pitch: 0.182, l_knee: 0.6755, l_ankle_pitch: 0.4496, l_ankle_roll: 0.051, r_hip_yaw: -0.043, r_hip_roll: -0.0047, r_hip_pitch: 0.306, r_knee: 0.7605, r_ankle_pitch: 0.4107,
    r_ankle_roll: -0.0227}
- beat: 15
  pose: {head_pan: 0.0133, head_tilt: -0.1135, l_shoulder_pitch: -0.0205, l_shoulder_roll: 0.1376, l_elbow: 0.3137, r_shoulder_pitch: -0.0387, r_shoulder_roll: -0.1567, r_elbow: 0.2843, l_hip_yaw: -0.0452,
    l_hip_roll: -0.0785, l_hip_pitch: 0.1818, l_knee: 0.6763, l_ankle_pitch: 0.4495, l_ankle_roll: 0.051, r_hip_yaw: -0.0486, r_hip_roll: -0.0049, r_hip_pitch: 0.3033, r_knee: 0.7604, r_ankle_pitch: 0.4122,
    r_ankle_roll: -0.0226}
- beat: 15.125
  pose: {head_pan: 0.0136, head_tilt: -0.1168, l_shoulder_pitch: -0.0239, l_shoulder_roll: 0.1378, l_elbow: 0.3144, r_shoulder_pitch: -0.0379, r_shoulder_roll: -0.157, r_elbow: 0.2813, l_hip_yaw: -0.05,
    l_hip_roll: -0.0789, l_hip_pitch: 0.1815, l_knee: 0.6768, l_ankle_pitch: 0.4494, l_ankle_roll: 0.0512, r_hip_yaw: -0.0534, r_hip_roll: -0.0054, r_hip_pitch: 0.301, r_knee: 0.7605, r_ankle_pitch: 0.4137,
    r_ankle_roll: -0.0224}
- beat: 15.25
  pose: {head_pan: 0.0141, head_tilt: -0.1203, l_shoulder_pitch: -0.0302, l_shoulder_roll: 0.1377, l_elbow: 0.3184, r_shoulder_pitch: -0.0365, r_shoulder_roll: -0.1572, r_elbow: 0.2777, l_hip_yaw: -0.0546,
    l_hip_roll: -0.0797, l_hip_pitch: 0.1809, l_knee: 0.6771, l_ankle_pitch: 0.4493, l_ankle_roll: 0.0515, r_hip_yaw: -0.0581, r_hip_roll: -0.0063, r_hip_pitch: 0.2988, r_knee: 0.7608, r_ankle_pitch: 0.4153,
    r_ankle_roll: -0.022}
- beat: 15.375
  pose: {head_pan: 0.0145, head_tilt: -0.1238, l_shoulder_pitch: -0.0376, l_shoulder_roll: 0.1382, l_elbow: 0.3259, r_shoulder_pitch: -0.0357, r_shoulder_roll: -0.1575, r_elbow: 0.2764, l_hip_yaw: -0.0595,
    l_hip_roll: -0.0805, l_hip_pitch: 0.1807, l_knee: 0.6773, l_ankle_pitch: 0.449, l_ankle_roll: 0.0518, r_hip_yaw: -0.063, r_hip_roll: -0.0073, r_hip_pitch: 0.2968, r_knee: 0.7612, r_ankle_pitch: 0.4168,
    r_ankle_roll: -0.0216}
- beat: 15.5
  pose: {head_pan: 0.0149, head_tilt: -0.1268, l_shoulder_pitch: -0.0454, l_shoulder_roll: 0.139, l_elbow: 0.3358, r_shoulder_pitch: -0.0354, r_shoulder_roll: -0.1579, r_elbow: 0.2784, l_hip_yaw: -0.0646,
    l_hip_roll: -0.0814, l_hip_pitch: 0.1812, l_knee: 0.6774, l_ankle_pitch: 0.4483, l_ankle_roll: 0.052, r_hip_yaw: -0.0681, r_hip_roll: -0.0083, r_hip_pitch: 0.2955, r_knee: 0.7613, r_ankle_pitch: 0.418,
    r_ankle_roll: -0.0212}
- beat: 15.625
  pose: {head_pan: 0.0152, head_tilt: -0.1289, l_shoulder_pitch: -0.0537, l_shoulder_roll: 0.1391, l_elbow: 0.347, r_shoulder_pitch: -0.0356, r_shoulder_roll: -0.1587, r_elbow: 0.2822, l_hip_yaw: -0.0698,
    l_hip_roll: -0.0823, l_hip_pitch: 0.1823, l_knee: 0.6772, l_ankle_pitch: 0.4473, l_ankle_roll: 0.0524, r_hip_yaw: -0.0733, r_hip_roll: -0.0093, r_hip_pitch: 0.2949, r_knee: 0.7613, r_ankle_pitch: 0.419,
    r_ankle_roll: -0.0207}
- beat: 15.75
  pose: {head_pan: 0.0154, head_tilt: -0.1303, l_shoulder_pitch: -0.0623, l_shoulder_roll: 0.1383, l_elbow: 0.3572, r_shoulder_pitch: -0.0364, r_shoulder_roll: -0.16, r_elbow: 0.2856, l_hip_yaw: -0.0749,
    l_hip_roll: -0.0833, l_hip_pitch: 0.1835, l_knee: 0.677, l_ankle_pitch: 0.4462, l_ankle_roll: 0.0527, r_hip_yaw: -0.0784, r_hip_roll: -0.0105, r_hip_pitch: 0.2943, r_knee: 0.7613, r_ankle_pitch: 0.4199,
    r_ankle_roll: -0.0202}
- beat: 15.875
  pose: {head_pan: 0.0155, head_tilt: -0.1314, l_shoulder_pitch: -0.0703, l_shoulder_roll: 0.1372, l_elbow: 0.3641, r_shoulder_pitch: -0.0375, r_shoulder_roll: -0.1614, r_elbow: 0.2875, l_hip_yaw: -0.0794,
    l_hip_roll: -0.0843, l_hip_pitch: 0.1845, l_knee: 0.6768, l_ankle_pitch: 0.4453, l_ankle_roll: 0.0531, r_hip_yaw: -0.0828, r_hip_roll: -0.0116, r_hip_pitch: 0.2939, r_knee: 0.7613, r_ankle_pitch: 0.4207,
    r_ankle_roll: -0.0197}
- beat: 16
  pose: {head_pan: 0.0156, head_tilt: -0.132, l_shoulder_pitch: -0.0773, l_shoulder_roll: 0.1357, l_elbow: 0.3675, r_shoulder_pitch: -0.0378, r_shoulder_roll: -0.1626, r_elbow: 0.2874, l_hip_yaw: -0.083,
    l_hip_roll: -0.0851, l_hip_pitch: 0.1856, l_knee: 0.6765, l_ankle_pitch: 0.4445, l_ankle_roll: 0.0534, r_hip_yaw: -0.0863, r_hip_roll: -0.0125, r_hip_pitch: 0.2938, r_knee: 0.7614, r_ankle_pitch: 0.4213,
    r_ankle_roll: -0.0192}
