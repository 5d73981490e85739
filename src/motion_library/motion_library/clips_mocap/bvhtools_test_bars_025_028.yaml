# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_025_028
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 25-28, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0651, head_tilt: -0.15, l_shoulder_pitch: 0.3392, l_shoulder_roll: 0.1442, l_elbow: 0.7718, r_shoulder_pitch: 0.7262, r_shoulder_roll: -0.5317, r_elbow: 1.8446, l_hip_yaw: -0.1707,
    l_hip_roll: 0.0905, l_hip_pitch: 0.5939, l_knee: 0.6859, l_ankle_pitch: 0.1787, l_ankle_roll: -0.0333, r_hip_yaw: -0.172, r_hip_roll: 0.0762, r_hip_pitch: 0.295, r_knee: 0.6435, r_ankle_pitch: 0.4351,
    r_ankle_roll: -0.0189}
- beat: 0.125
  pose: {head_pan: -0.0597, head_tilt: -0.1445, l_shoulder_pitch: 0.3446, l_shoulder_roll: 0.1463, l_elbow: 0.7694, r_shoulder_pitch: 0.7226, r_shoulder_roll: -0.5325, r_elbow: 1.8438, l_hip_yaw: -0.1721,
    l_hip_roll: 0.0929, l_hip_pitch: 0.5954, l_knee: 0.6866, l_ankle_pitch: 0.1785, l_ankle_roll: -0.0342, r_hip_yaw: -0.1734, r_hip_roll: 0.0784, r_hip_pitch: 0.295, r_knee: 0.6424, r_ankle_pitch: 0.4345,
    r_ankle_roll: -0.0197}
- beat: 0.25
  pose: {head_pan: -0.0523, head_tilt: -0.1382, l_shoulder_pitch: 0.3487, l_shoulder_roll: 0.1484, l_elbow: 0.7687, r_shoulder_pitch: 0.7185, r_shoulder_roll: -0.5328, r_elbow: 1.8448, l_hip_yaw: -0.1685,
    l_hip_roll: 0.0954, l_hip_pitch: 0.5974, l_knee: 0.6875, l_ankle_pitch: 0.1788, l_ankle_roll: -0.035, r_hip_yaw: -0.1697, r_hip_roll: 0.0811, r_hip_pitch: 0.2969, r_knee: 0.6406, r_ankle_pitch: 0.4323,
    r_ankle_roll: -0.0207}
- beat: 0.375
  pose: {head_pan: -0.0442, head_tilt: -0.1322, l_shoulder_pitch: 0.3525, l_shoulder_roll: 0.1503, l_elbow: 0.7693, r_shoulder_pitch: 0.7169, r_shoulder_roll: -0.5346, r_elbow: 1.8478, l_hip_yaw: -0.1592,
    l_hip_roll: 0.0981, l_hip_pitch: 0.6007, l_knee: 0.6882, l_ankle_pitch: 0.1792, l_ankle_roll: -0.0357, r_hip_yaw: -0.1605, r_hip_roll: 0.0842, r_hip_pitch: 0.3017, r_knee: 0.6382, r_ankle_pitch: 0.4281,
    r_ankle_roll: -0.0218}
- beat: 0.5
  pose: {head_pan: -0.037, head_tilt: -0.1275, l_shoulder_pitch: 0.3561, l_shoulder_roll: 0.1517, l_elbow: 0.771, r_shoulder_pitch: 0.718, r_shoulder_roll: -0.539, r_elbow: 1.8518, l_hip_yaw: -0.1457, l_hip_roll: 0.1001,
    l_hip_pitch: 0.604, l_knee: 0.6887, l_ankle_pitch: 0.18, l_ankle_roll: -0.036, r_hip_yaw: -0.1469, r_hip_roll: 0.0869, r_hip_pitch: 0.3079, r_knee: 0.6354, r_ankle_pitch: 0.4226, r_ankle_roll: -0.0228}
- beat: 0.625
  pose: {head_pan: -0.0325, head_tilt: -0.1255, l_shoulder_pitch: 0.3583, l_shoulder_roll: 0.153, l_elbow: 0.7727, r_shoulder_pitch: 0.7197, r_shoulder_roll: -0.5453, r_elbow: 1.8555, l_hip_yaw: -0.128,
    l_hip_roll: 0.1007, l_hip_pitch: 0.6056, l_knee: 0.6901, l_ankle_pitch: 0.1824, l_ankle_roll: -0.0357, r_hip_yaw: -0.1292, r_hip_roll: 0.0883, r_hip_pitch: 0.3137, r_knee: 0.6328, r_ankle_pitch: 0.4169,
    r_ankle_roll: -0.0232}
- beat: 0.75
  pose: {head_pan: -0.0308, head_tilt: -0.1255, l_shoulder_pitch: 0.3607, l_shoulder_roll: 0.1559, l_elbow: 0.7715, r_shoulder_pitch: 0.7192, r_shoulder_roll: -0.5503, r_elbow: 1.8563, l_hip_yaw: -0.1071,
    l_hip_roll: 0.1004, l_hip_pitch: 0.6058, l_knee: 0.6924, l_ankle_pitch: 0.1864, l_ankle_roll: -0.035, r_hip_yaw: -0.1083, r_hip_roll: 0.0889, r_hip_pitch: 0.3186, r_knee: 0.63, r_ankle_pitch: 0.4111,
    r_ankle_roll: -0.0235}
- beat: 0.875
  pose: {head_pan: -0.0308, head_tilt: -0.1267, l_shoulder_pitch: 0.3654, l_shoulder_roll: 0.1619, l_elbow: 0.7648, r_shoulder_pitch: 0.7128, r_shoulder_roll: -0.551, r_elbow: 1.8519, l_hip_yaw: -0.084,
    l_hip_roll: 0.1006, l_hip_pitch: 0.606, l_knee: 0.6953, l_ankle_pitch: 0.1909, l_ankle_roll: -0.0346, r_hip_yaw: -0.0851, r_hip_roll: 0.0898, r_hip_pitch: 0.3239, r_knee: 0.6268, r_ankle_pitch: 0.4044,
    r_ankle_roll: -0.0238}
- beat: 1
  pose: {head_pan: -0.03, head_tilt: -0.127, l_shoulder_pitch: 0.3706, l_shoulder_roll: 0.1694, l_elbow: 0.7573, r_shoulder_pitch: 0.703, r_shoulder_roll: -0.5504, r_elbow: 1.8465, l_hip_yaw: -0.0606, l_hip_roll: 0.1003,
    l_hip_pitch: 0.6073, l_knee: 0.6971, l_ankle_pitch: 0.1945, l_ankle_roll: -0.0342, r_hip_yaw: -0.0616, r_hip_roll: 0.0902, r_hip_pitch: 0.3309, r_knee: 0.6237, r_ankle_pitch: 0.3974, r_ankle_roll: -0.024}
- beat: 1.125
  pose: {head_pan: -0.0282, head_tilt: -0.1254, l_shoulder_pitch: 0.3735, l_shoulder_roll: 0.1767, l_elbow: 0.7544, r_shoulder_pitch: 0.6988, r_shoulder_roll: -0.5516, r_elbow: 1.8459, l_hip_yaw: -0.0378,
    l_hip_roll: 0.0982, l_hip_pitch: 0.6099, l_knee: 0.6963, l_ankle_pitch: 0.1959, l_ankle_roll: -0.0332, r_hip_yaw: -0.0389, r_hip_roll: 0.0886, r_hip_pitch: 0.3408, r_knee: 0.6215, r_ankle_pitch: 0.39,
    r_ankle_roll: -0.0234}
- beat: 1.25
  pose: {head_pan: -0.0272, head_tilt: -0.1222, l_shoulder_pitch: 0.3745, l_shoulder_roll: 0.1845, l_elbow: 0.7554, r_shoulder_pitch: 0.7033, r_shoulder_roll: -0.553, r_elbow: 1.849, l_hip_yaw: -0.0158,
    l_hip_roll: 0.0963, l_hip_pitch: 0.6136, l_knee: 0.6949, l_ankle_pitch: 0.1964, l_ankle_roll: -0.0323, r_hip_yaw: -0.0169, r_hip_roll: 0.087, r_hip_pitch: 0.3518, r_knee: 0.6191, r_ankle_pitch: 0.3823,
    r_ankle_roll: -0.0229}
- beat: 1.375
  pose: {head_pan: -0.028, head_tilt: -0.1183, l_shoulder_pitch: 0.3745, l_shoulder_roll: 0.1939, l_elbow: 0.7568, r_shoulder_pitch: 0.7129, r_shoulder_roll: -0.5511, r_elbow: 1.8531, l_hip_yaw: 0.0039,
    l_hip_roll: 0.0971, l_hip_pitch: 0.6176, l_knee: 0.6958, l_ankle_pitch: 0.198, l_ankle_roll: -0.0325, r_hip_yaw: 0.0028, r_hip_roll: 0.0878, r_hip_pitch: 0.3603, r_knee: 0.6155, r_ankle_pitch: 0.3749,
    r_ankle_roll: -0.0231}
- beat: 1.5
  pose: {head_pan: -0.03, head_tilt: -0.1152, l_shoulder_pitch: 0.3747, l_shoulder_roll: 0.2012, l_elbow: 0.754, r_shoulder_pitch: 0.7197, r_shoulder_roll: -0.5474, r_elbow: 1.8554, l_hip_yaw: 0.0191, l_hip_roll: 0.0998,
    l_hip_pitch: 0.6191, l_knee: 0.6995, l_ankle_pitch: 0.2017, l_ankle_roll: -0.0335, r_hip_yaw: 0.018, r_hip_roll: 0.0903, r_hip_pitch: 0.3632, r_knee: 0.6118, r_ankle_pitch: 0.3698, r_ankle_roll: -0.024}
- beat: 1.625
  pose: {head_pan: -0.0322, head_tilt: -0.1132, l_shoulder_pitch: 0.3741, l_shoulder_roll: 0.2007, l_elbow: 0.748, r_shoulder_pitch: 0.7199, r_shoulder_roll: -0.5463, r_elbow: 1.8559, l_hip_yaw: 0.0272,
    l_hip_roll: 0.1024, l_hip_pitch: 0.6156, l_knee: 0.7054, l_ankle_pitch: 0.2077, l_ankle_roll: -0.0343, r_hip_yaw: 0.0261, r_hip_roll: 0.0928, r_hip_pitch: 0.3586, r_knee: 0.6098, r_ankle_pitch: 0.369,
    r_ankle_roll: -0.0247}
- beat: 1.75
  pose: {head_pan: -0.0341, head_tilt: -0.111, l_shoulder_pitch: 0.3702, l_shoulder_roll: 0.1931, l_elbow: 0.7448, r_shoulder_pitch: 0.716, r_shoulder_roll: -0.5485, r_elbow: 1.8567, l_hip_yaw: 0.0296,
    l_hip_roll: 0.1038, l_hip_pitch: 0.6079, l_knee: 0.712, l_ankle_pitch: 0.215, l_ankle_roll: -0.0346, r_hip_yaw: 0.0286, r_hip_roll: 0.0942, r_hip_pitch: 0.3485, r_knee: 0.6096, r_ankle_pitch: 0.3719,
    r_ankle_roll: -0.0249}
- beat: 1.875
  pose: {head_pan: -0.0354, head_tilt: -0.107, l_shoulder_pitch: 0.364, l_shoulder_roll: 0.1827, l_elbow: 0.7467, r_shoulder_pitch: 0.7111, r_shoulder_roll: -0.5513, r_elbow: 1.858, l_hip_yaw: 0.0279, l_hip_roll: 0.1045,
    l_hip_pitch: 0.5987, l_knee: 0.7181, l_ankle_pitch: 0.2221, l_ankle_roll: -0.0346, r_hip_yaw: 0.0269, r_hip_roll: 0.0948, r_hip_pitch: 0.3363, r_knee: 0.6106, r_ankle_pitch: 0.3768, r_ankle_roll: -0.0249}
- beat: 2
  pose: {head_pan: -0.0356, head_tilt: -0.101, l_shoulder_pitch: 0.3603, l_shoulder_roll: 0.1727, l_elbow: 0.7503, r_shoulder_pitch: 0.707, r_shoulder_roll: -0.5532, r_elbow: 1.8587, l_hip_yaw: 0.0235,
    l_hip_roll: 0.104, l_hip_pitch: 0.5906, l_knee: 0.7223, l_ankle_pitch: 0.2272, l_ankle_roll: -0.0343, r_hip_yaw: 0.0226, r_hip_roll: 0.0944, r_hip_pitch: 0.3256, r_knee: 0.6123, r_ankle_pitch: 0.382,
    r_ankle_roll: -0.0246}
- beat: 2.125
  pose: {head_pan: -0.0353, head_tilt: -0.0938, l_shoulder_pitch: 0.3621, l_shoulder_roll: 0.1635, l_elbow: 0.7531, r_shoulder_pitch: 0.706, r_shoulder_roll: -0.5555, r_elbow: 1.8573, l_hip_yaw: 0.0176,
    l_hip_roll: 0.102, l_hip_pitch: 0.5856, l_knee: 0.723, l_ankle_pitch: 0.2286, l_ankle_roll: -0.0334, r_hip_yaw: 0.0167, r_hip_roll: 0.0925, r_hip_pitch: 0.3196, r_knee: 0.6146, r_ankle_pitch: 0.3861,
    r_ankle_roll: -0.0238}
- beat: 2.25
  pose: {head_pan: -0.036, head_tilt: -0.0867, l_shoulder_pitch: 0.367, l_shoulder_roll: 0.1566, l_elbow: 0.7568, r_shoulder_pitch: 0.708, r_shoulder_roll: -0.5586, r_elbow: 1.855, l_hip_yaw: 0.0117, l_hip_roll: 0.0997,
    l_hip_pitch: 0.5845, l_knee: 0.721, l_ankle_pitch: 0.2269, l_ankle_roll: -0.0325, r_hip_yaw: 0.0109, r_hip_roll: 0.0903, r_hip_pitch: 0.3185, r_knee: 0.6165, r_ankle_pitch: 0.3883, r_ankle_roll: -0.023}
- beat: 2.375
  pose: {head_pan: -0.0386, head_tilt: -0.0809, l_shoulder_pitch: 0.3714, l_shoulder_roll: 0.155, l_elbow: 0.7632, r_shoulder_pitch: 0.7115, r_shoulder_roll: -0.5617, r_elbow: 1.8548, l_hip_yaw: 0.007,
    l_hip_roll: 0.0996, l_hip_pitch: 0.5864, l_knee: 0.7194, l_ankle_pitch: 0.2245, l_ankle_roll: -0.0324, r_hip_yaw: 0.0061, r_hip_roll: 0.0902, r_hip_pitch: 0.3196, r_knee: 0.6168, r_ankle_pitch: 0.3886,
    r_ankle_roll: -0.023}
- beat: 2.5
  pose: {head_pan: -0.0421, head_tilt: -0.076, l_shoulder_pitch: 0.3767, l_shoulder_roll: 0.158, l_elbow: 0.7708, r_shoulder_pitch: 0.7156, r_shoulder_roll: -0.564, r_elbow: 1.8564, l_hip_yaw: 0.0031, l_hip_roll: 0.1012,
    l_hip_pitch: 0.59, l_knee: 0.7182, l_ankle_pitch: 0.222, l_ankle_roll: -0.0331, r_hip_yaw: 0.0022, r_hip_roll: 0.0918, r_hip_pitch: 0.3219, r_knee: 0.6162, r_ankle_pitch: 0.3878, r_ankle_roll: -0.0236}
- beat: 2.625
  pose: {head_pan: -0.0454, head_tilt: -0.0728, l_shoulder_pitch: 0.3845, l_shoulder_roll: 0.1601, l_elbow: 0.7744, r_shoulder_pitch: 0.7179, r_shoulder_roll: -0.5652, r_elbow: 1.855, l_hip_yaw: 0.0, l_hip_roll: 0.102,
    l_hip_pitch: 0.5933, l_knee: 0.7165, l_ankle_pitch: 0.2191, l_ankle_roll: -0.0334, r_hip_yaw: -0.0009, r_hip_roll: 0.0925, r_hip_pitch: 0.3249, r_knee: 0.6159, r_ankle_pitch: 0.3869, r_ankle_roll: -0.0239}
- beat: 2.75
  pose: {head_pan: -0.0481, head_tilt: -0.0731, l_shoulder_pitch: 0.3903, l_shoulder_roll: 0.1591, l_elbow: 0.7732, r_shoulder_pitch: 0.7159, r_shoulder_roll: -0.5648, r_elbow: 1.8494, l_hip_yaw: -0.0007,
    l_hip_roll: 0.1006, l_hip_pitch: 0.5947, l_knee: 0.7142, l_ankle_pitch: 0.217, l_ankle_roll: -0.0329, r_hip_yaw: -0.0017, r_hip_roll: 0.0912, r_hip_pitch: 0.3275, r_knee: 0.6166, r_ankle_pitch: 0.3865,
    r_ankle_roll: -0.0234}
- beat: 2.875
  pose: {head_pan: -0.0504, head_tilt: -0.0765, l_shoulder_pitch: 0.3897, l_shoulder_roll: 0.1565, l_elbow: 0.7726, r_shoulder_pitch: 0.7121, r_shoulder_roll: -0.5639, r_elbow: 1.8448, l_hip_yaw: 0.0024,
    l_hip_roll: 0.0966, l_hip_pitch: 0.5934, l_knee: 0.7116, l_ankle_pitch: 0.2161, l_ankle_roll: -0.0314, r_hip_yaw: 0.0015, r_hip_roll: 0.0873, r_hip_pitch: 0.3296, r_knee: 0.6183, r_ankle_pitch: 0.3865,
    r_ankle_roll: -0.022}
- beat: 3
  pose: {head_pan: -0.0533, head_tilt: -0.0831, l_shoulder_pitch: 0.3834, l_shoulder_roll: 0.1523, l_elbow: 0.7744, r_shoulder_pitch: 0.709, r_shoulder_roll: -0.5635, r_elbow: 1.8447, l_hip_yaw: 0.0111,
    l_hip_roll: 0.0896, l_hip_pitch: 0.5897, l_knee: 0.7083, l_ankle_pitch: 0.2165, l_ankle_roll: -0.0288, r_hip_yaw: 0.0102, r_hip_roll: 0.0805, r_hip_pitch: 0.3324, r_knee: 0.621, r_ankle_pitch: 0.3865,
    r_ankle_roll: -0.0196}
- beat: 3.125
  pose: {head_pan: -0.058, head_tilt: -0.0915, l_shoulder_pitch: 0.3777, l_shoulder_roll: 0.1468, l_elbow: 0.7761, r_shoulder_pitch: 0.7074, r_shoulder_roll: -0.5624, r_elbow: 1.8463, l_hip_yaw: 0.0243,
    l_hip_roll: 0.0817, l_hip_pitch: 0.5866, l_knee: 0.7043, l_ankle_pitch: 0.2167, l_ankle_roll: -0.0258, r_hip_yaw: 0.0234, r_hip_roll: 0.0727, r_hip_pitch: 0.3375, r_knee: 0.6236, r_ankle_pitch: 0.385,
    r_ankle_roll: -0.0167}
- beat: 3.25
  pose: {head_pan: -0.0647, head_tilt: -0.1007, l_shoulder_pitch: 0.3782, l_shoulder_roll: 0.1427, l_elbow: 0.7768, r_shoulder_pitch: 0.7069, r_shoulder_roll: -0.5568, r_elbow: 1.8451, l_hip_yaw: 0.042,
    l_hip_roll: 0.0753, l_hip_pitch: 0.588, l_knee: 0.6998, l_ankle_pitch: 0.2155, l_ankle_roll: -0.0234, r_hip_yaw: 0.0411, r_hip_roll: 0.0662, r_hip_pitch: 0.3479, r_knee: 0.6242, r_ankle_pitch: 0.3798,
    r_ankle_roll: -0.0142}
- beat: 3.375
  pose: {head_pan: -0.0715, head_tilt: -0.1098, l_shoulder_pitch: 0.384, l_shoulder_roll: 0.1413, l_elbow: 0.7779, r_shoulder_pitch: 0.7049, r_shoulder_roll: -0.5475, r_elbow: 1.8409, l_hip_yaw: 0.0616,
    l_hip_roll: 0.0711, l_hip_pitch: 0.5943, l_knee: 0.6951, l_ankle_pitch: 0.2125, l_ankle_roll: -0.0218, r_hip_yaw: 0.0605, r_hip_roll: 0.0618, r_hip_pitch: 0.3627, r_knee: 0.6226, r_ankle_pitch: 0.3716,
    r_ankle_roll: -0.0124}
- beat: 3.5
  pose: {head_pan: -0.0769, head_tilt: -0.1168, l_shoulder_pitch: 0.3918, l_shoulder_roll: 0.1421, l_elbow: 0.7823, r_shoulder_pitch: 0.704, r_shoulder_roll: -0.5391, r_elbow: 1.8392, l_hip_yaw: 0.0813,
    l_hip_roll: 0.0674, l_hip_pitch: 0.6043, l_knee: 0.6895, l_ankle_pitch: 0.2078, l_ankle_roll: -0.0206, r_hip_yaw: 0.0801, r_hip_roll: 0.0577, r_hip_pitch: 0.381, r_knee: 0.6198, r_ankle_pitch: 0.3613,
    r_ankle_roll: -0.0107}
- beat: 3.625
  pose: {head_pan: -0.0805, head_tilt: -0.1206, l_shoulder_pitch: 0.3992, l_shoulder_roll: 0.1452, l_elbow: 0.7895, r_shoulder_pitch: 0.7106, r_shoulder_roll: -0.5336, r_elbow: 1.8416, l_hip_yaw: 0.1008,
    l_hip_roll: 0.0632, l_hip_pitch: 0.6155, l_knee: 0.6835, l_ankle_pitch: 0.2023, l_ankle_roll: -0.0192, r_hip_yaw: 0.0994, r_hip_roll: 0.053, r_hip_pitch: 0.4005, r_knee: 0.6167, r_ankle_pitch: 0.3505,
    r_ankle_roll: -0.0088}
- beat: 3.75
  pose: {head_pan: -0.0825, head_tilt: -0.122, l_shoulder_pitch: 0.4062, l_shoulder_roll: 0.1512, l_elbow: 0.7944, r_shoulder_pitch: 0.7253, r_shoulder_roll: -0.5273, r_elbow: 1.8435, l_hip_yaw: 0.1196,
    l_hip_roll: 0.0597, l_hip_pitch: 0.626, l_knee: 0.6789, l_ankle_pitch: 0.1979, l_ankle_roll: -0.0182, r_hip_yaw: 0.118, r_hip_roll: 0.0488, r_hip_pitch: 0.4179, r_knee: 0.6131, r_ankle_pitch: 0.3401,
    r_ankle_roll: -0.0072}
- beat: 3.875
  pose: {head_pan: -0.0834, head_tilt: -0.1239, l_shoulder_pitch: 0.412, l_shoulder_roll: 0.1588, l_elbow: 0.7919, r_shoulder_pitch: 0.7409, r_shoulder_roll: -0.5179, r_elbow: 1.8412, l_hip_yaw: 0.137,
    l_hip_roll: 0.0576, l_hip_pitch: 0.6327, l_knee: 0.6772, l_ankle_pitch: 0.1965, l_ankle_roll: -0.0177, r_hip_yaw: 0.1352, r_hip_roll: 0.0461, r_hip_pitch: 0.4297, r_knee: 0.6097, r_ankle_pitch: 0.3318,
    r_ankle_roll: -0.006}
- beat: 4
  pose: {head_pan: -0.0827, head_tilt: -0.1278, l_shoulder_pitch: 0.4148, l_shoulder_roll: 0.1641, l_elbow: 0.7799, r_shoulder_pitch: 0.7514, r_shoulder_roll: -0.5087, r_elbow: 1.8374, l_hip_yaw: 0.1513,
    l_hip_roll: 0.0565, l_hip_pitch: 0.632, l_knee: 0.679, l_ankle_pitch: 0.1995, l_ankle_roll: -0.0176, r_hip_yaw: 0.1494, r_hip_roll: 0.0443, r_hip_pitch: 0.4323, r_knee: 0.608, r_ankle_pitch: 0.328,
    r_ankle_roll: -0.0052}
- beat: 4.125
  pose: {head_pan: -0.0809, head_tilt: -0.1332, l_shoulder_pitch: 0.4132, l_shoulder_roll: 0.1642, l_elbow: 0.7637, r_shoulder_pitch: 0.755, r_shoulder_roll: -0.5048, r_elbow: 1.8368, l_hip_yaw: 0.1613,
    l_hip_roll: 0.0555, l_hip_pitch: 0.6241, l_knee: 0.6829, l_ankle_pitch: 0.2059, l_ankle_roll: -0.0173, r_hip_yaw: 0.1594, r_hip_roll: 0.0427, r_hip_pitch: 0.4265, r_knee: 0.6087, r_ankle_pitch: 0.3292,
    r_ankle_roll: -0.0044}
- beat: 4.25
  pose: {head_pan: -0.0785, head_tilt: -0.1389, l_shoulder_pitch: 0.4062, l_shoulder_roll: 0.1601, l_elbow: 0.7504, r_shoulder_pitch: 0.7526, r_shoulder_roll: -0.506, r_elbow: 1.8393, l_hip_yaw: 0.1668,
    l_hip_roll: 0.0545, l_hip_pitch: 0.6113, l_knee: 0.6879, l_ankle_pitch: 0.2143, l_ankle_roll: -0.017, r_hip_yaw: 0.165, r_hip_roll: 0.0415, r_hip_pitch: 0.4148, r_knee: 0.6115, r_ankle_pitch: 0.3343,
    r_ankle_roll: -0.0038}
- beat: 4.375
  pose: {head_pan: -0.076, head_tilt: -0.1439, l_shoulder_pitch: 0.396, l_shoulder_roll: 0.1552, l_elbow: 0.7429, r_shoulder_pitch: 0.7466, r_shoulder_roll: -0.5083, r_elbow: 1.8418, l_hip_yaw: 0.1686,
    l_hip_roll: 0.0544, l_hip_pitch: 0.597, l_knee: 0.6932, l_ankle_pitch: 0.223, l_ankle_roll: -0.0168, r_hip_yaw: 0.1669, r_hip_roll: 0.0412, r_hip_pitch: 0.4005, r_knee: 0.6149, r_ankle_pitch: 0.3412,
    r_ankle_roll: -0.0035}
- beat: 4.5
  pose: {head_pan: -0.0736, head_tilt: -0.1473, l_shoulder_pitch: 0.3879, l_shoulder_roll: 0.1509, l_elbow: 0.7389, r_shoulder_pitch: 0.7391, r_shoulder_roll: -0.5094, r_elbow: 1.8426, l_hip_yaw: 0.1665,
    l_hip_roll: 0.0548, l_hip_pitch: 0.5844, l_knee: 0.6978, l_ankle_pitch: 0.2302, l_ankle_roll: -0.0169, r_hip_yaw: 0.165, r_hip_roll: 0.0417, r_hip_pitch: 0.3867, r_knee: 0.6182, r_ankle_pitch: 0.3483,
    r_ankle_roll: -0.0037}
- beat: 4.625
  pose: {head_pan: -0.0712, head_tilt: -0.149, l_shoulder_pitch: 0.3859, l_shoulder_roll: 0.1463, l_elbow: 0.7365, r_shoulder_pitch: 0.7329, r_shoulder_roll: -0.5098, r_elbow: 1.8413, l_hip_yaw: 0.1603,
    l_hip_roll: 0.0547, l_hip_pitch: 0.5753, l_knee: 0.7001, l_ankle_pitch: 0.2342, l_ankle_roll: -0.0167, r_hip_yaw: 0.1589, r_hip_roll: 0.0419, r_hip_pitch: 0.3761, r_knee: 0.6215, r_ankle_pitch: 0.3546,
    r_ankle_roll: -0.0039}
- beat: 4.75
  pose: {head_pan: -0.0691, head_tilt: -0.149, l_shoulder_pitch: 0.3886, l_shoulder_roll: 0.1409, l_elbow: 0.7365, r_shoulder_pitch: 0.7315, r_shoulder_roll: -0.5111, r_elbow: 1.8388, l_hip_yaw: 0.1517,
    l_hip_roll: 0.0531, l_hip_pitch: 0.5704, l_knee: 0.6996, l_ankle_pitch: 0.2344, l_ankle_roll: -0.016, r_hip_yaw: 0.1504, r_hip_roll: 0.0408, r_hip_pitch: 0.3703, r_knee: 0.6247, r_ankle_pitch: 0.3595,
    r_ankle_roll: -0.0036}
- beat: 4.875
  pose: {head_pan: -0.0678, head_tilt: -0.1471, l_shoulder_pitch: 0.3917, l_shoulder_roll: 0.1369, l_elbow: 0.7417, r_shoulder_pitch: 0.7373, r_shoulder_roll: -0.5135, r_elbow: 1.8382, l_hip_yaw: 0.1427,
    l_hip_roll: 0.0509, l_hip_pitch: 0.57, l_knee: 0.6969, l_ankle_pitch: 0.2316, l_ankle_roll: -0.0151, r_hip_yaw: 0.1414, r_hip_roll: 0.0391, r_hip_pitch: 0.3694, r_knee: 0.6271, r_ankle_pitch: 0.3623,
    r_ankle_roll: -0.0032}
- beat: 5
  pose: {head_pan: -0.0673, head_tilt: -0.1435, l_shoulder_pitch: 0.3936, l_shoulder_roll: 0.1366, l_elbow: 0.75, r_shoulder_pitch: 0.7471, r_shoulder_roll: -0.5162, r_elbow: 1.841, l_hip_yaw: 0.1342, l_hip_roll: 0.0495,
    l_hip_pitch: 0.5719, l_knee: 0.694, l_ankle_pitch: 0.228, l_ankle_roll: -0.0146, r_hip_yaw: 0.133, r_hip_roll: 0.0382, r_hip_pitch: 0.3705, r_knee: 0.6285, r_ankle_pitch: 0.3638, r_ankle_roll: -0.0031}
- beat: 5.125
  pose: {head_pan: -0.0677, head_tilt: -0.1398, l_shoulder_pitch: 0.3969, l_shoulder_roll: 0.1395, l_elbow: 0.756, r_shoulder_pitch: 0.7541, r_shoulder_roll: -0.5182, r_elbow: 1.8444, l_hip_yaw: 0.1257,
    l_hip_roll: 0.0496, l_hip_pitch: 0.574, l_knee: 0.6922, l_ankle_pitch: 0.2249, l_ankle_roll: -0.0146, r_hip_yaw: 0.1245, r_hip_roll: 0.0386, r_hip_pitch: 0.3709, r_knee: 0.6293, r_ankle_pitch: 0.365,
    r_ankle_roll: -0.0035}
- beat: 5.25
  pose: {head_pan: -0.0683, head_tilt: -0.1374, l_shoulder_pitch: 0.4011, l_shoulder_roll: 0.1417, l_elbow: 0.7576, r_shoulder_pitch: 0.7535, r_shoulder_roll: -0.5191, r_elbow: 1.8439, l_hip_yaw: 0.117,
    l_hip_roll: 0.0503, l_hip_pitch: 0.5741, l_knee: 0.6916, l_ankle_pitch: 0.2234, l_ankle_roll: -0.0149, r_hip_yaw: 0.1158, r_hip_roll: 0.0396, r_hip_pitch: 0.3687, r_knee: 0.6302, r_ankle_pitch: 0.3673,
    r_ankle_roll: -0.0042}
- beat: 5.375
  pose: {head_pan: -0.0684, head_tilt: -0.137, l_shoulder_pitch: 0.401, l_shoulder_roll: 0.1418, l_elbow: 0.7578, r_shoulder_pitch: 0.7455, r_shoulder_roll: -0.5192, r_elbow: 1.84, l_hip_yaw: 0.1091, l_hip_roll: 0.0505,
    l_hip_pitch: 0.5708, l_knee: 0.6923, l_ankle_pitch: 0.224, l_ankle_roll: -0.0149, r_hip_yaw: 0.1081, r_hip_roll: 0.0401, r_hip_pitch: 0.3632, r_knee: 0.6318, r_ankle_pitch: 0.3711, r_ankle_roll: -0.0045}
- beat: 5.5
  pose: {head_pan: -0.0679, head_tilt: -0.1368, l_shoulder_pitch: 0.3946, l_shoulder_roll: 0.1415, l_elbow: 0.7606, r_shoulder_pitch: 0.737, r_shoulder_roll: -0.5192, r_elbow: 1.8377, l_hip_yaw: 0.1031,
    l_hip_roll: 0.0496, l_hip_pitch: 0.5649, l_knee: 0.6935, l_ankle_pitch: 0.2262, l_ankle_roll: -0.0146, r_hip_yaw: 0.1021, r_hip_roll: 0.0395, r_hip_pitch: 0.3558, r_knee: 0.6343, r_ankle_pitch: 0.3759,
    r_ankle_roll: -0.0044}
- beat: 5.625
  pose: {head_pan: -0.0663, head_tilt: -0.1359, l_shoulder_pitch: 0.3844, l_shoulder_roll: 0.1421, l_elbow: 0.7634, r_shoulder_pitch: 0.73, r_shoulder_roll: -0.5162, r_elbow: 1.8371, l_hip_yaw: 0.0985,
    l_hip_roll: 0.049, l_hip_pitch: 0.5576, l_knee: 0.6957, l_ankle_pitch: 0.2297, l_ankle_roll: -0.0145, r_hip_yaw: 0.0976, r_hip_roll: 0.039, r_hip_pitch: 0.3471, r_knee: 0.6365, r_ankle_pitch: 0.381,
    r_ankle_roll: -0.0045}
- beat: 5.75
  pose: {head_pan: -0.0626, head_tilt: -0.1335, l_shoulder_pitch: 0.3755, l_shoulder_roll: 0.1436, l_elbow: 0.7627, r_shoulder_pitch: 0.72, r_shoulder_roll: -0.5092, r_elbow: 1.8351, l_hip_yaw: 0.0931,
    l_hip_roll: 0.0505, l_hip_pitch: 0.5514, l_knee: 0.6993, l_ankle_pitch: 0.2336, l_ankle_roll: -0.0151, r_hip_yaw: 0.0922, r_hip_roll: 0.0407, r_hip_pitch: 0.3378, r_knee: 0.6376, r_ankle_pitch: 0.3855,
    r_ankle_roll: -0.0053}
- beat: 5.875
  pose: {head_pan: -0.0535, head_tilt: -0.1286, l_shoulder_pitch: 0.3686, l_shoulder_roll: 0.1455, l_elbow: 0.7606, r_shoulder_pitch: 0.7075, r_shoulder_roll: -0.5015, r_elbow: 1.8343, l_hip_yaw: 0.085,
    l_hip_roll: 0.0538, l_hip_pitch: 0.547, l_knee: 0.7034, l_ankle_pitch: 0.2369, l_ankle_roll: -0.0164, r_hip_yaw: 0.0842, r_hip_roll: 0.0441, r_hip_pitch: 0.3285, r_knee: 0.6377, r_ankle_pitch: 0.3897,
    r_ankle_roll: -0.0068}
- beat: 6
  pose: {head_pan: -0.0393, head_tilt: -0.1231, l_shoulder_pitch: 0.3634, l_shoulder_roll: 0.147, l_elbow: 0.7601, r_shoulder_pitch: 0.6999, r_shoulder_roll: -0.4978, r_elbow: 1.8374, l_hip_yaw: 0.0751,
    l_hip_roll: 0.0564, l_hip_pitch: 0.5444, l_knee: 0.7062, l_ankle_pitch: 0.2386, l_ankle_roll: -0.0175, r_hip_yaw: 0.0744, r_hip_roll: 0.047, r_hip_pitch: 0.321, r_knee: 0.6379, r_ankle_pitch: 0.3936,
    r_ankle_roll: -0.0081}
- beat: 6.125
  pose: {head_pan: -0.0218, head_tilt: -0.1223, l_shoulder_pitch: 0.3617, l_shoulder_roll: 0.1482, l_elbow: 0.7587, r_shoulder_pitch: 0.6994, r_shoulder_roll: -0.4974, r_elbow: 1.8415, l_hip_yaw: 0.0648,
    l_hip_roll: 0.0586, l_hip_pitch: 0.5442, l_knee: 0.7075, l_ankle_pitch: 0.2382, l_ankle_roll: -0.0183, r_hip_yaw: 0.0641, r_hip_roll: 0.0494, r_hip_pitch: 0.3165, r_knee: 0.638, r_ankle_pitch: 0.3964,
    r_ankle_roll: -0.0091}
- beat: 6.25
  pose: {head_pan: -0.0046, head_tilt: -0.1283, l_shoulder_pitch: 0.3628, l_shoulder_roll: 0.1501, l_elbow: 0.7551, r_shoulder_pitch: 0.6999, r_shoulder_roll: -0.4974, r_elbow: 1.8424, l_hip_yaw: 0.0551,
    l_hip_roll: 0.0615, l_hip_pitch: 0.5463, l_knee: 0.7083, l_ankle_pitch: 0.2368, l_ankle_roll: -0.0195, r_hip_yaw: 0.0545, r_hip_roll: 0.0524, r_hip_pitch: 0.3144, r_knee: 0.6373, r_ankle_pitch: 0.3977,
    r_ankle_roll: -0.0104}
- beat: 6.375
  pose: {head_pan: 0.0093, head_tilt: -0.1395, l_shoulder_pitch: 0.3642, l_shoulder_roll: 0.1532, l_elbow: 0.7524, r_shoulder_pitch: 0.698, r_shoulder_roll: -0.4972, r_elbow: 1.8408, l_hip_yaw: 0.0468,
    l_hip_roll: 0.0652, l_hip_pitch: 0.5502, l_knee: 0.7091, l_ankle_pitch: 0.2349, l_ankle_roll: -0.0209, r_hip_yaw: 0.0462, r_hip_roll: 0.0563, r_hip_pitch: 0.3139, r_knee: 0.6357, r_ankle_pitch: 0.3977,
    r_ankle_roll: -0.0119}
- beat: 6.5
  pose: {head_pan: 0.0181, head_tilt: -0.1519, l_shoulder_pitch: 0.3645, l_shoulder_roll: 0.1573, l_elbow: 0.753, r_shoulder_pitch: 0.695, r_shoulder_roll: -0.4975, r_elbow: 1.8396, l_hip_yaw: 0.0402, l_hip_roll: 0.069,
    l_hip_pitch: 0.5547, l_knee: 0.7096, l_ankle_pitch: 0.2328, l_ankle_roll: -0.0223, r_hip_yaw: 0.0395, r_hip_roll: 0.0601, r_hip_pitch: 0.3148, r_knee: 0.6339, r_ankle_pitch: 0.3969, r_ankle_roll: -0.0134}
- beat: 6.625
  pose: {head_pan: 0.0218, head_tilt: -0.1614, l_shoulder_pitch: 0.3643, l_shoulder_roll: 0.161, l_elbow: 0.7558, r_shoulder_pitch: 0.693, r_shoulder_roll: -0.4986, r_elbow: 1.8396, l_hip_yaw: 0.0353, l_hip_roll: 0.0718,
    l_hip_pitch: 0.5591, l_knee: 0.7094, l_ankle_pitch: 0.2305, l_ankle_roll: -0.0234, r_hip_yaw: 0.0346, r_hip_roll: 0.0629, r_hip_pitch: 0.3166, r_knee: 0.6324, r_ankle_pitch: 0.3959, r_ankle_roll: -0.0145}
- beat: 6.75
  pose: {head_pan: 0.0222, head_tilt: -0.1658, l_shoulder_pitch: 0.3648, l_shoulder_roll: 0.1631, l_elbow: 0.7592, r_shoulder_pitch: 0.6922, r_shoulder_roll: -0.4997, r_elbow: 1.8399, l_hip_yaw: 0.0318,
    l_hip_roll: 0.0733, l_hip_pitch: 0.5629, l_knee: 0.7084, l_ankle_pitch: 0.2281, l_ankle_roll: -0.024, r_hip_yaw: 0.0311, r_hip_roll: 0.0644, r_hip_pitch: 0.3192, r_knee: 0.6315, r_ankle_pitch: 0.3949,
    r_ankle_roll: -0.0151}
- beat: 6.875
  pose: {head_pan: 0.0213, head_tilt: -0.1656, l_shoulder_pitch: 0.366, l_shoulder_roll: 0.1631, l_elbow: 0.7629, r_shoulder_pitch: 0.6914, r_shoulder_roll: -0.5004, r_elbow: 1.8396, l_hip_yaw: 0.0294,
    l_hip_roll: 0.0737, l_hip_pitch: 0.5662, l_knee: 0.7068, l_ankle_pitch: 0.2256, l_ankle_roll: -0.0241, r_hip_yaw: 0.0287, r_hip_roll: 0.0648, r_hip_pitch: 0.3221, r_knee: 0.6311, r_ankle_pitch: 0.394,
    r_ankle_roll: -0.0152}
- beat: 7
  pose: {head_pan: 0.0201, head_tilt: -0.1624, l_shoulder_pitch: 0.3676, l_shoulder_roll: 0.1612, l_elbow: 0.7669, r_shoulder_pitch: 0.6906, r_shoulder_roll: -0.5005, r_elbow: 1.8393, l_hip_yaw: 0.0281,
    l_hip_roll: 0.0733, l_hip_pitch: 0.5689, l_knee: 0.7048, l_ankle_pitch: 0.2233, l_ankle_roll: -0.024, r_hip_yaw: 0.0273, r_hip_roll: 0.0644, r_hip_pitch: 0.3253, r_knee: 0.6311, r_ankle_pitch: 0.3931,
    r_ankle_roll: -0.0151}
- beat: 7.125
  pose: {head_pan: 0.0191, head_tilt: -0.1586, l_shoulder_pitch: 0.3696, l_shoulder_roll: 0.1585, l_elbow: 0.77, r_shoulder_pitch: 0.6904, r_shoulder_roll: -0.5005, r_elbow: 1.8392, l_hip_yaw: 0.0275, l_hip_roll: 0.0725,
    l_hip_pitch: 0.5711, l_knee: 0.7029, l_ankle_pitch: 0.2212, l_ankle_roll: -0.0236, r_hip_yaw: 0.0268, r_hip_roll: 0.0637, r_hip_pitch: 0.3283, r_knee: 0.6312, r_ankle_pitch: 0.3922, r_ankle_roll: -0.0148}
- beat: 7.25
  pose: {head_pan: 0.0183, head_tilt: -0.1554, l_shoulder_pitch: 0.3719, l_shoulder_roll: 0.1557, l_elbow: 0.7716, r_shoulder_pitch: 0.691, r_shoulder_roll: -0.5009, r_elbow: 1.8394, l_hip_yaw: 0.0276,
    l_hip_roll: 0.0716, l_hip_pitch: 0.5728, l_knee: 0.7012, l_ankle_pitch: 0.2195, l_ankle_roll: -0.0233, r_hip_yaw: 0.0268, r_hip_roll: 0.0628, r_hip_pitch: 0.331, r_knee: 0.6314, r_ankle_pitch: 0.3914,
    r_ankle_roll: -0.0144}
- beat: 7.375
  pose: {head_pan: 0.018, head_tilt: -0.1534, l_shoulder_pitch: 0.3742, l_shoulder_roll: 0.1536, l_elbow: 0.7724, r_shoulder_pitch: 0.6921, r_shoulder_roll: -0.5017, r_elbow: 1.8394, l_hip_yaw: 0.0279,
    l_hip_roll: 0.0707, l_hip_pitch: 0.5739, l_knee: 0.6997, l_ankle_pitch: 0.2181, l_ankle_roll: -0.0229, r_hip_yaw: 0.0271, r_hip_roll: 0.0619, r_hip_pitch: 0.3331, r_knee: 0.6317, r_ankle_pitch: 0.3909,
    r_ankle_roll: -0.0141}
- beat: 7.5
  pose: {head_pan: 0.0183, head_tilt: -0.1529, l_shoulder_pitch: 0.3757, l_shoulder_roll: 0.1524, l_elbow: 0.7733, r_shoulder_pitch: 0.6934, r_shoulder_roll: -0.5027, r_elbow: 1.8393, l_hip_yaw: 0.0282,
    l_hip_roll: 0.0698, l_hip_pitch: 0.5744, l_knee: 0.6988, l_ankle_pitch: 0.2174, l_ankle_roll: -0.0226, r_hip_yaw: 0.0274, r_hip_roll: 0.061, r_hip_pitch: 0.3344, r_knee: 0.632, r_ankle_pitch: 0.3906,
    r_ankle_roll: -0.0138}
- beat: 7.625
  pose: {head_pan: 0.019, head_tilt: -0.1532, l_shoulder_pitch: 0.3763, l_shoulder_roll: 0.1516, l_elbow: 0.7739, r_shoulder_pitch: 0.6941, r_shoulder_roll: -0.5037, r_elbow: 1.8392, l_hip_yaw: 0.0286,
    l_hip_roll: 0.0691, l_hip_pitch: 0.5744, l_knee: 0.6982, l_ankle_pitch: 0.2171, l_ankle_roll: -0.0223, r_hip_yaw: 0.0278, r_hip_roll: 0.0604, r_hip_pitch: 0.3349, r_knee: 0.6323, r_ankle_pitch: 0.3906,
    r_ankle_roll: -0.0135}
- beat: 7.75
  pose: {head_pan: 0.0198, head_tilt: -0.1537, l_shoulder_pitch: 0.3761, l_shoulder_roll: 0.1512, l_elbow: 0.7738, r_shoulder_pitch: 0.694, r_shoulder_roll: -0.5046, r_elbow: 1.8395, l_hip_yaw: 0.0287,
    l_hip_roll: 0.0688, l_hip_pitch: 0.5739, l_knee: 0.6982, l_ankle_pitch: 0.2172, l_ankle_roll: -0.0222, r_hip_yaw: 0.0278, r_hip_roll: 0.0601, r_hip_pitch: 0.3347, r_knee: 0.6325, r_ankle_pitch: 0.3908,
    r_ankle_roll: -0.0134}
- beat: 7.875
  pose: {head_pan: 0.0205, head_tilt: -0.1534, l_shoulder_pitch: 0.3756, l_shoulder_roll: 0.1508, l_elbow: 0.7733, r_shoulder_pitch: 0.694, r_shoulder_roll: -0.5055, r_elbow: 1.8403, l_hip_yaw: 0.0285,
    l_hip_roll: 0.0689, l_hip_pitch: 0.5736, l_knee: 0.6985, l_ankle_pitch: 0.2175, l_ankle_roll: -0.0222, r_hip_yaw: 0.0277, r_hip_roll: 0.0602, r_hip_pitch: 0.3342, r_knee: 0.6325, r_ankle_pitch: 0.3909,
    r_ankle_roll: -0.0134}
- beat: 8
  pose: {head_pan: 0.0205, head_tilt: -0.1519, l_shoulder_pitch: 0.3753, l_shoulder_roll: 0.1504, l_elbow: 0.7725, r_shoulder_pitch: 0.6948, r_shoulder_roll: -0.5066, r_elbow: 1.8413, l_hip_yaw: 0.028,
    l_hip_roll: 0.0697, l_hip_pitch: 0.5738, l_knee: 0.699, l_ankle_pitch: 0.2177, l_ankle_roll: -0.0224, r_hip_yaw: 0.0272, r_hip_roll: 0.0609, r_hip_pitch: 0.3337, r_knee: 0.6321, r_ankle_pitch: 0.3909,
    r_ankle_roll: -0.0136}
- beat: 8.125
  pose: {head_pan: 0.0192, head_tilt: -0.1494, l_shoulder_pitch: 0.3754, l_shoulder_roll: 0.15, l_elbow: 0.772, r_shoulder_pitch: 0.6959, r_shoulder_roll: -0.5079, r_elbow: 1.842, l_hip_yaw: 0.0269, l_hip_roll: 0.0711,
    l_hip_pitch: 0.5746, l_knee: 0.6998, l_ankle_pitch: 0.2178, l_ankle_roll: -0.0229, r_hip_yaw: 0.0261, r_hip_roll: 0.0623, r_hip_pitch: 0.3333, r_knee: 0.6314, r_ankle_pitch: 0.3907, r_ankle_roll: -0.0141}
- beat: 8.25
  pose: {head_pan: 0.0152, head_tilt: -0.1459, l_shoulder_pitch: 0.3764, l_shoulder_roll: 0.1493, l_elbow: 0.7719, r_shoulder_pitch: 0.6971, r_shoulder_roll: -0.5093, r_elbow: 1.8418, l_hip_yaw: 0.0251,
    l_hip_roll: 0.0732, l_hip_pitch: 0.5759, l_knee: 0.7009, l_ankle_pitch: 0.2179, l_ankle_roll: -0.0236, r_hip_yaw: 0.0242, r_hip_roll: 0.0644, r_hip_pitch: 0.3327, r_knee: 0.6303, r_ankle_pitch: 0.3904,
    r_ankle_roll: -0.0148}
- beat: 8.375
  pose: {head_pan: 0.0075, head_tilt: -0.1415, l_shoulder_pitch: 0.3776, l_shoulder_roll: 0.1484, l_elbow: 0.7717, r_shoulder_pitch: 0.6987, r_shoulder_roll: -0.5102, r_elbow: 1.8405, l_hip_yaw: 0.0229,
    l_hip_roll: 0.0754, l_hip_pitch: 0.577, l_knee: 0.7023, l_ankle_pitch: 0.2181, l_ankle_roll: -0.0243, r_hip_yaw: 0.0221, r_hip_roll: 0.0666, r_hip_pitch: 0.3317, r_knee: 0.6292, r_ankle_pitch: 0.3903,
    r_ankle_roll: -0.0155}
- beat: 8.5
  pose: {head_pan: -0.0042, head_tilt: -0.1364, l_shoulder_pitch: 0.3781, l_shoulder_roll: 0.1473, l_elbow: 0.77, r_shoulder_pitch: 0.7016, r_shoulder_roll: -0.5097, r_elbow: 1.8385, l_hip_yaw: 0.0215,
    l_hip_roll: 0.0766, l_hip_pitch: 0.5769, l_knee: 0.7034, l_ankle_pitch: 0.2186, l_ankle_roll: -0.0247, r_hip_yaw: 0.0207, r_hip_roll: 0.0678, r_hip_pitch: 0.3303, r_knee: 0.6287, r_ankle_pitch: 0.3906,
    r_ankle_roll: -0.0158}
- beat: 8.625
  pose: {head_pan: -0.018, head_tilt: -0.1312, l_shoulder_pitch: 0.378, l_shoulder_roll: 0.1462, l_elbow: 0.7672, r_shoulder_pitch: 0.7052, r_shoulder_roll: -0.5082, r_elbow: 1.8376, l_hip_yaw: 0.0213,
    l_hip_roll: 0.0761, l_hip_pitch: 0.5758, l_knee: 0.7035, l_ankle_pitch: 0.2191, l_ankle_roll: -0.0245, r_hip_yaw: 0.0204, r_hip_roll: 0.0672, r_hip_pitch: 0.3293, r_knee: 0.6292, r_ankle_pitch: 0.3912,
    r_ankle_roll: -0.0156}
- beat: 8.75
  pose: {head_pan: -0.0324, head_tilt: -0.1274, l_shoulder_pitch: 0.3777, l_shoulder_roll: 0.1451, l_elbow: 0.7649, r_shoulder_pitch: 0.7078, r_shoulder_roll: -0.5059, r_elbow: 1.8382, l_hip_yaw: 0.0224,
    l_hip_roll: 0.0734, l_hip_pitch: 0.5741, l_knee: 0.7022, l_ankle_pitch: 0.219, l_ankle_roll: -0.0236, r_hip_yaw: 0.0216, r_hip_roll: 0.0646, r_hip_pitch: 0.3294, r_knee: 0.6306, r_ankle_pitch: 0.392,
    r_ankle_roll: -0.0147}
- beat: 8.875
  pose: {head_pan: -0.0469, head_tilt: -0.1266, l_shoulder_pitch: 0.3773, l_shoulder_roll: 0.1441, l_elbow: 0.7637, r_shoulder_pitch: 0.7091, r_shoulder_roll: -0.5034, r_elbow: 1.8393, l_hip_yaw: 0.0248,
    l_hip_roll: 0.069, l_hip_pitch: 0.5722, l_knee: 0.6995, l_ankle_pitch: 0.2182, l_ankle_roll: -0.022, r_hip_yaw: 0.024, r_hip_roll: 0.0603, r_hip_pitch: 0.3311, r_knee: 0.6329, r_ankle_pitch: 0.3926,
    r_ankle_roll: -0.0132}
- beat: 9
  pose: {head_pan: -0.0598, head_tilt: -0.1299, l_shoulder_pitch: 0.377, l_shoulder_roll: 0.1425, l_elbow: 0.7634, r_shoulder_pitch: 0.7099, r_shoulder_roll: -0.5012, r_elbow: 1.84, l_hip_yaw: 0.0279, l_hip_roll: 0.063,
    l_hip_pitch: 0.5703, l_knee: 0.6953, l_ankle_pitch: 0.2165, l_ankle_roll: -0.0199, r_hip_yaw: 0.0271, r_hip_roll: 0.0544, r_hip_pitch: 0.3342, r_knee: 0.636, r_ankle_pitch: 0.3933, r_ankle_roll: -0.0112}
- beat: 9.125
  pose: {head_pan: -0.0681, head_tilt: -0.1365, l_shoulder_pitch: 0.3779, l_shoulder_roll: 0.1398, l_elbow: 0.7635, r_shoulder_pitch: 0.7101, r_shoulder_roll: -0.5005, r_elbow: 1.8403, l_hip_yaw: 0.031,
    l_hip_roll: 0.0556, l_hip_pitch: 0.5686, l_knee: 0.6898, l_ankle_pitch: 0.2139, l_ankle_roll: -0.0172, r_hip_yaw: 0.0302, r_hip_roll: 0.0471, r_hip_pitch: 0.3386, r_knee: 0.6398, r_ankle_pitch: 0.3939,
    r_ankle_roll: -0.0087}
- beat: 9.25
  pose: {head_pan: -0.0699, head_tilt: -0.1435, l_shoulder_pitch: 0.3811, l_shoulder_roll: 0.136, l_elbow: 0.7635, r_shoulder_pitch: 0.7095, r_shoulder_roll: -0.502, r_elbow: 1.8406, l_hip_yaw: 0.0333,
    l_hip_roll: 0.0477, l_hip_pitch: 0.5675, l_knee: 0.6835, l_ankle_pitch: 0.2105, l_ankle_roll: -0.0144, r_hip_yaw: 0.0325, r_hip_roll: 0.0393, r_hip_pitch: 0.3438, r_knee: 0.644, r_ankle_pitch: 0.3946,
    r_ankle_roll: -0.0059}
- beat: 9.375
  pose: {head_pan: -0.066, head_tilt: -0.1476, l_shoulder_pitch: 0.387, l_shoulder_roll: 0.1318, l_elbow: 0.7638, r_shoulder_pitch: 0.708, r_shoulder_roll: -0.5058, r_elbow: 1.841, l_hip_yaw: 0.0346, l_hip_roll: 0.0406,
    l_hip_pitch: 0.5673, l_knee: 0.6774, l_ankle_pitch: 0.2068, l_ankle_roll: -0.0118, r_hip_yaw: 0.0337, r_hip_roll: 0.0322, r_hip_pitch: 0.3493, r_knee: 0.6479, r_ankle_pitch: 0.3951, r_ankle_roll: -0.0034}
- beat: 9.5
  pose: {head_pan: -0.0602, head_tilt: -0.1483, l_shoulder_pitch: 0.3942, l_shoulder_roll: 0.1283, l_elbow: 0.7644, r_shoulder_pitch: 0.7062, r_shoulder_roll: -0.5109, r_elbow: 1.8411, l_hip_yaw: 0.0355,
    l_hip_roll: 0.035, l_hip_pitch: 0.5675, l_knee: 0.6725, l_ankle_pitch: 0.2035, l_ankle_roll: -0.0098, r_hip_yaw: 0.0346, r_hip_roll: 0.0267, r_hip_pitch: 0.3541, r_knee: 0.6508, r_ankle_pitch: 0.3953,
    r_ankle_roll: -0.0015}
- beat: 9.625
  pose: {head_pan: -0.0552, head_tilt: -0.1471, l_shoulder_pitch: 0.4016, l_shoulder_roll: 0.1258, l_elbow: 0.7641, r_shoulder_pitch: 0.7057, r_shoulder_roll: -0.5163, r_elbow: 1.8406, l_hip_yaw: 0.0369,
    l_hip_roll: 0.0315, l_hip_pitch: 0.5674, l_knee: 0.6697, l_ankle_pitch: 0.2018, l_ankle_roll: -0.0085, r_hip_yaw: 0.036, r_hip_roll: 0.0232, r_hip_pitch: 0.357, r_knee: 0.6527, r_ankle_pitch: 0.3953,
    r_ankle_roll: -0.0002}
- beat: 9.75
  pose: {head_pan: -0.0521, head_tilt: -0.1462, l_shoulder_pitch: 0.4077, l_shoulder_roll: 0.1237, l_elbow: 0.7632, r_shoulder_pitch: 0.7067, r_shoulder_roll: -0.5209, r_elbow: 1.8399, l_hip_yaw: 0.0396,
    l_hip_roll: 0.0291, l_hip_pitch: 0.5664, l_knee: 0.6684, l_ankle_pitch: 0.2016, l_ankle_roll: -0.0075, r_hip_yaw: 0.0388, r_hip_roll: 0.0208, r_hip_pitch: 0.3582, r_knee: 0.6538, r_ankle_pitch: 0.3952,
    r_ankle_roll: 0.0008}
- beat: 9.875
  pose: {head_pan: -0.0508, head_tilt: -0.1464, l_shoulder_pitch: 0.4113, l_shoulder_roll: 0.1222, l_elbow: 0.7635, r_shoulder_pitch: 0.7089, r_shoulder_roll: -0.5235, r_elbow: 1.8395, l_hip_yaw: 0.0447,
    l_hip_roll: 0.027, l_hip_pitch: 0.5641, l_knee: 0.6684, l_ankle_pitch: 0.203, l_ankle_roll: -0.0067, r_hip_yaw: 0.0439, r_hip_roll: 0.0186, r_hip_pitch: 0.3582, r_knee: 0.6546, r_ankle_pitch: 0.395,
    r_ankle_roll: 0.0017}
- beat: 10
  pose: {head_pan: -0.0502, head_tilt: -0.147, l_shoulder_pitch: 0.4128, l_shoulder_roll: 0.1215, l_elbow: 0.7648, r_shoulder_pitch: 0.7111, r_shoulder_roll: -0.5239, r_elbow: 1.8399, l_hip_yaw: 0.0522,
    l_hip_roll: 0.0247, l_hip_pitch: 0.561, l_knee: 0.6688, l_ankle_pitch: 0.2052, l_ankle_roll: -0.0059, r_hip_yaw: 0.0514, r_hip_roll: 0.0162, r_hip_pitch: 0.3581, r_knee: 0.6553, r_ankle_pitch: 0.3946,
    r_ankle_roll: 0.0026}
- beat: 10.125
  pose: {head_pan: -0.05, head_tilt: -0.1474, l_shoulder_pitch: 0.4131, l_shoulder_roll: 0.1218, l_elbow: 0.7658, r_shoulder_pitch: 0.7121, r_shoulder_roll: -0.5222, r_elbow: 1.8407, l_hip_yaw: 0.0625,
    l_hip_roll: 0.0219, l_hip_pitch: 0.5573, l_knee: 0.6692, l_ankle_pitch: 0.2079, l_ankle_roll: -0.0049, r_hip_yaw: 0.0617, r_hip_roll: 0.0132, r_hip_pitch: 0.3583, r_knee: 0.6561, r_ankle_pitch: 0.3938,
    r_ankle_roll: 0.0038}
- beat: 10.25
  pose: {head_pan: -0.0497, head_tilt: -0.1474, l_shoulder_pitch: 0.4131, l_shoulder_roll: 0.1222, l_elbow: 0.7656, r_shoulder_pitch: 0.7122, r_shoulder_roll: -0.5202, r_elbow: 1.8416, l_hip_yaw: 0.0748,
    l_hip_roll: 0.0186, l_hip_pitch: 0.5533, l_knee: 0.6695, l_ankle_pitch: 0.211, l_ankle_roll: -0.0038, r_hip_yaw: 0.0739, r_hip_roll: 0.0097, r_hip_pitch: 0.359, r_knee: 0.6569, r_ankle_pitch: 0.3927,
    r_ankle_roll: 0.0052}
- beat: 10.375
  pose: {head_pan: -0.0494, head_tilt: -0.1472, l_shoulder_pitch: 0.4133, l_shoulder_roll: 0.1224, l_elbow: 0.765, r_shoulder_pitch: 0.7124, r_shoulder_roll: -0.5192, r_elbow: 1.8425, l_hip_yaw: 0.0884,
    l_hip_roll: 0.0153, l_hip_pitch: 0.5495, l_knee: 0.6697, l_ankle_pitch: 0.2142, l_ankle_roll: -0.0026, r_hip_yaw: 0.0875, r_hip_roll: 0.006, r_hip_pitch: 0.3604, r_knee: 0.6576, r_ankle_pitch: 0.3911,
    r_ankle_roll: 0.0068}
- beat: 10.5
  pose: {head_pan: -0.0491, head_tilt: -0.1467, l_shoulder_pitch: 0.4141, l_shoulder_roll: 0.1223, l_elbow: 0.7649, r_shoulder_pitch: 0.7132, r_shoulder_roll: -0.5196, r_elbow: 1.8433, l_hip_yaw: 0.102,
    l_hip_roll: 0.0126, l_hip_pitch: 0.5466, l_knee: 0.67, l_ankle_pitch: 0.217, l_ankle_roll: -0.0016, r_hip_yaw: 0.1011, r_hip_roll: 0.0028, r_hip_pitch: 0.3623, r_knee: 0.6578, r_ankle_pitch: 0.389,
    r_ankle_roll: 0.0082}
- beat: 10.625
  pose: {head_pan: -0.0491, head_tilt: -0.1456, l_shoulder_pitch: 0.4168, l_shoulder_roll: 0.1212, l_elbow: 0.7658, r_shoulder_pitch: 0.7145, r_shoulder_roll: -0.5226, r_elbow: 1.8449, l_hip_yaw: 0.1133,
    l_hip_roll: 0.011, l_hip_pitch: 0.5454, l_knee: 0.6703, l_ankle_pitch: 0.219, l_ankle_roll: -0.001, r_hip_yaw: 0.1124, r_hip_roll: 0.0008, r_hip_pitch: 0.3648, r_knee: 0.6573, r_ankle_pitch: 0.3866,
    r_ankle_roll: 0.0092}
- beat: 10.75
  pose: {head_pan: -0.0495, head_tilt: -0.1438, l_shoulder_pitch: 0.4216, l_shoulder_roll: 0.1188, l_elbow: 0.7674, r_shoulder_pitch: 0.7165, r_shoulder_roll: -0.529, r_elbow: 1.848, l_hip_yaw: 0.1206,
    l_hip_roll: 0.0106, l_hip_pitch: 0.5459, l_knee: 0.6706, l_ankle_pitch: 0.2199, l_ankle_roll: -0.0008, r_hip_yaw: 0.1196, r_hip_roll: 0.0001, r_hip_pitch: 0.3672, r_knee: 0.6563, r_ankle_pitch: 0.3843,
    r_ankle_roll: 0.0097}
- beat: 10.875
  pose: {head_pan: -0.0502, head_tilt: -0.1426, l_shoulder_pitch: 0.4263, l_shoulder_roll: 0.1159, l_elbow: 0.7699, r_shoulder_pitch: 0.7196, r_shoulder_roll: -0.5377, r_elbow: 1.8516, l_hip_yaw: 0.1229,
    l_hip_roll: 0.0114, l_hip_pitch: 0.5466, l_knee: 0.6714, l_ankle_pitch: 0.2205, l_ankle_roll: -0.0009, r_hip_yaw: 0.1219, r_hip_roll: 0.0009, r_hip_pitch: 0.3677, r_knee: 0.6553, r_ankle_pitch: 0.3831,
    r_ankle_roll: 0.0097}
- beat: 11
  pose: {head_pan: -0.0507, head_tilt: -0.1428, l_shoulder_pitch: 0.4271, l_shoulder_roll: 0.1143, l_elbow: 0.7729, r_shoulder_pitch: 0.7221, r_shoulder_roll: -0.5438, r_elbow: 1.8526, l_hip_yaw: 0.1215,
    l_hip_roll: 0.0136, l_hip_pitch: 0.5457, l_knee: 0.6736, l_ankle_pitch: 0.222, l_ankle_roll: -0.0016, r_hip_yaw: 0.1205, r_hip_roll: 0.0031, r_hip_pitch: 0.3647, r_knee: 0.6543, r_ankle_pitch: 0.3837,
    r_ankle_roll: 0.009}
- beat: 11.125
  pose: {head_pan: -0.0507, head_tilt: -0.1439, l_shoulder_pitch: 0.4234, l_shoulder_roll: 0.115, l_elbow: 0.7744, r_shoulder_pitch: 0.7209, r_shoulder_roll: -0.5429, r_elbow: 1.8498, l_hip_yaw: 0.1177,
    l_hip_roll: 0.018, l_hip_pitch: 0.5434, l_knee: 0.6779, l_ankle_pitch: 0.2251, l_ankle_roll: -0.0031, r_hip_yaw: 0.1168, r_hip_roll: 0.0076, r_hip_pitch: 0.3581, r_knee: 0.653, r_ankle_pitch: 0.3854,
    r_ankle_roll: 0.0074}
- beat: 11.25
  pose: {head_pan: -0.0502, head_tilt: -0.1445, l_shoulder_pitch: 0.4185, l_shoulder_roll: 0.1179, l_elbow: 0.7734, r_shoulder_pitch: 0.7147, r_shoulder_roll: -0.5345, r_elbow: 1.8441, l_hip_yaw: 0.1113,
    l_hip_roll: 0.0252, l_hip_pitch: 0.5421, l_knee: 0.6837, l_ankle_pitch: 0.2285, l_ankle_roll: -0.0056, r_hip_yaw: 0.1104, r_hip_roll: 0.015, r_hip_pitch: 0.35, r_knee: 0.6503, r_ankle_pitch: 0.3871,
    r_ankle_roll: 0.0046}
- beat: 11.375
  pose: {head_pan: -0.0494, head_tilt: -0.1444, l_shoulder_pitch: 0.4151, l_shoulder_roll: 0.1215, l_elbow: 0.7708, r_shoulder_pitch: 0.7066, r_shoulder_roll: -0.5234, r_elbow: 1.8389, l_hip_yaw: 0.1015,
    l_hip_roll: 0.0338, l_hip_pitch: 0.5435, l_knee: 0.6895, l_ankle_pitch: 0.2305, l_ankle_roll: -0.0088, r_hip_yaw: 0.1007, r_hip_roll: 0.0239, r_hip_pitch: 0.343, r_knee: 0.6468, r_ankle_pitch: 0.3883,
    r_ankle_roll: 0.0012}
- beat: 11.5
  pose: {head_pan: -0.0485, head_tilt: -0.1437, l_shoulder_pitch: 0.4133, l_shoulder_roll: 0.1237, l_elbow: 0.7693, r_shoulder_pitch: 0.7035, r_shoulder_roll: -0.5165, r_elbow: 1.8385, l_hip_yaw: 0.0878,
    l_hip_roll: 0.0412, l_hip_pitch: 0.5465, l_knee: 0.6933, l_ankle_pitch: 0.2302, l_ankle_roll: -0.0115, r_hip_yaw: 0.087, r_hip_roll: 0.0317, r_hip_pitch: 0.3376, r_knee: 0.6441, r_ankle_pitch: 0.3899,
    r_ankle_roll: -0.0019}
- beat: 11.625
  pose: {head_pan: -0.0478, head_tilt: -0.1426, l_shoulder_pitch: 0.413, l_shoulder_roll: 0.1251, l_elbow: 0.7698, r_shoulder_pitch: 0.7074, r_shoulder_roll: -0.5147, r_elbow: 1.8417, l_hip_yaw: 0.071,
    l_hip_roll: 0.0469, l_hip_pitch: 0.5501, l_knee: 0.6952, l_ankle_pitch: 0.2281, l_ankle_roll: -0.0136, r_hip_yaw: 0.0702, r_hip_roll: 0.0377, r_hip_pitch: 0.3334, r_knee: 0.6425, r_ankle_pitch: 0.3921,
    r_ankle_roll: -0.0043}
- beat: 11.75
  pose: {head_pan: -0.0477, head_tilt: -0.1414, l_shoulder_pitch: 0.4162, l_shoulder_roll: 0.1266, l_elbow: 0.77, r_shoulder_pitch: 0.7134, r_shoulder_roll: -0.5146, r_elbow: 1.8428, l_hip_yaw: 0.051, l_hip_roll: 0.0519,
    l_hip_pitch: 0.5551, l_knee: 0.6954, l_ankle_pitch: 0.2239, l_ankle_roll: -0.0154, r_hip_yaw: 0.0503, r_hip_roll: 0.043, r_hip_pitch: 0.3305, r_knee: 0.6416, r_ankle_pitch: 0.3947, r_ankle_roll: -0.0065}
- beat: 11.875
  pose: {head_pan: -0.0476, head_tilt: -0.1405, l_shoulder_pitch: 0.4216, l_shoulder_roll: 0.1273, l_elbow: 0.769, r_shoulder_pitch: 0.7173, r_shoulder_roll: -0.5147, r_elbow: 1.841, l_hip_yaw: 0.0289,
    l_hip_roll: 0.0561, l_hip_pitch: 0.5609, l_knee: 0.6943, l_ankle_pitch: 0.2184, l_ankle_roll: -0.0171, r_hip_yaw: 0.0282, r_hip_roll: 0.0475, r_hip_pitch: 0.3287, r_knee: 0.6412, r_ankle_pitch: 0.3975,
    r_ankle_roll: -0.0084}
- beat: 12
  pose: {head_pan: -0.0476, head_tilt: -0.1399, l_shoulder_pitch: 0.4268, l_shoulder_roll: 0.1279, l_elbow: 0.7684, r_shoulder_pitch: 0.7208, r_shoulder_roll: -0.5162, r_elbow: 1.8398, l_hip_yaw: 0.0059,
    l_hip_roll: 0.0592, l_hip_pitch: 0.5669, l_knee: 0.6916, l_ankle_pitch: 0.2116, l_ankle_roll: -0.0184, r_hip_yaw: 0.0052, r_hip_roll: 0.0506, r_hip_pitch: 0.328, r_knee: 0.6417, r_ankle_pitch: 0.4007,
    r_ankle_roll: -0.0098}
- beat: 12.125
  pose: {head_pan: -0.0478, head_tilt: -0.1395, l_shoulder_pitch: 0.4318, l_shoulder_roll: 0.1291, l_elbow: 0.7682, r_shoulder_pitch: 0.7257, r_shoulder_roll: -0.5183, r_elbow: 1.8407, l_hip_yaw: -0.0169,
    l_hip_roll: 0.0613, l_hip_pitch: 0.5728, l_knee: 0.6878, l_ankle_pitch: 0.2042, l_ankle_roll: -0.0195, r_hip_yaw: -0.0177, r_hip_roll: 0.0527, r_hip_pitch: 0.3282, r_knee: 0.643, r_ankle_pitch: 0.404,
    r_ankle_roll: -0.0108}
- beat: 12.25
  pose: {head_pan: -0.0483, head_tilt: -0.1395, l_shoulder_pitch: 0.4378, l_shoulder_roll: 0.1298, l_elbow: 0.768, r_shoulder_pitch: 0.7315, r_shoulder_roll: -0.5218, r_elbow: 1.8431, l_hip_yaw: -0.0396,
    l_hip_roll: 0.0616, l_hip_pitch: 0.5784, l_knee: 0.682, l_ankle_pitch: 0.1957, l_ankle_roll: -0.02, r_hip_yaw: -0.0405, r_hip_roll: 0.0527, r_hip_pitch: 0.3299, r_knee: 0.6456, r_ankle_pitch: 0.4077,
    r_ankle_roll: -0.0111}
- beat: 12.375
  pose: {head_pan: -0.049, head_tilt: -0.1402, l_shoulder_pitch: 0.4447, l_shoulder_roll: 0.1296, l_elbow: 0.7681, r_shoulder_pitch: 0.7376, r_shoulder_roll: -0.5259, r_elbow: 1.8446, l_hip_yaw: -0.0622,
    l_hip_roll: 0.0603, l_hip_pitch: 0.5836, l_knee: 0.6746, l_ankle_pitch: 0.1863, l_ankle_roll: -0.0199, r_hip_yaw: -0.0631, r_hip_roll: 0.051, r_hip_pitch: 0.3327, r_knee: 0.6494, r_ankle_pitch: 0.4119,
    r_ankle_roll: -0.0107}
- beat: 12.5
  pose: {head_pan: -0.05, head_tilt: -0.1416, l_shoulder_pitch: 0.4509, l_shoulder_roll: 0.1309, l_elbow: 0.7683, r_shoulder_pitch: 0.7414, r_shoulder_roll: -0.5263, r_elbow: 1.8415, l_hip_yaw: -0.0829,
    l_hip_roll: 0.0587, l_hip_pitch: 0.5882, l_knee: 0.6673, l_ankle_pitch: 0.1774, l_ankle_roll: -0.0199, r_hip_yaw: -0.0839, r_hip_roll: 0.049, r_hip_pitch: 0.3358, r_knee: 0.6535, r_ankle_pitch: 0.4159,
    r_ankle_roll: -0.0102}
- beat: 12.625
  pose: {head_pan: -0.0512, head_tilt: -0.1428, l_shoulder_pitch: 0.4553, l_shoulder_roll: 0.135, l_elbow: 0.7669, r_shoulder_pitch: 0.7388, r_shoulder_roll: -0.5216, r_elbow: 1.8347, l_hip_yaw: -0.101,
    l_hip_roll: 0.0587, l_hip_pitch: 0.5922, l_knee: 0.6617, l_ankle_pitch: 0.1701, l_ankle_roll: -0.0205, r_hip_yaw: -0.1021, r_hip_roll: 0.0484, r_hip_pitch: 0.3378, r_knee: 0.6566, r_ankle_pitch: 0.4193,
    r_ankle_roll: -0.0102}
- beat: 12.75
  pose: {head_pan: -0.0524, head_tilt: -0.1432, l_shoulder_pitch: 0.4566, l_shoulder_roll: 0.1396, l_elbow: 0.7643, r_shoulder_pitch: 0.7295, r_shoulder_roll: -0.5155, r_elbow: 1.829, l_hip_yaw: -0.1155,
    l_hip_roll: 0.0595, l_hip_pitch: 0.5955, l_knee: 0.6577, l_ankle_pitch: 0.1647, l_ankle_roll: -0.0213, r_hip_yaw: -0.1166, r_hip_roll: 0.0486, r_hip_pitch: 0.3389, r_knee: 0.6587, r_ankle_pitch: 0.4221,
    r_ankle_roll: -0.0104}
- beat: 12.875
  pose: {head_pan: -0.0534, head_tilt: -0.1427, l_shoulder_pitch: 0.4538, l_shoulder_roll: 0.1429, l_elbow: 0.7635, r_shoulder_pitch: 0.7222, r_shoulder_roll: -0.5126, r_elbow: 1.8279, l_hip_yaw: -0.1251,
    l_hip_roll: 0.0593, l_hip_pitch: 0.5978, l_knee: 0.6542, l_ankle_pitch: 0.1606, l_ankle_roll: -0.0216, r_hip_yaw: -0.1263, r_hip_roll: 0.0481, r_hip_pitch: 0.3406, r_knee: 0.6605, r_ankle_pitch: 0.424,
    r_ankle_roll: -0.0103}
- beat: 13
  pose: {head_pan: -0.0548, head_tilt: -0.1413, l_shoulder_pitch: 0.4474, l_shoulder_roll: 0.1463, l_elbow: 0.7651, r_shoulder_pitch: 0.7235, r_shoulder_roll: -0.5116, r_elbow: 1.8298, l_hip_yaw: -0.1285,
    l_hip_roll: 0.0587, l_hip_pitch: 0.599, l_knee: 0.6521, l_ankle_pitch: 0.1585, l_ankle_roll: -0.0215, r_hip_yaw: -0.1297, r_hip_roll: 0.0473, r_hip_pitch: 0.3422, r_knee: 0.6616, r_ankle_pitch: 0.4247,
    r_ankle_roll: -0.0101}
- beat: 13.125
  pose: {head_pan: -0.0572, head_tilt: -0.1384, l_shoulder_pitch: 0.4404, l_shoulder_roll: 0.1502, l_elbow: 0.7663, r_shoulder_pitch: 0.7287, r_shoulder_roll: -0.5099, r_elbow: 1.8308, l_hip_yaw: -0.1276,
    l_hip_roll: 0.0586, l_hip_pitch: 0.5984, l_knee: 0.6526, l_ankle_pitch: 0.1592, l_ankle_roll: -0.0216, r_hip_yaw: -0.1288, r_hip_roll: 0.0473, r_hip_pitch: 0.3417, r_knee: 0.6614, r_ankle_pitch: 0.4248,
    r_ankle_roll: -0.0102}
- beat: 13.25
  pose: {head_pan: -0.06, head_tilt: -0.1324, l_shoulder_pitch: 0.4333, l_shoulder_roll: 0.153, l_elbow: 0.7663, r_shoulder_pitch: 0.7299, r_shoulder_roll: -0.5074, r_elbow: 1.8302, l_hip_yaw: -0.1251,
    l_hip_roll: 0.0594, l_hip_pitch: 0.5955, l_knee: 0.6562, l_ankle_pitch: 0.163, l_ankle_roll: -0.0218, r_hip_yaw: -0.1263, r_hip_roll: 0.0482, r_hip_pitch: 0.3371, r_knee: 0.6601, r_ankle_pitch: 0.4253,
    r_ankle_roll: -0.0106}
- beat: 13.375
  pose: {head_pan: -0.0615, head_tilt: -0.1226, l_shoulder_pitch: 0.4251, l_shoulder_roll: 0.1545, l_elbow: 0.7659, r_shoulder_pitch: 0.7247, r_shoulder_roll: -0.5047, r_elbow: 1.8297, l_hip_yaw: -0.1227,
    l_hip_roll: 0.0614, l_hip_pitch: 0.5905, l_knee: 0.6628, l_ankle_pitch: 0.1694, l_ankle_roll: -0.0225, r_hip_yaw: -0.1238, r_hip_roll: 0.0503, r_hip_pitch: 0.3283, r_knee: 0.6577, r_ankle_pitch: 0.4265,
    r_ankle_roll: -0.0113}
- beat: 13.5
  pose: {head_pan: -0.0594, head_tilt: -0.1092, l_shoulder_pitch: 0.4165, l_shoulder_roll: 0.1549, l_elbow: 0.7653, r_shoulder_pitch: 0.7154, r_shoulder_roll: -0.5032, r_elbow: 1.8307, l_hip_yaw: -0.1214,
    l_hip_roll: 0.064, l_hip_pitch: 0.5846, l_knee: 0.6707, l_ankle_pitch: 0.1769, l_ankle_roll: -0.0233, r_hip_yaw: -0.1225, r_hip_roll: 0.0528, r_hip_pitch: 0.3175, r_knee: 0.655, r_ankle_pitch: 0.4283,
    r_ankle_roll: -0.0121}
- beat: 13.625
  pose: {head_pan: -0.0505, head_tilt: -0.0942, l_shoulder_pitch: 0.4087, l_shoulder_roll: 0.1533, l_elbow: 0.7645, r_shoulder_pitch: 0.7051, r_shoulder_roll: -0.5042, r_elbow: 1.8334, l_hip_yaw: -0.1217,
    l_hip_roll: 0.0653, l_hip_pitch: 0.5788, l_knee: 0.6772, l_ankle_pitch: 0.1833, l_ankle_roll: -0.0237, r_hip_yaw: -0.1227, r_hip_roll: 0.0541, r_hip_pitch: 0.3075, r_knee: 0.6534, r_ankle_pitch: 0.4308,
    r_ankle_roll: -0.0125}
- beat: 13.75
  pose: {head_pan: -0.0345, head_tilt: -0.082, l_shoulder_pitch: 0.4024, l_shoulder_roll: 0.1502, l_elbow: 0.7634, r_shoulder_pitch: 0.6958, r_shoulder_roll: -0.5059, r_elbow: 1.8358, l_hip_yaw: -0.1231,
    l_hip_roll: 0.065, l_hip_pitch: 0.5742, l_knee: 0.681, l_ankle_pitch: 0.1874, l_ankle_roll: -0.0236, r_hip_yaw: -0.124, r_hip_roll: 0.0537, r_hip_pitch: 0.3004, r_knee: 0.6531, r_ankle_pitch: 0.4333,
    r_ankle_roll: -0.0123}
- beat: 13.875
  pose: {head_pan: -0.0135, head_tilt: -0.0783, l_shoulder_pitch: 0.3986, l_shoulder_roll: 0.1478, l_elbow: 0.7625, r_shoulder_pitch: 0.6875, r_shoulder_roll: -0.5044, r_elbow: 1.8353, l_hip_yaw: -0.125,
    l_hip_roll: 0.0647, l_hip_pitch: 0.572, l_knee: 0.6825, l_ankle_pitch: 0.1891, l_ankle_roll: -0.0235, r_hip_yaw: -0.1259, r_hip_roll: 0.0533, r_hip_pitch: 0.2968, r_knee: 0.6533, r_ankle_pitch: 0.4349,
    r_ankle_roll: -0.0122}
- beat: 14
  pose: {head_pan: 0.0076, head_tilt: -0.0839, l_shoulder_pitch: 0.3963, l_shoulder_roll: 0.1475, l_elbow: 0.7618, r_shoulder_pitch: 0.6795, r_shoulder_roll: -0.4993, r_elbow: 1.8326, l_hip_yaw: -0.1268,
    l_hip_roll: 0.0653, l_hip_pitch: 0.5719, l_knee: 0.683, l_ankle_pitch: 0.1892, l_ankle_roll: -0.0239, r_hip_yaw: -0.1277, r_hip_roll: 0.0539, r_hip_pitch: 0.2957, r_knee: 0.6531, r_ankle_pitch: 0.4354,
    r_ankle_roll: -0.0124}
- beat: 14.125
  pose: {head_pan: 0.0246, head_tilt: -0.0967, l_shoulder_pitch: 0.3947, l_shoulder_roll: 0.1489, l_elbow: 0.7632, r_shoulder_pitch: 0.6743, r_shoulder_roll: -0.4943, r_elbow: 1.8321, l_hip_yaw: -0.1281,
    l_hip_roll: 0.0656, l_hip_pitch: 0.5735, l_knee: 0.6816, l_ankle_pitch: 0.1876, l_ankle_roll: -0.0242, r_hip_yaw: -0.129, r_hip_roll: 0.0542, r_hip_pitch: 0.2977, r_knee: 0.6533, r_ankle_pitch: 0.4351,
    r_ankle_roll: -0.0126}
- beat: 14.25
  pose: {head_pan: 0.0359, head_tilt: -0.1108, l_shoulder_pitch: 0.3931, l_shoulder_roll: 0.151, l_elbow: 0.766, r_shoulder_pitch: 0.6739, r_shoulder_roll: -0.4916, r_elbow: 1.8347, l_hip_yaw: -0.1282,
    l_hip_roll: 0.0645, l_hip_pitch: 0.5758, l_knee: 0.6783, l_ankle_pitch: 0.1847, l_ankle_roll: -0.0239, r_hip_yaw: -0.1292, r_hip_roll: 0.0531, r_hip_pitch: 0.3021, r_knee: 0.6544, r_ankle_pitch: 0.4343,
    r_ankle_roll: -0.0124}
- beat: 14.375
  pose: {head_pan: 0.0398, head_tilt: -0.1238, l_shoulder_pitch: 0.3902, l_shoulder_roll: 0.1543, l_elbow: 0.7673, r_shoulder_pitch: 0.6751, r_shoulder_roll: -0.4887, r_elbow: 1.8362, l_hip_yaw: -0.1265,
    l_hip_roll: 0.0622, l_hip_pitch: 0.5766, l_knee: 0.6752, l_ankle_pitch: 0.1826, l_ankle_roll: -0.0232, r_hip_yaw: -0.1275, r_hip_roll: 0.0508, r_hip_pitch: 0.3059, r_knee: 0.6559, r_ankle_pitch: 0.4339,
    r_ankle_roll: -0.0118}
- beat: 14.5
  pose: {head_pan: 0.0395, head_tilt: -0.134, l_shoulder_pitch: 0.3846, l_shoulder_roll: 0.1588, l_elbow: 0.7663, r_shoulder_pitch: 0.6721, r_shoulder_roll: -0.4835, r_elbow: 1.8345, l_hip_yaw: -0.1234,
    l_hip_roll: 0.0594, l_hip_pitch: 0.5751, l_knee: 0.6738, l_ankle_pitch: 0.1827, l_ankle_roll: -0.0223, r_hip_yaw: -0.1243, r_hip_roll: 0.0482, r_hip_pitch: 0.307, r_knee: 0.6573, r_ankle_pitch: 0.4341,
    r_ankle_roll: -0.0111}
- beat: 14.625
  pose: {head_pan: 0.0369, head_tilt: -0.1392, l_shoulder_pitch: 0.3764, l_shoulder_roll: 0.1644, l_elbow: 0.7645, r_shoulder_pitch: 0.6642, r_shoulder_roll: -0.4773, r_elbow: 1.8321, l_hip_yaw: -0.1182,
    l_hip_roll: 0.0561, l_hip_pitch: 0.5712, l_knee: 0.6742, l_ankle_pitch: 0.185, l_ankle_roll: -0.0212, r_hip_yaw: -0.1191, r_hip_roll: 0.0452, r_hip_pitch: 0.3055, r_knee: 0.6585, r_ankle_pitch: 0.435,
    r_ankle_roll: -0.0102}
- beat: 14.75
  pose: {head_pan: 0.0339, head_tilt: -0.1404, l_shoulder_pitch: 0.3678, l_shoulder_roll: 0.1703, l_elbow: 0.7632, r_shoulder_pitch: 0.6566, r_shoulder_roll: -0.4722, r_elbow: 1.8312, l_hip_yaw: -0.1109,
    l_hip_roll: 0.0527, l_hip_pitch: 0.5664, l_knee: 0.6752, l_ankle_pitch: 0.1884, l_ankle_roll: -0.0199, r_hip_yaw: -0.1118, r_hip_roll: 0.0422, r_hip_pitch: 0.3034, r_knee: 0.6595, r_ankle_pitch: 0.4357,
    r_ankle_roll: -0.0094}
- beat: 14.875
  pose: {head_pan: 0.0312, head_tilt: -0.1388, l_shoulder_pitch: 0.3614, l_shoulder_roll: 0.1754, l_elbow: 0.7631, r_shoulder_pitch: 0.6534, r_shoulder_roll: -0.4695, r_elbow: 1.8319, l_hip_yaw: -0.1009,
    l_hip_roll: 0.0497, l_hip_pitch: 0.5616, l_knee: 0.6768, l_ankle_pitch: 0.1924, l_ankle_roll: -0.0188, r_hip_yaw: -0.1017, r_hip_roll: 0.0396, r_hip_pitch: 0.3017, r_knee: 0.66, r_ankle_pitch: 0.4355,
    r_ankle_roll: -0.0086}
- beat: 15
  pose: {head_pan: 0.0291, head_tilt: -0.1367, l_shoulder_pitch: 0.3584, l_shoulder_roll: 0.1791, l_elbow: 0.764, r_shoulder_pitch: 0.6536, r_shoulder_roll: -0.469, r_elbow: 1.8328, l_hip_yaw: -0.0891,
    l_hip_roll: 0.0477, l_hip_pitch: 0.5573, l_knee: 0.6788, l_ankle_pitch: 0.1967, l_ankle_roll: -0.0179, r_hip_yaw: -0.0898, r_hip_roll: 0.038, r_hip_pitch: 0.3006, r_knee: 0.6599, r_ankle_pitch: 0.4344,
    r_ankle_roll: -0.0081}
- beat: 15.125
  pose: {head_pan: 0.0278, head_tilt: -0.1351, l_shoulder_pitch: 0.3596, l_shoulder_roll: 0.1804, l_elbow: 0.7658, r_shoulder_pitch: 0.6547, r_shoulder_roll: -0.471, r_elbow: 1.8337, l_hip_yaw: -0.0766,
    l_hip_roll: 0.0467, l_hip_pitch: 0.5538, l_knee: 0.6812, l_ankle_pitch: 0.2009, l_ankle_roll: -0.0173, r_hip_yaw: -0.0773, r_hip_roll: 0.0374, r_hip_pitch: 0.2999, r_knee: 0.6591, r_ankle_pitch: 0.4326,
    r_ankle_roll: -0.0079}
- beat: 15.25
  pose: {head_pan: 0.0269, head_tilt: -0.1336, l_shoulder_pitch: 0.3635, l_shoulder_roll: 0.1796, l_elbow: 0.7686, r_shoulder_pitch: 0.6551, r_shoulder_roll: -0.4747, r_elbow: 1.8345, l_hip_yaw: -0.0646,
    l_hip_roll: 0.0469, l_hip_pitch: 0.551, l_knee: 0.6841, l_ankle_pitch: 0.2051, l_ankle_roll: -0.017, r_hip_yaw: -0.0652, r_hip_roll: 0.0379, r_hip_pitch: 0.2993, r_knee: 0.6578, r_ankle_pitch: 0.4304,
    r_ankle_roll: -0.0079}
- beat: 15.375
  pose: {head_pan: 0.0261, head_tilt: -0.1305, l_shoulder_pitch: 0.3686, l_shoulder_roll: 0.1775, l_elbow: 0.7715, r_shoulder_pitch: 0.6547, r_shoulder_roll: -0.4794, r_elbow: 1.835, l_hip_yaw: -0.0538,
    l_hip_roll: 0.0477, l_hip_pitch: 0.5486, l_knee: 0.6873, l_ankle_pitch: 0.2092, l_ankle_roll: -0.0169, r_hip_yaw: -0.0545, r_hip_roll: 0.0389, r_hip_pitch: 0.2983, r_knee: 0.6563, r_ankle_pitch: 0.4284,
    r_ankle_roll: -0.0081}
- beat: 15.5
  pose: {head_pan: 0.0245, head_tilt: -0.1237, l_shoulder_pitch: 0.3734, l_shoulder_roll: 0.1747, l_elbow: 0.7732, r_shoulder_pitch: 0.6544, r_shoulder_roll: -0.4842, r_elbow: 1.8349, l_hip_yaw: -0.0446,
    l_hip_roll: 0.0486, l_hip_pitch: 0.5461, l_knee: 0.6904, l_ankle_pitch: 0.2131, l_ankle_roll: -0.017, r_hip_yaw: -0.0452, r_hip_roll: 0.04, r_hip_pitch: 0.2969, r_knee: 0.6548, r_ankle_pitch: 0.4267,
    r_ankle_roll: -0.0083}
- beat: 15.625
  pose: {head_pan: 0.0209, head_tilt: -0.1114, l_shoulder_pitch: 0.3772, l_shoulder_roll: 0.1716, l_elbow: 0.7734, r_shoulder_pitch: 0.6544, r_shoulder_roll: -0.4882, r_elbow: 1.8348, l_hip_yaw: -0.0369,
    l_hip_roll: 0.0493, l_hip_pitch: 0.5438, l_knee: 0.6932, l_ankle_pitch: 0.2166, l_ankle_roll: -0.017, r_hip_yaw: -0.0374, r_hip_roll: 0.0408, r_hip_pitch: 0.2953, r_knee: 0.6536, r_ankle_pitch: 0.4255,
    r_ankle_roll: -0.0084}
- beat: 15.75
  pose: {head_pan: 0.0134, head_tilt: -0.0948, l_shoulder_pitch: 0.3798, l_shoulder_roll: 0.1683, l_elbow: 0.7729, r_shoulder_pitch: 0.6544, r_shoulder_roll: -0.4912, r_elbow: 1.8347, l_hip_yaw: -0.031,
    l_hip_roll: 0.0495, l_hip_pitch: 0.5415, l_knee: 0.6953, l_ankle_pitch: 0.2195, l_ankle_roll: -0.0168, r_hip_yaw: -0.0315, r_hip_roll: 0.041, r_hip_pitch: 0.2937, r_knee: 0.653, r_ankle_pitch: 0.425,
    r_ankle_roll: -0.0083}
- beat: 15.875
  pose: {head_pan: 0.0021, head_tilt: -0.0787, l_shoulder_pitch: 0.3809, l_shoulder_roll: 0.1648, l_elbow: 0.7719, r_shoulder_pitch: 0.6542, r_shoulder_roll: -0.4933, r_elbow: 1.8341, l_hip_yaw: -0.027,
    l_hip_roll: 0.049, l_hip_pitch: 0.5391, l_knee: 0.6967, l_ankle_pitch: 0.2218, l_ankle_roll: -0.0164, r_hip_yaw: -0.0276, r_hip_roll: 0.0405, r_hip_pitch: 0.292, r_knee: 0.6529, r_ankle_pitch: 0.4251,
    r_ankle_roll: -0.008}
- beat: 16
  pose: {head_pan: -0.0096, head_tilt: -0.0679, l_shoulder_pitch: 0.381, l_shoulder_roll: 0.1619, l_elbow: 0.7711, r_shoulder_pitch: 0.6539, r_shoulder_roll: -0.4947, r_elbow: 1.8336, l_hip_yaw: -0.025,
    l_hip_roll: 0.048, l_hip_pitch: 0.537, l_knee: 0.6975, l_ankle_pitch: 0.2233, l_ankle_roll: -0.016, r_hip_yaw: -0.0256, r_hip_roll: 0.0397, r_hip_pitch: 0.2904, r_knee: 0.6533, r_ankle_pitch: 0.4256,
    r_ankle_roll: -0.0076}
