# retargeted by dance import-bvh from test2.bvh
name: bvhtools_test2_bars_061_064
beats: 16
tempo_bpm: 128.9
description: retargeted from test2.bvh, bars 61-64, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0165, head_tilt: -0.2318, l_shoulder_pitch: -0.2498, l_shoulder_roll: 0.5442, l_elbow: 1.2138, r_shoulder_pitch: 0.4248, r_shoulder_roll: -1.21, r_elbow: 1.5388, l_hip_yaw: -0.1212,
    l_hip_roll: 0.0989, l_hip_pitch: 0.6085, l_knee: 0.5721, l_ankle_pitch: 0.2477, l_ankle_roll: -0.126, r_hip_yaw: -0.2036, r_hip_roll: -0.1822, r_hip_pitch: 0.751, r_knee: 0.5998, r_ankle_pitch: 0.1365,
    r_ankle_roll: 0.1669}
- beat: 0.125
  pose: {head_pan: 0.0029, head_tilt: -0.2198, l_shoulder_pitch: -0.2914, l_shoulder_roll: 0.5561, l_elbow: 1.3066, r_shoulder_pitch: 0.447, r_shoulder_roll: -1.3349, r_elbow: 1.6699, l_hip_yaw: -0.1001,
    l_hip_roll: 0.0848, l_hip_pitch: 0.6157, l_knee: 0.5722, l_ankle_pitch: 0.2487, l_ankle_roll: -0.1209, r_hip_yaw: -0.1848, r_hip_roll: -0.1949, r_hip_pitch: 0.7636, r_knee: 0.5919, r_ankle_pitch: 0.1252,
    r_ankle_roll: 0.1711}
- beat: 0.25
  pose: {head_pan: 0.0202, head_tilt: -0.2112, l_shoulder_pitch: -0.3636, l_shoulder_roll: 0.5933, l_elbow: 1.3686, r_shoulder_pitch: 0.387, r_shoulder_roll: -1.4251, r_elbow: 1.8025, l_hip_yaw: -0.0696,
    l_hip_roll: 0.0682, l_hip_pitch: 0.6138, l_knee: 0.576, l_ankle_pitch: 0.257, l_ankle_roll: -0.1157, r_hip_yaw: -0.1549, r_hip_roll: -0.2102, r_hip_pitch: 0.7695, r_knee: 0.585, r_ankle_pitch: 0.1164,
    r_ankle_roll: 0.1753}
- beat: 0.375
  pose: {head_pan: 0.0276, head_tilt: -0.2104, l_shoulder_pitch: -0.4135, l_shoulder_roll: 0.6423, l_elbow: 1.3914, r_shoulder_pitch: 0.3429, r_shoulder_roll: -1.4622, r_elbow: 1.8821, l_hip_yaw: -0.0409,
    l_hip_roll: 0.0643, l_hip_pitch: 0.6115, l_knee: 0.5847, l_ankle_pitch: 0.2676, l_ankle_roll: -0.1151, r_hip_yaw: -0.126, r_hip_roll: -0.2132, r_hip_pitch: 0.7685, r_knee: 0.5763, r_ankle_pitch: 0.1086,
    r_ankle_roll: 0.1749}
- beat: 0.5
  pose: {head_pan: 0.0255, head_tilt: -0.2236, l_shoulder_pitch: -0.3853, l_shoulder_roll: 0.6821, l_elbow: 1.3683, r_shoulder_pitch: 0.401, r_shoulder_roll: -1.459, r_elbow: 1.8519, l_hip_yaw: -0.0294,
    l_hip_roll: 0.0734, l_hip_pitch: 0.6155, l_knee: 0.5924, l_ankle_pitch: 0.2718, l_ankle_roll: -0.1187, r_hip_yaw: -0.1142, r_hip_roll: -0.2036, r_hip_pitch: 0.7666, r_knee: 0.5684, r_ankle_pitch: 0.1023,
    r_ankle_roll: 0.1708}
- beat: 0.625
  pose: {head_pan: 0.0194, head_tilt: -0.2464, l_shoulder_pitch: -0.3176, l_shoulder_roll: 0.7114, l_elbow: 1.3338, r_shoulder_pitch: 0.4999, r_shoulder_roll: -1.4643, r_elbow: 1.7482, l_hip_yaw: -0.0334,
    l_hip_roll: 0.0803, l_hip_pitch: 0.6149, l_knee: 0.5952, l_ankle_pitch: 0.272, l_ankle_roll: -0.1209, r_hip_yaw: -0.1172, r_hip_roll: -0.197, r_hip_pitch: 0.7619, r_knee: 0.5683, r_ankle_pitch: 0.103,
    r_ankle_roll: 0.1686}
- beat: 0.75
  pose: {head_pan: 0.0137, head_tilt: -0.2646, l_shoulder_pitch: -0.2686, l_shoulder_roll: 0.7361, l_elbow: 1.3293, r_shoulder_pitch: 0.5442, r_shoulder_roll: -1.4892, r_elbow: 1.6603, l_hip_yaw: -0.0446,
    l_hip_roll: 0.0814, l_hip_pitch: 0.6063, l_knee: 0.594, l_ankle_pitch: 0.2717, l_ankle_roll: -0.121, r_hip_yaw: -0.1263, r_hip_roll: -0.1968, r_hip_pitch: 0.7538, r_knee: 0.5754, r_ankle_pitch: 0.1105,
    r_ankle_roll: 0.1689}
- beat: 0.875
  pose: {head_pan: 0.0113, head_tilt: -0.2701, l_shoulder_pitch: -0.255, l_shoulder_roll: 0.7376, l_elbow: 1.3579, r_shoulder_pitch: 0.5185, r_shoulder_roll: -1.5026, r_elbow: 1.6628, l_hip_yaw: -0.0572,
    l_hip_roll: 0.0783, l_hip_pitch: 0.5969, l_knee: 0.5898, l_ankle_pitch: 0.2703, l_ankle_roll: -0.1198, r_hip_yaw: -0.1372, r_hip_roll: -0.2009, r_hip_pitch: 0.7477, r_knee: 0.5848, r_ankle_pitch: 0.1195,
    r_ankle_roll: 0.1705}
- beat: 1
  pose: {head_pan: 0.0095, head_tilt: -0.2696, l_shoulder_pitch: -0.2571, l_shoulder_roll: 0.6978, l_elbow: 1.3876, r_shoulder_pitch: 0.5259, r_shoulder_roll: -1.4597, r_elbow: 1.7343, l_hip_yaw: -0.0707,
    l_hip_roll: 0.0703, l_hip_pitch: 0.5908, l_knee: 0.5827, l_ankle_pitch: 0.2662, l_ankle_roll: -0.117, r_hip_yaw: -0.1502, r_hip_roll: -0.2097, r_hip_pitch: 0.7473, r_knee: 0.5946, r_ankle_pitch: 0.1273,
    r_ankle_roll: 0.1739}
- beat: 1.125
  pose: {head_pan: 0.0035, head_tilt: -0.2695, l_shoulder_pitch: -0.2638, l_shoulder_roll: 0.6643, l_elbow: 1.4094, r_shoulder_pitch: 0.5929, r_shoulder_roll: -1.3941, r_elbow: 1.7567, l_hip_yaw: -0.0827,
    l_hip_roll: 0.063, l_hip_pitch: 0.5847, l_knee: 0.5772, l_ankle_pitch: 0.2633, l_ankle_roll: -0.1144, r_hip_yaw: -0.1615, r_hip_roll: -0.2178, r_hip_pitch: 0.7457, r_knee: 0.6033, r_ankle_pitch: 0.1346,
    r_ankle_roll: 0.1771}
- beat: 1.25
  pose: {head_pan: -0.0043, head_tilt: -0.2659, l_shoulder_pitch: -0.289, l_shoulder_roll: 0.6621, l_elbow: 1.4324, r_shoulder_pitch: 0.6239, r_shoulder_roll: -1.3616, r_elbow: 1.7174, l_hip_yaw: -0.0838,
    l_hip_roll: 0.0564, l_hip_pitch: 0.5775, l_knee: 0.5763, l_ankle_pitch: 0.2653, l_ankle_roll: -0.1118, r_hip_yaw: -0.1615, r_hip_roll: -0.2249, r_hip_pitch: 0.7419, r_knee: 0.6077, r_ankle_pitch: 0.1388,
    r_ankle_roll: 0.18}
- beat: 1.375
  pose: {head_pan: -0.0086, head_tilt: -0.2592, l_shoulder_pitch: -0.3348, l_shoulder_roll: 0.6611, l_elbow: 1.4495, r_shoulder_pitch: 0.559, r_shoulder_roll: -1.3326, r_elbow: 1.7064, l_hip_yaw: -0.0672,
    l_hip_roll: 0.0429, l_hip_pitch: 0.5671, l_knee: 0.5784, l_ankle_pitch: 0.273, l_ankle_roll: -0.107, r_hip_yaw: -0.1438, r_hip_roll: -0.2386, r_hip_pitch: 0.7389, r_knee: 0.6088, r_ankle_pitch: 0.1391,
    r_ankle_roll: 0.1846}
- beat: 1.5
  pose: {head_pan: -0.0098, head_tilt: -0.2549, l_shoulder_pitch: -0.3729, l_shoulder_roll: 0.6288, l_elbow: 1.4568, r_shoulder_pitch: 0.4573, r_shoulder_roll: -1.2424, r_elbow: 1.7595, l_hip_yaw: -0.0382,
    l_hip_roll: 0.0188, l_hip_pitch: 0.5492, l_knee: 0.5803, l_ankle_pitch: 0.285, l_ankle_roll: -0.0991, r_hip_yaw: -0.1131, r_hip_roll: -0.2632, r_hip_pitch: 0.7354, r_knee: 0.612, r_ankle_pitch: 0.1397,
    r_ankle_roll: 0.1925}
- beat: 1.625
  pose: {head_pan: -0.0124, head_tilt: -0.2533, l_shoulder_pitch: -0.3878, l_shoulder_roll: 0.5862, l_elbow: 1.473, r_shoulder_pitch: 0.4055, r_shoulder_roll: -1.1376, r_elbow: 1.7722, l_hip_yaw: -0.0065,
    l_hip_roll: -0.0083, l_hip_pitch: 0.5264, l_knee: 0.5826, l_ankle_pitch: 0.2987, l_ankle_roll: -0.0901, r_hip_yaw: -0.0788, r_hip_roll: -0.2916, r_hip_pitch: 0.7291, r_knee: 0.6176, r_ankle_pitch: 0.1418,
    r_ankle_roll: 0.2021}
- beat: 1.75
  pose: {head_pan: -0.0151, head_tilt: -0.2547, l_shoulder_pitch: -0.4, l_shoulder_roll: 0.5552, l_elbow: 1.5028, r_shoulder_pitch: 0.3776, r_shoulder_roll: -1.0745, r_elbow: 1.7122, l_hip_yaw: 0.0302,
    l_hip_roll: -0.0328, l_hip_pitch: 0.5003, l_knee: 0.5871, l_ankle_pitch: 0.3154, l_ankle_roll: -0.0817, r_hip_yaw: -0.0388, r_hip_roll: -0.3182, r_hip_pitch: 0.7191, r_knee: 0.6225, r_ankle_pitch: 0.1441,
    r_ankle_roll: 0.2117}
- beat: 1.875
  pose: {head_pan: -0.013, head_tilt: -0.2601, l_shoulder_pitch: -0.4341, l_shoulder_roll: 0.5345, l_elbow: 1.5365, r_shoulder_pitch: 0.2999, r_shoulder_roll: -1.0348, r_elbow: 1.6645, l_hip_yaw: 0.0754,
    l_hip_roll: -0.0542, l_hip_pitch: 0.4697, l_knee: 0.5926, l_ankle_pitch: 0.3359, l_ankle_roll: -0.0749, r_hip_yaw: 0.0101, r_hip_roll: -0.3424, r_hip_pitch: 0.7063, r_knee: 0.6279, r_ankle_pitch: 0.1474,
    r_ankle_roll: 0.2204}
- beat: 2
  pose: {head_pan: -0.006, head_tilt: -0.2678, l_shoulder_pitch: -0.4879, l_shoulder_roll: 0.507, l_elbow: 1.5641, r_shoulder_pitch: 0.1943, r_shoulder_roll: -0.9466, r_elbow: 1.7111, l_hip_yaw: 0.1232,
    l_hip_roll: -0.0718, l_hip_pitch: 0.4332, l_knee: 0.5956, l_ankle_pitch: 0.3573, l_ankle_roll: -0.0708, r_hip_yaw: 0.0624, r_hip_roll: -0.3638, r_hip_pitch: 0.6916, r_knee: 0.6385, r_ankle_pitch: 0.1551,
    r_ankle_roll: 0.2273}
- beat: 2.125
  pose: {head_pan: -0.0017, head_tilt: -0.2718, l_shoulder_pitch: -0.5309, l_shoulder_roll: 0.4755, l_elbow: 1.5833, r_shoulder_pitch: 0.1486, r_shoulder_roll: -0.8223, r_elbow: 1.7707, l_hip_yaw: 0.1604,
    l_hip_roll: -0.0831, l_hip_pitch: 0.3961, l_knee: 0.5966, l_ankle_pitch: 0.3756, l_ankle_roll: -0.0691, r_hip_yaw: 0.105, r_hip_roll: -0.3789, r_hip_pitch: 0.6746, r_knee: 0.6537, r_ankle_pitch: 0.167,
    r_ankle_roll: 0.2317}
- beat: 2.25
  pose: {head_pan: -0.0026, head_tilt: -0.267, l_shoulder_pitch: -0.538, l_shoulder_roll: 0.4603, l_elbow: 1.5945, r_shoulder_pitch: 0.1634, r_shoulder_roll: -0.7166, r_elbow: 1.7508, l_hip_yaw: 0.1734,
    l_hip_roll: -0.0881, l_hip_pitch: 0.3661, l_knee: 0.5961, l_ankle_pitch: 0.3862, l_ankle_roll: -0.0686, r_hip_yaw: 0.1234, r_hip_roll: -0.3864, r_hip_pitch: 0.6573, r_knee: 0.6708, r_ankle_pitch: 0.1818,
    r_ankle_roll: 0.2336}
- beat: 2.375
  pose: {head_pan: -0.0056, head_tilt: -0.2528, l_shoulder_pitch: -0.5057, l_shoulder_roll: 0.4697, l_elbow: 1.6108, r_shoulder_pitch: 0.1474, r_shoulder_roll: -0.6653, r_elbow: 1.6636, l_hip_yaw: 0.1536,
    l_hip_roll: -0.0895, l_hip_pitch: 0.3492, l_knee: 0.5924, l_ankle_pitch: 0.3864, l_ankle_roll: -0.068, r_hip_yaw: 0.1077, r_hip_roll: -0.3881, r_hip_pitch: 0.6431, r_knee: 0.6881, r_ankle_pitch: 0.1993,
    r_ankle_roll: 0.2339}
- beat: 2.5
  pose: {head_pan: -0.0069, head_tilt: -0.2349, l_shoulder_pitch: -0.4548, l_shoulder_roll: 0.4806, l_elbow: 1.6594, r_shoulder_pitch: 0.0546, r_shoulder_roll: -0.6248, r_elbow: 1.5995, l_hip_yaw: 0.1048,
    l_hip_roll: -0.0909, l_hip_pitch: 0.3465, l_knee: 0.5844, l_ankle_pitch: 0.3764, l_ankle_roll: -0.0671, r_hip_yaw: 0.0607, r_hip_roll: -0.3883, r_hip_pitch: 0.6356, r_knee: 0.705, r_ankle_pitch: 0.2185,
    r_ankle_roll: 0.2333}
- beat: 2.625
  pose: {head_pan: -0.0078, head_tilt: -0.2226, l_shoulder_pitch: -0.3982, l_shoulder_roll: 0.473, l_elbow: 1.7426, r_shoulder_pitch: -0.0275, r_shoulder_roll: -0.5498, r_elbow: 1.5548, l_hip_yaw: 0.0419,
    l_hip_roll: -0.0911, l_hip_pitch: 0.3562, l_knee: 0.5743, l_ankle_pitch: 0.3592, l_ankle_roll: -0.0669, r_hip_yaw: -0.0029, r_hip_roll: -0.3873, r_hip_pitch: 0.6356, r_knee: 0.7188, r_ankle_pitch: 0.235,
    r_ankle_roll: 0.2324}
- beat: 2.75
  pose: {head_pan: -0.0094, head_tilt: -0.2197, l_shoulder_pitch: -0.3229, l_shoulder_roll: 0.4576, l_elbow: 1.8461, r_shoulder_pitch: -0.0206, r_shoulder_roll: -0.4899, r_elbow: 1.47, l_hip_yaw: -0.0243,
    l_hip_roll: -0.0862, l_hip_pitch: 0.3798, l_knee: 0.565, l_ankle_pitch: 0.3364, l_ankle_roll: -0.0683, r_hip_yaw: -0.0721, r_hip_roll: -0.3815, r_hip_pitch: 0.644, r_knee: 0.7242, r_ankle_pitch: 0.2426,
    r_ankle_roll: 0.2306}
- beat: 2.875
  pose: {head_pan: -0.0099, head_tilt: -0.2256, l_shoulder_pitch: -0.2134, l_shoulder_roll: 0.4565, l_elbow: 1.9547, r_shoulder_pitch: 0.076, r_shoulder_roll: -0.514, r_elbow: 1.3414, l_hip_yaw: -0.0824,
    l_hip_roll: -0.0717, l_hip_pitch: 0.4178, l_knee: 0.5589, l_ankle_pitch: 0.3102, l_ankle_roll: -0.072, r_hip_yaw: -0.1354, r_hip_roll: -0.3661, r_hip_pitch: 0.6613, r_knee: 0.7171, r_ankle_pitch: 0.2364,
    r_ankle_roll: 0.2269}
- beat: 3
  pose: {head_pan: -0.0067, head_tilt: -0.2365, l_shoulder_pitch: -0.0753, l_shoulder_roll: 0.466, l_elbow: 2.0604, r_shoulder_pitch: 0.199, r_shoulder_roll: -0.5927, r_elbow: 1.2298, l_hip_yaw: -0.1223,
    l_hip_roll: -0.0461, l_hip_pitch: 0.4668, l_knee: 0.5548, l_ankle_pitch: 0.2832, l_ankle_roll: -0.0792, r_hip_yaw: -0.1827, r_hip_roll: -0.3387, r_hip_pitch: 0.688, r_knee: 0.6983, r_ankle_pitch: 0.2169,
    r_ankle_roll: 0.2195}
- beat: 3.125
  pose: {head_pan: 0.0002, head_tilt: -0.246, l_shoulder_pitch: 0.0706, l_shoulder_roll: 0.4504, l_elbow: 2.1515, r_shoulder_pitch: 0.3192, r_shoulder_roll: -0.6233, r_elbow: 1.2032, l_hip_yaw: -0.1438,
    l_hip_roll: -0.0131, l_hip_pitch: 0.5216, l_knee: 0.5504, l_ankle_pitch: 0.2563, l_ankle_roll: -0.0897, r_hip_yaw: -0.2131, r_hip_roll: -0.303, r_hip_pitch: 0.7225, r_knee: 0.6736, r_ankle_pitch: 0.1892,
    r_ankle_roll: 0.2083}
- beat: 3.25
  pose: {head_pan: 0.0074, head_tilt: -0.251, l_shoulder_pitch: 0.2063, l_shoulder_roll: 0.3904, l_elbow: 2.2113, r_shoulder_pitch: 0.4436, r_shoulder_roll: -0.585, r_elbow: 1.2678, l_hip_yaw: -0.1485,
    l_hip_roll: 0.0227, l_hip_pitch: 0.5786, l_knee: 0.5465, l_ankle_pitch: 0.2309, l_ankle_roll: -0.1023, r_hip_yaw: -0.2273, r_hip_roll: -0.2636, r_hip_pitch: 0.7614, r_knee: 0.6453, r_ankle_pitch: 0.1561,
    r_ankle_roll: 0.1946}
- beat: 3.375
  pose: {head_pan: 0.0099, head_tilt: -0.2512, l_shoulder_pitch: 0.3125, l_shoulder_roll: 0.3073, l_elbow: 2.235, r_shoulder_pitch: 0.5728, r_shoulder_roll: -0.5621, r_elbow: 1.351, l_hip_yaw: -0.1413,
    l_hip_roll: 0.0565, l_hip_pitch: 0.6355, l_knee: 0.5453, l_ankle_pitch: 0.2092, l_ankle_roll: -0.1139, r_hip_yaw: -0.2294, r_hip_roll: -0.2256, r_hip_pitch: 0.7998, r_knee: 0.6133, r_ankle_pitch: 0.1202,
    r_ankle_roll: 0.1817}
- beat: 3.5
  pose: {head_pan: 0.0073, head_tilt: -0.2459, l_shoulder_pitch: 0.3846, l_shoulder_roll: 0.2457, l_elbow: 2.2377, r_shoulder_pitch: 0.6605, r_shoulder_roll: -0.6282, r_elbow: 1.4157, l_hip_yaw: -0.1296,
    l_hip_roll: 0.0839, l_hip_pitch: 0.6898, l_knee: 0.5465, l_ankle_pitch: 0.1916, l_ankle_roll: -0.1223, r_hip_yaw: -0.2269, r_hip_roll: -0.1941, r_hip_pitch: 0.8349, r_knee: 0.5801, r_ankle_pitch: 0.0852,
    r_ankle_roll: 0.1723}
- beat: 3.625
  pose: {head_pan: 0.0052, head_tilt: -0.2371, l_shoulder_pitch: 0.4291, l_shoulder_roll: 0.2178, l_elbow: 2.2356, r_shoulder_pitch: 0.6511, r_shoulder_roll: -0.7183, r_elbow: 1.5042, l_hip_yaw: -0.1136,
    l_hip_roll: 0.0999, l_hip_pitch: 0.7364, l_knee: 0.5489, l_ankle_pitch: 0.1795, l_ankle_roll: -0.1268, r_hip_yaw: -0.2191, r_hip_roll: -0.1742, r_hip_pitch: 0.8663, r_knee: 0.5498, r_ankle_pitch: 0.0544,
    r_ankle_roll: 0.1669}
- beat: 3.75
  pose: {head_pan: 0.0061, head_tilt: -0.2277, l_shoulder_pitch: 0.4428, l_shoulder_roll: 0.2098, l_elbow: 2.2321, r_shoulder_pitch: 0.5497, r_shoulder_roll: -0.7398, r_elbow: 1.597, l_hip_yaw: -0.0906,
    l_hip_roll: 0.1014, l_hip_pitch: 0.7676, l_knee: 0.5538, l_ankle_pitch: 0.1767, l_ankle_roll: -0.1271, r_hip_yaw: -0.2021, r_hip_roll: -0.1692, r_hip_pitch: 0.8891, r_knee: 0.5255, r_ankle_pitch: 0.0306,
    r_ankle_roll: 0.1655}
- beat: 3.875
  pose: {head_pan: 0.0067, head_tilt: -0.2147, l_shoulder_pitch: 0.4242, l_shoulder_roll: 0.2099, l_elbow: 2.2224, r_shoulder_pitch: 0.4066, r_shoulder_roll: -0.6576, r_elbow: 1.6149, l_hip_yaw: -0.0667,
    l_hip_roll: 0.0921, l_hip_pitch: 0.7733, l_knee: 0.5607, l_ankle_pitch: 0.1844, l_ankle_roll: -0.1245, r_hip_yaw: -0.1799, r_hip_roll: -0.1768, r_hip_pitch: 0.8949, r_knee: 0.5137, r_ankle_pitch: 0.0206,
    r_ankle_roll: 0.1671}
- beat: 4
  pose: {head_pan: 0.0037, head_tilt: -0.1849, l_shoulder_pitch: 0.3713, l_shoulder_roll: 0.221, l_elbow: 2.1934, r_shoulder_pitch: 0.2562, r_shoulder_roll: -0.52, r_elbow: 1.54, l_hip_yaw: -0.056, l_hip_roll: 0.0813,
    l_hip_pitch: 0.7496, l_knee: 0.5635, l_ankle_pitch: 0.1983, l_ankle_roll: -0.1219, r_hip_yaw: -0.1657, r_hip_roll: -0.1883, r_hip_pitch: 0.8802, r_knee: 0.5218, r_ankle_pitch: 0.0319, r_ankle_roll: 0.1691}
- beat: 4.125
  pose: {head_pan: 0.0009, head_tilt: -0.1304, l_shoulder_pitch: 0.285, l_shoulder_roll: 0.245, l_elbow: 2.1376, r_shoulder_pitch: 0.1058, r_shoulder_roll: -0.374, r_elbow: 1.469, l_hip_yaw: -0.0589, l_hip_roll: 0.0709,
    l_hip_pitch: 0.7158, l_knee: 0.5574, l_ankle_pitch: 0.2086, l_ankle_roll: -0.12, r_hip_yaw: -0.1641, r_hip_roll: -0.2005, r_hip_pitch: 0.8621, r_knee: 0.5429, r_ankle_pitch: 0.0547, r_ankle_roll: 0.1709}
- beat: 4.25
  pose: {head_pan: -0.0032, head_tilt: -0.0631, l_shoulder_pitch: 0.1782, l_shoulder_roll: 0.2786, l_elbow: 2.0501, r_shoulder_pitch: -0.0376, r_shoulder_roll: -0.2483, r_elbow: 1.4874, l_hip_yaw: -0.0613,
    l_hip_roll: 0.0611, l_hip_pitch: 0.6906, l_knee: 0.5487, l_ankle_pitch: 0.2149, l_ankle_roll: -0.1187, r_hip_yaw: -0.1639, r_hip_roll: -0.2114, r_hip_pitch: 0.8523, r_knee: 0.5611, r_ankle_pitch: 0.0733,
    r_ankle_roll: 0.1722}
- beat: 4.375
  pose: {head_pan: -0.017, head_tilt: -0.0079, l_shoulder_pitch: 0.0968, l_shoulder_roll: 0.313, l_elbow: 1.9268, r_shoulder_pitch: -0.1429, r_shoulder_roll: -0.194, r_elbow: 1.5922, l_hip_yaw: -0.0572,
    l_hip_roll: 0.0593, l_hip_pitch: 0.6735, l_knee: 0.5482, l_ankle_pitch: 0.2232, l_ankle_roll: -0.1194, r_hip_yaw: -0.1575, r_hip_roll: -0.2137, r_hip_pitch: 0.8414, r_knee: 0.5693, r_ankle_pitch: 0.0842,
    r_ankle_roll: 0.1713}
- beat: 4.5
  pose: {head_pan: -0.0357, head_tilt: 0.0221, l_shoulder_pitch: 0.0995, l_shoulder_roll: 0.3195, l_elbow: 1.782, r_shoulder_pitch: -0.1501, r_shoulder_roll: -0.2409, r_elbow: 1.7013, l_hip_yaw: -0.0608,
    l_hip_roll: 0.069, l_hip_pitch: 0.6582, l_knee: 0.555, l_ankle_pitch: 0.2315, l_ankle_roll: -0.1223, r_hip_yaw: -0.1571, r_hip_roll: -0.2053, r_hip_pitch: 0.822, r_knee: 0.5744, r_ankle_pitch: 0.0938,
    r_ankle_roll: 0.1683}
- beat: 4.625
  pose: {head_pan: -0.0422, head_tilt: 0.0323, l_shoulder_pitch: 0.1425, l_shoulder_roll: 0.2854, l_elbow: 1.633, r_shoulder_pitch: -0.0593, r_shoulder_roll: -0.3266, r_elbow: 1.7694, l_hip_yaw: -0.072,
    l_hip_roll: 0.0885, l_hip_pitch: 0.6423, l_knee: 0.5665, l_ankle_pitch: 0.2399, l_ankle_roll: -0.1277, r_hip_yaw: -0.1628, r_hip_roll: -0.1878, r_hip_pitch: 0.7949, r_knee: 0.5785, r_ankle_pitch: 0.104,
    r_ankle_roll: 0.1631}
- beat: 4.75
  pose: {head_pan: -0.029, head_tilt: 0.032, l_shoulder_pitch: 0.1319, l_shoulder_roll: 0.2571, l_elbow: 1.494, r_shoulder_pitch: 0.0801, r_shoulder_roll: -0.3901, r_elbow: 1.8115, l_hip_yaw: -0.0818, l_hip_roll: 0.1166,
    l_hip_pitch: 0.6225, l_knee: 0.5825, l_ankle_pitch: 0.253, l_ankle_roll: -0.1364, r_hip_yaw: -0.1659, r_hip_roll: -0.1619, r_hip_pitch: 0.7602, r_knee: 0.5812, r_ankle_pitch: 0.1162, r_ankle_roll: 0.1545}
- beat: 4.875
  pose: {head_pan: 0.0014, head_tilt: 0.0278, l_shoulder_pitch: 0.0319, l_shoulder_roll: 0.3036, l_elbow: 1.4046, r_shoulder_pitch: 0.2303, r_shoulder_roll: -0.441, r_elbow: 1.8591, l_hip_yaw: -0.09, l_hip_roll: 0.1503,
    l_hip_pitch: 0.5986, l_knee: 0.5994, l_ankle_pitch: 0.2701, l_ankle_roll: -0.1482, r_hip_yaw: -0.1672, r_hip_roll: -0.1305, r_hip_pitch: 0.7215, r_knee: 0.5845, r_ankle_pitch: 0.1317, r_ankle_roll: 0.143}
- beat: 5
  pose: {head_pan: 0.0389, head_tilt: 0.0248, l_shoulder_pitch: -0.1099, l_shoulder_roll: 0.4102, l_elbow: 1.4201, r_shoulder_pitch: 0.3814, r_shoulder_roll: -0.5282, r_elbow: 1.8805, l_hip_yaw: -0.0993,
    l_hip_roll: 0.1826, l_hip_pitch: 0.5732, l_knee: 0.6156, l_ankle_pitch: 0.2879, l_ankle_roll: -0.1598, r_hip_yaw: -0.1697, r_hip_roll: -0.1006, r_hip_pitch: 0.683, r_knee: 0.5887, r_ankle_pitch: 0.1485,
    r_ankle_roll: 0.132}
- beat: 5.125
  pose: {head_pan: 0.0721, head_tilt: 0.0245, l_shoulder_pitch: -0.2598, l_shoulder_roll: 0.5012, l_elbow: 1.5237, r_shoulder_pitch: 0.5324, r_shoulder_roll: -0.6358, r_elbow: 1.8277, l_hip_yaw: -0.103,
    l_hip_roll: 0.2044, l_hip_pitch: 0.5496, l_knee: 0.6314, l_ankle_pitch: 0.3057, l_ankle_roll: -0.1668, r_hip_yaw: -0.1673, r_hip_roll: -0.0806, r_hip_pitch: 0.6496, r_knee: 0.5913, r_ankle_pitch: 0.1617,
    r_ankle_roll: 0.1253}
- beat: 5.25
  pose: {head_pan: 0.088, head_tilt: 0.0259, l_shoulder_pitch: -0.4077, l_shoulder_roll: 0.5211, l_elbow: 1.657, r_shoulder_pitch: 0.6822, r_shoulder_roll: -0.7164, r_elbow: 1.7106, l_hip_yaw: -0.0959,
    l_hip_roll: 0.213, l_hip_pitch: 0.5331, l_knee: 0.6454, l_ankle_pitch: 0.3216, l_ankle_roll: -0.1682, r_hip_yaw: -0.1559, r_hip_roll: -0.073, r_hip_pitch: 0.6278, r_knee: 0.5901, r_ankle_pitch: 0.1673,
    r_ankle_roll: 0.1239}
- beat: 5.375
  pose: {head_pan: 0.0717, head_tilt: 0.0313, l_shoulder_pitch: -0.5335, l_shoulder_roll: 0.4729, l_elbow: 1.76, r_shoulder_pitch: 0.8191, r_shoulder_roll: -0.7647, r_elbow: 1.5827, l_hip_yaw: -0.0842,
    l_hip_roll: 0.2247, l_hip_pitch: 0.5291, l_knee: 0.66, l_ankle_pitch: 0.3344, l_ankle_roll: -0.1703, r_hip_yaw: -0.1426, r_hip_roll: -0.0616, r_hip_pitch: 0.6155, r_knee: 0.5825, r_ankle_pitch: 0.1657,
    r_ankle_roll: 0.1219}
- beat: 5.5
  pose: {head_pan: 0.0362, head_tilt: 0.042, l_shoulder_pitch: -0.5828, l_shoulder_roll: 0.4264, l_elbow: 1.801, r_shoulder_pitch: 0.8947, r_shoulder_roll: -0.8309, r_elbow: 1.5169, l_hip_yaw: -0.084, l_hip_roll: 0.2561,
    l_hip_pitch: 0.5371, l_knee: 0.676, l_ankle_pitch: 0.3426, l_ankle_roll: -0.1798, r_hip_yaw: -0.1426, r_hip_roll: -0.0313, r_hip_pitch: 0.6054, r_knee: 0.5705, r_ankle_pitch: 0.1622, r_ankle_roll: 0.1134}
- beat: 5.625
  pose: {head_pan: 0.009, head_tilt: 0.0497, l_shoulder_pitch: -0.5275, l_shoulder_roll: 0.4086, l_elbow: 1.8073, r_shoulder_pitch: 0.8639, r_shoulder_roll: -0.8949, r_elbow: 1.5462, l_hip_yaw: -0.094,
    l_hip_roll: 0.2878, l_hip_pitch: 0.5521, l_knee: 0.6852, l_ankle_pitch: 0.3421, l_ankle_roll: -0.1906, r_hip_yaw: -0.1543, r_hip_roll: -0.0009, r_hip_pitch: 0.6025, r_knee: 0.5608, r_ankle_pitch: 0.1585,
    r_ankle_roll: 0.1042}
- beat: 5.75
  pose: {head_pan: -0.0052, head_tilt: 0.0525, l_shoulder_pitch: -0.4011, l_shoulder_roll: 0.3882, l_elbow: 1.8029, r_shoulder_pitch: 0.7478, r_shoulder_roll: -0.8912, r_elbow: 1.6107, l_hip_yaw: -0.0976,
    l_hip_roll: 0.2977, l_hip_pitch: 0.5719, l_knee: 0.6841, l_ankle_pitch: 0.3332, l_ankle_roll: -0.1945, r_hip_yaw: -0.1614, r_hip_roll: 0.0092, r_hip_pitch: 0.6152, r_knee: 0.5541, r_ankle_pitch: 0.1501,
    r_ankle_roll: 0.1008}
- beat: 5.875
  pose: {head_pan: -0.0101, head_tilt: 0.0621, l_shoulder_pitch: -0.2526, l_shoulder_roll: 0.3268, l_elbow: 1.7828, r_shoulder_pitch: 0.6068, r_shoulder_roll: -0.7976, r_elbow: 1.5985, l_hip_yaw: -0.0835,
    l_hip_roll: 0.2724, l_hip_pitch: 0.5915, l_knee: 0.6749, l_ankle_pitch: 0.321, l_ankle_roll: -0.1857, r_hip_yaw: -0.1519, r_hip_roll: -0.0139, r_hip_pitch: 0.6443, r_knee: 0.5507, r_ankle_pitch: 0.1353,
    r_ankle_roll: 0.1085}
- beat: 6
  pose: {head_pan: -0.0075, head_tilt: 0.09, l_shoulder_pitch: -0.1019, l_shoulder_roll: 0.2422, l_elbow: 1.7629, r_shoulder_pitch: 0.4913, r_shoulder_roll: -0.6595, r_elbow: 1.4936, l_hip_yaw: -0.0549,
    l_hip_roll: 0.2009, l_hip_pitch: 0.5987, l_knee: 0.6552, l_ankle_pitch: 0.3085, l_ankle_roll: -0.1607, r_hip_yaw: -0.1274, r_hip_roll: -0.0825, r_hip_pitch: 0.6839, r_knee: 0.5566, r_ankle_pitch: 0.1207,
    r_ankle_roll: 0.1317}
- beat: 6.125
  pose: {head_pan: -0.0094, head_tilt: 0.1263, l_shoulder_pitch: 0.0469, l_shoulder_roll: 0.1893, l_elbow: 1.7601, r_shoulder_pitch: 0.4369, r_shoulder_roll: -0.5102, r_elbow: 1.3511, l_hip_yaw: -0.0161,
    l_hip_roll: 0.0932, l_hip_pitch: 0.5868, l_knee: 0.6246, l_ankle_pitch: 0.2971, l_ankle_roll: -0.1243, r_hip_yaw: -0.0919, r_hip_roll: -0.189, r_hip_pitch: 0.7253, r_knee: 0.5712, r_ankle_pitch: 0.1092,
    r_ankle_roll: 0.1676}
- beat: 6.25
  pose: {head_pan: -0.0254, head_tilt: 0.1473, l_shoulder_pitch: 0.1831, l_shoulder_roll: 0.1925, l_elbow: 1.7526, r_shoulder_pitch: 0.4492, r_shoulder_roll: -0.3607, r_elbow: 1.2054, l_hip_yaw: 0.029,
    l_hip_roll: -0.0182, l_hip_pitch: 0.5603, l_knee: 0.5928, l_ankle_pitch: 0.2907, l_ankle_roll: -0.0886, r_hip_yaw: -0.0491, r_hip_roll: -0.3023, r_hip_pitch: 0.7577, r_knee: 0.5882, r_ankle_pitch: 0.1015,
    r_ankle_roll: 0.2056}
- beat: 6.375
  pose: {head_pan: -0.0384, head_tilt: 0.1373, l_shoulder_pitch: 0.2774, l_shoulder_roll: 0.2108, l_elbow: 1.7021, r_shoulder_pitch: 0.4929, r_shoulder_roll: -0.2237, r_elbow: 1.0817, l_hip_yaw: 0.0665,
    l_hip_roll: -0.0966, l_hip_pitch: 0.5347, l_knee: 0.5739, l_ankle_pitch: 0.2911, l_ankle_roll: -0.065, r_hip_yaw: -0.0127, r_hip_roll: -0.3847, r_hip_pitch: 0.7764, r_knee: 0.6045, r_ankle_pitch: 0.0992,
    r_ankle_roll: 0.233}
- beat: 6.5
  pose: {head_pan: -0.0274, head_tilt: 0.1116, l_shoulder_pitch: 0.3155, l_shoulder_roll: 0.1946, l_elbow: 1.6312, r_shoulder_pitch: 0.5126, r_shoulder_roll: -0.1337, r_elbow: 1.0127, l_hip_yaw: 0.0807,
    l_hip_roll: -0.1336, l_hip_pitch: 0.5196, l_knee: 0.5657, l_ankle_pitch: 0.2924, l_ankle_roll: -0.0545, r_hip_yaw: 0.0013, r_hip_roll: -0.4246, r_hip_pitch: 0.7839, r_knee: 0.6188, r_ankle_pitch: 0.1033,
    r_ankle_roll: 0.2463}
- beat: 6.625
  pose: {head_pan: -0.0045, head_tilt: 0.0785, l_shoulder_pitch: 0.3172, l_shoulder_roll: 0.1638, l_elbow: 1.6037, r_shoulder_pitch: 0.4776, r_shoulder_roll: -0.1104, r_elbow: 1.0094, l_hip_yaw: 0.0775,
    l_hip_roll: -0.1287, l_hip_pitch: 0.5131, l_knee: 0.5685, l_ankle_pitch: 0.296, l_ankle_roll: -0.0562, r_hip_yaw: -0.0, r_hip_roll: -0.4199, r_hip_pitch: 0.7775, r_knee: 0.6262, r_ankle_pitch: 0.1107,
    r_ankle_roll: 0.2443}
- beat: 6.75
  pose: {head_pan: 0.0125, head_tilt: 0.0375, l_shoulder_pitch: 0.3119, l_shoulder_roll: 0.1463, l_elbow: 1.6597, r_shoulder_pitch: 0.397, r_shoulder_roll: -0.1327, r_elbow: 1.0531, l_hip_yaw: 0.0702, l_hip_roll: -0.0781,
    l_hip_pitch: 0.5182, l_knee: 0.5879, l_ankle_pitch: 0.3058, l_ankle_roll: -0.072, r_hip_yaw: -0.0037, r_hip_roll: -0.3669, r_hip_pitch: 0.7572, r_knee: 0.6187, r_ankle_pitch: 0.1143, r_ankle_roll: 0.2254}
- beat: 6.875
  pose: {head_pan: 0.019, head_tilt: 0.0015, l_shoulder_pitch: 0.3445, l_shoulder_roll: 0.1266, l_elbow: 1.7848, r_shoulder_pitch: 0.3015, r_shoulder_roll: -0.1867, r_elbow: 1.0957, l_hip_yaw: 0.0569, l_hip_roll: 0.0075,
    l_hip_pitch: 0.5409, l_knee: 0.6193, l_ankle_pitch: 0.3164, l_ankle_roll: -0.0989, r_hip_yaw: -0.0144, r_hip_roll: -0.2775, r_hip_pitch: 0.7327, r_knee: 0.5946, r_ankle_pitch: 0.1097, r_ankle_roll: 0.1946}
- beat: 7
  pose: {head_pan: 0.0183, head_tilt: -0.0198, l_shoulder_pitch: 0.4228, l_shoulder_roll: 0.0926, l_elbow: 1.9312, r_shoulder_pitch: 0.1935, r_shoulder_roll: -0.2685, r_elbow: 1.0782, l_hip_yaw: 0.033,
    l_hip_roll: 0.1041, l_hip_pitch: 0.5699, l_knee: 0.6509, l_ankle_pitch: 0.3242, l_ankle_roll: -0.1293, r_hip_yaw: -0.0376, r_hip_roll: -0.1784, r_hip_pitch: 0.707, r_knee: 0.5656, r_ankle_pitch: 0.1044,
    r_ankle_roll: 0.1618}
- beat: 7.125
  pose: {head_pan: 0.0111, head_tilt: -0.0329, l_shoulder_pitch: 0.4937, l_shoulder_roll: 0.0624, l_elbow: 2.0759, r_shoulder_pitch: 0.0764, r_shoulder_roll: -0.3528, r_elbow: 0.9869, l_hip_yaw: 0.0097,
    l_hip_roll: 0.1929, l_hip_pitch: 0.5888, l_knee: 0.6793, l_ankle_pitch: 0.3346, l_ankle_roll: -0.1576, r_hip_yaw: -0.0601, r_hip_roll: -0.0895, r_hip_pitch: 0.6777, r_knee: 0.5419, r_ankle_pitch: 0.1047,
    r_ankle_roll: 0.1332}
- beat: 7.25
  pose: {head_pan: -0.0005, head_tilt: -0.0484, l_shoulder_pitch: 0.5253, l_shoulder_roll: 0.038, l_elbow: 2.201, r_shoulder_pitch: -0.0317, r_shoulder_roll: -0.4242, r_elbow: 0.8542, l_hip_yaw: -0.0014,
    l_hip_roll: 0.2573, l_hip_pitch: 0.5887, l_knee: 0.7045, l_ankle_pitch: 0.3519, l_ankle_roll: -0.178, r_hip_yaw: -0.0688, r_hip_roll: -0.0269, r_hip_pitch: 0.6461, r_knee: 0.5296, r_ankle_pitch: 0.1118,
    r_ankle_roll: 0.1139}
- beat: 7.375
  pose: {head_pan: -0.0105, head_tilt: -0.0701, l_shoulder_pitch: 0.5396, l_shoulder_roll: 0.0135, l_elbow: 2.2839, r_shoulder_pitch: -0.1337, r_shoulder_roll: -0.4932, r_elbow: 0.7388, l_hip_yaw: 0.0013,
    l_hip_roll: 0.2878, l_hip_pitch: 0.5725, l_knee: 0.7235, l_ankle_pitch: 0.3725, l_ankle_roll: -0.1869, r_hip_yaw: -0.0622, r_hip_roll: 0.0015, r_hip_pitch: 0.6182, r_knee: 0.5281, r_ankle_pitch: 0.1222,
    r_ankle_roll: 0.1061}
- beat: 7.5
  pose: {head_pan: -0.0141, head_tilt: -0.0853, l_shoulder_pitch: 0.5541, l_shoulder_roll: 0.0213, l_elbow: 2.3157, r_shoulder_pitch: -0.2527, r_shoulder_roll: -0.5536, r_elbow: 0.709, l_hip_yaw: 0.0128,
    l_hip_roll: 0.295, l_hip_pitch: 0.5593, l_knee: 0.7332, l_ankle_pitch: 0.3869, l_ankle_roll: -0.1884, r_hip_yaw: -0.0484, r_hip_roll: 0.0079, r_hip_pitch: 0.6045, r_knee: 0.5284, r_ankle_pitch: 0.1275,
    r_ankle_roll: 0.1049}
- beat: 7.625
  pose: {head_pan: -0.0152, head_tilt: -0.0891, l_shoulder_pitch: 0.5581, l_shoulder_roll: 0.0837, l_elbow: 2.2863, r_shoulder_pitch: -0.3867, r_shoulder_roll: -0.5614, r_elbow: 0.783, l_hip_yaw: 0.0279,
    l_hip_roll: 0.2951, l_hip_pitch: 0.5618, l_knee: 0.7348, l_ankle_pitch: 0.3906, l_ankle_roll: -0.1893, r_hip_yaw: -0.0346, r_hip_roll: 0.0083, r_hip_pitch: 0.6092, r_knee: 0.5252, r_ankle_pitch: 0.1241,
    r_ankle_roll: 0.1039}
- beat: 7.75
  pose: {head_pan: -0.0184, head_tilt: -0.0963, l_shoulder_pitch: 0.56, l_shoulder_roll: 0.1762, l_elbow: 2.1924, r_shoulder_pitch: -0.5006, r_shoulder_roll: -0.4917, r_elbow: 0.9174, l_hip_yaw: 0.0379,
    l_hip_roll: 0.292, l_hip_pitch: 0.5778, l_knee: 0.7279, l_ankle_pitch: 0.3829, l_ankle_roll: -0.191, r_hip_yaw: -0.0288, r_hip_roll: 0.0066, r_hip_pitch: 0.6278, r_knee: 0.5205, r_ankle_pitch: 0.1155,
    r_ankle_roll: 0.102}
- beat: 7.875
  pose: {head_pan: -0.0176, head_tilt: -0.1283, l_shoulder_pitch: 0.6014, l_shoulder_roll: 0.236, l_elbow: 2.0552, r_shoulder_pitch: -0.5262, r_shoulder_roll: -0.3918, r_elbow: 1.0671, l_hip_yaw: 0.0333,
    l_hip_roll: 0.2728, l_hip_pitch: 0.5989, l_knee: 0.7092, l_ankle_pitch: 0.3619, l_ankle_roll: -0.1871, r_hip_yaw: -0.0384, r_hip_roll: -0.0104, r_hip_pitch: 0.6566, r_knee: 0.5197, r_ankle_pitch: 0.1054,
    r_ankle_roll: 0.1048}
- beat: 8
  pose: {head_pan: -0.0056, head_tilt: -0.1759, l_shoulder_pitch: 0.6663, l_shoulder_roll: 0.2213, l_elbow: 1.9062, r_shoulder_pitch: -0.4503, r_shoulder_roll: -0.3341, r_elbow: 1.2181, l_hip_yaw: 0.0197,
    l_hip_roll: 0.2366, l_hip_pitch: 0.6185, l_knee: 0.6851, l_ankle_pitch: 0.3347, l_ankle_roll: -0.1757, r_hip_yaw: -0.0564, r_hip_roll: -0.0441, r_hip_pitch: 0.6887, r_knee: 0.5224, r_ankle_pitch: 0.0947,
    r_ankle_roll: 0.1149}
- beat: 8.125
  pose: {head_pan: 0.0165, head_tilt: -0.2043, l_shoulder_pitch: 0.6784, l_shoulder_roll: 0.1625, l_elbow: 1.7553, r_shoulder_pitch: -0.3178, r_shoulder_roll: -0.3126, r_elbow: 1.3692, l_hip_yaw: 0.0092,
    l_hip_roll: 0.1936, l_hip_pitch: 0.6368, l_knee: 0.6622, l_ankle_pitch: 0.3091, l_ankle_roll: -0.161, r_hip_yaw: -0.0712, r_hip_roll: -0.0848, r_hip_pitch: 0.7219, r_knee: 0.5249, r_ankle_pitch: 0.0824,
    r_ankle_roll: 0.1287}
- beat: 8.25
  pose: {head_pan: 0.0401, head_tilt: -0.1893, l_shoulder_pitch: 0.605, l_shoulder_roll: 0.1277, l_elbow: 1.6042, r_shoulder_pitch: -0.169, r_shoulder_roll: -0.2756, r_elbow: 1.5202, l_hip_yaw: -0.0012,
    l_hip_roll: 0.156, l_hip_pitch: 0.6549, l_knee: 0.638, l_ankle_pitch: 0.2842, l_ankle_roll: -0.1488, r_hip_yaw: -0.0866, r_hip_roll: -0.1205, r_hip_pitch: 0.7561, r_knee: 0.5284, r_ankle_pitch: 0.072,
    r_ankle_roll: 0.1405}
- beat: 8.375
  pose: {head_pan: 0.0558, head_tilt: -0.1369, l_shoulder_pitch: 0.4977, l_shoulder_roll: 0.1447, l_elbow: 1.4531, r_shoulder_pitch: -0.018, r_shoulder_roll: -0.2167, r_elbow: 1.6694, l_hip_yaw: -0.0283,
    l_hip_roll: 0.1319, l_hip_pitch: 0.6673, l_knee: 0.6074, l_ankle_pitch: 0.2563, l_ankle_roll: -0.1426, r_hip_yaw: -0.1183, r_hip_roll: -0.1436, r_hip_pitch: 0.7856, r_knee: 0.5415, r_ankle_pitch: 0.0728,
    r_ankle_roll: 0.1472}
- beat: 8.5
  pose: {head_pan: 0.0637, head_tilt: -0.0817, l_shoulder_pitch: 0.4097, l_shoulder_roll: 0.175, l_elbow: 1.3022, r_shoulder_pitch: 0.1331, r_shoulder_roll: -0.1922, r_elbow: 1.8029, l_hip_yaw: -0.0659,
    l_hip_roll: 0.1093, l_hip_pitch: 0.6657, l_knee: 0.5757, l_ankle_pitch: 0.2318, l_ankle_roll: -0.1366, r_hip_yaw: -0.1581, r_hip_roll: -0.1669, r_hip_pitch: 0.8044, r_knee: 0.5656, r_ankle_pitch: 0.0856,
    r_ankle_roll: 0.1544}
- beat: 8.625
  pose: {head_pan: 0.0565, head_tilt: -0.0619, l_shoulder_pitch: 0.3596, l_shoulder_roll: 0.1965, l_elbow: 1.1536, r_shoulder_pitch: 0.2841, r_shoulder_roll: -0.2337, r_elbow: 1.8837, l_hip_yaw: -0.0927,
    l_hip_roll: 0.08, l_hip_pitch: 0.6532, l_knee: 0.5538, l_ankle_pitch: 0.2182, l_ankle_roll: -0.1271, r_hip_yaw: -0.1846, r_hip_roll: -0.1978, r_hip_pitch: 0.8129, r_knee: 0.5897, r_ankle_pitch: 0.0999,
    r_ankle_roll: 0.1653}
- beat: 8.75
  pose: {head_pan: 0.0288, head_tilt: -0.0962, l_shoulder_pitch: 0.3619, l_shoulder_roll: 0.2111, l_elbow: 1.0171, r_shoulder_pitch: 0.4351, r_shoulder_roll: -0.3344, r_elbow: 1.8852, l_hip_yaw: -0.0896,
    l_hip_roll: 0.0564, l_hip_pitch: 0.6466, l_knee: 0.5518, l_ankle_pitch: 0.2182, l_ankle_roll: -0.1182, r_hip_yaw: -0.1809, r_hip_roll: -0.2221, r_hip_pitch: 0.8155, r_knee: 0.5942, r_ankle_pitch: 0.0992,
    r_ankle_roll: 0.1747}
- beat: 8.875
  pose: {head_pan: 0.0059, head_tilt: -0.1606, l_shoulder_pitch: 0.4193, l_shoulder_roll: 0.2082, l_elbow: 0.9165, r_shoulder_pitch: 0.583, r_shoulder_roll: -0.4435, r_elbow: 1.8358, l_hip_yaw: -0.0568,
    l_hip_roll: 0.0625, l_hip_pitch: 0.6603, l_knee: 0.5747, l_ankle_pitch: 0.2295, l_ankle_roll: -0.1184, r_hip_yaw: -0.1482, r_hip_roll: -0.2148, r_hip_pitch: 0.8138, r_knee: 0.5686, r_ankle_pitch: 0.0769,
    r_ankle_roll: 0.1733}
- beat: 9
  pose: {head_pan: 0.007, head_tilt: -0.213, l_shoulder_pitch: 0.5101, l_shoulder_roll: 0.1537, l_elbow: 0.8506, r_shoulder_pitch: 0.7073, r_shoulder_roll: -0.4871, r_elbow: 1.7538, l_hip_yaw: -0.0159,
    l_hip_roll: 0.0939, l_hip_pitch: 0.6873, l_knee: 0.6132, l_ankle_pitch: 0.2466, l_ankle_roll: -0.1271, r_hip_yaw: -0.1079, r_hip_roll: -0.1819, r_hip_pitch: 0.8082, r_knee: 0.5305, r_ankle_pitch: 0.047,
    r_ankle_roll: 0.1635}
- beat: 9.125
  pose: {head_pan: 0.0169, head_tilt: -0.2343, l_shoulder_pitch: 0.603, l_shoulder_roll: 0.0449, l_elbow: 0.8099, r_shoulder_pitch: 0.7643, r_shoulder_roll: -0.4317, r_elbow: 1.6316, l_hip_yaw: 0.0209,
    l_hip_roll: 0.1303, l_hip_pitch: 0.7175, l_knee: 0.6538, l_ankle_pitch: 0.2639, l_ankle_roll: -0.1379, r_hip_yaw: -0.0723, r_hip_roll: -0.1447, r_hip_pitch: 0.804, r_knee: 0.4958, r_ankle_pitch: 0.02,
    r_ankle_roll: 0.1524}
- beat: 9.25
  pose: {head_pan: 0.0164, head_tilt: -0.2255, l_shoulder_pitch: 0.6545, l_shoulder_roll: -0.0747, l_elbow: 0.8115, r_shoulder_pitch: 0.7437, r_shoulder_roll: -0.3058, r_elbow: 1.4859, l_hip_yaw: 0.045,
    l_hip_roll: 0.1457, l_hip_pitch: 0.7405, l_knee: 0.6778, l_ankle_pitch: 0.2732, l_ankle_roll: -0.1424, r_hip_yaw: -0.0504, r_hip_roll: -0.1288, r_hip_pitch: 0.8085, r_knee: 0.4752, r_ankle_pitch: 0.0019,
    r_ankle_roll: 0.1481}
- beat: 9.375
  pose: {head_pan: 0.0027, head_tilt: -0.2034, l_shoulder_pitch: 0.6405, l_shoulder_roll: -0.136, l_elbow: 0.8714, r_shoulder_pitch: 0.7245, r_shoulder_roll: -0.1582, r_elbow: 1.3353, l_hip_yaw: 0.0487,
    l_hip_roll: 0.1168, l_hip_pitch: 0.744, l_knee: 0.6665, l_ankle_pitch: 0.266, l_ankle_roll: -0.1333, r_hip_yaw: -0.0494, r_hip_roll: -0.1571, r_hip_pitch: 0.8257, r_knee: 0.4765, r_ankle_pitch: -0.0036,
    r_ankle_roll: 0.1574}
- beat: 9.5
  pose: {head_pan: -0.019, head_tilt: -0.1803, l_shoulder_pitch: 0.5986, l_shoulder_roll: -0.1249, l_elbow: 0.9284, r_shoulder_pitch: 0.7475, r_shoulder_roll: -0.0137, r_elbow: 1.1867, l_hip_yaw: 0.0418,
    l_hip_roll: 0.0543, l_hip_pitch: 0.7255, l_knee: 0.6303, l_ankle_pitch: 0.2498, l_ankle_roll: -0.1145, r_hip_yaw: -0.0583, r_hip_roll: -0.22, r_hip_pitch: 0.847, r_knee: 0.4953, r_ankle_pitch: 0.0018,
    r_ankle_roll: 0.1771}
- beat: 9.625
  pose: {head_pan: -0.0462, head_tilt: -0.1648, l_shoulder_pitch: 0.5712, l_shoulder_roll: -0.0765, l_elbow: 0.9141, r_shoulder_pitch: 0.779, r_shoulder_roll: 0.1055, r_elbow: 1.0522, l_hip_yaw: 0.0417,
    l_hip_roll: -0.0107, l_hip_pitch: 0.6927, l_knee: 0.5969, l_ankle_pitch: 0.2409, l_ankle_roll: -0.0953, r_hip_yaw: -0.0582, r_hip_roll: -0.287, r_hip_pitch: 0.8582, r_knee: 0.5195, r_ankle_pitch: 0.0129,
    r_ankle_roll: 0.1979}
- beat: 9.75
  pose: {head_pan: -0.0671, head_tilt: -0.1642, l_shoulder_pitch: 0.5739, l_shoulder_roll: -0.029, l_elbow: 0.8187, r_shoulder_pitch: 0.791, r_shoulder_roll: 0.168, r_elbow: 0.9593, l_hip_yaw: 0.0548, l_hip_roll: -0.0424,
    l_hip_pitch: 0.6638, l_knee: 0.5883, l_ankle_pitch: 0.2471, l_ankle_roll: -0.0864, r_hip_yaw: -0.0423, r_hip_roll: -0.321, r_hip_pitch: 0.8521, r_knee: 0.5338, r_ankle_pitch: 0.022, r_ankle_roll: 0.208}
- beat: 9.875
  pose: {head_pan: -0.0616, head_tilt: -0.1677, l_shoulder_pitch: 0.5953, l_shoulder_roll: -0.0074, l_elbow: 0.7075, r_shoulder_pitch: 0.7848, r_shoulder_roll: 0.1513, r_elbow: 0.9286, l_hip_yaw: 0.0644,
    l_hip_roll: -0.0297, l_hip_pitch: 0.6608, l_knee: 0.5996, l_ankle_pitch: 0.256, l_ankle_roll: -0.0906, r_hip_yaw: -0.0306, r_hip_roll: -0.3084, r_hip_pitch: 0.8417, r_knee: 0.5305, r_ankle_pitch: 0.0221,
    r_ankle_roll: 0.2032}
- beat: 10
  pose: {head_pan: -0.0373, head_tilt: -0.1691, l_shoulder_pitch: 0.6185, l_shoulder_roll: -0.0115, l_elbow: 0.6665, r_shoulder_pitch: 0.753, r_shoulder_roll: 0.0646, r_elbow: 0.921, l_hip_yaw: 0.0615,
    l_hip_roll: 0.0127, l_hip_pitch: 0.6849, l_knee: 0.619, l_ankle_pitch: 0.2594, l_ankle_roll: -0.1034, r_hip_yaw: -0.0343, r_hip_roll: -0.2642, r_hip_pitch: 0.8377, r_knee: 0.5151, r_ankle_pitch: 0.0146,
    r_ankle_roll: 0.1892}
- beat: 10.125
  pose: {head_pan: -0.0163, head_tilt: -0.1746, l_shoulder_pitch: 0.6343, l_shoulder_roll: -0.0416, l_elbow: 0.7281, r_shoulder_pitch: 0.6802, r_shoulder_roll: -0.0675, r_elbow: 0.8826, l_hip_yaw: 0.0506,
    l_hip_roll: 0.0837, l_hip_pitch: 0.7256, l_knee: 0.6465, l_ankle_pitch: 0.2616, l_ankle_roll: -0.125, r_hip_yaw: -0.0478, r_hip_roll: -0.1911, r_hip_pitch: 0.8333, r_knee: 0.4931, r_ankle_pitch: 0.0055,
    r_ankle_roll: 0.1666}
- beat: 10.25
  pose: {head_pan: -0.0091, head_tilt: -0.1802, l_shoulder_pitch: 0.6449, l_shoulder_roll: -0.1004, l_elbow: 0.8505, r_shoulder_pitch: 0.5708, r_shoulder_roll: -0.2131, r_elbow: 0.7942, l_hip_yaw: 0.036,
    l_hip_roll: 0.1772, l_hip_pitch: 0.7734, l_knee: 0.6774, l_ankle_pitch: 0.2639, l_ankle_roll: -0.1542, r_hip_yaw: -0.0666, r_hip_roll: -0.0965, r_hip_pitch: 0.8249, r_knee: 0.4677, r_ankle_pitch: -0.0019,
    r_ankle_roll: 0.1379}
- beat: 10.375
  pose: {head_pan: -0.0121, head_tilt: -0.1788, l_shoulder_pitch: 0.6539, l_shoulder_roll: -0.1523, l_elbow: 0.9569, r_shoulder_pitch: 0.438, r_shoulder_roll: -0.3377, r_elbow: 0.7137, l_hip_yaw: 0.021,
    l_hip_roll: 0.2765, l_hip_pitch: 0.8204, l_knee: 0.702, l_ankle_pitch: 0.2635, l_ankle_roll: -0.1867, r_hip_yaw: -0.0882, r_hip_roll: 0.0016, r_hip_pitch: 0.8163, r_knee: 0.4442, r_ankle_pitch: -0.0062,
    r_ankle_roll: 0.1083}
- beat: 10.5
  pose: {head_pan: -0.0218, head_tilt: -0.1744, l_shoulder_pitch: 0.6529, l_shoulder_roll: -0.161, l_elbow: 0.9942, r_shoulder_pitch: 0.2964, r_shoulder_roll: -0.3961, r_elbow: 0.7109, l_hip_yaw: 0.0042,
    l_hip_roll: 0.3628, l_hip_pitch: 0.8506, l_knee: 0.7142, l_ankle_pitch: 0.2614, l_ankle_roll: -0.2169, r_hip_yaw: -0.1111, r_hip_roll: 0.0852, r_hip_pitch: 0.8055, r_knee: 0.4319, r_ankle_pitch: -0.002,
    r_ankle_roll: 0.0823}
- beat: 10.625
  pose: {head_pan: -0.0344, head_tilt: -0.1717, l_shoulder_pitch: 0.6361, l_shoulder_roll: -0.1344, l_elbow: 0.9476, r_shoulder_pitch: 0.1726, r_shoulder_roll: -0.3765, r_elbow: 0.7948, l_hip_yaw: -0.0219,
    l_hip_roll: 0.4102, l_hip_pitch: 0.8474, l_knee: 0.7077, l_ankle_pitch: 0.2576, l_ankle_roll: -0.2349, r_hip_yaw: -0.1385, r_hip_roll: 0.1294, r_hip_pitch: 0.7899, r_knee: 0.4393, r_ankle_pitch: 0.0151,
    r_ankle_roll: 0.0673}
- beat: 10.75
  pose: {head_pan: -0.0443, head_tilt: -0.1711, l_shoulder_pitch: 0.6141, l_shoulder_roll: -0.0883, l_elbow: 0.8445, r_shoulder_pitch: 0.1189, r_shoulder_roll: -0.324, r_elbow: 0.9284, l_hip_yaw: -0.0543,
    l_hip_roll: 0.3958, l_hip_pitch: 0.8098, l_knee: 0.684, l_ankle_pitch: 0.2519, l_ankle_roll: -0.2311, r_hip_yaw: -0.165, r_hip_roll: 0.1137, r_hip_pitch: 0.7746, r_knee: 0.4652, r_ankle_pitch: 0.0396,
    r_ankle_roll: 0.0704}
- beat: 10.875
  pose: {head_pan: -0.0462, head_tilt: -0.1665, l_shoulder_pitch: 0.6153, l_shoulder_roll: -0.0115, l_elbow: 0.7171, r_shoulder_pitch: 0.1741, r_shoulder_roll: -0.26, r_elbow: 1.0722, l_hip_yaw: -0.0682,
    l_hip_roll: 0.3262, l_hip_pitch: 0.7683, l_knee: 0.6537, l_ankle_pitch: 0.2435, l_ankle_roll: -0.2086, r_hip_yaw: -0.1718, r_hip_roll: 0.0461, r_hip_pitch: 0.7787, r_knee: 0.4936, r_ankle_pitch: 0.0533,
    r_ankle_roll: 0.0891}
- beat: 11
  pose: {head_pan: -0.0405, head_tilt: -0.1541, l_shoulder_pitch: 0.6447, l_shoulder_roll: 0.1042, l_elbow: 0.5795, r_shoulder_pitch: 0.2978, r_shoulder_roll: -0.1607, r_elbow: 1.2114, l_hip_yaw: -0.0591,
    l_hip_roll: 0.2307, l_hip_pitch: 0.7493, l_knee: 0.6172, l_ankle_pitch: 0.2261, l_ankle_roll: -0.1791, r_hip_yaw: -0.1615, r_hip_roll: -0.0451, r_hip_pitch: 0.8143, r_knee: 0.5128, r_ankle_pitch: 0.0476,
    r_ankle_roll: 0.1148}
- beat: 11.125
  pose: {head_pan: -0.0321, head_tilt: -0.1433, l_shoulder_pitch: 0.6717, l_shoulder_roll: 0.2459, l_elbow: 0.4592, r_shoulder_pitch: 0.4448, r_shoulder_roll: -0.0312, r_elbow: 1.3462, l_hip_yaw: -0.0449,
    l_hip_roll: 0.128, l_hip_pitch: 0.7504, l_knee: 0.572, l_ankle_pitch: 0.1985, l_ankle_roll: -0.1488, r_hip_yaw: -0.1528, r_hip_roll: -0.1438, r_hip_pitch: 0.8739, r_knee: 0.5266, r_ankle_pitch: 0.0313,
    r_ankle_roll: 0.1434}
- beat: 11.25
  pose: {head_pan: -0.028, head_tilt: -0.1492, l_shoulder_pitch: 0.6498, l_shoulder_roll: 0.396, l_elbow: 0.4128, r_shoulder_pitch: 0.5932, r_shoulder_roll: 0.0845, r_elbow: 1.4784, l_hip_yaw: -0.0353,
    l_hip_roll: 0.0319, l_hip_pitch: 0.7523, l_knee: 0.5303, l_ankle_pitch: 0.1739, l_ankle_roll: -0.1208, r_hip_yaw: -0.151, r_hip_roll: -0.2384, r_hip_pitch: 0.9318, r_knee: 0.5424, r_ankle_pitch: 0.0192,
    r_ankle_roll: 0.1726}
- beat: 11.375
  pose: {head_pan: -0.027, head_tilt: -0.1644, l_shoulder_pitch: 0.5606, l_shoulder_roll: 0.547, l_elbow: 0.4755, r_shoulder_pitch: 0.7201, r_shoulder_roll: 0.1197, r_elbow: 1.5933, l_hip_yaw: -0.028, l_hip_roll: -0.05,
    l_hip_pitch: 0.74, l_knee: 0.503, l_ankle_pitch: 0.1642, l_ankle_roll: -0.0962, r_hip_yaw: -0.1492, r_hip_roll: -0.3222, r_hip_pitch: 0.9673, r_knee: 0.5614, r_ankle_pitch: 0.0183, r_ankle_roll: 0.2006}
- beat: 11.5
  pose: {head_pan: -0.0229, head_tilt: -0.1761, l_shoulder_pitch: 0.4308, l_shoulder_roll: 0.6981, l_elbow: 0.6029, r_shoulder_pitch: 0.7776, r_shoulder_roll: 0.0542, r_elbow: 1.6482, l_hip_yaw: -0.0206,
    l_hip_roll: -0.1214, l_hip_pitch: 0.7136, l_knee: 0.4864, l_ankle_pitch: 0.1668, l_ankle_roll: -0.0733, r_hip_yaw: -0.1448, r_hip_roll: -0.3981, r_hip_pitch: 0.9819, r_knee: 0.5831, r_ankle_pitch: 0.0275,
    r_ankle_roll: 0.228}
- beat: 11.625
  pose: {head_pan: -0.0179, head_tilt: -0.19, l_shoulder_pitch: 0.2899, l_shoulder_roll: 0.849, l_elbow: 0.7509, r_shoulder_pitch: 0.7319, r_shoulder_roll: -0.0742, r_elbow: 1.6105, l_hip_yaw: -0.0078,
    l_hip_roll: -0.1766, l_hip_pitch: 0.6734, l_knee: 0.4814, l_ankle_pitch: 0.1816, l_ankle_roll: -0.0547, r_hip_yaw: -0.1306, r_hip_roll: -0.459, r_hip_pitch: 0.9731, r_knee: 0.6062, r_ankle_pitch: 0.0454,
    r_ankle_roll: 0.2508}
- beat: 11.75
  pose: {head_pan: -0.0188, head_tilt: -0.2166, l_shoulder_pitch: 0.1788, l_shoulder_roll: 0.9977, l_elbow: 0.9018, r_shoulder_pitch: 0.6092, r_shoulder_roll: -0.2154, r_elbow: 1.4957, l_hip_yaw: 0.009,
    l_hip_roll: -0.1946, l_hip_pitch: 0.6267, l_knee: 0.4913, l_ankle_pitch: 0.2064, l_ankle_roll: -0.0473, r_hip_yaw: -0.1055, r_hip_roll: -0.4816, r_hip_pitch: 0.937, r_knee: 0.6256, r_ankle_pitch: 0.069,
    r_ankle_roll: 0.2593}
- beat: 11.875
  pose: {head_pan: -0.0218, head_tilt: -0.2454, l_shoulder_pitch: 0.1536, l_shoulder_roll: 1.1276, l_elbow: 1.0528, r_shoulder_pitch: 0.4634, r_shoulder_roll: -0.3374, r_elbow: 1.3563, l_hip_yaw: 0.009,
    l_hip_roll: -0.1742, l_hip_pitch: 0.5986, l_knee: 0.5037, l_ankle_pitch: 0.2231, l_ankle_roll: -0.0519, r_hip_yaw: -0.0962, r_hip_roll: -0.462, r_hip_pitch: 0.8993, r_knee: 0.6366, r_ankle_pitch: 0.0888,
    r_ankle_roll: 0.2527}
- beat: 12
  pose: {head_pan: -0.0152, head_tilt: -0.2611, l_shoulder_pitch: 0.1791, l_shoulder_roll: 1.2012, l_elbow: 1.203, r_shoulder_pitch: 0.314, r_shoulder_roll: -0.4318, r_elbow: 1.2408, l_hip_yaw: -0.0113,
    l_hip_roll: -0.1511, l_hip_pitch: 0.6015, l_knee: 0.5041, l_ankle_pitch: 0.2207, l_ankle_roll: -0.0575, r_hip_yaw: -0.1144, r_hip_roll: -0.4371, r_hip_pitch: 0.8907, r_knee: 0.6395, r_ankle_pitch: 0.0971,
    r_ankle_roll: 0.2451}
- beat: 12.125
  pose: {head_pan: -0.001, head_tilt: -0.267, l_shoulder_pitch: 0.1549, l_shoulder_roll: 1.1938, l_elbow: 1.3447, r_shoulder_pitch: 0.1634, r_shoulder_roll: -0.511, r_elbow: 1.1951, l_hip_yaw: -0.0287,
    l_hip_roll: -0.1448, l_hip_pitch: 0.6227, l_knee: 0.4971, l_ankle_pitch: 0.21, l_ankle_roll: -0.0576, r_hip_yaw: -0.1366, r_hip_roll: -0.4286, r_hip_pitch: 0.9071, r_knee: 0.6329, r_ankle_pitch: 0.0923,
    r_ankle_roll: 0.2443}
- beat: 12.25
  pose: {head_pan: 0.0072, head_tilt: -0.2721, l_shoulder_pitch: 0.0573, l_shoulder_roll: 1.1312, l_elbow: 1.4427, r_shoulder_pitch: 0.0125, r_shoulder_roll: -0.6046, r_elbow: 1.2255, l_hip_yaw: -0.0206,
    l_hip_roll: -0.1432, l_hip_pitch: 0.6373, l_knee: 0.4997, l_ankle_pitch: 0.2112, l_ankle_roll: -0.0562, r_hip_yaw: -0.1321, r_hip_roll: -0.4249, r_hip_pitch: 0.9153, r_knee: 0.6161, r_ankle_pitch: 0.0812,
    r_ankle_roll: 0.245}
- beat: 12.375
  pose: {head_pan: 0.0078, head_tilt: -0.2746, l_shoulder_pitch: -0.0122, l_shoulder_roll: 1.0977, l_elbow: 1.4394, r_shoulder_pitch: -0.1355, r_shoulder_roll: -0.7306, r_elbow: 1.2907, l_hip_yaw: 0.0129,
    l_hip_roll: -0.1378, l_hip_pitch: 0.6253, l_knee: 0.5173, l_ankle_pitch: 0.232, l_ankle_roll: -0.0562, r_hip_yaw: -0.0952, r_hip_roll: -0.4194, r_hip_pitch: 0.8944, r_knee: 0.6, r_ankle_pitch: 0.0758,
    r_ankle_roll: 0.2439}
- beat: 12.5
  pose: {head_pan: 0.0055, head_tilt: -0.2683, l_shoulder_pitch: 0.0191, l_shoulder_roll: 1.1362, l_elbow: 1.3416, r_shoulder_pitch: -0.2606, r_shoulder_roll: -0.8726, r_elbow: 1.3912, l_hip_yaw: 0.054,
    l_hip_roll: -0.132, l_hip_pitch: 0.5894, l_knee: 0.5396, l_ankle_pitch: 0.2622, l_ankle_roll: -0.0573, r_hip_yaw: -0.0451, r_hip_roll: -0.4158, r_hip_pitch: 0.8539, r_knee: 0.5965, r_ankle_pitch: 0.0817,
    r_ankle_roll: 0.2422}
- beat: 12.625
  pose: {head_pan: -0.0011, head_tilt: -0.2493, l_shoulder_pitch: 0.1317, l_shoulder_roll: 1.1935, l_elbow: 1.2, r_shoulder_pitch: -0.3126, r_shoulder_roll: -1.0003, r_elbow: 1.5218, l_hip_yaw: 0.0846,
    l_hip_roll: -0.1274, l_hip_pitch: 0.5433, l_knee: 0.5566, l_ankle_pitch: 0.2893, l_ankle_roll: -0.0588, r_hip_yaw: -0.0034, r_hip_roll: -0.4148, r_hip_pitch: 0.81, r_knee: 0.6079, r_ankle_pitch: 0.0978,
    r_ankle_roll: 0.2409}
- beat: 12.75
  pose: {head_pan: -0.0137, head_tilt: -0.2189, l_shoulder_pitch: 0.2473, l_shoulder_roll: 1.1712, l_elbow: 1.0498, r_shoulder_pitch: -0.2496, r_shoulder_roll: -1.0575, r_elbow: 1.6346, l_hip_yaw: 0.0999,
    l_hip_roll: -0.1285, l_hip_pitch: 0.4922, l_knee: 0.5643, l_ankle_pitch: 0.3102, l_ankle_roll: -0.0587, r_hip_yaw: 0.0235, r_hip_roll: -0.4199, r_hip_pitch: 0.7691, r_knee: 0.6336, r_ankle_pitch: 0.1234,
    r_ankle_roll: 0.242}
- beat: 12.875
  pose: {head_pan: -0.0317, head_tilt: -0.182, l_shoulder_pitch: 0.282, l_shoulder_roll: 1.0614, l_elbow: 0.903, r_shoulder_pitch: -0.1185, r_shoulder_roll: -1.0107, r_elbow: 1.6584, l_hip_yaw: 0.1102,
    l_hip_roll: -0.1363, l_hip_pitch: 0.429, l_knee: 0.5674, l_ankle_pitch: 0.3325, l_ankle_roll: -0.0566, r_hip_yaw: 0.0471, r_hip_roll: -0.4326, r_hip_pitch: 0.7239, r_knee: 0.6727, r_ankle_pitch: 0.1607,
    r_ankle_roll: 0.2461}
- beat: 13
  pose: {head_pan: -0.0521, head_tilt: -0.1496, l_shoulder_pitch: 0.2133, l_shoulder_roll: 0.9173, l_elbow: 0.7787, r_shoulder_pitch: 0.0284, r_shoulder_roll: -0.9227, r_elbow: 1.5849, l_hip_yaw: 0.1218,
    l_hip_roll: -0.1412, l_hip_pitch: 0.3524, l_knee: 0.5729, l_ankle_pitch: 0.362, l_ankle_roll: -0.055, r_hip_yaw: 0.0752, r_hip_roll: -0.4425, r_hip_pitch: 0.6666, r_knee: 0.7194, r_ankle_pitch: 0.2079,
    r_ankle_roll: 0.25}
- beat: 13.125
  pose: {head_pan: -0.0652, head_tilt: -0.1322, l_shoulder_pitch: 0.0818, l_shoulder_roll: 0.7669, l_elbow: 0.7114, r_shoulder_pitch: 0.1625, r_shoulder_roll: -0.8769, r_elbow: 1.486, l_hip_yaw: 0.1296,
    l_hip_roll: -0.1357, l_hip_pitch: 0.2698, l_knee: 0.5828, l_ankle_pitch: 0.3966, l_ankle_roll: -0.0556, r_hip_yaw: 0.1018, r_hip_roll: -0.4407, r_hip_pitch: 0.5967, r_knee: 0.7646, r_ankle_pitch: 0.2596,
    r_ankle_roll: 0.251}
- beat: 13.25
  pose: {head_pan: -0.0587, head_tilt: -0.1195, l_shoulder_pitch: -0.0617, l_shoulder_roll: 0.6186, l_elbow: 0.7269, r_shoulder_pitch: 0.2315, r_shoulder_roll: -0.8683, r_elbow: 1.4638, l_hip_yaw: 0.1188,
    l_hip_roll: -0.1171, l_hip_pitch: 0.1985, l_knee: 0.5944, l_ankle_pitch: 0.4273, l_ankle_roll: -0.0597, r_hip_yaw: 0.1082, r_hip_roll: -0.423, r_hip_pitch: 0.5249, r_knee: 0.7976, r_ankle_pitch: 0.3073,
    r_ankle_roll: 0.2467}
- beat: 13.375
  pose: {head_pan: -0.0406, head_tilt: -0.0953, l_shoulder_pitch: -0.172, l_shoulder_roll: 0.4933, l_elbow: 0.812, r_shoulder_pitch: 0.1902, r_shoulder_roll: -0.8109, r_elbow: 1.5453, l_hip_yaw: 0.0864,
    l_hip_roll: -0.0824, l_hip_pitch: 0.1588, l_knee: 0.6065, l_ankle_pitch: 0.4463, l_ankle_roll: -0.0696, r_hip_yaw: 0.0867, r_hip_roll: -0.3859, r_hip_pitch: 0.4685, r_knee: 0.8085, r_ankle_pitch: 0.3388,
    r_ankle_roll: 0.234}
- beat: 13.5
  pose: {head_pan: -0.0281, head_tilt: -0.0683, l_shoulder_pitch: -0.1952, l_shoulder_roll: 0.44, l_elbow: 0.9413, r_shoulder_pitch: 0.0787, r_shoulder_roll: -0.7307, r_elbow: 1.68, l_hip_yaw: 0.0487, l_hip_roll: -0.0368,
    l_hip_pitch: 0.1489, l_knee: 0.62, l_ankle_pitch: 0.4551, l_ankle_roll: -0.0845, r_hip_yaw: 0.0537, r_hip_roll: -0.3367, r_hip_pitch: 0.433, r_knee: 0.8005, r_ankle_pitch: 0.3508, r_ankle_roll: 0.2155}
- beat: 13.625
  pose: {head_pan: -0.0271, head_tilt: -0.0464, l_shoulder_pitch: -0.1147, l_shoulder_roll: 0.4923, l_elbow: 1.0887, r_shoulder_pitch: -0.0206, r_shoulder_roll: -0.7171, r_elbow: 1.821, l_hip_yaw: 0.022,
    l_hip_roll: 0.0099, l_hip_pitch: 0.1478, l_knee: 0.6345, l_ankle_pitch: 0.4616, l_ankle_roll: -0.1007, r_hip_yaw: 0.0296, r_hip_roll: -0.287, r_hip_pitch: 0.4086, r_knee: 0.787, r_ankle_pitch: 0.3524,
    r_ankle_roll: 0.1964}
- beat: 13.75
  pose: {head_pan: -0.0307, head_tilt: -0.0204, l_shoulder_pitch: 0.0237, l_shoulder_roll: 0.6203, l_elbow: 1.2388, r_shoulder_pitch: -0.0209, r_shoulder_roll: -0.8057, r_elbow: 1.9205, l_hip_yaw: 0.0144,
    l_hip_roll: 0.0477, l_hip_pitch: 0.1366, l_knee: 0.6481, l_ankle_pitch: 0.4718, l_ankle_roll: -0.114, r_hip_yaw: 0.0262, r_hip_roll: -0.2478, r_hip_pitch: 0.3848, r_knee: 0.7796, r_ankle_pitch: 0.3541,
    r_ankle_roll: 0.1818}
- beat: 13.875
  pose: {head_pan: -0.0346, head_tilt: 0.0109, l_shoulder_pitch: 0.1735, l_shoulder_roll: 0.7663, l_elbow: 1.379, r_shoulder_pitch: 0.0783, r_shoulder_roll: -0.9291, r_elbow: 1.9215, l_hip_yaw: 0.0199,
    l_hip_roll: 0.0728, l_hip_pitch: 0.1132, l_knee: 0.6588, l_ankle_pitch: 0.4858, l_ankle_roll: -0.1225, r_hip_yaw: 0.0377, r_hip_roll: -0.2221, r_hip_pitch: 0.3594, r_knee: 0.7806, r_ankle_pitch: 0.3602,
    r_ankle_roll: 0.173}
- beat: 14
  pose: {head_pan: -0.0409, head_tilt: 0.0409, l_shoulder_pitch: 0.3245, l_shoulder_roll: 0.9009, l_elbow: 1.4711, r_shoulder_pitch: 0.2201, r_shoulder_roll: -1.0171, r_elbow: 1.8267, l_hip_yaw: 0.0266,
    l_hip_roll: 0.089, l_hip_pitch: 0.0884, l_knee: 0.6665, l_ankle_pitch: 0.4988, l_ankle_roll: -0.1279, r_hip_yaw: 0.0502, r_hip_roll: -0.2059, r_hip_pitch: 0.3364, r_knee: 0.7852, r_ankle_pitch: 0.3682,
    r_ankle_roll: 0.1679}
- beat: 14.125
  pose: {head_pan: -0.052, head_tilt: 0.0662, l_shoulder_pitch: 0.4756, l_shoulder_roll: 0.9907, l_elbow: 1.4645, r_shoulder_pitch: 0.3705, r_shoulder_roll: -1.0364, r_elbow: 1.6857, l_hip_yaw: 0.0297,
    l_hip_roll: 0.1015, l_hip_pitch: 0.0781, l_knee: 0.6718, l_ankle_pitch: 0.505, l_ankle_roll: -0.1322, r_hip_yaw: 0.056, r_hip_roll: -0.1932, r_hip_pitch: 0.3255, r_knee: 0.7852, r_ankle_pitch: 0.3699,
    r_ankle_roll: 0.1637}
- beat: 14.25
  pose: {head_pan: -0.0649, head_tilt: 0.0783, l_shoulder_pitch: 0.6267, l_shoulder_roll: 1.0192, l_elbow: 1.3739, r_shoulder_pitch: 0.5216, r_shoulder_roll: -1.019, r_elbow: 1.5359, l_hip_yaw: 0.0313,
    l_hip_roll: 0.1108, l_hip_pitch: 0.0864, l_knee: 0.6748, l_ankle_pitch: 0.5032, l_ankle_roll: -0.1353, r_hip_yaw: 0.0566, r_hip_roll: -0.1837, r_hip_pitch: 0.3299, r_knee: 0.7784, r_ankle_pitch: 0.3624,
    r_ankle_roll: 0.1603}
- beat: 14.375
  pose: {head_pan: -0.0756, head_tilt: 0.0681, l_shoulder_pitch: 0.7777, l_shoulder_roll: 1.0368, l_elbow: 1.3087, r_shoulder_pitch: 0.6727, r_shoulder_roll: -1.0138, r_elbow: 1.3939, l_hip_yaw: 0.0321,
    l_hip_roll: 0.1139, l_hip_pitch: 0.099, l_knee: 0.6761, l_ankle_pitch: 0.499, l_ankle_roll: -0.1359, r_hip_yaw: 0.0552, r_hip_roll: -0.1804, r_hip_pitch: 0.3386, r_knee: 0.7713, r_ankle_pitch: 0.3538,
    r_ankle_roll: 0.1593}
- beat: 14.5
  pose: {head_pan: -0.0841, head_tilt: 0.0388, l_shoulder_pitch: 0.9288, l_shoulder_roll: 1.0719, l_elbow: 1.3327, r_shoulder_pitch: 0.8234, r_shoulder_roll: -1.0332, r_elbow: 1.294, l_hip_yaw: 0.0285,
    l_hip_roll: 0.1125, l_hip_pitch: 0.1164, l_knee: 0.6758, l_ankle_pitch: 0.4925, l_ankle_roll: -0.1346, r_hip_yaw: 0.0483, r_hip_roll: -0.1817, r_hip_pitch: 0.3503, r_knee: 0.7631, r_ankle_pitch: 0.3452,
    r_ankle_roll: 0.1602}
- beat: 14.625
  pose: {head_pan: -0.0866, head_tilt: -0.004, l_shoulder_pitch: 1.0798, l_shoulder_roll: 1.1186, l_elbow: 1.4368, r_shoulder_pitch: 0.9699, r_shoulder_roll: -1.0918, r_elbow: 1.2883, l_hip_yaw: 0.0164,
    l_hip_roll: 0.1139, l_hip_pitch: 0.1469, l_knee: 0.6755, l_ankle_pitch: 0.4817, l_ankle_roll: -0.1342, r_hip_yaw: 0.0303, r_hip_roll: -0.1798, r_hip_pitch: 0.3686, r_knee: 0.7487, r_ankle_pitch: 0.3326,
    r_ankle_roll: 0.1599}
- beat: 14.75
  pose: {head_pan: -0.0762, head_tilt: -0.0583, l_shoulder_pitch: 1.2302, l_shoulder_roll: 1.1552, l_elbow: 1.5784, r_shoulder_pitch: 1.0829, r_shoulder_roll: -1.1931, r_elbow: 1.3875, l_hip_yaw: -0.01,
    l_hip_roll: 0.1297, l_hip_pitch: 0.1892, l_knee: 0.6784, l_ankle_pitch: 0.4682, l_ankle_roll: -0.1392, r_hip_yaw: -0.0038, r_hip_roll: -0.1635, r_hip_pitch: 0.3879, r_knee: 0.7264, r_ankle_pitch: 0.3172,
    r_ankle_roll: 0.1542}
- beat: 14.875
  pose: {head_pan: -0.0513, head_tilt: -0.1136, l_shoulder_pitch: 1.3708, l_shoulder_roll: 1.1808, l_elbow: 1.7255, r_shoulder_pitch: 1.1042, r_shoulder_roll: -1.2734, r_elbow: 1.5268, l_hip_yaw: -0.0492,
    l_hip_roll: 0.1534, l_hip_pitch: 0.2318, l_knee: 0.6828, l_ankle_pitch: 0.4538, l_ankle_roll: -0.1475, r_hip_yaw: -0.0501, r_hip_roll: -0.1397, r_hip_pitch: 0.4022, r_knee: 0.7043, r_ankle_pitch: 0.3049,
    r_ankle_roll: 0.1456}
- beat: 15
  pose: {head_pan: -0.0154, head_tilt: -0.155, l_shoulder_pitch: 1.4647, l_shoulder_roll: 1.2032, l_elbow: 1.8531, r_shoulder_pitch: 1.0216, r_shoulder_roll: -1.2635, r_elbow: 1.6599, l_hip_yaw: -0.0917,
    l_hip_roll: 0.1636, l_hip_pitch: 0.273, l_knee: 0.6803, l_ankle_pitch: 0.4333, l_ankle_roll: -0.1517, r_hip_yaw: -0.0993, r_hip_roll: -0.1298, r_hip_pitch: 0.4211, r_knee: 0.6899, r_ankle_pitch: 0.2948,
    r_ankle_roll: 0.1419}
- beat: 15.125
  pose: {head_pan: 0.0232, head_tilt: -0.1702, l_shoulder_pitch: 1.4587, l_shoulder_roll: 1.1892, l_elbow: 1.9117, r_shoulder_pitch: 0.8834, r_shoulder_roll: -1.1607, r_elbow: 1.7378, l_hip_yaw: -0.1239,
    l_hip_roll: 0.1489, l_hip_pitch: 0.3197, l_knee: 0.665, l_ankle_pitch: 0.4015, l_ankle_roll: -0.1475, r_hip_yaw: -0.1404, r_hip_roll: -0.1447, r_hip_pitch: 0.4594, r_knee: 0.6828, r_ankle_pitch: 0.2798,
    r_ankle_roll: 0.1467}
- beat: 15.25
  pose: {head_pan: 0.0429, head_tilt: -0.1495, l_shoulder_pitch: 1.35, l_shoulder_roll: 1.0967, l_elbow: 1.8517, r_shoulder_pitch: 0.7332, r_shoulder_roll: -1.0166, r_elbow: 1.7033, l_hip_yaw: -0.1342,
    l_hip_roll: 0.1254, l_hip_pitch: 0.3763, l_knee: 0.643, l_ankle_pitch: 0.3628, l_ankle_roll: -0.1401, r_hip_yaw: -0.1624, r_hip_roll: -0.1671, r_hip_pitch: 0.518, r_knee: 0.674, r_ankle_pitch: 0.2528,
    r_ankle_roll: 0.154}
- beat: 15.375
  pose: {head_pan: 0.024, head_tilt: -0.1018, l_shoulder_pitch: 1.206, l_shoulder_roll: 0.9595, l_elbow: 1.7231, r_shoulder_pitch: 0.5823, r_shoulder_roll: -0.8662, r_elbow: 1.5893, l_hip_yaw: -0.126, l_hip_roll: 0.1241,
    l_hip_pitch: 0.4394, l_knee: 0.6282, l_ankle_pitch: 0.3292, l_ankle_roll: -0.1403, r_hip_yaw: -0.167, r_hip_roll: -0.1662, r_hip_pitch: 0.5787, r_knee: 0.6535, r_ankle_pitch: 0.216, r_ankle_roll: 0.1531}
- beat: 15.5
  pose: {head_pan: -0.0213, head_tilt: -0.0482, l_shoulder_pitch: 1.0554, l_shoulder_roll: 0.8107, l_elbow: 1.5747, r_shoulder_pitch: 0.4328, r_shoulder_roll: -0.7152, r_elbow: 1.4576, l_hip_yaw: -0.1083,
    l_hip_roll: 0.1463, l_hip_pitch: 0.5087, l_knee: 0.6216, l_ankle_pitch: 0.3018, l_ankle_roll: -0.1487, r_hip_yaw: -0.1629, r_hip_roll: -0.1406, r_hip_pitch: 0.6358, r_knee: 0.6207, r_ankle_pitch: 0.1733,
    r_ankle_roll: 0.1437}
- beat: 15.625
  pose: {head_pan: -0.0606, head_tilt: -0.013, l_shoulder_pitch: 0.9044, l_shoulder_roll: 0.6663, l_elbow: 1.4244, r_shoulder_pitch: 0.2934, r_shoulder_roll: -0.5652, r_elbow: 1.3688, l_hip_yaw: -0.0857,
    l_hip_roll: 0.1702, l_hip_pitch: 0.5789, l_knee: 0.6182, l_ankle_pitch: 0.2787, l_ankle_roll: -0.1578, r_hip_yaw: -0.1542, r_hip_roll: -0.1128, r_hip_pitch: 0.6913, r_knee: 0.585, r_ankle_pitch: 0.1309,
    r_ankle_roll: 0.1336}
- beat: 15.75
  pose: {head_pan: -0.063, head_tilt: -0.0035, l_shoulder_pitch: 0.7537, l_shoulder_roll: 0.5572, l_elbow: 1.2809, r_shoulder_pitch: 0.1913, r_shoulder_roll: -0.4261, r_elbow: 1.3764, l_hip_yaw: -0.0581,
    l_hip_roll: 0.1794, l_hip_pitch: 0.6361, l_knee: 0.6163, l_ankle_pitch: 0.2633, l_ankle_roll: -0.1621, r_hip_yaw: -0.1385, r_hip_roll: -0.0996, r_hip_pitch: 0.7397, r_knee: 0.5557, r_ankle_pitch: 0.0959,
    r_ankle_roll: 0.1284}
- beat: 15.875
  pose: {head_pan: -0.0329, head_tilt: -0.0033, l_shoulder_pitch: 0.6076, l_shoulder_roll: 0.5113, l_elbow: 1.1644, r_shoulder_pitch: 0.1318, r_shoulder_roll: -0.3285, r_elbow: 1.4347, l_hip_yaw: -0.0333,
    l_hip_roll: 0.1736, l_hip_pitch: 0.6756, l_knee: 0.612, l_ankle_pitch: 0.2528, l_ankle_roll: -0.1614, r_hip_yaw: -0.1228, r_hip_roll: -0.102, r_hip_pitch: 0.7784, r_knee: 0.5359, r_ankle_pitch: 0.0707,
    r_ankle_roll: 0.1283}
- beat: 16
  pose: {head_pan: 0.0013, head_tilt: -0.0054, l_shoulder_pitch: 0.4841, l_shoulder_roll: 0.5032, l_elbow: 1.0948, r_shoulder_pitch: 0.0922, r_shoulder_roll: -0.2961, r_elbow: 1.4848, l_hip_yaw: -0.0162,
    l_hip_roll: 0.1567, l_hip_pitch: 0.6983, l_knee: 0.6058, l_ankle_pitch: 0.246, l_ankle_roll: -0.1563, r_hip_yaw: -0.1117, r_hip_roll: -0.1163, r_hip_pitch: 0.8063, r_knee: 0.5248, r_ankle_pitch: 0.0552,
    r_ankle_roll: 0.1329}
