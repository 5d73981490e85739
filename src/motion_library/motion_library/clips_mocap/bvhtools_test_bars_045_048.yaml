# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_045_048
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 45-48, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.108, head_tilt: -0.1011, l_shoulder_pitch: 0.6, l_shoulder_roll: 0.1486, l_elbow: 1.2521, r_shoulder_pitch: 1.0749, r_shoulder_roll: -0.3682, r_elbow: 1.9239, l_hip_yaw: 0.2055, l_hip_roll: 0.0127,
    l_hip_pitch: 0.816, l_knee: 0.8914, l_ankle_pitch: 0.4378, l_ankle_roll: 0.0049, r_hip_yaw: 0.2089, r_hip_roll: 0.0217, r_hip_pitch: 0.8754, r_knee: 0.3842, r_ankle_pitch: -0.1286, r_ankle_roll: -0.0047}
- beat: 0.125
  pose: {head_pan: -0.1065, head_tilt: -0.0976, l_shoulder_pitch: 0.5983, l_shoulder_roll: 0.1536, l_elbow: 1.2412, r_shoulder_pitch: 1.0713, r_shoulder_roll: -0.3611, r_elbow: 1.9207, l_hip_yaw: 0.199,
    l_hip_roll: 0.0104, l_hip_pitch: 0.8212, l_knee: 0.8876, l_ankle_pitch: 0.4329, l_ankle_roll: 0.0056, r_hip_yaw: 0.2026, r_hip_roll: 0.0199, r_hip_pitch: 0.8799, r_knee: 0.3833, r_ankle_pitch: -0.13,
    r_ankle_roll: -0.0045}
- beat: 0.25
  pose: {head_pan: -0.1069, head_tilt: -0.0943, l_shoulder_pitch: 0.5994, l_shoulder_roll: 0.1564, l_elbow: 1.2319, r_shoulder_pitch: 1.066, r_shoulder_roll: -0.3555, r_elbow: 1.9179, l_hip_yaw: 0.1906,
    l_hip_roll: 0.0103, l_hip_pitch: 0.8296, l_knee: 0.885, l_ankle_pitch: 0.4274, l_ankle_roll: 0.0056, r_hip_yaw: 0.1945, r_hip_roll: 0.0203, r_hip_pitch: 0.8856, r_knee: 0.3816, r_ankle_pitch: -0.132,
    r_ankle_roll: -0.0051}
- beat: 0.375
  pose: {head_pan: -0.1081, head_tilt: -0.0916, l_shoulder_pitch: 0.6001, l_shoulder_roll: 0.1562, l_elbow: 1.2264, r_shoulder_pitch: 1.0637, r_shoulder_roll: -0.3532, r_elbow: 1.9159, l_hip_yaw: 0.1816,
    l_hip_roll: 0.0115, l_hip_pitch: 0.8394, l_knee: 0.8831, l_ankle_pitch: 0.4217, l_ankle_roll: 0.0052, r_hip_yaw: 0.1858, r_hip_roll: 0.022, r_hip_pitch: 0.8918, r_knee: 0.3794, r_ankle_pitch: -0.1343,
    r_ankle_roll: -0.0061}
- beat: 0.5
  pose: {head_pan: -0.1092, head_tilt: -0.0892, l_shoulder_pitch: 0.6, l_shoulder_roll: 0.1542, l_elbow: 1.2249, r_shoulder_pitch: 1.0662, r_shoulder_roll: -0.3535, r_elbow: 1.9154, l_hip_yaw: 0.173, l_hip_roll: 0.0138,
    l_hip_pitch: 0.8497, l_knee: 0.8822, l_ankle_pitch: 0.4166, l_ankle_roll: 0.0045, r_hip_yaw: 0.1774, r_hip_roll: 0.0248, r_hip_pitch: 0.8978, r_knee: 0.377, r_ankle_pitch: -0.1366, r_ankle_roll: -0.0074}
- beat: 0.625
  pose: {head_pan: -0.1103, head_tilt: -0.0866, l_shoulder_pitch: 0.6008, l_shoulder_roll: 0.1499, l_elbow: 1.2264, r_shoulder_pitch: 1.071, r_shoulder_roll: -0.3574, r_elbow: 1.9177, l_hip_yaw: 0.1644,
    l_hip_roll: 0.0175, l_hip_pitch: 0.8593, l_knee: 0.8818, l_ankle_pitch: 0.4119, l_ankle_roll: 0.0033, r_hip_yaw: 0.1691, r_hip_roll: 0.0289, r_hip_pitch: 0.9029, r_knee: 0.3749, r_ankle_pitch: -0.1385,
    r_ankle_roll: -0.0091}
- beat: 0.75
  pose: {head_pan: -0.1114, head_tilt: -0.0837, l_shoulder_pitch: 0.6026, l_shoulder_roll: 0.1429, l_elbow: 1.2295, r_shoulder_pitch: 1.0759, r_shoulder_roll: -0.3651, r_elbow: 1.9225, l_hip_yaw: 0.1554,
    l_hip_roll: 0.0221, l_hip_pitch: 0.8667, l_knee: 0.8808, l_ankle_pitch: 0.4075, l_ankle_roll: 0.0018, r_hip_yaw: 0.1603, r_hip_roll: 0.0339, r_hip_pitch: 0.9063, r_knee: 0.3735, r_ankle_pitch: -0.1392,
    r_ankle_roll: -0.011}
- beat: 0.875
  pose: {head_pan: -0.1123, head_tilt: -0.0812, l_shoulder_pitch: 0.6042, l_shoulder_roll: 0.1342, l_elbow: 1.2322, r_shoulder_pitch: 1.079, r_shoulder_roll: -0.3744, r_elbow: 1.9266, l_hip_yaw: 0.1464,
    l_hip_roll: 0.027, l_hip_pitch: 0.8702, l_knee: 0.8787, l_ankle_pitch: 0.4038, l_ankle_roll: 0.0003, r_hip_yaw: 0.1515, r_hip_roll: 0.0393, r_hip_pitch: 0.907, r_knee: 0.3733, r_ankle_pitch: -0.1382,
    r_ankle_roll: -0.013}
- beat: 1
  pose: {head_pan: -0.1129, head_tilt: -0.0799, l_shoulder_pitch: 0.6038, l_shoulder_roll: 0.1266, l_elbow: 1.2331, r_shoulder_pitch: 1.0792, r_shoulder_roll: -0.3819, r_elbow: 1.9278, l_hip_yaw: 0.1381,
    l_hip_roll: 0.0319, l_hip_pitch: 0.8697, l_knee: 0.8759, l_ankle_pitch: 0.4009, l_ankle_roll: -0.0012, r_hip_yaw: 0.1434, r_hip_roll: 0.0445, r_hip_pitch: 0.9051, r_knee: 0.3744, r_ankle_pitch: -0.1357,
    r_ankle_roll: -0.0149}
- beat: 1.125
  pose: {head_pan: -0.1121, head_tilt: -0.0804, l_shoulder_pitch: 0.6007, l_shoulder_roll: 0.1203, l_elbow: 1.2301, r_shoulder_pitch: 1.0759, r_shoulder_roll: -0.3861, r_elbow: 1.9269, l_hip_yaw: 0.1305,
    l_hip_roll: 0.0346, l_hip_pitch: 0.8641, l_knee: 0.8706, l_ankle_pitch: 0.3984, l_ankle_roll: -0.0021, r_hip_yaw: 0.1358, r_hip_roll: 0.0475, r_hip_pitch: 0.9009, r_knee: 0.3771, r_ankle_pitch: -0.1316,
    r_ankle_roll: -0.016}
- beat: 1.25
  pose: {head_pan: -0.1091, head_tilt: -0.0812, l_shoulder_pitch: 0.5972, l_shoulder_roll: 0.1111, l_elbow: 1.2224, r_shoulder_pitch: 1.0701, r_shoulder_roll: -0.3896, r_elbow: 1.9266, l_hip_yaw: 0.1214,
    l_hip_roll: 0.0333, l_hip_pitch: 0.8556, l_knee: 0.8611, l_ankle_pitch: 0.3941, l_ankle_roll: -0.0014, r_hip_yaw: 0.1268, r_hip_roll: 0.0466, r_hip_pitch: 0.8966, r_knee: 0.3812, r_ankle_pitch: -0.1266,
    r_ankle_roll: -0.0158}
- beat: 1.375
  pose: {head_pan: -0.1043, head_tilt: -0.0809, l_shoulder_pitch: 0.5944, l_shoulder_roll: 0.0951, l_elbow: 1.212, r_shoulder_pitch: 1.0623, r_shoulder_roll: -0.3957, r_elbow: 1.9271, l_hip_yaw: 0.1081,
    l_hip_roll: 0.0279, l_hip_pitch: 0.8472, l_knee: 0.8463, l_ankle_pitch: 0.386, l_ankle_roll: 0.0008, r_hip_yaw: 0.1138, r_hip_roll: 0.0418, r_hip_pitch: 0.8945, r_knee: 0.3859, r_ankle_pitch: -0.1216,
    r_ankle_roll: -0.0141}
- beat: 1.5
  pose: {head_pan: -0.0997, head_tilt: -0.0796, l_shoulder_pitch: 0.5908, l_shoulder_roll: 0.0763, l_elbow: 1.2057, r_shoulder_pitch: 1.0549, r_shoulder_roll: -0.4038, r_elbow: 1.9263, l_hip_yaw: 0.0921,
    l_hip_roll: 0.0235, l_hip_pitch: 0.8421, l_knee: 0.831, l_ankle_pitch: 0.3761, l_ankle_roll: 0.0028, r_hip_yaw: 0.098, r_hip_roll: 0.0379, r_hip_pitch: 0.8946, r_knee: 0.3899, r_ankle_pitch: -0.1173,
    r_ankle_roll: -0.0128}
- beat: 1.625
  pose: {head_pan: -0.097, head_tilt: -0.0783, l_shoulder_pitch: 0.5862, l_shoulder_roll: 0.0613, l_elbow: 1.2056, r_shoulder_pitch: 1.05, r_shoulder_roll: -0.4108, r_elbow: 1.9226, l_hip_yaw: 0.0758, l_hip_roll: 0.0255,
    l_hip_pitch: 0.8413, l_knee: 0.8203, l_ankle_pitch: 0.3675, l_ankle_roll: 0.0023, r_hip_yaw: 0.0818, r_hip_roll: 0.0403, r_hip_pitch: 0.8947, r_knee: 0.3923, r_ankle_pitch: -0.1137, r_ankle_roll: -0.0137}
- beat: 1.75
  pose: {head_pan: -0.0962, head_tilt: -0.0772, l_shoulder_pitch: 0.5829, l_shoulder_roll: 0.0533, l_elbow: 1.2065, r_shoulder_pitch: 1.0488, r_shoulder_roll: -0.4157, r_elbow: 1.918, l_hip_yaw: 0.0611,
    l_hip_roll: 0.0334, l_hip_pitch: 0.8432, l_knee: 0.815, l_ankle_pitch: 0.3614, l_ankle_roll: -0.0004, r_hip_yaw: 0.0673, r_hip_roll: 0.0484, r_hip_pitch: 0.8939, r_knee: 0.3933, r_ankle_pitch: -0.1107,
    r_ankle_roll: -0.0167}
- beat: 1.875
  pose: {head_pan: -0.0969, head_tilt: -0.0761, l_shoulder_pitch: 0.5814, l_shoulder_roll: 0.0546, l_elbow: 1.206, r_shoulder_pitch: 1.0522, r_shoulder_roll: -0.417, r_elbow: 1.915, l_hip_yaw: 0.0507, l_hip_roll: 0.0447,
    l_hip_pitch: 0.8488, l_knee: 0.8157, l_ankle_pitch: 0.3582, l_ankle_roll: -0.0047, r_hip_yaw: 0.0569, r_hip_roll: 0.0598, r_hip_pitch: 0.8936, r_knee: 0.3924, r_ankle_pitch: -0.1095, r_ankle_roll: -0.021}
- beat: 2
  pose: {head_pan: -0.0985, head_tilt: -0.0749, l_shoulder_pitch: 0.5808, l_shoulder_roll: 0.0625, l_elbow: 1.2039, r_shoulder_pitch: 1.0567, r_shoulder_roll: -0.4152, r_elbow: 1.915, l_hip_yaw: 0.0449,
    l_hip_roll: 0.0575, l_hip_pitch: 0.8577, l_knee: 0.8211, l_ankle_pitch: 0.3576, l_ankle_roll: -0.0095, r_hip_yaw: 0.0512, r_hip_roll: 0.0725, r_hip_pitch: 0.8945, r_knee: 0.3897, r_ankle_pitch: -0.1102,
    r_ankle_roll: -0.0258}
- beat: 2.125
  pose: {head_pan: -0.1004, head_tilt: -0.0737, l_shoulder_pitch: 0.5808, l_shoulder_roll: 0.0722, l_elbow: 1.2015, r_shoulder_pitch: 1.0588, r_shoulder_roll: -0.4122, r_elbow: 1.9173, l_hip_yaw: 0.0425,
    l_hip_roll: 0.0709, l_hip_pitch: 0.8684, l_knee: 0.8296, l_ankle_pitch: 0.3588, l_ankle_roll: -0.0147, r_hip_yaw: 0.0488, r_hip_roll: 0.0856, r_hip_pitch: 0.8962, r_knee: 0.3859, r_ankle_pitch: -0.1122,
    r_ankle_roll: -0.0306}
- beat: 2.25
  pose: {head_pan: -0.1022, head_tilt: -0.0725, l_shoulder_pitch: 0.5812, l_shoulder_roll: 0.0801, l_elbow: 1.201, r_shoulder_pitch: 1.0589, r_shoulder_roll: -0.4103, r_elbow: 1.9204, l_hip_yaw: 0.0416,
    l_hip_roll: 0.0836, l_hip_pitch: 0.8787, l_knee: 0.8386, l_ankle_pitch: 0.3607, l_ankle_roll: -0.0195, r_hip_yaw: 0.0478, r_hip_roll: 0.098, r_hip_pitch: 0.8977, r_knee: 0.3822, r_ankle_pitch: -0.1142,
    r_ankle_roll: -0.0352}
- beat: 2.375
  pose: {head_pan: -0.1034, head_tilt: -0.0715, l_shoulder_pitch: 0.5816, l_shoulder_roll: 0.0844, l_elbow: 1.203, r_shoulder_pitch: 1.06, r_shoulder_roll: -0.4112, r_elbow: 1.9231, l_hip_yaw: 0.0409, l_hip_roll: 0.0939,
    l_hip_pitch: 0.8859, l_knee: 0.8457, l_ankle_pitch: 0.3624, l_ankle_roll: -0.0234, r_hip_yaw: 0.047, r_hip_roll: 0.1081, r_hip_pitch: 0.8982, r_knee: 0.3796, r_ankle_pitch: -0.1153, r_ankle_roll: -0.0388}
- beat: 2.5
  pose: {head_pan: -0.1034, head_tilt: -0.0709, l_shoulder_pitch: 0.5811, l_shoulder_roll: 0.0844, l_elbow: 1.207, r_shoulder_pitch: 1.0644, r_shoulder_roll: -0.4147, r_elbow: 1.9255, l_hip_yaw: 0.0399,
    l_hip_roll: 0.0995, l_hip_pitch: 0.8874, l_knee: 0.8488, l_ankle_pitch: 0.3636, l_ankle_roll: -0.0255, r_hip_yaw: 0.0459, r_hip_roll: 0.1135, r_hip_pitch: 0.8968, r_knee: 0.3792, r_ankle_pitch: -0.1147,
    r_ankle_roll: -0.0407}
- beat: 2.625
  pose: {head_pan: -0.1022, head_tilt: -0.0708, l_shoulder_pitch: 0.5795, l_shoulder_roll: 0.0806, l_elbow: 1.2122, r_shoulder_pitch: 1.0719, r_shoulder_roll: -0.4182, r_elbow: 1.9278, l_hip_yaw: 0.0391,
    l_hip_roll: 0.0988, l_hip_pitch: 0.8827, l_knee: 0.8472, l_ankle_pitch: 0.3641, l_ankle_roll: -0.0251, r_hip_yaw: 0.0451, r_hip_roll: 0.1128, r_hip_pitch: 0.8938, r_knee: 0.3809, r_ankle_pitch: -0.1127,
    r_ankle_roll: -0.0403}
- beat: 2.75
  pose: {head_pan: -0.0998, head_tilt: -0.0712, l_shoulder_pitch: 0.5771, l_shoulder_roll: 0.0751, l_elbow: 1.2183, r_shoulder_pitch: 1.0807, r_shoulder_roll: -0.4178, r_elbow: 1.9291, l_hip_yaw: 0.0398,
    l_hip_roll: 0.0914, l_hip_pitch: 0.8734, l_knee: 0.8417, l_ankle_pitch: 0.3639, l_ankle_roll: -0.0223, r_hip_yaw: 0.0458, r_hip_roll: 0.1056, r_hip_pitch: 0.8905, r_knee: 0.3842, r_ankle_pitch: -0.1101,
    r_ankle_roll: -0.0377}
- beat: 2.875
  pose: {head_pan: -0.0967, head_tilt: -0.0705, l_shoulder_pitch: 0.5765, l_shoulder_roll: 0.0716, l_elbow: 1.2245, r_shoulder_pitch: 1.0879, r_shoulder_roll: -0.4117, r_elbow: 1.9295, l_hip_yaw: 0.0424,
    l_hip_roll: 0.0799, l_hip_pitch: 0.8647, l_knee: 0.8349, l_ankle_pitch: 0.3631, l_ankle_roll: -0.018, r_hip_yaw: 0.0485, r_hip_roll: 0.0945, r_hip_pitch: 0.8893, r_knee: 0.3871, r_ankle_pitch: -0.1089,
    r_ankle_roll: -0.0338}
- beat: 3
  pose: {head_pan: -0.0932, head_tilt: -0.0674, l_shoulder_pitch: 0.5818, l_shoulder_roll: 0.0727, l_elbow: 1.228, r_shoulder_pitch: 1.0902, r_shoulder_roll: -0.3996, r_elbow: 1.9274, l_hip_yaw: 0.0463,
    l_hip_roll: 0.0678, l_hip_pitch: 0.8622, l_knee: 0.8296, l_ankle_pitch: 0.3612, l_ankle_roll: -0.0137, r_hip_yaw: 0.0524, r_hip_roll: 0.0826, r_hip_pitch: 0.8928, r_knee: 0.3878, r_ankle_pitch: -0.1107,
    r_ankle_roll: -0.0297}
- beat: 3.125
  pose: {head_pan: -0.0896, head_tilt: -0.0631, l_shoulder_pitch: 0.5927, l_shoulder_roll: 0.0768, l_elbow: 1.2267, r_shoulder_pitch: 1.0885, r_shoulder_roll: -0.3845, r_elbow: 1.9217, l_hip_yaw: 0.0497,
    l_hip_roll: 0.0578, l_hip_pitch: 0.8665, l_knee: 0.8264, l_ankle_pitch: 0.3583, l_ankle_roll: -0.0103, r_hip_yaw: 0.056, r_hip_roll: 0.0727, r_hip_pitch: 0.9002, r_knee: 0.3862, r_ankle_pitch: -0.1152,
    r_ankle_roll: -0.0264}
- beat: 3.25
  pose: {head_pan: -0.0871, head_tilt: -0.0594, l_shoulder_pitch: 0.6062, l_shoulder_roll: 0.0809, l_elbow: 1.2214, r_shoulder_pitch: 1.0845, r_shoulder_roll: -0.3709, r_elbow: 1.9146, l_hip_yaw: 0.0519,
    l_hip_roll: 0.0523, l_hip_pitch: 0.8765, l_knee: 0.8264, l_ankle_pitch: 0.3552, l_ankle_roll: -0.0085, r_hip_yaw: 0.0584, r_hip_roll: 0.0672, r_hip_pitch: 0.9096, r_knee: 0.3827, r_ankle_pitch: -0.1212,
    r_ankle_roll: -0.0248}
- beat: 3.375
  pose: {head_pan: -0.0866, head_tilt: -0.0569, l_shoulder_pitch: 0.618, l_shoulder_roll: 0.0843, l_elbow: 1.2169, r_shoulder_pitch: 1.0798, r_shoulder_roll: -0.3634, r_elbow: 1.9104, l_hip_yaw: 0.0528,
    l_hip_roll: 0.0514, l_hip_pitch: 0.8886, l_knee: 0.8288, l_ankle_pitch: 0.3527, l_ankle_roll: -0.0083, r_hip_yaw: 0.0594, r_hip_roll: 0.0663, r_hip_pitch: 0.9184, r_knee: 0.3786, r_ankle_pitch: -0.1269,
    r_ankle_roll: -0.0246}
- beat: 3.5
  pose: {head_pan: -0.0875, head_tilt: -0.0552, l_shoulder_pitch: 0.625, l_shoulder_roll: 0.0867, l_elbow: 1.2187, r_shoulder_pitch: 1.0765, r_shoulder_roll: -0.3642, r_elbow: 1.9099, l_hip_yaw: 0.0521,
    l_hip_roll: 0.0545, l_hip_pitch: 0.8999, l_knee: 0.8323, l_ankle_pitch: 0.351, l_ankle_roll: -0.0095, r_hip_yaw: 0.0587, r_hip_roll: 0.0693, r_hip_pitch: 0.9251, r_knee: 0.3749, r_ankle_pitch: -0.1311,
    r_ankle_roll: -0.0257}
- beat: 3.625
  pose: {head_pan: -0.0887, head_tilt: -0.0536, l_shoulder_pitch: 0.6272, l_shoulder_roll: 0.0879, l_elbow: 1.2262, r_shoulder_pitch: 1.0765, r_shoulder_roll: -0.3687, r_elbow: 1.91, l_hip_yaw: 0.0507,
    l_hip_roll: 0.0585, l_hip_pitch: 0.9089, l_knee: 0.8355, l_ankle_pitch: 0.3498, l_ankle_roll: -0.011, r_hip_yaw: 0.0574, r_hip_roll: 0.0733, r_hip_pitch: 0.9297, r_knee: 0.372, r_ankle_pitch: -0.134,
    r_ankle_roll: -0.0272}
- beat: 3.75
  pose: {head_pan: -0.0898, head_tilt: -0.0515, l_shoulder_pitch: 0.6248, l_shoulder_roll: 0.0877, l_elbow: 1.2361, r_shoulder_pitch: 1.0815, r_shoulder_roll: -0.3735, r_elbow: 1.9098, l_hip_yaw: 0.0504,
    l_hip_roll: 0.0616, l_hip_pitch: 0.9152, l_knee: 0.8384, l_ankle_pitch: 0.3494, l_ankle_roll: -0.0121, r_hip_yaw: 0.057, r_hip_roll: 0.0763, r_hip_pitch: 0.9328, r_knee: 0.37, r_ankle_pitch: -0.136,
    r_ankle_roll: -0.0282}
- beat: 3.875
  pose: {head_pan: -0.091, head_tilt: -0.0494, l_shoulder_pitch: 0.6204, l_shoulder_roll: 0.0874, l_elbow: 1.2432, r_shoulder_pitch: 1.0895, r_shoulder_roll: -0.3767, r_elbow: 1.9099, l_hip_yaw: 0.0523,
    l_hip_roll: 0.0628, l_hip_pitch: 0.9203, l_knee: 0.8417, l_ankle_pitch: 0.3501, l_ankle_roll: -0.0124, r_hip_yaw: 0.059, r_hip_roll: 0.0774, r_hip_pitch: 0.9356, r_knee: 0.3681, r_ankle_pitch: -0.1382,
    r_ankle_roll: -0.0285}
- beat: 4
  pose: {head_pan: -0.0926, head_tilt: -0.048, l_shoulder_pitch: 0.6161, l_shoulder_roll: 0.0879, l_elbow: 1.2432, r_shoulder_pitch: 1.0986, r_shoulder_roll: -0.3776, r_elbow: 1.9104, l_hip_yaw: 0.0579,
    l_hip_roll: 0.0611, l_hip_pitch: 0.9252, l_knee: 0.8462, l_ankle_pitch: 0.3522, l_ankle_roll: -0.0118, r_hip_yaw: 0.0646, r_hip_roll: 0.0756, r_hip_pitch: 0.9389, r_knee: 0.3658, r_ankle_pitch: -0.1414,
    r_ankle_roll: -0.0278}
- beat: 4.125
  pose: {head_pan: -0.0945, head_tilt: -0.0478, l_shoulder_pitch: 0.6127, l_shoulder_roll: 0.0889, l_elbow: 1.2369, r_shoulder_pitch: 1.1072, r_shoulder_roll: -0.3773, r_elbow: 1.9112, l_hip_yaw: 0.0665,
    l_hip_roll: 0.0563, l_hip_pitch: 0.9301, l_knee: 0.8514, l_ankle_pitch: 0.3552, l_ankle_roll: -0.01, r_hip_yaw: 0.0732, r_hip_roll: 0.0707, r_hip_pitch: 0.9432, r_knee: 0.3633, r_ankle_pitch: -0.1456,
    r_ankle_roll: -0.0259}
- beat: 4.25
  pose: {head_pan: -0.0967, head_tilt: -0.0491, l_shoulder_pitch: 0.6104, l_shoulder_roll: 0.0901, l_elbow: 1.2279, r_shoulder_pitch: 1.1138, r_shoulder_roll: -0.3773, r_elbow: 1.9128, l_hip_yaw: 0.0772,
    l_hip_roll: 0.0488, l_hip_pitch: 0.935, l_knee: 0.8568, l_ankle_pitch: 0.3588, l_ankle_roll: -0.0071, r_hip_yaw: 0.0839, r_hip_roll: 0.0631, r_hip_pitch: 0.9484, r_knee: 0.3606, r_ankle_pitch: -0.1505,
    r_ankle_roll: -0.0229}
- beat: 4.375
  pose: {head_pan: -0.0986, head_tilt: -0.0512, l_shoulder_pitch: 0.61, l_shoulder_roll: 0.0919, l_elbow: 1.2202, r_shoulder_pitch: 1.1168, r_shoulder_roll: -0.378, r_elbow: 1.9146, l_hip_yaw: 0.0879, l_hip_roll: 0.0407,
    l_hip_pitch: 0.9393, l_knee: 0.8619, l_ankle_pitch: 0.3623, l_ankle_roll: -0.0041, r_hip_yaw: 0.0946, r_hip_roll: 0.0548, r_hip_pitch: 0.9534, r_knee: 0.3581, r_ankle_pitch: -0.1553, r_ankle_roll: -0.0197}
- beat: 4.5
  pose: {head_pan: -0.0996, head_tilt: -0.0531, l_shoulder_pitch: 0.612, l_shoulder_roll: 0.0947, l_elbow: 1.2166, r_shoulder_pitch: 1.1157, r_shoulder_roll: -0.3786, r_elbow: 1.9153, l_hip_yaw: 0.0967,
    l_hip_roll: 0.0342, l_hip_pitch: 0.9417, l_knee: 0.8659, l_ankle_pitch: 0.3654, l_ankle_roll: -0.0017, r_hip_yaw: 0.1033, r_hip_roll: 0.0482, r_hip_pitch: 0.9566, r_knee: 0.3563, r_ankle_pitch: -0.1588,
    r_ankle_roll: -0.0171}
- beat: 4.625
  pose: {head_pan: -0.0993, head_tilt: -0.0547, l_shoulder_pitch: 0.6159, l_shoulder_roll: 0.0978, l_elbow: 1.2163, r_shoulder_pitch: 1.1123, r_shoulder_roll: -0.3781, r_elbow: 1.9145, l_hip_yaw: 0.1025,
    l_hip_roll: 0.0304, l_hip_pitch: 0.9406, l_knee: 0.8682, l_ankle_pitch: 0.3681, l_ankle_roll: -0.0003, r_hip_yaw: 0.109, r_hip_roll: 0.0442, r_hip_pitch: 0.9567, r_knee: 0.3561, r_ankle_pitch: -0.1599,
    r_ankle_roll: -0.0156}
- beat: 4.75
  pose: {head_pan: -0.0982, head_tilt: -0.056, l_shoulder_pitch: 0.6198, l_shoulder_roll: 0.0993, l_elbow: 1.2178, r_shoulder_pitch: 1.1089, r_shoulder_roll: -0.3773, r_elbow: 1.9134, l_hip_yaw: 0.1052,
    l_hip_roll: 0.0291, l_hip_pitch: 0.9346, l_knee: 0.8681, l_ankle_pitch: 0.3703, l_ankle_roll: 0.0001, r_hip_yaw: 0.1116, r_hip_roll: 0.0429, r_hip_pitch: 0.9528, r_knee: 0.3577, r_ankle_pitch: -0.1581,
    r_ankle_roll: -0.015}
- beat: 4.875
  pose: {head_pan: -0.0973, head_tilt: -0.0571, l_shoulder_pitch: 0.6214, l_shoulder_roll: 0.0996, l_elbow: 1.2197, r_shoulder_pitch: 1.1066, r_shoulder_roll: -0.3769, r_elbow: 1.9133, l_hip_yaw: 0.105,
    l_hip_roll: 0.0306, l_hip_pitch: 0.9242, l_knee: 0.8662, l_ankle_pitch: 0.3723, l_ankle_roll: -0.0004, r_hip_yaw: 0.1113, r_hip_roll: 0.0444, r_hip_pitch: 0.9451, r_knee: 0.361, r_ankle_pitch: -0.1535,
    r_ankle_roll: -0.0156}
- beat: 5
  pose: {head_pan: -0.097, head_tilt: -0.058, l_shoulder_pitch: 0.6215, l_shoulder_roll: 0.1005, l_elbow: 1.2202, r_shoulder_pitch: 1.1043, r_shoulder_roll: -0.3766, r_elbow: 1.9135, l_hip_yaw: 0.1026,
    l_hip_roll: 0.0352, l_hip_pitch: 0.9118, l_knee: 0.8638, l_ankle_pitch: 0.3744, l_ankle_roll: -0.0022, r_hip_yaw: 0.1088, r_hip_roll: 0.0491, r_hip_pitch: 0.935, r_knee: 0.3652, r_ankle_pitch: -0.1472,
    r_ankle_roll: -0.0173}
- beat: 5.125
  pose: {head_pan: -0.0971, head_tilt: -0.0586, l_shoulder_pitch: 0.6236, l_shoulder_roll: 0.1026, l_elbow: 1.2164, r_shoulder_pitch: 1.099, r_shoulder_roll: -0.3773, r_elbow: 1.9129, l_hip_yaw: 0.0975,
    l_hip_roll: 0.0436, l_hip_pitch: 0.9002, l_knee: 0.862, l_ankle_pitch: 0.376, l_ankle_roll: -0.0053, r_hip_yaw: 0.1036, r_hip_roll: 0.0576, r_hip_pitch: 0.9241, r_knee: 0.3694, r_ankle_pitch: -0.1401,
    r_ankle_roll: -0.0205}
- beat: 5.25
  pose: {head_pan: -0.0977, head_tilt: -0.0587, l_shoulder_pitch: 0.6312, l_shoulder_roll: 0.1054, l_elbow: 1.2064, r_shoulder_pitch: 1.0891, r_shoulder_roll: -0.3799, r_elbow: 1.9104, l_hip_yaw: 0.0905,
    l_hip_roll: 0.0541, l_hip_pitch: 0.8922, l_knee: 0.8609, l_ankle_pitch: 0.3766, l_ankle_roll: -0.0091, r_hip_yaw: 0.0965, r_hip_roll: 0.0681, r_hip_pitch: 0.9148, r_knee: 0.3726, r_ankle_pitch: -0.1339,
    r_ankle_roll: -0.0244}
- beat: 5.375
  pose: {head_pan: -0.0991, head_tilt: -0.0584, l_shoulder_pitch: 0.646, l_shoulder_roll: 0.1081, l_elbow: 1.1886, r_shoulder_pitch: 1.0749, r_shoulder_roll: -0.3857, r_elbow: 1.9062, l_hip_yaw: 0.0834,
    l_hip_roll: 0.0652, l_hip_pitch: 0.8912, l_knee: 0.8621, l_ankle_pitch: 0.3762, l_ankle_roll: -0.0132, r_hip_yaw: 0.0894, r_hip_roll: 0.0791, r_hip_pitch: 0.9098, r_knee: 0.3736, r_ankle_pitch: -0.1305,
    r_ankle_roll: -0.0284}
- beat: 5.5
  pose: {head_pan: -0.1016, head_tilt: -0.0582, l_shoulder_pitch: 0.6641, l_shoulder_roll: 0.1101, l_elbow: 1.1669, r_shoulder_pitch: 1.0577, r_shoulder_roll: -0.3944, r_elbow: 1.9032, l_hip_yaw: 0.0779,
    l_hip_roll: 0.0774, l_hip_pitch: 0.8968, l_knee: 0.8667, l_ankle_pitch: 0.376, l_ankle_roll: -0.0177, r_hip_yaw: 0.0839, r_hip_roll: 0.0912, r_hip_pitch: 0.9088, r_knee: 0.3722, r_ankle_pitch: -0.1299,
    r_ankle_roll: -0.0328}
- beat: 5.625
  pose: {head_pan: -0.1038, head_tilt: -0.0585, l_shoulder_pitch: 0.6798, l_shoulder_roll: 0.1101, l_elbow: 1.1497, r_shoulder_pitch: 1.0391, r_shoulder_roll: -0.407, r_elbow: 1.9034, l_hip_yaw: 0.0735,
    l_hip_roll: 0.0904, l_hip_pitch: 0.9065, l_knee: 0.8733, l_ankle_pitch: 0.376, l_ankle_roll: -0.0224, r_hip_yaw: 0.0794, r_hip_roll: 0.1041, r_hip_pitch: 0.9102, r_knee: 0.3695, r_ankle_pitch: -0.1309,
    r_ankle_roll: -0.0372}
- beat: 5.75
  pose: {head_pan: -0.1045, head_tilt: -0.0589, l_shoulder_pitch: 0.6876, l_shoulder_roll: 0.1083, l_elbow: 1.145, r_shoulder_pitch: 1.0248, r_shoulder_roll: -0.4209, r_elbow: 1.9051, l_hip_yaw: 0.0695,
    l_hip_roll: 0.1018, l_hip_pitch: 0.9155, l_knee: 0.879, l_ankle_pitch: 0.3759, l_ankle_roll: -0.0265, r_hip_yaw: 0.0754, r_hip_roll: 0.1152, r_hip_pitch: 0.9118, r_knee: 0.367, r_ankle_pitch: -0.1318,
    r_ankle_roll: -0.0411}
- beat: 5.875
  pose: {head_pan: -0.1043, head_tilt: -0.0589, l_shoulder_pitch: 0.6828, l_shoulder_roll: 0.1053, l_elbow: 1.1544, r_shoulder_pitch: 1.0188, r_shoulder_roll: -0.4319, r_elbow: 1.9077, l_hip_yaw: 0.0668,
    l_hip_roll: 0.1106, l_hip_pitch: 0.9211, l_knee: 0.8832, l_ankle_pitch: 0.3762, l_ankle_roll: -0.0296, r_hip_yaw: 0.0726, r_hip_roll: 0.1237, r_hip_pitch: 0.9122, r_knee: 0.3654, r_ankle_pitch: -0.1319,
    r_ankle_roll: -0.0439}
- beat: 6
  pose: {head_pan: -0.104, head_tilt: -0.059, l_shoulder_pitch: 0.6714, l_shoulder_roll: 0.1021, l_elbow: 1.1662, r_shoulder_pitch: 1.018, r_shoulder_roll: -0.4399, r_elbow: 1.9121, l_hip_yaw: 0.0641, l_hip_roll: 0.118,
    l_hip_pitch: 0.9227, l_knee: 0.8858, l_ankle_pitch: 0.377, l_ankle_roll: -0.0322, r_hip_yaw: 0.0698, r_hip_roll: 0.1309, r_hip_pitch: 0.9103, r_knee: 0.3651, r_ankle_pitch: -0.1306, r_ankle_roll: -0.0463}
- beat: 6.125
  pose: {head_pan: -0.1035, head_tilt: -0.0589, l_shoulder_pitch: 0.6592, l_shoulder_roll: 0.0981, l_elbow: 1.1722, r_shoulder_pitch: 1.0217, r_shoulder_roll: -0.4455, r_elbow: 1.9189, l_hip_yaw: 0.0598,
    l_hip_roll: 0.1241, l_hip_pitch: 0.9194, l_knee: 0.8856, l_ankle_pitch: 0.3775, l_ankle_roll: -0.0344, r_hip_yaw: 0.0655, r_hip_roll: 0.1369, r_hip_pitch: 0.9058, r_knee: 0.3665, r_ankle_pitch: -0.1273,
    r_ankle_roll: -0.0484}
- beat: 6.25
  pose: {head_pan: -0.1032, head_tilt: -0.0587, l_shoulder_pitch: 0.6495, l_shoulder_roll: 0.0926, l_elbow: 1.1723, r_shoulder_pitch: 1.0284, r_shoulder_roll: -0.4499, r_elbow: 1.9249, l_hip_yaw: 0.0534,
    l_hip_roll: 0.129, l_hip_pitch: 0.913, l_knee: 0.8827, l_ankle_pitch: 0.377, l_ankle_roll: -0.0361, r_hip_yaw: 0.059, r_hip_roll: 0.1418, r_hip_pitch: 0.8997, r_knee: 0.369, r_ankle_pitch: -0.1226,
    r_ankle_roll: -0.05}
- beat: 6.375
  pose: {head_pan: -0.1038, head_tilt: -0.059, l_shoulder_pitch: 0.6411, l_shoulder_roll: 0.0855, l_elbow: 1.1698, r_shoulder_pitch: 1.036, r_shoulder_roll: -0.453, r_elbow: 1.9266, l_hip_yaw: 0.0454, l_hip_roll: 0.1328,
    l_hip_pitch: 0.9037, l_knee: 0.8776, l_ankle_pitch: 0.3759, l_ankle_roll: -0.0374, r_hip_yaw: 0.0509, r_hip_roll: 0.1456, r_hip_pitch: 0.8921, r_knee: 0.3727, r_ankle_pitch: -0.1167, r_ankle_roll: -0.0513}
- beat: 6.5
  pose: {head_pan: -0.1062, head_tilt: -0.0612, l_shoulder_pitch: 0.6299, l_shoulder_roll: 0.0786, l_elbow: 1.1695, r_shoulder_pitch: 1.043, r_shoulder_roll: -0.4541, r_elbow: 1.9238, l_hip_yaw: 0.0377,
    l_hip_roll: 0.1364, l_hip_pitch: 0.8922, l_knee: 0.8726, l_ankle_pitch: 0.3755, l_ankle_roll: -0.0386, r_hip_yaw: 0.043, r_hip_roll: 0.1492, r_hip_pitch: 0.8828, r_knee: 0.3771, r_ankle_pitch: -0.1099,
    r_ankle_roll: -0.0524}
- beat: 6.625
  pose: {head_pan: -0.1115, head_tilt: -0.0673, l_shoulder_pitch: 0.6119, l_shoulder_roll: 0.0762, l_elbow: 1.1733, r_shoulder_pitch: 1.0484, r_shoulder_roll: -0.449, r_elbow: 1.916, l_hip_yaw: 0.0332,
    l_hip_roll: 0.1424, l_hip_pitch: 0.8787, l_knee: 0.8713, l_ankle_pitch: 0.3787, l_ankle_roll: -0.0408, r_hip_yaw: 0.0384, r_hip_roll: 0.155, r_hip_pitch: 0.8707, r_knee: 0.3815, r_ankle_pitch: -0.1024,
    r_ankle_roll: -0.0544}
- beat: 6.75
  pose: {head_pan: -0.1192, head_tilt: -0.0777, l_shoulder_pitch: 0.5873, l_shoulder_roll: 0.0811, l_elbow: 1.1798, r_shoulder_pitch: 1.0517, r_shoulder_roll: -0.435, r_elbow: 1.9041, l_hip_yaw: 0.0335,
    l_hip_roll: 0.152, l_hip_pitch: 0.8636, l_knee: 0.8754, l_ankle_pitch: 0.3865, l_ankle_roll: -0.0444, r_hip_yaw: 0.0384, r_hip_roll: 0.1641, r_hip_pitch: 0.8554, r_knee: 0.3857, r_ankle_pitch: -0.0943,
    r_ankle_roll: -0.0575}
- beat: 6.875
  pose: {head_pan: -0.1267, head_tilt: -0.0895, l_shoulder_pitch: 0.5637, l_shoulder_roll: 0.0918, l_elbow: 1.1847, r_shoulder_pitch: 1.0519, r_shoulder_roll: -0.4173, r_elbow: 1.8945, l_hip_yaw: 0.0361,
    l_hip_roll: 0.1646, l_hip_pitch: 0.848, l_knee: 0.8831, l_ankle_pitch: 0.3971, l_ankle_roll: -0.0494, r_hip_yaw: 0.0406, r_hip_roll: 0.1762, r_hip_pitch: 0.8382, r_knee: 0.3896, r_ankle_pitch: -0.0859,
    r_ankle_roll: -0.0618}
- beat: 7
  pose: {head_pan: -0.1324, head_tilt: -0.0987, l_shoulder_pitch: 0.5507, l_shoulder_roll: 0.1029, l_elbow: 1.1838, r_shoulder_pitch: 1.0485, r_shoulder_roll: -0.4053, r_elbow: 1.8922, l_hip_yaw: 0.0366,
    l_hip_roll: 0.179, l_hip_pitch: 0.8341, l_knee: 0.8909, l_ankle_pitch: 0.4068, l_ankle_roll: -0.0549, r_hip_yaw: 0.0407, r_hip_roll: 0.1899, r_hip_pitch: 0.8216, r_knee: 0.3932, r_ankle_pitch: -0.0777,
    r_ankle_roll: -0.0665}
- beat: 7.125
  pose: {head_pan: -0.1355, head_tilt: -0.1031, l_shoulder_pitch: 0.5498, l_shoulder_roll: 0.1092, l_elbow: 1.1786, r_shoulder_pitch: 1.044, r_shoulder_roll: -0.4035, r_elbow: 1.8955, l_hip_yaw: 0.0334,
    l_hip_roll: 0.192, l_hip_pitch: 0.8233, l_knee: 0.8961, l_ankle_pitch: 0.4133, l_ankle_roll: -0.0599, r_hip_yaw: 0.0371, r_hip_roll: 0.2023, r_hip_pitch: 0.808, r_knee: 0.3963, r_ankle_pitch: -0.0704,
    r_ankle_roll: -0.0708}
- beat: 7.25
  pose: {head_pan: -0.1361, head_tilt: -0.1028, l_shoulder_pitch: 0.5538, l_shoulder_roll: 0.1096, l_elbow: 1.1765, r_shoulder_pitch: 1.0418, r_shoulder_roll: -0.4091, r_elbow: 1.9011, l_hip_yaw: 0.0289,
    l_hip_roll: 0.1999, l_hip_pitch: 0.8163, l_knee: 0.8979, l_ankle_pitch: 0.4162, l_ankle_roll: -0.0628, r_hip_yaw: 0.0324, r_hip_roll: 0.2098, r_hip_pitch: 0.7993, r_knee: 0.3986, r_ankle_pitch: -0.0654,
    r_ankle_roll: -0.0733}
- beat: 7.375
  pose: {head_pan: -0.1348, head_tilt: -0.1001, l_shoulder_pitch: 0.555, l_shoulder_roll: 0.1083, l_elbow: 1.1819, r_shoulder_pitch: 1.0414, r_shoulder_roll: -0.4142, r_elbow: 1.9067, l_hip_yaw: 0.0272,
    l_hip_roll: 0.2025, l_hip_pitch: 0.8134, l_knee: 0.8983, l_ankle_pitch: 0.4172, l_ankle_roll: -0.0637, r_hip_yaw: 0.0307, r_hip_roll: 0.2123, r_hip_pitch: 0.7961, r_knee: 0.3995, r_ankle_pitch: -0.0634,
    r_ankle_roll: -0.074}
- beat: 7.5
  pose: {head_pan: -0.1324, head_tilt: -0.0971, l_shoulder_pitch: 0.5536, l_shoulder_roll: 0.1088, l_elbow: 1.1883, r_shoulder_pitch: 1.0381, r_shoulder_roll: -0.4141, r_elbow: 1.91, l_hip_yaw: 0.0296,
    l_hip_roll: 0.202, l_hip_pitch: 0.8147, l_knee: 0.8994, l_ankle_pitch: 0.4179, l_ankle_roll: -0.0635, r_hip_yaw: 0.033, r_hip_roll: 0.2117, r_hip_pitch: 0.7973, r_knee: 0.3988, r_ankle_pitch: -0.0645,
    r_ankle_roll: -0.0738}
- beat: 7.625
  pose: {head_pan: -0.1301, head_tilt: -0.0952, l_shoulder_pitch: 0.5518, l_shoulder_roll: 0.1095, l_elbow: 1.188, r_shoulder_pitch: 1.0302, r_shoulder_roll: -0.4105, r_elbow: 1.9097, l_hip_yaw: 0.0336,
    l_hip_roll: 0.2005, l_hip_pitch: 0.8164, l_knee: 0.9009, l_ankle_pitch: 0.4189, l_ankle_roll: -0.063, r_hip_yaw: 0.037, r_hip_roll: 0.2103, r_hip_pitch: 0.7991, r_knee: 0.3979, r_ankle_pitch: -0.0661,
    r_ankle_roll: -0.0733}
- beat: 7.75
  pose: {head_pan: -0.1294, head_tilt: -0.0952, l_shoulder_pitch: 0.5475, l_shoulder_roll: 0.1077, l_elbow: 1.1813, r_shoulder_pitch: 1.0224, r_shoulder_roll: -0.4067, r_elbow: 1.9061, l_hip_yaw: 0.0384,
    l_hip_roll: 0.198, l_hip_pitch: 0.8148, l_knee: 0.9021, l_ankle_pitch: 0.4209, l_ankle_roll: -0.062, r_hip_yaw: 0.0419, r_hip_roll: 0.2078, r_hip_pitch: 0.7989, r_knee: 0.398, r_ankle_pitch: -0.0666,
    r_ankle_roll: -0.0724}
- beat: 7.875
  pose: {head_pan: -0.1309, head_tilt: -0.0969, l_shoulder_pitch: 0.5401, l_shoulder_roll: 0.1052, l_elbow: 1.1722, r_shoulder_pitch: 1.0196, r_shoulder_roll: -0.4031, r_elbow: 1.9003, l_hip_yaw: 0.0445,
    l_hip_roll: 0.1944, l_hip_pitch: 0.8093, l_knee: 0.9029, l_ankle_pitch: 0.4243, l_ankle_roll: -0.0605, r_hip_yaw: 0.048, r_hip_roll: 0.2044, r_hip_pitch: 0.7964, r_knee: 0.3991, r_ankle_pitch: -0.066,
    r_ankle_roll: -0.0711}
- beat: 8
  pose: {head_pan: -0.1338, head_tilt: -0.0999, l_shoulder_pitch: 0.5319, l_shoulder_roll: 0.1063, l_elbow: 1.1594, r_shoulder_pitch: 1.0244, r_shoulder_roll: -0.3963, r_elbow: 1.8914, l_hip_yaw: 0.0536,
    l_hip_roll: 0.1889, l_hip_pitch: 0.7991, l_knee: 0.9036, l_ankle_pitch: 0.4294, l_ankle_roll: -0.0583, r_hip_yaw: 0.0571, r_hip_roll: 0.199, r_hip_pitch: 0.7914, r_knee: 0.4014, r_ankle_pitch: -0.0644,
    r_ankle_roll: -0.0691}
- beat: 8.125
  pose: {head_pan: -0.136, head_tilt: -0.1028, l_shoulder_pitch: 0.5277, l_shoulder_roll: 0.1124, l_elbow: 1.1425, r_shoulder_pitch: 1.0364, r_shoulder_roll: -0.3857, r_elbow: 1.8828, l_hip_yaw: 0.0655,
    l_hip_roll: 0.1807, l_hip_pitch: 0.7854, l_knee: 0.9032, l_ankle_pitch: 0.4354, l_ankle_roll: -0.0554, r_hip_yaw: 0.069, r_hip_roll: 0.1911, r_hip_pitch: 0.7854, r_knee: 0.4047, r_ankle_pitch: -0.0624,
    r_ankle_roll: -0.0663}
- beat: 8.25
  pose: {head_pan: -0.1359, head_tilt: -0.1049, l_shoulder_pitch: 0.5358, l_shoulder_roll: 0.1276, l_elbow: 1.1193, r_shoulder_pitch: 1.0618, r_shoulder_roll: -0.3712, r_elbow: 1.8781, l_hip_yaw: 0.0798,
    l_hip_roll: 0.1685, l_hip_pitch: 0.7678, l_knee: 0.9003, l_ankle_pitch: 0.4413, l_ankle_roll: -0.0512, r_hip_yaw: 0.0833, r_hip_roll: 0.1792, r_hip_pitch: 0.7786, r_knee: 0.4093, r_ankle_pitch: -0.06,
    r_ankle_roll: -0.0624}
- beat: 8.375
  pose: {head_pan: -0.1333, head_tilt: -0.1069, l_shoulder_pitch: 0.5611, l_shoulder_roll: 0.1569, l_elbow: 1.0895, r_shoulder_pitch: 1.104, r_shoulder_roll: -0.353, r_elbow: 1.8772, l_hip_yaw: 0.0955,
    l_hip_roll: 0.1536, l_hip_pitch: 0.7466, l_knee: 0.8951, l_ankle_pitch: 0.4466, l_ankle_roll: -0.0464, r_hip_yaw: 0.0989, r_hip_roll: 0.1646, r_hip_pitch: 0.7711, r_knee: 0.4152, r_ankle_pitch: -0.0572,
    r_ankle_roll: -0.0579}
- beat: 8.5
  pose: {head_pan: -0.1282, head_tilt: -0.1096, l_shoulder_pitch: 0.6111, l_shoulder_roll: 0.2099, l_elbow: 1.0601, r_shoulder_pitch: 1.1722, r_shoulder_roll: -0.3297, r_elbow: 1.8844, l_hip_yaw: 0.1123,
    l_hip_roll: 0.1381, l_hip_pitch: 0.7234, l_knee: 0.8884, l_ankle_pitch: 0.4516, l_ankle_roll: -0.042, r_hip_yaw: 0.1157, r_hip_roll: 0.1493, r_hip_pitch: 0.763, r_knee: 0.4219, r_ankle_pitch: -0.0541,
    r_ankle_roll: -0.0536}
- beat: 8.625
  pose: {head_pan: -0.1214, head_tilt: -0.113, l_shoulder_pitch: 0.6844, l_shoulder_roll: 0.2825, l_elbow: 1.0449, r_shoulder_pitch: 1.2662, r_shoulder_roll: -0.3034, r_elbow: 1.9051, l_hip_yaw: 0.1288,
    l_hip_roll: 0.1236, l_hip_pitch: 0.701, l_knee: 0.8812, l_ankle_pitch: 0.4555, l_ankle_roll: -0.0384, r_hip_yaw: 0.132, r_hip_roll: 0.1347, r_hip_pitch: 0.7557, r_knee: 0.4285, r_ankle_pitch: -0.0514,
    r_ankle_roll: -0.05}
- beat: 8.75
  pose: {head_pan: -0.1141, head_tilt: -0.1171, l_shoulder_pitch: 0.7831, l_shoulder_roll: 0.3636, l_elbow: 1.0499, r_shoulder_pitch: 1.38, r_shoulder_roll: -0.2788, r_elbow: 1.9311, l_hip_yaw: 0.1416,
    l_hip_roll: 0.1093, l_hip_pitch: 0.6824, l_knee: 0.8723, l_ankle_pitch: 0.4566, l_ankle_roll: -0.0352, r_hip_yaw: 0.1446, r_hip_roll: 0.1204, r_hip_pitch: 0.751, r_knee: 0.4347, r_ankle_pitch: -0.0493,
    r_ankle_roll: -0.0468}
- beat: 8.875
  pose: {head_pan: -0.1076, head_tilt: -0.1222, l_shoulder_pitch: 0.9003, l_shoulder_roll: 0.4405, l_elbow: 1.0651, r_shoulder_pitch: 1.4965, r_shoulder_roll: -0.2585, r_elbow: 1.9426, l_hip_yaw: 0.1498,
    l_hip_roll: 0.0939, l_hip_pitch: 0.6678, l_knee: 0.8613, l_ankle_pitch: 0.4545, l_ankle_roll: -0.0314, r_hip_yaw: 0.1528, r_hip_roll: 0.1051, r_hip_pitch: 0.7495, r_knee: 0.4404, r_ankle_pitch: -0.0478,
    r_ankle_roll: -0.043}
- beat: 9
  pose: {head_pan: -0.1027, head_tilt: -0.1298, l_shoulder_pitch: 1.0255, l_shoulder_roll: 0.504, l_elbow: 1.0796, r_shoulder_pitch: 1.5961, r_shoulder_roll: -0.2468, r_elbow: 1.94, l_hip_yaw: 0.1536, l_hip_roll: 0.0776,
    l_hip_pitch: 0.654, l_knee: 0.8477, l_ankle_pitch: 0.4502, l_ankle_roll: -0.0268, r_hip_yaw: 0.1567, r_hip_roll: 0.0891, r_hip_pitch: 0.7488, r_knee: 0.4468, r_ankle_pitch: -0.0453, r_ankle_roll: -0.0387}
- beat: 9.125
  pose: {head_pan: -0.0993, head_tilt: -0.1407, l_shoulder_pitch: 1.1506, l_shoulder_roll: 0.5477, l_elbow: 1.0889, r_shoulder_pitch: 1.6683, r_shoulder_roll: -0.2487, r_elbow: 1.9352, l_hip_yaw: 0.1524,
    l_hip_roll: 0.0614, l_hip_pitch: 0.6357, l_knee: 0.8308, l_ankle_pitch: 0.4451, l_ankle_roll: -0.0217, r_hip_yaw: 0.1555, r_hip_roll: 0.0734, r_hip_pitch: 0.7451, r_knee: 0.4561, r_ankle_pitch: -0.0389,
    r_ankle_roll: -0.034}
- beat: 9.25
  pose: {head_pan: -0.0959, head_tilt: -0.1525, l_shoulder_pitch: 1.2632, l_shoulder_roll: 0.5717, l_elbow: 1.0943, r_shoulder_pitch: 1.7159, r_shoulder_roll: -0.261, r_elbow: 1.9329, l_hip_yaw: 0.1462,
    l_hip_roll: 0.0445, l_hip_pitch: 0.6102, l_knee: 0.8094, l_ankle_pitch: 0.4391, l_ankle_roll: -0.0158, r_hip_yaw: 0.1492, r_hip_roll: 0.057, r_hip_pitch: 0.7371, r_knee: 0.4699, r_ankle_pitch: -0.0272,
    r_ankle_roll: -0.0287}
- beat: 9.375
  pose: {head_pan: -0.0917, head_tilt: -0.1626, l_shoulder_pitch: 1.3398, l_shoulder_roll: 0.5814, l_elbow: 1.098, r_shoulder_pitch: 1.7429, r_shoulder_roll: -0.276, r_elbow: 1.9324, l_hip_yaw: 0.1369,
    l_hip_roll: 0.0255, l_hip_pitch: 0.5776, l_knee: 0.7837, l_ankle_pitch: 0.4326, l_ankle_roll: -0.0089, r_hip_yaw: 0.1399, r_hip_roll: 0.0388, r_hip_pitch: 0.7259, r_knee: 0.4886, r_ankle_pitch: -0.0107,
    r_ankle_roll: -0.0225}
- beat: 9.5
  pose: {head_pan: -0.0883, head_tilt: -0.1698, l_shoulder_pitch: 1.3724, l_shoulder_roll: 0.5847, l_elbow: 1.1004, r_shoulder_pitch: 1.7568, r_shoulder_roll: -0.2879, r_elbow: 1.9333, l_hip_yaw: 0.1273,
    l_hip_roll: 0.0058, l_hip_pitch: 0.5428, l_knee: 0.757, l_ankle_pitch: 0.4262, l_ankle_roll: -0.0016, r_hip_yaw: 0.1303, r_hip_roll: 0.0196, r_hip_pitch: 0.714, r_knee: 0.5098, r_ankle_pitch: 0.0079,
    r_ankle_roll: -0.0158}
- beat: 9.625
  pose: {head_pan: -0.0872, head_tilt: -0.1734, l_shoulder_pitch: 1.3725, l_shoulder_roll: 0.585, l_elbow: 1.0994, r_shoulder_pitch: 1.7638, r_shoulder_roll: -0.2953, r_elbow: 1.9364, l_hip_yaw: 0.1191,
    l_hip_roll: -0.0127, l_hip_pitch: 0.5111, l_knee: 0.7333, l_ankle_pitch: 0.4208, l_ankle_roll: 0.0051, r_hip_yaw: 0.122, r_hip_roll: 0.0016, r_hip_pitch: 0.7036, r_knee: 0.5306, r_ankle_pitch: 0.0256,
    r_ankle_roll: -0.0094}
- beat: 9.75
  pose: {head_pan: -0.0877, head_tilt: -0.1754, l_shoulder_pitch: 1.3611, l_shoulder_roll: 0.5835, l_elbow: 1.0943, r_shoulder_pitch: 1.7698, r_shoulder_roll: -0.2997, r_elbow: 1.9412, l_hip_yaw: 0.1118,
    l_hip_roll: -0.0285, l_hip_pitch: 0.484, l_knee: 0.7135, l_ankle_pitch: 0.4164, l_ankle_roll: 0.0108, r_hip_yaw: 0.1145, r_hip_roll: -0.014, r_hip_pitch: 0.695, r_knee: 0.5498, r_ankle_pitch: 0.0417,
    r_ankle_roll: -0.004}
- beat: 9.875
  pose: {head_pan: -0.0884, head_tilt: -0.1769, l_shoulder_pitch: 1.3437, l_shoulder_roll: 0.5794, l_elbow: 1.0887, r_shoulder_pitch: 1.7756, r_shoulder_roll: -0.3023, r_elbow: 1.9476, l_hip_yaw: 0.1039,
    l_hip_roll: -0.0412, l_hip_pitch: 0.4611, l_knee: 0.6975, l_ankle_pitch: 0.4129, l_ankle_roll: 0.0154, r_hip_yaw: 0.1066, r_hip_roll: -0.0265, r_hip_pitch: 0.6873, r_knee: 0.5675, r_ankle_pitch: 0.0566,
    r_ankle_roll: 0.0004}
- beat: 10
  pose: {head_pan: -0.089, head_tilt: -0.1776, l_shoulder_pitch: 1.3253, l_shoulder_roll: 0.574, l_elbow: 1.0868, r_shoulder_pitch: 1.7799, r_shoulder_roll: -0.3042, r_elbow: 1.9555, l_hip_yaw: 0.0953,
    l_hip_roll: -0.0512, l_hip_pitch: 0.4413, l_knee: 0.6843, l_ankle_pitch: 0.4102, l_ankle_roll: 0.0189, r_hip_yaw: 0.0978, r_hip_roll: -0.0363, r_hip_pitch: 0.68, r_knee: 0.5836, r_ankle_pitch: 0.0706,
    r_ankle_roll: 0.0038}
- beat: 10.125
  pose: {head_pan: -0.0896, head_tilt: -0.1771, l_shoulder_pitch: 1.3111, l_shoulder_roll: 0.5695, l_elbow: 1.0902, r_shoulder_pitch: 1.7805, r_shoulder_roll: -0.305, r_elbow: 1.9637, l_hip_yaw: 0.0873,
    l_hip_roll: -0.0566, l_hip_pitch: 0.4269, l_knee: 0.6761, l_ankle_pitch: 0.4088, l_ankle_roll: 0.0209, r_hip_yaw: 0.0898, r_hip_roll: -0.0414, r_hip_pitch: 0.6734, r_knee: 0.5955, r_ankle_pitch: 0.0816,
    r_ankle_roll: 0.0055}
- beat: 10.25
  pose: {head_pan: -0.0902, head_tilt: -0.1765, l_shoulder_pitch: 1.3026, l_shoulder_roll: 0.567, l_elbow: 1.0966, r_shoulder_pitch: 1.7771, r_shoulder_roll: -0.3045, r_elbow: 1.9701, l_hip_yaw: 0.0812,
    l_hip_roll: -0.0571, l_hip_pitch: 0.4186, l_knee: 0.6727, l_ankle_pitch: 0.4087, l_ankle_roll: 0.021, r_hip_yaw: 0.0836, r_hip_roll: -0.0418, r_hip_pitch: 0.6679, r_knee: 0.6019, r_ankle_pitch: 0.0884,
    r_ankle_roll: 0.0055}
- beat: 10.375
  pose: {head_pan: -0.0905, head_tilt: -0.1762, l_shoulder_pitch: 1.2983, l_shoulder_roll: 0.5686, l_elbow: 1.1068, r_shoulder_pitch: 1.7709, r_shoulder_roll: -0.3022, r_elbow: 1.9728, l_hip_yaw: 0.0782,
    l_hip_roll: -0.0529, l_hip_pitch: 0.419, l_knee: 0.6747, l_ankle_pitch: 0.4095, l_ankle_roll: 0.0195, r_hip_yaw: 0.0806, r_hip_roll: -0.0374, r_hip_pitch: 0.6654, r_knee: 0.6007, r_ankle_pitch: 0.089,
    r_ankle_roll: 0.0038}
- beat: 10.5
  pose: {head_pan: -0.0906, head_tilt: -0.1767, l_shoulder_pitch: 1.2937, l_shoulder_roll: 0.5745, l_elbow: 1.1202, r_shoulder_pitch: 1.7656, r_shoulder_roll: -0.2991, r_elbow: 1.973, l_hip_yaw: 0.0779,
    l_hip_roll: -0.0464, l_hip_pitch: 0.4258, l_knee: 0.6798, l_ankle_pitch: 0.4106, l_ankle_roll: 0.0171, r_hip_yaw: 0.0804, r_hip_roll: -0.0308, r_hip_pitch: 0.666, r_knee: 0.5946, r_ankle_pitch: 0.085,
    r_ankle_roll: 0.0013}
- beat: 10.625
  pose: {head_pan: -0.0904, head_tilt: -0.1782, l_shoulder_pitch: 1.2867, l_shoulder_roll: 0.5829, l_elbow: 1.1337, r_shoulder_pitch: 1.7639, r_shoulder_roll: -0.2968, r_elbow: 1.9726, l_hip_yaw: 0.0798,
    l_hip_roll: -0.0396, l_hip_pitch: 0.4359, l_knee: 0.6862, l_ankle_pitch: 0.4116, l_ankle_roll: 0.0146, r_hip_yaw: 0.0823, r_hip_roll: -0.024, r_hip_pitch: 0.6688, r_knee: 0.586, r_ankle_pitch: 0.0784,
    r_ankle_roll: -0.0012}
- beat: 10.75
  pose: {head_pan: -0.0899, head_tilt: -0.1808, l_shoulder_pitch: 1.2776, l_shoulder_roll: 0.5893, l_elbow: 1.1431, r_shoulder_pitch: 1.765, r_shoulder_roll: -0.296, r_elbow: 1.9732, l_hip_yaw: 0.0818,
    l_hip_roll: -0.0342, l_hip_pitch: 0.4446, l_knee: 0.6916, l_ankle_pitch: 0.4124, l_ankle_roll: 0.0126, r_hip_yaw: 0.0844, r_hip_roll: -0.0186, r_hip_pitch: 0.6716, r_knee: 0.5789, r_ankle_pitch: 0.0727,
    r_ankle_roll: -0.0032}
- beat: 10.875
  pose: {head_pan: -0.089, head_tilt: -0.1839, l_shoulder_pitch: 1.2656, l_shoulder_roll: 0.5901, l_elbow: 1.1484, r_shoulder_pitch: 1.7669, r_shoulder_roll: -0.2959, r_elbow: 1.9751, l_hip_yaw: 0.0831,
    l_hip_roll: -0.032, l_hip_pitch: 0.448, l_knee: 0.694, l_ankle_pitch: 0.413, l_ankle_roll: 0.0119, r_hip_yaw: 0.0857, r_hip_roll: -0.0165, r_hip_pitch: 0.6726, r_knee: 0.576, r_ankle_pitch: 0.0704,
    r_ankle_roll: -0.0039}
- beat: 11
  pose: {head_pan: -0.0875, head_tilt: -0.187, l_shoulder_pitch: 1.2508, l_shoulder_roll: 0.5873, l_elbow: 1.154, r_shoulder_pitch: 1.7685, r_shoulder_roll: -0.2949, r_elbow: 1.9772, l_hip_yaw: 0.0838,
    l_hip_roll: -0.0334, l_hip_pitch: 0.4449, l_knee: 0.6928, l_ankle_pitch: 0.4134, l_ankle_roll: 0.0124, r_hip_yaw: 0.0864, r_hip_roll: -0.0179, r_hip_pitch: 0.6715, r_knee: 0.5781, r_ankle_pitch: 0.0721,
    r_ankle_roll: -0.0034}
- beat: 11.125
  pose: {head_pan: -0.0862, head_tilt: -0.1893, l_shoulder_pitch: 1.2368, l_shoulder_roll: 0.5852, l_elbow: 1.1619, r_shoulder_pitch: 1.7697, r_shoulder_roll: -0.2933, r_elbow: 1.9796, l_hip_yaw: 0.0847,
    l_hip_roll: -0.0374, l_hip_pitch: 0.4371, l_knee: 0.6892, l_ankle_pitch: 0.4139, l_ankle_roll: 0.0138, r_hip_yaw: 0.0872, r_hip_roll: -0.0219, r_hip_pitch: 0.6689, r_knee: 0.5835, r_ankle_pitch: 0.0764,
    r_ankle_roll: -0.0019}
- beat: 11.25
  pose: {head_pan: -0.0855, head_tilt: -0.1905, l_shoulder_pitch: 1.2276, l_shoulder_roll: 0.5848, l_elbow: 1.1715, r_shoulder_pitch: 1.7689, r_shoulder_roll: -0.2931, r_elbow: 1.9817, l_hip_yaw: 0.0862,
    l_hip_roll: -0.0414, l_hip_pitch: 0.4286, l_knee: 0.6855, l_ankle_pitch: 0.4146, l_ankle_roll: 0.0153, r_hip_yaw: 0.0886, r_hip_roll: -0.026, r_hip_pitch: 0.6659, r_knee: 0.5892, r_ankle_pitch: 0.0809,
    r_ankle_roll: -0.0003}
- beat: 11.375
  pose: {head_pan: -0.0848, head_tilt: -0.1911, l_shoulder_pitch: 1.2219, l_shoulder_roll: 0.5851, l_elbow: 1.1824, r_shoulder_pitch: 1.7657, r_shoulder_roll: -0.2944, r_elbow: 1.982, l_hip_yaw: 0.0881,
    l_hip_roll: -0.0445, l_hip_pitch: 0.4217, l_knee: 0.6828, l_ankle_pitch: 0.4155, l_ankle_roll: 0.0164, r_hip_yaw: 0.0905, r_hip_roll: -0.0292, r_hip_pitch: 0.6634, r_knee: 0.5937, r_ankle_pitch: 0.0845,
    r_ankle_roll: 0.0009}
- beat: 11.5
  pose: {head_pan: -0.0838, head_tilt: -0.191, l_shoulder_pitch: 1.2173, l_shoulder_roll: 0.5871, l_elbow: 1.1944, r_shoulder_pitch: 1.763, r_shoulder_roll: -0.2955, r_elbow: 1.9794, l_hip_yaw: 0.0904,
    l_hip_roll: -0.0472, l_hip_pitch: 0.4168, l_knee: 0.6809, l_ankle_pitch: 0.4162, l_ankle_roll: 0.0174, r_hip_yaw: 0.0928, r_hip_roll: -0.0319, r_hip_pitch: 0.6621, r_knee: 0.5967, r_ankle_pitch: 0.0867,
    r_ankle_roll: 0.002}
- beat: 11.625
  pose: {head_pan: -0.0828, head_tilt: -0.1908, l_shoulder_pitch: 1.214, l_shoulder_roll: 0.5914, l_elbow: 1.2054, r_shoulder_pitch: 1.761, r_shoulder_roll: -0.295, r_elbow: 1.9743, l_hip_yaw: 0.0934, l_hip_roll: -0.049,
    l_hip_pitch: 0.4144, l_knee: 0.68, l_ankle_pitch: 0.4169, l_ankle_roll: 0.018, r_hip_yaw: 0.0957, r_hip_roll: -0.0339, r_hip_pitch: 0.6619, r_knee: 0.598, r_ankle_pitch: 0.0872, r_ankle_roll: 0.0028}
- beat: 11.75
  pose: {head_pan: -0.0822, head_tilt: -0.1906, l_shoulder_pitch: 1.2142, l_shoulder_roll: 0.5965, l_elbow: 1.2129, r_shoulder_pitch: 1.7576, r_shoulder_roll: -0.2916, r_elbow: 1.9665, l_hip_yaw: 0.0972,
    l_hip_roll: -0.0485, l_hip_pitch: 0.4154, l_knee: 0.6815, l_ankle_pitch: 0.4179, l_ankle_roll: 0.0178, r_hip_yaw: 0.0995, r_hip_roll: -0.0335, r_hip_pitch: 0.6626, r_knee: 0.5963, r_ankle_pitch: 0.0854,
    r_ankle_roll: 0.0026}
- beat: 11.875
  pose: {head_pan: -0.0818, head_tilt: -0.1893, l_shoulder_pitch: 1.2172, l_shoulder_roll: 0.5987, l_elbow: 1.2181, r_shoulder_pitch: 1.7513, r_shoulder_roll: -0.2854, r_elbow: 1.9566, l_hip_yaw: 0.1011,
    l_hip_roll: -0.0446, l_hip_pitch: 0.4214, l_knee: 0.6861, l_ankle_pitch: 0.4192, l_ankle_roll: 0.0164, r_hip_yaw: 0.1034, r_hip_roll: -0.0297, r_hip_pitch: 0.6644, r_knee: 0.5905, r_ankle_pitch: 0.0805,
    r_ankle_roll: 0.0013}
- beat: 12
  pose: {head_pan: -0.0813, head_tilt: -0.1838, l_shoulder_pitch: 1.2122, l_shoulder_roll: 0.5934, l_elbow: 1.2291, r_shoulder_pitch: 1.7417, r_shoulder_roll: -0.2761, r_elbow: 1.947, l_hip_yaw: 0.1043,
    l_hip_roll: -0.0372, l_hip_pitch: 0.4356, l_knee: 0.6947, l_ankle_pitch: 0.4202, l_ankle_roll: 0.0138, r_hip_yaw: 0.1067, r_hip_roll: -0.0223, r_hip_pitch: 0.6693, r_knee: 0.5793, r_ankle_pitch: 0.0711,
    r_ankle_roll: -0.0012}
- beat: 12.125
  pose: {head_pan: -0.0816, head_tilt: -0.1705, l_shoulder_pitch: 1.1852, l_shoulder_roll: 0.579, l_elbow: 1.256, r_shoulder_pitch: 1.7281, r_shoulder_roll: -0.2653, r_elbow: 1.941, l_hip_yaw: 0.1066, l_hip_roll: -0.0275,
    l_hip_pitch: 0.4602, l_knee: 0.7069, l_ankle_pitch: 0.42, l_ankle_roll: 0.0105, r_hip_yaw: 0.1092, r_hip_roll: -0.0127, r_hip_pitch: 0.6792, r_knee: 0.5623, r_ankle_pitch: 0.0565, r_ankle_roll: -0.0045}
- beat: 12.25
  pose: {head_pan: -0.0847, head_tilt: -0.148, l_shoulder_pitch: 1.1223, l_shoulder_roll: 0.5481, l_elbow: 1.3026, r_shoulder_pitch: 1.697, r_shoulder_roll: -0.257, r_elbow: 1.9384, l_hip_yaw: 0.1077, l_hip_roll: -0.0156,
    l_hip_pitch: 0.4997, l_knee: 0.7239, l_ankle_pitch: 0.4179, l_ankle_roll: 0.0069, r_hip_yaw: 0.1106, r_hip_roll: -0.0009, r_hip_pitch: 0.6971, r_knee: 0.5382, r_ankle_pitch: 0.0349, r_ankle_roll: -0.0082}
- beat: 12.375
  pose: {head_pan: -0.0901, head_tilt: -0.1234, l_shoulder_pitch: 1.0383, l_shoulder_roll: 0.5014, l_elbow: 1.3479, r_shoulder_pitch: 1.6379, r_shoulder_roll: -0.2579, r_elbow: 1.9368, l_hip_yaw: 0.1073,
    l_hip_roll: -0.0017, l_hip_pitch: 0.5504, l_knee: 0.7453, l_ankle_pitch: 0.4146, l_ankle_roll: 0.0028, r_hip_yaw: 0.1105, r_hip_roll: 0.013, r_hip_pitch: 0.7208, r_knee: 0.5101, r_ankle_pitch: 0.009,
    r_ankle_roll: -0.0123}
- beat: 12.5
  pose: {head_pan: -0.0961, head_tilt: -0.1037, l_shoulder_pitch: 0.9496, l_shoulder_roll: 0.4421, l_elbow: 1.3651, r_shoulder_pitch: 1.5425, r_shoulder_roll: -0.2774, r_elbow: 1.9376, l_hip_yaw: 0.1044,
    l_hip_roll: 0.0153, l_hip_pitch: 0.6089, l_knee: 0.7705, l_ankle_pitch: 0.411, l_ankle_roll: -0.0021, r_hip_yaw: 0.1081, r_hip_roll: 0.0299, r_hip_pitch: 0.7484, r_knee: 0.4808, r_ankle_pitch: -0.0181,
    r_ankle_roll: -0.0172}
- beat: 12.625
  pose: {head_pan: -0.1008, head_tilt: -0.0902, l_shoulder_pitch: 0.8668, l_shoulder_roll: 0.3805, l_elbow: 1.3538, r_shoulder_pitch: 1.4315, r_shoulder_roll: -0.3111, r_elbow: 1.9429, l_hip_yaw: 0.1005,
    l_hip_roll: 0.033, l_hip_pitch: 0.6666, l_knee: 0.7959, l_ankle_pitch: 0.4078, l_ankle_roll: -0.0071, r_hip_yaw: 0.1046, r_hip_roll: 0.0475, r_hip_pitch: 0.7758, r_knee: 0.4543, r_ankle_pitch: -0.0428,
    r_ankle_roll: -0.0222}
- beat: 12.75
  pose: {head_pan: -0.1032, head_tilt: -0.0825, l_shoulder_pitch: 0.7882, l_shoulder_roll: 0.3224, l_elbow: 1.3238, r_shoulder_pitch: 1.3221, r_shoulder_roll: -0.3519, r_elbow: 1.9513, l_hip_yaw: 0.0982,
    l_hip_roll: 0.0481, l_hip_pitch: 0.7161, l_knee: 0.8177, l_ankle_pitch: 0.4057, l_ankle_roll: -0.0111, r_hip_yaw: 0.1027, r_hip_roll: 0.0624, r_hip_pitch: 0.8002, r_knee: 0.4335, r_ankle_pitch: -0.0624,
    r_ankle_roll: -0.0261}
- beat: 12.875
  pose: {head_pan: -0.1044, head_tilt: -0.0772, l_shoulder_pitch: 0.7124, l_shoulder_roll: 0.2685, l_elbow: 1.2889, r_shoulder_pitch: 1.2197, r_shoulder_roll: -0.3905, r_elbow: 1.9528, l_hip_yaw: 0.0989,
    l_hip_roll: 0.059, l_hip_pitch: 0.7566, l_knee: 0.8358, l_ankle_pitch: 0.4049, l_ankle_roll: -0.0137, r_hip_yaw: 0.1036, r_hip_roll: 0.073, r_hip_pitch: 0.8213, r_knee: 0.4173, r_ankle_pitch: -0.078,
    r_ankle_roll: -0.0285}
- beat: 13
  pose: {head_pan: -0.1061, head_tilt: -0.0716, l_shoulder_pitch: 0.6456, l_shoulder_roll: 0.2192, l_elbow: 1.2509, r_shoulder_pitch: 1.1166, r_shoulder_roll: -0.4216, r_elbow: 1.9338, l_hip_yaw: 0.1024,
    l_hip_roll: 0.0659, l_hip_pitch: 0.7896, l_knee: 0.8507, l_ankle_pitch: 0.4051, l_ankle_roll: -0.0149, r_hip_yaw: 0.1073, r_hip_roll: 0.0795, r_hip_pitch: 0.8397, r_knee: 0.4045, r_ankle_pitch: -0.0908,
    r_ankle_roll: -0.0294}
- beat: 13.125
  pose: {head_pan: -0.1089, head_tilt: -0.0649, l_shoulder_pitch: 0.5899, l_shoulder_roll: 0.1758, l_elbow: 1.2108, r_shoulder_pitch: 1.0125, r_shoulder_roll: -0.446, r_elbow: 1.9065, l_hip_yaw: 0.1073,
    l_hip_roll: 0.0706, l_hip_pitch: 0.8183, l_knee: 0.8638, l_ankle_pitch: 0.4059, l_ankle_roll: -0.0154, r_hip_yaw: 0.1124, r_hip_roll: 0.0839, r_hip_pitch: 0.8564, r_knee: 0.3938, r_ankle_pitch: -0.1019,
    r_ankle_roll: -0.0296}
- beat: 13.25
  pose: {head_pan: -0.1124, head_tilt: -0.0578, l_shoulder_pitch: 0.5438, l_shoulder_roll: 0.1405, l_elbow: 1.1761, r_shoulder_pitch: 0.9233, r_shoulder_roll: -0.4674, r_elbow: 1.8912, l_hip_yaw: 0.1131,
    l_hip_roll: 0.0744, l_hip_pitch: 0.842, l_knee: 0.8756, l_ankle_pitch: 0.4077, l_ankle_roll: -0.0158, r_hip_yaw: 0.1182, r_hip_roll: 0.0874, r_hip_pitch: 0.8703, r_knee: 0.3849, r_ankle_pitch: -0.1108,
    r_ankle_roll: -0.0298}
- beat: 13.375
  pose: {head_pan: -0.1153, head_tilt: -0.0518, l_shoulder_pitch: 0.5044, l_shoulder_roll: 0.1115, l_elbow: 1.1549, r_shoulder_pitch: 0.8564, r_shoulder_roll: -0.4888, r_elbow: 1.887, l_hip_yaw: 0.1183,
    l_hip_roll: 0.0778, l_hip_pitch: 0.8588, l_knee: 0.8849, l_ankle_pitch: 0.41, l_ankle_roll: -0.0163, r_hip_yaw: 0.1234, r_hip_roll: 0.0905, r_hip_pitch: 0.8799, r_knee: 0.3786, r_ankle_pitch: -0.1169,
    r_ankle_roll: -0.0299}
- beat: 13.5
  pose: {head_pan: -0.1163, head_tilt: -0.0486, l_shoulder_pitch: 0.4714, l_shoulder_roll: 0.0887, l_elbow: 1.1495, r_shoulder_pitch: 0.8121, r_shoulder_roll: -0.5102, r_elbow: 1.8887, l_hip_yaw: 0.121,
    l_hip_roll: 0.0803, l_hip_pitch: 0.8663, l_knee: 0.8898, l_ankle_pitch: 0.412, l_ankle_roll: -0.0165, r_hip_yaw: 0.1261, r_hip_roll: 0.0927, r_hip_pitch: 0.8837, r_knee: 0.3758, r_ankle_pitch: -0.1189,
    r_ankle_roll: -0.03}
- beat: 13.625
  pose: {head_pan: -0.1155, head_tilt: -0.0487, l_shoulder_pitch: 0.4472, l_shoulder_roll: 0.0748, l_elbow: 1.155, r_shoulder_pitch: 0.7902, r_shoulder_roll: -0.5271, r_elbow: 1.8915, l_hip_yaw: 0.1208,
    l_hip_roll: 0.082, l_hip_pitch: 0.8643, l_knee: 0.8901, l_ankle_pitch: 0.4135, l_ankle_roll: -0.0167, r_hip_yaw: 0.1259, r_hip_roll: 0.0944, r_hip_pitch: 0.8817, r_knee: 0.3763, r_ankle_pitch: -0.1172,
    r_ankle_roll: -0.0301}
- beat: 13.75
  pose: {head_pan: -0.1144, head_tilt: -0.0514, l_shoulder_pitch: 0.4372, l_shoulder_roll: 0.0714, l_elbow: 1.1608, r_shoulder_pitch: 0.7881, r_shoulder_roll: -0.5337, r_elbow: 1.8911, l_hip_yaw: 0.1193,
    l_hip_roll: 0.0847, l_hip_pitch: 0.8573, l_knee: 0.889, l_ankle_pitch: 0.4151, l_ankle_roll: -0.0175, r_hip_yaw: 0.1243, r_hip_roll: 0.0971, r_hip_pitch: 0.8758, r_knee: 0.3786, r_ankle_pitch: -0.1134,
    r_ankle_roll: -0.0309}
- beat: 13.875
  pose: {head_pan: -0.1147, head_tilt: -0.0557, l_shoulder_pitch: 0.4456, l_shoulder_roll: 0.0772, l_elbow: 1.1594, r_shoulder_pitch: 0.8004, r_shoulder_roll: -0.5265, r_elbow: 1.8872, l_hip_yaw: 0.1179,
    l_hip_roll: 0.0911, l_hip_pitch: 0.851, l_knee: 0.8907, l_ankle_pitch: 0.4175, l_ankle_roll: -0.02, r_hip_yaw: 0.1228, r_hip_roll: 0.1034, r_hip_pitch: 0.8689, r_knee: 0.3806, r_ankle_pitch: -0.1099,
    r_ankle_roll: -0.0332}
- beat: 14
  pose: {head_pan: -0.1156, head_tilt: -0.0597, l_shoulder_pitch: 0.4668, l_shoulder_roll: 0.0869, l_elbow: 1.1529, r_shoulder_pitch: 0.8175, r_shoulder_roll: -0.5112, r_elbow: 1.8829, l_hip_yaw: 0.1171,
    l_hip_roll: 0.1009, l_hip_pitch: 0.8488, l_knee: 0.8958, l_ankle_pitch: 0.4206, l_ankle_roll: -0.0239, r_hip_yaw: 0.1219, r_hip_roll: 0.113, r_hip_pitch: 0.863, r_knee: 0.3812, r_ankle_pitch: -0.1077,
    r_ankle_roll: -0.0369}
- beat: 14.125
  pose: {head_pan: -0.116, head_tilt: -0.0617, l_shoulder_pitch: 0.4922, l_shoulder_roll: 0.097, l_elbow: 1.1481, r_shoulder_pitch: 0.8321, r_shoulder_roll: -0.4949, r_elbow: 1.8817, l_hip_yaw: 0.1165,
    l_hip_roll: 0.1111, l_hip_pitch: 0.8501, l_knee: 0.9021, l_ankle_pitch: 0.4232, l_ankle_roll: -0.028, r_hip_yaw: 0.1212, r_hip_roll: 0.1229, r_hip_pitch: 0.8595, r_knee: 0.3808, r_ankle_pitch: -0.107,
    r_ankle_roll: -0.0407}
- beat: 14.25
  pose: {head_pan: -0.1152, head_tilt: -0.0616, l_shoulder_pitch: 0.5137, l_shoulder_roll: 0.1056, l_elbow: 1.148, r_shoulder_pitch: 0.8413, r_shoulder_roll: -0.4804, r_elbow: 1.8825, l_hip_yaw: 0.1164,
    l_hip_roll: 0.1186, l_hip_pitch: 0.8533, l_knee: 0.9074, l_ankle_pitch: 0.4248, l_ankle_roll: -0.0311, r_hip_yaw: 0.1209, r_hip_roll: 0.1302, r_hip_pitch: 0.8584, r_knee: 0.3797, r_ankle_pitch: -0.1075,
    r_ankle_roll: -0.0435}
- beat: 14.375
  pose: {head_pan: -0.1135, head_tilt: -0.0603, l_shoulder_pitch: 0.5284, l_shoulder_roll: 0.1115, l_elbow: 1.1498, r_shoulder_pitch: 0.8426, r_shoulder_roll: -0.4678, r_elbow: 1.8822, l_hip_yaw: 0.1164,
    l_hip_roll: 0.1221, l_hip_pitch: 0.8571, l_knee: 0.9104, l_ankle_pitch: 0.425, l_ankle_roll: -0.0327, r_hip_yaw: 0.1209, r_hip_roll: 0.1335, r_hip_pitch: 0.8596, r_knee: 0.3785, r_ankle_pitch: -0.1087,
    r_ankle_roll: -0.0449}
- beat: 14.5
  pose: {head_pan: -0.1116, head_tilt: -0.0587, l_shoulder_pitch: 0.5368, l_shoulder_roll: 0.1145, l_elbow: 1.1516, r_shoulder_pitch: 0.8388, r_shoulder_roll: -0.4582, r_elbow: 1.881, l_hip_yaw: 0.1161,
    l_hip_roll: 0.1225, l_hip_pitch: 0.8596, l_knee: 0.9109, l_ankle_pitch: 0.4243, l_ankle_roll: -0.033, r_hip_yaw: 0.1206, r_hip_roll: 0.1339, r_hip_pitch: 0.8612, r_knee: 0.3778, r_ankle_pitch: -0.1097,
    r_ankle_roll: -0.0452}
- beat: 14.625
  pose: {head_pan: -0.1101, head_tilt: -0.0574, l_shoulder_pitch: 0.5365, l_shoulder_roll: 0.1153, l_elbow: 1.1556, r_shoulder_pitch: 0.8332, r_shoulder_roll: -0.4536, r_elbow: 1.8812, l_hip_yaw: 0.1159,
    l_hip_roll: 0.1208, l_hip_pitch: 0.8598, l_knee: 0.9097, l_ankle_pitch: 0.4235, l_ankle_roll: -0.0324, r_hip_yaw: 0.1205, r_hip_roll: 0.1323, r_hip_pitch: 0.8622, r_knee: 0.3779, r_ankle_pitch: -0.1101,
    r_ankle_roll: -0.0448}
- beat: 14.75
  pose: {head_pan: -0.1092, head_tilt: -0.0563, l_shoulder_pitch: 0.5316, l_shoulder_roll: 0.1156, l_elbow: 1.1601, r_shoulder_pitch: 0.8293, r_shoulder_roll: -0.4526, r_elbow: 1.8829, l_hip_yaw: 0.1162,
    l_hip_roll: 0.1188, l_hip_pitch: 0.8591, l_knee: 0.9084, l_ankle_pitch: 0.4232, l_ankle_roll: -0.0317, r_hip_yaw: 0.1208, r_hip_roll: 0.1303, r_hip_pitch: 0.8625, r_knee: 0.3781, r_ankle_pitch: -0.11,
    r_ankle_roll: -0.0441}
- beat: 14.875
  pose: {head_pan: -0.1087, head_tilt: -0.0558, l_shoulder_pitch: 0.5264, l_shoulder_roll: 0.1163, l_elbow: 1.1615, r_shoulder_pitch: 0.8297, r_shoulder_roll: -0.4538, r_elbow: 1.8849, l_hip_yaw: 0.117,
    l_hip_roll: 0.1175, l_hip_pitch: 0.858, l_knee: 0.9077, l_ankle_pitch: 0.4233, l_ankle_roll: -0.0312, r_hip_yaw: 0.1215, r_hip_roll: 0.129, r_hip_pitch: 0.8623, r_knee: 0.3784, r_ankle_pitch: -0.1099,
    r_ankle_roll: -0.0436}
- beat: 15
  pose: {head_pan: -0.1084, head_tilt: -0.0558, l_shoulder_pitch: 0.5237, l_shoulder_roll: 0.1177, l_elbow: 1.1596, r_shoulder_pitch: 0.835, r_shoulder_roll: -0.4544, r_elbow: 1.8856, l_hip_yaw: 0.118,
    l_hip_roll: 0.1168, l_hip_pitch: 0.8567, l_knee: 0.9077, l_ankle_pitch: 0.4239, l_ankle_roll: -0.031, r_hip_yaw: 0.1225, r_hip_roll: 0.1284, r_hip_pitch: 0.8617, r_knee: 0.3786, r_ankle_pitch: -0.1096,
    r_ankle_roll: -0.0434}
- beat: 15.125
  pose: {head_pan: -0.108, head_tilt: -0.0556, l_shoulder_pitch: 0.5238, l_shoulder_roll: 0.1203, l_elbow: 1.1556, r_shoulder_pitch: 0.8447, r_shoulder_roll: -0.452, r_elbow: 1.8842, l_hip_yaw: 0.1195,
    l_hip_roll: 0.1164, l_hip_pitch: 0.8546, l_knee: 0.908, l_ankle_pitch: 0.4249, l_ankle_roll: -0.0309, r_hip_yaw: 0.1241, r_hip_roll: 0.1279, r_hip_pitch: 0.8604, r_knee: 0.3791, r_ankle_pitch: -0.1092,
    r_ankle_roll: -0.0433}
- beat: 15.25
  pose: {head_pan: -0.1076, head_tilt: -0.0552, l_shoulder_pitch: 0.5249, l_shoulder_roll: 0.1236, l_elbow: 1.1513, r_shoulder_pitch: 0.8557, r_shoulder_roll: -0.4465, r_elbow: 1.8817, l_hip_yaw: 0.1216,
    l_hip_roll: 0.1161, l_hip_pitch: 0.8511, l_knee: 0.9083, l_ankle_pitch: 0.4264, l_ankle_roll: -0.0309, r_hip_yaw: 0.1261, r_hip_roll: 0.1275, r_hip_pitch: 0.8581, r_knee: 0.38, r_ankle_pitch: -0.1084,
    r_ankle_roll: -0.0432}
- beat: 15.375
  pose: {head_pan: -0.1074, head_tilt: -0.0554, l_shoulder_pitch: 0.5266, l_shoulder_roll: 0.1276, l_elbow: 1.1465, r_shoulder_pitch: 0.8632, r_shoulder_roll: -0.4388, r_elbow: 1.8792, l_hip_yaw: 0.1234,
    l_hip_roll: 0.1171, l_hip_pitch: 0.8463, l_knee: 0.909, l_ankle_pitch: 0.4286, l_ankle_roll: -0.0315, r_hip_yaw: 0.1278, r_hip_roll: 0.1285, r_hip_pitch: 0.8544, r_knee: 0.3813, r_ankle_pitch: -0.1067,
    r_ankle_roll: -0.0436}
- beat: 15.5
  pose: {head_pan: -0.1074, head_tilt: -0.056, l_shoulder_pitch: 0.531, l_shoulder_roll: 0.1317, l_elbow: 1.1399, r_shoulder_pitch: 0.8635, r_shoulder_roll: -0.4303, r_elbow: 1.8774, l_hip_yaw: 0.1234,
    l_hip_roll: 0.1207, l_hip_pitch: 0.8415, l_knee: 0.91, l_ankle_pitch: 0.4306, l_ankle_roll: -0.0329, r_hip_yaw: 0.1277, r_hip_roll: 0.1319, r_hip_pitch: 0.8497, r_knee: 0.3827, r_ankle_pitch: -0.1043,
    r_ankle_roll: -0.0449}
- beat: 15.625
  pose: {head_pan: -0.1074, head_tilt: -0.0562, l_shoulder_pitch: 0.5412, l_shoulder_roll: 0.1345, l_elbow: 1.1307, r_shoulder_pitch: 0.8566, r_shoulder_roll: -0.4219, r_elbow: 1.8749, l_hip_yaw: 0.1204,
    l_hip_roll: 0.126, l_hip_pitch: 0.8395, l_knee: 0.9108, l_ankle_pitch: 0.4312, l_ankle_roll: -0.035, r_hip_yaw: 0.1247, r_hip_roll: 0.1371, r_hip_pitch: 0.8462, r_knee: 0.3835, r_ankle_pitch: -0.1023,
    r_ankle_roll: -0.0469}
- beat: 15.75
  pose: {head_pan: -0.1078, head_tilt: -0.0551, l_shoulder_pitch: 0.5551, l_shoulder_roll: 0.1348, l_elbow: 1.1216, r_shoulder_pitch: 0.8466, r_shoulder_roll: -0.4142, r_elbow: 1.8708, l_hip_yaw: 0.1164,
    l_hip_roll: 0.1314, l_hip_pitch: 0.843, l_knee: 0.9123, l_ankle_pitch: 0.4302, l_ankle_roll: -0.0371, r_hip_yaw: 0.1206, r_hip_roll: 0.1425, r_hip_pitch: 0.8463, r_knee: 0.3828, r_ankle_pitch: -0.1022,
    r_ankle_roll: -0.049}
- beat: 15.875
  pose: {head_pan: -0.1087, head_tilt: -0.0538, l_shoulder_pitch: 0.566, l_shoulder_roll: 0.1335, l_elbow: 1.1164, r_shoulder_pitch: 0.8373, r_shoulder_roll: -0.4086, r_elbow: 1.8675, l_hip_yaw: 0.1138,
    l_hip_roll: 0.1364, l_hip_pitch: 0.8507, l_knee: 0.9154, l_ankle_pitch: 0.429, l_ankle_roll: -0.039, r_hip_yaw: 0.118, r_hip_roll: 0.1474, r_hip_pitch: 0.8495, r_knee: 0.3806, r_ankle_pitch: -0.1041,
    r_ankle_roll: -0.0508}
- beat: 16
  pose: {head_pan: -0.1094, head_tilt: -0.0535, l_shoulder_pitch: 0.571, l_shoulder_roll: 0.1316, l_elbow: 1.115, r_shoulder_pitch: 0.8309, r_shoulder_roll: -0.4062, r_elbow: 1.8671, l_hip_yaw: 0.1129,
    l_hip_roll: 0.1407, l_hip_pitch: 0.8582, l_knee: 0.919, l_ankle_pitch: 0.4285, l_ankle_roll: -0.0406, r_hip_yaw: 0.1171, r_hip_roll: 0.1515, r_hip_pitch: 0.8529, r_knee: 0.3783, r_ankle_pitch: -0.1062,
    r_ankle_roll: -0.0522}
