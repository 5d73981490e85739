# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_013_016
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 13-16, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0471, head_tilt: -0.1984, l_shoulder_pitch: 1.0087, l_shoulder_roll: 0.708, l_elbow: 1.0796, r_shoulder_pitch: 1.7152, r_shoulder_roll: -0.3177, r_elbow: 2.0338, l_hip_yaw: 0.0057,
    l_hip_roll: 0.0063, l_hip_pitch: 0.547, l_knee: 0.7179, l_ankle_pitch: 0.2017, l_ankle_roll: 0.0212, r_hip_yaw: 0.0087, r_hip_roll: 0.1035, r_hip_pitch: 0.2045, r_knee: 0.6515, r_ankle_pitch: 0.478,
    r_ankle_roll: -0.076}
- beat: 0.125
  pose: {head_pan: -0.0473, head_tilt: -0.1982, l_shoulder_pitch: 1.0088, l_shoulder_roll: 0.7074, l_elbow: 1.081, r_shoulder_pitch: 1.7143, r_shoulder_roll: -0.3172, r_elbow: 2.0318, l_hip_yaw: 0.0044,
    l_hip_roll: 0.0092, l_hip_pitch: 0.548, l_knee: 0.7205, l_ankle_pitch: 0.2028, l_ankle_roll: 0.0202, r_hip_yaw: 0.0074, r_hip_roll: 0.1064, r_hip_pitch: 0.2028, r_knee: 0.6497, r_ankle_pitch: 0.4774,
    r_ankle_roll: -0.077}
- beat: 0.25
  pose: {head_pan: -0.0475, head_tilt: -0.198, l_shoulder_pitch: 1.0091, l_shoulder_roll: 0.7053, l_elbow: 1.0829, r_shoulder_pitch: 1.7124, r_shoulder_roll: -0.3167, r_elbow: 2.029, l_hip_yaw: 0.0022,
    l_hip_roll: 0.0133, l_hip_pitch: 0.5504, l_knee: 0.7234, l_ankle_pitch: 0.2036, l_ankle_roll: 0.0187, r_hip_yaw: 0.0051, r_hip_roll: 0.1104, r_hip_pitch: 0.2016, r_knee: 0.6471, r_ankle_pitch: 0.4764,
    r_ankle_roll: -0.0784}
- beat: 0.375
  pose: {head_pan: -0.0478, head_tilt: -0.1972, l_shoulder_pitch: 1.0111, l_shoulder_roll: 0.6989, l_elbow: 1.0831, r_shoulder_pitch: 1.7079, r_shoulder_roll: -0.3165, r_elbow: 2.0252, l_hip_yaw: -0.0019,
    l_hip_roll: 0.0172, l_hip_pitch: 0.556, l_knee: 0.7236, l_ankle_pitch: 0.2012, l_ankle_roll: 0.0174, r_hip_yaw: 0.0014, r_hip_roll: 0.1142, r_hip_pitch: 0.2045, r_knee: 0.6449, r_ankle_pitch: 0.4742,
    r_ankle_roll: -0.0797}
- beat: 0.5
  pose: {head_pan: -0.048, head_tilt: -0.1949, l_shoulder_pitch: 1.01, l_shoulder_roll: 0.6867, l_elbow: 1.0806, r_shoulder_pitch: 1.6954, r_shoulder_roll: -0.3123, r_elbow: 2.0155, l_hip_yaw: -0.0064,
    l_hip_roll: 0.0182, l_hip_pitch: 0.565, l_knee: 0.7177, l_ankle_pitch: 0.1934, l_ankle_roll: 0.0171, r_hip_yaw: -0.0025, r_hip_roll: 0.1151, r_hip_pitch: 0.2149, r_knee: 0.6448, r_ankle_pitch: 0.4708,
    r_ankle_roll: -0.0799}
- beat: 0.625
  pose: {head_pan: -0.0479, head_tilt: -0.1925, l_shoulder_pitch: 0.99, l_shoulder_roll: 0.6661, l_elbow: 1.0742, r_shoulder_pitch: 1.6685, r_shoulder_roll: -0.2979, r_elbow: 1.9951, l_hip_yaw: -0.0083,
    l_hip_roll: 0.0158, l_hip_pitch: 0.573, l_knee: 0.7083, l_ankle_pitch: 0.1837, l_ankle_roll: 0.0181, r_hip_yaw: -0.0036, r_hip_roll: 0.1127, r_hip_pitch: 0.2282, r_knee: 0.6471, r_ankle_pitch: 0.4676,
    r_ankle_roll: -0.0789}
- beat: 0.75
  pose: {head_pan: -0.0481, head_tilt: -0.1907, l_shoulder_pitch: 0.9567, l_shoulder_roll: 0.6403, l_elbow: 1.0622, r_shoulder_pitch: 1.6375, r_shoulder_roll: -0.2829, r_elbow: 1.9767, l_hip_yaw: -0.008,
    l_hip_roll: 0.0135, l_hip_pitch: 0.5778, l_knee: 0.7016, l_ankle_pitch: 0.1772, l_ankle_roll: 0.0191, r_hip_yaw: -0.0027, r_hip_roll: 0.1104, r_hip_pitch: 0.2377, r_knee: 0.6491, r_ankle_pitch: 0.4652,
    r_ankle_roll: -0.0779}
- beat: 0.875
  pose: {head_pan: -0.0487, head_tilt: -0.189, l_shoulder_pitch: 0.9298, l_shoulder_roll: 0.6187, l_elbow: 1.051, r_shoulder_pitch: 1.6148, r_shoulder_roll: -0.2758, r_elbow: 1.9675, l_hip_yaw: -0.0072,
    l_hip_roll: 0.0126, l_hip_pitch: 0.5811, l_knee: 0.6979, l_ankle_pitch: 0.1735, l_ankle_roll: 0.0197, r_hip_yaw: -0.0017, r_hip_roll: 0.1095, r_hip_pitch: 0.2436, r_knee: 0.65, r_ankle_pitch: 0.4634,
    r_ankle_roll: -0.0773}
- beat: 1
  pose: {head_pan: -0.0494, head_tilt: -0.1875, l_shoulder_pitch: 0.912, l_shoulder_roll: 0.6041, l_elbow: 1.0436, r_shoulder_pitch: 1.5999, r_shoulder_roll: -0.2735, r_elbow: 1.9634, l_hip_yaw: -0.0066,
    l_hip_roll: 0.0125, l_hip_pitch: 0.5834, l_knee: 0.6959, l_ankle_pitch: 0.1713, l_ankle_roll: 0.02, r_hip_yaw: -0.0009, r_hip_roll: 0.1093, r_hip_pitch: 0.2473, r_knee: 0.6502, r_ankle_pitch: 0.462,
    r_ankle_roll: -0.077}
- beat: 1.125
  pose: {head_pan: -0.0501, head_tilt: -0.1858, l_shoulder_pitch: 0.8934, l_shoulder_roll: 0.5885, l_elbow: 1.0358, r_shoulder_pitch: 1.5835, r_shoulder_roll: -0.2725, r_elbow: 1.9599, l_hip_yaw: -0.006,
    l_hip_roll: 0.0126, l_hip_pitch: 0.5861, l_knee: 0.694, l_ankle_pitch: 0.1691, l_ankle_roll: 0.0202, r_hip_yaw: -0.0, r_hip_roll: 0.1093, r_hip_pitch: 0.2511, r_knee: 0.6501, r_ankle_pitch: 0.4605,
    r_ankle_roll: -0.0768}
- beat: 1.25
  pose: {head_pan: -0.0517, head_tilt: -0.1826, l_shoulder_pitch: 0.8599, l_shoulder_roll: 0.5605, l_elbow: 1.0221, r_shoulder_pitch: 1.5527, r_shoulder_roll: -0.2742, r_elbow: 1.9552, l_hip_yaw: -0.0047,
    l_hip_roll: 0.0132, l_hip_pitch: 0.591, l_knee: 0.6911, l_ankle_pitch: 0.1655, l_ankle_roll: 0.0204, r_hip_yaw: 0.0017, r_hip_roll: 0.1099, r_hip_pitch: 0.2578, r_knee: 0.6497, r_ankle_pitch: 0.4576,
    r_ankle_roll: -0.0765}
- beat: 1.375
  pose: {head_pan: -0.0546, head_tilt: -0.1772, l_shoulder_pitch: 0.8012, l_shoulder_roll: 0.5115, l_elbow: 1.0019, r_shoulder_pitch: 1.5004, r_shoulder_roll: -0.2869, r_elbow: 1.9517, l_hip_yaw: -0.0023,
    l_hip_roll: 0.0149, l_hip_pitch: 0.5989, l_knee: 0.6878, l_ankle_pitch: 0.1607, l_ankle_roll: 0.0209, r_hip_yaw: 0.0046, r_hip_roll: 0.1115, r_hip_pitch: 0.2674, r_knee: 0.648, r_ankle_pitch: 0.4528,
    r_ankle_roll: -0.076}
- beat: 1.5
  pose: {head_pan: -0.0581, head_tilt: -0.1726, l_shoulder_pitch: 0.7182, l_shoulder_roll: 0.4423, l_elbow: 0.9807, r_shoulder_pitch: 1.4361, r_shoulder_roll: -0.3189, r_elbow: 1.9541, l_hip_yaw: 0.0011,
    l_hip_roll: 0.0179, l_hip_pitch: 0.606, l_knee: 0.6878, l_ankle_pitch: 0.1589, l_ankle_roll: 0.0215, r_hip_yaw: 0.0085, r_hip_roll: 0.1143, r_hip_pitch: 0.2739, r_knee: 0.6444, r_ankle_pitch: 0.4481,
    r_ankle_roll: -0.0752}
- beat: 1.625
  pose: {head_pan: -0.0611, head_tilt: -0.1711, l_shoulder_pitch: 0.6353, l_shoulder_roll: 0.3747, l_elbow: 0.9539, r_shoulder_pitch: 1.3582, r_shoulder_roll: -0.3509, r_elbow: 1.9501, l_hip_yaw: 0.0058,
    l_hip_roll: 0.0249, l_hip_pitch: 0.61, l_knee: 0.6953, l_ankle_pitch: 0.1634, l_ankle_roll: 0.0208, r_hip_yaw: 0.0134, r_hip_roll: 0.1211, r_hip_pitch: 0.2723, r_knee: 0.6376, r_ankle_pitch: 0.444,
    r_ankle_roll: -0.0757}
- beat: 1.75
  pose: {head_pan: -0.0628, head_tilt: -0.1692, l_shoulder_pitch: 0.5764, l_shoulder_roll: 0.3301, l_elbow: 0.9235, r_shoulder_pitch: 1.2631, r_shoulder_roll: -0.3568, r_elbow: 1.916, l_hip_yaw: 0.0113,
    l_hip_roll: 0.0349, l_hip_pitch: 0.615, l_knee: 0.705, l_ankle_pitch: 0.1688, l_ankle_roll: 0.0184, r_hip_yaw: 0.0189, r_hip_roll: 0.1308, r_hip_pitch: 0.2699, r_knee: 0.6296, r_ankle_pitch: 0.4391,
    r_ankle_roll: -0.0778}
- beat: 1.875
  pose: {head_pan: -0.0636, head_tilt: -0.1671, l_shoulder_pitch: 0.5436, l_shoulder_roll: 0.3046, l_elbow: 0.9009, r_shoulder_pitch: 1.1887, r_shoulder_roll: -0.351, r_elbow: 1.8763, l_hip_yaw: 0.015,
    l_hip_roll: 0.042, l_hip_pitch: 0.6197, l_knee: 0.7106, l_ankle_pitch: 0.1714, l_ankle_roll: 0.0166, r_hip_yaw: 0.0228, r_hip_roll: 0.1377, r_hip_pitch: 0.2702, r_knee: 0.6241, r_ankle_pitch: 0.4351,
    r_ankle_roll: -0.0795}
- beat: 2
  pose: {head_pan: -0.0639, head_tilt: -0.1656, l_shoulder_pitch: 0.5264, l_shoulder_roll: 0.2899, l_elbow: 0.887, r_shoulder_pitch: 1.1444, r_shoulder_roll: -0.346, r_elbow: 1.851, l_hip_yaw: 0.017, l_hip_roll: 0.0459,
    l_hip_pitch: 0.6232, l_knee: 0.7132, l_ankle_pitch: 0.1721, l_ankle_roll: 0.0156, r_hip_yaw: 0.025, r_hip_roll: 0.1415, r_hip_pitch: 0.2715, r_knee: 0.6211, r_ankle_pitch: 0.4325, r_ankle_roll: -0.0803}
- beat: 2.125
  pose: {head_pan: -0.0642, head_tilt: -0.164, l_shoulder_pitch: 0.5102, l_shoulder_roll: 0.2753, l_elbow: 0.8732, r_shoulder_pitch: 1.1026, r_shoulder_roll: -0.3413, r_elbow: 1.8275, l_hip_yaw: 0.019,
    l_hip_roll: 0.0496, l_hip_pitch: 0.6271, l_knee: 0.7151, l_ankle_pitch: 0.1723, l_ankle_roll: 0.0146, r_hip_yaw: 0.0271, r_hip_roll: 0.145, r_hip_pitch: 0.2736, r_knee: 0.6182, r_ankle_pitch: 0.4298,
    r_ankle_roll: -0.0811}
- beat: 2.25
  pose: {head_pan: -0.0648, head_tilt: -0.1608, l_shoulder_pitch: 0.4861, l_shoulder_roll: 0.2519, l_elbow: 0.8526, r_shoulder_pitch: 1.0447, r_shoulder_roll: -0.336, r_elbow: 1.7989, l_hip_yaw: 0.022,
    l_hip_roll: 0.0549, l_hip_pitch: 0.635, l_knee: 0.7166, l_ankle_pitch: 0.1711, l_ankle_roll: 0.0133, r_hip_yaw: 0.0307, r_hip_roll: 0.15, r_hip_pitch: 0.2794, r_knee: 0.6138, r_ankle_pitch: 0.4248,
    r_ankle_roll: -0.0822}
- beat: 2.375
  pose: {head_pan: -0.0662, head_tilt: -0.1551, l_shoulder_pitch: 0.4534, l_shoulder_roll: 0.2202, l_elbow: 0.8303, r_shoulder_pitch: 0.9805, r_shoulder_roll: -0.3338, r_elbow: 1.7756, l_hip_yaw: 0.027,
    l_hip_roll: 0.0622, l_hip_pitch: 0.6504, l_knee: 0.7157, l_ankle_pitch: 0.1664, l_ankle_roll: 0.0116, r_hip_yaw: 0.0367, r_hip_roll: 0.1569, r_hip_pitch: 0.2933, r_knee: 0.607, r_ankle_pitch: 0.4159,
    r_ankle_roll: -0.0836}
- beat: 2.5
  pose: {head_pan: -0.0679, head_tilt: -0.1492, l_shoulder_pitch: 0.4217, l_shoulder_roll: 0.1924, l_elbow: 0.8153, r_shoulder_pitch: 0.9218, r_shoulder_roll: -0.335, r_elbow: 1.7597, l_hip_yaw: 0.0314,
    l_hip_roll: 0.0717, l_hip_pitch: 0.6709, l_knee: 0.7137, l_ankle_pitch: 0.1593, l_ankle_roll: 0.009, r_hip_yaw: 0.0426, r_hip_roll: 0.1658, r_hip_pitch: 0.3117, r_knee: 0.5985, r_ankle_pitch: 0.4047,
    r_ankle_roll: -0.0857}
- beat: 2.625
  pose: {head_pan: -0.0682, head_tilt: -0.1466, l_shoulder_pitch: 0.3989, l_shoulder_roll: 0.1686, l_elbow: 0.8035, r_shoulder_pitch: 0.8722, r_shoulder_roll: -0.3438, r_elbow: 1.7529, l_hip_yaw: 0.0286,
    l_hip_roll: 0.0787, l_hip_pitch: 0.6846, l_knee: 0.7128, l_ankle_pitch: 0.1542, l_ankle_roll: 0.0072, r_hip_yaw: 0.0407, r_hip_roll: 0.1724, r_hip_pitch: 0.3217, r_knee: 0.593, r_ankle_pitch: 0.3989,
    r_ankle_roll: -0.0872}
- beat: 2.75
  pose: {head_pan: -0.0676, head_tilt: -0.1456, l_shoulder_pitch: 0.3813, l_shoulder_roll: 0.1504, l_elbow: 0.8023, r_shoulder_pitch: 0.842, r_shoulder_roll: -0.3583, r_elbow: 1.7578, l_hip_yaw: 0.0219,
    l_hip_roll: 0.0812, l_hip_pitch: 0.689, l_knee: 0.7126, l_ankle_pitch: 0.1523, l_ankle_roll: 0.0069, r_hip_yaw: 0.0342, r_hip_roll: 0.1748, r_hip_pitch: 0.3229, r_knee: 0.5913, r_ankle_pitch: 0.3988,
    r_ankle_roll: -0.0875}
- beat: 2.875
  pose: {head_pan: -0.0669, head_tilt: -0.1451, l_shoulder_pitch: 0.3721, l_shoulder_roll: 0.1427, l_elbow: 0.804, r_shoulder_pitch: 0.828, r_shoulder_roll: -0.3686, r_elbow: 1.7637, l_hip_yaw: 0.0164,
    l_hip_roll: 0.0823, l_hip_pitch: 0.6898, l_knee: 0.713, l_ankle_pitch: 0.152, l_ankle_roll: 0.0067, r_hip_yaw: 0.0287, r_hip_roll: 0.1759, r_hip_pitch: 0.3213, r_knee: 0.591, r_ankle_pitch: 0.4001,
    r_ankle_roll: -0.0877}
- beat: 3
  pose: {head_pan: -0.0664, head_tilt: -0.145, l_shoulder_pitch: 0.3684, l_shoulder_roll: 0.14, l_elbow: 0.8048, r_shoulder_pitch: 0.8218, r_shoulder_roll: -0.3746, r_elbow: 1.7674, l_hip_yaw: 0.0126, l_hip_roll: 0.083,
    l_hip_pitch: 0.6898, l_knee: 0.7136, l_ankle_pitch: 0.152, l_ankle_roll: 0.0066, r_hip_yaw: 0.0248, r_hip_roll: 0.1766, r_hip_pitch: 0.3196, r_knee: 0.5909, r_ankle_pitch: 0.4012, r_ankle_roll: -0.0878}
- beat: 3.125
  pose: {head_pan: -0.0658, head_tilt: -0.1449, l_shoulder_pitch: 0.3661, l_shoulder_roll: 0.1386, l_elbow: 0.8052, r_shoulder_pitch: 0.8172, r_shoulder_roll: -0.3804, r_elbow: 1.7709, l_hip_yaw: 0.0084,
    l_hip_roll: 0.0837, l_hip_pitch: 0.6895, l_knee: 0.7142, l_ankle_pitch: 0.1521, l_ankle_roll: 0.0064, r_hip_yaw: 0.0206, r_hip_roll: 0.1773, r_hip_pitch: 0.3174, r_knee: 0.591, r_ankle_pitch: 0.4025,
    r_ankle_roll: -0.088}
- beat: 3.25
  pose: {head_pan: -0.0644, head_tilt: -0.1456, l_shoulder_pitch: 0.3665, l_shoulder_roll: 0.1395, l_elbow: 0.8048, r_shoulder_pitch: 0.8148, r_shoulder_roll: -0.3888, r_elbow: 1.7754, l_hip_yaw: 0.0002,
    l_hip_roll: 0.0851, l_hip_pitch: 0.6879, l_knee: 0.716, l_ankle_pitch: 0.1528, l_ankle_roll: 0.0058, r_hip_yaw: 0.0121, r_hip_roll: 0.1788, r_hip_pitch: 0.3121, r_knee: 0.5913, r_ankle_pitch: 0.4054,
    r_ankle_roll: -0.0886}
- beat: 3.375
  pose: {head_pan: -0.0619, head_tilt: -0.1486, l_shoulder_pitch: 0.3754, l_shoulder_roll: 0.1452, l_elbow: 0.8025, r_shoulder_pitch: 0.8207, r_shoulder_roll: -0.3977, r_elbow: 1.7776, l_hip_yaw: -0.0156,
    l_hip_roll: 0.0881, l_hip_pitch: 0.6832, l_knee: 0.7209, l_ankle_pitch: 0.1554, l_ankle_roll: 0.0045, r_hip_yaw: -0.0044, r_hip_roll: 0.1818, r_hip_pitch: 0.2997, r_knee: 0.592, r_ankle_pitch: 0.4116,
    r_ankle_roll: -0.0898}
- beat: 3.5
  pose: {head_pan: -0.0602, head_tilt: -0.1538, l_shoulder_pitch: 0.3984, l_shoulder_roll: 0.1498, l_elbow: 0.7996, r_shoulder_pitch: 0.8339, r_shoulder_roll: -0.4057, r_elbow: 1.7725, l_hip_yaw: -0.0398,
    l_hip_roll: 0.0925, l_hip_pitch: 0.6768, l_knee: 0.7278, l_ankle_pitch: 0.1586, l_ankle_roll: 0.0025, r_hip_yaw: -0.0295, r_hip_roll: 0.186, r_hip_pitch: 0.2817, r_knee: 0.5933, r_ankle_pitch: 0.4206,
    r_ankle_roll: -0.0916}
- beat: 3.625
  pose: {head_pan: -0.0608, head_tilt: -0.1563, l_shoulder_pitch: 0.4233, l_shoulder_roll: 0.1462, l_elbow: 0.8026, r_shoulder_pitch: 0.8492, r_shoulder_roll: -0.4196, r_elbow: 1.7721, l_hip_yaw: -0.0641,
    l_hip_roll: 0.0977, l_hip_pitch: 0.6762, l_knee: 0.731, l_ankle_pitch: 0.1573, l_ankle_roll: 0.0003, r_hip_yaw: -0.0543, r_hip_roll: 0.1907, r_hip_pitch: 0.2709, r_knee: 0.5938, r_ankle_pitch: 0.4268,
    r_ankle_roll: -0.0932}
- beat: 3.75
  pose: {head_pan: -0.0619, head_tilt: -0.1558, l_shoulder_pitch: 0.4427, l_shoulder_roll: 0.1399, l_elbow: 0.8034, r_shoulder_pitch: 0.8596, r_shoulder_roll: -0.4334, r_elbow: 1.7746, l_hip_yaw: -0.0824,
    l_hip_roll: 0.1033, l_hip_pitch: 0.681, l_knee: 0.7306, l_ankle_pitch: 0.1528, l_ankle_roll: -0.0019, r_hip_yaw: -0.0727, r_hip_roll: 0.1957, r_hip_pitch: 0.2688, r_knee: 0.5931, r_ankle_pitch: 0.4289,
    r_ankle_roll: -0.0947}
- beat: 3.875
  pose: {head_pan: -0.0622, head_tilt: -0.155, l_shoulder_pitch: 0.4526, l_shoulder_roll: 0.1349, l_elbow: 0.8018, r_shoulder_pitch: 0.8622, r_shoulder_roll: -0.4416, r_elbow: 1.7754, l_hip_yaw: -0.093,
    l_hip_roll: 0.1067, l_hip_pitch: 0.685, l_knee: 0.7291, l_ankle_pitch: 0.149, l_ankle_roll: -0.0032, r_hip_yaw: -0.0832, r_hip_roll: 0.1986, r_hip_pitch: 0.2694, r_knee: 0.5927, r_ankle_pitch: 0.4296,
    r_ankle_roll: -0.0956}
- beat: 4
  pose: {head_pan: -0.0622, head_tilt: -0.1545, l_shoulder_pitch: 0.4568, l_shoulder_roll: 0.132, l_elbow: 0.8002, r_shoulder_pitch: 0.8626, r_shoulder_roll: -0.4457, r_elbow: 1.7756, l_hip_yaw: -0.0987,
    l_hip_roll: 0.1084, l_hip_pitch: 0.6872, l_knee: 0.728, l_ankle_pitch: 0.1468, l_ankle_roll: -0.0038, r_hip_yaw: -0.0887, r_hip_roll: 0.2, r_hip_pitch: 0.2701, r_knee: 0.5926, r_ankle_pitch: 0.43, r_ankle_roll: -0.096}
- beat: 4.125
  pose: {head_pan: -0.0621, head_tilt: -0.1539, l_shoulder_pitch: 0.4585, l_shoulder_roll: 0.1294, l_elbow: 0.7977, r_shoulder_pitch: 0.8621, r_shoulder_roll: -0.4488, r_elbow: 1.7756, l_hip_yaw: -0.1032,
    l_hip_roll: 0.1094, l_hip_pitch: 0.689, l_knee: 0.7268, l_ankle_pitch: 0.1448, l_ankle_roll: -0.0042, r_hip_yaw: -0.0932, r_hip_roll: 0.2009, r_hip_pitch: 0.2708, r_knee: 0.5926, r_ankle_pitch: 0.4303,
    r_ankle_roll: -0.0962}
- beat: 4.25
  pose: {head_pan: -0.0618, head_tilt: -0.1531, l_shoulder_pitch: 0.458, l_shoulder_roll: 0.1258, l_elbow: 0.7921, r_shoulder_pitch: 0.86, r_shoulder_roll: -0.4522, r_elbow: 1.7756, l_hip_yaw: -0.1089,
    l_hip_roll: 0.1102, l_hip_pitch: 0.6911, l_knee: 0.7247, l_ankle_pitch: 0.142, l_ankle_roll: -0.0045, r_hip_yaw: -0.0988, r_hip_roll: 0.2014, r_hip_pitch: 0.2722, r_knee: 0.593, r_ankle_pitch: 0.4308,
    r_ankle_roll: -0.0963}
- beat: 4.375
  pose: {head_pan: -0.0617, head_tilt: -0.1519, l_shoulder_pitch: 0.449, l_shoulder_roll: 0.121, l_elbow: 0.7794, r_shoulder_pitch: 0.8547, r_shoulder_roll: -0.4542, r_elbow: 1.7773, l_hip_yaw: -0.1118,
    l_hip_roll: 0.1077, l_hip_pitch: 0.6916, l_knee: 0.7207, l_ankle_pitch: 0.1392, l_ankle_roll: -0.0036, r_hip_yaw: -0.1015, r_hip_roll: 0.1989, r_hip_pitch: 0.2746, r_knee: 0.5946, r_ankle_pitch: 0.4317,
    r_ankle_roll: -0.0954}
- beat: 4.5
  pose: {head_pan: -0.0618, head_tilt: -0.1499, l_shoulder_pitch: 0.4342, l_shoulder_roll: 0.1134, l_elbow: 0.7633, r_shoulder_pitch: 0.8482, r_shoulder_roll: -0.4578, r_elbow: 1.7842, l_hip_yaw: -0.1077,
    l_hip_roll: 0.099, l_hip_pitch: 0.6886, l_knee: 0.7138, l_ankle_pitch: 0.1368, l_ankle_roll: -0.0001, r_hip_yaw: -0.0973, r_hip_roll: 0.1907, r_hip_pitch: 0.279, r_knee: 0.5987, r_ankle_pitch: 0.4328,
    r_ankle_roll: -0.0924}
- beat: 4.625
  pose: {head_pan: -0.0608, head_tilt: -0.1444, l_shoulder_pitch: 0.4298, l_shoulder_roll: 0.1104, l_elbow: 0.756, r_shoulder_pitch: 0.8428, r_shoulder_roll: -0.4575, r_elbow: 1.785, l_hip_yaw: -0.0968,
    l_hip_roll: 0.0924, l_hip_pitch: 0.6874, l_knee: 0.7085, l_ankle_pitch: 0.1353, l_ankle_roll: 0.0026, r_hip_yaw: -0.086, r_hip_roll: 0.1847, r_hip_pitch: 0.2858, r_knee: 0.601, r_ankle_pitch: 0.4309,
    r_ankle_roll: -0.0903}
- beat: 4.75
  pose: {head_pan: -0.0571, head_tilt: -0.1361, l_shoulder_pitch: 0.433, l_shoulder_roll: 0.1124, l_elbow: 0.759, r_shoulder_pitch: 0.8408, r_shoulder_roll: -0.4549, r_elbow: 1.7803, l_hip_yaw: -0.0851,
    l_hip_roll: 0.0899, l_hip_pitch: 0.6881, l_knee: 0.7064, l_ankle_pitch: 0.1352, l_ankle_roll: 0.0037, r_hip_yaw: -0.0741, r_hip_roll: 0.1825, r_hip_pitch: 0.2917, r_knee: 0.601, r_ankle_pitch: 0.4276,
    r_ankle_roll: -0.0896}
- beat: 4.875
  pose: {head_pan: -0.0533, head_tilt: -0.1303, l_shoulder_pitch: 0.4358, l_shoulder_roll: 0.1123, l_elbow: 0.763, r_shoulder_pitch: 0.843, r_shoulder_roll: -0.4558, r_elbow: 1.7794, l_hip_yaw: -0.0767,
    l_hip_roll: 0.0868, l_hip_pitch: 0.6876, l_knee: 0.7044, l_ankle_pitch: 0.1351, l_ankle_roll: 0.0049, r_hip_yaw: -0.0654, r_hip_roll: 0.1798, r_hip_pitch: 0.2958, r_knee: 0.6017, r_ankle_pitch: 0.4257,
    r_ankle_roll: -0.0887}
- beat: 5
  pose: {head_pan: -0.0512, head_tilt: -0.1274, l_shoulder_pitch: 0.4373, l_shoulder_roll: 0.1117, l_elbow: 0.7652, r_shoulder_pitch: 0.8452, r_shoulder_roll: -0.4571, r_elbow: 1.7798, l_hip_yaw: -0.0712,
    l_hip_roll: 0.0845, l_hip_pitch: 0.687, l_knee: 0.703, l_ankle_pitch: 0.135, l_ankle_roll: 0.0059, r_hip_yaw: -0.0599, r_hip_roll: 0.1777, r_hip_pitch: 0.2983, r_knee: 0.6024, r_ankle_pitch: 0.4246,
    r_ankle_roll: -0.0879}
- beat: 5.125
  pose: {head_pan: -0.0497, head_tilt: -0.1251, l_shoulder_pitch: 0.4383, l_shoulder_roll: 0.1109, l_elbow: 0.767, r_shoulder_pitch: 0.8477, r_shoulder_roll: -0.4581, r_elbow: 1.7807, l_hip_yaw: -0.0651,
    l_hip_roll: 0.0821, l_hip_pitch: 0.6863, l_knee: 0.7017, l_ankle_pitch: 0.1352, l_ankle_roll: 0.0069, r_hip_yaw: -0.0537, r_hip_roll: 0.1755, r_hip_pitch: 0.3008, r_knee: 0.603, r_ankle_pitch: 0.4235,
    r_ankle_roll: -0.0872}
- beat: 5.25
  pose: {head_pan: -0.0482, head_tilt: -0.1224, l_shoulder_pitch: 0.4389, l_shoulder_roll: 0.1099, l_elbow: 0.7695, r_shoulder_pitch: 0.852, r_shoulder_roll: -0.4586, r_elbow: 1.7823, l_hip_yaw: -0.0538,
    l_hip_roll: 0.0783, l_hip_pitch: 0.685, l_knee: 0.7001, l_ankle_pitch: 0.136, l_ankle_roll: 0.0085, r_hip_yaw: -0.0422, r_hip_roll: 0.172, r_hip_pitch: 0.3048, r_knee: 0.6037, r_ankle_pitch: 0.4212,
    r_ankle_roll: -0.0859}
- beat: 5.375
  pose: {head_pan: -0.0494, head_tilt: -0.1202, l_shoulder_pitch: 0.4378, l_shoulder_roll: 0.1097, l_elbow: 0.7704, r_shoulder_pitch: 0.8585, r_shoulder_roll: -0.4549, r_elbow: 1.7843, l_hip_yaw: -0.0337,
    l_hip_roll: 0.0735, l_hip_pitch: 0.683, l_knee: 0.6994, l_ankle_pitch: 0.1388, l_ankle_roll: 0.0105, r_hip_yaw: -0.022, r_hip_roll: 0.1675, r_hip_pitch: 0.3105, r_knee: 0.6037, r_ankle_pitch: 0.417,
    r_ankle_roll: -0.0842}
- beat: 5.5
  pose: {head_pan: -0.0547, head_tilt: -0.1195, l_shoulder_pitch: 0.4371, l_shoulder_roll: 0.109, l_elbow: 0.7677, r_shoulder_pitch: 0.8701, r_shoulder_roll: -0.4475, r_elbow: 1.7869, l_hip_yaw: -0.0083,
    l_hip_roll: 0.0683, l_hip_pitch: 0.6803, l_knee: 0.6998, l_ankle_pitch: 0.1431, l_ankle_roll: 0.0127, r_hip_yaw: 0.0035, r_hip_roll: 0.1626, r_hip_pitch: 0.3166, r_knee: 0.6032, r_ankle_pitch: 0.4116,
    r_ankle_roll: -0.0823}
- beat: 5.625
  pose: {head_pan: -0.0622, head_tilt: -0.1191, l_shoulder_pitch: 0.4431, l_shoulder_roll: 0.1064, l_elbow: 0.7659, r_shoulder_pitch: 0.8857, r_shoulder_roll: -0.4444, r_elbow: 1.7917, l_hip_yaw: 0.0114,
    l_hip_roll: 0.0661, l_hip_pitch: 0.681, l_knee: 0.7, l_ankle_pitch: 0.1453, l_ankle_roll: 0.0138, r_hip_yaw: 0.0235, r_hip_roll: 0.1604, r_hip_pitch: 0.3234, r_knee: 0.6017, r_ankle_pitch: 0.4059, r_ankle_roll: -0.0813}
- beat: 5.75
  pose: {head_pan: -0.0672, head_tilt: -0.1186, l_shoulder_pitch: 0.454, l_shoulder_roll: 0.1058, l_elbow: 0.7669, r_shoulder_pitch: 0.8978, r_shoulder_roll: -0.4444, r_elbow: 1.7958, l_hip_yaw: 0.0193,
    l_hip_roll: 0.068, l_hip_pitch: 0.6853, l_knee: 0.7001, l_ankle_pitch: 0.1445, l_ankle_roll: 0.0132, r_hip_yaw: 0.0317, r_hip_roll: 0.1621, r_hip_pitch: 0.3293, r_knee: 0.5994, r_ankle_pitch: 0.4014,
    r_ankle_roll: -0.0817}
- beat: 5.875
  pose: {head_pan: -0.0695, head_tilt: -0.1189, l_shoulder_pitch: 0.4608, l_shoulder_roll: 0.1069, l_elbow: 0.7681, r_shoulder_pitch: 0.9048, r_shoulder_roll: -0.4418, r_elbow: 1.7962, l_hip_yaw: 0.0222,
    l_hip_roll: 0.0699, l_hip_pitch: 0.6886, l_knee: 0.7002, l_ankle_pitch: 0.1436, l_ankle_roll: 0.0125, r_hip_yaw: 0.0348, r_hip_roll: 0.1639, r_hip_pitch: 0.3326, r_knee: 0.5979, r_ankle_pitch: 0.3988,
    r_ankle_roll: -0.0823}
- beat: 6
  pose: {head_pan: -0.0707, head_tilt: -0.1197, l_shoulder_pitch: 0.4639, l_shoulder_roll: 0.1084, l_elbow: 0.7689, r_shoulder_pitch: 0.9079, r_shoulder_roll: -0.438, r_elbow: 1.795, l_hip_yaw: 0.0237,
    l_hip_roll: 0.0714, l_hip_pitch: 0.6905, l_knee: 0.7005, l_ankle_pitch: 0.1433, l_ankle_roll: 0.012, r_hip_yaw: 0.0364, r_hip_roll: 0.1652, r_hip_pitch: 0.3342, r_knee: 0.5968, r_ankle_pitch: 0.3973,
    r_ankle_roll: -0.0827}
- beat: 6.125
  pose: {head_pan: -0.072, head_tilt: -0.1209, l_shoulder_pitch: 0.4662, l_shoulder_roll: 0.1102, l_elbow: 0.7696, r_shoulder_pitch: 0.9104, r_shoulder_roll: -0.4333, r_elbow: 1.7933, l_hip_yaw: 0.0253,
    l_hip_roll: 0.0729, l_hip_pitch: 0.6923, l_knee: 0.701, l_ankle_pitch: 0.1431, l_ankle_roll: 0.0114, r_hip_yaw: 0.0382, r_hip_roll: 0.1667, r_hip_pitch: 0.3357, r_knee: 0.5957, r_ankle_pitch: 0.3959,
    r_ankle_roll: -0.0833}
- beat: 6.25
  pose: {head_pan: -0.0746, head_tilt: -0.1242, l_shoulder_pitch: 0.4679, l_shoulder_roll: 0.114, l_elbow: 0.7705, r_shoulder_pitch: 0.9125, r_shoulder_roll: -0.4234, r_elbow: 1.7903, l_hip_yaw: 0.0285,
    l_hip_roll: 0.0757, l_hip_pitch: 0.6952, l_knee: 0.7025, l_ankle_pitch: 0.1433, l_ankle_roll: 0.0102, r_hip_yaw: 0.0414, r_hip_roll: 0.1693, r_hip_pitch: 0.3378, r_knee: 0.5936, r_ankle_pitch: 0.3934,
    r_ankle_roll: -0.0843}
- beat: 6.375
  pose: {head_pan: -0.0794, head_tilt: -0.132, l_shoulder_pitch: 0.4666, l_shoulder_roll: 0.1206, l_elbow: 0.7711, r_shoulder_pitch: 0.9125, r_shoulder_roll: -0.4084, r_elbow: 1.7897, l_hip_yaw: 0.034,
    l_hip_roll: 0.0797, l_hip_pitch: 0.6992, l_knee: 0.705, l_ankle_pitch: 0.1441, l_ankle_roll: 0.0086, r_hip_yaw: 0.0471, r_hip_roll: 0.1731, r_hip_pitch: 0.3405, r_knee: 0.5904, r_ankle_pitch: 0.3897,
    r_ankle_roll: -0.0856}
- beat: 6.5
  pose: {head_pan: -0.0835, head_tilt: -0.1429, l_shoulder_pitch: 0.4636, l_shoulder_roll: 0.1264, l_elbow: 0.7715, r_shoulder_pitch: 0.9092, r_shoulder_roll: -0.4007, r_elbow: 1.7997, l_hip_yaw: 0.0399,
    l_hip_roll: 0.0823, l_hip_pitch: 0.7025, l_knee: 0.7066, l_ankle_pitch: 0.1447, l_ankle_roll: 0.0075, r_hip_yaw: 0.0532, r_hip_roll: 0.1754, r_hip_pitch: 0.3437, r_knee: 0.5878, r_ankle_pitch: 0.3864,
    r_ankle_roll: -0.0865}
- beat: 6.625
  pose: {head_pan: -0.0827, head_tilt: -0.1508, l_shoulder_pitch: 0.462, l_shoulder_roll: 0.1284, l_elbow: 0.772, r_shoulder_pitch: 0.8991, r_shoulder_roll: -0.4077, r_elbow: 1.8123, l_hip_yaw: 0.0435,
    l_hip_roll: 0.0839, l_hip_pitch: 0.704, l_knee: 0.7084, l_ankle_pitch: 0.1459, l_ankle_roll: 0.007, r_hip_yaw: 0.057, r_hip_roll: 0.1768, r_hip_pitch: 0.3446, r_knee: 0.5861, r_ankle_pitch: 0.3847,
    r_ankle_roll: -0.0868}
- beat: 6.75
  pose: {head_pan: -0.0801, head_tilt: -0.153, l_shoulder_pitch: 0.4586, l_shoulder_roll: 0.1269, l_elbow: 0.7718, r_shoulder_pitch: 0.8896, r_shoulder_roll: -0.418, r_elbow: 1.8173, l_hip_yaw: 0.0464,
    l_hip_roll: 0.0848, l_hip_pitch: 0.703, l_knee: 0.7113, l_ankle_pitch: 0.1486, l_ankle_roll: 0.0069, r_hip_yaw: 0.0597, r_hip_roll: 0.1776, r_hip_pitch: 0.3426, r_knee: 0.585, r_ankle_pitch: 0.3845,
    r_ankle_roll: -0.0869}
- beat: 6.875
  pose: {head_pan: -0.0787, head_tilt: -0.1522, l_shoulder_pitch: 0.4565, l_shoulder_roll: 0.1249, l_elbow: 0.7711, r_shoulder_pitch: 0.8846, r_shoulder_roll: -0.4236, r_elbow: 1.818, l_hip_yaw: 0.0486,
    l_hip_roll: 0.0858, l_hip_pitch: 0.703, l_knee: 0.7133, l_ankle_pitch: 0.1502, l_ankle_roll: 0.0067, r_hip_yaw: 0.0618, r_hip_roll: 0.1786, r_hip_pitch: 0.3417, r_knee: 0.584, r_ankle_pitch: 0.3839,
    r_ankle_roll: -0.087}
- beat: 7
  pose: {head_pan: -0.0781, head_tilt: -0.1511, l_shoulder_pitch: 0.456, l_shoulder_roll: 0.1234, l_elbow: 0.7706, r_shoulder_pitch: 0.8822, r_shoulder_roll: -0.4263, r_elbow: 1.8174, l_hip_yaw: 0.0499,
    l_hip_roll: 0.0866, l_hip_pitch: 0.7037, l_knee: 0.7141, l_ankle_pitch: 0.1507, l_ankle_roll: 0.0065, r_hip_yaw: 0.0632, r_hip_roll: 0.1793, r_hip_pitch: 0.3421, r_knee: 0.5832, r_ankle_pitch: 0.3832,
    r_ankle_roll: -0.0872}
- beat: 7.125
  pose: {head_pan: -0.0775, head_tilt: -0.1496, l_shoulder_pitch: 0.4558, l_shoulder_roll: 0.1217, l_elbow: 0.7701, r_shoulder_pitch: 0.8802, r_shoulder_roll: -0.4286, r_elbow: 1.8162, l_hip_yaw: 0.0513,
    l_hip_roll: 0.0873, l_hip_pitch: 0.7049, l_knee: 0.7146, l_ankle_pitch: 0.1508, l_ankle_roll: 0.0063, r_hip_yaw: 0.0646, r_hip_roll: 0.18, r_hip_pitch: 0.343, r_knee: 0.5824, r_ankle_pitch: 0.3823,
    r_ankle_roll: -0.0873}
- beat: 7.25
  pose: {head_pan: -0.0761, head_tilt: -0.1465, l_shoulder_pitch: 0.4564, l_shoulder_roll: 0.1177, l_elbow: 0.7697, r_shoulder_pitch: 0.8799, r_shoulder_roll: -0.4312, r_elbow: 1.8122, l_hip_yaw: 0.0536,
    l_hip_roll: 0.0874, l_hip_pitch: 0.7077, l_knee: 0.7134, l_ankle_pitch: 0.1493, l_ankle_roll: 0.0064, r_hip_yaw: 0.0672, r_hip_roll: 0.18, r_hip_pitch: 0.3468, r_knee: 0.5817, r_ankle_pitch: 0.3803,
    r_ankle_roll: -0.0871}
- beat: 7.375
  pose: {head_pan: -0.073, head_tilt: -0.1417, l_shoulder_pitch: 0.4565, l_shoulder_roll: 0.111, l_elbow: 0.7708, r_shoulder_pitch: 0.8891, r_shoulder_roll: -0.431, r_elbow: 1.8041, l_hip_yaw: 0.0582, l_hip_roll: 0.0838,
    l_hip_pitch: 0.7119, l_knee: 0.7072, l_ankle_pitch: 0.1444, l_ankle_roll: 0.0079, r_hip_yaw: 0.0724, r_hip_roll: 0.1763, r_hip_pitch: 0.3564, r_knee: 0.5825, r_ankle_pitch: 0.3771, r_ankle_roll: -0.0857}
- beat: 7.5
  pose: {head_pan: -0.0697, head_tilt: -0.1389, l_shoulder_pitch: 0.4579, l_shoulder_roll: 0.1106, l_elbow: 0.7693, r_shoulder_pitch: 0.9111, r_shoulder_roll: -0.4181, r_elbow: 1.7948, l_hip_yaw: 0.0661,
    l_hip_roll: 0.0785, l_hip_pitch: 0.7166, l_knee: 0.6988, l_ankle_pitch: 0.1384, l_ankle_roll: 0.0096, r_hip_yaw: 0.0808, r_hip_roll: 0.1709, r_hip_pitch: 0.3688, r_knee: 0.5837, r_ankle_pitch: 0.3728,
    r_ankle_roll: -0.0839}
- beat: 7.625
  pose: {head_pan: -0.0699, head_tilt: -0.1397, l_shoulder_pitch: 0.4618, l_shoulder_roll: 0.1143, l_elbow: 0.7633, r_shoulder_pitch: 0.9219, r_shoulder_roll: -0.4011, r_elbow: 1.7844, l_hip_yaw: 0.0717,
    l_hip_roll: 0.0769, l_hip_pitch: 0.7199, l_knee: 0.6953, l_ankle_pitch: 0.1354, l_ankle_roll: 0.01, r_hip_yaw: 0.0868, r_hip_roll: 0.169, r_hip_pitch: 0.3759, r_knee: 0.5836, r_ankle_pitch: 0.3696,
    r_ankle_roll: -0.0834}
- beat: 7.75
  pose: {head_pan: -0.0713, head_tilt: -0.1409, l_shoulder_pitch: 0.4619, l_shoulder_roll: 0.1134, l_elbow: 0.762, r_shoulder_pitch: 0.9231, r_shoulder_roll: -0.3944, r_elbow: 1.7797, l_hip_yaw: 0.0738,
    l_hip_roll: 0.0764, l_hip_pitch: 0.7212, l_knee: 0.6942, l_ankle_pitch: 0.1345, l_ankle_roll: 0.0101, r_hip_yaw: 0.089, r_hip_roll: 0.1685, r_hip_pitch: 0.3784, r_knee: 0.5834, r_ankle_pitch: 0.3683,
    r_ankle_roll: -0.0832}
- beat: 7.875
  pose: {head_pan: -0.0727, head_tilt: -0.1406, l_shoulder_pitch: 0.4618, l_shoulder_roll: 0.1117, l_elbow: 0.7629, r_shoulder_pitch: 0.9233, r_shoulder_roll: -0.3942, r_elbow: 1.7803, l_hip_yaw: 0.0746,
    l_hip_roll: 0.0763, l_hip_pitch: 0.7226, l_knee: 0.6933, l_ankle_pitch: 0.1335, l_ankle_roll: 0.0102, r_hip_yaw: 0.0899, r_hip_roll: 0.1683, r_hip_pitch: 0.3804, r_knee: 0.5832, r_ankle_pitch: 0.3674,
    r_ankle_roll: -0.0831}
- beat: 8
  pose: {head_pan: -0.0736, head_tilt: -0.1401, l_shoulder_pitch: 0.4622, l_shoulder_roll: 0.1105, l_elbow: 0.7634, r_shoulder_pitch: 0.9233, r_shoulder_roll: -0.3952, r_elbow: 1.7815, l_hip_yaw: 0.0749,
    l_hip_roll: 0.0762, l_hip_pitch: 0.7238, l_knee: 0.6925, l_ankle_pitch: 0.1326, l_ankle_roll: 0.0103, r_hip_yaw: 0.0903, r_hip_roll: 0.1683, r_hip_pitch: 0.382, r_knee: 0.583, r_ankle_pitch: 0.3668,
    r_ankle_roll: -0.083}
- beat: 8.125
  pose: {head_pan: -0.0746, head_tilt: -0.1393, l_shoulder_pitch: 0.4631, l_shoulder_roll: 0.1091, l_elbow: 0.7637, r_shoulder_pitch: 0.9232, r_shoulder_roll: -0.397, r_elbow: 1.7828, l_hip_yaw: 0.075,
    l_hip_roll: 0.0762, l_hip_pitch: 0.7252, l_knee: 0.6916, l_ankle_pitch: 0.1316, l_ankle_roll: 0.0103, r_hip_yaw: 0.0905, r_hip_roll: 0.1682, r_hip_pitch: 0.3838, r_knee: 0.5828, r_ankle_pitch: 0.3661,
    r_ankle_roll: -0.0829}
- beat: 8.25
  pose: {head_pan: -0.0762, head_tilt: -0.138, l_shoulder_pitch: 0.465, l_shoulder_roll: 0.1065, l_elbow: 0.7631, r_shoulder_pitch: 0.9223, r_shoulder_roll: -0.4007, r_elbow: 1.7842, l_hip_yaw: 0.0745,
    l_hip_roll: 0.0758, l_hip_pitch: 0.7273, l_knee: 0.6897, l_ankle_pitch: 0.1296, l_ankle_roll: 0.0106, r_hip_yaw: 0.0903, r_hip_roll: 0.1678, r_hip_pitch: 0.3867, r_knee: 0.5828, r_ankle_pitch: 0.3653,
    r_ankle_roll: -0.0827}
- beat: 8.375
  pose: {head_pan: -0.078, head_tilt: -0.1374, l_shoulder_pitch: 0.4658, l_shoulder_roll: 0.1025, l_elbow: 0.7595, r_shoulder_pitch: 0.9171, r_shoulder_roll: -0.4062, r_elbow: 1.7814, l_hip_yaw: 0.0723,
    l_hip_roll: 0.0738, l_hip_pitch: 0.7274, l_knee: 0.6868, l_ankle_pitch: 0.1275, l_ankle_roll: 0.0114, r_hip_yaw: 0.0882, r_hip_roll: 0.1659, r_hip_pitch: 0.3883, r_knee: 0.5842, r_ankle_pitch: 0.3659,
    r_ankle_roll: -0.082}
- beat: 8.5
  pose: {head_pan: -0.0804, head_tilt: -0.1403, l_shoulder_pitch: 0.461, l_shoulder_roll: 0.1006, l_elbow: 0.7531, r_shoulder_pitch: 0.9034, r_shoulder_roll: -0.4099, r_elbow: 1.7748, l_hip_yaw: 0.0688,
    l_hip_roll: 0.0701, l_hip_pitch: 0.7228, l_knee: 0.6851, l_ankle_pitch: 0.1278, l_ankle_roll: 0.0128, r_hip_yaw: 0.0844, r_hip_roll: 0.1625, r_hip_pitch: 0.3851, r_knee: 0.5873, r_ankle_pitch: 0.3694,
    r_ankle_roll: -0.0809}
- beat: 8.625
  pose: {head_pan: -0.085, head_tilt: -0.1467, l_shoulder_pitch: 0.4524, l_shoulder_roll: 0.0983, l_elbow: 0.7469, r_shoulder_pitch: 0.8907, r_shoulder_roll: -0.4154, r_elbow: 1.7762, l_hip_yaw: 0.0645,
    l_hip_roll: 0.0628, l_hip_pitch: 0.7145, l_knee: 0.6817, l_ankle_pitch: 0.1283, l_ankle_roll: 0.0155, r_hip_yaw: 0.0798, r_hip_roll: 0.1556, r_hip_pitch: 0.3804, r_knee: 0.5929, r_ankle_pitch: 0.3752,
    r_ankle_roll: -0.0786}
- beat: 8.75
  pose: {head_pan: -0.0876, head_tilt: -0.1523, l_shoulder_pitch: 0.4448, l_shoulder_roll: 0.0917, l_elbow: 0.7414, r_shoulder_pitch: 0.8827, r_shoulder_roll: -0.4225, r_elbow: 1.7795, l_hip_yaw: 0.0576,
    l_hip_roll: 0.0531, l_hip_pitch: 0.7066, l_knee: 0.6747, l_ankle_pitch: 0.126, l_ankle_roll: 0.019, r_hip_yaw: 0.0726, r_hip_roll: 0.1464, r_hip_pitch: 0.378, r_knee: 0.6005, r_ankle_pitch: 0.3818,
    r_ankle_roll: -0.0755}
- beat: 8.875
  pose: {head_pan: -0.087, head_tilt: -0.1545, l_shoulder_pitch: 0.4409, l_shoulder_roll: 0.0857, l_elbow: 0.7365, r_shoulder_pitch: 0.8769, r_shoulder_roll: -0.4279, r_elbow: 1.7804, l_hip_yaw: 0.0501,
    l_hip_roll: 0.0467, l_hip_pitch: 0.7022, l_knee: 0.669, l_ankle_pitch: 0.1232, l_ankle_roll: 0.0213, r_hip_yaw: 0.065, r_hip_roll: 0.1404, r_hip_pitch: 0.377, r_knee: 0.606, r_ankle_pitch: 0.3867, r_ankle_roll: -0.0736}
- beat: 9
  pose: {head_pan: -0.086, head_tilt: -0.1555, l_shoulder_pitch: 0.4389, l_shoulder_roll: 0.0819, l_elbow: 0.7332, r_shoulder_pitch: 0.8733, r_shoulder_roll: -0.4315, r_elbow: 1.7807, l_hip_yaw: 0.0446,
    l_hip_roll: 0.0434, l_hip_pitch: 0.6999, l_knee: 0.6657, l_ankle_pitch: 0.1212, l_ankle_roll: 0.0225, r_hip_yaw: 0.0594, r_hip_roll: 0.1374, r_hip_pitch: 0.3763, r_knee: 0.6092, r_ankle_pitch: 0.3897,
    r_ankle_roll: -0.0726}
- beat: 9.125
  pose: {head_pan: -0.0844, head_tilt: -0.1561, l_shoulder_pitch: 0.4375, l_shoulder_roll: 0.0788, l_elbow: 0.7297, r_shoulder_pitch: 0.87, r_shoulder_roll: -0.4357, r_elbow: 1.7816, l_hip_yaw: 0.0378,
    l_hip_roll: 0.0415, l_hip_pitch: 0.6984, l_knee: 0.6632, l_ankle_pitch: 0.1194, l_ankle_roll: 0.0232, r_hip_yaw: 0.0526, r_hip_roll: 0.1356, r_hip_pitch: 0.3751, r_knee: 0.6117, r_ankle_pitch: 0.3926,
    r_ankle_roll: -0.0721}
- beat: 9.25
  pose: {head_pan: -0.0819, head_tilt: -0.1568, l_shoulder_pitch: 0.4359, l_shoulder_roll: 0.0747, l_elbow: 0.7243, r_shoulder_pitch: 0.8654, r_shoulder_roll: -0.4441, r_elbow: 1.7846, l_hip_yaw: 0.0248,
    l_hip_roll: 0.0407, l_hip_pitch: 0.6969, l_knee: 0.6606, l_ankle_pitch: 0.1168, l_ankle_roll: 0.0235, r_hip_yaw: 0.0395, r_hip_roll: 0.135, r_hip_pitch: 0.3718, r_knee: 0.6146, r_ankle_pitch: 0.3972,
    r_ankle_roll: -0.072}
- beat: 9.375
  pose: {head_pan: -0.0794, head_tilt: -0.1564, l_shoulder_pitch: 0.4363, l_shoulder_roll: 0.0731, l_elbow: 0.7209, r_shoulder_pitch: 0.8623, r_shoulder_roll: -0.4596, r_elbow: 1.792, l_hip_yaw: 0.0001,
    l_hip_roll: 0.047, l_hip_pitch: 0.6981, l_knee: 0.6615, l_ankle_pitch: 0.114, l_ankle_roll: 0.0212, r_hip_yaw: 0.0146, r_hip_roll: 0.1414, r_hip_pitch: 0.3637, r_knee: 0.6149, r_ankle_pitch: 0.4031,
    r_ankle_roll: -0.0743}
- beat: 9.5
  pose: {head_pan: -0.0775, head_tilt: -0.1536, l_shoulder_pitch: 0.4405, l_shoulder_roll: 0.0774, l_elbow: 0.7247, r_shoulder_pitch: 0.8621, r_shoulder_roll: -0.4719, r_elbow: 1.7932, l_hip_yaw: -0.0315,
    l_hip_roll: 0.0627, l_hip_pitch: 0.7043, l_knee: 0.6677, l_ankle_pitch: 0.1117, l_ankle_roll: 0.0153, r_hip_yaw: -0.0173, r_hip_roll: 0.1566, r_hip_pitch: 0.3526, r_knee: 0.6105, r_ankle_pitch: 0.4077,
    r_ankle_roll: -0.0797}
- beat: 9.625
  pose: {head_pan: -0.0759, head_tilt: -0.1497, l_shoulder_pitch: 0.4444, l_shoulder_roll: 0.0845, l_elbow: 0.7293, r_shoulder_pitch: 0.8607, r_shoulder_roll: -0.4747, r_elbow: 1.7891, l_hip_yaw: -0.0568,
    l_hip_roll: 0.0803, l_hip_pitch: 0.7121, l_knee: 0.676, l_ankle_pitch: 0.1109, l_ankle_roll: 0.0085, r_hip_yaw: -0.0429, r_hip_roll: 0.1734, r_hip_pitch: 0.3431, r_knee: 0.6039, r_ankle_pitch: 0.4096,
    r_ankle_roll: -0.0856}
- beat: 9.75
  pose: {head_pan: -0.0751, head_tilt: -0.1455, l_shoulder_pitch: 0.4482, l_shoulder_roll: 0.0888, l_elbow: 0.7345, r_shoulder_pitch: 0.8617, r_shoulder_roll: -0.476, r_elbow: 1.79, l_hip_yaw: -0.07, l_hip_roll: 0.0924,
    l_hip_pitch: 0.7198, l_knee: 0.6802, l_ankle_pitch: 0.1091, l_ankle_roll: 0.0039, r_hip_yaw: -0.056, r_hip_roll: 0.1848, r_hip_pitch: 0.3409, r_knee: 0.599, r_ankle_pitch: 0.4088, r_ankle_roll: -0.0896}
- beat: 9.875
  pose: {head_pan: -0.0749, head_tilt: -0.1429, l_shoulder_pitch: 0.4517, l_shoulder_roll: 0.0907, l_elbow: 0.7386, r_shoulder_pitch: 0.8635, r_shoulder_roll: -0.4758, r_elbow: 1.7908, l_hip_yaw: -0.0744,
    l_hip_roll: 0.0989, l_hip_pitch: 0.7258, l_knee: 0.6809, l_ankle_pitch: 0.1068, l_ankle_roll: 0.0014, r_hip_yaw: -0.0601, r_hip_roll: 0.1909, r_hip_pitch: 0.3432, r_knee: 0.5961, r_ankle_pitch: 0.4067,
    r_ankle_roll: -0.0916}
- beat: 10
  pose: {head_pan: -0.0748, head_tilt: -0.1417, l_shoulder_pitch: 0.4539, l_shoulder_roll: 0.0916, l_elbow: 0.7407, r_shoulder_pitch: 0.8649, r_shoulder_roll: -0.4752, r_elbow: 1.7908, l_hip_yaw: -0.0753,
    l_hip_roll: 0.1021, l_hip_pitch: 0.7297, l_knee: 0.6808, l_ankle_pitch: 0.1052, l_ankle_roll: 0.0002, r_hip_yaw: -0.0608, r_hip_roll: 0.1939, r_hip_pitch: 0.3459, r_knee: 0.5945, r_ankle_pitch: 0.4049,
    r_ankle_roll: -0.0927}
- beat: 10.125
  pose: {head_pan: -0.0748, head_tilt: -0.1408, l_shoulder_pitch: 0.456, l_shoulder_roll: 0.0923, l_elbow: 0.7424, r_shoulder_pitch: 0.8663, r_shoulder_roll: -0.4744, r_elbow: 1.7905, l_hip_yaw: -0.0753,
    l_hip_roll: 0.105, l_hip_pitch: 0.7334, l_knee: 0.6805, l_ankle_pitch: 0.1037, l_ankle_roll: -0.0008, r_hip_yaw: -0.0606, r_hip_roll: 0.1966, r_hip_pitch: 0.3487, r_knee: 0.593, r_ankle_pitch: 0.403,
    r_ankle_roll: -0.0936}
- beat: 10.25
  pose: {head_pan: -0.0746, head_tilt: -0.1404, l_shoulder_pitch: 0.4588, l_shoulder_roll: 0.0929, l_elbow: 0.7442, r_shoulder_pitch: 0.8689, r_shoulder_roll: -0.473, r_elbow: 1.7894, l_hip_yaw: -0.0734,
    l_hip_roll: 0.1087, l_hip_pitch: 0.7388, l_knee: 0.6801, l_ankle_pitch: 0.1017, l_ankle_roll: -0.0021, r_hip_yaw: -0.0583, r_hip_roll: 0.2001, r_hip_pitch: 0.3536, r_knee: 0.5906, r_ankle_pitch: 0.3997,
    r_ankle_roll: -0.0947}
- beat: 10.375
  pose: {head_pan: -0.0745, head_tilt: -0.142, l_shoulder_pitch: 0.4601, l_shoulder_roll: 0.0927, l_elbow: 0.7453, r_shoulder_pitch: 0.8727, r_shoulder_roll: -0.4711, r_elbow: 1.7863, l_hip_yaw: -0.0659,
    l_hip_roll: 0.1123, l_hip_pitch: 0.7439, l_knee: 0.6816, l_ankle_pitch: 0.1017, l_ankle_roll: -0.0032, r_hip_yaw: -0.0505, r_hip_roll: 0.2036, r_hip_pitch: 0.3586, r_knee: 0.5871, r_ankle_pitch: 0.395,
    r_ankle_roll: -0.0958}
- beat: 10.5
  pose: {head_pan: -0.0745, head_tilt: -0.1453, l_shoulder_pitch: 0.4577, l_shoulder_roll: 0.0924, l_elbow: 0.748, r_shoulder_pitch: 0.87, r_shoulder_roll: -0.4705, r_elbow: 1.7825, l_hip_yaw: -0.0518,
    l_hip_roll: 0.1166, l_hip_pitch: 0.7466, l_knee: 0.6893, l_ankle_pitch: 0.1073, l_ankle_roll: -0.0044, r_hip_yaw: -0.0363, r_hip_roll: 0.2079, r_hip_pitch: 0.3592, r_knee: 0.5815, r_ankle_pitch: 0.3895,
    r_ankle_roll: -0.097}
- beat: 10.625
  pose: {head_pan: -0.0731, head_tilt: -0.1469, l_shoulder_pitch: 0.4576, l_shoulder_roll: 0.0934, l_elbow: 0.7491, r_shoulder_pitch: 0.8571, r_shoulder_roll: -0.4708, r_elbow: 1.7799, l_hip_yaw: -0.0376,
    l_hip_roll: 0.1241, l_hip_pitch: 0.7508, l_knee: 0.6999, l_ankle_pitch: 0.1144, l_ankle_roll: -0.0067, r_hip_yaw: -0.0221, r_hip_roll: 0.2152, r_hip_pitch: 0.3587, r_knee: 0.5741, r_ankle_pitch: 0.3833,
    r_ankle_roll: -0.0991}
- beat: 10.75
  pose: {head_pan: -0.0703, head_tilt: -0.1459, l_shoulder_pitch: 0.4561, l_shoulder_roll: 0.0953, l_elbow: 0.7506, r_shoulder_pitch: 0.8518, r_shoulder_roll: -0.4692, r_elbow: 1.7787, l_hip_yaw: -0.0281,
    l_hip_roll: 0.1276, l_hip_pitch: 0.7532, l_knee: 0.7053, l_ankle_pitch: 0.1182, l_ankle_roll: -0.0078, r_hip_yaw: -0.0125, r_hip_roll: 0.2186, r_hip_pitch: 0.3594, r_knee: 0.5702, r_ankle_pitch: 0.3795,
    r_ankle_roll: -0.1001}
- beat: 10.875
  pose: {head_pan: -0.069, head_tilt: -0.1448, l_shoulder_pitch: 0.4545, l_shoulder_roll: 0.0971, l_elbow: 0.751, r_shoulder_pitch: 0.8514, r_shoulder_roll: -0.4667, r_elbow: 1.779, l_hip_yaw: -0.0231,
    l_hip_roll: 0.1281, l_hip_pitch: 0.7533, l_knee: 0.7074, l_ankle_pitch: 0.1201, l_ankle_roll: -0.008, r_hip_yaw: -0.0075, r_hip_roll: 0.219, r_hip_pitch: 0.3596, r_knee: 0.569, r_ankle_pitch: 0.3781,
    r_ankle_roll: -0.1002}
- beat: 11
  pose: {head_pan: -0.0687, head_tilt: -0.1442, l_shoulder_pitch: 0.4539, l_shoulder_roll: 0.0981, l_elbow: 0.7498, r_shoulder_pitch: 0.8507, r_shoulder_roll: -0.4649, r_elbow: 1.7793, l_hip_yaw: -0.0208,
    l_hip_roll: 0.1278, l_hip_pitch: 0.7528, l_knee: 0.7084, l_ankle_pitch: 0.1212, l_ankle_roll: -0.0079, r_hip_yaw: -0.0052, r_hip_roll: 0.2188, r_hip_pitch: 0.3592, r_knee: 0.5687, r_ankle_pitch: 0.3778,
    r_ankle_roll: -0.1002}
- beat: 11.125
  pose: {head_pan: -0.0687, head_tilt: -0.1437, l_shoulder_pitch: 0.4534, l_shoulder_roll: 0.099, l_elbow: 0.7479, r_shoulder_pitch: 0.8495, r_shoulder_roll: -0.4632, r_elbow: 1.7798, l_hip_yaw: -0.0189,
    l_hip_roll: 0.1273, l_hip_pitch: 0.7518, l_knee: 0.7092, l_ankle_pitch: 0.1223, l_ankle_roll: -0.0077, r_hip_yaw: -0.0034, r_hip_roll: 0.2183, r_hip_pitch: 0.3585, r_knee: 0.5687, r_ankle_pitch: 0.3778,
    r_ankle_roll: -0.1}
- beat: 11.25
  pose: {head_pan: -0.0691, head_tilt: -0.1432, l_shoulder_pitch: 0.4525, l_shoulder_roll: 0.0997, l_elbow: 0.744, r_shoulder_pitch: 0.8457, r_shoulder_roll: -0.461, r_elbow: 1.781, l_hip_yaw: -0.0169,
    l_hip_roll: 0.1257, l_hip_pitch: 0.7491, l_knee: 0.7103, l_ankle_pitch: 0.1243, l_ankle_roll: -0.0071, r_hip_yaw: -0.0016, r_hip_roll: 0.2169, r_hip_pitch: 0.3563, r_knee: 0.5692, r_ankle_pitch: 0.3786,
    r_ankle_roll: -0.0996}
- beat: 11.375
  pose: {head_pan: -0.0701, head_tilt: -0.1419, l_shoulder_pitch: 0.45, l_shoulder_roll: 0.1004, l_elbow: 0.741, r_shoulder_pitch: 0.8393, r_shoulder_roll: -0.4598, r_elbow: 1.7839, l_hip_yaw: -0.0156,
    l_hip_roll: 0.1222, l_hip_pitch: 0.7439, l_knee: 0.7111, l_ankle_pitch: 0.1269, l_ankle_roll: -0.0059, r_hip_yaw: -0.0006, r_hip_roll: 0.2136, r_hip_pitch: 0.3524, r_knee: 0.5711, r_ankle_pitch: 0.3809,
    r_ankle_roll: -0.0985}
- beat: 11.5
  pose: {head_pan: -0.0708, head_tilt: -0.138, l_shoulder_pitch: 0.4517, l_shoulder_roll: 0.1015, l_elbow: 0.7437, r_shoulder_pitch: 0.8373, r_shoulder_roll: -0.4594, r_elbow: 1.7847, l_hip_yaw: -0.0156,
    l_hip_roll: 0.1173, l_hip_pitch: 0.7395, l_knee: 0.7087, l_ankle_pitch: 0.1269, l_ankle_roll: -0.0042, r_hip_yaw: -0.0007, r_hip_roll: 0.209, r_hip_pitch: 0.351, r_knee: 0.574, r_ankle_pitch: 0.3831,
    r_ankle_roll: -0.097}
- beat: 11.625
  pose: {head_pan: -0.0711, head_tilt: -0.1342, l_shoulder_pitch: 0.4582, l_shoulder_roll: 0.1019, l_elbow: 0.7494, r_shoulder_pitch: 0.8412, r_shoulder_roll: -0.4585, r_elbow: 1.7803, l_hip_yaw: -0.0165,
    l_hip_roll: 0.1126, l_hip_pitch: 0.7366, l_knee: 0.7048, l_ankle_pitch: 0.1252, l_ankle_roll: -0.0026, r_hip_yaw: -0.0016, r_hip_roll: 0.2046, r_hip_pitch: 0.3516, r_knee: 0.577, r_ankle_pitch: 0.3848,
    r_ankle_roll: -0.0957}
- beat: 11.75
  pose: {head_pan: -0.0721, head_tilt: -0.1339, l_shoulder_pitch: 0.4607, l_shoulder_roll: 0.102, l_elbow: 0.7521, r_shoulder_pitch: 0.8472, r_shoulder_roll: -0.4571, r_elbow: 1.7778, l_hip_yaw: -0.0166,
    l_hip_roll: 0.1085, l_hip_pitch: 0.7318, l_knee: 0.7035, l_ankle_pitch: 0.1259, l_ankle_roll: -0.0011, r_hip_yaw: -0.002, r_hip_roll: 0.2006, r_hip_pitch: 0.3491, r_knee: 0.5797, r_ankle_pitch: 0.3871,
    r_ankle_roll: -0.0944}
- beat: 11.875
  pose: {head_pan: -0.0735, head_tilt: -0.1348, l_shoulder_pitch: 0.4599, l_shoulder_roll: 0.1021, l_elbow: 0.7518, r_shoulder_pitch: 0.8514, r_shoulder_roll: -0.4551, r_elbow: 1.7774, l_hip_yaw: -0.016,
    l_hip_roll: 0.1056, l_hip_pitch: 0.7274, l_knee: 0.7039, l_ankle_pitch: 0.1279, l_ankle_roll: -0.0002, r_hip_yaw: -0.0016, r_hip_roll: 0.198, r_hip_pitch: 0.3457, r_knee: 0.5813, r_ankle_pitch: 0.3891,
    r_ankle_roll: -0.0936}
- beat: 12
  pose: {head_pan: -0.0745, head_tilt: -0.1355, l_shoulder_pitch: 0.4588, l_shoulder_roll: 0.1022, l_elbow: 0.751, r_shoulder_pitch: 0.8537, r_shoulder_roll: -0.4537, r_elbow: 1.7776, l_hip_yaw: -0.0154,
    l_hip_roll: 0.1038, l_hip_pitch: 0.7243, l_knee: 0.7045, l_ankle_pitch: 0.1294, l_ankle_roll: 0.0005, r_hip_yaw: -0.0012, r_hip_roll: 0.1963, r_hip_pitch: 0.3432, r_knee: 0.5824, r_ankle_pitch: 0.3905,
    r_ankle_roll: -0.0931}
- beat: 12.125
  pose: {head_pan: -0.0755, head_tilt: -0.1363, l_shoulder_pitch: 0.4574, l_shoulder_roll: 0.1021, l_elbow: 0.7499, r_shoulder_pitch: 0.8559, r_shoulder_roll: -0.4523, r_elbow: 1.778, l_hip_yaw: -0.0147,
    l_hip_roll: 0.1019, l_hip_pitch: 0.721, l_knee: 0.7052, l_ankle_pitch: 0.1311, l_ankle_roll: 0.0011, r_hip_yaw: -0.0008, r_hip_roll: 0.1945, r_hip_pitch: 0.3404, r_knee: 0.5834, r_ankle_pitch: 0.3919,
    r_ankle_roll: -0.0925}
- beat: 12.25
  pose: {head_pan: -0.0771, head_tilt: -0.1374, l_shoulder_pitch: 0.455, l_shoulder_roll: 0.1012, l_elbow: 0.7475, r_shoulder_pitch: 0.8589, r_shoulder_roll: -0.4502, r_elbow: 1.779, l_hip_yaw: -0.0137,
    l_hip_roll: 0.0981, l_hip_pitch: 0.7152, l_knee: 0.7059, l_ankle_pitch: 0.1337, l_ankle_roll: 0.0025, r_hip_yaw: -0.0001, r_hip_roll: 0.191, r_hip_pitch: 0.3359, r_knee: 0.5856, r_ankle_pitch: 0.3946,
    r_ankle_roll: -0.0913}
- beat: 12.375
  pose: {head_pan: -0.0784, head_tilt: -0.1388, l_shoulder_pitch: 0.4527, l_shoulder_roll: 0.0981, l_elbow: 0.7437, r_shoulder_pitch: 0.8625, r_shoulder_roll: -0.4478, r_elbow: 1.7796, l_hip_yaw: -0.0132,
    l_hip_roll: 0.0906, l_hip_pitch: 0.706, l_knee: 0.7048, l_ankle_pitch: 0.1363, l_ankle_roll: 0.0051, r_hip_yaw: -0.0001, r_hip_roll: 0.1839, r_hip_pitch: 0.3303, r_knee: 0.5901, r_ankle_pitch: 0.3992,
    r_ankle_roll: -0.089}
- beat: 12.5
  pose: {head_pan: -0.0778, head_tilt: -0.1405, l_shoulder_pitch: 0.4535, l_shoulder_roll: 0.0932, l_elbow: 0.7403, r_shoulder_pitch: 0.8682, r_shoulder_roll: -0.4418, r_elbow: 1.7727, l_hip_yaw: -0.0149,
    l_hip_roll: 0.0803, l_hip_pitch: 0.6965, l_knee: 0.6997, l_ankle_pitch: 0.1361, l_ankle_roll: 0.0088, r_hip_yaw: -0.0021, r_hip_roll: 0.1741, r_hip_pitch: 0.3266, r_knee: 0.5969, r_ankle_pitch: 0.4047,
    r_ankle_roll: -0.0858}
- beat: 12.625
  pose: {head_pan: -0.0783, head_tilt: -0.145, l_shoulder_pitch: 0.4636, l_shoulder_roll: 0.0956, l_elbow: 0.7318, r_shoulder_pitch: 0.8884, r_shoulder_roll: -0.4235, r_elbow: 1.7605, l_hip_yaw: -0.018,
    l_hip_roll: 0.0731, l_hip_pitch: 0.6866, l_knee: 0.6978, l_ankle_pitch: 0.1376, l_ankle_roll: 0.0109, r_hip_yaw: -0.0059, r_hip_roll: 0.1672, r_hip_pitch: 0.3198, r_knee: 0.6025, r_ankle_pitch: 0.4105,
    r_ankle_roll: -0.0839}
- beat: 12.75
  pose: {head_pan: -0.0805, head_tilt: -0.1515, l_shoulder_pitch: 0.489, l_shoulder_roll: 0.1109, l_elbow: 0.7218, r_shoulder_pitch: 0.9261, r_shoulder_roll: -0.3937, r_elbow: 1.7535, l_hip_yaw: -0.0192,
    l_hip_roll: 0.0703, l_hip_pitch: 0.6774, l_knee: 0.7004, l_ankle_pitch: 0.1415, l_ankle_roll: 0.0111, r_hip_yaw: -0.0078, r_hip_roll: 0.1647, r_hip_pitch: 0.3107, r_knee: 0.6056, r_ankle_pitch: 0.4148,
    r_ankle_roll: -0.0839}
- beat: 12.875
  pose: {head_pan: -0.0813, head_tilt: -0.1567, l_shoulder_pitch: 0.5151, l_shoulder_roll: 0.1279, l_elbow: 0.7192, r_shoulder_pitch: 0.9633, r_shoulder_roll: -0.3667, r_elbow: 1.7514, l_hip_yaw: -0.0175,
    l_hip_roll: 0.0682, l_hip_pitch: 0.6708, l_knee: 0.702, l_ankle_pitch: 0.1443, l_ankle_roll: 0.0111, r_hip_yaw: -0.0066, r_hip_roll: 0.1627, r_hip_pitch: 0.3051, r_knee: 0.608, r_ankle_pitch: 0.4173,
    r_ankle_roll: -0.084}
- beat: 13
  pose: {head_pan: -0.0814, head_tilt: -0.16, l_shoulder_pitch: 0.5331, l_shoulder_roll: 0.14, l_elbow: 0.7201, r_shoulder_pitch: 0.9891, r_shoulder_roll: -0.3491, r_elbow: 1.7512, l_hip_yaw: -0.0156, l_hip_roll: 0.0664,
    l_hip_pitch: 0.6666, l_knee: 0.7026, l_ankle_pitch: 0.1459, l_ankle_roll: 0.0112, r_hip_yaw: -0.005, r_hip_roll: 0.161, r_hip_pitch: 0.3022, r_knee: 0.6097, r_ankle_pitch: 0.4187, r_ankle_roll: -0.084}
- beat: 13.125
  pose: {head_pan: -0.0808, head_tilt: -0.1635, l_shoulder_pitch: 0.5536, l_shoulder_roll: 0.1547, l_elbow: 0.7247, r_shoulder_pitch: 1.0189, r_shoulder_roll: -0.3306, r_elbow: 1.7524, l_hip_yaw: -0.0127,
    l_hip_roll: 0.0637, l_hip_pitch: 0.662, l_knee: 0.7024, l_ankle_pitch: 0.1473, l_ankle_roll: 0.0116, r_hip_yaw: -0.0024, r_hip_roll: 0.1585, r_hip_pitch: 0.2999, r_knee: 0.6119, r_ankle_pitch: 0.42,
    r_ankle_roll: -0.0837}
- beat: 13.25
  pose: {head_pan: -0.0793, head_tilt: -0.1693, l_shoulder_pitch: 0.5913, l_shoulder_roll: 0.1833, l_elbow: 0.7381, r_shoulder_pitch: 1.0733, r_shoulder_roll: -0.2999, r_elbow: 1.7568, l_hip_yaw: -0.0065,
    l_hip_roll: 0.0578, l_hip_pitch: 0.6537, l_knee: 0.7008, l_ankle_pitch: 0.1491, l_ankle_roll: 0.0127, r_hip_yaw: 0.0033, r_hip_roll: 0.1528, r_hip_pitch: 0.2971, r_knee: 0.6165, r_ankle_pitch: 0.4223,
    r_ankle_roll: -0.0828}
- beat: 13.375
  pose: {head_pan: -0.0759, head_tilt: -0.1777, l_shoulder_pitch: 0.6566, l_shoulder_roll: 0.2401, l_elbow: 0.7747, r_shoulder_pitch: 1.1655, r_shoulder_roll: -0.2565, r_elbow: 1.7709, l_hip_yaw: 0.0069,
    l_hip_roll: 0.0439, l_hip_pitch: 0.6392, l_knee: 0.6943, l_ankle_pitch: 0.1504, l_ankle_roll: 0.0159, r_hip_yaw: 0.0161, r_hip_roll: 0.1394, r_hip_pitch: 0.2961, r_knee: 0.6263, r_ankle_pitch: 0.4264,
    r_ankle_roll: -0.08}
- beat: 13.5
  pose: {head_pan: -0.0713, head_tilt: -0.189, l_shoulder_pitch: 0.7401, l_shoulder_roll: 0.3254, l_elbow: 0.8296, r_shoulder_pitch: 1.2816, r_shoulder_roll: -0.216, r_elbow: 1.8023, l_hip_yaw: 0.0276,
    l_hip_roll: 0.0203, l_hip_pitch: 0.617, l_knee: 0.6826, l_ankle_pitch: 0.1523, l_ankle_roll: 0.0221, r_hip_yaw: 0.036, r_hip_roll: 0.1163, r_hip_pitch: 0.2961, r_knee: 0.6425, r_ankle_pitch: 0.4337,
    r_ankle_roll: -0.0742}
- beat: 13.625
  pose: {head_pan: -0.0659, head_tilt: -0.2054, l_shoulder_pitch: 0.8206, l_shoulder_roll: 0.4126, l_elbow: 0.8707, r_shoulder_pitch: 1.4006, r_shoulder_roll: -0.2007, r_elbow: 1.8564, l_hip_yaw: 0.047,
    l_hip_roll: -0.0089, l_hip_pitch: 0.5885, l_knee: 0.6705, l_ankle_pitch: 0.1566, l_ankle_roll: 0.0306, r_hip_yaw: 0.0543, r_hip_roll: 0.0874, r_hip_pitch: 0.2914, r_knee: 0.6628, r_ankle_pitch: 0.4464,
    r_ankle_roll: -0.0659}
- beat: 13.75
  pose: {head_pan: -0.0609, head_tilt: -0.2198, l_shoulder_pitch: 0.8756, l_shoulder_roll: 0.4777, l_elbow: 0.8956, r_shoulder_pitch: 1.4775, r_shoulder_roll: -0.2018, r_elbow: 1.8942, l_hip_yaw: 0.0591,
    l_hip_roll: -0.0348, l_hip_pitch: 0.5637, l_knee: 0.6602, l_ankle_pitch: 0.1603, l_ankle_roll: 0.0386, r_hip_yaw: 0.0652, r_hip_roll: 0.0615, r_hip_pitch: 0.2858, r_knee: 0.6816, r_ankle_pitch: 0.4597,
    r_ankle_roll: -0.058}
- beat: 13.875
  pose: {head_pan: -0.0579, head_tilt: -0.2276, l_shoulder_pitch: 0.903, l_shoulder_roll: 0.515, l_elbow: 0.9106, r_shoulder_pitch: 1.5116, r_shoulder_roll: -0.2062, r_elbow: 1.912, l_hip_yaw: 0.0644, l_hip_roll: -0.0513,
    l_hip_pitch: 0.5492, l_knee: 0.6532, l_ankle_pitch: 0.1617, l_ankle_roll: 0.0437, r_hip_yaw: 0.07, r_hip_roll: 0.045, r_hip_pitch: 0.283, r_knee: 0.6939, r_ankle_pitch: 0.4686, r_ankle_roll: -0.0527}
- beat: 14
  pose: {head_pan: -0.0562, head_tilt: -0.2315, l_shoulder_pitch: 0.9174, l_shoulder_roll: 0.5349, l_elbow: 0.9192, r_shoulder_pitch: 1.5282, r_shoulder_roll: -0.21, r_elbow: 1.9218, l_hip_yaw: 0.0665,
    l_hip_roll: -0.0605, l_hip_pitch: 0.5417, l_knee: 0.6491, l_ankle_pitch: 0.1621, l_ankle_roll: 0.0467, r_hip_yaw: 0.0718, r_hip_roll: 0.0358, r_hip_pitch: 0.2818, r_knee: 0.7008, r_ankle_pitch: 0.4736,
    r_ankle_roll: -0.0498}
- beat: 14.125
  pose: {head_pan: -0.0547, head_tilt: -0.2346, l_shoulder_pitch: 0.9306, l_shoulder_roll: 0.5523, l_elbow: 0.9271, r_shoulder_pitch: 1.5419, r_shoulder_roll: -0.2148, r_elbow: 1.9312, l_hip_yaw: 0.0674,
    l_hip_roll: -0.0687, l_hip_pitch: 0.5355, l_knee: 0.6452, l_ankle_pitch: 0.1619, l_ankle_roll: 0.0493, r_hip_yaw: 0.0724, r_hip_roll: 0.0275, r_hip_pitch: 0.2811, r_knee: 0.7072, r_ankle_pitch: 0.4783,
    r_ankle_roll: -0.0471}
- beat: 14.25
  pose: {head_pan: -0.0522, head_tilt: -0.2387, l_shoulder_pitch: 0.9509, l_shoulder_roll: 0.5772, l_elbow: 0.9393, r_shoulder_pitch: 1.5609, r_shoulder_roll: -0.2242, r_elbow: 1.946, l_hip_yaw: 0.0666,
    l_hip_roll: -0.081, l_hip_pitch: 0.5275, l_knee: 0.6389, l_ankle_pitch: 0.1608, l_ankle_roll: 0.0533, r_hip_yaw: 0.0713, r_hip_roll: 0.0152, r_hip_pitch: 0.2807, r_knee: 0.7168, r_ankle_pitch: 0.4853,
    r_ankle_roll: -0.0431}
- beat: 14.375
  pose: {head_pan: -0.0483, head_tilt: -0.2413, l_shoulder_pitch: 0.9769, l_shoulder_roll: 0.6051, l_elbow: 0.9554, r_shoulder_pitch: 1.5837, r_shoulder_roll: -0.2386, r_elbow: 1.9628, l_hip_yaw: 0.0602,
    l_hip_roll: -0.0958, l_hip_pitch: 0.5214, l_knee: 0.6296, l_ankle_pitch: 0.1566, l_ankle_roll: 0.058, r_hip_yaw: 0.0649, r_hip_roll: 0.0005, r_hip_pitch: 0.2832, r_knee: 0.7288, r_ankle_pitch: 0.4938,
    r_ankle_roll: -0.0383}
- beat: 14.5
  pose: {head_pan: -0.0449, head_tilt: -0.2395, l_shoulder_pitch: 1.0011, l_shoulder_roll: 0.6254, l_elbow: 0.9705, r_shoulder_pitch: 1.6045, r_shoulder_roll: -0.2496, r_elbow: 1.973, l_hip_yaw: 0.0489,
    l_hip_roll: -0.1056, l_hip_pitch: 0.5242, l_knee: 0.6196, l_ankle_pitch: 0.1482, l_ankle_roll: 0.0611, r_hip_yaw: 0.054, r_hip_roll: -0.0093, r_hip_pitch: 0.2916, r_knee: 0.7377, r_ankle_pitch: 0.4985,
    r_ankle_roll: -0.0353}
- beat: 14.625
  pose: {head_pan: -0.0449, head_tilt: -0.2371, l_shoulder_pitch: 1.0171, l_shoulder_roll: 0.6311, l_elbow: 0.9746, r_shoulder_pitch: 1.6128, r_shoulder_roll: -0.2565, r_elbow: 1.9792, l_hip_yaw: 0.0369,
    l_hip_roll: -0.1053, l_hip_pitch: 0.533, l_knee: 0.6143, l_ankle_pitch: 0.1406, l_ankle_roll: 0.0609, r_hip_yaw: 0.0427, r_hip_roll: -0.0089, r_hip_pitch: 0.2997, r_knee: 0.7388, r_ankle_pitch: 0.498,
    r_ankle_roll: -0.0357}
- beat: 14.75
  pose: {head_pan: -0.0461, head_tilt: -0.2356, l_shoulder_pitch: 1.0222, l_shoulder_roll: 0.6311, l_elbow: 0.9755, r_shoulder_pitch: 1.6145, r_shoulder_roll: -0.2596, r_elbow: 1.9842, l_hip_yaw: 0.028,
    l_hip_roll: -0.0999, l_hip_pitch: 0.5412, l_knee: 0.6137, l_ankle_pitch: 0.1364, l_ankle_roll: 0.059, r_hip_yaw: 0.0341, r_hip_roll: -0.0033, r_hip_pitch: 0.3035, r_knee: 0.7354, r_ankle_pitch: 0.4955,
    r_ankle_roll: -0.0379}
- beat: 14.875
  pose: {head_pan: -0.0467, head_tilt: -0.2345, l_shoulder_pitch: 1.0235, l_shoulder_roll: 0.6308, l_elbow: 0.9774, r_shoulder_pitch: 1.6151, r_shoulder_roll: -0.26, r_elbow: 1.9872, l_hip_yaw: 0.0225,
    l_hip_roll: -0.095, l_hip_pitch: 0.5464, l_knee: 0.6144, l_ankle_pitch: 0.1345, l_ankle_roll: 0.0572, r_hip_yaw: 0.0289, r_hip_roll: 0.0017, r_hip_pitch: 0.3048, r_knee: 0.7321, r_ankle_pitch: 0.4935,
    r_ankle_roll: -0.0397}
- beat: 15
  pose: {head_pan: -0.047, head_tilt: -0.2339, l_shoulder_pitch: 1.0241, l_shoulder_roll: 0.6304, l_elbow: 0.9786, r_shoulder_pitch: 1.615, r_shoulder_roll: -0.2596, r_elbow: 1.9887, l_hip_yaw: 0.0191,
    l_hip_roll: -0.0917, l_hip_pitch: 0.5493, l_knee: 0.6153, l_ankle_pitch: 0.1337, l_ankle_roll: 0.056, r_hip_yaw: 0.0257, r_hip_roll: 0.0051, r_hip_pitch: 0.3049, r_knee: 0.7298, r_ankle_pitch: 0.4923,
    r_ankle_roll: -0.041}
- beat: 15.125
  pose: {head_pan: -0.0472, head_tilt: -0.2333, l_shoulder_pitch: 1.0247, l_shoulder_roll: 0.6298, l_elbow: 0.9795, r_shoulder_pitch: 1.6146, r_shoulder_roll: -0.259, r_elbow: 1.99, l_hip_yaw: 0.0157, l_hip_roll: -0.0884,
    l_hip_pitch: 0.552, l_knee: 0.6163, l_ankle_pitch: 0.133, l_ankle_roll: 0.0548, r_hip_yaw: 0.0223, r_hip_roll: 0.0085, r_hip_pitch: 0.3047, r_knee: 0.7275, r_ankle_pitch: 0.4912, r_ankle_roll: -0.0423}
- beat: 15.25
  pose: {head_pan: -0.0472, head_tilt: -0.2327, l_shoulder_pitch: 1.0255, l_shoulder_roll: 0.6278, l_elbow: 0.9805, r_shoulder_pitch: 1.6131, r_shoulder_roll: -0.2574, r_elbow: 1.9919, l_hip_yaw: 0.0092,
    l_hip_roll: -0.0832, l_hip_pitch: 0.556, l_knee: 0.6181, l_ankle_pitch: 0.1321, l_ankle_roll: 0.0529, r_hip_yaw: 0.016, r_hip_roll: 0.0138, r_hip_pitch: 0.3036, r_knee: 0.7239, r_ankle_pitch: 0.4899,
    r_ankle_roll: -0.0443}
- beat: 15.375
  pose: {head_pan: -0.0467, head_tilt: -0.2324, l_shoulder_pitch: 1.0232, l_shoulder_roll: 0.6209, l_elbow: 0.9836, r_shoulder_pitch: 1.6091, r_shoulder_roll: -0.2551, r_elbow: 1.9946, l_hip_yaw: -0.0022,
    l_hip_roll: -0.0777, l_hip_pitch: 0.5609, l_knee: 0.6193, l_ankle_pitch: 0.1298, l_ankle_roll: 0.051, r_hip_yaw: 0.0047, r_hip_roll: 0.0194, r_hip_pitch: 0.3022, r_knee: 0.7207, r_ankle_pitch: 0.4896,
    r_ankle_roll: -0.0464}
- beat: 15.5
  pose: {head_pan: -0.0466, head_tilt: -0.2331, l_shoulder_pitch: 1.0148, l_shoulder_roll: 0.6108, l_elbow: 0.9897, r_shoulder_pitch: 1.6041, r_shoulder_roll: -0.257, r_elbow: 1.9977, l_hip_yaw: -0.0169,
    l_hip_roll: -0.0756, l_hip_pitch: 0.5654, l_knee: 0.6178, l_ankle_pitch: 0.1256, l_ankle_roll: 0.0501, r_hip_yaw: -0.0098, r_hip_roll: 0.0215, r_hip_pitch: 0.3022, r_knee: 0.7205, r_ankle_pitch: 0.4913,
    r_ankle_roll: -0.0472}
- beat: 15.625
  pose: {head_pan: -0.0472, head_tilt: -0.2334, l_shoulder_pitch: 1.0154, l_shoulder_roll: 0.6058, l_elbow: 0.9885, r_shoulder_pitch: 1.5999, r_shoulder_roll: -0.2609, r_elbow: 1.9952, l_hip_yaw: -0.0302,
    l_hip_roll: -0.0728, l_hip_pitch: 0.5694, l_knee: 0.617, l_ankle_pitch: 0.1222, l_ankle_roll: 0.0491, r_hip_yaw: -0.023, r_hip_roll: 0.0242, r_hip_pitch: 0.3016, r_knee: 0.7199, r_ankle_pitch: 0.4927,
    r_ankle_roll: -0.0482}
- beat: 15.75
  pose: {head_pan: -0.0473, head_tilt: -0.2341, l_shoulder_pitch: 1.0184, l_shoulder_roll: 0.601, l_elbow: 0.9879, r_shoulder_pitch: 1.5971, r_shoulder_roll: -0.2623, r_elbow: 1.9915, l_hip_yaw: -0.041,
    l_hip_roll: -0.0711, l_hip_pitch: 0.5721, l_knee: 0.6163, l_ankle_pitch: 0.1195, l_ankle_roll: 0.0483, r_hip_yaw: -0.0337, r_hip_roll: 0.0259, r_hip_pitch: 0.3007, r_knee: 0.7198, r_ankle_pitch: 0.4942,
    r_ankle_roll: -0.0489}
- beat: 15.875
  pose: {head_pan: -0.0473, head_tilt: -0.2349, l_shoulder_pitch: 1.0194, l_shoulder_roll: 0.5974, l_elbow: 0.9879, r_shoulder_pitch: 1.5962, r_shoulder_roll: -0.2623, r_elbow: 1.9903, l_hip_yaw: -0.0476,
    l_hip_roll: -0.0705, l_hip_pitch: 0.5733, l_knee: 0.6158, l_ankle_pitch: 0.1179, l_ankle_roll: 0.048, r_hip_yaw: -0.0403, r_hip_roll: 0.0264, r_hip_pitch: 0.2999, r_knee: 0.7201, r_ankle_pitch: 0.4955,
    r_ankle_roll: -0.0491}
- beat: 16
  pose: {head_pan: -0.0472, head_tilt: -0.2353, l_shoulder_pitch: 1.0199, l_shoulder_roll: 0.5955, l_elbow: 0.9877, r_shoulder_pitch: 1.5961, r_shoulder_roll: -0.262, r_elbow: 1.9901, l_hip_yaw: -0.051,
    l_hip_roll: -0.0702, l_hip_pitch: 0.5738, l_knee: 0.6156, l_ankle_pitch: 0.1173, l_ankle_roll: 0.0479, r_hip_yaw: -0.0436, r_hip_roll: 0.0266, r_hip_pitch: 0.2994, r_knee: 0.7202, r_ankle_pitch: 0.4962,
    r_ankle_roll: -0.0492}
