# retargeted by dance import-bvh from test2.bvh
name: bvhtools_test2_bars_021_024
beats: 16
tempo_bpm: 128.9
description: retargeted from test2.bvh, bars 21-24, feet planted, slowed to 70% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0338, head_tilt: 0.0338, l_shoulder_pitch: -0.1052, l_shoulder_roll: 0.3128, l_elbow: 1.7231, r_shoulder_pitch: -0.0423, r_shoulder_roll: -0.2995, r_elbow: 1.4428, l_hip_yaw: 0.0255,
    l_hip_roll: -0.1335, l_hip_pitch: 0.3305, l_knee: 0.6228, l_ankle_pitch: 0.3453, l_ankle_roll: 0.0761, r_hip_yaw: 0.0305, r_hip_roll: -0.0384, r_hip_pitch: 0.4354, r_knee: 0.7511, r_ankle_pitch: 0.3683,
    r_ankle_roll: -0.0192}
- beat: 0.125
  pose: {head_pan: -0.0331, head_tilt: 0.0439, l_shoulder_pitch: -0.0214, l_shoulder_roll: 0.33, l_elbow: 1.633, r_shoulder_pitch: 0.0135, r_shoulder_roll: -0.296, r_elbow: 1.3995, l_hip_yaw: 0.0299, l_hip_roll: -0.1235,
    l_hip_pitch: 0.354, l_knee: 0.6251, l_ankle_pitch: 0.3378, l_ankle_roll: 0.0725, r_hip_yaw: 0.0362, r_hip_roll: -0.0284, r_hip_pitch: 0.4524, r_knee: 0.7362, r_ankle_pitch: 0.3501, r_ankle_roll: -0.0228}
- beat: 0.25
  pose: {head_pan: -0.0291, head_tilt: 0.0393, l_shoulder_pitch: 0.0686, l_shoulder_roll: 0.3142, l_elbow: 1.5395, r_shoulder_pitch: 0.0901, r_shoulder_roll: -0.2936, r_elbow: 1.3491, l_hip_yaw: 0.0349,
    l_hip_roll: -0.1117, l_hip_pitch: 0.3738, l_knee: 0.6303, l_ankle_pitch: 0.333, l_ankle_roll: 0.0689, r_hip_yaw: 0.0421, r_hip_roll: -0.0166, r_hip_pitch: 0.4637, r_knee: 0.7205, r_ankle_pitch: 0.3328,
    r_ankle_roll: -0.0265}
- beat: 0.375
  pose: {head_pan: -0.0187, head_tilt: 0.0307, l_shoulder_pitch: 0.1262, l_shoulder_roll: 0.2726, l_elbow: 1.4911, r_shoulder_pitch: 0.1536, r_shoulder_roll: -0.3154, r_elbow: 1.3349, l_hip_yaw: 0.0387,
    l_hip_roll: -0.1034, l_hip_pitch: 0.3849, l_knee: 0.6355, l_ankle_pitch: 0.3315, l_ankle_roll: 0.0672, r_hip_yaw: 0.0464, r_hip_roll: -0.0082, r_hip_pitch: 0.4682, r_knee: 0.7097, r_ankle_pitch: 0.3219,
    r_ankle_roll: -0.0283}
- beat: 0.5
  pose: {head_pan: -0.0078, head_tilt: 0.0342, l_shoulder_pitch: 0.1311, l_shoulder_roll: 0.2691, l_elbow: 1.5702, r_shoulder_pitch: 0.1465, r_shoulder_roll: -0.3746, r_elbow: 1.4345, l_hip_yaw: 0.0362,
    l_hip_roll: -0.0921, l_hip_pitch: 0.3919, l_knee: 0.6434, l_ankle_pitch: 0.3342, l_ankle_roll: 0.0645, r_hip_yaw: 0.0441, r_hip_roll: 0.0033, r_hip_pitch: 0.4648, r_knee: 0.6989, r_ankle_pitch: 0.3164,
    r_ankle_roll: -0.0312}
- beat: 0.625
  pose: {head_pan: -0.006, head_tilt: 0.0159, l_shoulder_pitch: 0.1706, l_shoulder_roll: 0.2884, l_elbow: 1.7408, r_shoulder_pitch: 0.0632, r_shoulder_roll: -0.4238, r_elbow: 1.6102, l_hip_yaw: 0.0144,
    l_hip_roll: -0.0708, l_hip_pitch: 0.395, l_knee: 0.6591, l_ankle_pitch: 0.3414, l_ankle_roll: 0.0578, r_hip_yaw: 0.0218, r_hip_roll: 0.0249, r_hip_pitch: 0.4452, r_knee: 0.6856, r_ankle_pitch: 0.3177,
    r_ankle_roll: -0.0381}
- beat: 0.75
  pose: {head_pan: -0.0141, head_tilt: -0.04, l_shoulder_pitch: 0.2594, l_shoulder_roll: 0.2567, l_elbow: 1.9072, r_shoulder_pitch: -0.0049, r_shoulder_roll: -0.4025, r_elbow: 1.777, l_hip_yaw: -0.0143,
    l_hip_roll: -0.057, l_hip_pitch: 0.3855, l_knee: 0.6718, l_ankle_pitch: 0.3495, l_ankle_roll: 0.0533, r_hip_yaw: -0.0082, r_hip_roll: 0.039, r_hip_pitch: 0.4171, r_knee: 0.6828, r_ankle_pitch: 0.3288,
    r_ankle_roll: -0.0429}
- beat: 0.875
  pose: {head_pan: -0.0239, head_tilt: -0.0931, l_shoulder_pitch: 0.3231, l_shoulder_roll: 0.2092, l_elbow: 2.0373, r_shoulder_pitch: 0.006, r_shoulder_roll: -0.3472, r_elbow: 1.908, l_hip_yaw: -0.0238,
    l_hip_roll: -0.0535, l_hip_pitch: 0.3722, l_knee: 0.678, l_ankle_pitch: 0.3562, l_ankle_roll: 0.0519, r_hip_yaw: -0.0189, r_hip_roll: 0.0427, r_hip_pitch: 0.3986, r_knee: 0.6859, r_ankle_pitch: 0.3378,
    r_ankle_roll: -0.0444}
- beat: 1
  pose: {head_pan: -0.0306, head_tilt: -0.1253, l_shoulder_pitch: 0.3486, l_shoulder_roll: 0.1717, l_elbow: 2.1299, r_shoulder_pitch: 0.0615, r_shoulder_roll: -0.2954, r_elbow: 2.0037, l_hip_yaw: -0.018,
    l_hip_roll: -0.0514, l_hip_pitch: 0.3629, l_knee: 0.6821, l_ankle_pitch: 0.3622, l_ankle_roll: 0.051, r_hip_yaw: -0.0139, r_hip_roll: 0.0449, r_hip_pitch: 0.3898, r_knee: 0.6873, r_ankle_pitch: 0.3405,
    r_ankle_roll: -0.0454}
- beat: 1.125
  pose: {head_pan: -0.0334, head_tilt: -0.1428, l_shoulder_pitch: 0.349, l_shoulder_roll: 0.1405, l_elbow: 2.1903, r_shoulder_pitch: 0.1282, r_shoulder_roll: -0.2471, r_elbow: 2.0708, l_hip_yaw: -0.0062,
    l_hip_roll: -0.0468, l_hip_pitch: 0.357, l_knee: 0.6874, l_ankle_pitch: 0.3687, l_ankle_roll: 0.0493, r_hip_yaw: -0.0025, r_hip_roll: 0.0496, r_hip_pitch: 0.3844, r_knee: 0.6855, r_ankle_pitch: 0.3393,
    r_ankle_roll: -0.0472}
- beat: 1.25
  pose: {head_pan: -0.0313, head_tilt: -0.1483, l_shoulder_pitch: 0.326, l_shoulder_roll: 0.1123, l_elbow: 2.1899, r_shoulder_pitch: 0.1868, r_shoulder_roll: -0.1963, r_elbow: 2.082, l_hip_yaw: 0.0067,
    l_hip_roll: -0.0388, l_hip_pitch: 0.3537, l_knee: 0.6949, l_ankle_pitch: 0.3758, l_ankle_roll: 0.0463, r_hip_yaw: 0.01, r_hip_roll: 0.0577, r_hip_pitch: 0.3795, r_knee: 0.6807, r_ankle_pitch: 0.3358,
    r_ankle_roll: -0.0502}
- beat: 1.375
  pose: {head_pan: -0.0249, head_tilt: -0.1426, l_shoulder_pitch: 0.2897, l_shoulder_roll: 0.0876, l_elbow: 2.1027, r_shoulder_pitch: 0.2033, r_shoulder_roll: -0.1563, r_elbow: 2.0093, l_hip_yaw: 0.0119,
    l_hip_roll: -0.032, l_hip_pitch: 0.3522, l_knee: 0.7011, l_ankle_pitch: 0.3805, l_ankle_roll: 0.0439, r_hip_yaw: 0.0149, r_hip_roll: 0.0645, r_hip_pitch: 0.3747, r_knee: 0.6768, r_ankle_pitch: 0.3337,
    r_ankle_roll: -0.0526}
- beat: 1.5
  pose: {head_pan: -0.0196, head_tilt: -0.1266, l_shoulder_pitch: 0.2586, l_shoulder_roll: 0.0718, l_elbow: 2.0292, r_shoulder_pitch: 0.1752, r_shoulder_roll: -0.1458, r_elbow: 1.9486, l_hip_yaw: 0.0046,
    l_hip_roll: -0.0306, l_hip_pitch: 0.3538, l_knee: 0.7021, l_ankle_pitch: 0.3798, l_ankle_roll: 0.0435, r_hip_yaw: 0.0076, r_hip_roll: 0.0659, r_hip_pitch: 0.3727, r_knee: 0.6759, r_ankle_pitch: 0.3347,
    r_ankle_roll: -0.053}
- beat: 1.625
  pose: {head_pan: -0.0185, head_tilt: -0.112, l_shoulder_pitch: 0.2379, l_shoulder_roll: 0.0737, l_elbow: 2.0704, r_shoulder_pitch: 0.1533, r_shoulder_roll: -0.1496, r_elbow: 1.9777, l_hip_yaw: -0.0071,
    l_hip_roll: -0.0307, l_hip_pitch: 0.3587, l_knee: 0.7006, l_ankle_pitch: 0.3766, l_ankle_roll: 0.0435, r_hip_yaw: -0.0038, r_hip_roll: 0.0657, r_hip_pitch: 0.3739, r_knee: 0.6751, r_ankle_pitch: 0.336,
    r_ankle_roll: -0.053}
- beat: 1.75
  pose: {head_pan: -0.0189, head_tilt: -0.1052, l_shoulder_pitch: 0.2205, l_shoulder_roll: 0.1036, l_elbow: 2.1558, r_shoulder_pitch: 0.1468, r_shoulder_roll: -0.1674, r_elbow: 2.0411, l_hip_yaw: -0.0157,
    l_hip_roll: -0.0322, l_hip_pitch: 0.3635, l_knee: 0.6977, l_ankle_pitch: 0.373, l_ankle_roll: 0.0438, r_hip_yaw: -0.012, r_hip_roll: 0.0642, r_hip_pitch: 0.3771, r_knee: 0.6751, r_ankle_pitch: 0.3369,
    r_ankle_roll: -0.0527}
- beat: 1.875
  pose: {head_pan: -0.0196, head_tilt: -0.103, l_shoulder_pitch: 0.2027, l_shoulder_roll: 0.1603, l_elbow: 2.2242, r_shoulder_pitch: 0.1287, r_shoulder_roll: -0.2057, r_elbow: 2.1072, l_hip_yaw: -0.0204,
    l_hip_roll: -0.0343, l_hip_pitch: 0.3659, l_knee: 0.6946, l_ankle_pitch: 0.3706, l_ankle_roll: 0.0443, r_hip_yaw: -0.0163, r_hip_roll: 0.0621, r_hip_pitch: 0.3798, r_knee: 0.6758, r_ankle_pitch: 0.338,
    r_ankle_roll: -0.0522}
- beat: 2
  pose: {head_pan: -0.0209, head_tilt: -0.1023, l_shoulder_pitch: 0.1883, l_shoulder_roll: 0.2337, l_elbow: 2.2616, r_shoulder_pitch: 0.0932, r_shoulder_roll: -0.2569, r_elbow: 2.1584, l_hip_yaw: -0.0226,
    l_hip_roll: -0.0358, l_hip_pitch: 0.3671, l_knee: 0.6924, l_ankle_pitch: 0.3695, l_ankle_roll: 0.0445, r_hip_yaw: -0.0184, r_hip_roll: 0.0605, r_hip_pitch: 0.3817, r_knee: 0.6765, r_ankle_pitch: 0.3391,
    r_ankle_roll: -0.0519}
- beat: 2.125
  pose: {head_pan: -0.023, head_tilt: -0.1005, l_shoulder_pitch: 0.1767, l_shoulder_roll: 0.3193, l_elbow: 2.266, r_shoulder_pitch: 0.0463, r_shoulder_roll: -0.3126, r_elbow: 2.1795, l_hip_yaw: -0.0233,
    l_hip_roll: -0.0369, l_hip_pitch: 0.3691, l_knee: 0.6902, l_ankle_pitch: 0.3681, l_ankle_roll: 0.0446, r_hip_yaw: -0.0187, r_hip_roll: 0.0594, r_hip_pitch: 0.3846, r_knee: 0.6766, r_ankle_pitch: 0.339,
    r_ankle_roll: -0.0518}
- beat: 2.25
  pose: {head_pan: -0.0263, head_tilt: -0.0926, l_shoulder_pitch: 0.1699, l_shoulder_roll: 0.4121, l_elbow: 2.22, r_shoulder_pitch: -0.0058, r_shoulder_roll: -0.3605, r_elbow: 2.14, l_hip_yaw: -0.022, l_hip_roll: -0.038,
    l_hip_pitch: 0.3764, l_knee: 0.6867, l_ankle_pitch: 0.364, l_ankle_roll: 0.0445, r_hip_yaw: -0.0169, r_hip_roll: 0.0582, r_hip_pitch: 0.3935, r_knee: 0.6752, r_ankle_pitch: 0.3354, r_ankle_roll: -0.0519}
- beat: 2.375
  pose: {head_pan: -0.0279, head_tilt: -0.0691, l_shoulder_pitch: 0.1782, l_shoulder_roll: 0.4688, l_elbow: 2.1162, r_shoulder_pitch: -0.0487, r_shoulder_roll: -0.3662, r_elbow: 2.0349, l_hip_yaw: -0.0221,
    l_hip_roll: -0.0399, l_hip_pitch: 0.3972, l_knee: 0.6788, l_ankle_pitch: 0.3518, l_ankle_roll: 0.0445, r_hip_yaw: -0.0154, r_hip_roll: 0.0561, r_hip_pitch: 0.4163, r_knee: 0.6708, r_ankle_pitch: 0.3247,
    r_ankle_roll: -0.0518}
- beat: 2.5
  pose: {head_pan: -0.0213, head_tilt: -0.0369, l_shoulder_pitch: 0.1719, l_shoulder_roll: 0.4554, l_elbow: 2.0184, r_shoulder_pitch: -0.0951, r_shoulder_roll: -0.3434, r_elbow: 1.9682, l_hip_yaw: -0.0253,
    l_hip_roll: -0.0462, l_hip_pitch: 0.4277, l_knee: 0.6642, l_ankle_pitch: 0.3322, l_ankle_roll: 0.0463, r_hip_yaw: -0.0161, r_hip_roll: 0.0494, r_hip_pitch: 0.4513, r_knee: 0.6663, r_ankle_pitch: 0.3107,
    r_ankle_roll: -0.0498}
- beat: 2.625
  pose: {head_pan: -0.0123, head_tilt: -0.0285, l_shoulder_pitch: 0.1084, l_shoulder_roll: 0.4157, l_elbow: 1.994, r_shoulder_pitch: -0.1342, r_shoulder_roll: -0.3488, r_elbow: 1.9631, l_hip_yaw: -0.0202,
    l_hip_roll: -0.0576, l_hip_pitch: 0.4397, l_knee: 0.6514, l_ankle_pitch: 0.3217, l_ankle_roll: 0.0505, r_hip_yaw: -0.0096, r_hip_roll: 0.0378, r_hip_pitch: 0.4733, r_knee: 0.6688, r_ankle_pitch: 0.3054,
    r_ankle_roll: -0.0455}
- beat: 2.75
  pose: {head_pan: -0.0117, head_tilt: -0.0234, l_shoulder_pitch: 0.065, l_shoulder_roll: 0.3753, l_elbow: 2.013, r_shoulder_pitch: -0.1356, r_shoulder_roll: -0.3438, r_elbow: 1.9779, l_hip_yaw: -0.0134,
    l_hip_roll: -0.0604, l_hip_pitch: 0.4433, l_knee: 0.6488, l_ankle_pitch: 0.3204, l_ankle_roll: 0.0519, r_hip_yaw: -0.0024, r_hip_roll: 0.035, r_hip_pitch: 0.4803, r_knee: 0.6679, r_ankle_pitch: 0.3024,
    r_ankle_roll: -0.0441}
- beat: 2.875
  pose: {head_pan: -0.0169, head_tilt: -0.0151, l_shoulder_pitch: 0.051, l_shoulder_roll: 0.3423, l_elbow: 2.0333, r_shoulder_pitch: -0.0993, r_shoulder_roll: -0.3268, r_elbow: 2.0221, l_hip_yaw: -0.0109,
    l_hip_roll: -0.0513, l_hip_pitch: 0.4538, l_knee: 0.6545, l_ankle_pitch: 0.3208, l_ankle_roll: 0.0491, r_hip_yaw: 0.0006, r_hip_roll: 0.044, r_hip_pitch: 0.4838, r_knee: 0.6583, r_ankle_pitch: 0.2946,
    r_ankle_roll: -0.0469}
- beat: 3
  pose: {head_pan: -0.0225, head_tilt: -0.0236, l_shoulder_pitch: 0.0323, l_shoulder_roll: 0.3234, l_elbow: 2.0154, r_shoulder_pitch: -0.0354, r_shoulder_roll: -0.3222, r_elbow: 2.0679, l_hip_yaw: -0.0089,
    l_hip_roll: -0.0372, l_hip_pitch: 0.4607, l_knee: 0.6656, l_ankle_pitch: 0.3255, l_ankle_roll: 0.0445, r_hip_yaw: 0.0027, r_hip_roll: 0.058, r_hip_pitch: 0.4798, r_knee: 0.647, r_ankle_pitch: 0.2879,
    r_ankle_roll: -0.0515}
- beat: 3.125
  pose: {head_pan: -0.0308, head_tilt: -0.052, l_shoulder_pitch: -0.0035, l_shoulder_roll: 0.3125, l_elbow: 1.9543, r_shoulder_pitch: 0.0524, r_shoulder_roll: -0.3369, r_elbow: 2.1008, l_hip_yaw: -0.0042,
    l_hip_roll: -0.021, l_hip_pitch: 0.4582, l_knee: 0.6817, l_ankle_pitch: 0.3366, l_ankle_roll: 0.0392, r_hip_yaw: 0.0066, r_hip_roll: 0.0743, r_hip_pitch: 0.4655, r_knee: 0.6375, r_ankle_pitch: 0.2852,
    r_ankle_roll: -0.0567}
- beat: 3.25
  pose: {head_pan: -0.0493, head_tilt: -0.1031, l_shoulder_pitch: -0.0613, l_shoulder_roll: 0.3014, l_elbow: 1.8392, r_shoulder_pitch: 0.1783, r_shoulder_roll: -0.3895, r_elbow: 2.1147, l_hip_yaw: 0.0058,
    l_hip_roll: -0.0019, l_hip_pitch: 0.4431, l_knee: 0.7044, l_ankle_pitch: 0.3567, l_ankle_roll: 0.0334, r_hip_yaw: 0.015, r_hip_roll: 0.0935, r_hip_pitch: 0.4383, r_knee: 0.63, r_ankle_pitch: 0.2874,
    r_ankle_roll: -0.0624}
- beat: 3.375
  pose: {head_pan: -0.0821, head_tilt: -0.1637, l_shoulder_pitch: -0.1271, l_shoulder_roll: 0.2886, l_elbow: 1.6746, r_shoulder_pitch: 0.345, r_shoulder_roll: -0.5054, r_elbow: 2.0996, l_hip_yaw: 0.0202,
    l_hip_roll: 0.017, l_hip_pitch: 0.4189, l_knee: 0.7295, l_ankle_pitch: 0.3821, l_ankle_roll: 0.0284, r_hip_yaw: 0.027, r_hip_roll: 0.1123, r_hip_pitch: 0.4042, r_knee: 0.6257, r_ankle_pitch: 0.2934,
    r_ankle_roll: -0.0672}
- beat: 3.5
  pose: {head_pan: -0.1059, head_tilt: -0.2035, l_shoulder_pitch: -0.1613, l_shoulder_roll: 0.2982, l_elbow: 1.495, r_shoulder_pitch: 0.5332, r_shoulder_roll: -0.6284, r_elbow: 2.078, l_hip_yaw: 0.0289,
    l_hip_roll: 0.0256, l_hip_pitch: 0.4018, l_knee: 0.7425, l_ankle_pitch: 0.3967, l_ankle_roll: 0.0263, r_hip_yaw: 0.0343, r_hip_roll: 0.121, r_hip_pitch: 0.3837, r_knee: 0.6259, r_ankle_pitch: 0.2985,
    r_ankle_roll: -0.0691}
- beat: 3.625
  pose: {head_pan: -0.1063, head_tilt: -0.2106, l_shoulder_pitch: -0.1393, l_shoulder_roll: 0.3117, l_elbow: 1.3786, r_shoulder_pitch: 0.6831, r_shoulder_roll: -0.6276, r_elbow: 2.1124, l_hip_yaw: 0.0259,
    l_hip_roll: 0.0195, l_hip_pitch: 0.4118, l_knee: 0.7346, l_ankle_pitch: 0.3868, l_ankle_roll: 0.0279, r_hip_yaw: 0.032, r_hip_roll: 0.1148, r_hip_pitch: 0.397, r_knee: 0.6266, r_ankle_pitch: 0.294,
    r_ankle_roll: -0.0677}
- beat: 3.75
  pose: {head_pan: -0.0979, head_tilt: -0.2106, l_shoulder_pitch: -0.1043, l_shoulder_roll: 0.3087, l_elbow: 1.3623, r_shoulder_pitch: 0.7195, r_shoulder_roll: -0.5751, r_elbow: 2.1803, l_hip_yaw: 0.0141,
    l_hip_roll: 0.0087, l_hip_pitch: 0.4363, l_knee: 0.7186, l_ankle_pitch: 0.366, l_ankle_roll: 0.0307, r_hip_yaw: 0.0221, r_hip_roll: 0.104, r_hip_pitch: 0.4249, r_knee: 0.6258, r_ankle_pitch: 0.2851,
    r_ankle_roll: -0.065}
- beat: 3.875
  pose: {head_pan: -0.0909, head_tilt: -0.2141, l_shoulder_pitch: -0.0989, l_shoulder_roll: 0.3059, l_elbow: 1.3816, r_shoulder_pitch: 0.703, r_shoulder_roll: -0.5818, r_elbow: 2.1987, l_hip_yaw: 0.0058,
    l_hip_roll: -0.003, l_hip_pitch: 0.4536, l_knee: 0.7034, l_ankle_pitch: 0.3493, l_ankle_roll: 0.0347, r_hip_yaw: 0.0153, r_hip_roll: 0.0923, r_hip_pitch: 0.4476, r_knee: 0.6267, r_ankle_pitch: 0.2791,
    r_ankle_roll: -0.0611}
- beat: 4
  pose: {head_pan: -0.0884, head_tilt: -0.2086, l_shoulder_pitch: -0.121, l_shoulder_roll: 0.3147, l_elbow: 1.4047, r_shoulder_pitch: 0.7128, r_shoulder_roll: -0.641, r_elbow: 2.1701, l_hip_yaw: 0.0064,
    l_hip_roll: -0.0144, l_hip_pitch: 0.4729, l_knee: 0.6887, l_ankle_pitch: 0.3339, l_ankle_roll: 0.0391, r_hip_yaw: 0.0177, r_hip_roll: 0.0807, r_hip_pitch: 0.4737, r_knee: 0.6245, r_ankle_pitch: 0.2693,
    r_ankle_roll: -0.0567}
- beat: 4.125
  pose: {head_pan: -0.0895, head_tilt: -0.1849, l_shoulder_pitch: -0.1599, l_shoulder_roll: 0.3383, l_elbow: 1.4299, r_shoulder_pitch: 0.764, r_shoulder_roll: -0.729, r_elbow: 2.1251, l_hip_yaw: 0.0148,
    l_hip_roll: -0.0261, l_hip_pitch: 0.5036, l_knee: 0.6725, l_ankle_pitch: 0.315, l_ankle_roll: 0.0436, r_hip_yaw: 0.0287, r_hip_roll: 0.0685, r_hip_pitch: 0.5119, r_knee: 0.6164, r_ankle_pitch: 0.2508,
    r_ankle_roll: -0.052}
- beat: 4.25
  pose: {head_pan: -0.0953, head_tilt: -0.1261, l_shoulder_pitch: -0.2154, l_shoulder_roll: 0.3841, l_elbow: 1.4542, r_shoulder_pitch: 0.8655, r_shoulder_roll: -0.8482, r_elbow: 2.0717, l_hip_yaw: 0.0331,
    l_hip_roll: -0.0394, l_hip_pitch: 0.5513, l_knee: 0.6548, l_ankle_pitch: 0.2913, l_ankle_roll: 0.0486, r_hip_yaw: 0.0508, r_hip_roll: 0.0541, r_hip_pitch: 0.5678, r_knee: 0.6009, r_ankle_pitch: 0.2209,
    r_ankle_roll: -0.0467}
- beat: 4.375
  pose: {head_pan: -0.1082, head_tilt: -0.0152, l_shoulder_pitch: -0.2527, l_shoulder_roll: 0.4468, l_elbow: 1.452, r_shoulder_pitch: 0.9762, r_shoulder_roll: -0.9564, r_elbow: 1.9939, l_hip_yaw: 0.0564,
    l_hip_roll: -0.0543, l_hip_pitch: 0.6018, l_knee: 0.6396, l_ankle_pitch: 0.2692, l_ankle_roll: 0.0538, r_hip_yaw: 0.0781, r_hip_roll: 0.0379, r_hip_pitch: 0.627, r_knee: 0.5847, r_ankle_pitch: 0.1888,
    r_ankle_roll: -0.0409}
- beat: 4.5
  pose: {head_pan: -0.11, head_tilt: 0.1212, l_shoulder_pitch: -0.1865, l_shoulder_roll: 0.5117, l_elbow: 1.4195, r_shoulder_pitch: 0.9545, r_shoulder_roll: -0.9261, r_elbow: 1.8414, l_hip_yaw: 0.0655,
    l_hip_roll: -0.0709, l_hip_pitch: 0.6211, l_knee: 0.6253, l_ankle_pitch: 0.2539, l_ankle_roll: 0.0588, r_hip_yaw: 0.0888, r_hip_roll: 0.0206, r_hip_pitch: 0.6584, r_knee: 0.5856, r_ankle_pitch: 0.1763,
    r_ankle_roll: -0.0356}
- beat: 4.625
  pose: {head_pan: -0.0737, head_tilt: 0.1847, l_shoulder_pitch: -0.0335, l_shoulder_roll: 0.5309, l_elbow: 1.3791, r_shoulder_pitch: 0.7989, r_shoulder_roll: -0.7678, r_elbow: 1.6543, l_hip_yaw: 0.0716,
    l_hip_roll: -0.0853, l_hip_pitch: 0.5882, l_knee: 0.6204, l_ankle_pitch: 0.2592, l_ankle_roll: 0.0627, r_hip_yaw: 0.0928, r_hip_roll: 0.0065, r_hip_pitch: 0.6431, r_knee: 0.6099, r_ankle_pitch: 0.193,
    r_ankle_roll: -0.0316}
- beat: 4.75
  pose: {head_pan: -0.0384, head_tilt: 0.1342, l_shoulder_pitch: 0.0927, l_shoulder_roll: 0.4678, l_elbow: 1.3175, r_shoulder_pitch: 0.6333, r_shoulder_roll: -0.6056, r_elbow: 1.4888, l_hip_yaw: 0.1055,
    l_hip_roll: -0.0941, l_hip_pitch: 0.5201, l_knee: 0.6312, l_ankle_pitch: 0.2901, l_ankle_roll: 0.0649, r_hip_yaw: 0.1221, r_hip_roll: -0.0029, r_hip_pitch: 0.596, r_knee: 0.6396, r_ankle_pitch: 0.2219,
    r_ankle_roll: -0.0279}
- beat: 4.875
  pose: {head_pan: -0.028, head_tilt: 0.0561, l_shoulder_pitch: 0.1462, l_shoulder_roll: 0.3888, l_elbow: 1.2736, r_shoulder_pitch: 0.4992, r_shoulder_roll: -0.4904, r_elbow: 1.3692, l_hip_yaw: 0.1569,
    l_hip_roll: -0.0997, l_hip_pitch: 0.4658, l_knee: 0.6425, l_ankle_pitch: 0.3207, l_ankle_roll: 0.0661, r_hip_yaw: 0.1699, r_hip_roll: -0.0106, r_hip_pitch: 0.5612, r_knee: 0.6551, r_ankle_pitch: 0.2373,
    r_ankle_roll: -0.024}
- beat: 5
  pose: {head_pan: -0.0276, head_tilt: -0.0084, l_shoulder_pitch: 0.1531, l_shoulder_roll: 0.3288, l_elbow: 1.2838, r_shoulder_pitch: 0.3889, r_shoulder_roll: -0.4338, r_elbow: 1.3073, l_hip_yaw: 0.206,
    l_hip_roll: -0.1094, l_hip_pitch: 0.4412, l_knee: 0.6447, l_ankle_pitch: 0.3369, l_ankle_roll: 0.0686, r_hip_yaw: 0.2175, r_hip_roll: -0.0235, r_hip_pitch: 0.5544, r_knee: 0.6587, r_ankle_pitch: 0.237,
    r_ankle_roll: -0.018}
- beat: 5.125
  pose: {head_pan: -0.0266, head_tilt: -0.0639, l_shoulder_pitch: 0.1502, l_shoulder_roll: 0.2773, l_elbow: 1.3417, r_shoulder_pitch: 0.2787, r_shoulder_roll: -0.4219, r_elbow: 1.2984, l_hip_yaw: 0.2489,
    l_hip_roll: -0.128, l_hip_pitch: 0.4354, l_knee: 0.6384, l_ankle_pitch: 0.3417, l_ankle_roll: 0.0743, r_hip_yaw: 0.2603, r_hip_roll: -0.0461, r_hip_pitch: 0.5675, r_knee: 0.6591, r_ankle_pitch: 0.2292,
    r_ankle_roll: -0.0084}
- beat: 5.25
  pose: {head_pan: -0.0246, head_tilt: -0.1072, l_shoulder_pitch: 0.1551, l_shoulder_roll: 0.2297, l_elbow: 1.455, r_shoulder_pitch: 0.1445, r_shoulder_roll: -0.456, r_elbow: 1.3625, l_hip_yaw: 0.289, l_hip_roll: -0.162,
    l_hip_pitch: 0.4453, l_knee: 0.622, l_ankle_pitch: 0.3354, l_ankle_roll: 0.0851, r_hip_yaw: 0.3012, r_hip_roll: -0.0852, r_hip_pitch: 0.6012, r_knee: 0.6593, r_ankle_pitch: 0.2152, r_ankle_roll: 0.0073}
- beat: 5.375
  pose: {head_pan: -0.0294, head_tilt: -0.1066, l_shoulder_pitch: 0.1649, l_shoulder_roll: 0.2173, l_elbow: 1.6193, r_shoulder_pitch: -0.023, r_shoulder_roll: -0.5355, r_elbow: 1.5116, l_hip_yaw: 0.3363,
    l_hip_roll: -0.2096, l_hip_pitch: 0.4529, l_knee: 0.5997, l_ankle_pitch: 0.3277, l_ankle_roll: 0.0989, r_hip_yaw: 0.349, r_hip_roll: -0.1407, r_hip_pitch: 0.6418, r_knee: 0.6661, r_ankle_pitch: 0.203,
    r_ankle_roll: 0.0288}
- beat: 5.5
  pose: {head_pan: -0.0526, head_tilt: -0.0535, l_shoulder_pitch: 0.1004, l_shoulder_roll: 0.2885, l_elbow: 1.7933, r_shoulder_pitch: -0.2028, r_shoulder_roll: -0.6522, r_elbow: 1.6967, l_hip_yaw: 0.4095,
    l_hip_roll: -0.2592, l_hip_pitch: 0.4113, l_knee: 0.5796, l_ankle_pitch: 0.3398, l_ankle_roll: 0.1101, r_hip_yaw: 0.4198, r_hip_roll: -0.2026, r_hip_pitch: 0.6536, r_knee: 0.7014, r_ankle_pitch: 0.2171,
    r_ankle_roll: 0.0527}
- beat: 5.625
  pose: {head_pan: -0.081, head_tilt: 0.0076, l_shoulder_pitch: -0.0244, l_shoulder_roll: 0.4315, l_elbow: 1.8721, r_shoulder_pitch: -0.3031, r_shoulder_roll: -0.73, r_elbow: 1.8319, l_hip_yaw: 0.4887,
    l_hip_roll: -0.3095, l_hip_pitch: 0.3291, l_knee: 0.5598, l_ankle_pitch: 0.3634, l_ankle_roll: 0.1192, r_hip_yaw: 0.4949, r_hip_roll: -0.2681, r_hip_pitch: 0.6418, r_knee: 0.771, r_ankle_pitch: 0.2603,
    r_ankle_roll: 0.0774}
- beat: 5.75
  pose: {head_pan: -0.0859, head_tilt: 0.0434, l_shoulder_pitch: -0.0579, l_shoulder_roll: 0.5532, l_elbow: 1.8043, r_shoulder_pitch: -0.2545, r_shoulder_roll: -0.7117, r_elbow: 1.8305, l_hip_yaw: 0.5381,
    l_hip_roll: -0.3437, l_hip_pitch: 0.2584, l_knee: 0.5473, l_ankle_pitch: 0.3808, l_ankle_roll: 0.1254, r_hip_yaw: 0.5414, r_hip_roll: -0.313, r_hip_pitch: 0.6244, r_knee: 0.836, r_ankle_pitch: 0.3025,
    r_ankle_roll: 0.0945}
- beat: 5.875
  pose: {head_pan: -0.0723, head_tilt: 0.0574, l_shoulder_pitch: -0.0022, l_shoulder_roll: 0.5886, l_elbow: 1.6903, r_shoulder_pitch: -0.1465, r_shoulder_roll: -0.6445, r_elbow: 1.7525, l_hip_yaw: 0.5446,
    l_hip_roll: -0.3529, l_hip_pitch: 0.2274, l_knee: 0.5439, l_ankle_pitch: 0.3859, l_ankle_roll: 0.1277, r_hip_yaw: 0.5468, r_hip_roll: -0.324, r_hip_pitch: 0.6115, r_knee: 0.8669, r_ankle_pitch: 0.3242,
    r_ankle_roll: 0.0987}
- beat: 6
  pose: {head_pan: -0.057, head_tilt: 0.0598, l_shoulder_pitch: 0.0597, l_shoulder_roll: 0.5524, l_elbow: 1.5845, r_shoulder_pitch: -0.0404, r_shoulder_roll: -0.5793, r_elbow: 1.6789, l_hip_yaw: 0.5121,
    l_hip_roll: -0.3431, l_hip_pitch: 0.2316, l_knee: 0.5459, l_ankle_pitch: 0.3802, l_ankle_roll: 0.1269, r_hip_yaw: 0.5146, r_hip_roll: -0.3082, r_hip_pitch: 0.6043, r_knee: 0.8677, r_ankle_pitch: 0.3285,
    r_ankle_roll: 0.092}
- beat: 6.125
  pose: {head_pan: -0.0463, head_tilt: 0.0545, l_shoulder_pitch: 0.0946, l_shoulder_roll: 0.4878, l_elbow: 1.4858, r_shoulder_pitch: 0.0635, r_shoulder_roll: -0.5278, r_elbow: 1.6327, l_hip_yaw: 0.4493,
    l_hip_roll: -0.3161, l_hip_pitch: 0.2578, l_knee: 0.5533, l_ankle_pitch: 0.3683, l_ankle_roll: 0.1225, r_hip_yaw: 0.4528, r_hip_roll: -0.2703, r_hip_pitch: 0.5964, r_knee: 0.848, r_ankle_pitch: 0.3236,
    r_ankle_roll: 0.0766}
- beat: 6.25
  pose: {head_pan: -0.0431, head_tilt: 0.039, l_shoulder_pitch: 0.0982, l_shoulder_roll: 0.4045, l_elbow: 1.402, r_shoulder_pitch: 0.1664, r_shoulder_roll: -0.4891, r_elbow: 1.634, l_hip_yaw: 0.3412, l_hip_roll: -0.2526,
    l_hip_pitch: 0.3148, l_knee: 0.5738, l_ankle_pitch: 0.3503, l_ankle_roll: 0.1087, r_hip_yaw: 0.3466, r_hip_roll: -0.1903, r_hip_pitch: 0.5783, r_knee: 0.7922, r_ankle_pitch: 0.3042, r_ankle_roll: 0.0463}
- beat: 6.375
  pose: {head_pan: -0.0523, head_tilt: 0.0221, l_shoulder_pitch: 0.1125, l_shoulder_roll: 0.3103, l_elbow: 1.4131, r_shoulder_pitch: 0.1997, r_shoulder_roll: -0.4753, r_elbow: 1.723, l_hip_yaw: 0.1801,
    l_hip_roll: -0.1232, l_hip_pitch: 0.4176, l_knee: 0.6208, l_ankle_pitch: 0.3278, l_ankle_roll: 0.0756, r_hip_yaw: 0.1878, r_hip_roll: -0.0447, r_hip_pitch: 0.5379, r_knee: 0.6713, r_ankle_pitch: 0.2578,
    r_ankle_roll: -0.0031}
- beat: 6.5
  pose: {head_pan: -0.0611, head_tilt: 0.0316, l_shoulder_pitch: 0.2211, l_shoulder_roll: 0.2163, l_elbow: 1.5624, r_shoulder_pitch: 0.0829, r_shoulder_roll: -0.4967, r_elbow: 1.8345, l_hip_yaw: -0.0111,
    l_hip_roll: 0.0574, l_hip_pitch: 0.5551, l_knee: 0.6963, l_ankle_pitch: 0.3077, l_ankle_roll: 0.0235, r_hip_yaw: -0.0013, r_hip_roll: 0.1399, r_hip_pitch: 0.4881, r_knee: 0.5238, r_ankle_pitch: 0.2035,
    r_ankle_roll: -0.0593}
- beat: 6.625
  pose: {head_pan: -0.0617, head_tilt: 0.0737, l_shoulder_pitch: 0.3636, l_shoulder_roll: 0.1619, l_elbow: 1.751, r_shoulder_pitch: -0.092, r_shoulder_roll: -0.5528, r_elbow: 1.8012, l_hip_yaw: -0.1992,
    l_hip_roll: 0.2276, l_hip_pitch: 0.6612, l_knee: 0.7733, l_ankle_pitch: 0.2991, l_ankle_roll: -0.0275, r_hip_yaw: -0.1887, r_hip_roll: 0.2969, r_hip_pitch: 0.4346, r_knee: 0.4296, r_ankle_pitch: 0.185,
    r_ankle_roll: -0.0974}
- beat: 6.75
  pose: {head_pan: -0.0744, head_tilt: 0.1343, l_shoulder_pitch: 0.4428, l_shoulder_roll: 0.137, l_elbow: 1.9184, r_shoulder_pitch: -0.2237, r_shoulder_roll: -0.6413, r_elbow: 1.6647, l_hip_yaw: -0.3438,
    l_hip_roll: 0.3266, l_hip_pitch: 0.6757, l_knee: 0.8154, l_ankle_pitch: 0.3055, l_ankle_roll: -0.0514, r_hip_yaw: -0.3355, r_hip_roll: 0.3736, r_hip_pitch: 0.3466, r_knee: 0.368, r_ankle_pitch: 0.1901,
    r_ankle_roll: -0.0988}
- beat: 6.875
  pose: {head_pan: -0.0854, head_tilt: 0.1776, l_shoulder_pitch: 0.4463, l_shoulder_roll: 0.1081, l_elbow: 2.0489, r_shoulder_pitch: -0.3045, r_shoulder_roll: -0.6988, r_elbow: 1.5373, l_hip_yaw: -0.4277,
    l_hip_roll: 0.3637, l_hip_pitch: 0.6448, l_knee: 0.8373, l_ankle_pitch: 0.3222, l_ankle_roll: -0.0566, r_hip_yaw: -0.4224, r_hip_roll: 0.3954, r_hip_pitch: 0.2596, r_knee: 0.3281, r_ankle_pitch: 0.2002,
    r_ankle_roll: -0.0885}
- beat: 7
  pose: {head_pan: -0.0871, head_tilt: 0.182, l_shoulder_pitch: 0.4152, l_shoulder_roll: 0.0834, l_elbow: 2.1418, r_shoulder_pitch: -0.3678, r_shoulder_roll: -0.6901, r_elbow: 1.4486, l_hip_yaw: -0.4645,
    l_hip_roll: 0.3729, l_hip_pitch: 0.6136, l_knee: 0.8536, l_ankle_pitch: 0.3412, l_ankle_roll: -0.06, r_hip_yaw: -0.4611, r_hip_roll: 0.399, r_hip_pitch: 0.2059, r_knee: 0.3175, r_ankle_pitch: 0.214,
    r_ankle_roll: -0.0861}
- beat: 7.125
  pose: {head_pan: -0.0846, head_tilt: 0.1554, l_shoulder_pitch: 0.3924, l_shoulder_roll: 0.0745, l_elbow: 2.2044, r_shoulder_pitch: -0.4285, r_shoulder_roll: -0.633, r_elbow: 1.3986, l_hip_yaw: -0.4767,
    l_hip_roll: 0.3728, l_hip_pitch: 0.5905, l_knee: 0.8665, l_ankle_pitch: 0.358, l_ankle_roll: -0.0663, r_hip_yaw: -0.4742, r_hip_roll: 0.3988, r_hip_pitch: 0.18, r_knee: 0.3281, r_ankle_pitch: 0.231,
    r_ankle_roll: -0.0922}
- beat: 7.25
  pose: {head_pan: -0.076, head_tilt: 0.0986, l_shoulder_pitch: 0.4141, l_shoulder_roll: 0.089, l_elbow: 2.2172, r_shoulder_pitch: -0.4669, r_shoulder_roll: -0.5263, r_elbow: 1.4132, l_hip_yaw: -0.4613,
    l_hip_roll: 0.36, l_hip_pitch: 0.5793, l_knee: 0.8702, l_ankle_pitch: 0.3671, l_ankle_roll: -0.0743, r_hip_yaw: -0.4584, r_hip_roll: 0.3922, r_hip_pitch: 0.1916, r_knee: 0.3652, r_ankle_pitch: 0.2508,
    r_ankle_roll: -0.1065}
- beat: 7.375
  pose: {head_pan: -0.046, head_tilt: 0.0332, l_shoulder_pitch: 0.532, l_shoulder_roll: 0.1117, l_elbow: 2.1242, r_shoulder_pitch: -0.4041, r_shoulder_roll: -0.4028, r_elbow: 1.527, l_hip_yaw: -0.4003,
    l_hip_roll: 0.3041, l_hip_pitch: 0.5893, l_knee: 0.8361, l_ankle_pitch: 0.3463, l_ankle_roll: -0.0702, r_hip_yaw: -0.3946, r_hip_roll: 0.3521, r_hip_pitch: 0.2765, r_knee: 0.4416, r_ankle_pitch: 0.2662,
    r_ankle_roll: -0.1185}
- beat: 7.5
  pose: {head_pan: 0.0183, head_tilt: 0.004, l_shoulder_pitch: 0.7161, l_shoulder_roll: 0.0685, l_elbow: 1.9466, r_shoulder_pitch: -0.2343, r_shoulder_roll: -0.345, r_elbow: 1.6228, l_hip_yaw: -0.2945,
    l_hip_roll: 0.1623, l_hip_pitch: 0.6003, l_knee: 0.7293, l_ankle_pitch: 0.2806, l_ankle_roll: -0.0304, r_hip_yaw: -0.283, r_hip_roll: 0.2314, r_hip_pitch: 0.4324, r_knee: 0.5473, r_ankle_pitch: 0.2681,
    r_ankle_roll: -0.1004}
- beat: 7.625
  pose: {head_pan: 0.0904, head_tilt: 0.0132, l_shoulder_pitch: 0.8942, l_shoulder_roll: -0.0463, l_elbow: 1.7556, r_shoulder_pitch: -0.0437, r_shoulder_roll: -0.2688, r_elbow: 1.5702, l_hip_yaw: -0.1682,
    l_hip_roll: -0.0215, l_hip_pitch: 0.5882, l_knee: 0.5898, l_ankle_pitch: 0.2065, l_ankle_roll: 0.0268, r_hip_yaw: -0.1505, r_hip_roll: 0.0609, r_hip_pitch: 0.5937, r_knee: 0.6478, r_ankle_pitch: 0.2587,
    r_ankle_roll: -0.0575}
- beat: 7.75
  pose: {head_pan: 0.1331, head_tilt: 0.0464, l_shoulder_pitch: 0.9994, l_shoulder_roll: -0.1419, l_elbow: 1.5876, r_shoulder_pitch: 0.1242, r_shoulder_roll: -0.1356, r_elbow: 1.4561, l_hip_yaw: -0.0532,
    l_hip_roll: -0.1826, l_hip_pitch: 0.5613, l_knee: 0.4823, l_ankle_pitch: 0.1606, l_ankle_roll: 0.0754, r_hip_yaw: -0.0324, r_hip_roll: -0.0985, r_hip_pitch: 0.7129, r_knee: 0.7279, r_ankle_pitch: 0.2515,
    r_ankle_roll: -0.0111}
- beat: 7.875
  pose: {head_pan: 0.1401, head_tilt: 0.0886, l_shoulder_pitch: 1.0275, l_shoulder_roll: -0.1841, l_elbow: 1.4535, r_shoulder_pitch: 0.2582, r_shoulder_roll: -0.0215, r_elbow: 1.3696, l_hip_yaw: 0.0395,
    l_hip_roll: -0.293, l_hip_pitch: 0.5249, l_knee: 0.413, l_ankle_pitch: 0.1405, l_ankle_roll: 0.1073, r_hip_yaw: 0.0602, r_hip_roll: -0.2148, r_hip_pitch: 0.7758, r_knee: 0.7752, r_ankle_pitch: 0.2467,
    r_ankle_roll: 0.0265}
- beat: 8
  pose: {head_pan: 0.127, head_tilt: 0.1268, l_shoulder_pitch: 1.0168, l_shoulder_roll: -0.1959, l_elbow: 1.3432, r_shoulder_pitch: 0.3666, r_shoulder_roll: 0.0537, r_elbow: 1.3066, l_hip_yaw: 0.1165, l_hip_roll: -0.3531,
    l_hip_pitch: 0.477, l_knee: 0.362, l_ankle_pitch: 0.1324, l_ankle_roll: 0.122, r_hip_yaw: 0.1351, r_hip_roll: -0.2833, r_hip_pitch: 0.7885, r_knee: 0.7854, r_ankle_pitch: 0.2386, r_ankle_roll: 0.0501}
- beat: 8.125
  pose: {head_pan: 0.1053, head_tilt: 0.1591, l_shoulder_pitch: 0.9875, l_shoulder_roll: -0.1987, l_elbow: 1.233, r_shoulder_pitch: 0.4689, r_shoulder_roll: 0.1036, r_elbow: 1.2421, l_hip_yaw: 0.1865, l_hip_roll: -0.3845,
    l_hip_pitch: 0.4232, l_knee: 0.323, l_ankle_pitch: 0.1317, l_ankle_roll: 0.1277, r_hip_yaw: 0.2023, r_hip_roll: -0.323, r_hip_pitch: 0.7743, r_knee: 0.7776, r_ankle_pitch: 0.2298, r_ankle_roll: 0.0646}
- beat: 8.25
  pose: {head_pan: 0.0755, head_tilt: 0.1807, l_shoulder_pitch: 0.9311, l_shoulder_roll: -0.1957, l_elbow: 1.0999, r_shoulder_pitch: 0.5717, r_shoulder_roll: 0.123, r_elbow: 1.1543, l_hip_yaw: 0.2475, l_hip_roll: -0.3978,
    l_hip_pitch: 0.3702, l_knee: 0.3047, l_ankle_pitch: 0.1419, l_ankle_roll: 0.1305, r_hip_yaw: 0.2602, r_hip_roll: -0.3425, r_hip_pitch: 0.7439, r_knee: 0.7679, r_ankle_pitch: 0.2268, r_ankle_roll: 0.0741}
- beat: 8.375
  pose: {head_pan: 0.0422, head_tilt: 0.1655, l_shoulder_pitch: 0.8294, l_shoulder_roll: -0.167, l_elbow: 0.9479, r_shoulder_pitch: 0.6234, r_shoulder_roll: 0.0728, r_elbow: 1.0264, l_hip_yaw: 0.2695, l_hip_roll: -0.3963,
    l_hip_pitch: 0.3465, l_knee: 0.3323, l_ankle_pitch: 0.1686, l_ankle_roll: 0.1363, r_hip_yaw: 0.2805, r_hip_roll: -0.3408, r_hip_pitch: 0.7165, r_knee: 0.7791, r_ankle_pitch: 0.2413, r_ankle_roll: 0.08}
- beat: 8.5
  pose: {head_pan: 0.0088, head_tilt: 0.1116, l_shoulder_pitch: 0.694, l_shoulder_roll: -0.0578, l_elbow: 0.8783, r_shoulder_pitch: 0.5434, r_shoulder_roll: -0.0414, r_elbow: 0.9156, l_hip_yaw: 0.2425,
    l_hip_roll: -0.3642, l_hip_pitch: 0.3803, l_knee: 0.4184, l_ankle_pitch: 0.2113, l_ankle_roll: 0.1385, r_hip_yaw: 0.2543, r_hip_roll: -0.3003, r_hip_pitch: 0.7032, r_knee: 0.7943, r_ankle_pitch: 0.2605,
    r_ankle_roll: 0.0736}
- beat: 8.625
  pose: {head_pan: -0.0095, head_tilt: 0.062, l_shoulder_pitch: 0.6242, l_shoulder_roll: 0.1018, l_elbow: 0.9788, r_shoulder_pitch: 0.3741, r_shoulder_roll: -0.1603, r_elbow: 0.9556, l_hip_yaw: 0.1815,
    l_hip_roll: -0.272, l_hip_pitch: 0.4491, l_knee: 0.5214, l_ankle_pitch: 0.2492, l_ankle_roll: 0.1183, r_hip_yaw: 0.1958, r_hip_roll: -0.1945, r_hip_pitch: 0.6765, r_knee: 0.7585, r_ankle_pitch: 0.2559,
    r_ankle_roll: 0.0396}
- beat: 8.75
  pose: {head_pan: -0.0138, head_tilt: 0.0401, l_shoulder_pitch: 0.6806, l_shoulder_roll: 0.2276, l_elbow: 1.1356, r_shoulder_pitch: 0.2078, r_shoulder_roll: -0.2683, r_elbow: 1.0938, l_hip_yaw: 0.1195,
    l_hip_roll: -0.156, l_hip_pitch: 0.5154, l_knee: 0.5962, l_ankle_pitch: 0.2679, l_ankle_roll: 0.0837, r_hip_yaw: 0.1362, r_hip_roll: -0.069, r_hip_pitch: 0.638, r_knee: 0.6808, r_ankle_pitch: 0.2283,
    r_ankle_roll: -0.0048}
- beat: 8.875
  pose: {head_pan: -0.0177, head_tilt: 0.0384, l_shoulder_pitch: 0.7808, l_shoulder_roll: 0.3196, l_elbow: 1.2688, r_shoulder_pitch: 0.0738, r_shoulder_roll: -0.3672, r_elbow: 1.2235, l_hip_yaw: 0.0781,
    l_hip_roll: -0.0571, l_hip_pitch: 0.575, l_knee: 0.6561, l_ankle_pitch: 0.2815, l_ankle_roll: 0.0519, r_hip_yaw: 0.0967, r_hip_roll: 0.0335, r_hip_pitch: 0.6105, r_knee: 0.608, r_ankle_pitch: 0.1979,
    r_ankle_roll: -0.0405}
- beat: 9
  pose: {head_pan: -0.021, head_tilt: 0.0454, l_shoulder_pitch: 0.8579, l_shoulder_roll: 0.4036, l_elbow: 1.3759, r_shoulder_pitch: -0.0357, r_shoulder_roll: -0.4586, r_elbow: 1.325, l_hip_yaw: 0.0554,
    l_hip_roll: 0.02, l_hip_pitch: 0.626, l_knee: 0.7093, l_ankle_pitch: 0.2963, l_ankle_roll: 0.0261, r_hip_yaw: 0.0752, r_hip_roll: 0.1107, r_hip_pitch: 0.5953, r_knee: 0.5557, r_ankle_pitch: 0.1748,
    r_ankle_roll: -0.0667}
- beat: 9.125
  pose: {head_pan: -0.0235, head_tilt: 0.0546, l_shoulder_pitch: 0.894, l_shoulder_roll: 0.4932, l_elbow: 1.4712, r_shoulder_pitch: -0.1415, r_shoulder_roll: -0.5537, r_elbow: 1.4129, l_hip_yaw: 0.0421,
    l_hip_roll: 0.0877, l_hip_pitch: 0.672, l_knee: 0.7611, l_ankle_pitch: 0.3134, l_ankle_roll: 0.0027, r_hip_yaw: 0.0628, r_hip_roll: 0.1771, r_hip_pitch: 0.5855, r_knee: 0.5155, r_ankle_pitch: 0.1571,
    r_ankle_roll: -0.0889}
- beat: 9.25
  pose: {head_pan: -0.0252, head_tilt: 0.0617, l_shoulder_pitch: 0.8652, l_shoulder_roll: 0.5875, l_elbow: 1.5485, r_shoulder_pitch: -0.2537, r_shoulder_roll: -0.67, r_elbow: 1.503, l_hip_yaw: 0.0332, l_hip_roll: 0.1516,
    l_hip_pitch: 0.7132, l_knee: 0.813, l_ankle_pitch: 0.3332, l_ankle_roll: -0.0197, r_hip_yaw: 0.0545, r_hip_roll: 0.2386, r_hip_pitch: 0.5767, r_knee: 0.4836, r_ankle_pitch: 0.1444, r_ankle_roll: -0.1091}
- beat: 9.375
  pose: {head_pan: -0.0231, head_tilt: 0.0542, l_shoulder_pitch: 0.7323, l_shoulder_roll: 0.6169, l_elbow: 1.5311, r_shoulder_pitch: -0.3201, r_shoulder_roll: -0.822, r_elbow: 1.6235, l_hip_yaw: 0.0264,
    l_hip_roll: 0.1826, l_hip_pitch: 0.7248, l_knee: 0.84, l_ankle_pitch: 0.3467, l_ankle_roll: -0.0301, r_hip_yaw: 0.0473, r_hip_roll: 0.2683, r_hip_pitch: 0.5653, r_knee: 0.4736, r_ankle_pitch: 0.1445,
    r_ankle_roll: -0.1181}
- beat: 9.5
  pose: {head_pan: -0.0322, head_tilt: 0.0313, l_shoulder_pitch: 0.5441, l_shoulder_roll: 0.5197, l_elbow: 1.4402, r_shoulder_pitch: -0.3034, r_shoulder_roll: -1.0077, r_elbow: 1.797, l_hip_yaw: 0.0272,
    l_hip_roll: 0.1661, l_hip_pitch: 0.7003, l_knee: 0.8309, l_ankle_pitch: 0.3494, l_ankle_roll: -0.0222, r_hip_yaw: 0.0471, r_hip_roll: 0.253, r_hip_pitch: 0.5531, r_knee: 0.4843, r_ankle_pitch: 0.1542,
    r_ankle_roll: -0.1113}
- beat: 9.625
  pose: {head_pan: -0.071, head_tilt: 0.0073, l_shoulder_pitch: 0.3554, l_shoulder_roll: 0.4232, l_elbow: 1.4152, r_shoulder_pitch: -0.3296, r_shoulder_roll: -1.1779, r_elbow: 1.9526, l_hip_yaw: 0.0434,
    l_hip_roll: 0.15, l_hip_pitch: 0.6844, l_knee: 0.8253, l_ankle_pitch: 0.3545, l_ankle_roll: -0.0148, r_hip_yaw: 0.063, r_hip_roll: 0.2377, r_hip_pitch: 0.5496, r_knee: 0.4891, r_ankle_pitch: 0.1568,
    r_ankle_roll: -0.1045}
- beat: 9.75
  pose: {head_pan: -0.0995, head_tilt: -0.0227, l_shoulder_pitch: 0.2174, l_shoulder_roll: 0.428, l_elbow: 1.435, r_shoulder_pitch: -0.3459, r_shoulder_roll: -1.2463, r_elbow: 2.0057, l_hip_yaw: 0.0749,
    l_hip_roll: 0.1342, l_hip_pitch: 0.6767, l_knee: 0.8218, l_ankle_pitch: 0.3604, l_ankle_roll: -0.0093, r_hip_yaw: 0.0945, r_hip_roll: 0.2218, r_hip_pitch: 0.5561, r_knee: 0.49, r_ankle_pitch: 0.1527,
    r_ankle_roll: -0.099}
- beat: 9.875
  pose: {head_pan: -0.1028, head_tilt: -0.0477, l_shoulder_pitch: 0.1706, l_shoulder_roll: 0.4503, l_elbow: 1.4398, r_shoulder_pitch: -0.283, r_shoulder_roll: -1.2074, r_elbow: 1.976, l_hip_yaw: 0.1079,
    l_hip_roll: 0.105, l_hip_pitch: 0.6652, l_knee: 0.8063, l_ankle_pitch: 0.3591, l_ankle_roll: 0.0004, r_hip_yaw: 0.1277, r_hip_roll: 0.1926, r_hip_pitch: 0.5686, r_knee: 0.4959, r_ankle_pitch: 0.1482,
    r_ankle_roll: -0.0893}
- beat: 10
  pose: {head_pan: -0.0944, head_tilt: -0.0591, l_shoulder_pitch: 0.2009, l_shoulder_roll: 0.4309, l_elbow: 1.4094, r_shoulder_pitch: -0.1897, r_shoulder_roll: -1.1243, r_elbow: 1.918, l_hip_yaw: 0.1307,
    l_hip_roll: 0.0679, l_hip_pitch: 0.6534, l_knee: 0.7809, l_ankle_pitch: 0.3491, l_ankle_roll: 0.0133, r_hip_yaw: 0.1507, r_hip_roll: 0.1557, r_hip_pitch: 0.5851, r_knee: 0.5066, r_ankle_pitch: 0.1453,
    r_ankle_roll: -0.0767}
- beat: 10.125
  pose: {head_pan: -0.0794, head_tilt: -0.0596, l_shoulder_pitch: 0.2799, l_shoulder_roll: 0.3662, l_elbow: 1.3415, r_shoulder_pitch: -0.0828, r_shoulder_roll: -1.0208, r_elbow: 1.8427, l_hip_yaw: 0.1426,
    l_hip_roll: 0.0199, l_hip_pitch: 0.64, l_knee: 0.7427, l_ankle_pitch: 0.3296, l_ankle_roll: 0.0305, r_hip_yaw: 0.1631, r_hip_roll: 0.108, r_hip_pitch: 0.6073, r_knee: 0.525, r_ankle_pitch: 0.1458, r_ankle_roll: -0.0599}
- beat: 10.25
  pose: {head_pan: -0.0536, head_tilt: -0.049, l_shoulder_pitch: 0.4023, l_shoulder_roll: 0.2512, l_elbow: 1.2269, r_shoulder_pitch: 0.0508, r_shoulder_roll: -0.888, r_elbow: 1.7342, l_hip_yaw: 0.1398,
    l_hip_roll: -0.0483, l_hip_pitch: 0.6223, l_knee: 0.6832, l_ankle_pitch: 0.2956, l_ankle_roll: 0.055, r_hip_yaw: 0.161, r_hip_roll: 0.04, r_hip_pitch: 0.6408, r_knee: 0.5595, r_ankle_pitch: 0.1533,
    r_ankle_roll: -0.0358}
- beat: 10.375
  pose: {head_pan: -0.01, head_tilt: -0.0281, l_shoulder_pitch: 0.5496, l_shoulder_roll: 0.09, l_elbow: 1.0631, r_shoulder_pitch: 0.2186, r_shoulder_roll: -0.7202, r_elbow: 1.5764, l_hip_yaw: 0.1031, l_hip_roll: -0.1341,
    l_hip_pitch: 0.598, l_knee: 0.6026, l_ankle_pitch: 0.2456, l_ankle_roll: 0.0855, r_hip_yaw: 0.1249, r_hip_roll: -0.0456, r_hip_pitch: 0.6841, r_knee: 0.625, r_ankle_pitch: 0.1799, r_ankle_roll: -0.0056}
- beat: 10.5
  pose: {head_pan: 0.0267, head_tilt: -0.0213, l_shoulder_pitch: 0.6477, l_shoulder_roll: -0.0467, l_elbow: 0.8924, r_shoulder_pitch: 0.4044, r_shoulder_roll: -0.5294, r_elbow: 1.4049, l_hip_yaw: 0.0368,
    l_hip_roll: -0.1919, l_hip_pitch: 0.5675, l_knee: 0.5439, l_ankle_pitch: 0.207, l_ankle_roll: 0.1049, r_hip_yaw: 0.0578, r_hip_roll: -0.1029, r_hip_pitch: 0.7026, r_knee: 0.6998, r_ankle_pitch: 0.2247,
    r_ankle_roll: 0.0134}
- beat: 10.625
  pose: {head_pan: 0.024, head_tilt: -0.0337, l_shoulder_pitch: 0.6451, l_shoulder_roll: -0.0321, l_elbow: 0.8336, r_shoulder_pitch: 0.529, r_shoulder_roll: -0.3565, r_elbow: 1.3389, l_hip_yaw: -0.038,
    l_hip_roll: -0.1868, l_hip_pitch: 0.5434, l_knee: 0.534, l_ankle_pitch: 0.1963, l_ankle_roll: 0.0993, r_hip_yaw: -0.0191, r_hip_roll: -0.0969, r_hip_pitch: 0.6753, r_knee: 0.737, r_ankle_pitch: 0.2647,
    r_ankle_roll: 0.0074}
- beat: 10.75
  pose: {head_pan: 0.0149, head_tilt: -0.0349, l_shoulder_pitch: 0.5679, l_shoulder_roll: 0.0671, l_elbow: 0.9216, r_shoulder_pitch: 0.5074, r_shoulder_roll: -0.2573, r_elbow: 1.4195, l_hip_yaw: -0.1191,
    l_hip_roll: -0.1616, l_hip_pitch: 0.5288, l_knee: 0.5379, l_ankle_pitch: 0.1937, l_ankle_roll: 0.0854, r_hip_yaw: -0.1024, r_hip_roll: -0.0725, r_hip_pitch: 0.6361, r_knee: 0.7532, r_ankle_pitch: 0.2997,
    r_ankle_roll: -0.0052}
- beat: 10.875
  pose: {head_pan: 0.0136, head_tilt: -0.0269, l_shoulder_pitch: 0.4851, l_shoulder_roll: 0.139, l_elbow: 1.0437, r_shoulder_pitch: 0.4087, r_shoulder_roll: -0.2129, r_elbow: 1.5392, l_hip_yaw: -0.1837,
    l_hip_roll: -0.1441, l_hip_pitch: 0.5166, l_knee: 0.5423, l_ankle_pitch: 0.1947, l_ankle_roll: 0.0758, r_hip_yaw: -0.1688, r_hip_roll: -0.0571, r_hip_pitch: 0.6023, r_knee: 0.7632, r_ankle_pitch: 0.3284,
    r_ankle_roll: -0.0125}
- beat: 11
  pose: {head_pan: 0.0124, head_tilt: -0.0229, l_shoulder_pitch: 0.4401, l_shoulder_roll: 0.1849, l_elbow: 1.1526, r_shoulder_pitch: 0.3096, r_shoulder_roll: -0.191, r_elbow: 1.6476, l_hip_yaw: -0.2211,
    l_hip_roll: -0.1333, l_hip_pitch: 0.5026, l_knee: 0.5497, l_ankle_pitch: 0.2015, l_ankle_roll: 0.0701, r_hip_yaw: -0.2078, r_hip_roll: -0.0479, r_hip_pitch: 0.5718, r_knee: 0.7668, r_ankle_pitch: 0.348,
    r_ankle_roll: -0.0164}
- beat: 11.125
  pose: {head_pan: 0.0083, head_tilt: -0.0277, l_shoulder_pitch: 0.4387, l_shoulder_roll: 0.2282, l_elbow: 1.2628, r_shoulder_pitch: 0.2243, r_shoulder_roll: -0.1986, r_elbow: 1.7575, l_hip_yaw: -0.2376,
    l_hip_roll: -0.1271, l_hip_pitch: 0.4824, l_knee: 0.5612, l_ankle_pitch: 0.2146, l_ankle_roll: 0.0671, r_hip_yaw: -0.226, r_hip_roll: -0.0424, r_hip_pitch: 0.5385, r_knee: 0.7666, r_ankle_pitch: 0.3629,
    r_ankle_roll: -0.0184}
- beat: 11.25
  pose: {head_pan: 0.0014, head_tilt: -0.0452, l_shoulder_pitch: 0.4924, l_shoulder_roll: 0.2913, l_elbow: 1.3968, r_shoulder_pitch: 0.1734, r_shoulder_roll: -0.2601, r_elbow: 1.8895, l_hip_yaw: -0.2365,
    l_hip_roll: -0.1271, l_hip_pitch: 0.4493, l_knee: 0.5778, l_ankle_pitch: 0.2364, l_ankle_roll: 0.0672, r_hip_yaw: -0.2273, r_hip_roll: -0.0419, r_hip_pitch: 0.4954, r_knee: 0.7665, r_ankle_pitch: 0.3782,
    r_ankle_roll: -0.0185}
- beat: 11.375
  pose: {head_pan: -0.0046, head_tilt: -0.0817, l_shoulder_pitch: 0.6259, l_shoulder_roll: 0.4078, l_elbow: 1.5608, r_shoulder_pitch: 0.2393, r_shoulder_roll: -0.3976, r_elbow: 2.0302, l_hip_yaw: -0.216,
    l_hip_roll: -0.1397, l_hip_pitch: 0.393, l_knee: 0.5988, l_ankle_pitch: 0.2694, l_ankle_roll: 0.0724, r_hip_yaw: -0.2105, r_hip_roll: -0.053, r_hip_pitch: 0.4372, r_knee: 0.7745, r_ankle_pitch: 0.4005,
    r_ankle_roll: -0.0146}
- beat: 11.5
  pose: {head_pan: -0.0069, head_tilt: -0.1337, l_shoulder_pitch: 0.8064, l_shoulder_roll: 0.5658, l_elbow: 1.6996, r_shoulder_pitch: 0.411, r_shoulder_roll: -0.5534, r_elbow: 2.0743, l_hip_yaw: -0.1849,
    l_hip_roll: -0.1654, l_hip_pitch: 0.3142, l_knee: 0.6189, l_ankle_pitch: 0.3101, l_ankle_roll: 0.0822, r_hip_yaw: -0.1845, r_hip_roll: -0.0771, r_hip_pitch: 0.3662, r_knee: 0.796, r_ankle_pitch: 0.4351,
    r_ankle_roll: -0.0062}
- beat: 11.625
  pose: {head_pan: -0.005, head_tilt: -0.1775, l_shoulder_pitch: 0.9925, l_shoulder_roll: 0.69, l_elbow: 1.6825, r_shoulder_pitch: 0.602, r_shoulder_roll: -0.6508, r_elbow: 1.9564, l_hip_yaw: -0.1466, l_hip_roll: -0.1952,
    l_hip_pitch: 0.2389, l_knee: 0.6299, l_ankle_pitch: 0.3444, l_ankle_roll: 0.0934, r_hip_yaw: -0.1508, r_hip_roll: -0.1059, r_hip_pitch: 0.3095, r_knee: 0.8247, r_ankle_pitch: 0.4693, r_ankle_roll: 0.0039}
- beat: 11.75
  pose: {head_pan: -0.0025, head_tilt: -0.1687, l_shoulder_pitch: 1.1562, l_shoulder_roll: 0.7765, l_elbow: 1.5741, r_shoulder_pitch: 0.77, r_shoulder_roll: -0.6922, r_elbow: 1.8096, l_hip_yaw: -0.1057,
    l_hip_roll: -0.2125, l_hip_pitch: 0.2092, l_knee: 0.6266, l_ankle_pitch: 0.3557, l_ankle_roll: 0.1001, r_hip_yaw: -0.1113, r_hip_roll: -0.1221, r_hip_pitch: 0.3036, r_knee: 0.8427, r_ankle_pitch: 0.4784,
    r_ankle_roll: 0.0095}
- beat: 11.875
  pose: {head_pan: -0.0051, head_tilt: -0.1129, l_shoulder_pitch: 1.2742, l_shoulder_roll: 0.8636, l_elbow: 1.5208, r_shoulder_pitch: 0.9041, r_shoulder_roll: -0.7471, r_elbow: 1.726, l_hip_yaw: -0.0723,
    l_hip_roll: -0.2083, l_hip_pitch: 0.2238, l_knee: 0.6197, l_ankle_pitch: 0.3514, l_ankle_roll: 0.0995, r_hip_yaw: -0.0764, r_hip_roll: -0.1166, r_hip_pitch: 0.3327, r_knee: 0.8384, r_ankle_pitch: 0.4619,
    r_ankle_roll: 0.0077}
- beat: 12
  pose: {head_pan: -0.0093, head_tilt: -0.0484, l_shoulder_pitch: 1.345, l_shoulder_roll: 0.9479, l_elbow: 1.5403, r_shoulder_pitch: 1.0144, r_shoulder_roll: -0.8246, r_elbow: 1.7138, l_hip_yaw: -0.0503,
    l_hip_roll: -0.1921, l_hip_pitch: 0.2504, l_knee: 0.6176, l_ankle_pitch: 0.3462, l_ankle_roll: 0.0949, r_hip_yaw: -0.0523, r_hip_roll: -0.0992, r_hip_pitch: 0.3617, r_knee: 0.8218, r_ankle_pitch: 0.4394,
    r_ankle_roll: 0.0019}
- beat: 12.125
  pose: {head_pan: -0.0095, head_tilt: 0.0136, l_shoulder_pitch: 1.3819, l_shoulder_roll: 1.0215, l_elbow: 1.6143, r_shoulder_pitch: 1.1247, r_shoulder_roll: -0.9176, r_elbow: 1.7632, l_hip_yaw: -0.0366,
    l_hip_roll: -0.1726, l_hip_pitch: 0.2726, l_knee: 0.6204, l_ankle_pitch: 0.3454, l_ankle_roll: 0.0892, r_hip_yaw: -0.0368, r_hip_roll: -0.0786, r_hip_pitch: 0.3791, r_knee: 0.8021, r_ankle_pitch: 0.4206,
    r_ankle_roll: -0.0049}
- beat: 12.25
  pose: {head_pan: -0.0014, head_tilt: 0.0698, l_shoulder_pitch: 1.4065, l_shoulder_roll: 1.0702, l_elbow: 1.7326, r_shoulder_pitch: 1.2588, r_shoulder_roll: -1.0162, r_elbow: 1.8678, l_hip_yaw: -0.027,
    l_hip_roll: -0.156, l_hip_pitch: 0.2799, l_knee: 0.6266, l_ankle_pitch: 0.3516, l_ankle_roll: 0.0844, r_hip_yaw: -0.0266, r_hip_roll: -0.0611, r_hip_pitch: 0.3798, r_knee: 0.7869, r_ankle_pitch: 0.412,
    r_ankle_roll: -0.0105}
- beat: 12.375
  pose: {head_pan: 0.01, head_tilt: 0.1014, l_shoulder_pitch: 1.4536, l_shoulder_roll: 1.0429, l_elbow: 1.8581, r_shoulder_pitch: 1.4268, r_shoulder_roll: -1.057, r_elbow: 1.9905, l_hip_yaw: -0.0168, l_hip_roll: -0.1498,
    l_hip_pitch: 0.2546, l_knee: 0.6358, l_ankle_pitch: 0.3698, l_ankle_roll: 0.0832, r_hip_yaw: -0.0179, r_hip_roll: -0.0545, r_hip_pitch: 0.3528, r_knee: 0.7872, r_ankle_pitch: 0.4231, r_ankle_roll: -0.0122}
- beat: 12.5
  pose: {head_pan: 0.0008, head_tilt: 0.1063, l_shoulder_pitch: 1.5651, l_shoulder_roll: 0.9304, l_elbow: 1.8626, r_shoulder_pitch: 1.6187, r_shoulder_roll: -0.9775, r_elbow: 1.9948, l_hip_yaw: 0.0021,
    l_hip_roll: -0.1461, l_hip_pitch: 0.2096, l_knee: 0.6484, l_ankle_pitch: 0.3957, l_ankle_roll: 0.0826, r_hip_yaw: -0.0021, r_hip_roll: -0.0504, r_hip_pitch: 0.3108, r_knee: 0.7957, r_ankle_pitch: 0.4422,
    r_ankle_roll: -0.0132}
- beat: 12.625
  pose: {head_pan: -0.0296, head_tilt: 0.0947, l_shoulder_pitch: 1.7373, l_shoulder_roll: 0.7735, l_elbow: 1.7154, r_shoulder_pitch: 1.8101, r_shoulder_roll: -0.8222, r_elbow: 1.8477, l_hip_yaw: 0.0272,
    l_hip_roll: -0.1295, l_hip_pitch: 0.1827, l_knee: 0.6635, l_ankle_pitch: 0.4168, l_ankle_roll: 0.0774, r_hip_yaw: 0.021, r_hip_roll: -0.0335, r_hip_pitch: 0.2831, r_knee: 0.7922, r_ankle_pitch: 0.4457,
    r_ankle_roll: -0.0189}
- beat: 12.75
  pose: {head_pan: -0.051, head_tilt: 0.08, l_shoulder_pitch: 1.9032, l_shoulder_roll: 0.6314, l_elbow: 1.5508, r_shoulder_pitch: 1.9719, r_shoulder_roll: -0.7049, r_elbow: 1.6831, l_hip_yaw: 0.0445, l_hip_roll: -0.104,
    l_hip_pitch: 0.1788, l_knee: 0.6793, l_ankle_pitch: 0.4306, l_ankle_roll: 0.0691, r_hip_yaw: 0.0378, r_hip_roll: -0.0076, r_hip_pitch: 0.2702, r_knee: 0.7764, r_ankle_pitch: 0.4368, r_ankle_roll: -0.0276}
- beat: 12.875
  pose: {head_pan: -0.0571, head_tilt: 0.0693, l_shoulder_pitch: 2.0332, l_shoulder_roll: 0.5472, l_elbow: 1.4169, r_shoulder_pitch: 2.0811, r_shoulder_roll: -0.6614, r_elbow: 1.5491, l_hip_yaw: 0.055,
    l_hip_roll: -0.0867, l_hip_pitch: 0.1801, l_knee: 0.6889, l_ankle_pitch: 0.4386, l_ankle_roll: 0.0637, r_hip_yaw: 0.0482, r_hip_roll: 0.0098, r_hip_pitch: 0.2649, r_knee: 0.7644, r_ankle_pitch: 0.4295,
    r_ankle_roll: -0.0331}
- beat: 13
  pose: {head_pan: -0.0576, head_tilt: 0.0604, l_shoulder_pitch: 2.1311, l_shoulder_roll: 0.5129, l_elbow: 1.3078, r_shoulder_pitch: 2.144, r_shoulder_roll: -0.6549, r_elbow: 1.4399, l_hip_yaw: 0.0649,
    l_hip_roll: -0.077, l_hip_pitch: 0.1817, l_knee: 0.6936, l_ankle_pitch: 0.4431, l_ankle_roll: 0.0606, r_hip_yaw: 0.0582, r_hip_roll: 0.0194, r_hip_pitch: 0.2646, r_knee: 0.7575, r_ankle_pitch: 0.4242,
    r_ankle_roll: -0.0361}
- beat: 13.125
  pose: {head_pan: -0.055, head_tilt: 0.0517, l_shoulder_pitch: 2.2121, l_shoulder_roll: 0.5215, l_elbow: 1.2058, r_shoulder_pitch: 2.1812, r_shoulder_roll: -0.6702, r_elbow: 1.3371, l_hip_yaw: 0.077, l_hip_roll: -0.0687,
    l_hip_pitch: 0.1888, l_knee: 0.6961, l_ankle_pitch: 0.4444, l_ankle_roll: 0.0576, r_hip_yaw: 0.0709, r_hip_roll: 0.0274, r_hip_pitch: 0.2715, r_knee: 0.7501, r_ankle_pitch: 0.4159, r_ankle_roll: -0.0387}
- beat: 13.25
  pose: {head_pan: -0.0497, head_tilt: 0.0423, l_shoulder_pitch: 2.2909, l_shoulder_roll: 0.5821, l_elbow: 1.1113, r_shoulder_pitch: 2.2213, r_shoulder_roll: -0.719, r_elbow: 1.2405, l_hip_yaw: 0.0915,
    l_hip_roll: -0.0575, l_hip_pitch: 0.2082, l_knee: 0.6983, l_ankle_pitch: 0.4422, l_ankle_roll: 0.0531, r_hip_yaw: 0.0869, r_hip_roll: 0.0382, r_hip_pitch: 0.2889, r_knee: 0.7368, r_ankle_pitch: 0.4,
    r_ankle_roll: -0.0427}
- beat: 13.375
  pose: {head_pan: -0.0413, head_tilt: 0.0245, l_shoulder_pitch: 2.3643, l_shoulder_roll: 0.7188, l_elbow: 1.1044, r_shoulder_pitch: 2.3067, r_shoulder_roll: -0.8405, r_elbow: 1.23, l_hip_yaw: 0.1013, l_hip_roll: -0.039,
    l_hip_pitch: 0.2422, l_knee: 0.7037, l_ankle_pitch: 0.4388, l_ankle_roll: 0.0453, r_hip_yaw: 0.0991, r_hip_roll: 0.0562, r_hip_pitch: 0.3128, r_knee: 0.7133, r_ankle_pitch: 0.3778, r_ankle_roll: -0.0499}
- beat: 13.5
  pose: {head_pan: -0.0304, head_tilt: -0.0035, l_shoulder_pitch: 2.382, l_shoulder_roll: 0.8846, l_elbow: 1.2394, r_shoulder_pitch: 2.4201, r_shoulder_roll: -1.0182, r_elbow: 1.3626, l_hip_yaw: 0.0954,
    l_hip_roll: -0.0107, l_hip_pitch: 0.2834, l_knee: 0.7171, l_ankle_pitch: 0.4381, l_ankle_roll: 0.0342, r_hip_yaw: 0.0959, r_hip_roll: 0.0842, r_hip_pitch: 0.3297, r_knee: 0.6809, r_ankle_pitch: 0.3558,
    r_ankle_roll: -0.0608}
- beat: 13.625
  pose: {head_pan: -0.0178, head_tilt: 0.0054, l_shoulder_pitch: 2.27, l_shoulder_roll: 0.958, l_elbow: 1.4188, r_shoulder_pitch: 2.4031, r_shoulder_roll: -1.1477, r_elbow: 1.5279, l_hip_yaw: 0.0659, l_hip_roll: 0.0201,
    l_hip_pitch: 0.3624, l_knee: 0.729, l_ankle_pitch: 0.4161, l_ankle_roll: 0.0234, r_hip_yaw: 0.0706, r_hip_roll: 0.1146, r_hip_pitch: 0.3689, r_knee: 0.6353, r_ankle_pitch: 0.3163, r_ankle_roll: -0.0714}
- beat: 13.75
  pose: {head_pan: -0.0009, head_tilt: 0.0495, l_shoulder_pitch: 2.113, l_shoulder_roll: 0.8971, l_elbow: 1.5316, r_shoulder_pitch: 2.2734, r_shoulder_roll: -1.1328, r_elbow: 1.5915, l_hip_yaw: 0.0253,
    l_hip_roll: 0.0478, l_hip_pitch: 0.4707, l_knee: 0.7342, l_ankle_pitch: 0.3726, l_ankle_roll: 0.0144, r_hip_yaw: 0.0356, r_hip_roll: 0.1414, r_hip_pitch: 0.4347, r_knee: 0.5882, r_ankle_pitch: 0.2636,
    r_ankle_roll: -0.0799}
- beat: 13.875
  pose: {head_pan: 0.0105, head_tilt: 0.0779, l_shoulder_pitch: 1.9794, l_shoulder_roll: 0.786, l_elbow: 1.5471, r_shoulder_pitch: 2.1427, r_shoulder_roll: -1.0349, r_elbow: 1.5444, l_hip_yaw: -0.0037,
    l_hip_roll: 0.0768, l_hip_pitch: 0.5605, l_knee: 0.7449, l_ankle_pitch: 0.3387, l_ankle_roll: 0.0047, r_hip_yaw: 0.0108, r_hip_roll: 0.1689, r_hip_pitch: 0.4892, r_knee: 0.5542, r_ankle_pitch: 0.2212,
    r_ankle_roll: -0.0887}
- beat: 14
  pose: {head_pan: 0.0141, head_tilt: 0.0902, l_shoulder_pitch: 1.8692, l_shoulder_roll: 0.68, l_elbow: 1.523, r_shoulder_pitch: 2.0328, r_shoulder_roll: -0.9317, r_elbow: 1.462, l_hip_yaw: -0.017, l_hip_roll: 0.1041,
    l_hip_pitch: 0.6249, l_knee: 0.7603, l_ankle_pitch: 0.3191, l_ankle_roll: -0.0048, r_hip_yaw: 0.0002, r_hip_roll: 0.1948, r_hip_pitch: 0.5263, r_knee: 0.5301, r_ankle_pitch: 0.1902, r_ankle_roll: -0.0971}
- beat: 14.125
  pose: {head_pan: 0.0118, head_tilt: 0.0961, l_shoulder_pitch: 1.7589, l_shoulder_roll: 0.5703, l_elbow: 1.4909, r_shoulder_pitch: 1.9225, r_shoulder_roll: -0.8238, r_elbow: 1.3625, l_hip_yaw: -0.0156,
    l_hip_roll: 0.129, l_hip_pitch: 0.6759, l_knee: 0.7791, l_ankle_pitch: 0.3084, l_ankle_roll: -0.0134, r_hip_yaw: 0.0034, r_hip_roll: 0.2183, r_hip_pitch: 0.5552, r_knee: 0.5096, r_ankle_pitch: 0.1631,
    r_ankle_roll: -0.1047}
- beat: 14.25
  pose: {head_pan: 0.0039, head_tilt: 0.0992, l_shoulder_pitch: 1.6248, l_shoulder_roll: 0.4371, l_elbow: 1.454, r_shoulder_pitch: 1.7884, r_shoulder_roll: -0.7016, r_elbow: 1.2377, l_hip_yaw: -0.0003,
    l_hip_roll: 0.1522, l_hip_pitch: 0.7239, l_knee: 0.8021, l_ankle_pitch: 0.303, l_ankle_roll: -0.0209, r_hip_yaw: 0.0204, r_hip_roll: 0.2401, r_hip_pitch: 0.5831, r_knee: 0.4885, r_ankle_pitch: 0.1342,
    r_ankle_roll: -0.1111}
- beat: 14.375
  pose: {head_pan: -0.0121, head_tilt: 0.1012, l_shoulder_pitch: 1.4568, l_shoulder_roll: 0.2804, l_elbow: 1.4235, r_shoulder_pitch: 1.6204, r_shoulder_roll: -0.613, r_elbow: 1.077, l_hip_yaw: 0.0271, l_hip_roll: 0.1702,
    l_hip_pitch: 0.7655, l_knee: 0.8282, l_ankle_pitch: 0.3043, l_ankle_roll: -0.025, r_hip_yaw: 0.0491, r_hip_roll: 0.2566, r_hip_pitch: 0.608, r_knee: 0.4686, r_ankle_pitch: 0.1069, r_ankle_roll: -0.1141}
- beat: 14.5
  pose: {head_pan: -0.0283, head_tilt: 0.1093, l_shoulder_pitch: 1.2649, l_shoulder_roll: 0.1574, l_elbow: 1.4549, r_shoulder_pitch: 1.4285, r_shoulder_roll: -0.6532, r_elbow: 0.9065, l_hip_yaw: 0.0496,
    l_hip_roll: 0.1756, l_hip_pitch: 0.7936, l_knee: 0.8446, l_ankle_pitch: 0.3072, l_ankle_roll: -0.0227, r_hip_yaw: 0.0727, r_hip_roll: 0.2612, r_hip_pitch: 0.6271, r_knee: 0.4555, r_ankle_pitch: 0.0896,
    r_ankle_roll: -0.1112}
- beat: 14.625
  pose: {head_pan: -0.0381, head_tilt: 0.1205, l_shoulder_pitch: 1.0743, l_shoulder_roll: 0.1481, l_elbow: 1.4616, r_shoulder_pitch: 1.2367, r_shoulder_roll: -0.7122, r_elbow: 0.8466, l_hip_yaw: 0.0618,
    l_hip_roll: 0.1536, l_hip_pitch: 0.7896, l_knee: 0.8326, l_ankle_pitch: 0.3045, l_ankle_roll: -0.0122, r_hip_yaw: 0.0856, r_hip_roll: 0.2399, r_hip_pitch: 0.6366, r_knee: 0.4588, r_ankle_pitch: 0.0884,
    r_ankle_roll: -0.1016}
- beat: 14.75
  pose: {head_pan: -0.049, head_tilt: 0.1226, l_shoulder_pitch: 0.9216, l_shoulder_roll: 0.1935, l_elbow: 1.3725, r_shoulder_pitch: 1.0687, r_shoulder_roll: -0.6628, r_elbow: 0.9324, l_hip_yaw: 0.0725,
    l_hip_roll: 0.1062, l_hip_pitch: 0.749, l_knee: 0.7964, l_ankle_pitch: 0.2986, l_ankle_roll: 0.004, r_hip_yaw: 0.0956, r_hip_roll: 0.1945, r_hip_pitch: 0.6339, r_knee: 0.4813, r_ankle_pitch: 0.1021,
    r_ankle_roll: -0.0872}
- beat: 14.875
  pose: {head_pan: -0.059, head_tilt: 0.1133, l_shoulder_pitch: 0.8458, l_shoulder_roll: 0.2196, l_elbow: 1.2551, r_shoulder_pitch: 0.9345, r_shoulder_roll: -0.5858, r_elbow: 1.0543, l_hip_yaw: 0.0809,
    l_hip_roll: 0.0553, l_hip_pitch: 0.6956, l_knee: 0.7557, l_ankle_pitch: 0.2931, l_ankle_roll: 0.0204, r_hip_yaw: 0.1025, r_hip_roll: 0.1454, r_hip_pitch: 0.6244, r_knee: 0.5121, r_ankle_pitch: 0.123,
    r_ankle_roll: -0.0723}
- beat: 15
  pose: {head_pan: -0.065, head_tilt: 0.1005, l_shoulder_pitch: 0.834, l_shoulder_roll: 0.2308, l_elbow: 1.1516, r_shoulder_pitch: 0.8243, r_shoulder_roll: -0.5241, r_elbow: 1.1619, l_hip_yaw: 0.0838, l_hip_roll: 0.0184,
    l_hip_pitch: 0.6531, l_knee: 0.7244, l_ankle_pitch: 0.2888, l_ankle_roll: 0.032, r_hip_yaw: 0.1041, r_hip_roll: 0.1098, r_hip_pitch: 0.615, r_knee: 0.5376, r_ankle_pitch: 0.1414, r_ankle_roll: -0.0616}
- beat: 15.125
  pose: {head_pan: -0.0658, head_tilt: 0.0872, l_shoulder_pitch: 0.8639, l_shoulder_roll: 0.2434, l_elbow: 1.0628, r_shoulder_pitch: 0.714, r_shoulder_roll: -0.4762, r_elbow: 1.2646, l_hip_yaw: 0.0784,
    l_hip_roll: -0.0005, l_hip_pitch: 0.6267, l_knee: 0.7049, l_ankle_pitch: 0.285, l_ankle_roll: 0.0372, r_hip_yaw: 0.0978, r_hip_roll: 0.0917, r_hip_pitch: 0.6066, r_knee: 0.5538, r_ankle_pitch: 0.1549,
    r_ankle_roll: -0.057}
- beat: 15.25
  pose: {head_pan: -0.0597, head_tilt: 0.0743, l_shoulder_pitch: 0.9, l_shoulder_roll: 0.2608, l_elbow: 1.007, r_shoulder_pitch: 0.5798, r_shoulder_roll: -0.4524, r_elbow: 1.3607, l_hip_yaw: 0.0612, l_hip_roll: 0.0011,
    l_hip_pitch: 0.6175, l_knee: 0.6986, l_ankle_pitch: 0.2829, l_ankle_roll: 0.0354, r_hip_yaw: 0.0802, r_hip_roll: 0.0937, r_hip_pitch: 0.5975, r_knee: 0.559, r_ankle_pitch: 0.1641, r_ankle_roll: -0.0592}
- beat: 15.375
  pose: {head_pan: -0.0443, head_tilt: 0.0639, l_shoulder_pitch: 0.8928, l_shoulder_roll: 0.2448, l_elbow: 1.0625, r_shoulder_pitch: 0.4119, r_shoulder_roll: -0.5038, r_elbow: 1.3731, l_hip_yaw: 0.0252,
    l_hip_roll: 0.0326, l_hip_pitch: 0.6297, l_knee: 0.7135, l_ankle_pitch: 0.2857, l_ankle_roll: 0.0251, r_hip_yaw: 0.0442, r_hip_roll: 0.125, r_hip_pitch: 0.5828, r_knee: 0.5491, r_ankle_pitch: 0.1696,
    r_ankle_roll: -0.0692}
- beat: 15.5
  pose: {head_pan: -0.0256, head_tilt: 0.0654, l_shoulder_pitch: 0.8554, l_shoulder_roll: 0.1425, l_elbow: 1.2279, r_shoulder_pitch: 0.2203, r_shoulder_roll: -0.6309, r_elbow: 1.2426, l_hip_yaw: -0.0238,
    l_hip_roll: 0.0851, l_hip_pitch: 0.663, l_knee: 0.7427, l_ankle_pitch: 0.2898, l_ankle_roll: 0.0105, r_hip_yaw: -0.0042, r_hip_roll: 0.1758, r_hip_pitch: 0.5701, r_knee: 0.5277, r_ankle_pitch: 0.1703,
    r_ankle_roll: -0.0823}
- beat: 15.625
  pose: {head_pan: -0.0235, head_tilt: 0.0767, l_shoulder_pitch: 0.8427, l_shoulder_roll: 0.0446, l_elbow: 1.3872, r_shoulder_pitch: 0.0355, r_shoulder_roll: -0.7008, r_elbow: 1.0719, l_hip_yaw: -0.0488,
    l_hip_roll: 0.1432, l_hip_pitch: 0.7035, l_knee: 0.7843, l_ankle_pitch: 0.3027, l_ankle_roll: -0.0068, r_hip_yaw: -0.0285, r_hip_roll: 0.2308, r_hip_pitch: 0.5634, r_knee: 0.5014, r_ankle_pitch: 0.1637,
    r_ankle_roll: -0.0966}
- beat: 15.75
  pose: {head_pan: -0.038, head_tilt: 0.0767, l_shoulder_pitch: 0.8535, l_shoulder_roll: 0.0488, l_elbow: 1.4327, r_shoulder_pitch: -0.0999, r_shoulder_roll: -0.6439, r_elbow: 0.9878, l_hip_yaw: -0.0344,
    l_hip_roll: 0.1948, l_hip_pitch: 0.7216, l_knee: 0.8371, l_ankle_pitch: 0.3349, l_ankle_roll: -0.0254, r_hip_yaw: -0.0147, r_hip_roll: 0.2795, r_hip_pitch: 0.5463, r_knee: 0.4811, r_ankle_pitch: 0.1588,
    r_ankle_roll: -0.1122}
- beat: 15.875
  pose: {head_pan: -0.0511, head_tilt: 0.0694, l_shoulder_pitch: 0.872, l_shoulder_roll: 0.0849, l_elbow: 1.3848, r_shoulder_pitch: -0.1752, r_shoulder_roll: -0.5497, r_elbow: 1.0034, l_hip_yaw: -0.0104,
    l_hip_roll: 0.2248, l_hip_pitch: 0.718, l_knee: 0.8753, l_ankle_pitch: 0.3652, l_ankle_roll: -0.0379, r_hip_yaw: 0.008, r_hip_roll: 0.3079, r_hip_pitch: 0.5264, r_knee: 0.4728, r_ankle_pitch: 0.159,
    r_ankle_roll: -0.1228}
- beat: 16
  pose: {head_pan: -0.0587, head_tilt: 0.0631, l_shoulder_pitch: 0.8863, l_shoulder_roll: 0.1074, l_elbow: 1.3304, r_shoulder_pitch: -0.2164, r_shoulder_roll: -0.481, r_elbow: 1.0427, l_hip_yaw: 0.0066,
    l_hip_roll: 0.2384, l_hip_pitch: 0.7091, l_knee: 0.8957, l_ankle_pitch: 0.3842, l_ankle_roll: -0.0441, r_hip_yaw: 0.024, r_hip_roll: 0.3208, r_hip_pitch: 0.5121, r_knee: 0.4708, r_ankle_pitch: 0.1611,
    r_ankle_roll: -0.1282}
