# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_113_116
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 113-116, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0959, head_tilt: -0.183, l_shoulder_pitch: 0.7878, l_shoulder_roll: 0.1013, l_elbow: 1.6264, r_shoulder_pitch: 1.4557, r_shoulder_roll: 0.1374, r_elbow: 1.0231, l_hip_yaw: 0.4917,
    l_hip_roll: 0.0307, l_hip_pitch: 0.6294, l_knee: 0.717, l_ankle_pitch: 0.1755, l_ankle_roll: 0.0146, r_hip_yaw: 0.4964, r_hip_roll: 0.0842, r_hip_pitch: 0.3022, r_knee: 0.6164, r_ankle_pitch: 0.4024,
    r_ankle_roll: -0.0391}
- beat: 0.125
  pose: {head_pan: -0.0986, head_tilt: -0.1846, l_shoulder_pitch: 0.7811, l_shoulder_roll: 0.1114, l_elbow: 1.6426, r_shoulder_pitch: 1.4541, r_shoulder_roll: 0.1515, r_elbow: 1.024, l_hip_yaw: 0.4969,
    l_hip_roll: 0.0355, l_hip_pitch: 0.6435, l_knee: 0.7179, l_ankle_pitch: 0.1717, l_ankle_roll: 0.0123, r_hip_yaw: 0.5021, r_hip_roll: 0.088, r_hip_pitch: 0.3138, r_knee: 0.6098, r_ankle_pitch: 0.3935,
    r_ankle_roll: -0.0404}
- beat: 0.25
  pose: {head_pan: -0.1005, head_tilt: -0.1865, l_shoulder_pitch: 0.7732, l_shoulder_roll: 0.1192, l_elbow: 1.6534, r_shoulder_pitch: 1.4503, r_shoulder_roll: 0.162, r_elbow: 1.0232, l_hip_yaw: 0.5016,
    l_hip_roll: 0.0359, l_hip_pitch: 0.6509, l_knee: 0.7168, l_ankle_pitch: 0.1688, l_ankle_roll: 0.0117, r_hip_yaw: 0.5069, r_hip_roll: 0.0875, r_hip_pitch: 0.3217, r_knee: 0.607, r_ankle_pitch: 0.3885,
    r_ankle_roll: -0.0401}
- beat: 0.375
  pose: {head_pan: -0.1014, head_tilt: -0.187, l_shoulder_pitch: 0.7641, l_shoulder_roll: 0.1234, l_elbow: 1.6582, r_shoulder_pitch: 1.4469, r_shoulder_roll: 0.1677, r_elbow: 1.02, l_hip_yaw: 0.5052, l_hip_roll: 0.033,
    l_hip_pitch: 0.6513, l_knee: 0.7145, l_ankle_pitch: 0.1676, l_ankle_roll: 0.0125, r_hip_yaw: 0.5106, r_hip_roll: 0.0839, r_hip_pitch: 0.3248, r_knee: 0.6077, r_ankle_pitch: 0.3877, r_ankle_roll: -0.0388}
- beat: 0.5
  pose: {head_pan: -0.102, head_tilt: -0.1854, l_shoulder_pitch: 0.759, l_shoulder_roll: 0.1242, l_elbow: 1.6585, r_shoulder_pitch: 1.4451, r_shoulder_roll: 0.1691, r_elbow: 1.0173, l_hip_yaw: 0.5077, l_hip_roll: 0.0282,
    l_hip_pitch: 0.6478, l_knee: 0.7117, l_ankle_pitch: 0.1673, l_ankle_roll: 0.014, r_hip_yaw: 0.513, r_hip_roll: 0.0788, r_hip_pitch: 0.3251, r_knee: 0.6105, r_ankle_pitch: 0.3891, r_ankle_roll: -0.0369}
- beat: 0.625
  pose: {head_pan: -0.1021, head_tilt: -0.1836, l_shoulder_pitch: 0.7596, l_shoulder_roll: 0.1225, l_elbow: 1.6554, r_shoulder_pitch: 1.4436, r_shoulder_roll: 0.1681, r_elbow: 1.0161, l_hip_yaw: 0.5095,
    l_hip_roll: 0.0228, l_hip_pitch: 0.6428, l_knee: 0.7086, l_ankle_pitch: 0.1674, l_ankle_roll: 0.0159, r_hip_yaw: 0.5146, r_hip_roll: 0.0732, r_hip_pitch: 0.3243, r_knee: 0.6141, r_ankle_pitch: 0.3916,
    r_ankle_roll: -0.0348}
- beat: 0.75
  pose: {head_pan: -0.1014, head_tilt: -0.1829, l_shoulder_pitch: 0.7612, l_shoulder_roll: 0.1201, l_elbow: 1.6515, r_shoulder_pitch: 1.4416, r_shoulder_roll: 0.1664, r_elbow: 1.0156, l_hip_yaw: 0.5113,
    l_hip_roll: 0.0178, l_hip_pitch: 0.6373, l_knee: 0.706, l_ankle_pitch: 0.1678, l_ankle_roll: 0.0177, r_hip_yaw: 0.5163, r_hip_roll: 0.068, r_hip_pitch: 0.3227, r_knee: 0.6177, r_ankle_pitch: 0.3943,
    r_ankle_roll: -0.0328}
- beat: 0.875
  pose: {head_pan: -0.1004, head_tilt: -0.1828, l_shoulder_pitch: 0.76, l_shoulder_roll: 0.1169, l_elbow: 1.6484, r_shoulder_pitch: 1.4393, r_shoulder_roll: 0.1637, r_elbow: 1.0161, l_hip_yaw: 0.5135, l_hip_roll: 0.0144,
    l_hip_pitch: 0.6319, l_knee: 0.7047, l_ankle_pitch: 0.1692, l_ankle_roll: 0.0189, r_hip_yaw: 0.5183, r_hip_roll: 0.0643, r_hip_pitch: 0.3203, r_knee: 0.6205, r_ankle_pitch: 0.3969, r_ankle_roll: -0.0312}
- beat: 1
  pose: {head_pan: -0.0997, head_tilt: -0.1822, l_shoulder_pitch: 0.7572, l_shoulder_roll: 0.1134, l_elbow: 1.6456, r_shoulder_pitch: 1.437, r_shoulder_roll: 0.16, r_elbow: 1.017, l_hip_yaw: 0.5159, l_hip_roll: 0.0139,
    l_hip_pitch: 0.6279, l_knee: 0.7054, l_ankle_pitch: 0.1714, l_ankle_roll: 0.0191, r_hip_yaw: 0.5206, r_hip_roll: 0.0634, r_hip_pitch: 0.3174, r_knee: 0.6218, r_ankle_pitch: 0.3985, r_ankle_roll: -0.0306}
- beat: 1.125
  pose: {head_pan: -0.0995, head_tilt: -0.1809, l_shoulder_pitch: 0.7563, l_shoulder_roll: 0.1104, l_elbow: 1.641, r_shoulder_pitch: 1.4357, r_shoulder_roll: 0.1555, r_elbow: 1.0164, l_hip_yaw: 0.5175,
    l_hip_roll: 0.0182, l_hip_pitch: 0.6272, l_knee: 0.709, l_ankle_pitch: 0.1741, l_ankle_roll: 0.0176, r_hip_yaw: 0.5221, r_hip_roll: 0.0674, r_hip_pitch: 0.3143, r_knee: 0.6201, r_ankle_pitch: 0.3983,
    r_ankle_roll: -0.0317}
- beat: 1.25
  pose: {head_pan: -0.0994, head_tilt: -0.1794, l_shoulder_pitch: 0.7594, l_shoulder_roll: 0.1076, l_elbow: 1.6335, r_shoulder_pitch: 1.4348, r_shoulder_roll: 0.1501, r_elbow: 1.0141, l_hip_yaw: 0.5168,
    l_hip_roll: 0.0264, l_hip_pitch: 0.6298, l_knee: 0.7148, l_ankle_pitch: 0.1768, l_ankle_roll: 0.0149, r_hip_yaw: 0.5214, r_hip_roll: 0.0755, r_hip_pitch: 0.3115, r_knee: 0.616, r_ankle_pitch: 0.3966,
    r_ankle_roll: -0.0344}
- beat: 1.375
  pose: {head_pan: -0.0984, head_tilt: -0.1783, l_shoulder_pitch: 0.7646, l_shoulder_roll: 0.1048, l_elbow: 1.6242, r_shoulder_pitch: 1.431, r_shoulder_roll: 0.1448, r_elbow: 1.0116, l_hip_yaw: 0.5126,
    l_hip_roll: 0.0365, l_hip_pitch: 0.6357, l_knee: 0.7214, l_ankle_pitch: 0.1784, l_ankle_roll: 0.0117, r_hip_yaw: 0.5172, r_hip_roll: 0.0863, r_hip_pitch: 0.3096, r_knee: 0.6106, r_ankle_pitch: 0.394,
    r_ankle_roll: -0.0383}
- beat: 1.5
  pose: {head_pan: -0.097, head_tilt: -0.1783, l_shoulder_pitch: 0.7658, l_shoulder_roll: 0.1041, l_elbow: 1.6188, r_shoulder_pitch: 1.423, r_shoulder_roll: 0.1422, r_elbow: 1.0106, l_hip_yaw: 0.5071, l_hip_roll: 0.0449,
    l_hip_pitch: 0.643, l_knee: 0.7262, l_ankle_pitch: 0.1783, l_ankle_roll: 0.009, r_hip_yaw: 0.512, r_hip_roll: 0.0954, r_hip_pitch: 0.3098, r_knee: 0.6055, r_ankle_pitch: 0.3911, r_ankle_roll: -0.0418}
- beat: 1.625
  pose: {head_pan: -0.0959, head_tilt: -0.1795, l_shoulder_pitch: 0.7595, l_shoulder_roll: 0.1064, l_elbow: 1.6207, r_shoulder_pitch: 1.4146, r_shoulder_roll: 0.1431, r_elbow: 1.0112, l_hip_yaw: 0.5026,
    l_hip_roll: 0.0482, l_hip_pitch: 0.6497, l_knee: 0.7273, l_ankle_pitch: 0.1762, l_ankle_roll: 0.0079, r_hip_yaw: 0.5077, r_hip_roll: 0.0994, r_hip_pitch: 0.3128, r_knee: 0.6025, r_ankle_pitch: 0.3886,
    r_ankle_roll: -0.0435}
- beat: 1.75
  pose: {head_pan: -0.0957, head_tilt: -0.1817, l_shoulder_pitch: 0.7508, l_shoulder_roll: 0.1088, l_elbow: 1.625, r_shoulder_pitch: 1.4093, r_shoulder_roll: 0.1439, r_elbow: 1.0116, l_hip_yaw: 0.4982,
    l_hip_roll: 0.0476, l_hip_pitch: 0.6542, l_knee: 0.7258, l_ankle_pitch: 0.1731, l_ankle_roll: 0.0082, r_hip_yaw: 0.5035, r_hip_roll: 0.0996, r_hip_pitch: 0.3162, r_knee: 0.6015, r_ankle_pitch: 0.3873,
    r_ankle_roll: -0.044}
- beat: 1.875
  pose: {head_pan: -0.0956, head_tilt: -0.1839, l_shoulder_pitch: 0.7437, l_shoulder_roll: 0.1076, l_elbow: 1.6279, r_shoulder_pitch: 1.4087, r_shoulder_roll: 0.1419, r_elbow: 1.0103, l_hip_yaw: 0.4911,
    l_hip_roll: 0.0446, l_hip_pitch: 0.654, l_knee: 0.7231, l_ankle_pitch: 0.1708, l_ankle_roll: 0.0096, r_hip_yaw: 0.4965, r_hip_roll: 0.0978, r_hip_pitch: 0.3161, r_knee: 0.6033, r_ankle_pitch: 0.3892,
    r_ankle_roll: -0.0439}
- beat: 2
  pose: {head_pan: -0.0953, head_tilt: -0.185, l_shoulder_pitch: 0.7387, l_shoulder_roll: 0.1019, l_elbow: 1.63, r_shoulder_pitch: 1.4113, r_shoulder_roll: 0.1382, r_elbow: 1.0101, l_hip_yaw: 0.4798, l_hip_roll: 0.0392,
    l_hip_pitch: 0.6474, l_knee: 0.7198, l_ankle_pitch: 0.1699, l_ankle_roll: 0.012, r_hip_yaw: 0.4851, r_hip_roll: 0.0944, r_hip_pitch: 0.3104, r_knee: 0.6082, r_ankle_pitch: 0.3956, r_ankle_roll: -0.0435}
- beat: 2.125
  pose: {head_pan: -0.0953, head_tilt: -0.1853, l_shoulder_pitch: 0.7347, l_shoulder_roll: 0.0961, l_elbow: 1.6329, r_shoulder_pitch: 1.4132, r_shoulder_roll: 0.1351, r_elbow: 1.0137, l_hip_yaw: 0.4637,
    l_hip_roll: 0.0323, l_hip_pitch: 0.6351, l_knee: 0.7164, l_ankle_pitch: 0.1703, l_ankle_roll: 0.015, r_hip_yaw: 0.4689, r_hip_roll: 0.0903, r_hip_pitch: 0.2991, r_knee: 0.6159, r_ankle_pitch: 0.4062,
    r_ankle_roll: -0.0432}
- beat: 2.25
  pose: {head_pan: -0.0962, head_tilt: -0.1856, l_shoulder_pitch: 0.7329, l_shoulder_roll: 0.0944, l_elbow: 1.6347, r_shoulder_pitch: 1.4126, r_shoulder_roll: 0.1335, r_elbow: 1.018, l_hip_yaw: 0.4432,
    l_hip_roll: 0.0255, l_hip_pitch: 0.6206, l_knee: 0.7136, l_ankle_pitch: 0.1714, l_ankle_roll: 0.018, r_hip_yaw: 0.448, r_hip_roll: 0.0869, r_hip_pitch: 0.2841, r_knee: 0.6246, r_ankle_pitch: 0.4192,
    r_ankle_roll: -0.0436}
- beat: 2.375
  pose: {head_pan: -0.0977, head_tilt: -0.1855, l_shoulder_pitch: 0.7349, l_shoulder_roll: 0.0955, l_elbow: 1.6333, r_shoulder_pitch: 1.4113, r_shoulder_roll: 0.1321, r_elbow: 1.02, l_hip_yaw: 0.4182, l_hip_roll: 0.0197,
    l_hip_pitch: 0.6075, l_knee: 0.7116, l_ankle_pitch: 0.1719, l_ankle_roll: 0.0207, r_hip_yaw: 0.4226, r_hip_roll: 0.085, r_hip_pitch: 0.2682, r_knee: 0.6326, r_ankle_pitch: 0.4325, r_ankle_roll: -0.0447}
- beat: 2.5
  pose: {head_pan: -0.0989, head_tilt: -0.1841, l_shoulder_pitch: 0.7394, l_shoulder_roll: 0.0952, l_elbow: 1.6294, r_shoulder_pitch: 1.4111, r_shoulder_roll: 0.1292, r_elbow: 1.0198, l_hip_yaw: 0.3882,
    l_hip_roll: 0.0147, l_hip_pitch: 0.5983, l_knee: 0.7098, l_ankle_pitch: 0.1706, l_ankle_roll: 0.0232, r_hip_yaw: 0.3923, r_hip_roll: 0.0845, r_hip_pitch: 0.2534, r_knee: 0.6393, r_ankle_pitch: 0.445,
    r_ankle_roll: -0.0466}
- beat: 2.625
  pose: {head_pan: -0.0991, head_tilt: -0.1823, l_shoulder_pitch: 0.7428, l_shoulder_roll: 0.0927, l_elbow: 1.6257, r_shoulder_pitch: 1.4115, r_shoulder_roll: 0.1264, r_elbow: 1.0184, l_hip_yaw: 0.3537,
    l_hip_roll: 0.0105, l_hip_pitch: 0.5938, l_knee: 0.7075, l_ankle_pitch: 0.1667, l_ankle_roll: 0.0255, r_hip_yaw: 0.3577, r_hip_roll: 0.0849, r_hip_pitch: 0.2413, r_knee: 0.6443, r_ankle_pitch: 0.4562,
    r_ankle_roll: -0.049}
- beat: 2.75
  pose: {head_pan: -0.0987, head_tilt: -0.1812, l_shoulder_pitch: 0.7417, l_shoulder_roll: 0.0916, l_elbow: 1.6253, r_shoulder_pitch: 1.4104, r_shoulder_roll: 0.1275, r_elbow: 1.0153, l_hip_yaw: 0.3158,
    l_hip_roll: 0.0082, l_hip_pitch: 0.5953, l_knee: 0.7048, l_ankle_pitch: 0.16, l_ankle_roll: 0.0269, r_hip_yaw: 0.3198, r_hip_roll: 0.0871, r_hip_pitch: 0.2327, r_knee: 0.6472, r_ankle_pitch: 0.4652,
    r_ankle_roll: -0.0521}
- beat: 2.875
  pose: {head_pan: -0.098, head_tilt: -0.1816, l_shoulder_pitch: 0.7354, l_shoulder_roll: 0.094, l_elbow: 1.628, r_shoulder_pitch: 1.4068, r_shoulder_roll: 0.1328, r_elbow: 1.0105, l_hip_yaw: 0.2753, l_hip_roll: 0.0091,
    l_hip_pitch: 0.6015, l_knee: 0.7027, l_ankle_pitch: 0.1518, l_ankle_roll: 0.0269, r_hip_yaw: 0.2795, r_hip_roll: 0.0923, r_hip_pitch: 0.2264, r_knee: 0.6477, r_ankle_pitch: 0.4722, r_ankle_roll: -0.0564}
- beat: 3
  pose: {head_pan: -0.0976, head_tilt: -0.183, l_shoulder_pitch: 0.7254, l_shoulder_roll: 0.0987, l_elbow: 1.633, r_shoulder_pitch: 1.3999, r_shoulder_roll: 0.1385, r_elbow: 1.0072, l_hip_yaw: 0.2307, l_hip_roll: 0.015,
    l_hip_pitch: 0.6129, l_knee: 0.7024, l_ankle_pitch: 0.1424, l_ankle_roll: 0.0248, r_hip_yaw: 0.2353, r_hip_roll: 0.1021, r_hip_pitch: 0.2209, r_knee: 0.6451, r_ankle_pitch: 0.4774, r_ankle_roll: -0.0623}
- beat: 3.125
  pose: {head_pan: -0.0975, head_tilt: -0.1842, l_shoulder_pitch: 0.7156, l_shoulder_roll: 0.1046, l_elbow: 1.639, r_shoulder_pitch: 1.3902, r_shoulder_roll: 0.1427, r_elbow: 1.0074, l_hip_yaw: 0.1821,
    l_hip_roll: 0.0263, l_hip_pitch: 0.6286, l_knee: 0.7043, l_ankle_pitch: 0.1325, l_ankle_roll: 0.0207, r_hip_yaw: 0.1872, r_hip_roll: 0.1168, r_hip_pitch: 0.2154, r_knee: 0.6394, r_ankle_pitch: 0.4812,
    r_ankle_roll: -0.0699}
- beat: 3.25
  pose: {head_pan: -0.0973, head_tilt: -0.1845, l_shoulder_pitch: 0.7077, l_shoulder_roll: 0.111, l_elbow: 1.6452, r_shoulder_pitch: 1.3778, r_shoulder_roll: 0.1465, r_elbow: 1.0092, l_hip_yaw: 0.1289,
    l_hip_roll: 0.0441, l_hip_pitch: 0.6484, l_knee: 0.7091, l_ankle_pitch: 0.1224, l_ankle_roll: 0.0139, r_hip_yaw: 0.1347, r_hip_roll: 0.1371, r_hip_pitch: 0.209, r_knee: 0.6306, r_ankle_pitch: 0.4838,
    r_ankle_roll: -0.0792}
- beat: 3.375
  pose: {head_pan: -0.0966, head_tilt: -0.1837, l_shoulder_pitch: 0.7006, l_shoulder_roll: 0.1161, l_elbow: 1.6522, r_shoulder_pitch: 1.3662, r_shoulder_roll: 0.1511, r_elbow: 1.01, l_hip_yaw: 0.0736, l_hip_roll: 0.0649,
    l_hip_pitch: 0.6695, l_knee: 0.7147, l_ankle_pitch: 0.1121, l_ankle_roll: 0.0057, r_hip_yaw: 0.08, r_hip_roll: 0.1594, r_hip_pitch: 0.2021, r_knee: 0.621, r_ankle_pitch: 0.4865, r_ankle_roll: -0.089}
- beat: 3.5
  pose: {head_pan: -0.0952, head_tilt: -0.1803, l_shoulder_pitch: 0.6939, l_shoulder_roll: 0.1174, l_elbow: 1.6632, r_shoulder_pitch: 1.3615, r_shoulder_roll: 0.1574, r_elbow: 1.0116, l_hip_yaw: 0.0191,
    l_hip_roll: 0.0846, l_hip_pitch: 0.6901, l_knee: 0.7171, l_ankle_pitch: 0.1001, l_ankle_roll: -0.0025, r_hip_yaw: 0.0262, r_hip_roll: 0.1795, r_hip_pitch: 0.1974, r_knee: 0.6133, r_ankle_pitch: 0.4899,
    r_ankle_roll: -0.0976}
- beat: 3.625
  pose: {head_pan: -0.0936, head_tilt: -0.1755, l_shoulder_pitch: 0.6883, l_shoulder_roll: 0.1164, l_elbow: 1.6778, r_shoulder_pitch: 1.3635, r_shoulder_roll: 0.1658, r_elbow: 1.015, l_hip_yaw: -0.032,
    l_hip_roll: 0.1012, l_hip_pitch: 0.7085, l_knee: 0.7154, l_ankle_pitch: 0.0868, l_ankle_roll: -0.0098, r_hip_yaw: -0.0243, r_hip_roll: 0.1956, r_hip_pitch: 0.1952, r_knee: 0.6082, r_ankle_pitch: 0.4939,
    r_ankle_roll: -0.1044}
- beat: 3.75
  pose: {head_pan: -0.0921, head_tilt: -0.172, l_shoulder_pitch: 0.6859, l_shoulder_roll: 0.117, l_elbow: 1.693, r_shoulder_pitch: 1.3691, r_shoulder_roll: 0.1769, r_elbow: 1.0186, l_hip_yaw: -0.0771, l_hip_roll: 0.1151,
    l_hip_pitch: 0.7227, l_knee: 0.7129, l_ankle_pitch: 0.0751, l_ankle_roll: -0.0164, r_hip_yaw: -0.069, r_hip_roll: 0.2082, r_hip_pitch: 0.1924, r_knee: 0.605, r_ankle_pitch: 0.4988, r_ankle_roll: -0.1098}
- beat: 3.875
  pose: {head_pan: -0.0913, head_tilt: -0.1722, l_shoulder_pitch: 0.6864, l_shoulder_roll: 0.1203, l_elbow: 1.7049, r_shoulder_pitch: 1.3745, r_shoulder_roll: 0.1879, r_elbow: 1.0215, l_hip_yaw: -0.1172,
    l_hip_roll: 0.1286, l_hip_pitch: 0.7325, l_knee: 0.7147, l_ankle_pitch: 0.0683, l_ankle_roll: -0.0229, r_hip_yaw: -0.1091, r_hip_roll: 0.2199, r_hip_pitch: 0.1847, r_knee: 0.6014, r_ankle_pitch: 0.5043,
    r_ankle_roll: -0.1145}
- beat: 4
  pose: {head_pan: -0.0911, head_tilt: -0.1757, l_shoulder_pitch: 0.689, l_shoulder_roll: 0.1233, l_elbow: 1.7113, r_shoulder_pitch: 1.3785, r_shoulder_roll: 0.193, r_elbow: 1.0251, l_hip_yaw: -0.1538,
    l_hip_roll: 0.1424, l_hip_pitch: 0.7375, l_knee: 0.7244, l_ankle_pitch: 0.0687, l_ankle_roll: -0.0295, r_hip_yaw: -0.1463, r_hip_roll: 0.2315, r_hip_pitch: 0.1684, r_knee: 0.5962, r_ankle_pitch: 0.5109,
    r_ankle_roll: -0.1189}
- beat: 4.125
  pose: {head_pan: -0.0906, head_tilt: -0.1799, l_shoulder_pitch: 0.6928, l_shoulder_roll: 0.1229, l_elbow: 1.7134, r_shoulder_pitch: 1.3815, r_shoulder_roll: 0.1906, r_elbow: 1.0308, l_hip_yaw: -0.1896,
    l_hip_roll: 0.1556, l_hip_pitch: 0.7386, l_knee: 0.7404, l_ankle_pitch: 0.0746, l_ankle_roll: -0.0359, r_hip_yaw: -0.1831, r_hip_roll: 0.2421, r_hip_pitch: 0.145, r_knee: 0.59, r_ankle_pitch: 0.519,
    r_ankle_roll: -0.1226}
- beat: 4.25
  pose: {head_pan: -0.0889, head_tilt: -0.1826, l_shoulder_pitch: 0.6972, l_shoulder_roll: 0.1186, l_elbow: 1.713, r_shoulder_pitch: 1.383, r_shoulder_roll: 0.1837, r_elbow: 1.0383, l_hip_yaw: -0.2251,
    l_hip_roll: 0.1671, l_hip_pitch: 0.7372, l_knee: 0.7598, l_ankle_pitch: 0.0835, l_ankle_roll: -0.0416, r_hip_yaw: -0.2198, r_hip_roll: 0.2506, r_hip_pitch: 0.1176, r_knee: 0.584, r_ankle_pitch: 0.5283,
    r_ankle_roll: -0.1253}
- beat: 4.375
  pose: {head_pan: -0.0861, head_tilt: -0.1829, l_shoulder_pitch: 0.7003, l_shoulder_roll: 0.1127, l_elbow: 1.7129, r_shoulder_pitch: 1.3828, r_shoulder_roll: 0.1769, r_elbow: 1.0464, l_hip_yaw: -0.2601,
    l_hip_roll: 0.1765, l_hip_pitch: 0.7348, l_knee: 0.779, l_ankle_pitch: 0.0929, l_ankle_roll: -0.0467, r_hip_yaw: -0.2561, r_hip_roll: 0.2567, r_hip_pitch: 0.0901, r_knee: 0.5788, r_ankle_pitch: 0.5381,
    r_ankle_roll: -0.127}
- beat: 4.5
  pose: {head_pan: -0.0829, head_tilt: -0.1812, l_shoulder_pitch: 0.7002, l_shoulder_roll: 0.1077, l_elbow: 1.714, r_shoulder_pitch: 1.38, r_shoulder_roll: 0.1723, r_elbow: 1.0537, l_hip_yaw: -0.2946, l_hip_roll: 0.183,
    l_hip_pitch: 0.7322, l_knee: 0.7954, l_ankle_pitch: 0.1006, l_ankle_roll: -0.0508, r_hip_yaw: -0.2916, r_hip_roll: 0.2597, r_hip_pitch: 0.0649, r_knee: 0.575, r_ankle_pitch: 0.5481, r_ankle_roll: -0.1276}
- beat: 4.625
  pose: {head_pan: -0.0794, head_tilt: -0.1784, l_shoulder_pitch: 0.6951, l_shoulder_roll: 0.1052, l_elbow: 1.7167, r_shoulder_pitch: 1.3743, r_shoulder_roll: 0.1697, r_elbow: 1.0597, l_hip_yaw: -0.3284,
    l_hip_roll: 0.1854, l_hip_pitch: 0.7292, l_knee: 0.8069, l_ankle_pitch: 0.1056, l_ankle_roll: -0.0535, r_hip_yaw: -0.3262, r_hip_roll: 0.2586, r_hip_pitch: 0.0433, r_knee: 0.5731, r_ankle_pitch: 0.5582,
    r_ankle_roll: -0.1268}
- beat: 4.75
  pose: {head_pan: -0.0759, head_tilt: -0.1747, l_shoulder_pitch: 0.6837, l_shoulder_roll: 0.1042, l_elbow: 1.7226, r_shoulder_pitch: 1.3656, r_shoulder_roll: 0.1677, r_elbow: 1.0678, l_hip_yaw: -0.3601,
    l_hip_roll: 0.1823, l_hip_pitch: 0.7252, l_knee: 0.8123, l_ankle_pitch: 0.1074, l_ankle_roll: -0.0542, r_hip_yaw: -0.3586, r_hip_roll: 0.2521, r_hip_pitch: 0.0259, r_knee: 0.5736, r_ankle_pitch: 0.5683,
    r_ankle_roll: -0.124}
- beat: 4.875
  pose: {head_pan: -0.0729, head_tilt: -0.1704, l_shoulder_pitch: 0.664, l_shoulder_roll: 0.1041, l_elbow: 1.7366, r_shoulder_pitch: 1.3522, r_shoulder_roll: 0.1647, r_elbow: 1.0872, l_hip_yaw: -0.3864,
    l_hip_roll: 0.1729, l_hip_pitch: 0.72, l_knee: 0.8109, l_ankle_pitch: 0.1061, l_ankle_roll: -0.0521, r_hip_yaw: -0.3854, r_hip_roll: 0.24, r_hip_pitch: 0.0141, r_knee: 0.5766, r_ankle_pitch: 0.5779,
    r_ankle_roll: -0.1192}
- beat: 5
  pose: {head_pan: -0.0711, head_tilt: -0.1662, l_shoulder_pitch: 0.6356, l_shoulder_roll: 0.1053, l_elbow: 1.7636, r_shoulder_pitch: 1.3337, r_shoulder_roll: 0.1611, r_elbow: 1.1234, l_hip_yaw: -0.4032,
    l_hip_roll: 0.1598, l_hip_pitch: 0.7142, l_knee: 0.8054, l_ankle_pitch: 0.1035, l_ankle_roll: -0.048, r_hip_yaw: -0.4024, r_hip_roll: 0.2255, r_hip_pitch: 0.0078, r_knee: 0.5809, r_ankle_pitch: 0.5855,
    r_ankle_roll: -0.1137}
- beat: 5.125
  pose: {head_pan: -0.0709, head_tilt: -0.1617, l_shoulder_pitch: 0.5997, l_shoulder_roll: 0.1071, l_elbow: 1.8074, r_shoulder_pitch: 1.3142, r_shoulder_roll: 0.1576, r_elbow: 1.1776, l_hip_yaw: -0.4054,
    l_hip_roll: 0.1464, l_hip_pitch: 0.709, l_knee: 0.7978, l_ankle_pitch: 0.101, l_ankle_roll: -0.0427, r_hip_yaw: -0.4046, r_hip_roll: 0.2125, r_hip_pitch: 0.0082, r_knee: 0.5852, r_ankle_pitch: 0.5894,
    r_ankle_roll: -0.1088}
- beat: 5.25
  pose: {head_pan: -0.0722, head_tilt: -0.1568, l_shoulder_pitch: 0.5645, l_shoulder_roll: 0.107, l_elbow: 1.8607, r_shoulder_pitch: 1.2986, r_shoulder_roll: 0.1539, r_elbow: 1.2424, l_hip_yaw: -0.3942,
    l_hip_roll: 0.1362, l_hip_pitch: 0.7057, l_knee: 0.7905, l_ankle_pitch: 0.0995, l_ankle_roll: -0.0377, r_hip_yaw: -0.3932, r_hip_roll: 0.2043, r_hip_pitch: 0.0143, r_knee: 0.5884, r_ankle_pitch: 0.5889,
    r_ankle_roll: -0.1058}
- beat: 5.375
  pose: {head_pan: -0.075, head_tilt: -0.1528, l_shoulder_pitch: 0.5391, l_shoulder_roll: 0.1046, l_elbow: 1.9157, r_shoulder_pitch: 1.2888, r_shoulder_roll: 0.1497, r_elbow: 1.3108, l_hip_yaw: -0.3683,
    l_hip_roll: 0.1323, l_hip_pitch: 0.7054, l_knee: 0.7852, l_ankle_pitch: 0.0996, l_ankle_roll: -0.0341, r_hip_yaw: -0.3669, r_hip_roll: 0.2038, r_hip_pitch: 0.0263, r_knee: 0.5894, r_ankle_pitch: 0.5832,
    r_ankle_roll: -0.1056}
- beat: 5.5
  pose: {head_pan: -0.0786, head_tilt: -0.1509, l_shoulder_pitch: 0.526, l_shoulder_roll: 0.1022, l_elbow: 1.964, r_shoulder_pitch: 1.283, r_shoulder_roll: 0.1456, r_elbow: 1.3728, l_hip_yaw: -0.3327, l_hip_roll: 0.1328,
    l_hip_pitch: 0.7073, l_knee: 0.7817, l_ankle_pitch: 0.101, l_ankle_roll: -0.0318, r_hip_yaw: -0.3306, r_hip_roll: 0.2084, r_hip_pitch: 0.042, r_knee: 0.5888, r_ankle_pitch: 0.5737, r_ankle_roll: -0.1074}
- beat: 5.625
  pose: {head_pan: -0.0819, head_tilt: -0.1513, l_shoulder_pitch: 0.5273, l_shoulder_roll: 0.1006, l_elbow: 1.9978, r_shoulder_pitch: 1.2824, r_shoulder_roll: 0.1409, r_elbow: 1.4193, l_hip_yaw: -0.2887,
    l_hip_roll: 0.1351, l_hip_pitch: 0.7109, l_knee: 0.7773, l_ankle_pitch: 0.1018, l_ankle_roll: -0.0301, r_hip_yaw: -0.2857, r_hip_roll: 0.215, r_hip_pitch: 0.0627, r_knee: 0.5877, r_ankle_pitch: 0.561,
    r_ankle_roll: -0.1101}
- beat: 5.75
  pose: {head_pan: -0.0843, head_tilt: -0.1523, l_shoulder_pitch: 0.535, l_shoulder_roll: 0.0982, l_elbow: 2.0195, r_shoulder_pitch: 1.285, r_shoulder_roll: 0.1349, r_elbow: 1.4538, l_hip_yaw: -0.2419,
    l_hip_roll: 0.1357, l_hip_pitch: 0.7156, l_knee: 0.7686, l_ankle_pitch: 0.0998, l_ankle_roll: -0.0278, r_hip_yaw: -0.2378, r_hip_roll: 0.2197, r_hip_pitch: 0.0885, r_knee: 0.5879, r_ankle_pitch: 0.5469,
    r_ankle_roll: -0.1119}
- beat: 5.875
  pose: {head_pan: -0.0847, head_tilt: -0.1521, l_shoulder_pitch: 0.5392, l_shoulder_roll: 0.0963, l_elbow: 2.0313, r_shoulder_pitch: 1.2859, r_shoulder_roll: 0.1267, r_elbow: 1.4802, l_hip_yaw: -0.1974,
    l_hip_roll: 0.1316, l_hip_pitch: 0.7197, l_knee: 0.7545, l_ankle_pitch: 0.0943, l_ankle_roll: -0.0242, r_hip_yaw: -0.192, r_hip_roll: 0.2189, r_hip_pitch: 0.1171, r_knee: 0.5906, r_ankle_pitch: 0.5339,
    r_ankle_roll: -0.1117}
- beat: 6
  pose: {head_pan: -0.0835, head_tilt: -0.1496, l_shoulder_pitch: 0.5357, l_shoulder_roll: 0.0965, l_elbow: 2.0401, r_shoulder_pitch: 1.2821, r_shoulder_roll: 0.1155, r_elbow: 1.5066, l_hip_yaw: -0.1597,
    l_hip_roll: 0.1214, l_hip_pitch: 0.7209, l_knee: 0.7376, l_ankle_pitch: 0.0875, l_ankle_roll: -0.0187, r_hip_yaw: -0.1532, r_hip_roll: 0.2114, r_hip_pitch: 0.1436, r_knee: 0.596, r_ankle_pitch: 0.5243,
    r_ankle_roll: -0.109}
- beat: 6.125
  pose: {head_pan: -0.0816, head_tilt: -0.1434, l_shoulder_pitch: 0.5275, l_shoulder_roll: 0.0968, l_elbow: 2.0522, r_shoulder_pitch: 1.2765, r_shoulder_roll: 0.1004, r_elbow: 1.5415, l_hip_yaw: -0.1313,
    l_hip_roll: 0.1032, l_hip_pitch: 0.7183, l_knee: 0.7162, l_ankle_pitch: 0.0784, l_ankle_roll: -0.0108, r_hip_yaw: -0.1237, r_hip_roll: 0.1954, r_hip_pitch: 0.1678, r_knee: 0.606, r_ankle_pitch: 0.5198,
    r_ankle_roll: -0.1032}
- beat: 6.25
  pose: {head_pan: -0.0796, head_tilt: -0.1335, l_shoulder_pitch: 0.5202, l_shoulder_roll: 0.0969, l_elbow: 2.0708, r_shoulder_pitch: 1.2734, r_shoulder_roll: 0.0863, r_elbow: 1.586, l_hip_yaw: -0.1084,
    l_hip_roll: 0.0797, l_hip_pitch: 0.7142, l_knee: 0.6901, l_ankle_pitch: 0.0663, l_ankle_roll: -0.0013, r_hip_yaw: -0.0997, r_hip_roll: 0.1736, r_hip_pitch: 0.1933, r_knee: 0.6201, r_ankle_pitch: 0.5184,
    r_ankle_roll: -0.0955}
- beat: 6.375
  pose: {head_pan: -0.0776, head_tilt: -0.1219, l_shoulder_pitch: 0.516, l_shoulder_roll: 0.0985, l_elbow: 2.0949, r_shoulder_pitch: 1.2713, r_shoulder_roll: 0.0792, r_elbow: 1.6331, l_hip_yaw: -0.0875,
    l_hip_roll: 0.0539, l_hip_pitch: 0.7107, l_knee: 0.6615, l_ankle_pitch: 0.0524, l_ankle_roll: 0.0087, r_hip_yaw: -0.0777, r_hip_roll: 0.1491, r_hip_pitch: 0.2215, r_knee: 0.6373, r_ankle_pitch: 0.5183,
    r_ankle_roll: -0.087}
- beat: 6.5
  pose: {head_pan: -0.0756, head_tilt: -0.1118, l_shoulder_pitch: 0.5135, l_shoulder_roll: 0.1001, l_elbow: 2.1167, r_shoulder_pitch: 1.2648, r_shoulder_roll: 0.0786, r_elbow: 1.6724, l_hip_yaw: -0.0668,
    l_hip_roll: 0.0282, l_hip_pitch: 0.7082, l_knee: 0.6335, l_ankle_pitch: 0.0384, l_ankle_roll: 0.0185, r_hip_yaw: -0.0558, r_hip_roll: 0.1244, r_hip_pitch: 0.2511, r_knee: 0.6559, r_ankle_pitch: 0.5187,
    r_ankle_roll: -0.0783}
- beat: 6.625
  pose: {head_pan: -0.0733, head_tilt: -0.1048, l_shoulder_pitch: 0.5083, l_shoulder_roll: 0.1007, l_elbow: 2.1275, r_shoulder_pitch: 1.2508, r_shoulder_roll: 0.0799, r_elbow: 1.6934, l_hip_yaw: -0.0459,
    l_hip_roll: 0.0047, l_hip_pitch: 0.7063, l_knee: 0.6095, l_ankle_pitch: 0.0267, l_ankle_roll: 0.0273, r_hip_yaw: -0.0338, r_hip_roll: 0.1016, r_hip_pitch: 0.2789, r_knee: 0.6737, r_ankle_pitch: 0.5189,
    r_ankle_roll: -0.0703}
- beat: 6.75
  pose: {head_pan: -0.071, head_tilt: -0.1007, l_shoulder_pitch: 0.4972, l_shoulder_roll: 0.1011, l_elbow: 2.124, r_shoulder_pitch: 1.2341, r_shoulder_roll: 0.0792, r_elbow: 1.6912, l_hip_yaw: -0.0245,
    l_hip_roll: -0.0134, l_hip_pitch: 0.705, l_knee: 0.593, l_ankle_pitch: 0.0194, l_ankle_roll: 0.0341, r_hip_yaw: -0.0116, r_hip_roll: 0.0838, r_hip_pitch: 0.3012, r_knee: 0.687, r_ankle_pitch: 0.5177,
    r_ankle_roll: -0.064}
- beat: 6.875
  pose: {head_pan: -0.0697, head_tilt: -0.0976, l_shoulder_pitch: 0.4837, l_shoulder_roll: 0.1013, l_elbow: 2.1116, r_shoulder_pitch: 1.2224, r_shoulder_roll: 0.075, r_elbow: 1.672, l_hip_yaw: -0.0038,
    l_hip_roll: -0.0222, l_hip_pitch: 0.7055, l_knee: 0.5855, l_ankle_pitch: 0.0169, l_ankle_roll: 0.0376, r_hip_yaw: 0.0096, r_hip_roll: 0.075, r_hip_pitch: 0.316, r_knee: 0.6924, r_ankle_pitch: 0.5136,
    r_ankle_roll: -0.0606}
- beat: 7
  pose: {head_pan: -0.0706, head_tilt: -0.095, l_shoulder_pitch: 0.4742, l_shoulder_roll: 0.1008, l_elbow: 2.0979, r_shoulder_pitch: 1.2152, r_shoulder_roll: 0.0678, r_elbow: 1.6518, l_hip_yaw: 0.0145,
    l_hip_roll: -0.0193, l_hip_pitch: 0.709, l_knee: 0.5878, l_ankle_pitch: 0.0191, l_ankle_roll: 0.037, r_hip_yaw: 0.0283, r_hip_roll: 0.0777, r_hip_pitch: 0.3225, r_knee: 0.6877, r_ankle_pitch: 0.5059,
    r_ankle_roll: -0.061}
- beat: 7.125
  pose: {head_pan: -0.0733, head_tilt: -0.0942, l_shoulder_pitch: 0.4702, l_shoulder_roll: 0.101, l_elbow: 2.0893, r_shoulder_pitch: 1.2035, r_shoulder_roll: 0.0603, r_elbow: 1.646, l_hip_yaw: 0.0316, l_hip_roll: -0.0066,
    l_hip_pitch: 0.7153, l_knee: 0.598, l_ankle_pitch: 0.0253, l_ankle_roll: 0.0328, r_hip_yaw: 0.0455, r_hip_roll: 0.09, r_hip_pitch: 0.3228, r_knee: 0.6746, r_ankle_pitch: 0.4949, r_ankle_roll: -0.0647}
- beat: 7.25
  pose: {head_pan: -0.0767, head_tilt: -0.0963, l_shoulder_pitch: 0.4705, l_shoulder_roll: 0.104, l_elbow: 2.0874, r_shoulder_pitch: 1.1834, r_shoulder_roll: 0.054, r_elbow: 1.6595, l_hip_yaw: 0.0495, l_hip_roll: 0.0129,
    l_hip_pitch: 0.7244, l_knee: 0.6137, l_ankle_pitch: 0.0341, l_ankle_roll: 0.0262, r_hip_yaw: 0.0635, r_hip_roll: 0.1087, r_hip_pitch: 0.3201, r_knee: 0.6559, r_ankle_pitch: 0.4814, r_ankle_roll: -0.0706}
- beat: 7.375
  pose: {head_pan: -0.0791, head_tilt: -0.0996, l_shoulder_pitch: 0.473, l_shoulder_roll: 0.1078, l_elbow: 2.0878, r_shoulder_pitch: 1.1604, r_shoulder_roll: 0.0472, r_elbow: 1.6815, l_hip_yaw: 0.0693,
    l_hip_roll: 0.0307, l_hip_pitch: 0.7332, l_knee: 0.629, l_ankle_pitch: 0.043, l_ankle_roll: 0.0202, r_hip_yaw: 0.0835, r_hip_roll: 0.1255, r_hip_pitch: 0.3187, r_knee: 0.6384, r_ankle_pitch: 0.468,
    r_ankle_roll: -0.0757}
- beat: 7.5
  pose: {head_pan: -0.0788, head_tilt: -0.1021, l_shoulder_pitch: 0.4759, l_shoulder_roll: 0.1097, l_elbow: 2.0875, r_shoulder_pitch: 1.1427, r_shoulder_roll: 0.0405, r_elbow: 1.7, l_hip_yaw: 0.094, l_hip_roll: 0.0382,
    l_hip_pitch: 0.7362, l_knee: 0.6393, l_ankle_pitch: 0.0514, l_ankle_roll: 0.0177, r_hip_yaw: 0.1081, r_hip_roll: 0.1318, r_hip_pitch: 0.3198, r_knee: 0.6282, r_ankle_pitch: 0.458, r_ankle_roll: -0.077}
- beat: 7.625
  pose: {head_pan: -0.0772, head_tilt: -0.104, l_shoulder_pitch: 0.4776, l_shoulder_roll: 0.1108, l_elbow: 2.0851, r_shoulder_pitch: 1.1323, r_shoulder_roll: 0.0349, r_elbow: 1.7114, l_hip_yaw: 0.1241,
    l_hip_roll: 0.0359, l_hip_pitch: 0.7317, l_knee: 0.6459, l_ankle_pitch: 0.0609, l_ankle_roll: 0.0186, r_hip_yaw: 0.1379, r_hip_roll: 0.1284, r_hip_pitch: 0.3206, r_knee: 0.6243, r_ankle_pitch: 0.4515,
    r_ankle_roll: -0.0748}
- beat: 7.75
  pose: {head_pan: -0.077, head_tilt: -0.1069, l_shoulder_pitch: 0.4788, l_shoulder_roll: 0.1111, l_elbow: 2.0806, r_shoulder_pitch: 1.1277, r_shoulder_roll: 0.026, r_elbow: 1.7221, l_hip_yaw: 0.157, l_hip_roll: 0.0258,
    l_hip_pitch: 0.7194, l_knee: 0.65, l_ankle_pitch: 0.0718, l_ankle_roll: 0.0223, r_hip_yaw: 0.17, r_hip_roll: 0.1168, r_hip_pitch: 0.3189, r_knee: 0.6259, r_ankle_pitch: 0.4491, r_ankle_roll: -0.0696}
- beat: 7.875
  pose: {head_pan: -0.0786, head_tilt: -0.1103, l_shoulder_pitch: 0.4812, l_shoulder_roll: 0.1093, l_elbow: 2.0767, r_shoulder_pitch: 1.1257, r_shoulder_roll: 0.0133, r_elbow: 1.7368, l_hip_yaw: 0.1883,
    l_hip_roll: 0.0119, l_hip_pitch: 0.7029, l_knee: 0.652, l_ankle_pitch: 0.0828, l_ankle_roll: 0.0272, r_hip_yaw: 0.2004, r_hip_roll: 0.1012, r_hip_pitch: 0.3155, r_knee: 0.6309, r_ankle_pitch: 0.4498,
    r_ankle_roll: -0.0629}
- beat: 8
  pose: {head_pan: -0.0815, head_tilt: -0.1138, l_shoulder_pitch: 0.4872, l_shoulder_roll: 0.1071, l_elbow: 2.0738, r_shoulder_pitch: 1.1273, r_shoulder_roll: 0.0021, r_elbow: 1.753, l_hip_yaw: 0.2159,
    l_hip_roll: -0.0043, l_hip_pitch: 0.6841, l_knee: 0.6515, l_ankle_pitch: 0.0924, l_ankle_roll: 0.0328, r_hip_yaw: 0.227, r_hip_roll: 0.0834, r_hip_pitch: 0.3111, r_knee: 0.6388, r_ankle_pitch: 0.4532,
    r_ankle_roll: -0.0556}
- beat: 8.125
  pose: {head_pan: -0.0848, head_tilt: -0.1171, l_shoulder_pitch: 0.4983, l_shoulder_roll: 0.1067, l_elbow: 2.0709, r_shoulder_pitch: 1.1306, r_shoulder_roll: -0.0038, r_elbow: 1.7665, l_hip_yaw: 0.2398,
    l_hip_roll: -0.0207, l_hip_pitch: 0.6656, l_knee: 0.6492, l_ankle_pitch: 0.1004, l_ankle_roll: 0.0383, r_hip_yaw: 0.2499, r_hip_roll: 0.0653, r_hip_pitch: 0.3072, r_knee: 0.6481, r_ankle_pitch: 0.4579,
    r_ankle_roll: -0.0483}
- beat: 8.25
  pose: {head_pan: -0.0883, head_tilt: -0.1194, l_shoulder_pitch: 0.5137, l_shoulder_roll: 0.1082, l_elbow: 2.0683, r_shoulder_pitch: 1.1328, r_shoulder_roll: -0.0046, r_elbow: 1.777, l_hip_yaw: 0.2586,
    l_hip_roll: -0.0361, l_hip_pitch: 0.6494, l_knee: 0.6453, l_ankle_pitch: 0.1057, l_ankle_roll: 0.0434, r_hip_yaw: 0.268, r_hip_roll: 0.0484, r_hip_pitch: 0.3047, r_knee: 0.6578, r_ankle_pitch: 0.4629,
    r_ankle_roll: -0.0416}
- beat: 8.375
  pose: {head_pan: -0.0913, head_tilt: -0.1208, l_shoulder_pitch: 0.5296, l_shoulder_roll: 0.1104, l_elbow: 2.0646, r_shoulder_pitch: 1.1318, r_shoulder_roll: -0.0044, r_elbow: 1.786, l_hip_yaw: 0.2722,
    l_hip_roll: -0.0497, l_hip_pitch: 0.636, l_knee: 0.6409, l_ankle_pitch: 0.1091, l_ankle_roll: 0.0478, r_hip_yaw: 0.2809, r_hip_roll: 0.0336, r_hip_pitch: 0.3032, r_knee: 0.6669, r_ankle_pitch: 0.4679,
    r_ankle_roll: -0.0359}
- beat: 8.5
  pose: {head_pan: -0.0934, head_tilt: -0.1223, l_shoulder_pitch: 0.5409, l_shoulder_roll: 0.1136, l_elbow: 2.0582, r_shoulder_pitch: 1.1263, r_shoulder_roll: -0.005, r_elbow: 1.7917, l_hip_yaw: 0.2796,
    l_hip_roll: -0.0597, l_hip_pitch: 0.6252, l_knee: 0.6379, l_ankle_pitch: 0.1117, l_ankle_roll: 0.0511, r_hip_yaw: 0.2878, r_hip_roll: 0.0229, r_hip_pitch: 0.3003, r_knee: 0.6743, r_ankle_pitch: 0.4729,
    r_ankle_roll: -0.0319}
- beat: 8.625
  pose: {head_pan: -0.0944, head_tilt: -0.1249, l_shoulder_pitch: 0.5441, l_shoulder_roll: 0.118, l_elbow: 2.0513, r_shoulder_pitch: 1.1175, r_shoulder_roll: -0.0061, r_elbow: 1.793, l_hip_yaw: 0.2812,
    l_hip_roll: -0.0653, l_hip_pitch: 0.6153, l_knee: 0.638, l_ankle_pitch: 0.1154, l_ankle_roll: 0.053, r_hip_yaw: 0.2889, r_hip_roll: 0.0173, r_hip_pitch: 0.2933, r_knee: 0.6792, r_ankle_pitch: 0.4783,
    r_ankle_roll: -0.0299}
- beat: 8.75
  pose: {head_pan: -0.0946, head_tilt: -0.1281, l_shoulder_pitch: 0.5381, l_shoulder_roll: 0.1211, l_elbow: 2.047, r_shoulder_pitch: 1.1077, r_shoulder_roll: -0.0084, r_elbow: 1.7922, l_hip_yaw: 0.2758,
    l_hip_roll: -0.0673, l_hip_pitch: 0.606, l_knee: 0.6407, l_ankle_pitch: 0.1197, l_ankle_roll: 0.0538, r_hip_yaw: 0.2829, r_hip_roll: 0.0159, r_hip_pitch: 0.2821, r_knee: 0.6822, r_ankle_pitch: 0.4849,
    r_ankle_roll: -0.0297}
- beat: 8.875
  pose: {head_pan: -0.0944, head_tilt: -0.1312, l_shoulder_pitch: 0.5254, l_shoulder_roll: 0.1198, l_elbow: 2.0465, r_shoulder_pitch: 1.1017, r_shoulder_roll: -0.0137, r_elbow: 1.7934, l_hip_yaw: 0.2615,
    l_hip_roll: -0.0687, l_hip_pitch: 0.5994, l_knee: 0.6426, l_ankle_pitch: 0.1216, l_ankle_roll: 0.0545, r_hip_yaw: 0.2681, r_hip_roll: 0.016, r_hip_pitch: 0.2708, r_knee: 0.685, r_ankle_pitch: 0.4924,
    r_ankle_roll: -0.0304}
- beat: 9
  pose: {head_pan: -0.094, head_tilt: -0.1339, l_shoulder_pitch: 0.5134, l_shoulder_roll: 0.1136, l_elbow: 2.0476, r_shoulder_pitch: 1.1038, r_shoulder_roll: -0.0224, r_elbow: 1.7977, l_hip_yaw: 0.2358,
    l_hip_roll: -0.0706, l_hip_pitch: 0.599, l_knee: 0.6403, l_ankle_pitch: 0.1174, l_ankle_roll: 0.0557, r_hip_yaw: 0.2424, r_hip_roll: 0.0163, r_hip_pitch: 0.2642, r_knee: 0.6884, r_ankle_pitch: 0.5001,
    r_ankle_roll: -0.0315}
- beat: 9.125
  pose: {head_pan: -0.0931, head_tilt: -0.1356, l_shoulder_pitch: 0.5088, l_shoulder_roll: 0.1043, l_elbow: 2.0472, r_shoulder_pitch: 1.112, r_shoulder_roll: -0.0341, r_elbow: 1.8025, l_hip_yaw: 0.1969,
    l_hip_roll: -0.0713, l_hip_pitch: 0.6063, l_knee: 0.634, l_ankle_pitch: 0.1064, l_ankle_roll: 0.0566, r_hip_yaw: 0.204, r_hip_roll: 0.0185, r_hip_pitch: 0.263, r_knee: 0.692, r_ankle_pitch: 0.5075,
    r_ankle_roll: -0.0336}
- beat: 9.25
  pose: {head_pan: -0.0917, head_tilt: -0.1362, l_shoulder_pitch: 0.5105, l_shoulder_roll: 0.0947, l_elbow: 2.0445, r_shoulder_pitch: 1.1191, r_shoulder_roll: -0.046, r_elbow: 1.8051, l_hip_yaw: 0.1478,
    l_hip_roll: -0.0688, l_hip_pitch: 0.6194, l_knee: 0.6262, l_ankle_pitch: 0.0911, l_ankle_roll: 0.0562, r_hip_yaw: 0.1556, r_hip_roll: 0.0241, r_hip_pitch: 0.264, r_knee: 0.6946, r_ankle_pitch: 0.5146,
    r_ankle_roll: -0.037}
- beat: 9.375
  pose: {head_pan: -0.089, head_tilt: -0.1355, l_shoulder_pitch: 0.5114, l_shoulder_roll: 0.0888, l_elbow: 2.0429, r_shoulder_pitch: 1.1197, r_shoulder_roll: -0.0521, r_elbow: 1.8046, l_hip_yaw: 0.0944,
    l_hip_roll: -0.0619, l_hip_pitch: 0.6348, l_knee: 0.6193, l_ankle_pitch: 0.075, l_ankle_roll: 0.054, r_hip_yaw: 0.1031, r_hip_roll: 0.0335, r_hip_pitch: 0.2644, r_knee: 0.6954, r_ankle_pitch: 0.5213,
    r_ankle_roll: -0.0418}
- beat: 9.5
  pose: {head_pan: -0.0852, head_tilt: -0.1326, l_shoulder_pitch: 0.5084, l_shoulder_roll: 0.088, l_elbow: 2.0443, r_shoulder_pitch: 1.1161, r_shoulder_roll: -0.0505, r_elbow: 1.802, l_hip_yaw: 0.0439,
    l_hip_roll: -0.0521, l_hip_pitch: 0.6496, l_knee: 0.6144, l_ankle_pitch: 0.0607, l_ankle_roll: 0.0504, r_hip_yaw: 0.0532, r_hip_roll: 0.0449, r_hip_pitch: 0.2632, r_knee: 0.6946, r_ankle_pitch: 0.5273,
    r_ankle_roll: -0.047}
- beat: 9.625
  pose: {head_pan: -0.0813, head_tilt: -0.1275, l_shoulder_pitch: 0.505, l_shoulder_roll: 0.0905, l_elbow: 2.0477, r_shoulder_pitch: 1.1135, r_shoulder_roll: -0.0445, r_elbow: 1.7996, l_hip_yaw: 0.0009,
    l_hip_roll: -0.0405, l_hip_pitch: 0.663, l_knee: 0.6116, l_ankle_pitch: 0.0492, l_ankle_roll: 0.0458, r_hip_yaw: 0.0107, r_hip_roll: 0.0571, r_hip_pitch: 0.2611, r_knee: 0.6923, r_ankle_pitch: 0.5318,
    r_ankle_roll: -0.0523}
- beat: 9.75
  pose: {head_pan: -0.0784, head_tilt: -0.1228, l_shoulder_pitch: 0.5055, l_shoulder_roll: 0.093, l_elbow: 2.051, r_shoulder_pitch: 1.1128, r_shoulder_roll: -0.0389, r_elbow: 1.7996, l_hip_yaw: -0.0337,
    l_hip_roll: -0.028, l_hip_pitch: 0.6755, l_knee: 0.6099, l_ankle_pitch: 0.0396, l_ankle_roll: 0.0408, r_hip_yaw: -0.0234, r_hip_roll: 0.0696, r_hip_pitch: 0.2602, r_knee: 0.6888, r_ankle_pitch: 0.5341,
    r_ankle_roll: -0.0573}
- beat: 9.875
  pose: {head_pan: -0.0771, head_tilt: -0.121, l_shoulder_pitch: 0.5086, l_shoulder_roll: 0.0933, l_elbow: 2.053, r_shoulder_pitch: 1.1107, r_shoulder_roll: -0.0355, r_elbow: 1.8022, l_hip_yaw: -0.057,
    l_hip_roll: -0.0161, l_hip_pitch: 0.6865, l_knee: 0.6091, l_ankle_pitch: 0.0324, l_ankle_roll: 0.0362, r_hip_yaw: -0.0462, r_hip_roll: 0.0811, r_hip_pitch: 0.2611, r_knee: 0.6848, r_ankle_pitch: 0.534,
    r_ankle_roll: -0.0617}
- beat: 10
  pose: {head_pan: -0.0762, head_tilt: -0.1213, l_shoulder_pitch: 0.5096, l_shoulder_roll: 0.0929, l_elbow: 2.0541, r_shoulder_pitch: 1.1062, r_shoulder_roll: -0.0339, r_elbow: 1.8052, l_hip_yaw: -0.0715,
    l_hip_roll: -0.006, l_hip_pitch: 0.695, l_knee: 0.6097, l_ankle_pitch: 0.0281, l_ankle_roll: 0.0323, r_hip_yaw: -0.0604, r_hip_roll: 0.0909, r_hip_pitch: 0.2616, r_knee: 0.6805, r_ankle_pitch: 0.5327,
    r_ankle_roll: -0.0652}
- beat: 10.125
  pose: {head_pan: -0.0747, head_tilt: -0.1222, l_shoulder_pitch: 0.5113, l_shoulder_roll: 0.0943, l_elbow: 2.0528, r_shoulder_pitch: 1.1014, r_shoulder_roll: -0.0348, r_elbow: 1.8068, l_hip_yaw: -0.0775,
    l_hip_roll: 0.0035, l_hip_pitch: 0.7001, l_knee: 0.6142, l_ankle_pitch: 0.0284, l_ankle_roll: 0.0289, r_hip_yaw: -0.0663, r_hip_roll: 0.1001, r_hip_pitch: 0.2591, r_knee: 0.6745, r_ankle_pitch: 0.5303,
    r_ankle_roll: -0.0684}
- beat: 10.25
  pose: {head_pan: -0.0729, head_tilt: -0.1225, l_shoulder_pitch: 0.5187, l_shoulder_roll: 0.0972, l_elbow: 2.0489, r_shoulder_pitch: 1.0978, r_shoulder_roll: -0.0365, r_elbow: 1.8067, l_hip_yaw: -0.0787,
    l_hip_roll: 0.0152, l_hip_pitch: 0.7043, l_knee: 0.623, l_ankle_pitch: 0.0322, l_ankle_roll: 0.0247, r_hip_yaw: -0.0676, r_hip_roll: 0.1116, r_hip_pitch: 0.2535, r_knee: 0.6655, r_ankle_pitch: 0.5262,
    r_ankle_roll: -0.0723}
- beat: 10.375
  pose: {head_pan: -0.0711, head_tilt: -0.1227, l_shoulder_pitch: 0.5264, l_shoulder_roll: 0.0992, l_elbow: 2.046, r_shoulder_pitch: 1.0916, r_shoulder_roll: -0.0365, r_elbow: 1.806, l_hip_yaw: -0.0739,
    l_hip_roll: 0.0297, l_hip_pitch: 0.7081, l_knee: 0.6369, l_ankle_pitch: 0.0401, l_ankle_roll: 0.0196, r_hip_yaw: -0.0631, r_hip_roll: 0.1259, r_hip_pitch: 0.2452, r_knee: 0.6532, r_ankle_pitch: 0.5201,
    r_ankle_roll: -0.0771}
- beat: 10.5
  pose: {head_pan: -0.0692, head_tilt: -0.1234, l_shoulder_pitch: 0.5265, l_shoulder_roll: 0.0992, l_elbow: 2.0474, r_shoulder_pitch: 1.0825, r_shoulder_roll: -0.0331, r_elbow: 1.8055, l_hip_yaw: -0.061,
    l_hip_roll: 0.0442, l_hip_pitch: 0.7106, l_knee: 0.654, l_ankle_pitch: 0.0515, l_ankle_roll: 0.0147, r_hip_yaw: -0.0505, r_hip_roll: 0.1402, r_hip_pitch: 0.2364, r_knee: 0.6397, r_ankle_pitch: 0.5124,
    r_ankle_roll: -0.0819}
- beat: 10.625
  pose: {head_pan: -0.0682, head_tilt: -0.1253, l_shoulder_pitch: 0.5219, l_shoulder_roll: 0.0982, l_elbow: 2.0512, r_shoulder_pitch: 1.0784, r_shoulder_roll: -0.0275, r_elbow: 1.8041, l_hip_yaw: -0.0374,
    l_hip_roll: 0.0568, l_hip_pitch: 0.7125, l_knee: 0.671, l_ankle_pitch: 0.0644, l_ankle_roll: 0.0107, r_hip_yaw: -0.0271, r_hip_roll: 0.1527, r_hip_pitch: 0.2313, r_knee: 0.627, r_ankle_pitch: 0.5027,
    r_ankle_roll: -0.0858}
- beat: 10.75
  pose: {head_pan: -0.0683, head_tilt: -0.1278, l_shoulder_pitch: 0.5218, l_shoulder_roll: 0.096, l_elbow: 2.0544, r_shoulder_pitch: 1.0848, r_shoulder_roll: -0.0225, r_elbow: 1.8007, l_hip_yaw: -0.0069,
    l_hip_roll: 0.0644, l_hip_pitch: 0.7145, l_knee: 0.6821, l_ankle_pitch: 0.0744, l_ankle_roll: 0.0084, r_hip_yaw: 0.0035, r_hip_roll: 0.16, r_hip_pitch: 0.2337, r_knee: 0.618, r_ankle_pitch: 0.4922,
    r_ankle_roll: -0.0878}
- beat: 10.875
  pose: {head_pan: -0.0693, head_tilt: -0.1302, l_shoulder_pitch: 0.5287, l_shoulder_roll: 0.0922, l_elbow: 2.0557, r_shoulder_pitch: 1.0997, r_shoulder_roll: -0.0184, r_elbow: 1.7949, l_hip_yaw: 0.0255,
    l_hip_roll: 0.0619, l_hip_pitch: 0.7143, l_knee: 0.6825, l_ankle_pitch: 0.0784, l_ankle_roll: 0.0098, r_hip_yaw: 0.0362, r_hip_roll: 0.1573, r_hip_pitch: 0.2443, r_knee: 0.6165, r_ankle_pitch: 0.4835,
    r_ankle_roll: -0.0862}
- beat: 11
  pose: {head_pan: -0.0713, head_tilt: -0.1327, l_shoulder_pitch: 0.5367, l_shoulder_roll: 0.0893, l_elbow: 2.0557, r_shoulder_pitch: 1.1151, r_shoulder_roll: -0.0145, r_elbow: 1.7899, l_hip_yaw: 0.055,
    l_hip_roll: 0.0502, l_hip_pitch: 0.7099, l_knee: 0.6749, l_ankle_pitch: 0.0785, l_ankle_roll: 0.0142, r_hip_yaw: 0.0659, r_hip_roll: 0.1454, r_hip_pitch: 0.2573, r_knee: 0.6214, r_ankle_pitch: 0.4787,
    r_ankle_roll: -0.0816}
- beat: 11.125
  pose: {head_pan: -0.0746, head_tilt: -0.1344, l_shoulder_pitch: 0.5397, l_shoulder_roll: 0.09, l_elbow: 2.0575, r_shoulder_pitch: 1.1262, r_shoulder_roll: -0.0108, r_elbow: 1.7882, l_hip_yaw: 0.0779,
    l_hip_roll: 0.0339, l_hip_pitch: 0.7015, l_knee: 0.6654, l_ankle_pitch: 0.0781, l_ankle_roll: 0.0201, r_hip_yaw: 0.0889, r_hip_roll: 0.129, r_hip_pitch: 0.2667, r_knee: 0.6298, r_ankle_pitch: 0.4782,
    r_ankle_roll: -0.0755}
- beat: 11.25
  pose: {head_pan: -0.0785, head_tilt: -0.1346, l_shoulder_pitch: 0.5379, l_shoulder_roll: 0.0921, l_elbow: 2.0616, r_shoulder_pitch: 1.1357, r_shoulder_roll: -0.0067, r_elbow: 1.7883, l_hip_yaw: 0.0925,
    l_hip_roll: 0.0182, l_hip_pitch: 0.6915, l_knee: 0.6573, l_ankle_pitch: 0.0784, l_ankle_roll: 0.0257, r_hip_yaw: 0.1033, r_hip_roll: 0.1132, r_hip_pitch: 0.2711, r_knee: 0.6387, r_ankle_pitch: 0.4809,
    r_ankle_roll: -0.0699}
- beat: 11.375
  pose: {head_pan: -0.0822, head_tilt: -0.1336, l_shoulder_pitch: 0.5362, l_shoulder_roll: 0.0915, l_elbow: 2.0649, r_shoulder_pitch: 1.1448, r_shoulder_roll: -0.0029, r_elbow: 1.7877, l_hip_yaw: 0.0974,
    l_hip_roll: 0.0065, l_hip_pitch: 0.6837, l_knee: 0.6511, l_ankle_pitch: 0.0778, l_ankle_roll: 0.0298, r_hip_yaw: 0.1079, r_hip_roll: 0.1015, r_hip_pitch: 0.2724, r_knee: 0.6462, r_ankle_pitch: 0.4849,
    r_ankle_roll: -0.0658}
- beat: 11.5
  pose: {head_pan: -0.0845, head_tilt: -0.1315, l_shoulder_pitch: 0.537, l_shoulder_roll: 0.0875, l_elbow: 2.0661, r_shoulder_pitch: 1.1521, r_shoulder_roll: -0.0, r_elbow: 1.7853, l_hip_yaw: 0.091, l_hip_roll: -0.0007,
    l_hip_pitch: 0.68, l_knee: 0.6456, l_ankle_pitch: 0.0749, l_ankle_roll: 0.0323, r_hip_yaw: 0.1015, r_hip_roll: 0.0947, r_hip_pitch: 0.2724, r_knee: 0.6521, r_ankle_pitch: 0.4895, r_ankle_roll: -0.0637}
- beat: 11.625
  pose: {head_pan: -0.0851, head_tilt: -0.1282, l_shoulder_pitch: 0.54, l_shoulder_roll: 0.0846, l_elbow: 2.0663, r_shoulder_pitch: 1.159, r_shoulder_roll: 0.0041, r_elbow: 1.7792, l_hip_yaw: 0.0764, l_hip_roll: -0.0051,
    l_hip_pitch: 0.6793, l_knee: 0.6398, l_ankle_pitch: 0.0697, l_ankle_roll: 0.0337, r_hip_yaw: 0.087, r_hip_roll: 0.0908, r_hip_pitch: 0.2722, r_knee: 0.6574, r_ankle_pitch: 0.4949, r_ankle_roll: -0.0628}
- beat: 11.75
  pose: {head_pan: -0.0849, head_tilt: -0.1247, l_shoulder_pitch: 0.5441, l_shoulder_roll: 0.0858, l_elbow: 2.0666, r_shoulder_pitch: 1.1685, r_shoulder_roll: 0.014, r_elbow: 1.7665, l_hip_yaw: 0.0565,
    l_hip_roll: -0.0074, l_hip_pitch: 0.6802, l_knee: 0.6342, l_ankle_pitch: 0.0633, l_ankle_roll: 0.0342, r_hip_yaw: 0.0672, r_hip_roll: 0.0891, r_hip_pitch: 0.2713, r_knee: 0.6621, r_ankle_pitch: 0.5006,
    r_ankle_roll: -0.0629}
- beat: 11.875
  pose: {head_pan: -0.0852, head_tilt: -0.1231, l_shoulder_pitch: 0.5464, l_shoulder_roll: 0.0896, l_elbow: 2.0672, r_shoulder_pitch: 1.1786, r_shoulder_roll: 0.0297, r_elbow: 1.7487, l_hip_yaw: 0.0343,
    l_hip_roll: -0.0074, l_hip_pitch: 0.6813, l_knee: 0.6308, l_ankle_pitch: 0.058, l_ankle_roll: 0.0337, r_hip_yaw: 0.0449, r_hip_roll: 0.0896, r_hip_pitch: 0.2677, r_knee: 0.6654, r_ankle_pitch: 0.5066,
    r_ankle_roll: -0.0639}
- beat: 12
  pose: {head_pan: -0.086, head_tilt: -0.1246, l_shoulder_pitch: 0.5413, l_shoulder_roll: 0.0932, l_elbow: 2.069, r_shoulder_pitch: 1.1825, r_shoulder_roll: 0.0473, r_elbow: 1.7307, l_hip_yaw: 0.009, l_hip_roll: -0.0051,
    l_hip_pitch: 0.6807, l_knee: 0.6317, l_ankle_pitch: 0.0558, l_ankle_roll: 0.0323, r_hip_yaw: 0.0193, r_hip_roll: 0.0922, r_hip_pitch: 0.2578, r_knee: 0.6664, r_ankle_pitch: 0.5137, r_ankle_roll: -0.0656}
- beat: 12.125
  pose: {head_pan: -0.0856, head_tilt: -0.1275, l_shoulder_pitch: 0.5287, l_shoulder_roll: 0.0938, l_elbow: 2.0718, r_shoulder_pitch: 1.1796, r_shoulder_roll: 0.0601, r_elbow: 1.7176, l_hip_yaw: -0.0205,
    l_hip_roll: -0.003, l_hip_pitch: 0.6786, l_knee: 0.6343, l_ankle_pitch: 0.0547, l_ankle_roll: 0.0309, r_hip_yaw: -0.0108, r_hip_roll: 0.0945, r_hip_pitch: 0.2439, r_knee: 0.667, r_ankle_pitch: 0.5226,
    r_ankle_roll: -0.0671}
- beat: 12.25
  pose: {head_pan: -0.0833, head_tilt: -0.1293, l_shoulder_pitch: 0.5126, l_shoulder_roll: 0.0882, l_elbow: 2.0744, r_shoulder_pitch: 1.1754, r_shoulder_roll: 0.0621, r_elbow: 1.7131, l_hip_yaw: -0.055,
    l_hip_roll: -0.0028, l_hip_pitch: 0.6774, l_knee: 0.6339, l_ankle_pitch: 0.051, l_ankle_roll: 0.0301, r_hip_yaw: -0.0458, r_hip_roll: 0.0944, r_hip_pitch: 0.2316, r_knee: 0.6697, r_ankle_pitch: 0.5329,
    r_ankle_roll: -0.0675}
- beat: 12.375
  pose: {head_pan: -0.08, head_tilt: -0.1285, l_shoulder_pitch: 0.4991, l_shoulder_roll: 0.0781, l_elbow: 2.0757, r_shoulder_pitch: 1.1748, r_shoulder_roll: 0.0556, r_elbow: 1.7154, l_hip_yaw: -0.0914,
    l_hip_roll: -0.0024, l_hip_pitch: 0.6795, l_knee: 0.6299, l_ankle_pitch: 0.0436, l_ankle_roll: 0.0294, r_hip_yaw: -0.0824, r_hip_roll: 0.094, r_hip_pitch: 0.2245, r_knee: 0.6734, r_ankle_pitch: 0.5425,
    r_ankle_roll: -0.0675}
- beat: 12.5
  pose: {head_pan: -0.0753, head_tilt: -0.1241, l_shoulder_pitch: 0.4934, l_shoulder_roll: 0.0671, l_elbow: 2.0743, r_shoulder_pitch: 1.1741, r_shoulder_roll: 0.0439, r_elbow: 1.7238, l_hip_yaw: -0.1274,
    l_hip_roll: 0.002, l_hip_pitch: 0.6866, l_knee: 0.6241, l_ankle_pitch: 0.0333, l_ankle_roll: 0.0271, r_hip_yaw: -0.1182, r_hip_roll: 0.0971, r_hip_pitch: 0.2228, r_knee: 0.6761, r_ankle_pitch: 0.5495,
    r_ankle_roll: -0.0684}
- beat: 12.625
  pose: {head_pan: -0.0683, head_tilt: -0.1172, l_shoulder_pitch: 0.4933, l_shoulder_roll: 0.0598, l_elbow: 2.0722, r_shoulder_pitch: 1.1672, r_shoulder_roll: 0.0335, r_elbow: 1.7348, l_hip_yaw: -0.1608,
    l_hip_roll: 0.0104, l_hip_pitch: 0.6965, l_knee: 0.6185, l_ankle_pitch: 0.0225, l_ankle_roll: 0.0234, r_hip_yaw: -0.1513, r_hip_roll: 0.1038, r_hip_pitch: 0.2239, r_knee: 0.6769, r_ankle_pitch: 0.554,
    r_ankle_roll: -0.0705}
- beat: 12.75
  pose: {head_pan: -0.0575, head_tilt: -0.1072, l_shoulder_pitch: 0.4942, l_shoulder_roll: 0.0567, l_elbow: 2.0732, r_shoulder_pitch: 1.1544, r_shoulder_roll: 0.0268, r_elbow: 1.7483, l_hip_yaw: -0.1888,
    l_hip_roll: 0.0204, l_hip_pitch: 0.708, l_knee: 0.6116, l_ankle_pitch: 0.011, l_ankle_roll: 0.019, r_hip_yaw: -0.1789, r_hip_roll: 0.112, r_hip_pitch: 0.2292, r_knee: 0.6777, r_ankle_pitch: 0.5565,
    r_ankle_roll: -0.0732}
- beat: 12.875
  pose: {head_pan: -0.0428, head_tilt: -0.0949, l_shoulder_pitch: 0.496, l_shoulder_roll: 0.0541, l_elbow: 2.077, r_shoulder_pitch: 1.1436, r_shoulder_roll: 0.0215, r_elbow: 1.7637, l_hip_yaw: -0.2107,
    l_hip_roll: 0.0296, l_hip_pitch: 0.7204, l_knee: 0.6016, l_ankle_pitch: -0.0022, l_ankle_roll: 0.015, r_hip_yaw: -0.2001, r_hip_roll: 0.1195, r_hip_pitch: 0.2403, r_knee: 0.6805, r_ankle_pitch: 0.5576,
    r_ankle_roll: -0.0755}
- beat: 13
  pose: {head_pan: -0.0251, head_tilt: -0.0834, l_shoulder_pitch: 0.501, l_shoulder_roll: 0.0499, l_elbow: 2.0804, r_shoulder_pitch: 1.1384, r_shoulder_roll: 0.0178, r_elbow: 1.7767, l_hip_yaw: -0.224,
    l_hip_roll: 0.037, l_hip_pitch: 0.7341, l_knee: 0.5872, l_ankle_pitch: -0.0176, l_ankle_roll: 0.0119, r_hip_yaw: -0.2124, r_hip_roll: 0.1257, r_hip_pitch: 0.2596, r_knee: 0.6863, r_ankle_pitch: 0.557,
    r_ankle_roll: -0.0775}
- beat: 13.125
  pose: {head_pan: -0.0067, head_tilt: -0.0752, l_shoulder_pitch: 0.5074, l_shoulder_roll: 0.0459, l_elbow: 2.0808, r_shoulder_pitch: 1.1357, r_shoulder_roll: 0.0182, r_elbow: 1.7815, l_hip_yaw: -0.2286,
    l_hip_roll: 0.0426, l_hip_pitch: 0.7488, l_knee: 0.5699, l_ankle_pitch: -0.0343, l_ankle_roll: 0.0098, r_hip_yaw: -0.2156, r_hip_roll: 0.1307, r_hip_pitch: 0.2857, r_knee: 0.6946, r_ankle_pitch: 0.5546,
    r_ankle_roll: -0.0793}
- beat: 13.25
  pose: {head_pan: 0.0097, head_tilt: -0.07, l_shoulder_pitch: 0.511, l_shoulder_roll: 0.0458, l_elbow: 2.0744, r_shoulder_pitch: 1.1313, r_shoulder_roll: 0.0244, r_elbow: 1.7699, l_hip_yaw: -0.2238, l_hip_roll: 0.0468,
    l_hip_pitch: 0.7634, l_knee: 0.5527, l_ankle_pitch: -0.0499, l_ankle_roll: 0.0083, r_hip_yaw: -0.2094, r_hip_roll: 0.1349, r_hip_pitch: 0.3153, r_knee: 0.7032, r_ankle_pitch: 0.55, r_ankle_roll: -0.081}
- beat: 13.375
  pose: {head_pan: 0.0218, head_tilt: -0.0659, l_shoulder_pitch: 0.5099, l_shoulder_roll: 0.0503, l_elbow: 2.0564, r_shoulder_pitch: 1.1237, r_shoulder_roll: 0.0357, r_elbow: 1.7356, l_hip_yaw: -0.211,
    l_hip_roll: 0.0517, l_hip_pitch: 0.7769, l_knee: 0.5405, l_ankle_pitch: -0.0612, l_ankle_roll: 0.0068, r_hip_yaw: -0.1951, r_hip_roll: 0.1404, r_hip_pitch: 0.3418, r_knee: 0.7076, r_ankle_pitch: 0.5426,
    r_ankle_roll: -0.0834}
- beat: 13.5
  pose: {head_pan: 0.0277, head_tilt: -0.0615, l_shoulder_pitch: 0.5046, l_shoulder_roll: 0.0554, l_elbow: 2.0247, r_shoulder_pitch: 1.112, r_shoulder_roll: 0.048, r_elbow: 1.6826, l_hip_yaw: -0.1929, l_hip_roll: 0.0611,
    l_hip_pitch: 0.7891, l_knee: 0.5365, l_ankle_pitch: -0.0663, l_ankle_roll: 0.0037, r_hip_yaw: -0.1759, r_hip_roll: 0.1505, r_hip_pitch: 0.3602, r_knee: 0.7035, r_ankle_pitch: 0.5314, r_ankle_roll: -0.0873}
- beat: 13.625
  pose: {head_pan: 0.0275, head_tilt: -0.0564, l_shoulder_pitch: 0.4943, l_shoulder_roll: 0.0581, l_elbow: 1.9812, r_shoulder_pitch: 1.0958, r_shoulder_roll: 0.0563, r_elbow: 1.6218, l_hip_yaw: -0.1732,
    l_hip_roll: 0.0766, l_hip_pitch: 0.8011, l_knee: 0.5407, l_ankle_pitch: -0.0661, l_ankle_roll: -0.0013, r_hip_yaw: -0.1552, r_hip_roll: 0.1664, r_hip_pitch: 0.3698, r_knee: 0.6905, r_ankle_pitch: 0.5171,
    r_ankle_roll: -0.0929}
- beat: 13.75
  pose: {head_pan: 0.0242, head_tilt: -0.0525, l_shoulder_pitch: 0.4767, l_shoulder_roll: 0.0598, l_elbow: 1.9321, r_shoulder_pitch: 1.0794, r_shoulder_roll: 0.0621, r_elbow: 1.5547, l_hip_yaw: -0.1537,
    l_hip_roll: 0.0935, l_hip_pitch: 0.8118, l_knee: 0.549, l_ankle_pitch: -0.0629, l_ankle_roll: -0.0069, r_hip_yaw: -0.1352, r_hip_roll: 0.1835, r_hip_pitch: 0.3741, r_knee: 0.6738, r_ankle_pitch: 0.5022,
    r_ankle_roll: -0.0987}
- beat: 13.875
  pose: {head_pan: 0.021, head_tilt: -0.0507, l_shoulder_pitch: 0.455, l_shoulder_roll: 0.0621, l_elbow: 1.8811, r_shoulder_pitch: 1.0716, r_shoulder_roll: 0.0722, r_elbow: 1.471, l_hip_yaw: -0.1353, l_hip_roll: 0.1056,
    l_hip_pitch: 0.8192, l_knee: 0.5571, l_ankle_pitch: -0.0586, l_ankle_roll: -0.0108, r_hip_yaw: -0.1164, r_hip_roll: 0.1958, r_hip_pitch: 0.3762, r_knee: 0.6598, r_ankle_pitch: 0.4899, r_ankle_roll: -0.1029}
- beat: 14
  pose: {head_pan: 0.0188, head_tilt: -0.0494, l_shoulder_pitch: 0.4383, l_shoulder_roll: 0.063, l_elbow: 1.8287, r_shoulder_pitch: 1.0732, r_shoulder_roll: 0.0901, r_elbow: 1.3712, l_hip_yaw: -0.1188,
    l_hip_roll: 0.1104, l_hip_pitch: 0.8228, l_knee: 0.5617, l_ankle_pitch: -0.0555, l_ankle_roll: -0.0124, r_hip_yaw: -0.0996, r_hip_roll: 0.2009, r_hip_pitch: 0.3791, r_knee: 0.6521, r_ankle_pitch: 0.4815,
    r_ankle_roll: -0.1049}
- beat: 14.125
  pose: {head_pan: 0.0162, head_tilt: -0.0482, l_shoulder_pitch: 0.4262, l_shoulder_roll: 0.0582, l_elbow: 1.7742, r_shoulder_pitch: 1.0777, r_shoulder_roll: 0.113, r_elbow: 1.2656, l_hip_yaw: -0.1057,
    l_hip_roll: 0.107, l_hip_pitch: 0.8223, l_knee: 0.5618, l_ankle_pitch: -0.0541, l_ankle_roll: -0.0112, r_hip_yaw: -0.0863, r_hip_roll: 0.1982, r_hip_pitch: 0.3831, r_knee: 0.6515, r_ankle_pitch: 0.4777,
    r_ankle_roll: -0.1043}
- beat: 14.25
  pose: {head_pan: 0.0133, head_tilt: -0.0464, l_shoulder_pitch: 0.4115, l_shoulder_roll: 0.0487, l_elbow: 1.7204, r_shoulder_pitch: 1.0811, r_shoulder_roll: 0.1332, r_elbow: 1.1675, l_hip_yaw: -0.0956,
    l_hip_roll: 0.0983, l_hip_pitch: 0.8186, l_knee: 0.5592, l_ankle_pitch: -0.0535, l_ankle_roll: -0.008, r_hip_yaw: -0.0761, r_hip_roll: 0.1901, r_hip_pitch: 0.3869, r_knee: 0.6556, r_ankle_pitch: 0.4775,
    r_ankle_roll: -0.1018}
- beat: 14.375
  pose: {head_pan: 0.0111, head_tilt: -0.0436, l_shoulder_pitch: 0.3993, l_shoulder_roll: 0.0394, l_elbow: 1.6699, r_shoulder_pitch: 1.0875, r_shoulder_roll: 0.1486, r_elbow: 1.0827, l_hip_yaw: -0.0886,
    l_hip_roll: 0.0862, l_hip_pitch: 0.8135, l_knee: 0.554, l_ankle_pitch: -0.0542, l_ankle_roll: -0.0036, r_hip_yaw: -0.069, r_hip_roll: 0.1787, r_hip_pitch: 0.3915, r_knee: 0.6634, r_ankle_pitch: 0.4797,
    r_ankle_roll: -0.0982}
- beat: 14.5
  pose: {head_pan: 0.0095, head_tilt: -0.0415, l_shoulder_pitch: 0.4029, l_shoulder_roll: 0.033, l_elbow: 1.6176, r_shoulder_pitch: 1.0973, r_shoulder_roll: 0.1641, r_elbow: 1.0008, l_hip_yaw: -0.0843,
    l_hip_roll: 0.0748, l_hip_pitch: 0.8098, l_knee: 0.5469, l_ankle_pitch: -0.0571, l_ankle_roll: 0.0003, r_hip_yaw: -0.0646, r_hip_roll: 0.168, r_hip_pitch: 0.3982, r_knee: 0.6729, r_ankle_pitch: 0.4827,
    r_ankle_roll: -0.0949}
- beat: 14.625
  pose: {head_pan: 0.0085, head_tilt: -0.0417, l_shoulder_pitch: 0.4315, l_shoulder_roll: 0.0286, l_elbow: 1.5566, r_shoulder_pitch: 1.1057, r_shoulder_roll: 0.1807, r_elbow: 0.913, l_hip_yaw: -0.0852,
    l_hip_roll: 0.0675, l_hip_pitch: 0.809, l_knee: 0.5385, l_ankle_pitch: -0.0629, l_ankle_roll: 0.0025, r_hip_yaw: -0.0653, r_hip_roll: 0.1609, r_hip_pitch: 0.4068, r_knee: 0.6826, r_ankle_pitch: 0.4857,
    r_ankle_roll: -0.093}
- beat: 14.75
  pose: {head_pan: 0.0081, head_tilt: -0.0436, l_shoulder_pitch: 0.4678, l_shoulder_roll: 0.0272, l_elbow: 1.4941, r_shoulder_pitch: 1.1095, r_shoulder_roll: 0.1935, r_elbow: 0.8252, l_hip_yaw: -0.0899,
    l_hip_roll: 0.0641, l_hip_pitch: 0.8097, l_knee: 0.5316, l_ankle_pitch: -0.0686, l_ankle_roll: 0.0031, r_hip_yaw: -0.0698, r_hip_roll: 0.1576, r_hip_pitch: 0.4134, r_knee: 0.6905, r_ankle_pitch: 0.4887,
    r_ankle_roll: -0.0924}
- beat: 14.875
  pose: {head_pan: 0.0081, head_tilt: -0.046, l_shoulder_pitch: 0.4892, l_shoulder_roll: 0.0331, l_elbow: 1.45, r_shoulder_pitch: 1.1073, r_shoulder_roll: 0.1986, r_elbow: 0.7564, l_hip_yaw: -0.0962, l_hip_roll: 0.064,
    l_hip_pitch: 0.8093, l_knee: 0.5295, l_ankle_pitch: -0.0709, l_ankle_roll: 0.0027, r_hip_yaw: -0.0762, r_hip_roll: 0.1573, r_hip_pitch: 0.4135, r_knee: 0.6939, r_ankle_pitch: 0.4914, r_ankle_roll: -0.0927}
- beat: 15
  pose: {head_pan: 0.0081, head_tilt: -0.0483, l_shoulder_pitch: 0.4875, l_shoulder_roll: 0.042, l_elbow: 1.4319, r_shoulder_pitch: 1.0987, r_shoulder_roll: 0.1999, r_elbow: 0.7178, l_hip_yaw: -0.1018,
    l_hip_roll: 0.0642, l_hip_pitch: 0.8066, l_knee: 0.5313, l_ankle_pitch: -0.0694, l_ankle_roll: 0.0022, r_hip_yaw: -0.0821, r_hip_roll: 0.1575, r_hip_pitch: 0.408, r_knee: 0.6941, r_ankle_pitch: 0.4941,
    r_ankle_roll: -0.093}
- beat: 15.125
  pose: {head_pan: 0.008, head_tilt: -0.052, l_shoulder_pitch: 0.4655, l_shoulder_roll: 0.0462, l_elbow: 1.4351, r_shoulder_pitch: 1.0843, r_shoulder_roll: 0.2, r_elbow: 0.7086, l_hip_yaw: -0.1061, l_hip_roll: 0.0628,
    l_hip_pitch: 0.8017, l_knee: 0.5354, l_ankle_pitch: -0.0652, l_ankle_roll: 0.0026, r_hip_yaw: -0.0869, r_hip_roll: 0.156, r_hip_pitch: 0.3989, r_knee: 0.6929, r_ankle_pitch: 0.4972, r_ankle_roll: -0.0926}
- beat: 15.25
  pose: {head_pan: 0.0072, head_tilt: -0.0578, l_shoulder_pitch: 0.4383, l_shoulder_roll: 0.0428, l_elbow: 1.4445, r_shoulder_pitch: 1.0711, r_shoulder_roll: 0.2, r_elbow: 0.7112, l_hip_yaw: -0.1093, l_hip_roll: 0.0606,
    l_hip_pitch: 0.7957, l_knee: 0.5405, l_ankle_pitch: -0.0597, l_ankle_roll: 0.0034, r_hip_yaw: -0.0907, r_hip_roll: 0.1538, r_hip_pitch: 0.3884, r_knee: 0.6912, r_ankle_pitch: 0.5003, r_ankle_roll: -0.0917}
- beat: 15.375
  pose: {head_pan: 0.0046, head_tilt: -0.0637, l_shoulder_pitch: 0.4216, l_shoulder_roll: 0.0341, l_elbow: 1.4486, r_shoulder_pitch: 1.0635, r_shoulder_roll: 0.2, r_elbow: 0.7171, l_hip_yaw: -0.112, l_hip_roll: 0.0613,
    l_hip_pitch: 0.7909, l_knee: 0.5473, l_ankle_pitch: -0.0538, l_ankle_roll: 0.0032, r_hip_yaw: -0.0939, r_hip_roll: 0.1546, r_hip_pitch: 0.3771, r_knee: 0.6871, r_ankle_pitch: 0.5018, r_ankle_roll: -0.0917}
- beat: 15.5
  pose: {head_pan: 0.0008, head_tilt: -0.0667, l_shoulder_pitch: 0.4192, l_shoulder_roll: 0.0253, l_elbow: 1.4452, r_shoulder_pitch: 1.0595, r_shoulder_roll: 0.2, r_elbow: 0.7236, l_hip_yaw: -0.1139, l_hip_roll: 0.0672,
    l_hip_pitch: 0.7887, l_knee: 0.5564, l_ankle_pitch: -0.0475, l_ankle_roll: 0.0013, r_hip_yaw: -0.0964, r_hip_roll: 0.1602, r_hip_pitch: 0.3653, r_knee: 0.6795, r_ankle_pitch: 0.5009, r_ankle_roll: -0.0934}
- beat: 15.625
  pose: {head_pan: -0.0016, head_tilt: -0.0659, l_shoulder_pitch: 0.419, l_shoulder_roll: 0.0219, l_elbow: 1.4437, r_shoulder_pitch: 1.0573, r_shoulder_roll: 0.2, r_elbow: 0.7279, l_hip_yaw: -0.1128, l_hip_roll: 0.0754,
    l_hip_pitch: 0.7874, l_knee: 0.5677, l_ankle_pitch: -0.0399, l_ankle_roll: -0.0015, r_hip_yaw: -0.0957, r_hip_roll: 0.1682, r_hip_pitch: 0.3532, r_knee: 0.6693, r_ankle_pitch: 0.498, r_ankle_roll: -0.0958}
- beat: 15.75
  pose: {head_pan: -0.0011, head_tilt: -0.0613, l_shoulder_pitch: 0.4124, l_shoulder_roll: 0.0238, l_elbow: 1.453, r_shoulder_pitch: 1.0592, r_shoulder_roll: 0.2, r_elbow: 0.7322, l_hip_yaw: -0.107, l_hip_roll: 0.0804,
    l_hip_pitch: 0.7847, l_knee: 0.5788, l_ankle_pitch: -0.0312, l_ankle_roll: -0.0031, r_hip_yaw: -0.0904, r_hip_roll: 0.1732, r_hip_pitch: 0.342, r_knee: 0.6602, r_ankle_pitch: 0.4949, r_ankle_roll: -0.0974}
- beat: 15.875
  pose: {head_pan: 0.0012, head_tilt: -0.0542, l_shoulder_pitch: 0.4051, l_shoulder_roll: 0.0268, l_elbow: 1.4698, r_shoulder_pitch: 1.0668, r_shoulder_roll: 0.2, r_elbow: 0.7385, l_hip_yaw: -0.0981, l_hip_roll: 0.0794,
    l_hip_pitch: 0.7801, l_knee: 0.5861, l_ankle_pitch: -0.0239, l_ankle_roll: -0.0025, r_hip_yaw: -0.0819, r_hip_roll: 0.1726, r_hip_pitch: 0.3346, r_knee: 0.6556, r_ankle_pitch: 0.4931, r_ankle_roll: -0.0971}
- beat: 16
  pose: {head_pan: 0.0036, head_tilt: -0.0475, l_shoulder_pitch: 0.4025, l_shoulder_roll: 0.0283, l_elbow: 1.4859, r_shoulder_pitch: 1.0773, r_shoulder_roll: 0.2, r_elbow: 0.744, l_hip_yaw: -0.0893, l_hip_roll: 0.0744,
    l_hip_pitch: 0.7754, l_knee: 0.5887, l_ankle_pitch: -0.0197, l_ankle_roll: -0.0005, r_hip_yaw: -0.0733, r_hip_roll: 0.1681, r_hip_pitch: 0.3319, r_knee: 0.6556, r_ankle_pitch: 0.4927, r_ankle_roll: -0.0955}
