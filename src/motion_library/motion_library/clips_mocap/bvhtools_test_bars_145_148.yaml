# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_145_148
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 145-148, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0788, head_tilt: -0.0567, l_shoulder_pitch: 1.1097, l_shoulder_roll: 0.3433, l_elbow: 1.0613, r_shoulder_pitch: 0.8854, r_shoulder_roll: -0.5194, r_elbow: 2.2878, l_hip_yaw: 0.0737,
    l_hip_roll: 0.0458, l_hip_pitch: 0.087, l_knee: 0.6625, l_ankle_pitch: 0.5867, l_ankle_roll: -0.0601, r_hip_yaw: 0.0722, r_hip_roll: -0.0915, r_hip_pitch: 0.6052, r_knee: 0.6998, r_ankle_pitch: 0.1058,
    r_ankle_roll: 0.0771}
- beat: 0.125
  pose: {head_pan: -0.0794, head_tilt: -0.0618, l_shoulder_pitch: 1.1113, l_shoulder_roll: 0.3523, l_elbow: 1.0573, r_shoulder_pitch: 0.9074, r_shoulder_roll: -0.5595, r_elbow: 2.294, l_hip_yaw: 0.0709,
    l_hip_roll: 0.0474, l_hip_pitch: 0.0818, l_knee: 0.662, l_ankle_pitch: 0.588, l_ankle_roll: -0.0606, r_hip_yaw: 0.0698, r_hip_roll: -0.0898, r_hip_pitch: 0.6011, r_knee: 0.7032, r_ankle_pitch: 0.1099,
    r_ankle_roll: 0.0767}
- beat: 0.25
  pose: {head_pan: -0.0805, head_tilt: -0.0686, l_shoulder_pitch: 1.1075, l_shoulder_roll: 0.3657, l_elbow: 1.0526, r_shoulder_pitch: 0.9488, r_shoulder_roll: -0.6256, r_elbow: 2.3038, l_hip_yaw: 0.065,
    l_hip_roll: 0.0504, l_hip_pitch: 0.0721, l_knee: 0.6609, l_ankle_pitch: 0.5903, l_ankle_roll: -0.0613, r_hip_yaw: 0.0648, r_hip_roll: -0.0867, r_hip_pitch: 0.5933, r_knee: 0.7097, r_ankle_pitch: 0.1179,
    r_ankle_roll: 0.0758}
- beat: 0.375
  pose: {head_pan: -0.0839, head_tilt: -0.0746, l_shoulder_pitch: 1.0898, l_shoulder_roll: 0.3789, l_elbow: 1.0443, r_shoulder_pitch: 1.0156, r_shoulder_roll: -0.7106, r_elbow: 2.3255, l_hip_yaw: 0.0529,
    l_hip_roll: 0.0539, l_hip_pitch: 0.0596, l_knee: 0.6593, l_ankle_pitch: 0.5927, l_ankle_roll: -0.0623, r_hip_yaw: 0.0539, r_hip_roll: -0.083, r_hip_pitch: 0.5822, r_knee: 0.7188, r_ankle_pitch: 0.1296,
    r_ankle_roll: 0.0746}
- beat: 0.5
  pose: {head_pan: -0.0927, head_tilt: -0.0747, l_shoulder_pitch: 1.0847, l_shoulder_roll: 0.3851, l_elbow: 1.0042, r_shoulder_pitch: 1.1166, r_shoulder_roll: -0.792, r_elbow: 2.3666, l_hip_yaw: 0.0341,
    l_hip_roll: 0.0577, l_hip_pitch: 0.0547, l_knee: 0.6592, l_ankle_pitch: 0.5929, l_ankle_roll: -0.0635, r_hip_yaw: 0.0357, r_hip_roll: -0.0789, r_hip_pitch: 0.5731, r_knee: 0.7235, r_ankle_pitch: 0.1388,
    r_ankle_roll: 0.073}
- beat: 0.625
  pose: {head_pan: -0.1009, head_tilt: -0.0686, l_shoulder_pitch: 1.1245, l_shoulder_roll: 0.3915, l_elbow: 0.9498, r_shoulder_pitch: 1.274, r_shoulder_roll: -0.8664, r_elbow: 2.3944, l_hip_yaw: 0.0168,
    l_hip_roll: 0.0592, l_hip_pitch: 0.0637, l_knee: 0.6605, l_ankle_pitch: 0.5893, l_ankle_roll: -0.064, r_hip_yaw: 0.0178, r_hip_roll: -0.077, r_hip_pitch: 0.5729, r_knee: 0.7196, r_ankle_pitch: 0.1392,
    r_ankle_roll: 0.0722}
- beat: 0.75
  pose: {head_pan: -0.1031, head_tilt: -0.0655, l_shoulder_pitch: 1.1546, l_shoulder_roll: 0.3998, l_elbow: 0.9408, r_shoulder_pitch: 1.4018, r_shoulder_roll: -0.9006, r_elbow: 2.3995, l_hip_yaw: 0.0109,
    l_hip_roll: 0.0577, l_hip_pitch: 0.0788, l_knee: 0.6616, l_ankle_pitch: 0.5846, l_ankle_roll: -0.0635, r_hip_yaw: 0.0106, r_hip_roll: -0.0783, r_hip_pitch: 0.5807, r_knee: 0.7114, r_ankle_pitch: 0.1325,
    r_ankle_roll: 0.0726}
- beat: 0.875
  pose: {head_pan: -0.1027, head_tilt: -0.0668, l_shoulder_pitch: 1.1604, l_shoulder_roll: 0.4048, l_elbow: 0.9531, r_shoulder_pitch: 1.4521, r_shoulder_roll: -0.9097, r_elbow: 2.3999, l_hip_yaw: 0.0103,
    l_hip_roll: 0.0569, l_hip_pitch: 0.0882, l_knee: 0.6625, l_ankle_pitch: 0.5821, l_ankle_roll: -0.0632, r_hip_yaw: 0.0092, r_hip_roll: -0.079, r_hip_pitch: 0.5863, r_knee: 0.7058, r_ankle_pitch: 0.1273,
    r_ankle_roll: 0.0728}
- beat: 1
  pose: {head_pan: -0.102, head_tilt: -0.0682, l_shoulder_pitch: 1.1593, l_shoulder_roll: 0.4066, l_elbow: 0.964, r_shoulder_pitch: 1.4651, r_shoulder_roll: -0.9118, r_elbow: 2.3998, l_hip_yaw: 0.0104,
    l_hip_roll: 0.0569, l_hip_pitch: 0.0932, l_knee: 0.6632, l_ankle_pitch: 0.581, l_ankle_roll: -0.0631, r_hip_yaw: 0.0089, r_hip_roll: -0.079, r_hip_pitch: 0.5892, r_knee: 0.7026, r_ankle_pitch: 0.1243,
    r_ankle_roll: 0.0728}
- beat: 1.125
  pose: {head_pan: -0.1012, head_tilt: -0.0696, l_shoulder_pitch: 1.1558, l_shoulder_roll: 0.4074, l_elbow: 0.9762, r_shoulder_pitch: 1.4663, r_shoulder_roll: -0.9121, r_elbow: 2.3994, l_hip_yaw: 0.0105,
    l_hip_roll: 0.0572, l_hip_pitch: 0.0978, l_knee: 0.664, l_ankle_pitch: 0.58, l_ankle_roll: -0.0632, r_hip_yaw: 0.0086, r_hip_roll: -0.0787, r_hip_pitch: 0.5918, r_knee: 0.6994, r_ankle_pitch: 0.1214,
    r_ankle_roll: 0.0726}
- beat: 1.25
  pose: {head_pan: -0.0995, head_tilt: -0.0692, l_shoulder_pitch: 1.1472, l_shoulder_roll: 0.4041, l_elbow: 0.9962, r_shoulder_pitch: 1.4383, r_shoulder_roll: -0.9037, r_elbow: 2.397, l_hip_yaw: 0.0101,
    l_hip_roll: 0.0581, l_hip_pitch: 0.1064, l_knee: 0.6661, l_ankle_pitch: 0.5782, l_ankle_roll: -0.0635, r_hip_yaw: 0.0076, r_hip_roll: -0.0777, r_hip_pitch: 0.5959, r_knee: 0.6934, r_ankle_pitch: 0.1161,
    r_ankle_roll: 0.0723}
- beat: 1.375
  pose: {head_pan: -0.0963, head_tilt: -0.0606, l_shoulder_pitch: 1.1379, l_shoulder_roll: 0.388, l_elbow: 1.0179, r_shoulder_pitch: 1.3526, r_shoulder_roll: -0.8599, r_elbow: 2.3845, l_hip_yaw: 0.0079,
    l_hip_roll: 0.058, l_hip_pitch: 0.1238, l_knee: 0.67, l_ankle_pitch: 0.5739, l_ankle_roll: -0.0634, r_hip_yaw: 0.0041, r_hip_roll: -0.0776, r_hip_pitch: 0.6044, r_knee: 0.6821, r_ankle_pitch: 0.1055,
    r_ankle_roll: 0.0722}
- beat: 1.5
  pose: {head_pan: -0.0925, head_tilt: -0.0418, l_shoulder_pitch: 1.1487, l_shoulder_roll: 0.3511, l_elbow: 1.0095, r_shoulder_pitch: 1.2303, r_shoulder_roll: -0.7504, r_elbow: 2.3599, l_hip_yaw: 0.0009,
    l_hip_roll: 0.0509, l_hip_pitch: 0.1474, l_knee: 0.6725, l_ankle_pitch: 0.5652, l_ankle_roll: -0.0611, r_hip_yaw: -0.0045, r_hip_roll: -0.0845, r_hip_pitch: 0.6177, r_knee: 0.6701, r_ankle_pitch: 0.0926,
    r_ankle_roll: 0.0745}
- beat: 1.625
  pose: {head_pan: -0.0921, head_tilt: -0.0203, l_shoulder_pitch: 1.1757, l_shoulder_roll: 0.3022, l_elbow: 0.9804, r_shoulder_pitch: 1.1374, r_shoulder_roll: -0.612, r_elbow: 2.3491, l_hip_yaw: -0.0073,
    l_hip_roll: 0.0369, l_hip_pitch: 0.1609, l_knee: 0.6696, l_ankle_pitch: 0.5561, l_ankle_roll: -0.0565, r_hip_yaw: -0.0138, r_hip_roll: -0.0985, r_hip_pitch: 0.6285, r_knee: 0.6677, r_ankle_pitch: 0.0869,
    r_ankle_roll: 0.0791}
- beat: 1.75
  pose: {head_pan: -0.0945, head_tilt: -0.0031, l_shoulder_pitch: 1.194, l_shoulder_roll: 0.259, l_elbow: 0.9614, r_shoulder_pitch: 1.0829, r_shoulder_roll: -0.509, r_elbow: 2.351, l_hip_yaw: -0.011, l_hip_roll: 0.0229,
    l_hip_pitch: 0.1582, l_knee: 0.6635, l_ankle_pitch: 0.5517, l_ankle_roll: -0.0518, r_hip_yaw: -0.0173, r_hip_roll: -0.1127, r_hip_pitch: 0.6316, r_knee: 0.6752, r_ankle_pitch: 0.0902, r_ankle_roll: 0.084}
- beat: 1.875
  pose: {head_pan: -0.0963, head_tilt: 0.0072, l_shoulder_pitch: 1.2007, l_shoulder_roll: 0.2336, l_elbow: 0.9522, r_shoulder_pitch: 1.0548, r_shoulder_roll: -0.4566, r_elbow: 2.3538, l_hip_yaw: -0.0105,
    l_hip_roll: 0.0129, l_hip_pitch: 0.1496, l_knee: 0.6582, l_ankle_pitch: 0.5507, l_ankle_roll: -0.0483, r_hip_yaw: -0.0162, r_hip_roll: -0.123, r_hip_pitch: 0.6308, r_knee: 0.6844, r_ankle_pitch: 0.096,
    r_ankle_roll: 0.0877}
- beat: 2
  pose: {head_pan: -0.0973, head_tilt: 0.0126, l_shoulder_pitch: 1.2029, l_shoulder_roll: 0.2202, l_elbow: 0.9479, r_shoulder_pitch: 1.0402, r_shoulder_roll: -0.4302, r_elbow: 2.355, l_hip_yaw: -0.009,
    l_hip_roll: 0.0068, l_hip_pitch: 0.1427, l_knee: 0.6548, l_ankle_pitch: 0.5508, l_ankle_roll: -0.0461, r_hip_yaw: -0.0143, r_hip_roll: -0.1292, r_hip_pitch: 0.6297, r_knee: 0.6909, r_ankle_pitch: 0.1002,
    r_ankle_roll: 0.09}
- beat: 2.125
  pose: {head_pan: -0.0983, head_tilt: 0.0166, l_shoulder_pitch: 1.2027, l_shoulder_roll: 0.2096, l_elbow: 0.9457, r_shoulder_pitch: 1.0289, r_shoulder_roll: -0.4096, r_elbow: 2.3551, l_hip_yaw: -0.0056,
    l_hip_roll: 0.0007, l_hip_pitch: 0.1344, l_knee: 0.6513, l_ankle_pitch: 0.5515, l_ankle_roll: -0.0439, r_hip_yaw: -0.0104, r_hip_roll: -0.1356, r_hip_pitch: 0.6282, r_knee: 0.6981, r_ankle_pitch: 0.1048,
    r_ankle_roll: 0.0924}
- beat: 2.25
  pose: {head_pan: -0.1001, head_tilt: 0.0199, l_shoulder_pitch: 1.1993, l_shoulder_roll: 0.1963, l_elbow: 0.9449, r_shoulder_pitch: 1.0146, r_shoulder_roll: -0.3815, r_elbow: 2.3528, l_hip_yaw: 0.003,
    l_hip_roll: -0.0094, l_hip_pitch: 0.1187, l_knee: 0.6454, l_ankle_pitch: 0.5538, l_ankle_roll: -0.0403, r_hip_yaw: -0.0008, r_hip_roll: -0.1461, r_hip_pitch: 0.6255, r_knee: 0.711, r_ankle_pitch: 0.1129,
    r_ankle_roll: 0.0964}
- beat: 2.375
  pose: {head_pan: -0.1033, head_tilt: 0.0136, l_shoulder_pitch: 1.1897, l_shoulder_roll: 0.1912, l_elbow: 0.9455, r_shoulder_pitch: 1.0062, r_shoulder_roll: -0.3514, r_elbow: 2.3412, l_hip_yaw: 0.0269,
    l_hip_roll: -0.0224, l_hip_pitch: 0.0894, l_knee: 0.637, l_ankle_pitch: 0.5607, l_ankle_roll: -0.0356, r_hip_yaw: 0.0251, r_hip_roll: -0.1599, r_hip_pitch: 0.6203, r_knee: 0.7324, r_ankle_pitch: 0.1254,
    r_ankle_roll: 0.102}
- beat: 2.5
  pose: {head_pan: -0.1066, head_tilt: -0.002, l_shoulder_pitch: 1.1862, l_shoulder_roll: 0.2038, l_elbow: 0.947, r_shoulder_pitch: 1.0097, r_shoulder_roll: -0.3246, r_elbow: 2.3222, l_hip_yaw: 0.0673,
    l_hip_roll: -0.0269, l_hip_pitch: 0.0575, l_knee: 0.6315, l_ankle_pitch: 0.5725, l_ankle_roll: -0.034, r_hip_yaw: 0.0676, r_hip_roll: -0.1657, r_hip_pitch: 0.6152, r_knee: 0.7503, r_ankle_pitch: 0.1336,
    r_ankle_roll: 0.1049}
- beat: 2.625
  pose: {head_pan: -0.1077, head_tilt: -0.0158, l_shoulder_pitch: 1.1862, l_shoulder_roll: 0.2182, l_elbow: 0.9557, r_shoulder_pitch: 1.0071, r_shoulder_roll: -0.31, r_elbow: 2.3093, l_hip_yaw: 0.1008,
    l_hip_roll: -0.0166, l_hip_pitch: 0.0459, l_knee: 0.6339, l_ankle_pitch: 0.5822, l_ankle_roll: -0.0377, r_hip_yaw: 0.1016, r_hip_roll: -0.1564, r_hip_pitch: 0.614, r_knee: 0.7492, r_ankle_pitch: 0.1292,
    r_ankle_roll: 0.1021}
- beat: 2.75
  pose: {head_pan: -0.1073, head_tilt: -0.025, l_shoulder_pitch: 1.1779, l_shoulder_roll: 0.2236, l_elbow: 0.9599, r_shoulder_pitch: 0.9983, r_shoulder_roll: -0.3084, r_elbow: 2.3032, l_hip_yaw: 0.1153,
    l_hip_roll: -0.0055, l_hip_pitch: 0.0466, l_knee: 0.6383, l_ankle_pitch: 0.5867, l_ankle_roll: -0.0416, r_hip_yaw: 0.1159, r_hip_roll: -0.1456, r_hip_pitch: 0.614, r_knee: 0.7415, r_ankle_pitch: 0.1226,
    r_ankle_roll: 0.0985}
- beat: 2.875
  pose: {head_pan: -0.1072, head_tilt: -0.0274, l_shoulder_pitch: 1.1682, l_shoulder_roll: 0.2247, l_elbow: 0.9617, r_shoulder_pitch: 0.9943, r_shoulder_roll: -0.311, r_elbow: 2.3012, l_hip_yaw: 0.1181,
    l_hip_roll: 0.0006, l_hip_pitch: 0.049, l_knee: 0.641, l_ankle_pitch: 0.5882, l_ankle_roll: -0.0438, r_hip_yaw: 0.1186, r_hip_roll: -0.1394, r_hip_pitch: 0.6135, r_knee: 0.7367, r_ankle_pitch: 0.1193,
    r_ankle_roll: 0.0963}
- beat: 3
  pose: {head_pan: -0.1073, head_tilt: -0.0276, l_shoulder_pitch: 1.1615, l_shoulder_roll: 0.2248, l_elbow: 0.9629, r_shoulder_pitch: 0.993, r_shoulder_roll: -0.3129, r_elbow: 2.3006, l_hip_yaw: 0.1179,
    l_hip_roll: 0.0037, l_hip_pitch: 0.0502, l_knee: 0.6423, l_ankle_pitch: 0.5887, l_ankle_roll: -0.0448, r_hip_yaw: 0.1183, r_hip_roll: -0.1363, r_hip_pitch: 0.6129, r_knee: 0.7346, r_ankle_pitch: 0.1183,
    r_ankle_roll: 0.0951}
- beat: 3.125
  pose: {head_pan: -0.1074, head_tilt: -0.0273, l_shoulder_pitch: 1.1546, l_shoulder_roll: 0.2246, l_elbow: 0.9639, r_shoulder_pitch: 0.9924, r_shoulder_roll: -0.3146, r_elbow: 2.3002, l_hip_yaw: 0.1162,
    l_hip_roll: 0.0063, l_hip_pitch: 0.0506, l_knee: 0.6433, l_ankle_pitch: 0.5891, l_ankle_roll: -0.0458, r_hip_yaw: 0.1167, r_hip_roll: -0.1335, r_hip_pitch: 0.6116, r_knee: 0.7334, r_ankle_pitch: 0.1182,
    r_ankle_roll: 0.0941}
- beat: 3.25
  pose: {head_pan: -0.1075, head_tilt: -0.0269, l_shoulder_pitch: 1.1439, l_shoulder_roll: 0.2247, l_elbow: 0.9644, r_shoulder_pitch: 0.9927, r_shoulder_roll: -0.3165, r_elbow: 2.299, l_hip_yaw: 0.1111,
    l_hip_roll: 0.01, l_hip_pitch: 0.0498, l_knee: 0.6443, l_ankle_pitch: 0.5895, l_ankle_roll: -0.0471, r_hip_yaw: 0.1118, r_hip_roll: -0.1296, r_hip_pitch: 0.6084, r_knee: 0.7334, r_ankle_pitch: 0.1199,
    r_ankle_roll: 0.0925}
- beat: 3.375
  pose: {head_pan: -0.1064, head_tilt: -0.0289, l_shoulder_pitch: 1.1358, l_shoulder_roll: 0.2274, l_elbow: 0.9602, r_shoulder_pitch: 0.9949, r_shoulder_roll: -0.3155, r_elbow: 2.2925, l_hip_yaw: 0.0977,
    l_hip_roll: 0.0149, l_hip_pitch: 0.0446, l_knee: 0.645, l_ankle_pitch: 0.5902, l_ankle_roll: -0.0489, r_hip_yaw: 0.0991, r_hip_roll: -0.1241, r_hip_pitch: 0.6002, r_knee: 0.7375, r_ankle_pitch: 0.127,
    r_ankle_roll: 0.09}
- beat: 3.5
  pose: {head_pan: -0.1038, head_tilt: -0.0321, l_shoulder_pitch: 1.1363, l_shoulder_roll: 0.2311, l_elbow: 0.9583, r_shoulder_pitch: 0.9881, r_shoulder_roll: -0.3088, r_elbow: 2.278, l_hip_yaw: 0.0725,
    l_hip_roll: 0.0211, l_hip_pitch: 0.0375, l_knee: 0.646, l_ankle_pitch: 0.5902, l_ankle_roll: -0.0515, r_hip_yaw: 0.0751, r_hip_roll: -0.117, r_hip_pitch: 0.587, r_knee: 0.744, r_ankle_pitch: 0.1386,
    r_ankle_roll: 0.0866}
- beat: 3.625
  pose: {head_pan: -0.1036, head_tilt: -0.0277, l_shoulder_pitch: 1.1258, l_shoulder_roll: 0.2318, l_elbow: 0.971, r_shoulder_pitch: 0.9675, r_shoulder_roll: -0.3023, r_elbow: 2.2711, l_hip_yaw: 0.0387,
    l_hip_roll: 0.0219, l_hip_pitch: 0.0382, l_knee: 0.6463, l_ankle_pitch: 0.5862, l_ankle_roll: -0.0522, r_hip_yaw: 0.0417, r_hip_roll: -0.1153, r_hip_pitch: 0.5774, r_knee: 0.7483, r_ankle_pitch: 0.1488,
    r_ankle_roll: 0.085}
- beat: 3.75
  pose: {head_pan: -0.1057, head_tilt: -0.0234, l_shoulder_pitch: 1.1272, l_shoulder_roll: 0.2341, l_elbow: 0.9699, r_shoulder_pitch: 0.9677, r_shoulder_roll: -0.303, r_elbow: 2.2733, l_hip_yaw: 0.0079,
    l_hip_roll: 0.0213, l_hip_pitch: 0.05, l_knee: 0.6478, l_ankle_pitch: 0.5794, l_ankle_roll: -0.0525, r_hip_yaw: 0.0104, r_hip_roll: -0.1154, r_hip_pitch: 0.5754, r_knee: 0.745, r_ankle_pitch: 0.1511,
    r_ankle_roll: 0.0843}
- beat: 3.875
  pose: {head_pan: -0.1069, head_tilt: -0.0225, l_shoulder_pitch: 1.1378, l_shoulder_roll: 0.2339, l_elbow: 0.9655, r_shoulder_pitch: 0.9749, r_shoulder_roll: -0.307, r_elbow: 2.2747, l_hip_yaw: -0.0121,
    l_hip_roll: 0.0235, l_hip_pitch: 0.0626, l_knee: 0.6503, l_ankle_pitch: 0.5744, l_ankle_roll: -0.0536, r_hip_yaw: -0.0103, r_hip_roll: -0.113, r_hip_pitch: 0.576, r_knee: 0.7385, r_ankle_pitch: 0.1491,
    r_ankle_roll: 0.083}
- beat: 4
  pose: {head_pan: -0.1071, head_tilt: -0.0231, l_shoulder_pitch: 1.1452, l_shoulder_roll: 0.2329, l_elbow: 0.9653, r_shoulder_pitch: 0.978, r_shoulder_roll: -0.3101, r_elbow: 2.2748, l_hip_yaw: -0.0234,
    l_hip_roll: 0.0259, l_hip_pitch: 0.0719, l_knee: 0.6524, l_ankle_pitch: 0.5713, l_ankle_roll: -0.0545, r_hip_yaw: -0.0221, r_hip_roll: -0.1106, r_hip_pitch: 0.5773, r_knee: 0.7331, r_ankle_pitch: 0.1466,
    r_ankle_roll: 0.0819}
- beat: 4.125
  pose: {head_pan: -0.107, head_tilt: -0.0242, l_shoulder_pitch: 1.1518, l_shoulder_roll: 0.2318, l_elbow: 0.9669, r_shoulder_pitch: 0.9789, r_shoulder_roll: -0.3128, r_elbow: 2.2747, l_hip_yaw: -0.0341,
    l_hip_roll: 0.0286, l_hip_pitch: 0.0816, l_knee: 0.6546, l_ankle_pitch: 0.5681, l_ankle_roll: -0.0557, r_hip_yaw: -0.0334, r_hip_roll: -0.1078, r_hip_pitch: 0.5788, r_knee: 0.7272, r_ankle_pitch: 0.1435,
    r_ankle_roll: 0.0808}
- beat: 4.25
  pose: {head_pan: -0.1056, head_tilt: -0.0271, l_shoulder_pitch: 1.1588, l_shoulder_roll: 0.2305, l_elbow: 0.9744, r_shoulder_pitch: 0.9724, r_shoulder_roll: -0.3148, r_elbow: 2.2743, l_hip_yaw: -0.0501,
    l_hip_roll: 0.034, l_hip_pitch: 0.0989, l_knee: 0.6585, l_ankle_pitch: 0.563, l_ankle_roll: -0.0578, r_hip_yaw: -0.0506, r_hip_roll: -0.1024, r_hip_pitch: 0.5826, r_knee: 0.7165, r_ankle_pitch: 0.1373,
    r_ankle_roll: 0.0786}
- beat: 4.375
  pose: {head_pan: -0.102, head_tilt: -0.0293, l_shoulder_pitch: 1.1613, l_shoulder_roll: 0.2308, l_elbow: 0.9871, r_shoulder_pitch: 0.9502, r_shoulder_roll: -0.3107, r_elbow: 2.2752, l_hip_yaw: -0.0711,
    l_hip_roll: 0.0433, l_hip_pitch: 0.127, l_knee: 0.6646, l_ankle_pitch: 0.555, l_ankle_roll: -0.0617, r_hip_yaw: -0.0735, r_hip_roll: -0.0931, r_hip_pitch: 0.5906, r_knee: 0.699, r_ankle_pitch: 0.1259,
    r_ankle_roll: 0.0748}
- beat: 4.5
  pose: {head_pan: -0.0986, head_tilt: -0.0223, l_shoulder_pitch: 1.1602, l_shoulder_roll: 0.2305, l_elbow: 0.9891, r_shoulder_pitch: 0.9413, r_shoulder_roll: -0.2992, r_elbow: 2.275, l_hip_yaw: -0.0913,
    l_hip_roll: 0.0543, l_hip_pitch: 0.1626, l_knee: 0.6716, l_ankle_pitch: 0.5452, l_ankle_roll: -0.0662, r_hip_yaw: -0.0963, r_hip_roll: -0.0823, r_hip_pitch: 0.6036, r_knee: 0.6775, r_ankle_pitch: 0.1101,
    r_ankle_roll: 0.0705}
- beat: 4.625
  pose: {head_pan: -0.0983, head_tilt: -0.0139, l_shoulder_pitch: 1.1569, l_shoulder_roll: 0.2272, l_elbow: 0.9827, r_shoulder_pitch: 0.9548, r_shoulder_roll: -0.2894, r_elbow: 2.2724, l_hip_yaw: -0.103,
    l_hip_roll: 0.0601, l_hip_pitch: 0.189, l_knee: 0.676, l_ankle_pitch: 0.5376, l_ankle_roll: -0.0687, r_hip_yaw: -0.1099, r_hip_roll: -0.0767, r_hip_pitch: 0.6153, r_knee: 0.6623, r_ankle_pitch: 0.0977,
    r_ankle_roll: 0.0683}
- beat: 4.75
  pose: {head_pan: -0.0991, head_tilt: -0.0088, l_shoulder_pitch: 1.16, l_shoulder_roll: 0.2235, l_elbow: 0.9796, r_shoulder_pitch: 0.9602, r_shoulder_roll: -0.2846, r_elbow: 2.2747, l_hip_yaw: -0.107,
    l_hip_roll: 0.0607, l_hip_pitch: 0.2012, l_knee: 0.677, l_ankle_pitch: 0.5336, l_ankle_roll: -0.069, r_hip_yaw: -0.115, r_hip_roll: -0.0762, r_hip_pitch: 0.622, r_knee: 0.6561, r_ankle_pitch: 0.0919,
    r_ankle_roll: 0.0681}
- beat: 4.875
  pose: {head_pan: -0.0993, head_tilt: -0.0064, l_shoulder_pitch: 1.1672, l_shoulder_roll: 0.2197, l_elbow: 0.9805, r_shoulder_pitch: 0.9589, r_shoulder_roll: -0.2817, r_elbow: 2.2778, l_hip_yaw: -0.1089,
    l_hip_roll: 0.0605, l_hip_pitch: 0.2069, l_knee: 0.6773, l_ankle_pitch: 0.5316, l_ankle_roll: -0.0689, r_hip_yaw: -0.1173, r_hip_roll: -0.0764, r_hip_pitch: 0.6253, r_knee: 0.6533, r_ankle_pitch: 0.0892,
    r_ankle_roll: 0.0682}
- beat: 5
  pose: {head_pan: -0.099, head_tilt: -0.0059, l_shoulder_pitch: 1.1717, l_shoulder_roll: 0.2173, l_elbow: 0.9822, r_shoulder_pitch: 0.9572, r_shoulder_roll: -0.2799, r_elbow: 2.2789, l_hip_yaw: -0.1098,
    l_hip_roll: 0.06, l_hip_pitch: 0.2086, l_knee: 0.6772, l_ankle_pitch: 0.5308, l_ankle_roll: -0.0687, r_hip_yaw: -0.1183, r_hip_roll: -0.0769, r_hip_pitch: 0.6265, r_knee: 0.6527, r_ankle_pitch: 0.0885,
    r_ankle_roll: 0.0684}
- beat: 5.125
  pose: {head_pan: -0.0983, head_tilt: -0.006, l_shoulder_pitch: 1.1757, l_shoulder_roll: 0.215, l_elbow: 0.9845, r_shoulder_pitch: 0.9555, r_shoulder_roll: -0.2781, r_elbow: 2.2793, l_hip_yaw: -0.1104,
    l_hip_roll: 0.0592, l_hip_pitch: 0.209, l_knee: 0.6768, l_ankle_pitch: 0.5303, l_ankle_roll: -0.0684, r_hip_yaw: -0.119, r_hip_roll: -0.0777, r_hip_pitch: 0.6269, r_knee: 0.6529, r_ankle_pitch: 0.0885,
    r_ankle_roll: 0.0687}
- beat: 5.25
  pose: {head_pan: -0.0964, head_tilt: -0.0081, l_shoulder_pitch: 1.1782, l_shoulder_roll: 0.2144, l_elbow: 0.9895, r_shoulder_pitch: 0.9553, r_shoulder_roll: -0.2753, r_elbow: 2.2765, l_hip_yaw: -0.1089,
    l_hip_roll: 0.0564, l_hip_pitch: 0.2032, l_knee: 0.6751, l_ankle_pitch: 0.5313, l_ankle_roll: -0.0674, r_hip_yaw: -0.1171, r_hip_roll: -0.0805, r_hip_pitch: 0.6247, r_knee: 0.6569, r_ankle_pitch: 0.0916,
    r_ankle_roll: 0.0697}
- beat: 5.375
  pose: {head_pan: -0.0943, head_tilt: -0.0101, l_shoulder_pitch: 1.1759, l_shoulder_roll: 0.219, l_elbow: 0.9946, r_shoulder_pitch: 0.9646, r_shoulder_roll: -0.2747, r_elbow: 2.2678, l_hip_yaw: -0.0996,
    l_hip_roll: 0.0514, l_hip_pitch: 0.1833, l_knee: 0.6718, l_ankle_pitch: 0.537, l_ankle_roll: -0.0655, r_hip_yaw: -0.1063, r_hip_roll: -0.0853, r_hip_pitch: 0.6162, r_knee: 0.6682, r_ankle_pitch: 0.1006,
    r_ankle_roll: 0.0715}
- beat: 5.5
  pose: {head_pan: -0.095, head_tilt: -0.009, l_shoulder_pitch: 1.172, l_shoulder_roll: 0.224, l_elbow: 0.9932, r_shoulder_pitch: 0.9761, r_shoulder_roll: -0.283, r_elbow: 2.2601, l_hip_yaw: -0.0759, l_hip_roll: 0.051,
    l_hip_pitch: 0.1579, l_knee: 0.671, l_ankle_pitch: 0.548, l_ankle_roll: -0.0647, r_hip_yaw: -0.0806, r_hip_roll: -0.0853, r_hip_pitch: 0.6055, r_knee: 0.6784, r_ankle_pitch: 0.1079, r_ankle_roll: 0.0717}
- beat: 5.625
  pose: {head_pan: -0.0954, head_tilt: -0.0123, l_shoulder_pitch: 1.1687, l_shoulder_roll: 0.233, l_elbow: 0.9952, r_shoulder_pitch: 0.9588, r_shoulder_roll: -0.2871, r_elbow: 2.2625, l_hip_yaw: -0.0429,
    l_hip_roll: 0.0586, l_hip_pitch: 0.15, l_knee: 0.6757, l_ankle_pitch: 0.558, l_ankle_roll: -0.0667, r_hip_yaw: -0.0473, r_hip_roll: -0.0771, r_hip_pitch: 0.605, r_knee: 0.6741, r_ankle_pitch: 0.1015,
    r_ankle_roll: 0.0691}
- beat: 5.75
  pose: {head_pan: -0.0959, head_tilt: -0.0157, l_shoulder_pitch: 1.1653, l_shoulder_roll: 0.2423, l_elbow: 0.9918, r_shoulder_pitch: 0.9358, r_shoulder_roll: -0.286, r_elbow: 2.2665, l_hip_yaw: -0.0115,
    l_hip_roll: 0.0658, l_hip_pitch: 0.152, l_knee: 0.6812, l_ankle_pitch: 0.565, l_ankle_roll: -0.0689, r_hip_yaw: -0.0164, r_hip_roll: -0.0698, r_hip_pitch: 0.6105, r_knee: 0.6646, r_ankle_pitch: 0.0898,
    r_ankle_roll: 0.0668}
- beat: 5.875
  pose: {head_pan: -0.098, head_tilt: -0.0165, l_shoulder_pitch: 1.1628, l_shoulder_roll: 0.2437, l_elbow: 0.9865, r_shoulder_pitch: 0.925, r_shoulder_roll: -0.2879, r_elbow: 2.2682, l_hip_yaw: 0.008, l_hip_roll: 0.069,
    l_hip_pitch: 0.154, l_knee: 0.6845, l_ankle_pitch: 0.5689, l_ankle_roll: -0.0697, r_hip_yaw: 0.0028, r_hip_roll: -0.0666, r_hip_pitch: 0.6147, r_knee: 0.6585, r_ankle_pitch: 0.0822, r_ankle_roll: 0.066}
- beat: 6
  pose: {head_pan: -0.1, head_tilt: -0.0168, l_shoulder_pitch: 1.1608, l_shoulder_roll: 0.2426, l_elbow: 0.9837, r_shoulder_pitch: 0.9202, r_shoulder_roll: -0.2904, r_elbow: 2.2688, l_hip_yaw: 0.0186, l_hip_roll: 0.0703,
    l_hip_pitch: 0.1548, l_knee: 0.6862, l_ankle_pitch: 0.5711, l_ankle_roll: -0.0699, r_hip_yaw: 0.0132, r_hip_roll: -0.0653, r_hip_pitch: 0.617, r_knee: 0.6555, r_ankle_pitch: 0.0782, r_ankle_roll: 0.0658}
- beat: 6.125
  pose: {head_pan: -0.1025, head_tilt: -0.0172, l_shoulder_pitch: 1.1582, l_shoulder_roll: 0.2398, l_elbow: 0.9825, r_shoulder_pitch: 0.9168, r_shoulder_roll: -0.2939, r_elbow: 2.2689, l_hip_yaw: 0.0279,
    l_hip_roll: 0.071, l_hip_pitch: 0.1549, l_knee: 0.6874, l_ankle_pitch: 0.573, l_ankle_roll: -0.07, r_hip_yaw: 0.0224, r_hip_roll: -0.0647, r_hip_pitch: 0.6187, r_knee: 0.6533, r_ankle_pitch: 0.0751,
    r_ankle_roll: 0.0659}
- beat: 6.25
  pose: {head_pan: -0.1072, head_tilt: -0.0178, l_shoulder_pitch: 1.154, l_shoulder_roll: 0.2333, l_elbow: 0.985, r_shoulder_pitch: 0.9126, r_shoulder_roll: -0.2998, r_elbow: 2.2689, l_hip_yaw: 0.0408,
    l_hip_roll: 0.0716, l_hip_pitch: 0.1545, l_knee: 0.6888, l_ankle_pitch: 0.5758, l_ankle_roll: -0.0698, r_hip_yaw: 0.0352, r_hip_roll: -0.0643, r_hip_pitch: 0.6209, r_knee: 0.6507, r_ankle_pitch: 0.0712,
    r_ankle_roll: 0.0662}
- beat: 6.375
  pose: {head_pan: -0.1132, head_tilt: -0.0189, l_shoulder_pitch: 1.1509, l_shoulder_roll: 0.2199, l_elbow: 1.0035, r_shoulder_pitch: 0.9082, r_shoulder_roll: -0.3043, r_elbow: 2.269, l_hip_yaw: 0.0535,
    l_hip_roll: 0.0714, l_hip_pitch: 0.1545, l_knee: 0.6902, l_ankle_pitch: 0.5783, l_ankle_roll: -0.0692, r_hip_yaw: 0.0477, r_hip_roll: -0.0648, r_hip_pitch: 0.6235, r_knee: 0.648, r_ankle_pitch: 0.0671,
    r_ankle_roll: 0.067}
- beat: 6.5
  pose: {head_pan: -0.1159, head_tilt: -0.0232, l_shoulder_pitch: 1.1532, l_shoulder_roll: 0.2061, l_elbow: 1.034, r_shoulder_pitch: 0.9004, r_shoulder_roll: -0.3006, r_elbow: 2.268, l_hip_yaw: 0.0625,
    l_hip_roll: 0.0688, l_hip_pitch: 0.1559, l_knee: 0.6904, l_ankle_pitch: 0.5791, l_ankle_roll: -0.068, r_hip_yaw: 0.0564, r_hip_roll: -0.0675, r_hip_pitch: 0.6269, r_knee: 0.646, r_ankle_pitch: 0.0636,
    r_ankle_roll: 0.0685}
- beat: 6.625
  pose: {head_pan: -0.115, head_tilt: -0.0308, l_shoulder_pitch: 1.155, l_shoulder_roll: 0.2005, l_elbow: 1.0461, r_shoulder_pitch: 0.8801, r_shoulder_roll: -0.2956, r_elbow: 2.2652, l_hip_yaw: 0.0721,
    l_hip_roll: 0.0641, l_hip_pitch: 0.1499, l_knee: 0.6877, l_ankle_pitch: 0.5805, l_ankle_roll: -0.0661, r_hip_yaw: 0.0663, r_hip_roll: -0.0726, r_hip_pitch: 0.6278, r_knee: 0.6496, r_ankle_pitch: 0.0645,
    r_ankle_roll: 0.0707}
- beat: 6.75
  pose: {head_pan: -0.1117, head_tilt: -0.0361, l_shoulder_pitch: 1.1422, l_shoulder_roll: 0.1993, l_elbow: 1.0452, r_shoulder_pitch: 0.8547, r_shoulder_roll: -0.2968, r_elbow: 2.2659, l_hip_yaw: 0.0807,
    l_hip_roll: 0.0585, l_hip_pitch: 0.1333, l_knee: 0.6817, l_ankle_pitch: 0.5832, l_ankle_roll: -0.064, r_hip_yaw: 0.0759, r_hip_roll: -0.0786, r_hip_pitch: 0.6236, r_knee: 0.661, r_ankle_pitch: 0.0723,
    r_ankle_roll: 0.0731}
- beat: 6.875
  pose: {head_pan: -0.1075, head_tilt: -0.0386, l_shoulder_pitch: 1.1248, l_shoulder_roll: 0.1982, l_elbow: 1.0425, r_shoulder_pitch: 0.8409, r_shoulder_roll: -0.2997, r_elbow: 2.2687, l_hip_yaw: 0.0846,
    l_hip_roll: 0.0525, l_hip_pitch: 0.1177, l_knee: 0.6755, l_ankle_pitch: 0.5849, l_ankle_roll: -0.0619, r_hip_yaw: 0.0808, r_hip_roll: -0.0849, r_hip_pitch: 0.619, r_knee: 0.673, r_ankle_pitch: 0.0812,
    r_ankle_roll: 0.0756}
- beat: 7
  pose: {head_pan: -0.1044, head_tilt: -0.0398, l_shoulder_pitch: 1.1136, l_shoulder_roll: 0.197, l_elbow: 1.0399, r_shoulder_pitch: 0.8353, r_shoulder_roll: -0.3015, r_elbow: 2.271, l_hip_yaw: 0.0861,
    l_hip_roll: 0.0483, l_hip_pitch: 0.1084, l_knee: 0.6715, l_ankle_pitch: 0.5856, l_ankle_roll: -0.0603, r_hip_yaw: 0.083, r_hip_roll: -0.0892, r_hip_pitch: 0.6164, r_knee: 0.6807, r_ankle_pitch: 0.0869,
    r_ankle_roll: 0.0772}
- beat: 7.125
  pose: {head_pan: -0.1013, head_tilt: -0.0409, l_shoulder_pitch: 1.1045, l_shoulder_roll: 0.195, l_elbow: 1.0358, r_shoulder_pitch: 0.8336, r_shoulder_roll: -0.303, r_elbow: 2.2739, l_hip_yaw: 0.0867,
    l_hip_roll: 0.044, l_hip_pitch: 0.1007, l_knee: 0.6679, l_ankle_pitch: 0.5859, l_ankle_roll: -0.0588, r_hip_yaw: 0.0841, r_hip_roll: -0.0936, r_hip_pitch: 0.6143, r_knee: 0.6874, r_ankle_pitch: 0.0919,
    r_ankle_roll: 0.0789}
- beat: 7.25
  pose: {head_pan: -0.0967, head_tilt: -0.0421, l_shoulder_pitch: 1.0942, l_shoulder_roll: 0.1905, l_elbow: 1.0269, r_shoulder_pitch: 0.836, r_shoulder_roll: -0.3048, r_elbow: 2.279, l_hip_yaw: 0.0864,
    l_hip_roll: 0.0376, l_hip_pitch: 0.0912, l_knee: 0.6631, l_ankle_pitch: 0.5858, l_ankle_roll: -0.0564, r_hip_yaw: 0.0845, r_hip_roll: -0.1001, r_hip_pitch: 0.6119, r_knee: 0.6963, r_ankle_pitch: 0.0984,
    r_ankle_roll: 0.0813}
- beat: 7.375
  pose: {head_pan: -0.0927, head_tilt: -0.0415, l_shoulder_pitch: 1.0942, l_shoulder_roll: 0.1808, l_elbow: 1.013, r_shoulder_pitch: 0.8525, r_shoulder_roll: -0.3057, r_elbow: 2.284, l_hip_yaw: 0.0832,
    l_hip_roll: 0.033, l_hip_pitch: 0.0883, l_knee: 0.6607, l_ankle_pitch: 0.5847, l_ankle_roll: -0.0546, r_hip_yaw: 0.0815, r_hip_roll: -0.1047, r_hip_pitch: 0.6112, r_knee: 0.7004, r_ankle_pitch: 0.1015,
    r_ankle_roll: 0.0831}
- beat: 7.5
  pose: {head_pan: -0.0923, head_tilt: -0.0365, l_shoulder_pitch: 1.1093, l_shoulder_roll: 0.1692, l_elbow: 1.0039, r_shoulder_pitch: 0.8738, r_shoulder_roll: -0.3012, r_elbow: 2.2836, l_hip_yaw: 0.0783,
    l_hip_roll: 0.039, l_hip_pitch: 0.0978, l_knee: 0.6655, l_ankle_pitch: 0.5839, l_ankle_roll: -0.0566, r_hip_yaw: 0.0761, r_hip_roll: -0.0984, r_hip_pitch: 0.6122, r_knee: 0.6921, r_ankle_pitch: 0.0963,
    r_ankle_roll: 0.0808}
- beat: 7.625
  pose: {head_pan: -0.0931, head_tilt: -0.0264, l_shoulder_pitch: 1.127, l_shoulder_roll: 0.1625, l_elbow: 0.9961, r_shoulder_pitch: 0.8812, r_shoulder_roll: -0.2946, r_elbow: 2.2882, l_hip_yaw: 0.0744,
    l_hip_roll: 0.0558, l_hip_pitch: 0.1076, l_knee: 0.6747, l_ankle_pitch: 0.5865, l_ankle_roll: -0.0626, r_hip_yaw: 0.0717, r_hip_roll: -0.0813, r_hip_pitch: 0.6094, r_knee: 0.6797, r_ankle_pitch: 0.0898,
    r_ankle_roll: 0.0745}
- beat: 7.75
  pose: {head_pan: -0.0937, head_tilt: -0.0109, l_shoulder_pitch: 1.1384, l_shoulder_roll: 0.1587, l_elbow: 0.9966, r_shoulder_pitch: 0.8844, r_shoulder_roll: -0.2903, r_elbow: 2.2965, l_hip_yaw: 0.071,
    l_hip_roll: 0.0724, l_hip_pitch: 0.1136, l_knee: 0.6829, l_ankle_pitch: 0.5898, l_ankle_roll: -0.0685, r_hip_yaw: 0.0682, r_hip_roll: -0.0646, r_hip_pitch: 0.6051, r_knee: 0.6704, r_ankle_pitch: 0.0858,
    r_ankle_roll: 0.0685}
- beat: 7.875
  pose: {head_pan: -0.0941, head_tilt: -0.0008, l_shoulder_pitch: 1.1419, l_shoulder_roll: 0.1546, l_elbow: 1.0026, r_shoulder_pitch: 0.8843, r_shoulder_roll: -0.2878, r_elbow: 2.3003, l_hip_yaw: 0.0678,
    l_hip_roll: 0.0817, l_hip_pitch: 0.1177, l_knee: 0.6877, l_ankle_pitch: 0.5914, l_ankle_roll: -0.0719, r_hip_yaw: 0.0649, r_hip_roll: -0.0551, r_hip_pitch: 0.6028, r_knee: 0.665, r_ankle_pitch: 0.0836,
    r_ankle_roll: 0.065}
- beat: 8
  pose: {head_pan: -0.094, head_tilt: 0.0026, l_shoulder_pitch: 1.1414, l_shoulder_roll: 0.1511, l_elbow: 1.0079, r_shoulder_pitch: 0.882, r_shoulder_roll: -0.2865, r_elbow: 2.3009, l_hip_yaw: 0.0647, l_hip_roll: 0.0856,
    l_hip_pitch: 0.1198, l_knee: 0.6897, l_ankle_pitch: 0.5918, l_ankle_roll: -0.0732, r_hip_yaw: 0.0617, r_hip_roll: -0.0512, r_hip_pitch: 0.6016, r_knee: 0.6628, r_ankle_pitch: 0.083, r_ankle_roll: 0.0636}
- beat: 8.125
  pose: {head_pan: -0.0935, head_tilt: 0.0038, l_shoulder_pitch: 1.1394, l_shoulder_roll: 0.1473, l_elbow: 1.0135, r_shoulder_pitch: 0.8784, r_shoulder_roll: -0.2854, r_elbow: 2.3004, l_hip_yaw: 0.0607,
    l_hip_roll: 0.0879, l_hip_pitch: 0.1213, l_knee: 0.6909, l_ankle_pitch: 0.5916, l_ankle_roll: -0.074, r_hip_yaw: 0.0577, r_hip_roll: -0.0488, r_hip_pitch: 0.6004, r_knee: 0.6617, r_ankle_pitch: 0.0832,
    r_ankle_roll: 0.0627}
- beat: 8.25
  pose: {head_pan: -0.0919, head_tilt: -0.0009, l_shoulder_pitch: 1.1318, l_shoulder_roll: 0.1414, l_elbow: 1.0234, r_shoulder_pitch: 0.8693, r_shoulder_roll: -0.2838, r_elbow: 2.2965, l_hip_yaw: 0.0512,
    l_hip_roll: 0.0872, l_hip_pitch: 0.1212, l_knee: 0.6903, l_ankle_pitch: 0.5901, l_ankle_roll: -0.0738, r_hip_yaw: 0.0483, r_hip_roll: -0.0493, r_hip_pitch: 0.5982, r_knee: 0.6635, r_ankle_pitch: 0.0863,
    r_ankle_roll: 0.0627}
- beat: 8.375
  pose: {head_pan: -0.0884, head_tilt: -0.0215, l_shoulder_pitch: 1.1095, l_shoulder_roll: 0.1424, l_elbow: 1.038, r_shoulder_pitch: 0.85, r_shoulder_roll: -0.2797, r_elbow: 2.2843, l_hip_yaw: 0.0302, l_hip_roll: 0.0745,
    l_hip_pitch: 0.11, l_knee: 0.6816, l_ankle_pitch: 0.5854, l_ankle_roll: -0.0695, r_hip_yaw: 0.0284, r_hip_roll: -0.0617, r_hip_pitch: 0.5919, r_knee: 0.679, r_ankle_pitch: 0.1009, r_ankle_roll: 0.0667}
- beat: 8.5
  pose: {head_pan: -0.0848, head_tilt: -0.0439, l_shoulder_pitch: 1.0792, l_shoulder_roll: 0.1701, l_elbow: 1.0396, r_shoulder_pitch: 0.8289, r_shoulder_roll: -0.2659, r_elbow: 2.2696, l_hip_yaw: 0.0014,
    l_hip_roll: 0.0503, l_hip_pitch: 0.0814, l_knee: 0.6648, l_ankle_pitch: 0.58, l_ankle_roll: -0.062, r_hip_yaw: 0.0018, r_hip_roll: -0.0858, r_hip_pitch: 0.5787, r_knee: 0.7121, r_ankle_pitch: 0.13,
    r_ankle_roll: 0.0741}
- beat: 8.625
  pose: {head_pan: -0.0814, head_tilt: -0.046, l_shoulder_pitch: 1.0817, l_shoulder_roll: 0.201, l_elbow: 1.0106, r_shoulder_pitch: 0.8249, r_shoulder_roll: -0.2434, r_elbow: 2.2677, l_hip_yaw: -0.0222,
    l_hip_roll: 0.0356, l_hip_pitch: 0.0666, l_knee: 0.6553, l_ankle_pitch: 0.5757, l_ankle_roll: -0.0581, r_hip_yaw: -0.0205, r_hip_roll: -0.1007, r_hip_pitch: 0.5705, r_knee: 0.7322, r_ankle_pitch: 0.1484,
    r_ankle_roll: 0.0782}
- beat: 8.75
  pose: {head_pan: -0.0796, head_tilt: -0.0462, l_shoulder_pitch: 1.1024, l_shoulder_roll: 0.21, l_elbow: 0.9906, r_shoulder_pitch: 0.8326, r_shoulder_roll: -0.2289, r_elbow: 2.2717, l_hip_yaw: -0.0333,
    l_hip_roll: 0.0352, l_hip_pitch: 0.0764, l_knee: 0.656, l_ankle_pitch: 0.5713, l_ankle_roll: -0.0585, r_hip_yaw: -0.0321, r_hip_roll: -0.101, r_hip_pitch: 0.5738, r_knee: 0.728, r_ankle_pitch: 0.1459,
    r_ankle_roll: 0.0777}
- beat: 8.875
  pose: {head_pan: -0.0796, head_tilt: -0.0486, l_shoulder_pitch: 1.1105, l_shoulder_roll: 0.2067, l_elbow: 0.9886, r_shoulder_pitch: 0.8351, r_shoulder_roll: -0.2264, r_elbow: 2.2728, l_hip_yaw: -0.0371,
    l_hip_roll: 0.0378, l_hip_pitch: 0.0882, l_knee: 0.6585, l_ankle_pitch: 0.5684, l_ankle_roll: -0.0595, r_hip_yaw: -0.0368, r_hip_roll: -0.0984, r_hip_pitch: 0.5786, r_knee: 0.72, r_ankle_pitch: 0.1395,
    r_ankle_roll: 0.0767}
- beat: 9
  pose: {head_pan: -0.0803, head_tilt: -0.0498, l_shoulder_pitch: 1.1106, l_shoulder_roll: 0.202, l_elbow: 0.9922, r_shoulder_pitch: 0.8344, r_shoulder_roll: -0.2281, r_elbow: 2.2725, l_hip_yaw: -0.0386,
    l_hip_roll: 0.0398, l_hip_pitch: 0.0959, l_knee: 0.6604, l_ankle_pitch: 0.5668, l_ankle_roll: -0.0601, r_hip_yaw: -0.0389, r_hip_roll: -0.0963, r_hip_pitch: 0.5819, r_knee: 0.7145, r_ankle_pitch: 0.1349,
    r_ankle_roll: 0.076}
- beat: 9.125
  pose: {head_pan: -0.0812, head_tilt: -0.0504, l_shoulder_pitch: 1.1086, l_shoulder_roll: 0.1964, l_elbow: 0.9976, r_shoulder_pitch: 0.8329, r_shoulder_roll: -0.2312, r_elbow: 2.2716, l_hip_yaw: -0.04,
    l_hip_roll: 0.0419, l_hip_pitch: 0.1038, l_knee: 0.6623, l_ankle_pitch: 0.5652, l_ankle_roll: -0.0607, r_hip_yaw: -0.0409, r_hip_roll: -0.0942, r_hip_pitch: 0.5853, r_knee: 0.7088, r_ankle_pitch: 0.1303,
    r_ankle_roll: 0.0754}
- beat: 9.25
  pose: {head_pan: -0.0834, head_tilt: -0.0488, l_shoulder_pitch: 1.1017, l_shoulder_roll: 0.187, l_elbow: 1.0089, r_shoulder_pitch: 0.8305, r_shoulder_roll: -0.2386, r_elbow: 2.2692, l_hip_yaw: -0.0426,
    l_hip_roll: 0.0452, l_hip_pitch: 0.1169, l_knee: 0.6654, l_ankle_pitch: 0.5626, l_ankle_roll: -0.0616, r_hip_yaw: -0.0445, r_hip_roll: -0.0908, r_hip_pitch: 0.5908, r_knee: 0.6994, r_ankle_pitch: 0.1228,
    r_ankle_roll: 0.0744}
- beat: 9.375
  pose: {head_pan: -0.0861, head_tilt: -0.0443, l_shoulder_pitch: 1.0944, l_shoulder_roll: 0.1768, l_elbow: 1.0224, r_shoulder_pitch: 0.835, r_shoulder_roll: -0.2486, r_elbow: 2.2646, l_hip_yaw: -0.0483,
    l_hip_roll: 0.0491, l_hip_pitch: 0.1359, l_knee: 0.6694, l_ankle_pitch: 0.5582, l_ankle_roll: -0.0628, r_hip_yaw: -0.0517, r_hip_roll: -0.0868, r_hip_pitch: 0.5989, r_knee: 0.6869, r_ankle_pitch: 0.1127,
    r_ankle_roll: 0.0731}
- beat: 9.5
  pose: {head_pan: -0.0874, head_tilt: -0.0469, l_shoulder_pitch: 1.0954, l_shoulder_roll: 0.1764, l_elbow: 1.0392, r_shoulder_pitch: 0.8476, r_shoulder_roll: -0.2535, r_elbow: 2.2627, l_hip_yaw: -0.0594,
    l_hip_roll: 0.0516, l_hip_pitch: 0.1539, l_knee: 0.6722, l_ankle_pitch: 0.5525, l_ankle_roll: -0.0638, r_hip_yaw: -0.064, r_hip_roll: -0.0843, r_hip_pitch: 0.6061, r_knee: 0.6769, r_ankle_pitch: 0.1051,
    r_ankle_roll: 0.0721}
- beat: 9.625
  pose: {head_pan: -0.0875, head_tilt: -0.0528, l_shoulder_pitch: 1.094, l_shoulder_roll: 0.1867, l_elbow: 1.0645, r_shoulder_pitch: 0.845, r_shoulder_roll: -0.2504, r_elbow: 2.2625, l_hip_yaw: -0.0738,
    l_hip_roll: 0.0552, l_hip_pitch: 0.1609, l_knee: 0.6734, l_ankle_pitch: 0.5493, l_ankle_roll: -0.0657, r_hip_yaw: -0.0788, r_hip_roll: -0.0809, r_hip_pitch: 0.6058, r_knee: 0.6743, r_ankle_pitch: 0.1054,
    r_ankle_roll: 0.0706}
- beat: 9.75
  pose: {head_pan: -0.0869, head_tilt: -0.0533, l_shoulder_pitch: 1.0828, l_shoulder_roll: 0.1922, l_elbow: 1.0756, r_shoulder_pitch: 0.836, r_shoulder_roll: -0.2418, r_elbow: 2.2578, l_hip_yaw: -0.0896,
    l_hip_roll: 0.0583, l_hip_pitch: 0.1546, l_knee: 0.6728, l_ankle_pitch: 0.5494, l_ankle_roll: -0.0674, r_hip_yaw: -0.0938, r_hip_roll: -0.0784, r_hip_pitch: 0.597, r_knee: 0.6798, r_ankle_pitch: 0.114,
    r_ankle_roll: 0.0694}
- beat: 9.875
  pose: {head_pan: -0.0867, head_tilt: -0.0524, l_shoulder_pitch: 1.0745, l_shoulder_roll: 0.194, l_elbow: 1.0733, r_shoulder_pitch: 0.835, r_shoulder_roll: -0.2368, r_elbow: 2.2542, l_hip_yaw: -0.1022,
    l_hip_roll: 0.0597, l_hip_pitch: 0.1475, l_knee: 0.672, l_ankle_pitch: 0.5498, l_ankle_roll: -0.0683, r_hip_yaw: -0.1057, r_hip_roll: -0.0774, r_hip_pitch: 0.5889, r_knee: 0.6856, r_ankle_pitch: 0.122,
    r_ankle_roll: 0.0688}
- beat: 10
  pose: {head_pan: -0.0868, head_tilt: -0.0516, l_shoulder_pitch: 1.0718, l_shoulder_roll: 0.1951, l_elbow: 1.0682, r_shoulder_pitch: 0.8375, r_shoulder_roll: -0.235, r_elbow: 2.2531, l_hip_yaw: -0.1106,
    l_hip_roll: 0.0608, l_hip_pitch: 0.1437, l_knee: 0.6717, l_ankle_pitch: 0.55, l_ankle_roll: -0.069, r_hip_yaw: -0.1136, r_hip_roll: -0.0766, r_hip_pitch: 0.584, r_knee: 0.6888, r_ankle_pitch: 0.1268,
    r_ankle_roll: 0.0685}
- beat: 10.125
  pose: {head_pan: -0.087, head_tilt: -0.0507, l_shoulder_pitch: 1.0714, l_shoulder_roll: 0.1962, l_elbow: 1.0606, r_shoulder_pitch: 0.8424, r_shoulder_roll: -0.2343, r_elbow: 2.253, l_hip_yaw: -0.1196,
    l_hip_roll: 0.0622, l_hip_pitch: 0.1404, l_knee: 0.6717, l_ankle_pitch: 0.55, l_ankle_roll: -0.0698, r_hip_yaw: -0.1222, r_hip_roll: -0.0756, r_hip_pitch: 0.579, r_knee: 0.6916, r_ankle_pitch: 0.1314,
    r_ankle_roll: 0.068}
- beat: 10.25
  pose: {head_pan: -0.0874, head_tilt: -0.048, l_shoulder_pitch: 1.0776, l_shoulder_roll: 0.1972, l_elbow: 1.0436, r_shoulder_pitch: 0.8542, r_shoulder_roll: -0.2359, r_elbow: 2.2554, l_hip_yaw: -0.136,
    l_hip_roll: 0.066, l_hip_pitch: 0.1371, l_knee: 0.6725, l_ankle_pitch: 0.5497, l_ankle_roll: -0.0717, r_hip_yaw: -0.138, r_hip_roll: -0.0726, r_hip_pitch: 0.5711, r_knee: 0.6946, r_ankle_pitch: 0.1379,
    r_ankle_roll: 0.0669}
- beat: 10.375
  pose: {head_pan: -0.0862, head_tilt: -0.042, l_shoulder_pitch: 1.095, l_shoulder_roll: 0.1963, l_elbow: 1.0191, r_shoulder_pitch: 0.8699, r_shoulder_roll: -0.2409, r_elbow: 2.2608, l_hip_yaw: -0.1622,
    l_hip_roll: 0.0741, l_hip_pitch: 0.1361, l_knee: 0.6753, l_ankle_pitch: 0.5489, l_ankle_roll: -0.0755, r_hip_yaw: -0.1636, r_hip_roll: -0.0658, r_hip_pitch: 0.5601, r_knee: 0.6959, r_ankle_pitch: 0.1456,
    r_ankle_roll: 0.0644}
- beat: 10.5
  pose: {head_pan: -0.0816, head_tilt: -0.034, l_shoulder_pitch: 1.1159, l_shoulder_roll: 0.1949, l_elbow: 1.0047, r_shoulder_pitch: 0.8744, r_shoulder_roll: -0.2468, r_elbow: 2.2655, l_hip_yaw: -0.1903,
    l_hip_roll: 0.0857, l_hip_pitch: 0.1419, l_knee: 0.6798, l_ankle_pitch: 0.5468, l_ankle_roll: -0.0806, r_hip_yaw: -0.1916, r_hip_roll: -0.0559, r_hip_pitch: 0.5519, r_knee: 0.6925, r_ankle_pitch: 0.1496,
    r_ankle_roll: 0.061}
- beat: 10.625
  pose: {head_pan: -0.0781, head_tilt: -0.0268, l_shoulder_pitch: 1.1296, l_shoulder_roll: 0.1914, l_elbow: 1.011, r_shoulder_pitch: 0.875, r_shoulder_roll: -0.2529, r_elbow: 2.269, l_hip_yaw: -0.2099,
    l_hip_roll: 0.0967, l_hip_pitch: 0.1608, l_knee: 0.6842, l_ankle_pitch: 0.541, l_ankle_roll: -0.0852, r_hip_yaw: -0.2124, r_hip_roll: -0.0461, r_hip_pitch: 0.5557, r_knee: 0.682, r_ankle_pitch: 0.1439,
    r_ankle_roll: 0.0577}
- beat: 10.75
  pose: {head_pan: -0.0755, head_tilt: -0.0251, l_shoulder_pitch: 1.1274, l_shoulder_roll: 0.1894, l_elbow: 1.0282, r_shoulder_pitch: 0.8696, r_shoulder_roll: -0.2561, r_elbow: 2.2695, l_hip_yaw: -0.2186,
    l_hip_roll: 0.1015, l_hip_pitch: 0.179, l_knee: 0.6858, l_ankle_pitch: 0.5349, l_ankle_roll: -0.0871, r_hip_yaw: -0.2226, r_hip_roll: -0.042, r_hip_pitch: 0.5647, r_knee: 0.6728, r_ankle_pitch: 0.1361,
    r_ankle_roll: 0.0564}
- beat: 10.875
  pose: {head_pan: -0.0731, head_tilt: -0.0252, l_shoulder_pitch: 1.1209, l_shoulder_roll: 0.1905, l_elbow: 1.0401, r_shoulder_pitch: 0.863, r_shoulder_roll: -0.2578, r_elbow: 2.2688, l_hip_yaw: -0.2204,
    l_hip_roll: 0.1023, l_hip_pitch: 0.1876, l_knee: 0.686, l_ankle_pitch: 0.5319, l_ankle_roll: -0.0874, r_hip_yaw: -0.2252, r_hip_roll: -0.0412, r_hip_pitch: 0.5702, r_knee: 0.6688, r_ankle_pitch: 0.132,
    r_ankle_roll: 0.0561}
- beat: 11
  pose: {head_pan: -0.0714, head_tilt: -0.0252, l_shoulder_pitch: 1.1171, l_shoulder_roll: 0.1918, l_elbow: 1.0463, r_shoulder_pitch: 0.8593, r_shoulder_roll: -0.2589, r_elbow: 2.2682, l_hip_yaw: -0.2204,
    l_hip_roll: 0.1026, l_hip_pitch: 0.1914, l_knee: 0.686, l_ankle_pitch: 0.5306, l_ankle_roll: -0.0875, r_hip_yaw: -0.2256, r_hip_roll: -0.0409, r_hip_pitch: 0.5729, r_knee: 0.667, r_ankle_pitch: 0.1299,
    r_ankle_roll: 0.056}
- beat: 11.125
  pose: {head_pan: -0.0694, head_tilt: -0.0244, l_shoulder_pitch: 1.1152, l_shoulder_roll: 0.1932, l_elbow: 1.0503, r_shoulder_pitch: 0.8572, r_shoulder_roll: -0.2604, r_elbow: 2.2677, l_hip_yaw: -0.219,
    l_hip_roll: 0.1032, l_hip_pitch: 0.1938, l_knee: 0.6864, l_ankle_pitch: 0.5302, l_ankle_roll: -0.0877, r_hip_yaw: -0.2244, r_hip_roll: -0.0401, r_hip_pitch: 0.5747, r_knee: 0.6654, r_ankle_pitch: 0.1282,
    r_ankle_roll: 0.0558}
- beat: 11.25
  pose: {head_pan: -0.0656, head_tilt: -0.0222, l_shoulder_pitch: 1.1153, l_shoulder_roll: 0.1948, l_elbow: 1.0545, r_shoulder_pitch: 0.8557, r_shoulder_roll: -0.2632, r_elbow: 2.2671, l_hip_yaw: -0.2147,
    l_hip_roll: 0.1055, l_hip_pitch: 0.1963, l_knee: 0.6877, l_ankle_pitch: 0.5308, l_ankle_roll: -0.0883, r_hip_yaw: -0.2203, r_hip_roll: -0.0376, r_hip_pitch: 0.5765, r_knee: 0.6627, r_ankle_pitch: 0.1253,
    r_ankle_roll: 0.0549}
- beat: 11.375
  pose: {head_pan: -0.0575, head_tilt: -0.0187, l_shoulder_pitch: 1.1181, l_shoulder_roll: 0.1945, l_elbow: 1.0565, r_shoulder_pitch: 0.8539, r_shoulder_roll: -0.2671, r_elbow: 2.2667, l_hip_yaw: -0.2014,
    l_hip_roll: 0.1117, l_hip_pitch: 0.1941, l_knee: 0.6918, l_ankle_pitch: 0.5359, l_ankle_roll: -0.09, r_hip_yaw: -0.2068, r_hip_roll: -0.0306, r_hip_pitch: 0.5752, r_knee: 0.6591, r_ankle_pitch: 0.1219,
    r_ankle_roll: 0.0523}
- beat: 11.5
  pose: {head_pan: -0.0439, head_tilt: -0.0162, l_shoulder_pitch: 1.1147, l_shoulder_roll: 0.1957, l_elbow: 1.0569, r_shoulder_pitch: 0.8468, r_shoulder_roll: -0.2698, r_elbow: 2.2672, l_hip_yaw: -0.1712,
    l_hip_roll: 0.1211, l_hip_pitch: 0.1855, l_knee: 0.6986, l_ankle_pitch: 0.5472, l_ankle_roll: -0.0923, r_hip_yaw: -0.176, r_hip_roll: -0.0194, r_hip_pitch: 0.5718, r_knee: 0.6546, r_ankle_pitch: 0.1165,
    r_ankle_roll: 0.0483}
- beat: 11.625
  pose: {head_pan: -0.0314, head_tilt: -0.0115, l_shoulder_pitch: 1.1149, l_shoulder_roll: 0.1997, l_elbow: 1.0473, r_shoulder_pitch: 0.847, r_shoulder_roll: -0.277, r_elbow: 2.2701, l_hip_yaw: -0.1251,
    l_hip_roll: 0.1299, l_hip_pitch: 0.1845, l_knee: 0.7069, l_ankle_pitch: 0.5586, l_ankle_roll: -0.094, r_hip_yaw: -0.1301, r_hip_roll: -0.0086, r_hip_pitch: 0.5776, r_knee: 0.6439, r_ankle_pitch: 0.1022,
    r_ankle_roll: 0.0446}
- beat: 11.75
  pose: {head_pan: -0.0271, head_tilt: -0.0076, l_shoulder_pitch: 1.1213, l_shoulder_roll: 0.1986, l_elbow: 1.0319, r_shoulder_pitch: 0.8559, r_shoulder_roll: -0.2852, r_elbow: 2.2704, l_hip_yaw: -0.0826,
    l_hip_roll: 0.133, l_hip_pitch: 0.1885, l_knee: 0.7131, l_ankle_pitch: 0.5664, l_ankle_roll: -0.0939, r_hip_yaw: -0.0883, r_hip_roll: -0.0041, r_hip_pitch: 0.5879, r_knee: 0.6332, r_ankle_pitch: 0.0867,
    r_ankle_roll: 0.0434}
- beat: 11.875
  pose: {head_pan: -0.0276, head_tilt: -0.0056, l_shoulder_pitch: 1.1257, l_shoulder_roll: 0.1939, l_elbow: 1.0236, r_shoulder_pitch: 0.8618, r_shoulder_roll: -0.2901, r_elbow: 2.2699, l_hip_yaw: -0.0565,
    l_hip_roll: 0.1332, l_hip_pitch: 0.1904, l_knee: 0.7164, l_ankle_pitch: 0.571, l_ankle_roll: -0.0932, r_hip_yaw: -0.0627, r_hip_roll: -0.0033, r_hip_pitch: 0.5945, r_knee: 0.6273, r_ankle_pitch: 0.0775,
    r_ankle_roll: 0.0435}
- beat: 12
  pose: {head_pan: -0.0286, head_tilt: -0.0042, l_shoulder_pitch: 1.1279, l_shoulder_roll: 0.1901, l_elbow: 1.0201, r_shoulder_pitch: 0.865, r_shoulder_roll: -0.2925, r_elbow: 2.2695, l_hip_yaw: -0.0422,
    l_hip_roll: 0.1329, l_hip_pitch: 0.1908, l_knee: 0.7179, l_ankle_pitch: 0.5736, l_ankle_roll: -0.0927, r_hip_yaw: -0.0485, r_hip_roll: -0.0034, r_hip_pitch: 0.5978, r_knee: 0.6245, r_ankle_pitch: 0.0728,
    r_ankle_roll: 0.0438}
- beat: 12.125
  pose: {head_pan: -0.0297, head_tilt: -0.0023, l_shoulder_pitch: 1.1301, l_shoulder_roll: 0.1857, l_elbow: 1.0176, r_shoulder_pitch: 0.8684, r_shoulder_roll: -0.2942, r_elbow: 2.2691, l_hip_yaw: -0.029,
    l_hip_roll: 0.1323, l_hip_pitch: 0.1906, l_knee: 0.7191, l_ankle_pitch: 0.5761, l_ankle_roll: -0.0921, r_hip_yaw: -0.0355, r_hip_roll: -0.0038, r_hip_pitch: 0.6006, r_knee: 0.6224, r_ankle_pitch: 0.0689,
    r_ankle_roll: 0.0442}
- beat: 12.25
  pose: {head_pan: -0.0314, head_tilt: 0.002, l_shoulder_pitch: 1.1339, l_shoulder_roll: 0.1773, l_elbow: 1.015, r_shoulder_pitch: 0.8744, r_shoulder_roll: -0.2952, r_elbow: 2.2685, l_hip_yaw: -0.0092,
    l_hip_roll: 0.1309, l_hip_pitch: 0.189, l_knee: 0.7205, l_ankle_pitch: 0.5799, l_ankle_roll: -0.0911, r_hip_yaw: -0.0157, r_hip_roll: -0.0051, r_hip_pitch: 0.6043, r_knee: 0.62, r_ankle_pitch: 0.0636,
    r_ankle_roll: 0.0451}
- beat: 12.375
  pose: {head_pan: -0.0334, head_tilt: 0.0112, l_shoulder_pitch: 1.1407, l_shoulder_roll: 0.1624, l_elbow: 1.0136, r_shoulder_pitch: 0.8847, r_shoulder_roll: -0.2922, r_elbow: 2.2688, l_hip_yaw: 0.0154,
    l_hip_roll: 0.1285, l_hip_pitch: 0.1833, l_knee: 0.721, l_ankle_pitch: 0.5851, l_ankle_roll: -0.0895, r_hip_yaw: 0.009, r_hip_roll: -0.0076, r_hip_pitch: 0.6072, r_knee: 0.6193, r_ankle_pitch: 0.0592,
    r_ankle_roll: 0.0467}
- beat: 12.5
  pose: {head_pan: -0.0355, head_tilt: 0.0234, l_shoulder_pitch: 1.1487, l_shoulder_roll: 0.1465, l_elbow: 1.011, r_shoulder_pitch: 0.8965, r_shoulder_roll: -0.284, r_elbow: 2.2697, l_hip_yaw: 0.0365, l_hip_roll: 0.1275,
    l_hip_pitch: 0.1693, l_knee: 0.7194, l_ankle_pitch: 0.5915, l_ankle_roll: -0.0887, r_hip_yaw: 0.0309, r_hip_roll: -0.0089, r_hip_pitch: 0.6045, r_knee: 0.6239, r_ankle_pitch: 0.0604, r_ankle_roll: 0.0478}
- beat: 12.625
  pose: {head_pan: -0.0389, head_tilt: 0.0328, l_shoulder_pitch: 1.1465, l_shoulder_roll: 0.1369, l_elbow: 1.0007, r_shoulder_pitch: 0.902, r_shoulder_roll: -0.2736, r_elbow: 2.267, l_hip_yaw: 0.0468, l_hip_roll: 0.129,
    l_hip_pitch: 0.137, l_knee: 0.713, l_ankle_pitch: 0.5997, l_ankle_roll: -0.089, r_hip_yaw: 0.0436, r_hip_roll: -0.0079, r_hip_pitch: 0.5892, r_knee: 0.6409, r_ankle_pitch: 0.0752, r_ankle_roll: 0.0479}
- beat: 12.75
  pose: {head_pan: -0.0412, head_tilt: 0.0396, l_shoulder_pitch: 1.1299, l_shoulder_roll: 0.1315, l_elbow: 0.9895, r_shoulder_pitch: 0.8994, r_shoulder_roll: -0.266, r_elbow: 2.2664, l_hip_yaw: 0.0424,
    l_hip_roll: 0.1293, l_hip_pitch: 0.0946, l_knee: 0.703, l_ankle_pitch: 0.6072, l_ankle_roll: -0.0892, r_hip_yaw: 0.0425, r_hip_roll: -0.0077, r_hip_pitch: 0.5655, r_knee: 0.6674, r_ankle_pitch: 0.1007,
    r_ankle_roll: 0.0478}
- beat: 12.875
  pose: {head_pan: -0.0423, head_tilt: 0.0451, l_shoulder_pitch: 1.1181, l_shoulder_roll: 0.1292, l_elbow: 0.9835, r_shoulder_pitch: 0.8996, r_shoulder_roll: -0.2622, r_elbow: 2.2684, l_hip_yaw: 0.0332,
    l_hip_roll: 0.1279, l_hip_pitch: 0.0668, l_knee: 0.696, l_ankle_pitch: 0.6111, l_ankle_roll: -0.0889, r_hip_yaw: 0.0357, r_hip_roll: -0.0091, r_hip_pitch: 0.5488, r_knee: 0.6863, r_ankle_pitch: 0.1196,
    r_ankle_roll: 0.0482}
- beat: 13
  pose: {head_pan: -0.0433, head_tilt: 0.0489, l_shoulder_pitch: 1.1144, l_shoulder_roll: 0.1286, l_elbow: 0.9801, r_shoulder_pitch: 0.9022, r_shoulder_roll: -0.2604, r_elbow: 2.2706, l_hip_yaw: 0.025,
    l_hip_roll: 0.1264, l_hip_pitch: 0.053, l_knee: 0.6925, l_ankle_pitch: 0.6126, l_ankle_roll: -0.0885, r_hip_yaw: 0.0287, r_hip_roll: -0.0106, r_hip_pitch: 0.5395, r_knee: 0.6965, r_ankle_pitch: 0.1303,
    r_ankle_roll: 0.0486}
- beat: 13.125
  pose: {head_pan: -0.0442, head_tilt: 0.0529, l_shoulder_pitch: 1.1132, l_shoulder_roll: 0.1281, l_elbow: 0.9765, r_shoulder_pitch: 0.9059, r_shoulder_roll: -0.259, r_elbow: 2.2731, l_hip_yaw: 0.0155,
    l_hip_roll: 0.1245, l_hip_pitch: 0.041, l_knee: 0.6893, l_ankle_pitch: 0.6135, l_ankle_roll: -0.088, r_hip_yaw: 0.0203, r_hip_roll: -0.0124, r_hip_pitch: 0.5309, r_knee: 0.7057, r_ankle_pitch: 0.1403,
    r_ankle_roll: 0.049}
- beat: 13.25
  pose: {head_pan: -0.0454, head_tilt: 0.0595, l_shoulder_pitch: 1.1193, l_shoulder_roll: 0.1271, l_elbow: 0.9694, r_shoulder_pitch: 0.9137, r_shoulder_roll: -0.2577, r_elbow: 2.277, l_hip_yaw: -0.0043,
    l_hip_roll: 0.1207, l_hip_pitch: 0.027, l_knee: 0.6856, l_ankle_pitch: 0.6135, l_ankle_roll: -0.087, r_hip_yaw: 0.0019, r_hip_roll: -0.0162, r_hip_pitch: 0.5184, r_knee: 0.718, r_ankle_pitch: 0.1547,
    r_ankle_roll: 0.05}
- beat: 13.375
  pose: {head_pan: -0.0447, head_tilt: 0.0661, l_shoulder_pitch: 1.1401, l_shoulder_roll: 0.1253, l_elbow: 0.9614, r_shoulder_pitch: 0.919, r_shoulder_roll: -0.2566, r_elbow: 2.2786, l_hip_yaw: -0.0417,
    l_hip_roll: 0.1143, l_hip_pitch: 0.0174, l_knee: 0.683, l_ankle_pitch: 0.6105, l_ankle_roll: -0.0854, r_hip_yaw: -0.0341, r_hip_roll: -0.0226, r_hip_pitch: 0.5031, r_knee: 0.7299, r_ankle_pitch: 0.1721,
    r_ankle_roll: 0.0517}
- beat: 13.5
  pose: {head_pan: -0.0413, head_tilt: 0.0656, l_shoulder_pitch: 1.1609, l_shoulder_roll: 0.1273, l_elbow: 0.9682, r_shoulder_pitch: 0.9059, r_shoulder_roll: -0.2589, r_elbow: 2.2737, l_hip_yaw: -0.0878,
    l_hip_roll: 0.108, l_hip_pitch: 0.0187, l_knee: 0.6828, l_ankle_pitch: 0.6044, l_ankle_roll: -0.0843, r_hip_yaw: -0.0796, r_hip_roll: -0.0296, r_hip_pitch: 0.4907, r_knee: 0.7356, r_ankle_pitch: 0.1855,
    r_ankle_roll: 0.0535}
- beat: 13.625
  pose: {head_pan: -0.0409, head_tilt: 0.0623, l_shoulder_pitch: 1.1644, l_shoulder_roll: 0.1295, l_elbow: 0.9839, r_shoulder_pitch: 0.9002, r_shoulder_roll: -0.2711, r_elbow: 2.2695, l_hip_yaw: -0.1208,
    l_hip_roll: 0.1005, l_hip_pitch: 0.0299, l_knee: 0.6825, l_ankle_pitch: 0.5963, l_ankle_roll: -0.0824, r_hip_yaw: -0.113, r_hip_roll: -0.0379, r_hip_pitch: 0.4892, r_knee: 0.735, r_ankle_pitch: 0.1897,
    r_ankle_roll: 0.0563}
- beat: 13.75
  pose: {head_pan: -0.0424, head_tilt: 0.055, l_shoulder_pitch: 1.1601, l_shoulder_roll: 0.1332, l_elbow: 0.993, r_shoulder_pitch: 0.9034, r_shoulder_roll: -0.2797, r_elbow: 2.2677, l_hip_yaw: -0.134, l_hip_roll: 0.0921,
    l_hip_pitch: 0.0446, l_knee: 0.6806, l_ankle_pitch: 0.5882, l_ankle_roll: -0.0797, r_hip_yaw: -0.1274, r_hip_roll: -0.0467, r_hip_pitch: 0.4976, r_knee: 0.7316, r_ankle_pitch: 0.1863, r_ankle_roll: 0.0593}
- beat: 13.875
  pose: {head_pan: -0.0423, head_tilt: 0.0463, l_shoulder_pitch: 1.1582, l_shoulder_roll: 0.1375, l_elbow: 0.9967, r_shoulder_pitch: 0.9034, r_shoulder_roll: -0.2827, r_elbow: 2.2671, l_hip_yaw: -0.137,
    l_hip_roll: 0.0865, l_hip_pitch: 0.0554, l_knee: 0.6791, l_ankle_pitch: 0.5828, l_ankle_roll: -0.0778, r_hip_yaw: -0.1313, r_hip_roll: -0.0524, r_hip_pitch: 0.506, r_knee: 0.7285, r_ankle_pitch: 0.1818,
    r_ankle_roll: 0.0613}
- beat: 14
  pose: {head_pan: -0.0412, head_tilt: 0.0395, l_shoulder_pitch: 1.1579, l_shoulder_roll: 0.1403, l_elbow: 0.9991, r_shoulder_pitch: 0.9018, r_shoulder_roll: -0.2839, r_elbow: 2.2667, l_hip_yaw: -0.1369,
    l_hip_roll: 0.0834, l_hip_pitch: 0.062, l_knee: 0.6781, l_ankle_pitch: 0.5798, l_ankle_roll: -0.0767, r_hip_yaw: -0.1319, r_hip_roll: -0.0555, r_hip_pitch: 0.5116, r_knee: 0.7263, r_ankle_pitch: 0.1784,
    r_ankle_roll: 0.0623}
- beat: 14.125
  pose: {head_pan: -0.0395, head_tilt: 0.032, l_shoulder_pitch: 1.1581, l_shoulder_roll: 0.1432, l_elbow: 1.0021, r_shoulder_pitch: 0.8991, r_shoulder_roll: -0.2848, r_elbow: 2.2663, l_hip_yaw: -0.1357,
    l_hip_roll: 0.0805, l_hip_pitch: 0.0685, l_knee: 0.6773, l_ankle_pitch: 0.577, l_ankle_roll: -0.0756, r_hip_yaw: -0.1313, r_hip_roll: -0.0583, r_hip_pitch: 0.5175, r_knee: 0.7239, r_ankle_pitch: 0.1748,
    r_ankle_roll: 0.0632}
- beat: 14.25
  pose: {head_pan: -0.0347, head_tilt: 0.018, l_shoulder_pitch: 1.1578, l_shoulder_roll: 0.1474, l_elbow: 1.0096, r_shoulder_pitch: 0.8895, r_shoulder_roll: -0.2856, r_elbow: 2.2652, l_hip_yaw: -0.1295,
    l_hip_roll: 0.0767, l_hip_pitch: 0.078, l_knee: 0.676, l_ankle_pitch: 0.5735, l_ankle_roll: -0.0741, r_hip_yaw: -0.1261, r_hip_roll: -0.0618, r_hip_pitch: 0.5272, r_knee: 0.7198, r_ankle_pitch: 0.168,
    r_ankle_roll: 0.0644}
- beat: 14.375
  pose: {head_pan: -0.0258, head_tilt: -0.002, l_shoulder_pitch: 1.1522, l_shoulder_roll: 0.1522, l_elbow: 1.0225, r_shoulder_pitch: 0.8645, r_shoulder_roll: -0.2865, r_elbow: 2.263, l_hip_yaw: -0.1098,
    l_hip_roll: 0.0745, l_hip_pitch: 0.0879, l_knee: 0.6756, l_ankle_pitch: 0.572, l_ankle_roll: -0.0728, r_hip_yaw: -0.1077, r_hip_roll: -0.0633, r_hip_pitch: 0.5406, r_knee: 0.713, r_ankle_pitch: 0.1567,
    r_ankle_roll: 0.065}
- beat: 14.5
  pose: {head_pan: -0.0178, head_tilt: -0.0153, l_shoulder_pitch: 1.1467, l_shoulder_roll: 0.1577, l_elbow: 1.0233, r_shoulder_pitch: 0.8388, r_shoulder_roll: -0.2903, r_elbow: 2.2635, l_hip_yaw: -0.0672,
    l_hip_roll: 0.0836, l_hip_pitch: 0.0967, l_knee: 0.6806, l_ankle_pitch: 0.5775, l_ankle_roll: -0.075, r_hip_yaw: -0.0663, r_hip_roll: -0.0531, r_hip_pitch: 0.5547, r_knee: 0.6987, r_ankle_pitch: 0.1377,
    r_ankle_roll: 0.0617}
- beat: 14.625
  pose: {head_pan: -0.0123, head_tilt: -0.0157, l_shoulder_pitch: 1.1513, l_shoulder_roll: 0.16, l_elbow: 1.0122, r_shoulder_pitch: 0.8428, r_shoulder_roll: -0.2979, r_elbow: 2.2701, l_hip_yaw: -0.0136,
    l_hip_roll: 0.0974, l_hip_pitch: 0.1055, l_knee: 0.689, l_ankle_pitch: 0.5868, l_ankle_roll: -0.0788, r_hip_yaw: -0.014, r_hip_roll: -0.0388, r_hip_pitch: 0.569, r_knee: 0.6804, r_ankle_pitch: 0.1146,
    r_ankle_roll: 0.0574}
- beat: 14.75
  pose: {head_pan: -0.0107, head_tilt: -0.0114, l_shoulder_pitch: 1.1503, l_shoulder_roll: 0.1563, l_elbow: 1.0095, r_shoulder_pitch: 0.8517, r_shoulder_roll: -0.3052, r_elbow: 2.2775, l_hip_yaw: 0.0307,
    l_hip_roll: 0.1054, l_hip_pitch: 0.1091, l_knee: 0.6946, l_ankle_pitch: 0.5948, l_ankle_roll: -0.0809, r_hip_yaw: 0.0294, r_hip_roll: -0.0311, r_hip_pitch: 0.5795, r_knee: 0.6684, r_ankle_pitch: 0.0981,
    r_ankle_roll: 0.0557}
- beat: 14.875
  pose: {head_pan: -0.0111, head_tilt: -0.0081, l_shoulder_pitch: 1.1462, l_shoulder_roll: 0.1526, l_elbow: 1.0113, r_shoulder_pitch: 0.8559, r_shoulder_roll: -0.3106, r_elbow: 2.2815, l_hip_yaw: 0.0576,
    l_hip_roll: 0.108, l_hip_pitch: 0.1084, l_knee: 0.6966, l_ankle_pitch: 0.5998, l_ankle_roll: -0.0813, r_hip_yaw: 0.056, r_hip_roll: -0.0292, r_hip_pitch: 0.5851, r_knee: 0.6636, r_ankle_pitch: 0.09,
    r_ankle_roll: 0.0558}
- beat: 15
  pose: {head_pan: -0.0116, head_tilt: -0.0061, l_shoulder_pitch: 1.1433, l_shoulder_roll: 0.1506, l_elbow: 1.0125, r_shoulder_pitch: 0.8587, r_shoulder_roll: -0.3136, r_elbow: 2.2828, l_hip_yaw: 0.0732,
    l_hip_roll: 0.1086, l_hip_pitch: 0.1067, l_knee: 0.6971, l_ankle_pitch: 0.6027, l_ankle_roll: -0.0814, r_hip_yaw: 0.0715, r_hip_roll: -0.029, r_hip_pitch: 0.588, r_knee: 0.662, r_ankle_pitch: 0.0862,
    r_ankle_roll: 0.0562}
- beat: 15.125
  pose: {head_pan: -0.0125, head_tilt: -0.0039, l_shoulder_pitch: 1.1405, l_shoulder_roll: 0.1493, l_elbow: 1.0133, r_shoulder_pitch: 0.8623, r_shoulder_roll: -0.316, r_elbow: 2.2825, l_hip_yaw: 0.0885,
    l_hip_roll: 0.1088, l_hip_pitch: 0.1036, l_knee: 0.697, l_ankle_pitch: 0.6055, l_ankle_roll: -0.0813, r_hip_yaw: 0.0868, r_hip_roll: -0.0294, r_hip_pitch: 0.5903, r_knee: 0.6615, r_ankle_pitch: 0.0833,
    r_ankle_roll: 0.0569}
- beat: 15.25
  pose: {head_pan: -0.0144, head_tilt: -0.0004, l_shoulder_pitch: 1.136, l_shoulder_roll: 0.1478, l_elbow: 1.014, r_shoulder_pitch: 0.8685, r_shoulder_roll: -0.3177, r_elbow: 2.2805, l_hip_yaw: 0.1137,
    l_hip_roll: 0.1091, l_hip_pitch: 0.096, l_knee: 0.696, l_ankle_pitch: 0.6106, l_ankle_roll: -0.0812, r_hip_yaw: 0.1122, r_hip_roll: -0.0301, r_hip_pitch: 0.593, r_knee: 0.6624, r_ankle_pitch: 0.08,
    r_ankle_roll: 0.058}
- beat: 15.375
  pose: {head_pan: -0.017, head_tilt: 0.0044, l_shoulder_pitch: 1.127, l_shoulder_roll: 0.1471, l_elbow: 1.0171, r_shoulder_pitch: 0.8721, r_shoulder_roll: -0.3165, r_elbow: 2.2785, l_hip_yaw: 0.15, l_hip_roll: 0.1109,
    l_hip_pitch: 0.0789, l_knee: 0.6927, l_ankle_pitch: 0.6189, l_ankle_roll: -0.0819, r_hip_yaw: 0.1492, r_hip_roll: -0.0304, r_hip_pitch: 0.5938, r_knee: 0.6678, r_ankle_pitch: 0.079, r_ankle_roll: 0.0594}
- beat: 15.5
  pose: {head_pan: -0.0168, head_tilt: 0.0079, l_shoulder_pitch: 1.1093, l_shoulder_roll: 0.1478, l_elbow: 1.0232, r_shoulder_pitch: 0.8662, r_shoulder_roll: -0.3155, r_elbow: 2.2806, l_hip_yaw: 0.1886,
    l_hip_roll: 0.1109, l_hip_pitch: 0.0533, l_knee: 0.6854, l_ankle_pitch: 0.6277, l_ankle_roll: -0.0821, r_hip_yaw: 0.1893, r_hip_roll: -0.0331, r_hip_pitch: 0.5928, r_knee: 0.6802, r_ankle_pitch: 0.0829,
    r_ankle_roll: 0.0619}
- beat: 15.625
  pose: {head_pan: -0.019, head_tilt: 0.0086, l_shoulder_pitch: 1.0931, l_shoulder_roll: 0.151, l_elbow: 1.0205, r_shoulder_pitch: 0.8604, r_shoulder_roll: -0.3132, r_elbow: 2.2805, l_hip_yaw: 0.2212, l_hip_roll: 0.1061,
    l_hip_pitch: 0.0319, l_knee: 0.6768, l_ankle_pitch: 0.6332, l_ankle_roll: -0.0807, r_hip_yaw: 0.223, r_hip_roll: -0.0406, r_hip_pitch: 0.5944, r_knee: 0.6929, r_ankle_pitch: 0.0868, r_ankle_roll: 0.066}
- beat: 15.75
  pose: {head_pan: -0.0233, head_tilt: 0.0098, l_shoulder_pitch: 1.0911, l_shoulder_roll: 0.1574, l_elbow: 1.0144, r_shoulder_pitch: 0.8673, r_shoulder_roll: -0.3137, r_elbow: 2.2799, l_hip_yaw: 0.2434,
    l_hip_roll: 0.1024, l_hip_pitch: 0.0215, l_knee: 0.672, l_ankle_pitch: 0.6362, l_ankle_roll: -0.0798, r_hip_yaw: 0.2456, r_hip_roll: -0.0464, r_hip_pitch: 0.5976, r_knee: 0.699, r_ankle_pitch: 0.0871,
    r_ankle_roll: 0.069}
- beat: 15.875
  pose: {head_pan: -0.0259, head_tilt: 0.0113, l_shoulder_pitch: 1.0944, l_shoulder_roll: 0.161, l_elbow: 1.0128, r_shoulder_pitch: 0.8768, r_shoulder_roll: -0.3156, r_elbow: 2.2794, l_hip_yaw: 0.2543,
    l_hip_roll: 0.1001, l_hip_pitch: 0.0183, l_knee: 0.6702, l_ankle_pitch: 0.6373, l_ankle_roll: -0.0791, r_hip_yaw: 0.2564, r_hip_roll: -0.0497, r_hip_pitch: 0.6001, r_knee: 0.7006, r_ankle_pitch: 0.086,
    r_ankle_roll: 0.0707}
- beat: 16
  pose: {head_pan: -0.0272, head_tilt: 0.0121, l_shoulder_pitch: 1.0966, l_shoulder_roll: 0.1625, l_elbow: 1.0127, r_shoulder_pitch: 0.8821, r_shoulder_roll: -0.3167, r_elbow: 2.2791, l_hip_yaw: 0.2592,
    l_hip_roll: 0.0989, l_hip_pitch: 0.0174, l_knee: 0.6695, l_ankle_pitch: 0.6377, l_ankle_roll: -0.0788, r_hip_yaw: 0.2614, r_hip_roll: -0.0514, r_hip_pitch: 0.6014, r_knee: 0.701, r_ankle_pitch: 0.0853,
    r_ankle_roll: 0.0715}
