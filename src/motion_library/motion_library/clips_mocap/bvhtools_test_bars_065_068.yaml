# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_065_068
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 65-68, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0492, head_tilt: -0.1297, l_shoulder_pitch: 0.8101, l_shoulder_roll: 0.5459, l_elbow: 1.6767, r_shoulder_pitch: 1.7861, r_shoulder_roll: -0.2647, r_elbow: 2.0437, l_hip_yaw: -0.1855,
    l_hip_roll: 0.1389, l_hip_pitch: 0.801, l_knee: 0.8962, l_ankle_pitch: 0.4764, l_ankle_roll: -0.0284, r_hip_yaw: -0.1514, r_hip_roll: 0.2219, r_hip_pitch: 0.9409, r_knee: 0.3646, r_ankle_pitch: -0.189,
    r_ankle_roll: -0.118}
- beat: 0.125
  pose: {head_pan: -0.0492, head_tilt: -0.1299, l_shoulder_pitch: 0.81, l_shoulder_roll: 0.5489, l_elbow: 1.6751, r_shoulder_pitch: 1.7899, r_shoulder_roll: -0.2637, r_elbow: 2.0432, l_hip_yaw: -0.1886,
    l_hip_roll: 0.1461, l_hip_pitch: 0.7997, l_knee: 0.8982, l_ankle_pitch: 0.4777, l_ankle_roll: -0.0314, r_hip_yaw: -0.1548, r_hip_roll: 0.2286, r_hip_pitch: 0.9372, r_knee: 0.3651, r_ankle_pitch: -0.1865,
    r_ankle_roll: -0.1203}
- beat: 0.25
  pose: {head_pan: -0.0492, head_tilt: -0.1296, l_shoulder_pitch: 0.8101, l_shoulder_roll: 0.5551, l_elbow: 1.6726, r_shoulder_pitch: 1.7957, r_shoulder_roll: -0.2598, r_elbow: 2.0421, l_hip_yaw: -0.1922,
    l_hip_roll: 0.1552, l_hip_pitch: 0.7989, l_knee: 0.9008, l_ankle_pitch: 0.4791, l_ankle_roll: -0.0351, r_hip_yaw: -0.1588, r_hip_roll: 0.2371, r_hip_pitch: 0.9331, r_knee: 0.3655, r_ankle_pitch: -0.1838,
    r_ankle_roll: -0.1233}
- beat: 0.375
  pose: {head_pan: -0.0495, head_tilt: -0.1292, l_shoulder_pitch: 0.8135, l_shoulder_roll: 0.5667, l_elbow: 1.6688, r_shoulder_pitch: 1.7997, r_shoulder_roll: -0.2515, r_elbow: 2.0396, l_hip_yaw: -0.1946,
    l_hip_roll: 0.1634, l_hip_pitch: 0.7997, l_knee: 0.904, l_ankle_pitch: 0.4807, l_ankle_roll: -0.0386, r_hip_yaw: -0.1615, r_hip_roll: 0.2447, r_hip_pitch: 0.9305, r_knee: 0.3652, r_ankle_pitch: -0.1822,
    r_ankle_roll: -0.1261}
- beat: 0.5
  pose: {head_pan: -0.0501, head_tilt: -0.1304, l_shoulder_pitch: 0.8221, l_shoulder_roll: 0.5785, l_elbow: 1.6642, r_shoulder_pitch: 1.793, r_shoulder_roll: -0.2476, r_elbow: 2.0376, l_hip_yaw: -0.194,
    l_hip_roll: 0.164, l_hip_pitch: 0.7995, l_knee: 0.9047, l_ankle_pitch: 0.4812, l_ankle_roll: -0.0391, r_hip_yaw: -0.1609, r_hip_roll: 0.2453, r_hip_pitch: 0.9301, r_knee: 0.3652, r_ankle_pitch: -0.1822,
    r_ankle_roll: -0.1266}
- beat: 0.625
  pose: {head_pan: -0.0489, head_tilt: -0.1312, l_shoulder_pitch: 0.8304, l_shoulder_roll: 0.5849, l_elbow: 1.6599, r_shoulder_pitch: 1.7827, r_shoulder_roll: -0.2544, r_elbow: 2.0372, l_hip_yaw: -0.1917,
    l_hip_roll: 0.1561, l_hip_pitch: 0.7942, l_knee: 0.9007, l_ankle_pitch: 0.4806, l_ankle_roll: -0.036, r_hip_yaw: -0.1586, r_hip_roll: 0.238, r_hip_pitch: 0.9294, r_knee: 0.3669, r_ankle_pitch: -0.1818,
    r_ankle_roll: -0.1241}
- beat: 0.75
  pose: {head_pan: -0.0474, head_tilt: -0.131, l_shoulder_pitch: 0.8361, l_shoulder_roll: 0.585, l_elbow: 1.659, r_shoulder_pitch: 1.778, r_shoulder_roll: -0.2638, r_elbow: 2.0392, l_hip_yaw: -0.1873, l_hip_roll: 0.1463,
    l_hip_pitch: 0.7861, l_knee: 0.8967, l_ankle_pitch: 0.4813, l_ankle_roll: -0.0319, r_hip_yaw: -0.1542, r_hip_roll: 0.2291, r_hip_pitch: 0.9271, r_knee: 0.3693, r_ankle_pitch: -0.1808, r_ankle_roll: -0.1209}
- beat: 0.875
  pose: {head_pan: -0.0467, head_tilt: -0.1313, l_shoulder_pitch: 0.8386, l_shoulder_roll: 0.5833, l_elbow: 1.659, r_shoulder_pitch: 1.778, r_shoulder_roll: -0.2702, r_elbow: 2.0415, l_hip_yaw: -0.1828,
    l_hip_roll: 0.1391, l_hip_pitch: 0.779, l_knee: 0.8942, l_ankle_pitch: 0.4827, l_ankle_roll: -0.0289, r_hip_yaw: -0.1499, r_hip_roll: 0.2226, r_hip_pitch: 0.9245, r_knee: 0.3712, r_ankle_pitch: -0.1798,
    r_ankle_roll: -0.1185}
- beat: 1
  pose: {head_pan: -0.0465, head_tilt: -0.1319, l_shoulder_pitch: 0.8398, l_shoulder_roll: 0.5824, l_elbow: 1.6586, r_shoulder_pitch: 1.7788, r_shoulder_roll: -0.274, r_elbow: 2.043, l_hip_yaw: -0.1797,
    l_hip_roll: 0.1346, l_hip_pitch: 0.7743, l_knee: 0.8929, l_ankle_pitch: 0.4838, l_ankle_roll: -0.027, r_hip_yaw: -0.1468, r_hip_roll: 0.2186, r_hip_pitch: 0.9227, r_knee: 0.3725, r_ankle_pitch: -0.1791,
    r_ankle_roll: -0.117}
- beat: 1.125
  pose: {head_pan: -0.0463, head_tilt: -0.1327, l_shoulder_pitch: 0.8407, l_shoulder_roll: 0.5822, l_elbow: 1.6575, r_shoulder_pitch: 1.7803, r_shoulder_roll: -0.2776, r_elbow: 2.0448, l_hip_yaw: -0.1761,
    l_hip_roll: 0.1301, l_hip_pitch: 0.7694, l_knee: 0.8917, l_ankle_pitch: 0.4852, l_ankle_roll: -0.0251, r_hip_yaw: -0.1433, r_hip_roll: 0.2146, r_hip_pitch: 0.9207, r_knee: 0.3738, r_ankle_pitch: -0.1784,
    r_ankle_roll: -0.1155}
- beat: 1.25
  pose: {head_pan: -0.046, head_tilt: -0.1344, l_shoulder_pitch: 0.8423, l_shoulder_roll: 0.5838, l_elbow: 1.6542, r_shoulder_pitch: 1.7837, r_shoulder_roll: -0.2831, r_elbow: 2.0478, l_hip_yaw: -0.1693,
    l_hip_roll: 0.1224, l_hip_pitch: 0.7614, l_knee: 0.8901, l_ankle_pitch: 0.4878, l_ankle_roll: -0.0218, r_hip_yaw: -0.1366, r_hip_roll: 0.2077, r_hip_pitch: 0.9178, r_knee: 0.3758, r_ankle_pitch: -0.1775,
    r_ankle_roll: -0.1131}
- beat: 1.375
  pose: {head_pan: -0.0454, head_tilt: -0.1364, l_shoulder_pitch: 0.8459, l_shoulder_roll: 0.5911, l_elbow: 1.6454, r_shoulder_pitch: 1.7899, r_shoulder_roll: -0.2891, r_elbow: 2.0525, l_hip_yaw: -0.1561,
    l_hip_roll: 0.1093, l_hip_pitch: 0.7517, l_knee: 0.8889, l_ankle_pitch: 0.4921, l_ankle_roll: -0.0164, r_hip_yaw: -0.1233, r_hip_roll: 0.196, r_hip_pitch: 0.9155, r_knee: 0.3777, r_ankle_pitch: -0.1779,
    r_ankle_roll: -0.109}
- beat: 1.5
  pose: {head_pan: -0.0456, head_tilt: -0.1373, l_shoulder_pitch: 0.8617, l_shoulder_roll: 0.6037, l_elbow: 1.6257, r_shoulder_pitch: 1.7972, r_shoulder_roll: -0.2914, r_elbow: 2.0577, l_hip_yaw: -0.1344,
    l_hip_roll: 0.0895, l_hip_pitch: 0.7435, l_knee: 0.8891, l_ankle_pitch: 0.4979, l_ankle_roll: -0.0085, r_hip_yaw: -0.1013, r_hip_roll: 0.1781, r_hip_pitch: 0.917, r_knee: 0.3784, r_ankle_pitch: -0.1819,
    r_ankle_roll: -0.103}
- beat: 1.625
  pose: {head_pan: -0.0483, head_tilt: -0.1375, l_shoulder_pitch: 0.897, l_shoulder_roll: 0.6188, l_elbow: 1.593, r_shoulder_pitch: 1.8111, r_shoulder_roll: -0.2911, r_elbow: 2.0638, l_hip_yaw: -0.1064,
    l_hip_roll: 0.0611, l_hip_pitch: 0.7393, l_knee: 0.8887, l_ankle_pitch: 0.5029, l_ankle_roll: 0.0027, r_hip_yaw: -0.0725, r_hip_roll: 0.1518, r_hip_pitch: 0.9248, r_knee: 0.3773, r_ankle_pitch: -0.1904,
    r_ankle_roll: -0.0941}
- beat: 1.75
  pose: {head_pan: -0.0522, head_tilt: -0.1383, l_shoulder_pitch: 0.9312, l_shoulder_roll: 0.6255, l_elbow: 1.5642, r_shoulder_pitch: 1.825, r_shoulder_roll: -0.2932, r_elbow: 2.068, l_hip_yaw: -0.0823,
    l_hip_roll: 0.032, l_hip_pitch: 0.7392, l_knee: 0.8862, l_ankle_pitch: 0.5047, l_ankle_roll: 0.014, r_hip_yaw: -0.0476, r_hip_roll: 0.1242, r_hip_pitch: 0.936, r_knee: 0.3754, r_ankle_pitch: -0.2003,
    r_ankle_roll: -0.0844}
- beat: 1.875
  pose: {head_pan: -0.0548, head_tilt: -0.1396, l_shoulder_pitch: 0.9491, l_shoulder_roll: 0.6216, l_elbow: 1.55, r_shoulder_pitch: 1.8297, r_shoulder_roll: -0.2966, r_elbow: 2.0684, l_hip_yaw: -0.0685,
    l_hip_roll: 0.0124, l_hip_pitch: 0.7388, l_knee: 0.8829, l_ankle_pitch: 0.5046, l_ankle_roll: 0.0218, r_hip_yaw: -0.0333, r_hip_roll: 0.1053, r_hip_pitch: 0.9435, r_knee: 0.3745, r_ankle_pitch: -0.2063,
    r_ankle_roll: -0.0775}
- beat: 2
  pose: {head_pan: -0.0562, head_tilt: -0.14, l_shoulder_pitch: 0.957, l_shoulder_roll: 0.6167, l_elbow: 1.5442, r_shoulder_pitch: 1.8312, r_shoulder_roll: -0.2988, r_elbow: 2.0679, l_hip_yaw: -0.061, l_hip_roll: 0.0011,
    l_hip_pitch: 0.7385, l_knee: 0.8806, l_ankle_pitch: 0.5044, l_ankle_roll: 0.0263, r_hip_yaw: -0.0256, r_hip_roll: 0.0943, r_hip_pitch: 0.9477, r_knee: 0.3741, r_ankle_pitch: -0.2097, r_ankle_roll: -0.0734}
- beat: 2.125
  pose: {head_pan: -0.0575, head_tilt: -0.1399, l_shoulder_pitch: 0.9627, l_shoulder_roll: 0.6107, l_elbow: 1.5408, r_shoulder_pitch: 1.8324, r_shoulder_roll: -0.3007, r_elbow: 2.0671, l_hip_yaw: -0.054,
    l_hip_roll: -0.0094, l_hip_pitch: 0.7385, l_knee: 0.8787, l_ankle_pitch: 0.5042, l_ankle_roll: 0.0304, r_hip_yaw: -0.0184, r_hip_roll: 0.084, r_hip_pitch: 0.9518, r_knee: 0.3735, r_ankle_pitch: -0.2129,
    r_ankle_roll: -0.0695}
- beat: 2.25
  pose: {head_pan: -0.0595, head_tilt: -0.1389, l_shoulder_pitch: 0.9704, l_shoulder_roll: 0.6003, l_elbow: 1.5378, r_shoulder_pitch: 1.8344, r_shoulder_roll: -0.3029, r_elbow: 2.0655, l_hip_yaw: -0.0428,
    l_hip_roll: -0.0248, l_hip_pitch: 0.7397, l_knee: 0.8771, l_ankle_pitch: 0.5046, l_ankle_roll: 0.0366, r_hip_yaw: -0.0067, r_hip_roll: 0.0689, r_hip_pitch: 0.9584, r_knee: 0.3721, r_ankle_pitch: -0.2184,
    r_ankle_roll: -0.0638}
- beat: 2.375
  pose: {head_pan: -0.0621, head_tilt: -0.1371, l_shoulder_pitch: 0.9838, l_shoulder_roll: 0.5883, l_elbow: 1.5339, r_shoulder_pitch: 1.8395, r_shoulder_roll: -0.3045, r_elbow: 2.0636, l_hip_yaw: -0.0264,
    l_hip_roll: -0.0402, l_hip_pitch: 0.7448, l_knee: 0.8809, l_ankle_pitch: 0.5078, l_ankle_roll: 0.0429, r_hip_yaw: 0.0102, r_hip_roll: 0.0537, r_hip_pitch: 0.9672, r_knee: 0.3686, r_ankle_pitch: -0.2266,
    r_ankle_roll: -0.0579}
- beat: 2.5
  pose: {head_pan: -0.0638, head_tilt: -0.1353, l_shoulder_pitch: 0.9991, l_shoulder_roll: 0.5858, l_elbow: 1.5258, r_shoulder_pitch: 1.8518, r_shoulder_roll: -0.3048, r_elbow: 2.0629, l_hip_yaw: -0.0092,
    l_hip_roll: -0.0486, l_hip_pitch: 0.7513, l_knee: 0.8904, l_ankle_pitch: 0.5142, l_ankle_roll: 0.0464, r_hip_yaw: 0.0278, r_hip_roll: 0.0454, r_hip_pitch: 0.9736, r_knee: 0.3645, r_ankle_pitch: -0.2341,
    r_ankle_roll: -0.0546}
- beat: 2.625
  pose: {head_pan: -0.0661, head_tilt: -0.1328, l_shoulder_pitch: 0.9998, l_shoulder_roll: 0.5954, l_elbow: 1.5218, r_shoulder_pitch: 1.8659, r_shoulder_roll: -0.3031, r_elbow: 2.064, l_hip_yaw: 0.0047,
    l_hip_roll: -0.0531, l_hip_pitch: 0.7545, l_knee: 0.8982, l_ankle_pitch: 0.5203, l_ankle_roll: 0.0482, r_hip_yaw: 0.0419, r_hip_roll: 0.0409, r_hip_pitch: 0.9769, r_knee: 0.3618, r_ankle_pitch: -0.2388,
    r_ankle_roll: -0.0529}
- beat: 2.75
  pose: {head_pan: -0.0685, head_tilt: -0.1309, l_shoulder_pitch: 0.9955, l_shoulder_roll: 0.6049, l_elbow: 1.5173, r_shoulder_pitch: 1.8702, r_shoulder_roll: -0.303, r_elbow: 2.0655, l_hip_yaw: 0.0136,
    l_hip_roll: -0.056, l_hip_pitch: 0.7551, l_knee: 0.9025, l_ankle_pitch: 0.5243, l_ankle_roll: 0.0492, r_hip_yaw: 0.0508, r_hip_roll: 0.038, r_hip_pitch: 0.9782, r_knee: 0.3606, r_ankle_pitch: -0.2411,
    r_ankle_roll: -0.0518}
- beat: 2.875
  pose: {head_pan: -0.0697, head_tilt: -0.1294, l_shoulder_pitch: 0.9928, l_shoulder_roll: 0.6084, l_elbow: 1.5134, r_shoulder_pitch: 1.8703, r_shoulder_roll: -0.3038, r_elbow: 2.0669, l_hip_yaw: 0.0187,
    l_hip_roll: -0.0583, l_hip_pitch: 0.7545, l_knee: 0.9042, l_ankle_pitch: 0.5263, l_ankle_roll: 0.0501, r_hip_yaw: 0.0558, r_hip_roll: 0.0356, r_hip_pitch: 0.9786, r_knee: 0.3602, r_ankle_pitch: -0.2422,
    r_ankle_roll: -0.0509}
- beat: 3
  pose: {head_pan: -0.0704, head_tilt: -0.1283, l_shoulder_pitch: 0.9914, l_shoulder_roll: 0.6086, l_elbow: 1.5114, r_shoulder_pitch: 1.8696, r_shoulder_roll: -0.3046, r_elbow: 2.068, l_hip_yaw: 0.0217,
    l_hip_roll: -0.0601, l_hip_pitch: 0.7539, l_knee: 0.9048, l_ankle_pitch: 0.5273, l_ankle_roll: 0.0508, r_hip_yaw: 0.0588, r_hip_roll: 0.0338, r_hip_pitch: 0.9789, r_knee: 0.3601, r_ankle_pitch: -0.2428,
    r_ankle_roll: -0.0502}
- beat: 3.125
  pose: {head_pan: -0.0711, head_tilt: -0.1273, l_shoulder_pitch: 0.9906, l_shoulder_roll: 0.6081, l_elbow: 1.5096, r_shoulder_pitch: 1.8688, r_shoulder_roll: -0.3054, r_elbow: 2.0692, l_hip_yaw: 0.0248,
    l_hip_roll: -0.0621, l_hip_pitch: 0.7534, l_knee: 0.9054, l_ankle_pitch: 0.5284, l_ankle_roll: 0.0516, r_hip_yaw: 0.0618, r_hip_roll: 0.0318, r_hip_pitch: 0.9792, r_knee: 0.3599, r_ankle_pitch: -0.2434,
    r_ankle_roll: -0.0494}
- beat: 3.25
  pose: {head_pan: -0.0726, head_tilt: -0.126, l_shoulder_pitch: 0.9915, l_shoulder_roll: 0.6048, l_elbow: 1.507, r_shoulder_pitch: 1.867, r_shoulder_roll: -0.307, r_elbow: 2.0715, l_hip_yaw: 0.0304, l_hip_roll: -0.0658,
    l_hip_pitch: 0.7527, l_knee: 0.9066, l_ankle_pitch: 0.5303, l_ankle_roll: 0.0531, r_hip_yaw: 0.0675, r_hip_roll: 0.0281, r_hip_pitch: 0.98, r_knee: 0.3595, r_ankle_pitch: -0.2448, r_ankle_roll: -0.0478}
- beat: 3.375
  pose: {head_pan: -0.0755, head_tilt: -0.1252, l_shoulder_pitch: 1.0015, l_shoulder_roll: 0.5953, l_elbow: 1.5012, r_shoulder_pitch: 1.8631, r_shoulder_roll: -0.3101, r_elbow: 2.0748, l_hip_yaw: 0.0408,
    l_hip_roll: -0.0717, l_hip_pitch: 0.752, l_knee: 0.9099, l_ankle_pitch: 0.5341, l_ankle_roll: 0.0556, r_hip_yaw: 0.0777, r_hip_roll: 0.022, r_hip_pitch: 0.9815, r_knee: 0.3586, r_ankle_pitch: -0.2476,
    r_ankle_roll: -0.0452}
- beat: 3.5
  pose: {head_pan: -0.0787, head_tilt: -0.126, l_shoulder_pitch: 1.0244, l_shoulder_roll: 0.5775, l_elbow: 1.4887, r_shoulder_pitch: 1.8604, r_shoulder_roll: -0.314, r_elbow: 2.0774, l_hip_yaw: 0.0555,
    l_hip_roll: -0.0793, l_hip_pitch: 0.7471, l_knee: 0.9132, l_ankle_pitch: 0.5398, l_ankle_roll: 0.0588, r_hip_yaw: 0.0921, r_hip_roll: 0.0142, r_hip_pitch: 0.9809, r_knee: 0.3586, r_ankle_pitch: -0.2497,
    r_ankle_roll: -0.0416}
- beat: 3.625
  pose: {head_pan: -0.081, head_tilt: -0.1272, l_shoulder_pitch: 1.0407, l_shoulder_roll: 0.5626, l_elbow: 1.4808, r_shoulder_pitch: 1.8663, r_shoulder_roll: -0.3128, r_elbow: 2.0781, l_hip_yaw: 0.0721,
    l_hip_roll: -0.0895, l_hip_pitch: 0.7333, l_knee: 0.911, l_ankle_pitch: 0.5453, l_ankle_roll: 0.0628, r_hip_yaw: 0.1079, r_hip_roll: 0.0037, r_hip_pitch: 0.9762, r_knee: 0.3614, r_ankle_pitch: -0.2488,
    r_ankle_roll: -0.037}
- beat: 3.75
  pose: {head_pan: -0.0817, head_tilt: -0.1286, l_shoulder_pitch: 1.0435, l_shoulder_roll: 0.5634, l_elbow: 1.4807, r_shoulder_pitch: 1.8744, r_shoulder_roll: -0.3044, r_elbow: 2.0769, l_hip_yaw: 0.0879,
    l_hip_roll: -0.1004, l_hip_pitch: 0.7178, l_knee: 0.9062, l_ankle_pitch: 0.5496, l_ankle_roll: 0.0667, r_hip_yaw: 0.1228, r_hip_roll: -0.0078, r_hip_pitch: 0.9715, r_knee: 0.3648, r_ankle_pitch: -0.2473,
    r_ankle_roll: -0.0323}
- beat: 3.875
  pose: {head_pan: -0.0817, head_tilt: -0.13, l_shoulder_pitch: 1.0424, l_shoulder_roll: 0.5708, l_elbow: 1.4816, r_shoulder_pitch: 1.8795, r_shoulder_roll: -0.2974, r_elbow: 2.0766, l_hip_yaw: 0.0989,
    l_hip_roll: -0.1086, l_hip_pitch: 0.7078, l_knee: 0.9025, l_ankle_pitch: 0.5522, l_ankle_roll: 0.0695, r_hip_yaw: 0.1333, r_hip_roll: -0.0164, r_hip_pitch: 0.9689, r_knee: 0.367, r_ankle_pitch: -0.2466,
    r_ankle_roll: -0.0289}
- beat: 4
  pose: {head_pan: -0.0816, head_tilt: -0.1311, l_shoulder_pitch: 1.0416, l_shoulder_roll: 0.5772, l_elbow: 1.4819, r_shoulder_pitch: 1.8817, r_shoulder_roll: -0.2935, r_elbow: 2.0767, l_hip_yaw: 0.1056,
    l_hip_roll: -0.1138, l_hip_pitch: 0.7026, l_knee: 0.9005, l_ankle_pitch: 0.5537, l_ankle_roll: 0.0712, r_hip_yaw: 0.1397, r_hip_roll: -0.0219, r_hip_pitch: 0.968, r_knee: 0.368, r_ankle_pitch: -0.2465,
    r_ankle_roll: -0.0267}
- beat: 4.125
  pose: {head_pan: -0.0814, head_tilt: -0.1323, l_shoulder_pitch: 1.0408, l_shoulder_roll: 0.5844, l_elbow: 1.482, r_shoulder_pitch: 1.8833, r_shoulder_roll: -0.2899, r_elbow: 2.0769, l_hip_yaw: 0.1122,
    l_hip_roll: -0.1191, l_hip_pitch: 0.6979, l_knee: 0.8987, l_ankle_pitch: 0.5551, l_ankle_roll: 0.073, r_hip_yaw: 0.146, r_hip_roll: -0.0275, r_hip_pitch: 0.9675, r_knee: 0.3688, r_ankle_pitch: -0.2467,
    r_ankle_roll: -0.0245}
- beat: 4.25
  pose: {head_pan: -0.0809, head_tilt: -0.135, l_shoulder_pitch: 1.0399, l_shoulder_roll: 0.5971, l_elbow: 1.482, r_shoulder_pitch: 1.8835, r_shoulder_roll: -0.2849, r_elbow: 2.0764, l_hip_yaw: 0.1227,
    l_hip_roll: -0.1282, l_hip_pitch: 0.6927, l_knee: 0.8964, l_ankle_pitch: 0.5571, l_ankle_roll: 0.0761, r_hip_yaw: 0.1561, r_hip_roll: -0.0374, r_hip_pitch: 0.9681, r_knee: 0.3695, r_ankle_pitch: -0.2481,
    r_ankle_roll: -0.0207}
- beat: 4.375
  pose: {head_pan: -0.0792, head_tilt: -0.1398, l_shoulder_pitch: 1.0365, l_shoulder_roll: 0.6146, l_elbow: 1.4841, r_shoulder_pitch: 1.8795, r_shoulder_roll: -0.2779, r_elbow: 2.0729, l_hip_yaw: 0.1368,
    l_hip_roll: -0.1428, l_hip_pitch: 0.6904, l_knee: 0.8947, l_ankle_pitch: 0.5592, l_ankle_roll: 0.0811, r_hip_yaw: 0.1701, r_hip_roll: -0.0531, r_hip_pitch: 0.9725, r_knee: 0.3686, r_ankle_pitch: -0.2523,
    r_ankle_roll: -0.0145}
- beat: 4.5
  pose: {head_pan: -0.0768, head_tilt: -0.1448, l_shoulder_pitch: 1.0319, l_shoulder_roll: 0.6266, l_elbow: 1.4927, r_shoulder_pitch: 1.8724, r_shoulder_roll: -0.2721, r_elbow: 2.0663, l_hip_yaw: 0.146,
    l_hip_roll: -0.1581, l_hip_pitch: 0.699, l_knee: 0.8962, l_ankle_pitch: 0.5593, l_ankle_roll: 0.0866, r_hip_yaw: 0.1796, r_hip_roll: -0.0695, r_hip_pitch: 0.9832, r_knee: 0.3646, r_ankle_pitch: -0.2603,
    r_ankle_roll: -0.0081}
- beat: 4.625
  pose: {head_pan: -0.0739, head_tilt: -0.1465, l_shoulder_pitch: 1.0325, l_shoulder_roll: 0.6296, l_elbow: 1.5035, r_shoulder_pitch: 1.866, r_shoulder_roll: -0.2662, r_elbow: 2.055, l_hip_yaw: 0.1404,
    l_hip_roll: -0.1669, l_hip_pitch: 0.7171, l_knee: 0.8983, l_ankle_pitch: 0.5545, l_ankle_roll: 0.0899, r_hip_yaw: 0.175, r_hip_roll: -0.0786, r_hip_pitch: 0.9965, r_knee: 0.3592, r_ankle_pitch: -0.2683,
    r_ankle_roll: -0.0048}
- beat: 4.75
  pose: {head_pan: -0.0714, head_tilt: -0.1448, l_shoulder_pitch: 1.0351, l_shoulder_roll: 0.6266, l_elbow: 1.5133, r_shoulder_pitch: 1.859, r_shoulder_roll: -0.2625, r_elbow: 2.0475, l_hip_yaw: 0.1248,
    l_hip_roll: -0.1676, l_hip_pitch: 0.7347, l_knee: 0.8983, l_ankle_pitch: 0.5468, l_ankle_roll: 0.0904, r_hip_yaw: 0.1605, r_hip_roll: -0.079, r_hip_pitch: 1.007, r_knee: 0.3551, r_ankle_pitch: -0.273,
    r_ankle_roll: -0.0051}
- beat: 4.875
  pose: {head_pan: -0.0701, head_tilt: -0.1429, l_shoulder_pitch: 1.0375, l_shoulder_roll: 0.6234, l_elbow: 1.5199, r_shoulder_pitch: 1.8531, r_shoulder_roll: -0.2621, r_elbow: 2.0457, l_hip_yaw: 0.1112,
    l_hip_roll: -0.164, l_hip_pitch: 0.7469, l_knee: 0.8986, l_ankle_pitch: 0.5412, l_ankle_roll: 0.0893, r_hip_yaw: 0.1478, r_hip_roll: -0.0749, r_hip_pitch: 1.0128, r_knee: 0.3526, r_ankle_pitch: -0.275,
    r_ankle_roll: -0.007}
- beat: 5
  pose: {head_pan: -0.0695, head_tilt: -0.1417, l_shoulder_pitch: 1.039, l_shoulder_roll: 0.6217, l_elbow: 1.5239, r_shoulder_pitch: 1.8495, r_shoulder_roll: -0.2623, r_elbow: 2.0454, l_hip_yaw: 0.1025,
    l_hip_roll: -0.1604, l_hip_pitch: 0.7542, l_knee: 0.8992, l_ankle_pitch: 0.5379, l_ankle_roll: 0.088, r_hip_yaw: 0.1397, r_hip_roll: -0.0709, r_hip_pitch: 1.0158, r_knee: 0.3512, r_ankle_pitch: -0.2759,
    r_ankle_roll: -0.0088}
- beat: 5.125
  pose: {head_pan: -0.069, head_tilt: -0.1405, l_shoulder_pitch: 1.0404, l_shoulder_roll: 0.6207, l_elbow: 1.5278, r_shoulder_pitch: 1.846, r_shoulder_roll: -0.2627, r_elbow: 2.0455, l_hip_yaw: 0.0936,
    l_hip_roll: -0.1555, l_hip_pitch: 0.7616, l_knee: 0.9002, l_ankle_pitch: 0.5349, l_ankle_roll: 0.0863, r_hip_yaw: 0.1312, r_hip_roll: -0.0656, r_hip_pitch: 1.0184, r_knee: 0.3498, r_ankle_pitch: -0.2765,
    r_ankle_roll: -0.0111}
- beat: 5.25
  pose: {head_pan: -0.0683, head_tilt: -0.1389, l_shoulder_pitch: 1.0421, l_shoulder_roll: 0.6208, l_elbow: 1.5339, r_shoulder_pitch: 1.8413, r_shoulder_roll: -0.2629, r_elbow: 2.0458, l_hip_yaw: 0.0784,
    l_hip_roll: -0.145, l_hip_pitch: 0.7738, l_knee: 0.9029, l_ankle_pitch: 0.5302, l_ankle_roll: 0.0825, r_hip_yaw: 0.1168, r_hip_roll: -0.0544, r_hip_pitch: 1.022, r_knee: 0.3475, r_ankle_pitch: -0.2771,
    r_ankle_roll: -0.0158}
- beat: 5.375
  pose: {head_pan: -0.0674, head_tilt: -0.1382, l_shoulder_pitch: 1.0428, l_shoulder_roll: 0.6254, l_elbow: 1.5415, r_shoulder_pitch: 1.8377, r_shoulder_roll: -0.2619, r_elbow: 2.0455, l_hip_yaw: 0.0555,
    l_hip_roll: -0.1231, l_hip_pitch: 0.7914, l_knee: 0.9093, l_ankle_pitch: 0.5247, l_ankle_roll: 0.0743, r_hip_yaw: 0.0949, r_hip_roll: -0.0315, r_hip_pitch: 1.0248, r_knee: 0.3445, r_ankle_pitch: -0.2764,
    r_ankle_roll: -0.0253}
- beat: 5.5
  pose: {head_pan: -0.0664, head_tilt: -0.1405, l_shoulder_pitch: 1.0433, l_shoulder_roll: 0.633, l_elbow: 1.5449, r_shoulder_pitch: 1.8351, r_shoulder_roll: -0.2611, r_elbow: 2.0431, l_hip_yaw: 0.0279,
    l_hip_roll: -0.0889, l_hip_pitch: 0.8095, l_knee: 0.9189, l_ankle_pitch: 0.5199, l_ankle_roll: 0.0614, r_hip_yaw: 0.0681, r_hip_roll: 0.0037, r_hip_pitch: 1.0236, r_knee: 0.3419, r_ankle_pitch: -0.2729,
    r_ankle_roll: -0.0396}
- beat: 5.625
  pose: {head_pan: -0.0659, head_tilt: -0.1427, l_shoulder_pitch: 1.0485, l_shoulder_roll: 0.638, l_elbow: 1.5402, r_shoulder_pitch: 1.8311, r_shoulder_roll: -0.2634, r_elbow: 2.0399, l_hip_yaw: 0.0008,
    l_hip_roll: -0.0491, l_hip_pitch: 0.8232, l_knee: 0.9292, l_ankle_pitch: 0.5169, l_ankle_roll: 0.0461, r_hip_yaw: 0.0414, r_hip_roll: 0.044, r_hip_pitch: 1.0179, r_knee: 0.3405, r_ankle_pitch: -0.2666,
    r_ankle_roll: -0.0555}
- beat: 5.75
  pose: {head_pan: -0.0651, head_tilt: -0.1419, l_shoulder_pitch: 1.0592, l_shoulder_roll: 0.6437, l_elbow: 1.5344, r_shoulder_pitch: 1.8265, r_shoulder_roll: -0.2642, r_elbow: 2.0369, l_hip_yaw: -0.0175,
    l_hip_roll: -0.0147, l_hip_pitch: 0.8325, l_knee: 0.9402, l_ankle_pitch: 0.5172, l_ankle_roll: 0.0327, r_hip_yaw: 0.023, r_hip_roll: 0.0784, r_hip_pitch: 1.0112, r_knee: 0.3396, r_ankle_pitch: -0.2608,
    r_ankle_roll: -0.0688}
- beat: 5.875
  pose: {head_pan: -0.0638, head_tilt: -0.1402, l_shoulder_pitch: 1.0704, l_shoulder_roll: 0.6494, l_elbow: 1.5293, r_shoulder_pitch: 1.8239, r_shoulder_roll: -0.263, r_elbow: 2.0341, l_hip_yaw: -0.026,
    l_hip_roll: 0.0072, l_hip_pitch: 0.8366, l_knee: 0.9484, l_ankle_pitch: 0.5193, l_ankle_roll: 0.0241, r_hip_yaw: 0.0143, r_hip_roll: 0.1001, r_hip_pitch: 1.0057, r_knee: 0.3392, r_ankle_pitch: -0.2569,
    r_ankle_roll: -0.0771}
- beat: 6
  pose: {head_pan: -0.0626, head_tilt: -0.1388, l_shoulder_pitch: 1.078, l_shoulder_roll: 0.6532, l_elbow: 1.5256, r_shoulder_pitch: 1.823, r_shoulder_roll: -0.2618, r_elbow: 2.0323, l_hip_yaw: -0.03, l_hip_roll: 0.0196,
    l_hip_pitch: 0.8381, l_knee: 0.9533, l_ankle_pitch: 0.521, l_ankle_roll: 0.0192, r_hip_yaw: 0.0101, r_hip_roll: 0.1123, r_hip_pitch: 1.0021, r_knee: 0.3391, r_ankle_pitch: -0.2545, r_ankle_roll: -0.0818}
- beat: 6.125
  pose: {head_pan: -0.0609, head_tilt: -0.1369, l_shoulder_pitch: 1.0859, l_shoulder_roll: 0.6568, l_elbow: 1.5216, r_shoulder_pitch: 1.8233, r_shoulder_roll: -0.2604, r_elbow: 2.0304, l_hip_yaw: -0.0326,
    l_hip_roll: 0.0306, l_hip_pitch: 0.8382, l_knee: 0.9578, l_ankle_pitch: 0.5232, l_ankle_roll: 0.0148, r_hip_yaw: 0.0072, r_hip_roll: 0.1232, r_hip_pitch: 0.998, r_knee: 0.3392, r_ankle_pitch: -0.2521,
    r_ankle_roll: -0.0859}
- beat: 6.25
  pose: {head_pan: -0.0577, head_tilt: -0.1331, l_shoulder_pitch: 1.0988, l_shoulder_roll: 0.6624, l_elbow: 1.5153, r_shoulder_pitch: 1.8251, r_shoulder_roll: -0.2576, r_elbow: 2.0274, l_hip_yaw: -0.0348,
    l_hip_roll: 0.0468, l_hip_pitch: 0.8366, l_knee: 0.965, l_ankle_pitch: 0.5277, l_ankle_roll: 0.0084, r_hip_yaw: 0.0045, r_hip_roll: 0.1392, r_hip_pitch: 0.9907, r_knee: 0.3398, r_ankle_pitch: -0.248,
    r_ankle_roll: -0.0919}
- beat: 6.375
  pose: {head_pan: -0.0531, head_tilt: -0.1271, l_shoulder_pitch: 1.1164, l_shoulder_roll: 0.6671, l_elbow: 1.5088, r_shoulder_pitch: 1.8277, r_shoulder_roll: -0.2538, r_elbow: 2.0234, l_hip_yaw: -0.0309,
    l_hip_roll: 0.0642, l_hip_pitch: 0.8298, l_knee: 0.9754, l_ankle_pitch: 0.5367, l_ankle_roll: 0.0016, r_hip_yaw: 0.0076, r_hip_roll: 0.1564, r_hip_pitch: 0.9793, r_knee: 0.3413, r_ankle_pitch: -0.2426,
    r_ankle_roll: -0.0983}
- beat: 6.5
  pose: {head_pan: -0.0503, head_tilt: -0.1233, l_shoulder_pitch: 1.1362, l_shoulder_roll: 0.6605, l_elbow: 1.5054, r_shoulder_pitch: 1.8221, r_shoulder_roll: -0.2555, r_elbow: 2.02, l_hip_yaw: -0.0157,
    l_hip_roll: 0.0746, l_hip_pitch: 0.818, l_knee: 0.9879, l_ankle_pitch: 0.5504, l_ankle_roll: -0.0022, r_hip_yaw: 0.0217, r_hip_roll: 0.167, r_hip_pitch: 0.9668, r_knee: 0.3432, r_ankle_pitch: -0.2386,
    r_ankle_roll: -0.1017}
- beat: 6.625
  pose: {head_pan: -0.0493, head_tilt: -0.1232, l_shoulder_pitch: 1.1556, l_shoulder_roll: 0.6403, l_elbow: 1.5001, r_shoulder_pitch: 1.809, r_shoulder_roll: -0.267, r_elbow: 2.0198, l_hip_yaw: 0.0045,
    l_hip_roll: 0.0778, l_hip_pitch: 0.8047, l_knee: 0.9991, l_ankle_pitch: 0.5646, l_ankle_roll: -0.0027, r_hip_yaw: 0.041, r_hip_roll: 0.1705, r_hip_pitch: 0.9562, r_knee: 0.345, r_ankle_pitch: -0.2364,
    r_ankle_roll: -0.1022}
- beat: 6.75
  pose: {head_pan: -0.0468, head_tilt: -0.1212, l_shoulder_pitch: 1.1654, l_shoulder_roll: 0.6169, l_elbow: 1.4936, r_shoulder_pitch: 1.805, r_shoulder_roll: -0.2782, r_elbow: 2.0223, l_hip_yaw: 0.0187,
    l_hip_roll: 0.0745, l_hip_pitch: 0.7927, l_knee: 1.0024, l_ankle_pitch: 0.5726, l_ankle_roll: -0.0008, r_hip_yaw: 0.0544, r_hip_roll: 0.1675, r_hip_pitch: 0.9493, r_knee: 0.3471, r_ankle_pitch: -0.2349,
    r_ankle_roll: -0.1003}
- beat: 6.875
  pose: {head_pan: -0.0444, head_tilt: -0.1185, l_shoulder_pitch: 1.1673, l_shoulder_roll: 0.6004, l_elbow: 1.4907, r_shoulder_pitch: 1.8068, r_shoulder_roll: -0.2843, r_elbow: 2.0253, l_hip_yaw: 0.0263,
    l_hip_roll: 0.0687, l_hip_pitch: 0.7851, l_knee: 1.0013, l_ankle_pitch: 0.5755, l_ankle_roll: 0.0018, r_hip_yaw: 0.0618, r_hip_roll: 0.162, r_hip_pitch: 0.9464, r_knee: 0.3486, r_ankle_pitch: -0.2344,
    r_ankle_roll: -0.0978}
- beat: 7
  pose: {head_pan: -0.043, head_tilt: -0.1169, l_shoulder_pitch: 1.1675, l_shoulder_roll: 0.5914, l_elbow: 1.4897, r_shoulder_pitch: 1.8083, r_shoulder_roll: -0.2873, r_elbow: 2.0277, l_hip_yaw: 0.031,
    l_hip_roll: 0.0641, l_hip_pitch: 0.7813, l_knee: 1.0002, l_ankle_pitch: 0.5768, l_ankle_roll: 0.0038, r_hip_yaw: 0.0663, r_hip_roll: 0.1574, r_hip_pitch: 0.9456, r_knee: 0.3493, r_ankle_pitch: -0.2345,
    r_ankle_roll: -0.0959}
- beat: 7.125
  pose: {head_pan: -0.0418, head_tilt: -0.1157, l_shoulder_pitch: 1.168, l_shoulder_roll: 0.5836, l_elbow: 1.4889, r_shoulder_pitch: 1.8095, r_shoulder_roll: -0.2899, r_elbow: 2.0301, l_hip_yaw: 0.036,
    l_hip_roll: 0.059, l_hip_pitch: 0.778, l_knee: 0.9992, l_ankle_pitch: 0.578, l_ankle_roll: 0.006, r_hip_yaw: 0.0713, r_hip_roll: 0.1524, r_hip_pitch: 0.9455, r_knee: 0.3498, r_ankle_pitch: -0.2351,
    r_ankle_roll: -0.0938}
- beat: 7.25
  pose: {head_pan: -0.0403, head_tilt: -0.1148, l_shoulder_pitch: 1.1704, l_shoulder_roll: 0.5732, l_elbow: 1.4874, r_shoulder_pitch: 1.8106, r_shoulder_roll: -0.2928, r_elbow: 2.0338, l_hip_yaw: 0.0458,
    l_hip_roll: 0.0494, l_hip_pitch: 0.7741, l_knee: 0.9984, l_ankle_pitch: 0.5802, l_ankle_roll: 0.0099, r_hip_yaw: 0.081, r_hip_roll: 0.143, r_hip_pitch: 0.9465, r_knee: 0.3501, r_ankle_pitch: -0.2371,
    r_ankle_roll: -0.09}
- beat: 7.375
  pose: {head_pan: -0.0395, head_tilt: -0.117, l_shoulder_pitch: 1.1808, l_shoulder_roll: 0.5631, l_elbow: 1.4826, r_shoulder_pitch: 1.8093, r_shoulder_roll: -0.2942, r_elbow: 2.0362, l_hip_yaw: 0.0654,
    l_hip_roll: 0.0329, l_hip_pitch: 0.7711, l_knee: 0.9999, l_ankle_pitch: 0.585, l_ankle_roll: 0.0166, r_hip_yaw: 0.1005, r_hip_roll: 0.1266, r_hip_pitch: 0.9508, r_knee: 0.3494, r_ankle_pitch: -0.2425,
    r_ankle_roll: -0.0834}
- beat: 7.5
  pose: {head_pan: -0.0418, head_tilt: -0.1238, l_shoulder_pitch: 1.2035, l_shoulder_roll: 0.5557, l_elbow: 1.471, r_shoulder_pitch: 1.8051, r_shoulder_roll: -0.2925, r_elbow: 2.0337, l_hip_yaw: 0.0965,
    l_hip_roll: 0.0126, l_hip_pitch: 0.7693, l_knee: 1.0069, l_ankle_pitch: 0.5945, l_ankle_roll: 0.0246, r_hip_yaw: 0.1314, r_hip_roll: 0.1059, r_hip_pitch: 0.9575, r_knee: 0.3472, r_ankle_pitch: -0.2513,
    r_ankle_roll: -0.075}
- beat: 7.625
  pose: {head_pan: -0.0455, head_tilt: -0.13, l_shoulder_pitch: 1.2271, l_shoulder_roll: 0.5497, l_elbow: 1.4587, r_shoulder_pitch: 1.8065, r_shoulder_roll: -0.289, r_elbow: 2.032, l_hip_yaw: 0.1304, l_hip_roll: -0.0099,
    l_hip_pitch: 0.7647, l_knee: 1.0126, l_ankle_pitch: 0.6046, l_ankle_roll: 0.0333, r_hip_yaw: 0.1649, r_hip_roll: 0.0824, r_hip_pitch: 0.9634, r_knee: 0.3454, r_ankle_pitch: -0.26, r_ankle_roll: -0.0652}
- beat: 7.75
  pose: {head_pan: -0.048, head_tilt: -0.1326, l_shoulder_pitch: 1.2387, l_shoulder_roll: 0.5503, l_elbow: 1.4561, r_shoulder_pitch: 1.8094, r_shoulder_roll: -0.2819, r_elbow: 2.0331, l_hip_yaw: 0.1584,
    l_hip_roll: -0.0361, l_hip_pitch: 0.7581, l_knee: 1.0112, l_ankle_pitch: 0.6104, l_ankle_roll: 0.0432, r_hip_yaw: 0.1924, r_hip_roll: 0.0549, r_hip_pitch: 0.9695, r_knee: 0.3448, r_ankle_pitch: -0.2671,
    r_ankle_roll: -0.0539}
- beat: 7.875
  pose: {head_pan: -0.0496, head_tilt: -0.1341, l_shoulder_pitch: 1.2434, l_shoulder_roll: 0.5529, l_elbow: 1.456, r_shoulder_pitch: 1.8086, r_shoulder_roll: -0.2766, r_elbow: 2.0339, l_hip_yaw: 0.176,
    l_hip_roll: -0.057, l_hip_pitch: 0.7524, l_knee: 1.0069, l_ankle_pitch: 0.6124, l_ankle_roll: 0.0509, r_hip_yaw: 0.2096, r_hip_roll: 0.0329, r_hip_pitch: 0.974, r_knee: 0.3447, r_ankle_pitch: -0.2717,
    r_ankle_roll: -0.045}
- beat: 8
  pose: {head_pan: -0.0504, head_tilt: -0.135, l_shoulder_pitch: 1.2455, l_shoulder_roll: 0.555, l_elbow: 1.4555, r_shoulder_pitch: 1.8074, r_shoulder_roll: -0.2735, r_elbow: 2.0334, l_hip_yaw: 0.1859,
    l_hip_roll: -0.0711, l_hip_pitch: 0.7479, l_knee: 1.0025, l_ankle_pitch: 0.6128, l_ankle_roll: 0.0561, r_hip_yaw: 0.2192, r_hip_roll: 0.018, r_hip_pitch: 0.9766, r_knee: 0.3451, r_ankle_pitch: -0.2742,
    r_ankle_roll: -0.039}
- beat: 8.125
  pose: {head_pan: -0.0512, head_tilt: -0.1359, l_shoulder_pitch: 1.2473, l_shoulder_roll: 0.5574, l_elbow: 1.4547, r_shoulder_pitch: 1.8062, r_shoulder_roll: -0.2705, r_elbow: 2.0323, l_hip_yaw: 0.1956,
    l_hip_roll: -0.0861, l_hip_pitch: 0.7427, l_knee: 0.997, l_ankle_pitch: 0.6126, l_ankle_roll: 0.0616, r_hip_yaw: 0.2286, r_hip_roll: 0.0021, r_hip_pitch: 0.9792, r_knee: 0.3456, r_ankle_pitch: -0.2765,
    r_ankle_roll: -0.0326}
- beat: 8.25
  pose: {head_pan: -0.0522, head_tilt: -0.1375, l_shoulder_pitch: 1.2494, l_shoulder_roll: 0.5627, l_elbow: 1.4528, r_shoulder_pitch: 1.805, r_shoulder_roll: -0.2653, r_elbow: 2.028, l_hip_yaw: 0.211, l_hip_roll: -0.1138,
    l_hip_pitch: 0.7315, l_knee: 0.9842, l_ankle_pitch: 0.611, l_ankle_roll: 0.0716, r_hip_yaw: 0.2434, r_hip_roll: -0.0273, r_hip_pitch: 0.983, r_knee: 0.3474, r_ankle_pitch: -0.2795, r_ankle_roll: -0.0207}
- beat: 8.375
  pose: {head_pan: -0.0538, head_tilt: -0.1388, l_shoulder_pitch: 1.2507, l_shoulder_roll: 0.5725, l_elbow: 1.4516, r_shoulder_pitch: 1.8031, r_shoulder_roll: -0.2573, r_elbow: 2.0185, l_hip_yaw: 0.233,
    l_hip_roll: -0.1598, l_hip_pitch: 0.712, l_knee: 0.9599, l_ankle_pitch: 0.6062, l_ankle_roll: 0.088, r_hip_yaw: 0.2642, r_hip_roll: -0.0766, r_hip_pitch: 0.9889, r_knee: 0.3508, r_ankle_pitch: -0.2834,
    r_ankle_roll: -0.0008}
- beat: 8.5
  pose: {head_pan: -0.0557, head_tilt: -0.136, l_shoulder_pitch: 1.2503, l_shoulder_roll: 0.5827, l_elbow: 1.4547, r_shoulder_pitch: 1.7964, r_shoulder_roll: -0.2513, r_elbow: 2.0116, l_hip_yaw: 0.2516,
    l_hip_roll: -0.2129, l_hip_pitch: 0.692, l_knee: 0.9288, l_ankle_pitch: 0.5973, l_ankle_roll: 0.1068, r_hip_yaw: 0.2816, r_hip_roll: -0.1339, r_hip_pitch: 0.9973, r_knee: 0.3548, r_ankle_pitch: -0.2871,
    r_ankle_roll: 0.0224}
- beat: 8.625
  pose: {head_pan: -0.0549, head_tilt: -0.1329, l_shoulder_pitch: 1.2415, l_shoulder_roll: 0.5947, l_elbow: 1.4619, r_shoulder_pitch: 1.7948, r_shoulder_roll: -0.247, r_elbow: 2.0109, l_hip_yaw: 0.2614,
    l_hip_roll: -0.2533, l_hip_pitch: 0.6741, l_knee: 0.8999, l_ankle_pitch: 0.5876, l_ankle_roll: 0.1206, r_hip_yaw: 0.2904, r_hip_roll: -0.1778, r_hip_pitch: 1.0027, r_knee: 0.3593, r_ankle_pitch: -0.2878,
    r_ankle_roll: 0.04}
- beat: 8.75
  pose: {head_pan: -0.0543, head_tilt: -0.134, l_shoulder_pitch: 1.2296, l_shoulder_roll: 0.6054, l_elbow: 1.4672, r_shoulder_pitch: 1.7979, r_shoulder_roll: -0.2437, r_elbow: 2.0121, l_hip_yaw: 0.2684,
    l_hip_roll: -0.2741, l_hip_pitch: 0.6622, l_knee: 0.8839, l_ankle_pitch: 0.5831, l_ankle_roll: 0.1275, r_hip_yaw: 0.2966, r_hip_roll: -0.2007, r_hip_pitch: 1.0043, r_knee: 0.3624, r_ankle_pitch: -0.2873,
    r_ankle_roll: 0.0492}
- beat: 8.875
  pose: {head_pan: -0.0544, head_tilt: -0.1354, l_shoulder_pitch: 1.2232, l_shoulder_roll: 0.6102, l_elbow: 1.4678, r_shoulder_pitch: 1.7999, r_shoulder_roll: -0.2428, r_elbow: 2.0131, l_hip_yaw: 0.2728,
    l_hip_roll: -0.2823, l_hip_pitch: 0.6568, l_knee: 0.8781, l_ankle_pitch: 0.5821, l_ankle_roll: 0.1302, r_hip_yaw: 0.3007, r_hip_roll: -0.21, r_hip_pitch: 1.0047, r_knee: 0.3636, r_ankle_pitch: -0.2871,
    r_ankle_roll: 0.053}
- beat: 9
  pose: {head_pan: -0.0546, head_tilt: -0.1361, l_shoulder_pitch: 1.2205, l_shoulder_roll: 0.6122, l_elbow: 1.4672, r_shoulder_pitch: 1.8012, r_shoulder_roll: -0.2429, r_elbow: 2.0136, l_hip_yaw: 0.2753,
    l_hip_roll: -0.2857, l_hip_pitch: 0.6544, l_knee: 0.876, l_ankle_pitch: 0.582, l_ankle_roll: 0.1313, r_hip_yaw: 0.3029, r_hip_roll: -0.2138, r_hip_pitch: 1.0047, r_knee: 0.3641, r_ankle_pitch: -0.287,
    r_ankle_roll: 0.0546}
- beat: 9.125
  pose: {head_pan: -0.0548, head_tilt: -0.1366, l_shoulder_pitch: 1.2185, l_shoulder_roll: 0.6138, l_elbow: 1.4659, r_shoulder_pitch: 1.8025, r_shoulder_roll: -0.2432, r_elbow: 2.0141, l_hip_yaw: 0.2775,
    l_hip_roll: -0.2881, l_hip_pitch: 0.6524, l_knee: 0.8745, l_ankle_pitch: 0.5821, l_ankle_roll: 0.132, r_hip_yaw: 0.305, r_hip_roll: -0.2167, r_hip_pitch: 1.0046, r_knee: 0.3645, r_ankle_pitch: -0.287,
    r_ankle_roll: 0.0558}
- beat: 9.25
  pose: {head_pan: -0.0552, head_tilt: -0.1371, l_shoulder_pitch: 1.2175, l_shoulder_roll: 0.6156, l_elbow: 1.4628, r_shoulder_pitch: 1.8052, r_shoulder_roll: -0.2442, r_elbow: 2.0146, l_hip_yaw: 0.2803,
    l_hip_roll: -0.2899, l_hip_pitch: 0.6502, l_knee: 0.8737, l_ankle_pitch: 0.5827, l_ankle_roll: 0.1326, r_hip_yaw: 0.3076, r_hip_roll: -0.2188, r_hip_pitch: 1.0041, r_knee: 0.3649, r_ankle_pitch: -0.2868,
    r_ankle_roll: 0.0568}
- beat: 9.375
  pose: {head_pan: -0.0557, head_tilt: -0.1378, l_shoulder_pitch: 1.22, l_shoulder_roll: 0.6154, l_elbow: 1.4597, r_shoulder_pitch: 1.8094, r_shoulder_roll: -0.2455, r_elbow: 2.0146, l_hip_yaw: 0.282, l_hip_roll: -0.288,
    l_hip_pitch: 0.6493, l_knee: 0.8751, l_ankle_pitch: 0.584, l_ankle_roll: 0.1319, r_hip_yaw: 0.3092, r_hip_roll: -0.2169, r_hip_pitch: 1.0029, r_knee: 0.365, r_ankle_pitch: -0.2865, r_ankle_roll: 0.0561}
- beat: 9.5
  pose: {head_pan: -0.057, head_tilt: -0.1399, l_shoulder_pitch: 1.2251, l_shoulder_roll: 0.6093, l_elbow: 1.4655, r_shoulder_pitch: 1.8119, r_shoulder_roll: -0.2459, r_elbow: 2.0146, l_hip_yaw: 0.2773,
    l_hip_roll: -0.2747, l_hip_pitch: 0.654, l_knee: 0.8831, l_ankle_pitch: 0.5863, l_ankle_roll: 0.1275, r_hip_yaw: 0.3049, r_hip_roll: -0.2021, r_hip_pitch: 1.0004, r_knee: 0.364, r_ankle_pitch: -0.2857,
    r_ankle_roll: 0.0501}
- beat: 9.625
  pose: {head_pan: -0.0587, head_tilt: -0.1424, l_shoulder_pitch: 1.2244, l_shoulder_roll: 0.5991, l_elbow: 1.4801, r_shoulder_pitch: 1.8127, r_shoulder_roll: -0.2462, r_elbow: 2.0145, l_hip_yaw: 0.2572,
    l_hip_roll: -0.2461, l_hip_pitch: 0.6674, l_knee: 0.8962, l_ankle_pitch: 0.5864, l_ankle_roll: 0.1179, r_hip_yaw: 0.2861, r_hip_roll: -0.1698, r_hip_pitch: 0.9969, r_knee: 0.362, r_ankle_pitch: -0.2831,
    r_ankle_roll: 0.0365}
- beat: 9.75
  pose: {head_pan: -0.0591, head_tilt: -0.1436, l_shoulder_pitch: 1.218, l_shoulder_roll: 0.5905, l_elbow: 1.4903, r_shoulder_pitch: 1.8129, r_shoulder_roll: -0.2441, r_elbow: 2.0129, l_hip_yaw: 0.2257,
    l_hip_roll: -0.2142, l_hip_pitch: 0.6858, l_knee: 0.9073, l_ankle_pitch: 0.5821, l_ankle_roll: 0.1071, r_hip_yaw: 0.2564, r_hip_roll: -0.1334, r_hip_pitch: 0.9949, r_knee: 0.3596, r_ankle_pitch: -0.2799,
    r_ankle_roll: 0.0209}
- beat: 9.875
  pose: {head_pan: -0.0591, head_tilt: -0.1438, l_shoulder_pitch: 1.21, l_shoulder_roll: 0.5874, l_elbow: 1.4949, r_shoulder_pitch: 1.8117, r_shoulder_roll: -0.2409, r_elbow: 2.0124, l_hip_yaw: 0.199, l_hip_roll: -0.1904,
    l_hip_pitch: 0.7002, l_knee: 0.9137, l_ankle_pitch: 0.5771, l_ankle_roll: 0.0988, r_hip_yaw: 0.231, r_hip_roll: -0.1066, r_hip_pitch: 0.9939, r_knee: 0.358, r_ankle_pitch: -0.2771, r_ankle_roll: 0.0092}
- beat: 10
  pose: {head_pan: -0.0591, head_tilt: -0.1439, l_shoulder_pitch: 1.2039, l_shoulder_roll: 0.5868, l_elbow: 1.4973, r_shoulder_pitch: 1.8105, r_shoulder_roll: -0.2387, r_elbow: 2.0129, l_hip_yaw: 0.1816,
    l_hip_roll: -0.1753, l_hip_pitch: 0.7091, l_knee: 0.9172, l_ankle_pitch: 0.5735, l_ankle_roll: 0.0935, r_hip_yaw: 0.2145, r_hip_roll: -0.0898, r_hip_pitch: 0.9933, r_knee: 0.3571, r_ankle_pitch: -0.2751,
    r_ankle_roll: 0.0019}
- beat: 10.125
  pose: {head_pan: -0.0593, head_tilt: -0.1438, l_shoulder_pitch: 1.1966, l_shoulder_roll: 0.5878, l_elbow: 1.4996, r_shoulder_pitch: 1.8088, r_shoulder_roll: -0.2369, r_elbow: 2.0147, l_hip_yaw: 0.1628,
    l_hip_roll: -0.1591, l_hip_pitch: 0.7181, l_knee: 0.9202, l_ankle_pitch: 0.5694, l_ankle_roll: 0.0876, r_hip_yaw: 0.1964, r_hip_roll: -0.0719, r_hip_pitch: 0.9924, r_knee: 0.3563, r_ankle_pitch: -0.2726,
    r_ankle_roll: -0.0058}
- beat: 10.25
  pose: {head_pan: -0.0596, head_tilt: -0.1438, l_shoulder_pitch: 1.183, l_shoulder_roll: 0.591, l_elbow: 1.5033, r_shoulder_pitch: 1.8057, r_shoulder_roll: -0.2351, r_elbow: 2.0192, l_hip_yaw: 0.1291,
    l_hip_roll: -0.1307, l_hip_pitch: 0.7321, l_knee: 0.9237, l_ankle_pitch: 0.5615, l_ankle_roll: 0.0772, r_hip_yaw: 0.1639, r_hip_roll: -0.0409, r_hip_pitch: 0.9898, r_knee: 0.3556, r_ankle_pitch: -0.2673,
    r_ankle_roll: -0.0191}
- beat: 10.375
  pose: {head_pan: -0.0602, head_tilt: -0.1435, l_shoulder_pitch: 1.1611, l_shoulder_roll: 0.5987, l_elbow: 1.5082, r_shoulder_pitch: 1.8013, r_shoulder_roll: -0.2365, r_elbow: 2.0275, l_hip_yaw: 0.0714,
    l_hip_roll: -0.084, l_hip_pitch: 0.7484, l_knee: 0.9228, l_ankle_pitch: 0.5464, l_ankle_roll: 0.0595, r_hip_yaw: 0.1075, r_hip_roll: 0.0086, r_hip_pitch: 0.9824, r_knee: 0.3566, r_ankle_pitch: -0.2552,
    r_ankle_roll: -0.0398}
- beat: 10.5
  pose: {head_pan: -0.061, head_tilt: -0.143, l_shoulder_pitch: 1.1447, l_shoulder_roll: 0.6079, l_elbow: 1.5122, r_shoulder_pitch: 1.7932, r_shoulder_roll: -0.2426, r_elbow: 2.0356, l_hip_yaw: -0.005,
    l_hip_roll: -0.0234, l_hip_pitch: 0.7618, l_knee: 0.9149, l_ankle_pitch: 0.5251, l_ankle_roll: 0.0358, r_hip_yaw: 0.0316, r_hip_roll: 0.0702, r_hip_pitch: 0.969, r_knee: 0.3602, r_ankle_pitch: -0.2358,
    r_ankle_roll: -0.0646}
- beat: 10.625
  pose: {head_pan: -0.0606, head_tilt: -0.1417, l_shoulder_pitch: 1.1404, l_shoulder_roll: 0.6148, l_elbow: 1.5151, r_shoulder_pitch: 1.7821, r_shoulder_roll: -0.2452, r_elbow: 2.0431, l_hip_yaw: -0.0779,
    l_hip_roll: 0.038, l_hip_pitch: 0.7738, l_knee: 0.9069, l_ankle_pitch: 0.5051, l_ankle_roll: 0.011, r_hip_yaw: -0.0419, r_hip_roll: 0.1296, r_hip_pitch: 0.9552, r_knee: 0.3636, r_ankle_pitch: -0.2165,
    r_ankle_roll: -0.0873}
- beat: 10.75
  pose: {head_pan: -0.059, head_tilt: -0.1399, l_shoulder_pitch: 1.1382, l_shoulder_roll: 0.6236, l_elbow: 1.514, r_shoulder_pitch: 1.7784, r_shoulder_roll: -0.242, r_elbow: 2.0485, l_hip_yaw: -0.1275,
    l_hip_roll: 0.0847, l_hip_pitch: 0.7848, l_knee: 0.9034, l_ankle_pitch: 0.4922, l_ankle_roll: -0.0083, r_hip_yaw: -0.0922, r_hip_roll: 0.1732, r_hip_pitch: 0.9466, r_knee: 0.3647, r_ankle_pitch: -0.2037,
    r_ankle_roll: -0.1034}
- beat: 10.875
  pose: {head_pan: -0.0579, head_tilt: -0.1391, l_shoulder_pitch: 1.1382, l_shoulder_roll: 0.6321, l_elbow: 1.5084, r_shoulder_pitch: 1.7785, r_shoulder_roll: -0.238, r_elbow: 2.0491, l_hip_yaw: -0.1525,
    l_hip_roll: 0.1119, l_hip_pitch: 0.7925, l_knee: 0.9035, l_ankle_pitch: 0.4863, l_ankle_roll: -0.0197, r_hip_yaw: -0.1179, r_hip_roll: 0.1981, r_hip_pitch: 0.9427, r_knee: 0.3644, r_ankle_pitch: -0.1977,
    r_ankle_roll: -0.1125}
- beat: 11
  pose: {head_pan: -0.0573, head_tilt: -0.139, l_shoulder_pitch: 1.1387, l_shoulder_roll: 0.638, l_elbow: 1.5033, r_shoulder_pitch: 1.7786, r_shoulder_roll: -0.2351, r_elbow: 2.0479, l_hip_yaw: -0.165,
    l_hip_roll: 0.127, l_hip_pitch: 0.7972, l_knee: 0.9044, l_ankle_pitch: 0.4836, l_ankle_roll: -0.0261, r_hip_yaw: -0.1307, r_hip_roll: 0.2119, r_hip_pitch: 0.9409, r_knee: 0.364, r_ankle_pitch: -0.1947,
    r_ankle_roll: -0.1174}
- beat: 11.125
  pose: {head_pan: -0.0569, head_tilt: -0.139, l_shoulder_pitch: 1.1396, l_shoulder_roll: 0.6443, l_elbow: 1.4974, r_shoulder_pitch: 1.7783, r_shoulder_roll: -0.232, r_elbow: 2.0456, l_hip_yaw: -0.1752,
    l_hip_roll: 0.1408, l_hip_pitch: 0.8018, l_knee: 0.906, l_ankle_pitch: 0.4818, l_ankle_roll: -0.0319, r_hip_yaw: -0.1412, r_hip_roll: 0.2245, r_hip_pitch: 0.9394, r_knee: 0.3633, r_ankle_pitch: -0.1924,
    r_ankle_roll: -0.122}
- beat: 11.25
  pose: {head_pan: -0.0562, head_tilt: -0.1391, l_shoulder_pitch: 1.1412, l_shoulder_roll: 0.6542, l_elbow: 1.4873, r_shoulder_pitch: 1.7771, r_shoulder_roll: -0.227, r_elbow: 2.0406, l_hip_yaw: -0.1884,
    l_hip_roll: 0.1615, l_hip_pitch: 0.809, l_knee: 0.9098, l_ankle_pitch: 0.4801, l_ankle_roll: -0.0406, r_hip_yaw: -0.1548, r_hip_roll: 0.2432, r_hip_pitch: 0.9374, r_knee: 0.3619, r_ankle_pitch: -0.1894,
    r_ankle_roll: -0.1287}
- beat: 11.375
  pose: {head_pan: -0.0559, head_tilt: -0.1391, l_shoulder_pitch: 1.1426, l_shoulder_roll: 0.6624, l_elbow: 1.4765, r_shoulder_pitch: 1.7749, r_shoulder_roll: -0.221, r_elbow: 2.0341, l_hip_yaw: -0.198,
    l_hip_roll: 0.185, l_hip_pitch: 0.8179, l_knee: 0.9181, l_ankle_pitch: 0.4811, l_ankle_roll: -0.0504, r_hip_yaw: -0.1648, r_hip_roll: 0.2647, r_hip_pitch: 0.9352, r_knee: 0.3595, r_ankle_pitch: -0.1873,
    r_ankle_roll: -0.1364}
- beat: 11.5
  pose: {head_pan: -0.0565, head_tilt: -0.1394, l_shoulder_pitch: 1.1453, l_shoulder_roll: 0.657, l_elbow: 1.4756, r_shoulder_pitch: 1.7738, r_shoulder_roll: -0.2172, r_elbow: 2.0338, l_hip_yaw: -0.1938,
    l_hip_roll: 0.1998, l_hip_pitch: 0.8259, l_knee: 0.9319, l_ankle_pitch: 0.4878, l_ankle_roll: -0.0561, r_hip_yaw: -0.1608, r_hip_roll: 0.2789, r_hip_pitch: 0.9344, r_knee: 0.3562, r_ankle_pitch: -0.1886,
    r_ankle_roll: -0.1415}
- beat: 11.625
  pose: {head_pan: -0.0569, head_tilt: -0.1397, l_shoulder_pitch: 1.1542, l_shoulder_roll: 0.6455, l_elbow: 1.4808, r_shoulder_pitch: 1.7736, r_shoulder_roll: -0.2145, r_elbow: 2.035, l_hip_yaw: -0.1794,
    l_hip_roll: 0.2014, l_hip_pitch: 0.8347, l_knee: 0.9461, l_ankle_pitch: 0.4956, l_ankle_roll: -0.0562, r_hip_yaw: -0.1458, r_hip_roll: 0.2813, r_hip_pitch: 0.9386, r_knee: 0.3521, r_ankle_pitch: -0.1943,
    r_ankle_roll: -0.1426}
- beat: 11.75
  pose: {head_pan: -0.0569, head_tilt: -0.139, l_shoulder_pitch: 1.1617, l_shoulder_roll: 0.6397, l_elbow: 1.4865, r_shoulder_pitch: 1.7715, r_shoulder_roll: -0.2125, r_elbow: 2.0351, l_hip_yaw: -0.1655,
    l_hip_roll: 0.195, l_hip_pitch: 0.8429, l_knee: 0.955, l_ankle_pitch: 0.5001, l_ankle_roll: -0.0533, r_hip_yaw: -0.131, r_hip_roll: 0.2761, r_hip_pitch: 0.9458, r_knee: 0.3485, r_ankle_pitch: -0.2013,
    r_ankle_roll: -0.141}
- beat: 11.875
  pose: {head_pan: -0.057, head_tilt: -0.1384, l_shoulder_pitch: 1.1647, l_shoulder_roll: 0.6378, l_elbow: 1.4907, r_shoulder_pitch: 1.7696, r_shoulder_roll: -0.2118, r_elbow: 2.0353, l_hip_yaw: -0.1562,
    l_hip_roll: 0.1887, l_hip_pitch: 0.8479, l_knee: 0.9596, l_ankle_pitch: 0.5025, l_ankle_roll: -0.0506, r_hip_yaw: -0.1211, r_hip_roll: 0.2707, r_hip_pitch: 0.9511, r_knee: 0.3463, r_ankle_pitch: -0.206,
    r_ankle_roll: -0.1393}
- beat: 12
  pose: {head_pan: -0.057, head_tilt: -0.138, l_shoulder_pitch: 1.1655, l_shoulder_roll: 0.6373, l_elbow: 1.493, r_shoulder_pitch: 1.7687, r_shoulder_roll: -0.2118, r_elbow: 2.0351, l_hip_yaw: -0.1507,
    l_hip_roll: 0.1843, l_hip_pitch: 0.8504, l_knee: 0.962, l_ankle_pitch: 0.5038, l_ankle_roll: -0.0486, r_hip_yaw: -0.1153, r_hip_roll: 0.2668, r_hip_pitch: 0.9542, r_knee: 0.3452, r_ankle_pitch: -0.2088,
    r_ankle_roll: -0.1381}
- beat: 12.125
  pose: {head_pan: -0.057, head_tilt: -0.1377, l_shoulder_pitch: 1.1659, l_shoulder_roll: 0.637, l_elbow: 1.495, r_shoulder_pitch: 1.768, r_shoulder_roll: -0.2121, r_elbow: 2.0347, l_hip_yaw: -0.1451, l_hip_roll: 0.1796,
    l_hip_pitch: 0.8527, l_knee: 0.964, l_ankle_pitch: 0.5051, l_ankle_roll: -0.0466, r_hip_yaw: -0.1094, r_hip_roll: 0.2626, r_hip_pitch: 0.9572, r_knee: 0.3441, r_ankle_pitch: -0.2115, r_ankle_roll: -0.1367}
- beat: 12.25
  pose: {head_pan: -0.0569, head_tilt: -0.1371, l_shoulder_pitch: 1.1656, l_shoulder_roll: 0.6371, l_elbow: 1.4974, r_shoulder_pitch: 1.7679, r_shoulder_roll: -0.2131, r_elbow: 2.0331, l_hip_yaw: -0.136,
    l_hip_roll: 0.1707, l_hip_pitch: 0.8556, l_knee: 0.9667, l_ankle_pitch: 0.507, l_ankle_roll: -0.0428, r_hip_yaw: -0.0997, r_hip_roll: 0.2547, r_hip_pitch: 0.962, r_knee: 0.3426, r_ankle_pitch: -0.2159,
    r_ankle_roll: -0.134}
- beat: 12.375
  pose: {head_pan: -0.0567, head_tilt: -0.1362, l_shoulder_pitch: 1.163, l_shoulder_roll: 0.639, l_elbow: 1.4988, r_shoulder_pitch: 1.7696, r_shoulder_roll: -0.2145, r_elbow: 2.029, l_hip_yaw: -0.1218,
    l_hip_roll: 0.1542, l_hip_pitch: 0.8579, l_knee: 0.9688, l_ankle_pitch: 0.5094, l_ankle_roll: -0.0359, r_hip_yaw: -0.0847, r_hip_roll: 0.2397, r_hip_pitch: 0.9689, r_knee: 0.3408, r_ankle_pitch: -0.2223,
    r_ankle_roll: -0.1289}
- beat: 12.5
  pose: {head_pan: -0.0571, head_tilt: -0.1353, l_shoulder_pitch: 1.1591, l_shoulder_roll: 0.6411, l_elbow: 1.4997, r_shoulder_pitch: 1.7715, r_shoulder_roll: -0.2142, r_elbow: 2.0246, l_hip_yaw: -0.1045,
    l_hip_roll: 0.1296, l_hip_pitch: 0.8581, l_knee: 0.9682, l_ankle_pitch: 0.5113, l_ankle_roll: -0.0258, r_hip_yaw: -0.0665, r_hip_roll: 0.2171, r_hip_pitch: 0.9773, r_knee: 0.3395, r_ankle_pitch: -0.2299,
    r_ankle_roll: -0.1209}
- beat: 12.625
  pose: {head_pan: -0.0579, head_tilt: -0.1345, l_shoulder_pitch: 1.1592, l_shoulder_roll: 0.6402, l_elbow: 1.5016, r_shoulder_pitch: 1.7691, r_shoulder_roll: -0.2126, r_elbow: 2.0225, l_hip_yaw: -0.0882,
    l_hip_roll: 0.1037, l_hip_pitch: 0.8566, l_knee: 0.9655, l_ankle_pitch: 0.5125, l_ankle_roll: -0.0153, r_hip_yaw: -0.0494, r_hip_roll: 0.1928, r_hip_pitch: 0.9851, r_knee: 0.3387, r_ankle_pitch: -0.2371,
    r_ankle_roll: -0.1123}
- beat: 12.75
  pose: {head_pan: -0.0579, head_tilt: -0.1342, l_shoulder_pitch: 1.1624, l_shoulder_roll: 0.6388, l_elbow: 1.5034, r_shoulder_pitch: 1.7665, r_shoulder_roll: -0.2116, r_elbow: 2.021, l_hip_yaw: -0.0764,
    l_hip_roll: 0.0846, l_hip_pitch: 0.8553, l_knee: 0.9633, l_ankle_pitch: 0.5133, l_ankle_roll: -0.0075, r_hip_yaw: -0.0371, r_hip_roll: 0.1748, r_hip_pitch: 0.9907, r_knee: 0.3382, r_ankle_pitch: -0.2422,
    r_ankle_roll: -0.1058}
- beat: 12.875
  pose: {head_pan: -0.0577, head_tilt: -0.134, l_shoulder_pitch: 1.165, l_shoulder_roll: 0.6379, l_elbow: 1.5048, r_shoulder_pitch: 1.7657, r_shoulder_roll: -0.2117, r_elbow: 2.0199, l_hip_yaw: -0.0694,
    l_hip_roll: 0.074, l_hip_pitch: 0.8546, l_knee: 0.9624, l_ankle_pitch: 0.5139, l_ankle_roll: -0.0032, r_hip_yaw: -0.0298, r_hip_roll: 0.1647, r_hip_pitch: 0.9938, r_knee: 0.3378, r_ankle_pitch: -0.2451,
    r_ankle_roll: -0.1021}
- beat: 13
  pose: {head_pan: -0.0576, head_tilt: -0.1339, l_shoulder_pitch: 1.1664, l_shoulder_roll: 0.6372, l_elbow: 1.5058, r_shoulder_pitch: 1.7656, r_shoulder_roll: -0.2119, r_elbow: 2.0191, l_hip_yaw: -0.0655,
    l_hip_roll: 0.0684, l_hip_pitch: 0.8543, l_knee: 0.962, l_ankle_pitch: 0.5144, l_ankle_roll: -0.0009, r_hip_yaw: -0.0258, r_hip_roll: 0.1594, r_hip_pitch: 0.9956, r_knee: 0.3376, r_ankle_pitch: -0.2467,
    r_ankle_roll: -0.1001}
- beat: 13.125
  pose: {head_pan: -0.0574, head_tilt: -0.1338, l_shoulder_pitch: 1.1677, l_shoulder_roll: 0.6365, l_elbow: 1.5069, r_shoulder_pitch: 1.7657, r_shoulder_roll: -0.2123, r_elbow: 2.0184, l_hip_yaw: -0.0618,
    l_hip_roll: 0.0631, l_hip_pitch: 0.8542, l_knee: 0.9618, l_ankle_pitch: 0.5149, l_ankle_roll: 0.0012, r_hip_yaw: -0.022, r_hip_roll: 0.1544, r_hip_pitch: 0.9972, r_knee: 0.3373, r_ankle_pitch: -0.2483,
    r_ankle_roll: -0.0982}
- beat: 13.25
  pose: {head_pan: -0.0571, head_tilt: -0.1337, l_shoulder_pitch: 1.1693, l_shoulder_roll: 0.6352, l_elbow: 1.5092, r_shoulder_pitch: 1.766, r_shoulder_roll: -0.2131, r_elbow: 2.017, l_hip_yaw: -0.0563,
    l_hip_roll: 0.0554, l_hip_pitch: 0.8543, l_knee: 0.9617, l_ankle_pitch: 0.5156, l_ankle_roll: 0.0044, r_hip_yaw: -0.0162, r_hip_roll: 0.147, r_hip_pitch: 0.9998, r_knee: 0.3368, r_ankle_pitch: -0.2508,
    r_ankle_roll: -0.0955}
- beat: 13.375
  pose: {head_pan: -0.0564, head_tilt: -0.1335, l_shoulder_pitch: 1.1701, l_shoulder_roll: 0.6334, l_elbow: 1.5131, r_shoulder_pitch: 1.7663, r_shoulder_roll: -0.2139, r_elbow: 2.0153, l_hip_yaw: -0.049,
    l_hip_roll: 0.0455, l_hip_pitch: 0.8549, l_knee: 0.9618, l_ankle_pitch: 0.5166, l_ankle_roll: 0.0084, r_hip_yaw: -0.0087, r_hip_roll: 0.1374, r_hip_pitch: 1.0036, r_knee: 0.336, r_ankle_pitch: -0.2541,
    r_ankle_roll: -0.0919}
- beat: 13.5
  pose: {head_pan: -0.0556, head_tilt: -0.1318, l_shoulder_pitch: 1.1694, l_shoulder_roll: 0.6323, l_elbow: 1.5165, r_shoulder_pitch: 1.7675, r_shoulder_roll: -0.2147, r_elbow: 2.0142, l_hip_yaw: -0.0425,
    l_hip_roll: 0.036, l_hip_pitch: 0.8556, l_knee: 0.9615, l_ankle_pitch: 0.5173, l_ankle_roll: 0.0123, r_hip_yaw: -0.002, r_hip_roll: 0.1282, r_hip_pitch: 1.0073, r_knee: 0.3353, r_ankle_pitch: -0.2573,
    r_ankle_roll: -0.0884}
- beat: 13.625
  pose: {head_pan: -0.0551, head_tilt: -0.1299, l_shoulder_pitch: 1.1697, l_shoulder_roll: 0.6321, l_elbow: 1.516, r_shoulder_pitch: 1.7708, r_shoulder_roll: -0.2131, r_elbow: 2.0116, l_hip_yaw: -0.0374,
    l_hip_roll: 0.0279, l_hip_pitch: 0.856, l_knee: 0.9609, l_ankle_pitch: 0.5176, l_ankle_roll: 0.0155, r_hip_yaw: 0.0033, r_hip_roll: 0.1204, r_hip_pitch: 1.0103, r_knee: 0.3347, r_ankle_pitch: -0.2599,
    r_ankle_roll: -0.0855}
- beat: 13.75
  pose: {head_pan: -0.0549, head_tilt: -0.1295, l_shoulder_pitch: 1.1706, l_shoulder_roll: 0.6293, l_elbow: 1.5129, r_shoulder_pitch: 1.7723, r_shoulder_roll: -0.2109, r_elbow: 2.0079, l_hip_yaw: -0.0336,
    l_hip_roll: 0.0229, l_hip_pitch: 0.8569, l_knee: 0.9613, l_ankle_pitch: 0.5182, l_ankle_roll: 0.0175, r_hip_yaw: 0.0073, r_hip_roll: 0.1155, r_hip_pitch: 1.0126, r_knee: 0.3341, r_ankle_pitch: -0.2619,
    r_ankle_roll: -0.0837}
- beat: 13.875
  pose: {head_pan: -0.055, head_tilt: -0.1292, l_shoulder_pitch: 1.1676, l_shoulder_roll: 0.6228, l_elbow: 1.5113, r_shoulder_pitch: 1.7714, r_shoulder_roll: -0.2114, r_elbow: 2.0059, l_hip_yaw: -0.0314,
    l_hip_roll: 0.0207, l_hip_pitch: 0.8583, l_knee: 0.9624, l_ankle_pitch: 0.5187, l_ankle_roll: 0.0185, r_hip_yaw: 0.0096, r_hip_roll: 0.1133, r_hip_pitch: 1.0141, r_knee: 0.3335, r_ankle_pitch: -0.2632,
    r_ankle_roll: -0.0828}
- beat: 14
  pose: {head_pan: -0.0551, head_tilt: -0.1289, l_shoulder_pitch: 1.1628, l_shoulder_roll: 0.6158, l_elbow: 1.5113, r_shoulder_pitch: 1.7701, r_shoulder_roll: -0.2132, r_elbow: 2.0054, l_hip_yaw: -0.0303,
    l_hip_roll: 0.0198, l_hip_pitch: 0.8594, l_knee: 0.9633, l_ankle_pitch: 0.5191, l_ankle_roll: 0.019, r_hip_yaw: 0.0108, r_hip_roll: 0.1125, r_hip_pitch: 1.015, r_knee: 0.3331, r_ankle_pitch: -0.264,
    r_ankle_roll: -0.0823}
- beat: 14.125
  pose: {head_pan: -0.0554, head_tilt: -0.1284, l_shoulder_pitch: 1.1537, l_shoulder_roll: 0.6049, l_elbow: 1.5131, r_shoulder_pitch: 1.7682, r_shoulder_roll: -0.217, r_elbow: 2.006, l_hip_yaw: -0.0294,
    l_hip_roll: 0.0194, l_hip_pitch: 0.8608, l_knee: 0.9645, l_ankle_pitch: 0.5195, l_ankle_roll: 0.0194, r_hip_yaw: 0.0117, r_hip_roll: 0.1121, r_hip_pitch: 1.0159, r_knee: 0.3327, r_ankle_pitch: -0.2648,
    r_ankle_roll: -0.082}
- beat: 14.25
  pose: {head_pan: -0.0561, head_tilt: -0.127, l_shoulder_pitch: 1.1281, l_shoulder_roll: 0.5775, l_elbow: 1.5209, r_shoulder_pitch: 1.7646, r_shoulder_roll: -0.2284, r_elbow: 2.0093, l_hip_yaw: -0.0284,
    l_hip_roll: 0.0197, l_hip_pitch: 0.8639, l_knee: 0.967, l_ankle_pitch: 0.5203, l_ankle_roll: 0.0199, r_hip_yaw: 0.0129, r_hip_roll: 0.1124, r_hip_pitch: 1.0176, r_knee: 0.3317, r_ankle_pitch: -0.266,
    r_ankle_roll: -0.0815}
- beat: 14.375
  pose: {head_pan: -0.0573, head_tilt: -0.123, l_shoulder_pitch: 1.0614, l_shoulder_roll: 0.5116, l_elbow: 1.5437, r_shoulder_pitch: 1.7579, r_shoulder_roll: -0.2604, r_elbow: 2.0186, l_hip_yaw: -0.0269,
    l_hip_roll: 0.0245, l_hip_pitch: 0.8721, l_knee: 0.9748, l_ankle_pitch: 0.523, l_ankle_roll: 0.0196, r_hip_yaw: 0.0147, r_hip_roll: 0.117, r_hip_pitch: 1.0207, r_knee: 0.3293, r_ankle_pitch: -0.2682,
    r_ankle_roll: -0.0818}
- beat: 14.5
  pose: {head_pan: -0.0596, head_tilt: -0.1154, l_shoulder_pitch: 0.9662, l_shoulder_roll: 0.4072, l_elbow: 1.564, r_shoulder_pitch: 1.7323, r_shoulder_roll: -0.3193, r_elbow: 2.0285, l_hip_yaw: -0.0226,
    l_hip_roll: 0.0392, l_hip_pitch: 0.889, l_knee: 0.9936, l_ankle_pitch: 0.5302, l_ankle_roll: 0.0165, r_hip_yaw: 0.0196, r_hip_roll: 0.1313, r_hip_pitch: 1.0255, r_knee: 0.3245, r_ankle_pitch: -0.2718,
    r_ankle_roll: -0.0847}
- beat: 14.625
  pose: {head_pan: -0.0646, head_tilt: -0.1055, l_shoulder_pitch: 0.8926, l_shoulder_roll: 0.2978, l_elbow: 1.5486, r_shoulder_pitch: 1.6536, r_shoulder_roll: -0.3856, r_elbow: 2.0286, l_hip_yaw: -0.0141,
    l_hip_roll: 0.0629, l_hip_pitch: 0.9127, l_knee: 1.0228, l_ankle_pitch: 0.542, l_ankle_roll: 0.0102, r_hip_yaw: 0.0286, r_hip_roll: 0.1544, r_hip_pitch: 1.0314, r_knee: 0.3178, r_ankle_pitch: -0.2769,
    r_ankle_roll: -0.0907}
- beat: 14.75
  pose: {head_pan: -0.0695, head_tilt: -0.0954, l_shoulder_pitch: 0.8518, l_shoulder_roll: 0.2246, l_elbow: 1.5148, r_shoulder_pitch: 1.5551, r_shoulder_roll: -0.4305, r_elbow: 2.0218, l_hip_yaw: -0.0049,
    l_hip_roll: 0.085, l_hip_pitch: 0.9351, l_knee: 1.0499, l_ankle_pitch: 0.553, l_ankle_roll: 0.0036, r_hip_yaw: 0.0383, r_hip_roll: 0.1756, r_hip_pitch: 1.0376, r_knee: 0.3118, r_ankle_pitch: -0.282,
    r_ankle_roll: -0.0966}
- beat: 14.875
  pose: {head_pan: -0.0726, head_tilt: -0.0877, l_shoulder_pitch: 0.8324, l_shoulder_roll: 0.1897, l_elbow: 1.4869, r_shoulder_pitch: 1.4814, r_shoulder_roll: -0.4522, r_elbow: 2.0152, l_hip_yaw: 0.0016,
    l_hip_roll: 0.0993, l_hip_pitch: 0.9505, l_knee: 1.0676, l_ankle_pitch: 0.5599, l_ankle_roll: -0.0009, r_hip_yaw: 0.0451, r_hip_roll: 0.1893, r_hip_pitch: 1.0425, r_knee: 0.3077, r_ankle_pitch: -0.2856,
    r_ankle_roll: -0.1007}
- beat: 15
  pose: {head_pan: -0.0743, head_tilt: -0.083, l_shoulder_pitch: 0.8224, l_shoulder_roll: 0.1724, l_elbow: 1.4693, r_shoulder_pitch: 1.4355, r_shoulder_roll: -0.4626, r_elbow: 2.0105, l_hip_yaw: 0.0056,
    l_hip_roll: 0.1076, l_hip_pitch: 0.9599, l_knee: 1.078, l_ankle_pitch: 0.5639, l_ankle_roll: -0.0036, r_hip_yaw: 0.0494, r_hip_roll: 0.1972, r_hip_pitch: 1.0457, r_knee: 0.3053, r_ankle_pitch: -0.2879,
    r_ankle_roll: -0.1031}
- beat: 15.125
  pose: {head_pan: -0.0758, head_tilt: -0.0781, l_shoulder_pitch: 0.8132, l_shoulder_roll: 0.1584, l_elbow: 1.4512, r_shoulder_pitch: 1.388, r_shoulder_roll: -0.47, r_elbow: 2.0051, l_hip_yaw: 0.0098, l_hip_roll: 0.1153,
    l_hip_pitch: 0.9692, l_knee: 1.0879, l_ankle_pitch: 0.5677, l_ankle_roll: -0.0061, r_hip_yaw: 0.0537, r_hip_roll: 0.2045, r_hip_pitch: 1.0491, r_knee: 0.3029, r_ankle_pitch: -0.2902, r_ankle_roll: -0.1053}
- beat: 15.25
  pose: {head_pan: -0.078, head_tilt: -0.0698, l_shoulder_pitch: 0.7982, l_shoulder_roll: 0.1379, l_elbow: 1.4214, r_shoulder_pitch: 1.3059, r_shoulder_roll: -0.4784, r_elbow: 1.9947, l_hip_yaw: 0.0169,
    l_hip_roll: 0.1272, l_hip_pitch: 0.9845, l_knee: 1.1038, l_ankle_pitch: 0.5738, l_ankle_roll: -0.0101, r_hip_yaw: 0.0613, r_hip_roll: 0.2158, r_hip_pitch: 1.0552, r_knee: 0.2989, r_ankle_pitch: -0.2941,
    r_ankle_roll: -0.1088}
- beat: 15.375
  pose: {head_pan: -0.0801, head_tilt: -0.0554, l_shoulder_pitch: 0.7752, l_shoulder_roll: 0.1107, l_elbow: 1.3783, r_shoulder_pitch: 1.1702, r_shoulder_roll: -0.4816, r_elbow: 1.9719, l_hip_yaw: 0.0276,
    l_hip_roll: 0.1419, l_hip_pitch: 1.0066, l_knee: 1.1249, l_ankle_pitch: 0.5818, l_ankle_roll: -0.0149, r_hip_yaw: 0.0726, r_hip_roll: 0.2294, r_hip_pitch: 1.0652, r_knee: 0.2933, r_ankle_pitch: -0.3001,
    r_ankle_roll: -0.1129}
- beat: 15.5
  pose: {head_pan: -0.0772, head_tilt: -0.0317, l_shoulder_pitch: 0.7498, l_shoulder_roll: 0.0807, l_elbow: 1.329, r_shoulder_pitch: 0.995, r_shoulder_roll: -0.476, r_elbow: 1.9369, l_hip_yaw: 0.0384, l_hip_roll: 0.1527,
    l_hip_pitch: 1.0294, l_knee: 1.1435, l_ankle_pitch: 0.5886, l_ankle_roll: -0.0182, r_hip_yaw: 0.0841, r_hip_roll: 0.2392, r_hip_pitch: 1.0774, r_knee: 0.2875, r_ankle_pitch: -0.3064, r_ankle_roll: -0.1156}
- beat: 15.625
  pose: {head_pan: -0.0603, head_tilt: -0.0012, l_shoulder_pitch: 0.7272, l_shoulder_roll: 0.0594, l_elbow: 1.301, r_shoulder_pitch: 0.8467, r_shoulder_roll: -0.466, r_elbow: 1.9202, l_hip_yaw: 0.0477,
    l_hip_roll: 0.156, l_hip_pitch: 1.0483, l_knee: 1.1558, l_ankle_pitch: 0.593, l_ankle_roll: -0.0188, r_hip_yaw: 0.0944, r_hip_roll: 0.2418, r_hip_pitch: 1.0897, r_knee: 0.2825, r_ankle_pitch: -0.3124,
    r_ankle_roll: -0.116}
- beat: 15.75
  pose: {head_pan: -0.0387, head_tilt: 0.0184, l_shoulder_pitch: 0.7142, l_shoulder_roll: 0.0496, l_elbow: 1.3044, r_shoulder_pitch: 0.758, r_shoulder_roll: -0.4568, r_elbow: 1.9178, l_hip_yaw: 0.0547,
    l_hip_roll: 0.1552, l_hip_pitch: 1.0636, l_knee: 1.1639, l_ankle_pitch: 0.5952, l_ankle_roll: -0.0182, r_hip_yaw: 0.1023, r_hip_roll: 0.2406, r_hip_pitch: 1.1008, r_knee: 0.2786, r_ankle_pitch: -0.3179,
    r_ankle_roll: -0.1155}
- beat: 15.875
  pose: {head_pan: -0.0263, head_tilt: 0.0257, l_shoulder_pitch: 0.7104, l_shoulder_roll: 0.046, l_elbow: 1.3123, r_shoulder_pitch: 0.7158, r_shoulder_roll: -0.4514, r_elbow: 1.9185, l_hip_yaw: 0.0583,
    l_hip_roll: 0.154, l_hip_pitch: 1.0728, l_knee: 1.1682, l_ankle_pitch: 0.5959, l_ankle_roll: -0.0176, r_hip_yaw: 0.1064, r_hip_roll: 0.2392, r_hip_pitch: 1.1077, r_knee: 0.2763, r_ankle_pitch: -0.3214,
    r_ankle_roll: -0.115}
- beat: 16
  pose: {head_pan: -0.0212, head_tilt: 0.028, l_shoulder_pitch: 0.7099, l_shoulder_roll: 0.0449, l_elbow: 1.3165, r_shoulder_pitch: 0.6986, r_shoulder_roll: -0.4489, r_elbow: 1.9191, l_hip_yaw: 0.0597,
    l_hip_roll: 0.1532, l_hip_pitch: 1.077, l_knee: 1.17, l_ankle_pitch: 0.5961, l_ankle_roll: -0.0173, r_hip_yaw: 0.108, r_hip_roll: 0.2384, r_hip_pitch: 1.1109, r_knee: 0.2753, r_ankle_pitch: -0.323,
    r_ankle_roll: -0.1148}
