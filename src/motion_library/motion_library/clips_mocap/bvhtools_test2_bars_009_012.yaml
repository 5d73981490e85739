# retargeted by dance import-bvh from test2.bvh
name: bvhtools_test2_bars_009_012
beats: 16
tempo_bpm: 128.9
description: retargeted from test2.bvh, bars 9-12, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0155, head_tilt: -0.2045, l_shoulder_pitch: 1.1758, l_shoulder_roll: 0.6276, l_elbow: 1.8629, r_shoulder_pitch: 1.2687, r_shoulder_roll: -0.7942, r_elbow: 1.9853, l_hip_yaw: 0.0024,
    l_hip_roll: -0.0668, l_hip_pitch: 0.3578, l_knee: 0.6784, l_ankle_pitch: 0.4485, l_ankle_roll: 0.0565, r_hip_yaw: 0.0148, r_hip_roll: 0.0294, r_hip_pitch: 0.6384, r_knee: 0.6158, r_ankle_pitch: 0.1049,
    r_ankle_roll: -0.0405}
- beat: 0.125
  pose: {head_pan: -0.0166, head_tilt: -0.21, l_shoulder_pitch: 1.0247, l_shoulder_roll: 0.4918, l_elbow: 1.7624, r_shoulder_pitch: 1.1176, r_shoulder_roll: -0.6815, r_elbow: 1.9112, l_hip_yaw: 0.0191,
    l_hip_roll: -0.0861, l_hip_pitch: 0.3495, l_knee: 0.6693, l_ankle_pitch: 0.4449, l_ankle_roll: 0.0638, r_hip_yaw: 0.0312, r_hip_roll: 0.01, r_hip_pitch: 0.646, r_knee: 0.625, r_ankle_pitch: 0.1036,
    r_ankle_roll: -0.033}
- beat: 0.25
  pose: {head_pan: -0.0124, head_tilt: -0.216, l_shoulder_pitch: 0.8737, l_shoulder_roll: 0.3505, l_elbow: 1.6627, r_shoulder_pitch: 0.9665, r_shoulder_roll: -0.5396, r_elbow: 1.7781, l_hip_yaw: 0.034,
    l_hip_roll: -0.1071, l_hip_pitch: 0.3366, l_knee: 0.6574, l_ankle_pitch: 0.4415, l_ankle_roll: 0.0715, r_hip_yaw: 0.0456, r_hip_roll: -0.0114, r_hip_pitch: 0.6523, r_knee: 0.6392, r_ankle_pitch: 0.1069,
    r_ankle_roll: -0.0249}
- beat: 0.375
  pose: {head_pan: -0.0057, head_tilt: -0.2112, l_shoulder_pitch: 0.7226, l_shoulder_roll: 0.247, l_elbow: 1.6232, r_shoulder_pitch: 0.8155, r_shoulder_roll: -0.41, r_elbow: 1.6396, l_hip_yaw: 0.0478, l_hip_roll: -0.1262,
    l_hip_pitch: 0.3195, l_knee: 0.6443, l_ankle_pitch: 0.4402, l_ankle_roll: 0.078, r_hip_yaw: 0.0588, r_hip_roll: -0.031, r_hip_pitch: 0.656, r_knee: 0.6563, r_ankle_pitch: 0.1149, r_ankle_roll: -0.0178}
- beat: 0.5
  pose: {head_pan: -0.0028, head_tilt: -0.1939, l_shoulder_pitch: 0.5723, l_shoulder_roll: 0.2174, l_elbow: 1.6325, r_shoulder_pitch: 0.6646, r_shoulder_roll: -0.3306, r_elbow: 1.5395, l_hip_yaw: 0.0548,
    l_hip_roll: -0.1393, l_hip_pitch: 0.3064, l_knee: 0.6327, l_ankle_pitch: 0.4394, l_ankle_roll: 0.0817, r_hip_yaw: 0.0656, r_hip_roll: -0.0445, r_hip_pitch: 0.6591, r_knee: 0.6709, r_ankle_pitch: 0.124,
    r_ankle_roll: -0.0137}
- beat: 0.625
  pose: {head_pan: -0.0043, head_tilt: -0.1702, l_shoulder_pitch: 0.4292, l_shoulder_roll: 0.2386, l_elbow: 1.6506, r_shoulder_pitch: 0.517, r_shoulder_roll: -0.3261, r_elbow: 1.5306, l_hip_yaw: 0.0523,
    l_hip_roll: -0.1516, l_hip_pitch: 0.3003, l_knee: 0.6199, l_ankle_pitch: 0.4358, l_ankle_roll: 0.085, r_hip_yaw: 0.0633, r_hip_roll: -0.0572, r_hip_pitch: 0.6659, r_knee: 0.6846, r_ankle_pitch: 0.1336,
    r_ankle_roll: -0.01}
- beat: 0.75
  pose: {head_pan: -0.0047, head_tilt: -0.1472, l_shoulder_pitch: 0.3285, l_shoulder_roll: 0.237, l_elbow: 1.6652, r_shoulder_pitch: 0.3972, r_shoulder_roll: -0.3686, r_elbow: 1.6222, l_hip_yaw: 0.0485,
    l_hip_roll: -0.17, l_hip_pitch: 0.3005, l_knee: 0.6043, l_ankle_pitch: 0.4282, l_ankle_roll: 0.0911, r_hip_yaw: 0.0602, r_hip_roll: -0.0764, r_hip_pitch: 0.6806, r_knee: 0.6982, r_ankle_pitch: 0.1405,
    r_ankle_roll: -0.0033}
- beat: 0.875
  pose: {head_pan: -0.0026, head_tilt: -0.1268, l_shoulder_pitch: 0.3126, l_shoulder_roll: 0.2057, l_elbow: 1.6854, r_shoulder_pitch: 0.3568, r_shoulder_roll: -0.3977, r_elbow: 1.741, l_hip_yaw: 0.0529,
    l_hip_roll: -0.1926, l_hip_pitch: 0.3081, l_knee: 0.5901, l_ankle_pitch: 0.4187, l_ankle_roll: 0.0989, r_hip_yaw: 0.0656, r_hip_roll: -0.1003, r_hip_pitch: 0.7027, r_knee: 0.7066, r_ankle_pitch: 0.1387,
    r_ankle_roll: 0.0058}
- beat: 1
  pose: {head_pan: 0.0011, head_tilt: -0.1089, l_shoulder_pitch: 0.3682, l_shoulder_roll: 0.1694, l_elbow: 1.7005, r_shoulder_pitch: 0.4119, r_shoulder_roll: -0.3746, r_elbow: 1.8093, l_hip_yaw: 0.0633,
    l_hip_roll: -0.2167, l_hip_pitch: 0.3241, l_knee: 0.5788, l_ankle_pitch: 0.4071, l_ankle_roll: 0.107, r_hip_yaw: 0.0773, r_hip_roll: -0.1261, r_hip_pitch: 0.7303, r_knee: 0.7074, r_ankle_pitch: 0.127,
    r_ankle_roll: 0.0154}
- beat: 1.125
  pose: {head_pan: 0.0058, head_tilt: -0.0927, l_shoulder_pitch: 0.437, l_shoulder_roll: 0.138, l_elbow: 1.6885, r_shoulder_pitch: 0.5064, r_shoulder_roll: -0.2956, r_elbow: 1.7722, l_hip_yaw: 0.0738, l_hip_roll: -0.2384,
    l_hip_pitch: 0.3459, l_knee: 0.5704, l_ankle_pitch: 0.3947, l_ankle_roll: 0.1138, r_hip_yaw: 0.0892, r_hip_roll: -0.1497, r_hip_pitch: 0.7593, r_knee: 0.7016, r_ankle_pitch: 0.1096, r_ankle_roll: 0.0237}
- beat: 1.25
  pose: {head_pan: 0.0099, head_tilt: -0.0748, l_shoulder_pitch: 0.4921, l_shoulder_roll: 0.1137, l_elbow: 1.6438, r_shoulder_pitch: 0.5825, r_shoulder_roll: -0.2029, r_elbow: 1.6541, l_hip_yaw: 0.0827,
    l_hip_roll: -0.2519, l_hip_pitch: 0.369, l_knee: 0.5672, l_ankle_pitch: 0.3851, l_ankle_roll: 0.1177, r_hip_yaw: 0.0994, r_hip_roll: -0.1646, r_hip_pitch: 0.7825, r_knee: 0.6893, r_ankle_pitch: 0.0903,
    r_ankle_roll: 0.0288}
- beat: 1.375
  pose: {head_pan: 0.0106, head_tilt: -0.0493, l_shoulder_pitch: 0.5498, l_shoulder_roll: 0.1042, l_elbow: 1.5743, r_shoulder_pitch: 0.6421, r_shoulder_roll: -0.1425, r_elbow: 1.5231, l_hip_yaw: 0.0897,
    l_hip_roll: -0.2551, l_hip_pitch: 0.3897, l_knee: 0.5701, l_ankle_pitch: 0.3799, l_ankle_roll: 0.1184, r_hip_yaw: 0.1074, r_hip_roll: -0.1684, r_hip_pitch: 0.7963, r_knee: 0.6723, r_ankle_pitch: 0.0718,
    r_ankle_roll: 0.03}
- beat: 1.5
  pose: {head_pan: 0.0061, head_tilt: -0.0168, l_shoulder_pitch: 0.6262, l_shoulder_roll: 0.1195, l_elbow: 1.4812, r_shoulder_pitch: 0.6928, r_shoulder_roll: -0.1267, r_elbow: 1.4158, l_hip_yaw: 0.092,
    l_hip_roll: -0.2484, l_hip_pitch: 0.4096, l_knee: 0.5787, l_ankle_pitch: 0.3778, l_ankle_roll: 0.1162, r_hip_yaw: 0.1106, r_hip_roll: -0.1617, r_hip_pitch: 0.8021, r_knee: 0.6517, r_ankle_pitch: 0.0546,
    r_ankle_roll: 0.0275}
- beat: 1.625
  pose: {head_pan: -0.0028, head_tilt: 0.0129, l_shoulder_pitch: 0.7274, l_shoulder_roll: 0.1633, l_elbow: 1.3697, r_shoulder_pitch: 0.7282, r_shoulder_roll: -0.153, r_elbow: 1.3393, l_hip_yaw: 0.0862,
    l_hip_roll: -0.2331, l_hip_pitch: 0.4323, l_knee: 0.5918, l_ankle_pitch: 0.3765, l_ankle_roll: 0.1113, r_hip_yaw: 0.1057, r_hip_roll: -0.1454, r_hip_pitch: 0.8033, r_knee: 0.6281, r_ankle_pitch: 0.0381,
    r_ankle_roll: 0.0216}
- beat: 1.75
  pose: {head_pan: -0.013, head_tilt: 0.0307, l_shoulder_pitch: 0.834, l_shoulder_roll: 0.2218, l_elbow: 1.2847, r_shoulder_pitch: 0.7244, r_shoulder_roll: -0.2194, r_elbow: 1.2946, l_hip_yaw: 0.0712, l_hip_roll: -0.2097,
    l_hip_pitch: 0.4585, l_knee: 0.6082, l_ankle_pitch: 0.3755, l_ankle_roll: 0.104, r_hip_yaw: 0.0918, r_hip_roll: -0.1206, r_hip_pitch: 0.8018, r_knee: 0.6028, r_ankle_pitch: 0.0234, r_ankle_roll: 0.0126}
- beat: 1.875
  pose: {head_pan: -0.0213, head_tilt: 0.0409, l_shoulder_pitch: 0.92, l_shoulder_roll: 0.2757, l_elbow: 1.2846, r_shoulder_pitch: 0.6574, r_shoulder_roll: -0.312, r_elbow: 1.2982, l_hip_yaw: 0.0499, l_hip_roll: -0.183,
    l_hip_pitch: 0.489, l_knee: 0.6248, l_ankle_pitch: 0.3738, l_ankle_roll: 0.0958, r_hip_yaw: 0.0719, r_hip_roll: -0.0924, r_hip_pitch: 0.8021, r_knee: 0.5774, r_ankle_pitch: 0.0104, r_ankle_roll: 0.0026}
- beat: 2
  pose: {head_pan: -0.026, head_tilt: 0.0529, l_shoulder_pitch: 0.9802, l_shoulder_roll: 0.323, l_elbow: 1.3752, r_shoulder_pitch: 0.5351, r_shoulder_roll: -0.4023, r_elbow: 1.335, l_hip_yaw: 0.0299, l_hip_roll: -0.1615,
    l_hip_pitch: 0.5245, l_knee: 0.6377, l_ankle_pitch: 0.37, l_ankle_roll: 0.0894, r_hip_yaw: 0.0539, r_hip_roll: -0.0701, r_hip_pitch: 0.8107, r_knee: 0.5528, r_ankle_pitch: -0.0038, r_ankle_roll: -0.0051}
- beat: 2.125
  pose: {head_pan: -0.0289, head_tilt: 0.0749, l_shoulder_pitch: 1.0268, l_shoulder_roll: 0.3833, l_elbow: 1.5137, r_shoulder_pitch: 0.3886, r_shoulder_roll: -0.4558, r_elbow: 1.3549, l_hip_yaw: 0.0226,
    l_hip_roll: -0.1515, l_hip_pitch: 0.563, l_knee: 0.6469, l_ankle_pitch: 0.3656, l_ankle_roll: 0.0863, r_hip_yaw: 0.049, r_hip_roll: -0.0602, r_hip_pitch: 0.8296, r_knee: 0.5286, r_ankle_pitch: -0.022,
    r_ankle_roll: -0.0087}
- beat: 2.25
  pose: {head_pan: -0.0336, head_tilt: 0.1034, l_shoulder_pitch: 1.0826, l_shoulder_roll: 0.4677, l_elbow: 1.6591, r_shoulder_pitch: 0.2379, r_shoulder_roll: -0.4639, r_elbow: 1.3384, l_hip_yaw: 0.0311,
    l_hip_roll: -0.1494, l_hip_pitch: 0.5954, l_knee: 0.6557, l_ankle_pitch: 0.3656, l_ankle_roll: 0.0852, r_hip_yaw: 0.0597, r_hip_roll: -0.0589, r_hip_pitch: 0.8497, r_knee: 0.507, r_ankle_pitch: -0.0405,
    r_ankle_roll: -0.0098}
- beat: 2.375
  pose: {head_pan: -0.0397, head_tilt: 0.1226, l_shoulder_pitch: 1.1618, l_shoulder_roll: 0.5492, l_elbow: 1.7832, r_shoulder_pitch: 0.0869, r_shoulder_roll: -0.4373, r_elbow: 1.2998, l_hip_yaw: 0.0467,
    l_hip_roll: -0.1445, l_hip_pitch: 0.6163, l_knee: 0.6682, l_ankle_pitch: 0.3724, l_ankle_roll: 0.0825, r_hip_yaw: 0.0765, r_hip_roll: -0.0545, r_hip_pitch: 0.8607, r_knee: 0.4897, r_ankle_pitch: -0.0535,
    r_ankle_roll: -0.0123}
- beat: 2.5
  pose: {head_pan: -0.0439, head_tilt: 0.1209, l_shoulder_pitch: 1.2511, l_shoulder_roll: 0.5962, l_elbow: 1.8543, r_shoulder_pitch: -0.0623, r_shoulder_roll: -0.3876, r_elbow: 1.2502, l_hip_yaw: 0.061,
    l_hip_roll: -0.1305, l_hip_pitch: 0.6273, l_knee: 0.6856, l_ankle_pitch: 0.3845, l_ankle_roll: 0.0767, r_hip_yaw: 0.0914, r_hip_roll: -0.0406, r_hip_pitch: 0.8601, r_knee: 0.4767, r_ankle_pitch: -0.0597,
    r_ankle_roll: -0.0182}
- beat: 2.625
  pose: {head_pan: -0.0415, head_tilt: 0.0948, l_shoulder_pitch: 1.3032, l_shoulder_roll: 0.6011, l_elbow: 1.8625, r_shoulder_pitch: -0.1968, r_shoulder_roll: -0.3457, r_elbow: 1.2052, l_hip_yaw: 0.0727,
    l_hip_roll: -0.1133, l_hip_pitch: 0.6242, l_knee: 0.7015, l_ankle_pitch: 0.399, l_ankle_roll: 0.07, r_hip_yaw: 0.1028, r_hip_roll: -0.0231, r_hip_pitch: 0.8488, r_knee: 0.4715, r_ankle_pitch: -0.0576,
    r_ankle_roll: -0.0251}
- beat: 2.75
  pose: {head_pan: -0.0327, head_tilt: 0.0472, l_shoulder_pitch: 1.2726, l_shoulder_roll: 0.5812, l_elbow: 1.852, r_shoulder_pitch: -0.2736, r_shoulder_roll: -0.3386, r_elbow: 1.1774, l_hip_yaw: 0.0853,
    l_hip_roll: -0.0996, l_hip_pitch: 0.6008, l_knee: 0.7109, l_ankle_pitch: 0.4147, l_ankle_roll: 0.0652, r_hip_yaw: 0.1138, r_hip_roll: -0.009, r_hip_pitch: 0.8267, r_knee: 0.4772, r_ankle_pitch: -0.0463,
    r_ankle_roll: -0.0298}
- beat: 2.875
  pose: {head_pan: -0.024, head_tilt: -0.0072, l_shoulder_pitch: 1.1837, l_shoulder_roll: 0.5527, l_elbow: 1.8645, r_shoulder_pitch: -0.2702, r_shoulder_roll: -0.3491, r_elbow: 1.1657, l_hip_yaw: 0.0973,
    l_hip_roll: -0.0896, l_hip_pitch: 0.57, l_knee: 0.7164, l_ankle_pitch: 0.4291, l_ankle_roll: 0.0622, r_hip_yaw: 0.1236, r_hip_roll: 0.0014, r_hip_pitch: 0.8014, r_knee: 0.4874, r_ankle_pitch: -0.0326,
    r_ankle_roll: -0.0326}
- beat: 3
  pose: {head_pan: -0.0195, head_tilt: -0.0469, l_shoulder_pitch: 1.1037, l_shoulder_roll: 0.5312, l_elbow: 1.9074, r_shoulder_pitch: -0.2333, r_shoulder_roll: -0.3593, r_elbow: 1.1756, l_hip_yaw: 0.1057,
    l_hip_roll: -0.087, l_hip_pitch: 0.5474, l_knee: 0.7171, l_ankle_pitch: 0.437, l_ankle_roll: 0.0618, r_hip_yaw: 0.1307, r_hip_roll: 0.0042, r_hip_pitch: 0.7856, r_knee: 0.4961, r_ankle_pitch: -0.0233,
    r_ankle_roll: -0.0328}
- beat: 3.125
  pose: {head_pan: -0.0172, head_tilt: -0.0568, l_shoulder_pitch: 1.088, l_shoulder_roll: 0.5386, l_elbow: 1.963, r_shoulder_pitch: -0.2303, r_shoulder_roll: -0.3765, r_elbow: 1.2136, l_hip_yaw: 0.1145,
    l_hip_roll: -0.0984, l_hip_pitch: 0.5398, l_knee: 0.71, l_ankle_pitch: 0.4363, l_ankle_roll: 0.0658, r_hip_yaw: 0.1391, r_hip_roll: -0.0078, r_hip_pitch: 0.7877, r_knee: 0.5006, r_ankle_pitch: -0.0222,
    r_ankle_roll: -0.0281}
- beat: 3.25
  pose: {head_pan: -0.0153, head_tilt: -0.0393, l_shoulder_pitch: 1.1168, l_shoulder_roll: 0.5839, l_elbow: 2.0005, r_shoulder_pitch: -0.2704, r_shoulder_roll: -0.4077, r_elbow: 1.2566, l_hip_yaw: 0.1324,
    l_hip_roll: -0.1245, l_hip_pitch: 0.5384, l_knee: 0.6962, l_ankle_pitch: 0.4316, l_ankle_roll: 0.0741, r_hip_yaw: 0.1573, r_hip_roll: -0.0357, r_hip_pitch: 0.8028, r_knee: 0.5036, r_ankle_pitch: -0.0273,
    r_ankle_roll: -0.0181}
- beat: 3.375
  pose: {head_pan: -0.0155, head_tilt: -0.0066, l_shoulder_pitch: 1.1474, l_shoulder_roll: 0.6546, l_elbow: 1.9909, r_shoulder_pitch: -0.3328, r_shoulder_roll: -0.4373, r_elbow: 1.2845, l_hip_yaw: 0.1616,
    l_hip_roll: -0.1581, l_hip_pitch: 0.5292, l_knee: 0.6784, l_ankle_pitch: 0.4287, l_ankle_roll: 0.0842, r_hip_yaw: 0.1863, r_hip_roll: -0.0722, r_hip_pitch: 0.8184, r_knee: 0.5105, r_ankle_pitch: -0.0311,
    r_ankle_roll: -0.0051}
- beat: 3.5
  pose: {head_pan: -0.0177, head_tilt: 0.0258, l_shoulder_pitch: 1.1733, l_shoulder_roll: 0.7277, l_elbow: 1.9177, r_shoulder_pitch: -0.3976, r_shoulder_roll: -0.4423, r_elbow: 1.3053, l_hip_yaw: 0.1954,
    l_hip_roll: -0.1887, l_hip_pitch: 0.5073, l_knee: 0.6604, l_ankle_pitch: 0.4299, l_ankle_roll: 0.0923, r_hip_yaw: 0.219, r_hip_roll: -0.106, r_hip_pitch: 0.8257, r_knee: 0.5236, r_ankle_pitch: -0.0287,
    r_ankle_roll: 0.0064}
- beat: 3.625
  pose: {head_pan: -0.0144, head_tilt: 0.0419, l_shoulder_pitch: 1.219, l_shoulder_roll: 0.7689, l_elbow: 1.7916, r_shoulder_pitch: -0.4325, r_shoulder_roll: -0.4024, r_elbow: 1.3342, l_hip_yaw: 0.2187,
    l_hip_roll: -0.2082, l_hip_pitch: 0.4811, l_knee: 0.6455, l_ankle_pitch: 0.4316, l_ankle_roll: 0.0964, r_hip_yaw: 0.2409, r_hip_roll: -0.1278, r_hip_pitch: 0.8246, r_knee: 0.5401, r_ankle_pitch: -0.0209,
    r_ankle_roll: 0.0131}
- beat: 3.75
  pose: {head_pan: -0.0012, head_tilt: 0.0338, l_shoulder_pitch: 1.2794, l_shoulder_roll: 0.7488, l_elbow: 1.6452, r_shoulder_pitch: -0.4047, r_shoulder_roll: -0.3498, r_elbow: 1.3753, l_hip_yaw: 0.2267,
    l_hip_roll: -0.2201, l_hip_pitch: 0.455, l_knee: 0.6322, l_ankle_pitch: 0.4306, l_ankle_roll: 0.099, r_hip_yaw: 0.2475, r_hip_roll: -0.1406, r_hip_pitch: 0.8186, r_knee: 0.5602, r_ankle_pitch: -0.0087,
    r_ankle_roll: 0.0169}
- beat: 3.875
  pose: {head_pan: 0.0124, head_tilt: 0.0074, l_shoulder_pitch: 1.2884, l_shoulder_roll: 0.664, l_elbow: 1.4946, r_shoulder_pitch: -0.3141, r_shoulder_roll: -0.3357, r_elbow: 1.439, l_hip_yaw: 0.2287, l_hip_roll: -0.2274,
    l_hip_pitch: 0.4257, l_knee: 0.6217, l_ankle_pitch: 0.4301, l_ankle_roll: 0.102, r_hip_yaw: 0.2478, r_hip_roll: -0.148, r_hip_pitch: 0.8069, r_knee: 0.5829, r_ankle_pitch: 0.0066, r_ankle_roll: 0.0204}
- beat: 4
  pose: {head_pan: 0.0129, head_tilt: -0.0201, l_shoulder_pitch: 1.2091, l_shoulder_roll: 0.5396, l_elbow: 1.3435, r_shoulder_pitch: -0.1822, r_shoulder_roll: -0.3537, r_elbow: 1.5347, l_hip_yaw: 0.2229,
    l_hip_roll: -0.2261, l_hip_pitch: 0.4036, l_knee: 0.6186, l_ankle_pitch: 0.4305, l_ankle_roll: 0.1036, r_hip_yaw: 0.2407, r_hip_roll: -0.1457, r_hip_pitch: 0.792, r_knee: 0.5988, r_ankle_pitch: 0.0191,
    r_ankle_roll: 0.0214}
- beat: 4.125
  pose: {head_pan: -0.0017, head_tilt: -0.0323, l_shoulder_pitch: 1.073, l_shoulder_roll: 0.4206, l_elbow: 1.1924, r_shoulder_pitch: -0.0341, r_shoulder_roll: -0.3595, r_elbow: 1.6566, l_hip_yaw: 0.1948,
    l_hip_roll: -0.2105, l_hip_pitch: 0.4014, l_knee: 0.6236, l_ankle_pitch: 0.4277, l_ankle_roll: 0.1006, r_hip_yaw: 0.2123, r_hip_roll: -0.1273, r_hip_pitch: 0.7779, r_knee: 0.6016, r_ankle_pitch: 0.0263,
    r_ankle_roll: 0.0156}
- beat: 4.25
  pose: {head_pan: -0.0171, head_tilt: -0.0342, l_shoulder_pitch: 0.9238, l_shoulder_roll: 0.3496, l_elbow: 1.0417, r_shoulder_pitch: 0.1167, r_shoulder_roll: -0.3612, r_elbow: 1.7753, l_hip_yaw: 0.145,
    l_hip_roll: -0.1804, l_hip_pitch: 0.4096, l_knee: 0.6339, l_ankle_pitch: 0.4235, l_ankle_roll: 0.0918, r_hip_yaw: 0.1627, r_hip_roll: -0.0929, r_hip_pitch: 0.7599, r_knee: 0.5978, r_ankle_pitch: 0.0346,
    r_ankle_roll: 0.0026}
- beat: 4.375
  pose: {head_pan: -0.0264, head_tilt: -0.0388, l_shoulder_pitch: 0.7728, l_shoulder_roll: 0.354, l_elbow: 0.8959, r_shoulder_pitch: 0.2678, r_shoulder_roll: -0.3989, r_elbow: 1.855, l_hip_yaw: 0.0858,
    l_hip_roll: -0.1382, l_hip_pitch: 0.4133, l_knee: 0.6489, l_ankle_pitch: 0.4237, l_ankle_roll: 0.0778, r_hip_yaw: 0.1032, r_hip_roll: -0.0467, r_hip_pitch: 0.7313, r_knee: 0.5942, r_ankle_pitch: 0.0494,
    r_ankle_roll: -0.0153}
- beat: 4.5
  pose: {head_pan: -0.0319, head_tilt: -0.056, l_shoulder_pitch: 0.6217, l_shoulder_roll: 0.4377, l_elbow: 0.7754, r_shoulder_pitch: 0.4188, r_shoulder_roll: -0.4907, r_elbow: 1.8872, l_hip_yaw: 0.0258,
    l_hip_roll: -0.0879, l_hip_pitch: 0.4035, l_knee: 0.6689, l_ankle_pitch: 0.4326, l_ankle_roll: 0.0599, r_hip_yaw: 0.0417, r_hip_roll: 0.0063, r_hip_pitch: 0.6876, r_knee: 0.5941, r_ankle_pitch: 0.0728,
    r_ankle_roll: -0.0356}
- beat: 4.625
  pose: {head_pan: -0.0343, head_tilt: -0.0877, l_shoulder_pitch: 0.4707, l_shoulder_roll: 0.5698, l_elbow: 0.7249, r_shoulder_pitch: 0.5698, r_shoulder_roll: -0.6245, r_elbow: 1.9105, l_hip_yaw: -0.0299,
    l_hip_roll: -0.0376, l_hip_pitch: 0.3768, l_knee: 0.6909, l_ankle_pitch: 0.4503, l_ankle_roll: 0.0413, r_hip_yaw: -0.0169, r_hip_roll: 0.0575, r_hip_pitch: 0.631, r_knee: 0.5996, r_ankle_pitch: 0.1048,
    r_ankle_roll: -0.0547}
- beat: 4.75
  pose: {head_pan: -0.033, head_tilt: -0.1166, l_shoulder_pitch: 0.3196, l_shoulder_roll: 0.6975, l_elbow: 0.7392, r_shoulder_pitch: 0.7179, r_shoulder_roll: -0.7725, r_elbow: 1.9709, l_hip_yaw: -0.0768,
    l_hip_roll: 0.0062, l_hip_pitch: 0.3488, l_knee: 0.7121, l_ankle_pitch: 0.4703, l_ankle_roll: 0.0249, r_hip_yaw: -0.0666, r_hip_roll: 0.1007, r_hip_pitch: 0.577, r_knee: 0.6045, r_ankle_pitch: 0.135,
    r_ankle_roll: -0.0702}
- beat: 4.875
  pose: {head_pan: -0.0299, head_tilt: -0.1257, l_shoulder_pitch: 0.1685, l_shoulder_roll: 0.7709, l_elbow: 0.7759, r_shoulder_pitch: 0.8441, r_shoulder_roll: -0.923, r_elbow: 2.0725, l_hip_yaw: -0.1162,
    l_hip_roll: 0.0444, l_hip_pitch: 0.3417, l_knee: 0.7323, l_ankle_pitch: 0.4845, l_ankle_roll: 0.011, r_hip_yaw: -0.1074, r_hip_roll: 0.1371, r_hip_pitch: 0.5425, r_knee: 0.5996, r_ankle_pitch: 0.1517,
    r_ankle_roll: -0.0821}
- beat: 5
  pose: {head_pan: -0.0245, head_tilt: -0.1109, l_shoulder_pitch: 0.0175, l_shoulder_roll: 0.7575, l_elbow: 0.8365, r_shoulder_pitch: 0.8992, r_shoulder_roll: -1.0706, r_elbow: 2.1976, l_hip_yaw: -0.1536,
    l_hip_roll: 0.0766, l_hip_pitch: 0.3643, l_knee: 0.7484, l_ankle_pitch: 0.4865, l_ankle_roll: 0.0003, r_hip_yaw: -0.1443, r_hip_roll: 0.1665, r_hip_pitch: 0.5351, r_knee: 0.5841, r_ankle_pitch: 0.1527,
    r_ankle_roll: -0.0901}
- beat: 5.125
  pose: {head_pan: -0.0132, head_tilt: -0.0763, l_shoulder_pitch: -0.1317, l_shoulder_roll: 0.6676, l_elbow: 0.9475, r_shoulder_pitch: 0.8372, r_shoulder_roll: -1.1961, r_elbow: 2.3049, l_hip_yaw: -0.188,
    l_hip_roll: 0.1029, l_hip_pitch: 0.4117, l_knee: 0.7585, l_ankle_pitch: 0.4761, l_ankle_roll: -0.0071, r_hip_yaw: -0.1767, r_hip_roll: 0.1894, r_hip_pitch: 0.5527, r_knee: 0.5624, r_ankle_pitch: 0.1407,
    r_ankle_roll: -0.0944}
- beat: 5.25
  pose: {head_pan: 0.0016, head_tilt: -0.0314, l_shoulder_pitch: -0.2665, l_shoulder_roll: 0.5537, l_elbow: 1.0866, r_shoulder_pitch: 0.7075, r_shoulder_roll: -1.2673, r_elbow: 2.3391, l_hip_yaw: -0.2106,
    l_hip_roll: 0.1309, l_hip_pitch: 0.4721, l_knee: 0.7712, l_ankle_pitch: 0.4633, l_ankle_roll: -0.0146, r_hip_yaw: -0.1966, r_hip_roll: 0.2141, r_hip_pitch: 0.583, r_knee: 0.5356, r_ankle_pitch: 0.1194,
    r_ankle_roll: -0.099}
- beat: 5.375
  pose: {head_pan: 0.0111, head_tilt: 0.0113, l_shoulder_pitch: -0.3586, l_shoulder_roll: 0.4591, l_elbow: 1.2201, r_shoulder_pitch: 0.5588, r_shoulder_roll: -1.2908, r_elbow: 2.2813, l_hip_yaw: -0.2186,
    l_hip_roll: 0.1678, l_hip_pitch: 0.5349, l_knee: 0.7959, l_ankle_pitch: 0.458, l_ankle_roll: -0.0255, r_hip_yaw: -0.2022, r_hip_roll: 0.2479, r_hip_pitch: 0.6121, r_knee: 0.5053, r_ankle_pitch: 0.0937,
    r_ankle_roll: -0.1072}
- beat: 5.5
  pose: {head_pan: 0.0093, head_tilt: 0.0391, l_shoulder_pitch: -0.3942, l_shoulder_roll: 0.3974, l_elbow: 1.3195, r_shoulder_pitch: 0.4079, r_shoulder_roll: -1.3139, r_elbow: 2.1583, l_hip_yaw: -0.2136,
    l_hip_roll: 0.2083, l_hip_pitch: 0.5872, l_knee: 0.8305, l_ankle_pitch: 0.4633, l_ankle_roll: -0.038, r_hip_yaw: -0.1955, r_hip_roll: 0.2858, r_hip_pitch: 0.6316, r_knee: 0.4777, r_ankle_pitch: 0.0707,
    r_ankle_roll: -0.1175}
- beat: 5.625
  pose: {head_pan: -0.0012, head_tilt: 0.0449, l_shoulder_pitch: -0.3986, l_shoulder_roll: 0.3502, l_elbow: 1.3721, r_shoulder_pitch: 0.2568, r_shoulder_roll: -1.3474, r_elbow: 2.0111, l_hip_yaw: -0.1974,
    l_hip_roll: 0.2323, l_hip_pitch: 0.6177, l_knee: 0.8586, l_ankle_pitch: 0.473, l_ankle_roll: -0.0446, r_hip_yaw: -0.1783, r_hip_roll: 0.309, r_hip_pitch: 0.6428, r_knee: 0.4606, r_ankle_pitch: 0.055,
    r_ankle_roll: -0.1235}
- beat: 5.75
  pose: {head_pan: -0.0134, head_tilt: 0.0334, l_shoulder_pitch: -0.3938, l_shoulder_roll: 0.3151, l_elbow: 1.4022, r_shoulder_pitch: 0.1057, r_shoulder_roll: -1.3532, r_elbow: 1.8604, l_hip_yaw: -0.1781,
    l_hip_roll: 0.2369, l_hip_pitch: 0.6312, l_knee: 0.873, l_ankle_pitch: 0.48, l_ankle_roll: -0.0442, r_hip_yaw: -0.1583, r_hip_roll: 0.3145, r_hip_pitch: 0.6511, r_knee: 0.4526, r_ankle_pitch: 0.0451,
    r_ankle_roll: -0.1241}
- beat: 5.875
  pose: {head_pan: -0.0257, head_tilt: 0.0109, l_shoulder_pitch: -0.3838, l_shoulder_roll: 0.3146, l_elbow: 1.4316, r_shoulder_pitch: -0.0453, r_shoulder_roll: -1.3456, r_elbow: 1.7096, l_hip_yaw: -0.1633,
    l_hip_roll: 0.2363, l_hip_pitch: 0.635, l_knee: 0.8807, l_ankle_pitch: 0.4856, l_ankle_roll: -0.0426, r_hip_yaw: -0.1431, r_hip_roll: 0.3147, r_hip_pitch: 0.6545, r_knee: 0.4493, r_ankle_pitch: 0.0402,
    r_ankle_roll: -0.1234}
- beat: 6
  pose: {head_pan: -0.0356, head_tilt: -0.014, l_shoulder_pitch: -0.3848, l_shoulder_roll: 0.3552, l_elbow: 1.4787, r_shoulder_pitch: -0.1964, r_shoulder_roll: -1.3374, r_elbow: 1.5629, l_hip_yaw: -0.1545,
    l_hip_roll: 0.2362, l_hip_pitch: 0.6321, l_knee: 0.8852, l_ankle_pitch: 0.4911, l_ankle_roll: -0.0418, r_hip_yaw: -0.1344, r_hip_roll: 0.3152, r_hip_pitch: 0.6524, r_knee: 0.4489, r_ankle_pitch: 0.04,
    r_ankle_roll: -0.1231}
- beat: 6.125
  pose: {head_pan: -0.0375, head_tilt: -0.0275, l_shoulder_pitch: -0.4262, l_shoulder_roll: 0.408, l_elbow: 1.566, r_shoulder_pitch: -0.3474, r_shoulder_roll: -1.2921, r_elbow: 1.4495, l_hip_yaw: -0.1397,
    l_hip_roll: 0.2305, l_hip_pitch: 0.6296, l_knee: 0.8855, l_ankle_pitch: 0.4958, l_ankle_roll: -0.0393, r_hip_yaw: -0.1192, r_hip_roll: 0.3104, r_hip_pitch: 0.6549, r_knee: 0.4481, r_ankle_pitch: 0.0386,
    r_ankle_roll: -0.1216}
- beat: 6.25
  pose: {head_pan: -0.0338, head_tilt: -0.0242, l_shoulder_pitch: -0.5137, l_shoulder_roll: 0.4398, l_elbow: 1.6815, r_shoulder_pitch: -0.4958, r_shoulder_roll: -1.2047, r_elbow: 1.4266, l_hip_yaw: -0.1031,
    l_hip_roll: 0.2142, l_hip_pitch: 0.6344, l_knee: 0.8846, l_ankle_pitch: 0.5013, l_ankle_roll: -0.0333, r_hip_yaw: -0.0811, r_hip_roll: 0.2962, r_hip_pitch: 0.671, r_knee: 0.4431, r_ankle_pitch: 0.0288,
    r_ankle_roll: -0.118}
- beat: 6.375
  pose: {head_pan: -0.0305, head_tilt: -0.0086, l_shoulder_pitch: -0.6076, l_shoulder_roll: 0.4589, l_elbow: 1.7841, r_shoulder_pitch: -0.6242, r_shoulder_roll: -1.1239, r_elbow: 1.5063, l_hip_yaw: -0.0472,
    l_hip_roll: 0.1891, l_hip_pitch: 0.6465, l_knee: 0.8855, l_ankle_pitch: 0.508, l_ankle_roll: -0.0251, r_hip_yaw: -0.0229, r_hip_roll: 0.2737, r_hip_pitch: 0.6983, r_knee: 0.4341, r_ankle_pitch: 0.0104,
    r_ankle_roll: -0.1129}
- beat: 6.5
  pose: {head_pan: -0.032, head_tilt: 0.0128, l_shoulder_pitch: -0.6398, l_shoulder_roll: 0.4838, l_elbow: 1.8364, r_shoulder_pitch: -0.6839, r_shoulder_roll: -1.0847, r_elbow: 1.6289, l_hip_yaw: 0.0085,
    l_hip_roll: 0.1626, l_hip_pitch: 0.6628, l_knee: 0.8886, l_ankle_pitch: 0.5131, l_ankle_roll: -0.0171, r_hip_yaw: 0.0349, r_hip_roll: 0.2491, r_hip_pitch: 0.7281, r_knee: 0.4243, r_ankle_pitch: -0.0113,
    r_ankle_roll: -0.1074}
- beat: 6.625
  pose: {head_pan: -0.0343, head_tilt: 0.0328, l_shoulder_pitch: -0.569, l_shoulder_roll: 0.4949, l_elbow: 1.837, r_shoulder_pitch: -0.6249, r_shoulder_roll: -1.0334, r_elbow: 1.6965, l_hip_yaw: 0.0377,
    l_hip_roll: 0.1387, l_hip_pitch: 0.6715, l_knee: 0.8848, l_ankle_pitch: 0.5105, l_ankle_roll: -0.0098, r_hip_yaw: 0.0653, r_hip_roll: 0.2264, r_hip_pitch: 0.748, r_knee: 0.4206, r_ankle_pitch: -0.0253,
    r_ankle_roll: -0.1016}
- beat: 6.75
  pose: {head_pan: -0.0291, head_tilt: 0.0404, l_shoulder_pitch: -0.4405, l_shoulder_roll: 0.461, l_elbow: 1.8231, r_shoulder_pitch: -0.4972, r_shoulder_roll: -0.9255, r_elbow: 1.6563, l_hip_yaw: 0.035,
    l_hip_roll: 0.1193, l_hip_pitch: 0.6598, l_knee: 0.8683, l_ankle_pitch: 0.5015, l_ankle_roll: -0.0031, r_hip_yaw: 0.0624, r_hip_roll: 0.2082, r_hip_pitch: 0.7487, r_knee: 0.4277, r_ankle_pitch: -0.0236,
    r_ankle_roll: -0.096}
- beat: 6.875
  pose: {head_pan: -0.0203, head_tilt: 0.0293, l_shoulder_pitch: -0.297, l_shoulder_roll: 0.394, l_elbow: 1.8252, r_shoulder_pitch: -0.3522, r_shoulder_roll: -0.7836, r_elbow: 1.539, l_hip_yaw: 0.0114,
    l_hip_roll: 0.112, l_hip_pitch: 0.6305, l_knee: 0.8497, l_ankle_pitch: 0.4938, l_ankle_roll: -0.0001, r_hip_yaw: 0.0372, r_hip_roll: 0.2018, r_hip_pitch: 0.7292, r_knee: 0.4422, r_ankle_pitch: -0.0083,
    r_ankle_roll: -0.0934}
- beat: 7
  pose: {head_pan: -0.0186, head_tilt: 0.0118, l_shoulder_pitch: -0.1661, l_shoulder_roll: 0.3421, l_elbow: 1.866, r_shoulder_pitch: -0.2232, r_shoulder_roll: -0.6336, r_elbow: 1.411, l_hip_yaw: -0.0199,
    l_hip_roll: 0.1229, l_hip_pitch: 0.6016, l_knee: 0.843, l_ankle_pitch: 0.4926, l_ankle_roll: -0.0041, r_hip_yaw: 0.0036, r_hip_roll: 0.2125, r_hip_pitch: 0.6998, r_knee: 0.4552, r_ankle_pitch: 0.0106,
    r_ankle_roll: -0.0967}
- beat: 7.125
  pose: {head_pan: -0.0246, head_tilt: 0.0088, l_shoulder_pitch: -0.0601, l_shoulder_roll: 0.3336, l_elbow: 1.9516, r_shoulder_pitch: -0.1553, r_shoulder_roll: -0.4873, r_elbow: 1.3274, l_hip_yaw: -0.055,
    l_hip_roll: 0.151, l_hip_pitch: 0.5861, l_knee: 0.8507, l_ankle_pitch: 0.4968, l_ankle_roll: -0.0155, r_hip_yaw: -0.0335, r_hip_roll: 0.239, r_hip_pitch: 0.6707, r_knee: 0.4617, r_ankle_pitch: 0.0273,
    r_ankle_roll: -0.106}
- beat: 7.25
  pose: {head_pan: -0.0308, head_tilt: 0.0165, l_shoulder_pitch: 0.0484, l_shoulder_roll: 0.3355, l_elbow: 2.0612, r_shoulder_pitch: -0.1627, r_shoulder_roll: -0.3596, r_elbow: 1.2912, l_hip_yaw: -0.0947,
    l_hip_roll: 0.1911, l_hip_pitch: 0.5773, l_knee: 0.8672, l_ankle_pitch: 0.5052, l_ankle_roll: -0.0318, r_hip_yaw: -0.0754, r_hip_roll: 0.2757, r_hip_pitch: 0.6399, r_knee: 0.4642, r_ankle_pitch: 0.0441,
    r_ankle_roll: -0.1185}
- beat: 7.375
  pose: {head_pan: -0.0347, head_tilt: 0.0275, l_shoulder_pitch: 0.18, l_shoulder_roll: 0.3138, l_elbow: 2.1743, r_shoulder_pitch: -0.2182, r_shoulder_roll: -0.2686, r_elbow: 1.2781, l_hip_yaw: -0.1363,
    l_hip_roll: 0.2336, l_hip_pitch: 0.5682, l_knee: 0.8862, l_ankle_pitch: 0.516, l_ankle_roll: -0.0485, r_hip_yaw: -0.1193, r_hip_roll: 0.3139, r_hip_pitch: 0.6069, r_knee: 0.4664, r_ankle_pitch: 0.0619,
    r_ankle_roll: -0.1305}
- beat: 7.5
  pose: {head_pan: -0.0375, head_tilt: 0.0417, l_shoulder_pitch: 0.3273, l_shoulder_roll: 0.2745, l_elbow: 2.2659, r_shoulder_pitch: -0.2799, r_shoulder_roll: -0.2193, r_elbow: 1.2674, l_hip_yaw: -0.1697,
    l_hip_roll: 0.2667, l_hip_pitch: 0.5539, l_knee: 0.9022, l_ankle_pitch: 0.5277, l_ankle_roll: -0.0613, r_hip_yaw: -0.1549, r_hip_roll: 0.3431, r_hip_pitch: 0.5749, r_knee: 0.4701, r_ankle_pitch: 0.079,
    r_ankle_roll: -0.139}
- beat: 7.625
  pose: {head_pan: -0.0421, head_tilt: 0.0578, l_shoulder_pitch: 0.4781, l_shoulder_roll: 0.2818, l_elbow: 2.3025, r_shoulder_pitch: -0.3066, r_shoulder_roll: -0.204, r_elbow: 1.2388, l_hip_yaw: -0.1825,
    l_hip_roll: 0.2827, l_hip_pitch: 0.5323, l_knee: 0.9124, l_ankle_pitch: 0.5401, l_ankle_roll: -0.0678, r_hip_yaw: -0.1696, r_hip_roll: 0.3573, r_hip_pitch: 0.5478, r_knee: 0.476, r_ankle_pitch: 0.0923,
    r_ankle_roll: -0.1434}
- beat: 7.75
  pose: {head_pan: -0.052, head_tilt: 0.0611, l_shoulder_pitch: 0.6292, l_shoulder_roll: 0.3639, l_elbow: 2.2628, r_shoulder_pitch: -0.2847, r_shoulder_roll: -0.2161, r_elbow: 1.1896, l_hip_yaw: -0.1736,
    l_hip_roll: 0.2764, l_hip_pitch: 0.4999, l_knee: 0.9116, l_ankle_pitch: 0.5508, l_ankle_roll: -0.0665, r_hip_yaw: -0.1623, r_hip_roll: 0.3523, r_hip_pitch: 0.5263, r_knee: 0.4865, r_ankle_pitch: 0.1027,
    r_ankle_roll: -0.1431}
- beat: 7.875
  pose: {head_pan: -0.0658, head_tilt: 0.0354, l_shoulder_pitch: 0.7802, l_shoulder_roll: 0.4956, l_elbow: 2.1536, r_shoulder_pitch: -0.2248, r_shoulder_roll: -0.2567, r_elbow: 1.1479, l_hip_yaw: -0.1455,
    l_hip_roll: 0.2441, l_hip_pitch: 0.4508, l_knee: 0.8938, l_ankle_pitch: 0.5572, l_ankle_roll: -0.0558, r_hip_yaw: -0.136, r_hip_roll: 0.3243, r_hip_pitch: 0.5087, r_knee: 0.5058, r_ankle_pitch: 0.114,
    r_ankle_roll: -0.1365}
- beat: 8
  pose: {head_pan: -0.0741, head_tilt: -0.0129, l_shoulder_pitch: 0.9313, l_shoulder_roll: 0.6425, l_elbow: 2.0102, r_shoulder_pitch: -0.1543, r_shoulder_roll: -0.3148, r_elbow: 1.1521, l_hip_yaw: -0.1059,
    l_hip_roll: 0.1904, l_hip_pitch: 0.3892, l_knee: 0.8577, l_ankle_pitch: 0.5566, l_ankle_roll: -0.0373, r_hip_yaw: -0.0982, r_hip_roll: 0.2763, r_hip_pitch: 0.4969, r_knee: 0.535, r_ankle_pitch: 0.1282,
    r_ankle_roll: -0.1236}
- beat: 8.125
  pose: {head_pan: -0.0701, head_tilt: -0.0494, l_shoulder_pitch: 1.0824, l_shoulder_roll: 0.7775, l_elbow: 1.8598, r_shoulder_pitch: -0.1115, r_shoulder_roll: -0.3609, r_elbow: 1.2057, l_hip_yaw: -0.0732,
    l_hip_roll: 0.127, l_hip_pitch: 0.3338, l_knee: 0.8082, l_ankle_pitch: 0.5449, l_ankle_roll: -0.0159, r_hip_yaw: -0.0667, r_hip_roll: 0.2179, r_hip_pitch: 0.4973, r_knee: 0.5701, r_ankle_pitch: 0.1445,
    r_ankle_roll: -0.1071}
- beat: 8.25
  pose: {head_pan: -0.0628, head_tilt: -0.0567, l_shoulder_pitch: 1.2334, l_shoulder_roll: 0.8684, l_elbow: 1.7087, r_shoulder_pitch: -0.1129, r_shoulder_roll: -0.3753, r_elbow: 1.27, l_hip_yaw: -0.0626,
    l_hip_roll: 0.0711, l_hip_pitch: 0.3004, l_knee: 0.7602, l_ankle_pitch: 0.5251, l_ankle_roll: 0.0023, r_hip_yaw: -0.0564, r_hip_roll: 0.165, r_hip_pitch: 0.508, r_knee: 0.6013, r_ankle_pitch: 0.1593,
    r_ankle_roll: -0.0918}
- beat: 8.375
  pose: {head_pan: -0.0577, head_tilt: -0.041, l_shoulder_pitch: 1.3845, l_shoulder_roll: 0.9048, l_elbow: 1.5577, r_shoulder_pitch: -0.1435, r_shoulder_roll: -0.3652, r_elbow: 1.3202, l_hip_yaw: -0.0721,
    l_hip_roll: 0.033, l_hip_pitch: 0.2919, l_knee: 0.7251, l_ankle_pitch: 0.5037, l_ankle_roll: 0.0141, r_hip_yaw: -0.0653, r_hip_roll: 0.1279, r_hip_pitch: 0.524, r_knee: 0.6216, r_ankle_pitch: 0.1686,
    r_ankle_roll: -0.0811}
- beat: 8.5
  pose: {head_pan: -0.0498, head_tilt: -0.0178, l_shoulder_pitch: 1.5347, l_shoulder_roll: 0.9325, l_elbow: 1.4066, r_shoulder_pitch: -0.1677, r_shoulder_roll: -0.367, r_elbow: 1.3573, l_hip_yaw: -0.0807,
    l_hip_roll: 0.0034, l_hip_pitch: 0.295, l_knee: 0.6985, l_ankle_pitch: 0.4846, l_ankle_roll: 0.0231, r_hip_yaw: -0.0729, r_hip_roll: 0.0986, r_hip_pitch: 0.545, r_knee: 0.6363, r_ankle_pitch: 0.1729,
    r_ankle_roll: -0.0724}
- beat: 8.625
  pose: {head_pan: -0.0338, head_tilt: 0.0005, l_shoulder_pitch: 1.6736, l_shoulder_roll: 0.9983, l_elbow: 1.2555, r_shoulder_pitch: -0.1622, r_shoulder_roll: -0.3962, r_elbow: 1.3938, l_hip_yaw: -0.0697,
    l_hip_roll: -0.0332, l_hip_pitch: 0.2935, l_knee: 0.6698, l_ankle_pitch: 0.4682, l_ankle_roll: 0.0347, r_hip_yaw: -0.0608, r_hip_roll: 0.0623, r_hip_pitch: 0.5724, r_knee: 0.6561, r_ankle_pitch: 0.1757,
    r_ankle_roll: -0.0612}
- beat: 8.75
  pose: {head_pan: -0.0141, head_tilt: 0.0184, l_shoulder_pitch: 1.7597, l_shoulder_roll: 1.0736, l_elbow: 1.1045, r_shoulder_pitch: -0.1351, r_shoulder_roll: -0.4286, r_elbow: 1.4239, l_hip_yaw: -0.0464,
    l_hip_roll: -0.0783, l_hip_pitch: 0.2914, l_knee: 0.6383, l_ankle_pitch: 0.4513, l_ankle_roll: 0.0492, r_hip_yaw: -0.0363, r_hip_roll: 0.0173, r_hip_pitch: 0.608, r_knee: 0.6803, r_ankle_pitch: 0.1763,
    r_ankle_roll: -0.047}
- beat: 8.875
  pose: {head_pan: -0.0013, head_tilt: 0.0398, l_shoulder_pitch: 1.7431, l_shoulder_roll: 1.1018, l_elbow: 0.9544, r_shoulder_pitch: -0.1005, r_shoulder_roll: -0.4435, r_elbow: 1.4231, l_hip_yaw: -0.0259,
    l_hip_roll: -0.1256, l_hip_pitch: 0.2951, l_knee: 0.6083, l_ankle_pitch: 0.4321, l_ankle_roll: 0.0644, r_hip_yaw: -0.0145, r_hip_roll: -0.0306, r_hip_pitch: 0.6482, r_knee: 0.7044, r_ankle_pitch: 0.1742,
    r_ankle_roll: -0.0313}
- beat: 9
  pose: {head_pan: -0.0068, head_tilt: 0.0513, l_shoulder_pitch: 1.6314, l_shoulder_roll: 1.0394, l_elbow: 0.814, r_shoulder_pitch: -0.0699, r_shoulder_roll: -0.429, r_elbow: 1.3694, l_hip_yaw: -0.0204,
    l_hip_roll: -0.165, l_hip_pitch: 0.2988, l_knee: 0.5858, l_ankle_pitch: 0.4148, l_ankle_roll: 0.0773, r_hip_yaw: -0.0083, r_hip_roll: -0.0711, r_hip_pitch: 0.6786, r_knee: 0.7274, r_ankle_pitch: 0.1751,
    r_ankle_roll: -0.0173}
- beat: 9.125
  pose: {head_pan: -0.0232, head_tilt: 0.0363, l_shoulder_pitch: 1.4857, l_shoulder_roll: 0.9113, l_elbow: 0.7249, r_shoulder_pitch: -0.0351, r_shoulder_roll: -0.3941, r_elbow: 1.2649, l_hip_yaw: -0.0256,
    l_hip_roll: -0.1923, l_hip_pitch: 0.2889, l_knee: 0.573, l_ankle_pitch: 0.406, l_ankle_roll: 0.0868, r_hip_yaw: -0.0142, r_hip_roll: -0.0993, r_hip_pitch: 0.6871, r_knee: 0.7527, r_ankle_pitch: 0.1859,
    r_ankle_roll: -0.0068}
- beat: 9.25
  pose: {head_pan: -0.034, head_tilt: 0.0073, l_shoulder_pitch: 1.3351, l_shoulder_roll: 0.7638, l_elbow: 0.7352, r_shoulder_pitch: 0.0264, r_shoulder_roll: -0.3547, r_elbow: 1.1409, l_hip_yaw: -0.0207,
    l_hip_roll: -0.2101, l_hip_pitch: 0.266, l_knee: 0.5685, l_ankle_pitch: 0.4079, l_ankle_roll: 0.094, r_hip_yaw: -0.0108, r_hip_roll: -0.1177, r_hip_pitch: 0.6802, r_knee: 0.7761, r_ankle_pitch: 0.1997,
    r_ankle_roll: 0.0011}
- beat: 9.375
  pose: {head_pan: -0.0371, head_tilt: -0.011, l_shoulder_pitch: 1.184, l_shoulder_roll: 0.6165, l_elbow: 0.8376, r_shoulder_pitch: 0.1112, r_shoulder_roll: -0.3194, r_elbow: 1.0511, l_hip_yaw: 0.0037,
    l_hip_roll: -0.2187, l_hip_pitch: 0.2439, l_knee: 0.5706, l_ankle_pitch: 0.4165, l_ankle_roll: 0.099, r_hip_yaw: 0.0121, r_hip_roll: -0.1264, r_hip_pitch: 0.6708, r_knee: 0.787, r_ankle_pitch: 0.2045,
    r_ankle_roll: 0.0064}
- beat: 9.5
  pose: {head_pan: -0.0386, head_tilt: -0.0057, l_shoulder_pitch: 1.0338, l_shoulder_roll: 0.4924, l_elbow: 0.9811, r_shoulder_pitch: 0.1905, r_shoulder_roll: -0.3166, r_elbow: 1.0619, l_hip_yaw: 0.0351,
    l_hip_roll: -0.2179, l_hip_pitch: 0.2308, l_knee: 0.5763, l_ankle_pitch: 0.4265, l_ankle_roll: 0.1014, r_hip_yaw: 0.0426, r_hip_roll: -0.1257, r_hip_pitch: 0.6641, r_knee: 0.7842, r_ankle_pitch: 0.1997,
    r_ankle_roll: 0.0088}
- beat: 9.625
  pose: {head_pan: -0.0394, head_tilt: 0.0052, l_shoulder_pitch: 0.8944, l_shoulder_roll: 0.4465, l_elbow: 1.1315, r_shoulder_pitch: 0.2747, r_shoulder_roll: -0.3768, r_elbow: 1.1689, l_hip_yaw: 0.0615,
    l_hip_roll: -0.2106, l_hip_pitch: 0.214, l_knee: 0.5833, l_ankle_pitch: 0.4389, l_ankle_roll: 0.1014, r_hip_yaw: 0.068, r_hip_roll: -0.1182, r_hip_pitch: 0.6513, r_knee: 0.7816, r_ankle_pitch: 0.199,
    r_ankle_roll: 0.0087}
- beat: 9.75
  pose: {head_pan: -0.0404, head_tilt: -0.0022, l_shoulder_pitch: 0.8064, l_shoulder_roll: 0.4935, l_elbow: 1.2822, r_shoulder_pitch: 0.3912, r_shoulder_roll: -0.4663, r_elbow: 1.312, l_hip_yaw: 0.0857,
    l_hip_roll: -0.1972, l_hip_pitch: 0.179, l_knee: 0.592, l_ankle_pitch: 0.4584, l_ankle_roll: 0.0983, r_hip_yaw: 0.0899, r_hip_roll: -0.1044, r_hip_pitch: 0.623, r_knee: 0.7892, r_ankle_pitch: 0.211,
    r_ankle_roll: 0.0054}
- beat: 9.875
  pose: {head_pan: -0.0436, head_tilt: -0.033, l_shoulder_pitch: 0.8204, l_shoulder_roll: 0.569, l_elbow: 1.4276, r_shoulder_pitch: 0.5335, r_shoulder_roll: -0.5379, r_elbow: 1.4569, l_hip_yaw: 0.1062,
    l_hip_roll: -0.1783, l_hip_pitch: 0.1235, l_knee: 0.6024, l_ankle_pitch: 0.4852, l_ankle_roll: 0.0929, r_hip_yaw: 0.1068, r_hip_roll: -0.0849, r_hip_pitch: 0.5775, r_knee: 0.8087, r_ankle_pitch: 0.2374,
    r_ankle_roll: -0.0006}
- beat: 10
  pose: {head_pan: -0.0457, head_tilt: -0.0732, l_shoulder_pitch: 0.9313, l_shoulder_roll: 0.5897, l_elbow: 1.5387, r_shoulder_pitch: 0.6837, r_shoulder_roll: -0.569, r_elbow: 1.568, l_hip_yaw: 0.1176,
    l_hip_roll: -0.1623, l_hip_pitch: 0.0547, l_knee: 0.6112, l_ankle_pitch: 0.5141, l_ankle_roll: 0.0886, r_hip_yaw: 0.1136, r_hip_roll: -0.0681, r_hip_pitch: 0.5224, r_knee: 0.8405, r_ankle_pitch: 0.2762,
    r_ankle_roll: -0.0058}
- beat: 10.125
  pose: {head_pan: -0.0451, head_tilt: -0.0995, l_shoulder_pitch: 1.0766, l_shoulder_roll: 0.5392, l_elbow: 1.5534, r_shoulder_pitch: 0.8347, r_shoulder_roll: -0.5478, r_elbow: 1.5827, l_hip_yaw: 0.1212,
    l_hip_roll: -0.1537, l_hip_pitch: -0.0123, l_knee: 0.6167, l_ankle_pitch: 0.5389, l_ankle_roll: 0.0869, r_hip_yaw: 0.1126, r_hip_roll: -0.059, r_hip_pitch: 0.4701, r_knee: 0.8763, r_ankle_pitch: 0.3171,
    r_ankle_roll: -0.0083}
- beat: 10.25
  pose: {head_pan: -0.0453, head_tilt: -0.0958, l_shoulder_pitch: 1.2273, l_shoulder_roll: 0.449, l_elbow: 1.4658, r_shoulder_pitch: 0.9858, r_shoulder_roll: -0.4888, r_elbow: 1.4951, l_hip_yaw: 0.12, l_hip_roll: -0.1457,
    l_hip_pitch: -0.0573, l_knee: 0.6221, l_ankle_pitch: 0.5557, l_ankle_roll: 0.0854, r_hip_yaw: 0.1081, r_hip_roll: -0.0505, r_hip_pitch: 0.4314, r_knee: 0.8974, r_ankle_pitch: 0.3435, r_ankle_roll: -0.0105}
- beat: 10.375
  pose: {head_pan: -0.0475, head_tilt: -0.0696, l_shoulder_pitch: 1.3783, l_shoulder_roll: 0.3684, l_elbow: 1.3268, r_shoulder_pitch: 1.1369, r_shoulder_roll: -0.4441, r_elbow: 1.3561, l_hip_yaw: 0.1117,
    l_hip_roll: -0.1352, l_hip_pitch: -0.0706, l_knee: 0.6288, l_ankle_pitch: 0.5626, l_ankle_roll: 0.0828, r_hip_yaw: 0.0985, r_hip_roll: -0.0395, r_hip_pitch: 0.411, r_knee: 0.8963, r_ankle_pitch: 0.3496,
    r_ankle_roll: -0.0138}
- beat: 10.5
  pose: {head_pan: -0.0487, head_tilt: -0.0502, l_shoulder_pitch: 1.5293, l_shoulder_roll: 0.339, l_elbow: 1.1803, r_shoulder_pitch: 1.2879, r_shoulder_roll: -0.4496, r_elbow: 1.2096, l_hip_yaw: 0.0927,
    l_hip_roll: -0.1295, l_hip_pitch: -0.0638, l_knee: 0.6339, l_ankle_pitch: 0.5615, l_ankle_roll: 0.0816, r_hip_yaw: 0.0795, r_hip_roll: -0.0331, r_hip_pitch: 0.4034, r_knee: 0.8861, r_ankle_pitch: 0.3475,
    r_ankle_roll: -0.0157}
- beat: 10.625
  pose: {head_pan: -0.0471, head_tilt: -0.0439, l_shoulder_pitch: 1.6789, l_shoulder_roll: 0.3646, l_elbow: 1.0623, r_shoulder_pitch: 1.4388, r_shoulder_roll: -0.4949, r_elbow: 1.0916, l_hip_yaw: 0.0718,
    l_hip_roll: -0.1316, l_hip_pitch: -0.0478, l_knee: 0.6345, l_ankle_pitch: 0.5552, l_ankle_roll: 0.0825, r_hip_yaw: 0.0595, r_hip_roll: -0.0347, r_hip_pitch: 0.4071, r_knee: 0.877, r_ankle_pitch: 0.3437,
    r_ankle_roll: -0.0152}
- beat: 10.75
  pose: {head_pan: -0.0438, head_tilt: -0.0322, l_shoulder_pitch: 1.8166, l_shoulder_roll: 0.4497, l_elbow: 1.0277, r_shoulder_pitch: 1.5865, r_shoulder_roll: -0.5795, r_elbow: 1.057, l_hip_yaw: 0.0609,
    l_hip_roll: -0.1333, l_hip_pitch: -0.0168, l_knee: 0.6318, l_ankle_pitch: 0.5447, l_ankle_roll: 0.0827, r_hip_yaw: 0.0508, r_hip_roll: -0.0363, r_hip_pitch: 0.4282, r_knee: 0.8611, r_ankle_pitch: 0.3299,
    r_ankle_roll: -0.0149}
- beat: 10.875
  pose: {head_pan: -0.0363, head_tilt: -0.0057, l_shoulder_pitch: 1.9144, l_shoulder_roll: 0.5807, l_elbow: 1.1005, r_shoulder_pitch: 1.7132, r_shoulder_roll: -0.7038, r_elbow: 1.1298, l_hip_yaw: 0.0588,
    l_hip_roll: -0.1293, l_hip_pitch: 0.0304, l_knee: 0.6288, l_ankle_pitch: 0.5316, l_ankle_roll: 0.0805, r_hip_yaw: 0.0523, r_hip_roll: -0.0322, r_hip_pitch: 0.4633, r_knee: 0.8336, r_ankle_pitch: 0.3039,
    r_ankle_roll: -0.0168}
- beat: 11
  pose: {head_pan: -0.0199, head_tilt: 0.034, l_shoulder_pitch: 1.9337, l_shoulder_roll: 0.7267, l_elbow: 1.2362, r_shoulder_pitch: 1.7647, r_shoulder_roll: -0.8471, r_elbow: 1.2656, l_hip_yaw: 0.0529,
    l_hip_roll: -0.1197, l_hip_pitch: 0.0852, l_knee: 0.6291, l_ankle_pitch: 0.5175, l_ankle_roll: 0.0763, r_hip_yaw: 0.0504, r_hip_roll: -0.0226, r_hip_pitch: 0.4993, r_knee: 0.7982, r_ankle_pitch: 0.2728,
    r_ankle_roll: -0.0209}
- beat: 11.125
  pose: {head_pan: 0.0013, head_tilt: 0.0828, l_shoulder_pitch: 1.8684, l_shoulder_roll: 0.8537, l_elbow: 1.3747, r_shoulder_pitch: 1.7062, r_shoulder_roll: -0.9694, r_elbow: 1.4052, l_hip_yaw: 0.0348,
    l_hip_roll: -0.1078, l_hip_pitch: 0.1429, l_knee: 0.6334, l_ankle_pitch: 0.5018, l_ankle_roll: 0.0713, r_hip_yaw: 0.0359, r_hip_roll: -0.0107, r_hip_pitch: 0.53, r_knee: 0.7601, r_ankle_pitch: 0.2415,
    r_ankle_roll: -0.0259}
- beat: 11.25
  pose: {head_pan: 0.0188, head_tilt: 0.1318, l_shoulder_pitch: 1.7457, l_shoulder_roll: 0.9116, l_elbow: 1.4656, r_shoulder_pitch: 1.5789, r_shoulder_roll: -1.016, r_elbow: 1.5007, l_hip_yaw: 0.0103, l_hip_roll: -0.0964,
    l_hip_pitch: 0.2015, l_knee: 0.641, l_ankle_pitch: 0.4843, l_ankle_roll: 0.0666, r_hip_yaw: 0.0147, r_hip_roll: 0.0006, r_hip_pitch: 0.5574, r_knee: 0.7224, r_ankle_pitch: 0.2096, r_ankle_roll: -0.0306}
- beat: 11.375
  pose: {head_pan: 0.025, head_tilt: 0.1634, l_shoulder_pitch: 1.5993, l_shoulder_roll: 0.8646, l_elbow: 1.4555, r_shoulder_pitch: 1.4305, r_shoulder_roll: -0.9562, r_elbow: 1.4992, l_hip_yaw: -0.0072,
    l_hip_roll: -0.0851, l_hip_pitch: 0.2532, l_knee: 0.6528, l_ankle_pitch: 0.4695, l_ankle_roll: 0.0624, r_hip_yaw: -0.0004, r_hip_roll: 0.0118, r_hip_pitch: 0.5796, r_knee: 0.6878, r_ankle_pitch: 0.1777,
    r_ankle_roll: -0.0348}
- beat: 11.5
  pose: {head_pan: 0.0199, head_tilt: 0.1591, l_shoulder_pitch: 1.4486, l_shoulder_roll: 0.739, l_elbow: 1.346, r_shoulder_pitch: 1.2796, r_shoulder_roll: -0.825, r_elbow: 1.3979, l_hip_yaw: -0.0122, l_hip_roll: -0.0713,
    l_hip_pitch: 0.2916, l_knee: 0.6697, l_ankle_pitch: 0.4621, l_ankle_roll: 0.0575, r_hip_yaw: -0.004, r_hip_roll: 0.0256, r_hip_pitch: 0.5926, r_knee: 0.6579, r_ankle_pitch: 0.1492, r_ankle_roll: -0.0397}
- beat: 11.625
  pose: {head_pan: 0.0168, head_tilt: 0.1343, l_shoulder_pitch: 1.2975, l_shoulder_roll: 0.5943, l_elbow: 1.2076, r_shoulder_pitch: 1.1285, r_shoulder_roll: -0.6775, r_elbow: 1.2766, l_hip_yaw: -0.0136,
    l_hip_roll: -0.0525, l_hip_pitch: 0.329, l_knee: 0.6911, l_ankle_pitch: 0.4592, l_ankle_roll: 0.051, r_hip_yaw: -0.0042, r_hip_roll: 0.0442, r_hip_pitch: 0.6029, r_knee: 0.6275, r_ankle_pitch: 0.1218,
    r_ankle_roll: -0.0462}
- beat: 11.75
  pose: {head_pan: 0.0225, head_tilt: 0.1069, l_shoulder_pitch: 1.1464, l_shoulder_roll: 0.4628, l_elbow: 1.0959, r_shoulder_pitch: 0.9774, r_shoulder_roll: -0.5385, r_elbow: 1.213, l_hip_yaw: -0.0161,
    l_hip_roll: -0.0362, l_hip_pitch: 0.3711, l_knee: 0.7092, l_ankle_pitch: 0.4545, l_ankle_roll: 0.0452, r_hip_yaw: -0.0048, r_hip_roll: 0.0603, r_hip_pitch: 0.6196, r_knee: 0.598, r_ankle_pitch: 0.0949,
    r_ankle_roll: -0.052}
- beat: 11.875
  pose: {head_pan: 0.0268, head_tilt: 0.0794, l_shoulder_pitch: 0.9954, l_shoulder_roll: 0.377, l_elbow: 1.0662, r_shoulder_pitch: 0.8265, r_shoulder_roll: -0.4444, r_elbow: 1.253, l_hip_yaw: -0.0168, l_hip_roll: -0.0368,
    l_hip_pitch: 0.4046, l_knee: 0.711, l_ankle_pitch: 0.4446, l_ankle_roll: 0.0452, r_hip_yaw: -0.0034, r_hip_roll: 0.0593, r_hip_pitch: 0.6435, r_knee: 0.5813, r_ankle_pitch: 0.0761, r_ankle_roll: -0.0519}
- beat: 12
  pose: {head_pan: 0.0069, head_tilt: 0.0599, l_shoulder_pitch: 0.8443, l_shoulder_roll: 0.3581, l_elbow: 1.14, r_shoulder_pitch: 0.6786, r_shoulder_roll: -0.4507, r_elbow: 1.3738, l_hip_yaw: -0.0117, l_hip_roll: -0.0567,
    l_hip_pitch: 0.4186, l_knee: 0.6946, l_ankle_pitch: 0.4325, l_ankle_roll: 0.0523, r_hip_yaw: 0.0034, r_hip_roll: 0.0391, r_hip_pitch: 0.6687, r_knee: 0.5817, r_ankle_pitch: 0.0693, r_ankle_roll: -0.0447}
- beat: 12.125
  pose: {head_pan: -0.0388, head_tilt: 0.0501, l_shoulder_pitch: 0.6932, l_shoulder_roll: 0.3748, l_elbow: 1.2452, r_shoulder_pitch: 0.5548, r_shoulder_roll: -0.5168, r_elbow: 1.5006, l_hip_yaw: -0.0037,
    l_hip_roll: -0.0788, l_hip_pitch: 0.4244, l_knee: 0.6757, l_ankle_pitch: 0.4227, l_ankle_roll: 0.0605, r_hip_yaw: 0.0128, r_hip_roll: 0.0167, r_hip_pitch: 0.6903, r_knee: 0.5864, r_ankle_pitch: 0.067,
    r_ankle_roll: -0.0363}
- beat: 12.25
  pose: {head_pan: -0.0836, head_tilt: 0.043, l_shoulder_pitch: 0.5422, l_shoulder_roll: 0.3988, l_elbow: 1.3411, r_shoulder_pitch: 0.4989, r_shoulder_roll: -0.5467, r_elbow: 1.5683, l_hip_yaw: 0.0021,
    l_hip_roll: -0.0914, l_hip_pitch: 0.4321, l_knee: 0.6645, l_ankle_pitch: 0.4165, l_ankle_roll: 0.065, r_hip_yaw: 0.0198, r_hip_roll: 0.0036, r_hip_pitch: 0.7063, r_knee: 0.5866, r_ankle_pitch: 0.0635,
    r_ankle_roll: -0.0317}
- beat: 12.375
  pose: {head_pan: -0.0947, head_tilt: 0.0417, l_shoulder_pitch: 0.3921, l_shoulder_roll: 0.4135, l_elbow: 1.4456, r_shoulder_pitch: 0.5156, r_shoulder_roll: -0.5106, r_elbow: 1.5324, l_hip_yaw: -0.0015,
    l_hip_roll: -0.0942, l_hip_pitch: 0.4419, l_knee: 0.6596, l_ankle_pitch: 0.4115, l_ankle_roll: 0.0655, r_hip_yaw: 0.0171, r_hip_roll: 0.0005, r_hip_pitch: 0.7163, r_knee: 0.584, r_ankle_pitch: 0.0605,
    r_ankle_roll: -0.031}
- beat: 12.5
  pose: {head_pan: -0.0633, head_tilt: 0.0469, l_shoulder_pitch: 0.2545, l_shoulder_roll: 0.3923, l_elbow: 1.5773, r_shoulder_pitch: 0.5134, r_shoulder_roll: -0.4841, r_elbow: 1.4145, l_hip_yaw: -0.027,
    l_hip_roll: -0.0907, l_hip_pitch: 0.4488, l_knee: 0.6535, l_ankle_pitch: 0.4038, l_ankle_roll: 0.0646, r_hip_yaw: -0.008, r_hip_roll: 0.0036, r_hip_pitch: 0.7186, r_knee: 0.5864, r_ankle_pitch: 0.0662,
    r_ankle_roll: -0.0316}
- beat: 12.625
  pose: {head_pan: -0.0333, head_tilt: 0.049, l_shoulder_pitch: 0.1744, l_shoulder_roll: 0.321, l_elbow: 1.707, r_shoulder_pitch: 0.4303, r_shoulder_roll: -0.5268, r_elbow: 1.2988, l_hip_yaw: -0.0703, l_hip_roll: -0.0761,
    l_hip_pitch: 0.4585, l_knee: 0.6513, l_ankle_pitch: 0.3957, l_ankle_roll: 0.0613, r_hip_yaw: -0.0511, r_hip_roll: 0.0174, r_hip_pitch: 0.7139, r_knee: 0.5872, r_ankle_pitch: 0.0758, r_ankle_roll: -0.0341}
- beat: 12.75
  pose: {head_pan: -0.0349, head_tilt: 0.0531, l_shoulder_pitch: 0.1992, l_shoulder_roll: 0.2303, l_elbow: 1.7812, r_shoulder_pitch: 0.2976, r_shoulder_roll: -0.5937, r_elbow: 1.2593, l_hip_yaw: -0.1081,
    l_hip_roll: -0.0495, l_hip_pitch: 0.4804, l_knee: 0.6617, l_ankle_pitch: 0.3918, l_ankle_roll: 0.0544, r_hip_yaw: -0.0884, r_hip_roll: 0.0429, r_hip_pitch: 0.7095, r_knee: 0.5746, r_ankle_pitch: 0.0755,
    r_ankle_roll: -0.0401}
- beat: 12.875
  pose: {head_pan: -0.0508, head_tilt: 0.0653, l_shoulder_pitch: 0.3132, l_shoulder_roll: 0.1804, l_elbow: 1.7525, r_shoulder_pitch: 0.1638, r_shoulder_roll: -0.615, r_elbow: 1.3282, l_hip_yaw: -0.1209,
    l_hip_roll: -0.0292, l_hip_pitch: 0.5064, l_knee: 0.6751, l_ankle_pitch: 0.3904, l_ankle_roll: 0.0482, r_hip_yaw: -0.1002, r_hip_roll: 0.0628, r_hip_pitch: 0.7139, r_knee: 0.5563, r_ankle_pitch: 0.0645,
    r_ankle_roll: -0.046}
- beat: 13
  pose: {head_pan: -0.0449, head_tilt: 0.0748, l_shoulder_pitch: 0.4565, l_shoulder_roll: 0.2226, l_elbow: 1.6341, r_shoulder_pitch: 0.0952, r_shoulder_roll: -0.56, r_elbow: 1.4628, l_hip_yaw: -0.1111,
    l_hip_roll: -0.0342, l_hip_pitch: 0.5176, l_knee: 0.6735, l_ankle_pitch: 0.3863, l_ankle_roll: 0.048, r_hip_yaw: -0.0895, r_hip_roll: 0.058, r_hip_pitch: 0.727, r_knee: 0.5509, r_ankle_pitch: 0.0545,
    r_ankle_roll: -0.0467}
- beat: 13.125
  pose: {head_pan: -0.0227, head_tilt: 0.0758, l_shoulder_pitch: 0.5769, l_shoulder_roll: 0.3286, l_elbow: 1.4883, r_shoulder_pitch: 0.1357, r_shoulder_roll: -0.4513, r_elbow: 1.5985, l_hip_yaw: -0.0924,
    l_hip_roll: -0.0514, l_hip_pitch: 0.5145, l_knee: 0.6645, l_ankle_pitch: 0.3822, l_ankle_roll: 0.0501, r_hip_yaw: -0.0705, r_hip_roll: 0.0414, r_hip_pitch: 0.7383, r_knee: 0.5555, r_ankle_pitch: 0.0492,
    r_ankle_roll: -0.0452}
- beat: 13.25
  pose: {head_pan: -0.0047, head_tilt: 0.0764, l_shoulder_pitch: 0.618, l_shoulder_roll: 0.4322, l_elbow: 1.3393, r_shoulder_pitch: 0.2537, r_shoulder_roll: -0.3342, r_elbow: 1.6839, l_hip_yaw: -0.0705,
    l_hip_roll: -0.0676, l_hip_pitch: 0.5029, l_knee: 0.6576, l_ankle_pitch: 0.3825, l_ankle_roll: 0.052, r_hip_yaw: -0.0488, r_hip_roll: 0.0258, r_hip_pitch: 0.7426, r_knee: 0.5629, r_ankle_pitch: 0.0477,
    r_ankle_roll: -0.0439}
- beat: 13.375
  pose: {head_pan: -0.0002, head_tilt: 0.082, l_shoulder_pitch: 0.55, l_shoulder_roll: 0.4641, l_elbow: 1.2036, r_shoulder_pitch: 0.3871, r_shoulder_roll: -0.2788, r_elbow: 1.6681, l_hip_yaw: -0.0566, l_hip_roll: -0.0775,
    l_hip_pitch: 0.4873, l_knee: 0.6538, l_ankle_pitch: 0.3861, l_ankle_roll: 0.0538, r_hip_yaw: -0.0357, r_hip_roll: 0.0164, r_hip_pitch: 0.7384, r_knee: 0.5714, r_ankle_pitch: 0.0519, r_ankle_roll: -0.0423}
- beat: 13.5
  pose: {head_pan: -0.0029, head_tilt: 0.0873, l_shoulder_pitch: 0.4144, l_shoulder_roll: 0.3923, l_elbow: 1.1354, r_shoulder_pitch: 0.4845, r_shoulder_roll: -0.3403, r_elbow: 1.5568, l_hip_yaw: -0.0681,
    l_hip_roll: -0.0819, l_hip_pitch: 0.4662, l_knee: 0.648, l_ankle_pitch: 0.388, l_ankle_roll: 0.0572, r_hip_yaw: -0.0485, r_hip_roll: 0.0118, r_hip_pitch: 0.7244, r_knee: 0.5871, r_ankle_pitch: 0.0684,
    r_ankle_roll: -0.0386}
- beat: 13.625
  pose: {head_pan: -0.0001, head_tilt: 0.0839, l_shoulder_pitch: 0.2651, l_shoulder_roll: 0.2697, l_elbow: 1.1762, r_shoulder_pitch: 0.5274, r_shoulder_roll: -0.4648, r_elbow: 1.429, l_hip_yaw: -0.0948,
    l_hip_roll: -0.0899, l_hip_pitch: 0.4347, l_knee: 0.6361, l_ankle_pitch: 0.3884, l_ankle_roll: 0.0635, r_hip_yaw: -0.0772, r_hip_roll: 0.0033, r_hip_pitch: 0.7033, r_knee: 0.6143, r_ankle_pitch: 0.0973,
    r_ankle_roll: -0.0314}
- beat: 13.75
  pose: {head_pan: 0.0057, head_tilt: 0.0721, l_shoulder_pitch: 0.1149, l_shoulder_roll: 0.1498, l_elbow: 1.2968, r_shoulder_pitch: 0.503, r_shoulder_roll: -0.583, r_elbow: 1.3518, l_hip_yaw: -0.1109, l_hip_roll: -0.1009,
    l_hip_pitch: 0.3992, l_knee: 0.6247, l_ankle_pitch: 0.3927, l_ankle_roll: 0.0711, r_hip_yaw: -0.0952, r_hip_roll: -0.008, r_hip_pitch: 0.6823, r_knee: 0.6422, r_ankle_pitch: 0.1263, r_ankle_roll: -0.0232}
- beat: 13.875
  pose: {head_pan: 0.0062, head_tilt: 0.0616, l_shoulder_pitch: -0.0284, l_shoulder_roll: 0.0872, l_elbow: 1.4443, r_shoulder_pitch: 0.4051, r_shoulder_roll: -0.6276, r_elbow: 1.3736, l_hip_yaw: -0.1008,
    l_hip_roll: -0.1066, l_hip_pitch: 0.3734, l_knee: 0.6209, l_ankle_pitch: 0.403, l_ankle_roll: 0.0751, r_hip_yaw: -0.0862, r_hip_roll: -0.0132, r_hip_pitch: 0.6689, r_knee: 0.6559, r_ankle_pitch: 0.1416,
    r_ankle_roll: -0.0194}
- beat: 14
  pose: {head_pan: -0.0032, head_tilt: 0.0602, l_shoulder_pitch: -0.1278, l_shoulder_roll: 0.125, l_elbow: 1.5949, r_shoulder_pitch: 0.2649, r_shoulder_roll: -0.5609, r_elbow: 1.4683, l_hip_yaw: -0.0758,
    l_hip_roll: -0.1046, l_hip_pitch: 0.3609, l_knee: 0.6227, l_ankle_pitch: 0.4145, l_ankle_roll: 0.0734, r_hip_yaw: -0.0613, r_hip_roll: -0.0103, r_hip_pitch: 0.6642, r_knee: 0.6563, r_ankle_pitch: 0.144,
    r_ankle_roll: -0.022}
- beat: 14.125
  pose: {head_pan: -0.0171, head_tilt: 0.0623, l_shoulder_pitch: -0.1329, l_shoulder_roll: 0.2198, l_elbow: 1.7418, r_shoulder_pitch: 0.126, r_shoulder_roll: -0.4586, r_elbow: 1.568, l_hip_yaw: -0.0507,
    l_hip_roll: -0.1068, l_hip_pitch: 0.3513, l_knee: 0.6216, l_ankle_pitch: 0.4219, l_ankle_roll: 0.0715, r_hip_yaw: -0.0362, r_hip_roll: -0.012, r_hip_pitch: 0.6653, r_knee: 0.6586, r_ankle_pitch: 0.1441,
    r_ankle_roll: -0.0243}
- beat: 14.25
  pose: {head_pan: -0.0285, head_tilt: 0.0675, l_shoulder_pitch: -0.0534, l_shoulder_roll: 0.3301, l_elbow: 1.8684, r_shoulder_pitch: 0.0286, r_shoulder_roll: -0.4151, r_elbow: 1.6547, l_hip_yaw: -0.0193,
    l_hip_roll: -0.1219, l_hip_pitch: 0.3371, l_knee: 0.6144, l_ankle_pitch: 0.426, l_ankle_roll: 0.0744, r_hip_yaw: -0.0051, r_hip_roll: -0.0273, r_hip_pitch: 0.6718, r_knee: 0.6693, r_ankle_pitch: 0.1451,
    r_ankle_roll: -0.0212}
- beat: 14.375
  pose: {head_pan: -0.0378, head_tilt: 0.0808, l_shoulder_pitch: 0.0251, l_shoulder_roll: 0.4443, l_elbow: 1.9364, r_shoulder_pitch: 0.0137, r_shoulder_roll: -0.4677, r_elbow: 1.7089, l_hip_yaw: 0.0281,
    l_hip_roll: -0.1508, l_hip_pitch: 0.3147, l_knee: 0.6022, l_ankle_pitch: 0.4303, l_ankle_roll: 0.0831, r_hip_yaw: 0.0416, r_hip_roll: -0.0573, r_hip_pitch: 0.6834, r_knee: 0.6888, r_ankle_pitch: 0.1469,
    r_ankle_roll: -0.0114}
- beat: 14.5
  pose: {head_pan: -0.0472, head_tilt: 0.1, l_shoulder_pitch: 0.0194, l_shoulder_roll: 0.5273, l_elbow: 1.9026, r_shoulder_pitch: 0.0564, r_shoulder_roll: -0.5383, r_elbow: 1.6982, l_hip_yaw: 0.0853, l_hip_roll: -0.1887,
    l_hip_pitch: 0.2845, l_knee: 0.5858, l_ankle_pitch: 0.4359, l_ankle_roll: 0.0948, r_hip_yaw: 0.0977, r_hip_roll: -0.0978, r_hip_pitch: 0.6978, r_knee: 0.7178, r_ankle_pitch: 0.1529, r_ankle_roll: 0.0031}
- beat: 14.625
  pose: {head_pan: -0.053, head_tilt: 0.1073, l_shoulder_pitch: -0.0205, l_shoulder_roll: 0.5406, l_elbow: 1.7921, r_shoulder_pitch: 0.0913, r_shoulder_roll: -0.5438, r_elbow: 1.634, l_hip_yaw: 0.1381,
    l_hip_roll: -0.2266, l_hip_pitch: 0.2535, l_knee: 0.5691, l_ankle_pitch: 0.4413, l_ankle_roll: 0.106, r_hip_yaw: 0.1493, r_hip_roll: -0.1393, r_hip_pitch: 0.712, r_knee: 0.7506, r_ankle_pitch: 0.1624,
    r_ankle_roll: 0.018}
- beat: 14.75
  pose: {head_pan: -0.0529, head_tilt: 0.0932, l_shoulder_pitch: -0.0087, l_shoulder_roll: 0.4883, l_elbow: 1.6486, r_shoulder_pitch: 0.1033, r_shoulder_roll: -0.4781, r_elbow: 1.5374, l_hip_yaw: 0.1766,
    l_hip_roll: -0.2559, l_hip_pitch: 0.2336, l_knee: 0.5572, l_ankle_pitch: 0.4442, l_ankle_roll: 0.1142, r_hip_yaw: 0.1869, r_hip_roll: -0.172, r_hip_pitch: 0.7251, r_knee: 0.7746, r_ankle_pitch: 0.168,
    r_ankle_roll: 0.0298}
- beat: 14.875
  pose: {head_pan: -0.0538, head_tilt: 0.0682, l_shoulder_pitch: 0.0786, l_shoulder_roll: 0.3944, l_elbow: 1.4981, r_shoulder_pitch: 0.1023, r_shoulder_roll: -0.3789, r_elbow: 1.4174, l_hip_yaw: 0.1933,
    l_hip_roll: -0.2704, l_hip_pitch: 0.2301, l_knee: 0.5526, l_ankle_pitch: 0.4434, l_ankle_roll: 0.1183, r_hip_yaw: 0.2034, r_hip_roll: -0.1885, r_hip_pitch: 0.7343, r_knee: 0.782, r_ankle_pitch: 0.1662,
    r_ankle_roll: 0.0358}
- beat: 15
  pose: {head_pan: -0.0623, head_tilt: 0.0529, l_shoulder_pitch: 0.1885, l_shoulder_roll: 0.2907, l_elbow: 1.3487, r_shoulder_pitch: 0.1255, r_shoulder_roll: -0.3171, r_elbow: 1.2876, l_hip_yaw: 0.1939,
    l_hip_roll: -0.2743, l_hip_pitch: 0.2369, l_knee: 0.553, l_ankle_pitch: 0.4401, l_ankle_roll: 0.1203, r_hip_yaw: 0.2043, r_hip_roll: -0.1927, r_hip_pitch: 0.7392, r_knee: 0.7774, r_ankle_pitch: 0.1598,
    r_ankle_roll: 0.0381}
- beat: 15.125
  pose: {head_pan: -0.069, head_tilt: 0.0517, l_shoulder_pitch: 0.2503, l_shoulder_roll: 0.2376, l_elbow: 1.2135, r_shoulder_pitch: 0.2024, r_shoulder_roll: -0.3445, r_elbow: 1.1967, l_hip_yaw: 0.1966,
    l_hip_roll: -0.2794, l_hip_pitch: 0.2446, l_knee: 0.5531, l_ankle_pitch: 0.4369, l_ankle_roll: 0.1234, r_hip_yaw: 0.2073, r_hip_roll: -0.1985, r_hip_pitch: 0.7451, r_knee: 0.7714, r_ankle_pitch: 0.1521,
    r_ankle_roll: 0.0419}
- beat: 15.25
  pose: {head_pan: -0.0689, head_tilt: 0.0524, l_shoulder_pitch: 0.2233, l_shoulder_roll: 0.2788, l_elbow: 1.1329, r_shoulder_pitch: 0.3249, r_shoulder_roll: -0.4512, r_elbow: 1.201, l_hip_yaw: 0.213, l_hip_roll: -0.2881,
    l_hip_pitch: 0.2443, l_knee: 0.5518, l_ankle_pitch: 0.4376, l_ankle_roll: 0.1271, r_hip_yaw: 0.2235, r_hip_roll: -0.2092, r_hip_pitch: 0.7512, r_knee: 0.7704, r_ankle_pitch: 0.1467, r_ankle_roll: 0.0475}
- beat: 15.375
  pose: {head_pan: -0.0645, head_tilt: 0.0382, l_shoulder_pitch: 0.1146, l_shoulder_roll: 0.3902, l_elbow: 1.1569, r_shoulder_pitch: 0.4696, r_shoulder_roll: -0.5862, r_elbow: 1.3028, l_hip_yaw: 0.2366,
    l_hip_roll: -0.2895, l_hip_pitch: 0.2303, l_knee: 0.5527, l_ankle_pitch: 0.4455, l_ankle_roll: 0.1274, r_hip_yaw: 0.2463, r_hip_roll: -0.2125, r_hip_pitch: 0.747, r_knee: 0.775, r_ankle_pitch: 0.1486,
    r_ankle_roll: 0.0498}
- beat: 15.5
  pose: {head_pan: -0.054, head_tilt: 0.0063, l_shoulder_pitch: -0.0292, l_shoulder_roll: 0.49, l_elbow: 1.2713, r_shoulder_pitch: 0.6199, r_shoulder_roll: -0.6841, r_elbow: 1.4454, l_hip_yaw: 0.2345, l_hip_roll: -0.2759,
    l_hip_pitch: 0.2034, l_knee: 0.5575, l_ankle_pitch: 0.4569, l_ankle_roll: 0.1229, r_hip_yaw: 0.2426, r_hip_roll: -0.1975, r_hip_pitch: 0.7219, r_knee: 0.7882, r_ankle_pitch: 0.1672, r_ankle_roll: 0.0441}
- beat: 15.625
  pose: {head_pan: -0.0374, head_tilt: -0.0417, l_shoulder_pitch: -0.1772, l_shoulder_roll: 0.5149, l_elbow: 1.4152, r_shoulder_pitch: 0.7686, r_shoulder_roll: -0.709, r_elbow: 1.5866, l_hip_yaw: 0.1822,
    l_hip_roll: -0.2548, l_hip_pitch: 0.1628, l_knee: 0.5656, l_ankle_pitch: 0.4689, l_ankle_roll: 0.117, r_hip_yaw: 0.1875, r_hip_roll: -0.1716, r_hip_pitch: 0.6709, r_knee: 0.8179, r_ankle_pitch: 0.2118,
    r_ankle_roll: 0.0335}
- beat: 15.75
  pose: {head_pan: -0.0276, head_tilt: -0.1116, l_shoulder_pitch: -0.3087, l_shoulder_roll: 0.454, l_elbow: 1.5557, r_shoulder_pitch: 0.9002, r_shoulder_roll: -0.7106, r_elbow: 1.6869, l_hip_yaw: 0.084,
    l_hip_roll: -0.2286, l_hip_pitch: 0.1077, l_knee: 0.5844, l_ankle_pitch: 0.4874, l_ankle_roll: 0.1107, r_hip_yaw: 0.0847, r_hip_roll: -0.1393, r_hip_pitch: 0.5874, r_knee: 0.8566, r_ankle_pitch: 0.2795,
    r_ankle_roll: 0.0212}
- beat: 15.875
  pose: {head_pan: -0.0371, head_tilt: -0.1936, l_shoulder_pitch: -0.3786, l_shoulder_roll: 0.34, l_elbow: 1.6597, r_shoulder_pitch: 0.9701, r_shoulder_roll: -0.7715, r_elbow: 1.6927, l_hip_yaw: -0.0247,
    l_hip_roll: -0.1893, l_hip_pitch: 0.051, l_knee: 0.6187, l_ankle_pitch: 0.5159, l_ankle_roll: 0.101, r_hip_yaw: -0.0297, r_hip_roll: -0.0962, r_hip_pitch: 0.48, r_knee: 0.8739, r_ankle_pitch: 0.3425,
    r_ankle_roll: 0.0076}
- beat: 16
  pose: {head_pan: -0.0546, head_tilt: -0.2503, l_shoulder_pitch: -0.3648, l_shoulder_roll: 0.2339, l_elbow: 1.6991, r_shoulder_pitch: 0.9562, r_shoulder_roll: -0.8634, r_elbow: 1.6283, l_hip_yaw: -0.0983,
    l_hip_roll: -0.1432, l_hip_pitch: 0.0177, l_knee: 0.651, l_ankle_pitch: 0.5397, l_ankle_roll: 0.0885, r_hip_yaw: -0.1071, r_hip_roll: -0.049, r_hip_pitch: 0.3929, r_knee: 0.8542, r_ankle_pitch: 0.3685,
    r_ankle_roll: -0.0061}
