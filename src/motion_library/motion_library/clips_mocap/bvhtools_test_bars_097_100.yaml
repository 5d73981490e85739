# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_097_100
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 97-100, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0263, head_tilt: -0.1735, l_shoulder_pitch: 0.731, l_shoulder_roll: 0.2018, l_elbow: 1.6642, r_shoulder_pitch: 1.4132, r_shoulder_roll: 0.2, r_elbow: 0.943, l_hip_yaw: -0.2612, l_hip_roll: 0.0407,
    l_hip_pitch: 0.4908, l_knee: 0.6966, l_ankle_pitch: 0.2152, l_ankle_roll: -0.0334, r_hip_yaw: -0.2614, r_hip_roll: 0.02, r_hip_pitch: 0.2176, r_knee: 0.6881, r_ankle_pitch: 0.4797, r_ankle_roll: -0.0127}
- beat: 0.125
  pose: {head_pan: -0.027, head_tilt: -0.1743, l_shoulder_pitch: 0.7276, l_shoulder_roll: 0.2046, l_elbow: 1.6678, r_shoulder_pitch: 1.413, r_shoulder_roll: 0.2, r_elbow: 0.9424, l_hip_yaw: -0.2657, l_hip_roll: 0.0411,
    l_hip_pitch: 0.4907, l_knee: 0.6974, l_ankle_pitch: 0.2153, l_ankle_roll: -0.0338, r_hip_yaw: -0.2659, r_hip_roll: 0.02, r_hip_pitch: 0.2155, r_knee: 0.6878, r_ankle_pitch: 0.4809, r_ankle_roll: -0.0127}
- beat: 0.25
  pose: {head_pan: -0.0285, head_tilt: -0.1759, l_shoulder_pitch: 0.7226, l_shoulder_roll: 0.2083, l_elbow: 1.6734, r_shoulder_pitch: 1.4133, r_shoulder_roll: 0.2, r_elbow: 0.9406, l_hip_yaw: -0.2725, l_hip_roll: 0.0423,
    l_hip_pitch: 0.4906, l_knee: 0.699, l_ankle_pitch: 0.2158, l_ankle_roll: -0.0346, r_hip_yaw: -0.2727, r_hip_roll: 0.0205, r_hip_pitch: 0.2117, r_knee: 0.687, r_ankle_pitch: 0.4826, r_ankle_roll: -0.0128}
- beat: 0.375
  pose: {head_pan: -0.0322, head_tilt: -0.1787, l_shoulder_pitch: 0.7148, l_shoulder_roll: 0.2119, l_elbow: 1.6819, r_shoulder_pitch: 1.4151, r_shoulder_roll: 0.2, r_elbow: 0.9363, l_hip_yaw: -0.2806, l_hip_roll: 0.0454,
    l_hip_pitch: 0.49, l_knee: 0.7032, l_ankle_pitch: 0.218, l_ankle_roll: -0.0361, r_hip_yaw: -0.2807, r_hip_roll: 0.0228, r_hip_pitch: 0.2052, r_knee: 0.6848, r_ankle_pitch: 0.4844, r_ankle_roll: -0.0135}
- beat: 0.5
  pose: {head_pan: -0.0392, head_tilt: -0.1827, l_shoulder_pitch: 0.698, l_shoulder_roll: 0.2167, l_elbow: 1.6975, r_shoulder_pitch: 1.4186, r_shoulder_roll: 0.2, r_elbow: 0.9295, l_hip_yaw: -0.2841, l_hip_roll: 0.0513,
    l_hip_pitch: 0.4884, l_knee: 0.7108, l_ankle_pitch: 0.2234, l_ankle_roll: -0.0384, r_hip_yaw: -0.2841, r_hip_roll: 0.0283, r_hip_pitch: 0.1963, r_knee: 0.6804, r_ankle_pitch: 0.485, r_ankle_roll: -0.0154}
- beat: 0.625
  pose: {head_pan: -0.0487, head_tilt: -0.1869, l_shoulder_pitch: 0.6733, l_shoulder_roll: 0.2228, l_elbow: 1.7208, r_shoulder_pitch: 1.4222, r_shoulder_roll: 0.2, r_elbow: 0.9257, l_hip_yaw: -0.2812, l_hip_roll: 0.0573,
    l_hip_pitch: 0.4872, l_knee: 0.7176, l_ankle_pitch: 0.2288, l_ankle_roll: -0.0403, r_hip_yaw: -0.2812, r_hip_roll: 0.0345, r_hip_pitch: 0.1907, r_knee: 0.6761, r_ankle_pitch: 0.4839, r_ankle_roll: -0.0175}
- beat: 0.75
  pose: {head_pan: -0.0573, head_tilt: -0.1906, l_shoulder_pitch: 0.6557, l_shoulder_roll: 0.2272, l_elbow: 1.7382, r_shoulder_pitch: 1.4232, r_shoulder_roll: 0.2, r_elbow: 0.9249, l_hip_yaw: -0.2777, l_hip_roll: 0.0604,
    l_hip_pitch: 0.4872, l_knee: 0.7204, l_ankle_pitch: 0.2312, l_ankle_roll: -0.0412, r_hip_yaw: -0.2776, r_hip_roll: 0.0379, r_hip_pitch: 0.1894, r_knee: 0.674, r_ankle_pitch: 0.4826, r_ankle_roll: -0.0187}
- beat: 0.875
  pose: {head_pan: -0.0623, head_tilt: -0.1928, l_shoulder_pitch: 0.6472, l_shoulder_roll: 0.2303, l_elbow: 1.7465, r_shoulder_pitch: 1.4231, r_shoulder_roll: 0.2, r_elbow: 0.9243, l_hip_yaw: -0.2756, l_hip_roll: 0.0614,
    l_hip_pitch: 0.4876, l_knee: 0.7209, l_ankle_pitch: 0.2317, l_ankle_roll: -0.0414, r_hip_yaw: -0.2756, r_hip_roll: 0.0391, r_hip_pitch: 0.19, r_knee: 0.6734, r_ankle_pitch: 0.4818, r_ankle_roll: -0.0191}
- beat: 1
  pose: {head_pan: -0.065, head_tilt: -0.1938, l_shoulder_pitch: 0.6432, l_shoulder_roll: 0.2322, l_elbow: 1.7502, r_shoulder_pitch: 1.4228, r_shoulder_roll: 0.2, r_elbow: 0.9237, l_hip_yaw: -0.2744, l_hip_roll: 0.0616,
    l_hip_pitch: 0.4879, l_knee: 0.7207, l_ankle_pitch: 0.2316, l_ankle_roll: -0.0414, r_hip_yaw: -0.2743, r_hip_roll: 0.0394, r_hip_pitch: 0.1908, r_knee: 0.6733, r_ankle_pitch: 0.4814, r_ankle_roll: -0.0193}
- beat: 1.125
  pose: {head_pan: -0.0674, head_tilt: -0.1947, l_shoulder_pitch: 0.6398, l_shoulder_roll: 0.234, l_elbow: 1.7532, r_shoulder_pitch: 1.4226, r_shoulder_roll: 0.2, r_elbow: 0.923, l_hip_yaw: -0.2731, l_hip_roll: 0.0617,
    l_hip_pitch: 0.4883, l_knee: 0.7202, l_ankle_pitch: 0.2313, l_ankle_roll: -0.0414, r_hip_yaw: -0.2731, r_hip_roll: 0.0396, r_hip_pitch: 0.1919, r_knee: 0.6734, r_ankle_pitch: 0.4809, r_ankle_roll: -0.0194}
- beat: 1.25
  pose: {head_pan: -0.0706, head_tilt: -0.1954, l_shoulder_pitch: 0.636, l_shoulder_roll: 0.2359, l_elbow: 1.7562, r_shoulder_pitch: 1.4224, r_shoulder_roll: 0.2, r_elbow: 0.9219, l_hip_yaw: -0.2705, l_hip_roll: 0.0613,
    l_hip_pitch: 0.4892, l_knee: 0.7187, l_ankle_pitch: 0.2303, l_ankle_roll: -0.0411, r_hip_yaw: -0.2705, r_hip_roll: 0.0395, r_hip_pitch: 0.1946, r_knee: 0.6738, r_ankle_pitch: 0.48, r_ankle_roll: -0.0194}
- beat: 1.375
  pose: {head_pan: -0.0742, head_tilt: -0.1956, l_shoulder_pitch: 0.6333, l_shoulder_roll: 0.2376, l_elbow: 1.7587, r_shoulder_pitch: 1.4234, r_shoulder_roll: 0.2, r_elbow: 0.9206, l_hip_yaw: -0.2637, l_hip_roll: 0.0603,
    l_hip_pitch: 0.4909, l_knee: 0.7155, l_ankle_pitch: 0.2284, l_ankle_roll: -0.0405, r_hip_yaw: -0.2637, r_hip_roll: 0.0392, r_hip_pitch: 0.2007, r_knee: 0.6747, r_ankle_pitch: 0.4777, r_ankle_roll: -0.0193}
- beat: 1.5
  pose: {head_pan: -0.0764, head_tilt: -0.1955, l_shoulder_pitch: 0.6346, l_shoulder_roll: 0.2407, l_elbow: 1.7605, r_shoulder_pitch: 1.4279, r_shoulder_roll: 0.2, r_elbow: 0.9189, l_hip_yaw: -0.2465, l_hip_roll: 0.0589,
    l_hip_pitch: 0.4934, l_knee: 0.7105, l_ankle_pitch: 0.2259, l_ankle_roll: -0.0391, r_hip_yaw: -0.2466, r_hip_roll: 0.0393, r_hip_pitch: 0.2123, r_knee: 0.676, r_ankle_pitch: 0.4724, r_ankle_roll: -0.0195}
- beat: 1.625
  pose: {head_pan: -0.0773, head_tilt: -0.1975, l_shoulder_pitch: 0.6399, l_shoulder_roll: 0.2435, l_elbow: 1.7595, r_shoulder_pitch: 1.4336, r_shoulder_roll: 0.2, r_elbow: 0.9169, l_hip_yaw: -0.2185, l_hip_roll: 0.0573,
    l_hip_pitch: 0.4958, l_knee: 0.7052, l_ankle_pitch: 0.2245, l_ankle_roll: -0.0373, r_hip_yaw: -0.2187, r_hip_roll: 0.04, r_hip_pitch: 0.2276, r_knee: 0.6769, r_ankle_pitch: 0.4643, r_ankle_roll: -0.02}
- beat: 1.75
  pose: {head_pan: -0.0783, head_tilt: -0.2016, l_shoulder_pitch: 0.6459, l_shoulder_roll: 0.2446, l_elbow: 1.755, r_shoulder_pitch: 1.4388, r_shoulder_roll: 0.2, r_elbow: 0.913, l_hip_yaw: -0.1888, l_hip_roll: 0.0566,
    l_hip_pitch: 0.4974, l_knee: 0.7018, l_ankle_pitch: 0.2246, l_ankle_roll: -0.0358, r_hip_yaw: -0.1891, r_hip_roll: 0.0414, r_hip_pitch: 0.2414, r_knee: 0.6768, r_ankle_pitch: 0.4557, r_ankle_roll: -0.0206}
- beat: 1.875
  pose: {head_pan: -0.0796, head_tilt: -0.2048, l_shoulder_pitch: 0.6504, l_shoulder_roll: 0.2449, l_elbow: 1.7502, r_shoulder_pitch: 1.4424, r_shoulder_roll: 0.2, r_elbow: 0.9082, l_hip_yaw: -0.167, l_hip_roll: 0.0564,
    l_hip_pitch: 0.4984, l_knee: 0.7001, l_ankle_pitch: 0.2254, l_ankle_roll: -0.0349, r_hip_yaw: -0.1673, r_hip_roll: 0.0426, r_hip_pitch: 0.2506, r_knee: 0.6763, r_ankle_pitch: 0.4493, r_ankle_roll: -0.021}
- beat: 2
  pose: {head_pan: -0.0805, head_tilt: -0.2066, l_shoulder_pitch: 0.6532, l_shoulder_roll: 0.2449, l_elbow: 1.7468, r_shoulder_pitch: 1.4444, r_shoulder_roll: 0.2, r_elbow: 0.9046, l_hip_yaw: -0.1535, l_hip_roll: 0.0563,
    l_hip_pitch: 0.4991, l_knee: 0.6993, l_ankle_pitch: 0.226, l_ankle_roll: -0.0343, r_hip_yaw: -0.1538, r_hip_roll: 0.0433, r_hip_pitch: 0.2562, r_knee: 0.6758, r_ankle_pitch: 0.4453, r_ankle_roll: -0.0213}
- beat: 2.125
  pose: {head_pan: -0.0815, head_tilt: -0.2083, l_shoulder_pitch: 0.6562, l_shoulder_roll: 0.2447, l_elbow: 1.7429, r_shoulder_pitch: 1.4461, r_shoulder_roll: 0.2, r_elbow: 0.9006, l_hip_yaw: -0.1395, l_hip_roll: 0.0564,
    l_hip_pitch: 0.4997, l_knee: 0.6986, l_ankle_pitch: 0.2267, l_ankle_roll: -0.0338, r_hip_yaw: -0.1398, r_hip_roll: 0.044, r_hip_pitch: 0.2619, r_knee: 0.6752, r_ankle_pitch: 0.4411, r_ankle_roll: -0.0215}
- beat: 2.25
  pose: {head_pan: -0.083, head_tilt: -0.2106, l_shoulder_pitch: 0.6614, l_shoulder_roll: 0.2442, l_elbow: 1.7361, r_shoulder_pitch: 1.4487, r_shoulder_roll: 0.2, r_elbow: 0.8945, l_hip_yaw: -0.1155, l_hip_roll: 0.0567,
    l_hip_pitch: 0.501, l_knee: 0.6977, l_ankle_pitch: 0.2281, l_ankle_roll: -0.0331, r_hip_yaw: -0.1158, r_hip_roll: 0.0454, r_hip_pitch: 0.2714, r_knee: 0.6738, r_ankle_pitch: 0.4338, r_ankle_roll: -0.0218}
- beat: 2.375
  pose: {head_pan: -0.0846, head_tilt: -0.2125, l_shoulder_pitch: 0.6695, l_shoulder_roll: 0.2432, l_elbow: 1.7267, r_shoulder_pitch: 1.4518, r_shoulder_roll: 0.2, r_elbow: 0.8899, l_hip_yaw: -0.0773, l_hip_roll: 0.0582,
    l_hip_pitch: 0.5035, l_knee: 0.6974, l_ankle_pitch: 0.231, l_ankle_roll: -0.0324, r_hip_yaw: -0.0777, r_hip_roll: 0.0483, r_hip_pitch: 0.286, r_knee: 0.6705, r_ankle_pitch: 0.4217, r_ankle_roll: -0.0224}
- beat: 2.5
  pose: {head_pan: -0.0855, head_tilt: -0.2133, l_shoulder_pitch: 0.6795, l_shoulder_roll: 0.2419, l_elbow: 1.7182, r_shoulder_pitch: 1.4555, r_shoulder_roll: 0.2, r_elbow: 0.8911, l_hip_yaw: -0.031, l_hip_roll: 0.0619,
    l_hip_pitch: 0.5074, l_knee: 0.699, l_ankle_pitch: 0.2356, l_ankle_roll: -0.0324, r_hip_yaw: -0.0314, r_hip_roll: 0.0528, r_hip_pitch: 0.3025, r_knee: 0.6648, r_ankle_pitch: 0.4063, r_ankle_roll: -0.0233}
- beat: 2.625
  pose: {head_pan: -0.086, head_tilt: -0.2135, l_shoulder_pitch: 0.6887, l_shoulder_roll: 0.2391, l_elbow: 1.7132, r_shoulder_pitch: 1.4594, r_shoulder_roll: 0.2, r_elbow: 0.8948, l_hip_yaw: 0.0081, l_hip_roll: 0.0661,
    l_hip_pitch: 0.5109, l_knee: 0.702, l_ankle_pitch: 0.2406, l_ankle_roll: -0.0329, r_hip_yaw: 0.0076, r_hip_roll: 0.0572, r_hip_pitch: 0.3153, r_knee: 0.6587, r_ankle_pitch: 0.3929, r_ankle_roll: -0.0239}
- beat: 2.75
  pose: {head_pan: -0.0863, head_tilt: -0.2125, l_shoulder_pitch: 0.6934, l_shoulder_roll: 0.238, l_elbow: 1.713, r_shoulder_pitch: 1.4633, r_shoulder_roll: 0.2, r_elbow: 0.8996, l_hip_yaw: 0.0322, l_hip_roll: 0.0687,
    l_hip_pitch: 0.513, l_knee: 0.7042, l_ankle_pitch: 0.2439, l_ankle_roll: -0.0333, r_hip_yaw: 0.0317, r_hip_roll: 0.0596, r_hip_pitch: 0.3227, r_knee: 0.6548, r_ankle_pitch: 0.3847, r_ankle_roll: -0.0241}
- beat: 2.875
  pose: {head_pan: -0.0865, head_tilt: -0.2104, l_shoulder_pitch: 0.6946, l_shoulder_roll: 0.2386, l_elbow: 1.7149, r_shoulder_pitch: 1.4658, r_shoulder_roll: 0.2, r_elbow: 0.9036, l_hip_yaw: 0.0437, l_hip_roll: 0.0695,
    l_hip_pitch: 0.5142, l_knee: 0.7049, l_ankle_pitch: 0.2453, l_ankle_roll: -0.0333, r_hip_yaw: 0.0432, r_hip_roll: 0.0602, r_hip_pitch: 0.3268, r_knee: 0.6531, r_ankle_pitch: 0.3808, r_ankle_roll: -0.0241}
- beat: 3
  pose: {head_pan: -0.0866, head_tilt: -0.2086, l_shoulder_pitch: 0.6948, l_shoulder_roll: 0.239, l_elbow: 1.7164, r_shoulder_pitch: 1.4673, r_shoulder_roll: 0.2, r_elbow: 0.9061, l_hip_yaw: 0.0494, l_hip_roll: 0.0696,
    l_hip_pitch: 0.5149, l_knee: 0.705, l_ankle_pitch: 0.2457, l_ankle_roll: -0.0333, r_hip_yaw: 0.0489, r_hip_roll: 0.0603, r_hip_pitch: 0.3291, r_knee: 0.6523, r_ankle_pitch: 0.3788, r_ankle_roll: -0.0239}
- beat: 3.125
  pose: {head_pan: -0.0867, head_tilt: -0.2065, l_shoulder_pitch: 0.6946, l_shoulder_roll: 0.2393, l_elbow: 1.718, r_shoulder_pitch: 1.4686, r_shoulder_roll: 0.2, r_elbow: 0.9088, l_hip_yaw: 0.0537, l_hip_roll: 0.0695,
    l_hip_pitch: 0.5155, l_knee: 0.7048, l_ankle_pitch: 0.2459, l_ankle_roll: -0.0332, r_hip_yaw: 0.0532, r_hip_roll: 0.0601, r_hip_pitch: 0.3311, r_knee: 0.6518, r_ankle_pitch: 0.3773, r_ankle_roll: -0.0237}
- beat: 3.25
  pose: {head_pan: -0.087, head_tilt: -0.2025, l_shoulder_pitch: 0.6935, l_shoulder_roll: 0.2396, l_elbow: 1.7206, r_shoulder_pitch: 1.4705, r_shoulder_roll: 0.2, r_elbow: 0.9129, l_hip_yaw: 0.0591, l_hip_roll: 0.069,
    l_hip_pitch: 0.5163, l_knee: 0.7044, l_ankle_pitch: 0.246, l_ankle_roll: -0.0329, r_hip_yaw: 0.0585, r_hip_roll: 0.0595, r_hip_pitch: 0.3337, r_knee: 0.6513, r_ankle_pitch: 0.3755, r_ankle_roll: -0.0234}
- beat: 3.375
  pose: {head_pan: -0.0876, head_tilt: -0.1958, l_shoulder_pitch: 0.6899, l_shoulder_roll: 0.2385, l_elbow: 1.7227, r_shoulder_pitch: 1.4714, r_shoulder_roll: 0.2, r_elbow: 0.9166, l_hip_yaw: 0.0609, l_hip_roll: 0.0682,
    l_hip_pitch: 0.5151, l_knee: 0.7044, l_ankle_pitch: 0.2468, l_ankle_roll: -0.0326, r_hip_yaw: 0.0604, r_hip_roll: 0.0587, r_hip_pitch: 0.3333, r_knee: 0.6517, r_ankle_pitch: 0.3758, r_ankle_roll: -0.023}
- beat: 3.5
  pose: {head_pan: -0.0888, head_tilt: -0.1863, l_shoulder_pitch: 0.6809, l_shoulder_roll: 0.2293, l_elbow: 1.7216, r_shoulder_pitch: 1.4637, r_shoulder_roll: 0.2, r_elbow: 0.9187, l_hip_yaw: 0.0516, l_hip_roll: 0.0658,
    l_hip_pitch: 0.507, l_knee: 0.7058, l_ankle_pitch: 0.2495, l_ankle_roll: -0.0317, r_hip_yaw: 0.0511, r_hip_roll: 0.0564, r_hip_pitch: 0.3232, r_knee: 0.6552, r_ankle_pitch: 0.3827, r_ankle_roll: -0.0224}
- beat: 3.625
  pose: {head_pan: -0.0903, head_tilt: -0.1746, l_shoulder_pitch: 0.6613, l_shoulder_roll: 0.2085, l_elbow: 1.7235, r_shoulder_pitch: 1.447, r_shoulder_roll: 0.2, r_elbow: 0.9242, l_hip_yaw: 0.035, l_hip_roll: 0.0572,
    l_hip_pitch: 0.4945, l_knee: 0.7045, l_ankle_pitch: 0.2514, l_ankle_roll: -0.0287, r_hip_yaw: 0.0346, r_hip_roll: 0.0483, r_hip_pitch: 0.3096, r_knee: 0.6629, r_ankle_pitch: 0.3947, r_ankle_roll: -0.0197}
- beat: 3.75
  pose: {head_pan: -0.091, head_tilt: -0.1667, l_shoulder_pitch: 0.6454, l_shoulder_roll: 0.1911, l_elbow: 1.7234, r_shoulder_pitch: 1.4362, r_shoulder_roll: 0.2, r_elbow: 0.9262, l_hip_yaw: 0.0223, l_hip_roll: 0.0481,
    l_hip_pitch: 0.4867, l_knee: 0.7007, l_ankle_pitch: 0.2504, l_ankle_roll: -0.0255, r_hip_yaw: 0.022, r_hip_roll: 0.0394, r_hip_pitch: 0.3029, r_knee: 0.6698, r_ankle_pitch: 0.4032, r_ankle_roll: -0.0168}
- beat: 3.875
  pose: {head_pan: -0.0904, head_tilt: -0.1632, l_shoulder_pitch: 0.6414, l_shoulder_roll: 0.1825, l_elbow: 1.719, r_shoulder_pitch: 1.4336, r_shoulder_roll: 0.2, r_elbow: 0.9238, l_hip_yaw: 0.0151, l_hip_roll: 0.0436,
    l_hip_pitch: 0.4842, l_knee: 0.6983, l_ankle_pitch: 0.2489, l_ankle_roll: -0.0239, r_hip_yaw: 0.0148, r_hip_roll: 0.035, r_hip_pitch: 0.3007, r_knee: 0.6731, r_ankle_pitch: 0.4071, r_ankle_roll: -0.0153}
- beat: 4
  pose: {head_pan: -0.0893, head_tilt: -0.1618, l_shoulder_pitch: 0.6426, l_shoulder_roll: 0.1785, l_elbow: 1.7148, r_shoulder_pitch: 1.4341, r_shoulder_roll: 0.2, r_elbow: 0.922, l_hip_yaw: 0.0114, l_hip_roll: 0.0419,
    l_hip_pitch: 0.4838, l_knee: 0.6971, l_ankle_pitch: 0.2478, l_ankle_roll: -0.0234, r_hip_yaw: 0.0111, r_hip_roll: 0.0334, r_hip_pitch: 0.3003, r_knee: 0.6743, r_ankle_pitch: 0.4085, r_ankle_roll: -0.0148}
- beat: 4.125
  pose: {head_pan: -0.0879, head_tilt: -0.1607, l_shoulder_pitch: 0.645, l_shoulder_roll: 0.1749, l_elbow: 1.7107, r_shoulder_pitch: 1.4353, r_shoulder_roll: 0.2, r_elbow: 0.9205, l_hip_yaw: 0.0082, l_hip_roll: 0.0406,
    l_hip_pitch: 0.4839, l_knee: 0.696, l_ankle_pitch: 0.2466, l_ankle_roll: -0.0229, r_hip_yaw: 0.0079, r_hip_roll: 0.0321, r_hip_pitch: 0.3002, r_knee: 0.6753, r_ankle_pitch: 0.4095, r_ankle_roll: -0.0144}
- beat: 4.25
  pose: {head_pan: -0.085, head_tilt: -0.1596, l_shoulder_pitch: 0.6512, l_shoulder_roll: 0.1698, l_elbow: 1.7048, r_shoulder_pitch: 1.4396, r_shoulder_roll: 0.2, r_elbow: 0.9195, l_hip_yaw: 0.0046, l_hip_roll: 0.0394,
    l_hip_pitch: 0.485, l_knee: 0.6944, l_ankle_pitch: 0.2447, l_ankle_roll: -0.0225, r_hip_yaw: 0.0043, r_hip_roll: 0.0309, r_hip_pitch: 0.3013, r_knee: 0.6761, r_ankle_pitch: 0.4101, r_ankle_roll: -0.014}
- beat: 4.375
  pose: {head_pan: -0.0803, head_tilt: -0.1599, l_shoulder_pitch: 0.6626, l_shoulder_roll: 0.1648, l_elbow: 1.6995, r_shoulder_pitch: 1.45, r_shoulder_roll: 0.2, r_elbow: 0.9202, l_hip_yaw: 0.0046, l_hip_roll: 0.0387,
    l_hip_pitch: 0.4878, l_knee: 0.6924, l_ankle_pitch: 0.2423, l_ankle_roll: -0.0222, r_hip_yaw: 0.0042, r_hip_roll: 0.0302, r_hip_pitch: 0.3052, r_knee: 0.6762, r_ankle_pitch: 0.4087, r_ankle_roll: -0.0137}
- beat: 4.5
  pose: {head_pan: -0.077, head_tilt: -0.1641, l_shoulder_pitch: 0.675, l_shoulder_roll: 0.1619, l_elbow: 1.6949, r_shoulder_pitch: 1.4601, r_shoulder_roll: 0.2, r_elbow: 0.9204, l_hip_yaw: 0.013, l_hip_roll: 0.0372,
    l_hip_pitch: 0.4903, l_knee: 0.69, l_ankle_pitch: 0.2407, l_ankle_roll: -0.0215, r_hip_yaw: 0.0127, r_hip_roll: 0.0287, r_hip_pitch: 0.3119, r_knee: 0.6762, r_ankle_pitch: 0.4053, r_ankle_roll: -0.013}
- beat: 4.625
  pose: {head_pan: -0.0757, head_tilt: -0.1703, l_shoulder_pitch: 0.6766, l_shoulder_roll: 0.1621, l_elbow: 1.6943, r_shoulder_pitch: 1.4611, r_shoulder_roll: 0.2, r_elbow: 0.9214, l_hip_yaw: 0.03, l_hip_roll: 0.0336,
    l_hip_pitch: 0.4889, l_knee: 0.6881, l_ankle_pitch: 0.2418, l_ankle_roll: -0.0199, r_hip_yaw: 0.0297, r_hip_roll: 0.025, r_hip_pitch: 0.318, r_knee: 0.677, r_ankle_pitch: 0.4016, r_ankle_roll: -0.0113}
- beat: 4.75
  pose: {head_pan: -0.0759, head_tilt: -0.1754, l_shoulder_pitch: 0.6725, l_shoulder_roll: 0.1644, l_elbow: 1.6974, r_shoulder_pitch: 1.4586, r_shoulder_roll: 0.2, r_elbow: 0.9222, l_hip_yaw: 0.0505, l_hip_roll: 0.0313,
    l_hip_pitch: 0.4851, l_knee: 0.6884, l_ankle_pitch: 0.2456, l_ankle_roll: -0.0187, r_hip_yaw: 0.0501, r_hip_roll: 0.0224, r_hip_pitch: 0.3214, r_knee: 0.6772, r_ankle_pitch: 0.398, r_ankle_roll: -0.0098}
- beat: 4.875
  pose: {head_pan: -0.0766, head_tilt: -0.1791, l_shoulder_pitch: 0.6709, l_shoulder_roll: 0.1665, l_elbow: 1.6995, r_shoulder_pitch: 1.4572, r_shoulder_roll: 0.2, r_elbow: 0.9218, l_hip_yaw: 0.0659, l_hip_roll: 0.0307,
    l_hip_pitch: 0.482, l_knee: 0.6896, l_ankle_pitch: 0.2492, l_ankle_roll: -0.0183, r_hip_yaw: 0.0655, r_hip_roll: 0.0215, r_hip_pitch: 0.3231, r_knee: 0.6767, r_ankle_pitch: 0.3953, r_ankle_roll: -0.0091}
- beat: 5
  pose: {head_pan: -0.0772, head_tilt: -0.1813, l_shoulder_pitch: 0.6711, l_shoulder_roll: 0.1679, l_elbow: 1.7007, r_shoulder_pitch: 1.4572, r_shoulder_roll: 0.2, r_elbow: 0.9214, l_hip_yaw: 0.0756, l_hip_roll: 0.0308,
    l_hip_pitch: 0.4803, l_knee: 0.6906, l_ankle_pitch: 0.2515, l_ankle_roll: -0.0182, r_hip_yaw: 0.0753, r_hip_roll: 0.0213, r_hip_pitch: 0.3241, r_knee: 0.6761, r_ankle_pitch: 0.3933, r_ankle_roll: -0.0087}
- beat: 5.125
  pose: {head_pan: -0.078, head_tilt: -0.1835, l_shoulder_pitch: 0.6721, l_shoulder_roll: 0.1694, l_elbow: 1.7019, r_shoulder_pitch: 1.4578, r_shoulder_roll: 0.2, r_elbow: 0.9211, l_hip_yaw: 0.0857, l_hip_roll: 0.0311,
    l_hip_pitch: 0.4788, l_knee: 0.6917, l_ankle_pitch: 0.2539, l_ankle_roll: -0.0182, r_hip_yaw: 0.0853, r_hip_roll: 0.0213, r_hip_pitch: 0.3252, r_knee: 0.6754, r_ankle_pitch: 0.3912, r_ankle_roll: -0.0084}
- beat: 5.25
  pose: {head_pan: -0.0796, head_tilt: -0.1868, l_shoulder_pitch: 0.676, l_shoulder_roll: 0.1719, l_elbow: 1.7044, r_shoulder_pitch: 1.4611, r_shoulder_roll: 0.2, r_elbow: 0.9209, l_hip_yaw: 0.1028, l_hip_roll: 0.0319,
    l_hip_pitch: 0.4772, l_knee: 0.6934, l_ankle_pitch: 0.2575, l_ankle_roll: -0.0183, r_hip_yaw: 0.1024, r_hip_roll: 0.0216, r_hip_pitch: 0.328, r_knee: 0.6738, r_ankle_pitch: 0.3871, r_ankle_roll: -0.008}
- beat: 5.375
  pose: {head_pan: -0.0818, head_tilt: -0.1909, l_shoulder_pitch: 0.6827, l_shoulder_roll: 0.1746, l_elbow: 1.7112, r_shoulder_pitch: 1.4694, r_shoulder_roll: 0.2, r_elbow: 0.9214, l_hip_yaw: 0.1292, l_hip_roll: 0.032,
    l_hip_pitch: 0.4764, l_knee: 0.6944, l_ankle_pitch: 0.2614, l_ankle_roll: -0.0181, r_hip_yaw: 0.1287, r_hip_roll: 0.0205, r_hip_pitch: 0.3349, r_knee: 0.6716, r_ankle_pitch: 0.3801, r_ankle_roll: -0.0067}
- beat: 5.5
  pose: {head_pan: -0.084, head_tilt: -0.1952, l_shoulder_pitch: 0.6807, l_shoulder_roll: 0.1793, l_elbow: 1.728, r_shoulder_pitch: 1.4767, r_shoulder_roll: 0.2, r_elbow: 0.9226, l_hip_yaw: 0.1589, l_hip_roll: 0.0274,
    l_hip_pitch: 0.4774, l_knee: 0.6917, l_ankle_pitch: 0.2627, l_ankle_roll: -0.0164, r_hip_yaw: 0.1583, r_hip_roll: 0.0145, r_hip_pitch: 0.3474, r_knee: 0.6708, r_ankle_pitch: 0.3718, r_ankle_roll: -0.0035}
- beat: 5.625
  pose: {head_pan: -0.0868, head_tilt: -0.1985, l_shoulder_pitch: 0.6721, l_shoulder_roll: 0.1946, l_elbow: 1.7488, r_shoulder_pitch: 1.4812, r_shoulder_roll: 0.2, r_elbow: 0.9242, l_hip_yaw: 0.1809, l_hip_roll: 0.0231,
    l_hip_pitch: 0.4828, l_knee: 0.6878, l_ankle_pitch: 0.2609, l_ankle_roll: -0.015, r_hip_yaw: 0.1801, r_hip_roll: 0.009, r_hip_pitch: 0.3617, r_knee: 0.6691, r_ankle_pitch: 0.3633, r_ankle_roll: -0.0008}
- beat: 5.75
  pose: {head_pan: -0.0885, head_tilt: -0.1998, l_shoulder_pitch: 0.6698, l_shoulder_roll: 0.2086, l_elbow: 1.7627, r_shoulder_pitch: 1.4865, r_shoulder_roll: 0.2, r_elbow: 0.924, l_hip_yaw: 0.1891, l_hip_roll: 0.023,
    l_hip_pitch: 0.4894, l_knee: 0.6862, l_ankle_pitch: 0.2586, l_ankle_roll: -0.0151, r_hip_yaw: 0.1881, r_hip_roll: 0.0084, r_hip_pitch: 0.3705, r_knee: 0.6663, r_ankle_pitch: 0.3576, r_ankle_roll: -0.0005}
- beat: 5.875
  pose: {head_pan: -0.0889, head_tilt: -0.2006, l_shoulder_pitch: 0.6683, l_shoulder_roll: 0.2132, l_elbow: 1.7713, r_shoulder_pitch: 1.4886, r_shoulder_roll: 0.2, r_elbow: 0.9252, l_hip_yaw: 0.19, l_hip_roll: 0.0241,
    l_hip_pitch: 0.4918, l_knee: 0.6863, l_ankle_pitch: 0.258, l_ankle_roll: -0.0156, r_hip_yaw: 0.1891, r_hip_roll: 0.0094, r_hip_pitch: 0.3724, r_knee: 0.665, r_ankle_pitch: 0.356, r_ankle_roll: -0.0009}
- beat: 6
  pose: {head_pan: -0.089, head_tilt: -0.2011, l_shoulder_pitch: 0.6663, l_shoulder_roll: 0.2143, l_elbow: 1.7767, r_shoulder_pitch: 1.4891, r_shoulder_roll: 0.2, r_elbow: 0.9267, l_hip_yaw: 0.1894, l_hip_roll: 0.025,
    l_hip_pitch: 0.492, l_knee: 0.6869, l_ankle_pitch: 0.2583, l_ankle_roll: -0.0159, r_hip_yaw: 0.1884, r_hip_roll: 0.0103, r_hip_pitch: 0.3719, r_knee: 0.6645, r_ankle_pitch: 0.356, r_ankle_roll: -0.0012}
- beat: 6.125
  pose: {head_pan: -0.0891, head_tilt: -0.2016, l_shoulder_pitch: 0.6631, l_shoulder_roll: 0.2143, l_elbow: 1.7825, r_shoulder_pitch: 1.4889, r_shoulder_roll: 0.2, r_elbow: 0.9289, l_hip_yaw: 0.188, l_hip_roll: 0.0259,
    l_hip_pitch: 0.4912, l_knee: 0.6878, l_ankle_pitch: 0.2591, l_ankle_roll: -0.0162, r_hip_yaw: 0.1871, r_hip_roll: 0.0114, r_hip_pitch: 0.3701, r_knee: 0.6644, r_ankle_pitch: 0.3568, r_ankle_roll: -0.0016}
- beat: 6.25
  pose: {head_pan: -0.0894, head_tilt: -0.2021, l_shoulder_pitch: 0.6549, l_shoulder_roll: 0.2137, l_elbow: 1.7924, r_shoulder_pitch: 1.4867, r_shoulder_roll: 0.2, r_elbow: 0.933, l_hip_yaw: 0.1843, l_hip_roll: 0.0278,
    l_hip_pitch: 0.4872, l_knee: 0.69, l_ankle_pitch: 0.2616, l_ankle_roll: -0.0169, r_hip_yaw: 0.1835, r_hip_roll: 0.0134, r_hip_pitch: 0.364, r_knee: 0.665, r_ankle_pitch: 0.3598, r_ankle_roll: -0.0025}
- beat: 6.375
  pose: {head_pan: -0.0907, head_tilt: -0.2016, l_shoulder_pitch: 0.6384, l_shoulder_roll: 0.2144, l_elbow: 1.8063, r_shoulder_pitch: 1.479, r_shoulder_roll: 0.2, r_elbow: 0.9389, l_hip_yaw: 0.1753, l_hip_roll: 0.0314,
    l_hip_pitch: 0.4773, l_knee: 0.695, l_ankle_pitch: 0.2675, l_ankle_roll: -0.0182, r_hip_yaw: 0.1746, r_hip_roll: 0.0176, r_hip_pitch: 0.3494, r_knee: 0.6669, r_ankle_pitch: 0.3673, r_ankle_roll: -0.0043}
- beat: 6.5
  pose: {head_pan: -0.0932, head_tilt: -0.1986, l_shoulder_pitch: 0.6188, l_shoulder_roll: 0.2122, l_elbow: 1.8194, r_shoulder_pitch: 1.4665, r_shoulder_roll: 0.2, r_elbow: 0.9467, l_hip_yaw: 0.1585, l_hip_roll: 0.0358,
    l_hip_pitch: 0.4647, l_knee: 0.7015, l_ankle_pitch: 0.2745, l_ankle_roll: -0.0198, r_hip_yaw: 0.1581, r_hip_roll: 0.0229, r_hip_pitch: 0.3291, r_knee: 0.6697, r_ankle_pitch: 0.3783, r_ankle_roll: -0.0068}
- beat: 6.625
  pose: {head_pan: -0.095, head_tilt: -0.195, l_shoulder_pitch: 0.6069, l_shoulder_roll: 0.2052, l_elbow: 1.8227, r_shoulder_pitch: 1.4564, r_shoulder_roll: 0.2, r_elbow: 0.9462, l_hip_yaw: 0.1372, l_hip_roll: 0.0392,
    l_hip_pitch: 0.4558, l_knee: 0.7067, l_ankle_pitch: 0.2787, l_ankle_roll: -0.021, r_hip_yaw: 0.1369, r_hip_roll: 0.0273, r_hip_pitch: 0.3111, r_knee: 0.6719, r_ankle_pitch: 0.3885, r_ankle_roll: -0.0091}
- beat: 6.75
  pose: {head_pan: -0.0958, head_tilt: -0.1922, l_shoulder_pitch: 0.6056, l_shoulder_roll: 0.2028, l_elbow: 1.8184, r_shoulder_pitch: 1.4508, r_shoulder_roll: 0.2, r_elbow: 0.9407, l_hip_yaw: 0.1189, l_hip_roll: 0.0426,
    l_hip_pitch: 0.4525, l_knee: 0.7104, l_ankle_pitch: 0.2803, l_ankle_roll: -0.0222, r_hip_yaw: 0.1187, r_hip_roll: 0.0315, r_hip_pitch: 0.2997, r_knee: 0.6722, r_ankle_pitch: 0.3948, r_ankle_roll: -0.0112}
- beat: 6.875
  pose: {head_pan: -0.096, head_tilt: -0.1901, l_shoulder_pitch: 0.6073, l_shoulder_roll: 0.2035, l_elbow: 1.8158, r_shoulder_pitch: 1.4482, r_shoulder_roll: 0.2, r_elbow: 0.9388, l_hip_yaw: 0.1075, l_hip_roll: 0.045,
    l_hip_pitch: 0.4524, l_knee: 0.7125, l_ankle_pitch: 0.2803, l_ankle_roll: -0.0232, r_hip_yaw: 0.1073, r_hip_roll: 0.0343, r_hip_pitch: 0.2943, r_knee: 0.6717, r_ankle_pitch: 0.3977, r_ankle_roll: -0.0126}
- beat: 7
  pose: {head_pan: -0.096, head_tilt: -0.1887, l_shoulder_pitch: 0.6084, l_shoulder_roll: 0.2042, l_elbow: 1.8147, r_shoulder_pitch: 1.4467, r_shoulder_roll: 0.2, r_elbow: 0.9385, l_hip_yaw: 0.1009, l_hip_roll: 0.0463,
    l_hip_pitch: 0.4528, l_knee: 0.7135, l_ankle_pitch: 0.2801, l_ankle_roll: -0.0238, r_hip_yaw: 0.1007, r_hip_roll: 0.0359, r_hip_pitch: 0.2917, r_knee: 0.6714, r_ankle_pitch: 0.3991, r_ankle_roll: -0.0133}
- beat: 7.125
  pose: {head_pan: -0.0959, head_tilt: -0.1873, l_shoulder_pitch: 0.6091, l_shoulder_roll: 0.205, l_elbow: 1.8142, r_shoulder_pitch: 1.4451, r_shoulder_roll: 0.2, r_elbow: 0.9388, l_hip_yaw: 0.0947, l_hip_roll: 0.0474,
    l_hip_pitch: 0.4538, l_knee: 0.714, l_ankle_pitch: 0.2794, l_ankle_roll: -0.0242, r_hip_yaw: 0.0945, r_hip_roll: 0.0372, r_hip_pitch: 0.29, r_knee: 0.671, r_ankle_pitch: 0.4002, r_ankle_roll: -0.014}
- beat: 7.25
  pose: {head_pan: -0.0958, head_tilt: -0.185, l_shoulder_pitch: 0.6091, l_shoulder_roll: 0.2059, l_elbow: 1.8135, r_shoulder_pitch: 1.4419, r_shoulder_roll: 0.2, r_elbow: 0.9394, l_hip_yaw: 0.085, l_hip_roll: 0.0486,
    l_hip_pitch: 0.456, l_knee: 0.7143, l_ankle_pitch: 0.2777, l_ankle_roll: -0.0248, r_hip_yaw: 0.0848, r_hip_roll: 0.0387, r_hip_pitch: 0.2883, r_knee: 0.6705, r_ankle_pitch: 0.4016, r_ankle_roll: -0.0148}
- beat: 7.375
  pose: {head_pan: -0.0959, head_tilt: -0.1826, l_shoulder_pitch: 0.6058, l_shoulder_roll: 0.2048, l_elbow: 1.81, r_shoulder_pitch: 1.4359, r_shoulder_roll: 0.2, r_elbow: 0.9389, l_hip_yaw: 0.0719, l_hip_roll: 0.0492,
    l_hip_pitch: 0.4611, l_knee: 0.7129, l_ankle_pitch: 0.2736, l_ankle_roll: -0.0251, r_hip_yaw: 0.0717, r_hip_roll: 0.0396, r_hip_pitch: 0.2891, r_knee: 0.6699, r_ankle_pitch: 0.4026, r_ankle_roll: -0.0156}
- beat: 7.5
  pose: {head_pan: -0.0967, head_tilt: -0.1821, l_shoulder_pitch: 0.6001, l_shoulder_roll: 0.2013, l_elbow: 1.8021, r_shoulder_pitch: 1.4293, r_shoulder_roll: 0.2, r_elbow: 0.9352, l_hip_yaw: 0.0604, l_hip_roll: 0.0484,
    l_hip_pitch: 0.4691, l_knee: 0.7092, l_ankle_pitch: 0.2671, l_ankle_roll: -0.025, r_hip_yaw: 0.0602, r_hip_roll: 0.0392, r_hip_pitch: 0.2945, r_knee: 0.6694, r_ankle_pitch: 0.4018, r_ankle_roll: -0.0157}
- beat: 7.625
  pose: {head_pan: -0.097, head_tilt: -0.185, l_shoulder_pitch: 0.5965, l_shoulder_roll: 0.2005, l_elbow: 1.7959, r_shoulder_pitch: 1.4265, r_shoulder_roll: 0.2, r_elbow: 0.9332, l_hip_yaw: 0.0572, l_hip_roll: 0.0471,
    l_hip_pitch: 0.4745, l_knee: 0.7058, l_ankle_pitch: 0.2625, l_ankle_roll: -0.0245, r_hip_yaw: 0.0569, r_hip_roll: 0.0379, r_hip_pitch: 0.3005, r_knee: 0.6694, r_ankle_pitch: 0.4001, r_ankle_roll: -0.0153}
- beat: 7.75
  pose: {head_pan: -0.0962, head_tilt: -0.1874, l_shoulder_pitch: 0.5969, l_shoulder_roll: 0.2013, l_elbow: 1.7935, r_shoulder_pitch: 1.4264, r_shoulder_roll: 0.2, r_elbow: 0.9336, l_hip_yaw: 0.0604, l_hip_roll: 0.0457,
    l_hip_pitch: 0.475, l_knee: 0.7044, l_ankle_pitch: 0.2618, l_ankle_roll: -0.024, r_hip_yaw: 0.0601, r_hip_roll: 0.0365, r_hip_pitch: 0.303, r_knee: 0.6698, r_ankle_pitch: 0.3991, r_ankle_roll: -0.0148}
- beat: 7.875
  pose: {head_pan: -0.0953, head_tilt: -0.1883, l_shoulder_pitch: 0.5985, l_shoulder_roll: 0.2013, l_elbow: 1.7926, r_shoulder_pitch: 1.4267, r_shoulder_roll: 0.2, r_elbow: 0.9346, l_hip_yaw: 0.0653, l_hip_roll: 0.0447,
    l_hip_pitch: 0.4738, l_knee: 0.7042, l_ankle_pitch: 0.2626, l_ankle_roll: -0.0236, r_hip_yaw: 0.065, r_hip_roll: 0.0354, r_hip_pitch: 0.3039, r_knee: 0.6702, r_ankle_pitch: 0.3985, r_ankle_roll: -0.0143}
- beat: 8
  pose: {head_pan: -0.0948, head_tilt: -0.1886, l_shoulder_pitch: 0.5997, l_shoulder_roll: 0.2008, l_elbow: 1.7921, r_shoulder_pitch: 1.4268, r_shoulder_roll: 0.2, r_elbow: 0.9353, l_hip_yaw: 0.069, l_hip_roll: 0.0442,
    l_hip_pitch: 0.4726, l_knee: 0.7042, l_ankle_pitch: 0.2634, l_ankle_roll: -0.0233, r_hip_yaw: 0.0687, r_hip_roll: 0.0348, r_hip_pitch: 0.3042, r_knee: 0.6705, r_ankle_pitch: 0.3981, r_ankle_roll: -0.0139}
- beat: 8.125
  pose: {head_pan: -0.0944, head_tilt: -0.1888, l_shoulder_pitch: 0.601, l_shoulder_roll: 0.2, l_elbow: 1.7912, r_shoulder_pitch: 1.4269, r_shoulder_roll: 0.2, r_elbow: 0.9359, l_hip_yaw: 0.0733, l_hip_roll: 0.0437,
    l_hip_pitch: 0.4713, l_knee: 0.7044, l_ankle_pitch: 0.2644, l_ankle_roll: -0.0231, r_hip_yaw: 0.073, r_hip_roll: 0.0342, r_hip_pitch: 0.3044, r_knee: 0.6707, r_ankle_pitch: 0.3976, r_ankle_roll: -0.0136}
- beat: 8.25
  pose: {head_pan: -0.0938, head_tilt: -0.1891, l_shoulder_pitch: 0.6032, l_shoulder_roll: 0.1978, l_elbow: 1.7886, r_shoulder_pitch: 1.4272, r_shoulder_roll: 0.2, r_elbow: 0.9366, l_hip_yaw: 0.081, l_hip_roll: 0.0431,
    l_hip_pitch: 0.4688, l_knee: 0.7049, l_ankle_pitch: 0.2665, l_ankle_roll: -0.0227, r_hip_yaw: 0.0807, r_hip_roll: 0.0333, r_hip_pitch: 0.3046, r_knee: 0.671, r_ankle_pitch: 0.3968, r_ankle_roll: -0.013}
- beat: 8.375
  pose: {head_pan: -0.0931, head_tilt: -0.1897, l_shoulder_pitch: 0.6072, l_shoulder_roll: 0.1942, l_elbow: 1.782, r_shoulder_pitch: 1.4276, r_shoulder_roll: 0.2, r_elbow: 0.9353, l_hip_yaw: 0.0933, l_hip_roll: 0.0423,
    l_hip_pitch: 0.4643, l_knee: 0.7061, l_ankle_pitch: 0.2702, l_ankle_roll: -0.0223, r_hip_yaw: 0.093, r_hip_roll: 0.0322, r_hip_pitch: 0.3041, r_knee: 0.6715, r_ankle_pitch: 0.3957, r_ankle_roll: -0.0122}
- beat: 8.5
  pose: {head_pan: -0.0922, head_tilt: -0.1906, l_shoulder_pitch: 0.6139, l_shoulder_roll: 0.1926, l_elbow: 1.7746, r_shoulder_pitch: 1.429, r_shoulder_roll: 0.2, r_elbow: 0.9323, l_hip_yaw: 0.1066, l_hip_roll: 0.042,
    l_hip_pitch: 0.4584, l_knee: 0.708, l_ankle_pitch: 0.2749, l_ankle_roll: -0.022, r_hip_yaw: 0.1063, r_hip_roll: 0.0314, r_hip_pitch: 0.3023, r_knee: 0.6722, r_ankle_pitch: 0.395, r_ankle_roll: -0.0115}
- beat: 8.625
  pose: {head_pan: -0.0909, head_tilt: -0.1914, l_shoulder_pitch: 0.6221, l_shoulder_roll: 0.1911, l_elbow: 1.7735, r_shoulder_pitch: 1.4333, r_shoulder_roll: 0.2, r_elbow: 0.9318, l_hip_yaw: 0.1137, l_hip_roll: 0.0426,
    l_hip_pitch: 0.4533, l_knee: 0.7103, l_ankle_pitch: 0.2789, l_ankle_roll: -0.0222, r_hip_yaw: 0.1135, r_hip_roll: 0.0318, r_hip_pitch: 0.2989, r_knee: 0.6726, r_ankle_pitch: 0.3955, r_ankle_roll: -0.0113}
- beat: 8.75
  pose: {head_pan: -0.0899, head_tilt: -0.1913, l_shoulder_pitch: 0.6292, l_shoulder_roll: 0.1878, l_elbow: 1.7776, r_shoulder_pitch: 1.4395, r_shoulder_roll: 0.2, r_elbow: 0.9344, l_hip_yaw: 0.1112, l_hip_roll: 0.0436,
    l_hip_pitch: 0.452, l_knee: 0.7116, l_ankle_pitch: 0.2799, l_ankle_roll: -0.0225, r_hip_yaw: 0.1109, r_hip_roll: 0.0329, r_hip_pitch: 0.296, r_knee: 0.6725, r_ankle_pitch: 0.3968, r_ankle_roll: -0.0118}
- beat: 8.875
  pose: {head_pan: -0.0893, head_tilt: -0.1909, l_shoulder_pitch: 0.6337, l_shoulder_roll: 0.1858, l_elbow: 1.7816, r_shoulder_pitch: 1.4446, r_shoulder_roll: 0.2, r_elbow: 0.9364, l_hip_yaw: 0.1055, l_hip_roll: 0.0445,
    l_hip_pitch: 0.453, l_knee: 0.712, l_ankle_pitch: 0.2792, l_ankle_roll: -0.0228, r_hip_yaw: 0.1053, r_hip_roll: 0.034, r_hip_pitch: 0.2946, r_knee: 0.6721, r_ankle_pitch: 0.3977, r_ankle_roll: -0.0123}
- beat: 9
  pose: {head_pan: -0.0889, head_tilt: -0.1908, l_shoulder_pitch: 0.6356, l_shoulder_roll: 0.1847, l_elbow: 1.7841, r_shoulder_pitch: 1.4476, r_shoulder_roll: 0.2, r_elbow: 0.9372, l_hip_yaw: 0.1003, l_hip_roll: 0.0452,
    l_hip_pitch: 0.4543, l_knee: 0.7122, l_ankle_pitch: 0.2783, l_ankle_roll: -0.0231, r_hip_yaw: 0.1001, r_hip_roll: 0.0348, r_hip_pitch: 0.2937, r_knee: 0.6718, r_ankle_pitch: 0.3984, r_ankle_roll: -0.0127}
- beat: 9.125
  pose: {head_pan: -0.0884, head_tilt: -0.1908, l_shoulder_pitch: 0.6369, l_shoulder_roll: 0.1837, l_elbow: 1.7865, r_shoulder_pitch: 1.4502, r_shoulder_roll: 0.2, r_elbow: 0.9378, l_hip_yaw: 0.0943, l_hip_roll: 0.0461,
    l_hip_pitch: 0.4556, l_knee: 0.7126, l_ankle_pitch: 0.2774, l_ankle_roll: -0.0235, r_hip_yaw: 0.0941, r_hip_roll: 0.0359, r_hip_pitch: 0.2925, r_knee: 0.6714, r_ankle_pitch: 0.3993, r_ankle_roll: -0.0133}
- beat: 9.25
  pose: {head_pan: -0.0874, head_tilt: -0.1914, l_shoulder_pitch: 0.6358, l_shoulder_roll: 0.1824, l_elbow: 1.7901, r_shoulder_pitch: 1.452, r_shoulder_roll: 0.2, r_elbow: 0.938, l_hip_yaw: 0.0814, l_hip_roll: 0.0485,
    l_hip_pitch: 0.4576, l_knee: 0.714, l_ankle_pitch: 0.2762, l_ankle_roll: -0.0245, r_hip_yaw: 0.0812, r_hip_roll: 0.0386, r_hip_pitch: 0.2887, r_knee: 0.6704, r_ankle_pitch: 0.4015, r_ankle_roll: -0.0146}
- beat: 9.375
  pose: {head_pan: -0.0857, head_tilt: -0.1937, l_shoulder_pitch: 0.6245, l_shoulder_roll: 0.1818, l_elbow: 1.7957, r_shoulder_pitch: 1.4458, r_shoulder_roll: 0.2, r_elbow: 0.9386, l_hip_yaw: 0.055, l_hip_roll: 0.0554,
    l_hip_pitch: 0.4596, l_knee: 0.7195, l_ankle_pitch: 0.2763, l_ankle_roll: -0.0273, r_hip_yaw: 0.0549, r_hip_roll: 0.0461, r_hip_pitch: 0.2772, r_knee: 0.6677, r_ankle_pitch: 0.4069, r_ankle_roll: -0.0179}
- beat: 9.5
  pose: {head_pan: -0.0845, head_tilt: -0.196, l_shoulder_pitch: 0.5976, l_shoulder_roll: 0.1852, l_elbow: 1.8077, r_shoulder_pitch: 1.428, r_shoulder_roll: 0.2, r_elbow: 0.9413, l_hip_yaw: 0.0121, l_hip_roll: 0.07,
    l_hip_pitch: 0.4642, l_knee: 0.7308, l_ankle_pitch: 0.2776, l_ankle_roll: -0.0333, r_hip_yaw: 0.012, r_hip_roll: 0.0608, r_hip_pitch: 0.2575, r_knee: 0.6613, r_ankle_pitch: 0.4148, r_ankle_roll: -0.0241}
- beat: 9.625
  pose: {head_pan: -0.0845, head_tilt: -0.1956, l_shoulder_pitch: 0.5751, l_shoulder_roll: 0.19, l_elbow: 1.8245, r_shoulder_pitch: 1.4182, r_shoulder_roll: 0.2, r_elbow: 0.9421, l_hip_yaw: -0.0394, l_hip_roll: 0.0861,
    l_hip_pitch: 0.4763, l_knee: 0.7401, l_ankle_pitch: 0.2741, l_ankle_roll: -0.0402, r_hip_yaw: -0.0395, r_hip_roll: 0.0763, r_hip_pitch: 0.2425, r_knee: 0.6536, r_ankle_pitch: 0.4213, r_ankle_roll: -0.0304}
- beat: 9.75
  pose: {head_pan: -0.0847, head_tilt: -0.1948, l_shoulder_pitch: 0.5674, l_shoulder_roll: 0.1957, l_elbow: 1.8368, r_shoulder_pitch: 1.42, r_shoulder_roll: 0.2, r_elbow: 0.9413, l_hip_yaw: -0.084, l_hip_roll: 0.0966,
    l_hip_pitch: 0.4889, l_knee: 0.7432, l_ankle_pitch: 0.2669, l_ankle_roll: -0.0453, r_hip_yaw: -0.0842, r_hip_roll: 0.0855, r_hip_pitch: 0.2352, r_knee: 0.6489, r_ankle_pitch: 0.4264, r_ankle_roll: -0.0342}
- beat: 9.875
  pose: {head_pan: -0.0852, head_tilt: -0.1938, l_shoulder_pitch: 0.5687, l_shoulder_roll: 0.2014, l_elbow: 1.843, r_shoulder_pitch: 1.4253, r_shoulder_roll: 0.2, r_elbow: 0.9405, l_hip_yaw: -0.1127, l_hip_roll: 0.1028,
    l_hip_pitch: 0.4976, l_knee: 0.7437, l_ankle_pitch: 0.2611, l_ankle_roll: -0.0485, r_hip_yaw: -0.1129, r_hip_roll: 0.0905, r_hip_pitch: 0.2321, r_knee: 0.6466, r_ankle_pitch: 0.4295, r_ankle_roll: -0.0362}
- beat: 10
  pose: {head_pan: -0.0856, head_tilt: -0.193, l_shoulder_pitch: 0.5717, l_shoulder_roll: 0.2053, l_elbow: 1.8462, r_shoulder_pitch: 1.4296, r_shoulder_roll: 0.2, r_elbow: 0.9401, l_hip_yaw: -0.1295, l_hip_roll: 0.1063,
    l_hip_pitch: 0.5028, l_knee: 0.7436, l_ankle_pitch: 0.2574, l_ankle_roll: -0.0504, r_hip_yaw: -0.1297, r_hip_roll: 0.0933, r_hip_pitch: 0.2306, r_knee: 0.6453, r_ankle_pitch: 0.4313, r_ankle_roll: -0.0373}
- beat: 10.125
  pose: {head_pan: -0.086, head_tilt: -0.1922, l_shoulder_pitch: 0.5756, l_shoulder_roll: 0.2094, l_elbow: 1.8491, r_shoulder_pitch: 1.4343, r_shoulder_roll: 0.2, r_elbow: 0.9396, l_hip_yaw: -0.1461, l_hip_roll: 0.1099,
    l_hip_pitch: 0.5079, l_knee: 0.7434, l_ankle_pitch: 0.2537, l_ankle_roll: -0.0523, r_hip_yaw: -0.1463, r_hip_roll: 0.096, r_hip_pitch: 0.2292, r_knee: 0.6442, r_ankle_pitch: 0.4331, r_ankle_roll: -0.0384}
- beat: 10.25
  pose: {head_pan: -0.0866, head_tilt: -0.1914, l_shoulder_pitch: 0.5824, l_shoulder_roll: 0.2158, l_elbow: 1.8541, r_shoulder_pitch: 1.4421, r_shoulder_roll: 0.2, r_elbow: 0.9395, l_hip_yaw: -0.1725, l_hip_roll: 0.1154,
    l_hip_pitch: 0.5151, l_knee: 0.7431, l_ankle_pitch: 0.2482, l_ankle_roll: -0.0554, r_hip_yaw: -0.1728, r_hip_roll: 0.0998, r_hip_pitch: 0.2264, r_knee: 0.6426, r_ankle_pitch: 0.4364, r_ankle_roll: -0.0398}
- beat: 10.375
  pose: {head_pan: -0.0871, head_tilt: -0.1918, l_shoulder_pitch: 0.5886, l_shoulder_roll: 0.2245, l_elbow: 1.8628, r_shoulder_pitch: 1.4518, r_shoulder_roll: 0.2, r_elbow: 0.9405, l_hip_yaw: -0.2089, l_hip_roll: 0.1223,
    l_hip_pitch: 0.5226, l_knee: 0.7437, l_ankle_pitch: 0.2422, l_ankle_roll: -0.0595, r_hip_yaw: -0.2093, r_hip_roll: 0.1042, r_hip_pitch: 0.2197, r_knee: 0.6409, r_ankle_pitch: 0.4422, r_ankle_roll: -0.0413}
- beat: 10.5
  pose: {head_pan: -0.0872, head_tilt: -0.1928, l_shoulder_pitch: 0.5919, l_shoulder_roll: 0.2339, l_elbow: 1.8704, r_shoulder_pitch: 1.4611, r_shoulder_roll: 0.2, r_elbow: 0.9404, l_hip_yaw: -0.2418, l_hip_roll: 0.1269,
    l_hip_pitch: 0.5248, l_knee: 0.7464, l_ankle_pitch: 0.2398, l_ankle_roll: -0.0627, r_hip_yaw: -0.2422, r_hip_roll: 0.106, r_hip_pitch: 0.2087, r_knee: 0.6401, r_ankle_pitch: 0.4496, r_ankle_roll: -0.0419}
- beat: 10.625
  pose: {head_pan: -0.0871, head_tilt: -0.1936, l_shoulder_pitch: 0.6007, l_shoulder_roll: 0.2368, l_elbow: 1.8692, r_shoulder_pitch: 1.4685, r_shoulder_roll: 0.2, r_elbow: 0.9375, l_hip_yaw: -0.2607, l_hip_roll: 0.1267,
    l_hip_pitch: 0.521, l_knee: 0.7505, l_ankle_pitch: 0.2419, l_ankle_roll: -0.0636, r_hip_yaw: -0.261, r_hip_roll: 0.1043, r_hip_pitch: 0.1967, r_knee: 0.6405, r_ankle_pitch: 0.4562, r_ankle_roll: -0.0412}
- beat: 10.75
  pose: {head_pan: -0.0871, head_tilt: -0.1944, l_shoulder_pitch: 0.6085, l_shoulder_roll: 0.2346, l_elbow: 1.8643, r_shoulder_pitch: 1.4712, r_shoulder_roll: 0.2, r_elbow: 0.9358, l_hip_yaw: -0.267, l_hip_roll: 0.1236,
    l_hip_pitch: 0.5153, l_knee: 0.7535, l_ankle_pitch: 0.2452, l_ankle_roll: -0.0628, r_hip_yaw: -0.2671, r_hip_roll: 0.1007, r_hip_pitch: 0.188, r_knee: 0.6417, r_ankle_pitch: 0.4606, r_ankle_roll: -0.0399}
- beat: 10.875
  pose: {head_pan: -0.0871, head_tilt: -0.1947, l_shoulder_pitch: 0.6106, l_shoulder_roll: 0.2328, l_elbow: 1.861, r_shoulder_pitch: 1.4707, r_shoulder_roll: 0.2, r_elbow: 0.9356, l_hip_yaw: -0.2667, l_hip_roll: 0.1204,
    l_hip_pitch: 0.5114, l_knee: 0.7543, l_ankle_pitch: 0.2471, l_ankle_roll: -0.0616, r_hip_yaw: -0.2668, r_hip_roll: 0.0976, r_hip_pitch: 0.1846, r_knee: 0.6429, r_ankle_pitch: 0.4624, r_ankle_roll: -0.0389}
- beat: 11
  pose: {head_pan: -0.0871, head_tilt: -0.1948, l_shoulder_pitch: 0.6104, l_shoulder_roll: 0.2317, l_elbow: 1.8593, r_shoulder_pitch: 1.4698, r_shoulder_roll: 0.2, r_elbow: 0.9356, l_hip_yaw: -0.265, l_hip_roll: 0.1183,
    l_hip_pitch: 0.5093, l_knee: 0.7544, l_ankle_pitch: 0.248, l_ankle_roll: -0.0608, r_hip_yaw: -0.2651, r_hip_roll: 0.0957, r_hip_pitch: 0.1834, r_knee: 0.6437, r_ankle_pitch: 0.4631, r_ankle_roll: -0.0382}
- beat: 11.125
  pose: {head_pan: -0.0873, head_tilt: -0.1949, l_shoulder_pitch: 0.6089, l_shoulder_roll: 0.2301, l_elbow: 1.858, r_shoulder_pitch: 1.4685, r_shoulder_roll: 0.2, r_elbow: 0.9358, l_hip_yaw: -0.2617, l_hip_roll: 0.116,
    l_hip_pitch: 0.5074, l_knee: 0.754, l_ankle_pitch: 0.2488, l_ankle_roll: -0.0598, r_hip_yaw: -0.2618, r_hip_roll: 0.0938, r_hip_pitch: 0.1833, r_knee: 0.6445, r_ankle_pitch: 0.4633, r_ankle_roll: -0.0376}
- beat: 11.25
  pose: {head_pan: -0.0879, head_tilt: -0.1952, l_shoulder_pitch: 0.6045, l_shoulder_roll: 0.2266, l_elbow: 1.8566, r_shoulder_pitch: 1.466, r_shoulder_roll: 0.2, r_elbow: 0.9362, l_hip_yaw: -0.2533, l_hip_roll: 0.1123,
    l_hip_pitch: 0.5047, l_knee: 0.7527, l_ankle_pitch: 0.2497, l_ankle_roll: -0.058, r_hip_yaw: -0.2533, r_hip_roll: 0.091, r_hip_pitch: 0.185, r_knee: 0.646, r_ankle_pitch: 0.4627, r_ankle_roll: -0.0367}
- beat: 11.375
  pose: {head_pan: -0.0896, head_tilt: -0.196, l_shoulder_pitch: 0.5946, l_shoulder_roll: 0.2209, l_elbow: 1.8557, r_shoulder_pitch: 1.4622, r_shoulder_roll: 0.2, r_elbow: 0.9366, l_hip_yaw: -0.2317, l_hip_roll: 0.1066,
    l_hip_pitch: 0.5016, l_knee: 0.7492, l_ankle_pitch: 0.2508, l_ankle_roll: -0.0549, r_hip_yaw: -0.2318, r_hip_roll: 0.0872, r_hip_pitch: 0.1922, r_knee: 0.6481, r_ankle_pitch: 0.459, r_ankle_roll: -0.0355}
- beat: 11.5
  pose: {head_pan: -0.0917, head_tilt: -0.1967, l_shoulder_pitch: 0.5862, l_shoulder_roll: 0.2198, l_elbow: 1.8531, r_shoulder_pitch: 1.4584, r_shoulder_roll: 0.2, r_elbow: 0.9359, l_hip_yaw: -0.1945, l_hip_roll: 0.0997,
    l_hip_pitch: 0.4979, l_knee: 0.7439, l_ankle_pitch: 0.2525, l_ankle_roll: -0.0507, r_hip_yaw: -0.1946, r_hip_roll: 0.0832, r_hip_pitch: 0.2056, r_knee: 0.6507, r_ankle_pitch: 0.4516, r_ankle_roll: -0.0342}
- beat: 11.625
  pose: {head_pan: -0.0928, head_tilt: -0.1963, l_shoulder_pitch: 0.5875, l_shoulder_roll: 0.2184, l_elbow: 1.849, r_shoulder_pitch: 1.4573, r_shoulder_roll: 0.2, r_elbow: 0.9367, l_hip_yaw: -0.1511, l_hip_roll: 0.0928,
    l_hip_pitch: 0.4962, l_knee: 0.7369, l_ankle_pitch: 0.253, l_ankle_roll: -0.0465, r_hip_yaw: -0.1512, r_hip_roll: 0.0791, r_hip_pitch: 0.2239, r_knee: 0.653, r_ankle_pitch: 0.4415, r_ankle_roll: -0.0328}
- beat: 11.75
  pose: {head_pan: -0.0928, head_tilt: -0.1946, l_shoulder_pitch: 0.5903, l_shoulder_roll: 0.2156, l_elbow: 1.8481, r_shoulder_pitch: 1.461, r_shoulder_roll: 0.2, r_elbow: 0.9387, l_hip_yaw: -0.1132, l_hip_roll: 0.0852,
    l_hip_pitch: 0.4962, l_knee: 0.7288, l_ankle_pitch: 0.2517, l_ankle_roll: -0.0424, r_hip_yaw: -0.1135, r_hip_roll: 0.0735, r_hip_pitch: 0.2426, r_knee: 0.6557, r_ankle_pitch: 0.4322, r_ankle_roll: -0.0307}
- beat: 11.875
  pose: {head_pan: -0.0931, head_tilt: -0.1933, l_shoulder_pitch: 0.5954, l_shoulder_roll: 0.2152, l_elbow: 1.8475, r_shoulder_pitch: 1.4659, r_shoulder_roll: 0.2, r_elbow: 0.94, l_hip_yaw: -0.0878, l_hip_roll: 0.0797,
    l_hip_pitch: 0.496, l_knee: 0.7233, l_ankle_pitch: 0.2509, l_ankle_roll: -0.0396, r_hip_yaw: -0.088, r_hip_roll: 0.069, r_hip_pitch: 0.2551, r_knee: 0.6575, r_ankle_pitch: 0.426, r_ankle_roll: -0.0289}
- beat: 12
  pose: {head_pan: -0.0934, head_tilt: -0.1927, l_shoulder_pitch: 0.6002, l_shoulder_roll: 0.2155, l_elbow: 1.8465, r_shoulder_pitch: 1.4695, r_shoulder_roll: 0.2, r_elbow: 0.9406, l_hip_yaw: -0.0724, l_hip_roll: 0.0766,
    l_hip_pitch: 0.4957, l_knee: 0.7204, l_ankle_pitch: 0.2508, l_ankle_roll: -0.0381, r_hip_yaw: -0.0727, r_hip_roll: 0.0664, r_hip_pitch: 0.2622, r_knee: 0.6585, r_ankle_pitch: 0.4223, r_ankle_roll: -0.0278}
- beat: 12.125
  pose: {head_pan: -0.094, head_tilt: -0.1927, l_shoulder_pitch: 0.6065, l_shoulder_roll: 0.2163, l_elbow: 1.8447, r_shoulder_pitch: 1.4735, r_shoulder_roll: 0.2, r_elbow: 0.9408, l_hip_yaw: -0.0571, l_hip_roll: 0.0738,
    l_hip_pitch: 0.4949, l_knee: 0.7182, l_ankle_pitch: 0.2512, l_ankle_roll: -0.0367, r_hip_yaw: -0.0574, r_hip_roll: 0.064, r_hip_pitch: 0.2684, r_knee: 0.6593, r_ankle_pitch: 0.4188, r_ankle_roll: -0.0268}
- beat: 12.25
  pose: {head_pan: -0.0949, head_tilt: -0.1935, l_shoulder_pitch: 0.6183, l_shoulder_roll: 0.2176, l_elbow: 1.8406, r_shoulder_pitch: 1.4805, r_shoulder_roll: 0.2, r_elbow: 0.9403, l_hip_yaw: -0.0317, l_hip_roll: 0.0699,
    l_hip_pitch: 0.4925, l_knee: 0.7158, l_ankle_pitch: 0.2531, l_ankle_roll: -0.0346, r_hip_yaw: -0.032, r_hip_roll: 0.0605, r_hip_pitch: 0.2769, r_knee: 0.6603, r_ankle_pitch: 0.4133, r_ankle_roll: -0.0253}
- beat: 12.375
  pose: {head_pan: -0.0961, head_tilt: -0.1967, l_shoulder_pitch: 0.6337, l_shoulder_roll: 0.2171, l_elbow: 1.8325, r_shoulder_pitch: 1.4892, r_shoulder_roll: 0.2, r_elbow: 0.936, l_hip_yaw: 0.0055, l_hip_roll: 0.0649,
    l_hip_pitch: 0.4849, l_knee: 0.7153, l_ankle_pitch: 0.2594, l_ankle_roll: -0.032, r_hip_yaw: 0.0053, r_hip_roll: 0.0559, r_hip_pitch: 0.2836, r_knee: 0.6618, r_ankle_pitch: 0.4072, r_ankle_roll: -0.023}
- beat: 12.5
  pose: {head_pan: -0.0964, head_tilt: -0.2001, l_shoulder_pitch: 0.6408, l_shoulder_roll: 0.2121, l_elbow: 1.8247, r_shoulder_pitch: 1.4908, r_shoulder_roll: 0.2, r_elbow: 0.9283, l_hip_yaw: 0.0441, l_hip_roll: 0.06,
    l_hip_pitch: 0.4712, l_knee: 0.7174, l_ankle_pitch: 0.2698, l_ankle_roll: -0.0295, r_hip_yaw: 0.0438, r_hip_roll: 0.0508, r_hip_pitch: 0.2841, r_knee: 0.6643, r_ankle_pitch: 0.4038, r_ankle_roll: -0.0203}
- beat: 12.625
  pose: {head_pan: -0.0966, head_tilt: -0.2007, l_shoulder_pitch: 0.6422, l_shoulder_roll: 0.2092, l_elbow: 1.8208, r_shoulder_pitch: 1.4878, r_shoulder_roll: 0.2, r_elbow: 0.922, l_hip_yaw: 0.0672, l_hip_roll: 0.0585,
    l_hip_pitch: 0.4617, l_knee: 0.7201, l_ankle_pitch: 0.2774, l_ankle_roll: -0.0285, r_hip_yaw: 0.067, r_hip_roll: 0.0489, r_hip_pitch: 0.2821, r_knee: 0.6655, r_ankle_pitch: 0.4023, r_ankle_roll: -0.019}
- beat: 12.75
  pose: {head_pan: -0.0968, head_tilt: -0.1994, l_shoulder_pitch: 0.6461, l_shoulder_roll: 0.2055, l_elbow: 1.8201, r_shoulder_pitch: 1.4898, r_shoulder_roll: 0.2, r_elbow: 0.9199, l_hip_yaw: 0.0686, l_hip_roll: 0.0598,
    l_hip_pitch: 0.4614, l_knee: 0.7214, l_ankle_pitch: 0.2784, l_ankle_roll: -0.0289, r_hip_yaw: 0.0685, r_hip_roll: 0.0502, r_hip_pitch: 0.2813, r_knee: 0.6648, r_ankle_pitch: 0.4019, r_ankle_roll: -0.0193}
- beat: 12.875
  pose: {head_pan: -0.0969, head_tilt: -0.1978, l_shoulder_pitch: 0.6483, l_shoulder_roll: 0.2009, l_elbow: 1.8212, r_shoulder_pitch: 1.4915, r_shoulder_roll: 0.2, r_elbow: 0.9204, l_hip_yaw: 0.0613, l_hip_roll: 0.061,
    l_hip_pitch: 0.4641, l_knee: 0.7214, l_ankle_pitch: 0.2767, l_ankle_roll: -0.0294, r_hip_yaw: 0.0611, r_hip_roll: 0.0515, r_hip_pitch: 0.281, r_knee: 0.6641, r_ankle_pitch: 0.4024, r_ankle_roll: -0.0199}
- beat: 13
  pose: {head_pan: -0.0969, head_tilt: -0.1965, l_shoulder_pitch: 0.6484, l_shoulder_roll: 0.1976, l_elbow: 1.8228, r_shoulder_pitch: 1.4917, r_shoulder_roll: 0.2, r_elbow: 0.9213, l_hip_yaw: 0.053, l_hip_roll: 0.0616,
    l_hip_pitch: 0.4669, l_knee: 0.7208, l_ankle_pitch: 0.2744, l_ankle_roll: -0.0297, r_hip_yaw: 0.0528, r_hip_roll: 0.0522, r_hip_pitch: 0.2809, r_knee: 0.6637, r_ankle_pitch: 0.4032, r_ankle_roll: -0.0203}
- beat: 13.125
  pose: {head_pan: -0.0968, head_tilt: -0.1951, l_shoulder_pitch: 0.6475, l_shoulder_roll: 0.1947, l_elbow: 1.8245, r_shoulder_pitch: 1.4911, r_shoulder_roll: 0.2, r_elbow: 0.9221, l_hip_yaw: 0.0431, l_hip_roll: 0.0622,
    l_hip_pitch: 0.4701, l_knee: 0.72, l_ankle_pitch: 0.2717, l_ankle_roll: -0.03, r_hip_yaw: 0.0429, r_hip_roll: 0.0529, r_hip_pitch: 0.2808, r_knee: 0.6633, r_ankle_pitch: 0.4043, r_ankle_roll: -0.0208}
- beat: 13.25
  pose: {head_pan: -0.0966, head_tilt: -0.1922, l_shoulder_pitch: 0.6432, l_shoulder_roll: 0.1911, l_elbow: 1.8279, r_shoulder_pitch: 1.4876, r_shoulder_roll: 0.2, r_elbow: 0.923, l_hip_yaw: 0.0216, l_hip_roll: 0.0633,
    l_hip_pitch: 0.4768, l_knee: 0.7182, l_ankle_pitch: 0.2658, l_ankle_roll: -0.0308, r_hip_yaw: 0.0214, r_hip_roll: 0.0542, r_hip_pitch: 0.2805, r_knee: 0.6629, r_ankle_pitch: 0.4068, r_ankle_roll: -0.0217}
- beat: 13.375
  pose: {head_pan: -0.0962, head_tilt: -0.1877, l_shoulder_pitch: 0.6292, l_shoulder_roll: 0.1898, l_elbow: 1.8331, r_shoulder_pitch: 1.4763, r_shoulder_roll: 0.2, r_elbow: 0.9224, l_hip_yaw: -0.0213, l_hip_roll: 0.0658,
    l_hip_pitch: 0.4893, l_knee: 0.714, l_ankle_pitch: 0.254, l_ankle_roll: -0.0326, r_hip_yaw: -0.0216, r_hip_roll: 0.0566, r_hip_pitch: 0.2794, r_knee: 0.6625, r_ankle_pitch: 0.4124, r_ankle_roll: -0.0234}
- beat: 13.5
  pose: {head_pan: -0.0953, head_tilt: -0.1837, l_shoulder_pitch: 0.6061, l_shoulder_roll: 0.1865, l_elbow: 1.8407, r_shoulder_pitch: 1.4601, r_shoulder_roll: 0.2, r_elbow: 0.9214, l_hip_yaw: -0.0828, l_hip_roll: 0.0699,
    l_hip_pitch: 0.5064, l_knee: 0.707, l_ankle_pitch: 0.2369, l_ankle_roll: -0.0357, r_hip_yaw: -0.0832, r_hip_roll: 0.0595, r_hip_pitch: 0.278, r_knee: 0.6628, r_ankle_pitch: 0.421, r_ankle_roll: -0.0252}
- beat: 13.625
  pose: {head_pan: -0.0938, head_tilt: -0.1826, l_shoulder_pitch: 0.5897, l_shoulder_roll: 0.1763, l_elbow: 1.854, r_shoulder_pitch: 1.4509, r_shoulder_roll: 0.2, r_elbow: 0.9255, l_hip_yaw: -0.1395, l_hip_roll: 0.0738,
    l_hip_pitch: 0.5205, l_knee: 0.6999, l_ankle_pitch: 0.2213, l_ankle_roll: -0.0387, r_hip_yaw: -0.1401, r_hip_roll: 0.0611, r_hip_pitch: 0.2761, r_knee: 0.6641, r_ankle_pitch: 0.4299, r_ankle_roll: -0.026}
- beat: 13.75
  pose: {head_pan: -0.0925, head_tilt: -0.1836, l_shoulder_pitch: 0.5828, l_shoulder_roll: 0.173, l_elbow: 1.8686, r_shoulder_pitch: 1.4502, r_shoulder_roll: 0.2, r_elbow: 0.9302, l_hip_yaw: -0.1732, l_hip_roll: 0.0761,
    l_hip_pitch: 0.5259, l_knee: 0.6972, l_ankle_pitch: 0.2142, l_ankle_roll: -0.0407, r_hip_yaw: -0.1738, r_hip_roll: 0.0616, r_hip_pitch: 0.2714, r_knee: 0.6652, r_ankle_pitch: 0.4366, r_ankle_roll: -0.0262}
- beat: 13.875
  pose: {head_pan: -0.0917, head_tilt: -0.1844, l_shoulder_pitch: 0.5803, l_shoulder_roll: 0.1743, l_elbow: 1.8782, r_shoulder_pitch: 1.4517, r_shoulder_roll: 0.2, r_elbow: 0.9333, l_hip_yaw: -0.1885, l_hip_roll: 0.0774,
    l_hip_pitch: 0.5264, l_knee: 0.6979, l_ankle_pitch: 0.2129, l_ankle_roll: -0.0418, r_hip_yaw: -0.1891, r_hip_roll: 0.062, r_hip_pitch: 0.2662, r_knee: 0.6654, r_ankle_pitch: 0.4405, r_ankle_roll: -0.0263}
- beat: 14
  pose: {head_pan: -0.0914, head_tilt: -0.1849, l_shoulder_pitch: 0.5795, l_shoulder_roll: 0.1754, l_elbow: 1.8836, r_shoulder_pitch: 1.4529, r_shoulder_roll: 0.2, r_elbow: 0.9353, l_hip_yaw: -0.1952, l_hip_roll: 0.0782,
    l_hip_pitch: 0.5256, l_knee: 0.6993, l_ankle_pitch: 0.2135, l_ankle_roll: -0.0424, r_hip_yaw: -0.1959, r_hip_roll: 0.0624, r_hip_pitch: 0.2622, r_knee: 0.6651, r_ankle_pitch: 0.4426, r_ankle_roll: -0.0265}
- beat: 14.125
  pose: {head_pan: -0.0912, head_tilt: -0.1854, l_shoulder_pitch: 0.5788, l_shoulder_roll: 0.1765, l_elbow: 1.8888, r_shoulder_pitch: 1.4544, r_shoulder_roll: 0.2, r_elbow: 0.9373, l_hip_yaw: -0.2009, l_hip_roll: 0.0792,
    l_hip_pitch: 0.5242, l_knee: 0.7014, l_ankle_pitch: 0.2148, l_ankle_roll: -0.0429, r_hip_yaw: -0.2015, r_hip_roll: 0.0629, r_hip_pitch: 0.2576, r_knee: 0.6647, r_ankle_pitch: 0.4446, r_ankle_roll: -0.0266}
- beat: 14.25
  pose: {head_pan: -0.0912, head_tilt: -0.1859, l_shoulder_pitch: 0.5786, l_shoulder_roll: 0.1777, l_elbow: 1.8964, r_shoulder_pitch: 1.4581, r_shoulder_roll: 0.2, r_elbow: 0.9403, l_hip_yaw: -0.2071, l_hip_roll: 0.0811,
    l_hip_pitch: 0.5204, l_knee: 0.7067, l_ankle_pitch: 0.219, l_ankle_roll: -0.0439, r_hip_yaw: -0.2077, r_hip_roll: 0.0643, r_hip_pitch: 0.2483, r_knee: 0.6634, r_ankle_pitch: 0.4477, r_ankle_roll: -0.0271}
- beat: 14.375
  pose: {head_pan: -0.0913, head_tilt: -0.1855, l_shoulder_pitch: 0.5806, l_shoulder_roll: 0.1808, l_elbow: 1.9046, r_shoulder_pitch: 1.4668, r_shoulder_roll: 0.2, r_elbow: 0.9432, l_hip_yaw: -0.2112, l_hip_roll: 0.085,
    l_hip_pitch: 0.5126, l_knee: 0.7178, l_ankle_pitch: 0.2287, l_ankle_roll: -0.0455, r_hip_yaw: -0.2116, r_hip_roll: 0.0679, r_hip_pitch: 0.232, r_knee: 0.6602, r_ankle_pitch: 0.4516, r_ankle_roll: -0.0283}
- beat: 14.5
  pose: {head_pan: -0.0916, head_tilt: -0.1849, l_shoulder_pitch: 0.589, l_shoulder_roll: 0.187, l_elbow: 1.9029, r_shoulder_pitch: 1.4719, r_shoulder_roll: 0.2, r_elbow: 0.9424, l_hip_yaw: -0.2096, l_hip_roll: 0.0923,
    l_hip_pitch: 0.502, l_knee: 0.7345, l_ankle_pitch: 0.2434, l_ankle_roll: -0.0481, r_hip_yaw: -0.2098, r_hip_roll: 0.0751, r_hip_pitch: 0.2112, r_knee: 0.6549, r_ankle_pitch: 0.4547, r_ankle_roll: -0.0309}
- beat: 14.625
  pose: {head_pan: -0.091, head_tilt: -0.1866, l_shoulder_pitch: 0.5979, l_shoulder_roll: 0.1896, l_elbow: 1.8917, r_shoulder_pitch: 1.4723, r_shoulder_roll: 0.2, r_elbow: 0.9394, l_hip_yaw: -0.2069, l_hip_roll: 0.1016,
    l_hip_pitch: 0.4974, l_knee: 0.7475, l_ankle_pitch: 0.2538, l_ankle_roll: -0.0514, r_hip_yaw: -0.207, r_hip_roll: 0.0843, r_hip_pitch: 0.1983, r_knee: 0.6495, r_ankle_pitch: 0.4548, r_ankle_roll: -0.0342}
- beat: 14.75
  pose: {head_pan: -0.0892, head_tilt: -0.1873, l_shoulder_pitch: 0.6038, l_shoulder_roll: 0.1897, l_elbow: 1.881, r_shoulder_pitch: 1.4762, r_shoulder_roll: 0.2, r_elbow: 0.9359, l_hip_yaw: -0.2063, l_hip_roll: 0.1059,
    l_hip_pitch: 0.5003, l_knee: 0.749, l_ankle_pitch: 0.2537, l_ankle_roll: -0.053, r_hip_yaw: -0.2063, r_hip_roll: 0.0886, r_hip_pitch: 0.1996, r_knee: 0.6475, r_ankle_pitch: 0.4529, r_ankle_roll: -0.0357}
- beat: 14.875
  pose: {head_pan: -0.0881, head_tilt: -0.187, l_shoulder_pitch: 0.6086, l_shoulder_roll: 0.1902, l_elbow: 1.8743, r_shoulder_pitch: 1.4779, r_shoulder_roll: 0.2, r_elbow: 0.9344, l_hip_yaw: -0.2065, l_hip_roll: 0.1069,
    l_hip_pitch: 0.5043, l_knee: 0.7462, l_ankle_pitch: 0.2504, l_ankle_roll: -0.0534, r_hip_yaw: -0.2066, r_hip_roll: 0.0895, r_hip_pitch: 0.2048, r_knee: 0.6474, r_ankle_pitch: 0.4511, r_ankle_roll: -0.036}
- beat: 15
  pose: {head_pan: -0.0877, head_tilt: -0.1868, l_shoulder_pitch: 0.6116, l_shoulder_roll: 0.191, l_elbow: 1.8708, r_shoulder_pitch: 1.4782, r_shoulder_roll: 0.2, r_elbow: 0.934, l_hip_yaw: -0.2065, l_hip_roll: 0.1072,
    l_hip_pitch: 0.5071, l_knee: 0.7439, l_ankle_pitch: 0.2479, l_ankle_roll: -0.0535, r_hip_yaw: -0.2067, r_hip_roll: 0.0898, r_hip_pitch: 0.2087, r_knee: 0.6475, r_ankle_pitch: 0.4498, r_ankle_roll: -0.0361}
- beat: 15.125
  pose: {head_pan: -0.0875, head_tilt: -0.1866, l_shoulder_pitch: 0.6142, l_shoulder_roll: 0.1924, l_elbow: 1.8679, r_shoulder_pitch: 1.4779, r_shoulder_roll: 0.2, r_elbow: 0.9341, l_hip_yaw: -0.2063, l_hip_roll: 0.1075,
    l_hip_pitch: 0.5101, l_knee: 0.7413, l_ankle_pitch: 0.2451, l_ankle_roll: -0.0536, r_hip_yaw: -0.2065, r_hip_roll: 0.0901, r_hip_pitch: 0.2131, r_knee: 0.6476, r_ankle_pitch: 0.4484, r_ankle_roll: -0.0363}
- beat: 15.25
  pose: {head_pan: -0.0878, head_tilt: -0.187, l_shoulder_pitch: 0.6161, l_shoulder_roll: 0.1958, l_elbow: 1.8646, r_shoulder_pitch: 1.4769, r_shoulder_roll: 0.2, r_elbow: 0.9341, l_hip_yaw: -0.2048, l_hip_roll: 0.1082,
    l_hip_pitch: 0.5151, l_knee: 0.7373, l_ankle_pitch: 0.2408, l_ankle_roll: -0.0539, r_hip_yaw: -0.2051, r_hip_roll: 0.0909, r_hip_pitch: 0.2205, r_knee: 0.6477, r_ankle_pitch: 0.4457, r_ankle_roll: -0.0366}
- beat: 15.375
  pose: {head_pan: -0.0892, head_tilt: -0.1878, l_shoulder_pitch: 0.6136, l_shoulder_roll: 0.2, l_elbow: 1.8621, r_shoulder_pitch: 1.4758, r_shoulder_roll: 0.2, r_elbow: 0.9315, l_hip_yaw: -0.1998, l_hip_roll: 0.11,
    l_hip_pitch: 0.5214, l_knee: 0.733, l_ankle_pitch: 0.2362, l_ankle_roll: -0.0543, r_hip_yaw: -0.2003, r_hip_roll: 0.093, r_hip_pitch: 0.2302, r_knee: 0.647, r_ankle_pitch: 0.4414, r_ankle_roll: -0.0374}
- beat: 15.5
  pose: {head_pan: -0.0911, head_tilt: -0.1863, l_shoulder_pitch: 0.6108, l_shoulder_roll: 0.1999, l_elbow: 1.8597, r_shoulder_pitch: 1.4765, r_shoulder_roll: 0.2, r_elbow: 0.9284, l_hip_yaw: -0.1927, l_hip_roll: 0.1129,
    l_hip_pitch: 0.5269, l_knee: 0.7308, l_ankle_pitch: 0.2336, l_ankle_roll: -0.0551, r_hip_yaw: -0.1932, r_hip_roll: 0.0963, r_hip_pitch: 0.2384, r_knee: 0.6454, r_ankle_pitch: 0.4367, r_ankle_roll: -0.0385}
- beat: 15.625
  pose: {head_pan: -0.0917, head_tilt: -0.184, l_shoulder_pitch: 0.6144, l_shoulder_roll: 0.2037, l_elbow: 1.8519, r_shoulder_pitch: 1.476, r_shoulder_roll: 0.2, r_elbow: 0.9268, l_hip_yaw: -0.1875, l_hip_roll: 0.1149,
    l_hip_pitch: 0.5274, l_knee: 0.7321, l_ankle_pitch: 0.2348, l_ankle_roll: -0.0557, r_hip_yaw: -0.188, r_hip_roll: 0.0986, r_hip_pitch: 0.2394, r_knee: 0.6442, r_ankle_pitch: 0.4349, r_ankle_roll: -0.0394}
- beat: 15.75
  pose: {head_pan: -0.0916, head_tilt: -0.1836, l_shoulder_pitch: 0.6157, l_shoulder_roll: 0.2101, l_elbow: 1.8441, r_shoulder_pitch: 1.4707, r_shoulder_roll: 0.2, r_elbow: 0.9264, l_hip_yaw: -0.1846, l_hip_roll: 0.1158,
    l_hip_pitch: 0.5237, l_knee: 0.7362, l_ankle_pitch: 0.2391, l_ankle_roll: -0.056, r_hip_yaw: -0.185, r_hip_roll: 0.0997, r_hip_pitch: 0.2343, r_knee: 0.6434, r_ankle_pitch: 0.4356, r_ankle_roll: -0.0398}
- beat: 15.875
  pose: {head_pan: -0.0914, head_tilt: -0.1836, l_shoulder_pitch: 0.614, l_shoulder_roll: 0.2133, l_elbow: 1.8415, r_shoulder_pitch: 1.4656, r_shoulder_roll: 0.2, r_elbow: 0.9282, l_hip_yaw: -0.1827, l_hip_roll: 0.1162,
    l_hip_pitch: 0.5208, l_knee: 0.7391, l_ankle_pitch: 0.2422, l_ankle_roll: -0.0561, r_hip_yaw: -0.1831, r_hip_roll: 0.1002, r_hip_pitch: 0.2304, r_knee: 0.6429, r_ankle_pitch: 0.4363, r_ankle_roll: -0.0401}
- beat: 16
  pose: {head_pan: -0.0914, head_tilt: -0.1836, l_shoulder_pitch: 0.6125, l_shoulder_roll: 0.2146, l_elbow: 1.8408, r_shoulder_pitch: 1.4627, r_shoulder_roll: 0.2, r_elbow: 0.9295, l_hip_yaw: -0.1817, l_hip_roll: 0.1164,
    l_hip_pitch: 0.5194, l_knee: 0.7406, l_ankle_pitch: 0.2438, l_ankle_roll: -0.0561, r_hip_yaw: -0.1821, r_hip_roll: 0.1005, r_hip_pitch: 0.2285, r_knee: 0.6427, r_ankle_pitch: 0.4367, r_ankle_roll: -0.0402}
