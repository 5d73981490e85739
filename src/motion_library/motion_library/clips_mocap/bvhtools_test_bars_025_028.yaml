# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_025_028
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 25-28, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0651, head_tilt: -0.15, l_shoulder_pitch: 0.3392, l_shoulder_roll: 0.1442, l_elbow: 0.7718, r_shoulder_pitch: 0.7262, r_shoulder_roll: -0.5317, r_elbow: 1.8446, l_hip_yaw: -0.1707,
    l_hip_roll: 0.0905, l_hip_pitch: 0.5939, l_knee: 0.6859, l_ankle_pitch: 0.1787, l_ankle_roll: -0.0333, r_hip_yaw: -0.172, r_hip_roll: 0.0762, r_hip_pitch: 0.295, r_knee: 0.6435, r_ankle_pitch: 0.4351,
    r_ankle_roll: -0.0189}
- beat: 0.125
  pose: {head_pan: -0.0629, head_tilt: -0.1477, l_shoulder_pitch: 0.3419, l_shoulder_roll: 0.1451, l_elbow: 0.7705, r_shoulder_pitch: 0.7249, r_shoulder_roll: -0.5323, r_elbow: 1.8441, l_hip_yaw: -0.1721,
    l_hip_roll: 0.0916, l_hip_pitch: 0.5945, l_knee: 0.6862, l_ankle_pitch: 0.1785, l_ankle_roll: -0.0337, r_hip_yaw: -0.1733, r_hip_roll: 0.0772, r_hip_pitch: 0.2948, r_knee: 0.6431, r_ankle_pitch: 0.435,
    r_ankle_roll: -0.0193}
- beat: 0.25
  pose: {head_pan: -0.0582, head_tilt: -0.1431, l_shoulder_pitch: 0.3457, l_shoulder_roll: 0.1467, l_elbow: 0.769, r_shoulder_pitch: 0.7215, r_shoulder_roll: -0.5326, r_elbow: 1.8438, l_hip_yaw: -0.172,
    l_hip_roll: 0.0934, l_hip_pitch: 0.5957, l_knee: 0.6869, l_ankle_pitch: 0.1785, l_ankle_roll: -0.0344, r_hip_yaw: -0.1732, r_hip_roll: 0.079, r_hip_pitch: 0.2951, r_knee: 0.6421, r_ankle_pitch: 0.4343,
    r_ankle_roll: -0.0199}
- beat: 0.375
  pose: {head_pan: -0.0486, head_tilt: -0.1353, l_shoulder_pitch: 0.3504, l_shoulder_roll: 0.1493, l_elbow: 0.7688, r_shoulder_pitch: 0.7173, r_shoulder_roll: -0.5333, r_elbow: 1.846, l_hip_yaw: -0.1649,
    l_hip_roll: 0.0967, l_hip_pitch: 0.5988, l_knee: 0.6879, l_ankle_pitch: 0.179, l_ankle_roll: -0.0354, r_hip_yaw: -0.1661, r_hip_roll: 0.0825, r_hip_pitch: 0.2988, r_knee: 0.6396, r_ankle_pitch: 0.4306,
    r_ankle_roll: -0.0212}
- beat: 0.5
  pose: {head_pan: -0.037, head_tilt: -0.1275, l_shoulder_pitch: 0.3561, l_shoulder_roll: 0.1517, l_elbow: 0.771, r_shoulder_pitch: 0.718, r_shoulder_roll: -0.539, r_elbow: 1.8518, l_hip_yaw: -0.1457, l_hip_roll: 0.1001,
    l_hip_pitch: 0.604, l_knee: 0.6887, l_ankle_pitch: 0.18, l_ankle_roll: -0.036, r_hip_yaw: -0.1469, r_hip_roll: 0.0869, r_hip_pitch: 0.3079, r_knee: 0.6354, r_ankle_pitch: 0.4226, r_ankle_roll: -0.0228}
- beat: 0.625
  pose: {head_pan: -0.0313, head_tilt: -0.1253, l_shoulder_pitch: 0.3595, l_shoulder_roll: 0.1543, l_elbow: 0.7725, r_shoulder_pitch: 0.7198, r_shoulder_roll: -0.5482, r_elbow: 1.8563, l_hip_yaw: -0.117,
    l_hip_roll: 0.1006, l_hip_pitch: 0.6058, l_knee: 0.6912, l_ankle_pitch: 0.1844, l_ankle_roll: -0.0353, r_hip_yaw: -0.1182, r_hip_roll: 0.0887, r_hip_pitch: 0.3164, r_knee: 0.6313, r_ankle_pitch: 0.4138,
    r_ankle_roll: -0.0234}
- beat: 0.75
  pose: {head_pan: -0.0309, head_tilt: -0.1264, l_shoulder_pitch: 0.3641, l_shoulder_roll: 0.1602, l_elbow: 0.7667, r_shoulder_pitch: 0.7149, r_shoulder_roll: -0.5512, r_elbow: 1.8533, l_hip_yaw: -0.0895,
    l_hip_roll: 0.1005, l_hip_pitch: 0.6059, l_knee: 0.6947, l_ankle_pitch: 0.1899, l_ankle_roll: -0.0347, r_hip_yaw: -0.0906, r_hip_roll: 0.0896, r_hip_pitch: 0.3225, r_knee: 0.6276, r_ankle_pitch: 0.4061,
    r_ankle_roll: -0.0237}
- beat: 0.875
  pose: {head_pan: -0.0306, head_tilt: -0.127, l_shoulder_pitch: 0.3683, l_shoulder_roll: 0.1659, l_elbow: 0.7606, r_shoulder_pitch: 0.7076, r_shoulder_roll: -0.5507, r_elbow: 1.8489, l_hip_yaw: -0.0713,
    l_hip_roll: 0.1006, l_hip_pitch: 0.6066, l_knee: 0.6965, l_ankle_pitch: 0.193, l_ankle_roll: -0.0344, r_hip_yaw: -0.0724, r_hip_roll: 0.0902, r_hip_pitch: 0.3275, r_knee: 0.625, r_ankle_pitch: 0.4006,
    r_ankle_roll: -0.024}
- beat: 1
  pose: {head_pan: -0.03, head_tilt: -0.127, l_shoulder_pitch: 0.3706, l_shoulder_roll: 0.1694, l_elbow: 0.7573, r_shoulder_pitch: 0.703, r_shoulder_roll: -0.5504, r_elbow: 1.8465, l_hip_yaw: -0.0606, l_hip_roll: 0.1003,
    l_hip_pitch: 0.6073, l_knee: 0.6971, l_ankle_pitch: 0.1945, l_ankle_roll: -0.0342, r_hip_yaw: -0.0616, r_hip_roll: 0.0902, r_hip_pitch: 0.3309, r_knee: 0.6237, r_ankle_pitch: 0.3974, r_ankle_roll: -0.024}
- beat: 1.125
  pose: {head_pan: -0.0292, head_tilt: -0.1264, l_shoulder_pitch: 0.3721, l_shoulder_roll: 0.1728, l_elbow: 0.7555, r_shoulder_pitch: 0.7, r_shoulder_roll: -0.5508, r_elbow: 1.8457, l_hip_yaw: -0.05, l_hip_roll: 0.0994,
    l_hip_pitch: 0.6084, l_knee: 0.6969, l_ankle_pitch: 0.1953, l_ankle_roll: -0.0337, r_hip_yaw: -0.0511, r_hip_roll: 0.0895, r_hip_pitch: 0.3353, r_knee: 0.6226, r_ankle_pitch: 0.394, r_ankle_roll: -0.0238}
- beat: 1.25
  pose: {head_pan: -0.0278, head_tilt: -0.1248, l_shoulder_pitch: 0.3739, l_shoulder_roll: 0.1784, l_elbow: 0.7543, r_shoulder_pitch: 0.6989, r_shoulder_roll: -0.5521, r_elbow: 1.8463, l_hip_yaw: -0.0325,
    l_hip_roll: 0.0977, l_hip_pitch: 0.6106, l_knee: 0.6959, l_ankle_pitch: 0.196, l_ankle_roll: -0.0329, r_hip_yaw: -0.0336, r_hip_roll: 0.0881, r_hip_pitch: 0.3434, r_knee: 0.621, r_ankle_pitch: 0.3883,
    r_ankle_roll: -0.0233}
- beat: 1.375
  pose: {head_pan: -0.0274, head_tilt: -0.1204, l_shoulder_pitch: 0.3745, l_shoulder_roll: 0.1888, l_elbow: 0.7564, r_shoulder_pitch: 0.7077, r_shoulder_roll: -0.5525, r_elbow: 1.8511, l_hip_yaw: -0.0064,
    l_hip_roll: 0.0964, l_hip_pitch: 0.6156, l_knee: 0.695, l_ankle_pitch: 0.1969, l_ankle_roll: -0.0323, r_hip_yaw: -0.0075, r_hip_roll: 0.0871, r_hip_pitch: 0.3561, r_knee: 0.6175, r_ankle_pitch: 0.3788,
    r_ankle_roll: -0.0229}
- beat: 1.5
  pose: {head_pan: -0.03, head_tilt: -0.1152, l_shoulder_pitch: 0.3747, l_shoulder_roll: 0.2012, l_elbow: 0.754, r_shoulder_pitch: 0.7197, r_shoulder_roll: -0.5474, r_elbow: 1.8554, l_hip_yaw: 0.0191, l_hip_roll: 0.0998,
    l_hip_pitch: 0.6191, l_knee: 0.6995, l_ankle_pitch: 0.2017, l_ankle_roll: -0.0335, r_hip_yaw: 0.018, r_hip_roll: 0.0903, r_hip_pitch: 0.3632, r_knee: 0.6118, r_ankle_pitch: 0.3698, r_ankle_roll: -0.024}
- beat: 1.625
  pose: {head_pan: -0.0333, head_tilt: -0.1121, l_shoulder_pitch: 0.3725, l_shoulder_roll: 0.1974, l_elbow: 0.7455, r_shoulder_pitch: 0.7182, r_shoulder_roll: -0.5471, r_elbow: 1.8562, l_hip_yaw: 0.0292,
    l_hip_roll: 0.1033, l_hip_pitch: 0.6119, l_knee: 0.7089, l_ankle_pitch: 0.2115, l_ankle_roll: -0.0345, r_hip_yaw: 0.0281, r_hip_roll: 0.0937, r_hip_pitch: 0.3537, r_knee: 0.6094, r_ankle_pitch: 0.3702,
    r_ankle_roll: -0.0249}
- beat: 1.75
  pose: {head_pan: -0.0352, head_tilt: -0.1082, l_shoulder_pitch: 0.3653, l_shoulder_roll: 0.1851, l_elbow: 0.7459, r_shoulder_pitch: 0.7122, r_shoulder_roll: -0.5508, r_elbow: 1.8577, l_hip_yaw: 0.0287,
    l_hip_roll: 0.1044, l_hip_pitch: 0.6008, l_knee: 0.7169, l_ankle_pitch: 0.2206, l_ankle_roll: -0.0346, r_hip_yaw: 0.0277, r_hip_roll: 0.0947, r_hip_pitch: 0.3391, r_knee: 0.6103, r_ankle_pitch: 0.3756,
    r_ankle_roll: -0.0249}
- beat: 1.875
  pose: {head_pan: -0.0357, head_tilt: -0.104, l_shoulder_pitch: 0.3612, l_shoulder_roll: 0.1772, l_elbow: 0.7487, r_shoulder_pitch: 0.7086, r_shoulder_roll: -0.5524, r_elbow: 1.8586, l_hip_yaw: 0.0259,
    l_hip_roll: 0.1045, l_hip_pitch: 0.594, l_knee: 0.7209, l_ankle_pitch: 0.2253, l_ankle_roll: -0.0345, r_hip_yaw: 0.0249, r_hip_roll: 0.0948, r_hip_pitch: 0.33, r_knee: 0.6114, r_ankle_pitch: 0.3797,
    r_ankle_roll: -0.0248}
- beat: 2
  pose: {head_pan: -0.0356, head_tilt: -0.101, l_shoulder_pitch: 0.3603, l_shoulder_roll: 0.1727, l_elbow: 0.7503, r_shoulder_pitch: 0.707, r_shoulder_roll: -0.5532, r_elbow: 1.8587, l_hip_yaw: 0.0235,
    l_hip_roll: 0.104, l_hip_pitch: 0.5906, l_knee: 0.7223, l_ankle_pitch: 0.2272, l_ankle_roll: -0.0343, r_hip_yaw: 0.0226, r_hip_roll: 0.0944, r_hip_pitch: 0.3256, r_knee: 0.6123, r_ankle_pitch: 0.382,
    r_ankle_roll: -0.0246}
- beat: 2.125
  pose: {head_pan: -0.0355, head_tilt: -0.0977, l_shoulder_pitch: 0.3606, l_shoulder_roll: 0.1684, l_elbow: 0.7516, r_shoulder_pitch: 0.7061, r_shoulder_roll: -0.5541, r_elbow: 1.8583, l_hip_yaw: 0.0209,
    l_hip_roll: 0.1033, l_hip_pitch: 0.5879, l_knee: 0.723, l_ankle_pitch: 0.2282, l_ankle_roll: -0.0339, r_hip_yaw: 0.02, r_hip_roll: 0.0937, r_hip_pitch: 0.3223, r_knee: 0.6133, r_ankle_pitch: 0.3841,
    r_ankle_roll: -0.0243}
- beat: 2.25
  pose: {head_pan: -0.0353, head_tilt: -0.092, l_shoulder_pitch: 0.3633, l_shoulder_roll: 0.1616, l_elbow: 0.7538, r_shoulder_pitch: 0.7063, r_shoulder_roll: -0.5562, r_elbow: 1.8567, l_hip_yaw: 0.0161,
    l_hip_roll: 0.1013, l_hip_pitch: 0.585, l_knee: 0.7226, l_ankle_pitch: 0.2283, l_ankle_roll: -0.0331, r_hip_yaw: 0.0152, r_hip_roll: 0.0918, r_hip_pitch: 0.319, r_knee: 0.6152, r_ankle_pitch: 0.3868,
    r_ankle_roll: -0.0236}
- beat: 2.375
  pose: {head_pan: -0.037, head_tilt: -0.0839, l_shoulder_pitch: 0.3691, l_shoulder_roll: 0.1552, l_elbow: 0.7594, r_shoulder_pitch: 0.7095, r_shoulder_roll: -0.5601, r_elbow: 1.8546, l_hip_yaw: 0.0094,
    l_hip_roll: 0.0994, l_hip_pitch: 0.5851, l_knee: 0.7202, l_ankle_pitch: 0.2258, l_ankle_roll: -0.0323, r_hip_yaw: 0.0085, r_hip_roll: 0.0899, r_hip_pitch: 0.3188, r_knee: 0.6168, r_ankle_pitch: 0.3886,
    r_ankle_roll: -0.0229}
- beat: 2.5
  pose: {head_pan: -0.0421, head_tilt: -0.076, l_shoulder_pitch: 0.3767, l_shoulder_roll: 0.158, l_elbow: 0.7708, r_shoulder_pitch: 0.7156, r_shoulder_roll: -0.564, r_elbow: 1.8564, l_hip_yaw: 0.0031, l_hip_roll: 0.1012,
    l_hip_pitch: 0.59, l_knee: 0.7182, l_ankle_pitch: 0.222, l_ankle_roll: -0.0331, r_hip_yaw: 0.0022, r_hip_roll: 0.0918, r_hip_pitch: 0.3219, r_knee: 0.6162, r_ankle_pitch: 0.3878, r_ankle_roll: -0.0236}
- beat: 2.625
  pose: {head_pan: -0.047, head_tilt: -0.0724, l_shoulder_pitch: 0.3885, l_shoulder_roll: 0.1599, l_elbow: 0.774, r_shoulder_pitch: 0.7173, r_shoulder_roll: -0.5651, r_elbow: 1.8521, l_hip_yaw: -0.0009,
    l_hip_roll: 0.1016, l_hip_pitch: 0.5945, l_knee: 0.7153, l_ankle_pitch: 0.2178, l_ankle_roll: -0.0333, r_hip_yaw: -0.0018, r_hip_roll: 0.0922, r_hip_pitch: 0.3264, r_knee: 0.6161, r_ankle_pitch: 0.3866,
    r_ankle_roll: -0.0238}
- beat: 2.75
  pose: {head_pan: -0.0498, head_tilt: -0.0755, l_shoulder_pitch: 0.3903, l_shoulder_roll: 0.1572, l_elbow: 0.7726, r_shoulder_pitch: 0.713, r_shoulder_roll: -0.5641, r_elbow: 1.8457, l_hip_yaw: 0.0013,
    l_hip_roll: 0.0977, l_hip_pitch: 0.5939, l_knee: 0.7122, l_ankle_pitch: 0.2162, l_ankle_roll: -0.0318, r_hip_yaw: 0.0004, r_hip_roll: 0.0884, r_hip_pitch: 0.3291, r_knee: 0.6178, r_ankle_pitch: 0.3865,
    r_ankle_roll: -0.0224}
- beat: 2.875
  pose: {head_pan: -0.0518, head_tilt: -0.0798, l_shoulder_pitch: 0.3865, l_shoulder_roll: 0.1545, l_elbow: 0.7734, r_shoulder_pitch: 0.7103, r_shoulder_roll: -0.5637, r_elbow: 1.8443, l_hip_yaw: 0.0064,
    l_hip_roll: 0.0931, l_hip_pitch: 0.5915, l_knee: 0.7099, l_ankle_pitch: 0.2162, l_ankle_roll: -0.0301, r_hip_yaw: 0.0055, r_hip_roll: 0.0839, r_hip_pitch: 0.3309, r_knee: 0.6197, r_ankle_pitch: 0.3866,
    r_ankle_roll: -0.0208}
- beat: 3
  pose: {head_pan: -0.0533, head_tilt: -0.0831, l_shoulder_pitch: 0.3834, l_shoulder_roll: 0.1523, l_elbow: 0.7744, r_shoulder_pitch: 0.709, r_shoulder_roll: -0.5635, r_elbow: 1.8447, l_hip_yaw: 0.0111,
    l_hip_roll: 0.0896, l_hip_pitch: 0.5897, l_knee: 0.7083, l_ankle_pitch: 0.2165, l_ankle_roll: -0.0288, r_hip_yaw: 0.0102, r_hip_roll: 0.0805, r_hip_pitch: 0.3324, r_knee: 0.621, r_ankle_pitch: 0.3865,
    r_ankle_roll: -0.0196}
- beat: 3.125
  pose: {head_pan: -0.0552, head_tilt: -0.0868, l_shoulder_pitch: 0.3804, l_shoulder_roll: 0.1499, l_elbow: 0.7753, r_shoulder_pitch: 0.7081, r_shoulder_roll: -0.5632, r_elbow: 1.8454, l_hip_yaw: 0.0166,
    l_hip_roll: 0.086, l_hip_pitch: 0.5881, l_knee: 0.7065, l_ankle_pitch: 0.2166, l_ankle_roll: -0.0274, r_hip_yaw: 0.0157, r_hip_roll: 0.0769, r_hip_pitch: 0.3343, r_knee: 0.6223, r_ankle_pitch: 0.386,
    r_ankle_roll: -0.0183}
- beat: 3.25
  pose: {head_pan: -0.0596, head_tilt: -0.0937, l_shoulder_pitch: 0.3775, l_shoulder_roll: 0.1457, l_elbow: 0.7763, r_shoulder_pitch: 0.7073, r_shoulder_roll: -0.5613, r_elbow: 1.8463, l_hip_yaw: 0.0284,
    l_hip_roll: 0.0801, l_hip_pitch: 0.5866, l_knee: 0.7033, l_ankle_pitch: 0.2165, l_ankle_roll: -0.0252, r_hip_yaw: 0.0275, r_hip_roll: 0.071, r_hip_pitch: 0.3397, r_knee: 0.6238, r_ankle_pitch: 0.384,
    r_ankle_roll: -0.0161}
- beat: 3.375
  pose: {head_pan: -0.0679, head_tilt: -0.105, l_shoulder_pitch: 0.3803, l_shoulder_roll: 0.1417, l_elbow: 0.7772, r_shoulder_pitch: 0.7063, r_shoulder_roll: -0.5529, r_elbow: 1.8435, l_hip_yaw: 0.0509,
    l_hip_roll: 0.0731, l_hip_pitch: 0.5902, l_knee: 0.6977, l_ankle_pitch: 0.2144, l_ankle_roll: -0.0226, r_hip_yaw: 0.0499, r_hip_roll: 0.0639, r_hip_pitch: 0.3541, r_knee: 0.6237, r_ankle_pitch: 0.3764,
    r_ankle_roll: -0.0133}
- beat: 3.5
  pose: {head_pan: -0.0769, head_tilt: -0.1168, l_shoulder_pitch: 0.3918, l_shoulder_roll: 0.1421, l_elbow: 0.7823, r_shoulder_pitch: 0.704, r_shoulder_roll: -0.5391, r_elbow: 1.8392, l_hip_yaw: 0.0813,
    l_hip_roll: 0.0674, l_hip_pitch: 0.6043, l_knee: 0.6895, l_ankle_pitch: 0.2078, l_ankle_roll: -0.0206, r_hip_yaw: 0.0801, r_hip_roll: 0.0577, r_hip_pitch: 0.381, r_knee: 0.6198, r_ankle_pitch: 0.3613,
    r_ankle_roll: -0.0107}
- beat: 3.625
  pose: {head_pan: -0.0817, head_tilt: -0.1214, l_shoulder_pitch: 0.403, l_shoulder_roll: 0.1482, l_elbow: 0.7928, r_shoulder_pitch: 0.7181, r_shoulder_roll: -0.5306, r_elbow: 1.8431, l_hip_yaw: 0.111,
    l_hip_roll: 0.0612, l_hip_pitch: 0.6215, l_knee: 0.6807, l_ankle_pitch: 0.1996, l_ankle_roll: -0.0186, r_hip_yaw: 0.1095, r_hip_roll: 0.0506, r_hip_pitch: 0.4104, r_knee: 0.6148, r_ankle_pitch: 0.3447,
    r_ankle_roll: -0.0079}
- beat: 3.75
  pose: {head_pan: -0.0832, head_tilt: -0.1233, l_shoulder_pitch: 0.4108, l_shoulder_roll: 0.157, l_elbow: 0.7931, r_shoulder_pitch: 0.7374, r_shoulder_roll: -0.5203, r_elbow: 1.842, l_hip_yaw: 0.133, l_hip_roll: 0.058,
    l_hip_pitch: 0.6315, l_knee: 0.6773, l_ankle_pitch: 0.1965, l_ankle_roll: -0.0178, r_hip_yaw: 0.1313, r_hip_roll: 0.0466, r_hip_pitch: 0.4275, r_knee: 0.6104, r_ankle_pitch: 0.3335, r_ankle_roll: -0.0062}
- beat: 3.875
  pose: {head_pan: -0.0832, head_tilt: -0.1258, l_shoulder_pitch: 0.4139, l_shoulder_roll: 0.1621, l_elbow: 0.7862, r_shoulder_pitch: 0.7474, r_shoulder_roll: -0.5125, r_elbow: 1.8389, l_hip_yaw: 0.1451,
    l_hip_roll: 0.057, l_hip_pitch: 0.6332, l_knee: 0.6779, l_ankle_pitch: 0.1976, l_ankle_roll: -0.0176, r_hip_yaw: 0.1433, r_hip_roll: 0.0451, r_hip_pitch: 0.4322, r_knee: 0.6085, r_ankle_pitch: 0.3292,
    r_ankle_roll: -0.0056}
- beat: 4
  pose: {head_pan: -0.0827, head_tilt: -0.1278, l_shoulder_pitch: 0.4148, l_shoulder_roll: 0.1641, l_elbow: 0.7799, r_shoulder_pitch: 0.7514, r_shoulder_roll: -0.5087, r_elbow: 1.8374, l_hip_yaw: 0.1513,
    l_hip_roll: 0.0565, l_hip_pitch: 0.632, l_knee: 0.679, l_ankle_pitch: 0.1995, l_ankle_roll: -0.0176, r_hip_yaw: 0.1494, r_hip_roll: 0.0443, r_hip_pitch: 0.4323, r_knee: 0.608, r_ankle_pitch: 0.328,
    r_ankle_roll: -0.0052}
- beat: 4.125
  pose: {head_pan: -0.082, head_tilt: -0.1301, l_shoulder_pitch: 0.4149, l_shoulder_roll: 0.1651, l_elbow: 0.7726, r_shoulder_pitch: 0.7542, r_shoulder_roll: -0.5058, r_elbow: 1.8364, l_hip_yaw: 0.1567,
    l_hip_roll: 0.0561, l_hip_pitch: 0.6295, l_knee: 0.6806, l_ankle_pitch: 0.2019, l_ankle_roll: -0.0175, r_hip_yaw: 0.1548, r_hip_roll: 0.0436, r_hip_pitch: 0.4309, r_knee: 0.6079, r_ankle_pitch: 0.3278,
    r_ankle_roll: -0.0048}
- beat: 4.25
  pose: {head_pan: -0.0804, head_tilt: -0.1345, l_shoulder_pitch: 0.4121, l_shoulder_roll: 0.1635, l_elbow: 0.76, r_shoulder_pitch: 0.7549, r_shoulder_roll: -0.5047, r_elbow: 1.8372, l_hip_yaw: 0.1631,
    l_hip_roll: 0.0552, l_hip_pitch: 0.6215, l_knee: 0.684, l_ankle_pitch: 0.2077, l_ankle_roll: -0.0172, r_hip_yaw: 0.1612, r_hip_roll: 0.0424, r_hip_pitch: 0.4243, r_knee: 0.6092, r_ankle_pitch: 0.3301,
    r_ankle_roll: -0.0042}
- beat: 4.375
  pose: {head_pan: -0.0773, head_tilt: -0.1414, l_shoulder_pitch: 0.4017, l_shoulder_roll: 0.1577, l_elbow: 0.7461, r_shoulder_pitch: 0.7503, r_shoulder_roll: -0.5072, r_elbow: 1.8406, l_hip_yaw: 0.1682,
    l_hip_roll: 0.0543, l_hip_pitch: 0.6047, l_knee: 0.6903, l_ankle_pitch: 0.2184, l_ankle_roll: -0.0169, r_hip_yaw: 0.1664, r_hip_roll: 0.0411, r_hip_pitch: 0.4083, r_knee: 0.613, r_ankle_pitch: 0.3374,
    r_ankle_roll: -0.0036}
- beat: 4.5
  pose: {head_pan: -0.0736, head_tilt: -0.1473, l_shoulder_pitch: 0.3879, l_shoulder_roll: 0.1509, l_elbow: 0.7389, r_shoulder_pitch: 0.7391, r_shoulder_roll: -0.5094, r_elbow: 1.8426, l_hip_yaw: 0.1665,
    l_hip_roll: 0.0548, l_hip_pitch: 0.5844, l_knee: 0.6978, l_ankle_pitch: 0.2302, l_ankle_roll: -0.0169, r_hip_yaw: 0.165, r_hip_roll: 0.0417, r_hip_pitch: 0.3867, r_knee: 0.6182, r_ankle_pitch: 0.3483,
    r_ankle_roll: -0.0037}
- beat: 4.625
  pose: {head_pan: -0.07, head_tilt: -0.1492, l_shoulder_pitch: 0.3871, l_shoulder_roll: 0.1434, l_elbow: 0.7361, r_shoulder_pitch: 0.7314, r_shoulder_roll: -0.5104, r_elbow: 1.8399, l_hip_yaw: 0.1558,
    l_hip_roll: 0.054, l_hip_pitch: 0.5722, l_knee: 0.7002, l_ankle_pitch: 0.2347, l_ankle_roll: -0.0164, r_hip_yaw: 0.1545, r_hip_roll: 0.0414, r_hip_pitch: 0.3724, r_knee: 0.6233, r_ankle_pitch: 0.3575,
    r_ankle_roll: -0.0038}
- beat: 4.75
  pose: {head_pan: -0.068, head_tilt: -0.1477, l_shoulder_pitch: 0.3912, l_shoulder_roll: 0.1375, l_elbow: 0.74, r_shoulder_pitch: 0.7353, r_shoulder_roll: -0.5129, r_elbow: 1.838, l_hip_yaw: 0.1447, l_hip_roll: 0.0514,
    l_hip_pitch: 0.5698, l_knee: 0.6976, l_ankle_pitch: 0.2324, l_ankle_roll: -0.0153, r_hip_yaw: 0.1435, r_hip_roll: 0.0394, r_hip_pitch: 0.3693, r_knee: 0.6267, r_ankle_pitch: 0.3619, r_ankle_roll: -0.0033}
- beat: 4.875
  pose: {head_pan: -0.0674, head_tilt: -0.1453, l_shoulder_pitch: 0.3928, l_shoulder_roll: 0.1363, l_elbow: 0.746, r_shoulder_pitch: 0.7425, r_shoulder_roll: -0.515, r_elbow: 1.8394, l_hip_yaw: 0.1381,
    l_hip_roll: 0.05, l_hip_pitch: 0.5709, l_knee: 0.6953, l_ankle_pitch: 0.2297, l_ankle_roll: -0.0147, r_hip_yaw: 0.1368, r_hip_roll: 0.0384, r_hip_pitch: 0.3699, r_knee: 0.628, r_ankle_pitch: 0.3632,
    r_ankle_roll: -0.0031}
- beat: 5
  pose: {head_pan: -0.0673, head_tilt: -0.1435, l_shoulder_pitch: 0.3936, l_shoulder_roll: 0.1366, l_elbow: 0.75, r_shoulder_pitch: 0.7471, r_shoulder_roll: -0.5162, r_elbow: 1.841, l_hip_yaw: 0.1342, l_hip_roll: 0.0495,
    l_hip_pitch: 0.5719, l_knee: 0.694, l_ankle_pitch: 0.228, l_ankle_roll: -0.0146, r_hip_yaw: 0.133, r_hip_roll: 0.0382, r_hip_pitch: 0.3705, r_knee: 0.6285, r_ankle_pitch: 0.3638, r_ankle_roll: -0.0031}
- beat: 5.125
  pose: {head_pan: -0.0674, head_tilt: -0.1417, l_shoulder_pitch: 0.3948, l_shoulder_roll: 0.1379, l_elbow: 0.7534, r_shoulder_pitch: 0.7512, r_shoulder_roll: -0.5173, r_elbow: 1.843, l_hip_yaw: 0.1303,
    l_hip_roll: 0.0495, l_hip_pitch: 0.573, l_knee: 0.693, l_ankle_pitch: 0.2264, l_ankle_roll: -0.0145, r_hip_yaw: 0.1291, r_hip_roll: 0.0382, r_hip_pitch: 0.371, r_knee: 0.6288, r_ankle_pitch: 0.3643,
    r_ankle_roll: -0.0033}
- beat: 5.25
  pose: {head_pan: -0.0678, head_tilt: -0.139, l_shoulder_pitch: 0.3979, l_shoulder_roll: 0.1402, l_elbow: 0.7569, r_shoulder_pitch: 0.755, r_shoulder_roll: -0.5186, r_elbow: 1.8449, l_hip_yaw: 0.1236,
    l_hip_roll: 0.0497, l_hip_pitch: 0.5743, l_knee: 0.6919, l_ankle_pitch: 0.2244, l_ankle_roll: -0.0147, r_hip_yaw: 0.1225, r_hip_roll: 0.0388, r_hip_pitch: 0.3707, r_knee: 0.6294, r_ankle_pitch: 0.3654,
    r_ankle_roll: -0.0037}
- beat: 5.375
  pose: {head_pan: -0.0685, head_tilt: -0.1371, l_shoulder_pitch: 0.4018, l_shoulder_roll: 0.1419, l_elbow: 0.7574, r_shoulder_pitch: 0.7501, r_shoulder_roll: -0.5191, r_elbow: 1.842, l_hip_yaw: 0.1132,
    l_hip_roll: 0.0505, l_hip_pitch: 0.573, l_knee: 0.6919, l_ankle_pitch: 0.2235, l_ankle_roll: -0.0149, r_hip_yaw: 0.1121, r_hip_roll: 0.04, r_hip_pitch: 0.3664, r_knee: 0.6308, r_ankle_pitch: 0.3689,
    r_ankle_roll: -0.0044}
- beat: 5.5
  pose: {head_pan: -0.0679, head_tilt: -0.1368, l_shoulder_pitch: 0.3946, l_shoulder_roll: 0.1415, l_elbow: 0.7606, r_shoulder_pitch: 0.737, r_shoulder_roll: -0.5192, r_elbow: 1.8377, l_hip_yaw: 0.1031,
    l_hip_roll: 0.0496, l_hip_pitch: 0.5649, l_knee: 0.6935, l_ankle_pitch: 0.2262, l_ankle_roll: -0.0146, r_hip_yaw: 0.1021, r_hip_roll: 0.0395, r_hip_pitch: 0.3558, r_knee: 0.6343, r_ankle_pitch: 0.3759,
    r_ankle_roll: -0.0044}
- beat: 5.625
  pose: {head_pan: -0.0647, head_tilt: -0.1348, l_shoulder_pitch: 0.3793, l_shoulder_roll: 0.1428, l_elbow: 0.7635, r_shoulder_pitch: 0.7252, r_shoulder_roll: -0.5129, r_elbow: 1.8362, l_hip_yaw: 0.0958,
    l_hip_roll: 0.0495, l_hip_pitch: 0.554, l_knee: 0.6975, l_ankle_pitch: 0.2318, l_ankle_roll: -0.0147, r_hip_yaw: 0.0949, r_hip_roll: 0.0396, r_hip_pitch: 0.3421, r_knee: 0.6373, r_ankle_pitch: 0.3835,
    r_ankle_roll: -0.0048}
- beat: 5.75
  pose: {head_pan: -0.0564, head_tilt: -0.13, l_shoulder_pitch: 0.37, l_shoulder_roll: 0.145, l_elbow: 0.7609, r_shoulder_pitch: 0.7101, r_shoulder_roll: -0.5029, r_elbow: 1.8339, l_hip_yaw: 0.0872, l_hip_roll: 0.053,
    l_hip_pitch: 0.5478, l_knee: 0.7025, l_ankle_pitch: 0.2363, l_ankle_roll: -0.0161, r_hip_yaw: 0.0864, r_hip_roll: 0.0434, r_hip_pitch: 0.3305, r_knee: 0.6377, r_ankle_pitch: 0.3888, r_ankle_roll: -0.0064}
- beat: 5.875
  pose: {head_pan: -0.0465, head_tilt: -0.1254, l_shoulder_pitch: 0.3654, l_shoulder_roll: 0.1464, l_elbow: 0.7602, r_shoulder_pitch: 0.7023, r_shoulder_roll: -0.4989, r_elbow: 1.8354, l_hip_yaw: 0.0798,
    l_hip_roll: 0.0554, l_hip_pitch: 0.5453, l_knee: 0.7051, l_ankle_pitch: 0.2381, l_ankle_roll: -0.017, r_hip_yaw: 0.079, r_hip_roll: 0.0459, r_hip_pitch: 0.3241, r_knee: 0.6378, r_ankle_pitch: 0.3919,
    r_ankle_roll: -0.0075}
- beat: 6
  pose: {head_pan: -0.0393, head_tilt: -0.1231, l_shoulder_pitch: 0.3634, l_shoulder_roll: 0.147, l_elbow: 0.7601, r_shoulder_pitch: 0.6999, r_shoulder_roll: -0.4978, r_elbow: 1.8374, l_hip_yaw: 0.0751,
    l_hip_roll: 0.0564, l_hip_pitch: 0.5444, l_knee: 0.7062, l_ankle_pitch: 0.2386, l_ankle_roll: -0.0175, r_hip_yaw: 0.0744, r_hip_roll: 0.047, r_hip_pitch: 0.321, r_knee: 0.6379, r_ankle_pitch: 0.3936,
    r_ankle_roll: -0.0081}
- beat: 6.125
  pose: {head_pan: -0.0314, head_tilt: -0.122, l_shoulder_pitch: 0.3622, l_shoulder_roll: 0.1476, l_elbow: 0.7597, r_shoulder_pitch: 0.6992, r_shoulder_roll: -0.4975, r_elbow: 1.8395, l_hip_yaw: 0.0703,
    l_hip_roll: 0.0574, l_hip_pitch: 0.544, l_knee: 0.7069, l_ankle_pitch: 0.2386, l_ankle_roll: -0.0179, r_hip_yaw: 0.0696, r_hip_roll: 0.0481, r_hip_pitch: 0.3186, r_knee: 0.638, r_ankle_pitch: 0.395,
    r_ankle_roll: -0.0085}
- beat: 6.25
  pose: {head_pan: -0.0176, head_tilt: -0.1231, l_shoulder_pitch: 0.3618, l_shoulder_roll: 0.1486, l_elbow: 0.7579, r_shoulder_pitch: 0.6997, r_shoulder_roll: -0.4975, r_elbow: 1.842, l_hip_yaw: 0.0624,
    l_hip_roll: 0.0592, l_hip_pitch: 0.5445, l_knee: 0.7077, l_ankle_pitch: 0.2379, l_ankle_roll: -0.0186, r_hip_yaw: 0.0618, r_hip_roll: 0.05, r_hip_pitch: 0.3158, r_knee: 0.6379, r_ankle_pitch: 0.3968,
    r_ankle_roll: -0.0094}
- beat: 6.375
  pose: {head_pan: 0.0023, head_tilt: -0.1331, l_shoulder_pitch: 0.3635, l_shoulder_roll: 0.1514, l_elbow: 0.7536, r_shoulder_pitch: 0.6993, r_shoulder_roll: -0.4973, r_elbow: 1.8418, l_hip_yaw: 0.0512,
    l_hip_roll: 0.0631, l_hip_pitch: 0.548, l_knee: 0.7087, l_ankle_pitch: 0.2359, l_ankle_roll: -0.0201, r_hip_yaw: 0.0505, r_hip_roll: 0.0542, r_hip_pitch: 0.314, r_knee: 0.6366, r_ankle_pitch: 0.3978,
    r_ankle_roll: -0.0111}
- beat: 6.5
  pose: {head_pan: 0.0181, head_tilt: -0.1519, l_shoulder_pitch: 0.3645, l_shoulder_roll: 0.1573, l_elbow: 0.753, r_shoulder_pitch: 0.695, r_shoulder_roll: -0.4975, r_elbow: 1.8396, l_hip_yaw: 0.0402, l_hip_roll: 0.069,
    l_hip_pitch: 0.5547, l_knee: 0.7096, l_ankle_pitch: 0.2328, l_ankle_roll: -0.0223, r_hip_yaw: 0.0395, r_hip_roll: 0.0601, r_hip_pitch: 0.3148, r_knee: 0.6339, r_ankle_pitch: 0.3969, r_ankle_roll: -0.0134}
- beat: 6.625
  pose: {head_pan: 0.0224, head_tilt: -0.1647, l_shoulder_pitch: 0.3644, l_shoulder_roll: 0.1624, l_elbow: 0.7576, r_shoulder_pitch: 0.6925, r_shoulder_roll: -0.4992, r_elbow: 1.8398, l_hip_yaw: 0.0332,
    l_hip_roll: 0.0728, l_hip_pitch: 0.5613, l_knee: 0.709, l_ankle_pitch: 0.2292, l_ankle_roll: -0.0238, r_hip_yaw: 0.0325, r_hip_roll: 0.0639, r_hip_pitch: 0.3179, r_knee: 0.6318, r_ankle_pitch: 0.3953,
    r_ankle_roll: -0.0149}
- beat: 6.75
  pose: {head_pan: 0.0215, head_tilt: -0.166, l_shoulder_pitch: 0.3657, l_shoulder_roll: 0.1633, l_elbow: 0.762, r_shoulder_pitch: 0.6916, r_shoulder_roll: -0.5003, r_elbow: 1.8397, l_hip_yaw: 0.0299, l_hip_roll: 0.0737,
    l_hip_pitch: 0.5655, l_knee: 0.7072, l_ankle_pitch: 0.2262, l_ankle_roll: -0.0241, r_hip_yaw: 0.0291, r_hip_roll: 0.0648, r_hip_pitch: 0.3214, r_knee: 0.6311, r_ankle_pitch: 0.3942, r_ankle_roll: -0.0152}
- beat: 6.875
  pose: {head_pan: 0.0206, head_tilt: -0.1641, l_shoulder_pitch: 0.3668, l_shoulder_roll: 0.1623, l_elbow: 0.7651, r_shoulder_pitch: 0.6909, r_shoulder_roll: -0.5005, r_elbow: 1.8394, l_hip_yaw: 0.0285,
    l_hip_roll: 0.0735, l_hip_pitch: 0.5677, l_knee: 0.7057, l_ankle_pitch: 0.2243, l_ankle_roll: -0.0241, r_hip_yaw: 0.0278, r_hip_roll: 0.0647, r_hip_pitch: 0.3238, r_knee: 0.631, r_ankle_pitch: 0.3935,
    r_ankle_roll: -0.0152}
- beat: 7
  pose: {head_pan: 0.0201, head_tilt: -0.1624, l_shoulder_pitch: 0.3676, l_shoulder_roll: 0.1612, l_elbow: 0.7669, r_shoulder_pitch: 0.6906, r_shoulder_roll: -0.5005, r_elbow: 1.8393, l_hip_yaw: 0.0281,
    l_hip_roll: 0.0733, l_hip_pitch: 0.5689, l_knee: 0.7048, l_ankle_pitch: 0.2233, l_ankle_roll: -0.024, r_hip_yaw: 0.0273, r_hip_roll: 0.0644, r_hip_pitch: 0.3253, r_knee: 0.6311, r_ankle_pitch: 0.3931,
    r_ankle_roll: -0.0151}
- beat: 7.125
  pose: {head_pan: 0.0196, head_tilt: -0.1606, l_shoulder_pitch: 0.3685, l_shoulder_roll: 0.16, l_elbow: 0.7685, r_shoulder_pitch: 0.6904, r_shoulder_roll: -0.5005, r_elbow: 1.8392, l_hip_yaw: 0.0278, l_hip_roll: 0.0729,
    l_hip_pitch: 0.5699, l_knee: 0.7039, l_ankle_pitch: 0.2223, l_ankle_roll: -0.0238, r_hip_yaw: 0.027, r_hip_roll: 0.0641, r_hip_pitch: 0.3267, r_knee: 0.6311, r_ankle_pitch: 0.3927, r_ankle_roll: -0.015}
- beat: 7.25
  pose: {head_pan: 0.0189, head_tilt: -0.1578, l_shoulder_pitch: 0.3701, l_shoulder_roll: 0.1578, l_elbow: 0.7705, r_shoulder_pitch: 0.6905, r_shoulder_roll: -0.5006, r_elbow: 1.8393, l_hip_yaw: 0.0275,
    l_hip_roll: 0.0723, l_hip_pitch: 0.5715, l_knee: 0.7025, l_ankle_pitch: 0.2207, l_ankle_roll: -0.0235, r_hip_yaw: 0.0267, r_hip_roll: 0.0635, r_hip_pitch: 0.329, r_knee: 0.6313, r_ankle_pitch: 0.392,
    r_ankle_roll: -0.0147}
- beat: 7.375
  pose: {head_pan: 0.0181, head_tilt: -0.1544, l_shoulder_pitch: 0.373, l_shoulder_roll: 0.1547, l_elbow: 0.772, r_shoulder_pitch: 0.6914, r_shoulder_roll: -0.5012, r_elbow: 1.8394, l_hip_yaw: 0.0277, l_hip_roll: 0.0712,
    l_hip_pitch: 0.5734, l_knee: 0.7005, l_ankle_pitch: 0.2188, l_ankle_roll: -0.0231, r_hip_yaw: 0.0269, r_hip_roll: 0.0624, r_hip_pitch: 0.332, r_knee: 0.6315, r_ankle_pitch: 0.3911, r_ankle_roll: -0.0143}
- beat: 7.5
  pose: {head_pan: 0.0183, head_tilt: -0.1529, l_shoulder_pitch: 0.3757, l_shoulder_roll: 0.1524, l_elbow: 0.7733, r_shoulder_pitch: 0.6934, r_shoulder_roll: -0.5027, r_elbow: 1.8393, l_hip_yaw: 0.0282,
    l_hip_roll: 0.0698, l_hip_pitch: 0.5744, l_knee: 0.6988, l_ankle_pitch: 0.2174, l_ankle_roll: -0.0226, r_hip_yaw: 0.0274, r_hip_roll: 0.061, r_hip_pitch: 0.3344, r_knee: 0.632, r_ankle_pitch: 0.3906,
    r_ankle_roll: -0.0138}
- beat: 7.625
  pose: {head_pan: 0.0195, head_tilt: -0.1535, l_shoulder_pitch: 0.3762, l_shoulder_roll: 0.1514, l_elbow: 0.7739, r_shoulder_pitch: 0.6941, r_shoulder_roll: -0.5041, r_elbow: 1.8393, l_hip_yaw: 0.0286,
    l_hip_roll: 0.0689, l_hip_pitch: 0.5741, l_knee: 0.6982, l_ankle_pitch: 0.2171, l_ankle_roll: -0.0222, r_hip_yaw: 0.0278, r_hip_roll: 0.0602, r_hip_pitch: 0.3348, r_knee: 0.6324, r_ankle_pitch: 0.3907,
    r_ankle_roll: -0.0134}
- beat: 7.75
  pose: {head_pan: 0.0204, head_tilt: -0.1535, l_shoulder_pitch: 0.3757, l_shoulder_roll: 0.1509, l_elbow: 0.7734, r_shoulder_pitch: 0.694, r_shoulder_roll: -0.5053, r_elbow: 1.8401, l_hip_yaw: 0.0286,
    l_hip_roll: 0.0689, l_hip_pitch: 0.5737, l_knee: 0.6984, l_ankle_pitch: 0.2174, l_ankle_roll: -0.0222, r_hip_yaw: 0.0278, r_hip_roll: 0.0601, r_hip_pitch: 0.3343, r_knee: 0.6325, r_ankle_pitch: 0.3909,
    r_ankle_roll: -0.0134}
- beat: 7.875
  pose: {head_pan: 0.0206, head_tilt: -0.1527, l_shoulder_pitch: 0.3754, l_shoulder_roll: 0.1506, l_elbow: 0.7729, r_shoulder_pitch: 0.6943, r_shoulder_roll: -0.5061, r_elbow: 1.8409, l_hip_yaw: 0.0283,
    l_hip_roll: 0.0692, l_hip_pitch: 0.5737, l_knee: 0.6987, l_ankle_pitch: 0.2176, l_ankle_roll: -0.0223, r_hip_yaw: 0.0275, r_hip_roll: 0.0605, r_hip_pitch: 0.3339, r_knee: 0.6323, r_ankle_pitch: 0.3909,
    r_ankle_roll: -0.0135}
- beat: 8
  pose: {head_pan: 0.0205, head_tilt: -0.1519, l_shoulder_pitch: 0.3753, l_shoulder_roll: 0.1504, l_elbow: 0.7725, r_shoulder_pitch: 0.6948, r_shoulder_roll: -0.5066, r_elbow: 1.8413, l_hip_yaw: 0.028,
    l_hip_roll: 0.0697, l_hip_pitch: 0.5738, l_knee: 0.699, l_ankle_pitch: 0.2177, l_ankle_roll: -0.0224, r_hip_yaw: 0.0272, r_hip_roll: 0.0609, r_hip_pitch: 0.3337, r_knee: 0.6321, r_ankle_pitch: 0.3909,
    r_ankle_roll: -0.0136}
- beat: 8.125
  pose: {head_pan: 0.0202, head_tilt: -0.1509, l_shoulder_pitch: 0.3752, l_shoulder_roll: 0.1503, l_elbow: 0.7722, r_shoulder_pitch: 0.6952, r_shoulder_roll: -0.5072, r_elbow: 1.8417, l_hip_yaw: 0.0276,
    l_hip_roll: 0.0702, l_hip_pitch: 0.5741, l_knee: 0.6993, l_ankle_pitch: 0.2178, l_ankle_roll: -0.0226, r_hip_yaw: 0.0268, r_hip_roll: 0.0614, r_hip_pitch: 0.3335, r_knee: 0.6318, r_ankle_pitch: 0.3908,
    r_ankle_roll: -0.0138}
- beat: 8.25
  pose: {head_pan: 0.0185, head_tilt: -0.1487, l_shoulder_pitch: 0.3756, l_shoulder_roll: 0.1499, l_elbow: 0.772, r_shoulder_pitch: 0.6961, r_shoulder_roll: -0.5083, r_elbow: 1.842, l_hip_yaw: 0.0265, l_hip_roll: 0.0715,
    l_hip_pitch: 0.5749, l_knee: 0.7001, l_ankle_pitch: 0.2178, l_ankle_roll: -0.0231, r_hip_yaw: 0.0257, r_hip_roll: 0.0627, r_hip_pitch: 0.3332, r_knee: 0.6311, r_ankle_pitch: 0.3906, r_ankle_roll: -0.0142}
- beat: 8.375
  pose: {head_pan: 0.0123, head_tilt: -0.144, l_shoulder_pitch: 0.377, l_shoulder_roll: 0.1489, l_elbow: 0.7719, r_shoulder_pitch: 0.6977, r_shoulder_roll: -0.5099, r_elbow: 1.8414, l_hip_yaw: 0.0241, l_hip_roll: 0.0742,
    l_hip_pitch: 0.5765, l_knee: 0.7015, l_ankle_pitch: 0.2179, l_ankle_roll: -0.024, r_hip_yaw: 0.0232, r_hip_roll: 0.0654, r_hip_pitch: 0.3323, r_knee: 0.6298, r_ankle_pitch: 0.3903, r_ankle_roll: -0.0151}
- beat: 8.5
  pose: {head_pan: -0.0042, head_tilt: -0.1364, l_shoulder_pitch: 0.3781, l_shoulder_roll: 0.1473, l_elbow: 0.77, r_shoulder_pitch: 0.7016, r_shoulder_roll: -0.5097, r_elbow: 1.8385, l_hip_yaw: 0.0215,
    l_hip_roll: 0.0766, l_hip_pitch: 0.5769, l_knee: 0.7034, l_ankle_pitch: 0.2186, l_ankle_roll: -0.0247, r_hip_yaw: 0.0207, r_hip_roll: 0.0678, r_hip_pitch: 0.3303, r_knee: 0.6287, r_ankle_pitch: 0.3906,
    r_ankle_roll: -0.0158}
- beat: 8.625
  pose: {head_pan: -0.0258, head_tilt: -0.1289, l_shoulder_pitch: 0.3779, l_shoulder_roll: 0.1456, l_elbow: 0.7658, r_shoulder_pitch: 0.7067, r_shoulder_roll: -0.507, r_elbow: 1.8378, l_hip_yaw: 0.0217,
    l_hip_roll: 0.0748, l_hip_pitch: 0.5749, l_knee: 0.703, l_ankle_pitch: 0.2191, l_ankle_roll: -0.0241, r_hip_yaw: 0.0209, r_hip_roll: 0.066, r_hip_pitch: 0.3292, r_knee: 0.6299, r_ankle_pitch: 0.3916,
    r_ankle_roll: -0.0152}
- beat: 8.75
  pose: {head_pan: -0.0435, head_tilt: -0.1265, l_shoulder_pitch: 0.3774, l_shoulder_roll: 0.1443, l_elbow: 0.7639, r_shoulder_pitch: 0.7089, r_shoulder_roll: -0.504, r_elbow: 1.839, l_hip_yaw: 0.0241,
    l_hip_roll: 0.0702, l_hip_pitch: 0.5726, l_knee: 0.7002, l_ankle_pitch: 0.2184, l_ankle_roll: -0.0224, r_hip_yaw: 0.0233, r_hip_roll: 0.0615, r_hip_pitch: 0.3306, r_knee: 0.6323, r_ankle_pitch: 0.3925,
    r_ankle_roll: -0.0136}
- beat: 8.875
  pose: {head_pan: -0.0542, head_tilt: -0.1279, l_shoulder_pitch: 0.3771, l_shoulder_roll: 0.1433, l_elbow: 0.7635, r_shoulder_pitch: 0.7096, r_shoulder_roll: -0.5021, r_elbow: 1.8397, l_hip_yaw: 0.0264,
    l_hip_roll: 0.066, l_hip_pitch: 0.5712, l_knee: 0.6974, l_ankle_pitch: 0.2174, l_ankle_roll: -0.0209, r_hip_yaw: 0.0256, r_hip_roll: 0.0573, r_hip_pitch: 0.3326, r_knee: 0.6345, r_ankle_pitch: 0.393,
    r_ankle_roll: -0.0122}
- beat: 9
  pose: {head_pan: -0.0598, head_tilt: -0.1299, l_shoulder_pitch: 0.377, l_shoulder_roll: 0.1425, l_elbow: 0.7634, r_shoulder_pitch: 0.7099, r_shoulder_roll: -0.5012, r_elbow: 1.84, l_hip_yaw: 0.0279, l_hip_roll: 0.063,
    l_hip_pitch: 0.5703, l_knee: 0.6953, l_ankle_pitch: 0.2165, l_ankle_roll: -0.0199, r_hip_yaw: 0.0271, r_hip_roll: 0.0544, r_hip_pitch: 0.3342, r_knee: 0.636, r_ankle_pitch: 0.3933, r_ankle_roll: -0.0112}
- beat: 9.125
  pose: {head_pan: -0.0645, head_tilt: -0.1326, l_shoulder_pitch: 0.3772, l_shoulder_roll: 0.1414, l_elbow: 0.7635, r_shoulder_pitch: 0.7101, r_shoulder_roll: -0.5006, r_elbow: 1.8402, l_hip_yaw: 0.0294,
    l_hip_roll: 0.0598, l_hip_pitch: 0.5695, l_knee: 0.6929, l_ankle_pitch: 0.2154, l_ankle_roll: -0.0187, r_hip_yaw: 0.0286, r_hip_roll: 0.0512, r_hip_pitch: 0.3361, r_knee: 0.6377, r_ankle_pitch: 0.3936,
    r_ankle_roll: -0.0101}
- beat: 9.25
  pose: {head_pan: -0.0695, head_tilt: -0.1382, l_shoulder_pitch: 0.3783, l_shoulder_roll: 0.1391, l_elbow: 0.7636, r_shoulder_pitch: 0.7101, r_shoulder_roll: -0.5005, r_elbow: 1.8404, l_hip_yaw: 0.0316,
    l_hip_roll: 0.0538, l_hip_pitch: 0.5683, l_knee: 0.6884, l_ankle_pitch: 0.2132, l_ankle_roll: -0.0166, r_hip_yaw: 0.0308, r_hip_roll: 0.0453, r_hip_pitch: 0.3397, r_knee: 0.6408, r_ankle_pitch: 0.3941,
    r_ankle_roll: -0.008}
- beat: 9.375
  pose: {head_pan: -0.0686, head_tilt: -0.1458, l_shoulder_pitch: 0.3835, l_shoulder_roll: 0.134, l_elbow: 0.7636, r_shoulder_pitch: 0.7089, r_shoulder_roll: -0.5035, r_elbow: 1.8408, l_hip_yaw: 0.0339,
    l_hip_roll: 0.0443, l_hip_pitch: 0.5673, l_knee: 0.6806, l_ankle_pitch: 0.2088, l_ankle_roll: -0.0132, r_hip_yaw: 0.0331, r_hip_roll: 0.0359, r_hip_pitch: 0.3464, r_knee: 0.6459, r_ankle_pitch: 0.3949,
    r_ankle_roll: -0.0047}
- beat: 9.5
  pose: {head_pan: -0.0602, head_tilt: -0.1483, l_shoulder_pitch: 0.3942, l_shoulder_roll: 0.1283, l_elbow: 0.7644, r_shoulder_pitch: 0.7062, r_shoulder_roll: -0.5109, r_elbow: 1.8411, l_hip_yaw: 0.0355,
    l_hip_roll: 0.035, l_hip_pitch: 0.5675, l_knee: 0.6725, l_ankle_pitch: 0.2035, l_ankle_roll: -0.0098, r_hip_yaw: 0.0346, r_hip_roll: 0.0267, r_hip_pitch: 0.3541, r_knee: 0.6508, r_ankle_pitch: 0.3953,
    r_ankle_roll: -0.0015}
- beat: 9.625
  pose: {head_pan: -0.0533, head_tilt: -0.1465, l_shoulder_pitch: 0.4051, l_shoulder_roll: 0.1246, l_elbow: 0.7636, r_shoulder_pitch: 0.706, r_shoulder_roll: -0.5189, r_elbow: 1.8402, l_hip_yaw: 0.0382,
    l_hip_roll: 0.0301, l_hip_pitch: 0.567, l_knee: 0.6688, l_ankle_pitch: 0.2016, l_ankle_roll: -0.0079, r_hip_yaw: 0.0373, r_hip_roll: 0.0218, r_hip_pitch: 0.3578, r_knee: 0.6534, r_ankle_pitch: 0.3952,
    r_ankle_roll: 0.0004}
- beat: 9.75
  pose: {head_pan: -0.051, head_tilt: -0.1462, l_shoulder_pitch: 0.4107, l_shoulder_roll: 0.1225, l_elbow: 0.7633, r_shoulder_pitch: 0.7084, r_shoulder_roll: -0.5232, r_elbow: 1.8396, l_hip_yaw: 0.0432,
    l_hip_roll: 0.0275, l_hip_pitch: 0.5648, l_knee: 0.6683, l_ankle_pitch: 0.2025, l_ankle_roll: -0.0069, r_hip_yaw: 0.0424, r_hip_roll: 0.0191, r_hip_pitch: 0.3583, r_knee: 0.6544, r_ankle_pitch: 0.3951,
    r_ankle_roll: 0.0015}
- beat: 9.875
  pose: {head_pan: -0.0504, head_tilt: -0.1467, l_shoulder_pitch: 0.4123, l_shoulder_roll: 0.1217, l_elbow: 0.7641, r_shoulder_pitch: 0.7102, r_shoulder_roll: -0.524, r_elbow: 1.8396, l_hip_yaw: 0.0485,
    l_hip_roll: 0.0258, l_hip_pitch: 0.5625, l_knee: 0.6686, l_ankle_pitch: 0.2041, l_ankle_roll: -0.0063, r_hip_yaw: 0.0476, r_hip_roll: 0.0174, r_hip_pitch: 0.3581, r_knee: 0.655, r_ankle_pitch: 0.3949,
    r_ankle_roll: 0.0022}
- beat: 10
  pose: {head_pan: -0.0502, head_tilt: -0.147, l_shoulder_pitch: 0.4128, l_shoulder_roll: 0.1215, l_elbow: 0.7648, r_shoulder_pitch: 0.7111, r_shoulder_roll: -0.5239, r_elbow: 1.8399, l_hip_yaw: 0.0522,
    l_hip_roll: 0.0247, l_hip_pitch: 0.561, l_knee: 0.6688, l_ankle_pitch: 0.2052, l_ankle_roll: -0.0059, r_hip_yaw: 0.0514, r_hip_roll: 0.0162, r_hip_pitch: 0.3581, r_knee: 0.6553, r_ankle_pitch: 0.3946,
    r_ankle_roll: 0.0026}
- beat: 10.125
  pose: {head_pan: -0.0501, head_tilt: -0.1472, l_shoulder_pitch: 0.413, l_shoulder_roll: 0.1216, l_elbow: 0.7654, r_shoulder_pitch: 0.7117, r_shoulder_roll: -0.5232, r_elbow: 1.8402, l_hip_yaw: 0.0567,
    l_hip_roll: 0.0235, l_hip_pitch: 0.5594, l_knee: 0.669, l_ankle_pitch: 0.2064, l_ankle_roll: -0.0054, r_hip_yaw: 0.0559, r_hip_roll: 0.0149, r_hip_pitch: 0.3581, r_knee: 0.6557, r_ankle_pitch: 0.3943,
    r_ankle_roll: 0.0032}
- beat: 10.25
  pose: {head_pan: -0.0499, head_tilt: -0.1474, l_shoulder_pitch: 0.4131, l_shoulder_roll: 0.1219, l_elbow: 0.7659, r_shoulder_pitch: 0.7122, r_shoulder_roll: -0.5217, r_elbow: 1.8409, l_hip_yaw: 0.0652,
    l_hip_roll: 0.0211, l_hip_pitch: 0.5564, l_knee: 0.6693, l_ankle_pitch: 0.2086, l_ankle_roll: -0.0046, r_hip_yaw: 0.0644, r_hip_roll: 0.0124, r_hip_pitch: 0.3584, r_knee: 0.6563, r_ankle_pitch: 0.3936,
    r_ankle_roll: 0.0041}
- beat: 10.375
  pose: {head_pan: -0.0496, head_tilt: -0.1474, l_shoulder_pitch: 0.4132, l_shoulder_roll: 0.1223, l_elbow: 0.7653, r_shoulder_pitch: 0.7122, r_shoulder_roll: -0.5196, r_elbow: 1.842, l_hip_yaw: 0.081,
    l_hip_roll: 0.0171, l_hip_pitch: 0.5515, l_knee: 0.6696, l_ankle_pitch: 0.2125, l_ankle_roll: -0.0032, r_hip_yaw: 0.0801, r_hip_roll: 0.0079, r_hip_pitch: 0.3596, r_knee: 0.6573, r_ankle_pitch: 0.392,
    r_ankle_roll: 0.0059}
- beat: 10.5
  pose: {head_pan: -0.0491, head_tilt: -0.1467, l_shoulder_pitch: 0.4141, l_shoulder_roll: 0.1223, l_elbow: 0.7649, r_shoulder_pitch: 0.7132, r_shoulder_roll: -0.5196, r_elbow: 1.8433, l_hip_yaw: 0.102,
    l_hip_roll: 0.0126, l_hip_pitch: 0.5466, l_knee: 0.67, l_ankle_pitch: 0.217, l_ankle_roll: -0.0016, r_hip_yaw: 0.1011, r_hip_roll: 0.0028, r_hip_pitch: 0.3623, r_knee: 0.6578, r_ankle_pitch: 0.389,
    r_ankle_roll: 0.0082}
- beat: 10.625
  pose: {head_pan: -0.0493, head_tilt: -0.1447, l_shoulder_pitch: 0.4191, l_shoulder_roll: 0.1201, l_elbow: 0.7665, r_shoulder_pitch: 0.7154, r_shoulder_roll: -0.5255, r_elbow: 1.8463, l_hip_yaw: 0.118,
    l_hip_roll: 0.0106, l_hip_pitch: 0.5455, l_knee: 0.6705, l_ankle_pitch: 0.2196, l_ankle_roll: -0.0009, r_hip_yaw: 0.117, r_hip_roll: 0.0002, r_hip_pitch: 0.3662, r_knee: 0.6568, r_ankle_pitch: 0.3852,
    r_ankle_roll: 0.0095}
- beat: 10.75
  pose: {head_pan: -0.0501, head_tilt: -0.1427, l_shoulder_pitch: 0.4255, l_shoulder_roll: 0.1165, l_elbow: 0.7692, r_shoulder_pitch: 0.7188, r_shoulder_roll: -0.5358, r_elbow: 1.8509, l_hip_yaw: 0.1228,
    l_hip_roll: 0.0111, l_hip_pitch: 0.5465, l_knee: 0.6711, l_ankle_pitch: 0.2203, l_ankle_roll: -0.0008, r_hip_yaw: 0.1218, r_hip_roll: 0.0005, r_hip_pitch: 0.3679, r_knee: 0.6555, r_ankle_pitch: 0.3832,
    r_ankle_roll: 0.0098}
- beat: 10.875
  pose: {head_pan: -0.0506, head_tilt: -0.1425, l_shoulder_pitch: 0.4276, l_shoulder_roll: 0.1147, l_elbow: 0.7716, r_shoulder_pitch: 0.7212, r_shoulder_roll: -0.5419, r_elbow: 1.8527, l_hip_yaw: 0.1226,
    l_hip_roll: 0.0123, l_hip_pitch: 0.5464, l_knee: 0.6723, l_ankle_pitch: 0.221, l_ankle_roll: -0.0012, r_hip_yaw: 0.1216, r_hip_roll: 0.0018, r_hip_pitch: 0.3668, r_knee: 0.6548, r_ankle_pitch: 0.3831,
    r_ankle_roll: 0.0094}
- beat: 11
  pose: {head_pan: -0.0507, head_tilt: -0.1428, l_shoulder_pitch: 0.4271, l_shoulder_roll: 0.1143, l_elbow: 0.7729, r_shoulder_pitch: 0.7221, r_shoulder_roll: -0.5438, r_elbow: 1.8526, l_hip_yaw: 0.1215,
    l_hip_roll: 0.0136, l_hip_pitch: 0.5457, l_knee: 0.6736, l_ankle_pitch: 0.222, l_ankle_roll: -0.0016, r_hip_yaw: 0.1205, r_hip_roll: 0.0031, r_hip_pitch: 0.3647, r_knee: 0.6543, r_ankle_pitch: 0.3837,
    r_ankle_roll: 0.009}
- beat: 11.125
  pose: {head_pan: -0.0508, head_tilt: -0.1433, l_shoulder_pitch: 0.4258, l_shoulder_roll: 0.1144, l_elbow: 0.7739, r_shoulder_pitch: 0.7221, r_shoulder_roll: -0.5443, r_elbow: 1.8517, l_hip_yaw: 0.12,
    l_hip_roll: 0.0153, l_hip_pitch: 0.5447, l_knee: 0.6754, l_ankle_pitch: 0.2233, l_ankle_roll: -0.0021, r_hip_yaw: 0.1191, r_hip_roll: 0.0049, r_hip_pitch: 0.362, r_knee: 0.6538, r_ankle_pitch: 0.3844,
    r_ankle_roll: 0.0084}
- beat: 11.25
  pose: {head_pan: -0.0506, head_tilt: -0.1441, l_shoulder_pitch: 0.4222, l_shoulder_roll: 0.1155, l_elbow: 0.7744, r_shoulder_pitch: 0.7198, r_shoulder_roll: -0.5414, r_elbow: 1.8485, l_hip_yaw: 0.1164,
    l_hip_roll: 0.0195, l_hip_pitch: 0.5429, l_knee: 0.6792, l_ankle_pitch: 0.2259, l_ankle_roll: -0.0036, r_hip_yaw: 0.1155, r_hip_roll: 0.0091, r_hip_pitch: 0.3562, r_knee: 0.6525, r_ankle_pitch: 0.3859,
    r_ankle_roll: 0.0068}
- beat: 11.375
  pose: {head_pan: -0.0499, head_tilt: -0.1445, l_shoulder_pitch: 0.4167, l_shoulder_roll: 0.1196, l_elbow: 0.7722, r_shoulder_pitch: 0.7109, r_shoulder_roll: -0.5294, r_elbow: 1.8415, l_hip_yaw: 0.1072,
    l_hip_roll: 0.0291, l_hip_pitch: 0.5425, l_knee: 0.6865, l_ankle_pitch: 0.2296, l_ankle_roll: -0.0071, r_hip_yaw: 0.1063, r_hip_roll: 0.019, r_hip_pitch: 0.3466, r_knee: 0.6488, r_ankle_pitch: 0.3877,
    r_ankle_roll: 0.003}
- beat: 11.5
  pose: {head_pan: -0.0485, head_tilt: -0.1437, l_shoulder_pitch: 0.4133, l_shoulder_roll: 0.1237, l_elbow: 0.7693, r_shoulder_pitch: 0.7035, r_shoulder_roll: -0.5165, r_elbow: 1.8385, l_hip_yaw: 0.0878,
    l_hip_roll: 0.0412, l_hip_pitch: 0.5465, l_knee: 0.6933, l_ankle_pitch: 0.2302, l_ankle_roll: -0.0115, r_hip_yaw: 0.087, r_hip_roll: 0.0317, r_hip_pitch: 0.3376, r_knee: 0.6441, r_ankle_pitch: 0.3899,
    r_ankle_roll: -0.0019}
- beat: 11.625
  pose: {head_pan: -0.0477, head_tilt: -0.1419, l_shoulder_pitch: 0.4142, l_shoulder_roll: 0.126, l_elbow: 0.7701, r_shoulder_pitch: 0.711, r_shoulder_roll: -0.5147, r_elbow: 1.8429, l_hip_yaw: 0.0606,
    l_hip_roll: 0.0497, l_hip_pitch: 0.5527, l_knee: 0.6955, l_ankle_pitch: 0.2261, l_ankle_roll: -0.0146, r_hip_yaw: 0.0599, r_hip_roll: 0.0407, r_hip_pitch: 0.3316, r_knee: 0.6419, r_ankle_pitch: 0.3935,
    r_ankle_roll: -0.0055}
- beat: 11.75
  pose: {head_pan: -0.0476, head_tilt: -0.1407, l_shoulder_pitch: 0.4203, l_shoulder_roll: 0.1272, l_elbow: 0.7693, r_shoulder_pitch: 0.7165, r_shoulder_roll: -0.5147, r_elbow: 1.8415, l_hip_yaw: 0.0343,
    l_hip_roll: 0.0552, l_hip_pitch: 0.5595, l_knee: 0.6947, l_ankle_pitch: 0.2198, l_ankle_roll: -0.0167, r_hip_yaw: 0.0335, r_hip_roll: 0.0465, r_hip_pitch: 0.329, r_knee: 0.6413, r_ankle_pitch: 0.3968,
    r_ankle_roll: -0.008}
- beat: 11.875
  pose: {head_pan: -0.0476, head_tilt: -0.1402, l_shoulder_pitch: 0.4245, l_shoulder_roll: 0.1275, l_elbow: 0.7686, r_shoulder_pitch: 0.719, r_shoulder_roll: -0.5154, r_elbow: 1.8401, l_hip_yaw: 0.0165,
    l_hip_roll: 0.0579, l_hip_pitch: 0.5642, l_knee: 0.693, l_ankle_pitch: 0.2148, l_ankle_roll: -0.0178, r_hip_yaw: 0.0157, r_hip_roll: 0.0494, r_hip_pitch: 0.3282, r_knee: 0.6414, r_ankle_pitch: 0.3992,
    r_ankle_roll: -0.0092}
- beat: 12
  pose: {head_pan: -0.0476, head_tilt: -0.1399, l_shoulder_pitch: 0.4268, l_shoulder_roll: 0.1279, l_elbow: 0.7684, r_shoulder_pitch: 0.7208, r_shoulder_roll: -0.5162, r_elbow: 1.8398, l_hip_yaw: 0.0059,
    l_hip_roll: 0.0592, l_hip_pitch: 0.5669, l_knee: 0.6916, l_ankle_pitch: 0.2116, l_ankle_roll: -0.0184, r_hip_yaw: 0.0052, r_hip_roll: 0.0506, r_hip_pitch: 0.328, r_knee: 0.6417, r_ankle_pitch: 0.4007,
    r_ankle_roll: -0.0098}
- beat: 12.125
  pose: {head_pan: -0.0477, head_tilt: -0.1397, l_shoulder_pitch: 0.4291, l_shoulder_roll: 0.1283, l_elbow: 0.7683, r_shoulder_pitch: 0.7229, r_shoulder_roll: -0.5171, r_elbow: 1.8399, l_hip_yaw: -0.0046,
    l_hip_roll: 0.0603, l_hip_pitch: 0.5697, l_knee: 0.69, l_ankle_pitch: 0.2083, l_ankle_roll: -0.0189, r_hip_yaw: -0.0054, r_hip_roll: 0.0517, r_hip_pitch: 0.3279, r_knee: 0.6422, r_ankle_pitch: 0.4022,
    r_ankle_roll: -0.0103}
- beat: 12.25
  pose: {head_pan: -0.0479, head_tilt: -0.1394, l_shoulder_pitch: 0.4331, l_shoulder_roll: 0.1293, l_elbow: 0.7681, r_shoulder_pitch: 0.727, r_shoulder_roll: -0.519, r_elbow: 1.8412, l_hip_yaw: -0.0223,
    l_hip_roll: 0.0615, l_hip_pitch: 0.5742, l_knee: 0.6865, l_ankle_pitch: 0.2023, l_ankle_roll: -0.0196, r_hip_yaw: -0.0231, r_hip_roll: 0.0528, r_hip_pitch: 0.3285, r_knee: 0.6435, r_ankle_pitch: 0.4049,
    r_ankle_roll: -0.0109}
- beat: 12.375
  pose: {head_pan: -0.0486, head_tilt: -0.1397, l_shoulder_pitch: 0.4409, l_shoulder_roll: 0.1298, l_elbow: 0.768, r_shoulder_pitch: 0.7343, r_shoulder_roll: -0.5237, r_elbow: 1.8442, l_hip_yaw: -0.0501,
    l_hip_roll: 0.0612, l_hip_pitch: 0.5809, l_knee: 0.6788, l_ankle_pitch: 0.1915, l_ankle_roll: -0.02, r_hip_yaw: -0.0509, r_hip_roll: 0.0522, r_hip_pitch: 0.3311, r_knee: 0.6472, r_ankle_pitch: 0.4096,
    r_ankle_roll: -0.011}
- beat: 12.5
  pose: {head_pan: -0.05, head_tilt: -0.1416, l_shoulder_pitch: 0.4509, l_shoulder_roll: 0.1309, l_elbow: 0.7683, r_shoulder_pitch: 0.7414, r_shoulder_roll: -0.5263, r_elbow: 1.8415, l_hip_yaw: -0.0829,
    l_hip_roll: 0.0587, l_hip_pitch: 0.5882, l_knee: 0.6673, l_ankle_pitch: 0.1774, l_ankle_roll: -0.0199, r_hip_yaw: -0.0839, r_hip_roll: 0.049, r_hip_pitch: 0.3358, r_knee: 0.6535, r_ankle_pitch: 0.4159,
    r_ankle_roll: -0.0102}
- beat: 12.625
  pose: {head_pan: -0.0519, head_tilt: -0.1431, l_shoulder_pitch: 0.4564, l_shoulder_roll: 0.1376, l_elbow: 0.7655, r_shoulder_pitch: 0.734, r_shoulder_roll: -0.518, r_elbow: 1.8312, l_hip_yaw: -0.1093,
    l_hip_roll: 0.0592, l_hip_pitch: 0.5941, l_knee: 0.6595, l_ankle_pitch: 0.167, l_ankle_roll: -0.021, r_hip_yaw: -0.1104, r_hip_roll: 0.0486, r_hip_pitch: 0.3384, r_knee: 0.6578, r_ankle_pitch: 0.4209,
    r_ankle_roll: -0.0103}
- beat: 12.75
  pose: {head_pan: -0.0532, head_tilt: -0.1429, l_shoulder_pitch: 0.4548, l_shoulder_roll: 0.1422, l_elbow: 0.7635, r_shoulder_pitch: 0.7234, r_shoulder_roll: -0.513, r_elbow: 1.8278, l_hip_yaw: -0.1233,
    l_hip_roll: 0.0594, l_hip_pitch: 0.5973, l_knee: 0.655, l_ankle_pitch: 0.1614, l_ankle_roll: -0.0216, r_hip_yaw: -0.1244, r_hip_roll: 0.0483, r_hip_pitch: 0.3402, r_knee: 0.6601, r_ankle_pitch: 0.4236,
    r_ankle_roll: -0.0104}
- beat: 12.875
  pose: {head_pan: -0.0541, head_tilt: -0.1421, l_shoulder_pitch: 0.4506, l_shoulder_roll: 0.1446, l_elbow: 0.7642, r_shoulder_pitch: 0.7221, r_shoulder_roll: -0.5121, r_elbow: 1.8288, l_hip_yaw: -0.1275,
    l_hip_roll: 0.0589, l_hip_pitch: 0.5986, l_knee: 0.6528, l_ankle_pitch: 0.1592, l_ankle_roll: -0.0216, r_hip_yaw: -0.1287, r_hip_roll: 0.0476, r_hip_pitch: 0.3416, r_knee: 0.6612, r_ankle_pitch: 0.4245,
    r_ankle_roll: -0.0102}
- beat: 13
  pose: {head_pan: -0.0548, head_tilt: -0.1413, l_shoulder_pitch: 0.4474, l_shoulder_roll: 0.1463, l_elbow: 0.7651, r_shoulder_pitch: 0.7235, r_shoulder_roll: -0.5116, r_elbow: 1.8298, l_hip_yaw: -0.1285,
    l_hip_roll: 0.0587, l_hip_pitch: 0.599, l_knee: 0.6521, l_ankle_pitch: 0.1585, l_ankle_roll: -0.0215, r_hip_yaw: -0.1297, r_hip_roll: 0.0473, r_hip_pitch: 0.3422, r_knee: 0.6616, r_ankle_pitch: 0.4247,
    r_ankle_roll: -0.0101}
- beat: 13.125
  pose: {head_pan: -0.0558, head_tilt: -0.1403, l_shoulder_pitch: 0.4441, l_shoulder_roll: 0.1482, l_elbow: 0.7659, r_shoulder_pitch: 0.7259, r_shoulder_roll: -0.511, r_elbow: 1.8306, l_hip_yaw: -0.1285,
    l_hip_roll: 0.0585, l_hip_pitch: 0.5991, l_knee: 0.6518, l_ankle_pitch: 0.1584, l_ankle_roll: -0.0215, r_hip_yaw: -0.1297, r_hip_roll: 0.0472, r_hip_pitch: 0.3425, r_knee: 0.6617, r_ankle_pitch: 0.4248,
    r_ankle_roll: -0.0101}
- beat: 13.25
  pose: {head_pan: -0.0579, head_tilt: -0.1374, l_shoulder_pitch: 0.4388, l_shoulder_roll: 0.151, l_elbow: 0.7664, r_shoulder_pitch: 0.7296, r_shoulder_roll: -0.5094, r_elbow: 1.8308, l_hip_yaw: -0.1271,
    l_hip_roll: 0.0587, l_hip_pitch: 0.598, l_knee: 0.6531, l_ankle_pitch: 0.1598, l_ankle_roll: -0.0216, r_hip_yaw: -0.1283, r_hip_roll: 0.0474, r_hip_pitch: 0.3411, r_knee: 0.6612, r_ankle_pitch: 0.4248,
    r_ankle_roll: -0.0103}
- beat: 13.375
  pose: {head_pan: -0.061, head_tilt: -0.1285, l_shoulder_pitch: 0.4297, l_shoulder_roll: 0.1538, l_elbow: 0.7661, r_shoulder_pitch: 0.7284, r_shoulder_roll: -0.5061, r_elbow: 1.8298, l_hip_yaw: -0.1239,
    l_hip_roll: 0.0602, l_hip_pitch: 0.5934, l_knee: 0.6589, l_ankle_pitch: 0.1656, l_ankle_roll: -0.0221, r_hip_yaw: -0.1251, r_hip_roll: 0.049, r_hip_pitch: 0.3336, r_knee: 0.6591, r_ankle_pitch: 0.4257,
    r_ankle_roll: -0.0109}
- beat: 13.5
  pose: {head_pan: -0.0594, head_tilt: -0.1092, l_shoulder_pitch: 0.4165, l_shoulder_roll: 0.1549, l_elbow: 0.7653, r_shoulder_pitch: 0.7154, r_shoulder_roll: -0.5032, r_elbow: 1.8307, l_hip_yaw: -0.1214,
    l_hip_roll: 0.064, l_hip_pitch: 0.5846, l_knee: 0.6707, l_ankle_pitch: 0.1769, l_ankle_roll: -0.0233, r_hip_yaw: -0.1225, r_hip_roll: 0.0528, r_hip_pitch: 0.3175, r_knee: 0.655, r_ankle_pitch: 0.4283,
    r_ankle_roll: -0.0121}
- beat: 13.625
  pose: {head_pan: -0.0426, head_tilt: -0.0871, l_shoulder_pitch: 0.4051, l_shoulder_roll: 0.1517, l_elbow: 0.7639, r_shoulder_pitch: 0.6999, r_shoulder_roll: -0.5052, r_elbow: 1.8349, l_hip_yaw: -0.1224,
    l_hip_roll: 0.0653, l_hip_pitch: 0.5762, l_knee: 0.6795, l_ankle_pitch: 0.1858, l_ankle_roll: -0.0237, r_hip_yaw: -0.1233, r_hip_roll: 0.054, r_hip_pitch: 0.3033, r_knee: 0.6531, r_ankle_pitch: 0.4322,
    r_ankle_roll: -0.0124}
- beat: 13.75
  pose: {head_pan: -0.0186, head_tilt: -0.0781, l_shoulder_pitch: 0.3993, l_shoulder_roll: 0.1482, l_elbow: 0.7627, r_shoulder_pitch: 0.6894, r_shoulder_roll: -0.5052, r_elbow: 1.8357, l_hip_yaw: -0.1245,
    l_hip_roll: 0.0646, l_hip_pitch: 0.5723, l_knee: 0.6823, l_ankle_pitch: 0.1888, l_ankle_roll: -0.0235, r_hip_yaw: -0.1254, r_hip_roll: 0.0533, r_hip_pitch: 0.2974, r_knee: 0.6533, r_ankle_pitch: 0.4347,
    r_ankle_roll: -0.0122}
- beat: 13.875
  pose: {head_pan: -0.002, head_tilt: -0.0803, l_shoulder_pitch: 0.3972, l_shoulder_roll: 0.1474, l_elbow: 0.762, r_shoulder_pitch: 0.6831, r_shoulder_roll: -0.502, r_elbow: 1.8339, l_hip_yaw: -0.126, l_hip_roll: 0.0649,
    l_hip_pitch: 0.5717, l_knee: 0.6829, l_ankle_pitch: 0.1893, l_ankle_roll: -0.0237, r_hip_yaw: -0.1269, r_hip_roll: 0.0535, r_hip_pitch: 0.2959, r_knee: 0.6532, r_ankle_pitch: 0.4353, r_ankle_roll: -0.0123}
- beat: 14
  pose: {head_pan: 0.0076, head_tilt: -0.0839, l_shoulder_pitch: 0.3963, l_shoulder_roll: 0.1475, l_elbow: 0.7618, r_shoulder_pitch: 0.6795, r_shoulder_roll: -0.4993, r_elbow: 1.8326, l_hip_yaw: -0.1268,
    l_hip_roll: 0.0653, l_hip_pitch: 0.5719, l_knee: 0.683, l_ankle_pitch: 0.1892, l_ankle_roll: -0.0239, r_hip_yaw: -0.1277, r_hip_roll: 0.0539, r_hip_pitch: 0.2957, r_knee: 0.6531, r_ankle_pitch: 0.4354,
    r_ankle_roll: -0.0124}
- beat: 14.125
  pose: {head_pan: 0.016, head_tilt: -0.0894, l_shoulder_pitch: 0.3956, l_shoulder_roll: 0.148, l_elbow: 0.7622, r_shoulder_pitch: 0.6765, r_shoulder_roll: -0.4967, r_elbow: 1.8318, l_hip_yaw: -0.1276,
    l_hip_roll: 0.0656, l_hip_pitch: 0.5725, l_knee: 0.6826, l_ankle_pitch: 0.1887, l_ankle_roll: -0.0241, r_hip_yaw: -0.1285, r_hip_roll: 0.0542, r_hip_pitch: 0.2962, r_knee: 0.6531, r_ankle_pitch: 0.4353,
    r_ankle_roll: -0.0126}
- beat: 14.25
  pose: {head_pan: 0.028, head_tilt: -0.1, l_shoulder_pitch: 0.3944, l_shoulder_roll: 0.1493, l_elbow: 0.7638, r_shoulder_pitch: 0.6736, r_shoulder_roll: -0.4934, r_elbow: 1.8324, l_hip_yaw: -0.1283, l_hip_roll: 0.0656,
    l_hip_pitch: 0.574, l_knee: 0.681, l_ankle_pitch: 0.187, l_ankle_roll: -0.0242, r_hip_yaw: -0.1292, r_hip_roll: 0.0541, r_hip_pitch: 0.2985, r_knee: 0.6535, r_ankle_pitch: 0.4349, r_ankle_roll: -0.0127}
- beat: 14.375
  pose: {head_pan: 0.0383, head_tilt: -0.117, l_shoulder_pitch: 0.392, l_shoulder_roll: 0.1524, l_elbow: 0.7669, r_shoulder_pitch: 0.6748, r_shoulder_roll: -0.4905, r_elbow: 1.8358, l_hip_yaw: -0.1276,
    l_hip_roll: 0.0635, l_hip_pitch: 0.5764, l_knee: 0.6767, l_ankle_pitch: 0.1835, l_ankle_roll: -0.0236, r_hip_yaw: -0.1285, r_hip_roll: 0.0521, r_hip_pitch: 0.3042, r_knee: 0.6551, r_ankle_pitch: 0.4341,
    r_ankle_roll: -0.0121}
- beat: 14.5
  pose: {head_pan: 0.0395, head_tilt: -0.134, l_shoulder_pitch: 0.3846, l_shoulder_roll: 0.1588, l_elbow: 0.7663, r_shoulder_pitch: 0.6721, r_shoulder_roll: -0.4835, r_elbow: 1.8345, l_hip_yaw: -0.1234,
    l_hip_roll: 0.0594, l_hip_pitch: 0.5751, l_knee: 0.6738, l_ankle_pitch: 0.1827, l_ankle_roll: -0.0223, r_hip_yaw: -0.1243, r_hip_roll: 0.0482, r_hip_pitch: 0.307, r_knee: 0.6573, r_ankle_pitch: 0.4341,
    r_ankle_roll: -0.0111}
- beat: 14.625
  pose: {head_pan: 0.0353, head_tilt: -0.1403, l_shoulder_pitch: 0.3717, l_shoulder_roll: 0.1676, l_elbow: 0.7637, r_shoulder_pitch: 0.6598, r_shoulder_roll: -0.4743, r_elbow: 1.8313, l_hip_yaw: -0.1146,
    l_hip_roll: 0.0543, l_hip_pitch: 0.5687, l_knee: 0.6747, l_ankle_pitch: 0.1868, l_ankle_roll: -0.0205, r_hip_yaw: -0.1155, r_hip_roll: 0.0436, r_hip_pitch: 0.3043, r_knee: 0.659, r_ankle_pitch: 0.4354,
    r_ankle_roll: -0.0098}
- beat: 14.75
  pose: {head_pan: 0.0317, head_tilt: -0.1393, l_shoulder_pitch: 0.3624, l_shoulder_roll: 0.1744, l_elbow: 0.763, r_shoulder_pitch: 0.6536, r_shoulder_roll: -0.4698, r_elbow: 1.8317, l_hip_yaw: -0.1035,
    l_hip_roll: 0.0503, l_hip_pitch: 0.5627, l_knee: 0.6763, l_ankle_pitch: 0.1914, l_ankle_roll: -0.019, r_hip_yaw: -0.1043, r_hip_roll: 0.0401, r_hip_pitch: 0.302, r_knee: 0.66, r_ankle_pitch: 0.4357,
    r_ankle_roll: -0.0088}
- beat: 14.875
  pose: {head_pan: 0.0299, head_tilt: -0.1376, l_shoulder_pitch: 0.3592, l_shoulder_roll: 0.1777, l_elbow: 0.7635, r_shoulder_pitch: 0.6532, r_shoulder_roll: -0.4689, r_elbow: 1.8324, l_hip_yaw: -0.0947,
    l_hip_roll: 0.0485, l_hip_pitch: 0.5592, l_knee: 0.6778, l_ankle_pitch: 0.1947, l_ankle_roll: -0.0182, r_hip_yaw: -0.0954, r_hip_roll: 0.0386, r_hip_pitch: 0.3011, r_knee: 0.66, r_ankle_pitch: 0.435,
    r_ankle_roll: -0.0083}
- beat: 15
  pose: {head_pan: 0.0291, head_tilt: -0.1367, l_shoulder_pitch: 0.3584, l_shoulder_roll: 0.1791, l_elbow: 0.764, r_shoulder_pitch: 0.6536, r_shoulder_roll: -0.469, r_elbow: 1.8328, l_hip_yaw: -0.0891,
    l_hip_roll: 0.0477, l_hip_pitch: 0.5573, l_knee: 0.6788, l_ankle_pitch: 0.1967, l_ankle_roll: -0.0179, r_hip_yaw: -0.0898, r_hip_roll: 0.038, r_hip_pitch: 0.3006, r_knee: 0.6599, r_ankle_pitch: 0.4344,
    r_ankle_roll: -0.0081}
- beat: 15.125
  pose: {head_pan: 0.0284, head_tilt: -0.1359, l_shoulder_pitch: 0.3585, l_shoulder_roll: 0.1799, l_elbow: 0.7647, r_shoulder_pitch: 0.6542, r_shoulder_roll: -0.4697, r_elbow: 1.8332, l_hip_yaw: -0.0833,
    l_hip_roll: 0.0471, l_hip_pitch: 0.5556, l_knee: 0.6799, l_ankle_pitch: 0.1986, l_ankle_roll: -0.0175, r_hip_yaw: -0.0841, r_hip_roll: 0.0376, r_hip_pitch: 0.3003, r_knee: 0.6596, r_ankle_pitch: 0.4336,
    r_ankle_roll: -0.008}
- beat: 15.25
  pose: {head_pan: 0.0276, head_tilt: -0.1348, l_shoulder_pitch: 0.3603, l_shoulder_roll: 0.1803, l_elbow: 0.7664, r_shoulder_pitch: 0.6549, r_shoulder_roll: -0.4717, r_elbow: 1.8339, l_hip_yaw: -0.0737,
    l_hip_roll: 0.0467, l_hip_pitch: 0.5531, l_knee: 0.6819, l_ankle_pitch: 0.2019, l_ankle_roll: -0.0172, r_hip_yaw: -0.0744, r_hip_roll: 0.0374, r_hip_pitch: 0.2998, r_knee: 0.6588, r_ankle_pitch: 0.4321,
    r_ankle_roll: -0.0079}
- beat: 15.375
  pose: {head_pan: 0.0266, head_tilt: -0.1325, l_shoulder_pitch: 0.3658, l_shoulder_roll: 0.1787, l_elbow: 0.77, r_shoulder_pitch: 0.655, r_shoulder_roll: -0.4768, r_elbow: 1.8348, l_hip_yaw: -0.0595, l_hip_roll: 0.0472,
    l_hip_pitch: 0.5499, l_knee: 0.6856, l_ankle_pitch: 0.207, l_ankle_roll: -0.017, r_hip_yaw: -0.0601, r_hip_roll: 0.0383, r_hip_pitch: 0.2989, r_knee: 0.6571, r_ankle_pitch: 0.4295, r_ankle_roll: -0.008}
- beat: 15.5
  pose: {head_pan: 0.0245, head_tilt: -0.1237, l_shoulder_pitch: 0.3734, l_shoulder_roll: 0.1747, l_elbow: 0.7732, r_shoulder_pitch: 0.6544, r_shoulder_roll: -0.4842, r_elbow: 1.8349, l_hip_yaw: -0.0446,
    l_hip_roll: 0.0486, l_hip_pitch: 0.5461, l_knee: 0.6904, l_ankle_pitch: 0.2131, l_ankle_roll: -0.017, r_hip_yaw: -0.0452, r_hip_roll: 0.04, r_hip_pitch: 0.2969, r_knee: 0.6548, r_ankle_pitch: 0.4267,
    r_ankle_roll: -0.0083}
- beat: 15.625
  pose: {head_pan: 0.0176, head_tilt: -0.1028, l_shoulder_pitch: 0.3788, l_shoulder_roll: 0.1699, l_elbow: 0.7732, r_shoulder_pitch: 0.6544, r_shoulder_roll: -0.49, r_elbow: 1.8348, l_hip_yaw: -0.0334,
    l_hip_roll: 0.0496, l_hip_pitch: 0.5426, l_knee: 0.6944, l_ankle_pitch: 0.2183, l_ankle_roll: -0.0169, r_hip_yaw: -0.0339, r_hip_roll: 0.041, r_hip_pitch: 0.2945, r_knee: 0.6532, r_ankle_pitch: 0.4251,
    r_ankle_roll: -0.0084}
- beat: 15.75
  pose: {head_pan: 0.0049, head_tilt: -0.0822, l_shoulder_pitch: 0.3808, l_shoulder_roll: 0.1656, l_elbow: 0.7721, r_shoulder_pitch: 0.6542, r_shoulder_roll: -0.4929, r_elbow: 1.8343, l_hip_yaw: -0.0278,
    l_hip_roll: 0.0491, l_hip_pitch: 0.5397, l_knee: 0.6964, l_ankle_pitch: 0.2213, l_ankle_roll: -0.0165, r_hip_yaw: -0.0283, r_hip_roll: 0.0407, r_hip_pitch: 0.2924, r_knee: 0.6529, r_ankle_pitch: 0.425,
    r_ankle_roll: -0.0081}
- beat: 15.875
  pose: {head_pan: -0.0047, head_tilt: -0.0718, l_shoulder_pitch: 0.3811, l_shoulder_roll: 0.163, l_elbow: 0.7714, r_shoulder_pitch: 0.654, r_shoulder_roll: -0.4941, r_elbow: 1.8338, l_hip_yaw: -0.0257,
    l_hip_roll: 0.0485, l_hip_pitch: 0.5378, l_knee: 0.6972, l_ankle_pitch: 0.2228, l_ankle_roll: -0.0162, r_hip_yaw: -0.0262, r_hip_roll: 0.0401, r_hip_pitch: 0.2911, r_knee: 0.6531, r_ankle_pitch: 0.4254,
    r_ankle_roll: -0.0077}
- beat: 16
  pose: {head_pan: -0.0096, head_tilt: -0.0679, l_shoulder_pitch: 0.381, l_shoulder_roll: 0.1619, l_elbow: 0.7711, r_shoulder_pitch: 0.6539, r_shoulder_roll: -0.4947, r_elbow: 1.8336, l_hip_yaw: -0.025,
    l_hip_roll: 0.048, l_hip_pitch: 0.537, l_knee: 0.6975, l_ankle_pitch: 0.2233, l_ankle_roll: -0.016, r_hip_yaw: -0.0256, r_hip_roll: 0.0397, r_hip_pitch: 0.2904, r_knee: 0.6533, r_ankle_pitch: 0.4256,
    r_ankle_roll: -0.0076}
