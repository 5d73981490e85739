# retargeted by dance import-bvh from test2.bvh
name: bvhtools_test2_bars_021_024
beats: 16
tempo_bpm: 128.9
description: retargeted from test2.bvh, bars 21-24, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0338, head_tilt: 0.0338, l_shoulder_pitch: -0.1052, l_shoulder_roll: 0.3128, l_elbow: 1.7231, r_shoulder_pitch: -0.0423, r_shoulder_roll: -0.2995, r_elbow: 1.4428, l_hip_yaw: 0.0255,
    l_hip_roll: -0.1335, l_hip_pitch: 0.3305, l_knee: 0.6228, l_ankle_pitch: 0.3453, l_ankle_roll: 0.0761, r_hip_yaw: 0.0305, r_hip_roll: -0.0384, r_hip_pitch: 0.4354, r_knee: 0.7511, r_ankle_pitch: 0.3683,
    r_ankle_roll: -0.0192}
- beat: 0.125
  pose: {head_pan: -0.0324, head_tilt: 0.0439, l_shoulder_pitch: 0.0086, l_shoulder_roll: 0.3289, l_elbow: 1.6015, r_shoulder_pitch: 0.0371, r_shoulder_roll: -0.2943, r_elbow: 1.3828, l_hip_yaw: 0.0315,
    l_hip_roll: -0.1196, l_hip_pitch: 0.3611, l_knee: 0.6266, l_ankle_pitch: 0.3359, l_ankle_roll: 0.0712, r_hip_yaw: 0.0382, r_hip_roll: -0.0245, r_hip_pitch: 0.4568, r_knee: 0.731, r_ankle_pitch: 0.3441,
    r_ankle_roll: -0.0241}
- beat: 0.25
  pose: {head_pan: -0.0261, head_tilt: 0.035, l_shoulder_pitch: 0.0985, l_shoulder_roll: 0.2999, l_elbow: 1.5092, r_shoulder_pitch: 0.1198, r_shoulder_roll: -0.2962, r_elbow: 1.3331, l_hip_yaw: 0.0367,
    l_hip_roll: -0.1078, l_hip_pitch: 0.3794, l_knee: 0.6325, l_ankle_pitch: 0.332, l_ankle_roll: 0.0679, r_hip_yaw: 0.0442, r_hip_roll: -0.0127, r_hip_pitch: 0.4664, r_knee: 0.7155, r_ankle_pitch: 0.3275,
    r_ankle_roll: -0.0275}
- beat: 0.375
  pose: {head_pan: -0.0159, head_tilt: 0.0308, l_shoulder_pitch: 0.1301, l_shoulder_roll: 0.2659, l_elbow: 1.4957, r_shoulder_pitch: 0.1597, r_shoulder_roll: -0.3257, r_elbow: 1.3455, l_hip_yaw: 0.039,
    l_hip_roll: -0.1019, l_hip_pitch: 0.3863, l_knee: 0.6366, l_ankle_pitch: 0.3316, l_ankle_roll: 0.067, r_hip_yaw: 0.0468, r_hip_roll: -0.0067, r_hip_pitch: 0.4684, r_knee: 0.7079, r_ankle_pitch: 0.3205,
    r_ankle_roll: -0.0285}
- beat: 0.5
  pose: {head_pan: -0.0078, head_tilt: 0.0342, l_shoulder_pitch: 0.1311, l_shoulder_roll: 0.2691, l_elbow: 1.5702, r_shoulder_pitch: 0.1465, r_shoulder_roll: -0.3746, r_elbow: 1.4345, l_hip_yaw: 0.0362,
    l_hip_roll: -0.0921, l_hip_pitch: 0.3919, l_knee: 0.6434, l_ankle_pitch: 0.3342, l_ankle_roll: 0.0645, r_hip_yaw: 0.0441, r_hip_roll: 0.0033, r_hip_pitch: 0.4648, r_knee: 0.6989, r_ankle_pitch: 0.3164,
    r_ankle_roll: -0.0312}
- beat: 0.625
  pose: {head_pan: -0.0053, head_tilt: 0.024, l_shoulder_pitch: 0.1548, l_shoulder_roll: 0.2878, l_elbow: 1.7011, r_shoulder_pitch: 0.0852, r_shoulder_roll: -0.4183, r_elbow: 1.5702, l_hip_yaw: 0.0212,
    l_hip_roll: -0.0756, l_hip_pitch: 0.3954, l_knee: 0.6553, l_ankle_pitch: 0.3396, l_ankle_roll: 0.0594, r_hip_yaw: 0.0288, r_hip_roll: 0.02, r_hip_pitch: 0.4511, r_knee: 0.688, r_ankle_pitch: 0.3163,
    r_ankle_roll: -0.0365}
- beat: 0.75
  pose: {head_pan: -0.0103, head_tilt: -0.0168, l_shoulder_pitch: 0.2265, l_shoulder_roll: 0.2745, l_elbow: 1.8499, r_shoulder_pitch: 0.009, r_shoulder_roll: -0.4197, r_elbow: 1.7196, l_hip_yaw: -0.0057,
    l_hip_roll: -0.0601, l_hip_pitch: 0.3905, l_knee: 0.6683, l_ankle_pitch: 0.3467, l_ankle_roll: 0.0543, r_hip_yaw: 0.0009, r_hip_roll: 0.0358, r_hip_pitch: 0.4268, r_knee: 0.6822, r_ankle_pitch: 0.3242,
    r_ankle_roll: -0.0418}
- beat: 0.875
  pose: {head_pan: -0.0209, head_tilt: -0.0778, l_shoulder_pitch: 0.3067, l_shoulder_roll: 0.224, l_elbow: 1.9987, r_shoulder_pitch: -0.0045, r_shoulder_roll: -0.3657, r_elbow: 1.869, l_hip_yaw: -0.0228,
    l_hip_roll: -0.0542, l_hip_pitch: 0.3763, l_knee: 0.6764, l_ankle_pitch: 0.3541, l_ankle_roll: 0.0522, r_hip_yaw: -0.0176, r_hip_roll: 0.042, r_hip_pitch: 0.4034, r_knee: 0.6849, r_ankle_pitch: 0.3356,
    r_ankle_roll: -0.0441}
- beat: 1
  pose: {head_pan: -0.0306, head_tilt: -0.1253, l_shoulder_pitch: 0.3486, l_shoulder_roll: 0.1717, l_elbow: 2.1299, r_shoulder_pitch: 0.0615, r_shoulder_roll: -0.2954, r_elbow: 2.0037, l_hip_yaw: -0.018,
    l_hip_roll: -0.0514, l_hip_pitch: 0.3629, l_knee: 0.6821, l_ankle_pitch: 0.3622, l_ankle_roll: 0.051, r_hip_yaw: -0.0139, r_hip_roll: 0.0449, r_hip_pitch: 0.3898, r_knee: 0.6873, r_ankle_pitch: 0.3405,
    r_ankle_roll: -0.0454}
- beat: 1.125
  pose: {head_pan: -0.0334, head_tilt: -0.146, l_shoulder_pitch: 0.344, l_shoulder_roll: 0.1309, l_elbow: 2.1995, r_shoulder_pitch: 0.1499, r_shoulder_roll: -0.2305, r_elbow: 2.0832, l_hip_yaw: -0.0018,
    l_hip_roll: -0.0445, l_hip_pitch: 0.3556, l_knee: 0.6897, l_ankle_pitch: 0.371, l_ankle_roll: 0.0484, r_hip_yaw: 0.0018, r_hip_roll: 0.0519, r_hip_pitch: 0.3828, r_knee: 0.6841, r_ankle_pitch: 0.3383,
    r_ankle_roll: -0.0481}
- beat: 1.25
  pose: {head_pan: -0.0293, head_tilt: -0.1478, l_shoulder_pitch: 0.3131, l_shoulder_roll: 0.1024, l_elbow: 2.1679, r_shoulder_pitch: 0.2009, r_shoulder_roll: -0.1781, r_elbow: 2.0652, l_hip_yaw: 0.0104,
    l_hip_roll: -0.0356, l_hip_pitch: 0.3529, l_knee: 0.6978, l_ankle_pitch: 0.3782, l_ankle_roll: 0.0452, r_hip_yaw: 0.0136, r_hip_roll: 0.0609, r_hip_pitch: 0.3775, r_knee: 0.6787, r_ankle_pitch: 0.3345,
    r_ankle_roll: -0.0513}
- beat: 1.375
  pose: {head_pan: -0.0234, head_tilt: -0.1397, l_shoulder_pitch: 0.2821, l_shoulder_roll: 0.083, l_elbow: 2.0788, r_shoulder_pitch: 0.1992, r_shoulder_roll: -0.1518, r_elbow: 1.9889, l_hip_yaw: 0.0112,
    l_hip_roll: -0.0314, l_hip_pitch: 0.3521, l_knee: 0.7017, l_ankle_pitch: 0.3807, l_ankle_roll: 0.0437, r_hip_yaw: 0.0142, r_hip_roll: 0.0651, r_hip_pitch: 0.3739, r_knee: 0.6764, r_ankle_pitch: 0.3337,
    r_ankle_roll: -0.0528}
- beat: 1.5
  pose: {head_pan: -0.0196, head_tilt: -0.1266, l_shoulder_pitch: 0.2586, l_shoulder_roll: 0.0718, l_elbow: 2.0292, r_shoulder_pitch: 0.1752, r_shoulder_roll: -0.1458, r_elbow: 1.9486, l_hip_yaw: 0.0046,
    l_hip_roll: -0.0306, l_hip_pitch: 0.3538, l_knee: 0.7021, l_ankle_pitch: 0.3798, l_ankle_roll: 0.0435, r_hip_yaw: 0.0076, r_hip_roll: 0.0659, r_hip_pitch: 0.3727, r_knee: 0.6759, r_ankle_pitch: 0.3347,
    r_ankle_roll: -0.053}
- beat: 1.625
  pose: {head_pan: -0.0185, head_tilt: -0.1144, l_shoulder_pitch: 0.2417, l_shoulder_roll: 0.0711, l_elbow: 2.0531, r_shoulder_pitch: 0.1558, r_shoulder_roll: -0.1481, r_elbow: 1.9658, l_hip_yaw: -0.0047,
    l_hip_roll: -0.0306, l_hip_pitch: 0.3575, l_knee: 0.701, l_ankle_pitch: 0.3774, l_ankle_roll: 0.0435, r_hip_yaw: -0.0014, r_hip_roll: 0.0658, r_hip_pitch: 0.3734, r_knee: 0.6752, r_ankle_pitch: 0.3358,
    r_ankle_roll: -0.053}
- beat: 1.75
  pose: {head_pan: -0.0188, head_tilt: -0.1069, l_shoulder_pitch: 0.2272, l_shoulder_roll: 0.088, l_elbow: 2.1248, r_shoulder_pitch: 0.1495, r_shoulder_roll: -0.1577, r_elbow: 2.0161, l_hip_yaw: -0.0132,
    l_hip_roll: -0.0314, l_hip_pitch: 0.362, l_knee: 0.6989, l_ankle_pitch: 0.3742, l_ankle_roll: 0.0436, r_hip_yaw: -0.0096, r_hip_roll: 0.065, r_hip_pitch: 0.3758, r_knee: 0.6749, r_ankle_pitch: 0.3365,
    r_ankle_roll: -0.0528}
- beat: 1.875
  pose: {head_pan: -0.0193, head_tilt: -0.1035, l_shoulder_pitch: 0.2083, l_shoulder_roll: 0.1397, l_elbow: 2.2046, r_shoulder_pitch: 0.1365, r_shoulder_roll: -0.1914, r_elbow: 2.0863, l_hip_yaw: -0.0192,
    l_hip_roll: -0.0336, l_hip_pitch: 0.3653, l_knee: 0.6956, l_ankle_pitch: 0.3713, l_ankle_roll: 0.0441, r_hip_yaw: -0.0152, r_hip_roll: 0.0627, r_hip_pitch: 0.3791, r_knee: 0.6755, r_ankle_pitch: 0.3376,
    r_ankle_roll: -0.0523}
- beat: 2
  pose: {head_pan: -0.0209, head_tilt: -0.1023, l_shoulder_pitch: 0.1883, l_shoulder_roll: 0.2337, l_elbow: 2.2616, r_shoulder_pitch: 0.0932, r_shoulder_roll: -0.2569, r_elbow: 2.1584, l_hip_yaw: -0.0226,
    l_hip_roll: -0.0358, l_hip_pitch: 0.3671, l_knee: 0.6924, l_ankle_pitch: 0.3695, l_ankle_roll: 0.0445, r_hip_yaw: -0.0184, r_hip_roll: 0.0605, r_hip_pitch: 0.3817, r_knee: 0.6765, r_ankle_pitch: 0.3391,
    r_ankle_roll: -0.0519}
- beat: 2.125
  pose: {head_pan: -0.024, head_tilt: -0.099, l_shoulder_pitch: 0.1736, l_shoulder_roll: 0.3503, l_elbow: 2.258, r_shoulder_pitch: 0.029, r_shoulder_roll: -0.3308, r_elbow: 2.1757, l_hip_yaw: -0.0231, l_hip_roll: -0.0373,
    l_hip_pitch: 0.3706, l_knee: 0.6893, l_ankle_pitch: 0.3673, l_ankle_roll: 0.0446, r_hip_yaw: -0.0184, r_hip_roll: 0.059, r_hip_pitch: 0.3865, r_knee: 0.6764, r_ankle_pitch: 0.3384, r_ankle_roll: -0.0518}
- beat: 2.25
  pose: {head_pan: -0.0276, head_tilt: -0.0865, l_shoulder_pitch: 0.1704, l_shoulder_roll: 0.4418, l_elbow: 2.1879, r_shoulder_pitch: -0.0231, r_shoulder_roll: -0.3701, r_elbow: 2.1059, l_hip_yaw: -0.0214,
    l_hip_roll: -0.0385, l_hip_pitch: 0.3818, l_knee: 0.6846, l_ankle_pitch: 0.3609, l_ankle_roll: 0.0444, r_hip_yaw: -0.0158, r_hip_roll: 0.0577, r_hip_pitch: 0.3996, r_knee: 0.674, r_ankle_pitch: 0.3325,
    r_ankle_roll: -0.0519}
- beat: 2.375
  pose: {head_pan: -0.0271, head_tilt: -0.0614, l_shoulder_pitch: 0.1813, l_shoulder_roll: 0.4706, l_elbow: 2.09, r_shoulder_pitch: -0.0578, r_shoulder_roll: -0.3604, r_elbow: 2.0127, l_hip_yaw: -0.023,
    l_hip_roll: -0.0407, l_hip_pitch: 0.4041, l_knee: 0.676, l_ankle_pitch: 0.3476, l_ankle_roll: 0.0447, r_hip_yaw: -0.0157, r_hip_roll: 0.0552, r_hip_pitch: 0.4237, r_knee: 0.6695, r_ankle_pitch: 0.3214,
    r_ankle_roll: -0.0516}
- beat: 2.5
  pose: {head_pan: -0.0213, head_tilt: -0.0369, l_shoulder_pitch: 0.1719, l_shoulder_roll: 0.4554, l_elbow: 2.0184, r_shoulder_pitch: -0.0951, r_shoulder_roll: -0.3434, r_elbow: 1.9682, l_hip_yaw: -0.0253,
    l_hip_roll: -0.0462, l_hip_pitch: 0.4277, l_knee: 0.6642, l_ankle_pitch: 0.3322, l_ankle_roll: 0.0463, r_hip_yaw: -0.0161, r_hip_roll: 0.0494, r_hip_pitch: 0.4513, r_knee: 0.6663, r_ankle_pitch: 0.3107,
    r_ankle_roll: -0.0498}
- beat: 2.625
  pose: {head_pan: -0.0138, head_tilt: -0.0283, l_shoulder_pitch: 0.1238, l_shoulder_roll: 0.4246, l_elbow: 1.9939, r_shoulder_pitch: -0.1286, r_shoulder_roll: -0.3464, r_elbow: 1.9631, l_hip_yaw: -0.022,
    l_hip_roll: -0.0553, l_hip_pitch: 0.4393, l_knee: 0.6533, l_ankle_pitch: 0.3227, l_ankle_roll: 0.0496, r_hip_yaw: -0.0116, r_hip_roll: 0.0402, r_hip_pitch: 0.4707, r_knee: 0.6678, r_ankle_pitch: 0.3057,
    r_ankle_roll: -0.0464}
- beat: 2.75
  pose: {head_pan: -0.0105, head_tilt: -0.0271, l_shoulder_pitch: 0.0746, l_shoulder_roll: 0.39, l_elbow: 2.0026, r_shoulder_pitch: -0.1411, r_shoulder_roll: -0.3493, r_elbow: 1.9673, l_hip_yaw: -0.0152,
    l_hip_roll: -0.0614, l_hip_pitch: 0.4408, l_knee: 0.6483, l_ankle_pitch: 0.3205, l_ankle_roll: 0.0521, r_hip_yaw: -0.0044, r_hip_roll: 0.034, r_hip_pitch: 0.4783, r_knee: 0.6698, r_ankle_pitch: 0.3044,
    r_ankle_roll: -0.0439}
- beat: 2.875
  pose: {head_pan: -0.0151, head_tilt: -0.0169, l_shoulder_pitch: 0.0549, l_shoulder_roll: 0.3518, l_elbow: 2.0292, r_shoulder_pitch: -0.1141, r_shoulder_roll: -0.3319, r_elbow: 2.0063, l_hip_yaw: -0.0115,
    l_hip_roll: -0.055, l_hip_pitch: 0.4503, l_knee: 0.652, l_ankle_pitch: 0.3204, l_ankle_roll: 0.0503, r_hip_yaw: -0.0001, r_hip_roll: 0.0404, r_hip_pitch: 0.4832, r_knee: 0.6619, r_ankle_pitch: 0.2973,
    r_ankle_roll: -0.0458}
- beat: 3
  pose: {head_pan: -0.0225, head_tilt: -0.0236, l_shoulder_pitch: 0.0323, l_shoulder_roll: 0.3234, l_elbow: 2.0154, r_shoulder_pitch: -0.0354, r_shoulder_roll: -0.3222, r_elbow: 2.0679, l_hip_yaw: -0.0089,
    l_hip_roll: -0.0372, l_hip_pitch: 0.4607, l_knee: 0.6656, l_ankle_pitch: 0.3255, l_ankle_roll: 0.0445, r_hip_yaw: 0.0027, r_hip_roll: 0.058, r_hip_pitch: 0.4798, r_knee: 0.647, r_ankle_pitch: 0.2879,
    r_ankle_roll: -0.0515}
- beat: 3.125
  pose: {head_pan: -0.0351, head_tilt: -0.0662, l_shoulder_pitch: -0.02, l_shoulder_roll: 0.3093, l_elbow: 1.9235, r_shoulder_pitch: 0.0888, r_shoulder_roll: -0.348, r_elbow: 2.1085, l_hip_yaw: -0.0017,
    l_hip_roll: -0.0149, l_hip_pitch: 0.4549, l_knee: 0.6884, l_ankle_pitch: 0.342, l_ankle_roll: 0.0373, r_hip_yaw: 0.0087, r_hip_roll: 0.0804, r_hip_pitch: 0.4582, r_knee: 0.6346, r_ankle_pitch: 0.2853,
    r_ankle_roll: -0.0585}
- beat: 3.25
  pose: {head_pan: -0.0602, head_tilt: -0.1259, l_shoulder_pitch: -0.0864, l_shoulder_roll: 0.2958, l_elbow: 1.7834, r_shoulder_pitch: 0.2352, r_shoulder_roll: -0.4241, r_elbow: 2.1129, l_hip_yaw: 0.011,
    l_hip_roll: 0.0055, l_hip_pitch: 0.4346, l_knee: 0.714, l_ankle_pitch: 0.366, l_ankle_roll: 0.0314, r_hip_yaw: 0.0194, r_hip_roll: 0.1008, r_hip_pitch: 0.4257, r_knee: 0.6279, r_ankle_pitch: 0.2893,
    r_ankle_roll: -0.0644}
- beat: 3.375
  pose: {head_pan: -0.0892, head_tilt: -0.1751, l_shoulder_pitch: -0.1386, l_shoulder_roll: 0.2885, l_elbow: 1.6345, r_shoulder_pitch: 0.3856, r_shoulder_roll: -0.5372, r_elbow: 2.0931, l_hip_yaw: 0.0229,
    l_hip_roll: 0.0201, l_hip_pitch: 0.4138, l_knee: 0.7339, l_ankle_pitch: 0.3868, l_ankle_roll: 0.0276, r_hip_yaw: 0.0293, r_hip_roll: 0.1154, r_hip_pitch: 0.3977, r_knee: 0.6254, r_ankle_pitch: 0.2948,
    r_ankle_roll: -0.0679}
- beat: 3.5
  pose: {head_pan: -0.1059, head_tilt: -0.2035, l_shoulder_pitch: -0.1613, l_shoulder_roll: 0.2982, l_elbow: 1.495, r_shoulder_pitch: 0.5332, r_shoulder_roll: -0.6284, r_elbow: 2.078, l_hip_yaw: 0.0289,
    l_hip_roll: 0.0256, l_hip_pitch: 0.4018, l_knee: 0.7425, l_ankle_pitch: 0.3967, l_ankle_roll: 0.0263, r_hip_yaw: 0.0343, r_hip_roll: 0.121, r_hip_pitch: 0.3837, r_knee: 0.6259, r_ankle_pitch: 0.2985,
    r_ankle_roll: -0.0691}
- beat: 3.625
  pose: {head_pan: -0.1077, head_tilt: -0.2111, l_shoulder_pitch: -0.1482, l_shoulder_roll: 0.3107, l_elbow: 1.3931, r_shoulder_pitch: 0.6599, r_shoulder_roll: -0.6404, r_elbow: 2.0974, l_hip_yaw: 0.0278,
    l_hip_roll: 0.0217, l_hip_pitch: 0.4067, l_knee: 0.7378, l_ankle_pitch: 0.3911, l_ankle_roll: 0.0273, r_hip_yaw: 0.0336, r_hip_roll: 0.117, r_hip_pitch: 0.391, r_knee: 0.6268, r_ankle_pitch: 0.2961,
    r_ankle_roll: -0.0682}
- beat: 3.75
  pose: {head_pan: -0.1013, head_tilt: -0.2096, l_shoulder_pitch: -0.1141, l_shoulder_roll: 0.3108, l_elbow: 1.3594, r_shoulder_pitch: 0.7201, r_shoulder_roll: -0.5884, r_elbow: 2.1594, l_hip_yaw: 0.0186,
    l_hip_roll: 0.0129, l_hip_pitch: 0.428, l_knee: 0.7246, l_ankle_pitch: 0.3734, l_ankle_roll: 0.0295, r_hip_yaw: 0.026, r_hip_roll: 0.1083, r_hip_pitch: 0.4152, r_knee: 0.6258, r_ankle_pitch: 0.2878,
    r_ankle_roll: -0.0662}
- beat: 3.875
  pose: {head_pan: -0.0928, head_tilt: -0.2132, l_shoulder_pitch: -0.0979, l_shoulder_roll: 0.3061, l_elbow: 1.3746, r_shoulder_pitch: 0.7083, r_shoulder_roll: -0.574, r_elbow: 2.1979, l_hip_yaw: 0.0077,
    l_hip_roll: 0.0008, l_hip_pitch: 0.4484, l_knee: 0.7083, l_ankle_pitch: 0.3544, l_ankle_roll: 0.0334, r_hip_yaw: 0.0168, r_hip_roll: 0.0962, r_hip_pitch: 0.4404, r_knee: 0.6265, r_ankle_pitch: 0.281,
    r_ankle_roll: -0.0624}
- beat: 4
  pose: {head_pan: -0.0884, head_tilt: -0.2086, l_shoulder_pitch: -0.121, l_shoulder_roll: 0.3147, l_elbow: 1.4047, r_shoulder_pitch: 0.7128, r_shoulder_roll: -0.641, r_elbow: 2.1701, l_hip_yaw: 0.0064,
    l_hip_roll: -0.0144, l_hip_pitch: 0.4729, l_knee: 0.6887, l_ankle_pitch: 0.3339, l_ankle_roll: 0.0391, r_hip_yaw: 0.0177, r_hip_roll: 0.0807, r_hip_pitch: 0.4737, r_knee: 0.6245, r_ankle_pitch: 0.2693,
    r_ankle_roll: -0.0567}
- beat: 4.125
  pose: {head_pan: -0.0906, head_tilt: -0.1713, l_shoulder_pitch: -0.1765, l_shoulder_roll: 0.3503, l_elbow: 1.4389, r_shoulder_pitch: 0.791, r_shoulder_roll: -0.765, r_elbow: 2.108, l_hip_yaw: 0.0194,
    l_hip_roll: -0.0303, l_hip_pitch: 0.5172, l_knee: 0.6666, l_ankle_pitch: 0.3076, l_ankle_roll: 0.0452, r_hip_yaw: 0.0344, r_hip_roll: 0.064, r_hip_pitch: 0.5282, r_knee: 0.6122, r_ankle_pitch: 0.2424,
    r_ankle_roll: -0.0503}
- beat: 4.25
  pose: {head_pan: -0.0993, head_tilt: -0.0915, l_shoulder_pitch: -0.2359, l_shoulder_roll: 0.4062, l_elbow: 1.4583, r_shoulder_pitch: 0.9117, r_shoulder_roll: -0.8953, r_elbow: 2.0494, l_hip_yaw: 0.0421,
    l_hip_roll: -0.0447, l_hip_pitch: 0.5714, l_knee: 0.6488, l_ankle_pitch: 0.2826, l_ankle_roll: 0.0505, r_hip_yaw: 0.0614, r_hip_roll: 0.0484, r_hip_pitch: 0.591, r_knee: 0.5941, r_ankle_pitch: 0.2082,
    r_ankle_roll: -0.0446}
- beat: 4.375
  pose: {head_pan: -0.1109, head_tilt: 0.0151, l_shoulder_pitch: -0.2478, l_shoulder_roll: 0.4613, l_elbow: 1.4457, r_shoulder_pitch: 0.9854, r_shoulder_roll: -0.9635, r_elbow: 1.9662, l_hip_yaw: 0.0599,
    l_hip_roll: -0.0579, l_hip_pitch: 0.6093, l_knee: 0.6365, l_ankle_pitch: 0.2652, l_ankle_roll: 0.055, r_hip_yaw: 0.0821, r_hip_roll: 0.0341, r_hip_pitch: 0.6368, r_knee: 0.5831, r_ankle_pitch: 0.184,
    r_ankle_roll: -0.0397}
- beat: 4.5
  pose: {head_pan: -0.11, head_tilt: 0.1212, l_shoulder_pitch: -0.1865, l_shoulder_roll: 0.5117, l_elbow: 1.4195, r_shoulder_pitch: 0.9545, r_shoulder_roll: -0.9261, r_elbow: 1.8414, l_hip_yaw: 0.0655,
    l_hip_roll: -0.0709, l_hip_pitch: 0.6211, l_knee: 0.6253, l_ankle_pitch: 0.2539, l_ankle_roll: 0.0588, r_hip_yaw: 0.0888, r_hip_roll: 0.0206, r_hip_pitch: 0.6584, r_knee: 0.5856, r_ankle_pitch: 0.1763,
    r_ankle_roll: -0.0356}
- beat: 4.625
  pose: {head_pan: -0.0842, head_tilt: 0.1845, l_shoulder_pitch: -0.0691, l_shoulder_roll: 0.5363, l_elbow: 1.3903, r_shoulder_pitch: 0.838, r_shoulder_roll: -0.807, r_elbow: 1.6949, l_hip_yaw: 0.0681,
    l_hip_roll: -0.0826, l_hip_pitch: 0.601, l_knee: 0.6195, l_ankle_pitch: 0.2547, l_ankle_roll: 0.062, r_hip_yaw: 0.0902, r_hip_roll: 0.0091, r_hip_pitch: 0.6515, r_knee: 0.6028, r_ankle_pitch: 0.1867,
    r_ankle_roll: -0.0324}
- beat: 4.75
  pose: {head_pan: -0.0477, head_tilt: 0.1618, l_shoulder_pitch: 0.0563, l_shoulder_roll: 0.4977, l_elbow: 1.3411, r_shoulder_pitch: 0.6908, r_shoulder_roll: -0.6606, r_elbow: 1.5448, l_hip_yaw: 0.089,
    l_hip_roll: -0.0916, l_hip_pitch: 0.5458, l_knee: 0.6262, l_ankle_pitch: 0.2771, l_ankle_roll: 0.0643, r_hip_yaw: 0.1073, r_hip_roll: 0.0, r_hip_pitch: 0.6138, r_knee: 0.6301, r_ankle_pitch: 0.2122,
    r_ankle_roll: -0.0292}
- beat: 4.875
  pose: {head_pan: -0.0299, head_tilt: 0.0809, l_shoulder_pitch: 0.1341, l_shoulder_roll: 0.4133, l_elbow: 1.2843, r_shoulder_pitch: 0.54, r_shoulder_roll: -0.5232, r_elbow: 1.4036, l_hip_yaw: 0.1398, l_hip_roll: -0.0978,
    l_hip_pitch: 0.481, l_knee: 0.6393, l_ankle_pitch: 0.3117, l_ankle_roll: 0.0657, r_hip_yaw: 0.1538, r_hip_roll: -0.008, r_hip_pitch: 0.5703, r_knee: 0.6513, r_ankle_pitch: 0.2337, r_ankle_roll: -0.0253}
- beat: 5
  pose: {head_pan: -0.0276, head_tilt: -0.0084, l_shoulder_pitch: 0.1531, l_shoulder_roll: 0.3288, l_elbow: 1.2838, r_shoulder_pitch: 0.3889, r_shoulder_roll: -0.4338, r_elbow: 1.3073, l_hip_yaw: 0.206,
    l_hip_roll: -0.1094, l_hip_pitch: 0.4412, l_knee: 0.6447, l_ankle_pitch: 0.3369, l_ankle_roll: 0.0686, r_hip_yaw: 0.2175, r_hip_roll: -0.0235, r_hip_pitch: 0.5544, r_knee: 0.6587, r_ankle_pitch: 0.237,
    r_ankle_roll: -0.018}
- beat: 5.125
  pose: {head_pan: -0.0259, head_tilt: -0.0814, l_shoulder_pitch: 0.1496, l_shoulder_roll: 0.2601, l_elbow: 1.3712, r_shoulder_pitch: 0.2379, r_shoulder_roll: -0.4263, r_elbow: 1.3074, l_hip_yaw: 0.2628,
    l_hip_roll: -0.1369, l_hip_pitch: 0.4366, l_knee: 0.6344, l_ankle_pitch: 0.3412, l_ankle_roll: 0.0771, r_hip_yaw: 0.2743, r_hip_roll: -0.0565, r_hip_pitch: 0.5758, r_knee: 0.659, r_ankle_pitch: 0.2254,
    r_ankle_roll: -0.0042}
- beat: 5.25
  pose: {head_pan: -0.0249, head_tilt: -0.1137, l_shoulder_pitch: 0.161, l_shoulder_roll: 0.2183, l_elbow: 1.5108, r_shoulder_pitch: 0.0868, r_shoulder_roll: -0.4803, r_elbow: 1.4095, l_hip_yaw: 0.3041,
    l_hip_roll: -0.1787, l_hip_pitch: 0.4509, l_knee: 0.6139, l_ankle_pitch: 0.3314, l_ankle_roll: 0.0901, r_hip_yaw: 0.3167, r_hip_roll: -0.1043, r_hip_pitch: 0.6174, r_knee: 0.6602, r_ankle_pitch: 0.2095,
    r_ankle_roll: 0.0147}
- beat: 5.375
  pose: {head_pan: -0.0331, head_tilt: -0.0975, l_shoulder_pitch: 0.1588, l_shoulder_roll: 0.2261, l_elbow: 1.659, r_shoulder_pitch: -0.0632, r_shoulder_roll: -0.5596, r_elbow: 1.5516, l_hip_yaw: 0.3506,
    l_hip_roll: -0.2204, l_hip_pitch: 0.4481, l_knee: 0.5952, l_ankle_pitch: 0.3287, l_ankle_roll: 0.1016, r_hip_yaw: 0.363, r_hip_roll: -0.1538, r_hip_pitch: 0.6469, r_knee: 0.671, r_ankle_pitch: 0.2035,
    r_ankle_roll: 0.0339}
- beat: 5.5
  pose: {head_pan: -0.0526, head_tilt: -0.0535, l_shoulder_pitch: 0.1004, l_shoulder_roll: 0.2885, l_elbow: 1.7933, r_shoulder_pitch: -0.2028, r_shoulder_roll: -0.6522, r_elbow: 1.6967, l_hip_yaw: 0.4095,
    l_hip_roll: -0.2592, l_hip_pitch: 0.4113, l_knee: 0.5796, l_ankle_pitch: 0.3398, l_ankle_roll: 0.1101, r_hip_yaw: 0.4198, r_hip_roll: -0.2026, r_hip_pitch: 0.6536, r_knee: 0.7014, r_ankle_pitch: 0.2171,
    r_ankle_roll: 0.0527}
- beat: 5.625
  pose: {head_pan: -0.0765, head_tilt: -0.0038, l_shoulder_pitch: -0.0013, l_shoulder_roll: 0.3973, l_elbow: 1.8725, r_shoulder_pitch: -0.2976, r_shoulder_roll: -0.7231, r_elbow: 1.8151, l_hip_yaw: 0.4729,
    l_hip_roll: -0.299, l_hip_pitch: 0.3483, l_knee: 0.5638, l_ankle_pitch: 0.3583, l_ankle_roll: 0.1173, r_hip_yaw: 0.48, r_hip_roll: -0.2544, r_hip_pitch: 0.6455, r_knee: 0.7539, r_ankle_pitch: 0.2494,
    r_ankle_roll: 0.0722}
- beat: 5.75
  pose: {head_pan: -0.0878, head_tilt: 0.0339, l_shoulder_pitch: -0.0627, l_shoulder_roll: 0.5189, l_elbow: 1.8418, r_shoulder_pitch: -0.2869, r_shoulder_roll: -0.729, r_elbow: 1.8477, l_hip_yaw: 0.5258,
    l_hip_roll: -0.3347, l_hip_pitch: 0.2795, l_knee: 0.5505, l_ankle_pitch: 0.376, l_ankle_roll: 0.1237, r_hip_yaw: 0.5299, r_hip_roll: -0.3013, r_hip_pitch: 0.6306, r_knee: 0.8161, r_ankle_pitch: 0.2894,
    r_ankle_roll: 0.09}
- beat: 5.875
  pose: {head_pan: -0.0774, head_tilt: 0.054, l_shoulder_pitch: -0.0236, l_shoulder_roll: 0.5837, l_elbow: 1.7273, r_shoulder_pitch: -0.1824, r_shoulder_roll: -0.6675, r_elbow: 1.7798, l_hip_yaw: 0.5455,
    l_hip_roll: -0.3516, l_hip_pitch: 0.2344, l_knee: 0.5445, l_ankle_pitch: 0.3852, l_ankle_roll: 0.1272, r_hip_yaw: 0.548, r_hip_roll: -0.3227, r_hip_pitch: 0.6152, r_knee: 0.8596, r_ankle_pitch: 0.3188,
    r_ankle_roll: 0.0983}
- beat: 6
  pose: {head_pan: -0.057, head_tilt: 0.0598, l_shoulder_pitch: 0.0597, l_shoulder_roll: 0.5524, l_elbow: 1.5845, r_shoulder_pitch: -0.0404, r_shoulder_roll: -0.5793, r_elbow: 1.6789, l_hip_yaw: 0.5121,
    l_hip_roll: -0.3431, l_hip_pitch: 0.2316, l_knee: 0.5459, l_ankle_pitch: 0.3802, l_ankle_roll: 0.1269, r_hip_yaw: 0.5146, r_hip_roll: -0.3082, r_hip_pitch: 0.6043, r_knee: 0.8677, r_ankle_pitch: 0.3285,
    r_ankle_roll: 0.092}
- beat: 6.125
  pose: {head_pan: -0.0437, head_tilt: 0.051, l_shoulder_pitch: 0.1006, l_shoulder_roll: 0.4618, l_elbow: 1.4526, r_shoulder_pitch: 0.1, r_shoulder_roll: -0.5123, r_elbow: 1.6233, l_hip_yaw: 0.4207, l_hip_roll: -0.3021,
    l_hip_pitch: 0.2714, l_knee: 0.5575, l_ankle_pitch: 0.3631, l_ankle_roll: 0.1199, r_hip_yaw: 0.4248, r_hip_roll: -0.2515, r_hip_pitch: 0.5927, r_knee: 0.8364, r_ankle_pitch: 0.3199, r_ankle_roll: 0.0691}
- beat: 6.25
  pose: {head_pan: -0.0453, head_tilt: 0.0316, l_shoulder_pitch: 0.0967, l_shoulder_roll: 0.3713, l_elbow: 1.3908, r_shoulder_pitch: 0.1919, r_shoulder_roll: -0.4806, r_elbow: 1.657, l_hip_yaw: 0.2873,
    l_hip_roll: -0.2127, l_hip_pitch: 0.3472, l_knee: 0.5878, l_ankle_pitch: 0.3423, l_ankle_roll: 0.0989, r_hip_yaw: 0.2935, r_hip_roll: -0.1439, r_hip_pitch: 0.566, r_knee: 0.7552, r_ankle_pitch: 0.2902,
    r_ankle_roll: 0.0299}
- beat: 6.375
  pose: {head_pan: -0.0551, head_tilt: 0.0219, l_shoulder_pitch: 0.1298, l_shoulder_roll: 0.2886, l_elbow: 1.439, r_shoulder_pitch: 0.1832, r_shoulder_roll: -0.478, r_elbow: 1.7519, l_hip_yaw: 0.1395, l_hip_roll: -0.0857,
    l_hip_pitch: 0.4465, l_knee: 0.6356, l_ankle_pitch: 0.3229, l_ankle_roll: 0.0651, r_hip_yaw: 0.1477, r_hip_roll: -0.0053, r_hip_pitch: 0.5267, r_knee: 0.6376, r_ankle_pitch: 0.2447, r_ankle_roll: -0.0154}
- beat: 6.5
  pose: {head_pan: -0.0611, head_tilt: 0.0316, l_shoulder_pitch: 0.2211, l_shoulder_roll: 0.2163, l_elbow: 1.5624, r_shoulder_pitch: 0.0829, r_shoulder_roll: -0.4967, r_elbow: 1.8345, l_hip_yaw: -0.0111,
    l_hip_roll: 0.0574, l_hip_pitch: 0.5551, l_knee: 0.6963, l_ankle_pitch: 0.3077, l_ankle_roll: 0.0235, r_hip_yaw: -0.0013, r_hip_roll: 0.1399, r_hip_pitch: 0.4881, r_knee: 0.5238, r_ankle_pitch: 0.2035,
    r_ankle_roll: -0.0593}
- beat: 6.625
  pose: {head_pan: -0.0604, head_tilt: 0.0611, l_shoulder_pitch: 0.3362, l_shoulder_roll: 0.1685, l_elbow: 1.7103, r_shoulder_pitch: -0.0556, r_shoulder_roll: -0.535, r_elbow: 1.8264, l_hip_yaw: -0.1605,
    l_hip_roll: 0.1962, l_hip_pitch: 0.6475, l_knee: 0.7596, l_ankle_pitch: 0.2994, l_ankle_roll: -0.0186, r_hip_yaw: -0.1499, r_hip_roll: 0.2702, r_hip_pitch: 0.4501, r_knee: 0.4452, r_ankle_pitch: 0.1851,
    r_ankle_roll: -0.0932}
- beat: 6.75
  pose: {head_pan: -0.0689, head_tilt: 0.1123, l_shoulder_pitch: 0.4252, l_shoulder_roll: 0.1462, l_elbow: 1.8611, r_shoulder_pitch: -0.1833, r_shoulder_roll: -0.6092, r_elbow: 1.7175, l_hip_yaw: -0.2986,
    l_hip_roll: 0.3004, l_hip_pitch: 0.6802, l_knee: 0.8039, l_ankle_pitch: 0.3013, l_ankle_roll: -0.0463, r_hip_yaw: -0.2893, r_hip_roll: 0.3552, r_hip_pitch: 0.382, r_knee: 0.3885, r_ankle_pitch: 0.1872,
    r_ankle_roll: -0.1016}
- beat: 6.875
  pose: {head_pan: -0.0825, head_tilt: 0.1659, l_shoulder_pitch: 0.4495, l_shoulder_roll: 0.1178, l_elbow: 2.0096, r_shoulder_pitch: -0.2811, r_shoulder_roll: -0.6842, r_elbow: 1.576, l_hip_yaw: -0.4048,
    l_hip_roll: 0.3549, l_hip_pitch: 0.656, l_knee: 0.8309, l_ankle_pitch: 0.3164, l_ankle_roll: -0.0556, r_hip_yaw: -0.3986, r_hip_roll: 0.3908, r_hip_pitch: 0.286, r_knee: 0.3391, r_ankle_pitch: 0.1967,
    r_ankle_roll: -0.0917}
- beat: 7
  pose: {head_pan: -0.0871, head_tilt: 0.182, l_shoulder_pitch: 0.4152, l_shoulder_roll: 0.0834, l_elbow: 2.1418, r_shoulder_pitch: -0.3678, r_shoulder_roll: -0.6901, r_elbow: 1.4486, l_hip_yaw: -0.4645,
    l_hip_roll: 0.3729, l_hip_pitch: 0.6136, l_knee: 0.8536, l_ankle_pitch: 0.3412, l_ankle_roll: -0.06, r_hip_yaw: -0.4611, r_hip_roll: 0.399, r_hip_pitch: 0.2059, r_knee: 0.3175, r_ankle_pitch: 0.214,
    r_ankle_roll: -0.0861}
- beat: 7.125
  pose: {head_pan: -0.0831, head_tilt: 0.1408, l_shoulder_pitch: 0.3889, l_shoulder_roll: 0.0751, l_elbow: 2.2202, r_shoulder_pitch: -0.4487, r_shoulder_roll: -0.6047, r_elbow: 1.3896, l_hip_yaw: -0.477,
    l_hip_roll: 0.3713, l_hip_pitch: 0.584, l_knee: 0.8701, l_ankle_pitch: 0.3631, l_ankle_roll: -0.069, r_hip_yaw: -0.4746, r_hip_roll: 0.3982, r_hip_pitch: 0.176, r_knee: 0.3356, r_ankle_pitch: 0.2375,
    r_ankle_roll: -0.0958}
- beat: 7.25
  pose: {head_pan: -0.0683, head_tilt: 0.0734, l_shoulder_pitch: 0.4473, l_shoulder_roll: 0.0994, l_elbow: 2.1947, r_shoulder_pitch: -0.4571, r_shoulder_roll: -0.4786, r_elbow: 1.4472, l_hip_yaw: -0.4439,
    l_hip_roll: 0.3465, l_hip_pitch: 0.5811, l_knee: 0.8637, l_ankle_pitch: 0.3638, l_ankle_roll: -0.0754, r_hip_yaw: -0.4403, r_hip_roll: 0.3835, r_hip_pitch: 0.2141, r_knee: 0.389, r_ankle_pitch: 0.2573,
    r_ankle_roll: -0.1124}
- beat: 7.375
  pose: {head_pan: -0.0339, head_tilt: 0.0239, l_shoulder_pitch: 0.5701, l_shoulder_roll: 0.1085, l_elbow: 2.0885, r_shoulder_pitch: -0.3711, r_shoulder_roll: -0.3861, r_elbow: 1.5553, l_hip_yaw: -0.3796,
    l_hip_roll: 0.2786, l_hip_pitch: 0.5928, l_knee: 0.8173, l_ankle_pitch: 0.3343, l_ankle_roll: -0.0639, r_hip_yaw: -0.3728, r_hip_roll: 0.3313, r_hip_pitch: 0.3076, r_knee: 0.4638, r_ankle_pitch: 0.2676,
    r_ankle_roll: -0.117}
- beat: 7.5
  pose: {head_pan: 0.0183, head_tilt: 0.004, l_shoulder_pitch: 0.7161, l_shoulder_roll: 0.0685, l_elbow: 1.9466, r_shoulder_pitch: -0.2343, r_shoulder_roll: -0.345, r_elbow: 1.6228, l_hip_yaw: -0.2945,
    l_hip_roll: 0.1623, l_hip_pitch: 0.6003, l_knee: 0.7293, l_ankle_pitch: 0.2806, l_ankle_roll: -0.0304, r_hip_yaw: -0.283, r_hip_roll: 0.2314, r_hip_pitch: 0.4324, r_knee: 0.5473, r_ankle_pitch: 0.2681,
    r_ankle_roll: -0.1004}
- beat: 7.625
  pose: {head_pan: 0.0765, head_tilt: 0.0081, l_shoulder_pitch: 0.8604, l_shoulder_roll: -0.0193, l_elbow: 1.7964, r_shoulder_pitch: -0.0845, r_shoulder_roll: -0.2955, r_elbow: 1.595, l_hip_yaw: -0.1961,
    l_hip_roll: 0.0187, l_hip_pitch: 0.5932, l_knee: 0.6191, l_ankle_pitch: 0.2205, l_ankle_roll: 0.0145, r_hip_yaw: -0.1795, r_hip_roll: 0.0996, r_hip_pitch: 0.5614, r_knee: 0.6274, r_ankle_pitch: 0.261,
    r_ankle_roll: -0.0681}
- beat: 7.75
  pose: {head_pan: 0.1226, head_tilt: 0.032, l_shoulder_pitch: 0.9724, l_shoulder_roll: -0.114, l_elbow: 1.6453, r_shoulder_pitch: 0.0665, r_shoulder_roll: -0.1853, r_elbow: 1.4963, l_hip_yaw: -0.0927,
    l_hip_roll: -0.129, l_hip_pitch: 0.5724, l_knee: 0.5159, l_ankle_pitch: 0.1733, l_ankle_roll: 0.0594, r_hip_yaw: -0.0725, r_hip_roll: -0.0443, r_hip_pitch: 0.676, r_knee: 0.7018, r_ankle_pitch: 0.2534,
    r_ankle_roll: -0.0276}
- beat: 7.875
  pose: {head_pan: 0.1401, head_tilt: 0.0749, l_shoulder_pitch: 1.023, l_shoulder_roll: -0.174, l_elbow: 1.4943, r_shoulder_pitch: 0.2175, r_shoulder_roll: -0.0554, r_elbow: 1.3948, l_hip_yaw: 0.0111, l_hip_roll: -0.2615,
    l_hip_pitch: 0.5374, l_knee: 0.4333, l_ankle_pitch: 0.1456, l_ankle_roll: 0.0984, r_hip_yaw: 0.0321, r_hip_roll: -0.181, r_hip_pitch: 0.7597, r_knee: 0.7629, r_ankle_pitch: 0.2483, r_ankle_roll: 0.0153}
- beat: 8
  pose: {head_pan: 0.127, head_tilt: 0.1268, l_shoulder_pitch: 1.0168, l_shoulder_roll: -0.1959, l_elbow: 1.3432, r_shoulder_pitch: 0.3666, r_shoulder_roll: 0.0537, r_elbow: 1.3066, l_hip_yaw: 0.1165, l_hip_roll: -0.3531,
    l_hip_pitch: 0.477, l_knee: 0.362, l_ankle_pitch: 0.1324, l_ankle_roll: 0.122, r_hip_yaw: 0.1351, r_hip_roll: -0.2833, r_hip_pitch: 0.7885, r_knee: 0.7854, r_ankle_pitch: 0.2386, r_ankle_roll: 0.0501}
- beat: 8.125
  pose: {head_pan: 0.0964, head_tilt: 0.1692, l_shoulder_pitch: 0.9737, l_shoulder_roll: -0.1989, l_elbow: 1.1923, r_shoulder_pitch: 0.5048, r_shoulder_roll: 0.1167, r_elbow: 1.2173, l_hip_yaw: 0.2099,
    l_hip_roll: -0.3917, l_hip_pitch: 0.4039, l_knee: 0.3121, l_ankle_pitch: 0.133, l_ankle_roll: 0.1288, r_hip_yaw: 0.2246, r_hip_roll: -0.3329, r_hip_pitch: 0.7658, r_knee: 0.7733, r_ankle_pitch: 0.2271,
    r_ankle_roll: 0.0685}
- beat: 8.25
  pose: {head_pan: 0.0635, head_tilt: 0.1796, l_shoulder_pitch: 0.8989, l_shoulder_roll: -0.1899, l_elbow: 1.0446, r_shoulder_pitch: 0.5992, r_shoulder_roll: 0.1123, r_elbow: 1.1115, l_hip_yaw: 0.26, l_hip_roll: -0.3984,
    l_hip_pitch: 0.3575, l_knee: 0.3099, l_ankle_pitch: 0.1501, l_ankle_roll: 0.1322, r_hip_yaw: 0.2719, r_hip_roll: -0.3437, r_hip_pitch: 0.7326, r_knee: 0.7696, r_ankle_pitch: 0.2304, r_ankle_roll: 0.0765}
- beat: 8.375
  pose: {head_pan: 0.0348, head_tilt: 0.1551, l_shoulder_pitch: 0.8002, l_shoulder_roll: -0.1492, l_elbow: 0.9226, r_shoulder_pitch: 0.6148, r_shoulder_roll: 0.0501, r_elbow: 0.9966, l_hip_yaw: 0.2663,
    l_hip_roll: -0.3926, l_hip_pitch: 0.35, l_knee: 0.3476, l_ankle_pitch: 0.177, l_ankle_roll: 0.1376, r_hip_yaw: 0.2774, r_hip_roll: -0.3358, r_hip_pitch: 0.7133, r_knee: 0.784, r_ankle_pitch: 0.2462,
    r_ankle_roll: 0.08}
- beat: 8.5
  pose: {head_pan: 0.0088, head_tilt: 0.1116, l_shoulder_pitch: 0.694, l_shoulder_roll: -0.0578, l_elbow: 0.8783, r_shoulder_pitch: 0.5434, r_shoulder_roll: -0.0414, r_elbow: 0.9156, l_hip_yaw: 0.2425,
    l_hip_roll: -0.3642, l_hip_pitch: 0.3803, l_knee: 0.4184, l_ankle_pitch: 0.2113, l_ankle_roll: 0.1385, r_hip_yaw: 0.2543, r_hip_roll: -0.3003, r_hip_pitch: 0.7032, r_knee: 0.7943, r_ankle_pitch: 0.2605,
    r_ankle_roll: 0.0736}
- beat: 8.625
  pose: {head_pan: -0.0079, head_tilt: 0.0701, l_shoulder_pitch: 0.6247, l_shoulder_roll: 0.0683, l_elbow: 0.9449, r_shoulder_pitch: 0.4137, r_shoulder_roll: -0.1353, r_elbow: 0.9303, l_hip_yaw: 0.1967,
    l_hip_roll: -0.2974, l_hip_pitch: 0.4337, l_knee: 0.5017, l_ankle_pitch: 0.2433, l_ankle_roll: 0.1253, r_hip_yaw: 0.2103, r_hip_roll: -0.2227, r_hip_pitch: 0.6849, r_knee: 0.773, r_ankle_pitch: 0.2601,
    r_ankle_roll: 0.0495}
- beat: 8.75
  pose: {head_pan: -0.0125, head_tilt: 0.045, l_shoulder_pitch: 0.6491, l_shoulder_roll: 0.1869, l_elbow: 1.0793, r_shoulder_pitch: 0.2654, r_shoulder_roll: -0.2296, r_elbow: 1.0408, l_hip_yaw: 0.1401,
    l_hip_roll: -0.1977, l_hip_pitch: 0.4917, l_knee: 0.5714, l_ankle_pitch: 0.2624, l_ankle_roll: 0.0967, r_hip_yaw: 0.156, r_hip_roll: -0.1134, r_hip_pitch: 0.6515, r_knee: 0.7107, r_ankle_pitch: 0.2398,
    r_ankle_roll: 0.0109}
- beat: 8.875
  pose: {head_pan: -0.0164, head_tilt: 0.0378, l_shoulder_pitch: 0.7483, l_shoulder_roll: 0.2914, l_elbow: 1.2282, r_shoulder_pitch: 0.1146, r_shoulder_roll: -0.3359, r_elbow: 1.1839, l_hip_yaw: 0.0898,
    l_hip_roll: -0.0871, l_hip_pitch: 0.5564, l_knee: 0.6374, l_ankle_pitch: 0.2771, l_ankle_roll: 0.0617, r_hip_yaw: 0.1077, r_hip_roll: 0.0026, r_hip_pitch: 0.6182, r_knee: 0.6301, r_ankle_pitch: 0.2074,
    r_ankle_roll: -0.0298}
- beat: 9
  pose: {head_pan: -0.021, head_tilt: 0.0454, l_shoulder_pitch: 0.8579, l_shoulder_roll: 0.4036, l_elbow: 1.3759, r_shoulder_pitch: -0.0357, r_shoulder_roll: -0.4586, r_elbow: 1.325, l_hip_yaw: 0.0554,
    l_hip_roll: 0.02, l_hip_pitch: 0.626, l_knee: 0.7093, l_ankle_pitch: 0.2963, l_ankle_roll: 0.0261, r_hip_yaw: 0.0752, r_hip_roll: 0.1107, r_hip_pitch: 0.5953, r_knee: 0.5557, r_ankle_pitch: 0.1748,
    r_ankle_roll: -0.0667}
- beat: 9.125
  pose: {head_pan: -0.0243, head_tilt: 0.0578, l_shoulder_pitch: 0.8969, l_shoulder_roll: 0.5259, l_elbow: 1.5026, r_shoulder_pitch: -0.1792, r_shoulder_roll: -0.589, r_elbow: 1.4423, l_hip_yaw: 0.0386,
    l_hip_roll: 0.1106, l_hip_pitch: 0.6874, l_knee: 0.7793, l_ankle_pitch: 0.3199, l_ankle_roll: -0.0053, r_hip_yaw: 0.0596, r_hip_roll: 0.1992, r_hip_pitch: 0.5826, r_knee: 0.5031, r_ankle_pitch: 0.1518,
    r_ankle_roll: -0.0963}
- beat: 9.25
  pose: {head_pan: -0.0248, head_tilt: 0.0608, l_shoulder_pitch: 0.825, l_shoulder_roll: 0.6085, l_elbow: 1.5533, r_shoulder_pitch: -0.2856, r_shoulder_roll: -0.7212, r_elbow: 1.5415, l_hip_yaw: 0.0306,
    l_hip_roll: 0.1673, l_hip_pitch: 0.7212, l_knee: 0.8263, l_ankle_pitch: 0.3392, l_ankle_roll: -0.0252, r_hip_yaw: 0.0519, r_hip_roll: 0.2536, r_hip_pitch: 0.5729, r_knee: 0.4776, r_ankle_pitch: 0.1432,
    r_ankle_roll: -0.1139}
- beat: 9.375
  pose: {head_pan: -0.0233, head_tilt: 0.0497, l_shoulder_pitch: 0.693, l_shoulder_roll: 0.6026, l_elbow: 1.5113, r_shoulder_pitch: -0.3191, r_shoulder_roll: -0.861, r_elbow: 1.6589, l_hip_yaw: 0.0257,
    l_hip_roll: 0.181, l_hip_pitch: 0.7208, l_knee: 0.8394, l_ankle_pitch: 0.3477, l_ankle_roll: -0.0292, r_hip_yaw: 0.0465, r_hip_roll: 0.2669, r_hip_pitch: 0.5625, r_knee: 0.4753, r_ankle_pitch: 0.1465,
    r_ankle_roll: -0.1173}
- beat: 9.5
  pose: {head_pan: -0.0322, head_tilt: 0.0313, l_shoulder_pitch: 0.5441, l_shoulder_roll: 0.5197, l_elbow: 1.4402, r_shoulder_pitch: -0.3034, r_shoulder_roll: -1.0077, r_elbow: 1.797, l_hip_yaw: 0.0272,
    l_hip_roll: 0.1661, l_hip_pitch: 0.7003, l_knee: 0.8309, l_ankle_pitch: 0.3494, l_ankle_roll: -0.0222, r_hip_yaw: 0.0471, r_hip_roll: 0.253, r_hip_pitch: 0.5531, r_knee: 0.4843, r_ankle_pitch: 0.1542,
    r_ankle_roll: -0.1113}
- beat: 9.625
  pose: {head_pan: -0.0617, head_tilt: 0.0131, l_shoulder_pitch: 0.3943, l_shoulder_roll: 0.4331, l_elbow: 1.4132, r_shoulder_pitch: -0.3185, r_shoulder_roll: -1.1477, r_elbow: 1.9271, l_hip_yaw: 0.038,
    l_hip_roll: 0.1524, l_hip_pitch: 0.686, l_knee: 0.8253, l_ankle_pitch: 0.3529, l_ankle_roll: -0.0158, r_hip_yaw: 0.0576, r_hip_roll: 0.2401, r_hip_pitch: 0.5492, r_knee: 0.4891, r_ankle_pitch: 0.1573,
    r_ankle_roll: -0.1055}
- beat: 9.75
  pose: {head_pan: -0.0926, head_tilt: -0.0114, l_shoulder_pitch: 0.2579, l_shoulder_roll: 0.4187, l_elbow: 1.4275, r_shoulder_pitch: -0.3506, r_shoulder_roll: -1.2369, r_elbow: 1.9995, l_hip_yaw: 0.0622,
    l_hip_roll: 0.1418, l_hip_pitch: 0.6801, l_knee: 0.8244, l_ankle_pitch: 0.3589, l_ankle_roll: -0.0118, r_hip_yaw: 0.0818, r_hip_roll: 0.2294, r_hip_pitch: 0.5528, r_knee: 0.4891, r_ankle_pitch: 0.1545,
    r_ankle_roll: -0.1015}
- beat: 9.875
  pose: {head_pan: -0.1033, head_tilt: -0.0406, l_shoulder_pitch: 0.1779, l_shoulder_roll: 0.4453, l_elbow: 1.4408, r_shoulder_pitch: -0.3085, r_shoulder_roll: -1.2265, r_elbow: 1.9899, l_hip_yaw: 0.0977,
    l_hip_roll: 0.1153, l_hip_pitch: 0.6691, l_knee: 0.8123, l_ankle_pitch: 0.3602, l_ankle_roll: -0.003, r_hip_yaw: 0.1175, r_hip_roll: 0.203, r_hip_pitch: 0.5641, r_knee: 0.4936, r_ankle_pitch: 0.1496,
    r_ankle_roll: -0.0928}
- beat: 10
  pose: {head_pan: -0.0944, head_tilt: -0.0591, l_shoulder_pitch: 0.2009, l_shoulder_roll: 0.4309, l_elbow: 1.4094, r_shoulder_pitch: -0.1897, r_shoulder_roll: -1.1243, r_elbow: 1.918, l_hip_yaw: 0.1307,
    l_hip_roll: 0.0679, l_hip_pitch: 0.6534, l_knee: 0.7809, l_ankle_pitch: 0.3491, l_ankle_roll: 0.0133, r_hip_yaw: 0.1507, r_hip_roll: 0.1557, r_hip_pitch: 0.5851, r_knee: 0.5066, r_ankle_pitch: 0.1453,
    r_ankle_roll: -0.0767}
- beat: 10.125
  pose: {head_pan: -0.0727, head_tilt: -0.0578, l_shoulder_pitch: 0.315, l_shoulder_roll: 0.3351, l_elbow: 1.3102, r_shoulder_pitch: -0.0424, r_shoulder_roll: -0.9809, r_elbow: 1.8122, l_hip_yaw: 0.1445,
    l_hip_roll: 0.0003, l_hip_pitch: 0.6348, l_knee: 0.7263, l_ankle_pitch: 0.3206, l_ankle_roll: 0.0376, r_hip_yaw: 0.1652, r_hip_roll: 0.0885, r_hip_pitch: 0.6166, r_knee: 0.5336, r_ankle_pitch: 0.1469,
    r_ankle_roll: -0.053}
- beat: 10.25
  pose: {head_pan: -0.0392, head_tilt: -0.0416, l_shoulder_pitch: 0.4558, l_shoulder_roll: 0.1955, l_elbow: 1.1711, r_shoulder_pitch: 0.1084, r_shoulder_roll: -0.8304, r_elbow: 1.6812, l_hip_yaw: 0.13,
    l_hip_roll: -0.079, l_hip_pitch: 0.6143, l_knee: 0.6548, l_ankle_pitch: 0.2782, l_ankle_roll: 0.066, r_hip_yaw: 0.1515, r_hip_roll: 0.0094, r_hip_pitch: 0.6565, r_knee: 0.5803, r_ankle_pitch: 0.1607,
    r_ankle_roll: -0.025}
- beat: 10.375
  pose: {head_pan: 0.0, head_tilt: -0.0247, l_shoulder_pitch: 0.577, l_shoulder_roll: 0.0545, l_elbow: 1.0239, r_shoulder_pitch: 0.2591, r_shoulder_roll: -0.6794, r_elbow: 1.5375, l_hip_yaw: 0.0898, l_hip_roll: -0.1506,
    l_hip_pitch: 0.5915, l_knee: 0.5866, l_ankle_pitch: 0.2353, l_ankle_roll: 0.0912, r_hip_yaw: 0.1116, r_hip_roll: -0.062, r_hip_pitch: 0.6912, r_knee: 0.6424, r_ankle_pitch: 0.1891, r_ankle_roll: 0.0}
- beat: 10.5
  pose: {head_pan: 0.0267, head_tilt: -0.0213, l_shoulder_pitch: 0.6477, l_shoulder_roll: -0.0467, l_elbow: 0.8924, r_shoulder_pitch: 0.4044, r_shoulder_roll: -0.5294, r_elbow: 1.4049, l_hip_yaw: 0.0368,
    l_hip_roll: -0.1919, l_hip_pitch: 0.5675, l_knee: 0.5439, l_ankle_pitch: 0.207, l_ankle_roll: 0.1049, r_hip_yaw: 0.0578, r_hip_roll: -0.1029, r_hip_pitch: 0.7026, r_knee: 0.6998, r_ankle_pitch: 0.2247,
    r_ankle_roll: 0.0134}
- beat: 10.625
  pose: {head_pan: 0.0266, head_tilt: -0.0314, l_shoulder_pitch: 0.655, l_shoulder_roll: -0.0498, l_elbow: 0.8289, r_shoulder_pitch: 0.5156, r_shoulder_roll: -0.3886, r_elbow: 1.3362, l_hip_yaw: -0.0204,
    l_hip_roll: -0.1919, l_hip_pitch: 0.5476, l_knee: 0.5337, l_ankle_pitch: 0.1973, l_ankle_roll: 0.1021, r_hip_yaw: -0.001, r_hip_roll: -0.102, r_hip_pitch: 0.6838, r_knee: 0.732, r_ankle_pitch: 0.2565,
    r_ankle_roll: 0.0103}
- beat: 10.75
  pose: {head_pan: 0.0171, head_tilt: -0.0363, l_shoulder_pitch: 0.6005, l_shoulder_roll: 0.0314, l_elbow: 0.8799, r_shoulder_pitch: 0.5301, r_shoulder_roll: -0.2847, r_elbow: 1.38, l_hip_yaw: -0.09, l_hip_roll: -0.1703,
    l_hip_pitch: 0.5336, l_knee: 0.5365, l_ankle_pitch: 0.1943, l_ankle_roll: 0.0902, r_hip_yaw: -0.0725, r_hip_roll: -0.0807, r_hip_pitch: 0.65, r_knee: 0.748, r_ankle_pitch: 0.2873, r_ankle_roll: -0.0011}
- beat: 10.875
  pose: {head_pan: 0.0137, head_tilt: -0.0296, l_shoulder_pitch: 0.5097, l_shoulder_roll: 0.1191, l_elbow: 1.0046, r_shoulder_pitch: 0.443, r_shoulder_roll: -0.2247, r_elbow: 1.5006, l_hip_yaw: -0.165,
    l_hip_roll: -0.1491, l_hip_pitch: 0.5206, l_knee: 0.5407, l_ankle_pitch: 0.1939, l_ankle_roll: 0.0785, r_hip_yaw: -0.1496, r_hip_roll: -0.0613, r_hip_pitch: 0.6128, r_knee: 0.7605, r_ankle_pitch: 0.3199,
    r_ankle_roll: -0.0106}
- beat: 11
  pose: {head_pan: 0.0124, head_tilt: -0.0229, l_shoulder_pitch: 0.4401, l_shoulder_roll: 0.1849, l_elbow: 1.1526, r_shoulder_pitch: 0.3096, r_shoulder_roll: -0.191, r_elbow: 1.6476, l_hip_yaw: -0.2211,
    l_hip_roll: -0.1333, l_hip_pitch: 0.5026, l_knee: 0.5497, l_ankle_pitch: 0.2015, l_ankle_roll: 0.0701, r_hip_yaw: -0.2078, r_hip_roll: -0.0479, r_hip_pitch: 0.5718, r_knee: 0.7668, r_ankle_pitch: 0.348,
    r_ankle_roll: -0.0164}
- beat: 11.125
  pose: {head_pan: 0.0063, head_tilt: -0.0314, l_shoulder_pitch: 0.4476, l_shoulder_roll: 0.2451, l_elbow: 1.3036, r_shoulder_pitch: 0.1992, r_shoulder_roll: -0.2097, r_elbow: 1.7981, l_hip_yaw: -0.2398,
    l_hip_roll: -0.126, l_hip_pitch: 0.4736, l_knee: 0.566, l_ankle_pitch: 0.2205, l_ankle_roll: 0.0666, r_hip_yaw: -0.2289, r_hip_roll: -0.0413, r_hip_pitch: 0.5257, r_knee: 0.7662, r_ankle_pitch: 0.3677,
    r_ankle_roll: -0.0188}
- beat: 11.25
  pose: {head_pan: -0.0011, head_tilt: -0.0567, l_shoulder_pitch: 0.5341, l_shoulder_roll: 0.3276, l_elbow: 1.454, r_shoulder_pitch: 0.1844, r_shoulder_roll: -0.3045, r_elbow: 1.9423, l_hip_yaw: -0.2305,
    l_hip_roll: -0.1303, l_hip_pitch: 0.4313, l_knee: 0.5852, l_ankle_pitch: 0.2473, l_ankle_roll: 0.0686, r_hip_yaw: -0.2225, r_hip_roll: -0.0447, r_hip_pitch: 0.4759, r_knee: 0.7683, r_ankle_pitch: 0.3852,
    r_ankle_roll: -0.0175}
- beat: 11.375
  pose: {head_pan: -0.0054, head_tilt: -0.0922, l_shoulder_pitch: 0.6634, l_shoulder_roll: 0.4413, l_elbow: 1.5967, r_shoulder_pitch: 0.2718, r_shoulder_roll: -0.4327, r_elbow: 2.0513, l_hip_yaw: -0.2097,
    l_hip_roll: -0.1445, l_hip_pitch: 0.3771, l_knee: 0.6035, l_ankle_pitch: 0.278, l_ankle_roll: 0.0742, r_hip_yaw: -0.2053, r_hip_roll: -0.0574, r_hip_pitch: 0.4222, r_knee: 0.7782, r_ankle_pitch: 0.4073,
    r_ankle_roll: -0.013}
- beat: 11.5
  pose: {head_pan: -0.0069, head_tilt: -0.1337, l_shoulder_pitch: 0.8064, l_shoulder_roll: 0.5658, l_elbow: 1.6996, r_shoulder_pitch: 0.411, r_shoulder_roll: -0.5534, r_elbow: 2.0743, l_hip_yaw: -0.1849,
    l_hip_roll: -0.1654, l_hip_pitch: 0.3142, l_knee: 0.6189, l_ankle_pitch: 0.3101, l_ankle_roll: 0.0822, r_hip_yaw: -0.1845, r_hip_roll: -0.0771, r_hip_pitch: 0.3662, r_knee: 0.796, r_ankle_pitch: 0.4351,
    r_ankle_roll: -0.0062}
- beat: 11.625
  pose: {head_pan: -0.0057, head_tilt: -0.1716, l_shoulder_pitch: 0.9526, l_shoulder_roll: 0.6678, l_elbow: 1.7013, r_shoulder_pitch: 0.5612, r_shoulder_roll: -0.637, r_elbow: 1.9902, l_hip_yaw: -0.1556,
    l_hip_roll: -0.1892, l_hip_pitch: 0.2522, l_knee: 0.6289, l_ankle_pitch: 0.3388, l_ankle_roll: 0.0912, r_hip_yaw: -0.1591, r_hip_roll: -0.1, r_hip_pitch: 0.3178, r_knee: 0.8187, r_ankle_pitch: 0.4635,
    r_ankle_roll: 0.0019}
- beat: 11.75
  pose: {head_pan: -0.003, head_tilt: -0.179, l_shoulder_pitch: 1.1006, l_shoulder_roll: 0.7458, l_elbow: 1.6122, r_shoulder_pitch: 0.7123, r_shoulder_roll: -0.6782, r_elbow: 1.8585, l_hip_yaw: -0.1203,
    l_hip_roll: -0.2086, l_hip_pitch: 0.2137, l_knee: 0.6289, l_ankle_pitch: 0.3541, l_ankle_roll: 0.0985, r_hip_yaw: -0.1258, r_hip_roll: -0.1187, r_hip_pitch: 0.2999, r_knee: 0.8386, r_ankle_pitch: 0.4787,
    r_ankle_roll: 0.0084}
- beat: 11.875
  pose: {head_pan: -0.0038, head_tilt: -0.1335, l_shoulder_pitch: 1.2405, l_shoulder_roll: 0.8347, l_elbow: 1.5302, r_shoulder_pitch: 0.8633, r_shoulder_roll: -0.7263, r_elbow: 1.746, l_hip_yaw: -0.0821,
    l_hip_roll: -0.2114, l_hip_pitch: 0.2164, l_knee: 0.6217, l_ankle_pitch: 0.3534, l_ankle_roll: 0.1003, r_hip_yaw: -0.0869, r_hip_roll: -0.1202, r_hip_pitch: 0.3219, r_knee: 0.8417, r_ankle_pitch: 0.4688,
    r_ankle_roll: 0.0089}
- beat: 12
  pose: {head_pan: -0.0093, head_tilt: -0.0484, l_shoulder_pitch: 1.345, l_shoulder_roll: 0.9479, l_elbow: 1.5403, r_shoulder_pitch: 1.0144, r_shoulder_roll: -0.8246, r_elbow: 1.7138, l_hip_yaw: -0.0503,
    l_hip_roll: -0.1921, l_hip_pitch: 0.2504, l_knee: 0.6176, l_ankle_pitch: 0.3462, l_ankle_roll: 0.0949, r_hip_yaw: -0.0523, r_hip_roll: -0.0992, r_hip_pitch: 0.3617, r_knee: 0.8218, r_ankle_pitch: 0.4394,
    r_ankle_roll: 0.0019}
- beat: 12.125
  pose: {head_pan: -0.0081, head_tilt: 0.0338, l_shoulder_pitch: 1.3904, l_shoulder_roll: 1.0431, l_elbow: 1.6485, r_shoulder_pitch: 1.1655, r_shoulder_roll: -0.9515, r_elbow: 1.7912, l_hip_yaw: -0.033,
    l_hip_roll: -0.1662, l_hip_pitch: 0.2779, l_knee: 0.6221, l_ankle_pitch: 0.3463, l_ankle_roll: 0.0873, r_hip_yaw: -0.0328, r_hip_roll: -0.0718, r_hip_pitch: 0.3821, r_knee: 0.7958, r_ankle_pitch: 0.4158,
    r_ankle_roll: -0.0071}
- beat: 12.25
  pose: {head_pan: 0.0034, head_tilt: 0.0841, l_shoulder_pitch: 1.4193, l_shoulder_roll: 1.0692, l_elbow: 1.7819, r_shoulder_pitch: 1.3165, r_shoulder_roll: -1.0405, r_elbow: 1.9154, l_hip_yaw: -0.0238,
    l_hip_roll: -0.1528, l_hip_pitch: 0.274, l_knee: 0.6296, l_ankle_pitch: 0.357, l_ankle_roll: 0.0837, r_hip_yaw: -0.0237, r_hip_roll: -0.0577, r_hip_pitch: 0.3726, r_knee: 0.7855, r_ankle_pitch: 0.4142,
    r_ankle_roll: -0.0114}
- beat: 12.375
  pose: {head_pan: 0.0102, head_tilt: 0.1042, l_shoulder_pitch: 1.4722, l_shoulder_roll: 1.0239, l_elbow: 1.8724, r_shoulder_pitch: 1.4676, r_shoulder_roll: -1.0491, r_elbow: 2.0048, l_hip_yaw: -0.0135,
    l_hip_roll: -0.1493, l_hip_pitch: 0.2452, l_knee: 0.6384, l_ankle_pitch: 0.3752, l_ankle_roll: 0.0832, r_hip_yaw: -0.0152, r_hip_roll: -0.0539, r_hip_pitch: 0.3438, r_knee: 0.789, r_ankle_pitch: 0.4274,
    r_ankle_roll: -0.0123}
- beat: 12.5
  pose: {head_pan: 0.0008, head_tilt: 0.1063, l_shoulder_pitch: 1.5651, l_shoulder_roll: 0.9304, l_elbow: 1.8626, r_shoulder_pitch: 1.6187, r_shoulder_roll: -0.9775, r_elbow: 1.9948, l_hip_yaw: 0.0021,
    l_hip_roll: -0.1461, l_hip_pitch: 0.2096, l_knee: 0.6484, l_ankle_pitch: 0.3957, l_ankle_roll: 0.0826, r_hip_yaw: -0.0021, r_hip_roll: -0.0504, r_hip_pitch: 0.3108, r_knee: 0.7957, r_ankle_pitch: 0.4422,
    r_ankle_roll: -0.0132}
- beat: 12.625
  pose: {head_pan: -0.0229, head_tilt: 0.0981, l_shoulder_pitch: 1.6981, l_shoulder_roll: 0.8088, l_elbow: 1.7528, r_shoulder_pitch: 1.7696, r_shoulder_roll: -0.8561, r_elbow: 1.885, l_hip_yaw: 0.022, l_hip_roll: -0.1346,
    l_hip_pitch: 0.186, l_knee: 0.6599, l_ankle_pitch: 0.4128, l_ankle_roll: 0.079, r_hip_yaw: 0.0162, r_hip_roll: -0.0387, r_hip_pitch: 0.2875, r_knee: 0.7946, r_ankle_pitch: 0.4466, r_ankle_roll: -0.0171}
- beat: 12.75
  pose: {head_pan: -0.0452, head_tilt: 0.085, l_shoulder_pitch: 1.846, l_shoulder_roll: 0.678, l_elbow: 1.6081, r_shoulder_pitch: 1.9179, r_shoulder_roll: -0.739, r_elbow: 1.7404, l_hip_yaw: 0.0393, l_hip_roll: -0.1129,
    l_hip_pitch: 0.179, l_knee: 0.6739, l_ankle_pitch: 0.4263, l_ankle_roll: 0.072, r_hip_yaw: 0.0327, r_hip_roll: -0.0167, r_hip_pitch: 0.2738, r_knee: 0.7824, r_ankle_pitch: 0.4403, r_ankle_roll: -0.0245}
- beat: 12.875
  pose: {head_pan: -0.0561, head_tilt: 0.0725, l_shoulder_pitch: 1.9943, l_shoulder_roll: 0.5688, l_elbow: 1.4576, r_shoulder_pitch: 2.0509, r_shoulder_roll: -0.6699, r_elbow: 1.5899, l_hip_yaw: 0.0518,
    l_hip_roll: -0.0913, l_hip_pitch: 0.1798, l_knee: 0.6864, l_ankle_pitch: 0.4364, l_ankle_roll: 0.0651, r_hip_yaw: 0.0451, r_hip_roll: 0.0052, r_hip_pitch: 0.2661, r_knee: 0.7676, r_ankle_pitch: 0.4315,
    r_ankle_roll: -0.0317}
- beat: 13
  pose: {head_pan: -0.0576, head_tilt: 0.0604, l_shoulder_pitch: 2.1311, l_shoulder_roll: 0.5129, l_elbow: 1.3078, r_shoulder_pitch: 2.144, r_shoulder_roll: -0.6549, r_elbow: 1.4399, l_hip_yaw: 0.0649,
    l_hip_roll: -0.077, l_hip_pitch: 0.1817, l_knee: 0.6936, l_ankle_pitch: 0.4431, l_ankle_roll: 0.0606, r_hip_yaw: 0.0582, r_hip_roll: 0.0194, r_hip_pitch: 0.2646, r_knee: 0.7575, r_ankle_pitch: 0.4242,
    r_ankle_roll: -0.0361}
- beat: 13.125
  pose: {head_pan: -0.0536, head_tilt: 0.0488, l_shoulder_pitch: 2.2383, l_shoulder_roll: 0.5336, l_elbow: 1.1715, r_shoulder_pitch: 2.1924, r_shoulder_roll: -0.6805, r_elbow: 1.3023, l_hip_yaw: 0.0817,
    l_hip_roll: -0.0656, l_hip_pitch: 0.1932, l_knee: 0.6968, l_ankle_pitch: 0.4442, l_ankle_roll: 0.0564, r_hip_yaw: 0.076, r_hip_roll: 0.0304, r_hip_pitch: 0.2758, r_knee: 0.7467, r_ankle_pitch: 0.4117,
    r_ankle_roll: -0.0398}
- beat: 13.25
  pose: {head_pan: -0.047, head_tilt: 0.0373, l_shoulder_pitch: 2.3188, l_shoulder_roll: 0.6247, l_elbow: 1.0951, r_shoulder_pitch: 2.2461, r_shoulder_roll: -0.755, r_elbow: 1.2231, l_hip_yaw: 0.096, l_hip_roll: -0.0517,
    l_hip_pitch: 0.2197, l_knee: 0.6997, l_ankle_pitch: 0.4407, l_ankle_roll: 0.0506, r_hip_yaw: 0.0923, r_hip_roll: 0.0438, r_hip_pitch: 0.2979, r_knee: 0.7292, r_ankle_pitch: 0.3921, r_ankle_roll: -0.045}
- beat: 13.375
  pose: {head_pan: -0.039, head_tilt: 0.0185, l_shoulder_pitch: 2.3756, l_shoulder_roll: 0.7557, l_elbow: 1.1239, r_shoulder_pitch: 2.3327, r_shoulder_roll: -0.8769, r_elbow: 1.2489, l_hip_yaw: 0.1016,
    l_hip_roll: -0.0335, l_hip_pitch: 0.2504, l_knee: 0.706, l_ankle_pitch: 0.4387, l_ankle_roll: 0.0431, r_hip_yaw: 0.1, r_hip_roll: 0.0616, r_hip_pitch: 0.3169, r_knee: 0.707, r_ankle_pitch: 0.3731, r_ankle_roll: -0.0521}
- beat: 13.5
  pose: {head_pan: -0.0304, head_tilt: -0.0035, l_shoulder_pitch: 2.382, l_shoulder_roll: 0.8846, l_elbow: 1.2394, r_shoulder_pitch: 2.4201, r_shoulder_roll: -1.0182, r_elbow: 1.3626, l_hip_yaw: 0.0954,
    l_hip_roll: -0.0107, l_hip_pitch: 0.2834, l_knee: 0.7171, l_ankle_pitch: 0.4381, l_ankle_roll: 0.0342, r_hip_yaw: 0.0959, r_hip_roll: 0.0842, r_hip_pitch: 0.3297, r_knee: 0.6809, r_ankle_pitch: 0.3558,
    r_ankle_roll: -0.0608}
- beat: 13.625
  pose: {head_pan: -0.021, head_tilt: -0.0013, l_shoulder_pitch: 2.3022, l_shoulder_roll: 0.9548, l_elbow: 1.3824, r_shoulder_pitch: 2.421, r_shoulder_roll: -1.1309, r_elbow: 1.4975, l_hip_yaw: 0.0741,
    l_hip_roll: 0.0137, l_hip_pitch: 0.3409, l_knee: 0.7273, l_ankle_pitch: 0.4238, l_ankle_roll: 0.0255, r_hip_yaw: 0.0777, r_hip_roll: 0.1084, r_hip_pitch: 0.3569, r_knee: 0.6461, r_ankle_pitch: 0.327,
    r_ankle_roll: -0.0693}
- beat: 13.75
  pose: {head_pan: -0.0071, head_tilt: 0.0334, l_shoulder_pitch: 2.1691, l_shoulder_roll: 0.9293, l_elbow: 1.5016, r_shoulder_pitch: 2.3243, r_shoulder_roll: -1.1523, r_elbow: 1.5826, l_hip_yaw: 0.0397,
    l_hip_roll: 0.0377, l_hip_pitch: 0.4314, l_knee: 0.7322, l_ankle_pitch: 0.3886, l_ankle_roll: 0.0177, r_hip_yaw: 0.0481, r_hip_roll: 0.1317, r_hip_pitch: 0.4104, r_knee: 0.6043, r_ankle_pitch: 0.2825,
    r_ankle_roll: -0.0768}
- beat: 13.875
  pose: {head_pan: 0.0078, head_tilt: 0.0711, l_shoulder_pitch: 2.0202, l_shoulder_roll: 0.8231, l_elbow: 1.5496, r_shoulder_pitch: 2.1832, r_shoulder_roll: -1.0697, r_elbow: 1.5671, l_hip_yaw: 0.0039,
    l_hip_roll: 0.0672, l_hip_pitch: 0.5342, l_knee: 0.7406, l_ankle_pitch: 0.348, l_ankle_roll: 0.0079, r_hip_yaw: 0.0173, r_hip_roll: 0.1598, r_hip_pitch: 0.4735, r_knee: 0.5639, r_ankle_pitch: 0.2336,
    r_ankle_roll: -0.0858}
- beat: 14
  pose: {head_pan: 0.0141, head_tilt: 0.0902, l_shoulder_pitch: 1.8692, l_shoulder_roll: 0.68, l_elbow: 1.523, r_shoulder_pitch: 2.0328, r_shoulder_roll: -0.9317, r_elbow: 1.462, l_hip_yaw: -0.017, l_hip_roll: 0.1041,
    l_hip_pitch: 0.6249, l_knee: 0.7603, l_ankle_pitch: 0.3191, l_ankle_roll: -0.0048, r_hip_yaw: 0.0002, r_hip_roll: 0.1948, r_hip_pitch: 0.5263, r_knee: 0.5301, r_ankle_pitch: 0.1902, r_ankle_roll: -0.0971}
- beat: 14.125
  pose: {head_pan: 0.01, head_tilt: 0.0975, l_shoulder_pitch: 1.7181, l_shoulder_roll: 0.5296, l_elbow: 1.4796, r_shoulder_pitch: 1.8817, r_shoulder_roll: -0.7846, r_elbow: 1.3248, l_hip_yaw: -0.0124, l_hip_roll: 0.137,
    l_hip_pitch: 0.6922, l_knee: 0.7861, l_ankle_pitch: 0.3059, l_ankle_roll: -0.0161, r_hip_yaw: 0.0072, r_hip_roll: 0.2259, r_hip_pitch: 0.5645, r_knee: 0.5027, r_ankle_pitch: 0.1537, r_ankle_roll: -0.107}
- beat: 14.25
  pose: {head_pan: -0.0012, head_tilt: 0.0997, l_shoulder_pitch: 1.5671, l_shoulder_roll: 0.3812, l_elbow: 1.4397, r_shoulder_pitch: 1.7307, r_shoulder_roll: -0.6609, r_elbow: 1.1829, l_hip_yaw: 0.0091,
    l_hip_roll: 0.1595, l_hip_pitch: 0.7399, l_knee: 0.8116, l_ankle_pitch: 0.3029, l_ankle_roll: -0.0228, r_hip_yaw: 0.0303, r_hip_roll: 0.2468, r_hip_pitch: 0.5927, r_knee: 0.4809, r_ankle_pitch: 0.1238,
    r_ankle_roll: -0.1126}
- beat: 14.375
  pose: {head_pan: -0.016, head_tilt: 0.1023, l_shoulder_pitch: 1.416, l_shoulder_roll: 0.2476, l_elbow: 1.4245, r_shoulder_pitch: 1.5796, r_shoulder_roll: -0.6099, r_elbow: 1.0383, l_hip_yaw: 0.033, l_hip_roll: 0.1728,
    l_hip_pitch: 0.7732, l_knee: 0.8332, l_ankle_pitch: 0.3051, l_ankle_roll: -0.0251, r_hip_yaw: 0.0552, r_hip_roll: 0.259, r_hip_pitch: 0.6127, r_knee: 0.4649, r_ankle_pitch: 0.102, r_ankle_roll: -0.114}
- beat: 14.5
  pose: {head_pan: -0.0283, head_tilt: 0.1093, l_shoulder_pitch: 1.2649, l_shoulder_roll: 0.1574, l_elbow: 1.4549, r_shoulder_pitch: 1.4285, r_shoulder_roll: -0.6532, r_elbow: 0.9065, l_hip_yaw: 0.0496,
    l_hip_roll: 0.1756, l_hip_pitch: 0.7936, l_knee: 0.8446, l_ankle_pitch: 0.3072, l_ankle_roll: -0.0227, r_hip_yaw: 0.0727, r_hip_roll: 0.2612, r_hip_pitch: 0.6271, r_knee: 0.4555, r_ankle_pitch: 0.0896,
    r_ankle_roll: -0.1112}
- beat: 14.625
  pose: {head_pan: -0.036, head_tilt: 0.1185, l_shoulder_pitch: 1.1144, l_shoulder_roll: 0.1424, l_elbow: 1.4689, r_shoulder_pitch: 1.2775, r_shoulder_roll: -0.7086, r_elbow: 0.8455, l_hip_yaw: 0.0594,
    l_hip_roll: 0.1609, l_hip_pitch: 0.7938, l_knee: 0.8377, l_ankle_pitch: 0.3055, l_ankle_roll: -0.0151, r_hip_yaw: 0.0832, r_hip_roll: 0.2469, r_hip_pitch: 0.6355, r_knee: 0.4564, r_ankle_pitch: 0.0874,
    r_ankle_roll: -0.1042}
- beat: 14.75
  pose: {head_pan: -0.0448, head_tilt: 0.1231, l_shoulder_pitch: 0.9706, l_shoulder_roll: 0.1771, l_elbow: 1.4114, r_shoulder_pitch: 1.1264, r_shoulder_roll: -0.6882, r_elbow: 0.8923, l_hip_yaw: 0.0687,
    l_hip_roll: 0.125, l_hip_pitch: 0.7666, l_knee: 0.8111, l_ankle_pitch: 0.3008, l_ankle_roll: -0.0023, r_hip_yaw: 0.0921, r_hip_roll: 0.2125, r_hip_pitch: 0.6359, r_knee: 0.4715, r_ankle_pitch: 0.0959,
    r_ankle_roll: -0.0928}
- beat: 14.875
  pose: {head_pan: -0.0561, head_tilt: 0.1172, l_shoulder_pitch: 0.8619, l_shoulder_roll: 0.2138, l_elbow: 1.2931, r_shoulder_pitch: 0.9753, r_shoulder_roll: -0.6099, r_elbow: 1.0151, l_hip_yaw: 0.0787,
    l_hip_roll: 0.071, l_hip_pitch: 0.7127, l_knee: 0.7684, l_ankle_pitch: 0.2948, l_ankle_roll: 0.0154, r_hip_yaw: 0.1008, r_hip_roll: 0.1606, r_hip_pitch: 0.6278, r_knee: 0.502, r_ankle_pitch: 0.116,
    r_ankle_roll: -0.0769}
- beat: 15
  pose: {head_pan: -0.065, head_tilt: 0.1005, l_shoulder_pitch: 0.834, l_shoulder_roll: 0.2308, l_elbow: 1.1516, r_shoulder_pitch: 0.8243, r_shoulder_roll: -0.5241, r_elbow: 1.1619, l_hip_yaw: 0.0838, l_hip_roll: 0.0184,
    l_hip_pitch: 0.6531, l_knee: 0.7244, l_ankle_pitch: 0.2888, l_ankle_roll: 0.032, r_hip_yaw: 0.1041, r_hip_roll: 0.1098, r_hip_pitch: 0.615, r_knee: 0.5376, r_ankle_pitch: 0.1414, r_ankle_roll: -0.0616}
- beat: 15.125
  pose: {head_pan: -0.0647, head_tilt: 0.0829, l_shoulder_pitch: 0.8776, l_shoulder_roll: 0.2493, l_elbow: 1.0377, r_shoulder_pitch: 0.6732, r_shoulder_roll: -0.4638, r_elbow: 1.299, l_hip_yaw: 0.0744,
    l_hip_roll: -0.0027, l_hip_pitch: 0.6215, l_knee: 0.701, l_ankle_pitch: 0.284, l_ankle_roll: 0.0375, r_hip_yaw: 0.0936, r_hip_roll: 0.0897, r_hip_pitch: 0.6039, r_knee: 0.5569, r_ankle_pitch: 0.1585,
    r_ankle_roll: -0.0569}
- beat: 15.25
  pose: {head_pan: -0.0551, head_tilt: 0.0701, l_shoulder_pitch: 0.9035, l_shoulder_roll: 0.2619, l_elbow: 1.0124, r_shoulder_pitch: 0.5221, r_shoulder_roll: -0.4609, r_elbow: 1.3794, l_hip_yaw: 0.0502,
    l_hip_roll: 0.0094, l_hip_pitch: 0.6197, l_knee: 0.7018, l_ankle_pitch: 0.2833, l_ankle_roll: 0.0324, r_hip_yaw: 0.0692, r_hip_roll: 0.102, r_hip_pitch: 0.5928, r_knee: 0.557, r_ankle_pitch: 0.1665,
    r_ankle_roll: -0.0621}
- beat: 15.375
  pose: {head_pan: -0.0401, head_tilt: 0.0628, l_shoulder_pitch: 0.8851, l_shoulder_roll: 0.2301, l_elbow: 1.0919, r_shoulder_pitch: 0.3711, r_shoulder_roll: -0.5274, r_elbow: 1.356, l_hip_yaw: 0.0149,
    l_hip_roll: 0.0429, l_hip_pitch: 0.6351, l_knee: 0.7191, l_ankle_pitch: 0.2867, l_ankle_roll: 0.0221, r_hip_yaw: 0.034, r_hip_roll: 0.1351, r_hip_pitch: 0.5792, r_knee: 0.5452, r_ankle_pitch: 0.1704,
    r_ankle_roll: -0.072}
- beat: 15.5
  pose: {head_pan: -0.0256, head_tilt: 0.0654, l_shoulder_pitch: 0.8554, l_shoulder_roll: 0.1425, l_elbow: 1.2279, r_shoulder_pitch: 0.2203, r_shoulder_roll: -0.6309, r_elbow: 1.2426, l_hip_yaw: -0.0238,
    l_hip_roll: 0.0851, l_hip_pitch: 0.663, l_knee: 0.7427, l_ankle_pitch: 0.2898, l_ankle_roll: 0.0105, r_hip_yaw: -0.0042, r_hip_roll: 0.1758, r_hip_pitch: 0.5701, r_knee: 0.5277, r_ankle_pitch: 0.1703,
    r_ankle_roll: -0.0823}
- beat: 15.625
  pose: {head_pan: -0.0221, head_tilt: 0.0748, l_shoulder_pitch: 0.8432, l_shoulder_roll: 0.058, l_elbow: 1.3591, r_shoulder_pitch: 0.0733, r_shoulder_roll: -0.6963, r_elbow: 1.1053, l_hip_yaw: -0.0468,
    l_hip_roll: 0.1305, l_hip_pitch: 0.6958, l_knee: 0.7738, l_ankle_pitch: 0.2981, l_ankle_roll: -0.0027, r_hip_yaw: -0.0266, r_hip_roll: 0.2188, r_hip_pitch: 0.5655, r_knee: 0.5071, r_ankle_pitch: 0.1653,
    r_ankle_roll: -0.0933}
- beat: 15.75
  pose: {head_pan: -0.0322, head_tilt: 0.0779, l_shoulder_pitch: 0.848, l_shoulder_roll: 0.0397, l_elbow: 1.4292, r_shoulder_pitch: -0.0572, r_shoulder_roll: -0.6734, r_elbow: 1.0064, l_hip_yaw: -0.0421,
    l_hip_roll: 0.1777, l_hip_pitch: 0.7178, l_knee: 0.8182, l_ankle_pitch: 0.3222, l_ankle_roll: -0.0189, r_hip_yaw: -0.0221, r_hip_roll: 0.2634, r_hip_pitch: 0.5534, r_knee: 0.4873, r_ankle_pitch: 0.16,
    r_ankle_roll: -0.1068}
- beat: 15.875
  pose: {head_pan: -0.0475, head_tilt: 0.072, l_shoulder_pitch: 0.866, l_shoulder_roll: 0.074, l_elbow: 1.4047, r_shoulder_pitch: -0.1556, r_shoulder_roll: -0.579, r_elbow: 0.9918, l_hip_yaw: -0.0178, l_hip_roll: 0.2174,
    l_hip_pitch: 0.7206, l_knee: 0.8652, l_ankle_pitch: 0.3565, l_ankle_roll: -0.0346, r_hip_yaw: 0.001, r_hip_roll: 0.3009, r_hip_pitch: 0.5325, r_knee: 0.4744, r_ankle_pitch: 0.1585, r_ankle_roll: -0.1201}
- beat: 16
  pose: {head_pan: -0.0587, head_tilt: 0.0631, l_shoulder_pitch: 0.8863, l_shoulder_roll: 0.1074, l_elbow: 1.3304, r_shoulder_pitch: -0.2164, r_shoulder_roll: -0.481, r_elbow: 1.0427, l_hip_yaw: 0.0066,
    l_hip_roll: 0.2384, l_hip_pitch: 0.7091, l_knee: 0.8957, l_ankle_pitch: 0.3842, l_ankle_roll: -0.0441, r_hip_yaw: 0.024, r_hip_roll: 0.3208, r_hip_pitch: 0.5121, r_knee: 0.4708, r_ankle_pitch: 0.1611,
    r_ankle_roll: -0.1282}
