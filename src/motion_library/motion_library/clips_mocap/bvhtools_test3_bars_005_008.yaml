# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_005_008
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 5-8, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0045, head_tilt: -0.1522, l_shoulder_pitch: -0.0141, l_shoulder_roll: 0.153, l_elbow: 0.2285, r_shoulder_pitch: -0.0296, r_shoulder_roll: -0.1406, r_elbow: 0.3321, l_hip_yaw: 0.0235,
    l_hip_roll: -0.009, l_hip_pitch: 0.1879, l_knee: 0.7139, l_ankle_pitch: 0.4816, l_ankle_roll: 0.0276, r_hip_yaw: 0.0202, r_hip_roll: 0.0651, r_hip_pitch: 0.2956, r_knee: 0.717, r_ankle_pitch: 0.3769,
    r_ankle_roll: -0.0465}
- beat: 0.125
  pose: {head_pan: -0.0046, head_tilt: -0.152, l_shoulder_pitch: -0.0125, l_shoulder_roll: 0.1525, l_elbow: 0.2276, r_shoulder_pitch: -0.0301, r_shoulder_roll: -0.1409, r_elbow: 0.332, l_hip_yaw: 0.0232,
    l_hip_roll: -0.0092, l_hip_pitch: 0.1884, l_knee: 0.7138, l_ankle_pitch: 0.4813, l_ankle_roll: 0.0277, r_hip_yaw: 0.0199, r_hip_roll: 0.0649, r_hip_pitch: 0.296, r_knee: 0.7169, r_ankle_pitch: 0.3767,
    r_ankle_roll: -0.0464}
- beat: 0.25
  pose: {head_pan: -0.0048, head_tilt: -0.1517, l_shoulder_pitch: -0.0097, l_shoulder_roll: 0.1516, l_elbow: 0.2258, r_shoulder_pitch: -0.031, r_shoulder_roll: -0.1414, r_elbow: 0.3315, l_hip_yaw: 0.0224,
    l_hip_roll: -0.0095, l_hip_pitch: 0.1895, l_knee: 0.7136, l_ankle_pitch: 0.4807, l_ankle_roll: 0.0278, r_hip_yaw: 0.0192, r_hip_roll: 0.0645, r_hip_pitch: 0.2968, r_knee: 0.7167, r_ankle_pitch: 0.3764,
    r_ankle_roll: -0.0463}
- beat: 0.375
  pose: {head_pan: -0.005, head_tilt: -0.1512, l_shoulder_pitch: -0.0056, l_shoulder_roll: 0.1503, l_elbow: 0.2229, r_shoulder_pitch: -0.0323, r_shoulder_roll: -0.1424, r_elbow: 0.3302, l_hip_yaw: 0.0211,
    l_hip_roll: -0.0102, l_hip_pitch: 0.1912, l_knee: 0.7131, l_ankle_pitch: 0.4796, l_ankle_roll: 0.0281, r_hip_yaw: 0.018, r_hip_roll: 0.0639, r_hip_pitch: 0.2982, r_knee: 0.7164, r_ankle_pitch: 0.3759,
    r_ankle_roll: -0.046}
- beat: 0.5
  pose: {head_pan: -0.005, head_tilt: -0.1506, l_shoulder_pitch: -0.0049, l_shoulder_roll: 0.1494, l_elbow: 0.2216, r_shoulder_pitch: -0.0317, r_shoulder_roll: -0.1435, r_elbow: 0.3257, l_hip_yaw: 0.0207,
    l_hip_roll: -0.0111, l_hip_pitch: 0.1925, l_knee: 0.7123, l_ankle_pitch: 0.4786, l_ankle_roll: 0.0285, r_hip_yaw: 0.0177, r_hip_roll: 0.063, r_hip_pitch: 0.2997, r_knee: 0.7165, r_ankle_pitch: 0.3755,
    r_ankle_roll: -0.0457}
- beat: 0.625
  pose: {head_pan: -0.0045, head_tilt: -0.1494, l_shoulder_pitch: -0.0084, l_shoulder_roll: 0.149, l_elbow: 0.2243, r_shoulder_pitch: -0.0307, r_shoulder_roll: -0.1464, r_elbow: 0.3235, l_hip_yaw: 0.0209,
    l_hip_roll: -0.0128, l_hip_pitch: 0.1929, l_knee: 0.711, l_ankle_pitch: 0.4777, l_ankle_roll: 0.0291, r_hip_yaw: 0.0179, r_hip_roll: 0.0613, r_hip_pitch: 0.3011, r_knee: 0.7173, r_ankle_pitch: 0.3757,
    r_ankle_roll: -0.045}
- beat: 0.75
  pose: {head_pan: -0.0038, head_tilt: -0.1476, l_shoulder_pitch: -0.0115, l_shoulder_roll: 0.1489, l_elbow: 0.2289, r_shoulder_pitch: -0.033, r_shoulder_roll: -0.1503, r_elbow: 0.3281, l_hip_yaw: 0.0192,
    l_hip_roll: -0.015, l_hip_pitch: 0.1937, l_knee: 0.7095, l_ankle_pitch: 0.4763, l_ankle_roll: 0.0299, r_hip_yaw: 0.0163, r_hip_roll: 0.0591, r_hip_pitch: 0.3025, r_knee: 0.7182, r_ankle_pitch: 0.3761,
    r_ankle_roll: -0.0442}
- beat: 0.875
  pose: {head_pan: -0.0033, head_tilt: -0.1463, l_shoulder_pitch: -0.0132, l_shoulder_roll: 0.1492, l_elbow: 0.2328, r_shoulder_pitch: -0.036, r_shoulder_roll: -0.1527, r_elbow: 0.3324, l_hip_yaw: 0.0171,
    l_hip_roll: -0.0167, l_hip_pitch: 0.1944, l_knee: 0.7085, l_ankle_pitch: 0.4752, l_ankle_roll: 0.0305, r_hip_yaw: 0.0142, r_hip_roll: 0.0575, r_hip_pitch: 0.3032, r_knee: 0.7189, r_ankle_pitch: 0.3767,
    r_ankle_roll: -0.0437}
- beat: 1
  pose: {head_pan: -0.0031, head_tilt: -0.1456, l_shoulder_pitch: -0.014, l_shoulder_roll: 0.1496, l_elbow: 0.2354, r_shoulder_pitch: -0.0381, r_shoulder_roll: -0.1541, r_elbow: 0.3348, l_hip_yaw: 0.0155,
    l_hip_roll: -0.0176, l_hip_pitch: 0.1949, l_knee: 0.708, l_ankle_pitch: 0.4745, l_ankle_roll: 0.0308, r_hip_yaw: 0.0127, r_hip_roll: 0.0565, r_hip_pitch: 0.3036, r_knee: 0.7192, r_ankle_pitch: 0.377,
    r_ankle_roll: -0.0433}
- beat: 1.125
  pose: {head_pan: -0.0029, head_tilt: -0.1451, l_shoulder_pitch: -0.0146, l_shoulder_roll: 0.1505, l_elbow: 0.2381, r_shoulder_pitch: -0.0403, r_shoulder_roll: -0.1552, r_elbow: 0.3367, l_hip_yaw: 0.0138,
    l_hip_roll: -0.0185, l_hip_pitch: 0.1953, l_knee: 0.7075, l_ankle_pitch: 0.4738, l_ankle_roll: 0.0312, r_hip_yaw: 0.011, r_hip_roll: 0.0556, r_hip_pitch: 0.3037, r_knee: 0.7196, r_ankle_pitch: 0.3775,
    r_ankle_roll: -0.043}
- beat: 1.25
  pose: {head_pan: -0.0026, head_tilt: -0.1449, l_shoulder_pitch: -0.0153, l_shoulder_roll: 0.1526, l_elbow: 0.2426, r_shoulder_pitch: -0.0438, r_shoulder_roll: -0.1569, r_elbow: 0.3394, l_hip_yaw: 0.0109,
    l_hip_roll: -0.02, l_hip_pitch: 0.1958, l_knee: 0.7067, l_ankle_pitch: 0.4729, l_ankle_roll: 0.0316, r_hip_yaw: 0.0081, r_hip_roll: 0.0542, r_hip_pitch: 0.3038, r_knee: 0.7202, r_ankle_pitch: 0.3782,
    r_ankle_roll: -0.0426}
- beat: 1.375
  pose: {head_pan: -0.0021, head_tilt: -0.1455, l_shoulder_pitch: -0.0159, l_shoulder_roll: 0.157, l_elbow: 0.2492, r_shoulder_pitch: -0.0489, r_shoulder_roll: -0.1582, r_elbow: 0.3432, l_hip_yaw: 0.0069,
    l_hip_roll: -0.0218, l_hip_pitch: 0.1961, l_knee: 0.7058, l_ankle_pitch: 0.4717, l_ankle_roll: 0.0322, r_hip_yaw: 0.004, r_hip_roll: 0.0523, r_hip_pitch: 0.3036, r_knee: 0.7212, r_ankle_pitch: 0.3795,
    r_ankle_roll: -0.042}
- beat: 1.5
  pose: {head_pan: -0.0008, head_tilt: -0.1472, l_shoulder_pitch: -0.0169, l_shoulder_roll: 0.161, l_elbow: 0.2568, r_shoulder_pitch: -0.053, r_shoulder_roll: -0.1567, r_elbow: 0.3446, l_hip_yaw: 0.0023,
    l_hip_roll: -0.0251, l_hip_pitch: 0.1956, l_knee: 0.7041, l_ankle_pitch: 0.4701, l_ankle_roll: 0.0332, r_hip_yaw: -0.0006, r_hip_roll: 0.0491, r_hip_pitch: 0.3033, r_knee: 0.7233, r_ankle_pitch: 0.3816,
    r_ankle_roll: -0.0411}
- beat: 1.625
  pose: {head_pan: 0.0011, head_tilt: -0.1499, l_shoulder_pitch: -0.0167, l_shoulder_roll: 0.162, l_elbow: 0.2657, r_shoulder_pitch: -0.0542, r_shoulder_roll: -0.1556, r_elbow: 0.3375, l_hip_yaw: -0.0046,
    l_hip_roll: -0.0301, l_hip_pitch: 0.1942, l_knee: 0.7016, l_ankle_pitch: 0.4681, l_ankle_roll: 0.0348, r_hip_yaw: -0.0075, r_hip_roll: 0.0441, r_hip_pitch: 0.3022, r_knee: 0.7267, r_ankle_pitch: 0.3851,
    r_ankle_roll: -0.0395}
- beat: 1.75
  pose: {head_pan: 0.0022, head_tilt: -0.1519, l_shoulder_pitch: -0.0146, l_shoulder_roll: 0.1609, l_elbow: 0.2713, r_shoulder_pitch: -0.0536, r_shoulder_roll: -0.1553, r_elbow: 0.3286, l_hip_yaw: -0.0111,
    l_hip_roll: -0.0335, l_hip_pitch: 0.1938, l_knee: 0.7002, l_ankle_pitch: 0.4663, l_ankle_roll: 0.036, r_hip_yaw: -0.0141, r_hip_roll: 0.0406, r_hip_pitch: 0.3012, r_knee: 0.7288, r_ankle_pitch: 0.3875,
    r_ankle_roll: -0.0383}
- beat: 1.875
  pose: {head_pan: 0.0028, head_tilt: -0.1528, l_shoulder_pitch: -0.0125, l_shoulder_roll: 0.1588, l_elbow: 0.2719, r_shoulder_pitch: -0.0525, r_shoulder_roll: -0.1551, r_elbow: 0.3228, l_hip_yaw: -0.015,
    l_hip_roll: -0.0354, l_hip_pitch: 0.194, l_knee: 0.6994, l_ankle_pitch: 0.4652, l_ankle_roll: 0.0366, r_hip_yaw: -0.018, r_hip_roll: 0.0388, r_hip_pitch: 0.3008, r_knee: 0.7297, r_ankle_pitch: 0.3887,
    r_ankle_roll: -0.0376}
- beat: 2
  pose: {head_pan: 0.0032, head_tilt: -0.1532, l_shoulder_pitch: -0.0113, l_shoulder_roll: 0.1569, l_elbow: 0.2711, r_shoulder_pitch: -0.0517, r_shoulder_roll: -0.1551, r_elbow: 0.3199, l_hip_yaw: -0.0172,
    l_hip_roll: -0.0365, l_hip_pitch: 0.1942, l_knee: 0.699, l_ankle_pitch: 0.4646, l_ankle_roll: 0.037, r_hip_yaw: -0.0201, r_hip_roll: 0.0377, r_hip_pitch: 0.3007, r_knee: 0.7303, r_ankle_pitch: 0.3894,
    r_ankle_roll: -0.0372}
- beat: 2.125
  pose: {head_pan: 0.0037, head_tilt: -0.1535, l_shoulder_pitch: -0.0105, l_shoulder_roll: 0.1548, l_elbow: 0.2693, r_shoulder_pitch: -0.051, r_shoulder_roll: -0.1554, r_elbow: 0.3185, l_hip_yaw: -0.0191,
    l_hip_roll: -0.0376, l_hip_pitch: 0.1943, l_knee: 0.6985, l_ankle_pitch: 0.4639, l_ankle_roll: 0.0375, r_hip_yaw: -0.0221, r_hip_roll: 0.0365, r_hip_pitch: 0.3006, r_knee: 0.7308, r_ankle_pitch: 0.39,
    r_ankle_roll: -0.0367}
- beat: 2.25
  pose: {head_pan: 0.0045, head_tilt: -0.1541, l_shoulder_pitch: -0.01, l_shoulder_roll: 0.1513, l_elbow: 0.2667, r_shoulder_pitch: -0.0499, r_shoulder_roll: -0.1564, r_elbow: 0.3183, l_hip_yaw: -0.022,
    l_hip_roll: -0.0395, l_hip_pitch: 0.1941, l_knee: 0.6976, l_ankle_pitch: 0.463, l_ankle_roll: 0.0382, r_hip_yaw: -0.025, r_hip_roll: 0.0346, r_hip_pitch: 0.3003, r_knee: 0.7319, r_ankle_pitch: 0.3912,
    r_ankle_roll: -0.036}
- beat: 2.375
  pose: {head_pan: 0.0061, head_tilt: -0.1555, l_shoulder_pitch: -0.012, l_shoulder_roll: 0.1475, l_elbow: 0.2672, r_shoulder_pitch: -0.0484, r_shoulder_roll: -0.158, r_elbow: 0.3223, l_hip_yaw: -0.0256,
    l_hip_roll: -0.0424, l_hip_pitch: 0.1932, l_knee: 0.6964, l_ankle_pitch: 0.462, l_ankle_roll: 0.0393, r_hip_yaw: -0.0287, r_hip_roll: 0.0317, r_hip_pitch: 0.2996, r_knee: 0.7339, r_ankle_pitch: 0.3931,
    r_ankle_roll: -0.0349}
- beat: 2.5
  pose: {head_pan: 0.0081, head_tilt: -0.1577, l_shoulder_pitch: -0.0181, l_shoulder_roll: 0.1443, l_elbow: 0.2783, r_shoulder_pitch: -0.0459, r_shoulder_roll: -0.1581, r_elbow: 0.3258, l_hip_yaw: -0.0288,
    l_hip_roll: -0.046, l_hip_pitch: 0.1923, l_knee: 0.6945, l_ankle_pitch: 0.4605, l_ankle_roll: 0.0405, r_hip_yaw: -0.0319, r_hip_roll: 0.0281, r_hip_pitch: 0.2996, r_knee: 0.7363, r_ankle_pitch: 0.3951,
    r_ankle_roll: -0.0336}
- beat: 2.625
  pose: {head_pan: 0.0096, head_tilt: -0.1581, l_shoulder_pitch: -0.0259, l_shoulder_roll: 0.1395, l_elbow: 0.2868, r_shoulder_pitch: -0.0454, r_shoulder_roll: -0.1579, r_elbow: 0.3276, l_hip_yaw: -0.0317,
    l_hip_roll: -0.0501, l_hip_pitch: 0.1921, l_knee: 0.692, l_ankle_pitch: 0.4587, l_ankle_roll: 0.0419, r_hip_yaw: -0.0347, r_hip_roll: 0.0239, r_hip_pitch: 0.3007, r_knee: 0.7389, r_ankle_pitch: 0.3969,
    r_ankle_roll: -0.0321}
- beat: 2.75
  pose: {head_pan: 0.0099, head_tilt: -0.1584, l_shoulder_pitch: -0.0331, l_shoulder_roll: 0.1386, l_elbow: 0.2927, r_shoulder_pitch: -0.046, r_shoulder_roll: -0.1609, r_elbow: 0.3319, l_hip_yaw: -0.0343,
    l_hip_roll: -0.0533, l_hip_pitch: 0.1913, l_knee: 0.6903, l_ankle_pitch: 0.4575, l_ankle_roll: 0.043, r_hip_yaw: -0.0373, r_hip_roll: 0.0207, r_hip_pitch: 0.3008, r_knee: 0.741, r_ankle_pitch: 0.3987,
    r_ankle_roll: -0.031}
- beat: 2.875
  pose: {head_pan: 0.0098, head_tilt: -0.1586, l_shoulder_pitch: -0.037, l_shoulder_roll: 0.1397, l_elbow: 0.2975, r_shoulder_pitch: -0.0458, r_shoulder_roll: -0.1639, r_elbow: 0.3358, l_hip_yaw: -0.0361,
    l_hip_roll: -0.0549, l_hip_pitch: 0.1909, l_knee: 0.6895, l_ankle_pitch: 0.4569, l_ankle_roll: 0.0436, r_hip_yaw: -0.0391, r_hip_roll: 0.019, r_hip_pitch: 0.3007, r_knee: 0.7421, r_ankle_pitch: 0.3997,
    r_ankle_roll: -0.0304}
- beat: 3
  pose: {head_pan: 0.0096, head_tilt: -0.1588, l_shoulder_pitch: -0.0387, l_shoulder_roll: 0.1407, l_elbow: 0.3005, r_shoulder_pitch: -0.0454, r_shoulder_roll: -0.1657, r_elbow: 0.3382, l_hip_yaw: -0.0372,
    l_hip_roll: -0.0557, l_hip_pitch: 0.1909, l_knee: 0.6891, l_ankle_pitch: 0.4565, l_ankle_roll: 0.0439, r_hip_yaw: -0.0403, r_hip_roll: 0.0182, r_hip_pitch: 0.3007, r_knee: 0.7426, r_ankle_pitch: 0.4002,
    r_ankle_roll: -0.0301}
- beat: 3.125
  pose: {head_pan: 0.0094, head_tilt: -0.1586, l_shoulder_pitch: -0.0393, l_shoulder_roll: 0.1417, l_elbow: 0.3025, r_shoulder_pitch: -0.0447, r_shoulder_roll: -0.1667, r_elbow: 0.3399, l_hip_yaw: -0.0382,
    l_hip_roll: -0.0563, l_hip_pitch: 0.1912, l_knee: 0.6888, l_ankle_pitch: 0.456, l_ankle_roll: 0.0441, r_hip_yaw: -0.0412, r_hip_roll: 0.0176, r_hip_pitch: 0.301, r_knee: 0.7428, r_ankle_pitch: 0.4003,
    r_ankle_roll: -0.0299}
- beat: 3.25
  pose: {head_pan: 0.0091, head_tilt: -0.1582, l_shoulder_pitch: -0.0392, l_shoulder_roll: 0.1431, l_elbow: 0.3043, r_shoulder_pitch: -0.0431, r_shoulder_roll: -0.167, r_elbow: 0.3415, l_hip_yaw: -0.0395,
    l_hip_roll: -0.057, l_hip_pitch: 0.1922, l_knee: 0.6883, l_ankle_pitch: 0.4551, l_ankle_roll: 0.0443, r_hip_yaw: -0.0425, r_hip_roll: 0.0168, r_hip_pitch: 0.3018, r_knee: 0.743, r_ankle_pitch: 0.4003,
    r_ankle_roll: -0.0296}
- beat: 3.375
  pose: {head_pan: 0.0088, head_tilt: -0.157, l_shoulder_pitch: -0.0369, l_shoulder_roll: 0.1442, l_elbow: 0.3017, r_shoulder_pitch: -0.0391, r_shoulder_roll: -0.1641, r_elbow: 0.3392, l_hip_yaw: -0.04,
    l_hip_roll: -0.0578, l_hip_pitch: 0.194, l_knee: 0.6874, l_ankle_pitch: 0.4538, l_ankle_roll: 0.0444, r_hip_yaw: -0.0429, r_hip_roll: 0.016, r_hip_pitch: 0.3039, r_knee: 0.743, r_ankle_pitch: 0.3996,
    r_ankle_roll: -0.0295}
- beat: 3.5
  pose: {head_pan: 0.009, head_tilt: -0.1568, l_shoulder_pitch: -0.0318, l_shoulder_roll: 0.1425, l_elbow: 0.2902, r_shoulder_pitch: -0.0325, r_shoulder_roll: -0.1581, r_elbow: 0.3285, l_hip_yaw: -0.0383,
    l_hip_roll: -0.0594, l_hip_pitch: 0.1948, l_knee: 0.6858, l_ankle_pitch: 0.4526, l_ankle_roll: 0.0448, r_hip_yaw: -0.0412, r_hip_roll: 0.0144, r_hip_pitch: 0.3066, r_knee: 0.744, r_ankle_pitch: 0.3991,
    r_ankle_roll: -0.0291}
- beat: 3.625
  pose: {head_pan: 0.0096, head_tilt: -0.1582, l_shoulder_pitch: -0.0239, l_shoulder_roll: 0.1381, l_elbow: 0.2782, r_shoulder_pitch: -0.0261, r_shoulder_roll: -0.1526, r_elbow: 0.3118, l_hip_yaw: -0.0367,
    l_hip_roll: -0.0621, l_hip_pitch: 0.1943, l_knee: 0.6838, l_ankle_pitch: 0.4514, l_ankle_roll: 0.0456, r_hip_yaw: -0.0395, r_hip_roll: 0.0118, r_hip_pitch: 0.3086, r_knee: 0.7461, r_ankle_pitch: 0.3995,
    r_ankle_roll: -0.0283}
- beat: 3.75
  pose: {head_pan: 0.0102, head_tilt: -0.1588, l_shoulder_pitch: -0.0173, l_shoulder_roll: 0.1354, l_elbow: 0.2722, r_shoulder_pitch: -0.0234, r_shoulder_roll: -0.1496, r_elbow: 0.3024, l_hip_yaw: -0.0348,
    l_hip_roll: -0.0643, l_hip_pitch: 0.1939, l_knee: 0.6821, l_ankle_pitch: 0.4505, l_ankle_roll: 0.0463, r_hip_yaw: -0.0376, r_hip_roll: 0.0096, r_hip_pitch: 0.3105, r_knee: 0.7478, r_ankle_pitch: 0.3997,
    r_ankle_roll: -0.0276}
- beat: 3.875
  pose: {head_pan: 0.0107, head_tilt: -0.1587, l_shoulder_pitch: -0.0132, l_shoulder_roll: 0.1342, l_elbow: 0.2687, r_shoulder_pitch: -0.0232, r_shoulder_roll: -0.1489, r_elbow: 0.3012, l_hip_yaw: -0.033,
    l_hip_roll: -0.0655, l_hip_pitch: 0.1937, l_knee: 0.681, l_ankle_pitch: 0.4501, l_ankle_roll: 0.0467, r_hip_yaw: -0.0357, r_hip_roll: 0.0084, r_hip_pitch: 0.3119, r_knee: 0.7488, r_ankle_pitch: 0.3996,
    r_ankle_roll: -0.0272}
- beat: 4
  pose: {head_pan: 0.0109, head_tilt: -0.1584, l_shoulder_pitch: -0.0108, l_shoulder_roll: 0.1335, l_elbow: 0.2663, r_shoulder_pitch: -0.0235, r_shoulder_roll: -0.149, r_elbow: 0.3022, l_hip_yaw: -0.0317,
    l_hip_roll: -0.0661, l_hip_pitch: 0.1936, l_knee: 0.6805, l_ankle_pitch: 0.4498, l_ankle_roll: 0.0469, r_hip_yaw: -0.0344, r_hip_roll: 0.0078, r_hip_pitch: 0.3129, r_knee: 0.7492, r_ankle_pitch: 0.3994,
    r_ankle_roll: -0.027}
- beat: 4.125
  pose: {head_pan: 0.0111, head_tilt: -0.158, l_shoulder_pitch: -0.0083, l_shoulder_roll: 0.1325, l_elbow: 0.2635, r_shoulder_pitch: -0.0238, r_shoulder_roll: -0.1494, r_elbow: 0.3041, l_hip_yaw: -0.0302,
    l_hip_roll: -0.0666, l_hip_pitch: 0.1937, l_knee: 0.68, l_ankle_pitch: 0.4496, l_ankle_roll: 0.0471, r_hip_yaw: -0.0329, r_hip_roll: 0.0073, r_hip_pitch: 0.3139, r_knee: 0.7496, r_ankle_pitch: 0.3991,
    r_ankle_roll: -0.0269}
- beat: 4.25
  pose: {head_pan: 0.0114, head_tilt: -0.1572, l_shoulder_pitch: -0.0038, l_shoulder_roll: 0.1304, l_elbow: 0.2587, r_shoulder_pitch: -0.0238, r_shoulder_roll: -0.1503, r_elbow: 0.3074, l_hip_yaw: -0.0278,
    l_hip_roll: -0.0673, l_hip_pitch: 0.194, l_knee: 0.6792, l_ankle_pitch: 0.4492, l_ankle_roll: 0.0473, r_hip_yaw: -0.0304, r_hip_roll: 0.0067, r_hip_pitch: 0.3156, r_knee: 0.75, r_ankle_pitch: 0.3984,
    r_ankle_roll: -0.0266}
- beat: 4.375
  pose: {head_pan: 0.0117, head_tilt: -0.1561, l_shoulder_pitch: 0.0033, l_shoulder_roll: 0.1266, l_elbow: 0.2518, r_shoulder_pitch: -0.0227, r_shoulder_roll: -0.1526, r_elbow: 0.3114, l_hip_yaw: -0.0241,
    l_hip_roll: -0.0681, l_hip_pitch: 0.1947, l_knee: 0.6781, l_ankle_pitch: 0.4485, l_ankle_roll: 0.0477, r_hip_yaw: -0.0266, r_hip_roll: 0.0059, r_hip_pitch: 0.3185, r_knee: 0.7504, r_ankle_pitch: 0.3972,
    r_ankle_roll: -0.0263}
- beat: 4.5
  pose: {head_pan: 0.0114, head_tilt: -0.1566, l_shoulder_pitch: 0.008, l_shoulder_roll: 0.1254, l_elbow: 0.2495, r_shoulder_pitch: -0.0247, r_shoulder_roll: -0.1588, r_elbow: 0.3189, l_hip_yaw: -0.0192,
    l_hip_roll: -0.0688, l_hip_pitch: 0.1947, l_knee: 0.6771, l_ankle_pitch: 0.4483, l_ankle_roll: 0.0481, r_hip_yaw: -0.0217, r_hip_roll: 0.0052, r_hip_pitch: 0.321, r_knee: 0.751, r_ankle_pitch: 0.396,
    r_ankle_roll: -0.026}
- beat: 4.625
  pose: {head_pan: 0.011, head_tilt: -0.1575, l_shoulder_pitch: 0.0061, l_shoulder_roll: 0.1292, l_elbow: 0.2534, r_shoulder_pitch: -0.0348, r_shoulder_roll: -0.1694, r_elbow: 0.3398, l_hip_yaw: -0.0134,
    l_hip_roll: -0.069, l_hip_pitch: 0.1936, l_knee: 0.6764, l_ankle_pitch: 0.4491, l_ankle_roll: 0.0482, r_hip_yaw: -0.0159, r_hip_roll: 0.0051, r_hip_pitch: 0.3225, r_knee: 0.7515, r_ankle_pitch: 0.3953,
    r_ankle_roll: -0.0258}
- beat: 4.75
  pose: {head_pan: 0.0105, head_tilt: -0.157, l_shoulder_pitch: 0.0035, l_shoulder_roll: 0.1318, l_elbow: 0.2559, r_shoulder_pitch: -0.0431, r_shoulder_roll: -0.1786, r_elbow: 0.3604, l_hip_yaw: -0.009,
    l_hip_roll: -0.0693, l_hip_pitch: 0.1929, l_knee: 0.6758, l_ankle_pitch: 0.4495, l_ankle_roll: 0.0485, r_hip_yaw: -0.0115, r_hip_roll: 0.0047, r_hip_pitch: 0.324, r_knee: 0.7521, r_ankle_pitch: 0.3947,
    r_ankle_roll: -0.0256}
- beat: 4.875
  pose: {head_pan: 0.0101, head_tilt: -0.1565, l_shoulder_pitch: 0.002, l_shoulder_roll: 0.1326, l_elbow: 0.2567, r_shoulder_pitch: -0.0463, r_shoulder_roll: -0.1835, r_elbow: 0.3705, l_hip_yaw: -0.0063,
    l_hip_roll: -0.0697, l_hip_pitch: 0.1923, l_knee: 0.6752, l_ankle_pitch: 0.4497, l_ankle_roll: 0.0487, r_hip_yaw: -0.0087, r_hip_roll: 0.0043, r_hip_pitch: 0.3249, r_knee: 0.7525, r_ankle_pitch: 0.3945,
    r_ankle_roll: -0.0254}
- beat: 5
  pose: {head_pan: 0.0098, head_tilt: -0.1563, l_shoulder_pitch: 0.0011, l_shoulder_roll: 0.1329, l_elbow: 0.2571, r_shoulder_pitch: -0.0474, r_shoulder_roll: -0.1859, r_elbow: 0.3752, l_hip_yaw: -0.0046,
    l_hip_roll: -0.07, l_hip_pitch: 0.1919, l_knee: 0.6749, l_ankle_pitch: 0.4498, l_ankle_roll: 0.0488, r_hip_yaw: -0.0071, r_hip_roll: 0.004, r_hip_pitch: 0.3254, r_knee: 0.7529, r_ankle_pitch: 0.3943,
    r_ankle_roll: -0.0253}
- beat: 5.125
  pose: {head_pan: 0.0094, head_tilt: -0.1562, l_shoulder_pitch: -0.0, l_shoulder_roll: 0.1332, l_elbow: 0.2577, r_shoulder_pitch: -0.0475, r_shoulder_roll: -0.1879, r_elbow: 0.3784, l_hip_yaw: -0.0028,
    l_hip_roll: -0.0703, l_hip_pitch: 0.1914, l_knee: 0.6746, l_ankle_pitch: 0.45, l_ankle_roll: 0.0489, r_hip_yaw: -0.0053, r_hip_roll: 0.0037, r_hip_pitch: 0.3259, r_knee: 0.7533, r_ankle_pitch: 0.3942,
    r_ankle_roll: -0.0252}
- beat: 5.25
  pose: {head_pan: 0.0089, head_tilt: -0.1561, l_shoulder_pitch: -0.002, l_shoulder_roll: 0.1341, l_elbow: 0.2592, r_shoulder_pitch: -0.0468, r_shoulder_roll: -0.1908, r_elbow: 0.3831, l_hip_yaw: 0.0003,
    l_hip_roll: -0.071, l_hip_pitch: 0.1905, l_knee: 0.674, l_ankle_pitch: 0.4502, l_ankle_roll: 0.0491, r_hip_yaw: -0.0021, r_hip_roll: 0.0031, r_hip_pitch: 0.3268, r_knee: 0.7541, r_ankle_pitch: 0.3941,
    r_ankle_roll: -0.025}
- beat: 5.375
  pose: {head_pan: 0.0082, head_tilt: -0.1556, l_shoulder_pitch: -0.0048, l_shoulder_roll: 0.1362, l_elbow: 0.2624, r_shoulder_pitch: -0.0439, r_shoulder_roll: -0.1954, r_elbow: 0.3893, l_hip_yaw: 0.0053,
    l_hip_roll: -0.0723, l_hip_pitch: 0.1889, l_knee: 0.6727, l_ankle_pitch: 0.4504, l_ankle_roll: 0.0495, r_hip_yaw: 0.0029, r_hip_roll: 0.0018, r_hip_pitch: 0.3284, r_knee: 0.7557, r_ankle_pitch: 0.394,
    r_ankle_roll: -0.0245}
- beat: 5.5
  pose: {head_pan: 0.0073, head_tilt: -0.1533, l_shoulder_pitch: -0.0077, l_shoulder_roll: 0.138, l_elbow: 0.2649, r_shoulder_pitch: -0.0391, r_shoulder_roll: -0.2008, r_elbow: 0.3942, l_hip_yaw: 0.0104,
    l_hip_roll: -0.0743, l_hip_pitch: 0.1864, l_knee: 0.6713, l_ankle_pitch: 0.4508, l_ankle_roll: 0.0502, r_hip_yaw: 0.0079, r_hip_roll: -0.0003, r_hip_pitch: 0.3295, r_knee: 0.758, r_ankle_pitch: 0.3944,
    r_ankle_roll: -0.0238}
- beat: 5.625
  pose: {head_pan: 0.0065, head_tilt: -0.1482, l_shoulder_pitch: -0.0124, l_shoulder_roll: 0.1378, l_elbow: 0.2645, r_shoulder_pitch: -0.0329, r_shoulder_roll: -0.2037, r_elbow: 0.3925, l_hip_yaw: 0.0151,
    l_hip_roll: -0.0759, l_hip_pitch: 0.184, l_knee: 0.67, l_ankle_pitch: 0.4513, l_ankle_roll: 0.0508, r_hip_yaw: 0.0126, r_hip_roll: -0.0019, r_hip_pitch: 0.3304, r_knee: 0.76, r_ankle_pitch: 0.395, r_ankle_roll: -0.0233}
- beat: 5.75
  pose: {head_pan: 0.006, head_tilt: -0.1422, l_shoulder_pitch: -0.0143, l_shoulder_roll: 0.1387, l_elbow: 0.2659, r_shoulder_pitch: -0.0266, r_shoulder_roll: -0.2043, r_elbow: 0.3883, l_hip_yaw: 0.0194,
    l_hip_roll: -0.0769, l_hip_pitch: 0.1829, l_knee: 0.669, l_ankle_pitch: 0.4514, l_ankle_roll: 0.051, r_hip_yaw: 0.0169, r_hip_roll: -0.0029, r_hip_pitch: 0.332, r_knee: 0.7612, r_ankle_pitch: 0.3946,
    r_ankle_roll: -0.023}
- beat: 5.875
  pose: {head_pan: 0.0055, head_tilt: -0.1381, l_shoulder_pitch: -0.0145, l_shoulder_roll: 0.1399, l_elbow: 0.27, r_shoulder_pitch: -0.0227, r_shoulder_roll: -0.2041, r_elbow: 0.3853, l_hip_yaw: 0.0219,
    l_hip_roll: -0.0772, l_hip_pitch: 0.1827, l_knee: 0.6685, l_ankle_pitch: 0.4514, l_ankle_roll: 0.0511, r_hip_yaw: 0.0194, r_hip_roll: -0.0033, r_hip_pitch: 0.3331, r_knee: 0.7617, r_ankle_pitch: 0.3942,
    r_ankle_roll: -0.0229}
- beat: 6
  pose: {head_pan: 0.0052, head_tilt: -0.1357, l_shoulder_pitch: -0.0146, l_shoulder_roll: 0.1408, l_elbow: 0.2738, r_shoulder_pitch: -0.0204, r_shoulder_roll: -0.2038, r_elbow: 0.3835, l_hip_yaw: 0.0233,
    l_hip_roll: -0.0774, l_hip_pitch: 0.1826, l_knee: 0.6683, l_ankle_pitch: 0.4513, l_ankle_roll: 0.0511, r_hip_yaw: 0.0207, r_hip_roll: -0.0034, r_hip_pitch: 0.3337, r_knee: 0.7618, r_ankle_pitch: 0.3939,
    r_ankle_roll: -0.0229}
- beat: 6.125
  pose: {head_pan: 0.0048, head_tilt: -0.1336, l_shoulder_pitch: -0.0152, l_shoulder_roll: 0.1417, l_elbow: 0.2787, r_shoulder_pitch: -0.0183, r_shoulder_roll: -0.2032, r_elbow: 0.3817, l_hip_yaw: 0.0245,
    l_hip_roll: -0.0773, l_hip_pitch: 0.1826, l_knee: 0.6681, l_ankle_pitch: 0.4514, l_ankle_roll: 0.051, r_hip_yaw: 0.022, r_hip_roll: -0.0034, r_hip_pitch: 0.3342, r_knee: 0.7619, r_ankle_pitch: 0.3936,
    r_ankle_roll: -0.0229}
- beat: 6.25
  pose: {head_pan: 0.004, head_tilt: -0.1302, l_shoulder_pitch: -0.0167, l_shoulder_roll: 0.1434, l_elbow: 0.2874, r_shoulder_pitch: -0.0147, r_shoulder_roll: -0.202, r_elbow: 0.3788, l_hip_yaw: 0.0268,
    l_hip_roll: -0.0769, l_hip_pitch: 0.1825, l_knee: 0.6681, l_ankle_pitch: 0.4516, l_ankle_roll: 0.0508, r_hip_yaw: 0.0243, r_hip_roll: -0.003, r_hip_pitch: 0.335, r_knee: 0.7618, r_ankle_pitch: 0.3929,
    r_ankle_roll: -0.0231}
- beat: 6.375
  pose: {head_pan: 0.0028, head_tilt: -0.1262, l_shoulder_pitch: -0.0195, l_shoulder_roll: 0.1466, l_elbow: 0.2996, r_shoulder_pitch: -0.0085, r_shoulder_roll: -0.1995, r_elbow: 0.3746, l_hip_yaw: 0.0311,
    l_hip_roll: -0.0757, l_hip_pitch: 0.1825, l_knee: 0.6684, l_ankle_pitch: 0.4522, l_ankle_roll: 0.0503, r_hip_yaw: 0.0286, r_hip_roll: -0.0018, r_hip_pitch: 0.336, r_knee: 0.7612, r_ankle_pitch: 0.3916,
    r_ankle_roll: -0.0236}
- beat: 6.5
  pose: {head_pan: 0.0014, head_tilt: -0.1233, l_shoulder_pitch: -0.02, l_shoulder_roll: 0.151, l_elbow: 0.3122, r_shoulder_pitch: -0.0009, r_shoulder_roll: -0.1965, r_elbow: 0.3697, l_hip_yaw: 0.0367,
    l_hip_roll: -0.0737, l_hip_pitch: 0.182, l_knee: 0.6691, l_ankle_pitch: 0.4533, l_ankle_roll: 0.0494, r_hip_yaw: 0.0342, r_hip_roll: 0.0001, r_hip_pitch: 0.3369, r_knee: 0.7603, r_ankle_pitch: 0.3898,
    r_ankle_roll: -0.0244}
- beat: 6.625
  pose: {head_pan: 0.0007, head_tilt: -0.1215, l_shoulder_pitch: -0.0191, l_shoulder_roll: 0.1532, l_elbow: 0.3232, r_shoulder_pitch: 0.0042, r_shoulder_roll: -0.194, r_elbow: 0.3654, l_hip_yaw: 0.0406,
    l_hip_roll: -0.0723, l_hip_pitch: 0.1813, l_knee: 0.6697, l_ankle_pitch: 0.4543, l_ankle_roll: 0.0488, r_hip_yaw: 0.0381, r_hip_roll: 0.0015, r_hip_pitch: 0.337, r_knee: 0.7598, r_ankle_pitch: 0.3888,
    r_ankle_roll: -0.025}
- beat: 6.75
  pose: {head_pan: 0.0005, head_tilt: -0.1201, l_shoulder_pitch: -0.0186, l_shoulder_roll: 0.1532, l_elbow: 0.3271, r_shoulder_pitch: 0.0059, r_shoulder_roll: -0.1922, r_elbow: 0.363, l_hip_yaw: 0.0423,
    l_hip_roll: -0.0716, l_hip_pitch: 0.1806, l_knee: 0.67, l_ankle_pitch: 0.4549, l_ankle_roll: 0.0486, r_hip_yaw: 0.0397, r_hip_roll: 0.0021, r_hip_pitch: 0.3367, r_knee: 0.7597, r_ankle_pitch: 0.3886,
    r_ankle_roll: -0.0252}
- beat: 6.875
  pose: {head_pan: 0.0006, head_tilt: -0.1192, l_shoulder_pitch: -0.0183, l_shoulder_roll: 0.1527, l_elbow: 0.3278, r_shoulder_pitch: 0.0058, r_shoulder_roll: -0.1912, r_elbow: 0.3621, l_hip_yaw: 0.0428,
    l_hip_roll: -0.0713, l_hip_pitch: 0.1801, l_knee: 0.6702, l_ankle_pitch: 0.4552, l_ankle_roll: 0.0485, r_hip_yaw: 0.0402, r_hip_roll: 0.0025, r_hip_pitch: 0.3363, r_knee: 0.7597, r_ankle_pitch: 0.3886,
    r_ankle_roll: -0.0254}
- beat: 7
  pose: {head_pan: 0.0007, head_tilt: -0.1187, l_shoulder_pitch: -0.0181, l_shoulder_roll: 0.1522, l_elbow: 0.3279, r_shoulder_pitch: 0.0053, r_shoulder_roll: -0.1907, r_elbow: 0.3618, l_hip_yaw: 0.0429,
    l_hip_roll: -0.0712, l_hip_pitch: 0.1798, l_knee: 0.6704, l_ankle_pitch: 0.4555, l_ankle_roll: 0.0484, r_hip_yaw: 0.0404, r_hip_roll: 0.0026, r_hip_pitch: 0.336, r_knee: 0.7597, r_ankle_pitch: 0.3887,
    r_ankle_roll: -0.0254}
- beat: 7.125
  pose: {head_pan: 0.0008, head_tilt: -0.1181, l_shoulder_pitch: -0.0183, l_shoulder_roll: 0.1518, l_elbow: 0.3279, r_shoulder_pitch: 0.0044, r_shoulder_roll: -0.1899, r_elbow: 0.3617, l_hip_yaw: 0.0431,
    l_hip_roll: -0.071, l_hip_pitch: 0.1795, l_knee: 0.6705, l_ankle_pitch: 0.4557, l_ankle_roll: 0.0483, r_hip_yaw: 0.0405, r_hip_roll: 0.0028, r_hip_pitch: 0.3356, r_knee: 0.7597, r_ankle_pitch: 0.3889,
    r_ankle_roll: -0.0255}
- beat: 7.25
  pose: {head_pan: 0.001, head_tilt: -0.117, l_shoulder_pitch: -0.019, l_shoulder_roll: 0.151, l_elbow: 0.3279, r_shoulder_pitch: 0.0022, r_shoulder_roll: -0.1885, r_elbow: 0.3621, l_hip_yaw: 0.0433, l_hip_roll: -0.0708,
    l_hip_pitch: 0.1789, l_knee: 0.6706, l_ankle_pitch: 0.4561, l_ankle_roll: 0.0482, r_hip_yaw: 0.0406, r_hip_roll: 0.003, r_hip_pitch: 0.335, r_knee: 0.7598, r_ankle_pitch: 0.3892, r_ankle_roll: -0.0256}
- beat: 7.375
  pose: {head_pan: 0.0012, head_tilt: -0.1156, l_shoulder_pitch: -0.0211, l_shoulder_roll: 0.1496, l_elbow: 0.3273, r_shoulder_pitch: -0.0032, r_shoulder_roll: -0.186, r_elbow: 0.3639, l_hip_yaw: 0.0432,
    l_hip_roll: -0.0706, l_hip_pitch: 0.1779, l_knee: 0.6708, l_ankle_pitch: 0.4566, l_ankle_roll: 0.0482, r_hip_yaw: 0.0405, r_hip_roll: 0.0032, r_hip_pitch: 0.3341, r_knee: 0.76, r_ankle_pitch: 0.3898,
    r_ankle_roll: -0.0257}
- beat: 7.5
  pose: {head_pan: 0.0015, head_tilt: -0.1151, l_shoulder_pitch: -0.021, l_shoulder_roll: 0.1469, l_elbow: 0.3185, r_shoulder_pitch: -0.0105, r_shoulder_roll: -0.1849, r_elbow: 0.3651, l_hip_yaw: 0.0414,
    l_hip_roll: -0.071, l_hip_pitch: 0.1767, l_knee: 0.6708, l_ankle_pitch: 0.457, l_ankle_roll: 0.0483, r_hip_yaw: 0.0387, r_hip_roll: 0.0028, r_hip_pitch: 0.3325, r_knee: 0.7607, r_ankle_pitch: 0.3912,
    r_ankle_roll: -0.0255}
- beat: 7.625
  pose: {head_pan: 0.0021, head_tilt: -0.1161, l_shoulder_pitch: -0.0173, l_shoulder_roll: 0.1441, l_elbow: 0.3008, r_shoulder_pitch: -0.0173, r_shoulder_roll: -0.1848, r_elbow: 0.3639, l_hip_yaw: 0.0381,
    l_hip_roll: -0.0715, l_hip_pitch: 0.1755, l_knee: 0.671, l_ankle_pitch: 0.4573, l_ankle_roll: 0.0486, r_hip_yaw: 0.0353, r_hip_roll: 0.0023, r_hip_pitch: 0.3303, r_knee: 0.7613, r_ankle_pitch: 0.3929,
    r_ankle_roll: -0.0253}
- beat: 7.75
  pose: {head_pan: 0.0027, head_tilt: -0.1171, l_shoulder_pitch: -0.0155, l_shoulder_roll: 0.1414, l_elbow: 0.2848, r_shoulder_pitch: -0.0248, r_shoulder_roll: -0.1843, r_elbow: 0.3651, l_hip_yaw: 0.0346,
    l_hip_roll: -0.0717, l_hip_pitch: 0.1746, l_knee: 0.6714, l_ankle_pitch: 0.4577, l_ankle_roll: 0.0487, r_hip_yaw: 0.0317, r_hip_roll: 0.0022, r_hip_pitch: 0.328, r_knee: 0.7616, r_ankle_pitch: 0.3944,
    r_ankle_roll: -0.0252}
- beat: 7.875
  pose: {head_pan: 0.0032, head_tilt: -0.1177, l_shoulder_pitch: -0.0148, l_shoulder_roll: 0.1399, l_elbow: 0.2739, r_shoulder_pitch: -0.0296, r_shoulder_roll: -0.1839, r_elbow: 0.3661, l_hip_yaw: 0.0323,
    l_hip_roll: -0.0718, l_hip_pitch: 0.174, l_knee: 0.6717, l_ankle_pitch: 0.4579, l_ankle_roll: 0.0488, r_hip_yaw: 0.0294, r_hip_roll: 0.0022, r_hip_pitch: 0.3265, r_knee: 0.7617, r_ankle_pitch: 0.3955,
    r_ankle_roll: -0.0252}
- beat: 8
  pose: {head_pan: 0.0035, head_tilt: -0.118, l_shoulder_pitch: -0.0143, l_shoulder_roll: 0.1393, l_elbow: 0.2672, r_shoulder_pitch: -0.032, r_shoulder_roll: -0.1837, r_elbow: 0.3665, l_hip_yaw: 0.031,
    l_hip_roll: -0.0718, l_hip_pitch: 0.1736, l_knee: 0.6719, l_ankle_pitch: 0.4581, l_ankle_roll: 0.0488, r_hip_yaw: 0.028, r_hip_roll: 0.0021, r_hip_pitch: 0.3256, r_knee: 0.7618, r_ankle_pitch: 0.3961,
    r_ankle_roll: -0.0252}
- beat: 8.125
  pose: {head_pan: 0.0038, head_tilt: -0.1183, l_shoulder_pitch: -0.0136, l_shoulder_roll: 0.139, l_elbow: 0.261, r_shoulder_pitch: -0.0337, r_shoulder_roll: -0.1833, r_elbow: 0.3666, l_hip_yaw: 0.0298,
    l_hip_roll: -0.0717, l_hip_pitch: 0.1733, l_knee: 0.6721, l_ankle_pitch: 0.4582, l_ankle_roll: 0.0488, r_hip_yaw: 0.0268, r_hip_roll: 0.0023, r_hip_pitch: 0.3247, r_knee: 0.7618, r_ankle_pitch: 0.3965,
    r_ankle_roll: -0.0252}
- beat: 8.25
  pose: {head_pan: 0.0043, head_tilt: -0.1183, l_shoulder_pitch: -0.0125, l_shoulder_roll: 0.1389, l_elbow: 0.2514, r_shoulder_pitch: -0.0355, r_shoulder_roll: -0.1826, r_elbow: 0.3664, l_hip_yaw: 0.028,
    l_hip_roll: -0.0713, l_hip_pitch: 0.173, l_knee: 0.6726, l_ankle_pitch: 0.4585, l_ankle_roll: 0.0487, r_hip_yaw: 0.025, r_hip_roll: 0.0027, r_hip_pitch: 0.3234, r_knee: 0.7615, r_ankle_pitch: 0.3971,
    r_ankle_roll: -0.0254}
- beat: 8.375
  pose: {head_pan: 0.0047, head_tilt: -0.1175, l_shoulder_pitch: -0.0114, l_shoulder_roll: 0.1387, l_elbow: 0.2398, r_shoulder_pitch: -0.0359, r_shoulder_roll: -0.1807, r_elbow: 0.366, l_hip_yaw: 0.0256,
    l_hip_roll: -0.0701, l_hip_pitch: 0.1734, l_knee: 0.6736, l_ankle_pitch: 0.4588, l_ankle_roll: 0.0483, r_hip_yaw: 0.0226, r_hip_roll: 0.0039, r_hip_pitch: 0.322, r_knee: 0.7605, r_ankle_pitch: 0.3972,
    r_ankle_roll: -0.0258}
- beat: 8.5
  pose: {head_pan: 0.0047, head_tilt: -0.115, l_shoulder_pitch: -0.0112, l_shoulder_roll: 0.1372, l_elbow: 0.2304, r_shoulder_pitch: -0.033, r_shoulder_roll: -0.1788, r_elbow: 0.3659, l_hip_yaw: 0.023,
    l_hip_roll: -0.0688, l_hip_pitch: 0.1759, l_knee: 0.6745, l_ankle_pitch: 0.4583, l_ankle_roll: 0.0479, r_hip_yaw: 0.02, r_hip_roll: 0.0053, r_hip_pitch: 0.3223, r_knee: 0.7586, r_ankle_pitch: 0.3962,
    r_ankle_roll: -0.0262}
- beat: 8.625
  pose: {head_pan: 0.0045, head_tilt: -0.1134, l_shoulder_pitch: -0.0113, l_shoulder_roll: 0.1367, l_elbow: 0.2281, r_shoulder_pitch: -0.0306, r_shoulder_roll: -0.1796, r_elbow: 0.3683, l_hip_yaw: 0.0207,
    l_hip_roll: -0.0684, l_hip_pitch: 0.1785, l_knee: 0.6746, l_ankle_pitch: 0.4573, l_ankle_roll: 0.0478, r_hip_yaw: 0.0178, r_hip_roll: 0.0057, r_hip_pitch: 0.3234, r_knee: 0.7573, r_ankle_pitch: 0.3952,
    r_ankle_roll: -0.0263}
- beat: 8.75
  pose: {head_pan: 0.0041, head_tilt: -0.1132, l_shoulder_pitch: -0.0111, l_shoulder_roll: 0.1361, l_elbow: 0.2277, r_shoulder_pitch: -0.0311, r_shoulder_roll: -0.181, r_elbow: 0.3725, l_hip_yaw: 0.0184,
    l_hip_roll: -0.0683, l_hip_pitch: 0.18, l_knee: 0.6748, l_ankle_pitch: 0.4567, l_ankle_roll: 0.0479, r_hip_yaw: 0.0156, r_hip_roll: 0.0057, r_hip_pitch: 0.3236, r_knee: 0.7567, r_ankle_pitch: 0.395,
    r_ankle_roll: -0.0262}
- beat: 8.875
  pose: {head_pan: 0.0038, head_tilt: -0.1134, l_shoulder_pitch: -0.0111, l_shoulder_roll: 0.1353, l_elbow: 0.2274, r_shoulder_pitch: -0.0323, r_shoulder_roll: -0.1816, r_elbow: 0.3751, l_hip_yaw: 0.0166,
    l_hip_roll: -0.0683, l_hip_pitch: 0.1806, l_knee: 0.675, l_ankle_pitch: 0.4564, l_ankle_roll: 0.0479, r_hip_yaw: 0.0138, r_hip_roll: 0.0058, r_hip_pitch: 0.3233, r_knee: 0.7563, r_ankle_pitch: 0.3951,
    r_ankle_roll: -0.0262}
- beat: 9
  pose: {head_pan: 0.0036, head_tilt: -0.1136, l_shoulder_pitch: -0.0114, l_shoulder_roll: 0.1349, l_elbow: 0.2277, r_shoulder_pitch: -0.0332, r_shoulder_roll: -0.1818, r_elbow: 0.3765, l_hip_yaw: 0.0155,
    l_hip_roll: -0.0682, l_hip_pitch: 0.1809, l_knee: 0.6751, l_ankle_pitch: 0.4562, l_ankle_roll: 0.0479, r_hip_yaw: 0.0127, r_hip_roll: 0.0058, r_hip_pitch: 0.3231, r_knee: 0.7561, r_ankle_pitch: 0.3952,
    r_ankle_roll: -0.0262}
- beat: 9.125
  pose: {head_pan: 0.0036, head_tilt: -0.1138, l_shoulder_pitch: -0.0123, l_shoulder_roll: 0.1348, l_elbow: 0.2291, r_shoulder_pitch: -0.0343, r_shoulder_roll: -0.1818, r_elbow: 0.3776, l_hip_yaw: 0.0145,
    l_hip_roll: -0.0682, l_hip_pitch: 0.181, l_knee: 0.6752, l_ankle_pitch: 0.4562, l_ankle_roll: 0.0479, r_hip_yaw: 0.0117, r_hip_roll: 0.0058, r_hip_pitch: 0.3228, r_knee: 0.7561, r_ankle_pitch: 0.3954,
    r_ankle_roll: -0.0262}
- beat: 9.25
  pose: {head_pan: 0.0035, head_tilt: -0.1142, l_shoulder_pitch: -0.0147, l_shoulder_roll: 0.1351, l_elbow: 0.2327, r_shoulder_pitch: -0.0362, r_shoulder_roll: -0.1817, r_elbow: 0.3789, l_hip_yaw: 0.0131,
    l_hip_roll: -0.0683, l_hip_pitch: 0.1811, l_knee: 0.6753, l_ankle_pitch: 0.4561, l_ankle_roll: 0.0479, r_hip_yaw: 0.0102, r_hip_roll: 0.0058, r_hip_pitch: 0.3222, r_knee: 0.756, r_ankle_pitch: 0.3958,
    r_ankle_roll: -0.0262}
- beat: 9.375
  pose: {head_pan: 0.0037, head_tilt: -0.1148, l_shoulder_pitch: -0.0197, l_shoulder_roll: 0.1365, l_elbow: 0.2399, r_shoulder_pitch: -0.0391, r_shoulder_roll: -0.1813, r_elbow: 0.3799, l_hip_yaw: 0.0111,
    l_hip_roll: -0.0683, l_hip_pitch: 0.1808, l_knee: 0.6755, l_ankle_pitch: 0.4562, l_ankle_roll: 0.048, r_hip_yaw: 0.0083, r_hip_roll: 0.0058, r_hip_pitch: 0.3212, r_knee: 0.7561, r_ankle_pitch: 0.3965,
    r_ankle_roll: -0.0262}
- beat: 9.5
  pose: {head_pan: 0.004, head_tilt: -0.1155, l_shoulder_pitch: -0.0226, l_shoulder_roll: 0.1377, l_elbow: 0.2434, r_shoulder_pitch: -0.0417, r_shoulder_roll: -0.1809, r_elbow: 0.3795, l_hip_yaw: 0.0091,
    l_hip_roll: -0.0686, l_hip_pitch: 0.1805, l_knee: 0.6756, l_ankle_pitch: 0.4562, l_ankle_roll: 0.048, r_hip_yaw: 0.0062, r_hip_roll: 0.0055, r_hip_pitch: 0.3201, r_knee: 0.7563, r_ankle_pitch: 0.3973,
    r_ankle_roll: -0.0261}
- beat: 9.625
  pose: {head_pan: 0.0042, head_tilt: -0.1159, l_shoulder_pitch: -0.0218, l_shoulder_roll: 0.1381, l_elbow: 0.2442, r_shoulder_pitch: -0.0424, r_shoulder_roll: -0.1799, r_elbow: 0.376, l_hip_yaw: 0.0079,
    l_hip_roll: -0.0689, l_hip_pitch: 0.1803, l_knee: 0.6756, l_ankle_pitch: 0.4561, l_ankle_roll: 0.0481, r_hip_yaw: 0.005, r_hip_roll: 0.0052, r_hip_pitch: 0.3196, r_knee: 0.7565, r_ankle_pitch: 0.3978,
    r_ankle_roll: -0.0261}
- beat: 9.75
  pose: {head_pan: 0.0044, head_tilt: -0.1161, l_shoulder_pitch: -0.0204, l_shoulder_roll: 0.1385, l_elbow: 0.2453, r_shoulder_pitch: -0.0411, r_shoulder_roll: -0.1783, r_elbow: 0.3703, l_hip_yaw: 0.0079,
    l_hip_roll: -0.069, l_hip_pitch: 0.1802, l_knee: 0.6755, l_ankle_pitch: 0.4561, l_ankle_roll: 0.0481, r_hip_yaw: 0.005, r_hip_roll: 0.0051, r_hip_pitch: 0.3196, r_knee: 0.7567, r_ankle_pitch: 0.3979,
    r_ankle_roll: -0.0261}
- beat: 9.875
  pose: {head_pan: 0.0046, head_tilt: -0.1163, l_shoulder_pitch: -0.0195, l_shoulder_roll: 0.1387, l_elbow: 0.2461, r_shoulder_pitch: -0.0398, r_shoulder_roll: -0.1772, r_elbow: 0.3661, l_hip_yaw: 0.0081,
    l_hip_roll: -0.0691, l_hip_pitch: 0.1801, l_knee: 0.6754, l_ankle_pitch: 0.456, l_ankle_roll: 0.0481, r_hip_yaw: 0.0052, r_hip_roll: 0.005, r_hip_pitch: 0.3197, r_knee: 0.7568, r_ankle_pitch: 0.3979,
    r_ankle_roll: -0.0261}
- beat: 10
  pose: {head_pan: 0.0047, head_tilt: -0.1164, l_shoulder_pitch: -0.0191, l_shoulder_roll: 0.1387, l_elbow: 0.2466, r_shoulder_pitch: -0.039, r_shoulder_roll: -0.1765, r_elbow: 0.3637, l_hip_yaw: 0.0084,
    l_hip_roll: -0.0691, l_hip_pitch: 0.18, l_knee: 0.6754, l_ankle_pitch: 0.456, l_ankle_roll: 0.0481, r_hip_yaw: 0.0054, r_hip_roll: 0.005, r_hip_pitch: 0.3198, r_knee: 0.7569, r_ankle_pitch: 0.3979,
    r_ankle_roll: -0.0261}
- beat: 10.125
  pose: {head_pan: 0.0049, head_tilt: -0.1166, l_shoulder_pitch: -0.0187, l_shoulder_roll: 0.1386, l_elbow: 0.2472, r_shoulder_pitch: -0.0384, r_shoulder_roll: -0.1759, r_elbow: 0.3616, l_hip_yaw: 0.0086,
    l_hip_roll: -0.0692, l_hip_pitch: 0.1799, l_knee: 0.6753, l_ankle_pitch: 0.456, l_ankle_roll: 0.0481, r_hip_yaw: 0.0056, r_hip_roll: 0.0049, r_hip_pitch: 0.3199, r_knee: 0.757, r_ankle_pitch: 0.3979,
    r_ankle_roll: -0.0261}
- beat: 10.25
  pose: {head_pan: 0.0054, head_tilt: -0.117, l_shoulder_pitch: -0.0179, l_shoulder_roll: 0.1383, l_elbow: 0.2485, r_shoulder_pitch: -0.0378, r_shoulder_roll: -0.1752, r_elbow: 0.3585, l_hip_yaw: 0.0088,
    l_hip_roll: -0.0694, l_hip_pitch: 0.1797, l_knee: 0.6752, l_ankle_pitch: 0.456, l_ankle_roll: 0.0482, r_hip_yaw: 0.0059, r_hip_roll: 0.0047, r_hip_pitch: 0.3199, r_knee: 0.7572, r_ankle_pitch: 0.398,
    r_ankle_roll: -0.026}
- beat: 10.375
  pose: {head_pan: 0.0063, head_tilt: -0.1174, l_shoulder_pitch: -0.0159, l_shoulder_roll: 0.1376, l_elbow: 0.2509, r_shoulder_pitch: -0.0379, r_shoulder_roll: -0.1747, r_elbow: 0.3551, l_hip_yaw: 0.0087,
    l_hip_roll: -0.07, l_hip_pitch: 0.1793, l_knee: 0.6749, l_ankle_pitch: 0.4559, l_ankle_roll: 0.0483, r_hip_yaw: 0.0058, r_hip_roll: 0.0041, r_hip_pitch: 0.3198, r_knee: 0.7577, r_ankle_pitch: 0.3983,
    r_ankle_roll: -0.0258}
- beat: 10.5
  pose: {head_pan: 0.0078, head_tilt: -0.1174, l_shoulder_pitch: -0.0128, l_shoulder_roll: 0.1365, l_elbow: 0.2543, r_shoulder_pitch: -0.0396, r_shoulder_roll: -0.1748, r_elbow: 0.354, l_hip_yaw: 0.0077,
    l_hip_roll: -0.0711, l_hip_pitch: 0.1788, l_knee: 0.6745, l_ankle_pitch: 0.4556, l_ankle_roll: 0.0487, r_hip_yaw: 0.0047, r_hip_roll: 0.003, r_hip_pitch: 0.3195, r_knee: 0.7586, r_ankle_pitch: 0.399,
    r_ankle_roll: -0.0254}
- beat: 10.625
  pose: {head_pan: 0.0095, head_tilt: -0.1171, l_shoulder_pitch: -0.0103, l_shoulder_roll: 0.1355, l_elbow: 0.2576, r_shoulder_pitch: -0.0423, r_shoulder_roll: -0.1755, r_elbow: 0.3561, l_hip_yaw: 0.0058,
    l_hip_roll: -0.0722, l_hip_pitch: 0.1786, l_knee: 0.6741, l_ankle_pitch: 0.4551, l_ankle_roll: 0.0491, r_hip_yaw: 0.0028, r_hip_roll: 0.0019, r_hip_pitch: 0.3192, r_knee: 0.7593, r_ankle_pitch: 0.3998,
    r_ankle_roll: -0.025}
- beat: 10.75
  pose: {head_pan: 0.0106, head_tilt: -0.1169, l_shoulder_pitch: -0.0072, l_shoulder_roll: 0.1353, l_elbow: 0.2587, r_shoulder_pitch: -0.0441, r_shoulder_roll: -0.1759, r_elbow: 0.3569, l_hip_yaw: 0.0031,
    l_hip_roll: -0.073, l_hip_pitch: 0.1789, l_knee: 0.6739, l_ankle_pitch: 0.4545, l_ankle_roll: 0.0494, r_hip_yaw: 0.0001, r_hip_roll: 0.001, r_hip_pitch: 0.3188, r_knee: 0.7597, r_ankle_pitch: 0.4005,
    r_ankle_roll: -0.0247}
- beat: 10.875
  pose: {head_pan: 0.0111, head_tilt: -0.1168, l_shoulder_pitch: -0.0046, l_shoulder_roll: 0.1355, l_elbow: 0.2588, r_shoulder_pitch: -0.0444, r_shoulder_roll: -0.1756, r_elbow: 0.3555, l_hip_yaw: 0.0009,
    l_hip_roll: -0.0735, l_hip_pitch: 0.1792, l_knee: 0.6738, l_ankle_pitch: 0.454, l_ankle_roll: 0.0496, r_hip_yaw: -0.0021, r_hip_roll: 0.0005, r_hip_pitch: 0.3185, r_knee: 0.7598, r_ankle_pitch: 0.4009,
    r_ankle_roll: -0.0245}
- beat: 11
  pose: {head_pan: 0.0113, head_tilt: -0.1168, l_shoulder_pitch: -0.003, l_shoulder_roll: 0.1357, l_elbow: 0.2588, r_shoulder_pitch: -0.0442, r_shoulder_roll: -0.1752, r_elbow: 0.3538, l_hip_yaw: -0.0005,
    l_hip_roll: -0.0738, l_hip_pitch: 0.1795, l_knee: 0.6737, l_ankle_pitch: 0.4537, l_ankle_roll: 0.0497, r_hip_yaw: -0.0035, r_hip_roll: 0.0002, r_hip_pitch: 0.3183, r_knee: 0.7599, r_ankle_pitch: 0.4012,
    r_ankle_roll: -0.0244}
- beat: 11.125
  pose: {head_pan: 0.0115, head_tilt: -0.1166, l_shoulder_pitch: -0.0016, l_shoulder_roll: 0.1358, l_elbow: 0.2589, r_shoulder_pitch: -0.0433, r_shoulder_roll: -0.1743, r_elbow: 0.3509, l_hip_yaw: -0.0019,
    l_hip_roll: -0.0741, l_hip_pitch: 0.1799, l_knee: 0.6737, l_ankle_pitch: 0.4534, l_ankle_roll: 0.0497, r_hip_yaw: -0.0049, r_hip_roll: -0.0, r_hip_pitch: 0.3182, r_knee: 0.7599, r_ankle_pitch: 0.4013,
    r_ankle_roll: -0.0244}
- beat: 11.25
  pose: {head_pan: 0.0117, head_tilt: -0.1162, l_shoulder_pitch: 0.0003, l_shoulder_roll: 0.136, l_elbow: 0.2595, r_shoulder_pitch: -0.0413, r_shoulder_roll: -0.1724, r_elbow: 0.3445, l_hip_yaw: -0.0043,
    l_hip_roll: -0.0743, l_hip_pitch: 0.1807, l_knee: 0.6737, l_ankle_pitch: 0.4528, l_ankle_roll: 0.0498, r_hip_yaw: -0.0073, r_hip_roll: -0.0003, r_hip_pitch: 0.3181, r_knee: 0.7597, r_ankle_pitch: 0.4015,
    r_ankle_roll: -0.0243}
- beat: 11.375
  pose: {head_pan: 0.0118, head_tilt: -0.1154, l_shoulder_pitch: 0.0016, l_shoulder_roll: 0.1367, l_elbow: 0.2626, r_shoulder_pitch: -0.037, r_shoulder_roll: -0.1687, r_elbow: 0.3323, l_hip_yaw: -0.0079,
    l_hip_roll: -0.0746, l_hip_pitch: 0.1823, l_knee: 0.6738, l_ankle_pitch: 0.4518, l_ankle_roll: 0.0498, r_hip_yaw: -0.0108, r_hip_roll: -0.0005, r_hip_pitch: 0.3181, r_knee: 0.7593, r_ankle_pitch: 0.4016,
    r_ankle_roll: -0.0243}
- beat: 11.5
  pose: {head_pan: 0.0119, head_tilt: -0.1144, l_shoulder_pitch: -0.0008, l_shoulder_roll: 0.138, l_elbow: 0.2713, r_shoulder_pitch: -0.0338, r_shoulder_roll: -0.165, r_elbow: 0.3216, l_hip_yaw: -0.0119,
    l_hip_roll: -0.0749, l_hip_pitch: 0.1839, l_knee: 0.6737, l_ankle_pitch: 0.4508, l_ankle_roll: 0.0498, r_hip_yaw: -0.0148, r_hip_roll: -0.0009, r_hip_pitch: 0.3182, r_knee: 0.7589, r_ankle_pitch: 0.4018,
    r_ankle_roll: -0.0242}
- beat: 11.625
  pose: {head_pan: 0.0125, head_tilt: -0.1137, l_shoulder_pitch: -0.004, l_shoulder_roll: 0.1387, l_elbow: 0.2796, r_shoulder_pitch: -0.0353, r_shoulder_roll: -0.164, r_elbow: 0.3211, l_hip_yaw: -0.0155,
    l_hip_roll: -0.0757, l_hip_pitch: 0.1851, l_knee: 0.6733, l_ankle_pitch: 0.4497, l_ankle_roll: 0.0501, r_hip_yaw: -0.0183, r_hip_roll: -0.0017, r_hip_pitch: 0.3183, r_knee: 0.759, r_ankle_pitch: 0.4023,
    r_ankle_roll: -0.0239}
- beat: 11.75
  pose: {head_pan: 0.0129, head_tilt: -0.113, l_shoulder_pitch: -0.0056, l_shoulder_roll: 0.1384, l_elbow: 0.2825, r_shoulder_pitch: -0.0378, r_shoulder_roll: -0.1641, r_elbow: 0.3241, l_hip_yaw: -0.0178,
    l_hip_roll: -0.0765, l_hip_pitch: 0.186, l_knee: 0.6729, l_ankle_pitch: 0.449, l_ankle_roll: 0.0503, r_hip_yaw: -0.0206, r_hip_roll: -0.0025, r_hip_pitch: 0.3186, r_knee: 0.7591, r_ankle_pitch: 0.4026,
    r_ankle_roll: -0.0236}
- beat: 11.875
  pose: {head_pan: 0.0131, head_tilt: -0.1124, l_shoulder_pitch: -0.0064, l_shoulder_roll: 0.1379, l_elbow: 0.2828, r_shoulder_pitch: -0.039, r_shoulder_roll: -0.1643, r_elbow: 0.3264, l_hip_yaw: -0.0189,
    l_hip_roll: -0.0769, l_hip_pitch: 0.1865, l_knee: 0.6727, l_ankle_pitch: 0.4485, l_ankle_roll: 0.0505, r_hip_yaw: -0.0216, r_hip_roll: -0.0029, r_hip_pitch: 0.3189, r_knee: 0.7591, r_ankle_pitch: 0.4027,
    r_ankle_roll: -0.0235}
- beat: 12
  pose: {head_pan: 0.0132, head_tilt: -0.112, l_shoulder_pitch: -0.0068, l_shoulder_roll: 0.1374, l_elbow: 0.2827, r_shoulder_pitch: -0.0396, r_shoulder_roll: -0.1644, r_elbow: 0.3277, l_hip_yaw: -0.0193,
    l_hip_roll: -0.0771, l_hip_pitch: 0.1868, l_knee: 0.6725, l_ankle_pitch: 0.4483, l_ankle_roll: 0.0506, r_hip_yaw: -0.0221, r_hip_roll: -0.0031, r_hip_pitch: 0.3191, r_knee: 0.7591, r_ankle_pitch: 0.4028,
    r_ankle_roll: -0.0234}
- beat: 12.125
  pose: {head_pan: 0.0133, head_tilt: -0.1115, l_shoulder_pitch: -0.0071, l_shoulder_roll: 0.1369, l_elbow: 0.2822, r_shoulder_pitch: -0.04, r_shoulder_roll: -0.1645, r_elbow: 0.329, l_hip_yaw: -0.0197,
    l_hip_roll: -0.0772, l_hip_pitch: 0.1871, l_knee: 0.6724, l_ankle_pitch: 0.4481, l_ankle_roll: 0.0506, r_hip_yaw: -0.0224, r_hip_roll: -0.0033, r_hip_pitch: 0.3193, r_knee: 0.7591, r_ankle_pitch: 0.4027,
    r_ankle_roll: -0.0233}
- beat: 12.25
  pose: {head_pan: 0.0133, head_tilt: -0.1107, l_shoulder_pitch: -0.0075, l_shoulder_roll: 0.1361, l_elbow: 0.2812, r_shoulder_pitch: -0.0405, r_shoulder_roll: -0.1645, r_elbow: 0.3307, l_hip_yaw: -0.0202,
    l_hip_roll: -0.0774, l_hip_pitch: 0.1876, l_knee: 0.6723, l_ankle_pitch: 0.4478, l_ankle_roll: 0.0507, r_hip_yaw: -0.0229, r_hip_roll: -0.0035, r_hip_pitch: 0.3197, r_knee: 0.7591, r_ankle_pitch: 0.4026,
    r_ankle_roll: -0.0232}
- beat: 12.375
  pose: {head_pan: 0.0133, head_tilt: -0.1096, l_shoulder_pitch: -0.0077, l_shoulder_roll: 0.1348, l_elbow: 0.2795, r_shoulder_pitch: -0.0407, r_shoulder_roll: -0.164, r_elbow: 0.3309, l_hip_yaw: -0.0209,
    l_hip_roll: -0.0775, l_hip_pitch: 0.1884, l_knee: 0.6721, l_ankle_pitch: 0.4474, l_ankle_roll: 0.0508, r_hip_yaw: -0.0236, r_hip_roll: -0.0036, r_hip_pitch: 0.3202, r_knee: 0.7589, r_ankle_pitch: 0.4025,
    r_ankle_roll: -0.0232}
- beat: 12.5
  pose: {head_pan: 0.0133, head_tilt: -0.1089, l_shoulder_pitch: -0.0078, l_shoulder_roll: 0.1335, l_elbow: 0.2784, r_shoulder_pitch: -0.0385, r_shoulder_roll: -0.1622, r_elbow: 0.3239, l_hip_yaw: -0.0216,
    l_hip_roll: -0.0776, l_hip_pitch: 0.189, l_knee: 0.672, l_ankle_pitch: 0.447, l_ankle_roll: 0.0508, r_hip_yaw: -0.0242, r_hip_roll: -0.0037, r_hip_pitch: 0.3206, r_knee: 0.7587, r_ankle_pitch: 0.4023,
    r_ankle_roll: -0.0231}
- beat: 12.625
  pose: {head_pan: 0.0134, head_tilt: -0.1081, l_shoulder_pitch: -0.0084, l_shoulder_roll: 0.1325, l_elbow: 0.278, r_shoulder_pitch: -0.0338, r_shoulder_roll: -0.1594, r_elbow: 0.3109, l_hip_yaw: -0.0219,
    l_hip_roll: -0.0777, l_hip_pitch: 0.1895, l_knee: 0.6718, l_ankle_pitch: 0.4468, l_ankle_roll: 0.0508, r_hip_yaw: -0.0246, r_hip_roll: -0.0039, r_hip_pitch: 0.3209, r_knee: 0.7587, r_ankle_pitch: 0.4022,
    r_ankle_roll: -0.0231}
- beat: 12.75
  pose: {head_pan: 0.0134, head_tilt: -0.107, l_shoulder_pitch: -0.0094, l_shoulder_roll: 0.1321, l_elbow: 0.2779, r_shoulder_pitch: -0.0299, r_shoulder_roll: -0.1571, r_elbow: 0.2999, l_hip_yaw: -0.0219,
    l_hip_roll: -0.0778, l_hip_pitch: 0.1896, l_knee: 0.6717, l_ankle_pitch: 0.4467, l_ankle_roll: 0.0508, r_hip_yaw: -0.0245, r_hip_roll: -0.0039, r_hip_pitch: 0.3212, r_knee: 0.7587, r_ankle_pitch: 0.4022,
    r_ankle_roll: -0.0231}
- beat: 12.875
  pose: {head_pan: 0.0134, head_tilt: -0.1061, l_shoulder_pitch: -0.0104, l_shoulder_roll: 0.1321, l_elbow: 0.278, r_shoulder_pitch: -0.0284, r_shoulder_roll: -0.1562, r_elbow: 0.2947, l_hip_yaw: -0.0217,
    l_hip_roll: -0.0778, l_hip_pitch: 0.1895, l_knee: 0.6716, l_ankle_pitch: 0.4467, l_ankle_roll: 0.0508, r_hip_yaw: -0.0243, r_hip_roll: -0.004, r_hip_pitch: 0.3212, r_knee: 0.7588, r_ankle_pitch: 0.4022,
    r_ankle_roll: -0.0232}
- beat: 13
  pose: {head_pan: 0.0133, head_tilt: -0.1055, l_shoulder_pitch: -0.011, l_shoulder_roll: 0.1322, l_elbow: 0.2782, r_shoulder_pitch: -0.028, r_shoulder_roll: -0.1559, r_elbow: 0.2926, l_hip_yaw: -0.0216,
    l_hip_roll: -0.0779, l_hip_pitch: 0.1895, l_knee: 0.6716, l_ankle_pitch: 0.4467, l_ankle_roll: 0.0508, r_hip_yaw: -0.0242, r_hip_roll: -0.004, r_hip_pitch: 0.3212, r_knee: 0.7588, r_ankle_pitch: 0.4022,
    r_ankle_roll: -0.0232}
- beat: 13.125
  pose: {head_pan: 0.0132, head_tilt: -0.105, l_shoulder_pitch: -0.0117, l_shoulder_roll: 0.1323, l_elbow: 0.2784, r_shoulder_pitch: -0.0282, r_shoulder_roll: -0.156, r_elbow: 0.2919, l_hip_yaw: -0.0216,
    l_hip_roll: -0.0779, l_hip_pitch: 0.1893, l_knee: 0.6716, l_ankle_pitch: 0.4468, l_ankle_roll: 0.0508, r_hip_yaw: -0.0242, r_hip_roll: -0.004, r_hip_pitch: 0.3212, r_knee: 0.7589, r_ankle_pitch: 0.4023,
    r_ankle_roll: -0.0231}
- beat: 13.25
  pose: {head_pan: 0.0131, head_tilt: -0.1041, l_shoulder_pitch: -0.0128, l_shoulder_roll: 0.1325, l_elbow: 0.279, r_shoulder_pitch: -0.0293, r_shoulder_roll: -0.1564, r_elbow: 0.2922, l_hip_yaw: -0.0215,
    l_hip_roll: -0.078, l_hip_pitch: 0.189, l_knee: 0.6716, l_ankle_pitch: 0.4469, l_ankle_roll: 0.0508, r_hip_yaw: -0.0242, r_hip_roll: -0.0041, r_hip_pitch: 0.321, r_knee: 0.759, r_ankle_pitch: 0.4025,
    r_ankle_roll: -0.0231}
- beat: 13.375
  pose: {head_pan: 0.0129, head_tilt: -0.1031, l_shoulder_pitch: -0.0146, l_shoulder_roll: 0.1327, l_elbow: 0.2799, r_shoulder_pitch: -0.0323, r_shoulder_roll: -0.1574, r_elbow: 0.295, l_hip_yaw: -0.0215,
    l_hip_roll: -0.0782, l_hip_pitch: 0.1883, l_knee: 0.6715, l_ankle_pitch: 0.4472, l_ankle_roll: 0.0509, r_hip_yaw: -0.0241, r_hip_roll: -0.0043, r_hip_pitch: 0.3204, r_knee: 0.7594, r_ankle_pitch: 0.403,
    r_ankle_roll: -0.023}
- beat: 13.5
  pose: {head_pan: 0.013, head_tilt: -0.1026, l_shoulder_pitch: -0.0166, l_shoulder_roll: 0.1327, l_elbow: 0.281, r_shoulder_pitch: -0.0344, r_shoulder_roll: -0.1584, r_elbow: 0.2962, l_hip_yaw: -0.0209,
    l_hip_roll: -0.0786, l_hip_pitch: 0.1871, l_knee: 0.6714, l_ankle_pitch: 0.4476, l_ankle_roll: 0.051, r_hip_yaw: -0.0236, r_hip_roll: -0.0047, r_hip_pitch: 0.3198, r_knee: 0.76, r_ankle_pitch: 0.4037,
    r_ankle_roll: -0.0229}
- beat: 13.625
  pose: {head_pan: 0.0133, head_tilt: -0.1028, l_shoulder_pitch: -0.0182, l_shoulder_roll: 0.1326, l_elbow: 0.2819, r_shoulder_pitch: -0.0327, r_shoulder_roll: -0.1588, r_elbow: 0.2906, l_hip_yaw: -0.0203,
    l_hip_roll: -0.0792, l_hip_pitch: 0.1857, l_knee: 0.6712, l_ankle_pitch: 0.448, l_ankle_roll: 0.0513, r_hip_yaw: -0.0231, r_hip_roll: -0.0054, r_hip_pitch: 0.3191, r_knee: 0.7609, r_ankle_pitch: 0.4044,
    r_ankle_roll: -0.0227}
- beat: 13.75
  pose: {head_pan: 0.0137, head_tilt: -0.1031, l_shoulder_pitch: -0.0192, l_shoulder_roll: 0.1322, l_elbow: 0.2824, r_shoulder_pitch: -0.03, r_shoulder_roll: -0.1586, r_elbow: 0.2841, l_hip_yaw: -0.0198,
    l_hip_roll: -0.0798, l_hip_pitch: 0.1846, l_knee: 0.671, l_ankle_pitch: 0.4483, l_ankle_roll: 0.0514, r_hip_yaw: -0.0226, r_hip_roll: -0.0059, r_hip_pitch: 0.3186, r_knee: 0.7617, r_ankle_pitch: 0.4051,
    r_ankle_roll: -0.0225}
- beat: 13.875
  pose: {head_pan: 0.0139, head_tilt: -0.1032, l_shoulder_pitch: -0.0197, l_shoulder_roll: 0.1318, l_elbow: 0.2827, r_shoulder_pitch: -0.0281, r_shoulder_roll: -0.1581, r_elbow: 0.2801, l_hip_yaw: -0.0195,
    l_hip_roll: -0.0801, l_hip_pitch: 0.184, l_knee: 0.6708, l_ankle_pitch: 0.4484, l_ankle_roll: 0.0515, r_hip_yaw: -0.0224, r_hip_roll: -0.0062, r_hip_pitch: 0.3184, r_knee: 0.7621, r_ankle_pitch: 0.4053,
    r_ankle_roll: -0.0224}
- beat: 14
  pose: {head_pan: 0.014, head_tilt: -0.1031, l_shoulder_pitch: -0.0198, l_shoulder_roll: 0.1316, l_elbow: 0.2829, r_shoulder_pitch: -0.0269, r_shoulder_roll: -0.1578, r_elbow: 0.2779, l_hip_yaw: -0.0194,
    l_hip_roll: -0.0802, l_hip_pitch: 0.1838, l_knee: 0.6708, l_ankle_pitch: 0.4484, l_ankle_roll: 0.0516, r_hip_yaw: -0.0222, r_hip_roll: -0.0063, r_hip_pitch: 0.3183, r_knee: 0.7622, r_ankle_pitch: 0.4054,
    r_ankle_roll: -0.0224}
- beat: 14.125
  pose: {head_pan: 0.0141, head_tilt: -0.1029, l_shoulder_pitch: -0.0197, l_shoulder_roll: 0.1313, l_elbow: 0.2831, r_shoulder_pitch: -0.0255, r_shoulder_roll: -0.1573, r_elbow: 0.2758, l_hip_yaw: -0.0193,
    l_hip_roll: -0.0803, l_hip_pitch: 0.1837, l_knee: 0.6708, l_ankle_pitch: 0.4484, l_ankle_roll: 0.0516, r_hip_yaw: -0.0221, r_hip_roll: -0.0064, r_hip_pitch: 0.3183, r_knee: 0.7623, r_ankle_pitch: 0.4055,
    r_ankle_roll: -0.0223}
- beat: 14.25
  pose: {head_pan: 0.0142, head_tilt: -0.1024, l_shoulder_pitch: -0.0193, l_shoulder_roll: 0.1309, l_elbow: 0.2834, r_shoulder_pitch: -0.0231, r_shoulder_roll: -0.1565, r_elbow: 0.2725, l_hip_yaw: -0.0193,
    l_hip_roll: -0.0803, l_hip_pitch: 0.1836, l_knee: 0.6708, l_ankle_pitch: 0.4484, l_ankle_roll: 0.0516, r_hip_yaw: -0.0221, r_hip_roll: -0.0065, r_hip_pitch: 0.3183, r_knee: 0.7624, r_ankle_pitch: 0.4055,
    r_ankle_roll: -0.0223}
- beat: 14.375
  pose: {head_pan: 0.0144, head_tilt: -0.1014, l_shoulder_pitch: -0.0181, l_shoulder_roll: 0.1302, l_elbow: 0.2847, r_shoulder_pitch: -0.0197, r_shoulder_roll: -0.1554, r_elbow: 0.2685, l_hip_yaw: -0.0199,
    l_hip_roll: -0.0802, l_hip_pitch: 0.1837, l_knee: 0.6709, l_ankle_pitch: 0.4483, l_ankle_roll: 0.0516, r_hip_yaw: -0.0228, r_hip_roll: -0.0064, r_hip_pitch: 0.318, r_knee: 0.7623, r_ankle_pitch: 0.4055,
    r_ankle_roll: -0.0224}
- beat: 14.5
  pose: {head_pan: 0.0143, head_tilt: -0.1015, l_shoulder_pitch: -0.0175, l_shoulder_roll: 0.1304, l_elbow: 0.2901, r_shoulder_pitch: -0.0205, r_shoulder_roll: -0.1547, r_elbow: 0.2692, l_hip_yaw: -0.0235,
    l_hip_roll: -0.0796, l_hip_pitch: 0.1837, l_knee: 0.672, l_ankle_pitch: 0.4486, l_ankle_roll: 0.0514, r_hip_yaw: -0.0264, r_hip_roll: -0.0057, r_hip_pitch: 0.3159, r_knee: 0.7617, r_ankle_pitch: 0.4062,
    r_ankle_roll: -0.0226}
- beat: 14.625
  pose: {head_pan: 0.0136, head_tilt: -0.105, l_shoulder_pitch: -0.0187, l_shoulder_roll: 0.1327, l_elbow: 0.302, r_shoulder_pitch: -0.0286, r_shoulder_roll: -0.155, r_elbow: 0.277, l_hip_yaw: -0.031, l_hip_roll: -0.0787,
    l_hip_pitch: 0.1828, l_knee: 0.6739, l_ankle_pitch: 0.4492, l_ankle_roll: 0.0511, r_hip_yaw: -0.034, r_hip_roll: -0.0049, r_hip_pitch: 0.311, r_knee: 0.761, r_ankle_pitch: 0.4083, r_ankle_roll: -0.0228}
- beat: 14.75
  pose: {head_pan: 0.0132, head_tilt: -0.1093, l_shoulder_pitch: -0.0196, l_shoulder_roll: 0.1356, l_elbow: 0.3107, r_shoulder_pitch: -0.0356, r_shoulder_roll: -0.1559, r_elbow: 0.2829, l_hip_yaw: -0.0384,
    l_hip_roll: -0.0784, l_hip_pitch: 0.1821, l_knee: 0.6753, l_ankle_pitch: 0.4495, l_ankle_roll: 0.051, r_hip_yaw: -0.0416, r_hip_roll: -0.0047, r_hip_pitch: 0.3067, r_knee: 0.7606, r_ankle_pitch: 0.4104,
    r_ankle_roll: -0.0228}
- beat: 14.875
  pose: {head_pan: 0.0132, head_tilt: -0.112, l_shoulder_pitch: -0.02, l_shoulder_roll: 0.137, l_elbow: 0.3132, r_shoulder_pitch: -0.0381, r_shoulder_roll: -0.1565, r_elbow: 0.2844, l_hip_yaw: -0.0428,
    l_hip_roll: -0.0784, l_hip_pitch: 0.1819, l_knee: 0.676, l_ankle_pitch: 0.4496, l_ankle_roll: 0.051, r_hip_yaw: -0.0461, r_hip_roll: -0.0048, r_hip_pitch: 0.3045, r_knee: 0.7604, r_ankle_pitch: 0.4116,
    r_ankle_roll: -0.0227}
- beat: 15
  pose: {head_pan: 0.0133, head_tilt: -0.1135, l_shoulder_pitch: -0.0205, l_shoulder_roll: 0.1376, l_elbow: 0.3137, r_shoulder_pitch: -0.0387, r_shoulder_roll: -0.1567, r_elbow: 0.2843, l_hip_yaw: -0.0452,
    l_hip_roll: -0.0785, l_hip_pitch: 0.1818, l_knee: 0.6763, l_ankle_pitch: 0.4495, l_ankle_roll: 0.051, r_hip_yaw: -0.0486, r_hip_roll: -0.0049, r_hip_pitch: 0.3033, r_knee: 0.7604, r_ankle_pitch: 0.4122,
    r_ankle_roll: -0.0226}
- beat: 15.125
  pose: {head_pan: 0.0135, head_tilt: -0.115, l_shoulder_pitch: -0.0218, l_shoulder_roll: 0.1378, l_elbow: 0.3139, r_shoulder_pitch: -0.0384, r_shoulder_roll: -0.1568, r_elbow: 0.2831, l_hip_yaw: -0.0475,
    l_hip_roll: -0.0787, l_hip_pitch: 0.1817, l_knee: 0.6766, l_ankle_pitch: 0.4495, l_ankle_roll: 0.0511, r_hip_yaw: -0.0508, r_hip_roll: -0.0051, r_hip_pitch: 0.3023, r_knee: 0.7604, r_ankle_pitch: 0.4129,
    r_ankle_roll: -0.0225}
- beat: 15.25
  pose: {head_pan: 0.0137, head_tilt: -0.1176, l_shoulder_pitch: -0.0253, l_shoulder_roll: 0.1378, l_elbow: 0.3151, r_shoulder_pitch: -0.0375, r_shoulder_roll: -0.157, r_elbow: 0.2803, l_hip_yaw: -0.0511,
    l_hip_roll: -0.0791, l_hip_pitch: 0.1813, l_knee: 0.6769, l_ankle_pitch: 0.4494, l_ankle_roll: 0.0513, r_hip_yaw: -0.0545, r_hip_roll: -0.0056, r_hip_pitch: 0.3005, r_knee: 0.7606, r_ankle_pitch: 0.414,
    r_ankle_roll: -0.0223}
- beat: 15.375
  pose: {head_pan: 0.0143, head_tilt: -0.1219, l_shoulder_pitch: -0.0335, l_shoulder_roll: 0.1378, l_elbow: 0.3212, r_shoulder_pitch: -0.036, r_shoulder_roll: -0.1573, r_elbow: 0.2764, l_hip_yaw: -0.0568,
    l_hip_roll: -0.0801, l_hip_pitch: 0.1807, l_knee: 0.6772, l_ankle_pitch: 0.4492, l_ankle_roll: 0.0516, r_hip_yaw: -0.0603, r_hip_roll: -0.0067, r_hip_pitch: 0.2978, r_knee: 0.761, r_ankle_pitch: 0.4161,
    r_ankle_roll: -0.0218}
- beat: 15.5
  pose: {head_pan: 0.0149, head_tilt: -0.1268, l_shoulder_pitch: -0.0454, l_shoulder_roll: 0.139, l_elbow: 0.3358, r_shoulder_pitch: -0.0354, r_shoulder_roll: -0.1579, r_elbow: 0.2784, l_hip_yaw: -0.0646,
    l_hip_roll: -0.0814, l_hip_pitch: 0.1812, l_knee: 0.6774, l_ankle_pitch: 0.4483, l_ankle_roll: 0.052, r_hip_yaw: -0.0681, r_hip_roll: -0.0083, r_hip_pitch: 0.2955, r_knee: 0.7613, r_ankle_pitch: 0.418,
    r_ankle_roll: -0.0212}
- beat: 15.625
  pose: {head_pan: 0.0153, head_tilt: -0.1297, l_shoulder_pitch: -0.0584, l_shoulder_roll: 0.1388, l_elbow: 0.3529, r_shoulder_pitch: -0.0359, r_shoulder_roll: -0.1594, r_elbow: 0.2842, l_hip_yaw: -0.0727,
    l_hip_roll: -0.0829, l_hip_pitch: 0.183, l_knee: 0.6771, l_ankle_pitch: 0.4467, l_ankle_roll: 0.0526, r_hip_yaw: -0.0761, r_hip_roll: -0.01, r_hip_pitch: 0.2946, r_knee: 0.7613, r_ankle_pitch: 0.4194,
    r_ankle_roll: -0.0204}
- beat: 15.75
  pose: {head_pan: 0.0155, head_tilt: -0.1311, l_shoulder_pitch: -0.0685, l_shoulder_roll: 0.1375, l_elbow: 0.3628, r_shoulder_pitch: -0.0373, r_shoulder_roll: -0.1611, r_elbow: 0.2872, l_hip_yaw: -0.0784,
    l_hip_roll: -0.0841, l_hip_pitch: 0.1843, l_knee: 0.6768, l_ankle_pitch: 0.4455, l_ankle_roll: 0.053, r_hip_yaw: -0.0818, r_hip_roll: -0.0114, r_hip_pitch: 0.2939, r_knee: 0.7613, r_ankle_pitch: 0.4205,
    r_ankle_roll: -0.0198}
- beat: 15.875
  pose: {head_pan: 0.0156, head_tilt: -0.1317, l_shoulder_pitch: -0.0741, l_shoulder_roll: 0.1364, l_elbow: 0.3663, r_shoulder_pitch: -0.0378, r_shoulder_roll: -0.1621, r_elbow: 0.2877, l_hip_yaw: -0.0814,
    l_hip_roll: -0.0848, l_hip_pitch: 0.1851, l_knee: 0.6766, l_ankle_pitch: 0.4449, l_ankle_roll: 0.0533, r_hip_yaw: -0.0848, r_hip_roll: -0.0121, r_hip_pitch: 0.2938, r_knee: 0.7614, r_ankle_pitch: 0.4211,
    r_ankle_roll: -0.0194}
- beat: 16
  pose: {head_pan: 0.0156, head_tilt: -0.132, l_shoulder_pitch: -0.0773, l_shoulder_roll: 0.1357, l_elbow: 0.3675, r_shoulder_pitch: -0.0378, r_shoulder_roll: -0.1626, r_elbow: 0.2874, l_hip_yaw: -0.083,
    l_hip_roll: -0.0851, l_hip_pitch: 0.1856, l_knee: 0.6765, l_ankle_pitch: 0.4445, l_ankle_roll: 0.0534, r_hip_yaw: -0.0863, r_hip_roll: -0.0125, r_hip_pitch: 0.2938, r_knee: 0.7614, r_ankle_pitch: 0.4213,
    r_ankle_roll: -0.0192}
