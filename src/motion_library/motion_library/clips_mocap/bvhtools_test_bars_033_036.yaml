# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_033_036
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 33-36, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0613, head_tilt: -0.1224, l_shoulder_pitch: 0.4014, l_shoulder_roll: 0.1553, l_elbow: 0.8018, r_shoulder_pitch: 0.7393, r_shoulder_roll: -0.4948, r_elbow: 1.8293, l_hip_yaw: -0.0428,
    l_hip_roll: 0.1021, l_hip_pitch: 0.561, l_knee: 0.6598, l_ankle_pitch: 0.2253, l_ankle_roll: -0.0688, r_hip_yaw: -0.0569, r_hip_roll: -0.0086, r_hip_pitch: 0.4344, r_knee: 0.6432, r_ankle_pitch: 0.3347,
    r_ankle_roll: 0.0429}
- beat: 0.125
  pose: {head_pan: -0.0619, head_tilt: -0.1236, l_shoulder_pitch: 0.3983, l_shoulder_roll: 0.1534, l_elbow: 0.8005, r_shoulder_pitch: 0.7392, r_shoulder_roll: -0.4978, r_elbow: 1.8259, l_hip_yaw: -0.0572,
    l_hip_roll: 0.1057, l_hip_pitch: 0.5626, l_knee: 0.6592, l_ankle_pitch: 0.2227, l_ankle_roll: -0.0702, r_hip_yaw: -0.0713, r_hip_roll: -0.0054, r_hip_pitch: 0.4315, r_knee: 0.644, r_ankle_pitch: 0.3379,
    r_ankle_roll: 0.0418}
- beat: 0.25
  pose: {head_pan: -0.0632, head_tilt: -0.1249, l_shoulder_pitch: 0.3883, l_shoulder_roll: 0.1518, l_elbow: 0.7993, r_shoulder_pitch: 0.7409, r_shoulder_roll: -0.5007, r_elbow: 1.8221, l_hip_yaw: -0.079,
    l_hip_roll: 0.1125, l_hip_pitch: 0.5646, l_knee: 0.6595, l_ankle_pitch: 0.2197, l_ankle_roll: -0.0729, r_hip_yaw: -0.093, r_hip_roll: 0.0007, r_hip_pitch: 0.4255, r_knee: 0.6444, r_ankle_pitch: 0.343,
    r_ankle_roll: 0.0397}
- beat: 0.375
  pose: {head_pan: -0.0656, head_tilt: -0.1255, l_shoulder_pitch: 0.367, l_shoulder_roll: 0.1549, l_elbow: 0.7906, r_shoulder_pitch: 0.7494, r_shoulder_roll: -0.499, r_elbow: 1.8221, l_hip_yaw: -0.1068,
    l_hip_roll: 0.1251, l_hip_pitch: 0.5637, l_knee: 0.6649, l_ankle_pitch: 0.2205, l_ankle_roll: -0.078, r_hip_yaw: -0.1203, r_hip_roll: 0.012, r_hip_pitch: 0.4111, r_knee: 0.6433, r_ankle_pitch: 0.3506,
    r_ankle_roll: 0.0359}
- beat: 0.5
  pose: {head_pan: -0.0687, head_tilt: -0.1272, l_shoulder_pitch: 0.3478, l_shoulder_roll: 0.1575, l_elbow: 0.765, r_shoulder_pitch: 0.757, r_shoulder_roll: -0.4968, r_elbow: 1.8278, l_hip_yaw: -0.1389,
    l_hip_roll: 0.1391, l_hip_pitch: 0.5549, l_knee: 0.6764, l_ankle_pitch: 0.2274, l_ankle_roll: -0.0838, r_hip_yaw: -0.1511, r_hip_roll: 0.024, r_hip_pitch: 0.3845, r_knee: 0.6423, r_ankle_pitch: 0.3627,
    r_ankle_roll: 0.0319}
- beat: 0.625
  pose: {head_pan: -0.0711, head_tilt: -0.1278, l_shoulder_pitch: 0.3294, l_shoulder_roll: 0.1594, l_elbow: 0.7514, r_shoulder_pitch: 0.7566, r_shoulder_roll: -0.4876, r_elbow: 1.8299, l_hip_yaw: -0.165,
    l_hip_roll: 0.1494, l_hip_pitch: 0.5429, l_knee: 0.6892, l_ankle_pitch: 0.2371, l_ankle_roll: -0.0883, r_hip_yaw: -0.1757, r_hip_roll: 0.0324, r_hip_pitch: 0.3568, r_knee: 0.6415, r_ankle_pitch: 0.3746,
    r_ankle_roll: 0.0292}
- beat: 0.75
  pose: {head_pan: -0.0722, head_tilt: -0.1263, l_shoulder_pitch: 0.3181, l_shoulder_roll: 0.1616, l_elbow: 0.7428, r_shoulder_pitch: 0.7538, r_shoulder_roll: -0.4732, r_elbow: 1.8288, l_hip_yaw: -0.1784,
    l_hip_roll: 0.1541, l_hip_pitch: 0.5343, l_knee: 0.6973, l_ankle_pitch: 0.244, l_ankle_roll: -0.0905, r_hip_yaw: -0.188, r_hip_roll: 0.0361, r_hip_pitch: 0.3396, r_knee: 0.6413, r_ankle_pitch: 0.3818,
    r_ankle_roll: 0.0279}
- beat: 0.875
  pose: {head_pan: -0.0728, head_tilt: -0.1253, l_shoulder_pitch: 0.3154, l_shoulder_roll: 0.1629, l_elbow: 0.7356, r_shoulder_pitch: 0.7522, r_shoulder_roll: -0.4621, r_elbow: 1.8287, l_hip_yaw: -0.1832,
    l_hip_roll: 0.1556, l_hip_pitch: 0.5304, l_knee: 0.7007, l_ankle_pitch: 0.247, l_ankle_roll: -0.0914, r_hip_yaw: -0.1923, r_hip_roll: 0.0372, r_hip_pitch: 0.3325, r_knee: 0.6414, r_ankle_pitch: 0.3848,
    r_ankle_roll: 0.0275}
- beat: 1
  pose: {head_pan: -0.0732, head_tilt: -0.1251, l_shoulder_pitch: 0.3157, l_shoulder_roll: 0.1643, l_elbow: 0.7313, r_shoulder_pitch: 0.7519, r_shoulder_roll: -0.4546, r_elbow: 1.8283, l_hip_yaw: -0.1849,
    l_hip_roll: 0.1565, l_hip_pitch: 0.529, l_knee: 0.702, l_ankle_pitch: 0.2482, l_ankle_roll: -0.0918, r_hip_yaw: -0.1938, r_hip_roll: 0.0379, r_hip_pitch: 0.3299, r_knee: 0.6414, r_ankle_pitch: 0.3858,
    r_ankle_roll: 0.0271}
- beat: 1.125
  pose: {head_pan: -0.0736, head_tilt: -0.1252, l_shoulder_pitch: 0.3179, l_shoulder_roll: 0.1669, l_elbow: 0.7268, r_shoulder_pitch: 0.7528, r_shoulder_roll: -0.446, r_elbow: 1.8271, l_hip_yaw: -0.1857,
    l_hip_roll: 0.1575, l_hip_pitch: 0.5283, l_knee: 0.7028, l_ankle_pitch: 0.2488, l_ankle_roll: -0.0924, r_hip_yaw: -0.1946, r_hip_roll: 0.0387, r_hip_pitch: 0.3285, r_knee: 0.6412, r_ankle_pitch: 0.3862,
    r_ankle_roll: 0.0267}
- beat: 1.25
  pose: {head_pan: -0.0742, head_tilt: -0.1264, l_shoulder_pitch: 0.3257, l_shoulder_roll: 0.1742, l_elbow: 0.719, r_shoulder_pitch: 0.7592, r_shoulder_roll: -0.4303, r_elbow: 1.8241, l_hip_yaw: -0.1859,
    l_hip_roll: 0.159, l_hip_pitch: 0.5286, l_knee: 0.703, l_ankle_pitch: 0.2487, l_ankle_roll: -0.0933, r_hip_yaw: -0.1947, r_hip_roll: 0.0402, r_hip_pitch: 0.3285, r_knee: 0.6411, r_ankle_pitch: 0.386,
    r_ankle_roll: 0.0258}
- beat: 1.375
  pose: {head_pan: -0.0737, head_tilt: -0.13, l_shoulder_pitch: 0.3529, l_shoulder_roll: 0.1952, l_elbow: 0.7079, r_shoulder_pitch: 0.7923, r_shoulder_roll: -0.4053, r_elbow: 1.822, l_hip_yaw: -0.1842,
    l_hip_roll: 0.1579, l_hip_pitch: 0.5318, l_knee: 0.6981, l_ankle_pitch: 0.244, l_ankle_roll: -0.0937, r_hip_yaw: -0.1934, r_hip_roll: 0.0393, r_hip_pitch: 0.3355, r_knee: 0.6429, r_ankle_pitch: 0.3842,
    r_ankle_roll: 0.0252}
- beat: 1.5
  pose: {head_pan: -0.0688, head_tilt: -0.1366, l_shoulder_pitch: 0.4148, l_shoulder_roll: 0.2375, l_elbow: 0.7087, r_shoulder_pitch: 0.8759, r_shoulder_roll: -0.3741, r_elbow: 1.8272, l_hip_yaw: -0.1804,
    l_hip_roll: 0.1467, l_hip_pitch: 0.5379, l_knee: 0.6819, l_ankle_pitch: 0.2305, l_ankle_roll: -0.0913, r_hip_yaw: -0.1906, r_hip_roll: 0.0288, r_hip_pitch: 0.3551, r_knee: 0.6507, r_ankle_pitch: 0.3813,
    r_ankle_roll: 0.027}
- beat: 1.625
  pose: {head_pan: -0.0613, head_tilt: -0.1438, l_shoulder_pitch: 0.4979, l_shoulder_roll: 0.3029, l_elbow: 0.7416, r_shoulder_pitch: 0.9829, r_shoulder_roll: -0.3345, r_elbow: 1.8364, l_hip_yaw: -0.1732,
    l_hip_roll: 0.1313, l_hip_pitch: 0.5438, l_knee: 0.6621, l_ankle_pitch: 0.215, l_ankle_roll: -0.0878, r_hip_yaw: -0.1845, r_hip_roll: 0.0144, r_hip_pitch: 0.3791, r_knee: 0.6615, r_ankle_pitch: 0.3782,
    r_ankle_roll: 0.0296}
- beat: 1.75
  pose: {head_pan: -0.054, head_tilt: -0.1516, l_shoulder_pitch: 0.5831, l_shoulder_roll: 0.3735, l_elbow: 0.7831, r_shoulder_pitch: 1.0814, r_shoulder_roll: -0.3044, r_elbow: 1.8614, l_hip_yaw: -0.1639,
    l_hip_roll: 0.1204, l_hip_pitch: 0.5499, l_knee: 0.6472, l_ankle_pitch: 0.2031, l_ankle_roll: -0.0857, r_hip_yaw: -0.1762, r_hip_roll: 0.0045, r_hip_pitch: 0.4001, r_knee: 0.6693, r_ankle_pitch: 0.3742,
    r_ankle_roll: 0.0309}
- beat: 1.875
  pose: {head_pan: -0.0487, head_tilt: -0.1587, l_shoulder_pitch: 0.6426, l_shoulder_roll: 0.4227, l_elbow: 0.8141, r_shoulder_pitch: 1.1506, r_shoulder_roll: -0.2891, r_elbow: 1.8871, l_hip_yaw: -0.1556,
    l_hip_roll: 0.114, l_hip_pitch: 0.5552, l_knee: 0.6378, l_ankle_pitch: 0.1956, l_ankle_roll: -0.0844, r_hip_yaw: -0.1687, r_hip_roll: -0.0013, r_hip_pitch: 0.4153, r_knee: 0.6735, r_ankle_pitch: 0.3704,
    r_ankle_roll: 0.0316}
- beat: 2
  pose: {head_pan: -0.0455, head_tilt: -0.164, l_shoulder_pitch: 0.6773, l_shoulder_roll: 0.4524, l_elbow: 0.8352, r_shoulder_pitch: 1.194, r_shoulder_roll: -0.2819, r_elbow: 1.9056, l_hip_yaw: -0.1493,
    l_hip_roll: 0.1101, l_hip_pitch: 0.5591, l_knee: 0.6322, l_ankle_pitch: 0.1911, l_ankle_roll: -0.0835, r_hip_yaw: -0.1628, r_hip_roll: -0.0046, r_hip_pitch: 0.4254, r_knee: 0.6755, r_ankle_pitch: 0.3674,
    r_ankle_roll: 0.0321}
- beat: 2.125
  pose: {head_pan: -0.0423, head_tilt: -0.1696, l_shoulder_pitch: 0.711, l_shoulder_roll: 0.482, l_elbow: 0.8575, r_shoulder_pitch: 1.2374, r_shoulder_roll: -0.2757, r_elbow: 1.9245, l_hip_yaw: -0.1423,
    l_hip_roll: 0.1064, l_hip_pitch: 0.5634, l_knee: 0.6267, l_ankle_pitch: 0.1867, l_ankle_roll: -0.0826, r_hip_yaw: -0.1564, r_hip_roll: -0.0079, r_hip_pitch: 0.4359, r_knee: 0.6773, r_ankle_pitch: 0.3641,
    r_ankle_roll: 0.0325}
- beat: 2.25
  pose: {head_pan: -0.0376, head_tilt: -0.1792, l_shoulder_pitch: 0.7634, l_shoulder_roll: 0.5311, l_elbow: 0.8967, r_shoulder_pitch: 1.307, r_shoulder_roll: -0.2679, r_elbow: 1.9539, l_hip_yaw: -0.1285,
    l_hip_roll: 0.1002, l_hip_pitch: 0.5718, l_knee: 0.6178, l_ankle_pitch: 0.1794, l_ankle_roll: -0.0809, r_hip_yaw: -0.1436, r_hip_roll: -0.0131, r_hip_pitch: 0.4547, r_knee: 0.6792, r_ankle_pitch: 0.3573,
    r_ankle_roll: 0.0334}
- beat: 2.375
  pose: {head_pan: -0.0323, head_tilt: -0.1915, l_shoulder_pitch: 0.8347, l_shoulder_roll: 0.6032, l_elbow: 0.9531, r_shoulder_pitch: 1.3923, r_shoulder_roll: -0.2615, r_elbow: 1.9825, l_hip_yaw: -0.1041,
    l_hip_roll: 0.0917, l_hip_pitch: 0.5869, l_knee: 0.6052, l_ankle_pitch: 0.1687, l_ankle_roll: -0.0784, r_hip_yaw: -0.121, r_hip_roll: -0.0202, r_hip_pitch: 0.4852, r_knee: 0.6798, r_ankle_pitch: 0.3444,
    r_ankle_roll: 0.0347}
- beat: 2.5
  pose: {head_pan: -0.0288, head_tilt: -0.1976, l_shoulder_pitch: 0.9071, l_shoulder_roll: 0.6674, l_elbow: 0.998, r_shoulder_pitch: 1.4546, r_shoulder_roll: -0.2624, r_elbow: 1.9924, l_hip_yaw: -0.0748,
    l_hip_roll: 0.0804, l_hip_pitch: 0.6072, l_knee: 0.5908, l_ankle_pitch: 0.1556, l_ankle_roll: -0.0745, r_hip_yaw: -0.0939, r_hip_roll: -0.03, r_hip_pitch: 0.523, r_knee: 0.6788, r_ankle_pitch: 0.3273,
    r_ankle_roll: 0.0375}
- beat: 2.625
  pose: {head_pan: -0.0269, head_tilt: -0.1987, l_shoulder_pitch: 0.9509, l_shoulder_roll: 0.6916, l_elbow: 1.0175, r_shoulder_pitch: 1.4863, r_shoulder_roll: -0.2678, r_elbow: 1.9893, l_hip_yaw: -0.0517,
    l_hip_roll: 0.0626, l_hip_pitch: 0.6256, l_knee: 0.5749, l_ankle_pitch: 0.1415, l_ankle_roll: -0.068, r_hip_yaw: -0.0729, r_hip_roll: -0.0466, r_hip_pitch: 0.5601, r_knee: 0.6811, r_ankle_pitch: 0.3131,
    r_ankle_roll: 0.0433}
- beat: 2.75
  pose: {head_pan: -0.0266, head_tilt: -0.1987, l_shoulder_pitch: 0.9662, l_shoulder_roll: 0.6948, l_elbow: 1.0226, r_shoulder_pitch: 1.5022, r_shoulder_roll: -0.2683, r_elbow: 1.984, l_hip_yaw: -0.037,
    l_hip_roll: 0.0469, l_hip_pitch: 0.6385, l_knee: 0.5626, l_ankle_pitch: 0.1308, l_ankle_roll: -0.0621, r_hip_yaw: -0.0598, r_hip_roll: -0.0617, r_hip_pitch: 0.5874, r_knee: 0.6842, r_ankle_pitch: 0.3038,
    r_ankle_roll: 0.0489}
- beat: 2.875
  pose: {head_pan: -0.0268, head_tilt: -0.198, l_shoulder_pitch: 0.9723, l_shoulder_roll: 0.6926, l_elbow: 1.0236, r_shoulder_pitch: 1.5104, r_shoulder_roll: -0.2658, r_elbow: 1.9814, l_hip_yaw: -0.0294,
    l_hip_roll: 0.0385, l_hip_pitch: 0.6461, l_knee: 0.556, l_ankle_pitch: 0.1248, l_ankle_roll: -0.059, r_hip_yaw: -0.053, r_hip_roll: -0.0698, r_hip_pitch: 0.6025, r_knee: 0.6857, r_ankle_pitch: 0.2984,
    r_ankle_roll: 0.0519}
- beat: 3
  pose: {head_pan: -0.0271, head_tilt: -0.1974, l_shoulder_pitch: 0.975, l_shoulder_roll: 0.6897, l_elbow: 1.0242, r_shoulder_pitch: 1.5145, r_shoulder_roll: -0.2632, r_elbow: 1.9802, l_hip_yaw: -0.0255,
    l_hip_roll: 0.0344, l_hip_pitch: 0.6502, l_knee: 0.5527, l_ankle_pitch: 0.1217, l_ankle_roll: -0.0575, r_hip_yaw: -0.0497, r_hip_roll: -0.0738, r_hip_pitch: 0.6103, r_knee: 0.6862, r_ankle_pitch: 0.2956,
    r_ankle_roll: 0.0534}
- beat: 3.125
  pose: {head_pan: -0.0274, head_tilt: -0.1967, l_shoulder_pitch: 0.977, l_shoulder_roll: 0.686, l_elbow: 1.025, r_shoulder_pitch: 1.5181, r_shoulder_roll: -0.2599, r_elbow: 1.979, l_hip_yaw: -0.022, l_hip_roll: 0.0308,
    l_hip_pitch: 0.654, l_knee: 0.5498, l_ankle_pitch: 0.1189, l_ankle_roll: -0.0561, r_hip_yaw: -0.0466, r_hip_roll: -0.0773, r_hip_pitch: 0.6174, r_knee: 0.6865, r_ankle_pitch: 0.2928, r_ankle_roll: 0.0547}
- beat: 3.25
  pose: {head_pan: -0.0277, head_tilt: -0.1953, l_shoulder_pitch: 0.9784, l_shoulder_roll: 0.6786, l_elbow: 1.0276, r_shoulder_pitch: 1.523, r_shoulder_roll: -0.2514, r_elbow: 1.9763, l_hip_yaw: -0.0166,
    l_hip_roll: 0.0267, l_hip_pitch: 0.6598, l_knee: 0.5463, l_ankle_pitch: 0.1152, l_ankle_roll: -0.0546, r_hip_yaw: -0.0417, r_hip_roll: -0.0812, r_hip_pitch: 0.6271, r_knee: 0.6861, r_ankle_pitch: 0.2884,
    r_ankle_roll: 0.0562}
- beat: 3.375
  pose: {head_pan: -0.0285, head_tilt: -0.1929, l_shoulder_pitch: 0.9801, l_shoulder_roll: 0.67, l_elbow: 1.0299, r_shoulder_pitch: 1.5291, r_shoulder_roll: -0.2341, r_elbow: 1.9707, l_hip_yaw: -0.0082,
    l_hip_roll: 0.0252, l_hip_pitch: 0.6684, l_knee: 0.5438, l_ankle_pitch: 0.1115, l_ankle_roll: -0.054, r_hip_yaw: -0.0341, r_hip_roll: -0.0825, r_hip_pitch: 0.6382, r_knee: 0.6825, r_ankle_pitch: 0.2811,
    r_ankle_roll: 0.0568}
- beat: 3.5
  pose: {head_pan: -0.0296, head_tilt: -0.1916, l_shoulder_pitch: 0.9891, l_shoulder_roll: 0.6653, l_elbow: 1.0229, r_shoulder_pitch: 1.5395, r_shoulder_roll: -0.2162, r_elbow: 1.966, l_hip_yaw: -0.0004,
    l_hip_roll: 0.0298, l_hip_pitch: 0.677, l_knee: 0.5445, l_ankle_pitch: 0.1096, l_ankle_roll: -0.0557, r_hip_yaw: -0.0269, r_hip_roll: -0.0776, r_hip_pitch: 0.645, r_knee: 0.6755, r_ankle_pitch: 0.2732,
    r_ankle_roll: 0.0549}
- beat: 3.625
  pose: {head_pan: -0.0299, head_tilt: -0.1915, l_shoulder_pitch: 0.9944, l_shoulder_roll: 0.6635, l_elbow: 1.0186, r_shoulder_pitch: 1.5561, r_shoulder_roll: -0.2073, r_elbow: 1.9668, l_hip_yaw: 0.0032,
    l_hip_roll: 0.0331, l_hip_pitch: 0.6821, l_knee: 0.5448, l_ankle_pitch: 0.1084, l_ankle_roll: -0.0569, r_hip_yaw: -0.0237, r_hip_roll: -0.0741, r_hip_pitch: 0.6487, r_knee: 0.6713, r_ankle_pitch: 0.2688,
    r_ankle_roll: 0.0537}
- beat: 3.75
  pose: {head_pan: -0.0311, head_tilt: -0.191, l_shoulder_pitch: 0.9909, l_shoulder_roll: 0.6608, l_elbow: 1.0232, r_shoulder_pitch: 1.5672, r_shoulder_roll: -0.2053, r_elbow: 1.9695, l_hip_yaw: 0.0039,
    l_hip_roll: 0.0316, l_hip_pitch: 0.6844, l_knee: 0.5432, l_ankle_pitch: 0.1067, l_ankle_roll: -0.0564, r_hip_yaw: -0.0233, r_hip_roll: -0.0756, r_hip_pitch: 0.6523, r_knee: 0.6714, r_ankle_pitch: 0.2676,
    r_ankle_roll: 0.0542}
- beat: 3.875
  pose: {head_pan: -0.0333, head_tilt: -0.1902, l_shoulder_pitch: 0.9868, l_shoulder_roll: 0.6592, l_elbow: 1.0285, r_shoulder_pitch: 1.5728, r_shoulder_roll: -0.2067, r_elbow: 1.9715, l_hip_yaw: 0.0039,
    l_hip_roll: 0.0292, l_hip_pitch: 0.685, l_knee: 0.5416, l_ankle_pitch: 0.1056, l_ankle_roll: -0.0555, r_hip_yaw: -0.0234, r_hip_roll: -0.078, r_hip_pitch: 0.6546, r_knee: 0.6726, r_ankle_pitch: 0.2676,
    r_ankle_roll: 0.0552}
- beat: 4
  pose: {head_pan: -0.0352, head_tilt: -0.1895, l_shoulder_pitch: 0.9842, l_shoulder_roll: 0.6585, l_elbow: 1.032, r_shoulder_pitch: 1.5762, r_shoulder_roll: -0.2082, r_elbow: 1.9726, l_hip_yaw: 0.0039,
    l_hip_roll: 0.0277, l_hip_pitch: 0.6852, l_knee: 0.5408, l_ankle_pitch: 0.1051, l_ankle_roll: -0.0549, r_hip_yaw: -0.0234, r_hip_roll: -0.0795, r_hip_pitch: 0.6558, r_knee: 0.6733, r_ankle_pitch: 0.2677,
    r_ankle_roll: 0.0558}
- beat: 4.125
  pose: {head_pan: -0.0375, head_tilt: -0.1887, l_shoulder_pitch: 0.9815, l_shoulder_roll: 0.6584, l_elbow: 1.0361, r_shoulder_pitch: 1.5799, r_shoulder_roll: -0.2104, r_elbow: 1.9735, l_hip_yaw: 0.0041,
    l_hip_roll: 0.0263, l_hip_pitch: 0.6852, l_knee: 0.5402, l_ankle_pitch: 0.1047, l_ankle_roll: -0.0543, r_hip_yaw: -0.0232, r_hip_roll: -0.0809, r_hip_pitch: 0.6567, r_knee: 0.6739, r_ankle_pitch: 0.2678,
    r_ankle_roll: 0.0563}
- beat: 4.25
  pose: {head_pan: -0.0419, head_tilt: -0.1874, l_shoulder_pitch: 0.9764, l_shoulder_roll: 0.6584, l_elbow: 1.0436, r_shoulder_pitch: 1.5865, r_shoulder_roll: -0.2146, r_elbow: 1.9742, l_hip_yaw: 0.0048,
    l_hip_roll: 0.0245, l_hip_pitch: 0.6849, l_knee: 0.5397, l_ankle_pitch: 0.1047, l_ankle_roll: -0.0536, r_hip_yaw: -0.0227, r_hip_roll: -0.0827, r_hip_pitch: 0.6573, r_knee: 0.6745, r_ankle_pitch: 0.2679,
    r_ankle_roll: 0.0571}
- beat: 4.375
  pose: {head_pan: -0.0478, head_tilt: -0.1867, l_shoulder_pitch: 0.9655, l_shoulder_roll: 0.6578, l_elbow: 1.0556, r_shoulder_pitch: 1.5958, r_shoulder_roll: -0.2208, r_elbow: 1.9722, l_hip_yaw: 0.0063,
    l_hip_roll: 0.0236, l_hip_pitch: 0.6823, l_knee: 0.5412, l_ankle_pitch: 0.1069, l_ankle_roll: -0.0531, r_hip_yaw: -0.0209, r_hip_roll: -0.0837, r_hip_pitch: 0.6545, r_knee: 0.6744, r_ankle_pitch: 0.2687,
    r_ankle_roll: 0.0576}
- beat: 4.5
  pose: {head_pan: -0.052, head_tilt: -0.1876, l_shoulder_pitch: 0.949, l_shoulder_roll: 0.6602, l_elbow: 1.0621, r_shoulder_pitch: 1.6013, r_shoulder_roll: -0.2235, r_elbow: 1.9683, l_hip_yaw: 0.0109,
    l_hip_roll: 0.0235, l_hip_pitch: 0.6732, l_knee: 0.547, l_ankle_pitch: 0.1144, l_ankle_roll: -0.0529, r_hip_yaw: -0.0155, r_hip_roll: -0.0839, r_hip_pitch: 0.6435, r_knee: 0.6736, r_ankle_pitch: 0.2714,
    r_ankle_roll: 0.0577}
- beat: 4.625
  pose: {head_pan: -0.0545, head_tilt: -0.1881, l_shoulder_pitch: 0.9355, l_shoulder_roll: 0.6653, l_elbow: 1.0547, r_shoulder_pitch: 1.6029, r_shoulder_roll: -0.2232, r_elbow: 1.9696, l_hip_yaw: 0.0195,
    l_hip_roll: 0.0184, l_hip_pitch: 0.6589, l_knee: 0.5533, l_ankle_pitch: 0.1245, l_ankle_roll: -0.051, r_hip_yaw: -0.0058, r_hip_roll: -0.0894, r_hip_pitch: 0.6302, r_knee: 0.675, r_ankle_pitch: 0.2757,
    r_ankle_roll: 0.0597}
- beat: 4.75
  pose: {head_pan: -0.057, head_tilt: -0.1882, l_shoulder_pitch: 0.9207, l_shoulder_roll: 0.6633, l_elbow: 1.0522, r_shoulder_pitch: 1.6053, r_shoulder_roll: -0.2257, r_elbow: 1.9743, l_hip_yaw: 0.0263,
    l_hip_roll: 0.0069, l_hip_pitch: 0.6478, l_knee: 0.554, l_ankle_pitch: 0.1298, l_ankle_roll: -0.0468, r_hip_yaw: 0.0016, r_hip_roll: -0.1013, r_hip_pitch: 0.625, r_knee: 0.6803, r_ankle_pitch: 0.2801,
    r_ankle_roll: 0.0641}
- beat: 4.875
  pose: {head_pan: -0.0587, head_tilt: -0.1884, l_shoulder_pitch: 0.9033, l_shoulder_roll: 0.6559, l_elbow: 1.0578, r_shoulder_pitch: 1.6065, r_shoulder_roll: -0.2291, r_elbow: 1.9763, l_hip_yaw: 0.0287,
    l_hip_roll: -0.0042, l_hip_pitch: 0.6412, l_knee: 0.5518, l_ankle_pitch: 0.1312, l_ankle_roll: -0.0427, r_hip_yaw: 0.0043, r_hip_roll: -0.1126, r_hip_pitch: 0.6247, r_knee: 0.6864, r_ankle_pitch: 0.2838,
    r_ankle_roll: 0.0684}
- beat: 5
  pose: {head_pan: -0.0596, head_tilt: -0.1885, l_shoulder_pitch: 0.89, l_shoulder_roll: 0.6493, l_elbow: 1.0633, r_shoulder_pitch: 1.6067, r_shoulder_roll: -0.2313, r_elbow: 1.9766, l_hip_yaw: 0.0294,
    l_hip_roll: -0.0114, l_hip_pitch: 0.6373, l_knee: 0.55, l_ankle_pitch: 0.1316, l_ankle_roll: -0.04, r_hip_yaw: 0.0051, r_hip_roll: -0.12, r_hip_pitch: 0.6248, r_knee: 0.6907, r_ankle_pitch: 0.2865,
    r_ankle_roll: 0.0713}
- beat: 5.125
  pose: {head_pan: -0.0605, head_tilt: -0.1886, l_shoulder_pitch: 0.8753, l_shoulder_roll: 0.641, l_elbow: 1.0695, r_shoulder_pitch: 1.6061, r_shoulder_roll: -0.2338, r_elbow: 1.9763, l_hip_yaw: 0.029,
    l_hip_roll: -0.0184, l_hip_pitch: 0.6335, l_knee: 0.548, l_ankle_pitch: 0.1318, l_ankle_roll: -0.0374, r_hip_yaw: 0.0048, r_hip_roll: -0.1273, r_hip_pitch: 0.625, r_knee: 0.6954, r_ankle_pitch: 0.2895,
    r_ankle_roll: 0.0741}
- beat: 5.25
  pose: {head_pan: -0.0618, head_tilt: -0.1882, l_shoulder_pitch: 0.8524, l_shoulder_roll: 0.6261, l_elbow: 1.0783, r_shoulder_pitch: 1.6044, r_shoulder_roll: -0.2378, r_elbow: 1.9755, l_hip_yaw: 0.027,
    l_hip_roll: -0.0291, l_hip_pitch: 0.6278, l_knee: 0.5447, l_ankle_pitch: 0.1317, l_ankle_roll: -0.0334, r_hip_yaw: 0.003, r_hip_roll: -0.1383, r_hip_pitch: 0.6252, r_knee: 0.703, r_ankle_pitch: 0.2946,
    r_ankle_roll: 0.0784}
- beat: 5.375
  pose: {head_pan: -0.063, head_tilt: -0.1871, l_shoulder_pitch: 0.8327, l_shoulder_roll: 0.6096, l_elbow: 1.0802, r_shoulder_pitch: 1.602, r_shoulder_roll: -0.2401, r_elbow: 1.9744, l_hip_yaw: 0.0224,
    l_hip_roll: -0.039, l_hip_pitch: 0.6226, l_knee: 0.541, l_ankle_pitch: 0.1308, l_ankle_roll: -0.0297, r_hip_yaw: -0.0014, r_hip_roll: -0.1485, r_hip_pitch: 0.6255, r_knee: 0.7113, r_ankle_pitch: 0.3005,
    r_ankle_roll: 0.0823}
- beat: 5.5
  pose: {head_pan: -0.0628, head_tilt: -0.1869, l_shoulder_pitch: 0.8353, l_shoulder_roll: 0.6082, l_elbow: 1.067, r_shoulder_pitch: 1.5994, r_shoulder_roll: -0.2353, r_elbow: 1.9729, l_hip_yaw: 0.02, l_hip_roll: -0.0393,
    l_hip_pitch: 0.6217, l_knee: 0.5407, l_ankle_pitch: 0.1306, l_ankle_roll: -0.0298, r_hip_yaw: -0.0037, r_hip_roll: -0.1489, r_hip_pitch: 0.6248, r_knee: 0.713, r_ankle_pitch: 0.302, r_ankle_roll: 0.0823}
- beat: 5.625
  pose: {head_pan: -0.0617, head_tilt: -0.1886, l_shoulder_pitch: 0.8513, l_shoulder_roll: 0.6181, l_elbow: 1.0518, r_shoulder_pitch: 1.5981, r_shoulder_roll: -0.2307, r_elbow: 1.9726, l_hip_yaw: 0.0215,
    l_hip_roll: -0.0329, l_hip_pitch: 0.6225, l_knee: 0.5437, l_ankle_pitch: 0.1322, l_ankle_roll: -0.0322, r_hip_yaw: -0.0021, r_hip_roll: -0.1422, r_hip_pitch: 0.6218, r_knee: 0.7088, r_ankle_pitch: 0.3001,
    r_ankle_roll: 0.0796}
- beat: 5.75
  pose: {head_pan: -0.0605, head_tilt: -0.1896, l_shoulder_pitch: 0.8744, l_shoulder_roll: 0.6281, l_elbow: 1.0316, r_shoulder_pitch: 1.5991, r_shoulder_roll: -0.2262, r_elbow: 1.9692, l_hip_yaw: 0.0231,
    l_hip_roll: -0.0282, l_hip_pitch: 0.6225, l_knee: 0.5461, l_ankle_pitch: 0.1337, l_ankle_roll: -0.0341, r_hip_yaw: -0.0004, r_hip_roll: -0.1374, r_hip_pitch: 0.6191, r_knee: 0.7059, r_ankle_pitch: 0.2988,
    r_ankle_roll: 0.0776}
- beat: 5.875
  pose: {head_pan: -0.0591, head_tilt: -0.1903, l_shoulder_pitch: 0.8864, l_shoulder_roll: 0.6322, l_elbow: 1.0236, r_shoulder_pitch: 1.5993, r_shoulder_roll: -0.2243, r_elbow: 1.969, l_hip_yaw: 0.0239,
    l_hip_roll: -0.0272, l_hip_pitch: 0.6214, l_knee: 0.5471, l_ankle_pitch: 0.1347, l_ankle_roll: -0.0345, r_hip_yaw: 0.0006, r_hip_roll: -0.1364, r_hip_pitch: 0.6174, r_knee: 0.7054, r_ankle_pitch: 0.2988,
    r_ankle_roll: 0.0772}
- beat: 6
  pose: {head_pan: -0.0578, head_tilt: -0.1908, l_shoulder_pitch: 0.8825, l_shoulder_roll: 0.6302, l_elbow: 1.0334, r_shoulder_pitch: 1.5983, r_shoulder_roll: -0.2278, r_elbow: 1.9753, l_hip_yaw: 0.0242,
    l_hip_roll: -0.0283, l_hip_pitch: 0.6198, l_knee: 0.5474, l_ankle_pitch: 0.1355, l_ankle_roll: -0.034, r_hip_yaw: 0.001, r_hip_roll: -0.1376, r_hip_pitch: 0.6161, r_knee: 0.706, r_ankle_pitch: 0.2997,
    r_ankle_roll: 0.0777}
- beat: 6.125
  pose: {head_pan: -0.0563, head_tilt: -0.1914, l_shoulder_pitch: 0.8695, l_shoulder_roll: 0.6245, l_elbow: 1.0538, r_shoulder_pitch: 1.5965, r_shoulder_roll: -0.2352, r_elbow: 1.9859, l_hip_yaw: 0.0242,
    l_hip_roll: -0.0304, l_hip_pitch: 0.6174, l_knee: 0.5475, l_ankle_pitch: 0.1366, l_ankle_roll: -0.0331, r_hip_yaw: 0.0011, r_hip_roll: -0.1398, r_hip_pitch: 0.6145, r_knee: 0.7072, r_ankle_pitch: 0.3012,
    r_ankle_roll: 0.0787}
- beat: 6.25
  pose: {head_pan: -0.0538, head_tilt: -0.1923, l_shoulder_pitch: 0.8227, l_shoulder_roll: 0.6037, l_elbow: 1.1165, r_shoulder_pitch: 1.5914, r_shoulder_roll: -0.2581, r_elbow: 2.0131, l_hip_yaw: 0.023,
    l_hip_roll: -0.037, l_hip_pitch: 0.6111, l_knee: 0.5473, l_ankle_pitch: 0.1392, l_ankle_roll: -0.0301, r_hip_yaw: 0.0003, r_hip_roll: -0.1467, r_hip_pitch: 0.6103, r_knee: 0.7112, r_ankle_pitch: 0.3059,
    r_ankle_roll: 0.0819}
- beat: 6.375
  pose: {head_pan: -0.05, head_tilt: -0.1938, l_shoulder_pitch: 0.7269, l_shoulder_roll: 0.5553, l_elbow: 1.2531, r_shoulder_pitch: 1.5814, r_shoulder_roll: -0.2965, r_elbow: 2.0417, l_hip_yaw: 0.0179,
    l_hip_roll: -0.0529, l_hip_pitch: 0.5947, l_knee: 0.5467, l_ankle_pitch: 0.1451, l_ankle_roll: -0.0232, r_hip_yaw: -0.0039, r_hip_roll: -0.1633, r_hip_pitch: 0.5993, r_knee: 0.7225, r_ankle_pitch: 0.3186,
    r_ankle_roll: 0.0893}
- beat: 6.5
  pose: {head_pan: -0.0464, head_tilt: -0.1928, l_shoulder_pitch: 0.7224, l_shoulder_roll: 0.5288, l_elbow: 1.3703, r_shoulder_pitch: 1.574, r_shoulder_roll: -0.2732, r_elbow: 1.9823, l_hip_yaw: 0.0096,
    l_hip_roll: -0.0711, l_hip_pitch: 0.5719, l_knee: 0.5464, l_ankle_pitch: 0.1515, l_ankle_roll: -0.0164, r_hip_yaw: -0.0106, r_hip_roll: -0.1825, r_hip_pitch: 0.5833, r_knee: 0.7396, r_ankle_pitch: 0.3359,
    r_ankle_roll: 0.0969}
- beat: 6.625
  pose: {head_pan: -0.0441, head_tilt: -0.1866, l_shoulder_pitch: 0.8276, l_shoulder_roll: 0.5663, l_elbow: 1.3027, r_shoulder_pitch: 1.5748, r_shoulder_roll: -0.2014, r_elbow: 1.8902, l_hip_yaw: 0.0099,
    l_hip_roll: -0.0767, l_hip_pitch: 0.5653, l_knee: 0.5451, l_ankle_pitch: 0.1514, l_ankle_roll: -0.0158, r_hip_yaw: -0.0098, r_hip_roll: -0.1886, r_hip_pitch: 0.5817, r_knee: 0.7473, r_ankle_pitch: 0.3398,
    r_ankle_roll: 0.0977}
- beat: 6.75
  pose: {head_pan: -0.043, head_tilt: -0.182, l_shoulder_pitch: 0.8456, l_shoulder_roll: 0.5952, l_elbow: 1.2247, r_shoulder_pitch: 1.5839, r_shoulder_roll: -0.2107, r_elbow: 1.897, l_hip_yaw: 0.0208, l_hip_roll: -0.074,
    l_hip_pitch: 0.5742, l_knee: 0.5443, l_ankle_pitch: 0.1491, l_ankle_roll: -0.0172, r_hip_yaw: 0.0003, r_hip_roll: -0.1856, r_hip_pitch: 0.5919, r_knee: 0.7412, r_ankle_pitch: 0.3309, r_ankle_roll: 0.0962}
- beat: 6.875
  pose: {head_pan: -0.0431, head_tilt: -0.1789, l_shoulder_pitch: 0.8031, l_shoulder_roll: 0.5859, l_elbow: 1.2344, r_shoulder_pitch: 1.592, r_shoulder_roll: -0.2624, r_elbow: 1.9433, l_hip_yaw: 0.0274,
    l_hip_roll: -0.0727, l_hip_pitch: 0.5831, l_knee: 0.5433, l_ankle_pitch: 0.1471, l_ankle_roll: -0.0169, r_hip_yaw: 0.006, r_hip_roll: -0.184, r_hip_pitch: 0.6006, r_knee: 0.7348, r_ankle_pitch: 0.3237,
    r_ankle_roll: 0.0964}
- beat: 7
  pose: {head_pan: -0.044, head_tilt: -0.1765, l_shoulder_pitch: 0.7641, l_shoulder_roll: 0.5692, l_elbow: 1.2655, r_shoulder_pitch: 1.5963, r_shoulder_roll: -0.3015, r_elbow: 1.9748, l_hip_yaw: 0.0294,
    l_hip_roll: -0.0728, l_hip_pitch: 0.5885, l_knee: 0.5423, l_ankle_pitch: 0.1455, l_ankle_roll: -0.0161, r_hip_yaw: 0.0075, r_hip_roll: -0.184, r_hip_pitch: 0.6059, r_knee: 0.7315, r_ankle_pitch: 0.3202,
    r_ankle_roll: 0.0972}
- beat: 7.125
  pose: {head_pan: -0.0454, head_tilt: -0.1737, l_shoulder_pitch: 0.7229, l_shoulder_roll: 0.5494, l_elbow: 1.3051, r_shoulder_pitch: 1.6004, r_shoulder_roll: -0.3397, r_elbow: 2.0034, l_hip_yaw: 0.0303,
    l_hip_roll: -0.0733, l_hip_pitch: 0.5936, l_knee: 0.5409, l_ankle_pitch: 0.1438, l_ankle_roll: -0.0152, r_hip_yaw: 0.0079, r_hip_roll: -0.1844, r_hip_pitch: 0.6109, r_knee: 0.7288, r_ankle_pitch: 0.3173,
    r_ankle_roll: 0.0981}
- beat: 7.25
  pose: {head_pan: -0.0487, head_tilt: -0.1685, l_shoulder_pitch: 0.6708, l_shoulder_roll: 0.5196, l_elbow: 1.3738, r_shoulder_pitch: 1.6069, r_shoulder_roll: -0.3784, r_elbow: 2.0252, l_hip_yaw: 0.0284,
    l_hip_roll: -0.0752, l_hip_pitch: 0.6004, l_knee: 0.5379, l_ankle_pitch: 0.1403, l_ankle_roll: -0.0135, r_hip_yaw: 0.0052, r_hip_roll: -0.1861, r_hip_pitch: 0.6182, r_knee: 0.7272, r_ankle_pitch: 0.3148,
    r_ankle_roll: 0.0998}
- beat: 7.375
  pose: {head_pan: -0.0537, head_tilt: -0.1601, l_shoulder_pitch: 0.6765, l_shoulder_roll: 0.5072, l_elbow: 1.4085, r_shoulder_pitch: 1.6203, r_shoulder_roll: -0.3582, r_elbow: 2.0017, l_hip_yaw: 0.0202,
    l_hip_roll: -0.0786, l_hip_pitch: 0.6071, l_knee: 0.5319, l_ankle_pitch: 0.1331, l_ankle_roll: -0.0123, r_hip_yaw: -0.0036, r_hip_roll: -0.1895, r_hip_pitch: 0.6278, r_knee: 0.7311, r_ankle_pitch: 0.3148,
    r_ankle_roll: 0.1011}
- beat: 7.5
  pose: {head_pan: -0.0581, head_tilt: -0.1508, l_shoulder_pitch: 0.7926, l_shoulder_roll: 0.5423, l_elbow: 1.2776, r_shoulder_pitch: 1.6277, r_shoulder_roll: -0.2667, r_elbow: 1.9432, l_hip_yaw: 0.0075,
    l_hip_roll: -0.0775, l_hip_pitch: 0.6093, l_knee: 0.527, l_ankle_pitch: 0.1259, l_ankle_roll: -0.0147, r_hip_yaw: -0.0163, r_hip_roll: -0.1885, r_hip_pitch: 0.6323, r_knee: 0.7394, r_ankle_pitch: 0.3185,
    r_ankle_roll: 0.0989}
- beat: 7.625
  pose: {head_pan: -0.0611, head_tilt: -0.1492, l_shoulder_pitch: 0.8771, l_shoulder_roll: 0.5976, l_elbow: 1.0918, r_shoulder_pitch: 1.6162, r_shoulder_roll: -0.1986, r_elbow: 1.9051, l_hip_yaw: 0.0073,
    l_hip_roll: -0.0677, l_hip_pitch: 0.6014, l_knee: 0.5327, l_ankle_pitch: 0.1308, l_ankle_roll: -0.0202, r_hip_yaw: -0.0155, r_hip_roll: -0.1786, r_hip_pitch: 0.6201, r_knee: 0.7394, r_ankle_pitch: 0.3217,
    r_ankle_roll: 0.093}
- beat: 7.75
  pose: {head_pan: -0.0606, head_tilt: -0.1567, l_shoulder_pitch: 0.8789, l_shoulder_roll: 0.6437, l_elbow: 0.9917, r_shoulder_pitch: 1.6039, r_shoulder_roll: -0.1933, r_elbow: 1.9083, l_hip_yaw: 0.0214,
    l_hip_roll: -0.0571, l_hip_pitch: 0.5865, l_knee: 0.5455, l_ankle_pitch: 0.1455, l_ankle_roll: -0.0248, r_hip_yaw: 0.0002, r_hip_roll: -0.1679, r_hip_pitch: 0.5982, r_knee: 0.7322, r_ankle_pitch: 0.3229,
    r_ankle_roll: 0.0881}
- beat: 7.875
  pose: {head_pan: -0.0588, head_tilt: -0.1642, l_shoulder_pitch: 0.8367, l_shoulder_roll: 0.6584, l_elbow: 0.9918, r_shoulder_pitch: 1.5991, r_shoulder_roll: -0.2312, r_elbow: 1.9415, l_hip_yaw: 0.0343,
    l_hip_roll: -0.053, l_hip_pitch: 0.5747, l_knee: 0.5548, l_ankle_pitch: 0.1576, l_ankle_roll: -0.0259, r_hip_yaw: 0.0142, r_hip_roll: -0.164, r_hip_pitch: 0.5825, r_knee: 0.7266, r_ankle_pitch: 0.3238,
    r_ankle_roll: 0.0869}
- beat: 8
  pose: {head_pan: -0.0573, head_tilt: -0.1685, l_shoulder_pitch: 0.7979, l_shoulder_roll: 0.6579, l_elbow: 1.0164, r_shoulder_pitch: 1.5989, r_shoulder_roll: -0.2672, r_elbow: 1.9704, l_hip_yaw: 0.0417,
    l_hip_roll: -0.053, l_hip_pitch: 0.5679, l_knee: 0.5593, l_ankle_pitch: 0.1643, l_ankle_roll: -0.0254, r_hip_yaw: 0.022, r_hip_roll: -0.1641, r_hip_pitch: 0.5745, r_knee: 0.7243, r_ankle_pitch: 0.3247,
    r_ankle_roll: 0.0874}
- beat: 8.125
  pose: {head_pan: -0.0557, head_tilt: -0.172, l_shoulder_pitch: 0.7514, l_shoulder_roll: 0.6501, l_elbow: 1.0572, r_shoulder_pitch: 1.6013, r_shoulder_roll: -0.3111, r_elbow: 2.0032, l_hip_yaw: 0.0482,
    l_hip_roll: -0.0553, l_hip_pitch: 0.5616, l_knee: 0.5624, l_ankle_pitch: 0.1699, l_ankle_roll: -0.0238, r_hip_yaw: 0.029, r_hip_roll: -0.1666, r_hip_pitch: 0.5683, r_knee: 0.7231, r_ankle_pitch: 0.326,
    r_ankle_roll: 0.0891}
- beat: 8.25
  pose: {head_pan: -0.0529, head_tilt: -0.1748, l_shoulder_pitch: 0.6759, l_shoulder_roll: 0.6285, l_elbow: 1.1408, r_shoulder_pitch: 1.6114, r_shoulder_roll: -0.3824, r_elbow: 2.0464, l_hip_yaw: 0.0564,
    l_hip_roll: -0.0644, l_hip_pitch: 0.5543, l_knee: 0.5635, l_ankle_pitch: 0.1754, l_ankle_roll: -0.0194, r_hip_yaw: 0.0374, r_hip_roll: -0.1762, r_hip_pitch: 0.5646, r_knee: 0.7243, r_ankle_pitch: 0.3283,
    r_ankle_roll: 0.0939}
- beat: 8.375
  pose: {head_pan: -0.05, head_tilt: -0.1722, l_shoulder_pitch: 0.6336, l_shoulder_roll: 0.617, l_elbow: 1.2372, r_shoulder_pitch: 1.6273, r_shoulder_roll: -0.4213, r_elbow: 2.0477, l_hip_yaw: 0.062, l_hip_roll: -0.083,
    l_hip_pitch: 0.5544, l_knee: 0.5561, l_ankle_pitch: 0.1723, l_ankle_roll: -0.0121, r_hip_yaw: 0.0423, r_hip_roll: -0.1955, r_hip_pitch: 0.5756, r_knee: 0.7312, r_ankle_pitch: 0.3289, r_ankle_roll: 0.1021}
- beat: 8.5
  pose: {head_pan: -0.0492, head_tilt: -0.168, l_shoulder_pitch: 0.7497, l_shoulder_roll: 0.6662, l_elbow: 1.1849, r_shoulder_pitch: 1.6152, r_shoulder_roll: -0.3219, r_elbow: 1.9658, l_hip_yaw: 0.0556,
    l_hip_roll: -0.0912, l_hip_pitch: 0.5733, l_knee: 0.5424, l_ankle_pitch: 0.1547, l_ankle_roll: -0.011, r_hip_yaw: 0.0341, r_hip_roll: -0.2036, r_hip_pitch: 0.6041, r_knee: 0.7376, r_ankle_pitch: 0.3222,
    r_ankle_roll: 0.1034}
- beat: 8.625
  pose: {head_pan: -0.0453, head_tilt: -0.1706, l_shoulder_pitch: 0.887, l_shoulder_roll: 0.7218, l_elbow: 1.0241, r_shoulder_pitch: 1.6036, r_shoulder_roll: -0.1879, r_elbow: 1.8716, l_hip_yaw: 0.0525,
    l_hip_roll: -0.0811, l_hip_pitch: 0.6004, l_knee: 0.5341, l_ankle_pitch: 0.1376, l_ankle_roll: -0.0172, r_hip_yaw: 0.0291, r_hip_roll: -0.1927, r_hip_pitch: 0.6317, r_knee: 0.7321, r_ankle_pitch: 0.3074,
    r_ankle_roll: 0.0968}
- beat: 8.75
  pose: {head_pan: -0.0385, head_tilt: -0.1791, l_shoulder_pitch: 0.8862, l_shoulder_roll: 0.7384, l_elbow: 0.9681, r_shoulder_pitch: 1.6198, r_shoulder_roll: -0.1572, r_elbow: 1.8574, l_hip_yaw: 0.0636,
    l_hip_roll: -0.07, l_hip_pitch: 0.6191, l_knee: 0.5346, l_ankle_pitch: 0.1325, l_ankle_roll: -0.0218, r_hip_yaw: 0.0387, r_hip_roll: -0.181, r_hip_pitch: 0.6463, r_knee: 0.7178, r_ankle_pitch: 0.2917,
    r_ankle_roll: 0.0919}
- beat: 8.875
  pose: {head_pan: -0.0352, head_tilt: -0.1847, l_shoulder_pitch: 0.8232, l_shoulder_roll: 0.7253, l_elbow: 1.0071, r_shoulder_pitch: 1.6363, r_shoulder_roll: -0.1968, r_elbow: 1.8984, l_hip_yaw: 0.0759,
    l_hip_roll: -0.064, l_hip_pitch: 0.6283, l_knee: 0.5382, l_ankle_pitch: 0.1339, l_ankle_roll: -0.0231, r_hip_yaw: 0.0503, r_hip_roll: -0.1747, r_hip_pitch: 0.651, r_knee: 0.705, r_ankle_pitch: 0.2811,
    r_ankle_roll: 0.0905}
- beat: 9
  pose: {head_pan: -0.0342, head_tilt: -0.1871, l_shoulder_pitch: 0.7742, l_shoulder_roll: 0.7105, l_elbow: 1.0483, r_shoulder_pitch: 1.6463, r_shoulder_roll: -0.2339, r_elbow: 1.9331, l_hip_yaw: 0.0838,
    l_hip_roll: -0.0611, l_hip_pitch: 0.633, l_knee: 0.541, l_ankle_pitch: 0.1357, l_ankle_roll: -0.0234, r_hip_yaw: 0.0579, r_hip_roll: -0.1717, r_hip_pitch: 0.6527, r_knee: 0.697, r_ankle_pitch: 0.2751,
    r_ankle_roll: 0.0902}
- beat: 9.125
  pose: {head_pan: -0.0342, head_tilt: -0.1876, l_shoulder_pitch: 0.719, l_shoulder_roll: 0.6924, l_elbow: 1.1017, r_shoulder_pitch: 1.6559, r_shoulder_roll: -0.2763, r_elbow: 1.9671, l_hip_yaw: 0.0915,
    l_hip_roll: -0.0594, l_hip_pitch: 0.6359, l_knee: 0.5439, l_ankle_pitch: 0.1383, l_ankle_roll: -0.0231, r_hip_yaw: 0.0653, r_hip_roll: -0.1701, r_hip_pitch: 0.6531, r_knee: 0.69, r_ankle_pitch: 0.2704,
    r_ankle_roll: 0.0906}
- beat: 9.25
  pose: {head_pan: -0.0347, head_tilt: -0.187, l_shoulder_pitch: 0.628, l_shoulder_roll: 0.6699, l_elbow: 1.1949, r_shoulder_pitch: 1.6709, r_shoulder_roll: -0.3341, r_elbow: 2.0065, l_hip_yaw: 0.1031,
    l_hip_roll: -0.0588, l_hip_pitch: 0.6383, l_knee: 0.5479, l_ankle_pitch: 0.1428, l_ankle_roll: -0.0221, r_hip_yaw: 0.0764, r_hip_roll: -0.1696, r_hip_pitch: 0.6528, r_knee: 0.6811, r_ankle_pitch: 0.2646,
    r_ankle_roll: 0.0918}
- beat: 9.375
  pose: {head_pan: -0.0349, head_tilt: -0.1823, l_shoulder_pitch: 0.5374, l_shoulder_roll: 0.6811, l_elbow: 1.3172, r_shoulder_pitch: 1.6843, r_shoulder_roll: -0.3403, r_elbow: 2.0003, l_hip_yaw: 0.1118,
    l_hip_roll: -0.0657, l_hip_pitch: 0.6352, l_knee: 0.5481, l_ankle_pitch: 0.1462, l_ankle_roll: -0.0193, r_hip_yaw: 0.085, r_hip_roll: -0.1769, r_hip_pitch: 0.653, r_knee: 0.6805, r_ankle_pitch: 0.264,
    r_ankle_roll: 0.095}
- beat: 9.5
  pose: {head_pan: -0.036, head_tilt: -0.1744, l_shoulder_pitch: 0.5939, l_shoulder_roll: 0.7453, l_elbow: 1.3213, r_shoulder_pitch: 1.6759, r_shoulder_roll: -0.2555, r_elbow: 1.9582, l_hip_yaw: 0.1067,
    l_hip_roll: -0.0836, l_hip_pitch: 0.6242, l_knee: 0.5392, l_ankle_pitch: 0.1429, l_ankle_roll: -0.0148, r_hip_yaw: 0.0803, r_hip_roll: -0.1957, r_hip_pitch: 0.656, r_knee: 0.6988, r_ankle_pitch: 0.2744,
    r_ankle_roll: 0.1003}
- beat: 9.625
  pose: {head_pan: -0.0381, head_tilt: -0.1732, l_shoulder_pitch: 0.7037, l_shoulder_roll: 0.785, l_elbow: 1.1605, r_shoulder_pitch: 1.6577, r_shoulder_roll: -0.202, r_elbow: 1.9483, l_hip_yaw: 0.0995,
    l_hip_roll: -0.1032, l_hip_pitch: 0.6024, l_knee: 0.5332, l_ankle_pitch: 0.1445, l_ankle_roll: -0.0097, r_hip_yaw: 0.0743, r_hip_roll: -0.2165, r_hip_pitch: 0.6485, r_knee: 0.723, r_ankle_pitch: 0.2922,
    r_ankle_roll: 0.1062}
- beat: 9.75
  pose: {head_pan: -0.0399, head_tilt: -0.176, l_shoulder_pitch: 0.7381, l_shoulder_roll: 0.7944, l_elbow: 1.0241, r_shoulder_pitch: 1.6515, r_shoulder_roll: -0.1966, r_elbow: 1.9494, l_hip_yaw: 0.0948,
    l_hip_roll: -0.1118, l_hip_pitch: 0.5839, l_knee: 0.5334, l_ankle_pitch: 0.1501, l_ankle_roll: -0.0076, r_hip_yaw: 0.071, r_hip_roll: -0.2258, r_hip_pitch: 0.6356, r_knee: 0.7369, r_ankle_pitch: 0.306,
    r_ankle_roll: 0.1088}
- beat: 9.875
  pose: {head_pan: -0.0405, head_tilt: -0.1775, l_shoulder_pitch: 0.7464, l_shoulder_roll: 0.7969, l_elbow: 0.968, r_shoulder_pitch: 1.6506, r_shoulder_roll: -0.1979, r_elbow: 1.9454, l_hip_yaw: 0.0923,
    l_hip_roll: -0.113, l_hip_pitch: 0.5763, l_knee: 0.5346, l_ankle_pitch: 0.1531, l_ankle_roll: -0.0074, r_hip_yaw: 0.0692, r_hip_roll: -0.2271, r_hip_pitch: 0.6285, r_knee: 0.7414, r_ankle_pitch: 0.3116,
    r_ankle_roll: 0.109}
- beat: 10
  pose: {head_pan: -0.0404, head_tilt: -0.1782, l_shoulder_pitch: 0.7499, l_shoulder_roll: 0.7983, l_elbow: 0.9507, r_shoulder_pitch: 1.6502, r_shoulder_roll: -0.197, r_elbow: 1.9411, l_hip_yaw: 0.0917,
    l_hip_roll: -0.1123, l_hip_pitch: 0.5738, l_knee: 0.5356, l_ankle_pitch: 0.1544, l_ankle_roll: -0.0078, r_hip_yaw: 0.0689, r_hip_roll: -0.2264, r_hip_pitch: 0.6255, r_knee: 0.7422, r_ankle_pitch: 0.3132,
    r_ankle_roll: 0.1086}
- beat: 10.125
  pose: {head_pan: -0.0402, head_tilt: -0.1787, l_shoulder_pitch: 0.7539, l_shoulder_roll: 0.8004, l_elbow: 0.9423, r_shoulder_pitch: 1.65, r_shoulder_roll: -0.1947, r_elbow: 1.9367, l_hip_yaw: 0.0921,
    l_hip_roll: -0.1106, l_hip_pitch: 0.5731, l_knee: 0.5366, l_ankle_pitch: 0.1553, l_ankle_roll: -0.0084, r_hip_yaw: 0.0694, r_hip_roll: -0.2247, r_hip_pitch: 0.6238, r_knee: 0.7415, r_ankle_pitch: 0.3132,
    r_ankle_roll: 0.1078}
- beat: 10.25
  pose: {head_pan: -0.0398, head_tilt: -0.1789, l_shoulder_pitch: 0.7625, l_shoulder_roll: 0.8058, l_elbow: 0.9414, r_shoulder_pitch: 1.6511, r_shoulder_roll: -0.1881, r_elbow: 1.931, l_hip_yaw: 0.0946,
    l_hip_roll: -0.1061, l_hip_pitch: 0.576, l_knee: 0.5382, l_ankle_pitch: 0.1554, l_ankle_roll: -0.0101, r_hip_yaw: 0.0718, r_hip_roll: -0.2201, r_hip_pitch: 0.6243, r_knee: 0.7374, r_ankle_pitch: 0.31,
    r_ankle_roll: 0.1061}
- beat: 10.375
  pose: {head_pan: -0.0397, head_tilt: -0.1776, l_shoulder_pitch: 0.7826, l_shoulder_roll: 0.8181, l_elbow: 0.954, r_shoulder_pitch: 1.6588, r_shoulder_roll: -0.176, r_elbow: 1.9316, l_hip_yaw: 0.1035,
    l_hip_roll: -0.0984, l_hip_pitch: 0.591, l_knee: 0.5388, l_ankle_pitch: 0.1516, l_ankle_roll: -0.0129, r_hip_yaw: 0.0795, r_hip_roll: -0.2119, r_hip_pitch: 0.6356, r_knee: 0.7251, r_ankle_pitch: 0.2968,
    r_ankle_roll: 0.103}
- beat: 10.5
  pose: {head_pan: -0.0416, head_tilt: -0.175, l_shoulder_pitch: 0.813, l_shoulder_roll: 0.826, l_elbow: 0.9749, r_shoulder_pitch: 1.6695, r_shoulder_roll: -0.1657, r_elbow: 1.9421, l_hip_yaw: 0.12, l_hip_roll: -0.0926,
    l_hip_pitch: 0.6198, l_knee: 0.5368, l_ankle_pitch: 0.1422, l_ankle_roll: -0.0149, r_hip_yaw: 0.0936, r_hip_roll: -0.2057, r_hip_pitch: 0.6617, r_knee: 0.7054, r_ankle_pitch: 0.2728, r_ankle_roll: 0.1011}
- beat: 10.625
  pose: {head_pan: -0.0443, head_tilt: -0.1701, l_shoulder_pitch: 0.8451, l_shoulder_roll: 0.8108, l_elbow: 0.998, r_shoulder_pitch: 1.6701, r_shoulder_roll: -0.1658, r_elbow: 1.9477, l_hip_yaw: 0.1356,
    l_hip_roll: -0.0911, l_hip_pitch: 0.6462, l_knee: 0.5347, l_ankle_pitch: 0.1334, l_ankle_roll: -0.0151, r_hip_yaw: 0.1068, r_hip_roll: -0.204, r_hip_pitch: 0.6862, r_knee: 0.6875, r_ankle_pitch: 0.2505,
    r_ankle_roll: 0.1014}
- beat: 10.75
  pose: {head_pan: -0.0452, head_tilt: -0.1648, l_shoulder_pitch: 0.8627, l_shoulder_roll: 0.7859, l_elbow: 1.0189, r_shoulder_pitch: 1.6679, r_shoulder_roll: -0.1717, r_elbow: 1.9454, l_hip_yaw: 0.1439,
    l_hip_roll: -0.0934, l_hip_pitch: 0.6552, l_knee: 0.5342, l_ankle_pitch: 0.1309, l_ankle_roll: -0.0138, r_hip_yaw: 0.1142, r_hip_roll: -0.2065, r_hip_pitch: 0.6952, r_knee: 0.6805, r_ankle_pitch: 0.2416,
    r_ankle_roll: 0.1031}
- beat: 10.875
  pose: {head_pan: -0.0455, head_tilt: -0.1618, l_shoulder_pitch: 0.8683, l_shoulder_roll: 0.7697, l_elbow: 1.0311, r_shoulder_pitch: 1.667, r_shoulder_roll: -0.1759, r_elbow: 1.9433, l_hip_yaw: 0.148,
    l_hip_roll: -0.0965, l_hip_pitch: 0.6539, l_knee: 0.5348, l_ankle_pitch: 0.1321, l_ankle_roll: -0.0124, r_hip_yaw: 0.1183, r_hip_roll: -0.2099, r_hip_pitch: 0.6951, r_knee: 0.68, r_ankle_pitch: 0.2407,
    r_ankle_roll: 0.1048}
- beat: 11
  pose: {head_pan: -0.0458, head_tilt: -0.1603, l_shoulder_pitch: 0.8697, l_shoulder_roll: 0.7612, l_elbow: 1.0368, r_shoulder_pitch: 1.6666, r_shoulder_roll: -0.1783, r_elbow: 1.9429, l_hip_yaw: 0.1503,
    l_hip_roll: -0.099, l_hip_pitch: 0.6502, l_knee: 0.5355, l_ankle_pitch: 0.1341, l_ankle_roll: -0.0113, r_hip_yaw: 0.1208, r_hip_roll: -0.2128, r_hip_pitch: 0.6927, r_knee: 0.6813, r_ankle_pitch: 0.242,
    r_ankle_roll: 0.1061}
- beat: 11.125
  pose: {head_pan: -0.0461, head_tilt: -0.159, l_shoulder_pitch: 0.8705, l_shoulder_roll: 0.7535, l_elbow: 1.0418, r_shoulder_pitch: 1.6661, r_shoulder_roll: -0.1806, r_elbow: 1.943, l_hip_yaw: 0.1527,
    l_hip_roll: -0.1019, l_hip_pitch: 0.6453, l_knee: 0.5363, l_ankle_pitch: 0.1366, l_ankle_roll: -0.0102, r_hip_yaw: 0.1235, r_hip_roll: -0.216, r_hip_pitch: 0.6894, r_knee: 0.6833, r_ankle_pitch: 0.2441,
    r_ankle_roll: 0.1075}
- beat: 11.25
  pose: {head_pan: -0.0469, head_tilt: -0.1572, l_shoulder_pitch: 0.8705, l_shoulder_roll: 0.7437, l_elbow: 1.0475, r_shoulder_pitch: 1.665, r_shoulder_roll: -0.1839, r_elbow: 1.9452, l_hip_yaw: 0.1574,
    l_hip_roll: -0.1077, l_hip_pitch: 0.6338, l_knee: 0.5381, l_ankle_pitch: 0.1422, l_ankle_roll: -0.008, r_hip_yaw: 0.1289, r_hip_roll: -0.2226, r_hip_pitch: 0.6814, r_knee: 0.6882, r_ankle_pitch: 0.2494,
    r_ankle_roll: 0.1103}
- beat: 11.375
  pose: {head_pan: -0.0482, head_tilt: -0.1558, l_shoulder_pitch: 0.8693, l_shoulder_roll: 0.7353, l_elbow: 1.052, r_shoulder_pitch: 1.6628, r_shoulder_roll: -0.1885, r_elbow: 1.9513, l_hip_yaw: 0.1668,
    l_hip_roll: -0.1188, l_hip_pitch: 0.6117, l_knee: 0.5414, l_ankle_pitch: 0.1529, l_ankle_roll: -0.0041, r_hip_yaw: 0.1397, r_hip_roll: -0.2352, r_hip_pitch: 0.6663, r_knee: 0.698, r_ankle_pitch: 0.2598,
    r_ankle_roll: 0.1154}
- beat: 11.5
  pose: {head_pan: -0.0487, head_tilt: -0.1568, l_shoulder_pitch: 0.8712, l_shoulder_roll: 0.7262, l_elbow: 1.0589, r_shoulder_pitch: 1.6623, r_shoulder_roll: -0.1968, r_elbow: 1.959, l_hip_yaw: 0.1792,
    l_hip_roll: -0.1334, l_hip_pitch: 0.5866, l_knee: 0.5443, l_ankle_pitch: 0.1649, l_ankle_roll: 0.0011, r_hip_yaw: 0.1535, r_hip_roll: -0.2518, r_hip_pitch: 0.6505, r_knee: 0.7098, r_ankle_pitch: 0.2714,
    r_ankle_roll: 0.1222}
- beat: 11.625
  pose: {head_pan: -0.0467, head_tilt: -0.1588, l_shoulder_pitch: 0.8926, l_shoulder_roll: 0.7099, l_elbow: 1.0791, r_shoulder_pitch: 1.6635, r_shoulder_roll: -0.2111, r_elbow: 1.9594, l_hip_yaw: 0.1827,
    l_hip_roll: -0.1386, l_hip_pitch: 0.5819, l_knee: 0.5448, l_ankle_pitch: 0.1671, l_ankle_roll: 0.0034, r_hip_yaw: 0.1573, r_hip_roll: -0.2575, r_hip_pitch: 0.6483, r_knee: 0.7121, r_ankle_pitch: 0.273,
    r_ankle_roll: 0.1249}
- beat: 11.75
  pose: {head_pan: -0.0425, head_tilt: -0.1615, l_shoulder_pitch: 0.9129, l_shoulder_roll: 0.6889, l_elbow: 1.0987, r_shoulder_pitch: 1.6562, r_shoulder_roll: -0.2204, r_elbow: 1.9466, l_hip_yaw: 0.1775,
    l_hip_roll: -0.1291, l_hip_pitch: 0.5908, l_knee: 0.5464, l_ankle_pitch: 0.1641, l_ankle_roll: 0.0008, r_hip_yaw: 0.1518, r_hip_roll: -0.2471, r_hip_pitch: 0.6504, r_knee: 0.7053, r_ankle_pitch: 0.2682,
    r_ankle_roll: 0.1214}
- beat: 11.875
  pose: {head_pan: -0.0392, head_tilt: -0.1635, l_shoulder_pitch: 0.9175, l_shoulder_roll: 0.672, l_elbow: 1.1076, r_shoulder_pitch: 1.6484, r_shoulder_roll: -0.2232, r_elbow: 1.9356, l_hip_yaw: 0.1706,
    l_hip_roll: -0.1182, l_hip_pitch: 0.5979, l_knee: 0.5484, l_ankle_pitch: 0.1618, l_ankle_roll: -0.0026, r_hip_yaw: 0.1449, r_hip_roll: -0.2351, r_hip_pitch: 0.6503, r_knee: 0.6995, r_ankle_pitch: 0.2652,
    r_ankle_roll: 0.1171}
- beat: 12
  pose: {head_pan: -0.0373, head_tilt: -0.1645, l_shoulder_pitch: 0.9157, l_shoulder_roll: 0.662, l_elbow: 1.1104, r_shoulder_pitch: 1.6437, r_shoulder_roll: -0.2233, r_elbow: 1.9297, l_hip_yaw: 0.1647,
    l_hip_roll: -0.1103, l_hip_pitch: 0.602, l_knee: 0.5497, l_ankle_pitch: 0.1604, l_ankle_roll: -0.0051, r_hip_yaw: 0.139, r_hip_roll: -0.2265, r_hip_pitch: 0.6493, r_knee: 0.6963, r_ankle_pitch: 0.2641,
    r_ankle_roll: 0.1138}
- beat: 12.125
  pose: {head_pan: -0.0357, head_tilt: -0.1655, l_shoulder_pitch: 0.9112, l_shoulder_roll: 0.6524, l_elbow: 1.1115, r_shoulder_pitch: 1.6391, r_shoulder_roll: -0.2225, r_elbow: 1.9247, l_hip_yaw: 0.1576,
    l_hip_roll: -0.1017, l_hip_pitch: 0.606, l_knee: 0.551, l_ankle_pitch: 0.1588, l_ankle_roll: -0.0079, r_hip_yaw: 0.132, r_hip_roll: -0.2171, r_hip_pitch: 0.6478, r_knee: 0.6934, r_ankle_pitch: 0.2635,
    r_ankle_roll: 0.1103}
- beat: 12.25
  pose: {head_pan: -0.0336, head_tilt: -0.1661, l_shoulder_pitch: 0.8948, l_shoulder_roll: 0.6419, l_elbow: 1.1087, r_shoulder_pitch: 1.6347, r_shoulder_roll: -0.2159, r_elbow: 1.9212, l_hip_yaw: 0.14,
    l_hip_roll: -0.0857, l_hip_pitch: 0.6119, l_knee: 0.5522, l_ankle_pitch: 0.1553, l_ankle_roll: -0.0134, r_hip_yaw: 0.1146, r_hip_roll: -0.1997, r_hip_pitch: 0.644, r_knee: 0.6907, r_ankle_pitch: 0.2652,
    r_ankle_roll: 0.1033}
- beat: 12.375
  pose: {head_pan: -0.0317, head_tilt: -0.1656, l_shoulder_pitch: 0.86, l_shoulder_roll: 0.6402, l_elbow: 1.0987, r_shoulder_pitch: 1.6378, r_shoulder_roll: -0.1946, r_elbow: 1.9282, l_hip_yaw: 0.0999,
    l_hip_roll: -0.0603, l_hip_pitch: 0.6214, l_knee: 0.5502, l_ankle_pitch: 0.146, l_ankle_roll: -0.0226, r_hip_yaw: 0.0749, r_hip_roll: -0.1718, r_hip_pitch: 0.6388, r_knee: 0.692, r_ankle_pitch: 0.2732,
    r_ankle_roll: 0.0916}
- beat: 12.5
  pose: {head_pan: -0.0308, head_tilt: -0.1643, l_shoulder_pitch: 0.8126, l_shoulder_roll: 0.6615, l_elbow: 1.0871, r_shoulder_pitch: 1.6579, r_shoulder_roll: -0.1592, r_elbow: 1.9521, l_hip_yaw: 0.0336,
    l_hip_roll: -0.0323, l_hip_pitch: 0.6346, l_knee: 0.5399, l_ankle_pitch: 0.1276, l_ankle_roll: -0.0338, r_hip_yaw: 0.0086, r_hip_roll: -0.1418, r_hip_pitch: 0.6373, r_knee: 0.7031, r_ankle_pitch: 0.2902,
    r_ankle_roll: 0.0785}
- beat: 12.625
  pose: {head_pan: -0.0307, head_tilt: -0.1625, l_shoulder_pitch: 0.7561, l_shoulder_roll: 0.6961, l_elbow: 1.0825, r_shoulder_pitch: 1.6784, r_shoulder_roll: -0.1418, r_elbow: 1.9761, l_hip_yaw: -0.0314,
    l_hip_roll: -0.0124, l_hip_pitch: 0.6447, l_knee: 0.5274, l_ankle_pitch: 0.1096, l_ankle_roll: -0.0425, r_hip_yaw: -0.0567, r_hip_roll: -0.1216, r_hip_pitch: 0.6376, r_knee: 0.719, r_ankle_pitch: 0.3101,
    r_ankle_roll: 0.0696}
- beat: 12.75
  pose: {head_pan: -0.0315, head_tilt: -0.1617, l_shoulder_pitch: 0.7086, l_shoulder_roll: 0.7228, l_elbow: 1.0744, r_shoulder_pitch: 1.6805, r_shoulder_roll: -0.15, r_elbow: 1.9876, l_hip_yaw: -0.0733,
    l_hip_roll: -0.0014, l_hip_pitch: 0.6465, l_knee: 0.5212, l_ankle_pitch: 0.1011, l_ankle_roll: -0.0475, r_hip_yaw: -0.0987, r_hip_roll: -0.1113, r_hip_pitch: 0.6327, r_knee: 0.7305, r_ankle_pitch: 0.3256,
    r_ankle_roll: 0.0653}
- beat: 12.875
  pose: {head_pan: -0.0321, head_tilt: -0.1618, l_shoulder_pitch: 0.6828, l_shoulder_roll: 0.7353, l_elbow: 1.0668, r_shoulder_pitch: 1.6748, r_shoulder_roll: -0.1614, r_elbow: 1.989, l_hip_yaw: -0.0941,
    l_hip_roll: 0.0044, l_hip_pitch: 0.6436, l_knee: 0.5208, l_ankle_pitch: 0.0999, l_ankle_roll: -0.05, r_hip_yaw: -0.1192, r_hip_roll: -0.1063, r_hip_pitch: 0.6247, r_knee: 0.7356, r_ankle_pitch: 0.3348,
    r_ankle_roll: 0.0634}
- beat: 13
  pose: {head_pan: -0.0324, head_tilt: -0.1621, l_shoulder_pitch: 0.6701, l_shoulder_roll: 0.7407, l_elbow: 1.0629, r_shoulder_pitch: 1.6703, r_shoulder_roll: -0.1684, r_elbow: 1.988, l_hip_yaw: -0.1044,
    l_hip_roll: 0.0078, l_hip_pitch: 0.6406, l_knee: 0.5219, l_ankle_pitch: 0.1005, l_ankle_roll: -0.0515, r_hip_yaw: -0.1293, r_hip_roll: -0.1032, r_hip_pitch: 0.6182, r_knee: 0.7376, r_ankle_pitch: 0.3399,
    r_ankle_roll: 0.0623}
- beat: 13.125
  pose: {head_pan: -0.0328, head_tilt: -0.1625, l_shoulder_pitch: 0.661, l_shoulder_roll: 0.7437, l_elbow: 1.061, r_shoulder_pitch: 1.666, r_shoulder_roll: -0.1745, r_elbow: 1.9852, l_hip_yaw: -0.1127,
    l_hip_roll: 0.0115, l_hip_pitch: 0.6366, l_knee: 0.5242, l_ankle_pitch: 0.1026, l_ankle_roll: -0.0529, r_hip_yaw: -0.1371, r_hip_roll: -0.0999, r_hip_pitch: 0.6099, r_knee: 0.7382, r_ankle_pitch: 0.3443,
    r_ankle_roll: 0.0611}
- beat: 13.25
  pose: {head_pan: -0.0337, head_tilt: -0.1633, l_shoulder_pitch: 0.6536, l_shoulder_roll: 0.7457, l_elbow: 1.0619, r_shoulder_pitch: 1.6624, r_shoulder_roll: -0.1823, r_elbow: 1.9788, l_hip_yaw: -0.1233,
    l_hip_roll: 0.0187, l_hip_pitch: 0.6295, l_knee: 0.5297, l_ankle_pitch: 0.1074, l_ankle_roll: -0.0556, r_hip_yaw: -0.1469, r_hip_roll: -0.0932, r_hip_pitch: 0.5949, r_knee: 0.7371, r_ankle_pitch: 0.3502,
    r_ankle_roll: 0.0588}
- beat: 13.375
  pose: {head_pan: -0.0357, head_tilt: -0.1651, l_shoulder_pitch: 0.6684, l_shoulder_roll: 0.7461, l_elbow: 1.0731, r_shoulder_pitch: 1.6686, r_shoulder_roll: -0.1852, r_elbow: 1.9664, l_hip_yaw: -0.1306,
    l_hip_roll: 0.0328, l_hip_pitch: 0.6226, l_knee: 0.5395, l_ankle_pitch: 0.1148, l_ankle_roll: -0.0606, r_hip_yaw: -0.1531, r_hip_roll: -0.0795, r_hip_pitch: 0.5754, r_knee: 0.73, r_ankle_pitch: 0.3531,
    r_ankle_roll: 0.0539}
- beat: 13.5
  pose: {head_pan: -0.0383, head_tilt: -0.1691, l_shoulder_pitch: 0.7088, l_shoulder_roll: 0.7439, l_elbow: 1.0913, r_shoulder_pitch: 1.6675, r_shoulder_roll: -0.1755, r_elbow: 1.9488, l_hip_yaw: -0.1273,
    l_hip_roll: 0.0489, l_hip_pitch: 0.6241, l_knee: 0.5475, l_ankle_pitch: 0.1191, l_ankle_roll: -0.0662, r_hip_yaw: -0.1495, r_hip_roll: -0.0631, r_hip_pitch: 0.5666, r_knee: 0.7185, r_ankle_pitch: 0.3479,
    r_ankle_roll: 0.0479}
- beat: 13.625
  pose: {head_pan: -0.0407, head_tilt: -0.1692, l_shoulder_pitch: 0.739, l_shoulder_roll: 0.735, l_elbow: 1.1069, r_shoulder_pitch: 1.6546, r_shoulder_roll: -0.171, r_elbow: 1.9427, l_hip_yaw: -0.1141,
    l_hip_roll: 0.0543, l_hip_pitch: 0.6321, l_knee: 0.5486, l_ankle_pitch: 0.1179, l_ankle_roll: -0.0677, r_hip_yaw: -0.1368, r_hip_roll: -0.057, r_hip_pitch: 0.5741, r_knee: 0.7107, r_ankle_pitch: 0.3381,
    r_ankle_roll: 0.0458}
- beat: 13.75
  pose: {head_pan: -0.0427, head_tilt: -0.1671, l_shoulder_pitch: 0.758, l_shoulder_roll: 0.7264, l_elbow: 1.1104, r_shoulder_pitch: 1.6571, r_shoulder_roll: -0.1768, r_elbow: 1.945, l_hip_yaw: -0.102,
    l_hip_roll: 0.0518, l_hip_pitch: 0.6389, l_knee: 0.5462, l_ankle_pitch: 0.1151, l_ankle_roll: -0.0664, r_hip_yaw: -0.1253, r_hip_roll: -0.0588, r_hip_pitch: 0.5851, r_knee: 0.7077, r_ankle_pitch: 0.3306,
    r_ankle_roll: 0.0466}
- beat: 13.875
  pose: {head_pan: -0.0441, head_tilt: -0.1661, l_shoulder_pitch: 0.7683, l_shoulder_roll: 0.7223, l_elbow: 1.1095, r_shoulder_pitch: 1.6627, r_shoulder_roll: -0.1795, r_elbow: 1.9467, l_hip_yaw: -0.094,
    l_hip_roll: 0.0489, l_hip_pitch: 0.6424, l_knee: 0.5447, l_ankle_pitch: 0.1138, l_ankle_roll: -0.0651, r_hip_yaw: -0.1176, r_hip_roll: -0.0612, r_hip_pitch: 0.5917, r_knee: 0.7064, r_ankle_pitch: 0.3263,
    r_ankle_roll: 0.0476}
- beat: 14
  pose: {head_pan: -0.0451, head_tilt: -0.1656, l_shoulder_pitch: 0.7737, l_shoulder_roll: 0.7208, l_elbow: 1.1092, r_shoulder_pitch: 1.666, r_shoulder_roll: -0.1799, r_elbow: 1.9477, l_hip_yaw: -0.089,
    l_hip_roll: 0.0474, l_hip_pitch: 0.6442, l_knee: 0.5442, l_ankle_pitch: 0.1134, l_ankle_roll: -0.0644, r_hip_yaw: -0.1128, r_hip_roll: -0.0625, r_hip_pitch: 0.5951, r_knee: 0.7053, r_ankle_pitch: 0.3238,
    r_ankle_roll: 0.0481}
- beat: 14.125
  pose: {head_pan: -0.0462, head_tilt: -0.1647, l_shoulder_pitch: 0.7786, l_shoulder_roll: 0.7204, l_elbow: 1.1099, r_shoulder_pitch: 1.6696, r_shoulder_roll: -0.1793, r_elbow: 1.9489, l_hip_yaw: -0.0839,
    l_hip_roll: 0.0464, l_hip_pitch: 0.6457, l_knee: 0.5441, l_ankle_pitch: 0.1133, l_ankle_roll: -0.0639, r_hip_yaw: -0.1078, r_hip_roll: -0.0633, r_hip_pitch: 0.5979, r_knee: 0.7039, r_ankle_pitch: 0.3212,
    r_ankle_roll: 0.0484}
- beat: 14.25
  pose: {head_pan: -0.0481, head_tilt: -0.1625, l_shoulder_pitch: 0.7872, l_shoulder_roll: 0.7212, l_elbow: 1.1124, r_shoulder_pitch: 1.6771, r_shoulder_roll: -0.1769, r_elbow: 1.9515, l_hip_yaw: -0.0751,
    l_hip_roll: 0.0453, l_hip_pitch: 0.6481, l_knee: 0.5445, l_ankle_pitch: 0.1137, l_ankle_roll: -0.0634, r_hip_yaw: -0.0992, r_hip_roll: -0.0641, r_hip_pitch: 0.6018, r_knee: 0.7011, r_ankle_pitch: 0.3168,
    r_ankle_roll: 0.0486}
- beat: 14.375
  pose: {head_pan: -0.0509, head_tilt: -0.159, l_shoulder_pitch: 0.804, l_shoulder_roll: 0.7256, l_elbow: 1.1193, r_shoulder_pitch: 1.6931, r_shoulder_roll: -0.1709, r_elbow: 1.9554, l_hip_yaw: -0.0609,
    l_hip_roll: 0.0445, l_hip_pitch: 0.6509, l_knee: 0.5462, l_ankle_pitch: 0.1153, l_ankle_roll: -0.0629, r_hip_yaw: -0.0853, r_hip_roll: -0.0644, r_hip_pitch: 0.6059, r_knee: 0.6958, r_ankle_pitch: 0.3102,
    r_ankle_roll: 0.0487}
- beat: 14.5
  pose: {head_pan: -0.0535, head_tilt: -0.1595, l_shoulder_pitch: 0.8249, l_shoulder_roll: 0.7308, l_elbow: 1.1279, r_shoulder_pitch: 1.707, r_shoulder_roll: -0.163, r_elbow: 1.9541, l_hip_yaw: -0.042,
    l_hip_roll: 0.0418, l_hip_pitch: 0.6487, l_knee: 0.5509, l_ankle_pitch: 0.1211, l_ankle_roll: -0.0616, r_hip_yaw: -0.0661, r_hip_roll: -0.0667, r_hip_pitch: 0.6052, r_knee: 0.69, r_ankle_pitch: 0.304,
    r_ankle_roll: 0.0495}
- beat: 14.625
  pose: {head_pan: -0.0541, head_tilt: -0.1613, l_shoulder_pitch: 0.8285, l_shoulder_roll: 0.7303, l_elbow: 1.133, r_shoulder_pitch: 1.7076, r_shoulder_roll: -0.1636, r_elbow: 1.9492, l_hip_yaw: -0.0235,
    l_hip_roll: 0.0323, l_hip_pitch: 0.6369, l_knee: 0.5568, l_ankle_pitch: 0.131, l_ankle_roll: -0.0579, r_hip_yaw: -0.0467, r_hip_roll: -0.0761, r_hip_pitch: 0.5972, r_knee: 0.689, r_ankle_pitch: 0.3035,
    r_ankle_roll: 0.053}
- beat: 14.75
  pose: {head_pan: -0.0537, head_tilt: -0.1608, l_shoulder_pitch: 0.8222, l_shoulder_roll: 0.7213, l_elbow: 1.1271, r_shoulder_pitch: 1.7039, r_shoulder_roll: -0.1731, r_elbow: 1.9447, l_hip_yaw: -0.014,
    l_hip_roll: 0.0169, l_hip_pitch: 0.624, l_knee: 0.5575, l_ankle_pitch: 0.1371, l_ankle_roll: -0.052, r_hip_yaw: -0.0365, r_hip_roll: -0.0918, r_hip_pitch: 0.5919, r_knee: 0.6955, r_ankle_pitch: 0.308,
    r_ankle_roll: 0.059}
- beat: 14.875
  pose: {head_pan: -0.0533, head_tilt: -0.1605, l_shoulder_pitch: 0.821, l_shoulder_roll: 0.7132, l_elbow: 1.1152, r_shoulder_pitch: 1.7001, r_shoulder_roll: -0.178, r_elbow: 1.9377, l_hip_yaw: -0.0111,
    l_hip_roll: 0.0044, l_hip_pitch: 0.6166, l_knee: 0.5552, l_ankle_pitch: 0.1385, l_ankle_roll: -0.0474, r_hip_yaw: -0.0332, r_hip_roll: -0.1045, r_hip_pitch: 0.5915, r_knee: 0.7025, r_ankle_pitch: 0.312,
    r_ankle_roll: 0.0637}
- beat: 15
  pose: {head_pan: -0.053, head_tilt: -0.1607, l_shoulder_pitch: 0.8242, l_shoulder_roll: 0.7091, l_elbow: 1.1041, r_shoulder_pitch: 1.6972, r_shoulder_roll: -0.1784, r_elbow: 1.9309, l_hip_yaw: -0.0105,
    l_hip_roll: -0.003, l_hip_pitch: 0.6135, l_knee: 0.5529, l_ankle_pitch: 0.1381, l_ankle_roll: -0.0447, r_hip_yaw: -0.0326, r_hip_roll: -0.1121, r_hip_pitch: 0.5928, r_knee: 0.7071, r_ankle_pitch: 0.3143,
    r_ankle_roll: 0.0665}
- beat: 15.125
  pose: {head_pan: -0.0527, head_tilt: -0.161, l_shoulder_pitch: 0.8295, l_shoulder_roll: 0.7058, l_elbow: 1.0917, r_shoulder_pitch: 1.6942, r_shoulder_roll: -0.1776, r_elbow: 1.9233, l_hip_yaw: -0.0102,
    l_hip_roll: -0.0099, l_hip_pitch: 0.611, l_knee: 0.5505, l_ankle_pitch: 0.1374, l_ankle_roll: -0.0423, r_hip_yaw: -0.0322, r_hip_roll: -0.1192, r_hip_pitch: 0.5946, r_knee: 0.7116, r_ankle_pitch: 0.3164,
    r_ankle_roll: 0.0691}
- beat: 15.25
  pose: {head_pan: -0.0523, head_tilt: -0.1617, l_shoulder_pitch: 0.8438, l_shoulder_roll: 0.7029, l_elbow: 1.0692, r_shoulder_pitch: 1.6889, r_shoulder_roll: -0.1732, r_elbow: 1.9098, l_hip_yaw: -0.0103,
    l_hip_roll: -0.0195, l_hip_pitch: 0.6085, l_knee: 0.5466, l_ankle_pitch: 0.1357, l_ankle_roll: -0.0391, r_hip_yaw: -0.0324, r_hip_roll: -0.129, r_hip_pitch: 0.5982, r_knee: 0.7181, r_ankle_pitch: 0.319,
    r_ankle_roll: 0.0726}
- beat: 15.375
  pose: {head_pan: -0.0514, head_tilt: -0.1631, l_shoulder_pitch: 0.8668, l_shoulder_roll: 0.704, l_elbow: 1.044, r_shoulder_pitch: 1.6836, r_shoulder_roll: -0.1634, r_elbow: 1.8956, l_hip_yaw: -0.0096,
    l_hip_roll: -0.0289, l_hip_pitch: 0.6073, l_knee: 0.5423, l_ankle_pitch: 0.1332, l_ankle_roll: -0.036, r_hip_yaw: -0.0319, r_hip_roll: -0.1387, r_hip_pitch: 0.6036, r_knee: 0.7243, r_ankle_pitch: 0.3208,
    r_ankle_roll: 0.076}
- beat: 15.5
  pose: {head_pan: -0.0504, head_tilt: -0.1646, l_shoulder_pitch: 0.8735, l_shoulder_roll: 0.7096, l_elbow: 1.0427, r_shoulder_pitch: 1.6827, r_shoulder_roll: -0.1532, r_elbow: 1.8954, l_hip_yaw: -0.003,
    l_hip_roll: -0.034, l_hip_pitch: 0.6097, l_knee: 0.5401, l_ankle_pitch: 0.1317, l_ankle_roll: -0.0343, r_hip_yaw: -0.0256, r_hip_roll: -0.1438, r_hip_pitch: 0.6103, r_knee: 0.7249, r_ankle_pitch: 0.3179,
    r_ankle_roll: 0.0777}
- beat: 15.625
  pose: {head_pan: -0.0513, head_tilt: -0.1644, l_shoulder_pitch: 0.8696, l_shoulder_roll: 0.7086, l_elbow: 1.0454, r_shoulder_pitch: 1.6828, r_shoulder_roll: -0.1506, r_elbow: 1.8987, l_hip_yaw: 0.008,
    l_hip_roll: -0.0342, l_hip_pitch: 0.6156, l_knee: 0.54, l_ankle_pitch: 0.1309, l_ankle_roll: -0.0341, r_hip_yaw: -0.0152, r_hip_roll: -0.1438, r_hip_pitch: 0.6176, r_knee: 0.7198, r_ankle_pitch: 0.3107,
    r_ankle_roll: 0.0779}
- beat: 15.75
  pose: {head_pan: -0.0525, head_tilt: -0.1622, l_shoulder_pitch: 0.8739, l_shoulder_roll: 0.7041, l_elbow: 1.0348, r_shoulder_pitch: 1.6862, r_shoulder_roll: -0.151, r_elbow: 1.8955, l_hip_yaw: 0.015,
    l_hip_roll: -0.0331, l_hip_pitch: 0.6212, l_knee: 0.5399, l_ankle_pitch: 0.1296, l_ankle_roll: -0.0344, r_hip_yaw: -0.0086, r_hip_roll: -0.1425, r_hip_pitch: 0.6235, r_knee: 0.7153, r_ankle_pitch: 0.3047,
    r_ankle_roll: 0.0775}
- beat: 15.875
  pose: {head_pan: -0.053, head_tilt: -0.1606, l_shoulder_pitch: 0.8792, l_shoulder_roll: 0.7022, l_elbow: 1.0241, r_shoulder_pitch: 1.6895, r_shoulder_roll: -0.1495, r_elbow: 1.8902, l_hip_yaw: 0.0179,
    l_hip_roll: -0.0329, l_hip_pitch: 0.6241, l_knee: 0.5394, l_ankle_pitch: 0.1285, l_ankle_roll: -0.0344, r_hip_yaw: -0.0059, r_hip_roll: -0.1423, r_hip_pitch: 0.6269, r_knee: 0.7135, r_ankle_pitch: 0.302,
    r_ankle_roll: 0.0775}
- beat: 16
  pose: {head_pan: -0.0532, head_tilt: -0.1597, l_shoulder_pitch: 0.8823, l_shoulder_roll: 0.7017, l_elbow: 1.0179, r_shoulder_pitch: 1.6913, r_shoulder_roll: -0.148, r_elbow: 1.8865, l_hip_yaw: 0.019,
    l_hip_roll: -0.0331, l_hip_pitch: 0.6253, l_knee: 0.539, l_ankle_pitch: 0.128, l_ankle_roll: -0.0344, r_hip_yaw: -0.0049, r_hip_roll: -0.1424, r_hip_pitch: 0.6284, r_knee: 0.713, r_ankle_pitch: 0.301,
    r_ankle_roll: 0.0775}
