# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_061_064
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 61-64, feet planted, slowed to 70% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0308, head_tilt: -0.1049, l_shoulder_pitch: 0.084, l_shoulder_roll: 0.1525, l_elbow: 1.2328, r_shoulder_pitch: 0.229, r_shoulder_roll: -0.4609, r_elbow: 1.8441, l_hip_yaw: -0.3995,
    l_hip_roll: 0.021, l_hip_pitch: 0.5208, l_knee: 0.687, l_ankle_pitch: 0.205, l_ankle_roll: -0.007, r_hip_yaw: -0.3996, r_hip_roll: 0.0172, r_hip_pitch: 0.22, r_knee: 0.6764, r_ankle_pitch: 0.4951, r_ankle_roll: -0.0033}
- beat: 0.125
  pose: {head_pan: -0.0299, head_tilt: -0.1056, l_shoulder_pitch: 0.08, l_shoulder_roll: 0.1499, l_elbow: 1.2334, r_shoulder_pitch: 0.2402, r_shoulder_roll: -0.4685, r_elbow: 1.8437, l_hip_yaw: -0.4066,
    l_hip_roll: 0.0224, l_hip_pitch: 0.5234, l_knee: 0.6855, l_ankle_pitch: 0.2023, l_ankle_roll: -0.0078, r_hip_yaw: -0.4068, r_hip_roll: 0.0177, r_hip_pitch: 0.2213, r_knee: 0.6766, r_ankle_pitch: 0.4955,
    r_ankle_roll: -0.003}
- beat: 0.25
  pose: {head_pan: -0.0293, head_tilt: -0.1062, l_shoulder_pitch: 0.0761, l_shoulder_roll: 0.1486, l_elbow: 1.2336, r_shoulder_pitch: 0.2474, r_shoulder_roll: -0.4717, r_elbow: 1.8458, l_hip_yaw: -0.4109,
    l_hip_roll: 0.0239, l_hip_pitch: 0.5267, l_knee: 0.683, l_ankle_pitch: 0.199, l_ankle_roll: -0.0085, r_hip_yaw: -0.4112, r_hip_roll: 0.0186, r_hip_pitch: 0.2246, r_knee: 0.6771, r_ankle_pitch: 0.4952,
    r_ankle_roll: -0.0031}
- beat: 0.375
  pose: {head_pan: -0.0287, head_tilt: -0.1073, l_shoulder_pitch: 0.0751, l_shoulder_roll: 0.1483, l_elbow: 1.2336, r_shoulder_pitch: 0.2491, r_shoulder_roll: -0.4679, r_elbow: 1.8489, l_hip_yaw: -0.4119,
    l_hip_roll: 0.0259, l_hip_pitch: 0.5313, l_knee: 0.6788, l_ankle_pitch: 0.1947, l_ankle_roll: -0.0092, r_hip_yaw: -0.4121, r_hip_roll: 0.0204, r_hip_pitch: 0.2314, r_knee: 0.6778, r_ankle_pitch: 0.4937,
    r_ankle_roll: -0.0037}
- beat: 0.5
  pose: {head_pan: -0.0275, head_tilt: -0.109, l_shoulder_pitch: 0.0808, l_shoulder_roll: 0.1491, l_elbow: 1.2333, r_shoulder_pitch: 0.2459, r_shoulder_roll: -0.4579, r_elbow: 1.85, l_hip_yaw: -0.4085,
    l_hip_roll: 0.0275, l_hip_pitch: 0.5369, l_knee: 0.6725, l_ankle_pitch: 0.1892, l_ankle_roll: -0.0098, r_hip_yaw: -0.4088, r_hip_roll: 0.0225, r_hip_pitch: 0.2421, r_knee: 0.6794, r_ankle_pitch: 0.4909,
    r_ankle_roll: -0.0047}
- beat: 0.625
  pose: {head_pan: -0.0256, head_tilt: -0.1102, l_shoulder_pitch: 0.0901, l_shoulder_roll: 0.1492, l_elbow: 1.233, r_shoulder_pitch: 0.2463, r_shoulder_roll: -0.4505, r_elbow: 1.8489, l_hip_yaw: -0.4022,
    l_hip_roll: 0.0273, l_hip_pitch: 0.5419, l_knee: 0.6652, l_ankle_pitch: 0.1834, l_ankle_roll: -0.0095, r_hip_yaw: -0.4024, r_hip_roll: 0.0232, r_hip_pitch: 0.2543, r_knee: 0.6821, r_ankle_pitch: 0.4878,
    r_ankle_roll: -0.0054}
- beat: 0.75
  pose: {head_pan: -0.0231, head_tilt: -0.11, l_shoulder_pitch: 0.0976, l_shoulder_roll: 0.1482, l_elbow: 1.2334, r_shoulder_pitch: 0.2544, r_shoulder_roll: -0.4483, r_elbow: 1.848, l_hip_yaw: -0.3936,
    l_hip_roll: 0.0259, l_hip_pitch: 0.5456, l_knee: 0.6587, l_ankle_pitch: 0.1787, l_ankle_roll: -0.0087, r_hip_yaw: -0.3938, r_hip_roll: 0.023, r_hip_pitch: 0.2656, r_knee: 0.6847, r_ankle_pitch: 0.4847,
    r_ankle_roll: -0.0057}
- beat: 0.875
  pose: {head_pan: -0.0202, head_tilt: -0.1087, l_shoulder_pitch: 0.1011, l_shoulder_roll: 0.1473, l_elbow: 1.2346, r_shoulder_pitch: 0.2651, r_shoulder_roll: -0.4477, r_elbow: 1.8476, l_hip_yaw: -0.3842,
    l_hip_roll: 0.0249, l_hip_pitch: 0.548, l_knee: 0.6546, l_ankle_pitch: 0.1762, l_ankle_roll: -0.0079, r_hip_yaw: -0.3843, r_hip_roll: 0.0232, r_hip_pitch: 0.274, r_knee: 0.6862, r_ankle_pitch: 0.4818,
    r_ankle_roll: -0.0063}
- beat: 1
  pose: {head_pan: -0.0172, head_tilt: -0.107, l_shoulder_pitch: 0.1018, l_shoulder_roll: 0.1471, l_elbow: 1.2362, r_shoulder_pitch: 0.274, r_shoulder_roll: -0.4462, r_elbow: 1.8471, l_hip_yaw: -0.3748,
    l_hip_roll: 0.0246, l_hip_pitch: 0.5492, l_knee: 0.6528, l_ankle_pitch: 0.1756, l_ankle_roll: -0.0074, r_hip_yaw: -0.3749, r_hip_roll: 0.0242, r_hip_pitch: 0.2794, r_knee: 0.6864, r_ankle_pitch: 0.479,
    r_ankle_roll: -0.007}
- beat: 1.125
  pose: {head_pan: -0.0138, head_tilt: -0.1046, l_shoulder_pitch: 0.1003, l_shoulder_roll: 0.1474, l_elbow: 1.2383, r_shoulder_pitch: 0.2812, r_shoulder_roll: -0.4433, r_elbow: 1.8469, l_hip_yaw: -0.3643,
    l_hip_roll: 0.025, l_hip_pitch: 0.5498, l_knee: 0.6526, l_ankle_pitch: 0.1764, l_ankle_roll: -0.0071, r_hip_yaw: -0.3642, r_hip_roll: 0.0259, r_hip_pitch: 0.2832, r_knee: 0.6856, r_ankle_pitch: 0.476,
    r_ankle_roll: -0.008}
- beat: 1.25
  pose: {head_pan: -0.0086, head_tilt: -0.1011, l_shoulder_pitch: 0.0961, l_shoulder_roll: 0.148, l_elbow: 1.241, r_shoulder_pitch: 0.2863, r_shoulder_roll: -0.4386, r_elbow: 1.8476, l_hip_yaw: -0.3507,
    l_hip_roll: 0.0259, l_hip_pitch: 0.5495, l_knee: 0.6542, l_ankle_pitch: 0.1791, l_ankle_roll: -0.0068, r_hip_yaw: -0.3505, r_hip_roll: 0.0285, r_hip_pitch: 0.2857, r_knee: 0.6837, r_ankle_pitch: 0.4724,
    r_ankle_roll: -0.0094}
- beat: 1.375
  pose: {head_pan: 0.0007, head_tilt: -0.0974, l_shoulder_pitch: 0.0901, l_shoulder_roll: 0.1493, l_elbow: 1.2426, r_shoulder_pitch: 0.2874, r_shoulder_roll: -0.4339, r_elbow: 1.8504, l_hip_yaw: -0.3343,
    l_hip_roll: 0.0273, l_hip_pitch: 0.5475, l_knee: 0.6583, l_ankle_pitch: 0.1844, l_ankle_roll: -0.0066, r_hip_yaw: -0.3339, r_hip_roll: 0.0319, r_hip_pitch: 0.2855, r_knee: 0.6804, r_ankle_pitch: 0.4685,
    r_ankle_roll: -0.0112}
- beat: 1.5
  pose: {head_pan: 0.0143, head_tilt: -0.097, l_shoulder_pitch: 0.0888, l_shoulder_roll: 0.1543, l_elbow: 1.2396, r_shoulder_pitch: 0.2855, r_shoulder_roll: -0.4305, r_elbow: 1.8525, l_hip_yaw: -0.3198,
    l_hip_roll: 0.0305, l_hip_pitch: 0.5441, l_knee: 0.6657, l_ankle_pitch: 0.1921, l_ankle_roll: -0.0071, r_hip_yaw: -0.3193, r_hip_roll: 0.0367, r_hip_pitch: 0.2808, r_knee: 0.6757, r_ankle_pitch: 0.4654,
    r_ankle_roll: -0.0134}
- beat: 1.625
  pose: {head_pan: 0.0261, head_tilt: -0.101, l_shoulder_pitch: 0.0979, l_shoulder_roll: 0.1669, l_elbow: 1.2315, r_shoulder_pitch: 0.2863, r_shoulder_roll: -0.4272, r_elbow: 1.8492, l_hip_yaw: -0.3102,
    l_hip_roll: 0.0354, l_hip_pitch: 0.5398, l_knee: 0.6754, l_ankle_pitch: 0.2008, l_ankle_roll: -0.0087, r_hip_yaw: -0.3097, r_hip_roll: 0.0427, r_hip_pitch: 0.272, r_knee: 0.6703, r_ankle_pitch: 0.4634,
    r_ankle_roll: -0.016}
- beat: 1.75
  pose: {head_pan: 0.0317, head_tilt: -0.104, l_shoulder_pitch: 0.1174, l_shoulder_roll: 0.1816, l_elbow: 1.2185, r_shoulder_pitch: 0.2963, r_shoulder_roll: -0.4217, r_elbow: 1.8393, l_hip_yaw: -0.3032,
    l_hip_roll: 0.0402, l_hip_pitch: 0.5362, l_knee: 0.6837, l_ankle_pitch: 0.2077, l_ankle_roll: -0.0105, r_hip_yaw: -0.3028, r_hip_roll: 0.0481, r_hip_pitch: 0.2644, r_knee: 0.6661, r_ankle_pitch: 0.4619,
    r_ankle_roll: -0.0184}
- beat: 1.875
  pose: {head_pan: 0.0318, head_tilt: -0.1036, l_shoulder_pitch: 0.1422, l_shoulder_roll: 0.1906, l_elbow: 1.2024, r_shoulder_pitch: 0.3158, r_shoulder_roll: -0.4116, r_elbow: 1.8215, l_hip_yaw: -0.2955,
    l_hip_roll: 0.0428, l_hip_pitch: 0.5343, l_knee: 0.6878, l_ankle_pitch: 0.2113, l_ankle_roll: -0.0115, r_hip_yaw: -0.295, r_hip_roll: 0.0515, r_hip_pitch: 0.262, r_knee: 0.6641, r_ankle_pitch: 0.4599,
    r_ankle_roll: -0.0202}
- beat: 2
  pose: {head_pan: 0.0295, head_tilt: -0.1014, l_shoulder_pitch: 0.1653, l_shoulder_roll: 0.1934, l_elbow: 1.1875, r_shoulder_pitch: 0.3407, r_shoulder_roll: -0.3975, r_elbow: 1.7992, l_hip_yaw: -0.2852,
    l_hip_roll: 0.0424, l_hip_pitch: 0.5328, l_knee: 0.6885, l_ankle_pitch: 0.2128, l_ankle_roll: -0.0113, r_hip_yaw: -0.2847, r_hip_roll: 0.0521, r_hip_pitch: 0.2637, r_knee: 0.6641, r_ankle_pitch: 0.4575,
    r_ankle_roll: -0.021}
- beat: 2.125
  pose: {head_pan: 0.0254, head_tilt: -0.0981, l_shoulder_pitch: 0.1901, l_shoulder_roll: 0.1897, l_elbow: 1.1727, r_shoulder_pitch: 0.3757, r_shoulder_roll: -0.3768, r_elbow: 1.7701, l_hip_yaw: -0.2691,
    l_hip_roll: 0.0381, l_hip_pitch: 0.5307, l_knee: 0.6858, l_ankle_pitch: 0.2128, l_ankle_roll: -0.0096, r_hip_yaw: -0.2684, r_hip_roll: 0.0494, r_hip_pitch: 0.2698, r_knee: 0.6664, r_ankle_pitch: 0.4543,
    r_ankle_roll: -0.0208}
- beat: 2.25
  pose: {head_pan: 0.0183, head_tilt: -0.0941, l_shoulder_pitch: 0.2265, l_shoulder_roll: 0.1748, l_elbow: 1.1552, r_shoulder_pitch: 0.4331, r_shoulder_roll: -0.3437, r_elbow: 1.7313, l_hip_yaw: -0.2386,
    l_hip_roll: 0.0267, l_hip_pitch: 0.5273, l_knee: 0.6775, l_ankle_pitch: 0.2108, l_ankle_roll: -0.005, r_hip_yaw: -0.2377, r_hip_roll: 0.0406, r_hip_pitch: 0.2846, r_knee: 0.6727, r_ankle_pitch: 0.4487,
    r_ankle_roll: -0.0189}
- beat: 2.375
  pose: {head_pan: 0.0043, head_tilt: -0.0948, l_shoulder_pitch: 0.2991, l_shoulder_roll: 0.1437, l_elbow: 1.1384, r_shoulder_pitch: 0.5283, r_shoulder_roll: -0.3038, r_elbow: 1.7014, l_hip_yaw: -0.1739,
    l_hip_roll: 0.001, l_hip_pitch: 0.5239, l_knee: 0.6584, l_ankle_pitch: 0.2051, l_ankle_roll: 0.0056, r_hip_yaw: -0.1726, r_hip_roll: 0.0189, r_hip_pitch: 0.3209, r_knee: 0.6859, r_ankle_pitch: 0.4356,
    r_ankle_roll: -0.0123}
- beat: 2.5
  pose: {head_pan: -0.0227, head_tilt: -0.1138, l_shoulder_pitch: 0.4248, l_shoulder_roll: 0.1266, l_elbow: 1.1504, r_shoulder_pitch: 0.6638, r_shoulder_roll: -0.2883, r_elbow: 1.7208, l_hip_yaw: -0.058,
    l_hip_roll: -0.0431, l_hip_pitch: 0.5261, l_knee: 0.6326, l_ankle_pitch: 0.1988, l_ankle_roll: 0.0242, r_hip_yaw: -0.0562, r_hip_roll: -0.022, r_hip_pitch: 0.3883, r_knee: 0.7046, r_ankle_pitch: 0.4085,
    r_ankle_roll: 0.003}
- beat: 2.625
  pose: {head_pan: -0.0599, head_tilt: -0.1599, l_shoulder_pitch: 0.5779, l_shoulder_roll: 0.1783, l_elbow: 1.2227, r_shoulder_pitch: 0.8192, r_shoulder_roll: -0.3128, r_elbow: 1.7899, l_hip_yaw: 0.0923,
    l_hip_roll: -0.0949, l_hip_pitch: 0.5467, l_knee: 0.6247, l_ankle_pitch: 0.2027, l_ankle_roll: 0.047, r_hip_yaw: 0.0944, r_hip_roll: -0.0761, r_hip_pitch: 0.4766, r_knee: 0.7202, r_ankle_pitch: 0.3681,
    r_ankle_roll: 0.0281}
- beat: 2.75
  pose: {head_pan: -0.0906, head_tilt: -0.2147, l_shoulder_pitch: 0.7186, l_shoulder_roll: 0.275, l_elbow: 1.3046, r_shoulder_pitch: 0.9604, r_shoulder_roll: -0.3568, r_elbow: 1.8504, l_hip_yaw: 0.2329,
    l_hip_roll: -0.1301, l_hip_pitch: 0.5859, l_knee: 0.6502, l_ankle_pitch: 0.2218, l_ankle_roll: 0.0624, r_hip_yaw: 0.2347, r_hip_roll: -0.12, r_hip_pitch: 0.5546, r_knee: 0.7214, r_ankle_pitch: 0.3241,
    r_ankle_roll: 0.052}
- beat: 2.875
  pose: {head_pan: -0.103, head_tilt: -0.2517, l_shoulder_pitch: 0.8316, l_shoulder_roll: 0.3435, l_elbow: 1.3407, r_shoulder_pitch: 1.0733, r_shoulder_roll: -0.4018, r_elbow: 1.8796, l_hip_yaw: 0.3456,
    l_hip_roll: -0.1474, l_hip_pitch: 0.6196, l_knee: 0.6803, l_ankle_pitch: 0.2428, l_ankle_roll: 0.0675, r_hip_yaw: 0.346, r_hip_roll: -0.1485, r_hip_pitch: 0.6021, r_knee: 0.7019, r_ankle_pitch: 0.2818,
    r_ankle_roll: 0.0686}
- beat: 3
  pose: {head_pan: -0.1021, head_tilt: -0.2677, l_shoulder_pitch: 0.9246, l_shoulder_roll: 0.3799, l_elbow: 1.3499, r_shoulder_pitch: 1.1652, r_shoulder_roll: -0.4366, r_elbow: 1.8949, l_hip_yaw: 0.4365,
    l_hip_roll: -0.1613, l_hip_pitch: 0.6416, l_knee: 0.6967, l_ankle_pitch: 0.2564, l_ankle_roll: 0.0686, r_hip_yaw: 0.4342, r_hip_roll: -0.1747, r_hip_pitch: 0.6284, r_knee: 0.6669, r_ankle_pitch: 0.2404,
    r_ankle_roll: 0.0822}
- beat: 3.125
  pose: {head_pan: -0.0942, head_tilt: -0.2679, l_shoulder_pitch: 1.0176, l_shoulder_roll: 0.4058, l_elbow: 1.3567, r_shoulder_pitch: 1.2527, r_shoulder_roll: -0.4579, r_elbow: 1.9085, l_hip_yaw: 0.5212,
    l_hip_roll: -0.1828, l_hip_pitch: 0.6597, l_knee: 0.7013, l_ankle_pitch: 0.2634, l_ankle_roll: 0.0703, r_hip_yaw: 0.5149, r_hip_roll: -0.2102, r_hip_pitch: 0.6479, r_knee: 0.6194, r_ankle_pitch: 0.1948,
    r_ankle_roll: 0.0983}
- beat: 3.25
  pose: {head_pan: -0.0825, head_tilt: -0.2526, l_shoulder_pitch: 1.1307, l_shoulder_roll: 0.4323, l_elbow: 1.3737, r_shoulder_pitch: 1.3415, r_shoulder_roll: -0.457, r_elbow: 1.9252, l_hip_yaw: 0.6046,
    l_hip_roll: -0.2227, l_hip_pitch: 0.6834, l_knee: 0.6978, l_ankle_pitch: 0.2638, l_ankle_roll: 0.0765, r_hip_yaw: 0.5926, r_hip_roll: -0.2665, r_hip_pitch: 0.6713, r_knee: 0.5596, r_ankle_pitch: 0.1411,
    r_ankle_roll: 0.1219}
- beat: 3.375
  pose: {head_pan: -0.072, head_tilt: -0.2249, l_shoulder_pitch: 1.2708, l_shoulder_roll: 0.4456, l_elbow: 1.3987, r_shoulder_pitch: 1.4047, r_shoulder_roll: -0.4218, r_elbow: 1.9445, l_hip_yaw: 0.6626,
    l_hip_roll: -0.2876, l_hip_pitch: 0.7128, l_knee: 0.6842, l_ankle_pitch: 0.2544, l_ankle_roll: 0.0922, r_hip_yaw: 0.6441, r_hip_roll: -0.3461, r_hip_pitch: 0.7037, r_knee: 0.5064, r_ankle_pitch: 0.0918,
    r_ankle_roll: 0.1532}
- beat: 3.5
  pose: {head_pan: -0.0576, head_tilt: -0.1876, l_shoulder_pitch: 1.4133, l_shoulder_roll: 0.4192, l_elbow: 1.4076, r_shoulder_pitch: 1.4237, r_shoulder_roll: -0.359, r_elbow: 1.9556, l_hip_yaw: 0.6734,
    l_hip_roll: -0.3585, l_hip_pitch: 0.7151, l_knee: 0.6366, l_ankle_pitch: 0.228, l_ankle_roll: 0.1103, r_hip_yaw: 0.6504, r_hip_roll: -0.4244, r_hip_pitch: 0.7252, r_knee: 0.4744, r_ankle_pitch: 0.0646,
    r_ankle_roll: 0.1796}
- beat: 3.625
  pose: {head_pan: -0.0276, head_tilt: -0.1339, l_shoulder_pitch: 1.4905, l_shoulder_roll: 0.38, l_elbow: 1.3921, r_shoulder_pitch: 1.4285, r_shoulder_roll: -0.295, r_elbow: 1.9542, l_hip_yaw: 0.6622, l_hip_roll: -0.3934,
    l_hip_pitch: 0.6715, l_knee: 0.5478, l_ankle_pitch: 0.186, l_ankle_roll: 0.1106, r_hip_yaw: 0.6379, r_hip_roll: -0.462, r_hip_pitch: 0.7114, r_knee: 0.4414, r_ankle_pitch: 0.0499, r_ankle_roll: 0.1828}
- beat: 3.75
  pose: {head_pan: -0.0024, head_tilt: -0.0896, l_shoulder_pitch: 1.499, l_shoulder_roll: 0.3637, l_elbow: 1.3799, r_shoulder_pitch: 1.4349, r_shoulder_roll: -0.2544, r_elbow: 1.9606, l_hip_yaw: 0.6514,
    l_hip_roll: -0.3993, l_hip_pitch: 0.6314, l_knee: 0.4771, l_ankle_pitch: 0.1528, l_ankle_roll: 0.1012, r_hip_yaw: 0.6272, r_hip_roll: -0.4687, r_hip_pitch: 0.6943, r_knee: 0.4199, r_ankle_pitch: 0.043,
    r_ankle_roll: 0.1741}
- beat: 3.875
  pose: {head_pan: 0.0085, head_tilt: -0.0683, l_shoulder_pitch: 1.4952, l_shoulder_roll: 0.361, l_elbow: 1.3779, r_shoulder_pitch: 1.4459, r_shoulder_roll: -0.2346, r_elbow: 1.9704, l_hip_yaw: 0.6422,
    l_hip_roll: -0.4, l_hip_pitch: 0.6164, l_knee: 0.4428, l_ankle_pitch: 0.1348, l_ankle_roll: 0.0955, r_hip_yaw: 0.6182, r_hip_roll: -0.469, r_hip_pitch: 0.6905, r_knee: 0.4118, r_ankle_pitch: 0.0399,
    r_ankle_roll: 0.168}
- beat: 4
  pose: {head_pan: 0.0096, head_tilt: -0.0641, l_shoulder_pitch: 1.4931, l_shoulder_roll: 0.3622, l_elbow: 1.3803, r_shoulder_pitch: 1.4606, r_shoulder_roll: -0.2282, r_elbow: 1.977, l_hip_yaw: 0.632, l_hip_roll: -0.4,
    l_hip_pitch: 0.6196, l_knee: 0.4315, l_ankle_pitch: 0.1257, l_ankle_roll: 0.0942, r_hip_yaw: 0.6081, r_hip_roll: -0.4674, r_hip_pitch: 0.6956, r_knee: 0.4088, r_ankle_pitch: 0.0371, r_ankle_roll: 0.1652}
- beat: 4.125
  pose: {head_pan: 0.0038, head_tilt: -0.072, l_shoulder_pitch: 1.4944, l_shoulder_roll: 0.3633, l_elbow: 1.3825, r_shoulder_pitch: 1.479, r_shoulder_roll: -0.2299, r_elbow: 1.9792, l_hip_yaw: 0.6158, l_hip_roll: -0.3999,
    l_hip_pitch: 0.6365, l_knee: 0.4324, l_ankle_pitch: 0.1196, l_ankle_roll: 0.0969, r_hip_yaw: 0.5925, r_hip_roll: -0.464, r_hip_pitch: 0.7084, r_knee: 0.4091, r_ankle_pitch: 0.0343, r_ankle_roll: 0.1645}
- beat: 4.25
  pose: {head_pan: -0.0115, head_tilt: -0.0949, l_shoulder_pitch: 1.4997, l_shoulder_roll: 0.362, l_elbow: 1.3833, r_shoulder_pitch: 1.5033, r_shoulder_roll: -0.2385, r_elbow: 1.9774, l_hip_yaw: 0.583,
    l_hip_roll: -0.3992, l_hip_pitch: 0.6732, l_knee: 0.4455, l_ankle_pitch: 0.1135, l_ankle_roll: 0.1049, r_hip_yaw: 0.5613, r_hip_roll: -0.4561, r_hip_pitch: 0.7361, r_knee: 0.4209, r_ankle_pitch: 0.0349,
    r_ankle_roll: 0.1654}
- beat: 4.375
  pose: {head_pan: -0.0394, head_tilt: -0.1324, l_shoulder_pitch: 1.508, l_shoulder_roll: 0.3562, l_elbow: 1.3854, r_shoulder_pitch: 1.5336, r_shoulder_roll: -0.2503, r_elbow: 1.9744, l_hip_yaw: 0.5194,
    l_hip_roll: -0.3927, l_hip_pitch: 0.736, l_knee: 0.4726, l_ankle_pitch: 0.1043, l_ankle_roll: 0.1182, r_hip_yaw: 0.5014, r_hip_roll: -0.4364, r_hip_pitch: 0.7881, r_knee: 0.4604, r_ankle_pitch: 0.0474,
    r_ankle_roll: 0.165}
- beat: 4.5
  pose: {head_pan: -0.0682, head_tilt: -0.1635, l_shoulder_pitch: 1.5123, l_shoulder_roll: 0.3498, l_elbow: 1.4007, r_shoulder_pitch: 1.5692, r_shoulder_roll: -0.2526, r_elbow: 1.976, l_hip_yaw: 0.417,
    l_hip_roll: -0.3559, l_hip_pitch: 0.8115, l_knee: 0.4949, l_ankle_pitch: 0.0811, l_ankle_roll: 0.122, r_hip_yaw: 0.4065, r_hip_roll: -0.38, r_hip_pitch: 0.8521, r_knee: 0.525, r_ankle_pitch: 0.0748,
    r_ankle_roll: 0.148}
- beat: 4.625
  pose: {head_pan: -0.0776, head_tilt: -0.1688, l_shoulder_pitch: 1.5073, l_shoulder_roll: 0.357, l_elbow: 1.4315, r_shoulder_pitch: 1.608, r_shoulder_roll: -0.2395, r_elbow: 1.9834, l_hip_yaw: 0.3041,
    l_hip_roll: -0.2812, l_hip_pitch: 0.8664, l_knee: 0.485, l_ankle_pitch: 0.0392, l_ankle_roll: 0.1038, r_hip_yaw: 0.3019, r_hip_roll: -0.2863, r_hip_pitch: 0.8917, r_knee: 0.5694, r_ankle_pitch: 0.0994,
    r_ankle_roll: 0.1092}
- beat: 4.75
  pose: {head_pan: -0.0757, head_tilt: -0.162, l_shoulder_pitch: 1.4938, l_shoulder_roll: 0.3762, l_elbow: 1.4607, r_shoulder_pitch: 1.6414, r_shoulder_roll: -0.2226, r_elbow: 1.9922, l_hip_yaw: 0.2085,
    l_hip_roll: -0.2026, l_hip_pitch: 0.8999, l_knee: 0.4631, l_ankle_pitch: -0.0018, l_ankle_roll: 0.0783, r_hip_yaw: 0.2122, r_hip_roll: -0.1948, r_hip_pitch: 0.9099, r_knee: 0.5954, r_ankle_pitch: 0.12,
    r_ankle_roll: 0.0697}
- beat: 4.875
  pose: {head_pan: -0.0725, head_tilt: -0.153, l_shoulder_pitch: 1.4781, l_shoulder_roll: 0.3968, l_elbow: 1.4802, r_shoulder_pitch: 1.6656, r_shoulder_roll: -0.2108, r_elbow: 1.9991, l_hip_yaw: 0.1391,
    l_hip_roll: -0.1382, l_hip_pitch: 0.922, l_knee: 0.4471, l_ankle_pitch: -0.0312, l_ankle_roll: 0.0556, r_hip_yaw: 0.1462, r_hip_roll: -0.1234, r_hip_pitch: 0.9183, r_knee: 0.612, r_ankle_pitch: 0.1367,
    r_ankle_roll: 0.0393}
- beat: 5
  pose: {head_pan: -0.0706, head_tilt: -0.1444, l_shoulder_pitch: 1.4629, l_shoulder_roll: 0.4132, l_elbow: 1.4935, r_shoulder_pitch: 1.6818, r_shoulder_roll: -0.2039, r_elbow: 2.0038, l_hip_yaw: 0.0887,
    l_hip_roll: -0.0848, l_hip_pitch: 0.939, l_knee: 0.4376, l_ankle_pitch: -0.0516, l_ankle_roll: 0.0361, r_hip_yaw: 0.0976, r_hip_roll: -0.0665, r_hip_pitch: 0.9216, r_knee: 0.6216, r_ankle_pitch: 0.1493,
    r_ankle_roll: 0.0157}
- beat: 5.125
  pose: {head_pan: -0.0696, head_tilt: -0.1362, l_shoulder_pitch: 1.4447, l_shoulder_roll: 0.4255, l_elbow: 1.5055, r_shoulder_pitch: 1.6916, r_shoulder_roll: -0.1999, r_elbow: 2.0066, l_hip_yaw: 0.0449,
    l_hip_roll: -0.031, l_hip_pitch: 0.9544, l_knee: 0.432, l_ankle_pitch: -0.0678, l_ankle_roll: 0.0159, r_hip_yaw: 0.0548, r_hip_roll: -0.0108, r_hip_pitch: 0.9205, r_knee: 0.626, r_ankle_pitch: 0.1599,
    r_ankle_roll: -0.0067}
- beat: 5.25
  pose: {head_pan: -0.0689, head_tilt: -0.1296, l_shoulder_pitch: 1.415, l_shoulder_roll: 0.433, l_elbow: 1.5205, r_shoulder_pitch: 1.6913, r_shoulder_roll: -0.1994, r_elbow: 2.007, l_hip_yaw: -0.0003,
    l_hip_roll: 0.0334, l_hip_pitch: 0.9688, l_knee: 0.4303, l_ankle_pitch: -0.0814, l_ankle_roll: -0.0087, r_hip_yaw: 0.0099, r_hip_roll: 0.0541, r_hip_pitch: 0.9113, r_knee: 0.625, r_ankle_pitch: 0.1711,
    r_ankle_roll: -0.0318}
- beat: 5.375
  pose: {head_pan: -0.0674, head_tilt: -0.1261, l_shoulder_pitch: 1.3631, l_shoulder_roll: 0.4375, l_elbow: 1.5423, r_shoulder_pitch: 1.6765, r_shoulder_roll: -0.2057, r_elbow: 2.0065, l_hip_yaw: -0.047,
    l_hip_roll: 0.1069, l_hip_pitch: 0.9775, l_knee: 0.4343, l_ankle_pitch: -0.0892, l_ankle_roll: -0.0373, r_hip_yaw: -0.0376, r_hip_roll: 0.1261, r_hip_pitch: 0.8887, r_knee: 0.6183, r_ankle_pitch: 0.1846,
    r_ankle_roll: -0.0586}
- beat: 5.5
  pose: {head_pan: -0.0665, head_tilt: -0.1236, l_shoulder_pitch: 1.2991, l_shoulder_roll: 0.4494, l_elbow: 1.5689, r_shoulder_pitch: 1.6591, r_shoulder_roll: -0.2169, r_elbow: 2.0093, l_hip_yaw: -0.0869,
    l_hip_roll: 0.1752, l_hip_pitch: 0.9803, l_knee: 0.4437, l_ankle_pitch: -0.0897, l_ankle_roll: -0.0642, r_hip_yaw: -0.079, r_hip_roll: 0.1912, r_hip_pitch: 0.8579, r_knee: 0.6069, r_ankle_pitch: 0.1972,
    r_ankle_roll: -0.0819}
- beat: 5.625
  pose: {head_pan: -0.0677, head_tilt: -0.1234, l_shoulder_pitch: 1.2513, l_shoulder_roll: 0.4645, l_elbow: 1.5889, r_shoulder_pitch: 1.6499, r_shoulder_roll: -0.2268, r_elbow: 2.0139, l_hip_yaw: -0.1112,
    l_hip_roll: 0.2274, l_hip_pitch: 0.984, l_knee: 0.4546, l_ankle_pitch: -0.0869, l_ankle_roll: -0.0849, r_hip_yaw: -0.1051, r_hip_roll: 0.24, r_hip_pitch: 0.8328, r_knee: 0.5918, r_ankle_pitch: 0.203,
    r_ankle_roll: -0.0989}
- beat: 5.75
  pose: {head_pan: -0.069, head_tilt: -0.1262, l_shoulder_pitch: 1.225, l_shoulder_roll: 0.4744, l_elbow: 1.5956, r_shoulder_pitch: 1.6457, r_shoulder_roll: -0.2332, r_elbow: 2.018, l_hip_yaw: -0.1225,
    l_hip_roll: 0.2606, l_hip_pitch: 0.9895, l_knee: 0.4622, l_ankle_pitch: -0.085, l_ankle_roll: -0.0981, r_hip_yaw: -0.1175, r_hip_roll: 0.2708, r_hip_pitch: 0.819, r_knee: 0.5791, r_ankle_pitch: 0.2036,
    r_ankle_roll: -0.1093}
- beat: 5.875
  pose: {head_pan: -0.0694, head_tilt: -0.1286, l_shoulder_pitch: 1.2103, l_shoulder_roll: 0.4817, l_elbow: 1.5935, r_shoulder_pitch: 1.6451, r_shoulder_roll: -0.237, r_elbow: 2.0213, l_hip_yaw: -0.1263,
    l_hip_roll: 0.2775, l_hip_pitch: 0.9943, l_knee: 0.4653, l_ankle_pitch: -0.0849, l_ankle_roll: -0.1049, r_hip_yaw: -0.1219, r_hip_roll: 0.2863, r_hip_pitch: 0.8146, r_knee: 0.5718, r_ankle_pitch: 0.2024,
    r_ankle_roll: -0.1146}
- beat: 6
  pose: {head_pan: -0.0695, head_tilt: -0.1299, l_shoulder_pitch: 1.2012, l_shoulder_roll: 0.4883, l_elbow: 1.5889, r_shoulder_pitch: 1.6462, r_shoulder_roll: -0.2391, r_elbow: 2.0237, l_hip_yaw: -0.1267,
    l_hip_roll: 0.2858, l_hip_pitch: 0.9982, l_knee: 0.4667, l_ankle_pitch: -0.0853, l_ankle_roll: -0.1082, r_hip_yaw: -0.1226, r_hip_roll: 0.2939, r_hip_pitch: 0.8139, r_knee: 0.5673, r_ankle_pitch: 0.2008,
    r_ankle_roll: -0.1173}
- beat: 6.125
  pose: {head_pan: -0.0695, head_tilt: -0.1307, l_shoulder_pitch: 1.1946, l_shoulder_roll: 0.4943, l_elbow: 1.5833, r_shoulder_pitch: 1.648, r_shoulder_roll: -0.2402, r_elbow: 2.0253, l_hip_yaw: -0.1245,
    l_hip_roll: 0.2894, l_hip_pitch: 1.0015, l_knee: 0.4675, l_ankle_pitch: -0.0856, l_ankle_roll: -0.1097, r_hip_yaw: -0.1205, r_hip_roll: 0.2973, r_hip_pitch: 0.8149, r_knee: 0.5639, r_ankle_pitch: 0.1985,
    r_ankle_roll: -0.1185}
- beat: 6.25
  pose: {head_pan: -0.0691, head_tilt: -0.1311, l_shoulder_pitch: 1.1887, l_shoulder_roll: 0.4995, l_elbow: 1.5775, r_shoulder_pitch: 1.6502, r_shoulder_roll: -0.2402, r_elbow: 2.0265, l_hip_yaw: -0.119,
    l_hip_roll: 0.2876, l_hip_pitch: 1.0042, l_knee: 0.4683, l_ankle_pitch: -0.0854, l_ankle_roll: -0.1089, r_hip_yaw: -0.1148, r_hip_roll: 0.2959, r_hip_pitch: 0.8174, r_knee: 0.5608, r_ankle_pitch: 0.195,
    r_ankle_roll: -0.1181}
- beat: 6.375
  pose: {head_pan: -0.0685, head_tilt: -0.1315, l_shoulder_pitch: 1.1848, l_shoulder_roll: 0.5033, l_elbow: 1.5729, r_shoulder_pitch: 1.6526, r_shoulder_roll: -0.2394, r_elbow: 2.0282, l_hip_yaw: -0.1077,
    l_hip_roll: 0.2749, l_hip_pitch: 1.004, l_knee: 0.4697, l_ankle_pitch: -0.0832, l_ankle_roll: -0.1037, r_hip_yaw: -0.1029, r_hip_roll: 0.2845, r_hip_pitch: 0.821, r_knee: 0.5589, r_ankle_pitch: 0.1902,
    r_ankle_roll: -0.1144}
- beat: 6.5
  pose: {head_pan: -0.0683, head_tilt: -0.1323, l_shoulder_pitch: 1.1869, l_shoulder_roll: 0.5049, l_elbow: 1.568, r_shoulder_pitch: 1.6542, r_shoulder_roll: -0.2407, r_elbow: 2.0301, l_hip_yaw: -0.0927,
    l_hip_roll: 0.2511, l_hip_pitch: 0.9989, l_knee: 0.4717, l_ankle_pitch: -0.0786, l_ankle_roll: -0.094, r_hip_yaw: -0.0869, r_hip_roll: 0.2628, r_hip_pitch: 0.8239, r_knee: 0.5597, r_ankle_pitch: 0.1859,
    r_ankle_roll: -0.1069}
- beat: 6.625
  pose: {head_pan: -0.0678, head_tilt: -0.134, l_shoulder_pitch: 1.1947, l_shoulder_roll: 0.5023, l_elbow: 1.5652, r_shoulder_pitch: 1.6533, r_shoulder_roll: -0.2432, r_elbow: 2.0289, l_hip_yaw: -0.0778,
    l_hip_roll: 0.2237, l_hip_pitch: 0.9909, l_knee: 0.4734, l_ankle_pitch: -0.0731, l_ankle_roll: -0.0828, r_hip_yaw: -0.071, r_hip_roll: 0.2375, r_hip_pitch: 0.8257, r_knee: 0.5628, r_ankle_pitch: 0.1829,
    r_ankle_roll: -0.0981}
- beat: 6.75
  pose: {head_pan: -0.0675, head_tilt: -0.1367, l_shoulder_pitch: 1.2037, l_shoulder_roll: 0.4983, l_elbow: 1.5678, r_shoulder_pitch: 1.6493, r_shoulder_roll: -0.2432, r_elbow: 2.0264, l_hip_yaw: -0.0646,
    l_hip_roll: 0.2028, l_hip_pitch: 0.9852, l_knee: 0.4755, l_ankle_pitch: -0.0684, l_ankle_roll: -0.0742, r_hip_yaw: -0.0571, r_hip_roll: 0.2182, r_hip_pitch: 0.827, r_knee: 0.5639, r_ankle_pitch: 0.1798,
    r_ankle_roll: -0.0913}
- beat: 6.875
  pose: {head_pan: -0.0677, head_tilt: -0.1396, l_shoulder_pitch: 1.2109, l_shoulder_roll: 0.4953, l_elbow: 1.5721, r_shoulder_pitch: 1.6458, r_shoulder_roll: -0.2415, r_elbow: 2.0248, l_hip_yaw: -0.0542,
    l_hip_roll: 0.1896, l_hip_pitch: 0.9832, l_knee: 0.477, l_ankle_pitch: -0.0655, l_ankle_roll: -0.0689, r_hip_yaw: -0.0464, r_hip_roll: 0.2059, r_hip_pitch: 0.8291, r_knee: 0.5632, r_ankle_pitch: 0.1763,
    r_ankle_roll: -0.0869}
- beat: 7
  pose: {head_pan: -0.0677, head_tilt: -0.1413, l_shoulder_pitch: 1.216, l_shoulder_roll: 0.4938, l_elbow: 1.5748, r_shoulder_pitch: 1.6451, r_shoulder_roll: -0.2393, r_elbow: 2.0236, l_hip_yaw: -0.0464,
    l_hip_roll: 0.1796, l_hip_pitch: 0.983, l_knee: 0.4768, l_ankle_pitch: -0.0646, l_ankle_roll: -0.0649, r_hip_yaw: -0.0382, r_hip_roll: 0.1966, r_hip_pitch: 0.8328, r_knee: 0.563, r_ankle_pitch: 0.1732,
    r_ankle_roll: -0.0836}
- beat: 7.125
  pose: {head_pan: -0.0672, head_tilt: -0.1417, l_shoulder_pitch: 1.2203, l_shoulder_roll: 0.4938, l_elbow: 1.5753, r_shoulder_pitch: 1.6464, r_shoulder_roll: -0.2361, r_elbow: 2.0219, l_hip_yaw: -0.0395,
    l_hip_roll: 0.1694, l_hip_pitch: 0.9838, l_knee: 0.4745, l_ankle_pitch: -0.0655, l_ankle_roll: -0.0608, r_hip_yaw: -0.0311, r_hip_roll: 0.1869, r_hip_pitch: 0.8391, r_knee: 0.5642, r_ankle_pitch: 0.1703,
    r_ankle_roll: -0.0802}
- beat: 7.25
  pose: {head_pan: -0.0661, head_tilt: -0.1407, l_shoulder_pitch: 1.2242, l_shoulder_roll: 0.4947, l_elbow: 1.5727, r_shoulder_pitch: 1.6482, r_shoulder_roll: -0.2306, r_elbow: 2.0184, l_hip_yaw: -0.0329,
    l_hip_roll: 0.1557, l_hip_pitch: 0.9853, l_knee: 0.469, l_ankle_pitch: -0.0686, l_ankle_roll: -0.0556, r_hip_yaw: -0.024, r_hip_roll: 0.1739, r_hip_pitch: 0.8496, r_knee: 0.5682, r_ankle_pitch: 0.1678,
    r_ankle_roll: -0.0758}
- beat: 7.375
  pose: {head_pan: -0.0649, head_tilt: -0.1383, l_shoulder_pitch: 1.225, l_shoulder_roll: 0.4943, l_elbow: 1.5672, r_shoulder_pitch: 1.6455, r_shoulder_roll: -0.222, r_elbow: 2.012, l_hip_yaw: -0.0264,
    l_hip_roll: 0.1365, l_hip_pitch: 0.986, l_knee: 0.4603, l_ankle_pitch: -0.0733, l_ankle_roll: -0.0483, r_hip_yaw: -0.017, r_hip_roll: 0.1555, r_hip_pitch: 0.8637, r_knee: 0.5762, r_ankle_pitch: 0.1662,
    r_ankle_roll: -0.0694}
- beat: 7.5
  pose: {head_pan: -0.0647, head_tilt: -0.1362, l_shoulder_pitch: 1.218, l_shoulder_roll: 0.4889, l_elbow: 1.5629, r_shoulder_pitch: 1.6352, r_shoulder_roll: -0.2153, r_elbow: 2.0073, l_hip_yaw: -0.0191,
    l_hip_roll: 0.1134, l_hip_pitch: 0.9843, l_knee: 0.4523, l_ankle_pitch: -0.0766, l_ankle_roll: -0.0393, r_hip_yaw: -0.0093, r_hip_roll: 0.1333, r_hip_pitch: 0.8769, r_knee: 0.5856, r_ankle_pitch: 0.1655,
    r_ankle_roll: -0.0615}
- beat: 7.625
  pose: {head_pan: -0.0657, head_tilt: -0.1345, l_shoulder_pitch: 1.209, l_shoulder_roll: 0.479, l_elbow: 1.5602, r_shoulder_pitch: 1.6232, r_shoulder_roll: -0.2182, r_elbow: 2.0077, l_hip_yaw: -0.0117,
    l_hip_roll: 0.0933, l_hip_pitch: 0.981, l_knee: 0.4481, l_ankle_pitch: -0.0768, l_ankle_roll: -0.0314, r_hip_yaw: -0.0015, r_hip_roll: 0.1139, r_hip_pitch: 0.8846, r_knee: 0.5923, r_ankle_pitch: 0.1649,
    r_ankle_roll: -0.0543}
- beat: 7.75
  pose: {head_pan: -0.0665, head_tilt: -0.1325, l_shoulder_pitch: 1.2063, l_shoulder_roll: 0.4695, l_elbow: 1.5566, r_shoulder_pitch: 1.6178, r_shoulder_roll: -0.2253, r_elbow: 2.0071, l_hip_yaw: -0.0063,
    l_hip_roll: 0.0812, l_hip_pitch: 0.9775, l_knee: 0.4475, l_ankle_pitch: -0.075, l_ankle_roll: -0.0264, r_hip_yaw: 0.004, r_hip_roll: 0.1021, r_hip_pitch: 0.8864, r_knee: 0.5952, r_ankle_pitch: 0.1646,
    r_ankle_roll: -0.0497}
- beat: 7.875
  pose: {head_pan: -0.0671, head_tilt: -0.1308, l_shoulder_pitch: 1.2051, l_shoulder_roll: 0.4631, l_elbow: 1.5541, r_shoulder_pitch: 1.6181, r_shoulder_roll: -0.2296, r_elbow: 2.0055, l_hip_yaw: -0.0027,
    l_hip_roll: 0.0743, l_hip_pitch: 0.9732, l_knee: 0.449, l_ankle_pitch: -0.0721, l_ankle_roll: -0.0236, r_hip_yaw: 0.0076, r_hip_roll: 0.0954, r_hip_pitch: 0.8841, r_knee: 0.5962, r_ankle_pitch: 0.1651,
    r_ankle_roll: -0.0471}
- beat: 8
  pose: {head_pan: -0.0674, head_tilt: -0.1296, l_shoulder_pitch: 1.2026, l_shoulder_roll: 0.4597, l_elbow: 1.5534, r_shoulder_pitch: 1.6209, r_shoulder_roll: -0.2306, r_elbow: 2.005, l_hip_yaw: 0.0001,
    l_hip_roll: 0.0699, l_hip_pitch: 0.9678, l_knee: 0.4519, l_ankle_pitch: -0.068, l_ankle_roll: -0.0218, r_hip_yaw: 0.0104, r_hip_roll: 0.0911, r_hip_pitch: 0.8789, r_knee: 0.5963, r_ankle_pitch: 0.1662,
    r_ankle_roll: -0.0454}
- beat: 8.125
  pose: {head_pan: -0.0678, head_tilt: -0.1286, l_shoulder_pitch: 1.1985, l_shoulder_roll: 0.4585, l_elbow: 1.5538, r_shoulder_pitch: 1.6241, r_shoulder_roll: -0.2296, r_elbow: 2.0064, l_hip_yaw: 0.0031,
    l_hip_roll: 0.0657, l_hip_pitch: 0.9607, l_knee: 0.4561, l_ankle_pitch: -0.0625, l_ankle_roll: -0.0202, r_hip_yaw: 0.0133, r_hip_roll: 0.087, r_hip_pitch: 0.8713, r_knee: 0.5963, r_ankle_pitch: 0.168,
    r_ankle_roll: -0.0438}
- beat: 8.25
  pose: {head_pan: -0.0685, head_tilt: -0.128, l_shoulder_pitch: 1.1927, l_shoulder_roll: 0.4596, l_elbow: 1.5541, r_shoulder_pitch: 1.6271, r_shoulder_roll: -0.2268, r_elbow: 2.0103, l_hip_yaw: 0.0072,
    l_hip_roll: 0.0599, l_hip_pitch: 0.9501, l_knee: 0.4619, l_ankle_pitch: -0.0545, l_ankle_roll: -0.0179, r_hip_yaw: 0.0172, r_hip_roll: 0.0814, r_hip_pitch: 0.86, r_knee: 0.5965, r_ankle_pitch: 0.1709,
    r_ankle_roll: -0.0417}
- beat: 8.375
  pose: {head_pan: -0.0698, head_tilt: -0.129, l_shoulder_pitch: 1.188, l_shoulder_roll: 0.4629, l_elbow: 1.5515, r_shoulder_pitch: 1.6283, r_shoulder_roll: -0.2226, r_elbow: 2.0154, l_hip_yaw: 0.0126,
    l_hip_roll: 0.0511, l_hip_pitch: 0.9352, l_knee: 0.4691, l_ankle_pitch: -0.044, l_ankle_roll: -0.0146, r_hip_yaw: 0.0224, r_hip_roll: 0.0728, r_hip_pitch: 0.8454, r_knee: 0.5981, r_ankle_pitch: 0.1754,
    r_ankle_roll: -0.0385}
- beat: 8.5
  pose: {head_pan: -0.0717, head_tilt: -0.1314, l_shoulder_pitch: 1.1882, l_shoulder_roll: 0.4645, l_elbow: 1.5458, r_shoulder_pitch: 1.6279, r_shoulder_roll: -0.2184, r_elbow: 2.0195, l_hip_yaw: 0.0183,
    l_hip_roll: 0.0378, l_hip_pitch: 0.9187, l_knee: 0.4743, l_ankle_pitch: -0.0342, l_ankle_roll: -0.0097, r_hip_yaw: 0.0279, r_hip_roll: 0.0599, r_hip_pitch: 0.8326, r_knee: 0.6032, r_ankle_pitch: 0.1813,
    r_ankle_roll: -0.0337}
- beat: 8.625
  pose: {head_pan: -0.0738, head_tilt: -0.1312, l_shoulder_pitch: 1.189, l_shoulder_roll: 0.4577, l_elbow: 1.5457, r_shoulder_pitch: 1.6254, r_shoulder_roll: -0.2171, r_elbow: 2.0262, l_hip_yaw: 0.0222,
    l_hip_roll: 0.0225, l_hip_pitch: 0.9082, l_knee: 0.4732, l_ankle_pitch: -0.0304, l_ankle_roll: -0.0039, r_hip_yaw: 0.0317, r_hip_roll: 0.0447, r_hip_pitch: 0.8303, r_knee: 0.6112, r_ankle_pitch: 0.1859,
    r_ankle_roll: -0.028}
- beat: 8.75
  pose: {head_pan: -0.0753, head_tilt: -0.1293, l_shoulder_pitch: 1.1879, l_shoulder_roll: 0.4479, l_elbow: 1.5483, r_shoulder_pitch: 1.6219, r_shoulder_roll: -0.2189, r_elbow: 2.0332, l_hip_yaw: 0.0241,
    l_hip_roll: 0.0097, l_hip_pitch: 0.9056, l_knee: 0.4681, l_ankle_pitch: -0.032, l_ankle_roll: 0.001, r_hip_yaw: 0.0336, r_hip_roll: 0.032, r_hip_pitch: 0.8366, r_knee: 0.6187, r_ankle_pitch: 0.1878,
    r_ankle_roll: -0.0232}
- beat: 8.875
  pose: {head_pan: -0.0757, head_tilt: -0.128, l_shoulder_pitch: 1.1859, l_shoulder_roll: 0.4426, l_elbow: 1.5491, r_shoulder_pitch: 1.6201, r_shoulder_roll: -0.2202, r_elbow: 2.0363, l_hip_yaw: 0.0256,
    l_hip_roll: 0.0005, l_hip_pitch: 0.907, l_knee: 0.463, l_ankle_pitch: -0.0352, l_ankle_roll: 0.0045, r_hip_yaw: 0.0353, r_hip_roll: 0.0228, r_hip_pitch: 0.845, r_knee: 0.6237, r_ankle_pitch: 0.1876,
    r_ankle_roll: -0.0198}
- beat: 9
  pose: {head_pan: -0.076, head_tilt: -0.1276, l_shoulder_pitch: 1.1838, l_shoulder_roll: 0.4409, l_elbow: 1.5485, r_shoulder_pitch: 1.6185, r_shoulder_roll: -0.2208, r_elbow: 2.0365, l_hip_yaw: 0.0277,
    l_hip_roll: -0.0047, l_hip_pitch: 0.9103, l_knee: 0.4594, l_ankle_pitch: -0.0381, l_ankle_roll: 0.0065, r_hip_yaw: 0.0375, r_hip_roll: 0.0175, r_hip_pitch: 0.8524, r_knee: 0.6254, r_ankle_pitch: 0.1858,
    r_ankle_roll: -0.0178}
- beat: 9.125
  pose: {head_pan: -0.0765, head_tilt: -0.1279, l_shoulder_pitch: 1.1826, l_shoulder_roll: 0.4405, l_elbow: 1.5467, r_shoulder_pitch: 1.6155, r_shoulder_roll: -0.2219, r_elbow: 2.0354, l_hip_yaw: 0.0302,
    l_hip_roll: -0.0064, l_hip_pitch: 0.9153, l_knee: 0.4574, l_ankle_pitch: -0.0406, l_ankle_roll: 0.0072, r_hip_yaw: 0.0401, r_hip_roll: 0.0157, r_hip_pitch: 0.8588, r_knee: 0.6241, r_ankle_pitch: 0.1825,
    r_ankle_roll: -0.0171}
- beat: 9.25
  pose: {head_pan: -0.0775, head_tilt: -0.1288, l_shoulder_pitch: 1.1834, l_shoulder_roll: 0.4399, l_elbow: 1.5434, r_shoulder_pitch: 1.6101, r_shoulder_roll: -0.2254, r_elbow: 2.0331, l_hip_yaw: 0.0321,
    l_hip_roll: -0.0026, l_hip_pitch: 0.9227, l_knee: 0.457, l_ankle_pitch: -0.0434, l_ankle_roll: 0.0059, r_hip_yaw: 0.042, r_hip_roll: 0.0195, r_hip_pitch: 0.864, r_knee: 0.6191, r_ankle_pitch: 0.1776,
    r_ankle_roll: -0.0184}
- beat: 9.375
  pose: {head_pan: -0.0781, head_tilt: -0.1288, l_shoulder_pitch: 1.1859, l_shoulder_roll: 0.4384, l_elbow: 1.5416, r_shoulder_pitch: 1.6074, r_shoulder_roll: -0.232, r_elbow: 2.0299, l_hip_yaw: 0.0306,
    l_hip_roll: 0.0067, l_hip_pitch: 0.932, l_knee: 0.4566, l_ankle_pitch: -0.0473, l_ankle_roll: 0.0025, r_hip_yaw: 0.0406, r_hip_roll: 0.0288, r_hip_pitch: 0.8685, r_knee: 0.613, r_ankle_pitch: 0.1729,
    r_ankle_roll: -0.0217}
- beat: 9.5
  pose: {head_pan: -0.0774, head_tilt: -0.1276, l_shoulder_pitch: 1.1875, l_shoulder_roll: 0.438, l_elbow: 1.5489, r_shoulder_pitch: 1.6138, r_shoulder_roll: -0.2371, r_elbow: 2.0269, l_hip_yaw: 0.0243,
    l_hip_roll: 0.0175, l_hip_pitch: 0.9418, l_knee: 0.4534, l_ankle_pitch: -0.0536, l_ankle_roll: -0.0015, r_hip_yaw: 0.0346, r_hip_roll: 0.0395, r_hip_pitch: 0.8749, r_knee: 0.6103, r_ankle_pitch: 0.1704,
    r_ankle_roll: -0.0257}
- beat: 9.625
  pose: {head_pan: -0.076, head_tilt: -0.1288, l_shoulder_pitch: 1.1895, l_shoulder_roll: 0.4405, l_elbow: 1.5607, r_shoulder_pitch: 1.6172, r_shoulder_roll: -0.2366, r_elbow: 2.0235, l_hip_yaw: 0.0182,
    l_hip_roll: 0.0266, l_hip_pitch: 0.9509, l_knee: 0.4496, l_ankle_pitch: -0.0601, l_ankle_roll: -0.005, r_hip_yaw: 0.0285, r_hip_roll: 0.0485, r_hip_pitch: 0.882, r_knee: 0.6091, r_ankle_pitch: 0.1687,
    r_ankle_roll: -0.0292}
- beat: 9.75
  pose: {head_pan: -0.074, head_tilt: -0.1322, l_shoulder_pitch: 1.1932, l_shoulder_roll: 0.4453, l_elbow: 1.569, r_shoulder_pitch: 1.6156, r_shoulder_roll: -0.2338, r_elbow: 2.019, l_hip_yaw: 0.0148, l_hip_roll: 0.0331,
    l_hip_pitch: 0.9574, l_knee: 0.4473, l_ankle_pitch: -0.0643, l_ankle_roll: -0.0075, r_hip_yaw: 0.0252, r_hip_roll: 0.0549, r_hip_pitch: 0.8869, r_knee: 0.6077, r_ankle_pitch: 0.167, r_ankle_roll: -0.0317}
- beat: 9.875
  pose: {head_pan: -0.0725, head_tilt: -0.1347, l_shoulder_pitch: 1.1967, l_shoulder_roll: 0.4509, l_elbow: 1.5738, r_shoulder_pitch: 1.6149, r_shoulder_roll: -0.2319, r_elbow: 2.0151, l_hip_yaw: 0.0139,
    l_hip_roll: 0.0367, l_hip_pitch: 0.9615, l_knee: 0.4463, l_ankle_pitch: -0.0666, l_ankle_roll: -0.0089, r_hip_yaw: 0.0244, r_hip_roll: 0.0585, r_hip_pitch: 0.8899, r_knee: 0.6061, r_ankle_pitch: 0.1653,
    r_ankle_roll: -0.0331}
- beat: 10
  pose: {head_pan: -0.072, head_tilt: -0.1359, l_shoulder_pitch: 1.1993, l_shoulder_roll: 0.4561, l_elbow: 1.5766, r_shoulder_pitch: 1.6157, r_shoulder_roll: -0.2315, r_elbow: 2.0125, l_hip_yaw: 0.0143,
    l_hip_roll: 0.0384, l_hip_pitch: 0.9643, l_knee: 0.4458, l_ankle_pitch: -0.0678, l_ankle_roll: -0.0096, r_hip_yaw: 0.0248, r_hip_roll: 0.0601, r_hip_pitch: 0.892, r_knee: 0.6046, r_ankle_pitch: 0.1638,
    r_ankle_roll: -0.0337}
- beat: 10.125
  pose: {head_pan: -0.0719, head_tilt: -0.1365, l_shoulder_pitch: 1.2004, l_shoulder_roll: 0.461, l_elbow: 1.5778, r_shoulder_pitch: 1.6175, r_shoulder_roll: -0.2326, r_elbow: 2.0103, l_hip_yaw: 0.0152,
    l_hip_roll: 0.0384, l_hip_pitch: 0.9656, l_knee: 0.4456, l_ankle_pitch: -0.0683, l_ankle_roll: -0.0097, r_hip_yaw: 0.0258, r_hip_roll: 0.0601, r_hip_pitch: 0.8933, r_knee: 0.6037, r_ankle_pitch: 0.1627,
    r_ankle_roll: -0.0338}
- beat: 10.25
  pose: {head_pan: -0.0718, head_tilt: -0.1365, l_shoulder_pitch: 1.1971, l_shoulder_roll: 0.4664, l_elbow: 1.5774, r_shoulder_pitch: 1.6205, r_shoulder_roll: -0.2354, r_elbow: 2.0074, l_hip_yaw: 0.0163,
    l_hip_roll: 0.0354, l_hip_pitch: 0.964, l_knee: 0.4455, l_ankle_pitch: -0.0675, l_ankle_roll: -0.0086, r_hip_yaw: 0.0268, r_hip_roll: 0.0571, r_hip_pitch: 0.8931, r_knee: 0.6048, r_ankle_pitch: 0.1632,
    r_ankle_roll: -0.0327}
- beat: 10.375
  pose: {head_pan: -0.0704, head_tilt: -0.1351, l_shoulder_pitch: 1.1794, l_shoulder_roll: 0.4739, l_elbow: 1.5768, r_shoulder_pitch: 1.6257, r_shoulder_roll: -0.2387, r_elbow: 2.0029, l_hip_yaw: 0.017,
    l_hip_roll: 0.0254, l_hip_pitch: 0.9546, l_knee: 0.4455, l_ankle_pitch: -0.0638, l_ankle_roll: -0.0049, r_hip_yaw: 0.0274, r_hip_roll: 0.0473, r_hip_pitch: 0.8888, r_knee: 0.6115, r_ankle_pitch: 0.1682,
    r_ankle_roll: -0.0291}
- beat: 10.5
  pose: {head_pan: -0.0681, head_tilt: -0.1332, l_shoulder_pitch: 1.1513, l_shoulder_roll: 0.4873, l_elbow: 1.5787, r_shoulder_pitch: 1.6295, r_shoulder_roll: -0.2376, r_elbow: 1.9997, l_hip_yaw: 0.0189,
    l_hip_roll: 0.0112, l_hip_pitch: 0.9398, l_knee: 0.4469, l_ankle_pitch: -0.0571, l_ankle_roll: 0.0002, r_hip_yaw: 0.0292, r_hip_roll: 0.0332, r_hip_pitch: 0.8808, r_knee: 0.6204, r_ankle_pitch: 0.1757,
    r_ankle_roll: -0.0241}
- beat: 10.625
  pose: {head_pan: -0.0657, head_tilt: -0.1329, l_shoulder_pitch: 1.1304, l_shoulder_roll: 0.5016, l_elbow: 1.579, r_shoulder_pitch: 1.6258, r_shoulder_roll: -0.231, r_elbow: 1.9967, l_hip_yaw: 0.0222,
    l_hip_roll: 0.0014, l_hip_pitch: 0.9283, l_knee: 0.4495, l_ankle_pitch: -0.0507, l_ankle_roll: 0.0036, r_hip_yaw: 0.0323, r_hip_roll: 0.0236, r_hip_pitch: 0.8729, r_knee: 0.6253, r_ankle_pitch: 0.1806,
    r_ankle_roll: -0.0208}
- beat: 10.75
  pose: {head_pan: -0.0632, head_tilt: -0.1322, l_shoulder_pitch: 1.1167, l_shoulder_roll: 0.5078, l_elbow: 1.5778, r_shoulder_pitch: 1.6229, r_shoulder_roll: -0.2281, r_elbow: 1.9935, l_hip_yaw: 0.0234,
    l_hip_roll: -0.0038, l_hip_pitch: 0.9218, l_knee: 0.4508, l_ankle_pitch: -0.0473, l_ankle_roll: 0.0054, r_hip_yaw: 0.0334, r_hip_roll: 0.0185, r_hip_pitch: 0.8685, r_knee: 0.6283, r_ankle_pitch: 0.1836,
    r_ankle_roll: -0.019}
- beat: 10.875
  pose: {head_pan: -0.0618, head_tilt: -0.1313, l_shoulder_pitch: 1.1075, l_shoulder_roll: 0.5095, l_elbow: 1.5777, r_shoulder_pitch: 1.6241, r_shoulder_roll: -0.2313, r_elbow: 1.9923, l_hip_yaw: 0.0235,
    l_hip_roll: -0.0052, l_hip_pitch: 0.9191, l_knee: 0.4516, l_ankle_pitch: -0.0458, l_ankle_roll: 0.0059, r_hip_yaw: 0.0335, r_hip_roll: 0.017, r_hip_pitch: 0.8662, r_knee: 0.6294, r_ankle_pitch: 0.185,
    r_ankle_roll: -0.0184}
- beat: 11
  pose: {head_pan: -0.0615, head_tilt: -0.1311, l_shoulder_pitch: 1.1014, l_shoulder_roll: 0.5105, l_elbow: 1.5784, r_shoulder_pitch: 1.6245, r_shoulder_roll: -0.2358, r_elbow: 1.9923, l_hip_yaw: 0.0242,
    l_hip_roll: -0.004, l_hip_pitch: 0.9182, l_knee: 0.4533, l_ankle_pitch: -0.0443, l_ankle_roll: 0.0055, r_hip_yaw: 0.0342, r_hip_roll: 0.0182, r_hip_pitch: 0.8637, r_knee: 0.6279, r_ankle_pitch: 0.1849,
    r_ankle_roll: -0.0188}
- beat: 11.125
  pose: {head_pan: -0.062, head_tilt: -0.1317, l_shoulder_pitch: 1.0969, l_shoulder_roll: 0.5114, l_elbow: 1.58, r_shoulder_pitch: 1.6225, r_shoulder_roll: -0.2413, r_elbow: 1.9938, l_hip_yaw: 0.0261, l_hip_roll: -0.0002,
    l_hip_pitch: 0.9184, l_knee: 0.4568, l_ankle_pitch: -0.0421, l_ankle_roll: 0.0042, r_hip_yaw: 0.036, r_hip_roll: 0.022, r_hip_pitch: 0.8598, r_knee: 0.6234, r_ankle_pitch: 0.1833, r_ankle_roll: -0.0201}
- beat: 11.25
  pose: {head_pan: -0.064, head_tilt: -0.1335, l_shoulder_pitch: 1.0935, l_shoulder_roll: 0.5139, l_elbow: 1.5836, r_shoulder_pitch: 1.6152, r_shoulder_roll: -0.248, r_elbow: 1.9973, l_hip_yaw: 0.0309,
    l_hip_roll: 0.009, l_hip_pitch: 0.9203, l_knee: 0.4647, l_ankle_pitch: -0.0374, l_ankle_roll: 0.001, r_hip_yaw: 0.0407, r_hip_roll: 0.0311, r_hip_pitch: 0.8522, r_knee: 0.6127, r_ankle_pitch: 0.1789,
    r_ankle_roll: -0.0232}
- beat: 11.375
  pose: {head_pan: -0.069, head_tilt: -0.1372, l_shoulder_pitch: 1.0925, l_shoulder_roll: 0.5283, l_elbow: 1.5905, r_shoulder_pitch: 1.5933, r_shoulder_roll: -0.2501, r_elbow: 2.0013, l_hip_yaw: 0.0437,
    l_hip_roll: 0.0294, l_hip_pitch: 0.9262, l_knee: 0.4839, l_ankle_pitch: -0.0264, l_ankle_roll: -0.0065, r_hip_yaw: 0.0533, r_hip_roll: 0.051, r_hip_pitch: 0.8367, r_knee: 0.5883, r_ankle_pitch: 0.1679,
    r_ankle_roll: -0.0302}
- beat: 11.5
  pose: {head_pan: -0.0758, head_tilt: -0.1384, l_shoulder_pitch: 1.0999, l_shoulder_roll: 0.5649, l_elbow: 1.5961, r_shoulder_pitch: 1.5543, r_shoulder_roll: -0.2395, r_elbow: 2.0047, l_hip_yaw: 0.0665,
    l_hip_roll: 0.0594, l_hip_pitch: 0.938, l_knee: 0.5157, l_ankle_pitch: -0.0085, l_ankle_roll: -0.018, r_hip_yaw: 0.0757, r_hip_roll: 0.0801, r_hip_pitch: 0.8156, r_knee: 0.5512, r_ankle_pitch: 0.15,
    r_ankle_roll: -0.0407}
- beat: 11.625
  pose: {head_pan: -0.0792, head_tilt: -0.1306, l_shoulder_pitch: 1.1187, l_shoulder_roll: 0.6014, l_elbow: 1.5931, r_shoulder_pitch: 1.5252, r_shoulder_roll: -0.229, r_elbow: 2.0137, l_hip_yaw: 0.0856,
    l_hip_roll: 0.08, l_hip_pitch: 0.9504, l_knee: 0.5394, l_ankle_pitch: 0.0039, l_ankle_roll: -0.0261, r_hip_yaw: 0.0944, r_hip_roll: 0.0999, r_hip_pitch: 0.8046, r_knee: 0.5241, r_ankle_pitch: 0.1352,
    r_ankle_roll: -0.0479}
- beat: 11.75
  pose: {head_pan: -0.0786, head_tilt: -0.1187, l_shoulder_pitch: 1.1299, l_shoulder_roll: 0.6156, l_elbow: 1.5915, r_shoulder_pitch: 1.5233, r_shoulder_roll: -0.2248, r_elbow: 2.0221, l_hip_yaw: 0.0929,
    l_hip_roll: 0.0819, l_hip_pitch: 0.9572, l_knee: 0.543, l_ankle_pitch: 0.0047, l_ankle_roll: -0.0271, r_hip_yaw: 0.1017, r_hip_roll: 0.1015, r_hip_pitch: 0.8077, r_knee: 0.5169, r_ankle_pitch: 0.1289,
    r_ankle_roll: -0.0486}
- beat: 11.875
  pose: {head_pan: -0.0772, head_tilt: -0.1109, l_shoulder_pitch: 1.1307, l_shoulder_roll: 0.6147, l_elbow: 1.5934, r_shoulder_pitch: 1.5294, r_shoulder_roll: -0.2208, r_elbow: 2.025, l_hip_yaw: 0.0946,
    l_hip_roll: 0.0759, l_hip_pitch: 0.9593, l_knee: 0.5383, l_ankle_pitch: 0.0014, l_ankle_roll: -0.0249, r_hip_yaw: 0.1035, r_hip_roll: 0.0955, r_hip_pitch: 0.8143, r_knee: 0.5185, r_ankle_pitch: 0.1273,
    r_ankle_roll: -0.0465}
- beat: 12
  pose: {head_pan: -0.0759, head_tilt: -0.1073, l_shoulder_pitch: 1.1287, l_shoulder_roll: 0.6053, l_elbow: 1.5951, r_shoulder_pitch: 1.5357, r_shoulder_roll: -0.2182, r_elbow: 2.0259, l_hip_yaw: 0.0937,
    l_hip_roll: 0.068, l_hip_pitch: 0.9587, l_knee: 0.5316, l_ankle_pitch: -0.0025, l_ankle_roll: -0.0219, r_hip_yaw: 0.1027, r_hip_roll: 0.0879, r_hip_pitch: 0.8204, r_knee: 0.523, r_ankle_pitch: 0.128,
    r_ankle_roll: -0.0437}
- beat: 12.125
  pose: {head_pan: -0.0747, head_tilt: -0.1061, l_shoulder_pitch: 1.1269, l_shoulder_roll: 0.5895, l_elbow: 1.5959, r_shoulder_pitch: 1.5418, r_shoulder_roll: -0.2175, r_elbow: 2.0267, l_hip_yaw: 0.0912,
    l_hip_roll: 0.0595, l_hip_pitch: 0.9565, l_knee: 0.5239, l_ankle_pitch: -0.0067, l_ankle_roll: -0.0186, r_hip_yaw: 0.1003, r_hip_roll: 0.0796, r_hip_pitch: 0.8259, r_knee: 0.5294, r_ankle_pitch: 0.1301,
    r_ankle_roll: -0.0406}
- beat: 12.25
  pose: {head_pan: -0.0737, head_tilt: -0.1074, l_shoulder_pitch: 1.1258, l_shoulder_roll: 0.5643, l_elbow: 1.5961, r_shoulder_pitch: 1.5476, r_shoulder_roll: -0.2194, r_elbow: 2.0272, l_hip_yaw: 0.0865,
    l_hip_roll: 0.0503, l_hip_pitch: 0.9521, l_knee: 0.5155, l_ankle_pitch: -0.0109, l_ankle_roll: -0.0148, r_hip_yaw: 0.0958, r_hip_roll: 0.0707, r_hip_pitch: 0.8302, r_knee: 0.5381, r_ankle_pitch: 0.1341,
    r_ankle_roll: -0.0372}
- beat: 12.375
  pose: {head_pan: -0.0736, head_tilt: -0.111, l_shoulder_pitch: 1.1249, l_shoulder_roll: 0.5302, l_elbow: 1.5968, r_shoulder_pitch: 1.5522, r_shoulder_roll: -0.2242, r_elbow: 2.0256, l_hip_yaw: 0.0798,
    l_hip_roll: 0.0426, l_hip_pitch: 0.9448, l_knee: 0.5084, l_ankle_pitch: -0.0135, l_ankle_roll: -0.0114, r_hip_yaw: 0.0892, r_hip_roll: 0.0633, r_hip_pitch: 0.8309, r_knee: 0.548, r_ankle_pitch: 0.1405,
    r_ankle_roll: -0.0342}
- beat: 12.5
  pose: {head_pan: -0.0739, head_tilt: -0.1174, l_shoulder_pitch: 1.121, l_shoulder_roll: 0.4973, l_elbow: 1.5974, r_shoulder_pitch: 1.5583, r_shoulder_roll: -0.2297, r_elbow: 2.0189, l_hip_yaw: 0.0729,
    l_hip_roll: 0.0378, l_hip_pitch: 0.9339, l_knee: 0.5055, l_ankle_pitch: -0.0125, l_ankle_roll: -0.0092, r_hip_yaw: 0.0822, r_hip_roll: 0.0588, r_hip_pitch: 0.825, r_knee: 0.5574, r_ankle_pitch: 0.1487,
    r_ankle_roll: -0.0322}
- beat: 12.625
  pose: {head_pan: -0.0728, head_tilt: -0.1254, l_shoulder_pitch: 1.1076, l_shoulder_roll: 0.4834, l_elbow: 1.5969, r_shoulder_pitch: 1.5709, r_shoulder_roll: -0.2333, r_elbow: 2.0118, l_hip_yaw: 0.0685,
    l_hip_roll: 0.0327, l_hip_pitch: 0.9186, l_knee: 0.5066, l_ankle_pitch: -0.007, l_ankle_roll: -0.007, r_hip_yaw: 0.0777, r_hip_roll: 0.054, r_hip_pitch: 0.8133, r_knee: 0.5662, r_ankle_pitch: 0.1583,
    r_ankle_roll: -0.0302}
- beat: 12.75
  pose: {head_pan: -0.0708, head_tilt: -0.1309, l_shoulder_pitch: 1.0833, l_shoulder_roll: 0.4951, l_elbow: 1.5985, r_shoulder_pitch: 1.5934, r_shoulder_roll: -0.231, r_elbow: 2.0087, l_hip_yaw: 0.0705,
    l_hip_roll: 0.0241, l_hip_pitch: 0.9037, l_knee: 0.5091, l_ankle_pitch: 0.0002, l_ankle_roll: -0.0041, r_hip_yaw: 0.0794, r_hip_roll: 0.0455, r_hip_pitch: 0.8026, r_knee: 0.5729, r_ankle_pitch: 0.1655,
    r_ankle_roll: -0.0273}
- beat: 12.875
  pose: {head_pan: -0.0695, head_tilt: -0.1334, l_shoulder_pitch: 1.0573, l_shoulder_roll: 0.5159, l_elbow: 1.601, r_shoulder_pitch: 1.6208, r_shoulder_roll: -0.2235, r_elbow: 2.0052, l_hip_yaw: 0.077,
    l_hip_roll: 0.0132, l_hip_pitch: 0.8929, l_knee: 0.5107, l_ankle_pitch: 0.0063, l_ankle_roll: -0.0004, r_hip_yaw: 0.0857, r_hip_roll: 0.0346, r_hip_pitch: 0.7969, r_knee: 0.5774, r_ankle_pitch: 0.1692,
    r_ankle_roll: -0.0235}
- beat: 13
  pose: {head_pan: -0.0694, head_tilt: -0.1337, l_shoulder_pitch: 1.0354, l_shoulder_roll: 0.535, l_elbow: 1.6024, r_shoulder_pitch: 1.6487, r_shoulder_roll: -0.2144, r_elbow: 2.0008, l_hip_yaw: 0.085,
    l_hip_roll: 0.0004, l_hip_pitch: 0.8854, l_knee: 0.5101, l_ankle_pitch: 0.0099, l_ankle_roll: 0.0039, r_hip_yaw: 0.0936, r_hip_roll: 0.0216, r_hip_pitch: 0.7962, r_knee: 0.5816, r_ankle_pitch: 0.1707,
    r_ankle_roll: -0.019}
- beat: 13.125
  pose: {head_pan: -0.0705, head_tilt: -0.1323, l_shoulder_pitch: 1.0181, l_shoulder_roll: 0.5486, l_elbow: 1.6024, r_shoulder_pitch: 1.6768, r_shoulder_roll: -0.207, r_elbow: 1.9971, l_hip_yaw: 0.0928,
    l_hip_roll: -0.0161, l_hip_pitch: 0.8798, l_knee: 0.506, l_ankle_pitch: 0.0109, l_ankle_roll: 0.0097, r_hip_yaw: 0.1013, r_hip_roll: 0.0048, r_hip_pitch: 0.8006, r_knee: 0.5878, r_ankle_pitch: 0.1718,
    r_ankle_roll: -0.013}
- beat: 13.25
  pose: {head_pan: -0.0733, head_tilt: -0.1292, l_shoulder_pitch: 1.0054, l_shoulder_roll: 0.5526, l_elbow: 1.6022, r_shoulder_pitch: 1.7052, r_shoulder_roll: -0.205, r_elbow: 1.9955, l_hip_yaw: 0.0987,
    l_hip_roll: -0.0396, l_hip_pitch: 0.876, l_knee: 0.4958, l_ankle_pitch: 0.0075, l_ankle_roll: 0.0181, r_hip_yaw: 0.1071, r_hip_roll: -0.019, r_hip_pitch: 0.8131, r_knee: 0.5991, r_ankle_pitch: 0.1735,
    r_ankle_roll: -0.0042}
- beat: 13.375
  pose: {head_pan: -0.0762, head_tilt: -0.1256, l_shoulder_pitch: 0.9964, l_shoulder_roll: 0.5459, l_elbow: 1.6037, r_shoulder_pitch: 1.7286, r_shoulder_roll: -0.2103, r_elbow: 1.9961, l_hip_yaw: 0.0997,
    l_hip_roll: -0.0696, l_hip_pitch: 0.8749, l_knee: 0.4784, l_ankle_pitch: -0.0015, l_ankle_roll: 0.029, r_hip_yaw: 0.1081, r_hip_roll: -0.0495, r_hip_pitch: 0.8349, r_knee: 0.6176, r_ankle_pitch: 0.1771,
    r_ankle_roll: 0.0072}
- beat: 13.5
  pose: {head_pan: -0.076, head_tilt: -0.1259, l_shoulder_pitch: 0.9932, l_shoulder_roll: 0.5396, l_elbow: 1.6065, r_shoulder_pitch: 1.7373, r_shoulder_roll: -0.2181, r_elbow: 1.9975, l_hip_yaw: 0.0941,
    l_hip_roll: -0.0952, l_hip_pitch: 0.8762, l_knee: 0.4604, l_ankle_pitch: -0.0126, l_ankle_roll: 0.0384, r_hip_yaw: 0.1026, r_hip_roll: -0.0754, r_hip_pitch: 0.8581, r_knee: 0.6382, r_ankle_pitch: 0.1825,
    r_ankle_roll: 0.0169}
- beat: 13.625
  pose: {head_pan: -0.0734, head_tilt: -0.1295, l_shoulder_pitch: 0.9964, l_shoulder_roll: 0.5424, l_elbow: 1.6088, r_shoulder_pitch: 1.7402, r_shoulder_roll: -0.2217, r_elbow: 2.0007, l_hip_yaw: 0.0855,
    l_hip_roll: -0.1069, l_hip_pitch: 0.8772, l_knee: 0.4496, l_ankle_pitch: -0.0201, l_ankle_roll: 0.0426, r_hip_yaw: 0.0941, r_hip_roll: -0.0872, r_hip_pitch: 0.8715, r_knee: 0.6531, r_ankle_pitch: 0.1883,
    r_ankle_roll: 0.0211}
- beat: 13.75
  pose: {head_pan: -0.0696, head_tilt: -0.1334, l_shoulder_pitch: 0.9961, l_shoulder_roll: 0.5427, l_elbow: 1.6142, r_shoulder_pitch: 1.7448, r_shoulder_roll: -0.2233, r_elbow: 2.0074, l_hip_yaw: 0.0735,
    l_hip_roll: -0.1096, l_hip_pitch: 0.8767, l_knee: 0.4429, l_ankle_pitch: -0.0253, l_ankle_roll: 0.0435, r_hip_yaw: 0.0822, r_hip_roll: -0.0896, r_hip_pitch: 0.8773, r_knee: 0.6653, r_ankle_pitch: 0.1955,
    r_ankle_roll: 0.0217}
- beat: 13.875
  pose: {head_pan: -0.0655, head_tilt: -0.1365, l_shoulder_pitch: 0.9888, l_shoulder_roll: 0.5384, l_elbow: 1.6228, r_shoulder_pitch: 1.7494, r_shoulder_roll: -0.224, r_elbow: 2.0152, l_hip_yaw: 0.06, l_hip_roll: -0.1086,
    l_hip_pitch: 0.8755, l_knee: 0.4379, l_ankle_pitch: -0.0296, l_ankle_roll: 0.0431, r_hip_yaw: 0.0688, r_hip_roll: -0.0882, r_hip_pitch: 0.88, r_knee: 0.6764, r_ankle_pitch: 0.2035, r_ankle_roll: 0.0209}
- beat: 14
  pose: {head_pan: -0.0619, head_tilt: -0.1389, l_shoulder_pitch: 0.9773, l_shoulder_roll: 0.5331, l_elbow: 1.6317, r_shoulder_pitch: 1.753, r_shoulder_roll: -0.2236, r_elbow: 2.022, l_hip_yaw: 0.0464,
    l_hip_roll: -0.1058, l_hip_pitch: 0.8746, l_knee: 0.4338, l_ankle_pitch: -0.0335, l_ankle_roll: 0.0421, r_hip_yaw: 0.0554, r_hip_roll: -0.0851, r_hip_pitch: 0.8816, r_knee: 0.6862, r_ankle_pitch: 0.2111,
    r_ankle_roll: 0.0195}
- beat: 14.125
  pose: {head_pan: -0.0583, head_tilt: -0.1406, l_shoulder_pitch: 0.9616, l_shoulder_roll: 0.5284, l_elbow: 1.6412, r_shoulder_pitch: 1.756, r_shoulder_roll: -0.2224, r_elbow: 2.0283, l_hip_yaw: 0.0314,
    l_hip_roll: -0.1009, l_hip_pitch: 0.8743, l_knee: 0.4299, l_ankle_pitch: -0.0376, l_ankle_roll: 0.0402, r_hip_yaw: 0.0405, r_hip_roll: -0.0799, r_hip_pitch: 0.8827, r_knee: 0.6958, r_ankle_pitch: 0.219,
    r_ankle_roll: 0.0173}
- beat: 14.25
  pose: {head_pan: -0.0547, head_tilt: -0.1414, l_shoulder_pitch: 0.939, l_shoulder_roll: 0.5254, l_elbow: 1.6525, r_shoulder_pitch: 1.7593, r_shoulder_roll: -0.22, r_elbow: 2.0347, l_hip_yaw: 0.0119, l_hip_roll: -0.092,
    l_hip_pitch: 0.8753, l_knee: 0.4256, l_ankle_pitch: -0.0431, l_ankle_roll: 0.0369, r_hip_yaw: 0.0211, r_hip_roll: -0.0706, r_hip_pitch: 0.8838, r_knee: 0.7062, r_ankle_pitch: 0.2282, r_ankle_roll: 0.0135}
- beat: 14.375
  pose: {head_pan: -0.0518, head_tilt: -0.1408, l_shoulder_pitch: 0.907, l_shoulder_roll: 0.5262, l_elbow: 1.6638, r_shoulder_pitch: 1.7638, r_shoulder_roll: -0.2161, r_elbow: 2.0399, l_hip_yaw: -0.013,
    l_hip_roll: -0.0763, l_hip_pitch: 0.8791, l_knee: 0.4209, l_ankle_pitch: -0.0506, l_ankle_roll: 0.0309, r_hip_yaw: -0.0036, r_hip_roll: -0.0545, r_hip_pitch: 0.8851, r_knee: 0.7161, r_ankle_pitch: 0.238,
    r_ankle_roll: 0.0071}
- beat: 14.5
  pose: {head_pan: -0.0506, head_tilt: -0.1391, l_shoulder_pitch: 0.8681, l_shoulder_roll: 0.5313, l_elbow: 1.6691, r_shoulder_pitch: 1.7708, r_shoulder_roll: -0.2131, r_elbow: 2.0422, l_hip_yaw: -0.0405,
    l_hip_roll: -0.0546, l_hip_pitch: 0.8849, l_knee: 0.4168, l_ankle_pitch: -0.0588, l_ankle_roll: 0.0225, r_hip_yaw: -0.0309, r_hip_roll: -0.0326, r_hip_pitch: 0.8852, r_knee: 0.7238, r_ankle_pitch: 0.2475,
    r_ankle_roll: -0.0014}
- beat: 14.625
  pose: {head_pan: -0.0508, head_tilt: -0.1374, l_shoulder_pitch: 0.8318, l_shoulder_roll: 0.5383, l_elbow: 1.6651, r_shoulder_pitch: 1.7779, r_shoulder_roll: -0.2159, r_elbow: 2.043, l_hip_yaw: -0.066,
    l_hip_roll: -0.032, l_hip_pitch: 0.8891, l_knee: 0.4145, l_ankle_pitch: -0.0652, l_ankle_roll: 0.0138, r_hip_yaw: -0.0566, r_hip_roll: -0.0102, r_hip_pitch: 0.8819, r_knee: 0.7291, r_ankle_pitch: 0.2564,
    r_ankle_roll: -0.01}
- beat: 14.75
  pose: {head_pan: -0.0506, head_tilt: -0.1359, l_shoulder_pitch: 0.8049, l_shoulder_roll: 0.5442, l_elbow: 1.659, r_shoulder_pitch: 1.7805, r_shoulder_roll: -0.2221, r_elbow: 2.0424, l_hip_yaw: -0.0853,
    l_hip_roll: -0.0146, l_hip_pitch: 0.8904, l_knee: 0.4138, l_ankle_pitch: -0.0687, l_ankle_roll: 0.007, r_hip_yaw: -0.076, r_hip_roll: 0.0069, r_hip_pitch: 0.8766, r_knee: 0.7325, r_ankle_pitch: 0.2637,
    r_ankle_roll: -0.0164}
- beat: 14.875
  pose: {head_pan: -0.05, head_tilt: -0.1345, l_shoulder_pitch: 0.7874, l_shoulder_roll: 0.5482, l_elbow: 1.6579, r_shoulder_pitch: 1.7776, r_shoulder_roll: -0.228, r_elbow: 2.0417, l_hip_yaw: -0.0967,
    l_hip_roll: -0.0026, l_hip_pitch: 0.8904, l_knee: 0.4145, l_ankle_pitch: -0.0698, l_ankle_roll: 0.0024, r_hip_yaw: -0.0876, r_hip_roll: 0.0186, r_hip_pitch: 0.8711, r_knee: 0.7329, r_ankle_pitch: 0.268,
    r_ankle_roll: -0.0207}
- beat: 15
  pose: {head_pan: -0.0499, head_tilt: -0.133, l_shoulder_pitch: 0.778, l_shoulder_roll: 0.5517, l_elbow: 1.6607, r_shoulder_pitch: 1.7723, r_shoulder_roll: -0.2337, r_elbow: 2.0427, l_hip_yaw: -0.1034,
    l_hip_roll: 0.0076, l_hip_pitch: 0.891, l_knee: 0.4159, l_ankle_pitch: -0.0701, l_ankle_roll: -0.0015, r_hip_yaw: -0.0944, r_hip_roll: 0.0286, r_hip_pitch: 0.8662, r_knee: 0.7306, r_ankle_pitch: 0.2696,
    r_ankle_roll: -0.0243}
- beat: 15.125
  pose: {head_pan: -0.0502, head_tilt: -0.1315, l_shoulder_pitch: 0.7756, l_shoulder_roll: 0.5554, l_elbow: 1.6655, r_shoulder_pitch: 1.7658, r_shoulder_roll: -0.2405, r_elbow: 2.0451, l_hip_yaw: -0.1085,
    l_hip_roll: 0.0194, l_hip_pitch: 0.8928, l_knee: 0.4178, l_ankle_pitch: -0.0705, l_ankle_roll: -0.0059, r_hip_yaw: -0.0996, r_hip_roll: 0.0401, r_hip_pitch: 0.8613, r_knee: 0.7259, r_ankle_pitch: 0.2694,
    r_ankle_roll: -0.0284}
- beat: 15.25
  pose: {head_pan: -0.0503, head_tilt: -0.1301, l_shoulder_pitch: 0.7809, l_shoulder_roll: 0.5583, l_elbow: 1.6709, r_shoulder_pitch: 1.7583, r_shoulder_roll: -0.2483, r_elbow: 2.0469, l_hip_yaw: -0.1137,
    l_hip_roll: 0.0352, l_hip_pitch: 0.8964, l_knee: 0.4201, l_ankle_pitch: -0.0713, l_ankle_roll: -0.0117, r_hip_yaw: -0.105, r_hip_roll: 0.0555, r_hip_pitch: 0.8561, r_knee: 0.7185, r_ankle_pitch: 0.2678,
    r_ankle_roll: -0.0339}
- beat: 15.375
  pose: {head_pan: -0.0493, head_tilt: -0.129, l_shoulder_pitch: 0.7911, l_shoulder_roll: 0.5538, l_elbow: 1.6759, r_shoulder_pitch: 1.7532, r_shoulder_roll: -0.2535, r_elbow: 2.0452, l_hip_yaw: -0.1199,
    l_hip_roll: 0.0535, l_hip_pitch: 0.9011, l_knee: 0.4225, l_ankle_pitch: -0.0727, l_ankle_roll: -0.0186, r_hip_yaw: -0.1114, r_hip_roll: 0.0734, r_hip_pitch: 0.8506, r_knee: 0.71, r_ankle_pitch: 0.2658,
    r_ankle_roll: -0.0402}
- beat: 15.5
  pose: {head_pan: -0.0484, head_tilt: -0.1286, l_shoulder_pitch: 0.7993, l_shoulder_roll: 0.5422, l_elbow: 1.6812, r_shoulder_pitch: 1.7545, r_shoulder_roll: -0.2579, r_elbow: 2.045, l_hip_yaw: -0.1261,
    l_hip_roll: 0.073, l_hip_pitch: 0.9037, l_knee: 0.4271, l_ankle_pitch: -0.072, l_ankle_roll: -0.0258, r_hip_yaw: -0.1179, r_hip_roll: 0.0923, r_hip_pitch: 0.8409, r_knee: 0.6998, r_ankle_pitch: 0.2642,
    r_ankle_roll: -0.0467}
- beat: 15.625
  pose: {head_pan: -0.0485, head_tilt: -0.1294, l_shoulder_pitch: 0.8057, l_shoulder_roll: 0.5351, l_elbow: 1.6833, r_shoulder_pitch: 1.7625, r_shoulder_roll: -0.263, r_elbow: 2.0468, l_hip_yaw: -0.1317,
    l_hip_roll: 0.0938, l_hip_pitch: 0.9032, l_knee: 0.4349, l_ankle_pitch: -0.068, l_ankle_roll: -0.0335, r_hip_yaw: -0.1238, r_hip_roll: 0.1123, r_hip_pitch: 0.8251, r_knee: 0.6869, r_ankle_pitch: 0.2628,
    r_ankle_roll: -0.0535}
- beat: 15.75
  pose: {head_pan: -0.0485, head_tilt: -0.1307, l_shoulder_pitch: 0.8091, l_shoulder_roll: 0.5369, l_elbow: 1.682, r_shoulder_pitch: 1.7723, r_shoulder_roll: -0.2653, r_elbow: 2.0461, l_hip_yaw: -0.1359,
    l_hip_roll: 0.1125, l_hip_pitch: 0.9012, l_knee: 0.4438, l_ankle_pitch: -0.0626, l_ankle_roll: -0.0405, r_hip_yaw: -0.1284, r_hip_roll: 0.1302, r_hip_pitch: 0.808, r_knee: 0.6739, r_ankle_pitch: 0.2617,
    r_ankle_roll: -0.0597}
- beat: 15.875
  pose: {head_pan: -0.0487, head_tilt: -0.1321, l_shoulder_pitch: 0.8103, l_shoulder_roll: 0.541, l_elbow: 1.6794, r_shoulder_pitch: 1.7794, r_shoulder_roll: -0.2658, r_elbow: 2.0447, l_hip_yaw: -0.1386,
    l_hip_roll: 0.1256, l_hip_pitch: 0.8992, l_knee: 0.4509, l_ankle_pitch: -0.0579, l_ankle_roll: -0.0455, r_hip_yaw: -0.1314, r_hip_roll: 0.1428, r_hip_pitch: 0.7947, r_knee: 0.6644, r_ankle_pitch: 0.261,
    r_ankle_roll: -0.0641}
- beat: 16
  pose: {head_pan: -0.049, head_tilt: -0.1332, l_shoulder_pitch: 0.8107, l_shoulder_roll: 0.5437, l_elbow: 1.6773, r_shoulder_pitch: 1.7839, r_shoulder_roll: -0.2662, r_elbow: 2.044, l_hip_yaw: -0.1403,
    l_hip_roll: 0.1336, l_hip_pitch: 0.8977, l_knee: 0.4555, l_ankle_pitch: -0.0548, l_ankle_roll: -0.0486, r_hip_yaw: -0.1334, r_hip_roll: 0.1504, r_hip_pitch: 0.7863, r_knee: 0.6585, r_ankle_pitch: 0.2606,
    r_ankle_roll: -0.0667}
