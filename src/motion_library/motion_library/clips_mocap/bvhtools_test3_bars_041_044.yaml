# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_041_044
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 41-44, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0186, head_tilt: -0.2858, l_shoulder_pitch: -0.1302, l_shoulder_roll: 0.1752, l_elbow: 0.3807, r_shoulder_pitch: -0.0943, r_shoulder_roll: -0.1814, r_elbow: 0.2599, l_hip_yaw: -0.1171,
    l_hip_roll: -0.081, l_hip_pitch: 0.2276, l_knee: 0.6763, l_ankle_pitch: 0.4159, l_ankle_roll: 0.0429, r_hip_yaw: -0.1186, r_hip_roll: -0.0356, r_hip_pitch: 0.2814, r_knee: 0.7521, r_ankle_pitch: 0.438,
    r_ankle_roll: -0.0024}
- beat: 0.125
  pose: {head_pan: 0.019, head_tilt: -0.2862, l_shoulder_pitch: -0.1291, l_shoulder_roll: 0.1755, l_elbow: 0.3792, r_shoulder_pitch: -0.0933, r_shoulder_roll: -0.1793, r_elbow: 0.2571, l_hip_yaw: -0.1161,
    l_hip_roll: -0.0797, l_hip_pitch: 0.2277, l_knee: 0.6769, l_ankle_pitch: 0.4164, l_ankle_roll: 0.0425, r_hip_yaw: -0.1176, r_hip_roll: -0.0343, r_hip_pitch: 0.2812, r_knee: 0.7513, r_ankle_pitch: 0.4374,
    r_ankle_roll: -0.003}
- beat: 0.25
  pose: {head_pan: 0.0197, head_tilt: -0.287, l_shoulder_pitch: -0.1274, l_shoulder_roll: 0.1764, l_elbow: 0.3768, r_shoulder_pitch: -0.0938, r_shoulder_roll: -0.1769, r_elbow: 0.2571, l_hip_yaw: -0.1135,
    l_hip_roll: -0.0778, l_hip_pitch: 0.2277, l_knee: 0.6778, l_ankle_pitch: 0.4173, l_ankle_roll: 0.0418, r_hip_yaw: -0.115, r_hip_roll: -0.0323, r_hip_pitch: 0.2811, r_knee: 0.7503, r_ankle_pitch: 0.4364,
    r_ankle_roll: -0.0038}
- beat: 0.375
  pose: {head_pan: 0.0206, head_tilt: -0.2887, l_shoulder_pitch: -0.1239, l_shoulder_roll: 0.179, l_elbow: 0.3743, r_shoulder_pitch: -0.1005, r_shoulder_roll: -0.1756, r_elbow: 0.2664, l_hip_yaw: -0.1086,
    l_hip_roll: -0.0753, l_hip_pitch: 0.2269, l_knee: 0.6789, l_ankle_pitch: 0.419, l_ankle_roll: 0.041, r_hip_yaw: -0.1101, r_hip_roll: -0.0295, r_hip_pitch: 0.281, r_knee: 0.7491, r_ankle_pitch: 0.4351,
    r_ankle_roll: -0.0049}
- beat: 0.5
  pose: {head_pan: 0.0204, head_tilt: -0.2913, l_shoulder_pitch: -0.1168, l_shoulder_roll: 0.1827, l_elbow: 0.3719, r_shoulder_pitch: -0.1126, r_shoulder_roll: -0.1767, r_elbow: 0.2792, l_hip_yaw: -0.1044,
    l_hip_roll: -0.0727, l_hip_pitch: 0.2256, l_knee: 0.6806, l_ankle_pitch: 0.421, l_ankle_roll: 0.0401, r_hip_yaw: -0.106, r_hip_roll: -0.0266, r_hip_pitch: 0.2798, r_knee: 0.7478, r_ankle_pitch: 0.4342,
    r_ankle_roll: -0.006}
- beat: 0.625
  pose: {head_pan: 0.02, head_tilt: -0.2915, l_shoulder_pitch: -0.118, l_shoulder_roll: 0.1832, l_elbow: 0.3758, r_shoulder_pitch: -0.1202, r_shoulder_roll: -0.1786, r_elbow: 0.2849, l_hip_yaw: -0.1005,
    l_hip_roll: -0.0694, l_hip_pitch: 0.2249, l_knee: 0.6825, l_ankle_pitch: 0.4232, l_ankle_roll: 0.0391, r_hip_yaw: -0.1021, r_hip_roll: -0.0232, r_hip_pitch: 0.2786, r_knee: 0.7459, r_ankle_pitch: 0.433,
    r_ankle_roll: -0.0072}
- beat: 0.75
  pose: {head_pan: 0.0204, head_tilt: -0.288, l_shoulder_pitch: -0.1229, l_shoulder_roll: 0.1824, l_elbow: 0.3792, r_shoulder_pitch: -0.1174, r_shoulder_roll: -0.1781, r_elbow: 0.2779, l_hip_yaw: -0.0963,
    l_hip_roll: -0.0653, l_hip_pitch: 0.2251, l_knee: 0.6847, l_ankle_pitch: 0.4252, l_ankle_roll: 0.0378, r_hip_yaw: -0.0979, r_hip_roll: -0.0189, r_hip_pitch: 0.2781, r_knee: 0.7433, r_ankle_pitch: 0.4309,
    r_ankle_roll: -0.0086}
- beat: 0.875
  pose: {head_pan: 0.0206, head_tilt: -0.2844, l_shoulder_pitch: -0.125, l_shoulder_roll: 0.1818, l_elbow: 0.3779, r_shoulder_pitch: -0.1121, r_shoulder_roll: -0.1763, r_elbow: 0.2677, l_hip_yaw: -0.0932,
    l_hip_roll: -0.0621, l_hip_pitch: 0.2254, l_knee: 0.6864, l_ankle_pitch: 0.4267, l_ankle_roll: 0.0368, r_hip_yaw: -0.0948, r_hip_roll: -0.0155, r_hip_pitch: 0.2777, r_knee: 0.7413, r_ankle_pitch: 0.4294,
    r_ankle_roll: -0.0098}
- beat: 1
  pose: {head_pan: 0.0207, head_tilt: -0.2819, l_shoulder_pitch: -0.1257, l_shoulder_roll: 0.1814, l_elbow: 0.3759, r_shoulder_pitch: -0.1083, r_shoulder_roll: -0.1748, r_elbow: 0.2605, l_hip_yaw: -0.0912,
    l_hip_roll: -0.0601, l_hip_pitch: 0.2255, l_knee: 0.6875, l_ankle_pitch: 0.4276, l_ankle_roll: 0.0361, r_hip_yaw: -0.0928, r_hip_roll: -0.0134, r_hip_pitch: 0.2774, r_knee: 0.7401, r_ankle_pitch: 0.4284,
    r_ankle_roll: -0.0106}
- beat: 1.125
  pose: {head_pan: 0.0206, head_tilt: -0.2794, l_shoulder_pitch: -0.126, l_shoulder_roll: 0.1812, l_elbow: 0.3737, r_shoulder_pitch: -0.1053, r_shoulder_roll: -0.173, r_elbow: 0.2541, l_hip_yaw: -0.0893,
    l_hip_roll: -0.058, l_hip_pitch: 0.2255, l_knee: 0.6887, l_ankle_pitch: 0.4287, l_ankle_roll: 0.0354, r_hip_yaw: -0.0909, r_hip_roll: -0.0112, r_hip_pitch: 0.2769, r_knee: 0.7389, r_ankle_pitch: 0.4275,
    r_ankle_roll: -0.0114}
- beat: 1.25
  pose: {head_pan: 0.0199, head_tilt: -0.2752, l_shoulder_pitch: -0.1259, l_shoulder_roll: 0.1811, l_elbow: 0.3708, r_shoulder_pitch: -0.1019, r_shoulder_roll: -0.1702, r_elbow: 0.246, l_hip_yaw: -0.0862,
    l_hip_roll: -0.0544, l_hip_pitch: 0.225, l_knee: 0.6909, l_ankle_pitch: 0.4307, l_ankle_roll: 0.0342, r_hip_yaw: -0.0879, r_hip_roll: -0.0075, r_hip_pitch: 0.2755, r_knee: 0.7369, r_ankle_pitch: 0.4263,
    r_ankle_roll: -0.0127}
- beat: 1.375
  pose: {head_pan: 0.0177, head_tilt: -0.2689, l_shoulder_pitch: -0.1235, l_shoulder_roll: 0.1819, l_elbow: 0.3688, r_shoulder_pitch: -0.1026, r_shoulder_roll: -0.1672, r_elbow: 0.2438, l_hip_yaw: -0.0826,
    l_hip_roll: -0.0487, l_hip_pitch: 0.2231, l_knee: 0.695, l_ankle_pitch: 0.4346, l_ankle_roll: 0.0323, r_hip_yaw: -0.0843, r_hip_roll: -0.0017, r_hip_pitch: 0.2715, r_knee: 0.7338, r_ankle_pitch: 0.4251,
    r_ankle_roll: -0.0148}
- beat: 1.5
  pose: {head_pan: 0.0155, head_tilt: -0.2598, l_shoulder_pitch: -0.1128, l_shoulder_roll: 0.1838, l_elbow: 0.3574, r_shoulder_pitch: -0.1059, r_shoulder_roll: -0.1678, r_elbow: 0.2568, l_hip_yaw: -0.078,
    l_hip_roll: -0.0417, l_hip_pitch: 0.2205, l_knee: 0.7003, l_ankle_pitch: 0.4395, l_ankle_roll: 0.0301, r_hip_yaw: -0.0799, r_hip_roll: 0.0055, r_hip_pitch: 0.2662, r_knee: 0.7302, r_ankle_pitch: 0.4237,
    r_ankle_roll: -0.0172}
- beat: 1.625
  pose: {head_pan: 0.0164, head_tilt: -0.247, l_shoulder_pitch: -0.1037, l_shoulder_roll: 0.1852, l_elbow: 0.337, r_shoulder_pitch: -0.0965, r_shoulder_roll: -0.1707, r_elbow: 0.2716, l_hip_yaw: -0.0671,
    l_hip_roll: -0.0352, l_hip_pitch: 0.2197, l_knee: 0.7037, l_ankle_pitch: 0.443, l_ankle_roll: 0.028, r_hip_yaw: -0.069, r_hip_roll: 0.0123, r_hip_pitch: 0.2662, r_knee: 0.727, r_ankle_pitch: 0.4198,
    r_ankle_roll: -0.0196}
- beat: 1.75
  pose: {head_pan: 0.018, head_tilt: -0.237, l_shoulder_pitch: -0.1052, l_shoulder_roll: 0.1855, l_elbow: 0.3298, r_shoulder_pitch: -0.0843, r_shoulder_roll: -0.1722, r_elbow: 0.277, l_hip_yaw: -0.0557,
    l_hip_roll: -0.0306, l_hip_pitch: 0.2183, l_knee: 0.7056, l_ankle_pitch: 0.446, l_ankle_roll: 0.0264, r_hip_yaw: -0.0576, r_hip_roll: 0.0172, r_hip_pitch: 0.2671, r_knee: 0.7251, r_ankle_pitch: 0.4167,
    r_ankle_roll: -0.0214}
- beat: 1.875
  pose: {head_pan: 0.0187, head_tilt: -0.2313, l_shoulder_pitch: -0.1075, l_shoulder_roll: 0.1855, l_elbow: 0.3286, r_shoulder_pitch: -0.0768, r_shoulder_roll: -0.1724, r_elbow: 0.277, l_hip_yaw: -0.049,
    l_hip_roll: -0.0276, l_hip_pitch: 0.217, l_knee: 0.7071, l_ankle_pitch: 0.4481, l_ankle_roll: 0.0254, r_hip_yaw: -0.051, r_hip_roll: 0.0204, r_hip_pitch: 0.267, r_knee: 0.724, r_ankle_pitch: 0.4151,
    r_ankle_roll: -0.0226}
- beat: 2
  pose: {head_pan: 0.019, head_tilt: -0.2281, l_shoulder_pitch: -0.1085, l_shoulder_roll: 0.1855, l_elbow: 0.3279, r_shoulder_pitch: -0.0725, r_shoulder_roll: -0.1723, r_elbow: 0.276, l_hip_yaw: -0.0453,
    l_hip_roll: -0.0257, l_hip_pitch: 0.2163, l_knee: 0.7081, l_ankle_pitch: 0.4494, l_ankle_roll: 0.0248, r_hip_yaw: -0.0474, r_hip_roll: 0.0223, r_hip_pitch: 0.2667, r_knee: 0.7232, r_ankle_pitch: 0.4142,
    r_ankle_roll: -0.0233}
- beat: 2.125
  pose: {head_pan: 0.0191, head_tilt: -0.2252, l_shoulder_pitch: -0.1081, l_shoulder_roll: 0.186, l_elbow: 0.3258, r_shoulder_pitch: -0.068, r_shoulder_roll: -0.172, r_elbow: 0.2739, l_hip_yaw: -0.0424,
    l_hip_roll: -0.0238, l_hip_pitch: 0.2157, l_knee: 0.7092, l_ankle_pitch: 0.4507, l_ankle_roll: 0.0241, r_hip_yaw: -0.0444, r_hip_roll: 0.0243, r_hip_pitch: 0.2663, r_knee: 0.7224, r_ankle_pitch: 0.4133,
    r_ankle_roll: -0.024}
- beat: 2.25
  pose: {head_pan: 0.0192, head_tilt: -0.2208, l_shoulder_pitch: -0.1051, l_shoulder_roll: 0.1873, l_elbow: 0.3205, r_shoulder_pitch: -0.0605, r_shoulder_roll: -0.1715, r_elbow: 0.2688, l_hip_yaw: -0.0381,
    l_hip_roll: -0.0206, l_hip_pitch: 0.2151, l_knee: 0.7111, l_ankle_pitch: 0.4525, l_ankle_roll: 0.023, r_hip_yaw: -0.0402, r_hip_roll: 0.0276, r_hip_pitch: 0.2656, r_knee: 0.7209, r_ankle_pitch: 0.4118,
    r_ankle_roll: -0.0251}
- beat: 2.375
  pose: {head_pan: 0.019, head_tilt: -0.2151, l_shoulder_pitch: -0.095, l_shoulder_roll: 0.1905, l_elbow: 0.3104, r_shoulder_pitch: -0.0487, r_shoulder_roll: -0.1695, r_elbow: 0.2566, l_hip_yaw: -0.0337,
    l_hip_roll: -0.016, l_hip_pitch: 0.2146, l_knee: 0.7139, l_ankle_pitch: 0.4548, l_ankle_roll: 0.0214, r_hip_yaw: -0.0358, r_hip_roll: 0.0322, r_hip_pitch: 0.2644, r_knee: 0.7187, r_ankle_pitch: 0.4099,
    r_ankle_roll: -0.0268}
- beat: 2.5
  pose: {head_pan: 0.0178, head_tilt: -0.2077, l_shoulder_pitch: -0.0841, l_shoulder_roll: 0.1935, l_elbow: 0.3179, r_shoulder_pitch: -0.037, r_shoulder_roll: -0.164, r_elbow: 0.2422, l_hip_yaw: -0.0277,
    l_hip_roll: -0.0105, l_hip_pitch: 0.2137, l_knee: 0.7173, l_ankle_pitch: 0.4577, l_ankle_roll: 0.0194, r_hip_yaw: -0.03, r_hip_roll: 0.0378, r_hip_pitch: 0.2628, r_knee: 0.7162, r_ankle_pitch: 0.4075,
    r_ankle_roll: -0.0289}
- beat: 2.625
  pose: {head_pan: 0.0152, head_tilt: -0.1997, l_shoulder_pitch: -0.083, l_shoulder_roll: 0.1954, l_elbow: 0.3548, r_shoulder_pitch: -0.0338, r_shoulder_roll: -0.1602, r_elbow: 0.2456, l_hip_yaw: -0.0192,
    l_hip_roll: -0.004, l_hip_pitch: 0.2112, l_knee: 0.7212, l_ankle_pitch: 0.4619, l_ankle_roll: 0.0172, r_hip_yaw: -0.0215, r_hip_roll: 0.0442, r_hip_pitch: 0.2603, r_knee: 0.7137, r_ankle_pitch: 0.4052,
    r_ankle_roll: -0.0312}
- beat: 2.75
  pose: {head_pan: 0.0129, head_tilt: -0.1961, l_shoulder_pitch: -0.0822, l_shoulder_roll: 0.1968, l_elbow: 0.3777, r_shoulder_pitch: -0.0393, r_shoulder_roll: -0.1611, r_elbow: 0.2611, l_hip_yaw: -0.0134,
    l_hip_roll: 0.0002, l_hip_pitch: 0.2084, l_knee: 0.724, l_ankle_pitch: 0.4653, l_ankle_roll: 0.0157, r_hip_yaw: -0.0158, r_hip_roll: 0.0485, r_hip_pitch: 0.2577, r_knee: 0.7124, r_ankle_pitch: 0.4043,
    r_ankle_roll: -0.0326}
- beat: 2.875
  pose: {head_pan: 0.0116, head_tilt: -0.1952, l_shoulder_pitch: -0.0801, l_shoulder_roll: 0.1973, l_elbow: 0.382, r_shoulder_pitch: -0.0448, r_shoulder_roll: -0.163, r_elbow: 0.2746, l_hip_yaw: -0.0102,
    l_hip_roll: 0.0025, l_hip_pitch: 0.2068, l_knee: 0.7256, l_ankle_pitch: 0.4672, l_ankle_roll: 0.015, r_hip_yaw: -0.0127, r_hip_roll: 0.0508, r_hip_pitch: 0.2562, r_knee: 0.7117, r_ankle_pitch: 0.4039,
    r_ankle_roll: -0.0334}
- beat: 3
  pose: {head_pan: 0.0109, head_tilt: -0.195, l_shoulder_pitch: -0.0783, l_shoulder_roll: 0.1972, l_elbow: 0.3814, r_shoulder_pitch: -0.0483, r_shoulder_roll: -0.1642, r_elbow: 0.2834, l_hip_yaw: -0.0083,
    l_hip_roll: 0.0039, l_hip_pitch: 0.206, l_knee: 0.7265, l_ankle_pitch: 0.4683, l_ankle_roll: 0.0146, r_hip_yaw: -0.0109, r_hip_roll: 0.0522, r_hip_pitch: 0.2554, r_knee: 0.7112, r_ankle_pitch: 0.4035,
    r_ankle_roll: -0.0338}
- beat: 3.125
  pose: {head_pan: 0.0103, head_tilt: -0.1949, l_shoulder_pitch: -0.0758, l_shoulder_roll: 0.1968, l_elbow: 0.3784, r_shoulder_pitch: -0.0517, r_shoulder_roll: -0.1653, r_elbow: 0.2923, l_hip_yaw: -0.0064,
    l_hip_roll: 0.0054, l_hip_pitch: 0.2056, l_knee: 0.7274, l_ankle_pitch: 0.4693, l_ankle_roll: 0.0141, r_hip_yaw: -0.009, r_hip_roll: 0.0537, r_hip_pitch: 0.2549, r_knee: 0.7105, r_ankle_pitch: 0.403,
    r_ankle_roll: -0.0343}
- beat: 3.25
  pose: {head_pan: 0.0094, head_tilt: -0.1948, l_shoulder_pitch: -0.071, l_shoulder_roll: 0.1958, l_elbow: 0.372, r_shoulder_pitch: -0.0568, r_shoulder_roll: -0.1664, r_elbow: 0.3057, l_hip_yaw: -0.0031,
    l_hip_roll: 0.008, l_hip_pitch: 0.2053, l_knee: 0.7288, l_ankle_pitch: 0.4707, l_ankle_roll: 0.0133, r_hip_yaw: -0.0056, r_hip_roll: 0.0563, r_hip_pitch: 0.2546, r_knee: 0.7093, r_ankle_pitch: 0.4018,
    r_ankle_roll: -0.0351}
- beat: 3.375
  pose: {head_pan: 0.0087, head_tilt: -0.1944, l_shoulder_pitch: -0.0635, l_shoulder_roll: 0.1939, l_elbow: 0.3613, r_shoulder_pitch: -0.0617, r_shoulder_roll: -0.1652, r_elbow: 0.3168, l_hip_yaw: 0.0028,
    l_hip_roll: 0.0122, l_hip_pitch: 0.2057, l_knee: 0.7308, l_ankle_pitch: 0.4727, l_ankle_roll: 0.0118, r_hip_yaw: 0.0002, r_hip_roll: 0.0604, r_hip_pitch: 0.2551, r_knee: 0.7071, r_ankle_pitch: 0.3994,
    r_ankle_roll: -0.0365}
- beat: 3.5
  pose: {head_pan: 0.0078, head_tilt: -0.1933, l_shoulder_pitch: -0.0599, l_shoulder_roll: 0.1933, l_elbow: 0.3494, r_shoulder_pitch: -0.0605, r_shoulder_roll: -0.158, r_elbow: 0.3047, l_hip_yaw: 0.0112,
    l_hip_roll: 0.0175, l_hip_pitch: 0.2072, l_knee: 0.7329, l_ankle_pitch: 0.4746, l_ankle_roll: 0.0099, r_hip_yaw: 0.0087, r_hip_roll: 0.0656, r_hip_pitch: 0.2574, r_knee: 0.7041, r_ankle_pitch: 0.3957,
    r_ankle_roll: -0.0383}
- beat: 3.625
  pose: {head_pan: 0.0059, head_tilt: -0.193, l_shoulder_pitch: -0.0631, l_shoulder_roll: 0.1962, l_elbow: 0.3364, r_shoulder_pitch: -0.0597, r_shoulder_roll: -0.1475, r_elbow: 0.2901, l_hip_yaw: 0.0217,
    l_hip_roll: 0.0241, l_hip_pitch: 0.2096, l_knee: 0.7352, l_ankle_pitch: 0.477, l_ankle_roll: 0.0073, r_hip_yaw: 0.0194, r_hip_roll: 0.0721, r_hip_pitch: 0.2606, r_knee: 0.7003, r_ankle_pitch: 0.391,
    r_ankle_roll: -0.0408}
- beat: 3.75
  pose: {head_pan: 0.0043, head_tilt: -0.1935, l_shoulder_pitch: -0.0697, l_shoulder_roll: 0.1998, l_elbow: 0.3265, r_shoulder_pitch: -0.0602, r_shoulder_roll: -0.1403, r_elbow: 0.2868, l_hip_yaw: 0.0323,
    l_hip_roll: 0.0304, l_hip_pitch: 0.2114, l_knee: 0.7373, l_ankle_pitch: 0.4794, l_ankle_roll: 0.0048, r_hip_yaw: 0.0301, r_hip_roll: 0.0781, r_hip_pitch: 0.2636, r_knee: 0.6968, r_ankle_pitch: 0.3867,
    r_ankle_roll: -0.043}
- beat: 3.875
  pose: {head_pan: 0.0037, head_tilt: -0.1946, l_shoulder_pitch: -0.0749, l_shoulder_roll: 0.2015, l_elbow: 0.3197, r_shoulder_pitch: -0.0595, r_shoulder_roll: -0.1373, r_elbow: 0.2841, l_hip_yaw: 0.0388,
    l_hip_roll: 0.0341, l_hip_pitch: 0.2128, l_knee: 0.7386, l_ankle_pitch: 0.4808, l_ankle_roll: 0.0034, r_hip_yaw: 0.0366, r_hip_roll: 0.0817, r_hip_pitch: 0.2656, r_knee: 0.6946, r_ankle_pitch: 0.3839,
    r_ankle_roll: -0.0443}
- beat: 4
  pose: {head_pan: 0.0036, head_tilt: -0.1956, l_shoulder_pitch: -0.078, l_shoulder_roll: 0.2023, l_elbow: 0.3153, r_shoulder_pitch: -0.0586, r_shoulder_roll: -0.1361, r_elbow: 0.2813, l_hip_yaw: 0.0422,
    l_hip_roll: 0.0361, l_hip_pitch: 0.2138, l_knee: 0.7393, l_ankle_pitch: 0.4814, l_ankle_roll: 0.0027, r_hip_yaw: 0.0401, r_hip_roll: 0.0836, r_hip_pitch: 0.2669, r_knee: 0.6933, r_ankle_pitch: 0.3823,
    r_ankle_roll: -0.0449}
- beat: 4.125
  pose: {head_pan: 0.0036, head_tilt: -0.1973, l_shoulder_pitch: -0.0807, l_shoulder_roll: 0.2028, l_elbow: 0.3099, r_shoulder_pitch: -0.0582, r_shoulder_roll: -0.1356, r_elbow: 0.2773, l_hip_yaw: 0.0448,
    l_hip_roll: 0.0377, l_hip_pitch: 0.215, l_knee: 0.7398, l_ankle_pitch: 0.4819, l_ankle_roll: 0.0021, r_hip_yaw: 0.0427, r_hip_roll: 0.0852, r_hip_pitch: 0.2682, r_knee: 0.6921, r_ankle_pitch: 0.3809,
    r_ankle_roll: -0.0455}
- beat: 4.25
  pose: {head_pan: 0.0038, head_tilt: -0.201, l_shoulder_pitch: -0.0854, l_shoulder_roll: 0.2036, l_elbow: 0.3, r_shoulder_pitch: -0.0596, r_shoulder_roll: -0.1355, r_elbow: 0.2702, l_hip_yaw: 0.0482, l_hip_roll: 0.0402,
    l_hip_pitch: 0.2168, l_knee: 0.7407, l_ankle_pitch: 0.4825, l_ankle_roll: 0.0012, r_hip_yaw: 0.0463, r_hip_roll: 0.0876, r_hip_pitch: 0.2699, r_knee: 0.6903, r_ankle_pitch: 0.3789, r_ankle_roll: -0.0463}
- beat: 4.375
  pose: {head_pan: 0.0041, head_tilt: -0.2089, l_shoulder_pitch: -0.0942, l_shoulder_roll: 0.2044, l_elbow: 0.2836, r_shoulder_pitch: -0.0707, r_shoulder_roll: -0.137, r_elbow: 0.2626, l_hip_yaw: 0.0524,
    l_hip_roll: 0.0435, l_hip_pitch: 0.218, l_knee: 0.742, l_ankle_pitch: 0.4841, l_ankle_roll: -0.0, r_hip_yaw: 0.0505, r_hip_roll: 0.0907, r_hip_pitch: 0.271, r_knee: 0.6881, r_ankle_pitch: 0.3772, r_ankle_roll: -0.0473}
- beat: 4.5
  pose: {head_pan: 0.0038, head_tilt: -0.2207, l_shoulder_pitch: -0.1089, l_shoulder_roll: 0.2054, l_elbow: 0.2723, r_shoulder_pitch: -0.1002, r_shoulder_roll: -0.1384, r_elbow: 0.2613, l_hip_yaw: 0.0594,
    l_hip_roll: 0.0477, l_hip_pitch: 0.2154, l_knee: 0.7437, l_ankle_pitch: 0.488, l_ankle_roll: -0.0016, r_hip_yaw: 0.0575, r_hip_roll: 0.0947, r_hip_pitch: 0.2695, r_knee: 0.6869, r_ankle_pitch: 0.377,
    r_ankle_roll: -0.0486}
- beat: 4.625
  pose: {head_pan: 0.0027, head_tilt: -0.2351, l_shoulder_pitch: -0.1211, l_shoulder_roll: 0.2073, l_elbow: 0.273, r_shoulder_pitch: -0.1255, r_shoulder_roll: -0.1369, r_elbow: 0.2556, l_hip_yaw: 0.0686,
    l_hip_roll: 0.0524, l_hip_pitch: 0.2122, l_knee: 0.7454, l_ankle_pitch: 0.4922, l_ankle_roll: -0.0035, r_hip_yaw: 0.0667, r_hip_roll: 0.0992, r_hip_pitch: 0.2683, r_knee: 0.6857, r_ankle_pitch: 0.3762,
    r_ankle_roll: -0.0502}
- beat: 4.75
  pose: {head_pan: 0.0019, head_tilt: -0.2482, l_shoulder_pitch: -0.1265, l_shoulder_roll: 0.2084, l_elbow: 0.2754, r_shoulder_pitch: -0.136, r_shoulder_roll: -0.1363, r_elbow: 0.2524, l_hip_yaw: 0.0756,
    l_hip_roll: 0.0561, l_hip_pitch: 0.2118, l_knee: 0.7468, l_ankle_pitch: 0.4944, l_ankle_roll: -0.0049, r_hip_yaw: 0.0737, r_hip_roll: 0.1026, r_hip_pitch: 0.269, r_knee: 0.6841, r_ankle_pitch: 0.3743,
    r_ankle_roll: -0.0514}
- beat: 4.875
  pose: {head_pan: 0.0017, head_tilt: -0.2568, l_shoulder_pitch: -0.1275, l_shoulder_roll: 0.2092, l_elbow: 0.2771, r_shoulder_pitch: -0.1394, r_shoulder_roll: -0.1363, r_elbow: 0.2527, l_hip_yaw: 0.0791,
    l_hip_roll: 0.058, l_hip_pitch: 0.2128, l_knee: 0.7475, l_ankle_pitch: 0.495, l_ankle_roll: -0.0056, r_hip_yaw: 0.0773, r_hip_roll: 0.1043, r_hip_pitch: 0.2703, r_knee: 0.6829, r_ankle_pitch: 0.3727,
    r_ankle_roll: -0.0519}
- beat: 5
  pose: {head_pan: 0.0017, head_tilt: -0.2619, l_shoulder_pitch: -0.1273, l_shoulder_roll: 0.2098, l_elbow: 0.2782, r_shoulder_pitch: -0.1407, r_shoulder_roll: -0.1363, r_elbow: 0.2534, l_hip_yaw: 0.0808,
    l_hip_roll: 0.0588, l_hip_pitch: 0.2137, l_knee: 0.7477, l_ankle_pitch: 0.495, l_ankle_roll: -0.0059, r_hip_yaw: 0.079, r_hip_roll: 0.1051, r_hip_pitch: 0.2714, r_knee: 0.6822, r_ankle_pitch: 0.3717,
    r_ankle_roll: -0.0522}
- beat: 5.125
  pose: {head_pan: 0.0018, head_tilt: -0.2667, l_shoulder_pitch: -0.1261, l_shoulder_roll: 0.2109, l_elbow: 0.2795, r_shoulder_pitch: -0.1416, r_shoulder_roll: -0.1362, r_elbow: 0.2552, l_hip_yaw: 0.082,
    l_hip_roll: 0.0595, l_hip_pitch: 0.215, l_knee: 0.7479, l_ankle_pitch: 0.4948, l_ankle_roll: -0.0062, r_hip_yaw: 0.0802, r_hip_roll: 0.1057, r_hip_pitch: 0.2726, r_knee: 0.6814, r_ankle_pitch: 0.3706,
    r_ankle_roll: -0.0524}
- beat: 5.25
  pose: {head_pan: 0.0022, head_tilt: -0.2748, l_shoulder_pitch: -0.1234, l_shoulder_roll: 0.2133, l_elbow: 0.282, r_shoulder_pitch: -0.1435, r_shoulder_roll: -0.1359, r_elbow: 0.2606, l_hip_yaw: 0.0836,
    l_hip_roll: 0.0604, l_hip_pitch: 0.2173, l_knee: 0.7481, l_ankle_pitch: 0.4943, l_ankle_roll: -0.0066, r_hip_yaw: 0.0819, r_hip_roll: 0.1065, r_hip_pitch: 0.2748, r_knee: 0.6802, r_ankle_pitch: 0.3688,
    r_ankle_roll: -0.0527}
- beat: 5.375
  pose: {head_pan: 0.0033, head_tilt: -0.2882, l_shoulder_pitch: -0.1185, l_shoulder_roll: 0.2195, l_elbow: 0.2876, r_shoulder_pitch: -0.1494, r_shoulder_roll: -0.1358, r_elbow: 0.28, l_hip_yaw: 0.0854,
    l_hip_roll: 0.0618, l_hip_pitch: 0.221, l_knee: 0.7486, l_ankle_pitch: 0.4934, l_ankle_roll: -0.0072, r_hip_yaw: 0.0838, r_hip_roll: 0.1078, r_hip_pitch: 0.2779, r_knee: 0.6783, r_ankle_pitch: 0.3661,
    r_ankle_roll: -0.0532}
- beat: 5.5
  pose: {head_pan: 0.006, head_tilt: -0.3092, l_shoulder_pitch: -0.1156, l_shoulder_roll: 0.2327, l_elbow: 0.3051, r_shoulder_pitch: -0.1616, r_shoulder_roll: -0.1376, r_elbow: 0.3189, l_hip_yaw: 0.0876,
    l_hip_roll: 0.0639, l_hip_pitch: 0.2274, l_knee: 0.7493, l_ankle_pitch: 0.4918, l_ankle_roll: -0.0082, r_hip_yaw: 0.0862, r_hip_roll: 0.1098, r_hip_pitch: 0.2831, r_knee: 0.6752, r_ankle_pitch: 0.3619,
    r_ankle_roll: -0.0541}
- beat: 5.625
  pose: {head_pan: 0.0095, head_tilt: -0.3343, l_shoulder_pitch: -0.1118, l_shoulder_roll: 0.2484, l_elbow: 0.334, r_shoulder_pitch: -0.1676, r_shoulder_roll: -0.1392, r_elbow: 0.3461, l_hip_yaw: 0.0884,
    l_hip_roll: 0.0655, l_hip_pitch: 0.2399, l_knee: 0.7495, l_ankle_pitch: 0.4875, l_ankle_roll: -0.009, r_hip_yaw: 0.0874, r_hip_roll: 0.1113, r_hip_pitch: 0.293, r_knee: 0.6699, r_ankle_pitch: 0.3547,
    r_ankle_roll: -0.0548}
- beat: 5.75
  pose: {head_pan: 0.0118, head_tilt: -0.3543, l_shoulder_pitch: -0.105, l_shoulder_roll: 0.2596, l_elbow: 0.355, r_shoulder_pitch: -0.1676, r_shoulder_roll: -0.1398, r_elbow: 0.3543, l_hip_yaw: 0.0874,
    l_hip_roll: 0.0663, l_hip_pitch: 0.2544, l_knee: 0.7493, l_ankle_pitch: 0.4821, l_ankle_roll: -0.0094, r_hip_yaw: 0.0868, r_hip_roll: 0.1121, r_hip_pitch: 0.3041, r_knee: 0.6643, r_ankle_pitch: 0.3473,
    r_ankle_roll: -0.0552}
- beat: 5.875
  pose: {head_pan: 0.0129, head_tilt: -0.3647, l_shoulder_pitch: -0.0994, l_shoulder_roll: 0.2656, l_elbow: 0.3638, r_shoulder_pitch: -0.1686, r_shoulder_roll: -0.1406, r_elbow: 0.3583, l_hip_yaw: 0.0855,
    l_hip_roll: 0.0666, l_hip_pitch: 0.2647, l_knee: 0.7491, l_ankle_pitch: 0.4781, l_ankle_roll: -0.0096, r_hip_yaw: 0.0853, r_hip_roll: 0.1124, r_hip_pitch: 0.3117, r_knee: 0.6604, r_ankle_pitch: 0.3424,
    r_ankle_roll: -0.0554}
- beat: 6
  pose: {head_pan: 0.0134, head_tilt: -0.3697, l_shoulder_pitch: -0.0959, l_shoulder_roll: 0.2687, l_elbow: 0.3672, r_shoulder_pitch: -0.1702, r_shoulder_roll: -0.1413, r_elbow: 0.3617, l_hip_yaw: 0.0839,
    l_hip_roll: 0.0667, l_hip_pitch: 0.271, l_knee: 0.7489, l_ankle_pitch: 0.4756, l_ankle_roll: -0.0096, r_hip_yaw: 0.0838, r_hip_roll: 0.1125, r_hip_pitch: 0.3163, r_knee: 0.6581, r_ankle_pitch: 0.3395,
    r_ankle_roll: -0.0554}
- beat: 6.125
  pose: {head_pan: 0.0138, head_tilt: -0.3729, l_shoulder_pitch: -0.0929, l_shoulder_roll: 0.2711, l_elbow: 0.3688, r_shoulder_pitch: -0.1734, r_shoulder_roll: -0.1423, r_elbow: 0.3672, l_hip_yaw: 0.0816,
    l_hip_roll: 0.0667, l_hip_pitch: 0.2774, l_knee: 0.7486, l_ankle_pitch: 0.473, l_ankle_roll: -0.0096, r_hip_yaw: 0.0817, r_hip_roll: 0.1125, r_hip_pitch: 0.3207, r_knee: 0.6558, r_ankle_pitch: 0.3369,
    r_ankle_roll: -0.0554}
- beat: 6.25
  pose: {head_pan: 0.0144, head_tilt: -0.3767, l_shoulder_pitch: -0.0892, l_shoulder_roll: 0.2741, l_elbow: 0.3708, r_shoulder_pitch: -0.1807, r_shoulder_roll: -0.1441, r_elbow: 0.3782, l_hip_yaw: 0.0768,
    l_hip_roll: 0.0667, l_hip_pitch: 0.288, l_knee: 0.7483, l_ankle_pitch: 0.4687, l_ankle_roll: -0.0095, r_hip_yaw: 0.0772, r_hip_roll: 0.1127, r_hip_pitch: 0.3277, r_knee: 0.6519, r_ankle_pitch: 0.3328,
    r_ankle_roll: -0.0555}
- beat: 6.375
  pose: {head_pan: 0.0147, head_tilt: -0.3794, l_shoulder_pitch: -0.0881, l_shoulder_roll: 0.2768, l_elbow: 0.3762, r_shoulder_pitch: -0.1963, r_shoulder_roll: -0.1469, r_elbow: 0.3965, l_hip_yaw: 0.0674,
    l_hip_roll: 0.0668, l_hip_pitch: 0.3042, l_knee: 0.7478, l_ankle_pitch: 0.4622, l_ankle_roll: -0.0094, r_hip_yaw: 0.0683, r_hip_roll: 0.113, r_hip_pitch: 0.3375, r_knee: 0.6461, r_ankle_pitch: 0.3273,
    r_ankle_roll: -0.0555}
- beat: 6.5
  pose: {head_pan: 0.0142, head_tilt: -0.3811, l_shoulder_pitch: -0.0935, l_shoulder_roll: 0.2776, l_elbow: 0.3896, r_shoulder_pitch: -0.2203, r_shoulder_roll: -0.1492, r_elbow: 0.4107, l_hip_yaw: 0.0535,
    l_hip_roll: 0.0673, l_hip_pitch: 0.3237, l_knee: 0.747, l_ankle_pitch: 0.4541, l_ankle_roll: -0.0092, r_hip_yaw: 0.0549, r_hip_roll: 0.1137, r_hip_pitch: 0.3486, r_knee: 0.6393, r_ankle_pitch: 0.3216,
    r_ankle_roll: -0.0556}
- beat: 6.625
  pose: {head_pan: 0.0136, head_tilt: -0.3841, l_shoulder_pitch: -0.1022, l_shoulder_roll: 0.2744, l_elbow: 0.3895, r_shoulder_pitch: -0.2445, r_shoulder_roll: -0.1527, r_elbow: 0.4125, l_hip_yaw: 0.0403,
    l_hip_roll: 0.0685, l_hip_pitch: 0.3409, l_knee: 0.7465, l_ankle_pitch: 0.4473, l_ankle_roll: -0.0093, r_hip_yaw: 0.0422, r_hip_roll: 0.115, r_hip_pitch: 0.3579, r_knee: 0.633, r_ankle_pitch: 0.317,
    r_ankle_roll: -0.0558}
- beat: 6.75
  pose: {head_pan: 0.0134, head_tilt: -0.3883, l_shoulder_pitch: -0.1197, l_shoulder_roll: 0.2666, l_elbow: 0.3831, r_shoulder_pitch: -0.2632, r_shoulder_roll: -0.1562, r_elbow: 0.4101, l_hip_yaw: 0.0312,
    l_hip_roll: 0.0703, l_hip_pitch: 0.3512, l_knee: 0.7468, l_ankle_pitch: 0.4439, l_ankle_roll: -0.0095, r_hip_yaw: 0.0335, r_hip_roll: 0.1168, r_hip_pitch: 0.3625, r_knee: 0.6288, r_ankle_pitch: 0.3149,
    r_ankle_roll: -0.056}
- beat: 6.875
  pose: {head_pan: 0.0136, head_tilt: -0.3919, l_shoulder_pitch: -0.1363, l_shoulder_roll: 0.2595, l_elbow: 0.3822, r_shoulder_pitch: -0.2738, r_shoulder_roll: -0.1578, r_elbow: 0.4076, l_hip_yaw: 0.0264,
    l_hip_roll: 0.0717, l_hip_pitch: 0.3565, l_knee: 0.7474, l_ankle_pitch: 0.4426, l_ankle_roll: -0.0097, r_hip_yaw: 0.0288, r_hip_roll: 0.1182, r_hip_pitch: 0.3645, r_knee: 0.6263, r_ankle_pitch: 0.3139,
    r_ankle_roll: -0.0562}
- beat: 7
  pose: {head_pan: 0.0138, head_tilt: -0.3944, l_shoulder_pitch: -0.1473, l_shoulder_roll: 0.255, l_elbow: 0.3831, r_shoulder_pitch: -0.2793, r_shoulder_roll: -0.1587, r_elbow: 0.4056, l_hip_yaw: 0.024,
    l_hip_roll: 0.0726, l_hip_pitch: 0.3593, l_knee: 0.7478, l_ankle_pitch: 0.4421, l_ankle_roll: -0.0098, r_hip_yaw: 0.0265, r_hip_roll: 0.1191, r_hip_pitch: 0.3654, r_knee: 0.625, r_ankle_pitch: 0.3133,
    r_ankle_roll: -0.0564}
- beat: 7.125
  pose: {head_pan: 0.0143, head_tilt: -0.3976, l_shoulder_pitch: -0.1583, l_shoulder_roll: 0.2506, l_elbow: 0.3842, r_shoulder_pitch: -0.2838, r_shoulder_roll: -0.1597, r_elbow: 0.4021, l_hip_yaw: 0.0227,
    l_hip_roll: 0.0736, l_hip_pitch: 0.3615, l_knee: 0.7483, l_ankle_pitch: 0.4419, l_ankle_roll: -0.01, r_hip_yaw: 0.0253, r_hip_roll: 0.12, r_hip_pitch: 0.3663, r_knee: 0.6237, r_ankle_pitch: 0.3128,
    r_ankle_roll: -0.0565}
- beat: 7.25
  pose: {head_pan: 0.0153, head_tilt: -0.4035, l_shoulder_pitch: -0.176, l_shoulder_roll: 0.2438, l_elbow: 0.3846, r_shoulder_pitch: -0.2904, r_shoulder_roll: -0.1617, r_elbow: 0.3951, l_hip_yaw: 0.0219,
    l_hip_roll: 0.0753, l_hip_pitch: 0.3645, l_knee: 0.7492, l_ankle_pitch: 0.442, l_ankle_roll: -0.0104, r_hip_yaw: 0.0245, r_hip_roll: 0.1217, r_hip_pitch: 0.3674, r_knee: 0.6217, r_ankle_pitch: 0.3118,
    r_ankle_roll: -0.0568}
- beat: 7.375
  pose: {head_pan: 0.017, head_tilt: -0.4132, l_shoulder_pitch: -0.2011, l_shoulder_roll: 0.2352, l_elbow: 0.3787, r_shoulder_pitch: -0.3004, r_shoulder_roll: -0.1652, r_elbow: 0.3837, l_hip_yaw: 0.0237,
    l_hip_roll: 0.0784, l_hip_pitch: 0.3681, l_knee: 0.7512, l_ankle_pitch: 0.4432, l_ankle_roll: -0.0112, r_hip_yaw: 0.0265, r_hip_roll: 0.1247, r_hip_pitch: 0.369, r_knee: 0.6186, r_ankle_pitch: 0.31,
    r_ankle_roll: -0.0575}
- beat: 7.5
  pose: {head_pan: 0.0191, head_tilt: -0.421, l_shoulder_pitch: -0.2236, l_shoulder_roll: 0.2319, l_elbow: 0.3699, r_shoulder_pitch: -0.3187, r_shoulder_roll: -0.1662, r_elbow: 0.3775, l_hip_yaw: 0.0275,
    l_hip_roll: 0.0833, l_hip_pitch: 0.3738, l_knee: 0.7542, l_ankle_pitch: 0.4447, l_ankle_roll: -0.0128, r_hip_yaw: 0.0305, r_hip_roll: 0.1294, r_hip_pitch: 0.3721, r_knee: 0.614, r_ankle_pitch: 0.3065,
    r_ankle_roll: -0.059}
- beat: 7.625
  pose: {head_pan: 0.0214, head_tilt: -0.4238, l_shoulder_pitch: -0.2333, l_shoulder_roll: 0.2366, l_elbow: 0.3687, r_shoulder_pitch: -0.3366, r_shoulder_roll: -0.1654, r_elbow: 0.3728, l_hip_yaw: 0.0298,
    l_hip_roll: 0.088, l_hip_pitch: 0.3804, l_knee: 0.7568, l_ankle_pitch: 0.4452, l_ankle_roll: -0.0146, r_hip_yaw: 0.033, r_hip_roll: 0.1338, r_hip_pitch: 0.3757, r_knee: 0.6094, r_ankle_pitch: 0.3029,
    r_ankle_roll: -0.0605}
- beat: 7.75
  pose: {head_pan: 0.0236, head_tilt: -0.4238, l_shoulder_pitch: -0.2391, l_shoulder_roll: 0.239, l_elbow: 0.3708, r_shoulder_pitch: -0.3432, r_shoulder_roll: -0.1671, r_elbow: 0.3633, l_hip_yaw: 0.0309,
    l_hip_roll: 0.0905, l_hip_pitch: 0.3841, l_knee: 0.7584, l_ankle_pitch: 0.4455, l_ankle_roll: -0.0155, r_hip_yaw: 0.0342, r_hip_roll: 0.1362, r_hip_pitch: 0.3776, r_knee: 0.607, r_ankle_pitch: 0.3009,
    r_ankle_roll: -0.0613}
- beat: 7.875
  pose: {head_pan: 0.0254, head_tilt: -0.4231, l_shoulder_pitch: -0.241, l_shoulder_roll: 0.2387, l_elbow: 0.379, r_shoulder_pitch: -0.3417, r_shoulder_roll: -0.1712, r_elbow: 0.3573, l_hip_yaw: 0.0316,
    l_hip_roll: 0.0912, l_hip_pitch: 0.3856, l_knee: 0.7589, l_ankle_pitch: 0.4454, l_ankle_roll: -0.0156, r_hip_yaw: 0.0349, r_hip_roll: 0.1369, r_hip_pitch: 0.3786, r_knee: 0.6061, r_ankle_pitch: 0.2999,
    r_ankle_roll: -0.0614}
- beat: 8
  pose: {head_pan: 0.0265, head_tilt: -0.4225, l_shoulder_pitch: -0.2408, l_shoulder_roll: 0.238, l_elbow: 0.3874, r_shoulder_pitch: -0.3383, r_shoulder_roll: -0.1752, r_elbow: 0.3549, l_hip_yaw: 0.0319,
    l_hip_roll: 0.0912, l_hip_pitch: 0.3863, l_knee: 0.759, l_ankle_pitch: 0.4452, l_ankle_roll: -0.0155, r_hip_yaw: 0.0352, r_hip_roll: 0.1369, r_hip_pitch: 0.3793, r_knee: 0.6058, r_ankle_pitch: 0.2994,
    r_ankle_roll: -0.0613}
- beat: 8.125
  pose: {head_pan: 0.0278, head_tilt: -0.4219, l_shoulder_pitch: -0.2375, l_shoulder_roll: 0.2368, l_elbow: 0.4007, r_shoulder_pitch: -0.3309, r_shoulder_roll: -0.1816, r_elbow: 0.3555, l_hip_yaw: 0.0318,
    l_hip_roll: 0.0906, l_hip_pitch: 0.387, l_knee: 0.7588, l_ankle_pitch: 0.4444, l_ankle_roll: -0.0151, r_hip_yaw: 0.0351, r_hip_roll: 0.1364, r_hip_pitch: 0.38, r_knee: 0.6058, r_ankle_pitch: 0.2988,
    r_ankle_roll: -0.061}
- beat: 8.25
  pose: {head_pan: 0.0296, head_tilt: -0.4211, l_shoulder_pitch: -0.2279, l_shoulder_roll: 0.2349, l_elbow: 0.4271, r_shoulder_pitch: -0.3144, r_shoulder_roll: -0.1947, r_elbow: 0.3603, l_hip_yaw: 0.0303,
    l_hip_roll: 0.0891, l_hip_pitch: 0.3886, l_knee: 0.7581, l_ankle_pitch: 0.4425, l_ankle_roll: -0.0143, r_hip_yaw: 0.0337, r_hip_roll: 0.1349, r_hip_pitch: 0.3815, r_knee: 0.6061, r_ankle_pitch: 0.2979,
    r_ankle_roll: -0.0602}
- beat: 8.375
  pose: {head_pan: 0.0312, head_tilt: -0.4209, l_shoulder_pitch: -0.2023, l_shoulder_roll: 0.2329, l_elbow: 0.4744, r_shoulder_pitch: -0.2812, r_shoulder_roll: -0.218, r_elbow: 0.3742, l_hip_yaw: 0.0228,
    l_hip_roll: 0.0858, l_hip_pitch: 0.3923, l_knee: 0.7562, l_ankle_pitch: 0.4374, l_ankle_roll: -0.0124, r_hip_yaw: 0.0262, r_hip_roll: 0.1317, r_hip_pitch: 0.384, r_knee: 0.6071, r_ankle_pitch: 0.297,
    r_ankle_roll: -0.0585}
- beat: 8.5
  pose: {head_pan: 0.0302, head_tilt: -0.4226, l_shoulder_pitch: -0.1664, l_shoulder_roll: 0.2344, l_elbow: 0.534, r_shoulder_pitch: -0.2433, r_shoulder_roll: -0.2403, r_elbow: 0.3827, l_hip_yaw: 0.0057,
    l_hip_roll: 0.0827, l_hip_pitch: 0.3982, l_knee: 0.754, l_ankle_pitch: 0.4299, l_ankle_roll: -0.0106, r_hip_yaw: 0.0092, r_hip_roll: 0.1288, r_hip_pitch: 0.3854, r_knee: 0.6082, r_ankle_pitch: 0.2972,
    r_ankle_roll: -0.0568}
- beat: 8.625
  pose: {head_pan: 0.029, head_tilt: -0.4226, l_shoulder_pitch: -0.1483, l_shoulder_roll: 0.2367, l_elbow: 0.5889, r_shoulder_pitch: -0.2046, r_shoulder_roll: -0.2603, r_elbow: 0.3742, l_hip_yaw: -0.0085,
    l_hip_roll: 0.082, l_hip_pitch: 0.4047, l_knee: 0.7532, l_ankle_pitch: 0.4239, l_ankle_roll: -0.0097, r_hip_yaw: -0.005, r_hip_roll: 0.1281, r_hip_pitch: 0.387, r_knee: 0.6079, r_ankle_pitch: 0.2966,
    r_ankle_roll: -0.056}
- beat: 8.75
  pose: {head_pan: 0.0291, head_tilt: -0.4199, l_shoulder_pitch: -0.1455, l_shoulder_roll: 0.2377, l_elbow: 0.6269, r_shoulder_pitch: -0.1701, r_shoulder_roll: -0.2773, r_elbow: 0.3592, l_hip_yaw: -0.0162,
    l_hip_roll: 0.0819, l_hip_pitch: 0.4113, l_knee: 0.7526, l_ankle_pitch: 0.4194, l_ankle_roll: -0.0092, r_hip_yaw: -0.0126, r_hip_roll: 0.1279, r_hip_pitch: 0.3904, r_knee: 0.6066, r_ankle_pitch: 0.2948,
    r_ankle_roll: -0.0554}
- beat: 8.875
  pose: {head_pan: 0.0294, head_tilt: -0.4175, l_shoulder_pitch: -0.1455, l_shoulder_roll: 0.2383, l_elbow: 0.6484, r_shoulder_pitch: -0.1515, r_shoulder_roll: -0.285, r_elbow: 0.3505, l_hip_yaw: -0.0201,
    l_hip_roll: 0.0819, l_hip_pitch: 0.4158, l_knee: 0.7521, l_ankle_pitch: 0.4166, l_ankle_roll: -0.009, r_hip_yaw: -0.0164, r_hip_roll: 0.128, r_hip_pitch: 0.3931, r_knee: 0.6056, r_ankle_pitch: 0.2932,
    r_ankle_roll: -0.0552}
- beat: 9
  pose: {head_pan: 0.0296, head_tilt: -0.4159, l_shoulder_pitch: -0.1455, l_shoulder_roll: 0.2386, l_elbow: 0.66, r_shoulder_pitch: -0.1422, r_shoulder_roll: -0.2879, r_elbow: 0.3465, l_hip_yaw: -0.0222,
    l_hip_roll: 0.0821, l_hip_pitch: 0.4185, l_knee: 0.7518, l_ankle_pitch: 0.415, l_ankle_roll: -0.009, r_hip_yaw: -0.0184, r_hip_roll: 0.1281, r_hip_pitch: 0.3949, r_knee: 0.6049, r_ankle_pitch: 0.2923,
    r_ankle_roll: -0.0552}
- beat: 9.125
  pose: {head_pan: 0.0299, head_tilt: -0.4145, l_shoulder_pitch: -0.1454, l_shoulder_roll: 0.239, l_elbow: 0.6694, r_shoulder_pitch: -0.1353, r_shoulder_roll: -0.2886, r_elbow: 0.3437, l_hip_yaw: -0.0237,
    l_hip_roll: 0.0825, l_hip_pitch: 0.4211, l_knee: 0.7516, l_ankle_pitch: 0.4137, l_ankle_roll: -0.0091, r_hip_yaw: -0.0198, r_hip_roll: 0.1284, r_hip_pitch: 0.3965, r_knee: 0.6042, r_ankle_pitch: 0.2912,
    r_ankle_roll: -0.0553}
- beat: 9.25
  pose: {head_pan: 0.0303, head_tilt: -0.4124, l_shoulder_pitch: -0.1453, l_shoulder_roll: 0.2394, l_elbow: 0.6812, r_shoulder_pitch: -0.1254, r_shoulder_roll: -0.288, r_elbow: 0.3397, l_hip_yaw: -0.0257,
    l_hip_roll: 0.0834, l_hip_pitch: 0.4252, l_knee: 0.7516, l_ankle_pitch: 0.4119, l_ankle_roll: -0.0094, r_hip_yaw: -0.0218, r_hip_roll: 0.1293, r_hip_pitch: 0.3991, r_knee: 0.6028, r_ankle_pitch: 0.2896,
    r_ankle_roll: -0.0555}
- beat: 9.375
  pose: {head_pan: 0.0306, head_tilt: -0.4102, l_shoulder_pitch: -0.1455, l_shoulder_roll: 0.2394, l_elbow: 0.6853, r_shoulder_pitch: -0.1141, r_shoulder_roll: -0.2845, r_elbow: 0.3333, l_hip_yaw: -0.0277,
    l_hip_roll: 0.0852, l_hip_pitch: 0.4302, l_knee: 0.7522, l_ankle_pitch: 0.4101, l_ankle_roll: -0.0101, r_hip_yaw: -0.0237, r_hip_roll: 0.131, r_hip_pitch: 0.4019, r_knee: 0.6007, r_ankle_pitch: 0.2874,
    r_ankle_roll: -0.0561}
- beat: 9.5
  pose: {head_pan: 0.0304, head_tilt: -0.41, l_shoulder_pitch: -0.1466, l_shoulder_roll: 0.2395, l_elbow: 0.6534, r_shoulder_pitch: -0.11, r_shoulder_roll: -0.2802, r_elbow: 0.3279, l_hip_yaw: -0.0304,
    l_hip_roll: 0.0873, l_hip_pitch: 0.4328, l_knee: 0.7532, l_ankle_pitch: 0.4098, l_ankle_roll: -0.0109, r_hip_yaw: -0.0263, r_hip_roll: 0.133, r_hip_pitch: 0.4023, r_knee: 0.5993, r_ankle_pitch: 0.2869,
    r_ankle_roll: -0.0568}
- beat: 9.625
  pose: {head_pan: 0.0296, head_tilt: -0.4121, l_shoulder_pitch: -0.1499, l_shoulder_roll: 0.2412, l_elbow: 0.5814, r_shoulder_pitch: -0.12, r_shoulder_roll: -0.275, r_elbow: 0.3307, l_hip_yaw: -0.034,
    l_hip_roll: 0.0899, l_hip_pitch: 0.4317, l_knee: 0.755, l_ankle_pitch: 0.4116, l_ankle_roll: -0.0119, r_hip_yaw: -0.03, r_hip_roll: 0.1355, r_hip_pitch: 0.3987, r_knee: 0.5988, r_ankle_pitch: 0.2889,
    r_ankle_roll: -0.0576}
- beat: 9.75
  pose: {head_pan: 0.0288, head_tilt: -0.4145, l_shoulder_pitch: -0.1605, l_shoulder_roll: 0.2428, l_elbow: 0.5108, r_shoulder_pitch: -0.134, r_shoulder_roll: -0.2711, r_elbow: 0.3351, l_hip_yaw: -0.0372,
    l_hip_roll: 0.0916, l_hip_pitch: 0.4287, l_knee: 0.7565, l_ankle_pitch: 0.4142, l_ankle_roll: -0.0126, r_hip_yaw: -0.0332, r_hip_roll: 0.1371, r_hip_pitch: 0.3941, r_knee: 0.5991, r_ankle_pitch: 0.2919,
    r_ankle_roll: -0.0582}
- beat: 9.875
  pose: {head_pan: 0.0283, head_tilt: -0.4158, l_shoulder_pitch: -0.1709, l_shoulder_roll: 0.2434, l_elbow: 0.4727, r_shoulder_pitch: -0.1426, r_shoulder_roll: -0.2692, r_elbow: 0.3376, l_hip_yaw: -0.0387,
    l_hip_roll: 0.0923, l_hip_pitch: 0.4264, l_knee: 0.7572, l_ankle_pitch: 0.4158, l_ankle_roll: -0.0128, r_hip_yaw: -0.0348, r_hip_roll: 0.1378, r_hip_pitch: 0.3912, r_knee: 0.5995, r_ankle_pitch: 0.2939,
    r_ankle_roll: -0.0585}
- beat: 10
  pose: {head_pan: 0.0281, head_tilt: -0.4164, l_shoulder_pitch: -0.1777, l_shoulder_roll: 0.2437, l_elbow: 0.4548, r_shoulder_pitch: -0.1472, r_shoulder_roll: -0.2684, r_elbow: 0.3391, l_hip_yaw: -0.0392,
    l_hip_roll: 0.0926, l_hip_pitch: 0.4251, l_knee: 0.7575, l_ankle_pitch: 0.4168, l_ankle_roll: -0.0129, r_hip_yaw: -0.0353, r_hip_roll: 0.1381, r_hip_pitch: 0.3897, r_knee: 0.5998, r_ankle_pitch: 0.2949,
    r_ankle_roll: -0.0586}
- beat: 10.125
  pose: {head_pan: 0.0279, head_tilt: -0.4167, l_shoulder_pitch: -0.1839, l_shoulder_roll: 0.2437, l_elbow: 0.4442, r_shoulder_pitch: -0.1506, r_shoulder_roll: -0.268, r_elbow: 0.3405, l_hip_yaw: -0.0391,
    l_hip_roll: 0.0927, l_hip_pitch: 0.4241, l_knee: 0.7577, l_ankle_pitch: 0.4175, l_ankle_roll: -0.013, r_hip_yaw: -0.0352, r_hip_roll: 0.1382, r_hip_pitch: 0.3888, r_knee: 0.6, r_ankle_pitch: 0.2956,
    r_ankle_roll: -0.0586}
- beat: 10.25
  pose: {head_pan: 0.0277, head_tilt: -0.4171, l_shoulder_pitch: -0.193, l_shoulder_roll: 0.2436, l_elbow: 0.434, r_shoulder_pitch: -0.1551, r_shoulder_roll: -0.2675, r_elbow: 0.3431, l_hip_yaw: -0.0381,
    l_hip_roll: 0.0928, l_hip_pitch: 0.4226, l_knee: 0.7579, l_ankle_pitch: 0.4186, l_ankle_roll: -0.013, r_hip_yaw: -0.0343, r_hip_roll: 0.1383, r_hip_pitch: 0.3876, r_knee: 0.6002, r_ankle_pitch: 0.2963,
    r_ankle_roll: -0.0587}
- beat: 10.375
  pose: {head_pan: 0.0274, head_tilt: -0.4171, l_shoulder_pitch: -0.2025, l_shoulder_roll: 0.2431, l_elbow: 0.4342, r_shoulder_pitch: -0.1595, r_shoulder_roll: -0.2674, r_elbow: 0.347, l_hip_yaw: -0.0351,
    l_hip_roll: 0.0926, l_hip_pitch: 0.4211, l_knee: 0.7581, l_ankle_pitch: 0.4199, l_ankle_roll: -0.013, r_hip_yaw: -0.0313, r_hip_roll: 0.1381, r_hip_pitch: 0.3873, r_knee: 0.6003, r_ankle_pitch: 0.2964,
    r_ankle_roll: -0.0587}
- beat: 10.5
  pose: {head_pan: 0.0272, head_tilt: -0.4171, l_shoulder_pitch: -0.2065, l_shoulder_roll: 0.2433, l_elbow: 0.4418, r_shoulder_pitch: -0.1635, r_shoulder_roll: -0.2683, r_elbow: 0.3522, l_hip_yaw: -0.0305,
    l_hip_roll: 0.0921, l_hip_pitch: 0.4201, l_knee: 0.758, l_ankle_pitch: 0.4208, l_ankle_roll: -0.0128, r_hip_yaw: -0.0267, r_hip_roll: 0.1377, r_hip_pitch: 0.388, r_knee: 0.6004, r_ankle_pitch: 0.2958,
    r_ankle_roll: -0.0586}
- beat: 10.625
  pose: {head_pan: 0.027, head_tilt: -0.4173, l_shoulder_pitch: -0.2065, l_shoulder_roll: 0.2443, l_elbow: 0.4479, r_shoulder_pitch: -0.1671, r_shoulder_roll: -0.2702, r_elbow: 0.3549, l_hip_yaw: -0.0255,
    l_hip_roll: 0.0912, l_hip_pitch: 0.4191, l_knee: 0.7576, l_ankle_pitch: 0.4215, l_ankle_roll: -0.0126, r_hip_yaw: -0.0217, r_hip_roll: 0.1369, r_hip_pitch: 0.3891, r_knee: 0.6006, r_ankle_pitch: 0.2949,
    r_ankle_roll: -0.0584}
- beat: 10.75
  pose: {head_pan: 0.0269, head_tilt: -0.4172, l_shoulder_pitch: -0.2044, l_shoulder_roll: 0.246, l_elbow: 0.4721, r_shoulder_pitch: -0.1671, r_shoulder_roll: -0.2709, r_elbow: 0.3516, l_hip_yaw: -0.0212,
    l_hip_roll: 0.0904, l_hip_pitch: 0.4187, l_knee: 0.7572, l_ankle_pitch: 0.4217, l_ankle_roll: -0.0123, r_hip_yaw: -0.0174, r_hip_roll: 0.1361, r_hip_pitch: 0.3905, r_knee: 0.6007, r_ankle_pitch: 0.2939,
    r_ankle_roll: -0.0582}
- beat: 10.875
  pose: {head_pan: 0.027, head_tilt: -0.4171, l_shoulder_pitch: -0.2025, l_shoulder_roll: 0.2478, l_elbow: 0.5024, r_shoulder_pitch: -0.1656, r_shoulder_roll: -0.2707, r_elbow: 0.348, l_hip_yaw: -0.0184,
    l_hip_roll: 0.09, l_hip_pitch: 0.419, l_knee: 0.757, l_ankle_pitch: 0.4215, l_ankle_roll: -0.0123, r_hip_yaw: -0.0145, r_hip_roll: 0.1358, r_hip_pitch: 0.3918, r_knee: 0.6006, r_ankle_pitch: 0.2928,
    r_ankle_roll: -0.0582}
- beat: 11
  pose: {head_pan: 0.027, head_tilt: -0.4169, l_shoulder_pitch: -0.2014, l_shoulder_roll: 0.2489, l_elbow: 0.5247, r_shoulder_pitch: -0.1644, r_shoulder_roll: -0.2705, r_elbow: 0.3458, l_hip_yaw: -0.0167,
    l_hip_roll: 0.0899, l_hip_pitch: 0.4194, l_knee: 0.7569, l_ankle_pitch: 0.4214, l_ankle_roll: -0.0123, r_hip_yaw: -0.0128, r_hip_roll: 0.1356, r_hip_pitch: 0.3927, r_knee: 0.6004, r_ankle_pitch: 0.292,
    r_ankle_roll: -0.0582}
- beat: 11.125
  pose: {head_pan: 0.0272, head_tilt: -0.4166, l_shoulder_pitch: -0.2005, l_shoulder_roll: 0.2501, l_elbow: 0.5489, r_shoulder_pitch: -0.163, r_shoulder_roll: -0.2702, r_elbow: 0.3443, l_hip_yaw: -0.0149,
    l_hip_roll: 0.0898, l_hip_pitch: 0.42, l_knee: 0.7569, l_ankle_pitch: 0.4212, l_ankle_roll: -0.0123, r_hip_yaw: -0.011, r_hip_roll: 0.1355, r_hip_pitch: 0.3938, r_knee: 0.6002, r_ankle_pitch: 0.2911,
    r_ankle_roll: -0.0582}
- beat: 11.25
  pose: {head_pan: 0.0275, head_tilt: -0.4162, l_shoulder_pitch: -0.1994, l_shoulder_roll: 0.2518, l_elbow: 0.589, r_shoulder_pitch: -0.1607, r_shoulder_roll: -0.2698, r_elbow: 0.3427, l_hip_yaw: -0.0121,
    l_hip_roll: 0.0895, l_hip_pitch: 0.4211, l_knee: 0.7567, l_ankle_pitch: 0.4207, l_ankle_roll: -0.0122, r_hip_yaw: -0.0082, r_hip_roll: 0.1353, r_hip_pitch: 0.3958, r_knee: 0.5997, r_ankle_pitch: 0.2895,
    r_ankle_roll: -0.0582}
- beat: 11.375
  pose: {head_pan: 0.0281, head_tilt: -0.4156, l_shoulder_pitch: -0.1988, l_shoulder_roll: 0.2538, l_elbow: 0.6438, r_shoulder_pitch: -0.1586, r_shoulder_roll: -0.2693, r_elbow: 0.3427, l_hip_yaw: -0.0083,
    l_hip_roll: 0.0889, l_hip_pitch: 0.423, l_knee: 0.7561, l_ankle_pitch: 0.4197, l_ankle_roll: -0.0121, r_hip_yaw: -0.0043, r_hip_roll: 0.1347, r_hip_pitch: 0.399, r_knee: 0.5991, r_ankle_pitch: 0.2873,
    r_ankle_roll: -0.0581}
- beat: 11.5
  pose: {head_pan: 0.0284, head_tilt: -0.4157, l_shoulder_pitch: -0.1976, l_shoulder_roll: 0.2557, l_elbow: 0.6923, r_shoulder_pitch: -0.1601, r_shoulder_roll: -0.2672, r_elbow: 0.3441, l_hip_yaw: -0.0055,
    l_hip_roll: 0.0877, l_hip_pitch: 0.4241, l_knee: 0.7551, l_ankle_pitch: 0.4187, l_ankle_roll: -0.0118, r_hip_yaw: -0.0015, r_hip_roll: 0.1336, r_hip_pitch: 0.4015, r_knee: 0.5991, r_ankle_pitch: 0.2858,
    r_ankle_roll: -0.0578}
- beat: 11.625
  pose: {head_pan: 0.0277, head_tilt: -0.4168, l_shoulder_pitch: -0.1944, l_shoulder_roll: 0.2566, l_elbow: 0.7154, r_shoulder_pitch: -0.1625, r_shoulder_roll: -0.2638, r_elbow: 0.346, l_hip_yaw: -0.0025,
    l_hip_roll: 0.088, l_hip_pitch: 0.4237, l_knee: 0.7555, l_ankle_pitch: 0.4194, l_ankle_roll: -0.012, r_hip_yaw: 0.0016, r_hip_roll: 0.1338, r_hip_pitch: 0.4018, r_knee: 0.5989, r_ankle_pitch: 0.285,
    r_ankle_roll: -0.058}
- beat: 11.75
  pose: {head_pan: 0.0268, head_tilt: -0.418, l_shoulder_pitch: -0.1923, l_shoulder_roll: 0.256, l_elbow: 0.7183, r_shoulder_pitch: -0.1655, r_shoulder_roll: -0.2612, r_elbow: 0.3532, l_hip_yaw: 0.0023,
    l_hip_roll: 0.0892, l_hip_pitch: 0.4229, l_knee: 0.757, l_ankle_pitch: 0.4211, l_ankle_roll: -0.0125, r_hip_yaw: 0.0063, r_hip_roll: 0.135, r_hip_pitch: 0.4016, r_knee: 0.5982, r_ankle_pitch: 0.284,
    r_ankle_roll: -0.0585}
- beat: 11.875
  pose: {head_pan: 0.0259, head_tilt: -0.4188, l_shoulder_pitch: -0.1915, l_shoulder_roll: 0.2553, l_elbow: 0.7145, r_shoulder_pitch: -0.1692, r_shoulder_roll: -0.2593, r_elbow: 0.3605, l_hip_yaw: 0.0059,
    l_hip_roll: 0.0904, l_hip_pitch: 0.4223, l_knee: 0.7582, l_ankle_pitch: 0.4226, l_ankle_roll: -0.0129, r_hip_yaw: 0.01, r_hip_roll: 0.1361, r_hip_pitch: 0.4014, r_knee: 0.5975, r_ankle_pitch: 0.2833,
    r_ankle_roll: -0.0589}
- beat: 12
  pose: {head_pan: 0.0252, head_tilt: -0.4191, l_shoulder_pitch: -0.1911, l_shoulder_roll: 0.2549, l_elbow: 0.7101, r_shoulder_pitch: -0.1722, r_shoulder_roll: -0.2579, r_elbow: 0.3653, l_hip_yaw: 0.0081,
    l_hip_roll: 0.0912, l_hip_pitch: 0.4219, l_knee: 0.759, l_ankle_pitch: 0.4236, l_ankle_roll: -0.0132, r_hip_yaw: 0.0121, r_hip_roll: 0.1369, r_hip_pitch: 0.4012, r_knee: 0.5971, r_ankle_pitch: 0.2829,
    r_ankle_roll: -0.0592}
- beat: 12.125
  pose: {head_pan: 0.0243, head_tilt: -0.4194, l_shoulder_pitch: -0.1905, l_shoulder_roll: 0.255, l_elbow: 0.7017, r_shoulder_pitch: -0.1762, r_shoulder_roll: -0.2562, r_elbow: 0.3701, l_hip_yaw: 0.0101,
    l_hip_roll: 0.0921, l_hip_pitch: 0.4213, l_knee: 0.7599, l_ankle_pitch: 0.4247, l_ankle_roll: -0.0136, r_hip_yaw: 0.0141, r_hip_roll: 0.1378, r_hip_pitch: 0.4007, r_knee: 0.5967, r_ankle_pitch: 0.2826,
    r_ankle_roll: -0.0595}
- beat: 12.25
  pose: {head_pan: 0.0224, head_tilt: -0.4198, l_shoulder_pitch: -0.1885, l_shoulder_roll: 0.2558, l_elbow: 0.682, r_shoulder_pitch: -0.1844, r_shoulder_roll: -0.2527, r_elbow: 0.378, l_hip_yaw: 0.0133,
    l_hip_roll: 0.0938, l_hip_pitch: 0.4202, l_knee: 0.7615, l_ankle_pitch: 0.4267, l_ankle_roll: -0.0143, r_hip_yaw: 0.0172, r_hip_roll: 0.1394, r_hip_pitch: 0.3995, r_knee: 0.5961, r_ankle_pitch: 0.2824,
    r_ankle_roll: -0.0601}
- beat: 12.375
  pose: {head_pan: 0.0182, head_tilt: -0.4199, l_shoulder_pitch: -0.1833, l_shoulder_roll: 0.2598, l_elbow: 0.635, r_shoulder_pitch: -0.2012, r_shoulder_roll: -0.2455, r_elbow: 0.3896, l_hip_yaw: 0.0179,
    l_hip_roll: 0.0966, l_hip_pitch: 0.4172, l_knee: 0.7641, l_ankle_pitch: 0.4305, l_ankle_roll: -0.0156, r_hip_yaw: 0.0218, r_hip_roll: 0.1421, r_hip_pitch: 0.3967, r_knee: 0.5955, r_ankle_pitch: 0.2829,
    r_ankle_roll: -0.0613}
- beat: 12.5
  pose: {head_pan: 0.0118, head_tilt: -0.4215, l_shoulder_pitch: -0.1795, l_shoulder_roll: 0.2679, l_elbow: 0.5556, r_shoulder_pitch: -0.2206, r_shoulder_roll: -0.2361, r_elbow: 0.3917, l_hip_yaw: 0.025,
    l_hip_roll: 0.0985, l_hip_pitch: 0.4088, l_knee: 0.7662, l_ankle_pitch: 0.4363, l_ankle_roll: -0.0168, r_hip_yaw: 0.0286, r_hip_roll: 0.144, r_hip_pitch: 0.3906, r_knee: 0.5969, r_ankle_pitch: 0.2856,
    r_ankle_roll: -0.0624}
- beat: 12.625
  pose: {head_pan: 0.0049, head_tilt: -0.4235, l_shoulder_pitch: -0.1812, l_shoulder_roll: 0.2749, l_elbow: 0.4624, r_shoulder_pitch: -0.2308, r_shoulder_roll: -0.2291, r_elbow: 0.3747, l_hip_yaw: 0.033,
    l_hip_roll: 0.0968, l_hip_pitch: 0.3974, l_knee: 0.7655, l_ankle_pitch: 0.4416, l_ankle_roll: -0.0167, r_hip_yaw: 0.0364, r_hip_roll: 0.1423, r_hip_pitch: 0.3847, r_knee: 0.6007, r_ankle_pitch: 0.2899,
    r_ankle_roll: -0.0623}
- beat: 12.75
  pose: {head_pan: -0.0016, head_tilt: -0.4223, l_shoulder_pitch: -0.1796, l_shoulder_roll: 0.2793, l_elbow: 0.3912, r_shoulder_pitch: -0.2426, r_shoulder_roll: -0.2209, r_elbow: 0.3612, l_hip_yaw: 0.0371,
    l_hip_roll: 0.0931, l_hip_pitch: 0.3903, l_knee: 0.7624, l_ankle_pitch: 0.4432, l_ankle_roll: -0.0159, r_hip_yaw: 0.0404, r_hip_roll: 0.1387, r_hip_pitch: 0.3825, r_knee: 0.6043, r_ankle_pitch: 0.2931,
    r_ankle_roll: -0.0616}
- beat: 12.875
  pose: {head_pan: -0.006, head_tilt: -0.4207, l_shoulder_pitch: -0.1779, l_shoulder_roll: 0.2818, l_elbow: 0.3572, r_shoulder_pitch: -0.2531, r_shoulder_roll: -0.214, r_elbow: 0.3541, l_hip_yaw: 0.0388,
    l_hip_roll: 0.0895, l_hip_pitch: 0.3863, l_knee: 0.7594, l_ankle_pitch: 0.4431, l_ankle_roll: -0.015, r_hip_yaw: 0.0421, r_hip_roll: 0.1352, r_hip_pitch: 0.3821, r_knee: 0.607, r_ankle_pitch: 0.2952,
    r_ankle_roll: -0.0608}
- beat: 13
  pose: {head_pan: -0.0086, head_tilt: -0.4197, l_shoulder_pitch: -0.1772, l_shoulder_roll: 0.2831, l_elbow: 0.3421, r_shoulder_pitch: -0.2599, r_shoulder_roll: -0.2097, r_elbow: 0.3502, l_hip_yaw: 0.0398,
    l_hip_roll: 0.087, l_hip_pitch: 0.3838, l_knee: 0.7572, l_ankle_pitch: 0.4429, l_ankle_roll: -0.0143, r_hip_yaw: 0.043, r_hip_roll: 0.1328, r_hip_pitch: 0.382, r_knee: 0.6088, r_ankle_pitch: 0.2966,
    r_ankle_roll: -0.0602}
- beat: 13.125
  pose: {head_pan: -0.0109, head_tilt: -0.4188, l_shoulder_pitch: -0.1773, l_shoulder_roll: 0.284, l_elbow: 0.3343, r_shoulder_pitch: -0.2666, r_shoulder_roll: -0.2059, r_elbow: 0.3468, l_hip_yaw: 0.0414,
    l_hip_roll: 0.0838, l_hip_pitch: 0.3807, l_knee: 0.7546, l_ankle_pitch: 0.4426, l_ankle_roll: -0.0134, r_hip_yaw: 0.0446, r_hip_roll: 0.1297, r_hip_pitch: 0.3821, r_knee: 0.6111, r_ankle_pitch: 0.2981,
    r_ankle_roll: -0.0593}
- beat: 13.25
  pose: {head_pan: -0.0141, head_tilt: -0.4172, l_shoulder_pitch: -0.1782, l_shoulder_roll: 0.2851, l_elbow: 0.329, r_shoulder_pitch: -0.2764, r_shoulder_roll: -0.2008, r_elbow: 0.3418, l_hip_yaw: 0.0449,
    l_hip_roll: 0.0774, l_hip_pitch: 0.3749, l_knee: 0.7494, l_ankle_pitch: 0.4418, l_ankle_roll: -0.0115, r_hip_yaw: 0.048, r_hip_roll: 0.1234, r_hip_pitch: 0.3826, r_knee: 0.6157, r_ankle_pitch: 0.3008,
    r_ankle_roll: -0.0576}
- beat: 13.375
  pose: {head_pan: -0.0173, head_tilt: -0.4145, l_shoulder_pitch: -0.1788, l_shoulder_roll: 0.2865, l_elbow: 0.3413, r_shoulder_pitch: -0.2844, r_shoulder_roll: -0.1982, r_elbow: 0.3337, l_hip_yaw: 0.0534,
    l_hip_roll: 0.0639, l_hip_pitch: 0.3641, l_knee: 0.7389, l_ankle_pitch: 0.4396, l_ankle_roll: -0.0073, r_hip_yaw: 0.0564, r_hip_roll: 0.1101, r_hip_pitch: 0.3849, r_knee: 0.6251, r_ankle_pitch: 0.3051,
    r_ankle_roll: -0.0536}
- beat: 13.5
  pose: {head_pan: -0.0185, head_tilt: -0.4085, l_shoulder_pitch: -0.171, l_shoulder_roll: 0.2887, l_elbow: 0.3808, r_shoulder_pitch: -0.2714, r_shoulder_roll: -0.2035, r_elbow: 0.3122, l_hip_yaw: 0.0672,
    l_hip_roll: 0.0414, l_hip_pitch: 0.3508, l_knee: 0.722, l_ankle_pitch: 0.4337, l_ankle_roll: -0.0001, r_hip_yaw: 0.0701, r_hip_roll: 0.0879, r_hip_pitch: 0.3926, r_knee: 0.6396, r_ankle_pitch: 0.3098,
    r_ankle_roll: -0.0467}
- beat: 13.625
  pose: {head_pan: -0.02, head_tilt: -0.3973, l_shoulder_pitch: -0.1557, l_shoulder_roll: 0.2889, l_elbow: 0.4258, r_shoulder_pitch: -0.2473, r_shoulder_roll: -0.2087, r_elbow: 0.2868, l_hip_yaw: 0.0795,
    l_hip_roll: 0.0192, l_hip_pitch: 0.3418, l_knee: 0.7054, l_ankle_pitch: 0.4262, l_ankle_roll: 0.007, r_hip_yaw: 0.0824, r_hip_roll: 0.0657, r_hip_pitch: 0.4034, r_knee: 0.6534, r_ankle_pitch: 0.3128,
    r_ankle_roll: -0.0396}
- beat: 13.75
  pose: {head_pan: -0.023, head_tilt: -0.3878, l_shoulder_pitch: -0.1419, l_shoulder_roll: 0.2869, l_elbow: 0.4653, r_shoulder_pitch: -0.2349, r_shoulder_roll: -0.2113, r_elbow: 0.2741, l_hip_yaw: 0.0853,
    l_hip_roll: 0.0031, l_hip_pitch: 0.335, l_knee: 0.6939, l_ankle_pitch: 0.4208, l_ankle_roll: 0.0122, r_hip_yaw: 0.0882, r_hip_roll: 0.0496, r_hip_pitch: 0.4099, r_knee: 0.6642, r_ankle_pitch: 0.3163,
    r_ankle_roll: -0.0343}
- beat: 13.875
  pose: {head_pan: -0.0254, head_tilt: -0.3832, l_shoulder_pitch: -0.1336, l_shoulder_roll: 0.2855, l_elbow: 0.4937, r_shoulder_pitch: -0.2321, r_shoulder_roll: -0.2131, r_elbow: 0.2712, l_hip_yaw: 0.0873,
    l_hip_roll: -0.0073, l_hip_pitch: 0.3291, l_knee: 0.6867, l_ankle_pitch: 0.4178, l_ankle_roll: 0.0157, r_hip_yaw: 0.0901, r_hip_roll: 0.0393, r_hip_pitch: 0.4124, r_knee: 0.6722, r_ankle_pitch: 0.32,
    r_ankle_roll: -0.0309}
- beat: 14
  pose: {head_pan: -0.027, head_tilt: -0.3811, l_shoulder_pitch: -0.129, l_shoulder_roll: 0.2848, l_elbow: 0.5115, r_shoulder_pitch: -0.2318, r_shoulder_roll: -0.2144, r_elbow: 0.2715, l_hip_yaw: 0.0881,
    l_hip_roll: -0.0137, l_hip_pitch: 0.3251, l_knee: 0.6825, l_ankle_pitch: 0.4162, l_ankle_roll: 0.0178, r_hip_yaw: 0.0909, r_hip_roll: 0.0329, r_hip_pitch: 0.4135, r_knee: 0.6774, r_ankle_pitch: 0.3227,
    r_ankle_roll: -0.0288}
- beat: 14.125
  pose: {head_pan: -0.0285, head_tilt: -0.3795, l_shoulder_pitch: -0.1245, l_shoulder_roll: 0.2843, l_elbow: 0.5296, r_shoulder_pitch: -0.2324, r_shoulder_roll: -0.2158, r_elbow: 0.2746, l_hip_yaw: 0.0889,
    l_hip_roll: -0.0203, l_hip_pitch: 0.3209, l_knee: 0.6781, l_ankle_pitch: 0.4145, l_ankle_roll: 0.02, r_hip_yaw: 0.0916, r_hip_roll: 0.0262, r_hip_pitch: 0.4146, r_knee: 0.6829, r_ankle_pitch: 0.3256,
    r_ankle_roll: -0.0266}
- beat: 14.25
  pose: {head_pan: -0.0309, head_tilt: -0.377, l_shoulder_pitch: -0.1169, l_shoulder_roll: 0.2835, l_elbow: 0.5587, r_shoulder_pitch: -0.2339, r_shoulder_roll: -0.2179, r_elbow: 0.282, l_hip_yaw: 0.0902,
    l_hip_roll: -0.0318, l_hip_pitch: 0.3139, l_knee: 0.6707, l_ankle_pitch: 0.4116, l_ankle_roll: 0.0237, r_hip_yaw: 0.0928, r_hip_roll: 0.0147, r_hip_pitch: 0.4166, r_knee: 0.6924, r_ankle_pitch: 0.3306,
    r_ankle_roll: -0.0228}
- beat: 14.375
  pose: {head_pan: -0.0343, head_tilt: -0.3737, l_shoulder_pitch: -0.1049, l_shoulder_roll: 0.2817, l_elbow: 0.5955, r_shoulder_pitch: -0.2363, r_shoulder_roll: -0.2199, r_elbow: 0.2959, l_hip_yaw: 0.0917,
    l_hip_roll: -0.0492, l_hip_pitch: 0.3033, l_knee: 0.6596, l_ankle_pitch: 0.4074, l_ankle_roll: 0.0294, r_hip_yaw: 0.0941, r_hip_roll: -0.0029, r_hip_pitch: 0.4197, r_knee: 0.7073, r_ankle_pitch: 0.3386,
    r_ankle_roll: -0.017}
- beat: 14.5
  pose: {head_pan: -0.0375, head_tilt: -0.3706, l_shoulder_pitch: -0.091, l_shoulder_roll: 0.2771, l_elbow: 0.6149, r_shoulder_pitch: -0.2412, r_shoulder_roll: -0.2172, r_elbow: 0.31, l_hip_yaw: 0.0907,
    l_hip_roll: -0.0671, l_hip_pitch: 0.2892, l_knee: 0.6493, l_ankle_pitch: 0.4045, l_ankle_roll: 0.0352, r_hip_yaw: 0.0927, r_hip_roll: -0.0209, r_hip_pitch: 0.4191, r_knee: 0.7247, r_ankle_pitch: 0.3499,
    r_ankle_roll: -0.0111}
- beat: 14.625
  pose: {head_pan: -0.0405, head_tilt: -0.367, l_shoulder_pitch: -0.0805, l_shoulder_roll: 0.2686, l_elbow: 0.6138, r_shoulder_pitch: -0.2447, r_shoulder_roll: -0.2086, r_elbow: 0.3238, l_hip_yaw: 0.0883,
    l_hip_roll: -0.0801, l_hip_pitch: 0.2765, l_knee: 0.6426, l_ankle_pitch: 0.4035, l_ankle_roll: 0.0394, r_hip_yaw: 0.0901, r_hip_roll: -0.0339, r_hip_pitch: 0.4159, r_knee: 0.7388, r_ankle_pitch: 0.3602,
    r_ankle_roll: -0.0069}
- beat: 14.75
  pose: {head_pan: -0.0422, head_tilt: -0.3641, l_shoulder_pitch: -0.0747, l_shoulder_roll: 0.2599, l_elbow: 0.6061, r_shoulder_pitch: -0.2406, r_shoulder_roll: -0.2004, r_elbow: 0.3259, l_hip_yaw: 0.0872,
    l_hip_roll: -0.0882, l_hip_pitch: 0.2692, l_knee: 0.6385, l_ankle_pitch: 0.4028, l_ankle_roll: 0.0419, r_hip_yaw: 0.0888, r_hip_roll: -0.0421, r_hip_pitch: 0.4144, r_knee: 0.7474, r_ankle_pitch: 0.3663,
    r_ankle_roll: -0.0042}
- beat: 14.875
  pose: {head_pan: -0.0426, head_tilt: -0.3634, l_shoulder_pitch: -0.0727, l_shoulder_roll: 0.2545, l_elbow: 0.5982, r_shoulder_pitch: -0.2344, r_shoulder_roll: -0.1957, r_elbow: 0.3226, l_hip_yaw: 0.0879,
    l_hip_roll: -0.0923, l_hip_pitch: 0.2651, l_knee: 0.6365, l_ankle_pitch: 0.4027, l_ankle_roll: 0.0432, r_hip_yaw: 0.0893, r_hip_roll: -0.0463, r_hip_pitch: 0.4137, r_knee: 0.7519, r_ankle_pitch: 0.3693,
    r_ankle_roll: -0.0028}
- beat: 15
  pose: {head_pan: -0.0425, head_tilt: -0.3635, l_shoulder_pitch: -0.0723, l_shoulder_roll: 0.2514, l_elbow: 0.5924, r_shoulder_pitch: -0.2298, r_shoulder_roll: -0.1931, r_elbow: 0.3198, l_hip_yaw: 0.0888,
    l_hip_roll: -0.0943, l_hip_pitch: 0.2627, l_knee: 0.6356, l_ankle_pitch: 0.4029, l_ankle_roll: 0.0439, r_hip_yaw: 0.0902, r_hip_roll: -0.0484, r_hip_pitch: 0.4133, r_knee: 0.7542, r_ankle_pitch: 0.3709,
    r_ankle_roll: -0.0021}
- beat: 15.125
  pose: {head_pan: -0.0421, head_tilt: -0.3644, l_shoulder_pitch: -0.0736, l_shoulder_roll: 0.2485, l_elbow: 0.5845, r_shoulder_pitch: -0.2254, r_shoulder_roll: -0.1908, r_elbow: 0.3177, l_hip_yaw: 0.0904,
    l_hip_roll: -0.0957, l_hip_pitch: 0.2602, l_knee: 0.635, l_ankle_pitch: 0.4035, l_ankle_roll: 0.0443, r_hip_yaw: 0.0917, r_hip_roll: -0.0499, r_hip_pitch: 0.4126, r_knee: 0.7561, r_ankle_pitch: 0.3722,
    r_ankle_roll: -0.0016}
- beat: 15.25
  pose: {head_pan: -0.0412, head_tilt: -0.3665, l_shoulder_pitch: -0.0783, l_shoulder_roll: 0.2437, l_elbow: 0.5682, r_shoulder_pitch: -0.2194, r_shoulder_roll: -0.1871, r_elbow: 0.3154, l_hip_yaw: 0.0934,
    l_hip_roll: -0.0973, l_hip_pitch: 0.2557, l_knee: 0.6345, l_ankle_pitch: 0.405, l_ankle_roll: 0.0447, r_hip_yaw: 0.0946, r_hip_roll: -0.0516, r_hip_pitch: 0.4108, r_knee: 0.7589, r_ankle_pitch: 0.3743,
    r_ankle_roll: -0.0011}
- beat: 15.375
  pose: {head_pan: -0.0398, head_tilt: -0.3708, l_shoulder_pitch: -0.0934, l_shoulder_roll: 0.2373, l_elbow: 0.5333, r_shoulder_pitch: -0.2172, r_shoulder_roll: -0.1817, r_elbow: 0.3155, l_hip_yaw: 0.0977,
    l_hip_roll: -0.0976, l_hip_pitch: 0.248, l_knee: 0.6349, l_ankle_pitch: 0.4087, l_ankle_roll: 0.0446, r_hip_yaw: 0.0987, r_hip_roll: -0.052, r_hip_pitch: 0.4057, r_knee: 0.7621, r_ankle_pitch: 0.378,
    r_ankle_roll: -0.001}
- beat: 15.5
  pose: {head_pan: -0.0385, head_tilt: -0.3765, l_shoulder_pitch: -0.1222, l_shoulder_roll: 0.2339, l_elbow: 0.4826, r_shoulder_pitch: -0.2238, r_shoulder_roll: -0.1763, r_elbow: 0.3147, l_hip_yaw: 0.1031,
    l_hip_roll: -0.0935, l_hip_pitch: 0.2374, l_knee: 0.638, l_ankle_pitch: 0.4157, l_ankle_roll: 0.043, r_hip_yaw: 0.1038, r_hip_roll: -0.0479, r_hip_pitch: 0.3959, r_knee: 0.7635, r_ankle_pitch: 0.3826,
    r_ankle_roll: -0.0026}
- beat: 15.625
  pose: {head_pan: -0.0361, head_tilt: -0.3823, l_shoulder_pitch: -0.1616, l_shoulder_roll: 0.2311, l_elbow: 0.4514, r_shoulder_pitch: -0.2303, r_shoulder_roll: -0.1728, r_elbow: 0.3078, l_hip_yaw: 0.113,
    l_hip_roll: -0.0856, l_hip_pitch: 0.2274, l_knee: 0.6428, l_ankle_pitch: 0.4244, l_ankle_roll: 0.0401, r_hip_yaw: 0.1135, r_hip_roll: -0.0402, r_hip_pitch: 0.3862, r_knee: 0.762, r_ankle_pitch: 0.3848,
    r_ankle_roll: -0.0053}
- beat: 15.75
  pose: {head_pan: -0.0341, head_tilt: -0.3865, l_shoulder_pitch: -0.1994, l_shoulder_roll: 0.2282, l_elbow: 0.4486, r_shoulder_pitch: -0.2389, r_shoulder_roll: -0.172, r_elbow: 0.3049, l_hip_yaw: 0.122,
    l_hip_roll: -0.0777, l_hip_pitch: 0.2213, l_knee: 0.6471, l_ankle_pitch: 0.4313, l_ankle_roll: 0.0373, r_hip_yaw: 0.1222, r_hip_roll: -0.0325, r_hip_pitch: 0.3796, r_knee: 0.7591, r_ankle_pitch: 0.3849,
    r_ankle_roll: -0.0079}
- beat: 15.875
  pose: {head_pan: -0.0331, head_tilt: -0.3885, l_shoulder_pitch: -0.2204, l_shoulder_roll: 0.2272, l_elbow: 0.4529, r_shoulder_pitch: -0.244, r_shoulder_roll: -0.172, r_elbow: 0.3046, l_hip_yaw: 0.1267,
    l_hip_roll: -0.0729, l_hip_pitch: 0.2192, l_knee: 0.6497, l_ankle_pitch: 0.4347, l_ankle_roll: 0.0356, r_hip_yaw: 0.1269, r_hip_roll: -0.0279, r_hip_pitch: 0.3767, r_knee: 0.7566, r_ankle_pitch: 0.3842,
    r_ankle_roll: -0.0094}
- beat: 16
  pose: {head_pan: -0.0326, head_tilt: -0.3894, l_shoulder_pitch: -0.2303, l_shoulder_roll: 0.2269, l_elbow: 0.456, r_shoulder_pitch: -0.2462, r_shoulder_roll: -0.172, r_elbow: 0.3047, l_hip_yaw: 0.129,
    l_hip_roll: -0.0705, l_hip_pitch: 0.2186, l_knee: 0.6509, l_ankle_pitch: 0.4363, l_ankle_roll: 0.0347, r_hip_yaw: 0.1292, r_hip_roll: -0.0255, r_hip_pitch: 0.3755, r_knee: 0.7552, r_ankle_pitch: 0.3837,
    r_ankle_roll: -0.0103}
