# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_045_048
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 45-48, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.108, head_tilt: -0.1011, l_shoulder_pitch: 0.6, l_shoulder_roll: 0.1486, l_elbow: 1.2521, r_shoulder_pitch: 1.0749, r_shoulder_roll: -0.3682, r_elbow: 1.9239, l_hip_yaw: 0.2055, l_hip_roll: 0.0127,
    l_hip_pitch: 0.816, l_knee: 0.8914, l_ankle_pitch: 0.4378, l_ankle_roll: 0.0049, r_hip_yaw: 0.2089, r_hip_roll: 0.0217, r_hip_pitch: 0.8754, r_knee: 0.3842, r_ankle_pitch: -0.1286, r_ankle_roll: -0.0047}
- beat: 0.125
  pose: {head_pan: -0.1069, head_tilt: -0.0996, l_shoulder_pitch: 0.5986, l_shoulder_roll: 0.1511, l_elbow: 1.247, r_shoulder_pitch: 1.0737, r_shoulder_roll: -0.365, r_elbow: 1.9224, l_hip_yaw: 0.2029,
    l_hip_roll: 0.0113, l_hip_pitch: 0.8177, l_knee: 0.8894, l_ankle_pitch: 0.4357, l_ankle_roll: 0.0054, r_hip_yaw: 0.2064, r_hip_roll: 0.0205, r_hip_pitch: 0.8771, r_knee: 0.384, r_ankle_pitch: -0.129,
    r_ankle_roll: -0.0045}
- beat: 0.25
  pose: {head_pan: -0.1064, head_tilt: -0.0968, l_shoulder_pitch: 0.5984, l_shoulder_roll: 0.1546, l_elbow: 1.2388, r_shoulder_pitch: 1.0701, r_shoulder_roll: -0.3594, r_elbow: 1.92, l_hip_yaw: 0.1972,
    l_hip_roll: 0.0101, l_hip_pitch: 0.8229, l_knee: 0.8869, l_ankle_pitch: 0.4317, l_ankle_roll: 0.0057, r_hip_yaw: 0.2009, r_hip_roll: 0.0197, r_hip_pitch: 0.8811, r_knee: 0.383, r_ankle_pitch: -0.1304,
    r_ankle_roll: -0.0046}
- beat: 0.375
  pose: {head_pan: -0.1075, head_tilt: -0.093, l_shoulder_pitch: 0.5999, l_shoulder_roll: 0.1566, l_elbow: 1.2287, r_shoulder_pitch: 1.0642, r_shoulder_roll: -0.354, r_elbow: 1.9168, l_hip_yaw: 0.1864,
    l_hip_roll: 0.0107, l_hip_pitch: 0.834, l_knee: 0.884, l_ankle_pitch: 0.4247, l_ankle_roll: 0.0055, r_hip_yaw: 0.1905, r_hip_roll: 0.021, r_hip_pitch: 0.8884, r_knee: 0.3806, r_ankle_pitch: -0.133,
    r_ankle_roll: -0.0055}
- beat: 0.5
  pose: {head_pan: -0.1092, head_tilt: -0.0892, l_shoulder_pitch: 0.6, l_shoulder_roll: 0.1542, l_elbow: 1.2249, r_shoulder_pitch: 1.0662, r_shoulder_roll: -0.3535, r_elbow: 1.9154, l_hip_yaw: 0.173, l_hip_roll: 0.0138,
    l_hip_pitch: 0.8497, l_knee: 0.8822, l_ankle_pitch: 0.4166, l_ankle_roll: 0.0045, r_hip_yaw: 0.1774, r_hip_roll: 0.0248, r_hip_pitch: 0.8978, r_knee: 0.377, r_ankle_pitch: -0.1366, r_ankle_roll: -0.0074}
- beat: 0.625
  pose: {head_pan: -0.1109, head_tilt: -0.0851, l_shoulder_pitch: 0.6017, l_shoulder_roll: 0.1464, l_elbow: 1.228, r_shoulder_pitch: 1.0737, r_shoulder_roll: -0.3612, r_elbow: 1.9201, l_hip_yaw: 0.1596,
    l_hip_roll: 0.0199, l_hip_pitch: 0.8636, l_knee: 0.8813, l_ankle_pitch: 0.4095, l_ankle_roll: 0.0025, r_hip_yaw: 0.1644, r_hip_roll: 0.0316, r_hip_pitch: 0.9049, r_knee: 0.374, r_ankle_pitch: -0.139,
    r_ankle_roll: -0.0101}
- beat: 0.75
  pose: {head_pan: -0.1121, head_tilt: -0.0817, l_shoulder_pitch: 0.604, l_shoulder_roll: 0.1362, l_elbow: 1.2318, r_shoulder_pitch: 1.0785, r_shoulder_roll: -0.3723, r_elbow: 1.9259, l_hip_yaw: 0.1484,
    l_hip_roll: 0.0258, l_hip_pitch: 0.8698, l_knee: 0.8793, l_ankle_pitch: 0.4045, l_ankle_roll: 0.0007, r_hip_yaw: 0.1535, r_hip_roll: 0.038, r_hip_pitch: 0.9071, r_knee: 0.3733, r_ankle_pitch: -0.1386,
    r_ankle_roll: -0.0125}
- beat: 0.875
  pose: {head_pan: -0.1127, head_tilt: -0.0803, l_shoulder_pitch: 0.6042, l_shoulder_roll: 0.1299, l_elbow: 1.2329, r_shoulder_pitch: 1.0795, r_shoulder_roll: -0.3788, r_elbow: 1.9276, l_hip_yaw: 0.1418,
    l_hip_roll: 0.0297, l_hip_pitch: 0.8704, l_knee: 0.8773, l_ankle_pitch: 0.4021, l_ankle_roll: -0.0005, r_hip_yaw: 0.147, r_hip_roll: 0.0422, r_hip_pitch: 0.9063, r_knee: 0.3738, r_ankle_pitch: -0.137,
    r_ankle_roll: -0.014}
- beat: 1
  pose: {head_pan: -0.1129, head_tilt: -0.0799, l_shoulder_pitch: 0.6038, l_shoulder_roll: 0.1266, l_elbow: 1.2331, r_shoulder_pitch: 1.0792, r_shoulder_roll: -0.3819, r_elbow: 1.9278, l_hip_yaw: 0.1381,
    l_hip_roll: 0.0319, l_hip_pitch: 0.8697, l_knee: 0.8759, l_ankle_pitch: 0.4009, l_ankle_roll: -0.0012, r_hip_yaw: 0.1434, r_hip_roll: 0.0445, r_hip_pitch: 0.9051, r_knee: 0.3744, r_ankle_pitch: -0.1357,
    r_ankle_roll: -0.0149}
- beat: 1.125
  pose: {head_pan: -0.1128, head_tilt: -0.08, l_shoulder_pitch: 0.6025, l_shoulder_roll: 0.1238, l_elbow: 1.2322, r_shoulder_pitch: 1.078, r_shoulder_roll: -0.384, r_elbow: 1.9274, l_hip_yaw: 0.1347, l_hip_roll: 0.0336,
    l_hip_pitch: 0.8675, l_knee: 0.8739, l_ankle_pitch: 0.3999, l_ankle_roll: -0.0018, r_hip_yaw: 0.14, r_hip_roll: 0.0463, r_hip_pitch: 0.9032, r_knee: 0.3755, r_ankle_pitch: -0.1339, r_ankle_roll: -0.0156}
- beat: 1.25
  pose: {head_pan: -0.1116, head_tilt: -0.0806, l_shoulder_pitch: 0.5999, l_shoulder_roll: 0.1186, l_elbow: 1.2288, r_shoulder_pitch: 1.0748, r_shoulder_roll: -0.3868, r_elbow: 1.9267, l_hip_yaw: 0.1286,
    l_hip_roll: 0.0348, l_hip_pitch: 0.8624, l_knee: 0.8689, l_ankle_pitch: 0.3977, l_ankle_roll: -0.0021, r_hip_yaw: 0.134, r_hip_roll: 0.0478, r_hip_pitch: 0.8998, r_knee: 0.378, r_ankle_pitch: -0.1305,
    r_ankle_roll: -0.0162}
- beat: 1.375
  pose: {head_pan: -0.1069, head_tilt: -0.0812, l_shoulder_pitch: 0.596, l_shoulder_roll: 0.1043, l_elbow: 1.2174, r_shoulder_pitch: 1.0666, r_shoulder_roll: -0.3921, r_elbow: 1.9269, l_hip_yaw: 0.1156,
    l_hip_roll: 0.0309, l_hip_pitch: 0.8514, l_knee: 0.8545, l_ankle_pitch: 0.3907, l_ankle_roll: -0.0004, r_hip_yaw: 0.1212, r_hip_roll: 0.0445, r_hip_pitch: 0.8954, r_knee: 0.3834, r_ankle_pitch: -0.1242,
    r_ankle_roll: -0.0151}
- beat: 1.5
  pose: {head_pan: -0.0997, head_tilt: -0.0796, l_shoulder_pitch: 0.5908, l_shoulder_roll: 0.0763, l_elbow: 1.2057, r_shoulder_pitch: 1.0549, r_shoulder_roll: -0.4038, r_elbow: 1.9263, l_hip_yaw: 0.0921,
    l_hip_roll: 0.0235, l_hip_pitch: 0.8421, l_knee: 0.831, l_ankle_pitch: 0.3761, l_ankle_roll: 0.0028, r_hip_yaw: 0.098, r_hip_roll: 0.0379, r_hip_pitch: 0.8946, r_knee: 0.3899, r_ankle_pitch: -0.1173,
    r_ankle_roll: -0.0128}
- beat: 1.625
  pose: {head_pan: -0.0963, head_tilt: -0.0777, l_shoulder_pitch: 0.5841, l_shoulder_roll: 0.0559, l_elbow: 1.2061, r_shoulder_pitch: 1.0487, r_shoulder_roll: -0.4138, r_elbow: 1.92, l_hip_yaw: 0.0675,
    l_hip_roll: 0.0291, l_hip_pitch: 0.842, l_knee: 0.8167, l_ankle_pitch: 0.3638, l_ankle_roll: 0.0011, r_hip_yaw: 0.0736, r_hip_roll: 0.0441, r_hip_pitch: 0.8944, r_knee: 0.393, r_ankle_pitch: -0.112,
    r_ankle_roll: -0.0151}
- beat: 1.75
  pose: {head_pan: -0.0966, head_tilt: -0.0763, l_shoulder_pitch: 0.5816, l_shoulder_roll: 0.0533, l_elbow: 1.2064, r_shoulder_pitch: 1.051, r_shoulder_roll: -0.4172, r_elbow: 1.9154, l_hip_yaw: 0.0525,
    l_hip_roll: 0.0418, l_hip_pitch: 0.847, l_knee: 0.8148, l_ankle_pitch: 0.3586, l_ankle_roll: -0.0035, r_hip_yaw: 0.0587, r_hip_roll: 0.0569, r_hip_pitch: 0.8935, r_knee: 0.3929, r_ankle_pitch: -0.1095,
    r_ankle_roll: -0.0199}
- beat: 1.875
  pose: {head_pan: -0.0977, head_tilt: -0.0754, l_shoulder_pitch: 0.581, l_shoulder_roll: 0.0582, l_elbow: 1.2051, r_shoulder_pitch: 1.0548, r_shoulder_roll: -0.4164, r_elbow: 1.9146, l_hip_yaw: 0.047,
    l_hip_roll: 0.0515, l_hip_pitch: 0.8531, l_knee: 0.818, l_ankle_pitch: 0.3576, l_ankle_roll: -0.0072, r_hip_yaw: 0.0532, r_hip_roll: 0.0666, r_hip_pitch: 0.8939, r_knee: 0.3912, r_ankle_pitch: -0.1096,
    r_ankle_roll: -0.0235}
- beat: 2
  pose: {head_pan: -0.0985, head_tilt: -0.0749, l_shoulder_pitch: 0.5808, l_shoulder_roll: 0.0625, l_elbow: 1.2039, r_shoulder_pitch: 1.0567, r_shoulder_roll: -0.4152, r_elbow: 1.915, l_hip_yaw: 0.0449,
    l_hip_roll: 0.0575, l_hip_pitch: 0.8577, l_knee: 0.8211, l_ankle_pitch: 0.3576, l_ankle_roll: -0.0095, r_hip_yaw: 0.0512, r_hip_roll: 0.0725, r_hip_pitch: 0.8945, r_knee: 0.3897, r_ankle_pitch: -0.1102,
    r_ankle_roll: -0.0258}
- beat: 2.125
  pose: {head_pan: -0.0993, head_tilt: -0.0743, l_shoulder_pitch: 0.5807, l_shoulder_roll: 0.067, l_elbow: 1.2027, r_shoulder_pitch: 1.058, r_shoulder_roll: -0.4139, r_elbow: 1.9159, l_hip_yaw: 0.0436,
    l_hip_roll: 0.0637, l_hip_pitch: 0.8625, l_knee: 0.8248, l_ankle_pitch: 0.358, l_ankle_roll: -0.0119, r_hip_yaw: 0.0498, r_hip_roll: 0.0785, r_hip_pitch: 0.8952, r_knee: 0.388, r_ankle_pitch: -0.1111,
    r_ankle_roll: -0.028}
- beat: 2.25
  pose: {head_pan: -0.1009, head_tilt: -0.0734, l_shoulder_pitch: 0.5808, l_shoulder_roll: 0.0744, l_elbow: 1.2011, r_shoulder_pitch: 1.0589, r_shoulder_roll: -0.4116, r_elbow: 1.9181, l_hip_yaw: 0.0423,
    l_hip_roll: 0.074, l_hip_pitch: 0.871, l_knee: 0.8317, l_ankle_pitch: 0.3592, l_ankle_roll: -0.0159, r_hip_yaw: 0.0485, r_hip_roll: 0.0886, r_hip_pitch: 0.8966, r_knee: 0.385, r_ankle_pitch: -0.1127,
    r_ankle_roll: -0.0318}
- beat: 2.375
  pose: {head_pan: -0.1029, head_tilt: -0.072, l_shoulder_pitch: 0.5814, l_shoulder_roll: 0.0825, l_elbow: 1.2016, r_shoulder_pitch: 1.0592, r_shoulder_roll: -0.4104, r_elbow: 1.9216, l_hip_yaw: 0.0413,
    l_hip_roll: 0.0887, l_hip_pitch: 0.8825, l_knee: 0.8422, l_ankle_pitch: 0.3615, l_ankle_roll: -0.0215, r_hip_yaw: 0.0474, r_hip_roll: 0.103, r_hip_pitch: 0.8981, r_knee: 0.3808, r_ankle_pitch: -0.1149,
    r_ankle_roll: -0.037}
- beat: 2.5
  pose: {head_pan: -0.1034, head_tilt: -0.0709, l_shoulder_pitch: 0.5811, l_shoulder_roll: 0.0844, l_elbow: 1.207, r_shoulder_pitch: 1.0644, r_shoulder_roll: -0.4147, r_elbow: 1.9255, l_hip_yaw: 0.0399,
    l_hip_roll: 0.0995, l_hip_pitch: 0.8874, l_knee: 0.8488, l_ankle_pitch: 0.3636, l_ankle_roll: -0.0255, r_hip_yaw: 0.0459, r_hip_roll: 0.1135, r_hip_pitch: 0.8968, r_knee: 0.3792, r_ankle_pitch: -0.1147,
    r_ankle_roll: -0.0407}
- beat: 2.625
  pose: {head_pan: -0.1011, head_tilt: -0.071, l_shoulder_pitch: 0.5782, l_shoulder_roll: 0.0776, l_elbow: 1.2154, r_shoulder_pitch: 1.0767, r_shoulder_roll: -0.4189, r_elbow: 1.9287, l_hip_yaw: 0.0391,
    l_hip_roll: 0.0957, l_hip_pitch: 0.8781, l_knee: 0.8446, l_ankle_pitch: 0.364, l_ankle_roll: -0.0239, r_hip_yaw: 0.0451, r_hip_roll: 0.1098, r_hip_pitch: 0.8919, r_knee: 0.3826, r_ankle_pitch: -0.1112,
    r_ankle_roll: -0.0392}
- beat: 2.75
  pose: {head_pan: -0.0974, head_tilt: -0.0708, l_shoulder_pitch: 0.5763, l_shoulder_roll: 0.0722, l_elbow: 1.2231, r_shoulder_pitch: 1.0865, r_shoulder_roll: -0.4136, r_elbow: 1.9295, l_hip_yaw: 0.0416,
    l_hip_roll: 0.0828, l_hip_pitch: 0.8664, l_knee: 0.8365, l_ankle_pitch: 0.3633, l_ankle_roll: -0.0191, r_hip_yaw: 0.0477, r_hip_roll: 0.0973, r_hip_pitch: 0.8893, r_knee: 0.3865, r_ankle_pitch: -0.1089,
    r_ankle_roll: -0.0347}
- beat: 2.875
  pose: {head_pan: -0.0949, head_tilt: -0.0691, l_shoulder_pitch: 0.5784, l_shoulder_roll: 0.0716, l_elbow: 1.2271, r_shoulder_pitch: 1.09, r_shoulder_roll: -0.4058, r_elbow: 1.9289, l_hip_yaw: 0.0445,
    l_hip_roll: 0.0732, l_hip_pitch: 0.8622, l_knee: 0.8317, l_ankle_pitch: 0.3622, l_ankle_roll: -0.0156, r_hip_yaw: 0.0506, r_hip_roll: 0.0879, r_hip_pitch: 0.8905, r_knee: 0.3878, r_ankle_pitch: -0.1094,
    r_ankle_roll: -0.0315}
- beat: 3
  pose: {head_pan: -0.0932, head_tilt: -0.0674, l_shoulder_pitch: 0.5818, l_shoulder_roll: 0.0727, l_elbow: 1.228, r_shoulder_pitch: 1.0902, r_shoulder_roll: -0.3996, r_elbow: 1.9274, l_hip_yaw: 0.0463,
    l_hip_roll: 0.0678, l_hip_pitch: 0.8622, l_knee: 0.8296, l_ankle_pitch: 0.3612, l_ankle_roll: -0.0137, r_hip_yaw: 0.0524, r_hip_roll: 0.0826, r_hip_pitch: 0.8928, r_knee: 0.3878, r_ankle_pitch: -0.1107,
    r_ankle_roll: -0.0297}
- beat: 3.125
  pose: {head_pan: -0.0915, head_tilt: -0.0655, l_shoulder_pitch: 0.5862, l_shoulder_roll: 0.0744, l_elbow: 1.2281, r_shoulder_pitch: 1.0898, r_shoulder_roll: -0.3929, r_elbow: 1.9253, l_hip_yaw: 0.048,
    l_hip_roll: 0.0629, l_hip_pitch: 0.8633, l_knee: 0.8278, l_ankle_pitch: 0.36, l_ankle_roll: -0.012, r_hip_yaw: 0.0542, r_hip_roll: 0.0777, r_hip_pitch: 0.8958, r_knee: 0.3873, r_ankle_pitch: -0.1125,
    r_ankle_roll: -0.0281}
- beat: 3.25
  pose: {head_pan: -0.0888, head_tilt: -0.0621, l_shoulder_pitch: 0.5959, l_shoulder_roll: 0.0778, l_elbow: 1.2255, r_shoulder_pitch: 1.0877, r_shoulder_roll: -0.381, r_elbow: 1.9199, l_hip_yaw: 0.0503,
    l_hip_roll: 0.0562, l_hip_pitch: 0.8686, l_knee: 0.8262, l_ankle_pitch: 0.3575, l_ankle_roll: -0.0097, r_hip_yaw: 0.0567, r_hip_roll: 0.0711, r_hip_pitch: 0.9024, r_knee: 0.3854, r_ankle_pitch: -0.1166,
    r_ankle_roll: -0.0259}
- beat: 3.375
  pose: {head_pan: -0.0866, head_tilt: -0.0581, l_shoulder_pitch: 0.612, l_shoulder_roll: 0.0826, l_elbow: 1.219, r_shoulder_pitch: 1.0824, r_shoulder_roll: -0.3665, r_elbow: 1.9122, l_hip_yaw: 0.0525,
    l_hip_roll: 0.0513, l_hip_pitch: 0.8819, l_knee: 0.8272, l_ankle_pitch: 0.354, l_ankle_roll: -0.0082, r_hip_yaw: 0.059, r_hip_roll: 0.0662, r_hip_pitch: 0.9138, r_knee: 0.3808, r_ankle_pitch: -0.1239,
    r_ankle_roll: -0.0245}
- beat: 3.5
  pose: {head_pan: -0.0875, head_tilt: -0.0552, l_shoulder_pitch: 0.625, l_shoulder_roll: 0.0867, l_elbow: 1.2187, r_shoulder_pitch: 1.0765, r_shoulder_roll: -0.3642, r_elbow: 1.9099, l_hip_yaw: 0.0521,
    l_hip_roll: 0.0545, l_hip_pitch: 0.8999, l_knee: 0.8323, l_ankle_pitch: 0.351, l_ankle_roll: -0.0095, r_hip_yaw: 0.0587, r_hip_roll: 0.0693, r_hip_pitch: 0.9251, r_knee: 0.3749, r_ankle_pitch: -0.1311,
    r_ankle_roll: -0.0257}
- beat: 3.625
  pose: {head_pan: -0.0893, head_tilt: -0.0525, l_shoulder_pitch: 0.6262, l_shoulder_roll: 0.0879, l_elbow: 1.2317, r_shoulder_pitch: 1.0787, r_shoulder_roll: -0.3714, r_elbow: 1.9099, l_hip_yaw: 0.0503,
    l_hip_roll: 0.0604, l_hip_pitch: 0.9125, l_knee: 0.837, l_ankle_pitch: 0.3495, l_ankle_roll: -0.0117, r_hip_yaw: 0.057, r_hip_roll: 0.0752, r_hip_pitch: 0.9315, r_knee: 0.3709, r_ankle_pitch: -0.1351,
    r_ankle_roll: -0.0278}
- beat: 3.75
  pose: {head_pan: -0.0907, head_tilt: -0.0499, l_shoulder_pitch: 0.6215, l_shoulder_roll: 0.0875, l_elbow: 1.2419, r_shoulder_pitch: 1.0874, r_shoulder_roll: -0.376, r_elbow: 1.9099, l_hip_yaw: 0.0517,
    l_hip_roll: 0.0627, l_hip_pitch: 0.9192, l_knee: 0.8409, l_ankle_pitch: 0.3499, l_ankle_roll: -0.0124, r_hip_yaw: 0.0584, r_hip_roll: 0.0773, r_hip_pitch: 0.9349, r_knee: 0.3685, r_ankle_pitch: -0.1377,
    r_ankle_roll: -0.0285}
- beat: 3.875
  pose: {head_pan: -0.0918, head_tilt: -0.0485, l_shoulder_pitch: 0.618, l_shoulder_roll: 0.0876, l_elbow: 1.2441, r_shoulder_pitch: 1.0944, r_shoulder_roll: -0.3774, r_elbow: 1.9102, l_hip_yaw: 0.0549,
    l_hip_roll: 0.0622, l_hip_pitch: 0.923, l_knee: 0.844, l_ankle_pitch: 0.3511, l_ankle_roll: -0.0122, r_hip_yaw: 0.0616, r_hip_roll: 0.0768, r_hip_pitch: 0.9373, r_knee: 0.3669, r_ankle_pitch: -0.1398,
    r_ankle_roll: -0.0282}
- beat: 4
  pose: {head_pan: -0.0926, head_tilt: -0.048, l_shoulder_pitch: 0.6161, l_shoulder_roll: 0.0879, l_elbow: 1.2432, r_shoulder_pitch: 1.0986, r_shoulder_roll: -0.3776, r_elbow: 1.9104, l_hip_yaw: 0.0579,
    l_hip_roll: 0.0611, l_hip_pitch: 0.9252, l_knee: 0.8462, l_ankle_pitch: 0.3522, l_ankle_roll: -0.0118, r_hip_yaw: 0.0646, r_hip_roll: 0.0756, r_hip_pitch: 0.9389, r_knee: 0.3658, r_ankle_pitch: -0.1414,
    r_ankle_roll: -0.0278}
- beat: 4.125
  pose: {head_pan: -0.0934, head_tilt: -0.0477, l_shoulder_pitch: 0.6144, l_shoulder_roll: 0.0884, l_elbow: 1.2412, r_shoulder_pitch: 1.1027, r_shoulder_roll: -0.3776, r_elbow: 1.9106, l_hip_yaw: 0.0614,
    l_hip_roll: 0.0594, l_hip_pitch: 0.9275, l_knee: 0.8485, l_ankle_pitch: 0.3535, l_ankle_roll: -0.0111, r_hip_yaw: 0.0681, r_hip_roll: 0.0739, r_hip_pitch: 0.9407, r_knee: 0.3647, r_ankle_pitch: -0.1431,
    r_ankle_roll: -0.0271}
- beat: 4.25
  pose: {head_pan: -0.095, head_tilt: -0.048, l_shoulder_pitch: 0.612, l_shoulder_roll: 0.0892, l_elbow: 1.2349, r_shoulder_pitch: 1.109, r_shoulder_roll: -0.3773, r_elbow: 1.9115, l_hip_yaw: 0.0689, l_hip_roll: 0.0547,
    l_hip_pitch: 0.9313, l_knee: 0.8527, l_ankle_pitch: 0.356, l_ankle_roll: -0.0094, r_hip_yaw: 0.0756, r_hip_roll: 0.0691, r_hip_pitch: 0.9444, r_knee: 0.3627, r_ankle_pitch: -0.1467, r_ankle_roll: -0.0252}
- beat: 4.375
  pose: {head_pan: -0.0977, head_tilt: -0.05, l_shoulder_pitch: 0.6099, l_shoulder_roll: 0.0908, l_elbow: 1.2238, r_shoulder_pitch: 1.1159, r_shoulder_roll: -0.3775, r_elbow: 1.9137, l_hip_yaw: 0.0823,
    l_hip_roll: 0.0449, l_hip_pitch: 0.9371, l_knee: 0.8592, l_ankle_pitch: 0.3604, l_ankle_roll: -0.0057, r_hip_yaw: 0.089, r_hip_roll: 0.0591, r_hip_pitch: 0.9508, r_knee: 0.3593, r_ankle_pitch: -0.1528,
    r_ankle_roll: -0.0214}
- beat: 4.5
  pose: {head_pan: -0.0996, head_tilt: -0.0531, l_shoulder_pitch: 0.612, l_shoulder_roll: 0.0947, l_elbow: 1.2166, r_shoulder_pitch: 1.1157, r_shoulder_roll: -0.3786, r_elbow: 1.9153, l_hip_yaw: 0.0967,
    l_hip_roll: 0.0342, l_hip_pitch: 0.9417, l_knee: 0.8659, l_ankle_pitch: 0.3654, l_ankle_roll: -0.0017, r_hip_yaw: 0.1033, r_hip_roll: 0.0482, r_hip_pitch: 0.9566, r_knee: 0.3563, r_ankle_pitch: -0.1588,
    r_ankle_roll: -0.0171}
- beat: 4.625
  pose: {head_pan: -0.0987, head_tilt: -0.0554, l_shoulder_pitch: 0.6182, l_shoulder_roll: 0.0988, l_elbow: 1.217, r_shoulder_pitch: 1.1104, r_shoulder_roll: -0.3777, r_elbow: 1.9138, l_hip_yaw: 0.1043,
    l_hip_roll: 0.0295, l_hip_pitch: 0.9379, l_knee: 0.8684, l_ankle_pitch: 0.3693, l_ankle_roll: 0.0, r_hip_yaw: 0.1108, r_hip_roll: 0.0432, r_hip_pitch: 0.955, r_knee: 0.3568, r_ankle_pitch: -0.1592,
    r_ankle_roll: -0.0152}
- beat: 4.75
  pose: {head_pan: -0.0975, head_tilt: -0.0569, l_shoulder_pitch: 0.6212, l_shoulder_roll: 0.0995, l_elbow: 1.2193, r_shoulder_pitch: 1.107, r_shoulder_roll: -0.377, r_elbow: 1.9132, l_hip_yaw: 0.1053,
    l_hip_roll: 0.03, l_hip_pitch: 0.9269, l_knee: 0.8667, l_ankle_pitch: 0.3719, l_ankle_roll: -0.0002, r_hip_yaw: 0.1116, r_hip_roll: 0.0437, r_hip_pitch: 0.9472, r_knee: 0.3601, r_ankle_pitch: -0.1548,
    r_ankle_roll: -0.0153}
- beat: 4.875
  pose: {head_pan: -0.0971, head_tilt: -0.0576, l_shoulder_pitch: 0.6215, l_shoulder_roll: 0.1, l_elbow: 1.2202, r_shoulder_pitch: 1.1055, r_shoulder_roll: -0.3767, r_elbow: 1.9134, l_hip_yaw: 0.1039, l_hip_roll: 0.0327,
    l_hip_pitch: 0.9176, l_knee: 0.8649, l_ankle_pitch: 0.3734, l_ankle_roll: -0.0012, r_hip_yaw: 0.1102, r_hip_roll: 0.0465, r_hip_pitch: 0.9399, r_knee: 0.3632, r_ankle_pitch: -0.1502, r_ankle_roll: -0.0164}
- beat: 5
  pose: {head_pan: -0.097, head_tilt: -0.058, l_shoulder_pitch: 0.6215, l_shoulder_roll: 0.1005, l_elbow: 1.2202, r_shoulder_pitch: 1.1043, r_shoulder_roll: -0.3766, r_elbow: 1.9135, l_hip_yaw: 0.1026,
    l_hip_roll: 0.0352, l_hip_pitch: 0.9118, l_knee: 0.8638, l_ankle_pitch: 0.3744, l_ankle_roll: -0.0022, r_hip_yaw: 0.1088, r_hip_roll: 0.0491, r_hip_pitch: 0.935, r_knee: 0.3652, r_ankle_pitch: -0.1472,
    r_ankle_roll: -0.0173}
- beat: 5.125
  pose: {head_pan: -0.097, head_tilt: -0.0583, l_shoulder_pitch: 0.6219, l_shoulder_roll: 0.1014, l_elbow: 1.2191, r_shoulder_pitch: 1.1025, r_shoulder_roll: -0.3767, r_elbow: 1.9134, l_hip_yaw: 0.1006,
    l_hip_roll: 0.0387, l_hip_pitch: 0.9061, l_knee: 0.8628, l_ankle_pitch: 0.3752, l_ankle_roll: -0.0034, r_hip_yaw: 0.1067, r_hip_roll: 0.0526, r_hip_pitch: 0.9299, r_knee: 0.3672, r_ankle_pitch: -0.1439,
    r_ankle_roll: -0.0186}
- beat: 5.25
  pose: {head_pan: -0.0972, head_tilt: -0.0587, l_shoulder_pitch: 0.6246, l_shoulder_roll: 0.1032, l_elbow: 1.2149, r_shoulder_pitch: 1.0973, r_shoulder_roll: -0.3776, r_elbow: 1.9126, l_hip_yaw: 0.0961,
    l_hip_roll: 0.0459, l_hip_pitch: 0.8978, l_knee: 0.8616, l_ankle_pitch: 0.3763, l_ankle_roll: -0.0061, r_hip_yaw: 0.1022, r_hip_roll: 0.0599, r_hip_pitch: 0.9215, r_knee: 0.3703, r_ankle_pitch: -0.1385,
    r_ankle_roll: -0.0213}
- beat: 5.375
  pose: {head_pan: -0.0982, head_tilt: -0.0586, l_shoulder_pitch: 0.6374, l_shoulder_roll: 0.1067, l_elbow: 1.1989, r_shoulder_pitch: 1.083, r_shoulder_roll: -0.3823, r_elbow: 1.9085, l_hip_yaw: 0.087,
    l_hip_roll: 0.0591, l_hip_pitch: 0.8908, l_knee: 0.8611, l_ankle_pitch: 0.3764, l_ankle_roll: -0.011, r_hip_yaw: 0.0931, r_hip_roll: 0.0731, r_hip_pitch: 0.9119, r_knee: 0.3734, r_ankle_pitch: -0.132,
    r_ankle_roll: -0.0262}
- beat: 5.5
  pose: {head_pan: -0.1016, head_tilt: -0.0582, l_shoulder_pitch: 0.6641, l_shoulder_roll: 0.1101, l_elbow: 1.1669, r_shoulder_pitch: 1.0577, r_shoulder_roll: -0.3944, r_elbow: 1.9032, l_hip_yaw: 0.0779,
    l_hip_roll: 0.0774, l_hip_pitch: 0.8968, l_knee: 0.8667, l_ankle_pitch: 0.376, l_ankle_roll: -0.0177, r_hip_yaw: 0.0839, r_hip_roll: 0.0912, r_hip_pitch: 0.9088, r_knee: 0.3722, r_ankle_pitch: -0.1299,
    r_ankle_roll: -0.0328}
- beat: 5.625
  pose: {head_pan: -0.1044, head_tilt: -0.0588, l_shoulder_pitch: 0.6852, l_shoulder_roll: 0.1093, l_elbow: 1.1454, r_shoulder_pitch: 1.0306, r_shoulder_roll: -0.4145, r_elbow: 1.9042, l_hip_yaw: 0.0712,
    l_hip_roll: 0.0969, l_hip_pitch: 0.9116, l_knee: 0.8766, l_ankle_pitch: 0.3759, l_ankle_roll: -0.0247, r_hip_yaw: 0.0771, r_hip_roll: 0.1104, r_hip_pitch: 0.9111, r_knee: 0.368, r_ankle_pitch: -0.1315,
    r_ankle_roll: -0.0394}
- beat: 5.75
  pose: {head_pan: -0.1044, head_tilt: -0.059, l_shoulder_pitch: 0.685, l_shoulder_roll: 0.106, l_elbow: 1.1514, r_shoulder_pitch: 1.0194, r_shoulder_roll: -0.4298, r_elbow: 1.9069, l_hip_yaw: 0.0673, l_hip_roll: 0.1087,
    l_hip_pitch: 0.9202, l_knee: 0.8824, l_ankle_pitch: 0.3761, l_ankle_roll: -0.0289, r_hip_yaw: 0.0732, r_hip_roll: 0.1219, r_hip_pitch: 0.9123, r_knee: 0.3657, r_ankle_pitch: -0.1321, r_ankle_roll: -0.0433}
- beat: 5.875
  pose: {head_pan: -0.1041, head_tilt: -0.0589, l_shoulder_pitch: 0.6772, l_shoulder_roll: 0.1036, l_elbow: 1.161, r_shoulder_pitch: 1.0178, r_shoulder_roll: -0.4366, r_elbow: 1.9098, l_hip_yaw: 0.0654,
    l_hip_roll: 0.1147, l_hip_pitch: 0.9225, l_knee: 0.8848, l_ankle_pitch: 0.3766, l_ankle_roll: -0.031, r_hip_yaw: 0.0712, r_hip_roll: 0.1277, r_hip_pitch: 0.9115, r_knee: 0.3651, r_ankle_pitch: -0.1314,
    r_ankle_roll: -0.0453}
- beat: 6
  pose: {head_pan: -0.104, head_tilt: -0.059, l_shoulder_pitch: 0.6714, l_shoulder_roll: 0.1021, l_elbow: 1.1662, r_shoulder_pitch: 1.018, r_shoulder_roll: -0.4399, r_elbow: 1.9121, l_hip_yaw: 0.0641, l_hip_roll: 0.118,
    l_hip_pitch: 0.9227, l_knee: 0.8858, l_ankle_pitch: 0.377, l_ankle_roll: -0.0322, r_hip_yaw: 0.0698, r_hip_roll: 0.1309, r_hip_pitch: 0.9103, r_knee: 0.3651, r_ankle_pitch: -0.1306, r_ankle_roll: -0.0463}
- beat: 6.125
  pose: {head_pan: -0.1037, head_tilt: -0.059, l_shoulder_pitch: 0.6656, l_shoulder_roll: 0.1004, l_elbow: 1.1696, r_shoulder_pitch: 1.0193, r_shoulder_roll: -0.4426, r_elbow: 1.9152, l_hip_yaw: 0.0624,
    l_hip_roll: 0.121, l_hip_pitch: 0.9216, l_knee: 0.886, l_ankle_pitch: 0.3773, l_ankle_roll: -0.0333, r_hip_yaw: 0.0681, r_hip_roll: 0.1338, r_hip_pitch: 0.9085, r_knee: 0.3656, r_ankle_pitch: -0.1292,
    r_ankle_roll: -0.0473}
- beat: 6.25
  pose: {head_pan: -0.1034, head_tilt: -0.0589, l_shoulder_pitch: 0.6566, l_shoulder_roll: 0.097, l_elbow: 1.1727, r_shoulder_pitch: 1.0231, r_shoulder_roll: -0.4466, r_elbow: 1.9206, l_hip_yaw: 0.0585,
    l_hip_roll: 0.1254, l_hip_pitch: 0.9181, l_knee: 0.8851, l_ankle_pitch: 0.3775, l_ankle_roll: -0.0348, r_hip_yaw: 0.0641, r_hip_roll: 0.1382, r_hip_pitch: 0.9045, r_knee: 0.367, r_ankle_pitch: -0.1263,
    r_ankle_roll: -0.0488}
- beat: 6.375
  pose: {head_pan: -0.1033, head_tilt: -0.0588, l_shoulder_pitch: 0.6457, l_shoulder_roll: 0.0895, l_elbow: 1.1711, r_shoulder_pitch: 1.0319, r_shoulder_roll: -0.4515, r_elbow: 1.9262, l_hip_yaw: 0.0498,
    l_hip_roll: 0.1309, l_hip_pitch: 0.909, l_knee: 0.8805, l_ankle_pitch: 0.3765, l_ankle_roll: -0.0367, r_hip_yaw: 0.0553, r_hip_roll: 0.1436, r_hip_pitch: 0.8963, r_knee: 0.3706, r_ankle_pitch: -0.12,
    r_ankle_roll: -0.0506}
- beat: 6.5
  pose: {head_pan: -0.1062, head_tilt: -0.0612, l_shoulder_pitch: 0.6299, l_shoulder_roll: 0.0786, l_elbow: 1.1695, r_shoulder_pitch: 1.043, r_shoulder_roll: -0.4541, r_elbow: 1.9238, l_hip_yaw: 0.0377,
    l_hip_roll: 0.1364, l_hip_pitch: 0.8922, l_knee: 0.8726, l_ankle_pitch: 0.3755, l_ankle_roll: -0.0386, r_hip_yaw: 0.043, r_hip_roll: 0.1492, r_hip_pitch: 0.8828, r_knee: 0.3771, r_ankle_pitch: -0.1099,
    r_ankle_roll: -0.0524}
- beat: 6.625
  pose: {head_pan: -0.1155, head_tilt: -0.0724, l_shoulder_pitch: 0.5993, l_shoulder_roll: 0.0776, l_elbow: 1.1767, r_shoulder_pitch: 1.0506, r_shoulder_roll: -0.4427, r_elbow: 1.9099, l_hip_yaw: 0.0327,
    l_hip_roll: 0.147, l_hip_pitch: 0.8707, l_knee: 0.8727, l_ankle_pitch: 0.3822, l_ankle_roll: -0.0425, r_hip_yaw: 0.0377, r_hip_roll: 0.1594, r_hip_pitch: 0.8629, r_knee: 0.3838, r_ankle_pitch: -0.0981,
    r_ankle_roll: -0.0559}
- beat: 6.75
  pose: {head_pan: -0.1251, head_tilt: -0.0869, l_shoulder_pitch: 0.5684, l_shoulder_roll: 0.089, l_elbow: 1.184, r_shoulder_pitch: 1.0523, r_shoulder_roll: -0.4212, r_elbow: 1.8961, l_hip_yaw: 0.0356,
    l_hip_roll: 0.1614, l_hip_pitch: 0.8515, l_knee: 0.8812, l_ankle_pitch: 0.3946, l_ankle_roll: -0.0481, r_hip_yaw: 0.0401, r_hip_roll: 0.1731, r_hip_pitch: 0.8423, r_knee: 0.3887, r_ankle_pitch: -0.0879,
    r_ankle_roll: -0.0607}
- beat: 6.875
  pose: {head_pan: -0.1302, head_tilt: -0.0952, l_shoulder_pitch: 0.5544, l_shoulder_roll: 0.0983, l_elbow: 1.1854, r_shoulder_pitch: 1.0506, r_shoulder_roll: -0.4092, r_elbow: 1.892, l_hip_yaw: 0.0371,
    l_hip_roll: 0.1723, l_hip_pitch: 0.84, l_knee: 0.8876, l_ankle_pitch: 0.4028, l_ankle_roll: -0.0523, r_hip_yaw: 0.0413, r_hip_roll: 0.1835, r_hip_pitch: 0.8289, r_knee: 0.3916, r_ankle_pitch: -0.0814,
    r_ankle_roll: -0.0643}
- beat: 7
  pose: {head_pan: -0.1324, head_tilt: -0.0987, l_shoulder_pitch: 0.5507, l_shoulder_roll: 0.1029, l_elbow: 1.1838, r_shoulder_pitch: 1.0485, r_shoulder_roll: -0.4053, r_elbow: 1.8922, l_hip_yaw: 0.0366,
    l_hip_roll: 0.179, l_hip_pitch: 0.8341, l_knee: 0.8909, l_ankle_pitch: 0.4068, l_ankle_roll: -0.0549, r_hip_yaw: 0.0407, r_hip_roll: 0.1899, r_hip_pitch: 0.8216, r_knee: 0.3932, r_ankle_pitch: -0.0777,
    r_ankle_roll: -0.0665}
- beat: 7.125
  pose: {head_pan: -0.1341, head_tilt: -0.1013, l_shoulder_pitch: 0.5491, l_shoulder_roll: 0.1065, l_elbow: 1.1816, r_shoulder_pitch: 1.0464, r_shoulder_roll: -0.4034, r_elbow: 1.8933, l_hip_yaw: 0.0355,
    l_hip_roll: 0.1853, l_hip_pitch: 0.8288, l_knee: 0.8937, l_ankle_pitch: 0.4102, l_ankle_roll: -0.0574, r_hip_yaw: 0.0394, r_hip_roll: 0.1959, r_hip_pitch: 0.8149, r_knee: 0.3946, r_ankle_pitch: -0.0742,
    r_ankle_roll: -0.0686}
- beat: 7.25
  pose: {head_pan: -0.1358, head_tilt: -0.1033, l_shoulder_pitch: 0.5508, l_shoulder_roll: 0.1096, l_elbow: 1.1775, r_shoulder_pitch: 1.0432, r_shoulder_roll: -0.4046, r_elbow: 1.8968, l_hip_yaw: 0.0322,
    l_hip_roll: 0.1943, l_hip_pitch: 0.8214, l_knee: 0.8967, l_ankle_pitch: 0.4142, l_ankle_roll: -0.0608, r_hip_yaw: 0.0359, r_hip_roll: 0.2045, r_hip_pitch: 0.8055, r_knee: 0.3969, r_ankle_pitch: -0.069,
    r_ankle_roll: -0.0715}
- beat: 7.375
  pose: {head_pan: -0.1357, head_tilt: -0.1018, l_shoulder_pitch: 0.5548, l_shoulder_roll: 0.109, l_elbow: 1.1782, r_shoulder_pitch: 1.0416, r_shoulder_roll: -0.4118, r_elbow: 1.9037, l_hip_yaw: 0.0277,
    l_hip_roll: 0.2017, l_hip_pitch: 0.8144, l_knee: 0.8981, l_ankle_pitch: 0.4168, l_ankle_roll: -0.0634, r_hip_yaw: 0.0311, r_hip_roll: 0.2115, r_hip_pitch: 0.7972, r_knee: 0.3992, r_ankle_pitch: -0.0641,
    r_ankle_roll: -0.0738}
- beat: 7.5
  pose: {head_pan: -0.1324, head_tilt: -0.0971, l_shoulder_pitch: 0.5536, l_shoulder_roll: 0.1088, l_elbow: 1.1883, r_shoulder_pitch: 1.0381, r_shoulder_roll: -0.4141, r_elbow: 1.91, l_hip_yaw: 0.0296,
    l_hip_roll: 0.202, l_hip_pitch: 0.8147, l_knee: 0.8994, l_ankle_pitch: 0.4179, l_ankle_roll: -0.0635, r_hip_yaw: 0.033, r_hip_roll: 0.2117, r_hip_pitch: 0.7973, r_knee: 0.3988, r_ankle_pitch: -0.0645,
    r_ankle_roll: -0.0738}
- beat: 7.625
  pose: {head_pan: -0.1294, head_tilt: -0.0949, l_shoulder_pitch: 0.5499, l_shoulder_roll: 0.1088, l_elbow: 1.1848, r_shoulder_pitch: 1.0254, r_shoulder_roll: -0.4084, r_elbow: 1.908, l_hip_yaw: 0.036,
    l_hip_roll: 0.1993, l_hip_pitch: 0.816, l_knee: 0.9016, l_ankle_pitch: 0.4198, l_ankle_roll: -0.0625, r_hip_yaw: 0.0395, r_hip_roll: 0.2091, r_hip_pitch: 0.7993, r_knee: 0.3978, r_ankle_pitch: -0.0665,
    r_ankle_roll: -0.0729}
- beat: 7.75
  pose: {head_pan: -0.1304, head_tilt: -0.0964, l_shoulder_pitch: 0.542, l_shoulder_roll: 0.1058, l_elbow: 1.1744, r_shoulder_pitch: 1.0199, r_shoulder_roll: -0.404, r_elbow: 1.9018, l_hip_yaw: 0.0429,
    l_hip_roll: 0.1953, l_hip_pitch: 0.8108, l_knee: 0.9027, l_ankle_pitch: 0.4234, l_ankle_roll: -0.0608, r_hip_yaw: 0.0464, r_hip_roll: 0.2053, r_hip_pitch: 0.7972, r_knee: 0.3987, r_ankle_pitch: -0.0662,
    r_ankle_roll: -0.0714}
- beat: 7.875
  pose: {head_pan: -0.1325, head_tilt: -0.0985, l_shoulder_pitch: 0.5354, l_shoulder_roll: 0.1052, l_elbow: 1.1658, r_shoulder_pitch: 1.0214, r_shoulder_roll: -0.3999, r_elbow: 1.8956, l_hip_yaw: 0.0491,
    l_hip_roll: 0.1917, l_hip_pitch: 0.8043, l_knee: 0.9033, l_ankle_pitch: 0.4269, l_ankle_roll: -0.0594, r_hip_yaw: 0.0526, r_hip_roll: 0.2018, r_hip_pitch: 0.7939, r_knee: 0.4002, r_ankle_pitch: -0.0652,
    r_ankle_roll: -0.0701}
- beat: 8
  pose: {head_pan: -0.1338, head_tilt: -0.0999, l_shoulder_pitch: 0.5319, l_shoulder_roll: 0.1063, l_elbow: 1.1594, r_shoulder_pitch: 1.0244, r_shoulder_roll: -0.3963, r_elbow: 1.8914, l_hip_yaw: 0.0536,
    l_hip_roll: 0.1889, l_hip_pitch: 0.7991, l_knee: 0.9036, l_ankle_pitch: 0.4294, l_ankle_roll: -0.0583, r_hip_yaw: 0.0571, r_hip_roll: 0.199, r_hip_pitch: 0.7914, r_knee: 0.4014, r_ankle_pitch: -0.0644,
    r_ankle_roll: -0.0691}
- beat: 8.125
  pose: {head_pan: -0.135, head_tilt: -0.1013, l_shoulder_pitch: 0.529, l_shoulder_roll: 0.1083, l_elbow: 1.1523, r_shoulder_pitch: 1.0287, r_shoulder_roll: -0.3919, r_elbow: 1.8871, l_hip_yaw: 0.0587,
    l_hip_roll: 0.1856, l_hip_pitch: 0.7933, l_knee: 0.9036, l_ankle_pitch: 0.4321, l_ankle_roll: -0.0571, r_hip_yaw: 0.0622, r_hip_roll: 0.1958, r_hip_pitch: 0.7887, r_knee: 0.4028, r_ankle_pitch: -0.0635,
    r_ankle_roll: -0.0679}
- beat: 8.25
  pose: {head_pan: -0.1361, head_tilt: -0.1033, l_shoulder_pitch: 0.5286, l_shoulder_roll: 0.1152, l_elbow: 1.1374, r_shoulder_pitch: 1.0414, r_shoulder_roll: -0.3825, r_elbow: 1.8814, l_hip_yaw: 0.0687,
    l_hip_roll: 0.178, l_hip_pitch: 0.7815, l_knee: 0.9027, l_ankle_pitch: 0.4369, l_ankle_roll: -0.0544, r_hip_yaw: 0.0722, r_hip_roll: 0.1885, r_hip_pitch: 0.7838, r_knee: 0.4057, r_ankle_pitch: -0.0618,
    r_ankle_roll: -0.0655}
- beat: 8.375
  pose: {head_pan: -0.1351, head_tilt: -0.1058, l_shoulder_pitch: 0.5442, l_shoulder_roll: 0.1382, l_elbow: 1.1066, r_shoulder_pitch: 1.0781, r_shoulder_roll: -0.3635, r_elbow: 1.877, l_hip_yaw: 0.0868,
    l_hip_roll: 0.1619, l_hip_pitch: 0.7586, l_knee: 0.8983, l_ankle_pitch: 0.4438, l_ankle_roll: -0.049, r_hip_yaw: 0.0903, r_hip_roll: 0.1728, r_hip_pitch: 0.7753, r_knee: 0.4118, r_ankle_pitch: -0.0588,
    r_ankle_roll: -0.0604}
- beat: 8.5
  pose: {head_pan: -0.1282, head_tilt: -0.1096, l_shoulder_pitch: 0.6111, l_shoulder_roll: 0.2099, l_elbow: 1.0601, r_shoulder_pitch: 1.1722, r_shoulder_roll: -0.3297, r_elbow: 1.8844, l_hip_yaw: 0.1123,
    l_hip_roll: 0.1381, l_hip_pitch: 0.7234, l_knee: 0.8884, l_ankle_pitch: 0.4516, l_ankle_roll: -0.042, r_hip_yaw: 0.1157, r_hip_roll: 0.1493, r_hip_pitch: 0.763, r_knee: 0.4219, r_ankle_pitch: -0.0541,
    r_ankle_roll: -0.0536}
- beat: 8.625
  pose: {head_pan: -0.1174, head_tilt: -0.1152, l_shoulder_pitch: 0.7352, l_shoulder_roll: 0.3263, l_elbow: 1.0458, r_shoulder_pitch: 1.3264, r_shoulder_roll: -0.2897, r_elbow: 1.92, l_hip_yaw: 0.1362,
    l_hip_roll: 0.1159, l_hip_pitch: 0.6904, l_knee: 0.8766, l_ankle_pitch: 0.4565, l_ankle_roll: -0.0367, r_hip_yaw: 0.1393, r_hip_roll: 0.1271, r_hip_pitch: 0.7528, r_knee: 0.4319, r_ankle_pitch: -0.0502,
    r_ankle_roll: -0.0483}
- beat: 8.75
  pose: {head_pan: -0.109, head_tilt: -0.1209, l_shoulder_pitch: 0.8716, l_shoulder_roll: 0.4231, l_elbow: 1.0612, r_shoulder_pitch: 1.4695, r_shoulder_roll: -0.2628, r_elbow: 1.9415, l_hip_yaw: 0.1482,
    l_hip_roll: 0.0976, l_hip_pitch: 0.671, l_knee: 0.8641, l_ankle_pitch: 0.4552, l_ankle_roll: -0.0323, r_hip_yaw: 0.1512, r_hip_roll: 0.1089, r_hip_pitch: 0.7497, r_knee: 0.4391, r_ankle_pitch: -0.0481,
    r_ankle_roll: -0.044}
- beat: 8.875
  pose: {head_pan: -0.1047, head_tilt: -0.1259, l_shoulder_pitch: 0.9676, l_shoulder_roll: 0.4767, l_elbow: 1.0734, r_shoulder_pitch: 1.5529, r_shoulder_roll: -0.2509, r_elbow: 1.942, l_hip_yaw: 0.1524,
    l_hip_roll: 0.0851, l_hip_pitch: 0.6606, l_knee: 0.8543, l_ankle_pitch: 0.4523, l_ankle_roll: -0.029, r_hip_yaw: 0.1554, r_hip_roll: 0.0965, r_hip_pitch: 0.7493, r_knee: 0.4436, r_ankle_pitch: -0.0467,
    r_ankle_roll: -0.0407}
- beat: 9
  pose: {head_pan: -0.1027, head_tilt: -0.1298, l_shoulder_pitch: 1.0255, l_shoulder_roll: 0.504, l_elbow: 1.0796, r_shoulder_pitch: 1.5961, r_shoulder_roll: -0.2468, r_elbow: 1.94, l_hip_yaw: 0.1536, l_hip_roll: 0.0776,
    l_hip_pitch: 0.654, l_knee: 0.8477, l_ankle_pitch: 0.4502, l_ankle_roll: -0.0268, r_hip_yaw: 0.1567, r_hip_roll: 0.0891, r_hip_pitch: 0.7488, r_knee: 0.4468, r_ankle_pitch: -0.0453, r_ankle_roll: -0.0387}
- beat: 9.125
  pose: {head_pan: -0.101, head_tilt: -0.1344, l_shoulder_pitch: 1.0836, l_shoulder_roll: 0.5274, l_elbow: 1.0846, r_shoulder_pitch: 1.6335, r_shoulder_roll: -0.2455, r_elbow: 1.9374, l_hip_yaw: 0.1539,
    l_hip_roll: 0.0701, l_hip_pitch: 0.6466, l_knee: 0.8406, l_ankle_pitch: 0.448, l_ankle_roll: -0.0245, r_hip_yaw: 0.157, r_hip_roll: 0.0818, r_hip_pitch: 0.7478, r_knee: 0.4505, r_ankle_pitch: -0.0431,
    r_ankle_roll: -0.0366}
- beat: 9.25
  pose: {head_pan: -0.0986, head_tilt: -0.1434, l_shoulder_pitch: 1.1794, l_shoulder_roll: 0.5557, l_elbow: 1.0905, r_shoulder_pitch: 1.6825, r_shoulder_roll: -0.2505, r_elbow: 1.9343, l_hip_yaw: 0.1515,
    l_hip_roll: 0.0576, l_hip_pitch: 0.6307, l_knee: 0.8264, l_ankle_pitch: 0.4438, l_ankle_roll: -0.0204, r_hip_yaw: 0.1546, r_hip_roll: 0.0697, r_hip_pitch: 0.7438, r_knee: 0.4587, r_ankle_pitch: -0.0368,
    r_ankle_roll: -0.0329}
- beat: 9.375
  pose: {head_pan: -0.094, head_tilt: -0.1575, l_shoulder_pitch: 1.305, l_shoulder_roll: 0.5775, l_elbow: 1.0961, r_shoulder_pitch: 1.7306, r_shoulder_roll: -0.2681, r_elbow: 1.9325, l_hip_yaw: 0.1421,
    l_hip_roll: 0.036, l_hip_pitch: 0.5959, l_knee: 0.7979, l_ankle_pitch: 0.4361, l_ankle_roll: -0.0127, r_hip_yaw: 0.1451, r_hip_roll: 0.0489, r_hip_pitch: 0.7322, r_knee: 0.4779, r_ankle_pitch: -0.0201,
    r_ankle_roll: -0.026}
- beat: 9.5
  pose: {head_pan: -0.0883, head_tilt: -0.1698, l_shoulder_pitch: 1.3724, l_shoulder_roll: 0.5847, l_elbow: 1.1004, r_shoulder_pitch: 1.7568, r_shoulder_roll: -0.2879, r_elbow: 1.9333, l_hip_yaw: 0.1273,
    l_hip_roll: 0.0058, l_hip_pitch: 0.5428, l_knee: 0.757, l_ankle_pitch: 0.4262, l_ankle_roll: -0.0016, r_hip_yaw: 0.1303, r_hip_roll: 0.0196, r_hip_pitch: 0.714, r_knee: 0.5098, r_ankle_pitch: 0.0079,
    r_ankle_roll: -0.0158}
- beat: 9.625
  pose: {head_pan: -0.0874, head_tilt: -0.1745, l_shoulder_pitch: 1.3672, l_shoulder_roll: 0.5844, l_elbow: 1.097, r_shoulder_pitch: 1.7671, r_shoulder_roll: -0.298, r_elbow: 1.9388, l_hip_yaw: 0.1151,
    l_hip_roll: -0.0215, l_hip_pitch: 0.496, l_knee: 0.7221, l_ankle_pitch: 0.4183, l_ankle_roll: 0.0083, r_hip_yaw: 0.1179, r_hip_roll: -0.0071, r_hip_pitch: 0.6988, r_knee: 0.5411, r_ankle_pitch: 0.0344,
    r_ankle_roll: -0.0064}
- beat: 9.75
  pose: {head_pan: -0.0882, head_tilt: -0.1766, l_shoulder_pitch: 1.3481, l_shoulder_roll: 0.5806, l_elbow: 1.0897, r_shoulder_pitch: 1.7743, r_shoulder_roll: -0.3018, r_elbow: 1.946, l_hip_yaw: 0.1059,
    l_hip_roll: -0.0385, l_hip_pitch: 0.4662, l_knee: 0.7009, l_ankle_pitch: 0.4137, l_ankle_roll: 0.0144, r_hip_yaw: 0.1086, r_hip_roll: -0.0238, r_hip_pitch: 0.6891, r_knee: 0.5634, r_ankle_pitch: 0.0532,
    r_ankle_roll: -0.0005}
- beat: 9.875
  pose: {head_pan: -0.0887, head_tilt: -0.1774, l_shoulder_pitch: 1.3337, l_shoulder_roll: 0.5766, l_elbow: 1.0871, r_shoulder_pitch: 1.7781, r_shoulder_roll: -0.3034, r_elbow: 1.9517, l_hip_yaw: 0.0993,
    l_hip_roll: -0.0469, l_hip_pitch: 0.45, l_knee: 0.69, l_ankle_pitch: 0.4113, l_ankle_roll: 0.0174, r_hip_yaw: 0.1019, r_hip_roll: -0.0321, r_hip_pitch: 0.6834, r_knee: 0.5764, r_ankle_pitch: 0.0643,
    r_ankle_roll: 0.0023}
- beat: 10
  pose: {head_pan: -0.089, head_tilt: -0.1776, l_shoulder_pitch: 1.3253, l_shoulder_roll: 0.574, l_elbow: 1.0868, r_shoulder_pitch: 1.7799, r_shoulder_roll: -0.3042, r_elbow: 1.9555, l_hip_yaw: 0.0953,
    l_hip_roll: -0.0512, l_hip_pitch: 0.4413, l_knee: 0.6843, l_ankle_pitch: 0.4102, l_ankle_roll: 0.0189, r_hip_yaw: 0.0978, r_hip_roll: -0.0363, r_hip_pitch: 0.68, r_knee: 0.5836, r_ankle_pitch: 0.0706,
    r_ankle_roll: 0.0038}
- beat: 10.125
  pose: {head_pan: -0.0893, head_tilt: -0.1774, l_shoulder_pitch: 1.3181, l_shoulder_roll: 0.5718, l_elbow: 1.088, r_shoulder_pitch: 1.7807, r_shoulder_roll: -0.3047, r_elbow: 1.9594, l_hip_yaw: 0.0915,
    l_hip_roll: -0.0542, l_hip_pitch: 0.4341, l_knee: 0.68, l_ankle_pitch: 0.4094, l_ankle_roll: 0.02, r_hip_yaw: 0.0939, r_hip_roll: -0.0392, r_hip_pitch: 0.6769, r_knee: 0.5897, r_ankle_pitch: 0.0761,
    r_ankle_roll: 0.0048}
- beat: 10.25
  pose: {head_pan: -0.0898, head_tilt: -0.177, l_shoulder_pitch: 1.3085, l_shoulder_roll: 0.5687, l_elbow: 1.0914, r_shoulder_pitch: 1.7802, r_shoulder_roll: -0.3051, r_elbow: 1.9655, l_hip_yaw: 0.0856,
    l_hip_roll: -0.0572, l_hip_pitch: 0.4242, l_knee: 0.6747, l_ankle_pitch: 0.4086, l_ankle_roll: 0.0211, r_hip_yaw: 0.088, r_hip_roll: -0.042, r_hip_pitch: 0.6719, r_knee: 0.5977, r_ankle_pitch: 0.0838,
    r_ankle_roll: 0.0057}
- beat: 10.375
  pose: {head_pan: -0.0904, head_tilt: -0.1763, l_shoulder_pitch: 1.3005, l_shoulder_roll: 0.5673, l_elbow: 1.1009, r_shoulder_pitch: 1.7743, r_shoulder_roll: -0.3036, r_elbow: 1.9717, l_hip_yaw: 0.0795,
    l_hip_roll: -0.0555, l_hip_pitch: 0.418, l_knee: 0.6732, l_ankle_pitch: 0.409, l_ankle_roll: 0.0205, r_hip_yaw: 0.0819, r_hip_roll: -0.0401, r_hip_pitch: 0.6664, r_knee: 0.602, r_ankle_pitch: 0.0893,
    r_ankle_roll: 0.0048}
- beat: 10.5
  pose: {head_pan: -0.0906, head_tilt: -0.1767, l_shoulder_pitch: 1.2937, l_shoulder_roll: 0.5745, l_elbow: 1.1202, r_shoulder_pitch: 1.7656, r_shoulder_roll: -0.2991, r_elbow: 1.973, l_hip_yaw: 0.0779,
    l_hip_roll: -0.0464, l_hip_pitch: 0.4258, l_knee: 0.6798, l_ankle_pitch: 0.4106, l_ankle_roll: 0.0171, r_hip_yaw: 0.0804, r_hip_roll: -0.0308, r_hip_pitch: 0.666, r_knee: 0.5946, r_ankle_pitch: 0.085,
    r_ankle_roll: 0.0013}
- beat: 10.625
  pose: {head_pan: -0.0902, head_tilt: -0.1795, l_shoulder_pitch: 1.2821, l_shoulder_roll: 0.5869, l_elbow: 1.1395, r_shoulder_pitch: 1.7642, r_shoulder_roll: -0.2961, r_elbow: 1.9727, l_hip_yaw: 0.0809,
    l_hip_roll: -0.0364, l_hip_pitch: 0.4411, l_knee: 0.6894, l_ankle_pitch: 0.4121, l_ankle_roll: 0.0134, r_hip_yaw: 0.0835, r_hip_roll: -0.0208, r_hip_pitch: 0.6704, r_knee: 0.5818, r_ankle_pitch: 0.075,
    r_ankle_roll: -0.0024}
- beat: 10.75
  pose: {head_pan: -0.0893, head_tilt: -0.1832, l_shoulder_pitch: 1.2689, l_shoulder_roll: 0.5905, l_elbow: 1.1473, r_shoulder_pitch: 1.7666, r_shoulder_roll: -0.2961, r_elbow: 1.9746, l_hip_yaw: 0.0829,
    l_hip_roll: -0.0321, l_hip_pitch: 0.448, l_knee: 0.6939, l_ankle_pitch: 0.4129, l_ankle_roll: 0.0119, r_hip_yaw: 0.0855, r_hip_roll: -0.0165, r_hip_pitch: 0.6727, r_knee: 0.5761, r_ankle_pitch: 0.0704,
    r_ankle_roll: -0.0039}
- beat: 10.875
  pose: {head_pan: -0.0882, head_tilt: -0.1857, l_shoulder_pitch: 1.2579, l_shoulder_roll: 0.5888, l_elbow: 1.1511, r_shoulder_pitch: 1.7678, r_shoulder_roll: -0.2956, r_elbow: 1.9763, l_hip_yaw: 0.0835,
    l_hip_roll: -0.0323, l_hip_pitch: 0.4473, l_knee: 0.6939, l_ankle_pitch: 0.4132, l_ankle_roll: 0.0119, r_hip_yaw: 0.0861, r_hip_roll: -0.0167, r_hip_pitch: 0.6723, r_knee: 0.5764, r_ankle_pitch: 0.0707,
    r_ankle_roll: -0.0038}
- beat: 11
  pose: {head_pan: -0.0875, head_tilt: -0.187, l_shoulder_pitch: 1.2508, l_shoulder_roll: 0.5873, l_elbow: 1.154, r_shoulder_pitch: 1.7685, r_shoulder_roll: -0.2949, r_elbow: 1.9772, l_hip_yaw: 0.0838,
    l_hip_roll: -0.0334, l_hip_pitch: 0.4449, l_knee: 0.6928, l_ankle_pitch: 0.4134, l_ankle_roll: 0.0124, r_hip_yaw: 0.0864, r_hip_roll: -0.0179, r_hip_pitch: 0.6715, r_knee: 0.5781, r_ankle_pitch: 0.0721,
    r_ankle_roll: -0.0034}
- beat: 11.125
  pose: {head_pan: -0.0869, head_tilt: -0.1882, l_shoulder_pitch: 1.244, l_shoulder_roll: 0.5861, l_elbow: 1.1574, r_shoulder_pitch: 1.7691, r_shoulder_roll: -0.2941, r_elbow: 1.9783, l_hip_yaw: 0.0841,
    l_hip_roll: -0.0351, l_hip_pitch: 0.4416, l_knee: 0.6913, l_ankle_pitch: 0.4136, l_ankle_roll: 0.013, r_hip_yaw: 0.0867, r_hip_roll: -0.0196, r_hip_pitch: 0.6704, r_knee: 0.5804, r_ankle_pitch: 0.0739,
    r_ankle_roll: -0.0027}
- beat: 11.25
  pose: {head_pan: -0.086, head_tilt: -0.1896, l_shoulder_pitch: 1.2342, l_shoulder_roll: 0.5851, l_elbow: 1.1641, r_shoulder_pitch: 1.7698, r_shoulder_roll: -0.2931, r_elbow: 1.9802, l_hip_yaw: 0.085,
    l_hip_roll: -0.0384, l_hip_pitch: 0.435, l_knee: 0.6882, l_ankle_pitch: 0.414, l_ankle_roll: 0.0142, r_hip_yaw: 0.0875, r_hip_roll: -0.0229, r_hip_pitch: 0.6682, r_knee: 0.5849, r_ankle_pitch: 0.0775,
    r_ankle_roll: -0.0015}
- beat: 11.375
  pose: {head_pan: -0.0852, head_tilt: -0.1908, l_shoulder_pitch: 1.2248, l_shoulder_roll: 0.5849, l_elbow: 1.1764, r_shoulder_pitch: 1.7676, r_shoulder_roll: -0.2936, r_elbow: 1.9821, l_hip_yaw: 0.087,
    l_hip_roll: -0.0429, l_hip_pitch: 0.4252, l_knee: 0.6842, l_ankle_pitch: 0.415, l_ankle_roll: 0.0158, r_hip_yaw: 0.0894, r_hip_roll: -0.0276, r_hip_pitch: 0.6647, r_knee: 0.5914, r_ankle_pitch: 0.0827,
    r_ankle_roll: 0.0003}
- beat: 11.5
  pose: {head_pan: -0.0838, head_tilt: -0.191, l_shoulder_pitch: 1.2173, l_shoulder_roll: 0.5871, l_elbow: 1.1944, r_shoulder_pitch: 1.763, r_shoulder_roll: -0.2955, r_elbow: 1.9794, l_hip_yaw: 0.0904,
    l_hip_roll: -0.0472, l_hip_pitch: 0.4168, l_knee: 0.6809, l_ankle_pitch: 0.4162, l_ankle_roll: 0.0174, r_hip_yaw: 0.0928, r_hip_roll: -0.0319, r_hip_pitch: 0.6621, r_knee: 0.5967, r_ankle_pitch: 0.0867,
    r_ankle_roll: 0.002}
- beat: 11.625
  pose: {head_pan: -0.0824, head_tilt: -0.1907, l_shoulder_pitch: 1.2134, l_shoulder_roll: 0.5943, l_elbow: 1.2101, r_shoulder_pitch: 1.7596, r_shoulder_roll: -0.2936, r_elbow: 1.9705, l_hip_yaw: 0.0954,
    l_hip_roll: -0.0492, l_hip_pitch: 0.4143, l_knee: 0.6804, l_ankle_pitch: 0.4173, l_ankle_roll: 0.0181, r_hip_yaw: 0.0977, r_hip_roll: -0.0342, r_hip_pitch: 0.6621, r_knee: 0.5977, r_ankle_pitch: 0.0867,
    r_ankle_roll: 0.0029}
- beat: 11.75
  pose: {head_pan: -0.0819, head_tilt: -0.1898, l_shoulder_pitch: 1.2166, l_shoulder_roll: 0.5986, l_elbow: 1.2168, r_shoulder_pitch: 1.753, r_shoulder_roll: -0.2871, r_elbow: 1.959, l_hip_yaw: 0.1002,
    l_hip_roll: -0.0458, l_hip_pitch: 0.4195, l_knee: 0.6848, l_ankle_pitch: 0.4189, l_ankle_roll: 0.0168, r_hip_yaw: 0.1025, r_hip_roll: -0.0309, r_hip_pitch: 0.6639, r_knee: 0.5922, r_ankle_pitch: 0.0819,
    r_ankle_roll: 0.0017}
- beat: 11.875
  pose: {head_pan: -0.0815, head_tilt: -0.1873, l_shoulder_pitch: 1.217, l_shoulder_roll: 0.597, l_elbow: 1.2222, r_shoulder_pitch: 1.7465, r_shoulder_roll: -0.2808, r_elbow: 1.951, l_hip_yaw: 0.103, l_hip_roll: -0.041,
    l_hip_pitch: 0.4277, l_knee: 0.6902, l_ankle_pitch: 0.4199, l_ankle_roll: 0.0151, r_hip_yaw: 0.1054, r_hip_roll: -0.0261, r_hip_pitch: 0.6664, r_knee: 0.5853, r_ankle_pitch: 0.0761, r_ankle_roll: 0.0001}
- beat: 12
  pose: {head_pan: -0.0813, head_tilt: -0.1838, l_shoulder_pitch: 1.2122, l_shoulder_roll: 0.5934, l_elbow: 1.2291, r_shoulder_pitch: 1.7417, r_shoulder_roll: -0.2761, r_elbow: 1.947, l_hip_yaw: 0.1043,
    l_hip_roll: -0.0372, l_hip_pitch: 0.4356, l_knee: 0.6947, l_ankle_pitch: 0.4202, l_ankle_roll: 0.0138, r_hip_yaw: 0.1067, r_hip_roll: -0.0223, r_hip_pitch: 0.6693, r_knee: 0.5793, r_ankle_pitch: 0.0711,
    r_ankle_roll: -0.0012}
- beat: 12.125
  pose: {head_pan: -0.0813, head_tilt: -0.1788, l_shoulder_pitch: 1.2032, l_shoulder_roll: 0.5881, l_elbow: 1.239, r_shoulder_pitch: 1.7362, r_shoulder_roll: -0.2713, r_elbow: 1.9437, l_hip_yaw: 0.1055,
    l_hip_roll: -0.033, l_hip_pitch: 0.4455, l_knee: 0.6998, l_ankle_pitch: 0.4203, l_ankle_roll: 0.0124, r_hip_yaw: 0.108, r_hip_roll: -0.0181, r_hip_pitch: 0.6731, r_knee: 0.5722, r_ankle_pitch: 0.0651,
    r_ankle_roll: -0.0026}
- beat: 12.25
  pose: {head_pan: -0.0822, head_tilt: -0.1655, l_shoulder_pitch: 1.172, l_shoulder_roll: 0.5727, l_elbow: 1.2666, r_shoulder_pitch: 1.7223, r_shoulder_roll: -0.2629, r_elbow: 1.9403, l_hip_yaw: 0.107,
    l_hip_roll: -0.0248, l_hip_pitch: 0.4688, l_knee: 0.7106, l_ankle_pitch: 0.4196, l_ankle_roll: 0.0097, r_hip_yaw: 0.1096, r_hip_roll: -0.01, r_hip_pitch: 0.683, r_knee: 0.5569, r_ankle_pitch: 0.0517,
    r_ankle_roll: -0.0053}
- beat: 12.375
  pose: {head_pan: -0.0869, head_tilt: -0.1366, l_shoulder_pitch: 1.0857, l_shoulder_roll: 0.5287, l_elbow: 1.3248, r_shoulder_pitch: 1.6742, r_shoulder_roll: -0.2558, r_elbow: 1.9376, l_hip_yaw: 0.1078,
    l_hip_roll: -0.0096, l_hip_pitch: 0.5216, l_knee: 0.7332, l_ankle_pitch: 0.4165, l_ankle_roll: 0.0051, r_hip_yaw: 0.1108, r_hip_roll: 0.0052, r_hip_pitch: 0.7073, r_knee: 0.5257, r_ankle_pitch: 0.0235,
    r_ankle_roll: -0.01}
- beat: 12.5
  pose: {head_pan: -0.0961, head_tilt: -0.1037, l_shoulder_pitch: 0.9496, l_shoulder_roll: 0.4421, l_elbow: 1.3651, r_shoulder_pitch: 1.5425, r_shoulder_roll: -0.2774, r_elbow: 1.9376, l_hip_yaw: 0.1044,
    l_hip_roll: 0.0153, l_hip_pitch: 0.6089, l_knee: 0.7705, l_ankle_pitch: 0.411, l_ankle_roll: -0.0021, r_hip_yaw: 0.1081, r_hip_roll: 0.0299, r_hip_pitch: 0.7484, r_knee: 0.4808, r_ankle_pitch: -0.0181,
    r_ankle_roll: -0.0172}
- beat: 12.625
  pose: {head_pan: -0.1023, head_tilt: -0.0856, l_shoulder_pitch: 0.8241, l_shoulder_roll: 0.3486, l_elbow: 1.3385, r_shoulder_pitch: 1.3715, r_shoulder_roll: -0.3331, r_elbow: 1.9476, l_hip_yaw: 0.0989,
    l_hip_roll: 0.0416, l_hip_pitch: 0.6945, l_knee: 0.8081, l_ankle_pitch: 0.4065, l_ankle_roll: -0.0094, r_hip_yaw: 0.1032, r_hip_roll: 0.056, r_hip_pitch: 0.7894, r_knee: 0.4424, r_ankle_pitch: -0.0539,
    r_ankle_roll: -0.0244}
- beat: 12.75
  pose: {head_pan: -0.1041, head_tilt: -0.0783, l_shoulder_pitch: 0.73, l_shoulder_roll: 0.2809, l_elbow: 1.2973, r_shoulder_pitch: 1.2435, r_shoulder_roll: -0.3818, r_elbow: 1.9533, l_hip_yaw: 0.0985,
    l_hip_roll: 0.0567, l_hip_pitch: 0.7477, l_knee: 0.8318, l_ankle_pitch: 0.405, l_ankle_roll: -0.0132, r_hip_yaw: 0.1032, r_hip_roll: 0.0708, r_hip_pitch: 0.8166, r_knee: 0.4208, r_ankle_pitch: -0.0746,
    r_ankle_roll: -0.028}
- beat: 12.875
  pose: {head_pan: -0.1052, head_tilt: -0.0743, l_shoulder_pitch: 0.675, l_shoulder_roll: 0.2413, l_elbow: 1.2688, r_shoulder_pitch: 1.1645, r_shoulder_roll: -0.4082, r_elbow: 1.9445, l_hip_yaw: 0.1006,
    l_hip_roll: 0.063, l_hip_pitch: 0.775, l_knee: 0.8441, l_ankle_pitch: 0.4049, l_ankle_roll: -0.0144, r_hip_yaw: 0.1054, r_hip_roll: 0.0769, r_hip_pitch: 0.8315, r_knee: 0.4101, r_ankle_pitch: -0.0851,
    r_ankle_roll: -0.0291}
- beat: 13
  pose: {head_pan: -0.1061, head_tilt: -0.0716, l_shoulder_pitch: 0.6456, l_shoulder_roll: 0.2192, l_elbow: 1.2509, r_shoulder_pitch: 1.1166, r_shoulder_roll: -0.4216, r_elbow: 1.9338, l_hip_yaw: 0.1024,
    l_hip_roll: 0.0659, l_hip_pitch: 0.7896, l_knee: 0.8507, l_ankle_pitch: 0.4051, l_ankle_roll: -0.0149, r_hip_yaw: 0.1073, r_hip_roll: 0.0795, r_hip_pitch: 0.8397, r_knee: 0.4045, r_ankle_pitch: -0.0908,
    r_ankle_roll: -0.0294}
- beat: 13.125
  pose: {head_pan: -0.1072, head_tilt: -0.0687, l_shoulder_pitch: 0.6181, l_shoulder_roll: 0.198, l_elbow: 1.2325, r_shoulder_pitch: 1.068, r_shoulder_roll: -0.4337, r_elbow: 1.9206, l_hip_yaw: 0.1044,
    l_hip_roll: 0.0682, l_hip_pitch: 0.8035, l_knee: 0.8569, l_ankle_pitch: 0.4053, l_ankle_roll: -0.0151, r_hip_yaw: 0.1094, r_hip_roll: 0.0818, r_hip_pitch: 0.8477, r_knee: 0.3993, r_ankle_pitch: -0.0962,
    r_ankle_roll: -0.0296}
- beat: 13.25
  pose: {head_pan: -0.1097, head_tilt: -0.0632, l_shoulder_pitch: 0.5782, l_shoulder_roll: 0.1667, l_elbow: 1.2018, r_shoulder_pitch: 0.9896, r_shoulder_roll: -0.4512, r_elbow: 1.9015, l_hip_yaw: 0.1086,
    l_hip_roll: 0.0715, l_hip_pitch: 0.8244, l_knee: 0.8667, l_ankle_pitch: 0.4062, l_ankle_roll: -0.0155, r_hip_yaw: 0.1137, r_hip_roll: 0.0848, r_hip_pitch: 0.86, r_knee: 0.3915, r_ankle_pitch: -0.1042,
    r_ankle_roll: -0.0297}
- beat: 13.375
  pose: {head_pan: -0.114, head_tilt: -0.0547, l_shoulder_pitch: 0.5246, l_shoulder_roll: 0.1262, l_elbow: 1.1637, r_shoulder_pitch: 0.8889, r_shoulder_roll: -0.4771, r_elbow: 1.888, l_hip_yaw: 0.1158,
    l_hip_roll: 0.0761, l_hip_pitch: 0.8511, l_knee: 0.8804, l_ankle_pitch: 0.4087, l_ankle_roll: -0.0161, r_hip_yaw: 0.1209, r_hip_roll: 0.0889, r_hip_pitch: 0.8755, r_knee: 0.3815, r_ankle_pitch: -0.1142,
    r_ankle_roll: -0.0299}
- beat: 13.5
  pose: {head_pan: -0.1163, head_tilt: -0.0486, l_shoulder_pitch: 0.4714, l_shoulder_roll: 0.0887, l_elbow: 1.1495, r_shoulder_pitch: 0.8121, r_shoulder_roll: -0.5102, r_elbow: 1.8887, l_hip_yaw: 0.121,
    l_hip_roll: 0.0803, l_hip_pitch: 0.8663, l_knee: 0.8898, l_ankle_pitch: 0.412, l_ankle_roll: -0.0165, r_hip_yaw: 0.1261, r_hip_roll: 0.0927, r_hip_pitch: 0.8837, r_knee: 0.3758, r_ankle_pitch: -0.1189,
    r_ankle_roll: -0.03}
- beat: 13.625
  pose: {head_pan: -0.1148, head_tilt: -0.05, l_shoulder_pitch: 0.44, l_shoulder_roll: 0.0718, l_elbow: 1.1586, r_shoulder_pitch: 0.7872, r_shoulder_roll: -0.532, r_elbow: 1.8917, l_hip_yaw: 0.12, l_hip_roll: 0.0832,
    l_hip_pitch: 0.8607, l_knee: 0.8895, l_ankle_pitch: 0.4143, l_ankle_roll: -0.017, r_hip_yaw: 0.1251, r_hip_roll: 0.0956, r_hip_pitch: 0.8788, r_knee: 0.3775, r_ankle_pitch: -0.1152, r_ankle_roll: -0.0304}
- beat: 13.75
  pose: {head_pan: -0.1145, head_tilt: -0.0546, l_shoulder_pitch: 0.4421, l_shoulder_roll: 0.0752, l_elbow: 1.1605, r_shoulder_pitch: 0.7967, r_shoulder_roll: -0.5293, r_elbow: 1.8883, l_hip_yaw: 0.1182,
    l_hip_roll: 0.0891, l_hip_pitch: 0.8522, l_knee: 0.8899, l_ankle_pitch: 0.4168, l_ankle_roll: -0.0192, r_hip_yaw: 0.1231, r_hip_roll: 0.1015, r_hip_pitch: 0.8705, r_knee: 0.3803, r_ankle_pitch: -0.1106,
    r_ankle_roll: -0.0325}
- beat: 13.875
  pose: {head_pan: -0.1152, head_tilt: -0.0579, l_shoulder_pitch: 0.456, l_shoulder_roll: 0.0822, l_elbow: 1.1562, r_shoulder_pitch: 0.8095, r_shoulder_roll: -0.5187, r_elbow: 1.8847, l_hip_yaw: 0.1175,
    l_hip_roll: 0.0961, l_hip_pitch: 0.8494, l_knee: 0.8931, l_ankle_pitch: 0.4191, l_ankle_roll: -0.022, r_hip_yaw: 0.1223, r_hip_roll: 0.1083, r_hip_pitch: 0.8655, r_knee: 0.3811, r_ankle_pitch: -0.1086,
    r_ankle_roll: -0.0351}
- beat: 14
  pose: {head_pan: -0.1156, head_tilt: -0.0597, l_shoulder_pitch: 0.4668, l_shoulder_roll: 0.0869, l_elbow: 1.1529, r_shoulder_pitch: 0.8175, r_shoulder_roll: -0.5112, r_elbow: 1.8829, l_hip_yaw: 0.1171,
    l_hip_roll: 0.1009, l_hip_pitch: 0.8488, l_knee: 0.8958, l_ankle_pitch: 0.4206, l_ankle_roll: -0.0239, r_hip_yaw: 0.1219, r_hip_roll: 0.113, r_hip_pitch: 0.863, r_knee: 0.3812, r_ankle_pitch: -0.1077,
    r_ankle_roll: -0.0369}
- beat: 14.125
  pose: {head_pan: -0.1159, head_tilt: -0.0609, l_shoulder_pitch: 0.4787, l_shoulder_roll: 0.0917, l_elbow: 1.15, r_shoulder_pitch: 0.8248, r_shoulder_roll: -0.5035, r_elbow: 1.8819, l_hip_yaw: 0.1168,
    l_hip_roll: 0.1059, l_hip_pitch: 0.8491, l_knee: 0.8988, l_ankle_pitch: 0.4219, l_ankle_roll: -0.0259, r_hip_yaw: 0.1215, r_hip_roll: 0.1178, r_hip_pitch: 0.861, r_knee: 0.3811, r_ankle_pitch: -0.1072,
    r_ankle_roll: -0.0387}
- beat: 14.25
  pose: {head_pan: -0.1159, head_tilt: -0.0619, l_shoulder_pitch: 0.498, l_shoulder_roll: 0.0993, l_elbow: 1.1476, r_shoulder_pitch: 0.8351, r_shoulder_roll: -0.4913, r_elbow: 1.8818, l_hip_yaw: 0.1164,
    l_hip_roll: 0.1133, l_hip_pitch: 0.8506, l_knee: 0.9036, l_ankle_pitch: 0.4238, l_ankle_roll: -0.0289, r_hip_yaw: 0.121, r_hip_roll: 0.1251, r_hip_pitch: 0.8589, r_knee: 0.3806, r_ankle_pitch: -0.107,
    r_ankle_roll: -0.0415}
- beat: 14.375
  pose: {head_pan: -0.1145, head_tilt: -0.061, l_shoulder_pitch: 0.5212, l_shoulder_roll: 0.1087, l_elbow: 1.1489, r_shoulder_pitch: 0.8427, r_shoulder_roll: -0.4743, r_elbow: 1.8826, l_hip_yaw: 0.1165,
    l_hip_roll: 0.1206, l_hip_pitch: 0.8552, l_knee: 0.9091, l_ankle_pitch: 0.4251, l_ankle_roll: -0.032, r_hip_yaw: 0.121, r_hip_roll: 0.1321, r_hip_pitch: 0.8589, r_knee: 0.3791, r_ankle_pitch: -0.108,
    r_ankle_roll: -0.0443}
- beat: 14.5
  pose: {head_pan: -0.1116, head_tilt: -0.0587, l_shoulder_pitch: 0.5368, l_shoulder_roll: 0.1145, l_elbow: 1.1516, r_shoulder_pitch: 0.8388, r_shoulder_roll: -0.4582, r_elbow: 1.881, l_hip_yaw: 0.1161,
    l_hip_roll: 0.1225, l_hip_pitch: 0.8596, l_knee: 0.9109, l_ankle_pitch: 0.4243, l_ankle_roll: -0.033, r_hip_yaw: 0.1206, r_hip_roll: 0.1339, r_hip_pitch: 0.8612, r_knee: 0.3778, r_ankle_pitch: -0.1097,
    r_ankle_roll: -0.0452}
- beat: 14.625
  pose: {head_pan: -0.1095, head_tilt: -0.0568, l_shoulder_pitch: 0.5342, l_shoulder_roll: 0.1155, l_elbow: 1.1581, r_shoulder_pitch: 0.8307, r_shoulder_roll: -0.4527, r_elbow: 1.882, l_hip_yaw: 0.116,
    l_hip_roll: 0.1197, l_hip_pitch: 0.8595, l_knee: 0.909, l_ankle_pitch: 0.4233, l_ankle_roll: -0.032, r_hip_yaw: 0.1206, r_hip_roll: 0.1312, r_hip_pitch: 0.8624, r_knee: 0.378, r_ankle_pitch: -0.1101,
    r_ankle_roll: -0.0444}
- beat: 14.75
  pose: {head_pan: -0.1088, head_tilt: -0.0559, l_shoulder_pitch: 0.5274, l_shoulder_roll: 0.116, l_elbow: 1.1617, r_shoulder_pitch: 0.829, r_shoulder_roll: -0.4535, r_elbow: 1.8845, l_hip_yaw: 0.1168,
    l_hip_roll: 0.1177, l_hip_pitch: 0.8582, l_knee: 0.9078, l_ankle_pitch: 0.4232, l_ankle_roll: -0.0313, r_hip_yaw: 0.1213, r_hip_roll: 0.1292, r_hip_pitch: 0.8624, r_knee: 0.3783, r_ankle_pitch: -0.1099,
    r_ankle_roll: -0.0437}
- beat: 14.875
  pose: {head_pan: -0.1085, head_tilt: -0.0558, l_shoulder_pitch: 0.5246, l_shoulder_roll: 0.1169, l_elbow: 1.1609, r_shoulder_pitch: 0.8319, r_shoulder_roll: -0.4544, r_elbow: 1.8855, l_hip_yaw: 0.1175,
    l_hip_roll: 0.117, l_hip_pitch: 0.8573, l_knee: 0.9076, l_ankle_pitch: 0.4236, l_ankle_roll: -0.0311, r_hip_yaw: 0.122, r_hip_roll: 0.1286, r_hip_pitch: 0.8621, r_knee: 0.3785, r_ankle_pitch: -0.1098,
    r_ankle_roll: -0.0435}
- beat: 15
  pose: {head_pan: -0.1084, head_tilt: -0.0558, l_shoulder_pitch: 0.5237, l_shoulder_roll: 0.1177, l_elbow: 1.1596, r_shoulder_pitch: 0.835, r_shoulder_roll: -0.4544, r_elbow: 1.8856, l_hip_yaw: 0.118,
    l_hip_roll: 0.1168, l_hip_pitch: 0.8567, l_knee: 0.9077, l_ankle_pitch: 0.4239, l_ankle_roll: -0.031, r_hip_yaw: 0.1225, r_hip_roll: 0.1284, r_hip_pitch: 0.8617, r_knee: 0.3786, r_ankle_pitch: -0.1096,
    r_ankle_roll: -0.0434}
- beat: 15.125
  pose: {head_pan: -0.1082, head_tilt: -0.0557, l_shoulder_pitch: 0.5236, l_shoulder_roll: 0.1188, l_elbow: 1.1578, r_shoulder_pitch: 0.8391, r_shoulder_roll: -0.4536, r_elbow: 1.8851, l_hip_yaw: 0.1186,
    l_hip_roll: 0.1166, l_hip_pitch: 0.8558, l_knee: 0.9078, l_ankle_pitch: 0.4243, l_ankle_roll: -0.031, r_hip_yaw: 0.1232, r_hip_roll: 0.1282, r_hip_pitch: 0.8612, r_knee: 0.3788, r_ankle_pitch: -0.1095,
    r_ankle_roll: -0.0434}
- beat: 15.25
  pose: {head_pan: -0.1079, head_tilt: -0.0555, l_shoulder_pitch: 0.5241, l_shoulder_roll: 0.121, l_elbow: 1.1546, r_shoulder_pitch: 0.8474, r_shoulder_roll: -0.4509, r_elbow: 1.8837, l_hip_yaw: 0.12, l_hip_roll: 0.1163,
    l_hip_pitch: 0.8539, l_knee: 0.908, l_ankle_pitch: 0.4252, l_ankle_roll: -0.0309, r_hip_yaw: 0.1245, r_hip_roll: 0.1278, r_hip_pitch: 0.86, r_knee: 0.3793, r_ankle_pitch: -0.1091, r_ankle_roll: -0.0433}
- beat: 15.375
  pose: {head_pan: -0.1074, head_tilt: -0.0552, l_shoulder_pitch: 0.5256, l_shoulder_roll: 0.1253, l_elbow: 1.1492, r_shoulder_pitch: 0.8598, r_shoulder_roll: -0.4431, r_elbow: 1.8805, l_hip_yaw: 0.1225,
    l_hip_roll: 0.1163, l_hip_pitch: 0.849, l_knee: 0.9086, l_ankle_pitch: 0.4274, l_ankle_roll: -0.0311, r_hip_yaw: 0.127, r_hip_roll: 0.1277, r_hip_pitch: 0.8565, r_knee: 0.3806, r_ankle_pitch: -0.1077,
    r_ankle_roll: -0.0433}
- beat: 15.5
  pose: {head_pan: -0.1074, head_tilt: -0.056, l_shoulder_pitch: 0.531, l_shoulder_roll: 0.1317, l_elbow: 1.1399, r_shoulder_pitch: 0.8635, r_shoulder_roll: -0.4303, r_elbow: 1.8774, l_hip_yaw: 0.1234,
    l_hip_roll: 0.1207, l_hip_pitch: 0.8415, l_knee: 0.91, l_ankle_pitch: 0.4306, l_ankle_roll: -0.0329, r_hip_yaw: 0.1277, r_hip_roll: 0.1319, r_hip_pitch: 0.8497, r_knee: 0.3827, r_ankle_pitch: -0.1043,
    r_ankle_roll: -0.0449}
- beat: 15.625
  pose: {head_pan: -0.1075, head_tilt: -0.0557, l_shoulder_pitch: 0.5486, l_shoulder_roll: 0.1351, l_elbow: 1.1254, r_shoulder_pitch: 0.8513, r_shoulder_roll: -0.4176, r_elbow: 1.8729, l_hip_yaw: 0.1182,
    l_hip_roll: 0.1289, l_hip_pitch: 0.8404, l_knee: 0.9114, l_ankle_pitch: 0.4308, l_ankle_roll: -0.0362, r_hip_yaw: 0.1224, r_hip_roll: 0.1401, r_hip_pitch: 0.8456, r_knee: 0.3834, r_ankle_pitch: -0.1018,
    r_ankle_roll: -0.0481}
- beat: 15.75
  pose: {head_pan: -0.1084, head_tilt: -0.054, l_shoulder_pitch: 0.564, l_shoulder_roll: 0.1339, l_elbow: 1.1171, r_shoulder_pitch: 0.8393, r_shoulder_roll: -0.4096, r_elbow: 1.868, l_hip_yaw: 0.1142, l_hip_roll: 0.1353,
    l_hip_pitch: 0.8488, l_knee: 0.9146, l_ankle_pitch: 0.4292, l_ankle_roll: -0.0386, r_hip_yaw: 0.1184, r_hip_roll: 0.1463, r_hip_pitch: 0.8487, r_knee: 0.3811, r_ankle_pitch: -0.1036, r_ankle_roll: -0.0504}
- beat: 15.875
  pose: {head_pan: -0.1091, head_tilt: -0.0534, l_shoulder_pitch: 0.5696, l_shoulder_roll: 0.1325, l_elbow: 1.1153, r_shoulder_pitch: 0.8333, r_shoulder_roll: -0.4068, r_elbow: 1.8668, l_hip_yaw: 0.1131,
    l_hip_roll: 0.139, l_hip_pitch: 0.8553, l_knee: 0.9175, l_ankle_pitch: 0.4286, l_ankle_roll: -0.04, r_hip_yaw: 0.1173, r_hip_roll: 0.1499, r_hip_pitch: 0.8516, r_knee: 0.3792, r_ankle_pitch: -0.1054,
    r_ankle_roll: -0.0517}
- beat: 16
  pose: {head_pan: -0.1094, head_tilt: -0.0535, l_shoulder_pitch: 0.571, l_shoulder_roll: 0.1316, l_elbow: 1.115, r_shoulder_pitch: 0.8309, r_shoulder_roll: -0.4062, r_elbow: 1.8671, l_hip_yaw: 0.1129,
    l_hip_roll: 0.1407, l_hip_pitch: 0.8582, l_knee: 0.919, l_ankle_pitch: 0.4285, l_ankle_roll: -0.0406, r_hip_yaw: 0.1171, r_hip_roll: 0.1515, r_hip_pitch: 0.8529, r_knee: 0.3783, r_ankle_pitch: -0.1062,
    r_ankle_roll: -0.0522}
