# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_065_068
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 65-68, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0084, head_tilt: -0.2909, l_shoulder_pitch: 0.024, l_shoulder_roll: 0.2318, l_elbow: 2.1526, r_shoulder_pitch: -0.0285, r_shoulder_roll: -0.2212, r_elbow: 2.0982, l_hip_yaw: -0.0165,
    l_hip_roll: 0.0494, l_hip_pitch: 0.069, l_knee: 0.659, l_ankle_pitch: 0.5435, l_ankle_roll: -0.0592, r_hip_yaw: -0.0105, r_hip_roll: -0.0784, r_hip_pitch: 0.4357, r_knee: 0.7712, r_ankle_pitch: 0.289,
    r_ankle_roll: 0.0687}
- beat: 0.125
  pose: {head_pan: 0.0084, head_tilt: -0.2911, l_shoulder_pitch: 0.0236, l_shoulder_roll: 0.2324, l_elbow: 2.1538, r_shoulder_pitch: -0.0303, r_shoulder_roll: -0.2214, r_elbow: 2.099, l_hip_yaw: -0.0163,
    l_hip_roll: 0.0494, l_hip_pitch: 0.0687, l_knee: 0.6589, l_ankle_pitch: 0.5436, l_ankle_roll: -0.0592, r_hip_yaw: -0.0103, r_hip_roll: -0.0784, r_hip_pitch: 0.4356, r_knee: 0.7714, r_ankle_pitch: 0.2891,
    r_ankle_roll: 0.0687}
- beat: 0.25
  pose: {head_pan: 0.0084, head_tilt: -0.2915, l_shoulder_pitch: 0.023, l_shoulder_roll: 0.2333, l_elbow: 2.1559, r_shoulder_pitch: -0.0333, r_shoulder_roll: -0.2218, r_elbow: 2.1005, l_hip_yaw: -0.016,
    l_hip_roll: 0.0493, l_hip_pitch: 0.0683, l_knee: 0.6588, l_ankle_pitch: 0.5438, l_ankle_roll: -0.0592, r_hip_yaw: -0.01, r_hip_roll: -0.0784, r_hip_pitch: 0.4355, r_knee: 0.7717, r_ankle_pitch: 0.2894,
    r_ankle_roll: 0.0688}
- beat: 0.375
  pose: {head_pan: 0.0085, head_tilt: -0.2918, l_shoulder_pitch: 0.0221, l_shoulder_roll: 0.2345, l_elbow: 2.1589, r_shoulder_pitch: -0.0372, r_shoulder_roll: -0.2221, r_elbow: 2.1032, l_hip_yaw: -0.0155,
    l_hip_roll: 0.0492, l_hip_pitch: 0.0677, l_knee: 0.6586, l_ankle_pitch: 0.544, l_ankle_roll: -0.0591, r_hip_yaw: -0.0095, r_hip_roll: -0.0786, r_hip_pitch: 0.4354, r_knee: 0.7721, r_ankle_pitch: 0.2897,
    r_ankle_roll: 0.0688}
- beat: 0.5
  pose: {head_pan: 0.0086, head_tilt: -0.2916, l_shoulder_pitch: 0.0203, l_shoulder_roll: 0.2356, l_elbow: 2.1621, r_shoulder_pitch: -0.0395, r_shoulder_roll: -0.2217, r_elbow: 2.1067, l_hip_yaw: -0.0152,
    l_hip_roll: 0.0491, l_hip_pitch: 0.0674, l_knee: 0.6584, l_ankle_pitch: 0.5441, l_ankle_roll: -0.0591, r_hip_yaw: -0.0092, r_hip_roll: -0.0787, r_hip_pitch: 0.4354, r_knee: 0.7723, r_ankle_pitch: 0.2899,
    r_ankle_roll: 0.0688}
- beat: 0.625
  pose: {head_pan: 0.0086, head_tilt: -0.2909, l_shoulder_pitch: 0.0174, l_shoulder_roll: 0.2374, l_elbow: 2.1642, r_shoulder_pitch: -0.0401, r_shoulder_roll: -0.2217, r_elbow: 2.1097, l_hip_yaw: -0.0151,
    l_hip_roll: 0.0491, l_hip_pitch: 0.0674, l_knee: 0.6583, l_ankle_pitch: 0.5441, l_ankle_roll: -0.0591, r_hip_yaw: -0.0091, r_hip_roll: -0.0787, r_hip_pitch: 0.4355, r_knee: 0.7724, r_ankle_pitch: 0.29,
    r_ankle_roll: 0.0688}
- beat: 0.75
  pose: {head_pan: 0.0088, head_tilt: -0.29, l_shoulder_pitch: 0.0155, l_shoulder_roll: 0.2389, l_elbow: 2.1641, r_shoulder_pitch: -0.0399, r_shoulder_roll: -0.2224, r_elbow: 2.1117, l_hip_yaw: -0.0151,
    l_hip_roll: 0.0491, l_hip_pitch: 0.0672, l_knee: 0.6583, l_ankle_pitch: 0.5442, l_ankle_roll: -0.0591, r_hip_yaw: -0.0091, r_hip_roll: -0.0787, r_hip_pitch: 0.4354, r_knee: 0.7725, r_ankle_pitch: 0.2901,
    r_ankle_roll: 0.0688}
- beat: 0.875
  pose: {head_pan: 0.0089, head_tilt: -0.2895, l_shoulder_pitch: 0.0147, l_shoulder_roll: 0.2396, l_elbow: 2.163, r_shoulder_pitch: -0.0397, r_shoulder_roll: -0.2231, r_elbow: 2.1121, l_hip_yaw: -0.015,
    l_hip_roll: 0.0491, l_hip_pitch: 0.0669, l_knee: 0.6583, l_ankle_pitch: 0.5443, l_ankle_roll: -0.0591, r_hip_yaw: -0.009, r_hip_roll: -0.0787, r_hip_pitch: 0.4352, r_knee: 0.7727, r_ankle_pitch: 0.2903,
    r_ankle_roll: 0.0688}
- beat: 1
  pose: {head_pan: 0.0089, head_tilt: -0.2892, l_shoulder_pitch: 0.0144, l_shoulder_roll: 0.2399, l_elbow: 2.1621, r_shoulder_pitch: -0.0396, r_shoulder_roll: -0.2235, r_elbow: 2.1119, l_hip_yaw: -0.015,
    l_hip_roll: 0.0492, l_hip_pitch: 0.0666, l_knee: 0.6583, l_ankle_pitch: 0.5444, l_ankle_roll: -0.0592, r_hip_yaw: -0.0089, r_hip_roll: -0.0786, r_hip_pitch: 0.435, r_knee: 0.7728, r_ankle_pitch: 0.2904,
    r_ankle_roll: 0.0688}
- beat: 1.125
  pose: {head_pan: 0.009, head_tilt: -0.289, l_shoulder_pitch: 0.0142, l_shoulder_roll: 0.2401, l_elbow: 2.1604, r_shoulder_pitch: -0.0396, r_shoulder_roll: -0.2239, r_elbow: 2.1104, l_hip_yaw: -0.0149,
    l_hip_roll: 0.0492, l_hip_pitch: 0.0662, l_knee: 0.6583, l_ankle_pitch: 0.5445, l_ankle_roll: -0.0592, r_hip_yaw: -0.0088, r_hip_roll: -0.0786, r_hip_pitch: 0.4347, r_knee: 0.7729, r_ankle_pitch: 0.2906,
    r_ankle_roll: 0.0688}
- beat: 1.25
  pose: {head_pan: 0.0091, head_tilt: -0.2889, l_shoulder_pitch: 0.0141, l_shoulder_roll: 0.2406, l_elbow: 2.1558, r_shoulder_pitch: -0.0399, r_shoulder_roll: -0.2244, r_elbow: 2.1056, l_hip_yaw: -0.0148,
    l_hip_roll: 0.0494, l_hip_pitch: 0.0654, l_knee: 0.6584, l_ankle_pitch: 0.5449, l_ankle_roll: -0.0592, r_hip_yaw: -0.0086, r_hip_roll: -0.0784, r_hip_pitch: 0.4341, r_knee: 0.7733, r_ankle_pitch: 0.2909,
    r_ankle_roll: 0.0687}
- beat: 1.375
  pose: {head_pan: 0.0092, head_tilt: -0.2891, l_shoulder_pitch: 0.0146, l_shoulder_roll: 0.2419, l_elbow: 2.1401, r_shoulder_pitch: -0.0413, r_shoulder_roll: -0.2245, r_elbow: 2.0907, l_hip_yaw: -0.0148,
    l_hip_roll: 0.0496, l_hip_pitch: 0.0639, l_knee: 0.6586, l_ankle_pitch: 0.5454, l_ankle_roll: -0.0594, r_hip_yaw: -0.0085, r_hip_roll: -0.0782, r_hip_pitch: 0.4328, r_knee: 0.7739, r_ankle_pitch: 0.2917,
    r_ankle_roll: 0.0686}
- beat: 1.5
  pose: {head_pan: 0.0092, head_tilt: -0.2888, l_shoulder_pitch: 0.0155, l_shoulder_roll: 0.2433, l_elbow: 2.0992, r_shoulder_pitch: -0.0434, r_shoulder_roll: -0.2233, r_elbow: 2.0594, l_hip_yaw: -0.0152,
    l_hip_roll: 0.0501, l_hip_pitch: 0.0621, l_knee: 0.6591, l_ankle_pitch: 0.5461, l_ankle_roll: -0.0596, r_hip_yaw: -0.0087, r_hip_roll: -0.0778, r_hip_pitch: 0.431, r_knee: 0.7746, r_ankle_pitch: 0.2925,
    r_ankle_roll: 0.0684}
- beat: 1.625
  pose: {head_pan: 0.0089, head_tilt: -0.2862, l_shoulder_pitch: 0.0141, l_shoulder_roll: 0.2414, l_elbow: 2.0484, r_shoulder_pitch: -0.0426, r_shoulder_roll: -0.2207, r_elbow: 2.019, l_hip_yaw: -0.0154,
    l_hip_roll: 0.0506, l_hip_pitch: 0.0614, l_knee: 0.6596, l_ankle_pitch: 0.5463, l_ankle_roll: -0.0598, r_hip_yaw: -0.0088, r_hip_roll: -0.0773, r_hip_pitch: 0.4301, r_knee: 0.7747, r_ankle_pitch: 0.2926,
    r_ankle_roll: 0.0682}
- beat: 1.75
  pose: {head_pan: 0.0087, head_tilt: -0.2828, l_shoulder_pitch: 0.0105, l_shoulder_roll: 0.2387, l_elbow: 2.0094, r_shoulder_pitch: -0.0409, r_shoulder_roll: -0.2176, r_elbow: 1.9841, l_hip_yaw: -0.0153,
    l_hip_roll: 0.0509, l_hip_pitch: 0.0613, l_knee: 0.6599, l_ankle_pitch: 0.5464, l_ankle_roll: -0.0599, r_hip_yaw: -0.0086, r_hip_roll: -0.0769, r_hip_pitch: 0.4298, r_knee: 0.7744, r_ankle_pitch: 0.2923,
    r_ankle_roll: 0.0681}
- beat: 1.875
  pose: {head_pan: 0.0085, head_tilt: -0.2806, l_shoulder_pitch: 0.0073, l_shoulder_roll: 0.2376, l_elbow: 1.9864, r_shoulder_pitch: -0.0408, r_shoulder_roll: -0.2151, r_elbow: 1.9621, l_hip_yaw: -0.0151,
    l_hip_roll: 0.0512, l_hip_pitch: 0.0613, l_knee: 0.6601, l_ankle_pitch: 0.5464, l_ankle_roll: -0.06, r_hip_yaw: -0.0084, r_hip_roll: -0.0766, r_hip_pitch: 0.4297, r_knee: 0.7743, r_ankle_pitch: 0.2922,
    r_ankle_roll: 0.068}
- beat: 2
  pose: {head_pan: 0.0084, head_tilt: -0.2793, l_shoulder_pitch: 0.005, l_shoulder_roll: 0.2372, l_elbow: 1.9736, r_shoulder_pitch: -0.0414, r_shoulder_roll: -0.2134, r_elbow: 1.9494, l_hip_yaw: -0.015,
    l_hip_roll: 0.0514, l_hip_pitch: 0.0613, l_knee: 0.6602, l_ankle_pitch: 0.5465, l_ankle_roll: -0.0601, r_hip_yaw: -0.0083, r_hip_roll: -0.0764, r_hip_pitch: 0.4297, r_knee: 0.7743, r_ankle_pitch: 0.2921,
    r_ankle_roll: 0.0679}
- beat: 2.125
  pose: {head_pan: 0.0083, head_tilt: -0.2781, l_shoulder_pitch: 0.0024, l_shoulder_roll: 0.237, l_elbow: 1.9624, r_shoulder_pitch: -0.043, r_shoulder_roll: -0.2113, r_elbow: 1.9375, l_hip_yaw: -0.0147,
    l_hip_roll: 0.0517, l_hip_pitch: 0.0612, l_knee: 0.6602, l_ankle_pitch: 0.5466, l_ankle_roll: -0.0602, r_hip_yaw: -0.008, r_hip_roll: -0.0761, r_hip_pitch: 0.4296, r_knee: 0.7742, r_ankle_pitch: 0.292,
    r_ankle_roll: 0.0677}
- beat: 2.25
  pose: {head_pan: 0.0081, head_tilt: -0.2762, l_shoulder_pitch: -0.0026, l_shoulder_roll: 0.2371, l_elbow: 1.9452, r_shoulder_pitch: -0.0468, r_shoulder_roll: -0.2077, r_elbow: 1.9187, l_hip_yaw: -0.0139,
    l_hip_roll: 0.0523, l_hip_pitch: 0.061, l_knee: 0.6603, l_ankle_pitch: 0.5468, l_ankle_roll: -0.0605, r_hip_yaw: -0.0072, r_hip_roll: -0.0755, r_hip_pitch: 0.4297, r_knee: 0.774, r_ankle_pitch: 0.2918,
    r_ankle_roll: 0.0675}
- beat: 2.375
  pose: {head_pan: 0.0079, head_tilt: -0.2732, l_shoulder_pitch: -0.0109, l_shoulder_roll: 0.2377, l_elbow: 1.922, r_shoulder_pitch: -0.0546, r_shoulder_roll: -0.2029, r_elbow: 1.8927, l_hip_yaw: -0.0117,
    l_hip_roll: 0.0535, l_hip_pitch: 0.0609, l_knee: 0.6604, l_ankle_pitch: 0.5473, l_ankle_roll: -0.061, r_hip_yaw: -0.0051, r_hip_roll: -0.0743, r_hip_pitch: 0.4301, r_knee: 0.7736, r_ankle_pitch: 0.2912,
    r_ankle_roll: 0.067}
- beat: 2.5
  pose: {head_pan: 0.0075, head_tilt: -0.2698, l_shoulder_pitch: -0.0186, l_shoulder_roll: 0.2378, l_elbow: 1.886, r_shoulder_pitch: -0.0597, r_shoulder_roll: -0.2007, r_elbow: 1.8579, l_hip_yaw: -0.0097,
    l_hip_roll: 0.0549, l_hip_pitch: 0.0615, l_knee: 0.6607, l_ankle_pitch: 0.5476, l_ankle_roll: -0.0615, r_hip_yaw: -0.0031, r_hip_roll: -0.0729, r_hip_pitch: 0.4308, r_knee: 0.7727, r_ankle_pitch: 0.2902,
    r_ankle_roll: 0.0664}
- beat: 2.625
  pose: {head_pan: 0.007, head_tilt: -0.2661, l_shoulder_pitch: -0.02, l_shoulder_roll: 0.2339, l_elbow: 1.8307, r_shoulder_pitch: -0.0615, r_shoulder_roll: -0.2, r_elbow: 1.8047, l_hip_yaw: -0.01, l_hip_roll: 0.0556,
    l_hip_pitch: 0.0629, l_knee: 0.6612, l_ankle_pitch: 0.5473, l_ankle_roll: -0.0617, r_hip_yaw: -0.0035, r_hip_roll: -0.0722, r_hip_pitch: 0.4313, r_knee: 0.7716, r_ankle_pitch: 0.2892, r_ankle_roll: 0.0662}
- beat: 2.75
  pose: {head_pan: 0.0068, head_tilt: -0.2622, l_shoulder_pitch: -0.014, l_shoulder_roll: 0.2242, l_elbow: 1.7695, r_shoulder_pitch: -0.0706, r_shoulder_roll: -0.2022, r_elbow: 1.7543, l_hip_yaw: -0.0108,
    l_hip_roll: 0.0555, l_hip_pitch: 0.0641, l_knee: 0.6615, l_ankle_pitch: 0.5469, l_ankle_roll: -0.0615, r_hip_yaw: -0.0043, r_hip_roll: -0.0723, r_hip_pitch: 0.4317, r_knee: 0.7707, r_ankle_pitch: 0.2885,
    r_ankle_roll: 0.0664}
- beat: 2.875
  pose: {head_pan: 0.0068, head_tilt: -0.2593, l_shoulder_pitch: -0.0075, l_shoulder_roll: 0.215, l_elbow: 1.7211, r_shoulder_pitch: -0.0804, r_shoulder_roll: -0.2055, r_elbow: 1.7201, l_hip_yaw: -0.0113,
    l_hip_roll: 0.0553, l_hip_pitch: 0.0649, l_knee: 0.6617, l_ankle_pitch: 0.5467, l_ankle_roll: -0.0613, r_hip_yaw: -0.0049, r_hip_roll: -0.0725, r_hip_pitch: 0.4319, r_knee: 0.7703, r_ankle_pitch: 0.2882,
    r_ankle_roll: 0.0666}
- beat: 3
  pose: {head_pan: 0.0068, head_tilt: -0.2575, l_shoulder_pitch: -0.0032, l_shoulder_roll: 0.2088, l_elbow: 1.6892, r_shoulder_pitch: -0.087, r_shoulder_roll: -0.208, r_elbow: 1.6983, l_hip_yaw: -0.0116,
    l_hip_roll: 0.0551, l_hip_pitch: 0.0653, l_knee: 0.6617, l_ankle_pitch: 0.5465, l_ankle_roll: -0.0611, r_hip_yaw: -0.0052, r_hip_roll: -0.0727, r_hip_pitch: 0.4321, r_knee: 0.77, r_ankle_pitch: 0.288,
    r_ankle_roll: 0.0668}
- beat: 3.125
  pose: {head_pan: 0.0069, head_tilt: -0.2554, l_shoulder_pitch: 0.0015, l_shoulder_roll: 0.2021, l_elbow: 1.6532, r_shoulder_pitch: -0.094, r_shoulder_roll: -0.2107, r_elbow: 1.6714, l_hip_yaw: -0.0121,
    l_hip_roll: 0.0548, l_hip_pitch: 0.0658, l_knee: 0.6618, l_ankle_pitch: 0.5463, l_ankle_roll: -0.0609, r_hip_yaw: -0.0057, r_hip_roll: -0.0729, r_hip_pitch: 0.4322, r_knee: 0.7697, r_ankle_pitch: 0.2878,
    r_ankle_roll: 0.067}
- beat: 3.25
  pose: {head_pan: 0.0072, head_tilt: -0.2511, l_shoulder_pitch: 0.0096, l_shoulder_roll: 0.1903, l_elbow: 1.5889, r_shoulder_pitch: -0.1065, r_shoulder_roll: -0.2153, r_elbow: 1.6203, l_hip_yaw: -0.0129,
    l_hip_roll: 0.0543, l_hip_pitch: 0.0669, l_knee: 0.6618, l_ankle_pitch: 0.5459, l_ankle_roll: -0.0605, r_hip_yaw: -0.0067, r_hip_roll: -0.0735, r_hip_pitch: 0.4327, r_knee: 0.7692, r_ankle_pitch: 0.2875,
    r_ankle_roll: 0.0674}
- beat: 3.375
  pose: {head_pan: 0.0081, head_tilt: -0.2424, l_shoulder_pitch: 0.0208, l_shoulder_roll: 0.1707, l_elbow: 1.4843, r_shoulder_pitch: -0.1325, r_shoulder_roll: -0.2249, r_elbow: 1.5332, l_hip_yaw: -0.0142,
    l_hip_roll: 0.0528, l_hip_pitch: 0.0689, l_knee: 0.6615, l_ankle_pitch: 0.5452, l_ankle_roll: -0.0595, r_hip_yaw: -0.0082, r_hip_roll: -0.0749, r_hip_pitch: 0.4339, r_knee: 0.7685, r_ankle_pitch: 0.2871,
    r_ankle_roll: 0.0684}
- beat: 3.5
  pose: {head_pan: 0.0098, head_tilt: -0.2292, l_shoulder_pitch: 0.0221, l_shoulder_roll: 0.1451, l_elbow: 1.3792, r_shoulder_pitch: -0.1893, r_shoulder_roll: -0.2513, r_elbow: 1.4713, l_hip_yaw: -0.0145,
    l_hip_roll: 0.0496, l_hip_pitch: 0.0703, l_knee: 0.6599, l_ankle_pitch: 0.5446, l_ankle_roll: -0.0576, r_hip_yaw: -0.0087, r_hip_roll: -0.0782, r_hip_pitch: 0.436, r_knee: 0.7688, r_ankle_pitch: 0.2877,
    r_ankle_roll: 0.0703}
- beat: 3.625
  pose: {head_pan: 0.012, head_tilt: -0.2159, l_shoulder_pitch: 0.0163, l_shoulder_roll: 0.1214, l_elbow: 1.3108, r_shoulder_pitch: -0.2475, r_shoulder_roll: -0.2846, r_elbow: 1.4485, l_hip_yaw: -0.0129,
    l_hip_roll: 0.0458, l_hip_pitch: 0.0712, l_knee: 0.6577, l_ankle_pitch: 0.5442, l_ankle_roll: -0.0554, r_hip_yaw: -0.0075, r_hip_roll: -0.082, r_hip_pitch: 0.4388, r_knee: 0.7695, r_ankle_pitch: 0.2883,
    r_ankle_roll: 0.0725}
- beat: 3.75
  pose: {head_pan: 0.0139, head_tilt: -0.2053, l_shoulder_pitch: 0.0175, l_shoulder_roll: 0.1028, l_elbow: 1.2608, r_shoulder_pitch: -0.2759, r_shoulder_roll: -0.3081, r_elbow: 1.4163, l_hip_yaw: -0.0093,
    l_hip_roll: 0.0429, l_hip_pitch: 0.0725, l_knee: 0.6562, l_ankle_pitch: 0.5438, l_ankle_roll: -0.0537, r_hip_yaw: -0.0042, r_hip_roll: -0.0849, r_hip_pitch: 0.442, r_knee: 0.7695, r_ankle_pitch: 0.2876,
    r_ankle_roll: 0.0742}
- beat: 3.875
  pose: {head_pan: 0.0152, head_tilt: -0.1987, l_shoulder_pitch: 0.0221, l_shoulder_roll: 0.092, l_elbow: 1.2275, r_shoulder_pitch: -0.2884, r_shoulder_roll: -0.3246, r_elbow: 1.3903, l_hip_yaw: -0.0058,
    l_hip_roll: 0.0412, l_hip_pitch: 0.0733, l_knee: 0.6554, l_ankle_pitch: 0.5437, l_ankle_roll: -0.0526, r_hip_yaw: -0.0009, r_hip_roll: -0.0866, r_hip_pitch: 0.4444, r_knee: 0.7694, r_ankle_pitch: 0.2866,
    r_ankle_roll: 0.0753}
- beat: 4
  pose: {head_pan: 0.0159, head_tilt: -0.1947, l_shoulder_pitch: 0.0267, l_shoulder_roll: 0.0864, l_elbow: 1.2075, r_shoulder_pitch: -0.2948, r_shoulder_roll: -0.3356, r_elbow: 1.3743, l_hip_yaw: -0.0033,
    l_hip_roll: 0.0402, l_hip_pitch: 0.0738, l_knee: 0.6549, l_ankle_pitch: 0.5436, l_ankle_roll: -0.052, r_hip_yaw: 0.0015, r_hip_roll: -0.0876, r_hip_pitch: 0.4459, r_knee: 0.7693, r_ankle_pitch: 0.2858,
    r_ankle_roll: 0.0759}
- beat: 4.125
  pose: {head_pan: 0.0165, head_tilt: -0.1907, l_shoulder_pitch: 0.0365, l_shoulder_roll: 0.0829, l_elbow: 1.1876, r_shoulder_pitch: -0.3006, r_shoulder_roll: -0.3478, r_elbow: 1.3587, l_hip_yaw: -0.0003,
    l_hip_roll: 0.0394, l_hip_pitch: 0.0746, l_knee: 0.6545, l_ankle_pitch: 0.5435, l_ankle_roll: -0.0515, r_hip_yaw: 0.0043, r_hip_roll: -0.0884, r_hip_pitch: 0.4477, r_knee: 0.7689, r_ankle_pitch: 0.2847,
    r_ankle_roll: 0.0764}
- beat: 4.25
  pose: {head_pan: 0.0176, head_tilt: -0.1837, l_shoulder_pitch: 0.0611, l_shoulder_roll: 0.079, l_elbow: 1.1543, r_shoulder_pitch: -0.3095, r_shoulder_roll: -0.3693, r_elbow: 1.3321, l_hip_yaw: 0.005,
    l_hip_roll: 0.0383, l_hip_pitch: 0.0765, l_knee: 0.6542, l_ankle_pitch: 0.5432, l_ankle_roll: -0.0507, r_hip_yaw: 0.0094, r_hip_roll: -0.0895, r_hip_pitch: 0.451, r_knee: 0.7676, r_ankle_pitch: 0.282,
    r_ankle_roll: 0.0773}
- beat: 4.375
  pose: {head_pan: 0.0189, head_tilt: -0.1727, l_shoulder_pitch: 0.1209, l_shoulder_roll: 0.0743, l_elbow: 1.1023, r_shoulder_pitch: -0.3207, r_shoulder_roll: -0.4029, r_elbow: 1.2888, l_hip_yaw: 0.0141,
    l_hip_roll: 0.0372, l_hip_pitch: 0.0813, l_knee: 0.6542, l_ankle_pitch: 0.5422, l_ankle_roll: -0.0496, r_hip_yaw: 0.0181, r_hip_roll: -0.0907, r_hip_pitch: 0.4573, r_knee: 0.7643, r_ankle_pitch: 0.2762,
    r_ankle_roll: 0.0784}
- beat: 4.5
  pose: {head_pan: 0.0207, head_tilt: -0.1607, l_shoulder_pitch: 0.1902, l_shoulder_roll: 0.0521, l_elbow: 1.0376, r_shoulder_pitch: -0.3345, r_shoulder_roll: -0.4425, r_elbow: 1.2439, l_hip_yaw: 0.0259,
    l_hip_roll: 0.0352, l_hip_pitch: 0.0865, l_knee: 0.6543, l_ankle_pitch: 0.5414, l_ankle_roll: -0.0478, r_hip_yaw: 0.0293, r_hip_roll: -0.0927, r_hip_pitch: 0.4646, r_knee: 0.7603, r_ankle_pitch: 0.2691,
    r_ankle_roll: 0.0802}
- beat: 4.625
  pose: {head_pan: 0.0222, head_tilt: -0.1506, l_shoulder_pitch: 0.2193, l_shoulder_roll: 0.0217, l_elbow: 0.9824, r_shoulder_pitch: -0.3523, r_shoulder_roll: -0.482, r_elbow: 1.2221, l_hip_yaw: 0.0352,
    l_hip_roll: 0.0326, l_hip_pitch: 0.0886, l_knee: 0.6538, l_ankle_pitch: 0.5415, l_ankle_roll: -0.0457, r_hip_yaw: 0.0382, r_hip_roll: -0.0955, r_hip_pitch: 0.4693, r_knee: 0.7585, r_ankle_pitch: 0.2654,
    r_ankle_roll: 0.0824}
- beat: 4.75
  pose: {head_pan: 0.0229, head_tilt: -0.1428, l_shoulder_pitch: 0.2318, l_shoulder_roll: 0.0022, l_elbow: 0.9539, r_shoulder_pitch: -0.3703, r_shoulder_roll: -0.5139, r_elbow: 1.2198, l_hip_yaw: 0.0402,
    l_hip_roll: 0.0308, l_hip_pitch: 0.0903, l_knee: 0.6534, l_ankle_pitch: 0.5415, l_ankle_roll: -0.0442, r_hip_yaw: 0.043, r_hip_roll: -0.0973, r_hip_pitch: 0.4722, r_knee: 0.7572, r_ankle_pitch: 0.2632,
    r_ankle_roll: 0.084}
- beat: 4.875
  pose: {head_pan: 0.0232, head_tilt: -0.138, l_shoulder_pitch: 0.2381, l_shoulder_roll: -0.0086, l_elbow: 0.9417, r_shoulder_pitch: -0.3837, r_shoulder_roll: -0.5346, r_elbow: 1.2295, l_hip_yaw: 0.0428,
    l_hip_roll: 0.0299, l_hip_pitch: 0.0915, l_knee: 0.6533, l_ankle_pitch: 0.5414, l_ankle_roll: -0.0434, r_hip_yaw: 0.0454, r_hip_roll: -0.0983, r_hip_pitch: 0.474, r_knee: 0.7562, r_ankle_pitch: 0.2618,
    r_ankle_roll: 0.0848}
- beat: 5
  pose: {head_pan: 0.0235, head_tilt: -0.1353, l_shoulder_pitch: 0.2409, l_shoulder_roll: -0.0146, l_elbow: 0.9358, r_shoulder_pitch: -0.3922, r_shoulder_roll: -0.547, r_elbow: 1.2398, l_hip_yaw: 0.0442,
    l_hip_roll: 0.0294, l_hip_pitch: 0.0922, l_knee: 0.6532, l_ankle_pitch: 0.5414, l_ankle_roll: -0.0429, r_hip_yaw: 0.0468, r_hip_roll: -0.0988, r_hip_pitch: 0.475, r_knee: 0.7557, r_ankle_pitch: 0.261,
    r_ankle_roll: 0.0853}
- beat: 5.125
  pose: {head_pan: 0.0237, head_tilt: -0.133, l_shoulder_pitch: 0.2422, l_shoulder_roll: -0.0199, l_elbow: 0.9315, r_shoulder_pitch: -0.4005, r_shoulder_roll: -0.5591, r_elbow: 1.255, l_hip_yaw: 0.0455,
    l_hip_roll: 0.0289, l_hip_pitch: 0.0928, l_knee: 0.6531, l_ankle_pitch: 0.5413, l_ankle_roll: -0.0426, r_hip_yaw: 0.048, r_hip_roll: -0.0993, r_hip_pitch: 0.4758, r_knee: 0.7552, r_ankle_pitch: 0.2603,
    r_ankle_roll: 0.0857}
- beat: 5.25
  pose: {head_pan: 0.0242, head_tilt: -0.1299, l_shoulder_pitch: 0.2434, l_shoulder_roll: -0.0276, l_elbow: 0.9266, r_shoulder_pitch: -0.4137, r_shoulder_roll: -0.5785, r_elbow: 1.2836, l_hip_yaw: 0.0474,
    l_hip_roll: 0.0281, l_hip_pitch: 0.0936, l_knee: 0.653, l_ankle_pitch: 0.5413, l_ankle_roll: -0.042, r_hip_yaw: 0.0497, r_hip_roll: -0.1002, r_hip_pitch: 0.477, r_knee: 0.7547, r_ankle_pitch: 0.2595,
    r_ankle_roll: 0.0863}
- beat: 5.375
  pose: {head_pan: 0.0251, head_tilt: -0.1263, l_shoulder_pitch: 0.2455, l_shoulder_roll: -0.036, l_elbow: 0.9247, r_shoulder_pitch: -0.4302, r_shoulder_roll: -0.6047, r_elbow: 1.328, l_hip_yaw: 0.0491,
    l_hip_roll: 0.0269, l_hip_pitch: 0.0945, l_knee: 0.6527, l_ankle_pitch: 0.541, l_ankle_roll: -0.0412, r_hip_yaw: 0.0513, r_hip_roll: -0.1014, r_hip_pitch: 0.4784, r_knee: 0.7542, r_ankle_pitch: 0.2585,
    r_ankle_roll: 0.0871}
- beat: 5.5
  pose: {head_pan: 0.0261, head_tilt: -0.1228, l_shoulder_pitch: 0.2586, l_shoulder_roll: -0.044, l_elbow: 0.9226, r_shoulder_pitch: -0.4404, r_shoulder_roll: -0.6274, r_elbow: 1.3674, l_hip_yaw: 0.0493,
    l_hip_roll: 0.0254, l_hip_pitch: 0.096, l_knee: 0.6528, l_ankle_pitch: 0.5403, l_ankle_roll: -0.0403, r_hip_yaw: 0.0514, r_hip_roll: -0.1029, r_hip_pitch: 0.4796, r_knee: 0.7535, r_ankle_pitch: 0.2574,
    r_ankle_roll: 0.088}
- beat: 5.625
  pose: {head_pan: 0.0268, head_tilt: -0.1203, l_shoulder_pitch: 0.278, l_shoulder_roll: -0.0518, l_elbow: 0.9111, r_shoulder_pitch: -0.4364, r_shoulder_roll: -0.6416, r_elbow: 1.388, l_hip_yaw: 0.0482,
    l_hip_roll: 0.0242, l_hip_pitch: 0.0974, l_knee: 0.6532, l_ankle_pitch: 0.5395, l_ankle_roll: -0.0396, r_hip_yaw: 0.0503, r_hip_roll: -0.1041, r_hip_pitch: 0.48, r_knee: 0.7528, r_ankle_pitch: 0.2564,
    r_ankle_roll: 0.0887}
- beat: 5.75
  pose: {head_pan: 0.0271, head_tilt: -0.1194, l_shoulder_pitch: 0.2905, l_shoulder_roll: -0.0562, l_elbow: 0.8996, r_shoulder_pitch: -0.4219, r_shoulder_roll: -0.6489, r_elbow: 1.3918, l_hip_yaw: 0.0466,
    l_hip_roll: 0.0235, l_hip_pitch: 0.0982, l_knee: 0.6538, l_ankle_pitch: 0.539, l_ankle_roll: -0.0392, r_hip_yaw: 0.0487, r_hip_roll: -0.1047, r_hip_pitch: 0.4797, r_knee: 0.7523, r_ankle_pitch: 0.2559,
    r_ankle_roll: 0.0891}
- beat: 5.875
  pose: {head_pan: 0.0273, head_tilt: -0.119, l_shoulder_pitch: 0.2959, l_shoulder_roll: -0.0585, l_elbow: 0.8931, r_shoulder_pitch: -0.4095, r_shoulder_roll: -0.6523, r_elbow: 1.394, l_hip_yaw: 0.0449,
    l_hip_roll: 0.0233, l_hip_pitch: 0.0989, l_knee: 0.6542, l_ankle_pitch: 0.5386, l_ankle_roll: -0.039, r_hip_yaw: 0.0471, r_hip_roll: -0.1049, r_hip_pitch: 0.4794, r_knee: 0.7519, r_ankle_pitch: 0.2557,
    r_ankle_roll: 0.0892}
- beat: 6
  pose: {head_pan: 0.0274, head_tilt: -0.1187, l_shoulder_pitch: 0.2981, l_shoulder_roll: -0.0598, l_elbow: 0.8898, r_shoulder_pitch: -0.4019, r_shoulder_roll: -0.6538, r_elbow: 1.3968, l_hip_yaw: 0.0437,
    l_hip_roll: 0.0233, l_hip_pitch: 0.0993, l_knee: 0.6545, l_ankle_pitch: 0.5383, l_ankle_roll: -0.0389, r_hip_yaw: 0.0459, r_hip_roll: -0.1049, r_hip_pitch: 0.4791, r_knee: 0.7516, r_ankle_pitch: 0.2555,
    r_ankle_roll: 0.0893}
- beat: 6.125
  pose: {head_pan: 0.0274, head_tilt: -0.1183, l_shoulder_pitch: 0.2989, l_shoulder_roll: -0.0612, l_elbow: 0.8879, r_shoulder_pitch: -0.395, r_shoulder_roll: -0.6542, r_elbow: 1.403, l_hip_yaw: 0.0423,
    l_hip_roll: 0.0234, l_hip_pitch: 0.0999, l_knee: 0.6548, l_ankle_pitch: 0.538, l_ankle_roll: -0.0389, r_hip_yaw: 0.0444, r_hip_roll: -0.1048, r_hip_pitch: 0.4788, r_knee: 0.7513, r_ankle_pitch: 0.2555,
    r_ankle_roll: 0.0892}
- beat: 6.25
  pose: {head_pan: 0.0274, head_tilt: -0.1175, l_shoulder_pitch: 0.2988, l_shoulder_roll: -0.0637, l_elbow: 0.8864, r_shoulder_pitch: -0.3844, r_shoulder_roll: -0.6529, r_elbow: 1.4167, l_hip_yaw: 0.0396,
    l_hip_roll: 0.0237, l_hip_pitch: 0.1008, l_knee: 0.6554, l_ankle_pitch: 0.5376, l_ankle_roll: -0.039, r_hip_yaw: 0.0418, r_hip_roll: -0.1044, r_hip_pitch: 0.4782, r_knee: 0.7507, r_ankle_pitch: 0.2554,
    r_ankle_roll: 0.0891}
- beat: 6.375
  pose: {head_pan: 0.0273, head_tilt: -0.1158, l_shoulder_pitch: 0.2958, l_shoulder_roll: -0.0683, l_elbow: 0.8882, r_shoulder_pitch: -0.3697, r_shoulder_roll: -0.6436, r_elbow: 1.4421, l_hip_yaw: 0.0352,
    l_hip_roll: 0.0247, l_hip_pitch: 0.1021, l_knee: 0.6563, l_ankle_pitch: 0.5369, l_ankle_roll: -0.0395, r_hip_yaw: 0.0374, r_hip_roll: -0.1033, r_hip_pitch: 0.477, r_knee: 0.7499, r_ankle_pitch: 0.2555,
    r_ankle_roll: 0.0885}
- beat: 6.5
  pose: {head_pan: 0.0269, head_tilt: -0.1137, l_shoulder_pitch: 0.29, l_shoulder_roll: -0.0764, l_elbow: 0.8914, r_shoulder_pitch: -0.3497, r_shoulder_roll: -0.6191, r_elbow: 1.4634, l_hip_yaw: 0.0298,
    l_hip_roll: 0.0263, l_hip_pitch: 0.1036, l_knee: 0.6573, l_ankle_pitch: 0.5363, l_ankle_roll: -0.0402, r_hip_yaw: 0.0321, r_hip_roll: -0.1016, r_hip_pitch: 0.4755, r_knee: 0.7488, r_ankle_pitch: 0.2557,
    r_ankle_roll: 0.0877}
- beat: 6.625
  pose: {head_pan: 0.026, head_tilt: -0.1119, l_shoulder_pitch: 0.2807, l_shoulder_roll: -0.0821, l_elbow: 0.895, r_shoulder_pitch: -0.3355, r_shoulder_roll: -0.5898, r_elbow: 1.4785, l_hip_yaw: 0.0242,
    l_hip_roll: 0.0288, l_hip_pitch: 0.1051, l_knee: 0.6585, l_ankle_pitch: 0.5359, l_ankle_roll: -0.0414, r_hip_yaw: 0.0265, r_hip_roll: -0.099, r_hip_pitch: 0.4738, r_knee: 0.7475, r_ankle_pitch: 0.2561,
    r_ankle_roll: 0.0864}
- beat: 6.75
  pose: {head_pan: 0.0249, head_tilt: -0.1112, l_shoulder_pitch: 0.2677, l_shoulder_roll: -0.082, l_elbow: 0.8998, r_shoulder_pitch: -0.334, r_shoulder_roll: -0.5685, r_elbow: 1.4878, l_hip_yaw: 0.0197,
    l_hip_roll: 0.0312, l_hip_pitch: 0.1056, l_knee: 0.6594, l_ankle_pitch: 0.5359, l_ankle_roll: -0.0425, r_hip_yaw: 0.022, r_hip_roll: -0.0965, r_hip_pitch: 0.472, r_knee: 0.7468, r_ankle_pitch: 0.2569,
    r_ankle_roll: 0.0852}
- beat: 6.875
  pose: {head_pan: 0.0242, head_tilt: -0.111, l_shoulder_pitch: 0.2569, l_shoulder_roll: -0.0816, l_elbow: 0.9023, r_shoulder_pitch: -0.3371, r_shoulder_roll: -0.5572, r_elbow: 1.4924, l_hip_yaw: 0.017,
    l_hip_roll: 0.0328, l_hip_pitch: 0.1058, l_knee: 0.6598, l_ankle_pitch: 0.536, l_ankle_roll: -0.0432, r_hip_yaw: 0.0193, r_hip_roll: -0.0949, r_hip_pitch: 0.4708, r_knee: 0.7464, r_ankle_pitch: 0.2576,
    r_ankle_roll: 0.0845}
- beat: 7
  pose: {head_pan: 0.0239, head_tilt: -0.111, l_shoulder_pitch: 0.25, l_shoulder_roll: -0.0815, l_elbow: 0.9035, r_shoulder_pitch: -0.3401, r_shoulder_roll: -0.5514, r_elbow: 1.4949, l_hip_yaw: 0.0154,
    l_hip_roll: 0.0336, l_hip_pitch: 0.1059, l_knee: 0.66, l_ankle_pitch: 0.5361, l_ankle_roll: -0.0436, r_hip_yaw: 0.0177, r_hip_roll: -0.094, r_hip_pitch: 0.4701, r_knee: 0.7462, r_ankle_pitch: 0.2581,
    r_ankle_roll: 0.0841}
- beat: 7.125
  pose: {head_pan: 0.0237, head_tilt: -0.111, l_shoulder_pitch: 0.2435, l_shoulder_roll: -0.0818, l_elbow: 0.9046, r_shoulder_pitch: -0.3443, r_shoulder_roll: -0.5464, r_elbow: 1.4977, l_hip_yaw: 0.0141,
    l_hip_roll: 0.0344, l_hip_pitch: 0.106, l_knee: 0.6602, l_ankle_pitch: 0.5362, l_ankle_roll: -0.0439, r_hip_yaw: 0.0164, r_hip_roll: -0.0933, r_hip_pitch: 0.4696, r_knee: 0.7461, r_ankle_pitch: 0.2585,
    r_ankle_roll: 0.0837}
- beat: 7.25
  pose: {head_pan: 0.0234, head_tilt: -0.1113, l_shoulder_pitch: 0.2338, l_shoulder_roll: -0.0824, l_elbow: 0.9068, r_shoulder_pitch: -0.3524, r_shoulder_roll: -0.539, r_elbow: 1.5024, l_hip_yaw: 0.0119,
    l_hip_roll: 0.0356, l_hip_pitch: 0.1061, l_knee: 0.6604, l_ankle_pitch: 0.5364, l_ankle_roll: -0.0444, r_hip_yaw: 0.0142, r_hip_roll: -0.0921, r_hip_pitch: 0.4687, r_knee: 0.7458, r_ankle_pitch: 0.2592,
    r_ankle_roll: 0.0832}
- beat: 7.375
  pose: {head_pan: 0.0231, head_tilt: -0.1127, l_shoulder_pitch: 0.2235, l_shoulder_roll: -0.0828, l_elbow: 0.911, r_shoulder_pitch: -0.366, r_shoulder_roll: -0.5304, r_elbow: 1.5072, l_hip_yaw: 0.009,
    l_hip_roll: 0.0373, l_hip_pitch: 0.1059, l_knee: 0.6608, l_ankle_pitch: 0.5367, l_ankle_roll: -0.0451, r_hip_yaw: 0.0113, r_hip_roll: -0.0903, r_hip_pitch: 0.4671, r_knee: 0.7455, r_ankle_pitch: 0.2602,
    r_ankle_roll: 0.0825}
- beat: 7.5
  pose: {head_pan: 0.0225, head_tilt: -0.1155, l_shoulder_pitch: 0.2165, l_shoulder_roll: -0.0808, l_elbow: 0.9127, r_shoulder_pitch: -0.3745, r_shoulder_roll: -0.5256, r_elbow: 1.4838, l_hip_yaw: 0.0052,
    l_hip_roll: 0.0395, l_hip_pitch: 0.1049, l_knee: 0.6618, l_ankle_pitch: 0.5376, l_ankle_roll: -0.0459, r_hip_yaw: 0.0077, r_hip_roll: -0.088, r_hip_pitch: 0.4642, r_knee: 0.7453, r_ankle_pitch: 0.2618,
    r_ankle_roll: 0.0817}
- beat: 7.625
  pose: {head_pan: 0.0215, head_tilt: -0.1173, l_shoulder_pitch: 0.2093, l_shoulder_roll: -0.0753, l_elbow: 0.9136, r_shoulder_pitch: -0.3613, r_shoulder_roll: -0.5118, r_elbow: 1.4006, l_hip_yaw: 0.0015,
    l_hip_roll: 0.0424, l_hip_pitch: 0.1043, l_knee: 0.6632, l_ankle_pitch: 0.5384, l_ankle_roll: -0.0469, r_hip_yaw: 0.0041, r_hip_roll: -0.0851, r_hip_pitch: 0.4613, r_knee: 0.7446, r_ankle_pitch: 0.2628,
    r_ankle_roll: 0.0807}
- beat: 7.75
  pose: {head_pan: 0.0211, head_tilt: -0.118, l_shoulder_pitch: 0.2053, l_shoulder_roll: -0.0703, l_elbow: 0.9182, r_shoulder_pitch: -0.3349, r_shoulder_roll: -0.48, r_elbow: 1.3023, l_hip_yaw: -0.0017,
    l_hip_roll: 0.0453, l_hip_pitch: 0.1043, l_knee: 0.6644, l_ankle_pitch: 0.5389, l_ankle_roll: -0.0481, r_hip_yaw: 0.001, r_hip_roll: -0.0822, r_hip_pitch: 0.4591, r_knee: 0.7437, r_ankle_pitch: 0.2634,
    r_ankle_roll: 0.0794}
- beat: 7.875
  pose: {head_pan: 0.0209, head_tilt: -0.1182, l_shoulder_pitch: 0.2035, l_shoulder_roll: -0.0673, l_elbow: 0.9221, r_shoulder_pitch: -0.315, r_shoulder_roll: -0.453, r_elbow: 1.2392, l_hip_yaw: -0.0038,
    l_hip_roll: 0.0473, l_hip_pitch: 0.1042, l_knee: 0.6652, l_ankle_pitch: 0.5392, l_ankle_roll: -0.0491, r_hip_yaw: -0.001, r_hip_roll: -0.0802, r_hip_pitch: 0.4577, r_knee: 0.7432, r_ankle_pitch: 0.2637,
    r_ankle_roll: 0.0784}
- beat: 8
  pose: {head_pan: 0.0208, head_tilt: -0.1182, l_shoulder_pitch: 0.2024, l_shoulder_roll: -0.0656, l_elbow: 0.9246, r_shoulder_pitch: -0.3033, r_shoulder_roll: -0.4364, r_elbow: 1.2046, l_hip_yaw: -0.005,
    l_hip_roll: 0.0486, l_hip_pitch: 0.1042, l_knee: 0.6657, l_ankle_pitch: 0.5393, l_ankle_roll: -0.0498, r_hip_yaw: -0.0022, r_hip_roll: -0.0789, r_hip_pitch: 0.4569, r_knee: 0.7429, r_ankle_pitch: 0.2639,
    r_ankle_roll: 0.0778}
- beat: 8.125
  pose: {head_pan: 0.0207, head_tilt: -0.1181, l_shoulder_pitch: 0.2011, l_shoulder_roll: -0.0638, l_elbow: 0.9268, r_shoulder_pitch: -0.2933, r_shoulder_roll: -0.422, r_elbow: 1.1781, l_hip_yaw: -0.0061,
    l_hip_roll: 0.0497, l_hip_pitch: 0.1042, l_knee: 0.6661, l_ankle_pitch: 0.5394, l_ankle_roll: -0.0503, r_hip_yaw: -0.0033, r_hip_roll: -0.0778, r_hip_pitch: 0.4562, r_knee: 0.7427, r_ankle_pitch: 0.2641,
    r_ankle_roll: 0.0772}
- beat: 8.25
  pose: {head_pan: 0.0205, head_tilt: -0.1178, l_shoulder_pitch: 0.199, l_shoulder_roll: -0.0604, l_elbow: 0.93, r_shoulder_pitch: -0.2789, r_shoulder_roll: -0.4023, r_elbow: 1.1446, l_hip_yaw: -0.0075,
    l_hip_roll: 0.0512, l_hip_pitch: 0.1042, l_knee: 0.6666, l_ankle_pitch: 0.5396, l_ankle_roll: -0.0511, r_hip_yaw: -0.0046, r_hip_roll: -0.0763, r_hip_pitch: 0.4553, r_knee: 0.7424, r_ankle_pitch: 0.2643,
    r_ankle_roll: 0.0764}
- beat: 8.375
  pose: {head_pan: 0.02, head_tilt: -0.1175, l_shoulder_pitch: 0.198, l_shoulder_roll: -0.0532, l_elbow: 0.932, r_shoulder_pitch: -0.2637, r_shoulder_roll: -0.3865, r_elbow: 1.1226, l_hip_yaw: -0.0084,
    l_hip_roll: 0.0528, l_hip_pitch: 0.1042, l_knee: 0.6671, l_ankle_pitch: 0.5397, l_ankle_roll: -0.052, r_hip_yaw: -0.0054, r_hip_roll: -0.0747, r_hip_pitch: 0.4546, r_knee: 0.742, r_ankle_pitch: 0.2642,
    r_ankle_roll: 0.0755}
- beat: 8.5
  pose: {head_pan: 0.0185, head_tilt: -0.1174, l_shoulder_pitch: 0.2058, l_shoulder_roll: -0.0379, l_elbow: 0.9231, r_shoulder_pitch: -0.2492, r_shoulder_roll: -0.3932, r_elbow: 1.1274, l_hip_yaw: -0.0078,
    l_hip_roll: 0.0543, l_hip_pitch: 0.1039, l_knee: 0.668, l_ankle_pitch: 0.5401, l_ankle_roll: -0.0527, r_hip_yaw: -0.0048, r_hip_roll: -0.0732, r_hip_pitch: 0.4538, r_knee: 0.7416, r_ankle_pitch: 0.2637,
    r_ankle_roll: 0.0748}
- beat: 8.625
  pose: {head_pan: 0.0173, head_tilt: -0.1165, l_shoulder_pitch: 0.2128, l_shoulder_roll: -0.0171, l_elbow: 0.9093, r_shoulder_pitch: -0.2116, r_shoulder_roll: -0.4224, r_elbow: 1.134, l_hip_yaw: -0.0058,
    l_hip_roll: 0.0552, l_hip_pitch: 0.1038, l_knee: 0.6693, l_ankle_pitch: 0.5404, l_ankle_roll: -0.053, r_hip_yaw: -0.0026, r_hip_roll: -0.0722, r_hip_pitch: 0.4534, r_knee: 0.7407, r_ankle_pitch: 0.2621,
    r_ankle_roll: 0.0745}
- beat: 8.75
  pose: {head_pan: 0.0173, head_tilt: -0.1152, l_shoulder_pitch: 0.2047, l_shoulder_roll: 0.0037, l_elbow: 0.8987, r_shoulder_pitch: -0.1406, r_shoulder_roll: -0.4448, r_elbow: 1.0912, l_hip_yaw: -0.0017,
    l_hip_roll: 0.0559, l_hip_pitch: 0.1038, l_knee: 0.6704, l_ankle_pitch: 0.5407, l_ankle_roll: -0.0531, r_hip_yaw: 0.0016, r_hip_roll: -0.0716, r_hip_pitch: 0.4539, r_knee: 0.7398, r_ankle_pitch: 0.26,
    r_ankle_roll: 0.0744}
- beat: 8.875
  pose: {head_pan: 0.0173, head_tilt: -0.1143, l_shoulder_pitch: 0.1937, l_shoulder_roll: 0.0189, l_elbow: 0.8833, r_shoulder_pitch: -0.0777, r_shoulder_roll: -0.4473, r_elbow: 1.0274, l_hip_yaw: 0.0019,
    l_hip_roll: 0.0568, l_hip_pitch: 0.1032, l_knee: 0.6711, l_ankle_pitch: 0.5412, l_ankle_roll: -0.0536, r_hip_yaw: 0.0052, r_hip_roll: -0.0707, r_hip_pitch: 0.4542, r_knee: 0.7394, r_ankle_pitch: 0.2586,
    r_ankle_roll: 0.074}
- beat: 9
  pose: {head_pan: 0.0173, head_tilt: -0.1137, l_shoulder_pitch: 0.1861, l_shoulder_roll: 0.0283, l_elbow: 0.8688, r_shoulder_pitch: -0.0368, r_shoulder_roll: -0.4433, r_elbow: 0.9785, l_hip_yaw: 0.0042,
    l_hip_roll: 0.0576, l_hip_pitch: 0.1026, l_knee: 0.6714, l_ankle_pitch: 0.5416, l_ankle_roll: -0.054, r_hip_yaw: 0.0076, r_hip_roll: -0.0699, r_hip_pitch: 0.4542, r_knee: 0.7393, r_ankle_pitch: 0.2579,
    r_ankle_roll: 0.0736}
- beat: 9.125
  pose: {head_pan: 0.0171, head_tilt: -0.113, l_shoulder_pitch: 0.1781, l_shoulder_roll: 0.0368, l_elbow: 0.8436, r_shoulder_pitch: 0.0027, r_shoulder_roll: -0.4322, r_elbow: 0.9214, l_hip_yaw: 0.0061,
    l_hip_roll: 0.0586, l_hip_pitch: 0.1017, l_knee: 0.6717, l_ankle_pitch: 0.5421, l_ankle_roll: -0.0546, r_hip_yaw: 0.0096, r_hip_roll: -0.069, r_hip_pitch: 0.454, r_knee: 0.7394, r_ankle_pitch: 0.2576,
    r_ankle_roll: 0.073}
- beat: 9.25
  pose: {head_pan: 0.0168, head_tilt: -0.1119, l_shoulder_pitch: 0.1635, l_shoulder_roll: 0.0489, l_elbow: 0.7882, r_shoulder_pitch: 0.0624, r_shoulder_roll: -0.4072, r_elbow: 0.8204, l_hip_yaw: 0.0082,
    l_hip_roll: 0.0602, l_hip_pitch: 0.0998, l_knee: 0.6718, l_ankle_pitch: 0.543, l_ankle_roll: -0.0556, r_hip_yaw: 0.0119, r_hip_roll: -0.0673, r_hip_pitch: 0.4531, r_knee: 0.7401, r_ankle_pitch: 0.2578,
    r_ankle_roll: 0.072}
- beat: 9.375
  pose: {head_pan: 0.0154, head_tilt: -0.1106, l_shoulder_pitch: 0.1361, l_shoulder_roll: 0.0602, l_elbow: 0.6697, r_shoulder_pitch: 0.1272, r_shoulder_roll: -0.3585, r_elbow: 0.6574, l_hip_yaw: 0.0065,
    l_hip_roll: 0.0628, l_hip_pitch: 0.096, l_knee: 0.6715, l_ankle_pitch: 0.5443, l_ankle_roll: -0.0574, r_hip_yaw: 0.0105, r_hip_roll: -0.0647, r_hip_pitch: 0.4501, r_knee: 0.7421, r_ankle_pitch: 0.2609,
    r_ankle_roll: 0.0702}
- beat: 9.5
  pose: {head_pan: 0.0113, head_tilt: -0.11, l_shoulder_pitch: 0.1006, l_shoulder_roll: 0.0706, l_elbow: 0.4989, r_shoulder_pitch: 0.148, r_shoulder_roll: -0.3076, r_elbow: 0.4887, l_hip_yaw: -0.0044, l_hip_roll: 0.0673,
    l_hip_pitch: 0.0911, l_knee: 0.6711, l_ankle_pitch: 0.5463, l_ankle_roll: -0.06, r_hip_yaw: -0.0001, r_hip_roll: -0.0603, r_hip_pitch: 0.443, r_knee: 0.7449, r_ankle_pitch: 0.2682, r_ankle_roll: 0.0677}
- beat: 9.625
  pose: {head_pan: 0.0082, head_tilt: -0.1108, l_shoulder_pitch: 0.0812, l_shoulder_roll: 0.0953, l_elbow: 0.3426, r_shoulder_pitch: 0.1132, r_shoulder_roll: -0.2752, r_elbow: 0.4429, l_hip_yaw: -0.0157,
    l_hip_roll: 0.0722, l_hip_pitch: 0.0856, l_knee: 0.6706, l_ankle_pitch: 0.5486, l_ankle_roll: -0.0628, r_hip_yaw: -0.0111, r_hip_roll: -0.0554, r_hip_pitch: 0.4353, r_knee: 0.7478, r_ankle_pitch: 0.2762,
    r_ankle_roll: 0.0649}
- beat: 9.75
  pose: {head_pan: 0.0087, head_tilt: -0.113, l_shoulder_pitch: 0.061, l_shoulder_roll: 0.1319, l_elbow: 0.2612, r_shoulder_pitch: 0.0583, r_shoulder_roll: -0.2503, r_elbow: 0.4698, l_hip_yaw: -0.0219,
    l_hip_roll: 0.0765, l_hip_pitch: 0.0795, l_knee: 0.6696, l_ankle_pitch: 0.5511, l_ankle_roll: -0.0656, r_hip_yaw: -0.017, r_hip_roll: -0.0512, r_hip_pitch: 0.4294, r_knee: 0.7512, r_ankle_pitch: 0.283,
    r_ankle_roll: 0.0622}
- beat: 9.875
  pose: {head_pan: 0.0098, head_tilt: -0.115, l_shoulder_pitch: 0.041, l_shoulder_roll: 0.1607, l_elbow: 0.232, r_shoulder_pitch: 0.0223, r_shoulder_roll: -0.2334, r_elbow: 0.4865, l_hip_yaw: -0.0243, l_hip_roll: 0.0802,
    l_hip_pitch: 0.0754, l_knee: 0.6689, l_ankle_pitch: 0.5531, l_ankle_roll: -0.0678, r_hip_yaw: -0.0191, r_hip_roll: -0.0476, r_hip_pitch: 0.4258, r_knee: 0.7532, r_ankle_pitch: 0.287, r_ankle_roll: 0.0601}
- beat: 10
  pose: {head_pan: 0.0105, head_tilt: -0.1165, l_shoulder_pitch: 0.0271, l_shoulder_roll: 0.1785, l_elbow: 0.22, r_shoulder_pitch: 0.0025, r_shoulder_roll: -0.2235, r_elbow: 0.4921, l_hip_yaw: -0.0251,
    l_hip_roll: 0.0827, l_hip_pitch: 0.073, l_knee: 0.6686, l_ankle_pitch: 0.5544, l_ankle_roll: -0.0693, r_hip_yaw: -0.0199, r_hip_roll: -0.0451, r_hip_pitch: 0.4238, r_knee: 0.7542, r_ankle_pitch: 0.2892,
    r_ankle_roll: 0.0586}
- beat: 10.125
  pose: {head_pan: 0.0111, head_tilt: -0.1183, l_shoulder_pitch: 0.0125, l_shoulder_roll: 0.1947, l_elbow: 0.2094, r_shoulder_pitch: -0.0139, r_shoulder_roll: -0.2153, r_elbow: 0.4897, l_hip_yaw: -0.0253,
    l_hip_roll: 0.0855, l_hip_pitch: 0.0707, l_knee: 0.6685, l_ankle_pitch: 0.5558, l_ankle_roll: -0.0707, r_hip_yaw: -0.02, r_hip_roll: -0.0424, r_hip_pitch: 0.422, r_knee: 0.7548, r_ankle_pitch: 0.291,
    r_ankle_roll: 0.0572}
- beat: 10.25
  pose: {head_pan: 0.0121, head_tilt: -0.1218, l_shoulder_pitch: -0.0118, l_shoulder_roll: 0.2187, l_elbow: 0.1909, r_shoulder_pitch: -0.0378, r_shoulder_roll: -0.204, r_elbow: 0.4766, l_hip_yaw: -0.0251,
    l_hip_roll: 0.0902, l_hip_pitch: 0.067, l_knee: 0.6684, l_ankle_pitch: 0.5583, l_ankle_roll: -0.0731, r_hip_yaw: -0.0196, r_hip_roll: -0.0377, r_hip_pitch: 0.419, r_knee: 0.7557, r_ankle_pitch: 0.2937,
    r_ankle_roll: 0.0549}
- beat: 10.375
  pose: {head_pan: 0.0133, head_tilt: -0.1281, l_shoulder_pitch: -0.0479, l_shoulder_roll: 0.2466, l_elbow: 0.1612, r_shoulder_pitch: -0.066, r_shoulder_roll: -0.1926, r_elbow: 0.4324, l_hip_yaw: -0.024,
    l_hip_roll: 0.0975, l_hip_pitch: 0.0615, l_knee: 0.6686, l_ankle_pitch: 0.5623, l_ankle_roll: -0.0764, r_hip_yaw: -0.0183, r_hip_roll: -0.0305, r_hip_pitch: 0.4145, r_knee: 0.7565, r_ankle_pitch: 0.2974,
    r_ankle_roll: 0.0518}
- beat: 10.5
  pose: {head_pan: 0.0126, head_tilt: -0.1365, l_shoulder_pitch: -0.0914, l_shoulder_roll: 0.2701, l_elbow: 0.1476, r_shoulder_pitch: -0.0916, r_shoulder_roll: -0.1802, r_elbow: 0.3562, l_hip_yaw: -0.0215,
    l_hip_roll: 0.1077, l_hip_pitch: 0.0556, l_knee: 0.6697, l_ankle_pitch: 0.5674, l_ankle_roll: -0.0806, r_hip_yaw: -0.0155, r_hip_roll: -0.0205, r_hip_pitch: 0.4091, r_knee: 0.7561, r_ankle_pitch: 0.3006,
    r_ankle_roll: 0.0477}
- beat: 10.625
  pose: {head_pan: 0.01, head_tilt: -0.1447, l_shoulder_pitch: -0.1324, l_shoulder_roll: 0.2756, l_elbow: 0.1597, r_shoulder_pitch: -0.1212, r_shoulder_roll: -0.165, r_elbow: 0.3004, l_hip_yaw: -0.0136,
    l_hip_roll: 0.1182, l_hip_pitch: 0.0494, l_knee: 0.6708, l_ankle_pitch: 0.5731, l_ankle_roll: -0.0846, r_hip_yaw: -0.0074, r_hip_roll: -0.0101, r_hip_pitch: 0.4053, r_knee: 0.7553, r_ankle_pitch: 0.3021,
    r_ankle_roll: 0.0438}
- beat: 10.75
  pose: {head_pan: 0.0078, head_tilt: -0.1503, l_shoulder_pitch: -0.1568, l_shoulder_roll: 0.2633, l_elbow: 0.1733, r_shoulder_pitch: -0.1425, r_shoulder_roll: -0.1572, r_elbow: 0.2765, l_hip_yaw: -0.0041,
    l_hip_roll: 0.1244, l_hip_pitch: 0.0448, l_knee: 0.6711, l_ankle_pitch: 0.5771, l_ankle_roll: -0.0868, r_hip_yaw: 0.0022, r_hip_roll: -0.0041, r_hip_pitch: 0.4041, r_knee: 0.7551, r_ankle_pitch: 0.3022,
    r_ankle_roll: 0.0419}
- beat: 10.875
  pose: {head_pan: 0.0063, head_tilt: -0.1533, l_shoulder_pitch: -0.1655, l_shoulder_roll: 0.252, l_elbow: 0.1808, r_shoulder_pitch: -0.1516, r_shoulder_roll: -0.1549, r_elbow: 0.2682, l_hip_yaw: 0.002,
    l_hip_roll: 0.1277, l_hip_pitch: 0.0427, l_knee: 0.6714, l_ankle_pitch: 0.5792, l_ankle_roll: -0.0878, r_hip_yaw: 0.0084, r_hip_roll: -0.0009, r_hip_pitch: 0.4039, r_knee: 0.7547, r_ankle_pitch: 0.3016,
    r_ankle_roll: 0.041}
- beat: 11
  pose: {head_pan: 0.0053, head_tilt: -0.1551, l_shoulder_pitch: -0.1682, l_shoulder_roll: 0.2451, l_elbow: 0.1845, r_shoulder_pitch: -0.1558, r_shoulder_roll: -0.154, r_elbow: 0.2653, l_hip_yaw: 0.0054,
    l_hip_roll: 0.1295, l_hip_pitch: 0.0417, l_knee: 0.6717, l_ankle_pitch: 0.5802, l_ankle_roll: -0.0883, r_hip_yaw: 0.0118, r_hip_roll: 0.0009, r_hip_pitch: 0.4039, r_knee: 0.7542, r_ankle_pitch: 0.301,
    r_ankle_roll: 0.0405}
- beat: 11.125
  pose: {head_pan: 0.0044, head_tilt: -0.1567, l_shoulder_pitch: -0.1681, l_shoulder_roll: 0.2387, l_elbow: 0.1874, r_shoulder_pitch: -0.1589, r_shoulder_roll: -0.1533, r_elbow: 0.2647, l_hip_yaw: 0.0083,
    l_hip_roll: 0.1312, l_hip_pitch: 0.0412, l_knee: 0.6721, l_ankle_pitch: 0.5811, l_ankle_roll: -0.0888, r_hip_yaw: 0.0147, r_hip_roll: 0.0025, r_hip_pitch: 0.4039, r_knee: 0.7536, r_ankle_pitch: 0.3003,
    r_ankle_roll: 0.04}
- beat: 11.25
  pose: {head_pan: 0.0031, head_tilt: -0.1592, l_shoulder_pitch: -0.1657, l_shoulder_roll: 0.2283, l_elbow: 0.1934, r_shoulder_pitch: -0.1628, r_shoulder_roll: -0.1519, r_elbow: 0.2658, l_hip_yaw: 0.0125,
    l_hip_roll: 0.1338, l_hip_pitch: 0.0407, l_knee: 0.6729, l_ankle_pitch: 0.5823, l_ankle_roll: -0.0895, r_hip_yaw: 0.0189, r_hip_roll: 0.005, r_hip_pitch: 0.4041, r_knee: 0.7525, r_ankle_pitch: 0.2989,
    r_ankle_roll: 0.0394}
- beat: 11.375
  pose: {head_pan: 0.0017, head_tilt: -0.1623, l_shoulder_pitch: -0.1556, l_shoulder_roll: 0.2118, l_elbow: 0.2128, r_shoulder_pitch: -0.1628, r_shoulder_roll: -0.1501, r_elbow: 0.271, l_hip_yaw: 0.0182,
    l_hip_roll: 0.1366, l_hip_pitch: 0.0413, l_knee: 0.6742, l_ankle_pitch: 0.5833, l_ankle_roll: -0.0903, r_hip_yaw: 0.0246, r_hip_roll: 0.0078, r_hip_pitch: 0.4051, r_knee: 0.7504, r_ankle_pitch: 0.2962,
    r_ankle_roll: 0.0388}
- beat: 11.5
  pose: {head_pan: 0.0001, head_tilt: -0.1646, l_shoulder_pitch: -0.1172, l_shoulder_roll: 0.1848, l_elbow: 0.2494, r_shoulder_pitch: -0.147, r_shoulder_roll: -0.1514, r_elbow: 0.2828, l_hip_yaw: 0.0265,
    l_hip_roll: 0.1389, l_hip_pitch: 0.0451, l_knee: 0.6767, l_ankle_pitch: 0.5833, l_ankle_roll: -0.0904, r_hip_yaw: 0.0328, r_hip_roll: 0.0099, r_hip_pitch: 0.4086, r_knee: 0.7462, r_ankle_pitch: 0.2897,
    r_ankle_roll: 0.0387}
- beat: 11.625
  pose: {head_pan: -0.0012, head_tilt: -0.1643, l_shoulder_pitch: -0.0485, l_shoulder_roll: 0.1536, l_elbow: 0.2587, r_shoulder_pitch: -0.1216, r_shoulder_roll: -0.1574, r_elbow: 0.3088, l_hip_yaw: 0.0379,
    l_hip_roll: 0.1397, l_hip_pitch: 0.0531, l_knee: 0.6796, l_ankle_pitch: 0.5817, l_ankle_roll: -0.09, r_hip_yaw: 0.0437, r_hip_roll: 0.0106, r_hip_pitch: 0.4159, r_knee: 0.7399, r_ankle_pitch: 0.2796,
    r_ankle_roll: 0.0393}
- beat: 11.75
  pose: {head_pan: -0.0007, head_tilt: -0.1622, l_shoulder_pitch: 0.0025, l_shoulder_roll: 0.1359, l_elbow: 0.2624, r_shoulder_pitch: -0.0991, r_shoulder_roll: -0.1632, r_elbow: 0.3416, l_hip_yaw: 0.0495,
    l_hip_roll: 0.1387, l_hip_pitch: 0.06, l_knee: 0.6809, l_ankle_pitch: 0.5799, l_ankle_roll: -0.0892, r_hip_yaw: 0.0548, r_hip_roll: 0.0094, r_hip_pitch: 0.4238, r_knee: 0.7353, r_ankle_pitch: 0.2709,
    r_ankle_roll: 0.0402}
- beat: 11.875
  pose: {head_pan: 0.0005, head_tilt: -0.1608, l_shoulder_pitch: 0.0272, l_shoulder_roll: 0.1289, l_elbow: 0.2695, r_shoulder_pitch: -0.0856, r_shoulder_roll: -0.1665, r_elbow: 0.3665, l_hip_yaw: 0.0585,
    l_hip_roll: 0.1376, l_hip_pitch: 0.0634, l_knee: 0.6811, l_ankle_pitch: 0.5789, l_ankle_roll: -0.0887, r_hip_yaw: 0.0635, r_hip_roll: 0.0082, r_hip_pitch: 0.4291, r_knee: 0.7333, r_ankle_pitch: 0.2658,
    r_ankle_roll: 0.0409}
- beat: 12
  pose: {head_pan: 0.0016, head_tilt: -0.1601, l_shoulder_pitch: 0.0391, l_shoulder_roll: 0.1258, l_elbow: 0.2746, r_shoulder_pitch: -0.078, r_shoulder_roll: -0.1681, r_elbow: 0.382, l_hip_yaw: 0.0644,
    l_hip_roll: 0.1369, l_hip_pitch: 0.0648, l_knee: 0.6809, l_ankle_pitch: 0.5785, l_ankle_roll: -0.0884, r_hip_yaw: 0.0692, r_hip_roll: 0.0073, r_hip_pitch: 0.4322, r_knee: 0.7324, r_ankle_pitch: 0.263,
    r_ankle_roll: 0.0413}
- beat: 12.125
  pose: {head_pan: 0.0029, head_tilt: -0.1595, l_shoulder_pitch: 0.0481, l_shoulder_roll: 0.1237, l_elbow: 0.2791, r_shoulder_pitch: -0.0712, r_shoulder_roll: -0.1695, r_elbow: 0.3967, l_hip_yaw: 0.071,
    l_hip_roll: 0.1361, l_hip_pitch: 0.0658, l_knee: 0.6806, l_ankle_pitch: 0.5783, l_ankle_roll: -0.0881, r_hip_yaw: 0.0757, r_hip_roll: 0.0064, r_hip_pitch: 0.4353, r_knee: 0.7319, r_ankle_pitch: 0.2604,
    r_ankle_roll: 0.0417}
- beat: 12.25
  pose: {head_pan: 0.0052, head_tilt: -0.1584, l_shoulder_pitch: 0.0603, l_shoulder_roll: 0.1217, l_elbow: 0.2868, r_shoulder_pitch: -0.0608, r_shoulder_roll: -0.1715, r_elbow: 0.4188, l_hip_yaw: 0.0822,
    l_hip_roll: 0.1349, l_hip_pitch: 0.0671, l_knee: 0.6799, l_ankle_pitch: 0.578, l_ankle_roll: -0.0878, r_hip_yaw: 0.0867, r_hip_roll: 0.0049, r_hip_pitch: 0.4405, r_knee: 0.7311, r_ankle_pitch: 0.2562,
    r_ankle_roll: 0.0423}
- beat: 12.375
  pose: {head_pan: 0.0083, head_tilt: -0.1555, l_shoulder_pitch: 0.0729, l_shoulder_roll: 0.1233, l_elbow: 0.3039, r_shoulder_pitch: -0.049, r_shoulder_roll: -0.1736, r_elbow: 0.4443, l_hip_yaw: 0.0976,
    l_hip_roll: 0.1332, l_hip_pitch: 0.07, l_knee: 0.6787, l_ankle_pitch: 0.5774, l_ankle_roll: -0.0874, r_hip_yaw: 0.1017, r_hip_roll: 0.0027, r_hip_pitch: 0.4484, r_knee: 0.7295, r_ankle_pitch: 0.25,
    r_ankle_roll: 0.0431}
- beat: 12.5
  pose: {head_pan: 0.0088, head_tilt: -0.1506, l_shoulder_pitch: 0.0799, l_shoulder_roll: 0.134, l_elbow: 0.3432, r_shoulder_pitch: -0.0486, r_shoulder_roll: -0.1756, r_elbow: 0.4676, l_hip_yaw: 0.1072,
    l_hip_roll: 0.131, l_hip_pitch: 0.076, l_knee: 0.6779, l_ankle_pitch: 0.5754, l_ankle_roll: -0.087, r_hip_yaw: 0.1107, r_hip_roll: 0.0002, r_hip_pitch: 0.4565, r_knee: 0.7267, r_ankle_pitch: 0.244,
    r_ankle_roll: 0.0438}
- beat: 12.625
  pose: {head_pan: 0.0074, head_tilt: -0.1492, l_shoulder_pitch: 0.0743, l_shoulder_roll: 0.1509, l_elbow: 0.3741, r_shoulder_pitch: -0.0614, r_shoulder_roll: -0.1814, r_elbow: 0.4844, l_hip_yaw: 0.109,
    l_hip_roll: 0.1262, l_hip_pitch: 0.0783, l_knee: 0.6755, l_ankle_pitch: 0.5733, l_ankle_roll: -0.0857, r_hip_yaw: 0.1121, r_hip_roll: -0.0045, r_hip_pitch: 0.4608, r_knee: 0.7276, r_ankle_pitch: 0.2431,
    r_ankle_roll: 0.0451}
- beat: 12.75
  pose: {head_pan: 0.0055, head_tilt: -0.1469, l_shoulder_pitch: 0.064, l_shoulder_roll: 0.1626, l_elbow: 0.3815, r_shoulder_pitch: -0.0791, r_shoulder_roll: -0.1867, r_elbow: 0.4794, l_hip_yaw: 0.1027,
    l_hip_roll: 0.1202, l_hip_pitch: 0.0774, l_knee: 0.6724, l_ankle_pitch: 0.5712, l_ankle_roll: -0.0837, r_hip_yaw: 0.1057, r_hip_roll: -0.0102, r_hip_pitch: 0.461, r_knee: 0.7315, r_ankle_pitch: 0.2469,
    r_ankle_roll: 0.0467}
- beat: 12.875
  pose: {head_pan: 0.0036, head_tilt: -0.1435, l_shoulder_pitch: 0.0565, l_shoulder_roll: 0.1665, l_elbow: 0.3785, r_shoulder_pitch: -0.0917, r_shoulder_roll: -0.1887, r_elbow: 0.4651, l_hip_yaw: 0.0942,
    l_hip_roll: 0.116, l_hip_pitch: 0.0761, l_knee: 0.6706, l_ankle_pitch: 0.5699, l_ankle_roll: -0.0822, r_hip_yaw: 0.0974, r_hip_roll: -0.014, r_hip_pitch: 0.4592, r_knee: 0.7347, r_ankle_pitch: 0.2512,
    r_ankle_roll: 0.0478}
- beat: 13
  pose: {head_pan: 0.0023, head_tilt: -0.141, l_shoulder_pitch: 0.0515, l_shoulder_roll: 0.1674, l_elbow: 0.3744, r_shoulder_pitch: -0.099, r_shoulder_roll: -0.1895, r_elbow: 0.453, l_hip_yaw: 0.088, l_hip_roll: 0.1136,
    l_hip_pitch: 0.075, l_knee: 0.6695, l_ankle_pitch: 0.5692, l_ankle_roll: -0.0813, r_hip_yaw: 0.0913, r_hip_roll: -0.0162, r_hip_pitch: 0.4573, r_knee: 0.7368, r_ankle_pitch: 0.2543, r_ankle_roll: 0.0485}
- beat: 13.125
  pose: {head_pan: 0.0009, head_tilt: -0.1392, l_shoulder_pitch: 0.0446, l_shoulder_roll: 0.1674, l_elbow: 0.3675, r_shoulder_pitch: -0.1051, r_shoulder_roll: -0.1898, r_elbow: 0.4369, l_hip_yaw: 0.0811,
    l_hip_roll: 0.1113, l_hip_pitch: 0.0726, l_knee: 0.6685, l_ankle_pitch: 0.5689, l_ankle_roll: -0.0805, r_hip_yaw: 0.0845, r_hip_roll: -0.0183, r_hip_pitch: 0.4544, r_knee: 0.7396, r_ankle_pitch: 0.2583,
    r_ankle_roll: 0.0491}
- beat: 13.25
  pose: {head_pan: -0.0011, head_tilt: -0.1375, l_shoulder_pitch: 0.0305, l_shoulder_roll: 0.167, l_elbow: 0.3524, r_shoulder_pitch: -0.1137, r_shoulder_roll: -0.1896, r_elbow: 0.4061, l_hip_yaw: 0.0695,
    l_hip_roll: 0.1076, l_hip_pitch: 0.0673, l_knee: 0.6668, l_ankle_pitch: 0.5688, l_ankle_roll: -0.0791, r_hip_yaw: 0.0734, r_hip_roll: -0.0216, r_hip_pitch: 0.4486, r_knee: 0.745, r_ankle_pitch: 0.2658,
    r_ankle_roll: 0.0502}
- beat: 13.375
  pose: {head_pan: -0.0033, head_tilt: -0.139, l_shoulder_pitch: 0.0021, l_shoulder_roll: 0.1663, l_elbow: 0.3194, r_shoulder_pitch: -0.1217, r_shoulder_roll: -0.1857, r_elbow: 0.3513, l_hip_yaw: 0.0533,
    l_hip_roll: 0.1017, l_hip_pitch: 0.0563, l_knee: 0.6637, l_ankle_pitch: 0.5696, l_ankle_roll: -0.077, r_hip_yaw: 0.0582, r_hip_roll: -0.027, r_hip_pitch: 0.4386, r_knee: 0.7549, r_ankle_pitch: 0.2787,
    r_ankle_roll: 0.0519}
- beat: 13.5
  pose: {head_pan: -0.0043, head_tilt: -0.1432, l_shoulder_pitch: -0.0307, l_shoulder_roll: 0.1666, l_elbow: 0.2714, r_shoulder_pitch: -0.1234, r_shoulder_roll: -0.1787, r_elbow: 0.2927, l_hip_yaw: 0.0384,
    l_hip_roll: 0.0936, l_hip_pitch: 0.0446, l_knee: 0.6597, l_ankle_pitch: 0.5703, l_ankle_roll: -0.0743, r_hip_yaw: 0.0441, r_hip_roll: -0.0349, r_hip_pitch: 0.4293, r_knee: 0.7661, r_ankle_pitch: 0.2922,
    r_ankle_roll: 0.0543}
- beat: 13.625
  pose: {head_pan: -0.0049, head_tilt: -0.1461, l_shoulder_pitch: -0.0464, l_shoulder_roll: 0.1673, l_elbow: 0.2386, r_shoulder_pitch: -0.1252, r_shoulder_roll: -0.1835, r_elbow: 0.2698, l_hip_yaw: 0.0264,
    l_hip_roll: 0.0845, l_hip_pitch: 0.0348, l_knee: 0.6565, l_ankle_pitch: 0.5704, l_ankle_roll: -0.071, r_hip_yaw: 0.0329, r_hip_roll: -0.0439, r_hip_pitch: 0.4217, r_knee: 0.776, r_ankle_pitch: 0.3032,
    r_ankle_roll: 0.0574}
- beat: 13.75
  pose: {head_pan: -0.0044, head_tilt: -0.1477, l_shoulder_pitch: -0.0426, l_shoulder_roll: 0.162, l_elbow: 0.2305, r_shoulder_pitch: -0.1247, r_shoulder_roll: -0.1938, r_elbow: 0.2751, l_hip_yaw: 0.0171,
    l_hip_roll: 0.0753, l_hip_pitch: 0.0293, l_knee: 0.6543, l_ankle_pitch: 0.5695, l_ankle_roll: -0.0675, r_hip_yaw: 0.0242, r_hip_roll: -0.0529, r_hip_pitch: 0.4173, r_knee: 0.783, r_ankle_pitch: 0.3102,
    r_ankle_roll: 0.0609}
- beat: 13.875
  pose: {head_pan: -0.0031, head_tilt: -0.1482, l_shoulder_pitch: -0.0326, l_shoulder_roll: 0.1542, l_elbow: 0.2342, r_shoulder_pitch: -0.1205, r_shoulder_roll: -0.2009, r_elbow: 0.2821, l_hip_yaw: 0.0103,
    l_hip_roll: 0.0682, l_hip_pitch: 0.028, l_knee: 0.653, l_ankle_pitch: 0.5677, l_ankle_roll: -0.0648, r_hip_yaw: 0.0177, r_hip_roll: -0.06, r_hip_pitch: 0.4158, r_knee: 0.7865, r_ankle_pitch: 0.3134,
    r_ankle_roll: 0.0636}
- beat: 14
  pose: {head_pan: -0.0021, head_tilt: -0.1484, l_shoulder_pitch: -0.0244, l_shoulder_roll: 0.1482, l_elbow: 0.2394, r_shoulder_pitch: -0.1164, r_shoulder_roll: -0.2049, r_elbow: 0.286, l_hip_yaw: 0.0059,
    l_hip_roll: 0.0636, l_hip_pitch: 0.028, l_knee: 0.6524, l_ankle_pitch: 0.5663, l_ankle_roll: -0.063, r_hip_yaw: 0.0133, r_hip_roll: -0.0645, r_hip_pitch: 0.4152, r_knee: 0.7883, r_ankle_pitch: 0.315,
    r_ankle_roll: 0.0654}
- beat: 14.125
  pose: {head_pan: -0.0009, head_tilt: -0.1486, l_shoulder_pitch: -0.0139, l_shoulder_roll: 0.1416, l_elbow: 0.2488, r_shoulder_pitch: -0.1111, r_shoulder_roll: -0.2084, r_elbow: 0.2886, l_hip_yaw: 0.0009,
    l_hip_roll: 0.059, l_hip_pitch: 0.0285, l_knee: 0.6519, l_ankle_pitch: 0.5647, l_ankle_roll: -0.0612, r_hip_yaw: 0.0084, r_hip_roll: -0.0691, r_hip_pitch: 0.4148, r_knee: 0.7897, r_ankle_pitch: 0.3162,
    r_ankle_roll: 0.0672}
- beat: 14.25
  pose: {head_pan: 0.001, head_tilt: -0.1491, l_shoulder_pitch: 0.0054, l_shoulder_roll: 0.131, l_elbow: 0.27, r_shoulder_pitch: -0.1012, r_shoulder_roll: -0.2134, r_elbow: 0.2926, l_hip_yaw: -0.0075, l_hip_roll: 0.0518,
    l_hip_pitch: 0.0295, l_knee: 0.6513, l_ankle_pitch: 0.562, l_ankle_roll: -0.0583, r_hip_yaw: 0.0002, r_hip_roll: -0.0763, r_hip_pitch: 0.4139, r_knee: 0.7919, r_ankle_pitch: 0.3181, r_ankle_roll: 0.07}
- beat: 14.375
  pose: {head_pan: 0.003, head_tilt: -0.1516, l_shoulder_pitch: 0.0378, l_shoulder_roll: 0.1181, l_elbow: 0.3199, r_shoulder_pitch: -0.0858, r_shoulder_roll: -0.2198, r_elbow: 0.3043, l_hip_yaw: -0.0189,
    l_hip_roll: 0.0427, l_hip_pitch: 0.0297, l_knee: 0.6512, l_ankle_pitch: 0.5589, l_ankle_roll: -0.0548, r_hip_yaw: -0.0109, r_hip_roll: -0.0854, r_hip_pitch: 0.4114, r_knee: 0.7949, r_ankle_pitch: 0.3208,
    r_ankle_roll: 0.0736}
- beat: 14.5
  pose: {head_pan: 0.0048, head_tilt: -0.1599, l_shoulder_pitch: 0.0755, l_shoulder_roll: 0.116, l_elbow: 0.4342, r_shoulder_pitch: -0.0699, r_shoulder_roll: -0.227, r_elbow: 0.3393, l_hip_yaw: -0.0267,
    l_hip_roll: 0.0349, l_hip_pitch: 0.0263, l_knee: 0.6517, l_ankle_pitch: 0.5572, l_ankle_roll: -0.052, r_hip_yaw: -0.0179, r_hip_roll: -0.0933, r_hip_pitch: 0.4069, r_knee: 0.7992, r_ankle_pitch: 0.3238,
    r_ankle_roll: 0.0765}
- beat: 14.625
  pose: {head_pan: 0.0073, head_tilt: -0.1715, l_shoulder_pitch: 0.1031, l_shoulder_roll: 0.1358, l_elbow: 0.6161, r_shoulder_pitch: -0.0519, r_shoulder_roll: -0.2301, r_elbow: 0.3701, l_hip_yaw: -0.0265,
    l_hip_roll: 0.029, l_hip_pitch: 0.0233, l_knee: 0.6514, l_ankle_pitch: 0.5556, l_ankle_roll: -0.0504, r_hip_yaw: -0.0172, r_hip_roll: -0.0993, r_hip_pitch: 0.406, r_knee: 0.8032, r_ankle_pitch: 0.3244,
    r_ankle_roll: 0.0782}
- beat: 14.75
  pose: {head_pan: 0.0094, head_tilt: -0.1829, l_shoulder_pitch: 0.1254, l_shoulder_roll: 0.1539, l_elbow: 0.7796, r_shoulder_pitch: -0.0301, r_shoulder_roll: -0.2289, r_elbow: 0.3801, l_hip_yaw: -0.021,
    l_hip_roll: 0.0256, l_hip_pitch: 0.022, l_knee: 0.6508, l_ankle_pitch: 0.5546, l_ankle_roll: -0.0496, r_hip_yaw: -0.0114, r_hip_roll: -0.1026, r_hip_pitch: 0.4081, r_knee: 0.8055, r_ankle_pitch: 0.3228,
    r_ankle_roll: 0.079}
- beat: 14.875
  pose: {head_pan: 0.0104, head_tilt: -0.1912, l_shoulder_pitch: 0.1453, l_shoulder_roll: 0.16, l_elbow: 0.8845, r_shoulder_pitch: -0.0134, r_shoulder_roll: -0.2279, r_elbow: 0.3793, l_hip_yaw: -0.0171,
    l_hip_roll: 0.0238, l_hip_pitch: 0.0216, l_knee: 0.6507, l_ankle_pitch: 0.5539, l_ankle_roll: -0.0491, r_hip_yaw: -0.0074, r_hip_roll: -0.1045, r_hip_pitch: 0.4096, r_knee: 0.8064, r_ankle_pitch: 0.3213,
    r_ankle_roll: 0.0795}
- beat: 15
  pose: {head_pan: 0.0108, head_tilt: -0.1962, l_shoulder_pitch: 0.1592, l_shoulder_roll: 0.1617, l_elbow: 0.9466, r_shoulder_pitch: -0.0032, r_shoulder_roll: -0.2274, r_elbow: 0.3768, l_hip_yaw: -0.0151,
    l_hip_roll: 0.0227, l_hip_pitch: 0.0215, l_knee: 0.6507, l_ankle_pitch: 0.5535, l_ankle_roll: -0.0487, r_hip_yaw: -0.0053, r_hip_roll: -0.1056, r_hip_pitch: 0.4104, r_knee: 0.8068, r_ankle_pitch: 0.3204,
    r_ankle_roll: 0.0799}
- beat: 15.125
  pose: {head_pan: 0.0111, head_tilt: -0.2011, l_shoulder_pitch: 0.1745, l_shoulder_roll: 0.1629, l_elbow: 1.0088, r_shoulder_pitch: 0.0056, r_shoulder_roll: -0.227, r_elbow: 0.373, l_hip_yaw: -0.0134,
    l_hip_roll: 0.0216, l_hip_pitch: 0.0215, l_knee: 0.6507, l_ankle_pitch: 0.5532, l_ankle_roll: -0.0483, r_hip_yaw: -0.0036, r_hip_roll: -0.1067, r_hip_pitch: 0.4111, r_knee: 0.8072, r_ankle_pitch: 0.3195,
    r_ankle_roll: 0.0803}
- beat: 15.25
  pose: {head_pan: 0.0114, head_tilt: -0.2088, l_shoulder_pitch: 0.2017, l_shoulder_roll: 0.1657, l_elbow: 1.1138, r_shoulder_pitch: 0.0171, r_shoulder_roll: -0.2264, r_elbow: 0.367, l_hip_yaw: -0.0105,
    l_hip_roll: 0.0201, l_hip_pitch: 0.0216, l_knee: 0.6507, l_ankle_pitch: 0.5526, l_ankle_roll: -0.0478, r_hip_yaw: -0.0006, r_hip_roll: -0.1082, r_hip_pitch: 0.4124, r_knee: 0.8075, r_ankle_pitch: 0.3181,
    r_ankle_roll: 0.0809}
- beat: 15.375
  pose: {head_pan: 0.0112, head_tilt: -0.2183, l_shoulder_pitch: 0.252, l_shoulder_roll: 0.1731, l_elbow: 1.2793, r_shoulder_pitch: 0.0247, r_shoulder_roll: -0.2253, r_elbow: 0.3616, l_hip_yaw: -0.0053,
    l_hip_roll: 0.0188, l_hip_pitch: 0.0225, l_knee: 0.6506, l_ankle_pitch: 0.5518, l_ankle_roll: -0.0473, r_hip_yaw: 0.0046, r_hip_roll: -0.1095, r_hip_pitch: 0.4152, r_knee: 0.8073, r_ankle_pitch: 0.3154,
    r_ankle_roll: 0.0814}
- beat: 15.5
  pose: {head_pan: 0.0112, head_tilt: -0.2257, l_shoulder_pitch: 0.3493, l_shoulder_roll: 0.177, l_elbow: 1.4875, r_shoulder_pitch: 0.0242, r_shoulder_roll: -0.2265, r_elbow: 0.3545, l_hip_yaw: 0.0015,
    l_hip_roll: 0.0174, l_hip_pitch: 0.027, l_knee: 0.6504, l_ankle_pitch: 0.55, l_ankle_roll: -0.0465, r_hip_yaw: 0.011, r_hip_roll: -0.111, r_hip_pitch: 0.4211, r_knee: 0.8051, r_ankle_pitch: 0.3102,
    r_ankle_roll: 0.0822}
- beat: 15.625
  pose: {head_pan: 0.013, head_tilt: -0.2345, l_shoulder_pitch: 0.4477, l_shoulder_roll: 0.1831, l_elbow: 1.6894, r_shoulder_pitch: 0.0231, r_shoulder_roll: -0.226, r_elbow: 0.328, l_hip_yaw: 0.0092, l_hip_roll: 0.0145,
    l_hip_pitch: 0.0316, l_knee: 0.6488, l_ankle_pitch: 0.548, l_ankle_roll: -0.0453, r_hip_yaw: 0.0181, r_hip_roll: -0.1139, r_hip_pitch: 0.4284, r_knee: 0.8038, r_ankle_pitch: 0.3058, r_ankle_roll: 0.0834}
- beat: 15.75
  pose: {head_pan: 0.0149, head_tilt: -0.244, l_shoulder_pitch: 0.4923, l_shoulder_roll: 0.2055, l_elbow: 1.8187, r_shoulder_pitch: 0.0106, r_shoulder_roll: -0.2221, r_elbow: 0.3109, l_hip_yaw: 0.0176,
    l_hip_roll: 0.0136, l_hip_pitch: 0.033, l_knee: 0.6468, l_ankle_pitch: 0.5477, l_ankle_roll: -0.0452, r_hip_yaw: 0.0261, r_hip_roll: -0.1149, r_hip_pitch: 0.434, r_knee: 0.804, r_ankle_pitch: 0.3036,
    r_ankle_roll: 0.0836}
- beat: 15.875
  pose: {head_pan: 0.0162, head_tilt: -0.2495, l_shoulder_pitch: 0.5079, l_shoulder_roll: 0.2244, l_elbow: 1.8779, r_shoulder_pitch: -0.0047, r_shoulder_roll: -0.2209, r_elbow: 0.3127, l_hip_yaw: 0.0236,
    l_hip_roll: 0.0139, l_hip_pitch: 0.0339, l_knee: 0.6455, l_ankle_pitch: 0.5477, l_ankle_roll: -0.0455, r_hip_yaw: 0.0318, r_hip_roll: -0.1147, r_hip_pitch: 0.4375, r_knee: 0.8038, r_ankle_pitch: 0.302,
    r_ankle_roll: 0.0834}
- beat: 16
  pose: {head_pan: 0.0169, head_tilt: -0.2522, l_shoulder_pitch: 0.5145, l_shoulder_roll: 0.2357, l_elbow: 1.9062, r_shoulder_pitch: -0.0157, r_shoulder_roll: -0.2212, r_elbow: 0.3189, l_hip_yaw: 0.0272,
    l_hip_roll: 0.0144, l_hip_pitch: 0.0347, l_knee: 0.6449, l_ankle_pitch: 0.5478, l_ankle_roll: -0.0457, r_hip_yaw: 0.0353, r_hip_roll: -0.1143, r_hip_pitch: 0.4398, r_knee: 0.8034, r_ankle_pitch: 0.3009,
    r_ankle_roll: 0.0831}
