# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_013_016
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 13-16, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.011, head_tilt: -0.1316, l_shoulder_pitch: -0.0702, l_shoulder_roll: 0.1491, l_elbow: 0.3589, r_shoulder_pitch: 0.0154, r_shoulder_roll: -0.1386, r_elbow: 0.2993, l_hip_yaw: -0.1063,
    l_hip_roll: -0.0672, l_hip_pitch: 0.2246, l_knee: 0.6818, l_ankle_pitch: 0.4319, l_ankle_roll: 0.0467, r_hip_yaw: -0.1082, r_hip_roll: 0.0047, r_hip_pitch: 0.3118, r_knee: 0.7394, r_ankle_pitch: 0.4023,
    r_ankle_roll: -0.0253}
- beat: 0.125
  pose: {head_pan: 0.0111, head_tilt: -0.1313, l_shoulder_pitch: -0.0701, l_shoulder_roll: 0.1495, l_elbow: 0.3599, r_shoulder_pitch: 0.0144, r_shoulder_roll: -0.1393, r_elbow: 0.2969, l_hip_yaw: -0.1047,
    l_hip_roll: -0.0668, l_hip_pitch: 0.2239, l_knee: 0.6821, l_ankle_pitch: 0.4325, l_ankle_roll: 0.0465, r_hip_yaw: -0.1065, r_hip_roll: 0.0052, r_hip_pitch: 0.3115, r_knee: 0.7393, r_ankle_pitch: 0.4022,
    r_ankle_roll: -0.0254}
- beat: 0.25
  pose: {head_pan: 0.0109, head_tilt: -0.1312, l_shoulder_pitch: -0.0686, l_shoulder_roll: 0.1501, l_elbow: 0.3611, r_shoulder_pitch: 0.0118, r_shoulder_roll: -0.1407, r_elbow: 0.2923, l_hip_yaw: -0.1018,
    l_hip_roll: -0.0658, l_hip_pitch: 0.2223, l_knee: 0.6828, l_ankle_pitch: 0.4339, l_ankle_roll: 0.0463, r_hip_yaw: -0.1037, r_hip_roll: 0.0063, r_hip_pitch: 0.3105, r_knee: 0.7391, r_ankle_pitch: 0.402,
    r_ankle_roll: -0.0258}
- beat: 0.375
  pose: {head_pan: 0.0102, head_tilt: -0.1316, l_shoulder_pitch: -0.0632, l_shoulder_roll: 0.149, l_elbow: 0.3631, r_shoulder_pitch: 0.0068, r_shoulder_roll: -0.1437, r_elbow: 0.284, l_hip_yaw: -0.0956,
    l_hip_roll: -0.0637, l_hip_pitch: 0.2188, l_knee: 0.6846, l_ankle_pitch: 0.437, l_ankle_roll: 0.0458, r_hip_yaw: -0.0977, r_hip_roll: 0.0086, r_hip_pitch: 0.3081, r_knee: 0.7387, r_ankle_pitch: 0.4018,
    r_ankle_roll: -0.0266}
- beat: 0.5
  pose: {head_pan: 0.0101, head_tilt: -0.1304, l_shoulder_pitch: -0.0533, l_shoulder_roll: 0.144, l_elbow: 0.3663, r_shoulder_pitch: 0.0049, r_shoulder_roll: -0.1476, r_elbow: 0.2721, l_hip_yaw: -0.0845,
    l_hip_roll: -0.0617, l_hip_pitch: 0.2147, l_knee: 0.686, l_ankle_pitch: 0.4404, l_ankle_roll: 0.0453, r_hip_yaw: -0.0868, r_hip_roll: 0.0111, r_hip_pitch: 0.3072, r_knee: 0.7385, r_ankle_pitch: 0.4005,
    r_ankle_roll: -0.0274}
- beat: 0.625
  pose: {head_pan: 0.0116, head_tilt: -0.1279, l_shoulder_pitch: -0.0428, l_shoulder_roll: 0.1398, l_elbow: 0.3644, r_shoulder_pitch: 0.007, r_shoulder_roll: -0.1506, r_elbow: 0.2551, l_hip_yaw: -0.0759,
    l_hip_roll: -0.0617, l_hip_pitch: 0.2121, l_knee: 0.6856, l_ankle_pitch: 0.4419, l_ankle_roll: 0.0455, r_hip_yaw: -0.0782, r_hip_roll: 0.0113, r_hip_pitch: 0.3083, r_knee: 0.7394, r_ankle_pitch: 0.3996,
    r_ankle_roll: -0.0275}
- beat: 0.75
  pose: {head_pan: 0.0125, head_tilt: -0.1273, l_shoulder_pitch: -0.0378, l_shoulder_roll: 0.1378, l_elbow: 0.3617, r_shoulder_pitch: 0.0084, r_shoulder_roll: -0.1519, r_elbow: 0.2405, l_hip_yaw: -0.0731,
    l_hip_roll: -0.0614, l_hip_pitch: 0.2109, l_knee: 0.6859, l_ankle_pitch: 0.4428, l_ankle_roll: 0.0455, r_hip_yaw: -0.0755, r_hip_roll: 0.0117, r_hip_pitch: 0.308, r_knee: 0.7396, r_ankle_pitch: 0.3994,
    r_ankle_roll: -0.0276}
- beat: 0.875
  pose: {head_pan: 0.0127, head_tilt: -0.1275, l_shoulder_pitch: -0.0365, l_shoulder_roll: 0.1369, l_elbow: 0.3612, r_shoulder_pitch: 0.0085, r_shoulder_roll: -0.1526, r_elbow: 0.2341, l_hip_yaw: -0.0726,
    l_hip_roll: -0.0605, l_hip_pitch: 0.2104, l_knee: 0.6866, l_ankle_pitch: 0.4435, l_ankle_roll: 0.0453, r_hip_yaw: -0.075, r_hip_roll: 0.0126, r_hip_pitch: 0.3071, r_knee: 0.7391, r_ankle_pitch: 0.3993,
    r_ankle_roll: -0.0279}
- beat: 1
  pose: {head_pan: 0.0127, head_tilt: -0.1277, l_shoulder_pitch: -0.0363, l_shoulder_roll: 0.1365, l_elbow: 0.3613, r_shoulder_pitch: 0.0082, r_shoulder_roll: -0.153, r_elbow: 0.2318, l_hip_yaw: -0.0724,
    l_hip_roll: -0.0598, l_hip_pitch: 0.2101, l_knee: 0.6872, l_ankle_pitch: 0.444, l_ankle_roll: 0.0451, r_hip_yaw: -0.0748, r_hip_roll: 0.0133, r_hip_pitch: 0.3065, r_knee: 0.7387, r_ankle_pitch: 0.3993,
    r_ankle_roll: -0.0281}
- beat: 1.125
  pose: {head_pan: 0.0125, head_tilt: -0.1277, l_shoulder_pitch: -0.0363, l_shoulder_roll: 0.1363, l_elbow: 0.3615, r_shoulder_pitch: 0.0079, r_shoulder_roll: -0.1537, r_elbow: 0.2313, l_hip_yaw: -0.0722,
    l_hip_roll: -0.059, l_hip_pitch: 0.2099, l_knee: 0.6878, l_ankle_pitch: 0.4445, l_ankle_roll: 0.0448, r_hip_yaw: -0.0746, r_hip_roll: 0.0141, r_hip_pitch: 0.3058, r_knee: 0.7382, r_ankle_pitch: 0.3991,
    r_ankle_roll: -0.0283}
- beat: 1.25
  pose: {head_pan: 0.0122, head_tilt: -0.1273, l_shoulder_pitch: -0.0366, l_shoulder_roll: 0.1362, l_elbow: 0.3616, r_shoulder_pitch: 0.0076, r_shoulder_roll: -0.1549, r_elbow: 0.2322, l_hip_yaw: -0.0714,
    l_hip_roll: -0.0576, l_hip_pitch: 0.2096, l_knee: 0.6889, l_ankle_pitch: 0.4454, l_ankle_roll: 0.0444, r_hip_yaw: -0.0739, r_hip_roll: 0.0156, r_hip_pitch: 0.3048, r_knee: 0.7373, r_ankle_pitch: 0.3988,
    r_ankle_roll: -0.0288}
- beat: 1.375
  pose: {head_pan: 0.0115, head_tilt: -0.1255, l_shoulder_pitch: -0.0377, l_shoulder_roll: 0.137, l_elbow: 0.3608, r_shoulder_pitch: 0.0088, r_shoulder_roll: -0.1554, r_elbow: 0.2364, l_hip_yaw: -0.0687,
    l_hip_roll: -0.0551, l_hip_pitch: 0.2094, l_knee: 0.6903, l_ankle_pitch: 0.4468, l_ankle_roll: 0.0436, r_hip_yaw: -0.0712, r_hip_roll: 0.0181, r_hip_pitch: 0.3042, r_knee: 0.7359, r_ankle_pitch: 0.3976,
    r_ankle_roll: -0.0297}
- beat: 1.5
  pose: {head_pan: 0.0105, head_tilt: -0.1229, l_shoulder_pitch: -0.0409, l_shoulder_roll: 0.1392, l_elbow: 0.3629, r_shoulder_pitch: 0.0119, r_shoulder_roll: -0.1508, r_elbow: 0.2446, l_hip_yaw: -0.0643,
    l_hip_roll: -0.0518, l_hip_pitch: 0.2095, l_knee: 0.6921, l_ankle_pitch: 0.4485, l_ankle_roll: 0.0424, r_hip_yaw: -0.0668, r_hip_roll: 0.0216, r_hip_pitch: 0.304, r_knee: 0.7339, r_ankle_pitch: 0.3958,
    r_ankle_roll: -0.031}
- beat: 1.625
  pose: {head_pan: 0.0094, head_tilt: -0.122, l_shoulder_pitch: -0.044, l_shoulder_roll: 0.1416, l_elbow: 0.3689, r_shoulder_pitch: 0.0113, r_shoulder_roll: -0.1446, r_elbow: 0.2561, l_hip_yaw: -0.0624,
    l_hip_roll: -0.0488, l_hip_pitch: 0.2094, l_knee: 0.6939, l_ankle_pitch: 0.4499, l_ankle_roll: 0.0413, r_hip_yaw: -0.0649, r_hip_roll: 0.0246, r_hip_pitch: 0.303, r_knee: 0.7322, r_ankle_pitch: 0.3947,
    r_ankle_roll: -0.0322}
- beat: 1.75
  pose: {head_pan: 0.0087, head_tilt: -0.122, l_shoulder_pitch: -0.0456, l_shoulder_roll: 0.1432, l_elbow: 0.3724, r_shoulder_pitch: 0.0088, r_shoulder_roll: -0.1404, r_elbow: 0.2651, l_hip_yaw: -0.0623,
    l_hip_roll: -0.047, l_hip_pitch: 0.2096, l_knee: 0.6951, l_ankle_pitch: 0.4507, l_ankle_roll: 0.0406, r_hip_yaw: -0.0649, r_hip_roll: 0.0264, r_hip_pitch: 0.3021, r_knee: 0.731, r_ankle_pitch: 0.3942,
    r_ankle_roll: -0.0329}
- beat: 1.875
  pose: {head_pan: 0.0084, head_tilt: -0.122, l_shoulder_pitch: -0.0464, l_shoulder_roll: 0.1441, l_elbow: 0.3733, r_shoulder_pitch: 0.0074, r_shoulder_roll: -0.1379, r_elbow: 0.2699, l_hip_yaw: -0.0624,
    l_hip_roll: -0.0461, l_hip_pitch: 0.2099, l_knee: 0.6957, l_ankle_pitch: 0.451, l_ankle_roll: 0.0402, r_hip_yaw: -0.065, r_hip_roll: 0.0274, r_hip_pitch: 0.3017, r_knee: 0.7304, r_ankle_pitch: 0.394,
    r_ankle_roll: -0.0333}
- beat: 2
  pose: {head_pan: 0.0082, head_tilt: -0.122, l_shoulder_pitch: -0.0468, l_shoulder_roll: 0.1446, l_elbow: 0.3734, r_shoulder_pitch: 0.0068, r_shoulder_roll: -0.1364, r_elbow: 0.2723, l_hip_yaw: -0.0625,
    l_hip_roll: -0.0455, l_hip_pitch: 0.2101, l_knee: 0.696, l_ankle_pitch: 0.4512, l_ankle_roll: 0.04, r_hip_yaw: -0.065, r_hip_roll: 0.0279, r_hip_pitch: 0.3015, r_knee: 0.73, r_ankle_pitch: 0.3938, r_ankle_roll: -0.0335}
- beat: 2.125
  pose: {head_pan: 0.0081, head_tilt: -0.122, l_shoulder_pitch: -0.0471, l_shoulder_roll: 0.1451, l_elbow: 0.373, r_shoulder_pitch: 0.0067, r_shoulder_roll: -0.135, r_elbow: 0.2743, l_hip_yaw: -0.0623,
    l_hip_roll: -0.0451, l_hip_pitch: 0.2103, l_knee: 0.6962, l_ankle_pitch: 0.4513, l_ankle_roll: 0.0398, r_hip_yaw: -0.0649, r_hip_roll: 0.0284, r_hip_pitch: 0.3015, r_knee: 0.7297, r_ankle_pitch: 0.3935,
    r_ankle_roll: -0.0337}
- beat: 2.25
  pose: {head_pan: 0.008, head_tilt: -0.1221, l_shoulder_pitch: -0.0476, l_shoulder_roll: 0.1462, l_elbow: 0.3719, r_shoulder_pitch: 0.0068, r_shoulder_roll: -0.1331, r_elbow: 0.2771, l_hip_yaw: -0.0618,
    l_hip_roll: -0.0443, l_hip_pitch: 0.2106, l_knee: 0.6966, l_ankle_pitch: 0.4515, l_ankle_roll: 0.0395, r_hip_yaw: -0.0643, r_hip_roll: 0.0291, r_hip_pitch: 0.3016, r_knee: 0.7292, r_ankle_pitch: 0.3931,
    r_ankle_roll: -0.034}
- beat: 2.375
  pose: {head_pan: 0.0079, head_tilt: -0.1224, l_shoulder_pitch: -0.0476, l_shoulder_roll: 0.1483, l_elbow: 0.3692, r_shoulder_pitch: 0.0077, r_shoulder_roll: -0.1316, r_elbow: 0.2806, l_hip_yaw: -0.0604,
    l_hip_roll: -0.0434, l_hip_pitch: 0.2107, l_knee: 0.697, l_ankle_pitch: 0.4519, l_ankle_roll: 0.0391, r_hip_yaw: -0.0629, r_hip_roll: 0.0301, r_hip_pitch: 0.3018, r_knee: 0.7286, r_ankle_pitch: 0.3925,
    r_ankle_roll: -0.0344}
- beat: 2.5
  pose: {head_pan: 0.0076, head_tilt: -0.1236, l_shoulder_pitch: -0.0451, l_shoulder_roll: 0.1528, l_elbow: 0.3611, r_shoulder_pitch: 0.0069, r_shoulder_roll: -0.1317, r_elbow: 0.2839, l_hip_yaw: -0.0593,
    l_hip_roll: -0.0426, l_hip_pitch: 0.2099, l_knee: 0.6975, l_ankle_pitch: 0.4526, l_ankle_roll: 0.0387, r_hip_yaw: -0.0619, r_hip_roll: 0.0309, r_hip_pitch: 0.301, r_knee: 0.7285, r_ankle_pitch: 0.3925,
    r_ankle_roll: -0.0348}
- beat: 2.625
  pose: {head_pan: 0.0072, head_tilt: -0.1257, l_shoulder_pitch: -0.0436, l_shoulder_roll: 0.1576, l_elbow: 0.351, r_shoulder_pitch: 0.0026, r_shoulder_roll: -0.1323, r_elbow: 0.2837, l_hip_yaw: -0.0597,
    l_hip_roll: -0.0421, l_hip_pitch: 0.2079, l_knee: 0.6983, l_ankle_pitch: 0.4539, l_ankle_roll: 0.0385, r_hip_yaw: -0.0624, r_hip_roll: 0.0314, r_hip_pitch: 0.2986, r_knee: 0.7287, r_ankle_pitch: 0.3936,
    r_ankle_roll: -0.0351}
- beat: 2.75
  pose: {head_pan: 0.0071, head_tilt: -0.128, l_shoulder_pitch: -0.0491, l_shoulder_roll: 0.1602, l_elbow: 0.3554, r_shoulder_pitch: -0.0038, r_shoulder_roll: -0.1345, r_elbow: 0.2849, l_hip_yaw: -0.06,
    l_hip_roll: -0.0425, l_hip_pitch: 0.2055, l_knee: 0.6985, l_ankle_pitch: 0.4549, l_ankle_roll: 0.0386, r_hip_yaw: -0.0628, r_hip_roll: 0.031, r_hip_pitch: 0.2965, r_knee: 0.7296, r_ankle_pitch: 0.3951,
    r_ankle_roll: -0.0349}
- beat: 2.875
  pose: {head_pan: 0.0073, head_tilt: -0.1298, l_shoulder_pitch: -0.0552, l_shoulder_roll: 0.1613, l_elbow: 0.3651, r_shoulder_pitch: -0.0089, r_shoulder_roll: -0.1368, r_elbow: 0.2867, l_hip_yaw: -0.0603,
    l_hip_roll: -0.0434, l_hip_pitch: 0.2038, l_knee: 0.6982, l_ankle_pitch: 0.4554, l_ankle_roll: 0.0389, r_hip_yaw: -0.0631, r_hip_roll: 0.0301, r_hip_pitch: 0.2952, r_knee: 0.7306, r_ankle_pitch: 0.3964,
    r_ankle_roll: -0.0346}
- beat: 3
  pose: {head_pan: 0.0074, head_tilt: -0.1311, l_shoulder_pitch: -0.0591, l_shoulder_roll: 0.1619, l_elbow: 0.3722, r_shoulder_pitch: -0.0121, r_shoulder_roll: -0.1383, r_elbow: 0.2876, l_hip_yaw: -0.0606,
    l_hip_roll: -0.0441, l_hip_pitch: 0.2027, l_knee: 0.6979, l_ankle_pitch: 0.4556, l_ankle_roll: 0.0392, r_hip_yaw: -0.0635, r_hip_roll: 0.0294, r_hip_pitch: 0.2945, r_knee: 0.7313, r_ankle_pitch: 0.3972,
    r_ankle_roll: -0.0344}
- beat: 3.125
  pose: {head_pan: 0.0074, head_tilt: -0.1327, l_shoulder_pitch: -0.0621, l_shoulder_roll: 0.1623, l_elbow: 0.379, r_shoulder_pitch: -0.015, r_shoulder_roll: -0.1396, r_elbow: 0.2873, l_hip_yaw: -0.0614,
    l_hip_roll: -0.0449, l_hip_pitch: 0.2016, l_knee: 0.6977, l_ankle_pitch: 0.4558, l_ankle_roll: 0.0395, r_hip_yaw: -0.0643, r_hip_roll: 0.0286, r_hip_pitch: 0.2936, r_knee: 0.7321, r_ankle_pitch: 0.3982,
    r_ankle_roll: -0.034}
- beat: 3.25
  pose: {head_pan: 0.0073, head_tilt: -0.1359, l_shoulder_pitch: -0.0653, l_shoulder_roll: 0.1627, l_elbow: 0.3885, r_shoulder_pitch: -0.0192, r_shoulder_roll: -0.1415, r_elbow: 0.2847, l_hip_yaw: -0.0636,
    l_hip_roll: -0.0464, l_hip_pitch: 0.1999, l_knee: 0.6974, l_ankle_pitch: 0.456, l_ankle_roll: 0.04, r_hip_yaw: -0.0667, r_hip_roll: 0.0271, r_hip_pitch: 0.2918, r_knee: 0.7333, r_ankle_pitch: 0.4, r_ankle_roll: -0.0335}
- beat: 3.375
  pose: {head_pan: 0.0063, head_tilt: -0.1425, l_shoulder_pitch: -0.0638, l_shoulder_roll: 0.1626, l_elbow: 0.3955, r_shoulder_pitch: -0.0234, r_shoulder_roll: -0.1433, r_elbow: 0.2747, l_hip_yaw: -0.0702,
    l_hip_roll: -0.0485, l_hip_pitch: 0.1975, l_knee: 0.6975, l_ankle_pitch: 0.456, l_ankle_roll: 0.0408, r_hip_yaw: -0.0734, r_hip_roll: 0.0248, r_hip_pitch: 0.2878, r_knee: 0.735, r_ankle_pitch: 0.4033,
    r_ankle_roll: -0.0326}
- beat: 3.5
  pose: {head_pan: 0.0036, head_tilt: -0.1518, l_shoulder_pitch: -0.0523, l_shoulder_roll: 0.1614, l_elbow: 0.3922, r_shoulder_pitch: -0.0241, r_shoulder_roll: -0.1451, r_elbow: 0.2608, l_hip_yaw: -0.0828,
    l_hip_roll: -0.0506, l_hip_pitch: 0.1971, l_knee: 0.6983, l_ankle_pitch: 0.4549, l_ankle_roll: 0.0415, r_hip_yaw: -0.0862, r_hip_roll: 0.0223, r_hip_pitch: 0.2828, r_knee: 0.7358, r_ankle_pitch: 0.4068,
    r_ankle_roll: -0.0315}
- beat: 3.625
  pose: {head_pan: 0.0008, head_tilt: -0.1574, l_shoulder_pitch: -0.0394, l_shoulder_roll: 0.1601, l_elbow: 0.3834, r_shoulder_pitch: -0.0204, r_shoulder_roll: -0.1474, r_elbow: 0.2555, l_hip_yaw: -0.0957,
    l_hip_roll: -0.0532, l_hip_pitch: 0.1992, l_knee: 0.6982, l_ankle_pitch: 0.4522, l_ankle_roll: 0.0423, r_hip_yaw: -0.0991, r_hip_roll: 0.0193, r_hip_pitch: 0.2805, r_knee: 0.7363, r_ankle_pitch: 0.4091,
    r_ankle_roll: -0.0302}
- beat: 3.75
  pose: {head_pan: -0.0005, head_tilt: -0.1588, l_shoulder_pitch: -0.034, l_shoulder_roll: 0.1605, l_elbow: 0.3766, r_shoulder_pitch: -0.0171, r_shoulder_roll: -0.1487, r_elbow: 0.2571, l_hip_yaw: -0.1041,
    l_hip_roll: -0.0561, l_hip_pitch: 0.2013, l_knee: 0.6969, l_ankle_pitch: 0.4495, l_ankle_roll: 0.0432, r_hip_yaw: -0.1074, r_hip_roll: 0.0161, r_hip_pitch: 0.2806, r_knee: 0.7373, r_ankle_pitch: 0.4106,
    r_ankle_roll: -0.029}
- beat: 3.875
  pose: {head_pan: -0.0008, head_tilt: -0.1588, l_shoulder_pitch: -0.0333, l_shoulder_roll: 0.1612, l_elbow: 0.3738, r_shoulder_pitch: -0.0154, r_shoulder_roll: -0.1494, r_elbow: 0.2592, l_hip_yaw: -0.1088,
    l_hip_roll: -0.0583, l_hip_pitch: 0.2027, l_knee: 0.6956, l_ankle_pitch: 0.4476, l_ankle_roll: 0.0439, r_hip_yaw: -0.1121, r_hip_roll: 0.0136, r_hip_pitch: 0.2814, r_knee: 0.7382, r_ankle_pitch: 0.4115,
    r_ankle_roll: -0.0281}
- beat: 4
  pose: {head_pan: -0.0009, head_tilt: -0.1586, l_shoulder_pitch: -0.0337, l_shoulder_roll: 0.1615, l_elbow: 0.373, r_shoulder_pitch: -0.0146, r_shoulder_roll: -0.1497, r_elbow: 0.2606, l_hip_yaw: -0.1115,
    l_hip_roll: -0.0598, l_hip_pitch: 0.2036, l_knee: 0.6947, l_ankle_pitch: 0.4463, l_ankle_roll: 0.0444, r_hip_yaw: -0.1147, r_hip_roll: 0.012, r_hip_pitch: 0.2821, r_knee: 0.7389, r_ankle_pitch: 0.412,
    r_ankle_roll: -0.0275}
- beat: 4.125
  pose: {head_pan: -0.001, head_tilt: -0.1581, l_shoulder_pitch: -0.0351, l_shoulder_roll: 0.1615, l_elbow: 0.3731, r_shoulder_pitch: -0.0139, r_shoulder_roll: -0.1501, r_elbow: 0.2622, l_hip_yaw: -0.1142,
    l_hip_roll: -0.0615, l_hip_pitch: 0.2045, l_knee: 0.6936, l_ankle_pitch: 0.445, l_ankle_roll: 0.0449, r_hip_yaw: -0.1174, r_hip_roll: 0.0102, r_hip_pitch: 0.2829, r_knee: 0.7396, r_ankle_pitch: 0.4126,
    r_ankle_roll: -0.0268}
- beat: 4.25
  pose: {head_pan: -0.0011, head_tilt: -0.1571, l_shoulder_pitch: -0.0381, l_shoulder_roll: 0.1608, l_elbow: 0.3742, r_shoulder_pitch: -0.0129, r_shoulder_roll: -0.1507, r_elbow: 0.2654, l_hip_yaw: -0.1187,
    l_hip_roll: -0.0643, l_hip_pitch: 0.206, l_knee: 0.6918, l_ankle_pitch: 0.4427, l_ankle_roll: 0.0458, r_hip_yaw: -0.1217, r_hip_roll: 0.0071, r_hip_pitch: 0.2844, r_knee: 0.7409, r_ankle_pitch: 0.4136,
    r_ankle_roll: -0.0257}
- beat: 4.375
  pose: {head_pan: -0.0014, head_tilt: -0.1549, l_shoulder_pitch: -0.0428, l_shoulder_roll: 0.1575, l_elbow: 0.3745, r_shoulder_pitch: -0.0116, r_shoulder_roll: -0.1515, r_elbow: 0.2724, l_hip_yaw: -0.1247,
    l_hip_roll: -0.0686, l_hip_pitch: 0.2081, l_knee: 0.689, l_ankle_pitch: 0.4395, l_ankle_roll: 0.0472, r_hip_yaw: -0.1276, r_hip_roll: 0.0026, r_hip_pitch: 0.2866, r_knee: 0.743, r_ankle_pitch: 0.415,
    r_ankle_roll: -0.024}
- beat: 4.5
  pose: {head_pan: -0.0016, head_tilt: -0.1508, l_shoulder_pitch: -0.0428, l_shoulder_roll: 0.151, l_elbow: 0.3615, r_shoulder_pitch: -0.0091, r_shoulder_roll: -0.1516, r_elbow: 0.2812, l_hip_yaw: -0.1265,
    l_hip_roll: -0.0729, l_hip_pitch: 0.2093, l_knee: 0.6858, l_ankle_pitch: 0.4367, l_ankle_roll: 0.0487, r_hip_yaw: -0.1293, r_hip_roll: -0.0018, r_hip_pitch: 0.29, r_knee: 0.7455, r_ankle_pitch: 0.4158,
    r_ankle_roll: -0.0224}
- beat: 4.625
  pose: {head_pan: -0.0005, head_tilt: -0.1478, l_shoulder_pitch: -0.0408, l_shoulder_roll: 0.1475, l_elbow: 0.3483, r_shoulder_pitch: -0.0067, r_shoulder_roll: -0.1498, r_elbow: 0.2826, l_hip_yaw: -0.1242,
    l_hip_roll: -0.0776, l_hip_pitch: 0.208, l_knee: 0.6823, l_ankle_pitch: 0.435, l_ankle_roll: 0.0502, r_hip_yaw: -0.127, r_hip_roll: -0.0066, r_hip_pitch: 0.2929, r_knee: 0.7492, r_ankle_pitch: 0.417,
    r_ankle_roll: -0.0209}
- beat: 4.75
  pose: {head_pan: 0.0009, head_tilt: -0.1464, l_shoulder_pitch: -0.0397, l_shoulder_roll: 0.1471, l_elbow: 0.3467, r_shoulder_pitch: -0.006, r_shoulder_roll: -0.1491, r_elbow: 0.2826, l_hip_yaw: -0.1227,
    l_hip_roll: -0.0825, l_hip_pitch: 0.206, l_knee: 0.6792, l_ankle_pitch: 0.4337, l_ankle_roll: 0.0518, r_hip_yaw: -0.1255, r_hip_roll: -0.0114, r_hip_pitch: 0.2949, r_knee: 0.7531, r_ankle_pitch: 0.4188,
    r_ankle_roll: -0.0194}
- beat: 4.875
  pose: {head_pan: 0.0017, head_tilt: -0.1453, l_shoulder_pitch: -0.0386, l_shoulder_roll: 0.1471, l_elbow: 0.3472, r_shoulder_pitch: -0.0059, r_shoulder_roll: -0.1499, r_elbow: 0.284, l_hip_yaw: -0.1221,
    l_hip_roll: -0.0857, l_hip_pitch: 0.205, l_knee: 0.6771, l_ankle_pitch: 0.4326, l_ankle_roll: 0.0528, r_hip_yaw: -0.1249, r_hip_roll: -0.0146, r_hip_pitch: 0.2962, r_knee: 0.7555, r_ankle_pitch: 0.4199,
    r_ankle_roll: -0.0183}
- beat: 5
  pose: {head_pan: 0.0021, head_tilt: -0.1445, l_shoulder_pitch: -0.0376, l_shoulder_roll: 0.147, l_elbow: 0.3476, r_shoulder_pitch: -0.0059, r_shoulder_roll: -0.1509, r_elbow: 0.2854, l_hip_yaw: -0.1219,
    l_hip_roll: -0.0875, l_hip_pitch: 0.2046, l_knee: 0.6759, l_ankle_pitch: 0.4319, l_ankle_roll: 0.0534, r_hip_yaw: -0.1247, r_hip_roll: -0.0164, r_hip_pitch: 0.2971, r_knee: 0.7569, r_ankle_pitch: 0.4205,
    r_ankle_roll: -0.0177}
- beat: 5.125
  pose: {head_pan: 0.0023, head_tilt: -0.1434, l_shoulder_pitch: -0.0364, l_shoulder_roll: 0.147, l_elbow: 0.3481, r_shoulder_pitch: -0.0061, r_shoulder_roll: -0.1522, r_elbow: 0.2875, l_hip_yaw: -0.1221,
    l_hip_roll: -0.0891, l_hip_pitch: 0.2045, l_knee: 0.6748, l_ankle_pitch: 0.4311, l_ankle_roll: 0.0539, r_hip_yaw: -0.1249, r_hip_roll: -0.0181, r_hip_pitch: 0.2981, r_knee: 0.7581, r_ankle_pitch: 0.4209,
    r_ankle_roll: -0.0172}
- beat: 5.25
  pose: {head_pan: 0.0026, head_tilt: -0.1415, l_shoulder_pitch: -0.0342, l_shoulder_roll: 0.147, l_elbow: 0.3495, r_shoulder_pitch: -0.007, r_shoulder_roll: -0.1549, r_elbow: 0.2917, l_hip_yaw: -0.1229,
    l_hip_roll: -0.0916, l_hip_pitch: 0.2047, l_knee: 0.6732, l_ankle_pitch: 0.4298, l_ankle_roll: 0.0547, r_hip_yaw: -0.1257, r_hip_roll: -0.0207, r_hip_pitch: 0.2996, r_knee: 0.7597, r_ankle_pitch: 0.4216,
    r_ankle_roll: -0.0163}
- beat: 5.375
  pose: {head_pan: 0.0027, head_tilt: -0.1385, l_shoulder_pitch: -0.0309, l_shoulder_roll: 0.1466, l_elbow: 0.3521, r_shoulder_pitch: -0.0091, r_shoulder_roll: -0.1594, r_elbow: 0.2988, l_hip_yaw: -0.1251,
    l_hip_roll: -0.0946, l_hip_pitch: 0.2057, l_knee: 0.6712, l_ankle_pitch: 0.4278, l_ankle_roll: 0.0558, r_hip_yaw: -0.1278, r_hip_roll: -0.0239, r_hip_pitch: 0.3016, r_knee: 0.7615, r_ankle_pitch: 0.4223,
    r_ankle_roll: -0.015}
- beat: 5.5
  pose: {head_pan: 0.0031, head_tilt: -0.1363, l_shoulder_pitch: -0.028, l_shoulder_roll: 0.1434, l_elbow: 0.352, r_shoulder_pitch: -0.0114, r_shoulder_roll: -0.1634, r_elbow: 0.3029, l_hip_yaw: -0.1271,
    l_hip_roll: -0.0975, l_hip_pitch: 0.206, l_knee: 0.6694, l_ankle_pitch: 0.4262, l_ankle_roll: 0.0568, r_hip_yaw: -0.1297, r_hip_roll: -0.0269, r_hip_pitch: 0.303, r_knee: 0.7633, r_ankle_pitch: 0.4233,
    r_ankle_roll: -0.0139}
- beat: 5.625
  pose: {head_pan: 0.0039, head_tilt: -0.1363, l_shoulder_pitch: -0.0275, l_shoulder_roll: 0.1407, l_elbow: 0.3508, r_shoulder_pitch: -0.0145, r_shoulder_roll: -0.1666, r_elbow: 0.3044, l_hip_yaw: -0.1279,
    l_hip_roll: -0.1003, l_hip_pitch: 0.2048, l_knee: 0.6681, l_ankle_pitch: 0.4256, l_ankle_roll: 0.0578, r_hip_yaw: -0.1305, r_hip_roll: -0.0298, r_hip_pitch: 0.3031, r_knee: 0.7654, r_ankle_pitch: 0.4248,
    r_ankle_roll: -0.0128}
- beat: 5.75
  pose: {head_pan: 0.0044, head_tilt: -0.1371, l_shoulder_pitch: -0.029, l_shoulder_roll: 0.1414, l_elbow: 0.3526, r_shoulder_pitch: -0.0172, r_shoulder_roll: -0.1706, r_elbow: 0.3053, l_hip_yaw: -0.129,
    l_hip_roll: -0.1021, l_hip_pitch: 0.2039, l_knee: 0.6674, l_ankle_pitch: 0.4253, l_ankle_roll: 0.0584, r_hip_yaw: -0.1317, r_hip_roll: -0.0316, r_hip_pitch: 0.3027, r_knee: 0.7667, r_ankle_pitch: 0.426,
    r_ankle_roll: -0.0121}
- beat: 5.875
  pose: {head_pan: 0.0045, head_tilt: -0.1374, l_shoulder_pitch: -0.0303, l_shoulder_roll: 0.1429, l_elbow: 0.3548, r_shoulder_pitch: -0.018, r_shoulder_roll: -0.1735, r_elbow: 0.3051, l_hip_yaw: -0.1299,
    l_hip_roll: -0.1027, l_hip_pitch: 0.2039, l_knee: 0.667, l_ankle_pitch: 0.425, l_ankle_roll: 0.0587, r_hip_yaw: -0.1326, r_hip_roll: -0.0323, r_hip_pitch: 0.3028, r_knee: 0.7671, r_ankle_pitch: 0.4263,
    r_ankle_roll: -0.0118}
- beat: 6
  pose: {head_pan: 0.0046, head_tilt: -0.1374, l_shoulder_pitch: -0.0311, l_shoulder_roll: 0.144, l_elbow: 0.3563, r_shoulder_pitch: -0.018, r_shoulder_roll: -0.1752, r_elbow: 0.3048, l_hip_yaw: -0.1304,
    l_hip_roll: -0.1029, l_hip_pitch: 0.2042, l_knee: 0.6669, l_ankle_pitch: 0.4247, l_ankle_roll: 0.0588, r_hip_yaw: -0.1331, r_hip_roll: -0.0326, r_hip_pitch: 0.303, r_knee: 0.7671, r_ankle_pitch: 0.4264,
    r_ankle_roll: -0.0116}
- beat: 6.125
  pose: {head_pan: 0.0046, head_tilt: -0.1372, l_shoulder_pitch: -0.0317, l_shoulder_roll: 0.1451, l_elbow: 0.358, r_shoulder_pitch: -0.0176, r_shoulder_roll: -0.1765, r_elbow: 0.3043, l_hip_yaw: -0.1308,
    l_hip_roll: -0.103, l_hip_pitch: 0.2047, l_knee: 0.6667, l_ankle_pitch: 0.4244, l_ankle_roll: 0.0588, r_hip_yaw: -0.1335, r_hip_roll: -0.0327, r_hip_pitch: 0.3034, r_knee: 0.7671, r_ankle_pitch: 0.4262,
    r_ankle_roll: -0.0116}
- beat: 6.25
  pose: {head_pan: 0.0048, head_tilt: -0.1369, l_shoulder_pitch: -0.0326, l_shoulder_roll: 0.1469, l_elbow: 0.361, r_shoulder_pitch: -0.0163, r_shoulder_roll: -0.1779, r_elbow: 0.3031, l_hip_yaw: -0.1312,
    l_hip_roll: -0.103, l_hip_pitch: 0.2054, l_knee: 0.6665, l_ankle_pitch: 0.424, l_ankle_roll: 0.0588, r_hip_yaw: -0.1338, r_hip_roll: -0.0327, r_hip_pitch: 0.3041, r_knee: 0.7669, r_ankle_pitch: 0.4259,
    r_ankle_roll: -0.0116}
- beat: 6.375
  pose: {head_pan: 0.0054, head_tilt: -0.1367, l_shoulder_pitch: -0.0347, l_shoulder_roll: 0.1488, l_elbow: 0.365, r_shoulder_pitch: -0.0129, r_shoulder_roll: -0.1776, r_elbow: 0.2997, l_hip_yaw: -0.1305,
    l_hip_roll: -0.1031, l_hip_pitch: 0.206, l_knee: 0.6662, l_ankle_pitch: 0.4237, l_ankle_roll: 0.0587, r_hip_yaw: -0.133, r_hip_roll: -0.0327, r_hip_pitch: 0.3051, r_knee: 0.767, r_ankle_pitch: 0.4255,
    r_ankle_roll: -0.0117}
- beat: 6.5
  pose: {head_pan: 0.0068, head_tilt: -0.137, l_shoulder_pitch: -0.0399, l_shoulder_roll: 0.1499, l_elbow: 0.3686, r_shoulder_pitch: -0.0086, r_shoulder_roll: -0.1738, r_elbow: 0.2922, l_hip_yaw: -0.1275,
    l_hip_roll: -0.1041, l_hip_pitch: 0.205, l_knee: 0.6652, l_ankle_pitch: 0.4237, l_ankle_roll: 0.059, r_hip_yaw: -0.1301, r_hip_roll: -0.0336, r_hip_pitch: 0.3062, r_knee: 0.7681, r_ankle_pitch: 0.4257,
    r_ankle_roll: -0.0115}
- beat: 6.625
  pose: {head_pan: 0.0078, head_tilt: -0.1368, l_shoulder_pitch: -0.0473, l_shoulder_roll: 0.152, l_elbow: 0.3769, r_shoulder_pitch: -0.0085, r_shoulder_roll: -0.1703, r_elbow: 0.2863, l_hip_yaw: -0.1268,
    l_hip_roll: -0.1046, l_hip_pitch: 0.2043, l_knee: 0.6647, l_ankle_pitch: 0.4239, l_ankle_roll: 0.059, r_hip_yaw: -0.1293, r_hip_roll: -0.0341, r_hip_pitch: 0.3063, r_knee: 0.7688, r_ankle_pitch: 0.4261,
    r_ankle_roll: -0.0115}
- beat: 6.75
  pose: {head_pan: 0.0078, head_tilt: -0.1375, l_shoulder_pitch: -0.0524, l_shoulder_roll: 0.1542, l_elbow: 0.3857, r_shoulder_pitch: -0.0105, r_shoulder_roll: -0.1672, r_elbow: 0.2806, l_hip_yaw: -0.1281,
    l_hip_roll: -0.1038, l_hip_pitch: 0.2037, l_knee: 0.6656, l_ankle_pitch: 0.4247, l_ankle_roll: 0.0587, r_hip_yaw: -0.1307, r_hip_roll: -0.0333, r_hip_pitch: 0.3045, r_knee: 0.7683, r_ankle_pitch: 0.4267,
    r_ankle_roll: -0.0118}
- beat: 6.875
  pose: {head_pan: 0.0074, head_tilt: -0.1388, l_shoulder_pitch: -0.0552, l_shoulder_roll: 0.1554, l_elbow: 0.3903, r_shoulder_pitch: -0.0125, r_shoulder_roll: -0.1646, r_elbow: 0.2761, l_hip_yaw: -0.1285,
    l_hip_roll: -0.1028, l_hip_pitch: 0.2023, l_knee: 0.6667, l_ankle_pitch: 0.4259, l_ankle_roll: 0.0583, r_hip_yaw: -0.1312, r_hip_roll: -0.0324, r_hip_pitch: 0.3023, r_knee: 0.7679, r_ankle_pitch: 0.4273,
    r_ankle_roll: -0.0122}
- beat: 7
  pose: {head_pan: 0.0072, head_tilt: -0.14, l_shoulder_pitch: -0.057, l_shoulder_roll: 0.1559, l_elbow: 0.3927, r_shoulder_pitch: -0.014, r_shoulder_roll: -0.1627, r_elbow: 0.2732, l_hip_yaw: -0.1283,
    l_hip_roll: -0.1022, l_hip_pitch: 0.2011, l_knee: 0.6674, l_ankle_pitch: 0.4269, l_ankle_roll: 0.0581, r_hip_yaw: -0.1311, r_hip_roll: -0.0317, r_hip_pitch: 0.3006, r_knee: 0.7677, r_ankle_pitch: 0.4278,
    r_ankle_roll: -0.0125}
- beat: 7.125
  pose: {head_pan: 0.0069, head_tilt: -0.1412, l_shoulder_pitch: -0.0593, l_shoulder_roll: 0.1564, l_elbow: 0.3951, r_shoulder_pitch: -0.0156, r_shoulder_roll: -0.1609, r_elbow: 0.2702, l_hip_yaw: -0.1275,
    l_hip_roll: -0.1015, l_hip_pitch: 0.1993, l_knee: 0.6683, l_ankle_pitch: 0.4282, l_ankle_roll: 0.0578, r_hip_yaw: -0.1303, r_hip_roll: -0.031, r_hip_pitch: 0.2986, r_knee: 0.7676, r_ankle_pitch: 0.4284,
    r_ankle_roll: -0.0127}
- beat: 7.25
  pose: {head_pan: 0.0065, head_tilt: -0.1432, l_shoulder_pitch: -0.0637, l_shoulder_roll: 0.157, l_elbow: 0.3992, r_shoulder_pitch: -0.018, r_shoulder_roll: -0.1579, r_elbow: 0.2646, l_hip_yaw: -0.1251,
    l_hip_roll: -0.1004, l_hip_pitch: 0.196, l_knee: 0.6696, l_ankle_pitch: 0.4306, l_ankle_roll: 0.0575, r_hip_yaw: -0.1282, r_hip_roll: -0.0297, r_hip_pitch: 0.2954, r_knee: 0.7676, r_ankle_pitch: 0.4293,
    r_ankle_roll: -0.0133}
- beat: 7.375
  pose: {head_pan: 0.0062, head_tilt: -0.1449, l_shoulder_pitch: -0.0699, l_shoulder_roll: 0.1576, l_elbow: 0.4028, r_shoulder_pitch: -0.0205, r_shoulder_roll: -0.1542, r_elbow: 0.2536, l_hip_yaw: -0.1193,
    l_hip_roll: -0.0985, l_hip_pitch: 0.1904, l_knee: 0.6716, l_ankle_pitch: 0.4346, l_ankle_roll: 0.0569, r_hip_yaw: -0.1226, r_hip_roll: -0.0276, r_hip_pitch: 0.291, r_knee: 0.7678, r_ankle_pitch: 0.4304,
    r_ankle_roll: -0.0142}
- beat: 7.5
  pose: {head_pan: 0.0059, head_tilt: -0.1451, l_shoulder_pitch: -0.0699, l_shoulder_roll: 0.1569, l_elbow: 0.3907, r_shoulder_pitch: -0.0254, r_shoulder_roll: -0.1501, r_elbow: 0.2406, l_hip_yaw: -0.1101,
    l_hip_roll: -0.0956, l_hip_pitch: 0.1841, l_knee: 0.6739, l_ankle_pitch: 0.4395, l_ankle_roll: 0.056, r_hip_yaw: -0.1137, r_hip_roll: -0.0242, r_hip_pitch: 0.2867, r_knee: 0.7677, r_ankle_pitch: 0.431,
    r_ankle_roll: -0.0156}
- beat: 7.625
  pose: {head_pan: 0.0047, head_tilt: -0.1449, l_shoulder_pitch: -0.068, l_shoulder_roll: 0.1536, l_elbow: 0.3738, r_shoulder_pitch: -0.0364, r_shoulder_roll: -0.1465, r_elbow: 0.236, l_hip_yaw: -0.1013,
    l_hip_roll: -0.0917, l_hip_pitch: 0.179, l_knee: 0.6764, l_ankle_pitch: 0.4442, l_ankle_roll: 0.0548, r_hip_yaw: -0.1051, r_hip_roll: -0.0198, r_hip_pitch: 0.283, r_knee: 0.7667, r_ankle_pitch: 0.4307,
    r_ankle_roll: -0.0172}
- beat: 7.75
  pose: {head_pan: 0.0039, head_tilt: -0.1441, l_shoulder_pitch: -0.0708, l_shoulder_roll: 0.1498, l_elbow: 0.3663, r_shoulder_pitch: -0.0474, r_shoulder_roll: -0.1468, r_elbow: 0.2369, l_hip_yaw: -0.0941,
    l_hip_roll: -0.0882, l_hip_pitch: 0.1757, l_knee: 0.6784, l_ankle_pitch: 0.4479, l_ankle_roll: 0.0538, r_hip_yaw: -0.0981, r_hip_roll: -0.016, r_hip_pitch: 0.2806, r_knee: 0.7654, r_ankle_pitch: 0.4301,
    r_ankle_roll: -0.0184}
- beat: 7.875
  pose: {head_pan: 0.0038, head_tilt: -0.1436, l_shoulder_pitch: -0.0749, l_shoulder_roll: 0.1475, l_elbow: 0.3643, r_shoulder_pitch: -0.0541, r_shoulder_roll: -0.1489, r_elbow: 0.239, l_hip_yaw: -0.0888,
    l_hip_roll: -0.0862, l_hip_pitch: 0.173, l_knee: 0.6796, l_ankle_pitch: 0.4504, l_ankle_roll: 0.0533, r_hip_yaw: -0.0929, r_hip_roll: -0.0138, r_hip_pitch: 0.279, r_knee: 0.7649, r_ankle_pitch: 0.4299,
    r_ankle_roll: -0.0192}
- beat: 8
  pose: {head_pan: 0.004, head_tilt: -0.1434, l_shoulder_pitch: -0.078, l_shoulder_roll: 0.1464, l_elbow: 0.3639, r_shoulder_pitch: -0.0577, r_shoulder_roll: -0.1507, r_elbow: 0.2406, l_hip_yaw: -0.0852,
    l_hip_roll: -0.0851, l_hip_pitch: 0.1711, l_knee: 0.6802, l_ankle_pitch: 0.452, l_ankle_roll: 0.0531, r_hip_yaw: -0.0894, r_hip_roll: -0.0126, r_hip_pitch: 0.2781, r_knee: 0.7649, r_ankle_pitch: 0.4299,
    r_ankle_roll: -0.0196}
- beat: 8.125
  pose: {head_pan: 0.0043, head_tilt: -0.1433, l_shoulder_pitch: -0.0811, l_shoulder_roll: 0.1456, l_elbow: 0.3639, r_shoulder_pitch: -0.0605, r_shoulder_roll: -0.1528, r_elbow: 0.2424, l_hip_yaw: -0.0811,
    l_hip_roll: -0.0843, l_hip_pitch: 0.1689, l_knee: 0.6806, l_ankle_pitch: 0.4535, l_ankle_roll: 0.0529, r_hip_yaw: -0.0853, r_hip_roll: -0.0116, r_hip_pitch: 0.2773, r_knee: 0.7651, r_ankle_pitch: 0.4299,
    r_ankle_roll: -0.0199}
- beat: 8.25
  pose: {head_pan: 0.005, head_tilt: -0.1428, l_shoulder_pitch: -0.0851, l_shoulder_roll: 0.1448, l_elbow: 0.3629, r_shoulder_pitch: -0.064, r_shoulder_roll: -0.1564, r_elbow: 0.2456, l_hip_yaw: -0.0734,
    l_hip_roll: -0.0829, l_hip_pitch: 0.1653, l_knee: 0.681, l_ankle_pitch: 0.4561, l_ankle_roll: 0.0526, r_hip_yaw: -0.0778, r_hip_roll: -0.01, r_hip_pitch: 0.2764, r_knee: 0.7656, r_ankle_pitch: 0.4297,
    r_ankle_roll: -0.0205}
- beat: 8.375
  pose: {head_pan: 0.0061, head_tilt: -0.1406, l_shoulder_pitch: -0.0853, l_shoulder_roll: 0.1447, l_elbow: 0.3555, r_shoulder_pitch: -0.0674, r_shoulder_roll: -0.1622, r_elbow: 0.2534, l_hip_yaw: -0.0605,
    l_hip_roll: -0.0804, l_hip_pitch: 0.1611, l_knee: 0.6816, l_ankle_pitch: 0.4595, l_ankle_roll: 0.0519, r_hip_yaw: -0.065, r_hip_roll: -0.0071, r_hip_pitch: 0.2767, r_knee: 0.7659, r_ankle_pitch: 0.4283,
    r_ankle_roll: -0.0215}
- beat: 8.5
  pose: {head_pan: 0.0058, head_tilt: -0.1357, l_shoulder_pitch: -0.0735, l_shoulder_roll: 0.1454, l_elbow: 0.3372, r_shoulder_pitch: -0.0729, r_shoulder_roll: -0.1693, r_elbow: 0.2739, l_hip_yaw: -0.0462,
    l_hip_roll: -0.0752, l_hip_pitch: 0.1601, l_knee: 0.683, l_ankle_pitch: 0.4624, l_ankle_roll: 0.0503, r_hip_yaw: -0.0507, r_hip_roll: -0.0016, r_hip_pitch: 0.2793, r_knee: 0.7637, r_ankle_pitch: 0.4241,
    r_ankle_roll: -0.0235}
- beat: 8.625
  pose: {head_pan: 0.0051, head_tilt: -0.1326, l_shoulder_pitch: -0.0605, l_shoulder_roll: 0.1441, l_elbow: 0.3274, r_shoulder_pitch: -0.0776, r_shoulder_roll: -0.174, r_elbow: 0.2932, l_hip_yaw: -0.0366,
    l_hip_roll: -0.0698, l_hip_pitch: 0.1611, l_knee: 0.685, l_ankle_pitch: 0.4644, l_ankle_roll: 0.0487, r_hip_yaw: -0.041, r_hip_roll: 0.0041, r_hip_pitch: 0.2813, r_knee: 0.7604, r_ankle_pitch: 0.4198,
    r_ankle_roll: -0.0253}
- beat: 8.75
  pose: {head_pan: 0.0044, head_tilt: -0.1315, l_shoulder_pitch: -0.0551, l_shoulder_roll: 0.1428, l_elbow: 0.3282, r_shoulder_pitch: -0.0775, r_shoulder_roll: -0.1756, r_elbow: 0.3012, l_hip_yaw: -0.0309,
    l_hip_roll: -0.0662, l_hip_pitch: 0.162, l_knee: 0.6864, l_ankle_pitch: 0.4657, l_ankle_roll: 0.0475, r_hip_yaw: -0.0352, r_hip_roll: 0.0078, r_hip_pitch: 0.2825, r_knee: 0.7581, r_ankle_pitch: 0.417,
    r_ankle_roll: -0.0266}
- beat: 8.875
  pose: {head_pan: 0.0038, head_tilt: -0.1306, l_shoulder_pitch: -0.0543, l_shoulder_roll: 0.1421, l_elbow: 0.3297, r_shoulder_pitch: -0.0761, r_shoulder_roll: -0.1759, r_elbow: 0.304, l_hip_yaw: -0.0272,
    l_hip_roll: -0.0638, l_hip_pitch: 0.1626, l_knee: 0.6874, l_ankle_pitch: 0.4665, l_ankle_roll: 0.0468, r_hip_yaw: -0.0315, r_hip_roll: 0.0102, r_hip_pitch: 0.2833, r_knee: 0.7566, r_ankle_pitch: 0.4152,
    r_ankle_roll: -0.0274}
- beat: 9
  pose: {head_pan: 0.0033, head_tilt: -0.1299, l_shoulder_pitch: -0.0546, l_shoulder_roll: 0.1417, l_elbow: 0.3304, r_shoulder_pitch: -0.075, r_shoulder_roll: -0.1759, r_elbow: 0.3052, l_hip_yaw: -0.0249,
    l_hip_roll: -0.0624, l_hip_pitch: 0.163, l_knee: 0.6879, l_ankle_pitch: 0.467, l_ankle_roll: 0.0463, r_hip_yaw: -0.0292, r_hip_roll: 0.0117, r_hip_pitch: 0.2838, r_knee: 0.7557, r_ankle_pitch: 0.4141,
    r_ankle_roll: -0.0279}
- beat: 9.125
  pose: {head_pan: 0.0028, head_tilt: -0.1291, l_shoulder_pitch: -0.0556, l_shoulder_roll: 0.1411, l_elbow: 0.3301, r_shoulder_pitch: -0.0736, r_shoulder_roll: -0.1756, r_elbow: 0.3059, l_hip_yaw: -0.0226,
    l_hip_roll: -0.0609, l_hip_pitch: 0.1635, l_knee: 0.6884, l_ankle_pitch: 0.4676, l_ankle_roll: 0.0458, r_hip_yaw: -0.0268, r_hip_roll: 0.0132, r_hip_pitch: 0.2845, r_knee: 0.7547, r_ankle_pitch: 0.413,
    r_ankle_roll: -0.0284}
- beat: 9.25
  pose: {head_pan: 0.0021, head_tilt: -0.1278, l_shoulder_pitch: -0.0578, l_shoulder_roll: 0.1397, l_elbow: 0.3286, r_shoulder_pitch: -0.0712, r_shoulder_roll: -0.1747, r_elbow: 0.3068, l_hip_yaw: -0.0186,
    l_hip_roll: -0.0584, l_hip_pitch: 0.1643, l_knee: 0.6893, l_ankle_pitch: 0.4684, l_ankle_roll: 0.045, r_hip_yaw: -0.0228, r_hip_roll: 0.0157, r_hip_pitch: 0.2855, r_knee: 0.7531, r_ankle_pitch: 0.411,
    r_ankle_roll: -0.0293}
- beat: 9.375
  pose: {head_pan: 0.0011, head_tilt: -0.1262, l_shoulder_pitch: -0.061, l_shoulder_roll: 0.1367, l_elbow: 0.3234, r_shoulder_pitch: -0.0676, r_shoulder_roll: -0.1716, r_elbow: 0.3084, l_hip_yaw: -0.0125,
    l_hip_roll: -0.0548, l_hip_pitch: 0.1655, l_knee: 0.6905, l_ankle_pitch: 0.4697, l_ankle_roll: 0.0438, r_hip_yaw: -0.0166, r_hip_roll: 0.0194, r_hip_pitch: 0.2873, r_knee: 0.7507, r_ankle_pitch: 0.4082,
    r_ankle_roll: -0.0305}
- beat: 9.5
  pose: {head_pan: -0.0003, head_tilt: -0.1252, l_shoulder_pitch: -0.0623, l_shoulder_roll: 0.1323, l_elbow: 0.3168, r_shoulder_pitch: -0.0645, r_shoulder_roll: -0.1656, r_elbow: 0.3124, l_hip_yaw: -0.0051,
    l_hip_roll: -0.051, l_hip_pitch: 0.167, l_knee: 0.6916, l_ankle_pitch: 0.4709, l_ankle_roll: 0.0425, r_hip_yaw: -0.0091, r_hip_roll: 0.0233, r_hip_pitch: 0.2898, r_knee: 0.7482, r_ankle_pitch: 0.4047,
    r_ankle_roll: -0.0319}
- beat: 9.625
  pose: {head_pan: -0.001, head_tilt: -0.1267, l_shoulder_pitch: -0.0645, l_shoulder_roll: 0.1308, l_elbow: 0.3134, r_shoulder_pitch: -0.0587, r_shoulder_roll: -0.1606, r_elbow: 0.3146, l_hip_yaw: 0.0023,
    l_hip_roll: -0.0476, l_hip_pitch: 0.1675, l_knee: 0.6926, l_ankle_pitch: 0.4723, l_ankle_roll: 0.0412, r_hip_yaw: -0.0016, r_hip_roll: 0.0267, r_hip_pitch: 0.2916, r_knee: 0.7463, r_ankle_pitch: 0.4019,
    r_ankle_roll: -0.0332}
- beat: 9.75
  pose: {head_pan: -0.001, head_tilt: -0.1304, l_shoulder_pitch: -0.0665, l_shoulder_roll: 0.1304, l_elbow: 0.3092, r_shoulder_pitch: -0.0522, r_shoulder_roll: -0.1572, r_elbow: 0.3134, l_hip_yaw: 0.0068,
    l_hip_roll: -0.0447, l_hip_pitch: 0.1677, l_knee: 0.6938, l_ankle_pitch: 0.4735, l_ankle_roll: 0.0402, r_hip_yaw: 0.0029, r_hip_roll: 0.0296, r_hip_pitch: 0.2921, r_knee: 0.7447, r_ankle_pitch: 0.4,
    r_ankle_roll: -0.0342}
- beat: 9.875
  pose: {head_pan: -0.0009, head_tilt: -0.1331, l_shoulder_pitch: -0.0665, l_shoulder_roll: 0.1297, l_elbow: 0.3048, r_shoulder_pitch: -0.0491, r_shoulder_roll: -0.1551, r_elbow: 0.313, l_hip_yaw: 0.0085,
    l_hip_roll: -0.0429, l_hip_pitch: 0.1683, l_knee: 0.6948, l_ankle_pitch: 0.4741, l_ankle_roll: 0.0395, r_hip_yaw: 0.0046, r_hip_roll: 0.0314, r_hip_pitch: 0.2922, r_knee: 0.7434, r_ankle_pitch: 0.3989,
    r_ankle_roll: -0.0348}
- beat: 10
  pose: {head_pan: -0.0009, head_tilt: -0.1346, l_shoulder_pitch: -0.066, l_shoulder_roll: 0.1291, l_elbow: 0.3018, r_shoulder_pitch: -0.048, r_shoulder_roll: -0.154, r_elbow: 0.3132, l_hip_yaw: 0.0091,
    l_hip_roll: -0.0418, l_hip_pitch: 0.1688, l_knee: 0.6954, l_ankle_pitch: 0.4744, l_ankle_roll: 0.0392, r_hip_yaw: 0.0052, r_hip_roll: 0.0325, r_hip_pitch: 0.2923, r_knee: 0.7426, r_ankle_pitch: 0.3982,
    r_ankle_roll: -0.0352}
- beat: 10.125
  pose: {head_pan: -0.0009, head_tilt: -0.1359, l_shoulder_pitch: -0.0647, l_shoulder_roll: 0.1287, l_elbow: 0.2986, r_shoulder_pitch: -0.0477, r_shoulder_roll: -0.1533, r_elbow: 0.3143, l_hip_yaw: 0.0092,
    l_hip_roll: -0.0407, l_hip_pitch: 0.1696, l_knee: 0.696, l_ankle_pitch: 0.4746, l_ankle_roll: 0.0388, r_hip_yaw: 0.0053, r_hip_roll: 0.0335, r_hip_pitch: 0.2924, r_knee: 0.7417, r_ankle_pitch: 0.3975,
    r_ankle_roll: -0.0355}
- beat: 10.25
  pose: {head_pan: -0.0008, head_tilt: -0.1377, l_shoulder_pitch: -0.0616, l_shoulder_roll: 0.1286, l_elbow: 0.293, r_shoulder_pitch: -0.048, r_shoulder_roll: -0.1526, r_elbow: 0.3168, l_hip_yaw: 0.0088,
    l_hip_roll: -0.0392, l_hip_pitch: 0.171, l_knee: 0.6969, l_ankle_pitch: 0.4747, l_ankle_roll: 0.0383, r_hip_yaw: 0.005, r_hip_roll: 0.0351, r_hip_pitch: 0.2926, r_knee: 0.7402, r_ankle_pitch: 0.3965,
    r_ankle_roll: -0.036}
- beat: 10.375
  pose: {head_pan: -0.0008, head_tilt: -0.1397, l_shoulder_pitch: -0.0546, l_shoulder_roll: 0.1298, l_elbow: 0.2838, r_shoulder_pitch: -0.0498, r_shoulder_roll: -0.1529, r_elbow: 0.3212, l_hip_yaw: 0.0072,
    l_hip_roll: -0.0376, l_hip_pitch: 0.1731, l_knee: 0.698, l_ankle_pitch: 0.4745, l_ankle_roll: 0.0378, r_hip_yaw: 0.0035, r_hip_roll: 0.0367, r_hip_pitch: 0.2927, r_knee: 0.7384, r_ankle_pitch: 0.3953,
    r_ankle_roll: -0.0366}
- beat: 10.5
  pose: {head_pan: 0.0005, head_tilt: -0.142, l_shoulder_pitch: -0.0467, l_shoulder_roll: 0.1306, l_elbow: 0.2733, r_shoulder_pitch: -0.05, r_shoulder_roll: -0.1531, r_elbow: 0.3222, l_hip_yaw: 0.0058,
    l_hip_roll: -0.0368, l_hip_pitch: 0.175, l_knee: 0.6985, l_ankle_pitch: 0.4739, l_ankle_roll: 0.0376, r_hip_yaw: 0.0021, r_hip_roll: 0.0375, r_hip_pitch: 0.2933, r_knee: 0.7372, r_ankle_pitch: 0.3944,
    r_ankle_roll: -0.0368}
- beat: 10.625
  pose: {head_pan: 0.0019, head_tilt: -0.1433, l_shoulder_pitch: -0.0446, l_shoulder_roll: 0.1296, l_elbow: 0.267, r_shoulder_pitch: -0.0463, r_shoulder_roll: -0.1527, r_elbow: 0.3184, l_hip_yaw: 0.0066,
    l_hip_roll: -0.0351, l_hip_pitch: 0.1775, l_knee: 0.6993, l_ankle_pitch: 0.4737, l_ankle_roll: 0.037, r_hip_yaw: 0.0031, r_hip_roll: 0.0392, r_hip_pitch: 0.2948, r_knee: 0.7353, r_ankle_pitch: 0.3924,
    r_ankle_roll: -0.0374}
- beat: 10.75
  pose: {head_pan: 0.0011, head_tilt: -0.1431, l_shoulder_pitch: -0.0443, l_shoulder_roll: 0.1297, l_elbow: 0.2644, r_shoulder_pitch: -0.0452, r_shoulder_roll: -0.1522, r_elbow: 0.3191, l_hip_yaw: 0.0075,
    l_hip_roll: -0.0321, l_hip_pitch: 0.1804, l_knee: 0.7008, l_ankle_pitch: 0.4739, l_ankle_roll: 0.036, r_hip_yaw: 0.004, r_hip_roll: 0.0422, r_hip_pitch: 0.2959, r_knee: 0.7325, r_ankle_pitch: 0.3901,
    r_ankle_roll: -0.0383}
- beat: 10.875
  pose: {head_pan: -0.0002, head_tilt: -0.1427, l_shoulder_pitch: -0.0437, l_shoulder_roll: 0.1301, l_elbow: 0.2634, r_shoulder_pitch: -0.0461, r_shoulder_roll: -0.1513, r_elbow: 0.3211, l_hip_yaw: 0.0076,
    l_hip_roll: -0.0298, l_hip_pitch: 0.1823, l_knee: 0.7021, l_ankle_pitch: 0.4742, l_ankle_roll: 0.0353, r_hip_yaw: 0.0042, r_hip_roll: 0.0444, r_hip_pitch: 0.2963, r_knee: 0.7305, r_ankle_pitch: 0.3886,
    r_ankle_roll: -0.0391}
- beat: 11
  pose: {head_pan: -0.0011, head_tilt: -0.1425, l_shoulder_pitch: -0.0431, l_shoulder_roll: 0.1304, l_elbow: 0.2629, r_shoulder_pitch: -0.0468, r_shoulder_roll: -0.1505, r_elbow: 0.3222, l_hip_yaw: 0.0074,
    l_hip_roll: -0.0285, l_hip_pitch: 0.1835, l_knee: 0.7029, l_ankle_pitch: 0.4744, l_ankle_roll: 0.0348, r_hip_yaw: 0.0041, r_hip_roll: 0.0458, r_hip_pitch: 0.2965, r_knee: 0.7293, r_ankle_pitch: 0.3877,
    r_ankle_roll: -0.0395}
- beat: 11.125
  pose: {head_pan: -0.002, head_tilt: -0.1421, l_shoulder_pitch: -0.0426, l_shoulder_roll: 0.1309, l_elbow: 0.2623, r_shoulder_pitch: -0.0473, r_shoulder_roll: -0.1494, r_elbow: 0.3223, l_hip_yaw: 0.0071,
    l_hip_roll: -0.0272, l_hip_pitch: 0.1847, l_knee: 0.7036, l_ankle_pitch: 0.4745, l_ankle_roll: 0.0344, r_hip_yaw: 0.0038, r_hip_roll: 0.0471, r_hip_pitch: 0.2966, r_knee: 0.728, r_ankle_pitch: 0.3869,
    r_ankle_roll: -0.04}
- beat: 11.25
  pose: {head_pan: -0.0033, head_tilt: -0.1414, l_shoulder_pitch: -0.0421, l_shoulder_roll: 0.1318, l_elbow: 0.2608, r_shoulder_pitch: -0.0474, r_shoulder_roll: -0.1477, r_elbow: 0.3213, l_hip_yaw: 0.0063,
    l_hip_roll: -0.0251, l_hip_pitch: 0.1868, l_knee: 0.7049, l_ankle_pitch: 0.4746, l_ankle_roll: 0.0336, r_hip_yaw: 0.0031, r_hip_roll: 0.0491, r_hip_pitch: 0.2969, r_knee: 0.726, r_ankle_pitch: 0.3856,
    r_ankle_roll: -0.0407}
- beat: 11.375
  pose: {head_pan: -0.0044, head_tilt: -0.1402, l_shoulder_pitch: -0.043, l_shoulder_roll: 0.1337, l_elbow: 0.2571, r_shoulder_pitch: -0.0451, r_shoulder_roll: -0.1458, r_elbow: 0.3173, l_hip_yaw: 0.0051,
    l_hip_roll: -0.0222, l_hip_pitch: 0.1903, l_knee: 0.7065, l_ankle_pitch: 0.4745, l_ankle_roll: 0.0326, r_hip_yaw: 0.002, r_hip_roll: 0.052, r_hip_pitch: 0.2978, r_knee: 0.723, r_ankle_pitch: 0.3835,
    r_ankle_roll: -0.0416}
- beat: 11.5
  pose: {head_pan: -0.0049, head_tilt: -0.1385, l_shoulder_pitch: -0.047, l_shoulder_roll: 0.1366, l_elbow: 0.2537, r_shoulder_pitch: -0.0372, r_shoulder_roll: -0.143, r_elbow: 0.3056, l_hip_yaw: 0.0044,
    l_hip_roll: -0.019, l_hip_pitch: 0.1947, l_knee: 0.7082, l_ankle_pitch: 0.4742, l_ankle_roll: 0.0315, r_hip_yaw: 0.0014, r_hip_roll: 0.0552, r_hip_pitch: 0.2994, r_knee: 0.7196, r_ankle_pitch: 0.3808,
    r_ankle_roll: -0.0428}
- beat: 11.625
  pose: {head_pan: -0.0049, head_tilt: -0.1374, l_shoulder_pitch: -0.0496, l_shoulder_roll: 0.1391, l_elbow: 0.2547, r_shoulder_pitch: -0.0274, r_shoulder_roll: -0.1375, r_elbow: 0.2898, l_hip_yaw: 0.0044,
    l_hip_roll: -0.0159, l_hip_pitch: 0.199, l_knee: 0.7097, l_ankle_pitch: 0.4738, l_ankle_roll: 0.0303, r_hip_yaw: 0.0017, r_hip_roll: 0.0582, r_hip_pitch: 0.3015, r_knee: 0.7164, r_ankle_pitch: 0.3779,
    r_ankle_roll: -0.0439}
- beat: 11.75
  pose: {head_pan: -0.0047, head_tilt: -0.1372, l_shoulder_pitch: -0.0511, l_shoulder_roll: 0.1408, l_elbow: 0.2577, r_shoulder_pitch: -0.0217, r_shoulder_roll: -0.1336, r_elbow: 0.2827, l_hip_yaw: 0.0052,
    l_hip_roll: -0.0138, l_hip_pitch: 0.202, l_knee: 0.7106, l_ankle_pitch: 0.4735, l_ankle_roll: 0.0295, r_hip_yaw: 0.0026, r_hip_roll: 0.0604, r_hip_pitch: 0.3033, r_knee: 0.7142, r_ankle_pitch: 0.3757,
    r_ankle_roll: -0.0447}
- beat: 11.875
  pose: {head_pan: -0.0044, head_tilt: -0.1375, l_shoulder_pitch: -0.0528, l_shoulder_roll: 0.1417, l_elbow: 0.2605, r_shoulder_pitch: -0.019, r_shoulder_roll: -0.1315, r_elbow: 0.28, l_hip_yaw: 0.0059,
    l_hip_roll: -0.0127, l_hip_pitch: 0.2035, l_knee: 0.7111, l_ankle_pitch: 0.4734, l_ankle_roll: 0.029, r_hip_yaw: 0.0034, r_hip_roll: 0.0614, r_hip_pitch: 0.3042, r_knee: 0.7131, r_ankle_pitch: 0.3746,
    r_ankle_roll: -0.0451}
- beat: 12
  pose: {head_pan: -0.0043, head_tilt: -0.1378, l_shoulder_pitch: -0.0541, l_shoulder_roll: 0.1423, l_elbow: 0.2623, r_shoulder_pitch: -0.0176, r_shoulder_roll: -0.1304, r_elbow: 0.2786, l_hip_yaw: 0.0064,
    l_hip_roll: -0.0122, l_hip_pitch: 0.2041, l_knee: 0.7113, l_ankle_pitch: 0.4734, l_ankle_roll: 0.0288, r_hip_yaw: 0.0039, r_hip_roll: 0.0619, r_hip_pitch: 0.3047, r_knee: 0.7126, r_ankle_pitch: 0.374,
    r_ankle_roll: -0.0453}
- beat: 12.125
  pose: {head_pan: -0.004, head_tilt: -0.1381, l_shoulder_pitch: -0.0556, l_shoulder_roll: 0.1427, l_elbow: 0.2639, r_shoulder_pitch: -0.0164, r_shoulder_roll: -0.1293, r_elbow: 0.2772, l_hip_yaw: 0.007,
    l_hip_roll: -0.0118, l_hip_pitch: 0.2046, l_knee: 0.7114, l_ankle_pitch: 0.4734, l_ankle_roll: 0.0287, r_hip_yaw: 0.0045, r_hip_roll: 0.0623, r_hip_pitch: 0.3052, r_knee: 0.7122, r_ankle_pitch: 0.3736,
    r_ankle_roll: -0.0455}
- beat: 12.25
  pose: {head_pan: -0.0036, head_tilt: -0.1388, l_shoulder_pitch: -0.0579, l_shoulder_roll: 0.1431, l_elbow: 0.2657, r_shoulder_pitch: -0.0147, r_shoulder_roll: -0.1276, r_elbow: 0.2752, l_hip_yaw: 0.008,
    l_hip_roll: -0.0113, l_hip_pitch: 0.2052, l_knee: 0.7115, l_ankle_pitch: 0.4734, l_ankle_roll: 0.0284, r_hip_yaw: 0.0056, r_hip_roll: 0.0628, r_hip_pitch: 0.3059, r_knee: 0.7118, r_ankle_pitch: 0.3729,
    r_ankle_roll: -0.0457}
- beat: 12.375
  pose: {head_pan: -0.0029, head_tilt: -0.1398, l_shoulder_pitch: -0.0606, l_shoulder_roll: 0.1431, l_elbow: 0.2658, r_shoulder_pitch: -0.0129, r_shoulder_roll: -0.1254, r_elbow: 0.2734, l_hip_yaw: 0.0097,
    l_hip_roll: -0.0107, l_hip_pitch: 0.2057, l_knee: 0.7115, l_ankle_pitch: 0.4735, l_ankle_roll: 0.0282, r_hip_yaw: 0.0073, r_hip_roll: 0.0634, r_hip_pitch: 0.3068, r_knee: 0.7113, r_ankle_pitch: 0.3721,
    r_ankle_roll: -0.0459}
- beat: 12.5
  pose: {head_pan: -0.0022, head_tilt: -0.1414, l_shoulder_pitch: -0.0618, l_shoulder_roll: 0.143, l_elbow: 0.2627, r_shoulder_pitch: -0.0123, r_shoulder_roll: -0.1238, r_elbow: 0.2736, l_hip_yaw: 0.0115,
    l_hip_roll: -0.0101, l_hip_pitch: 0.2057, l_knee: 0.7117, l_ankle_pitch: 0.4738, l_ankle_roll: 0.0279, r_hip_yaw: 0.0091, r_hip_roll: 0.064, r_hip_pitch: 0.3071, r_knee: 0.711, r_ankle_pitch: 0.3717,
    r_ankle_roll: -0.0462}
- beat: 12.625
  pose: {head_pan: -0.0018, head_tilt: -0.1439, l_shoulder_pitch: -0.0604, l_shoulder_roll: 0.1442, l_elbow: 0.2581, r_shoulder_pitch: -0.0131, r_shoulder_roll: -0.123, r_elbow: 0.2739, l_hip_yaw: 0.0126,
    l_hip_roll: -0.0098, l_hip_pitch: 0.2045, l_knee: 0.7119, l_ankle_pitch: 0.4745, l_ankle_roll: 0.0278, r_hip_yaw: 0.0101, r_hip_roll: 0.0643, r_hip_pitch: 0.3065, r_knee: 0.7113, r_ankle_pitch: 0.3719,
    r_ankle_roll: -0.0463}
- beat: 12.75
  pose: {head_pan: -0.0014, head_tilt: -0.1467, l_shoulder_pitch: -0.0574, l_shoulder_roll: 0.146, l_elbow: 0.2537, r_shoulder_pitch: -0.0139, r_shoulder_roll: -0.1225, r_elbow: 0.2737, l_hip_yaw: 0.0133,
    l_hip_roll: -0.0097, l_hip_pitch: 0.203, l_knee: 0.712, l_ankle_pitch: 0.4751, l_ankle_roll: 0.0277, r_hip_yaw: 0.0108, r_hip_roll: 0.0644, r_hip_pitch: 0.3054, r_knee: 0.7118, r_ankle_pitch: 0.3725,
    r_ankle_roll: -0.0464}
- beat: 12.875
  pose: {head_pan: -0.0011, head_tilt: -0.1486, l_shoulder_pitch: -0.0541, l_shoulder_roll: 0.1471, l_elbow: 0.2512, r_shoulder_pitch: -0.0142, r_shoulder_roll: -0.1222, r_elbow: 0.2741, l_hip_yaw: 0.0138,
    l_hip_roll: -0.0098, l_hip_pitch: 0.2022, l_knee: 0.7121, l_ankle_pitch: 0.4754, l_ankle_roll: 0.0277, r_hip_yaw: 0.0113, r_hip_roll: 0.0643, r_hip_pitch: 0.3049, r_knee: 0.7122, r_ankle_pitch: 0.3727,
    r_ankle_roll: -0.0464}
- beat: 13
  pose: {head_pan: -0.0009, head_tilt: -0.1497, l_shoulder_pitch: -0.0515, l_shoulder_roll: 0.1477, l_elbow: 0.2499, r_shoulder_pitch: -0.0143, r_shoulder_roll: -0.1222, r_elbow: 0.2747, l_hip_yaw: 0.0142,
    l_hip_roll: -0.0098, l_hip_pitch: 0.2018, l_knee: 0.712, l_ankle_pitch: 0.4755, l_ankle_roll: 0.0277, r_hip_yaw: 0.0116, r_hip_roll: 0.0642, r_hip_pitch: 0.3048, r_knee: 0.7124, r_ankle_pitch: 0.3728,
    r_ankle_roll: -0.0464}
- beat: 13.125
  pose: {head_pan: -0.0007, head_tilt: -0.1507, l_shoulder_pitch: -0.0481, l_shoulder_roll: 0.1483, l_elbow: 0.249, r_shoulder_pitch: -0.014, r_shoulder_roll: -0.1222, r_elbow: 0.2754, l_hip_yaw: 0.0144,
    l_hip_roll: -0.01, l_hip_pitch: 0.2017, l_knee: 0.7119, l_ankle_pitch: 0.4754, l_ankle_roll: 0.0277, r_hip_yaw: 0.0119, r_hip_roll: 0.0641, r_hip_pitch: 0.3049, r_knee: 0.7125, r_ankle_pitch: 0.3728,
    r_ankle_roll: -0.0464}
- beat: 13.25
  pose: {head_pan: -0.0004, head_tilt: -0.1522, l_shoulder_pitch: -0.0419, l_shoulder_roll: 0.1492, l_elbow: 0.2484, r_shoulder_pitch: -0.0131, r_shoulder_roll: -0.1224, r_elbow: 0.2767, l_hip_yaw: 0.0149,
    l_hip_roll: -0.0103, l_hip_pitch: 0.2018, l_knee: 0.7117, l_ankle_pitch: 0.4751, l_ankle_roll: 0.0278, r_hip_yaw: 0.0123, r_hip_roll: 0.0638, r_hip_pitch: 0.3053, r_knee: 0.7127, r_ankle_pitch: 0.3725,
    r_ankle_roll: -0.0463}
- beat: 13.375
  pose: {head_pan: 0.0, head_tilt: -0.1539, l_shoulder_pitch: -0.0328, l_shoulder_roll: 0.1512, l_elbow: 0.2506, r_shoulder_pitch: -0.0105, r_shoulder_roll: -0.1237, r_elbow: 0.2786, l_hip_yaw: 0.0154,
    l_hip_roll: -0.0108, l_hip_pitch: 0.2027, l_knee: 0.7113, l_ankle_pitch: 0.4743, l_ankle_roll: 0.0279, r_hip_yaw: 0.0129, r_hip_roll: 0.0632, r_hip_pitch: 0.3066, r_knee: 0.7128, r_ankle_pitch: 0.3718,
    r_ankle_roll: -0.0462}
- beat: 13.5
  pose: {head_pan: 0.0005, head_tilt: -0.1543, l_shoulder_pitch: -0.0259, l_shoulder_roll: 0.1564, l_elbow: 0.2592, r_shoulder_pitch: -0.0074, r_shoulder_roll: -0.1282, r_elbow: 0.2838, l_hip_yaw: 0.0164,
    l_hip_roll: -0.0114, l_hip_pitch: 0.2046, l_knee: 0.7106, l_ankle_pitch: 0.473, l_ankle_roll: 0.0281, r_hip_yaw: 0.0139, r_hip_roll: 0.0626, r_hip_pitch: 0.3091, r_knee: 0.7126, r_ankle_pitch: 0.3704,
    r_ankle_roll: -0.046}
- beat: 13.625
  pose: {head_pan: 0.0008, head_tilt: -0.154, l_shoulder_pitch: -0.0191, l_shoulder_roll: 0.1641, l_elbow: 0.2667, r_shoulder_pitch: -0.0068, r_shoulder_roll: -0.1349, r_elbow: 0.2919, l_hip_yaw: 0.0167,
    l_hip_roll: -0.0125, l_hip_pitch: 0.2068, l_knee: 0.7096, l_ankle_pitch: 0.4714, l_ankle_roll: 0.0284, r_hip_yaw: 0.0143, r_hip_roll: 0.0615, r_hip_pitch: 0.3118, r_knee: 0.7125, r_ankle_pitch: 0.3692,
    r_ankle_roll: -0.0457}
- beat: 13.75
  pose: {head_pan: 0.0009, head_tilt: -0.1543, l_shoulder_pitch: -0.0113, l_shoulder_roll: 0.1699, l_elbow: 0.2671, r_shoulder_pitch: -0.0096, r_shoulder_roll: -0.1396, r_elbow: 0.2998, l_hip_yaw: 0.0156,
    l_hip_roll: -0.014, l_hip_pitch: 0.2077, l_knee: 0.7086, l_ankle_pitch: 0.4701, l_ankle_roll: 0.0289, r_hip_yaw: 0.0134, r_hip_roll: 0.06, r_hip_pitch: 0.3132, r_knee: 0.7131, r_ankle_pitch: 0.3692,
    r_ankle_roll: -0.0452}
- beat: 13.875
  pose: {head_pan: 0.0009, head_tilt: -0.1548, l_shoulder_pitch: -0.0058, l_shoulder_roll: 0.1724, l_elbow: 0.2643, r_shoulder_pitch: -0.0131, r_shoulder_roll: -0.1421, r_elbow: 0.307, l_hip_yaw: 0.0152,
    l_hip_roll: -0.0152, l_hip_pitch: 0.2077, l_knee: 0.7078, l_ankle_pitch: 0.4694, l_ankle_roll: 0.0293, r_hip_yaw: 0.0129, r_hip_roll: 0.0588, r_hip_pitch: 0.3138, r_knee: 0.7139, r_ankle_pitch: 0.3694,
    r_ankle_roll: -0.0448}
- beat: 14
  pose: {head_pan: 0.0009, head_tilt: -0.1551, l_shoulder_pitch: -0.0028, l_shoulder_roll: 0.1733, l_elbow: 0.2619, r_shoulder_pitch: -0.0157, r_shoulder_roll: -0.1435, r_elbow: 0.3123, l_hip_yaw: 0.0151,
    l_hip_roll: -0.016, l_hip_pitch: 0.2075, l_knee: 0.7072, l_ankle_pitch: 0.4691, l_ankle_roll: 0.0296, r_hip_yaw: 0.0128, r_hip_roll: 0.058, r_hip_pitch: 0.3141, r_knee: 0.7144, r_ankle_pitch: 0.3697,
    r_ankle_roll: -0.0446}
- beat: 14.125
  pose: {head_pan: 0.0008, head_tilt: -0.1554, l_shoulder_pitch: -0.0004, l_shoulder_roll: 0.1733, l_elbow: 0.2587, r_shoulder_pitch: -0.0188, r_shoulder_roll: -0.145, r_elbow: 0.3192, l_hip_yaw: 0.0154,
    l_hip_roll: -0.0169, l_hip_pitch: 0.2071, l_knee: 0.7066, l_ankle_pitch: 0.4688, l_ankle_roll: 0.0299, r_hip_yaw: 0.0131, r_hip_roll: 0.0571, r_hip_pitch: 0.3144, r_knee: 0.7151, r_ankle_pitch: 0.37,
    r_ankle_roll: -0.0442}
- beat: 14.25
  pose: {head_pan: 0.0005, head_tilt: -0.156, l_shoulder_pitch: 0.0027, l_shoulder_roll: 0.1722, l_elbow: 0.2532, r_shoulder_pitch: -0.0247, r_shoulder_roll: -0.1479, r_elbow: 0.3323, l_hip_yaw: 0.016,
    l_hip_roll: -0.0185, l_hip_pitch: 0.2062, l_knee: 0.7056, l_ankle_pitch: 0.4685, l_ankle_roll: 0.0305, r_hip_yaw: 0.0137, r_hip_roll: 0.0556, r_hip_pitch: 0.3148, r_knee: 0.7164, r_ankle_pitch: 0.3707,
    r_ankle_roll: -0.0437}
- beat: 14.375
  pose: {head_pan: -0.0005, head_tilt: -0.1575, l_shoulder_pitch: 0.0051, l_shoulder_roll: 0.1676, l_elbow: 0.2461, r_shoulder_pitch: -0.0348, r_shoulder_roll: -0.1538, r_elbow: 0.355, l_hip_yaw: 0.0167,
    l_hip_roll: -0.021, l_hip_pitch: 0.2044, l_knee: 0.704, l_ankle_pitch: 0.4681, l_ankle_roll: 0.0315, r_hip_yaw: 0.0144, r_hip_roll: 0.0531, r_hip_pitch: 0.315, r_knee: 0.7184, r_ankle_pitch: 0.3719,
    r_ankle_roll: -0.0426}
- beat: 14.5
  pose: {head_pan: -0.0031, head_tilt: -0.1605, l_shoulder_pitch: 0.0062, l_shoulder_roll: 0.1599, l_elbow: 0.2462, r_shoulder_pitch: -0.0476, r_shoulder_roll: -0.1645, r_elbow: 0.3817, l_hip_yaw: 0.0166,
    l_hip_roll: -0.0233, l_hip_pitch: 0.2028, l_knee: 0.7029, l_ankle_pitch: 0.468, l_ankle_roll: 0.0326, r_hip_yaw: 0.0142, r_hip_roll: 0.0509, r_hip_pitch: 0.3146, r_knee: 0.7201, r_ankle_pitch: 0.3732,
    r_ankle_roll: -0.0415}
- beat: 14.625
  pose: {head_pan: -0.0063, head_tilt: -0.163, l_shoulder_pitch: 0.0038, l_shoulder_roll: 0.1528, l_elbow: 0.2539, r_shoulder_pitch: -0.0597, r_shoulder_roll: -0.1728, r_elbow: 0.401, l_hip_yaw: 0.0153,
    l_hip_roll: -0.0252, l_hip_pitch: 0.202, l_knee: 0.702, l_ankle_pitch: 0.4676, l_ankle_roll: 0.0336, r_hip_yaw: 0.0129, r_hip_roll: 0.049, r_hip_pitch: 0.3144, r_knee: 0.7212, r_ankle_pitch: 0.3743,
    r_ankle_roll: -0.0406}
- beat: 14.75
  pose: {head_pan: -0.0081, head_tilt: -0.1651, l_shoulder_pitch: -0.002, l_shoulder_roll: 0.1485, l_elbow: 0.263, r_shoulder_pitch: -0.0656, r_shoulder_roll: -0.1743, r_elbow: 0.4073, l_hip_yaw: 0.0149,
    l_hip_roll: -0.0279, l_hip_pitch: 0.2004, l_knee: 0.7003, l_ankle_pitch: 0.467, l_ankle_roll: 0.0346, r_hip_yaw: 0.0125, r_hip_roll: 0.0462, r_hip_pitch: 0.3145, r_knee: 0.7234, r_ankle_pitch: 0.376,
    r_ankle_roll: -0.0396}
- beat: 14.875
  pose: {head_pan: -0.0086, head_tilt: -0.1669, l_shoulder_pitch: -0.0079, l_shoulder_roll: 0.1475, l_elbow: 0.2707, r_shoulder_pitch: -0.0681, r_shoulder_roll: -0.1749, r_elbow: 0.4103, l_hip_yaw: 0.0159,
    l_hip_roll: -0.03, l_hip_pitch: 0.1982, l_knee: 0.6989, l_ankle_pitch: 0.467, l_ankle_roll: 0.0353, r_hip_yaw: 0.0134, r_hip_roll: 0.0441, r_hip_pitch: 0.3144, r_knee: 0.7255, r_ankle_pitch: 0.3774,
    r_ankle_roll: -0.0389}
- beat: 15
  pose: {head_pan: -0.0088, head_tilt: -0.1682, l_shoulder_pitch: -0.0122, l_shoulder_roll: 0.1475, l_elbow: 0.2762, r_shoulder_pitch: -0.0695, r_shoulder_roll: -0.1757, r_elbow: 0.4124, l_hip_yaw: 0.0169,
    l_hip_roll: -0.0313, l_hip_pitch: 0.1966, l_knee: 0.6981, l_ankle_pitch: 0.4671, l_ankle_roll: 0.0357, r_hip_yaw: 0.0143, r_hip_roll: 0.0429, r_hip_pitch: 0.3141, r_knee: 0.7268, r_ankle_pitch: 0.3783,
    r_ankle_roll: -0.0385}
- beat: 15.125
  pose: {head_pan: -0.0089, head_tilt: -0.1698, l_shoulder_pitch: -0.0178, l_shoulder_roll: 0.1479, l_elbow: 0.2821, r_shoulder_pitch: -0.0709, r_shoulder_roll: -0.177, r_elbow: 0.4144, l_hip_yaw: 0.0185,
    l_hip_roll: -0.0324, l_hip_pitch: 0.1943, l_knee: 0.6973, l_ankle_pitch: 0.4676, l_ankle_roll: 0.0361, r_hip_yaw: 0.0159, r_hip_roll: 0.0418, r_hip_pitch: 0.3135, r_knee: 0.7283, r_ankle_pitch: 0.3794,
    r_ankle_roll: -0.0381}
- beat: 15.25
  pose: {head_pan: -0.0088, head_tilt: -0.1725, l_shoulder_pitch: -0.0279, l_shoulder_roll: 0.1487, l_elbow: 0.2915, r_shoulder_pitch: -0.0725, r_shoulder_roll: -0.1796, r_elbow: 0.4163, l_hip_yaw: 0.0218,
    l_hip_roll: -0.0343, l_hip_pitch: 0.19, l_knee: 0.6961, l_ankle_pitch: 0.4688, l_ankle_roll: 0.0367, r_hip_yaw: 0.0191, r_hip_roll: 0.0399, r_hip_pitch: 0.3123, r_knee: 0.7311, r_ankle_pitch: 0.3814,
    r_ankle_roll: -0.0375}
- beat: 15.375
  pose: {head_pan: -0.0082, head_tilt: -0.1771, l_shoulder_pitch: -0.0435, l_shoulder_roll: 0.1481, l_elbow: 0.3011, r_shoulder_pitch: -0.0718, r_shoulder_roll: -0.1837, r_elbow: 0.4122, l_hip_yaw: 0.0283,
    l_hip_roll: -0.0378, l_hip_pitch: 0.182, l_knee: 0.6937, l_ankle_pitch: 0.4708, l_ankle_roll: 0.0379, r_hip_yaw: 0.0253, r_hip_roll: 0.0363, r_hip_pitch: 0.3102, r_knee: 0.7363, r_ankle_pitch: 0.385,
    r_ankle_roll: -0.0363}
- beat: 15.5
  pose: {head_pan: -0.0064, head_tilt: -0.1826, l_shoulder_pitch: -0.0534, l_shoulder_roll: 0.1458, l_elbow: 0.2991, r_shoulder_pitch: -0.0662, r_shoulder_roll: -0.1897, r_elbow: 0.402, l_hip_yaw: 0.0364,
    l_hip_roll: -0.0432, l_hip_pitch: 0.1729, l_knee: 0.6901, l_ankle_pitch: 0.4723, l_ankle_roll: 0.0397, r_hip_yaw: 0.0331, r_hip_roll: 0.0309, r_hip_pitch: 0.3091, r_knee: 0.7432, r_ankle_pitch: 0.3891,
    r_ankle_roll: -0.0345}
- beat: 15.625
  pose: {head_pan: -0.0054, head_tilt: -0.1855, l_shoulder_pitch: -0.0544, l_shoulder_roll: 0.147, l_elbow: 0.2966, r_shoulder_pitch: -0.0618, r_shoulder_roll: -0.1988, r_elbow: 0.3964, l_hip_yaw: 0.041,
    l_hip_roll: -0.0479, l_hip_pitch: 0.1687, l_knee: 0.6869, l_ankle_pitch: 0.4719, l_ankle_roll: 0.0413, r_hip_yaw: 0.0376, r_hip_roll: 0.0261, r_hip_pitch: 0.3104, r_knee: 0.7478, r_ankle_pitch: 0.3912,
    r_ankle_roll: -0.0328}
- beat: 15.75
  pose: {head_pan: -0.005, head_tilt: -0.1853, l_shoulder_pitch: -0.0512, l_shoulder_roll: 0.1471, l_elbow: 0.3024, r_shoulder_pitch: -0.0588, r_shoulder_roll: -0.2048, r_elbow: 0.3899, l_hip_yaw: 0.041,
    l_hip_roll: -0.0521, l_hip_pitch: 0.1694, l_knee: 0.6841, l_ankle_pitch: 0.4697, l_ankle_roll: 0.0428, r_hip_yaw: 0.0377, r_hip_roll: 0.0219, r_hip_pitch: 0.3136, r_knee: 0.7502, r_ankle_pitch: 0.3917,
    r_ankle_roll: -0.0313}
- beat: 15.875
  pose: {head_pan: -0.0049, head_tilt: -0.1846, l_shoulder_pitch: -0.0479, l_shoulder_roll: 0.1464, l_elbow: 0.3094, r_shoulder_pitch: -0.0568, r_shoulder_roll: -0.2071, r_elbow: 0.3857, l_hip_yaw: 0.0402,
    l_hip_roll: -0.0547, l_hip_pitch: 0.1709, l_knee: 0.6824, l_ankle_pitch: 0.4678, l_ankle_roll: 0.0437, r_hip_yaw: 0.037, r_hip_roll: 0.0193, r_hip_pitch: 0.3161, r_knee: 0.7513, r_ankle_pitch: 0.3916,
    r_ankle_roll: -0.0304}
- beat: 16
  pose: {head_pan: -0.005, head_tilt: -0.184, l_shoulder_pitch: -0.0458, l_shoulder_roll: 0.146, l_elbow: 0.3144, r_shoulder_pitch: -0.0554, r_shoulder_roll: -0.208, r_elbow: 0.3834, l_hip_yaw: 0.0396,
    l_hip_roll: -0.056, l_hip_pitch: 0.172, l_knee: 0.6815, l_ankle_pitch: 0.4667, l_ankle_roll: 0.0441, r_hip_yaw: 0.0365, r_hip_roll: 0.018, r_hip_pitch: 0.3176, r_knee: 0.7518, r_ankle_pitch: 0.3914,
    r_ankle_roll: -0.0299}
