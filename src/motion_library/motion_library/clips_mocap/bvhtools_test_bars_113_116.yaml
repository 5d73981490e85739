# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_113_116
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 113-116, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0959, head_tilt: -0.183, l_shoulder_pitch: 0.7878, l_shoulder_roll: 0.1013, l_elbow: 1.6264, r_shoulder_pitch: 1.4557, r_shoulder_roll: 0.1374, r_elbow: 1.0231, l_hip_yaw: 0.4917,
    l_hip_roll: 0.0307, l_hip_pitch: 0.6294, l_knee: 0.717, l_ankle_pitch: 0.1755, l_ankle_roll: 0.0146, r_hip_yaw: 0.4964, r_hip_roll: 0.0842, r_hip_pitch: 0.3022, r_knee: 0.6164, r_ankle_pitch: 0.4024,
    r_ankle_roll: -0.0391}
- beat: 0.125
  pose: {head_pan: -0.0972, head_tilt: -0.1836, l_shoulder_pitch: 0.7846, l_shoulder_roll: 0.1061, l_elbow: 1.6345, r_shoulder_pitch: 1.4554, r_shoulder_roll: 0.1443, r_elbow: 1.0234, l_hip_yaw: 0.4941,
    l_hip_roll: 0.0337, l_hip_pitch: 0.6368, l_knee: 0.7179, l_ankle_pitch: 0.1737, l_ankle_roll: 0.0132, r_hip_yaw: 0.4991, r_hip_roll: 0.0867, r_hip_pitch: 0.3079, r_knee: 0.6128, r_ankle_pitch: 0.3978,
    r_ankle_roll: -0.04}
- beat: 0.25
  pose: {head_pan: -0.0992, head_tilt: -0.1851, l_shoulder_pitch: 0.7796, l_shoulder_roll: 0.1136, l_elbow: 1.6459, r_shoulder_pitch: 1.4535, r_shoulder_roll: 0.1545, r_elbow: 1.0241, l_hip_yaw: 0.4981,
    l_hip_roll: 0.0361, l_hip_pitch: 0.6462, l_knee: 0.7178, l_ankle_pitch: 0.1708, l_ankle_roll: 0.012, r_hip_yaw: 0.5033, r_hip_roll: 0.0883, r_hip_pitch: 0.3162, r_knee: 0.6086, r_ankle_pitch: 0.3918,
    r_ankle_roll: -0.0405}
- beat: 0.375
  pose: {head_pan: -0.101, head_tilt: -0.1871, l_shoulder_pitch: 0.7688, l_shoulder_roll: 0.1216, l_elbow: 1.6564, r_shoulder_pitch: 1.4484, r_shoulder_roll: 0.1653, r_elbow: 1.0219, l_hip_yaw: 0.5034,
    l_hip_roll: 0.0349, l_hip_pitch: 0.6518, l_knee: 0.7158, l_ankle_pitch: 0.1681, l_ankle_roll: 0.0119, r_hip_yaw: 0.5088, r_hip_roll: 0.0862, r_hip_pitch: 0.3236, r_knee: 0.6069, r_ankle_pitch: 0.3877,
    r_ankle_roll: -0.0396}
- beat: 0.5
  pose: {head_pan: -0.102, head_tilt: -0.1854, l_shoulder_pitch: 0.759, l_shoulder_roll: 0.1242, l_elbow: 1.6585, r_shoulder_pitch: 1.4451, r_shoulder_roll: 0.1691, r_elbow: 1.0173, l_hip_yaw: 0.5077, l_hip_roll: 0.0282,
    l_hip_pitch: 0.6478, l_knee: 0.7117, l_ankle_pitch: 0.1673, l_ankle_roll: 0.014, r_hip_yaw: 0.513, r_hip_roll: 0.0788, r_hip_pitch: 0.3251, r_knee: 0.6105, r_ankle_pitch: 0.3891, r_ankle_roll: -0.0369}
- beat: 0.625
  pose: {head_pan: -0.1018, head_tilt: -0.1831, l_shoulder_pitch: 0.7606, l_shoulder_roll: 0.1213, l_elbow: 1.6533, r_shoulder_pitch: 1.4426, r_shoulder_roll: 0.1672, r_elbow: 1.0158, l_hip_yaw: 0.5104,
    l_hip_roll: 0.02, l_hip_pitch: 0.6399, l_knee: 0.7071, l_ankle_pitch: 0.1675, l_ankle_roll: 0.0169, r_hip_yaw: 0.5155, r_hip_roll: 0.0703, r_hip_pitch: 0.3235, r_knee: 0.616, r_ankle_pitch: 0.393, r_ankle_roll: -0.0337}
- beat: 0.75
  pose: {head_pan: -0.1006, head_tilt: -0.1828, l_shoulder_pitch: 0.7606, l_shoulder_roll: 0.1177, l_elbow: 1.649, r_shoulder_pitch: 1.4399, r_shoulder_roll: 0.1645, r_elbow: 1.0159, l_hip_yaw: 0.5129,
    l_hip_roll: 0.015, l_hip_pitch: 0.6331, l_knee: 0.7048, l_ankle_pitch: 0.1688, l_ankle_roll: 0.0187, r_hip_yaw: 0.5178, r_hip_roll: 0.0649, r_hip_pitch: 0.3209, r_knee: 0.62, r_ankle_pitch: 0.3963,
    r_ankle_roll: -0.0315}
- beat: 0.875
  pose: {head_pan: -0.0999, head_tilt: -0.1826, l_shoulder_pitch: 0.7586, l_shoulder_roll: 0.115, l_elbow: 1.6469, r_shoulder_pitch: 1.438, r_shoulder_roll: 0.1618, r_elbow: 1.0166, l_hip_yaw: 0.5148, l_hip_roll: 0.0138,
    l_hip_pitch: 0.6295, l_knee: 0.7048, l_ankle_pitch: 0.1703, l_ankle_roll: 0.0191, r_hip_yaw: 0.5195, r_hip_roll: 0.0634, r_hip_pitch: 0.3187, r_knee: 0.6214, r_ankle_pitch: 0.3979, r_ankle_roll: -0.0308}
- beat: 1
  pose: {head_pan: -0.0997, head_tilt: -0.1822, l_shoulder_pitch: 0.7572, l_shoulder_roll: 0.1134, l_elbow: 1.6456, r_shoulder_pitch: 1.437, r_shoulder_roll: 0.16, r_elbow: 1.017, l_hip_yaw: 0.5159, l_hip_roll: 0.0139,
    l_hip_pitch: 0.6279, l_knee: 0.7054, l_ankle_pitch: 0.1714, l_ankle_roll: 0.0191, r_hip_yaw: 0.5206, r_hip_roll: 0.0634, r_hip_pitch: 0.3174, r_knee: 0.6218, r_ankle_pitch: 0.3985, r_ankle_roll: -0.0306}
- beat: 1.125
  pose: {head_pan: -0.0996, head_tilt: -0.1817, l_shoulder_pitch: 0.7564, l_shoulder_roll: 0.112, l_elbow: 1.6438, r_shoulder_pitch: 1.4363, r_shoulder_roll: 0.158, r_elbow: 1.017, l_hip_yaw: 0.5168, l_hip_roll: 0.0154,
    l_hip_pitch: 0.6272, l_knee: 0.7068, l_ankle_pitch: 0.1726, l_ankle_roll: 0.0186, r_hip_yaw: 0.5214, r_hip_roll: 0.0647, r_hip_pitch: 0.316, r_knee: 0.6213, r_ankle_pitch: 0.3986, r_ankle_roll: -0.031}
- beat: 1.25
  pose: {head_pan: -0.0995, head_tilt: -0.1806, l_shoulder_pitch: 0.7566, l_shoulder_roll: 0.1097, l_elbow: 1.6396, r_shoulder_pitch: 1.4355, r_shoulder_roll: 0.1543, r_elbow: 1.0161, l_hip_yaw: 0.5177,
    l_hip_roll: 0.0198, l_hip_pitch: 0.6275, l_knee: 0.7102, l_ankle_pitch: 0.1748, l_ankle_roll: 0.0171, r_hip_yaw: 0.5222, r_hip_roll: 0.0689, r_hip_pitch: 0.3136, r_knee: 0.6194, r_ankle_pitch: 0.398,
    r_ankle_roll: -0.0322}
- beat: 1.375
  pose: {head_pan: -0.099, head_tilt: -0.1788, l_shoulder_pitch: 0.762, l_shoulder_roll: 0.1062, l_elbow: 1.6291, r_shoulder_pitch: 1.4335, r_shoulder_roll: 0.1475, r_elbow: 1.0129, l_hip_yaw: 0.5151, l_hip_roll: 0.0311,
    l_hip_pitch: 0.6323, l_knee: 0.7179, l_ankle_pitch: 0.1777, l_ankle_roll: 0.0134, r_hip_yaw: 0.5197, r_hip_roll: 0.0805, r_hip_pitch: 0.3105, r_knee: 0.6135, r_ankle_pitch: 0.3955, r_ankle_roll: -0.0362}
- beat: 1.5
  pose: {head_pan: -0.097, head_tilt: -0.1783, l_shoulder_pitch: 0.7658, l_shoulder_roll: 0.1041, l_elbow: 1.6188, r_shoulder_pitch: 1.423, r_shoulder_roll: 0.1422, r_elbow: 1.0106, l_hip_yaw: 0.5071, l_hip_roll: 0.0449,
    l_hip_pitch: 0.643, l_knee: 0.7262, l_ankle_pitch: 0.1783, l_ankle_roll: 0.009, r_hip_yaw: 0.512, r_hip_roll: 0.0954, r_hip_pitch: 0.3098, r_knee: 0.6055, r_ankle_pitch: 0.3911, r_ankle_roll: -0.0418}
- beat: 1.625
  pose: {head_pan: -0.0957, head_tilt: -0.1806, l_shoulder_pitch: 0.7548, l_shoulder_roll: 0.1079, l_elbow: 1.623, r_shoulder_pitch: 1.4112, r_shoulder_roll: 0.1438, r_elbow: 1.0116, l_hip_yaw: 0.5003,
    l_hip_roll: 0.0483, l_hip_pitch: 0.6525, l_knee: 0.7268, l_ankle_pitch: 0.1746, l_ankle_roll: 0.0079, r_hip_yaw: 0.5056, r_hip_roll: 0.0999, r_hip_pitch: 0.3148, r_knee: 0.6017, r_ankle_pitch: 0.3876,
    r_ankle_roll: -0.0439}
- beat: 1.75
  pose: {head_pan: -0.0956, head_tilt: -0.1836, l_shoulder_pitch: 0.7451, l_shoulder_roll: 0.1085, l_elbow: 1.6274, r_shoulder_pitch: 1.4083, r_shoulder_roll: 0.1427, r_elbow: 1.0106, l_hip_yaw: 0.4933,
    l_hip_roll: 0.0456, l_hip_pitch: 0.6549, l_knee: 0.7238, l_ankle_pitch: 0.1711, l_ankle_roll: 0.0091, r_hip_yaw: 0.4987, r_hip_roll: 0.0984, r_hip_pitch: 0.3168, r_knee: 0.6024, r_ankle_pitch: 0.3882,
    r_ankle_roll: -0.044}
- beat: 1.875
  pose: {head_pan: -0.0954, head_tilt: -0.1847, l_shoulder_pitch: 0.7408, l_shoulder_roll: 0.1051, l_elbow: 1.6289, r_shoulder_pitch: 1.4099, r_shoulder_roll: 0.14, r_elbow: 1.0096, l_hip_yaw: 0.4857, l_hip_roll: 0.0421,
    l_hip_pitch: 0.6515, l_knee: 0.7214, l_ankle_pitch: 0.17, l_ankle_roll: 0.0107, r_hip_yaw: 0.4911, r_hip_roll: 0.0962, r_hip_pitch: 0.3139, r_knee: 0.6054, r_ankle_pitch: 0.392, r_ankle_roll: -0.0437}
- beat: 2
  pose: {head_pan: -0.0953, head_tilt: -0.185, l_shoulder_pitch: 0.7387, l_shoulder_roll: 0.1019, l_elbow: 1.63, r_shoulder_pitch: 1.4113, r_shoulder_roll: 0.1382, r_elbow: 1.0101, l_hip_yaw: 0.4798, l_hip_roll: 0.0392,
    l_hip_pitch: 0.6474, l_knee: 0.7198, l_ankle_pitch: 0.1699, l_ankle_roll: 0.012, r_hip_yaw: 0.4851, r_hip_roll: 0.0944, r_hip_pitch: 0.3104, r_knee: 0.6082, r_ankle_pitch: 0.3956, r_ankle_roll: -0.0435}
- beat: 2.125
  pose: {head_pan: -0.0952, head_tilt: -0.1851, l_shoulder_pitch: 0.7368, l_shoulder_roll: 0.099, l_elbow: 1.6313, r_shoulder_pitch: 1.4124, r_shoulder_roll: 0.1366, r_elbow: 1.0114, l_hip_yaw: 0.4729,
    l_hip_roll: 0.0361, l_hip_pitch: 0.6422, l_knee: 0.7182, l_ankle_pitch: 0.1699, l_ankle_roll: 0.0133, r_hip_yaw: 0.4782, r_hip_roll: 0.0925, r_hip_pitch: 0.3057, r_knee: 0.6116, r_ankle_pitch: 0.4002,
    r_ankle_roll: -0.0433}
- beat: 2.25
  pose: {head_pan: -0.0955, head_tilt: -0.1854, l_shoulder_pitch: 0.734, l_shoulder_roll: 0.0953, l_elbow: 1.6335, r_shoulder_pitch: 1.4132, r_shoulder_roll: 0.1346, r_elbow: 1.0148, l_hip_yaw: 0.4592,
    l_hip_roll: 0.0306, l_hip_pitch: 0.6317, l_knee: 0.7156, l_ankle_pitch: 0.1706, l_ankle_roll: 0.0157, r_hip_yaw: 0.4643, r_hip_roll: 0.0894, r_hip_pitch: 0.2957, r_knee: 0.618, r_ankle_pitch: 0.4092,
    r_ankle_roll: -0.0432}
- beat: 2.375
  pose: {head_pan: -0.0969, head_tilt: -0.1857, l_shoulder_pitch: 0.7334, l_shoulder_roll: 0.0948, l_elbow: 1.6344, r_shoulder_pitch: 1.412, r_shoulder_roll: 0.133, r_elbow: 1.0192, l_hip_yaw: 0.4323, l_hip_roll: 0.0227,
    l_hip_pitch: 0.6143, l_knee: 0.7126, l_ankle_pitch: 0.1718, l_ankle_roll: 0.0193, r_hip_yaw: 0.4369, r_hip_roll: 0.0858, r_hip_pitch: 0.2768, r_knee: 0.6284, r_ankle_pitch: 0.4253, r_ankle_roll: -0.044}
- beat: 2.5
  pose: {head_pan: -0.0989, head_tilt: -0.1841, l_shoulder_pitch: 0.7394, l_shoulder_roll: 0.0952, l_elbow: 1.6294, r_shoulder_pitch: 1.4111, r_shoulder_roll: 0.1292, r_elbow: 1.0198, l_hip_yaw: 0.3882,
    l_hip_roll: 0.0147, l_hip_pitch: 0.5983, l_knee: 0.7098, l_ankle_pitch: 0.1706, l_ankle_roll: 0.0232, r_hip_yaw: 0.3923, r_hip_roll: 0.0845, r_hip_pitch: 0.2534, r_knee: 0.6393, r_ankle_pitch: 0.445,
    r_ankle_roll: -0.0466}
- beat: 2.625
  pose: {head_pan: -0.0989, head_tilt: -0.1815, l_shoulder_pitch: 0.7431, l_shoulder_roll: 0.0916, l_elbow: 1.6249, r_shoulder_pitch: 1.4113, r_shoulder_roll: 0.1261, r_elbow: 1.0171, l_hip_yaw: 0.3336,
    l_hip_roll: 0.0089, l_hip_pitch: 0.5937, l_knee: 0.706, l_ankle_pitch: 0.1634, l_ankle_roll: 0.0264, r_hip_yaw: 0.3376, r_hip_roll: 0.0857, r_hip_pitch: 0.2362, r_knee: 0.6463, r_ankle_pitch: 0.4614,
    r_ankle_roll: -0.0505}
- beat: 2.75
  pose: {head_pan: -0.0982, head_tilt: -0.1814, l_shoulder_pitch: 0.7372, l_shoulder_roll: 0.0932, l_elbow: 1.6272, r_shoulder_pitch: 1.4079, r_shoulder_roll: 0.1314, r_elbow: 1.0117, l_hip_yaw: 0.285,
    l_hip_roll: 0.0086, l_hip_pitch: 0.5997, l_knee: 0.7031, l_ankle_pitch: 0.1538, l_ankle_roll: 0.027, r_hip_yaw: 0.2892, r_hip_roll: 0.0908, r_hip_pitch: 0.2278, r_knee: 0.6478, r_ankle_pitch: 0.4707,
    r_ankle_roll: -0.0553}
- beat: 2.875
  pose: {head_pan: -0.0978, head_tilt: -0.1824, l_shoulder_pitch: 0.7301, l_shoulder_roll: 0.0963, l_elbow: 1.6305, r_shoulder_pitch: 1.4035, r_shoulder_roll: 0.1361, r_elbow: 1.0082, l_hip_yaw: 0.2518,
    l_hip_roll: 0.0116, l_hip_pitch: 0.607, l_knee: 0.7022, l_ankle_pitch: 0.1468, l_ankle_roll: 0.0261, r_hip_yaw: 0.2562, r_hip_roll: 0.0969, r_hip_pitch: 0.2234, r_knee: 0.6467, r_ankle_pitch: 0.4752,
    r_ankle_roll: -0.0594}
- beat: 3
  pose: {head_pan: -0.0976, head_tilt: -0.183, l_shoulder_pitch: 0.7254, l_shoulder_roll: 0.0987, l_elbow: 1.633, r_shoulder_pitch: 1.3999, r_shoulder_roll: 0.1385, r_elbow: 1.0072, l_hip_yaw: 0.2307, l_hip_roll: 0.015,
    l_hip_pitch: 0.6129, l_knee: 0.7024, l_ankle_pitch: 0.1424, l_ankle_roll: 0.0248, r_hip_yaw: 0.2353, r_hip_roll: 0.1021, r_hip_pitch: 0.2209, r_knee: 0.6451, r_ankle_pitch: 0.4774, r_ankle_roll: -0.0623}
- beat: 3.125
  pose: {head_pan: -0.0976, head_tilt: -0.1836, l_shoulder_pitch: 0.7207, l_shoulder_roll: 0.1013, l_elbow: 1.6357, r_shoulder_pitch: 1.3958, r_shoulder_roll: 0.1407, r_elbow: 1.0068, l_hip_yaw: 0.2089,
    l_hip_roll: 0.0195, l_hip_pitch: 0.6196, l_knee: 0.7029, l_ankle_pitch: 0.1379, l_ankle_roll: 0.0232, r_hip_yaw: 0.2137, r_hip_roll: 0.1082, r_hip_pitch: 0.2184, r_knee: 0.6429, r_ankle_pitch: 0.4793,
    r_ankle_roll: -0.0656}
- beat: 3.25
  pose: {head_pan: -0.0975, head_tilt: -0.1844, l_shoulder_pitch: 0.7136, l_shoulder_roll: 0.1062, l_elbow: 1.6404, r_shoulder_pitch: 1.3873, r_shoulder_roll: 0.1436, r_elbow: 1.0079, l_hip_yaw: 0.1697,
    l_hip_roll: 0.0302, l_hip_pitch: 0.6331, l_knee: 0.7053, l_ankle_pitch: 0.1301, l_ankle_roll: 0.0192, r_hip_yaw: 0.175, r_hip_roll: 0.1213, r_hip_pitch: 0.214, r_knee: 0.6375, r_ankle_pitch: 0.4818,
    r_ankle_roll: -0.072}
- beat: 3.375
  pose: {head_pan: -0.097, head_tilt: -0.1843, l_shoulder_pitch: 0.7044, l_shoulder_roll: 0.1136, l_elbow: 1.6482, r_shoulder_pitch: 1.3721, r_shoulder_roll: 0.1484, r_elbow: 1.0097, l_hip_yaw: 0.1036,
    l_hip_roll: 0.0534, l_hip_pitch: 0.658, l_knee: 0.7117, l_ankle_pitch: 0.1178, l_ankle_roll: 0.0103, r_hip_yaw: 0.1097, r_hip_roll: 0.1472, r_hip_pitch: 0.2058, r_knee: 0.6262, r_ankle_pitch: 0.485,
    r_ankle_roll: -0.0837}
- beat: 3.5
  pose: {head_pan: -0.0952, head_tilt: -0.1803, l_shoulder_pitch: 0.6939, l_shoulder_roll: 0.1174, l_elbow: 1.6632, r_shoulder_pitch: 1.3615, r_shoulder_roll: 0.1574, r_elbow: 1.0116, l_hip_yaw: 0.0191,
    l_hip_roll: 0.0846, l_hip_pitch: 0.6901, l_knee: 0.7171, l_ankle_pitch: 0.1001, l_ankle_roll: -0.0025, r_hip_yaw: 0.0262, r_hip_roll: 0.1795, r_hip_pitch: 0.1974, r_knee: 0.6133, r_ankle_pitch: 0.4899,
    r_ankle_roll: -0.0976}
- beat: 3.625
  pose: {head_pan: -0.0927, head_tilt: -0.1732, l_shoulder_pitch: 0.6866, l_shoulder_roll: 0.1163, l_elbow: 1.6863, r_shoulder_pitch: 1.3665, r_shoulder_roll: 0.1716, r_elbow: 1.0171, l_hip_yaw: -0.057,
    l_hip_roll: 0.1088, l_hip_pitch: 0.7166, l_knee: 0.7138, l_ankle_pitch: 0.08, l_ankle_roll: -0.0134, r_hip_yaw: -0.0491, r_hip_roll: 0.2026, r_hip_pitch: 0.1941, r_knee: 0.6065, r_ankle_pitch: 0.4965,
    r_ankle_roll: -0.1074}
- beat: 3.75
  pose: {head_pan: -0.0914, head_tilt: -0.1719, l_shoulder_pitch: 0.6861, l_shoulder_roll: 0.1193, l_elbow: 1.7024, r_shoulder_pitch: 1.3733, r_shoulder_roll: 0.1854, r_elbow: 1.0209, l_hip_yaw: -0.108,
    l_hip_roll: 0.1254, l_hip_pitch: 0.7305, l_knee: 0.7138, l_ankle_pitch: 0.0695, l_ankle_roll: -0.0214, r_hip_yaw: -0.0999, r_hip_roll: 0.2172, r_hip_pitch: 0.187, r_knee: 0.6023, r_ankle_pitch: 0.5029,
    r_ankle_roll: -0.1134}
- beat: 3.875
  pose: {head_pan: -0.0912, head_tilt: -0.1739, l_shoulder_pitch: 0.6876, l_shoulder_roll: 0.1222, l_elbow: 1.7089, r_shoulder_pitch: 1.3768, r_shoulder_roll: 0.1915, r_elbow: 1.0233, l_hip_yaw: -0.1372,
    l_hip_roll: 0.1361, l_hip_pitch: 0.7357, l_knee: 0.7191, l_ankle_pitch: 0.0678, l_ankle_roll: -0.0265, r_hip_yaw: -0.1293, r_hip_roll: 0.2262, r_hip_pitch: 0.1768, r_knee: 0.5987, r_ankle_pitch: 0.5077,
    r_ankle_roll: -0.117}
- beat: 4
  pose: {head_pan: -0.0911, head_tilt: -0.1757, l_shoulder_pitch: 0.689, l_shoulder_roll: 0.1233, l_elbow: 1.7113, r_shoulder_pitch: 1.3785, r_shoulder_roll: 0.193, r_elbow: 1.0251, l_hip_yaw: -0.1538,
    l_hip_roll: 0.1424, l_hip_pitch: 0.7375, l_knee: 0.7244, l_ankle_pitch: 0.0687, l_ankle_roll: -0.0295, r_hip_yaw: -0.1463, r_hip_roll: 0.2315, r_hip_pitch: 0.1684, r_knee: 0.5962, r_ankle_pitch: 0.5109,
    r_ankle_roll: -0.1189}
- beat: 4.125
  pose: {head_pan: -0.0911, head_tilt: -0.1777, l_shoulder_pitch: 0.6905, l_shoulder_roll: 0.1238, l_elbow: 1.7129, r_shoulder_pitch: 1.3801, r_shoulder_roll: 0.1931, r_elbow: 1.0273, l_hip_yaw: -0.1703,
    l_hip_roll: 0.1487, l_hip_pitch: 0.7386, l_knee: 0.7309, l_ankle_pitch: 0.0706, l_ankle_roll: -0.0325, r_hip_yaw: -0.1632, r_hip_roll: 0.2366, r_hip_pitch: 0.1587, r_knee: 0.5934, r_ankle_pitch: 0.5144,
    r_ankle_roll: -0.1207}
- beat: 4.25
  pose: {head_pan: -0.0904, head_tilt: -0.1807, l_shoulder_pitch: 0.6938, l_shoulder_roll: 0.1222, l_elbow: 1.7134, r_shoulder_pitch: 1.382, r_shoulder_roll: 0.1892, r_elbow: 1.0324, l_hip_yaw: -0.198,
    l_hip_roll: 0.1585, l_hip_pitch: 0.7384, l_knee: 0.7448, l_ankle_pitch: 0.0765, l_ankle_roll: -0.0373, r_hip_yaw: -0.1918, r_hip_roll: 0.2443, r_hip_pitch: 0.1388, r_knee: 0.5886, r_ankle_pitch: 0.5211,
    r_ankle_roll: -0.1233}
- beat: 4.375
  pose: {head_pan: -0.0877, head_tilt: -0.1831, l_shoulder_pitch: 0.6989, l_shoulder_roll: 0.116, l_elbow: 1.7128, r_shoulder_pitch: 1.3832, r_shoulder_roll: 0.1803, r_elbow: 1.0421, l_hip_yaw: -0.2413,
    l_hip_roll: 0.1718, l_hip_pitch: 0.7361, l_knee: 0.7689, l_ankle_pitch: 0.088, l_ankle_roll: -0.0441, r_hip_yaw: -0.2366, r_hip_roll: 0.2539, r_hip_pitch: 0.1047, r_knee: 0.5814, r_ankle_pitch: 0.5328,
    r_ankle_roll: -0.1262}
- beat: 4.5
  pose: {head_pan: -0.0829, head_tilt: -0.1812, l_shoulder_pitch: 0.7002, l_shoulder_roll: 0.1077, l_elbow: 1.714, r_shoulder_pitch: 1.38, r_shoulder_roll: 0.1723, r_elbow: 1.0537, l_hip_yaw: -0.2946, l_hip_roll: 0.183,
    l_hip_pitch: 0.7322, l_knee: 0.7954, l_ankle_pitch: 0.1006, l_ankle_roll: -0.0508, r_hip_yaw: -0.2916, r_hip_roll: 0.2597, r_hip_pitch: 0.0649, r_knee: 0.575, r_ankle_pitch: 0.5481, r_ankle_roll: -0.1276}
- beat: 4.625
  pose: {head_pan: -0.0775, head_tilt: -0.1765, l_shoulder_pitch: 0.6897, l_shoulder_roll: 0.1046, l_elbow: 1.7194, r_shoulder_pitch: 1.37, r_shoulder_roll: 0.1686, r_elbow: 1.0635, l_hip_yaw: -0.3458,
    l_hip_roll: 0.1844, l_hip_pitch: 0.7272, l_knee: 0.8105, l_ankle_pitch: 0.1069, l_ankle_roll: -0.0541, r_hip_yaw: -0.3441, r_hip_roll: 0.2557, r_hip_pitch: 0.0334, r_knee: 0.5731, r_ankle_pitch: 0.5637,
    r_ankle_roll: -0.1255}
- beat: 4.75
  pose: {head_pan: -0.0735, head_tilt: -0.1715, l_shoulder_pitch: 0.6695, l_shoulder_roll: 0.104, l_elbow: 1.7322, r_shoulder_pitch: 1.3559, r_shoulder_roll: 0.1655, r_elbow: 1.0812, l_hip_yaw: -0.3809,
    l_hip_roll: 0.1756, l_hip_pitch: 0.7213, l_knee: 0.8118, l_ankle_pitch: 0.1066, l_ankle_roll: -0.0528, r_hip_yaw: -0.3798, r_hip_roll: 0.2433, r_hip_pitch: 0.0164, r_knee: 0.5757, r_ankle_pitch: 0.5758,
    r_ankle_roll: -0.1205}
- beat: 4.875
  pose: {head_pan: -0.0718, head_tilt: -0.1682, l_shoulder_pitch: 0.6497, l_shoulder_roll: 0.1046, l_elbow: 1.7496, r_shoulder_pitch: 1.3426, r_shoulder_roll: 0.1628, r_elbow: 1.1049, l_hip_yaw: -0.3968,
    l_hip_roll: 0.1661, l_hip_pitch: 0.7169, l_knee: 0.8083, l_ankle_pitch: 0.1047, l_ankle_roll: -0.05, r_hip_yaw: -0.3959, r_hip_roll: 0.2323, r_hip_pitch: 0.01, r_knee: 0.5789, r_ankle_pitch: 0.5823,
    r_ankle_roll: -0.1162}
- beat: 5
  pose: {head_pan: -0.0711, head_tilt: -0.1662, l_shoulder_pitch: 0.6356, l_shoulder_roll: 0.1053, l_elbow: 1.7636, r_shoulder_pitch: 1.3337, r_shoulder_roll: 0.1611, r_elbow: 1.1234, l_hip_yaw: -0.4032,
    l_hip_roll: 0.1598, l_hip_pitch: 0.7142, l_knee: 0.8054, l_ankle_pitch: 0.1035, l_ankle_roll: -0.048, r_hip_yaw: -0.4024, r_hip_roll: 0.2255, r_hip_pitch: 0.0078, r_knee: 0.5809, r_ankle_pitch: 0.5855,
    r_ankle_roll: -0.1137}
- beat: 5.125
  pose: {head_pan: -0.0708, head_tilt: -0.1642, l_shoulder_pitch: 0.6195, l_shoulder_roll: 0.1063, l_elbow: 1.7821, r_shoulder_pitch: 1.3244, r_shoulder_roll: 0.1595, r_elbow: 1.1466, l_hip_yaw: -0.4061,
    l_hip_roll: 0.1534, l_hip_pitch: 0.7116, l_knee: 0.802, l_ankle_pitch: 0.1023, l_ankle_roll: -0.0456, r_hip_yaw: -0.4053, r_hip_roll: 0.219, r_hip_pitch: 0.0072, r_knee: 0.583, r_ankle_pitch: 0.5878,
    r_ankle_roll: -0.1112}
- beat: 5.25
  pose: {head_pan: -0.071, head_tilt: -0.1606, l_shoulder_pitch: 0.591, l_shoulder_roll: 0.1074, l_elbow: 1.819, r_shoulder_pitch: 1.3099, r_shoulder_roll: 0.1568, r_elbow: 1.1918, l_hip_yaw: -0.4045, l_hip_roll: 0.1434,
    l_hip_pitch: 0.708, l_knee: 0.796, l_ankle_pitch: 0.1005, l_ankle_roll: -0.0414, r_hip_yaw: -0.4037, r_hip_roll: 0.2098, r_hip_pitch: 0.0089, r_knee: 0.5862, r_ankle_pitch: 0.5898, r_ankle_roll: -0.1078}
- beat: 5.375
  pose: {head_pan: -0.0734, head_tilt: -0.1548, l_shoulder_pitch: 0.5514, l_shoulder_roll: 0.106, l_elbow: 1.8865, r_shoulder_pitch: 1.2936, r_shoulder_roll: 0.152, r_elbow: 1.2742, l_hip_yaw: -0.3836,
    l_hip_roll: 0.1338, l_hip_pitch: 0.7053, l_knee: 0.7878, l_ankle_pitch: 0.0994, l_ankle_roll: -0.0359, r_hip_yaw: -0.3824, r_hip_roll: 0.2033, r_hip_pitch: 0.0193, r_knee: 0.5891, r_ankle_pitch: 0.5868,
    r_ankle_roll: -0.1054}
- beat: 5.5
  pose: {head_pan: -0.0786, head_tilt: -0.1509, l_shoulder_pitch: 0.526, l_shoulder_roll: 0.1022, l_elbow: 1.964, r_shoulder_pitch: 1.283, r_shoulder_roll: 0.1456, r_elbow: 1.3728, l_hip_yaw: -0.3327, l_hip_roll: 0.1328,
    l_hip_pitch: 0.7073, l_knee: 0.7817, l_ankle_pitch: 0.101, l_ankle_roll: -0.0318, r_hip_yaw: -0.3306, r_hip_roll: 0.2084, r_hip_pitch: 0.042, r_knee: 0.5888, r_ankle_pitch: 0.5737, r_ankle_roll: -0.1074}
- beat: 5.625
  pose: {head_pan: -0.0834, head_tilt: -0.1518, l_shoulder_pitch: 0.5311, l_shoulder_roll: 0.0994, l_elbow: 2.011, r_shoulder_pitch: 1.2835, r_shoulder_roll: 0.1379, r_elbow: 1.4393, l_hip_yaw: -0.2636,
    l_hip_roll: 0.1358, l_hip_pitch: 0.7133, l_knee: 0.7733, l_ankle_pitch: 0.1012, l_ankle_roll: -0.029, r_hip_yaw: -0.26, r_hip_roll: 0.2179, r_hip_pitch: 0.076, r_knee: 0.5876, r_ankle_pitch: 0.5535,
    r_ankle_roll: -0.1112}
- beat: 5.75
  pose: {head_pan: -0.0848, head_tilt: -0.1524, l_shoulder_pitch: 0.5392, l_shoulder_roll: 0.0964, l_elbow: 2.0291, r_shoulder_pitch: 1.2864, r_shoulder_roll: 0.1289, r_elbow: 1.4743, l_hip_yaw: -0.2072,
    l_hip_roll: 0.1333, l_hip_pitch: 0.719, l_knee: 0.7582, l_ankle_pitch: 0.0958, l_ankle_roll: -0.0252, r_hip_yaw: -0.2021, r_hip_roll: 0.2199, r_hip_pitch: 0.1105, r_knee: 0.5896, r_ankle_pitch: 0.5366,
    r_ankle_roll: -0.112}
- beat: 5.875
  pose: {head_pan: -0.0842, head_tilt: -0.1511, l_shoulder_pitch: 0.5383, l_shoulder_roll: 0.0962, l_elbow: 2.0361, r_shoulder_pitch: 1.2845, r_shoulder_roll: 0.1211, r_elbow: 1.4941, l_hip_yaw: -0.1759,
    l_hip_roll: 0.127, l_hip_pitch: 0.7209, l_knee: 0.7457, l_ankle_pitch: 0.0908, l_ankle_roll: -0.0215, r_hip_yaw: -0.1699, r_hip_roll: 0.2159, r_hip_pitch: 0.1319, r_knee: 0.5931, r_ankle_pitch: 0.5281,
    r_ankle_roll: -0.1106}
- beat: 6
  pose: {head_pan: -0.0835, head_tilt: -0.1496, l_shoulder_pitch: 0.5357, l_shoulder_roll: 0.0965, l_elbow: 2.0401, r_shoulder_pitch: 1.2821, r_shoulder_roll: 0.1155, r_elbow: 1.5066, l_hip_yaw: -0.1597,
    l_hip_roll: 0.1214, l_hip_pitch: 0.7209, l_knee: 0.7376, l_ankle_pitch: 0.0875, l_ankle_roll: -0.0187, r_hip_yaw: -0.1532, r_hip_roll: 0.2114, r_hip_pitch: 0.1436, r_knee: 0.596, r_ankle_pitch: 0.5243,
    r_ankle_roll: -0.109}
- beat: 6.125
  pose: {head_pan: -0.0826, head_tilt: -0.1472, l_shoulder_pitch: 0.5321, l_shoulder_roll: 0.0967, l_elbow: 2.0451, r_shoulder_pitch: 1.2794, r_shoulder_roll: 0.1087, r_elbow: 1.5215, l_hip_yaw: -0.1458,
    l_hip_roll: 0.1137, l_hip_pitch: 0.72, l_knee: 0.7283, l_ankle_pitch: 0.0836, l_ankle_roll: -0.0153, r_hip_yaw: -0.1388, r_hip_roll: 0.2048, r_hip_pitch: 0.1547, r_knee: 0.6001, r_ankle_pitch: 0.5218,
    r_ankle_roll: -0.1066}
- beat: 6.25
  pose: {head_pan: -0.0811, head_tilt: -0.1413, l_shoulder_pitch: 0.5256, l_shoulder_roll: 0.0968, l_elbow: 2.0559, r_shoulder_pitch: 1.2755, r_shoulder_roll: 0.0967, r_elbow: 1.5512, l_hip_yaw: -0.1255,
    l_hip_roll: 0.0981, l_hip_pitch: 0.7174, l_knee: 0.7104, l_ankle_pitch: 0.0758, l_ankle_roll: -0.0087, r_hip_yaw: -0.1177, r_hip_roll: 0.1906, r_hip_pitch: 0.1736, r_knee: 0.609, r_ankle_pitch: 0.5192,
    r_ankle_roll: -0.1016}
- beat: 6.375
  pose: {head_pan: -0.0786, head_tilt: -0.1282, l_shoulder_pitch: 0.5179, l_shoulder_roll: 0.0975, l_elbow: 2.0817, r_shoulder_pitch: 1.2726, r_shoulder_roll: 0.0822, r_elbow: 1.608, l_hip_yaw: -0.0987,
    l_hip_roll: 0.068, l_hip_pitch: 0.7125, l_knee: 0.6771, l_ankle_pitch: 0.06, l_ankle_roll: 0.0033, r_hip_yaw: -0.0895, r_hip_roll: 0.1625, r_hip_pitch: 0.206, r_knee: 0.6278, r_ankle_pitch: 0.5183,
    r_ankle_roll: -0.0916}
- beat: 6.5
  pose: {head_pan: -0.0756, head_tilt: -0.1118, l_shoulder_pitch: 0.5135, l_shoulder_roll: 0.1001, l_elbow: 2.1167, r_shoulder_pitch: 1.2648, r_shoulder_roll: 0.0786, r_elbow: 1.6724, l_hip_yaw: -0.0668,
    l_hip_roll: 0.0282, l_hip_pitch: 0.7082, l_knee: 0.6335, l_ankle_pitch: 0.0384, l_ankle_roll: 0.0185, r_hip_yaw: -0.0558, r_hip_roll: 0.1244, r_hip_pitch: 0.2511, r_knee: 0.6559, r_ankle_pitch: 0.5187,
    r_ankle_roll: -0.0783}
- beat: 6.625
  pose: {head_pan: -0.072, head_tilt: -0.1023, l_shoulder_pitch: 0.5032, l_shoulder_roll: 0.1009, l_elbow: 2.1277, r_shoulder_pitch: 1.2414, r_shoulder_roll: 0.08, r_elbow: 1.696, l_hip_yaw: -0.0343, l_hip_roll: -0.0063,
    l_hip_pitch: 0.7054, l_knee: 0.5992, l_ankle_pitch: 0.0219, l_ankle_roll: 0.0314, r_hip_yaw: -0.0218, r_hip_roll: 0.0908, r_hip_pitch: 0.2921, r_knee: 0.682, r_ankle_pitch: 0.5186, r_ankle_roll: -0.0665}
- beat: 6.75
  pose: {head_pan: -0.0698, head_tilt: -0.0983, l_shoulder_pitch: 0.4866, l_shoulder_roll: 0.1013, l_elbow: 2.1149, r_shoulder_pitch: 1.2245, r_shoulder_roll: 0.0763, r_elbow: 1.6773, l_hip_yaw: -0.0085,
    l_hip_roll: -0.0212, l_hip_pitch: 0.7051, l_knee: 0.5864, l_ankle_pitch: 0.017, l_ankle_roll: 0.0371, r_hip_yaw: 0.0048, r_hip_roll: 0.0761, r_hip_pitch: 0.3133, r_knee: 0.692, r_ankle_pitch: 0.5149,
    r_ankle_roll: -0.061}
- beat: 6.875
  pose: {head_pan: -0.0699, head_tilt: -0.096, l_shoulder_pitch: 0.4775, l_shoulder_roll: 0.1011, l_elbow: 2.1037, r_shoulder_pitch: 1.2186, r_shoulder_roll: 0.0714, r_elbow: 1.6595, l_hip_yaw: 0.0065,
    l_hip_roll: -0.0225, l_hip_pitch: 0.7069, l_knee: 0.5853, l_ankle_pitch: 0.0174, l_ankle_roll: 0.0379, r_hip_yaw: 0.0201, r_hip_roll: 0.0746, r_hip_pitch: 0.3208, r_knee: 0.6915, r_ankle_pitch: 0.51,
    r_ankle_roll: -0.0602}
- beat: 7
  pose: {head_pan: -0.0706, head_tilt: -0.095, l_shoulder_pitch: 0.4742, l_shoulder_roll: 0.1008, l_elbow: 2.0979, r_shoulder_pitch: 1.2152, r_shoulder_roll: 0.0678, r_elbow: 1.6518, l_hip_yaw: 0.0145,
    l_hip_roll: -0.0193, l_hip_pitch: 0.709, l_knee: 0.5878, l_ankle_pitch: 0.0191, l_ankle_roll: 0.037, r_hip_yaw: 0.0283, r_hip_roll: 0.0777, r_hip_pitch: 0.3225, r_knee: 0.6877, r_ankle_pitch: 0.5059,
    r_ankle_roll: -0.061}
- beat: 7.125
  pose: {head_pan: -0.0717, head_tilt: -0.0943, l_shoulder_pitch: 0.4717, l_shoulder_roll: 0.1007, l_elbow: 2.0932, r_shoulder_pitch: 1.2107, r_shoulder_roll: 0.0643, r_elbow: 1.647, l_hip_yaw: 0.0224,
    l_hip_roll: -0.0145, l_hip_pitch: 0.7115, l_knee: 0.5916, l_ankle_pitch: 0.0215, l_ankle_roll: 0.0354, r_hip_yaw: 0.0363, r_hip_roll: 0.0823, r_hip_pitch: 0.3233, r_knee: 0.6826, r_ankle_pitch: 0.5012,
    r_ankle_roll: -0.0624}
- beat: 7.25
  pose: {head_pan: -0.0741, head_tilt: -0.0945, l_shoulder_pitch: 0.47, l_shoulder_roll: 0.1016, l_elbow: 2.0886, r_shoulder_pitch: 1.1992, r_shoulder_roll: 0.0588, r_elbow: 1.6482, l_hip_yaw: 0.0357, l_hip_roll: -0.0021,
    l_hip_pitch: 0.7174, l_knee: 0.6016, l_ankle_pitch: 0.0273, l_ankle_roll: 0.0313, r_hip_yaw: 0.0496, r_hip_roll: 0.0943, r_hip_pitch: 0.3222, r_knee: 0.6703, r_ankle_pitch: 0.4918, r_ankle_roll: -0.0661}
- beat: 7.375
  pose: {head_pan: -0.078, head_tilt: -0.0978, l_shoulder_pitch: 0.4714, l_shoulder_roll: 0.1058, l_elbow: 2.0875, r_shoulder_pitch: 1.1728, r_shoulder_roll: 0.051, r_elbow: 1.6691, l_hip_yaw: 0.0583, l_hip_roll: 0.0217,
    l_hip_pitch: 0.7287, l_knee: 0.6211, l_ankle_pitch: 0.0383, l_ankle_roll: 0.0232, r_hip_yaw: 0.0724, r_hip_roll: 0.117, r_hip_pitch: 0.3192, r_knee: 0.6474, r_ankle_pitch: 0.4751, r_ankle_roll: -0.0731}
- beat: 7.5
  pose: {head_pan: -0.0788, head_tilt: -0.1021, l_shoulder_pitch: 0.4759, l_shoulder_roll: 0.1097, l_elbow: 2.0875, r_shoulder_pitch: 1.1427, r_shoulder_roll: 0.0405, r_elbow: 1.7, l_hip_yaw: 0.094, l_hip_roll: 0.0382,
    l_hip_pitch: 0.7362, l_knee: 0.6393, l_ankle_pitch: 0.0514, l_ankle_roll: 0.0177, r_hip_yaw: 0.1081, r_hip_roll: 0.1318, r_hip_pitch: 0.3198, r_knee: 0.6282, r_ankle_pitch: 0.458, r_ankle_roll: -0.077}
- beat: 7.625
  pose: {head_pan: -0.0768, head_tilt: -0.1055, l_shoulder_pitch: 0.4781, l_shoulder_roll: 0.1112, l_elbow: 2.0827, r_shoulder_pitch: 1.1295, r_shoulder_roll: 0.0307, r_elbow: 1.7166, l_hip_yaw: 0.1419,
    l_hip_roll: 0.0311, l_hip_pitch: 0.7257, l_knee: 0.6484, l_ankle_pitch: 0.0667, l_ankle_roll: 0.0204, r_hip_yaw: 0.1553, r_hip_roll: 0.1227, r_hip_pitch: 0.32, r_knee: 0.6247, r_ankle_pitch: 0.4498,
    r_ankle_roll: -0.0722}
- beat: 7.75
  pose: {head_pan: -0.0781, head_tilt: -0.1095, l_shoulder_pitch: 0.4805, l_shoulder_roll: 0.1099, l_elbow: 2.0776, r_shoulder_pitch: 1.126, r_shoulder_roll: 0.0165, r_elbow: 1.7331, l_hip_yaw: 0.1811,
    l_hip_roll: 0.0154, l_hip_pitch: 0.707, l_knee: 0.6516, l_ankle_pitch: 0.0802, l_ankle_roll: 0.026, r_hip_yaw: 0.1934, r_hip_roll: 0.1051, r_hip_pitch: 0.3164, r_knee: 0.6296, r_ankle_pitch: 0.4495,
    r_ankle_roll: -0.0646}
- beat: 7.875
  pose: {head_pan: -0.0801, head_tilt: -0.1122, l_shoulder_pitch: 0.4838, l_shoulder_roll: 0.108, l_elbow: 2.0751, r_shoulder_pitch: 1.1262, r_shoulder_roll: 0.0067, r_elbow: 1.7458, l_hip_yaw: 0.2037,
    l_hip_roll: 0.0032, l_hip_pitch: 0.6928, l_knee: 0.6519, l_ankle_pitch: 0.0882, l_ankle_roll: 0.0302, r_hip_yaw: 0.2152, r_hip_roll: 0.0917, r_hip_pitch: 0.3131, r_knee: 0.635, r_ankle_pitch: 0.4515,
    r_ankle_roll: -0.059}
- beat: 8
  pose: {head_pan: -0.0815, head_tilt: -0.1138, l_shoulder_pitch: 0.4872, l_shoulder_roll: 0.1071, l_elbow: 2.0738, r_shoulder_pitch: 1.1273, r_shoulder_roll: 0.0021, r_elbow: 1.753, l_hip_yaw: 0.2159,
    l_hip_roll: -0.0043, l_hip_pitch: 0.6841, l_knee: 0.6515, l_ankle_pitch: 0.0924, l_ankle_roll: 0.0328, r_hip_yaw: 0.227, r_hip_roll: 0.0834, r_hip_pitch: 0.3111, r_knee: 0.6388, r_ankle_pitch: 0.4532,
    r_ankle_roll: -0.0556}
- beat: 8.125
  pose: {head_pan: -0.083, head_tilt: -0.1154, l_shoulder_pitch: 0.4915, l_shoulder_roll: 0.1065, l_elbow: 2.0724, r_shoulder_pitch: 1.1287, r_shoulder_roll: -0.0015, r_elbow: 1.7597, l_hip_yaw: 0.2275,
    l_hip_roll: -0.0119, l_hip_pitch: 0.6754, l_knee: 0.6507, l_ankle_pitch: 0.0964, l_ankle_roll: 0.0354, r_hip_yaw: 0.2381, r_hip_roll: 0.075, r_hip_pitch: 0.3091, r_knee: 0.6429, r_ankle_pitch: 0.4552,
    r_ankle_roll: -0.0522}
- beat: 8.25
  pose: {head_pan: -0.0857, head_tilt: -0.1177, l_shoulder_pitch: 0.5017, l_shoulder_roll: 0.107, l_elbow: 2.0703, r_shoulder_pitch: 1.1313, r_shoulder_roll: -0.0043, r_elbow: 1.7691, l_hip_yaw: 0.2447,
    l_hip_roll: -0.0244, l_hip_pitch: 0.6616, l_knee: 0.6484, l_ankle_pitch: 0.1018, l_ankle_roll: 0.0395, r_hip_yaw: 0.2546, r_hip_roll: 0.0612, r_hip_pitch: 0.3065, r_knee: 0.6503, r_ankle_pitch: 0.459,
    r_ankle_roll: -0.0467}
- beat: 8.375
  pose: {head_pan: -0.0898, head_tilt: -0.1202, l_shoulder_pitch: 0.5212, l_shoulder_roll: 0.1091, l_elbow: 2.067, r_shoulder_pitch: 1.133, r_shoulder_roll: -0.0044, r_elbow: 1.7815, l_hip_yaw: 0.2658,
    l_hip_roll: -0.0428, l_hip_pitch: 0.6428, l_knee: 0.6433, l_ankle_pitch: 0.1075, l_ankle_roll: 0.0456, r_hip_yaw: 0.2748, r_hip_roll: 0.0411, r_hip_pitch: 0.304, r_knee: 0.6621, r_ankle_pitch: 0.4652,
    r_ankle_roll: -0.0388}
- beat: 8.5
  pose: {head_pan: -0.0934, head_tilt: -0.1223, l_shoulder_pitch: 0.5409, l_shoulder_roll: 0.1136, l_elbow: 2.0582, r_shoulder_pitch: 1.1263, r_shoulder_roll: -0.005, r_elbow: 1.7917, l_hip_yaw: 0.2796,
    l_hip_roll: -0.0597, l_hip_pitch: 0.6252, l_knee: 0.6379, l_ankle_pitch: 0.1117, l_ankle_roll: 0.0511, r_hip_yaw: 0.2878, r_hip_roll: 0.0229, r_hip_pitch: 0.3003, r_knee: 0.6743, r_ankle_pitch: 0.4729,
    r_ankle_roll: -0.0319}
- beat: 8.625
  pose: {head_pan: -0.0946, head_tilt: -0.1266, l_shoulder_pitch: 0.5418, l_shoulder_roll: 0.1201, l_elbow: 2.0486, r_shoulder_pitch: 1.1121, r_shoulder_roll: -0.0071, r_elbow: 1.7926, l_hip_yaw: 0.2792,
    l_hip_roll: -0.0666, l_hip_pitch: 0.6101, l_knee: 0.6394, l_ankle_pitch: 0.1178, l_ankle_roll: 0.0535, r_hip_yaw: 0.2865, r_hip_roll: 0.0162, r_hip_pitch: 0.2875, r_knee: 0.6809, r_ankle_pitch: 0.4818,
    r_ankle_roll: -0.0297}
- beat: 8.75
  pose: {head_pan: -0.0945, head_tilt: -0.1305, l_shoulder_pitch: 0.5287, l_shoulder_roll: 0.1205, l_elbow: 2.0463, r_shoulder_pitch: 1.1026, r_shoulder_roll: -0.0122, r_elbow: 1.7928, l_hip_yaw: 0.2657,
    l_hip_roll: -0.0683, l_hip_pitch: 0.6006, l_knee: 0.6424, l_ankle_pitch: 0.1215, l_ankle_roll: 0.0543, r_hip_yaw: 0.2724, r_hip_roll: 0.0159, r_hip_pitch: 0.2732, r_knee: 0.6843, r_ankle_pitch: 0.4906,
    r_ankle_roll: -0.0302}
- beat: 8.875
  pose: {head_pan: -0.0942, head_tilt: -0.1328, l_shoulder_pitch: 0.5184, l_shoulder_roll: 0.1169, l_elbow: 2.0471, r_shoulder_pitch: 1.102, r_shoulder_roll: -0.0181, r_elbow: 1.7955, l_hip_yaw: 0.249,
    l_hip_roll: -0.0697, l_hip_pitch: 0.5984, l_knee: 0.6418, l_ankle_pitch: 0.1201, l_ankle_roll: 0.0551, r_hip_yaw: 0.2555, r_hip_roll: 0.0161, r_hip_pitch: 0.2666, r_knee: 0.6868, r_ankle_pitch: 0.4966,
    r_ankle_roll: -0.0309}
- beat: 9
  pose: {head_pan: -0.094, head_tilt: -0.1339, l_shoulder_pitch: 0.5134, l_shoulder_roll: 0.1136, l_elbow: 2.0476, r_shoulder_pitch: 1.1038, r_shoulder_roll: -0.0224, r_elbow: 1.7977, l_hip_yaw: 0.2358,
    l_hip_roll: -0.0706, l_hip_pitch: 0.599, l_knee: 0.6403, l_ankle_pitch: 0.1174, l_ankle_roll: 0.0557, r_hip_yaw: 0.2424, r_hip_roll: 0.0163, r_hip_pitch: 0.2642, r_knee: 0.6884, r_ankle_pitch: 0.5001,
    r_ankle_roll: -0.0315}
- beat: 9.125
  pose: {head_pan: -0.0936, head_tilt: -0.1349, l_shoulder_pitch: 0.51, l_shoulder_roll: 0.1096, l_elbow: 2.0479, r_shoulder_pitch: 1.1073, r_shoulder_roll: -0.0275, r_elbow: 1.8001, l_hip_yaw: 0.2197,
    l_hip_roll: -0.0713, l_hip_pitch: 0.6013, l_knee: 0.6379, l_ankle_pitch: 0.1132, l_ankle_roll: 0.0562, r_hip_yaw: 0.2265, r_hip_roll: 0.0169, r_hip_pitch: 0.2631, r_knee: 0.6901, r_ankle_pitch: 0.5035,
    r_ankle_roll: -0.0322}
- beat: 9.25
  pose: {head_pan: -0.0929, head_tilt: -0.1359, l_shoulder_pitch: 0.5086, l_shoulder_roll: 0.1019, l_elbow: 2.0468, r_shoulder_pitch: 1.1141, r_shoulder_roll: -0.0371, r_elbow: 1.8035, l_hip_yaw: 0.1865,
    l_hip_roll: -0.0712, l_hip_pitch: 0.6088, l_knee: 0.6323, l_ankle_pitch: 0.1032, l_ankle_roll: 0.0567, r_hip_yaw: 0.1937, r_hip_roll: 0.0193, r_hip_pitch: 0.263, r_knee: 0.6927, r_ankle_pitch: 0.5092,
    r_ankle_roll: -0.0342}
- beat: 9.375
  pose: {head_pan: -0.0906, head_tilt: -0.1361, l_shoulder_pitch: 0.5115, l_shoulder_roll: 0.0912, l_elbow: 2.0434, r_shoulder_pitch: 1.1202, r_shoulder_roll: -0.0499, r_elbow: 1.8053, l_hip_yaw: 0.1232,
    l_hip_roll: -0.0661, l_hip_pitch: 0.6265, l_knee: 0.6228, l_ankle_pitch: 0.0835, l_ankle_roll: 0.0555, r_hip_yaw: 0.1314, r_hip_roll: 0.0281, r_hip_pitch: 0.2644, r_knee: 0.6952, r_ankle_pitch: 0.5178,
    r_ankle_roll: -0.0391}
- beat: 9.5
  pose: {head_pan: -0.0852, head_tilt: -0.1326, l_shoulder_pitch: 0.5084, l_shoulder_roll: 0.088, l_elbow: 2.0443, r_shoulder_pitch: 1.1161, r_shoulder_roll: -0.0505, r_elbow: 1.802, l_hip_yaw: 0.0439,
    l_hip_roll: -0.0521, l_hip_pitch: 0.6496, l_knee: 0.6144, l_ankle_pitch: 0.0607, l_ankle_roll: 0.0504, r_hip_yaw: 0.0532, r_hip_roll: 0.0449, r_hip_pitch: 0.2632, r_knee: 0.6946, r_ankle_pitch: 0.5273,
    r_ankle_roll: -0.047}
- beat: 9.625
  pose: {head_pan: -0.0796, head_tilt: -0.1248, l_shoulder_pitch: 0.5048, l_shoulder_roll: 0.092, l_elbow: 2.0496, r_shoulder_pitch: 1.113, r_shoulder_roll: -0.0413, r_elbow: 1.7993, l_hip_yaw: -0.0188,
    l_hip_roll: -0.0338, l_hip_pitch: 0.6698, l_knee: 0.6106, l_ankle_pitch: 0.0438, l_ankle_roll: 0.0431, r_hip_yaw: -0.0087, r_hip_roll: 0.0638, r_hip_pitch: 0.2604, r_knee: 0.6905, r_ankle_pitch: 0.5333,
    r_ankle_roll: -0.055}
- beat: 9.75
  pose: {head_pan: -0.0773, head_tilt: -0.1211, l_shoulder_pitch: 0.5081, l_shoulder_roll: 0.0934, l_elbow: 2.0526, r_shoulder_pitch: 1.1115, r_shoulder_roll: -0.0361, r_elbow: 1.8014, l_hip_yaw: -0.0526,
    l_hip_roll: -0.0188, l_hip_pitch: 0.6842, l_knee: 0.6092, l_ankle_pitch: 0.0338, l_ankle_roll: 0.0372, r_hip_yaw: -0.0419, r_hip_roll: 0.0786, r_hip_pitch: 0.2608, r_knee: 0.6858, r_ankle_pitch: 0.5341,
    r_ankle_roll: -0.0607}
- beat: 9.875
  pose: {head_pan: -0.0766, head_tilt: -0.121, l_shoulder_pitch: 0.5095, l_shoulder_roll: 0.093, l_elbow: 2.0537, r_shoulder_pitch: 1.1085, r_shoulder_roll: -0.0344, r_elbow: 1.8038, l_hip_yaw: -0.0658,
    l_hip_roll: -0.0104, l_hip_pitch: 0.6915, l_knee: 0.6092, l_ankle_pitch: 0.0297, l_ankle_roll: 0.034, r_hip_yaw: -0.0548, r_hip_roll: 0.0866, r_hip_pitch: 0.2615, r_knee: 0.6825, r_ankle_pitch: 0.5334,
    r_ankle_roll: -0.0637}
- beat: 10
  pose: {head_pan: -0.0762, head_tilt: -0.1213, l_shoulder_pitch: 0.5096, l_shoulder_roll: 0.0929, l_elbow: 2.0541, r_shoulder_pitch: 1.1062, r_shoulder_roll: -0.0339, r_elbow: 1.8052, l_hip_yaw: -0.0715,
    l_hip_roll: -0.006, l_hip_pitch: 0.695, l_knee: 0.6097, l_ankle_pitch: 0.0281, l_ankle_roll: 0.0323, r_hip_yaw: -0.0604, r_hip_roll: 0.0909, r_hip_pitch: 0.2616, r_knee: 0.6805, r_ankle_pitch: 0.5327,
    r_ankle_roll: -0.0652}
- beat: 10.125
  pose: {head_pan: -0.0756, head_tilt: -0.1218, l_shoulder_pitch: 0.5098, l_shoulder_roll: 0.0933, l_elbow: 2.0538, r_shoulder_pitch: 1.1038, r_shoulder_roll: -0.0342, r_elbow: 1.8062, l_hip_yaw: -0.0748,
    l_hip_roll: -0.0018, l_hip_pitch: 0.6975, l_knee: 0.6113, l_ankle_pitch: 0.0278, l_ankle_roll: 0.0308, r_hip_yaw: -0.0637, r_hip_roll: 0.095, r_hip_pitch: 0.2608, r_knee: 0.678, r_ankle_pitch: 0.5317,
    r_ankle_roll: -0.0666}
- beat: 10.25
  pose: {head_pan: -0.0743, head_tilt: -0.1223, l_shoulder_pitch: 0.5123, l_shoulder_roll: 0.0949, l_elbow: 2.0521, r_shoulder_pitch: 1.1005, r_shoulder_roll: -0.0352, r_elbow: 1.807, l_hip_yaw: -0.0782,
    l_hip_roll: 0.0059, l_hip_pitch: 0.7011, l_knee: 0.6157, l_ankle_pitch: 0.0289, l_ankle_roll: 0.028, r_hip_yaw: -0.0671, r_hip_roll: 0.1025, r_hip_pitch: 0.2581, r_knee: 0.6727, r_ankle_pitch: 0.5295,
    r_ankle_roll: -0.0692}
- beat: 10.375
  pose: {head_pan: -0.0721, head_tilt: -0.1225, l_shoulder_pitch: 0.5229, l_shoulder_roll: 0.0983, l_elbow: 2.0471, r_shoulder_pitch: 1.0954, r_shoulder_roll: -0.0368, r_elbow: 1.8064, l_hip_yaw: -0.0772,
    l_hip_roll: 0.0218, l_hip_pitch: 0.7062, l_knee: 0.629, l_ankle_pitch: 0.0354, l_ankle_roll: 0.0224, r_hip_yaw: -0.0663, r_hip_roll: 0.1181, r_hip_pitch: 0.2499, r_knee: 0.6601, r_ankle_pitch: 0.5236,
    r_ankle_roll: -0.0745}
- beat: 10.5
  pose: {head_pan: -0.0692, head_tilt: -0.1234, l_shoulder_pitch: 0.5265, l_shoulder_roll: 0.0992, l_elbow: 2.0474, r_shoulder_pitch: 1.0825, r_shoulder_roll: -0.0331, r_elbow: 1.8055, l_hip_yaw: -0.061,
    l_hip_roll: 0.0442, l_hip_pitch: 0.7106, l_knee: 0.654, l_ankle_pitch: 0.0515, l_ankle_roll: 0.0147, r_hip_yaw: -0.0505, r_hip_roll: 0.1402, r_hip_pitch: 0.2364, r_knee: 0.6397, r_ankle_pitch: 0.5124,
    r_ankle_roll: -0.0819}
- beat: 10.625
  pose: {head_pan: -0.0681, head_tilt: -0.1266, l_shoulder_pitch: 0.5207, l_shoulder_roll: 0.0973, l_elbow: 2.0531, r_shoulder_pitch: 1.0802, r_shoulder_roll: -0.0247, r_elbow: 1.8026, l_hip_yaw: -0.0216,
    l_hip_roll: 0.062, l_hip_pitch: 0.7137, l_knee: 0.6783, l_ankle_pitch: 0.0705, l_ankle_roll: 0.0091, r_hip_yaw: -0.0113, r_hip_roll: 0.1578, r_hip_pitch: 0.2313, r_knee: 0.6213, r_ankle_pitch: 0.497,
    r_ankle_roll: -0.0872}
- beat: 10.75
  pose: {head_pan: -0.069, head_tilt: -0.1296, l_shoulder_pitch: 0.5266, l_shoulder_roll: 0.0932, l_elbow: 2.0556, r_shoulder_pitch: 1.0959, r_shoulder_roll: -0.0193, r_elbow: 1.7964, l_hip_yaw: 0.0181,
    l_hip_roll: 0.0638, l_hip_pitch: 0.7148, l_knee: 0.6836, l_ankle_pitch: 0.078, l_ankle_roll: 0.009, r_hip_yaw: 0.0287, r_hip_roll: 0.1592, r_hip_pitch: 0.2412, r_knee: 0.6159, r_ankle_pitch: 0.4851,
    r_ankle_roll: -0.087}
- beat: 10.875
  pose: {head_pan: -0.0702, head_tilt: -0.1316, l_shoulder_pitch: 0.5334, l_shoulder_roll: 0.0902, l_elbow: 2.0557, r_shoulder_pitch: 1.1086, r_shoulder_roll: -0.0162, r_elbow: 1.7918, l_hip_yaw: 0.0422,
    l_hip_roll: 0.0567, l_hip_pitch: 0.7127, l_knee: 0.6792, l_ankle_pitch: 0.0787, l_ankle_roll: 0.0118, r_hip_yaw: 0.053, r_hip_roll: 0.152, r_hip_pitch: 0.2515, r_knee: 0.6183, r_ankle_pitch: 0.4802,
    r_ankle_roll: -0.0841}
- beat: 11
  pose: {head_pan: -0.0713, head_tilt: -0.1327, l_shoulder_pitch: 0.5367, l_shoulder_roll: 0.0893, l_elbow: 2.0557, r_shoulder_pitch: 1.1151, r_shoulder_roll: -0.0145, r_elbow: 1.7899, l_hip_yaw: 0.055,
    l_hip_roll: 0.0502, l_hip_pitch: 0.7099, l_knee: 0.6749, l_ankle_pitch: 0.0785, l_ankle_roll: 0.0142, r_hip_yaw: 0.0659, r_hip_roll: 0.1454, r_hip_pitch: 0.2573, r_knee: 0.6214, r_ankle_pitch: 0.4787,
    r_ankle_roll: -0.0816}
- beat: 11.125
  pose: {head_pan: -0.0727, head_tilt: -0.1336, l_shoulder_pitch: 0.5387, l_shoulder_roll: 0.0893, l_elbow: 2.0563, r_shoulder_pitch: 1.1206, r_shoulder_roll: -0.0128, r_elbow: 1.7887, l_hip_yaw: 0.0663,
    l_hip_roll: 0.0429, l_hip_pitch: 0.7064, l_knee: 0.6705, l_ankle_pitch: 0.0783, l_ankle_roll: 0.0169, r_hip_yaw: 0.0773, r_hip_roll: 0.138, r_hip_pitch: 0.2622, r_knee: 0.6251, r_ankle_pitch: 0.4781,
    r_ankle_roll: -0.0788}
- beat: 11.25
  pose: {head_pan: -0.0755, head_tilt: -0.1346, l_shoulder_pitch: 0.5395, l_shoulder_roll: 0.0906, l_elbow: 2.0584, r_shoulder_pitch: 1.1285, r_shoulder_roll: -0.0099, r_elbow: 1.7882, l_hip_yaw: 0.0821,
    l_hip_roll: 0.03, l_hip_pitch: 0.6991, l_knee: 0.6633, l_ankle_pitch: 0.0782, l_ankle_roll: 0.0215, r_hip_yaw: 0.093, r_hip_roll: 0.125, r_hip_pitch: 0.2681, r_knee: 0.632, r_ankle_pitch: 0.4787, r_ankle_roll: -0.0741}
- beat: 11.375
  pose: {head_pan: -0.0803, head_tilt: -0.1343, l_shoulder_pitch: 0.5369, l_shoulder_roll: 0.0923, l_elbow: 2.0633, r_shoulder_pitch: 1.14, r_shoulder_roll: -0.0048, r_elbow: 1.7881, l_hip_yaw: 0.0959,
    l_hip_roll: 0.0123, l_hip_pitch: 0.6876, l_knee: 0.6543, l_ankle_pitch: 0.0783, l_ankle_roll: 0.0277, r_hip_yaw: 0.1066, r_hip_roll: 0.1073, r_hip_pitch: 0.2719, r_knee: 0.6423, r_ankle_pitch: 0.4826,
    r_ankle_roll: -0.0678}
- beat: 11.5
  pose: {head_pan: -0.0845, head_tilt: -0.1315, l_shoulder_pitch: 0.537, l_shoulder_roll: 0.0875, l_elbow: 2.0661, r_shoulder_pitch: 1.1521, r_shoulder_roll: -0.0, r_elbow: 1.7853, l_hip_yaw: 0.091, l_hip_roll: -0.0007,
    l_hip_pitch: 0.68, l_knee: 0.6456, l_ankle_pitch: 0.0749, l_ankle_roll: 0.0323, r_hip_yaw: 0.1015, r_hip_roll: 0.0947, r_hip_pitch: 0.2724, r_knee: 0.6521, r_ankle_pitch: 0.4895, r_ankle_roll: -0.0637}
- beat: 11.625
  pose: {head_pan: -0.0849, head_tilt: -0.1262, l_shoulder_pitch: 0.5422, l_shoulder_roll: 0.0846, l_elbow: 2.0664, r_shoulder_pitch: 1.1637, r_shoulder_roll: 0.0085, r_elbow: 1.7733, l_hip_yaw: 0.0661,
    l_hip_roll: -0.0067, l_hip_pitch: 0.6797, l_knee: 0.6366, l_ankle_pitch: 0.0662, l_ankle_roll: 0.0341, r_hip_yaw: 0.0767, r_hip_roll: 0.0896, r_hip_pitch: 0.2719, r_knee: 0.6601, r_ankle_pitch: 0.498,
    r_ankle_roll: -0.0627}
- beat: 11.75
  pose: {head_pan: -0.0851, head_tilt: -0.1233, l_shoulder_pitch: 0.5462, l_shoulder_roll: 0.0886, l_elbow: 2.067, r_shoulder_pitch: 1.1764, r_shoulder_roll: 0.0257, r_elbow: 1.7531, l_hip_yaw: 0.0397,
    l_hip_roll: -0.0076, l_hip_pitch: 0.6811, l_knee: 0.6313, l_ankle_pitch: 0.0591, l_ankle_roll: 0.0339, r_hip_yaw: 0.0503, r_hip_roll: 0.0893, r_hip_pitch: 0.2688, r_knee: 0.6647, r_ankle_pitch: 0.5052,
    r_ankle_roll: -0.0636}
- beat: 11.875
  pose: {head_pan: -0.0857, head_tilt: -0.1236, l_shoulder_pitch: 0.5449, l_shoulder_roll: 0.0918, l_elbow: 2.068, r_shoulder_pitch: 1.1818, r_shoulder_roll: 0.0396, r_elbow: 1.7385, l_hip_yaw: 0.0212,
    l_hip_roll: -0.0063, l_hip_pitch: 0.6812, l_knee: 0.6308, l_ankle_pitch: 0.0565, l_ankle_roll: 0.033, r_hip_yaw: 0.0316, r_hip_roll: 0.0909, r_hip_pitch: 0.2632, r_knee: 0.6661, r_ankle_pitch: 0.5102,
    r_ankle_roll: -0.0648}
- beat: 12
  pose: {head_pan: -0.086, head_tilt: -0.1246, l_shoulder_pitch: 0.5413, l_shoulder_roll: 0.0932, l_elbow: 2.069, r_shoulder_pitch: 1.1825, r_shoulder_roll: 0.0473, r_elbow: 1.7307, l_hip_yaw: 0.009, l_hip_roll: -0.0051,
    l_hip_pitch: 0.6807, l_knee: 0.6317, l_ankle_pitch: 0.0558, l_ankle_roll: 0.0323, r_hip_yaw: 0.0193, r_hip_roll: 0.0922, r_hip_pitch: 0.2578, r_knee: 0.6664, r_ankle_pitch: 0.5137, r_ankle_roll: -0.0656}
- beat: 12.125
  pose: {head_pan: -0.086, head_tilt: -0.1258, l_shoulder_pitch: 0.5364, l_shoulder_roll: 0.094, l_elbow: 2.0702, r_shoulder_pitch: 1.1819, r_shoulder_roll: 0.0541, r_elbow: 1.7239, l_hip_yaw: -0.004, l_hip_roll: -0.004,
    l_hip_pitch: 0.6799, l_knee: 0.6329, l_ankle_pitch: 0.0553, l_ankle_roll: 0.0316, r_hip_yaw: 0.0061, r_hip_roll: 0.0934, r_hip_pitch: 0.2518, r_knee: 0.6666, r_ankle_pitch: 0.5175, r_ankle_roll: -0.0664}
- beat: 12.25
  pose: {head_pan: -0.0851, head_tilt: -0.128, l_shoulder_pitch: 0.5249, l_shoulder_roll: 0.0928, l_elbow: 2.0725, r_shoulder_pitch: 1.1784, r_shoulder_roll: 0.0611, r_elbow: 1.7161, l_hip_yaw: -0.0285,
    l_hip_roll: -0.0029, l_hip_pitch: 0.6782, l_knee: 0.6345, l_ankle_pitch: 0.0541, l_ankle_roll: 0.0307, r_hip_yaw: -0.0189, r_hip_roll: 0.0945, r_hip_pitch: 0.2407, r_knee: 0.6675, r_ankle_pitch: 0.525,
    r_ankle_roll: -0.0672}
- beat: 12.375
  pose: {head_pan: -0.0819, head_tilt: -0.1294, l_shoulder_pitch: 0.5058, l_shoulder_roll: 0.0841, l_elbow: 2.0753, r_shoulder_pitch: 1.1746, r_shoulder_roll: 0.0602, r_elbow: 1.7132, l_hip_yaw: -0.0716,
    l_hip_roll: -0.0028, l_hip_pitch: 0.6778, l_knee: 0.6325, l_ankle_pitch: 0.0481, l_ankle_roll: 0.0299, r_hip_yaw: -0.0625, r_hip_roll: 0.0941, r_hip_pitch: 0.2276, r_knee: 0.6713, r_ankle_pitch: 0.5375,
    r_ankle_roll: -0.0675}
- beat: 12.5
  pose: {head_pan: -0.0753, head_tilt: -0.1241, l_shoulder_pitch: 0.4934, l_shoulder_roll: 0.0671, l_elbow: 2.0743, r_shoulder_pitch: 1.1741, r_shoulder_roll: 0.0439, r_elbow: 1.7238, l_hip_yaw: -0.1274,
    l_hip_roll: 0.002, l_hip_pitch: 0.6866, l_knee: 0.6241, l_ankle_pitch: 0.0333, l_ankle_roll: 0.0271, r_hip_yaw: -0.1182, r_hip_roll: 0.0971, r_hip_pitch: 0.2228, r_knee: 0.6761, r_ankle_pitch: 0.5495,
    r_ankle_roll: -0.0684}
- beat: 12.625
  pose: {head_pan: -0.0629, head_tilt: -0.1121, l_shoulder_pitch: 0.4938, l_shoulder_roll: 0.0579, l_elbow: 2.0723, r_shoulder_pitch: 1.1604, r_shoulder_roll: 0.0296, r_elbow: 1.7418, l_hip_yaw: -0.1766,
    l_hip_roll: 0.0158, l_hip_pitch: 0.7026, l_knee: 0.6151, l_ankle_pitch: 0.0164, l_ankle_roll: 0.021, r_hip_yaw: -0.1669, r_hip_roll: 0.1083, r_hip_pitch: 0.2262, r_knee: 0.6772, r_ankle_pitch: 0.5555,
    r_ankle_roll: -0.072}
- beat: 12.75
  pose: {head_pan: -0.0466, head_tilt: -0.0979, l_shoulder_pitch: 0.4954, l_shoulder_roll: 0.0548, l_elbow: 2.076, r_shoulder_pitch: 1.1458, r_shoulder_roll: 0.0227, r_elbow: 1.76, l_hip_yaw: -0.206, l_hip_roll: 0.0275,
    l_hip_pitch: 0.7174, l_knee: 0.6042, l_ankle_pitch: 0.0011, l_ankle_roll: 0.0159, r_hip_yaw: -0.1956, r_hip_roll: 0.1178, r_hip_pitch: 0.2372, r_knee: 0.6797, r_ankle_pitch: 0.5575, r_ankle_roll: -0.075}
- beat: 12.875
  pose: {head_pan: -0.0335, head_tilt: -0.0884, l_shoulder_pitch: 0.4984, l_shoulder_roll: 0.0519, l_elbow: 2.0791, r_shoulder_pitch: 1.1403, r_shoulder_roll: 0.0191, r_elbow: 1.7713, l_hip_yaw: -0.2189,
    l_hip_roll: 0.0338, l_hip_pitch: 0.7277, l_knee: 0.5943, l_ankle_pitch: -0.0103, l_ankle_roll: 0.0133, r_hip_yaw: -0.2078, r_hip_roll: 0.123, r_hip_pitch: 0.2498, r_knee: 0.6833, r_ankle_pitch: 0.5575,
    r_ankle_roll: -0.0767}
- beat: 13
  pose: {head_pan: -0.0251, head_tilt: -0.0834, l_shoulder_pitch: 0.501, l_shoulder_roll: 0.0499, l_elbow: 2.0804, r_shoulder_pitch: 1.1384, r_shoulder_roll: 0.0178, r_elbow: 1.7767, l_hip_yaw: -0.224,
    l_hip_roll: 0.037, l_hip_pitch: 0.7341, l_knee: 0.5872, l_ankle_pitch: -0.0176, l_ankle_roll: 0.0119, r_hip_yaw: -0.2124, r_hip_roll: 0.1257, r_hip_pitch: 0.2596, r_knee: 0.6863, r_ankle_pitch: 0.557,
    r_ankle_roll: -0.0775}
- beat: 13.125
  pose: {head_pan: -0.0165, head_tilt: -0.079, l_shoulder_pitch: 0.5041, l_shoulder_roll: 0.0477, l_elbow: 2.0813, r_shoulder_pitch: 1.1371, r_shoulder_roll: 0.0171, r_elbow: 1.7808, l_hip_yaw: -0.2277,
    l_hip_roll: 0.0399, l_hip_pitch: 0.7407, l_knee: 0.5796, l_ankle_pitch: -0.0252, l_ankle_roll: 0.0108, r_hip_yaw: -0.2155, r_hip_roll: 0.1282, r_hip_pitch: 0.2706, r_knee: 0.6898, r_ankle_pitch: 0.5562,
    r_ankle_roll: -0.0784}
- beat: 13.25
  pose: {head_pan: -0.0025, head_tilt: -0.0737, l_shoulder_pitch: 0.5086, l_shoulder_roll: 0.0454, l_elbow: 2.0801, r_shoulder_pitch: 1.1349, r_shoulder_roll: 0.019, r_elbow: 1.7808, l_hip_yaw: -0.2284,
    l_hip_roll: 0.0437, l_hip_pitch: 0.7523, l_knee: 0.5657, l_ankle_pitch: -0.0382, l_ankle_roll: 0.0094, r_hip_yaw: -0.2151, r_hip_roll: 0.1318, r_hip_pitch: 0.2926, r_knee: 0.6967, r_ankle_pitch: 0.5538,
    r_ankle_roll: -0.0797}
- beat: 13.375
  pose: {head_pan: 0.0161, head_tilt: -0.068, l_shoulder_pitch: 0.5112, l_shoulder_roll: 0.0474, l_elbow: 2.0682, r_shoulder_pitch: 1.1284, r_shoulder_roll: 0.029, r_elbow: 1.7578, l_hip_yaw: -0.219, l_hip_roll: 0.0486,
    l_hip_pitch: 0.7699, l_knee: 0.5459, l_ankle_pitch: -0.056, l_ankle_roll: 0.0077, r_hip_yaw: -0.2039, r_hip_roll: 0.137, r_hip_pitch: 0.3285, r_knee: 0.7063, r_ankle_pitch: 0.5471, r_ankle_roll: -0.0819}
- beat: 13.5
  pose: {head_pan: 0.0277, head_tilt: -0.0615, l_shoulder_pitch: 0.5046, l_shoulder_roll: 0.0554, l_elbow: 2.0247, r_shoulder_pitch: 1.112, r_shoulder_roll: 0.048, r_elbow: 1.6826, l_hip_yaw: -0.1929, l_hip_roll: 0.0611,
    l_hip_pitch: 0.7891, l_knee: 0.5365, l_ankle_pitch: -0.0663, l_ankle_roll: 0.0037, r_hip_yaw: -0.1759, r_hip_roll: 0.1505, r_hip_pitch: 0.3602, r_knee: 0.7035, r_ankle_pitch: 0.5314, r_ankle_roll: -0.0873}
- beat: 13.625
  pose: {head_pan: 0.0258, head_tilt: -0.0541, l_shoulder_pitch: 0.4855, l_shoulder_roll: 0.059, l_elbow: 1.9551, r_shoulder_pitch: 1.0866, r_shoulder_roll: 0.0594, r_elbow: 1.5867, l_hip_yaw: -0.1626,
    l_hip_roll: 0.0858, l_hip_pitch: 0.8071, l_knee: 0.5449, l_ankle_pitch: -0.0646, l_ankle_roll: -0.0044, r_hip_yaw: -0.1443, r_hip_roll: 0.1758, r_hip_pitch: 0.3726, r_knee: 0.6816, r_ankle_pitch: 0.509,
    r_ankle_roll: -0.0961}
- beat: 13.75
  pose: {head_pan: 0.0216, head_tilt: -0.051, l_shoulder_pitch: 0.46, l_shoulder_roll: 0.0616, l_elbow: 1.8933, r_shoulder_pitch: 1.0723, r_shoulder_roll: 0.0691, r_elbow: 1.4926, l_hip_yaw: -0.1395, l_hip_roll: 0.1034,
    l_hip_pitch: 0.8178, l_knee: 0.5555, l_ankle_pitch: -0.0595, l_ankle_roll: -0.0101, r_hip_yaw: -0.1206, r_hip_roll: 0.1935, r_hip_pitch: 0.3756, r_knee: 0.6625, r_ankle_pitch: 0.4925, r_ankle_roll: -0.1022}
- beat: 13.875
  pose: {head_pan: 0.0198, head_tilt: -0.05, l_shoulder_pitch: 0.4453, l_shoulder_roll: 0.0629, l_elbow: 1.853, r_shoulder_pitch: 1.0717, r_shoulder_roll: 0.081, r_elbow: 1.4186, l_hip_yaw: -0.1261, l_hip_roll: 0.109,
    l_hip_pitch: 0.8216, l_knee: 0.5601, l_ankle_pitch: -0.0567, l_ankle_roll: -0.012, r_hip_yaw: -0.107, r_hip_roll: 0.1993, r_hip_pitch: 0.3776, r_knee: 0.6549, r_ankle_pitch: 0.4849, r_ankle_roll: -0.1043}
- beat: 14
  pose: {head_pan: 0.0188, head_tilt: -0.0494, l_shoulder_pitch: 0.4383, l_shoulder_roll: 0.063, l_elbow: 1.8287, r_shoulder_pitch: 1.0732, r_shoulder_roll: 0.0901, r_elbow: 1.3712, l_hip_yaw: -0.1188,
    l_hip_roll: 0.1104, l_hip_pitch: 0.8228, l_knee: 0.5617, l_ankle_pitch: -0.0555, l_ankle_roll: -0.0124, r_hip_yaw: -0.0996, r_hip_roll: 0.2009, r_hip_pitch: 0.3791, r_knee: 0.6521, r_ankle_pitch: 0.4815,
    r_ankle_roll: -0.1049}
- beat: 14.125
  pose: {head_pan: 0.0177, head_tilt: -0.0489, l_shoulder_pitch: 0.4329, l_shoulder_roll: 0.0616, l_elbow: 1.8038, r_shoulder_pitch: 1.0755, r_shoulder_roll: 0.1007, r_elbow: 1.3222, l_hip_yaw: -0.1124,
    l_hip_roll: 0.1096, l_hip_pitch: 0.823, l_knee: 0.5622, l_ankle_pitch: -0.0547, l_ankle_roll: -0.0121, r_hip_yaw: -0.093, r_hip_roll: 0.2004, r_hip_pitch: 0.381, r_knee: 0.6511, r_ankle_pitch: 0.4793,
    r_ankle_roll: -0.1049}
- beat: 14.25
  pose: {head_pan: 0.0155, head_tilt: -0.0479, l_shoulder_pitch: 0.4232, l_shoulder_roll: 0.0564, l_elbow: 1.7612, r_shoulder_pitch: 1.0786, r_shoulder_roll: 0.1183, r_elbow: 1.241, l_hip_yaw: -0.103, l_hip_roll: 0.1056,
    l_hip_pitch: 0.8218, l_knee: 0.5615, l_ankle_pitch: -0.0539, l_ankle_roll: -0.0107, r_hip_yaw: -0.0835, r_hip_roll: 0.1969, r_hip_pitch: 0.384, r_knee: 0.652, r_ankle_pitch: 0.4773, r_ankle_roll: -0.1039}
- beat: 14.375
  pose: {head_pan: 0.0122, head_tilt: -0.0451, l_shoulder_pitch: 0.4046, l_shoulder_roll: 0.0441, l_elbow: 1.6971, r_shoulder_pitch: 1.0836, r_shoulder_roll: 0.1404, r_elbow: 1.1277, l_hip_yaw: -0.0921,
    l_hip_roll: 0.0928, l_hip_pitch: 0.8162, l_knee: 0.5571, l_ankle_pitch: -0.0536, l_ankle_roll: -0.006, r_hip_yaw: -0.0726, r_hip_roll: 0.1849, r_hip_pitch: 0.3888, r_knee: 0.659, r_ankle_pitch: 0.4784,
    r_ankle_roll: -0.1002}
- beat: 14.5
  pose: {head_pan: 0.0095, head_tilt: -0.0415, l_shoulder_pitch: 0.4029, l_shoulder_roll: 0.033, l_elbow: 1.6176, r_shoulder_pitch: 1.0973, r_shoulder_roll: 0.1641, r_elbow: 1.0008, l_hip_yaw: -0.0843,
    l_hip_roll: 0.0748, l_hip_pitch: 0.8098, l_knee: 0.5469, l_ankle_pitch: -0.0571, l_ankle_roll: 0.0003, r_hip_yaw: -0.0646, r_hip_roll: 0.168, r_hip_pitch: 0.3982, r_knee: 0.6729, r_ankle_pitch: 0.4827,
    r_ankle_roll: -0.0949}
- beat: 14.625
  pose: {head_pan: 0.0082, head_tilt: -0.0425, l_shoulder_pitch: 0.4512, l_shoulder_roll: 0.0272, l_elbow: 1.5223, r_shoulder_pitch: 1.1084, r_shoulder_roll: 0.1884, r_elbow: 0.8649, l_hip_yaw: -0.0873,
    l_hip_roll: 0.0652, l_hip_pitch: 0.8093, l_knee: 0.5344, l_ankle_pitch: -0.0661, l_ankle_roll: 0.003, r_hip_yaw: -0.0673, r_hip_roll: 0.1586, r_hip_pitch: 0.4108, r_knee: 0.6873, r_ankle_pitch: 0.4874,
    r_ankle_roll: -0.0925}
- beat: 14.75
  pose: {head_pan: 0.0082, head_tilt: -0.0454, l_shoulder_pitch: 0.4873, l_shoulder_roll: 0.0309, l_elbow: 1.4569, r_shoulder_pitch: 1.1086, r_shoulder_roll: 0.1981, r_elbow: 0.7688, l_hip_yaw: -0.0947,
    l_hip_roll: 0.0639, l_hip_pitch: 0.8096, l_knee: 0.5294, l_ankle_pitch: -0.0709, l_ankle_roll: 0.0028, r_hip_yaw: -0.0747, r_hip_roll: 0.1572, r_hip_pitch: 0.4143, r_knee: 0.6936, r_ankle_pitch: 0.4908,
    r_ankle_roll: -0.0926}
- beat: 14.875
  pose: {head_pan: 0.0081, head_tilt: -0.0472, l_shoulder_pitch: 0.4916, l_shoulder_roll: 0.0379, l_elbow: 1.4366, r_shoulder_pitch: 1.1036, r_shoulder_roll: 0.1996, r_elbow: 0.731, l_hip_yaw: -0.0994,
    l_hip_roll: 0.0643, l_hip_pitch: 0.8082, l_knee: 0.5301, l_ankle_pitch: -0.0705, l_ankle_roll: 0.0024, r_hip_yaw: -0.0795, r_hip_roll: 0.1575, r_hip_pitch: 0.4112, r_knee: 0.6943, r_ankle_pitch: 0.4928,
    r_ankle_roll: -0.0929}
- beat: 15
  pose: {head_pan: 0.0081, head_tilt: -0.0483, l_shoulder_pitch: 0.4875, l_shoulder_roll: 0.042, l_elbow: 1.4319, r_shoulder_pitch: 1.0987, r_shoulder_roll: 0.1999, r_elbow: 0.7178, l_hip_yaw: -0.1018,
    l_hip_roll: 0.0642, l_hip_pitch: 0.8066, l_knee: 0.5313, l_ankle_pitch: -0.0694, l_ankle_roll: 0.0022, r_hip_yaw: -0.0821, r_hip_roll: 0.1575, r_hip_pitch: 0.408, r_knee: 0.6941, r_ankle_pitch: 0.4941,
    r_ankle_roll: -0.093}
- beat: 15.125
  pose: {head_pan: 0.0081, head_tilt: -0.0498, l_shoulder_pitch: 0.4788, l_shoulder_roll: 0.0447, l_elbow: 1.432, r_shoulder_pitch: 1.0923, r_shoulder_roll: 0.2, r_elbow: 0.7115, l_hip_yaw: -0.1039, l_hip_roll: 0.0638,
    l_hip_pitch: 0.8045, l_knee: 0.533, l_ankle_pitch: -0.0677, l_ankle_roll: 0.0023, r_hip_yaw: -0.0844, r_hip_roll: 0.1569, r_hip_pitch: 0.4041, r_knee: 0.6936, r_ankle_pitch: 0.4955, r_ankle_roll: -0.0929}
- beat: 15.25
  pose: {head_pan: 0.0079, head_tilt: -0.0532, l_shoulder_pitch: 0.4589, l_shoulder_roll: 0.046, l_elbow: 1.4373, r_shoulder_pitch: 1.0807, r_shoulder_roll: 0.2, r_elbow: 0.7087, l_hip_yaw: -0.107, l_hip_roll: 0.0622,
    l_hip_pitch: 0.8003, l_knee: 0.5365, l_ankle_pitch: -0.064, l_ankle_roll: 0.0028, r_hip_yaw: -0.0879, r_hip_roll: 0.1554, r_hip_pitch: 0.3965, r_knee: 0.6926, r_ankle_pitch: 0.498, r_ankle_roll: -0.0923}
- beat: 15.375
  pose: {head_pan: 0.0062, head_tilt: -0.0607, l_shoulder_pitch: 0.429, l_shoulder_roll: 0.0391, l_elbow: 1.4473, r_shoulder_pitch: 1.067, r_shoulder_roll: 0.2, r_elbow: 0.7137, l_hip_yaw: -0.1106, l_hip_roll: 0.0604,
    l_hip_pitch: 0.7932, l_knee: 0.5434, l_ankle_pitch: -0.057, l_ankle_roll: 0.0035, r_hip_yaw: -0.0922, r_hip_roll: 0.1537, r_hip_pitch: 0.3832, r_knee: 0.6897, r_ankle_pitch: 0.5012, r_ankle_roll: -0.0915}
- beat: 15.5
  pose: {head_pan: 0.0008, head_tilt: -0.0667, l_shoulder_pitch: 0.4192, l_shoulder_roll: 0.0253, l_elbow: 1.4452, r_shoulder_pitch: 1.0595, r_shoulder_roll: 0.2, r_elbow: 0.7236, l_hip_yaw: -0.1139, l_hip_roll: 0.0672,
    l_hip_pitch: 0.7887, l_knee: 0.5564, l_ankle_pitch: -0.0475, l_ankle_roll: 0.0013, r_hip_yaw: -0.0964, r_hip_roll: 0.1602, r_hip_pitch: 0.3653, r_knee: 0.6795, r_ankle_pitch: 0.5009, r_ankle_roll: -0.0934}
- beat: 15.625
  pose: {head_pan: -0.0018, head_tilt: -0.0639, l_shoulder_pitch: 0.4163, l_shoulder_roll: 0.0224, l_elbow: 1.4469, r_shoulder_pitch: 1.0574, r_shoulder_roll: 0.2, r_elbow: 0.7298, l_hip_yaw: -0.1104, l_hip_roll: 0.079,
    l_hip_pitch: 0.7863, l_knee: 0.5741, l_ankle_pitch: -0.0352, l_ankle_roll: -0.0027, r_hip_yaw: -0.0935, r_hip_roll: 0.1718, r_hip_pitch: 0.3467, r_knee: 0.6638, r_ankle_pitch: 0.4962, r_ankle_roll: -0.097}
- beat: 15.75
  pose: {head_pan: 0.0006, head_tilt: -0.0559, l_shoulder_pitch: 0.4064, l_shoulder_roll: 0.0262, l_elbow: 1.4656, r_shoulder_pitch: 1.0646, r_shoulder_roll: 0.2, r_elbow: 0.7369, l_hip_yaw: -0.1003, l_hip_roll: 0.0801,
    l_hip_pitch: 0.7813, l_knee: 0.5849, l_ankle_pitch: -0.0254, l_ankle_roll: -0.0028, r_hip_yaw: -0.084, r_hip_roll: 0.1732, r_hip_pitch: 0.3359, r_knee: 0.6562, r_ankle_pitch: 0.4934, r_ankle_roll: -0.0973}
- beat: 15.875
  pose: {head_pan: 0.0026, head_tilt: -0.0502, l_shoulder_pitch: 0.403, l_shoulder_roll: 0.0279, l_elbow: 1.4794, r_shoulder_pitch: 1.0727, r_shoulder_roll: 0.2, r_elbow: 0.7419, l_hip_yaw: -0.0929, l_hip_roll: 0.0769,
    l_hip_pitch: 0.7774, l_knee: 0.5881, l_ankle_pitch: -0.0212, l_ankle_roll: -0.0015, r_hip_yaw: -0.0769, r_hip_roll: 0.1703, r_hip_pitch: 0.3326, r_knee: 0.6552, r_ankle_pitch: 0.4927, r_ankle_roll: -0.0963}
- beat: 16
  pose: {head_pan: 0.0036, head_tilt: -0.0475, l_shoulder_pitch: 0.4025, l_shoulder_roll: 0.0283, l_elbow: 1.4859, r_shoulder_pitch: 1.0773, r_shoulder_roll: 0.2, r_elbow: 0.744, l_hip_yaw: -0.0893, l_hip_roll: 0.0744,
    l_hip_pitch: 0.7754, l_knee: 0.5887, l_ankle_pitch: -0.0197, l_ankle_roll: -0.0005, r_hip_yaw: -0.0733, r_hip_roll: 0.1681, r_hip_pitch: 0.3319, r_knee: 0.6556, r_ankle_pitch: 0.4927, r_ankle_roll: -0.0955}
