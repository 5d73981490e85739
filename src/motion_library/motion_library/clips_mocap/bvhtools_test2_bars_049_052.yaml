# retargeted by dance import-bvh from test2.bvh
name: bvhtools_test2_bars_049_052
beats: 16
tempo_bpm: 128.9
description: retargeted from test2.bvh, bars 49-52, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0184, head_tilt: 0.1073, l_shoulder_pitch: -0.1865, l_shoulder_roll: 0.3581, l_elbow: 1.5034, r_shoulder_pitch: -0.2336, r_shoulder_roll: -0.3714, r_elbow: 1.3308, l_hip_yaw: -0.0105,
    l_hip_roll: 0.1336, l_hip_pitch: 0.6611, l_knee: 0.5911, l_ankle_pitch: 0.1669, l_ankle_roll: -0.1147, r_hip_yaw: -0.0596, r_hip_roll: -0.0709, r_hip_pitch: 0.5481, r_knee: 0.6273, r_ankle_pitch: 0.3146,
    r_ankle_roll: 0.0957}
- beat: 0.125
  pose: {head_pan: 0.0248, head_tilt: 0.1058, l_shoulder_pitch: -0.2035, l_shoulder_roll: 0.3233, l_elbow: 1.5427, r_shoulder_pitch: -0.2625, r_shoulder_roll: -0.34, r_elbow: 1.2987, l_hip_yaw: -0.0319,
    l_hip_roll: 0.1371, l_hip_pitch: 0.6563, l_knee: 0.5905, l_ankle_pitch: 0.1665, l_ankle_roll: -0.1155, r_hip_yaw: -0.0802, r_hip_roll: -0.0681, r_hip_pitch: 0.5382, r_knee: 0.6316, r_ankle_pitch: 0.3241,
    r_ankle_roll: 0.0952}
- beat: 0.25
  pose: {head_pan: 0.0298, head_tilt: 0.1001, l_shoulder_pitch: -0.2269, l_shoulder_roll: 0.2957, l_elbow: 1.5553, r_shoulder_pitch: -0.2764, r_shoulder_roll: -0.3165, r_elbow: 1.2641, l_hip_yaw: -0.0489,
    l_hip_roll: 0.1344, l_hip_pitch: 0.6426, l_knee: 0.5928, l_ankle_pitch: 0.1713, l_ankle_roll: -0.1143, r_hip_yaw: -0.095, r_hip_roll: -0.0717, r_hip_pitch: 0.5216, r_knee: 0.6383, r_ankle_pitch: 0.3363,
    r_ankle_roll: 0.0969}
- beat: 0.375
  pose: {head_pan: 0.027, head_tilt: 0.0855, l_shoulder_pitch: -0.2433, l_shoulder_roll: 0.2676, l_elbow: 1.5284, r_shoulder_pitch: -0.2582, r_shoulder_roll: -0.2979, r_elbow: 1.2405, l_hip_yaw: -0.0538,
    l_hip_roll: 0.1216, l_hip_pitch: 0.6245, l_knee: 0.5947, l_ankle_pitch: 0.1782, l_ankle_roll: -0.1098, r_hip_yaw: -0.0973, r_hip_roll: -0.0852, r_hip_pitch: 0.5072, r_knee: 0.6469, r_ankle_pitch: 0.3469,
    r_ankle_roll: 0.1015}
- beat: 0.5
  pose: {head_pan: 0.0138, head_tilt: 0.0642, l_shoulder_pitch: -0.245, l_shoulder_roll: 0.25, l_elbow: 1.4671, r_shoulder_pitch: -0.2172, r_shoulder_roll: -0.2678, r_elbow: 1.2249, l_hip_yaw: -0.0436,
    l_hip_roll: 0.1082, l_hip_pitch: 0.6057, l_knee: 0.5988, l_ankle_pitch: 0.188, l_ankle_roll: -0.1057, r_hip_yaw: -0.0844, r_hip_roll: -0.0989, r_hip_pitch: 0.495, r_knee: 0.6531, r_ankle_pitch: 0.3528,
    r_ankle_roll: 0.1054}
- beat: 0.625
  pose: {head_pan: -0.0026, head_tilt: 0.0433, l_shoulder_pitch: -0.2278, l_shoulder_roll: 0.2688, l_elbow: 1.4003, r_shoulder_pitch: -0.1808, r_shoulder_roll: -0.2274, r_elbow: 1.2202, l_hip_yaw: -0.0243,
    l_hip_roll: 0.1042, l_hip_pitch: 0.5897, l_knee: 0.6068, l_ankle_pitch: 0.1999, l_ankle_roll: -0.1055, r_hip_yaw: -0.0625, r_hip_roll: -0.103, r_hip_pitch: 0.4831, r_knee: 0.6542, r_ankle_pitch: 0.3539,
    r_ankle_roll: 0.1053}
- beat: 0.75
  pose: {head_pan: -0.0109, head_tilt: 0.0207, l_shoulder_pitch: -0.1808, l_shoulder_roll: 0.3374, l_elbow: 1.3719, r_shoulder_pitch: -0.1609, r_shoulder_roll: -0.2264, r_elbow: 1.2337, l_hip_yaw: -0.0081,
    l_hip_roll: 0.1085, l_hip_pitch: 0.5791, l_knee: 0.6156, l_ankle_pitch: 0.2097, l_ankle_roll: -0.1082, r_hip_yaw: -0.0442, r_hip_roll: -0.0989, r_hip_pitch: 0.4725, r_knee: 0.6523, r_ankle_pitch: 0.3527,
    r_ankle_roll: 0.1024}
- beat: 0.875
  pose: {head_pan: -0.0101, head_tilt: -0.0252, l_shoulder_pitch: -0.087, l_shoulder_roll: 0.4437, l_elbow: 1.4213, r_shoulder_pitch: -0.1204, r_shoulder_roll: -0.311, r_elbow: 1.2516, l_hip_yaw: -0.0032,
    l_hip_roll: 0.1167, l_hip_pitch: 0.5688, l_knee: 0.6262, l_ankle_pitch: 0.2175, l_ankle_roll: -0.111, r_hip_yaw: -0.0367, r_hip_roll: -0.0913, r_hip_pitch: 0.4577, r_knee: 0.651, r_ankle_pitch: 0.353,
    r_ankle_roll: 0.0996}
- beat: 1
  pose: {head_pan: -0.0098, head_tilt: -0.1017, l_shoulder_pitch: 0.043, l_shoulder_roll: 0.5523, l_elbow: 1.5307, r_shoulder_pitch: -0.0337, r_shoulder_roll: -0.4446, r_elbow: 1.2703, l_hip_yaw: -0.0059,
    l_hip_roll: 0.1283, l_hip_pitch: 0.5484, l_knee: 0.6444, l_ankle_pitch: 0.2316, l_ankle_roll: -0.1142, r_hip_yaw: -0.0343, r_hip_roll: -0.0806, r_hip_pitch: 0.4271, r_knee: 0.6507, r_ankle_pitch: 0.3586,
    r_ankle_roll: 0.0968}
- beat: 1.125
  pose: {head_pan: -0.0102, head_tilt: -0.1859, l_shoulder_pitch: 0.1896, l_shoulder_roll: 0.6436, l_elbow: 1.6685, r_shoulder_pitch: 0.0814, r_shoulder_roll: -0.5933, r_elbow: 1.3279, l_hip_yaw: -0.0087,
    l_hip_roll: 0.1383, l_hip_pitch: 0.5202, l_knee: 0.6659, l_ankle_pitch: 0.2506, l_ankle_roll: -0.1164, r_hip_yaw: -0.0307, r_hip_roll: -0.0719, r_hip_pitch: 0.3885, r_knee: 0.652, r_ankle_pitch: 0.3678,
    r_ankle_roll: 0.095}
- beat: 1.25
  pose: {head_pan: -0.0098, head_tilt: -0.2468, l_shoulder_pitch: 0.3403, l_shoulder_roll: 0.7164, l_elbow: 1.8157, r_shoulder_pitch: 0.2113, r_shoulder_roll: -0.7443, r_elbow: 1.4431, l_hip_yaw: -0.0036,
    l_hip_roll: 0.1413, l_hip_pitch: 0.5025, l_knee: 0.6787, l_ankle_pitch: 0.2625, l_ankle_roll: -0.1164, r_hip_yaw: -0.0217, r_hip_roll: -0.0695, r_hip_pitch: 0.3673, r_knee: 0.6531, r_ankle_pitch: 0.3714,
    r_ankle_roll: 0.0953}
- beat: 1.375
  pose: {head_pan: -0.0125, head_tilt: -0.278, l_shoulder_pitch: 0.4914, l_shoulder_roll: 0.7577, l_elbow: 1.9659, r_shoulder_pitch: 0.3554, r_shoulder_roll: -0.895, r_elbow: 1.5881, l_hip_yaw: 0.0079,
    l_hip_roll: 0.1398, l_hip_pitch: 0.508, l_knee: 0.6782, l_ankle_pitch: 0.26, l_ankle_roll: -0.1148, r_hip_yaw: -0.011, r_hip_roll: -0.0709, r_hip_pitch: 0.3758, r_knee: 0.6508, r_ankle_pitch: 0.3642,
    r_ankle_roll: 0.0968}
- beat: 1.5
  pose: {head_pan: -0.0198, head_tilt: -0.3015, l_shoulder_pitch: 0.6424, l_shoulder_roll: 0.759, l_elbow: 2.1134, r_shoulder_pitch: 0.5053, r_shoulder_roll: -1.0404, r_elbow: 1.737, l_hip_yaw: 0.0186,
    l_hip_roll: 0.1385, l_hip_pitch: 0.526, l_knee: 0.6723, l_ankle_pitch: 0.2508, l_ankle_roll: -0.1134, r_hip_yaw: -0.0033, r_hip_roll: -0.0717, r_hip_pitch: 0.3972, r_knee: 0.6455, r_ankle_pitch: 0.352,
    r_ankle_roll: 0.098}
- beat: 1.625
  pose: {head_pan: -0.0288, head_tilt: -0.3274, l_shoulder_pitch: 0.7935, l_shoulder_roll: 0.7395, l_elbow: 2.2384, r_shoulder_pitch: 0.6562, r_shoulder_roll: -1.1611, r_elbow: 1.874, l_hip_yaw: 0.0288,
    l_hip_roll: 0.1368, l_hip_pitch: 0.5464, l_knee: 0.6649, l_ankle_pitch: 0.2404, l_ankle_roll: -0.1122, r_hip_yaw: 0.0033, r_hip_roll: -0.0729, r_hip_pitch: 0.4211, r_knee: 0.6396, r_ankle_pitch: 0.3395,
    r_ankle_roll: 0.099}
- beat: 1.75
  pose: {head_pan: -0.0354, head_tilt: -0.3512, l_shoulder_pitch: 0.9446, l_shoulder_roll: 0.7226, l_elbow: 2.2911, r_shoulder_pitch: 0.8073, r_shoulder_roll: -1.2281, r_elbow: 1.9605, l_hip_yaw: 0.0393,
    l_hip_roll: 0.1327, l_hip_pitch: 0.5648, l_knee: 0.6566, l_ankle_pitch: 0.2299, l_ankle_roll: -0.1105, r_hip_yaw: 0.0104, r_hip_roll: -0.0764, r_hip_pitch: 0.4448, r_knee: 0.6353, r_ankle_pitch: 0.3279,
    r_ankle_roll: 0.1005}
- beat: 1.875
  pose: {head_pan: -0.0391, head_tilt: -0.3652, l_shoulder_pitch: 1.0956, l_shoulder_roll: 0.7093, l_elbow: 2.2373, r_shoulder_pitch: 0.9584, r_shoulder_roll: -1.2488, r_elbow: 1.9535, l_hip_yaw: 0.0481,
    l_hip_roll: 0.1279, l_hip_pitch: 0.583, l_knee: 0.6477, l_ankle_pitch: 0.2184, l_ankle_roll: -0.1088, r_hip_yaw: 0.0159, r_hip_roll: -0.0806, r_hip_pitch: 0.4684, r_knee: 0.6318, r_ankle_pitch: 0.3164,
    r_ankle_roll: 0.1021}
- beat: 2
  pose: {head_pan: -0.0411, head_tilt: -0.3702, l_shoulder_pitch: 1.2456, l_shoulder_roll: 0.7062, l_elbow: 2.1557, r_shoulder_pitch: 1.1094, r_shoulder_roll: -1.2671, r_elbow: 1.9194, l_hip_yaw: 0.0563,
    l_hip_roll: 0.126, l_hip_pitch: 0.6047, l_knee: 0.6391, l_ankle_pitch: 0.2059, l_ankle_roll: -0.1083, r_hip_yaw: 0.0204, r_hip_roll: -0.0817, r_hip_pitch: 0.4938, r_knee: 0.6263, r_ankle_pitch: 0.3033,
    r_ankle_roll: 0.1026}
- beat: 2.125
  pose: {head_pan: -0.0419, head_tilt: -0.3697, l_shoulder_pitch: 1.3886, l_shoulder_roll: 0.7115, l_elbow: 2.1118, r_shoulder_pitch: 1.2605, r_shoulder_roll: -1.2805, r_elbow: 1.9357, l_hip_yaw: 0.0638,
    l_hip_roll: 0.1292, l_hip_pitch: 0.6293, l_knee: 0.6315, l_ankle_pitch: 0.1936, l_ankle_roll: -0.1099, r_hip_yaw: 0.0239, r_hip_roll: -0.0778, r_hip_pitch: 0.5193, r_knee: 0.6183, r_ankle_pitch: 0.2893,
    r_ankle_roll: 0.1009}
- beat: 2.25
  pose: {head_pan: -0.0407, head_tilt: -0.3674, l_shoulder_pitch: 1.5059, l_shoulder_roll: 0.7031, l_elbow: 2.0731, r_shoulder_pitch: 1.4108, r_shoulder_roll: -1.2521, r_elbow: 1.9664, l_hip_yaw: 0.0674,
    l_hip_roll: 0.1346, l_hip_pitch: 0.6496, l_knee: 0.6256, l_ankle_pitch: 0.1833, l_ankle_roll: -0.1124, r_hip_yaw: 0.0242, r_hip_roll: -0.0718, r_hip_pitch: 0.5391, r_knee: 0.6117, r_ankle_pitch: 0.2784,
    r_ankle_roll: 0.0984}
- beat: 2.375
  pose: {head_pan: -0.0379, head_tilt: -0.3647, l_shoulder_pitch: 1.5665, l_shoulder_roll: 0.6905, l_elbow: 2.004, r_shoulder_pitch: 1.5512, r_shoulder_roll: -1.2025, r_elbow: 1.9358, l_hip_yaw: 0.0681,
    l_hip_roll: 0.1362, l_hip_pitch: 0.6631, l_knee: 0.6203, l_ankle_pitch: 0.1747, l_ankle_roll: -0.1133, r_hip_yaw: 0.0228, r_hip_roll: -0.0697, r_hip_pitch: 0.5532, r_knee: 0.6086, r_ankle_pitch: 0.2713,
    r_ankle_roll: 0.0975}
- beat: 2.5
  pose: {head_pan: -0.0353, head_tilt: -0.362, l_shoulder_pitch: 1.5644, l_shoulder_roll: 0.6995, l_elbow: 1.9792, r_shoulder_pitch: 1.6501, r_shoulder_roll: -1.1859, r_elbow: 1.9083, l_hip_yaw: 0.0712,
    l_hip_roll: 0.1334, l_hip_pitch: 0.6744, l_knee: 0.6147, l_ankle_pitch: 0.1676, l_ankle_roll: -0.1125, r_hip_yaw: 0.024, r_hip_roll: -0.072, r_hip_pitch: 0.5671, r_knee: 0.6062, r_ankle_pitch: 0.2649,
    r_ankle_roll: 0.0983}
- beat: 2.625
  pose: {head_pan: -0.0336, head_tilt: -0.3603, l_shoulder_pitch: 1.5326, l_shoulder_roll: 0.7155, l_elbow: 2.0185, r_shoulder_pitch: 1.6914, r_shoulder_roll: -1.1929, r_elbow: 1.9231, l_hip_yaw: 0.0772,
    l_hip_roll: 0.1278, l_hip_pitch: 0.6833, l_knee: 0.6098, l_ankle_pitch: 0.1625, l_ankle_roll: -0.1106, r_hip_yaw: 0.0281, r_hip_roll: -0.0772, r_hip_pitch: 0.5796, r_knee: 0.604, r_ankle_pitch: 0.2591,
    r_ankle_roll: 0.1001}
- beat: 2.75
  pose: {head_pan: -0.0327, head_tilt: -0.3599, l_shoulder_pitch: 1.5216, l_shoulder_roll: 0.7118, l_elbow: 2.0404, r_shoulder_pitch: 1.7325, r_shoulder_roll: -1.1832, r_elbow: 1.9158, l_hip_yaw: 0.0826,
    l_hip_roll: 0.1194, l_hip_pitch: 0.6857, l_knee: 0.6065, l_ankle_pitch: 0.1604, l_ankle_roll: -0.1074, r_hip_yaw: 0.0327, r_hip_roll: -0.0854, r_hip_pitch: 0.5867, r_knee: 0.6043, r_ankle_pitch: 0.2564,
    r_ankle_roll: 0.1033}
- beat: 2.875
  pose: {head_pan: -0.0314, head_tilt: -0.3592, l_shoulder_pitch: 1.5262, l_shoulder_roll: 0.7016, l_elbow: 2.0253, r_shoulder_pitch: 1.8053, r_shoulder_roll: -1.168, r_elbow: 1.8849, l_hip_yaw: 0.0856,
    l_hip_roll: 0.1064, l_hip_pitch: 0.683, l_knee: 0.6022, l_ankle_pitch: 0.1591, l_ankle_roll: -0.1026, r_hip_yaw: 0.0356, r_hip_roll: -0.0984, r_hip_pitch: 0.591, r_knee: 0.6081, r_ankle_pitch: 0.257,
    r_ankle_roll: 0.1082}
- beat: 3
  pose: {head_pan: -0.0292, head_tilt: -0.3573, l_shoulder_pitch: 1.5149, l_shoulder_roll: 0.7053, l_elbow: 2.0322, r_shoulder_pitch: 1.8371, r_shoulder_roll: -1.1699, r_elbow: 1.902, l_hip_yaw: 0.0875,
    l_hip_roll: 0.0873, l_hip_pitch: 0.6811, l_knee: 0.5937, l_ankle_pitch: 0.1551, l_ankle_roll: -0.0958, r_hip_yaw: 0.0369, r_hip_roll: -0.1174, r_hip_pitch: 0.6, r_knee: 0.6145, r_ankle_pitch: 0.2579,
    r_ankle_roll: 0.115}
- beat: 3.125
  pose: {head_pan: -0.0271, head_tilt: -0.3555, l_shoulder_pitch: 1.5048, l_shoulder_roll: 0.7099, l_elbow: 2.0233, r_shoulder_pitch: 1.8093, r_shoulder_roll: -1.1677, r_elbow: 1.9329, l_hip_yaw: 0.0897,
    l_hip_roll: 0.0654, l_hip_pitch: 0.6801, l_knee: 0.5833, l_ankle_pitch: 0.1491, l_ankle_roll: -0.0881, r_hip_yaw: 0.0382, r_hip_roll: -0.1393, r_hip_pitch: 0.6119, r_knee: 0.6223, r_ankle_pitch: 0.2583,
    r_ankle_roll: 0.1229}
- beat: 3.25
  pose: {head_pan: -0.0261, head_tilt: -0.3505, l_shoulder_pitch: 1.5146, l_shoulder_roll: 0.7065, l_elbow: 1.9361, r_shoulder_pitch: 1.7638, r_shoulder_roll: -1.1542, r_elbow: 1.924, l_hip_yaw: 0.0904,
    l_hip_roll: 0.0457, l_hip_pitch: 0.6759, l_knee: 0.5749, l_ankle_pitch: 0.1447, l_ankle_roll: -0.0813, r_hip_yaw: 0.0387, r_hip_roll: -0.1592, r_hip_pitch: 0.6195, r_knee: 0.6312, r_ankle_pitch: 0.2604,
    r_ankle_roll: 0.13}
- beat: 3.375
  pose: {head_pan: -0.0249, head_tilt: -0.3292, l_shoulder_pitch: 1.4933, l_shoulder_roll: 0.7183, l_elbow: 1.798, r_shoulder_pitch: 1.6931, r_shoulder_roll: -1.1553, r_elbow: 1.9134, l_hip_yaw: 0.0893,
    l_hip_roll: 0.0264, l_hip_pitch: 0.6667, l_knee: 0.5678, l_ankle_pitch: 0.1425, l_ankle_roll: -0.0749, r_hip_yaw: 0.0382, r_hip_roll: -0.1791, r_hip_pitch: 0.6221, r_knee: 0.6428, r_ankle_pitch: 0.266,
    r_ankle_roll: 0.1368}
- beat: 3.5
  pose: {head_pan: -0.024, head_tilt: -0.2825, l_shoulder_pitch: 1.404, l_shoulder_roll: 0.7177, l_elbow: 1.6484, r_shoulder_pitch: 1.5771, r_shoulder_roll: -1.14, r_elbow: 1.8946, l_hip_yaw: 0.0902, l_hip_roll: 0.0095,
    l_hip_pitch: 0.6581, l_knee: 0.5625, l_ankle_pitch: 0.1411, l_ankle_roll: -0.0694, r_hip_yaw: 0.0398, r_hip_roll: -0.1967, r_hip_pitch: 0.6241, r_knee: 0.6528, r_ankle_pitch: 0.2701, r_ankle_roll: 0.1428}
- beat: 3.625
  pose: {head_pan: -0.0268, head_tilt: -0.2047, l_shoulder_pitch: 1.2683, l_shoulder_roll: 0.6513, l_elbow: 1.4973, r_shoulder_pitch: 1.4335, r_shoulder_roll: -1.0629, r_elbow: 1.8198, l_hip_yaw: 0.0944,
    l_hip_roll: -0.0002, l_hip_pitch: 0.6605, l_knee: 0.5591, l_ankle_pitch: 0.1363, l_ankle_roll: -0.0657, r_hip_yaw: 0.0436, r_hip_roll: -0.2067, r_hip_pitch: 0.6323, r_knee: 0.6552, r_ankle_pitch: 0.2659,
    r_ankle_roll: 0.1469}
- beat: 3.75
  pose: {head_pan: -0.0361, head_tilt: -0.0985, l_shoulder_pitch: 1.1188, l_shoulder_roll: 0.5232, l_elbow: 1.3463, r_shoulder_pitch: 1.283, r_shoulder_roll: -0.931, r_elbow: 1.6909, l_hip_yaw: 0.1022,
    l_hip_roll: -0.0019, l_hip_pitch: 0.6787, l_knee: 0.5562, l_ankle_pitch: 0.1267, l_ankle_roll: -0.0643, r_hip_yaw: 0.0489, r_hip_roll: -0.208, r_hip_pitch: 0.651, r_knee: 0.6473, r_ankle_pitch: 0.2511,
    r_ankle_roll: 0.1485}
- beat: 3.875
  pose: {head_pan: -0.0521, head_tilt: 0.0049, l_shoulder_pitch: 0.9678, l_shoulder_roll: 0.3815, l_elbow: 1.1952, r_shoulder_pitch: 1.132, r_shoulder_roll: -0.7824, r_elbow: 1.5591, l_hip_yaw: 0.1135,
    l_hip_roll: 0.0022, l_hip_pitch: 0.7058, l_knee: 0.5545, l_ankle_pitch: 0.1165, l_ankle_roll: -0.0649, r_hip_yaw: 0.0564, r_hip_roll: -0.203, r_hip_pitch: 0.6745, r_knee: 0.6318, r_ankle_pitch: 0.2309,
    r_ankle_roll: 0.148}
- beat: 4
  pose: {head_pan: -0.0673, head_tilt: 0.0676, l_shoulder_pitch: 0.8168, l_shoulder_roll: 0.266, l_elbow: 1.0443, r_shoulder_pitch: 0.9809, r_shoulder_roll: -0.6329, r_elbow: 1.4741, l_hip_yaw: 0.1204,
    l_hip_roll: 0.0136, l_hip_pitch: 0.7312, l_knee: 0.5535, l_ankle_pitch: 0.1085, l_ankle_roll: -0.0689, r_hip_yaw: 0.0597, r_hip_roll: -0.1904, r_hip_pitch: 0.6931, r_knee: 0.6164, r_ankle_pitch: 0.2148,
    r_ankle_roll: 0.1438}
- beat: 4.125
  pose: {head_pan: -0.0687, head_tilt: 0.0881, l_shoulder_pitch: 0.6657, l_shoulder_roll: 0.2111, l_elbow: 0.896, r_shoulder_pitch: 0.8298, r_shoulder_roll: -0.4943, r_elbow: 1.4544, l_hip_yaw: 0.1095,
    l_hip_roll: 0.0363, l_hip_pitch: 0.7494, l_knee: 0.5495, l_ankle_pitch: 0.1003, l_ankle_roll: -0.0783, r_hip_yaw: 0.0464, r_hip_roll: -0.1662, r_hip_pitch: 0.7024, r_knee: 0.6096, r_ankle_pitch: 0.2116,
    r_ankle_roll: 0.1338}
- beat: 4.25
  pose: {head_pan: -0.0482, head_tilt: 0.0976, l_shoulder_pitch: 0.5146, l_shoulder_roll: 0.2232, l_elbow: 0.7657, r_shoulder_pitch: 0.6788, r_shoulder_roll: -0.4015, r_elbow: 1.4563, l_hip_yaw: 0.0716,
    l_hip_roll: 0.0719, l_hip_pitch: 0.7616, l_knee: 0.5393, l_ankle_pitch: 0.0883, l_ankle_roll: -0.0929, r_hip_yaw: 0.0068, r_hip_roll: -0.1293, r_hip_pitch: 0.7036, r_knee: 0.615, r_ankle_pitch: 0.2238,
    r_ankle_roll: 0.1184}
- beat: 4.375
  pose: {head_pan: -0.0094, head_tilt: 0.1138, l_shoulder_pitch: 0.3636, l_shoulder_roll: 0.2746, l_elbow: 0.6932, r_shoulder_pitch: 0.5277, r_shoulder_roll: -0.3886, r_elbow: 1.4528, l_hip_yaw: 0.0093,
    l_hip_roll: 0.1146, l_hip_pitch: 0.7681, l_knee: 0.5265, l_ankle_pitch: 0.0746, l_ankle_roll: -0.1097, r_hip_yaw: -0.0563, r_hip_roll: -0.0867, r_hip_pitch: 0.6959, r_knee: 0.6301, r_ankle_pitch: 0.2493,
    r_ankle_roll: 0.102}
- beat: 4.5
  pose: {head_pan: 0.0329, head_tilt: 0.1286, l_shoulder_pitch: 0.2137, l_shoulder_roll: 0.3333, l_elbow: 0.6917, r_shoulder_pitch: 0.3766, r_shoulder_roll: -0.4351, r_elbow: 1.4787, l_hip_yaw: -0.0675,
    l_hip_roll: 0.151, l_hip_pitch: 0.762, l_knee: 0.5168, l_ankle_pitch: 0.0656, l_ankle_roll: -0.1235, r_hip_yaw: -0.1325, r_hip_roll: -0.0528, r_hip_pitch: 0.6748, r_knee: 0.6529, r_ankle_pitch: 0.2857,
    r_ankle_roll: 0.0904}
- beat: 4.625
  pose: {head_pan: 0.0555, head_tilt: 0.129, l_shoulder_pitch: 0.0737, l_shoulder_roll: 0.3535, l_elbow: 0.7313, r_shoulder_pitch: 0.2259, r_shoulder_roll: -0.5023, r_elbow: 1.5346, l_hip_yaw: -0.1419,
    l_hip_roll: 0.1698, l_hip_pitch: 0.7394, l_knee: 0.5159, l_ankle_pitch: 0.0679, l_ankle_roll: -0.1301, r_hip_yaw: -0.2039, r_hip_roll: -0.0387, r_hip_pitch: 0.6368, r_knee: 0.6751, r_ankle_pitch: 0.3256,
    r_ankle_roll: 0.0874}
- beat: 4.75
  pose: {head_pan: 0.0468, head_tilt: 0.1141, l_shoulder_pitch: -0.0172, l_shoulder_roll: 0.306, l_elbow: 0.7798, r_shoulder_pitch: 0.0803, r_shoulder_roll: -0.5342, r_elbow: 1.5556, l_hip_yaw: -0.1889,
    l_hip_roll: 0.1758, l_hip_pitch: 0.7109, l_knee: 0.5272, l_ankle_pitch: 0.0822, l_ankle_roll: -0.1308, r_hip_yaw: -0.2463, r_hip_roll: -0.0369, r_hip_pitch: 0.5906, r_knee: 0.682, r_ankle_pitch: 0.3533,
    r_ankle_roll: 0.0895}
- beat: 4.875
  pose: {head_pan: 0.0318, head_tilt: 0.1059, l_shoulder_pitch: -0.0051, l_shoulder_roll: 0.252, l_elbow: 0.8219, r_shoulder_pitch: -0.0312, r_shoulder_roll: -0.4832, r_elbow: 1.488, l_hip_yaw: -0.1937,
    l_hip_roll: 0.1845, l_hip_pitch: 0.698, l_knee: 0.5412, l_ankle_pitch: 0.0961, l_ankle_roll: -0.1328, r_hip_yaw: -0.2484, r_hip_roll: -0.0292, r_hip_pitch: 0.5637, r_knee: 0.673, r_ankle_pitch: 0.3579,
    r_ankle_roll: 0.0878}
- beat: 5
  pose: {head_pan: 0.0305, head_tilt: 0.1098, l_shoulder_pitch: 0.0977, l_shoulder_roll: 0.263, l_elbow: 0.8627, r_shoulder_pitch: -0.0563, r_shoulder_roll: -0.3874, r_elbow: 1.3626, l_hip_yaw: -0.1645,
    l_hip_roll: 0.1909, l_hip_pitch: 0.7019, l_knee: 0.5474, l_ankle_pitch: 0.101, l_ankle_roll: -0.1358, r_hip_yaw: -0.2193, r_hip_roll: -0.0207, r_hip_pitch: 0.5672, r_knee: 0.6609, r_ankle_pitch: 0.3446,
    r_ankle_roll: 0.0827}
- beat: 5.125
  pose: {head_pan: 0.0347, head_tilt: 0.1072, l_shoulder_pitch: 0.2405, l_shoulder_roll: 0.3397, l_elbow: 0.9169, r_shoulder_pitch: 0.0163, r_shoulder_roll: -0.3305, r_elbow: 1.2366, l_hip_yaw: -0.1184,
    l_hip_roll: 0.1881, l_hip_pitch: 0.7113, l_knee: 0.5488, l_ankle_pitch: 0.1008, l_ankle_roll: -0.1366, r_hip_yaw: -0.1741, r_hip_roll: -0.0203, r_hip_pitch: 0.5864, r_knee: 0.6512, r_ankle_pitch: 0.3235,
    r_ankle_roll: 0.0791}
- beat: 5.25
  pose: {head_pan: 0.025, head_tilt: 0.0836, l_shoulder_pitch: 0.3892, l_shoulder_roll: 0.4167, l_elbow: 0.9717, r_shoulder_pitch: 0.1149, r_shoulder_roll: -0.3692, r_elbow: 1.1813, l_hip_yaw: -0.0705,
    l_hip_roll: 0.1827, l_hip_pitch: 0.718, l_knee: 0.5561, l_ankle_pitch: 0.1046, l_ankle_roll: -0.1351, r_hip_yaw: -0.1262, r_hip_roll: -0.0233, r_hip_pitch: 0.5998, r_knee: 0.6389, r_ankle_pitch: 0.301,
    r_ankle_roll: 0.0782}
- beat: 5.375
  pose: {head_pan: 0.0008, head_tilt: 0.0407, l_shoulder_pitch: 0.5254, l_shoulder_roll: 0.4264, l_elbow: 1.0262, r_shoulder_pitch: 0.1638, r_shoulder_roll: -0.454, r_elbow: 1.2362, l_hip_yaw: -0.0226,
    l_hip_roll: 0.1799, l_hip_pitch: 0.7192, l_knee: 0.5744, l_ankle_pitch: 0.1178, l_ankle_roll: -0.1328, r_hip_yaw: -0.0773, r_hip_roll: -0.025, r_hip_pitch: 0.5995, r_knee: 0.621, r_ankle_pitch: 0.2799,
    r_ankle_roll: 0.0793}
- beat: 5.5
  pose: {head_pan: -0.0272, head_tilt: -0.017, l_shoulder_pitch: 0.6284, l_shoulder_roll: 0.3757, l_elbow: 1.1174, r_shoulder_pitch: 0.1889, r_shoulder_roll: -0.5312, r_elbow: 1.3608, l_hip_yaw: 0.0313,
    l_hip_roll: 0.177, l_hip_pitch: 0.7141, l_knee: 0.6016, l_ankle_pitch: 0.1407, l_ankle_roll: -0.1295, r_hip_yaw: -0.0213, r_hip_roll: -0.0281, r_hip_pitch: 0.5892, r_knee: 0.6004, r_ankle_pitch: 0.2604,
    r_ankle_roll: 0.0822}
- beat: 5.625
  pose: {head_pan: -0.0454, head_tilt: -0.0791, l_shoulder_pitch: 0.7046, l_shoulder_roll: 0.3366, l_elbow: 1.25, r_shoulder_pitch: 0.2535, r_shoulder_roll: -0.6142, r_elbow: 1.5016, l_hip_yaw: 0.0901,
    l_hip_roll: 0.1682, l_hip_pitch: 0.6993, l_knee: 0.6306, l_ankle_pitch: 0.1693, l_ankle_roll: -0.1245, r_hip_yaw: 0.0404, r_hip_roll: -0.0382, r_hip_pitch: 0.5738, r_knee: 0.5845, r_ankle_pitch: 0.2455,
    r_ankle_roll: 0.0879}
- beat: 5.75
  pose: {head_pan: -0.0412, head_tilt: -0.1357, l_shoulder_pitch: 0.8017, l_shoulder_roll: 0.3898, l_elbow: 1.399, r_shoulder_pitch: 0.3701, r_shoulder_roll: -0.7352, r_elbow: 1.6326, l_hip_yaw: 0.1404,
    l_hip_roll: 0.1465, l_hip_pitch: 0.6693, l_knee: 0.6491, l_ankle_pitch: 0.1961, l_ankle_roll: -0.1163, r_hip_yaw: 0.0948, r_hip_roll: -0.0622, r_hip_pitch: 0.5554, r_knee: 0.5841, r_ankle_pitch: 0.2429,
    r_ankle_roll: 0.0973}
- beat: 5.875
  pose: {head_pan: -0.0226, head_tilt: -0.1896, l_shoulder_pitch: 0.9343, l_shoulder_roll: 0.512, l_elbow: 1.5499, r_shoulder_pitch: 0.5089, r_shoulder_roll: -0.8792, r_elbow: 1.7623, l_hip_yaw: 0.1727,
    l_hip_roll: 0.1131, l_hip_pitch: 0.6275, l_knee: 0.6528, l_ankle_pitch: 0.2165, l_ankle_roll: -0.1051, r_hip_yaw: 0.132, r_hip_roll: -0.0978, r_hip_pitch: 0.5357, r_knee: 0.5989, r_ankle_pitch: 0.2539,
    r_ankle_roll: 0.1097}
- beat: 6
  pose: {head_pan: -0.0077, head_tilt: -0.2394, l_shoulder_pitch: 1.0805, l_shoulder_roll: 0.6442, l_elbow: 1.7007, r_shoulder_pitch: 0.6566, r_shoulder_roll: -1.0235, r_elbow: 1.9017, l_hip_yaw: 0.1898,
    l_hip_roll: 0.0798, l_hip_pitch: 0.5877, l_knee: 0.6484, l_ankle_pitch: 0.2306, l_ankle_roll: -0.0944, r_hip_yaw: 0.1533, r_hip_roll: -0.1329, r_hip_pitch: 0.5185, r_knee: 0.6183, r_ankle_pitch: 0.2705,
    r_ankle_roll: 0.1215}
- beat: 6.125
  pose: {head_pan: -0.0059, head_tilt: -0.2781, l_shoulder_pitch: 1.2205, l_shoulder_roll: 0.7411, l_elbow: 1.8478, r_shoulder_pitch: 0.8073, r_shoulder_roll: -1.1391, r_elbow: 2.0391, l_hip_yaw: 0.1967,
    l_hip_roll: 0.0552, l_hip_pitch: 0.5637, l_knee: 0.6417, l_ankle_pitch: 0.2374, l_ankle_roll: -0.0866, r_hip_yaw: 0.1621, r_hip_roll: -0.1586, r_hip_pitch: 0.5104, r_knee: 0.6324, r_ankle_pitch: 0.2831,
    r_ankle_roll: 0.13}
- beat: 6.25
  pose: {head_pan: -0.0136, head_tilt: -0.3056, l_shoulder_pitch: 1.329, l_shoulder_roll: 0.7863, l_elbow: 1.9667, r_shoulder_pitch: 0.9583, r_shoulder_roll: -1.1756, r_elbow: 2.1258, l_hip_yaw: 0.1982,
    l_hip_roll: 0.0373, l_hip_pitch: 0.56, l_knee: 0.6335, l_ankle_pitch: 0.2351, l_ankle_roll: -0.0807, r_hip_yaw: 0.163, r_hip_roll: -0.1766, r_hip_pitch: 0.5162, r_knee: 0.6385, r_ankle_pitch: 0.2863,
    r_ankle_roll: 0.1361}
- beat: 6.375
  pose: {head_pan: -0.0214, head_tilt: -0.3324, l_shoulder_pitch: 1.389, l_shoulder_roll: 0.8121, l_elbow: 2.0105, r_shoulder_pitch: 1.1094, r_shoulder_roll: -1.1504, r_elbow: 2.113, l_hip_yaw: 0.2012,
    l_hip_roll: 0.0196, l_hip_pitch: 0.5651, l_knee: 0.6248, l_ankle_pitch: 0.2285, l_ankle_roll: -0.0746, r_hip_yaw: 0.1643, r_hip_roll: -0.1946, r_hip_pitch: 0.5299, r_knee: 0.6412, r_ankle_pitch: 0.2834,
    r_ankle_roll: 0.1427}
- beat: 6.5
  pose: {head_pan: -0.0272, head_tilt: -0.3576, l_shoulder_pitch: 1.4009, l_shoulder_roll: 0.8276, l_elbow: 1.9961, r_shoulder_pitch: 1.2603, r_shoulder_roll: -1.129, r_elbow: 2.0339, l_hip_yaw: 0.2096,
    l_hip_roll: -0.0037, l_hip_pitch: 0.5755, l_knee: 0.6146, l_ankle_pitch: 0.2195, l_ankle_roll: -0.0664, r_hip_yaw: 0.1697, r_hip_roll: -0.2184, r_hip_pitch: 0.5512, r_knee: 0.6416, r_ankle_pitch: 0.2754,
    r_ankle_roll: 0.1519}
- beat: 6.625
  pose: {head_pan: -0.0325, head_tilt: -0.3733, l_shoulder_pitch: 1.3738, l_shoulder_roll: 0.8123, l_elbow: 2.0065, r_shoulder_pitch: 1.4092, r_shoulder_roll: -1.138, r_elbow: 1.9845, l_hip_yaw: 0.2201,
    l_hip_roll: -0.0329, l_hip_pitch: 0.5961, l_knee: 0.6013, l_ankle_pitch: 0.2059, l_ankle_roll: -0.056, r_hip_yaw: 0.1752, r_hip_roll: -0.2481, r_hip_pitch: 0.5841, r_knee: 0.6379, r_ankle_pitch: 0.2609,
    r_ankle_roll: 0.1638}
- beat: 6.75
  pose: {head_pan: -0.0361, head_tilt: -0.3778, l_shoulder_pitch: 1.3466, l_shoulder_roll: 0.7504, l_elbow: 2.0396, r_shoulder_pitch: 1.546, r_shoulder_roll: -1.1313, r_elbow: 2.0125, l_hip_yaw: 0.224,
    l_hip_roll: -0.068, l_hip_pitch: 0.621, l_knee: 0.5835, l_ankle_pitch: 0.1874, l_ankle_roll: -0.0435, r_hip_yaw: 0.1729, r_hip_roll: -0.2834, r_hip_pitch: 0.6238, r_knee: 0.6357, r_ankle_pitch: 0.246,
    r_ankle_roll: 0.1778}
- beat: 6.875
  pose: {head_pan: -0.0362, head_tilt: -0.3783, l_shoulder_pitch: 1.3584, l_shoulder_roll: 0.6875, l_elbow: 2.0082, r_shoulder_pitch: 1.6612, r_shoulder_roll: -1.0755, r_elbow: 2.0188, l_hip_yaw: 0.2208,
    l_hip_roll: -0.109, l_hip_pitch: 0.637, l_knee: 0.5631, l_ankle_pitch: 0.1689, l_ankle_roll: -0.029, r_hip_yaw: 0.1645, r_hip_roll: -0.3252, r_hip_pitch: 0.6592, r_knee: 0.642, r_ankle_pitch: 0.2381,
    r_ankle_roll: 0.194}
- beat: 7
  pose: {head_pan: -0.0353, head_tilt: -0.3787, l_shoulder_pitch: 1.387, l_shoulder_roll: 0.6694, l_elbow: 1.9463, r_shoulder_pitch: 1.7575, r_shoulder_roll: -1.0309, r_elbow: 1.9601, l_hip_yaw: 0.2176,
    l_hip_roll: -0.1495, l_hip_pitch: 0.6455, l_knee: 0.5449, l_ankle_pitch: 0.1548, l_ankle_roll: -0.0149, r_hip_yaw: 0.157, r_hip_roll: -0.3671, r_hip_pitch: 0.6877, r_knee: 0.651, r_ankle_pitch: 0.2345,
    r_ankle_roll: 0.2104}
- beat: 7.125
  pose: {head_pan: -0.0368, head_tilt: -0.3795, l_shoulder_pitch: 1.3986, l_shoulder_roll: 0.6848, l_elbow: 1.9412, r_shoulder_pitch: 1.8059, r_shoulder_roll: -1.0476, r_elbow: 1.9141, l_hip_yaw: 0.2192,
    l_hip_roll: -0.1797, l_hip_pitch: 0.6539, l_knee: 0.5328, l_ankle_pitch: 0.1462, l_ankle_roll: -0.0046, r_hip_yaw: 0.1545, r_hip_roll: -0.3984, r_hip_pitch: 0.7103, r_knee: 0.6539, r_ankle_pitch: 0.2295,
    r_ankle_roll: 0.2228}
- beat: 7.25
  pose: {head_pan: -0.0397, head_tilt: -0.3764, l_shoulder_pitch: 1.4125, l_shoulder_roll: 0.6868, l_elbow: 1.9678, r_shoulder_pitch: 1.7483, r_shoulder_roll: -1.0636, r_elbow: 1.9591, l_hip_yaw: 0.2208,
    l_hip_roll: -0.1958, l_hip_pitch: 0.6615, l_knee: 0.5262, l_ankle_pitch: 0.1405, l_ankle_roll: 0.0006, r_hip_yaw: 0.1533, r_hip_roll: -0.4152, r_hip_pitch: 0.7255, r_knee: 0.6538, r_ankle_pitch: 0.2246,
    r_ankle_roll: 0.2292}
- beat: 7.375
  pose: {head_pan: -0.0411, head_tilt: -0.3659, l_shoulder_pitch: 1.4675, l_shoulder_roll: 0.682, l_elbow: 1.9292, r_shoulder_pitch: 1.6218, r_shoulder_roll: -1.0016, r_elbow: 2.015, l_hip_yaw: 0.2111,
    l_hip_roll: -0.2066, l_hip_pitch: 0.6604, l_knee: 0.5186, l_ankle_pitch: 0.1341, l_ankle_roll: 0.0038, r_hip_yaw: 0.143, r_hip_roll: -0.4266, r_hip_pitch: 0.7325, r_knee: 0.6647, r_ankle_pitch: 0.2294,
    r_ankle_roll: 0.233}
- beat: 7.5
  pose: {head_pan: -0.0401, head_tilt: -0.3474, l_shoulder_pitch: 1.5722, l_shoulder_roll: 0.7013, l_elbow: 1.8464, r_shoulder_pitch: 1.4738, r_shoulder_roll: -0.8931, r_elbow: 1.9925, l_hip_yaw: 0.1804,
    l_hip_roll: -0.2188, l_hip_pitch: 0.6482, l_knee: 0.5068, l_ankle_pitch: 0.1254, l_ankle_roll: 0.0074, r_hip_yaw: 0.1141, r_hip_roll: -0.4394, r_hip_pitch: 0.7321, r_knee: 0.6941, r_ankle_pitch: 0.2504,
    r_ankle_roll: 0.2367}
- beat: 7.625
  pose: {head_pan: -0.0323, head_tilt: -0.3238, l_shoulder_pitch: 1.7081, l_shoulder_roll: 0.7405, l_elbow: 1.7707, r_shoulder_pitch: 1.3229, r_shoulder_roll: -0.8028, r_elbow: 1.8886, l_hip_yaw: 0.1301,
    l_hip_roll: -0.2356, l_hip_pitch: 0.6278, l_knee: 0.4925, l_ankle_pitch: 0.1164, l_ankle_roll: 0.0126, r_hip_yaw: 0.0668, r_hip_roll: -0.4576, r_hip_pitch: 0.7253, r_knee: 0.7382, r_ankle_pitch: 0.2863,
    r_ankle_roll: 0.2424}
- beat: 7.75
  pose: {head_pan: -0.0075, head_tilt: -0.2975, l_shoulder_pitch: 1.8331, l_shoulder_roll: 0.7722, l_elbow: 1.6802, r_shoulder_pitch: 1.1718, r_shoulder_roll: -0.7573, r_elbow: 1.781, l_hip_yaw: 0.0798,
    l_hip_roll: -0.2584, l_hip_pitch: 0.6015, l_knee: 0.4818, l_ankle_pitch: 0.1126, l_ankle_roll: 0.0195, r_hip_yaw: 0.0202, r_hip_roll: -0.4833, r_hip_pitch: 0.711, r_knee: 0.7843, r_ankle_pitch: 0.3271,
    r_ankle_roll: 0.2512}
- beat: 7.875
  pose: {head_pan: 0.0339, head_tilt: -0.265, l_shoulder_pitch: 1.8874, l_shoulder_roll: 0.8255, l_elbow: 1.554, r_shoulder_pitch: 1.0223, r_shoulder_roll: -0.746, r_elbow: 1.757, l_hip_yaw: 0.058, l_hip_roll: -0.2794,
    l_hip_pitch: 0.5726, l_knee: 0.4794, l_ankle_pitch: 0.1187, l_ankle_roll: 0.0249, r_hip_yaw: 0.0022, r_hip_roll: -0.5078, r_hip_pitch: 0.6911, r_knee: 0.8154, r_ankle_pitch: 0.3577, r_ankle_roll: 0.2591}
- beat: 8
  pose: {head_pan: 0.0732, head_tilt: -0.222, l_shoulder_pitch: 1.8375, l_shoulder_roll: 0.927, l_elbow: 1.4147, r_shoulder_pitch: 0.8859, r_shoulder_roll: -0.7636, r_elbow: 1.8307, l_hip_yaw: 0.0702, l_hip_roll: -0.2826,
    l_hip_pitch: 0.5483, l_knee: 0.4862, l_ankle_pitch: 0.1333, l_ankle_roll: 0.0235, r_hip_yaw: 0.0182, r_hip_roll: -0.5128, r_hip_pitch: 0.6687, r_knee: 0.8231, r_ankle_pitch: 0.3701, r_ankle_roll: 0.2586}
- beat: 8.125
  pose: {head_pan: 0.0851, head_tilt: -0.175, l_shoulder_pitch: 1.7126, l_shoulder_roll: 1.0517, l_elbow: 1.3061, r_shoulder_pitch: 0.8014, r_shoulder_roll: -0.8005, r_elbow: 1.9263, l_hip_yaw: 0.0904,
    l_hip_roll: -0.254, l_hip_pitch: 0.5374, l_knee: 0.4997, l_ankle_pitch: 0.1481, l_ankle_roll: 0.0118, r_hip_yaw: 0.0422, r_hip_roll: -0.4822, r_hip_pitch: 0.6459, r_knee: 0.8105, r_ankle_pitch: 0.368,
    r_ankle_roll: 0.2443}
- beat: 8.25
  pose: {head_pan: 0.0674, head_tilt: -0.1453, l_shoulder_pitch: 1.5644, l_shoulder_roll: 1.1223, l_elbow: 1.2994, r_shoulder_pitch: 0.8238, r_shoulder_roll: -0.8755, r_elbow: 1.9327, l_hip_yaw: 0.0834,
    l_hip_roll: -0.1987, l_hip_pitch: 0.5398, l_knee: 0.5155, l_ankle_pitch: 0.1558, l_ankle_roll: -0.0066, r_hip_yaw: 0.039, r_hip_roll: -0.4217, r_hip_pitch: 0.6192, r_knee: 0.7892, r_ankle_pitch: 0.364,
    r_ankle_roll: 0.2204}
- beat: 8.375
  pose: {head_pan: 0.0423, head_tilt: -0.1437, l_shoulder_pitch: 1.4135, l_shoulder_roll: 1.0872, l_elbow: 1.3927, r_shoulder_pitch: 0.9052, r_shoulder_roll: -0.9932, r_elbow: 1.8479, l_hip_yaw: 0.0435,
    l_hip_roll: -0.1334, l_hip_pitch: 0.5474, l_knee: 0.5331, l_ankle_pitch: 0.1581, l_ankle_roll: -0.0263, r_hip_yaw: 0.0031, r_hip_roll: -0.3514, r_hip_pitch: 0.5851, r_knee: 0.7686, r_ankle_pitch: 0.3659,
    r_ankle_roll: 0.1951}
- beat: 8.5
  pose: {head_pan: 0.0215, head_tilt: -0.168, l_shoulder_pitch: 1.2627, l_shoulder_roll: 0.978, l_elbow: 1.5316, r_shoulder_pitch: 0.9426, r_shoulder_roll: -1.1123, r_elbow: 1.7563, l_hip_yaw: -0.0238,
    l_hip_roll: -0.0616, l_hip_pitch: 0.5559, l_knee: 0.5528, l_ankle_pitch: 0.158, l_ankle_roll: -0.0483, r_hip_yaw: -0.0601, r_hip_roll: -0.2765, r_hip_pitch: 0.542, r_knee: 0.7495, r_ankle_pitch: 0.375,
    r_ankle_roll: 0.1695}
- beat: 8.625
  pose: {head_pan: 0.0128, head_tilt: -0.2086, l_shoulder_pitch: 1.1158, l_shoulder_roll: 0.8782, l_elbow: 1.6669, r_shoulder_pitch: 0.8756, r_shoulder_roll: -1.1712, r_elbow: 1.7498, l_hip_yaw: -0.1037,
    l_hip_roll: 0.0151, l_hip_pitch: 0.5643, l_knee: 0.5708, l_ankle_pitch: 0.1559, l_ankle_roll: -0.0743, r_hip_yaw: -0.1366, r_hip_roll: -0.1996, r_hip_pitch: 0.4953, r_knee: 0.7293, r_ankle_pitch: 0.3867,
    r_ankle_roll: 0.1429}
- beat: 8.75
  pose: {head_pan: 0.0151, head_tilt: -0.246, l_shoulder_pitch: 1.0009, l_shoulder_roll: 0.8682, l_elbow: 1.7372, r_shoulder_pitch: 0.7445, r_shoulder_roll: -1.1538, r_elbow: 1.8459, l_hip_yaw: -0.1737,
    l_hip_roll: 0.0973, l_hip_pitch: 0.5806, l_knee: 0.5821, l_ankle_pitch: 0.1491, l_ankle_roll: -0.1053, r_hip_yaw: -0.2061, r_hip_roll: -0.12, r_hip_pitch: 0.4625, r_knee: 0.7065, r_ankle_pitch: 0.3919,
    r_ankle_roll: 0.1144}
- beat: 8.875
  pose: {head_pan: 0.0235, head_tilt: -0.2668, l_shoulder_pitch: 0.9741, l_shoulder_roll: 0.9118, l_elbow: 1.6993, r_shoulder_pitch: 0.624, r_shoulder_roll: -1.1289, r_elbow: 1.9706, l_hip_yaw: -0.2264,
    l_hip_roll: 0.1794, l_hip_pitch: 0.6137, l_knee: 0.5809, l_ankle_pitch: 0.1311, l_ankle_roll: -0.1378, r_hip_yaw: -0.2629, r_hip_roll: -0.0416, r_hip_pitch: 0.4607, r_knee: 0.6889, r_ankle_pitch: 0.3891,
    r_ankle_roll: 0.0862}
- beat: 9
  pose: {head_pan: 0.0366, head_tilt: -0.2725, l_shoulder_pitch: 1.0512, l_shoulder_roll: 0.9288, l_elbow: 1.5803, r_shoulder_pitch: 0.5788, r_shoulder_roll: -1.114, r_elbow: 2.0646, l_hip_yaw: -0.2617,
    l_hip_roll: 0.2516, l_hip_pitch: 0.6616, l_knee: 0.5618, l_ankle_pitch: 0.0981, l_ankle_roll: -0.1672, r_hip_yaw: -0.3067, r_hip_roll: 0.0269, r_hip_pitch: 0.494, r_knee: 0.684, r_ankle_pitch: 0.381,
    r_ankle_roll: 0.062}
- beat: 9.125
  pose: {head_pan: 0.0461, head_tilt: -0.2705, l_shoulder_pitch: 1.1738, l_shoulder_roll: 0.9213, l_elbow: 1.4378, r_shoulder_pitch: 0.6449, r_shoulder_roll: -1.0855, r_elbow: 2.0912, l_hip_yaw: -0.2821,
    l_hip_roll: 0.3123, l_hip_pitch: 0.7142, l_knee: 0.5295, l_ankle_pitch: 0.0564, l_ankle_roll: -0.1925, r_hip_yaw: -0.338, r_hip_roll: 0.0846, r_hip_pitch: 0.5476, r_knee: 0.6897, r_ankle_pitch: 0.3714,
    r_ankle_roll: 0.0419}
- beat: 9.25
  pose: {head_pan: 0.041, head_tilt: -0.2696, l_shoulder_pitch: 1.2441, l_shoulder_roll: 0.9235, l_elbow: 1.3217, r_shoulder_pitch: 0.7788, r_shoulder_roll: -1.0245, r_elbow: 2.0343, l_hip_yaw: -0.2884,
    l_hip_roll: 0.3658, l_hip_pitch: 0.7584, l_knee: 0.5015, l_ankle_pitch: 0.0218, l_ankle_roll: -0.2147, r_hip_yaw: -0.3543, r_hip_roll: 0.1358, r_hip_pitch: 0.5941, r_knee: 0.6941, r_ankle_pitch: 0.3617,
    r_ankle_roll: 0.024}
- beat: 9.375
  pose: {head_pan: 0.0234, head_tilt: -0.2737, l_shoulder_pitch: 1.2074, l_shoulder_roll: 0.8837, l_elbow: 1.2673, r_shoulder_pitch: 0.9279, r_shoulder_roll: -0.9411, r_elbow: 1.9183, l_hip_yaw: -0.2785,
    l_hip_roll: 0.4095, l_hip_pitch: 0.7901, l_knee: 0.489, l_ankle_pitch: 0.0026, l_ankle_roll: -0.2318, r_hip_yaw: -0.3512, r_hip_roll: 0.1787, r_hip_pitch: 0.6214, r_knee: 0.687, r_ankle_pitch: 0.3479,
    r_ankle_roll: 0.0092}
- beat: 9.5
  pose: {head_pan: 0.0005, head_tilt: -0.28, l_shoulder_pitch: 1.0885, l_shoulder_roll: 0.7769, l_elbow: 1.2565, r_shoulder_pitch: 1.0786, r_shoulder_roll: -0.8922, r_elbow: 1.7937, l_hip_yaw: -0.2567,
    l_hip_roll: 0.441, l_hip_pitch: 0.812, l_knee: 0.4907, l_ankle_pitch: -0.0032, l_ankle_roll: -0.2422, r_hip_yaw: -0.3333, r_hip_roll: 0.2107, r_hip_pitch: 0.6322, r_knee: 0.6684, r_ankle_pitch: 0.3296,
    r_ankle_roll: -0.0009}
- beat: 9.625
  pose: {head_pan: -0.0182, head_tilt: -0.2848, l_shoulder_pitch: 0.9412, l_shoulder_roll: 0.6347, l_elbow: 1.2427, r_shoulder_pitch: 1.2257, r_shoulder_roll: -0.9244, r_elbow: 1.7316, l_hip_yaw: -0.2341,
    l_hip_roll: 0.4593, l_hip_pitch: 0.828, l_knee: 0.4977, l_ankle_pitch: -0.0025, l_ankle_roll: -0.2462, r_hip_yaw: -0.3131, r_hip_roll: 0.2302, r_hip_pitch: 0.6359, r_knee: 0.6471, r_ankle_pitch: 0.3122,
    r_ankle_roll: -0.0054}
- beat: 9.75
  pose: {head_pan: -0.0263, head_tilt: -0.2868, l_shoulder_pitch: 0.7903, l_shoulder_roll: 0.498, l_elbow: 1.2377, r_shoulder_pitch: 1.3416, r_shoulder_roll: -0.9684, r_elbow: 1.7797, l_hip_yaw: -0.2235,
    l_hip_roll: 0.4609, l_hip_pitch: 0.8383, l_knee: 0.4983, l_ankle_pitch: -0.0039, l_ankle_roll: -0.244, r_hip_yaw: -0.3042, r_hip_roll: 0.233, r_hip_pitch: 0.6428, r_knee: 0.638, r_ankle_pitch: 0.3036,
    r_ankle_roll: -0.0039}
- beat: 9.875
  pose: {head_pan: -0.0274, head_tilt: -0.2841, l_shoulder_pitch: 0.6392, l_shoulder_roll: 0.4055, l_elbow: 1.2701, r_shoulder_pitch: 1.3709, r_shoulder_roll: -0.9394, r_elbow: 1.867, l_hip_yaw: -0.2293,
    l_hip_roll: 0.4488, l_hip_pitch: 0.8407, l_knee: 0.4903, l_ankle_pitch: -0.0095, l_ankle_roll: -0.2383, r_hip_yaw: -0.3108, r_hip_roll: 0.2216, r_hip_pitch: 0.653, r_knee: 0.6461, r_ankle_pitch: 0.307,
    r_ankle_roll: 0.0016}
- beat: 10
  pose: {head_pan: -0.0264, head_tilt: -0.2754, l_shoulder_pitch: 0.4882, l_shoulder_roll: 0.3867, l_elbow: 1.3413, r_shoulder_pitch: 1.2942, r_shoulder_roll: -0.8605, r_elbow: 1.8931, l_hip_yaw: -0.2469,
    l_hip_roll: 0.4293, l_hip_pitch: 0.8335, l_knee: 0.4813, l_ankle_pitch: -0.0137, l_ankle_roll: -0.2311, r_hip_yaw: -0.3276, r_hip_roll: 0.2018, r_hip_pitch: 0.6579, r_knee: 0.6636, r_ankle_pitch: 0.319,
    r_ankle_roll: 0.0089}
- beat: 10.125
  pose: {head_pan: -0.0264, head_tilt: -0.2606, l_shoulder_pitch: 0.3372, l_shoulder_roll: 0.4238, l_elbow: 1.4494, r_shoulder_pitch: 1.1571, r_shoulder_roll: -0.8256, r_elbow: 1.8145, l_hip_yaw: -0.2658,
    l_hip_roll: 0.4068, l_hip_pitch: 0.8169, l_knee: 0.4825, l_ankle_pitch: -0.0082, l_ankle_roll: -0.2225, r_hip_yaw: -0.3433, r_hip_roll: 0.1785, r_hip_pitch: 0.647, r_knee: 0.6759, r_ankle_pitch: 0.3325,
    r_ankle_roll: 0.0175}
- beat: 10.25
  pose: {head_pan: -0.0249, head_tilt: -0.2388, l_shoulder_pitch: 0.1886, l_shoulder_roll: 0.4607, l_elbow: 1.5863, r_shoulder_pitch: 1.0072, r_shoulder_roll: -0.8617, r_elbow: 1.6797, l_hip_yaw: -0.2792,
    l_hip_roll: 0.3857, l_hip_pitch: 0.7945, l_knee: 0.4969, l_ankle_pitch: 0.0087, l_ankle_roll: -0.2129, r_hip_yaw: -0.3517, r_hip_roll: 0.1566, r_hip_pitch: 0.6194, r_knee: 0.6751, r_ankle_pitch: 0.3424,
    r_ankle_roll: 0.0266}
- beat: 10.375
  pose: {head_pan: -0.0153, head_tilt: -0.2095, l_shoulder_pitch: 0.0595, l_shoulder_roll: 0.4652, l_elbow: 1.7344, r_shoulder_pitch: 0.8562, r_shoulder_roll: -0.8687, r_elbow: 1.5476, l_hip_yaw: -0.2859,
    l_hip_roll: 0.3741, l_hip_pitch: 0.773, l_knee: 0.5184, l_ankle_pitch: 0.0306, l_ankle_roll: -0.2064, r_hip_yaw: -0.3532, r_hip_roll: 0.1442, r_hip_pitch: 0.5847, r_knee: 0.665, r_ankle_pitch: 0.348,
    r_ankle_roll: 0.0326}
- beat: 10.5
  pose: {head_pan: 0.0043, head_tilt: -0.1779, l_shoulder_pitch: -0.0041, l_shoulder_roll: 0.4262, l_elbow: 1.8842, r_shoulder_pitch: 0.7052, r_shoulder_roll: -0.7888, r_elbow: 1.4702, l_hip_yaw: -0.2776,
    l_hip_roll: 0.3731, l_hip_pitch: 0.7549, l_knee: 0.5459, l_ankle_pitch: 0.0565, l_ankle_roll: -0.2043, r_hip_yaw: -0.3401, r_hip_roll: 0.1432, r_hip_pitch: 0.5495, r_knee: 0.6475, r_ankle_pitch: 0.3475,
    r_ankle_roll: 0.0335}
- beat: 10.625
  pose: {head_pan: 0.0232, head_tilt: -0.157, l_shoulder_pitch: 0.0423, l_shoulder_roll: 0.3585, l_elbow: 2.0263, r_shoulder_pitch: 0.5549, r_shoulder_roll: -0.6638, r_elbow: 1.4918, l_hip_yaw: -0.2389,
    l_hip_roll: 0.3728, l_hip_pitch: 0.7335, l_knee: 0.5882, l_ankle_pitch: 0.0961, l_ankle_roll: -0.2025, r_hip_yaw: -0.2951, r_hip_roll: 0.1452, r_hip_pitch: 0.5099, r_knee: 0.6219, r_ankle_pitch: 0.3388,
    r_ankle_roll: 0.0315}
- beat: 10.75
  pose: {head_pan: 0.0256, head_tilt: -0.153, l_shoulder_pitch: 0.1663, l_shoulder_roll: 0.3172, l_elbow: 2.1358, r_shoulder_pitch: 0.4156, r_shoulder_roll: -0.5843, r_elbow: 1.5542, l_hip_yaw: -0.1654,
    l_hip_roll: 0.3709, l_hip_pitch: 0.7005, l_knee: 0.6511, l_ankle_pitch: 0.1568, l_ankle_roll: -0.1998, r_hip_yaw: -0.2125, r_hip_roll: 0.1469, r_hip_pitch: 0.4604, r_knee: 0.5923, r_ankle_pitch: 0.3258,
    r_ankle_roll: 0.0289}
- beat: 10.875
  pose: {head_pan: 0.0143, head_tilt: -0.1618, l_shoulder_pitch: 0.3128, l_shoulder_roll: 0.3251, l_elbow: 2.1922, r_shoulder_pitch: 0.3276, r_shoulder_roll: -0.6073, r_elbow: 1.5518, l_hip_yaw: -0.0765,
    l_hip_roll: 0.3707, l_hip_pitch: 0.6575, l_knee: 0.7189, l_ankle_pitch: 0.2258, l_ankle_roll: -0.1973, r_hip_yaw: -0.1135, r_hip_roll: 0.1491, r_hip_pitch: 0.4092, r_knee: 0.5701, r_ankle_pitch: 0.3157,
    r_ankle_roll: 0.0273}
- beat: 11
  pose: {head_pan: -0.0015, head_tilt: -0.1789, l_shoulder_pitch: 0.4583, l_shoulder_roll: 0.352, l_elbow: 2.2054, r_shoulder_pitch: 0.3417, r_shoulder_roll: -0.7182, r_elbow: 1.4703, l_hip_yaw: 0.005,
    l_hip_roll: 0.3677, l_hip_pitch: 0.6101, l_knee: 0.7714, l_ankle_pitch: 0.2853, l_ankle_roll: -0.194, r_hip_yaw: -0.0226, r_hip_roll: 0.1466, r_hip_pitch: 0.367, r_knee: 0.5622, r_ankle_pitch: 0.312,
    r_ankle_roll: 0.0289}
- beat: 11.125
  pose: {head_pan: -0.0178, head_tilt: -0.1963, l_shoulder_pitch: 0.5788, l_shoulder_roll: 0.3625, l_elbow: 2.2027, r_shoulder_pitch: 0.4526, r_shoulder_roll: -0.8631, r_elbow: 1.3952, l_hip_yaw: 0.0657,
    l_hip_roll: 0.3581, l_hip_pitch: 0.5682, l_knee: 0.7983, l_ankle_pitch: 0.3238, l_ankle_roll: -0.1888, r_hip_yaw: 0.0449, r_hip_roll: 0.1365, r_hip_pitch: 0.3404, r_knee: 0.5648, r_ankle_pitch: 0.3129,
    r_ankle_roll: 0.0339}
- beat: 11.25
  pose: {head_pan: -0.0352, head_tilt: -0.214, l_shoulder_pitch: 0.639, l_shoulder_roll: 0.3557, l_elbow: 2.1997, r_shoulder_pitch: 0.5979, r_shoulder_roll: -1.0041, r_elbow: 1.4096, l_hip_yaw: 0.1107,
    l_hip_roll: 0.3458, l_hip_pitch: 0.538, l_knee: 0.8073, l_ankle_pitch: 0.3457, l_ankle_roll: -0.1834, r_hip_yaw: 0.0937, r_hip_roll: 0.1234, r_hip_pitch: 0.3281, r_knee: 0.5699, r_ankle_pitch: 0.3142,
    r_ankle_roll: 0.0396}
- beat: 11.375
  pose: {head_pan: -0.0513, head_tilt: -0.2354, l_shoulder_pitch: 0.64, l_shoulder_roll: 0.3506, l_elbow: 2.1953, r_shoulder_pitch: 0.7486, r_shoulder_roll: -1.1102, r_elbow: 1.4824, l_hip_yaw: 0.1498,
    l_hip_roll: 0.3333, l_hip_pitch: 0.515, l_knee: 0.8081, l_ankle_pitch: 0.3597, l_ankle_roll: -0.1789, r_hip_yaw: 0.135, r_hip_roll: 0.11, r_hip_pitch: 0.3236, r_knee: 0.5751, r_ankle_pitch: 0.3148,
    r_ankle_roll: 0.0449}
- beat: 11.5
  pose: {head_pan: -0.0635, head_tilt: -0.2536, l_shoulder_pitch: 0.6138, l_shoulder_roll: 0.3629, l_elbow: 2.1893, r_shoulder_pitch: 0.8996, r_shoulder_roll: -1.1611, r_elbow: 1.5616, l_hip_yaw: 0.1816,
    l_hip_roll: 0.3198, l_hip_pitch: 0.4951, l_knee: 0.8043, l_ankle_pitch: 0.3689, l_ankle_roll: -0.1747, r_hip_yaw: 0.1682, r_hip_roll: 0.0956, r_hip_pitch: 0.3217, r_knee: 0.5812, r_ankle_pitch: 0.3164,
    r_ankle_roll: 0.0499}
- beat: 11.625
  pose: {head_pan: -0.0708, head_tilt: -0.2588, l_shoulder_pitch: 0.5757, l_shoulder_roll: 0.3988, l_elbow: 2.1835, r_shoulder_pitch: 1.0507, r_shoulder_roll: -1.1902, r_elbow: 1.6574, l_hip_yaw: 0.1995,
    l_hip_roll: 0.3037, l_hip_pitch: 0.4771, l_knee: 0.7967, l_ankle_pitch: 0.3735, l_ankle_roll: -0.17, r_hip_yaw: 0.1875, r_hip_roll: 0.0794, r_hip_pitch: 0.3193, r_knee: 0.589, r_ankle_pitch: 0.3212,
    r_ankle_roll: 0.0546}
- beat: 11.75
  pose: {head_pan: -0.0722, head_tilt: -0.2463, l_shoulder_pitch: 0.503, l_shoulder_roll: 0.4546, l_elbow: 2.1645, r_shoulder_pitch: 1.2018, r_shoulder_roll: -1.2296, r_elbow: 1.7865, l_hip_yaw: 0.2096,
    l_hip_roll: 0.2853, l_hip_pitch: 0.4594, l_knee: 0.7864, l_ankle_pitch: 0.3758, l_ankle_roll: -0.165, r_hip_yaw: 0.1987, r_hip_roll: 0.0613, r_hip_pitch: 0.3164, r_knee: 0.5982, r_ankle_pitch: 0.3287,
    r_ankle_roll: 0.0593}
- beat: 11.875
  pose: {head_pan: -0.0678, head_tilt: -0.215, l_shoulder_pitch: 0.3868, l_shoulder_roll: 0.5208, l_elbow: 2.1185, r_shoulder_pitch: 1.3528, r_shoulder_roll: -1.254, r_elbow: 1.9196, l_hip_yaw: 0.2213,
    l_hip_roll: 0.2662, l_hip_pitch: 0.4424, l_knee: 0.7749, l_ankle_pitch: 0.3775, l_ankle_roll: -0.16, r_hip_yaw: 0.2113, r_hip_roll: 0.0423, r_hip_pitch: 0.3152, r_knee: 0.6077, r_ankle_pitch: 0.336,
    r_ankle_roll: 0.0642}
- beat: 12
  pose: {head_pan: -0.0586, head_tilt: -0.1672, l_shoulder_pitch: 0.2441, l_shoulder_roll: 0.5836, l_elbow: 2.0488, r_shoulder_pitch: 1.5037, r_shoulder_roll: -1.2567, r_elbow: 2.0065, l_hip_yaw: 0.2346,
    l_hip_roll: 0.2497, l_hip_pitch: 0.4266, l_knee: 0.7646, l_ankle_pitch: 0.3798, l_ankle_roll: -0.156, r_hip_yaw: 0.2253, r_hip_roll: 0.0255, r_hip_pitch: 0.3144, r_knee: 0.6164, r_ankle_pitch: 0.3424,
    r_ankle_roll: 0.0684}
- beat: 12.125
  pose: {head_pan: -0.0466, head_tilt: -0.1116, l_shoulder_pitch: 0.0939, l_shoulder_roll: 0.6332, l_elbow: 1.9824, r_shoulder_pitch: 1.651, r_shoulder_roll: -1.2508, r_elbow: 1.988, l_hip_yaw: 0.2424,
    l_hip_roll: 0.2407, l_hip_pitch: 0.4133, l_knee: 0.759, l_ankle_pitch: 0.3837, l_ankle_roll: -0.154, r_hip_yaw: 0.2339, r_hip_roll: 0.0162, r_hip_pitch: 0.3104, r_knee: 0.6224, r_ankle_pitch: 0.3489,
    r_ankle_roll: 0.0707}
- beat: 12.25
  pose: {head_pan: -0.0341, head_tilt: -0.0622, l_shoulder_pitch: -0.057, l_shoulder_roll: 0.6653, l_elbow: 1.9511, r_shoulder_pitch: 1.7696, r_shoulder_roll: -1.2314, r_elbow: 1.8894, l_hip_yaw: 0.2432,
    l_hip_roll: 0.2365, l_hip_pitch: 0.4093, l_knee: 0.7565, l_ankle_pitch: 0.3856, l_ankle_roll: -0.1529, r_hip_yaw: 0.2347, r_hip_roll: 0.0121, r_hip_pitch: 0.3088, r_knee: 0.6239, r_ankle_pitch: 0.3523,
    r_ankle_roll: 0.0716}
- beat: 12.375
  pose: {head_pan: -0.0167, head_tilt: -0.0243, l_shoulder_pitch: -0.2054, l_shoulder_roll: 0.6578, l_elbow: 1.9454, r_shoulder_pitch: 1.8054, r_shoulder_roll: -1.2352, r_elbow: 1.8055, l_hip_yaw: 0.2412,
    l_hip_roll: 0.2258, l_hip_pitch: 0.421, l_knee: 0.7511, l_ankle_pitch: 0.3795, l_ankle_roll: -0.1488, r_hip_yaw: 0.2303, r_hip_roll: 0.0023, r_hip_pitch: 0.3204, r_knee: 0.6212, r_ankle_pitch: 0.3491,
    r_ankle_roll: 0.075}
- beat: 12.5
  pose: {head_pan: 0.0061, head_tilt: 0.0046, l_shoulder_pitch: -0.3398, l_shoulder_roll: 0.5932, l_elbow: 1.9429, r_shoulder_pitch: 1.7335, r_shoulder_roll: -1.2996, r_elbow: 1.8161, l_hip_yaw: 0.2385,
    l_hip_roll: 0.2045, l_hip_pitch: 0.4459, l_knee: 0.7399, l_ankle_pitch: 0.3652, l_ankle_roll: -0.1405, r_hip_yaw: 0.2229, r_hip_roll: -0.0173, r_hip_pitch: 0.3459, r_knee: 0.6162, r_ankle_pitch: 0.3401,
    r_ankle_roll: 0.0819}
- beat: 12.625
  pose: {head_pan: 0.0203, head_tilt: 0.025, l_shoulder_pitch: -0.4268, l_shoulder_roll: 0.4964, l_elbow: 1.9399, r_shoulder_pitch: 1.5972, r_shoulder_roll: -1.377, r_elbow: 1.9256, l_hip_yaw: 0.2316, l_hip_roll: 0.1817,
    l_hip_pitch: 0.4775, l_knee: 0.7262, l_ankle_pitch: 0.3459, l_ankle_roll: -0.1316, r_hip_yaw: 0.2104, r_hip_roll: -0.038, r_hip_pitch: 0.3774, r_knee: 0.6101, r_ankle_pitch: 0.3284, r_ankle_roll: 0.0892}
- beat: 12.75
  pose: {head_pan: 0.0134, head_tilt: 0.0315, l_shoulder_pitch: -0.4447, l_shoulder_roll: 0.4179, l_elbow: 1.9388, r_shoulder_pitch: 1.4477, r_shoulder_roll: -1.3936, r_elbow: 2.0639, l_hip_yaw: 0.2167,
    l_hip_roll: 0.1687, l_hip_pitch: 0.5122, l_knee: 0.7147, l_ankle_pitch: 0.3243, l_ankle_roll: -0.1262, r_hip_yaw: 0.1903, r_hip_roll: -0.0486, r_hip_pitch: 0.4074, r_knee: 0.6028, r_ankle_pitch: 0.3157,
    r_ankle_roll: 0.0927}
- beat: 12.875
  pose: {head_pan: -0.0114, head_tilt: 0.0234, l_shoulder_pitch: -0.4014, l_shoulder_roll: 0.3867, l_elbow: 1.9376, r_shoulder_pitch: 1.2975, r_shoulder_roll: -1.3467, r_elbow: 2.1749, l_hip_yaw: 0.1925,
    l_hip_roll: 0.1713, l_hip_pitch: 0.5499, l_knee: 0.7068, l_ankle_pitch: 0.3013, l_ankle_roll: -0.1264, r_hip_yaw: 0.1615, r_hip_roll: -0.0436, r_hip_pitch: 0.4337, r_knee: 0.5937, r_ankle_pitch: 0.3025,
    r_ankle_roll: 0.0907}
- beat: 13
  pose: {head_pan: -0.0403, head_tilt: 0.0087, l_shoulder_pitch: -0.3098, l_shoulder_roll: 0.4112, l_elbow: 1.9351, r_shoulder_pitch: 1.155, r_shoulder_roll: -1.2712, r_elbow: 2.2025, l_hip_yaw: 0.1572,
    l_hip_roll: 0.1898, l_hip_pitch: 0.5897, l_knee: 0.702, l_ankle_pitch: 0.2772, l_ankle_roll: -0.1324, r_hip_yaw: 0.1221, r_hip_roll: -0.0229, r_hip_pitch: 0.4548, r_knee: 0.5836, r_ankle_pitch: 0.2907,
    r_ankle_roll: 0.0831}
- beat: 13.125
  pose: {head_pan: -0.0577, head_tilt: -0.0011, l_shoulder_pitch: -0.1815, l_shoulder_roll: 0.4721, l_elbow: 1.9289, r_shoulder_pitch: 1.0544, r_shoulder_roll: -1.2187, r_elbow: 2.1201, l_hip_yaw: 0.1127,
    l_hip_roll: 0.2217, l_hip_pitch: 0.6262, l_knee: 0.7, l_ankle_pitch: 0.2545, l_ankle_roll: -0.1433, r_hip_yaw: 0.0744, r_hip_roll: 0.0103, r_hip_pitch: 0.4672, r_knee: 0.5742, r_ankle_pitch: 0.2832,
    r_ankle_roll: 0.0714}
- beat: 13.25
  pose: {head_pan: -0.0634, head_tilt: -0.0054, l_shoulder_pitch: -0.0379, l_shoulder_roll: 0.5304, l_elbow: 1.9233, r_shoulder_pitch: 1.0293, r_shoulder_roll: -1.2308, r_elbow: 1.9844, l_hip_yaw: 0.0693,
    l_hip_roll: 0.2625, l_hip_pitch: 0.6575, l_knee: 0.702, l_ankle_pitch: 0.237, l_ankle_roll: -0.1576, r_hip_yaw: 0.0282, r_hip_roll: 0.051, r_hip_pitch: 0.4716, r_knee: 0.5647, r_ankle_pitch: 0.2791,
    r_ankle_roll: 0.0577}
- beat: 13.375
  pose: {head_pan: -0.0631, head_tilt: -0.0104, l_shoulder_pitch: 0.0977, l_shoulder_roll: 0.567, l_elbow: 1.9288, r_shoulder_pitch: 1.0273, r_shoulder_roll: -1.2894, r_elbow: 1.8413, l_hip_yaw: 0.037,
    l_hip_roll: 0.3064, l_hip_pitch: 0.6895, l_knee: 0.7056, l_ankle_pitch: 0.2225, l_ankle_roll: -0.1732, r_hip_yaw: -0.0074, r_hip_roll: 0.0937, r_hip_pitch: 0.4776, r_knee: 0.5532, r_ankle_pitch: 0.273,
    r_ankle_roll: 0.0439}
- beat: 13.5
  pose: {head_pan: -0.054, head_tilt: -0.0145, l_shoulder_pitch: 0.1831, l_shoulder_roll: 0.5778, l_elbow: 1.9481, r_shoulder_pitch: 0.9644, r_shoulder_roll: -1.3174, r_elbow: 1.7283, l_hip_yaw: 0.0226,
    l_hip_roll: 0.3418, l_hip_pitch: 0.7271, l_knee: 0.7043, l_ankle_pitch: 0.2056, l_ankle_roll: -0.1859, r_hip_yaw: -0.0271, r_hip_roll: 0.1281, r_hip_pitch: 0.4961, r_knee: 0.5401, r_ankle_pitch: 0.2605,
    r_ankle_roll: 0.0332}
- beat: 13.625
  pose: {head_pan: -0.0317, head_tilt: -0.013, l_shoulder_pitch: 0.1595, l_shoulder_roll: 0.5639, l_elbow: 1.9691, r_shoulder_pitch: 0.835, r_shoulder_roll: -1.2459, r_elbow: 1.7099, l_hip_yaw: 0.0273,
    l_hip_roll: 0.3573, l_hip_pitch: 0.7656, l_knee: 0.6948, l_ankle_pitch: 0.1861, l_ankle_roll: -0.1918, r_hip_yaw: -0.0288, r_hip_roll: 0.1442, r_hip_pitch: 0.5279, r_knee: 0.5282, r_ankle_pitch: 0.2432,
    r_ankle_roll: 0.0282}
- beat: 13.75
  pose: {head_pan: -0.006, head_tilt: -0.0082, l_shoulder_pitch: 0.0497, l_shoulder_roll: 0.53, l_elbow: 1.9773, r_shoulder_pitch: 0.6869, r_shoulder_roll: -1.1139, r_elbow: 1.7937, l_hip_yaw: 0.0396, l_hip_roll: 0.3559,
    l_hip_pitch: 0.7984, l_knee: 0.6794, l_ankle_pitch: 0.1673, l_ankle_roll: -0.1919, r_hip_yaw: -0.0226, r_hip_roll: 0.1447, r_hip_pitch: 0.5636, r_knee: 0.5196, r_ankle_pitch: 0.2269, r_ankle_roll: 0.0278}
- beat: 13.875
  pose: {head_pan: 0.0134, head_tilt: -0.0011, l_shoulder_pitch: -0.0892, l_shoulder_roll: 0.4762, l_elbow: 1.9691, r_shoulder_pitch: 0.5363, r_shoulder_roll: -0.9653, r_elbow: 1.9229, l_hip_yaw: 0.0515,
    l_hip_roll: 0.344, l_hip_pitch: 0.825, l_knee: 0.6606, l_ankle_pitch: 0.1497, l_ankle_roll: -0.1884, r_hip_yaw: -0.0162, r_hip_roll: 0.1353, r_hip_pitch: 0.5984, r_knee: 0.5142, r_ankle_pitch: 0.2139,
    r_ankle_roll: 0.0304}
- beat: 14
  pose: {head_pan: 0.0238, head_tilt: 0.0068, l_shoulder_pitch: -0.2111, l_shoulder_roll: 0.4085, l_elbow: 1.948, r_shoulder_pitch: 0.3881, r_shoulder_roll: -0.8188, r_elbow: 2.0291, l_hip_yaw: 0.057, l_hip_roll: 0.3253,
    l_hip_pitch: 0.8451, l_knee: 0.6381, l_ankle_pitch: 0.132, l_ankle_roll: -0.1823, r_hip_yaw: -0.0152, r_hip_roll: 0.1196, r_hip_pitch: 0.6311, r_knee: 0.5137, r_ankle_pitch: 0.2056, r_ankle_roll: 0.0352}
- beat: 14.125
  pose: {head_pan: 0.0271, head_tilt: 0.0157, l_shoulder_pitch: -0.2656, l_shoulder_roll: 0.3551, l_elbow: 1.924, r_shoulder_pitch: 0.2588, r_shoulder_roll: -0.7055, r_elbow: 2.0334, l_hip_yaw: 0.0421,
    l_hip_roll: 0.3023, l_hip_pitch: 0.8591, l_knee: 0.603, l_ankle_pitch: 0.1051, l_ankle_roll: -0.1742, r_hip_yaw: -0.0341, r_hip_roll: 0.0995, r_hip_pitch: 0.6657, r_knee: 0.5256, r_ankle_pitch: 0.206,
    r_ankle_roll: 0.0419}
- beat: 14.25
  pose: {head_pan: 0.0239, head_tilt: 0.0304, l_shoulder_pitch: -0.2403, l_shoulder_roll: 0.3418, l_elbow: 1.9094, r_shoulder_pitch: 0.1654, r_shoulder_roll: -0.683, r_elbow: 1.9382, l_hip_yaw: 0.0015,
    l_hip_roll: 0.2817, l_hip_pitch: 0.8719, l_knee: 0.5521, l_ankle_pitch: 0.0641, l_ankle_roll: -0.1666, r_hip_yaw: -0.079, r_hip_roll: 0.0811, r_hip_pitch: 0.7079, r_knee: 0.5548, r_ankle_pitch: 0.2164,
    r_ankle_roll: 0.0491}
- beat: 14.375
  pose: {head_pan: 0.0136, head_tilt: 0.054, l_shoulder_pitch: -0.1729, l_shoulder_roll: 0.361, l_elbow: 1.9067, r_shoulder_pitch: 0.0808, r_shoulder_roll: -0.763, r_elbow: 1.8026, l_hip_yaw: -0.0539, l_hip_roll: 0.2677,
    l_hip_pitch: 0.888, l_knee: 0.4946, l_ankle_pitch: 0.0153, l_ankle_roll: -0.1612, r_hip_yaw: -0.1398, r_hip_roll: 0.0681, r_hip_pitch: 0.7584, r_knee: 0.5987, r_ankle_pitch: 0.2346, r_ankle_roll: 0.0557}
- beat: 14.5
  pose: {head_pan: -0.0014, head_tilt: 0.0809, l_shoulder_pitch: -0.121, l_shoulder_roll: 0.3839, l_elbow: 1.9121, r_shoulder_pitch: -0.0324, r_shoulder_roll: -0.8865, r_elbow: 1.6857, l_hip_yaw: -0.1045,
    l_hip_roll: 0.2598, l_hip_pitch: 0.9104, l_knee: 0.443, l_ankle_pitch: -0.0308, l_ankle_roll: -0.158, r_hip_yaw: -0.1968, r_hip_roll: 0.0603, r_hip_pitch: 0.8153, r_knee: 0.6472, r_ankle_pitch: 0.2537,
    r_ankle_roll: 0.0613}
- beat: 14.625
  pose: {head_pan: -0.0115, head_tilt: 0.1007, l_shoulder_pitch: -0.12, l_shoulder_roll: 0.3867, l_elbow: 1.9169, r_shoulder_pitch: -0.1431, r_shoulder_roll: -0.9657, r_elbow: 1.6592, l_hip_yaw: -0.1349,
    l_hip_roll: 0.2559, l_hip_pitch: 0.9427, l_knee: 0.4027, l_ankle_pitch: -0.0695, l_ankle_roll: -0.1571, r_hip_yaw: -0.235, r_hip_roll: 0.0572, r_hip_pitch: 0.8792, r_knee: 0.6907, r_ankle_pitch: 0.2662,
    r_ankle_roll: 0.0649}
- beat: 14.75
  pose: {head_pan: -0.0069, head_tilt: 0.1146, l_shoulder_pitch: -0.1395, l_shoulder_roll: 0.3795, l_elbow: 1.9092, r_shoulder_pitch: -0.1745, r_shoulder_roll: -0.9626, r_elbow: 1.7352, l_hip_yaw: -0.1554,
    l_hip_roll: 0.2554, l_hip_pitch: 0.9823, l_knee: 0.3678, l_ankle_pitch: -0.1058, l_ankle_roll: -0.1591, r_hip_yaw: -0.2645, r_hip_roll: 0.0579, r_hip_pitch: 0.9514, r_knee: 0.7366, r_ankle_pitch: 0.2768,
    r_ankle_roll: 0.066}
- beat: 14.875
  pose: {head_pan: 0.0099, head_tilt: 0.123, l_shoulder_pitch: -0.1464, l_shoulder_roll: 0.372, l_elbow: 1.8878, r_shoulder_pitch: -0.102, r_shoulder_roll: -0.902, r_elbow: 1.8621, l_hip_yaw: -0.1794, l_hip_roll: 0.2577,
    l_hip_pitch: 1.0228, l_knee: 0.3366, l_ankle_pitch: -0.1409, l_ankle_roll: -0.1634, r_hip_yaw: -0.2979, r_hip_roll: 0.0604, r_hip_pitch: 1.0269, r_knee: 0.7928, r_ankle_pitch: 0.2923, r_ankle_roll: 0.0659}
- beat: 15
  pose: {head_pan: 0.0285, head_tilt: 0.1218, l_shoulder_pitch: -0.1267, l_shoulder_roll: 0.3578, l_elbow: 1.8585, r_shoulder_pitch: 0.0323, r_shoulder_roll: -0.8171, r_elbow: 1.9693, l_hip_yaw: -0.2105,
    l_hip_roll: 0.2596, l_hip_pitch: 1.0575, l_knee: 0.3116, l_ankle_pitch: -0.1717, l_ankle_roll: -0.1683, r_hip_yaw: -0.3375, r_hip_roll: 0.061, r_hip_pitch: 1.096, r_knee: 0.8556, r_ankle_pitch: 0.3134,
    r_ankle_roll: 0.0665}
- beat: 15.125
  pose: {head_pan: 0.0344, head_tilt: 0.1073, l_shoulder_pitch: -0.0821, l_shoulder_roll: 0.3294, l_elbow: 1.8245, r_shoulder_pitch: 0.1819, r_shoulder_roll: -0.7429, r_elbow: 1.9756, l_hip_yaw: -0.242,
    l_hip_roll: 0.2564, l_hip_pitch: 1.0792, l_knee: 0.2958, l_ankle_pitch: -0.1934, l_ankle_roll: -0.1706, r_hip_yaw: -0.375, r_hip_roll: 0.0551, r_hip_pitch: 1.1458, r_knee: 0.9104, r_ankle_pitch: 0.3337,
    r_ankle_roll: 0.0696}
- beat: 15.25
  pose: {head_pan: 0.02, head_tilt: 0.0797, l_shoulder_pitch: -0.0275, l_shoulder_roll: 0.3034, l_elbow: 1.7908, r_shoulder_pitch: 0.3329, r_shoulder_roll: -0.7213, r_elbow: 1.882, l_hip_yaw: -0.2636, l_hip_roll: 0.2455,
    l_hip_pitch: 1.0861, l_knee: 0.2891, l_ankle_pitch: -0.2045, l_ankle_roll: -0.1682, r_hip_yaw: -0.3987, r_hip_roll: 0.0419, r_hip_pitch: 1.171, r_knee: 0.9433, r_ankle_pitch: 0.3453, r_ankle_roll: 0.0752}
- beat: 15.375
  pose: {head_pan: -0.0087, head_tilt: 0.0448, l_shoulder_pitch: 0.0224, l_shoulder_roll: 0.3035, l_elbow: 1.7669, r_shoulder_pitch: 0.4835, r_shoulder_roll: -0.7439, r_elbow: 1.7426, l_hip_yaw: -0.2685,
    l_hip_roll: 0.2299, l_hip_pitch: 1.0823, l_knee: 0.2893, l_ankle_pitch: -0.2065, l_ankle_roll: -0.1625, r_hip_yaw: -0.4026, r_hip_roll: 0.0255, r_hip_pitch: 1.1753, r_knee: 0.9509, r_ankle_pitch: 0.3449,
    r_ankle_roll: 0.0811}
- beat: 15.5
  pose: {head_pan: -0.034, head_tilt: 0.0181, l_shoulder_pitch: 0.0541, l_shoulder_roll: 0.3309, l_elbow: 1.7513, r_shoulder_pitch: 0.629, r_shoulder_roll: -0.741, r_elbow: 1.6031, l_hip_yaw: -0.256, l_hip_roll: 0.2157,
    l_hip_pitch: 1.074, l_knee: 0.2935, l_ankle_pitch: -0.2021, l_ankle_roll: -0.1568, r_hip_yaw: -0.3869, r_hip_roll: 0.0125, r_hip_pitch: 1.1663, r_knee: 0.9374, r_ankle_pitch: 0.3344, r_ankle_roll: 0.0843}
- beat: 15.625
  pose: {head_pan: -0.0396, head_tilt: 0.0102, l_shoulder_pitch: 0.0683, l_shoulder_roll: 0.3543, l_elbow: 1.7167, r_shoulder_pitch: 0.7378, r_shoulder_roll: -0.654, r_elbow: 1.5153, l_hip_yaw: -0.231,
    l_hip_roll: 0.2018, l_hip_pitch: 1.0605, l_knee: 0.3015, l_ankle_pitch: -0.1913, l_ankle_roll: -0.1516, r_hip_yaw: -0.3575, r_hip_roll: 0.0011, r_hip_pitch: 1.146, r_knee: 0.91, r_ankle_pitch: 0.3187,
    r_ankle_roll: 0.0852}
- beat: 15.75
  pose: {head_pan: -0.0266, head_tilt: 0.0094, l_shoulder_pitch: 0.0838, l_shoulder_roll: 0.3568, l_elbow: 1.6521, r_shoulder_pitch: 0.7568, r_shoulder_roll: -0.5195, r_elbow: 1.5217, l_hip_yaw: -0.2018,
    l_hip_roll: 0.1822, l_hip_pitch: 1.0368, l_knee: 0.3149, l_ankle_pitch: -0.1719, l_ankle_roll: -0.1443, r_hip_yaw: -0.3222, r_hip_roll: -0.0161, r_hip_pitch: 1.1119, r_knee: 0.8754, r_ankle_pitch: 0.3032,
    r_ankle_roll: 0.0874}
- beat: 15.875
  pose: {head_pan: -0.0076, head_tilt: 0.008, l_shoulder_pitch: 0.103, l_shoulder_roll: 0.3502, l_elbow: 1.5878, r_shoulder_pitch: 0.6832, r_shoulder_roll: -0.3807, r_elbow: 1.5946, l_hip_yaw: -0.1678,
    l_hip_roll: 0.1605, l_hip_pitch: 1.0044, l_knee: 0.335, l_ankle_pitch: -0.1439, l_ankle_roll: -0.1361, r_hip_yaw: -0.2808, r_hip_roll: -0.0358, r_hip_pitch: 1.0636, r_knee: 0.8327, r_ankle_pitch: 0.2874,
    r_ankle_roll: 0.0903}
- beat: 16
  pose: {head_pan: 0.0027, head_tilt: 0.0052, l_shoulder_pitch: 0.1132, l_shoulder_roll: 0.3479, l_elbow: 1.5602, r_shoulder_pitch: 0.5892, r_shoulder_roll: -0.2746, r_elbow: 1.6603, l_hip_yaw: -0.1318,
    l_hip_roll: 0.1451, l_hip_pitch: 0.975, l_knee: 0.3568, l_ankle_pitch: -0.1153, l_ankle_roll: -0.1298, r_hip_yaw: -0.2381, r_hip_roll: -0.0493, r_hip_pitch: 1.0151, r_knee: 0.7883, r_ankle_pitch: 0.2709,
    r_ankle_roll: 0.0917}
