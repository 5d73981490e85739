# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_037_040
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 37-40, feet planted, slowed to 70% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0522, head_tilt: -0.1548, l_shoulder_pitch: 0.8745, l_shoulder_roll: 0.6975, l_elbow: 1.0234, r_shoulder_pitch: 1.6898, r_shoulder_roll: -0.1596, r_elbow: 1.8975, l_hip_yaw: 0.0078,
    l_hip_roll: -0.1447, l_hip_pitch: 0.8566, l_knee: 0.411, l_ankle_pitch: -0.2324, l_ankle_roll: 0.0755, r_hip_yaw: 0.0294, r_hip_roll: -0.0448, r_hip_pitch: 0.4118, r_knee: 0.9283, r_ankle_pitch: 0.7277,
    r_ankle_roll: -0.0267}
- beat: 0.125
  pose: {head_pan: -0.0513, head_tilt: -0.1564, l_shoulder_pitch: 0.858, l_shoulder_roll: 0.6879, l_elbow: 1.0342, r_shoulder_pitch: 1.6894, r_shoulder_roll: -0.1815, r_elbow: 1.9157, l_hip_yaw: 0.0096,
    l_hip_roll: -0.1483, l_hip_pitch: 0.8538, l_knee: 0.4122, l_ankle_pitch: -0.23, l_ankle_roll: 0.0772, r_hip_yaw: 0.031, r_hip_roll: -0.0485, r_hip_pitch: 0.4087, r_knee: 0.9276, r_ankle_pitch: 0.7283,
    r_ankle_roll: -0.0248}
- beat: 0.25
  pose: {head_pan: -0.0484, head_tilt: -0.1606, l_shoulder_pitch: 0.8048, l_shoulder_roll: 0.6653, l_elbow: 1.0841, r_shoulder_pitch: 1.6858, r_shoulder_roll: -0.2385, r_elbow: 1.9662, l_hip_yaw: 0.0107,
    l_hip_roll: -0.1562, l_hip_pitch: 0.8446, l_knee: 0.417, l_ankle_pitch: -0.2226, l_ankle_roll: 0.0811, r_hip_yaw: 0.0314, r_hip_roll: -0.0567, r_hip_pitch: 0.3953, r_knee: 0.9229, r_ankle_pitch: 0.7304,
    r_ankle_roll: -0.0206}
- beat: 0.375
  pose: {head_pan: -0.0432, head_tilt: -0.1653, l_shoulder_pitch: 0.7018, l_shoulder_roll: 0.6284, l_elbow: 1.1988, r_shoulder_pitch: 1.679, r_shoulder_roll: -0.3347, r_elbow: 2.0333, l_hip_yaw: 0.0092,
    l_hip_roll: -0.1713, l_hip_pitch: 0.8234, l_knee: 0.4281, l_ankle_pitch: -0.2063, l_ankle_roll: 0.0881, r_hip_yaw: 0.0281, r_hip_roll: -0.0722, r_hip_pitch: 0.3621, r_knee: 0.9115, r_ankle_pitch: 0.736,
    r_ankle_roll: -0.0127}
- beat: 0.5
  pose: {head_pan: -0.0402, head_tilt: -0.1631, l_shoulder_pitch: 0.6373, l_shoulder_roll: 0.6033, l_elbow: 1.3271, r_shoulder_pitch: 1.6715, r_shoulder_roll: -0.3745, r_elbow: 2.0174, l_hip_yaw: 0.0037,
    l_hip_roll: -0.1897, l_hip_pitch: 0.7961, l_knee: 0.4406, l_ankle_pitch: -0.1885, l_ankle_roll: 0.0956, r_hip_yaw: 0.0204, r_hip_roll: -0.0911, r_hip_pitch: 0.3208, r_knee: 0.9014, r_ankle_pitch: 0.7453,
    r_ankle_roll: -0.0043}
- beat: 0.625
  pose: {head_pan: -0.0412, head_tilt: -0.1551, l_shoulder_pitch: 0.696, l_shoulder_roll: 0.6123, l_elbow: 1.3575, r_shoulder_pitch: 1.6631, r_shoulder_roll: -0.2905, r_elbow: 1.9162, l_hip_yaw: -0.0012,
    l_hip_roll: -0.203, l_hip_pitch: 0.781, l_knee: 0.4438, l_ankle_pitch: -0.1831, l_ankle_roll: 0.0994, r_hip_yaw: 0.0141, r_hip_roll: -0.1048, r_hip_pitch: 0.3039, r_knee: 0.9063, r_ankle_pitch: 0.7542,
    r_ankle_roll: 0.0001}
- beat: 0.75
  pose: {head_pan: -0.0423, head_tilt: -0.1528, l_shoulder_pitch: 0.7561, l_shoulder_roll: 0.6393, l_elbow: 1.2998, r_shoulder_pitch: 1.6561, r_shoulder_roll: -0.202, r_elbow: 1.8598, l_hip_yaw: 0.0101,
    l_hip_roll: -0.2074, l_hip_pitch: 0.7787, l_knee: 0.4426, l_ankle_pitch: -0.1829, l_ankle_roll: 0.0995, r_hip_yaw: 0.0252, r_hip_roll: -0.1096, r_hip_pitch: 0.3094, r_knee: 0.9126, r_ankle_pitch: 0.754,
    r_ankle_roll: 0.0006}
- beat: 0.875
  pose: {head_pan: -0.0429, head_tilt: -0.1568, l_shoulder_pitch: 0.733, l_shoulder_roll: 0.6412, l_elbow: 1.2814, r_shoulder_pitch: 1.66, r_shoulder_roll: -0.1933, r_elbow: 1.8838, l_hip_yaw: 0.033, l_hip_roll: -0.2071,
    l_hip_pitch: 0.7781, l_knee: 0.4445, l_ankle_pitch: -0.1785, l_ankle_roll: 0.0992, r_hip_yaw: 0.0482, r_hip_roll: -0.1098, r_hip_pitch: 0.3148, r_knee: 0.9083, r_ankle_pitch: 0.7462, r_ankle_roll: 0.0008}
- beat: 1
  pose: {head_pan: -0.0439, head_tilt: -0.1613, l_shoulder_pitch: 0.6678, l_shoulder_roll: 0.6161, l_elbow: 1.3177, r_shoulder_pitch: 1.6736, r_shoulder_roll: -0.2389, r_elbow: 1.942, l_hip_yaw: 0.0543,
    l_hip_roll: -0.2057, l_hip_pitch: 0.776, l_knee: 0.449, l_ankle_pitch: -0.1713, l_ankle_roll: 0.0996, r_hip_yaw: 0.0695, r_hip_roll: -0.1089, r_hip_pitch: 0.3137, r_knee: 0.8978, r_ankle_pitch: 0.7375,
    r_ankle_roll: 0.0018}
- beat: 1.125
  pose: {head_pan: -0.0452, head_tilt: -0.1638, l_shoulder_pitch: 0.586, l_shoulder_roll: 0.5775, l_elbow: 1.389, r_shoulder_pitch: 1.6922, r_shoulder_roll: -0.3118, r_elbow: 2.0055, l_hip_yaw: 0.0731,
    l_hip_roll: -0.2048, l_hip_pitch: 0.7714, l_knee: 0.4555, l_ankle_pitch: -0.1618, l_ankle_roll: 0.1007, r_hip_yaw: 0.0881, r_hip_roll: -0.1087, r_hip_pitch: 0.3064, r_knee: 0.8841, r_ankle_pitch: 0.7295,
    r_ankle_roll: 0.0035}
- beat: 1.25
  pose: {head_pan: -0.0467, head_tilt: -0.1627, l_shoulder_pitch: 0.4954, l_shoulder_roll: 0.5379, l_elbow: 1.4914, r_shoulder_pitch: 1.7079, r_shoulder_roll: -0.4005, r_elbow: 2.0549, l_hip_yaw: 0.0917,
    l_hip_roll: -0.2066, l_hip_pitch: 0.7622, l_knee: 0.4641, l_ankle_pitch: -0.149, l_ankle_roll: 0.1029, r_hip_yaw: 0.1061, r_hip_roll: -0.1113, r_hip_pitch: 0.2923, r_knee: 0.8685, r_ankle_pitch: 0.723,
    r_ankle_roll: 0.0066}
- beat: 1.375
  pose: {head_pan: -0.0487, head_tilt: -0.1573, l_shoulder_pitch: 0.4482, l_shoulder_roll: 0.5286, l_elbow: 1.5891, r_shoulder_pitch: 1.7047, r_shoulder_roll: -0.4566, r_elbow: 2.0618, l_hip_yaw: 0.108,
    l_hip_roll: -0.2129, l_hip_pitch: 0.7493, l_knee: 0.472, l_ankle_pitch: -0.1365, l_ankle_roll: 0.106, r_hip_yaw: 0.1215, r_hip_roll: -0.1187, r_hip_pitch: 0.2762, r_knee: 0.8582, r_ankle_pitch: 0.7205,
    r_ankle_roll: 0.0108}
- beat: 1.5
  pose: {head_pan: -0.051, head_tilt: -0.1517, l_shoulder_pitch: 0.5165, l_shoulder_roll: 0.5804, l_elbow: 1.5778, r_shoulder_pitch: 1.6905, r_shoulder_roll: -0.4226, r_elbow: 2.0366, l_hip_yaw: 0.1188,
    l_hip_roll: -0.2174, l_hip_pitch: 0.74, l_knee: 0.4749, l_ankle_pitch: -0.1312, l_ankle_roll: 0.1066, r_hip_yaw: 0.1315, r_hip_roll: -0.1239, r_hip_pitch: 0.2691, r_knee: 0.8582, r_ankle_pitch: 0.7208,
    r_ankle_roll: 0.0122}
- beat: 1.625
  pose: {head_pan: -0.0543, head_tilt: -0.1533, l_shoulder_pitch: 0.6393, l_shoulder_roll: 0.6682, l_elbow: 1.4463, r_shoulder_pitch: 1.6985, r_shoulder_roll: -0.3442, r_elbow: 2.0086, l_hip_yaw: 0.1324,
    l_hip_roll: -0.2124, l_hip_pitch: 0.739, l_knee: 0.4759, l_ankle_pitch: -0.1308, l_ankle_roll: 0.1026, r_hip_yaw: 0.1449, r_hip_roll: -0.1193, r_hip_pitch: 0.2726, r_knee: 0.8584, r_ankle_pitch: 0.7161,
    r_ankle_roll: 0.0087}
- beat: 1.75
  pose: {head_pan: -0.0578, head_tilt: -0.1602, l_shoulder_pitch: 0.7336, l_shoulder_roll: 0.7386, l_elbow: 1.3076, r_shoulder_pitch: 1.7292, r_shoulder_roll: -0.2755, r_elbow: 1.9824, l_hip_yaw: 0.1502,
    l_hip_roll: -0.2053, l_hip_pitch: 0.7418, l_knee: 0.476, l_ankle_pitch: -0.131, l_ankle_roll: 0.098, r_hip_yaw: 0.1628, r_hip_roll: -0.1131, r_hip_pitch: 0.281, r_knee: 0.8565, r_ankle_pitch: 0.7083,
    r_ankle_roll: 0.0049}
- beat: 1.875
  pose: {head_pan: -0.0598, head_tilt: -0.165, l_shoulder_pitch: 0.7872, l_shoulder_roll: 0.7741, l_elbow: 1.2026, r_shoulder_pitch: 1.76, r_shoulder_roll: -0.2323, r_elbow: 1.9676, l_hip_yaw: 0.1645, l_hip_roll: -0.2042,
    l_hip_pitch: 0.745, l_knee: 0.4737, l_ankle_pitch: -0.1325, l_ankle_roll: 0.0963, r_hip_yaw: 0.1773, r_hip_roll: -0.1129, r_hip_pitch: 0.2919, r_knee: 0.8587, r_ankle_pitch: 0.7035, r_ankle_roll: 0.0041}
- beat: 2
  pose: {head_pan: -0.0606, head_tilt: -0.167, l_shoulder_pitch: 0.8073, l_shoulder_roll: 0.7818, l_elbow: 1.1362, r_shoulder_pitch: 1.7829, r_shoulder_roll: -0.2114, r_elbow: 1.9649, l_hip_yaw: 0.1742,
    l_hip_roll: -0.2089, l_hip_pitch: 0.7491, l_knee: 0.4686, l_ankle_pitch: -0.1361, l_ankle_roll: 0.0973, r_hip_yaw: 0.1874, r_hip_roll: -0.1186, r_hip_pitch: 0.3062, r_knee: 0.866, r_ankle_pitch: 0.7019,
    r_ankle_roll: 0.006}
- beat: 2.125
  pose: {head_pan: -0.0611, head_tilt: -0.1677, l_shoulder_pitch: 0.8052, l_shoulder_roll: 0.7728, l_elbow: 1.1097, r_shoulder_pitch: 1.7979, r_shoulder_roll: -0.2052, r_elbow: 1.9705, l_hip_yaw: 0.1812,
    l_hip_roll: -0.2172, l_hip_pitch: 0.7561, l_knee: 0.4606, l_ankle_pitch: -0.1426, l_ankle_roll: 0.1001, r_hip_yaw: 0.195, r_hip_roll: -0.1279, r_hip_pitch: 0.3262, r_knee: 0.8776, r_ankle_pitch: 0.7019,
    r_ankle_roll: 0.0098}
- beat: 2.25
  pose: {head_pan: -0.0616, head_tilt: -0.1683, l_shoulder_pitch: 0.7852, l_shoulder_roll: 0.7514, l_elbow: 1.14, r_shoulder_pitch: 1.802, r_shoulder_roll: -0.2126, r_elbow: 1.9812, l_hip_yaw: 0.1861, l_hip_roll: -0.2264,
    l_hip_pitch: 0.7691, l_knee: 0.4491, l_ankle_pitch: -0.1532, l_ankle_roll: 0.1039, r_hip_yaw: 0.2011, r_hip_roll: -0.1382, r_hip_pitch: 0.3554, r_knee: 0.8929, r_ankle_pitch: 0.7015, r_ankle_roll: 0.0144}
- beat: 2.375
  pose: {head_pan: -0.0609, head_tilt: -0.1687, l_shoulder_pitch: 0.7543, l_shoulder_roll: 0.7223, l_elbow: 1.2326, r_shoulder_pitch: 1.7929, r_shoulder_roll: -0.2287, r_elbow: 1.9906, l_hip_yaw: 0.1882,
    l_hip_roll: -0.2323, l_hip_pitch: 0.7899, l_knee: 0.435, l_ankle_pitch: -0.1684, l_ankle_roll: 0.107, r_hip_yaw: 0.2049, r_hip_roll: -0.1448, r_hip_pitch: 0.3936, r_knee: 0.9091, r_ankle_pitch: 0.6989,
    r_ankle_roll: 0.018}
- beat: 2.5
  pose: {head_pan: -0.0577, head_tilt: -0.1665, l_shoulder_pitch: 0.7243, l_shoulder_roll: 0.6866, l_elbow: 1.3626, r_shoulder_pitch: 1.7774, r_shoulder_roll: -0.2376, r_elbow: 1.9896, l_hip_yaw: 0.1872,
    l_hip_roll: -0.232, l_hip_pitch: 0.8174, l_knee: 0.4201, l_ankle_pitch: -0.1868, l_ankle_roll: 0.1084, r_hip_yaw: 0.206, r_hip_roll: -0.1447, r_hip_pitch: 0.4367, r_knee: 0.9234, r_ankle_pitch: 0.6936,
    r_ankle_roll: 0.0192}
- beat: 2.625
  pose: {head_pan: -0.0545, head_tilt: -0.1627, l_shoulder_pitch: 0.7009, l_shoulder_roll: 0.6411, l_elbow: 1.4809, r_shoulder_pitch: 1.7605, r_shoulder_roll: -0.237, r_elbow: 1.9829, l_hip_yaw: 0.1854,
    l_hip_roll: -0.2292, l_hip_pitch: 0.8428, l_knee: 0.4076, l_ankle_pitch: -0.2032, l_ankle_roll: 0.1088, r_hip_yaw: 0.2061, r_hip_roll: -0.142, r_hip_pitch: 0.4744, r_knee: 0.9344, r_ankle_pitch: 0.6881,
    r_ankle_roll: 0.0192}
- beat: 2.75
  pose: {head_pan: -0.0525, head_tilt: -0.1584, l_shoulder_pitch: 0.6813, l_shoulder_roll: 0.5987, l_elbow: 1.5644, r_shoulder_pitch: 1.7458, r_shoulder_roll: -0.2341, r_elbow: 1.9776, l_hip_yaw: 0.1848,
    l_hip_roll: -0.2269, l_hip_pitch: 0.8602, l_knee: 0.3996, l_ankle_pitch: -0.2141, l_ankle_roll: 0.1091, r_hip_yaw: 0.2069, r_hip_roll: -0.1397, r_hip_pitch: 0.4997, r_knee: 0.9409, r_ankle_pitch: 0.6838,
    r_ankle_roll: 0.0192}
- beat: 2.875
  pose: {head_pan: -0.0514, head_tilt: -0.1541, l_shoulder_pitch: 0.6641, l_shoulder_roll: 0.5646, l_elbow: 1.6223, r_shoulder_pitch: 1.738, r_shoulder_roll: -0.232, r_elbow: 1.9757, l_hip_yaw: 0.185, l_hip_roll: -0.2255,
    l_hip_pitch: 0.8707, l_knee: 0.3949, l_ankle_pitch: -0.2202, l_ankle_roll: 0.1093, r_hip_yaw: 0.208, r_hip_roll: -0.1384, r_hip_pitch: 0.5147, r_knee: 0.9442, r_ankle_pitch: 0.6808, r_ankle_roll: 0.0194}
- beat: 3
  pose: {head_pan: -0.0507, head_tilt: -0.1505, l_shoulder_pitch: 0.6489, l_shoulder_roll: 0.5352, l_elbow: 1.667, r_shoulder_pitch: 1.735, r_shoulder_roll: -0.2314, r_elbow: 1.9759, l_hip_yaw: 0.185, l_hip_roll: -0.2245,
    l_hip_pitch: 0.8764, l_knee: 0.3926, l_ankle_pitch: -0.2234, l_ankle_roll: 0.1096, r_hip_yaw: 0.2084, r_hip_roll: -0.1375, r_hip_pitch: 0.5225, r_knee: 0.9453, r_ankle_pitch: 0.6791, r_ankle_roll: 0.0195}
- beat: 3.125
  pose: {head_pan: -0.0501, head_tilt: -0.1475, l_shoulder_pitch: 0.6347, l_shoulder_roll: 0.5051, l_elbow: 1.7072, r_shoulder_pitch: 1.7334, r_shoulder_roll: -0.2331, r_elbow: 1.9769, l_hip_yaw: 0.1839,
    l_hip_roll: -0.2232, l_hip_pitch: 0.8788, l_knee: 0.392, l_ankle_pitch: -0.2244, l_ankle_roll: 0.1096, r_hip_yaw: 0.2075, r_hip_roll: -0.1361, r_hip_pitch: 0.5245, r_knee: 0.9445, r_ankle_pitch: 0.6782,
    r_ankle_roll: 0.0194}
- beat: 3.25
  pose: {head_pan: -0.0491, head_tilt: -0.1457, l_shoulder_pitch: 0.6212, l_shoulder_roll: 0.4703, l_elbow: 1.7434, r_shoulder_pitch: 1.7287, r_shoulder_roll: -0.2395, r_elbow: 1.9776, l_hip_yaw: 0.18,
    l_hip_roll: -0.2193, l_hip_pitch: 0.8762, l_knee: 0.3946, l_ankle_pitch: -0.2221, l_ankle_roll: 0.1088, r_hip_yaw: 0.2035, r_hip_roll: -0.1316, r_hip_pitch: 0.5162, r_knee: 0.9394, r_ankle_pitch: 0.6784,
    r_ankle_roll: 0.0182}
- beat: 3.375
  pose: {head_pan: -0.0469, head_tilt: -0.1475, l_shoulder_pitch: 0.611, l_shoulder_roll: 0.4341, l_elbow: 1.7617, r_shoulder_pitch: 1.714, r_shoulder_roll: -0.2536, r_elbow: 1.9758, l_hip_yaw: 0.1691,
    l_hip_roll: -0.2072, l_hip_pitch: 0.8636, l_knee: 0.4049, l_ankle_pitch: -0.2131, l_ankle_roll: 0.1051, r_hip_yaw: 0.1915, r_hip_roll: -0.118, r_hip_pitch: 0.4853, r_knee: 0.9232, r_ankle_pitch: 0.6799,
    r_ankle_roll: 0.0132}
- beat: 3.5
  pose: {head_pan: -0.0431, head_tilt: -0.1529, l_shoulder_pitch: 0.6094, l_shoulder_roll: 0.4038, l_elbow: 1.7524, r_shoulder_pitch: 1.6946, r_shoulder_roll: -0.2696, r_elbow: 1.9725, l_hip_yaw: 0.1384,
    l_hip_roll: -0.1779, l_hip_pitch: 0.844, l_knee: 0.4247, l_ankle_pitch: -0.1987, l_ankle_roll: 0.0952, r_hip_yaw: 0.1591, r_hip_roll: -0.0853, r_hip_pitch: 0.426, r_knee: 0.8908, r_ankle_pitch: 0.6825,
    r_ankle_roll: 0.0003}
- beat: 3.625
  pose: {head_pan: -0.0376, head_tilt: -0.1575, l_shoulder_pitch: 0.6152, l_shoulder_roll: 0.3814, l_elbow: 1.7409, r_shoulder_pitch: 1.6875, r_shoulder_roll: -0.2713, r_elbow: 1.9747, l_hip_yaw: 0.0707,
    l_hip_roll: -0.1317, l_hip_pitch: 0.8338, l_knee: 0.444, l_ankle_pitch: -0.1927, l_ankle_roll: 0.0787, r_hip_yaw: 0.09, r_hip_roll: -0.0349, r_hip_pitch: 0.3603, r_knee: 0.8541, r_ankle_pitch: 0.6892,
    r_ankle_roll: -0.0201}
- beat: 3.75
  pose: {head_pan: -0.0313, head_tilt: -0.1585, l_shoulder_pitch: 0.6126, l_shoulder_roll: 0.3651, l_elbow: 1.7505, r_shoulder_pitch: 1.6903, r_shoulder_roll: -0.2567, r_elbow: 1.9847, l_hip_yaw: -0.024,
    l_hip_roll: -0.0825, l_hip_pitch: 0.8398, l_knee: 0.4528, l_ankle_pitch: -0.2017, l_ankle_roll: 0.0599, r_hip_yaw: -0.0055, r_hip_roll: 0.0163, r_hip_pitch: 0.3123, r_knee: 0.8293, r_ankle_pitch: 0.7017,
    r_ankle_roll: -0.0407}
- beat: 3.875
  pose: {head_pan: -0.0265, head_tilt: -0.1581, l_shoulder_pitch: 0.5947, l_shoulder_roll: 0.3573, l_elbow: 1.769, r_shoulder_pitch: 1.6946, r_shoulder_roll: -0.2346, r_elbow: 1.9955, l_hip_yaw: -0.1166,
    l_hip_roll: -0.0403, l_hip_pitch: 0.8541, l_knee: 0.4534, l_ankle_pitch: -0.2178, l_ankle_roll: 0.0424, r_hip_yaw: -0.0986, r_hip_roll: 0.0568, r_hip_pitch: 0.2846, r_knee: 0.8183, r_ankle_pitch: 0.7167,
    r_ankle_roll: -0.0564}
- beat: 4
  pose: {head_pan: -0.0237, head_tilt: -0.158, l_shoulder_pitch: 0.5689, l_shoulder_roll: 0.3558, l_elbow: 1.7819, r_shoulder_pitch: 1.6988, r_shoulder_roll: -0.2139, r_elbow: 2.0025, l_hip_yaw: -0.1941,
    l_hip_roll: -0.0055, l_hip_pitch: 0.8687, l_knee: 0.4513, l_ankle_pitch: -0.2336, l_ankle_roll: 0.0271, r_hip_yaw: -0.1767, r_hip_roll: 0.0878, r_hip_pitch: 0.2678, r_knee: 0.814, r_ankle_pitch: 0.7306,
    r_ankle_roll: -0.0678}
- beat: 4.125
  pose: {head_pan: -0.0223, head_tilt: -0.1584, l_shoulder_pitch: 0.5356, l_shoulder_roll: 0.3574, l_elbow: 1.788, r_shoulder_pitch: 1.7041, r_shoulder_roll: -0.1959, r_elbow: 2.0064, l_hip_yaw: -0.2664,
    l_hip_roll: 0.028, l_hip_pitch: 0.8836, l_knee: 0.4478, l_ankle_pitch: -0.2495, l_ankle_roll: 0.0117, r_hip_yaw: -0.2499, r_hip_roll: 0.1156, r_hip_pitch: 0.2557, r_knee: 0.8128, r_ankle_pitch: 0.7445,
    r_ankle_roll: -0.0774}
- beat: 4.25
  pose: {head_pan: -0.0228, head_tilt: -0.1595, l_shoulder_pitch: 0.4931, l_shoulder_roll: 0.359, l_elbow: 1.785, r_shoulder_pitch: 1.7116, r_shoulder_roll: -0.1831, r_elbow: 2.0069, l_hip_yaw: -0.3422,
    l_hip_roll: 0.0652, l_hip_pitch: 0.9, l_knee: 0.4424, l_ankle_pitch: -0.2673, l_ankle_roll: -0.0058, r_hip_yaw: -0.3268, r_hip_roll: 0.1446, r_hip_pitch: 0.2458, r_knee: 0.8137, r_ankle_pitch: 0.7598,
    r_ankle_roll: -0.0866}
- beat: 4.375
  pose: {head_pan: -0.0257, head_tilt: -0.1614, l_shoulder_pitch: 0.4559, l_shoulder_roll: 0.3548, l_elbow: 1.7689, r_shoulder_pitch: 1.7197, r_shoulder_roll: -0.1834, r_elbow: 2.0017, l_hip_yaw: -0.4109,
    l_hip_roll: 0.1027, l_hip_pitch: 0.9162, l_knee: 0.4339, l_ankle_pitch: -0.286, l_ankle_roll: -0.0237, r_hip_yaw: -0.3969, r_hip_roll: 0.1723, r_hip_pitch: 0.242, r_knee: 0.8186, r_ankle_pitch: 0.7748,
    r_ankle_roll: -0.0946}
- beat: 4.5
  pose: {head_pan: -0.029, head_tilt: -0.1628, l_shoulder_pitch: 0.4433, l_shoulder_roll: 0.3474, l_elbow: 1.7505, r_shoulder_pitch: 1.7244, r_shoulder_roll: -0.185, r_elbow: 1.9911, l_hip_yaw: -0.4572,
    l_hip_roll: 0.1338, l_hip_pitch: 0.9311, l_knee: 0.4233, l_ankle_pitch: -0.3034, l_ankle_roll: -0.0385, r_hip_yaw: -0.4442, r_hip_roll: 0.1955, r_hip_pitch: 0.2489, r_knee: 0.829, r_ankle_pitch: 0.7866,
    r_ankle_roll: -0.1014}
- beat: 4.625
  pose: {head_pan: -0.0303, head_tilt: -0.1626, l_shoulder_pitch: 0.4538, l_shoulder_roll: 0.3409, l_elbow: 1.7441, r_shoulder_pitch: 1.7271, r_shoulder_roll: -0.1766, r_elbow: 1.981, l_hip_yaw: -0.4732,
    l_hip_roll: 0.1498, l_hip_pitch: 0.9422, l_knee: 0.4134, l_ankle_pitch: -0.3157, l_ankle_roll: -0.0459, r_hip_yaw: -0.4603, r_hip_roll: 0.2083, r_hip_pitch: 0.2647, r_knee: 0.8427, r_ankle_pitch: 0.7934,
    r_ankle_roll: -0.1057}
- beat: 4.75
  pose: {head_pan: -0.03, head_tilt: -0.1618, l_shoulder_pitch: 0.4709, l_shoulder_roll: 0.3359, l_elbow: 1.7493, r_shoulder_pitch: 1.7308, r_shoulder_roll: -0.1667, r_elbow: 1.9751, l_hip_yaw: -0.468,
    l_hip_roll: 0.1485, l_hip_pitch: 0.946, l_knee: 0.4086, l_ankle_pitch: -0.3199, l_ankle_roll: -0.0453, r_hip_yaw: -0.4546, r_hip_roll: 0.2079, r_hip_pitch: 0.277, r_knee: 0.8524, r_ankle_pitch: 0.7952,
    r_ankle_roll: -0.1061}
- beat: 4.875
  pose: {head_pan: -0.0296, head_tilt: -0.1623, l_shoulder_pitch: 0.486, l_shoulder_roll: 0.3324, l_elbow: 1.7576, r_shoulder_pitch: 1.7316, r_shoulder_roll: -0.1632, r_elbow: 1.9708, l_hip_yaw: -0.4487,
    l_hip_roll: 0.1352, l_hip_pitch: 0.9404, l_knee: 0.4123, l_ankle_pitch: -0.3136, l_ankle_roll: -0.0389, r_hip_yaw: -0.4348, r_hip_roll: 0.1981, r_hip_pitch: 0.2757, r_knee: 0.8496, r_ankle_pitch: 0.7906,
    r_ankle_roll: -0.1033}
- beat: 5
  pose: {head_pan: -0.0296, head_tilt: -0.1641, l_shoulder_pitch: 0.499, l_shoulder_roll: 0.3297, l_elbow: 1.7636, r_shoulder_pitch: 1.73, r_shoulder_roll: -0.1664, r_elbow: 1.9677, l_hip_yaw: -0.4206,
    l_hip_roll: 0.1173, l_hip_pitch: 0.9289, l_knee: 0.4224, l_ankle_pitch: -0.3, l_ankle_roll: -0.0302, r_hip_yaw: -0.4063, r_hip_roll: 0.185, r_hip_pitch: 0.2644, r_knee: 0.837, r_ankle_pitch: 0.7812,
    r_ankle_roll: -0.0993}
- beat: 5.125
  pose: {head_pan: -0.0306, head_tilt: -0.1675, l_shoulder_pitch: 0.5138, l_shoulder_roll: 0.3274, l_elbow: 1.7657, r_shoulder_pitch: 1.7289, r_shoulder_roll: -0.1775, r_elbow: 1.9663, l_hip_yaw: -0.3786,
    l_hip_roll: 0.0944, l_hip_pitch: 0.9116, l_knee: 0.4388, l_ankle_pitch: -0.2788, l_ankle_roll: -0.0188, r_hip_yaw: -0.3641, r_hip_roll: 0.1683, r_hip_pitch: 0.2454, r_knee: 0.8159, r_ankle_pitch: 0.7664,
    r_ankle_roll: -0.0941}
- beat: 5.25
  pose: {head_pan: -0.0343, head_tilt: -0.1736, l_shoulder_pitch: 0.538, l_shoulder_roll: 0.3263, l_elbow: 1.7593, r_shoulder_pitch: 1.7327, r_shoulder_roll: -0.2006, r_elbow: 1.9672, l_hip_yaw: -0.3082,
    l_hip_roll: 0.0626, l_hip_pitch: 0.8858, l_knee: 0.4634, l_ankle_pitch: -0.2459, l_ankle_roll: -0.0028, r_hip_yaw: -0.2935, r_hip_roll: 0.1452, r_hip_pitch: 0.2202, r_knee: 0.7857, r_ankle_pitch: 0.7434,
    r_ankle_roll: -0.0868}
- beat: 5.375
  pose: {head_pan: -0.0418, head_tilt: -0.1835, l_shoulder_pitch: 0.5837, l_shoulder_roll: 0.33, l_elbow: 1.7387, r_shoulder_pitch: 1.7474, r_shoulder_roll: -0.2348, r_elbow: 1.9697, l_hip_yaw: -0.1969,
    l_hip_roll: 0.022, l_hip_pitch: 0.8541, l_knee: 0.4912, l_ankle_pitch: -0.2041, l_ankle_roll: 0.0173, r_hip_yaw: -0.1821, r_hip_roll: 0.1146, r_hip_pitch: 0.2034, r_knee: 0.7564, r_ankle_pitch: 0.7128,
    r_ankle_roll: -0.0765}
- beat: 5.5
  pose: {head_pan: -0.0496, head_tilt: -0.1935, l_shoulder_pitch: 0.6495, l_shoulder_roll: 0.3429, l_elbow: 1.7222, r_shoulder_pitch: 1.7666, r_shoulder_roll: -0.2637, r_elbow: 1.9717, l_hip_yaw: -0.0633,
    l_hip_roll: -0.0212, l_hip_pitch: 0.8262, l_knee: 0.5066, l_ankle_pitch: -0.1687, l_ankle_roll: 0.0372, r_hip_yaw: -0.0483, r_hip_roll: 0.0777, r_hip_pitch: 0.2142, r_knee: 0.7464, r_ankle_pitch: 0.6835,
    r_ankle_roll: -0.0628}
- beat: 5.625
  pose: {head_pan: -0.0521, head_tilt: -0.1994, l_shoulder_pitch: 0.7042, l_shoulder_roll: 0.3618, l_elbow: 1.7335, r_shoulder_pitch: 1.7758, r_shoulder_roll: -0.2718, r_elbow: 1.9746, l_hip_yaw: 0.0486,
    l_hip_roll: -0.063, l_hip_pitch: 0.8092, l_knee: 0.5026, l_ankle_pitch: -0.1516, l_ankle_roll: 0.054, r_hip_yaw: 0.064, r_hip_roll: 0.036, r_hip_pitch: 0.249, r_knee: 0.7599, r_ankle_pitch: 0.6657,
    r_ankle_roll: -0.0462}
- beat: 5.75
  pose: {head_pan: -0.0514, head_tilt: -0.2012, l_shoulder_pitch: 0.7243, l_shoulder_roll: 0.3751, l_elbow: 1.7535, r_shoulder_pitch: 1.7729, r_shoulder_roll: -0.2689, r_elbow: 1.9823, l_hip_yaw: 0.1189,
    l_hip_roll: -0.0978, l_hip_pitch: 0.8026, l_knee: 0.4906, l_ankle_pitch: -0.1479, l_ankle_roll: 0.0666, r_hip_yaw: 0.1348, r_hip_roll: -0.0016, r_hip_pitch: 0.2863, r_knee: 0.7814, r_ankle_pitch: 0.6584,
    r_ankle_roll: -0.0309}
- beat: 5.875
  pose: {head_pan: -0.0513, head_tilt: -0.2001, l_shoulder_pitch: 0.7246, l_shoulder_roll: 0.3838, l_elbow: 1.7644, r_shoulder_pitch: 1.7691, r_shoulder_roll: -0.2665, r_elbow: 1.9915, l_hip_yaw: 0.1609,
    l_hip_roll: -0.1222, l_hip_pitch: 0.8025, l_knee: 0.4792, l_ankle_pitch: -0.1495, l_ankle_roll: 0.0751, r_hip_yaw: 0.1772, r_hip_roll: -0.0288, r_hip_pitch: 0.3172, r_knee: 0.7993, r_ankle_pitch: 0.6546,
    r_ankle_roll: -0.0197}
- beat: 6
  pose: {head_pan: -0.0522, head_tilt: -0.1973, l_shoulder_pitch: 0.7187, l_shoulder_roll: 0.3926, l_elbow: 1.7644, r_shoulder_pitch: 1.7688, r_shoulder_roll: -0.2658, r_elbow: 1.9992, l_hip_yaw: 0.1869,
    l_hip_roll: -0.1385, l_hip_pitch: 0.8065, l_knee: 0.4695, l_ankle_pitch: -0.1535, l_ankle_roll: 0.0806, r_hip_yaw: 0.2037, r_hip_roll: -0.0474, r_hip_pitch: 0.3432, r_knee: 0.813, r_ankle_pitch: 0.6517,
    r_ankle_roll: -0.012}
- beat: 6.125
  pose: {head_pan: -0.0538, head_tilt: -0.1936, l_shoulder_pitch: 0.7135, l_shoulder_roll: 0.4047, l_elbow: 1.7552, r_shoulder_pitch: 1.7726, r_shoulder_roll: -0.266, r_elbow: 2.0056, l_hip_yaw: 0.2073,
    l_hip_roll: -0.1518, l_hip_pitch: 0.8133, l_knee: 0.4597, l_ankle_pitch: -0.1592, l_ankle_roll: 0.085, r_hip_yaw: 0.2248, r_hip_roll: -0.0628, r_hip_pitch: 0.3694, r_knee: 0.8255, r_ankle_pitch: 0.6486,
    r_ankle_roll: -0.0057}
- beat: 6.25
  pose: {head_pan: -0.0564, head_tilt: -0.1889, l_shoulder_pitch: 0.7127, l_shoulder_roll: 0.4237, l_elbow: 1.733, r_shoulder_pitch: 1.7823, r_shoulder_roll: -0.2669, r_elbow: 2.0117, l_hip_yaw: 0.2251,
    l_hip_roll: -0.1644, l_hip_pitch: 0.8245, l_knee: 0.448, l_ankle_pitch: -0.168, l_ankle_roll: 0.089, r_hip_yaw: 0.2435, r_hip_roll: -0.0775, r_hip_pitch: 0.4011, r_knee: 0.8399, r_ankle_pitch: 0.6451,
    r_ankle_roll: 0.0003}
- beat: 6.375
  pose: {head_pan: -0.0599, head_tilt: -0.1835, l_shoulder_pitch: 0.7194, l_shoulder_roll: 0.4504, l_elbow: 1.6988, r_shoulder_pitch: 1.7972, r_shoulder_roll: -0.2674, r_elbow: 2.0185, l_hip_yaw: 0.2376,
    l_hip_roll: -0.1767, l_hip_pitch: 0.8405, l_knee: 0.4338, l_ankle_pitch: -0.1807, l_ankle_roll: 0.0929, r_hip_yaw: 0.2572, r_hip_roll: -0.0917, r_hip_pitch: 0.4386, r_knee: 0.8574, r_ankle_pitch: 0.6422,
    r_ankle_roll: 0.0057}
- beat: 6.5
  pose: {head_pan: -0.0631, head_tilt: -0.1789, l_shoulder_pitch: 0.728, l_shoulder_roll: 0.4805, l_elbow: 1.6681, r_shoulder_pitch: 1.8109, r_shoulder_roll: -0.2619, r_elbow: 2.0248, l_hip_yaw: 0.24, l_hip_roll: -0.1867,
    l_hip_pitch: 0.8562, l_knee: 0.4208, l_ankle_pitch: -0.1938, l_ankle_roll: 0.0961, r_hip_yaw: 0.2608, r_hip_roll: -0.1026, r_hip_pitch: 0.4716, r_knee: 0.8755, r_ankle_pitch: 0.6425, r_ankle_roll: 0.0095}
- beat: 6.625
  pose: {head_pan: -0.0649, head_tilt: -0.1772, l_shoulder_pitch: 0.7304, l_shoulder_roll: 0.5007, l_elbow: 1.6551, r_shoulder_pitch: 1.8171, r_shoulder_roll: -0.2529, r_elbow: 2.0261, l_hip_yaw: 0.2325,
    l_hip_roll: -0.1913, l_hip_pitch: 0.8635, l_knee: 0.4141, l_ankle_pitch: -0.2013, l_ankle_roll: 0.0975, r_hip_yaw: 0.254, r_hip_roll: -0.1068, r_hip_pitch: 0.4859, r_knee: 0.8875, r_ankle_pitch: 0.6465,
    r_ankle_roll: 0.0103}
- beat: 6.75
  pose: {head_pan: -0.0656, head_tilt: -0.1775, l_shoulder_pitch: 0.7294, l_shoulder_roll: 0.508, l_elbow: 1.6542, r_shoulder_pitch: 1.818, r_shoulder_roll: -0.2501, r_elbow: 2.0238, l_hip_yaw: 0.2188,
    l_hip_roll: -0.1893, l_hip_pitch: 0.8633, l_knee: 0.4136, l_ankle_pitch: -0.2033, l_ankle_roll: 0.0969, r_hip_yaw: 0.2405, r_hip_roll: -0.1034, r_hip_pitch: 0.4825, r_knee: 0.8911, r_ankle_pitch: 0.6519,
    r_ankle_roll: 0.0083}
- beat: 6.875
  pose: {head_pan: -0.0656, head_tilt: -0.1778, l_shoulder_pitch: 0.7287, l_shoulder_roll: 0.5121, l_elbow: 1.6559, r_shoulder_pitch: 1.8183, r_shoulder_roll: -0.2521, r_elbow: 2.0222, l_hip_yaw: 0.2039,
    l_hip_roll: -0.184, l_hip_pitch: 0.8615, l_knee: 0.4149, l_ankle_pitch: -0.2037, l_ankle_roll: 0.0952, r_hip_yaw: 0.2256, r_hip_roll: -0.0964, r_hip_pitch: 0.4741, r_knee: 0.8909, r_ankle_pitch: 0.6566,
    r_ankle_roll: 0.0051}
- beat: 7
  pose: {head_pan: -0.0649, head_tilt: -0.1773, l_shoulder_pitch: 0.7285, l_shoulder_roll: 0.5169, l_elbow: 1.6559, r_shoulder_pitch: 1.8198, r_shoulder_roll: -0.2545, r_elbow: 2.022, l_hip_yaw: 0.1897,
    l_hip_roll: -0.1781, l_hip_pitch: 0.8606, l_knee: 0.416, l_ankle_pitch: -0.2046, l_ankle_roll: 0.0932, r_hip_yaw: 0.2115, r_hip_roll: -0.0892, r_hip_pitch: 0.4666, r_knee: 0.8902, r_ankle_pitch: 0.6606,
    r_ankle_roll: 0.0017}
- beat: 7.125
  pose: {head_pan: -0.0636, head_tilt: -0.1762, l_shoulder_pitch: 0.729, l_shoulder_roll: 0.5233, l_elbow: 1.6532, r_shoulder_pitch: 1.822, r_shoulder_roll: -0.2553, r_elbow: 2.0225, l_hip_yaw: 0.1749,
    l_hip_roll: -0.1718, l_hip_pitch: 0.861, l_knee: 0.4164, l_ankle_pitch: -0.2064, l_ankle_roll: 0.0911, r_hip_yaw: 0.1969, r_hip_roll: -0.0814, r_hip_pitch: 0.4609, r_knee: 0.89, r_ankle_pitch: 0.6645,
    r_ankle_roll: -0.0019}
- beat: 7.25
  pose: {head_pan: -0.062, head_tilt: -0.1744, l_shoulder_pitch: 0.7324, l_shoulder_roll: 0.5324, l_elbow: 1.6457, r_shoulder_pitch: 1.8232, r_shoulder_roll: -0.2537, r_elbow: 2.0237, l_hip_yaw: 0.1573,
    l_hip_roll: -0.1628, l_hip_pitch: 0.8642, l_knee: 0.4157, l_ankle_pitch: -0.2104, l_ankle_roll: 0.0879, r_hip_yaw: 0.1796, r_hip_roll: -0.0708, r_hip_pitch: 0.4576, r_knee: 0.8901, r_ankle_pitch: 0.668,
    r_ankle_roll: -0.0068}
- beat: 7.375
  pose: {head_pan: -0.0612, head_tilt: -0.1719, l_shoulder_pitch: 0.7405, l_shoulder_roll: 0.5427, l_elbow: 1.6344, r_shoulder_pitch: 1.8225, r_shoulder_roll: -0.2499, r_elbow: 2.0251, l_hip_yaw: 0.1365,
    l_hip_roll: -0.1489, l_hip_pitch: 0.872, l_knee: 0.4135, l_ankle_pitch: -0.2175, l_ankle_roll: 0.0829, r_hip_yaw: 0.1596, r_hip_roll: -0.0551, r_hip_pitch: 0.4582, r_knee: 0.8901, r_ankle_pitch: 0.6704,
    r_ankle_roll: -0.0136}
- beat: 7.5
  pose: {head_pan: -0.0615, head_tilt: -0.1689, l_shoulder_pitch: 0.7477, l_shoulder_roll: 0.5476, l_elbow: 1.627, r_shoulder_pitch: 1.8244, r_shoulder_roll: -0.2444, r_elbow: 2.0267, l_hip_yaw: 0.1148,
    l_hip_roll: -0.1318, l_hip_pitch: 0.8844, l_knee: 0.4094, l_ankle_pitch: -0.2277, l_ankle_roll: 0.0769, r_hip_yaw: 0.1389, r_hip_roll: -0.0363, r_hip_pitch: 0.4643, r_knee: 0.8907, r_ankle_pitch: 0.6717,
    r_ankle_roll: -0.0216}
- beat: 7.625
  pose: {head_pan: -0.0625, head_tilt: -0.1669, l_shoulder_pitch: 0.7535, l_shoulder_roll: 0.5455, l_elbow: 1.6252, r_shoulder_pitch: 1.8281, r_shoulder_roll: -0.2396, r_elbow: 2.0285, l_hip_yaw: 0.0939,
    l_hip_roll: -0.1135, l_hip_pitch: 0.8991, l_knee: 0.4042, l_ankle_pitch: -0.2393, l_ankle_roll: 0.0704, r_hip_yaw: 0.1192, r_hip_roll: -0.0167, r_hip_pitch: 0.4739, r_knee: 0.8923, r_ankle_pitch: 0.6723,
    r_ankle_roll: -0.0296}
- beat: 7.75
  pose: {head_pan: -0.0638, head_tilt: -0.1656, l_shoulder_pitch: 0.7639, l_shoulder_roll: 0.539, l_elbow: 1.6236, r_shoulder_pitch: 1.8294, r_shoulder_roll: -0.2377, r_elbow: 2.029, l_hip_yaw: 0.0747,
    l_hip_roll: -0.0952, l_hip_pitch: 0.9129, l_knee: 0.3995, l_ankle_pitch: -0.2501, l_ankle_roll: 0.0638, r_hip_yaw: 0.101, r_hip_roll: 0.0026, r_hip_pitch: 0.4826, r_knee: 0.8931, r_ankle_pitch: 0.6726,
    r_ankle_roll: -0.0374}
- beat: 7.875
  pose: {head_pan: -0.0648, head_tilt: -0.1646, l_shoulder_pitch: 0.7744, l_shoulder_roll: 0.5324, l_elbow: 1.6222, r_shoulder_pitch: 1.8296, r_shoulder_roll: -0.2383, r_elbow: 2.0288, l_hip_yaw: 0.0585,
    l_hip_roll: -0.0792, l_hip_pitch: 0.9226, l_knee: 0.3968, l_ankle_pitch: -0.2578, l_ankle_roll: 0.0581, r_hip_yaw: 0.0855, r_hip_roll: 0.0193, r_hip_pitch: 0.4863, r_knee: 0.892, r_ankle_pitch: 0.673,
    r_ankle_roll: -0.044}
- beat: 8
  pose: {head_pan: -0.0655, head_tilt: -0.1639, l_shoulder_pitch: 0.7815, l_shoulder_roll: 0.5282, l_elbow: 1.6217, r_shoulder_pitch: 1.8298, r_shoulder_roll: -0.2402, r_elbow: 2.0287, l_hip_yaw: 0.0449,
    l_hip_roll: -0.0658, l_hip_pitch: 0.9284, l_knee: 0.3961, l_ankle_pitch: -0.2624, l_ankle_roll: 0.0532, r_hip_yaw: 0.0722, r_hip_roll: 0.0331, r_hip_pitch: 0.4852, r_knee: 0.889, r_ankle_pitch: 0.6733,
    r_ankle_roll: -0.0494}
- beat: 8.125
  pose: {head_pan: -0.0662, head_tilt: -0.1636, l_shoulder_pitch: 0.7859, l_shoulder_roll: 0.5272, l_elbow: 1.6216, r_shoulder_pitch: 1.8301, r_shoulder_roll: -0.2432, r_elbow: 2.0289, l_hip_yaw: 0.0315,
    l_hip_roll: -0.0526, l_hip_pitch: 0.9316, l_knee: 0.3971, l_ankle_pitch: -0.2649, l_ankle_roll: 0.0483, r_hip_yaw: 0.059, r_hip_roll: 0.0467, r_hip_pitch: 0.4795, r_knee: 0.8835, r_ankle_pitch: 0.6736,
    r_ankle_roll: -0.0547}
- beat: 8.25
  pose: {head_pan: -0.0672, head_tilt: -0.1636, l_shoulder_pitch: 0.7877, l_shoulder_roll: 0.5307, l_elbow: 1.6214, r_shoulder_pitch: 1.83, r_shoulder_roll: -0.2478, r_elbow: 2.029, l_hip_yaw: 0.0162, l_hip_roll: -0.0378,
    l_hip_pitch: 0.9319, l_knee: 0.4006, l_ankle_pitch: -0.2649, l_ankle_roll: 0.0426, r_hip_yaw: 0.0434, r_hip_roll: 0.0618, r_hip_pitch: 0.4668, r_knee: 0.8739, r_ankle_pitch: 0.6737, r_ankle_roll: -0.0606}
- beat: 8.375
  pose: {head_pan: -0.068, head_tilt: -0.1643, l_shoulder_pitch: 0.7849, l_shoulder_roll: 0.5376, l_elbow: 1.6196, r_shoulder_pitch: 1.8292, r_shoulder_roll: -0.2535, r_elbow: 2.0279, l_hip_yaw: -0.0011,
    l_hip_roll: -0.0245, l_hip_pitch: 0.9268, l_knee: 0.4076, l_ankle_pitch: -0.261, l_ankle_roll: 0.0374, r_hip_yaw: 0.0253, r_hip_roll: 0.0754, r_hip_pitch: 0.4445, r_knee: 0.8604, r_ankle_pitch: 0.6748,
    r_ankle_roll: -0.0659}
- beat: 8.5
  pose: {head_pan: -0.0681, head_tilt: -0.1645, l_shoulder_pitch: 0.7764, l_shoulder_roll: 0.537, l_elbow: 1.6198, r_shoulder_pitch: 1.83, r_shoulder_roll: -0.2596, r_elbow: 2.0269, l_hip_yaw: -0.02, l_hip_roll: -0.0191,
    l_hip_pitch: 0.9181, l_knee: 0.4144, l_ankle_pitch: -0.2557, l_ankle_roll: 0.0352, r_hip_yaw: 0.0054, r_hip_roll: 0.081, r_hip_pitch: 0.4203, r_knee: 0.8511, r_ankle_pitch: 0.6795, r_ankle_roll: -0.0681}
- beat: 8.625
  pose: {head_pan: -0.0673, head_tilt: -0.1635, l_shoulder_pitch: 0.7689, l_shoulder_roll: 0.5243, l_elbow: 1.6244, r_shoulder_pitch: 1.8344, r_shoulder_roll: -0.2665, r_elbow: 2.0278, l_hip_yaw: -0.0401,
    l_hip_roll: -0.0196, l_hip_pitch: 0.9126, l_knee: 0.4164, l_ankle_pitch: -0.2547, l_ankle_roll: 0.0353, r_hip_yaw: -0.0154, r_hip_roll: 0.0806, r_hip_pitch: 0.4067, r_knee: 0.852, r_ankle_pitch: 0.6876,
    r_ankle_roll: -0.068}
- beat: 8.75
  pose: {head_pan: -0.0659, head_tilt: -0.1627, l_shoulder_pitch: 0.7704, l_shoulder_roll: 0.5087, l_elbow: 1.6254, r_shoulder_pitch: 1.8372, r_shoulder_roll: -0.2722, r_elbow: 2.0267, l_hip_yaw: -0.0601,
    l_hip_roll: -0.0172, l_hip_pitch: 0.9129, l_knee: 0.415, l_ankle_pitch: -0.2581, l_ankle_roll: 0.0343, r_hip_yaw: -0.0355, r_hip_roll: 0.083, r_hip_pitch: 0.4021, r_knee: 0.8565, r_ankle_pitch: 0.6949,
    r_ankle_roll: -0.0688}
- beat: 8.875
  pose: {head_pan: -0.0643, head_tilt: -0.1618, l_shoulder_pitch: 0.7761, l_shoulder_roll: 0.4973, l_elbow: 1.6199, r_shoulder_pitch: 1.8364, r_shoulder_roll: -0.2741, r_elbow: 2.0237, l_hip_yaw: -0.0763,
    l_hip_roll: -0.0117, l_hip_pitch: 0.9151, l_knee: 0.4137, l_ankle_pitch: -0.2618, l_ankle_roll: 0.0321, r_hip_yaw: -0.0518, r_hip_roll: 0.0882, r_hip_pitch: 0.3996, r_knee: 0.8588, r_ankle_pitch: 0.6996,
    r_ankle_roll: -0.0708}
- beat: 9
  pose: {head_pan: -0.063, head_tilt: -0.1607, l_shoulder_pitch: 0.7805, l_shoulder_roll: 0.4901, l_elbow: 1.6138, r_shoulder_pitch: 1.8348, r_shoulder_roll: -0.2726, r_elbow: 2.0213, l_hip_yaw: -0.0874,
    l_hip_roll: -0.0066, l_hip_pitch: 0.9172, l_knee: 0.4128, l_ankle_pitch: -0.2647, l_ankle_roll: 0.03, r_hip_yaw: -0.0629, r_hip_roll: 0.0931, r_hip_pitch: 0.3983, r_knee: 0.8599, r_ankle_pitch: 0.7024,
    r_ankle_roll: -0.0726}
- beat: 9.125
  pose: {head_pan: -0.0623, head_tilt: -0.1595, l_shoulder_pitch: 0.784, l_shoulder_roll: 0.4853, l_elbow: 1.6086, r_shoulder_pitch: 1.8328, r_shoulder_roll: -0.2683, r_elbow: 2.0197, l_hip_yaw: -0.0945,
    l_hip_roll: -0.0018, l_hip_pitch: 0.9197, l_knee: 0.4118, l_ankle_pitch: -0.2673, l_ankle_roll: 0.028, r_hip_yaw: -0.07, r_hip_roll: 0.0977, r_hip_pitch: 0.3985, r_knee: 0.8604, r_ankle_pitch: 0.7036,
    r_ankle_roll: -0.0744}
- beat: 9.25
  pose: {head_pan: -0.0623, head_tilt: -0.1591, l_shoulder_pitch: 0.7872, l_shoulder_roll: 0.4822, l_elbow: 1.6052, r_shoulder_pitch: 1.8304, r_shoulder_roll: -0.2613, r_elbow: 2.019, l_hip_yaw: -0.0969,
    l_hip_roll: 0.0032, l_hip_pitch: 0.9227, l_knee: 0.4109, l_ankle_pitch: -0.2694, l_ankle_roll: 0.026, r_hip_yaw: -0.0722, r_hip_roll: 0.1026, r_hip_pitch: 0.4006, r_knee: 0.8599, r_ankle_pitch: 0.7029,
    r_ankle_roll: -0.0763}
- beat: 9.375
  pose: {head_pan: -0.0627, head_tilt: -0.1597, l_shoulder_pitch: 0.7915, l_shoulder_roll: 0.4843, l_elbow: 1.6052, r_shoulder_pitch: 1.8311, r_shoulder_roll: -0.2539, r_elbow: 2.0193, l_hip_yaw: -0.0894,
    l_hip_roll: 0.0072, l_hip_pitch: 0.9257, l_knee: 0.4106, l_ankle_pitch: -0.27, l_ankle_roll: 0.0246, r_hip_yaw: -0.0645, r_hip_roll: 0.1065, r_hip_pitch: 0.405, r_knee: 0.8569, r_ankle_pitch: 0.6984,
    r_ankle_roll: -0.0778}
- beat: 9.5
  pose: {head_pan: -0.0605, head_tilt: -0.1587, l_shoulder_pitch: 0.8047, l_shoulder_roll: 0.491, l_elbow: 1.6038, r_shoulder_pitch: 1.8339, r_shoulder_roll: -0.2531, r_elbow: 2.0193, l_hip_yaw: -0.0687,
    l_hip_roll: 0.0081, l_hip_pitch: 0.9271, l_knee: 0.412, l_ankle_pitch: -0.2673, l_ankle_roll: 0.0246, r_hip_yaw: -0.0434, r_hip_roll: 0.1076, r_hip_pitch: 0.4105, r_knee: 0.8505, r_ankle_pitch: 0.6893,
    r_ankle_roll: -0.078}
- beat: 9.625
  pose: {head_pan: -0.0561, head_tilt: -0.1554, l_shoulder_pitch: 0.8373, l_shoulder_roll: 0.4898, l_elbow: 1.5931, r_shoulder_pitch: 1.8275, r_shoulder_roll: -0.2638, r_elbow: 2.0149, l_hip_yaw: -0.033,
    l_hip_roll: 0.0056, l_hip_pitch: 0.9252, l_knee: 0.4168, l_ankle_pitch: -0.2597, l_ankle_roll: 0.0262, r_hip_yaw: -0.0076, r_hip_roll: 0.1051, r_hip_pitch: 0.4141, r_knee: 0.8385, r_ankle_pitch: 0.6746,
    r_ankle_roll: -0.0764}
- beat: 9.75
  pose: {head_pan: -0.055, head_tilt: -0.1555, l_shoulder_pitch: 0.8811, l_shoulder_roll: 0.479, l_elbow: 1.5751, r_shoulder_pitch: 1.8197, r_shoulder_roll: -0.2765, r_elbow: 2.0042, l_hip_yaw: 0.0128,
    l_hip_roll: 0.0002, l_hip_pitch: 0.9205, l_knee: 0.424, l_ankle_pitch: -0.2484, l_ankle_roll: 0.0291, r_hip_yaw: 0.0379, r_hip_roll: 0.0991, r_hip_pitch: 0.4157, r_knee: 0.8231, r_ankle_pitch: 0.6566,
    r_ankle_roll: -0.0729}
- beat: 9.875
  pose: {head_pan: -0.0563, head_tilt: -0.1603, l_shoulder_pitch: 0.9176, l_shoulder_roll: 0.4692, l_elbow: 1.5583, r_shoulder_pitch: 1.8209, r_shoulder_roll: -0.2818, r_elbow: 1.9916, l_hip_yaw: 0.0568,
    l_hip_roll: -0.0089, l_hip_pitch: 0.9144, l_knee: 0.4304, l_ankle_pitch: -0.2372, l_ankle_roll: 0.033, r_hip_yaw: 0.0815, r_hip_roll: 0.0889, r_hip_pitch: 0.4176, r_knee: 0.8112, r_ankle_pitch: 0.6414,
    r_ankle_roll: -0.0678}
- beat: 10
  pose: {head_pan: -0.0574, head_tilt: -0.1673, l_shoulder_pitch: 0.943, l_shoulder_roll: 0.4652, l_elbow: 1.5469, r_shoulder_pitch: 1.8262, r_shoulder_roll: -0.2811, r_elbow: 1.9809, l_hip_yaw: 0.0953,
    l_hip_roll: -0.0208, l_hip_pitch: 0.9081, l_knee: 0.435, l_ankle_pitch: -0.2275, l_ankle_roll: 0.0376, r_hip_yaw: 0.1195, r_hip_roll: 0.0756, r_hip_pitch: 0.4204, r_knee: 0.8043, r_ankle_pitch: 0.6301,
    r_ankle_roll: -0.0617}
- beat: 10.125
  pose: {head_pan: -0.0579, head_tilt: -0.1752, l_shoulder_pitch: 0.9616, l_shoulder_roll: 0.468, l_elbow: 1.5406, r_shoulder_pitch: 1.8312, r_shoulder_roll: -0.2772, r_elbow: 1.9719, l_hip_yaw: 0.1331,
    l_hip_roll: -0.0358, l_hip_pitch: 0.9013, l_knee: 0.4383, l_ankle_pitch: -0.2184, l_ankle_roll: 0.0431, r_hip_yaw: 0.1567, r_hip_roll: 0.0587, r_hip_pitch: 0.425, r_knee: 0.8009, r_ankle_pitch: 0.6207,
    r_ankle_roll: -0.0543}
- beat: 10.25
  pose: {head_pan: -0.0578, head_tilt: -0.1841, l_shoulder_pitch: 0.9746, l_shoulder_roll: 0.4806, l_elbow: 1.5401, r_shoulder_pitch: 1.8334, r_shoulder_roll: -0.2707, r_elbow: 1.9638, l_hip_yaw: 0.1748,
    l_hip_roll: -0.0564, l_hip_pitch: 0.8933, l_knee: 0.4402, l_ankle_pitch: -0.2091, l_ankle_roll: 0.0502, r_hip_yaw: 0.1977, r_hip_roll: 0.0355, r_hip_pitch: 0.4325, r_knee: 0.8012, r_ankle_pitch: 0.6125,
    r_ankle_roll: -0.0444}
- beat: 10.375
  pose: {head_pan: -0.0571, head_tilt: -0.1919, l_shoulder_pitch: 0.9775, l_shoulder_roll: 0.5012, l_elbow: 1.5463, r_shoulder_pitch: 1.8302, r_shoulder_roll: -0.2618, r_elbow: 1.957, l_hip_yaw: 0.2158,
    l_hip_roll: -0.0814, l_hip_pitch: 0.8841, l_knee: 0.4406, l_ankle_pitch: -0.2001, l_ankle_roll: 0.0587, r_hip_yaw: 0.2378, r_hip_roll: 0.0073, r_hip_pitch: 0.4414, r_knee: 0.8057, r_ankle_pitch: 0.6068,
    r_ankle_roll: -0.0327}
- beat: 10.5
  pose: {head_pan: -0.0558, head_tilt: -0.1941, l_shoulder_pitch: 0.9654, l_shoulder_roll: 0.5187, l_elbow: 1.5568, r_shoulder_pitch: 1.8249, r_shoulder_roll: -0.2517, r_elbow: 1.9553, l_hip_yaw: 0.2422,
    l_hip_roll: -0.1017, l_hip_pitch: 0.8745, l_knee: 0.4417, l_ankle_pitch: -0.1923, l_ankle_roll: 0.0653, r_hip_yaw: 0.2634, r_hip_roll: -0.0154, r_hip_pitch: 0.4442, r_knee: 0.8105, r_ankle_pitch: 0.6056,
    r_ankle_roll: -0.0234}
- beat: 10.625
  pose: {head_pan: -0.0543, head_tilt: -0.1902, l_shoulder_pitch: 0.9447, l_shoulder_roll: 0.5319, l_elbow: 1.5705, r_shoulder_pitch: 1.8252, r_shoulder_roll: -0.2451, r_elbow: 1.9644, l_hip_yaw: 0.2489,
    l_hip_roll: -0.1066, l_hip_pitch: 0.8679, l_knee: 0.4453, l_ankle_pitch: -0.1865, l_ankle_roll: 0.0667, r_hip_yaw: 0.2695, r_hip_roll: -0.0209, r_hip_pitch: 0.4374, r_knee: 0.8087, r_ankle_pitch: 0.6061,
    r_ankle_roll: -0.0214}
- beat: 10.75
  pose: {head_pan: -0.0531, head_tilt: -0.1855, l_shoulder_pitch: 0.9262, l_shoulder_roll: 0.542, l_elbow: 1.5859, r_shoulder_pitch: 1.8325, r_shoulder_roll: -0.2433, r_elbow: 1.9786, l_hip_yaw: 0.2441,
    l_hip_roll: -0.1018, l_hip_pitch: 0.8665, l_knee: 0.4481, l_ankle_pitch: -0.1846, l_ankle_roll: 0.0648, r_hip_yaw: 0.2646, r_hip_roll: -0.0156, r_hip_pitch: 0.4304, r_knee: 0.8042, r_ankle_pitch: 0.6064,
    r_ankle_roll: -0.0238}
- beat: 10.875
  pose: {head_pan: -0.0526, head_tilt: -0.1826, l_shoulder_pitch: 0.9156, l_shoulder_roll: 0.5453, l_elbow: 1.5978, r_shoulder_pitch: 1.8404, r_shoulder_roll: -0.2435, r_elbow: 1.9894, l_hip_yaw: 0.2362,
    l_hip_roll: -0.0952, l_hip_pitch: 0.8685, l_knee: 0.4489, l_ankle_pitch: -0.1857, l_ankle_roll: 0.0624, r_hip_yaw: 0.2569, r_hip_roll: -0.0082, r_hip_pitch: 0.4273, r_knee: 0.801, r_ankle_pitch: 0.6066,
    r_ankle_roll: -0.027}
- beat: 11
  pose: {head_pan: -0.0525, head_tilt: -0.1812, l_shoulder_pitch: 0.9115, l_shoulder_roll: 0.5437, l_elbow: 1.6051, r_shoulder_pitch: 1.8472, r_shoulder_roll: -0.244, r_elbow: 1.9951, l_hip_yaw: 0.2276,
    l_hip_roll: -0.0885, l_hip_pitch: 0.872, l_knee: 0.4485, l_ankle_pitch: -0.1882, l_ankle_roll: 0.0601, r_hip_yaw: 0.2486, r_hip_roll: -0.0006, r_hip_pitch: 0.4267, r_knee: 0.7991, r_ankle_pitch: 0.6067,
    r_ankle_roll: -0.0302}
- beat: 11.125
  pose: {head_pan: -0.0524, head_tilt: -0.1803, l_shoulder_pitch: 0.9111, l_shoulder_roll: 0.54, l_elbow: 1.6099, r_shoulder_pitch: 1.8539, r_shoulder_roll: -0.2441, r_elbow: 1.9975, l_hip_yaw: 0.2176,
    l_hip_roll: -0.081, l_hip_pitch: 0.8766, l_knee: 0.4475, l_ankle_pitch: -0.1917, l_ankle_roll: 0.0576, r_hip_yaw: 0.2391, r_hip_roll: 0.0078, r_hip_pitch: 0.4271, r_knee: 0.7977, r_ankle_pitch: 0.6071,
    r_ankle_roll: -0.0337}
- beat: 11.25
  pose: {head_pan: -0.0524, head_tilt: -0.1791, l_shoulder_pitch: 0.914, l_shoulder_roll: 0.5361, l_elbow: 1.6132, r_shoulder_pitch: 1.8609, r_shoulder_roll: -0.2433, r_elbow: 1.9981, l_hip_yaw: 0.2043,
    l_hip_roll: -0.0714, l_hip_pitch: 0.8827, l_knee: 0.4458, l_ankle_pitch: -0.1968, l_ankle_roll: 0.0544, r_hip_yaw: 0.2263, r_hip_roll: 0.0185, r_hip_pitch: 0.4284, r_knee: 0.7966, r_ankle_pitch: 0.6077,
    r_ankle_roll: -0.0382}
- beat: 11.375
  pose: {head_pan: -0.0525, head_tilt: -0.1776, l_shoulder_pitch: 0.9185, l_shoulder_roll: 0.5338, l_elbow: 1.6157, r_shoulder_pitch: 1.8652, r_shoulder_roll: -0.2417, r_elbow: 1.9986, l_hip_yaw: 0.1869,
    l_hip_roll: -0.0593, l_hip_pitch: 0.8904, l_knee: 0.4435, l_ankle_pitch: -0.2033, l_ankle_roll: 0.0502, r_hip_yaw: 0.2096, r_hip_roll: 0.032, r_hip_pitch: 0.4299, r_knee: 0.7956, r_ankle_pitch: 0.609,
    r_ankle_roll: -0.0439}
- beat: 11.5
  pose: {head_pan: -0.0526, head_tilt: -0.1767, l_shoulder_pitch: 0.9191, l_shoulder_roll: 0.5342, l_elbow: 1.6165, r_shoulder_pitch: 1.862, r_shoulder_roll: -0.2411, r_elbow: 2.0008, l_hip_yaw: 0.167,
    l_hip_roll: -0.0469, l_hip_pitch: 0.8972, l_knee: 0.4415, l_ankle_pitch: -0.2097, l_ankle_roll: 0.0458, r_hip_yaw: 0.1903, r_hip_roll: 0.0459, r_hip_pitch: 0.4296, r_knee: 0.795, r_ankle_pitch: 0.6114,
    r_ankle_roll: -0.0498}
- beat: 11.625
  pose: {head_pan: -0.0523, head_tilt: -0.1758, l_shoulder_pitch: 0.9144, l_shoulder_roll: 0.5364, l_elbow: 1.6152, r_shoulder_pitch: 1.8568, r_shoulder_roll: -0.2429, r_elbow: 2.0022, l_hip_yaw: 0.1483,
    l_hip_roll: -0.0392, l_hip_pitch: 0.9009, l_knee: 0.4396, l_ankle_pitch: -0.2146, l_ankle_roll: 0.0431, r_hip_yaw: 0.172, r_hip_roll: 0.0549, r_hip_pitch: 0.4278, r_knee: 0.7967, r_ankle_pitch: 0.6158,
    r_ankle_roll: -0.0539}
- beat: 11.75
  pose: {head_pan: -0.0522, head_tilt: -0.1743, l_shoulder_pitch: 0.9088, l_shoulder_roll: 0.5378, l_elbow: 1.6142, r_shoulder_pitch: 1.8519, r_shoulder_roll: -0.246, r_elbow: 2.0016, l_hip_yaw: 0.1343,
    l_hip_roll: -0.0378, l_hip_pitch: 0.9022, l_knee: 0.437, l_ankle_pitch: -0.2183, l_ankle_roll: 0.0427, r_hip_yaw: 0.1582, r_hip_roll: 0.0571, r_hip_pitch: 0.4276, r_knee: 0.8016, r_ankle_pitch: 0.621,
    r_ankle_roll: -0.0552}
- beat: 11.875
  pose: {head_pan: -0.0528, head_tilt: -0.1724, l_shoulder_pitch: 0.9061, l_shoulder_roll: 0.5383, l_elbow: 1.6148, r_shoulder_pitch: 1.8467, r_shoulder_roll: -0.2496, r_elbow: 2.0007, l_hip_yaw: 0.1253,
    l_hip_roll: -0.0391, l_hip_pitch: 0.9031, l_knee: 0.4343, l_ankle_pitch: -0.2213, l_ankle_roll: 0.0432, r_hip_yaw: 0.1494, r_hip_roll: 0.0564, r_hip_pitch: 0.4294, r_knee: 0.8073, r_ankle_pitch: 0.6254,
    r_ankle_roll: -0.0552}
- beat: 12
  pose: {head_pan: -0.0539, head_tilt: -0.1703, l_shoulder_pitch: 0.9075, l_shoulder_roll: 0.5395, l_elbow: 1.6161, r_shoulder_pitch: 1.8431, r_shoulder_roll: -0.2538, r_elbow: 2.0002, l_hip_yaw: 0.1191,
    l_hip_roll: -0.04, l_hip_pitch: 0.9048, l_knee: 0.4316, l_ankle_pitch: -0.2244, l_ankle_roll: 0.0437, r_hip_yaw: 0.1434, r_hip_roll: 0.0558, r_hip_pitch: 0.4326, r_knee: 0.8121, r_ankle_pitch: 0.6285,
    r_ankle_roll: -0.0552}
- beat: 12.125
  pose: {head_pan: -0.0555, head_tilt: -0.1673, l_shoulder_pitch: 0.9139, l_shoulder_roll: 0.5424, l_elbow: 1.6177, r_shoulder_pitch: 1.8419, r_shoulder_roll: -0.2583, r_elbow: 1.9995, l_hip_yaw: 0.1133,
    l_hip_roll: -0.0394, l_hip_pitch: 0.9082, l_knee: 0.4284, l_ankle_pitch: -0.2283, l_ankle_roll: 0.0435, r_hip_yaw: 0.138, r_hip_roll: 0.0568, r_hip_pitch: 0.4377, r_knee: 0.8167, r_ankle_pitch: 0.6306,
    r_ankle_roll: -0.0558}
- beat: 12.25
  pose: {head_pan: -0.0576, head_tilt: -0.1631, l_shoulder_pitch: 0.9272, l_shoulder_roll: 0.5475, l_elbow: 1.6194, r_shoulder_pitch: 1.843, r_shoulder_roll: -0.2622, r_elbow: 1.9969, l_hip_yaw: 0.1064,
    l_hip_roll: -0.0354, l_hip_pitch: 0.9149, l_knee: 0.4239, l_ankle_pitch: -0.2346, l_ankle_roll: 0.042, r_hip_yaw: 0.1317, r_hip_roll: 0.061, r_hip_pitch: 0.4463, r_knee: 0.8214, r_ankle_pitch: 0.6319,
    r_ankle_roll: -0.0576}
- beat: 12.375
  pose: {head_pan: -0.0599, head_tilt: -0.1589, l_shoulder_pitch: 0.9448, l_shoulder_roll: 0.5522, l_elbow: 1.6208, r_shoulder_pitch: 1.8426, r_shoulder_roll: -0.2626, r_elbow: 1.9906, l_hip_yaw: 0.0978,
    l_hip_roll: -0.026, l_hip_pitch: 0.9259, l_knee: 0.4181, l_ankle_pitch: -0.2436, l_ankle_roll: 0.0385, r_hip_yaw: 0.124, r_hip_roll: 0.0706, r_hip_pitch: 0.4583, r_knee: 0.8252, r_ankle_pitch: 0.6316,
    r_ankle_roll: -0.0615}
- beat: 12.5
  pose: {head_pan: -0.0614, head_tilt: -0.1569, l_shoulder_pitch: 0.9573, l_shoulder_roll: 0.5487, l_elbow: 1.6204, r_shoulder_pitch: 1.8385, r_shoulder_roll: -0.2622, r_elbow: 1.9865, l_hip_yaw: 0.0863,
    l_hip_roll: -0.0118, l_hip_pitch: 0.9374, l_knee: 0.4137, l_ankle_pitch: -0.2525, l_ankle_roll: 0.0333, r_hip_yaw: 0.1133, r_hip_roll: 0.085, r_hip_pitch: 0.4672, r_knee: 0.8258, r_ankle_pitch: 0.6308,
    r_ankle_roll: -0.0672}
- beat: 12.625
  pose: {head_pan: -0.0618, head_tilt: -0.1555, l_shoulder_pitch: 0.961, l_shoulder_roll: 0.5392, l_elbow: 1.6203, r_shoulder_pitch: 1.8387, r_shoulder_roll: -0.265, r_elbow: 1.9898, l_hip_yaw: 0.0717,
    l_hip_roll: 0.0016, l_hip_pitch: 0.9454, l_knee: 0.411, l_ankle_pitch: -0.2592, l_ankle_roll: 0.0284, r_hip_yaw: 0.0992, r_hip_roll: 0.0987, r_hip_pitch: 0.4701, r_knee: 0.8253, r_ankle_pitch: 0.6317,
    r_ankle_roll: -0.0725}
- beat: 12.75
  pose: {head_pan: -0.0618, head_tilt: -0.1531, l_shoulder_pitch: 0.9602, l_shoulder_roll: 0.5338, l_elbow: 1.6228, r_shoulder_pitch: 1.8442, r_shoulder_roll: -0.2678, r_elbow: 1.9955, l_hip_yaw: 0.0581,
    l_hip_roll: 0.0103, l_hip_pitch: 0.9505, l_knee: 0.4087, l_ankle_pitch: -0.2642, l_ankle_roll: 0.0252, r_hip_yaw: 0.0859, r_hip_roll: 0.1077, r_hip_pitch: 0.4713, r_knee: 0.8265, r_ankle_pitch: 0.6343,
    r_ankle_roll: -0.0761}
- beat: 12.875
  pose: {head_pan: -0.0621, head_tilt: -0.1504, l_shoulder_pitch: 0.9591, l_shoulder_roll: 0.532, l_elbow: 1.6257, r_shoulder_pitch: 1.8488, r_shoulder_roll: -0.269, r_elbow: 1.9993, l_hip_yaw: 0.0478,
    l_hip_roll: 0.0146, l_hip_pitch: 0.9536, l_knee: 0.4066, l_ankle_pitch: -0.2679, l_ankle_roll: 0.0235, r_hip_yaw: 0.0759, r_hip_roll: 0.1123, r_hip_pitch: 0.4728, r_knee: 0.8294, r_ankle_pitch: 0.6374,
    r_ankle_roll: -0.0781}
- beat: 13
  pose: {head_pan: -0.0626, head_tilt: -0.1484, l_shoulder_pitch: 0.9586, l_shoulder_roll: 0.5311, l_elbow: 1.627, r_shoulder_pitch: 1.8505, r_shoulder_roll: -0.2694, r_elbow: 2.0008, l_hip_yaw: 0.0399,
    l_hip_roll: 0.017, l_hip_pitch: 0.9557, l_knee: 0.4047, l_ankle_pitch: -0.2708, l_ankle_roll: 0.0226, r_hip_yaw: 0.0682, r_hip_roll: 0.1148, r_hip_pitch: 0.4743, r_knee: 0.8325, r_ankle_pitch: 0.6402,
    r_ankle_roll: -0.0792}
- beat: 13.125
  pose: {head_pan: -0.0633, head_tilt: -0.1471, l_shoulder_pitch: 0.9587, l_shoulder_roll: 0.5303, l_elbow: 1.6267, r_shoulder_pitch: 1.8499, r_shoulder_roll: -0.2696, r_elbow: 2.0005, l_hip_yaw: 0.0327,
    l_hip_roll: 0.0187, l_hip_pitch: 0.9572, l_knee: 0.4032, l_ankle_pitch: -0.2732, l_ankle_roll: 0.0219, r_hip_yaw: 0.0611, r_hip_roll: 0.1167, r_hip_pitch: 0.4752, r_knee: 0.8355, r_ankle_pitch: 0.643,
    r_ankle_roll: -0.0801}
- beat: 13.25
  pose: {head_pan: -0.0641, head_tilt: -0.1465, l_shoulder_pitch: 0.9591, l_shoulder_roll: 0.5292, l_elbow: 1.6239, r_shoulder_pitch: 1.8481, r_shoulder_roll: -0.2708, r_elbow: 1.9987, l_hip_yaw: 0.0242,
    l_hip_roll: 0.0205, l_hip_pitch: 0.9577, l_knee: 0.4023, l_ankle_pitch: -0.2751, l_ankle_roll: 0.0212, r_hip_yaw: 0.0527, r_hip_roll: 0.1186, r_hip_pitch: 0.4742, r_knee: 0.8381, r_ankle_pitch: 0.6462,
    r_ankle_roll: -0.081}
- beat: 13.375
  pose: {head_pan: -0.0646, head_tilt: -0.1469, l_shoulder_pitch: 0.9582, l_shoulder_roll: 0.5257, l_elbow: 1.6197, r_shoulder_pitch: 1.8501, r_shoulder_roll: -0.2761, r_elbow: 1.9974, l_hip_yaw: 0.0125,
    l_hip_roll: 0.0214, l_hip_pitch: 0.956, l_knee: 0.4026, l_ankle_pitch: -0.2756, l_ankle_roll: 0.0208, r_hip_yaw: 0.0407, r_hip_roll: 0.1198, r_hip_pitch: 0.4689, r_knee: 0.8402, r_ankle_pitch: 0.6511,
    r_ankle_roll: -0.0816}
- beat: 13.5
  pose: {head_pan: -0.0646, head_tilt: -0.1475, l_shoulder_pitch: 0.9552, l_shoulder_roll: 0.518, l_elbow: 1.6183, r_shoulder_pitch: 1.8555, r_shoulder_roll: -0.2858, r_elbow: 1.9981, l_hip_yaw: -0.0033,
    l_hip_roll: 0.0208, l_hip_pitch: 0.9521, l_knee: 0.4035, l_ankle_pitch: -0.2754, l_ankle_roll: 0.021, r_hip_yaw: 0.0245, r_hip_roll: 0.1196, r_hip_pitch: 0.4601, r_knee: 0.843, r_ankle_pitch: 0.6581,
    r_ankle_roll: -0.0816}
- beat: 13.625
  pose: {head_pan: -0.0645, head_tilt: -0.148, l_shoulder_pitch: 0.9519, l_shoulder_roll: 0.5075, l_elbow: 1.6191, r_shoulder_pitch: 1.8555, r_shoulder_roll: -0.2939, r_elbow: 1.9977, l_hip_yaw: -0.0201,
    l_hip_roll: 0.0194, l_hip_pitch: 0.9486, l_knee: 0.4036, l_ankle_pitch: -0.2759, l_ankle_roll: 0.0216, r_hip_yaw: 0.0074, r_hip_roll: 0.1184, r_hip_pitch: 0.4524, r_knee: 0.8475, r_ankle_pitch: 0.6659,
    r_ankle_roll: -0.0812}
- beat: 13.75
  pose: {head_pan: -0.0642, head_tilt: -0.1478, l_shoulder_pitch: 0.9479, l_shoulder_roll: 0.4985, l_elbow: 1.6197, r_shoulder_pitch: 1.8502, r_shoulder_roll: -0.2961, r_elbow: 1.9952, l_hip_yaw: -0.033,
    l_hip_roll: 0.0184, l_hip_pitch: 0.9475, l_knee: 0.4025, l_ankle_pitch: -0.2778, l_ankle_roll: 0.0219, r_hip_yaw: -0.0057, r_hip_roll: 0.1177, r_hip_pitch: 0.4496, r_knee: 0.8527, r_ankle_pitch: 0.6722,
    r_ankle_roll: -0.081}
- beat: 13.875
  pose: {head_pan: -0.064, head_tilt: -0.1469, l_shoulder_pitch: 0.9451, l_shoulder_roll: 0.4941, l_elbow: 1.618, r_shoulder_pitch: 1.8445, r_shoulder_roll: -0.2942, r_elbow: 1.9928, l_hip_yaw: -0.0405,
    l_hip_roll: 0.0194, l_hip_pitch: 0.9488, l_knee: 0.4009, l_ankle_pitch: -0.2803, l_ankle_roll: 0.0214, r_hip_yaw: -0.0131, r_hip_roll: 0.1186, r_hip_pitch: 0.4506, r_knee: 0.8566, r_ankle_pitch: 0.6755,
    r_ankle_roll: -0.0815}
- beat: 14
  pose: {head_pan: -0.0638, head_tilt: -0.1457, l_shoulder_pitch: 0.9447, l_shoulder_roll: 0.4937, l_elbow: 1.614, r_shoulder_pitch: 1.8404, r_shoulder_roll: -0.291, r_elbow: 1.9907, l_hip_yaw: -0.0446,
    l_hip_roll: 0.0216, l_hip_pitch: 0.951, l_knee: 0.3993, l_ankle_pitch: -0.2827, l_ankle_roll: 0.0205, r_hip_yaw: -0.0171, r_hip_roll: 0.1208, r_hip_pitch: 0.4531, r_knee: 0.859, r_ankle_pitch: 0.6768,
    r_ankle_roll: -0.0824}
- beat: 14.125
  pose: {head_pan: -0.0635, head_tilt: -0.1444, l_shoulder_pitch: 0.9464, l_shoulder_roll: 0.4968, l_elbow: 1.6081, r_shoulder_pitch: 1.8386, r_shoulder_roll: -0.287, r_elbow: 1.9882, l_hip_yaw: -0.047,
    l_hip_roll: 0.0247, l_hip_pitch: 0.9538, l_knee: 0.3978, l_ankle_pitch: -0.2851, l_ankle_roll: 0.0191, r_hip_yaw: -0.0193, r_hip_roll: 0.1237, r_hip_pitch: 0.4563, r_knee: 0.8604, r_ankle_pitch: 0.6771,
    r_ankle_roll: -0.0837}
- beat: 14.25
  pose: {head_pan: -0.0629, head_tilt: -0.1431, l_shoulder_pitch: 0.949, l_shoulder_roll: 0.5048, l_elbow: 1.5999, r_shoulder_pitch: 1.8399, r_shoulder_roll: -0.2819, r_elbow: 1.9845, l_hip_yaw: -0.0478,
    l_hip_roll: 0.0288, l_hip_pitch: 0.9571, l_knee: 0.3965, l_ankle_pitch: -0.2874, l_ankle_roll: 0.0174, r_hip_yaw: -0.0199, r_hip_roll: 0.1277, r_hip_pitch: 0.4598, r_knee: 0.8607, r_ankle_pitch: 0.6764,
    r_ankle_roll: -0.0854}
- beat: 14.375
  pose: {head_pan: -0.0626, head_tilt: -0.1425, l_shoulder_pitch: 0.9499, l_shoulder_roll: 0.5177, l_elbow: 1.5905, r_shoulder_pitch: 1.8445, r_shoulder_roll: -0.2773, r_elbow: 1.9805, l_hip_yaw: -0.0461,
    l_hip_roll: 0.0339, l_hip_pitch: 0.9597, l_knee: 0.3965, l_ankle_pitch: -0.2881, l_ankle_roll: 0.0152, r_hip_yaw: -0.018, r_hip_roll: 0.1326, r_hip_pitch: 0.4611, r_knee: 0.8576, r_ankle_pitch: 0.6737,
    r_ankle_roll: -0.0874}
- beat: 14.5
  pose: {head_pan: -0.063, head_tilt: -0.1424, l_shoulder_pitch: 0.9471, l_shoulder_roll: 0.5316, l_elbow: 1.5825, r_shoulder_pitch: 1.8482, r_shoulder_roll: -0.2764, r_elbow: 1.9816, l_hip_yaw: -0.0419,
    l_hip_roll: 0.0406, l_hip_pitch: 0.9607, l_knee: 0.3988, l_ankle_pitch: -0.2866, l_ankle_roll: 0.0125, r_hip_yaw: -0.0138, r_hip_roll: 0.1391, r_hip_pitch: 0.4583, r_knee: 0.8494, r_ankle_pitch: 0.6688,
    r_ankle_roll: -0.0899}
- beat: 14.625
  pose: {head_pan: -0.0631, head_tilt: -0.1423, l_shoulder_pitch: 0.9426, l_shoulder_roll: 0.5417, l_elbow: 1.576, r_shoulder_pitch: 1.8479, r_shoulder_roll: -0.2789, r_elbow: 1.9885, l_hip_yaw: -0.0379,
    l_hip_roll: 0.0485, l_hip_pitch: 0.961, l_knee: 0.4023, l_ankle_pitch: -0.2841, l_ankle_roll: 0.0094, r_hip_yaw: -0.0099, r_hip_roll: 0.1467, r_hip_pitch: 0.4528, r_knee: 0.8387, r_ankle_pitch: 0.6631,
    r_ankle_roll: -0.0926}
- beat: 14.75
  pose: {head_pan: -0.0623, head_tilt: -0.1414, l_shoulder_pitch: 0.9389, l_shoulder_roll: 0.5472, l_elbow: 1.5702, r_shoulder_pitch: 1.8471, r_shoulder_roll: -0.2809, r_elbow: 1.9941, l_hip_yaw: -0.0362,
    l_hip_roll: 0.0547, l_hip_pitch: 0.9611, l_knee: 0.405, l_ankle_pitch: -0.2823, l_ankle_roll: 0.007, r_hip_yaw: -0.0084, r_hip_roll: 0.1526, r_hip_pitch: 0.4481, r_knee: 0.8308, r_ankle_pitch: 0.6594,
    r_ankle_roll: -0.0948}
- beat: 14.875
  pose: {head_pan: -0.0619, head_tilt: -0.1401, l_shoulder_pitch: 0.9358, l_shoulder_roll: 0.5497, l_elbow: 1.5662, r_shoulder_pitch: 1.8472, r_shoulder_roll: -0.2821, r_elbow: 1.9971, l_hip_yaw: -0.0358,
    l_hip_roll: 0.0583, l_hip_pitch: 0.9612, l_knee: 0.4064, l_ankle_pitch: -0.2814, l_ankle_roll: 0.0055, r_hip_yaw: -0.008, r_hip_roll: 0.1561, r_hip_pitch: 0.4454, r_knee: 0.8264, r_ankle_pitch: 0.6574,
    r_ankle_roll: -0.096}
- beat: 15
  pose: {head_pan: -0.0619, head_tilt: -0.139, l_shoulder_pitch: 0.9331, l_shoulder_roll: 0.5505, l_elbow: 1.5637, r_shoulder_pitch: 1.8472, r_shoulder_roll: -0.2832, r_elbow: 1.9991, l_hip_yaw: -0.0355,
    l_hip_roll: 0.0603, l_hip_pitch: 0.9612, l_knee: 0.4073, l_ankle_pitch: -0.2808, l_ankle_roll: 0.0048, r_hip_yaw: -0.0078, r_hip_roll: 0.158, r_hip_pitch: 0.4437, r_knee: 0.8238, r_ankle_pitch: 0.6563,
    r_ankle_roll: -0.0967}
- beat: 15.125
  pose: {head_pan: -0.062, head_tilt: -0.138, l_shoulder_pitch: 0.9306, l_shoulder_roll: 0.5507, l_elbow: 1.5619, r_shoulder_pitch: 1.8469, r_shoulder_roll: -0.2845, r_elbow: 2.0015, l_hip_yaw: -0.0347,
    l_hip_roll: 0.0614, l_hip_pitch: 0.961, l_knee: 0.4082, l_ankle_pitch: -0.28, l_ankle_roll: 0.0044, r_hip_yaw: -0.007, r_hip_roll: 0.1591, r_hip_pitch: 0.4423, r_knee: 0.8217, r_ankle_pitch: 0.6553,
    r_ankle_roll: -0.0971}
- beat: 15.25
  pose: {head_pan: -0.0621, head_tilt: -0.1372, l_shoulder_pitch: 0.9281, l_shoulder_roll: 0.5507, l_elbow: 1.5601, r_shoulder_pitch: 1.8467, r_shoulder_roll: -0.2867, r_elbow: 2.0053, l_hip_yaw: -0.0324,
    l_hip_roll: 0.0613, l_hip_pitch: 0.9601, l_knee: 0.4093, l_ankle_pitch: -0.2787, l_ankle_roll: 0.0045, r_hip_yaw: -0.0048, r_hip_roll: 0.1589, r_hip_pitch: 0.4406, r_knee: 0.8194, r_ankle_pitch: 0.654,
    r_ankle_roll: -0.0969}
- beat: 15.375
  pose: {head_pan: -0.0618, head_tilt: -0.1366, l_shoulder_pitch: 0.926, l_shoulder_roll: 0.5509, l_elbow: 1.5584, r_shoulder_pitch: 1.8477, r_shoulder_roll: -0.2905, r_elbow: 2.0107, l_hip_yaw: -0.0271,
    l_hip_roll: 0.059, l_hip_pitch: 0.958, l_knee: 0.4111, l_ankle_pitch: -0.276, l_ankle_roll: 0.0055, r_hip_yaw: 0.0003, r_hip_roll: 0.1567, r_hip_pitch: 0.4384, r_knee: 0.8167, r_ankle_pitch: 0.6521,
    r_ankle_roll: -0.096}
- beat: 15.5
  pose: {head_pan: -0.0617, head_tilt: -0.1364, l_shoulder_pitch: 0.9276, l_shoulder_roll: 0.5531, l_elbow: 1.5555, r_shoulder_pitch: 1.8484, r_shoulder_roll: -0.2965, r_elbow: 2.0147, l_hip_yaw: -0.0177,
    l_hip_roll: 0.054, l_hip_pitch: 0.9544, l_knee: 0.4136, l_ankle_pitch: -0.2718, l_ankle_roll: 0.0076, r_hip_yaw: 0.0095, r_hip_roll: 0.1518, r_hip_pitch: 0.4359, r_knee: 0.8137, r_ankle_pitch: 0.6495,
    r_ankle_roll: -0.0939}
- beat: 15.625
  pose: {head_pan: -0.0611, head_tilt: -0.1354, l_shoulder_pitch: 0.9384, l_shoulder_roll: 0.556, l_elbow: 1.5484, r_shoulder_pitch: 1.8439, r_shoulder_roll: -0.3027, r_elbow: 2.0141, l_hip_yaw: -0.0051,
    l_hip_roll: 0.0464, l_hip_pitch: 0.9509, l_knee: 0.415, l_ankle_pitch: -0.2682, l_ankle_roll: 0.0107, r_hip_yaw: 0.022, r_hip_roll: 0.1444, r_hip_pitch: 0.4366, r_knee: 0.813, r_ankle_pitch: 0.6467,
    r_ankle_roll: -0.091}
- beat: 15.75
  pose: {head_pan: -0.0592, head_tilt: -0.1327, l_shoulder_pitch: 0.9526, l_shoulder_roll: 0.5571, l_elbow: 1.5406, r_shoulder_pitch: 1.8357, r_shoulder_roll: -0.3071, r_elbow: 2.0122, l_hip_yaw: 0.0094,
    l_hip_roll: 0.0363, l_hip_pitch: 0.9495, l_knee: 0.4137, l_ankle_pitch: -0.2668, l_ankle_roll: 0.0147, r_hip_yaw: 0.0367, r_hip_roll: 0.1344, r_hip_pitch: 0.4438, r_knee: 0.817, r_ankle_pitch: 0.6446,
    r_ankle_roll: -0.0871}
- beat: 15.875
  pose: {head_pan: -0.0567, head_tilt: -0.1297, l_shoulder_pitch: 0.9624, l_shoulder_roll: 0.5573, l_elbow: 1.536, r_shoulder_pitch: 1.8284, r_shoulder_roll: -0.3099, r_elbow: 2.0112, l_hip_yaw: 0.0231,
    l_hip_roll: 0.0267, l_hip_pitch: 0.9495, l_knee: 0.4113, l_ankle_pitch: -0.2666, l_ankle_roll: 0.0185, r_hip_yaw: 0.0505, r_hip_roll: 0.1247, r_hip_pitch: 0.4532, r_knee: 0.8224, r_ankle_pitch: 0.6429,
    r_ankle_roll: -0.0833}
- beat: 16
  pose: {head_pan: -0.0547, head_tilt: -0.1275, l_shoulder_pitch: 0.9675, l_shoulder_roll: 0.5571, l_elbow: 1.5337, r_shoulder_pitch: 1.8238, r_shoulder_roll: -0.3117, r_elbow: 2.0108, l_hip_yaw: 0.0331,
    l_hip_roll: 0.0196, l_hip_pitch: 0.9496, l_knee: 0.4095, l_ankle_pitch: -0.2666, l_ankle_roll: 0.0213, r_hip_yaw: 0.0608, r_hip_roll: 0.1176, r_hip_pitch: 0.4603, r_knee: 0.8263, r_ankle_pitch: 0.6416,
    r_ankle_roll: -0.0805}
