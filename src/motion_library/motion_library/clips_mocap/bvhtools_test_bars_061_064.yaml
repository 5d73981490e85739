# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_061_064
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 61-64, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0308, head_tilt: -0.1049, l_shoulder_pitch: 0.084, l_shoulder_roll: 0.1525, l_elbow: 1.2328, r_shoulder_pitch: 0.229, r_shoulder_roll: -0.4609, r_elbow: 1.8441, l_hip_yaw: -0.3995,
    l_hip_roll: 0.021, l_hip_pitch: 0.5208, l_knee: 0.687, l_ankle_pitch: 0.205, l_ankle_roll: -0.007, r_hip_yaw: -0.3996, r_hip_roll: 0.0172, r_hip_pitch: 0.22, r_knee: 0.6764, r_ankle_pitch: 0.4951, r_ankle_roll: -0.0033}
- beat: 0.125
  pose: {head_pan: -0.0297, head_tilt: -0.1058, l_shoulder_pitch: 0.0787, l_shoulder_roll: 0.1494, l_elbow: 1.2335, r_shoulder_pitch: 0.2428, r_shoulder_roll: -0.4699, r_elbow: 1.8442, l_hip_yaw: -0.4081,
    l_hip_roll: 0.0229, l_hip_pitch: 0.5244, l_knee: 0.6848, l_ankle_pitch: 0.2013, l_ankle_roll: -0.008, r_hip_yaw: -0.4083, r_hip_roll: 0.0179, r_hip_pitch: 0.2222, r_knee: 0.6768, r_ankle_pitch: 0.4955,
    r_ankle_roll: -0.003}
- beat: 0.25
  pose: {head_pan: -0.0291, head_tilt: -0.1065, l_shoulder_pitch: 0.0751, l_shoulder_roll: 0.1483, l_elbow: 1.2336, r_shoulder_pitch: 0.2488, r_shoulder_roll: -0.4714, r_elbow: 1.847, l_hip_yaw: -0.4118,
    l_hip_roll: 0.0246, l_hip_pitch: 0.5282, l_knee: 0.6817, l_ankle_pitch: 0.1976, l_ankle_roll: -0.0088, r_hip_yaw: -0.412, r_hip_roll: 0.0191, r_hip_pitch: 0.2266, r_knee: 0.6773, r_ankle_pitch: 0.4948,
    r_ankle_roll: -0.0032}
- beat: 0.375
  pose: {head_pan: -0.0285, head_tilt: -0.1076, l_shoulder_pitch: 0.0759, l_shoulder_roll: 0.1485, l_elbow: 1.2335, r_shoulder_pitch: 0.2485, r_shoulder_roll: -0.4659, r_elbow: 1.8494, l_hip_yaw: -0.4114,
    l_hip_roll: 0.0264, l_hip_pitch: 0.5325, l_knee: 0.6775, l_ankle_pitch: 0.1936, l_ankle_roll: -0.0094, r_hip_yaw: -0.4117, r_hip_roll: 0.0209, r_hip_pitch: 0.2335, r_knee: 0.6781, r_ankle_pitch: 0.4931,
    r_ankle_roll: -0.0039}
- beat: 0.5
  pose: {head_pan: -0.0275, head_tilt: -0.109, l_shoulder_pitch: 0.0808, l_shoulder_roll: 0.1491, l_elbow: 1.2333, r_shoulder_pitch: 0.2459, r_shoulder_roll: -0.4579, r_elbow: 1.85, l_hip_yaw: -0.4085,
    l_hip_roll: 0.0275, l_hip_pitch: 0.5369, l_knee: 0.6725, l_ankle_pitch: 0.1892, l_ankle_roll: -0.0098, r_hip_yaw: -0.4088, r_hip_roll: 0.0225, r_hip_pitch: 0.2421, r_knee: 0.6794, r_ankle_pitch: 0.4909,
    r_ankle_roll: -0.0047}
- beat: 0.625
  pose: {head_pan: -0.0261, head_tilt: -0.11, l_shoulder_pitch: 0.0881, l_shoulder_roll: 0.1493, l_elbow: 1.233, r_shoulder_pitch: 0.2455, r_shoulder_roll: -0.4516, r_elbow: 1.8492, l_hip_yaw: -0.4038,
    l_hip_roll: 0.0275, l_hip_pitch: 0.5409, l_knee: 0.6668, l_ankle_pitch: 0.1846, l_ankle_roll: -0.0097, r_hip_yaw: -0.404, r_hip_roll: 0.0231, r_hip_pitch: 0.2516, r_knee: 0.6814, r_ankle_pitch: 0.4885,
    r_ankle_roll: -0.0053}
- beat: 0.75
  pose: {head_pan: -0.0241, head_tilt: -0.1102, l_shoulder_pitch: 0.0953, l_shoulder_roll: 0.1486, l_elbow: 1.2331, r_shoulder_pitch: 0.2507, r_shoulder_roll: -0.4487, r_elbow: 1.8483, l_hip_yaw: -0.3969,
    l_hip_roll: 0.0264, l_hip_pitch: 0.5444, l_knee: 0.6608, l_ankle_pitch: 0.1802, l_ankle_roll: -0.009, r_hip_yaw: -0.3972, r_hip_roll: 0.023, r_hip_pitch: 0.2618, r_knee: 0.6838, r_ankle_pitch: 0.4859,
    r_ankle_roll: -0.0056}
- beat: 0.875
  pose: {head_pan: -0.0212, head_tilt: -0.1092, l_shoulder_pitch: 0.1004, l_shoulder_roll: 0.1475, l_elbow: 1.2341, r_shoulder_pitch: 0.2616, r_shoulder_roll: -0.4479, r_elbow: 1.8477, l_hip_yaw: -0.3873,
    l_hip_roll: 0.0251, l_hip_pitch: 0.5473, l_knee: 0.6556, l_ankle_pitch: 0.1767, l_ankle_roll: -0.0082, r_hip_yaw: -0.3875, r_hip_roll: 0.023, r_hip_pitch: 0.2716, r_knee: 0.6859, r_ankle_pitch: 0.4827,
    r_ankle_roll: -0.0061}
- beat: 1
  pose: {head_pan: -0.0172, head_tilt: -0.107, l_shoulder_pitch: 0.1018, l_shoulder_roll: 0.1471, l_elbow: 1.2362, r_shoulder_pitch: 0.274, r_shoulder_roll: -0.4462, r_elbow: 1.8471, l_hip_yaw: -0.3748,
    l_hip_roll: 0.0246, l_hip_pitch: 0.5492, l_knee: 0.6528, l_ankle_pitch: 0.1756, l_ankle_roll: -0.0074, r_hip_yaw: -0.3749, r_hip_roll: 0.0242, r_hip_pitch: 0.2794, r_knee: 0.6864, r_ankle_pitch: 0.479,
    r_ankle_roll: -0.007}
- beat: 1.125
  pose: {head_pan: -0.0124, head_tilt: -0.1036, l_shoulder_pitch: 0.0993, l_shoulder_roll: 0.1476, l_elbow: 1.2391, r_shoulder_pitch: 0.2832, r_shoulder_roll: -0.442, r_elbow: 1.8469, l_hip_yaw: -0.3602,
    l_hip_roll: 0.0253, l_hip_pitch: 0.5498, l_knee: 0.6529, l_ankle_pitch: 0.177, l_ankle_roll: -0.007, r_hip_yaw: -0.3601, r_hip_roll: 0.0267, r_hip_pitch: 0.2843, r_knee: 0.6852, r_ankle_pitch: 0.4749,
    r_ankle_roll: -0.0084}
- beat: 1.25
  pose: {head_pan: -0.0057, head_tilt: -0.0997, l_shoulder_pitch: 0.0939, l_shoulder_roll: 0.1483, l_elbow: 1.2419, r_shoulder_pitch: 0.287, r_shoulder_roll: -0.4368, r_elbow: 1.8485, l_hip_yaw: -0.3448,
    l_hip_roll: 0.0264, l_hip_pitch: 0.5489, l_knee: 0.6554, l_ankle_pitch: 0.1808, l_ankle_roll: -0.0067, r_hip_yaw: -0.3446, r_hip_roll: 0.0297, r_hip_pitch: 0.286, r_knee: 0.6826, r_ankle_pitch: 0.471,
    r_ankle_roll: -0.01}
- beat: 1.375
  pose: {head_pan: 0.0034, head_tilt: -0.0967, l_shoulder_pitch: 0.089, l_shoulder_roll: 0.1498, l_elbow: 1.2426, r_shoulder_pitch: 0.2872, r_shoulder_roll: -0.433, r_elbow: 1.8511, l_hip_yaw: -0.3306,
    l_hip_roll: 0.0278, l_hip_pitch: 0.5469, l_knee: 0.6596, l_ankle_pitch: 0.1859, l_ankle_roll: -0.0066, r_hip_yaw: -0.3303, r_hip_roll: 0.0328, r_hip_pitch: 0.285, r_knee: 0.6795, r_ankle_pitch: 0.4677,
    r_ankle_roll: -0.0116}
- beat: 1.5
  pose: {head_pan: 0.0143, head_tilt: -0.097, l_shoulder_pitch: 0.0888, l_shoulder_roll: 0.1543, l_elbow: 1.2396, r_shoulder_pitch: 0.2855, r_shoulder_roll: -0.4305, r_elbow: 1.8525, l_hip_yaw: -0.3198,
    l_hip_roll: 0.0305, l_hip_pitch: 0.5441, l_knee: 0.6657, l_ankle_pitch: 0.1921, l_ankle_roll: -0.0071, r_hip_yaw: -0.3193, r_hip_roll: 0.0367, r_hip_pitch: 0.2808, r_knee: 0.6757, r_ankle_pitch: 0.4654,
    r_ankle_roll: -0.0134}
- beat: 1.625
  pose: {head_pan: 0.0242, head_tilt: -0.1, l_shoulder_pitch: 0.0945, l_shoulder_roll: 0.1634, l_elbow: 1.2339, r_shoulder_pitch: 0.2851, r_shoulder_roll: -0.4281, r_elbow: 1.8508, l_hip_yaw: -0.3118, l_hip_roll: 0.0343,
    l_hip_pitch: 0.5407, l_knee: 0.6733, l_ankle_pitch: 0.1989, l_ankle_roll: -0.0083, r_hip_yaw: -0.3114, r_hip_roll: 0.0414, r_hip_pitch: 0.2741, r_knee: 0.6714, r_ankle_pitch: 0.4638, r_ankle_roll: -0.0154}
- beat: 1.75
  pose: {head_pan: 0.0303, head_tilt: -0.1032, l_shoulder_pitch: 0.1096, l_shoulder_roll: 0.1765, l_elbow: 1.2237, r_shoulder_pitch: 0.2917, r_shoulder_roll: -0.424, r_elbow: 1.8435, l_hip_yaw: -0.3057,
    l_hip_roll: 0.0386, l_hip_pitch: 0.5373, l_knee: 0.681, l_ankle_pitch: 0.2055, l_ankle_roll: -0.0098, r_hip_yaw: -0.3052, r_hip_roll: 0.0463, r_hip_pitch: 0.2668, r_knee: 0.6675, r_ankle_pitch: 0.4625,
    r_ankle_roll: -0.0176}
- beat: 1.875
  pose: {head_pan: 0.0323, head_tilt: -0.1041, l_shoulder_pitch: 0.1339, l_shoulder_roll: 0.1887, l_elbow: 1.2078, r_shoulder_pitch: 0.3082, r_shoulder_roll: -0.4157, r_elbow: 1.8285, l_hip_yaw: -0.2985,
    l_hip_roll: 0.0424, l_hip_pitch: 0.5348, l_knee: 0.6871, l_ankle_pitch: 0.2105, l_ankle_roll: -0.0113, r_hip_yaw: -0.298, r_hip_roll: 0.0508, r_hip_pitch: 0.262, r_knee: 0.6644, r_ankle_pitch: 0.4606,
    r_ankle_roll: -0.0198}
- beat: 2
  pose: {head_pan: 0.0295, head_tilt: -0.1014, l_shoulder_pitch: 0.1653, l_shoulder_roll: 0.1934, l_elbow: 1.1875, r_shoulder_pitch: 0.3407, r_shoulder_roll: -0.3975, r_elbow: 1.7992, l_hip_yaw: -0.2852,
    l_hip_roll: 0.0424, l_hip_pitch: 0.5328, l_knee: 0.6885, l_ankle_pitch: 0.2128, l_ankle_roll: -0.0113, r_hip_yaw: -0.2847, r_hip_roll: 0.0521, r_hip_pitch: 0.2637, r_knee: 0.6641, r_ankle_pitch: 0.4575,
    r_ankle_roll: -0.021}
- beat: 2.125
  pose: {head_pan: 0.0236, head_tilt: -0.0968, l_shoulder_pitch: 0.1997, l_shoulder_roll: 0.187, l_elbow: 1.1672, r_shoulder_pitch: 0.3907, r_shoulder_roll: -0.3679, r_elbow: 1.7584, l_hip_yaw: -0.2618,
    l_hip_roll: 0.0357, l_hip_pitch: 0.5298, l_knee: 0.6841, l_ankle_pitch: 0.2125, l_ankle_roll: -0.0086, r_hip_yaw: -0.2611, r_hip_roll: 0.0477, r_hip_pitch: 0.2729, r_knee: 0.6677, r_ankle_pitch: 0.453,
    r_ankle_roll: -0.0206}
- beat: 2.25
  pose: {head_pan: 0.0142, head_tilt: -0.0934, l_shoulder_pitch: 0.2478, l_shoulder_roll: 0.1647, l_elbow: 1.1484, r_shoulder_pitch: 0.4634, r_shoulder_roll: -0.3288, r_elbow: 1.7177, l_hip_yaw: -0.2196,
    l_hip_roll: 0.0192, l_hip_pitch: 0.5259, l_knee: 0.6718, l_ankle_pitch: 0.2092, l_ankle_roll: -0.0019, r_hip_yaw: -0.2186, r_hip_roll: 0.0344, r_hip_pitch: 0.295, r_knee: 0.6767, r_ankle_pitch: 0.4451,
    r_ankle_roll: -0.0171}
- beat: 2.375
  pose: {head_pan: -0.0001, head_tilt: -0.0964, l_shoulder_pitch: 0.3214, l_shoulder_roll: 0.136, l_elbow: 1.136, r_shoulder_pitch: 0.5542, r_shoulder_roll: -0.2962, r_elbow: 1.6988, l_hip_yaw: -0.1541,
    l_hip_roll: -0.0068, l_hip_pitch: 0.5234, l_knee: 0.6529, l_ankle_pitch: 0.2035, l_ankle_roll: 0.0088, r_hip_yaw: -0.1527, r_hip_roll: 0.012, r_hip_pitch: 0.3324, r_knee: 0.6897, r_ankle_pitch: 0.4313,
    r_ankle_roll: -0.0101}
- beat: 2.5
  pose: {head_pan: -0.0227, head_tilt: -0.1138, l_shoulder_pitch: 0.4248, l_shoulder_roll: 0.1266, l_elbow: 1.1504, r_shoulder_pitch: 0.6638, r_shoulder_roll: -0.2883, r_elbow: 1.7208, l_hip_yaw: -0.058,
    l_hip_roll: -0.0431, l_hip_pitch: 0.5261, l_knee: 0.6326, l_ankle_pitch: 0.1988, l_ankle_roll: 0.0242, r_hip_yaw: -0.0562, r_hip_roll: -0.022, r_hip_pitch: 0.3883, r_knee: 0.7046, r_ankle_pitch: 0.4085,
    r_ankle_roll: 0.003}
- beat: 2.625
  pose: {head_pan: -0.0517, head_tilt: -0.148, l_shoulder_pitch: 0.5443, l_shoulder_roll: 0.1604, l_elbow: 1.2031, r_shoulder_pitch: 0.7854, r_shoulder_roll: -0.3049, r_elbow: 1.7737, l_hip_yaw: 0.0588,
    l_hip_roll: -0.0844, l_hip_pitch: 0.54, l_knee: 0.6232, l_ankle_pitch: 0.2003, l_ankle_roll: 0.0423, r_hip_yaw: 0.0609, r_hip_roll: -0.0644, r_hip_pitch: 0.457, r_knee: 0.7177, r_ankle_pitch: 0.3776,
    r_ankle_roll: 0.0222}
- beat: 2.75
  pose: {head_pan: -0.0811, head_tilt: -0.1955, l_shoulder_pitch: 0.67, l_shoulder_roll: 0.2398, l_elbow: 1.2784, r_shoulder_pitch: 0.9118, r_shoulder_roll: -0.3399, r_elbow: 1.8319, l_hip_yaw: 0.1844,
    l_hip_roll: -0.1197, l_hip_pitch: 0.571, l_knee: 0.6384, l_ankle_pitch: 0.2137, l_ankle_roll: 0.058, r_hip_yaw: 0.1864, r_hip_roll: -0.106, r_hip_pitch: 0.529, r_knee: 0.7229, r_ankle_pitch: 0.34, r_ankle_roll: 0.0441}
- beat: 2.875
  pose: {head_pan: -0.1005, head_tilt: -0.2418, l_shoulder_pitch: 0.7972, l_shoulder_roll: 0.3249, l_elbow: 1.3325, r_shoulder_pitch: 1.039, r_shoulder_roll: -0.3879, r_elbow: 1.8719, l_hip_yaw: 0.3115,
    l_hip_roll: -0.1425, l_hip_pitch: 0.6099, l_knee: 0.6717, l_ankle_pitch: 0.2365, l_ankle_roll: 0.0664, r_hip_yaw: 0.3124, r_hip_roll: -0.1398, r_hip_pitch: 0.5892, r_knee: 0.7099, r_ankle_pitch: 0.2954,
    r_ankle_roll: 0.0637}
- beat: 3
  pose: {head_pan: -0.1021, head_tilt: -0.2677, l_shoulder_pitch: 0.9246, l_shoulder_roll: 0.3799, l_elbow: 1.3499, r_shoulder_pitch: 1.1652, r_shoulder_roll: -0.4366, r_elbow: 1.8949, l_hip_yaw: 0.4365,
    l_hip_roll: -0.1613, l_hip_pitch: 0.6416, l_knee: 0.6967, l_ankle_pitch: 0.2564, l_ankle_roll: 0.0686, r_hip_yaw: 0.4342, r_hip_roll: -0.1747, r_hip_pitch: 0.6284, r_knee: 0.6669, r_ankle_pitch: 0.2404,
    r_ankle_roll: 0.0822}
- beat: 3.125
  pose: {head_pan: -0.0905, head_tilt: -0.2645, l_shoulder_pitch: 1.052, l_shoulder_roll: 0.4145, l_elbow: 1.3608, r_shoulder_pitch: 1.2828, r_shoulder_roll: -0.4609, r_elbow: 1.9136, l_hip_yaw: 0.5497,
    l_hip_roll: -0.1934, l_hip_pitch: 0.6664, l_knee: 0.7009, l_ankle_pitch: 0.2644, l_ankle_roll: 0.0716, r_hip_yaw: 0.5417, r_hip_roll: -0.226, r_hip_pitch: 0.6546, r_knee: 0.6003, r_ankle_pitch: 0.1776,
    r_ankle_roll: 0.1051}
- beat: 3.25
  pose: {head_pan: -0.0782, head_tilt: -0.2436, l_shoulder_pitch: 1.1792, l_shoulder_roll: 0.4408, l_elbow: 1.3827, r_shoulder_pitch: 1.3707, r_shoulder_roll: -0.449, r_elbow: 1.9323, l_hip_yaw: 0.6317,
    l_hip_roll: -0.2434, l_hip_pitch: 0.6944, l_knee: 0.6948, l_ankle_pitch: 0.262, l_ankle_roll: 0.0809, r_hip_yaw: 0.6173, r_hip_roll: -0.2933, r_hip_pitch: 0.6822, r_knee: 0.5373, r_ankle_pitch: 0.1209,
    r_ankle_roll: 0.1327}
- beat: 3.375
  pose: {head_pan: -0.0698, head_tilt: -0.2178, l_shoulder_pitch: 1.3038, l_shoulder_roll: 0.4428, l_elbow: 1.4028, r_shoulder_pitch: 1.4112, r_shoulder_roll: -0.4094, r_elbow: 1.9481, l_hip_yaw: 0.6681,
    l_hip_roll: -0.3043, l_hip_pitch: 0.7171, l_knee: 0.6776, l_ankle_pitch: 0.2502, l_ankle_roll: 0.0968, r_hip_yaw: 0.6483, r_hip_roll: -0.3649, r_hip_pitch: 0.7107, r_knee: 0.4985, r_ankle_pitch: 0.0842,
    r_ankle_roll: 0.1601}
- beat: 3.5
  pose: {head_pan: -0.0576, head_tilt: -0.1876, l_shoulder_pitch: 1.4133, l_shoulder_roll: 0.4192, l_elbow: 1.4076, r_shoulder_pitch: 1.4237, r_shoulder_roll: -0.359, r_elbow: 1.9556, l_hip_yaw: 0.6734,
    l_hip_roll: -0.3585, l_hip_pitch: 0.7151, l_knee: 0.6366, l_ankle_pitch: 0.228, l_ankle_roll: 0.1103, r_hip_yaw: 0.6504, r_hip_roll: -0.4244, r_hip_pitch: 0.7252, r_knee: 0.4744, r_ankle_pitch: 0.0646,
    r_ankle_roll: 0.1796}
- beat: 3.625
  pose: {head_pan: -0.0347, head_tilt: -0.1461, l_shoulder_pitch: 1.4788, l_shoulder_roll: 0.3878, l_elbow: 1.3962, r_shoulder_pitch: 1.4276, r_shoulder_roll: -0.3081, r_elbow: 1.9546, l_hip_yaw: 0.6649,
    l_hip_roll: -0.3882, l_hip_pitch: 0.6825, l_knee: 0.568, l_ankle_pitch: 0.1954, l_ankle_roll: 0.1116, r_hip_yaw: 0.6407, r_hip_roll: -0.4564, r_hip_pitch: 0.7159, r_knee: 0.4487, r_ankle_pitch: 0.0527,
    r_ankle_roll: 0.1834}
- beat: 3.75
  pose: {head_pan: -0.0094, head_tilt: -0.1025, l_shoulder_pitch: 1.4999, l_shoulder_roll: 0.3668, l_elbow: 1.3826, r_shoulder_pitch: 1.4318, r_shoulder_roll: -0.2659, r_elbow: 1.9569, l_hip_yaw: 0.6551,
    l_hip_roll: -0.3986, l_hip_pitch: 0.6425, l_knee: 0.4973, l_ankle_pitch: 0.1626, l_ankle_roll: 0.1044, r_hip_yaw: 0.6308, r_hip_roll: -0.4679, r_hip_pitch: 0.6985, r_knee: 0.4252, r_ankle_pitch: 0.0446,
    r_ankle_roll: 0.1773}
- beat: 3.875
  pose: {head_pan: 0.0059, head_tilt: -0.0737, l_shoulder_pitch: 1.4966, l_shoulder_roll: 0.3613, l_elbow: 1.378, r_shoulder_pitch: 1.4421, r_shoulder_roll: -0.2398, r_elbow: 1.9672, l_hip_yaw: 0.6451,
    l_hip_roll: -0.3999, l_hip_pitch: 0.6196, l_knee: 0.4516, l_ankle_pitch: 0.1397, l_ankle_roll: 0.097, r_hip_yaw: 0.621, r_hip_roll: -0.4691, r_hip_pitch: 0.6909, r_knee: 0.4138, r_ankle_pitch: 0.0408,
    r_ankle_roll: 0.1697}
- beat: 4
  pose: {head_pan: 0.0096, head_tilt: -0.0641, l_shoulder_pitch: 1.4931, l_shoulder_roll: 0.3622, l_elbow: 1.3803, r_shoulder_pitch: 1.4606, r_shoulder_roll: -0.2282, r_elbow: 1.977, l_hip_yaw: 0.632, l_hip_roll: -0.4,
    l_hip_pitch: 0.6196, l_knee: 0.4315, l_ankle_pitch: 0.1257, l_ankle_roll: 0.0942, r_hip_yaw: 0.6081, r_hip_roll: -0.4674, r_hip_pitch: 0.6956, r_knee: 0.4088, r_ankle_pitch: 0.0371, r_ankle_roll: 0.1652}
- beat: 4.125
  pose: {head_pan: -0.0003, head_tilt: -0.0783, l_shoulder_pitch: 1.4958, l_shoulder_roll: 0.3631, l_elbow: 1.3829, r_shoulder_pitch: 1.4864, r_shoulder_roll: -0.2323, r_elbow: 1.9788, l_hip_yaw: 0.607,
    l_hip_roll: -0.3998, l_hip_pitch: 0.6466, l_knee: 0.4357, l_ankle_pitch: 0.1177, l_ankle_roll: 0.099, r_hip_yaw: 0.584, r_hip_roll: -0.462, r_hip_pitch: 0.7158, r_knee: 0.4115, r_ankle_pitch: 0.034,
    r_ankle_roll: 0.1647}
- beat: 4.25
  pose: {head_pan: -0.02, head_tilt: -0.1072, l_shoulder_pitch: 1.5026, l_shoulder_roll: 0.3607, l_elbow: 1.3834, r_shoulder_pitch: 1.5138, r_shoulder_roll: -0.243, r_elbow: 1.9762, l_hip_yaw: 0.5649, l_hip_roll: -0.3984,
    l_hip_pitch: 0.6925, l_knee: 0.4537, l_ankle_pitch: 0.1109, l_ankle_roll: 0.1094, r_hip_yaw: 0.5442, r_hip_roll: -0.4515, r_hip_pitch: 0.7515, r_knee: 0.4302, r_ankle_pitch: 0.0371, r_ankle_roll: 0.1659}
- beat: 4.375
  pose: {head_pan: -0.0464, head_tilt: -0.1405, l_shoulder_pitch: 1.5093, l_shoulder_roll: 0.3544, l_elbow: 1.3877, r_shoulder_pitch: 1.541, r_shoulder_roll: -0.2517, r_elbow: 1.9744, l_hip_yaw: 0.4987,
    l_hip_roll: -0.3872, l_hip_pitch: 0.7528, l_knee: 0.4788, l_ankle_pitch: 0.1005, l_ankle_roll: 0.1202, r_hip_yaw: 0.4822, r_hip_roll: -0.4268, r_hip_pitch: 0.8026, r_knee: 0.4745, r_ankle_pitch: 0.0531,
    r_ankle_roll: 0.1627}
- beat: 4.5
  pose: {head_pan: -0.0682, head_tilt: -0.1635, l_shoulder_pitch: 1.5123, l_shoulder_roll: 0.3498, l_elbow: 1.4007, r_shoulder_pitch: 1.5692, r_shoulder_roll: -0.2526, r_elbow: 1.976, l_hip_yaw: 0.417,
    l_hip_roll: -0.3559, l_hip_pitch: 0.8115, l_knee: 0.4949, l_ankle_pitch: 0.0811, l_ankle_roll: 0.122, r_hip_yaw: 0.4065, r_hip_roll: -0.38, r_hip_pitch: 0.8521, r_knee: 0.525, r_ankle_pitch: 0.0748,
    r_ankle_roll: 0.148}
- beat: 4.625
  pose: {head_pan: -0.077, head_tilt: -0.1692, l_shoulder_pitch: 1.5092, l_shoulder_roll: 0.3542, l_elbow: 1.4242, r_shoulder_pitch: 1.5996, r_shoulder_roll: -0.2432, r_elbow: 1.9815, l_hip_yaw: 0.3283,
    l_hip_roll: -0.2992, l_hip_pitch: 0.8564, l_knee: 0.4893, l_ankle_pitch: 0.0492, l_ankle_roll: 0.109, r_hip_yaw: 0.3243, r_hip_roll: -0.308, r_hip_pitch: 0.8852, r_knee: 0.5617, r_ankle_pitch: 0.0945,
    r_ankle_roll: 0.1185}
- beat: 4.75
  pose: {head_pan: -0.0769, head_tilt: -0.1651, l_shoulder_pitch: 1.4995, l_shoulder_roll: 0.3683, l_elbow: 1.4512, r_shoulder_pitch: 1.6303, r_shoulder_roll: -0.2284, r_elbow: 1.9891, l_hip_yaw: 0.2403,
    l_hip_roll: -0.2301, l_hip_pitch: 0.8895, l_knee: 0.4708, l_ankle_pitch: 0.0119, l_ankle_roll: 0.0876, r_hip_yaw: 0.2423, r_hip_roll: -0.2262, r_hip_pitch: 0.9049, r_knee: 0.5872, r_ankle_pitch: 0.1128,
    r_ankle_roll: 0.0832}
- beat: 4.875
  pose: {head_pan: -0.0735, head_tilt: -0.156, l_shoulder_pitch: 1.4832, l_shoulder_roll: 0.3902, l_elbow: 1.4747, r_shoulder_pitch: 1.6586, r_shoulder_roll: -0.214, r_elbow: 1.9971, l_hip_yaw: 0.1593,
    l_hip_roll: -0.1578, l_hip_pitch: 0.9155, l_knee: 0.4515, l_ankle_pitch: -0.0228, l_ankle_roll: 0.0627, r_hip_yaw: 0.1656, r_hip_roll: -0.1448, r_hip_pitch: 0.9162, r_knee: 0.6074, r_ankle_pitch: 0.1317,
    r_ankle_roll: 0.0483}
- beat: 5
  pose: {head_pan: -0.0706, head_tilt: -0.1444, l_shoulder_pitch: 1.4629, l_shoulder_roll: 0.4132, l_elbow: 1.4935, r_shoulder_pitch: 1.6818, r_shoulder_roll: -0.2039, r_elbow: 2.0038, l_hip_yaw: 0.0887,
    l_hip_roll: -0.0848, l_hip_pitch: 0.939, l_knee: 0.4376, l_ankle_pitch: -0.0516, l_ankle_roll: 0.0361, r_hip_yaw: 0.0976, r_hip_roll: -0.0665, r_hip_pitch: 0.9216, r_knee: 0.6216, r_ankle_pitch: 0.1493,
    r_ankle_roll: 0.0157}
- beat: 5.125
  pose: {head_pan: -0.0694, head_tilt: -0.1338, l_shoulder_pitch: 1.4365, l_shoulder_roll: 0.4285, l_elbow: 1.51, r_shoulder_pitch: 1.6927, r_shoulder_roll: -0.1993, r_elbow: 2.007, l_hip_yaw: 0.0304, l_hip_roll: -0.0113,
    l_hip_pitch: 0.9593, l_knee: 0.431, l_ankle_pitch: -0.0726, l_ankle_roll: 0.0084, r_hip_yaw: 0.0405, r_hip_roll: 0.0093, r_hip_pitch: 0.9185, r_knee: 0.6262, r_ankle_pitch: 0.1634, r_ankle_roll: -0.0146}
- beat: 5.25
  pose: {head_pan: -0.0684, head_tilt: -0.1281, l_shoulder_pitch: 1.3986, l_shoulder_roll: 0.4344, l_elbow: 1.5276, r_shoulder_pitch: 1.6871, r_shoulder_roll: -0.2009, r_elbow: 2.0067, l_hip_yaw: -0.0174,
    l_hip_roll: 0.0598, l_hip_pitch: 0.9728, l_knee: 0.4311, l_ankle_pitch: -0.0851, l_ankle_roll: -0.0189, r_hip_yaw: -0.0073, r_hip_roll: 0.0802, r_hip_pitch: 0.9045, r_knee: 0.623, r_ankle_pitch: 0.1758,
    r_ankle_roll: -0.0416}
- beat: 5.375
  pose: {head_pan: -0.0671, head_tilt: -0.1255, l_shoulder_pitch: 1.3493, l_shoulder_roll: 0.4392, l_elbow: 1.548, r_shoulder_pitch: 1.6723, r_shoulder_roll: -0.2079, r_elbow: 2.0068, l_hip_yaw: -0.0568,
    l_hip_roll: 0.123, l_hip_pitch: 0.9785, l_knee: 0.436, l_ankle_pitch: -0.0899, l_ankle_roll: -0.0436, r_hip_yaw: -0.0477, r_hip_roll: 0.1416, r_hip_pitch: 0.8823, r_knee: 0.6162, r_ankle_pitch: 0.1877,
    r_ankle_roll: -0.0642}
- beat: 5.5
  pose: {head_pan: -0.0665, head_tilt: -0.1236, l_shoulder_pitch: 1.2991, l_shoulder_roll: 0.4494, l_elbow: 1.5689, r_shoulder_pitch: 1.6591, r_shoulder_roll: -0.2169, r_elbow: 2.0093, l_hip_yaw: -0.0869,
    l_hip_roll: 0.1752, l_hip_pitch: 0.9803, l_knee: 0.4437, l_ankle_pitch: -0.0897, l_ankle_roll: -0.0642, r_hip_yaw: -0.079, r_hip_roll: 0.1912, r_hip_pitch: 0.8579, r_knee: 0.6069, r_ankle_pitch: 0.1972,
    r_ankle_roll: -0.0819}
- beat: 5.625
  pose: {head_pan: -0.0673, head_tilt: -0.1229, l_shoulder_pitch: 1.2591, l_shoulder_roll: 0.4616, l_elbow: 1.5859, r_shoulder_pitch: 1.6513, r_shoulder_roll: -0.2249, r_elbow: 2.0129, l_hip_yaw: -0.1075,
    l_hip_roll: 0.2178, l_hip_pitch: 0.9829, l_knee: 0.4524, l_ankle_pitch: -0.0875, l_ankle_roll: -0.0811, r_hip_yaw: -0.101, r_hip_roll: 0.2311, r_hip_pitch: 0.8372, r_knee: 0.5952, r_ankle_pitch: 0.2025,
    r_ankle_roll: -0.0958}
- beat: 5.75
  pose: {head_pan: -0.0686, head_tilt: -0.1251, l_shoulder_pitch: 1.2329, l_shoulder_roll: 0.4713, l_elbow: 1.5944, r_shoulder_pitch: 1.6468, r_shoulder_roll: -0.2312, r_elbow: 2.0166, l_hip_yaw: -0.1194,
    l_hip_roll: 0.2505, l_hip_pitch: 0.9875, l_knee: 0.4599, l_ankle_pitch: -0.0855, l_ankle_roll: -0.0941, r_hip_yaw: -0.114, r_hip_roll: 0.2614, r_hip_pitch: 0.8229, r_knee: 0.5832, r_ankle_pitch: 0.2037,
    r_ankle_roll: -0.1062}
- beat: 5.875
  pose: {head_pan: -0.0693, head_tilt: -0.128, l_shoulder_pitch: 1.2142, l_shoulder_roll: 0.4793, l_elbow: 1.5949, r_shoulder_pitch: 1.6449, r_shoulder_roll: -0.236, r_elbow: 2.0203, l_hip_yaw: -0.1257,
    l_hip_roll: 0.2735, l_hip_pitch: 0.9929, l_knee: 0.4647, l_ankle_pitch: -0.0848, l_ankle_roll: -0.1033, r_hip_yaw: -0.1212, r_hip_roll: 0.2826, r_hip_pitch: 0.8152, r_knee: 0.5736, r_ankle_pitch: 0.2029,
    r_ankle_roll: -0.1134}
- beat: 6
  pose: {head_pan: -0.0695, head_tilt: -0.1299, l_shoulder_pitch: 1.2012, l_shoulder_roll: 0.4883, l_elbow: 1.5889, r_shoulder_pitch: 1.6462, r_shoulder_roll: -0.2391, r_elbow: 2.0237, l_hip_yaw: -0.1267,
    l_hip_roll: 0.2858, l_hip_pitch: 0.9982, l_knee: 0.4667, l_ankle_pitch: -0.0853, l_ankle_roll: -0.1082, r_hip_yaw: -0.1226, r_hip_roll: 0.2939, r_hip_pitch: 0.8139, r_knee: 0.5673, r_ankle_pitch: 0.2008,
    r_ankle_roll: -0.1173}
- beat: 6.125
  pose: {head_pan: -0.0694, head_tilt: -0.1309, l_shoulder_pitch: 1.1925, l_shoulder_roll: 0.4963, l_elbow: 1.5813, r_shoulder_pitch: 1.6487, r_shoulder_roll: -0.2404, r_elbow: 2.0258, l_hip_yaw: -0.1234,
    l_hip_roll: 0.2899, l_hip_pitch: 1.0026, l_knee: 0.4678, l_ankle_pitch: -0.0857, l_ankle_roll: -0.1099, r_hip_yaw: -0.1194, r_hip_roll: 0.2979, r_hip_pitch: 0.8155, r_knee: 0.5627, r_ankle_pitch: 0.1975,
    r_ankle_roll: -0.1188}
- beat: 6.25
  pose: {head_pan: -0.0689, head_tilt: -0.1312, l_shoulder_pitch: 1.1869, l_shoulder_roll: 0.501, l_elbow: 1.5758, r_shoulder_pitch: 1.6511, r_shoulder_roll: -0.2399, r_elbow: 2.027, l_hip_yaw: -0.1154,
    l_hip_roll: 0.2841, l_hip_pitch: 1.0045, l_knee: 0.4688, l_ankle_pitch: -0.0848, l_ankle_roll: -0.1075, r_hip_yaw: -0.111, r_hip_roll: 0.2928, r_hip_pitch: 0.8187, r_knee: 0.5599, r_ankle_pitch: 0.1933,
    r_ankle_roll: -0.1171}
- beat: 6.375
  pose: {head_pan: -0.0685, head_tilt: -0.1316, l_shoulder_pitch: 1.1843, l_shoulder_roll: 0.5041, l_elbow: 1.572, r_shoulder_pitch: 1.6531, r_shoulder_roll: -0.2393, r_elbow: 2.0287, l_hip_yaw: -0.1046,
    l_hip_roll: 0.2708, l_hip_pitch: 1.0035, l_knee: 0.4701, l_ankle_pitch: -0.0824, l_ankle_roll: -0.102, r_hip_yaw: -0.0996, r_hip_roll: 0.2808, r_hip_pitch: 0.8218, r_knee: 0.5586, r_ankle_pitch: 0.1891,
    r_ankle_roll: -0.1131}
- beat: 6.5
  pose: {head_pan: -0.0683, head_tilt: -0.1323, l_shoulder_pitch: 1.1869, l_shoulder_roll: 0.5049, l_elbow: 1.568, r_shoulder_pitch: 1.6542, r_shoulder_roll: -0.2407, r_elbow: 2.0301, l_hip_yaw: -0.0927,
    l_hip_roll: 0.2511, l_hip_pitch: 0.9989, l_knee: 0.4717, l_ankle_pitch: -0.0786, l_ankle_roll: -0.094, r_hip_yaw: -0.0869, r_hip_roll: 0.2628, r_hip_pitch: 0.8239, r_knee: 0.5597, r_ankle_pitch: 0.1859,
    r_ankle_roll: -0.1069}
- beat: 6.625
  pose: {head_pan: -0.0679, head_tilt: -0.1335, l_shoulder_pitch: 1.1926, l_shoulder_roll: 0.5031, l_elbow: 1.5652, r_shoulder_pitch: 1.6538, r_shoulder_roll: -0.2429, r_elbow: 2.0295, l_hip_yaw: -0.0809,
    l_hip_roll: 0.2293, l_hip_pitch: 0.9925, l_knee: 0.473, l_ankle_pitch: -0.0743, l_ankle_roll: -0.0851, r_hip_yaw: -0.0743, r_hip_roll: 0.2427, r_hip_pitch: 0.8254, r_knee: 0.5622, r_ankle_pitch: 0.1836,
    r_ankle_roll: -0.1}
- beat: 6.75
  pose: {head_pan: -0.0676, head_tilt: -0.1357, l_shoulder_pitch: 1.2004, l_shoulder_roll: 0.4997, l_elbow: 1.5664, r_shoulder_pitch: 1.6509, r_shoulder_roll: -0.2435, r_elbow: 2.0272, l_hip_yaw: -0.0691,
    l_hip_roll: 0.2095, l_hip_pitch: 0.9869, l_knee: 0.4747, l_ankle_pitch: -0.07, l_ankle_roll: -0.077, r_hip_yaw: -0.0619, r_hip_roll: 0.2244, r_hip_pitch: 0.8265, r_knee: 0.5638, r_ankle_pitch: 0.181,
    r_ankle_roll: -0.0935}
- beat: 6.875
  pose: {head_pan: -0.0676, head_tilt: -0.1388, l_shoulder_pitch: 1.2088, l_shoulder_roll: 0.4961, l_elbow: 1.5709, r_shoulder_pitch: 1.6466, r_shoulder_roll: -0.2421, r_elbow: 2.0252, l_hip_yaw: -0.0573,
    l_hip_roll: 0.1934, l_hip_pitch: 0.9835, l_knee: 0.4767, l_ankle_pitch: -0.0662, l_ankle_roll: -0.0704, r_hip_yaw: -0.0496, r_hip_roll: 0.2095, r_hip_pitch: 0.8282, r_knee: 0.5634, r_ankle_pitch: 0.1774,
    r_ankle_roll: -0.0882}
- beat: 7
  pose: {head_pan: -0.0677, head_tilt: -0.1413, l_shoulder_pitch: 1.216, l_shoulder_roll: 0.4938, l_elbow: 1.5748, r_shoulder_pitch: 1.6451, r_shoulder_roll: -0.2393, r_elbow: 2.0236, l_hip_yaw: -0.0464,
    l_hip_roll: 0.1796, l_hip_pitch: 0.983, l_knee: 0.4768, l_ankle_pitch: -0.0646, l_ankle_roll: -0.0649, r_hip_yaw: -0.0382, r_hip_roll: 0.1966, r_hip_pitch: 0.8328, r_knee: 0.563, r_ankle_pitch: 0.1732,
    r_ankle_roll: -0.0836}
- beat: 7.125
  pose: {head_pan: -0.0669, head_tilt: -0.1416, l_shoulder_pitch: 1.2217, l_shoulder_roll: 0.494, l_elbow: 1.5749, r_shoulder_pitch: 1.6472, r_shoulder_roll: -0.2346, r_elbow: 2.021, l_hip_yaw: -0.0373,
    l_hip_roll: 0.1654, l_hip_pitch: 0.9843, l_knee: 0.4731, l_ankle_pitch: -0.0663, l_ankle_roll: -0.0593, r_hip_yaw: -0.0287, r_hip_roll: 0.1831, r_hip_pitch: 0.842, r_knee: 0.565, r_ankle_pitch: 0.1694,
    r_ankle_roll: -0.0789}
- beat: 7.25
  pose: {head_pan: -0.0656, head_tilt: -0.1399, l_shoulder_pitch: 1.2252, l_shoulder_roll: 0.4949, l_elbow: 1.5709, r_shoulder_pitch: 1.648, r_shoulder_roll: -0.2277, r_elbow: 2.0163, l_hip_yaw: -0.0305,
    l_hip_roll: 0.1493, l_hip_pitch: 0.9858, l_knee: 0.466, l_ankle_pitch: -0.0703, l_ankle_roll: -0.0531, r_hip_yaw: -0.0215, r_hip_roll: 0.1678, r_hip_pitch: 0.8545, r_knee: 0.5707, r_ankle_pitch: 0.1671,
    r_ankle_roll: -0.0737}
- beat: 7.375
  pose: {head_pan: -0.0647, head_tilt: -0.1378, l_shoulder_pitch: 1.2242, l_shoulder_roll: 0.4936, l_elbow: 1.566, r_shoulder_pitch: 1.6439, r_shoulder_roll: -0.2199, r_elbow: 2.0105, l_hip_yaw: -0.0249,
    l_hip_roll: 0.1316, l_hip_pitch: 0.9859, l_knee: 0.4583, l_ankle_pitch: -0.0743, l_ankle_roll: -0.0464, r_hip_yaw: -0.0154, r_hip_roll: 0.1508, r_hip_pitch: 0.8669, r_knee: 0.5783, r_ankle_pitch: 0.166,
    r_ankle_roll: -0.0678}
- beat: 7.5
  pose: {head_pan: -0.0647, head_tilt: -0.1362, l_shoulder_pitch: 1.218, l_shoulder_roll: 0.4889, l_elbow: 1.5629, r_shoulder_pitch: 1.6352, r_shoulder_roll: -0.2153, r_elbow: 2.0073, l_hip_yaw: -0.0191,
    l_hip_roll: 0.1134, l_hip_pitch: 0.9843, l_knee: 0.4523, l_ankle_pitch: -0.0766, l_ankle_roll: -0.0393, r_hip_yaw: -0.0093, r_hip_roll: 0.1333, r_hip_pitch: 0.8769, r_knee: 0.5856, r_ankle_pitch: 0.1655,
    r_ankle_roll: -0.0615}
- beat: 7.625
  pose: {head_pan: -0.0654, head_tilt: -0.1348, l_shoulder_pitch: 1.2106, l_shoulder_roll: 0.4813, l_elbow: 1.5609, r_shoulder_pitch: 1.6255, r_shoulder_roll: -0.217, r_elbow: 2.0075, l_hip_yaw: -0.0132,
    l_hip_roll: 0.0972, l_hip_pitch: 0.9818, l_knee: 0.4487, l_ankle_pitch: -0.0769, l_ankle_roll: -0.0329, r_hip_yaw: -0.0031, r_hip_roll: 0.1176, r_hip_pitch: 0.8833, r_knee: 0.5911, r_ankle_pitch: 0.165,
    r_ankle_roll: -0.0557}
- beat: 7.75
  pose: {head_pan: -0.0663, head_tilt: -0.1332, l_shoulder_pitch: 1.2067, l_shoulder_roll: 0.4727, l_elbow: 1.5579, r_shoulder_pitch: 1.6189, r_shoulder_roll: -0.2228, r_elbow: 2.0077, l_hip_yaw: -0.008,
    l_hip_roll: 0.0848, l_hip_pitch: 0.9788, l_knee: 0.4473, l_ankle_pitch: -0.0759, l_ankle_roll: -0.0279, r_hip_yaw: 0.0023, r_hip_roll: 0.1056, r_hip_pitch: 0.8864, r_knee: 0.5944, r_ankle_pitch: 0.1647,
    r_ankle_roll: -0.0511}
- beat: 7.875
  pose: {head_pan: -0.0669, head_tilt: -0.1313, l_shoulder_pitch: 1.2055, l_shoulder_roll: 0.4649, l_elbow: 1.5548, r_shoulder_pitch: 1.6178, r_shoulder_roll: -0.2284, r_elbow: 2.006, l_hip_yaw: -0.0037,
    l_hip_roll: 0.0763, l_hip_pitch: 0.9746, l_knee: 0.4484, l_ankle_pitch: -0.0731, l_ankle_roll: -0.0244, r_hip_yaw: 0.0066, r_hip_roll: 0.0973, r_hip_pitch: 0.8851, r_knee: 0.5959, r_ankle_pitch: 0.1649,
    r_ankle_roll: -0.0478}
- beat: 8
  pose: {head_pan: -0.0674, head_tilt: -0.1296, l_shoulder_pitch: 1.2026, l_shoulder_roll: 0.4597, l_elbow: 1.5534, r_shoulder_pitch: 1.6209, r_shoulder_roll: -0.2306, r_elbow: 2.005, l_hip_yaw: 0.0001,
    l_hip_roll: 0.0699, l_hip_pitch: 0.9678, l_knee: 0.4519, l_ankle_pitch: -0.068, l_ankle_roll: -0.0218, r_hip_yaw: 0.0104, r_hip_roll: 0.0911, r_hip_pitch: 0.8789, r_knee: 0.5963, r_ankle_pitch: 0.1662,
    r_ankle_roll: -0.0454}
- beat: 8.125
  pose: {head_pan: -0.068, head_tilt: -0.1283, l_shoulder_pitch: 1.1966, l_shoulder_roll: 0.4586, l_elbow: 1.554, r_shoulder_pitch: 1.6252, r_shoulder_roll: -0.2288, r_elbow: 2.0075, l_hip_yaw: 0.0043,
    l_hip_roll: 0.064, l_hip_pitch: 0.9576, l_knee: 0.4578, l_ankle_pitch: -0.0601, l_ankle_roll: -0.0195, r_hip_yaw: 0.0144, r_hip_roll: 0.0854, r_hip_pitch: 0.8679, r_knee: 0.5963, r_ankle_pitch: 0.1688,
    r_ankle_roll: -0.0432}
- beat: 8.25
  pose: {head_pan: -0.0689, head_tilt: -0.1281, l_shoulder_pitch: 1.1904, l_shoulder_roll: 0.4605, l_elbow: 1.5539, r_shoulder_pitch: 1.6279, r_shoulder_roll: -0.2253, r_elbow: 2.0122, l_hip_yaw: 0.009,
    l_hip_roll: 0.0572, l_hip_pitch: 0.9452, l_knee: 0.4645, l_ankle_pitch: -0.0509, l_ankle_roll: -0.0169, r_hip_yaw: 0.0189, r_hip_roll: 0.0788, r_hip_pitch: 0.855, r_knee: 0.5968, r_ankle_pitch: 0.1723,
    r_ankle_roll: -0.0407}
- beat: 8.375
  pose: {head_pan: -0.0702, head_tilt: -0.1296, l_shoulder_pitch: 1.1878, l_shoulder_roll: 0.4636, l_elbow: 1.5502, r_shoulder_pitch: 1.6283, r_shoulder_roll: -0.2216, r_elbow: 2.0163, l_hip_yaw: 0.0139,
    l_hip_roll: 0.0485, l_hip_pitch: 0.9315, l_knee: 0.4705, l_ankle_pitch: -0.0417, l_ankle_roll: -0.0137, r_hip_yaw: 0.0237, r_hip_roll: 0.0703, r_hip_pitch: 0.8422, r_knee: 0.599, r_ankle_pitch: 0.1767,
    r_ankle_roll: -0.0375}
- beat: 8.5
  pose: {head_pan: -0.0717, head_tilt: -0.1314, l_shoulder_pitch: 1.1882, l_shoulder_roll: 0.4645, l_elbow: 1.5458, r_shoulder_pitch: 1.6279, r_shoulder_roll: -0.2184, r_elbow: 2.0195, l_hip_yaw: 0.0183,
    l_hip_roll: 0.0378, l_hip_pitch: 0.9187, l_knee: 0.4743, l_ankle_pitch: -0.0342, l_ankle_roll: -0.0097, r_hip_yaw: 0.0279, r_hip_roll: 0.0599, r_hip_pitch: 0.8326, r_knee: 0.6032, r_ankle_pitch: 0.1813,
    r_ankle_roll: -0.0337}
- beat: 8.625
  pose: {head_pan: -0.0734, head_tilt: -0.1314, l_shoulder_pitch: 1.189, l_shoulder_roll: 0.4597, l_elbow: 1.5453, r_shoulder_pitch: 1.6262, r_shoulder_roll: -0.2171, r_elbow: 2.0245, l_hip_yaw: 0.0215,
    l_hip_roll: 0.0258, l_hip_pitch: 0.91, l_knee: 0.4738, l_ankle_pitch: -0.0308, l_ankle_roll: -0.0051, r_hip_yaw: 0.0311, r_hip_roll: 0.048, r_hip_pitch: 0.8301, r_knee: 0.6094, r_ankle_pitch: 0.185,
    r_ankle_roll: -0.0293}
- beat: 8.75
  pose: {head_pan: -0.0749, head_tilt: -0.13, l_shoulder_pitch: 1.1885, l_shoulder_roll: 0.451, l_elbow: 1.5475, r_shoulder_pitch: 1.623, r_shoulder_roll: -0.2182, r_elbow: 2.0311, l_hip_yaw: 0.0235, l_hip_roll: 0.014,
    l_hip_pitch: 0.9057, l_knee: 0.4702, l_ankle_pitch: -0.031, l_ankle_roll: -0.0006, r_hip_yaw: 0.033, r_hip_roll: 0.0362, r_hip_pitch: 0.8336, r_knee: 0.6162, r_ankle_pitch: 0.1874, r_ankle_roll: -0.0248}
- beat: 8.875
  pose: {head_pan: -0.0756, head_tilt: -0.1283, l_shoulder_pitch: 1.1866, l_shoulder_roll: 0.4438, l_elbow: 1.549, r_shoulder_pitch: 1.6206, r_shoulder_roll: -0.2199, r_elbow: 2.0356, l_hip_yaw: 0.0251,
    l_hip_roll: 0.0032, l_hip_pitch: 0.9063, l_knee: 0.4645, l_ankle_pitch: -0.0341, l_ankle_roll: 0.0035, r_hip_yaw: 0.0347, r_hip_roll: 0.0255, r_hip_pitch: 0.8423, r_knee: 0.6223, r_ankle_pitch: 0.1878,
    r_ankle_roll: -0.0208}
- beat: 9
  pose: {head_pan: -0.076, head_tilt: -0.1276, l_shoulder_pitch: 1.1838, l_shoulder_roll: 0.4409, l_elbow: 1.5485, r_shoulder_pitch: 1.6185, r_shoulder_roll: -0.2208, r_elbow: 2.0365, l_hip_yaw: 0.0277,
    l_hip_roll: -0.0047, l_hip_pitch: 0.9103, l_knee: 0.4594, l_ankle_pitch: -0.0381, l_ankle_roll: 0.0065, r_hip_yaw: 0.0375, r_hip_roll: 0.0175, r_hip_pitch: 0.8524, r_knee: 0.6254, r_ankle_pitch: 0.1858,
    r_ankle_roll: -0.0178}
- beat: 9.125
  pose: {head_pan: -0.0768, head_tilt: -0.1282, l_shoulder_pitch: 1.1827, l_shoulder_roll: 0.4404, l_elbow: 1.5457, r_shoulder_pitch: 1.6138, r_shoulder_roll: -0.2228, r_elbow: 2.0347, l_hip_yaw: 0.0309,
    l_hip_roll: -0.0056, l_hip_pitch: 0.9175, l_knee: 0.4572, l_ankle_pitch: -0.0415, l_ankle_roll: 0.0069, r_hip_yaw: 0.0408, r_hip_roll: 0.0165, r_hip_pitch: 0.8605, r_knee: 0.6227, r_ankle_pitch: 0.181,
    r_ankle_roll: -0.0173}
- beat: 9.25
  pose: {head_pan: -0.0778, head_tilt: -0.129, l_shoulder_pitch: 1.1842, l_shoulder_roll: 0.4394, l_elbow: 1.5421, r_shoulder_pitch: 1.6081, r_shoulder_roll: -0.2275, r_elbow: 2.0319, l_hip_yaw: 0.0322,
    l_hip_roll: 0.0003, l_hip_pitch: 0.926, l_knee: 0.457, l_ankle_pitch: -0.0445, l_ankle_roll: 0.0048, r_hip_yaw: 0.0421, r_hip_roll: 0.0224, r_hip_pitch: 0.8656, r_knee: 0.6167, r_ankle_pitch: 0.1757,
    r_ankle_roll: -0.0194}
- beat: 9.375
  pose: {head_pan: -0.078, head_tilt: -0.1285, l_shoulder_pitch: 1.1863, l_shoulder_roll: 0.4382, l_elbow: 1.5424, r_shoulder_pitch: 1.6084, r_shoulder_roll: -0.2334, r_elbow: 2.0292, l_hip_yaw: 0.0295,
    l_hip_roll: 0.0091, l_hip_pitch: 0.9341, l_knee: 0.4561, l_ankle_pitch: -0.0485, l_ankle_roll: 0.0016, r_hip_yaw: 0.0395, r_hip_roll: 0.0311, r_hip_pitch: 0.8697, r_knee: 0.6122, r_ankle_pitch: 0.1722,
    r_ankle_roll: -0.0226}
- beat: 9.5
  pose: {head_pan: -0.0774, head_tilt: -0.1276, l_shoulder_pitch: 1.1875, l_shoulder_roll: 0.438, l_elbow: 1.5489, r_shoulder_pitch: 1.6138, r_shoulder_roll: -0.2371, r_elbow: 2.0269, l_hip_yaw: 0.0243,
    l_hip_roll: 0.0175, l_hip_pitch: 0.9418, l_knee: 0.4534, l_ankle_pitch: -0.0536, l_ankle_roll: -0.0015, r_hip_yaw: 0.0346, r_hip_roll: 0.0395, r_hip_pitch: 0.8749, r_knee: 0.6103, r_ankle_pitch: 0.1704,
    r_ankle_roll: -0.0257}
- beat: 9.625
  pose: {head_pan: -0.0764, head_tilt: -0.1282, l_shoulder_pitch: 1.1888, l_shoulder_roll: 0.4397, l_elbow: 1.5583, r_shoulder_pitch: 1.6172, r_shoulder_roll: -0.2371, r_elbow: 2.0243, l_hip_yaw: 0.0193,
    l_hip_roll: 0.0248, l_hip_pitch: 0.9491, l_knee: 0.4504, l_ankle_pitch: -0.0588, l_ankle_roll: -0.0043, r_hip_yaw: 0.0296, r_hip_roll: 0.0467, r_hip_pitch: 0.8806, r_knee: 0.6094, r_ankle_pitch: 0.1691,
    r_ankle_roll: -0.0285}
- beat: 9.75
  pose: {head_pan: -0.0747, head_tilt: -0.131, l_shoulder_pitch: 1.1917, l_shoulder_roll: 0.4434, l_elbow: 1.5664, r_shoulder_pitch: 1.6163, r_shoulder_roll: -0.2348, r_elbow: 2.0207, l_hip_yaw: 0.0157,
    l_hip_roll: 0.0311, l_hip_pitch: 0.9553, l_knee: 0.448, l_ankle_pitch: -0.063, l_ankle_roll: -0.0067, r_hip_yaw: 0.0261, r_hip_roll: 0.053, r_hip_pitch: 0.8854, r_knee: 0.6083, r_ankle_pitch: 0.1676,
    r_ankle_roll: -0.0309}
- beat: 9.875
  pose: {head_pan: -0.0729, head_tilt: -0.1341, l_shoulder_pitch: 1.1956, l_shoulder_roll: 0.4491, l_elbow: 1.5725, r_shoulder_pitch: 1.6148, r_shoulder_roll: -0.2323, r_elbow: 2.0162, l_hip_yaw: 0.014,
    l_hip_roll: 0.0358, l_hip_pitch: 0.9604, l_knee: 0.4465, l_ankle_pitch: -0.066, l_ankle_roll: -0.0086, r_hip_yaw: 0.0244, r_hip_roll: 0.0576, r_hip_pitch: 0.8891, r_knee: 0.6066, r_ankle_pitch: 0.1658,
    r_ankle_roll: -0.0327}
- beat: 10
  pose: {head_pan: -0.072, head_tilt: -0.1359, l_shoulder_pitch: 1.1993, l_shoulder_roll: 0.4561, l_elbow: 1.5766, r_shoulder_pitch: 1.6157, r_shoulder_roll: -0.2315, r_elbow: 2.0125, l_hip_yaw: 0.0143,
    l_hip_roll: 0.0384, l_hip_pitch: 0.9643, l_knee: 0.4458, l_ankle_pitch: -0.0678, l_ankle_roll: -0.0096, r_hip_yaw: 0.0248, r_hip_roll: 0.0601, r_hip_pitch: 0.892, r_knee: 0.6046, r_ankle_pitch: 0.1638,
    r_ankle_roll: -0.0337}
- beat: 10.125
  pose: {head_pan: -0.0719, head_tilt: -0.1365, l_shoulder_pitch: 1.2002, l_shoulder_roll: 0.4628, l_elbow: 1.5779, r_shoulder_pitch: 1.6183, r_shoulder_roll: -0.2333, r_elbow: 2.0095, l_hip_yaw: 0.0156,
    l_hip_roll: 0.0379, l_hip_pitch: 0.9656, l_knee: 0.4455, l_ankle_pitch: -0.0683, l_ankle_roll: -0.0095, r_hip_yaw: 0.0261, r_hip_roll: 0.0596, r_hip_pitch: 0.8935, r_knee: 0.6037, r_ankle_pitch: 0.1626,
    r_ankle_roll: -0.0336}
- beat: 10.25
  pose: {head_pan: -0.0715, head_tilt: -0.1361, l_shoulder_pitch: 1.1922, l_shoulder_roll: 0.4688, l_elbow: 1.577, r_shoulder_pitch: 1.6222, r_shoulder_roll: -0.2367, r_elbow: 2.0058, l_hip_yaw: 0.0165,
    l_hip_roll: 0.0325, l_hip_pitch: 0.9613, l_knee: 0.4455, l_ankle_pitch: -0.0665, l_ankle_roll: -0.0075, r_hip_yaw: 0.027, r_hip_roll: 0.0542, r_hip_pitch: 0.8919, r_knee: 0.6067, r_ankle_pitch: 0.1646,
    r_ankle_roll: -0.0317}
- beat: 10.375
  pose: {head_pan: -0.0699, head_tilt: -0.1347, l_shoulder_pitch: 1.1738, l_shoulder_roll: 0.4761, l_elbow: 1.5769, r_shoulder_pitch: 1.6271, r_shoulder_roll: -0.2392, r_elbow: 2.0019, l_hip_yaw: 0.0172,
    l_hip_roll: 0.0224, l_hip_pitch: 0.9516, l_knee: 0.4456, l_ankle_pitch: -0.0626, l_ankle_roll: -0.0038, r_hip_yaw: 0.0276, r_hip_roll: 0.0443, r_hip_pitch: 0.8874, r_knee: 0.6135, r_ankle_pitch: 0.1698,
    r_ankle_roll: -0.0281}
- beat: 10.5
  pose: {head_pan: -0.0681, head_tilt: -0.1332, l_shoulder_pitch: 1.1513, l_shoulder_roll: 0.4873, l_elbow: 1.5787, r_shoulder_pitch: 1.6295, r_shoulder_roll: -0.2376, r_elbow: 1.9997, l_hip_yaw: 0.0189,
    l_hip_roll: 0.0112, l_hip_pitch: 0.9398, l_knee: 0.4469, l_ankle_pitch: -0.0571, l_ankle_roll: 0.0002, r_hip_yaw: 0.0292, r_hip_roll: 0.0332, r_hip_pitch: 0.8808, r_knee: 0.6204, r_ankle_pitch: 0.1757,
    r_ankle_roll: -0.0241}
- beat: 10.625
  pose: {head_pan: -0.0664, head_tilt: -0.133, l_shoulder_pitch: 1.1339, l_shoulder_roll: 0.4993, l_elbow: 1.5794, r_shoulder_pitch: 1.627, r_shoulder_roll: -0.2324, r_elbow: 1.9976, l_hip_yaw: 0.0216,
    l_hip_roll: 0.0029, l_hip_pitch: 0.9302, l_knee: 0.4491, l_ankle_pitch: -0.0517, l_ankle_roll: 0.0031, r_hip_yaw: 0.0318, r_hip_roll: 0.025, r_hip_pitch: 0.8743, r_knee: 0.6245, r_ankle_pitch: 0.1798,
    r_ankle_roll: -0.0213}
- beat: 10.75
  pose: {head_pan: -0.0641, head_tilt: -0.1325, l_shoulder_pitch: 1.1213, l_shoulder_roll: 0.5063, l_elbow: 1.5782, r_shoulder_pitch: 1.6235, r_shoulder_roll: -0.2285, r_elbow: 1.9946, l_hip_yaw: 0.0232,
    l_hip_roll: -0.0022, l_hip_pitch: 0.9238, l_knee: 0.4505, l_ankle_pitch: -0.0483, l_ankle_roll: 0.0048, r_hip_yaw: 0.0332, r_hip_roll: 0.02, r_hip_pitch: 0.8698, r_knee: 0.6273, r_ankle_pitch: 0.1826,
    r_ankle_roll: -0.0195}
- beat: 10.875
  pose: {head_pan: -0.0621, head_tilt: -0.1315, l_shoulder_pitch: 1.1101, l_shoulder_roll: 0.5091, l_elbow: 1.5776, r_shoulder_pitch: 1.6237, r_shoulder_roll: -0.2299, r_elbow: 1.9925, l_hip_yaw: 0.0234,
    l_hip_roll: -0.0052, l_hip_pitch: 0.9197, l_knee: 0.4512, l_ankle_pitch: -0.0463, l_ankle_roll: 0.0059, r_hip_yaw: 0.0334, r_hip_roll: 0.017, r_hip_pitch: 0.8669, r_knee: 0.6295, r_ankle_pitch: 0.1848,
    r_ankle_roll: -0.0185}
- beat: 11
  pose: {head_pan: -0.0615, head_tilt: -0.1311, l_shoulder_pitch: 1.1014, l_shoulder_roll: 0.5105, l_elbow: 1.5784, r_shoulder_pitch: 1.6245, r_shoulder_roll: -0.2358, r_elbow: 1.9923, l_hip_yaw: 0.0242,
    l_hip_roll: -0.004, l_hip_pitch: 0.9182, l_knee: 0.4533, l_ankle_pitch: -0.0443, l_ankle_roll: 0.0055, r_hip_yaw: 0.0342, r_hip_roll: 0.0182, r_hip_pitch: 0.8637, r_knee: 0.6279, r_ankle_pitch: 0.1849,
    r_ankle_roll: -0.0188}
- beat: 11.125
  pose: {head_pan: -0.0624, head_tilt: -0.1321, l_shoulder_pitch: 1.0956, l_shoulder_roll: 0.5117, l_elbow: 1.5808, r_shoulder_pitch: 1.6213, r_shoulder_roll: -0.2435, r_elbow: 1.9946, l_hip_yaw: 0.0271,
    l_hip_roll: 0.0018, l_hip_pitch: 0.9187, l_knee: 0.4585, l_ankle_pitch: -0.041, l_ankle_roll: 0.0035, r_hip_yaw: 0.037, r_hip_roll: 0.024, r_hip_pitch: 0.858, r_knee: 0.6211, r_ankle_pitch: 0.1824,
    r_ankle_roll: -0.0208}
- beat: 11.25
  pose: {head_pan: -0.0654, head_tilt: -0.1347, l_shoulder_pitch: 1.0927, l_shoulder_roll: 0.5172, l_elbow: 1.5858, r_shoulder_pitch: 1.6093, r_shoulder_roll: -0.2498, r_elbow: 1.9989, l_hip_yaw: 0.0344,
    l_hip_roll: 0.015, l_hip_pitch: 0.9219, l_knee: 0.4701, l_ankle_pitch: -0.0343, l_ankle_roll: -0.0012, r_hip_yaw: 0.0442, r_hip_roll: 0.037, r_hip_pitch: 0.8475, r_knee: 0.6056, r_ankle_pitch: 0.1758,
    r_ankle_roll: -0.0253}
- beat: 11.375
  pose: {head_pan: -0.0705, head_tilt: -0.138, l_shoulder_pitch: 1.0928, l_shoulder_roll: 0.5342, l_elbow: 1.5924, r_shoulder_pitch: 1.586, r_shoulder_roll: -0.2491, r_elbow: 2.002, l_hip_yaw: 0.0479, l_hip_roll: 0.0355,
    l_hip_pitch: 0.9283, l_knee: 0.49, l_ankle_pitch: -0.0229, l_ankle_roll: -0.0088, r_hip_yaw: 0.0574, r_hip_roll: 0.057, r_hip_pitch: 0.8321, r_knee: 0.5808, r_ankle_pitch: 0.1645, r_ankle_roll: -0.0323}
- beat: 11.5
  pose: {head_pan: -0.0758, head_tilt: -0.1384, l_shoulder_pitch: 1.0999, l_shoulder_roll: 0.5649, l_elbow: 1.5961, r_shoulder_pitch: 1.5543, r_shoulder_roll: -0.2395, r_elbow: 2.0047, l_hip_yaw: 0.0665,
    l_hip_roll: 0.0594, l_hip_pitch: 0.938, l_knee: 0.5157, l_ankle_pitch: -0.0085, l_ankle_roll: -0.018, r_hip_yaw: 0.0757, r_hip_roll: 0.0801, r_hip_pitch: 0.8156, r_knee: 0.5512, r_ankle_pitch: 0.15,
    r_ankle_roll: -0.0407}
- beat: 11.625
  pose: {head_pan: -0.0789, head_tilt: -0.133, l_shoulder_pitch: 1.1146, l_shoulder_roll: 0.5952, l_elbow: 1.5941, r_shoulder_pitch: 1.529, r_shoulder_roll: -0.2306, r_elbow: 2.0114, l_hip_yaw: 0.0826,
    l_hip_roll: 0.0772, l_hip_pitch: 0.9481, l_knee: 0.5361, l_ankle_pitch: 0.0023, l_ankle_roll: -0.025, r_hip_yaw: 0.0914, r_hip_roll: 0.0972, r_hip_pitch: 0.8055, r_knee: 0.5282, r_ankle_pitch: 0.1376,
    r_ankle_roll: -0.0469}
- beat: 11.75
  pose: {head_pan: -0.079, head_tilt: -0.1228, l_shoulder_pitch: 1.1273, l_shoulder_roll: 0.6126, l_elbow: 1.5914, r_shoulder_pitch: 1.5221, r_shoulder_roll: -0.2262, r_elbow: 2.0197, l_hip_yaw: 0.0912,
    l_hip_roll: 0.0826, l_hip_pitch: 0.9553, l_knee: 0.5433, l_ankle_pitch: 0.0053, l_ankle_roll: -0.0273, r_hip_yaw: 0.1, r_hip_roll: 0.1023, r_hip_pitch: 0.8057, r_knee: 0.5181, r_ankle_pitch: 0.1305,
    r_ankle_roll: -0.0488}
- beat: 11.875
  pose: {head_pan: -0.0777, head_tilt: -0.113, l_shoulder_pitch: 1.1309, l_shoulder_roll: 0.6159, l_elbow: 1.5927, r_shoulder_pitch: 1.5273, r_shoulder_roll: -0.222, r_elbow: 2.0243, l_hip_yaw: 0.0943,
    l_hip_roll: 0.0781, l_hip_pitch: 0.9589, l_knee: 0.5401, l_ankle_pitch: 0.0026, l_ankle_roll: -0.0257, r_hip_yaw: 0.1032, r_hip_roll: 0.0977, r_hip_pitch: 0.8122, r_knee: 0.5176, r_ankle_pitch: 0.1276,
    r_ankle_roll: -0.0473}
- beat: 12
  pose: {head_pan: -0.0759, head_tilt: -0.1073, l_shoulder_pitch: 1.1287, l_shoulder_roll: 0.6053, l_elbow: 1.5951, r_shoulder_pitch: 1.5357, r_shoulder_roll: -0.2182, r_elbow: 2.0259, l_hip_yaw: 0.0937,
    l_hip_roll: 0.068, l_hip_pitch: 0.9587, l_knee: 0.5316, l_ankle_pitch: -0.0025, l_ankle_roll: -0.0219, r_hip_yaw: 0.1027, r_hip_roll: 0.0879, r_hip_pitch: 0.8204, r_knee: 0.523, r_ankle_pitch: 0.128,
    r_ankle_roll: -0.0437}
- beat: 12.125
  pose: {head_pan: -0.0743, head_tilt: -0.1063, l_shoulder_pitch: 1.1264, l_shoulder_roll: 0.5823, l_elbow: 1.5959, r_shoulder_pitch: 1.5438, r_shoulder_roll: -0.2178, r_elbow: 2.0269, l_hip_yaw: 0.0899,
    l_hip_roll: 0.0564, l_hip_pitch: 0.9553, l_knee: 0.5211, l_ankle_pitch: -0.0081, l_ankle_roll: -0.0173, r_hip_yaw: 0.0991, r_hip_roll: 0.0766, r_hip_pitch: 0.8275, r_knee: 0.5321, r_ankle_pitch: 0.1312,
    r_ankle_roll: -0.0395}
- beat: 12.25
  pose: {head_pan: -0.0735, head_tilt: -0.1084, l_shoulder_pitch: 1.1255, l_shoulder_roll: 0.5526, l_elbow: 1.5962, r_shoulder_pitch: 1.5495, r_shoulder_roll: -0.2209, r_elbow: 2.0271, l_hip_yaw: 0.0842,
    l_hip_roll: 0.0471, l_hip_pitch: 0.9498, l_knee: 0.5124, l_ankle_pitch: -0.0122, l_ankle_roll: -0.0134, r_hip_yaw: 0.0936, r_hip_roll: 0.0676, r_hip_pitch: 0.8312, r_knee: 0.5417, r_ankle_pitch: 0.1362,
    r_ankle_roll: -0.036}
- beat: 12.375
  pose: {head_pan: -0.0737, head_tilt: -0.1122, l_shoulder_pitch: 1.1244, l_shoulder_roll: 0.5224, l_elbow: 1.5971, r_shoulder_pitch: 1.5532, r_shoulder_roll: -0.2255, r_elbow: 2.0245, l_hip_yaw: 0.0782,
    l_hip_roll: 0.0414, l_hip_pitch: 0.9427, l_knee: 0.5074, l_ankle_pitch: -0.0136, l_ankle_roll: -0.0109, r_hip_yaw: 0.0876, r_hip_roll: 0.0622, r_hip_pitch: 0.8301, r_knee: 0.5502, r_ankle_pitch: 0.1422,
    r_ankle_roll: -0.0337}
- beat: 12.5
  pose: {head_pan: -0.0739, head_tilt: -0.1174, l_shoulder_pitch: 1.121, l_shoulder_roll: 0.4973, l_elbow: 1.5974, r_shoulder_pitch: 1.5583, r_shoulder_roll: -0.2297, r_elbow: 2.0189, l_hip_yaw: 0.0729,
    l_hip_roll: 0.0378, l_hip_pitch: 0.9339, l_knee: 0.5055, l_ankle_pitch: -0.0125, l_ankle_roll: -0.0092, r_hip_yaw: 0.0822, r_hip_roll: 0.0588, r_hip_pitch: 0.825, r_knee: 0.5574, r_ankle_pitch: 0.1487,
    r_ankle_roll: -0.0322}
- beat: 12.625
  pose: {head_pan: -0.0732, head_tilt: -0.1237, l_shoulder_pitch: 1.1111, l_shoulder_roll: 0.4849, l_elbow: 1.597, r_shoulder_pitch: 1.5677, r_shoulder_roll: -0.2327, r_elbow: 2.0131, l_hip_yaw: 0.0692,
    l_hip_roll: 0.0339, l_hip_pitch: 0.9221, l_knee: 0.5063, l_ankle_pitch: -0.0084, l_ankle_roll: -0.0075, r_hip_yaw: 0.0784, r_hip_roll: 0.0552, r_hip_pitch: 0.816, r_knee: 0.5643, r_ankle_pitch: 0.1562,
    r_ankle_roll: -0.0307}
- beat: 12.75
  pose: {head_pan: -0.0715, head_tilt: -0.1294, l_shoulder_pitch: 1.0933, l_shoulder_roll: 0.4881, l_elbow: 1.5976, r_shoulder_pitch: 1.5838, r_shoulder_roll: -0.2329, r_elbow: 2.0097, l_hip_yaw: 0.0688,
    l_hip_roll: 0.0277, l_hip_pitch: 0.9087, l_knee: 0.5082, l_ankle_pitch: -0.0024, l_ankle_roll: -0.0053, r_hip_yaw: 0.0778, r_hip_roll: 0.0491, r_hip_pitch: 0.8059, r_knee: 0.5708, r_ankle_pitch: 0.1634,
    r_ankle_roll: -0.0285}
- beat: 12.875
  pose: {head_pan: -0.0699, head_tilt: -0.1328, l_shoulder_pitch: 1.0656, l_shoulder_roll: 0.5089, l_elbow: 1.6002, r_shoulder_pitch: 1.6118, r_shoulder_roll: -0.2262, r_elbow: 2.0064, l_hip_yaw: 0.0747,
    l_hip_roll: 0.0168, l_hip_pitch: 0.8961, l_knee: 0.5103, l_ankle_pitch: 0.0045, l_ankle_roll: -0.0016, r_hip_yaw: 0.0835, r_hip_roll: 0.0382, r_hip_pitch: 0.7983, r_knee: 0.5761, r_ankle_pitch: 0.1682,
    r_ankle_roll: -0.0248}
- beat: 13
  pose: {head_pan: -0.0694, head_tilt: -0.1337, l_shoulder_pitch: 1.0354, l_shoulder_roll: 0.535, l_elbow: 1.6024, r_shoulder_pitch: 1.6487, r_shoulder_roll: -0.2144, r_elbow: 2.0008, l_hip_yaw: 0.085,
    l_hip_roll: 0.0004, l_hip_pitch: 0.8854, l_knee: 0.5101, l_ankle_pitch: 0.0099, l_ankle_roll: 0.0039, r_hip_yaw: 0.0936, r_hip_roll: 0.0216, r_hip_pitch: 0.7962, r_knee: 0.5816, r_ankle_pitch: 0.1707,
    r_ankle_roll: -0.019}
- beat: 13.125
  pose: {head_pan: -0.0713, head_tilt: -0.1314, l_shoulder_pitch: 1.0138, l_shoulder_roll: 0.5506, l_elbow: 1.6023, r_shoulder_pitch: 1.686, r_shoulder_roll: -0.2059, r_elbow: 1.9964, l_hip_yaw: 0.0949,
    l_hip_roll: -0.0232, l_hip_pitch: 0.8784, l_knee: 0.5032, l_ankle_pitch: 0.0102, l_ankle_roll: 0.0122, r_hip_yaw: 0.1034, r_hip_roll: -0.0023, r_hip_pitch: 0.804, r_knee: 0.591, r_ankle_pitch: 0.1723,
    r_ankle_roll: -0.0103}
- beat: 13.25
  pose: {head_pan: -0.0745, head_tilt: -0.1278, l_shoulder_pitch: 1.0015, l_shoulder_roll: 0.5515, l_elbow: 1.6024, r_shoulder_pitch: 1.7153, r_shoulder_roll: -0.2059, r_elbow: 1.9955, l_hip_yaw: 0.1001,
    l_hip_roll: -0.0501, l_hip_pitch: 0.8752, l_knee: 0.4903, l_ankle_pitch: 0.005, l_ankle_roll: 0.0219, r_hip_yaw: 0.1085, r_hip_roll: -0.0297, r_hip_pitch: 0.82, r_knee: 0.6049, r_ankle_pitch: 0.1745,
    r_ankle_roll: -0.0002}
- beat: 13.375
  pose: {head_pan: -0.0763, head_tilt: -0.1254, l_shoulder_pitch: 0.9953, l_shoulder_roll: 0.544, l_elbow: 1.6043, r_shoulder_pitch: 1.7312, r_shoulder_roll: -0.2122, r_elbow: 1.9964, l_hip_yaw: 0.0987,
    l_hip_roll: -0.0758, l_hip_pitch: 0.8751, l_knee: 0.4742, l_ankle_pitch: -0.004, l_ankle_roll: 0.0313, r_hip_yaw: 0.1071, r_hip_roll: -0.0557, r_hip_pitch: 0.8403, r_knee: 0.6223, r_ankle_pitch: 0.1783,
    r_ankle_roll: 0.0096}
- beat: 13.5
  pose: {head_pan: -0.076, head_tilt: -0.1259, l_shoulder_pitch: 0.9932, l_shoulder_roll: 0.5396, l_elbow: 1.6065, r_shoulder_pitch: 1.7373, r_shoulder_roll: -0.2181, r_elbow: 1.9975, l_hip_yaw: 0.0941,
    l_hip_roll: -0.0952, l_hip_pitch: 0.8762, l_knee: 0.4604, l_ankle_pitch: -0.0126, l_ankle_roll: 0.0384, r_hip_yaw: 0.1026, r_hip_roll: -0.0754, r_hip_pitch: 0.8581, r_knee: 0.6382, r_ankle_pitch: 0.1825,
    r_ankle_roll: 0.0169}
- beat: 13.625
  pose: {head_pan: -0.0741, head_tilt: -0.1286, l_shoulder_pitch: 0.9955, l_shoulder_roll: 0.5416, l_elbow: 1.6082, r_shoulder_pitch: 1.7395, r_shoulder_roll: -0.2212, r_elbow: 1.9997, l_hip_yaw: 0.0877,
    l_hip_roll: -0.1054, l_hip_pitch: 0.8771, l_knee: 0.4515, l_ankle_pitch: -0.0188, l_ankle_roll: 0.042, r_hip_yaw: 0.0962, r_hip_roll: -0.0856, r_hip_pitch: 0.8693, r_knee: 0.6502, r_ankle_pitch: 0.1869,
    r_ankle_roll: 0.0205}
- beat: 13.75
  pose: {head_pan: -0.071, head_tilt: -0.1321, l_shoulder_pitch: 0.9973, l_shoulder_roll: 0.5434, l_elbow: 1.6116, r_shoulder_pitch: 1.743, r_shoulder_roll: -0.2228, r_elbow: 2.0046, l_hip_yaw: 0.0784,
    l_hip_roll: -0.1093, l_hip_pitch: 0.8771, l_knee: 0.4451, l_ankle_pitch: -0.0236, l_ankle_roll: 0.0434, r_hip_yaw: 0.087, r_hip_roll: -0.0894, r_hip_pitch: 0.8757, r_knee: 0.6609, r_ankle_pitch: 0.1927,
    r_ankle_roll: 0.0217}
- beat: 13.875
  pose: {head_pan: -0.0668, head_tilt: -0.1356, l_shoulder_pitch: 0.9919, l_shoulder_roll: 0.5401, l_elbow: 1.6198, r_shoulder_pitch: 1.748, r_shoulder_roll: -0.2239, r_elbow: 2.0127, l_hip_yaw: 0.0645,
    l_hip_roll: -0.1091, l_hip_pitch: 0.8759, l_knee: 0.4394, l_ankle_pitch: -0.0283, l_ankle_roll: 0.0433, r_hip_yaw: 0.0733, r_hip_roll: -0.0889, r_hip_pitch: 0.8793, r_knee: 0.6729, r_ankle_pitch: 0.2009,
    r_ankle_roll: 0.0213}
- beat: 14
  pose: {head_pan: -0.0619, head_tilt: -0.1389, l_shoulder_pitch: 0.9773, l_shoulder_roll: 0.5331, l_elbow: 1.6317, r_shoulder_pitch: 1.753, r_shoulder_roll: -0.2236, r_elbow: 2.022, l_hip_yaw: 0.0464,
    l_hip_roll: -0.1058, l_hip_pitch: 0.8746, l_knee: 0.4338, l_ankle_pitch: -0.0335, l_ankle_roll: 0.0421, r_hip_yaw: 0.0554, r_hip_roll: -0.0851, r_hip_pitch: 0.8816, r_knee: 0.6862, r_ankle_pitch: 0.2111,
    r_ankle_roll: 0.0195}
- beat: 14.125
  pose: {head_pan: -0.0571, head_tilt: -0.141, l_shoulder_pitch: 0.9551, l_shoulder_roll: 0.5272, l_elbow: 1.6447, r_shoulder_pitch: 1.7571, r_shoulder_roll: -0.2217, r_elbow: 2.0304, l_hip_yaw: 0.0256,
    l_hip_roll: -0.0985, l_hip_pitch: 0.8744, l_knee: 0.4285, l_ankle_pitch: -0.0392, l_ankle_roll: 0.0393, r_hip_yaw: 0.0347, r_hip_roll: -0.0774, r_hip_pitch: 0.8831, r_knee: 0.6991, r_ankle_pitch: 0.2219,
    r_ankle_roll: 0.0163}
- beat: 14.25
  pose: {head_pan: -0.0535, head_tilt: -0.1414, l_shoulder_pitch: 0.9283, l_shoulder_roll: 0.5252, l_elbow: 1.6568, r_shoulder_pitch: 1.7607, r_shoulder_roll: -0.2187, r_elbow: 2.0368, l_hip_yaw: 0.0033,
    l_hip_roll: -0.0871, l_hip_pitch: 0.8764, l_knee: 0.4239, l_ankle_pitch: -0.0457, l_ankle_roll: 0.035, r_hip_yaw: 0.0126, r_hip_roll: -0.0655, r_hip_pitch: 0.8843, r_knee: 0.71, r_ankle_pitch: 0.2318,
    r_ankle_roll: 0.0115}
- beat: 14.375
  pose: {head_pan: -0.0513, head_tilt: -0.1405, l_shoulder_pitch: 0.8988, l_shoulder_roll: 0.527, l_elbow: 1.6658, r_shoulder_pitch: 1.7651, r_shoulder_roll: -0.2152, r_elbow: 2.0407, l_hip_yaw: -0.0189,
    l_hip_roll: -0.072, l_hip_pitch: 0.8803, l_knee: 0.4199, l_ankle_pitch: -0.0524, l_ankle_roll: 0.0292, r_hip_yaw: -0.0095, r_hip_roll: -0.0501, r_hip_pitch: 0.8853, r_knee: 0.7181, r_ankle_pitch: 0.2402,
    r_ankle_roll: 0.0054}
- beat: 14.5
  pose: {head_pan: -0.0506, head_tilt: -0.1391, l_shoulder_pitch: 0.8681, l_shoulder_roll: 0.5313, l_elbow: 1.6691, r_shoulder_pitch: 1.7708, r_shoulder_roll: -0.2131, r_elbow: 2.0422, l_hip_yaw: -0.0405,
    l_hip_roll: -0.0546, l_hip_pitch: 0.8849, l_knee: 0.4168, l_ankle_pitch: -0.0588, l_ankle_roll: 0.0225, r_hip_yaw: -0.0309, r_hip_roll: -0.0326, r_hip_pitch: 0.8852, r_knee: 0.7238, r_ankle_pitch: 0.2475,
    r_ankle_roll: -0.0014}
- beat: 14.625
  pose: {head_pan: -0.0507, head_tilt: -0.1378, l_shoulder_pitch: 0.8389, l_shoulder_roll: 0.5368, l_elbow: 1.6667, r_shoulder_pitch: 1.7766, r_shoulder_roll: -0.2146, r_elbow: 2.043, l_hip_yaw: -0.0609,
    l_hip_roll: -0.0366, l_hip_pitch: 0.8885, l_knee: 0.4148, l_ankle_pitch: -0.0641, l_ankle_roll: 0.0155, r_hip_yaw: -0.0514, r_hip_roll: -0.0148, r_hip_pitch: 0.883, r_knee: 0.7281, r_ankle_pitch: 0.2545,
    r_ankle_roll: -0.0083}
- beat: 14.75
  pose: {head_pan: -0.0507, head_tilt: -0.1364, l_shoulder_pitch: 0.8137, l_shoulder_roll: 0.5423, l_elbow: 1.6609, r_shoulder_pitch: 1.7802, r_shoulder_roll: -0.2198, r_elbow: 2.0428, l_hip_yaw: -0.0791,
    l_hip_roll: -0.0202, l_hip_pitch: 0.8902, l_knee: 0.4139, l_ankle_pitch: -0.0677, l_ankle_roll: 0.0092, r_hip_yaw: -0.0697, r_hip_roll: 0.0014, r_hip_pitch: 0.8786, r_knee: 0.7315, r_ankle_pitch: 0.2613,
    r_ankle_roll: -0.0144}
- beat: 14.875
  pose: {head_pan: -0.0501, head_tilt: -0.135, l_shoulder_pitch: 0.792, l_shoulder_roll: 0.547, l_elbow: 1.6573, r_shoulder_pitch: 1.7792, r_shoulder_roll: -0.2261, r_elbow: 2.0416, l_hip_yaw: -0.0938,
    l_hip_roll: -0.0062, l_hip_pitch: 0.8904, l_knee: 0.4141, l_ankle_pitch: -0.0696, l_ankle_roll: 0.0037, r_hip_yaw: -0.0847, r_hip_roll: 0.0151, r_hip_pitch: 0.8729, r_knee: 0.7333, r_ankle_pitch: 0.2671,
    r_ankle_roll: -0.0194}
- beat: 15
  pose: {head_pan: -0.0499, head_tilt: -0.133, l_shoulder_pitch: 0.778, l_shoulder_roll: 0.5517, l_elbow: 1.6607, r_shoulder_pitch: 1.7723, r_shoulder_roll: -0.2337, r_elbow: 2.0427, l_hip_yaw: -0.1034,
    l_hip_roll: 0.0076, l_hip_pitch: 0.891, l_knee: 0.4159, l_ankle_pitch: -0.0701, l_ankle_roll: -0.0015, r_hip_yaw: -0.0944, r_hip_roll: 0.0286, r_hip_pitch: 0.8662, r_knee: 0.7306, r_ankle_pitch: 0.2696,
    r_ankle_roll: -0.0243}
- beat: 15.125
  pose: {head_pan: -0.0503, head_tilt: -0.131, l_shoulder_pitch: 0.7759, l_shoulder_roll: 0.5568, l_elbow: 1.6673, r_shoulder_pitch: 1.7634, r_shoulder_roll: -0.2431, r_elbow: 2.046, l_hip_yaw: -0.1102,
    l_hip_roll: 0.0241, l_hip_pitch: 0.8937, l_knee: 0.4185, l_ankle_pitch: -0.0706, l_ankle_roll: -0.0076, r_hip_yaw: -0.1013, r_hip_roll: 0.0447, r_hip_pitch: 0.8596, r_knee: 0.7238, r_ankle_pitch: 0.2691,
    r_ankle_roll: -0.03}
- beat: 15.25
  pose: {head_pan: -0.05, head_tilt: -0.1297, l_shoulder_pitch: 0.7846, l_shoulder_roll: 0.5576, l_elbow: 1.6727, r_shoulder_pitch: 1.756, r_shoulder_roll: -0.2505, r_elbow: 2.0465, l_hip_yaw: -0.1159,
    l_hip_roll: 0.0417, l_hip_pitch: 0.8981, l_knee: 0.4209, l_ankle_pitch: -0.0719, l_ankle_roll: -0.0142, r_hip_yaw: -0.1072, r_hip_roll: 0.0619, r_hip_pitch: 0.8542, r_knee: 0.7155, r_ankle_pitch: 0.2671,
    r_ankle_roll: -0.0361}
- beat: 15.375
  pose: {head_pan: -0.0489, head_tilt: -0.1288, l_shoulder_pitch: 0.7933, l_shoulder_roll: 0.5517, l_elbow: 1.6771, r_shoulder_pitch: 1.7526, r_shoulder_roll: -0.2544, r_elbow: 2.0447, l_hip_yaw: -0.1213,
    l_hip_roll: 0.0577, l_hip_pitch: 0.902, l_knee: 0.4231, l_ankle_pitch: -0.0729, l_ankle_roll: -0.0201, r_hip_yaw: -0.1128, r_hip_roll: 0.0774, r_hip_pitch: 0.8492, r_knee: 0.7081, r_ankle_pitch: 0.2654,
    r_ankle_roll: -0.0416}
- beat: 15.5
  pose: {head_pan: -0.0484, head_tilt: -0.1286, l_shoulder_pitch: 0.7993, l_shoulder_roll: 0.5422, l_elbow: 1.6812, r_shoulder_pitch: 1.7545, r_shoulder_roll: -0.2579, r_elbow: 2.045, l_hip_yaw: -0.1261,
    l_hip_roll: 0.073, l_hip_pitch: 0.9037, l_knee: 0.4271, l_ankle_pitch: -0.072, l_ankle_roll: -0.0258, r_hip_yaw: -0.1179, r_hip_roll: 0.0923, r_hip_pitch: 0.8409, r_knee: 0.6998, r_ankle_pitch: 0.2642,
    r_ankle_roll: -0.0467}
- beat: 15.625
  pose: {head_pan: -0.0485, head_tilt: -0.1291, l_shoulder_pitch: 0.8046, l_shoulder_roll: 0.5356, l_elbow: 1.6833, r_shoulder_pitch: 1.7603, r_shoulder_roll: -0.2621, r_elbow: 2.0467, l_hip_yaw: -0.1305,
    l_hip_roll: 0.0893, l_hip_pitch: 0.9035, l_knee: 0.433, l_ankle_pitch: -0.0692, l_ankle_roll: -0.0318, r_hip_yaw: -0.1226, r_hip_roll: 0.1079, r_hip_pitch: 0.829, r_knee: 0.6899, r_ankle_pitch: 0.2631,
    r_ankle_roll: -0.052}
- beat: 15.75
  pose: {head_pan: -0.0485, head_tilt: -0.1302, l_shoulder_pitch: 0.8082, l_shoulder_roll: 0.5356, l_elbow: 1.6827, r_shoulder_pitch: 1.7689, r_shoulder_roll: -0.2648, r_elbow: 2.0466, l_hip_yaw: -0.1345,
    l_hip_roll: 0.1061, l_hip_pitch: 0.902, l_knee: 0.4406, l_ankle_pitch: -0.0646, l_ankle_roll: -0.0381, r_hip_yaw: -0.1269, r_hip_roll: 0.1241, r_hip_pitch: 0.814, r_knee: 0.6785, r_ankle_pitch: 0.2621,
    r_ankle_roll: -0.0576}
- beat: 15.875
  pose: {head_pan: -0.0487, head_tilt: -0.1317, l_shoulder_pitch: 0.8101, l_shoulder_roll: 0.5398, l_elbow: 1.6802, r_shoulder_pitch: 1.7774, r_shoulder_roll: -0.2657, r_elbow: 2.045, l_hip_yaw: -0.1378,
    l_hip_roll: 0.122, l_hip_pitch: 0.8998, l_knee: 0.4489, l_ankle_pitch: -0.0592, l_ankle_roll: -0.0441, r_hip_yaw: -0.1306, r_hip_roll: 0.1393, r_hip_pitch: 0.7985, r_knee: 0.667, r_ankle_pitch: 0.2611,
    r_ankle_roll: -0.0629}
- beat: 16
  pose: {head_pan: -0.049, head_tilt: -0.1332, l_shoulder_pitch: 0.8107, l_shoulder_roll: 0.5437, l_elbow: 1.6773, r_shoulder_pitch: 1.7839, r_shoulder_roll: -0.2662, r_elbow: 2.044, l_hip_yaw: -0.1403,
    l_hip_roll: 0.1336, l_hip_pitch: 0.8977, l_knee: 0.4555, l_ankle_pitch: -0.0548, l_ankle_roll: -0.0486, r_hip_yaw: -0.1334, r_hip_roll: 0.1504, r_hip_pitch: 0.7863, r_knee: 0.6585, r_ankle_pitch: 0.2606,
    r_ankle_roll: -0.0667}
