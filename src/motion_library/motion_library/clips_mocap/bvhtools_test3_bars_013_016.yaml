# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_013_016
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 13-16
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.011, head_tilt: -0.1316, l_shoulder_pitch: -0.0702, l_shoulder_roll: 0.1491, l_elbow: 0.3589, r_shoulder_pitch: 0.0154, r_shoulder_roll: -0.1386, r_elbow: 0.2993, l_hip_yaw: -0.1063,
    l_hip_roll: -0.0672, l_hip_pitch: 0.2246, l_knee: 0.6818, l_ankle_pitch: 0.4319, l_ankle_roll: 0.0467, r_hip_yaw: -0.1082, r_hip_roll: 0.0047, r_hip_pitch: 0.3118, r_knee: 0.7394, r_ankle_pitch: 0.4023,
    r_ankle_roll: -0.0253}
- beat: 0.125
  pose: {head_pan: 0.011, head_tilt: -0.1312, l_shoulder_pitch: -0.0694, l_shoulder_roll: 0.15, l_elbow: 0.3609, r_shoulder_pitch: 0.0128, r_shoulder_roll: -0.1402, r_elbow: 0.2938, l_hip_yaw: -0.1027,
    l_hip_roll: -0.0662, l_hip_pitch: 0.2229, l_knee: 0.6825, l_ankle_pitch: 0.4334, l_ankle_roll: 0.0464, r_hip_yaw: -0.1046, r_hip_roll: 0.0059, r_hip_pitch: 0.311, r_knee: 0.7392, r_ankle_pitch: 0.4021,
    r_ankle_roll: -0.0257}
- beat: 0.25
  pose: {head_pan: 0.0105, head_tilt: -0.1314, l_shoulder_pitch: -0.0655, l_shoulder_roll: 0.1497, l_elbow: 0.3622, r_shoulder_pitch: 0.0087, r_shoulder_roll: -0.1426, r_elbow: 0.2872, l_hip_yaw: -0.0982,
    l_hip_roll: -0.0646, l_hip_pitch: 0.2202, l_knee: 0.6839, l_ankle_pitch: 0.4358, l_ankle_roll: 0.046, r_hip_yaw: -0.1002, r_hip_roll: 0.0077, r_hip_pitch: 0.309, r_knee: 0.7389, r_ankle_pitch: 0.4019,
    r_ankle_roll: -0.0263}
- beat: 0.375
  pose: {head_pan: 0.01, head_tilt: -0.1314, l_shoulder_pitch: -0.06, l_shoulder_roll: 0.1474, l_elbow: 0.3644, r_shoulder_pitch: 0.0056, r_shoulder_roll: -0.1451, r_elbow: 0.2801, l_hip_yaw: -0.0919, l_hip_roll: -0.0628,
    l_hip_pitch: 0.2173, l_knee: 0.6853, l_ankle_pitch: 0.4384, l_ankle_roll: 0.0455, r_hip_yaw: -0.094, r_hip_roll: 0.0097, r_hip_pitch: 0.3075, r_knee: 0.7385, r_ankle_pitch: 0.4014, r_ankle_roll: -0.027}
- beat: 0.5
  pose: {head_pan: 0.0101, head_tilt: -0.1304, l_shoulder_pitch: -0.0533, l_shoulder_roll: 0.144, l_elbow: 0.3663, r_shoulder_pitch: 0.0049, r_shoulder_roll: -0.1476, r_elbow: 0.2721, l_hip_yaw: -0.0845,
    l_hip_roll: -0.0617, l_hip_pitch: 0.2147, l_knee: 0.686, l_ankle_pitch: 0.4404, l_ankle_roll: 0.0453, r_hip_yaw: -0.0868, r_hip_roll: 0.0111, r_hip_pitch: 0.3072, r_knee: 0.7385, r_ankle_pitch: 0.4005,
    r_ankle_roll: -0.0274}
- beat: 0.625
  pose: {head_pan: 0.011, head_tilt: -0.1287, l_shoulder_pitch: -0.0462, l_shoulder_roll: 0.141, l_elbow: 0.3656, r_shoulder_pitch: 0.0061, r_shoulder_roll: -0.1497, r_elbow: 0.2618, l_hip_yaw: -0.0783,
    l_hip_roll: -0.0616, l_hip_pitch: 0.2129, l_knee: 0.6858, l_ankle_pitch: 0.4415, l_ankle_roll: 0.0454, r_hip_yaw: -0.0806, r_hip_roll: 0.0113, r_hip_pitch: 0.308, r_knee: 0.7391, r_ankle_pitch: 0.3998,
    r_ankle_roll: -0.0275}
- beat: 0.75
  pose: {head_pan: 0.012, head_tilt: -0.1275, l_shoulder_pitch: -0.0405, l_shoulder_roll: 0.1389, l_elbow: 0.3633, r_shoulder_pitch: 0.0077, r_shoulder_roll: -0.1512, r_elbow: 0.2494, l_hip_yaw: -0.0746,
    l_hip_roll: -0.0617, l_hip_pitch: 0.2116, l_knee: 0.6856, l_ankle_pitch: 0.4422, l_ankle_roll: 0.0455, r_hip_yaw: -0.0769, r_hip_roll: 0.0113, r_hip_pitch: 0.3084, r_knee: 0.7396, r_ankle_pitch: 0.3995,
    r_ankle_roll: -0.0275}
- beat: 0.875
  pose: {head_pan: 0.0126, head_tilt: -0.1273, l_shoulder_pitch: -0.0373, l_shoulder_roll: 0.1375, l_elbow: 0.3614, r_shoulder_pitch: 0.0085, r_shoulder_roll: -0.1521, r_elbow: 0.2381, l_hip_yaw: -0.0729,
    l_hip_roll: -0.0612, l_hip_pitch: 0.2107, l_knee: 0.6861, l_ankle_pitch: 0.443, l_ankle_roll: 0.0454, r_hip_yaw: -0.0753, r_hip_roll: 0.0119, r_hip_pitch: 0.3078, r_knee: 0.7395, r_ankle_pitch: 0.3994,
    r_ankle_roll: -0.0277}
- beat: 1
  pose: {head_pan: 0.0127, head_tilt: -0.1277, l_shoulder_pitch: -0.0363, l_shoulder_roll: 0.1365, l_elbow: 0.3613, r_shoulder_pitch: 0.0082, r_shoulder_roll: -0.153, r_elbow: 0.2318, l_hip_yaw: -0.0724,
    l_hip_roll: -0.0598, l_hip_pitch: 0.2101, l_knee: 0.6872, l_ankle_pitch: 0.444, l_ankle_roll: 0.0451, r_hip_yaw: -0.0748, r_hip_roll: 0.0133, r_hip_pitch: 0.3065, r_knee: 0.7387, r_ankle_pitch: 0.3993,
    r_ankle_roll: -0.0281}
- beat: 1.125
  pose: {head_pan: 0.0123, head_tilt: -0.1275, l_shoulder_pitch: -0.0364, l_shoulder_roll: 0.1361, l_elbow: 0.3616, r_shoulder_pitch: 0.0076, r_shoulder_roll: -0.1546, r_elbow: 0.2316, l_hip_yaw: -0.0718,
    l_hip_roll: -0.058, l_hip_pitch: 0.2097, l_knee: 0.6886, l_ankle_pitch: 0.4452, l_ankle_roll: 0.0445, r_hip_yaw: -0.0742, r_hip_roll: 0.0151, r_hip_pitch: 0.3051, r_knee: 0.7376, r_ankle_pitch: 0.3989,
    r_ankle_roll: -0.0286}
- beat: 1.25
  pose: {head_pan: 0.0118, head_tilt: -0.1263, l_shoulder_pitch: -0.0372, l_shoulder_roll: 0.1366, l_elbow: 0.3611, r_shoulder_pitch: 0.0081, r_shoulder_roll: -0.1555, r_elbow: 0.2346, l_hip_yaw: -0.0699,
    l_hip_roll: -0.0561, l_hip_pitch: 0.2095, l_knee: 0.6898, l_ankle_pitch: 0.4463, l_ankle_roll: 0.0439, r_hip_yaw: -0.0724, r_hip_roll: 0.0171, r_hip_pitch: 0.3043, r_knee: 0.7364, r_ankle_pitch: 0.3981,
    r_ankle_roll: -0.0293}
- beat: 1.375
  pose: {head_pan: 0.0112, head_tilt: -0.1245, l_shoulder_pitch: -0.0387, l_shoulder_roll: 0.1377, l_elbow: 0.361, r_shoulder_pitch: 0.01, r_shoulder_roll: -0.1542, r_elbow: 0.239, l_hip_yaw: -0.067, l_hip_roll: -0.054,
    l_hip_pitch: 0.2094, l_knee: 0.6909, l_ankle_pitch: 0.4474, l_ankle_roll: 0.0432, r_hip_yaw: -0.0695, r_hip_roll: 0.0193, r_hip_pitch: 0.3042, r_knee: 0.7352, r_ankle_pitch: 0.397, r_ankle_roll: -0.0301}
- beat: 1.5
  pose: {head_pan: 0.0105, head_tilt: -0.1229, l_shoulder_pitch: -0.0409, l_shoulder_roll: 0.1392, l_elbow: 0.3629, r_shoulder_pitch: 0.0119, r_shoulder_roll: -0.1508, r_elbow: 0.2446, l_hip_yaw: -0.0643,
    l_hip_roll: -0.0518, l_hip_pitch: 0.2095, l_knee: 0.6921, l_ankle_pitch: 0.4485, l_ankle_roll: 0.0424, r_hip_yaw: -0.0668, r_hip_roll: 0.0216, r_hip_pitch: 0.304, r_knee: 0.7339, r_ankle_pitch: 0.3958,
    r_ankle_roll: -0.031}
- beat: 1.625
  pose: {head_pan: 0.0098, head_tilt: -0.1221, l_shoulder_pitch: -0.0431, l_shoulder_roll: 0.1408, l_elbow: 0.3668, r_shoulder_pitch: 0.012, r_shoulder_roll: -0.1466, r_elbow: 0.2519, l_hip_yaw: -0.0627,
    l_hip_roll: -0.0498, l_hip_pitch: 0.2094, l_knee: 0.6933, l_ankle_pitch: 0.4495, l_ankle_roll: 0.0416, r_hip_yaw: -0.0653, r_hip_roll: 0.0236, r_hip_pitch: 0.3034, r_knee: 0.7327, r_ankle_pitch: 0.395,
    r_ankle_roll: -0.0318}
- beat: 1.75
  pose: {head_pan: 0.0092, head_tilt: -0.122, l_shoulder_pitch: -0.0447, l_shoulder_roll: 0.1423, l_elbow: 0.3705, r_shoulder_pitch: 0.0105, r_shoulder_roll: -0.143, r_elbow: 0.2596, l_hip_yaw: -0.0623,
    l_hip_roll: -0.0481, l_hip_pitch: 0.2095, l_knee: 0.6944, l_ankle_pitch: 0.4503, l_ankle_roll: 0.041, r_hip_yaw: -0.0648, r_hip_roll: 0.0253, r_hip_pitch: 0.3026, r_knee: 0.7317, r_ankle_pitch: 0.3945,
    r_ankle_roll: -0.0325}
- beat: 1.875
  pose: {head_pan: 0.0086, head_tilt: -0.122, l_shoulder_pitch: -0.0458, l_shoulder_roll: 0.1435, l_elbow: 0.3728, r_shoulder_pitch: 0.0084, r_shoulder_roll: -0.1396, r_elbow: 0.2666, l_hip_yaw: -0.0624,
    l_hip_roll: -0.0467, l_hip_pitch: 0.2097, l_knee: 0.6953, l_ankle_pitch: 0.4508, l_ankle_roll: 0.0404, r_hip_yaw: -0.0649, r_hip_roll: 0.0267, r_hip_pitch: 0.3019, r_knee: 0.7308, r_ankle_pitch: 0.3942,
    r_ankle_roll: -0.033}
- beat: 2
  pose: {head_pan: 0.0082, head_tilt: -0.122, l_shoulder_pitch: -0.0468, l_shoulder_roll: 0.1446, l_elbow: 0.3734, r_shoulder_pitch: 0.0068, r_shoulder_roll: -0.1364, r_elbow: 0.2723, l_hip_yaw: -0.0625,
    l_hip_roll: -0.0455, l_hip_pitch: 0.2101, l_knee: 0.696, l_ankle_pitch: 0.4512, l_ankle_roll: 0.04, r_hip_yaw: -0.065, r_hip_roll: 0.0279, r_hip_pitch: 0.3015, r_knee: 0.73, r_ankle_pitch: 0.3938, r_ankle_roll: -0.0335}
- beat: 2.125
  pose: {head_pan: 0.008, head_tilt: -0.1221, l_shoulder_pitch: -0.0475, l_shoulder_roll: 0.1458, l_elbow: 0.3723, r_shoulder_pitch: 0.0067, r_shoulder_roll: -0.1336, r_elbow: 0.2763, l_hip_yaw: -0.062,
    l_hip_roll: -0.0445, l_hip_pitch: 0.2105, l_knee: 0.6965, l_ankle_pitch: 0.4515, l_ankle_roll: 0.0395, r_hip_yaw: -0.0645, r_hip_roll: 0.0289, r_hip_pitch: 0.3015, r_knee: 0.7293, r_ankle_pitch: 0.3933,
    r_ankle_roll: -0.0339}
- beat: 2.25
  pose: {head_pan: 0.0079, head_tilt: -0.1223, l_shoulder_pitch: -0.0477, l_shoulder_roll: 0.1474, l_elbow: 0.3703, r_shoulder_pitch: 0.0074, r_shoulder_roll: -0.132, r_elbow: 0.2794, l_hip_yaw: -0.0609,
    l_hip_roll: -0.0437, l_hip_pitch: 0.2107, l_knee: 0.6968, l_ankle_pitch: 0.4517, l_ankle_roll: 0.0392, r_hip_yaw: -0.0635, r_hip_roll: 0.0297, r_hip_pitch: 0.3017, r_knee: 0.7288, r_ankle_pitch: 0.3927,
    r_ankle_roll: -0.0343}
- beat: 2.375
  pose: {head_pan: 0.0078, head_tilt: -0.1227, l_shoulder_pitch: -0.047, l_shoulder_roll: 0.1497, l_elbow: 0.367, r_shoulder_pitch: 0.0077, r_shoulder_roll: -0.1315, r_elbow: 0.282, l_hip_yaw: -0.0598,
    l_hip_roll: -0.0431, l_hip_pitch: 0.2105, l_knee: 0.6971, l_ankle_pitch: 0.4521, l_ankle_roll: 0.039, r_hip_yaw: -0.0624, r_hip_roll: 0.0304, r_hip_pitch: 0.3017, r_knee: 0.7285, r_ankle_pitch: 0.3924,
    r_ankle_roll: -0.0346}
- beat: 2.5
  pose: {head_pan: 0.0076, head_tilt: -0.1236, l_shoulder_pitch: -0.0451, l_shoulder_roll: 0.1528, l_elbow: 0.3611, r_shoulder_pitch: 0.0069, r_shoulder_roll: -0.1317, r_elbow: 0.2839, l_hip_yaw: -0.0593,
    l_hip_roll: -0.0426, l_hip_pitch: 0.2099, l_knee: 0.6975, l_ankle_pitch: 0.4526, l_ankle_roll: 0.0387, r_hip_yaw: -0.0619, r_hip_roll: 0.0309, r_hip_pitch: 0.301, r_knee: 0.7285, r_ankle_pitch: 0.3925,
    r_ankle_roll: -0.0348}
- beat: 2.625
  pose: {head_pan: 0.0074, head_tilt: -0.1249, l_shoulder_pitch: -0.0434, l_shoulder_roll: 0.1561, l_elbow: 0.3537, r_shoulder_pitch: 0.0045, r_shoulder_roll: -0.132, r_elbow: 0.284, l_hip_yaw: -0.0595,
    l_hip_roll: -0.0422, l_hip_pitch: 0.2087, l_knee: 0.698, l_ankle_pitch: 0.4534, l_ankle_roll: 0.0385, r_hip_yaw: -0.0621, r_hip_roll: 0.0313, r_hip_pitch: 0.2996, r_knee: 0.7286, r_ankle_pitch: 0.3931,
    r_ankle_roll: -0.035}
- beat: 2.75
  pose: {head_pan: 0.0072, head_tilt: -0.1265, l_shoulder_pitch: -0.0449, l_shoulder_roll: 0.1587, l_elbow: 0.3511, r_shoulder_pitch: 0.0005, r_shoulder_roll: -0.1329, r_elbow: 0.2839, l_hip_yaw: -0.0599,
    l_hip_roll: -0.0422, l_hip_pitch: 0.2071, l_knee: 0.6984, l_ankle_pitch: 0.4543, l_ankle_roll: 0.0385, r_hip_yaw: -0.0626, r_hip_roll: 0.0313, r_hip_pitch: 0.2978, r_knee: 0.729, r_ankle_pitch: 0.3941,
    r_ankle_roll: -0.0351}
- beat: 2.875
  pose: {head_pan: 0.0072, head_tilt: -0.1285, l_shoulder_pitch: -0.0508, l_shoulder_roll: 0.1605, l_elbow: 0.3579, r_shoulder_pitch: -0.0053, r_shoulder_roll: -0.1352, r_elbow: 0.2854, l_hip_yaw: -0.0601,
    l_hip_roll: -0.0427, l_hip_pitch: 0.205, l_knee: 0.6984, l_ankle_pitch: 0.4551, l_ankle_roll: 0.0387, r_hip_yaw: -0.0629, r_hip_roll: 0.0308, r_hip_pitch: 0.2961, r_knee: 0.7299, r_ankle_pitch: 0.3955,
    r_ankle_roll: -0.0348}
- beat: 3
  pose: {head_pan: 0.0074, head_tilt: -0.1311, l_shoulder_pitch: -0.0591, l_shoulder_roll: 0.1619, l_elbow: 0.3722, r_shoulder_pitch: -0.0121, r_shoulder_roll: -0.1383, r_elbow: 0.2876, l_hip_yaw: -0.0606,
    l_hip_roll: -0.0441, l_hip_pitch: 0.2027, l_knee: 0.6979, l_ankle_pitch: 0.4556, l_ankle_roll: 0.0392, r_hip_yaw: -0.0635, r_hip_roll: 0.0294, r_hip_pitch: 0.2945, r_knee: 0.7313, r_ankle_pitch: 0.3972,
    r_ankle_roll: -0.0344}
- beat: 3.125
  pose: {head_pan: 0.0074, head_tilt: -0.1348, l_shoulder_pitch: -0.0648, l_shoulder_roll: 0.1627, l_elbow: 0.3863, r_shoulder_pitch: -0.0181, r_shoulder_roll: -0.1411, r_elbow: 0.286, l_hip_yaw: -0.0627,
    l_hip_roll: -0.0459, l_hip_pitch: 0.2004, l_knee: 0.6974, l_ankle_pitch: 0.4559, l_ankle_roll: 0.0399, r_hip_yaw: -0.0657, r_hip_roll: 0.0275, r_hip_pitch: 0.2924, r_knee: 0.733, r_ankle_pitch: 0.3994,
    r_ankle_roll: -0.0336}
- beat: 3.25
  pose: {head_pan: 0.0068, head_tilt: -0.1398, l_shoulder_pitch: -0.0651, l_shoulder_roll: 0.1628, l_elbow: 0.3939, r_shoulder_pitch: -0.0221, r_shoulder_roll: -0.1428, r_elbow: 0.279, l_hip_yaw: -0.0674,
    l_hip_roll: -0.0477, l_hip_pitch: 0.1983, l_knee: 0.6974, l_ankle_pitch: 0.456, l_ankle_roll: 0.0405, r_hip_yaw: -0.0705, r_hip_roll: 0.0256, r_hip_pitch: 0.2894, r_knee: 0.7344, r_ankle_pitch: 0.402,
    r_ankle_roll: -0.0329}
- beat: 3.375
  pose: {head_pan: 0.0055, head_tilt: -0.1459, l_shoulder_pitch: -0.0604, l_shoulder_roll: 0.1623, l_elbow: 0.3951, r_shoulder_pitch: -0.0241, r_shoulder_roll: -0.1439, r_elbow: 0.2694, l_hip_yaw: -0.0744,
    l_hip_roll: -0.0492, l_hip_pitch: 0.1971, l_knee: 0.6978, l_ankle_pitch: 0.4557, l_ankle_roll: 0.041, r_hip_yaw: -0.0776, r_hip_roll: 0.0239, r_hip_pitch: 0.2859, r_knee: 0.7354, r_ankle_pitch: 0.4046,
    r_ankle_roll: -0.0322}
- beat: 3.5
  pose: {head_pan: 0.0036, head_tilt: -0.1518, l_shoulder_pitch: -0.0523, l_shoulder_roll: 0.1614, l_elbow: 0.3922, r_shoulder_pitch: -0.0241, r_shoulder_roll: -0.1451, r_elbow: 0.2608, l_hip_yaw: -0.0828,
    l_hip_roll: -0.0506, l_hip_pitch: 0.1971, l_knee: 0.6983, l_ankle_pitch: 0.4549, l_ankle_roll: 0.0415, r_hip_yaw: -0.0862, r_hip_roll: 0.0223, r_hip_pitch: 0.2828, r_knee: 0.7358, r_ankle_pitch: 0.4068,
    r_ankle_roll: -0.0315}
- beat: 3.625
  pose: {head_pan: 0.0017, head_tilt: -0.156, l_shoulder_pitch: -0.0434, l_shoulder_roll: 0.1604, l_elbow: 0.3868, r_shoulder_pitch: -0.022, r_shoulder_roll: -0.1466, r_elbow: 0.2562, l_hip_yaw: -0.0914,
    l_hip_roll: -0.0521, l_hip_pitch: 0.1983, l_knee: 0.6984, l_ankle_pitch: 0.4533, l_ankle_roll: 0.042, r_hip_yaw: -0.0948, r_hip_roll: 0.0205, r_hip_pitch: 0.281, r_knee: 0.7361, r_ankle_pitch: 0.4084,
    r_ankle_roll: -0.0307}
- beat: 3.75
  pose: {head_pan: 0.0002, head_tilt: -0.1581, l_shoulder_pitch: -0.0368, l_shoulder_roll: 0.1602, l_elbow: 0.3806, r_shoulder_pitch: -0.0191, r_shoulder_roll: -0.1479, r_elbow: 0.2557, l_hip_yaw: -0.099,
    l_hip_roll: -0.0542, l_hip_pitch: 0.2, l_knee: 0.6978, l_ankle_pitch: 0.4513, l_ankle_roll: 0.0427, r_hip_yaw: -0.1024, r_hip_roll: 0.0182, r_hip_pitch: 0.2804, r_knee: 0.7366, r_ankle_pitch: 0.4097,
    r_ankle_roll: -0.0297}
- beat: 3.875
  pose: {head_pan: -0.0006, head_tilt: -0.1589, l_shoulder_pitch: -0.0335, l_shoulder_roll: 0.1607, l_elbow: 0.3755, r_shoulder_pitch: -0.0165, r_shoulder_roll: -0.1489, r_elbow: 0.2577, l_hip_yaw: -0.1056,
    l_hip_roll: -0.0567, l_hip_pitch: 0.2017, l_knee: 0.6966, l_ankle_pitch: 0.449, l_ankle_roll: 0.0434, r_hip_yaw: -0.1089, r_hip_roll: 0.0153, r_hip_pitch: 0.2808, r_knee: 0.7375, r_ankle_pitch: 0.4109,
    r_ankle_roll: -0.0287}
- beat: 4
  pose: {head_pan: -0.0009, head_tilt: -0.1586, l_shoulder_pitch: -0.0337, l_shoulder_roll: 0.1615, l_elbow: 0.373, r_shoulder_pitch: -0.0146, r_shoulder_roll: -0.1497, r_elbow: 0.2606, l_hip_yaw: -0.1115,
    l_hip_roll: -0.0598, l_hip_pitch: 0.2036, l_knee: 0.6947, l_ankle_pitch: 0.4463, l_ankle_roll: 0.0444, r_hip_yaw: -0.1147, r_hip_roll: 0.012, r_hip_pitch: 0.2821, r_knee: 0.7389, r_ankle_pitch: 0.412,
    r_ankle_roll: -0.0275}
- beat: 4.125
  pose: {head_pan: -0.001, head_tilt: -0.1575, l_shoulder_pitch: -0.037, l_shoulder_roll: 0.1612, l_elbow: 0.3737, r_shoulder_pitch: -0.0132, r_shoulder_roll: -0.1505, r_elbow: 0.2642, l_hip_yaw: -0.1173,
    l_hip_roll: -0.0634, l_hip_pitch: 0.2055, l_knee: 0.6924, l_ankle_pitch: 0.4434, l_ankle_roll: 0.0455, r_hip_yaw: -0.1204, r_hip_roll: 0.0081, r_hip_pitch: 0.2839, r_knee: 0.7405, r_ankle_pitch: 0.4133,
    r_ankle_roll: -0.0261}
- beat: 4.25
  pose: {head_pan: -0.0013, head_tilt: -0.1558, l_shoulder_pitch: -0.0412, l_shoulder_roll: 0.159, l_elbow: 0.3748, r_shoulder_pitch: -0.0121, r_shoulder_roll: -0.1512, r_elbow: 0.2695, l_hip_yaw: -0.1226,
    l_hip_roll: -0.067, l_hip_pitch: 0.2073, l_knee: 0.69, l_ankle_pitch: 0.4406, l_ankle_roll: 0.0467, r_hip_yaw: -0.1256, r_hip_roll: 0.0042, r_hip_pitch: 0.2858, r_knee: 0.7422, r_ankle_pitch: 0.4145,
    r_ankle_roll: -0.0246}
- beat: 4.375
  pose: {head_pan: -0.0016, head_tilt: -0.1535, l_shoulder_pitch: -0.0433, l_shoulder_roll: 0.1552, l_elbow: 0.3711, r_shoulder_pitch: -0.0109, r_shoulder_roll: -0.1517, r_elbow: 0.276, l_hip_yaw: -0.1259,
    l_hip_roll: -0.0701, l_hip_pitch: 0.2087, l_knee: 0.6879, l_ankle_pitch: 0.4383, l_ankle_roll: 0.0478, r_hip_yaw: -0.1288, r_hip_roll: 0.0009, r_hip_pitch: 0.2878, r_knee: 0.7438, r_ankle_pitch: 0.4153,
    r_ankle_roll: -0.0234}
- beat: 4.5
  pose: {head_pan: -0.0016, head_tilt: -0.1508, l_shoulder_pitch: -0.0428, l_shoulder_roll: 0.151, l_elbow: 0.3615, r_shoulder_pitch: -0.0091, r_shoulder_roll: -0.1516, r_elbow: 0.2812, l_hip_yaw: -0.1265,
    l_hip_roll: -0.0729, l_hip_pitch: 0.2093, l_knee: 0.6858, l_ankle_pitch: 0.4367, l_ankle_roll: 0.0487, r_hip_yaw: -0.1293, r_hip_roll: -0.0018, r_hip_pitch: 0.29, r_knee: 0.7455, r_ankle_pitch: 0.4158,
    r_ankle_roll: -0.0224}
- beat: 4.625
  pose: {head_pan: -0.0011, head_tilt: -0.1485, l_shoulder_pitch: -0.0413, l_shoulder_roll: 0.1482, l_elbow: 0.3515, r_shoulder_pitch: -0.0073, r_shoulder_roll: -0.1505, r_elbow: 0.2828, l_hip_yaw: -0.1251,
    l_hip_roll: -0.0758, l_hip_pitch: 0.2087, l_knee: 0.6836, l_ankle_pitch: 0.4355, l_ankle_roll: 0.0496, r_hip_yaw: -0.1279, r_hip_roll: -0.0047, r_hip_pitch: 0.292, r_knee: 0.7477, r_ankle_pitch: 0.4164,
    r_ankle_roll: -0.0215}
- beat: 4.75
  pose: {head_pan: -0.0, head_tilt: -0.1472, l_shoulder_pitch: -0.0404, l_shoulder_roll: 0.1472, l_elbow: 0.3471, r_shoulder_pitch: -0.0063, r_shoulder_roll: -0.1493, r_elbow: 0.2825, l_hip_yaw: -0.1236,
    l_hip_roll: -0.0794, l_hip_pitch: 0.2072, l_knee: 0.6812, l_ankle_pitch: 0.4345, l_ankle_roll: 0.0508, r_hip_yaw: -0.1264, r_hip_roll: -0.0083, r_hip_pitch: 0.2936, r_knee: 0.7506, r_ankle_pitch: 0.4177,
    r_ankle_roll: -0.0203}
- beat: 4.875
  pose: {head_pan: 0.0012, head_tilt: -0.1462, l_shoulder_pitch: -0.0395, l_shoulder_roll: 0.1471, l_elbow: 0.3468, r_shoulder_pitch: -0.0059, r_shoulder_roll: -0.1492, r_elbow: 0.2829, l_hip_yaw: -0.1225,
    l_hip_roll: -0.0835, l_hip_pitch: 0.2056, l_knee: 0.6785, l_ankle_pitch: 0.4334, l_ankle_roll: 0.0521, r_hip_yaw: -0.1253, r_hip_roll: -0.0124, r_hip_pitch: 0.2952, r_knee: 0.7539, r_ankle_pitch: 0.4192,
    r_ankle_roll: -0.0191}
- beat: 5
  pose: {head_pan: 0.0021, head_tilt: -0.1445, l_shoulder_pitch: -0.0376, l_shoulder_roll: 0.147, l_elbow: 0.3476, r_shoulder_pitch: -0.0059, r_shoulder_roll: -0.1509, r_elbow: 0.2854, l_hip_yaw: -0.1219,
    l_hip_roll: -0.0875, l_hip_pitch: 0.2046, l_knee: 0.6759, l_ankle_pitch: 0.4319, l_ankle_roll: 0.0534, r_hip_yaw: -0.1247, r_hip_roll: -0.0164, r_hip_pitch: 0.2971, r_knee: 0.7569, r_ankle_pitch: 0.4205,
    r_ankle_roll: -0.0177}
- beat: 5.125
  pose: {head_pan: 0.0025, head_tilt: -0.1421, l_shoulder_pitch: -0.0349, l_shoulder_roll: 0.147, l_elbow: 0.349, r_shoulder_pitch: -0.0066, r_shoulder_roll: -0.154, r_elbow: 0.2903, l_hip_yaw: -0.1225,
    l_hip_roll: -0.0909, l_hip_pitch: 0.2046, l_knee: 0.6736, l_ankle_pitch: 0.4302, l_ankle_roll: 0.0545, r_hip_yaw: -0.1253, r_hip_roll: -0.0199, r_hip_pitch: 0.2992, r_knee: 0.7593, r_ankle_pitch: 0.4214,
    r_ankle_roll: -0.0165}
- beat: 5.25
  pose: {head_pan: 0.0027, head_tilt: -0.1396, l_shoulder_pitch: -0.0321, l_shoulder_roll: 0.1468, l_elbow: 0.3512, r_shoulder_pitch: -0.0082, r_shoulder_roll: -0.1577, r_elbow: 0.2962, l_hip_yaw: -0.1242,
    l_hip_roll: -0.0936, l_hip_pitch: 0.2053, l_knee: 0.6719, l_ankle_pitch: 0.4285, l_ankle_roll: 0.0554, r_hip_yaw: -0.1269, r_hip_roll: -0.0228, r_hip_pitch: 0.3009, r_knee: 0.7609, r_ankle_pitch: 0.4221,
    r_ankle_roll: -0.0155}
- beat: 5.375
  pose: {head_pan: 0.0028, head_tilt: -0.1375, l_shoulder_pitch: -0.0297, l_shoulder_roll: 0.1457, l_elbow: 0.3525, r_shoulder_pitch: -0.01, r_shoulder_roll: -0.161, r_elbow: 0.3008, l_hip_yaw: -0.126,
    l_hip_roll: -0.0957, l_hip_pitch: 0.206, l_knee: 0.6705, l_ankle_pitch: 0.4271, l_ankle_roll: 0.0561, r_hip_yaw: -0.1287, r_hip_roll: -0.025, r_hip_pitch: 0.3022, r_knee: 0.7621, r_ankle_pitch: 0.4226,
    r_ankle_roll: -0.0146}
- beat: 5.5
  pose: {head_pan: 0.0031, head_tilt: -0.1363, l_shoulder_pitch: -0.028, l_shoulder_roll: 0.1434, l_elbow: 0.352, r_shoulder_pitch: -0.0114, r_shoulder_roll: -0.1634, r_elbow: 0.3029, l_hip_yaw: -0.1271,
    l_hip_roll: -0.0975, l_hip_pitch: 0.206, l_knee: 0.6694, l_ankle_pitch: 0.4262, l_ankle_roll: 0.0568, r_hip_yaw: -0.1297, r_hip_roll: -0.0269, r_hip_pitch: 0.303, r_knee: 0.7633, r_ankle_pitch: 0.4233,
    r_ankle_roll: -0.0139}
- beat: 5.625
  pose: {head_pan: 0.0036, head_tilt: -0.1361, l_shoulder_pitch: -0.0274, l_shoulder_roll: 0.1413, l_elbow: 0.3509, r_shoulder_pitch: -0.0132, r_shoulder_roll: -0.1653, r_elbow: 0.3038, l_hip_yaw: -0.1276,
    l_hip_roll: -0.0993, l_hip_pitch: 0.2053, l_knee: 0.6685, l_ankle_pitch: 0.4257, l_ankle_roll: 0.0575, r_hip_yaw: -0.1302, r_hip_roll: -0.0288, r_hip_pitch: 0.3032, r_knee: 0.7646, r_ankle_pitch: 0.4242,
    r_ankle_roll: -0.0131}
- beat: 5.75
  pose: {head_pan: 0.0041, head_tilt: -0.1366, l_shoulder_pitch: -0.0279, l_shoulder_roll: 0.1407, l_elbow: 0.3512, r_shoulder_pitch: -0.0156, r_shoulder_roll: -0.168, r_elbow: 0.3048, l_hip_yaw: -0.1282,
    l_hip_roll: -0.101, l_hip_pitch: 0.2043, l_knee: 0.6678, l_ankle_pitch: 0.4255, l_ankle_roll: 0.0581, r_hip_yaw: -0.1309, r_hip_roll: -0.0305, r_hip_pitch: 0.3029, r_knee: 0.766, r_ankle_pitch: 0.4253,
    r_ankle_roll: -0.0125}
- beat: 5.875
  pose: {head_pan: 0.0044, head_tilt: -0.1372, l_shoulder_pitch: -0.0294, l_shoulder_roll: 0.1418, l_elbow: 0.3532, r_shoulder_pitch: -0.0175, r_shoulder_roll: -0.1715, r_elbow: 0.3053, l_hip_yaw: -0.1293,
    l_hip_roll: -0.1023, l_hip_pitch: 0.2038, l_knee: 0.6672, l_ankle_pitch: 0.4252, l_ankle_roll: 0.0585, r_hip_yaw: -0.132, r_hip_roll: -0.0319, r_hip_pitch: 0.3027, r_knee: 0.7669, r_ankle_pitch: 0.4261,
    r_ankle_roll: -0.0119}
- beat: 6
  pose: {head_pan: 0.0046, head_tilt: -0.1374, l_shoulder_pitch: -0.0311, l_shoulder_roll: 0.144, l_elbow: 0.3563, r_shoulder_pitch: -0.018, r_shoulder_roll: -0.1752, r_elbow: 0.3048, l_hip_yaw: -0.1304,
    l_hip_roll: -0.1029, l_hip_pitch: 0.2042, l_knee: 0.6669, l_ankle_pitch: 0.4247, l_ankle_roll: 0.0588, r_hip_yaw: -0.1331, r_hip_roll: -0.0326, r_hip_pitch: 0.303, r_knee: 0.7671, r_ankle_pitch: 0.4264,
    r_ankle_roll: -0.0116}
- beat: 6.125
  pose: {head_pan: 0.0047, head_tilt: -0.137, l_shoulder_pitch: -0.0323, l_shoulder_roll: 0.1464, l_elbow: 0.3601, r_shoulder_pitch: -0.0168, r_shoulder_roll: -0.1777, r_elbow: 0.3036, l_hip_yaw: -0.1311,
    l_hip_roll: -0.103, l_hip_pitch: 0.2052, l_knee: 0.6666, l_ankle_pitch: 0.4241, l_ankle_roll: 0.0588, r_hip_yaw: -0.1338, r_hip_roll: -0.0327, r_hip_pitch: 0.3039, r_knee: 0.767, r_ankle_pitch: 0.426,
    r_ankle_roll: -0.0116}
- beat: 6.25
  pose: {head_pan: 0.0052, head_tilt: -0.1368, l_shoulder_pitch: -0.0338, l_shoulder_roll: 0.1482, l_elbow: 0.3636, r_shoulder_pitch: -0.0143, r_shoulder_roll: -0.178, r_elbow: 0.3012, l_hip_yaw: -0.1309,
    l_hip_roll: -0.103, l_hip_pitch: 0.2059, l_knee: 0.6663, l_ankle_pitch: 0.4237, l_ankle_roll: 0.0587, r_hip_yaw: -0.1335, r_hip_roll: -0.0327, r_hip_pitch: 0.3047, r_knee: 0.7669, r_ankle_pitch: 0.4257,
    r_ankle_roll: -0.0116}
- beat: 6.375
  pose: {head_pan: 0.0059, head_tilt: -0.1368, l_shoulder_pitch: -0.0362, l_shoulder_roll: 0.1491, l_elbow: 0.3662, r_shoulder_pitch: -0.0112, r_shoulder_roll: -0.1764, r_elbow: 0.2971, l_hip_yaw: -0.1295,
    l_hip_roll: -0.1034, l_hip_pitch: 0.2057, l_knee: 0.6658, l_ankle_pitch: 0.4237, l_ankle_roll: 0.0588, r_hip_yaw: -0.1321, r_hip_roll: -0.033, r_hip_pitch: 0.3055, r_knee: 0.7673, r_ankle_pitch: 0.4255,
    r_ankle_roll: -0.0116}
- beat: 6.5
  pose: {head_pan: 0.0068, head_tilt: -0.137, l_shoulder_pitch: -0.0399, l_shoulder_roll: 0.1499, l_elbow: 0.3686, r_shoulder_pitch: -0.0086, r_shoulder_roll: -0.1738, r_elbow: 0.2922, l_hip_yaw: -0.1275,
    l_hip_roll: -0.1041, l_hip_pitch: 0.205, l_knee: 0.6652, l_ankle_pitch: 0.4237, l_ankle_roll: 0.059, r_hip_yaw: -0.1301, r_hip_roll: -0.0336, r_hip_pitch: 0.3062, r_knee: 0.7681, r_ankle_pitch: 0.4257,
    r_ankle_roll: -0.0115}
- beat: 6.625
  pose: {head_pan: 0.0076, head_tilt: -0.1369, l_shoulder_pitch: -0.0446, l_shoulder_roll: 0.1511, l_elbow: 0.3732, r_shoulder_pitch: -0.0081, r_shoulder_roll: -0.1714, r_elbow: 0.2882, l_hip_yaw: -0.1266,
    l_hip_roll: -0.1046, l_hip_pitch: 0.2044, l_knee: 0.6648, l_ankle_pitch: 0.4238, l_ankle_roll: 0.0591, r_hip_yaw: -0.1292, r_hip_roll: -0.0341, r_hip_pitch: 0.3065, r_knee: 0.7687, r_ankle_pitch: 0.426,
    r_ankle_roll: -0.0115}
- beat: 6.75
  pose: {head_pan: 0.0079, head_tilt: -0.1369, l_shoulder_pitch: -0.0493, l_shoulder_roll: 0.1529, l_elbow: 0.3803, r_shoulder_pitch: -0.0091, r_shoulder_roll: -0.1693, r_elbow: 0.2844, l_hip_yaw: -0.1272,
    l_hip_roll: -0.1044, l_hip_pitch: 0.2042, l_knee: 0.665, l_ankle_pitch: 0.4241, l_ankle_roll: 0.0589, r_hip_yaw: -0.1298, r_hip_roll: -0.0339, r_hip_pitch: 0.3058, r_knee: 0.7687, r_ankle_pitch: 0.4263,
    r_ankle_roll: -0.0116}
- beat: 6.875
  pose: {head_pan: 0.0077, head_tilt: -0.1378, l_shoulder_pitch: -0.0532, l_shoulder_roll: 0.1546, l_elbow: 0.3872, r_shoulder_pitch: -0.0111, r_shoulder_roll: -0.1665, r_elbow: 0.2793, l_hip_yaw: -0.1283,
    l_hip_roll: -0.1035, l_hip_pitch: 0.2034, l_knee: 0.6659, l_ankle_pitch: 0.425, l_ankle_roll: 0.0586, r_hip_yaw: -0.131, r_hip_roll: -0.0331, r_hip_pitch: 0.3039, r_knee: 0.7682, r_ankle_pitch: 0.4269,
    r_ankle_roll: -0.0119}
- beat: 7
  pose: {head_pan: 0.0072, head_tilt: -0.14, l_shoulder_pitch: -0.057, l_shoulder_roll: 0.1559, l_elbow: 0.3927, r_shoulder_pitch: -0.014, r_shoulder_roll: -0.1627, r_elbow: 0.2732, l_hip_yaw: -0.1283,
    l_hip_roll: -0.1022, l_hip_pitch: 0.2011, l_knee: 0.6674, l_ankle_pitch: 0.4269, l_ankle_roll: 0.0581, r_hip_yaw: -0.1311, r_hip_roll: -0.0317, r_hip_pitch: 0.3006, r_knee: 0.7677, r_ankle_pitch: 0.4278,
    r_ankle_roll: -0.0125}
- beat: 7.125
  pose: {head_pan: 0.0066, head_tilt: -0.1427, l_shoulder_pitch: -0.0623, l_shoulder_roll: 0.1568, l_elbow: 0.398, r_shoulder_pitch: -0.0173, r_shoulder_roll: -0.1588, r_elbow: 0.2665, l_hip_yaw: -0.1261,
    l_hip_roll: -0.1008, l_hip_pitch: 0.1971, l_knee: 0.6692, l_ankle_pitch: 0.4298, l_ankle_roll: 0.0576, r_hip_yaw: -0.1291, r_hip_roll: -0.0301, r_hip_pitch: 0.2964, r_knee: 0.7676, r_ankle_pitch: 0.429,
    r_ankle_roll: -0.0131}
- beat: 7.25
  pose: {head_pan: 0.0063, head_tilt: -0.1444, l_shoulder_pitch: -0.0678, l_shoulder_roll: 0.1575, l_elbow: 0.402, r_shoulder_pitch: -0.0197, r_shoulder_roll: -0.1555, r_elbow: 0.258, l_hip_yaw: -0.1217,
    l_hip_roll: -0.0992, l_hip_pitch: 0.1925, l_knee: 0.6709, l_ankle_pitch: 0.4331, l_ankle_roll: 0.0571, r_hip_yaw: -0.1249, r_hip_roll: -0.0284, r_hip_pitch: 0.2925, r_knee: 0.7678, r_ankle_pitch: 0.4301,
    r_ankle_roll: -0.0138}
- beat: 7.375
  pose: {head_pan: 0.0062, head_tilt: -0.145, l_shoulder_pitch: -0.0707, l_shoulder_roll: 0.1576, l_elbow: 0.4, r_shoulder_pitch: -0.0217, r_shoulder_roll: -0.1528, r_elbow: 0.2485, l_hip_yaw: -0.1161,
    l_hip_roll: -0.0976, l_hip_pitch: 0.1881, l_knee: 0.6724, l_ankle_pitch: 0.4363, l_ankle_roll: 0.0566, r_hip_yaw: -0.1195, r_hip_roll: -0.0265, r_hip_pitch: 0.2894, r_knee: 0.7679, r_ankle_pitch: 0.4307,
    r_ankle_roll: -0.0146}
- beat: 7.5
  pose: {head_pan: 0.0059, head_tilt: -0.1451, l_shoulder_pitch: -0.0699, l_shoulder_roll: 0.1569, l_elbow: 0.3907, r_shoulder_pitch: -0.0254, r_shoulder_roll: -0.1501, r_elbow: 0.2406, l_hip_yaw: -0.1101,
    l_hip_roll: -0.0956, l_hip_pitch: 0.1841, l_knee: 0.6739, l_ankle_pitch: 0.4395, l_ankle_roll: 0.056, r_hip_yaw: -0.1137, r_hip_roll: -0.0242, r_hip_pitch: 0.2867, r_knee: 0.7677, r_ankle_pitch: 0.431,
    r_ankle_roll: -0.0156}
- beat: 7.625
  pose: {head_pan: 0.0052, head_tilt: -0.145, l_shoulder_pitch: -0.0682, l_shoulder_roll: 0.1551, l_elbow: 0.379, r_shoulder_pitch: -0.032, r_shoulder_roll: -0.1475, r_elbow: 0.2367, l_hip_yaw: -0.1043,
    l_hip_roll: -0.0932, l_hip_pitch: 0.1806, l_knee: 0.6755, l_ankle_pitch: 0.4426, l_ankle_roll: 0.0552, r_hip_yaw: -0.1081, r_hip_roll: -0.0215, r_hip_pitch: 0.2842, r_knee: 0.7672, r_ankle_pitch: 0.4309,
    r_ankle_roll: -0.0166}
- beat: 7.75
  pose: {head_pan: 0.0044, head_tilt: -0.1446, l_shoulder_pitch: -0.0685, l_shoulder_roll: 0.1522, l_elbow: 0.3703, r_shoulder_pitch: -0.0405, r_shoulder_roll: -0.1462, r_elbow: 0.236, l_hip_yaw: -0.0987,
    l_hip_roll: -0.0904, l_hip_pitch: 0.1778, l_knee: 0.6772, l_ankle_pitch: 0.4456, l_ankle_roll: 0.0544, r_hip_yaw: -0.1026, r_hip_roll: -0.0184, r_hip_pitch: 0.2821, r_knee: 0.7662, r_ankle_pitch: 0.4305,
    r_ankle_roll: -0.0177}
- beat: 7.875
  pose: {head_pan: 0.0039, head_tilt: -0.1439, l_shoulder_pitch: -0.0719, l_shoulder_roll: 0.149, l_elbow: 0.3654, r_shoulder_pitch: -0.0495, r_shoulder_roll: -0.1473, r_elbow: 0.2375, l_hip_yaw: -0.0926,
    l_hip_roll: -0.0875, l_hip_pitch: 0.1749, l_knee: 0.6788, l_ankle_pitch: 0.4486, l_ankle_roll: 0.0537, r_hip_yaw: -0.0966, r_hip_roll: -0.0153, r_hip_pitch: 0.2801, r_knee: 0.7652, r_ankle_pitch: 0.43,
    r_ankle_roll: -0.0187}
- beat: 8
  pose: {head_pan: 0.004, head_tilt: -0.1434, l_shoulder_pitch: -0.078, l_shoulder_roll: 0.1464, l_elbow: 0.3639, r_shoulder_pitch: -0.0577, r_shoulder_roll: -0.1507, r_elbow: 0.2406, l_hip_yaw: -0.0852,
    l_hip_roll: -0.0851, l_hip_pitch: 0.1711, l_knee: 0.6802, l_ankle_pitch: 0.452, l_ankle_roll: 0.0531, r_hip_yaw: -0.0894, r_hip_roll: -0.0126, r_hip_pitch: 0.2781, r_knee: 0.7649, r_ankle_pitch: 0.4299,
    r_ankle_roll: -0.0196}
- beat: 8.125
  pose: {head_pan: 0.0048, head_tilt: -0.143, l_shoulder_pitch: -0.0843, l_shoulder_roll: 0.1449, l_elbow: 0.3635, r_shoulder_pitch: -0.0632, r_shoulder_roll: -0.1553, r_elbow: 0.2446, l_hip_yaw: -0.0759,
    l_hip_roll: -0.0833, l_hip_pitch: 0.1663, l_knee: 0.6809, l_ankle_pitch: 0.4554, l_ankle_roll: 0.0527, r_hip_yaw: -0.0802, r_hip_roll: -0.0105, r_hip_pitch: 0.2765, r_knee: 0.7654, r_ankle_pitch: 0.4298,
    r_ankle_roll: -0.0203}
- beat: 8.25
  pose: {head_pan: 0.0057, head_tilt: -0.1416, l_shoulder_pitch: -0.0861, l_shoulder_roll: 0.1446, l_elbow: 0.3591, r_shoulder_pitch: -0.0662, r_shoulder_roll: -0.16, r_elbow: 0.2501, l_hip_yaw: -0.0654,
    l_hip_roll: -0.0815, l_hip_pitch: 0.1624, l_knee: 0.6814, l_ankle_pitch: 0.4583, l_ankle_roll: 0.0522, r_hip_yaw: -0.0699, r_hip_roll: -0.0083, r_hip_pitch: 0.2764, r_knee: 0.7659, r_ankle_pitch: 0.429,
    r_ankle_roll: -0.0211}
- beat: 8.375
  pose: {head_pan: 0.0061, head_tilt: -0.1389, l_shoulder_pitch: -0.0819, l_shoulder_roll: 0.145, l_elbow: 0.3491, r_shoulder_pitch: -0.0691, r_shoulder_roll: -0.1648, r_elbow: 0.2598, l_hip_yaw: -0.0551,
    l_hip_roll: -0.0788, l_hip_pitch: 0.1604, l_knee: 0.682, l_ankle_pitch: 0.4606, l_ankle_roll: 0.0514, r_hip_yaw: -0.0596, r_hip_roll: -0.0053, r_hip_pitch: 0.2776, r_knee: 0.7653, r_ankle_pitch: 0.427,
    r_ankle_roll: -0.0222}
- beat: 8.5
  pose: {head_pan: 0.0058, head_tilt: -0.1357, l_shoulder_pitch: -0.0735, l_shoulder_roll: 0.1454, l_elbow: 0.3372, r_shoulder_pitch: -0.0729, r_shoulder_roll: -0.1693, r_elbow: 0.2739, l_hip_yaw: -0.0462,
    l_hip_roll: -0.0752, l_hip_pitch: 0.1601, l_knee: 0.683, l_ankle_pitch: 0.4624, l_ankle_roll: 0.0503, r_hip_yaw: -0.0507, r_hip_roll: -0.0016, r_hip_pitch: 0.2793, r_knee: 0.7637, r_ankle_pitch: 0.4241,
    r_ankle_roll: -0.0235}
- beat: 8.625
  pose: {head_pan: 0.0053, head_tilt: -0.1334, l_shoulder_pitch: -0.0645, l_shoulder_roll: 0.1447, l_elbow: 0.3292, r_shoulder_pitch: -0.0765, r_shoulder_roll: -0.1727, r_elbow: 0.2876, l_hip_yaw: -0.0395,
    l_hip_roll: -0.0716, l_hip_pitch: 0.1607, l_knee: 0.6843, l_ankle_pitch: 0.4638, l_ankle_roll: 0.0492, r_hip_yaw: -0.0439, r_hip_roll: 0.0022, r_hip_pitch: 0.2807, r_knee: 0.7615, r_ankle_pitch: 0.4212,
    r_ankle_roll: -0.0247}
- beat: 8.75
  pose: {head_pan: 0.0049, head_tilt: -0.1322, l_shoulder_pitch: -0.0579, l_shoulder_roll: 0.1436, l_elbow: 0.3272, r_shoulder_pitch: -0.0779, r_shoulder_roll: -0.1748, r_elbow: 0.2968, l_hip_yaw: -0.0344,
    l_hip_roll: -0.0684, l_hip_pitch: 0.1615, l_knee: 0.6855, l_ankle_pitch: 0.4649, l_ankle_roll: 0.0482, r_hip_yaw: -0.0388, r_hip_roll: 0.0055, r_hip_pitch: 0.2818, r_knee: 0.7595, r_ankle_pitch: 0.4187,
    r_ankle_roll: -0.0258}
- beat: 8.875
  pose: {head_pan: 0.0042, head_tilt: -0.1313, l_shoulder_pitch: -0.0547, l_shoulder_roll: 0.1426, l_elbow: 0.3287, r_shoulder_pitch: -0.0771, r_shoulder_roll: -0.1758, r_elbow: 0.3022, l_hip_yaw: -0.0298,
    l_hip_roll: -0.0655, l_hip_pitch: 0.1622, l_knee: 0.6867, l_ankle_pitch: 0.466, l_ankle_roll: 0.0473, r_hip_yaw: -0.0341, r_hip_roll: 0.0085, r_hip_pitch: 0.2827, r_knee: 0.7577, r_ankle_pitch: 0.4165,
    r_ankle_roll: -0.0268}
- beat: 9
  pose: {head_pan: 0.0033, head_tilt: -0.1299, l_shoulder_pitch: -0.0546, l_shoulder_roll: 0.1417, l_elbow: 0.3304, r_shoulder_pitch: -0.075, r_shoulder_roll: -0.1759, r_elbow: 0.3052, l_hip_yaw: -0.0249,
    l_hip_roll: -0.0624, l_hip_pitch: 0.163, l_knee: 0.6879, l_ankle_pitch: 0.467, l_ankle_roll: 0.0463, r_hip_yaw: -0.0292, r_hip_roll: 0.0117, r_hip_pitch: 0.2838, r_knee: 0.7557, r_ankle_pitch: 0.4141,
    r_ankle_roll: -0.0279}
- beat: 9.125
  pose: {head_pan: 0.0023, head_tilt: -0.1282, l_shoulder_pitch: -0.057, l_shoulder_roll: 0.1402, l_elbow: 0.3293, r_shoulder_pitch: -0.0719, r_shoulder_roll: -0.1751, r_elbow: 0.3066, l_hip_yaw: -0.0198,
    l_hip_roll: -0.0592, l_hip_pitch: 0.164, l_knee: 0.689, l_ankle_pitch: 0.4682, l_ankle_roll: 0.0453, r_hip_yaw: -0.024, r_hip_roll: 0.015, r_hip_pitch: 0.2852, r_knee: 0.7536, r_ankle_pitch: 0.4116,
    r_ankle_roll: -0.029}
- beat: 9.25
  pose: {head_pan: 0.0015, head_tilt: -0.1267, l_shoulder_pitch: -0.0599, l_shoulder_roll: 0.138, l_elbow: 0.3256, r_shoulder_pitch: -0.0689, r_shoulder_roll: -0.1729, r_elbow: 0.3077, l_hip_yaw: -0.0147,
    l_hip_roll: -0.0561, l_hip_pitch: 0.165, l_knee: 0.6901, l_ankle_pitch: 0.4692, l_ankle_roll: 0.0442, r_hip_yaw: -0.0189, r_hip_roll: 0.0181, r_hip_pitch: 0.2866, r_knee: 0.7516, r_ankle_pitch: 0.4092,
    r_ankle_roll: -0.0301}
- beat: 9.375
  pose: {head_pan: 0.0006, head_tilt: -0.1257, l_shoulder_pitch: -0.0616, l_shoulder_roll: 0.1351, l_elbow: 0.3208, r_shoulder_pitch: -0.0665, r_shoulder_roll: -0.1695, r_elbow: 0.3097, l_hip_yaw: -0.0099,
    l_hip_roll: -0.0534, l_hip_pitch: 0.166, l_knee: 0.6909, l_ankle_pitch: 0.4701, l_ankle_roll: 0.0433, r_hip_yaw: -0.014, r_hip_roll: 0.0208, r_hip_pitch: 0.2881, r_knee: 0.7498, r_ankle_pitch: 0.4069,
    r_ankle_roll: -0.031}
- beat: 9.5
  pose: {head_pan: -0.0003, head_tilt: -0.1252, l_shoulder_pitch: -0.0623, l_shoulder_roll: 0.1323, l_elbow: 0.3168, r_shoulder_pitch: -0.0645, r_shoulder_roll: -0.1656, r_elbow: 0.3124, l_hip_yaw: -0.0051,
    l_hip_roll: -0.051, l_hip_pitch: 0.167, l_knee: 0.6916, l_ankle_pitch: 0.4709, l_ankle_roll: 0.0425, r_hip_yaw: -0.0091, r_hip_roll: 0.0233, r_hip_pitch: 0.2898, r_knee: 0.7482, r_ankle_pitch: 0.4047,
    r_ankle_roll: -0.0319}
- beat: 9.625
  pose: {head_pan: -0.0008, head_tilt: -0.1257, l_shoulder_pitch: -0.0634, l_shoulder_roll: 0.131, l_elbow: 0.3144, r_shoulder_pitch: -0.0612, r_shoulder_roll: -0.1622, r_elbow: 0.3143, l_hip_yaw: -0.0002,
    l_hip_roll: -0.0488, l_hip_pitch: 0.1675, l_knee: 0.6922, l_ankle_pitch: 0.4717, l_ankle_roll: 0.0417, r_hip_yaw: -0.0041, r_hip_roll: 0.0255, r_hip_pitch: 0.2912, r_knee: 0.7469, r_ankle_pitch: 0.4028,
    r_ankle_roll: -0.0327}
- beat: 9.75
  pose: {head_pan: -0.001, head_tilt: -0.1279, l_shoulder_pitch: -0.0654, l_shoulder_roll: 0.1307, l_elbow: 0.3121, r_shoulder_pitch: -0.0562, r_shoulder_roll: -0.1593, r_elbow: 0.3143, l_hip_yaw: 0.0042,
    l_hip_roll: -0.0465, l_hip_pitch: 0.1676, l_knee: 0.693, l_ankle_pitch: 0.4727, l_ankle_roll: 0.0408, r_hip_yaw: 0.0003, r_hip_roll: 0.0278, r_hip_pitch: 0.2919, r_knee: 0.7457, r_ankle_pitch: 0.4011,
    r_ankle_roll: -0.0336}
- beat: 9.875
  pose: {head_pan: -0.001, head_tilt: -0.1312, l_shoulder_pitch: -0.0667, l_shoulder_roll: 0.1302, l_elbow: 0.308, r_shoulder_pitch: -0.0511, r_shoulder_roll: -0.1565, r_elbow: 0.3132, l_hip_yaw: 0.0074,
    l_hip_roll: -0.0441, l_hip_pitch: 0.1678, l_knee: 0.6941, l_ankle_pitch: 0.4737, l_ankle_roll: 0.04, r_hip_yaw: 0.0035, r_hip_roll: 0.0301, r_hip_pitch: 0.2921, r_knee: 0.7443, r_ankle_pitch: 0.3997,
    r_ankle_roll: -0.0344}
- beat: 10
  pose: {head_pan: -0.0009, head_tilt: -0.1346, l_shoulder_pitch: -0.066, l_shoulder_roll: 0.1291, l_elbow: 0.3018, r_shoulder_pitch: -0.048, r_shoulder_roll: -0.154, r_elbow: 0.3132, l_hip_yaw: 0.0091,
    l_hip_roll: -0.0418, l_hip_pitch: 0.1688, l_knee: 0.6954, l_ankle_pitch: 0.4744, l_ankle_roll: 0.0392, r_hip_yaw: 0.0052, r_hip_roll: 0.0325, r_hip_pitch: 0.2923, r_knee: 0.7426, r_ankle_pitch: 0.3982,
    r_ankle_roll: -0.0352}
- beat: 10.125
  pose: {head_pan: -0.0008, head_tilt: -0.1372, l_shoulder_pitch: -0.0627, l_shoulder_roll: 0.1285, l_elbow: 0.2947, r_shoulder_pitch: -0.0478, r_shoulder_roll: -0.1527, r_elbow: 0.3159, l_hip_yaw: 0.0091,
    l_hip_roll: -0.0396, l_hip_pitch: 0.1705, l_knee: 0.6966, l_ankle_pitch: 0.4747, l_ankle_roll: 0.0385, r_hip_yaw: 0.0052, r_hip_roll: 0.0347, r_hip_pitch: 0.2925, r_knee: 0.7407, r_ankle_pitch: 0.3968,
    r_ankle_roll: -0.0359}
- beat: 10.25
  pose: {head_pan: -0.0008, head_tilt: -0.139, l_shoulder_pitch: -0.0574, l_shoulder_roll: 0.1292, l_elbow: 0.2873, r_shoulder_pitch: -0.0491, r_shoulder_roll: -0.1527, r_elbow: 0.3196, l_hip_yaw: 0.0079,
    l_hip_roll: -0.0381, l_hip_pitch: 0.1723, l_knee: 0.6976, l_ankle_pitch: 0.4746, l_ankle_roll: 0.038, r_hip_yaw: 0.0042, r_hip_roll: 0.0362, r_hip_pitch: 0.2927, r_knee: 0.739, r_ankle_pitch: 0.3957,
    r_ankle_roll: -0.0364}
- beat: 10.375
  pose: {head_pan: -0.0005, head_tilt: -0.1405, l_shoulder_pitch: -0.0514, l_shoulder_roll: 0.1303, l_elbow: 0.2799, r_shoulder_pitch: -0.0503, r_shoulder_roll: -0.1531, r_elbow: 0.3222, l_hip_yaw: 0.0065,
    l_hip_roll: -0.0373, l_hip_pitch: 0.1738, l_knee: 0.6982, l_ankle_pitch: 0.4743, l_ankle_roll: 0.0377, r_hip_yaw: 0.0028, r_hip_roll: 0.037, r_hip_pitch: 0.2928, r_knee: 0.738, r_ankle_pitch: 0.395,
    r_ankle_roll: -0.0367}
- beat: 10.5
  pose: {head_pan: 0.0005, head_tilt: -0.142, l_shoulder_pitch: -0.0467, l_shoulder_roll: 0.1306, l_elbow: 0.2733, r_shoulder_pitch: -0.05, r_shoulder_roll: -0.1531, r_elbow: 0.3222, l_hip_yaw: 0.0058,
    l_hip_roll: -0.0368, l_hip_pitch: 0.175, l_knee: 0.6985, l_ankle_pitch: 0.4739, l_ankle_roll: 0.0376, r_hip_yaw: 0.0021, r_hip_roll: 0.0375, r_hip_pitch: 0.2933, r_knee: 0.7372, r_ankle_pitch: 0.3944,
    r_ankle_roll: -0.0368}
- beat: 10.625
  pose: {head_pan: 0.0016, head_tilt: -0.1431, l_shoulder_pitch: -0.0448, l_shoulder_roll: 0.13, l_elbow: 0.2687, r_shoulder_pitch: -0.0477, r_shoulder_roll: -0.1529, r_elbow: 0.3197, l_hip_yaw: 0.0062,
    l_hip_roll: -0.0359, l_hip_pitch: 0.1765, l_knee: 0.6989, l_ankle_pitch: 0.4737, l_ankle_roll: 0.0373, r_hip_yaw: 0.0026, r_hip_roll: 0.0384, r_hip_pitch: 0.2942, r_knee: 0.7362, r_ankle_pitch: 0.3933,
    r_ankle_roll: -0.0371}
- beat: 10.75
  pose: {head_pan: 0.0018, head_tilt: -0.1433, l_shoulder_pitch: -0.0445, l_shoulder_roll: 0.1296, l_elbow: 0.2658, r_shoulder_pitch: -0.0456, r_shoulder_roll: -0.1526, r_elbow: 0.3182, l_hip_yaw: 0.007,
    l_hip_roll: -0.0341, l_hip_pitch: 0.1785, l_knee: 0.6998, l_ankle_pitch: 0.4737, l_ankle_roll: 0.0367, r_hip_yaw: 0.0035, r_hip_roll: 0.0402, r_hip_pitch: 0.2953, r_knee: 0.7344, r_ankle_pitch: 0.3916,
    r_ankle_roll: -0.0377}
- beat: 10.875
  pose: {head_pan: 0.0008, head_tilt: -0.143, l_shoulder_pitch: -0.0442, l_shoulder_roll: 0.1298, l_elbow: 0.264, r_shoulder_pitch: -0.0454, r_shoulder_roll: -0.152, r_elbow: 0.3198, l_hip_yaw: 0.0076,
    l_hip_roll: -0.0314, l_hip_pitch: 0.1809, l_knee: 0.7012, l_ankle_pitch: 0.474, l_ankle_roll: 0.0358, r_hip_yaw: 0.0042, r_hip_roll: 0.0429, r_hip_pitch: 0.2961, r_knee: 0.7319, r_ankle_pitch: 0.3896,
    r_ankle_roll: -0.0386}
- beat: 11
  pose: {head_pan: -0.0011, head_tilt: -0.1425, l_shoulder_pitch: -0.0431, l_shoulder_roll: 0.1304, l_elbow: 0.2629, r_shoulder_pitch: -0.0468, r_shoulder_roll: -0.1505, r_elbow: 0.3222, l_hip_yaw: 0.0074,
    l_hip_roll: -0.0285, l_hip_pitch: 0.1835, l_knee: 0.7029, l_ankle_pitch: 0.4744, l_ankle_roll: 0.0348, r_hip_yaw: 0.0041, r_hip_roll: 0.0458, r_hip_pitch: 0.2965, r_knee: 0.7293, r_ankle_pitch: 0.3877,
    r_ankle_roll: -0.0395}
- beat: 11.125
  pose: {head_pan: -0.0029, head_tilt: -0.1417, l_shoulder_pitch: -0.0421, l_shoulder_roll: 0.1314, l_elbow: 0.2614, r_shoulder_pitch: -0.0476, r_shoulder_roll: -0.1482, r_elbow: 0.3219, l_hip_yaw: 0.0065,
    l_hip_roll: -0.0257, l_hip_pitch: 0.1861, l_knee: 0.7045, l_ankle_pitch: 0.4746, l_ankle_roll: 0.0338, r_hip_yaw: 0.0033, r_hip_roll: 0.0485, r_hip_pitch: 0.2968, r_knee: 0.7266, r_ankle_pitch: 0.386,
    r_ankle_roll: -0.0405}
- beat: 11.25
  pose: {head_pan: -0.0041, head_tilt: -0.1407, l_shoulder_pitch: -0.0424, l_shoulder_roll: 0.1329, l_elbow: 0.2586, r_shoulder_pitch: -0.0462, r_shoulder_roll: -0.1464, r_elbow: 0.319, l_hip_yaw: 0.0055,
    l_hip_roll: -0.0233, l_hip_pitch: 0.189, l_knee: 0.7059, l_ankle_pitch: 0.4745, l_ankle_roll: 0.033, r_hip_yaw: 0.0024, r_hip_roll: 0.0509, r_hip_pitch: 0.2974, r_knee: 0.7242, r_ankle_pitch: 0.3843,
    r_ankle_roll: -0.0413}
- beat: 11.375
  pose: {head_pan: -0.0047, head_tilt: -0.1395, l_shoulder_pitch: -0.0443, l_shoulder_roll: 0.1347, l_elbow: 0.2555, r_shoulder_pitch: -0.0427, r_shoulder_roll: -0.1451, r_elbow: 0.314, l_hip_yaw: 0.0048,
    l_hip_roll: -0.0211, l_hip_pitch: 0.1919, l_knee: 0.7071, l_ankle_pitch: 0.4744, l_ankle_roll: 0.0322, r_hip_yaw: 0.0017, r_hip_roll: 0.0531, r_hip_pitch: 0.2983, r_knee: 0.7218, r_ankle_pitch: 0.3826,
    r_ankle_roll: -0.042}
- beat: 11.5
  pose: {head_pan: -0.0049, head_tilt: -0.1385, l_shoulder_pitch: -0.047, l_shoulder_roll: 0.1366, l_elbow: 0.2537, r_shoulder_pitch: -0.0372, r_shoulder_roll: -0.143, r_elbow: 0.3056, l_hip_yaw: 0.0044,
    l_hip_roll: -0.019, l_hip_pitch: 0.1947, l_knee: 0.7082, l_ankle_pitch: 0.4742, l_ankle_roll: 0.0315, r_hip_yaw: 0.0014, r_hip_roll: 0.0552, r_hip_pitch: 0.2994, r_knee: 0.7196, r_ankle_pitch: 0.3808,
    r_ankle_roll: -0.0428}
- beat: 11.625
  pose: {head_pan: -0.005, head_tilt: -0.1377, l_shoulder_pitch: -0.049, l_shoulder_roll: 0.1383, l_elbow: 0.2539, r_shoulder_pitch: -0.0307, r_shoulder_roll: -0.1396, r_elbow: 0.2949, l_hip_yaw: 0.0043,
    l_hip_roll: -0.017, l_hip_pitch: 0.1975, l_knee: 0.7092, l_ankle_pitch: 0.4739, l_ankle_roll: 0.0307, r_hip_yaw: 0.0015, r_hip_roll: 0.0572, r_hip_pitch: 0.3007, r_knee: 0.7175, r_ankle_pitch: 0.379,
    r_ankle_roll: -0.0435}
- beat: 11.75
  pose: {head_pan: -0.0049, head_tilt: -0.1373, l_shoulder_pitch: -0.0501, l_shoulder_roll: 0.1397, l_elbow: 0.2556, r_shoulder_pitch: -0.025, r_shoulder_roll: -0.136, r_elbow: 0.2866, l_hip_yaw: 0.0047,
    l_hip_roll: -0.0151, l_hip_pitch: 0.2002, l_knee: 0.7101, l_ankle_pitch: 0.4736, l_ankle_roll: 0.03, r_hip_yaw: 0.002, r_hip_roll: 0.0591, r_hip_pitch: 0.3022, r_knee: 0.7155, r_ankle_pitch: 0.3771,
    r_ankle_roll: -0.0442}
- beat: 11.875
  pose: {head_pan: -0.0046, head_tilt: -0.1373, l_shoulder_pitch: -0.0516, l_shoulder_roll: 0.1411, l_elbow: 0.2585, r_shoulder_pitch: -0.0208, r_shoulder_roll: -0.133, r_elbow: 0.2819, l_hip_yaw: 0.0054,
    l_hip_roll: -0.0134, l_hip_pitch: 0.2025, l_knee: 0.7108, l_ankle_pitch: 0.4734, l_ankle_roll: 0.0293, r_hip_yaw: 0.0028, r_hip_roll: 0.0607, r_hip_pitch: 0.3036, r_knee: 0.7138, r_ankle_pitch: 0.3753,
    r_ankle_roll: -0.0448}
- beat: 12
  pose: {head_pan: -0.0043, head_tilt: -0.1378, l_shoulder_pitch: -0.0541, l_shoulder_roll: 0.1423, l_elbow: 0.2623, r_shoulder_pitch: -0.0176, r_shoulder_roll: -0.1304, r_elbow: 0.2786, l_hip_yaw: 0.0064,
    l_hip_roll: -0.0122, l_hip_pitch: 0.2041, l_knee: 0.7113, l_ankle_pitch: 0.4734, l_ankle_roll: 0.0288, r_hip_yaw: 0.0039, r_hip_roll: 0.0619, r_hip_pitch: 0.3047, r_knee: 0.7126, r_ankle_pitch: 0.374,
    r_ankle_roll: -0.0453}
- beat: 12.125
  pose: {head_pan: -0.0037, head_tilt: -0.1386, l_shoulder_pitch: -0.0572, l_shoulder_roll: 0.143, l_elbow: 0.2654, r_shoulder_pitch: -0.0151, r_shoulder_roll: -0.1281, r_elbow: 0.2758, l_hip_yaw: 0.0077,
    l_hip_roll: -0.0114, l_hip_pitch: 0.205, l_knee: 0.7114, l_ankle_pitch: 0.4734, l_ankle_roll: 0.0285, r_hip_yaw: 0.0052, r_hip_roll: 0.0627, r_hip_pitch: 0.3057, r_knee: 0.7119, r_ankle_pitch: 0.3731,
    r_ankle_roll: -0.0456}
- beat: 12.25
  pose: {head_pan: -0.0031, head_tilt: -0.1394, l_shoulder_pitch: -0.0597, l_shoulder_roll: 0.1432, l_elbow: 0.2661, r_shoulder_pitch: -0.0134, r_shoulder_roll: -0.1261, r_elbow: 0.2739, l_hip_yaw: 0.009,
    l_hip_roll: -0.0109, l_hip_pitch: 0.2056, l_knee: 0.7115, l_ankle_pitch: 0.4734, l_ankle_roll: 0.0283, r_hip_yaw: 0.0066, r_hip_roll: 0.0632, r_hip_pitch: 0.3064, r_knee: 0.7114, r_ankle_pitch: 0.3724,
    r_ankle_roll: -0.0459}
- beat: 12.375
  pose: {head_pan: -0.0026, head_tilt: -0.1403, l_shoulder_pitch: -0.0612, l_shoulder_roll: 0.143, l_elbow: 0.2649, r_shoulder_pitch: -0.0125, r_shoulder_roll: -0.1247, r_elbow: 0.2733, l_hip_yaw: 0.0103,
    l_hip_roll: -0.0104, l_hip_pitch: 0.2058, l_knee: 0.7116, l_ankle_pitch: 0.4736, l_ankle_roll: 0.0281, r_hip_yaw: 0.008, r_hip_roll: 0.0636, r_hip_pitch: 0.307, r_knee: 0.7111, r_ankle_pitch: 0.3719,
    r_ankle_roll: -0.046}
- beat: 12.5
  pose: {head_pan: -0.0022, head_tilt: -0.1414, l_shoulder_pitch: -0.0618, l_shoulder_roll: 0.143, l_elbow: 0.2627, r_shoulder_pitch: -0.0123, r_shoulder_roll: -0.1238, r_elbow: 0.2736, l_hip_yaw: 0.0115,
    l_hip_roll: -0.0101, l_hip_pitch: 0.2057, l_knee: 0.7117, l_ankle_pitch: 0.4738, l_ankle_roll: 0.0279, r_hip_yaw: 0.0091, r_hip_roll: 0.064, r_hip_pitch: 0.3071, r_knee: 0.711, r_ankle_pitch: 0.3717,
    r_ankle_roll: -0.0462}
- beat: 12.625
  pose: {head_pan: -0.0019, head_tilt: -0.1429, l_shoulder_pitch: -0.0611, l_shoulder_roll: 0.1436, l_elbow: 0.2599, r_shoulder_pitch: -0.0127, r_shoulder_roll: -0.1233, r_elbow: 0.274, l_hip_yaw: 0.0122,
    l_hip_roll: -0.0099, l_hip_pitch: 0.205, l_knee: 0.7118, l_ankle_pitch: 0.4742, l_ankle_roll: 0.0278, r_hip_yaw: 0.0098, r_hip_roll: 0.0642, r_hip_pitch: 0.3068, r_knee: 0.7111, r_ankle_pitch: 0.3717,
    r_ankle_roll: -0.0463}
- beat: 12.75
  pose: {head_pan: -0.0017, head_tilt: -0.1449, l_shoulder_pitch: -0.0595, l_shoulder_roll: 0.1449, l_elbow: 0.2564, r_shoulder_pitch: -0.0134, r_shoulder_roll: -0.1228, r_elbow: 0.2738, l_hip_yaw: 0.0128,
    l_hip_roll: -0.0098, l_hip_pitch: 0.204, l_knee: 0.7119, l_ankle_pitch: 0.4747, l_ankle_roll: 0.0277, r_hip_yaw: 0.0104, r_hip_roll: 0.0643, r_hip_pitch: 0.3061, r_knee: 0.7115, r_ankle_pitch: 0.3721,
    r_ankle_roll: -0.0464}
- beat: 12.875
  pose: {head_pan: -0.0013, head_tilt: -0.1473, l_shoulder_pitch: -0.0566, l_shoulder_roll: 0.1463, l_elbow: 0.2529, r_shoulder_pitch: -0.014, r_shoulder_roll: -0.1224, r_elbow: 0.2737, l_hip_yaw: 0.0135,
    l_hip_roll: -0.0097, l_hip_pitch: 0.2027, l_knee: 0.712, l_ankle_pitch: 0.4752, l_ankle_roll: 0.0277, r_hip_yaw: 0.0109, r_hip_roll: 0.0644, r_hip_pitch: 0.3052, r_knee: 0.7119, r_ankle_pitch: 0.3726,
    r_ankle_roll: -0.0464}
- beat: 13
  pose: {head_pan: -0.0009, head_tilt: -0.1497, l_shoulder_pitch: -0.0515, l_shoulder_roll: 0.1477, l_elbow: 0.2499, r_shoulder_pitch: -0.0143, r_shoulder_roll: -0.1222, r_elbow: 0.2747, l_hip_yaw: 0.0142,
    l_hip_roll: -0.0098, l_hip_pitch: 0.2018, l_knee: 0.712, l_ankle_pitch: 0.4755, l_ankle_roll: 0.0277, r_hip_yaw: 0.0116, r_hip_roll: 0.0642, r_hip_pitch: 0.3048, r_knee: 0.7124, r_ankle_pitch: 0.3728,
    r_ankle_roll: -0.0464}
- beat: 13.125
  pose: {head_pan: -0.0005, head_tilt: -0.1518, l_shoulder_pitch: -0.0438, l_shoulder_roll: 0.1489, l_elbow: 0.2483, r_shoulder_pitch: -0.0135, r_shoulder_roll: -0.1223, r_elbow: 0.2764, l_hip_yaw: 0.0147,
    l_hip_roll: -0.0102, l_hip_pitch: 0.2017, l_knee: 0.7118, l_ankle_pitch: 0.4752, l_ankle_roll: 0.0278, r_hip_yaw: 0.0122, r_hip_roll: 0.0639, r_hip_pitch: 0.3051, r_knee: 0.7127, r_ankle_pitch: 0.3726,
    r_ankle_roll: -0.0464}
- beat: 13.25
  pose: {head_pan: -0.0002, head_tilt: -0.1533, l_shoulder_pitch: -0.036, l_shoulder_roll: 0.1504, l_elbow: 0.2494, r_shoulder_pitch: -0.0116, r_shoulder_roll: -0.1231, r_elbow: 0.2779, l_hip_yaw: 0.0152,
    l_hip_roll: -0.0106, l_hip_pitch: 0.2023, l_knee: 0.7115, l_ankle_pitch: 0.4746, l_ankle_roll: 0.0279, r_hip_yaw: 0.0126, r_hip_roll: 0.0634, r_hip_pitch: 0.3061, r_knee: 0.7128, r_ankle_pitch: 0.3721,
    r_ankle_roll: -0.0462}
- beat: 13.375
  pose: {head_pan: 0.0002, head_tilt: -0.1542, l_shoulder_pitch: -0.0301, l_shoulder_roll: 0.1527, l_elbow: 0.2533, r_shoulder_pitch: -0.0093, r_shoulder_roll: -0.125, r_elbow: 0.2801, l_hip_yaw: 0.0157,
    l_hip_roll: -0.011, l_hip_pitch: 0.2033, l_knee: 0.7111, l_ankle_pitch: 0.4739, l_ankle_roll: 0.028, r_hip_yaw: 0.0132, r_hip_roll: 0.063, r_hip_pitch: 0.3074, r_knee: 0.7128, r_ankle_pitch: 0.3714,
    r_ankle_roll: -0.0461}
- beat: 13.5
  pose: {head_pan: 0.0005, head_tilt: -0.1543, l_shoulder_pitch: -0.0259, l_shoulder_roll: 0.1564, l_elbow: 0.2592, r_shoulder_pitch: -0.0074, r_shoulder_roll: -0.1282, r_elbow: 0.2838, l_hip_yaw: 0.0164,
    l_hip_roll: -0.0114, l_hip_pitch: 0.2046, l_knee: 0.7106, l_ankle_pitch: 0.473, l_ankle_roll: 0.0281, r_hip_yaw: 0.0139, r_hip_roll: 0.0626, r_hip_pitch: 0.3091, r_knee: 0.7126, r_ankle_pitch: 0.3704,
    r_ankle_roll: -0.046}
- beat: 13.625
  pose: {head_pan: 0.0007, head_tilt: -0.1541, l_shoulder_pitch: -0.0218, l_shoulder_roll: 0.1612, l_elbow: 0.2647, r_shoulder_pitch: -0.0066, r_shoulder_roll: -0.1325, r_elbow: 0.2889, l_hip_yaw: 0.0168,
    l_hip_roll: -0.012, l_hip_pitch: 0.206, l_knee: 0.71, l_ankle_pitch: 0.472, l_ankle_roll: 0.0283, r_hip_yaw: 0.0144, r_hip_roll: 0.062, r_hip_pitch: 0.3109, r_knee: 0.7125, r_ankle_pitch: 0.3696, r_ankle_roll: -0.0458}
- beat: 13.75
  pose: {head_pan: 0.0009, head_tilt: -0.154, l_shoulder_pitch: -0.0164, l_shoulder_roll: 0.1664, l_elbow: 0.2675, r_shoulder_pitch: -0.0075, r_shoulder_roll: -0.1368, r_elbow: 0.2946, l_hip_yaw: 0.0163,
    l_hip_roll: -0.013, l_hip_pitch: 0.2072, l_knee: 0.7092, l_ankle_pitch: 0.4709, l_ankle_roll: 0.0286, r_hip_yaw: 0.014, r_hip_roll: 0.061, r_hip_pitch: 0.3124, r_knee: 0.7127, r_ankle_pitch: 0.3691,
    r_ankle_roll: -0.0455}
- beat: 13.875
  pose: {head_pan: 0.0009, head_tilt: -0.1544, l_shoulder_pitch: -0.0096, l_shoulder_roll: 0.1708, l_elbow: 0.2665, r_shoulder_pitch: -0.0106, r_shoulder_roll: -0.1404, r_elbow: 0.3017, l_hip_yaw: 0.0154,
    l_hip_roll: -0.0144, l_hip_pitch: 0.2078, l_knee: 0.7083, l_ankle_pitch: 0.4699, l_ankle_roll: 0.029, r_hip_yaw: 0.0132, r_hip_roll: 0.0597, r_hip_pitch: 0.3134, r_knee: 0.7133, r_ankle_pitch: 0.3692,
    r_ankle_roll: -0.0451}
- beat: 14
  pose: {head_pan: 0.0009, head_tilt: -0.1551, l_shoulder_pitch: -0.0028, l_shoulder_roll: 0.1733, l_elbow: 0.2619, r_shoulder_pitch: -0.0157, r_shoulder_roll: -0.1435, r_elbow: 0.3123, l_hip_yaw: 0.0151,
    l_hip_roll: -0.016, l_hip_pitch: 0.2075, l_knee: 0.7072, l_ankle_pitch: 0.4691, l_ankle_roll: 0.0296, r_hip_yaw: 0.0128, r_hip_roll: 0.058, r_hip_pitch: 0.3141, r_knee: 0.7144, r_ankle_pitch: 0.3697,
    r_ankle_roll: -0.0446}
- beat: 14.125
  pose: {head_pan: 0.0006, head_tilt: -0.1558, l_shoulder_pitch: 0.002, l_shoulder_roll: 0.1729, l_elbow: 0.2548, r_shoulder_pitch: -0.0228, r_shoulder_roll: -0.1469, r_elbow: 0.328, l_hip_yaw: 0.0158,
    l_hip_roll: -0.018, l_hip_pitch: 0.2065, l_knee: 0.7059, l_ankle_pitch: 0.4686, l_ankle_roll: 0.0303, r_hip_yaw: 0.0135, r_hip_roll: 0.0561, r_hip_pitch: 0.3147, r_knee: 0.716, r_ankle_pitch: 0.3704,
    r_ankle_roll: -0.0439}
- beat: 14.25
  pose: {head_pan: -0.0, head_tilt: -0.1569, l_shoulder_pitch: 0.0044, l_shoulder_roll: 0.1696, l_elbow: 0.2484, r_shoulder_pitch: -0.0309, r_shoulder_roll: -0.1514, r_elbow: 0.3464, l_hip_yaw: 0.0165,
    l_hip_roll: -0.0201, l_hip_pitch: 0.2051, l_knee: 0.7046, l_ankle_pitch: 0.4683, l_ankle_roll: 0.0311, r_hip_yaw: 0.0142, r_hip_roll: 0.054, r_hip_pitch: 0.315, r_knee: 0.7177, r_ankle_pitch: 0.3714,
    r_ankle_roll: -0.043}
- beat: 14.375
  pose: {head_pan: -0.0013, head_tilt: -0.1585, l_shoulder_pitch: 0.0056, l_shoulder_roll: 0.1648, l_elbow: 0.2452, r_shoulder_pitch: -0.0393, r_shoulder_roll: -0.1573, r_elbow: 0.3646, l_hip_yaw: 0.0168,
    l_hip_roll: -0.0219, l_hip_pitch: 0.2037, l_knee: 0.7035, l_ankle_pitch: 0.4681, l_ankle_roll: 0.0319, r_hip_yaw: 0.0144, r_hip_roll: 0.0522, r_hip_pitch: 0.3149, r_knee: 0.7191, r_ankle_pitch: 0.3724,
    r_ankle_roll: -0.0422}
- beat: 14.5
  pose: {head_pan: -0.0031, head_tilt: -0.1605, l_shoulder_pitch: 0.0062, l_shoulder_roll: 0.1599, l_elbow: 0.2462, r_shoulder_pitch: -0.0476, r_shoulder_roll: -0.1645, r_elbow: 0.3817, l_hip_yaw: 0.0166,
    l_hip_roll: -0.0233, l_hip_pitch: 0.2028, l_knee: 0.7029, l_ankle_pitch: 0.468, l_ankle_roll: 0.0326, r_hip_yaw: 0.0142, r_hip_roll: 0.0509, r_hip_pitch: 0.3146, r_knee: 0.7201, r_ankle_pitch: 0.3732,
    r_ankle_roll: -0.0415}
- beat: 14.625
  pose: {head_pan: -0.0052, head_tilt: -0.1622, l_shoulder_pitch: 0.0052, l_shoulder_roll: 0.1552, l_elbow: 0.2507, r_shoulder_pitch: -0.0558, r_shoulder_roll: -0.1707, r_elbow: 0.3957, l_hip_yaw: 0.0158,
    l_hip_roll: -0.0244, l_hip_pitch: 0.2023, l_knee: 0.7024, l_ankle_pitch: 0.4678, l_ankle_roll: 0.0332, r_hip_yaw: 0.0134, r_hip_roll: 0.0498, r_hip_pitch: 0.3145, r_knee: 0.7207, r_ankle_pitch: 0.3739,
    r_ankle_roll: -0.0409}
- beat: 14.75
  pose: {head_pan: -0.0071, head_tilt: -0.1637, l_shoulder_pitch: 0.002, l_shoulder_roll: 0.1509, l_elbow: 0.257, r_shoulder_pitch: -0.0623, r_shoulder_roll: -0.1737, r_elbow: 0.404, l_hip_yaw: 0.015, l_hip_roll: -0.0261,
    l_hip_pitch: 0.2016, l_knee: 0.7014, l_ankle_pitch: 0.4673, l_ankle_roll: 0.0339, r_hip_yaw: 0.0126, r_hip_roll: 0.0481, r_hip_pitch: 0.3145, r_knee: 0.7219, r_ankle_pitch: 0.3749, r_ankle_roll: -0.0402}
- beat: 14.875
  pose: {head_pan: -0.0083, head_tilt: -0.1656, l_shoulder_pitch: -0.0035, l_shoulder_roll: 0.148, l_elbow: 0.2651, r_shoulder_pitch: -0.0664, r_shoulder_roll: -0.1744, r_elbow: 0.4081, l_hip_yaw: 0.0151,
    l_hip_roll: -0.0286, l_hip_pitch: 0.1998, l_knee: 0.6999, l_ankle_pitch: 0.467, l_ankle_roll: 0.0348, r_hip_yaw: 0.0126, r_hip_roll: 0.0456, r_hip_pitch: 0.3145, r_knee: 0.724, r_ankle_pitch: 0.3764,
    r_ankle_roll: -0.0394}
- beat: 15
  pose: {head_pan: -0.0088, head_tilt: -0.1682, l_shoulder_pitch: -0.0122, l_shoulder_roll: 0.1475, l_elbow: 0.2762, r_shoulder_pitch: -0.0695, r_shoulder_roll: -0.1757, r_elbow: 0.4124, l_hip_yaw: 0.0169,
    l_hip_roll: -0.0313, l_hip_pitch: 0.1966, l_knee: 0.6981, l_ankle_pitch: 0.4671, l_ankle_roll: 0.0357, r_hip_yaw: 0.0143, r_hip_roll: 0.0429, r_hip_pitch: 0.3141, r_knee: 0.7268, r_ankle_pitch: 0.3783,
    r_ankle_roll: -0.0385}
- beat: 15.125
  pose: {head_pan: -0.0089, head_tilt: -0.1716, l_shoulder_pitch: -0.0247, l_shoulder_roll: 0.1485, l_elbow: 0.2889, r_shoulder_pitch: -0.0722, r_shoulder_roll: -0.1788, r_elbow: 0.4163, l_hip_yaw: 0.0207,
    l_hip_roll: -0.0337, l_hip_pitch: 0.1914, l_knee: 0.6965, l_ankle_pitch: 0.4684, l_ankle_roll: 0.0365, r_hip_yaw: 0.0179, r_hip_roll: 0.0405, r_hip_pitch: 0.3127, r_knee: 0.7302, r_ankle_pitch: 0.3808,
    r_ankle_roll: -0.0377}
- beat: 15.25
  pose: {head_pan: -0.0085, head_tilt: -0.1753, l_shoulder_pitch: -0.0379, l_shoulder_roll: 0.1486, l_elbow: 0.2983, r_shoulder_pitch: -0.0725, r_shoulder_roll: -0.1822, r_elbow: 0.4146, l_hip_yaw: 0.0258,
    l_hip_roll: -0.0364, l_hip_pitch: 0.185, l_knee: 0.6947, l_ankle_pitch: 0.47, l_ankle_roll: 0.0374, r_hip_yaw: 0.0228, r_hip_roll: 0.0378, r_hip_pitch: 0.311, r_knee: 0.7342, r_ankle_pitch: 0.3836,
    r_ankle_roll: -0.0368}
- beat: 15.375
  pose: {head_pan: -0.0075, head_tilt: -0.1791, l_shoulder_pitch: -0.0481, l_shoulder_roll: 0.1471, l_elbow: 0.3013, r_shoulder_pitch: -0.0699, r_shoulder_roll: -0.1855, r_elbow: 0.4081, l_hip_yaw: 0.0313,
    l_hip_roll: -0.0397, l_hip_pitch: 0.1785, l_knee: 0.6924, l_ankle_pitch: 0.4714, l_ankle_roll: 0.0385, r_hip_yaw: 0.0282, r_hip_roll: 0.0344, r_hip_pitch: 0.3097, r_knee: 0.7388, r_ankle_pitch: 0.3866,
    r_ankle_roll: -0.0357}
- beat: 15.5
  pose: {head_pan: -0.0064, head_tilt: -0.1826, l_shoulder_pitch: -0.0534, l_shoulder_roll: 0.1458, l_elbow: 0.2991, r_shoulder_pitch: -0.0662, r_shoulder_roll: -0.1897, r_elbow: 0.402, l_hip_yaw: 0.0364,
    l_hip_roll: -0.0432, l_hip_pitch: 0.1729, l_knee: 0.6901, l_ankle_pitch: 0.4723, l_ankle_roll: 0.0397, r_hip_yaw: 0.0331, r_hip_roll: 0.0309, r_hip_pitch: 0.3091, r_knee: 0.7432, r_ankle_pitch: 0.3891,
    r_ankle_roll: -0.0345}
- beat: 15.625
  pose: {head_pan: -0.0057, head_tilt: -0.1849, l_shoulder_pitch: -0.0547, l_shoulder_roll: 0.1463, l_elbow: 0.2965, r_shoulder_pitch: -0.0632, r_shoulder_roll: -0.1955, r_elbow: 0.3984, l_hip_yaw: 0.04,
    l_hip_roll: -0.0463, l_hip_pitch: 0.1695, l_knee: 0.688, l_ankle_pitch: 0.4723, l_ankle_roll: 0.0407, r_hip_yaw: 0.0366, r_hip_roll: 0.0278, r_hip_pitch: 0.3096, r_knee: 0.7465, r_ankle_pitch: 0.3907,
    r_ankle_roll: -0.0334}
- beat: 15.75
  pose: {head_pan: -0.0053, head_tilt: -0.1856, l_shoulder_pitch: -0.0536, l_shoulder_roll: 0.1473, l_elbow: 0.298, r_shoulder_pitch: -0.0607, r_shoulder_roll: -0.2013, r_elbow: 0.3941, l_hip_yaw: 0.0413,
    l_hip_roll: -0.0494, l_hip_pitch: 0.1687, l_knee: 0.6858, l_ankle_pitch: 0.4712, l_ankle_roll: 0.0418, r_hip_yaw: 0.0379, r_hip_roll: 0.0246, r_hip_pitch: 0.3114, r_knee: 0.7488, r_ankle_pitch: 0.3915,
    r_ankle_roll: -0.0323}
- beat: 15.875
  pose: {head_pan: -0.0049, head_tilt: -0.1851, l_shoulder_pitch: -0.0503, l_shoulder_roll: 0.1469, l_elbow: 0.3043, r_shoulder_pitch: -0.0582, r_shoulder_roll: -0.2056, r_elbow: 0.3886, l_hip_yaw: 0.0408,
    l_hip_roll: -0.0529, l_hip_pitch: 0.1698, l_knee: 0.6835, l_ankle_pitch: 0.4691, l_ankle_roll: 0.043, r_hip_yaw: 0.0375, r_hip_roll: 0.0211, r_hip_pitch: 0.3143, r_knee: 0.7506, r_ankle_pitch: 0.3917,
    r_ankle_roll: -0.031}
- beat: 16
  pose: {head_pan: -0.005, head_tilt: -0.184, l_shoulder_pitch: -0.0458, l_shoulder_roll: 0.146, l_elbow: 0.3144, r_shoulder_pitch: -0.0554, r_shoulder_roll: -0.208, r_elbow: 0.3834, l_hip_yaw: 0.0396,
    l_hip_roll: -0.056, l_hip_pitch: 0.172, l_knee: 0.6815, l_ankle_pitch: 0.4667, l_ankle_roll: 0.0441, r_hip_yaw: 0.0365, r_hip_roll: 0.018, r_hip_pitch: 0.3176, r_knee: 0.7518, r_ankle_pitch: 0.3914,
    r_ankle_roll: -0.0299}
